# 2D, unknown static and two moving obstacles (paper Sec. 4.2, Figs. 10, 12).
name: dynamic2d
dim: 2
max_steps: 100
# The reward r of Eq. (32): the weights of Eq. (27)-(30) and the terminal rewards r_f of Eq. (31)
# (Table 2; the same in every scenario file, path_resolution aside: 1 m in 2D, 2 m in 3D). etsac/sim/config/scenario.py:RewardConfig takes its
# Python defaults from static2d.yaml's block.
reward:
  zeta_os: 0.02  # Eq. (27)-(28): the weight of r_o while an obstacle is detected
  zeta_ou: 0.01  # Eq. (27): added to it in an unsafe area (E_r = 1)
  zeta_b: 0.01  # Eq. (29): the weight of r_b, the target's distance and bearing
  zeta_e: 0.01  # Eq. (30): the weight of r_e, the cost of the thrust
  r_running: 0.001  # Eq. (31), A = [0, 0]
  r_timeout: -1.0  # Eq. (31), A = [0, 1]: the step limit
  r_failure: -1.0  # Eq. (31), A = [1, 0]: a collision or leaving the area
  r_success: 1.0  # Eq. (31), A = [1, 1]: the target reached
  progress_weight: 0.0  # not in the paper (0 keeps Eq. (32) exact): r_p per metre of progress towards the target
  progress_distance: straight  # not in the paper: path measures r_p's metres along the shortest way round the static obstacles
  path_resolution: 1.0  # m, the cell side of that way's grid (progress_distance=path)
  progress_credit: change  # not in the paper: record pays only metres beyond the episode's best distance so far
  # not in the paper (paper keeps Eq. (27)-(28)): r_o from the clearance alone, without the event trigger
  obstacle_term: paper  # clearance: r_o = -zeta_clearance * clip((rho_c + rho_s - clearance) / rho_s, 0, 1)
  zeta_clearance: 0.1  # the clearance term's cost of a step at the collision radius (obstacle_term=clearance)
layout:
  num_static: 3
  num_moving: 2
sensing:
  beams:  # offered beside the state, never in it (docs/environment.md, "the sonar's beam range sensor")
    enabled: false  # true: computed at every step and reset (policies that need them turn them on)
    count: 32  # a fan all round, 11.25 deg apart, straight ahead included
    fov_deg: 360.0
    walls: true  # the mission area's boundary is seen as a surface
