"""Background test: without the native module register() works, panels say why, operators report
an error instead of raising into Blender."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

sys.modules["reliquary._native"] = None  # any import of it now fails, as for a missing build

import bpy  # noqa: E402

_setup.register()
from reliquary import native  # noqa: E402

assert not native.available() and "scripts/setup.sh" in native.missing_reason()
assert hasattr(bpy.types.Scene, "reliquary")
for op, kwargs in [(bpy.ops.reliquary.import_scan, dict(filepath=_setup.SAMPLE)),
                   (bpy.ops.reliquary.align, {}), (bpy.ops.reliquary.segment, {}),
                   (bpy.ops.reliquary.plane_from_landmarks, dict(group="floor")),
                   (bpy.ops.reliquary.add_landmark, dict(origin=(0, 0, 0), direction=(0, 0, -1)))]:
    try:
        op(**kwargs)
        raise AssertionError("must report an error")
    except RuntimeError as exc:
        assert "native module" in str(exc), exc
print("test_no_native: OK")
