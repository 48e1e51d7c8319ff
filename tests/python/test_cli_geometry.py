"""`python3 -m reliquary sample|align|segment` and PLANES.json validation."""
import json

import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import planes as planes_io
from reliquary.cloud import PointCloud

OFFSET = np.array([512300.0, 5401200.0, 100.0])


@pytest.fixture
def grid_cloud(tmp_path):
    """Points on a 1 cm grid in [0, 2) x [0, 1) x {0, 0.5}, stored with a survey offset."""
    x, y, z = np.meshgrid(np.arange(0, 2, 0.01), np.arange(0, 1, 0.01), [0.0, 0.5], indexing="ij")
    p = np.c_[x.ravel(), y.ravel(), z.ravel()].astype(np.float32)
    colors = np.full((len(p), 3), 100, np.uint8)
    path = tmp_path / "grid.ply"
    cloud_io.write(path, PointCloud(positions=p, offset=OFFSET.copy(), colors=colors))
    return path, p


def test_sample_voxel_and_poisson(cli, grid_cloud, tmp_path):
    path, p = grid_cloud
    out = tmp_path / "v.ply"
    r = cli("sample", path, out, "--voxel", "0.1")
    assert r.returncode == 0, r.stderr
    c = cloud_io.read(out)
    assert len(c) == 20 * 10 * 2 and c.colors is not None
    np.testing.assert_allclose(c.offset, OFFSET)
    out = tmp_path / "p.ply"
    r = cli("sample", path, out, "--poisson-radius", "0.05", "--seed", "3")
    assert r.returncode == 0, r.stderr
    q = cloud_io.read(out).positions.astype(np.float64)
    d2 = ((q[:, None] - q[None]) ** 2).sum(-1)
    np.fill_diagonal(d2, np.inf)
    assert np.sqrt(d2.min()) >= 0.05 - 1e-6    # written in double world coordinates, re-read
    r = cli("sample", path, out, "--poisson-count", "500")
    assert r.returncode == 0, r.stderr
    assert abs(len(cloud_io.read(out)) - 500) <= 15


def test_sample_errors(cli, grid_cloud, tmp_path):
    path, _ = grid_cloud
    r = cli("sample", path, tmp_path / "x.ply", "--voxel", "0")
    assert r.returncode == 2 and "voxel_size must be a positive" in r.stderr
    r = cli("sample", path, tmp_path / "x.ply", "--poisson-count", "99999999")
    assert r.returncode == 2 and "target_count" in r.stderr
    r = cli("sample", path, tmp_path / "x.ply")
    assert r.returncode == 2


def test_align_prints_matrix_and_writes_aligned(cli, tmp_path):
    rng = np.random.default_rng(0)
    local = rng.uniform(-1, 1, (5000, 3)) * [4, 2, 1]
    a = 0.5
    R = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    p = (local @ R.T).astype(np.float32)
    src = tmp_path / "rot.ply"
    cloud_io.write(src, PointCloud(positions=p, offset=OFFSET.copy()))
    r = cli("align", src, tmp_path / "a.ply", "--upright")
    assert r.returncode == 0, r.stderr
    rows = [list(map(float, l.split())) for l in r.stdout.splitlines()[1:5]]
    M = np.array(rows)
    assert M.shape == (4, 4) and np.allclose(M[3], [0, 0, 0, 1])
    world = p.astype(np.float64) + OFFSET
    mapped = world @ M[:3, :3].T + M[:3, 3]
    out = cloud_io.read(tmp_path / "a.ply")
    np.testing.assert_allclose(out.world_positions(), mapped, atol=1e-4)
    assert abs(M[0, :3] @ [np.cos(a), np.sin(a), 0]) > 0.999   # x = the long side
    assert abs(out.positions.mean(0)).max() < 1e-3               # centred
    np.testing.assert_allclose(M[2, :3], [0, 0, 1])


def test_align_levels_a_tilted_room_by_default(cli, tmp_path):
    """The default (upright) takes the vertical from the floor and shelves, not from PCA: a long,
    low room tilted by 10 degrees comes out level; --pca says when it tilts the vertical."""
    from reliquary.pipeline import rotation_about

    rng = np.random.default_rng(1)
    n = 20000
    floor = np.c_[rng.uniform(0, 8, n), rng.uniform(0, 3, n), np.zeros(n)]
    ceiling = floor + [0, 0, 2.5]
    wall = np.c_[rng.uniform(0, 8, n), np.zeros(n), rng.uniform(0, 2.5, n)]
    wall2 = wall + [0, 3, 0]
    room = np.concatenate([floor, ceiling, wall, wall2]) + rng.normal(0, 0.002, (4 * n, 3))
    tilt = rotation_about([1, 1, 0], np.radians(10))
    p = (room @ tilt.T).astype(np.float32)
    src = tmp_path / "tilted.ply"
    cloud_io.write(src, PointCloud(positions=p))
    r = cli("align", src, tmp_path / "a.ply")
    assert r.returncode == 0, r.stderr
    M = np.array([list(map(float, l.split())) for l in r.stdout.splitlines()[1:5]])
    up = M[:3, :3] @ tilt[:, 2]  # the room's true vertical after the pose
    assert np.degrees(np.arccos(min(1.0, abs(up[2])))) < 0.5, (up, r.stdout)
    assert "upright (vertical from the horizontal surfaces" in r.stdout
    assert abs(M[0, :3] @ tilt[:, 0]) > 0.99  # the room's long side along x
    out = cloud_io.read(tmp_path / "a.ply")
    np.testing.assert_allclose(out.positions, (p - p.mean(0)) @ M[:3, :3].T, atol=1e-4)


def test_segment_cli_world_coordinates(cli, grid_cloud, tmp_path):
    path, p = grid_cloud
    planes = {
        "planes": {
            # A horizontal plane from landmarks in world coordinates at z = 100.25.
            "mid": {"landmarks": [(OFFSET + d).tolist() for d in ([0, 0, 0.25], [1, 0, 0.25], [0, 1, 0.25], [1, 1, 0.25])]},
            "x1": {"point": (OFFSET + [1.0, 0, 0]).tolist(), "normal": [1, 0, 0]},
        },
        "components": {
            "top_right": [{"plane": "mid", "keep": "positive"}, {"plane": "x1", "offset": -0.005}],
            "top": [{"plane": "mid"}],
        },
    }
    pj = tmp_path / "planes.json"
    pj.write_text(json.dumps(planes))
    out = tmp_path / "parts"
    r = cli("segment", path, pj, out)
    assert r.returncode == 0, r.stderr
    n = {name: len(cloud_io.read(out / (name + ".ply"))) for name in ("top_right", "top", "remainder")}
    top = int((p[:, 2] > 0.25).sum())
    top_right = int(((p[:, 2] > 0.25) & (p[:, 0] >= 0.995)).sum())
    assert n == {"top_right": top_right, "top": top - top_right, "remainder": len(p) - top}


@pytest.mark.parametrize("data, message", [
    ({"planes": {}, "components": {}}, "planes: expected a non-empty object"),
    ({"planes": {"a": {"point": [0, 0, 0]}}, "components": {"c": [{"plane": "a"}]}}, "planes.a: missing 'normal'"),
    ({"planes": {"a": {"point": [0, 0], "normal": [0, 0, 1]}}, "components": {"c": [{"plane": "a"}]}}, "planes.a.point: expected 3 numbers"),
    ({"planes": {"a": {"landmarks": [[0, 0, 0], [1, 0, 0]]}}, "components": {"c": [{"plane": "a"}]}}, "planes.a.landmarks: expected a list of at least 3"),
    ({"planes": {"a": {"landmarks": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "method": "lsq"}}, "components": {"c": [{"plane": "a"}]}}, "planes.a.method"),
    ({"planes": {"a": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, "components": {"c": [{"plane": "b"}]}}, "components.c[0].plane: no plane named \"b\""),
    ({"planes": {"a": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, "components": {"c": [{"plane": "a", "keep": "up"}]}}, "components.c[0].keep"),
    ({"planes": {"a": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, "components": {"c": [{"plane": "a", "ofset": 1}]}}, "unknown key 'ofset'"),
    ({"planes": {"a": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, "components": {"remainder": [{"plane": "a"}]}}, "reserved"),
    ({"planes": {"a": {"point": [0, 0, 0], "normal": [0, 0, 1]}}, "components": {"a/b": [{"plane": "a"}]}}, "name \"a/b\""),
])
def test_planes_json_validation(data, message):
    with pytest.raises(ValueError, match=None) as err:
        planes_io.validate(data)
    assert message in str(err.value)


def test_planes_json_bad_landmarks_name_the_plane(cli, grid_cloud, tmp_path):
    path, _ = grid_cloud
    pj = tmp_path / "planes.json"
    pj.write_text(json.dumps({"planes": {"wall": {"landmarks": [[0, 0, 0], [1, 1, 1], [2, 2, 2]]}},
                              "components": {"c": [{"plane": "wall"}]}}))
    r = cli("segment", path, pj, tmp_path / "o")
    assert r.returncode == 2 and "planes.wall" in r.stderr and "collinear" in r.stderr
    pj.write_text("{not json")
    r = cli("segment", path, pj, tmp_path / "o")
    assert r.returncode == 2 and "not valid JSON" in r.stderr
