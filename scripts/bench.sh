#!/usr/bin/env bash
# Benchmarks (not part of npm test): the native stages on real data. Results go to build/bench/.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build/bench
for bench in build/native/tests/bench_*; do
  [ -x "$bench" ] || continue
  "$bench" --benchmark_out="build/bench/$(basename "$bench").json" --benchmark_out_format=json
done
