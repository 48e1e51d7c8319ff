"""The automatic mesh method (mesh_choice): scan-only agreement, and the choice it makes."""
import numpy as np

from reliquary import native
from reliquary import reconstruction as R
from reliquary.cloud import PointCloud
from reliquary.mesh_choice import scan_agreement


def plane_mesh(n=20, side=1.0):
    g = np.linspace(0, side, n + 1, dtype=np.float32)
    X, Y = np.meshgrid(g, g, indexing="ij")
    V = np.stack([X.ravel(), Y.ravel(), np.zeros(X.size, np.float32)], 1)
    i, j = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a = (i * (n + 1) + j).ravel()
    F = np.concatenate([np.stack([a, a + n + 1, a + n + 2], 1), np.stack([a, a + n + 2, a + 1], 1)])
    return R.Mesh(V, F.astype(np.int32))


def test_scan_agreement_is_one_on_the_surface_and_zero_off_it():
    m = plane_mesh()
    rng = np.random.default_rng(0)
    pts = np.c_[rng.uniform(0, 1, (5000, 2)), np.zeros(5000)].astype(np.float32)
    a = scan_agreement(m, pts, tau=0.02)
    assert a["coverage"] == 1.0 and a["precision"] > 0.99 and a["score"] > 0.99
    assert scan_agreement(m, pts + np.float32([0, 0, 0.05]), tau=0.02)["score"] == 0.0
    half = pts[pts[:, 0] < 0.5]  # the scan saw half of it: the other half is not supported
    a = scan_agreement(m, half, tau=0.02)
    assert a["coverage"] == 1.0 and 0.45 < a["precision"] < 0.56


def test_auto_keeps_ball_pivoting_on_a_plain_wall():
    rng = np.random.default_rng(1)
    P = np.c_[rng.uniform(0, 1, (20000, 2)), rng.normal(0, 0.001, 20000)].astype(np.float32)
    N = np.tile(np.float32([0, 0, 1]), (len(P), 1))
    m = R.mesh_component(PointCloud(positions=P, normals=N), {"method": "auto", "size": 0.02, "smooth": False})
    ch = m.report["choice"]
    assert ch["tau"] == 0.02 and ch["method"] == m.report["method"] == "ball_pivoting"
    assert ch["scores"]["ball_pivoting"]["coverage"] > 0.99
    assert "poisson" not in ch["scores"]  # covered enough: Poisson is not even tried


def test_auto_keeps_poisson_where_the_balls_fall_through():
    # Radii too small for the sample: ball pivoting leaves most of the surface open, Poisson trimmed
    # to the scan's support covers it; the scan alone tells them apart.
    rng = np.random.default_rng(2)
    d = rng.normal(size=(6000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    c = PointCloud(positions=(0.5 * d).astype(np.float32), normals=d.astype(np.float32))
    m = R.mesh_component(c, {"method": "auto", "sampling": "none", "size": 0.02, "smooth": False,
                             "radii": [0.3], "min_component": 0})
    sc = m.report["choice"]["scores"]
    assert m.report["method"] == "poisson"
    assert sc["poisson"]["coverage"] > 0.98 > sc["ball_pivoting"]["coverage"]
    assert m.report["nonmanifold_edges"] == 0
    nat = native.load()
    d_far = np.asarray(nat.PointIndex(c.positions).nearest(m.vertices)[1])
    unit = 2 * nat.mean_spacing(c.positions, k=1)  # no sampling: twice the mean spacing
    assert m.report["poisson"]["support_m"] == unit and m.report["poisson"]["trimmed_by_distance"] > 0
    assert d_far.max() <= unit + 1e-6  # poisson_support 1: nothing farther from the scan
