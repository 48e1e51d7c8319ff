"""kNN benchmark: rq::PointIndex (nanoflann and Embree engines) against Open3D, k=16 for every
point of a shuffled scan-like cloud (queries = the cloud itself).

    /usr/bin/python3 tests/bench/bench_knn.py [--n 1000000] [--k 16] [--ten-million]

Open3D peers: the tensor NearestNeighborSearch (batched, multi-threaded C++, nanoflann inside)
and the legacy KDTreeFlann (one Python call per query, as its Python API allows; timed on a
sample of queries and scaled to all points). Ratios > 1 mean Reliquary is faster.
"""
import argparse

from _common import cached_cloud, fmt, run_case

OURS = """
import numpy as np
from reliquary import _native
P = np.load(%(path)r)['P']
t0 = time.perf_counter(); ix = _native.PointIndex(P, backend=%(backend)r); t1 = time.perf_counter()
I, D = ix.knn(P, %(k)d); t2 = time.perf_counter()
np.save('/tmp/reliquary_bench_knn_%(backend)s.npy', D)
result = {'build': t1 - t0, 'query': t2 - t1, 'seconds': t2 - t0}
"""

O3D_TENSOR = """
import numpy as np, open3d as o3d
P = np.load(%(path)r)['P']
t0 = time.perf_counter()
nns = o3d.core.nns.NearestNeighborSearch(o3d.core.Tensor(P))
nns.knn_index(); t1 = time.perf_counter()
I, D2 = nns.knn_search(o3d.core.Tensor(P), %(k)d); t2 = time.perf_counter()
np.save('/tmp/reliquary_bench_knn_o3d.npy', np.sqrt(D2.numpy()))
result = {'build': t1 - t0, 'query': t2 - t1, 'seconds': t2 - t0}
"""

O3D_LEGACY = """
import numpy as np, open3d as o3d
P = np.load(%(path)r)['P']
t0 = time.perf_counter()
pc = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P.astype(np.float64)))
tree = o3d.geometry.KDTreeFlann(pc); t1 = time.perf_counter()
sample = %(sample)d
for i in range(sample):
    tree.search_knn_vector_3d(pc.points[i], %(k)d)
t2 = time.perf_counter()
q = (t2 - t1) * len(P) / sample
result = {'build': t1 - t0, 'query': q, 'seconds': (t1 - t0) + q}
"""


def bench(n, k):
    import numpy as np
    path = cached_cloud(n)
    params = dict(path=path, k=k, sample=min(n, 100000))
    rows = {}
    for backend in ("nanoflann", "embree"):
        rows["reliquary " + backend] = run_case(OURS % dict(params, backend=backend))
    rows["open3d NearestNeighborSearch"] = run_case(O3D_TENSOR % params)
    rows["open3d KDTreeFlann (python loop)"] = run_case(O3D_LEGACY % params)
    print("\n%d points, k=%d (queries: every point)" % (n, k))
    print("  %-34s %10s %10s %10s %8s" % ("method", "build", "query", "total", "RSS GB"))
    for name, r in rows.items():
        if r["status"] == "ok":
            print("  %-34s %9.2fs %9.2fs %9.2fs %8.2f" % (name, r["build"], r["query"], r["seconds"], r["max_rss_gb"]))
        else:
            print("  %-34s %s" % (name, r["status"]))
    try:
        ref = np.load("/tmp/reliquary_bench_knn_o3d.npy")
        for backend in ("nanoflann", "embree"):
            d = np.load("/tmp/reliquary_bench_knn_%s.npy" % backend)
            print("  max |distance - open3d| %s: %.2e" % (backend, np.abs(d - ref).max()))
    except OSError:
        pass
    for ours in ("reliquary nanoflann", "reliquary embree"):
        for peer in ("open3d NearestNeighborSearch", "open3d KDTreeFlann (python loop)"):
            a, b = rows[ours], rows[peer]
            if a["status"] == "ok" and b["status"] == "ok":
                print("  ratio %s / %s (total time): %.2fx faster" % (peer, ours, b["seconds"] / a["seconds"]))
    a, b = rows["reliquary nanoflann"], rows["reliquary embree"]
    if a["status"] == "ok" and b["status"] == "ok":
        print("  embree / nanoflann query time: %.2f" % (b["query"] / a["query"]))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1000000)
    ap.add_argument("--k", type=int, default=16)
    ap.add_argument("--ten-million", action="store_true", help="also run 10 M points")
    a = ap.parse_args()
    bench(a.n, a.k)
    if a.ten_million:
        bench(10000000, a.k)


if __name__ == "__main__":
    main()
