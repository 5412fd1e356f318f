# A 40 m x 20 m office floor (8 rooms each side of a 3 m corridor, furniture) drawn
# as a map_server map at 0.04 m/px by tools/build_worlds.py. A bare map: give the
# start and goal as arguments, e.g. start (2, 10, 0).
image: office_map.png
resolution: 0.04
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
