# @package _global_
# etsac's harder benchmark: every obstacle is drawn near the start-target segment, so the straight
# line to the target is always blocked; a 0.2 s control period and 200 (2D) / 250 (3D) steps.
# What each preset reaches on it: docs/results.md, "The corridor benchmark".
task: corridor
scenario:
  layout:
    placement: corridor
  integration:
    control_period: 0.2
  max_steps: ${by_dim:${scenario.dim},200,250}
