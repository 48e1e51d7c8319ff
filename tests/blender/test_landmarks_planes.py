"""Background test: landmarks picked by ray and by screen position snap to full-resolution points;
planes fitted from them (RMS, side arrow), offset and flipped; bad landmark sets report errors."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
room = _setup.import_sample(preview_points=5000)
assert os.path.isfile(room["reliquary_cache"]), "the scan must have a full-resolution cache"
assert room["reliquary_cache"].endswith(".ply")
full = _setup.full_cloud(room)
assert len(full) == 35600 and len(room.data.vertices) == 5000
full_world = _setup.world(room, full.positions)

# --- landmarks by ray: straight down onto the floor --------------------------------------------
scene = bpy.context.scene
scene.reliquary.landmark_group = "floor"
_setup.add_landmarks("floor", [_setup.down(0.5, 0.5), _setup.down(3.5, 0.6), _setup.down(3.4, 2.5),
                               _setup.down(0.6, 2.4), _setup.down(1.0, 1.0)])
marks = sorted((o for o in scene.objects if o.get("reliquary_landmark_group") == "floor"), key=lambda o: o.name)
assert len(marks) == 5, [o.name for o in marks]
assert all(o.type == "EMPTY" for o in marks)
assert all(o.users_collection[0].get("reliquary_landmark_group") == "floor" for o in marks)
assert marks[0].users_collection[0].name in bpy.data.collections["Landmarks"].children
for m, (x, y) in zip(marks, [(0.5, 0.5), (3.5, 0.6), (3.4, 2.5), (0.6, 2.4), (1.0, 1.0)]):
    p = np.array(m.location)
    # snapped onto a point of the FULL cloud (not merely the 5000-point preview)
    d = np.linalg.norm(full_world - p, axis=1).min()
    assert d < 1e-5, ("landmark not on a full-resolution point", m.name, d)
    assert abs(p[2] - _setup.FLOOR_Z) < 0.01 and np.hypot(p[0] - x, p[1] - y) < 0.1, (m.name, p)
# full-resolution snapping: at least one landmark sits on a point that is not in the preview
preview_world = _setup.world(room, np.array([v.co for v in room.data.vertices]))
not_in_preview = [np.linalg.norm(preview_world - np.array(m.location), axis=1).min() > 1e-6 for m in marks]
assert any(not_in_preview), "snapping must use the full cloud"

# --- landmarks by screen position + view matrices (an orthographic top view) -------------------
view = np.eye(4)
view[2, 3] = 5.0        # camera at z = -5 looking down -z (world -> camera)
proj = np.eye(4)        # orthographic: x, y in [-4, 4] on screen, depth 0.1..20
proj[0, 0] = proj[1, 1] = 1 / 4.0
proj[2, 2], proj[2, 3] = -2 / 19.9, -(20 + 0.1) / 19.9
W, H = 800, 800
px = lambda x, y: ((x / 4.0 + 1) / 2 * W, (y / 4.0 + 1) / 2 * H)
sx, sy = px(2.0, 1.0)
r = bpy.ops.reliquary.add_landmark(group="screen", screen=(sx, sy), region_size=(W, H),
                                   view_matrix=view.ravel().tolist(), projection_matrix=proj.ravel().tolist())
assert r == {"FINISHED"}, r
sm = [o for o in scene.objects if o.get("reliquary_landmark_group") == "screen"][0]
assert np.hypot(sm.location.x - 2.0, sm.location.y - 1.0) < 0.05 and abs(sm.location.z - _setup.FLOOR_Z) < 0.01, sm.location

# --- a wall from the inside: rays towards -x hit the x = 0 wall ---------------------------------
_setup.add_landmarks("wall-x0", [_setup.towards_minus_x(0.5, -9.5), _setup.towards_minus_x(2.5, -9.5),
                                 _setup.towards_minus_x(2.5, -8.0), _setup.towards_minus_x(0.5, -8.0)])

# --- plane from landmarks --------------------------------------------------------------------
assert bpy.ops.reliquary.plane_from_landmarks(group="floor") == {"FINISHED"}
floor = bpy.data.objects["floor"]
n = np.array(floor.matrix_world.to_3x3().col[2])
assert abs(n[2] - 1) < 1e-3, ("floor normal points up, towards the room", n)
assert abs(floor.matrix_world.translation.z - _setup.FLOOR_Z) < 0.005
assert 0 < floor["reliquary_rms"] < 0.005, floor["reliquary_rms"]
assert floor["reliquary_landmark_count"] == 5
arrow = [c for c in floor.children if c.get("reliquary_plane_arrow")]
assert len(arrow) == 1 and arrow[0].empty_display_type == "SINGLE_ARROW", "the 'in' side is shown by an arrow"
assert floor.users_collection[0].name == "Cutting planes"

assert bpy.ops.reliquary.plane_from_landmarks(group="wall-x0", method="orthogonal") == {"FINISHED"}
wall = bpy.data.objects["wall-x0"]
n = np.array(wall.matrix_world.to_3x3().col[2])
assert n[0] > 0.999, ("wall normal points into the room (+x)", n)
# the paper's z-form cannot fit a vertical wall: a clear error, no object change
before = wall.matrix_world.copy()
try:
    bpy.ops.reliquary.plane_from_landmarks(group="wall-x0", method="z")
    raise AssertionError("z-form on a wall must fail")
except RuntimeError as exc:
    assert "wall-x0" in str(exc), exc
assert wall.matrix_world == before

# moving the plane object moves the plane: refit restores the fit
wall.location.x += 0.3
assert bpy.ops.reliquary.plane_from_landmarks(group="wall-x0") == {"FINISHED"}
assert abs(wall.matrix_world.translation.x) < 0.01

# --- offset and flip -----------------------------------------------------------------------------
assert bpy.ops.reliquary.offset_plane(plane="floor", distance=0.25, name="floor-up") == {"FINISHED"}
up = bpy.data.objects["floor-up"]
assert abs(up.matrix_world.translation.z - (floor.matrix_world.translation.z + 0.25)) < 1e-6
assert up["reliquary_offset_of"] == "floor" and abs(up["reliquary_offset_distance"] - 0.25) < 1e-9
assert bpy.ops.reliquary.flip_plane(plane="floor-up") == {"FINISHED"}
assert up.matrix_world.to_3x3().col[2].z < -0.999

# --- snap landmarks after a user moved one -------------------------------------------------------
m = marks[0]
m.location.z += 0.2
for o in scene.objects:
    o.select_set(False)
m.select_set(True)
assert bpy.ops.reliquary.snap_landmarks() == {"FINISHED"}
assert np.linalg.norm(full_world - np.array(m.location), axis=1).min() < 1e-5
assert abs(m.location.z - _setup.FLOOR_Z) < 0.01, m.location

# --- bad input: two landmarks, collinear landmarks, a ray that misses ----------------------------
_setup.add_landmarks("two", [_setup.down(1.0, 1.0), _setup.down(2.0, 2.0)])
try:
    bpy.ops.reliquary.plane_from_landmarks(group="two")
    raise AssertionError("two landmarks must fail")
except RuntimeError as exc:
    assert "at least 3" in str(exc), exc
_setup.add_landmarks("line", [_setup.down(1.0, 1.0), _setup.down(2.0, 1.0), _setup.down(3.0, 1.0)])
for o in scene.objects:  # make them exactly collinear
    if o.get("reliquary_landmark_group") == "line":
        o.location.y, o.location.z = 1.0, _setup.FLOOR_Z
try:
    bpy.ops.reliquary.plane_from_landmarks(group="line")
    raise AssertionError("collinear landmarks must fail")
except RuntimeError as exc:
    assert "line" in str(exc), exc
assert "line" not in bpy.data.objects
n_before = len(bpy.data.objects)
try:
    bpy.ops.reliquary.add_landmark(group="floor", origin=(10, 10, 10), direction=(0, 0, 1))
    raise AssertionError("a ray into the sky must fail")
except RuntimeError as exc:
    assert "no scan point" in str(exc), exc
assert len(bpy.data.objects) == n_before
# the index for snapping is built on a thread (Place Landmarks starts it), once per cache
from reliquary.blender import cache as cache_mod

cache_mod.clear_memory()
room = bpy.data.objects["room"]
path, offset = cache_mod.cache_path(room), cache_mod.scene_offset(bpy.context.scene)
warm = cache_mod.warm_point_indices([path], offset)
first = cache_mod.point_index(path, offset)  # waits for the thread instead of building again
warm.join(30)
assert not warm.is_alive()
assert cache_mod.point_index(path, offset)[0] is first[0]
assert len(cache_mod._indices) == 1 and not cache_mod._building
print("test_landmarks_planes: OK")
