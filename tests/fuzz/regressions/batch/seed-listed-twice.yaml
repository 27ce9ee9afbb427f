cases:
  - name: twice
    mission: ../vacuum_robot.mis
    seeds: [3, 1, 3]
