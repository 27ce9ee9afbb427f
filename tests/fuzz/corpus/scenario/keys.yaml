obstacles: {box: 1}
extra: true
