# policy=dwa: the dynamic-window planner's gains (etsac/baselines/dwa.py, DWAGains; docs/evaluation.md, "Baselines").
# Tuned on random static2d layouts of the training generator (experiments/tune/planners.py).
speeds: 5
yaw_rates: 11
pitch_rates: 3
min_speed: 0.0
max_speed: 2.0
horizon: 3.0
rollout_steps: 6
heading_weight: 0.3
clearance_weight: 1.0
speed_weight: 0.3
progress_weight: 1.0
clearance_cap: 3.0
safety_margin: 1.0
pitch_limit: 0.6
motion_gain: 1.0
min_obstacle_speed: 0.2
max_obstacle_speed: 2.0
