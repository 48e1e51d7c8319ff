"""Argument types shared by every CLI command (argparse ``type=``), defined once.

Each raises argparse.ArgumentTypeError with what was expected, so argparse prints one line
naming the option ("argument --k: expected an integer from 1 to 100000, got '5e9'") and exits 2.
"""
import argparse
import math
import os

INT32_MAX = 2 ** 31 - 1


def _number(text):
    try:
        return float(text)
    except (TypeError, ValueError, OverflowError):
        raise argparse.ArgumentTypeError("expected a number, got %r" % (text,))


def finite_float(text):
    """A finite number (no nan, inf)."""
    v = _number(text)
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError("expected a finite number, got %r" % (text,))
    return v


def positive_float(text):
    """A finite number > 0."""
    v = finite_float(text)
    if not v > 0:
        raise argparse.ArgumentTypeError("expected a number > 0, got %r" % (text,))
    return v


def non_negative_float(text):
    """A finite number >= 0."""
    v = finite_float(text)
    if not v >= 0:
        raise argparse.ArgumentTypeError("expected a number >= 0, got %r" % (text,))
    return v


def fraction(text):
    """A number in [0, 1)."""
    v = finite_float(text)
    if not 0 <= v < 1:
        raise argparse.ArgumentTypeError("expected a number from 0 up to (not including) 1, got %r" % (text,))
    return v


def float_range(lo, hi, inclusive_hi=True):
    """A finite number in [lo, hi] (or [lo, hi) when not inclusive_hi)."""
    def parse(text):
        v = finite_float(text)
        if not (lo <= v <= hi if inclusive_hi else lo <= v < hi):
            raise argparse.ArgumentTypeError("expected a number from %g to %g, got %r" % (lo, hi, text))
        return v
    parse.__name__ = "number"
    return parse


def int_range(lo, hi=INT32_MAX):
    """An integer in [lo, hi] (by default at most 2^31 - 1: what the native side takes)."""
    def parse(text):
        try:
            v = int(str(text).strip(), 10)
        except (TypeError, ValueError):
            raise argparse.ArgumentTypeError("expected an integer, got %r" % (text,))
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError("expected an integer from %d to %d, got %r" % (lo, hi, text))
        return v
    parse.__name__ = "integer"
    return parse


positive_int = int_range(1)
non_negative_int = int_range(0)
seed = int_range(0, 2 ** 32 - 1)  # a seed >= 0 (native seeds are 32-bit unsigned)


def path(text):
    """A file name: any bytes the OS allows (non-UTF-8 names survive as surrogate escapes), not empty."""
    if not text:
        raise argparse.ArgumentTypeError("expected a file name, got an empty one")
    if "\0" in text:
        raise argparse.ArgumentTypeError("a file name cannot contain a NUL byte")
    return text


def file_stem(text):
    """A name for output files (NAME.glb, NAME_model.ply): not empty, no folder separator."""
    text = path(text)
    if "/" in text or text in (".", ".."):
        raise argparse.ArgumentTypeError("expected a plain name without '/', got %r" % text)
    return text


def shown(p):
    """A path for a message, printable whatever its bytes (surrogate escapes as \\xNN)."""
    p = os.fspath(p)
    if isinstance(p, bytes):
        return p.decode("utf-8", "backslashreplace")
    return p.encode("utf-8", "surrogateescape").decode("utf-8", "backslashreplace")


def positive_float_or_inf(text):
    """A number > 0; inf allowed (no limit), nan not."""
    v = _number(text)
    if not v > 0:  # nan fails too
        raise argparse.ArgumentTypeError("expected a number > 0 (or inf), got %r" % (text,))
    return v


def non_negative_or(auto):
    """A finite number >= 0, or exactly ``auto`` (the option's 'choose for me' value)."""
    def parse(text):
        v = finite_float(text)
        if not (v >= 0 or v == auto):
            raise argparse.ArgumentTypeError("expected a number >= 0 (or %g: automatic), got %r" % (auto, text))
        return v
    parse.__name__ = "number"
    return parse


def any_int(text):
    """Any 32-bit integer (the safety net for options declared with type=int)."""
    return int_range(-INT32_MAX - 1)(text)


def any_float(text):
    """Any number but nan (the safety net for options declared with type=float; inf allowed)."""
    v = _number(text)
    if math.isnan(v):
        raise argparse.ArgumentTypeError("expected a number, got %r" % (text,))
    return v


FILE_OPTIONS = {"reference", "visible", "scene", "annotations", "output", "poses", "planes"}


def harden(parser):
    """Replaces plain ``type=int``/``type=float`` in ``parser`` and its subparsers by any_int /
    any_float, so no command can take 2^31 or nan by accident (specific types stay); options
    naming a file (FILE_OPTIONS) without a type get ``path`` (an empty name is refused)."""
    for action in parser._actions:
        if action.type is int:
            action.type = any_int
        elif action.type is float:
            action.type = any_float
        elif action.type is None and action.option_strings and action.dest in FILE_OPTIONS and not action.choices \
                and action.nargs is None:
            action.type = path
        choices = getattr(action, "choices", None)
        if isinstance(choices, dict):  # subparsers
            for sub in choices.values():
                harden(sub)
    return parser


def positive_float_list(text):
    """Comma-separated numbers > 0, e.g. "2,4" (at least one)."""
    values = []
    for part in str(text).split(","):
        if part.strip():
            try:
                v = float(part)
            except ValueError:
                v = math.nan
            if not (math.isfinite(v) and v > 0):
                raise argparse.ArgumentTypeError("expected comma-separated numbers > 0, got %r" % (text,))
            values.append(v)
    if not values:
        raise argparse.ArgumentTypeError("expected at least one number, got %r" % (text,))
    return values
