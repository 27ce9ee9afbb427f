a: &x {type: sphere, radius: 1}
