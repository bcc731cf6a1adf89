# 2D, unknown static and two moving obstacles (paper Sec. 4.2, Figs. 10, 12).
name: dynamic2d
dim: 2
max_steps: 100
layout:
  num_static: 3
  num_moving: 2
