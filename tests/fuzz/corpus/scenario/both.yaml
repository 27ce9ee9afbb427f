obstacles:
  - box: [0, 0, 0, 1, 1, 1]
    sphere: [0, 0, 0, 1]
    appear: 1
  - sphere: [1, 2, 3, 0]
    appear: -1
  - box: [1, 2, 3]
    appear: 5
    vanish: 4
  - sphere: [1, 2, 3, 1]
    appear: 1e300
    vanish: 1e301
  - 7
