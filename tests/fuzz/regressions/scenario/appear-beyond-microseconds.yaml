obstacles:
  - sphere: [1, 2, 3, 1]
    appear: 1e300
