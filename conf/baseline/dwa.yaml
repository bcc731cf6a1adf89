# policy=dwa: the dynamic-window planner's gains (etsac/baselines/dwa.py, DWAGains; docs/evaluation.md, "Baselines").
# Tuned on the training generator (experiments/tune/planners.py; docs/evaluation.md, "Tuning"): the gains
# that search varied are its best trial's, rounded; the others are the dataclass defaults.
speeds: 5
yaw_rates: 11
pitch_rates: 3
min_speed: 0.0
max_speed: 2.83
horizon: 4.05
rollout_steps: 6
heading_weight: 1.07
clearance_weight: 2.86
speed_weight: 1.48
progress_weight: 2.55
clearance_cap: 5.13
safety_margin: 1.13
pitch_limit: 0.6
motion_gain: 1.0
min_obstacle_speed: 0.2
max_obstacle_speed: 2.0
