# 3D, unknown static and two moving obstacles (paper Sec. 4.2, Figs. 11, 13).
name: dynamic3d
dim: 3
max_steps: 125
layout:
  num_static: 4
  num_moving: 2
