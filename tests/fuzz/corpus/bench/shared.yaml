# Real OctoMaps made by other projects (../shared/maps, see its SOURCES.md). The folder is not
# part of the repository: every problem here is `if_present: true`, so without it the bench
# skips them (and says so) instead of failing.
#   manobra bench missions/bench/shared.yaml --log out/shared.log --db out/shared.db --report out/shared
name: shared
seed: 1
runs: 10
time_limit: 5
memory_limit: 2048
budget: {checks: 1000000, iterations: 100000}   # maps mostly unknown (= obstacle)
problems:
  # a corridor seen by a laser: few observed free poses fit a 0.35 m sphere (unknown space is
  # an obstacle), so this short hop is a hard case that planners often fail
  - name: geb079_corridor
    map: ../../../shared/maps/geb079.bt       # building 079, Freiburg (OctoMap's test data)
    if_present: true
    vehicle: ../../maps/vehicles/quadrotor.yaml
    start: [8, 0.5, 1.2]
    action: goto
    params: {X: 9, Y: 0.5, Z: 1.2}
  - name: mbzirc_crossing
    map: ../../../shared/maps/mbzirc_challenge3.bt   # MBZIRC challenge 3 arena
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -16, Y: -12, Z: 3}
planners:
  - RRTConnect
  - RRTstar
  - BITstar
  - KPIECE1
