#!/usr/bin/env bash
# Builds the native core/CLI/tests, the wasm core (browser ES module + node CommonJS) and the web app.
set -euo pipefail
cd "$(dirname "$0")/.."
export NODE_PATH=/usr/share/nodejs   # emscripten's optimiser needs Debian's acorn (TOOLCHAIN.md)
jobs=$(nproc)

[ -f build/native/CMakeCache.txt ] || cmake --preset native >/dev/null
cmake --build build/native -j"$jobs"

[ -f build/wasm/CMakeCache.txt ] || cmake --preset wasm >/dev/null
cmake --build build/wasm -j"$jobs" --target keypose_core_web keypose_core_node

npx vite build --logLevel warn
