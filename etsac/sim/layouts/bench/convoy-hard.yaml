layouts:
  - name: convoy-hard-000
    dim: 2
    family: convoy
    tier: hard
    step_limit: 62
    start: {position: [33.814, 9.046], heading: 1.2}
    target: {center: [33.814, 41.298], radius: 2.0}
    obstacles:
      - {center: [30.205, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.384, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.564, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.743, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.923, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.102, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.282, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.461, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.641, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.82, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [43.205, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.602, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.119], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[33.814, 9.046], [33.814, 41.298]], planned_length: 32.252, driven_length: 30.7346, optimal_time: 10.2449, step_limit: 62, oracle_steps: 48, min_clearance: 1.5551, buffer: 1.0}
    metrics: {closest_obstacle: 1.6183, average_visibility: 6.8688, dispersion: 0.5802, characteristic_dimension: 8.6258, tortuosity: 1.0, score: 0.3117}
  - name: convoy-hard-001
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [7.569, 42.119], heading: -2.018}
    target: {center: [7.569, 8.987], radius: 2.0}
    obstacles:
      - {center: [16.338, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.217, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.095, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.973, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.852, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.73, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.608, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.487, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.365, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.243, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.122, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.338, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 27.159], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[7.569, 42.119], [7.569, 8.987]], planned_length: 33.132, driven_length: 32.2024, optimal_time: 10.7341, step_limit: 65, oracle_steps: 33, min_clearance: 3.144, buffer: 1.0}
    metrics: {closest_obstacle: 3.2319, average_visibility: 6.9146, dispersion: 0.7761, characteristic_dimension: 10.0046, tortuosity: 1.0, score: 0.2315}
  - name: convoy-hard-002
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [5.519, 9.19], heading: -0.163}
    target: {center: [41.391, 9.19], radius: 2.0}
    obstacles:
      - {center: [23.993, 16.182], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 19.074], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 21.967], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 24.859], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 27.752], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 30.645], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 33.537], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 36.43], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 39.322], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 42.215], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 45.107], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 2.182], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.993, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.519, 9.19], [41.391, 9.19]], planned_length: 35.872, driven_length: 34.4731, optimal_time: 11.491, step_limit: 69, oracle_steps: 35, min_clearance: 4.8911, buffer: 1.0}
    metrics: {closest_obstacle: 4.9924, average_visibility: 6.9511, dispersion: 0.9103, characteristic_dimension: 10.0031, tortuosity: 1.0, score: 0.1698}
  - name: convoy-hard-003
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [43.264, 22.67], heading: 2.847}
    target: {center: [8.202, 22.67], radius: 2.0}
    obstacles:
      - {center: [23.433, 14.364], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 11.891], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 9.418], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 6.946], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 4.473], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 28.364], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 31.169], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 33.974], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 36.779], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 39.585], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 42.39], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 45.195], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.433, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.264, 22.67], [8.202, 22.67]], planned_length: 35.062, driven_length: 33.3753, optimal_time: 11.1251, step_limit: 67, oracle_steps: 34, min_clearance: 3.5162, buffer: 1.0}
    metrics: {closest_obstacle: 3.694, average_visibility: 6.9353, dispersion: 0.9577, characteristic_dimension: 10.0002, tortuosity: 1.0, score: 0.2187}
  - name: convoy-hard-004
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [10.331, 40.116], heading: 0.453}
    target: {center: [44.435, 40.116], radius: 2.0}
    obstacles:
      - {center: [29.878, 47.132], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 33.132], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 30.302], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 27.472], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 24.642], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 21.812], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 18.981], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 16.151], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 13.321], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 10.491], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 7.66], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 4.83], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.878, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[10.331, 40.116], [44.435, 40.116]], planned_length: 34.104, driven_length: 33.1927, optimal_time: 11.0642, step_limit: 67, oracle_steps: 34, min_clearance: 4.8354, buffer: 1.0}
    metrics: {closest_obstacle: 4.9841, average_visibility: 6.9491, dispersion: 0.9855, characteristic_dimension: 10.0006, tortuosity: 1.0, score: 0.1721}
  - name: convoy-hard-005
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [11.403, 8.461], heading: 0.02}
    target: {center: [44.305, 8.461], radius: 2.0}
    obstacles:
      - {center: [25.875, 14.163], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 16.983], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 19.803], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 22.622], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 25.442], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 28.262], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 31.082], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 33.901], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 36.721], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 39.541], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 42.361], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 45.18], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 2.163], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.875, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[11.403, 8.461], [44.305, 8.461]], planned_length: 32.902, driven_length: 31.4955, optimal_time: 10.4985, step_limit: 63, oracle_steps: 32, min_clearance: 3.7308, buffer: 1.0}
    metrics: {closest_obstacle: 3.7028, average_visibility: 6.8997, dispersion: 1.2632, characteristic_dimension: 8.0046, tortuosity: 1.0, score: 0.2634}
  - name: convoy-hard-006
    dim: 2
    family: convoy
    tier: hard
    step_limit: 61
    start: {position: [38.633, 14.681], heading: -2.996}
    target: {center: [7.174, 14.681], radius: 2.0}
    obstacles:
      - {center: [23.496, 9.434], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 6.956], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 4.478], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 23.434], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 26.163], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 28.893], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 31.623], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 34.352], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 37.082], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 39.811], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 42.541], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 45.27], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.496, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[38.633, 14.681], [7.174, 14.681]], planned_length: 31.459, driven_length: 30.4813, optimal_time: 10.1604, step_limit: 61, oracle_steps: 31, min_clearance: 3.2965, buffer: 1.0}
    metrics: {closest_obstacle: 3.2473, average_visibility: 6.9119, dispersion: 0.8189, characteristic_dimension: 10.0014, tortuosity: 1.0, score: 0.2322}
  - name: convoy-hard-007
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [44.893, 6.506], heading: -3.123}
    target: {center: [10.195, 6.506], radius: 2.0}
    obstacles:
      - {center: [25.496, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 12.506], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 15.464], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 18.422], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 21.38], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 24.337], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 27.295], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 30.253], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 33.211], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 36.169], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 39.127], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 42.084], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 45.042], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.496, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[44.893, 6.506], [10.195, 6.506]], planned_length: 34.698, driven_length: 33.4955, optimal_time: 11.1652, step_limit: 67, oracle_steps: 34, min_clearance: 2.5061, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.8179, dispersion: 2.9429, characteristic_dimension: 6.5093, tortuosity: 1.0, score: 0.3784}
  - name: convoy-hard-008
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [5.201, 40.219], heading: -0.379}
    target: {center: [39.904, 40.219], radius: 2.0}
    obstacles:
      - {center: [23.916, 47.59], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 35.59], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 32.791], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 29.992], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 27.193], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 24.394], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 21.594], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 18.795], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 15.996], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 13.197], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 10.398], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 7.598], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 4.799], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.201, 40.219], [39.904, 40.219]], planned_length: 34.703, driven_length: 33.2857, optimal_time: 11.0952, step_limit: 67, oracle_steps: 34, min_clearance: 2.4749, buffer: 1.0}
    metrics: {closest_obstacle: 2.6367, average_visibility: 6.8869, dispersion: 1.0571, characteristic_dimension: 8.0356, tortuosity: 1.0, score: 0.2968}
  - name: convoy-hard-009
    dim: 2
    family: convoy
    tier: hard
    step_limit: 61
    start: {position: [29.898, 11.884], heading: 1.377}
    target: {center: [29.898, 43.422], radius: 2.0}
    obstacles:
      - {center: [20.783, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.1, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.417, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [12.733, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.05, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.367, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.683, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [34.783, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.427, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [40.07, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.713, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.357, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 30.914], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[29.898, 11.884], [29.898, 43.422]], planned_length: 31.538, driven_length: 30.4552, optimal_time: 10.1517, step_limit: 61, oracle_steps: 31, min_clearance: 2.7421, buffer: 1.0}
    metrics: {closest_obstacle: 2.8854, average_visibility: 6.8956, dispersion: 0.7656, characteristic_dimension: 9.886, tortuosity: 1.0, score: 0.2465}
  - name: convoy-hard-010
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [30.743, 42.624], heading: -1.377}
    target: {center: [30.743, 9.5], radius: 2.0}
    obstacles:
      - {center: [38.022, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [40.517, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [43.011, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.506, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.022, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.269, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.517, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.764, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.011, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.258, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.506, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.753, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 23.809], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[30.743, 42.624], [30.743, 9.5]], planned_length: 33.124, driven_length: 31.4556, optimal_time: 10.4852, step_limit: 63, oracle_steps: 32, min_clearance: 4.8611, buffer: 1.0}
    metrics: {closest_obstacle: 4.7214, average_visibility: 6.9505, dispersion: 1.0299, characteristic_dimension: 10.0028, tortuosity: 1.0, score: 0.1827}
  - name: convoy-hard-011
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [37.791, 8.998], heading: -2.881}
    target: {center: [6.703, 8.998], radius: 2.0}
    obstacles:
      - {center: [19.834, 2.292], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 14.292], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 17.101], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 19.91], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 22.719], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 25.528], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 28.337], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 31.146], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 33.955], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 36.764], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 39.573], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 42.382], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 45.191], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.834, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[37.791, 8.998], [6.703, 8.998]], planned_length: 31.088, driven_length: 29.4053, optimal_time: 9.8018, step_limit: 59, oracle_steps: 30, min_clearance: 3.3218, buffer: 1.0}
    metrics: {closest_obstacle: 3.2955, average_visibility: 6.8922, dispersion: 1.254, characteristic_dimension: 8.0077, tortuosity: 1.0, score: 0.2781}
  - name: convoy-hard-012
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [9.855, 8.819], heading: 1.8}
    target: {center: [9.855, 42.685], radius: 2.0}
    obstacles:
      - {center: [2.698, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.698, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.634, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.571, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.508, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.444, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.381, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.317, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.254, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.19, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.127, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.063, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.588], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[9.855, 8.819], [9.855, 42.685]], planned_length: 33.866, driven_length: 32.4314, optimal_time: 10.8105, step_limit: 65, oracle_steps: 33, min_clearance: 3.9647, buffer: 1.0}
    metrics: {closest_obstacle: 3.8432, average_visibility: 6.9256, dispersion: 1.0365, characteristic_dimension: 9.0011, tortuosity: 1.0, score: 0.2337}
  - name: convoy-hard-013
    dim: 2
    family: convoy
    tier: hard
    step_limit: 57
    start: {position: [36.644, 36.721], heading: -1.548}
    target: {center: [36.644, 6.259], radius: 2.0}
    obstacles:
      - {center: [43.798, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.899, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [29.798, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.018, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.238, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.459, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.679, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.899, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.119, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.339, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.56, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.78, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 18.133], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[36.644, 36.721], [36.644, 6.259]], planned_length: 30.462, driven_length: 28.4956, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 4.8589, buffer: 1.0}
    metrics: {closest_obstacle: 4.8466, average_visibility: 6.9466, dispersion: 1.1382, characteristic_dimension: 10.0043, tortuosity: 1.0, score: 0.1809}
  - name: convoy-hard-014
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [11.329, 11.157], heading: 1.739}
    target: {center: [11.329, 44.372], radius: 2.0}
    obstacles:
      - {center: [4.205, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.205, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.184, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.164, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.143, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.123, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.102, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.082, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.061, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.041, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.02, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 31.349], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[11.329, 11.157], [11.329, 44.372]], planned_length: 33.215, driven_length: 31.4705, optimal_time: 10.4902, step_limit: 63, oracle_steps: 32, min_clearance: 4.9896, buffer: 1.0}
    metrics: {closest_obstacle: 4.8763, average_visibility: 6.9483, dispersion: 1.1045, characteristic_dimension: 10.0018, tortuosity: 1.0, score: 0.179}
  - name: convoy-hard-015
    dim: 2
    family: convoy
    tier: hard
    step_limit: 57
    start: {position: [39.536, 10.475], heading: -2.884}
    target: {center: [9.239, 10.475], radius: 2.0}
    obstacles:
      - {center: [23.157, 4.467], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 18.467], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 21.421], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 24.374], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 27.327], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 30.28], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 33.234], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 36.187], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 39.14], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 42.093], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 45.047], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [23.157, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[39.536, 10.475], [9.239, 10.475]], planned_length: 30.297, driven_length: 28.4076, optimal_time: 9.4692, step_limit: 57, oracle_steps: 29, min_clearance: 3.9235, buffer: 1.0}
    metrics: {closest_obstacle: 4.0085, average_visibility: 6.9335, dispersion: 1.1545, characteristic_dimension: 10.0032, tortuosity: 1.0, score: 0.2122}
  - name: convoy-hard-016
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [36.019, 6.668], heading: 1.416}
    target: {center: [36.019, 42.305], radius: 2.0}
    obstacles:
      - {center: [27.345, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.529, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.712, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.896, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.08, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.264, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.448, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.632, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.816, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.345, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.563, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.782, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 23.812], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[36.019, 6.668], [36.019, 42.305]], planned_length: 35.637, driven_length: 34.4773, optimal_time: 11.4924, step_limit: 69, oracle_steps: 35, min_clearance: 3.2639, buffer: 1.0}
    metrics: {closest_obstacle: 3.3263, average_visibility: 6.925, dispersion: 0.7639, characteristic_dimension: 10.0019, tortuosity: 1.0, score: 0.2275}
  - name: convoy-hard-017
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [40.087, 7.557], heading: 1.351}
    target: {center: [40.087, 43.398], radius: 2.0}
    obstacles:
      - {center: [34.081, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.165, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.248, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.332, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.415, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.499, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.582, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.666, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.749, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.833, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.916, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [47.081, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 28.038], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[40.087, 7.557], [40.087, 43.398]], planned_length: 35.841, driven_length: 34.4377, optimal_time: 11.4792, step_limit: 69, oracle_steps: 35, min_clearance: 4.1634, buffer: 1.0}
    metrics: {closest_obstacle: 4.0073, average_visibility: 6.9312, dispersion: 0.9931, characteristic_dimension: 9.0076, tortuosity: 1.0, score: 0.2264}
  - name: convoy-hard-018
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [38.841, 41.381], heading: -1.314}
    target: {center: [38.841, 8.355], radius: 2.0}
    obstacles:
      - {center: [45.69, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.69, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.721, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.752, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.783, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.814, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.845, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.876, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.907, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.938, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.969, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 25.399], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[38.841, 41.381], [38.841, 8.355]], planned_length: 33.026, driven_length: 31.4095, optimal_time: 10.4698, step_limit: 63, oracle_steps: 32, min_clearance: 4.7877, buffer: 1.0}
    metrics: {closest_obstacle: 4.849, average_visibility: 6.9513, dispersion: 1.0149, characteristic_dimension: 10.0002, tortuosity: 1.0, score: 0.1777}
  - name: convoy-hard-019
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [41.416, 20.742], heading: 2.859}
    target: {center: [5.505, 20.742], radius: 2.0}
    obstacles:
      - {center: [20.815, 15.462], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 12.769], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 10.077], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 7.385], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 4.692], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 29.462], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 32.11], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 34.758], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 37.407], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 40.055], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 42.703], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 45.352], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [20.815, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.416, 20.742], [5.505, 20.742]], planned_length: 35.911, driven_length: 34.3861, optimal_time: 11.462, step_limit: 69, oracle_steps: 35, min_clearance: 3.4274, buffer: 1.0}
    metrics: {closest_obstacle: 3.2802, average_visibility: 6.9189, dispersion: 0.8138, characteristic_dimension: 10.0009, tortuosity: 1.0, score: 0.2306}
  - name: convoy-hard-020
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [37.649, 38.507], heading: -2.084}
    target: {center: [37.649, 5.672], radius: 2.0}
    obstacles:
      - {center: [45.028, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.028, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.125, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.222, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [22.319, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [19.417, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.514, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.611, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.708, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.806, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.903, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 22.575], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[37.649, 38.507], [37.649, 5.672]], planned_length: 32.835, driven_length: 31.0766, optimal_time: 10.3589, step_limit: 63, oracle_steps: 32, min_clearance: 4.4412, buffer: 1.0}
    metrics: {closest_obstacle: 4.6212, average_visibility: 6.9452, dispersion: 1.1579, characteristic_dimension: 10.0013, tortuosity: 1.0, score: 0.1897}
  - name: convoy-hard-021
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [44.644, 32.646], heading: -2.618}
    target: {center: [11.367, 32.646], radius: 2.0}
    obstacles:
      - {center: [27.516, 29.041], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 26.337], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 23.633], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 20.929], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 18.225], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 15.52], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 12.816], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 10.112], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 7.408], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 4.704], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 42.041], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 45.02], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [27.516, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[44.644, 32.646], [11.367, 32.646]], planned_length: 33.277, driven_length: 32.2869, optimal_time: 10.7623, step_limit: 65, oracle_steps: 50, min_clearance: 1.6659, buffer: 1.0}
    metrics: {closest_obstacle: 1.6142, average_visibility: 6.8648, dispersion: 0.6815, characteristic_dimension: 8.6216, tortuosity: 1.0, score: 0.3145}
  - name: convoy-hard-022
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [10.798, 8.135], heading: 1.508}
    target: {center: [10.798, 43.694], radius: 2.0}
    obstacles:
      - {center: [2.683, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [14.683, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [17.46, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [20.236, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [23.012, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.789, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.565, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.342, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [34.118, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.894, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.671, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.447, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.224, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[10.798, 8.135], [10.798, 43.694]], planned_length: 35.559, driven_length: 34.3916, optimal_time: 11.4639, step_limit: 69, oracle_steps: 46, min_clearance: 1.8893, buffer: 1.0}
    metrics: {closest_obstacle: 1.8866, average_visibility: 6.8895, dispersion: 0.8333, characteristic_dimension: 8.0061, tortuosity: 1.0, score: 0.3189}
  - name: convoy-hard-023
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [13.462, 44.199], heading: -2.093}
    target: {center: [13.462, 8.437], radius: 2.0}
    obstacles:
      - {center: [21.339, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.301, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.263, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.226, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.188, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.151, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.113, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.075, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.038, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.339, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.669, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 23.462], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[13.462, 44.199], [13.462, 8.437]], planned_length: 35.762, driven_length: 34.0564, optimal_time: 11.3521, step_limit: 69, oracle_steps: 35, min_clearance: 4.007, buffer: 1.0}
    metrics: {closest_obstacle: 4.123, average_visibility: 6.9426, dispersion: 1.0621, characteristic_dimension: 10.0, tortuosity: 1.0, score: 0.2055}
  - name: convoy-hard-024
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [44.176, 37.467], heading: 2.669}
    target: {center: [8.332, 37.467], radius: 2.0}
    obstacles:
      - {center: [24.944, 26.961], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 24.188], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 21.414], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 18.641], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 15.867], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 13.094], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 10.32], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 7.547], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 4.773], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 40.961], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 43.307], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 45.654], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.944, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.176, 37.467], [8.332, 37.467]], planned_length: 35.844, driven_length: 34.0788, optimal_time: 11.3596, step_limit: 69, oracle_steps: 57, min_clearance: 1.5237, buffer: 1.0}
    metrics: {closest_obstacle: 1.4942, average_visibility: 6.8661, dispersion: 0.6345, characteristic_dimension: 8.4943, tortuosity: 1.0, score: 0.3198}
  - name: convoy-hard-025
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [8.419, 13.937], heading: 0.144}
    target: {center: [41.17, 13.937], radius: 2.0}
    obstacles:
      - {center: [28.192, 20.281], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 23.053], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 25.825], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 28.597], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 31.369], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 34.141], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 36.912], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 39.684], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 42.456], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 45.228], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 6.281], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 4.141], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [28.192, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.419, 13.937], [41.17, 13.937]], planned_length: 32.751, driven_length: 31.4824, optimal_time: 10.4941, step_limit: 63, oracle_steps: 32, min_clearance: 4.221, buffer: 1.0}
    metrics: {closest_obstacle: 4.344, average_visibility: 6.9452, dispersion: 1.0827, characteristic_dimension: 10.0, tortuosity: 1.0, score: 0.1979}
  - name: convoy-hard-026
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [6.54, 11.067], heading: -0.292}
    target: {center: [38.908, 11.067], radius: 2.0}
    obstacles:
      - {center: [21.55, 19.588], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 22.429], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 25.271], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 28.112], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 30.953], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 33.794], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 36.635], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 39.476], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 42.318], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 45.159], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 5.588], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 3.794], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.55, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.54, 11.067], [38.908, 11.067]], planned_length: 32.368, driven_length: 31.3783, optimal_time: 10.4594, step_limit: 63, oracle_steps: 32, min_clearance: 3.4732, buffer: 1.0}
    metrics: {closest_obstacle: 3.4791, average_visibility: 6.9239, dispersion: 0.855, characteristic_dimension: 10.0008, tortuosity: 1.0, score: 0.2243}
  - name: convoy-hard-027
    dim: 2
    family: convoy
    tier: hard
    step_limit: 57
    start: {position: [12.032, 11.746], heading: 0.009}
    target: {center: [42.479, 11.746], radius: 2.0}
    obstacles:
      - {center: [29.124, 21.307], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 24.273], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 27.239], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 30.205], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 33.171], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 36.136], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 39.102], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 42.068], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 45.034], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 7.307], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 4.654], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [29.124, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[12.032, 11.746], [42.479, 11.746]], planned_length: 30.447, driven_length: 28.4954, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 2.4381, buffer: 1.0}
    metrics: {closest_obstacle: 2.441, average_visibility: 6.87, dispersion: 0.7967, characteristic_dimension: 9.4434, tortuosity: 1.0, score: 0.2723}
  - name: convoy-hard-028
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [12.438, 13.61], heading: 1.38}
    target: {center: [12.438, 44.609], radius: 2.0}
    obstacles:
      - {center: [4.32, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [17.32, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [20.109, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.898, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.687, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.476, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.265, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.055, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.844, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.633, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.422, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.211, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 31.128], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[12.438, 13.61], [12.438, 44.609]], planned_length: 30.999, driven_length: 29.4567, optimal_time: 9.8189, step_limit: 59, oracle_steps: 30, min_clearance: 2.8365, buffer: 1.0}
    metrics: {closest_obstacle: 2.8827, average_visibility: 6.8893, dispersion: 1.184, characteristic_dimension: 9.0033, tortuosity: 1.0, score: 0.2733}
  - name: convoy-hard-029
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [40.077, 38.95], heading: -2.868}
    target: {center: [6.727, 38.95], radius: 2.0}
    obstacles:
      - {center: [19.772, 31.978], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 28.98], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 25.982], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 22.984], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 19.987], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 16.989], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 13.991], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 10.993], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 7.996], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 4.998], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 45.978], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [19.772, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[40.077, 38.95], [6.727, 38.95]], planned_length: 33.35, driven_length: 32.3951, optimal_time: 10.7984, step_limit: 65, oracle_steps: 33, min_clearance: 4.8104, buffer: 1.0}
    metrics: {closest_obstacle: 4.9754, average_visibility: 6.9527, dispersion: 0.9778, characteristic_dimension: 10.024, tortuosity: 1.0, score: 0.1717}
  - name: convoy-hard-030
    dim: 2
    family: convoy
    tier: hard
    step_limit: 62
    start: {position: [33.42, 7.355], heading: 1.838}
    target: {center: [33.42, 38.818], radius: 2.0}
    obstacles:
      - {center: [23.321, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [20.656, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [17.991, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.326, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [12.66, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [9.995, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.33, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.665, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.321, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.991, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.66, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.33, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 22.938], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[33.42, 7.355], [33.42, 38.818]], planned_length: 31.463, driven_length: 30.5294, optimal_time: 10.1765, step_limit: 62, oracle_steps: 50, min_clearance: 1.7524, buffer: 1.0}
    metrics: {closest_obstacle: 1.9013, average_visibility: 6.8783, dispersion: 0.6457, characteristic_dimension: 8.9015, tortuosity: 1.0, score: 0.2977}
  - name: convoy-hard-031
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [8.023, 42.52], heading: -1.071}
    target: {center: [8.023, 9.374], radius: 2.0}
    obstacles:
      - {center: [14.006, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.839, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.672, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.505, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.338, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.17, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.003, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.836, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.669, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.502, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.334, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.167, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.006, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 24.933], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[8.023, 42.52], [8.023, 9.374]], planned_length: 33.146, driven_length: 32.1035, optimal_time: 10.7012, step_limit: 65, oracle_steps: 33, min_clearance: 3.8327, buffer: 1.0}
    metrics: {closest_obstacle: 3.983, average_visibility: 6.9048, dispersion: 1.1642, characteristic_dimension: 8.0003, tortuosity: 1.0, score: 0.2506}
  - name: convoy-hard-032
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [10.908, 44.423], heading: -1.871}
    target: {center: [10.908, 11.201], radius: 2.0}
    obstacles:
      - {center: [17.662, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [20.42, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [23.178, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [25.936, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [28.694, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.452, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.21, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.968, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.726, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.484, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.242, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [3.662, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 29.004], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[10.908, 44.423], [10.908, 11.201]], planned_length: 33.222, driven_length: 31.3705, optimal_time: 10.4568, step_limit: 63, oracle_steps: 32, min_clearance: 4.7563, buffer: 1.0}
    metrics: {closest_obstacle: 4.7545, average_visibility: 6.9474, dispersion: 1.1343, characteristic_dimension: 10.0032, tortuosity: 1.0, score: 0.1842}
  - name: convoy-hard-033
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [43.687, 27.901], heading: -3.033}
    target: {center: [7.748, 27.901], radius: 2.0}
    obstacles:
      - {center: [25.229, 20.543], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 17.894], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 15.245], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 12.596], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 9.947], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 7.298], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 4.649], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 34.543], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 37.234], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 39.926], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 42.617], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 45.309], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.229, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.687, 27.901], [7.748, 27.901]], planned_length: 35.939, driven_length: 34.4961, optimal_time: 11.4987, step_limit: 69, oracle_steps: 35, min_clearance: 4.7111, buffer: 1.0}
    metrics: {closest_obstacle: 4.6421, average_visibility: 6.9525, dispersion: 1.0069, characteristic_dimension: 10.0006, tortuosity: 1.0, score: 0.185}
  - name: convoy-hard-034
    dim: 2
    family: convoy
    tier: hard
    step_limit: 57
    start: {position: [5.239, 14.947], heading: 0.062}
    target: {center: [35.384, 14.947], radius: 2.0}
    obstacles:
      - {center: [19.846, 24.83], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 27.727], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 30.623], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 33.519], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 36.415], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 39.311], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 42.208], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 45.104], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 10.83], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 7.887], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 4.943], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [19.846, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.239, 14.947], [35.384, 14.947]], planned_length: 30.145, driven_length: 28.4964, optimal_time: 9.4988, step_limit: 57, oracle_steps: 29, min_clearance: 2.0599, buffer: 1.0}
    metrics: {closest_obstacle: 2.1219, average_visibility: 6.8346, dispersion: 0.9836, characteristic_dimension: 9.1271, tortuosity: 1.0, score: 0.2953}
  - name: convoy-hard-035
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [42.677, 38.459], heading: -1.477}
    target: {center: [42.677, 7.624], radius: 2.0}
    obstacles:
      - {center: [48.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.677, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.787, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.898, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.008, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.118, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.228, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.339, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.449, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.559, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.669, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.779, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.89, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[42.677, 38.459], [42.677, 7.624]], planned_length: 30.835, driven_length: 29.4968, optimal_time: 9.8323, step_limit: 59, oracle_steps: 30, min_clearance: 3.423, buffer: 1.0}
    metrics: {closest_obstacle: 3.3232, average_visibility: 6.8719, dispersion: 1.28, characteristic_dimension: 7.3242, tortuosity: 1.0, score: 0.2907}
  - name: convoy-hard-036
    dim: 2
    family: convoy
    tier: hard
    step_limit: 61
    start: {position: [44.593, 11.976], heading: -2.811}
    target: {center: [12.753, 11.976], radius: 2.0}
    obstacles:
      - {center: [28.373, 8.255], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 6.17], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 4.085], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 22.255], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 25.115], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 27.976], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 30.836], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 33.697], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 36.558], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 39.418], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 42.279], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 45.139], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.373, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.593, 11.976], [12.753, 11.976]], planned_length: 31.84, driven_length: 30.1441, optimal_time: 10.048, step_limit: 61, oracle_steps: 49, min_clearance: 1.7668, buffer: 1.0}
    metrics: {closest_obstacle: 1.7211, average_visibility: 6.8533, dispersion: 0.7907, characteristic_dimension: 8.7212, tortuosity: 1.0, score: 0.3119}
  - name: convoy-hard-037
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [7.32, 15.309], heading: 0.516}
    target: {center: [37.553, 15.309], radius: 2.0}
    obstacles:
      - {center: [20.769, 22.251], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 25.112], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 27.973], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 30.834], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 33.695], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 36.556], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 39.417], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 42.278], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 45.139], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 8.251], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 6.168], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 4.084], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [20.769, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[7.32, 15.309], [37.553, 15.309]], planned_length: 30.233, driven_length: 29.0701, optimal_time: 9.69, step_limit: 59, oracle_steps: 30, min_clearance: 4.9546, buffer: 1.0}
    metrics: {closest_obstacle: 4.9422, average_visibility: 6.9475, dispersion: 1.0492, characteristic_dimension: 10.0015, tortuosity: 1.0, score: 0.1753}
  - name: convoy-hard-038
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [12.332, 7.041], heading: 1.221}
    target: {center: [12.332, 42.395], radius: 2.0}
    obstacles:
      - {center: [4.152, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [17.152, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.956, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.761, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.565, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.369, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.174, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.978, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.783, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.587, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.391, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.196, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 26.752], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[12.332, 7.041], [12.332, 42.395]], planned_length: 35.354, driven_length: 34.3183, optimal_time: 11.4394, step_limit: 69, oracle_steps: 35, min_clearance: 2.6209, buffer: 1.0}
    metrics: {closest_obstacle: 2.8216, average_visibility: 6.9054, dispersion: 0.9231, characteristic_dimension: 9.0077, tortuosity: 1.0, score: 0.2685}
  - name: convoy-hard-039
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [10.717, 44.254], heading: -1.445}
    target: {center: [10.717, 9.638], radius: 2.0}
    obstacles:
      - {center: [14.746, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [17.517, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [20.288, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [23.059, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.831, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.602, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.373, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [34.144, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.915, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.686, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.458, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.229, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.746, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 25.149], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[10.717, 44.254], [10.717, 9.638]], planned_length: 34.616, driven_length: 33.4902, optimal_time: 11.1634, step_limit: 67, oracle_steps: 34, min_clearance: 1.9984, buffer: 1.0}
    metrics: {closest_obstacle: 2.0373, average_visibility: 6.8657, dispersion: 1.1143, characteristic_dimension: 8.0337, tortuosity: 1.0, score: 0.3206}
  - name: convoy-hard-040
    dim: 2
    family: convoy
    tier: hard
    step_limit: 61
    start: {position: [41.968, 43.087], heading: 2.623}
    target: {center: [11.059, 43.087], radius: 2.0}
    obstacles:
      - {center: [28.165, 35.09], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 32.332], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 29.575], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 26.817], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 24.06], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 21.302], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 18.545], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 15.787], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 13.03], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 10.272], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 7.515], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 4.757], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.165, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.968, 43.087], [11.059, 43.087]], planned_length: 30.909, driven_length: 30.0655, optimal_time: 10.0218, step_limit: 61, oracle_steps: 31, min_clearance: 2.9054, buffer: 1.0}
    metrics: {closest_obstacle: 2.9165, average_visibility: 6.8847, dispersion: 2.72, characteristic_dimension: 8.9273, tortuosity: 1.0, score: 0.312}
  - name: convoy-hard-041
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [8.73, 38.421], heading: -0.402}
    target: {center: [41.905, 38.421], radius: 2.0}
    obstacles:
      - {center: [29.261, 46.859], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 34.859], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 31.872], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 28.884], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 25.897], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 22.91], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 19.923], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 16.936], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 13.949], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 10.961], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 7.974], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 4.987], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[8.73, 38.421], [41.905, 38.421]], planned_length: 33.175, driven_length: 31.473, optimal_time: 10.491, step_limit: 63, oracle_steps: 45, min_clearance: 1.5883, buffer: 1.0}
    metrics: {closest_obstacle: 1.5625, average_visibility: 6.8666, dispersion: 0.7313, characteristic_dimension: 8.0017, tortuosity: 1.0, score: 0.3289}
  - name: convoy-hard-042
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [30.152, 43.347], heading: -1.052}
    target: {center: [30.152, 8.086], radius: 2.0}
    obstacles:
      - {center: [37.527, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [40.145, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.763, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.382, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [23.527, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [20.836, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.145, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.454, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [12.763, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.073, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.382, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.691, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 22.593], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[30.152, 43.347], [30.152, 8.086]], planned_length: 35.261, driven_length: 34.0635, optimal_time: 11.3545, step_limit: 69, oracle_steps: 35, min_clearance: 4.7071, buffer: 1.0}
    metrics: {closest_obstacle: 4.625, average_visibility: 6.9524, dispersion: 1.021, characteristic_dimension: 10.0002, tortuosity: 1.0, score: 0.186}
  - name: convoy-hard-043
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [12.675, 41.147], heading: -1.411}
    target: {center: [12.675, 5.159], radius: 2.0}
    obstacles:
      - {center: [17.209, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [20.008, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.807, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [25.606, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [28.406, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [31.205, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [34.004, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.803, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.602, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.402, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.201, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.209, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 21.72], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[12.675, 41.147], [12.675, 5.159]], planned_length: 35.988, driven_length: 34.4748, optimal_time: 11.4916, step_limit: 69, oracle_steps: 35, min_clearance: 2.4287, buffer: 1.0}
    metrics: {closest_obstacle: 2.5341, average_visibility: 6.89, dispersion: 0.869, characteristic_dimension: 9.0005, tortuosity: 1.0, score: 0.2782}
  - name: convoy-hard-044
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [5.432, 39.241], heading: 0.258}
    target: {center: [38.88, 39.241], radius: 2.0}
    obstacles:
      - {center: [25.945, 46.477], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 32.477], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 29.706], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 26.935], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 24.165], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 21.394], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 18.624], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 15.853], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 13.082], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 10.312], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 7.541], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 4.771], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.945, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.432, 39.241], [38.88, 39.241]], planned_length: 33.448, driven_length: 32.4086, optimal_time: 10.8029, step_limit: 65, oracle_steps: 33, min_clearance: 4.9133, buffer: 1.0}
    metrics: {closest_obstacle: 4.7643, average_visibility: 6.9465, dispersion: 1.1407, characteristic_dimension: 10.0018, tortuosity: 1.0, score: 0.184}
  - name: convoy-hard-045
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [42.995, 39.02], heading: -3.005}
    target: {center: [8.772, 39.02], radius: 2.0}
    obstacles:
      - {center: [24.913, 31.216], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 28.295], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 25.373], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 22.451], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 19.53], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 16.608], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 13.687], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 10.765], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 7.843], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 4.922], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 45.216], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.913, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.995, 39.02], [8.772, 39.02]], planned_length: 34.223, driven_length: 32.4858, optimal_time: 10.8286, step_limit: 65, oracle_steps: 33, min_clearance: 4.2727, buffer: 1.0}
    metrics: {closest_obstacle: 4.1969, average_visibility: 6.9454, dispersion: 1.0145, characteristic_dimension: 10.0056, tortuosity: 1.0, score: 0.2015}
  - name: convoy-hard-046
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [43.839, 40.73], heading: -2.629}
    target: {center: [8.209, 40.73], radius: 2.0}
    obstacles:
      - {center: [26.158, 33.741], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 30.856], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 27.97], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 25.085], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 22.199], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 19.313], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 16.428], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 13.542], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 10.657], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 7.771], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 4.886], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 47.741], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.158, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.839, 40.73], [8.209, 40.73]], planned_length: 35.63, driven_length: 34.0764, optimal_time: 11.3588, step_limit: 69, oracle_steps: 35, min_clearance: 4.7618, buffer: 1.0}
    metrics: {closest_obstacle: 4.9891, average_visibility: 6.9547, dispersion: 0.9167, characteristic_dimension: 10.0004, tortuosity: 1.0, score: 0.1701}
  - name: convoy-hard-047
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [37.841, 7.542], heading: 1.53}
    target: {center: [37.841, 38.237], radius: 2.0}
    obstacles:
      - {center: [32.821, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.02, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.218, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.416, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.614, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.812, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.01, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.208, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.406, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.604, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.802, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.821, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 26.639], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[37.841, 7.542], [37.841, 38.237]], planned_length: 30.695, driven_length: 29.4959, optimal_time: 9.832, step_limit: 59, oracle_steps: 30, min_clearance: 3.0347, buffer: 1.0}
    metrics: {closest_obstacle: 3.02, average_visibility: 6.8996, dispersion: 1.1129, characteristic_dimension: 9.0, tortuosity: 1.0, score: 0.2663}
  - name: convoy-hard-048
    dim: 2
    family: convoy
    tier: hard
    step_limit: 61
    start: {position: [44.808, 16.978], heading: -2.619}
    target: {center: [13.17, 16.978], radius: 2.0}
    obstacles:
      - {center: [25.409, 11.233], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 8.925], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 6.616], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 4.308], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 25.233], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 28.079], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 30.925], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 33.77], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 36.616], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 39.462], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 42.308], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 45.154], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.409, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.808, 16.978], [13.17, 16.978]], planned_length: 31.638, driven_length: 30.0572, optimal_time: 10.0191, step_limit: 61, oracle_steps: 31, min_clearance: 3.5524, buffer: 1.0}
    metrics: {closest_obstacle: 3.7453, average_visibility: 6.9226, dispersion: 1.1875, characteristic_dimension: 10.0015, tortuosity: 1.0, score: 0.223}
  - name: convoy-hard-049
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [39.739, 43.725], heading: -1.853}
    target: {center: [39.739, 8.306], radius: 2.0}
    obstacles:
      - {center: [46.8, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.8, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.909, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [28.018, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [25.127, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.236, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [19.345, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [16.454, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.564, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.673, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.782, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.891, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 26.362], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[39.739, 43.725], [39.739, 8.306]], planned_length: 35.419, driven_length: 34.3865, optimal_time: 11.4622, step_limit: 69, oracle_steps: 35, min_clearance: 3.8463, buffer: 1.0}
    metrics: {closest_obstacle: 3.9392, average_visibility: 6.9306, dispersion: 1.049, characteristic_dimension: 9.001, tortuosity: 1.0, score: 0.2304}
