#!/usr/bin/env bash
# Sets up (packages + build), then runs all three test tiers through ctest:
# native GoogleTest, pytest on the module and CLI, and Blender background tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build_dir=${RELIQUARY_BUILD_DIR:-build}
ctest --test-dir "$build_dir" --output-on-failure -j"$(nproc)" "$@"
