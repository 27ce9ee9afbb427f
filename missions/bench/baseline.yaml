# The fast checker against the usual OMPL + FCL setup, side by side in one run: each problem
# twice, `checker: field` (distance field, exact voxel test, FCL for what is left; motions
# certified by clearance balls) and `checker: ompl-fcl` (OMPL's DiscreteMotionValidator, a state
# every half voxel along each motion, each decided by FCL). The shipped maps and, when
# ../shared/maps is there, the shared ones. Same planners, same seeds (the twins share their
# base name); the budget counts planner iterations only, so both columns stop after the same
# planner work.
#   manobra bench missions/bench/baseline.yaml --db out/baseline.db
#   build/benchmark/checkers_table out/baseline.db ompl_fcl
name: baseline
seed: 1
runs: 5
time_limit: 60
memory_limit: 2048
budget: {checks: 1000000000000, iterations: 30000}
problems:
  - name: warehouse_cross_field
    map: ../../maps/warehouse.bt
    start: home
    action: goto
    params: {TARGET: cross_aisle}
    checker: field
  - name: warehouse_cross_ompl_fcl
    map: ../../maps/warehouse.bt
    start: home
    action: goto
    params: {TARGET: cross_aisle}
    checker: ompl-fcl
  - name: forest_transit_field
    map: ../../maps/forest.bt
    start: home
    action: goto
    params: {TARGET: goal}
    checker: field
  - name: forest_transit_ompl_fcl
    map: ../../maps/forest.bt
    start: home
    action: goto
    params: {TARGET: goal}
    checker: ompl-fcl
  - name: urban_crossroads_field
    map: ../../maps/urban.bt
    start: home
    action: goto
    params: {TARGET: crossroads}
    checker: field
  - name: urban_crossroads_ompl_fcl
    map: ../../maps/urban.bt
    start: home
    action: goto
    params: {TARGET: crossroads}
    checker: ompl-fcl
  - name: cave_chamber_field
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: chamber_1}
    checker: field
  - name: cave_chamber_ompl_fcl
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: chamber_1}
    checker: ompl-fcl
  - name: tunnel_half_field
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_mid}
    checker: field
  - name: tunnel_half_ompl_fcl
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_mid}
    checker: ompl-fcl
  - name: warehouse_aisle_field
    map: ../../maps/warehouse.bt
    start: [2, 15.5, 2, 0]
    action: straight
    params: {LENGTH: 50, MAX_DEVIATION: 1.5}
    checker: field
  - name: warehouse_aisle_ompl_fcl
    map: ../../maps/warehouse.bt
    start: [2, 15.5, 2, 0]
    action: straight
    params: {LENGTH: 50, MAX_DEVIATION: 1.5}
    checker: ompl-fcl
  - name: urban_turn_field
    map: ../../maps/urban.bt
    start: [5, 5, 2, 0]
    action: curve
    params: {ANGLE: 90, RADIUS: 3}
    checker: field
  - name: urban_turn_ompl_fcl
    map: ../../maps/urban.bt
    start: [5, 5, 2, 0]
    action: curve
    params: {ANGLE: 90, RADIUS: 3}
    checker: ompl-fcl
  - name: geb079_corridor_field
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 16.4, Y: -0.7, Z: 0.6}
    checker: field
  - name: geb079_corridor_ompl_fcl
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 16.4, Y: -0.7, Z: 0.6}
    checker: ompl-fcl
  - name: mbzirc_crossing_field
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -16, Y: -12, Z: 3}
    checker: field
  - name: mbzirc_crossing_ompl_fcl
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -16, Y: -12, Z: 3}
    checker: ompl-fcl
  # a long corridor: the whole 94 m tunnel
  - name: tunnel_through_field
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_exit}
    checker: field
  - name: tunnel_through_ompl_fcl
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_exit}
    checker: ompl-fcl
  # narrow, winding: the cave's far end
  - name: cave_deep_field
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: deep_end}
    checker: field
  - name: cave_deep_ompl_fcl
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: deep_end}
    checker: ompl-fcl
  # cluttered: across the forest below the canopy
  - name: forest_low_field
    map: ../../maps/forest.bt
    start: [5, 55, 2]
    action: goto
    params: {X: 55, Y: 5, Z: 2}
    checker: field
  - name: forest_low_ompl_fcl
    map: ../../maps/forest.bt
    start: [5, 55, 2]
    action: goto
    params: {X: 55, Y: 5, Z: 2}
    checker: ompl-fcl
  # between the shelves: a dock to the far aisle's end
  - name: warehouse_docks_field
    map: ../../maps/warehouse.bt
    start: dock_1
    action: goto
    params: {TARGET: aisle_7_end}
    checker: field
  - name: warehouse_docks_ompl_fcl
    map: ../../maps/warehouse.bt
    start: dock_1
    action: goto
    params: {TARGET: aisle_7_end}
    checker: ompl-fcl
  # a curve at an aisle's end, round the shelf into the next aisle
  - name: warehouse_turn_field
    map: ../../maps/warehouse.bt
    start: [56, 15.5, 2, 0]
    action: curve
    params: {ANGLE: 180, RADIUS: 2.1}
    checker: field
  - name: warehouse_turn_ompl_fcl
    map: ../../maps/warehouse.bt
    start: [56, 15.5, 2, 0]
    action: curve
    params: {ANGLE: 180, RADIUS: 2.1}
    checker: ompl-fcl
  # the real corridor scan, end to end
  - name: geb079_end_field
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 23.5, Y: -0.4, Z: 0.8}
    checker: field
  - name: geb079_end_ompl_fcl
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 23.5, Y: -0.4, Z: 0.8}
    checker: ompl-fcl
  # the real arena: a climb among the observed free space (three quarters of it is unknown)
  - name: mbzirc_climb_field
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -12, Y: -8, Z: 4}
    checker: field
  - name: mbzirc_climb_ompl_fcl
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -12, Y: -8, Z: 4}
    checker: ompl-fcl
planners:
  - RRTConnect
  - KPIECE1
  - BKPIECE1
