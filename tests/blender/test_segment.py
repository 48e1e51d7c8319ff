"""Background test: components from planes, sides, offsets and a manual selection; segmentation on
the full-resolution cloud matches a numpy reference; cancel leaves the scene unchanged."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
scene = bpy.context.scene
room = _setup.import_sample(preview_points=5000)
full = _setup.full_cloud(room)
_setup.floor_and_wall_planes([_setup.down(0.5, 0.5), _setup.down(3.5, 0.6), _setup.down(3.4, 2.5)])
assert bpy.ops.reliquary.offset_plane(plane="wall-x0", distance=0.05, name="wall-x0-in") == {"FINISHED"}

# plinth: a manual-only component from an edit-mode style selection on the preview
assert bpy.ops.reliquary.add_component(name="plinth") == {"FINISHED"}
co = np.array([v.co for v in room.data.vertices], dtype=np.float32)
sel = (co[:, 2] > -9.45) & (co[:, 0] > 1.45) & (co[:, 0] < 2.55) & (co[:, 1] > 1.15) & (co[:, 1] < 1.85)
assert sel.sum() > 50, sel.sum()
room.data.vertices.foreach_set("select", sel)
assert bpy.ops.reliquary.component_store_selection(mode="add") == {"FINISHED"}
assert scene.reliquary.components["plinth"].manual == "add"

assert bpy.ops.reliquary.add_component(name="ground") == {"FINISHED"}
assert bpy.ops.reliquary.component_add_plane(plane="floor", keep="negative", offset=0.05) == {"FINISHED"}
assert bpy.ops.reliquary.add_component(name="wall-1") == {"FINISHED"}
assert bpy.ops.reliquary.component_add_plane(plane="wall-x0-in", keep="negative") == {"FINISHED"}
scene.reliquary.remainder_name = "rest"


def plane(name):
    m = np.array([list(r) for r in bpy.data.objects[name].matrix_world])
    return m[:3, 3], m[:3, 2] / np.linalg.norm(m[:3, 2])


def reference(matrix):
    """Labels by numpy: plinth (nearest preview vertex selected), ground, wall-1, rest."""
    world = full.positions.astype(np.float64) @ matrix[:3, :3].T + matrix[:3, 3]
    labels = np.zeros(len(world), dtype=np.int32)
    # brute-force nearest preview vertex, for the points near the selection only (elsewhere the
    # nearest preview vertex, a few cm away, is unselected)
    lo, hi = co[sel].min(axis=0) - 0.2, co[sel].max(axis=0) + 0.2
    near = np.flatnonzero(np.all((full.positions > lo) & (full.positions < hi), axis=1))
    nearest = ((full.positions[near, None, :] - co[None, :, :]) ** 2).sum(-1).argmin(1)
    labels[near[sel[nearest]]] = 1
    q, n = plane("floor")
    labels[(labels == 0) & ((world - q) @ n - 0.05 <= 0)] = 2
    q, n = plane("wall-x0-in")
    labels[(labels == 0) & ((world - q) @ n <= 0)] = 3
    return labels


def counts():
    return {o.name: o["reliquary_points"] for o in scene.objects if o.get("reliquary_kind") == "component"}


assert bpy.ops.reliquary.segment() == {"FINISHED"}
ref = np.bincount(reference(np.eye(4)), minlength=4)
got = counts()
assert set(got) == {"plinth", "ground", "wall-1", "rest"}, got
assert [got["rest"], got["plinth"], got["ground"], got["wall-1"]] == ref.tolist(), (got, ref)
assert sum(got.values()) == len(full)
assert ref[1] > 600 and ref[2] > 10000 and ref[3] > 4000, ref
assert [c.points for c in scene.reliquary.components] == ref[1:].tolist()
assert scene.reliquary.remainder_points == ref[0]
for name in got:
    obj = bpy.data.objects[name]
    assert obj.users_collection[0].name == "Components"
    assert os.path.isfile(obj["reliquary_cache"]), obj["reliquary_cache"]
    assert len(_setup.full_cloud(obj)) == got[name]
    assert obj.modifiers[0].type == "NODES" and "Col" in obj.data.color_attributes
assert room.hide_get(), "the scan is hidden once split into components"

# move the scan: planes stay in the world, the scan's points move under them
room.hide_set(False)
room.rotation_euler = (0.03, 0.0, 0.02)
bpy.context.view_layer.update()
m = np.array([list(r) for r in room.matrix_world])
assert bpy.ops.reliquary.segment() == {"FINISHED"}
ref2 = np.bincount(reference(m), minlength=4)
got = counts()
assert [got["rest"], got["plinth"], got["ground"], got["wall-1"]] == ref2.tolist(), (got, ref2)
assert 0 < ref2[2] < 0.9 * ref[2], ("tilting the scan takes part of the floor out of the ground slab", ref2, ref)
assert len([o for o in scene.objects if o.get("reliquary_kind") == "component"]) == 4, "results replaced"
# components are in the world frame: their objects sit at identity and their points match
ground = _setup.full_cloud(bpy.data.objects["ground"])
world = full.positions.astype(np.float64) @ m[:3, :3].T + m[:3, 3]
q, n = plane("floor")
assert np.all((ground.world_positions() - np.array(scene["reliquary_offset"])) @ n - (q @ n) <= 0.05 + 1e-4)

# --- cancel: nothing changes, no cache file left behind -------------------------------------------
cache_dir = os.path.dirname(room["reliquary_cache"])
files_before = sorted(os.listdir(cache_dir))
objects_before = sorted(o.name for o in bpy.data.objects)
counts_before = counts()
r = bpy.ops.reliquary.segment(cancel_after=0.8)
assert r == {"CANCELLED"}, r
assert sorted(o.name for o in bpy.data.objects) == objects_before
assert counts() == counts_before
assert sorted(os.listdir(cache_dir)) == files_before, "a cancelled job must not leave cache files"
r = bpy.ops.reliquary.import_scan(filepath=_setup.SAMPLE, cancel_after=0.3)
assert r == {"CANCELLED"}, r
assert sorted(o.name for o in bpy.data.objects) == objects_before
assert sorted(os.listdir(cache_dir)) == files_before

# --- bad input: an empty plane slot, the remainder named like a component -----------------------
scene.reliquary.components["wall-1"].planes.add()
try:
    bpy.ops.reliquary.segment()
    raise AssertionError("an empty plane slot must fail")
except RuntimeError as exc:
    assert "wall-1" in str(exc) and "empty plane" in str(exc), exc
scene.reliquary.components["wall-1"].planes.remove(1)
scene.reliquary.remainder_name = "ground"
try:
    bpy.ops.reliquary.segment()
    raise AssertionError("remainder clash must fail")
except RuntimeError as exc:
    assert "remainder" in str(exc), exc
assert counts() == counts_before
print("test_segment: OK")
