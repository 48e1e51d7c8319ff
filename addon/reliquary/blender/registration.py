"""Register scans (issue 16): target-less registration of the scan objects, set on their transforms.

Each scan object is one scan (its full-resolution cache, data coordinates local to the scene
offset). The first run needs no poses; once any scan has a transform, a rerun starts from the
current transforms and only refines (mode "auto"). The reference keeps its transform; every
registered scan gets reference_matrix @ matrix. Scans that could not be registered keep theirs and
are named in the report. The bundle (links: RMS, overlap, status) is stored on the scene as JSON
and listed in the Scans panel; the project file stores the poses as the objects' matrices.
"""
import json

import bpy
from bpy.props import EnumProperty, FloatProperty, IntProperty

from .jobs import ModalJobMixin, run_sync

RESULT_KEY = "reliquary_registration"


def _work(paths, names, offset, matrices, reference, refine, voxel):
    def work(progress):
        import numpy as np

        from .. import registration as reg
        from ..pipeline import sub_progress
        from .cache import read_full

        scans = []
        for i, (p, name) in enumerate(zip(paths, names)):
            c = read_full(p, offset)
            if len(c) == 0:
                raise ValueError("%s: the scan is empty" % name)
            origin = np.round(c.positions.astype(np.float64).mean(axis=0), 1)
            local = (c.positions - origin.astype(np.float32)).astype(np.float32)
            view = None
            if c.stations and c.stations[0].get("position") is not None:
                off = c.offset if c.offset is not None else np.zeros(3)
                view = np.asarray(c.stations[0]["position"], np.float64) - off - origin
            scans.append(reg.Scan(p, 0, name, c, local, origin, np.eye(4), view))
            if progress is not None and progress(0.2 * (i + 1) / len(paths)) is False:
                from ..errors import Cancelled
                raise Cancelled("cancelled")
        options = {}
        if voxel > 0:
            options = {"fine_voxel": voxel, "overlap_distance": 2.5 * voxel}
        return reg.register(scans, reference=reference, initial_poses=matrices if refine else None,
                            options=options, progress=sub_progress(progress, 0.2, 1.0))
    return work


class RELIQUARY_OT_register_scans(bpy.types.Operator, ModalJobMixin):
    """Register the scans into one frame from their overlap alone (no targets); sets each scan's transform"""

    bl_idname = "reliquary.register_scans"
    bl_label = "Register Scans"
    bl_options = {"REGISTER", "UNDO"}

    mode: EnumProperty(items=(("auto", "Auto", "Refine from the current transforms when any scan has one, "
                                               "else register from scratch"),
                              ("global", "From scratch", "Ignore the current transforms"),
                              ("refine", "Refine", "Start from the current transforms, only refine")),
                       name="Mode", default="auto")
    reference: IntProperty(name="Reference", default=0, min=0,
                           description="Scan (in the panel's order) whose transform is kept")
    voxel: FloatProperty(name="Voxel", default=0.0, min=0.0, subtype="DISTANCE",
                         description="Fine voxel of the final ICP (0: the library default, 2 cm)")
    cancel_after: FloatProperty(default=-1.0, options={"HIDDEN", "SKIP_SAVE"})

    def execute(self, context):
        import numpy as np

        from .. import native
        from .cache import cache_path, scene_offset
        from .scene_cloud import object_matrix, scan_objects

        reason = native.missing_reason()
        if reason:
            self.report({"ERROR"}, reason)
            return {"CANCELLED"}
        scans = scan_objects(context.scene)
        if len(scans) < 2:
            self.report({"ERROR"}, "register: import at least 2 scans (have %d)" % len(scans))
            return {"CANCELLED"}
        if self.reference >= len(scans):
            self.report({"ERROR"}, "register: reference %d, but there are %d scans" % (self.reference, len(scans)))
            return {"CANCELLED"}
        try:
            paths = [cache_path(o) for o in scans]
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        matrices = [object_matrix(o) for o in scans]
        refine = self.mode == "refine" or (
            self.mode == "auto" and any(not np.allclose(m, np.eye(4)) for m in matrices))
        self._names = [o.name for o in scans]
        self._reference_matrix = matrices[self.reference]
        self._refine = refine
        work = _work(paths, self._names, scene_offset(context.scene), matrices, self.reference, refine, self.voxel)
        label = "Registering %d scans" % len(scans)
        if context.window is not None and not bpy.app.background:
            return self.start_job(context, work, label)
        return run_sync(self, context, work, label)

    def modal(self, context, event):
        return ModalJobMixin.modal(self, context, event)

    def finish_job(self, context, result):
        import numpy as np

        from .. import registration as reg
        from .scene_cloud import set_object_matrix

        # matrices map each scan's data into the reference's data: the reference keeps its transform.
        base = self._reference_matrix
        missing = []
        for name, s in zip(self._names, result["scans"]):
            if s["registered"]:
                set_object_matrix(bpy.data.objects[name], base @ np.asarray(s["matrix"]))
            else:
                missing.append(name)
        doc = reg.poses_document(result)
        context.scene[RESULT_KEY] = json.dumps({"names": self._names, "links": doc["links"],
                                                "scans": [{k: s[k] for k in ("name", "registered", "rms", "overlap")}
                                                          for s in doc["scans"]]})
        used = sum(1 for l in result["links"] if l["used"])
        if missing:
            self.report({"WARNING"}, "Registered %d of %d scans (%d links used); not registered: %s" % (
                len(self._names) - len(missing), len(self._names), used, ", ".join(missing)))
        else:
            self.report({"INFO"}, "Registered %d scans (%d links used)" % (len(self._names), used))
        return {"FINISHED"}


def stored_result(scene):
    """The last registration's bundle (dict) or None."""
    text = scene.get(RESULT_KEY)
    if not text:
        return None
    try:
        return json.loads(text)
    except ValueError:
        return None


def draw_panel(layout, context):
    """The Scans panel's registration part: the button and the links list."""
    col = layout.column(align=True)
    col.operator(RELIQUARY_OT_register_scans.bl_idname, icon="SNAP_ON", text="Register Scans")
    res = stored_result(context.scene)
    if not res:
        return
    box = layout.box()
    names = res.get("names", [])
    shown = 0
    for link in res.get("links", []):
        if link["status"] == "no match" and not link["inliers"]:
            continue
        a = names[link["a"]] if link["a"] < len(names) else str(link["a"])
        b = names[link["b"]] if link["b"] < len(names) else str(link["b"])
        box.label(text="%s - %s: %.1f mm, %d%% %s" % (a, b, 1000 * link["rms"], 100 * link["overlap"], link["status"]),
                  icon="CHECKMARK" if link["used"] else "X")
        shown += 1
    if not shown:
        box.label(text="No link between the scans", icon="ERROR")
    for s in res.get("scans", []):
        if not s["registered"]:
            box.label(text="%s: not registered" % s["name"], icon="ERROR")


classes = (RELIQUARY_OT_register_scans,)
