# Avoidance-focused transfer worlds: the arena with fewer obstacles (0-3 boxes, 0-1 walls,
# 0-2 pillars), goals 4-8 m away, 1-3 people who ignore the robot and cross its way or come
# at it head-on (half of them), 0-2 who react to it. Built by tools/build_worlds.py.
name: train_avoid
laser: urg04lx
generator:
  size: [10.0, 10.0]
  boxes: [0, 3]
  box_size: [0.3, 1.5]
  walls: [0, 1]
  wall_length: [1.0, 4.0]
  circles: [0, 2]
  circle_radius: [0.15, 0.5]
  goal_distance: [4.0, 8.0]
  clearance: 0.3
  pedestrians: [0, 2]
  crossers: [1, 3]
  head_on_probability: 0.5
