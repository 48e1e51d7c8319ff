"""Background test: File > Import > Laser scan reads an .e57 (two posed scans written by our
writer from the sample room): one preview object, scans kept apart by the "station" attribute,
their names kept on the object, the scene offset from the survey coordinates."""
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402
import numpy as np  # noqa: E402

_setup.register()
from reliquary import cloud as cloud_io  # noqa: E402

# The menu entry and the file filter say .e57.
from reliquary.blender import import_scan  # noqa: E402
assert "*.e57" in import_scan.RELIQUARY_OT_import_scan.__annotations__["filter_glob"].keywords["default"]

room = cloud_io.read(_setup.SAMPLE)  # 35 600 points, 2 scans, survey coordinates
room.stations = [dict(s, name=n) for s, n in zip(room.stations, ("nave", "chancel"))]
tmp = tempfile.mkdtemp(prefix="reliquary_e57_")
path = os.path.join(tmp, "room.e57")
cloud_io.write(path, room)

result = bpy.ops.reliquary.import_scan(filepath=path, preview_points=10000)
assert result == {"FINISHED"}, result
obj = bpy.context.view_layer.objects.active
assert obj is not None and obj.name == "room", obj
assert obj["reliquary_points"] == 35600, obj["reliquary_points"]
assert list(obj["reliquary_scan_names"]) == ["nave", "chancel"], list(obj["reliquary_scan_names"])
offset = list(obj["reliquary_offset"])
assert offset == [512300.0, 5401200.0, 100.0], offset
stations = np.empty(len(obj.data.vertices), dtype=np.int32)
obj.data.attributes["station"].data.foreach_get("value", stations)
assert set(np.unique(stations)) == {0, 1}, np.unique(stations)
col = obj.data.color_attributes["Col"]
rgba = np.empty(len(obj.data.vertices) * 4, dtype=np.float32)
col.data.foreach_get("color", rgba)
assert rgba.reshape(-1, 4)[:, :3].max() > 0.3, "scan colours missing"

# A damaged file: a clear error, no new object.
before = len(bpy.data.objects)
data = bytearray(open(path, "rb").read())
data[1024 + 10] ^= 0xFF
bad = os.path.join(tmp, "bad.e57")
open(bad, "wb").write(bytes(data))
try:
    bpy.ops.reliquary.import_scan(filepath=bad)
    raise AssertionError("a damaged page must fail")
except RuntimeError as exc:
    assert "page 1 " in str(exc) and "CRC-32C" in str(exc), exc
assert len(bpy.data.objects) == before
print("test_import_e57: OK")
