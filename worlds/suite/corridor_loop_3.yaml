# Trap world 'corridor_loop', seed 3: made by tools/build_suite.py (cae_explore.sim.traps).
name: corridor_loop_3
laser: urg04lx
start: [1.2, 6.38, -1.5708]
goal: [11.42, 6.38]
walls:
- - [0, 0]
  - [12.62, 0.0]
  - [12.62, 9.28]
  - [0.0, 9.28]
  - [0, 0]
- - [2.4, 2.4]
  - [10.22, 2.4]
  - [10.22, 6.88]
  - [2.4, 6.88]
  - [2.4, 2.4]
- - [4.76, 6.88]
  - [4.76, 9.28]
