#!/usr/bin/env bash
# The archive index at scale: a synthetic archive of 1,000 one-minute, 120 fps takes with their music (made once by
# `keypose synth-archive` and kept in build/bench/), indexed by `keypose index build` on 1 job and on every core
# (the speed-up is the ratio of the two, measured in the same run), by GNU parallel as 4 shards, the shards merged,
# and the database's bytes per keypose. Targets (issue 23, a 2-core machine): 1,000 takes in under 2 minutes on
# every core, 2 jobs at least 1.7 times one job, under 1 KB per keypose.
#
#   bash tests/bench/bench-index.sh      (BENCH_INDEX_TAKES, default 1000; KEYPOSE, default build/native/keypose)
#
# Writes build/bench/index.md and .json and prints the table. Run by scripts/bench.sh (npm run bench), never in CI.
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/engine/engine-test-support.sh

takes=${BENCH_INDEX_TAKES:-1000}
seconds=60
fps=120
shards=4
cores=$(nproc)
out=build/bench
archive=$out/synth-archive-${takes}x${seconds}s-${fps}fps
work=$out/index-runs
mkdir -p "$out"
rm -rf "$work"
mkdir -p "$work"
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT   # this bench shards explicitly

load() { uptime | sed 's/.*load average: //'; }
# Runs "$@" (its output to $work/last.log) and prints its wall time in seconds; the CPU seconds it and its children
# used go to $work/last.cpu (on a shared machine the wall time depends on the others' load, the CPU time much less).
wall() {
  local times
  times=$( { TIMEFORMAT='%R %U %S'; time "$@" >"$work/last.log" 2>&1; } 2>&1) ||
    { echo "bench-index: $* failed:" >&2; tail -n 5 "$work/last.log" >&2; exit 1; }
  read -r real user sys <<<"$times"
  awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.1f", u + s }' >"$work/last.cpu"
  echo "$real"
}
cpu() { cat "$work/last.cpu"; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
rate() { awk -v n="$1" -v s="$2" 'BEGIN { printf "%.1f", n / s }'; }

# The archive, once: its .complete stamp is written only after synth-archive succeeded.
if [ ! -f "$archive/.complete" ]; then
  rm -rf "$archive" "$archive.partial"
  echo "bench-index: writing $takes synthetic takes of $seconds s at $fps fps into $archive (once; kept for next time)"
  synth_s=$(wall "$engine_keypose" synth-archive --takes "$takes" --seconds "$seconds" --fps "$fps" --seed 1 \
    --out "$archive.partial")
  synth_s="in $synth_s s (CPU $(cpu) s)"
  mv "$archive.partial" "$archive"
  echo "$synth_s" >"$archive/.complete"
else
  synth_s="$(cat "$archive/.complete"), cached from an earlier run"
fi
archive_bytes=$(du -sb "$archive" | cut -f1)
# Both runs read the takes from the page cache (a first cold run would flatter the second one).
warm_s=$(wall cat "$archive"/*)

echo "bench-index: load before: $(load)"
load_one_before=$(load)
one_s=$(wall "$engine_keypose" index build "$archive" --jobs 1 --out "$work/one-job.sqlite")
one_cpu=$(cpu)
load_all_before=$(load)
all_s=$(wall "$engine_keypose" index build "$archive" --jobs "$cores" --out "$work/all-cores.sqlite")
all_cpu=$(cpu)
load_parallel_before=$(load)
parallel_s=$(wall parallel --will-cite -j "$cores" "$engine_keypose" index build "$archive" --shard {}/$shards \
  --jobs 1 --out "$work/shard-{}.sqlite" '>' /dev/null ::: $(seq 0 $((shards - 1))))
parallel_cpu=$(cpu)
merge_s=$(wall "$engine_keypose" index merge "$work"/shard-*.sqlite --out "$work/merged.sqlite")
load_after=$(load)

indexed=$(engine_count "$work/all-cores.sqlite" takes)
keyposes=$(engine_count "$work/all-cores.sqlite" keyposes)
failed=$(engine_count "$work/all-cores.sqlite" errors)
db_bytes=$(stat -c %s "$work/all-cores.sqlite")
bytes_per_keypose=$(awk -v b="$db_bytes" -v k="$keyposes" 'BEGIN { printf "%.0f", b / k }')
speedup=$(ratio "$one_s" "$all_s")
same=no
engine_same_rows "$work/all-cores.sqlite" "$work/merged.sqlite" 2>/dev/null && same=yes
same_one=no
engine_same_rows "$work/all-cores.sqlite" "$work/one-job.sqlite" 2>/dev/null && same_one=yes
met() { awk -v v="$1" -v t="$3" -v op="$2" 'BEGIN { ok = (op == "<") ? v < t : v >= t; print ok ? "met" : "missed" }'; }

time_target="not measured (fewer than 1,000 takes)"
[ "$indexed" -ge 1000 ] && time_target=$(met "$all_s" "<" 120)
cpu=$(sed -n 's/^model name\s*: //p' /proc/cpuinfo | head -n 1)
table=$(cat <<EOF
Archive index, $indexed takes of $seconds s at $fps fps with music ($((archive_bytes / 1000000)) MB of TRC + WAV;
$failed errors), on $cores cores ($cpu). Synthetic archive written ${synth_s}; read into the page cache in
${warm_s} s before the runs.

| run | wall s | takes/s | keyposes/s | × 1 job | CPU s | takes per CPU s | load (1, 5, 15 min) before |
|---|---|---|---|---|---|---|---|
| index build --jobs 1 | $one_s | $(rate "$indexed" "$one_s") | $(rate "$keyposes" "$one_s") | 1.00 | $one_cpu | $(rate "$indexed" "$one_cpu") | $load_one_before |
| index build --jobs $cores | $all_s | $(rate "$indexed" "$all_s") | $(rate "$keyposes" "$all_s") | $speedup | $all_cpu | $(rate "$indexed" "$all_cpu") | $load_all_before |
| parallel -j $cores, $shards × --shard I/$shards --jobs 1 | $parallel_s | $(rate "$indexed" "$parallel_s") | $(rate "$keyposes" "$parallel_s") | $(ratio "$one_s" "$parallel_s") | $parallel_cpu | $(rate "$indexed" "$parallel_cpu") | $load_parallel_before |
| index merge of the $shards shards | $merge_s | | | | $(cpu) | | |

| measure | value | target |
|---|---|---|
| $indexed takes on every core | $all_s s | 1,000 takes < 120 s: $time_target |
| $cores jobs against 1 | ${speedup}× | ≥ 1.7×: $(met "$speedup" ">=" 1.7) |
| database per keypose | $bytes_per_keypose bytes ($db_bytes bytes, $keyposes keyposes) | < 1024: $(met "$bytes_per_keypose" "<" 1024) |
| merged shards = one index | $same (1 job = $cores jobs: $same_one) | yes |

Load after the runs: $load_after.
EOF
)
echo "$table" | tee "$out/index.md"
cat >"$out/index.json" <<EOF
{"takes": $indexed, "keyposes": $keyposes, "errors": $failed, "seconds_per_take": $seconds, "fps": $fps,
 "cores": $cores, "archive_bytes": $archive_bytes, "synth": "$synth_s", "one_job_s": $one_s,
 "all_cores_s": $all_s, "one_job_cpu_s": $one_cpu, "all_cores_cpu_s": $all_cpu, "speedup": $speedup, "parallel_shards_s": $parallel_s, "merge_s": $merge_s,
 "database_bytes": $db_bytes, "bytes_per_keypose": $bytes_per_keypose, "merged_equals_single": "$same",
 "load_before": "$load_one_before", "load_after": "$load_after"}
EOF
