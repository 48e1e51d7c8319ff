"""Workflow II in the scene: component clouds -> coloured mesh objects (paper section 3.3).

"Reconstruct" reads a component's full-resolution cache on a worker thread and runs
reconstruction.mesh_component (normals -> sampling -> ball pivoting) with the settings stored on
the component; the result becomes a mesh object in the "Meshes" collection with the scan colours
as a point-domain byte colour attribute "Col" and a material that shows it. Re-running replaces
the component's mesh and its inserts. Cancelled or failed: the scene is left as it was.
"""
import json

import bpy
import numpy as np
from bpy.props import BoolProperty, FloatProperty, StringProperty

from ..reconstruction import mesh_settings, parse_radii
from .jobs import ModalJobMixin, run_sync

MESHES = "Meshes"
INSERTS = "Inserts"
MODEL = "Model"
MESH_MATERIAL = "Reliquary Mesh Colours"
COLOR_ATTRIBUTE = "Col"


# --- settings: scene properties <-> the bpy-free dicts of reconstruction / the project file ----------

def format_radii(radii):
    return ",".join("%g" % float(r) for r in radii)


def mesh_settings_dict(ms, where="mesh"):
    """A ReliquaryMeshSettings as reconstruction's mesh settings dict (raises ValueError)."""
    return {"sampling": ms.sampling, "by": ms.by, "size": _f(ms.size), "count": int(ms.count),
            "normals_k": int(ms.normals_k), "radii": mesh_settings(dict(radii=ms.radii), where)["radii"],
            "min_component": int(ms.min_component), "smooth": bool(ms.smooth),
            "smooth_radius": _f(ms.smooth_radius)}


def holes_settings_dict(ms):
    return {"close_max_edges": int(ms.close_max_edges),
            "fill": [{"face": f.face if f.face == "auto" else int(f.face), "mode": f.mode} for f in ms.fills],
            "patches": [{"path": p.path, "support": _f(p.support)} for p in ms.patches]}


def _f(v):
    """A float property's value without float32 noise (0.03, not 0.029999999329)."""
    return float("%.7g" % v)


def set_mesh_settings(ms, mesh=None, holes=None):
    """Fills a ReliquaryMeshSettings from project dicts (missing keys keep the defaults)."""
    mesh = mesh or {}
    for key in ("sampling", "by"):
        if key in mesh:
            setattr(ms, key, mesh[key])
    if "size" in mesh:
        ms.size = float(mesh["size"])
    if "smooth" in mesh:
        ms.smooth = bool(mesh["smooth"])
    if "smooth_radius" in mesh:
        ms.smooth_radius = float(mesh["smooth_radius"])
    for key in ("count", "normals_k", "min_component"):
        if key in mesh:
            setattr(ms, key, int(mesh[key]))
    if "radii" in mesh:
        r = mesh["radii"]
        ms.radii = format_radii(r if isinstance(r, (list, tuple)) else parse_radii(r))  # validated by project.py
    if holes is None:
        return
    if "close_max_edges" in holes:
        ms.close_max_edges = int(holes["close_max_edges"])
    ms.fills.clear()
    for f in holes.get("fill", []):
        item = ms.fills.add()
        item.face = str(f.get("face", "auto"))
        item.mode = f.get("mode", "holes")
    ms.patches.clear()
    for p in holes.get("patches", []):
        item = ms.patches.add()
        item.path = p["path"]
        item.support = float(p.get("support", 0.1))


def target(context, name=""):
    """(name, mesh settings, is_remainder) of a component by name, or what the panels work on."""
    settings = context.scene.reliquary
    if name:
        if name == settings.remainder_name:
            return name, settings.remainder_mesh, True
        comp = settings.components.get(name)
        if comp is None:
            raise ValueError("no component named %r" % name)
        return name, comp.mesh, False
    if settings.edit_remainder:
        return settings.remainder_name, settings.remainder_mesh, True
    if not 0 <= settings.active_component < len(settings.components):
        raise ValueError("add a component first")
    comp = settings.components[settings.active_component]
    return comp.name, comp.mesh, False


# --- objects ------------------------------------------------------------------------------------

def component_object(scene, name):
    """The component's preview cloud object (the result of Segment), or None."""
    for o in scene.objects:
        if o.get("reliquary_kind") == "component" and o.get("reliquary_component") == name:
            return o
    return None


def component_cache(scene, name):
    from .cache import cache_path

    obj = component_object(scene, name)
    if obj is None:
        raise ValueError("%s: no points yet (run Segment first)" % name)
    return cache_path(obj)


def mesh_object(scene, name):
    for o in scene.objects:
        if o.get("reliquary_kind") == "mesh" and o.get("reliquary_component") == name:
            return o
    return None


def objects_of(scene, kinds, component=None):
    return sorted((o for o in scene.objects if o.get("reliquary_kind") in kinds
                   and (component is None or o.get("reliquary_component") == component)), key=lambda o: o.name)


def remove_objects(objs):
    for obj in list(objs):
        data = obj.data
        bpy.data.objects.remove(obj, do_unlink=True)
        if isinstance(data, bpy.types.Mesh) and data.users == 0:
            bpy.data.meshes.remove(data)


def mesh_material():
    """Scan colours (attribute "Col") as the Principled base colour: Material Preview looks like the scan."""
    mat = bpy.data.materials.get(MESH_MATERIAL)
    if mat is not None:
        return mat
    mat = bpy.data.materials.new(MESH_MATERIAL)
    mat.use_nodes = True
    mat.diffuse_color = (0.75, 0.7, 0.6, 1.0)
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    bsdf = [n for n in nodes if n.type == "BSDF_PRINCIPLED"][0]
    attr = nodes.new("ShaderNodeVertexColor")  # "Color Attribute" node; the glTF exporter knows it
    attr.layer_name = COLOR_ATTRIBUTE
    attr.location = (-350, 200)
    links.new(attr.outputs["Color"], bsdf.inputs["Base Color"])
    bsdf.inputs["Roughness"].default_value = 0.9
    if "Specular" in bsdf.inputs:
        bsdf.inputs["Specular"].default_value = 0.1
    return mat


def build_mesh_data(name, mesh):
    """A bpy mesh of a reconstruction.Mesh (vertices local to the scene offset, "Col" colours)."""
    v = np.ascontiguousarray(mesh.vertices, dtype=np.float32)
    f = np.ascontiguousarray(mesh.faces, dtype=np.int32).reshape(-1, 3)
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(v))
    me.vertices.foreach_set("co", v.ravel())
    me.loops.add(3 * len(f))
    me.loops.foreach_set("vertex_index", f.ravel())
    me.polygons.add(len(f))
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * len(f), 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(len(f), 3, dtype=np.int32))
    me.update(calc_edges=True)
    if mesh.colors is not None and len(v):
        rgba = np.ones((len(v), 4), dtype=np.float32)
        rgba[:, :3] = np.asarray(mesh.colors, dtype=np.float32)[:, :3] / 255.0
        attr = me.color_attributes.new(COLOR_ATTRIBUTE, "BYTE_COLOR", "POINT")
        attr.data.foreach_set("color_srgb", rgba.ravel())
        me.color_attributes.active_color = attr
    me.polygons.foreach_set("use_smooth", np.ones(len(f), dtype=bool))
    me.materials.append(mesh_material())
    return me


def create_mesh_object(context, name, mesh, collection, kind, component=None, parent=None, extra=None):
    from .scene_cloud import scene_collection

    me = build_mesh_data(name, mesh)
    obj = bpy.data.objects.new(name, me)
    obj["reliquary_kind"] = kind
    obj["reliquary_offset"] = [float(x) for x in mesh.offset]
    if component is not None:
        obj["reliquary_component"] = component
    obj["reliquary_report"] = json.dumps(mesh.report, default=_jsonable)
    obj["reliquary_faces"] = len(mesh.faces)
    for k, val in (extra or {}).items():
        obj[k] = val
    scene_collection(context, collection).objects.link(obj)
    if parent is not None:
        obj.parent = parent  # both at identity: no parent inverse needed
    return obj


def _jsonable(v):
    if isinstance(v, np.ndarray):
        return v.tolist()
    if isinstance(v, (np.floating, np.integer)):
        return v.item()
    return str(v)


def object_report(obj):
    try:
        return json.loads(obj.get("reliquary_report", "{}"))
    except ValueError:
        return {}


def object_mesh(obj, offset=None):
    """A bpy mesh object as a reconstruction.Mesh in the scene frame (object transform applied)."""
    from ..reconstruction import Mesh
    from .scene_cloud import object_matrix

    me = obj.data
    v = np.empty(3 * len(me.vertices), dtype=np.float32)
    me.vertices.foreach_get("co", v)
    v = v.reshape(-1, 3)
    m = object_matrix(obj)
    if not np.allclose(m, np.eye(4)):
        v = (v.astype(np.float64) @ m[:3, :3].T + m[:3, 3]).astype(np.float32)
    me.calc_loop_triangles()
    f = np.empty(3 * len(me.loop_triangles), dtype=np.int32)
    me.loop_triangles.foreach_get("vertices", f)
    colors = None
    attr = me.color_attributes.get(COLOR_ATTRIBUTE)
    if attr is not None and attr.domain == "POINT" and len(v):
        rgba = np.empty(4 * len(v), dtype=np.float32)
        attr.data.foreach_get("color_srgb", rgba)
        colors = np.clip(np.round(rgba.reshape(-1, 4)[:, :3] * 255.0), 0, 255).astype(np.uint8)
    if offset is None:
        offset = obj.get("reliquary_offset", (0.0, 0.0, 0.0))
    return Mesh(vertices=np.ascontiguousarray(v), faces=f.reshape(-1, 3), offset=np.asarray(list(offset), dtype=np.float64),
                colors=colors, report={})


# --- reconstruct ----------------------------------------------------------------------------------

def gather_reconstruct(context, names, with_holes=False):
    """Main thread: [(name, cache path, mesh settings, holes or None)] (raises ValueError before any work).

    with_holes: also close the small holes and run the plane fills the component's settings list.
    """
    from .. import reconstruction

    jobs = []
    for name in names:
        _, ms, _ = target(context, name)
        settings = reconstruction.mesh_settings(mesh_settings_dict(ms, name + ".mesh"), name + ".mesh")
        holes = None
        if with_holes:
            holes = {"close": int(ms.close_max_edges),
                     "fills": [(f.face if f.face == "auto" else int(f.face), f.mode) for f in ms.fills]}
        jobs.append((name, component_cache(context.scene, name), settings, holes))
    return jobs


def interior_point(context):
    """The centre of the clouds' bounding box: where unoriented normals are turned to (the room's inside)."""
    from .planes import scene_centre_and_size

    centre, _ = scene_centre_and_size(context)
    return None if centre is None else np.asarray(centre, dtype=np.float64)


def reconstruct_work(jobs, offset, interior=None):
    """Worker (no bpy): meshes each component in turn; returns [(name, Mesh, points, inserts)]."""
    def work(progress):
        from .. import reconstruction
        from ..pipeline import check_progress, sub_progress
        from .cache import read_full

        out = []
        n = len(jobs)
        for i, (name, path, ms, holes) in enumerate(jobs):
            check_progress(progress, i / n)
            cloud = read_full(path, offset)
            mid = (i + 0.7) / n if holes else (i + 1) / n
            inserts = []
            try:
                mesh = reconstruction.mesh_component(cloud, ms, progress=sub_progress(progress, i / n, mid),
                                                     interior_point=interior)
                if holes and holes["close"] > 0:
                    inserts.append(("close", "", reconstruction.close_small_holes(
                        mesh, max_edges=holes["close"], progress=sub_progress(progress, mid, mid + 0.1 / n))))
                for face, mode in (holes or {}).get("fills", []):
                    inserts.append(("fill", str(face), reconstruction.fill_from_plane(
                        cloud, mesh, face=face, mode=mode, progress=sub_progress(progress, mid + 0.1 / n, (i + 1) / n))))
            except ValueError as exc:
                raise ValueError("%s: %s" % (name, exc)) from None
            out.append((name, mesh, len(cloud), inserts))
        check_progress(progress, 1.0)
        return out
    return work


def apply_reconstruct(context, results):
    """Main thread: replaces each component's mesh (and its inserts) by the new one."""
    from .holes import apply_inserts

    settings = context.scene.reliquary
    objs = {}
    for name, mesh, _, inserts in results:
        old = objects_of(context.scene, ("mesh", "insert", "hole_outline"), component=name)
        if settings.holes_object in {o.name for o in old}:
            settings.holes.clear()
            settings.holes_object = ""
        remove_objects(old)
        obj = create_mesh_object(context, name + "-mesh", mesh, MESHES, "mesh", component=name)
        comp_obj = component_object(context.scene, name)
        if comp_obj is not None:
            comp_obj.hide_set(True)  # the mesh stands for the cloud now
        objs[name] = obj
        apply_inserts(context, name, inserts)
    return objs


def _check_native(op):
    from .. import native

    reason = native.missing_reason()
    if reason:
        op.report({"ERROR"}, reason)
        return False
    return True


def run_job(op, context, work, label):
    """Modal with a window (worker thread, Esc cancels), synchronous in background mode."""
    if context.window is not None and not bpy.app.background:
        return op.start_job(context, work, label)
    return run_sync(op, context, work, label)


class _Reconstruct(ModalJobMixin):
    cancel_after: FloatProperty(default=-1.0, options={"HIDDEN", "SKIP_SAVE"})

    def execute(self, context):
        from .cache import scene_offset

        if not _check_native(self):
            return {"CANCELLED"}
        try:
            jobs = gather_reconstruct(context, self.names(context), with_holes=self.with_holes)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        label = "Reconstructing " + (jobs[0][0] if len(jobs) == 1 else "%d components" % len(jobs))
        work = reconstruct_work(jobs, scene_offset(context.scene), interior_point(context))
        return run_job(self, context, work, label)

    def modal(self, context, event):
        return ModalJobMixin.modal(self, context, event)

    def finish_job(self, context, results):
        apply_reconstruct(context, results)
        self.report({"INFO"}, "Reconstructed " + ", ".join(
            "%s: %d points -> %d triangles%s" % (n, p, len(m.faces), " + %d in inserts" % sum(len(i[2].faces) for i in ins)
                                                 if ins else "") for n, m, p, ins in results))
        return {"FINISHED"}


class RELIQUARY_OT_reconstruct(bpy.types.Operator, _Reconstruct):
    """Mesh the component from its full-resolution points: normals, sampling, ball pivoting (worker thread; Esc cancels)"""

    bl_idname = "reliquary.reconstruct"
    bl_label = "Reconstruct"
    bl_options = {"REGISTER", "UNDO"}

    component: StringProperty(name="Component", default="", description="Empty: the active component")
    with_holes: BoolProperty(name="Holes too", default=False,
                             description="Also close small holes and run the component's plane fills")

    def names(self, context):
        return [target(context, self.component)[0]]


class RELIQUARY_OT_reconstruct_all(bpy.types.Operator, _Reconstruct):
    """Mesh every component (and the remainder when "Mesh the remainder" is on) with its own settings"""

    bl_idname = "reliquary.reconstruct_all"
    bl_label = "Reconstruct All"
    bl_options = {"REGISTER", "UNDO"}

    with_holes: BoolProperty(name="Holes too", default=True,
                             description="Also close small holes and run each component's plane fills")

    def names(self, context):
        settings = context.scene.reliquary
        names = [c.name for c in settings.components if component_object(context.scene, c.name) is not None]
        if settings.mesh_remainder:
            names.append(settings.remainder_name)
        if not names:
            raise ValueError("nothing to reconstruct: run Segment first")
        return names


class RELIQUARY_OT_fill_add(bpy.types.Operator):
    """Add a bounding-plane fill to the component's settings (Reconstruct all / headless run them)"""

    bl_idname = "reliquary.fill_add"
    bl_label = "Add Fill"
    bl_options = {"REGISTER", "UNDO"}

    index: bpy.props.IntProperty(default=-1, description="Remove this fill instead (>= 0)")

    def execute(self, context):
        try:
            _, ms, _ = target(context)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        if self.index >= 0:
            if self.index < len(ms.fills):
                ms.fills.remove(self.index)
        else:
            ms.fills.add()
        return {"FINISHED"}


classes = (RELIQUARY_OT_reconstruct, RELIQUARY_OT_reconstruct_all, RELIQUARY_OT_fill_add)
