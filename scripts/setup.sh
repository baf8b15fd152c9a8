#!/usr/bin/env bash
# Installs what is missing (Debian packages, npm modules); does nothing when everything is there.
set -euo pipefail
cd "$(dirname "$0")/.."

# emscripten: the wasm build; node-acorn: emscripten's JS optimiser needs it; eigen/nlohmann: the core;
# libsndfile: the CLI's audio decoding; chromium: the e2e tests; sox: audio checks; clang runtime: fuzzers;
# googletest/benchmark/cmake/clang-format: native tests, benchmarks and the format check; ccache: compile once;
# fonts-ipafont-gothic: Japanese glyphs in the headless browser's screenshots; libsqlite3-dev: the archive index
# (`keypose index`), sqlite3: its tests query it as anyone would.
packages=(emscripten node-acorn libeigen3-dev nlohmann-json3-dev libsndfile1-dev chromium sox
          libclang-rt-14-dev clang-14 clang-format cmake g++ libgtest-dev libgmock-dev libbenchmark-dev pkg-config ccache
          fonts-ipafont-gothic libsqlite3-dev sqlite3)
# slurm-wlm, munge: the engine test runs the archive index as a job array on a real single-node Slurm (the
# scheduler archives and labs already have; munge is its authentication); parallel: the GNU parallel recipe (one
# machine, or several over ssh) and its test. See docs/archive-recipes.md.
packages+=(slurm-wlm munge parallel)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}"
fi

# npm modules: install when node_modules is missing or older than the lock file.
if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  echo "setup: installing npm modules"
  npm ci --no-audit --no-fund
fi
