# A small fixed-wing survey aircraft: a box spanning the wings.
name: fixed-wing
kind: fixed-wing
shape: {type: box, size: [1.2, 2.4, 0.4]}
max_speed: 15.0
climb_rate: 3.0
dive_rate: 4.0
min_turn_radius: 25.0
safety_margin: 0.5
unknown: occupied
