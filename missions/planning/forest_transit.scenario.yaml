# Obstacles for missions/planning/forest_transit.mis over maps/forest.bt (metres, map frame;
# times are seconds of mission time):
#   manobra run missions/planning/forest_transit.mis --map maps/forest.bt \
#     --scenario missions/planning/forest_transit.scenario.yaml --trace forest.jsonl
# The two boxes land on the paths flown with the default seed: the first makes the first leg's
# goto replan (REPLAN="1") at t = 8 s, the second blocks the second leg at t = 31 s and its
# path_blocked transition takes the detour. The sphere is a fallen crown by the western edge
# that is cleared away again; it never meets the route.
obstacles:
  - box: [19.5, 19.5, 3.4, 2, 2, 2]      # centre x, y, z and size x, y, z
    appear: 8
  - box: [25.1, 45.7, 15.6, 2, 2, 2]
    appear: 31
  - sphere: [10, 40, 5, 1.5]          # centre x, y, z and radius
    appear: 2
    vanish: 20
