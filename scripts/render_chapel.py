"""Renders a simulated chapel (truth mesh and scan) with Blender's Workbench, for docs/.

    blender -b --factory-startup -P scripts/render_chapel.py -- OUT_DIR [DOCS_DIR]

OUT_DIR is a `python3 -m reliquary simulate` output (truth.ply, scan.ply, scene.json). Writes
chapel_truth.png, chapel_truth_interior.png, chapel_scan.png, chapel_scan_interior.png and
chapel_parts.png (truth coloured by part) into DOCS_DIR (default docs/). The roof is cut away in
the bird's-eye views so the shelves and stacks show.
"""
import json
import math
import os
import sys

import bpy
import numpy as np
from mathutils import Vector

argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
if not argv:
    sys.exit("usage: blender -b --factory-startup -P scripts/render_chapel.py -- OUT_DIR [DOCS_DIR]")
OUT = argv[0]
DOCS = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs")
os.makedirs(DOCS, exist_ok=True)
scene_doc = json.load(open(os.path.join(OUT, "scene.json")))
P = scene_doc["parameters"]
L, W, H = P["length"], P["width"], P["wall_height"]

PLY_TYPES = {"char": "i1", "uchar": "u1", "short": "<i2", "ushort": "<u2", "int": "<i4",
             "uint": "<u4", "float": "<f4", "double": "<f8"}


def read_binary_ply(path):
    """Vertices (structured array) and faces of a binary little-endian PLY written by Reliquary."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode("ascii").splitlines()
    elements, cur = [], None
    for line in header:
        w = line.split()
        if w[0] == "element":
            cur = [w[1], int(w[2]), []]
            elements.append(cur)
        elif w[0] == "property":
            cur[2].append((w[-1], w[1:-1]))
    vertex = face = None
    offset = end
    for name, count, props in elements:
        if name == "vertex":
            dtype = np.dtype([(p, PLY_TYPES[t[0]]) for p, t in props])
            vertex = np.frombuffer(data, dtype, count, offset)
            offset += dtype.itemsize * count
        elif name == "face":  # Reliquary writes "list uchar int vertex_indices" only
            dtype = np.dtype([("n", "u1"), ("i", "<i4", 3)])
            face = np.frombuffer(data, dtype, count, offset)["i"]
            offset += dtype.itemsize * count
    return vertex, face


def clear():
    bpy.ops.wm.read_factory_settings(use_empty=True)


def setup_render(lighting="STUDIO"):
    s = bpy.context.scene
    s.render.engine = "BLENDER_WORKBENCH"
    s.render.resolution_x, s.render.resolution_y = 1600, 1000
    s.render.film_transparent = False
    sh = s.display.shading
    sh.light = lighting
    sh.color_type = "VERTEX"
    sh.show_cavity = False
    sh.show_shadows = False
    s.world = bpy.data.worlds.new("w") if s.world is None else s.world
    s.world.color = (0.08, 0.08, 0.09)
    s.view_settings.view_transform = "Standard"


def camera(location, target, lens=18):
    cam = bpy.data.cameras.new("cam")
    cam.lens = lens
    cam.clip_start = 0.05
    obj = bpy.data.objects.new("cam", cam)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = location
    direction = Vector(target) - Vector(location)
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    bpy.context.scene.camera = obj
    return obj


def render(path):
    bpy.context.scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    print("wrote", path)


def mesh_object(name, verts, faces, colors):
    """A mesh with a per-vertex (point domain) byte colour attribute."""
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(verts))
    me.vertices.foreach_set("co", verts.astype(np.float32).ravel())
    me.loops.add(faces.size)
    me.loops.foreach_set("vertex_index", faces.astype(np.int32).ravel())
    me.polygons.add(len(faces))
    me.polygons.foreach_set("loop_start", np.arange(0, faces.size, 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(len(faces), 3, dtype=np.int32))
    me.update()
    attr = me.color_attributes.new("Col", "BYTE_COLOR", "POINT")
    rgba = np.ones((len(verts), 4), np.float32)
    rgba[:, :3] = colors / 255.0
    attr.data.foreach_set("color_srgb", rgba.ravel()) if hasattr(attr.data[0], "color_srgb") else \
        attr.data.foreach_set("color", rgba.ravel())
    me.color_attributes.active_color = attr
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def points_as_splats(xyz, rgb, size):
    """Each point becomes a small triangle facing +z-ish (Workbench does not draw bare points)."""
    n = len(xyz)
    offs = np.array([[-size, -size * 0.6, 0], [size, -size * 0.6, 0], [0, size, size * 0.6]], np.float32)
    # Alternate orientations so splats show on walls as well as floors.
    verts = np.empty((n, 3, 3), np.float32)
    rot = [np.eye(3), np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]]), np.array([[0, 0, 1], [0, 1, 0], [-1, 0, 0]])]
    for k in range(3):
        sel = slice(k, None, 3)
        verts[sel] = xyz[sel, None, :] + (offs @ rot[k].T)[None]
    faces = np.arange(3 * n, dtype=np.int32).reshape(n, 3)
    colors = np.repeat(rgb, 3, axis=0)
    return mesh_object("scan", verts.reshape(-1, 3), faces, colors)


BIRD = ((L * 0.5, -W * 0.55, H * 2.3), (L * 0.5, W * 0.45, 0.2))
INSIDE = ((0.35, W * 0.22, 1.75), (L * 0.75, W * 0.55, 1.0))
PART_COLORS = np.array([[200, 200, 200], [230, 160, 60], [120, 110, 100], [80, 140, 220], [60, 190, 190],
                        [90, 200, 90], [210, 90, 200], [220, 220, 80], [230, 70, 60], [160, 90, 230]], np.float32)

# Truth mesh: the built-in importer (bpy.ops.import_mesh.ply), roof cut away for the bird's eye.
for view, name, cut in ((BIRD, "chapel_truth.png", True), (INSIDE, "chapel_truth_interior.png", False)):
    clear()
    setup_render()
    bpy.ops.import_mesh.ply(filepath=os.path.join(OUT, "truth.ply"))
    obj = bpy.context.selected_objects[0]
    if cut:
        import bmesh
        bm = bmesh.new()
        bm.from_mesh(obj.data)
        bmesh.ops.delete(bm, geom=[f for f in bm.faces if f.calc_center_median().z > H + 0.01 or
                                   f.calc_center_median().y < -0.01 or
                                   (abs(f.calc_center_median().y) < 0.01 and f.calc_center_median().z > 0.05 and
                                    abs(f.normal.y) > 0.5)], context="FACES")
        bm.to_mesh(obj.data)
    camera(*view)
    render(os.path.join(DOCS, name))

# Truth coloured by part (own reader: the importer drops the part labels).
clear()
setup_render()
v, f = read_binary_ply(os.path.join(OUT, "truth.ply"))
xyz = np.stack([v["x"], v["y"], v["z"]], 1)
keep = ~(np.all(xyz[f][:, :, 2] > H + 0.01, axis=1) | np.all(xyz[f][:, :, 1] < -0.01, axis=1))
mesh_object("parts", xyz, f[keep], PART_COLORS[v["part"]])
camera(*BIRD)
render(os.path.join(DOCS, "chapel_parts.png"))

# The scan, as coloured splats.
v, _ = read_binary_ply(os.path.join(OUT, "scan.ply"))
xyz = np.stack([v["x"], v["y"], v["z"]], 1).astype(np.float32)
rgb = np.stack([v["red"], v["green"], v["blue"]], 1).astype(np.float32)
for view, name, cut in ((BIRD, "chapel_scan.png", True), (INSIDE, "chapel_scan_interior.png", False)):
    clear()
    setup_render("FLAT")
    sel = xyz[:, 2] < H + 0.01 if cut else np.ones(len(xyz), bool)
    if cut:
        sel &= ~((xyz[:, 1] < 0.03) & (xyz[:, 2] > 0.05))  # the south wall, to look in
        sel &= xyz[:, 1] > -0.01  # and the entrance passage
    points_as_splats(xyz[sel], rgb[sel], 0.012 if cut else 0.008)
    camera(*view)
    render(os.path.join(DOCS, name))
