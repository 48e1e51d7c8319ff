"""Viewport overlays drawn with the GPU module (point_draw.py calls them in its draw handler):

- landmarks as large screen-space dots in front of the cloud (depth test off), the current plane's
  group brighter, flagged ones (landmark_check) red;
- component colours: the colour each component is drawn in after Segment (a palette, or the
  component's own colour once set);
- the kept side: the preview points the active component's planes keep, tinted in its colour,
  so a plane shows which side it keeps instead of drawing every plane as a big grid.

The data functions (landmark_points, kept_mask) need no GPU and are tested in background mode.
"""
import bpy
import numpy as np

# distinct, readable on dark and light backgrounds (Tableau 10 without its grey)
PALETTE = ((0.12, 0.47, 0.71), (1.0, 0.5, 0.05), (0.17, 0.63, 0.17), (0.84, 0.15, 0.16), (0.58, 0.4, 0.74),
           (0.55, 0.34, 0.29), (0.89, 0.47, 0.76), (0.74, 0.74, 0.13), (0.09, 0.75, 0.81), (0.4, 0.76, 0.65),
           (0.99, 0.75, 0.44), (0.65, 0.81, 0.89))
REMAINDER_COLOR = (0.62, 0.62, 0.62)
LANDMARK_SIZE = 14.0  # pixels
LANDMARK_COLOR, LANDMARK_ACTIVE, LANDMARK_WARN = (0.35, 0.85, 1.0), (1.0, 0.9, 0.1), (1.0, 0.15, 0.1)


def palette_color(i):
    return PALETTE[i % len(PALETTE)]


def assign_component_colors(settings):
    """Gives every component whose colour was never set its own palette colour."""
    for i, comp in enumerate(settings.components):
        if not comp.is_property_set("color"):
            comp.color = palette_color(i)


def component_color(scene, obj):
    """The colour a component object is drawn in, or None for a scan (or with the toggle off)."""
    settings = scene.reliquary
    if obj.get("reliquary_kind") != "component" or not settings.component_colors:
        return None
    name = obj.get("reliquary_component", obj.name)
    if name == settings.remainder_name:
        return REMAINDER_COLOR
    for i, comp in enumerate(settings.components):
        if comp.name == name:
            return tuple(comp.color) if comp.is_property_set("color") else palette_color(i)
    return REMAINDER_COLOR


def tint(rgba, color, amount=0.75):
    """Scan colours (N, 4) shaded into `color`: the scan's brightness stays readable."""
    lum = rgba[:, :3] @ np.array([0.3, 0.59, 0.11], dtype=np.float32)
    out = rgba.copy()
    out[:, :3] = (1 - amount) * rgba[:, :3] + amount * np.asarray(color, dtype=np.float32) * (0.45 + 0.75 * lum[:, None])
    np.clip(out, 0.0, 1.0, out=out)
    return out


# --- landmarks ----------------------------------------------------------------------------------

def landmark_points(scene):
    """World positions (K, 3) float32, colours (K, 4) and current-group flags (K,) of the visible
    landmarks: the current plane's group yellow, other groups cyan, flagged ones red."""
    from .landmarks import landmark_objects

    group = scene.reliquary.landmark_group
    pos, col, cur = [], [], []
    for o in landmark_objects(scene):
        if not o.visible_get():
            continue
        pos.append(tuple(o.matrix_world.translation))
        mine = o["reliquary_landmark_group"] == group
        c = LANDMARK_WARN if o.get("reliquary_warning") else (LANDMARK_ACTIVE if mine else LANDMARK_COLOR)
        col.append(c + (1.0,))
        cur.append(mine or bool(o.get("reliquary_warning")))
    return (np.asarray(pos, dtype=np.float32).reshape(-1, 3), np.asarray(col, dtype=np.float32).reshape(-1, 4),
            np.asarray(cur, dtype=bool))


def draw_landmarks(shader):
    """Screen-space squares in front of the cloud: LANDMARK_SIZE px for the current group and
    flagged ones, half that for the other groups; a black rim keeps them readable on any colour."""
    import gpu
    from gpu_extras.batch import batch_for_shader

    pos, col, cur = landmark_points(bpy.context.scene)
    if not len(pos):
        return
    gpu.state.depth_test_set("NONE")  # in front of the cloud
    shader.bind()
    for sel, size in ((~cur, LANDMARK_SIZE / 2), (cur, LANDMARK_SIZE)):
        if not sel.any():
            continue
        outline = np.zeros((int(sel.sum()), 4), dtype=np.float32)
        outline[:, 3] = 1.0
        gpu.state.point_size_set(size + 4)
        batch_for_shader(shader, "POINTS", {"pos": pos[sel], "color": outline}).draw(shader)
        gpu.state.point_size_set(size)
        batch_for_shader(shader, "POINTS", {"pos": pos[sel], "color": col[sel]}).draw(shader)


# --- kept side ----------------------------------------------------------------------------------

_kept = {}  # object name -> (key, kept local positions)
_kept_batch = {}  # (object name, id of the positions, colour) -> GPU batch


def active_component_planes(scene):
    """(component, [(plane world matrix, keep, offset)]) of the active component, or (None, [])."""
    from .scene_cloud import object_matrix

    settings = scene.reliquary
    if settings.edit_remainder or not 0 <= settings.active_component < len(settings.components):
        return None, []
    comp = settings.components[settings.active_component]
    uses = [(object_matrix(u.plane), u.keep, float(u.offset)) for u in comp.planes if u.plane is not None]
    return comp, uses


def kept_mask(world_points, uses):
    """Bool (N,): the points on the kept side of every (matrix, keep, offset) plane."""
    from ..pipeline import plane_of_matrix

    p = np.asarray(world_points, dtype=np.float64)
    inside = np.ones(len(p), dtype=bool)
    for m, keep, offset in uses:
        q, n = plane_of_matrix(m)
        d = (p - q) @ n - offset
        inside &= d >= 0 if keep == "positive" else d <= 0
    return inside


def kept_points(scene, obj):
    """Object-local preview positions (M, 3) float32 the active component keeps, or None."""
    from .scene_cloud import object_matrix, preview_positions

    comp, uses = active_component_planes(scene)
    if comp is None or not uses or obj.get("reliquary_kind") != "scan":
        return None
    key = (obj.data.as_pointer(), len(obj.data.vertices), obj.data.get("reliquary_revision", 0),
           tuple(np.round(object_matrix(obj), 6).ravel()),
           tuple((tuple(np.round(m, 6).ravel()), k, o) for m, k, o in uses))
    hit = _kept.get(obj.name)
    if hit is not None and hit[0] == key:
        return hit[1]
    local = preview_positions(obj)
    m = object_matrix(obj)
    world = local @ m[:3, :3].T + m[:3, 3]
    pts = np.ascontiguousarray(local[kept_mask(world, uses)], dtype=np.float32)
    _kept.clear()
    _kept[obj.name] = (key, pts)
    return pts


def draw_kept_side(shader, objects):
    import gpu
    from gpu_extras.batch import batch_for_shader

    scene = bpy.context.scene
    if not scene.reliquary.show_kept_side:
        return
    comp, _ = active_component_planes(scene)
    if comp is None:
        return
    i = list(scene.reliquary.components).index(comp) if comp in list(scene.reliquary.components) else 0
    color = tuple(comp.color) if comp.is_property_set("color") else palette_color(i)
    gpu.state.blend_set("ALPHA")
    gpu.state.depth_test_set("LESS_EQUAL")
    gpu.state.point_size_set(3.0)
    for obj in objects:
        try:
            pts = kept_points(scene, obj)
        except (ReferenceError, ValueError):
            continue
        if pts is None or not len(pts):
            continue
        bkey = (obj.name, id(pts), color)
        batch = _kept_batch.get(bkey)
        if batch is None:
            rgba = np.empty((len(pts), 4), dtype=np.float32)
            rgba[:, :3], rgba[:, 3] = color, 0.55
            _kept_batch.clear()
            batch = _kept_batch[bkey] = batch_for_shader(shader, "POINTS", {"pos": pts, "color": rgba})
        with gpu.matrix.push_pop():
            gpu.matrix.multiply_matrix(obj.matrix_world)
            shader.bind()
            batch.draw(shader)
    gpu.state.blend_set("NONE")
