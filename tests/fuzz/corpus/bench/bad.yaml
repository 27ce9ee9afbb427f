name: "x y"
seed: 0
runs: 0
time_limit: -1
memory_limit: .nan
budget: {checks: -1, iterations: x}
simplify: maybe
problems:
  - name: p
    map: missing.bt
    action: fly
    params: {Q: 1}
    checker: both
  - name: p
    map: ../../maps/maze.bt
    start: nowhere
planners: [NoSuchPlanner, {planner: RRT, settings: [1]}, {name: x}]
