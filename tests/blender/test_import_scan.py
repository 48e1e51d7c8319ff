"""Background test: File > Import > Laser scan creates a preview object with scan attributes."""
import os
import sys

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
sample = os.path.join(_setup.SOURCE_DIR, "assets", "sample", "room.pts")

result = bpy.ops.reliquary.import_scan(filepath=sample, preview_points=10000)
assert result == {"FINISHED"}, result
obj = bpy.context.view_layer.objects.active
assert obj is not None and obj.name == "room", obj
assert obj["reliquary_points"] == 35600, obj["reliquary_points"]
assert len(obj.data.vertices) == 10000, len(obj.data.vertices)
assert obj["reliquary_source"] == os.path.abspath(sample)
offset = list(obj["reliquary_offset"])
assert offset == [512300.0, 5401200.0, 100.0], offset
col = obj.data.color_attributes["Col"]
rgba = np.empty(len(obj.data.vertices) * 4, dtype=np.float32)
col.data.foreach_get("color", rgba)
assert rgba.reshape(-1, 4)[:, :3].max() > 0.3, "scan colours missing"
stations = np.empty(len(obj.data.vertices), dtype=np.int32)
obj.data.attributes["station"].data.foreach_get("value", stations)
assert set(np.unique(stations)) == {0, 1}, np.unique(stations)
co = np.empty(len(obj.data.vertices) * 3, dtype=np.float32)
obj.data.vertices.foreach_get("co", co)
assert np.all(co.reshape(-1, 3).max(axis=0) < 10), "positions must be local to the offset"
assert obj.modifiers[0].type == "NODES", "points must be drawn in object mode"

# Bad input: a clear error, no new object, no crash.
before = len(bpy.data.objects)
bad = os.path.join(bpy.app.tempdir or "/tmp", "bad.pts")
with open(bad, "w") as f:
    f.write("1 2 3\n4 5 oops\n")
try:
    bpy.ops.reliquary.import_scan(filepath=bad)
    raise AssertionError("bad input must fail")
except RuntimeError as exc:
    assert "line 2: column 3: 'oops' is not a number" in str(exc), exc
assert len(bpy.data.objects) == before
print("test_import_scan: OK")

# renders: geometry nodes make points (the viewport draws them itself, point_draw.py)
obj = bpy.data.objects["room"]
mod = obj.modifiers["Reliquary points"]
assert not mod.show_viewport and mod.show_render
assert any(n.bl_idname == "GeometryNodeMeshToPoints" for n in mod.node_group.nodes)
print("test_import_scan: preview geometry OK")
