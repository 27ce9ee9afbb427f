cases:
  - name: fine
    mission: ../vacuum_robot.mis
    step: 0.0000001
