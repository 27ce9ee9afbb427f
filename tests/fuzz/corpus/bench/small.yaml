# The small bench the test suite runs (a few seconds): one short hop along the maze's first
# corridor, a feasible and an optimising planner, three runs each.
#   manobra bench missions/bench/small.yaml --log out/small.log --db out/small.db --report out/report
name: small
seed: 1
runs: 3
time_limit: 2
memory_limit: 1024
budget: {checks: 100000, iterations: 5000}
problems:
  - name: maze_hop
    map: ../../maps/maze.bt
    start: home
    action: goto
    params: {X: 5, Y: 1.4, Z: 1.5}
planners:
  - RRTConnect
  - {planner: RRTstar, name: RRTstar_r2, settings: {range: 2}}
