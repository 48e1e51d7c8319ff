"""Defaults that follow the data (defaults.py) and the safe pose step (pose.py), on known answers.

The whole stripped sample project (every mesh and hole setting removed, F >= 0.95) is the Blender
test tests/blender/test_default_settings_chapel.py (CLI and headless Blender, ~1.5 min)."""
import os

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import defaults, pose, workflow
from reliquary.cloud import PointCloud
from reliquary.settings import DERIVED_SIZE_FACTOR, PCA_TILT_WARN_DEG, HolesSettings, MeshSettings

CHAPEL = os.path.join(os.path.dirname(__file__), "..", "..", "assets", "chapel", "scan.ply")


def grid(step, n=60, seed=1, outliers=0):
    """A flat n x n grid of points `step` apart (1 % jitter), plus far outliers."""
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(np.arange(n), np.arange(n), indexing="ij"), -1).reshape(-1, 2) * step
    p = np.c_[g, np.zeros(len(g))] + rng.normal(0, 0.01 * step, (len(g), 3))
    if outliers:
        p = np.r_[p, rng.uniform(-50, 50, (outliers, 3))]
    return PointCloud(positions=p.astype(np.float32))


def test_size_is_derived_from_the_measured_spacing_and_ignores_outliers_and_duplicates():
    for step in (0.01, 0.021, 0.05):
        c = grid(step, outliers=30)
        c.positions = np.r_[c.positions, c.positions[:500]]  # exact duplicates (rounded coordinates)
        s, derived = defaults.resolve_mesh(c, MeshSettings())
        assert derived["spacing"] == pytest.approx(step, rel=0.03), derived
        assert s.size == pytest.approx(DERIVED_SIZE_FACTOR * step, rel=0.03) and derived["size"] == s.size


def test_settings_written_in_the_project_win():
    c = grid(0.02)
    s, derived = defaults.resolve_mesh(c, {"size": 0.012, "radii": [2, 4]})
    assert (s.size, s.radii, derived) == (0.012, [2.0, 4.0], {})
    assert defaults.resolve_mesh(c, {"sampling": "none"})[1] == {}          # no size needed
    assert defaults.resolve_mesh(c, {"by": "count", "count": 500})[1] == {}
    assert MeshSettings().size == 0.0 and MeshSettings().radii == [1.0, 2.0, 3.0]
    with pytest.raises(ValueError, match=r"mesh.size: expected 0 \(derived from the spacing\) or 0.0001..100"):
        MeshSettings.parse({"size": 5e-5})
    # holes: fill 'auto' unless the project lists fills (an empty list is "no fill")
    assert HolesSettings().fill == "auto" and HolesSettings.parse({"fill": []}).fill == []
    assert HolesSettings.parse({"fill": "auto"}).to_dict()["fill"] == "auto"
    with pytest.raises(ValueError, match=r"holes.fill: expected a list or 'auto', got 'yes'"):
        HolesSettings.parse({"fill": "yes"})


def test_the_mesh_report_says_what_was_derived():
    c = grid(0.02, n=40)
    m = workflow.mesh(c, {"min_component": 10})
    assert m.report["derived"]["size"] == pytest.approx(0.01, rel=0.05)
    assert m.report["settings"]["size"] == m.report["derived"]["size"] and len(m.faces) > 1000
    assert workflow.mesh(c, {"size": 0.03, "min_component": 10}).report["derived"] == {}


def test_remainder_is_meshed_by_default_or_the_run_warns_with_the_count():
    project = {"components": [{"name": "a"}, {"name": "b", "mesh": {"size": 0.02}}], "remainder": "rest"}
    names = [n for n, _, _ in workflow.component_settings(project)]
    assert names == ["a", "b", "rest"]
    parts = {"rest": grid(0.1, n=10), "a": grid(0.1, n=20), "b": grid(0.1, n=5)}
    assert defaults.remainder_left_out(project, parts) is None
    project["remainder_mesh"] = False
    assert [n for n, _, _ in workflow.component_settings(project)] == ["a", "b"]
    warning = defaults.remainder_left_out(project, parts)
    assert "100 of 525 points (19 %) are left out of the model" in warning and "'rest'" in warning


def test_auto_fill_never_on_the_remainder_nor_without_large_holes():
    c = grid(0.02, n=30)
    m = workflow.mesh(c, {"min_component": 10})
    never = None  # the fill is not even tried
    assert defaults.auto_fill(c, m, [], never, is_remainder=True)[1]["fill"].startswith("no: the remainder")
    assert defaults.auto_fill(c, m, [{"kind": "small"}, {"kind": "outer"}], never)[1]["fill"] == "no: no large holes"
    h = workflow.holes(c, m, {}, remainder=True)
    assert h.auto_fill["fill"].startswith("no: the remainder") and all(k != "fill" for k, _, _ in h.inserts)


# --- pose ---------------------------------------------------------------------------------------

def rotation(axis, deg):
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    r = {0: [[1, 0, 0], [0, c, -s], [0, s, c]], 1: [[c, 0, s], [0, 1, 0], [-s, 0, c]],
         2: [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
    m = np.eye(4)
    m[:3, :3] = r
    return m


@pytest.fixture(scope="module")
def chapel():
    return cloud_io.read(CHAPEL)  # simulated: level (z up), walls along x and y


def test_a_level_chapel_stays_level_and_pca_warns_it_would_tilt_it(chapel):
    new, rep = pose.pose_matrices([chapel], [np.eye(4)], "upright")
    assert pose.tilt_deg(new[0], (0, 0, 1)) < 0.5 and rep["tilt_deg"] < 0.5 and "warning" not in rep
    assert rep["source"] == "horizontal surfaces"  # the PLY's stations have positions but no poses
    new, rep = pose.pose_matrices([chapel], [np.eye(4)], "pca")
    tilt = pose.tilt_deg(new[0], (0, 0, 1))
    assert tilt > PCA_TILT_WARN_DEG and rep["tilt_deg"] == pytest.approx(tilt, abs=0.1)  # the issue: 10.1 degrees
    assert "PCA tilts the scan's vertical" in rep["warning"] and "%.1f degrees" % rep["tilt_deg"] in rep["warning"]
    assert pose.describe(rep).startswith("PCA (vertical from the horizontal surfaces; tilt ")


def test_upright_levels_a_tilted_chapel_and_really_changes_the_pose_after_pca(chapel):
    for axis, deg in ((0, 10.0), (1, -20.0)):
        tilted = rotation(axis, deg) @ rotation(2, 30.0)
        new, rep = pose.pose_matrices([chapel], [tilted], "upright")
        assert rep["tilt_before_deg"] == pytest.approx(abs(deg), abs=0.5)
        assert pose.tilt_deg(new[0], (0, 0, 1)) < 0.5, (axis, deg)
    after_pca, _ = pose.pose_matrices([chapel], [np.eye(4)], "pca")
    again, rep = pose.pose_matrices([chapel], after_pca, "upright")
    assert not np.allclose(again[0], after_pca[0], atol=1e-3)
    assert pose.tilt_deg(again[0], (0, 0, 1)) < 0.5 and rep["tilt_deg"] < 0.5
    assert pose.describe(rep).startswith("upright (vertical from the horizontal surfaces; tilt 0.0")


def test_station_poses_give_the_vertical_when_the_file_has_them():
    # a cloud that is mostly a slanted plane (its normals say nothing about up), scanned by two
    # levelled stations with headings (a .ptx / E57 pose), the whole lot tilted 7 degrees
    rng = np.random.default_rng(3)
    p = np.c_[rng.uniform(0, 4, (4000, 2)), np.zeros(4000)] @ rotation(1, 40.0)[:3, :3].T
    stations = [{"position": np.zeros(3), "transform": rotation(2, yaw)} for yaw in (15.0, 200.0)]
    c = PointCloud(positions=p.astype(np.float32), station=np.zeros(4000, np.int32), stations=stations)
    tilted = rotation(0, 7.0)
    new, rep = pose.pose_matrices([c], [tilted], "upright")
    assert rep["source"] == "stations" and rep["tilt_before_deg"] == pytest.approx(7.0, abs=1e-6)
    assert pose.tilt_deg(new[0], (0, 0, 1)) < 1e-6
    with pytest.raises(ValueError, match="expected 'upright' or 'pca', got 'tilt'"):
        pose.pose_matrices([c], [np.eye(4)], "tilt")


def test_upright_without_horizontal_surfaces_keeps_z():
    rng = np.random.default_rng(5)
    c = PointCloud(positions=(rng.uniform(-1, 1, (20000, 3)) * [4, 2, 1]).astype(np.float32))
    new, rep = pose.pose_matrices([c], [np.eye(4)], "upright")
    assert rep["source"] == "current z (no horizontal surfaces found)" and rep["horizontal_share"] < 0.02
    assert pose.tilt_deg(new[0], (0, 0, 1)) < 1e-9


def test_ptx_station_poses_give_the_vertical(cli, tmp_path):
    r = cli("simulate", tmp_path / "sim", "--points", 30000, "--seed", 4, "--no-pts")
    assert r.returncode == 0, r.stderr
    files = sorted((tmp_path / "sim" / "stations").glob("*.ptx"))[:3]
    first = cloud_io.read(files[0])
    clouds = [cloud_io.read(f, offset=first.offset) for f in files]  # headings differ: real poses
    assert not np.allclose(clouds[0].stations[0]["transform"][:3, :3], np.eye(3))
    new, rep = pose.pose_matrices(clouds, [rotation(0, 6.0)] * 3, "upright")
    assert rep["source"] == "stations" and rep["tilt_before_deg"] == pytest.approx(6.0, abs=1e-6)
    assert pose.tilt_deg(new[0], (0, 0, 1)) < 1e-6
