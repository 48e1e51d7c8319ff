#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) and runs each reader's fuzzer for a bounded
# time on a copy of the seed corpus in tests/fuzz/corpus. Fails when a fuzzer finds a crash.
#   scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 20)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-20}
build_dir=$(realpath -m "${RELIQUARY_FUZZ_BUILD_DIR:-build-fuzz}")
mkdir -p "$build_dir"
if ! command -v clang++ >/dev/null; then echo "fuzz: clang++ missing (scripts/setup.sh installs clang)"; exit 1; fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRELIQUARY_FUZZ=ON -DRELIQUARY_TESTS=OFF -DPython3_EXECUTABLE=/usr/bin/python3 > "$build_dir.cmake.log" 2>&1 \
  || { cat "$build_dir.cmake.log"; exit 1; }
cmake --build "$build_dir" -j"$(nproc)" --target fuzz_pts fuzz_ptx fuzz_xyz fuzz_ply fuzz_e57
for format in pts ptx xyz ply e57; do
  work=$(mktemp -d)
  cp tests/fuzz/corpus/$format/* "$work/"
  echo "fuzz: $format for ${seconds}s"
  (cd "$work" && "$build_dir/fuzz_$format" -max_total_time="$seconds" -max_len=4096 \
     -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$work" 2>"$work/log") \
    || { tail -60 "$work/log"; echo "fuzz: fuzz_$format found a problem (reproducer in $work)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/log" | tr '\n' ' '; echo
  rm -rf "$work"
done
echo "fuzz: no crashes"
