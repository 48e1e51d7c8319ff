#!/usr/bin/env bash
# Runs the by-hand UI pass (issue 18) in a real Blender window under Xvfb and keeps its screenshots.
#   scripts/ui_byhand.sh [PROJECT.json] [OUT_DIR]   (default: the chapel sample, out/ui_byhand)
# Needs xvfb-run (Debian's xvfb). Exit code 0 when every UI step worked; OUT_DIR/byhand.json has
# the figures (landmark clicks flagged, remainder meshed, F-score against the ground truth).
set -euo pipefail
cd "$(dirname "$0")/.."
project=${1:-assets/chapel/project.json}
out=${2:-out/ui_byhand}
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1600x1000x24" \
  blender --factory-startup --enable-event-simulate -P tests/ui/ui_byhand.py -- "$project" --out "$out"
echo "ui_byhand: screenshots in $out"
