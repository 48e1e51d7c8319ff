"""UI test: a new user's by-hand pass (issue 18) in a real Blender window under Xvfb:

    xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
        -P tests/ui/ui_byhand.py -- [PROJECT.json] --out DIR     (default: the chapel, out/ui_byhand)

The project file is only read for where things are (scan path, landmark positions, plane and
component definitions), never loaded: the scan is imported, landmarks are clicked with the Place
Landmarks tool (flagged clicks dropped with Backspace and placed again by operator, as a user
would click again), planes fitted, components defined by operator calls, Segment, then
Reconstruct All with every mesh and hole setting at its default, Merge, Simplify, Export
(unsaved .blend: beside the saved project), the walkthrough camera and a collision walk.
Prints the model's F-score at the project's tau against its ground truth; writes DIR/byhand.json.
Exits 0 when every UI step worked (F is reported, not asserted: it depends on the defaults).
"""
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE, os.path.join(SOURCE, "addon")]
import _ui as ui  # noqa: E402
import bpy  # noqa: E402
import numpy as np  # noqa: E402

OUT, rest = ui.arguments(os.path.join(SOURCE, "out", "ui_byhand"))
PROJECT = os.path.abspath(rest[0]) if rest else os.path.join(SOURCE, "assets", "chapel", "project.json")
log, screenshot = ui.reporter("ui_byhand", OUT)
drawn, RESULT = {}, {}


def wait_for(pred, timeout=900.0):
    return ui.wait_for(pred, timeout, step=0.3)


def overview(lens=30.0):
    from reliquary.blender.planes import scene_centre_and_size

    centre, size = scene_centre_and_size(bpy.context)
    if centre is not None:
        ui.look(centre, np.asarray(centre) + size * np.array([-0.35, -0.75, 0.55]), lens=lens, clip_start=0.02)


def inside(lens=14.0):
    """From high in the south-west corner inside the room, across to the north-east shelves."""
    from reliquary.blender.planes import scene_centre_and_size

    centre, size = scene_centre_and_size(bpy.context)
    if centre is None:
        return
    from reliquary.blender.scene_cloud import preview_world_positions, scan_objects

    w = np.concatenate([preview_world_positions(o) for o in scan_objects(bpy.context.scene, kinds=("scan", "component"))])
    lo, hi = np.percentile(w, 2, axis=0), np.percentile(w, 98, axis=0)
    ext = hi - lo
    ui.look(lo + np.array([0.75, 0.9, 0.3]) * ext, lo + np.array([0.06, 0.12, 0.6]) * ext, lens=lens, clip_start=0.01)


def modal(op, **kw):
    with ui.override():
        r = op("EXEC_DEFAULT", **kw)
    assert r == {"RUNNING_MODAL"}, (op, r)


def key(win, kind, value, x, y, **mods):
    win.event_simulate(type=kind, value=value, x=int(x), y=int(y), **mods)


def workflow():
    import reliquary
    from bpy_extras import view3d_utils

    from reliquary import project as project_io
    from reliquary.blender import landmarks as lm, objects as meshes, panels
    from reliquary.blender.planes import scene_centre_and_size

    project = project_io.load(PROJECT)
    ui.record_draws(panels.classes, drawn)
    reliquary.register()
    yield 1.0
    sidebar = yield from ui.clean_window(drawn, "VIEW3D_PT_reliquary_scans", widen=120)
    log("sidebar width %d" % sidebar.width)

    # import the scan as a new user would (File > Import), not the project
    scans = project["scans"]
    with ui.override():
        r = bpy.ops.reliquary.import_scan("EXEC_DEFAULT", directory=os.path.dirname(scans[0]["path"]),
                                          files=[{"name": os.path.basename(s["path"])} for s in scans])
    assert r == {"RUNNING_MODAL"}, r
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "scan" for o in bpy.data.objects))
    scene = bpy.context.scene
    settings = scene.reliquary
    room_centre, _ = scene_centre_and_size(bpy.context)
    overview()
    yield 1.0

    # landmarks: the tool, clicked at the projected positions; flagged clicks dropped and redone
    clicks = flagged = redo = moved = wrong = false_flags = unflagged = 0
    warnings = []
    groups = list(project["landmarks"].items())
    for gi, (group, pts) in enumerate(groups):
        with ui.override():
            bpy.ops.reliquary.new_landmark_group(name=group)
        win, region, rv3d = ui.aim_at(pts, room_centre)
        yield 0.5
        with ui.override():
            assert bpy.ops.reliquary.place_landmarks("INVOKE_DEFAULT") == {"RUNNING_MODAL"}
        yield 0.3
        for p in pts:
            xy = view3d_utils.location_3d_to_region_2d(region, rv3d, p)
            if xy is None:
                continue
            before = len(lm.landmark_objects(scene, group))
            ui.click(region.x + xy.x, region.y + xy.y)
            clicks += 1
            yield 0.3
            marks = lm.landmark_objects(scene, group)
            off = len(marks) > before and np.linalg.norm(np.array(marks[-1].location) - p) > 0.05
            wrong += int(off)
            if len(marks) > before and marks[-1].get("reliquary_warning"):
                flagged += 1
                false_flags += int(not off)
                warnings.append("%s: %s" % (marks[-1].name, marks[-1]["reliquary_warning"]))
                if flagged == 1:
                    screenshot("byhand-02-landmark-warning")
                key(win, "BACK_SPACE", "PRESS", region.x + 10, region.y + 10)  # drop it, inside the tool
                key(win, "BACK_SPACE", "RELEASE", region.x + 10, region.y + 10)
                yield 0.3
                assert len(lm.landmark_objects(scene, group)) == before, "Backspace drops the last landmark"
        if gi == 1:
            screenshot("byhand-01-landmarks-tool")  # the header's count = the panel's list
        key(win, "RIGHTMOUSE", "PRESS", region.x + 10, region.y + 10)
        key(win, "RIGHTMOUSE", "RELEASE", region.x + 10, region.y + 10)
        yield 0.3
        # the user looks straight at the surface and clicks again where the dropped ones should
        # be: here by the scriptable operator, a ray along the plane's normal (the project's
        # landmarks' plane, from the room's side) onto the project's landmark
        from reliquary.landmark_check import plane_of

        _, normal, _ = plane_of(pts)
        if np.dot(np.asarray(room_centre) - np.mean(pts, axis=0), normal) < 0:
            normal = -normal
        for o in lm.landmark_objects(scene, group):  # wrong clicks the tool could not flag (fewer than 3 before)
            if min(np.linalg.norm(np.array(o.location) - np.asarray(q)) for q in pts) > 0.05:
                unflagged += 1
                with ui.override():
                    bpy.ops.reliquary.remove_landmark(name=o.name)
        have = [np.array(o.location) for o in lm.landmark_objects(scene, group)]
        for p in pts:
            if have and min(np.linalg.norm(h - p) for h in have) < 0.1:
                continue
            p = np.asarray(p, dtype=float)
            o = p + 0.3 * normal
            with ui.override():
                bpy.ops.reliquary.add_landmark(group=group, origin=o.tolist(), direction=(-normal).tolist())
            redo += 1
            last = lm.landmark_objects(scene, group)[-1]
            if last.get("reliquary_warning") or np.linalg.norm(np.array(last.location) - p) > 0.05:
                # still on another surface: drop it, put one where it belongs and snap it (a drag + Snap)
                with ui.override():
                    bpy.ops.reliquary.remove_landmark(name=last.name)
                lm.new_landmark(bpy.context, group, p)
                moved += 1
    with ui.override():
        bpy.ops.reliquary.snap_landmarks()
    log("landmarks: %d clicks, %d landed > 5 cm from the intended point; %d flagged (%d of them wrongly) and "
        "dropped; %d wrong ones not flagged; %d placed again (%d of them moved into place): %s" % (
            clicks, wrong, flagged, false_flags, unflagged, redo, moved, warnings))
    RESULT.update(landmark_wrong=wrong, landmark_false_flags=false_flags, landmark_unflagged_wrong=unflagged)
    RESULT["landmark_clicks"], RESULT["landmark_flagged"], RESULT["landmark_redone"] = clicks, flagged, redo
    RESULT["landmark_moved"] = moved
    RESULT["landmark_warnings"] = warnings
    counts = {g: len(lm.landmark_objects(scene, g)) for g, _ in groups}
    log("landmarks per group %s" % counts)

    # planes and components by operator calls (project definitions), then Segment
    ui.define_planes_and_components(project)
    settings.active_component = [c.name for c in settings.components].index("wall-shelf-2")
    for o in scene.objects:  # the landmarks did their work
        if o.get("reliquary_landmark_group"):
            o.hide_set(True)
    inside()
    yield 1.0
    screenshot("byhand-03-planes-kept-side")
    ui.scroll_sidebar(25)  # down to the components' list and the active one's plane rows
    yield 1.0
    screenshot("byhand-03b-components-list")
    modal(bpy.ops.reliquary.segment)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "component" for o in bpy.data.objects))
    for o in scene.objects:
        if o.get("reliquary_plane") or o.get("reliquary_plane_arrow"):
            o.hide_set(True)
    settings.show_kept_side = False
    inside()
    yield 1.0
    screenshot("byhand-04-components-coloured")
    ui.scroll_sidebar(-40)

    # Workflow II with every mesh and hole setting at its default
    names = [c.name for c in settings.components]
    expected = len([n for n in names + [settings.remainder_name]
                    if meshes.component_object(scene, n) is not None
                    and (n != settings.remainder_name or settings.mesh_remainder)])
    t0 = time.monotonic()
    modal(bpy.ops.reliquary.reconstruct_all)
    yield from wait_for(lambda: len(meshes.objects_of(scene, ("mesh",))) >= expected, 1500)
    yield 2.0
    log("reconstruct all: %.0f s, meshes %s (remainder meshed: %s)" % (
        time.monotonic() - t0, {o.name: len(o.data.polygons) for o in meshes.objects_of(scene, ("mesh",))},
        settings.mesh_remainder))
    RESULT["remainder_meshed"] = bool(meshes.mesh_object(scene, settings.remainder_name))
    for o in scene.objects:
        if o.get("reliquary_kind") == "component":
            o.hide_set(True)
    _, area, _ = ui.view3d()
    RESULT["solid_color_type"] = area.spaces.active.shading.color_type
    area.spaces.active.shading.type = "SOLID"
    overview()
    yield 1.0
    screenshot("byhand-05-meshes-solid")

    # a hole of wall-shelf-2, picked in the list: framed from the open side
    settings.active_component = names.index("wall-shelf-2")
    with ui.override():
        assert bpy.ops.reliquary.find_holes() == {"FINISHED"}
    holes = [h for h in settings.holes if h.kind in ("planar", "curved")] or list(settings.holes)
    if holes:
        settings.active_hole = holes[0].loop
        yield 1.0
        screenshot("byhand-06-hole-framed")

    # finish: merge, simplify, export (unsaved .blend: beside the saved project), camera, walk
    modal(bpy.ops.reliquary.merge)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "model" for o in scene.objects), 900)
    modal(bpy.ops.reliquary.simplify)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "web" for o in scene.objects), 900)
    proj_out = os.path.join(OUT, "byhand_project.json")
    with ui.override():
        assert bpy.ops.reliquary.save_project(filepath=proj_out) == {"FINISHED"}
        assert not bpy.data.filepath
        assert bpy.ops.reliquary.export_web() == {"FINISHED"}  # the default //model.glb
    glb = os.path.join(OUT, "model.glb")
    assert os.path.isfile(glb), "export beside the project"
    RESULT["glb"] = os.path.getsize(glb)
    with ui.override():
        assert bpy.ops.reliquary.add_camera() == {"FINISHED"}
    cam = scene.camera
    RESULT["camera"] = [round(float(x), 3) for x in cam.location]
    yield 1.0
    screenshot("byhand-07-walkthrough-camera")
    # walk straight ahead (the camera looks along its longest free line) until something stops it
    win, area, region = ui.view3d()
    with ui.override():
        assert bpy.ops.reliquary.walk("INVOKE_DEFAULT") == {"RUNNING_MODAL"}
    yield 0.5
    x, y = region.x + region.width // 2, region.y + region.height // 2
    key(win, "W", "PRESS", x, y)
    track = [np.array(cam.location)]
    t0 = time.monotonic()
    while len(track) < 4 or np.linalg.norm(track[-1] - track[-4]) > 1e-3:  # W held until the camera stops
        yield 1.0
        track.append(np.array(cam.location))
        if time.monotonic() - t0 > 240:
            break  # a slow software-GL frame rate; the position is checked below
    key(win, "W", "RELEASE", x, y)
    yield 0.5
    RESULT["walk_end"] = [round(float(v), 3) for v in cam.location]
    RESULT["walk_stopped"] = bool(len(track) >= 4 and np.linalg.norm(track[-1] - track[-4]) <= 1e-3)
    log("walked ahead (W held %.0f s, stopped: %s) from %s to %s" % (
        time.monotonic() - t0, RESULT["walk_stopped"], RESULT["camera"], RESULT["walk_end"]))
    screenshot("byhand-08-walk-at-wall")
    key(win, "ESC", "PRESS", x, y)
    key(win, "ESC", "RELEASE", x, y)
    yield 0.5
    walked = np.subtract(RESULT["walk_end"], RESULT["camera"])
    RESULT["walked"] = round(float(np.linalg.norm(walked[:2])), 3)
    assert RESULT["walked"] > 0.5, "the walk moved the camera"
    from reliquary.blender.scene_cloud import preview_world_positions
    w = np.concatenate([preview_world_positions(o) for o in scene.objects if o.get("reliquary_kind") == "component"])
    lo, hi = w.min(axis=0), w.max(axis=0)
    assert np.all(np.array(RESULT["walk_end"][:2]) > lo[:2]) and np.all(np.array(RESULT["walk_end"][:2]) < hi[:2]), \
        ("the walk left the model", RESULT["walk_end"], lo, hi)

    # the model's F-score against the ground truth (the evaluator the headless run uses)
    from reliquary import cloud as cloud_io, workflow
    from reliquary.blender.cache import cache_path
    from reliquary.blender.finish import model_object

    finish = project.get("finish", {})
    truth_path = finish.get("truth")
    if truth_path:
        model = model_object(scene, web=False)
        truth = workflow.read_patch(truth_path, np.zeros(3))
        scan = np.concatenate([cloud_io.read(cache_path(o)).positions for o in scene.objects
                               if o.get("reliquary_kind") == "component"])
        fig = workflow.evaluate(meshes.object_mesh(model), truth, float(finish.get("tau", 0.01)), scan=scan,
                                samples=300000)
        RESULT["evaluation"] = fig
        log("model vs truth at tau %.3f: %s" % (float(finish.get("tau", 0.01)), fig))
    json.dump(RESULT, open(os.path.join(OUT, "byhand.json"), "w"), indent=1)


ui.run(workflow(), log, screenshot, "byhand-failed")
