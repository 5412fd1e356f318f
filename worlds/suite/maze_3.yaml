# Trap world 'maze', seed 3: made by tools/build_suite.py (cae_explore.sim.traps).
name: maze_3
laser: urg04lx
start: [1.07, 1.0, 1.5708]
goal: [9.63, 6.71]
walls:
- - [0, 0]
  - [10.7, 0.0]
  - [10.7, 8.82]
  - [0.0, 8.82]
  - [0, 0]
- - [2.14, 0.0]
  - [2.14, 7.27]
- - [4.28, 1.55]
  - [4.28, 8.82]
- - [6.42, 0.0]
  - [6.42, 7.27]
- - [8.56, 1.55]
  - [8.56, 8.82]
