# @package _global_
# The paper's procedure (preset=paper: Algorithm 1 and Table 2, one vehicle, |D| == B, one update
# per step, every terminal state done) with the set of departures measured to meet both 2D goals
# (90% success, 90% of the successes safe): five on every scenario, two more where obstacles move.
# What it reaches: docs/results.md, "`preset=safe`"; each setting: docs/configuration.md, "Presets".
# NOT THE PAPER'S. Changes of the method and one of the layouts:
#   - the second obstacle in the state and a memory of the static obstacles seen in the episode
#     (3 / 5 more state entries, Eq. (24) extended);
#   - Eq. (27)'s weights: no cost for a detected obstacle (zeta_os = 0) and thirty times the
#     paper's cost for a step in an unsafe area (zeta_ou = 0.3 instead of 0.01);
#   - every layout's target disc outside every unsafe area (target_clearance = rho_c + rho_s = 4 m,
#     the task's open point; the default 1 m lets part of the disc lie in one);
#   - with moving obstacles (scenario.layout.num_moving > 0: dynamic2d, dynamic3d) also the nearest
#     obstacle's velocity in the state (2 / 3 more entries) and sixty times the paper's
#     unsafe-area cost (zeta_ou = 0.6).
# `preset=paper` (the default) is the paper's method exactly. An override still wins over the preset.
defaults:
  - paper
  - _self_

preset: safe
scenario:
  sensing:
    second_obstacle: true
    obstacle_memory: true
    obstacle_velocity: ${by_motion:${scenario.layout.num_moving},false,true}
  reward:
    zeta_os: 0.0
    zeta_ou: ${by_motion:${scenario.layout.num_moving},0.3,0.6}
  layout:
    target_clearance: 4.0
