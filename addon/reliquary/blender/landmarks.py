"""Landmarks (paper Fig. 12): empties snapped to full-resolution scan points, one group per plane.

Picking: the preview point nearest the mouse ray (front-most in a small cone), then the nearest
point of the full-resolution cloud (native PointIndex on the cache). The modal tool and the
scriptable operator (ray or screen position + view matrices) share `place_landmark()`.
"""
import bpy
import numpy as np
from bpy.props import FloatVectorProperty, IntVectorProperty, StringProperty

from .jobs import Operator, require_native
from .objects import first_free_name
from .viewport import View3DTool

LANDMARKS = "Landmarks"


def landmarks_collection(context):
    from .scene_cloud import scene_collection

    return scene_collection(context, LANDMARKS)


def group_collection(context, group, create=True):
    """The child collection of "Landmarks" holding one plane's landmarks."""
    parent = landmarks_collection(context)
    for c in parent.children:
        if c.get("reliquary_landmark_group") == group:
            return c
    if not create:
        return None
    coll = bpy.data.collections.new("LM " + group)
    coll["reliquary_landmark_group"] = group
    parent.children.link(coll)
    return coll


def landmark_objects(scene, group=None):
    objs = [o for o in scene.objects if o.type == "EMPTY" and o.get("reliquary_landmark_group")
            and (group is None or o["reliquary_landmark_group"] == group)]
    return sorted(objs, key=lambda o: o.name)


def landmark_groups(scene):
    """group -> list of landmark empties (sorted by name), in order of first appearance."""
    out = {}
    for o in landmark_objects(scene):
        out.setdefault(o["reliquary_landmark_group"], []).append(o)
    return out


def pickable_objects(context):
    from .scene_cloud import scan_objects

    return [o for o in scan_objects(context.scene, kinds=("scan", "component")) if o.visible_get()]


def pick(context, origin, direction, tolerance):
    """(object, clicked world point) front-most over all visible clouds, or (None, None)."""
    from ..pipeline import ray_pick
    from .scene_cloud import preview_world_positions

    best, best_t = (None, None), np.inf
    d = np.asarray(direction, dtype=np.float64)
    d = d / np.linalg.norm(d)
    for obj in pickable_objects(context):
        pts = preview_world_positions(obj)
        i = ray_pick(pts, origin, d, tolerance)
        if i is None:
            continue
        t = float(np.dot(pts[i] - np.asarray(origin), d))
        if t < best_t:
            # the preview hit gives the depth; the clicked spot is on the ray at that depth, and
            # the full-resolution point nearest to it is usually not a preview point
            best, best_t = (obj, np.asarray(origin, dtype=np.float64) + t * d), t
    return best


def snap(context, obj, world_point):
    """World position of the full-resolution point of obj's cloud nearest world_point."""
    from ..pipeline import snap_to_cloud, transform_points
    from .cache import cache_path, point_index, scene_offset
    from .scene_cloud import object_matrix

    index, cloud = point_index(cache_path(obj), scene_offset(context.scene))
    m = object_matrix(obj)
    i, _ = snap_to_cloud(index, world_point, m)
    return transform_points(cloud.positions[i:i + 1], m)[0]


def _next_number(scene, group):
    """1 + the highest lmNN number in the group (a deleted landmark's name is never reused twice)."""
    return 1 + max((_number(o) for o in landmark_objects(scene, group)), default=0)


def new_landmark(context, group, location, snapped_to=None):
    coll = group_collection(context, group)
    n = _next_number(context.scene, group)
    empty = bpy.data.objects.new("%s.lm%02d" % (group, n), None)
    empty.empty_display_type = "SPHERE"
    empty.empty_display_size = 0.03  # the GPU overlay (landmark_draw.py) draws it large, in front
    empty.location = [float(v) for v in location]
    empty["reliquary_landmark_group"] = group
    if snapped_to is not None:
        empty["reliquary_snapped_to"] = snapped_to
    coll.objects.link(empty)
    return empty


def place_landmark(context, origin, direction, group=None):
    """Picks along a world ray and adds a snapped landmark; returns the empty or raises ValueError.

    The empty's "reliquary_warning" holds why the click looks wrong (landmark_check: snapped far
    from the ray hit, or far from the plane of the group's others); absent when it looks right."""
    from ..landmark_check import check_landmark

    settings = context.scene.reliquary
    group = group or settings.landmark_group
    if not group:
        raise ValueError("choose a plane (landmark group) name first")
    obj, hit = pick(context, origin, direction, settings.pick_tolerance)
    if obj is None:
        raise ValueError("no scan point under the mouse (within %.2f°)" % np.degrees(settings.pick_tolerance))
    point = snap(context, obj, hit)
    earlier = [o for o in landmark_objects(context.scene, group)
               if not o.get("reliquary_warning")]  # a flagged one (not yet kept or dropped) defines no plane
    check = check_landmark(point, hit, [list(o.matrix_world.translation) for o in earlier],
                           settings.landmark_warn_distance)
    empty = new_landmark(context, group, point, snapped_to=obj.name)
    if check["warnings"]:
        flag(empty, "; ".join(check["warnings"]),
             max(d for d in (check["ray_gap"], check["plane_distance"]) if d is not None))
    if check["suspect"] is not None:  # the new one agrees with the rest: an earlier click was off
        from ..landmark_check import plane_of

        odd = earlier[check["suspect"]]
        rest = [list(o.matrix_world.translation) for o in earlier if o != odd] + [list(point)]
        c, n, _ = plane_of(rest)
        d = float(abs(np.dot(np.array(odd.matrix_world.translation) - c, n)))
        flag(odd, "%.2f m off the plane of the other %d landmarks" % (d, len(rest)), d)
        empty["reliquary_flagged_other"] = odd.name
    return empty


def flag(obj, warning, distance):
    obj["reliquary_warning"] = warning
    obj["reliquary_warning_distance"] = float(distance)


def remove_landmark(context, name=None, group=None):
    """Deletes a landmark empty (default: the last one of the group); returns its name or None."""
    scene = context.scene
    if name:
        obj = scene.objects.get(name)
        if obj is None or not obj.get("reliquary_landmark_group"):
            return None
    else:
        marks = landmark_objects(scene, group or scene.reliquary.landmark_group)
        if not marks:
            return None
        obj = max(marks, key=lambda o: (_number(o), o.name))
    removed = obj.name
    bpy.data.objects.remove(obj, do_unlink=True)
    return removed


def _number(obj):
    tail = obj.name.rsplit(".lm", 1)[-1][:2]
    return int(tail) if tail.isdigit() else 0


def _report_placed(op, empty):
    warning = empty.get("reliquary_warning")
    other = empty.get("reliquary_flagged_other")
    if other and other in bpy.data.objects:
        op.report({"WARNING"}, "Landmark %s agrees with the rest; the earlier %s does not: %s. Keep or drop it "
                               "in the Landmarks panel" % (empty.name, other, bpy.data.objects[other].get(
                                   "reliquary_warning", "")))
    elif warning:
        op.report({"WARNING"}, "Landmark %s: %s. Keep it, or drop it: Backspace / Ctrl+Z (in the tool) "
                               "or the ✕ in the Landmarks panel" % (empty.name, warning))
    else:
        op.report({"INFO"}, "Landmark %s at %.3f %.3f %.3f" % ((empty.name,) + tuple(empty.location)))


class RELIQUARY_OT_add_landmark(Operator, bpy.types.Operator):
    """Add a landmark where a ray (or a screen position seen through view matrices) meets the scan"""

    bl_idname = "reliquary.add_landmark"
    bl_label = "Add Landmark"

    group: StringProperty(name="Plane", description="Landmark group; empty: the scene's current one")
    origin: FloatVectorProperty(name="Ray origin", size=3)
    direction: FloatVectorProperty(name="Ray direction", size=3)
    screen: FloatVectorProperty(name="Screen position", size=2, description="Pixel (x, y) in the region")
    region_size: IntVectorProperty(name="Region size", size=2, default=(0, 0))
    view_matrix: FloatVectorProperty(size=16, description="World to camera, row-major")
    projection_matrix: FloatVectorProperty(size=16, description="Camera to clip, row-major")

    needs_native = True

    def run(self, context):
        from ..pipeline import screen_ray

        try:
            if self.region_size[0] > 0:
                origin, direction = screen_ray(self.screen[0], self.screen[1], self.region_size[0],
                                               self.region_size[1],
                                               np.reshape(self.view_matrix, (4, 4)),
                                               np.reshape(self.projection_matrix, (4, 4)))
            else:
                origin, direction = np.asarray(self.origin), np.asarray(self.direction)
                if np.linalg.norm(direction) == 0:
                    raise ValueError("give a ray direction or a screen position with view matrices")
            empty = place_landmark(context, origin, direction, self.group or None)
        except np.linalg.LinAlgError as exc:  # e.g. singular view matrices: refused like a ValueError
            raise ValueError(str(exc)) from exc
        _report_placed(self, empty)


class RELIQUARY_OT_place_landmarks(View3DTool, bpy.types.Operator):
    """Click on the cloud to place landmarks for the current plane (Backspace or Ctrl+Z: undo the last; right-click or Esc: done)"""

    bl_idname = "reliquary.place_landmarks"
    bl_label = "Place Landmarks"


    def invoke(self, context, event):
        try:
            require_native()
            if not pickable_objects(context):
                raise ValueError("import a scan first")
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        self._added = []  # names placed in this session, for Backspace / Ctrl+Z
        self._warm_indices(context)
        self._header(context)
        context.window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _warm_indices(self, context):
        """Full-resolution indices for snapping, built while the user aims the first click."""
        from .cache import cache_path, scene_offset, warm_point_indices

        paths = []
        for obj in pickable_objects(context):
            try:
                paths.append(cache_path(obj))
            except ValueError:
                pass
        warm_point_indices(paths, scene_offset(context.scene))

    def _header(self, context, note=""):
        for area in context.window.screen.areas:  # the panel's list and the outliner count the same now
            area.tag_redraw()
        group = context.scene.reliquary.landmark_group
        n = len(landmark_objects(context.scene, group))  # the same count as the panel's list
        context.area.header_text_set("Landmarks for '%s': %d — click on the cloud; Backspace / Ctrl+Z: undo the "
                                     "last; right-click / Esc / Enter: done%s" % (group, n, note))

    def modal(self, context, event):
        from bpy_extras import view3d_utils

        if event.type in {"RIGHTMOUSE", "ESC", "RET"} and event.value == "PRESS":
            context.area.header_text_set(None)
            return {"FINISHED"} if self._added else {"CANCELLED"}
        if event.value == "PRESS" and (event.type in {"BACK_SPACE", "DEL"} or (event.type == "Z" and event.ctrl)):
            while self._added and self._added[-1] not in context.scene.objects:
                self._added.pop()  # deleted meanwhile by other means
            if not self._added:
                self.report({"INFO"}, "No landmark of this session left to undo")
                return {"RUNNING_MODAL"}
            name = remove_landmark(context, self._added.pop())
            self.report({"INFO"}, "Dropped landmark %s" % name)
            self._header(context, " (dropped %s)" % name)
            return {"RUNNING_MODAL"}
        if event.type == "LEFTMOUSE" and event.value == "PRESS":
            region, rv3d = context.region, context.region_data
            if region is None or rv3d is None or region.type != "WINDOW":
                return {"PASS_THROUGH"}
            xy = (event.mouse_region_x, event.mouse_region_y)
            origin = np.array(view3d_utils.region_2d_to_origin_3d(region, rv3d, xy))
            direction = np.array(view3d_utils.region_2d_to_vector_3d(region, rv3d, xy))
            try:
                empty = place_landmark(context, origin, direction)
            except Exception as exc:  # never into Blender
                self.report({"WARNING"}, str(exc))
                return {"RUNNING_MODAL"}
            self._added.append(empty.name)
            _report_placed(self, empty)
            self._header(context, " — last one looks wrong: %s" % empty["reliquary_warning"]
                         if empty.get("reliquary_warning") else "")
            return {"RUNNING_MODAL"}
        return {"PASS_THROUGH"}  # navigation keeps working


class RELIQUARY_OT_snap_landmarks(Operator, bpy.types.Operator):
    """Move landmarks (the selected ones, or all) onto the nearest full-resolution scan point"""

    bl_idname = "reliquary.snap_landmarks"
    bl_label = "Snap Landmarks"

    needs_native = True

    def run(self, context):
        marks = [o for o in landmark_objects(context.scene) if o.select_get()] or landmark_objects(context.scene)
        clouds = pickable_objects(context)
        if not marks or not clouds:
            raise ValueError("snap: need landmarks and a visible scan")
        moved = 0.0
        for m in marks:
            p = np.array(m.matrix_world.translation)
            best = min((snap(context, c, p) for c in clouds), key=lambda q: np.linalg.norm(q - p))
            moved = max(moved, float(np.linalg.norm(best - p)))
            m.matrix_world.translation = [float(v) for v in best]
        self.report({"INFO"}, "Snapped %d landmark(s); largest move %.4f m" % (len(marks), moved))


class RELIQUARY_OT_remove_landmark(Operator, bpy.types.Operator):
    """Delete a landmark (default: the last one of the current plane); with Keep, keep a flagged one and clear its warning"""

    bl_idname = "reliquary.remove_landmark"
    bl_label = "Remove Landmark"

    name: StringProperty(name="Landmark", description="Landmark empty; empty: the current plane's last")
    group: StringProperty(name="Plane", description="Landmark group; empty: the scene's current one")
    keep: bpy.props.BoolProperty(name="Keep", default=False,
                                 description="Keep the landmark: clear its warning (far from its ray hit or plane)")

    def run(self, context):
        if self.keep:
            obj = context.scene.objects.get(self.name)
            if obj is None or "reliquary_warning" not in obj:
                return {"CANCELLED"}
            for k in ("reliquary_warning", "reliquary_warning_distance"):
                if k in obj:
                    del obj[k]
            return None
        removed = remove_landmark(context, self.name or None, self.group or None)
        if removed is None:
            raise ValueError("remove: no such landmark")
        self.report({"INFO"}, "Removed landmark %s" % removed)


class RELIQUARY_OT_new_landmark_group(Operator, bpy.types.Operator):
    """Start landmarks for a new cutting plane"""

    bl_idname = "reliquary.new_landmark_group"
    bl_label = "New Plane Group"

    name: StringProperty(name="Name", default="")

    def run(self, context):
        groups = set(landmark_groups(context.scene)) | {
            c["reliquary_landmark_group"] for c in landmarks_collection(context).children}
        name = self.name or first_free_name("plane", groups)
        group_collection(context, name)
        context.scene.reliquary.landmark_group = name


classes = (RELIQUARY_OT_add_landmark, RELIQUARY_OT_place_landmarks, RELIQUARY_OT_snap_landmarks,
           RELIQUARY_OT_remove_landmark, RELIQUARY_OT_new_landmark_group)
