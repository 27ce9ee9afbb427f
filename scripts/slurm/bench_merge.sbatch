#!/usr/bin/env bash
# Joins the shards of a manobra bench (after the array) into one OMPL log per problem, one
# Planner Arena database and one report, as if the bench had run in one process.
# Environment: OUT (results directory), MANOBRA (the binary).
#SBATCH --job-name=manobra-bench-merge
#SBATCH --output=manobra-bench-merge-%j.out
set -euo pipefail
: "${OUT:?OUT is the results directory}"
MANOBRA=${MANOBRA:-manobra}
# Exit 0 merged; 2 when a shard's log is missing or unreadable (a run in no shard says which).
exec "$MANOBRA" bench merge "$OUT"/shard-*/bench*.log --log "$OUT/bench.log" \
  --db "$OUT/bench.db" --report "$OUT/report"
