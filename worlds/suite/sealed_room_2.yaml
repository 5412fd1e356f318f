# Trap world 'sealed_room', seed 2: made by tools/build_suite.py (cae_explore.sim.traps).
name: sealed_room_2
laser: urg04lx
start: [-1.0, -5.445, 3.1416]
goal: [-10.259, -6.861]
walls:
- - [0, 0]
  - [-14.45, 0.0]
  - [-14.45, -10.89]
  - [0.0, -10.89]
  - [0, 0]
- - [-9.269, -5.871]
  - [-11.249, -5.871]
  - [-11.249, -7.851]
  - [-9.269, -7.851]
  - [-9.269, -5.871]
boxes:
- center: [-3.91, -5.96]
  size: [1.4, 0.64]
  yaw: 0.0
