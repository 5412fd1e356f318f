# A start/goal pair on the Stage simulator's six rooms off a corridor (rtv/Stage);
# map simple_rooms.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: rooms_2
laser: urg04lx
start: [2.82, 5.28, -2.26]
goal: [17.67, 10.92]
map:
  image: simple_rooms.pgm
  resolution: 0.05
  origin: [0.0, 0.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
