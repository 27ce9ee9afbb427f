#!/usr/bin/env bash
# A batch run through `sbatch --array` (scripts/slurm/submit.sh) and its dependent merge on a
# real single-node Slurm cluster (tests/common/slurm_cluster.sh: skipped, and says so, when it
# cannot start), compared with the same batch run directly.
#   slurm_test.sh MANOBRA SOURCE_DIR WORK
set -uo pipefail
manobra=$1 src=$2 work=$3
source "$src/tests/common/slurm_cluster.sh"

# A small spec: shipped missions over seeds; 3 shards.
spec=$work/spec.yaml
cat >"$spec" <<SPEC
cases:
  - {name: vacuum, mission: $src/missions/vacuum_robot.mis, seeds: "1..5", time_limit: 1000,
     expect: {result: completed, visited: [dock]}}
  - {name: route, mission: $src/missions/industrial_robot.mis, seeds: [1, 2, 3], time_limit: 200,
     expect: {result: completed, visited: [pick]}}
  - {name: late, mission: $src/missions/includes.mis, seeds: [7], time_limit: 1000,
     expect: {max_mission_time: 30}}
SPEC
ids=$(MANOBRA=$manobra bash "$src/scripts/slurm/submit.sh" "$spec" 3 "$work/out") \
  || fail "submit failed: $ids"
echo "submitted: $ids"
merge=${ids##* }
wait_for_job "$merge" 60
[ -f "$work/out/results.json" ] || fail "no merged results (see $work/out/*.out)"
[ -f "$work/out/junit.xml" ] || fail "no merged JUnit"
for i in 0 1 2; do [ -f "$work/out/shard-$i.json" ] || fail "shard $i wrote no results"; done

# The same batch directly: same jobs, verdicts and trace hashes, in the same order.
"$manobra" batch "$spec" --json "$work/single.json" --out "$work/single" >/dev/null 2>&1
key() { grep -E '"(case|seed|verdict|result|trace_hash|trace_bytes)":' "$1"; }
diff <(key "$work/single.json") <(key "$work/out/results.json") >"$work/diff.log" \
  || fail "the Slurm run differs from the direct run"
grep -q '"jobs": 9,' "$work/out/results.json" || fail "the merge does not hold 9 jobs"
grep -q 'tests="9" failures="1" errors="0"' "$work/out/junit.xml" || fail "JUnit counts are wrong"
echo "PASSED: 3 array tasks and the dependent merge give the direct run's 9 verdicts"
