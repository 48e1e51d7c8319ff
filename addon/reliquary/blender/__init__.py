"""Everything that imports bpy: operators, panels, properties, scene <-> numpy."""
import bpy

from . import (cache, components, finish, holes, import_scan, landmarks, meshes, panels, planes, point_draw, pose,
               props, registration, scene_project, walk, web)

_modules = (props, cache, import_scan, pose, registration, landmarks, planes, components, meshes, holes, finish,
            scene_project, web, walk, panels, point_draw)


def _gltf_numpy_compat():
    """Blender 3.4's bundled glTF importer still uses np.bool, which Debian 12's numpy 1.24
    removed (it was an alias of bool): without it, importing our .glb back fails."""
    import numpy as np

    if "bool" not in np.__dict__:
        np.bool = bool


def register():
    _gltf_numpy_compat()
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
