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
        sys.exit(130)

    code = main()
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the work is done: a late Ctrl-C must not kill the exit
    sys.exit(code)
