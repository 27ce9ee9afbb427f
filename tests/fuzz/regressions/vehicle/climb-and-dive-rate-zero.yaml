kind: multirotor
climb_rate: 0
dive_rate: 0
