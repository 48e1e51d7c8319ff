"""reliquary._native.ball_pivoting and `python3 -m reliquary mesh`."""
import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native
from reliquary.errors import Cancelled


def sphere(n, seed=0):
    rng = np.random.default_rng(seed)
    v = rng.normal(size=(n, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    return v.astype(np.float32), v.astype(np.float32)


def edge_counts(faces):
    a = faces.reshape(-1).astype(np.int64)
    b = faces[:, [1, 2, 0]].reshape(-1).astype(np.int64)
    key = np.minimum(a, b) * (1 << 32) + np.maximum(a, b)
    _, c = np.unique(key, return_counts=True)
    return int((c == 1).sum()), int((c > 2).sum())


def test_binding_closed_sphere_and_report():
    P, N = sphere(8000)
    r = native.load().ball_pivoting(P, N, radii=[2, 4, 8])
    F = r["faces"]
    assert F.dtype == np.int32 and F.ndim == 2 and F.shape[1] == 3
    boundary, nonmanifold = edge_counts(F)
    assert boundary == 0 and nonmanifold == 0
    rep = r["report"]
    assert rep["passes"] == 3 and len(rep["faces_per_pass"]) == 3
    assert rep["faces"] == len(F) and rep["boundary_edges"] == 0
    assert np.allclose(rep["radii"], [2 * rep["mean_spacing"], 4 * rep["mean_spacing"], 8 * rep["mean_spacing"]])
    # V - E + F = 2, and every face points outwards.
    V = len(np.unique(F))
    E = len(F) * 3 // 2
    assert V - E + len(F) == 2
    n = np.cross(P[F[:, 1]] - P[F[:, 0]], P[F[:, 2]] - P[F[:, 0]])
    assert (np.einsum("ij,ij->i", n, P[F].sum(axis=1)) > 0).all()


def test_binding_absolute_radii_and_min_component():
    P, N = sphere(4000, 1)
    nat = native.load()
    r = nat.ball_pivoting(P, N, radii_abs=[0.05, 0.1], min_component=10)
    assert r["report"]["radii"] == pytest.approx([0.05, 0.1])
    assert len(r["faces"]) > 7000


def test_binding_errors():
    nat = native.load()
    P, N = sphere(500, 2)
    with pytest.raises(ValueError, match=r"normals: expected \(500, 3\)"):
        nat.ball_pivoting(P, N[:10])
    with pytest.raises(ValueError, match="at least 3 points"):
        nat.ball_pivoting(P[:2], N[:2])
    bad = P.copy()
    bad[4, 0] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        nat.ball_pivoting(bad, N)
    with pytest.raises(ValueError, match="strictly increasing"):
        nat.ball_pivoting(P, N, radii=[4, 2])
    with pytest.raises(ValueError, match="must be > 0"):
        nat.ball_pivoting(P, N, radii_abs=[-1.0])
    with pytest.raises(ValueError, match="collinear"):
        line = np.stack([np.arange(20), np.zeros(20), np.zeros(20)], axis=1).astype(np.float32)
        nat.ball_pivoting(line, np.tile([0, 0, 1], (20, 1)).astype(np.float32))


def test_binding_progress_and_cancel():
    P, N = sphere(3000, 3)
    seen = []
    native.load().ball_pivoting(P, N, progress=lambda f: seen.append(f) or True)
    assert seen[0] == 0.0 and seen[-1] == 1.0 and seen == sorted(seen)
    with pytest.raises(Cancelled):
        native.load().ball_pivoting(P, N, progress=lambda f: f < 0.5)


def test_cli_mesh_keeps_colours(cli, tmp_path):
    P, N = sphere(6000, 4)
    colors = (np.abs(P) * 255).astype(np.uint8)
    inp = tmp_path / "ball.ply"
    cloud_io.write(inp, cloud_io.PointCloud(positions=P, normals=N, colors=colors,
                                            intensity=np.linspace(0, 1, 6000, dtype=np.float32)))
    out = tmp_path / "mesh.ply"
    r = cli("mesh", inp, out, "--radii", "2,4,8", "--min-component", "5")
    assert r.returncode == 0, r.stderr
    assert "faces per pass" in r.stdout
    m = cloud_io.read(out)
    assert m.faces is not None and len(m.faces) > 11000
    assert np.array_equal(m.colors, colors) and m.intensity is not None
    boundary, nonmanifold = edge_counts(m.faces)
    assert boundary == 0 and nonmanifold == 0


def test_cli_mesh_needs_normals(cli, tmp_path):
    P, _ = sphere(100, 5)
    inp = tmp_path / "bare.ply"
    cloud_io.write(inp, cloud_io.PointCloud(positions=P))
    r = cli("mesh", inp, tmp_path / "m.ply")
    assert r.returncode == 2
    assert "has no normals: run `python3 -m reliquary normals` first" in r.stderr
    assert r.stderr.strip().count("\n") == 0


def test_cli_mesh_bad_radii(cli, tmp_path):
    P, N = sphere(300, 6)
    inp = tmp_path / "b.ply"
    cloud_io.write(inp, cloud_io.PointCloud(positions=P, normals=N))
    r = cli("mesh", inp, tmp_path / "m.ply", "--radii", "2,x")
    assert r.returncode == 2 and "--radii: expected comma-separated numbers" in r.stderr
    r = cli("mesh", inp, tmp_path / "m.ply", "--radius-abs", "10")
    assert r.returncode == 2 and "larger than the bounding box diagonal" in r.stderr
