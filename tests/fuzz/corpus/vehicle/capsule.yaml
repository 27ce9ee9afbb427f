kind: fixed-wing
shape:
  type: capsule
  radius: 0.2
  length: 0
  vertical: yes
max_speed: 1e308
safety_margin: 1e308
