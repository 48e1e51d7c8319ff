"""Reliquary: terrestrial laser scans of heritage interiors to clean, coloured meshes.

This file only holds bl_info and register()/unregister(); bpy is imported lazily so the package
works from plain python3 (`python3 -m reliquary`, `import reliquary.cloud`).
"""

bl_info = {
    "name": "Reliquary",
    "author": "Reliquary developers",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "File > Import > Laser scan; View3D > Sidebar > Reliquary",
    "description": "Laser scans of heritage interiors to clean, coloured meshes",
    "category": "Import-Export",
}


def register():
    from . import blender

    blender.register()


def unregister():
    from . import blender

    blender.unregister()
