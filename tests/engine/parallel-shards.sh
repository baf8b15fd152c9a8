#!/usr/bin/env bash
# The GNU parallel recipe of docs/archive-recipes.md: three shards of a small synthetic archive indexed by
# `parallel ... --shard {}/3 ::: 0 1 2`, merged, and asserted to hold the same rows as a single-process
# `index build`. Needs GNU parallel (scripts/setup.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/engine/engine-test-support.sh
command -v parallel >/dev/null ||
  { echo "engine (GNU parallel): GNU parallel is missing (bash scripts/setup.sh)" >&2; exit 1; }

start=$(engine_now)
work=$(mktemp -d /tmp/keypose-parallel.XXXXXX)
trap 'rm -rf "$work"' EXIT

engine_reference_archive "$work"
# --halt now,fail=1: one failed shard fails the run (parallel's exit status counts the failed jobs).
env -u SLURM_ARRAY_TASK_ID -u SLURM_ARRAY_TASK_COUNT parallel --will-cite --halt now,fail=1 -j "$(nproc)" \
  "$engine_keypose" index build "$work/synth" --shard {}/3 --jobs 1 --out "$work/s{}.sqlite" '>' /dev/null ::: 0 1 2
"$engine_keypose" index merge "$work"/s0.sqlite "$work"/s1.sqlite "$work"/s2.sqlite --out "$work/merged.sqlite" >/dev/null

engine_same_rows "$work/single.sqlite" "$work/merged.sqlite"
shard_takes=$(engine_shards_split "$work/single.sqlite" "$work"/s0.sqlite "$work"/s1.sqlite "$work"/s2.sqlite)
echo "engine (GNU parallel): passed: parallel ... --shard {}/3 ::: 0 1 2 split $(engine_count "$work/merged.sqlite" takes)" \
  "takes as $shard_takes, and index merge holds the same $(engine_count "$work/merged.sqlite" keyposes) keyposes" \
  "and every other row of a single-process index build ($(engine_since "$start") s)"
