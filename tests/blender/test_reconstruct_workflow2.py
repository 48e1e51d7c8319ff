"""Background test: the headless Workflow II (scripts/reconstruct.py) on the sample room with mesh,
holes and finish settings: every step in the report, the .blend holds the meshes, inserts, the
merged model (no non-manifold edges, native mesh_topology), the web model and the camera; the
.glb loads back through Blender's glTF importer with its colours; a failing step exits 2.

The sample room has no simulator truth, so the evaluator step gets a hand-made one: the room's
floor and four walls (the surfaces its points were drawn from) as a triangulated box.
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
from reliquary import cloud as cloud_io  # noqa: E402
from reliquary import native  # noqa: E402
from reliquary.reconstruction import Mesh  # noqa: E402

SCRIPT = os.path.join(_setup.SOURCE_DIR, "scripts", "reconstruct.py")
ROOM = os.path.join(_setup.SOURCE_DIR, "assets", "sample", "room_project.json")
tmp = tempfile.mkdtemp(prefix="reliquary-headless2-")

# truth: floor 4 x 3 m at z -10 and walls to z -7.5, in survey coordinates (the project's offset)
project = json.load(open(ROOM))
offset = np.array(project["offset"])
g = np.stack(np.meshgrid(np.linspace(0, 1, 21), np.linspace(0, 1, 21), indexing="ij"), -1).reshape(-1, 2)
quads = [((0, 0, -10), (4, 0, 0), (0, 3, 0)), ((0, 0, -10), (4, 0, 0), (0, 0, 2.5)), ((0, 3, -10), (4, 0, 0), (0, 0, 2.5)),
         ((0, 0, -10), (0, 3, 0), (0, 0, 2.5)), ((4, 0, -10), (0, 3, 0), (0, 0, 2.5))]
V, F = [], []
for o, u, v in quads:
    base = sum(len(x) for x in V)
    V.append(np.asarray(o) + g[:, :1] * np.asarray(u) + g[:, 1:] * np.asarray(v))
    i = np.arange(20)[:, None] * 21 + np.arange(20)[None, :]
    F.append(base + np.concatenate([np.stack([i, i + 21, i + 1], -1), np.stack([i + 1, i + 21, i + 22], -1)]).reshape(-1, 3))
truth = Mesh(np.concatenate(V).astype(np.float32), np.concatenate(F), offset)
cloud_io.write(os.path.join(tmp, "truth.ply"), truth.to_cloud())

# a user-made patch for the west wall (x = 0): a 1 x 1 m grid 2 cm off it, slightly turned
pg = g * 1.0
pv = np.stack([0.02 + 0.02 * pg[:, 0], 1.0 + pg[:, 0], -9.5 + pg[:, 1]], -1)
i = np.arange(20)[:, None] * 21 + np.arange(20)[None, :]
pf = np.concatenate([np.stack([i, i + 21, i + 1], -1), np.stack([i + 1, i + 21, i + 22], -1)]).reshape(-1, 3)
cloud_io.write(os.path.join(tmp, "patch.ply"), Mesh(pv.astype(np.float32), pf, offset).to_cloud())

project["scans"][0]["path"] = os.path.join(os.path.dirname(ROOM), project["scans"][0]["path"])
for c in project["components"]:
    c["mesh"] = {"sampling": "poisson", "size": 0.03, "radii": [2.0, 4.0], "min_component": 20}
    c["holes"] = {"close_max_edges": 30}
project["components"][0]["holes"]["fill"] = [{"face": "auto", "mode": "holes"}]
project["components"][1]["holes"]["patches"] = [{"path": "patch.ply", "support": 0.2}]
project["remainder_mesh"] = {"sampling": "none", "radii": [1.5, 3.0], "min_component": 10}
project["finish"] = {"simplify_faces": 20000, "camera": True, "truth": "truth.ply", "tau": 0.01, "web": True}
project["annotations"] = [{"label": "Plinth", "text": "the block in the middle", "position": [2.0, 1.5, -9.5]}]
path = os.path.join(tmp, "room2.json")
json.dump(project, open(path, "w"), indent=1)

out = os.path.join(tmp, "out")
report = _setup.reconstruct(path, out)
steps = [s["step"] for s in report["steps"]]
names = ["ground", "wall-west", "wall-east", "wall-south", "wall-north", "plinth"]
expected = ["import", "pose", "planes", "segment"] + [x for n in names for x in ("mesh " + n, "holes " + n)] + [
    "merge", "seams", "simplify", "camera", "evaluate", "export", "web texture", "web", "scene", "export glb"]
assert steps == expected, steps
for s in report["steps"]:
    assert s["time_s"] >= 0 and s.get("peak_mb", 1) > 0, s
mesh_steps = {s["step"]: s for s in report["steps"]}
assert all(mesh_steps["mesh " + n]["triangles"] > 300 for n in names), mesh_steps
assert all("holes_found" in mesh_steps["holes " + n] and "holes_filled" in mesh_steps["holes " + n] for n in names)
assert "wall-west-patch-patch.ply" in report["holes"]["wall-west"]["inserts"], report["holes"]["wall-west"]
assert report["model"]["nonmanifold_edges"] == 0 and report["model"]["pieces"] >= 6, report["model"]
assert abs(report["web"]["triangles"] - 20000) < 1000, report["web"]
ev = report["evaluation"]["figures"]
model_inserts = set(report["model"]["inserts"])  # the seams step's own inserts, evaluated on their own
assert all(n == "model-seams" or n.startswith("model-close-") for n in model_inserts), model_inserts  # small, 01, ...
assert report["seams"]["after"]["nonmanifold_edges"] == 0
assert set(ev) == set(names) | {"model"} | model_inserts, ev.keys()
assert ev["model"]["precision"] > 0.9 and ev["model"]["recall"] > 0.8, ev["model"]
assert ev["ground"]["recall"] > 0.9, ev["ground"]
glb = os.path.join(out, "room.glb")
assert report["glb"] == glb and os.path.getsize(glb) > 10000
assert report["model_ply"] == os.path.join(out, "room_model.ply")
site = json.load(open(os.path.join(out, "web", "site.json")))  # the walkthrough site, as finish.web asks
assert [a["label"] for a in site["annotations"]] == ["Plinth"] and os.path.isfile(os.path.join(out, "web", "index.html"))
assert site["levels"][0]["textured"] and not site["levels"][1]["textured"], site["levels"]  # finish.texture's default

# `reliquary reconstruct` (no Blender) on the same project: the same model, the same report schema
cli_report = _setup.reconstruct(path, os.path.join(tmp, "cli"), blender=False)
a, b = cloud_io.read(report["model_ply"]), cloud_io.read(cli_report["model_ply"])
np.testing.assert_array_equal(a.faces, b.faces)
np.testing.assert_array_equal(a.world_positions(), b.world_positions())
np.testing.assert_array_equal(a.colors, b.colors)
assert cli_report["evaluation"]["figures"] == report["evaluation"]["figures"]
assert [s["step"] for s in cli_report["steps"]] == [x for x in expected if x not in ("scene", "export glb")]
assert set(report) - set(cli_report) == {"blend"}, set(report) ^ set(cli_report)
assert os.path.getsize(cli_report["glb"]) > 10000

# the .blend: meshes, inserts, model, web model, camera
bpy.ops.wm.open_mainfile(filepath=os.path.join(out, "room.blend"))
scene = bpy.context.scene
kinds = {}
for o in scene.objects:
    kinds.setdefault(o.get("reliquary_kind"), []).append(o)
assert sorted(o["reliquary_component"] for o in kinds["mesh"]) == sorted(names)
assert any(o.get("reliquary_insert") == "fill" for o in kinds["insert"]), [o.name for o in kinds["insert"]]
assert {o.name for o in kinds["insert"] if o.get("reliquary_component") == "model"} == model_inserts
patch = [o for o in kinds["insert"] if o.get("reliquary_insert") == "patch"][0]
pv_fit = np.array([v.co for v in patch.data.vertices])
assert np.abs(pv_fit[:, 0]).max() < 0.01, "the patch was fitted onto the wall (x = 0)"
model = kinds["model"][0]
assert len(model.data.polygons) == report["model"]["triangles"]
me = model.data
v = np.empty(3 * len(me.vertices), dtype=np.float32)
me.vertices.foreach_get("co", v)
f = np.empty(3 * len(me.polygons), dtype=np.int32)
me.polygons.foreach_get("vertices", f)
topo = native.load().mesh_topology(v.reshape(-1, 3), f.reshape(-1, 3))
assert topo["nonmanifold_edges"] == 0 and topo["triangles"] == len(me.polygons), topo
assert "Col" in me.color_attributes
assert len(kinds["web"][0].data.polygons) == report["web"]["triangles"]
assert scene.camera is not None and scene.camera.get("reliquary_kind") == "camera"
assert abs(scene.camera.location.z - (_setup.FLOOR_Z + 1.6)) < 0.05

# the .glb through Blender's importer
bpy.ops.wm.read_factory_settings(use_empty=True)
assert "bool" in np.__dict__, "the add-on's register() restores np.bool for Blender 3.4's glTF importer"
assert bpy.ops.import_scene.gltf(filepath=glb) == {"FINISHED"}
imported = [o for o in bpy.data.objects if o.type == "MESH"]
assert len(imported) == 1 and len(imported[0].data.polygons) == report["web"]["triangles"]
assert len(imported[0].data.color_attributes) >= 1

# a failing step (a fill from a plane that sees nothing is fine; a missing patch file is not): exit 2
project["components"][1]["holes"]["patches"] = [{"path": "no-such-patch.ply"}]
json.dump(project, open(path, "w"), indent=1)
r = subprocess.run([bpy.app.binary_path, "-b", "--factory-startup", "-P", SCRIPT, "--", path, "--out",
                    os.path.join(tmp, "bad")], capture_output=True, text=True, timeout=600)
assert r.returncode == 2 and "no-such-patch.ply" in r.stderr, (r.returncode, r.stderr[-2000:])
print("test_reconstruct_workflow2: OK")
