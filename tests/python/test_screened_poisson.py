"""Screened Poisson from Python: the binding, `mesh --method poisson`, and the "poisson" mesh method."""
import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native
from reliquary import reconstruction as R
from reliquary.cloud import PointCloud


def sphere(n=8000, seed=2, inward=False):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    colors = np.where(d[:, 2:3] > 0, [[200, 20, 20]], [[20, 20, 200]]).astype(np.uint8)
    return d.astype(np.float32), (-d if inward else d).astype(np.float32), colors


def edge_use(faces):
    f = np.asarray(faces, np.int64)
    e = np.sort(np.stack([f, np.roll(f, -1, axis=1)], -1).reshape(-1, 2), axis=1)
    _, counts = np.unique(e, axis=0, return_counts=True)
    return counts


def test_binding_closed_coloured_and_reports_the_struct_fields():
    P, N, C = sphere()
    r = native.load().screened_poisson(P, N, colors=C, depth=6)
    assert r["vertices"].dtype == np.float32 and r["faces"].dtype == np.int32
    counts = edge_use(r["faces"])
    assert (counts == 2).all()  # closed and edge-manifold
    radius = np.linalg.norm(r["vertices"], axis=1)
    assert abs(radius.mean() - 1.0) < 0.01
    assert r["colors"].shape == r["vertices"].shape and r["density"].shape == (len(r["vertices"]),)
    up = r["vertices"][:, 2] > 0.2
    assert (r["colors"][up, 0] > r["colors"][up, 2]).all()
    assert set(r["report"]) >= {"depth", "cell", "iso_value", "samples", "unusable_normals", "level_nodes",
                                "level_iterations", "trimmed_vertices", "trim_threshold"}
    assert r["report"]["depth"] == 6 and r["report"]["samples"] == len(P)
    assert native.load().screened_poisson(P, N, depth=5)["colors"] is None


def test_binding_errors_name_the_argument():
    P, N, _ = sphere(100)
    with pytest.raises(ValueError, match=r"normals: expected \(100, 3\) float32, got \(99, 3\)"):
        native.load().screened_poisson(P, N[:99])
    with pytest.raises(ValueError, match=r"depth must be in 1..11, got 0"):
        native.load().screened_poisson(P, N, depth=0)


def test_cli_mesh_poisson_writes_a_watertight_coloured_mesh(cli, tmp_path):
    P, N, C = sphere()
    inp, out = tmp_path / "s.ply", tmp_path / "m.ply"
    cloud_io.write(str(inp), PointCloud(positions=P, normals=N, colors=C))
    r = cli("mesh", inp, out, "--method", "poisson", "--depth", "6")
    assert r.returncode == 0, r.stderr
    assert "screened Poisson depth 6" in r.stdout
    m = cloud_io.read(str(out))
    assert len(m.faces) > 1000 and m.colors is not None
    assert (edge_use(m.faces) == 2).all()
    r = cli("mesh", inp, out, "--method", "poisson", "--trim", "1.5")
    assert r.returncode == 2 and "--trim: expected a density quantile in [0, 1), got 1.5" in r.stderr
    r = cli("mesh", inp, out, "--method", "poisson", "--depth", "14")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "depth must be in 1..11" in r.stderr


def test_cli_mesh_poisson_trim_by_points_removes_the_invented_cap(cli, tmp_path):
    # a sphere without its top: 1 % of the points' density as the threshold removes the whole cap,
    # 1 % of the vertices' keeps most of it
    P, N, C = sphere(12000)
    keep = P[:, 2] < 0.6
    inp, out = tmp_path / "s.ply", tmp_path / "m.ply"
    cloud_io.write(str(inp), PointCloud(positions=P[keep], normals=N[keep], colors=C[keep]))
    caps = {}
    for by in ("vertices", "points"):
        r = cli("mesh", inp, out, "--method", "poisson", "--depth", "6", "--trim", "0.01", "--trim-by", by)
        assert r.returncode == 0, r.stderr
        assert "quantile over the %s" % by in r.stdout
        m = cloud_io.read(str(out))
        caps[by] = int(((m.positions + m.offset)[:, 2] > 0.85).sum())
        assert (edge_use(m.faces) <= 2).all()
    assert caps["points"] == 0 and caps["vertices"] > 20, caps
    r = cli("mesh", inp, out, "--method", "poisson", "--trim-by", "faces")
    assert r.returncode == 2 and "invalid choice" in r.stderr


def test_mesh_component_poisson_method_interior_faces_the_station():
    P, N, C = sphere(6000, inward=True)  # scanned from the centre: normals point inwards
    c = PointCloud(positions=P, normals=N, colors=C, offset=np.array([10.0, 20.0, 0.0]))
    m = R.mesh_component(c, {"method": "poisson", "sampling": "none", "size": 0.04, "smooth": False,
                              "poisson_support": 0})  # the closed surface
    assert m.report["method"] == "poisson" and m.report["nonmanifold_edges"] == 0
    assert m.report["boundary_edges"] == 0
    assert m.report["poisson"]["cell"] <= 0.04
    np.testing.assert_array_equal(m.offset, c.offset)
    v = m.vertices.astype(np.float64)
    a, b, cc = v[m.faces[:, 0]], v[m.faces[:, 1]], v[m.faces[:, 2]]
    n = np.cross(b - a, cc - a)
    assert np.mean(np.einsum("ij,ij->i", n, -(a + b + cc)) > 0) > 0.99  # towards the centre


def test_mesh_settings_method_errors():
    from reliquary.settings import MeshSettings

    assert MeshSettings.parse().method == "ball_pivoting"
    with pytest.raises(ValueError, match=r"mesh.method: expected one of 'auto', 'ball_pivoting', 'poisson', "
                                         r"got 'marching'"):
        MeshSettings.parse({"method": "marching"})
    with pytest.raises(ValueError, match=r"mesh.poisson_depth: expected 0..11, got 40"):
        MeshSettings.parse({"poisson_depth": 40})
    with pytest.raises(ValueError, match=r"mesh.poisson_trim"):
        MeshSettings.parse({"poisson_trim": -0.1})
    with pytest.raises(ValueError, match=r"mesh.poisson_support"):
        MeshSettings.parse({"poisson_support": -1})


def test_cli_mesh_auto_keeps_the_mesh_that_covers_the_points(cli, tmp_path):
    P, N, C = sphere(3000)
    inp, out = tmp_path / "s.ply", tmp_path / "m.ply"
    cloud_io.write(str(inp), PointCloud(positions=P, normals=N, colors=C))
    r = cli("mesh", inp, out, "--method", "auto", "--depth", "6")  # balls of 2 and 4 r cover the sphere
    assert r.returncode == 0, r.stderr
    assert "by ball_pivoting" in r.stdout and "poisson" not in r.stdout  # Poisson not even tried
    assert len(cloud_io.read(str(out)).faces) > 5000
    r = cli("mesh", inp, out, "--method", "auto", "--depth", "6", "--radii", "0.3")  # balls fall through
    assert r.returncode == 0, r.stderr
    assert "by poisson" in r.stdout
    m = cloud_io.read(str(out))
    assert len(m.faces) > 1000 and m.colors is not None
    assert abs(np.linalg.norm(m.positions, axis=1).mean() - 1.0) < 0.02
    r = cli("mesh", inp, out, "--method", "auto", "--radius-abs", "0.1")
    assert r.returncode == 2 and "--radius-abs: --method auto takes --radii" in r.stderr
