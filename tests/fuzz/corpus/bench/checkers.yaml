# The same problems twice, side by side: the fast checker (distance field, exact voxel test, FCL
# for what is left) and FCL alone deciding every pose and motion (`checker: fcl`). The budget
# binds first, so both usually make the same decisions and differ in time only; compare the
# median solve times per planner. The shared maps are used when ../shared/maps is there.
#   manobra bench missions/bench/checkers.yaml --log out/checkers.log --report out/checkers
name: checkers
seed: 1
runs: 5
time_limit: 30
memory_limit: 2048
budget: {checks: 300000, iterations: 30000}
problems:
  - name: warehouse_cross_field
    map: ../../maps/warehouse.bt
    start: home
    action: goto
    params: {TARGET: cross_aisle}
    checker: field
  - name: warehouse_cross_fcl
    map: ../../maps/warehouse.bt
    start: home
    action: goto
    params: {TARGET: cross_aisle}
    checker: fcl
  - name: forest_transit_field
    map: ../../maps/forest.bt
    start: home
    action: goto
    params: {TARGET: goal}
    checker: field
  - name: forest_transit_fcl
    map: ../../maps/forest.bt
    start: home
    action: goto
    params: {TARGET: goal}
    checker: fcl
  - name: urban_crossroads_field
    map: ../../maps/urban.bt
    start: home
    action: goto
    params: {TARGET: crossroads}
    checker: field
  - name: urban_crossroads_fcl
    map: ../../maps/urban.bt
    start: home
    action: goto
    params: {TARGET: crossroads}
    checker: fcl
  - name: cave_chamber_field
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: chamber_1}
    checker: field
  - name: cave_chamber_fcl
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: chamber_1}
    checker: fcl
  - name: tunnel_half_field
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_mid}
    checker: field
  - name: tunnel_half_fcl
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: goto
    params: {TARGET: tunnel_mid}
    checker: fcl
  - name: warehouse_aisle_field
    map: ../../maps/warehouse.bt
    start: [2, 15.5, 2, 0]
    action: straight
    params: {LENGTH: 50, MAX_DEVIATION: 1.5}
    checker: field
  - name: warehouse_aisle_fcl
    map: ../../maps/warehouse.bt
    start: [2, 15.5, 2, 0]
    action: straight
    params: {LENGTH: 50, MAX_DEVIATION: 1.5}
    checker: fcl
  - name: urban_turn_field
    map: ../../maps/urban.bt
    start: [5, 5, 2, 0]
    action: curve
    params: {ANGLE: 90, RADIUS: 3}
    checker: field
  - name: urban_turn_fcl
    map: ../../maps/urban.bt
    start: [5, 5, 2, 0]
    action: curve
    params: {ANGLE: 90, RADIUS: 3}
    checker: fcl
  - name: geb079_corridor_field
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 16.4, Y: -0.7, Z: 0.6}
    checker: field
  - name: geb079_corridor_fcl
    map: ../../../shared/maps/geb079.bt
    if_present: true
    vehicle: ../planning/geb079_drone.yaml
    start: [-5.3, -0.3, 1.1]
    action: goto
    params: {X: 16.4, Y: -0.7, Z: 0.6}
    checker: fcl
  - name: mbzirc_crossing_field
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -16, Y: -12, Z: 3}
    checker: field
  - name: mbzirc_crossing_fcl
    map: ../../../shared/maps/mbzirc_challenge3.bt
    if_present: true
    start: [-22, -12, 3]
    action: goto
    params: {X: -16, Y: -12, Z: 3}
    checker: fcl
planners:
  - RRTConnect
  - KPIECE1
  - BKPIECE1
