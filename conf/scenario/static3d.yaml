# 3D, unknown static obstacles (paper Sec. 4.1, Figs. 8-9).
name: static3d
dim: 3
max_steps: 125
layout:
  num_static: 8
  num_moving: 0
sensing:
  beams:  # offered beside the state, never in it (docs/environment.md, "the sonar's beam range sensor")
    enabled: false  # true: computed at every step and reset (policies that need them turn them on)
    count: 7  # azimuths x elevations: a 7 x 7 grid, 20 deg apart, straight ahead included
    fov_deg: 120.0
    elevation_count: 7
    elevation_fov_deg: 120.0
    walls: true  # the mission area's boundary is seen as a surface
