#!/usr/bin/python3
"""Screened Poisson: ours (`reliquary mesh --method poisson`) against Open3D's
create_from_point_cloud_poisson, in the same run, at the same depth, on the same oriented points.

Each side is a whole process a user would run: start Python, read the oriented points (.ply),
reconstruct, write the mesh (.ply). Reported per side: wall time of the process, the method's own
time inside it, peak memory (ru_maxrss of the process), F-score against the analytic surface at two
tolerances, boundary and non-manifold edges (native mesh_topology).

  /usr/bin/python3 tests/bench/bench_poisson.py                       # 1 M noisy torus, depth 9
  /usr/bin/python3 tests/bench/bench_poisson.py --points 200000 --depth 8   # quicker
  /usr/bin/python3 tests/bench/bench_poisson.py --chapel DIR --depth 10 --trim 0.01
      # DIR from `reliquary simulate DIR --points 10000000 --seed 1` (scan.ply, truth.ply): the
      # oriented points are bench_workflow's Poisson input (PCA normals to the stations, 1 cm
      # Poisson-disk sample), both sides trimmed at the same density quantile, scored like
      # bench_workflow (F over the truth the scan saw, hidden walls covered); ours trims by the
      # quantile of the density at the input points unless --ours-trim-by says otherwise

The torus: R = 1 m, r = 0.35 m, area-uniform samples, Gaussian noise along the normal (default
2 mm), exact normals; seed fixed. Both sides run untrimmed (the torus is closed).
"""
import argparse
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(__file__))
from _common import SOURCE_DIR, run_case, torus  # noqa: E402

from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402

R_MAJOR, R_MINOR = 1.0, 0.35


def noisy_torus(n, noise, seed=0):
    return torus(n, seed=seed, R=R_MAJOR, r=R_MINOR, noise=noise)


def torus_mesh(nu=3000, nv=1000):
    """The analytic torus as a fine closed grid mesh (the reference of the F-score)."""
    a = np.linspace(0, 2 * np.pi, nu, endpoint=False)
    b = np.linspace(0, 2 * np.pi, nv, endpoint=False)
    A, B = np.meshgrid(a, b, indexing="ij")
    V = np.stack([(R_MAJOR + R_MINOR * np.cos(B)) * np.cos(A), (R_MAJOR + R_MINOR * np.cos(B)) * np.sin(A),
                  R_MINOR * np.sin(B)], axis=-1).reshape(-1, 3).astype(np.float32)
    i, j = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    v00 = i * nv + j
    v10 = ((i + 1) % nu) * nv + j
    v01 = i * nv + (j + 1) % nv
    v11 = ((i + 1) % nu) * nv + (j + 1) % nv
    F = np.concatenate([np.stack([v00, v10, v11], -1).reshape(-1, 3), np.stack([v00, v11, v01], -1).reshape(-1, 3)])
    return V, F.astype(np.int32)


OURS = """
from reliquary.cli import main
t = time.perf_counter()
rc = main(["mesh", %(inp)r, %(out)r, "--method", "poisson", "--depth", "%(depth)d", "--trim", "%(trim)r",
           "--trim-by", %(trim_by)r])
result = dict(rc=rc, method_seconds=time.perf_counter() - t)
ru = resource.getrusage(resource.RUSAGE_SELF)
result["cpu_seconds"] = ru.ru_utime + ru.ru_stime
"""

OPEN3D = """
import numpy as np
import open3d as o3d
t = time.perf_counter()
pc = o3d.io.read_point_cloud(%(inp)r)
assert pc.has_normals() and len(pc.points) > 0
t1 = time.perf_counter()
mesh, density = o3d.geometry.TriangleMesh.create_from_point_cloud_poisson(pc, depth=%(depth)d)
if %(trim)r > 0:
    density = np.asarray(density)
    mesh.remove_vertices_by_mask(density < float(np.quantile(density, %(trim)r)))
t2 = time.perf_counter()
o3d.io.write_triangle_mesh(%(out)r, mesh)
result = dict(rc=0, method_seconds=time.perf_counter() - t, poisson_seconds=t2 - t1)
ru = resource.getrusage(resource.RUSAGE_SELF)
result["cpu_seconds"] = ru.ru_utime + ru.ru_stime
"""


def timed_case(code):
    import time

    t = time.perf_counter()
    r = run_case(code)
    r["seconds"] = time.perf_counter() - t
    return r


def score(path, TV, TF, taus):
    nat = native.load()
    m = cloud_io.read(path)
    V = np.ascontiguousarray(m.positions + m.offset.astype(np.float32), dtype=np.float32)
    F = np.ascontiguousarray(m.faces, dtype=np.int32)
    topo = nat.mesh_topology(V, F)
    out = dict(vertices=len(V), faces=len(F), boundary_edges=int(topo["boundary_edges"]),
               nonmanifold_edges=int(topo["nonmanifold_edges"]))
    for tau in taus:
        e = nat.evaluate(V, F, TV, TF, tau=tau, samples=1000000, seed=1)
        out["f@%g" % tau] = float(e["fscore"])
        out["p@%g" % tau] = float(e["precision"])
        out["r@%g" % tau] = float(e["recall"])
        out["chamfer"] = float(e["chamfer"])
    return out


def chapel_input(directory, work):
    """bench_workflow's Poisson input for a simulated chapel, written once as an oriented .ply."""
    import bench_workflow as W
    from reliquary.measure import StepMeter

    path = os.path.join(work, "chapel_oriented_sample.ply")
    if not os.path.exists(path):
        c = cloud_io.read(os.path.join(directory, "scan.ply"))
        P, N = W.whole_cloud_sampled(c, StepMeter(), W.DEFAULTS)
        cloud_io.write(path, cloud_io.PointCloud(positions=P, normals=N, offset=c.offset))
    return path


def chapel_scores(directory, taus):
    """A scorer of mesh files like bench_workflow's (truth the scan saw; hidden walls covered)."""
    import bench_workflow as W

    truth_path = os.path.join(directory, "truth.ply")
    t = cloud_io.read(truth_path)
    s = cloud_io.read(os.path.join(directory, "scan.ply"))
    scan_pts = (s.positions.astype(np.float64) + (s.offset - t.offset)).astype(np.float32)
    vis = 0.03 if len(s) < 5_000_000 else 0.01
    truth = {"V": t.positions, "F": t.faces, "offset": t.offset}
    keep = np.isin(t.labels["part"], W.WALL_PARTS) & np.isin(W.ply_vertex_property(truth_path, "material"),
                                                            W.WALL_MATERIALS)
    wv, wf = W.submesh(t.positions, t.faces, keep)
    walls = {"V": wv, "F": wf}

    def score_mesh(path):
        e = W.evaluate_all(path, truth, walls, scan_pts, taus, 1000000, vis)
        out = dict(faces=e["faces"], boundary_edges=e["boundary_edges"], nonmanifold_edges=e["nonmanifold_edges"],
                   hidden_walls_covered=e["walls"]["hidden_covered"])
        for tau in taus:
            out["f@%g" % tau] = e["tau"][tau]["fscore"]
            out["p@%g" % tau] = e["tau"][tau]["precision"]
            out["r@%g" % tau] = e["tau"][tau]["recall"]
        out["chamfer"] = e["tau"][taus[0]]["chamfer"]
        return out
    return score_mesh


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1000000)
    ap.add_argument("--depth", type=int, default=9)
    ap.add_argument("--noise", type=float, default=0.002, help="normal noise sigma, metres")
    ap.add_argument("--tau", default="0.005,0.0025", help="F-score tolerances, metres")
    ap.add_argument("--keep", default=None, help="folder to keep the input and both meshes in")
    ap.add_argument("--chapel", default=None, help="a simulated chapel folder (scan.ply, truth.ply) instead "
                                                   "of the torus")
    ap.add_argument("--trim", type=float, default=0.0, help="density quantile trimmed on both sides")
    ap.add_argument("--ours-trim-by", default="points",
                    help="comma-separated: ours runs once per rule of `mesh --trim-by` (vertices: the quantile "
                         "of the mesh's vertex densities, as Open3D's side; points: of the density at the input "
                         "points), e.g. vertices,points")
    args = ap.parse_args()
    work = args.keep or tempfile.mkdtemp(prefix="bench_poisson_")
    os.makedirs(work, exist_ok=True)
    if args.chapel:
        if args.tau == ap.get_default("tau"):
            args.tau = "0.01,0.005"
        taus = [float(t) for t in args.tau.split(",")]
        inp = chapel_input(args.chapel, work)
        score_mesh = chapel_scores(args.chapel, taus)
        print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
        print("chapel %s: %d oriented sampled points, depth %d, trim %g; nproc %d" % (
            args.chapel, len(cloud_io.read(inp)), args.depth, args.trim, os.cpu_count()))
    else:
        taus = [float(t) for t in args.tau.split(",")]
        inp = os.path.join(work, "torus_%d.ply" % args.points)
        P, N = noisy_torus(args.points, args.noise)
        cloud_io.write(inp, cloud_io.PointCloud(positions=P, normals=N))
        TV, TF = torus_mesh()
        score_mesh = lambda path: score(path, TV, TF, taus)  # noqa: E731
        print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())
        print("%d points on a torus (R %g, r %g), noise %g m, depth %d, trim %g; nproc %d" % (
            args.points, R_MAJOR, R_MINOR, args.noise, args.depth, args.trim, os.cpu_count()))
    rows = {}
    rules = [b for b in args.ours_trim_by.split(",") if b] if args.trim > 0 else ["vertices"]
    cases = [("ours" if len(rules) == 1 else "ours-" + b, OURS, b) for b in rules] + [("open3d", OPEN3D, "")]
    for name, code, trim_by in cases:
        out = os.path.join(work, "%s_d%d.ply" % (name, args.depth))
        r = timed_case(code % dict(inp=inp, out=out, depth=args.depth, trim=args.trim, trim_by=trim_by))
        if r.get("status") != "ok" or r.get("rc"):
            print("%s: %s" % (name, r.get("status"), ))
            continue
        r.update(score_mesh(out))
        rows[name] = r
        print("%-14s process %.2f s (method %.2f s, CPU %.2f s), peak %.2f GB, %d faces, F %s, chamfer %.3g mm, "
              "%d boundary / %d non-manifold edges" % (
                  name, r["seconds"], r["method_seconds"], r["cpu_seconds"], r["max_rss_gb"], r["faces"],
                  " ".join("%.4f@%gmm" % (r["f@%g" % t], 1000 * t) for t in taus), 1000 * r["chamfer"],
                  r["boundary_edges"], r["nonmanifold_edges"])
              + (", hidden walls covered %.3f" % r["hidden_walls_covered"] if "hidden_walls_covered" in r else ""))
    for name in [n for n in rows if n.startswith("ours")]:
        if "open3d" not in rows:
            break
        o, p = rows[name], rows["open3d"]
        print("ratio (open3d / %s): process time %.2fx, method time %.2fx, CPU time %.2fx, peak memory %.2fx" % (
            name, p["seconds"] / o["seconds"], p["method_seconds"] / o["method_seconds"],
            p["cpu_seconds"] / o["cpu_seconds"], p["max_rss_gb"] / o["max_rss_gb"]))
        print("F-score %s - open3d: %s" % (name, " ".join("%+.4f@%gmm" % (o["f@%g" % t] - p["f@%g" % t], 1000 * t)
                                                          for t in taus)))
    print("uptime:", subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip())


if __name__ == "__main__":
    main()
