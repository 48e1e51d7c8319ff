"""Holes of a component mesh (paper section 3.4): list, frame, close, fill from a bounding plane,
fit a user-made patch.

Every insert is its own object in the "Inserts" collection, parented to (and tagged with) its
component's mesh, so it can be removed or redone: redoing an insert of the same kind (and face,
or patch source) replaces it. The work runs on a worker thread; cancelled or failed, nothing
in the scene changes.
"""
import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, IntProperty, StringProperty

from ..settings import HolesSettings, PatchSettings
from .jobs import JobOperator, Operator, require_native
from .props import HOLE_PICKED
from .objects import (INSERTS, apply_inserts, component_cache, mesh_object,
                      object_mesh, objects_of, remove_objects, target)

BOX_FACES = "Box faces"
_loops = {}  # mesh object name -> list of loops (vertex indices) of the last Find holes


def hole_mesh_object(context, name):
    obj = mesh_object(context.scene, name)
    if obj is None:
        raise ValueError("%s: no mesh yet (run Reconstruct first)" % name)
    return obj


# --- bpy-free work -----------------------------------------------------------------------------

def close_work(mesh, max_edges):
    def work(progress):
        from .. import reconstruction

        return [("close", "", reconstruction.close_small_holes(mesh, max_edges=max_edges, progress=progress))]
    return work


def fill_work(cache, offset, mesh, fills):
    """fills: [(face, mode)]; face "auto" or 0..5."""
    def work(progress):
        from .. import reconstruction
        from ..pipeline import check_progress, sub_progress
        from .cache import read_full

        cloud = read_full(cache, offset)
        out = []
        for i, (face, mode) in enumerate(fills):
            check_progress(progress, i / len(fills))
            insert = reconstruction.fill_from_plane(cloud, mesh, face=face, mode=mode,
                                                    progress=sub_progress(progress, i / len(fills), (i + 1) / len(fills)))
            out.append(("fill", str(face), insert))
        return out
    return work


def patch_work(patches, mesh, rim_distance):
    """patches: [(source name, Mesh, support)]."""
    def work(progress):
        from .. import reconstruction
        from ..pipeline import check_progress, sub_progress

        out = []
        for i, (source, patch, support) in enumerate(patches):
            check_progress(progress, i / len(patches))
            fitted = reconstruction.fit_patch(patch, mesh, support=support, rim_distance=rim_distance,
                                              progress=sub_progress(progress, i / len(patches), (i + 1) / len(patches)))
            out.append(("patch", source, fitted))
        return out
    return work


# --- scene --------------------------------------------------------------------------------------

def find_holes_into(context, obj, max_small_edges=HolesSettings.default("small_max_edges")):
    """Fills the scene's holes list from a mesh object; returns the holes (bpy-free dicts)."""
    from .. import reconstruction

    holes = reconstruction.find_holes(object_mesh(obj), max_small_edges=max_small_edges)
    settings = context.scene.reliquary
    settings.holes.clear()
    for i, h in enumerate(holes):
        item = settings.holes.add()
        item.name = "%s #%d" % (obj.name, i)
        item.loop = i
        item.edges = int(h["edges"])
        item.perimeter = float(h["perimeter"])
        item.radius = float(h["radius"])
        item.area = float(h.get("area", 0.0))
        item.planarity = float(h.get("planarity", 0.0))
        item.kind = str(h["kind"])
        item.centroid = [float(x) for x in h["centroid"]]
        item.normal = [float(x) for x in h["normal"]]
    settings.holes_object = obj.name
    _loops[obj.name] = [np.asarray(h["loop"], dtype=np.int64) for h in holes]
    settings["active_hole"] = -1  # no framing on the refresh itself
    obj["reliquary_holes"] = len(holes)
    return holes


HOLE_OUTLINE = "Hole outline"


def show_hole_outline(context, obj, loop):
    """The loop as an edge-only object drawn in front (selected: orange), replacing the last one."""
    from .scene_cloud import scene_collection

    remove_objects([o for o in bpy.data.objects if o.get("reliquary_kind") == "hole_outline"])
    v = object_mesh(obj).vertices[loop]
    me = bpy.data.meshes.new(HOLE_OUTLINE)
    me.from_pydata(v.tolist(), [(i, (i + 1) % len(v)) for i in range(len(v))], [])
    out = bpy.data.objects.new(HOLE_OUTLINE, me)
    out["reliquary_kind"] = "hole_outline"
    out["reliquary_component"] = obj.get("reliquary_component", "")
    out.show_in_front = True
    scene_collection(context, INSERTS).objects.link(out)
    return out


def frame_active_hole(context):
    """Outlines the active hole, selects its loop on the mesh and points every 3D view at it from the room."""
    from mathutils import Vector

    settings = context.scene.reliquary
    i = settings.active_hole
    if not 0 <= i < len(settings.holes):
        return
    hole = settings.holes[i]
    obj = bpy.data.objects.get(settings.holes_object)
    if obj is not None and context.mode == "OBJECT":
        loops = _loops.get(obj.name)
        if loops is not None and hole.loop < len(loops) and loops[hole.loop].max(initial=-1) < len(obj.data.vertices):
            loop = loops[hole.loop]
            sel = np.zeros(len(obj.data.vertices), dtype=bool)
            sel[loop] = True
            obj.data.vertices.foreach_set("select", sel)  # Tab into edit mode: the loop is selected
            obj.data.update()
            for o in context.view_layer.objects:
                o.select_set(False)
            obj.hide_set(False)
            outline = show_hole_outline(context, obj, loop)
            outline.select_set(True)
            context.view_layer.objects.active = outline
    centre = Vector(hole.centroid)
    distance = max(3.0 * hole.radius, 0.6)
    view = hole_viewpoint(context, hole, distance)
    for window in context.window_manager.windows:
        for area in window.screen.areas:
            if area.type != "VIEW_3D":
                continue
            rv3d = area.spaces.active.region_3d
            rv3d.view_location = centre
            rv3d.view_distance = view["distance"]
            # look at the hole from the open side: nothing between the eye and the hole
            rv3d.view_rotation = Vector(view["direction"]).to_track_quat("-Z", "Y")
            area.spaces.active.clip_start = min(area.spaces.active.clip_start, 0.02)
            area.tag_redraw()


def hole_viewpoint(context, hole, distance):
    """walkthrough.open_viewpoint against every visible mesh of the scene (the hole's own mesh,
    the other components, inserts, the model): dict(eye, direction, distance, free, tilt)."""
    from ..walkthrough import open_viewpoint
    from .meshes import interior_point

    vs, fs, n = [], [], 0
    for o in context.scene.objects:
        if o.type != "MESH" or o.get("reliquary_kind") not in ("mesh", "insert", "model", "web"):
            continue
        if not o.visible_get() and o.name != context.scene.reliquary.holes_object:
            continue
        m = object_mesh(o)  # the scene frame
        vs.append(m.vertices)
        fs.append(np.asarray(m.faces).reshape(-1, 3) + n)
        n += len(m.vertices)
    normal = np.asarray(hole.normal, dtype=np.float64)
    if not vs or np.linalg.norm(normal) < 0.5:
        d = np.array([0.0, 0.0, -1.0])
        return dict(eye=np.asarray(hole.centroid) - distance * d, direction=d, distance=distance, free=np.inf, tilt=0.0)
    return open_viewpoint(np.concatenate(vs), np.concatenate(fs), hole.centroid, normal, distance,
                          towards=interior_point(context))


def show_box_faces(context, component, faces):
    """The component's six OBB faces as selectable plane objects in the "Box faces" collection."""
    from .scene_cloud import scene_collection

    remove_box_faces(context)
    coll = scene_collection(context, BOX_FACES)
    mat = bpy.data.materials.get("Reliquary Box Face") or bpy.data.materials.new("Reliquary Box Face")
    mat.diffuse_color = (0.25, 0.55, 1.0, 0.35)
    mat.blend_method = "BLEND"
    objs = []
    for f in faces:
        corners = np.asarray(f["corners"], dtype=np.float32).reshape(4, 3)
        me = bpy.data.meshes.new("%s-face-%d" % (component, f["index"]))
        me.from_pydata([tuple(map(float, c)) for c in corners], [], [(0, 1, 2, 3)])
        me.materials.append(mat)
        obj = bpy.data.objects.new("%s-face-%d" % (component, f["index"]), me)
        obj["reliquary_kind"] = "box_face"
        obj["reliquary_component"] = component
        obj["reliquary_box_face"] = int(f["index"])
        obj["reliquary_points_near"] = int(f.get("points_near", 0))
        obj.show_name = True
        obj.display_type = "WIRE"  # the component stays visible through it; selected: orange
        obj.show_in_front = True
        coll.objects.link(obj)
        objs.append(obj)
    return objs


def remove_box_faces(context):
    remove_objects([o for o in bpy.data.objects if o.get("reliquary_kind") == "box_face"])


HOLE_PICKED["frame"] = frame_active_hole  # a dict: re-importing replaces, never doubles


class _InsertJob(JobOperator):
    component: StringProperty(name="Component", default="", description="Empty: the active component")

    def finish_job(self, context, inserts):
        made = apply_inserts(context, self._component, inserts)
        self.after(context, inserts, made)
        return {"FINISHED"}

    def after(self, context, inserts, made):
        faces = sum(len(i.faces) for _, _, i in inserts)
        self.report({"INFO"}, "%s: %s (%d new triangles)" % (self._component, self.bl_label, faces))


class RELIQUARY_OT_find_holes(Operator, bpy.types.Operator):
    """List the boundary loops of the component's mesh (longest first); pick one to frame it"""

    bl_idname = "reliquary.find_holes"
    bl_label = "Find Holes"

    component: StringProperty(name="Component", default="")

    needs_native = True

    def run(self, context):
        name, ms, _ = target(context, self.component)
        obj = hole_mesh_object(context, name)
        holes = find_holes_into(context, obj)
        kinds = {}
        for h in holes:
            kinds[h["kind"]] = kinds.get(h["kind"], 0) + 1
        self.report({"INFO"}, "%s: %d holes (%s)" % (name, len(holes), ", ".join("%d %s" % (n, k) for k, n in kinds.items())))


class RELIQUARY_OT_close_holes(_InsertJob, bpy.types.Operator):
    """Close the small holes of the component's mesh (Liepa) as an insert object (worker thread; Esc cancels)"""

    bl_idname = "reliquary.close_holes"
    bl_label = "Close Small Holes"

    max_edges: IntProperty(name="Max edges", default=-1, description="-1: the component's setting")

    def prepare(self, context):
        name, ms, _ = target(context, self.component)
        obj = hole_mesh_object(context, name)
        max_edges = self.max_edges if self.max_edges >= 0 else ms.close_max_edges
        if max_edges <= 0:
            raise ValueError("%s: closing is off (set Close up to > 0)" % name)
        self._component = name
        return close_work(object_mesh(obj), max_edges), "Closing small holes of " + name

    def after(self, context, inserts, made):
        r = inserts[0][2].report
        self.report({"INFO"}, "%s: closed %d holes (%d new triangles), skipped %d" % (
            self._component, r.get("closed", 0), len(inserts[0][2].faces), r.get("skipped", 0)))


class RELIQUARY_OT_show_box_faces(Operator, bpy.types.Operator):
    """Show the six faces of the component's oriented bounding box as planes: select one to fill from it"""

    bl_idname = "reliquary.show_box_faces"
    bl_label = "Show Box Faces"

    component: StringProperty(name="Component", default="")
    hide: bpy.props.BoolProperty(default=False, description="Remove the box face objects")

    def run(self, context):
        from .. import reconstruction
        from .cache import read_full, scene_offset

        if self.hide:
            remove_box_faces(context)
            return None
        require_native()  # hiding works without it
        name, _, _ = target(context, self.component)
        faces = reconstruction.box_faces(read_full(component_cache(context.scene, name), scene_offset(context.scene)))
        objs = show_box_faces(context, name, faces)
        best = max(faces, key=lambda f: f.get("points_near", 0))
        self.report({"INFO"}, "%s: 6 box faces; face %d has the most points near it (%d)" % (
            name, best["index"], best.get("points_near", 0)))
        for o in context.view_layer.objects:
            o.select_set(False)
        return {"FINISHED"} if objs else {"CANCELLED"}


class RELIQUARY_OT_fill_plane(_InsertJob, bpy.types.Operator):
    """Fill the planar missing region from a face of the component's bounding box (the selected box face, or auto)"""

    bl_idname = "reliquary.fill_plane"
    bl_label = "Fill from Bounding Plane"

    face: StringProperty(name="Face", default="", description='"auto", 0..5, or empty: the selected box face, else auto')
    mode: EnumProperty(items=(("holes", "Holes", "Only where the mesh has no surface"),
                              ("hull", "Hull", "The whole hull of the projected points")), default="holes")
    remember: bpy.props.BoolProperty(default=True, description="Add the fill to the component's settings")

    def resolve_face(self, context, name):
        if self.face:
            if self.face == "auto":
                return "auto"
            try:
                i = int(self.face)
            except ValueError:
                i = -1
            if not 0 <= i <= 5:
                raise ValueError("face: expected auto or 0..5, got %r" % self.face)
            return i
        ob = context.active_object
        if ob is not None and ob.get("reliquary_kind") == "box_face" and ob.get("reliquary_component") == name \
                and ob.select_get():
            return int(ob["reliquary_box_face"])
        return "auto"

    def prepare(self, context):
        from .cache import scene_offset

        name, ms, _ = target(context, self.component)
        obj = hole_mesh_object(context, name)
        face = self.resolve_face(context, name)
        work = fill_work(component_cache(context.scene, name), scene_offset(context.scene), object_mesh(obj),
                         [(face, self.mode)])
        self._component, self._ms, self._face = name, ms, face
        return work, "Filling %s from box face %s" % (name, face)

    def after(self, context, inserts, made):
        ms = self._ms
        if self.remember and not any(f.face == str(self._face) and f.mode == self.mode for f in ms.fills):
            item = ms.fills.add()
            item.face, item.mode = str(self._face), self.mode
        r = inserts[0][2].report
        self.report({"INFO"}, "%s: filled from face %s (%d new triangles, ICP RMSE %.1f mm)" % (
            self._component, r.get("face", self._face), len(inserts[0][2].faces), 1000 * float(r.get("icp_rmse", 0.0))))


def is_patch_candidate(obj):
    return obj is not None and obj.type == "MESH" and obj.get("reliquary_kind") in (None, "patch") \
        and len(obj.data.polygons) > 0


class RELIQUARY_OT_fit_patch(_InsertJob, bpy.types.Operator):
    """Fit the selected mesh (a patch you placed over a hole) to the component's mesh: ICP then CSRBF"""

    bl_idname = "reliquary.fit_patch"
    bl_label = "Fit Patch"

    patch: StringProperty(name="Patch", default="", description="Patch object (default: the active object)")
    support: FloatProperty(name="Support", default=PatchSettings.default("support"), min=0.001, subtype="DISTANCE",
                           unit="LENGTH", description=PatchSettings.doc("support"))
    rim_distance: FloatProperty(name="Rim distance", default=PatchSettings.default("rim_distance"), min=0.001,
                                subtype="DISTANCE", unit="LENGTH", description=PatchSettings.doc("rim_distance"))

    def prepare(self, context):
        name, _, _ = target(context, self.component)
        obj = hole_mesh_object(context, name)
        patch = bpy.data.objects.get(self.patch) if self.patch else context.active_object
        if not is_patch_candidate(patch):
            raise ValueError("fit patch: select a mesh you made over the hole (e.g. a duplicated, moved piece)")
        work = patch_work([(patch.name, object_mesh(patch, offset=obj.get("reliquary_offset")), self.support)],
                          object_mesh(obj), self.rim_distance)
        self._component, self._patch = name, patch.name
        return work, "Fitting patch %s to %s" % (patch.name, name)

    def after(self, context, inserts, made):
        src = bpy.data.objects.get(self._patch)
        if src is not None:
            src["reliquary_kind"] = "patch"
            src["reliquary_component"] = self._component
            src.hide_set(True)  # kept (hidden) so the patch can be moved and fitted again
        r = inserts[0][2].report
        self.report({"INFO"}, "%s: patch fitted (rotation %.1f deg, gap p95 %.1f -> %.1f mm)" % (
            self._component, float(r.get("rotation_deg", 0.0)), 1000 * float(r.get("gap_p95_rigid", 0.0)),
            1000 * float(r.get("gap_p95_after", 0.0))))


class RELIQUARY_OT_remove_inserts(Operator, bpy.types.Operator):
    """Remove the component's inserts (closed holes, fills, patches)"""

    bl_idname = "reliquary.remove_inserts"
    bl_label = "Remove Inserts"

    component: StringProperty(name="Component", default="")

    def run(self, context):
        name, _, _ = target(context, self.component)
        objs = objects_of(context.scene, ("insert",), component=name)
        remove_objects(objs)
        self.report({"INFO"}, "%s: removed %d inserts" % (name, len(objs)))


class RELIQUARY_UL_holes(bpy.types.UIList):
    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index=0):
        icons = {"small": "DOT", "planar": "MESH_PLANE", "curved": "SPHERECURVE", "outer": "MESH_CIRCLE"}
        split = layout.split(factor=0.45, align=True)
        split.label(text=item.kind, icon=icons.get(item.kind, "DOT"))
        split.label(text="%d e %.1f m" % (item.edges, item.perimeter))


classes = (RELIQUARY_OT_find_holes, RELIQUARY_OT_close_holes, RELIQUARY_OT_show_box_faces, RELIQUARY_OT_fill_plane,
           RELIQUARY_OT_fit_patch, RELIQUARY_OT_remove_inserts, RELIQUARY_UL_holes)
