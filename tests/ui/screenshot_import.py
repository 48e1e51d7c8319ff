"""UI check under Xvfb: import the sample scan, open the Reliquary tab, take a screenshot.

    xvfb-run -s "-screen 0 1600x1000x24" blender --factory-startup -P tests/ui/screenshot_import.py -- OUT.png
"""
import os
import sys

import bpy

SOURCE_DIR = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE_DIR, "addon"))
out = sys.argv[sys.argv.index("--") + 1] if "--" in sys.argv else "/tmp/reliquary_import.png"

import reliquary  # noqa: E402

reliquary.register()
bpy.context.preferences.view.show_splash = False


def view3d():
    for window in bpy.context.window_manager.windows:
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                return window, area
    raise RuntimeError("no 3D view")


def step_import():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    window, area = view3d()
    with bpy.context.temp_override(window=window, area=area):
        print("import:", bpy.ops.reliquary.import_scan(
            "EXEC_DEFAULT", filepath=os.path.join(SOURCE_DIR, "assets/sample/room.pts")))
    return None


def step_frame():
    if "room" not in bpy.data.objects:
        return 0.5  # the import job is still running; poll again
    bpy.app.timers.register(step_shot, first_interval=4.0)
    window, area = view3d()
    region = [r for r in area.regions if r.type == "WINDOW"][0]
    space = area.spaces.active
    space.show_region_ui = True
    space.shading.type = "SOLID"
    space.shading.color_type = "VERTEX"
    for o in bpy.context.view_layer.objects:
        o.select_set(False)
    # Frame the scan: look at its bounding-box centre from a distance that fits it.
    import mathutils
    obj = bpy.data.objects["room"]
    corners = [obj.matrix_world @ mathutils.Vector(c) for c in obj.bound_box]
    centre = sum(corners, mathutils.Vector()) / 8
    r3d = space.region_3d
    r3d.view_location = centre
    r3d.view_distance = max((c - centre).length for c in corners) * 3.0
    print("frame:", tuple(centre), r3d.view_distance, [o.name for o in bpy.context.selected_objects])
    with bpy.context.temp_override(window=window, area=area, region=region):
        bpy.ops.wm.redraw_timer(type="DRAW_WIN_SWAP", iterations=3)
    for r in area.regions:
        if r.type == "UI":
            try:
                r.active_panel_category = "Reliquary"
            except Exception:
                pass
    return None


def step_shot():
    window, area = view3d()
    with bpy.context.temp_override(window=window, area=area):
        bpy.ops.wm.redraw_timer(type="DRAW_WIN_SWAP", iterations=3)
        bpy.ops.screen.screenshot(filepath=out)
    print("screenshot:", out, [o.name for o in bpy.data.objects])
    bpy.ops.wm.quit_blender()
    return None


bpy.app.timers.register(step_import, first_interval=1.0)
bpy.app.timers.register(step_frame, first_interval=3.0)
