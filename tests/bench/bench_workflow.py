"""Workflow II, measured: components (the paper's way) against meshing the whole cloud at once.

On the simulated chapel (ground truth known) three reconstructions of the same scan:
  ours     segment by the project's planes; per component `reconstruction.mesh_component`
           (normals -> Poisson-disk sampling -> ball pivoting), `fill_from_plane` (face auto,
           mode holes) on the wall-shelf components, `close_small_holes`, then `merge`; the
           remainder (vault, end walls) is meshed with the same settings.
  bpa      the whole cloud as one component: the same normals (PCA, k 16, oriented to the
           stations), the same Poisson-disk radius, the same ball radii (multiples of r).
  poisson  Open3D's screened Poisson (`create_from_point_cloud_poisson`) on the same sampled,
           oriented points, vertices below a low density quantile trimmed (as users do).
Scored by the native evaluator against truth.ply: F-score / precision / recall at each tau
(recall over the truth the scan saw), and on the wall surface of the wall-shelf parts alone
(stone and plaster of parts 3..7: the walls behind the shelves), seen (recall) and hidden
(unseen_covered: what a hole filler recovered). Each method runs in its own process (its peak
RSS is its own; see reliquary.measure).

    /usr/bin/python3 tests/bench/bench_workflow.py                      # committed 300 k sample
    /usr/bin/python3 tests/bench/bench_workflow.py --size 10m --scratch /work/scratch/bench
"""
import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "addon"))

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from reliquary.measure import StepMeter  # noqa: E402

WALL_PARTS = (3, 4, 5, 6, 7)    # wall-shelf-1..5 (docs/simulator.md)
WALL_MATERIALS = (0, 1)         # stone, plaster: the wall itself, not the boards, uprights, crania
METHODS = ("ours", "bpa", "poisson")
# Used when reconstruction.py is absent (its documented defaults) and for the Poisson input.
DEFAULTS = {"sampling": "poisson", "by": "radius", "size": 0.01, "count": 200000, "normals_k": 16,
            "radii": [2.0, 4.0], "min_component": 100}


# --- data ---------------------------------------------------------------------------------------

def dataset(args):
    """(scan.ply, truth.ply, project.json) for --size, simulated into --scratch when needed."""
    if args.size == "sample":
        d = os.path.join(ROOT, "assets", "chapel")
        return os.path.join(d, "scan.ply"), os.path.join(d, "truth.ply"), os.path.join(d, "project.json")
    n = {"10m": 10_000_000}.get(args.size) or int(float(args.size))
    d = os.path.join(os.path.abspath(args.scratch), "chapel_%dm" % round(n / 1e6) + (
        "" if args.seed == 1 else "_seed%d" % args.seed))
    scan, truth, project = (os.path.join(d, f) for f in ("scan.ply", "truth.ply", "project.json"))
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "addon"))
    if not os.path.exists(scan):
        print("simulating %d points into %s ..." % (n, d), flush=True)
        subprocess.run([sys.executable, "-m", "reliquary", "simulate", d, "--points", str(n), "--seed", str(args.seed),
                        "--no-pts", "--no-station-files"], check=True, env=env)
    if not os.path.exists(project):
        subprocess.run([sys.executable, os.path.join(ROOT, "assets", "chapel", "make_project.py"), scan, project],
                       check=True, env=env)
    return scan, truth, project


def mesh_variant(project, overrides, out):
    """A copy of the project at `out` whose components and remainder are meshed with `overrides`
    (mesh settings) on top of their own; returns its path."""
    with open(project) as f:
        data = json.load(f)
    for sc in data["scans"]:  # the copy lives elsewhere: its scans by absolute path
        sc["path"] = os.path.join(os.path.dirname(os.path.abspath(project)), sc["path"])
    for c in data["components"]:
        c["mesh"] = dict(c.get("mesh") or {}, **overrides)
    if data.get("remainder_mesh") is not False:
        data["remainder_mesh"] = dict(data.get("remainder_mesh") or {}, **overrides)
    with open(out + ".tmp", "w") as f:
        json.dump(data, f, indent=1)
    os.replace(out + ".tmp", out)
    return out


def ply_vertex_property(path, name):
    """One per-vertex property of a binary little-endian PLY (our reader keeps only `part`)."""
    types = {"float": "<f4", "double": "<f8", "uchar": "u1", "char": "i1", "int": "<i4", "uint": "<u4",
             "short": "<i2", "ushort": "<u2"}
    with open(path, "rb") as f:
        fields, count, in_vertex = [], 0, False
        while True:
            line = f.readline().decode("ascii").strip()
            if line.startswith("element"):
                in_vertex = line.split()[1] == "vertex"
                if in_vertex:
                    count = int(line.split()[2])
            elif line.startswith("property") and in_vertex:
                _, t, n = line.split()
                fields.append((n, types[t]))
            elif line == "end_header":
                break
        data = np.fromfile(f, dtype=np.dtype(fields), count=count)
    return np.asarray(data[name])


def submesh(vertices, faces, keep_vertex):
    """The faces whose three vertices are kept, with the vertices renumbered."""
    f = faces[keep_vertex[faces].all(axis=1)]
    used = np.unique(f)
    remap = np.full(len(vertices), -1, np.int64)
    remap[used] = np.arange(len(used))
    return np.ascontiguousarray(vertices[used]), remap[f].astype(np.int32)


# --- the three methods (each in a worker process) -------------------------------------------------

def stations_of(c):
    from reliquary.cloud import station_arrays

    return station_arrays(c)


def whole_cloud_sampled(c, meter, settings):
    """What mesh_component does before ball pivoting, on the whole cloud: normals on every point
    (PCA, oriented to the stations), then the Poisson-disk sample (same radius, same seed).
    Returns (positions, normals) of the sample; points with a degenerate (zero) normal dropped."""
    nat = native.load()
    st = stations_of(c)
    with meter.step("normals", points_in=len(c)):
        normals = nat.estimate_normals(c.positions, k=settings["normals_k"],
                                       station=None if st is None else st[0],
                                       station_positions=None if st is None else st[1],
                                       orientation="stations" if st is not None else "mst")
    with meter.step("sampling", points_in=len(c)) as s:
        idx = nat.poisson_disk_sample(c.positions, radius=settings["size"], seed=1)
        P, N = c.positions[idx], normals[idx]
        ok = np.abs(N).sum(axis=1) > 0
        P, N = np.ascontiguousarray(P[ok]), np.ascontiguousarray(N[ok])
        s["points_out"] = len(P)
    return P, N


def run_ours(c, project_path, meter, fill_input="scan", fill_visibility=True):
    from reliquary import pipeline
    from reliquary import project as project_io
    from reliquary import reconstruction as rc

    with meter.step("segment"):
        project = project_io.load(project_path)
        labels, names = project_io.segment_project(project, [c])
        matrix = np.asarray(project["scans"][0].get("matrix", np.eye(4)), dtype=np.float64)
        comps = pipeline.component_clouds([(c, matrix)], labels, len(names) - 1)
    specs = {comp["name"]: comp for comp in project["components"]}
    remainder_settings = project.get("remainder_mesh") or {}
    pieces, per_component, meshes, inserts = [], {}, [], []
    for name, cc in zip(names, comps):
        if len(cc) == 0:
            continue
        spec = specs.get(name, {})
        settings = spec.get("mesh") if name in specs else remainder_settings
        with meter.step("mesh " + name, points_in=len(cc)) as s:
            m = rc.mesh_component(cc, settings or None)
            s["faces"] = len(m.faces)
        own = [m]
        meshes.append(m)
        if name.startswith("wall-shelf"):
            with meter.step("fill " + name) as s:
                try:
                    # "sample": the plane fill sees the mesh's own points (the Poisson-disk sample),
                    # so its grid follows the mesh spacing, not the scan's (see docs/benchmarks.md)
                    source = cc if fill_input == "scan" else m.to_cloud()
                    # the stations that scanned the component: the sample has none of its own, and
                    # the visibility test (no insert hides scanned surface) needs them
                    f = rc.fill_from_plane(source, m, face="auto", mode="holes",
                                           stations=rc.station_positions(cc) if fill_visibility
                                           else np.zeros((0, 3), np.float32))
                    s["faces"] = len(f.faces)
                    s["fill"] = {k: f.report.get(k) for k in ("face", "stations", "trimmed_cells", "trimmed_area",
                                                             "reason", "face_verdicts", "plane_point", "plane_normal")}
                    if len(f.faces):
                        own.append(f)
                        inserts.append(f)
                except ValueError as exc:  # a plane that sees no points: say so, go on
                    s["skipped"] = str(exc)[:120]
        with meter.step("close " + name) as s:
            base = rc.merge(own) if len(own) > 1 else m
            ins = rc.close_small_holes(base, max_edges=60)
            s["faces"] = len(ins.faces)
        pieces.append(base)
        if len(ins.faces):
            pieces.append(ins)
            inserts.append(ins)
        per_component[name] = {"points": len(cc), "faces": int(sum(len(p.faces) for p in own) + len(ins.faces))}
    with meter.step("merge", pieces=len(pieces)) as s:
        model = rc.merge(pieces)
        s["faces"] = len(model.faces)
    # for the scores of meshing alone and of the inserts alone (concatenated, not welded)
    extra = {".meshes.ply": meshes, ".inserts.ply": inserts}
    return model.vertices, model.faces, {"components": per_component, "merge": model.report, "extra": extra}


def concatenated(meshes):
    V = np.concatenate([m.vertices for m in meshes])
    sizes = np.cumsum([0] + [len(m.vertices) for m in meshes[:-1]])
    F = np.concatenate([m.faces + o for m, o in zip(meshes, sizes)]).astype(np.int32)
    return V, F


def run_bpa(c, meter):
    try:
        from reliquary import reconstruction as rc
    except ImportError:
        rc = None
    if rc is not None:  # the very function the components use, on the whole cloud
        with meter.step("mesh whole cloud", points_in=len(c)) as s:
            m = rc.mesh_component(c, None)
            s["faces"] = len(m.faces)
        return m.vertices, m.faces, {"mesh": m.report, "via": "reconstruction.mesh_component"}
    P, N = whole_cloud_sampled(c, meter, DEFAULTS)  # the same steps, when reconstruction.py is absent
    with meter.step("ball pivoting", points_in=len(P)) as s:
        r = native.load().ball_pivoting(P, N, radii=DEFAULTS["radii"], min_component=DEFAULTS["min_component"])
        s["faces"] = len(r["faces"])
    return P, r["faces"], {"bpa": r["report"], "via": "native (reconstruction.py absent)"}


def run_poisson(c, meter, depth, trim):
    import open3d as o3d

    P, N = whole_cloud_sampled(c, meter, DEFAULTS)
    with meter.step("poisson depth %d" % depth, points_in=len(P)) as s:
        pc = o3d.geometry.PointCloud()
        pc.points = o3d.utility.Vector3dVector(P.astype(np.float64))
        pc.normals = o3d.utility.Vector3dVector(N.astype(np.float64))
        mesh, density = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pc, depth=depth)
        s["faces"] = len(mesh.triangles)
    with meter.step("density trim") as s:
        density = np.asarray(density)
        cut = float(np.quantile(density, trim))
        mesh.remove_vertices_by_mask(density < cut)
        V = np.asarray(mesh.vertices).astype(np.float32)
        F = np.asarray(mesh.triangles).astype(np.int32)
        s.update(quantile=trim, faces=len(F))
    return V, F, {"depth": depth, "trim_quantile": trim}


def worker(args):
    meter = StepMeter()
    with meter.step("read scan") as s:
        c = cloud_io.read(args.scan)
        s["points"] = len(c)
    if args.worker == "ours":
        V, F, info = run_ours(c, args.project, meter, args.fill_input, args.fill_visibility == "on")
    elif args.worker == "bpa":
        V, F, info = run_bpa(c, meter)
    else:
        V, F, info = run_poisson(c, meter, args.poisson_depth, args.poisson_trim)
    cloud_io.write(args.out, cloud_io.PointCloud(positions=np.ascontiguousarray(V, dtype=np.float32),
                                                 offset=c.offset, faces=np.ascontiguousarray(F, dtype=np.int32)))
    for suffix, meshes in info.pop("extra", {}).items():
        if meshes:
            V, F = concatenated(meshes)
            cloud_io.write(args.out + suffix, cloud_io.PointCloud(positions=V, offset=c.offset, faces=F))
    rep = meter.report()
    rep["info"] = info
    # the method's own time: everything but reading the scan (the same for all three)
    rep["method_time_s"] = round(sum(s["time_s"] for s in rep["steps"] if s["step"] != "read scan"), 3)
    with open(args.out + ".json", "w") as f:
        json.dump(rep, f, indent=1, default=lambda v: v.tolist() if hasattr(v, "tolist") else str(v))
    return 0


# --- driver ----------------------------------------------------------------------------------------

def evaluate_all(mesh_path, truth, walls, scan_pts, taus, samples, vis_radius):
    nat = native.load()
    m = cloud_io.read(mesh_path)
    V = (m.positions.astype(np.float64) + (m.offset - truth["offset"])).astype(np.float32)
    out = {}
    for tau in taus:
        r = nat.evaluate(V, m.faces, truth["V"], truth["F"], tau=tau, samples=samples, scan=scan_pts,
                         visibility_radius=vis_radius)
        out[tau] = {k: r[k] for k in ("precision", "recall", "fscore", "recall_all", "unseen_fraction",
                                      "unseen_covered", "chamfer")}
        topo = r["reconstruction"]
    w = nat.evaluate(V, m.faces, walls["V"], walls["F"], tau=taus[0], samples=samples, scan=scan_pts,
                     visibility_radius=vis_radius)
    return {"tau": out, "walls": {"seen_recall": w["recall"], "hidden_share": w["unseen_fraction"],
                                  "hidden_covered": w["unseen_covered"], "recall_all": w["recall_all"]},
            "faces": topo["triangles"], "boundary_edges": topo["boundary_edges"],
            "nonmanifold_edges": topo["nonmanifold_edges"], "components": topo["components"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--size", default="sample", help="sample (assets/chapel, 300 k), 10m, or a point count")
    ap.add_argument("--scratch", default="/work/scratch/reliquary_bench", help="where simulated chapels go")
    ap.add_argument("--methods", default=",".join(METHODS))
    ap.add_argument("--seed", type=int, default=1, help="scene and noise seed of a simulated chapel (not the sample)")
    ap.add_argument("--taus", default="0.01,0.005", help="metres; the first also scores the walls")
    ap.add_argument("--samples", type=int, default=None,
                    help="evaluator samples per surface (default 300 k for the sample, 1 M above)")
    ap.add_argument("--visibility-radius", type=float, default=None,
                    help="metres (default 0.03 for the 300 k sample, 0.01 above 5 M points)")
    ap.add_argument("--poisson-depth", type=int, default=None, help="default 9 (sample), 10 (larger)")
    ap.add_argument("--poisson-trim", type=float, default=0.01, help="density quantile trimmed")
    ap.add_argument("--fill-input", choices=("scan", "sample"), default="sample",
                    help="points given to fill_from_plane: the mesh's sampled points (default: the "
                         "fill then works at the mesh's spacing) or the component's scan points (at 10 M "
                         "the plane fill on scan points did not finish in 30 min; on the 300 k sample its "
                         "inserts are less precise, see docs/benchmarks.md)")
    ap.add_argument("--fill-visibility", choices=("on", "off"), default="on",
                    help="off: the plane fills get no stations, so no visibility test and the auto face is the "
                         "one with most points near (how this bench ran before issue 20)")
    ap.add_argument("--mesh", default="", help="JSON object of mesh settings applied to every component and the "
                    "remainder of the project (a copy of it is written beside the results), e.g. "
                    "'{\"size\": 0.01, \"radii\": [1, 2, 4]}'; its results go to a folder of their own")
    ap.add_argument("--tag", default="", help="name of that folder's variant (default: the --mesh text)")
    ap.add_argument("--keep", action="store_true", help="keep the meshes (in the scratch folder)")
    ap.add_argument("--reuse", default="", help="methods whose kept mesh of an earlier run (same size and "
                    "settings) is scored again instead of recomputed, e.g. poisson")
    ap.add_argument("--worker", choices=METHODS, help=argparse.SUPPRESS)
    ap.add_argument("--scan", help=argparse.SUPPRESS)
    ap.add_argument("--project", help=argparse.SUPPRESS)
    ap.add_argument("--out", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.poisson_depth is None:
        args.poisson_depth = 9 if args.size == "sample" else 10
    if args.worker:
        return worker(args)
    if args.samples is None:
        args.samples = 300_000 if args.size == "sample" else 1_000_000

    scan, truth_path, project = dataset(args)
    taus = [float(t) for t in args.taus.split(",")]
    methods = [m for m in args.methods.split(",") if m]
    out_dir = os.path.join(os.path.abspath(args.scratch), "workflow_%s" % args.size + (
        "" if args.seed == 1 else "_seed%d" % args.seed) + ("" if args.fill_visibility == "on" else "_novis"))
    if args.mesh:
        out_dir += "_" + "".join(ch if ch.isalnum() or ch in ".-" else "_" for ch in (args.tag or args.mesh)).strip("_")
    os.makedirs(out_dir, exist_ok=True)
    if args.mesh:
        project = mesh_variant(project, json.loads(args.mesh), os.path.join(out_dir, "project.json"))
    load = open("/proc/loadavg").read().split()[:3]
    print("uptime load before: %s" % " ".join(load), flush=True)

    results = {}
    reuse = [m for m in args.reuse.split(",") if m]
    for method in methods:
        mesh = os.path.join(out_dir, method + ".ply")
        key = dict(scan=scan, mesh=args.mesh, poisson_depth=args.poisson_depth, poisson_trim=args.poisson_trim,
                   fill_input=args.fill_input if method == "ours" else None,
                   fill_visibility=args.fill_visibility if method == "ours" else None)
        if method in reuse and os.path.exists(mesh) and os.path.exists(mesh + ".json"):
            rep = json.load(open(mesh + ".json"))
            if rep.get("key") == key:
                rep["reused"] = True
                results[method] = rep
                print("%s: reused %s (measured earlier: method %.1f s, peak %.0f MB)" % (
                    method, mesh, rep["method_time_s"], rep["peak_rss_mb"]), flush=True)
                continue
        t = time.perf_counter()
        r = subprocess.run([sys.executable, os.path.abspath(__file__), "--worker", method, "--scan", scan,
                            "--project", project, "--out", mesh, "--size", args.size,
                            "--poisson-depth", str(args.poisson_depth), "--poisson-trim", str(args.poisson_trim),
                            "--fill-input", args.fill_input, "--fill-visibility", args.fill_visibility],
                           capture_output=True, text=True)
        wall = time.perf_counter() - t
        if r.returncode:
            tail = (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]
            print("%s: failed: %s" % (method, tail), flush=True)
            results[method] = {"failed": tail}
            continue
        rep = json.load(open(mesh + ".json"))
        rep["process_wall_s"] = round(wall, 2)
        rep["key"] = key
        rep["load"] = [" ".join(load), open("/proc/loadavg").read().split()[:3]]
        with open(mesh + ".json", "w") as f:
            json.dump(rep, f, indent=1)
        results[method] = rep
        print("%s: %.1f s (method %.1f s), peak %.0f MB" % (method, wall, rep["method_time_s"], rep["peak_rss_mb"]),
              flush=True)
        print("  " + "\n  ".join("%-26s %8.2f s %8.2f cpu %8.0f MB peak" % (s["step"][:26], s["time_s"], s["cpu_s"],
                                                                           s["peak_rss_mb"]) for s in rep["steps"]),
              flush=True)
        for st in rep["steps"]:  # why each plane fill took its face (the visibility test)
            if st.get("fill"):
                fi = st["fill"]
                print("  %s: face %s, plane point %s normal %s; %s" % (
                    st["step"], fi["face"], np.round(fi["plane_point"], 3).tolist(),
                    np.round(fi["plane_normal"], 3).tolist(), fi["reason"] or "nothing trimmed"), flush=True)
                for k, v in enumerate(fi["face_verdicts"] or []):
                    print("    face %d: %s" % (k, v), flush=True)
    load_after = open("/proc/loadavg").read().split()[:3]

    # scoring (in this process, after the methods ran)
    t = cloud_io.read(truth_path)
    s = cloud_io.read(scan)
    scan_pts = (s.positions.astype(np.float64) + (s.offset - t.offset)).astype(np.float32)
    vis = args.visibility_radius or (0.03 if len(s) < 5_000_000 else 0.01)
    truth = {"V": t.positions, "F": t.faces, "offset": t.offset}
    keep = np.isin(t.labels["part"], WALL_PARTS) & np.isin(ply_vertex_property(truth_path, "material"), WALL_MATERIALS)
    wv, wf = submesh(t.positions, t.faces, keep)
    walls = {"V": wv, "F": wf}
    for method in methods:
        if "failed" in results[method]:
            continue
        t0 = time.perf_counter()
        results[method]["eval"] = evaluate_all(os.path.join(out_dir, method + ".ply"), truth, walls, scan_pts,
                                               taus, args.samples, vis)
        if method == "ours":  # meshing alone, and how much of the inserted surface lies on the truth
            p = os.path.join(out_dir, "ours.ply.meshes.ply")
            if os.path.exists(p):
                results["ours"]["eval_meshes"] = evaluate_all(p, truth, walls, scan_pts, taus, args.samples, vis)
            p = os.path.join(out_dir, "ours.ply.inserts.ply")
            if os.path.exists(p):
                m = cloud_io.read(p)
                V = (m.positions.astype(np.float64) + (m.offset - t.offset)).astype(np.float32)
                results["ours"]["inserts"] = {
                    "faces": len(m.faces), "area": float(native.load().mesh_topology(V, m.faces)["area"]),
                    "precision": {tau: native.load().evaluate(V, m.faces, truth["V"], truth["F"], tau=tau,
                                                              samples=args.samples // 4)["precision"]
                                  for tau in taus}}
        print("scored %s in %.1f s" % (method, time.perf_counter() - t0), flush=True)

    # the table
    head = ["method", "time s", "peak RSS MB", "faces"]
    head += ["F / P / R @ %g mm" % (1000 * tau) for tau in taus]
    head += ["walls seen: recall", "walls hidden: covered", "boundary edges", "non-manifold edges"]
    rows = []
    names = {"ours": "components (ours; fill from %s points%s)" % (
                 args.fill_input, "" if args.fill_visibility == "on" else ", no visibility test"), "bpa": "ball pivoting, whole cloud",
             "poisson": "Poisson depth %d, trim q%g" % (args.poisson_depth, args.poisson_trim)}
    cases = []
    for method in methods:
        cases.append((method, names[method], "eval"))
        if method == "ours" and "eval_meshes" in results.get("ours", {}):
            cases.append((method, "components, meshes only (no fills, not merged)", "eval_meshes"))
    for method, label, key in cases:
        r = results[method]
        if "failed" in r:
            rows.append([label, "failed: " + r["failed"][:60]] + [""] * (len(head) - 2))
            continue
        e = r[key]
        secs = r["method_time_s"] if key == "eval" else sum(
            st["time_s"] for st in r["steps"] if st["step"].startswith("mesh ") or st["step"] == "segment")
        row = [label, "%.1f" % secs, "%.0f" % r["peak_rss_mb"] if key == "eval" else "", "%d" % e["faces"]]
        row += ["%.4f / %.4f / %.4f" % (e["tau"][tau]["fscore"], e["tau"][tau]["precision"], e["tau"][tau]["recall"])
                for tau in taus]
        row += ["%.4f" % e["walls"]["seen_recall"],
                "%.4f (of %.1f%% hidden)" % (e["walls"]["hidden_covered"], 100 * e["walls"]["hidden_share"]),
                "%d" % e["boundary_edges"], "%d" % e["nonmanifold_edges"]]
        rows.append(row)
    print()
    print("chapel %s: %d scan points, truth %d triangles (walls of parts 3-7: %d), visibility radius %g m, "
          "%d evaluator samples; load %s before, %s after the methods" % (
              args.size, len(s), len(t.faces), len(wf), vis, args.samples, " ".join(load), " ".join(load_after)))
    print("| " + " | ".join(head) + " |")
    print("| " + " | ".join("---" for _ in head) + " |")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    if "inserts" in results.get("ours", {}):
        ins = results["ours"]["inserts"]
        print("ours: inserts (plane fills + closed holes) %d faces, %.2f m^2; precision of the inserted surface %s" % (
            ins["faces"], ins["area"], ", ".join("%.4f @ %g mm" % (p, 1000 * float(tau))
                                                  for tau, p in ins["precision"].items())))
    if "ours" in results and "bpa" in results and "eval" in results["ours"] and "eval" in results["bpa"]:
        a, b = results["ours"]["eval"], results["bpa"]["eval"]
        print("ours / whole-cloud BPA: F@%gmm %.4f vs %.4f; hidden walls covered %.4f vs %.4f; time %.2fx" % (
            1000 * taus[0], a["tau"][taus[0]]["fscore"], b["tau"][taus[0]]["fscore"], a["walls"]["hidden_covered"],
            b["walls"]["hidden_covered"], results["ours"]["method_time_s"] / max(results["bpa"]["method_time_s"], 1e-9)))
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump({str(k): v for k, v in results.items()}, f, indent=1, default=str)
    if not args.keep:
        for method in methods:
            for p in [os.path.join(out_dir, method + ".ply" + x) for x in ("", ".meshes.ply", ".inserts.ply")]:
                if os.path.exists(p) and method not in reuse:
                    os.remove(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
