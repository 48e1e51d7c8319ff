"""Scene properties: Workflow I (landmark groups, components: planes + sides + offsets) and
Workflow II (per-component mesh and hole settings, the holes list, finishing settings)."""
import bpy
from bpy.props import (BoolProperty, CollectionProperty, EnumProperty, FloatProperty, FloatVectorProperty,
                       IntProperty, PointerProperty, StringProperty)

from ..landmark_check import WARN_DISTANCE as LANDMARK_WARN
from ..settings import (FillSettings, FinishSettings, HolesSettings, MeshSettings, PatchSettings, SeamsSettings,
                        format_radii)

M, H, F = MeshSettings.default, HolesSettings.default, FinishSettings.default  # every default is defined there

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


SAMPLING_ITEMS = (
    ("poisson", "Poisson disk", "Poisson-disk sampling: no two points closer than the radius"),
    ("voxel", "Voxel", "One point per voxel (uniform grid)"),
    ("none", "None", "Mesh every point"),
)
BY_ITEMS = (
    ("radius", "Size", "Poisson radius or voxel edge in metres"),
    ("count", "Count", "Aim for a number of points"),
)
FACE_ITEMS = (("auto", "Auto", "The box face the most points lie near"),) + tuple(
    (str(i), "Face %d" % i, "Face %d of the component's oriented bounding box" % i) for i in range(6))
FILL_MODE_ITEMS = (
    ("holes", "Holes", "Insert only where the mesh has no surface"),
    ("hull", "Hull", "The paper's whole hull of the projected points"),
)


class ReliquaryFill(bpy.types.PropertyGroup):
    face: EnumProperty(items=FACE_ITEMS, name="Face", default=str(FillSettings.default("face")))
    mode: EnumProperty(items=FILL_MODE_ITEMS, name="Mode", default=FillSettings.default("mode"))


class ReliquaryPatch(bpy.types.PropertyGroup):
    path: StringProperty(name="Patch", subtype="FILE_PATH", description="A patch mesh (.ply) placed over a hole")
    support: FloatProperty(name="Support", default=PatchSettings.default("support"), min=0.001, subtype="DISTANCE",
                           unit="LENGTH")


class ReliquaryMeshSettings(bpy.types.PropertyGroup):
    """Sampling + ball pivoting + holes for one component (settings.MeshSettings and HolesSettings)."""

    sampling: EnumProperty(items=SAMPLING_ITEMS, name="Sampling", default=M("sampling"))
    by: EnumProperty(items=BY_ITEMS, name="By", default=M("by"))
    size: FloatProperty(name="Size", default=M("size"), min=0.0, max=10.0, precision=4, subtype="DISTANCE",
                        unit="LENGTH", description=MeshSettings.doc("size"))
    count: IntProperty(name="Count", default=M("count"), min=100, description="Target point count")
    normals_k: IntProperty(name="Normals k", default=M("normals_k"), min=3, max=200,
                           description="Neighbours for the PCA normals")
    radii: StringProperty(name="Radii", default=format_radii(M("radii")),
                          description="Ball radii as multiples of the mean spacing r, comma separated")
    min_component: IntProperty(name="Min piece", default=M("min_component"), min=0,
                               description="Drop mesh pieces with fewer faces (0 keeps all)")
    smooth: BoolProperty(name="Smooth", default=M("smooth"),
                         description="Move the sampled points onto the scan's local surface before meshing "
                                     "(robust moving least squares: range noise goes, edges stay sharp)")
    smooth_radius: FloatProperty(name="Smooth radius", default=M("smooth_radius"), min=1e-4, max=10.0, precision=3,
                                 subtype="DISTANCE", unit="LENGTH",
                                 description="Only scan points this close shape the local surface; where fewer "
                                             "than 10 lie this close the point stays (sparse scans keep detail)")
    method: EnumProperty(items=(("auto", "Automatic", "Mesh both ways, keep the one that agrees better with "
                                                      "the component's scan points"),
                                ("ball_pivoting", "Ball pivoting", "Balls of the radii below roll over the points"),
                                ("poisson", "Screened Poisson", "A watertight surface (Kazhdan & Hoppe 2013)")),
                         name="Method", default=M("method"), description=MeshSettings.doc("method"))
    poisson_depth: IntProperty(name="Depth", default=M("poisson_depth"), min=0, max=11,
                               description=MeshSettings.doc("poisson_depth"))
    poisson_trim: FloatProperty(name="Trim", default=M("poisson_trim"), min=0.0, max=0.999,
                                description=MeshSettings.doc("poisson_trim"))
    poisson_support: FloatProperty(name="Support", default=M("poisson_support"), min=0.0, max=100.0,
                                   description=MeshSettings.doc("poisson_support"))
    close_max_edges: IntProperty(name="Close up to", default=H("close_max_edges"), min=0,
                                 description="Close holes with at most this many edges (0: do not close)")
    fills: CollectionProperty(type=ReliquaryFill)
    auto_fill: BoolProperty(name="Automatic plane fill", default=True,
                            description="With no fill listed: fill from the bounding box where the component is "
                                        "box-shaped and has large holes (settings: holes.fill 'auto')")
    patches: CollectionProperty(type=ReliquaryPatch)


class ReliquaryHole(bpy.types.PropertyGroup):
    name: StringProperty()
    loop: IntProperty(description="Index among the mesh's boundary loops (longest first)")
    edges: IntProperty()
    perimeter: FloatProperty(subtype="DISTANCE", unit="LENGTH")
    radius: FloatProperty(subtype="DISTANCE", unit="LENGTH")
    area: FloatProperty()
    planarity: FloatProperty()
    kind: StringProperty(description="small, planar, curved or outer")
    centroid: FloatVectorProperty(size=3, subtype="TRANSLATION")
    normal: FloatVectorProperty(size=3, subtype="DIRECTION")


class ReliquaryFinish(bpy.types.PropertyGroup):
    weld: FloatProperty(name="Weld", default=F("weld"), min=0.0, subtype="DISTANCE", unit="LENGTH",
                        description="Weld seam vertices closer than this (0: automatic from the edge lengths)")
    simplify_faces: IntProperty(name="Triangles", default=F("simplify_faces"), min=0,
                                description="Target triangle count of the web model (0: no decimation)")
    camera: BoolProperty(name="Walkthrough camera", default=F("camera"))
    web: BoolProperty(name="Walkthrough site", default=F("web"),
                      description="Headless runs of this project (reliquary reconstruct, scripts/reconstruct.py) "
                                  "also write the walkthrough site DIR/web/")
    texture: IntProperty(name="Texture", default=F("texture"), min=0, max=8192,
                         description="Side of the web model's baked colour texture in the walkthrough site, "
                                     "texels (0: vertex colours only)")
    truth: StringProperty(name="Truth", subtype="FILE_PATH",
                          description="A ground-truth mesh for the evaluator (simulations)")
    tau: FloatProperty(name="Tau", default=F("tau"), min=1e-4, subtype="DISTANCE", unit="LENGTH")
    seams: BoolProperty(name="Close seams and holes", default=SeamsSettings.default("enabled"),
                        description="Merge also bridges the seams between components and closes the model's "
                                    "remaining loops, except the project's openings and loops a station saw "
                                    "through; each closing is its own piece (seams.py)")
    seams_settings: StringProperty(options={"HIDDEN"}, description="The project's other seams settings (JSON), "
                                                                   "kept for Save Project")
    openings: StringProperty(options={"HIDDEN"}, description="The project's openings (JSON): loops the seams step "
                                                             "leaves open (a doorway)")
    glb_path: StringProperty(name="Web model", subtype="FILE_PATH", default="//model.glb")


def _redraw(self, context):
    for window in getattr(context.window_manager, "windows", ()):
        for area in window.screen.areas:
            if area.type == "VIEW_3D":
                area.tag_redraw()


class ReliquaryComponent(bpy.types.PropertyGroup):
    name: StringProperty(name="Name", default="component",
                         description="The component's name (its objects and cache files are named after it)")
    color: FloatVectorProperty(name="Colour", size=3, subtype="COLOR", min=0.0, max=1.0, default=(0.8, 0.5, 0.2),
                               update=_redraw, description="How the component is drawn after Segment")
    mesh: PointerProperty(type=ReliquaryMeshSettings)
    planes: CollectionProperty(type=ReliquaryComponentPlane)
    active_plane: IntProperty(default=0)
    manual: EnumProperty(items=MANUAL_ITEMS, name="Manual selection", default="none")
    points: IntProperty(name="Points", default=-1, description="Points in the last segmentation (-1: not run)")


class ReliquarySettings(bpy.types.PropertyGroup):
    components: CollectionProperty(type=ReliquaryComponent)
    active_component: IntProperty(default=0, update=lambda self, context: _component_clicked(self))
    landmark_group: StringProperty(name="Plane", default="plane-1",
                                   description="The landmark group (one per cutting plane) new landmarks go to")
    fit_method: EnumProperty(items=METHOD_ITEMS, name="Fit", default="orthogonal")
    offset_distance: FloatProperty(name="Distance", default=0.1, subtype="DISTANCE", unit="LENGTH",
                                   description="How far the parallel copy moves along the normal")
    landmark_warn_distance: FloatProperty(
        name="Warn beyond", default=LANDMARK_WARN, min=0.001, max=5.0, subtype="DISTANCE", unit="LENGTH",
        description="Warn when a click snaps this far from where the ray met the cloud, or lands this far "
                    "from the plane of the group's other landmarks")
    component_colors: BoolProperty(name="Component colours", default=True,
                                   description="Draw each component in its own colour (off: the scan's colours)")
    show_kept_side: BoolProperty(name="Tint kept side", default=True,
                                 description="Tint the scan points the active component's planes keep")
    pick_tolerance: FloatProperty(name="Pick tolerance", default=0.01, min=0.0005, max=0.2,
                                  subtype="ANGLE", description="Cone around the mouse ray that a point must be in")
    preview_points: IntProperty(name="Preview points", default=2_000_000, min=1000, max=50_000_000,
                                description="Total preview cap for segmentation results")
    remainder_name: StringProperty(name="Remainder", default="remainder",
                                   description="The points no component takes (meshed as one more part)")
    remainder_points: IntProperty(default=-1)
    pose: StringProperty(default="none", description="Last pose applied: none, pca or upright")
    pose_applied: StringProperty(default="", description="The pose really applied, with the tilt of the scan's "
                                                         "vertical it leaves (reliquary.pose.describe)")
    pack_caches: BoolProperty(name="Copy caches on Save As", default=False,
                              description="Give a Save As copy its own copies of the full-resolution caches "
                                          "(off: the copies share the files through hard links, no second copy on disk)")
    hide_scans_after_segment: BoolProperty(name="Hide scans after segmenting", default=True,
                                           description="After Segment, hide the scans, landmarks and cutting planes "
                                                       "so the components show (the outliner shows them again)")
    # Workflow II
    remainder_mesh: PointerProperty(type=ReliquaryMeshSettings)
    mesh_remainder: BoolProperty(name="Mesh the remainder", default=True,
                                 description="Reconstruct all also meshes the remainder (off: the points outside "
                                             "every component are left out of the model, and the run says how many)")
    edit_remainder: BoolProperty(name="Remainder", default=False,
                                 description="The mesh and holes panels work on the remainder, not the active component")
    holes: CollectionProperty(type=ReliquaryHole)
    active_hole: IntProperty(default=-1, update=lambda self, context: _frame_hole(self, context))
    holes_object: StringProperty(description="The mesh object the holes list belongs to")
    finish: PointerProperty(type=ReliquaryFinish)


def _component_clicked(settings):
    if settings.edit_remainder:  # choosing a component in the list leaves the remainder
        settings.edit_remainder = False


HOLE_PICKED = {}  # name -> callable(context), run when a hole is picked in the list (holes.py adds its framing)


def _frame_hole(settings, context):
    for callback in HOLE_PICKED.values():
        callback(context)


classes = (ReliquaryComponentPlane, ReliquaryFill, ReliquaryPatch, ReliquaryMeshSettings, ReliquaryHole,
           ReliquaryFinish, ReliquaryComponent, ReliquarySettings)


def register_extra():
    bpy.types.Scene.reliquary = PointerProperty(type=ReliquarySettings)


def unregister_extra():
    del bpy.types.Scene.reliquary
