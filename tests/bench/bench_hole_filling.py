"""Hole filling on a simulated wall-and-shelf component (paper section 3.4, Figs. 9, 11).

Simulates the charnel chapel, takes component wall-shelf-2 (north wall behind shelves of
crania), meshes it (voxel 1 cm, station-oriented normals, ball pivoting), fills the wall behind
the shelves from the bounding plane, and scores before/after with the evaluator:
  recall of the true *wall* (stone, behind the shelves) within tau, precision of the whole mesh
  against the component's truth, the 95th percentile of the gap between the insert's boundary and
  the original mesh (rigid only vs after CSRBF; all of it, and the rim: where scan data lies
  within 2 spacings), and the inserted colour against the true wall
  colour (diffusion vs the paper's nearest-point colour). The voxel centroids are smoothed first
  (robust MLS, as the mesh setting `smooth`) unless --no-smooth. Peer: Open3D has no bounding-plane
  fill; its nearest comparable step is not run here (see docs/benchmarks.md).

  /usr/bin/python3 tests/bench/bench_hole_filling.py [--points 3000000] [--tau 0.01] [--no-smooth] [--out DIR]
"""
import argparse
import json
import os
import time

import numpy as np

import _common  # noqa: E402,F401  (puts the add-on on sys.path)
from _common import simulated_part  # noqa: E402
from reliquary.pipeline import rotation_about  # noqa: E402

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from reliquary.settings import MeshSettings  # noqa: E402

WALL_PART = 4        # wall-shelf-2
STONE, PLASTER = 0, 1


def boundary_vertices(F):
    e = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    u, c = np.unique(e, axis=0, return_counts=True)
    return np.unique(u[c == 1])


def error_colours(d):
    """Distance to the truth as colour: grey < 2.5 mm, yellow < 5 mm, orange < 10 mm, red beyond."""
    return _common.error_colours(d, (0.0025, 0.005, 0.01), below=(190, 190, 190))


def icp_peer(rq, P):
    """ICP of the component cloud moved by 2 deg / 3 cm back onto itself: ours vs Open3D."""
    import open3d as o3d

    M = np.eye(4)
    M[:3, :3] = rotation_about([0.3, 0.5, 0.8], np.radians(2.0))
    M[:3, 3] = (0.03, -0.02, 0.01)
    Minv = np.linalg.inv(M)
    S = (P.astype(np.float64) @ Minv[:3, :3].T + Minv[:3, 3]).astype(np.float32)

    def err(T):
        dR = T[:3, :3] @ M[:3, :3].T
        return (float(np.degrees(np.arccos(np.clip((np.trace(dR) - 1) / 2, -1, 1)))),
                float(np.linalg.norm(T[:3, 3] - M[:3, 3])))

    out = {}
    for method in ("point_to_point", "point_to_plane"):
        t = time.perf_counter()
        r = rq.icp(S, P, None, method=method, max_iterations=100, max_distance=0.1)
        ours = time.perf_counter() - t
        src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(S.astype(np.float64)))
        tgt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(P.astype(np.float64)))
        t = time.perf_counter()
        if method == "point_to_plane":
            tgt.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
            est = o3d.pipelines.registration.TransformationEstimationPointToPlane()
        else:
            est = o3d.pipelines.registration.TransformationEstimationPointToPoint()
        o = o3d.pipelines.registration.registration_icp(
            src, tgt, 0.1, np.eye(4), est, o3d.pipelines.registration.ICPConvergenceCriteria(
                relative_fitness=1e-9, relative_rmse=1e-9, max_iteration=100))
        theirs = time.perf_counter() - t
        out[method] = {"ours_s": ours, "open3d_s": theirs, "ratio": theirs / ours,
                       "ours_err_deg_m": err(np.asarray(r["transform"])), "ours_iterations": r["iterations"],
                       "open3d_err_deg_m": err(np.asarray(o.transformation))}
        print("icp", method, json.dumps(out[method]))
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--points", type=int, default=3000000)
    ap.add_argument("--tau", type=float, default=0.01)
    ap.add_argument("--voxel", type=float, default=0.01)
    ap.add_argument("--out", default="/tmp/reliquary_bench_holes")
    ap.add_argument("--samples", type=int, default=400000)
    ap.add_argument("--smooth", action=argparse.BooleanOptionalAction, default=True,
                    help="project the voxel centroids onto the scan's robust MLS surface before meshing, "
                         "as reconstruction's mesh setting smooth (default on; --no-smooth: the raw centroids)")
    args = ap.parse_args()
    rq = native.load()
    os.makedirs(args.out, exist_ok=True)
    sp = simulated_part(rq, args.out, WALL_PART, points=args.points)
    print("simulate %.1f s" % sp["sim_seconds"])
    scan, truth, TV, sel, P_full, stations = (sp[k] for k in ("scan", "truth", "TV", "sel", "P", "stations"))
    origin = scan.offset
    fpart, fmat = truth["face_part"], truth["face_material"]
    comp_f = truth["faces"][fpart == WALL_PART]
    wall_f = truth["faces"][(fpart == WALL_PART) & ((fmat == STONE) | (fmat == PLASTER))]

    t = time.perf_counter()
    N_full = rq.estimate_normals(P_full, k=16, station=scan.station[sel], station_positions=stations,
                                 orientation="stations")
    d = rq.voxel_downsample(P_full, args.voxel, colors=scan.colors[sel], normals=N_full)
    P, C, N = d["positions"], d["colors"], d["normals"]
    if args.smooth:
        P = rq.mls_project(P_full, P, max_radius=MeshSettings.default("smooth_radius"))["positions"]
    bp = rq.ball_pivoting(P, N)
    F = bp["faces"]
    print("component: %d scan points -> %d after voxel %.3f m; ball pivoting %d faces (%.1f s, r = %.4f m)" % (
        len(P_full), len(P), args.voxel, len(F), time.perf_counter() - t, bp["report"]["mean_spacing"]))

    def score(V, Fm):
        prec = rq.evaluate(V, Fm, TV, comp_f, tau=args.tau, samples=args.samples)["precision"]
        rec = rq.evaluate(V, Fm, TV, wall_f, tau=args.tau, samples=args.samples)["recall"]
        return prec, rec

    res = {"points": args.points, "tau": args.tau, "component_points": int(len(P_full)),
           "mesh_vertices": int(len(P)), "mesh_faces": int(len(F))}
    res["before"] = score(P, F)
    holes = rq.find_holes(P, F, max_small_edges=60)
    res["holes"] = {k: sum(1 for h in holes if h["kind"] == k) for k in ("small", "planar", "curved", "outer")}

    runs = {}
    def area(V, Fm):
        V = V.astype(np.float64)
        return float(0.5 * np.linalg.norm(np.cross(V[Fm[:, 1]] - V[Fm[:, 0]], V[Fm[:, 2]] - V[Fm[:, 0]]), axis=1).sum())

    mesh_area = area(P, F)
    scan_index = rq.PointIndex(P_full)
    spacing = float(bp["report"]["mean_spacing"])
    for name, kw in (("holes_rigid", dict(mode="holes", csrbf=False)),
                     ("holes", dict(mode="holes", csrbf=True)),
                     # as before the rim-only CSRBF and the hull clipping: every insert vertex near
                     # the mesh pulls (support 6 spacings), cells kept whole at the raw hull
                     ("holes_all_vertices_unclipped", dict(mode="holes", csrbf=True, csrbf_rim_only=False,
                                                           hull_margin=0.0)),
                     ("hull", dict(mode="hull", csrbf=False))):
        t = time.perf_counter()
        r = rq.planar_fill(P, C, P, F, **kw)
        secs = time.perf_counter() - t
        iv, if_ = r["vertices"], r["faces"]
        V2 = np.concatenate([P, iv]).astype(np.float32)
        F2 = np.concatenate([F, if_ + len(P)]).astype(np.int32)
        prec, rec = score(V2, F2)
        # the insert alone, and the union's precision if the insert were exact (the mesh's own
        # imprecision bounds what any insert can reach)
        ins_prec = rq.evaluate(iv, if_, TV, comp_f, tau=args.tau, samples=args.samples)["precision"]
        ins_area = area(iv, if_)
        ceiling = (mesh_area * res["before"][0] + ins_area) / (mesh_area + ins_area)
        b = boundary_vertices(if_)
        gap = rq.MeshIndex(P, F).closest_points(iv[b])["distances"]
        # the rim: boundary vertices with scan data within 2 spacings (a seam to close); the rest
        # is the insert's outline where nothing was scanned (the wall's foot behind the lowest
        # shelf, its top under the vault), with no original surface to meet
        rim = scan_index.nearest(iv[b])[1] < 2 * spacing
        runs[name] = {"seconds": secs, "face": r["face"], "face_counts": r["face_counts"],
                      "plane_normal": list(map(float, r["plane_normal"])), "inserted_faces": int(len(if_)),
                      "precision": prec, "recall": rec, "insert_precision": ins_prec, "insert_area": ins_area,
                      "mesh_area": mesh_area, "precision_if_insert_exact": ceiling,
                      "hull_margin": r["hull_margin"], "gap_p95": float(np.percentile(gap, 95)),
                      "rim_gap_p95": float(np.percentile(gap[rim], 95)), "rim_share": float(rim.mean()),
                      "gap_max": float(gap.max()), "csrbf_constraints": r["csrbf_constraints"],
                      "diffused_vertices": r["diffused_vertices"]}
        if name in ("holes", "holes_all_vertices_unclipped"):  # the insert coloured by its error
            err = rq.MeshIndex(TV, comp_f).closest_points(iv)["distances"]
            cloud_io.write(os.path.join(args.out, "error_%s.ply" % name),
                           cloud_io.PointCloud(positions=iv, faces=if_, colors=error_colours(err)))
        if name == "holes":
            keep = r
            np.save(os.path.join(args.out, "insert_v.npy"), iv)
            cloud_io.write(os.path.join(args.out, "filled.ply"),
                           cloud_io.PointCloud(positions=V2, offset=origin, faces=F2,
                                               colors=np.concatenate([C, r["colors"]])))
            cloud_io.write(os.path.join(args.out, "before.ply"),
                           cloud_io.PointCloud(positions=P, offset=origin, faces=F, colors=C))
            # the wall slab only (faces within 6 cm of the plane), for pictures head-on
            n, p0 = np.asarray(r["plane_normal"]), np.asarray(r["plane_point"])
            for tag, (VV, FF, CC) in (("before", (P, F, C)), ("filled", (V2, F2, np.concatenate([C, r["colors"]])))):
                near = np.abs((VV.astype(np.float64) - p0) @ n) < 0.06
                FS = FF[near[FF].all(axis=1)]
                cloud_io.write(os.path.join(args.out, "%s_wall.ply" % tag),
                               cloud_io.PointCloud(positions=VV, faces=FS, colors=CC))
        print(name, json.dumps(runs[name]))
    res["runs"] = runs

    # Colour of the insert against the true wall colour at the same place (inside the hole:
    # vertices farther than 3 cm from any scan point).
    iv, ic = keep["vertices"], keep["colors"].astype(float)
    far = rq.PointIndex(P).nearest(iv)[1] > 0.03
    cp = rq.MeshIndex(TV, wall_f).closest_points(iv[far])
    tri = wall_f[cp["triangles"]]
    w = cp["barycentrics"]
    tc = truth["colors"].astype(float)
    true_col = (tc[tri[:, 0]] * w[:, :1] + tc[tri[:, 1]] * w[:, 1:2] + tc[tri[:, 2]] * w[:, 2:3])
    # the paper's colour: the nearest projected point (the plane's points within 3 spacings)
    n = np.asarray(keep["plane_normal"])
    onplane = np.abs((P - np.asarray(keep["plane_point"], np.float32)) @ n) < 3 * bp["report"]["mean_spacing"]
    nearest = rq.PointIndex(P[onplane]).nearest(iv[far])[0]
    paper_col = C[onplane][nearest].astype(float)
    # the floor: seen wall points' scan colour against the true colour where they lie (the
    # simulated scanner shades colour by incidence and range, so even seen colour differs)
    sw = P[onplane]
    cs = rq.MeshIndex(TV, wall_f).closest_points(sw)
    ok = cs["distances"] < 0.01
    st = wall_f[cs["triangles"][ok]]
    sb = cs["barycentrics"][ok]
    seen_true = tc[st[:, 0]] * sb[:, :1] + tc[st[:, 1]] * sb[:, 1:2] + tc[st[:, 2]] * sb[:, 2:3]
    res["colour_seen_wall_mae"] = float(np.abs(C[onplane][ok].astype(float) - seen_true).mean())
    res["colour"] = {"vertices_in_hole": int(far.sum()),
                     "diffused_mae": float(np.abs(ic[far] - true_col).mean()),
                     "nearest_point_mae": float(np.abs(paper_col - true_col).mean()),
                     "true_mean": true_col.mean(axis=0).tolist(), "diffused_mean": ic[far].mean(axis=0).tolist(),
                     "true_std": float(true_col.std(axis=0).mean())}
    res["icp_vs_open3d"] = icp_peer(rq, P)
    print(json.dumps(res, indent=1))
    with open(os.path.join(args.out, "result.json"), "w") as f:
        json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
