"""Scene properties of Workflow I: landmark groups, components (planes + sides + offsets)."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, IntProperty,
                       PointerProperty, StringProperty)

KEEP_ITEMS = (
    ("positive", "Positive", "Keep the side the plane's normal (arrow) points to"),
    ("negative", "Negative", "Keep the side behind the plane"),
)
MANUAL_ITEMS = (
    ("none", "None", "No manual selection"),
    ("add", "Add", "Add the stored edit-mode selection to the planes' region"),
    ("subtract", "Subtract", "Remove the stored edit-mode selection from the planes' region"),
)
METHOD_ITEMS = (
    ("orthogonal", "Orthogonal", "Least squares on the distances to the plane (SVD); works for walls"),
    ("z", "z = a0 x + a1 y + a2", "The paper's form; fails for vertical planes"),
)


def _is_plane(self, obj):
    return bool(obj.get("reliquary_plane"))


class ReliquaryComponentPlane(bpy.types.PropertyGroup):
    plane: PointerProperty(type=bpy.types.Object, name="Plane", poll=_is_plane,
                           description="A cutting plane object")
    keep: EnumProperty(items=KEEP_ITEMS, name="Keep", default="positive")
    offset: FloatProperty(name="Offset", default=0.0, subtype="DISTANCE", unit="LENGTH",
                          description="Move the plane along its normal for this component only")


class ReliquaryComponent(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", default="component")
    planes: CollectionProperty(type=ReliquaryComponentPlane)
    active_plane: IntProperty(default=0)
    manual: EnumProperty(items=MANUAL_ITEMS, name="Manual selection", default="none")
    points: IntProperty(name="Points", default=-1, description="Points in the last segmentation (-1: not run)")


class ReliquarySettings(bpy.types.PropertyGroup):
    components: CollectionProperty(type=ReliquaryComponent)
    active_component: IntProperty(default=0)
    landmark_group: StringProperty(name="Plane", default="plane-1",
                                   description="The landmark group (one per cutting plane) new landmarks go to")
    fit_method: EnumProperty(items=METHOD_ITEMS, name="Fit", default="orthogonal")
    offset_distance: FloatProperty(name="Distance", default=0.1, subtype="DISTANCE", unit="LENGTH",
                                   description="How far the parallel copy moves along the normal")
    pick_tolerance: FloatProperty(name="Pick tolerance", default=0.01, min=0.0005, max=0.2,
                                  subtype="ANGLE", description="Cone around the mouse ray that a point must be in")
    preview_points: IntProperty(name="Preview points", default=2_000_000, min=1000, max=50_000_000,
                                description="Total preview cap for segmentation results")
    remainder_name: StringProperty(name="Remainder", default="remainder")
    remainder_points: IntProperty(default=-1)
    pose: StringProperty(default="none", description="Last pose applied: none, pca or upright")
    hide_scans_after_segment: BoolProperty(name="Hide scans after segmenting", default=True)


classes = (ReliquaryComponentPlane, ReliquaryComponent, ReliquarySettings)


def register_extra():
    bpy.types.Scene.reliquary = PointerProperty(type=ReliquarySettings)


def unregister_extra():
    del bpy.types.Scene.reliquary
