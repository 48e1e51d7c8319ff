"""Export Web Walkthrough (Finish panel): the static site of website.write_site from the scene.

Full model = the merged model; first level = the web model (Simplify for Web), by default with
the full model's colours baked onto a texture atlas (texture_bake, bpy-free: on the job's worker
thread, Esc cancels); camera = the walkthrough camera (Add Walkthrough Camera); annotations =
empties in the "Annotations" collection (name = label, or custom property "label"; custom
property "text"), saved with the project (Save Project) and recreated by Load Project.
"""
import math
import os

import bpy
from bpy.props import BoolProperty, IntProperty, StringProperty

from ..settings import FinishSettings
from .finish import CAMERA_NAME, export_path
from .jobs import JobOperator
from .objects import object_mesh, objects_of

ANNOTATIONS = "Annotations"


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


# --- the operator -------------------------------------------------------------------------------

def gather_site(context, out_dir, title=""):
    """Main thread: everything the site needs from the scene, as plain data (no bpy after this):
    dict(out_dir, full, web (Mesh or None), camera, annotations, title)."""
    scene = context.scene
    full_objs = objects_of(scene, ("model",))
    web_objs = objects_of(scene, ("web",))
    if not full_objs and not web_objs:
        raise ValueError("web: merge the model first (and Simplify for Web for a fast first level)")
    full_obj = full_objs[0] if full_objs else web_objs[0]
    web_obj = web_objs[0] if web_objs and full_objs else None
    return dict(out_dir=out_dir, full=object_mesh(full_obj), web=None if web_obj is None else object_mesh(web_obj),
                camera=scene_camera(scene), annotations=scene_annotations(scene),
                title=title or bpy.path.display_name_from_filepath(bpy.data.filepath) or "Walkthrough")


def site_work(data, texture_size=0):
    """The work of Export Web Walkthrough (bpy-free, any thread): the texture bake
    (texture_bake.site_texture, when texture_size > 0 and there is a web model) and
    website.write_site. Cancel (progress False) leaves any earlier site as it was."""
    def work(progress):
        from .. import texture_bake, website
        from ..pipeline import sub_progress

        web, texture, split = data["web"], None, 0.0
        if web is not None and texture_size > 0 and data["full"].colors is not None:
            split = 0.7
            web, texture, _ = texture_bake.site_texture(web, data["full"], texture_size,
                                                        progress=sub_progress(progress, 0.0, split))
        return website.write_site(data["out_dir"], data["full"], web, data["camera"], data["annotations"],
                                  data["title"], texture=texture, progress=sub_progress(progress, split, 1.0))
    return work


def export_site(context, out_dir, title="", texture_size=0, progress=None):
    """The site from the scene (synchronous). Returns website.write_site's report."""
    return site_work(gather_site(context, out_dir, title), texture_size)(progress)


class RELIQUARY_OT_export_web_site(JobOperator, bpy.types.Operator):
    """Write a static walkthrough site (walk, orbit, measure, annotations; offline): the web model first, the full model streamed after"""

    bl_idname = "reliquary.export_web_site"
    bl_label = "Export Web Walkthrough"

    directory: StringProperty(name="Folder", subtype="DIR_PATH", default="//web",
                              description="The site folder (an earlier site there is replaced)")
    title: StringProperty(name="Title", default="", description="Page title (empty: the .blend's name)")
    bake: BoolProperty(name="Bake texture", default=FinishSettings.texture > 0,
                       description="Bake the full model's colours onto a texture atlas of the web model "
                                   "(closer to the full model than its vertex colours; docs/benchmarks.md)")
    texture_size: IntProperty(name="Texture size", default=FinishSettings.texture or 2048, min=64, max=8192,
                              description="Side of the baked texture, texels")

    def prepare(self, context):
        try:
            out = export_path(context, self.directory)  # an unsaved .blend: beside the project file
        except ValueError as exc:
            raise ValueError("web: %s" % exc) from exc
        fin = context.scene.reliquary.finish  # the project's texture unless the caller set one
        size = self.texture_size if self.properties.is_property_set("texture_size") else (fin.texture or 2048)
        bake = self.bake if self.properties.is_property_set("bake") else fin.texture > 0
        work = site_work(gather_site(context, out, self.title), size if bake else 0)
        return work, "Writing the web walkthrough"

    def finish_job(self, context, r):
        levels = ", ".join("%s %d triangles" % (lv["file"], lv["triangles"]) for lv in r["levels"])
        self.report({"INFO"}, "Web walkthrough: %s (%.1f MB; %s; %d annotations)" % (
            r["out_dir"], r["bytes"] / 1e6, levels, r["annotations"]))
        return {"FINISHED"}


classes = (RELIQUARY_OT_export_web_site,)
