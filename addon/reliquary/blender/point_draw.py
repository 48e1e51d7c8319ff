"""Draws scan preview objects as coloured points in every shading mode (GPU draw handler), with
the overlays of overlay.py (component colours, the kept side, landmarks in front).

Vertex-only meshes are invisible in object mode, and geometry-nodes point clouds lose their
colours in Solid mode, so previews are drawn here from their mesh data: one GPU batch per object,
rebuilt when the mesh changes. Edit mode shows the mesh's own vertices for manual selection.
"""
import bpy
import gpu
import numpy as np
from gpu_extras.batch import batch_for_shader

POINT_SIZE = 2.0
_handle = None
_batches = {}  # object name -> (key, batch)


def _shader():
    for name in ("FLAT_COLOR", "3D_FLAT_COLOR"):  # Blender 4.x, 3.x
        try:
            return gpu.shader.from_builtin(name)
        except (ValueError, TypeError):
            continue
    raise RuntimeError("no flat-colour shader")


def is_preview(obj):
    return obj.type == "MESH" and "reliquary_source" in obj and obj.mode != "EDIT"


def _batch(obj, shader):
    from .overlay import component_color, tint

    mesh = obj.data
    n = len(mesh.vertices)
    color = component_color(bpy.context.scene, obj)
    key = (mesh.as_pointer(), n, mesh.get("reliquary_revision", 0), color)
    cached = _batches.get(obj.name)
    if cached and cached[0] == key:
        return cached[1]
    co = np.empty(n * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    rgba = np.empty(n * 4, dtype=np.float32)
    attr = mesh.color_attributes.get("Col") if hasattr(mesh, "color_attributes") else None
    if attr is not None and len(attr.data) == n:
        key_name = "color_srgb" if hasattr(attr.data[0] if n else None, "color_srgb") else "color"
        attr.data.foreach_get(key_name, rgba)
    else:
        rgba[:] = 0.8
    rgba = rgba.reshape(-1, 4)
    rgba[:, 3] = 1.0
    if color is not None:  # after Segment: each component in its own colour (toggle: scan colours)
        rgba = tint(rgba, color)
    batch = batch_for_shader(shader, "POINTS", {"pos": co.reshape(-1, 3), "color": rgba})
    _batches[obj.name] = (key, batch)
    return batch


def _draw():
    from . import overlay

    context = bpy.context
    objects = [o for o in context.visible_objects if is_preview(o)]
    shader = _shader()
    if not objects:
        overlay.draw_landmarks(shader)
        return
    gpu.state.point_size_set(POINT_SIZE)
    gpu.state.depth_test_set("LESS_EQUAL")
    for obj in objects:
        try:
            batch = _batch(obj, shader)
        except (ReferenceError, RuntimeError):
            continue
        with gpu.matrix.push_pop():
            gpu.matrix.multiply_matrix(obj.matrix_world)
            shader.bind()
            batch.draw(shader)
    overlay.draw_kept_side(shader, objects)
    overlay.draw_landmarks(shader)  # last, depth test off: in front of the cloud
    gpu.state.depth_test_set("NONE")
    gpu.state.point_size_set(1.0)


def register_extra():
    global _handle
    if _handle is None and not bpy.app.background:
        _handle = bpy.types.SpaceView3D.draw_handler_add(_draw, (), "WINDOW", "POST_VIEW")


def unregister_extra():
    global _handle
    if _handle is not None:
        bpy.types.SpaceView3D.draw_handler_remove(_handle, "WINDOW")
        _handle = None
    _batches.clear()


classes = ()
