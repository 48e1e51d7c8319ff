"""Point clouds in the scene: preview objects that point at their full-resolution source.

A preview is a vertex-only mesh (capped subsample) with a "Col" colour attribute; point_draw.py
draws it as coloured points in the viewport, and a geometry-nodes modifier (off in the viewport)
turns it into points with the scan material for renders.
"""
import bpy
import numpy as np

def scene_collection(context, name):
    """The collection `name` linked under the scene's root, created when missing."""
    coll = bpy.data.collections.get(name)
    if coll is None:
        coll = bpy.data.collections.new(name)
    if coll.name not in context.scene.collection.children:
        context.scene.collection.children.link(coll)
    return coll


PREVIEW_GROUP = "Reliquary Points"
PREVIEW_MATERIAL = "Reliquary Scan Colours"
COLOR_ATTRIBUTE = "Col"


def _points_node_group():
    """Geometry nodes turning the vertex-only mesh into points of a given radius (for renders)."""
    group = bpy.data.node_groups.get(PREVIEW_GROUP)
    if group is not None:
        return group
    group = bpy.data.node_groups.new(PREVIEW_GROUP, "GeometryNodeTree")
    if hasattr(group, "interface"):  # Blender 4.0+
        group.interface.new_socket("Geometry", in_out="INPUT", socket_type="NodeSocketGeometry")
        radius = group.interface.new_socket("Radius", in_out="INPUT", socket_type="NodeSocketFloat")
        group.interface.new_socket("Geometry", in_out="OUTPUT", socket_type="NodeSocketGeometry")
    else:
        group.inputs.new("NodeSocketGeometry", "Geometry")
        radius = group.inputs.new("NodeSocketFloat", "Radius")
        group.outputs.new("NodeSocketGeometry", "Geometry")
    radius.default_value = 0.005
    radius.min_value = 0.0
    nodes, links = group.nodes, group.links
    gin = nodes.new("NodeGroupInput")
    gout = nodes.new("NodeGroupOutput")
    set_material = nodes.new("GeometryNodeSetMaterial")
    set_material.inputs["Material"].default_value = _scan_material()
    to_points = nodes.new("GeometryNodeMeshToPoints")
    links.new(gin.outputs[0], to_points.inputs["Mesh"])
    links.new(gin.outputs[1], to_points.inputs["Radius"])
    links.new(to_points.outputs["Points"], set_material.inputs["Geometry"])
    to_points.location = (-300, 0)
    links.new(set_material.outputs["Geometry"], gout.inputs[0])
    gin.location, set_material.location, gout.location = (-600, 0), (100, 0), (300, 0)
    return group


def _radius_identifier(group):
    if hasattr(group, "interface"):
        return [i for i in group.interface.items_tree if getattr(i, "in_out", "") == "INPUT" and i.name == "Radius"][0].identifier
    return group.inputs["Radius"].identifier


def point_radius(positions):
    """A third of the mean spacing of points spread over their bounding box's faces (a room's surfaces)."""
    if len(positions) < 2:
        return 0.005
    ext = np.maximum(positions.max(axis=0) - positions.min(axis=0), 1e-3).astype(np.float64)
    area = 2.0 * (ext[0] * ext[1] + ext[1] * ext[2] + ext[0] * ext[2])
    return float(np.clip(0.33 * np.sqrt(area / len(positions)), 0.0005, 0.05))


def set_point_radius(obj, radius):
    mod = obj.modifiers.get("Reliquary points")
    if mod is not None and mod.node_group is not None:
        mod[_radius_identifier(mod.node_group)] = float(radius)
        obj.data.update()


def node_material(name):
    """(material, is_new): the material `name`, created with nodes on when missing (the caller
    builds the node tree then) and a stone colour for solid mode."""
    mat = bpy.data.materials.get(name)
    if mat is not None:
        return mat, False
    mat = bpy.data.materials.new(name)
    mat.use_nodes = True
    mat.diffuse_color = (0.75, 0.7, 0.6, 1.0)
    return mat, True


def _scan_material():
    """A material showing the scan colours (colour attribute 'Col') unlit, as scanned."""
    mat, new = node_material(PREVIEW_MATERIAL)
    if not new:
        return mat
    nodes, links = mat.node_tree.nodes, mat.node_tree.links
    for n in list(nodes):
        if n.type != "OUTPUT_MATERIAL":
            nodes.remove(n)
    out = [n for n in nodes if n.type == "OUTPUT_MATERIAL"][0]
    attr = nodes.new("ShaderNodeAttribute")
    attr.attribute_name = COLOR_ATTRIBUTE
    attr.location = (-400, 0)
    emit = nodes.new("ShaderNodeEmission")  # scan colours already hold the light: show them unlit
    emit.location = (-150, 0)
    links.new(attr.outputs["Color"], emit.inputs["Color"])
    links.new(emit.outputs["Emission"], out.inputs["Surface"])
    return mat


def srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float32)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def create_preview_object(context, name, cloud, source_path, index, collection=None, cache=None,
                          kind="scan"):
    """A vertex-only mesh of cloud[index] drawn as coloured points; records source and offset.

    cache: the full-resolution binary PLY this preview stands for (see cache.py); kind: "scan"
    or "component".
    """
    positions = cloud.positions[index]
    mesh = bpy.data.meshes.new(name)
    mesh.vertices.add(len(positions))
    mesh.vertices.foreach_set("co", np.ascontiguousarray(positions, dtype=np.float32).ravel())
    if cloud.colors is not None:
        rgba = np.ones((len(positions), 4), dtype=np.float32)
        rgba[:, :3] = srgb_to_linear(cloud.colors[index] / 255.0)
        attr = mesh.color_attributes.new(COLOR_ATTRIBUTE, "BYTE_COLOR", "POINT")
        attr.data.foreach_set("color", rgba.ravel())
    if cloud.intensity is not None:
        attr = mesh.attributes.new("intensity", "FLOAT", "POINT")
        attr.data.foreach_set("value", np.ascontiguousarray(cloud.intensity[index], dtype=np.float32))
    if cloud.station is not None:
        attr = mesh.attributes.new("station", "INT", "POINT")
        attr.data.foreach_set("value", np.ascontiguousarray(cloud.station[index], dtype=np.int32))
    mesh.update()
    obj = bpy.data.objects.new(name, mesh)
    obj.display_type = "BOUNDS"  # Blender's own loose-vertex dots would z-fight our coloured points
    obj["reliquary_source"] = str(source_path)
    obj["reliquary_offset"] = [float(v) for v in cloud.offset]
    obj["reliquary_points"] = len(cloud)
    obj["reliquary_preview_points"] = len(positions)
    obj["reliquary_kind"] = kind
    if cache is not None:
        obj["reliquary_cache"] = str(cache)
    mod = obj.modifiers.new("Reliquary points", "NODES")
    mod.node_group = _points_node_group()
    mod.show_viewport = False  # the viewport draws the points itself (point_draw.py)
    set_point_radius(obj, point_radius(positions))
    obj.data.materials.append(_scan_material())
    (collection or context.collection).objects.link(obj)
    return obj


def is_cloud(obj, kinds=("scan", "component")):
    return obj is not None and obj.type == "MESH" and obj.get("reliquary_kind") in kinds


def scan_objects(scene, kinds=("scan",)):
    """Cloud objects of the given kinds in the scene, in a stable order (by name)."""
    return sorted((o for o in scene.objects if is_cloud(o, kinds)), key=lambda o: o.name)


def object_matrix(obj):
    """The object's world matrix as a (4, 4) float64 numpy array."""
    return np.array([list(r) for r in obj.matrix_world], dtype=np.float64)


def set_object_matrix(obj, matrix):
    from mathutils import Matrix

    obj.matrix_world = Matrix([list(map(float, r)) for r in np.asarray(matrix)])


def preview_positions(obj):
    """(M, 3) float32 local vertex positions of a preview mesh (in edit mode: as last synced)."""
    mesh = obj.data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def preview_world_positions(obj):
    m = object_matrix(obj)
    return preview_positions(obj).astype(np.float64) @ m[:3, :3].T + m[:3, 3]


def selection_attribute(component_name):
    return ("rq_sel_" + component_name)[:63]


def read_selection(obj, component_name):
    """(M,) bool of a component's stored manual selection on a preview, or None."""
    attr = obj.data.attributes.get(selection_attribute(component_name))
    if attr is None:
        return None
    sel = np.zeros(len(obj.data.vertices), dtype=bool)
    attr.data.foreach_get("value", sel)
    return sel


def write_selection(obj, component_name, selected):
    name = selection_attribute(component_name)
    attr = obj.data.attributes.get(name)
    if attr is not None:
        obj.data.attributes.remove(attr)
    selected = np.asarray(selected, dtype=bool)
    if not selected.any():
        return
    attr = obj.data.attributes.new(name, "BOOLEAN", "POINT")
    attr.data.foreach_set("value", selected)
