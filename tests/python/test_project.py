"""The project file (schema, errors naming the key, round trip) and its segmentation without
Blender; the headless reconstruct.py run when Blender is installed."""
import copy
import json
import os
import shutil
import subprocess

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import pipeline
from reliquary import project as project_io

ROOM_PROJECT = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "sample", "room_project.json")


@pytest.fixture
def room_project():
    with open(ROOM_PROJECT) as f:
        return json.load(f)


def test_load_resolves_paths_and_defaults():
    p = project_io.load(ROOM_PROJECT)
    assert os.path.isabs(p["scans"][0]["path"]) and os.path.isfile(p["scans"][0]["path"])
    assert p["scans"][0]["preview_points"] == 20000  # from the project-wide cap
    assert p["planes"][0]["method"] == "orthogonal" and p["planes"][0]["flip"] is False
    assert p["components"][0]["planes"][0]["offset"] == 0.0


@pytest.mark.parametrize("edit, needle", [
    (lambda d: d.pop("version"), "version: expected 1 or 2, got null"),
    (lambda d: d.update(version="1"), "version: expected 1 or 2"),
    (lambda d: d.pop("scans"), "missing key 'scans'"),
    (lambda d: d["scans"][0].update(path=3), "scans[0].path: expected a non-empty string, got 3"),
    (lambda d: d["scans"][0].update(matrix=[[1, 0], [0, 1]]), "scans[0].matrix: expected a 4x4 matrix"),
    (lambda d: d["landmarks"]["floor"][1].append(1.0), "landmarks.floor[1]: expected 3 finite numbers"),
    (lambda d: d["planes"][1].update(method="cubic"), "planes[1].method: expected one of"),
    (lambda d: d["planes"][1].update(landmarks="roof"), "planes[1].landmarks: no landmarks named 'roof'"),
    (lambda d: d["planes"][5].update(offset_of="nowhere"), "planes[5].offset_of: unknown plane 'nowhere'"),
    (lambda d: d["planes"].append(dict(d["planes"][0])), "planes[6].name: plane name 'floor' is used twice"),
    (lambda d: d["components"][2]["planes"][0].update(keep="inside"), "components[2].planes[0].keep"),
    (lambda d: d["components"][0]["planes"][0].update(plane="roof"), "components[0].planes[0].plane: unknown plane"),
    (lambda d: d["components"][0].update(planes=[]), "components[0]: component 'ground' has no cutting plane"),
    (lambda d: d.update(remainder="ground"), "remainder: 'ground' is also a component name"),
])
def test_bad_projects_name_the_key(tmp_path, room_project, edit, needle):
    edit(room_project)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(room_project))
    with pytest.raises(project_io.ProjectError) as exc:
        project_io.load(path)
    assert needle in str(exc.value)
    assert str(exc.value).startswith("bad.json")


def test_not_json(tmp_path):
    path = tmp_path / "x.json"
    path.write_text('{"version": 1,\n "scans": [}')
    with pytest.raises(project_io.ProjectError, match="x.json: not valid JSON: line 2"):
        project_io.load(path)


def test_save_load_round_trip(tmp_path):
    p = project_io.load(ROOM_PROJECT)
    shutil.copy(p["scans"][0]["path"], tmp_path / "room.pts")
    p["scans"][0]["path"] = str(tmp_path / "room.pts")
    p["scans"][0]["matrix"] = np.eye(4)  # numpy is accepted on save
    out = project_io.save(tmp_path / "p.json", p)
    raw = json.loads(open(out).read())
    assert raw["scans"][0]["path"] == "room.pts", "paths inside the project folder are saved relative"
    again = project_io.load(out)
    assert {k: v for k, v in again.items() if k != "path"} == json.loads(json.dumps(
        {k: v for k, v in p.items() if k != "path"}, default=lambda a: a.tolist()))


def test_fitted_planes_point_into_the_room():
    p = project_io.load(ROOM_PROJECT)
    c = cloud_io.read(p["scans"][0]["path"], offset=p["offset"])
    centre = project_io.scans_centre([c], [np.eye(4)])
    matrices, fits = project_io.plane_matrices(p, scan_centre=centre)
    normal = {n: pipeline.plane_of_matrix(m)[1] for n, m in matrices.items()}
    assert np.allclose(normal["floor"], [0, 0, 1], atol=1e-6)
    assert np.allclose(normal["west"], [1, 0, 0], atol=1e-6)
    assert np.allclose(normal["east"], [-1, 0, 0], atol=1e-6)
    assert np.allclose(normal["north"], [0, -1, 0], atol=1e-6)
    assert np.isclose(matrices["floor-skin"][2, 3], -10 + 0.03)
    assert all(f["rms"] < 1e-9 for f in fits.values())  # the landmarks lie on the ideal planes
    p["planes"][1]["flip"] = True
    matrices, _ = project_io.plane_matrices(p, scan_centre=centre)
    assert np.allclose(pipeline.plane_of_matrix(matrices["west"])[1], [-1, 0, 0], atol=1e-6)


def _room_truth():
    """What each room point is, from make_room.py's generation order (per scan: floor, south,
    north, west, east walls, plinth top): the indices of ROOM_PROJECT's labels."""
    block = np.repeat([1, 4, 5, 2, 3, 0], [6000, 3000, 3000, 2500, 2500, 800])
    return np.tile(block, 2)


def test_segment_project_labels_the_room():
    p = project_io.load(ROOM_PROJECT)
    c = cloud_io.read(p["scans"][0]["path"], offset=p["offset"])
    (labels,), names = project_io.segment_project(p, [c])
    assert names == ["plinth", "ground", "wall-west", "wall-east", "wall-south", "wall-north"]
    truth = _room_truth()
    # where two slabs overlap (a wall's foot in the ground slab, wall corners) first match wins
    x, y, z = (c.positions[:, i] for i in range(3))
    wall = truth >= 2
    ambiguous = wall & ((z < -10 + 0.03) | ((np.minimum(x, 4 - x) < 0.03) & (np.minimum(y, 3 - y) < 0.03)))
    assert (labels == truth)[~ambiguous].mean() == 1.0
    assert (labels == truth).mean() > 0.98
    assert np.count_nonzero(labels == 0) == 1600


def test_segment_manual_selection_and_cancel():
    p = project_io.load(ROOM_PROJECT)
    c = cloud_io.read(p["scans"][0]["path"], offset=p["offset"])
    from reliquary.preview import preview_indices

    index = preview_indices(len(c), 20000)
    pv = c.positions[index]
    sel = np.flatnonzero(pv[:, 2] > -9.45).tolist()
    p2 = copy.deepcopy(p)
    p2["components"].insert(0, {"name": "top", "planes": [], "manual": {"mode": "add", "selection": {"room": sel}}})
    p2["components"][3]["manual"] = {"mode": "subtract", "selection": {"room": sel}}  # wall-east: not its top
    (labels,), names = project_io.segment_project(p2, [c])
    assert names[1] == "top" and names[4] == "wall-east"
    z = c.positions[:, 2]
    # everything high is in 'top' (the preview covers the cloud densely), nothing high is east wall
    assert (labels[z > -9.40] == 1).mean() > 0.99
    assert not np.any((labels == 4) & (z > -9.40))
    from reliquary.errors import Cancelled

    with pytest.raises(Cancelled):
        project_io.segment_project(p, [c], progress=lambda f: f < 0.5)


def test_plane_to_local_matches_world():
    rng = np.random.default_rng(3)
    local = rng.normal(size=(500, 3))
    m = np.eye(4)
    a = np.linalg.qr(rng.normal(size=(3, 3)))[0] * 1.7  # rotation with uniform scale
    m[:3, :3], m[:3, 3] = a, [3, -2, 5]
    q, n, d = np.array([1.0, 2.0, 3.0]), np.array([0.3, -0.4, 0.866]), 0.25
    n = n / np.linalg.norm(n)
    world = pipeline.transform_points(local, m)
    ql, nl, dl = pipeline.plane_to_local(q, n, d, m)
    assert np.allclose(((world - q) @ n - d) / np.linalg.norm(a.T @ n), (local - ql) @ nl - dl)


def test_ray_pick_and_screen_ray():
    pts = np.array([[0, 0, -5.0], [0, 0, -10.0], [0.3, 0, -4.0]])
    assert pipeline.ray_pick(pts, [0, 0, 0], [0, 0, -1], 0.01) == 0, "front-most inside the cone"
    assert pipeline.ray_pick(pts, [0, 0, 0], [0, 0, 1], 0.01) is None
    view = np.eye(4)
    f = 1 / np.tan(np.radians(30))
    proj = np.array([[f, 0, 0, 0], [0, f, 0, 0], [0, 0, -1.002, -0.2002], [0, 0, -1, 0]])
    o, d = pipeline.screen_ray(400, 300, 800, 600, view, proj)
    assert np.allclose(d, [0, 0, -1]) and abs(o[2] + 0.1) < 1e-6
    o, d = pipeline.screen_ray(800, 300, 800, 600, view, proj)
    assert np.isclose(np.degrees(np.arctan2(d[0], -d[2])), 30)


@pytest.mark.skipif(shutil.which("blender") is None, reason="needs Blender")
def test_reconstruct_headless(tmp_path, source_dir):
    script = os.path.join(source_dir, "scripts", "reconstruct.py")
    r = subprocess.run(["blender", "-b", "--factory-startup", "-P", script, "--", ROOM_PROJECT,
                        "--out", str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    report = json.loads((tmp_path / "report.json").read_text())
    assert [s["step"] for s in report["steps"]] == ["import", "pose", "planes", "segment"]
    seg = report["steps"][-1]
    assert seg["points_in"] == seg["points_out"] == 35600
    assert report["components"]["plinth"] == 1600 and sum(report["components"].values()) == 35600
    assert (tmp_path / "room.blend").is_file()
    caches = sorted(os.listdir(tmp_path / "room_reliquary"))
    assert caches == sorted(n + ".ply" for n in ["room", "plinth", "ground", "wall-west", "wall-east",
                                                 "wall-south", "wall-north"])
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"version": 1, "scans": []}))
    r = subprocess.run(["blender", "-b", "--factory-startup", "-P", script, "--", str(bad), "--out",
                        str(tmp_path / "bad")], capture_output=True, text=True, timeout=300)
    assert r.returncode == 2 and "scans: a project needs at least one scan" in r.stderr, r.stderr


def test_component_clouds_gather_each_label_in_the_world_frame():
    rng = np.random.default_rng(4)
    a = cloud_io.PointCloud(positions=rng.random((100, 3), dtype=np.float32))
    b = cloud_io.PointCloud(positions=rng.random((80, 3), dtype=np.float32))
    moved = np.eye(4)
    moved[:3, 3] = (10.0, 0.0, -2.0)
    la, lb = np.arange(100) % 3, np.arange(80) % 3
    comps = pipeline.component_clouds([(a, np.eye(4)), (b, moved)], [la, lb], 2)
    assert [len(c) for c in comps] == [34 + 27, 33 + 27, 33 + 26]
    # the identity scan's points are kept bit for bit, the other is moved by its matrix
    np.testing.assert_array_equal(comps[1].positions[:33], a.positions[la == 1])
    np.testing.assert_allclose(comps[1].positions[33:], b.positions[lb == 1] + np.float32([10, 0, -2]), atol=1e-6)
    assert comps[1].positions.dtype == np.float32


def test_component_clouds_consume_gives_the_same_components_without_a_copy():
    rng = np.random.default_rng(5)
    def scan(n):
        return cloud_io.PointCloud(positions=rng.random((n, 3), dtype=np.float32),
                                   colors=rng.integers(0, 255, (n, 3), dtype=np.uint8),
                                   intensity=rng.random(n, dtype=np.float32), station=np.zeros(n, np.int32),
                                   stations=[{"position": [0, 0, 0]}], labels={"part": np.arange(n, dtype=np.int32)})
    a, b = scan(500), scan(300)
    la, lb = rng.integers(0, 4, 500), rng.integers(0, 4, 300)
    moved = np.eye(4)
    moved[:3, 3] = (1.0, 2.0, 3.0)
    want = pipeline.component_clouds([(a, np.eye(4)), (b, moved)], [la, lb], 3)
    got = pipeline.component_clouds([(a, np.eye(4)), (b, moved)], [la, lb], 3, consume=True)
    for w, g in zip(want, got):
        assert len(w) == len(g)
        for name in ("positions", "colors", "intensity", "station"):
            np.testing.assert_array_equal(getattr(w, name), getattr(g, name))
        np.testing.assert_array_equal(w.labels["part"], g.labels["part"])  # scan order kept
    # a single identity scan: the components are views of the (reordered) scan arrays
    c = scan(400)
    lab = rng.integers(0, 3, 400)
    comps = pipeline.component_clouds([(c, np.eye(4))], [lab], 2, consume=True)
    assert all(np.shares_memory(k.positions, c.positions) for k in comps if len(k))
    assert sorted(np.concatenate([k.labels["part"] for k in comps]).tolist()) == list(range(400))


def test_version_1_is_migrated_small_threshold_from_the_closing_limit(tmp_path):
    data = json.loads(open(ROOM_PROJECT).read())
    data["version"] = 1
    data["components"][0]["holes"] = {"close_max_edges": 30}
    p = project_io.validate(data)
    assert p["version"] == 2
    assert p["components"][0]["holes"]["small_max_edges"] == 30 and p["components"][0]["holes"]["close_max_edges"] == 30


def test_planes_json_is_the_planes_part_of_a_project(tmp_path):
    """The same landmarks in a PLANES.json and in a project give the same positive side."""
    import numpy as np

    data = json.loads(open(ROOM_PROJECT).read())
    lm = data["landmarks"][data["planes"][0]["landmarks"]]
    planes_json = {"planes": {"wall": {"landmarks": lm}, "floor": {"point": [0, 0, 0.05], "normal": [0, 0, 1]}},
                   "components": {"part": [{"plane": "wall", "keep": "positive"}, {"plane": "floor"}]}}
    (tmp_path / "planes.json").write_text(json.dumps(planes_json))
    scan = os.path.join(os.path.dirname(ROOM_PROJECT), data["scans"][0]["path"])
    proj = dict(data, planes="planes.json", scans=[dict(data["scans"][0], path=scan)])
    proj.pop("components")
    proj.pop("landmarks")
    (tmp_path / "p.json").write_text(json.dumps(proj))
    p = project_io.load(tmp_path / "p.json")
    assert [c["name"] for c in p["components"]] == ["part"]
    centre = np.asarray(lm, dtype=float).mean(axis=0) + [0.0, 0.0, 1.0]
    mats, _ = project_io.plane_matrices(p, scan_centre=centre)
    from reliquary import planes as planes_io
    resolved = planes_io.resolve_planes(planes_json, towards=centre)
    for name in ("wall", "floor"):
        np.testing.assert_allclose(mats[name][:3, 2], resolved[name]["normal"], atol=1e-9)
    assert mats["floor"][2, 2] > 0.99  # a given plane keeps its normal
