"""Bindings of PointIndex, spacing, outliers, normals and MLS; the `normals`, `outliers`, `smooth` CLI."""
import numpy as np
import pytest

from reliquary import cloud as cloud_io
from reliquary import native

_native = native.load()


def sphere(n, centre=(0, 0, 0), radius=1.0, seed=0):
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(n, 3))
    return (np.asarray(centre) + radius * d / np.linalg.norm(d, axis=1)[:, None]).astype(np.float32)


@pytest.mark.parametrize("backend", ["auto", "nanoflann", "embree"])
def test_knn_equals_brute_force(backend):
    rng = np.random.default_rng(1)
    P = rng.random((2000, 3), dtype=np.float32)
    Q = rng.random((300, 3), dtype=np.float32)
    ix = _native.PointIndex(P, backend=backend)
    assert ix.size == 2000 and len(ix) == 2000
    I, D = ix.knn(Q, 10)
    assert I.shape == (300, 10) and I.dtype == np.int32 and D.dtype == np.float32
    d = np.sqrt(((Q[:, None, :].astype(np.float64) - P[None, :, :]) ** 2).sum(-1))
    want = np.argsort(d, axis=1)[:, :10]
    np.testing.assert_array_equal(I, want)
    np.testing.assert_allclose(D, np.take_along_axis(d, want, 1), rtol=1e-5, atol=1e-6)
    # self first when querying the cloud
    I2, D2 = ix.knn(P, 3)
    np.testing.assert_array_equal(I2[:, 0], np.arange(2000))
    assert (D2[:, 0] == 0).all()
    ni, nd = ix.nearest(Q)
    assert ni.shape == (300,) and ni.dtype == np.int32
    np.testing.assert_array_equal(ni, want[:, 0])


def test_radius_search_exact():
    rng = np.random.default_rng(2)
    P = rng.random((3000, 3), dtype=np.float32)
    ix = _native.PointIndex(P)
    q = np.array([0.5, 0.5, 0.5], np.float32)
    I, D = ix.radius_search(q, 0.1)
    d = np.linalg.norm(P - q, axis=1)
    assert set(I.tolist()) == set(np.nonzero(d <= 0.1)[0].tolist())
    assert (np.diff(D) >= 0).all() and I.dtype == np.int32 and D.dtype == np.float32


def test_errors_are_clear():
    P = np.random.default_rng(3).random((10, 3), dtype=np.float32)
    with pytest.raises(ValueError, match=r"positions: expected \(N, 3\) float32, got \(10, 2\) float32"):
        _native.PointIndex(P[:, :2])
    bad = P.copy()
    bad[4, 1] = np.nan
    with pytest.raises(ValueError, match="positions: row 4 is not finite"):
        _native.PointIndex(bad)
    with pytest.raises(ValueError, match="positions: row 4 is not finite"):
        _native.estimate_normals(bad)
    with pytest.raises(ValueError, match="positions: row 4 is not finite"):
        _native.mean_spacing(bad)
    ix = _native.PointIndex(P)
    with pytest.raises(ValueError, match="k: 11 neighbours asked but the index holds only 10 points"):
        ix.knn(P, 11)
    with pytest.raises(ValueError, match="queries: row 4 is not finite"):
        ix.knn(bad, 2)
    with pytest.raises(ValueError, match="query: expected"):
        ix.radius_search([1, 2], 0.1)
    with pytest.raises(ValueError, match="backend"):
        _native.PointIndex(P, backend="octree")
    with pytest.raises(ValueError, match="orientation: expected"):
        _native.estimate_normals(P, orientation="outwards")
    with pytest.raises(ValueError, match="give both or neither"):
        _native.estimate_normals(P, station=np.zeros(10, np.int32))
    with pytest.raises(ValueError, match=r"station: expected \(10,\) int32"):
        _native.estimate_normals(P, station=np.zeros(9, np.int32), station_positions=np.zeros((1, 3)))
    empty = _native.PointIndex(np.zeros((0, 3), np.float32))
    assert empty.size == 0
    assert empty.radius_search([0, 0, 0], 1.0)[0].shape == (0,)


def test_spacing_and_outliers():
    g = np.stack(np.meshgrid(np.arange(30), np.arange(30), [0]), -1).reshape(-1, 3).astype(np.float32) * 0.2
    assert _native.mean_spacing(g) == pytest.approx(0.2, rel=1e-6)
    far = np.array([[10, 10, 10], [-10, 3, 2]], np.float32)
    keep = _native.statistical_outlier_mask(np.concatenate([g, far]), k=8, std_ratio=2.0)
    assert keep.dtype == np.bool_ and keep.shape == (902,)
    assert keep[:900].all() and not keep[900:].any()


def test_normals_orientations():
    P = sphere(3000, seed=4)
    N = _native.estimate_normals(P)  # auto -> mst
    assert N.shape == (3000, 3) and N.dtype == np.float32
    assert ((N * P).sum(1) > 0.9).all()
    N = _native.estimate_normals(P, toward=[0, 0, 0])  # auto -> toward
    assert ((N * P).sum(1) < -0.9).all()
    N = _native.estimate_normals(P, k=0, radius=0.2, toward=(0, 0, 0), orientation="toward")
    assert ((N * P).sum(1) < -0.9).all()
    # Stations: points with x > 0.1 seen from far outside along +x, the rest from the centre.
    station = (P[:, 0] > 0.1).astype(np.int32)
    S = np.array([[0, 0, 0], [50, 0, 0]], np.float32)
    N = _native.estimate_normals(P, station=station, station_positions=S)
    dots = (N * P).sum(1)
    assert (dots[station == 0] < -0.9).all() and (dots[station == 1] > 0.9).all()
    seen = []
    _native.estimate_normals(P, orientation="none", progress=lambda f: seen.append(f) or True)
    assert seen and seen[-1] == 1.0


def test_progress_exception_propagates():
    P = sphere(70000, seed=5)

    def boom(f):
        raise KeyError("stop")

    with pytest.raises(KeyError):
        _native.estimate_normals(P, progress=boom)
    from reliquary.errors import Cancelled
    with pytest.raises(Cancelled):
        _native.estimate_normals(P, progress=lambda f: False)


def _two_station_cloud(tmp_path):
    """A closed box room scanned from two stations inside it, written as our PLY."""
    rng = np.random.default_rng(6)
    n = 6000
    p = rng.random((n, 3)) * [4, 3, 2.5]
    face = rng.integers(0, 6, n)
    axis = face // 2
    p[np.arange(n), axis] = np.where(face % 2 == 0, 0.0, np.array([4, 3, 2.5])[axis])
    offset = np.array([1000.0, 2000.0, 50.0])
    st = np.array([[1.0, 1.5, 1.2], [3.0, 1.5, 1.4]]) + offset
    c = cloud_io.PointCloud(positions=p.astype(np.float32), offset=offset,
                            station=(p[:, 0] > 2).astype(np.int32),
                            stations=[{"position": st[0]}, {"position": st[1]}])
    path = tmp_path / "room.ply"
    cloud_io.write(path, c)
    return path, p


def test_cli_normals_uses_stations(cli, tmp_path):
    path, p = _two_station_cloud(tmp_path)
    out = tmp_path / "n.ply"
    r = cli("normals", path, out, "--k", "12")
    assert r.returncode == 0, r.stderr
    assert "orientation: stations" in r.stdout
    c = cloud_io.read(out)
    w = c.world_positions()  # the writer may pick another offset
    seen_from = np.array([s["position"] for s in c.stations])[c.station]
    assert ((c.normals * (seen_from - w)).sum(1) >= 0).all()
    centre = np.array([1002.0, 2001.5, 51.25])
    inward = (c.normals * (centre - w)).sum(1) > 0
    assert inward.mean() > 0.99  # all but a few room-corner points, whose PCA normal is diagonal
    # --toward in world coordinates overrides the stations
    r = cli("normals", path, out, "--toward", "1002,2001.5,51.25", "--orientation", "toward")
    assert r.returncode == 0, r.stderr
    c = cloud_io.read(out)
    assert ((c.normals * (centre - c.world_positions())).sum(1) > 0).all()  # toward the centre exactly


def test_cli_normals_mst_and_errors(cli, tmp_path, source_dir):
    out = tmp_path / "n.ply"
    r = cli("normals", source_dir + "/assets/sample/room.pts", out)
    assert r.returncode == 0, r.stderr and "orientation: mst" in r.stdout
    assert cloud_io.read(out).normals.shape == (35600, 3)
    r = cli("normals", source_dir + "/assets/sample/room.pts", out, "--orientation", "stations")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "no per-point station" in r.stderr
    r = cli("normals", source_dir + "/assets/sample/room.pts", out, "--k", "1")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "k >= 3" in r.stderr
    r = cli("normals", source_dir + "/assets/sample/room.pts", out, "--toward", "1,2")
    assert r.returncode == 2 and "X,Y,Z" in r.stderr


def test_cli_outliers(cli, tmp_path):
    g = np.stack(np.meshgrid(np.arange(40), np.arange(40), [0]), -1).reshape(-1, 3).astype(np.float32) * 0.05
    c = cloud_io.PointCloud(positions=np.concatenate([g, [[9, 9, 9], [-9, 0, 4]]]).astype(np.float32))
    path = tmp_path / "g.ply"
    cloud_io.write(path, c)
    out = tmp_path / "kept.ply"
    r = cli("outliers", path, out, "--k", "8", "--std", "2")
    assert r.returncode == 0, r.stderr
    assert "kept 1600 of 1602 points (2 outliers removed)" in r.stdout
    assert len(cloud_io.read(out)) == 1600
    r = cli("outliers", path, out, "--k", "5000")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "need at least 5001 points" in r.stderr


def test_cli_smooth(cli, tmp_path):
    rng = np.random.default_rng(3)
    g = np.stack(np.meshgrid(np.arange(60), np.arange(60), [0]), -1).reshape(-1, 3).astype(np.float64) * 0.005
    g[:, 2] = rng.normal(scale=0.001, size=len(g))
    scan = cloud_io.PointCloud(positions=g.astype(np.float32), offset=np.array([100.0, 200.0, 0.0]))
    sample = scan.subset(np.arange(0, len(g), 7))
    cloud_io.write(tmp_path / "scan.ply", scan)
    cloud_io.write(tmp_path / "sample.ply", sample)
    out = tmp_path / "smooth.ply"
    r = cli("smooth", tmp_path / "sample.ply", out, "--reference", tmp_path / "scan.ply")
    assert r.returncode == 0, r.stderr
    assert "moved" in r.stdout
    got = cloud_io.read(out).positions.astype(np.float64) + cloud_io.read(out).offset
    want = sample.positions.astype(np.float64) + sample.offset  # world coordinates (files keep own offsets)
    assert len(got) == len(want)
    # the noise is along z: it shrinks, and nothing slides sideways
    assert np.sqrt(np.mean(got[:, 2] ** 2)) < 0.6 * np.sqrt(np.mean(want[:, 2] ** 2))
    assert np.abs(got[:, :2] - want[:, :2]).max() < 0.001
    r = cli("smooth", tmp_path / "sample.ply", out, "--k", "2")
    assert r.returncode == 2 and r.stderr.strip().count("\n") == 0 and "k must be at least 3" in r.stderr
    r = cli("smooth", tmp_path / "sample.ply", out, "--reference", tmp_path / "scan.ply", "--radius", "0.004")
    assert r.returncode == 0 and "moved 0 of" in r.stdout and "no point had 10 reference points within 0.004 m" in r.stdout
    r = cli("smooth", tmp_path / "sample.ply", out, "--k", "8")
    assert r.returncode == 2 and "min_neighbours (10) exceeds k (8)" in r.stderr
    r = cli("smooth", tmp_path / "sample.ply", out, "--radius", "-1")
    assert r.returncode == 2 and "--radius: expected a distance >= 0" in r.stderr
