#!/usr/bin/env bash
# The main job on the bundled sample: set up, import the sample scan, summarise it, write a PLY.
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
