"""Reliquary's objects in the scene: find them by kind and component, build mesh objects from
reconstruction.Mesh and read them back, replace a component's inserts. The other blender/ modules
build on this one (it imports none of them but cache, jobs and scene_cloud)."""
import json

import bpy
import numpy as np

from ..safe_write import finite_json
from ..workflow import insert_name

MESHES = "Meshes"
INSERTS = "Inserts"
MODEL = "Model"
MESH_MATERIAL = "Reliquary Mesh Colours"
COLOR_ATTRIBUTE = "Col"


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


def first_free_name(stem, taken):
    """The first of stem-1, stem-2, ... that is not in `taken`."""
    i = 1
    while "%s-%d" % (stem, i) in taken:
        i += 1
    return "%s-%d" % (stem, i)


def remove_objects(objs):
    for obj in list(objs):
        data = obj.data
        bpy.data.objects.remove(obj, do_unlink=True)
        if isinstance(data, bpy.types.Mesh) and data.users == 0:
            bpy.data.meshes.remove(data)


def mesh_material():
    """Scan colours (attribute "Col") as the Principled base colour: Material Preview looks like the scan."""
    from .scene_cloud import node_material

    mat, new = node_material(MESH_MATERIAL)
    if not new:
        return mat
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
    obj["reliquary_report"] = json.dumps(finite_json(mesh.report), default=str)
    obj["reliquary_faces"] = len(mesh.faces)
    for k, val in (extra or {}).items():
        obj[k] = val
    scene_collection(context, collection).objects.link(obj)
    from .viewport import show_attribute_colors

    show_attribute_colors(context.scene)  # Solid shading shows the colours, not grey
    if parent is not None:
        obj.parent = parent  # both at identity: no parent inverse needed
    return obj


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


def apply_inserts(context, component, inserts):
    """Main thread: one object per non-empty insert, replacing the same kind/key of that component."""
    parent = mesh_object(context.scene, component)
    made = []
    for kind, key, insert in inserts:
        old = [o for o in objects_of(context.scene, ("insert",), component=component)
               if o.get("reliquary_insert") == kind and o.get("reliquary_insert_key", "") == key]
        remove_objects(old)
        if len(insert.faces) == 0:
            continue
        name = insert_name(component, kind, key)
        made.append(create_mesh_object(context, name, insert, INSERTS, "insert", component=component, parent=parent,
                                       extra={"reliquary_insert": kind, "reliquary_insert_key": key}))
    return made
