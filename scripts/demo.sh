#!/usr/bin/env bash
# The main job on the bundled sample: set up, import the sample scan, summarise it, write a PLY,
# then run Workflow I headless on the sample project (scans -> pose -> planes -> components).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out=${1:-out/demo}
mkdir -p "$out"
sample=assets/sample/room.pts
export PYTHONPATH="$PWD/addon${PYTHONPATH:+:$PYTHONPATH}"
/usr/bin/python3 -m reliquary info "$sample"
/usr/bin/python3 -m reliquary convert "$sample" "$out/room.ply"
/usr/bin/python3 -m reliquary info "$out/room.ply"
echo "demo: wrote $out/room.ply"

# Workflows I and II on the simulated chapel (or the small room when the chapel sample is absent):
# scans -> pose -> planes -> components -> meshes -> holes -> merge -> simplify -> camera -> .glb
project=assets/chapel/project.json
[ -f "$project" ] || project=assets/sample/room_project.json
blender -b --factory-startup -P scripts/reconstruct.py -- "$project" --out "$out/reconstruct"
/usr/bin/python3 - "$out/reconstruct/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for s in r["steps"]:
    extra = ""
    if "triangles" in s:
        extra += "  %9d tri" % s["triangles"]
    if "holes_found" in s:
        extra += "  holes %d found, %d filled" % (s["holes_found"], s["holes_filled"])
    mem = "%6.0f MB" % s["peak_mb"] if s.get("peak_mb") is not None else ""
    print("demo: %-20s %7.2f s %s %10d -> %10d %-10s%s" % (s["step"], s["time_s"], mem, s["points_in"],
                                                         s["points_out"], s.get("counts", "points"), extra))
for name, n in r["components"].items():
    print("demo:   %-14s %10d points" % (name, n))
if "model" in r:
    m = r["model"]
    print("demo: model %d triangles from %d pieces, %d non-manifold edges, %d holes left" % (
        m["triangles"], m["pieces"], m["nonmanifold_edges"], m["holes_left"]))
for name, e in r.get("evaluation", {}).get("figures", {}).items():
    print("demo:   %-14s precision %.3f recall %.3f F %.3f chamfer %.1f mm" % (
        name, e["precision"], e["recall"], e["fscore"], 1000 * e["chamfer"]))
print("demo: wrote %s%s" % (r["blend"], " and " + r["glb"] if "glb" in r else ""))
PY

# The surface steps on the chapel sample, from the command line: normals oriented to the stations,
# Poisson-disk sampling, robust MLS smoothing, ball pivoting, and the mesh scored against the simulator's ground truth.
if [ -f assets/chapel/scan.ply ]; then
  /usr/bin/python3 -m reliquary normals assets/chapel/scan.ply "$out/chapel_normals.ply"
  /usr/bin/python3 -m reliquary sample "$out/chapel_normals.ply" "$out/chapel_sampled.ply" --poisson-radius 0.01 --seed 1
  /usr/bin/python3 -m reliquary smooth "$out/chapel_sampled.ply" "$out/chapel_smoothed.ply" \
    --reference assets/chapel/scan.ply --radius 0.04
  /usr/bin/python3 -m reliquary mesh "$out/chapel_smoothed.ply" "$out/chapel_mesh.ply" --radii 2,4
  /usr/bin/python3 -m reliquary evaluate "$out/chapel_mesh.ply" --reference assets/chapel/truth.ply \
    --tau 0.01 --visible assets/chapel/scan.ply
fi
