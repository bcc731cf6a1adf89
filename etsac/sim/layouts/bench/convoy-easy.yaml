layouts:
  - name: convoy-easy-000
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [17.043, 44.413], heading: -1.89}
    target: {center: [17.043, 12.276], radius: 2.0}
    obstacles:
      - {center: [24.756, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.662, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.567, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.473, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.378, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.284, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.189, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.095, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.756, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.837, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.919, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 28.075], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[17.043, 44.413], [17.043, 12.276]], planned_length: 32.137, driven_length: 30.3513, optimal_time: 10.1171, step_limit: 61, oracle_steps: 31, min_clearance: 4.1696, buffer: 1.0}
    metrics: {closest_obstacle: 4.2876, average_visibility: 6.9389, dispersion: 1.2, characteristic_dimension: 10.0036, tortuosity: 1.0, score: 0.203}
  - name: convoy-easy-001
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [6.101, 40.159], heading: 0.461}
    target: {center: [37.465, 40.159], radius: 2.0}
    obstacles:
      - {center: [24.629, 47.507], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 35.507], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 32.714], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 29.922], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 27.13], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 24.338], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 21.546], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 18.753], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 15.961], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 13.169], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 10.377], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 7.584], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 4.792], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.629, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[6.101, 40.159], [37.465, 40.159]], planned_length: 31.364, driven_length: 30.179, optimal_time: 10.0597, step_limit: 61, oracle_steps: 31, min_clearance: 2.8202, buffer: 1.0}
    metrics: {closest_obstacle: 2.6557, average_visibility: 6.883, dispersion: 1.1339, characteristic_dimension: 8.0174, tortuosity: 1.0, score: 0.2984}
  - name: convoy-easy-002
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [41.13, 10.165], heading: 2.041}
    target: {center: [41.13, 41.543], radius: 2.0}
    obstacles:
      - {center: [34.13, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [31.21, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.289, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.368, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.447, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.526, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.605, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.684, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.763, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.842, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.921, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 25.595], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[41.13, 10.165], [41.13, 41.543]], planned_length: 31.378, driven_length: 30.1618, optimal_time: 10.0539, step_limit: 61, oracle_steps: 31, min_clearance: 4.8617, buffer: 1.0}
    metrics: {closest_obstacle: 4.8704, average_visibility: 6.9469, dispersion: 1.0709, characteristic_dimension: 9.8725, tortuosity: 1.0, score: 0.1808}
  - name: convoy-easy-003
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [38.587, 16.795], heading: 2.654}
    target: {center: [8.154, 16.795], radius: 2.0}
    obstacles:
      - {center: [24.403, 10.8], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 7.867], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 4.933], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 24.8], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 27.7], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 30.6], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 33.5], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 36.4], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 39.3], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 42.2], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 45.1], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.403, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[38.587, 16.795], [8.154, 16.795]], planned_length: 30.433, driven_length: 29.1275, optimal_time: 9.7092, step_limit: 59, oracle_steps: 30, min_clearance: 3.9693, buffer: 1.0}
    metrics: {closest_obstacle: 3.996, average_visibility: 6.9339, dispersion: 1.1545, characteristic_dimension: 10.006, tortuosity: 1.0, score: 0.2126}
  - name: convoy-easy-004
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [9.523, 22.667], heading: 0.203}
    target: {center: [43.627, 22.667], radius: 2.0}
    obstacles:
      - {center: [27.817, 30.024], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 33.02], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 36.016], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 39.012], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 42.008], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 45.004], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 16.024], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 13.219], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 10.414], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 7.61], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 4.805], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.817, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[9.523, 22.667], [43.627, 22.667]], planned_length: 34.104, driven_length: 32.4499, optimal_time: 10.8166, step_limit: 65, oracle_steps: 33, min_clearance: 4.7715, buffer: 1.0}
    metrics: {closest_obstacle: 4.6436, average_visibility: 6.9505, dispersion: 1.058, characteristic_dimension: 10.0041, tortuosity: 1.0, score: 0.1862}
  - name: convoy-easy-005
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [42.694, 28.339], heading: 2.98}
    target: {center: [12.216, 28.339], radius: 2.0}
    obstacles:
      - {center: [25.281, 21.739], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 18.919], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 16.099], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 13.279], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 10.46], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 7.64], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 4.82], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 35.739], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 38.191], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 40.643], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 43.096], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 45.548], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [25.281, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.694, 28.339], [12.216, 28.339]], planned_length: 30.478, driven_length: 29.4733, optimal_time: 9.8244, step_limit: 59, oracle_steps: 30, min_clearance: 4.6642, buffer: 1.0}
    metrics: {closest_obstacle: 4.6004, average_visibility: 6.9453, dispersion: 1.1382, characteristic_dimension: 10.0029, tortuosity: 1.0, score: 0.1899}
  - name: convoy-easy-006
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [11.442, 38.114], heading: 0.148}
    target: {center: [41.585, 38.114], radius: 2.0}
    obstacles:
      - {center: [24.534, 44.083], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 46.042], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 30.083], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 27.275], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 24.467], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 21.658], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 18.85], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 16.042], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 13.233], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 10.425], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 7.617], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 4.808], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [24.534, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[11.442, 38.114], [41.585, 38.114]], planned_length: 30.143, driven_length: 28.4801, optimal_time: 9.4934, step_limit: 57, oracle_steps: 29, min_clearance: 4.1151, buffer: 1.0}
    metrics: {closest_obstacle: 3.9717, average_visibility: 6.932, dispersion: 1.1639, characteristic_dimension: 10.0162, tortuosity: 1.0, score: 0.2136}
  - name: convoy-easy-007
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [11.603, 37.359], heading: -0.452}
    target: {center: [42.086, 37.359], radius: 2.0}
    obstacles:
      - {center: [27.524, 44.571], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 46.286], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 30.571], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 27.714], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 24.857], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 22.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 19.143], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 16.286], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 13.429], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 10.571], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 7.714], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 4.857], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.524, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[11.603, 37.359], [42.086, 37.359]], planned_length: 30.483, driven_length: 29.1948, optimal_time: 9.7316, step_limit: 59, oracle_steps: 30, min_clearance: 4.632, buffer: 1.0}
    metrics: {closest_obstacle: 4.7891, average_visibility: 6.9474, dispersion: 1.1057, characteristic_dimension: 10.0074, tortuosity: 1.0, score: 0.1821}
  - name: convoy-easy-008
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [38.905, 40.009], heading: 2.93}
    target: {center: [5.194, 40.009], radius: 2.0}
    obstacles:
      - {center: [19.165, 35.318], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 32.541], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 29.765], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 26.988], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 24.212], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 21.435], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 18.659], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 15.882], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 13.106], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 10.329], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 7.553], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 4.776], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 47.318], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.165, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[38.905, 40.009], [5.194, 40.009]], planned_length: 33.711, driven_length: 32.4441, optimal_time: 10.8147, step_limit: 65, oracle_steps: 33, min_clearance: 2.7956, buffer: 1.0}
    metrics: {closest_obstacle: 2.691, average_visibility: 6.8842, dispersion: 1.1176, characteristic_dimension: 8.0, tortuosity: 1.0, score: 0.297}
  - name: convoy-easy-009
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [6.335, 7.375], heading: 1.221}
    target: {center: [6.335, 38.827], radius: 2.0}
    obstacles:
      - {center: [2.0, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [12.335, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [15.307, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.279, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.251, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.224, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [27.196, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [30.168, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.14, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.112, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.084, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.056, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.028, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 23.89], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[6.335, 7.375], [6.335, 38.827]], planned_length: 31.452, driven_length: 30.3192, optimal_time: 10.1064, step_limit: 61, oracle_steps: 31, min_clearance: 2.3014, buffer: 1.0}
    metrics: {closest_obstacle: 2.335, average_visibility: 6.7765, dispersion: 2.6772, characteristic_dimension: 6.3351, tortuosity: 1.0, score: 0.3823}
  - name: convoy-easy-010
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [29.771, 8.924], heading: 2.069}
    target: {center: [29.771, 41.068], radius: 2.0}
    obstacles:
      - {center: [20.819, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.131, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.442, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [12.754, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.065, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.377, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.688, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [34.819, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.456, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [40.092, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.728, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.364, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 23.085], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[29.771, 8.924], [29.771, 41.068]], planned_length: 32.144, driven_length: 31.1072, optimal_time: 10.3691, step_limit: 63, oracle_steps: 32, min_clearance: 3.0279, buffer: 1.0}
    metrics: {closest_obstacle: 3.049, average_visibility: 6.9047, dispersion: 0.7538, characteristic_dimension: 10.0049, tortuosity: 1.0, score: 0.2379}
  - name: convoy-easy-011
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [13.062, 14.355], heading: -0.465}
    target: {center: [44.176, 14.355], radius: 2.0}
    obstacles:
      - {center: [27.442, 22.879], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 25.67], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 28.461], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 31.253], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 34.044], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 36.835], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 39.626], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 42.418], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 45.209], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 8.879], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 6.586], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 4.293], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.442, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[13.062, 14.355], [44.176, 14.355]], planned_length: 31.114, driven_length: 30.1716, optimal_time: 10.0572, step_limit: 61, oracle_steps: 31, min_clearance: 3.4303, buffer: 1.0}
    metrics: {closest_obstacle: 3.4766, average_visibility: 6.9166, dispersion: 0.9524, characteristic_dimension: 10.0033, tortuosity: 1.0, score: 0.227}
  - name: convoy-easy-012
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [7.133, 41.691], heading: -0.432}
    target: {center: [39.433, 41.691], radius: 2.0}
    obstacles:
      - {center: [24.83, 47.908], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 35.908], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 33.083], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 30.257], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 27.431], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 24.606], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 21.78], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 18.954], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 16.128], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 13.303], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 10.477], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 7.651], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 4.826], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.83, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[7.133, 41.691], [39.433, 41.691]], planned_length: 32.3, driven_length: 31.2223, optimal_time: 10.4074, step_limit: 63, oracle_steps: 32, min_clearance: 3.6528, buffer: 1.0}
    metrics: {closest_obstacle: 3.7843, average_visibility: 6.9019, dispersion: 1.1908, characteristic_dimension: 8.0076, tortuosity: 1.0, score: 0.2585}
  - name: convoy-easy-013
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [36.874, 7.475], heading: 1.871}
    target: {center: [36.874, 42.599], radius: 2.0}
    obstacles:
      - {center: [30.362, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.526, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.69, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.854, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.017, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.181, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.345, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.509, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.672, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.836, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [44.362, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [46.181, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.894], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[36.874, 7.475], [36.874, 42.599]], planned_length: 35.124, driven_length: 33.3699, optimal_time: 11.1233, step_limit: 67, oracle_steps: 34, min_clearance: 4.3529, buffer: 1.0}
    metrics: {closest_obstacle: 4.5131, average_visibility: 6.9511, dispersion: 0.9859, characteristic_dimension: 10.0072, tortuosity: 1.0, score: 0.1891}
  - name: convoy-easy-014
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [8.49, 14.049], heading: 0.232}
    target: {center: [40.169, 14.049], radius: 2.0}
    obstacles:
      - {center: [26.396, 22.327], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 25.179], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 28.032], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 30.884], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 33.737], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 36.59], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 39.442], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 42.295], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 45.147], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 8.327], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 6.218], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 4.109], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [26.396, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[8.49, 14.049], [40.169, 14.049]], planned_length: 31.679, driven_length: 30.4288, optimal_time: 10.1429, step_limit: 61, oracle_steps: 31, min_clearance: 3.8548, buffer: 1.0}
    metrics: {closest_obstacle: 3.7251, average_visibility: 6.9282, dispersion: 1.0625, characteristic_dimension: 10.0179, tortuosity: 1.0, score: 0.2201}
  - name: convoy-easy-015
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [43.912, 6.77], heading: 1.605}
    target: {center: [43.912, 39.609], radius: 2.0}
    obstacles:
      - {center: [37.412, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.461, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.51, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.559, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.608, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.657, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.706, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.755, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.804, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.853, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.902, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.951, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 25.64], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[43.912, 6.77], [43.912, 39.609]], planned_length: 32.839, driven_length: 31.4958, optimal_time: 10.4986, step_limit: 63, oracle_steps: 32, min_clearance: 2.097, buffer: 1.0}
    metrics: {closest_obstacle: 2.0885, average_visibility: 6.7301, dispersion: 2.7068, characteristic_dimension: 6.5902, tortuosity: 1.0, score: 0.3887}
  - name: convoy-easy-016
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [8.83, 40.2], heading: -1.539}
    target: {center: [8.83, 6.197], radius: 2.0}
    obstacles:
      - {center: [15.83, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.755, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.679, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.604, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.528, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.453, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [33.377, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.302, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.226, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.151, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.075, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.423], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[8.83, 40.2], [8.83, 6.197]], planned_length: 34.003, driven_length: 32.4958, optimal_time: 10.8319, step_limit: 65, oracle_steps: 33, min_clearance: 4.8108, buffer: 1.0}
    metrics: {closest_obstacle: 4.8323, average_visibility: 6.9485, dispersion: 1.0725, characteristic_dimension: 9.8458, tortuosity: 1.0, score: 0.1826}
  - name: convoy-easy-017
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [5.164, 14.82], heading: -0.305}
    target: {center: [39.445, 14.82], radius: 2.0}
    obstacles:
      - {center: [23.025, 22.467], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 25.304], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 28.141], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 30.978], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 33.815], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 36.652], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 39.489], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 42.326], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 45.163], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 8.467], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 6.311], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 4.156], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.025, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.164, 14.82], [39.445, 14.82]], planned_length: 34.281, driven_length: 33.3654, optimal_time: 11.1218, step_limit: 67, oracle_steps: 34, min_clearance: 4.1791, buffer: 1.0}
    metrics: {closest_obstacle: 4.3563, average_visibility: 6.94, dispersion: 1.1367, characteristic_dimension: 10.021, tortuosity: 1.0, score: 0.1986}
  - name: convoy-easy-018
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [42.092, 18.323], heading: -2.96}
    target: {center: [11.066, 18.323], radius: 2.0}
    obstacles:
      - {center: [26.365, 10.442], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 7.628], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 4.814], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 24.442], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 27.387], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 30.331], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 33.276], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 36.221], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 39.166], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 42.11], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 45.055], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [26.365, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.092, 18.323], [11.066, 18.323]], planned_length: 31.026, driven_length: 29.4623, optimal_time: 9.8208, step_limit: 59, oracle_steps: 30, min_clearance: 4.0943, buffer: 1.0}
    metrics: {closest_obstacle: 4.123, average_visibility: 6.9366, dispersion: 1.1429, characteristic_dimension: 10.0243, tortuosity: 1.0, score: 0.2073}
  - name: convoy-easy-019
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [40.238, 8.418], heading: 1.265}
    target: {center: [40.238, 42.764], radius: 2.0}
    obstacles:
      - {center: [34.272, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.338, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.404, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.471, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.537, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.603, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.669, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.735, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.801, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.868, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.934, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [47.272, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.795], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[40.238, 8.418], [40.238, 42.764]], planned_length: 34.346, driven_length: 33.3646, optimal_time: 11.1215, step_limit: 67, oracle_steps: 34, min_clearance: 4.145, buffer: 1.0}
    metrics: {closest_obstacle: 3.9662, average_visibility: 6.9285, dispersion: 1.0216, characteristic_dimension: 9.001, tortuosity: 1.0, score: 0.2288}
  - name: convoy-easy-020
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [41.64, 40.654], heading: 2.817}
    target: {center: [7.498, 40.654], radius: 2.0}
    obstacles:
      - {center: [21.069, 33.666], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 30.788], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 27.909], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 25.03], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 22.151], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 19.273], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 16.394], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 13.515], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 10.636], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 7.758], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 4.879], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 47.666], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.069, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.64, 40.654], [7.498, 40.654]], planned_length: 34.142, driven_length: 32.346, optimal_time: 10.782, step_limit: 65, oracle_steps: 33, min_clearance: 4.8589, buffer: 1.0}
    metrics: {closest_obstacle: 4.988, average_visibility: 6.954, dispersion: 0.8986, characteristic_dimension: 10.0003, tortuosity: 1.0, score: 0.1697}
  - name: convoy-easy-021
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [10.8, 40.691], heading: -0.199}
    target: {center: [41.818, 40.691], radius: 2.0}
    obstacles:
      - {center: [24.477, 47.689], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 35.689], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 32.881], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 30.074], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 27.266], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 24.459], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 21.652], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 18.844], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 16.037], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 13.23], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 10.422], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 7.615], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 4.807], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [24.477, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[10.8, 40.691], [41.818, 40.691]], planned_length: 31.018, driven_length: 29.4515, optimal_time: 9.8172, step_limit: 59, oracle_steps: 30, min_clearance: 3.2038, buffer: 1.0}
    metrics: {closest_obstacle: 3.003, average_visibility: 6.8896, dispersion: 1.0794, characteristic_dimension: 8.0049, tortuosity: 1.0, score: 0.2845}
  - name: convoy-easy-022
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [42.655, 40.593], heading: -1.134}
    target: {center: [42.655, 5.741], radius: 2.0}
    obstacles:
      - {center: [48.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [35.655, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [32.85, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [30.046, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [27.241, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [24.437, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [21.632, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [18.827, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [16.023, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.218, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.414, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.609, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.805, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 19.336], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[42.655, 40.593], [42.655, 5.741]], planned_length: 34.852, driven_length: 33.2151, optimal_time: 11.0717, step_limit: 67, oracle_steps: 34, min_clearance: 3.2539, buffer: 1.0}
    metrics: {closest_obstacle: 3.3494, average_visibility: 6.897, dispersion: 1.1915, characteristic_dimension: 8.3688, tortuosity: 1.0, score: 0.2679}
  - name: convoy-easy-023
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [33.125, 11.837], heading: 1.852}
    target: {center: [33.125, 43.25], radius: 2.0}
    obstacles:
      - {center: [27.151, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [24.357, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.562, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [18.768, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [15.973, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.178, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.384, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.589, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.795, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.151, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.434, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.717, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.808], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[33.125, 11.837], [33.125, 43.25]], planned_length: 31.413, driven_length: 30.3878, optimal_time: 10.1293, step_limit: 61, oracle_steps: 31, min_clearance: 3.9007, buffer: 1.0}
    metrics: {closest_obstacle: 3.9742, average_visibility: 6.9361, dispersion: 1.1654, characteristic_dimension: 10.0009, tortuosity: 1.0, score: 0.2137}
  - name: convoy-easy-024
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [9.45, 10.104], heading: 1.645}
    target: {center: [9.45, 44.244], radius: 2.0}
    obstacles:
      - {center: [2.55, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.55, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.409, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [22.268, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [25.127, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [27.986, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [30.846, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [33.705, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [36.564, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.423, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.282, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.141, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 28.702], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[9.45, 10.104], [9.45, 44.244]], planned_length: 34.14, driven_length: 32.4968, optimal_time: 10.8323, step_limit: 65, oracle_steps: 33, min_clearance: 4.8485, buffer: 1.0}
    metrics: {closest_obstacle: 4.9002, average_visibility: 6.9503, dispersion: 1.029, characteristic_dimension: 10.0014, tortuosity: 1.0, score: 0.1762}
  - name: convoy-easy-025
    dim: 2
    family: convoy
    tier: easy
    step_limit: 57
    start: {position: [38.528, 42.776], heading: 3.118}
    target: {center: [8.193, 42.776], radius: 2.0}
    obstacles:
      - {center: [19.833, 36.276], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 33.42], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 30.564], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 27.707], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 24.851], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 21.995], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 19.138], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 16.282], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 13.425], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 10.569], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 7.713], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 4.856], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.833, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[38.528, 42.776], [8.193, 42.776]], planned_length: 30.335, driven_length: 28.4956, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 3.2197, buffer: 1.0}
    metrics: {closest_obstacle: 3.225, average_visibility: 6.8757, dispersion: 1.3496, characteristic_dimension: 7.729, tortuosity: 1.0, score: 0.2886}
  - name: convoy-easy-026
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [8.439, 42.148], heading: -1.712}
    target: {center: [8.439, 10.875], radius: 2.0}
    obstacles:
      - {center: [14.149, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.97, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.791, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.612, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.433, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.254, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.075, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.895, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.716, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.537, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.358, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.179, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.149, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 24.066], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[8.439, 42.148], [8.439, 10.875]], planned_length: 31.273, driven_length: 29.4832, optimal_time: 9.8277, step_limit: 59, oracle_steps: 30, min_clearance: 3.6928, buffer: 1.0}
    metrics: {closest_obstacle: 3.7101, average_visibility: 6.8971, dispersion: 1.2441, characteristic_dimension: 8.0004, tortuosity: 1.0, score: 0.2628}
  - name: convoy-easy-027
    dim: 2
    family: convoy
    tier: easy
    step_limit: 58
    start: {position: [43.094, 5.839], heading: -2.948}
    target: {center: [12.832, 5.839], radius: 2.0}
    obstacles:
      - {center: [28.182, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 12.339], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 15.31], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 18.282], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 21.254], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 24.226], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 27.198], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 30.169], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 33.141], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 36.113], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 39.085], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 42.056], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 45.028], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [28.182, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[43.094, 5.839], [12.832, 5.839]], planned_length: 30.262, driven_length: 28.6834, optimal_time: 9.5611, step_limit: 58, oracle_steps: 45, min_clearance: 1.8368, buffer: 1.0}
    metrics: {closest_obstacle: 1.8419, average_visibility: 6.6944, dispersion: 2.6341, characteristic_dimension: 6.3501, tortuosity: 1.0, score: 0.4012}
  - name: convoy-easy-028
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [6.898, 40.34], heading: -1.099}
    target: {center: [6.898, 7.102], radius: 2.0}
    obstacles:
      - {center: [12.898, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [15.823, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [18.748, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.673, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.598, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [27.524, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.449, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.374, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.299, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.224, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.15, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.075, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 21.282], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[6.898, 40.34], [6.898, 7.102]], planned_length: 33.238, driven_length: 32.1584, optimal_time: 10.7195, step_limit: 65, oracle_steps: 33, min_clearance: 3.0935, buffer: 1.0}
    metrics: {closest_obstacle: 2.8984, average_visibility: 6.8615, dispersion: 2.8358, characteristic_dimension: 6.9, tortuosity: 1.0, score: 0.3531}
  - name: convoy-easy-029
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [11.683, 11.124], heading: 1.409}
    target: {center: [11.683, 43.053], radius: 2.0}
    obstacles:
      - {center: [6.536, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.268, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [20.536, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [23.283, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [26.029, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [28.776, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [31.522, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [34.268, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [37.015, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [39.761, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [42.507, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.254, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 29.321], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[11.683, 11.124], [11.683, 43.053]], planned_length: 31.929, driven_length: 30.4735, optimal_time: 10.1578, step_limit: 61, oracle_steps: 31, min_clearance: 3.2458, buffer: 1.0}
    metrics: {closest_obstacle: 3.1471, average_visibility: 6.9073, dispersion: 0.8217, characteristic_dimension: 10.0005, tortuosity: 1.0, score: 0.236}
  - name: convoy-easy-030
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [5.914, 20.517], heading: -0.222}
    target: {center: [41.802, 20.517], radius: 2.0}
    obstacles:
      - {center: [27.207, 26.3], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 29.012], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 31.725], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 34.437], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 37.15], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 39.862], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 42.575], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 45.287], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 12.3], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 9.725], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 7.15], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 4.575], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [27.207, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.914, 20.517], [41.802, 20.517]], planned_length: 35.888, driven_length: 34.4361, optimal_time: 11.4787, step_limit: 69, oracle_steps: 35, min_clearance: 3.903, buffer: 1.0}
    metrics: {closest_obstacle: 3.783, average_visibility: 6.9361, dispersion: 1.0207, characteristic_dimension: 10.0, tortuosity: 1.0, score: 0.2171}
  - name: convoy-easy-031
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [9.499, 30.128], heading: -0.08}
    target: {center: [43.808, 30.128], radius: 2.0}
    obstacles:
      - {center: [25.406, 35.811], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 38.249], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 40.687], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 43.125], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 45.562], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 21.811], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 18.981], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 16.151], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 13.321], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 10.491], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 7.66], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 4.83], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [25.406, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[9.499, 30.128], [43.808, 30.128]], planned_length: 34.309, driven_length: 32.4969, optimal_time: 10.8323, step_limit: 65, oracle_steps: 33, min_clearance: 3.6535, buffer: 1.0}
    metrics: {closest_obstacle: 3.6834, average_visibility: 6.9323, dispersion: 0.9928, characteristic_dimension: 10.0024, tortuosity: 1.0, score: 0.22}
  - name: convoy-easy-032
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [41.214, 10.513], heading: -2.719}
    target: {center: [7.453, 10.513], radius: 2.0}
    obstacles:
      - {center: [24.362, 3.483], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 17.483], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 20.257], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 23.032], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 25.806], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 28.58], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 31.354], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 34.129], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 36.903], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 39.677], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 42.451], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 45.226], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [24.362, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.214, 10.513], [7.453, 10.513]], planned_length: 33.761, driven_length: 32.2336, optimal_time: 10.7445, step_limit: 65, oracle_steps: 33, min_clearance: 4.8385, buffer: 1.0}
    metrics: {closest_obstacle: 4.9702, average_visibility: 6.953, dispersion: 0.9051, characteristic_dimension: 10.0012, tortuosity: 1.0, score: 0.1705}
  - name: convoy-easy-033
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [43.685, 43.998], heading: 2.832}
    target: {center: [12.05, 43.998], radius: 2.0}
    obstacles:
      - {center: [28.764, 36.998], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 34.082], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 31.165], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 28.249], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 25.332], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 22.416], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 19.499], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 16.583], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 13.666], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 10.75], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 7.833], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 4.917], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [28.764, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[43.685, 43.998], [12.05, 43.998]], planned_length: 31.635, driven_length: 30.3774, optimal_time: 10.1258, step_limit: 61, oracle_steps: 33, min_clearance: 2.0245, buffer: 1.0}
    metrics: {closest_obstacle: 2.0022, average_visibility: 6.7071, dispersion: 2.6562, characteristic_dimension: 7.0026, tortuosity: 1.0, score: 0.3837}
  - name: convoy-easy-034
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [40.107, 12.505], heading: -2.904}
    target: {center: [8.816, 12.505], radius: 2.0}
    obstacles:
      - {center: [21.495, 7.27], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 4.635], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 21.27], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 24.24], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 27.21], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 30.18], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 33.15], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 36.12], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 39.09], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 42.06], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 45.03], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.495, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[40.107, 12.505], [8.816, 12.505]], planned_length: 31.291, driven_length: 29.424, optimal_time: 9.808, step_limit: 59, oracle_steps: 30, min_clearance: 3.0729, buffer: 1.0}
    metrics: {closest_obstacle: 3.235, average_visibility: 6.9123, dispersion: 0.8346, characteristic_dimension: 10.0001, tortuosity: 1.0, score: 0.233}
  - name: convoy-easy-035
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [42.161, 15.912], heading: 3.067}
    target: {center: [6.584, 15.912], radius: 2.0}
    obstacles:
      - {center: [22.891, 8.311], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 6.207], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 4.104], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 22.311], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 25.165], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 28.02], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 30.874], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 33.728], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 36.583], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 39.437], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 42.291], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 45.146], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [22.891, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[42.161, 15.912], [6.584, 15.912]], planned_length: 35.577, driven_length: 34.4968, optimal_time: 11.4989, step_limit: 69, oracle_steps: 35, min_clearance: 4.3375, buffer: 1.0}
    metrics: {closest_obstacle: 4.4007, average_visibility: 6.9497, dispersion: 1.0139, characteristic_dimension: 10.0109, tortuosity: 1.0, score: 0.1938}
  - name: convoy-easy-036
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [44.178, 11.246], heading: -2.719}
    target: {center: [12.68, 11.246], radius: 2.0}
    obstacles:
      - {center: [29.771, 6.44], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 4.22], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 20.44], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 23.196], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 25.952], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 28.708], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 31.464], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 34.22], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 36.976], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 39.732], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 42.488], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 45.244], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [29.771, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[44.178, 11.246], [12.68, 11.246]], planned_length: 31.498, driven_length: 30.2339, optimal_time: 10.078, step_limit: 61, oracle_steps: 31, min_clearance: 2.7798, buffer: 1.0}
    metrics: {closest_obstacle: 2.8063, average_visibility: 6.8899, dispersion: 0.8031, characteristic_dimension: 9.8068, tortuosity: 1.0, score: 0.252}
  - name: convoy-easy-037
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [6.323, 7.031], heading: -0.131}
    target: {center: [39.648, 7.031], radius: 2.0}
    obstacles:
      - {center: [21.991, 13.031], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 15.945], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 18.859], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 21.774], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 24.688], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 27.602], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 30.516], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 33.43], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 36.344], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 39.258], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 42.172], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 45.086], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.991, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[6.323, 7.031], [39.648, 7.031]], planned_length: 33.325, driven_length: 31.4879, optimal_time: 10.496, step_limit: 63, oracle_steps: 32, min_clearance: 3.1438, buffer: 1.0}
    metrics: {closest_obstacle: 3.0311, average_visibility: 6.869, dispersion: 1.2444, characteristic_dimension: 7.0314, tortuosity: 1.0, score: 0.3059}
  - name: convoy-easy-038
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [20.445, 43.196], heading: -1.233}
    target: {center: [20.445, 9.552], radius: 2.0}
    obstacles:
      - {center: [29.968, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [32.544, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [35.12, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [37.696, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [40.272, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.848, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.424, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [15.968, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [13.174, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [10.381, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.587, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.794, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 27.699], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[20.445, 43.196], [20.445, 9.552]], planned_length: 33.644, driven_length: 32.3322, optimal_time: 10.7774, step_limit: 65, oracle_steps: 33, min_clearance: 2.5143, buffer: 1.0}
    metrics: {closest_obstacle: 2.4809, average_visibility: 6.8834, dispersion: 0.7206, characteristic_dimension: 9.4858, tortuosity: 1.0, score: 0.2678}
  - name: convoy-easy-039
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [5.374, 44.166], heading: -0.009}
    target: {center: [39.711, 44.166], radius: 2.0}
    obstacles:
      - {center: [23.358, 47.899], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 33.899], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 31.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 28.1], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 25.2], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 22.3], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 19.4], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 16.5], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 13.6], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 10.7], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 7.8], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 4.9], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [23.358, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[5.374, 44.166], [39.711, 44.166]], planned_length: 34.337, driven_length: 33.0841, optimal_time: 11.028, step_limit: 67, oracle_steps: 54, min_clearance: 1.7293, buffer: 1.0}
    metrics: {closest_obstacle: 1.7356, average_visibility: 6.7272, dispersion: 2.2302, characteristic_dimension: 8.7378, tortuosity: 1.0, score: 0.3507}
  - name: convoy-easy-040
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [19.442, 44.871], heading: -1.982}
    target: {center: [19.442, 13.296], radius: 2.0}
    obstacles:
      - {center: [28.565, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.341, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.118, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.894, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.671, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.447, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.224, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [14.565, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [12.052, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.539, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [7.026, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.513, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 30.015], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[19.442, 44.871], [19.442, 13.296]], planned_length: 31.575, driven_length: 30.248, optimal_time: 10.0827, step_limit: 61, oracle_steps: 31, min_clearance: 2.8193, buffer: 1.0}
    metrics: {closest_obstacle: 2.8776, average_visibility: 6.8876, dispersion: 0.8438, characteristic_dimension: 9.8784, tortuosity: 1.0, score: 0.2492}
  - name: convoy-easy-041
    dim: 2
    family: convoy
    tier: easy
    step_limit: 69
    start: {position: [41.928, 34.876], heading: 2.679}
    target: {center: [6.493, 34.876], radius: 2.0}
    obstacles:
      - {center: [21.388, 26.209], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 23.519], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 20.829], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 18.139], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 15.449], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 12.759], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 10.07], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 7.38], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 4.69], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 2.0], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 40.209], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 42.806], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 45.403], radius: 2.0, velocity: [0.4, 0.0]}
      - {center: [21.388, 48.0], radius: 2.0, velocity: [0.4, 0.0]}
    oracle: {waypoints: [[41.928, 34.876], [6.493, 34.876]], planned_length: 35.435, driven_length: 34.1747, optimal_time: 11.3916, step_limit: 69, oracle_steps: 35, min_clearance: 3.2034, buffer: 1.0}
    metrics: {closest_obstacle: 3.3331, average_visibility: 6.9256, dispersion: 0.7832, characteristic_dimension: 10.0004, tortuosity: 1.0, score: 0.2278}
  - name: convoy-easy-042
    dim: 2
    family: convoy
    tier: easy
    step_limit: 59
    start: {position: [6.486, 27.983], heading: 0.172}
    target: {center: [37.089, 27.983], radius: 2.0}
    obstacles:
      - {center: [21.336, 33.761], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 36.609], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 39.457], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 42.305], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 45.152], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 48.0], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 19.761], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 16.801], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 13.841], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 10.881], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 7.92], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 4.96], radius: 2.0, velocity: [-0.4, 0.0]}
      - {center: [21.336, 2.0], radius: 2.0, velocity: [-0.4, 0.0]}
    oracle: {waypoints: [[6.486, 27.983], [37.089, 27.983]], planned_length: 30.603, driven_length: 29.4677, optimal_time: 9.8226, step_limit: 59, oracle_steps: 30, min_clearance: 3.8373, buffer: 1.0}
    metrics: {closest_obstacle: 3.7783, average_visibility: 6.929, dispersion: 1.1613, characteristic_dimension: 10.0017, tortuosity: 1.0, score: 0.2209}
  - name: convoy-easy-043
    dim: 2
    family: convoy
    tier: easy
    step_limit: 60
    start: {position: [15.136, 37.571], heading: -1.665}
    target: {center: [15.136, 6.773], radius: 2.0}
    obstacles:
      - {center: [18.805, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [21.725, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [24.644, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.564, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.483, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.403, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.322, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.242, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.161, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.081, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [5.805, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [3.903, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 18.763], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[15.136, 37.571], [15.136, 6.773]], planned_length: 30.798, driven_length: 29.5069, optimal_time: 9.8356, step_limit: 60, oracle_steps: 47, min_clearance: 1.628, buffer: 1.0}
    metrics: {closest_obstacle: 1.6734, average_visibility: 6.8666, dispersion: 0.624, characteristic_dimension: 8.6771, tortuosity: 1.0, score: 0.3099}
  - name: convoy-easy-044
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [20.998, 39.282], heading: -1.785}
    target: {center: [20.998, 7.807], radius: 2.0}
    obstacles:
      - {center: [28.478, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [31.267, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [34.056, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [36.845, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [39.633, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [42.422, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [45.211, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [48.0, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [14.478, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [11.983, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [9.487, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [6.991, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [4.496, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
      - {center: [2.0, 24.526], radius: 2.0, velocity: [-0.0, 0.4]}
    oracle: {waypoints: [[20.998, 39.282], [20.998, 7.807]], planned_length: 31.475, driven_length: 30.4417, optimal_time: 10.1472, step_limit: 61, oracle_steps: 31, min_clearance: 4.5695, buffer: 1.0}
    metrics: {closest_obstacle: 4.5205, average_visibility: 6.9454, dispersion: 1.1181, characteristic_dimension: 10.0036, tortuosity: 1.0, score: 0.1923}
  - name: convoy-easy-045
    dim: 2
    family: convoy
    tier: easy
    step_limit: 65
    start: {position: [31.584, 8.185], heading: 1.834}
    target: {center: [31.584, 42.168], radius: 2.0}
    obstacles:
      - {center: [24.768, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [21.922, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [19.076, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [16.23, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [13.384, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [10.538, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [7.692, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [4.846, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [2.0, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [38.768, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [41.076, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [43.384, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [45.692, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
      - {center: [48.0, 27.197], radius: 2.0, velocity: [0.0, -0.4]}
    oracle: {waypoints: [[31.584, 8.185], [31.584, 42.168]], planned_length: 33.983, driven_length: 32.4041, optimal_time: 10.8014, step_limit: 65, oracle_steps: 33, min_clearance: 4.6424, buffer: 1.0}
    metrics: {closest_obstacle: 4.8164, average_visibility: 6.9531, dispersion: 1.0073, characteristic_dimension: 10.0024, tortuosity: 1.0, score: 0.1786}
  - name: convoy-easy-046
    dim: 2
    family: convoy
    tier: easy
    step_limit: 67
    start: {position: [6.102, 43.658], heading: -1.213}
    target: {center: [6.102, 9.247], radius: 2.0}
    obstacles:
      - {center: [12.602, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [15.552, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [18.502, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [21.451, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [24.401, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.351, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.301, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.251, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.201, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.15, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.1, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.05, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 22.949], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[6.102, 43.658], [6.102, 9.247]], planned_length: 34.411, driven_length: 33.0119, optimal_time: 11.004, step_limit: 67, oracle_steps: 40, min_clearance: 2.1331, buffer: 1.0}
    metrics: {closest_obstacle: 2.1023, average_visibility: 6.7469, dispersion: 2.6331, characteristic_dimension: 6.6034, tortuosity: 1.0, score: 0.3856}
  - name: convoy-easy-047
    dim: 2
    family: convoy
    tier: easy
    step_limit: 63
    start: {position: [7.361, 7.986], heading: 1.653}
    target: {center: [7.361, 40.787], radius: 2.0}
    obstacles:
      - {center: [2.0, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.861, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.706, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.551, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.396, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.241, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.085, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.93, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.775, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.62, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.465, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.31, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.155, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 25.271], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[7.361, 7.986], [7.361, 40.787]], planned_length: 32.801, driven_length: 31.4968, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 3.3734, buffer: 1.0}
    metrics: {closest_obstacle: 3.361, average_visibility: 6.8913, dispersion: 1.2481, characteristic_dimension: 7.8611, tortuosity: 1.0, score: 0.2783}
  - name: convoy-easy-048
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [11.129, 39.167], heading: -1.441}
    target: {center: [11.129, 7.422], radius: 2.0}
    obstacles:
      - {center: [16.324, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [19.203, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.083, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [24.963, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.842, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.722, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.602, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.481, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.361, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.241, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.12, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [3.324, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 22.636], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[11.129, 39.167], [11.129, 7.422]], planned_length: 31.745, driven_length: 30.4881, optimal_time: 10.1627, step_limit: 61, oracle_steps: 31, min_clearance: 3.2281, buffer: 1.0}
    metrics: {closest_obstacle: 3.1992, average_visibility: 6.9078, dispersion: 1.0781, characteristic_dimension: 9.0217, tortuosity: 1.0, score: 0.2583}
  - name: convoy-easy-049
    dim: 2
    family: convoy
    tier: easy
    step_limit: 61
    start: {position: [9.896, 7.077], heading: 1.64}
    target: {center: [9.896, 39.301], radius: 2.0}
    obstacles:
      - {center: [2.743, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.743, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.676, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.608, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.541, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.473, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.405, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.338, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.27, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.203, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.135, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.068, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 22.615], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[9.896, 7.077], [9.896, 39.301]], planned_length: 32.224, driven_length: 30.4965, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 3.7846, buffer: 1.0}
    metrics: {closest_obstacle: 3.8471, average_visibility: 6.9216, dispersion: 1.0769, characteristic_dimension: 9.0004, tortuosity: 1.0, score: 0.2347}
