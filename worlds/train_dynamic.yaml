# Transfer-learning worlds: the pretraining arena plus 2-4 wandering pedestrians that react
# to the robot (0.5-1.5 m/s) and 0-2 that ignore it and walk across or head-on along its way
# (0.5-1.2 m/s). Built by tools/build_worlds.py.
name: train_dynamic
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
  pedestrians: [2, 4]
  crossers: [0, 2]
