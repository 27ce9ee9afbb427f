# Every shipped map, the four planning actions, five planners, ten runs each.
#   manobra bench missions/bench/shipped.yaml --log out/shipped.log --db out/shipped.db --report out/shipped
name: shipped
seed: 1
runs: 10
time_limit: 2
memory_limit: 2048
problems:
  - name: maze_centre
    map: ../../maps/maze.bt
    start: home
    action: goto
    params: {TARGET: maze_centre}
  - name: warehouse_cross
    map: ../../maps/warehouse.bt
    start: home
    action: goto
    params: {TARGET: cross_aisle}
  - name: forest_transit
    map: ../../maps/forest.bt
    start: home
    action: goto
    params: {TARGET: goal}
  - name: urban_crossroads
    map: ../../maps/urban.bt
    start: home
    action: goto
    params: {TARGET: crossroads}
  - name: cave_chamber
    map: ../../maps/cave.bt
    start: cave_entry
    action: goto
    params: {TARGET: chamber_1}
  - name: warehouse_aisle
    map: ../../maps/warehouse.bt
    start: [2, 15.5, 2, 0]
    action: straight
    params: {LENGTH: 50, MAX_DEVIATION: 1.5}
  - name: urban_turn
    map: ../../maps/urban.bt
    start: [5, 5, 2, 0]
    action: curve
    params: {ANGLE: 90, RADIUS: 3}
  - name: tunnel_traverse
    map: ../../maps/tunnel.bt
    start: tunnel_entry
    action: tunnel
    params: {TARGET: tunnel_exit}
planners:
  - RRTConnect
  - RRTstar
  - BITstar
  - KPIECE1
  - LazyPRMstar
