#!/usr/bin/env bash
# Submits a manobra batch (or, with `bench` first, a manobra bench) as a Slurm job array of
# SHARDS tasks, and the merge as a job that runs after every task succeeded
# (--dependency=afterok). Prints the two job ids.
#
#   scripts/slurm/submit.sh SPEC [SHARDS] [OUT]          (OUT default: ./batch-results)
#   scripts/slurm/submit.sh bench SPEC [SHARDS] [OUT]    (OUT default: ./bench-results)
#   MANOBRA=/path/to/manobra scripts/slurm/submit.sh missions/batch/shipped.yaml 4
#
# Then, for a batch: $OUT/junit.xml and $OUT/results.json; failing traces under $OUT/shard-*/.
# For a bench: $OUT/bench.log (or bench.PROBLEM.log per problem), $OUT/bench.db and
# $OUT/report/; each shard's own logs under $OUT/shard-*/.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
kind=batch
if [ "${1:-}" = bench ]; then
  kind=bench
  shift
fi
spec=$(realpath "${1:?usage: submit.sh [bench] SPEC [SHARDS] [OUT]}")
shards=${2:-4}
out=$(realpath -m "${3:-$kind-results}")
manobra=$(command -v "${MANOBRA:-manobra}")
prefix=
[ "$kind" = bench ] && prefix=bench_
mkdir -p "$out"
export SPEC=$spec OUT=$out MANOBRA=$manobra
array=$(sbatch --parsable --array=0-$((shards - 1)) --chdir="$out" --export=ALL \
  "$here/${prefix}shard.sbatch")
array=${array%%;*}
merge=$(sbatch --parsable --dependency=afterok:"$array" --chdir="$out" --export=ALL \
  "$here/${prefix}merge.sbatch")
merge=${merge%%;*}
echo "array $array merge $merge"
