"""Headless Workflows I and II: rebuild a scene from a project file and run every step it has.

    blender -b --factory-startup -P scripts/reconstruct.py -- PROJECT.json --out DIR [--name NAME]

The steps are those of the bpy-free workflow layer (reliquary.workflow), the same as
`python3 -m reliquary reconstruct`, so both give the same model; this script then builds the
scene from their results. Workflow I: scans -> pose -> planes -> components (segment). Workflow II,
when the project has mesh settings (a component's "mesh"/"holes", "remainder_mesh" or "finish"):
per component mesh -> holes (close small, fill from bounding planes, fit patches) -> merge ->
simplify -> camera, DIR/NAME_model.ply and DIR/NAME.glb (Blender's glTF exporter). Writes
DIR/NAME.blend (caches in DIR/NAME_reliquary/) and DIR/report.json:
per step its time, peak memory, points in and out, triangles, holes found and filled; the
planes' fit RMS, the points per component, and with "finish.truth" the evaluator's figures per
component and for the whole model. Exit code 0 on success, 2 on a bad project or failed step
(one line on stderr), 130 when cancelled (Ctrl-C).
"""
import argparse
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

    import reliquary
    from reliquary import native, workflow
    from reliquary import project as project_io
    from reliquary.progress import TerminalProgress

    reliquary.register()
    native.load()  # a missing build fails here, with how to build it
    from reliquary.blender import components, scene_model, scene_project
    from reliquary.blender.cache import cache_dir
    from reliquary.blender.import_scan import write_scan_caches

    project = project_io.load(args.project)
    name = args.name or project["name"]
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    blend = os.path.join(out, name + ".blend")
    bpy.context.preferences.filepaths.save_version = 0  # no .blend1 backups in the output folder
    for obj in list(bpy.data.objects):  # the factory startup's cube, camera and light
        bpy.data.objects.remove(obj)
    bpy.ops.wm.save_as_mainfile(filepath=blend)  # caches then go straight to DIR/NAME_reliquary
    context = bpy.context
    run = workflow.Run(progress=TerminalProgress, log=print)

    # Workflow I: the same steps as `reliquary reconstruct`, then put in the scene
    clouds = workflow.read_scans(project, run)
    matrices = workflow.pose(project, clouds, run)
    _, plane_report = workflow.planes(project, clouds, run)
    interior = workflow.interior_point(clouds, matrices)
    results = write_scan_caches(clouds, [s["path"] for s in project["scans"]],
                                [s["preview_points"] for s in project["scans"]], cache_dir())
    scene_project.build_scene(context, project, results)
    n_points = sum(len(c) for c in clouds)
    parts = workflow.segment(project, clouds, run) if project["components"] else {}
    if parts:
        written = components.write_component_caches(parts, cache_dir(), context.scene.reliquary.preview_points)
        components.apply_segmentation(context, dict(results=written, points_in=n_points))
    report = dict(project=project["path"], name=name, blend=blend, points=n_points, steps=run.steps,
                  components={k: len(v) for k, v in parts.items()}, planes=plane_report)

    # Workflow II: meshes, holes, model, web model, camera; the scene gets every piece
    if workflow.wants_model(project) and parts:
        result = workflow.reconstruct_model(project, parts, run, interior=interior)
        report.update(result.report)
        report.update(workflow.write_outputs(result, out, name, run, glb=False, project=project))
        t0 = time.perf_counter()
        scene_model.apply_model(context, result)
        run.step("scene", t0, len(result.model.faces), len(context.scene.objects), counts="triangles in, objects out")
        if result.model is not None:
            t0 = time.perf_counter()
            report["glb"] = scene_model.export_model(context, os.path.join(out, name + ".glb"))
            run.step("export glb", t0, len(result.model.faces), os.path.getsize(report["glb"]),
                     counts="triangles in, bytes out")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    report["process_peak_mb"] = run.meter.process_peak_mb()  # /usr/bin/time -v sees only the last reset's
    workflow.write_report(os.path.join(out, "report.json"), report)
    print("reconstruct: wrote %s and %s (process peak %.0f MB)" % (blend, os.path.join(out, "report.json"),
                                                                   report["process_peak_mb"]))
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
