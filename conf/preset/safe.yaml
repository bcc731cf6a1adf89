# @package _global_
# The paper's procedure (preset=paper: Algorithm 1 and Table 2, one vehicle, |D| == B, one update
# per step, every terminal state done) with the set of departures that met both 2D goals (90%
# success, 90% of the successes safe) on static2d; dynamic2d: 88.7% safe, both goals met with
# scenario.sensing.obstacle_velocity=true scenario.reward.zeta_ou=0.6 added (six seeds), a pair that
# costs static2d its success goal (docs/configuration.md, "Presets"; docs/results.md, "`preset=safe`:
# the recipe as one setting").
# NOT THE PAPER'S. Four changes of the method and one of the layouts:
#   - the second obstacle in the state and a memory of the static obstacles seen in the episode
#     (3 / 5 more state entries, Eq. (24) extended);
#   - Eq. (27)'s weights: no cost for a detected obstacle (zeta_os = 0) and thirty times the
#     paper's cost for a step in an unsafe area (zeta_ou = 0.3 instead of 0.01);
#   - every layout's target disc outside every unsafe area (target_clearance = rho_c + rho_s = 4 m,
#     the task's open point; the default 1 m lets part of the disc lie in one).
# `preset=paper` (the default) is the paper's method exactly.
defaults:
  - paper
  - _self_

preset: safe
scenario:
  sensing:
    second_obstacle: true
    obstacle_memory: true
  reward:
    zeta_os: 0.0
    zeta_ou: 0.3
  layout:
    target_clearance: 4.0
