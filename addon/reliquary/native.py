"""Lazy access to the compiled module, with a clear message when it is missing (bpy-free)."""
import importlib

from .errors import NativeModuleMissing
from .progress import deferred_interrupt

_module = None
_error = None


def load():
    """Returns reliquary._native, or raises NativeModuleMissing saying how to build it."""
    global _module, _error
    if _module is not None:
        return _module
    try:
        with deferred_interrupt():  # Ctrl-C inside numpy's C-API import prints a traceback
            _module = importlib.import_module(__package__ + "._native")
    except ImportError as exc:  # missing file, or built for another Python
        _error = str(exc)
        raise NativeModuleMissing(
            "Reliquary's native module is not built or does not load (" + _error + "). "
            "Run scripts/setup.sh to build it for /usr/bin/python3 (Python 3.11)."
        ) from exc
    return _module


def available():
    try:
        load()
        return True
    except NativeModuleMissing:
        return False


def missing_reason():
    """Why the native module cannot be used, or None when it loads."""
    try:
        load()
        return None
    except NativeModuleMissing as exc:
        return str(exc)
