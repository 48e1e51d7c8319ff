"""Curved-hole patch (paper section 3.4, Fig. 10) on the simulated chapel's vault.

Uses the committed sample (assets/chapel: 300 k points, 17 stations, seed 1). A 2 x 2.5 m piece
of the barrel vault (roof part, z > 3 m) is meshed (station-oriented normals, ball pivoting);
a hole of radius 0.2 m is cut at (4.2, 2.25) near the crown. The patch is what a user makes in
Blender: duplicate the mesh 0.3 m around a spot 0.75 m along the vault's axis, fill its small
holes, move it over the hole, and leave it off by a few centimetres and degrees. `fit_patch`
(trimmed ICP + CSRBF) then registers it; the evaluator scores it against the truth's roof:
  gap      95th percentile of the distance of the patch's rim (its outer boundary loop) to the
           holed mesh
  precision of the patch against the true roof, recall of the true roof inside the hole by
           mesh + patch, and their F-score, at tau
Peer: Open3D's point-to-plane ICP (registration_icp) of the patch's vertices to the holed mesh's
vertices, the same rejection distance (rigid only: Open3D has no CSRBF).

  /usr/bin/python3 tests/bench/bench_patch_fill.py [--placements 8] [--out DIR]
"""
import argparse
import json
import os
import time

import numpy as np

import _common  # noqa: F401  (puts the add-on on sys.path)

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from reliquary.pipeline import rotation_about  # noqa: E402

ASSETS = os.path.join(_common.SOURCE_DIR, "assets", "chapel")
HOLE_C = np.array([4.2, 2.25])
COPY_SHIFT = 0.75      # along the vault's axis (x)
R_HOLE, R_PATCH = 0.2, 0.3


def vault_scene(rq):
    """Holed vault mesh, the copied patch (small holes closed) before placement, truth faces."""
    s = cloud_io.read(os.path.join(ASSETS, "scan.ply"))
    tr = cloud_io.read(os.path.join(ASSETS, "truth.ply"))
    P = s.positions
    box = (s.labels["part"] == 0) & (P[:, 2] > 3.0) & (P[:, 0] > 3.6) & (P[:, 0] < 5.6) & \
          (P[:, 1] > 1.0) & (P[:, 1] < 3.5)
    V = P[box]
    st = np.array([x["position"] for x in s.stations], np.float32) - s.offset.astype(np.float32)
    N = rq.estimate_normals(V, k=16, station=s.station[box], station_positions=st, orientation="stations")
    bp = rq.ball_pivoting(V, N)
    F = bp["faces"]
    cen = V[F].mean(axis=1)
    MF = F[np.linalg.norm(cen[:, :2] - HOLE_C, axis=1) >= R_HOLE]
    pf = F[np.linalg.norm(cen[:, :2] - (HOLE_C + [COPY_SHIFT, 0]), axis=1) < R_PATCH]
    used = np.unique(pf)
    remap = -np.ones(len(V), np.int64)
    remap[used] = np.arange(len(used))
    PV = V[used] - np.array([COPY_SHIFT, 0, 0], np.float32)
    ch = rq.close_holes(PV, remap[pf].astype(np.int32), max_edges=60)  # Blender: Fill Holes
    PV, PF = ch["vertices"].astype(np.float32), ch["faces"].astype(np.int32)
    TV = (tr.positions.astype(np.float64) + tr.offset - s.offset).astype(np.float32)
    TF = tr.faces
    tpart = tr.labels["part"][TF[:, 0]]
    tcen = TV[TF].mean(axis=1)
    roof_f = TF[tpart == 0]
    hole_f = TF[(tpart == 0) & (tcen[:, 2] > 3.0) & (np.linalg.norm(tcen[:, :2] - HOLE_C, axis=1) < R_HOLE)]
    rim = max(rq.find_holes(PV, PF), key=lambda h: h["edges"])["loop"]
    return dict(V=V, MF=MF, PV=PV, PF=PF, TV=TV, roof_f=roof_f, hole_f=hole_f, rim=rim,
                mesh_faces=len(F), spacing=bp["report"]["mean_spacing"], closed=ch["closed"])


def error_colours(d):
    """Distance to the truth as colour: green < 5 mm, yellow < 10 mm, orange < 20 mm, red beyond."""
    return _common.error_colours(d, (0.005, 0.01, 0.02), below=(60, 170, 80))


def place(PV, deg, axis, offset):
    """The user's rough placement: a rotation about the patch's centre and an offset."""
    c = PV.mean(axis=0)
    return ((PV - c) @ rotation_about(axis, np.radians(deg)).T + c + np.asarray(offset)).astype(np.float32)


def score(rq, sc, PVx, tau, samples=100000):
    g = rq.MeshIndex(sc["V"], sc["MF"]).closest_points(PVx[sc["rim"]])["distances"]
    prec = rq.evaluate(PVx, sc["PF"], sc["TV"], sc["roof_f"], tau=tau, samples=samples)["precision"]
    VV = np.concatenate([sc["V"], PVx]).astype(np.float32)
    FF = np.concatenate([sc["MF"], sc["PF"] + len(sc["V"])]).astype(np.int32)
    rec = rq.evaluate(VV, FF, sc["TV"], sc["hole_f"], tau=tau, samples=samples)["recall"]
    return {"gap_p95": float(np.percentile(g, 95)), "precision": prec, "recall": rec,
            "fscore": 2 * prec * rec / max(prec + rec, 1e-12)}


def open3d_icp(sc, PVx, max_distance):
    import open3d as o3d

    src = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(PVx.astype(np.float64)))
    used = np.unique(sc["MF"])
    tgt = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(sc["V"][used].astype(np.float64)))
    t = time.perf_counter()
    tgt.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(16))
    r = o3d.pipelines.registration.registration_icp(
        src, tgt, max_distance, np.eye(4), o3d.pipelines.registration.TransformationEstimationPointToPlane(),
        o3d.pipelines.registration.ICPConvergenceCriteria(max_iteration=50))
    secs = time.perf_counter() - t
    T = np.asarray(r.transformation)
    return (PVx.astype(np.float64) @ T[:3, :3].T + T[:3, 3]).astype(np.float32), secs


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--placements", type=int, default=8)
    ap.add_argument("--out", default="/tmp/reliquary_bench_patch")
    args = ap.parse_args()
    rq = native.load()
    os.makedirs(args.out, exist_ok=True)
    t = time.perf_counter()
    sc = vault_scene(rq)
    print("vault piece: %d points, %d faces (r = %.4f m), %d after the hole; patch %d vertices, %d faces "
          "(%d small holes closed), rim %d vertices; truth faces in the hole %d; %.1f s" % (
              len(sc["V"]), sc["mesh_faces"], sc["spacing"], len(sc["MF"]), len(sc["PV"]), len(sc["PF"]),
              sc["closed"], len(sc["rim"]), len(sc["hole_f"]), time.perf_counter() - t))
    base = {tau: rq.evaluate(sc["V"], sc["MF"], sc["TV"], sc["hole_f"], tau=tau, samples=100000)["recall"]
            for tau in (0.005, 0.01)}
    mesh_prec = {tau: rq.evaluate(sc["V"], sc["MF"], sc["TV"], sc["roof_f"], tau=tau, samples=100000)["precision"]
                 for tau in (0.005, 0.01)}
    print("holed mesh: recall in the hole", base, "precision of the mesh itself", mesh_prec)
    rng = np.random.default_rng(7)
    rows = []
    for k in range(args.placements):
        deg = rng.uniform(2, 5)
        axis = rng.normal(size=3)
        off = rng.normal(size=3)
        off *= rng.uniform(0.02, 0.05) / np.linalg.norm(off)
        PVx = place(sc["PV"], deg, axis, off)
        row = {"deg": deg, "offset_m": float(np.linalg.norm(off))}
        t = time.perf_counter()
        rigid = rq.fit_patch(PVx, sc["PF"], sc["V"], sc["MF"], deform=False)
        full = rq.fit_patch(PVx, sc["PF"], sc["V"], sc["MF"])
        row["fit_s"] = time.perf_counter() - t
        no_rim = rq.fit_patch(PVx, sc["PF"], sc["V"], sc["MF"], reject_rim=False)
        o3d_v, row["open3d_s"] = open3d_icp(sc, PVx, 0.1)
        row["constraints"] = full["constraints"]
        for name, VV in (("placed", PVx), ("open3d_icp", o3d_v), ("icp", rigid["vertices"]),
                         ("icp_csrbf", full["vertices"]), ("no_rim_rejection", no_rim["vertices"])):
            row[name] = {tau: score(rq, sc, VV, tau) for tau in (0.005, 0.01)}
        rows.append(row)
        print(k, json.dumps({n: ({str(t): {a: round(b, 4) for a, b in v.items()} for t, v in row[n].items()}
                                 if isinstance(row[n], dict) else round(row[n], 4)) for n in row}))
        if k == 0:  # pictures: the holed mesh with the placed and the fitted patch
            for tag, VV in (("placed", PVx), ("fitted", full["vertices"])):
                V2 = np.concatenate([sc["V"], VV]).astype(np.float32)
                F2 = np.concatenate([sc["MF"], sc["PF"] + len(sc["V"])]).astype(np.int32)
                F2 = F2[np.linalg.norm(V2[F2].mean(axis=1)[:, :2] - HOLE_C, axis=1) < 0.45]  # near the hole
                err = rq.MeshIndex(sc["TV"], sc["roof_f"]).closest_points(VV)["distances"]
                C2 = np.concatenate([np.full((len(sc["V"]), 3), 120, np.uint8), error_colours(err)])
                keep = np.unique(F2)  # drop the vertices far from the hole (framing of the picture)
                remap = -np.ones(len(V2), np.int64)
                remap[keep] = np.arange(len(keep))
                cloud_io.write(os.path.join(args.out, "vault_%s.ply" % tag),
                               cloud_io.PointCloud(positions=V2[keep], faces=remap[F2].astype(np.int32), colors=C2[keep]))
    summary = {}
    for name in ("placed", "open3d_icp", "icp", "icp_csrbf", "no_rim_rejection"):
        summary[name] = {str(tau): {m: float(np.mean([r[name][tau][m] for r in rows]))
                                    for m in ("gap_p95", "precision", "recall", "fscore")}
                         for tau in (0.005, 0.01)}
        summary[name]["gap_p95_max_mm"] = 1e3 * max(r[name][0.01]["gap_p95"] for r in rows)
    summary["fit_s_mean"] = float(np.mean([r["fit_s"] for r in rows]))
    summary["open3d_s_mean"] = float(np.mean([r["open3d_s"] for r in rows]))
    summary["holed_mesh_recall"] = base
    summary["holed_mesh_precision"] = mesh_prec
    print(json.dumps(summary, indent=1))
    with open(os.path.join(args.out, "result.json"), "w") as f:
        json.dump({"summary": summary, "placements": [{k: (v if not isinstance(v, dict) else
                                                           {str(t): x for t, x in v.items()})
                                                       for k, v in r.items()} for r in rows]}, f, indent=1)


if __name__ == "__main__":
    main()
