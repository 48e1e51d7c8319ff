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

# Workflow I on the simulated chapel (or the small room when the chapel sample is absent)
project=assets/chapel/project.json
[ -f "$project" ] || project=assets/sample/room_project.json
blender -b --factory-startup -P scripts/reconstruct.py -- "$project" --out "$out/reconstruct"
/usr/bin/python3 - "$out/reconstruct/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
for s in r["steps"]:
    print("demo: %-8s %7.2f s  %10d -> %10d %s" % (s["step"], s["time_s"], s["points_in"], s["points_out"],
                                                 s.get("counts", "points")))
for name, n in r["components"].items():
    print("demo:   %-14s %10d" % (name, n))
print("demo: wrote %s" % r["blend"])
PY

# The surface steps on the chapel sample, from the command line: normals oriented to the stations,
# Poisson-disk sampling, ball pivoting, and the mesh scored against the simulator's ground truth.
if [ -f assets/chapel/scan.ply ]; then
  /usr/bin/python3 -m reliquary normals assets/chapel/scan.ply "$out/chapel_normals.ply"
  /usr/bin/python3 -m reliquary sample "$out/chapel_normals.ply" "$out/chapel_sampled.ply" --poisson-radius 0.01 --seed 1
  /usr/bin/python3 -m reliquary mesh "$out/chapel_sampled.ply" "$out/chapel_mesh.ply" --radii 2,4
  /usr/bin/python3 -m reliquary evaluate "$out/chapel_mesh.ply" --reference assets/chapel/truth.ply \
    --tau 0.01 --visible assets/chapel/scan.ply
fi
