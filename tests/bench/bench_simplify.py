"""Simplify for the web: ours (native simplify_mesh on meshoptimizer) against Open3D's
simplify_quadric_decimation and Blender's Decimate modifier (collapse; what the add-on used
before), each in its own process, on the same mesh and target.

    PYTHONPATH=addon /usr/bin/python3 tests/bench/bench_simplify.py MESH.ply [--target 150000] [--no-blender]

MESH.ply: e.g. the merged model that `bench_workflow.py --size 10m --keep` leaves in
SCRATCH/workflow_10m/ours.ply (2.5 M triangles). Reported per method: wall time of the
simplification alone (the mesh is read first), peak RSS of its process (a bare Python process
for ours and Open3D, a Blender process holding the bpy mesh for Decimate), triangles out,
boundary and non-manifold edges (our evaluator's topology), and how far the result lies from
the input (precision / recall at tau against the input mesh, 400 000 samples).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import _common  # noqa: F401  (puts the add-on on sys.path)
from _common import run_case

READ = """
import numpy as np
from reliquary import cloud as cloud_io
c = cloud_io.read(%(mesh)r)
V, F = c.positions, c.faces.astype(np.int32)
"""

OURS = READ + """
from reliquary import reconstruction as R
m = R.Mesh(V, F, c.offset, c.colors)
t = time.perf_counter()
s = R.simplify(m, %(target)d)
secs = time.perf_counter() - t
np.save(%(out)r, {"V": s.vertices, "F": s.faces}, allow_pickle=True)
result = {"seconds": secs, "faces": len(s.faces), "dropped": s.report["nonmanifold_faces_dropped"],
          "reached_target": s.report["reached_target"]}
"""

OPEN3D = READ + """
import open3d as o3d
mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(V.astype(np.float64)), o3d.utility.Vector3iVector(F))
t = time.perf_counter()
s = mesh.simplify_quadric_decimation(target_number_of_triangles=%(target)d)
secs = time.perf_counter() - t
np.save(%(out)r, {"V": np.asarray(s.vertices, np.float32), "F": np.asarray(s.triangles, np.int32)}, allow_pickle=True)
result = {"seconds": secs, "faces": len(s.triangles)}
"""

BLENDER = """
import sys, time, json, resource
sys.path.insert(0, %(addon)r)
import bpy, numpy as np
from reliquary import cloud as cloud_io
c = cloud_io.read(%(mesh)r)
V, F = c.positions, c.faces.astype(np.int32)
me = bpy.data.meshes.new("m")
me.vertices.add(len(V)); me.vertices.foreach_set("co", V.ravel())
me.loops.add(F.size); me.loops.foreach_set("vertex_index", F.ravel())
me.polygons.add(len(F)); me.polygons.foreach_set("loop_start", np.arange(0, F.size, 3)); me.polygons.foreach_set("loop_total", np.full(len(F), 3))
me.update()
obj = bpy.data.objects.new("m", me); bpy.context.scene.collection.objects.link(obj)
t = time.perf_counter()
mod = obj.modifiers.new("Decimate", "DECIMATE"); mod.decimate_type = "COLLAPSE"
mod.ratio = min(1.0, %(target)d / len(F)); mod.use_collapse_triangulate = True
dg = bpy.context.evaluated_depsgraph_get()
out = bpy.data.meshes.new_from_object(obj.evaluated_get(dg), depsgraph=dg)
secs = time.perf_counter() - t
out.calc_loop_triangles()
f = np.empty(3 * len(out.loop_triangles), np.int32); out.loop_triangles.foreach_get("vertices", f)
v = np.empty(3 * len(out.vertices), np.float32); out.vertices.foreach_get("co", v)
np.save(%(out)r, {"V": v.reshape(-1, 3), "F": f.reshape(-1, 3)}, allow_pickle=True)
r = {"seconds": secs, "faces": len(f) // 3, "max_rss_gb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**20}
print("RESULT " + json.dumps(r))
"""


def run_blender(code):
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
        f.write(code)
    r = subprocess.run(["blender", "-b", "--factory-startup", "--python", f.name], capture_output=True, text=True)
    os.unlink(f.name)
    for line in r.stdout.splitlines():
        if line.startswith("RESULT "):
            d = json.loads(line[7:])
            d["status"] = "ok"
            return d
    return {"status": "failed (exit %d): %s" % (r.returncode, (r.stderr.strip().splitlines() or [""])[-1][:120])}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mesh")
    ap.add_argument("--target", type=int, default=150000)
    ap.add_argument("--tau", type=float, default=0.005)
    ap.add_argument("--no-blender", action="store_true")
    args = ap.parse_args()
    import numpy as np

    from reliquary import cloud as cloud_io
    from reliquary import native

    rq = native.load()
    src = cloud_io.read(args.mesh)
    print("input %s: %d vertices, %d triangles; target %d; load %s" % (
        args.mesh, len(src.positions), len(src.faces), args.target, os.getloadavg()), flush=True)
    tmp = tempfile.mkdtemp(prefix="rq-simplify-")
    rows = []
    cases = [("ours (meshoptimizer)", lambda out: run_case(OURS % dict(mesh=args.mesh, target=args.target, out=out))),
             ("Open3D simplify_quadric_decimation", lambda out: run_case(OPEN3D % dict(mesh=args.mesh, target=args.target,
                                                                                       out=out)))]
    if not args.no_blender:
        addon = os.path.join(_common.SOURCE_DIR, "addon")
        cases.append(("Blender 3.4 Decimate (collapse)", lambda out: run_blender(BLENDER % dict(
            addon=addon, mesh=args.mesh, target=args.target, out=out))))
    for name, run in cases:
        out = os.path.join(tmp, "%d.npy" % len(rows))
        r = run(out)
        if r.get("status") == "ok":
            d = np.load(out, allow_pickle=True).item()
            topo = rq.mesh_topology(d["V"], d["F"])
            e = rq.evaluate(d["V"], d["F"], src.positions, src.faces.astype(np.int32), tau=args.tau, samples=400000)
            r.update(boundary_edges=topo["boundary_edges"], nonmanifold_edges=topo["nonmanifold_edges"],
                     precision=e["precision"], recall=e["recall"], chamfer=e["chamfer"])
        r["method"] = name
        rows.append(r)
        print(json.dumps(r), flush=True)
    ours = rows[0].get("seconds")
    print("\n| method | time s | ratio to ours | peak RSS GB | triangles | boundary edges | non-manifold edges | "
          "P / R @ %g mm vs input | chamfer mm |" % (1000 * args.tau))
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for r in rows:
        if r.get("status") != "ok":
            print("| %s | %s |" % (r["method"], r.get("status")))
            continue
        print("| %s | %.2f | %.1fx | %.2f | %d | %d | %d | %.4f / %.4f | %.2f |" % (
            r["method"], r["seconds"], r["seconds"] / ours if ours else float("nan"), r["max_rss_gb"], r["faces"],
            r["boundary_edges"], r["nonmanifold_edges"], r["precision"], r["recall"], 1000 * r["chamfer"]))
    print("load after %s" % (os.getloadavg(),))


if __name__ == "__main__":
    main()
