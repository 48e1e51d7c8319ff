"""Finishing (Workflow II): merge the component meshes and inserts into one model, simplify it for
the web (native quadric edge collapse, reconstruction.simplify), export it as .glb with vertex
colours (Blender's glTF exporter), and add a walkthrough camera at eye height inside the space.
"""
import math
import os

import bpy
import numpy as np
from bpy.props import FloatProperty, IntProperty, StringProperty

from .jobs import ModalJobMixin
from .meshes import (MODEL, _check_native, create_mesh_object, object_mesh, objects_of, remove_objects,
                     run_job)

EYE_HEIGHT = 1.6
CAMERA_NAME = "Walkthrough"


def model_object(scene, web=True):
    """The web model when there is one (and web is True), else the merged model, else None."""
    kinds = ("web", "model") if web else ("model",)
    for kind in kinds:
        objs = objects_of(scene, (kind,))
        if objs:
            return objs[0]
    return None


# --- merge --------------------------------------------------------------------------------------

def merge_pieces(scene):
    """The objects that make the model: every component mesh and insert, in a stable order."""
    return objects_of(scene, ("mesh",)) + objects_of(scene, ("insert",))


def merge_work(meshes, weld):
    def work(progress):
        from .. import reconstruction

        return reconstruction.merge(meshes, weld_distance=weld, progress=progress)
    return work


def apply_merge(context, mesh, pieces):
    remove_objects(objects_of(context.scene, ("model", "web")))
    obj = create_mesh_object(context, "Model", mesh, MODEL, "model")
    obj["reliquary_pieces"] = [p.name for p in pieces]
    for p in pieces:
        p.hide_set(True)
    for o in context.scene.objects:
        if o.get("reliquary_kind") in ("box_face", "hole_outline"):
            o.hide_set(True)
    return obj


class RELIQUARY_OT_merge(bpy.types.Operator, ModalJobMixin):
    """Join the component meshes and inserts into one model, welding along the seams (worker thread; Esc cancels)"""

    bl_idname = "reliquary.merge"
    bl_label = "Merge"
    bl_options = {"REGISTER", "UNDO"}

    weld: FloatProperty(name="Weld", default=-1.0, description="Weld distance (m; 0 automatic, -1 the scene setting)")
    cancel_after: FloatProperty(default=-1.0, options={"HIDDEN", "SKIP_SAVE"})

    def execute(self, context):
        if not _check_native(self):
            return {"CANCELLED"}
        pieces = merge_pieces(context.scene)
        if not pieces:
            self.report({"ERROR"}, "merge: no component meshes yet (run Reconstruct first)")
            return {"CANCELLED"}
        weld = self.weld if self.weld >= 0 else context.scene.reliquary.finish.weld
        self._pieces = [p.name for p in pieces]
        try:
            meshes = [object_mesh(p) for p in pieces]
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        return run_job(self, context, merge_work(meshes, weld), "Merging %d pieces" % len(pieces))

    def modal(self, context, event):
        return ModalJobMixin.modal(self, context, event)

    def finish_job(self, context, mesh):
        pieces = [bpy.data.objects[n] for n in self._pieces if n in bpy.data.objects]
        apply_merge(context, mesh, pieces)
        r = mesh.report
        self.report({"INFO"}, "Merged %d pieces: %d triangles, %d vertices welded, %d non-manifold edges" % (
            len(pieces), len(mesh.faces), r.get("welded_vertices", 0), r.get("nonmanifold_edges", 0)))
        return {"FINISHED"}


# --- simplify -----------------------------------------------------------------------------------

def simplify_work(mesh, target_faces):
    def work(progress):
        from .. import reconstruction

        return reconstruction.simplify(mesh, target_faces, progress=progress)
    return work


def apply_simplify(context, obj, mesh):
    """The simplified mesh as the web model `<obj>-web`, beside obj (hidden), sharing its material.
    Checks first, then builds the new object, and only then replaces the old one: a failure
    leaves the scene as it was."""
    if obj.name not in context.view_layer.objects:
        raise ValueError("simplify: the model %r is not in the view layer (excluded collection?)" % obj.name)
    old = objects_of(context.scene, ("web",))
    web = create_mesh_object(context, obj.name + "-web", mesh, MODEL, "web")
    try:
        if obj.data.materials:  # the model's colour material (create_mesh_object gave it the same one)
            web.data.materials.clear()
            web.data.materials.append(obj.data.materials[0])
        web["reliquary_ratio"] = mesh.report["ratio"]
        for coll in obj.users_collection:
            if web.name not in coll.objects:
                coll.objects.link(web)
        obj.hide_set(True)
    except BaseException:
        remove_objects([web])
        raise
    remove_objects(old)
    web.name = obj.name + "-web"  # the old one held the name until now
    web.data.name = web.name
    return web


def simplify(context, obj, target_faces):
    """Synchronously: the web model of obj reduced to target_faces (quadric edge collapse)."""
    if target_faces <= 0:
        raise ValueError("simplify: set a target triangle count above 0")
    return apply_simplify(context, obj, simplify_work(object_mesh(obj), target_faces)(None))


class RELIQUARY_OT_simplify(bpy.types.Operator, ModalJobMixin):
    """Reduce a copy of the merged model to a target triangle count for the web (quadric edge collapse; colours kept; the original stays, hidden; worker thread, Esc cancels)"""

    bl_idname = "reliquary.simplify"
    bl_label = "Simplify for Web"
    bl_options = {"REGISTER", "UNDO"}

    faces: IntProperty(name="Triangles", default=-1, description="Target triangles (-1: the scene setting)")
    cancel_after: FloatProperty(default=-1.0, options={"HIDDEN", "SKIP_SAVE"})

    def execute(self, context):
        if not _check_native(self):
            return {"CANCELLED"}
        model = model_object(context.scene, web=False)
        if model is None:
            self.report({"ERROR"}, "simplify: merge the model first")
            return {"CANCELLED"}
        target = self.faces if self.faces >= 0 else context.scene.reliquary.finish.simplify_faces
        if target <= 0:
            self.report({"ERROR"}, "simplify: set a target triangle count above 0")
            return {"CANCELLED"}
        self._model = model.name
        try:
            mesh = object_mesh(model)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        return run_job(self, context, simplify_work(mesh, target), "Simplifying to %d triangles" % target)

    def modal(self, context, event):
        return ModalJobMixin.modal(self, context, event)

    def finish_job(self, context, mesh):
        model = bpy.data.objects.get(self._model)
        if model is None:
            self.report({"ERROR"}, "simplify: the model was removed meanwhile")
            return {"CANCELLED"}
        try:
            web = apply_simplify(context, model, mesh)
        except (ValueError, RuntimeError) as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        r = mesh.report
        note = "" if r["reached_target"] else " (no collapse left above the target)"
        if r["nonmanifold_faces_dropped"]:
            note += "; %d folded triangles dropped" % r["nonmanifold_faces_dropped"]
        self.report({"INFO"}, "Web model: %d -> %d triangles%s" % (r["faces_in"], len(web.data.polygons), note))
        return {"FINISHED"}


# --- export -------------------------------------------------------------------------------------

def export_glb(context, obj, path):
    """obj alone through Blender's glTF exporter as .glb, with its vertex colours."""
    path = os.path.abspath(bpy.path.abspath(path))
    if not path.lower().endswith(".glb"):
        path += ".glb"
    os.makedirs(os.path.dirname(path), exist_ok=True)
    view_layer = context.view_layer
    selected = [o for o in view_layer.objects if o.select_get()]
    active, hidden = view_layer.objects.active, obj.hide_get()
    try:
        obj.hide_set(False)
        for o in selected:
            o.select_set(False)
        obj.select_set(True)
        view_layer.objects.active = obj
        r = bpy.ops.export_scene.gltf(filepath=path, export_format="GLB", use_selection=True, export_colors=True,
                                      export_materials="EXPORT", export_cameras=False, export_lights=False,
                                      export_apply=True, export_yup=True)
    finally:
        obj.select_set(False)
        for o in selected:
            o.select_set(True)
        view_layer.objects.active = active
        obj.hide_set(hidden)
    if r != {"FINISHED"} or not os.path.isfile(path):
        raise RuntimeError("export: the glTF exporter did not write %s" % path)
    return path


def glb_summary(path):
    """What a .glb holds, read from its JSON chunk (bpy-free): meshes, triangles, COLOR_0 present."""
    import json
    import struct

    with open(path, "rb") as f:
        magic, _version, _length = struct.unpack("<4sII", f.read(12))
        if magic != b"glTF":
            raise ValueError("%s: not a binary glTF file" % path)
        chunk_length, chunk_type = struct.unpack("<II", f.read(8))
        doc = json.loads(f.read(chunk_length))
    accessors = doc.get("accessors", [])
    triangles, color = 0, True
    prims = [p for m in doc.get("meshes", []) for p in m.get("primitives", [])]
    for p in prims:
        if "indices" in p:
            triangles += accessors[p["indices"]]["count"] // 3
        color = color and "COLOR_0" in p.get("attributes", {})
    return dict(meshes=len(doc.get("meshes", [])), primitives=len(prims), triangles=triangles,
                color_0=bool(prims) and color, materials=len(doc.get("materials", [])))


class RELIQUARY_OT_export_web(bpy.types.Operator):
    """Export the web model (or the merged model) as .glb with vertex colours, through Blender's glTF exporter"""

    bl_idname = "reliquary.export_web"
    bl_label = "Export Web Model"

    filepath: StringProperty(name="File", subtype="FILE_PATH", default="", description="Empty: the scene setting")

    def execute(self, context):
        obj = model_object(context.scene)
        if obj is None:
            self.report({"ERROR"}, "export: merge the model first")
            return {"CANCELLED"}
        path = self.filepath or context.scene.reliquary.finish.glb_path
        if path.startswith("//") and not bpy.data.filepath:
            self.report({"ERROR"}, "export: save the .blend first, or give an absolute path")
            return {"CANCELLED"}
        try:
            path = export_glb(context, obj, path)
        except (RuntimeError, OSError, ValueError) as exc:
            self.report({"ERROR"}, "export: %s" % exc)
            return {"CANCELLED"}
        self.report({"INFO"}, "Exported %s (%d triangles) to %s" % (obj.name, len(obj.data.polygons), path))
        return {"FINISHED"}


# --- walkthrough camera -------------------------------------------------------------------------

def walkthrough_view(vertices, faces, eye_height=EYE_HEIGHT, bin_size=0.05):
    """Where to stand and look (bpy-free): on the floor, the model's lowest large horizontal region.

    Returns dict(location (3,), direction (3,) unit horizontal, floor_z, floor_min (2,), floor_max (2,)):
    the floor face nearest the centre of the floor's bounding box, eye_height above it, looking
    along the floor's longest horizontal axis (towards the farther end).
    """
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        raise ValueError("camera: the model has no triangles")
    tri = v[f]
    n = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    area2 = np.linalg.norm(n, axis=1)
    ok = area2 > 0
    horizontal = ok & (np.abs(n[:, 2]) > 0.9 * np.where(ok, area2, 1.0))
    if not horizontal.any():
        raise ValueError("camera: the model has no horizontal surface to stand on")
    cz = tri[:, :, 2].mean(axis=1)
    area = area2 / 2
    z, a = cz[horizontal], area[horizontal]
    lo = z.min()
    bins = np.floor((z - lo) / bin_size).astype(np.int64)
    per_bin = np.bincount(bins, weights=a)
    floor_bin = int(np.flatnonzero(per_bin >= 0.3 * per_bin.max())[0])
    on_floor = np.abs(bins - floor_bin) <= 1
    idx = np.flatnonzero(horizontal)[on_floor]
    centres = tri[idx].mean(axis=1)
    w = area[idx]
    order = np.argsort(centres[:, 2])
    cw = np.cumsum(w[order])
    floor_z = float(centres[order[np.searchsorted(cw, cw[-1] / 2)], 2])
    xy = centres[:, :2]
    fmin, fmax = xy.min(axis=0), xy.max(axis=0)
    mid = (fmin + fmax) / 2
    stand = xy[np.argmin(np.linalg.norm(xy - mid, axis=1))]  # on the floor, not inside a box in the middle
    mean = np.average(xy, axis=0, weights=w)
    cov = np.cov((xy - mean).T, aweights=w)
    evals, evecs = np.linalg.eigh(cov)
    d = evecs[:, np.argmax(evals)]
    ahead = (xy - stand) @ d
    if ahead.max() < -ahead.min():
        d = -d
    direction = np.array([d[0], d[1], 0.0])
    return dict(location=np.array([stand[0], stand[1], floor_z + eye_height]), direction=direction / np.linalg.norm(direction),
                floor_z=floor_z, floor_min=fmin, floor_max=fmax)


def add_camera(context, view, lens=24.0):
    """The walkthrough camera (replacing an earlier one), set as the scene camera."""
    from .scene_cloud import scene_collection

    old = bpy.data.objects.get(CAMERA_NAME)
    if old is not None and old.get("reliquary_kind") == "camera":
        data = old.data
        bpy.data.objects.remove(old, do_unlink=True)
        if data is not None and data.users == 0:
            bpy.data.cameras.remove(data)
    cam = bpy.data.cameras.new(CAMERA_NAME)
    cam.lens = lens
    cam.clip_start = 0.05
    cam.clip_end = 200.0
    obj = bpy.data.objects.new(CAMERA_NAME, cam)
    obj["reliquary_kind"] = "camera"
    obj["reliquary_floor_z"] = float(view["floor_z"])
    d = view["direction"]
    obj.location = [float(x) for x in view["location"]]
    obj.rotation_euler = (math.pi / 2, 0.0, math.atan2(d[1], d[0]) - math.pi / 2)
    scene_collection(context, MODEL).objects.link(obj)
    context.scene.camera = obj
    return obj


class RELIQUARY_OT_add_camera(bpy.types.Operator):
    """Add a camera at eye height on the model's floor, looking along the room; then View > Navigation > Walk"""

    bl_idname = "reliquary.add_camera"
    bl_label = "Add Walkthrough Camera"
    bl_options = {"REGISTER", "UNDO"}

    eye_height: FloatProperty(name="Eye height", default=EYE_HEIGHT, min=0.1, subtype="DISTANCE", unit="LENGTH")
    lens: FloatProperty(name="Lens", default=24.0, min=8.0, max=200.0)
    look_through: bpy.props.BoolProperty(name="Look through", default=True,
                                         description="Switch the 3D views to the new camera")

    def execute(self, context):
        obj = model_object(context.scene)
        if obj is None:
            pieces = objects_of(context.scene, ("mesh",))
            obj = pieces[0] if len(pieces) == 1 else None
        if obj is None:
            self.report({"ERROR"}, "camera: merge the model first")
            return {"CANCELLED"}
        try:
            m = object_mesh(obj)
            view = walkthrough_view(m.vertices, m.faces, eye_height=self.eye_height)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        add_camera(context, view, lens=self.lens)
        if self.look_through and context.window_manager is not None:
            for window in context.window_manager.windows:
                for area in window.screen.areas:
                    if area.type == "VIEW_3D":
                        area.spaces.active.region_3d.view_perspective = "CAMERA"
                        area.spaces.active.clip_start = 0.05
        loc = view["location"]
        self.report({"INFO"}, "Camera at %.2f %.2f %.2f (floor z %.2f); Shift+` (View > Navigation > Walk) to walk" % (
            loc[0], loc[1], loc[2], view["floor_z"]))
        return {"FINISHED"}


classes = (RELIQUARY_OT_merge, RELIQUARY_OT_simplify, RELIQUARY_OT_export_web, RELIQUARY_OT_add_camera)
