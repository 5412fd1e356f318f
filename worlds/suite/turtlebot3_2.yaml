# A start/goal pair on TurtleBot3's standard world as mapped by SLAM (ROBOTIS turtlebot3, map_saver output);
# map turtlebot3_world.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: turtlebot3_2
laser: urg04lx
start: [0.83, 1.65, -0.369]
goal: [0.58, -2.04]
map:
  image: turtlebot3_world.pgm
  resolution: 0.05
  origin: [-10.0, -10.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
