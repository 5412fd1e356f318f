# A start/goal pair on the Stage simulator's cave floor plan (rtv/Stage);
# map stage_cave.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: cave_0
laser: urg04lx
start: [-3.6, 5.55, 3.132]
goal: [2.48, -1.58]
map:
  image: stage_cave.png
  resolution: 0.032
  origin: [-8.0, -8.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
