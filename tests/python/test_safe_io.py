"""Issue 13, "nothing lost, nothing silent": one test per case the issue lists (Python/CLI side).

The native cases (offset chooser, header ranges, FIFO, truncation, writers) have gtests in
tests/native/test_hostile_input.cpp; here they are checked once more through the CLI a user runs.
"""
import hashlib
import json
import os
import resource
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from conftest import ADDON_DIR, SOURCE_DIR, wait_until_running
from reliquary import cloud, safe_write
from reliquary.cloud import PointCloud

CHAPEL = os.path.join(SOURCE_DIR, "assets", "chapel", "scan.ply")


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def popen(*args, **kwargs):
    env = dict(os.environ, PYTHONPATH=ADDON_DIR)
    argv = [sys.executable, "-m", "reliquary"] + [a if isinstance(a, bytes) else str(a) for a in args]
    return subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env, **kwargs)


def run(*args, **kwargs):
    p = popen(*args, **kwargs)
    out, err = p.communicate(timeout=120)
    return p.returncode, out.decode("utf-8", "replace"), err.decode("utf-8", "replace")


def one_line_error(rc, err, *must_contain):
    assert rc == 2, err
    assert "Traceback" not in err, err
    assert err.strip().count("\n") == 0, err
    for text in must_contain:
        assert text in err, err


def grid_cloud(side=30, step=0.01, normals=True):
    i, j = np.meshgrid(np.arange(side), np.arange(side), indexing="ij")
    P = np.stack([i.ravel() * step, j.ravel() * step, np.zeros(side * side)], axis=1).astype(np.float32)
    N = np.tile(np.array([[0, 0, 1]], np.float32), (len(P), 1)) if normals else None
    return PointCloud(positions=P, normals=N)


# ---- safe_write -------------------------------------------------------------------------------

def test_safe_write_renames_on_success_and_cleans_up_on_failure(tmp_path):
    final = tmp_path / "report.json"
    final.write_text("old")
    with safe_write.path(final) as tmp:
        assert os.path.dirname(tmp) == str(tmp_path) and tmp.endswith(".json")
        with open(tmp, "w") as f:
            f.write("new")
        assert final.read_text() == "old"  # nothing under the final name until the end
    assert final.read_text() == "new"
    for exc in (ValueError("boom"), KeyboardInterrupt()):
        with pytest.raises(type(exc)):
            with safe_write.open_text(final) as f:
                f.write("half")
                raise exc
        assert final.read_text() == "new"
    assert sorted(os.listdir(tmp_path)) == ["report.json"]


def test_json_never_contains_nan():
    text = safe_write.dumps({"a": float("nan"), "b": [1.0, float("inf")], "c": np.float32("nan"),
                             "d": np.array([1.5, -np.inf])})
    assert json.loads(text, parse_constant=lambda c: pytest.fail("JSON has " + c)) == {
        "a": None, "b": [1.0, None], "c": None, "d": [1.5, None]}


# ---- data loss --------------------------------------------------------------------------------

def test_convert_onto_itself_interrupted_leaves_a_whole_file(tmp_path):
    pts = tmp_path / "x.pts"
    cloud.write(pts, cloud.read(CHAPEL))
    before, n = digest(pts), len(cloud.read(pts))
    p = popen("convert", pts, pts)
    wait_until_running(p)
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode in (0, 130), err
    assert b"Traceback" not in err
    assert len(cloud.read(pts)) == n  # the old file or the complete new one, never half
    if p.returncode == 130:
        assert digest(pts) == before
    assert os.listdir(tmp_path) == ["x.pts"]


def test_failing_write_onto_the_input_keeps_the_input(tmp_path):
    src = tmp_path / "in.ply"
    cloud.write(src, cloud.read(CHAPEL))
    before = digest(src)
    limit = os.path.getsize(src) // 2  # `ulimit -f`: the write fails half-way

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    rc, out, err = run("normals", src, src, preexec_fn=small_files)
    one_line_error(rc, err, "in.ply")
    assert digest(src) == before
    assert os.listdir(tmp_path) == ["in.ply"]  # no temporary file left


def test_normals_onto_its_own_input_is_safe(tmp_path):
    src = tmp_path / "in.ply"
    cloud.write(src, grid_cloud(normals=False))
    rc, out, err = run("normals", src, src, "--orientation", "none")
    assert rc == 0, err
    c = cloud.read(src)
    assert len(c) == 900 and c.normals is not None


def test_segment_never_replaces_its_input(tmp_path):
    c = grid_cloud()
    planes = {"planes": {"cut": {"point": [0.15, 0, 0], "normal": [1, 0, 0]}},
              "components": {"scan": [{"plane": "cut"}]}}
    for name in ("scan.ply", "remainder.ply"):
        src = tmp_path / name
        cloud.write(src, c)
        (tmp_path / "planes.json").write_text(json.dumps(planes))
        before = digest(src)
        rc, out, err = run("segment", src, tmp_path / "planes.json", tmp_path)
        one_line_error(rc, err, "would replace the input")
        assert digest(src) == before
        os.unlink(src)


def test_interrupted_simulate_says_it_is_incomplete(tmp_path):
    out_dir = tmp_path / "sim"
    p = popen("simulate", out_dir, "--points", "3000000", "--no-station-files")
    marker = out_dir / "INCOMPLETE"
    deadline = time.monotonic() + 30
    while not marker.exists() and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.02)
    time.sleep(0.3)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert b"Traceback" not in err
    if p.returncode == 130:
        assert marker.exists()
        assert not (out_dir / "scene.json").exists()
    else:  # finished before the signal: complete, unmarked
        assert p.returncode == 0 and not marker.exists()
    assert not [f for f in os.listdir(out_dir) if f.startswith(".")]  # no temporary files


def test_finished_simulate_has_no_marker(tmp_path):
    rc, out, err = run("simulate", tmp_path / "s", "--points", "3000", "--no-station-files", "--no-pts")
    assert rc == 0, err
    files = set(os.listdir(tmp_path / "s"))
    assert {"scan.ply", "scene.json", "truth.ply"} <= files
    assert "INCOMPLETE" not in files and not [f for f in files if f.startswith(".")]


# ---- silent corruption ------------------------------------------------------------------------

def test_nan_first_row_info_json_is_valid_and_finite(tmp_path):
    f = tmp_path / "nan.xyz"
    f.write_text("nan nan nan\n512345.125 5401234.5 101.25\n512346.125 5401235.5 102.25\n")
    rc, out, err = run("info", f, "--json")
    assert rc == 0, err
    s = json.loads(out, parse_constant=lambda c: pytest.fail("JSON has " + c))
    assert s["offset"] == [512300.0, 5401200.0, 100.0]
    assert s["bbox_min"] == [512345.125, 5401234.5, 101.25]
    assert s["dropped_nonfinite"] == 1


def test_far_outlier_first_row_does_not_shift_the_rest(tmp_path):
    f = tmp_path / "far.pts"
    f.write_text("1e20 0 0\n1.5 2.5 3.5\n2.5 3.5 4.5\n")
    c = cloud.read(f)
    assert list(c.offset) == [0, 0, 0]
    assert c.world_positions()[1].tolist() == [1.5, 2.5, 3.5]


def ptx_text(intensities, translation="0 0 0"):
    rows = "".join("%.3f 0.5 0.25 %s\n" % (1.002 + i, v) for i, v in enumerate(intensities))
    return ("1\n%d\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n%s 1\n" %
            (len(intensities), translation)) + rows


def test_ptx_to_pts_keeps_intensity_and_georeferenced_millimetres(tmp_path):
    src = tmp_path / "s.ptx"
    src.write_text(ptx_text(["0.4172", "0.9", "0.05"], translation="6000000 5000000 100"))
    out = tmp_path / "s.pts"
    rc, _, err = run("convert", src, out)
    assert rc == 0, err
    lines = out.read_text().splitlines()
    assert lines[0] == "3"
    assert lines[1].split() == ["6000001.002000", "5000000.500000", "100.250000", "0.4172"]  # not 0 or 1
    assert [l.split()[3] for l in lines[1:]] == ["0.4172", "0.9", "0.05"]


def test_multi_scan_pts_to_pts_keeps_its_scans(tmp_path):
    src = tmp_path / "m.pts"
    src.write_text("2\n0 0 0 954\n1 0 0 794\n3\n0 1 0 -12\n0 2 0 5\n0 3 0 7\n")
    out = tmp_path / "out.pts"
    assert run("convert", src, out)[0] == 0
    text = out.read_text().split()
    assert text[0] == "2" and "954" in text and "794" in text
    s = json.loads(run("info", out, "--json")[1])
    assert s["scans"] == 2 and s["points"] == 5


@pytest.mark.parametrize("args, option", [
    (("simulate", "{tmp}/o", "--angular-step", "nan"), "--angular-step"),
    (("simulate", "{tmp}/o", "--decimals", "-1"), "--decimals"),
    (("evaluate", "{mesh}", "--reference", "{mesh}", "--tau", "0.01", "--visibility-radius", "-1"),
     "--visibility-radius"),
    (("fill", "{mesh}", "{mesh}", "-o", "{tmp}/f.ply", "--hull-margin", "nan"), "--hull-margin"),
    (("sample", "{mesh}", "{tmp}/s.ply", "--poisson-radius", "0.1", "--seed", "-1"), "--seed"),
    (("evaluate", "{mesh}", "--reference", "{mesh}", "--tau", "0.01", "--seed", "-1"), "--seed"),
    (("simulate", "{tmp}/o", "--seed", "-1"), "--seed"),
    (("mesh", "{mesh}", "{tmp}/m.ply", "--min-component", "2147483648"), "--min-component"),
    (("icp", "{mesh}", "{mesh}", "--iterations", "2147483648"), "--iterations"),
    (("close-holes", "{mesh}", "-o", "{tmp}/c.ply", "--max-edges", "2147483648"), "--max-edges"),
    (("evaluate", "{mesh}", "--reference", "{mesh}", "--tau", "0.01", "--samples", "99999999999"),
     "--samples"),
])
def test_bad_option_values_are_one_line_errors(tmp_path, args, option):
    mesh = tmp_path / "mesh.ply"
    mesh.write_bytes(b"")
    args = [a.format(tmp=tmp_path, mesh=mesh) for a in args]
    rc, out, err = run(*args)
    one_line_error(rc, err, "argument " + option)
    assert not os.path.exists(tmp_path / "o")


def test_mesh_with_a_far_outlier_keeps_a_sane_spacing(tmp_path):
    c = grid_cloud()
    c.positions[0] = [1000.0, 0, 0]
    src = tmp_path / "g.ply"
    cloud.write(src, c)
    rc, out, err = run("mesh", src, tmp_path / "m.ply")
    assert rc == 0, err
    r = float(out.split("r = ")[1].split(",")[0])
    assert abs(r - 0.01) < 1e-4, out  # was hundreds of metres
    assert len(cloud.read(tmp_path / "m.ply").faces) > 1500


# ---- resource blow-ups and hangs -------------------------------------------------------------

def test_station_blow_up_is_refused_quickly(tmp_path):
    f = tmp_path / "st.ply"
    f.write_text("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                 "property float z\nproperty int station\nend_header\n0 0 0 0\n1 0 0 5000000\n")
    for value in ("5000000", "2000000000"):
        f.write_text(f.read_text().replace("5000000", value))
        t0 = time.monotonic()
        rc, out, err = run("info", f)
        one_line_error(rc, err, "st.ply: vertex station ids must be from 0 to 99999, got " + value)
        assert time.monotonic() - t0 < 10


def test_fifo_input_is_refused_not_waited_on(tmp_path):
    fifo = tmp_path / "pipe.pts"
    os.mkfifo(fifo)
    rc, out, err = run("info", fifo)
    one_line_error(rc, err, "pipe.pts", "a FIFO, expected a regular file")


def test_huge_k_cancels_within_a_second(tmp_path):
    rng = np.random.default_rng(13)
    src = tmp_path / "r.ply"
    cloud.write(src, PointCloud(positions=rng.random((10000, 3), dtype=np.float32)))
    p = popen("normals", src, tmp_path / "n.ply", "--k", "5000", "--orientation", "none")
    wait_until_running(p)
    time.sleep(1.5)  # well into the neighbour search (about a minute before the fix)
    t0 = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=30)
    assert p.returncode == 130, err
    assert time.monotonic() - t0 < 1.5
    assert b"Traceback" not in err
    assert not os.path.exists(tmp_path / "n.ply")


# ---- tracebacks instead of one line ----------------------------------------------------------

def test_non_utf8_file_names(tmp_path):
    folder = os.fsencode(str(tmp_path))
    missing = folder + b"/caf\xe9.pts"
    rc, out, err = run("info", missing)
    one_line_error(rc, err, "caf\\xe9.pts")
    src = tmp_path / "ok.pts"
    src.write_text("1 2 3\n4 5 6\n")
    target = folder + b"/out-\xff.ply"
    rc, out, err = run("convert", src, target)
    assert rc == 0, err
    assert os.path.exists(target) and len(cloud.read(target)) == 2


def test_huge_number_in_planes_json(tmp_path):
    src = tmp_path / "g.ply"
    cloud.write(src, grid_cloud())
    planes = tmp_path / "planes.json"
    planes.write_text('{"planes": {"cut": {"point": [1%s, 0, 0], "normal": [1, 0, 0]}}, '
                      '"components": {"a": [{"plane": "cut"}]}}' % ("0" * 400))
    rc, out, err = run("segment", src, planes, tmp_path / "parts")
    one_line_error(rc, err, "planes.json", "out of range")
    planes.write_text('{"planes": {"cut": {"point": [1%s, 0, 0], "normal": [1, 0, 0]}}}' % ("0" * 5000))
    rc, out, err = run("segment", src, planes, tmp_path / "parts")
    one_line_error(rc, err, "planes.json")


def test_non_utf8_and_nul_bytes_name_file_and_line(tmp_path):
    f = tmp_path / "latin.pts"
    f.write_bytes(b"1 2 3\n\xe9 5 6\n")
    rc, out, err = run("info", f)
    one_line_error(rc, err, "latin.pts: line 2: column 1: '\\xe9' is not a number")
    g = tmp_path / "nul.ply"
    g.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                  b"property float z\nend_header\n1 2\x00 3\n")
    rc, out, err = run("info", g)
    one_line_error(rc, err, "nul.ply: line 8: column 2: '2\\x00' is not a number")


@pytest.mark.parametrize("command", ["holes", "close-holes"])
def test_ctrl_c_during_holes_is_exit_130(tmp_path, command):
    src = tmp_path / "m.ply"
    cloud.write(src, cloud.read(CHAPEL))  # a cloud without faces: the command fails fast or is cut
    args = [command, src] + (["-o", tmp_path / "o.ply"] if command == "close-holes" else [])
    p = popen(*args)
    wait_until_running(p)
    time.sleep(0.05)  # while it starts or reads
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode in (2, 130), err
    assert b"Traceback" not in err and err.strip().count(b"\n") == 0, err


# ---- misleading messages ---------------------------------------------------------------------

def test_all_no_return_ptx_says_so(tmp_path):
    f = tmp_path / "dark.ptx"
    f.write_text("1\n2\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n0 0 0 0.5\n0 0 0 0.5\n")
    rc, out, err = run("info", f)
    one_line_error(rc, err, "dark.ptx: no points (2 no-return cells (0 0 0))")


def test_blank_line_in_ascii_ply_and_bom(tmp_path):
    f = tmp_path / "b.ply"
    f.write_bytes(b"\xef\xbb\xbfply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
                  b"property float z\nend_header\n1 2 3\n\n4 5 6\n")
    assert len(cloud.read(f)) == 2
    g = tmp_path / "b.csv"
    g.write_bytes(b"\xef\xbb\xbfx,y,z\n1,2,3\n")
    assert len(cloud.read(g)) == 1


def test_distant_clusters_are_not_called_collinear(tmp_path):
    a = grid_cloud(20)
    b = grid_cloud(20)
    b.positions[:, 0] += 1e6
    c = PointCloud(positions=np.concatenate([a.positions, b.positions]),
                   normals=np.concatenate([a.normals, b.normals]))
    src = tmp_path / "two.ply"
    cloud.write(src, c)
    rc, out, err = run("mesh", src, tmp_path / "m.ply")
    one_line_error(rc, err, "collinear at this scale", "far outliers or distant clusters")


def test_native_simulator_refuses_nan_step_and_negative_decimals(tmp_path):
    from reliquary import native
    m = native.load()
    with pytest.raises(ValueError, match="angular_step_deg must be finite"):
        m.simulate_chapel(str(tmp_path / "a"), points=1000, angular_step_deg=float("nan"),
                          station_files=False, scan_pts=False)
    with pytest.raises(ValueError, match="decimals must be from 0 to 9, got -1"):
        m.simulate_chapel(str(tmp_path / "b"), points=1000, decimals=-1, station_files=False)
