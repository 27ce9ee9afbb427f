defaults:
  seeds: 0..999999
cases:
  - {mission: ../vacuum_robot.mis, name: c0}
  - {mission: ../vacuum_robot.mis, name: c1}
  - {mission: ../vacuum_robot.mis, name: c2}
