#!/usr/bin/env bash
# Submits a manobra batch as a Slurm job array of SHARDS tasks, and the merge as a job that
# runs after every task succeeded (--dependency=afterok). Prints the two job ids.
#
#   scripts/slurm/submit.sh SPEC [SHARDS] [OUT]      (OUT default: ./batch-results)
#   MANOBRA=/path/to/manobra scripts/slurm/submit.sh missions/batch/shipped.yaml 4
#
# Then: $OUT/junit.xml and $OUT/results.json; failing traces under $OUT/shard-*/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
spec=$(realpath "${1:?usage: submit.sh SPEC [SHARDS] [OUT]}")
shards=${2:-4}
out=$(realpath -m "${3:-batch-results}")
manobra=$(command -v "${MANOBRA:-manobra}")
mkdir -p "$out"
export SPEC=$spec OUT=$out MANOBRA=$manobra
array=$(sbatch --parsable --array=0-$((shards - 1)) --chdir="$out" --export=ALL \
  "$here/shard.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$out" --export=ALL \
  "$here/merge.sbatch")
merge=${merge%%;*}
echo "array $array merge $merge"
