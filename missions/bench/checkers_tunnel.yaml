# The tunnel action's planning problem, fast checker against FCL alone as in checkers.yaml: the
# objective is length + weight · ∫ 1/clearance ds and the planner an asymptotically optimal one
# (RRT*, the action's default) that optimises until its budget is spent, so both columns do the
# same 1 000 iterations and time to solution is the time of that work. The clearance the
# objective integrates comes from the distance field in both columns (FCL alone has no cheap
# distance; only validity and motion checking differ).
#   manobra bench missions/bench/checkers_tunnel.yaml --db out/checkers_tunnel.db
#   build/benchmark/checkers_table out/checkers_tunnel.db
name: checkers_tunnel
seed: 1
runs: 3
time_limit: 120
memory_limit: 2048
budget: {checks: 1000000000000, iterations: 1000}
problems:
  - name: tunnel_clearance_field
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: tunnel
    params: {TARGET: tunnel_mid}
    checker: field
  - name: tunnel_clearance_fcl
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: tunnel
    params: {TARGET: tunnel_mid}
    checker: fcl
  - name: cave_clearance_field
    map: ../../maps/cave.bt
    start: cave_entry
    action: tunnel
    params: {TARGET: chamber_1}
    checker: field
  - name: cave_clearance_fcl
    map: ../../maps/cave.bt
    start: cave_entry
    action: tunnel
    params: {TARGET: chamber_1}
    checker: fcl
planners:
  - RRTstar
