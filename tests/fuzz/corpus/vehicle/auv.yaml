# A torpedo-shaped AUV: a capsule along its body x axis.
name: auv
kind: auv
shape: {type: capsule, radius: 0.25, length: 1.2}
max_speed: 1.5
climb_rate: 0.5
dive_rate: 0.5
min_turn_radius: 3.0
safety_margin: 0.2
unknown: occupied
