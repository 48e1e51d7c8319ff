"""Hole filling bindings and CLI: icp, holes, fill, deform, close-holes (small synthetic data)."""
import json
import math

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native


@pytest.fixture(scope="module")
def rq():
    return native.load()


def grid_mesh(n, h, removed=(), z=None):
    xs, ys = np.meshgrid(np.arange(n + 1) * h, np.arange(n + 1) * h)
    V = np.stack([xs.ravel(), ys.ravel(), np.zeros(xs.size)], axis=1).astype(np.float32)
    if z is not None:
        V[:, 2] = z(V[:, 0], V[:, 1])
    F = []
    for j in range(n):
        for i in range(n):
            if (i, j) in removed:
                continue
            a = j * (n + 1) + i
            F += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    return V, np.array(F, np.int32)


def rotation(deg, axis):
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    t = math.radians(deg)
    return np.eye(3) + math.sin(t) * K + (1 - math.cos(t)) * K @ K


def bumpy(x, y):
    return 0.15 * np.sin(3 * x) * np.cos(2 * y) + 0.1 * x * x


def test_icp_binding_recovers_motion(rq):
    V, F = grid_mesh(40, 0.05, z=bumpy)
    M = np.eye(4)
    M[:3, :3] = rotation(2.0, (1, -1, 2))
    M[:3, 3] = (0.02, 0.01, -0.03)
    Minv = np.linalg.inv(M)
    S = (V.astype(np.float64) @ Minv[:3, :3].T + Minv[:3, 3]).astype(np.float32)
    for method in ("point_to_point", "point_to_plane"):
        r = rq.icp(S, V, F, method=method, max_iterations=300, max_distance=0.5)
        T = np.asarray(r["transform"])
        assert np.abs(T - M).max() < 1e-4, method
        assert r["converged"]


def test_icp_errors(rq):
    V, F = grid_mesh(5, 0.1)
    with pytest.raises(ValueError, match="empty"):
        rq.icp(np.zeros((0, 3), np.float32), V, F)
    with pytest.raises(ValueError, match="correspondences"):
        rq.icp(V + np.float32(10), V, F, max_distance=0.1)
    with pytest.raises(ValueError, match="method"):
        rq.icp(V, V, method="nope")


def test_csrbf_interpolates_and_vanishes(rq):
    rng = np.random.default_rng(1)
    C = rng.random((100, 3)).astype(np.float32)
    D = (rng.random((100, 3)) * 0.01).astype(np.float32)
    at = rq.csrbf_interpolate(C, D, C, support=0.4)
    assert np.abs(at - D).max() < 1e-6
    far = np.array([[3, 3, 3]], np.float32)
    assert np.all(rq.csrbf_interpolate(C, D, far, support=0.4) == 0)
    assert rq.wendland_c2(0.5, 1.0) == pytest.approx(0.5 ** 4 * 3)


def test_holes_and_close(rq):
    removed = {(i, j) for i in range(3, 5) for j in range(3, 5)}
    V, F = grid_mesh(10, 0.1, removed)
    holes = rq.find_holes(V, F)
    assert [h["edges"] for h in holes] == [40, 8]
    assert [h["kind"] for h in holes] == ["outer", "small"]
    r = rq.close_holes(V, F)
    assert r["closed"] == 1
    assert len(rq.find_holes(r["vertices"], r["faces"])) == 1


def write_mesh(path, V, F, colors=None):
    cloud_io.write(str(path), cloud_io.PointCloud(positions=V.astype(np.float32), colors=colors, faces=F))


def wall_scene():
    """A 2 x 1.5 m wall in y = 0 at 2 cm, a hole behind a box (x 0.75..1.25, z 0.35..0.85)."""
    h = 0.02
    nx, nz = 100, 75
    idx = -np.ones((nz + 1, nx + 1), int)
    P, C = [], []
    for j in range(nz + 1):
        for i in range(nx + 1):
            x, z = i * h, j * h
            if 0.75 < x < 1.25 and 0.35 < z < 0.85:
                continue
            idx[j, i] = len(P)
            P.append((x, 0.0, z))
            C.append((180, 140, 90))
    F = []
    for j in range(nz):
        for i in range(nx):
            a, b, c, d = idx[j, i], idx[j, i + 1], idx[j + 1, i + 1], idx[j + 1, i]
            if min(a, b, c, d) >= 0:
                F += [(a, c, b), (a, d, c)]
    for x in np.arange(0.7, 1.3001, h):
        for z in np.arange(0.3, 0.9001, h):
            P.append((x, 0.35, z))
            C.append((30, 30, 30))
    P = np.array(P, np.float32)
    return P, np.array(C, np.uint8), np.array(F, np.int32)


def test_planar_fill_binding(rq):
    P, C, F = wall_scene()
    r = rq.planar_fill(P, C, P, F)
    assert len(r["faces"]) > 0
    assert np.abs(r["vertices"][:, 1]).max() < 0.003
    assert abs(abs(r["plane_normal"][1]) - 1) < 1e-3
    assert np.abs(r["colors"].astype(int) - (180, 140, 90)).max() <= 3
    with pytest.raises(ValueError, match="mode"):
        rq.planar_fill(P, C, P, F, mode="bogus")
    with pytest.raises(ValueError, match="holes mode needs"):
        rq.planar_fill(P, C)


def test_cli_holes_fill_close(cli, tmp_path):
    P, C, F = wall_scene()
    pts = tmp_path / "wall_points.ply"
    cloud_io.write(str(pts), cloud_io.PointCloud(positions=P, colors=C))
    mesh = tmp_path / "wall_mesh.ply"
    write_mesh(mesh, P, F)
    r = cli("holes", mesh, "--json")
    assert r.returncode == 0, r.stderr
    holes = json.loads(r.stdout)["holes"]
    assert holes[0]["kind"] == "outer"
    assert any(h["kind"] in ("planar", "small") for h in holes[1:])

    out = tmp_path / "filled.ply"
    r = cli("fill", pts, mesh, "-o", out, "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["inserted_faces"] > 0
    assert 0 <= d["hull_margin"] <= 0.02  # clipped by the (tiny) noise, at most one spacing
    r = cli("fill", pts, mesh, "-o", out, "--json", "--hull-margin", "0", "--csrbf-all")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["hull_margin"] == 0
    filled = cloud_io.read(str(out))
    assert len(filled.faces) == len(F) + d["inserted_faces"]
    assert filled.colors is not None

    r = cli("fill", pts, mesh, "-o", out, "--plane", "7")
    assert r.returncode == 2 and "--plane" in r.stderr

    closed = tmp_path / "closed.ply"
    r = cli("close-holes", mesh, "-o", closed, "--max-edges", "200", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["closed"] == 1 and d["holes_left"] == 1


def test_cli_icp_and_deform(cli, tmp_path):
    V, F = grid_mesh(30, 0.05, z=bumpy)
    M = np.eye(4)
    M[:3, :3] = rotation(1.5, (0, 1, 1))
    M[:3, 3] = (0.01, 0.0, 0.02)
    S = (V.astype(np.float64) @ M[:3, :3].T + M[:3, 3]).astype(np.float32)
    src, tgt = tmp_path / "src.ply", tmp_path / "tgt.ply"
    cloud_io.write(str(src), cloud_io.PointCloud(positions=S))
    write_mesh(tgt, V, F)
    r = cli("icp", src, tgt, "--point-to-plane", "--json", "--iterations", "200")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["target_kind"] == "mesh" and abs(d["rotation_deg"] - 1.5) < 0.01

    # a patch over a curved hole, 1 cm off: ICP + CSRBF bring its rim onto the surface
    removed = {(i, j) for i in range(12, 18) for j in range(12, 18)}
    HV, HF = grid_mesh(30, 0.05, removed, z=bumpy)
    mesh = tmp_path / "holed.ply"
    write_mesh(mesh, HV, HF)
    PV, PF = grid_mesh(10, 0.05)
    PV[:, :2] += 0.5
    PV[:, 2] = bumpy(PV[:, 0], PV[:, 1]) * 0.8 + 0.01  # roughly shaped, offset
    patch = tmp_path / "patch.ply"
    write_mesh(patch, PV, PF)
    out = tmp_path / "fitted.ply"
    r = cli("deform", patch, mesh, "-o", out, "--support", "0.3", "--rim-distance", "0.05", "--json")
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["constraints"] > 0
    assert d["gap_p95_after"] < d["gap_p95_rigid"]

    far = tmp_path / "far.ply"
    PV2 = PV.copy()
    PV2[:, 2] += 5
    write_mesh(far, PV2, PF)
    r = cli("deform", far, mesh, "-o", out)
    assert r.returncode == 2 and "too far" in r.stderr

    empty = tmp_path / "empty.ply"
    cloud_io.write(str(empty), cloud_io.PointCloud(positions=np.zeros((0, 3), np.float32)))
    r = cli("holes", empty)
    assert r.returncode == 2 and "empty" in r.stderr
