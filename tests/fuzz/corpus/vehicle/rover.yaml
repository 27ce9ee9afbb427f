# A ground rover: an upright cylinder.
name: rover
kind: ground
shape: {type: cylinder, radius: 0.4, length: 0.6, vertical: true}
max_speed: 1.5
climb_rate: 0.3
dive_rate: 0.3
min_turn_radius: 0.0
safety_margin: 0.1
unknown: occupied
