"""`reliquary register`: synthetic stations in their own frames -> poses against the truth, the
POSES.json schema, OUT.ply station ids and positions, exit 3 naming unregistered scans, bad input."""
import json

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary.cloud import PointCloud
from reliquary.pipeline import rotation_about


def _motion(axis, deg, shift):
    M = np.eye(4)
    M[:3, :3] = rotation_about(axis, np.radians(deg))
    M[:3, 3] = shift
    return M


def _primitives():
    """A 6 x 4 x 3 m room with boxes and balls at seeded spots and a slanted board (no symmetry)."""
    rects = [((0, 0, 0), (6, 0, 0), (0, 4, 0)), ((0, 0, 3), (6, 0, 0), (0, 4, 0)),
             ((0, 0, 0), (6, 0, 0), (0, 0, 3)), ((0, 4, 0), (6, 0, 0), (0, 0, 3)),
             ((0, 0, 0), (0, 4, 0), (0, 0, 3)), ((6, 0, 0), (0, 4, 0), (0, 0, 3))]
    layout = np.random.default_rng(5)
    for _ in range(12):
        lo = np.array([layout.uniform(0.3, 5.3), layout.uniform(0.3, 3.3), 0.0])
        d = np.array([layout.uniform(0.2, 0.7), layout.uniform(0.2, 0.7), layout.uniform(0.4, 1.4)])
        X, Y, Z = np.diag(d)
        rects += [(lo, X, Y), (lo + Z, X, Y), (lo, X, Z), (lo + Y, X, Z), (lo, Y, Z), (lo + X, Y, Z)]
    rects.append(((0.0, 2.5, 0.0), (1.5, 1.5, 0.0), (0.3, -0.3, 2.0)))
    balls = [(np.array([layout.uniform(0.3, 5.3), layout.uniform(0.3, 3.3), layout.uniform(0.5, 2.5)]),
              layout.uniform(0.15, 0.3)) for _ in range(10)]
    return [tuple(np.asarray(x, float) for x in r) for r in rects], balls


def scan_room(rng, station, step_deg=0.5, noise=0.001):
    """A scanner at `station`: rays on an azimuth x elevation grid (-60..90 deg), the nearest hit
    beyond 0.4 m, range noise; returns world points (a real scan's visibility and density)."""
    rects, balls = _primitives()
    az = np.radians(np.arange(0, 360, step_deg) + rng.uniform(0, step_deg))
    el = np.radians(np.arange(-60, 90, step_deg))
    A, E = np.meshgrid(az, el)
    d = np.stack([np.cos(E) * np.cos(A), np.cos(E) * np.sin(A), np.sin(E)], -1).reshape(-1, 3)
    c = np.asarray(station, float)
    best = np.full(len(d), np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        for o, u, v in rects:
            n = np.cross(u, v)
            t = ((o - c) @ n) / (d @ n)
            p = c + t[:, None] * d - o
            a, b = p @ u / (u @ u), p @ v / (v @ v)
            ok = (t > 0.4) & (a >= 0) & (a <= 1) & (b >= 0) & (b <= 1)
            best = np.where(ok & (t < best), t, best)
        for centre, r in balls:
            oc = c - centre
            bq = d @ oc
            disc = bq * bq - (oc @ oc - r * r)
            t = -bq - np.sqrt(disc)
            ok = (disc >= 0) & (t > 0.4)
            best = np.where(ok & (t < best), t, best)
    hit = np.isfinite(best)
    t = best[hit] + rng.normal(scale=noise, size=hit.sum())
    return c + t[:, None] * d[hit]


TRUTH = [np.eye(4), _motion((0.1, 0.2, 1), 75, (1.5, -0.7, 0.2)), _motion((0, 0.1, 1), 170, (-2, 1, 0.1))]
STATIONS = [(1.2, 1.0, 1.5), (3.0, 2.9, 1.6), (4.8, 1.2, 1.4)]
STEPS = [0.5, 0.6, 0.75]  # different densities per station


def _write_station(path, world, pose, station):
    inv = np.linalg.inv(pose)
    local = world @ inv[:3, :3].T + inv[:3, 3]
    s = inv[:3, :3] @ np.asarray(station, float) + inv[:3, 3]
    cloud_io.write(path, PointCloud(positions=local.astype(np.float32), station=np.zeros(len(local), np.int32),
                                    stations=[{"position": s}]))


@pytest.fixture(scope="module")
def stations(tmp_path_factory):
    d = tmp_path_factory.mktemp("stations")
    rng = np.random.default_rng(1)
    paths = []
    for i, (st, step, pose) in enumerate(zip(STATIONS, STEPS, TRUTH)):
        paths.append(d / ("s%d.ply" % i))
        _write_station(paths[-1], scan_room(rng, st, step), pose, st)
    return paths


def _rms_displacement(path, M, truth):
    P = cloud_io.read(path).world_positions()
    a = P @ M[:3, :3].T + M[:3, 3]
    b = P @ truth[:3, :3].T + truth[:3, 3]
    return float(np.sqrt(np.mean(np.sum((a - b) ** 2, axis=1))))


def test_register_recovers_the_poses(cli, stations, tmp_path):
    out, poses = tmp_path / "out.ply", tmp_path / "poses.json"
    r = cli("register", *stations, "-o", out, "--poses", poses, "--voxel", "0.03")
    assert r.returncode == 0, r.stderr
    assert "rms mm" in r.stdout and "used" in r.stdout
    doc = json.loads(poses.read_text())
    assert doc["reference"] == 0 and len(doc["scans"]) == 3 and len(doc["links"]) == 3
    assert set(doc["scans"][0]) >= {"file", "scan", "name", "matrix", "registered", "rms", "overlap"}
    assert set(doc["links"][0]) >= {"a", "b", "rms", "overlap", "inliers", "used"}
    for s, path, truth in zip(doc["scans"], stations, TRUTH):
        assert s["registered"] and s["file"] == str(path)
        M = np.array(s["matrix"])
        assert M.shape == (4, 4)
        assert _rms_displacement(path, M, truth) < 0.003, (s["name"], M)
    merged = cloud_io.read(out)
    assert sorted(np.unique(merged.station)) == [0, 1, 2]
    assert len(merged) == sum(len(cloud_io.read(p)) for p in stations)
    # the station positions land where the scanners stood (the reference's frame is the world here)
    assert len(merged.stations) == 3
    for st, want in zip(merged.stations, STATIONS):
        assert np.linalg.norm(np.asarray(st["position"]) - want) < 0.01, (st, want)

    # A multi-station file contributes each scan; --use-poses starts from its (identity) poses.
    r = cli("register", out, "-o", tmp_path / "again.ply", "--poses", tmp_path / "again.json",
            "--use-poses", "--voxel", "0.03")
    assert r.returncode == 0, r.stderr
    again = json.loads((tmp_path / "again.json").read_text())
    assert [s["name"] for s in again["scans"]] == ["out.ply#0", "out.ply#1", "out.ply#2"]
    for s in again["scans"]:
        assert np.allclose(np.array(s["matrix"]), np.eye(4), atol=2e-3), s


def test_one_scan_is_an_error(cli, stations, tmp_path):
    r = cli("register", stations[0], "-o", tmp_path / "o.ply", "--poses", tmp_path / "p.json")
    assert r.returncode == 2
    assert "at least 2 scans, got 1" in r.stderr and r.stderr.strip().count("\n") == 0


def test_empty_scan_is_named(cli, stations, tmp_path):
    empty = tmp_path / "empty.ply"
    cloud_io.write(empty, PointCloud(positions=np.zeros((0, 3), np.float32)))
    r = cli("register", stations[0], empty, "-o", tmp_path / "o.ply", "--poses", tmp_path / "p.json")
    assert r.returncode == 2
    assert "empty.ply" in r.stderr and "empty" in r.stderr


def test_no_overlap_exit_3_names_the_scan(cli, stations, tmp_path):
    # a scan of something else: a staircase of boxes nowhere in the room
    rng = np.random.default_rng(3)
    pts = []
    for k in range(6):
        lo = np.array([k * 0.5, 0, 0])
        pts.append(lo + rng.uniform(size=(8000, 3)) * [0.5, 2.0, 0.02] + [0, 0, 0.3 * k])
    other = tmp_path / "other.ply"
    cloud_io.write(other, PointCloud(positions=np.concatenate(pts).astype(np.float32)))
    out = tmp_path / "o.ply"
    r = cli("register", stations[0], stations[1], other, "-o", out, "--poses", tmp_path / "p.json",
            "--voxel", "0.03")
    assert r.returncode == 3, (r.stdout, r.stderr)
    assert "not registered" in r.stderr and "other.ply" in r.stderr
    doc = json.loads((tmp_path / "p.json").read_text())
    assert [s["registered"] for s in doc["scans"]] == [True, True, False]
    assert sorted(np.unique(cloud_io.read(out).station)) == [0, 1]  # never merged silently


def test_bad_reference(cli, stations, tmp_path):
    r = cli("register", *stations[:2], "-o", tmp_path / "o.ply", "--poses", tmp_path / "p.json",
            "--reference", "5")
    assert r.returncode == 2 and "--reference 5" in r.stderr
