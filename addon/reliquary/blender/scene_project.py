"""Scene <-> project file. The scene is the source of truth; the project is its export."""
import json
import os

import bpy
import numpy as np
from bpy.props import StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

from ..settings import FinishSettings, SeamsSettings
from .jobs import JobOperator, Operator


def export_project(context, name=None):
    """The scene's Workflow I and II state as a project dict (see reliquary.project)."""
    from .cache import scene_offset
    from .meshes import clean_float, holes_settings_of, mesh_settings_of
    from .landmarks import landmark_groups
    from .planes import plane_objects
    from .scene_cloud import object_matrix, read_selection, scan_objects

    scene = context.scene
    settings = scene.reliquary
    offset = scene_offset(scene)
    context.view_layer.update()
    scans = []
    for obj in scan_objects(scene):
        scans.append({"name": obj.name, "path": obj["reliquary_source"],
                      "preview_points": int(obj.get("reliquary_preview_cap", settings.preview_points)),
                      "matrix": object_matrix(obj).tolist()})
    landmarks = {g: [list(map(float, m.matrix_world.translation)) for m in marks]
                 for g, marks in landmark_groups(scene).items()}
    planes = []
    for obj in plane_objects(scene):
        if obj.get("reliquary_offset_of"):
            continue
        planes.append({"name": obj.name, "landmarks": obj.get("reliquary_landmarks", obj.name),
                       "method": obj.get("reliquary_method", "orthogonal"),
                       "flip": bool(obj.get("reliquary_flip", False)), "matrix": object_matrix(obj).tolist()})
    # offset copies after their source (possibly chained)
    pending = [o for o in plane_objects(scene) if o.get("reliquary_offset_of")]
    known = {p["name"] for p in planes}
    while pending:
        ready = [o for o in pending if o["reliquary_offset_of"] in known]
        if not ready:
            raise ValueError("offset plane %s: its source plane %r is gone" % (
                pending[0].name, pending[0]["reliquary_offset_of"]))
        for o in ready:
            planes.append({"name": o.name, "offset_of": o["reliquary_offset_of"],
                           "distance": float(o["reliquary_offset_distance"]), "matrix": object_matrix(o).tolist()})
            known.add(o.name)
            pending.remove(o)
    components = []
    for comp in settings.components:
        c = {"name": comp.name, "planes": [{"plane": u.plane.name if u.plane else "", "keep": u.keep,
                                            "offset": float(u.offset)} for u in comp.planes]}
        if comp.manual != "none":
            sel = {}
            for obj in scan_objects(scene):
                s = read_selection(obj, comp.name)
                if s is not None and s.any():
                    sel[obj.name] = np.flatnonzero(s).tolist()
            c["manual"] = {"mode": comp.manual, "selection": sel}
        c["mesh"] = mesh_settings_of(comp.mesh, comp.name + ".mesh").to_dict()
        c["holes"] = holes_settings_of(comp.mesh, comp.name + ".holes").to_dict()
        components.append(c)
    fin = settings.finish
    finish = {"weld": clean_float(fin.weld), "simplify_faces": int(fin.simplify_faces), "camera": bool(fin.camera),
              "web": bool(fin.web), "texture": int(fin.texture), "tau": clean_float(fin.tau)}
    if fin.truth:
        finish["truth"] = bpy.path.abspath(fin.truth)
    extra = {"finish": finish}
    from .finish import seams_project

    extra.update(seams_project(settings))
    from .web import scene_annotations

    annotations = scene_annotations(scene)  # the Annotations collection's empties (scene frame)
    if annotations:
        extra["annotations"] = [dict(a, position=[float(x) for x in a["position"]]) for a in annotations]
    if settings.mesh_remainder:
        extra["remainder_mesh"] = mesh_settings_of(settings.remainder_mesh, "remainder_mesh").to_dict()
        extra["remainder_holes"] = holes_settings_of(settings.remainder_mesh, "remainder_holes").to_dict()
    else:  # said so: the run warns how many points are left out of the model
        extra["remainder_mesh"] = False
    return {
        "version": 2,
        "name": name or (os.path.splitext(os.path.basename(bpy.data.filepath))[0] or "reliquary"),
        "offset": [0.0, 0.0, 0.0] if offset is None else [float(v) for v in offset],
        "preview_points": int(settings.preview_points),
        "pose": settings.pose or "none",
        "scans": scans,
        "landmarks": landmarks,
        "planes": planes,
        "components": components,
        "remainder": settings.remainder_name,
        "settings": {"pick_tolerance": float(settings.pick_tolerance), "fit_method": settings.fit_method},
        **extra,
    }


def clear_workflow(context):
    """Removes every Reliquary object and component definition from the scene."""
    from .components import remove_component_objects

    remove_component_objects(context)
    for obj in list(context.scene.objects):
        if (obj.get("reliquary_kind") or obj.get("reliquary_landmark_group") or obj.get("reliquary_plane")
                or obj.get("reliquary_plane_arrow")):
            data = obj.data
            bpy.data.objects.remove(obj, do_unlink=True)
            if isinstance(data, bpy.types.Mesh) and data.users == 0:
                bpy.data.meshes.remove(data)
    context.scene.reliquary.components.clear()
    context.scene.reliquary.holes.clear()
    context.scene.reliquary.holes_object = ""
    if "reliquary_offset" in context.scene:
        del context.scene["reliquary_offset"]


def _project_path(path, project):
    """A path of the project file, absolute (relative paths are relative to the project's folder)."""
    base = os.path.dirname(project.get("path", "")) or os.getcwd()
    return os.path.normpath(os.path.join(base, os.path.expanduser(path)))


def _with_abs_patches(holes, project):
    if not holes or not holes.get("patches"):
        return holes
    return dict(holes, patches=[dict(p, path=_project_path(p["path"], project)) for p in holes["patches"]])


def read_project_scans(project, directory):
    """Worker for building a scene: reads the project's scans with its offset."""
    from .import_scan import read_scans

    offset = np.asarray(project["offset"], dtype=np.float64) if any(project["offset"]) else None
    paths = [s["path"] for s in project["scans"]]
    caps = [s["preview_points"] for s in project["scans"]]
    for p in paths:
        if not os.path.isfile(p):
            raise ValueError("project scan %s: no such file" % p)
    return lambda progress: read_scans(paths, caps, offset, directory, progress)


def build_scene(context, project, scan_results, fit_planes=True, timings=None):
    """Main thread: scans (already read), pose, landmarks, planes, components from a project."""
    import time

    from ..project import plane_matrices, scans_centre
    from .cache import set_scene_offset
    from .import_scan import add_scan_objects
    from .landmarks import new_landmark
    from .meshes import set_mesh_settings
    from .planes import create_plane_object, make_landmark_plane, scene_centre_and_size
    from .scene_cloud import set_object_matrix, write_selection

    t0 = time.perf_counter()
    # fit the planes first: a bad project must fail before the scene is touched
    centre = scans_centre([r["cloud"] for r in scan_results],
                          [s.get("matrix", np.eye(4)) for s in project["scans"]])
    matrices, fits = plane_matrices(project, scan_centre=centre)
    clear_workflow(context)
    settings = context.scene.reliquary
    settings.preview_points = project["preview_points"]
    settings.remainder_name = project["remainder"]
    settings.pose = project["pose"]
    if "pick_tolerance" in project["settings"]:
        settings.pick_tolerance = float(project["settings"]["pick_tolerance"])
    if any(project["offset"]):
        set_scene_offset(context.scene, project["offset"])
    objs = add_scan_objects(context, scan_results, names=[s["name"] for s in project["scans"]])
    by_name = {}
    for obj, s in zip(objs, project["scans"]):
        obj["reliquary_preview_cap"] = s["preview_points"]
        if "matrix" in s:
            set_object_matrix(obj, s["matrix"])
        by_name[s["name"]] = obj
    if timings is not None:
        timings["scene"] = time.perf_counter() - t0
    for group, pts in project["landmarks"].items():
        for p in pts:
            new_landmark(context, group, p)
    from .web import set_scene_annotations

    set_scene_annotations(context, project.get("annotations") or [])
    _, size = scene_centre_and_size(context)
    plane_objs = {}
    for p in project["planes"]:
        if "offset_of" in p:
            obj = create_plane_object(context, p["name"], matrices[p["name"]], size, {
                "reliquary_offset_of": p["offset_of"], "reliquary_offset_distance": p["distance"],
                "reliquary_rms": float(plane_objs[p["offset_of"]].get("reliquary_rms", 0.0))})
        else:
            obj, _ = make_landmark_plane(context, p["landmarks"], p["method"], p["flip"],
                                         matrix=matrices[p["name"]])
            if obj.name != p["name"]:
                obj.name = p["name"]
        plane_objs[p["name"]] = obj
    for c in project["components"]:
        comp = settings.components.add()
        comp.name = c["name"]
        for u in c["planes"]:
            use = comp.planes.add()
            use.plane, use.keep, use.offset = plane_objs[u["plane"]], u["keep"], u["offset"]
        if "manual" in c:
            comp.manual = c["manual"]["mode"]
            for scan_name, idx in c["manual"]["selection"].items():
                obj = by_name[scan_name]
                sel = np.zeros(len(obj.data.vertices), dtype=bool)
                idx = np.asarray(idx, dtype=np.int64)
                if len(idx) and idx.max() >= len(sel):
                    raise ValueError("component %r: selection index %d out of range for %s (%d preview points)"
                                     % (c["name"], idx.max(), scan_name, len(sel)))
                sel[idx] = True
                write_selection(obj, c["name"], sel)
        set_mesh_settings(comp.mesh, c.get("mesh"), _with_abs_patches(c.get("holes"), project))
    settings.mesh_remainder = project.get("remainder_mesh") is not False  # meshed unless the project says false
    if settings.mesh_remainder:
        set_mesh_settings(settings.remainder_mesh, project.get("remainder_mesh"),
                          _with_abs_patches(project.get("remainder_holes"), project))
    fin, finish = settings.finish, FinishSettings.parse(project.get("finish"))
    fin.weld, fin.simplify_faces, fin.camera, fin.tau = finish.weld, finish.simplify_faces, finish.camera, finish.tau
    fin.web, fin.texture = finish.web, finish.texture
    fin.truth = _project_path(finish.truth, project) if finish.truth else ""
    seams = SeamsSettings.parse(project.get("seams")).to_dict()
    fin.seams = seams.pop("enabled")
    fin.seams_settings = json.dumps(seams)
    fin.openings = json.dumps(project["openings"]) if project.get("openings") else ""
    return dict(scans=objs, planes=plane_objs, fits=fits)


class RELIQUARY_OT_save_project(Operator, bpy.types.Operator, ExportHelper):
    """Export the scene's scans, pose, landmarks, planes and components as a project file"""

    bl_idname = "reliquary.save_project"
    bl_label = "Save Project"

    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    bl_options = {"REGISTER"}  # writes a file; nothing to undo in the scene

    def run(self, context):
        from .. import project as project_io

        try:
            path = project_io.save(self.filepath, export_project(context))
            context.scene["reliquary_project_path"] = os.path.abspath(path)  # exports go beside it
        except (ValueError, OSError) as exc:
            raise ValueError("save project: %s" % exc) from exc
        self.report({"INFO"}, "Saved project %s" % path)


class RELIQUARY_OT_load_project(JobOperator, bpy.types.Operator, ImportHelper):
    """Rebuild the scene from a project file (replaces the scene's Reliquary objects)"""

    bl_idname = "reliquary.load_project"
    bl_label = "Load Project"

    filename_ext = ".json"
    filter_glob: StringProperty(default="*.json", options={"HIDDEN"})

    def prepare(self, context):
        from .. import project as project_io
        from .cache import cache_dir

        self._project = project_io.load(self.filepath)
        return read_project_scans(self._project, cache_dir()), "Loading project " + os.path.basename(self.filepath)

    def finish_job(self, context, results):
        built = build_scene(context, self._project, results)
        context.scene["reliquary_project_path"] = os.path.abspath(self.filepath)  # exports go beside it
        self.report({"INFO"}, "Loaded project %s: %d scans, %d planes, %d components" % (
            self._project["name"], len(built["scans"]), len(built["planes"]), len(self._project["components"])))
        return {"FINISHED"}


classes = (RELIQUARY_OT_save_project, RELIQUARY_OT_load_project)
