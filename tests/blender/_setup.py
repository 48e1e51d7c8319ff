"""Shared by the Blender background tests: puts the add-on on sys.path and registers it."""
import os
import sys

SOURCE_DIR = os.environ.get("RELIQUARY_SOURCE_DIR") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(SOURCE_DIR, "addon"))


def register():
    import reliquary

    reliquary.register()
    return reliquary


SAMPLE = os.path.join(SOURCE_DIR, "assets", "sample", "room.pts")
# The sample room (world = local to the scene offset): floor z = -10, walls x = 0, x = 4, y = 0,
# y = 3 up to z = -7.5, a plinth top 1.5..2.5 x 1.2..1.8 at z = -9.4.
FLOOR_Z = -10.0


def fresh_scene():
    """An empty scene with the add-on registered, its cache folder fresh."""
    import bpy

    bpy.ops.wm.read_factory_settings(use_empty=True)
    return bpy.context.scene


def import_sample(preview_points=10000):
    import bpy

    result = bpy.ops.reliquary.import_scan(filepath=SAMPLE, preview_points=preview_points)
    assert result == {"FINISHED"}, result
    return bpy.data.objects["room"]


def add_landmarks(group, rays):
    """Landmarks from a list of (origin, direction) world rays."""
    import bpy

    for origin, direction in rays:
        r = bpy.ops.reliquary.add_landmark(group=group, origin=origin, direction=direction)
        assert r == {"FINISHED"}, r


def down(x, y):
    return ((x, y, -5.0), (0.0, 0.0, -1.0))


def towards_minus_x(y, z):
    return ((2.0, y, z), (-1.0, 0.0, 0.0))


def floor_and_wall_planes(floor_rays):
    """Landmark groups "floor" (from floor_rays) and "wall-x0" (three rays onto the x = 0 wall), and
    a plane fitted to each with the default method."""
    import bpy

    add_landmarks("floor", floor_rays)
    add_landmarks("wall-x0", [towards_minus_x(0.5, -9.5), towards_minus_x(2.5, -9.5), towards_minus_x(1.5, -8.0)])
    assert bpy.ops.reliquary.plane_from_landmarks(group="floor") == {"FINISHED"}
    assert bpy.ops.reliquary.plane_from_landmarks(group="wall-x0") == {"FINISHED"}


def full_cloud(obj):
    """The full-resolution cloud behind a preview (positions local to the scene offset)."""
    import bpy

    from reliquary import cloud as cloud_io

    return cloud_io.read(bpy.path.abspath(obj["reliquary_cache"]),
                         offset=list(bpy.context.scene["reliquary_offset"]))


def world(obj, positions):
    import numpy as np

    m = np.array([list(r) for r in obj.matrix_world])
    return np.asarray(positions, dtype=np.float64) @ m[:3, :3].T + m[:3, 3]


def reconstruct(project_path, out, blender=True, timeout=900):
    """report.json of a headless run on a project: scripts/reconstruct.py in a Blender child
    (blender=True) or `reliquary reconstruct` (Debian's python3); a failed run fails the test."""
    import json
    import subprocess

    import bpy

    if blender:
        cmd = [bpy.app.binary_path, "-b", "--factory-startup", "-P", os.path.join(SOURCE_DIR, "scripts", "reconstruct.py"),
               "--", project_path, "--out", out]
    else:
        cmd = ["/usr/bin/python3", "-m", "reliquary", "reconstruct", project_path, "--out", out]
    r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                       env=dict(os.environ, PYTHONPATH=os.path.join(SOURCE_DIR, "addon")))
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    with open(os.path.join(out, "report.json"), encoding="utf-8") as f:
        return json.load(f)
