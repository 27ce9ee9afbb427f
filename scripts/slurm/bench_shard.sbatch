#!/usr/bin/env bash
# One shard of a manobra bench, as a Slurm array task (bench_submit.sh submits it).
# Environment: SPEC (the bench spec), OUT (results directory), MANOBRA (the binary).
#SBATCH --job-name=manobra-bench
#SBATCH --cpus-per-task=1
#SBATCH --output=manobra-bench-%A_%a.out
set -euo pipefail
: "${SPEC:?SPEC is the bench spec}" "${OUT:?OUT is the results directory}"
MANOBRA=${MANOBRA:-manobra}
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
# The shard index and count come from SLURM_ARRAY_TASK_ID/MIN/COUNT. Exit 0: the shard ran
# (crashed runs are data); anything else fails the task, and the merge (afterok) does not run.
exec "$MANOBRA" bench "$SPEC" --log "$OUT/shard-$shard/bench.log"
