obstacles:
  - sphere: [1, 2, 3, 1e308]
    appear: 1
