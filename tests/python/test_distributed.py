"""Scale-out (distributed.Runner, outofcore): the same project gives the same model in one process
in memory, out of core, on a local Dask cluster and on a "remote" one (dask scheduler + dask worker
processes on localhost ports); report.json names the workers and each task's worker, time, peak.

One small synthetic project (the sample room as binary PLY: 35 600 points, 6 components of 1.6 k to
12 k points, meshed, holes closed, one plane fill); one remote cluster shared by the module.
"""
import json
import os
import signal
import socket
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ADDON_DIR
from reliquary import cloud as cloud_io
from reliquary import outofcore, workflow
from reliquary import project as project_io
from reliquary.distributed import Runner, parse_memory

ROOM = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "sample", "room_project.json")
MESH = {"size": 0.03, "radii": [2, 4], "min_component": 20}

pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def room(tmp_path_factory):
    """(project path, the in-memory one-process reference: its out dir and report)."""
    d = tmp_path_factory.mktemp("room")
    data = json.load(open(ROOM))
    scan = cloud_io.read(os.path.join(os.path.dirname(ROOM), data["scans"][0]["path"]), offset=np.array(data["offset"]))
    cloud_io.write(str(d / "room.ply"), scan)
    data["scans"][0]["path"] = str(d / "room.ply")
    for c in data["components"]:
        c["mesh"], c["holes"] = MESH, {"close_max_edges": 30}
    data["components"][0]["holes"] = {"close_max_edges": 30, "fill": [{"face": "auto"}]}
    data["remainder_mesh"] = MESH
    data["finish"] = {"simplify_faces": 2000}
    path = d / "room.json"
    path.write_text(json.dumps(data))
    ref = d / "ref"
    report = workflow.reconstruct(project_io.load(str(path)), str(ref), workflow.Run())
    return path, ref, report


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def remote(tmp_path_factory):
    """A scheduler and two single-thread workers started by hand, as on other machines."""
    port = free_port()
    env = dict(os.environ, PYTHONPATH=ADDON_DIR)
    log = tmp_path_factory.mktemp("dask")
    procs = [subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
                               "--port", str(port), "--dashboard-address", ":0", "--no-show"],
                              env=env, stdout=open(log / "scheduler.log", "w"), stderr=subprocess.STDOUT)]
    address = "tcp://127.0.0.1:%d" % port
    for i in range(2):
        procs.append(subprocess.Popen([sys.executable, "-m", "distributed.cli.dask_worker", address, "--nthreads", "1",
                                       "--host", "127.0.0.1", "--no-dashboard", "--name", "w%d" % i],
                                      env=env, stdout=open(log / ("worker%d.log" % i), "w"), stderr=subprocess.STDOUT))
    from distributed import Client

    try:
        with Client(address, timeout=30) as c:
            c.wait_for_workers(2, timeout=60)
        yield address
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()


def model_arrays(out_dir):
    ply = [f for f in os.listdir(out_dir) if f.endswith("_model.ply")]
    assert len(ply) == 1
    c = cloud_io.read(os.path.join(out_dir, ply[0]))
    return c.positions, c.faces, c.colors


def same_model(a_dir, b_dir):
    for x, y in zip(model_arrays(a_dir), model_arrays(b_dir)):
        assert x.shape == y.shape and np.array_equal(x, y)
    glb = [f for f in os.listdir(a_dir) if f.endswith(".glb")][0]
    assert open(os.path.join(a_dir, glb), "rb").read() == open(os.path.join(b_dir, glb), "rb").read()


def test_stream_segment_gives_the_in_memory_components_bit_for_bit(room, tmp_path):
    path, _, _ = room
    p1, p2 = project_io.load(str(path)), project_io.load(str(path))
    parts, n, planes, interior = workflow.workflow_one(p1, workflow.Run())
    run = workflow.Run()
    spilled, n2, planes2, interior2 = outofcore.stream_workflow_one(p2, run, str(tmp_path), chunk_points=7000)
    assert n == n2 == 35600 and planes == planes2 and np.array_equal(interior, interior2)
    assert list(parts) == list(spilled) and [s["step"] for s in run.steps] == ["import", "pose", "planes", "segment"]
    for name, a in parts.items():
        b = spilled[name].load()
        assert len(b) == len(spilled[name]) == len(a) > 1000
        for attr in ("positions", "colors", "intensity", "station"):
            assert np.array_equal(getattr(a, attr), getattr(b, attr)), (name, attr)
        assert [s.get("name") for s in a.stations] == [s.get("name") for s in b.stations]
    # a chunk's header says its own row count: chunks of 7 000 rows cover the scan once, in order
    chunks = list(outofcore.read_chunks(str(tmp_path / "part001.ply"), np.asarray(p2["offset"]), 1000))
    assert [r0 for r0, _ in chunks] == list(range(0, len(spilled["ground"]), 1000))


def test_out_of_core_in_one_process_gives_the_same_model(room, tmp_path, cli):
    path, ref, _ = room
    r = cli("reconstruct", path, "--out", tmp_path, "--memory", "1GB")
    assert r.returncode == 0, r.stderr
    same_model(ref, tmp_path)
    report = json.load(open(tmp_path / "report.json"))
    assert report["runner"]["kind"] == "process" and report["runner"]["memory_bytes"] == 10 ** 9
    assert [t["task"] for t in report["tasks"]] == list(report["meshes"])
    assert not os.path.exists(tmp_path / "work")  # spill files removed with the run


def test_out_of_core_with_threads_gives_the_same_model(room, tmp_path, cli):
    """--memory with --threads 2: two component tasks at once in this process (each on half the
    budget: no tiles here either), read from their spill files in their threads; the model is the
    in-memory one byte for byte, and with tiles (--tile-points) the one-thread tiled run's."""
    path, ref, _ = room
    r = cli("reconstruct", path, "--out", tmp_path / "m", "--memory", "1GB", "--threads", "2")
    assert r.returncode == 0, r.stderr
    same_model(ref, tmp_path / "m")
    report = json.load(open(tmp_path / "m" / "report.json"))
    assert [t["task"] for t in report["tasks"]] == list(report["meshes"])
    assert all(s.get("threads") == 2 for s in report["steps"] if s["step"].startswith(("mesh ", "holes ")))
    for threads in ("1", "2"):
        r = cli("reconstruct", path, "--out", tmp_path / ("t" + threads), "--tile-points", "5000", "--threads", threads)
        assert r.returncode == 0, r.stderr
    same_model(tmp_path / "t1", tmp_path / "t2")


def test_local_cluster_gives_the_same_model_and_reports_workers(room, tmp_path):
    path, ref, ref_report = room
    with Runner(str(tmp_path), {"workers": 2}) as runner:
        report = workflow.reconstruct(project_io.load(str(path)), str(tmp_path), workflow.Run(), runner=runner)
    same_model(ref, tmp_path)
    assert report["model"] == ref_report["model"] and report["holes"] == ref_report["holes"]
    assert len(report["workers"]) == 2 and all(w.startswith("tcp://127.0.0.1:") for w in report["workers"])
    assert [t["task"] for t in report["tasks"]] == list(ref_report["meshes"])  # project order
    assert all(t["worker"] in report["workers"] and t["time_s"] > 0 and t["peak_mb"] > 0 for t in report["tasks"])
    steps = [s["step"] for s in report["steps"]]
    assert steps == [s["step"] for s in ref_report["steps"]]
    assert all("worker" in s for s in report["steps"] if s["step"].startswith(("mesh ", "holes ")))


def test_remote_cluster_gives_the_same_model(room, remote, tmp_path, cli):
    path, ref, _ = room
    r = cli("reconstruct", path, "--out", tmp_path, "--scheduler", remote, "--shared", tmp_path / "shared")
    assert r.returncode == 0, r.stderr
    same_model(ref, tmp_path)
    report = json.load(open(tmp_path / "report.json"))
    assert report["runner"]["kind"] == "scheduler" and report["runner"]["scheduler"] == remote
    assert len(report["workers"]) == 2
    used = {t["worker"] for t in report["tasks"]}
    assert used <= set(report["workers"]) and len(report["tasks"]) == 6
    assert not os.path.exists(tmp_path / "shared")


def test_a_worker_that_cannot_see_the_work_folder_is_a_one_line_error(room, remote, tmp_path):
    from reliquary.distributed import run_component

    with pytest.raises(FileNotFoundError, match="must be shared"):
        run_component(str(tmp_path / "nowhere.ply"), 10, "x", {}, {}, [0, 0, 0], None, str(tmp_path / "x"))


@pytest.mark.parametrize("when", ["Dask local cluster", "reconstruct: task "])
def test_ctrl_c_cancels_the_tasks_and_writes_nothing(room, tmp_path, when):
    """Ctrl-C as the cluster comes up, and once the first task has ended (the others are running)."""
    path, _, _ = room
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "reliquary", "reconstruct", str(path), "--out", str(out),
                          "--workers", "2"], env=dict(os.environ, PYTHONPATH=ADDON_DIR, PYTHONUNBUFFERED="1"),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True)
    for line in p.stdout:
        if when in line:  # as a terminal's Ctrl-C: to the whole process group, the workers too
            os.killpg(p.pid, signal.SIGINT)
            break
    t0 = time.monotonic()
    _, err = p.communicate(timeout=60)
    assert p.returncode == 130, err
    assert "cancelled" in err and time.monotonic() - t0 < 30
    assert "Traceback" not in err  # the workers ignore the group's SIGINT; this process closes them
    assert sorted(os.listdir(out)) == []  # no model, no report, no work folder


def test_bad_scale_options_are_one_line_errors(room, cli, tmp_path):
    path, _, _ = room
    from reliquary.settings import ScaleSettings, SettingsError

    for args, says in ((["--workers", "2", "--scheduler", "tcp://127.0.0.1:1"], "exclude each other"),
                       (["--memory", "lots"], "expected a size like 4GB")):
        r = cli("reconstruct", path, "--out", tmp_path / "o", *args)
        assert r.returncode == 2 and says in r.stderr and r.stderr.count("\n") == 1, (args, r.stderr)
    assert not os.path.exists(tmp_path / "o" / "report.json")
    with pytest.raises(SettingsError, match="tcp://HOST:PORT"):
        ScaleSettings.parse({"scheduler": "127.0.0.1:8786"})
    with pytest.raises(ValueError, match="at least 64MB"):
        parse_memory("1kB")
    assert parse_memory("4GB") == 4 * 10 ** 9 and parse_memory("512 MiB") == 512 * 2 ** 20


def test_tiles_cover_every_point_once_by_their_cores(room, tmp_path):
    from reliquary import tiles

    path, _, _ = room
    project = project_io.load(str(path))
    parts, _, _, _ = outofcore.stream_workflow_one(project, workflow.Run(), str(tmp_path / "parts"), chunk_points=5000)
    ground = parts["ground"]
    plan = tiles.plan_tiles(ground, 5000, MESH, chunk_points=3000)
    assert plan["axis"] in (0, 1) and len(plan["cuts"]) == 2 and plan["margin"] > 0
    files = tiles.split_tiles(ground, plan, str(tmp_path / "tiles"), chunk_points=3000)
    whole = ground.load()
    x = whole.positions[:, plan["axis"]]
    cores = 0
    for i, t in enumerate(files):
        c = t.load()
        lo, hi = tiles.core_bounds(plan, i)
        xi = c.positions[:, plan["axis"]]
        cores += int(((xi >= lo) & (xi < hi)).sum())
        keep = (x >= lo - plan["margin"]) & (x < hi + plan["margin"])
        assert np.array_equal(c.positions, whole.positions[keep]) and np.array_equal(c.station, whole.station[keep])
    assert cores == len(whole)


def test_tiled_components_stitch_without_seams_and_match_on_a_cluster(room, remote, tmp_path, cli):
    """--tile-points 5000 cuts four of the six components into 2-3 tiles each: meshed on their own,
    stitched with no non-manifold edge and no duplicate face, with about the untiled boundary; the
    remote cluster gives the same model as one process."""
    path, _, ref_report = room
    r = cli("reconstruct", path, "--out", tmp_path / "one", "--tile-points", "5000")
    assert r.returncode == 0, r.stderr
    report = json.load(open(tmp_path / "one" / "report.json"))
    tiled = {k: v for k, v in report["meshes"].items() if v.get("tiles")}
    assert set(tiled) == {"ground", "wall-east", "wall-south", "wall-north"} and tiled["ground"]["tiles"] == 3
    for name, m in tiled.items():
        assert m["nonmanifold_edges"] == 0
        assert m["boundary_edges"] <= 1.1 * ref_report["meshes"][name]["boundary_edges"] + 10, name
    _, faces, _ = model_arrays(tmp_path / "one")
    f = np.sort(faces, axis=1)
    assert len(np.unique(f, axis=0)) == len(f) and report["model"]["nonmanifold_edges"] == 0
    assert abs(report["model"]["triangles"] - ref_report["model"]["triangles"]) < 0.02 * ref_report["model"]["triangles"]
    assert sum(1 for t in report["tasks"] if "tile" in t["task"]) == 2 * 9  # two waves over 3 + 2 + 2 + 2 tiles
    r = cli("reconstruct", path, "--out", tmp_path / "remote", "--tile-points", "5000", "--scheduler", remote)
    assert r.returncode == 0, r.stderr
    same_model(tmp_path / "one", tmp_path / "remote")


def test_out_of_core_pose_levels_like_the_in_memory_run(room, tmp_path):
    """pose "upright" out of core is the in-memory run's pose (pose.py: levelled from the horizontal
    surfaces), of a subsample: the room tilted by 8 degrees comes out level either way."""
    from reliquary.pipeline import rotation_about
    from reliquary.pose import angle_deg

    path, _, _ = room
    data = json.loads(path.read_text())
    scan = cloud_io.read(data["scans"][0]["path"])
    tilt = rotation_about([1, 0.3, 0], np.radians(8))
    scan.positions = (scan.positions.astype(np.float64) @ tilt.T).astype(np.float32)
    tilted = tmp_path / "tilted.ply"
    cloud_io.write(str(tilted), scan)
    data["scans"][0]["path"] = str(tilted)
    data["pose"] = "upright"
    proj = tmp_path / "tilted.json"
    proj.write_text(json.dumps(data))
    ups = []
    for stream in (False, True):
        p, run = project_io.load(str(proj)), workflow.Run()
        if stream:
            outofcore.stream_workflow_one(p, run, str(tmp_path / "spill"), chunk_points=7000)
        else:
            workflow.pose(p, [cloud_io.read(str(tilted))], run)
        m = np.asarray(p["scans"][0]["matrix"], dtype=np.float64)
        ups.append(m[:3, :3] @ tilt[:, 2])  # the room's true vertical after the pose
        assert [s for s in run.steps if s["step"] == "pose"][0]["source"] == "horizontal surfaces"
    for up in ups:
        assert angle_deg(up, [0, 0, 1]) < 0.5, ups
    assert angle_deg(ups[0], ups[1]) < 0.2, ups
