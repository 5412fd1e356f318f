# A start/goal pair on TurtleBot3's standard world as mapped by SLAM (ROBOTIS turtlebot3, map_saver output);
# map turtlebot3_world.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: turtlebot3_0
laser: urg04lx
start: [-0.49, 1.59, 2.03]
goal: [-0.99, -1.67]
map:
  image: turtlebot3_world.pgm
  resolution: 0.05
  origin: [-10.0, -10.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
