"""The crypt simulation (simulate --crypt): streamed scan, parts, stations; its project
(assets/crypt/make_project.py) and an out-of-core run of it with tiles (docs/scale-out.md)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
ENV = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))


def cli(*args, check=True):
    r = subprocess.run([sys.executable, "-m", "reliquary", *args], env=ENV, capture_output=True, text=True)
    if check and r.returncode:
        raise AssertionError("reliquary %s: exit %d\n%s" % (" ".join(args), r.returncode, r.stderr[-2000:]))
    return r


@pytest.fixture(scope="module")
def crypt(tmp_path_factory):
    d = str(tmp_path_factory.mktemp("crypt"))
    cli("simulate", d, "--crypt", "2", "--points", "150000", "--seed", "3")
    return d


def test_crypt_scene_parts_and_stations():
    m = native.load()
    d = m.generate_crypt({"bays": 3}, 1)
    names = m.crypt_part_names({"bays": 3})
    assert names[:4] == ["vault", "ground", "piers", "bay-1-north"] and names[-1] == "bay-3-stack"
    counts = np.bincount(d["face_part"], minlength=len(names))
    assert counts[0] and counts[1] and counts[2]  # vaults, floor, piers
    assert counts[names.index("bay-2-stack")] > 0 and counts[names.index("bay-1-stack")] == 0  # every other bay
    st = d["default_stations"]
    assert st.shape == (24, 3) and np.all((st[:, 0] > 0) & (st[:, 0] < 3 * 4.5))
    assert float(d["vertices"][:, 0].max()) == pytest.approx(13.5, abs=1e-4)
    with pytest.raises(ValueError, match="bays"):
        m.generate_crypt({"bays": 0}, 1)
    with pytest.raises(ValueError, match="unknown crypt parameter"):
        m.generate_crypt({"bay": 3}, 1)


def test_crypt_scan_streamed(crypt):
    scene = json.load(open(os.path.join(crypt, "scene.json")))
    assert scene["format"] == "reliquary-crypt-1" and len(scene["stations"]) == 16
    c = cloud_io.read(os.path.join(crypt, "scan.ply"))
    assert len(c) == scene["points"] and 100_000 < len(c) < 220_000
    assert sum(p["points"] for p in scene["parts"]) == len(c)
    assert len(c.stations) == 16 and np.array_equal(np.unique(c.station), np.arange(16))
    assert np.all(np.diff(c.station) >= 0)  # station by station
    np.testing.assert_allclose(c.stations[5]["position"], scene["stations"][5]["position"], atol=1e-6)
    counts = np.bincount(c.labels["part"], minlength=len(scene["parts"]))
    assert counts.tolist() == [p["points"] for p in scene["parts"]]
    # the same seed gives the same file
    d2 = crypt + "-again"
    cli("simulate", d2, "--crypt", "2", "--points", "150000", "--seed", "3")
    assert open(os.path.join(crypt, "scan.ply"), "rb").read() == open(os.path.join(d2, "scan.ply"), "rb").read()


def test_crypt_project_and_out_of_core_run(crypt):
    project = os.path.join(crypt, "project.json")
    subprocess.run([sys.executable, os.path.join(ROOT, "assets", "crypt", "make_project.py"),
                    os.path.join(crypt, "scan.ply"), project], env=ENV, check=True, capture_output=True)
    p = json.load(open(project))
    assert [c["name"] for c in p["components"]] == ["ground", "bay-1-north", "bay-1-south", "bay-2-north",
                                                      "bay-2-south", "bay-2-stack"]
    assert p["remainder"] == "vault" and not p["seams"]["enabled"]
    # lighter meshing for a test: no smoothing, no plane fills
    for c in p["components"]:
        c["mesh"]["smooth"] = False
        c["holes"]["fill"] = []
    p["remainder_mesh"]["smooth"] = False
    with open(project, "w") as f:
        json.dump(p, f)
    out = os.path.join(crypt, "out")
    cli("reconstruct", project, "--out", out, "--memory", "1GB", "--tile-points", "40000")
    rep = json.load(open(os.path.join(out, "report.json")))
    truth = json.load(open(os.path.join(crypt, "scene.json")))["parts"]
    assert rep["points"] == sum(t["points"] for t in truth)
    comps = rep["components"]
    # the segmentation finds the simulator's parts: each wall component holds mostly its part's points
    assert comps["bay-2-stack"] > 0.5 * truth[[t["name"] for t in truth].index("bay-2-stack")]["points"]
    assert rep["meshes"]["vault"]["tiles"] >= 2
    assert rep["model"]["nonmanifold_edges"] == 0 and rep["model"]["triangles"] > 20_000
    assert all(t["peak_mb"] < 1000 for t in rep["tasks"])


def test_threads_give_the_same_model(crypt):
    """In memory, --threads 2 (two component tasks at once) gives the one-thread run's model byte for
    byte and its report steps in project order."""
    project = os.path.join(crypt, "project.json")
    if not os.path.exists(project):
        test_crypt_project_and_out_of_core_run(crypt)
    outs = []
    for threads in ("1", "2"):
        out = os.path.join(crypt, "threads" + threads)
        cli("reconstruct", project, "--out", out, "--threads", threads)
        outs.append(out)
    a, b = (open(os.path.join(o, "crypt_model.ply"), "rb").read() for o in outs)
    assert a == b
    steps = [[s["step"] for s in json.load(open(os.path.join(o, "report.json")))["steps"]] for o in outs]
    assert steps[0] == steps[1]
    r = cli("reconstruct", project, "--out", outs[1], "--threads", "2", "--workers", "2", check=False)
    assert r.returncode == 2 and "threads is for a run in this process" in r.stderr
