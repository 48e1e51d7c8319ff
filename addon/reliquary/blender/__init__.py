"""Everything that imports bpy: operators, panels, properties, scene <-> numpy."""
import bpy

from . import import_scan, panels, point_draw

_modules = (import_scan, panels, point_draw)


def register():
    for m in _modules:
        for cls in m.classes:
            bpy.utils.register_class(cls)
        if hasattr(m, "register_extra"):
            m.register_extra()


def unregister():
    for m in reversed(_modules):
        if hasattr(m, "unregister_extra"):
            m.unregister_extra()
        for cls in reversed(m.classes):
            bpy.utils.unregister_class(cls)
