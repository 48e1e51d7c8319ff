"""Background test: Export Web Walkthrough on a box room (blender/web.py).

A fine room as the merged model, a coarse one as the web model, the walkthrough camera, two
annotation empties: the site has both levels, the camera and annotations in the glTF frame, and
the web level carries the baked texture (texture_bake; its quality is tests/python/
test_texture_bake.py's). A cancelled export (the JobOperator's cancel_after, what Esc does on the
worker thread) leaves the earlier site, the scene and the folder's parent as they were.
"""
import json
import os
import shutil
import struct
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "web"))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.fresh_scene()
_setup.register()
from reliquary.blender import finish, objects, web  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402
from room import box_room  # noqa: E402

ctx = bpy.context
v, f, c = box_room(cells=0.1)
full = objects.create_mesh_object(ctx, "Model", Mesh(v, f, colors=c), objects.MODEL, "model")
v2, f2, c2 = box_room(cells=1.0)
coarse = objects.create_mesh_object(ctx, "Model-web", Mesh(v2, f2, colors=c2), objects.MODEL, "web")
view = finish.walkthrough_view(v, f)
finish.add_camera(ctx, view)
web.add_annotation(ctx, "Shelf", "crania", (3.0, 3.9, 1.2))
web.add_annotation(ctx, "Door", "west", (0.0, 2.0, 1.5))

ann = web.scene_annotations(ctx.scene)
assert [(a["label"], a["text"]) for a in ann] == [("Door", "west"), ("Shelf", "crania")], ann
np.testing.assert_allclose([a["position"] for a in ann], [[0.0, 2.0, 1.5], [3.0, 3.9, 1.2]], atol=1e-6)
cam = web.scene_camera(ctx.scene)
assert abs(cam["eye_height"] - 1.6) < 1e-6 and abs(cam["direction"][2]) < 1e-6, cam

out = os.path.join(tempfile.mkdtemp(prefix="reliquary-webexport-"), "site")
# an unsaved .blend with no project or scan file to stand beside: a relative folder is refused; an absolute one works
try:
    bpy.ops.reliquary.export_web_site(directory="//web")
    raise AssertionError("an unsaved .blend with a relative folder must be refused")
except RuntimeError as exc:
    assert "save the .blend or the project first" in str(exc), exc
state = lambda: ({o.name: (len(o.data.uv_layers), [m.name for m in o.data.materials]) for o in (full, coarse)},
                 len(bpy.data.images), len(bpy.data.materials))
scene_before = state()
assert bpy.ops.reliquary.export_web_site(directory=out, title="Box", bake=True, texture_size=256) == {"FINISHED"}
site = json.load(open(os.path.join(out, "site.json")))
assert site["title"] == "Box"
assert [lv["file"] for lv in site["levels"]] == ["web.glb", "full.glb"] and site["levels"][0]["textured"]
assert site["levels"][1]["triangles"] == len(f) and site["levels"][0]["triangles"] == len(f2)
assert [a["label"] for a in site["annotations"]] == ["Door", "Shelf"]
np.testing.assert_allclose(site["annotations"][1]["position"], [3.0, 1.2, -3.9], atol=1e-6)
np.testing.assert_allclose(site["camera"]["position"], [view["location"][0], view["location"][2], -view["location"][1]], atol=1e-5)
doc_len = struct.unpack_from("<I", open(os.path.join(out, "web.glb"), "rb").read(16), 12)[0]
doc = json.loads(open(os.path.join(out, "web.glb"), "rb").read()[20:20 + doc_len])
prim = doc["meshes"][0]["primitives"][0]
assert doc["images"][0]["mimeType"] == "image/png" and "TEXCOORD_0" in prim["attributes"], doc["images"]
assert "COLOR_0" not in prim["attributes"] and doc["samplers"][0]["minFilter"] == 9729  # LINEAR: no mipmaps
assert state() == scene_before, "the export changed the scene"
print("web export OK: %s, %d bytes" % (out, sum(os.path.getsize(os.path.join(out, n)) for n in os.listdir(out))))

# no bake/texture_size given: the project's finish.texture decides (0: vertex colours only)
plain = os.path.join(os.path.dirname(out), "plain")
bpy.context.scene.reliquary.finish.texture = 0
assert bpy.ops.reliquary.export_web_site(directory=plain) == {"FINISHED"}
assert not json.load(open(os.path.join(plain, "site.json")))["levels"][0]["textured"]
bpy.context.scene.reliquary.finish.texture = 2048
shutil.rmtree(plain)

# cancel (Esc, on the worker thread; here cancel_after): the earlier site stays, nothing is left behind
files = {n: open(os.path.join(out, n), "rb").read() for n in os.listdir(out)}
parent = sorted(os.listdir(os.path.dirname(out)))
for at in (0.1, 0.5, 0.95):
    assert bpy.ops.reliquary.export_web_site(directory=out, title="Other", bake=True, texture_size=256,
                                             cancel_after=at) == {"CANCELLED"}, at
    assert {n: open(os.path.join(out, n), "rb").read() for n in os.listdir(out)} == files, at
    assert sorted(os.listdir(os.path.dirname(out))) == parent, (at, os.listdir(os.path.dirname(out)))
fresh = os.path.join(os.path.dirname(out), "fresh")
assert bpy.ops.reliquary.export_web_site(directory=fresh, bake=False, cancel_after=0.5) == {"CANCELLED"}
assert not os.path.exists(fresh) and sorted(os.listdir(os.path.dirname(out))) == parent
assert state() == scene_before
print("cancelled export OK: the earlier site unchanged, no temporary folder left")

# `reliquary web MODEL.glb`: the .glb that Export Web Model writes reads back (website.read_glb)
# with the model's positions (z up again) and colours
from reliquary import website  # noqa: E402

glb = finish.export_glb(ctx, coarse, os.path.join(os.path.dirname(out), "coarse.glb"))
back = website.read_glb(glb)
assert len(back.faces) == len(f2), (len(back.faces), len(f2))
src = {tuple(np.round(p, 4)): tuple(col) for p, col in zip(v2.astype(np.float64), c2)}
got = {tuple(np.round(p, 4)): tuple(col) for p, col in zip(back.vertices.astype(np.float64), back.colors)}
assert set(got) == set(src), "positions differ"
worst = max(max(abs(int(a) - int(b)) for a, b in zip(got[k], src[k])) for k in src)
assert worst <= 1, worst  # sRGB bytes -> the exporter's linear floats -> bytes again
print("read_glb of Blender's export OK (colour error <= %d)" % worst)
