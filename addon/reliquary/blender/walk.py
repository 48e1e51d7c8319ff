"""Walking the walkthrough camera through the model with gravity and collision.

Blender's own walk navigation (Shift+`) has gravity (viewport.set_walk_navigation sets it up at
eye height) but walks through walls; this modal tool moves the scene camera with W/A/S/D or the
arrow keys and the mouse, and every step goes through walkthrough.Walker (ray casts against the
model): walls and objects stop it, the floor carries it, steps up and down are followed.
"""
import math

import bpy
import numpy as np

from .viewport import View3DTool

WALK_SPEED = 1.4  # m/s
TURN = 0.004  # radians per pixel of mouse movement
KEYS = {"W": (1, 0), "UP_ARROW": (1, 0), "S": (-1, 0), "DOWN_ARROW": (-1, 0),
        "D": (0, 1), "RIGHT_ARROW": (0, 1), "A": (0, -1), "LEFT_ARROW": (0, -1)}


def walk_target(scene):
    """The mesh object walked on: the web model, else the merged model, else the only component mesh."""
    from .finish import model_object
    from .objects import objects_of

    obj = model_object(scene)
    if obj is None:
        pieces = objects_of(scene, ("mesh",))
        obj = pieces[0] if len(pieces) == 1 else None
    return obj


def make_walker(scene):
    from ..walkthrough import Walker
    from .objects import object_mesh

    obj = walk_target(scene)
    if obj is None:
        raise ValueError("walk: merge the model first")
    from ..walkthrough import EYE_HEIGHT

    m = object_mesh(obj)
    cam = scene.camera
    eye = float(cam.location.z - cam["reliquary_floor_z"]) if cam is not None and "reliquary_floor_z" in cam else 0.0
    return Walker(m.vertices, m.faces, eye_height=eye if eye > 0.1 else EYE_HEIGHT)


def heading(cam):
    """(yaw, pitch) of a camera rotated as finish.add_camera does (yaw 0: looking along +x)."""
    e = cam.rotation_euler
    return e.z + math.pi / 2, e.x - math.pi / 2


def set_heading(cam, yaw, pitch):
    cam.rotation_mode = "XYZ"
    cam.rotation_euler = (math.pi / 2 + max(-1.4, min(1.4, pitch)), 0.0, yaw - math.pi / 2)


def step_camera(cam, walker, forward, right, distance):
    """Moves the camera `distance` m along its heading (forward, right in {-1, 0, 1}); returns the
    new location. The walker blocks walls and keeps the eye above the floor."""
    yaw, _ = heading(cam)
    f = np.array([math.cos(yaw), math.sin(yaw)])
    r = np.array([math.sin(yaw), -math.cos(yaw)])
    move = forward * f + right * r
    n = np.linalg.norm(move)
    if n > 0:
        move *= distance / n
    p = walker.step(np.array(cam.location, dtype=np.float64), move)
    cam.location = [float(x) for x in p]
    return p


class RELIQUARY_OT_walk(View3DTool, bpy.types.Operator):
    """Walk the walkthrough camera through the model: W/A/S/D or arrows move, the mouse turns; walls stop you and the floor carries you (Esc / right-click / Enter: done)"""

    bl_idname = "reliquary.walk"
    bl_label = "Walk (gravity, collision)"


    def invoke(self, context, event):
        cam = context.scene.camera
        if cam is None:
            self.report({"ERROR"}, "walk: add the walkthrough camera first")
            return {"CANCELLED"}
        try:
            self._walker = make_walker(context.scene)
        except (ValueError, RuntimeError) as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        cam.location = [float(x) for x in self._walker.step(np.array(cam.location, dtype=np.float64), (0.0, 0.0))]
        self._held = set()
        self._mouse = None
        context.space_data.region_3d.view_perspective = "CAMERA"
        self._timer = context.window_manager.event_timer_add(1 / 30, window=context.window)
        self._last = None
        context.area.header_text_set("Walk: W/A/S/D or arrows move, mouse turns; walls stop you; "
                                     "Esc / right-click / Enter: done")
        context.window_manager.modal_handler_add(self)
        return {"RUNNING_MODAL"}

    def _end(self, context):
        context.window_manager.event_timer_remove(self._timer)
        context.area.header_text_set(None)

    def modal(self, context, event):
        import time

        cam = context.scene.camera
        if cam is None:
            self._end(context)
            return {"CANCELLED"}
        if event.type in {"ESC", "RIGHTMOUSE", "RET"} and event.value == "PRESS":
            self._end(context)
            return {"FINISHED"}
        if event.type in KEYS:
            if event.value == "PRESS":
                self._held.add(event.type)
            elif event.value == "RELEASE":
                self._held.discard(event.type)
            return {"RUNNING_MODAL"}
        if event.type == "MOUSEMOVE":
            xy = (event.mouse_x, event.mouse_y)
            if self._mouse is not None:
                yaw, pitch = heading(cam)
                set_heading(cam, yaw - TURN * (xy[0] - self._mouse[0]), pitch + TURN * (xy[1] - self._mouse[1]))
            self._mouse = xy
            return {"RUNNING_MODAL"}
        if event.type == "TIMER":
            now = time.monotonic()
            dt = 0.0 if self._last is None else min(0.2, now - self._last)
            self._last = now
            fwd = sum(KEYS[k][0] for k in self._held)
            right = sum(KEYS[k][1] for k in self._held)
            if (fwd or right) and dt > 0:
                step_camera(cam, self._walker, fwd, right, WALK_SPEED * dt)
            return {"RUNNING_MODAL"}
        return {"RUNNING_MODAL"} if event.type in {"LEFTMOUSE"} else {"PASS_THROUGH"}


classes = (RELIQUARY_OT_walk,)
