# @package scenario.disturbance
# An imperfect sonar and navigation: 0.3 m range noise, 3 deg bearing noise, 5% missed and 1% false
# detections per step, a detection range of 70-100% of rho_max per episode, 0.3 m position and 2 deg
# heading noise. The reward and the terminal rules keep the truth; only the state is sensed.
sensors:
  range_noise_std: [0.3, 0.3]        # m
  bearing_noise_std: [0.05, 0.05]    # rad
  miss_probability: [0.05, 0.05]     # per step
  false_probability: [0.01, 0.01]    # per step
  range_scale: [0.7, 1.0]            # factor on rho_max, per episode
  position_noise_std: [0.3, 0.3]     # m, per axis
  heading_noise_std: [0.035, 0.035]  # rad
