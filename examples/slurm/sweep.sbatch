#!/usr/bin/env bash
# One shard of an rhgame sweep per Slurm array task: task I of N runs the
# cases whose index mod N == I, into $OUT/shard-I. Submit from the
# repository (or set SWEEP, OUT and RHGAME), then merge:
#
#   sbatch --array=0-15 examples/slurm/sweep.sbatch
#   # ... when every task is done (or: sbatch --dependency=afterok:JOBID ...)
#   rhgame merge --out out/sweep/all out/sweep/shard-*
#
# The array must be a contiguous range with step 1 (0-15, or 1-16: the
# shard index is SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN). A task that
# is requeued, preempted or resubmitted resumes from its journal; rerun
# with the same array size, since the shard count is part of each
# directory.
#SBATCH --job-name=rhgame-sweep
#SBATCH --array=0-3
#SBATCH --cpus-per-task=1
#SBATCH --output=rhgame-sweep-%A_%a.out
set -euo pipefail

SWEEP=${SWEEP:-examples/paper/horizon-path.sweep.toml}
OUT=${OUT:-out/sweep}
RHGAME=${RHGAME:-rhgame}

: "${SLURM_ARRAY_TASK_ID:?run this script as a Slurm job array (sbatch --array=0-N)}"
: "${SLURM_ARRAY_TASK_COUNT:?run this script as a Slurm job array (sbatch --array=0-N)}"
index=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
count=$SLURM_ARRAY_TASK_COUNT

echo "rhgame sweep $SWEEP: shard $index/$count on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} CPUs"
exec "$RHGAME" sweep "$SWEEP" --out "$OUT/shard-$index" --shard "$index/$count" --threads "${SLURM_CPUS_PER_TASK:-1}"
