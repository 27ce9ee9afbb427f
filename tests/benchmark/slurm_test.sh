#!/usr/bin/env bash
# A bench run through `sbatch --array` (scripts/slurm/submit.sh bench) and its dependent merge on
# a real single-node Slurm cluster (tests/common/slurm_cluster.sh: skipped, and says so, when it
# cannot start), compared run for run with the same bench run directly; the merged logs read by
# OMPL's own ompl_benchmark_statistics.
#   slurm_test.sh MANOBRA SOURCE_DIR WORK
set -uo pipefail
manobra=$1 src=$2 work=$3
source "$src/tests/common/slurm_cluster.sh"

# Two problems, two planners (RRTstar reports progress), three runs: 12 runs over 3 shards.
spec=$work/spec.yaml
cat >"$spec" <<SPEC
name: sharded
seed: 5
runs: 3
time_limit: 2
budget: {checks: 100000, iterations: 5000}
problems:
  - {name: hop, map: $src/maps/maze.bt, start: home, params: {X: 5, Y: 1.4, Z: 1.5}}
  - {name: far, map: $src/maps/maze.bt, start: home, params: {X: 7, Y: 1.4, Z: 1.5}}
planners:
  - RRTConnect
  - {planner: RRTstar, settings: {range: 2}}
SPEC
ids=$(MANOBRA=$manobra bash "$src/scripts/slurm/submit.sh" bench "$spec" 3 "$work/out") \
  || fail "submit failed: $ids"
echo "submitted: $ids"
wait_for_job "${ids##* }" 90
for i in 0 1 2; do
  [ -f "$work/out/shard-$i/bench.hop.log" ] || fail "shard $i wrote no log (see $work/out/*.out)"
done
for f in bench.hop.log bench.far.log bench.db report/index.html; do
  [ -f "$work/out/$f" ] || fail "the merge wrote no $f (see $work/out/*.out)"
done

# The same bench directly: the same runs with the same results (the merge lists the experiments
# in the order of the logs it is given: compared by name).
"$manobra" bench "$spec" --db "$work/single.db" >"$work/single.log" 2>&1 || fail "direct bench"
runs() {
  python3 - "$1" <<'PY'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
q = """SELECT e.name, p.name, r.run_index, r.seed, r.solved, r.status, r.validity_checks,
       r.solution_length, r.fcl_verified FROM runs r JOIN experiments e ON r.experimentid = e.id
       JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY e.name, p.name, r.run_index"""
for row in db.execute(q): print(*row)
PY
}
runs "$work/single.db" >"$work/single.runs"
runs "$work/out/bench.db" >"$work/merged.runs"
[ "$(wc -l <"$work/single.runs")" = 12 ] || fail "the direct bench does not hold 12 runs"
diff "$work/single.runs" "$work/merged.runs" >"$work/diff.log" \
  || fail "the Slurm run differs from the direct run"

# OMPL's own script reads the merged logs as one bench.
if command -v ompl_benchmark_statistics >/dev/null; then
  ompl_benchmark_statistics "$work/out/bench.hop.log" "$work/out/bench.far.log" \
    -d "$work/statistics.db" >"$work/statistics.log" 2>&1 || fail "ompl_benchmark_statistics"
  runs "$work/statistics.db" | diff "$work/single.runs" - >"$work/diff.log" \
    || fail "ompl_benchmark_statistics reads other runs from the merged logs"
fi
echo "PASSED: 3 array tasks and the dependent merge give the direct run's 12 runs"
