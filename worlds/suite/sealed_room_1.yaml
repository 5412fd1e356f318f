# Trap world 'sealed_room', seed 1: made by tools/build_suite.py (cae_explore.sim.traps).
name: sealed_room_1
laser: urg04lx
start: [1.0, 4.87, 0.0]
goal: [9.711, 5.552]
walls:
- - [0, 0]
  - [15.92, 0.0]
  - [15.92, 9.74]
  - [0.0, 9.74]
  - [0, 0]
- - [8.726, 4.567]
  - [10.696, 4.567]
  - [10.696, 6.537]
  - [8.726, 6.537]
  - [8.726, 4.567]
boxes:
- center: [6.47, 4.52]
  size: [1.02, 1.25]
  yaw: 0.0
