"""Benchmark: voxel downsampling vs Open3D, segmentation by 8 planes, Poisson-disk sampling.

Run with the built module:  PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_sampling.py
Options: --sizes 1000000 10000000  --segment-points 60000000  --voxel 0.01  --repeat 3
Input is generated: points on the walls, floor and ceiling of a 12 x 6 x 4 m room with 2 mm noise
(a scan-like surface cloud), colours and normals attached.
"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "addon"))
from reliquary import native  # noqa: E402

nat = native.load()


def room(n, seed=0):
    rng = np.random.default_rng(seed)
    dims = np.array([12.0, 6.0, 4.0])
    face = rng.integers(0, 6, n)
    p = rng.random((n, 3)) * dims
    axis = face // 2
    p[np.arange(n), axis] = np.where(face % 2 == 0, 0.0, dims[axis])
    p += rng.normal(0, 0.002, (n, 3))
    nrm = np.zeros((n, 3), np.float32)
    nrm[np.arange(n), axis] = 1.0
    colors = rng.integers(0, 256, (n, 3), dtype=np.uint8)
    return p.astype(np.float32), colors, nrm


def best(f, repeat, cpu=None):
    """Best wall time of `repeat` runs; `cpu` (a list) receives that run's CPU seconds (all threads)."""
    times = []
    out = None
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        out = f()
        times.append((time.perf_counter() - t, time.process_time() - c))
    wall, used = min(times)
    if cpu is not None:
        cpu.append(used)
    return wall, out


def bench_voxel(sizes, voxel, repeat):
    import open3d as o3d
    print("## voxel downsampling, voxel %g m (best of %d)" % (voxel, repeat))
    for n in sizes:
        p, c, nrm = room(n)
        pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p.astype(np.float64)))
        pc.colors = o3d.utility.Vector3dVector(c.astype(np.float64) / 255)
        pc.normals = o3d.utility.Vector3dVector(nrm.astype(np.float64))
        pos_only = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(p.astype(np.float64)))
        t_ours, r = best(lambda: nat.voxel_downsample(p, voxel), repeat)
        t_o3d, q = best(lambda: pos_only.voxel_down_sample(voxel), repeat)
        print("  %6.1f M points, positions only: reliquary %.3f s (%d voxels), open3d %.3f s (%d) -> %.1fx"
              % (n / 1e6, t_ours, len(r["positions"]), t_o3d, len(q.points), t_o3d / t_ours))
        t_ours, r = best(lambda: nat.voxel_downsample(p, voxel, colors=c, normals=nrm), repeat)
        t_o3d, q = best(lambda: pc.voxel_down_sample(voxel), repeat)
        print("  %6.1f M points, + colours, normals: reliquary %.3f s, open3d %.3f s -> %.1fx"
              % (n / 1e6, t_ours, t_o3d, t_o3d / t_ours))


def bench_segment(n, repeat):
    print("## segmentation, %.0f M points x 8 planes (best of %d)" % (n / 1e6, repeat))
    rng = np.random.default_rng(1)
    p = (rng.random((n, 3), dtype=np.float32) * np.array([12, 6, 4], np.float32))
    def plane(point, normal, keep="positive", offset=0.0):
        return dict(point=point, normal=normal, keep=keep, offset=offset)
    # The paper's set-up: 8 cutting planes, 4 components of 2 planes each (most points tested
    # against all 8 before falling into the remainder).
    comps = [[plane((x0, 0, 0), (1, 0.05, 0)), plane((x0 + 1, 0, 0), (1, 0, 0.02), "negative")]
             for x0 in (1.0, 4.0, 7.0, 10.0)]
    cpu = []
    t, s = best(lambda: nat.segment(p, comps), repeat, cpu)
    print("  4 components x 2 planes: %.3f s wall, %.3f s CPU (%.1f M points/s), counts %s"
          % (t, cpu[-1], n / t / 1e6, s["counts"].tolist()))
    # Worst case: one component of 8 planes that every point passes (all 8 evaluated per point).
    comps = [[plane((-1, -1, -1), (1, k * 0.1, 0.05)) for k in range(8)]]
    t, s = best(lambda: nat.segment(p, comps), repeat, cpu)
    print("  1 component x 8 planes, all kept: %.3f s wall, %.3f s CPU (%.1f M points/s), counts %s"
          % (t, cpu[-1], n / t / 1e6, s["counts"].tolist()))


def bench_poisson(n, radius):
    print("## Poisson-disk sampling (no Open3D peer: it samples meshes, not clouds)")
    p, _, _ = room(n)
    t, idx = best(lambda: nat.poisson_disk_sample(p, radius=radius), 1)
    print("  %.1f M points, radius %g m: %.3f s, %d samples" % (n / 1e6, radius, t, len(idx)))
    t, idx2 = best(lambda: nat.poisson_disk_sample(p, target_count=len(idx) // 2), 1)
    print("  %.1f M points, target %d: %.3f s, %d samples" % (n / 1e6, len(idx) // 2, t, len(idx2)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", type=int, nargs="+", default=[1_000_000, 10_000_000])
    ap.add_argument("--voxel", type=float, default=0.02)
    ap.add_argument("--segment-points", type=int, default=60_000_000)
    ap.add_argument("--poisson-points", type=int, default=10_000_000)
    ap.add_argument("--poisson-radius", type=float, default=0.02)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    print("threads: %d cores, load average %.1f" % (os.cpu_count(), os.getloadavg()[0]))
    bench_voxel(a.sizes, a.voxel, a.repeat)
    bench_segment(a.segment_points, a.repeat)
    bench_poisson(a.poisson_points, a.poisson_radius)


if __name__ == "__main__":
    main()
