"""Normal estimation with orientation: Reliquary against Open3D on a shuffled scan-like cloud
(a room's six faces plus 40 spheres), k=16.

    /usr/bin/python3 tests/bench/bench_normals.py [--n 1000000] [--ten-million] [--timeout 900]

Cases (each in its own process: time, peak RSS):
  mst     ours: estimate_normals(orientation="mst")   Open3D: estimate_normals(KNN 16) +
          orient_normals_consistent_tangent_plane(16)
  toward  ours: estimate_normals(toward=c)            Open3D: estimate_normals(KNN 16) +
          orient_normals_towards_camera_location(c)
Quality: "consistent" = share of points whose normal agrees in sign with the true outward normal,
taking the majority sign per connected part (room, each sphere), so a flipped part still counts
as consistent; "outward" = share agreeing with the outward truth as is.
Ratios > 1 mean Reliquary is faster.
"""
import argparse

from _common import cached_cloud, run_case

QUALITY = """
T = data['normals']; L = data['label']
dots = (N * T).sum(1)
agree = dots > 0
cons = 0
for c in np.unique(L):
    m = L == c
    f = agree[m].mean()
    cons += max(f, 1 - f) * m.sum()
result['consistent'] = float(cons / len(L))
result['outward'] = float(agree.mean())
"""

OURS = """
import numpy as np
from reliquary import _native
data = np.load(%(path)r); P = data['P']
t0 = time.perf_counter()
if %(case)r == 'mst':
    N = _native.estimate_normals(P, k=16, orientation='mst')
else:
    N = _native.estimate_normals(P, k=16, toward=np.array([5.0, 3.0, 2.0], np.float32))
t1 = time.perf_counter()
result = {'seconds': t1 - t0}
""" + QUALITY

OPEN3D = """
import numpy as np, open3d as o3d
data = np.load(%(path)r); P = data['P']
t0 = time.perf_counter()
pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P.astype(np.float64)))
pc.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
t1 = time.perf_counter()
if %(case)r == 'mst':
    pc.orient_normals_consistent_tangent_plane(16)
else:
    pc.orient_normals_towards_camera_location(np.array([5.0, 3.0, 2.0]))
t2 = time.perf_counter()
N = np.asarray(pc.normals)
result = {'seconds': t2 - t0, 'estimate': t1 - t0, 'orient': t2 - t1}
""" + QUALITY


def bench(n, timeout, memory_gb):
    path = cached_cloud(n)
    print("\n%d points, k=16" % n)
    for case in ("toward", "mst"):
        ours = run_case(OURS % dict(path=path, case=case), timeout=timeout, memory_limit_gb=memory_gb)
        peer = run_case(OPEN3D % dict(path=path, case=case), timeout=timeout, memory_limit_gb=memory_gb)
        for name, r in (("reliquary", ours), ("open3d", peer)):
            if r["status"] == "ok":
                extra = "  (estimate %.2f s + orient %.2f s)" % (r["estimate"], r["orient"]) if "orient" in r else ""
                print("  %-7s %-10s %8.2f s  RSS %5.2f GB  consistent %.4f  outward %.4f%s" % (
                    case, name, r["seconds"], r["max_rss_gb"], r["consistent"], r["outward"], extra))
            else:
                print("  %-7s %-10s %s" % (case, name, r["status"]))
        if ours["status"] == "ok" and peer["status"] == "ok":
            print("  %-7s ratio open3d / reliquary: %.2fx faster, %.2fx less memory" % (
                case, peer["seconds"] / ours["seconds"], peer["max_rss_gb"] / ours["max_rss_gb"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1000000)
    ap.add_argument("--ten-million", action="store_true", help="also run 10 M points")
    ap.add_argument("--timeout", type=int, default=900, help="seconds per case (default 900)")
    ap.add_argument("--memory-gb", type=float, default=16.0, help="address-space limit per case")
    a = ap.parse_args()
    bench(a.n, a.timeout, a.memory_gb)
    if a.ten_million:
        bench(10000000, a.timeout, a.memory_gb)


if __name__ == "__main__":
    main()
