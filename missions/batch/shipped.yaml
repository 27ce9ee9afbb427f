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
      # The route and the arm both end: the arm picks on leg 2, stops once the route arrives.
      result: completed
      visited: [leg_1, leg_2, leg_3, arrived, watch, pick, place]
      max_mission_time: 105.6
      trace:
        - {event: transition, sequence: route, target: leg_2, after: 30, before: 30.01}
        - {event: transition, sequence: arm, target: pick, after: 30, before: 30.01}
        - {event: transition, sequence: route, target: END, before: 105.52}
        - {event: action_end, status: failed, absent: true}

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
