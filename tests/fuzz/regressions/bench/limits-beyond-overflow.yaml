time_limit: 1e300
memory_limit: 1e30
problems:
  - name: p
    map: ../../maps/maze.bt
    start: home
    params: {X: 5, Y: 1.4, Z: 1.5}
planners: [RRTConnect]
