"""Point clouds in the scene: preview objects that point at their full-resolution source.

A preview is a vertex-only mesh (capped subsample) with a "Col" colour attribute; point_draw.py
draws it as coloured points in the viewport, and a geometry-nodes modifier (off in the viewport)
turns it into points with the scan material for renders.
"""
import bpy
import numpy as np

PREVIEW_GROUP = "Reliquary Points"
PREVIEW_MATERIAL = "Reliquary Scan Colours"
COLOR_ATTRIBUTE = "Col"


def _points_node_group():
    """Geometry nodes that draw a vertex-only mesh as points in object mode."""
    group = bpy.data.node_groups.get(PREVIEW_GROUP)
    if group is not None:
        return group
    group = bpy.data.node_groups.new(PREVIEW_GROUP, "GeometryNodeTree")
    if hasattr(group, "interface"):  # Blender 4.0+
        group.interface.new_socket("Geometry", in_out="INPUT", socket_type="NodeSocketGeometry")
        group.interface.new_socket("Geometry", in_out="OUTPUT", socket_type="NodeSocketGeometry")
    else:
        group.inputs.new("NodeSocketGeometry", "Geometry")
        group.outputs.new("NodeSocketGeometry", "Geometry")
    nodes, links = group.nodes, group.links
    gin = nodes.new("NodeGroupInput")
    gout = nodes.new("NodeGroupOutput")
    to_points = nodes.new("GeometryNodeMeshToPoints")
    to_points.inputs["Radius"].default_value = 0.005
    set_material = nodes.new("GeometryNodeSetMaterial")
    set_material.inputs["Material"].default_value = _scan_material()
    links.new(gin.outputs[0], to_points.inputs["Mesh"])
    links.new(to_points.outputs["Points"], set_material.inputs["Geometry"])
    links.new(set_material.outputs["Geometry"], gout.inputs[0])
    gin.location, to_points.location, set_material.location, gout.location = (-400, 0), (-200, 0), (0, 0), (200, 0)
    return group


def _scan_material():
    """A material showing the scan colours (colour attribute 'Col')."""
    mat = bpy.data.materials.get(PREVIEW_MATERIAL)
    if mat is not None:
        return mat
    mat = bpy.data.materials.new(PREVIEW_MATERIAL)
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    bsdf = nodes.get("Principled BSDF")
    attr = nodes.new("ShaderNodeAttribute")
    attr.attribute_name = COLOR_ATTRIBUTE
    attr.location = (-300, 200)
    mat.node_tree.links.new(attr.outputs["Color"], bsdf.inputs["Base Color"])
    return mat


def srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float32)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def create_preview_object(context, name, cloud, source_path, index, collection=None):
    """A vertex-only mesh of cloud[index] drawn as coloured points; records source and offset."""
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
    mod = obj.modifiers.new("Reliquary points", "NODES")
    mod.node_group = _points_node_group()
    mod.show_viewport = False  # the viewport draws the points itself (point_draw.py)
    obj.data.materials.append(_scan_material())
    (collection or context.collection).objects.link(obj)
    return obj
