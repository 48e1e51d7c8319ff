"""Workflow II in the scene: component clouds -> coloured mesh objects (paper section 3.3).

"Reconstruct" reads a component's full-resolution cache on a worker thread and runs
reconstruction.mesh_component (normals -> sampling -> ball pivoting) with the settings stored on
the component; the result becomes a mesh object in the "Meshes" collection with the scan colours
as a point-domain byte colour attribute "Col" and a material that shows it. Re-running replaces
the component's mesh and its inserts. Cancelled or failed: the scene is left as it was.
"""
from dataclasses import fields

import bpy
import numpy as np
from bpy.props import BoolProperty, StringProperty

from ..settings import HolesSettings, MeshSettings, format_radii
from .jobs import JobOperator

from .objects import MESHES, component_cache, component_object, create_mesh_object, objects_of, remove_objects, target


# --- settings: scene properties <-> settings.MeshSettings / HolesSettings -----------------------------

MESH_FIELDS = tuple(f.name for f in fields(MeshSettings))


def clean_float(v):
    """A float property's value without float32 noise (0.03, not 0.029999999329)."""
    return float("%.7g" % v) if isinstance(v, float) else v


def mesh_settings_of(ms, where="mesh"):
    """A ReliquaryMeshSettings as settings.MeshSettings (SettingsError names `where`)."""
    return MeshSettings.parse({k: clean_float(getattr(ms, k)) for k in MESH_FIELDS}, where)


def holes_settings_of(ms, where="holes"):
    """The hole settings of a ReliquaryMeshSettings as settings.HolesSettings."""
    return HolesSettings.parse({
        "close_max_edges": int(ms.close_max_edges),
        "fill": [{"face": f.face, "mode": f.mode} for f in ms.fills] if len(ms.fills) or not ms.auto_fill else "auto",
        "patches": [{"path": p.path, "support": clean_float(p.support)} for p in ms.patches]}, where)


def set_mesh_settings(ms, mesh=None, holes=None):
    """Fills a ReliquaryMeshSettings from project dicts (missing keys keep the defaults)."""
    for key, value in MeshSettings.parse(mesh or {}).to_dict().items():
        setattr(ms, key, format_radii(value) if key == "radii" else value)
    if holes is None:
        return
    h = HolesSettings.parse(holes)
    ms.close_max_edges = h.close_max_edges
    ms.fills.clear()
    ms.auto_fill = h.fill == "auto"
    for f in ([] if h.fill == "auto" else h.fill):
        item = ms.fills.add()
        item.face, item.mode = str(f.face), f.mode
    ms.patches.clear()
    for p in h.patches:
        item = ms.patches.add()
        item.path, item.support = p.path, p.support


# --- reconstruct ----------------------------------------------------------------------------------

def gather_reconstruct(context, names, with_holes=False):
    """Main thread: [(name, cache path, MeshSettings, HolesSettings or None)] (raises ValueError
    before any work). with_holes: also close, fill and patch as the component's settings say."""
    jobs = []
    for name in names:
        _, ms, is_remainder = target(context, name)
        holes = holes_settings_of(ms, name + ".holes") if with_holes else None
        jobs.append((name, component_cache(context.scene, name), mesh_settings_of(ms, name + ".mesh"), holes,
                     is_remainder))
    return jobs


def interior_point(context):
    """The centre of the clouds' bounding box: where unoriented normals are turned to (the room's inside)."""
    from .planes import scene_centre_and_size

    centre, _ = scene_centre_and_size(context)
    return None if centre is None else np.asarray(centre, dtype=np.float64)


def reconstruct_work(jobs, offset, interior=None):
    """Worker (no bpy): meshes each component in turn (workflow.mesh, then workflow.holes when
    asked); returns [(name, Mesh, points, inserts)]."""
    def work(progress):
        from .. import workflow
        from ..pipeline import check_progress, sub_progress
        from .cache import read_full

        out = []
        n = len(jobs)
        for i, (name, path, ms, holes, is_remainder) in enumerate(jobs):
            check_progress(progress, i / n)
            cloud = read_full(path, offset)
            mid = (i + 0.7) / n if holes else (i + 1) / n
            try:
                mesh = workflow.mesh(cloud, ms, interior, sub_progress(progress, i / n, mid))
                inserts = [] if holes is None else workflow.holes(
                    cloud, mesh, holes, mesh.offset, sub_progress(progress, mid, (i + 1) / n),
                    remainder=is_remainder).inserts
            except ValueError as exc:
                raise ValueError("%s: %s" % (name, exc)) from None
            out.append((name, mesh, len(cloud), inserts))
        check_progress(progress, 1.0)
        return out
    return work


def apply_reconstruct(context, results):
    """Main thread: replaces each component's mesh (and its inserts) by the new one."""
    from .objects import apply_inserts

    settings = context.scene.reliquary
    objs = {}
    for name, mesh, _, inserts in results:
        old = objects_of(context.scene, ("mesh", "insert", "hole_outline"), component=name)
        if settings.holes_object in {o.name for o in old}:
            settings.holes.clear()
            settings.holes_object = ""
        remove_objects(old)
        obj = create_mesh_object(context, name + "-mesh", mesh, MESHES, "mesh", component=name)
        comp_obj = component_object(context.scene, name)
        if comp_obj is not None:
            comp_obj.hide_set(True)  # the mesh stands for the cloud now
        objs[name] = obj
        apply_inserts(context, name, inserts)
    return objs


class _Reconstruct(JobOperator):
    def prepare(self, context):
        from .cache import scene_offset

        jobs = gather_reconstruct(context, self.names(context), with_holes=self.with_holes)
        label = "Reconstructing " + (jobs[0][0] if len(jobs) == 1 else "%d components" % len(jobs))
        return reconstruct_work(jobs, scene_offset(context.scene), interior_point(context)), label

    def finish_job(self, context, results):
        apply_reconstruct(context, results)
        self.report({"INFO"}, "Reconstructed " + ", ".join(
            "%s: %d points -> %d triangles%s" % (n, p, len(m.faces), " + %d in inserts" % sum(len(i[2].faces) for i in ins)
                                                 if ins else "") for n, m, p, ins in results))
        return {"FINISHED"}


class RELIQUARY_OT_reconstruct(_Reconstruct, bpy.types.Operator):
    """Mesh the component from its full-resolution points: normals, sampling, ball pivoting (worker thread; Esc cancels)"""

    bl_idname = "reliquary.reconstruct"
    bl_label = "Reconstruct"
    bl_options = {"REGISTER", "UNDO"}

    component: StringProperty(name="Component", default="", description="Empty: the active component")
    with_holes: BoolProperty(name="Holes too", default=False,
                             description="Also close small holes and run the component's plane fills")

    def names(self, context):
        return [target(context, self.component)[0]]


class RELIQUARY_OT_reconstruct_all(_Reconstruct, bpy.types.Operator):
    """Mesh every component (and the remainder when "Mesh the remainder" is on) with its own settings"""

    bl_idname = "reliquary.reconstruct_all"
    bl_label = "Reconstruct All"
    bl_options = {"REGISTER", "UNDO"}

    with_holes: BoolProperty(name="Holes too", default=True,
                             description="Also close small holes and run each component's plane fills")

    def names(self, context):
        settings = context.scene.reliquary
        names = [c.name for c in settings.components if component_object(context.scene, c.name) is not None]
        if settings.mesh_remainder:
            names.append(settings.remainder_name)
        if not names:
            raise ValueError("nothing to reconstruct: run Segment first")
        return names


class RELIQUARY_OT_fill_add(bpy.types.Operator):
    """Add a bounding-plane fill to the component's settings (Reconstruct all / headless run them)"""

    bl_idname = "reliquary.fill_add"
    bl_label = "Add Fill"
    bl_options = {"REGISTER", "UNDO"}

    def execute(self, context):
        try:
            _, ms, _ = target(context)
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        ms.fills.add()
        return {"FINISHED"}


class RELIQUARY_OT_fill_remove(bpy.types.Operator):
    """Remove this bounding-plane fill from the component's settings"""

    bl_idname = "reliquary.fill_remove"
    bl_label = "Remove Fill"
    bl_options = {"REGISTER", "UNDO"}

    index: bpy.props.IntProperty(default=0, min=0, description="The fill to remove")

    def execute(self, context):
        try:
            _, ms, _ = target(context)
            if self.index >= len(ms.fills):
                raise ValueError("remove fill: there is no fill %d (the component has %d)" % (self.index, len(ms.fills)))
        except ValueError as exc:
            self.report({"ERROR"}, str(exc))
            return {"CANCELLED"}
        ms.fills.remove(self.index)
        return {"FINISHED"}


classes = (RELIQUARY_OT_reconstruct, RELIQUARY_OT_reconstruct_all, RELIQUARY_OT_fill_add, RELIQUARY_OT_fill_remove)
