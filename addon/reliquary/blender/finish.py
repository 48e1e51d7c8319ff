"""Finishing (Workflow II): merge the component meshes and inserts into one model, simplify it for
the web (native quadric edge collapse, reconstruction.simplify), export it as .glb with vertex
colours (Blender's glTF exporter), and add a walkthrough camera at eye height inside the space.
"""
import math
import os

import bpy
from bpy.props import FloatProperty, IntProperty, StringProperty

from .jobs import JobOperator, Operator
from .objects import MODEL, create_mesh_object, object_mesh, objects_of, remove_objects

from ..walkthrough import EYE_HEIGHT, walkthrough_view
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

MODEL_INSERTS = "model"  # the component name of the seams step's inserts (they belong to the model)


def merge_pieces(scene):
    """The objects that make the model: every component mesh and insert, in a stable order (not the
    previous merge's own seams inserts: the seams step makes them anew)."""
    return objects_of(scene, ("mesh",)) + [o for o in objects_of(scene, ("insert",))
                                           if o.get("reliquary_component") != MODEL_INSERTS]


def seams_project(settings):
    """The project's "seams" settings and "openings" as the scene keeps them (what the seams step reads)."""
    import json

    fin = settings.finish
    out = {"seams": dict(json.loads(fin.seams_settings or "{}"), enabled=bool(fin.seams))}
    if fin.openings:
        out["openings"] = json.loads(fin.openings)
    return out


class CachedPart:
    """A component's full-resolution points for the seams step, read when it gets to them, one
    component at a time (the step's station views are built part by part)."""

    def __init__(self, path, count, offset):
        self.path, self.count, self.offset = path, int(count), offset

    def __len__(self):
        return self.count

    def load(self):
        from .cache import read_full

        return read_full(self.path, self.offset)


def seam_parts(scene):
    """Main thread: {component: CachedPart} of every segmented component and the remainder."""
    from .cache import cache_path, scene_offset
    from .objects import component_object

    settings, offset = scene.reliquary, scene_offset(scene)
    counts = {c.name: c.points for c in settings.components}
    counts[settings.remainder_name] = settings.remainder_points
    parts = {}
    for name, count in counts.items():
        obj = component_object(scene, name)
        if obj is not None and count > 0:
            try:
                parts[name] = CachedPart(cache_path(obj), count, offset)
            except ValueError as exc:
                raise ValueError("close seams: %s (or turn Close seams and holes off)" % exc) from None
    if not parts:
        raise ValueError("close seams: no component points (run Segment), or turn Close seams off")
    return parts


def merge_work(meshes, weld, seams=None):
    """Worker: the merged Mesh and the seams step's inserts [(kind, key, Mesh)]; seams = (project
    part {"seams", "openings"}, {component: points}) or None (weld only)."""
    def work(progress):
        from .. import reconstruction, workflow
        from ..pipeline import sub_progress

        model = reconstruction.merge(meshes, weld_distance=weld, progress=sub_progress(progress, 0.0, 0.3 if seams else 1.0))
        if seams is None:
            return model, []
        closed, inserts, _ = workflow.seams(model, seams[0], seams[1], sub_progress(progress, 0.3, 1.0))
        return closed, inserts  # closed.report["seams"]: what was bridged, closed and refused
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


class RELIQUARY_OT_merge(JobOperator, bpy.types.Operator):
    """Join the component meshes and inserts into one model, welding along the seams (worker thread; Esc cancels)"""

    bl_idname = "reliquary.merge"
    bl_label = "Merge"

    weld: FloatProperty(name="Weld", default=-1.0, description="Weld distance (m; 0 automatic, -1 the scene setting)")

    def prepare(self, context):
        pieces = merge_pieces(context.scene)
        if not pieces:
            raise ValueError("merge: no component meshes yet (run Reconstruct first)")
        settings = context.scene.reliquary
        weld = self.weld if self.weld >= 0 else settings.finish.weld
        project = seams_project(settings)
        from ..settings import SeamsSettings

        SeamsSettings.parse(project["seams"])  # a bad stored setting refuses here, before any work
        seams = (project, seam_parts(context.scene)) if settings.finish.seams else None
        self._pieces = [p.name for p in pieces]
        meshes = [object_mesh(p) for p in pieces]
        return merge_work(meshes, weld, seams), "Merging %d pieces%s" % (len(pieces), ", closing seams" if seams else "")

    def finish_job(self, context, result):
        from .objects import apply_inserts

        mesh, inserts = result
        pieces = [bpy.data.objects[n] for n in self._pieces if n in bpy.data.objects]
        remove_objects(objects_of(context.scene, ("insert",), component=MODEL_INSERTS))  # the last merge's
        pieces += apply_inserts(context, MODEL_INSERTS, inserts)
        apply_merge(context, mesh, pieces)
        r = mesh.report
        text = "Merged %d pieces: %d triangles, %d vertices welded, %d non-manifold edges" % (
            len(pieces), len(mesh.faces), r.get("welded_vertices", 0), r.get("nonmanifold_edges", 0))
        if "seams" in r:
            after = r["seams"]["after"]
            text += "; seams closed: %d holes left, %d boundary edges, %d new pieces" % (
                after["holes"], after["boundary_edges"], len(inserts))
        self.report({"INFO"}, text)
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


class RELIQUARY_OT_simplify(JobOperator, bpy.types.Operator):
    """Reduce a copy of the merged model to a target triangle count for the web (quadric edge collapse; colours kept; the original stays, hidden; worker thread, Esc cancels)"""

    bl_idname = "reliquary.simplify"
    bl_label = "Simplify for Web"

    faces: IntProperty(name="Triangles", default=-1, description="Target triangles (-1: the scene setting)")

    def prepare(self, context):
        model = model_object(context.scene, web=False)
        if model is None:
            raise ValueError("simplify: merge the model first")
        target = self.faces if self.faces >= 0 else context.scene.reliquary.finish.simplify_faces
        if target <= 0:
            raise ValueError("simplify: set a target triangle count above 0")
        self._model = model.name
        return simplify_work(object_mesh(model), target), "Simplifying to %d triangles" % target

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


def export_path(context, path):
    """An absolute path for an export. A relative one ("//model.glb") is relative to the .blend;
    while the .blend is unsaved, to the project file's folder (loaded or saved), else to the first
    scan's folder. Raises ValueError when there is none of these."""
    if not path.startswith("//"):
        return os.path.abspath(path)
    if bpy.data.filepath:
        return os.path.abspath(bpy.path.abspath(path))
    base = context.scene.get("reliquary_project_path")
    if not base:
        from .scene_cloud import scan_objects

        base = next((o["reliquary_source"] for o in scan_objects(context.scene) if o.get("reliquary_source")), None)
    if not base:
        raise ValueError("save the .blend or the project first, or give an absolute path")
    return os.path.join(os.path.dirname(os.path.abspath(base)), path[2:])


class RELIQUARY_OT_export_web(Operator, bpy.types.Operator):
    """Export the web model (or the merged model) as .glb with vertex colours, through Blender's glTF exporter (an unsaved .blend: beside the project file)"""

    bl_idname = "reliquary.export_web"
    bl_label = "Export Web Model"
    bl_options = {"REGISTER"}  # writes a file, changes nothing to undo

    filepath: StringProperty(name="File", subtype="FILE_PATH", default="", description="Empty: the scene setting")

    def run(self, context):
        obj = model_object(context.scene)
        if obj is None:
            raise ValueError("export: merge the model first")
        try:
            path = export_glb(context, obj, export_path(context, self.filepath or context.scene.reliquary.finish.glb_path))
        except (RuntimeError, OSError, ValueError) as exc:
            raise ValueError("export: %s" % exc) from exc
        self.report({"INFO"}, "Exported %s (%d triangles) to %s" % (obj.name, len(obj.data.polygons), path))


# --- walkthrough camera -------------------------------------------------------------------------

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


class RELIQUARY_OT_add_camera(Operator, bpy.types.Operator):
    """Add a camera at eye height in the open on the model's floor, looking along the longest free line of sight; then Walk"""

    bl_idname = "reliquary.add_camera"
    bl_label = "Add Walkthrough Camera"

    eye_height: FloatProperty(name="Eye height", default=EYE_HEIGHT, min=0.1, subtype="DISTANCE", unit="LENGTH")
    lens: FloatProperty(name="Lens", default=24.0, min=8.0, max=200.0)
    look_through: bpy.props.BoolProperty(name="Look through", default=True,
                                         description="Switch the 3D views to the new camera")

    def run(self, context):
        obj = model_object(context.scene)
        if obj is None:
            pieces = objects_of(context.scene, ("mesh",))
            obj = pieces[0] if len(pieces) == 1 else None
        if obj is None:
            raise ValueError("camera: merge the model first")
        m = object_mesh(obj)
        view = walkthrough_view(m.vertices, m.faces, eye_height=self.eye_height)
        add_camera(context, view, lens=self.lens)
        from .viewport import set_walk_navigation

        set_walk_navigation(self.eye_height)  # Shift+`: gravity at eye height
        if self.look_through and context.window_manager is not None:
            for window in context.window_manager.windows:
                for area in window.screen.areas:
                    if area.type == "VIEW_3D":
                        area.spaces.active.region_3d.view_perspective = "CAMERA"
                        area.spaces.active.clip_start = 0.05
                        region = next((r for r in area.regions if r.type == "WINDOW"), None)
                        if region is not None:  # the camera's frame fills the view, not a small box in it
                            with context.temp_override(window=window, area=area, region=region):
                                bpy.ops.view3d.view_center_camera()
        loc = view["location"]
        self.report({"INFO"}, "Camera at %.2f %.2f %.2f (floor z %.2f, %.1f m clear, %.1f m free ahead); "
                              "Walk (collision) in the panel, or Shift+`" % (
                                  loc[0], loc[1], loc[2], view["floor_z"], view.get("clearance", 0.0),
                                  view.get("free_distance", 0.0)))


classes = (RELIQUARY_OT_merge, RELIQUARY_OT_simplify, RELIQUARY_OT_export_web, RELIQUARY_OT_add_camera)
