"""Background test: Workflow II operators on the sample room (35 600 points).

Reconstruct (colours as a "Col" point byte attribute, the colour material, replaced on re-run),
Reconstruct all, Find holes (the floor under the plinth is unscanned: a planar hole), Close small
holes, box faces + Fill from bounding plane, Fit patch, Merge (no non-manifold edges), Simplify
for web, Export web model (.glb loads back through Blender's importer with colours), Add
walkthrough camera. Cancelled and failing steps leave the scene as it was.
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
from reliquary import native  # noqa: E402
from reliquary.blender import objects as meshes  # noqa: E402  (the object helpers)

scene = bpy.context.scene
ROOM_PROJECT = os.path.join(_setup.SOURCE_DIR, "assets", "sample", "room_project.json")
assert bpy.ops.reliquary.load_project(filepath=ROOM_PROJECT) == {"FINISHED"}
assert bpy.ops.reliquary.segment() == {"FINISHED"}
settings = scene.reliquary
names = [c.name for c in settings.components]
assert names == ["ground", "wall-west", "wall-east", "wall-south", "wall-north"], names
lib = native.load()


def state():
    """Everything a step may change: objects (kind, faces, parent, hidden), holes, fills."""
    objs = sorted((o.name, o.get("reliquary_kind"), len(o.data.polygons) if o.type == "MESH" else -1,
                   o.parent.name if o.parent else "", o.hide_get()) for o in scene.objects)
    return objs, [h.name for h in settings.holes], [(c.name, len(c.mesh.fills)) for c in settings.components], \
        scene.camera.name if scene.camera else ""


def expect_error(op, text, **kw):
    before = state()
    try:
        op(**kw)
        raise AssertionError("expected an error containing %r" % text)
    except RuntimeError as exc:
        assert text in str(exc), exc
    assert state() == before, "a failing step must change nothing"


def expect_cancel(op, **kw):
    before = state()
    assert op(cancel_after=0.3, **kw) == {"CANCELLED"}
    assert state() == before, "a cancelled step must change nothing"


def world_colours(obj):
    m = meshes.object_mesh(obj)
    return m.vertices, m.colors


# --- settings on the components ---------------------------------------------------------------
ground = settings.components["ground"]
ground.mesh.sampling, ground.mesh.by, ground.mesh.size, ground.mesh.radii = "poisson", "radius", 0.03, "2,4"
ground.mesh.min_component = 20
for c in settings.components[1:]:
    c.mesh.sampling, c.mesh.size, c.mesh.radii, c.mesh.min_component = "voxel", 0.03, "2,3.5", 20
settings.active_component = 0

# failing: bad radii, no points for the remainder (not meshed by default), nothing changes
ground.mesh.radii = "2,x"
expect_error(bpy.ops.reliquary.reconstruct, "radii")
ground.mesh.radii = "2,4"
settings.edit_remainder = True
settings.remainder_mesh.size = 0.03
assert bpy.ops.reliquary.reconstruct() == {"FINISHED"}, "the remainder (plinth) meshes too"
plinth_mesh = meshes.mesh_object(scene, "plinth")
assert plinth_mesh is not None and len(plinth_mesh.data.polygons) > 50
settings.edit_remainder = False
meshes.remove_objects([plinth_mesh])
expect_cancel(bpy.ops.reliquary.reconstruct)

# --- Reconstruct the active component --------------------------------------------------------
assert bpy.ops.reliquary.reconstruct() == {"FINISHED"}
gm = meshes.mesh_object(scene, "ground")
assert gm is not None and gm.users_collection[0].name == "Meshes" and gm.name == "ground-mesh"
faces = len(gm.data.polygons)
assert 5000 < faces < 40000, faces
attr = gm.data.color_attributes["Col"]
assert attr.domain == "POINT" and attr.data_type == "BYTE_COLOR"
mat = gm.data.materials[0]
bsdf = [n for n in mat.node_tree.nodes if n.type == "BSDF_PRINCIPLED"][0]
link = bsdf.inputs["Base Color"].links[0]
assert link.from_node.type == "VERTEX_COLOR" and link.from_node.layer_name == "Col"
# colours are the scan's: each vertex's colour equals its nearest full-resolution point's colour
full = _setup.full_cloud(bpy.data.objects["ground"])
v, col = world_colours(gm)
idx = lib.PointIndex(np.ascontiguousarray(full.positions, dtype=np.float32))
nn = np.asarray(idx.knn(np.ascontiguousarray(v[:500], dtype=np.float32), 1)[0]).reshape(-1)
assert np.abs(col[:500].astype(int) - full.colors[nn].astype(int)).max() <= 1, "scan colours on the mesh"
topo = lib.mesh_topology(*[np.ascontiguousarray(a) for a in (v, meshes.object_mesh(gm).faces)])
assert topo["nonmanifold_edges"] == 0, topo
# re-running replaces
ground.mesh.size = 0.04
assert bpy.ops.reliquary.reconstruct() == {"FINISHED"}
assert len([o for o in scene.objects if o.get("reliquary_kind") == "mesh"]) == 1
gm = meshes.mesh_object(scene, "ground")
assert len(gm.data.polygons) < faces, "coarser sampling, fewer triangles"
ground.mesh.size = 0.03

# --- Reconstruct all (cancel first) ------------------------------------------------------------
expect_cancel(bpy.ops.reliquary.reconstruct_all)
ground.mesh.fills.add()  # Reconstruct all runs the settings' closing and fills too
assert bpy.ops.reliquary.reconstruct_all() == {"FINISHED"}
gm = meshes.mesh_object(scene, "ground")
auto = [o for o in meshes.objects_of(scene, ("insert",), component="ground") if o["reliquary_insert"] == "fill"]
assert len(auto) == 1 and auto[0]["reliquary_insert_key"] == "auto" and auto[0].parent == gm
ground.mesh.fills.clear()
meshes.remove_objects(meshes.objects_of(scene, ("insert",)))
for n in names:
    o = meshes.mesh_object(scene, n)
    assert o is not None and len(o.data.polygons) > 1000, (n, o)
    assert bpy.data.objects[n].hide_get(), "the cloud is hidden once meshed"

# --- Find holes -------------------------------------------------------------------------------
# the sample's floor is complete: cut a planar hole (under the plinth, as a shadowed floor would be)
# and a small one (one vertex's fan) out of the ground mesh, as a user editing it could
import bmesh  # noqa: E402

bm = bmesh.new()
bm.from_mesh(gm.data)
bm.verts.ensure_lookup_table()
fan_centre = min(bm.verts, key=lambda v: (v.co.x - 3.2) ** 2 + (v.co.y - 2.3) ** 2)
fan = set(fan_centre.link_faces)
cut = [f for f in bm.faces if f in fan or (1.5 < f.calc_center_median().x < 2.5 and 1.2 < f.calc_center_median().y < 1.8)]
bmesh.ops.delete(bm, geom=cut, context="FACES_ONLY")
bm.to_mesh(gm.data)
bm.free()
gm.data.update()
assert bpy.ops.reliquary.find_holes() == {"FINISHED"}
assert settings.holes_object == gm.name and len(settings.holes) >= 3, [(h.kind, h.edges) for h in settings.holes]
kinds = [h.kind for h in settings.holes]
plinth_hole = [h for h in settings.holes if 1.3 < h.centroid[0] < 2.7 and 1.0 < h.centroid[1] < 2.0 and h.kind != "small"]
assert plinth_hole, [(h.kind, tuple(np.round(h.centroid, 2)), h.edges) for h in settings.holes]
settings.active_hole = plinth_hole[0].loop  # frames it; here (no window) it selects its loop
sel = np.zeros(len(gm.data.vertices), dtype=bool)
gm.data.vertices.foreach_get("select", sel)
assert sel.sum() == plinth_hole[0].edges, (sel.sum(), plinth_hole[0].edges)
outline = bpy.data.objects["Hole outline"]
assert len(outline.data.edges) == plinth_hole[0].edges and outline.select_get() and outline.show_in_front

# --- Close small holes ------------------------------------------------------------------------
small = sum(1 for h in settings.holes if h.kind == "small")
expect_cancel(bpy.ops.reliquary.close_holes)
assert bpy.ops.reliquary.close_holes(max_edges=30) == {"FINISHED"}
closes = meshes.objects_of(scene, ("insert",), component="ground")
assert small >= 1, [(h.kind, h.edges) for h in settings.holes]
if small:
    assert len(closes) == 1 and closes[0].parent == gm and closes[0].users_collection[0].name == "Inserts"
    assert closes[0]["reliquary_insert"] == "close" and len(closes[0].data.polygons) > 0
assert bpy.ops.reliquary.close_holes(max_edges=30) == {"FINISHED"}
assert len(meshes.objects_of(scene, ("insert",), component="ground")) == len(closes), "redo replaces"

# --- Fill from bounding plane: box faces, select the one under the floor, fill ------------------
assert bpy.ops.reliquary.show_box_faces() == {"FINISHED"}
box = [o for o in scene.objects if o.get("reliquary_kind") == "box_face"]
assert len(box) == 6 and all(o.users_collection[0].name == "Box faces" for o in box)
assert bpy.ops.reliquary.show_box_faces() == {"FINISHED"}
box = [o for o in scene.objects if o.get("reliquary_kind") == "box_face"]
assert len(box) == 6, "showing again replaces"
best = max(box, key=lambda o: o["reliquary_points_near"])
best_face = best["reliquary_box_face"]
best.select_set(True)
bpy.context.view_layer.objects.active = best
expect_cancel(bpy.ops.reliquary.fill_plane)
assert bpy.ops.reliquary.fill_plane() == {"FINISHED"}
fills = [o for o in meshes.objects_of(scene, ("insert",), component="ground") if o["reliquary_insert"] == "fill"]
assert len(fills) == 1 and fills[0]["reliquary_insert_key"] == str(best["reliquary_box_face"]), fills
fv = meshes.object_mesh(fills[0]).vertices
inside = (fv[:, 0] > 1.5) & (fv[:, 0] < 2.5) & (fv[:, 1] > 1.2) & (fv[:, 1] < 1.8)
assert inside.sum() > 10 and np.abs(fv[inside, 2] + 10.0).max() < 0.02, "the insert covers the plinth footprint"
assert [(f.face, f.mode) for f in ground.mesh.fills] == [(str(best["reliquary_box_face"]), "holes")]
# a wall's box face far from its points: the plane sees nothing -> error, nothing changes
settings.active_component = 1  # wall-west
assert bpy.ops.reliquary.show_box_faces() == {"FINISHED"}
wall_faces = sorted((o for o in scene.objects if o.get("reliquary_kind") == "box_face"),
                    key=lambda o: o["reliquary_points_near"])
if wall_faces[0]["reliquary_points_near"] == 0:
    expect_error(bpy.ops.reliquary.fill_plane, "", face=str(wall_faces[0]["reliquary_box_face"]))
expect_error(bpy.ops.reliquary.fill_plane, "face: expected auto or 0..5", face="7")
expect_error(bpy.ops.reliquary.close_holes, "closing is off", max_edges=0)
assert bpy.ops.reliquary.show_box_faces(hide=True) == {"FINISHED"}
assert not [o for o in scene.objects if o.get("reliquary_kind") == "box_face"]

# --- Fit patch: a copy of a piece of the west wall, moved 2 cm off it, fitted back ---------------
wm = meshes.mesh_object(scene, "wall-west")
m = meshes.object_mesh(wm)
centre = m.vertices.mean(axis=0)
keep = np.all(np.abs(m.vertices[m.faces].mean(axis=1) - centre) < [1.0, 0.4, 0.4], axis=1)
sub = m.faces[keep]
used, inv = np.unique(sub, return_inverse=True)
patch_me = bpy.data.meshes.new("roof-piece")
patch_me.from_pydata(m.vertices[used].tolist(), [], inv.reshape(-1, 3).tolist())
patch = bpy.data.objects.new("roof-piece", patch_me)
scene.collection.objects.link(patch)
patch.location = (0.02, 0.0, 0.01)
patch.rotation_euler = (0.0, 0.0, 0.02)
bpy.context.view_layer.update()
for o in scene.objects:
    o.select_set(False)
patch.select_set(True)
bpy.context.view_layer.objects.active = patch
expect_cancel(bpy.ops.reliquary.fit_patch)
assert bpy.ops.reliquary.fit_patch(support=0.2) == {"FINISHED"}
fitted = [o for o in meshes.objects_of(scene, ("insert",), component="wall-west") if o["reliquary_insert"] == "patch"]
assert len(fitted) == 1 and fitted[0].parent == wm
r = meshes.object_report(fitted[0])
assert r["gap_p95_after"] <= r["gap_p95_rigid"] + 1e-6 and r["gap_p95_after"] < 0.01, r
assert patch.hide_get() and patch["reliquary_kind"] == "patch"
fv = meshes.object_mesh(fitted[0]).vertices
assert np.abs(fv[:, 0] - m.vertices[used][:, 0].mean()).max() < 0.02, "fitted back onto the wall"
assert bpy.ops.reliquary.remove_inserts() == {"FINISHED"}
assert not meshes.objects_of(scene, ("insert",), component="wall-west")
patch.hide_set(False)
expect_error(bpy.ops.reliquary.fit_patch, "select a mesh", patch=gm.name)

# --- Merge ------------------------------------------------------------------------------------
settings.active_component = 0
expect_error(bpy.ops.reliquary.simplify, "merge the model first")
expect_error(bpy.ops.reliquary.export_web, "merge the model first", filepath="/tmp/x.glb")
expect_cancel(bpy.ops.reliquary.merge)
assert bpy.ops.reliquary.merge() == {"FINISHED"}
model = [o for o in scene.objects if o.get("reliquary_kind") == "model"]
assert len(model) == 1 and model[0].name == "Model" and model[0].users_collection[0].name == "Model"
model = model[0]
mm = meshes.object_mesh(model)
pieces = meshes.objects_of(scene, ("mesh", "insert"))
assert all(p.hide_get() for p in pieces)
assert len(mm.faces) >= 0.97 * sum(len(p.data.polygons) for p in pieces)
topo = lib.mesh_topology(mm.vertices, np.ascontiguousarray(mm.faces, dtype=np.int32))
assert topo["nonmanifold_edges"] == 0, topo
assert mm.colors is not None and mm.colors.std() > 1.0
assert bpy.ops.reliquary.merge() == {"FINISHED"}
assert len([o for o in scene.objects if o.get("reliquary_kind") == "model"]) == 1, "merge again replaces"
model = bpy.data.objects["Model"]

# Merge closes the seams (on by default, as in the headless run): the strips and closings are
# pieces of their own ("model" inserts), made anew by each merge; off, the model is only welded.
assert settings.finish.seams
seam_pieces = meshes.objects_of(scene, ("insert",), component="model")
assert seam_pieces and all(o.hide_get() for o in seam_pieces), seam_pieces
closed = meshes.object_report(model)["seams"]
assert closed["after"]["boundary_edges"] < closed["before"]["boundary_edges"], closed
assert set(model["reliquary_pieces"]) >= {o.name for o in seam_pieces}
assert bpy.ops.reliquary.merge() == {"FINISHED"}
assert len(meshes.objects_of(scene, ("insert",), component="model")) == len(seam_pieces), "made anew, not added"
closed_faces = len(bpy.data.objects["Model"].data.polygons)
settings.finish.seams = False
assert bpy.ops.reliquary.merge() == {"FINISHED"}
assert not meshes.objects_of(scene, ("insert",), component="model"), "weld only: no seams pieces left over"
welded = bpy.data.objects["Model"]
assert "seams" not in meshes.object_report(welded) and len(welded.data.polygons) < closed_faces
topo = lib.mesh_topology(*[np.ascontiguousarray(a) for a in (meshes.object_mesh(welded).vertices,
                                                             meshes.object_mesh(welded).faces.astype(np.int32))])
assert topo["boundary_edges"] == closed["before"]["boundary_edges"], (topo, closed)
settings.finish.seams = True
before = state()  # cancelled in the seams part (after the weld's 30 %): the weld-only model stays
assert bpy.ops.reliquary.merge(cancel_after=0.6) == {"CANCELLED"}
assert state() == before
assert bpy.ops.reliquary.merge() == {"FINISHED"}
model = bpy.data.objects["Model"]

# --- Simplify for web -------------------------------------------------------------------------
n_model = len(model.data.polygons)
expect_error(bpy.ops.reliquary.simplify, "above 0", faces=0)
expect_cancel(bpy.ops.reliquary.simplify, faces=n_model // 4)
assert bpy.ops.reliquary.simplify(faces=n_model // 4) == {"FINISHED"}
web = [o for o in scene.objects if o.get("reliquary_kind") == "web"]
assert len(web) == 1
web = web[0]
assert abs(len(web.data.polygons) - n_model // 4) < 0.05 * n_model, (len(web.data.polygons), n_model)
assert model.hide_get() and not web.hide_get() and len(model.data.polygons) == n_model, "original kept, hidden"
assert "Col" in web.data.color_attributes and web.data.materials[0] == model.data.materials[0]
wm = meshes.object_mesh(web)
topo = lib.mesh_topology(wm.vertices, np.ascontiguousarray(wm.faces, dtype=np.int32))
assert topo["nonmanifold_edges"] == 0, topo
# the web model's vertices are model vertices with their colours
mm = meshes.object_mesh(model)
near = lib.PointIndex(mm.vertices).nearest(wm.vertices)
assert near[1].max() < 1e-6 and np.array_equal(wm.colors, mm.colors[near[0]])

# --- Export web model + load it back ----------------------------------------------------------
tmp = tempfile.mkdtemp(prefix="reliquary-wf2-")
glb = os.path.join(tmp, "room.glb")
assert bpy.ops.reliquary.export_web(filepath=glb) == {"FINISHED"}
assert os.path.getsize(glb) > 10000
web_colors = meshes.object_mesh(web).colors
from reliquary.gltf import glb_summary  # noqa: E402

summary = glb_summary(glb)
assert summary["meshes"] == 1 and summary["color_0"] and summary["triangles"] == len(web.data.polygons), summary
assert "bool" in np.__dict__, "the add-on's register() restores np.bool for Blender 3.4's glTF importer"
before = set(bpy.data.objects)
assert bpy.ops.import_scene.gltf(filepath=glb) == {"FINISHED"}
new = [o for o in bpy.data.objects if o not in before and o.type == "MESH"]
assert len(new) == 1, new
back = new[0].data
assert len(back.polygons) == len(web.data.polygons), (len(back.polygons), len(web.data.polygons))
assert len(back.color_attributes) >= 1, "the .glb carries vertex colours"
ca = back.color_attributes[0]
rgba = np.empty(4 * len(ca.data), dtype=np.float32)
ca.data.foreach_get("color_srgb", rgba)
rgb = rgba.reshape(-1, 4)[:, :3] * 255
assert abs(rgb.mean() - web_colors.mean()) < 3.0, (rgb.mean(), web_colors.mean())
meshes.remove_objects(new)

# --- Walkthrough camera -----------------------------------------------------------------------
assert bpy.ops.reliquary.add_camera() == {"FINISHED"}
cam = scene.camera
assert cam is not None and cam.name == "Walkthrough" and cam.data.lens == 24.0
x, y, z = cam.location
assert abs(z - (_setup.FLOOR_Z + 1.6)) < 0.05, z
assert 0.2 < x < 3.8 and 0.2 < y < 2.8, (x, y)
look = cam.matrix_world.to_3x3() @ __import__("mathutils").Vector((0, 0, -1))
# along the longest free line of sight (walkthrough.walkthrough_view): along the room, within 25° of its long axis
assert abs(look.z) < 1e-6 and abs(look.x) > 0.9, ("looks along the room's long (x) axis", tuple(look), x, y)
assert bpy.ops.reliquary.add_camera() == {"FINISHED"}
assert len([o for o in scene.objects if o.get("reliquary_kind") == "camera"]) == 1

# --- settings survive the project file ------------------------------------------------------------
from reliquary.blender import scene_project  # noqa: E402

data = scene_project.export_project(bpy.context)
g = [c for c in data["components"] if c["name"] == "ground"][0]
assert g["mesh"]["sampling"] == "poisson" and g["mesh"]["radii"] == [2.0, 4.0] and g["mesh"]["size"] == 0.03
assert g["holes"]["fill"] == [{"face": best_face, "mode": "holes"}]
assert data["finish"]["simplify_faces"] == settings.finish.simplify_faces
# ... and through Save Project / Load Project (the loaded scene has the settings, not the meshes)
settings.mesh_remainder = True
settings.finish.simplify_faces = 12345
settings.finish.web, settings.finish.texture = True, 1024  # the headless run's site and its texture
path = os.path.join(tmp, "room2.json")
assert bpy.ops.reliquary.save_project(filepath=path) == {"FINISHED"}
assert bpy.ops.reliquary.load_project(filepath=path) == {"FINISHED"}
ground = scene.reliquary.components["ground"]
assert (ground.mesh.sampling, ground.mesh.radii, round(ground.mesh.size, 6)) == ("poisson", "2,4", 0.03)
assert [(f.face, f.mode) for f in ground.mesh.fills] == [(str(best_face), "holes")]
assert scene.reliquary.components["wall-west"].mesh.sampling == "voxel"
assert scene.reliquary.mesh_remainder and scene.reliquary.finish.simplify_faces == 12345
assert (scene.reliquary.finish.web, scene.reliquary.finish.texture) == (True, 1024)
with open(path) as f:
    saved = json.load(f)["finish"]
assert (saved["web"], saved["texture"]) == (True, 1024), saved
assert not [o for o in scene.objects if o.get("reliquary_kind") in ("mesh", "insert", "model", "web", "camera")]
print("test_workflow2: OK")
