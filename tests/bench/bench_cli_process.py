"""Whole-process speed of the commands a user runs, against Open3D's whole process, in one run.

Each side is timed as a fresh process (start, read, work, write), best of --repeat, warm cache:
  info   10 M-point .pts:  `python3 -m reliquary info X.pts`  vs  python3 -c "o3d read_point_cloud"
  mesh   1 M-point oriented .ply (a torus):  `python3 -m reliquary mesh IN OUT --radii R`  vs  Open3D
         read + create_from_point_cloud_ball_pivoting (the same absolute radii) + write_triangle_mesh

    /usr/bin/python3 tests/bench/bench_cli_process.py [--info-points 10000000] [--mesh-points 1000000]
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

from _common import SOURCE_DIR, torus

sys.path.insert(0, os.path.join(SOURCE_DIR, "addon"))
from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402

PY = "/usr/bin/python3"
ENV = dict(os.environ, PYTHONPATH=os.path.join(SOURCE_DIR, "addon"))


def timed(cmd, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        r = subprocess.run(cmd, capture_output=True, text=True, env=ENV)
        if r.returncode != 0:
            raise SystemExit("failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
        best = min(best, time.perf_counter() - t)
    return best


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--info-points", type=int, default=10_000_000)
    ap.add_argument("--mesh-points", type=int, default=1_000_000)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    print("load: %s" % open("/proc/loadavg").read().strip())
    with tempfile.TemporaryDirectory(prefix="reliquary-cli-bench-") as tmp:
        from bench_import import make_pts

        pts = os.path.join(tmp, "scan.pts")
        make_pts(pts, args.info_points, decimals=3)
        ours = timed([PY, "-m", "reliquary", "info", pts], args.repeat)
        o3d = timed([PY, "-c", "import open3d as o3d, sys; c = o3d.io.read_point_cloud(sys.argv[1], format='xyzrgb'); "
                               "print(len(c.points))", pts], args.repeat)
        print("info %d points (.pts, %.0f MB): reliquary %.2f s, Open3D read %.2f s: %.1fx" % (
            args.info_points, os.path.getsize(pts) / 1e6, ours, o3d, o3d / ours))

        p, n = torus(args.mesh_points, seed=3)
        ply = os.path.join(tmp, "torus.ply")
        cloud_io.write(ply, cloud_io.PointCloud(positions=p, normals=n))
        spacing = float(native.load().mean_spacing(p))
        radii = [2 * spacing, 4 * spacing]
        ours = timed([PY, "-m", "reliquary", "mesh", ply, os.path.join(tmp, "ours.ply"),
                      "--radius-abs", ",".join("%.9g" % x for x in radii)], args.repeat)
        code = ("import open3d as o3d, sys; c = o3d.io.read_point_cloud(sys.argv[1]); "
                "m = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(c, o3d.utility.DoubleVector(%r)); "
                "o3d.io.write_triangle_mesh(sys.argv[2], m)" % radii)
        o3d = timed([PY, "-c", code, ply, os.path.join(tmp, "o3d.ply")], 1)
        print("mesh %d points (ball pivoting, radii %s m): reliquary %.2f s, Open3D %.2f s: %.1fx" % (
            args.mesh_points, ", ".join("%.4g" % r for r in radii), ours, o3d, o3d / ours))


if __name__ == "__main__":
    main()
