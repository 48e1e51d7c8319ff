#!/usr/bin/env bash
# Runs the Workflow II UI test in a real Blender window under Xvfb and keeps its screenshots.
#   scripts/ui_screenshots2.sh [PROJECT.json] [OUT_DIR]   (default: the chapel sample, out/ui2)
# Needs xvfb-run (Debian's xvfb). Exit code 0 when every UI step worked.
set -euo pipefail
cd "$(dirname "$0")/.."
project=${1:-assets/chapel/project.json}
out=${2:-out/ui2}
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1600x1000x24" \
  blender --factory-startup --enable-event-simulate -P tests/ui/ui_workflow2.py -- "$project" --out "$out"
echo "ui_screenshots2: screenshots in $out"
