"""Cutting planes (paper Figs. 6, 7): plane objects whose world matrix is the plane.

Local z is the normal; the positive ("in" by default) side is where the arrow child points.
Moving or rotating the object moves the plane; the fit RMS is a custom property.
"""
import bpy
import numpy as np
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

from .jobs import Operator
from .props import METHOD_ITEMS

PLANES = "Cutting planes"
PLANE_MATERIAL = "Reliquary Cutting Plane"


def planes_collection(context):
    from .scene_cloud import scene_collection

    return scene_collection(context, PLANES)


def plane_objects(scene):
    return sorted((o for o in scene.objects if o.get("reliquary_plane")), key=lambda o: o.name)


def scene_centre_and_size(context):
    """World bounding-box centre and largest extent of the clouds (for orienting and sizing).

    From the preview vertices, not bound_box: that is not evaluated yet right after an import.
    """
    from .scene_cloud import preview_world_positions, scan_objects

    lo, hi = [], []
    for o in scan_objects(context.scene, kinds=("scan", "component")):
        if len(o.data.vertices) == 0:
            continue
        w = preview_world_positions(o)
        lo.append(w.min(axis=0))
        hi.append(w.max(axis=0))
    if not lo:
        return None, 1.0
    lo, hi = np.min(lo, axis=0), np.max(hi, axis=0)
    return (lo + hi) / 2, float(max(np.max(hi - lo), 1e-3))


def _material():
    mat = bpy.data.materials.get(PLANE_MATERIAL)
    if mat is None:
        mat = bpy.data.materials.new(PLANE_MATERIAL)
        mat.diffuse_color = (1.0, 0.8, 0.1, 0.25)
        mat.blend_method = "BLEND"
        mat.use_backface_culling = False
    return mat


def _plane_mesh(name, size):
    """One square (size x size) in local xy, drawn as an outline: the plane's place, not a grid
    over everything (overlay.py tints the side the active component keeps)."""
    mesh = bpy.data.meshes.new(name)
    h = size / 2
    mesh.from_pydata([(-h, -h, 0.0), (h, -h, 0.0), (h, h, 0.0), (-h, h, 0.0)], [], [(0, 1, 2, 3)])
    mesh.update()
    mesh.materials.append(_material())
    return mesh


def plane_size(points, scene_size):
    """Edge of a plane's square: its landmarks' spread plus a margin, at most the scene's size."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    spread = 2.0 * float(np.max(np.linalg.norm(p - p.mean(axis=0), axis=1))) if len(p) else scene_size
    return float(min(scene_size, max(0.5, spread + 0.5)))


def create_plane_object(context, name, matrix, size, props):
    """A plane object with world matrix `matrix` (rigid), a grid of `size`, and an arrow child."""
    from .scene_cloud import set_object_matrix

    obj = bpy.data.objects.new(name, _plane_mesh(name, size))
    obj["reliquary_plane"] = True
    for k, v in props.items():
        obj[k] = v
    obj.display_type = "WIRE"
    obj.show_in_front = True
    obj.color = (1.0, 0.8, 0.1, 1.0)
    planes_collection(context).objects.link(obj)
    set_object_matrix(obj, matrix)
    arrow = bpy.data.objects.new(name + ".in", None)
    arrow.empty_display_type = "SINGLE_ARROW"
    arrow.empty_display_size = 0.15 * size
    arrow["reliquary_plane_arrow"] = True
    arrow.parent = obj
    arrow.hide_select = True
    planes_collection(context).objects.link(arrow)
    return obj


def remove_plane_object(obj):
    for child in list(obj.children):
        bpy.data.objects.remove(child, do_unlink=True)
    mesh = obj.data
    bpy.data.objects.remove(obj, do_unlink=True)
    if mesh is not None and mesh.users == 0:
        bpy.data.meshes.remove(mesh)


def fit_group(context, group, method, flip=False):
    """Fits a plane to a landmark group (world positions); returns the fit dict (raises ValueError)."""
    from ..pipeline import fit_landmark_plane
    from .landmarks import landmark_objects

    context.view_layer.update()  # matrix_world of empties placed by scripts
    marks = landmark_objects(context.scene, group)
    if len(marks) < 3:
        raise ValueError("needs at least 3 landmarks, it has %d" % len(marks))
    pts = np.array([list(m.matrix_world.translation) for m in marks], dtype=np.float64)
    centre, _ = scene_centre_and_size(context)
    return fit_landmark_plane(pts, method, towards=centre, flip=flip), len(marks)


def make_landmark_plane(context, group, method, flip=False, matrix=None):
    """Creates or refits the plane object of a landmark group; returns (object, fit)."""
    from .landmarks import landmark_objects

    fit, count = fit_group(context, group, method, flip)
    _, size = scene_centre_and_size(context)
    size = plane_size([list(m.matrix_world.translation) for m in landmark_objects(context.scene, group)], size)
    existing = [o for o in plane_objects(context.scene) if o.get("reliquary_landmarks") == group
                and not o.get("reliquary_offset_of")]
    props = {"reliquary_landmarks": group, "reliquary_method": method, "reliquary_rms": float(fit["rms"]),
             "reliquary_landmark_count": count, "reliquary_flip": bool(flip)}
    m = fit["matrix"] if matrix is None else matrix
    if existing:
        from .scene_cloud import set_object_matrix

        obj = existing[0]
        for k, v in props.items():
            obj[k] = v
        set_object_matrix(obj, m)
    else:
        obj = create_plane_object(context, group, m, size, props)
    return obj, fit


def make_offset_plane(context, source, distance, name=None, matrix=None):
    from ..pipeline import offset_matrix
    from .scene_cloud import object_matrix

    src_m = object_matrix(source)
    # rigid part only: the source may have been scaled in the UI
    size = max(source.dimensions[0], source.dimensions[1]) or scene_centre_and_size(context)[1]
    m = offset_matrix(_rigid(src_m), distance) if matrix is None else matrix
    name = name or "%s%+.2f" % (source.name, distance)
    return create_plane_object(context, name, m, size, {
        "reliquary_offset_of": source.name, "reliquary_offset_distance": float(distance),
        "reliquary_rms": float(source.get("reliquary_rms", 0.0))})


def _rigid(m):
    from ..pipeline import plane_matrix, plane_of_matrix

    q, n = plane_of_matrix(m)
    return plane_matrix(q, n)


class RELIQUARY_OT_plane_from_landmarks(Operator, bpy.types.Operator):
    """Fit a cutting plane to the landmarks of a plane group (least squares); shows the RMS"""

    bl_idname = "reliquary.plane_from_landmarks"
    bl_label = "Plane from Landmarks"

    group: StringProperty(name="Plane", description="Landmark group; empty: the scene's current one")
    method: EnumProperty(items=(("SCENE", "Scene setting", ""),) + METHOD_ITEMS, name="Fit", default="SCENE")
    flip: BoolProperty(name="Flip", default=False, description="Point the normal away from the scans' centre")

    needs_native = True

    def run(self, context):
        settings = context.scene.reliquary
        group = self.group or settings.landmark_group
        method = settings.fit_method if self.method == "SCENE" else self.method
        try:
            obj, fit = make_landmark_plane(context, group, method, self.flip)
        except ValueError as exc:
            raise ValueError("plane %r: %s" % (group, exc)) from exc
        self.report({"INFO"}, "Plane %s: RMS %.4f m over %d landmarks (%s)" % (
            obj.name, fit["rms"], obj["reliquary_landmark_count"], method))


class RELIQUARY_OT_offset_plane(Operator, bpy.types.Operator):
    """Make a parallel copy of the active cutting plane, moved along its normal"""

    bl_idname = "reliquary.offset_plane"
    bl_label = "Offset Plane"

    plane: StringProperty(name="Plane", description="Plane object; empty: the active object")
    distance: FloatProperty(name="Distance", default=0.1, subtype="DISTANCE", unit="LENGTH")
    name: StringProperty(name="Name", default="")

    def invoke(self, context, event):
        self.distance = context.scene.reliquary.offset_distance
        return self.execute(context)

    def run(self, context):
        src = bpy.data.objects.get(self.plane) if self.plane else context.active_object
        if src is None or not src.get("reliquary_plane"):
            raise ValueError("offset: choose a cutting plane object")
        obj = make_offset_plane(context, src, self.distance, self.name or None)
        for o in context.selected_objects:
            o.select_set(False)
        obj.select_set(True)
        context.view_layer.objects.active = obj


class RELIQUARY_OT_flip_plane(Operator, bpy.types.Operator):
    """Turn the active cutting plane over: its normal (the positive side) points the other way"""

    bl_idname = "reliquary.flip_plane"
    bl_label = "Flip Plane"

    plane: StringProperty(name="Plane")

    def run(self, context):
        from .scene_cloud import object_matrix, set_object_matrix

        obj = bpy.data.objects.get(self.plane) if self.plane else context.active_object
        if obj is None or not obj.get("reliquary_plane"):
            raise ValueError("flip: choose a cutting plane object")
        set_object_matrix(obj, object_matrix(obj) @ np.diag([1.0, -1.0, -1.0, 1.0]))
        if "reliquary_flip" in obj:
            obj["reliquary_flip"] = not obj["reliquary_flip"]


classes = (RELIQUARY_OT_plane_from_landmarks, RELIQUARY_OT_offset_plane, RELIQUARY_OT_flip_plane)
