#!/usr/bin/env bash
# How often a plain `goto` at default settings reaches a free place on maps it has never seen.
# For each map: N free places for the vehicle (`map sample`, seeded, at least 3 m apart), then
# one mission of N-1 goto legs free_1 -> free_2 -> ... at the defaults (TIME_LIMIT scaled with
# the leg, ATTEMPTS 2). A leg that fails is asked again with TIME_LIMIT 60 and ATTEMPTS 4 (the
# largest budgets): solved there, the default missed a feasible query; failed there too, it is
# counted infeasible (most often another connected part of the free space).
#   perf/planning/goto_success.sh MANOBRA OUT MAP[:VEHICLE]...
# Prints one line per map and the total: solved at defaults / feasible.
set -uo pipefail
manobra=$1 out=$2
shift 2
mkdir -p "$out"
total_ok=0 total_feasible=0
for arg in "$@"; do
  map=${arg%%:*} vehicle=multirotor
  [[ $arg == *:* ]] && vehicle=${arg#*:}
  name=$(basename "$map" .bt)
  pts="$out/$name.points.json"
  "$manobra" map sample "$map" --free 12 --seed 7 --min-separation 3 --vehicle "$vehicle" \
    --points "$pts" >/dev/null 2>&1
  n=$(grep -o '"free_[0-9]*"' "$pts" | sort -u | wc -l)
  ((n >= 2)) || { echo "$name: fewer than 2 free places"; continue; }
  ok=0 feasible=0
  for ((i = 1; i < n; i++)); do
    leg="$out/$name.leg$i"
    start=$(python3 -c "import json,sys;p=json.load(open('$pts'))['points']['free_$i'];print(','.join(map(str,p)))")
    for budget in default large; do
      extra=""
      [[ $budget == large ]] && extra=' TIME_LIMIT="60" ATTEMPTS="4"'
      printf '<MMAN="go">\n  <MAC="goto" TARGET="free_%d"%s></MAC>\n  <TTRANS="failed" JPM="ABORT">\n  <TTRANS="done" JPM="END">\n</MMAN>\n' \
        $((i + 1)) "$extra" >"$leg.$budget.mis"
      "$manobra" run "$leg.$budget.mis" --map "$map" --vehicle "$vehicle" --points "$pts" \
        --start "$start" --trace "$leg.$budget.jsonl" -q >/dev/null 2>&1
      if grep -q '"event":"plan".*"status":"solved"' "$leg.$budget.jsonl" 2>/dev/null; then
        [[ $budget == default ]] && ok=$((ok + 1))
        feasible=$((feasible + 1))
        break
      fi
    done
  done
  echo "$name: $ok of $feasible feasible queries solved at defaults ($((n - 1)) asked)"
  total_ok=$((total_ok + ok)) total_feasible=$((total_feasible + feasible))
done
echo "total: $total_ok of $total_feasible"
