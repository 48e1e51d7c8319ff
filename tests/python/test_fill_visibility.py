"""The plane fill as the workflow runs it (issue 20): a wall-shelf component of a simulated chapel,
meshed by `mesh_component`, filled from the mesh's own sample (no stations of its own: they are
given). On two chapels (seeds, shelf depths) the auto face is the wall behind the shelves, and no
scan point lies behind the insert seen from its station; the support-only rule (no stations)
takes the shelves' front on at least one of them, so the test can fail."""
import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native
from reliquary import reconstruction as R
from reliquary.cloud import station_arrays

SOUTH_EAST = 6  # wall-shelf-4: south wall (y = 0) east of the door


def chapel_part(tmp_path, seed, shelf_depth, part=SOUTH_EAST, points=400000):
    nat = native.load()
    params = dict(bones_per_box=120, crania_per_box=10, cranium_subdivisions=1, grid=0.15, shelf_depth=shelf_depth)
    out = tmp_path / ("chapel_%d" % seed)
    nat.simulate_chapel(str(out), parameters=params, points=points, seed=seed, scan_pts=False, station_files=False)
    c = cloud_io.read(str(out / "scan.ply"))
    keep = np.flatnonzero(c.labels["part"] == part)
    return c.subset(keep)


def hidden_points(part, insert):
    """Scan points behind the insert seen from their own station (crossing > 3 cm before them)."""
    if len(insert.faces) == 0:
        return 0
    st, pos = station_arrays(part)
    O = pos[st].astype(np.float32)
    D = part.positions - O
    dist = np.linalg.norm(D, axis=1)
    index = native.load().MeshIndex(insert.vertices, insert.faces)
    hits = index.ray_cast(O, (D / dist[:, None]).astype(np.float32))
    t = np.asarray(hits["distances"])
    return int((t < dist - 0.03).sum())


CHAPELS = [(2, 0.4), (4, 0.55)]  # (seed, shelf depth m)


@pytest.fixture(scope="module")
def meshed(tmp_path_factory):
    """{(seed, depth): (component cloud, its mesh)}, simulated and meshed once."""
    out = {}
    for seed, depth in CHAPELS:
        part = chapel_part(tmp_path_factory.mktemp("chapel"), seed, depth)
        out[seed, depth] = part, R.mesh_component(part, {"size": 0.02})
    return out


@pytest.mark.parametrize("seed,shelf_depth", CHAPELS)
def test_fill_takes_the_wall_and_hides_nothing(meshed, seed, shelf_depth):
    part, mesh = meshed[seed, shelf_depth]
    sample = mesh.to_cloud()  # what the workflow bench fills from: no stations of its own
    ins = R.fill_from_plane(sample, mesh, face="auto", stations=R.station_positions(part))
    rep = ins.report
    assert rep["stations"] > 0 and rep["face_verdicts"][rep["face"]].startswith("chosen:")
    assert len(ins.faces) > 200
    assert np.allclose(ins.offset, part.offset)
    y = ins.vertices[:, 1].astype(np.float64) + ins.offset[1]
    assert np.abs(y).max() < 0.05, "the insert lies on the wall (y = 0)"
    assert hidden_points(part, ins) <= len(part) // 1000


def test_support_alone_takes_the_front_on_some_chapel(meshed):
    wrong = 0
    for part, mesh in meshed.values():
        blind = R.fill_from_plane(mesh.to_cloud(), mesh, face="auto")
        assert blind.report["stations"] == 0
        if len(blind.faces) and (np.abs(blind.vertices[:, 1] + blind.offset[1]).max() > 0.05
                                 or hidden_points(part, blind) > len(part) // 1000):
            wrong += 1
    assert wrong >= 1
