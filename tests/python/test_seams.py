"""The seams step (reliquary.seams, workflow.seams): strips across seams, loops closed, openings kept."""
import json

import numpy as np
import pytest

from reliquary import project as project_io
from reliquary import seams
from reliquary.reconstruction import Mesh, merge, topology
from reliquary.station_views import StationViews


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


def views_of(scan, station):
    """StationViews of one station that took every point of `scan`."""
    v = StationViews()
    v.add(scan, np.zeros(len(scan), np.int32), station)
    return v


def test_seam_bridged_and_scanned_ends_closed():
    model = two_tubes()
    assert topology(model)["boundary_edges"] == 4 * 48
    scan = np.concatenate([disk_points(0.0), disk_points(0.6)])  # the ends were scanned: surface there
    station = np.array([[0.0, 0.0, 0.3]], np.float32)
    # Liepa's fairing domes a tube's end cap by ~4 cm over its 40 cm: points within 8 cm support it
    out, inserts, report = seams.close_model(model, {"seen_tolerance": 0.08, "support_tolerance": 0.08, "piece_area": 0.1},
                                             views=views_of(scan, station))
    topo = topology(out)
    assert topo["boundary_edges"] == 0 and topo["nonmanifold_edges"] == 0
    assert report["seams"]["bridged_edges"] == 2 * 48 and report["closed"] == 2
    assert report["after"] == {"boundary_edges": 0, "holes": 0, "nonmanifold_edges": 0}
    kinds = {k: m for k, _, m in inserts}
    assert set(kinds) == {"seams", "close"}
    assert [c["kind"] for c in report["closings"]] == ["liepa", "liepa"]
    assert all(c["piece"] != "small" for c in report["closings"])  # 0.12 m2 each, over piece_area: their own pieces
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
    # the bottom end was scanned; through the top one the station saw a ceiling 0.4 m above it
    scan = np.concatenate([disk_points(0.0), disk_points(1.0, r=0.3)])
    station = np.array([[0.0, 0.0, 0.3]], np.float32)
    out, _, report = seams.close_model(model, {"seen_tolerance": 0.08, "support_tolerance": 0.08},
                                       views=views_of(scan, station))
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


def box_face(axis, side, n=25, h=0.04, removed=()):
    """One face of the cube [0, 1]^3 as an n x n grid, minus the cells in `removed`; faces at side 0
    are turned over (the pieces' orientation is inconsistent, as after a careless weld)."""
    from test_hole_filling import grid_mesh

    g, f = grid_mesh(n, h, removed)
    u, w = [a for a in range(3) if a != axis]
    v = np.zeros_like(g)
    v[:, u], v[:, w], v[:, axis] = g[:, 0], g[:, 1], side
    return Mesh(v, f if side > 0 else f[:, ::-1].copy())


def cells(i0, j0, a, b=None):
    return {(i, j) for j in range(j0, j0 + (b or a)) for i in range(i0, i0 + a)}


def holed_box():
    """A 1 m box surface meshed face by face (welded), with holes of each kind:
    small (3 x 3 cells on the floor), large and planar (14 x 14 cells on the east wall: 56 edges,
    cut by chords with max_polygon 20), an opening (the doorway, 4 x 8 cells in the south wall) and a
    window (4 x 4 cells in the north wall) through which the station saw a wall 0.5 m outside."""
    faces = [box_face(2, 0.0, removed=cells(5, 5, 3)), box_face(2, 1.0),
             box_face(0, 0.0), box_face(0, 1.0, removed=cells(5, 5, 14)),
             box_face(1, 0.0, removed=cells(10, 0, 4, 8)), box_face(1, 1.0, removed=cells(10, 10, 4))]
    return merge(faces)


def box_scan():
    """Scan points of the holed box from a station inside it: every wall where it is (the holes are
    occlusion holes the scanner saw over), but through the window a wall 0.5 m outside."""
    rng = np.random.default_rng(5)
    inside = rng.random((60000, 3)).astype(np.float32)
    axis = rng.integers(0, 3, len(inside))
    inside[np.arange(len(inside)), axis] = rng.integers(0, 2, len(inside))
    outside = np.c_[rng.random(3000) * 2 - 0.5, np.full(3000, 1.5), rng.random(3000) * 2 - 0.5].astype(np.float32)
    window = (inside[:, 1] == 1) & (np.abs(inside[:, 0] - 0.48) < 0.08) & (np.abs(inside[:, 2] - 0.48) < 0.08)
    return np.concatenate([inside[~window], outside]), np.array([[0.5, 0.45, 0.5]], np.float32)


def box_openings():
    return project_io.validate({"version": 2, "scans": [{"name": "s", "path": "s.ply"}],
                                "openings": [{"name": "doorway", "min": [0.35, -0.1, -0.1],
                                              "max": [0.6, 0.1, 0.4]}]})["openings"]


def test_a_box_with_holes_of_each_kind():
    model = holed_box()
    assert topology(model)["nonmanifold_edges"] == 0
    scan, station = box_scan()
    openings = box_openings()
    out, inserts, report = seams.close_model(model, {"max_polygon": 20, "seen_tolerance": 0.02}, openings=openings,
                                             views=views_of(scan, station))
    assert report["before"]["holes"] == 4
    reasons = sorted(o["reason"].split(" (")[0] for o in report["open"])
    assert reasons == ["opening doorway", "seen through"]
    kinds = sorted(c["kind"] for c in report["closings"])
    assert kinds[0] == "liepa" and kinds[1:] and set(kinds[1:]) == {"liepa-cut"}
    topo = topology(out)
    assert topo["nonmanifold_edges"] == 0
    assert topo["boundary_edges"] == 2 * (4 + 8) + 4 * 4  # only the doorway and the window are left
    assert report["after"]["holes"] == 2
    assert report["closed_area"] == pytest.approx((9 + 196) * 0.04 ** 2, rel=1e-3)  # flat fills, exactly the holes
    v = out.vertices.astype(np.float64)
    f = out.faces
    assert np.all(np.linalg.norm(np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]), axis=1) > 0)
    assert {k for k, key, _ in inserts} == {"close"}  # nothing to bridge
