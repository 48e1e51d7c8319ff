"""Renders the finished model of a headless run next to the simulator's truth, for docs/.

    blender -b --factory-startup -P scripts/render_model_vs_truth.py -- RUN_DIR/NAME.blend TRUTH.ply OUT.png

Opens the .blend written by scripts/reconstruct.py, takes its merged model ("Model"), loads the
truth mesh with its colours, and renders both with Workbench (vertex colours, studio light) from
the same interior viewpoints: left the model, right the truth, one row per view.
"""
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "addon"))

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if len(argv) < 3:
    sys.exit("usage: blender -b --factory-startup -P scripts/render_model_vs_truth.py -- RUN.blend TRUTH.ply OUT.png")
BLEND, TRUTH, OUT = (os.path.abspath(a) for a in argv[:3])
# (eye, target) in the chapel frame: the north shelves from the south-west, the aisle to the east
VIEWS = [((1.2, 0.7, 2.1), (5.0, 4.4, 1.1)), ((0.6, 2.25, 1.6), (9.0, 2.25, 1.2))]
W, H = 800, 520

bpy.ops.wm.open_mainfile(filepath=BLEND)
import reliquary  # noqa: E402

reliquary.register()
from reliquary import cloud as cloud_io  # noqa: E402
from reliquary.blender import objects as meshes  # noqa: E402  (the object helpers)
from reliquary.reconstruction import Mesh  # noqa: E402

scene = bpy.context.scene
model = [o for o in scene.objects if o.get("reliquary_kind") == "model"][0]
offset = np.array(scene.get("reliquary_offset", [0.0, 0.0, 0.0]), dtype=np.float64)
t = cloud_io.read(TRUTH)
tv = (t.positions.astype(np.float64) + t.offset - offset).astype(np.float32)
truth = bpy.data.objects.new("truth", meshes.build_mesh_data("truth", Mesh(tv, t.faces, offset, t.colors)))
scene.collection.objects.link(truth)
for o in scene.objects:
    o.hide_render = o not in (model, truth)
model.hide_set(False)
scene.render.engine = "BLENDER_WORKBENCH"
shading = scene.display.shading
shading.light = "STUDIO"
shading.color_type = "VERTEX"
scene.render.resolution_x, scene.render.resolution_y = W, H
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
cam = bpy.data.objects.new("render-cam", bpy.data.cameras.new("render-cam"))
cam.data.lens = 16.0
cam.data.clip_start = 0.05
scene.collection.objects.link(cam)
scene.camera = cam

rows = []
tmp = os.path.join(os.path.dirname(OUT), ".render_tmp.png")
for eye, target in VIEWS:
    cam.location = Vector(eye) - Vector(offset)
    cam.rotation_euler = (Vector(target) - Vector(eye)).to_track_quat("-Z", "Y").to_euler()
    row = []
    for shown in (model, truth):
        model.hide_render, truth.hide_render = shown is not model, shown is not truth
        scene.render.filepath = tmp
        bpy.ops.render.render(write_still=True)
        img = bpy.data.images.load(tmp, check_existing=False)
        px = np.array(img.pixels[:], dtype=np.float32).reshape(H, W, 4)
        bpy.data.images.remove(img)
        row.append(px)
    rows.append(np.concatenate([row[0], np.ones((H, 8, 4), np.float32), row[1]], axis=1))
os.remove(tmp)
gap = np.ones((8, rows[0].shape[1], 4), np.float32)
sheet = np.concatenate(sum(([r, gap] for r in rows[::-1]), [])[:-1])  # image rows run bottom-up
img = bpy.data.images.new("sheet", sheet.shape[1], sheet.shape[0], alpha=True)
img.pixels = sheet.ravel()
img.filepath_raw = OUT
img.file_format = "PNG"
img.save()
print("render_model_vs_truth: wrote %s (left: the model, %d triangles; right: the truth)" % (OUT, len(model.data.polygons)))
