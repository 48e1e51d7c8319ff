"""Pose (paper Fig. 4): upright from the scan's own vertical, or PCA, set on the objects' transforms only.

The work is reliquary.pose (bpy-free): "upright" levels the scans from the stations' poses or the
horizontal surfaces, then turns about z; "PCA" is the paper's frame and warns when it tilts the
scan's vertical. The panel shows the pose really applied (pose.describe)."""
import bpy
from bpy.props import EnumProperty

from .jobs import JobOperator


def _work(paths, matrices, offset, mode):
    def work(progress):
        from ..pipeline import sub_progress
        from ..pose import pose_matrices
        from .cache import read_full

        clouds = []
        for i, p in enumerate(paths):
            clouds.append(read_full(p, offset))
            if progress is not None and progress(0.5 * (i + 1) / len(paths)) is False:
                from ..errors import Cancelled
                raise Cancelled("cancelled")
        return pose_matrices(clouds, matrices, mode=mode, progress=sub_progress(progress, 0.5, 1.0))
    return work


class RELIQUARY_OT_align(JobOperator, bpy.types.Operator):
    """Align the scans: upright (level from the scan's own vertical, turn about z) or PCA; the data is not rewritten"""

    bl_idname = "reliquary.align"
    bl_label = "Align Scans"
    bl_options = {"REGISTER", "UNDO"}

    mode: EnumProperty(items=(("pca", "PCA", "Largest eigenvector = x, smallest = z (warns when it tilts the "
                                             "scan's vertical)"),
                              ("upright", "Upright", "Level from the scan's own vertical (station poses, else the "
                                                     "floor and other horizontal surfaces); turn about z only")),
                       name="Mode", default="upright")

    def prepare(self, context):
        from .cache import cache_path, scene_offset
        from .scene_cloud import object_matrix, scan_objects

        scans = scan_objects(context.scene)
        if not scans:
            raise ValueError("align: import a scan first")
        paths = [cache_path(o) for o in scans]
        self._names = [o.name for o in scans]
        work = _work(paths, [object_matrix(o) for o in scans], scene_offset(context.scene), self.mode)
        return work, "Aligning (%s)" % self.mode

    def finish_job(self, context, result):
        import numpy as np

        from .scene_cloud import object_matrix, set_object_matrix

        from ..pose import describe

        matrices, frame = result
        delta = np.asarray(frame["matrix"], dtype=np.float64)
        # landmarks and planes were placed on the data: they move with it
        for obj in context.scene.objects:
            if obj.parent is None and (obj.get("reliquary_landmark_group") or obj.get("reliquary_plane")):
                set_object_matrix(obj, delta @ object_matrix(obj))
        for name, m in zip(self._names, matrices):
            set_object_matrix(bpy.data.objects[name], m)
        context.scene.reliquary.pose = self.mode
        context.scene.reliquary.pose_applied = describe(frame)
        ev = np.asarray(frame["eigenvalues"])
        self.report({"INFO"}, "Aligned %d scan(s): %s; eigenvalues %s" % (
            len(matrices), describe(frame), ", ".join("%.3g" % v for v in ev)))
        if frame.get("warning"):
            self.report({"WARNING"}, frame["warning"])
        return {"FINISHED"}


class RELIQUARY_OT_reset_pose(bpy.types.Operator):
    """Put the scans back at their imported pose (identity transform)"""

    bl_idname = "reliquary.reset_pose"
    bl_label = "Reset Pose"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        import numpy as np

        from .scene_cloud import object_matrix, scan_objects, set_object_matrix

        scans = scan_objects(context.scene)
        if not scans:
            self.report({"ERROR"}, "no scans")
            return {"CANCELLED"}
        inv = np.linalg.inv(object_matrix(scans[0]))
        for obj in context.scene.objects:
            if obj.parent is None and (obj.get("reliquary_landmark_group") or obj.get("reliquary_plane")):
                set_object_matrix(obj, inv @ object_matrix(obj))
        for o in scans:
            set_object_matrix(o, np.eye(4))
        context.scene.reliquary.pose = "none"
        context.scene.reliquary.pose_applied = ""
        return {"FINISHED"}


classes = (RELIQUARY_OT_align, RELIQUARY_OT_reset_pose)
