#!/usr/bin/env bash
# One shard of a graspsim suite per array task: task I of an array of N runs
# `graspsim batch SUITE --shard I/N` into OUT/shard-I. tools/slurm/submit submits it with
#   sbatch --array=0-$((N-1)) --export=ALL,GRASPSIM=...,SUITE=...,OUT=... regression.sbatch
# and then the merge; run by hand, set those three variables. The shard resumes what a
# requeued or restarted task left, so a preempted task loses only its episodes in flight.
#SBATCH --job-name=graspsim-shard
#SBATCH --cpus-per-task=2
#SBATCH --output=graspsim-shard-%A_%a.out
set -euo pipefail
: "${GRASPSIM:?path of the graspsim program}" "${SUITE:?suite or scenario file}" "${OUT:?shared output directory}"
: "${SLURM_ARRAY_TASK_ID:?submit this as an array job (sbatch --array=0-N)}"
exec "$GRASPSIM" batch "$SUITE" ${SEEDS:+--seeds "$SEEDS"} \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --workers "${SLURM_CPUS_PER_TASK:-1}" \
  --resume --quiet --out "$OUT/shard-$SLURM_ARRAY_TASK_ID"
