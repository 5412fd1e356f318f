# Trap world 'sealed_room', seed 0: made by tools/build_suite.py (cae_explore.sim.traps).
name: sealed_room_0
laser: urg04lx
start: [-5.025, 1.0, 1.5708]
goal: [-5.327, 9.62]
walls:
- - [0, 0]
  - [0.0, 15.77]
  - [-10.05, 15.77]
  - [-10.05, 0.0]
  - [0, 0]
- - [-3.841, 8.135]
  - [-3.841, 11.105]
  - [-6.812, 11.105]
  - [-6.812, 8.135]
  - [-3.841, 8.135]
boxes:
- center: [-2.73, 5.93]
  size: [1.04, 1.37]
  yaw: 0.0
