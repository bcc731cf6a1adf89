# policy=bug: the Bug2 planner's gains (etsac/baselines/bug.py, BugGains; docs/evaluation.md, "Baselines").
# Tuned on random static2d layouts of the training generator (experiments/tune/planners.py).
side: right
block_distance: 4.0
ahead_angle: 0.5
follow_distance: 2.5
distance_gain: 0.5
max_correction: 0.8
lost_turn: 1.0
mline_tolerance: 1.0
leave_margin: 1.0
min_follow_steps: 4
yaw_gain: 2.0
cruise_speed: 2.0
slow_distance: 3.0
min_speed_fraction: 0.2
