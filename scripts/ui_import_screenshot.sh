#!/usr/bin/env bash
# Takes a screenshot of Blender (under Xvfb) after importing the sample scan: docs/img/import-sample.png
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/img/import-sample.png}
xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup -P tests/ui/screenshot_import.py -- "$out"
