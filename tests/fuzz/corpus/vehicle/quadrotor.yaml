# A small inspection quadrotor: a sphere around the propeller tips.
name: quadrotor
kind: multirotor
shape: {type: sphere, radius: 0.35}
max_speed: 3.0
climb_rate: 2.0
dive_rate: 1.5
min_turn_radius: 0.0
safety_margin: 0.15
unknown: occupied
