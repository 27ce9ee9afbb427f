cases:
  - name: one
    mission: ../vacuum_robot.mis
