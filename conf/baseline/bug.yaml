# policy=bug: the Bug2 planner's gains (etsac/baselines/bug.py, BugGains; docs/evaluation.md, "Baselines").
# Tuned on the training generator (experiments/tune/planners.py; docs/evaluation.md, "Tuning"): the gains
# that search varied are its best trial's, rounded; the others are the dataclass defaults.
side: right
block_distance: 2.61
ahead_angle: 0.57
follow_distance: 3.04
distance_gain: 0.69
max_correction: 0.89
lost_turn: 1.0
mline_tolerance: 2.49
leave_margin: 0.9
min_follow_steps: 4
yaw_gain: 2.0
cruise_speed: 2.43
slow_distance: 2.63
min_speed_fraction: 0.2
