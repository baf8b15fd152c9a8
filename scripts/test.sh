#!/usr/bin/env bash
# Every test: lint, native unit tests (ctest), a short fuzz run, node tests against the wasm build, the archive
# index sharded on a real single-node Slurm and with GNU parallel (tests/engine), Playwright e2e.
set -euo pipefail
cd "$(dirname "$0")/.."

echo "== lint"
npm run --silent lint

echo "== native unit tests (ctest)"
ctest --test-dir build/native --output-on-failure -j"$(nproc)" --timeout 300

echo "== fuzzing the readers (short, repeatable run)"
bash scripts/fuzz.sh

echo "== wasm boundary and web-module tests (node)"
node --test tests/wasm/ $( [ -d tests/web ] && echo tests/web/ )

echo "== engine (Slurm job array)"
bash tests/engine/slurm-array.sh

echo "== engine (GNU parallel)"
bash tests/engine/parallel-shards.sh

echo "== end-to-end (Playwright, Debian Chromium)"
npx playwright test
