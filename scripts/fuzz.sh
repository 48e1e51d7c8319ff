#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan+UBSan) and runs each reader's fuzzer. Fails when a
# fuzzer finds a crash, undefined behaviour, a leak, a hang or an out-of-memory.
#   scripts/fuzz.sh ci                 deterministic (the ctest step): -seed=1, a fixed number of
#                                      runs over the seeds, so a landing never fails by luck
#   scripts/fuzz.sh random [SECONDS]   random seed for SECONDS per target (default 120): run it
#                                      before you stop; a crash input found goes into the corpus
#   scripts/fuzz.sh [SECONDS]          the same as random (kept for old callers)
# Seeds of each target: tests/fuzz/corpus/FORMAT (incl. past crash inputs, crash-*), plus the
# first 4 KiB of every file of that format under tests/, assets/ and ../shared/data/.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-random}
case "$mode" in
  ci) runs=${RELIQUARY_FUZZ_RUNS:-20000}; seconds=0 ;;
  random) seconds=${2:-120} ;;
  *[!0-9]*) echo "usage: scripts/fuzz.sh ci | random [SECONDS] | SECONDS"; exit 2 ;;
  *) seconds=$mode; mode=random ;;
esac
build_dir=$(realpath -m "${RELIQUARY_FUZZ_BUILD_DIR:-build-fuzz}")
mkdir -p "$build_dir"
if ! command -v clang++ >/dev/null; then echo "fuzz: clang++ missing (scripts/setup.sh installs clang)"; exit 1; fi
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DRELIQUARY_FUZZ=ON -DRELIQUARY_TESTS=OFF -DPython3_EXECUTABLE=/usr/bin/python3 > "$build_dir.cmake.log" 2>&1 \
  || { cat "$build_dir.cmake.log"; exit 1; }
targets=()
for source in native/fuzz/fuzz_*.cpp; do targets+=("$(basename "$source" .cpp)"); done
cmake --build "$build_dir" -j"$(nproc)" --target "${targets[@]}"

extensions_of() {  # file extensions each reader's fuzzer is seeded with
  case "$1" in
    xyz) echo "xyz txt csv asc" ;;  # the corpus of each holds any of these
    *) echo "$1" ;;
  esac
}
shared_data=$(realpath -m ../shared/data)
[ -d "$shared_data" ] || shared_data=/work/shared/data

for target in "${targets[@]}"; do
  format=${target#fuzz_}
  seeds=$(mktemp -d)
  work=$(mktemp -d)  # new inputs land here, never in the committed corpus
  [ -d "tests/fuzz/corpus/$format" ] && cp tests/fuzz/corpus/"$format"/* "$seeds/" 2>/dev/null || true
  for ext in $(extensions_of "$format"); do
    while IFS= read -r -d '' f; do
      head -c 4096 "$f" > "$seeds/seed-$(printf '%s' "$f" | md5sum | cut -c1-12).$ext"
    done < <(find tests assets "$shared_data" -type f -iname "*.$ext" -not -path "tests/fuzz/corpus/*" -print0 2>/dev/null | sort -z)
  done
  common=(-max_len=4096 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1
          -artifact_prefix="$work/")
  if [ "$mode" = ci ]; then
    echo "fuzz: $format, $runs runs from seed 1 over $(ls "$seeds" | wc -l) seeds"
    args=(-seed=1 -runs="$runs")
  else
    echo "fuzz: $format for ${seconds}s (random seed) over $(ls "$seeds" | wc -l) seeds"
    args=(-max_total_time="$seconds")
  fi
  (cd "$work" && "$build_dir/$target" "${common[@]}" "${args[@]}" "$work" "$seeds" 2>"$work/log") \
    || { tail -60 "$work/log"; echo "fuzz: $target found a problem (reproducer in $work; add it to tests/fuzz/corpus/$format as crash-NAME)"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$work/log" | tr '\n' ' '; echo
  rm -rf "$work" "$seeds"
done
echo "fuzz: no crashes"
