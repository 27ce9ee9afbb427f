#!/usr/bin/env bash
# Installs what is missing, builds manobra, and runs the main job on the shipped defaults:
# checks the shipped missions, draws a mission's graph, and flies the tunnel inspection over the
# shipped tunnel map in simulated time (planning with OMPL, collision checks with FCL).
# Everything it writes goes to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# A fresh build leaves the tests and benchmarks out; an existing build/ keeps its own options
# (the tests stay in a tree where scripts/test.sh built them).
if [[ -f build/CMakeCache.txt ]]; then
  bash scripts/build.sh
else
  bash scripts/build.sh -DMANOBRA_BUILD_TESTS=OFF -DMANOBRA_BUILD_BENCH=OFF
fi
bin=build/cli/manobra
mkdir -p out

echo "== manobra check missions/vacuum_robot.mis missions/industrial_robot.mis missions/includes.mis"
"$bin" check missions/vacuum_robot.mis missions/industrial_robot.mis missions/includes.mis \
  --log out/check.log
echo "== manobra graph missions/industrial_robot.mis --format svg -o out/industrial_robot.svg"
"$bin" graph missions/industrial_robot.mis --format svg -o out/industrial_robot.svg
echo "== manobra run missions/planning/tunnel_inspection.mis --map maps/tunnel.bt --seed 1 --trace out/tunnel.jsonl"
"$bin" run missions/planning/tunnel_inspection.mis --map maps/tunnel.bt --seed 1 \
  --trace out/tunnel.jsonl --log out/tunnel_inspection.log
echo
echo "Written to out/: check.log (load diagnostics), industrial_robot.svg (mission graph),"
echo "tunnel.jsonl (the run's trace), tunnel.flown.csv and tunnel.flown.ply (the flown path),"
echo "tunnel.png (top-down and side views of the map with the planned and flown paths)."
echo "Picture: $(pwd)/out/tunnel.png"
