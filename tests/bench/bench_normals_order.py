"""Normals before or after the Poisson-disk sampling, in mesh_component: cost and mesh quality.

mesh_component estimates PCA normals on every point of the component, then samples. On a dense
scan most of the pipeline's time goes there (docs/benchmarks.md, 60 M points). This measures,
on components of a simulated chapel, the alternative: sample first, normals on the sample
(same k, same station orientation), then the same ball pivoting; each mesh is scored against
the component's own truth part (F-score at tau, visible truth).

    /usr/bin/python3 tests/bench/bench_normals_order.py SCAN.ply TRUTH.ply PROJECT.json \
        [--components wall-shelf-1,ground] [--tau 0.005]
"""
import argparse
import os
import sys
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native, pipeline  # noqa: E402
from reliquary import project as project_io  # noqa: E402
from reliquary.cloud import station_arrays  # noqa: E402
from reliquary.settings import MeshSettings  # noqa: E402
S = MeshSettings().to_dict()

PART_IDS = {"roof": 0, "entrance": 1, "ground": 2, "wall-shelf-1": 3, "wall-shelf-2": 4, "wall-shelf-3": 5,
            "wall-shelf-4": 6, "wall-shelf-5": 7, "box-1": 8, "box-2": 9}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scan")
    ap.add_argument("truth")
    ap.add_argument("project")
    ap.add_argument("--components", default="wall-shelf-1,ground")
    ap.add_argument("--tau", type=float, default=0.005)
    ap.add_argument("--visibility-radius", type=float, default=0.01)
    args = ap.parse_args()
    nat = native.load()
    print("load", " ".join(open("/proc/loadavg").read().split()[:3]))
    c = cloud_io.read(args.scan)
    project = project_io.load(args.project)
    labels, names = project_io.segment_project(project, [c])
    comps = pipeline.component_clouds([(c, np.eye(4))], labels, len(names) - 1)
    t = cloud_io.read(args.truth)
    print("| component | points | sampled | normals on | normals s | BPA s | faces | F / P / R @ %g mm |" % (1000 * args.tau))
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for name in [n for n in args.components.split(",") if n]:
        cc = comps[names.index(name)]
        keep = t.labels["part"] == PART_IDS[name]
        f = t.faces[keep[t.faces].all(axis=1)]
        used = np.unique(f)
        remap = np.full(len(t.positions), -1, np.int64)
        remap[used] = np.arange(len(used))
        TV, TF = np.ascontiguousarray(t.positions[used]), remap[f].astype(np.int32)
        st = station_arrays(cc)
        idx = nat.poisson_disk_sample(cc.positions, radius=S["size"], seed=1)
        P = np.ascontiguousarray(cc.positions[idx])
        scan_pts = (cc.positions.astype(np.float64) + (cc.offset - t.offset)).astype(np.float32)
        for where in ("all points", "sample"):
            t0 = time.perf_counter()
            if where == "all points":
                N = nat.estimate_normals(cc.positions, k=S["normals_k"], station=st[0], station_positions=st[1],
                                         orientation="stations")[idx]
            else:
                N = nat.estimate_normals(P, k=S["normals_k"], station=np.ascontiguousarray(st[0][idx]),
                                         station_positions=st[1], orientation="stations")
            tn = time.perf_counter() - t0
            t0 = time.perf_counter()
            r = nat.ball_pivoting(P, np.ascontiguousarray(N), radii=S["radii"], min_component=S["min_component"])
            tb = time.perf_counter() - t0
            V = (P.astype(np.float64) + (cc.offset - t.offset)).astype(np.float32)
            e = nat.evaluate(V, r["faces"], TV, TF, tau=args.tau, samples=300000, scan=scan_pts,
                             visibility_radius=args.visibility_radius)
            print("| %s | %d | %d | %s | %.1f | %.1f | %d | %.4f / %.4f / %.4f |" % (
                name, len(cc), len(P), where, tn, tb, len(r["faces"]), e["fscore"], e["precision"], e["recall"]),
                flush=True)
    print("load", " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
