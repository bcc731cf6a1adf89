# 3D, unknown static obstacles (paper Sec. 4.1, Figs. 8-9).
name: static3d
dim: 3
max_steps: 125
layout:
  num_static: 8
  num_moving: 0
