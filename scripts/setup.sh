#!/usr/bin/env bash
# Installs the Debian packages Reliquary needs (when missing), then configures and builds.
# Idempotent: a second run only rebuilds what changed.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config clang libclang-rt-dev git
          libeigen3-dev libembree-dev libtbb-dev pybind11-dev libfast-float-dev libnanoflann-dev libmeshoptimizer-dev libpugixml-dev
          libgtest-dev python3-dev python3-numpy python3-pytest python3-distributed
          blender xvfb xauth
          nodejs chromium)  # the web walkthrough: npm packages bundled below, tested in headless chromium
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
if ! command -v npm > /dev/null; then  # Debian's nodejs comes without npm (NodeSource's includes it)
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends npm
fi

# The walkthrough viewer (addon/reliquary/web): the locked npm packages, then the esbuild bundle
# dist/viewer.js that every written site copies. Nothing is fetched when a site is written or shown.
web_dir=addon/reliquary/web
if [ ! -f "$web_dir/node_modules/.package-lock.json" ] || [ "$web_dir/package-lock.json" -nt "$web_dir/node_modules/.package-lock.json" ]; then
  (cd "$web_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
(cd "$web_dir" && npm run --silent build)

build_dir=${RELIQUARY_BUILD_DIR:-build}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)  # faster rebuilds where present
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 "${launcher[@]}" > "$build_dir.cmake.log" 2>&1 \
  || { cat "$build_dir.cmake.log"; exit 1; }
cmake --build "$build_dir" -j"$(nproc)"
# Byte-compile the add-on as Debian does for installed packages: each CLI process then starts
# without compiling its modules (and PYTHONDONTWRITEBYTECODE environments never cache them).
/usr/bin/python3 -m compileall -q -j0 addon/reliquary > /dev/null
echo "setup: built $build_dir; the Python module is in addon/reliquary/"
