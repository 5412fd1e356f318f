# A start/goal pair on the Stage simulator's Autonomy Lab office floor (rtv/Stage);
# map autolab.yaml copied from the workplace's shared maps. Made by tools/build_suite.py.
name: autolab_0
laser: urg04lx
start: [11.82, 5.62, -2.703]
goal: [6.89, 17.65]
map:
  image: autolab.pgm
  resolution: 0.025
  origin: [0.0, 0.0, 0.0]
  negate: 0
  occupied_thresh: 0.65
  free_thresh: 0.196
  unknown_is_occupied: true
