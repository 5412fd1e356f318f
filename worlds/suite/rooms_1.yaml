# A start/goal pair on the Stage simulator's six rooms off a corridor (rtv/Stage);
# map simple_rooms.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: rooms_1
laser: urg04lx
start: [14.2, 13.34, -0.377]
goal: [16.21, 2.51]
map:
  image: simple_rooms.pgm
  resolution: 0.05
  origin: [0.0, 0.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
