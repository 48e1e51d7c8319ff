"""MeshIndex (Embree) against Open3D's RaycastingScene on the chapel truth mesh.

    PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_mesh_index.py [--rays N] [--queries N]

Generates the default chapel (about 0.46 M triangles), casts N scan-like rays from the 17
stations and answers closest-point queries near the surface, with both libraries in one run.
"""
import argparse
import sys
import time

import numpy as np

sys.path.insert(0, "addon")
from reliquary import native  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rays", type=int, default=2000000)
    ap.add_argument("--queries", type=int, default=500000)
    a = ap.parse_args()
    m = native.load()
    scene = m.generate_chapel()
    V, F = scene["vertices"], scene["faces"]
    rng = np.random.default_rng(1)
    st = scene["default_stations"].astype(np.float32)
    # Scan-like rays: a station each, sorted by direction so neighbouring rays are coherent.
    k = rng.integers(0, len(st), a.rays)
    az = rng.uniform(0, 2 * np.pi, a.rays)
    el = rng.uniform(-np.pi / 4, np.pi / 2, a.rays)
    order = np.lexsort((el, az, k))
    k, az, el = k[order], az[order], el[order]
    O = st[k]
    D = np.stack([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)], 1).astype(np.float32)
    Q = (m.sample_surface(V, F, a.queries, 2)["points"] +
         rng.normal(0, 0.02, (a.queries, 3))).astype(np.float32)

    t = time.perf_counter(); index = m.MeshIndex(V, F); t_build = time.perf_counter() - t
    t = time.perf_counter(); ours = index.ray_cast(O, D); t_rays = time.perf_counter() - t
    t = time.perf_counter(); ourc = index.closest_points(Q); t_cp = time.perf_counter() - t

    import open3d as o3d
    t = time.perf_counter()
    rs = o3d.t.geometry.RaycastingScene()
    rs.add_triangles(o3d.core.Tensor(V), o3d.core.Tensor(F.astype(np.uint32)))
    rays = o3d.core.Tensor(np.hstack([O, D]))
    o_build = time.perf_counter() - t
    t = time.perf_counter(); theirs = rs.cast_rays(rays); o_rays = time.perf_counter() - t
    t = time.perf_counter(); theirc = rs.compute_closest_points(o3d.core.Tensor(Q)); o_cp = time.perf_counter() - t

    # Sanity check of the peer: one ray straight onto one triangle.
    tiny = o3d.t.geometry.RaycastingScene()
    tiny.add_triangles(o3d.core.Tensor(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], np.float32)),
                       o3d.core.Tensor(np.array([[0, 1, 2]], np.uint32)))
    peer_ok = np.isfinite(tiny.cast_rays(o3d.core.Tensor(
        np.array([[0.2, 0.2, 1, 0, 0, -1]], np.float32)))["t_hit"].numpy()[0])
    if not peer_ok:
        print("warning: open3d %s cast_rays misses a ray straight onto a triangle here; its ray "
              "timing is not a valid comparison" % o3d.__version__)
    th = theirs["t_hit"].numpy()
    agree = np.mean(np.isclose(np.where(np.isinf(th), -1, th),
                               np.where(np.isinf(ours["distances"]), -1, ours["distances"]), atol=1e-4))
    dq = np.linalg.norm(theirc["points"].numpy() - Q, axis=1)
    cp_err = np.max(np.abs(dq - ourc["distances"]))
    print("triangles %d, rays %d, queries %d" % (len(F), a.rays, a.queries))
    print("build          ours %.3f s   open3d %.3f s" % (t_build, o_build))
    print("ray cast       ours %.3f s (%.1f Mrays/s)   open3d %.3f s   ratio %.2fx   agree %.4f" % (
        t_rays, a.rays / t_rays / 1e6, o_rays, o_rays / t_rays, agree))
    print("closest point  ours %.3f s   open3d %.3f s   ratio %.2fx   max |d diff| %.2e m" % (
        t_cp, o_cp, o_cp / t_cp, cp_err))


if __name__ == "__main__":
    main()
