"""`python3 -m reliquary`: the command-line interface (bpy-free).

Exit codes: 0 success, 2 bad input or arguments (one-line message on stderr), 130 cancelled.
"""
import argparse
import importlib
import os
import signal
import sys

from .commands import COMMAND_MODULES, COMMANDS
from .commands._args import harden, shown
from .errors import Cancelled, NativeModuleMissing
from .progress import deferred_interrupt


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit code 2
        self.exit(2, "%s: error: %s\n" % (self.prog, message))


def build_parser(argv=None):
    """The parser; given the arguments, only the module of their command is imported."""
    argv = sys.argv[1:] if argv is None else argv
    wanted = COMMANDS.get(argv[0]) if argv else None
    parser = _Parser(prog="reliquary", description="Reliquary: laser scans of heritage interiors to clean meshes.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    with deferred_interrupt():  # Ctrl-C inside numpy's C import code prints a traceback
        for name in (wanted,) if wanted else COMMAND_MODULES:
            importlib.import_module(__package__ + ".commands." + name).register(sub)
    return harden(parser)  # no plain int/float option takes 2^31 or nan


def _one_line(exc):
    text = str(exc)
    if isinstance(exc, OSError) and exc.filename is not None and exc.strerror:
        text = "'%s': %s" % (shown(exc.filename), exc.strerror)  # the name as the user typed it
    if isinstance(exc, KeyError) and exc.args:
        text = "missing key %r" % (exc.args[0],)
    text = text.replace("\0", "\\x00").strip()
    # a file name that is not UTF-8 (surrogate escapes) shows as its bytes, \xNN, wherever it is quoted
    try:
        text = text.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")
    except UnicodeError:  # a surrogate that is no escaped byte
        text = text.encode("utf-8", "backslashreplace").decode("utf-8")
    return text.splitlines()[0] if text else exc.__class__.__name__


def _ignore_sigint():
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
    except (ValueError, KeyboardInterrupt):  # not the main thread; or a Ctrl-C pending right now
        pass


def main(argv=None):
    # File names that are not UTF-8 (surrogate escapes) print as their bytes, not as an error.
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.reconfigure(errors="surrogateescape" if stream is sys.stdout else "backslashreplace")
        except (AttributeError, ValueError):
            pass
    try:
        args = build_parser(argv).parse_args(argv)
        return args.func(args) or 0
    except BrokenPipeError:  # `reliquary info ... | head`: the reader left; not an error of ours
        try:
            sys.stdout = open(os.devnull, "w")  # Python would report the pipe again at exit
        except OSError:
            pass
        return 0
    except (Cancelled, KeyboardInterrupt):
        _ignore_sigint()  # cancelled already: a second Ctrl-C must not cut the message or the exit
        print("reliquary: cancelled", file=sys.stderr)
        return 130
    except NativeModuleMissing as exc:
        print("reliquary: error: %s" % exc, file=sys.stderr)
        return 2
    except MemoryError as exc:
        print("reliquary: error: out of memory%s" % (": %s" % _one_line(exc) if str(exc) else
                                                     " (the input or an option asks for too much)"),
              file=sys.stderr)
        return 2
    except (ValueError, RuntimeError, OSError, KeyError, OverflowError, UnicodeError, IndexError,
            TypeError) as exc:  # UnicodeError is a ValueError; listed for the reader
        print("reliquary: error: %s" % _one_line(exc), file=sys.stderr)
        return 2
    except Exception as exc:  # a bug: still one line, but not the exit code of bad input
        print("reliquary: internal error: %s: %s" % (exc.__class__.__name__, _one_line(exc)),
              file=sys.stderr)
        return 1
