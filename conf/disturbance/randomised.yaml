# @package scenario.disturbance
# Domain randomisation for training: every magnitude drawn per episode and vehicle.
current:
  speed: [0.0, 0.75]            # m/s, direction uniform
  gauss_markov_time: 60.0       # s: speed and direction drift slowly within an episode
  speed_std: 0.05               # m/s
  direction_std: 0.2            # rad
force:
  amplitude: ${by_dim:${scenario.dim},[5.0,5.0,2.0],[5.0,5.0,5.0,2.0,2.0]}   # N, N*m per DOF of Eq. (3)
  amplitude_scale: [0.0, 1.0]
  noise_std: ${by_dim:${scenario.dim},[1.0,1.0,0.5],[1.0,1.0,1.0,0.5,0.5]}
actuator:
  delay_steps: [0, 1]
  weak_input: [0.4, 1.0]
  tau_max_scale: [0.8, 1.0]
  lag_time: [0.0, 0.3]          # s
sensors:
  range_noise_std: [0.0, 0.5]   # m, per episode
  bearing_noise_std: [0.0, 0.05]  # rad
  miss_probability: [0.0, 0.1]  # per step
  false_probability: [0.0, 0.02]
  range_scale: [0.7, 1.0]       # factor on rho_max
  position_noise_std: [0.0, 0.3]  # m
  heading_noise_std: [0.0, 0.03]  # rad
obstacles:
  turn_rate_std: 0.05           # rad/sqrt(s)
