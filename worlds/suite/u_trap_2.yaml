# Trap world 'u_trap', seed 2: made by tools/build_suite.py (cae_explore.sim.traps).
name: u_trap_2
laser: urg04lx
start: [-5.455, 3.427, 1.5708]
goal: [-5.415, 10.367]
walls:
- - [0, 0]
  - [0.0, 14.32]
  - [-11.61, 14.32]
  - [-11.61, 0.0]
  - [0, 0]
- - [-7.155, 4.367]
  - [-7.155, 6.587]
  - [-3.755, 6.587]
  - [-3.755, 4.367]
