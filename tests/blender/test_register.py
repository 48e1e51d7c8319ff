"""Background test: Register Scans sets the scan objects' transforms from their overlap alone (two
stations of a ray-cast synthetic room, each written in its own frame), stores the links on the scene, a
cancelled run changes nothing, and a rerun refines from the current transforms."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

sys.path.insert(0, os.path.join(_setup.SOURCE_DIR, "tests", "python"))
import bpy  # noqa: E402
import numpy as np  # noqa: E402

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary.cloud import PointCloud  # noqa: E402
from test_register import STATIONS, STEPS, TRUTH, _write_station, scan_room  # noqa: E402  (the CLI test's room)

_setup.register()
scene = _setup.fresh_scene()
tmp = tempfile.mkdtemp(prefix="reliquary-register-")
rng = np.random.default_rng(1)
names = []
for i in range(2):
    _write_station(os.path.join(tmp, "st%d.ply" % i), scan_room(rng, STATIONS[i], STEPS[i]), TRUTH[i], STATIONS[i])
    names.append("st%d" % i)

r = bpy.ops.reliquary.import_scan(directory=tmp, files=[{"name": n + ".ply"} for n in names], preview_points=5000)
assert r == {"FINISHED"}, r
a, b = bpy.data.objects["st0"], bpy.data.objects["st1"]
offset = np.array(list(scene["reliquary_offset"]))


def matrix(o):
    return np.array([list(row) for row in o.matrix_world], dtype=np.float64)


# A cancelled run leaves every transform as it was.
r = bpy.ops.reliquary.register_scans(voxel=0.03, cancel_after=0.3)
assert r == {"CANCELLED"}, r
assert np.allclose(matrix(b), np.eye(4)) and "reliquary_registration" not in scene

r = bpy.ops.reliquary.register_scans(voxel=0.03)
assert r == {"FINISHED"}, r
assert np.allclose(matrix(a), np.eye(4)), "the reference keeps its transform"
# b's data (file coordinates - offset) must land where a's file frame has it: inv(T0) T1.
P = cloud_io.read(os.path.join(tmp, "st1.ply")).world_positions() - offset
want = np.linalg.inv(TRUTH[0]) @ TRUTH[1]
Mb = matrix(b)
got = P @ Mb[:3, :3].T + Mb[:3, 3] + offset
exp = (P + offset) @ want[:3, :3].T + want[:3, 3]
rms = float(np.sqrt(np.mean(np.sum((got - exp) ** 2, axis=1))))
assert rms < 0.003, ("registered station off by", rms)

from reliquary.blender.registration import stored_result  # noqa: E402

res = stored_result(scene)
assert res and res["names"] == names and len(res["links"]) == 1 and res["links"][0]["used"], res

# A rerun starts from the current transforms (refine) and stays put.
r = bpy.ops.reliquary.register_scans(voxel=0.03)
assert r == {"FINISHED"}, r
assert np.allclose(matrix(b), Mb, atol=2e-3), (matrix(b), Mb)


def rms_of(M):
    got = P @ M[:3, :3].T + M[:3, 3] + offset
    return float(np.sqrt(np.mean(np.sum((got - exp) ** 2, axis=1))))


from reliquary.blender.scene_cloud import set_object_matrix  # noqa: E402

# Nudged by hand (2 degrees, 6 cm), a rerun in refine mode starts from that transform and comes
# back to the truth; so does the auto mode (some scan has a transform).
nudge = np.eye(4)
c, s_ = np.cos(np.radians(2)), np.sin(np.radians(2))
nudge[:2, :2] = [[c, -s_], [s_, c]]
nudge[:3, 3] = [0.06, -0.02, 0.01]
for mode in ("refine", "auto"):
    set_object_matrix(b, nudge @ Mb)
    assert rms_of(matrix(b)) > 0.03
    r = bpy.ops.reliquary.register_scans(voxel=0.03, mode=mode)
    assert r == {"FINISHED"}, (mode, r)
    assert rms_of(matrix(b)) < 0.003, (mode, rms_of(matrix(b)), stored_result(scene))

# The project file stores the registered poses: Save Project writes each scan's matrix, and a
# Load Project puts it back on the object.
import json  # noqa: E402

path = os.path.join(tmp, "registered.json")
assert bpy.ops.reliquary.save_project(filepath=path) == {"FINISHED"}
saved = {s["name"]: np.array(s["matrix"]) for s in json.load(open(path))["scans"]}
assert np.allclose(saved["st1"], matrix(b), atol=1e-6) and np.allclose(saved["st0"], matrix(a), atol=1e-6), saved
assert rms_of(saved["st1"]) < 0.003
registered = matrix(b)
set_object_matrix(b, np.eye(4))
assert bpy.ops.reliquary.load_project(filepath=path) == {"FINISHED"}
assert np.allclose(matrix(bpy.data.objects["st1"]), registered, atol=1e-6), "the loaded project restores the pose"
print("test_register: OK (rms %.2f mm)" % (1000 * rms))
