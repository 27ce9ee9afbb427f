#!/usr/bin/env bash
# Batch throughput with 1 and 2 workers, side by side in one run, and simulated time vs wall
# time of each shipped mission (from manobra run's summary).
#   perf/batch/throughput.sh [MANOBRA] [SPEC]
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
manobra=${1:-$src/build/cli/manobra}
spec=${2:-$src/missions/batch/shipped.yaml}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p')"
jobs=$("$manobra" batch "$spec" --list | wc -l)
declare -A wall
for j in 1 2; do
  start=$(date +%s.%N)
  "$manobra" batch "$spec" -j "$j" --out "$work/out$j" >/dev/null 2>&1 || true
  wall[$j]=$(echo "$(date +%s.%N) - $start" | bc -l)
  printf 'workers %d: %d jobs in %.3f s (%.1f jobs/s)\n' "$j" "$jobs" "${wall[$j]}" \
    "$(echo "$jobs / ${wall[$j]}" | bc -l)"
done
printf 'speed-up 1 -> 2 workers: %.2fx\n' "$(echo "${wall[1]} / ${wall[2]}" | bc -l)"
echo "simulated time vs wall time (manobra run, simulated clock):"
for m in vacuum_robot industrial_robot includes; do
  out=$("$manobra" run "$src/missions/$m.mis" -q --until 200 --log "$work/$m.log" || true)
  sim=$(sed -n 's/^mission time: \(.*\) s$/\1/p' <<<"$out")
  wt=$(sed -n 's/^wall time: \(.*\) s$/\1/p' <<<"$out")
  printf '  %-18s mission %8s s  wall %s s  (%s x real time)\n' "$m" "$sim" "$wt" \
    "$(echo "if ($wt > 0) $sim / $wt else 0" | bc -l | xargs printf '%.0f')"
done
