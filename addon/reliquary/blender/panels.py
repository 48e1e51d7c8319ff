"""The Reliquary tab in the 3D view's sidebar (N panel)."""
import bpy


class VIEW3D_PT_reliquary_scans(bpy.types.Panel):
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "Reliquary"
    bl_label = "Scans"

    def draw(self, context):
        from .. import native

        layout = self.layout
        reason = native.missing_reason()
        if reason:
            box = layout.box()
            box.alert = True
            box.label(text="Native module missing:", icon="ERROR")
            box.label(text="run scripts/setup.sh to build it")
            return
        layout.operator("reliquary.import_scan", icon="IMPORT")
        scans = [o for o in context.scene.objects if "reliquary_source" in o]
        for o in scans:
            row = layout.row()
            row.label(text=o.name, icon="OUTLINER_OB_POINTCLOUD")
            row.label(text="%d pts" % o.get("reliquary_points", 0))


classes = (VIEW3D_PT_reliquary_scans,)
