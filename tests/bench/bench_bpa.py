"""Ball pivoting: Reliquary vs Open3D's create_from_point_cloud_ball_pivoting, same radii, same run.

Input: N points sampled uniformly (by area) on a torus (R = 1, r = 0.35) with analytic normals,
or (--scene wall) a noisy TLS-like wall with uneven density and mixed pixels.
Prints times, the ratio, and non-manifold / boundary edges of both meshes.

    /usr/bin/python3 tests/bench/bench_bpa.py [--points 1000000] [--radii 2,4] [--scene torus|wall]
                                              [--skip-open3d]
"""
import argparse
import os
import sys
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "addon"))
from reliquary import native  # noqa: E402
from _common import torus  # noqa: E402


def noisy_wall(n, seed=1):
    """A TLS-like wall (y = 0, 8 m x 3 m) seen from (0, -2, 1.5): density varying about 30x along
    x, 5 mm range noise, 2% mixed pixels 5-50 cm behind the wall along the beam; normals -y."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0, 1, n)
    x = np.sign(rng.uniform(-1, 1, n)) * (u ** 2) * 4
    P = np.stack([x, np.zeros(n), rng.uniform(0, 3, n)], 1)
    d = P - np.array([0, -2, 1.5])
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    P += d * rng.normal(0, 0.005, (n, 1))
    mix = rng.uniform(0, 1, n) < 0.02
    P[mix] += d[mix] * rng.uniform(0.05, 0.5, (mix.sum(), 1))
    return P.astype(np.float32), np.tile(np.float32([0, -1, 0]), (n, 1))


def edge_counts(faces):
    """(non-manifold edges, boundary edges, edges with inconsistent orientation)."""
    f = np.asarray(faces, dtype=np.int64)
    if len(f) == 0:
        return 0, 0, 0
    a = f.reshape(-1)
    b = f[:, [1, 2, 0]].reshape(-1)
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    key = lo * (int(f.max()) + 1) + hi
    _, counts = np.unique(key, return_counts=True)
    dkey = a * (int(f.max()) + 1) + b
    _, dcounts = np.unique(dkey, return_counts=True)
    return int((counts > 2).sum()), int((counts == 1).sum()), int((dcounts > 1).sum())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=1_000_000)
    ap.add_argument("--radii", default="2,4", help="multiples of the mean spacing r")
    ap.add_argument("--scene", choices=("torus", "wall"), default="torus")
    ap.add_argument("--skip-open3d", action="store_true")
    args = ap.parse_args()
    mult = [float(x) for x in args.radii.split(",")]
    P, N = (torus if args.scene == "torus" else noisy_wall)(args.points)
    nat = native.load()

    t, c = time.perf_counter(), time.process_time()
    ours = nat.ball_pivoting(P, N, radii=mult)
    t_ours, c_ours = time.perf_counter() - t, time.process_time() - c
    rep = ours["report"]
    radii = rep["radii"]
    nm, bd, inc = edge_counts(ours["faces"])
    print("points %d, mean spacing r = %.6g, radii %s (= %s r)" % (len(P), rep["mean_spacing"],
                                                                  ", ".join("%.6g" % x for x in radii), args.radii))
    print("reliquary: %.2f s (cpu %.2f s), %d faces, %d non-manifold edges, %d boundary edges, %d inconsistent edges, "
          "%d blocks, faces per pass %s" % (t_ours, c_ours, len(ours["faces"]), nm, bd, inc, rep["blocks"],
                                           rep["faces_per_pass"]))
    if args.skip_open3d:
        return
    import open3d as o3d
    pc = o3d.geometry.PointCloud()
    pc.points = o3d.utility.Vector3dVector(P.astype(np.float64))
    pc.normals = o3d.utility.Vector3dVector(N.astype(np.float64))
    t, c = time.perf_counter(), time.process_time()
    mesh = o3d.geometry.TriangleMesh.create_from_point_cloud_ball_pivoting(
        pc, o3d.utility.DoubleVector(radii))
    t_o3d, c_o3d = time.perf_counter() - t, time.process_time() - c
    tri = np.asarray(mesh.triangles)
    nm3, bd3, inc3 = edge_counts(tri)
    print("open3d:    %.2f s (cpu %.2f s), %d faces, %d non-manifold edges, %d boundary edges, "
          "%d inconsistent edges" % (t_o3d, c_o3d, len(tri), nm3, bd3, inc3))
    print("ratio open3d / reliquary: %.1fx wall, %.1fx cpu time (load average %.1f on %d cores)" % (
        t_o3d / t_ours, c_o3d / c_ours, os.getloadavg()[0], os.cpu_count()))


if __name__ == "__main__":
    main()
