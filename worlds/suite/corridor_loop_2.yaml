# Trap world 'corridor_loop', seed 2: made by tools/build_suite.py (cae_explore.sim.traps).
name: corridor_loop_2
laser: urg04lx
start: [-1.115, -8.24, 1.5708]
goal: [-11.035, -8.24]
walls:
- - [0, 0]
  - [-12.15, 0.0]
  - [-12.15, -10.97]
  - [0.0, -10.97]
  - [0, 0]
- - [-2.23, -2.23]
  - [-9.92, -2.23]
  - [-9.92, -8.74]
  - [-2.23, -8.74]
  - [-2.23, -2.23]
- - [-4.26, -8.74]
  - [-4.26, -10.97]
