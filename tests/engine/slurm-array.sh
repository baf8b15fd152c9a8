#!/usr/bin/env bash
# The Slurm recipe of docs/archive-recipes.md on a real scheduler: starts a single-node Slurm of its own (munge,
# slurmctld, slurmd under a temp dir: tests/engine/single-node-slurm.sh), submits a 3-task job array of
# tests/engine/index-shard-job.sh over a small synthetic archive, merges the shards, and asserts that the merged
# index holds the same rows as a single-process `index build`. Every daemon it started is stopped on exit.
# Needs root and slurm-wlm + munge (scripts/setup.sh); a non-root run skips, saying so, unless KEYPOSE_REQUIRE_DATA=1
# (CI), where it fails.
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/engine/engine-test-support.sh
source tests/engine/single-node-slurm.sh

if [ "$(id -u)" -ne 0 ]; then
  echo "engine (Slurm job array): skipped: the single-node Slurm needs root (slurmd, munged as the munge user)"
  [ "${KEYPOSE_REQUIRE_DATA:-}" = 1 ] && exit 1
  exit 0
fi

tasks=3
start=$(engine_now)
work=$(mktemp -d /tmp/keypose-slurm.XXXXXX)
chmod 755 "$work"   # the munge user must reach its key and socket below
trap 'slurm_stop; rm -rf "$work"' EXIT

engine_reference_archive "$work"
slurm_start "$work/cluster"

# The job array: each task indexes its shard (from SLURM_ARRAY_TASK_ID / _COUNT); --wait returns once all ended,
# with a non-zero status if any failed.
if ! sbatch --quiet --wait --array=0-$((tasks - 1)) --chdir="$work" --output="$work/task-%a.log" \
    --job-name=keypose-index tests/engine/index-shard-job.sh "$engine_keypose" "$work/synth" "$work"; then
  echo "engine (Slurm job array): a task failed; its log:" >&2
  tail -n 20 "$work"/task-*.log >&2
  exit 1
fi
shard_files=()
for ((i = 0; i < tasks; i++)); do
  [ -s "$work/shard-$i.sqlite" ] || { echo "engine (Slurm job array): task $i wrote no shard" >&2; exit 1; }
  shard_files+=("$work/shard-$i.sqlite")
done
"$engine_keypose" index merge "${shard_files[@]}" --out "$work/merged.sqlite" >/dev/null

engine_same_rows "$work/single.sqlite" "$work/merged.sqlite"
shard_takes=$(engine_shards_split "$work/single.sqlite" "${shard_files[@]}")
echo "engine (Slurm job array): passed: sbatch --array=0-$((tasks - 1)) on a real single-node Slurm" \
  "($(sbatch --version)) indexed $(engine_count "$work/single.sqlite" takes) takes as shards of $shard_takes;" \
  "the merge holds the same $(engine_count "$work/merged.sqlite" keyposes) keyposes and every other row of a" \
  "single-process index build ($(engine_since "$start") s)"
