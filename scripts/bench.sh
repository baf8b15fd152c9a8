#!/usr/bin/env bash
# Benchmarks (not part of npm test). Results go to build/bench/.
#   native: the core's stages on real data (Google Benchmark executables of $NATIVE_DIR, default build/native)
#   browser: our wasm trackBeats vs essentia.js's beat trackers in Debian's Chromium, scored with mir_eval's
#            definitions (tests/bench/bench-beats-browser.mjs; wasm from $KEYPOSE_WASM_DIR, default build/wasm), and
#            the whole pipeline on a 3-minute real take with its music and the Eigen motion view's model of the
#            demo (tests/bench/bench-pipeline-browser.mjs)
#   (with browser) memory: the wasm heap's peak reading a 30-minute take, against its decoded size (tests/bench/bench-memory.mjs)
#   (with browser) search: one pose query over 1,000,000 descriptors in the wasm core vs a JavaScript loop in node
#          (tests/bench/bench-search-poses.mjs)
#   index: `keypose index` over 1,000 synthetic one-minute takes on 1 job and every core, shards merged, bytes per
#          keypose (tests/bench/bench-index.sh; the archive is written once into build/bench/)
# Usage: scripts/bench.sh [native|browser|index|all]   (default all)
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build/bench
what="${1:-all}"

if [ "$what" = native ] || [ "$what" = all ]; then
  native_dir="${NATIVE_DIR:-build/native}"
  [ -f "$native_dir/CMakeCache.txt" ] || cmake --preset native >/dev/null
  cmake --build "$native_dir" -j"$(nproc)" --target benches   # not in the default build (npm test runs none)
  for bench in "$native_dir"/tests/bench_*; do
    [ -x "$bench" ] || continue
    "$bench" --benchmark_out="build/bench/$(basename "$bench").json" --benchmark_out_format=json
  done
fi

if [ "$what" = browser ] || [ "$what" = all ]; then
  node tests/bench/bench-beats-browser.mjs
  node tests/bench/bench-pipeline-browser.mjs
  node tests/bench/bench-memory.mjs
  node tests/bench/bench-search-poses.mjs
fi

if [ "$what" = index ] || [ "$what" = all ]; then
  bash tests/bench/bench-index.sh
fi
