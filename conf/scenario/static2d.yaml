# 2D, unknown static obstacles (paper Sec. 4.1, Figs. 6-7). Fields: etsac/sim/config/scenario.py.
name: static2d
dim: 2
max_steps: 100
layout:
  num_static: 6
  num_moving: 0
sensing:
  beams:  # offered beside the state, never in it (docs/environment.md, "the sonar's beam range sensor")
    enabled: false  # true: computed at every step and reset (policies that need them turn them on)
    count: 32  # a fan all round, 11.25 deg apart, straight ahead included
    fov_deg: 360.0
    walls: true  # the mission area's boundary is seen as a surface
