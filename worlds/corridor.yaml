# The paper's first site (Fig. 10): a narrow indoor corridor, goal about 45 m away.
# Main corridor 2 m wide along y = 0 from x = -1 to 40 m, blocked at x = 40; side branches
# N1 (x 7-9), S1 (x 14-16) and S2 (x 30-32) are dead ends, a room opens at x 23-25, and the
# bypass (x 35-37 north, y 4-6 east, x 43-45 south) leads to the goal at (46, 0).
# Built by tools/build_worlds.py.
name: corridor
description: Long narrow corridor with side branches and dead ends; the straight way is blocked at x =
  40 m and the goal is reached by a bypass to the north.
laser: urg04lx
start: [0.0, 0.0, 0.0]
goal: [46.0, 0.0]
walls:
- - [-1, -1]
  - [-1, 1]
- - [-1, 1]
  - [7, 1]
- - [9, 1]
  - [23, 1]
- - [25, 1]
  - [35, 1]
- - [7, 1]
  - [7, 5]
  - [9, 5]
  - [9, 1]
- - [23, 1]
  - [23, 2]
  - [21, 2]
  - [21, 6]
  - [27, 6]
  - [27, 2]
  - [25, 2]
  - [25, 1]
- - [35, 1]
  - [35, 6]
  - [45, 6]
  - [45, 1]
  - [47, 1]
  - [47, -1]
  - [40, -1]
- - [37, 1]
  - [37, 4]
  - [43, 4]
  - [43, 1]
  - [37, 1]
- - [-1, -1]
  - [14, -1]
- - [16, -1]
  - [30, -1]
- - [32, -1]
  - [40, -1]
- - [14, -1]
  - [14, -7]
  - [16, -7]
  - [16, -1]
- - [30, -1]
  - [30, -4]
  - [32, -4]
  - [32, -1]
- - [40, -1]
  - [40, 1]
boxes:
- center: [12.0, 0.75]
  size: [0.6, 0.4]
  yaw: 0.0
- center: [27.5, -0.7]
  size: [0.5, 0.5]
  yaw: 0.0
circles:
- center: [19.0, -0.75]
  radius: 0.2
pedestrians:
- waypoints:
  - [4.0, 0.4]
  - [33.0, 0.4]
  mode: pingpong
  speed: 0.9
- waypoints:
  - [36.0, 5.0]
  - [44.0, 5.0]
  mode: pingpong
  speed: 0.7
