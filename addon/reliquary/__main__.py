import os
import signal
import sys

HUGE_PAGES = "glibc.malloc.hugetlb=1"


def huge_pages_env(environ):
    """The environment to re-run the CLI in so glibc's malloc asks for transparent huge pages
    (glibc >= 2.35; older ones ignore the tunable), or None to run as is. A scan's arrays are
    hundreds of MB touched once: in 4 kB pages the kernel's first-touch faults were a sixth of
    `reliquary mesh`'s time on a 1 M-point cloud (docs/benchmarks.md). RELIQUARY_HUGE_PAGES=0 opts out."""
    tunables = environ.get("GLIBC_TUNABLES", "")
    if "glibc.malloc.hugetlb" in tunables or environ.get("RELIQUARY_HUGE_PAGES") == "0":
        return None  # already re-run (or asked not to): the variable is its own loop guard
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            if "[never]" in f.read():
                return None
    except OSError:
        return None
    return dict(environ, GLIBC_TUNABLES=tunables + ":" + HUGE_PAGES if tunables else HUGE_PAGES)


def forget_handled_interrupts():
    """CPython 3.11 sets a flag when a KeyboardInterrupt leaves an exec() of a string (dataclasses
    and namedtuple build their methods that way, at import), caught or not, and a `-m` program
    with the flag set dies by SIGINT at exit whatever its exit code: a Ctrl-C during a lazy import
    gave -2, not our 130 (test_ctrl_c_at_a_random_moment, about 1 run in 100). main() returned,
    so every interrupt was handled: clear the flag (a private symbol; without it, nothing to do)."""
    try:
        import ctypes

        ctypes.c_int.in_dll(ctypes.pythonapi, "_Py_UnhandledKeyboardInterrupt").value = 0
    except (ImportError, ValueError, AttributeError, OSError):
        pass


if __name__ == "__main__":
    env = huge_pages_env(os.environ)
    if env is not None and getattr(sys, "orig_argv", None):
        try:
            os.execve(sys.executable, sys.orig_argv, env)  # same PID, same streams
        except OSError:
            pass  # run in this process: only slower

    try:
        from .cli import main
    except KeyboardInterrupt:  # Ctrl-C while the modules load: still no traceback
        sys.stderr.write("reliquary: cancelled\n")
        forget_handled_interrupts()
        sys.exit(130)

    try:
        code = main()
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # the work is done: a late Ctrl-C must not kill the exit
    except KeyboardInterrupt:  # between main's own handler and the line above: exit as cancelled, not by the signal
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        sys.stderr.write("reliquary: cancelled\n")
        code = 130
    forget_handled_interrupts()
    sys.exit(code)
