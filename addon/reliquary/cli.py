"""`python3 -m reliquary`: the command-line interface (bpy-free).

Exit codes: 0 success, 2 bad input or arguments (one-line message on stderr), 130 cancelled.
"""
import argparse
import importlib
import sys

from .commands import COMMAND_MODULES
from .errors import Cancelled, NativeModuleMissing


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit code 2
        self.exit(2, "%s: error: %s\n" % (self.prog, message))


def build_parser():
    parser = _Parser(prog="reliquary", description="Reliquary: laser scans of heritage interiors to clean meshes.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for name in COMMAND_MODULES:
        importlib.import_module(__package__ + ".commands." + name).register(sub)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    try:
        return args.func(args) or 0
    except Cancelled:
        print("reliquary: cancelled", file=sys.stderr)
        return 130
    except NativeModuleMissing as exc:
        print("reliquary: error: %s" % exc, file=sys.stderr)
        return 2
    except (ValueError, RuntimeError, OSError, KeyError) as exc:
        message = str(exc).splitlines()[0] if str(exc) else exc.__class__.__name__
        print("reliquary: error: %s" % message, file=sys.stderr)
        return 2
