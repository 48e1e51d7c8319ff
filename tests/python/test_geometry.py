"""_native pose / plane / segmentation / sampling bindings: shapes, dtypes, known answers, errors."""
import numpy as np
import pytest

from reliquary import native
from reliquary.pipeline import rotation_about

nat = native.load()


def box(R, t, n=20000, seed=0):
    p = np.random.default_rng(seed).uniform(-1, 1, (n, 3)) * [4, 2, 1]
    return (p @ R.T + t).astype(np.float32)


def test_pca_frame_rotated_box():
    R = rotation_about([1, 2, 3], 0.7)
    P = box(R, [10, -5, 3])
    f = nat.pca_frame(P)
    assert f["center"].shape == (3,) and f["center"].dtype == np.float64
    assert f["rotation"].shape == (3, 3) and f["matrix"].shape == (4, 4)
    for a in range(3):
        assert abs(f["rotation"][a] @ R[:, a]) > 0.999
    assert np.all(np.diff(f["eigenvalues"]) < 0)
    aligned = (P - f["center"]) @ f["rotation"].T
    homog = np.c_[P.astype(np.float64), np.ones(len(P))] @ f["matrix"].T
    np.testing.assert_allclose(homog[:, :3], aligned, atol=1e-9)
    assert np.ptp(aligned[:, 0]) > 7.9 and np.ptp(aligned[:, 2]) < 2.1


def test_pca_frame_upright_keeps_z_and_progress():
    P = box(rotation_about([0, 0, 1], 0.4), [0, 0, 0])
    seen = []
    f = nat.pca_frame(P, upright=True, progress=lambda x: seen.append(x) or True)
    np.testing.assert_array_equal(f["rotation"][2], [0, 0, 1])
    assert abs(f["rotation"][0] @ [np.cos(0.4), np.sin(0.4), 0]) > 0.999
    assert seen and seen[-1] == 1.0
    from reliquary.errors import Cancelled
    with pytest.raises(Cancelled):
        nat.pca_frame(P, progress=lambda x: False)
    with pytest.raises(ValueError, match="empty"):
        nat.pca_frame(np.zeros((0, 3), np.float32))
    with pytest.raises(ValueError, match=r"positions: expected \(N, 3\)"):
        nat.pca_frame(np.zeros((5, 4), np.float32))


def test_fit_plane_known_plane_and_wall():
    rng = np.random.default_rng(1)
    xy = rng.uniform(-5, 5, (10, 2))
    pts = np.c_[xy, -xy.sum(1) - 1]                      # x + y + z + 1 = 0
    for method in ("orthogonal", "z"):
        f = nat.fit_plane(pts, method=method)
        np.testing.assert_allclose(f["normal"], np.ones(3) / np.sqrt(3), atol=1e-12)
        assert abs(f["point"].sum() + 1) < 1e-12 and f["rms"] < 1e-12
        assert f["residuals"].shape == (10,) and f["method"] == method
    wall = np.array([[2, 0, 0], [2, 3, 0], [2, 0, 2.5], [2, 3, 2.5]], float)
    f = nat.fit_plane(wall)
    np.testing.assert_allclose(f["normal"], [1, 0, 0], atol=1e-12)
    with pytest.raises(ValueError, match="method 'z'.*90.00 degrees.*orthogonal"):
        nat.fit_plane(wall, method="z")


def test_fit_plane_errors():
    with pytest.raises(ValueError, match="at least 3 landmarks, got 2"):
        nat.fit_plane(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="coincident"):
        nat.fit_plane(np.ones((3, 3)))
    with pytest.raises(ValueError, match="collinear"):
        nat.fit_plane(np.array([[0, 0, 0], [1, 1, 1], [3, 3, 3.0]]))
    with pytest.raises(ValueError, match="not finite"):
        nat.fit_plane(np.array([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]]))
    with pytest.raises(ValueError, match="'orthogonal' or 'z'"):
        nat.fit_plane(np.eye(3), method="svd")


def test_segment_first_match_wins_with_offsets():
    P = np.c_[np.arange(10), np.zeros(10), np.zeros(10)].astype(np.float32)
    comps = [
        [dict(point=(2, 0, 0), normal=(1, 0, 0), offset=1.0), dict(point=(5, 0, 0), normal=(2, 0, 0), keep="negative")],
        [dict(point=(4, 0, 0), normal=(1, 0, 0), keep="positive")],
        [dict(point=(3, 0, 0), normal=(1, 0, 0), offset=-2.0, keep="negative")],
    ]
    s = nat.segment(P, comps)
    assert s["labels"].dtype == np.int32 and s["counts"].dtype == np.int64
    np.testing.assert_array_equal(s["labels"], [3, 3, 0, 1, 1, 1, 2, 2, 2, 2])
    np.testing.assert_array_equal(s["counts"], [1, 3, 4, 2])


def test_segment_errors():
    P = np.zeros((3, 3), np.float32)
    with pytest.raises(ValueError, match="keep"):
        nat.segment(P, [[dict(point=(0, 0, 0), normal=(0, 0, 1), keep="up")]])
    with pytest.raises(ValueError, match="unknown key 'offest'"):
        nat.segment(P, [[dict(point=(0, 0, 0), normal=(0, 0, 1), offest=1)]])
    with pytest.raises(ValueError, match=r"offset: expected a number"):
        nat.segment(P, [[dict(point=(0, 0, 0), normal=(0, 0, 1), offset="far")]])
    P2 = np.array([[0, 0, 1], [np.nan, 0, 1]], np.float32)
    np.testing.assert_array_equal(nat.segment(P2, [[dict(point=(0, 0, 0), normal=(0, 0, 1))]])["labels"], [1, 0])
    with pytest.raises(ValueError, match="component 1 has no planes"):
        nat.segment(P, [[]])
    with pytest.raises(ValueError, match="normal"):
        nat.segment(P, [[dict(point=(0, 0, 0), normal=(0, 0, 0))]])


def test_voxel_downsample_counts_and_centroids():
    rng = np.random.default_rng(2)
    P = rng.uniform(-2, 3, (30000, 3)).astype(np.float32)
    C = rng.integers(0, 256, (30000, 3), dtype=np.uint8)
    I = rng.uniform(0, 1, 30000).astype(np.float32)
    N = rng.normal(size=(30000, 3)).astype(np.float32)
    h = 0.4
    r = nat.voxel_downsample(P, h, colors=C, intensity=I, normals=N)
    keys = np.floor(P.astype(np.float64) / h).astype(np.int64)
    uniq, inv = np.unique(keys, axis=0, return_inverse=True)
    inv = inv.ravel()
    assert r["positions"].shape == (len(uniq), 3)
    assert r["colors"].dtype == np.uint8 and r["intensity"].shape == (len(uniq),)
    np.testing.assert_allclose(np.linalg.norm(r["normals"], axis=1), 1, atol=1e-5)
    cnt = np.bincount(inv)
    cent = np.stack([np.bincount(inv, P[:, a].astype(np.float64)) for a in range(3)], 1) / cnt[:, None]
    # Output is ordered by voxel z, then y, then x: sort the reference the same way.
    order = np.lexsort((uniq[:, 0], uniq[:, 1], uniq[:, 2]))
    np.testing.assert_allclose(r["positions"], cent[order], atol=1e-5)
    mean_i = np.bincount(inv, I) / cnt
    np.testing.assert_allclose(r["intensity"], mean_i[order], atol=1e-5)
    plain = nat.voxel_downsample(P, h)
    assert plain["colors"] is None and plain["intensity"] is None and plain["normals"] is None


def test_voxel_downsample_errors():
    P = np.array([[0, 0, 0], [100, 100, 100]], np.float32)
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(ValueError, match="voxel_size"):
            nat.voxel_downsample(P, bad)
    with pytest.raises(ValueError, match="too small"):
        nat.voxel_downsample(P, 1e-17)
    with pytest.raises(ValueError, match=r"colors: expected \(2, 3\)"):
        nat.voxel_downsample(P, 1.0, colors=np.zeros((3, 3), np.uint8))


def brute_min_dist(P, idx):
    Q = P[idx].astype(np.float64)
    d2 = ((Q[:, None, :] - Q[None, :, :]) ** 2).sum(-1)
    np.fill_diagonal(d2, np.inf)
    return np.sqrt(d2.min())


def test_poisson_radius_min_distance_and_coverage():
    rng = np.random.default_rng(3)
    P = rng.normal(size=(4000, 3))
    P = (P / np.linalg.norm(P, axis=1, keepdims=True)).astype(np.float32)
    r = 0.15
    idx = nat.poisson_disk_sample(P, radius=r, seed=7)
    assert idx.dtype == np.int64 and np.all(np.diff(idx) > 0)
    assert brute_min_dist(P, idx) >= r
    d2 = ((P[:, None, :].astype(np.float64) - P[idx][None, :, :]) ** 2).sum(-1)
    assert np.sqrt(d2.min(1)).max() < r          # maximal: every point within r of a sample
    np.testing.assert_array_equal(idx, nat.poisson_disk_sample(P, radius=r, seed=7))


def test_poisson_target_count():
    rng = np.random.default_rng(4)
    P = rng.uniform(0, 1, (50000, 3)).astype(np.float32)
    P[:, 2] *= 0.01
    for target in (200, 2000):
        idx = nat.poisson_disk_sample(P, target_count=target)
        assert abs(len(idx) - target) <= 0.03 * target


def test_poisson_errors():
    P = np.zeros((10, 3), np.float32)
    with pytest.raises(ValueError, match="exactly one"):
        nat.poisson_disk_sample(P)
    with pytest.raises(ValueError, match="exactly one"):
        nat.poisson_disk_sample(P, radius=1.0, target_count=3)
    with pytest.raises(ValueError, match="radius must be > 0"):
        nat.poisson_disk_sample(P, radius=0)
    with pytest.raises(ValueError, match="target_count must be >= 1"):
        nat.poisson_disk_sample(P, target_count=0)
    with pytest.raises(ValueError, match=r"target_count must be in 1..10"):
        nat.poisson_disk_sample(P, target_count=11)
    with pytest.raises(ValueError, match="empty"):
        nat.poisson_disk_sample(np.zeros((0, 3), np.float32), radius=1.0)
