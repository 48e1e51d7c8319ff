"""Workflow II core (reliquary.reconstruction) on synthetic data with known answers."""
import json

import numpy as np
import pytest

from reliquary import project as project_io
from reliquary import reconstruction as R
from reliquary.cloud import PointCloud
from reliquary.settings import FinishSettings, HolesSettings, MeshSettings


def sphere_cloud(n=6000, radius=1.0, seed=3):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    p = (radius * d).astype(np.float32)
    colors = np.clip((d * 0.5 + 0.5) * 255, 0, 255).astype(np.uint8)
    # one station at the centre: normals point inwards, towards the scanner (an interior)
    return PointCloud(positions=p, offset=np.array([100.0, 200.0, 0.0]), colors=colors,
                      station=np.zeros(n, np.int32), stations=[{"position": [100.0, 200.0, 0.0]}])


def wall_cloud(hole=True, spacing=0.01, seed=5):
    """A 2 x 2 m wall in the plane y = 0 with a shelf-shaped hole (x 0.6..1.4, z 0.5..1.2)
    and a shallow shelf box in front of it; one station at y = 2."""
    rng = np.random.default_rng(seed)
    g = np.arange(0, 2 + 1e-9, spacing)
    x, z = np.meshgrid(g, g)
    wall = np.c_[x.ravel(), np.zeros(x.size), z.ravel()]
    if hole:
        inside = (wall[:, 0] > 0.6) & (wall[:, 0] < 1.4) & (wall[:, 2] > 0.5) & (wall[:, 2] < 1.2)
        wall = wall[~inside]
    wall += rng.normal(scale=0.0005, size=wall.shape)
    colors = np.tile(np.array([[180, 160, 120]], np.uint8), (len(wall), 1))
    p = wall.astype(np.float32)
    return PointCloud(positions=p, colors=colors, station=np.zeros(len(p), np.int32),
                      stations=[{"position": [1.0, 2.0, 1.0]}])


def test_mesh_settings_defaults_and_errors():
    s = MeshSettings.parse()
    assert s == MeshSettings.parse({}) and s.radii == [1.0, 2.0, 3.0] and s == MeshSettings()
    assert s.size == 0.0  # derived from the component's measured spacing (defaults.resolve_mesh)
    assert MeshSettings.parse({"radii": "3, 6"}).radii == [3.0, 6.0]
    with pytest.raises(ValueError, match=r"mesh.size: expected 0..100, got -1"):
        MeshSettings.parse({"size": -1})
    with pytest.raises(ValueError, match=r"mesh.sampling: expected one of 'poisson', 'voxel', 'none', got 'grid'"):
        MeshSettings.parse({"sampling": "grid"})
    with pytest.raises(ValueError, match=r"increasing"):
        MeshSettings.parse({"radii": [4, 2]})
    with pytest.raises(ValueError, match=r"unknown key\(s\) colour"):
        MeshSettings.parse({"colour": 1})
    with pytest.raises(ValueError, match=r"absurd"):
        MeshSettings.parse({"radii": [2, 1000]})
    with pytest.raises(ValueError, match=r"voxel sampling is by size"):
        MeshSettings.parse({"sampling": "voxel", "by": "count"})
    with pytest.raises(ValueError, match=r"components\[2\].mesh.count: expected a whole number, got 1.5"):
        MeshSettings.parse({"count": 1.5}, "components[2].mesh")


def test_settings_round_trip_and_one_default():
    for cls in (MeshSettings, HolesSettings, FinishSettings):
        assert cls.parse(cls().to_dict()) == cls()
    h = HolesSettings.parse({"fill": [{"face": "3"}], "patches": [{"path": "p.ply"}]})
    assert h.fill[0].face == 3 and h.fill[0].mode == "holes" and h.patches[0].support == 0.1
    assert (h.close_max_edges, h.small_max_edges) == (30, 60)  # two settings now, no longer one doing both
    with pytest.raises(ValueError, match=r"holes.fill\[0\].face: expected 'auto' or 0..5, got 7"):
        HolesSettings.parse({"fill": [{"face": 7}]})
    with pytest.raises(ValueError, match=r"holes.patches\[0\].path"):
        HolesSettings.parse({"patches": [{"support": 0.2}]})


def test_mesh_component_sphere_is_closed_manifold_coloured_and_faces_the_station():
    c = sphere_cloud()
    m = R.mesh_component(c, {"sampling": "poisson", "size": 0.05, "radii": [2, 4], "min_component": 10})
    assert m.report["orientation"] == "stations"
    assert m.report["nonmanifold_edges"] == 0
    topo = R.topology(m)
    assert topo["boundary_edges"] <= 0.01 * 3 * len(m.faces)  # essentially closed
    assert m.colors is not None and m.colors.shape == (len(m.vertices), 3)
    np.testing.assert_array_equal(m.offset, c.offset)
    # faces point to the station at the centre (inwards)
    v = m.vertices.astype(np.float64)
    a, b, cc = v[m.faces[:, 0]], v[m.faces[:, 1]], v[m.faces[:, 2]]
    n = np.cross(b - a, cc - a)
    centre = (a + b + cc) / 3
    assert np.mean(np.einsum("ij,ij->i", n, -centre) > 0) > 0.99
    # vertices are sampled scan points: their colours are the scan's colours at those points
    idx = np.asarray([np.argmin(np.linalg.norm(c.positions - p, axis=1)) for p in m.vertices[:50]])
    np.testing.assert_array_equal(m.colors[:50], c.colors[idx])


def test_mesh_component_without_stations_faces_the_interior_point():
    c = sphere_cloud(4000)
    c.station, c.stations = None, []
    m = R.mesh_component(c, {"size": 0.06}, interior_point=[0, 0, 0])
    assert m.report["orientation"].startswith("mst")
    v = m.vertices.astype(np.float64)
    a, b, cc = v[m.faces[:, 0]], v[m.faces[:, 1]], v[m.faces[:, 2]]
    inward = np.einsum("ij,ij->i", np.cross(b - a, cc - a), -(a + b + cc) / 3) > 0
    assert inward.mean() > 0.95


def test_mesh_component_by_count_and_voxel():
    c = sphere_cloud(4000)
    m = R.mesh_component(c, {"by": "count", "count": 1500, "radii": [2, 4]})
    assert 1200 <= m.report["points_sampled"] <= 1650  # Poisson-disk: a radius search for ~count
    v = R.mesh_component(c, {"sampling": "voxel", "size": 0.08})
    assert v.report["points_sampled"] < 4000 and len(v.faces) > 0


def test_mesh_component_errors():
    with pytest.raises(ValueError, match="has 2 points"):
        R.mesh_component(PointCloud(positions=np.zeros((2, 3), np.float32)))
    bad = sphere_cloud(500)
    bad.positions[3, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        R.mesh_component(bad)
    with pytest.raises(ValueError, match="all 100 points of the component coincide"):
        R.mesh_component(PointCloud(positions=np.ones((100, 3), np.float32)))
    with pytest.raises(ValueError, match="too large"):
        R.mesh_component(sphere_cloud(500), {"size": 50.0})


def test_mesh_component_cancels():
    from reliquary.errors import Cancelled

    calls = []

    def progress(f):
        calls.append(f)
        return f < 0.3

    with pytest.raises(Cancelled):
        R.mesh_component(sphere_cloud(3000), progress=progress)
    assert calls


def holed_sphere():
    m = R.mesh_component(sphere_cloud(), {"size": 0.05, "radii": [2, 4], "min_component": 10})
    centre = m.vertices[m.faces].mean(axis=1)
    keep = ~((centre[:, 2] > 0.93))  # a polar cap off: one hole of a few dozen edges
    return R.Mesh(m.vertices, m.faces[keep], m.offset, m.colors)


def test_close_small_holes_insert_merges_into_a_closed_model():
    m = holed_sphere()
    holes = R.find_holes(m)
    big = holes[0]
    assert big["kind"] in ("small", "planar", "curved") and big["edges"] >= 10
    assert big["centroid"][2] > 0.9 and big["radius"] > 0.2
    ins = R.close_small_holes(m, max_edges=200)
    assert ins.report["closed"] >= 1 and len(ins.faces) > 0
    # the insert is its own mesh: its rim vertices are copies of the hole's loop vertices
    loop_pos = m.vertices[big["loop"]]
    d = np.min(np.linalg.norm(ins.vertices[:, None, :] - loop_pos[None, :, :], axis=2), axis=1)
    assert (d < 1e-6).sum() >= big["edges"]
    merged = R.merge([m, ins])
    assert merged.report["nonmanifold_edges"] == 0
    assert merged.report["welded_vertices"] >= big["edges"]
    before = R.topology(m)["boundary_edges"]
    assert merged.report["boundary_edges"] < before - big["edges"] + 1
    assert merged.colors is not None and len(merged.colors) == len(merged.vertices)


def test_close_small_holes_respects_max_edges():
    m = holed_sphere()
    ins = R.close_small_holes(m, max_edges=3)
    big = R.find_holes(m)[0]["edges"]
    assert ins.report["skipped"] >= 1 or big <= 3


def test_fill_from_plane_covers_the_shelf_hole_and_welds():
    c = wall_cloud()
    m = R.mesh_component(c, {"size": 0.02, "radii": [2, 4]})
    faces = R.box_faces(c)
    assert len(faces) == 6
    best = max(faces, key=lambda f: f["points_near"])
    assert abs(abs(best["normal"][1]) - 1) < 1e-3 and best["points_near"] > 0.9 * len(c)
    ins = R.fill_from_plane(c, m, face="auto", mode="holes")
    assert len(ins.faces) > 0
    # a thin wall: both y faces lie on it, either will do; the station (y = 2) sees nothing through it
    chosen = faces[ins.report["face"]]
    assert abs(abs(chosen["normal"][1]) - 1) < 1e-3
    assert ins.report["stations"] == 1 and ins.report["face_verdicts"][ins.report["face"]].startswith("chosen:")
    assert ins.report["trimmed_cells"] == 0
    v = ins.vertices
    assert np.abs(v[:, 1]).max() < 0.01  # in the wall plane
    # it covers the hole's middle, and little of the existing wall
    inside = (v[:, 0] > 0.65) & (v[:, 0] < 1.35) & (v[:, 2] > 0.55) & (v[:, 2] < 1.15)
    assert inside.mean() > 0.6
    assert ins.colors is not None and np.abs(ins.colors.astype(int) - [180, 160, 120]).max() < 30
    merged = R.merge([m, ins])
    assert merged.report["nonmanifold_edges"] == 0


def test_fill_from_plane_errors():
    c = wall_cloud()
    m = R.mesh_component(c, {"size": 0.04})
    with pytest.raises(ValueError, match="face must be 'auto' or 0..5, got 7"):
        R.fill_from_plane(c, m, face=7)
    with pytest.raises(ValueError, match="mode must be"):
        R.fill_from_plane(c, m, mode="all")
    with pytest.raises(ValueError, match="mesh is empty"):
        R.fill_from_plane(c, R.empty_mesh(c.offset))


def test_fit_patch_pulls_a_moved_copy_onto_the_surface():
    # a half cylinder "vault" with a hole; the patch is a piece of it moved 3 cm and 2 degrees
    rng = np.random.default_rng(1)
    t = rng.uniform(0, np.pi, 20000)
    y = rng.uniform(0, 2, 20000)
    p = np.c_[np.cos(t), y, np.sin(t)]
    hole = (np.abs(t - np.pi / 2) < 0.25) & (np.abs(y - 1) < 0.25)
    c = PointCloud(positions=p[~hole].astype(np.float32), station=np.zeros((~hole).sum(), np.int32),
                   stations=[{"position": [0.0, 1.0, 0.0]}])
    m = R.mesh_component(c, {"size": 0.03})
    piece = (np.abs(t - np.pi / 2) < 0.35) & (np.abs(y - 1) < 0.35)
    pc = PointCloud(positions=p[piece].astype(np.float32), station=np.zeros(piece.sum(), np.int32),
                    stations=[{"position": [0.0, 1.0, 0.0]}])
    patch = R.mesh_component(pc, {"size": 0.03})
    a = np.radians(2.0)
    rot = np.array([[1, 0, 0], [0, np.cos(a), -np.sin(a)], [0, np.sin(a), np.cos(a)]])  # about x: a tilt
    centre = np.array([0.0, 1.0, 1.0])
    patch.vertices = ((patch.vertices - centre) @ rot.T + centre + [0.0, 0.0, 0.03]).astype(np.float32)
    before = np.linalg.norm(patch.vertices[:, [0, 2]], axis=1)
    assert np.percentile(np.abs(before - 1), 95) > 0.025
    fitted = R.fit_patch(patch, m, support=0.2, rim_distance=0.08)
    r = np.linalg.norm(fitted.vertices[:, [0, 2]], axis=1)
    assert np.percentile(np.abs(r - 1), 95) < 0.01  # back on the cylinder
    assert fitted.report["gap_p95_after"] < fitted.report["gap_p95_rigid"] or fitted.report["gap_p95_rigid"] < 0.005
    assert 1.0 < fitted.report["rotation_deg"]  # the cylinder is free to turn about its axis


def test_merge_errors_and_offsets():
    with pytest.raises(ValueError, match="no mesh to merge"):
        R.merge([R.empty_mesh(np.zeros(3))])
    tri = R.Mesh(np.eye(3, dtype=np.float32), [[0, 1, 2]], [10, 0, 0])
    other = R.Mesh(np.eye(3, dtype=np.float32) + [1, 0, 0], [[0, 1, 2]], [9, 0, 0])  # the same triangle
    merged = R.merge([tri, other], weld_distance=1e-4)
    assert merged.report["welded_vertices"] == 3 and len(merged.faces) == 1
    with pytest.raises(ValueError, match="weld_distance"):
        R.merge([tri], weld_distance=-1)
    with pytest.raises(ValueError, match=r"mesh colours: expected \(3, 3\) uint8"):
        R.Mesh(np.eye(3, dtype=np.float32), [[0, 1, 2]], colors=np.zeros((2, 3), np.uint8))


def test_project_round_trips_workflow2_settings(tmp_path):
    (tmp_path / "scan.ply").write_bytes(b"")
    data = {"version": 1, "name": "p", "scans": [{"name": "scan", "path": "scan.ply"}],
            "landmarks": {"a": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]},
            "planes": [{"name": "a"}],
            "components": [{"name": "c", "planes": [{"plane": "a"}],
                            "mesh": {"size": 0.02, "radii": [2, 5]},
                            "holes": {"close_max_edges": 40, "fill": [{"face": 3}],
                                      "patches": [{"path": "patch.ply"}]}}],
            "remainder_mesh": {"sampling": "voxel", "size": 0.03},
            "remainder_holes": {"close_max_edges": 20, "patches": [{"path": "roof-patch.ply"}]},
            "finish": {"truth": "truth.ply", "simplify_faces": 5000}}
    path = tmp_path / "p.json"
    path.write_text(json.dumps(data))
    p = project_io.load(path)
    comp = p["components"][0]
    assert comp["mesh"]["size"] == 0.02 and comp["mesh"]["normals_k"] == 16
    assert comp["holes"]["fill"] == [{"face": 3, "mode": "holes"}]
    assert comp["holes"]["patches"][0]["path"] == str(tmp_path / "patch.ply")
    assert p["finish"]["truth"] == str(tmp_path / "truth.ply") and p["finish"]["camera"] is True
    assert p["remainder_holes"]["close_max_edges"] == 20
    assert p["remainder_holes"]["patches"][0]["path"] == str(tmp_path / "roof-patch.ply")
    out = tmp_path / "sub" / "q.json"
    out.parent.mkdir()
    project_io.save(out, p)
    saved = json.loads(out.read_text())
    assert saved["finish"]["truth"] == str(tmp_path / "truth.ply")  # outside: absolute
    project_io.save(path, p)
    assert json.loads(path.read_text())["components"][0]["holes"]["patches"][0]["path"] == "patch.ply"
    # a relative path handed to save() is relative to the project's folder, not the working directory
    project_io.save(path, dict(p, finish=dict(p["finish"], truth="truth.ply")))
    assert json.loads(path.read_text())["finish"]["truth"] == "truth.ply"
    data["components"][0]["holes"]["fill"] = [{"face": 9}]
    path.write_text(json.dumps(data))
    with pytest.raises(project_io.ProjectError, match=r"components\[0\].holes.fill\[0\].face: expected 'auto' or 0..5, got 9"):
        project_io.load(path)
    data["components"][0]["holes"]["fill"] = []
    data["finish"] = {"tau": 0}
    path.write_text(json.dumps(data))
    with pytest.raises(project_io.ProjectError, match=r"finish.tau: expected 1e-05..10, got 0"):
        project_io.load(path)


def test_smooth_setting_takes_range_noise_off_the_sampled_points():
    rng = np.random.default_rng(7)
    g = np.arange(0, 1, 0.005)
    x, y = np.meshgrid(g, g)
    p = np.c_[x.ravel(), y.ravel(), rng.normal(scale=0.001, size=x.size)].astype(np.float32)
    c = PointCloud(positions=p, station=np.zeros(len(p), np.int32), stations=[{"position": [0.5, 0.5, 2.0]}])
    rough = R.mesh_component(c, {"size": 0.02, "smooth": False})
    smooth = R.mesh_component(c, {"size": 0.02, "smooth": True})
    assert smooth.report["smoothed_points"] > 0.5 * smooth.report["points_sampled"]
    rms = lambda m: float(np.sqrt(np.mean(m.vertices[:, 2].astype(np.float64) ** 2)))
    assert rms(smooth) < 0.5 * rms(rough)
    # 5 mm spacing: about 3 scan points within 6 mm, fewer than the 10 a local surface needs
    sparse = R.mesh_component(c, {"size": 0.02, "smooth": True, "smooth_radius": 0.006})
    assert sparse.report["smoothed_points"] == 0
    np.testing.assert_array_equal(sparse.vertices, rough.vertices)
    with pytest.raises(ValueError, match="mesh.smooth: expected true or false"):
        MeshSettings.parse({"smooth": "yes"})
    with pytest.raises(ValueError, match="mesh.smooth_radius: expected 0.0001..10, got -0.01"):
        MeshSettings.parse({"smooth_radius": -0.01})
    with pytest.raises(ValueError, match=r"mesh.smooth_radius: expected 0.0001..10, got 20"):
        MeshSettings.parse({"smooth_radius": 20})


def test_auto_face_is_the_wall_behind_not_the_busier_front():
    # the wall (y = 0) with its shelf hole, and in front of it (y = 0.4) a denser "shelf front"
    # with more points than the wall: the station is in the room (y = 2)
    c = wall_cloud()
    rng = np.random.default_rng(9)
    front = np.c_[rng.uniform(0, 2, 60000), np.full(60000, 0.4), rng.uniform(0, 2, 60000)].astype(np.float32)
    both = PointCloud(positions=np.concatenate([c.positions, front]),
                      colors=np.concatenate([c.colors, np.full((len(front), 3), 90, np.uint8)]),
                      station=np.zeros(len(c) + len(front), np.int32), stations=c.stations)
    faces = R.box_faces(both)
    busiest = max(faces, key=lambda f: f["points_near"])
    assert busiest["centre"][1] > 0.3  # by points alone the front would win
    wall_only = R.mesh_component(c, {"size": 0.02})
    ins = R.fill_from_plane(both, wall_only, face="auto")
    verdicts = ins.report["face_verdicts"]
    assert ins.report["stations"] == 1 and verdicts[ins.report["face"]].startswith("chosen:")
    front = faces.index(busiest)
    assert verdicts[front].startswith("rejected, would hide scanned surface"), verdicts[front]
    assert np.abs(ins.vertices[:, 1]).max() < 0.02, "the insert must lie on the wall, not the front"
    # the sample of a mesh has no stations of its own: they can be given
    ins2 = R.fill_from_plane(PointCloud(positions=both.positions, colors=both.colors), wall_only, face="auto",
                             stations=R.station_positions(both))
    assert ins2.report["face"] == ins.report["face"] and ins2.report["stations"] == 1
    # without any station the support alone decides (the front), and the report says so
    blind = R.fill_from_plane(PointCloud(positions=both.positions, colors=both.colors), wall_only, face="auto")
    assert blind.report["stations"] == 0 and "no stations" in blind.report["face_verdicts"][blind.report["face"]]


def test_a_few_stray_points_do_not_move_the_box_faces():
    c = wall_cloud()
    stray = np.array([[1.0, -2.0, 1.0], [1.2, -2.1, 0.8]], np.float32)  # a glimpse through a door
    c2 = PointCloud(positions=np.concatenate([c.positions, stray]))
    back = min(f["centre"][1] for f in R.box_faces(c2))
    assert back > -0.05


def test_simplify_keeps_colours_of_kept_vertices_and_says_what_is_wrong():
    g = np.arange(0, 1.0001, 0.01)
    x, y = np.meshgrid(g, g)
    V = np.c_[x.ravel(), y.ravel(), 0.05 * np.sin(3 * x.ravel())].astype(np.float32)
    n = len(g)
    q = (np.arange(n - 1)[:, None] * n + np.arange(n - 1)[None, :]).ravel()
    F = np.concatenate([np.c_[q, q + 1, q + n + 1], np.c_[q, q + n + 1, q + n]]).astype(np.int32)
    C = (np.c_[x.ravel(), y.ravel(), np.zeros(len(V))] * 255).astype(np.uint8)  # colour = position
    m = R.Mesh(V, F, np.array([1000.0, 0.0, 0.0]), C)
    s = R.simplify(m, 2000)
    assert len(s.faces) <= 2000 and len(s.faces) > 1500 and s.report["reached_target"]
    assert s.report["faces_in"] == len(F) and abs(s.report["ratio"] - len(s.faces) / len(F)) < 1e-12
    np.testing.assert_array_equal(s.offset, m.offset)
    # each kept vertex keeps its own colour: colour still encodes its position
    np.testing.assert_array_equal(s.colors[:, :2], (s.vertices[:, :2] * 255).astype(np.uint8))
    # the sheet's outline stays on the unit square's edges
    topo = R.topology(s)
    assert topo["boundary_edges"] > 0 and topo["nonmanifold_edges"] == 0
    e = np.sort(np.concatenate([s.faces[:, [0, 1]], s.faces[:, [1, 2]], s.faces[:, [2, 0]]]), axis=1)
    u, c = np.unique(e, axis=0, return_counts=True)
    rim = s.vertices[np.unique(u[c == 1])]
    on_edge = (np.abs(rim[:, :2]) < 1e-6) | (np.abs(rim[:, :2] - 1) < 1e-6)
    assert on_edge.any(axis=1).mean() > 0.95  # all but the few small holes of dropped folds
    assert s.report["nonmanifold_faces_dropped"] >= 0
    tet = R.Mesh(np.float32([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]]),
                 np.int32([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]]), np.zeros(3), None)
    with pytest.raises(ValueError, match=r"simplify: 1 triangles is too few for this model \(4 triangles\)"):
        R.simplify(tet, 1)  # a closed tetrahedron collapses to nothing
    with pytest.raises(ValueError, match="simplify: target triangles: expected a positive whole number, got 0"):
        R.simplify(m, 0)
    with pytest.raises(ValueError, match="simplify: the model has no triangles"):
        R.simplify(R.Mesh(V, np.zeros((0, 3), np.int32), m.offset, C), 100)
