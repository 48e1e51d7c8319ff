"""Headless Workflow I: rebuild a scene from a project file and run every step.

    blender -b --factory-startup -P scripts/reconstruct.py -- PROJECT.json --out DIR [--name NAME]

Writes DIR/NAME.blend (caches in DIR/NAME_reliquary/) and DIR/report.json: per step its time
and points in and out, the planes' fit RMS and the points per component. Exit code 0 on
success, 2 on a bad project or failed step (one line on stderr), 130 when cancelled (Ctrl-C).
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
        steps.append(entry)
        print("reconstruct: %-8s %8.2fs  in %10d  out %10d" % (label, entry["time_s"], points_in, points_out))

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
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    report = dict(project=project["path"], name=name, blend=blend, points=n_points, steps=steps,
                  components=counts, planes=planes)
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    print("reconstruct: wrote %s and %s" % (blend, os.path.join(out, "report.json")))
    return 0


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
