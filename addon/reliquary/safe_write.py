"""Atomic writes for the Python side (bpy-free): nothing half-written under a final name.

``with safe_write.path(final) as tmp:`` yields a temporary path in the same folder as ``final``;
when the block ends normally the file is renamed onto ``final`` (atomic on one file system), and
when it raises (an error, KeyboardInterrupt, cancellation) the temporary file is removed and
``final`` is left as it was. The native writers are atomic on their own (detail/atomic_file.h);
this is for JSON, reports, caches and anything else Python writes.
"""
import contextlib
import json
import math
import os
import tempfile


def _fspath(path):
    return os.fspath(path)


@contextlib.contextmanager
def path(final, suffix=None):
    """Yields a temporary path beside ``final`` (same extension unless ``suffix`` is given)."""
    final = _fspath(final)
    folder = os.path.dirname(final) or os.curdir
    base = os.path.basename(final)
    if not base:
        raise ValueError("%s: not a file name" % final)
    if os.path.isdir(final):
        raise IsADirectoryError("%s: is a folder, expected a file name" % final)
    if suffix is None:
        suffix = os.path.splitext(base)[1]  # native writers pick the format by extension
    fd, tmp = tempfile.mkstemp(prefix="." + base + ".", suffix=".part" + suffix, dir=folder)
    os.close(fd)
    try:
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(tmp, 0o666 & ~mask)
        yield tmp
        os.replace(tmp, final)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def open_text(final, encoding="utf-8"):
    """Like ``open(final, "w")``, but atomic (see ``path``)."""
    with path(final) as tmp:
        with open(tmp, "w", encoding=encoding) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())


def finite_json(value):
    """``value`` with every non-finite float replaced by None (JSON has no NaN or inf)."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [finite_json(v) for v in value]
    try:  # numpy scalars and arrays, without importing numpy here
        tolist = value.tolist
    except AttributeError:
        return value
    return finite_json(tolist())


def dumps(value, **kwargs):
    """``json.dumps`` that never writes NaN/Infinity (they become null)."""
    return json.dumps(finite_json(value), allow_nan=False, **kwargs)


def write_json(final, value, **kwargs):
    """Writes ``value`` as JSON atomically (NaN/inf as null)."""
    text = dumps(value, **kwargs)
    with open_text(final) as f:
        f.write(text)
        f.write("\n")


def same_file(a, b):
    """True when ``a`` and ``b`` name the same existing file."""
    try:
        return os.path.samefile(_fspath(a), _fspath(b))
    except OSError:
        return False
