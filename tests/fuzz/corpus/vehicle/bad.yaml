kind: [a]
shape: {type: sphere, radius: -1, size: [1]}
max_speed: .nan
climb_rate: .inf
foo: 1
