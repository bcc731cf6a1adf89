# 2D, unknown static obstacles (paper Sec. 4.1, Figs. 6-7). Fields: etsac/sim/config/scenario.py.
name: static2d
dim: 2
max_steps: 100
layout:
  num_static: 6
  num_moving: 0
