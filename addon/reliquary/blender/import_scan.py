"""File > Import > Laser scan: reads natively on a worker thread, writes the full-resolution
cache, creates one preview object per scan (several files at once)."""
import os

import bpy
from bpy.props import CollectionProperty, IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from .jobs import JobOperator


def read_scans(paths, caps, offset, cache_dir, progress):
    """Worker: reads each scan (local to `offset`, or the first scan's own), writes its cache.

    Returns a list of dict(path, cloud, index, cache). Runs without bpy; on failure or cancel
    the caches written so far are removed.
    """
    from .. import cloud as cloud_io
    from ..pipeline import sub_progress

    clouds = []
    for i, path in enumerate(paths):
        lo, hi = i / len(paths), (i + 1) / len(paths)
        c = cloud_io.read(path, offset=None if offset is None else list(offset),
                          progress=sub_progress(progress, 0.7 * lo, 0.7 * hi))
        if len(c) == 0:
            raise ValueError("%s: no points in file" % path)
        if offset is None:
            offset = c.offset.copy()
        clouds.append(c)
    return write_scan_caches(clouds, paths, caps, cache_dir, sub_progress(progress, 0.7, 1.0))


def write_scan_caches(clouds, paths, caps, cache_dir, progress=None):
    """Worker: the full-resolution cache of each read scan, and its preview subsample.

    Returns a list of dict(path, cloud, index, cache, cap); on failure or cancel the caches
    written so far are removed."""
    from .. import cloud as cloud_io
    from ..pipeline import check_progress, sub_progress
    from ..preview import preview_indices
    from .cache import new_cache_files, unique_path

    out = []
    with new_cache_files() as written:
        for i, (c, path, cap) in enumerate(zip(clouds, paths, caps)):
            lo, hi = i / len(paths), (i + 1) / len(paths)
            name = os.path.splitext(os.path.basename(path))[0]
            cache = unique_path(cache_dir, name, taken=written)
            written.append(cache)
            cloud_io.write(cache, c, progress=sub_progress(progress, lo, hi))
            out.append(dict(path=os.path.abspath(path), cloud=c, index=preview_indices(len(c), cap), cache=cache, cap=cap))
            check_progress(progress, hi)
    return out


def add_scan_objects(context, results, names=None, collection=None):
    """Main thread: preview objects for read_scans() results; sets the scene offset if unset."""
    from .cache import scene_offset, set_scene_offset
    from .scene_cloud import create_preview_object

    scene = context.scene
    if scene_offset(scene) is None and results:
        set_scene_offset(scene, results[0]["cloud"].offset)
    objs = []
    for i, r in enumerate(results):
        name = names[i] if names else os.path.splitext(os.path.basename(r["path"]))[0]
        obj = create_preview_object(context, name, r["cloud"], r["path"], r["index"],
                                    collection=collection or scans_collection(context), cache=r["cache"])
        obj["reliquary_preview_cap"] = int(r.get("cap", len(r["index"])))
        scan_names = [s.get("name") or "" for s in r["cloud"].stations]
        if any(scan_names):  # E57 scans keep their names (index = the "station" attribute)
            obj["reliquary_scan_names"] = scan_names
        objs.append(obj)
    return objs


def scans_collection(context):
    from .scene_cloud import scene_collection

    return scene_collection(context, "Scans")


class RELIQUARY_OT_import_scan(JobOperator, bpy.types.Operator, ImportHelper):
    """Import one or several terrestrial laser scans as preview point clouds"""

    bl_idname = "reliquary.import_scan"
    bl_label = "Import Laser Scan"

    filter_glob: StringProperty(default="*.pts;*.ptx;*.xyz;*.txt;*.csv;*.ply;*.e57", options={"HIDDEN"})
    files: CollectionProperty(type=bpy.types.OperatorFileListElement, options={"HIDDEN", "SKIP_SAVE"})
    directory: StringProperty(subtype="DIR_PATH", options={"HIDDEN", "SKIP_SAVE"})
    preview_points: IntProperty(name="Preview points", default=2_000_000, min=1000, max=50_000_000,
                                description="Cap on the points shown in the scene per scan; the full cloud stays on disk")

    def _paths(self):
        names = [f.name for f in self.files if f.name]
        if names:
            base = self.directory or os.path.dirname(self.filepath)
            return [os.path.join(base, n) for n in names]
        return [self.filepath]

    def prepare(self, context):
        from .cache import cache_dir, scene_offset

        paths = self._paths()
        for p in paths:
            if not os.path.isfile(p):
                raise ValueError("no such file: %s" % p)
        caps = [self.preview_points] * len(paths)
        offset, directory = scene_offset(context.scene), cache_dir()
        work = lambda progress: read_scans(paths, caps, offset, directory, progress)
        return work, "Importing " + (os.path.basename(paths[0]) if len(paths) == 1 else "%d scans" % len(paths))

    def finish_job(self, context, results):
        objs = add_scan_objects(context, results)
        for o in context.selected_objects:
            o.select_set(False)
        for o in objs:
            o.select_set(True)
        context.view_layer.objects.active = objs[-1]
        total = sum(len(r["cloud"]) for r in results)
        shown = sum(len(r["index"]) for r in results)
        what = os.path.basename(results[0]["path"]) if len(results) == 1 else "%d scans" % len(results)
        self.report({"INFO"}, "Imported %d points (%d shown) from %s" % (total, shown, what))
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(RELIQUARY_OT_import_scan.bl_idname, text="Laser scan (.pts/.ptx/.xyz/.ply/.e57)")


classes = (RELIQUARY_OT_import_scan,)


def register_extra():
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister_extra():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
