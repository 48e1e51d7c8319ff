"""Full-resolution cache files: binary PLY beside the .blend (never in Blender data).

An unsaved .blend keeps its caches in a temporary folder; saving moves them into
`<blend folder>/<blend name>_reliquary/` (a save-as to another folder copies them, so the old
file keeps working). Objects store the absolute path in `reliquary_cache`; on load, a cache that
moved with its .blend folder is found again.
"""
import contextlib
import os
import re
import shutil
import tempfile
import threading

import bpy
import numpy as np

_indices = {}  # (path, mtime) -> native PointIndex over the cache's local positions
_clouds = {}   # (path, mtime, offset) -> PointCloud (the last few, for repeated clicks)
_building = {}  # key -> Lock held while that index is being built
_lock = threading.Lock()


def blend_cache_dir(filepath=None):
    filepath = bpy.data.filepath if filepath is None else filepath
    if not filepath:
        return None
    stem = os.path.splitext(os.path.basename(filepath))[0]
    return os.path.join(os.path.dirname(os.path.abspath(filepath)), stem + "_reliquary")


def temp_cache_dir():
    return os.path.join(tempfile.gettempdir(), "reliquary-cache-%d" % os.getpid())


def cache_dir():
    """Where new cache files go now (created on demand)."""
    d = blend_cache_dir() or temp_cache_dir()
    os.makedirs(d, exist_ok=True)
    return d


def safe_name(name):
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name).strip("._") or "cloud"


def unique_path(directory, name, taken=()):
    base = os.path.join(directory, safe_name(name))
    path, i = base + ".ply", 1
    while os.path.exists(path) or path in taken:
        i += 1
        path = "%s-%d.ply" % (base, i)
    return path


@contextlib.contextmanager
def new_cache_files():
    """Yields the list a worker adds each cache path to before writing it; a failure or cancel
    inside the block removes them all, so no half-made set of caches is left behind."""
    written = []
    try:
        yield written
    except BaseException:
        for p in written:
            if os.path.exists(p):
                os.remove(p)
        raise


def scene_offset(scene):
    off = scene.get("reliquary_offset")
    return None if off is None else np.array(list(off), dtype=np.float64)


def set_scene_offset(scene, offset):
    scene["reliquary_offset"] = [float(v) for v in offset]


def cache_path(obj):
    path = obj.get("reliquary_cache")
    if not path:
        raise ValueError("%s has no full-resolution cache (reliquary_cache)" % obj.name)
    path = bpy.path.abspath(path)
    if not os.path.isfile(path):
        raise ValueError("%s: cache file %s is missing" % (obj.name, path))
    return path


def read_full(path, offset):
    """The full-resolution cloud of a cache file, positions local to the scene offset."""
    from .. import cloud as cloud_io

    key = (path, os.path.getmtime(path), None if offset is None else tuple(offset))
    with _lock:
        hit = _clouds.get(key)
    if hit is not None:
        return hit
    c = cloud_io.read(path, offset=None if offset is None else list(offset))
    with _lock:
        if len(_clouds) >= 2:
            _clouds.clear()
        _clouds[key] = c
    return c


def point_index(path, offset):
    """A native PointIndex over a cache's local positions (built once per file version).

    Thread-safe: a caller asking while another thread builds the same index waits for it
    instead of building it twice (see warm_point_indices).
    """
    from .. import native

    key = (path, os.path.getmtime(path), None if offset is None else tuple(offset))
    with _lock:
        hit = _indices.get(key)
        if hit is not None:
            return hit
        building = _building.setdefault(key, threading.Lock())
    with building:
        with _lock:
            hit = _indices.get(key)
        if hit is not None:
            return hit
        c = read_full(path, offset)
        index = native.load().PointIndex(np.ascontiguousarray(c.positions, dtype=np.float32))
        with _lock:
            _indices[key] = (index, c)
            _building.pop(key, None)
    return index, c


def warm_point_indices(paths, offset):
    """Builds the indices of `paths` on a daemon thread (the GIL is released while the native
    index builds), so the first landmark click does not freeze the UI. Returns the thread."""
    def work():
        for p in paths:
            try:
                point_index(p, offset)
            except Exception:  # a missing or broken cache is reported when it is clicked
                pass
    t = threading.Thread(target=work, daemon=True)
    t.start()
    return t


def clear_memory():
    with _lock:
        _indices.clear()
        _clouds.clear()


def _cache_objects():
    return [o for o in bpy.data.objects if o.get("reliquary_cache")]


_resaving = False


def adopt_caches(blend_path):
    """Moves (temp) or copies (another .blend's) caches into blend_path's cache folder.

    Returns True when an object's cache path changed. Nothing is deleted here: an undo after
    the save may bring back objects whose caches were replaced (see remove_stale_caches).
    """
    target = blend_cache_dir(blend_path)
    if not target:
        return False
    os.makedirs(target, exist_ok=True)
    tmp = os.path.normpath(temp_cache_dir())
    referenced, changed = set(), False
    for obj in _cache_objects():
        src = os.path.normpath(bpy.path.abspath(obj["reliquary_cache"]))
        if os.path.dirname(src) == os.path.normpath(target):
            referenced.add(src)
            continue
        if not os.path.isfile(src):
            continue
        dst = os.path.join(target, os.path.basename(src))
        if os.path.exists(dst):
            dst = unique_path(target, os.path.splitext(os.path.basename(src))[0])
        if os.path.dirname(src) == tmp:
            shutil.move(src, dst)
        else:
            shutil.copy2(src, dst)
        obj["reliquary_cache"] = dst
        referenced.add(os.path.normpath(dst))
        changed = True
    if changed:
        clear_memory()
    return changed


def remove_stale_caches(blend_path):
    """Deletes the .ply caches in blend_path's folder that no object references and that are
    older than the .blend: results replaced before its last save. Called on load, when the undo
    history is empty; newer files are kept (an autosave or a crashed session may use them).
    Returns the removed paths.
    """
    folder = blend_cache_dir(blend_path)
    if not folder or not os.path.isdir(folder) or not os.path.isfile(blend_path):
        return []
    saved = os.path.getmtime(blend_path)
    referenced = {os.path.normpath(bpy.path.abspath(o["reliquary_cache"])) for o in _cache_objects()}
    removed = []
    for f in os.listdir(folder):
        p = os.path.normpath(os.path.join(folder, f))
        if f.endswith(".ply") and p not in referenced and os.path.getmtime(p) < saved:
            os.remove(p)
            removed.append(p)
    return removed


@bpy.app.handlers.persistent
def _on_save_pre(*args):
    # Blender 4.x passes the target path: adopt before writing, no second save needed
    if args and isinstance(args[0], str) and args[0]:
        adopt_caches(args[0])


@bpy.app.handlers.persistent
def _on_save_post(*args):
    global _resaving
    if _resaving or (args and isinstance(args[0], str) and args[0]):
        return
    # Blender 3.x: the target is known only now; the file on disk has the old paths, so save again
    if adopt_caches(bpy.data.filepath):
        _resaving = True
        try:
            bpy.ops.wm.save_mainfile(filepath=bpy.data.filepath)
        finally:
            _resaving = False


@bpy.app.handlers.persistent
def _on_load_post(*_args):
    here = blend_cache_dir()
    for obj in _cache_objects():
        path = bpy.path.abspath(obj["reliquary_cache"])
        if os.path.isfile(path) or not here:
            continue
        moved = os.path.join(here, os.path.basename(path))
        if os.path.isfile(moved):
            obj["reliquary_cache"] = moved
    clear_memory()
    if bpy.data.filepath:
        remove_stale_caches(bpy.data.filepath)


def register_extra():
    bpy.app.handlers.save_pre.append(_on_save_pre)
    bpy.app.handlers.save_post.append(_on_save_post)
    bpy.app.handlers.load_post.append(_on_load_post)


def unregister_extra():
    for handlers, f in ((bpy.app.handlers.save_pre, _on_save_pre), (bpy.app.handlers.save_post, _on_save_post),
                        (bpy.app.handlers.load_post, _on_load_post)):
        if f in handlers:
            handlers.remove(f)


classes = ()
