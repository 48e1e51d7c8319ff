"""Background test (issue 18, done when): the committed chapel project with EVERY per-component mesh
and hole setting removed (and no remainder_mesh / remainder_holes) gives, headless, a model with the
remainder meshed and F >= 0.95 at 1 cm -- through scripts/reconstruct.py (Blender) and through
`reliquary reconstruct` (no Blender), which must agree. The sizes come from each component's
measured spacing (report "derived"), the plane fills from defaults.auto_fill (report "auto_fill").
Two whole runs on 300 k points: 5.3 min measured at load 19 on 2 cores (about 1.5 min idle).
"""
import json
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(__file__))
import _setup  # noqa: E402

import bpy  # noqa: E402

_setup.register()
from reliquary import cloud as cloud_io  # noqa: E402

CHAPEL = os.path.join(_setup.SOURCE_DIR, "assets", "chapel")
tmp = tempfile.mkdtemp(prefix="reliquary-defaults-")

project = json.load(open(os.path.join(CHAPEL, "project.json")))
for s in project["scans"]:
    s["path"] = os.path.join(CHAPEL, s["path"])
for c in project["components"]:
    c.pop("mesh", None)
    c.pop("holes", None)
project.pop("remainder_mesh", None)
project.pop("remainder_holes", None)
project["finish"]["truth"] = os.path.join(CHAPEL, project["finish"]["truth"])
project["finish"]["web"] = False  # the site is tested elsewhere; keep this run short
path = os.path.join(tmp, "stripped.json")
json.dump(project, open(path, "w"), indent=1)
names = [c["name"] for c in project["components"]] + [project["remainder"]]

out = os.path.join(tmp, "blender")
report = _setup.reconstruct(path, out)
figures = report["evaluation"]["figures"]
for n in names + ["model"]:
    print("test_default_settings_chapel: %-13s F %.3f" % (n, figures[n]["fscore"]))
assert figures["model"]["fscore"] >= 0.95, figures["model"]
# the remainder (the vault and the end walls, about half the scan) is meshed, and well
assert project["remainder"] == "roof" and report["components"]["roof"] > 100000, report["components"]
assert "mesh roof" in [s["step"] for s in report["steps"]] and figures["roof"]["fscore"] > 0.95, figures["roof"]
# every size was derived from the component's own spacing (0.5 x), none was a fixed default
for n in names:
    d = report["meshes"][n]["derived"]
    assert 0.005 < d["size"] < 0.02 and abs(d["size"] - 0.5 * d["spacing"]) < 1e-4, (n, d)
assert report["meshes"]["roof"]["derived"]["spacing"] < report["meshes"]["ground"]["derived"]["spacing"]
# plane fills chosen automatically: the five shelf runs (box-shaped, large holes) get one, the vault never
auto = {n: report["holes"][n]["auto_fill"] for n in names}
filled = sorted(n for n in names if "%s-fill-auto" % n in report["holes"][n]["inserts"])
assert {"wall-shelf-1", "wall-shelf-2", "wall-shelf-3", "wall-shelf-4", "wall-shelf-5"} <= set(filled), auto
assert "roof" not in filled and auto["roof"]["fill"].startswith("no: the remainder"), auto["roof"]
assert "box-1" not in filled and "box-2" not in filled, (auto["box-1"], auto["box-2"])
assert report["model"]["nonmanifold_edges"] == 0, report["model"]
# no zero-area triangle in the model (the seams step's closings of collinear rims left 656 on the
# committed project before drop_degenerate collapsed them)
assert report["model"]["zero_area_faces"] == 0, report["model"]

# `reliquary reconstruct` on the same project gives the same model, so the same F (not evaluated
# twice: without finish.truth the run skips the evaluator, about 10 s)
del project["finish"]["truth"]
json.dump(project, open(path, "w"), indent=1)
cli_report = _setup.reconstruct(path, os.path.join(tmp, "cli"), blender=False)
assert "evaluation" not in cli_report
assert cli_report["meshes"] == report["meshes"] and cli_report["holes"] == report["holes"]
a, b = cloud_io.read(report["model_ply"]), cloud_io.read(cli_report["model_ply"])
assert len(a.faces) == len(b.faces) and (a.faces == b.faces).all()
assert (a.world_positions() == b.world_positions()).all() and (a.colors == b.colors).all()

# the .blend holds the remainder's mesh object
bpy.ops.wm.open_mainfile(filepath=os.path.join(out, project["name"] + ".blend"))
meshes = sorted(o.get("reliquary_component") for o in bpy.context.scene.objects if o.get("reliquary_kind") == "mesh")
assert meshes == sorted(names), meshes
assert bpy.context.scene.reliquary.mesh_remainder
print("test_default_settings_chapel: OK")
