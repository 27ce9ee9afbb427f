#!/usr/bin/env bash
# One shard of a manobra batch, as a Slurm array task (submit.sh submits it).
# Environment: SPEC (the batch spec), OUT (results directory), MANOBRA (the binary).
#SBATCH --job-name=manobra-batch
#SBATCH --cpus-per-task=2
#SBATCH --output=manobra-batch-%A_%a.out
set -euo pipefail
: "${SPEC:?SPEC is the batch spec}" "${OUT:?OUT is the results directory}"
MANOBRA=${MANOBRA:-manobra}
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
rc=0
# The shard index and count come from SLURM_ARRAY_TASK_ID/MIN/COUNT.
"$MANOBRA" batch "$SPEC" -j "${SLURM_CPUS_PER_TASK:-1}" --out "$OUT/shard-$shard" \
  --json "$OUT/shard-$shard.json" || rc=$?
# 0: every job passed; 1: some did not (the merge reports them). Anything else (a spec error, an
# interrupted shard) fails the task, and the merge (afterok) does not run.
[ "$rc" -le 1 ]
