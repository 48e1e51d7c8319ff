"""Helpers shared by the UI tests that drive a real Blender window (under Xvfb): the largest 3D
view, a context override for it, screenshots, simulated clicks and a polling wait."""
import time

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
