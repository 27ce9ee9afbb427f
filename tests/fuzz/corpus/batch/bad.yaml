defaults: {seeds: {from: 5, to: 1}, step: 0, wall_limit: -1, memory_limit: -3}
cases:
  - name: "bad name!"
    mission: missing.mis
    seeds: [1, -1, x, 18446744073709551616]
    expect: {result: maybe, max_mission_time: .inf, trace: [{absent: maybe}]}
  - name: dup
    mission: ../vacuum_robot.mis
    seeds: 0..100000000
  - name: dup
    mission: ../vacuum_robot.mis
    plugins: [/nonexistent.so]
    events: [1, [2]]
