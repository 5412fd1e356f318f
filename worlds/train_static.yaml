# Pretraining worlds: a 10 m x 10 m arena with random boxes, walls and pillars; every
# reset(seed) draws a new layout, start and goal from the seed. Built by tools/build_worlds.py.
name: train_static
laser: urg04lx
generator:
  size: [10.0, 10.0]
  boxes: [3, 6]
  box_size: [0.3, 1.5]
  walls: [0, 2]
  wall_length: [1.0, 4.0]
  circles: [0, 3]
  circle_radius: [0.15, 0.5]
  goal_distance: [2.0, 8.0]
  clearance: 0.3
  pedestrians: [0, 0]
