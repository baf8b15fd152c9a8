#!/bin/sh
# One task of a Slurm job array: indexes this task's share of the takes (keypose index build reads the shard I/N from
# SLURM_ARRAY_TASK_ID / SLURM_ARRAY_TASK_COUNT) into OUTDIR/shard-I.sqlite, on the CPUs Slurm gave the task.
#   sbatch --array=0-(N-1) [--cpus-per-task C] index-shard-job.sh KEYPOSE INPUT OUTDIR
# then, once every task has ended:  KEYPOSE index merge OUTDIR/shard-*.sqlite --out ARCHIVE.sqlite
# The recipe of docs/archive-recipes.md; tests/engine/slurm-array.sh runs it on a real single-node Slurm.
set -eu
if [ $# -ne 3 ]; then
  echo "usage: sbatch --array=0-(N-1) $0 KEYPOSE INPUT OUTDIR" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not set: submit this script with sbatch --array}"
exec "$1" index build "$2" --out "$3/shard-$SLURM_ARRAY_TASK_ID.sqlite" --jobs "${SLURM_CPUS_PER_TASK:-1}"
