"""`simulate` and `evaluate` from the command line, on a small chapel (seconds)."""
import hashlib
import json
import os

import numpy as np
import pytest

from reliquary import cloud, native

SMALL = {"parameters": {"bones_per_box": 80, "crania_per_box": 5, "cranium_subdivisions": 1,
                        "grid": 0.2}}


@pytest.fixture(scope="module")
def small_run(tmp_path_factory):
    from conftest import run_cli
    d = tmp_path_factory.mktemp("sim")
    scene = d / "small.json"
    scene.write_text(json.dumps(SMALL))
    out = d / "out"
    r = run_cli("simulate", out, "--points", 30000, "--stations", 4, "--seed", 3, "--scene", scene)
    assert r.returncode == 0, r.stderr
    return d, out


def _digest(path):
    return hashlib.sha256(open(path, "rb").read()).hexdigest()


def test_simulate_writes_every_file(small_run):
    d, out = small_run
    doc = json.load(open(out / "scene.json"))
    assert doc["format"] == "reliquary-chapel-1"
    assert [p["name"] for p in doc["parts"]][:3] == ["roof", "entrance", "ground"]
    assert [p["id"] for p in doc["parts"]] == list(range(10))
    assert len(doc["stations"]) == 4
    assert abs(doc["points"] - 30000) < 0.05 * 30000
    assert doc["parameters"]["bones_per_box"] == 80
    scan = cloud.read(out / "scan.ply")
    assert len(scan) == doc["points"]
    assert set(np.unique(scan.station)) == {0, 1, 2, 3}
    assert scan.labels["part"].min() >= 0 and scan.labels["part"].max() <= 9
    assert [s["position"] is not None for s in scan.stations] == [True] * 4
    counts = np.bincount(scan.labels["part"], minlength=10)
    assert counts.tolist() == [p["points"] for p in doc["parts"]]
    pts = cloud.read(out / "scan.pts")
    assert pts.report["scans"] == 4 and len(pts) == len(scan)
    np.testing.assert_allclose(pts.world_positions(), scan.world_positions(), atol=6e-5)
    truth = cloud.read(out / "truth.ply")
    assert truth.faces is not None and len(truth.faces) == doc["triangles"]
    assert set(np.unique(truth.labels["part"])) == set(range(10))


def test_station_ptx_reads_back_to_the_same_world_points(small_run):
    d, out = small_run
    doc = json.load(open(out / "scene.json"))
    scan = cloud.read(out / "scan.ply")
    for s in doc["stations"]:
        ptx = cloud.read(out / s["files"]["ptx"])
        mine = scan.world_positions()[scan.station == s["index"]]
        assert len(ptx) == s["points"] == len(mine)
        np.testing.assert_allclose(ptx.world_positions(), mine, atol=2e-4)
        np.testing.assert_allclose(ptx.stations[0]["transform"], np.array(s["pose"]), atol=1e-8)
        spts = cloud.read(out / s["files"]["pts"])
        np.testing.assert_allclose(spts.world_positions(), mine, atol=6e-5)


def test_simulate_is_deterministic(small_run, cli):
    d, out = small_run
    again = d / "again"
    r = cli("simulate", again, "--points", 30000, "--stations", 4, "--seed", 3, "--scene", d / "small.json")
    assert r.returncode == 0, r.stderr
    for name in ("scan.ply", "truth.ply", "scan.pts", "stations/station_02.ptx"):
        assert _digest(out / name) == _digest(again / name), name
    # An earlier scene.json reproduces the run too.
    third = d / "third"
    r = cli("simulate", third, "--points", 30000, "--scene", out / "scene.json")
    assert r.returncode == 0, r.stderr
    assert _digest(out / "scan.ply") == _digest(third / "scan.ply")


def test_evaluate_truth_against_itself(small_run, cli):
    d, out = small_run
    r = cli("evaluate", out / "truth.ply", "--reference", out / "truth.ply", "--tau", 0.01,
            "--samples", 40000, "--visible", out / "scan.ply", "--visibility-radius", 0.05, "--json")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    for k in ("precision", "recall", "fscore", "chamfer", "hausdorff", "boundary_edges",
              "nonmanifold_edges", "components"):
        assert k in j
    # zero up to float32 rounding of the sample points
    assert j["fscore"] == 1.0 and j["chamfer"] < 1e-6 and j["hausdorff"] < 1e-5
    assert 0.05 < j["unseen_fraction"] < 0.95  # stacks' cores, walls behind shelves
    assert j["visibility"] == "scan"


def test_evaluate_errors_and_nonmanifold(tmp_path, cli):
    V = np.array([[0, 0, 0], [1, 0, 0], [0.5, 1, 0], [0.5, -1, 0], [0.5, 0, 1]], np.float32)
    F = np.array([[0, 1, 2], [1, 0, 3], [0, 1, 4]], np.int32)
    cloud.write(tmp_path / "nm.ply", cloud.PointCloud(positions=V, faces=F))
    cloud.write(tmp_path / "pts.ply", cloud.PointCloud(positions=V))
    r = cli("evaluate", tmp_path / "nm.ply", "--reference", tmp_path / "nm.ply", "--tau", 0.01, "--json")
    assert r.returncode == 0, r.stderr
    j = json.loads(r.stdout)
    assert j["nonmanifold_edges"] == 1 and j["fscore"] == 1.0
    assert "non-manifold" in r.stderr
    r = cli("evaluate", tmp_path / "pts.ply", "--reference", tmp_path / "nm.ply", "--tau", 0.01)
    assert r.returncode == 2 and "no triangles" in r.stderr
    r = cli("evaluate", tmp_path / "nm.ply", "--reference", tmp_path / "nm.ply", "--tau", 0)
    assert r.returncode == 2 and "tau" in r.stderr


def test_bad_scene_parameters_are_named(tmp_path, cli):
    (tmp_path / "bad.json").write_text(json.dumps({"parameters": {"widht": 4}}))
    r = cli("simulate", tmp_path / "o", "--points", 1000, "--scene", tmp_path / "bad.json")
    assert r.returncode == 2 and "widht" in r.stderr
    (tmp_path / "neg.json").write_text(json.dumps({"width": -4}))
    r = cli("simulate", tmp_path / "o", "--points", 1000, "--scene", tmp_path / "neg.json")
    assert r.returncode == 2 and "width" in r.stderr


def test_committed_sample_is_consistent(source_dir):
    d = os.path.join(source_dir, "assets", "chapel")
    doc = json.load(open(os.path.join(d, "scene.json")))
    scan = cloud.read(os.path.join(d, "scan.ply"))
    assert len(scan) == doc["points"]
    assert 250000 < len(scan) < 350000
    st = cloud.read(os.path.join(d, "stations", "station_05.pts"))
    np.testing.assert_allclose(st.world_positions(), scan.world_positions()[scan.station == 5], atol=6e-4)
    total = sum(os.path.getsize(os.path.join(r, f)) for r, _, fs in os.walk(d) for f in fs)
    assert total < 31e6
