#!/usr/bin/python3
"""Where a chapel mesh loses its F-score: precision and recall per truth part and material.

  /usr/bin/python3 tests/bench/poisson_regions.py CHAPEL_DIR MESH.ply [MESH.ply ...] [--tau 0.01,0.005]

CHAPEL_DIR holds a simulated chapel's truth.ply and scan.ply (`reliquary simulate`). Recall: truth
samples the scan saw (a scan point within the visibility radius, as bench_workflow) within tau of
the mesh, grouped by the truth triangle's part and material. Precision: mesh samples within tau of
the truth, grouped by the part / material of the nearest truth triangle. Also per part the share of
the mesh's samples (where its area goes) and of its misses. Prints one table per mesh.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
import bench_workflow as W  # noqa: E402,F401  (puts addon/ on the path)

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402

PARTS = ["roof", "entrance", "ground", "wall-1", "wall-2", "wall-3", "wall-4", "wall-5", "box-1", "box-2"]
MATERIALS = ["stone", "plaster", "floor", "wood", "bone", "entr-stone"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("chapel")
    ap.add_argument("meshes", nargs="+")
    ap.add_argument("--tau", default="0.01,0.005")
    ap.add_argument("--samples", type=int, default=1000000)
    ap.add_argument("--visibility-radius", type=float, default=0.01)
    args = ap.parse_args()
    taus = [float(t) for t in args.tau.split(",")]
    nat = native.load()
    truth_path = os.path.join(args.chapel, "truth.ply")
    t = cloud_io.read(truth_path)
    TV = np.ascontiguousarray(t.positions, dtype=np.float32)
    TF = np.ascontiguousarray(t.faces, dtype=np.int32)
    part_v = t.labels["part"]
    mat_v = W.ply_vertex_property(truth_path, "material")
    tri_part, tri_mat = part_v[TF[:, 0]], mat_v[TF[:, 0]]
    s = nat.sample_surface(TV, TF, args.samples, seed=1)
    TS, ts_tri = s["points"], s["triangles"]
    scan = cloud_io.read(os.path.join(args.chapel, "scan.ply"))
    SP = (scan.positions.astype(np.float64) + (scan.offset - t.offset)).astype(np.float32)
    idx = nat.PointIndex(SP)
    _, d = idx.nearest(TS)
    visible = d <= args.visibility_radius
    del idx, SP, scan
    truth_index = nat.MeshIndex(TV, TF)
    for path in args.meshes:
        m = cloud_io.read(path)
        V = np.ascontiguousarray(m.positions.astype(np.float64) + (m.offset - t.offset), dtype=np.float32)
        F = np.ascontiguousarray(m.faces, dtype=np.int32)
        mi = nat.MeshIndex(V, F)
        d_truth = mi.closest_points(TS)["distances"]  # truth samples -> mesh
        del mi
        ms = nat.sample_surface(V, F, args.samples, seed=2)["points"]
        c = truth_index.closest_points(ms)
        d_mesh, near_tri = c["distances"], c["triangles"]
        mp, mm = tri_part[near_tri], tri_mat[near_tri]
        tp, tm = tri_part[ts_tri], tri_mat[ts_tri]
        print("\n%s: %d faces" % (path, len(F)))
        for tau in taus:
            P = float(np.mean(d_mesh <= tau))
            R = float(np.mean(d_truth[visible] <= tau))
            print("tau %g mm: precision %.4f recall %.4f F %.4f" % (1000 * tau, P, R, 2 * P * R / max(P + R, 1e-12)))
            print("  %-11s %8s %8s %8s %8s %8s %8s" % ("group", "P", "R", "mesh%", "miss_P%", "truth%", "miss_R%"))
            nmiss_p = max(int(np.sum(d_mesh > tau)), 1)
            nmiss_r = max(int(np.sum(d_truth[visible] > tau)), 1)
            for label, names, g_mesh, g_truth in (("part", PARTS, mp, tp), ("material", MATERIALS, mm, tm)):
                for k, name in enumerate(names):
                    a = g_mesh == k
                    b = (g_truth == k) & visible
                    if not a.any() and not b.any():
                        continue
                    print("  %-11s %8.4f %8.4f %8.2f %8.2f %8.2f %8.2f" % (
                        name, np.mean(d_mesh[a] <= tau) if a.any() else float("nan"),
                        np.mean(d_truth[b] <= tau) if b.any() else float("nan"), 100 * a.mean(),
                        100 * np.sum(d_mesh[a] > tau) / nmiss_p, 100 * b.sum() / visible.sum(),
                        100 * np.sum(d_truth[b] > tau) / nmiss_r))
                print("  " + "-" * 60)
        # how far the misses are: precision misses by distance band
        for lo, hi in ((0.005, 0.01), (0.01, 0.02), (0.02, 0.05), (0.05, 0.2), (0.2, np.inf)):
            print("  mesh samples at %g-%g m from the truth: %.4f; visible truth at that distance from the mesh: %.4f" % (
                lo, hi, np.mean((d_mesh > lo) & (d_mesh <= hi)), np.mean((d_truth[visible] > lo) & (d_truth[visible] <= hi))))


if __name__ == "__main__":
    main()
