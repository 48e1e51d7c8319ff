"""The Reliquary tab in the 3D view's sidebar (N panel): Workflow I then Workflow II, top to bottom."""
import bpy


def _native_box(layout):
    """Draws why the native module is missing; returns True when it is."""
    from .. import native

    reason = native.missing_reason()
    if not reason:
        return False
    box = layout.box()
    box.alert = True
    box.label(text="Native module missing:", icon="ERROR")
    box.label(text="run scripts/setup.sh to build it")
    return True


def _needs_native(layout):
    """Draws a one-line note and returns True when the native module is missing."""
    from .. import native

    if native.available():
        return False
    layout.label(text="needs the native module", icon="ERROR")
    return True


def short_count(n):
    """Short point counts for a narrow sidebar: 35.6k, 2.0M."""
    n = int(n)
    if n >= 1_000_000:
        return "%.1fM" % (n / 1e6)
    if n >= 10_000:
        return "%.0fk" % (n / 1e3)
    if n >= 1000:
        return "%.1fk" % (n / 1e3)
    return str(n)


class _Panel:
    """A sidebar panel: draw_panel(layout, context, settings) runs once the native module is there
    (native_missing draws why it is not)."""

    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Reliquary"
    native_missing = staticmethod(_needs_native)

    def draw(self, context):
        if not self.native_missing(self.layout):
            self.draw_panel(self.layout, context, context.scene.reliquary)


class VIEW3D_PT_reliquary_scans(_Panel, bpy.types.Panel):
    bl_label = "1 Scans"
    native_missing = staticmethod(_native_box)

    def draw_panel(self, layout, context, settings):
        from .scene_cloud import scan_objects

        row = layout.row(align=True)
        row.operator("reliquary.import_scan", icon="IMPORT", text="Import Scans")
        scans = scan_objects(context.scene)
        if not scans:
            layout.label(text="No scans yet", icon="INFO")
        col = layout.column(align=True)
        for o in scans:
            col.label(text="%s: %s (%s shown)" % (o.name, short_count(o.get("reliquary_points", 0)),
                                                  short_count(o.get("reliquary_preview_points", 0))),
                      icon="OUTLINER_OB_POINTCLOUD")
        from .cache import missing_caches, reimport_hint

        for o in missing_caches(context.scene):  # never silently: say what is missing and the way back
            box = layout.box()
            box.alert = True
            box.label(text="%s: cache file missing" % o.name, icon="ERROR")
            box.label(text=reimport_hint(o))
            if o.get("reliquary_kind") == "scan":
                box.operator("reliquary.reimport_cache", icon="FILE_REFRESH").name = o.name
        from .registration import draw_panel as draw_registration

        draw_registration(layout, context)
        col = layout.column(align=True)
        col.operator("reliquary.load_project", icon="FILE_FOLDER", text="Load Project")
        col.operator("reliquary.save_project", icon="FILE_TICK", text="Save Project")
        layout.prop(context.scene.reliquary, "pack_caches")


class VIEW3D_PT_reliquary_pose(_Panel, bpy.types.Panel):
    bl_label = "2 Pose"

    def draw_panel(self, layout, context, settings):
        col = layout.column(align=True)
        col.operator("reliquary.align", text="Align upright", icon="EMPTY_SINGLE_ARROW").mode = "upright"
        col.operator("reliquary.align", text="Align (PCA)", icon="ORIENTATION_GLOBAL").mode = "pca"
        applied = settings.pose_applied if settings.pose != "none" else ""  # what pose.describe said
        row = layout.row()
        row.label(text="Pose: " + (applied or {"none": "as imported", "pca": "PCA", "upright": "upright"}.get(
            settings.pose, settings.pose)))
        row.operator("reliquary.reset_pose", text="", icon="LOOP_BACK")


class VIEW3D_PT_reliquary_landmarks(_Panel, bpy.types.Panel):
    bl_label = "3 Landmarks & planes"

    def draw_panel(self, layout, context, settings):
        from .landmarks import LANDMARKS, landmark_groups
        from .planes import plane_objects

        row = layout.row(align=True)
        row.prop(settings, "landmark_group", text="Plane")
        row.operator("reliquary.new_landmark_group", text="", icon="ADD")
        col = layout.column(align=True)
        col.operator("reliquary.place_landmarks", icon="RESTRICT_SELECT_OFF")
        row = col.row(align=True)
        row.operator("reliquary.remove_landmark", text="Undo last", icon="LOOP_BACK")
        row.operator("reliquary.snap_landmarks", text="Snap", icon="SNAP_ON")
        col.prop(settings, "pick_tolerance", text="Pick cone")
        col.prop(settings, "landmark_warn_distance", text="Warn beyond")
        col = layout.column(align=True)
        col.prop(settings, "fit_method", text="Fit")
        col.operator("reliquary.plane_from_landmarks", icon="MESH_PLANE")
        col = layout.column(align=True)
        col.prop(settings, "offset_distance", text="Offset")
        col.operator("reliquary.offset_plane", icon="MOD_OFFSET")
        groups = landmark_groups(context.scene)
        planes = {o.get("reliquary_landmarks"): o for o in plane_objects(context.scene)
                  if not o.get("reliquary_offset_of")}
        coll = bpy.data.collections.get(LANDMARKS)
        if coll is not None:  # empty groups too (draw() must not create data)
            for c in coll.children:
                groups.setdefault(c.get("reliquary_landmark_group", c.name), [])
        if groups or planes:
            col = layout.column(align=True)
            col.label(text="Plane: landmarks, fit RMS")
            for g, marks in groups.items():
                icon = "RADIOBUT_ON" if g == settings.landmark_group else "RADIOBUT_OFF"
                p = planes.get(g)
                if p is not None:
                    state = "%.1f mm" % (1000 * p.get("reliquary_rms", 0.0))
                elif len(marks) >= 3:
                    state = "ready to fit"
                else:
                    state = "needs %d more" % (3 - len(marks))
                col.label(text="%s: %d, %s" % (g, len(marks), state), icon=icon)
                for m in marks:  # flagged clicks: keep or drop each
                    if m.get("reliquary_warning"):
                        r = col.row(align=True)
                        r.alert = True
                        r.label(text="%s %.2f m off" % (m.name.rsplit(".", 1)[-1], m.get("reliquary_warning_distance", 0.0)),
                                icon="ERROR")
                        keep = r.operator("reliquary.remove_landmark", text="", icon="CHECKMARK")
                        keep.name, keep.keep = m.name, True
                        r.operator("reliquary.remove_landmark", text="", icon="X").name = m.name
            for o in plane_objects(context.scene):
                if o.get("reliquary_offset_of"):
                    col.label(text="%s: %s %+.2f m" % (o.name, o["reliquary_offset_of"], o["reliquary_offset_distance"]),
                              icon="MOD_OFFSET")
        ob = context.active_object
        if ob is not None and ob.get("reliquary_plane"):
            box = layout.box()
            box.label(text="Active plane: " + ob.name, icon="MESH_PLANE")
            n = ob.matrix_world.to_3x3().col[2].normalized()
            box.label(text="normal %.2f %.2f %.2f" % tuple(n))
            box.label(text="fit RMS %.2f mm" % (1000 * ob.get("reliquary_rms", 0.0)))
            box.operator("reliquary.flip_plane", icon="ARROW_LEFTRIGHT")


class VIEW3D_PT_reliquary_components(_Panel, bpy.types.Panel):
    bl_label = "4 Components"

    def draw_panel(self, layout, context, settings):
        row = layout.row()
        row.template_list("RELIQUARY_UL_components", "", settings, "components", settings,
                          "active_component", rows=4)
        col = row.column(align=True)
        col.operator("reliquary.add_component", text="", icon="ADD")
        col.operator("reliquary.remove_component", text="", icon="REMOVE")
        if 0 <= settings.active_component < len(settings.components):
            comp = settings.components[settings.active_component]
            box = layout.box()
            box.prop(comp, "name")
            for i, use in enumerate(comp.planes):
                c = box.column(align=True)
                r = c.row(align=True)
                if use.plane is None:  # an empty slot: choose its plane here
                    r.prop(use, "plane", text="")
                else:  # the name only: a pointer field would add its own second ✕
                    r.label(text=use.plane.name, icon="MESH_PLANE")
                r.operator("reliquary.component_remove_plane", text="", icon="X").index = i
                r = c.row(align=True)
                r.prop(use, "keep", text="")
                r.prop(use, "offset", text="")
            box.operator("reliquary.component_add_plane", icon="ADD", text="Add Plane (active)")
            r = box.row(align=True)
            r.prop(comp, "manual", text="Sel.")
            r.operator("reliquary.component_store_selection", text="", icon="RESTRICT_SELECT_OFF").mode = \
                "subtract" if comp.manual == "subtract" else "add"
        layout.prop(settings, "remainder_name", text="Rest")
        row = layout.row(align=True)
        row.prop(settings, "show_kept_side", text="Kept side", icon="MOD_MASK")
        row.prop(settings, "component_colors", text="Colours", icon="COLOR")
        layout.operator("reliquary.segment", icon="MOD_BOOLEAN")
        if any(c.points >= 0 for c in settings.components):
            col = layout.column(align=True)
            col.label(text="Points per component:")
            for c in settings.components:
                col.label(text="%s: %s" % (c.name, "-" if c.points < 0 else "{:,}".format(c.points)),
                          icon="OUTLINER_OB_POINTCLOUD")
            col.label(text="%s: %s" % (settings.remainder_name, "{:,}".format(max(settings.remainder_points, 0))),
                      icon="OUTLINER_OB_POINTCLOUD")


def _target_row(layout, context):
    """Which component the mesh and holes panels work on; returns (name, settings) or (None, None)."""
    from .objects import target

    settings = context.scene.reliquary
    try:
        name, ms, _ = target(context)
    except ValueError:
        name, ms = None, None
    col = layout.column(align=True)
    col.label(text=name or "no component", icon="OUTLINER_OB_POINTCLOUD")
    col.prop(settings, "edit_remainder", text="Remainder (%s)" % settings.remainder_name)
    return name, ms


class VIEW3D_PT_reliquary_meshes(_Panel, bpy.types.Panel):
    bl_label = "5 Meshes"

    def draw_panel(self, layout, context, settings):
        from .objects import component_object, mesh_object, object_report

        name, ms = _target_row(layout, context)
        if ms is not None:
            col = layout.column(align=True)
            col.prop(ms, "sampling", text="")
            if ms.sampling != "none":
                row = col.row(align=True)
                row.prop(ms, "by", expand=True)
                col.prop(ms, "size" if ms.by == "radius" else "count",
                         text=("Radius" if ms.sampling == "poisson" else "Voxel") if ms.by == "radius" else "Points")
                if ms.by == "radius" and ms.size == 0:
                    col.label(text="0: from the measured spacing", icon="INFO")
            col.prop(ms, "normals_k", text="Normals k")
            col.prop(ms, "method", text="")
            if ms.method in ("poisson", "auto"):
                row = col.row(align=True)
                row.prop(ms, "poisson_depth")
                row.prop(ms, "poisson_trim")
                row.prop(ms, "poisson_support")
            if ms.method in ("ball_pivoting", "auto"):
                col.label(text="Ball radii, multiples of r:")
                col.prop(ms, "radii", text="")
                col.prop(ms, "min_component", text="Min piece")
            col.prop(ms, "smooth", text="Smooth (MLS)")
            sub = col.row(align=True)
            sub.active = ms.smooth
            sub.prop(ms, "smooth_radius", text="Within")
            if settings.edit_remainder:
                layout.prop(settings, "mesh_remainder")
            has_points = component_object(context.scene, name) is not None
            row = layout.row(align=True)
            row.enabled = has_points
            row.operator("reliquary.reconstruct", icon="MESH_ICOSPHERE")
            obj = mesh_object(context.scene, name)
            if obj is not None:
                r = object_report(obj)
                box = layout.box()
                col = box.column(align=True)
                col.label(text="%s triangles" % "{:,}".format(obj.get("reliquary_faces", 0)), icon="MESH_DATA")
                if r:
                    col.label(text="%s -> %s pts" % (short_count(r.get("points_in", 0)), short_count(r.get("points_sampled", 0))))
                    if "smoothed_points" in r:  # smoothing ran (0 moved: the scan is too sparse within the radius)
                        col.label(text="smoothed %s, mean %.1f mm" % (
                            short_count(r["smoothed_points"]), 1000 * float(r.get("smooth_mean_shift", 0.0))))
                    col.label(text="r %.1f mm" % (1000 * float(r.get("mean_spacing", 0.0))))
                    col.label(text="open edges %s" % short_count(r.get("boundary_edges", 0)))
                    col.label(text="non-manifold %s" % short_count(r.get("nonmanifold_edges", 0)))
            elif not has_points:
                layout.label(text="Segment first", icon="INFO")
        layout.separator()
        layout.operator("reliquary.reconstruct_all", icon="MOD_REMESH")
        layout.label(text="(meshes, closes and fills all)")


class VIEW3D_PT_reliquary_holes(_Panel, bpy.types.Panel):
    bl_label = "6 Holes"

    def draw_panel(self, layout, context, settings):
        from .objects import mesh_object, objects_of

        name, ms = _target_row(layout, context)
        if ms is None:
            return
        obj = mesh_object(context.scene, name)
        if obj is None:
            layout.label(text="Reconstruct first", icon="INFO")
            return
        layout.operator("reliquary.find_holes", icon="VIEWZOOM")
        if settings.holes_object == obj.name and len(settings.holes):
            layout.template_list("RELIQUARY_UL_holes", "", settings, "holes", settings, "active_hole", rows=4)
            if 0 <= settings.active_hole < len(settings.holes):
                h = settings.holes[settings.active_hole]
                col = layout.column(align=True)
                col.label(text="%s, %d edges" % (h.kind, h.edges))
                col.label(text="%.2f m around, r %.2f m" % (h.perimeter, h.radius))
        col = layout.column(align=True)
        row = col.row(align=True)
        row.prop(ms, "close_max_edges", text="Edges")
        row.operator("reliquary.close_holes", text="Close Small", icon="MOD_TRIANGULATE")
        col = layout.column(align=True)
        row = col.row(align=True)
        row.operator("reliquary.show_box_faces", text="Box Faces", icon="CUBE")
        row.operator("reliquary.show_box_faces", text="", icon="X").hide = True
        ob = context.active_object
        face = "selected face %d" % ob["reliquary_box_face"] if (
            ob is not None and ob.get("reliquary_kind") == "box_face" and ob.get("reliquary_component") == name
            and ob.select_get()) else "auto"
        col.operator("reliquary.fill_plane", icon="MESH_PLANE", text="Fill (%s)" % face)
        if not len(ms.fills):
            col.prop(ms, "auto_fill")
        if len(ms.fills):
            box = layout.box()
            box.label(text="Fills to redo:")
            for i, f in enumerate(ms.fills):
                r = box.row(align=True)
                r.prop(f, "face", text="")
                r.prop(f, "mode", text="")
                r.operator("reliquary.fill_remove", text="", icon="X").index = i
        col = layout.column(align=True)
        patch = context.active_object
        ok = patch is not None and patch.type == "MESH" and patch.get("reliquary_kind") in (None, "patch")
        row = col.row()
        row.enabled = ok
        row.operator("reliquary.fit_patch", icon="MOD_SHRINKWRAP",
                     text="Fit %s" % patch.name if ok else "Fit Patch (select one)")
        inserts = objects_of(context.scene, ("insert",), component=name)
        if inserts:
            box = layout.box()
            for o in inserts:
                box.label(text="%s %s" % (o.get("reliquary_insert", ""), short_count(o.get("reliquary_faces", 0))),
                          icon="MOD_BUILD")
            box.operator("reliquary.remove_inserts", icon="TRASH")


class VIEW3D_PT_reliquary_finish(_Panel, bpy.types.Panel):
    bl_label = "7 Finish"

    def draw_panel(self, layout, context, settings):
        from .finish import model_object
        from .objects import object_report, objects_of

        fin = settings.finish
        n_mesh = len(objects_of(context.scene, ("mesh",)))
        n_ins = len(objects_of(context.scene, ("insert",)))
        layout.label(text="%d meshes, %d inserts" % (n_mesh, n_ins), icon="MESH_DATA")
        row = layout.row(align=True)
        row.prop(fin, "weld")
        row.operator("reliquary.merge", icon="AUTOMERGE_ON")
        layout.prop(fin, "seams")
        if fin.seams and fin.openings:  # the project's loops left open (a doorway)
            import json

            names = [o.get("name", "?") for o in json.loads(fin.openings)]
            layout.label(text="left open: " + ", ".join(names), icon="OUTLINER_OB_EMPTY")
        model = model_object(context.scene, web=False)
        if model is not None:
            r = object_report(model)
            col = layout.column(align=True)
            col.label(text="Model %s tri" % short_count(len(model.data.polygons)), icon="CHECKMARK")
            col.label(text="non-manifold edges %s" % r.get("nonmanifold_edges", "?"))
            if "seams" in r:
                col.label(text="holes left %d, open edges %s" % (r["seams"]["after"]["holes"],
                                                               short_count(r["seams"]["after"]["boundary_edges"])))
        col = layout.column(align=True)
        col.prop(fin, "simplify_faces", text="Web tri")
        col.operator("reliquary.simplify", icon="MOD_DECIM", text="Simplify for Web")
        web = objects_of(context.scene, ("web",))
        if web:
            layout.label(text="Web model %s tri" % short_count(len(web[0].data.polygons)), icon="WORLD")
        col = layout.column(align=True)
        col.prop(fin, "glb_path", text="")
        col.operator("reliquary.export_web", icon="EXPORT")
        layout.operator("reliquary.add_camera", icon="VIEW_CAMERA")
        cam = context.scene.camera
        if cam is not None and cam.get("reliquary_kind") == "camera":
            layout.operator("reliquary.walk", icon="MOD_DYNAMICPAINT")
            layout.label(text="or Shift+` (gravity on)")
        col = layout.column(align=True)
        col.prop(fin, "texture", text="Site texture")
        col.operator("reliquary.export_web_site", icon="URL")  # blender/web.py: the walkthrough site


classes = (VIEW3D_PT_reliquary_scans, VIEW3D_PT_reliquary_pose, VIEW3D_PT_reliquary_landmarks,
           VIEW3D_PT_reliquary_components, VIEW3D_PT_reliquary_meshes, VIEW3D_PT_reliquary_holes,
           VIEW3D_PT_reliquary_finish)
