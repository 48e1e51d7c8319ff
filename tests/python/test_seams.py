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


def board_with_hole():
    """A 1 m board (25 x 25 cells of 4 cm) at z 1 with a 3 x 3 cell hole 4 cm from its west edge
    (x 0.04 .. 0.16, y 0.40 .. 0.52): a ragged occlusion hole at the front of a shelf board."""
    from test_hole_filling import grid_mesh

    v, f = grid_mesh(25, 0.04, cells(1, 10, 3))
    v[:, 2] = 1.0
    return Mesh(v, f)


def board_scan():
    """What a station 20 cm above the board, just off its west edge, returns: the board (not in
    the hole: something above it hid that part) and the floor 1 m below beyond the edge, so its rays
    pass the hole's plane 2 to 7 cm from the hole, beside it, not through it."""
    rng = np.random.default_rng(7)
    board = np.c_[rng.random((20000, 2)), np.ones(20000)].astype(np.float32)
    in_hole = (board[:, 0] > 0.04) & (board[:, 0] < 0.16) & (board[:, 1] > 0.40) & (board[:, 1] < 0.52)
    floor = np.c_[-0.3 * rng.random(6000), rng.random(6000), np.zeros(6000)].astype(np.float32)
    return np.concatenate([board[~in_hole], floor]), np.array([[-0.02, 0.46, 1.2]], np.float32)


def test_a_ragged_rim_beside_which_rays_pass_is_closed():
    model = board_with_hole()
    scan, station = board_scan()
    views = views_of(scan, station)
    # the board's own outline is the room's limit here: an opening holding most of it (not the hole)
    openings = project_io.validate({"version": 2, "scans": [{"name": "s", "path": "s.ply"}],
                                    "openings": [{"name": "outline", "min": [0.3, -0.1, 0.9],
                                                  "max": [1.1, 1.1, 1.1]}]})["openings"]
    out, inserts, report = seams.close_model(model, {}, openings=openings, views=views)
    assert report["closed"] == 1 and report["closed_area"] == pytest.approx(9 * 0.04 ** 2, rel=1e-3)
    (closing,) = report["closings"]
    assert closing["seen_fraction"] == 0.0  # no ray meets the closing: they all pass beside it
    assert [o["reason"] for o in report["open"]] == ["opening outline"]
    assert report["after"]["holes"] == 1 and report["after"]["nonmanifold_edges"] == 0
    # the scenario holds: rays to the floor cross the hole's plane within 9 cm of its rim (the older
    # sampled test's reach) and end 1 m beyond it, beside the hole, never through it
    floor = scan[scan[:, 2] == 0] - station[0]
    cross = station[0] + floor * ((1.0 - station[0, 2]) / floor[:, 2])[:, None]
    rim = np.array([[0.04, 0.46, 1.0]])
    assert np.sum(np.linalg.norm(cross - rim, axis=1) < 0.09) > 50


def one_tube():
    return Mesh(*tube(z0=0.0, z1=0.6, m=24))


def test_a_large_curved_closing_needs_scan_under_it():
    model = one_tube()
    station = np.array([[0.0, 0.0, 0.3]], np.float32)
    views = views_of(disk_points(0.0), station)  # the bottom end was scanned, the top end was not
    # Liepa's fairing domes each 0.126 m2 end cap by ~4 cm: returns within 8 cm support the bottom one
    out, _, report = seams.close_model(model, {"support_tolerance": 0.08}, views=views)
    assert report["closed"] == 1 and report["closings"][0]["support"] > 0.9
    assert report["closings"][0]["centroid"][2] < 0.1
    (left,) = report["open"]
    assert left["reason"].startswith("unsupported") and left["support"] == 0.0 and left["flatness"] > 0.005
    # a flat enough closing needs no support (an occlusion hole in a wall): here, the domes pass as flat
    out, _, report = seams.close_model(model, {"support_tolerance": 0.08, "max_flatness": 0.2}, views=views)
    assert report["closed"] == 2 and report["after"]["holes"] == 0
    # small closings need none either
    out, _, report = seams.close_model(model, {"support_tolerance": 0.08, "free_area": 0.2}, views=views)
    assert report["closed"] == 2


def test_a_pinched_quad_liepa_cannot_close_gets_a_fan():
    floor = box_face(2, 0.0, removed=cells(5, 5, 1))  # a one-cell hole in the floor of a closed box
    model = merge([floor, box_face(2, 1.0), box_face(0, 0.0), box_face(0, 1.0), box_face(1, 0.0), box_face(1, 1.0)])
    v, f = model.vertices, model.faces

    def corner(x, y):
        return int(np.argmin(np.linalg.norm(v - np.array([x, y, 0.0], np.float32), axis=1)))
    a, b, c, d = corner(0.2, 0.2), corner(0.24, 0.2), corner(0.24, 0.24), corner(0.2, 0.24)
    # two thin closed tents stand on the hole's diagonals: every triangulation of the quad needs an edge
    # the mesh already has, which Liepa's triangulation refuses
    p = len(v)
    v = np.vstack([v, [[0.22, 0.22, 0.3], [0.22, 0.22, 0.35]]]).astype(np.float32)
    f = np.vstack([f, [[a, c, p], [c, a, p], [b, d, p + 1], [d, b, p + 1]]]).astype(np.int32)
    model = Mesh(v, f)
    assert topology(model)["boundary_edges"] == 4
    out, _, report = seams.close_model(model, {"fan_max_edges": 0})
    assert report["closed"] == 0 and report["after"]["holes"] == 1
    out, _, report = seams.close_model(model, {})
    assert [c["kind"] for c in report["closings"]] == ["fan"]
    assert report["closings"][0]["area"] == pytest.approx(0.04 ** 2, rel=1e-4)
    assert report["after"] == {"boundary_edges": 0, "holes": 0, "nonmanifold_edges": 0}
    assert topology(out)["degenerate_triangles"] == 0


def test_the_workflow_step_builds_the_views_part_by_part():
    """workflow.seams: the stations' rays come from the parts (split in two here, as components
    stream past), and the step decides as close_model with those views does."""
    from reliquary import workflow
    from reliquary.cloud import PointCloud

    model = holed_box()
    scan, station = box_scan()
    half = len(scan) // 2
    parts = {name: PointCloud(positions=p, station=np.zeros(len(p), np.int32),
                              stations=[{"position": station[0].astype(np.float64)}])
             for name, p in (("a", scan[:half]), ("b", scan[half:]))}
    project = {"seams": {"max_polygon": 20, "seen_tolerance": 0.02}, "openings": box_openings()}
    out, inserts, report = workflow.seams(model, project, parts)
    reasons = sorted(o["reason"].split(" (")[0] for o in report["open"])
    assert reasons == ["opening doorway", "seen through"]
    assert report["after"]["holes"] == 2 and report["after"]["nonmanifold_edges"] == 0
    _, _, direct = seams.close_model(model, project["seams"], openings=project["openings"], views=views_of(scan, station))
    assert report["closed"] == direct["closed"] and report["after"] == direct["after"]
