"""The seams step (reliquary.seams, workflow.seams): strips across seams, loops closed, openings kept."""
import json

import numpy as np
import pytest

from reliquary import project as project_io
from reliquary import seams
from reliquary.reconstruction import Mesh, merge, topology


def tube(r=0.2, z0=0.0, z1=0.3, n=48, m=12):
    """An open tube around z (normals out): vertices, faces."""
    t = 2 * np.pi * np.arange(n) / n
    v = np.array([[r * np.cos(a), r * np.sin(a), z0 + (z1 - z0) * j / m] for j in range(m + 1) for a in t], np.float32)
    f = []
    for j in range(m):
        for i in range(n):
            a, b = j * n + i, j * n + (i + 1) % n
            f += [(a, b, b + n), (a, b + n, a + n)]
    return v, np.array(f, np.int32)


def two_tubes():
    """A tube cut across at z 0.3 .. 0.325 (two pieces merged into one Mesh)."""
    a, b = tube(z0=0.0, z1=0.3), tube(z0=0.325, z1=0.6, m=11)
    return merge([Mesh(*a), Mesh(*b)])


def disk_points(z, r=0.2, n=2000, seed=3):
    """Scan points on the disk closing the tube's end at height z."""
    rng = np.random.default_rng(seed)
    rr, t = r * np.sqrt(rng.random(n)), 2 * np.pi * rng.random(n)
    return np.stack([rr * np.cos(t), rr * np.sin(t), np.full(n, z)], axis=1).astype(np.float32)


def test_seam_bridged_and_scanned_ends_closed():
    model = two_tubes()
    assert topology(model)["boundary_edges"] == 4 * 48
    scan = np.concatenate([disk_points(0.0), disk_points(0.6)])  # the ends were scanned: surface there
    station = np.array([[0.0, 0.0, 0.3]], np.float32)
    # Liepa's fairing domes a tube's end cap by ~4 cm over its 40 cm: points within 8 cm support it
    out, inserts, report = seams.close_model(model, {"seen_tolerance": 0.08}, scan=scan, stations=station)
    topo = topology(out)
    assert topo["boundary_edges"] == 0 and topo["nonmanifold_edges"] == 0
    assert report["seams"]["bridged_edges"] == 2 * 48 and report["closed"] == 2
    assert report["after"] == {"boundary_edges": 0, "holes": 0, "nonmanifold_edges": 0}
    kinds = {k: m for k, _, m in inserts}
    assert set(kinds) == {"seams", "close"}
    band = 48 * 2 * 0.2 * np.sin(np.pi / 48) * 0.025  # the 48-gon band of the cut
    assert report["seams"]["area"] == pytest.approx(band, rel=1e-3)
    disk = 0.5 * 48 * 0.2 ** 2 * np.sin(2 * np.pi / 48)
    assert 2 * disk < report["closed_area"] < 2 * 1.3 * disk  # two faired (domed) caps
    # each insert is its own piece whose vertices are the model's (it welds back exactly)
    for m in kinds.values():
        d = np.linalg.norm(out.vertices[None, :, :] - m.vertices[:, None, :], axis=2).min(axis=1)
        assert np.all(d == 0)


def test_an_end_seen_through_stays_open():
    model = two_tubes()
    scan = disk_points(0.0)  # only the bottom end was scanned; the station saw out of the top one
    station = np.array([[0.0, 0.0, 0.3]], np.float32)
    out, _, report = seams.close_model(model, {"seen_tolerance": 0.08}, scan=scan, stations=station)
    assert report["closed"] == 1
    assert topology(out)["boundary_edges"] == 48
    (left,) = report["open"]
    assert left["reason"].startswith("seen through") and left["seen_fraction"] > 0.9
    assert left["centroid"][2] > 0.6  # the top end


def test_a_project_opening_stays_open():
    model = two_tubes()
    openings = project_io.validate({"version": 2, "scans": [{"name": "s", "path": "s.ply"}],
                                    "openings": [{"name": "top", "min": [-1, -1, 0.55], "max": [1, 1, 1]}]})["openings"]
    out, _, report = seams.close_model(model, {}, openings=openings)  # no stations: nothing is seen through
    assert report["closed"] == 1 and topology(out)["boundary_edges"] == 48
    assert [o["reason"] for o in report["open"]] == ["opening top"]


def test_without_stations_a_closing_needs_scan_points_under_it():
    model = two_tubes()
    out, _, report = seams.close_model(model, {"seen_tolerance": 0.08}, scan=disk_points(0.0))
    assert report["closed"] == 1 and topology(out)["boundary_edges"] == 48  # the unscanned top stays open
    assert report["open"][0]["centroid"][2] > 0.6


def test_bridge_only_and_bad_openings():
    model = two_tubes()
    out, inserts, report = seams.close_model(model, {"close_max_edges": 0})
    assert [k for k, _, _ in inserts] == ["seams"] and topology(out)["boundary_edges"] == 2 * 48
    with pytest.raises(project_io.ProjectError, match=r"openings\[0\]: min .* must not exceed max"):
        project_io.validate({"version": 2, "scans": [{"name": "s", "path": "s.ply"}],
                             "openings": [{"min": [1, 0, 0], "max": [0, 1, 1]}]})
    with pytest.raises(ValueError, match="seams.gap"):
        seams.close_model(model, {"gap": -1})
    assert json.dumps(report)  # the report is plain JSON
