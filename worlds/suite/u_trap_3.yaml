# Trap world 'u_trap', seed 3: made by tools/build_suite.py (cae_explore.sim.traps).
name: u_trap_3
laser: urg04lx
start: [7.1, -4.778, -1.5708]
goal: [6.23, -14.878]
walls:
- - [0, 0]
  - [0.0, -17.58]
  - [13.44, -17.58]
  - [13.44, 0.0]
  - [0, 0]
- - [8.59, -5.958]
  - [8.59, -8.438]
  - [5.61, -8.438]
  - [5.61, -5.958]
