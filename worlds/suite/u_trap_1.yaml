# Trap world 'u_trap', seed 1: made by tools/build_suite.py (cae_explore.sim.traps).
name: u_trap_1
laser: urg04lx
start: [5.585, -2.898, -1.5708]
goal: [6.035, -10.078]
walls:
- - [0, 0]
  - [0.0, -17.56]
  - [12.23, -17.56]
  - [12.23, 0.0]
  - [0, 0]
- - [7.435, -4.648]
  - [7.435, -8.078]
  - [3.735, -8.078]
  - [3.735, -4.648]
