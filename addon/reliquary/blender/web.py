"""Export Web Walkthrough (Finish panel): the static site of website.write_site from the scene.

Full model = the merged model; first level = the web model (Simplify for Web), optionally with the
full model's colours baked onto a UV atlas (Smart UV Project + Cycles bake selected-to-active,
headless-safe); camera = the walkthrough camera (Add Walkthrough Camera); annotations = empties
in the "Annotations" collection (name = label, custom property "text").
"""
import math
import os
import tempfile

import bpy
import numpy as np
from bpy.props import BoolProperty, IntProperty, StringProperty

from .finish import CAMERA_NAME

from .objects import MODEL, create_mesh_object, object_mesh, objects_of

ANNOTATIONS = "Annotations"
ATLAS_UV = "reliquary_atlas"


def _update(scene):
    """World matrices up to date (objects placed by script have stale ones until then)."""
    for layer in scene.view_layers:
        layer.update()


def scene_annotations(scene):
    """[dict(label, text, position)] of the empties in the Annotations collection (scene frame)."""
    coll = bpy.data.collections.get(ANNOTATIONS)
    if coll is None:
        return []
    _update(scene)
    out = []
    for o in sorted(coll.all_objects, key=lambda o: o.name):
        if o.type != "EMPTY" or o.name not in scene.objects:
            continue
        p = o.matrix_world.translation
        out.append(dict(label=str(o.get("label", o.name)), text=str(o.get("text", "")), position=[p.x, p.y, p.z]))
    return out


def add_annotation(context, label, text, location):
    """An annotation empty (sphere display) in the Annotations collection."""
    coll = bpy.data.collections.get(ANNOTATIONS)
    if coll is None:
        coll = bpy.data.collections.new(ANNOTATIONS)
    if coll.name not in context.scene.collection.children:
        context.scene.collection.children.link(coll)
    obj = bpy.data.objects.new(label, None)
    obj.empty_display_type = "SPHERE"
    obj.empty_display_size = 0.05
    obj.location = location
    obj["text"] = text
    if obj.name != label:  # Blender renamed a second "Shelf" to "Shelf.001": keep the label
        obj["label"] = label
    coll.objects.link(obj)
    return obj


def set_scene_annotations(context, annotations):
    """Replaces the Annotations collection's empties by a project's annotations (list of
    dict(label, text, position) in the scene frame, as scene_annotations gives them)."""
    coll = bpy.data.collections.get(ANNOTATIONS)
    if coll is not None:
        for o in list(coll.objects):
            if o.type == "EMPTY":
                bpy.data.objects.remove(o, do_unlink=True)
    return [add_annotation(context, a["label"], a.get("text", ""), tuple(a["position"])) for a in annotations]


def scene_camera(scene):
    """The walkthrough camera as dict(location, direction, eye_height, fov), or None."""
    cam = scene.objects.get(CAMERA_NAME)
    if cam is None or cam.type != "CAMERA":
        cam = scene.camera
    if cam is None or cam.type != "CAMERA":
        return None
    _update(scene)
    m = cam.matrix_world
    d = m.to_3x3() @ __import__("mathutils").Vector((0.0, 0.0, -1.0))
    d.z = 0.0 if abs(d.z) < 0.999 else d.z  # walk mode looks level at the start
    loc = m.translation
    eye = loc.z - float(cam["reliquary_floor_z"]) if "reliquary_floor_z" in cam else 1.6
    # the camera's horizontal angle kept on a 16:10 screen
    fov = math.degrees(2 * math.atan(math.tan(cam.data.angle_x / 2) / 1.6))
    return dict(location=[loc.x, loc.y, loc.z], direction=[d.x, d.y, d.z], eye_height=max(0.3, eye), fov=fov)


# --- texture bake -------------------------------------------------------------------------------

def _select_only(context, objs, active):
    for o in context.view_layer.objects:
        o.select_set(False)
    for o in objs:
        o.hide_set(False)
        o.select_set(True)
    context.view_layer.objects.active = active


def bake_texture(context, web, full, size=2048, samples=4, extrusion=0.02, ray_distance=0.05):
    """Bakes full's colours (its material's base colour: the scan colours) onto a Smart UV Project
    atlas of web (a UV map "reliquary_atlas" and image "<web>-atlas" left in the scene; web gets
    its own material showing the image). Returns the image (unpacked: image_bytes packs it)."""
    scene = context.scene
    hidden = {o.name: o.hide_get() for o in (web, full)}
    selected = [o for o in context.view_layer.objects if o.select_get()]
    active = context.view_layer.objects.active
    engine = scene.render.engine
    denoise = scene.cycles.use_denoising if hasattr(scene, "cycles") else None
    try:
        _select_only(context, [web], web)
        me = web.data
        uv = me.uv_layers.get(ATLAS_UV) or me.uv_layers.new(name=ATLAS_UV)
        me.uv_layers.active = uv
        bpy.ops.object.mode_set(mode="EDIT")
        bpy.ops.mesh.select_all(action="SELECT")
        bpy.ops.uv.smart_project(angle_limit=math.radians(66), island_margin=0.004)
        bpy.ops.object.mode_set(mode="OBJECT")
        name = web.name + "-atlas"
        old = bpy.data.images.get(name)
        if old is not None:
            bpy.data.images.remove(old)
        img = bpy.data.images.new(name, size, size, alpha=False)
        cols = object_mesh(full).colors
        if cols is not None and len(cols):  # texels no island reaches: the model's mean colour, not black
            mean = cols.reshape(-1, 3).mean(axis=0) / 255.0
            img.generated_color = (float(mean[0]), float(mean[1]), float(mean[2]), 1.0)
        mat = bpy.data.materials.get(name) or bpy.data.materials.new(name)
        mat.use_nodes = True
        nodes, links = mat.node_tree.nodes, mat.node_tree.links
        for n in list(nodes):
            if n.type == "TEX_IMAGE":
                nodes.remove(n)
        bsdf = [n for n in nodes if n.type == "BSDF_PRINCIPLED"][0]
        tex = nodes.new("ShaderNodeTexImage")
        tex.image = img
        links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
        nodes.active = tex
        me.materials.clear()
        me.materials.append(mat)
        scene.render.engine = "CYCLES"
        scene.cycles.device = "CPU"
        scene.cycles.samples = samples
        scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise: with it on, the bake comes out black
        bake = scene.render.bake
        bake.use_pass_direct = False
        bake.use_pass_indirect = False
        bake.use_pass_color = True
        bake.use_clear = False  # keep the mean colour where nothing is baked
        bake.margin = 16  # texels bled past each island: mipmaps then mix island colours, not black
        _select_only(context, [full, web], web)
        bpy.ops.object.bake(type="DIFFUSE", pass_filter={"COLOR"}, use_selected_to_active=True,
                            cage_extrusion=extrusion, max_ray_distance=ray_distance, margin=16)
        return img
    finally:
        if context.object is not None and context.object.mode != "OBJECT":
            bpy.ops.object.mode_set(mode="OBJECT")
        scene.render.engine = engine
        if denoise is not None:
            scene.cycles.use_denoising = denoise
        for o in context.view_layer.objects:
            o.select_set(o in selected)
        context.view_layer.objects.active = active
        for n, h in hidden.items():
            bpy.data.objects[n].hide_set(h)


def image_bytes(img, fmt="JPEG", quality=90):
    """The image encoded as JPEG (or PNG) bytes by Blender's writer; the image is packed from that
    file afterwards, so the .blend keeps the same compressed atlas."""
    fd, path = tempfile.mkstemp(suffix=".jpg" if fmt == "JPEG" else ".png")
    os.close(fd)
    try:
        if img.packed_file is not None:  # save() would write the packed file as it is
            img.unpack(method="REMOVE")
        img.filepath_raw = path
        img.file_format = fmt
        try:
            img.save(filepath=path, quality=quality)
        except TypeError:  # Blender < 3.4: the format's default quality
            img.save()
        with open(path, "rb") as f:
            data = f.read()
        img.pack()
        return data
    finally:
        os.remove(path)


def textured_mesh(obj):
    """obj's triangles split at its atlas's seams: (reconstruction.Mesh, uv (N, 2)), one vertex per
    (vertex, uv) pair; colours kept (the vertex-colour fallback)."""
    from ..reconstruction import Mesh

    base = object_mesh(obj)
    me = obj.data
    uv_layer = me.uv_layers.get(ATLAS_UV)
    if uv_layer is None:
        raise ValueError("web: %s has no %s UV map (bake first)" % (obj.name, ATLAS_UV))
    me.calc_loop_triangles()
    loops = np.empty(3 * len(me.loop_triangles), dtype=np.int64)
    me.loop_triangles.foreach_get("loops", loops)
    uv = np.empty(2 * len(me.loops), dtype=np.float32)
    uv_layer.data.foreach_get("uv", uv)
    uv = uv.reshape(-1, 2)
    lv = np.empty(len(me.loops), dtype=np.int64)
    me.loops.foreach_get("vertex_index", lv)
    corner_v, corner_uv = lv[loops], uv[loops]
    key = np.concatenate([corner_v[:, None].astype(np.float64), corner_uv.astype(np.float64)], axis=1)
    _, first, inverse = np.unique(key, axis=0, return_index=True, return_inverse=True)
    verts = corner_v[first]
    mesh = Mesh(base.vertices[verts], inverse.reshape(-1, 3), base.offset,
                None if base.colors is None else base.colors[verts])
    return mesh, corner_uv[first]


# --- the operator -------------------------------------------------------------------------------

def export_site(context, out_dir, title="", bake=False, texture_size=2048):
    """The site from the scene (synchronous). Returns website.write_site's report."""
    from .. import website

    scene = context.scene
    full_objs = objects_of(scene, ("model",))
    web_objs = objects_of(scene, ("web",))
    if not full_objs and not web_objs:
        raise ValueError("web: merge the model first (and Simplify for Web for a fast first level)")
    full_obj = full_objs[0] if full_objs else web_objs[0]
    web_obj = web_objs[0] if web_objs and full_objs else None
    full = object_mesh(full_obj)
    texture, web = None, None
    if web_obj is not None:
        if bake:
            img = bake_texture(context, web_obj, full_obj, size=texture_size)
            web, uv = textured_mesh(web_obj)
            texture = dict(uv=uv, image=image_bytes(img), mime="image/jpeg")
        else:
            web = object_mesh(web_obj)
    camera = scene_camera(scene)
    return website.write_site(out_dir, full, web, camera, scene_annotations(scene),
                              title or bpy.path.display_name_from_filepath(bpy.data.filepath) or "Walkthrough",
                              texture=texture)


class RELIQUARY_OT_export_web_site(bpy.types.Operator):
    """Write a static walkthrough site (walk, orbit, measure, annotations; offline): the web model first, the full model streamed after"""

    bl_idname = "reliquary.export_web_site"
    bl_label = "Export Web Walkthrough"

    directory: StringProperty(name="Folder", subtype="DIR_PATH", default="//web",
                              description="The site folder (an earlier site there is replaced)")
    title: StringProperty(name="Title", default="", description="Page title (empty: the .blend's name)")
    bake: BoolProperty(name="Bake texture", default=False,
                       description="Bake the full model's colours onto the web model's UV atlas (Cycles, slow; not yet better than vertex colours, see docs/benchmarks.md)")
    texture_size: IntProperty(name="Texture size", default=2048, min=256, max=8192)

    def execute(self, context):
        path = self.directory
        if path.startswith("//") and not bpy.data.filepath:
            self.report({"ERROR"}, "web: save the .blend first, or give an absolute folder")
            return {"CANCELLED"}
        out = os.path.abspath(bpy.path.abspath(path))
        try:
            r = export_site(context, out, self.title, self.bake, self.texture_size)
        except (ValueError, RuntimeError, OSError) as exc:
            self.report({"ERROR"}, str(exc).splitlines()[0])
            return {"CANCELLED"}
        levels = ", ".join("%s %d triangles" % (lv["file"], lv["triangles"]) for lv in r["levels"])
        self.report({"INFO"}, "Web walkthrough: %s (%.1f MB; %s; %d annotations)" % (
            r["out_dir"], r["bytes"] / 1e6, levels, r["annotations"]))
        return {"FINISHED"}


classes = (RELIQUARY_OT_export_web_site,)
