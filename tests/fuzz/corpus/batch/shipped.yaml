# The shipped missions (missions/*.mis) over many seeds, with what each must do.
# Run: manobra batch missions/batch/shipped.yaml -j 2 --junit batch.xml
name: shipped
defaults:
  wall_limit: 30
  memory_limit: 2048   # MiB of address space per run
cases:
  - name: vacuum_robot
    mission: ../vacuum_robot.mis
    seeds: {from: 1, to: 20}
    time_limit: 1000
    expect:
      result: completed
      visited: [clean, clean/suction_off, dock]
      not_visited: [clean/suction_on]   # no dirt is ever seen
      max_mission_time: 130
      trace:
        - {event: transition, maneuver: clean, target: dock, before: 120.01}
        - {event: error, absent: true}

  - name: industrial_robot
    mission: ../industrial_robot.mis
    seeds: {from: 1, to: 20}
    time_limit: 200
    expect:
      # The arm watches forever (nothing puts material in reach): the limit ends the run.
      result: timeout
      visited: [leg_1, leg_2, leg_3, watch]
      not_visited: [pick, place]
      trace:
        - {event: transition, sequence: route, target: leg_2, after: 30, before: 30.01}
        - {event: transition, sequence: route, target: END, before: 105.51}

  - name: includes
    mission: ../includes.mis
    seeds: "1..10"
    time_limit: 1000
    expect:
      result: completed
      visited: [inspect, return]
      max_mission_time: 40.02
      trace:
        - {event: maneuver_enter, maneuver: inspect, after: 15, before: 15.01}
