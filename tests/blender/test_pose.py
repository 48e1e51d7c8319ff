"""Background test: several scans import at once into one offset; Align (PCA) and Align upright set
the objects' transforms (the data is never rewritten) and carry landmarks and planes along; upright
levels the scan from its own vertical after PCA or a tilt; the panel's text is the pose applied."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

from reliquary import cloud as cloud_io  # noqa: E402

_setup.register()
scene = bpy.context.scene

# a second scan: the sample turned 30 degrees about z and tilted, written as PLY in survey coordinates
room = cloud_io.read(_setup.SAMPLE)
a, b = np.radians(30), np.radians(5)
rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
rx = np.array([[1, 0, 0], [0, np.cos(b), -np.sin(b)], [0, np.sin(b), np.cos(b)]])
turned = room.subset(np.arange(len(room)))
turned.positions = (room.positions.astype(np.float64) @ (rx @ rz).T).astype(np.float32)
tmp = tempfile.mkdtemp(prefix="reliquary-pose-")
cloud_io.write(os.path.join(tmp, "turned.ply"), turned)
cloud_io.write(os.path.join(tmp, "copy.ply"), room)

r = bpy.ops.reliquary.import_scan(directory=tmp, files=[{"name": "turned.ply"}, {"name": "copy.ply"}],
                                  preview_points=4000)
assert r == {"FINISHED"}, r
t, c = bpy.data.objects["turned"], bpy.data.objects["copy"]
assert t["reliquary_points"] == c["reliquary_points"] == len(room)
assert list(scene["reliquary_offset"]) == list(t["reliquary_offset"]) == list(c["reliquary_offset"])
assert t["reliquary_cache"] != c["reliquary_cache"] and all(
    os.path.isfile(o["reliquary_cache"]) for o in (t, c))
data_before = np.array([v.co for v in t.data.vertices])

# --- PCA: the largest spread goes to x, the smallest to z; the mesh data is untouched ------------
_setup.add_landmarks("floor", [_setup.down(1.0, 1.0)])  # a landmark rides along with the pose
lm = [o for o in scene.objects if o.get("reliquary_landmark_group")][0]
lm_before = np.array(lm.location)
assert bpy.ops.reliquary.align(mode="pca") == {"FINISHED"}
assert np.array_equal(np.array([v.co for v in t.data.vertices]), data_before), "align must not rewrite data"
mt = np.array([list(r) for r in t.matrix_world])
assert not np.allclose(mt, np.eye(4))
pts = np.concatenate([_setup.world(o, _setup.full_cloud(o).positions) for o in (t, c)])
cov = np.cov((pts - pts.mean(0)).T)
assert np.allclose(pts.mean(0), 0, atol=1e-3), pts.mean(0)
off = np.abs(cov - np.diag(np.diag(cov))).max()
assert off < 1e-3 * cov.max(), ("aligned covariance must be diagonal", cov)
assert cov[0, 0] >= cov[1, 1] >= cov[2, 2], np.diag(cov)
assert scene.reliquary.pose == "pca"
# the landmark moved with the data: it is still on the floor point it was snapped to
assert not np.allclose(np.array(lm.location), lm_before)
d = np.linalg.norm(pts - np.array(lm.location), axis=1).min()
assert d < 1e-4, d

assert scene.reliquary.pose_applied.startswith("PCA (vertical from the horizontal surfaces; tilt ")

# --- upright levels from the scan's own vertical (here its floor), after PCA or a tilt ------------
assert bpy.ops.reliquary.reset_pose() == {"FINISHED"}
assert np.allclose(np.array([list(r) for r in t.matrix_world]), np.eye(4))
assert scene.reliquary.pose == "none" and scene.reliquary.pose_applied == ""
bpy.data.objects.remove(t)  # two unregistered scans share no vertical: keep the level copy
from reliquary.blender.scene_cloud import object_matrix, set_object_matrix  # noqa: E402
from reliquary.pose import tilt_deg  # noqa: E402

for before in ("pca", "tilt"):
    if before == "pca":
        assert bpy.ops.reliquary.align(mode="pca") == {"FINISHED"}
    else:
        a = np.radians(10)
        set_object_matrix(c, np.array([[1, 0, 0, 0], [0, np.cos(a), -np.sin(a), 0], [0, np.sin(a), np.cos(a), 0],
                                       [0, 0, 0, 1]]))
    m_before = object_matrix(c)
    assert bpy.ops.reliquary.align(mode="upright") == {"FINISHED"}
    mc = object_matrix(c)
    assert tilt_deg(mc, (0, 0, 1)) < 0.5, (before, tilt_deg(mc, (0, 0, 1)))
    if before == "tilt":
        assert tilt_deg(m_before, (0, 0, 1)) > 9.5 and not np.allclose(mc, m_before, atol=1e-3)
    assert scene.reliquary.pose == "upright"
    assert scene.reliquary.pose_applied.startswith("upright (vertical from the horizontal surfaces; tilt 0.0")

# --- bad input: no scans -> a clear error -------------------------------------------------------
for o in list(bpy.data.objects):
    if o.get("reliquary_kind") == "scan":
        bpy.data.objects.remove(o)
try:
    bpy.ops.reliquary.align(mode="pca")
    raise AssertionError("align without scans must fail")
except RuntimeError as exc:
    assert "import a scan first" in str(exc), exc
print("test_pose: OK")
