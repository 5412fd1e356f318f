# Trap world 'corridor_loop', seed 0: made by tools/build_suite.py (cae_explore.sim.traps).
name: corridor_loop_0
laser: urg04lx
start: [1.11, 6.23, -1.5708]
goal: [11.4, 6.23]
walls:
- - [0, 0]
  - [12.51, 0.0]
  - [12.51, 8.95]
  - [0.0, 8.95]
  - [0, 0]
- - [2.22, 2.22]
  - [10.29, 2.22]
  - [10.29, 6.73]
  - [2.22, 6.73]
  - [2.22, 2.22]
- - [6.67, 6.73]
  - [6.67, 8.95]
