"""Components (paper section 3.2): half-spaces of cutting planes + manual selection -> clouds.

"Segment" reads every scan's full-resolution cache, labels the points natively on a worker
thread (first matching component wins, the rest is the remainder), writes one cache per
component and creates its preview object in the "Components" collection.
"""
import bpy
import numpy as np
from bpy.props import EnumProperty, FloatProperty, IntProperty, StringProperty

from .jobs import JobOperator, Operator
from .objects import first_free_name

COMPONENTS = "Components"


def components_collection(context):
    from .scene_cloud import scene_collection

    return scene_collection(context, COMPONENTS)


def component_specs(scene):
    """The scene's components as bpy-free dicts, and plane name -> world matrix."""
    from .scene_cloud import object_matrix

    specs, planes = [], {}
    for comp in scene.reliquary.components:
        uses = []
        for use in comp.planes:
            if use.plane is None:
                raise ValueError("component %r has an empty plane slot" % comp.name)
            planes[use.plane.name] = object_matrix(use.plane)
            uses.append({"plane": use.plane.name, "keep": use.keep, "offset": float(use.offset)})
        spec = {"name": comp.name, "planes": uses}
        if comp.manual != "none":
            spec["manual"] = {"mode": comp.manual}
        specs.append(spec)
    return specs, planes


def segment_work(scans, specs, planes, offset, directory, caps_total, remainder_name):
    """Worker (no bpy): scans = list of dict(name, cache, matrix, manual={comp: (preview, sel)})."""
    def work(progress):
        from ..pipeline import check_progress, component_clouds, segment_cloud, sub_progress
        from .cache import read_full

        n = len(scans)
        loaded, labels = [], []
        for i, s in enumerate(scans):
            lo = 0.7 * i / n
            c = read_full(s["cache"], offset)
            check_progress(progress, lo + 0.2 / n)
            labels.append(segment_cloud(c, s["matrix"], specs, planes, manual=s["manual"],
                                        progress=sub_progress(progress, lo + 0.2 / n, 0.7 * (i + 1) / n)))
            loaded.append((c, s["matrix"]))
        clouds = component_clouds(loaded, labels, len(specs), consume=True)  # the scans are ours: no 2nd copy
        names = [remainder_name] + [s["name"] for s in specs]
        results = write_component_caches(dict(zip(names, clouds)), directory, caps_total,
                                         sub_progress(progress, 0.7, 1.0))
        return dict(results=results, points_in=sum(len(c) for c, _ in loaded))
    return work


def write_component_caches(parts, directory, caps_total, progress=None):
    """Worker: a cache file and a preview subsample for each non-empty component cloud.

    parts: {name: PointCloud}. Returns [dict(name, cloud, cache, index)] (cache None when empty);
    on failure or cancel the caches written so far are removed."""
    from .. import cloud as cloud_io
    from ..pipeline import check_progress
    from ..preview import preview_indices
    from .cache import new_cache_files, unique_path

    total = max(1, sum(len(c) for c in parts.values()))
    out = []
    with new_cache_files() as written:
        for k, (name, c) in enumerate(parts.items()):
            check_progress(progress, k / len(parts))
            if len(c) == 0:
                out.append(dict(name=name, cloud=c, cache=None, index=None))
                continue
            path = unique_path(directory, name, taken=written)
            written.append(path)
            cloud_io.write(path, c)
            cap = max(1000, int(round(caps_total * len(c) / total)))
            out.append(dict(name=name, cloud=c, cache=path, index=preview_indices(len(c), cap)))
        check_progress(progress, 1.0)
    return out


def remove_component_objects(context):
    for obj in [o for o in context.scene.objects if o.get("reliquary_kind") == "component"]:
        mesh = obj.data
        bpy.data.objects.remove(obj, do_unlink=True)
        if mesh is not None and mesh.users == 0:
            bpy.data.meshes.remove(mesh)


def apply_segmentation(context, result):
    """Main thread: replaces previous component objects with the new ones; returns the objects."""
    from .scene_cloud import create_preview_object, scan_objects

    from .overlay import assign_component_colors

    settings = context.scene.reliquary
    assign_component_colors(settings)  # each component drawn in its own colour
    remove_component_objects(context)
    coll = components_collection(context)
    objs = {}
    for r in result["results"]:
        if r["cache"] is None:
            continue
        obj = create_preview_object(context, r["name"], r["cloud"], r["cache"], r["index"],
                                    collection=coll, cache=r["cache"], kind="component")
        obj["reliquary_component"] = r["name"]
        objs[r["name"]] = obj
    counts = {r["name"]: len(r["cloud"]) for r in result["results"]}
    for comp in settings.components:
        comp.points = counts.get(comp.name, 0)
    settings.remainder_points = counts.get(settings.remainder_name, 0)
    if settings.hide_scans_after_segment:
        for o in scan_objects(context.scene):
            o.hide_set(True)
        for o in context.scene.objects:  # landmarks and plane outlines did their work: the components show
            if o.get("reliquary_landmark_group") or o.get("reliquary_plane") or o.get("reliquary_plane_arrow"):
                o.hide_set(True)
    return objs, counts


def gather_segmentation(context):
    """Main thread: everything the worker needs, as plain data (raises ValueError)."""
    from ..pipeline import validate_components
    from .cache import cache_path, scene_offset
    from .scene_cloud import object_matrix, preview_positions, read_selection, scan_objects

    scene = context.scene
    settings = scene.reliquary
    if context.mode == "EDIT_MESH":  # sync edit-mode data before reading selections
        bpy.ops.object.mode_set(mode="OBJECT")
    specs, planes = component_specs(scene)
    if not specs:
        raise ValueError("segment: define at least one component")
    validate_components(specs, planes)
    if settings.remainder_name in {s["name"] for s in specs}:
        raise ValueError("segment: %r is both a component and the remainder" % settings.remainder_name)
    scans = []
    for obj in scan_objects(scene):
        manual = {}
        for s in specs:
            if "manual" in s:
                sel = read_selection(obj, s["name"])
                if sel is not None:
                    manual[s["name"]] = (preview_positions(obj), sel)
        scans.append(dict(name=obj.name, cache=cache_path(obj), matrix=object_matrix(obj), manual=manual))
    if not scans:
        raise ValueError("segment: import a scan first")
    return scans, specs, planes, scene_offset(scene)


class RELIQUARY_OT_segment(JobOperator, bpy.types.Operator):
    """Split the full-resolution scans into the components (native, on a worker thread)"""

    bl_idname = "reliquary.segment"
    bl_label = "Segment"

    def prepare(self, context):
        from .cache import cache_dir

        settings = context.scene.reliquary
        scans, specs, planes, offset = gather_segmentation(context)
        work = segment_work(scans, specs, planes, offset, cache_dir(), settings.preview_points,
                            settings.remainder_name)
        return work, "Segmenting into %d components" % len(specs)

    def finish_job(self, context, result):
        objs, counts = apply_segmentation(context, result)
        self.report({"INFO"}, "Segmented %d points: %s" % (
            result["points_in"], ", ".join("%s %d" % kv for kv in counts.items())))
        return {"FINISHED"}


class RELIQUARY_OT_add_component(Operator, bpy.types.Operator):
    """Add a component (choose its planes and sides below)"""

    bl_idname = "reliquary.add_component"
    bl_label = "Add Component"

    name: StringProperty(name="Name", default="")

    def run(self, context):
        settings = context.scene.reliquary
        names = {c.name for c in settings.components}
        name = self.name or first_free_name("component", names)
        if name in names:
            raise ValueError("a component named %r exists" % name)
        from .overlay import palette_color

        comp = settings.components.add()
        comp.name = name
        comp.color = palette_color(len(settings.components) - 1)
        settings.active_component = len(settings.components) - 1


class RELIQUARY_OT_remove_component(Operator, bpy.types.Operator):
    """Remove the active component"""

    bl_idname = "reliquary.remove_component"
    bl_label = "Remove Component"

    def run(self, context):
        settings = context.scene.reliquary
        if not 0 <= settings.active_component < len(settings.components):
            return {"CANCELLED"}
        settings.components.remove(settings.active_component)
        settings.active_component = max(0, settings.active_component - 1)


class RELIQUARY_OT_component_add_plane(Operator, bpy.types.Operator):
    """Add a cutting plane and a side to the active component (default: the active plane object)"""

    bl_idname = "reliquary.component_add_plane"
    bl_label = "Add Plane"

    plane: StringProperty(name="Plane")
    keep: EnumProperty(items=(("positive", "Positive", ""), ("negative", "Negative", "")), default="positive")
    offset: FloatProperty(name="Offset", default=0.0, subtype="DISTANCE", unit="LENGTH")
    component: IntProperty(default=-1, options={"SKIP_SAVE"})

    def run(self, context):
        settings = context.scene.reliquary
        k = self.component if self.component >= 0 else settings.active_component
        if not 0 <= k < len(settings.components):
            raise ValueError("add a component first")
        obj = bpy.data.objects.get(self.plane) if self.plane else context.active_object
        if self.plane and obj is None:
            raise ValueError("no plane object named %r" % self.plane)
        if obj is not None and not obj.get("reliquary_plane"):
            obj = None
        comp = settings.components[k]
        use = comp.planes.add()
        use.plane, use.keep, use.offset = obj, self.keep, self.offset
        comp.active_plane = len(comp.planes) - 1


class RELIQUARY_OT_component_remove_plane(Operator, bpy.types.Operator):
    """Remove a plane from the active component"""

    bl_idname = "reliquary.component_remove_plane"
    bl_label = "Remove Plane"

    index: IntProperty(default=-1)

    def run(self, context):
        settings = context.scene.reliquary
        if not 0 <= settings.active_component < len(settings.components):
            return {"CANCELLED"}
        comp = settings.components[settings.active_component]
        i = self.index if self.index >= 0 else comp.active_plane
        if not 0 <= i < len(comp.planes):
            return {"CANCELLED"}
        comp.planes.remove(i)
        comp.active_plane = max(0, min(comp.active_plane, len(comp.planes) - 1))


class RELIQUARY_OT_component_store_selection(Operator, bpy.types.Operator):
    """Store the vertices selected in edit mode on the scan previews as the active component's manual selection"""

    bl_idname = "reliquary.component_store_selection"
    bl_label = "Store Selection"

    mode: EnumProperty(items=(("add", "Add", ""), ("subtract", "Subtract", "")), default="add")
    clear: bpy.props.BoolProperty(default=False, description="Forget the stored selection")

    def run(self, context):
        from .scene_cloud import scan_objects, write_selection

        settings = context.scene.reliquary
        if not 0 <= settings.active_component < len(settings.components):
            raise ValueError("add a component first")
        comp = settings.components[settings.active_component]
        was_edit = context.mode == "EDIT_MESH"
        if was_edit:
            bpy.ops.object.mode_set(mode="OBJECT")
        total = 0
        for obj in scan_objects(context.scene):
            sel = np.zeros(len(obj.data.vertices), dtype=bool)
            if not self.clear:
                obj.data.vertices.foreach_get("select", sel)
            write_selection(obj, comp.name, sel)
            total += int(sel.sum())
        comp.manual = "none" if self.clear or total == 0 else self.mode
        if was_edit:
            bpy.ops.object.mode_set(mode="EDIT")
        self.report({"INFO"}, "%s: %d preview points stored (%s)" % (comp.name, total, comp.manual))


class RELIQUARY_UL_components(bpy.types.UIList):
    """Components: colour swatch, name (full width; rename below the list), points after Segment"""

    def draw_item(self, context, layout, data, item, icon, active_data, active_propname, index=0):
        from .panels import short_count

        row = layout.row(align=True)
        sw = row.row(align=True)
        sw.ui_units_x = 1.0
        sw.prop(item, "color", text="")
        row.label(text=item.name)  # a label: the name is not squeezed beside an edit field
        extra = ("" if item.points < 0 else short_count(item.points)) + (
            " +sel" if item.manual == "add" else " -sel" if item.manual == "subtract" else "")
        if extra:
            sub = row.row(align=True)
            sub.alignment = "RIGHT"
            sub.label(text=extra)


classes = (RELIQUARY_OT_segment, RELIQUARY_OT_add_component, RELIQUARY_OT_remove_component,
           RELIQUARY_OT_component_add_plane, RELIQUARY_OT_component_remove_plane,
           RELIQUARY_OT_component_store_selection, RELIQUARY_UL_components)
