#!/usr/bin/env bash
# Runs the Workflow I UI test in a real Blender window under Xvfb and keeps its screenshots.
#   scripts/ui_screenshots.sh [PROJECT.json] [OUT_DIR]   (default: the chapel sample, out/ui)
# Needs a display server: xvfb-run (Debian's xvfb). Exit code 0 when every UI step worked.
set -euo pipefail
cd "$(dirname "$0")/.."
project=${1:-assets/chapel/project.json}
[ -f "$project" ] || project=assets/sample/room_project.json
out=${2:-out/ui}
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1600x1000x24" \
  blender --factory-startup --enable-event-simulate -P tests/ui/ui_workflow.py -- "$project" --out "$out"
echo "ui_screenshots: screenshots in $out"
