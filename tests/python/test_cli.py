"""`python3 -m reliquary info|convert`: output, JSON, exit codes, one-line errors."""
import json


def test_info_json(cli, source_dir):
    r = cli("info", source_dir + "/assets/sample/room.pts", "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["points"] == 35600
    assert s["offset"] == [512300.0, 5401200.0, 100.0]
    assert set(s["attributes"]) == {"colors", "intensity", "station"}
    assert 512299 < s["bbox_min"][0] < s["bbox_max"][0] < 512305


def test_convert_then_info(cli, source_dir, tmp_path):
    out = tmp_path / "room.ply"
    r = cli("convert", source_dir + "/assets/sample/room.pts", out)
    assert r.returncode == 0, r.stderr
    s = json.loads(cli("info", out, "--json").stdout)
    assert s["points"] == 35600 and s["format"] == "ply-binary-le"


def test_bad_input_exit_2_one_line(cli, tmp_path):
    bad = tmp_path / "bad.ply"
    bad.write_text("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n")
    r = cli("info", bad)
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0
    assert "bad.ply: header declares 2 vertex items, but the file ends after 1" in r.stderr


def test_bad_arguments_exit_2(cli):
    r = cli("info")
    assert r.returncode == 2 and "error" in r.stderr
    r = cli("frobnicate")
    assert r.returncode == 2


def test_unknown_output_format(cli, source_dir, tmp_path):
    r = cli("convert", source_dir + "/assets/sample/room.pts", tmp_path / "x.obj")
    assert r.returncode == 2 and "cannot write '.obj' files" in r.stderr


def test_command_map_matches_the_modules():
    """cli imports only the module that COMMANDS names for the command given: the map must say
    exactly which module registers each command (a stale entry would hide the command)."""
    import argparse
    import importlib

    from reliquary.commands import COMMAND_MODULES, COMMANDS

    registered = {}
    for name in COMMAND_MODULES:
        sub = argparse.ArgumentParser().add_subparsers()
        importlib.import_module("reliquary.commands." + name).register(sub)
        registered.update({command: name for command in sub.choices})
    assert registered == COMMANDS


def test_one_command_imports_one_module():
    from reliquary import cli

    parser = cli.build_parser(["info", "x.pts"])
    assert set(parser._subparsers._group_actions[0].choices) == {"info", "convert"}
    assert len(cli.build_parser(["--help"])._subparsers._group_actions[0].choices) > 10


def test_closed_pipe_is_not_an_error(source_dir, monkeypatch, capsys):
    """`reliquary info ... | head`: the reader leaving early gives exit 0, not "error: Broken pipe"."""
    import sys

    from reliquary import cli

    class ClosedPipe:
        def write(self, text):
            raise BrokenPipeError(32, "Broken pipe")

        def flush(self):
            pass

    monkeypatch.setattr(sys, "stdout", ClosedPipe())
    assert cli.main(["info", source_dir + "/assets/sample/room.pts"]) == 0
    assert "Broken pipe" not in capsys.readouterr().err


def test_huge_pages_env():
    from reliquary.__main__ import HUGE_PAGES, huge_pages_env

    env = huge_pages_env({"PATH": "/bin"})
    if env is None:  # a kernel without transparent huge pages: nothing to ask for
        return
    assert env["GLIBC_TUNABLES"] == HUGE_PAGES and env["PATH"] == "/bin"
    assert huge_pages_env({"GLIBC_TUNABLES": "glibc.malloc.arena_max=2"})["GLIBC_TUNABLES"] == \
        "glibc.malloc.arena_max=2:" + HUGE_PAGES  # the user's tunables kept
    assert huge_pages_env(env) is None  # the re-run process does not run again
    assert huge_pages_env({"RELIQUARY_HUGE_PAGES": "0"}) is None


def test_cli_process_runs_on_huge_pages(source_dir, tmp_path):
    """The real process re-runs itself once with the tunable, then does its work (a sitecustomize
    on the path reports the environment of each interpreter start)."""
    import os
    import subprocess
    import sys

    from reliquary.__main__ import HUGE_PAGES, huge_pages_env

    if huge_pages_env({}) is None:
        return
    (tmp_path / "sitecustomize.py").write_text(
        "import os, sys\nsys.stderr.write('start %d %s\\n' % (os.getpid(), os.environ.get('GLIBC_TUNABLES')))\n")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), source_dir + "/addon"]))
    env.pop("GLIBC_TUNABLES", None)
    env.pop("RELIQUARY_HUGE_PAGES", None)
    r = subprocess.run([sys.executable, "-m", "reliquary", "info", source_dir + "/assets/sample/room.pts"],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    starts = [line.split() for line in r.stderr.splitlines() if line.startswith("start ")]
    assert [s[2] for s in starts] == ["None", HUGE_PAGES]  # once as started, once re-run
    assert starts[0][1] == starts[1][1]  # the same process
    assert "35600" in r.stdout.replace(" ", "")
    env["RELIQUARY_HUGE_PAGES"] = "0"
    r = subprocess.run([sys.executable, "-m", "reliquary", "info", source_dir + "/assets/sample/room.pts"],
                       env=env, capture_output=True, text=True)
    assert r.returncode == 0 and r.stderr.count("start ") == 1


def test_a_late_ctrl_c_still_cancels():
    """Ctrl-C after the native work's last progress check (the handler only sets a flag) must not be
    lost, nor undo a finished step (its file is in place): the next step cancels at its start."""
    import os
    import signal

    import pytest

    from reliquary.errors import Cancelled
    from reliquary.progress import TerminalProgress

    previous = signal.getsignal(signal.SIGINT)
    with TerminalProgress("work", enabled=False) as progress:
        assert progress(0.5)
        os.kill(os.getpid(), signal.SIGINT)  # the handler runs at the next bytecode: only a flag
        for _ in range(1000):
            pass
        assert not progress(1.0)
    assert signal.getsignal(signal.SIGINT) is previous  # the handler is put back
    with pytest.raises(Cancelled):
        with TerminalProgress("next step", enabled=False):
            pytest.fail("the next step must not start")
    with TerminalProgress("work", enabled=False) as progress:  # the cancel was used up: no exception
        assert progress(1.0)


def test_cancel_exit_survives_a_pending_ctrl_c(monkeypatch, capsys):
    """A second Ctrl-C while the CLI reports a cancel must not turn exit 130 into death by SIGINT."""
    import signal

    from reliquary import cli
    from reliquary.errors import Cancelled

    def cancel(args):
        raise Cancelled("cancelled")

    parser = cli.build_parser(["info", "x"])
    monkeypatch.setattr(cli, "build_parser", lambda argv=None: parser)
    monkeypatch.setattr(parser, "parse_args", lambda argv=None: type("A", (), {"func": staticmethod(cancel)})())
    previous = signal.getsignal(signal.SIGINT)
    try:
        assert cli.main(["info", "x"]) == 130
        assert signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, previous)
    assert capsys.readouterr().err.strip() == "reliquary: cancelled"


WRAPPER = '''
import ctypes, runpy, sys
import reliquary.cli

def interrupted_then_cancelled(argv=None):
    try:  # what a Ctrl-C during a lazy import does: it leaves an exec() of a string (dataclasses)
        exec("raise KeyboardInterrupt")
    except KeyboardInterrupt:
        pass
    flag = ctypes.c_int.in_dll(ctypes.pythonapi, "_Py_UnhandledKeyboardInterrupt").value
    sys.stderr.write("flag %d\\\\n" % flag)
    return 130

reliquary.cli.main = interrupted_then_cancelled
runpy.run_module("reliquary", run_name="__main__", alter_sys=True)
'''


def test_a_handled_interrupt_exits_130_not_by_sigint(source_dir, tmp_path):
    """CPython 3.11 kills a `-m` program with SIGINT at exit when a KeyboardInterrupt ever left an
    exec() of a string, caught or not; the CLI caught it and said 130, so 130 is what the shell sees."""
    import os
    import subprocess
    import sys

    (tmp_path / "wrapper_cli.py").write_text(WRAPPER)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(tmp_path), os.path.join(source_dir, "addon")]),
               RELIQUARY_HUGE_PAGES="0")
    p = subprocess.run([sys.executable, "-m", "wrapper_cli"], env=env, capture_output=True, text=True, timeout=60)
    assert "flag 1" in p.stderr  # the interpreter did note the interrupt: the case is real
    assert p.returncode == 130, (p.returncode, p.stderr)
