"""Full-resolution cache files: binary PLY beside the .blend (never in Blender data).

An unsaved .blend keeps its caches in a temporary folder; saving moves them into
`<blend folder>/<blend name>_reliquary/`. A Save As shares the caches with the file it was saved
from: each .blend has its own folder, but the files in it are hard links to the same data (no
second copy on disk; deleting one file's folder leaves the other's intact); where the file
system cannot link, or the scene's "Copy caches" (pack_caches) is on, they are copied. Objects
store the absolute path in `reliquary_cache` and the content's SHA-1 in `reliquary_cache_hash`;
on load, a cache that moved with its .blend folder is found again by name, one elsewhere beside
the .blend by its content hash; a cache that is nowhere is reported (`missing_caches`) with the
way back: re-import the scan from its source, or segment again.
"""
import contextlib
import hashlib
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


def reimport_hint(obj):
    """How to get a missing cache back, in words."""
    if obj.get("reliquary_kind") == "scan" and obj.get("reliquary_source"):
        return "re-import it from %s (Scans panel: Re-import)" % obj["reliquary_source"]
    return "segment again (Components panel: Segment)"


def cache_path(obj):
    path = obj.get("reliquary_cache")
    if not path:
        raise ValueError("%s has no full-resolution cache (reliquary_cache)" % obj.name)
    path = bpy.path.abspath(path)
    if not os.path.isfile(path):
        raise ValueError("%s: cache file %s is missing; %s" % (obj.name, path, reimport_hint(obj)))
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


_hashes = {}  # (path, size, mtime) -> hex SHA-1


def content_hash(path):
    """SHA-1 of a file's bytes (memoised per file version)."""
    st = os.stat(path)
    key = (os.path.normpath(path), st.st_size, st.st_mtime_ns)
    h = _hashes.get(key)
    if h is None:
        sha = hashlib.sha1()
        with open(path, "rb") as f:
            for block in iter(lambda: f.read(1 << 22), b""):
                sha.update(block)
        h = _hashes[key] = sha.hexdigest()
    return h


def share_file(src, dst, copy=False):
    """dst becomes the same data as src: a hard link (no second copy on disk) unless `copy` or the
    file system cannot link, then a copy. Returns "linked" or "copied"."""
    if not copy:
        try:
            os.link(src, dst)
            return "linked"
        except OSError:  # another file system, FAT, no permission
            pass
    shutil.copy2(src, dst)
    return "copied"


def find_by_hash(digest, size, folders):
    """A .ply in `folders` with this content (size checked first, then the hash), or None."""
    for folder in folders:
        if not os.path.isdir(folder):
            continue
        for f in sorted(os.listdir(folder)):
            p = os.path.join(folder, f)
            if f.endswith(".ply") and os.path.isfile(p) and os.path.getsize(p) == size and content_hash(p) == digest:
                return p
    return None


def missing_caches(scene=None):
    """The objects of the scene whose cache file is missing (path not found on disk)."""
    objs = scene.objects if scene is not None else bpy.data.objects
    return [o for o in objs if o.get("reliquary_cache") and not os.path.isfile(bpy.path.abspath(o["reliquary_cache"]))]


_resaving = False


def adopt_caches(blend_path, pack=None):
    """Moves (temp) or shares (another .blend's: hard links; copies when `pack`, default the
    scene's pack_caches setting, or when linking fails) caches into blend_path's cache folder.

    Returns True when an object's cache path changed. Nothing is deleted here: an undo after
    the save may bring back objects whose caches were replaced (see remove_stale_caches).
    """
    target = blend_cache_dir(blend_path)
    if not target:
        return False
    if pack is None:
        scene = bpy.context.scene
        pack = bool(scene is not None and getattr(scene, "reliquary", None) is not None and scene.reliquary.pack_caches)
    os.makedirs(target, exist_ok=True)
    tmp = os.path.normpath(temp_cache_dir())
    referenced, changed = set(), False
    for obj in _cache_objects():
        src = os.path.normpath(bpy.path.abspath(obj["reliquary_cache"]))
        if os.path.dirname(src) == os.path.normpath(target):
            referenced.add(src)
            if "reliquary_cache_hash" not in obj and os.path.isfile(src):  # found again by content if moved
                obj["reliquary_cache_hash"] = content_hash(src)
                obj["reliquary_cache_size"] = os.path.getsize(src)
            continue
        if not os.path.isfile(src):
            continue
        digest = content_hash(src)
        dst = os.path.join(target, os.path.basename(src))
        if os.path.exists(dst) and not (os.path.getsize(dst) == os.path.getsize(src) and content_hash(dst) == digest):
            dst = unique_path(target, os.path.splitext(os.path.basename(src))[0])
        if os.path.exists(dst):
            pass  # the same content is there already (an earlier Save As of the same scene)
        elif os.path.dirname(src) == tmp:
            shutil.move(src, dst)
        else:  # another .blend's cache: shared, not duplicated (unless the user asks for copies)
            share_file(src, dst, copy=pack)
        obj["reliquary_cache"] = dst
        obj["reliquary_cache_hash"] = digest
        obj["reliquary_cache_size"] = os.path.getsize(dst)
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


def relink_caches():
    """Points objects whose cache path is gone at the file beside this .blend: by name in its cache
    folder, else by content hash in any `*_reliquary` folder beside it. Returns the objects still
    missing their cache."""
    here = blend_cache_dir()
    if not here:
        return missing_caches()
    base = os.path.dirname(here)
    siblings = [here] + [os.path.join(base, d) for d in sorted(os.listdir(base))
                         if d.endswith("_reliquary") and os.path.join(base, d) != here]
    for obj in _cache_objects():
        path = bpy.path.abspath(obj["reliquary_cache"])
        if os.path.isfile(path):
            continue
        moved = os.path.join(here, os.path.basename(path))
        if os.path.isfile(moved):
            obj["reliquary_cache"] = moved
            continue
        digest = obj.get("reliquary_cache_hash")
        size = obj.get("reliquary_cache_size")
        if digest:
            found = find_by_hash(digest, size, siblings) if size else None
            if found is None:  # no size recorded: every same-named file is a candidate
                found = next((p for p in (os.path.join(d, os.path.basename(path)) for d in siblings)
                              if os.path.isfile(p) and content_hash(p) == digest), None)
            if found is not None:
                obj["reliquary_cache"] = found
    return missing_caches()


@bpy.app.handlers.persistent
def _on_load_post(*_args):
    missing = relink_caches()
    for obj in missing:
        print("Reliquary: %s: cache file %s is missing; %s" % (obj.name, obj["reliquary_cache"], reimport_hint(obj)))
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


def reimport_cache(context, obj):
    """Reads a scan's source file again into a new cache (local to the scene offset); returns its path."""
    from .. import cloud as cloud_io

    source = obj.get("reliquary_source")
    if obj.get("reliquary_kind") != "scan" or not source:
        raise ValueError("%s: not a scan with a source file; %s" % (obj.name, reimport_hint(obj)))
    if not os.path.isfile(source):
        raise ValueError("%s: the source %s is missing too; import the scan again from where it is now" % (
            obj.name, source))
    offset = scene_offset(context.scene)
    c = cloud_io.read(source, offset=None if offset is None else list(offset))
    if "reliquary_points" in obj and len(c) != int(obj["reliquary_points"]):
        raise ValueError("%s: %s has %d points now, the scan had %d; import it again" % (
            obj.name, source, len(c), int(obj["reliquary_points"])))
    path = unique_path(cache_dir(), os.path.splitext(os.path.basename(obj["reliquary_cache"]))[0])
    cloud_io.write(path, c)
    obj["reliquary_cache"] = path
    for k in ("reliquary_cache_hash", "reliquary_cache_size"):
        if k in obj:
            del obj[k]
    clear_memory()
    return path


class RELIQUARY_OT_reimport_cache(bpy.types.Operator):
    """Read a scan's source file again into a new full-resolution cache (when its cache file is missing)"""

    bl_idname = "reliquary.reimport_cache"
    bl_label = "Re-import"
    bl_options = {"REGISTER", "UNDO"}

    name: bpy.props.StringProperty(name="Scan", description="Scan object; empty: every scan missing its cache")

    def execute(self, context):
        objs = [bpy.data.objects.get(self.name)] if self.name else [
            o for o in missing_caches(context.scene) if o.get("reliquary_kind") == "scan"]
        if not objs or objs[0] is None:
            self.report({"ERROR"}, "re-import: no such scan")
            return {"CANCELLED"}
        try:
            for o in objs:
                reimport_cache(context, o)
        except (ValueError, OSError) as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        self.report({"INFO"}, "Re-imported %d scan(s)" % len(objs))
        return {"FINISHED"}


classes = (RELIQUARY_OT_reimport_cache,)
