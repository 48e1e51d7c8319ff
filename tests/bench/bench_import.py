"""Scan import speed: Reliquary's reader against Open3D's read_point_cloud and `wc -l`.

Generates a 7-column Leica .pts (x y z intensity r g b) of --points points, then reads it with
each tool in the same run (warm page cache for all) and prints times and ratios: wall time, and
CPU time (user + system, all threads), which other jobs on a shared machine disturb much less.

    /usr/bin/python3 tests/bench/bench_import.py [--points 10000000] [--decimals 3] [--loadtxt]
    taskset -c 0 /usr/bin/python3 tests/bench/bench_import.py   # everything on one core
"""
import argparse
import os
import resource
import subprocess
import tempfile
import time

import numpy as np

from _common import SOURCE_DIR

def cpu_seconds():
    s, c = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return s.ru_utime + s.ru_stime + c.ru_utime + c.ru_stime


def best_of(fn, repeat):
    """Best wall and best CPU time of `repeat` runs (seconds), and the last result."""
    wall, cpu, result = float("inf"), float("inf"), None
    for _ in range(repeat):
        result = None  # the previous result is freed outside the timing
        c, t = cpu_seconds(), time.perf_counter()
        result = fn()
        wall, cpu = min(wall, time.perf_counter() - t), min(cpu, cpu_seconds() - c)
    return (wall, cpu), result

from reliquary import cloud as cloud_io


def make_pts(path, n, seed=1, decimals=6):
    rng = np.random.default_rng(seed)
    if decimals != 6:  # Leica exports usually carry millimetres: about 42 bytes a line
        xyz = rng.random((n, 3)) * 30 + np.array([512300.0, 5401200.0, 100.0])
        with open(path, "w") as f:
            f.write("%d\n" % n)
            for s in range(0, n, 1_000_000):
                e = min(n, s + 1_000_000)
                cols = np.column_stack([xyz[s:e], rng.integers(-2048, 2047, e - s), rng.integers(0, 255, (e - s, 3))])
                np.savetxt(f, cols, fmt=["%%.%df" % decimals] * 3 + ["%d"] * 4)
        return
    c = cloud_io.PointCloud(
        positions=(rng.random((n, 3), dtype=np.float32) * np.float32(30)),
        offset=np.array([512300.0, 5401200.0, 100.0]),
        intensity=rng.integers(-2048, 2047, n).astype(np.float32),
        colors=rng.integers(0, 255, (n, 3), dtype=np.uint8))
    cloud_io.write(path, c)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=10_000_000)
    ap.add_argument("--loadtxt", action="store_true", help="also time numpy.loadtxt (slow)")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--decimals", type=int, default=3,
                    help="decimals of the coordinates (3: millimetres, ~42 bytes a line, as the issue's 420 MB file)")
    args = ap.parse_args()

    suffix = "" if args.decimals == 6 else "_d%d" % args.decimals
    path = os.path.join(tempfile.gettempdir(), "reliquary_bench_%d%s.pts" % (args.points, suffix))
    if not os.path.exists(path):
        make_pts(path, args.points, decimals=args.decimals)
    size_mb = os.path.getsize(path) / 1e6
    print("input: %s, %d points, %.0f MB" % (path, args.points, size_mb))

    t_wc, _ = best_of(lambda: subprocess.run(["wc", "-l", path], capture_output=True, check=True), args.repeat)
    t_rq, c = best_of(lambda: cloud_io.read(path), args.repeat)
    assert len(c) == args.points, len(c)
    import open3d as o3d

    t_o3d, pc = best_of(lambda: o3d.io.read_point_cloud(path, format="pts"), max(1, args.repeat - 1))
    assert len(pc.points) == args.points, len(pc.points)
    rows = [("wc -l", t_wc), ("reliquary", t_rq), ("open3d read_point_cloud", t_o3d)]
    if args.loadtxt:
        t_np, _ = best_of(lambda: np.loadtxt(path, skiprows=1), 1)
        rows.append(("numpy.loadtxt", t_np))
    print("load average (1 min) %.1f on %d cores" % (os.getloadavg()[0], os.cpu_count()))
    for name, (t, cpu) in rows:
        print("%-26s %7.3f s  %7.0f MB/s   cpu %7.3f s" % (name, t, size_mb / t, cpu))
    print("ratio open3d / reliquary: %.1fx (cpu time: %.1fx)" % (t_o3d[0] / t_rq[0], t_o3d[1] / t_rq[1]))
    # Peak memory of `reliquary info` in a fresh process, against the arrays it returns.
    env = dict(os.environ, PYTHONPATH=os.path.join(SOURCE_DIR, "addon"))
    r = subprocess.run(["/usr/bin/time", "-f", "%M", "/usr/bin/python3", "-m", "reliquary", "info", path],
                       capture_output=True, text=True, env=env, check=True)
    peak_mb = int(r.stderr.strip().splitlines()[-1]) / 1024.0
    arrays_mb = (c.positions.nbytes + c.colors.nbytes + c.intensity.nbytes) / 2**20
    print("info peak RSS %.0f MB for %.0f MB of arrays (file %.0f MB): %.2fx the arrays" % (
        peak_mb, arrays_mb, size_mb, peak_mb / arrays_mb))
    print("ratio reliquary / wc -l:  %.2fx" % (t_rq[0] / t_wc[0]))


if __name__ == "__main__":
    main()
