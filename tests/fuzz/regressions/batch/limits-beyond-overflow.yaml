cases:
  - name: big
    mission: ../vacuum_robot.mis
    time_limit: 1e300
    memory_limit: 17592186044416
