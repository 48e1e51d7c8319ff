"""E57 through Python and the CLI: the 31 public test files in ../shared/data/e57 (each reads
with its expected count or fails with one line and exit 2), the six bunny files agree within
their quantisation, writer round trips, scan subsets, `info`, `convert`, `simulate --e57`."""
import json
import os

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import e57

from conftest import SOURCE_DIR

DATA = os.path.normpath(os.path.join(SOURCE_DIR, "..", "shared", "data", "e57"))
needs_data = pytest.mark.skipif(not os.path.isdir(DATA), reason="test data folder %s is absent" % DATA)

# name -> (declared records, points read) or the error text expected. Declared records are the
# README's (the files' own XML recordCount); points read = records minus invalid states.
EXPECTED = {
    "bunnyDouble.e57": (30571, 30571),
    "bunnyFloat.e57": (30571, 30571),
    "bunnyInt19.e57": (30571, 30571),
    "bunnyInt21.e57": (30571, 30571),
    "bunnyInt24.e57": (30571, 30571),
    "bunnyInt32.e57": (30571, 30571),
    "ColouredCubeFloat.e57": (7680, 7680),
    "ColouredCubeDouble.e57": (7680, 7680),
    "ColourRepresentation.e57": (153, 153),
    "las2e57_no_images_tag.e57": (153, 153),
    "tinyCartesianFloatRgb.e57": (2090, 2090),
    "tiny_spherical.e57": (360, 180),  # 180 records have sphericalInvalidState 1 (direction only)
    "cartesian_invalid_state_single.e57": (3, None),
    "integer_intensity.e57": (2, 2),
    "scaled_integer_intensity.e57": (2, 2),
    "float_intensity_without_min_max.e57": (None, None),
    "tiny_pc_and_images.e57": (2, 2),
    "tiny_pc_with_extension.e57": (1, 1),
    "no_ext_namespace.e57": (1, 1),
    "read_error.e57": (2651, None),
    "original_guids.e57": (None, None),
    "testWithNormals.e57": (2, 2),
    "translationWithoutRotation.e57": (4, 4),
    "empty_pc.e57": (0, 0),
    "ZeroPoints.e57": (0, 0),
    "ZeroPointsInvalid.e57": (0, 0),
    "empty.e57": "no point clouds",
    "PinholeImageWithDistortionParameters.e57": "no point clouds",
    "InvalidCVHeader.e57": "compressed-vector section",
    "bad-crc.e57": "CRC-32C mismatch",
    "corrupt_crc.e57": "CRC-32C mismatch",
}


def test_expected_table_covers_the_folder():
    if not os.path.isdir(DATA):
        pytest.skip("test data folder %s is absent" % DATA)
    assert sorted(f for f in os.listdir(DATA) if f.endswith(".e57")) == sorted(EXPECTED)


@needs_data
@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_shared_file(name, cli, tmp_path):
    path = os.path.join(DATA, name)
    want = EXPECTED[name]
    if isinstance(want, str):
        with pytest.raises(ValueError) as exc:
            cloud_io.read(path)
        assert want in str(exc.value) and name in str(exc.value)
        r = cli("convert", path, tmp_path / "out.ply")
        assert r.returncode == 2, r.stderr
        assert r.stderr.strip().count("\n") == 0 and want in r.stderr, r.stderr
        return
    records, points = want
    d = e57.describe(path)
    declared = sum(s["records"] for s in d["scans"])
    if records is not None:
        assert declared == records
    c = cloud_io.read(path)
    assert c.report["format"] == "e57"
    assert len(c) + c.report["no_return"] + c.report["dropped_nonfinite"] == declared
    if points is not None:
        assert len(c) == points
    assert len(c.stations) == len(d["scans"])
    assert np.all(np.isfinite(c.positions))
    r = cli("info", path)
    assert r.returncode == 0, r.stderr
    assert "%d records" % declared in r.stdout


@needs_data
def test_six_bunnies_agree_within_quantisation():
    clouds = {n: cloud_io.read(os.path.join(DATA, n)) for n in
              ("bunnyDouble.e57", "bunnyFloat.e57", "bunnyInt19.e57", "bunnyInt21.e57",
               "bunnyInt24.e57", "bunnyInt32.e57")}
    ref = clouds["bunnyDouble.e57"].world_positions()
    for n, c in clouds.items():
        d = e57.describe(os.path.join(DATA, n))
        f = {x["name"]: x for x in d["scans"][0]["fields"]}["cartesianX"]
        # half a quantum for ScaledIntegers, float32 rounding for Float single
        tol = f["scale"] / 2 if f["type"] == "ScaledInteger" else 1e-6 * np.abs(ref).max()
        diff = np.abs(c.world_positions() - ref).max()
        assert len(c) == 30571
        assert diff <= tol + 1e-7, (n, diff, tol)
    # the files really store different encodings (the test is not comparing a file with itself)
    kinds = set()
    for n in clouds:
        f = e57.describe(os.path.join(DATA, n))["scans"][0]["fields"][0]
        kinds.add((f["type"], f["bits"]))
    assert kinds == {("Float", 64), ("Float", 32), ("ScaledInteger", 19), ("ScaledInteger", 21),
                     ("ScaledInteger", 24), ("ScaledInteger", 32)}, kinds


@needs_data
def test_attributes_of_the_shared_files():
    c = cloud_io.read(os.path.join(DATA, "testWithNormals.e57"))
    assert c.normals is not None and np.allclose(np.linalg.norm(c.normals, axis=1), 1, atol=1e-3)
    c = cloud_io.read(os.path.join(DATA, "read_error.e57"))
    assert {"row", "column"} <= set(c.labels) and c.colors is not None
    assert len(c.labels["row"]) == len(c) == 2651  # (its records are all zeros: a stress file)
    c = cloud_io.read(os.path.join(DATA, "tiny_spherical.e57"))
    assert c.report["no_return"] == 180  # direction-only records dropped and counted
    assert np.allclose(np.linalg.norm(c.positions, axis=1), 1.0, atol=1e-6)  # range 1 everywhere
    c = cloud_io.read(os.path.join(DATA, "translationWithoutRotation.e57"))
    assert c.stations[0]["position"] is not None
    c = cloud_io.read(os.path.join(DATA, "integer_intensity.e57"))
    assert c.intensity is not None and 0 <= c.intensity.min() and c.intensity.max() <= 1
    d = e57.describe(os.path.join(DATA, "ColourRepresentation.e57"))
    assert "las:pointSourceId" in d["scans"][0]["fields_listed"]
    d = e57.describe(os.path.join(DATA, "tiny_pc_and_images.e57"))
    assert sorted(i["kind"] for i in d["images"]) == ["cylindrical", "pinhole", "spherical", "visualReference"]
    assert all(i["width"] == 100 and i["bytes"] > 0 for i in d["images"])


def _sample_with_names():
    room = cloud_io.read(os.path.join(SOURCE_DIR, "assets", "sample", "room.pts"))
    room.stations = [dict(s, name=n) for s, n in zip(room.stations, ("nave", "chancel"))]
    return room


def test_round_trip_and_subsets(tmp_path, cli):
    room = _sample_with_names()
    path = tmp_path / "room.e57"
    cloud_io.write(path, room)
    back = cloud_io.read(path)
    assert len(back) == len(room)
    assert [s["name"] for s in back.stations] == ["nave", "chancel"]
    # the writer groups points by scan; compare scan by scan
    for s in (0, 1):
        a = room.world_positions()[room.station == s]
        b = back.world_positions()[back.station == s]
        assert np.abs(a - b).max() <= 0.5e-4 + 1e-5
        assert np.array_equal(room.colors[room.station == s], back.colors[back.station == s])
    nave = cloud_io.read(path, scans=["nave"])
    assert len(nave) == int((room.station == 0).sum()) and nave.stations[0]["name"] == "nave"
    chancel = cloud_io.read(path, scans=[1])
    assert chancel.stations[0]["name"] == "chancel"
    with pytest.raises(ValueError, match="no scan named or numbered 'crypt'"):
        cloud_io.read(path, scans=["crypt"])
    with pytest.raises(ValueError, match="for .e57 files only"):
        cloud_io.read(os.path.join(SOURCE_DIR, "assets", "sample", "room.pts"), scans=[0])
    # CLI: info (header + XML), info --scan, convert --scan, --e57-resolution
    r = cli("info", path)
    assert r.returncode == 0 and "scan 0 'nave'" in r.stdout and "scan 1 'chancel'" in r.stdout, r.stdout
    r = cli("info", path, "--json", "--scan", "chancel")
    d = json.loads(r.stdout)
    assert [s["name"] for s in d["scans"]] == ["chancel"]
    out = tmp_path / "chancel.ply"
    r = cli("convert", path, out, "--scan", "chancel")
    assert r.returncode == 0, r.stderr
    assert cloud_io.read(out).stations[0]["name"] == "chancel"
    coarse = tmp_path / "coarse.e57"
    r = cli("convert", path, coarse, "--e57-resolution", "0.01")
    assert r.returncode == 0, r.stderr
    f = e57.describe(coarse)["scans"][0]["fields"][0]
    assert f["type"] == "ScaledInteger" and f["scale"] == 0.01
    r = cli("info", path, "--scan", "crypt")
    assert r.returncode == 2 and "crypt" in r.stderr


def test_simulate_writes_a_posed_multi_scan_e57(tmp_path, cli):
    out = tmp_path / "sim"
    r = cli("simulate", out, "--points", "20000", "--stations", "3", "--no-station-files",
            "--no-pts", "--e57")
    assert r.returncode == 0, r.stderr
    d = e57.describe(out / "scan.e57")
    scene = json.loads((out / "scene.json").read_text())
    assert [s["name"] for s in d["scans"]] == ["station_00", "station_01", "station_02"]
    for s, st in zip(d["scans"], scene["stations"]):
        assert s["has_pose"] and np.allclose(s["pose"], st["pose"], atol=1e-9)
        assert s["records"] == st["points"]
    c = cloud_io.read(out / "scan.e57")
    ply = cloud_io.read(out / "scan.ply")
    assert len(c) == len(ply)
    assert np.allclose(c.stations[1]["position"], scene["stations"][1]["position"])
