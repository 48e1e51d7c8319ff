"""The Reliquary tab in the 3D view's sidebar (N panel): Workflow I top to bottom."""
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


def _count(n):
    return "{:,}".format(int(n))


class _Panel:
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Reliquary"


class VIEW3D_PT_reliquary_scans(_Panel, bpy.types.Panel):
    bl_label = "1 Scans"

    def draw(self, context):
        from .scene_cloud import scan_objects

        layout = self.layout
        if _native_box(layout):
            return
        row = layout.row(align=True)
        row.operator("reliquary.import_scan", icon="IMPORT", text="Import Scans")
        scans = scan_objects(context.scene)
        if not scans:
            layout.label(text="No scans yet", icon="INFO")
        for o in scans:
            row = layout.row()
            row.label(text=o.name, icon="OUTLINER_OB_POINTCLOUD")
            row.label(text="%s pts (%s shown)" % (_count(o.get("reliquary_points", 0)),
                                                 _count(o.get("reliquary_preview_points", 0))))
        row = layout.row(align=True)
        row.operator("reliquary.load_project", icon="FILE_FOLDER", text="Load Project")
        row.operator("reliquary.save_project", icon="FILE_TICK", text="Save Project")


class VIEW3D_PT_reliquary_pose(_Panel, bpy.types.Panel):
    bl_label = "2 Pose"

    def draw(self, context):
        from .. import native

        layout = self.layout
        if not native.available():
            layout.label(text="needs the native module", icon="ERROR")
            return
        row = layout.row(align=True)
        row.operator("reliquary.align", text="Align (PCA)", icon="ORIENTATION_GLOBAL").mode = "pca"
        row.operator("reliquary.align", text="Align upright", icon="EMPTY_SINGLE_ARROW").mode = "upright"
        pose = context.scene.reliquary.pose
        row = layout.row()
        row.label(text="Pose: " + {"none": "as imported", "pca": "PCA", "upright": "PCA upright"}.get(pose, pose))
        row.operator("reliquary.reset_pose", text="", icon="LOOP_BACK")


class VIEW3D_PT_reliquary_landmarks(_Panel, bpy.types.Panel):
    bl_label = "3 Landmarks & planes"

    def draw(self, context):
        from .. import native
        from .landmarks import LANDMARKS, landmark_groups
        from .planes import plane_objects

        layout = self.layout
        if not native.available():
            layout.label(text="needs the native module", icon="ERROR")
            return
        settings = context.scene.reliquary
        row = layout.row(align=True)
        row.prop(settings, "landmark_group", text="Plane")
        row.operator("reliquary.new_landmark_group", text="", icon="ADD")
        layout.operator("reliquary.place_landmarks", icon="RESTRICT_SELECT_OFF")
        row = layout.row(align=True)
        row.operator("reliquary.snap_landmarks", icon="SNAP_ON")
        row.prop(settings, "pick_tolerance", text="Tol")
        row = layout.row(align=True)
        row.prop(settings, "fit_method", text="")
        row.operator("reliquary.plane_from_landmarks", icon="MESH_PLANE")
        row = layout.row(align=True)
        row.prop(settings, "offset_distance")
        row.operator("reliquary.offset_plane", icon="MOD_OFFSET")
        groups = landmark_groups(context.scene)
        planes = {o.get("reliquary_landmarks"): o for o in plane_objects(context.scene)
                  if not o.get("reliquary_offset_of")}
        coll = bpy.data.collections.get(LANDMARKS)
        if coll is not None:  # empty groups too (draw() must not create data)
            for c in coll.children:
                groups.setdefault(c.get("reliquary_landmark_group", c.name), [])
        if groups or planes:
            col = layout.column(align=True)
            for g, marks in groups.items():
                row = col.row()
                icon = "RADIOBUT_ON" if g == settings.landmark_group else "RADIOBUT_OFF"
                row.label(text="%s: %d landmarks" % (g, len(marks)), icon=icon)
                p = planes.get(g)
                if p is not None:
                    row.label(text="RMS %.1f mm" % (1000 * p.get("reliquary_rms", 0.0)), icon="MESH_PLANE")
                elif len(marks) >= 3:
                    row.label(text="ready to fit")
                else:
                    row.label(text="need %d more" % (3 - len(marks)))
            for o in plane_objects(context.scene):
                if o.get("reliquary_offset_of"):
                    col.label(text="%s: %s %+.3f m" % (o.name, o["reliquary_offset_of"], o["reliquary_offset_distance"]),
                              icon="MOD_OFFSET")
        ob = context.active_object
        if ob is not None and ob.get("reliquary_plane"):
            box = layout.box()
            box.label(text="Active plane: " + ob.name, icon="MESH_PLANE")
            n = ob.matrix_world.to_3x3().col[2].normalized()
            box.label(text="normal %.3f %.3f %.3f" % tuple(n))
            box.label(text="fit RMS %.2f mm" % (1000 * ob.get("reliquary_rms", 0.0)))
            box.operator("reliquary.flip_plane", icon="ARROW_LEFTRIGHT")


class VIEW3D_PT_reliquary_components(_Panel, bpy.types.Panel):
    bl_label = "4 Components"

    def draw(self, context):
        from .. import native

        layout = self.layout
        if not native.available():
            layout.label(text="needs the native module", icon="ERROR")
            return
        settings = context.scene.reliquary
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
                r = box.row(align=True)
                r.prop(use, "plane", text="")
                r.prop(use, "keep", text="")
                r.prop(use, "offset", text="")
                op = r.operator("reliquary.component_remove_plane", text="", icon="X")
                op.index = i
            box.operator("reliquary.component_add_plane", icon="ADD", text="Add Plane (active object)")
            r = box.row(align=True)
            r.prop(comp, "manual", text="Selection")
            r.operator("reliquary.component_store_selection", text="", icon="RESTRICT_SELECT_OFF").mode = \
                "subtract" if comp.manual == "subtract" else "add"
        row = layout.row(align=True)
        row.prop(settings, "remainder_name")
        layout.operator("reliquary.segment", icon="MOD_BOOLEAN")
        if any(c.points >= 0 for c in settings.components):
            col = layout.column(align=True)
            for c in settings.components:
                r = col.row()
                r.label(text=c.name)
                r.label(text="-" if c.points < 0 else _count(c.points) + " pts")
            r = col.row()
            r.label(text=settings.remainder_name)
            r.label(text=_count(max(settings.remainder_points, 0)) + " pts")


classes = (VIEW3D_PT_reliquary_scans, VIEW3D_PT_reliquary_pose, VIEW3D_PT_reliquary_landmarks,
           VIEW3D_PT_reliquary_components)
