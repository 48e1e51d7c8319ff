"""Helpers shared by the UI tests that drive a real Blender window (under Xvfb): the largest 3D
view, a context override for it, screenshots, simulated clicks and a polling wait."""
import os
import sys
import time
import traceback

import bpy


def view3d():
    win = bpy.context.window_manager.windows[0]
    area = max((a for a in win.screen.areas if a.type == "VIEW_3D"), key=lambda a: a.width * a.height)
    region = [r for r in area.regions if r.type == "WINDOW"][0]
    return win, area, region


def override():
    win, area, region = view3d()
    return bpy.context.temp_override(window=win, area=area, region=region, screen=win.screen)


def screenshot(path):
    win, area, region = view3d()
    with bpy.context.temp_override(window=win, area=area, screen=win.screen):
        bpy.ops.screen.screenshot(filepath=path)


def click(x, y, button="LEFTMOUSE"):
    win, _, _ = view3d()
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=int(x), y=int(y))
    win.event_simulate(type=button, value="PRESS", x=int(x), y=int(y))
    win.event_simulate(type=button, value="RELEASE", x=int(x), y=int(y))


def wait_for(pred, timeout=120.0, step=0.2):
    """A generator for bpy.app.timers-driven tests: yields `step` until pred() is true."""
    t0 = time.monotonic()
    while not pred():
        if time.monotonic() - t0 > timeout:
            raise AssertionError("timed out waiting")
        yield step


def arguments(default_out):
    """The script's arguments after "--": (OUT made absolute and created, the other arguments)."""
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    out = os.path.abspath(argv[argv.index("--out") + 1]) if "--out" in argv else default_out
    rest = [a for i, a in enumerate(argv) if a != "--out" and (i == 0 or argv[i - 1] != "--out")]
    os.makedirs(out, exist_ok=True)
    return out, rest


def record_draws(classes, drawn):
    """Wraps each panel's draw to note when it last drew in `drawn` (a sidebar tab only draws its
    panels when it is the active one)."""
    def wrap(cls):
        orig = cls.draw

        def draw(self, context):
            drawn[cls.__name__] = time.monotonic()
            return orig(self, context)
        cls.draw = draw

    for cls in classes:
        wrap(cls)


def look(centre, eye, lens, clip_start=None):
    """Perspective view from `eye` at `centre` with a lens (mm); clip_start (m) when given."""
    import numpy as np
    from mathutils import Vector

    _, area, _ = view3d()
    rv3d = area.spaces.active.region_3d
    rv3d.view_perspective = "PERSP"
    centre, eye = np.asarray(centre, dtype=float), np.asarray(eye, dtype=float)
    rv3d.view_location = Vector(centre)
    rv3d.view_rotation = Vector(centre - eye).to_track_quat("-Z", "Y")
    rv3d.view_distance = float(np.linalg.norm(centre - eye))
    area.spaces.active.lens = lens
    if clip_start is not None:
        area.spaces.active.clip_start = clip_start


def open_sidebar(drawn, panel, widen):
    """A generator: closes the first-run splash (it takes all input), drags the sidebar's left edge
    `widen` px wider (the panels are readable at ~400 px) and clicks down its tab strip until
    `panel` draws (see record_draws). Returns the sidebar region."""
    win, area, _ = view3d()
    sidebar = [r for r in area.regions if r.type == "UI"][0]
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=area.x + 20, y=area.y + 20)
    win.event_simulate(type="ESC", value="PRESS", x=area.x + 20, y=area.y + 20)
    win.event_simulate(type="ESC", value="RELEASE", x=area.x + 20, y=area.y + 20)
    yield 0.5
    y = sidebar.y + sidebar.height // 2
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=sidebar.x + 1, y=y)
    yield 0.2
    win.event_simulate(type="LEFTMOUSE", value="PRESS", x=sidebar.x + 1, y=y)
    yield 0.2
    for step in range(1, widen // 15 + 1):
        win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=sidebar.x + 1 - 15 * step, y=y)
        yield 0.05
    win.event_simulate(type="LEFTMOUSE", value="RELEASE", x=sidebar.x + 1 - widen, y=y)
    yield 0.5
    sidebar = [r for r in area.regions if r.type == "UI"][0]
    # the tab strip is the sidebar's right edge
    for dy in range(15, 400, 15):
        if panel in drawn:
            break
        click(sidebar.x + sidebar.width - 8, sidebar.y + sidebar.height - dy)
        yield 0.3
    assert panel in drawn, "the Reliquary tab never drew"
    return sidebar


def run(steps, log, screenshot, failed="failed"):
    """Runs a generator of waits (seconds) on Blender's timers; exits 0 when it ends, 1 (after a
    screenshot named `failed`) when it raises."""
    def runner():
        try:
            return next(steps)
        except StopIteration:
            log("OK")
            os._exit(0)
        except Exception:
            traceback.print_exc()
            try:
                screenshot(failed)
            except Exception:
                pass
            log("FAILED")
            os._exit(1)

    bpy.app.timers.register(runner, first_interval=1.0)


def reporter(name, out):
    """(log, screenshot) for a UI script: log prints "name: msg"; screenshot(stem) writes out/stem.png."""
    def log(msg):
        print("%s: %s" % (name, msg), flush=True)

    def shot(stem):
        path = os.path.join(out, stem + ".png")
        screenshot(path)
        log("screenshot " + path)
    return log, shot


def clean_window(drawn, panel, widen):
    """A generator: an empty scene, the 3D view without floor and axes, the sidebar open and
    `widen` px wider on the Reliquary tab (until `panel` draws). Returns the sidebar region."""
    _, area, _ = view3d()
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    space = area.spaces.active
    space.show_region_ui = True
    overlay = space.overlay
    overlay.show_floor = overlay.show_axis_x = overlay.show_axis_y = False
    yield 0.5
    return (yield from open_sidebar(drawn, panel, widen))


def define_planes_and_components(project):
    """The project's cutting planes (fitted to the scene's landmark groups, or offset copies) and
    components (planes, sides, offsets) made by the operators a user presses, and its remainder."""
    for p in project["planes"]:
        with override():
            if "offset_of" in p:
                r = bpy.ops.reliquary.offset_plane("EXEC_DEFAULT", plane=p["offset_of"], distance=p["distance"],
                                                   name=p["name"])
            else:
                r = bpy.ops.reliquary.plane_from_landmarks(group=p["landmarks"], method=p["method"], flip=p["flip"])
        assert r == {"FINISHED"}, (p["name"], r)
    for c in project["components"]:
        with override():
            assert bpy.ops.reliquary.add_component(name=c["name"]) == {"FINISHED"}
            for u in c["planes"]:
                r = bpy.ops.reliquary.component_add_plane(plane=u["plane"], keep=u["keep"], offset=u["offset"])
                assert r == {"FINISHED"}, (c["name"], u, r)
    bpy.context.scene.reliquary.remainder_name = project["remainder"]


def aim_at(points, room_centre, lens=18.0):
    """Looks at the centre of `points` from inside the room (beyond its centre, so the surface
    meant is the front-most under the mouse); returns (window, region, region_3d)."""
    import numpy as np

    win, area, region = view3d()
    centre, room = np.mean(points, axis=0), np.asarray(room_centre, dtype=float)
    look(centre, room + 0.3 * (room - centre), lens=lens, clip_start=0.01)
    return win, region, area.spaces.active.region_3d


def scroll_sidebar(steps):
    """Scrolls the sidebar (mouse wheel over it): positive steps go down."""
    win, area, _ = view3d()
    sb = [r for r in area.regions if r.type == "UI"][0]
    x, y = sb.x + sb.width // 2, sb.y + sb.height // 2
    win.event_simulate(type="MOUSEMOVE", value="NOTHING", x=x, y=y)
    for _ in range(abs(steps)):
        kind = "WHEELDOWNMOUSE" if steps > 0 else "WHEELUPMOUSE"
        win.event_simulate(type=kind, value="PRESS", x=x, y=y)
