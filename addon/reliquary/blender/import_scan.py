"""File > Import > Laser scan: reads natively on a worker thread, creates a preview object."""
import os

import bpy
from bpy.props import IntProperty, StringProperty
from bpy_extras.io_utils import ImportHelper

from .jobs import ModalJobMixin


def _read_and_pick(path, cap, progress):
    from .. import cloud as cloud_io
    from ..preview import preview_indices

    cloud = cloud_io.read(path, progress=progress)
    if len(cloud) == 0:
        raise ValueError("%s: no points in file" % path)
    return cloud, preview_indices(len(cloud), cap)


class RELIQUARY_OT_import_scan(bpy.types.Operator, ImportHelper, ModalJobMixin):
    """Import a terrestrial laser scan as a preview point cloud"""

    bl_idname = "reliquary.import_scan"
    bl_label = "Import Laser Scan"
    bl_options = {"REGISTER", "UNDO"}

    filter_glob: StringProperty(default="*.pts;*.ptx;*.xyz;*.txt;*.csv;*.ply", options={"HIDDEN"})
    preview_points: IntProperty(name="Preview points", default=2_000_000, min=1000, max=50_000_000,
                                description="Cap on the points shown in the scene; the full cloud stays on disk")

    def _check(self):
        from .. import native

        reason = native.missing_reason()
        if reason:
            self.report({"ERROR"}, reason)
            return False
        if not os.path.isfile(self.filepath):
            self.report({"ERROR"}, "no such file: %s" % self.filepath)
            return False
        return True

    def execute(self, context):
        if not self._check():
            return {"CANCELLED"}
        if context.window is not None and not bpy.app.background:
            path, cap = self.filepath, self.preview_points
            return self.start_job(context, lambda progress: _read_and_pick(path, cap, progress),
                                  "Importing " + os.path.basename(path))
        try:  # synchronous: background mode and scripts
            result = _read_and_pick(self.filepath, self.preview_points, None)
        except Exception as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        return self.finish_job(context, result)

    def modal(self, context, event):
        return ModalJobMixin.modal(self, context, event)

    def finish_job(self, context, result):
        from .scene_cloud import create_preview_object

        cloud, index = result
        name = os.path.splitext(os.path.basename(self.filepath))[0]
        obj = create_preview_object(context, name, cloud, os.path.abspath(self.filepath), index)
        for o in context.selected_objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj
        self.report({"INFO"}, "Imported %d points (%d shown) from %s" % (
            len(cloud), len(index), os.path.basename(self.filepath)))
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(RELIQUARY_OT_import_scan.bl_idname, text="Laser scan (.pts/.ptx/.xyz/.ply)")


classes = (RELIQUARY_OT_import_scan,)


def register_extra():
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)


def unregister_extra():
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
