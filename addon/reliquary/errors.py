"""Exceptions shared by the native module and the Python layers (bpy-free)."""


class Cancelled(RuntimeError):
    """A long operation was cancelled (a progress callback returned False, Esc, or Ctrl-C)."""


class NativeModuleMissing(ImportError):
    """The compiled module reliquary._native is not built or does not load."""
