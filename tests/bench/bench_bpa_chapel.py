"""Ball pivoting on the simulated chapel scan: Reliquary vs Open3D, F-score against the truth.

Normals by `python3 -m reliquary normals` (PCA, oriented towards the stations); both BPAs get the
same points, normals and absolute radii; both meshes are scored by `python3 -m reliquary evaluate`.

    /usr/bin/python3 tests/bench/bench_bpa_chapel.py [--radii 2,4] [--tau 0.01]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "addon"))
from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from bench_bpa import edge_counts  # noqa: E402


def cli(*args):
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))
    r = subprocess.run([sys.executable, "-m", "reliquary", *map(str, args)], capture_output=True,
                       text=True, env=env)
    if r.returncode:
        raise SystemExit(r.stderr)
    return r.stdout


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--scan", default=os.path.join(ROOT, "assets", "chapel", "scan.ply"))
    ap.add_argument("--truth", default=os.path.join(ROOT, "assets", "chapel", "truth.ply"))
    ap.add_argument("--radii", default="2,4")
    ap.add_argument("--tau", type=float, default=0.01)
    args = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="bpa_chapel_")
    with_normals = os.path.join(tmp, "normals.ply")
    cli("normals", args.scan, with_normals)
    c = cloud_io.read(with_normals)
    mult = [float(x) for x in args.radii.split(",")]

    t = time.perf_counter()
    ours = native.load().ball_pivoting(c.positions, c.normals, radii=mult)
    t_ours = time.perf_counter() - t
    radii = ours["report"]["radii"]

    import open3d as o3d
    pc = o3d.geometry.PointCloud()
    pc.points = o3d.utility.Vector3dVector(c.positions.astype(np.float64))
    pc.normals = o3d.utility.Vector3dVector(c.normals.astype(np.float64))
    t = time.perf_counter()
    mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(pc, o3d.utility.DoubleVector(radii))
    t_o3d = time.perf_counter() - t
    theirs = np.asarray(mesh.triangles).astype(np.int32)

    print("chapel scan: %d points, r = %.4g m, radii %s m" % (
        len(c), ours["report"]["mean_spacing"], ", ".join("%.4g" % x for x in radii)))
    for name, faces, secs in (("reliquary", ours["faces"], t_ours), ("open3d", theirs, t_o3d)):
        path = os.path.join(tmp, name + ".ply")
        cloud_io.write(path, cloud_io.PointCloud(positions=c.positions, offset=c.offset, faces=faces))
        ev = json.loads(cli("evaluate", path, "--reference", args.truth, "--tau", args.tau,
                            "--visible", args.scan, "--json"))
        nm, bd, inc = edge_counts(faces)
        print("%-9s %7.2f s  %7d faces  F-score %.4f (precision %.4f, recall %.4f) at tau %g m; "
              "non-manifold edges %d, boundary edges %d, inconsistent edges %d" % (
                  name, secs, len(faces), ev["fscore"], ev["precision"], ev["recall"], args.tau,
                  nm, bd, inc))
    print("ratio open3d / reliquary: %.1fx" % (t_o3d / t_ours))


if __name__ == "__main__":
    main()
