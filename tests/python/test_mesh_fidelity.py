"""The default ball radii keep thin, curved parts (bones) meshed: a known answer on analytic cylinders.

A ball pivots only over surface whose curvature radius is not much smaller than its own: with
1.5 r as the first ball (r = the sample's mean spacing, about 1.1 cm at a 1 cm Poisson disk) the
first ball is larger than a 1.5 cm bone, rolls over it and leaves its flanks open. The defaults
(MeshSettings.radii 1, 2, 3 r; docs/benchmarks.md "Workflow II", 2026-12-18) start at 1 r."""
import numpy as np
import pytest

from reliquary import native
from reliquary import reconstruction as R
from reliquary.cloud import PointCloud
from reliquary.settings import MeshSettings


def bones(seed, n=14, radius=0.015, length=0.3, spacing=0.004, noise=0.001):
    """Cylinders lying side by side 0.8-2 cm apart (the top layer of a heap), scanned from above:
    points on their upper halves with noise along the normal. Returns (points, normals, centres,
    axes); every cylinder has `radius` and `length`."""
    rng = np.random.default_rng(seed)
    pts, nrm, centres, axes = [], [], [], []
    up = np.array([0.0, 0.0, 1.0])
    for i in range(n):
        az = rng.uniform(-0.4, 0.4)
        a = np.array([np.cos(az), np.sin(az), 0.0])
        c = np.array([0.0, i * (2 * radius + rng.uniform(0.008, 0.02)), radius])
        m = int(np.pi * radius * length / spacing ** 2)
        t = rng.uniform(-length / 2, length / 2, m)
        phi = rng.uniform(0, np.pi, m)
        side = np.cross(a, up)
        side /= np.linalg.norm(side)
        d = np.cos(phi)[:, None] * side + np.sin(phi)[:, None] * up
        pts.append(c + t[:, None] * a + (radius + rng.normal(0, noise, m))[:, None] * d)
        nrm.append(d)
        centres.append(c)
        axes.append(a)
    return (np.concatenate(pts).astype(np.float32), np.concatenate(nrm).astype(np.float32),
            np.array(centres), np.array(axes))


def distance_to_bones(q, centres, axes, radius=0.015, length=0.3):
    """Exact distance of points q to the cylinders' side surfaces."""
    best = np.full(len(q), np.inf)
    for c, a in zip(centres, axes):
        v = q - c
        t = np.clip(v @ a, -length / 2, length / 2)
        best = np.minimum(best, np.abs(np.linalg.norm(v - t[:, None] * a, axis=1) - radius))
    return best


def scores(P, N, centres, axes, radii):
    nat = native.load()
    m = R.mesh_component(PointCloud(positions=P, normals=N), {"size": 0.01, "radii": radii})
    s = nat.sample_surface(m.vertices, m.faces, count=50000, seed=1)
    precision = float(np.mean(distance_to_bones(np.asarray(s["points"], np.float64), centres, axes) <= 0.005))
    d = np.asarray(nat.MeshIndex(m.vertices, m.faces).closest_points(P, max_distance=0.05)["distances"])
    return precision, float(np.mean(d <= 0.005))


def test_default_radii_start_at_one_spacing():
    assert MeshSettings().radii == [1.0, 2.0, 3.0]


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_default_radii_cover_thin_bones_better_than_the_old_ones(seed):
    P, N, centres, axes = bones(seed)
    p_new, cover_new = scores(P, N, centres, axes, MeshSettings().radii)
    p_old, cover_old = scores(P, N, centres, axes, [1.5, 3.0, 6.0])
    # measured (seeds 0, 1, 2): coverage 0.902 / 0.877 / 0.895 against 0.849 / 0.834 / 0.856
    assert cover_new >= 0.86 and cover_new >= cover_old + 0.03
    # and fewer triangles bridge the gaps between the bones: precision at 5 mm 0.955 / 0.965 / 0.948
    # against 0.918 / 0.957 / 0.922
    assert p_new >= 0.94 and p_new >= p_old
