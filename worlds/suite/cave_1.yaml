# A start/goal pair on the Stage simulator's cave floor plan (rtv/Stage);
# map stage_cave.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: cave_1
laser: urg04lx
start: [2.92, 3.44, -0.352]
goal: [-7.77, 2.34]
map:
  image: stage_cave.png
  resolution: 0.032
  origin: [-8.0, -8.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
