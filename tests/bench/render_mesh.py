"""Renders a coloured PLY mesh head-on with Blender's Workbench (vertex colours, flat light).

  blender -b --factory-startup --python tests/bench/render_mesh.py -- IN.ply OUT.png [--axis y] [--size 1200]

The orthographic camera looks along +axis at the mesh's bounding box (the wall seen from the room).
"""
import sys

import bpy
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:]
src, dst = argv[0], argv[1]
axis = argv[argv.index("--axis") + 1] if "--axis" in argv else "y"
size = int(argv[argv.index("--size") + 1]) if "--size" in argv else 1200

bpy.ops.wm.read_factory_settings(use_empty=True)
bpy.ops.import_mesh.ply(filepath=src)
obj = bpy.context.selected_objects[0]
lo = Vector([min(v.co[i] for v in obj.data.vertices) for i in range(3)])
hi = Vector([max(v.co[i] for v in obj.data.vertices) for i in range(3)])
centre = (lo + hi) / 2
scene = bpy.context.scene
cam_data = bpy.data.cameras.new("cam")
cam_data.type = "ORTHO"
cam = bpy.data.objects.new("cam", cam_data)
scene.collection.objects.link(cam)
scene.camera = cam
k = "xyz".index(axis)
d = Vector((0, 0, 0))
d[k] = 1.0
cam.location = centre - d * (hi[k] - lo[k] + 5.0)
cam.rotation_euler = (-d).to_track_quat("Z", "Y").to_euler()
extent = [hi[i] - lo[i] for i in range(3) if i != k]
cam_data.ortho_scale = max(extent) * 1.05
cam_data.clip_end = 1000
scene.render.engine = "BLENDER_WORKBENCH"
scene.display.shading.light = "FLAT"
scene.display.shading.color_type = "VERTEX"
scene.display.shading.show_backface_culling = False
scene.render.resolution_x = size
scene.render.resolution_y = int(size * min(extent) / max(extent)) if extent[0] >= extent[1] else size
if extent[0] < extent[1]:
    scene.render.resolution_x = int(size * extent[0] / extent[1])
scene.render.film_transparent = False
scene.world = bpy.data.worlds.new("w")
scene.world.color = (1, 1, 1)
scene.render.filepath = dst
bpy.ops.render.render(write_still=True)
