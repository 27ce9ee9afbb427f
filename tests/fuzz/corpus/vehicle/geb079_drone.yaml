# A small indoor quadrotor for the geb079 corridor. The scan leaves much of the corridor's
# volume unknown (near x = 11-16 m the whole cross-section is unseen), so this vehicle treats
# unknown space as free: it flies where the robot's laser saw no obstacle, bounded by the walls,
# floor and ceiling it did see.
name: geb079_drone
kind: multirotor
shape: {type: sphere, radius: 0.2}
max_speed: 1.5
climb_rate: 1.0
dive_rate: 1.0
min_turn_radius: 0.0
safety_margin: 0.05
unknown: free
