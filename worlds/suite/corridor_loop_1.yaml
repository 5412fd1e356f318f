# Trap world 'corridor_loop', seed 1: made by tools/build_suite.py (cae_explore.sim.traps).
name: corridor_loop_1
laser: urg04lx
start: [7.32, -0.905, 3.1416]
goal: [7.32, -12.615]
walls:
- - [0, 0]
  - [0.0, -13.52]
  - [9.63, -13.52]
  - [9.63, 0.0]
  - [0, 0]
- - [1.81, -1.81]
  - [1.81, -11.71]
  - [7.82, -11.71]
  - [7.82, -1.81]
  - [1.81, -1.81]
- - [7.82, -6.37]
  - [9.63, -6.37]
