"""What each part of the robust MLS smoothing does, on the hole-filling component.

The simulated chapel's wall-shelf-2 (3 M returns, as bench_hole_filling.py), voxel 1 cm, then
each variant of `mls_project` on the voxel centroids against the component's scan points, ball
pivoting, and the precision at tau over 400 000 samples of the mesh, split by the true material
nearest each sample (stone wall, boards, crania).

    PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_mls_variants.py [--tau 0.005]
"""
import argparse
import json
import time

import numpy as np

import _common  # noqa: E402,F401  (puts the add-on on sys.path)
from _common import simulated_part  # noqa: E402

from reliquary import native  # noqa: E402

WALL_PART = 4
MATERIALS = {0: "stone wall", 3: "boards", 4: "crania"}
VARIANTS = [("none", None),
            ("plane (degree 1), robust", {"degree": 1}),
            ("quadric, not robust", {"robust_iterations": 0}),
            ("quadric, robust, no radius limit", {}),
            ("quadric, robust, within 4 cm (default)", {"max_radius": 0.04}),
            ("quadric, robust, within 3 cm", {"max_radius": 0.03}),
            ("quadric, robust, k 16, within 4 cm", {"k": 16, "max_radius": 0.04})]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tau", type=float, default=0.005)
    ap.add_argument("--out", default="/tmp/reliquary_bench_holes")
    args = ap.parse_args()
    rq = native.load()
    sp = simulated_part(rq, args.out, WALL_PART)
    scan, truth, TV, sel, P_full, stations = (sp[k] for k in ("scan", "truth", "TV", "sel", "P", "stations"))
    part = truth["face_part"] == WALL_PART
    comp_f, comp_mat = truth["faces"][part], truth["face_material"][part]
    N_full = rq.estimate_normals(P_full, k=16, station=scan.station[sel], station_positions=stations,
                                 orientation="stations")
    d = rq.voxel_downsample(P_full, 0.01, normals=N_full)
    P0, N = d["positions"], d["normals"]
    truth_index = rq.MeshIndex(TV, comp_f)
    rows = []
    for name, kw in VARIANTS:
        t = time.perf_counter()
        P = P0 if kw is None else rq.mls_project(P_full, P0, **kw)["positions"]
        secs = time.perf_counter() - t
        F = rq.ball_pivoting(P, N)["faces"]
        s = rq.sample_surface(P, F, 400000, 1)
        cp = truth_index.closest_points(s["points"])
        good = cp["distances"] <= args.tau
        mat = comp_mat[cp["triangles"]]
        row = {"variant": name, "precision": float(good.mean()), "seconds": secs if kw is not None else None,
               "faces": int(len(F))}
        row.update({MATERIALS[m]: float(good[mat == m].mean()) for m in MATERIALS if (mat == m).any()})
        rows.append(row)
        print(json.dumps(row), flush=True)
    print("| smoothing (tau %g m) | precision | %s | time |" % (args.tau, " | ".join(MATERIALS.values())))
    print("| --- | --- | %s--- |" % ("--- | " * len(MATERIALS)))
    for r in rows:
        print("| %s | %.3f | %s | %s |" % (r["variant"], r["precision"],
                                          " | ".join("%.3f" % r.get(m, float("nan")) for m in MATERIALS.values()),
                                          "–" if r["seconds"] is None else "%.1f s" % r["seconds"]))


if __name__ == "__main__":
    main()
