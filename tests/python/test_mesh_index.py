"""reliquary._native.MeshIndex against numpy brute force."""
import numpy as np
import pytest

from reliquary import native


def _soup(n, seed):
    rng = np.random.default_rng(seed)
    centres = rng.uniform(-1, 1, (n, 1, 3))
    V = (centres + rng.uniform(-0.3, 0.3, (n, 3, 3))).reshape(-1, 3).astype(np.float32)
    F = np.arange(3 * n, dtype=np.int32).reshape(n, 3)
    return V, F


def _point_triangle_distance(p, a, b, c):
    # dense barycentric sampling is too coarse; use projection + edges
    n = np.cross(b - a, c - a)
    n = n / np.linalg.norm(n)
    pr = p - n * np.dot(p - a, n)
    def side(x, y):
        return np.dot(np.cross(y - x, pr - x), n)
    best = np.inf
    if side(a, b) >= 0 and side(b, c) >= 0 and side(c, a) >= 0:
        best = abs(np.dot(p - a, n))
    for x, y in ((a, b), (b, c), (c, a)):
        u = np.clip(np.dot(p - x, y - x) / np.dot(y - x, y - x), 0, 1)
        best = min(best, np.linalg.norm(p - (x + u * (y - x))))
    return best


def test_closest_points_match_brute_force():
    V, F = _soup(60, 1)
    index = native.load().MeshIndex(V, F)
    q = np.random.default_rng(2).uniform(-1.5, 1.5, (80, 3)).astype(np.float32)
    r = index.closest_points(q)
    Vd = V.astype(np.float64)
    for i, p in enumerate(q.astype(np.float64)):
        d = min(_point_triangle_distance(p, *Vd[f]) for f in F)
        assert r["distances"][i] == pytest.approx(d, abs=1e-5)
        t = r["triangles"][i]
        x = r["barycentrics"][i] @ Vd[F[t]]
        assert np.linalg.norm(x - r["points"][i]) < 1e-5


def test_ray_cast_hits_and_misses():
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)
    F = np.array([[0, 1, 2]], np.int32)
    index = native.load().MeshIndex(V, F)
    o = np.array([[0.2, 0.2, 1], [0.2, 0.2, 1], [2, 2, 1]], np.float32)
    d = np.array([[0, 0, -1], [0, 0, 1], [0, 0, -1]], np.float32)
    r = index.ray_cast(o, d)
    assert r["distances"][0] == pytest.approx(1.0)
    assert r["triangles"].tolist() == [0, -1, -1]
    assert np.isinf(r["distances"][1:]).all()
    assert r["barycentrics"][0] == pytest.approx([0.6, 0.2, 0.2])
    assert index.ray_cast(o, d, t_max=0.5)["triangles"][0] == -1


def test_shapes_are_validated():
    m = native.load()
    with pytest.raises(ValueError, match="faces"):
        m.MeshIndex(np.zeros((3, 3), np.float32), np.zeros((1, 4), np.int32))
    with pytest.raises(ValueError, match="vertex 5"):
        m.MeshIndex(np.zeros((3, 3), np.float32), np.array([[0, 1, 5]], np.int32))
    index = m.MeshIndex(np.zeros((3, 3), np.float32), np.array([[0, 1, 2]], np.int32))
    with pytest.raises(ValueError, match="directions"):
        index.ray_cast(np.zeros((2, 3), np.float32), np.zeros((3, 3), np.float32))
