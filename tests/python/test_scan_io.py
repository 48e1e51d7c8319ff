"""The native readers/writers through Python: arrays, offsets, progress, cancel, errors."""
import json

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native
from reliquary.errors import Cancelled


def write_text(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


def test_read_gives_numpy_arrays_in_numpy_layout(tmp_path):
    p = write_text(tmp_path, "a.pts", "2\n1 2 3 10 1 2 3\n4 5 6 20 4 5 6\n")
    c = cloud_io.read(p)
    assert c.positions.dtype == np.float32 and c.positions.shape == (2, 3)
    assert c.positions.flags["C_CONTIGUOUS"]
    assert c.colors.dtype == np.uint8 and c.colors.tolist() == [[1, 2, 3], [4, 5, 6]]
    assert c.intensity.tolist() == [10, 20]
    assert c.report["format"] == "pts"


def test_survey_offset_round_trip(tmp_path):
    x = 512345.123456 + np.arange(50) * 0.25
    text = "".join("%.6f %.6f %.6f\n" % (a, 5401234.654321, 98.5) for a in x)
    c = cloud_io.read(write_text(tmp_path, "s.xyz", text))
    assert c.offset.tolist() == [512400.0, 5401200.0, 100.0]  # the rows' median (512351.2) to 100 m
    for ext in ("ply", "pts"):
        cloud_io.write(tmp_path / ("out." + ext), c)
        back = cloud_io.read(tmp_path / ("out." + ext))
        assert np.allclose(back.world_positions()[:, 0], x, atol=1e-5, rtol=0)


def test_explicit_offset_is_used(tmp_path):
    p = write_text(tmp_path, "a.xyz", "101 202 303\n")
    c = cloud_io.read(p, offset=(100, 200, 300))
    assert c.positions.tolist() == [[1, 2, 3]]


def test_progress_is_called_and_false_cancels(tmp_path):
    p = write_text(tmp_path, "big.pts", "".join("%d 1 2\n" % i for i in range(300000)))
    seen = []
    cloud_io.read(p, progress=lambda f: seen.append(f) or True)
    assert seen and seen[-1] == 1.0 and all(0 <= f <= 1 for f in seen)
    with pytest.raises(Cancelled):
        cloud_io.read(p, progress=lambda f: False)


def test_exception_in_progress_callback_reaches_the_caller(tmp_path):
    p = write_text(tmp_path, "a.pts", "1 2 3\n")

    def boom(f):
        raise KeyError("from callback")

    with pytest.raises(KeyError, match="from callback"):
        cloud_io.read(p, progress=boom)


def test_errors_arrive_as_value_error_with_native_message(tmp_path):
    p = write_text(tmp_path, "b.pts", "1 2 3\n1 2\n")
    with pytest.raises(ValueError, match=r"b.pts: line 2: expected 3 columns, got 2"):
        cloud_io.read(p)
    with pytest.raises(RuntimeError, match="cannot open"):
        cloud_io.read(tmp_path / "missing.pts")


def test_writer_checks_shapes_and_says_what_arrived(tmp_path):
    n = native.load()
    with pytest.raises(ValueError, match=r"positions: expected \(N, 3\) float32, got \(5, 4\) float64"):
        n.write_point_cloud(str(tmp_path / "x.ply"), np.zeros((5, 4)))
    with pytest.raises(ValueError, match=r"colors: expected \(5, 3\) uint8, got \(4, 3\) uint8"):
        n.write_point_cloud(str(tmp_path / "x.ply"), np.zeros((5, 3), np.float32), colors=np.zeros((4, 3), np.uint8))
    with pytest.raises(ValueError, match="positions: contains NaN or inf"):
        n.write_point_cloud(str(tmp_path / "x.ply"), np.full((2, 3), np.nan, np.float32))
    with pytest.raises(ValueError, match=r"cannot write '.obj'"):
        n.write_point_cloud(str(tmp_path / "x.obj"), np.zeros((2, 3), np.float32))


def test_mesh_round_trip_keeps_faces_and_labels(tmp_path):
    c = cloud_io.PointCloud(positions=np.eye(3, dtype=np.float32),
                            faces=np.array([[0, 1, 2]], np.int32),
                            labels={"part": np.array([1, 2, 3], np.int32)})
    cloud_io.write(tmp_path / "m.ply", c)
    back = cloud_io.read(tmp_path / "m.ply")
    assert back.faces.tolist() == [[0, 1, 2]]
    assert back.labels["part"].tolist() == [1, 2, 3]


def test_summary_has_the_documented_keys(tmp_path, source_dir):
    c = cloud_io.read(source_dir + "/assets/sample/room.pts")
    s = c.summary()
    for key in ("points", "bbox_min", "bbox_max", "offset", "attributes", "stations"):
        assert key in s
    assert s["points"] == 35600 and len(s["stations"]) == 2
    json.dumps(s)
