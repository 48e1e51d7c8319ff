"""Background test of the by-hand UI (issue 18) on the sample room: landmark warnings, undo and
numbering; the landmark overlay data; component colours and the kept side; plane squares sized
to their landmarks; colour in Solid shading; export beside the project when the .blend is
unsaved; a hole framed from its open side; the walk with collision; caches shared between
Save As copies (hard links), copied when asked, found again by content, re-imported when lost.

The sample room: floor z = -10, walls x = 0, x = 4, y = 0, y = 3 up to z = -7.5, a plinth top
1.5..2.5 x 1.2..1.8 at z = -9.4 (see _setup.py)."""
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.fresh_scene()
_setup.register()
from reliquary.blender import cache, finish, landmarks, overlay, viewport, walk  # noqa: E402
from reliquary.blender.objects import create_mesh_object, MODEL  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402

room = _setup.import_sample(preview_points=5000)
scene = bpy.context.scene
ctx = bpy.context

# --- landmarks: a click on the plinth while placing floor landmarks is flagged ---------------
_setup.add_landmarks("floor", [_setup.down(0.5, 0.5), _setup.down(3.5, 0.6), _setup.down(3.4, 2.5)])
marks = landmarks.landmark_objects(scene, "floor")
assert [m.name for m in marks] == ["floor.lm01", "floor.lm02", "floor.lm03"], [m.name for m in marks]
assert not any(m.get("reliquary_warning") for m in marks), "clicks on the floor are not flagged"
_setup.add_landmarks("floor", [_setup.down(2.0, 1.5)])  # lands on the plinth top, 0.6 m above the floor
plinth = scene.objects["floor.lm04"]
assert abs(plinth.location.z - (-9.4)) < 0.02, plinth.location
w = plinth.get("reliquary_warning", "")
assert "off the plane of the other 3 landmarks" in w and w.startswith("0.6"), w
# the overlay draws it red, the group's others in the current group's colour
scene.reliquary.landmark_group = "floor"
pos, col, cur = overlay.landmark_points(scene)
assert len(pos) == 4 and np.allclose(col[3, :3], overlay.LANDMARK_WARN) and np.allclose(col[0, :3], overlay.LANDMARK_ACTIVE)
assert cur.all()  # all drawn large: the current group
scene.reliquary.landmark_group = "other"
assert overlay.landmark_points(scene)[2].tolist() == [False, False, False, True]  # the flagged one stays large
scene.reliquary.landmark_group = "floor"
# drop it: the last landmark of the group goes; the next one gets the next free number
assert bpy.ops.reliquary.remove_landmark() == {"FINISHED"}
assert "floor.lm04" not in scene.objects
_setup.add_landmarks("floor", [_setup.down(0.6, 2.4)])
assert [m.name for m in landmarks.landmark_objects(scene, "floor")][-1] == "floor.lm04"
assert not scene.objects["floor.lm04"].get("reliquary_warning")
# a deleted middle landmark never makes a name twice
bpy.ops.reliquary.remove_landmark(name="floor.lm02")
_setup.add_landmarks("floor", [_setup.down(1.0, 1.0)])
assert [m.name for m in landmarks.landmark_objects(scene, "floor")] == ["floor.lm01", "floor.lm03", "floor.lm04",
                                                                          "floor.lm05"]
# keep a flagged one: the warning goes, the landmark stays
_setup.add_landmarks("floor", [_setup.down(2.0, 1.5)])
assert scene.objects["floor.lm06"].get("reliquary_warning")
assert bpy.ops.reliquary.remove_landmark(name="floor.lm06", keep=True) == {"FINISHED"}
assert "reliquary_warning" not in scene.objects["floor.lm06"]
# the next floor click agrees with the others: the kept plinth landmark is flagged as the odd one
_setup.add_landmarks("floor", [_setup.down(3.0, 2.2)])
assert not scene.objects["floor.lm07"].get("reliquary_warning")
assert scene.objects["floor.lm07"]["reliquary_flagged_other"] == "floor.lm06"
assert "off the plane of the other 5 landmarks" in scene.objects["floor.lm06"]["reliquary_warning"]
bpy.ops.reliquary.remove_landmark(name="floor.lm07")
bpy.ops.reliquary.remove_landmark(name="floor.lm06")
# a snap far from the ray hit is flagged too (bpy-free check)
from reliquary.landmark_check import check_landmark  # noqa: E402
c = check_landmark([0, 0, 0], hit=[0.3, 0, 0])
assert c["ray_gap"] == 0.3 and "snapped 0.30 m" in c["warnings"][0], c
assert check_landmark([0, 0, 0.01], None, [[0, 0, 0], [1, 0, 0], [0, 1, 0]])["warnings"] == []
assert check_landmark([0, 0, 1], None, [[0, 0, 0], [1, 0, 0], [2, 0, 0]])["plane_distance"] is None  # collinear
# nearly collinear (a partition's landmarks up one vertical line): the plane could turn, no test
assert check_landmark([3.0, 4.5, 2.6], None, [[3.008, 4.10, 0.42], [3.004, 4.109, 1.09], [3.006, 4.098, 1.80]])[
    "plane_distance"] is None

# --- planes: a square the size of its landmarks, not of the whole scene ----------------------
_setup.add_landmarks("wall-x0", [_setup.towards_minus_x(0.5, -9.5), _setup.towards_minus_x(2.5, -9.5),
                                 _setup.towards_minus_x(1.5, -8.0)])
assert bpy.ops.reliquary.plane_from_landmarks(group="floor") == {"FINISHED"}
assert bpy.ops.reliquary.plane_from_landmarks(group="wall-x0") == {"FINISHED"}
floor = bpy.data.objects["floor"]
assert len(floor.data.vertices) == 4 and len(floor.data.polygons) == 1
side = max(floor.dimensions[0], floor.dimensions[1])
assert 2.5 < side < 4.5, side  # landmarks spread ~3.3 m (+0.5 m margin), the room's diagonal is 5.4 m

# --- components: their own colours; the kept side of the active one --------------------------
assert bpy.ops.reliquary.add_component(name="ground") == {"FINISHED"}
assert bpy.ops.reliquary.component_add_plane(plane="floor", keep="negative", offset=0.05) == {"FINISHED"}
assert bpy.ops.reliquary.add_component(name="wall-1") == {"FINISHED"}
assert bpy.ops.reliquary.component_add_plane(plane="wall-x0", keep="negative", offset=0.05) == {"FINISHED"}
comps = scene.reliquary.components
assert tuple(comps["ground"].color) != tuple(comps["wall-1"].color)
scene.reliquary.active_component = 0
kept = overlay.kept_points(scene, room)
full_preview = np.array([list(v.co) for v in room.data.vertices])
world_preview = _setup.world(room, full_preview)
fm = np.array([list(r) for r in floor.matrix_world])
nz = fm[:3, 2] / np.linalg.norm(fm[:3, 2])
n_floor = int((((world_preview - fm[:3, 3]) @ nz) <= 0.05).sum())  # keep "negative", offset 5 cm
assert 1000 < n_floor < 3000, n_floor
assert kept is not None and len(kept) == n_floor, (None if kept is None else len(kept), n_floor)
assert bpy.ops.reliquary.segment() == {"FINISHED"}
objs = {o["reliquary_component"]: o for o in scene.objects if o.get("reliquary_kind") == "component"}
cg, cw, cr = (overlay.component_color(scene, objs[n]) for n in ("ground", "wall-1", scene.reliquary.remainder_name))
assert cg == tuple(comps["ground"].color) and cw != cg and cr == overlay.REMAINDER_COLOR
scene.reliquary.component_colors = False
assert overlay.component_color(scene, objs["ground"]) is None  # the toggle: scan colours
scene.reliquary.component_colors = True
rgba = np.full((2, 4), 0.5, dtype=np.float32)
t = overlay.tint(rgba, (1.0, 0.0, 0.0))
assert t[0, 0] > t[0, 1] + 0.3, t

# --- meshes: the colour attribute shows in Solid shading --------------------------------------
for _, sp in viewport.view3d_spaces():
    sp.shading.color_type = "MATERIAL"
v, f = np.array([[0, 0, -10], [4, 0, -10], [4, 3, -10], [0, 3, -10]], np.float32), np.array([[0, 1, 2], [0, 2, 3]])
create_mesh_object(ctx, "probe", Mesh(v, f, colors=np.full((4, 3), 200, np.uint8)), MODEL, "mesh", component="probe")
spaces = [sp for _, sp in viewport.view3d_spaces()]
assert spaces and all(sp.shading.color_type == "VERTEX" for sp in spaces), [sp.shading.color_type for sp in spaces]
assert scene.display.shading.color_type == "VERTEX"
bpy.data.objects.remove(bpy.data.objects["probe"])

# --- export path beside the project while the .blend is unsaved -------------------------------
tmp = tempfile.mkdtemp(prefix="reliquary-byhand-")
assert not bpy.data.filepath
scene["reliquary_project_path"] = os.path.join(tmp, "proj", "room.json")
assert finish.export_path(ctx, "//model.glb") == os.path.join(tmp, "proj", "model.glb")
del scene["reliquary_project_path"]
assert finish.export_path(ctx, "//model.glb") == os.path.join(os.path.dirname(_setup.SAMPLE), "model.glb")
assert finish.export_path(ctx, os.path.join(tmp, "a.glb")) == os.path.join(tmp, "a.glb")

# --- a hole framed from its open side (bpy-free walkthrough.open_viewpoint) --------------------
from reliquary.walkthrough import Walker, open_viewpoint, walkthrough_view  # noqa: E402
sys.path.insert(0, os.path.join(_setup.SOURCE_DIR, "tests", "web"))
from room import box_room  # noqa: E402

rv, rf, rc = box_room(cells=0.2)  # 6 x 4 x 3 room, a 1 x 0.4 x 1 m box against the y = 4 wall at x 2.5..3.5
# a hole low in the y = 0 wall with a panel (a box of bones' front) 0.5 m in front of it
panel = np.array([[2.6, 0.5, 0.2], [3.4, 0.5, 0.2], [3.4, 0.5, 1.0], [2.6, 0.5, 1.0]])
pv = np.vstack([rv, panel])
pf = np.vstack([rf, len(rv) + np.array([[0, 1, 2], [0, 2, 3]])])
view = open_viewpoint(pv, pf, centre=[3.0, 0.01, 0.6], normal=[0, 1, 0], distance=1.5, towards=[3, 2, 1.5])
assert view["free"] >= 1.5 and view["tilt"] > 0 and view["eye"][1] > 0.5, view  # past the panel, in the room
face_on = open_viewpoint(rv, rf, centre=[3.0, 0.01, 0.6], normal=[0, 1, 0], distance=1.5, towards=[3, 2, 1.5])
assert face_on["tilt"] == 0, face_on  # without the panel: face-on
# an unobstructed hole in the x = 0 wall: face-on, from the room's side
view = open_viewpoint(rv, rf, centre=[0.01, 2.0, 1.5], normal=[-1, 0, 0], distance=1.5, towards=[3, 2, 1.5])
assert view["tilt"] == 0 and view["eye"][0] > 1.0 and np.allclose(view["direction"], [-1, 0, 0]), view

# --- the walkthrough camera in the open, the walk stops at walls -------------------------------
wv = walkthrough_view(rv, rf)
assert abs(wv["location"][2] - 1.6) < 1e-6 and wv["clearance"] > 0.5 and wv["free_distance"] > 3.0, wv
model = create_mesh_object(ctx, "Model", Mesh(rv.astype(np.float32), rf, colors=rc), MODEL, "model")
finish.add_camera(ctx, wv)
viewport.set_walk_navigation(1.6)
assert bpy.context.preferences.inputs.walk_navigation.use_gravity
walker = walk.make_walker(scene)
cam = scene.camera
walk.set_heading(cam, 0.0, 0.0)  # towards +x: the x = 6 wall
for _ in range(200):
    walk.step_camera(cam, walker, 1, 0, 0.05)
assert 5.6 < cam.location.x < 5.8 and abs(cam.location.z - 1.6) < 1e-3, tuple(cam.location)
walk.set_heading(cam, np.pi / 2, 0.0)  # towards +y, sliding into the corner
cam.location = (3.0, 2.0, 1.6)
for _ in range(200):
    walk.step_camera(cam, walker, 1, 0, 0.05)
assert 3.2 < cam.location.y < 3.4, tuple(cam.location)  # stopped by the 1 m box in front of the wall
bpy.data.objects.remove(model)

# --- caches: Save As shares them (hard links), pack copies, a lost one is found or re-imported --
a = os.path.join(tmp, "a.blend")
bpy.ops.wm.save_as_mainfile(filepath=a)
files_a = {o.name: o["reliquary_cache"] for o in bpy.data.objects if o.get("reliquary_cache")}
assert all(os.path.dirname(p) == os.path.join(tmp, "a_reliquary") for p in files_a.values()), files_a
assert all(bpy.data.objects[n].get("reliquary_cache_hash") for n in files_a)
b = os.path.join(tmp, "b.blend")
bpy.ops.wm.save_as_mainfile(filepath=b)
files_b = {o.name: o["reliquary_cache"] for o in bpy.data.objects if o.get("reliquary_cache")}
for n, p in files_b.items():
    assert os.path.dirname(p) == os.path.join(tmp, "b_reliquary"), p
    assert os.path.samefile(p, files_a[n]), "Save As must share the cache, not copy it: %s" % p
    assert os.stat(p).st_nlink == 2
bpy.context.scene.reliquary.pack_caches = True
c_blend = os.path.join(tmp, "c.blend")
bpy.ops.wm.save_as_mainfile(filepath=c_blend)
for o in bpy.data.objects:
    if o.get("reliquary_cache"):
        assert not os.path.samefile(o["reliquary_cache"], files_a[o.name]), "pack_caches copies"
shutil.rmtree(os.path.join(tmp, "c_reliquary"))  # (else the lost cache below is found again there, by content)
# the copy still works when the first file's caches are deleted
shutil.rmtree(os.path.join(tmp, "a_reliquary"))
bpy.ops.wm.open_mainfile(filepath=b)
assert not cache.missing_caches(bpy.context.scene)
assert bpy.ops.reliquary.segment() == {"FINISHED"}, "b.blend segments from its own (shared) caches"
# moved out of place: found again by content hash in a sibling cache folder
bpy.ops.wm.save_mainfile(filepath=b)
scan = bpy.data.objects["room"]
old = scan["reliquary_cache"]
other = os.path.join(tmp, "x_reliquary")
os.makedirs(other)
shutil.move(old, os.path.join(other, "renamed.ply"))
bpy.ops.wm.open_mainfile(filepath=b)
scan = bpy.data.objects["room"]
assert scan["reliquary_cache"] == os.path.join(other, "renamed.ply"), scan["reliquary_cache"]
# gone everywhere: a clear message naming the way back, and Re-import reads the source again
os.remove(os.path.join(other, "renamed.ply"))
bpy.ops.wm.open_mainfile(filepath=b)
scan = bpy.data.objects["room"]
assert [o.name for o in cache.missing_caches(bpy.context.scene)] == ["room"]
try:
    cache.cache_path(scan)
    raise AssertionError("a missing cache must be an error")
except ValueError as exc:
    assert "is missing; re-import it from" in str(exc), exc
assert bpy.ops.reliquary.reimport_cache(name="room") == {"FINISHED"}
assert os.path.isfile(scan["reliquary_cache"]) and not cache.missing_caches(bpy.context.scene)
assert len(_setup.full_cloud(scan)) == 35600
shutil.rmtree(tmp)
print("test_ui_byhand: OK")
