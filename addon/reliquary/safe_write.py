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


RENAME_EXCHANGE = 2  # linux/fs.h


def exchange(a, b):
    """Swaps two paths (folders too) in one atomic step: Linux renameat2(RENAME_EXCHANGE) through
    ctypes. Returns False, changing nothing, where that is not available (another OS, an old
    kernel or C library, a file system without it); the caller then falls back to renames."""
    import ctypes
    import sys

    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
    except (OSError, AttributeError):
        return False
    renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    renameat2.restype = ctypes.c_int
    at_fdcwd = -100
    if renameat2(at_fdcwd, os.fsencode(_fspath(a)), at_fdcwd, os.fsencode(_fspath(b)), RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    import errno

    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), _fspath(a))


def replace_dir(tmp, final):
    """Puts the complete folder ``tmp`` in place of ``final`` (same parent folder). An existing
    ``final`` is swapped out in one step (``exchange``) and then removed, so a reader sees the old
    folder or the new one, never neither; without renameat2, two renames (``final`` is missing for
    an instant between them)."""
    import shutil

    tmp, final = _fspath(tmp), _fspath(final)
    if not os.path.lexists(final):
        os.rename(tmp, final)
        return
    if exchange(tmp, final):  # tmp now holds the old folder
        shutil.rmtree(tmp, ignore_errors=True)
        return
    old = tempfile.mkdtemp(prefix="." + os.path.basename(final) + ".old-", dir=os.path.dirname(final) or os.curdir)
    os.rename(final, os.path.join(old, "site"))
    os.rename(tmp, final)
    shutil.rmtree(old, ignore_errors=True)
