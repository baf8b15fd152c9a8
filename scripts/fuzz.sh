#!/usr/bin/env bash
# Builds every libFuzzer target in tests/fuzz/ (CMake preset fuzz: clang 14, ASan, UBSan) and runs each, seeded
# with the real files of ../shared/data when present. A crash, leak or timeout fails the run.
# CI's short run is FUZZ_RUNS inputs per target with a fixed seed, so it is repeatable; the long run on demand:
#   FUZZ_SECONDS=3600 bash scripts/fuzz.sh
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-}
runs=${FUZZ_RUNS:-20000}
if [ -n "$seconds" ]; then limit=(-max_total_time="$seconds"); label="${seconds}s"; else limit=(-runs="$runs" -seed=1); label="$runs runs"; fi
out=build/fuzz
data=${KEYPOSE_DATA:-../shared/data}
# The fuzz preset compiles the readers once into a sanitizer library and links one small driver per reader.
[ -f "$out/CMakeCache.txt" ] || cmake --preset fuzz >/dev/null
cmake --build "$out" -j"$(nproc)"

declare -A seeds=(
  [fuzz_read_c3d]="conformance"
  [fuzz_read_trc]="conformance"
  [fuzz_read_bvh]="bvh/parser-tests"
  [fuzz_read_asf_amc]="cmu-amc"
  [fuzz_read_skeleton_json]=""
  [fuzz_read_magnetic_csv]=""
)
total=0
for source in tests/fuzz/fuzz_*.cpp; do
  name=$(basename "$source" .cpp)
  binary="$out/$name"
  corpus="$out/corpus-$name"
  mkdir -p "$corpus"
  seed_dir=""
  # Seeds over 64 kB slow libFuzzer down more than they add coverage: keep the small ones.
  if [ -n "${seeds[$name]:-}" ] && [ -d "$data/${seeds[$name]}" ]; then
    seed_dir="$out/seeds-$name"
    mkdir -p "$seed_dir"
    find "$data/${seeds[$name]}" -type f -size -64k -exec cp -n {} "$seed_dir/" \;
  fi
  # Seeds the project makes itself (no data file has the format).
  [ -d "tests/fuzz/seeds/$name" ] && seed_dir="${seed_dir:-tests/fuzz/seeds/$name}"
  log="$out/$name.log"
  if ! "$binary" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      "$corpus" ${seed_dir:+"$seed_dir"} >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzz: $name FAILED (see $log)"
    exit 1
  fi
  executed=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  total=$((total + executed))
  echo "fuzz: $name ($label): $executed executions, 0 crashes"
done
echo "fuzz: $total executions in all, 0 crashes"
