"""Background test: Save project / Load project round trip gives the same objects and the same point
counts per component, and the same annotation empties; saving the .blend moves the caches beside
it; a bad project is refused."""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
scene = bpy.context.scene
room = _setup.import_sample(preview_points=3000)
room.rotation_euler.z = 0.01
_setup.floor_and_wall_planes([_setup.down(0.5, 0.5), _setup.down(3.5, 0.6), _setup.down(3.4, 2.5),
                              _setup.down(0.7, 2.6)])
assert bpy.ops.reliquary.offset_plane(plane="floor", distance=1.0, name="waist") == {"FINISHED"}
assert bpy.ops.reliquary.flip_plane(plane="waist") == {"FINISHED"}
bpy.data.objects["wall-x0"].location.x += 0.02  # a user nudge: the saved matrix must win over the fit
for name, uses in [("ground", [("floor", "negative", 0.05)]),
                   ("wall-low", [("wall-x0", "negative", 0.06), ("waist", "positive", 0.0)])]:
    assert bpy.ops.reliquary.add_component(name=name) == {"FINISHED"}
    for plane, keep, offset in uses:
        assert bpy.ops.reliquary.component_add_plane(plane=plane, keep=keep, offset=offset) == {"FINISHED"}
assert bpy.ops.reliquary.add_component(name="corner") == {"FINISHED"}
co = np.array([v.co for v in room.data.vertices])
sel = (co[:, 0] > 3.5) & (co[:, 1] > 2.5)
room.data.vertices.foreach_set("select", sel)
assert bpy.ops.reliquary.component_store_selection(mode="add") == {"FINISHED"}
assert bpy.ops.reliquary.segment() == {"FINISHED"}
from reliquary.blender import web  # noqa: E402

web.add_annotation(bpy.context, "Plinth", "a stone plinth", (2.0, 1.5, -9.3))
web.add_annotation(bpy.context, "Plinth", "the same label twice", (1.0, 0.5, -9.0))
web.add_annotation(bpy.context, "Door", "", (0.0, 1.5, -9.0))
ann_before = web.scene_annotations(scene)
assert sorted(a["label"] for a in ann_before) == ["Door", "Plinth", "Plinth"], ann_before


def snapshot():
    objs = {}
    for o in scene.objects:
        if o.get("reliquary_kind") or o.get("reliquary_plane") or o.get("reliquary_landmark_group"):
            objs[o.name] = (o.get("reliquary_kind") or ("plane" if o.get("reliquary_plane") else "landmark"),
                            np.round(np.array([list(r) for r in o.matrix_world]), 6).tolist(),
                            o.get("reliquary_points"))
    comps = [(c.name, c.points, c.manual, [(u.plane.name, u.keep, round(u.offset, 6)) for u in c.planes])
             for c in scene.reliquary.components]
    return objs, comps, scene.reliquary.remainder_points


before = snapshot()
assert before[0]["corner"][2] > 0 and before[0]["ground"][2] > 0 and before[0]["wall-low"][2] > 0, before

tmp = tempfile.mkdtemp(prefix="reliquary-project-")
path = os.path.join(tmp, "room.json")
assert bpy.ops.reliquary.save_project(filepath=path) == {"FINISHED"}
data = json.load(open(path))
assert data["version"] == 2 and [s["name"] for s in data["scans"]] == ["room"]
assert len(data["landmarks"]["floor"]) == 4 and [p["name"] for p in data["planes"]] == ["floor", "wall-x0", "waist"]
assert data["planes"][2]["offset_of"] == "floor" and data["components"][2]["manual"]["mode"] == "add"
assert data["annotations"] == ann_before, (data["annotations"], ann_before)

# wreck the scene, then load: everything comes back
bpy.data.objects.remove(bpy.data.objects["waist"])
scene.reliquary.components.remove(0)
bpy.data.objects["floor.lm01"].location.z += 1
bpy.data.objects.remove(bpy.data.objects["Door"])  # and the annotations: one gone, one moved, one new
bpy.data.objects["Plinth"].location.x += 1
web.add_annotation(bpy.context, "Stray", "not in the project", (1.0, 1.0, -9.0))
assert bpy.ops.reliquary.load_project(filepath=path) == {"FINISHED"}
ann_after = web.scene_annotations(scene)
assert len(ann_after) == 3 and [(a["label"], a["text"]) for a in ann_after] == [(a["label"], a["text"]) for a in ann_before], ann_after
np.testing.assert_allclose([a["position"] for a in ann_after], [a["position"] for a in ann_before], atol=1e-6)
assert bpy.ops.reliquary.segment() == {"FINISHED"}
after = snapshot()
assert sorted(after[0]) == sorted(before[0]), (sorted(after[0]), sorted(before[0]))
for name in before[0]:
    assert after[0][name] == before[0][name], (name, after[0][name], before[0][name])
assert after[1] == before[1], (after[1], before[1])
assert after[2] == before[2]

# saving the .blend moves the caches from the temp folder beside it
blend = os.path.join(tmp, "room.blend")
bpy.ops.wm.save_as_mainfile(filepath=blend)
cache_dir = os.path.join(tmp, "room_reliquary")
for o in scene.objects:
    if o.get("reliquary_cache"):
        assert os.path.dirname(o["reliquary_cache"]) == cache_dir, o["reliquary_cache"]
        assert os.path.isfile(o["reliquary_cache"])
bpy.ops.wm.open_mainfile(filepath=blend)
scene = bpy.context.scene
assert all(os.path.dirname(o["reliquary_cache"]) == cache_dir for o in scene.objects if o.get("reliquary_cache"))
assert bpy.ops.reliquary.segment() == {"FINISHED"}, "the reopened file segments from its caches"
assert [c.points for c in scene.reliquary.components] == [c[1] for c in before[1]]

# caches replaced by that segmentation survive the save (an undo may bring their objects back),
# and go when the file is opened again (fresh undo history)
def cache_files():
    return sorted(f for f in os.listdir(cache_dir) if f.endswith(".ply"))

referenced = sorted(os.path.basename(o["reliquary_cache"]) for o in bpy.data.objects if o.get("reliquary_cache"))
bpy.ops.wm.save_mainfile(filepath=blend)
assert len(cache_files()) > len(referenced), (cache_files(), referenced)
bpy.ops.wm.open_mainfile(filepath=blend)
assert cache_files() == referenced, (cache_files(), referenced)
scene = bpy.context.scene

# bad projects: a clear error naming the key, and the scene is left alone
objects = sorted(o.name for o in bpy.data.objects)
for broken, needle in [
    (dict(data, version=3), "version: expected 1 or 2"),
    (dict(data, planes=[dict(data["planes"][0], method="cubic")] + data["planes"][1:]), "planes[0].method"),
    (dict(data, components=[{"name": "x", "planes": [{"plane": "nope"}]}]), "components[0].planes[0].plane"),
    (dict(data, landmarks=dict(data["landmarks"], floor=data["landmarks"]["floor"][:2])), "at least 3 landmarks"),
]:
    bad = os.path.join(tmp, "bad.json")
    json.dump(broken, open(bad, "w"))
    try:
        bpy.ops.reliquary.load_project(filepath=bad)
        raise AssertionError("must fail: " + needle)
    except RuntimeError as exc:
        assert needle in str(exc), (needle, str(exc))
    assert sorted(o.name for o in bpy.data.objects) == objects

# the seams step's settings and the openings travel through Load and Save (the doorway stays open)
opened = dict(data, seams={"gap": 0.08, "max_area": 1.5, "enabled": False},
              openings=[{"name": "doorway", "min": [0.0, -0.1, -10.0], "max": [1.0, 0.1, -8.0]}])
seams_path = os.path.join(tmp, "seams.json")
json.dump(opened, open(seams_path, "w"))
assert bpy.ops.reliquary.load_project(filepath=seams_path) == {"FINISHED"}
assert not scene.reliquary.finish.seams
assert bpy.ops.reliquary.save_project(filepath=seams_path) == {"FINISHED"}
again = json.load(open(seams_path))
assert again["openings"] == opened["openings"], again.get("openings")
assert again["seams"]["gap"] == 0.08 and again["seams"]["max_area"] == 1.5 and again["seams"]["enabled"] is False
bad = os.path.join(tmp, "bad-seams.json")
json.dump(dict(data, seams={"gap": -1}), open(bad, "w"))
try:
    bpy.ops.reliquary.load_project(filepath=bad)
    raise AssertionError("must fail: seams.gap")
except RuntimeError as exc:
    assert "seams.gap" in str(exc), str(exc)

# a bug inside a plain operator is reported as an error (RuntimeError from bpy.ops), never a
# Python traceback escaping into Blender, and the file on disk is left as it was
from reliquary.blender import scene_project

saved = open(path).read()
real_export = scene_project.export_project
scene_project.export_project = lambda context: 1 / 0
try:
    bpy.ops.reliquary.save_project(filepath=path)
    raise AssertionError("must report the bug")
except RuntimeError as exc:
    assert "Save Project failed: ZeroDivisionError" in str(exc), str(exc)
finally:
    scene_project.export_project = real_export
assert open(path).read() == saved
print("test_project: OK")
