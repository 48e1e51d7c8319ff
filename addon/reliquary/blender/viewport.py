"""Viewport set-up for the results: mesh colours in Solid shading, and Blender's walk navigation
with gravity at eye height for the walkthrough (collision with walls: walk.py)."""
import bpy


class View3DTool:
    """Mixin of the modal tools that work in a 3D view (Place Landmarks, Walk): one undo step."""

    bl_options = {"REGISTER", "UNDO"}

    @classmethod
    def poll(cls, context):
        return context.area is not None and context.area.type == "VIEW_3D"


def view3d_spaces():
    """Every 3D view space of every screen (saved with the .blend, so a headless run sets them too)."""
    for screen in bpy.data.screens:
        for area in screen.areas:
            for space in area.spaces:
                if space.type == "VIEW_3D":
                    yield area, space


def show_attribute_colors(scene=None):
    """Solid shading shows the meshes' colour attribute ("Attribute"; 'VERTEX' in the API) instead of
    the grey material colour; a view set to another colour type by the user is left alone.
    Returns the number of views changed."""
    changed = 0
    for area, space in view3d_spaces():
        if space.shading.color_type == "MATERIAL":
            space.shading.color_type = "VERTEX"
            area.tag_redraw()
            changed += 1
    scene = scene or bpy.context.scene
    if scene is not None and scene.display.shading.color_type == "MATERIAL":
        scene.display.shading.color_type = "VERTEX"  # Workbench renders and new views
    return changed


def set_walk_navigation(eye_height, speed=1.4):
    """Blender's walk navigation (Shift+`) for a walkthrough: gravity on, eye height above the floor,
    walking pace in m/s. These are user preferences; they are saved only if the user saves them."""
    prefs = bpy.context.preferences.inputs.walk_navigation
    prefs.use_gravity = True
    prefs.view_height = float(eye_height)
    prefs.jump_height = 0.4
    prefs.walk_speed = float(speed)
    prefs.walk_speed_factor = 3.0
    prefs.teleport_time = 0.2
    return prefs
