"""Headless Workflows I and II: rebuild a scene from a project file and run every step it has.

    blender -b --factory-startup -P scripts/reconstruct.py -- PROJECT.json --out DIR [--name NAME]

Workflow I: scans -> pose -> planes -> components (segment). Workflow II, when the project has
mesh settings (a component's "mesh"/"holes", "remainder_mesh" or "finish"): per component mesh
-> holes (close small, fill from bounding planes, fit patches) -> merge -> simplify -> camera,
and DIR/NAME.glb. Writes DIR/NAME.blend (caches in DIR/NAME_reliquary/) and DIR/report.json:
per step its time, peak memory, points in and out, triangles, holes found and filled; the
planes' fit RMS, the points per component, and with "finish.truth" the evaluator's figures per
component and for the whole model. Exit code 0 on success, 2 on a bad project or failed step
(one line on stderr), 130 when cancelled (Ctrl-C).
"""
import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "addon"))


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="reconstruct.py", description=__doc__.split("\n\n")[0])
    p.add_argument("project")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--name", help="name of the .blend (default: the project's name)")
    return p.parse_args(argv)


def run(args):
    import bpy
    import numpy as np

    import reliquary
    from reliquary import native
    from reliquary import project as project_io
    from reliquary.progress import TerminalProgress

    from reliquary import pipeline

    reliquary.register()
    native.load()  # a missing build fails here, with how to build it
    from reliquary.blender import components, scene_project
    from reliquary.blender.cache import cache_dir

    project = project_io.load(args.project)
    name = args.name or project["name"]
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    blend = os.path.join(out, name + ".blend")
    context_prefs = bpy.context.preferences.filepaths
    context_prefs.save_version = 0  # no .blend1 backups in the output folder
    for obj in list(bpy.data.objects):  # the factory startup's cube, camera and light
        bpy.data.objects.remove(obj)
    bpy.ops.wm.save_as_mainfile(filepath=blend)  # caches then go straight to DIR/NAME_reliquary
    context = bpy.context
    steps = []

    def step(label, t0, points_in, points_out, **extra):
        entry = dict(step=label, time_s=round(time.perf_counter() - t0, 3), points_in=int(points_in),
                     points_out=int(points_out), **extra)
        entry.update(meter.take())
        steps.append(entry)
        print("reconstruct: %-16s %8.2fs  in %10d  out %10d%s" % (
            label, entry["time_s"], points_in, points_out,
            "  %7.0f MB" % entry["peak_mb"] if entry.get("peak_mb") is not None else ""))

    from reliquary.measure import StepMeter

    meter = StepMeter()  # per-step peak RSS (Linux high-water mark, reset between steps)

    t0 = time.perf_counter()
    with TerminalProgress("import") as progress:
        results = scene_project.read_project_scans(project, cache_dir())(progress)
    n_points = sum(len(r["cloud"]) for r in results)
    step("import", t0, n_points, sum(len(r["index"]) for r in results),
         scans={r["path"]: len(r["cloud"]) for r in results})

    # pose: matrices saved in the project win; otherwise align as the project says
    t0 = time.perf_counter()
    if project["pose"] != "none" and not any("matrix" in s for s in project["scans"]):
        with TerminalProgress("pose") as progress:
            matrices, _ = pipeline.pose_matrices([r["cloud"] for r in results], [np.eye(4)] * len(results),
                                                 upright=project["pose"] == "upright", progress=progress)
        project["scans"] = [dict(s, matrix=m.tolist()) for s, m in zip(project["scans"], matrices)]
    step("pose", t0, n_points, n_points, pose=project["pose"])

    # scene: preview objects, landmarks, planes fitted to them, component definitions
    t0 = time.perf_counter()
    built = scene_project.build_scene(context, project, results)
    marks = sum(len(v) for v in project["landmarks"].values())
    planes = {n: {"rms": float(f["rms"]), "landmarks": len(f["residuals"]), "method": f["method"]}
              for n, f in built["fits"].items()}
    step("planes", t0, marks, len(built["planes"]), planes=planes, counts="landmarks in, planes out")

    # segment
    t0 = time.perf_counter()
    counts = {}
    if project["components"]:
        settings = context.scene.reliquary
        scans, specs, plane_m, offset = components.gather_segmentation(context)
        with TerminalProgress("segment") as progress:
            result = components.segment_work(scans, specs, plane_m, offset, cache_dir(),
                                             settings.preview_points, settings.remainder_name)(progress)
        _, counts = components.apply_segmentation(context, result)
        step("segment", t0, result["points_in"], sum(counts.values()), components=counts)
    report = dict(project=project["path"], name=name, blend=blend, points=n_points, steps=steps,
                  components=counts, planes=planes)
    if wants_workflow2(project):
        report.update(workflow2(context, project, counts, step, meter, os.path.join(out, name + ".glb")))
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    report["process_peak_mb"] = meter.process_peak_mb()  # /usr/bin/time -v sees only the last reset's
    from reliquary import safe_write
    safe_write.write_json(os.path.join(out, "report.json"), report, indent=1)  # atomic, no NaN
    print("reconstruct: wrote %s and %s (process peak %.0f MB)" % (blend, os.path.join(out, "report.json"),
                                                                   report["process_peak_mb"]))
    return 0


def wants_workflow2(project):
    return bool(project.get("finish") or project.get("remainder_mesh")
                or any(c.get("mesh") or c.get("holes") for c in project["components"]))


def _figures(e):
    keys = ("precision", "recall", "fscore", "chamfer", "hausdorff", "accuracy", "completeness", "recall_all",
            "unseen_fraction", "unseen_covered")
    return {k: round(float(e[k]), 5) for k in keys if k in e}


def workflow2(context, project, counts, step, meter, glb):
    """Meshes, holes, merge, simplify, camera, .glb and evaluation; returns report entries."""
    import numpy as np

    from reliquary import cloud as cloud_io
    from reliquary import native
    from reliquary import reconstruction
    from reliquary.blender import finish, holes, meshes
    from reliquary.blender.cache import read_full, scene_offset
    from reliquary.progress import TerminalProgress

    scene = context.scene
    settings = scene.reliquary
    offset = scene_offset(scene)
    names = [c["name"] for c in project["components"] if counts.get(c["name"], 0) > 0]
    if settings.mesh_remainder and counts.get(settings.remainder_name, 0) > 0:
        names.append(settings.remainder_name)
    out = {"meshes": {}, "holes": {}}
    interior = meshes.interior_point(context)
    for name in names:
        t0 = time.perf_counter()
        jobs = meshes.gather_reconstruct(context, [name])
        with TerminalProgress("mesh " + name) as progress:
            results = meshes.reconstruct_work(jobs, offset, interior)(progress)
        meshes.apply_reconstruct(context, results)
        _, mesh, points, _ = results[0]
        r = mesh.report
        out["meshes"][name] = {k: r[k] for k in ("points_sampled", "mean_spacing", "radii_abs", "boundary_edges",
                                                   "nonmanifold_edges") if k in r}
        step("mesh " + name, t0, points, r.get("points_sampled", points), triangles=len(mesh.faces))

        # holes: found on the component mesh, then closed / filled / patched as the project says
        t0 = time.perf_counter()
        _, ms, _ = meshes.target(context, name)
        obj = meshes.mesh_object(scene, name)
        found = holes.find_holes_into(context, obj, max_small_edges=ms.close_max_edges or 60)
        kinds = {}
        for h in found:
            kinds[h["cls"]] = kinds.get(h["cls"], 0) + 1
        base = meshes.object_mesh(obj)
        inserts = []
        with TerminalProgress("holes " + name) as progress:
            if ms.close_max_edges > 0:
                inserts += holes.close_work(base, ms.close_max_edges)(progress)
            fills = [(f.face if f.face == "auto" else int(f.face), f.mode) for f in ms.fills]
            if fills:
                inserts += holes.fill_work(meshes.component_cache(scene, name), offset, base, fills)(progress)
            patches = []
            for p in ms.patches:
                c = cloud_io.read(p.path)
                if c.faces is None or len(c.faces) == 0:
                    raise ValueError("%s: patch %s has no triangles" % (name, p.path))
                c.positions, c.offset = _local(c, offset), np.zeros(3) if offset is None else np.asarray(offset)
                patches.append((os.path.basename(p.path), reconstruction.Mesh.from_cloud(c), float(p.support)))
            if patches:
                inserts += holes.patch_work(patches, base)(progress)
        made = holes.apply_inserts(context, name, inserts)
        closed = sum(int(i.report.get("closed", 0)) for kind, _, i in inserts if kind == "close")
        filled = closed + sum(1 for kind, _, i in inserts if kind != "close" and len(i.faces))
        out["holes"][name] = {"found": len(found), "classes": kinds, "closed": closed,
                              "inserts": {o.name: len(o.data.polygons) for o in made}}
        step("holes " + name, t0, len(base.faces), len(base.faces) + sum(len(i.faces) for _, _, i in inserts),
             counts="triangles", holes_found=len(found), holes_filled=filled,
             triangles=sum(len(i.faces) for _, _, i in inserts))

    fin = settings.finish
    model = None
    if names:
        t0 = time.perf_counter()
        pieces = finish.merge_pieces(scene)
        with TerminalProgress("merge") as progress:
            merged = finish.merge_work([meshes.object_mesh(p) for p in pieces], fin.weld)(progress)
        model = finish.apply_merge(context, merged, pieces)
        topo = reconstruction.topology(merged)
        loops = reconstruction.find_holes(merged)
        out["model"] = {"triangles": len(merged.faces), "vertices": len(merged.vertices),
                        "pieces": len(pieces), "welded_vertices": merged.report.get("welded_vertices"),
                        "boundary_edges": int(topo["boundary_edges"]), "nonmanifold_edges": int(topo["nonmanifold_edges"]),
                        "holes_left": len(loops)}
        step("merge", t0, sum(len(p.data.polygons) for p in pieces), len(merged.faces), counts="triangles",
             triangles=len(merged.faces), nonmanifold_edges=int(topo["nonmanifold_edges"]), holes_left=len(loops))

        if fin.simplify_faces > 0:
            t0 = time.perf_counter()
            web = finish.simplify(context, model, fin.simplify_faces)
            out["web"] = {"triangles": len(web.data.polygons), "ratio": round(web["reliquary_ratio"], 4)}
            step("simplify", t0, len(model.data.polygons), len(web.data.polygons), counts="triangles",
                 triangles=len(web.data.polygons))

        if fin.camera:
            t0 = time.perf_counter()
            m = meshes.object_mesh(model)
            view = finish.walkthrough_view(m.vertices, m.faces)
            cam = finish.add_camera(context, view)
            out["camera"] = {"location": [round(float(x), 3) for x in cam.location],
                             "direction": [round(float(x), 3) for x in view["direction"]],
                             "floor_z": round(view["floor_z"], 3)}
            step("camera", t0, 0, 1, counts="camera")

        t0 = time.perf_counter()
        path = finish.export_glb(context, finish.model_object(scene), glb)
        out["glb"] = path
        step("export", t0, len(finish.model_object(scene).data.polygons), os.path.getsize(path), counts="triangles in, bytes out")

    if fin.truth and model is not None:
        t0 = time.perf_counter()
        truth = cloud_io.read(bpy_abspath(fin.truth))
        if truth.faces is None or len(truth.faces) == 0:
            raise ValueError("finish.truth: %s has no triangles" % fin.truth)
        tv, tf = _local(truth, offset), np.ascontiguousarray(truth.faces, dtype=np.int32)
        ev = {}
        lib = native.load()
        for name in names:
            pieces = [meshes.mesh_object(scene, name)] + meshes.objects_of(scene, ("insert",), component=name)
            parts = [meshes.object_mesh(p) for p in pieces]
            v = np.concatenate([p.vertices for p in parts]).astype(np.float32)
            f = np.concatenate([p.faces + sum(len(q.vertices) for q in parts[:i]) for i, p in enumerate(parts)])
            scan = read_full(meshes.component_cache(scene, name), offset).positions
            with TerminalProgress("evaluate " + name) as progress:
                ev[name] = _figures(lib.evaluate(v, f.astype(np.int32), tv, tf, tau=fin.tau, samples=100000,
                                                 scan=np.ascontiguousarray(scan, dtype=np.float32), progress=progress))
        m = meshes.object_mesh(model)
        scan = np.concatenate([read_full(meshes.component_cache(scene, n), offset).positions
                               for n in list(counts) if counts[n] > 0])
        with TerminalProgress("evaluate model") as progress:
            ev["model"] = _figures(lib.evaluate(m.vertices, m.faces, tv, tf, tau=fin.tau, samples=300000,
                                                scan=np.ascontiguousarray(scan, dtype=np.float32), progress=progress))
        out["evaluation"] = {"truth": bpy_abspath(fin.truth), "tau": fin.tau, "figures": ev}
        step("evaluate", t0, len(names) + 1, len(ev), counts="meshes", fscore=ev["model"].get("fscore"))
    return out


def _local(cloud, offset):
    """A cloud's positions in the scene frame (survey coordinates minus the scene offset)."""
    import numpy as np

    shift = np.asarray(cloud.offset, dtype=np.float64) - (0.0 if offset is None else np.asarray(offset, dtype=np.float64))
    return np.ascontiguousarray(cloud.positions.astype(np.float64) + shift, dtype=np.float32)


def bpy_abspath(path):
    import bpy

    return os.path.abspath(bpy.path.abspath(path))


def main():
    args = parse_args()
    from reliquary.errors import Cancelled, NativeModuleMissing

    try:
        code = run(args)
    except Cancelled:
        print("reconstruct: cancelled", file=sys.stderr)
        code = 130
    except (ValueError, RuntimeError, OSError, KeyError, NativeModuleMissing) as exc:
        print("reconstruct: error: %s" % (str(exc).splitlines()[0] if str(exc) else type(exc).__name__),
              file=sys.stderr)
        code = 2
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)  # Blender would otherwise exit 0 whatever happened


if __name__ == "__main__":
    main()
