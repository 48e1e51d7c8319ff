"""UI test: Workflow I in a real Blender window (needs a display: run scripts/ui_screenshots.sh).

    xvfb-run -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
        -P tests/ui/ui_workflow.py -- [PROJECT.json] --out DIR

Loads the project's scans with the modal import (worker thread, status-bar progress), places
landmarks with the "Place landmarks" modal tool by simulated clicks at the projected positions
of the project's landmarks, fits the planes, defines the components, runs the modal Segment,
and takes screenshots of the sidebar and viewport along the way. Exits 0 when every step
worked, 1 otherwise (messages on stdout).
"""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "addon"))
sys.path.insert(0, HERE)

import bpy  # noqa: E402
import numpy as np  # noqa: E402

import _ui as ui  # noqa: E402

OUT, rest = ui.arguments(os.path.join(SOURCE, "out", "ui"))
PROJECT = os.path.abspath(rest[0]) if rest else os.path.join(SOURCE, "assets", "sample", "room_project.json")
LOG = []
drawn = {}


def log(msg):
    LOG.append(msg)
    print("ui_workflow:", msg, flush=True)


def screenshot(name):
    path = os.path.join(OUT, name + ".png")
    ui.screenshot(path)
    log("screenshot " + path)


def frame():
    """An overview from above a corner, looking at the clouds' centre."""
    from reliquary.blender.planes import scene_centre_and_size

    centre, size = scene_centre_and_size(bpy.context)
    if centre is None:
        return
    direction = np.array([1.0, 1.3, -1.1])
    ui.look(centre, np.asarray(centre) - 1.6 * size * direction / np.linalg.norm(direction), lens=35.0)


def wait_for(pred, timeout=120.0):
    return ui.wait_for(pred, timeout, step=0.2)


def workflow():
    from reliquary import project as project_io

    import reliquary

    from reliquary.blender import panels

    ui.record_draws(panels.classes, drawn)
    reliquary.register()
    project = project_io.load(PROJECT)
    log("registered; project %s" % PROJECT)
    yield 1.0

    # a big viewport with the sidebar open on the Reliquary tab
    win, area, region = ui.view3d()
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    win, area, region = ui.view3d()
    space = area.spaces.active
    space.show_region_ui = True
    space.overlay.show_floor = False
    space.shading.type = "SOLID"
    yield 0.5
    log("tabs")
    sidebar = yield from ui.open_sidebar(drawn, "VIEW3D_PT_reliquary_scans", widen=150)
    log("sidebar width %d" % sidebar.width)
    screenshot("01-empty")

    # import (modal: worker thread, progress in the status bar)
    scans = project["scans"]
    with ui.override():
        r = bpy.ops.reliquary.import_scan("EXEC_DEFAULT", directory=os.path.dirname(scans[0]["path"]),
                                          files=[{"name": os.path.basename(s["path"])} for s in scans],
                                          preview_points=scans[0]["preview_points"])
    assert r == {"RUNNING_MODAL"}, r
    log("import running modally")
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "scan" for o in bpy.data.objects))
    scene = bpy.context.scene
    for o, s in zip(sorted((o for o in scene.objects if o.get("reliquary_kind") == "scan"), key=lambda o: o.name),
                    sorted(scans, key=lambda s: s["name"])):
        o.name = s["name"]
        if "matrix" in s:
            from reliquary.blender.scene_cloud import set_object_matrix
            set_object_matrix(o, s["matrix"])
    if any(project["offset"]):
        scene["reliquary_offset"] = project["offset"]
    frame()
    yield 1.0
    screenshot("02-imported")

    # landmarks: the Place landmarks tool, clicked where the project's landmarks are on screen
    from bpy_extras import view3d_utils

    from reliquary.blender.planes import scene_centre_and_size

    room_centre, _ = scene_centre_and_size(bpy.context)
    placed = 0
    for group, pts in project["landmarks"].items():
        scene.reliquary.landmark_group = group
        win, area, region = ui.view3d()
        rv3d = area.spaces.active.region_3d
        # look at the group's landmarks from inside the room, so the clicked surface is in front
        centre = np.mean(pts, axis=0)
        ui.look(centre, np.asarray(room_centre) + 0.3 * (np.asarray(room_centre) - centre), lens=18.0, clip_start=0.01)
        yield 0.5
        with ui.override():
            r = bpy.ops.reliquary.place_landmarks("INVOKE_DEFAULT")
        assert r == {"RUNNING_MODAL"}, r
        yield 0.3
        for p in pts:
            xy = view3d_utils.location_3d_to_region_2d(region, rv3d, p)
            if xy is None:
                continue
            ui.click(region.x + xy.x, region.y + xy.y)
            yield 0.3
        ui.click(region.x + 10, region.y + 10, "RIGHTMOUSE")
        yield 0.3
        n = len([o for o in scene.objects if o.get("reliquary_landmark_group") == group])
        placed += n
        log("group %s: %d of %d landmarks placed by clicking (centre %s)" % (group, n, len(pts), np.round(centre, 2)))
        if group == list(project["landmarks"])[0]:
            screenshot("03-placing-landmarks")
    assert placed >= 3, "the Place landmarks tool placed %d landmarks" % placed
    # where a click landed on the wrong surface (a wall behind a shelf), put the landmark where the
    # project has it: the user would drag it there; then Snap landmarks puts it on the scan
    for group, pts in project["landmarks"].items():
        marks = sorted((o for o in scene.objects if o.get("reliquary_landmark_group") == group), key=lambda o: o.name)
        from reliquary.blender.landmarks import new_landmark

        for i, p in enumerate(pts):
            if i < len(marks):
                if np.linalg.norm(np.array(marks[i].location) - p) > 0.05:
                    log("landmark %s landed %.2f m from where the project has it: moved" % (
                        marks[i].name, np.linalg.norm(np.array(marks[i].location) - p)))
                    marks[i].location = p
            else:
                new_landmark(bpy.context, group, p)
    with ui.override():
        assert bpy.ops.reliquary.snap_landmarks() == {"FINISHED"}
    yield 0.5
    frame()
    yield 0.5
    screenshot("03-landmarks")

    # planes
    for p in project["planes"]:
        with ui.override():
            if "offset_of" in p:
                r = bpy.ops.reliquary.offset_plane("EXEC_DEFAULT", plane=p["offset_of"], distance=p["distance"],
                                                   name=p["name"])
            else:
                r = bpy.ops.reliquary.plane_from_landmarks(group=p["landmarks"], method=p["method"], flip=p["flip"])
                bpy.data.objects[p["landmarks"]].name = p["name"]
        assert r == {"FINISHED"}, (p["name"], r)
    last = [o for o in scene.objects if o.get("reliquary_plane") and not o.get("reliquary_offset_of")][-1]
    for o in scene.objects:
        o.select_set(False)
    last.select_set(True)
    bpy.context.view_layer.objects.active = last
    yield 0.5
    screenshot("04-planes")

    # components
    for c in project["components"]:
        with ui.override():
            bpy.ops.reliquary.add_component(name=c["name"])
            for u in c["planes"]:
                bpy.ops.reliquary.component_add_plane(plane=u["plane"], keep=u["keep"], offset=u["offset"])
    scene.reliquary.remainder_name = project["remainder"]
    scene.reliquary.active_component = 0
    with ui.override():
        r = bpy.ops.reliquary.segment("EXEC_DEFAULT")
    assert r == {"RUNNING_MODAL"}, r
    log("segment running modally")
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "component" for o in bpy.data.objects), 300)
    for o in scene.objects:  # the planes' grids would hide the coloured components
        if o.get("reliquary_plane") or o.get("reliquary_plane_arrow") or o.get("reliquary_landmark_group"):
            o.hide_set(True)
    counts = {c.name: c.points for c in scene.reliquary.components}
    log("components %s, %s %d" % (counts, scene.reliquary.remainder_name, scene.reliquary.remainder_points))
    assert all(v > 0 for v in counts.values()), counts
    frame()
    yield 1.0
    screenshot("05-components")


ui.run(workflow(), log, screenshot)
