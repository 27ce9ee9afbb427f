obstacles:
  - {box: [1, 1, 1, .5, .5, .5], appear: 0.000001, vanish: 2}
  - {sphere: [0, 0, 0, 1e-9], appear: 0}
