"""UI test: Workflow II in a real Blender window (needs a display: run scripts/ui_screenshots2.sh).

    xvfb-run -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
        -P tests/ui/ui_workflow2.py -- [PROJECT.json] --out DIR

Loads the project (modal), segments it (modal), then goes through the sidebar's panels 5-7:
the active component's mesh settings, Reconstruct all (modal, worker thread), Find holes and
framing a hole picked in the list, the six box faces and Fill from bounding plane with the
selected face, Close small holes, Merge, Simplify for web, Export web model, Add walkthrough
camera; a screenshot at each stage. Exits 0 when every step worked, 1 otherwise.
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

OUT, rest = ui.arguments(os.path.join(SOURCE, "out", "ui2"))
PROJECT = os.path.abspath(rest[0]) if rest else os.path.join(SOURCE, "assets", "chapel", "project.json")
FOCUS = rest[1] if len(rest) > 1 else None  # the component the holes steps show
drawn = {}


def log(msg):
    print("ui_workflow2:", msg, flush=True)


def screenshot(name):
    path = os.path.join(OUT, name + ".png")
    ui.screenshot(path)
    log("screenshot " + path)


def look(centre, eye, lens=24.0):
    ui.look(centre, eye, lens, clip_start=0.02)


def overview():
    """From above the south-west corner, looking at the room's centre."""
    from reliquary.blender.planes import scene_centre_and_size

    centre, size = scene_centre_and_size(bpy.context)
    if centre is None:
        return
    look(centre, np.asarray(centre) + size * np.array([-0.35, -0.75, 0.55]), lens=30.0)


def wait_for(pred, timeout=600.0):
    return ui.wait_for(pred, timeout, step=0.3)


def shaders_compiled(timeout=300.0):
    """Waits until EEVEE has compiled its shaders (Material Preview is grey until then)."""
    yield 2.0  # let the viewport start the compilation job
    yield from wait_for(lambda: not bpy.app.is_job_running("SHADER_COMPILATION"), timeout)
    yield 2.0  # and draw once more with the compiled shaders


def shading(kind, color_type="VERTEX"):
    """SOLID with the colour attribute (VERTEX: Blender 3.4's name for "Attribute") or MATERIAL preview."""
    _, area, _ = ui.view3d()
    sh = area.spaces.active.shading
    sh.type = kind
    if kind == "SOLID":
        sh.color_type = color_type
        sh.light = "STUDIO"


def modal(op, **kw):
    with ui.override():
        r = op("EXEC_DEFAULT", **kw)
    assert r == {"RUNNING_MODAL"}, (op, r)


def workflow():
    import reliquary
    from reliquary.blender import objects as meshes, panels

    ui.record_draws(panels.classes, drawn)
    for cls in panels.classes:  # Workflow I panels start closed, so panels 5-7 are in view
        if cls.bl_label[0] in "1234":
            cls.bl_options = {"DEFAULT_CLOSED"}
    reliquary.register()
    yield 1.0
    win, area, region = ui.view3d()
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    space = area.spaces.active
    space.show_region_ui = True
    space.overlay.show_floor = False
    space.overlay.show_axis_x = space.overlay.show_axis_y = False
    yield 0.5
    sidebar = yield from ui.open_sidebar(drawn, "VIEW3D_PT_reliquary_meshes", widen=180)
    log("sidebar width %d" % sidebar.width)

    # Workflow I from the project: load (modal), segment (modal)
    modal(bpy.ops.reliquary.load_project, filepath=PROJECT)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "scan" for o in bpy.data.objects))
    yield 0.5
    scene = bpy.context.scene
    settings = scene.reliquary
    modal(bpy.ops.reliquary.segment)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "component" for o in bpy.data.objects))
    for o in scene.objects:
        if o.get("reliquary_plane") or o.get("reliquary_plane_arrow") or o.get("reliquary_landmark_group"):
            o.hide_set(True)
    names = [c.name for c in settings.components]
    focus = FOCUS if FOCUS in names else ("wall-shelf-2" if "wall-shelf-2" in names else names[0])
    settings.active_component = names.index(focus)
    overview()
    shading("SOLID", "MATERIAL")
    yield 1.0
    screenshot("w2-01-mesh-settings")

    # Reconstruct all (worker thread; progress in the status bar)
    expected = len([n for n in names + [settings.remainder_name]
                    if meshes.component_object(scene, n) is not None
                    and (n != settings.remainder_name or settings.mesh_remainder)])
    modal(bpy.ops.reliquary.reconstruct_all)
    yield 2.0
    screenshot("w2-02-reconstructing")
    yield from wait_for(lambda: len(meshes.objects_of(scene, ("mesh",))) >= expected, 900)
    log("meshes: %s" % {o.name: len(o.data.polygons) for o in meshes.objects_of(scene, ("mesh",))})
    shading("MATERIAL")
    yield from shaders_compiled()
    screenshot("w2-03-meshes-material-preview")

    # Holes of the focus component: list, pick the biggest non-outer one -> framed
    with ui.override():
        assert bpy.ops.reliquary.find_holes() == {"FINISHED"}
    holes = list(settings.holes)
    log("holes of %s: %d (%s)" % (focus, len(holes), sorted({h.kind for h in holes})))
    assert holes, "no holes found"
    for o in scene.objects:
        if o.get("reliquary_kind") in ("mesh", "insert") and o.get("reliquary_component") != focus:
            o.hide_set(True)
    pick = [h for h in holes if h.kind in ("planar", "curved")] or holes
    shading("SOLID")
    settings.active_hole = pick[0].loop
    yield 1.0
    screenshot("w2-04-hole-framed")

    # Box faces: select the best-supported one, fill from it
    with ui.override():
        assert bpy.ops.reliquary.show_box_faces() == {"FINISHED"}
    faces = [o for o in scene.objects if o.get("reliquary_kind") == "box_face"]
    best = max(faces, key=lambda o: o["reliquary_points_near"])
    for o in scene.objects:
        o.select_set(False)
    best.select_set(True)
    bpy.context.view_layer.objects.active = best
    obj = meshes.mesh_object(scene, focus)
    c = np.mean([list(v) for v in obj.bound_box], axis=0)
    look(c, c + np.array([1.5, -3.5, 1.2]))
    yield 1.0
    screenshot("w2-05-box-faces")
    n_ins = len(meshes.objects_of(scene, ("insert",), component=focus))
    modal(bpy.ops.reliquary.fill_plane)
    yield from wait_for(lambda: len(meshes.objects_of(scene, ("insert",), component=focus)) > n_ins, 300)
    with ui.override():
        bpy.ops.reliquary.show_box_faces(hide=True)
    modal(bpy.ops.reliquary.close_holes)
    yield 3.0
    yield from wait_for(lambda: any(o.get("reliquary_insert") == "close" for o in
                                    meshes.objects_of(scene, ("insert",), component=focus)), 300)
    for o in meshes.objects_of(scene, ("insert",), component=focus):
        o.select_set(True)
    bpy.context.view_layer.objects.active = meshes.objects_of(scene, ("insert",), component=focus)[0]
    yield 1.0
    screenshot("w2-06-filled")

    # Merge, simplify, export, camera
    modal(bpy.ops.reliquary.merge)
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "model" for o in scene.objects), 600)
    for o in scene.objects:
        o.select_set(False)
    overview()
    shading("SOLID")
    yield 2.0
    screenshot("w2-07-model")
    modal(bpy.ops.reliquary.simplify)  # a worker-thread job in a window, like Merge
    yield from wait_for(lambda: any(o.get("reliquary_kind") == "web" for o in scene.objects), 600)
    with ui.override():
        assert bpy.ops.reliquary.export_web(filepath=os.path.join(OUT, "model.glb")) == {"FINISHED"}
        assert bpy.ops.reliquary.add_camera() == {"FINISHED"}
    shading("MATERIAL")
    yield from shaders_compiled()
    screenshot("w2-08-walkthrough-camera")
    ui.scroll_sidebar(60)  # down to the Finish panel: merge, web, camera, texture and site
    yield 1.0
    screenshot("w2-09-finish-panel")
    log("web model %d triangles, glb %d bytes" % (
        len([o for o in scene.objects if o.get("reliquary_kind") == "web"][0].data.polygons),
        os.path.getsize(os.path.join(OUT, "model.glb"))))


ui.run(workflow(), log, screenshot, "w2-failed")
