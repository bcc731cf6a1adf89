# @package scenario.disturbance
# Everything at once and strong: a 1 m/s drifting current with a vortex, forces, a two-step delay,
# a 30% input, a lag, a poor sonar and navigation, turning obstacles. Beyond what `randomised` trains on.
current:
  speed: [1.0, 1.0]
  gauss_markov_time: 30.0
  speed_std: 0.1
  direction_std: 0.3
  field: vortex
  vortex_circulation: [50.0, 50.0]   # m^2/s: 0.50 m/s at the 10 m core radius (Lamb-Oseen; at most 0.51 m/s, 11.2 m out)
force:
  amplitude: ${by_dim:${scenario.dim},[10.0,10.0,4.0],[10.0,10.0,10.0,4.0,4.0]}
  noise_std: ${by_dim:${scenario.dim},[2.0,2.0,1.0],[2.0,2.0,2.0,1.0,1.0]}
actuator:
  delay_steps: [2, 2]
  weak_input: [0.3, 0.3]
  lag_time: [0.5, 0.5]
sensors:
  range_noise_std: [0.5, 0.5]
  bearing_noise_std: [0.1, 0.1]
  miss_probability: [0.1, 0.1]
  false_probability: [0.02, 0.02]
  range_scale: [0.6, 0.6]
  position_noise_std: [0.5, 0.5]
  heading_noise_std: [0.05, 0.05]
obstacles:
  turn_rate_std: 0.1
