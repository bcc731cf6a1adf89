layouts:
  - name: crossing3d-easy-000
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [10.626, 20.407, 5.523], heading: 0.952, pitch: 0.0}
    target: {center: [40.277, 36.458, 13.547], radius: 2.0}
    obstacles:
      - {center: [21.636, 24.843, 12.204], radius: 2.138, velocity: [0.016, 0.199, -0.458]}
      - {center: [34.696, 26.425, 12.046], radius: 2.282, velocity: [-0.223, 0.443, -0.061]}
    oracle: {waypoints: [[10.626, 20.407, 5.523], [40.277, 36.458, 13.547]], planned_length: 34.6583, driven_length: 32.9181, optimal_time: 10.9727, step_limit: 66, oracle_steps: 53, min_clearance: 2.1223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9913, average_visibility: 6.8718, dispersion: 0.8857, characteristic_dimension: 9.1109, tortuosity: 1.0, trap_depth: 0.0, score: 0.2474}
  - name: crossing3d-easy-001
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 63
    start: {position: [33.56, 11.042, 33.223], heading: 2.31, pitch: 0.0}
    target: {center: [18.318, 38.306, 23.954], radius: 2.0}
    obstacles:
      - {center: [25.318, 23.431, 27.893], radius: 2.761, velocity: [0.303, 0.269, 0.293]}
      - {center: [18.698, 27.185, 22.123], radius: 2.3, velocity: [0.279, 0.265, 0.32]}
    oracle: {waypoints: [[33.56, 11.042, 33.223], [18.318, 38.306, 23.954]], planned_length: 32.5816, driven_length: 31.1502, optimal_time: 10.3834, step_limit: 63, oracle_steps: 53, min_clearance: 2.061, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9822, average_visibility: 6.8698, dispersion: 0.7576, characteristic_dimension: 9.2152, tortuosity: 1.0, trap_depth: 0.0, score: 0.2434}
  - name: crossing3d-easy-002
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [6.364, 6.391, 33.039], heading: 0.95, pitch: 0.0}
    target: {center: [17.734, 38.518, 25.324], radius: 2.0}
    obstacles:
      - {center: [4.675, 23.218, 27.941], radius: 2.602, velocity: [0.468, -0.14, 0.105]}
      - {center: [19.516, 27.396, 28.402], radius: 2.56, velocity: [-0.472, 0.149, -0.073]}
    oracle: {waypoints: [[6.364, 6.391, 33.039], [17.734, 38.518, 25.324]], planned_length: 34.942, driven_length: 33.4378, optimal_time: 11.1459, step_limit: 67, oracle_steps: 66, min_clearance: 2.0627, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9578, average_visibility: 6.9079, dispersion: 0.5059, characteristic_dimension: 8.9905, tortuosity: 1.0, trap_depth: 0.0, score: 0.2414}
  - name: crossing3d-easy-003
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 58
    start: {position: [43.647, 32.08, 28.254], heading: 2.709, pitch: 0.0}
    target: {center: [14.063, 35.066, 21.139], radius: 2.0}
    obstacles:
      - {center: [33.859, 33.867, 27.844], radius: 2.044, velocity: [0.088, -0.202, -0.449]}
      - {center: [21.931, 41.161, 22.859], radius: 2.495, velocity: [-0.05, -0.497, 0.0]}
    oracle: {waypoints: [[43.647, 32.08, 28.254], [14.063, 35.066, 21.139]], planned_length: 30.5737, driven_length: 28.952, optimal_time: 9.6507, step_limit: 58, oracle_steps: 52, min_clearance: 2.0306, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9452, average_visibility: 6.8191, dispersion: 0.9032, characteristic_dimension: 9.0228, tortuosity: 1.0, trap_depth: 0.0, score: 0.2517}
  - name: crossing3d-easy-004
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 61
    start: {position: [9.686, 8.536, 12.514], heading: -0.438, pitch: 0.0}
    target: {center: [40.973, 5.242, 18.41], radius: 2.0}
    obstacles:
      - {center: [20.089, 8.444, 14.036], radius: 2.235, velocity: [-0.083, -0.456, 0.187]}
      - {center: [31.528, 4.708, 13.575], radius: 2.837, velocity: [-0.058, 0.231, 0.439]}
    oracle: {waypoints: [[9.686, 8.536, 12.514], [40.973, 5.242, 18.41]], planned_length: 32.0076, driven_length: 30.493, optimal_time: 10.1643, step_limit: 61, oracle_steps: 43, min_clearance: 2.0038, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9554, average_visibility: 6.8144, dispersion: 1.5128, characteristic_dimension: 9.0081, tortuosity: 1.0, trap_depth: 0.0, score: 0.2644}
  - name: crossing3d-easy-005
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [23.235, 43.604, 21.127], heading: -2.124, pitch: 0.0}
    target: {center: [10.695, 12.185, 21.662], radius: 2.0}
    obstacles:
      - {center: [16.546, 33.686, 17.103], radius: 2.627, velocity: [0.242, -0.089, 0.428]}
      - {center: [16.686, 21.622, 17.261], radius: 2.682, velocity: [-0.201, 0.088, 0.449]}
    oracle: {waypoints: [[23.235, 43.604, 21.127], [10.695, 12.185, 21.662]], planned_length: 33.8333, driven_length: 32.5099, optimal_time: 10.8366, step_limit: 66, oracle_steps: 60, min_clearance: 2.0618, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9898, average_visibility: 6.9109, dispersion: 0.4526, characteristic_dimension: 9.0281, tortuosity: 1.0, trap_depth: 0.0, score: 0.2387}
  - name: crossing3d-easy-006
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 57
    start: {position: [41.215, 35.162, 29.295], heading: -2.224, pitch: 0.0}
    target: {center: [33.579, 6.437, 24.936], radius: 2.0}
    obstacles:
      - {center: [33.592, 21.887, 29.603], radius: 2.674, velocity: [0.421, -0.072, -0.26]}
      - {center: [34.321, 19.088, 24.505], radius: 2.012, velocity: [0.35, -0.143, 0.327]}
    oracle: {waypoints: [[41.215, 35.162, 29.295], [33.579, 6.437, 24.936]], planned_length: 30.0406, driven_length: 28.4989, optimal_time: 9.4996, step_limit: 57, oracle_steps: 52, min_clearance: 2.0642, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9817, average_visibility: 6.9042, dispersion: 0.6393, characteristic_dimension: 9.2591, tortuosity: 1.0, trap_depth: 0.0, score: 0.2395}
  - name: crossing3d-easy-007
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 63
    start: {position: [39.535, 26.473, 40.466], heading: -2.45, pitch: 0.0}
    target: {center: [14.746, 8.396, 30.076], radius: 2.0}
    obstacles:
      - {center: [31.242, 23.131, 32.587], radius: 2.257, velocity: [0.007, -0.257, 0.429]}
      - {center: [28.508, 11.297, 32.897], radius: 2.95, velocity: [-0.317, 0.369, 0.115]}
    oracle: {waypoints: [[39.535, 26.473, 40.466], [14.746, 8.396, 30.076]], planned_length: 32.3917, driven_length: 31.4812, optimal_time: 10.4937, step_limit: 63, oracle_steps: 59, min_clearance: 2.14, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9564, average_visibility: 6.8629, dispersion: 0.7786, characteristic_dimension: 9.0279, tortuosity: 1.0, trap_depth: 0.0, score: 0.2477}
  - name: crossing3d-easy-008
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 60
    start: {position: [41.88, 39.041, 19.678], heading: -1.511, pitch: 0.0}
    target: {center: [37.787, 8.703, 26.484], radius: 2.0}
    obstacles:
      - {center: [40.754, 26.832, 23.791], radius: 2.034, velocity: [-0.19, -0.077, -0.456]}
      - {center: [34.703, 19.48, 19.204], radius: 2.435, velocity: [0.347, 0.034, 0.359]}
    oracle: {waypoints: [[41.88, 39.041, 19.678], [37.787, 8.703, 26.484]], planned_length: 31.3603, driven_length: 29.7807, optimal_time: 9.9269, step_limit: 60, oracle_steps: 55, min_clearance: 2.0654, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9792, average_visibility: 6.9127, dispersion: 0.6299, characteristic_dimension: 8.9905, tortuosity: 1.0, trap_depth: 0.0, score: 0.2432}
  - name: crossing3d-easy-009
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 61
    start: {position: [43.871, 28.766, 6.029], heading: 2.471, pitch: 0.0}
    target: {center: [15.572, 40.744, 13.845], radius: 2.0}
    obstacles:
      - {center: [32.589, 37.237, 13.948], radius: 2.049, velocity: [-0.21, -0.248, -0.38]}
      - {center: [22.854, 42.46, 7.078], radius: 2.65, velocity: [-0.042, -0.339, 0.365]}
    oracle: {waypoints: [[43.871, 28.766, 6.029], [15.572, 40.744, 13.845]], planned_length: 31.708, driven_length: 30.2535, optimal_time: 10.0845, step_limit: 61, oracle_steps: 54, min_clearance: 2.1617, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0353, average_visibility: 6.8878, dispersion: 0.7552, characteristic_dimension: 9.3599, tortuosity: 1.0, trap_depth: 0.0, score: 0.2392}
  - name: crossing3d-easy-010
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [8.801, 17.834, 36.067], heading: -0.18, pitch: 0.0}
    target: {center: [42.274, 21.662, 34.401], radius: 2.0}
    obstacles:
      - {center: [24.013, 21.657, 37.968], radius: 2.921, velocity: [0.015, -0.307, -0.394]}
      - {center: [31.642, 15.134, 37.383], radius: 2.816, velocity: [-0.062, 0.45, -0.208]}
    oracle: {waypoints: [[8.801, 17.834, 36.067], [42.274, 21.662, 34.401]], planned_length: 33.7323, driven_length: 31.8934, optimal_time: 10.6311, step_limit: 64, oracle_steps: 53, min_clearance: 2.0158, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9358, average_visibility: 6.8357, dispersion: 0.7892, characteristic_dimension: 9.0048, tortuosity: 1.0, trap_depth: 0.0, score: 0.2495}
  - name: crossing3d-easy-011
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 69
    start: {position: [11.967, 42.66, 20.191], heading: -1.781, pitch: 0.0}
    target: {center: [8.779, 7.242, 25.374], radius: 2.0}
    obstacles:
      - {center: [16.159, 31.25, 21.167], radius: 2.226, velocity: [-0.494, 0.053, 0.058]}
      - {center: [12.895, 19.968, 20.599], radius: 2.875, velocity: [-0.355, 0.082, 0.343]}
    oracle: {waypoints: [[11.967, 42.66, 20.191], [8.779, 7.242, 25.374]], planned_length: 35.9369, driven_length: 34.3303, optimal_time: 11.4434, step_limit: 69, oracle_steps: 62, min_clearance: 2.1082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0545, average_visibility: 6.9182, dispersion: 0.4644, characteristic_dimension: 9.1126, tortuosity: 1.0, trap_depth: 0.0, score: 0.2355}
  - name: crossing3d-easy-012
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [37.379, 13.039, 16.238], heading: 2.996, pitch: 0.0}
    target: {center: [5.471, 20.345, 24.091], radius: 2.0}
    obstacles:
      - {center: [24.666, 18.502, 16.573], radius: 2.139, velocity: [0.012, -0.34, 0.366]}
      - {center: [19.371, 24.203, 20.574], radius: 2.043, velocity: [-0.104, -0.488, 0.032]}
    oracle: {waypoints: [[37.379, 13.039, 16.238], [5.471, 20.345, 24.091]], planned_length: 33.6626, driven_length: 31.9502, optimal_time: 10.6501, step_limit: 64, oracle_steps: 56, min_clearance: 2.0653, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.97, average_visibility: 6.8598, dispersion: 0.7696, characteristic_dimension: 9.0116, tortuosity: 1.0, trap_depth: 0.0, score: 0.2474}
  - name: crossing3d-easy-013
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [5.905, 33.373, 35.288], heading: 0.453, pitch: 0.0}
    target: {center: [38.02, 43.177, 32.598], radius: 2.0}
    obstacles:
      - {center: [19.561, 31.281, 34.635], radius: 2.999, velocity: [-0.148, 0.477, -0.029]}
      - {center: [26.315, 43.704, 40.423], radius: 2.854, velocity: [0.039, -0.246, -0.434]}
    oracle: {waypoints: [[5.905, 33.373, 35.288], [38.02, 43.177, 32.598]], planned_length: 33.6857, driven_length: 32.6098, optimal_time: 10.8699, step_limit: 66, oracle_steps: 65, min_clearance: 2.0848, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9852, average_visibility: 6.8299, dispersion: 0.8088, characteristic_dimension: 8.9959, tortuosity: 1.0, trap_depth: 0.0, score: 0.2487}
  - name: crossing3d-easy-014
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 65
    start: {position: [42.065, 15.888, 35.482], heading: 2.525, pitch: 0.0}
    target: {center: [21.933, 43.01, 33.974], radius: 2.0}
    obstacles:
      - {center: [31.706, 27.743, 35.305], radius: 2.998, velocity: [0.376, 0.268, -0.192]}
      - {center: [33.499, 34.661, 32.169], radius: 2.357, velocity: [-0.357, -0.251, 0.244]}
    oracle: {waypoints: [[42.065, 15.888, 35.482], [21.933, 43.01, 33.974]], planned_length: 33.8109, driven_length: 32.3728, optimal_time: 10.7909, step_limit: 65, oracle_steps: 50, min_clearance: 2.0683, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0064, average_visibility: 6.8732, dispersion: 0.7981, characteristic_dimension: 7.3274, tortuosity: 1.0, trap_depth: 0.0, score: 0.2721}
  - name: crossing3d-easy-015
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [12.513, 32.855, 33.992], heading: -0.956, pitch: 0.0}
    target: {center: [34.501, 7.783, 41.489], radius: 2.0}
    obstacles:
      - {center: [18.946, 19.726, 41.006], radius: 2.17, velocity: [0.319, 0.178, -0.342]}
      - {center: [27.354, 16.424, 44.213], radius: 2.144, velocity: [0.048, -0.103, -0.487]}
    oracle: {waypoints: [[12.513, 32.855, 33.992], [34.501, 7.783, 41.489]], planned_length: 34.1801, driven_length: 32.5785, optimal_time: 10.8595, step_limit: 66, oracle_steps: 56, min_clearance: 2.0846, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9559, average_visibility: 6.9342, dispersion: 0.4638, characteristic_dimension: 9.0304, tortuosity: 1.0, trap_depth: 0.0, score: 0.2394}
  - name: crossing3d-easy-016
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 59
    start: {position: [20.39, 34.812, 22.887], heading: -1.505, pitch: 0.0}
    target: {center: [35.845, 9.73, 31.242], radius: 2.0}
    obstacles:
      - {center: [28.343, 27.136, 28.385], radius: 2.05, velocity: [-0.276, -0.274, -0.314]}
      - {center: [31.073, 19.706, 25.115], radius: 2.926, velocity: [-0.226, 0.009, 0.446]}
    oracle: {waypoints: [[20.39, 34.812, 22.887], [35.845, 9.73, 31.242]], planned_length: 30.623, driven_length: 29.3163, optimal_time: 9.7721, step_limit: 59, oracle_steps: 49, min_clearance: 2.1037, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9727, average_visibility: 6.8919, dispersion: 0.6452, characteristic_dimension: 9.1122, tortuosity: 1.0, trap_depth: 0.0, score: 0.2424}
  - name: crossing3d-easy-017
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [6.968, 8.069, 28.45], heading: -0.222, pitch: 0.0}
    target: {center: [40.029, 17.364, 21.229], radius: 2.0}
    obstacles:
      - {center: [18.25, 13.616, 27.357], radius: 2.164, velocity: [0.06, -0.42, -0.265]}
      - {center: [26.301, 19.792, 26.729], radius: 2.242, velocity: [0.081, -0.449, -0.205]}
    oracle: {waypoints: [[6.968, 8.069, 28.45], [40.029, 17.364, 21.229]], planned_length: 35.0937, driven_length: 33.366, optimal_time: 11.122, step_limit: 67, oracle_steps: 56, min_clearance: 2.0557, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9654, average_visibility: 6.9009, dispersion: 0.6808, characteristic_dimension: 9.1542, tortuosity: 1.0, trap_depth: 0.0, score: 0.2425}
  - name: crossing3d-easy-018
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 63
    start: {position: [6.14, 18.071, 31.301], heading: -0.318, pitch: 0.0}
    target: {center: [36.615, 23.167, 20.799], radius: 2.0}
    obstacles:
      - {center: [15.349, 18.989, 28.504], radius: 2.36, velocity: [-0.147, 0.424, -0.221]}
      - {center: [25.98, 24.821, 23.755], radius: 2.175, velocity: [0.104, -0.484, 0.068]}
    oracle: {waypoints: [[6.14, 18.071, 31.301], [36.615, 23.167, 20.799]], planned_length: 32.6341, driven_length: 31.3536, optimal_time: 10.4512, step_limit: 63, oracle_steps: 43, min_clearance: 2.0531, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0235, average_visibility: 6.899, dispersion: 0.6768, characteristic_dimension: 9.0982, tortuosity: 1.0, trap_depth: 0.0, score: 0.2416}
  - name: crossing3d-easy-019
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 65
    start: {position: [7.468, 5.601, 16.773], heading: 1.048, pitch: 0.0}
    target: {center: [33.35, 23.449, 6.006], radius: 2.0}
    obstacles:
      - {center: [14.689, 12.077, 13.016], radius: 2.555, velocity: [0.312, -0.357, 0.158]}
      - {center: [24.08, 18.752, 5.694], radius: 2.274, velocity: [0.226, -0.062, 0.442]}
    oracle: {waypoints: [[7.468, 5.601, 16.773], [33.35, 23.449, 6.006]], planned_length: 33.2319, driven_length: 32.0436, optimal_time: 10.6812, step_limit: 65, oracle_steps: 46, min_clearance: 2.1147, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0133, average_visibility: 6.8674, dispersion: 0.9751, characteristic_dimension: 9.0729, tortuosity: 1.0, trap_depth: 0.0, score: 0.2492}
  - name: crossing3d-easy-020
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 65
    start: {position: [21.854, 13.144, 17.17], heading: 1.004, pitch: 0.0}
    target: {center: [43.163, 39.028, 19.697], radius: 2.0}
    obstacles:
      - {center: [29.026, 20.729, 17.294], radius: 2.154, velocity: [-0.3, 0.214, 0.338]}
      - {center: [39.482, 32.088, 15.026], radius: 2.386, velocity: [-0.161, 0.087, 0.465]}
    oracle: {waypoints: [[21.854, 13.144, 17.17], [43.163, 39.028, 19.697]], planned_length: 33.622, driven_length: 32.0961, optimal_time: 10.6987, step_limit: 65, oracle_steps: 43, min_clearance: 1.9841, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8842, average_visibility: 6.8942, dispersion: 0.5735, characteristic_dimension: 9.0797, tortuosity: 1.0, trap_depth: 0.0, score: 0.244}
  - name: crossing3d-easy-021
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 59
    start: {position: [11.852, 20.949, 17.898], heading: 0.062, pitch: 0.0}
    target: {center: [40.291, 28.863, 27.264], radius: 2.0}
    obstacles:
      - {center: [24.775, 25.033, 17.577], radius: 2.051, velocity: [-0.131, -0.091, 0.474]}
      - {center: [28.972, 23.047, 30.326], radius: 2.108, velocity: [0.088, 0.211, -0.445]}
    oracle: {waypoints: [[11.852, 20.949, 17.898], [40.291, 28.863, 27.264]], planned_length: 30.9698, driven_length: 29.496, optimal_time: 9.832, step_limit: 59, oracle_steps: 55, min_clearance: 2.0356, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.944, average_visibility: 6.865, dispersion: 0.7147, characteristic_dimension: 8.9578, tortuosity: 1.0, trap_depth: 0.0, score: 0.2477}
  - name: crossing3d-easy-022
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 62
    start: {position: [39.61, 19.713, 5.2], heading: 2.161, pitch: 0.0}
    target: {center: [14.314, 39.216, 7.011], radius: 2.0}
    obstacles:
      - {center: [28.553, 24.831, 4.499], radius: 2.051, velocity: [0.282, 0.345, 0.226]}
      - {center: [25.63, 36.056, 8.14], radius: 2.136, velocity: [-0.292, -0.362, -0.184]}
    oracle: {waypoints: [[39.61, 19.713, 5.2], [14.314, 39.216, 7.011]], planned_length: 31.9927, driven_length: 30.5296, optimal_time: 10.1765, step_limit: 62, oracle_steps: 48, min_clearance: 2.0516, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9875, average_visibility: 6.819, dispersion: 2.1137, characteristic_dimension: 9.0065, tortuosity: 1.0, trap_depth: 0.0, score: 0.2759}
  - name: crossing3d-easy-023
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [39.436, 8.877, 5.387], heading: 1.816, pitch: 0.0}
    target: {center: [18.15, 34.589, 7.17], radius: 2.0}
    obstacles:
      - {center: [36.064, 19.602, 6.476], radius: 2.703, velocity: [-0.384, -0.314, -0.062]}
      - {center: [21.647, 21.22, 9.494], radius: 2.302, velocity: [0.335, 0.293, -0.228]}
    oracle: {waypoints: [[39.436, 8.877, 5.387], [18.15, 34.589, 7.17]], planned_length: 33.4272, driven_length: 31.689, optimal_time: 10.563, step_limit: 64, oracle_steps: 58, min_clearance: 2.0636, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9562, average_visibility: 6.7998, dispersion: 2.0049, characteristic_dimension: 9.0069, tortuosity: 1.0, trap_depth: 0.0, score: 0.275}
  - name: crossing3d-easy-024
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 60
    start: {position: [9.794, 41.731, 42.175], heading: -0.467, pitch: 0.0}
    target: {center: [27.873, 17.115, 42.172], radius: 2.0}
    obstacles:
      - {center: [13.249, 28.042, 40.095], radius: 2.177, velocity: [0.375, 0.276, 0.182]}
      - {center: [26.135, 25.741, 44.168], radius: 2.227, velocity: [-0.355, -0.261, -0.237]}
    oracle: {waypoints: [[9.794, 41.731, 42.175], [27.873, 17.115, 42.172]], planned_length: 30.5417, driven_length: 29.6002, optimal_time: 9.8667, step_limit: 60, oracle_steps: 57, min_clearance: 2.0971, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0219, average_visibility: 6.9219, dispersion: 0.4301, characteristic_dimension: 9.0736, tortuosity: 1.0, trap_depth: 0.0, score: 0.2363}
  - name: crossing3d-easy-025
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [16.389, 13.544, 42.712], heading: 1.182, pitch: 0.0}
    target: {center: [20.163, 44.935, 33.411], radius: 2.0}
    obstacles:
      - {center: [20.278, 23.287, 37.839], radius: 2.373, velocity: [-0.403, 0.128, 0.268]}
      - {center: [21.676, 37.981, 41.653], radius: 2.337, velocity: [-0.195, -0.109, -0.447]}
    oracle: {waypoints: [[16.389, 13.544, 42.712], [20.163, 44.935, 33.411]], planned_length: 32.9567, driven_length: 31.7971, optimal_time: 10.599, step_limit: 64, oracle_steps: 52, min_clearance: 2.1207, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0288, average_visibility: 6.8608, dispersion: 0.7218, characteristic_dimension: 9.1362, tortuosity: 1.0, trap_depth: 0.0, score: 0.2427}
  - name: crossing3d-easy-026
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 65
    start: {position: [39.225, 25.985, 21.188], heading: -2.272, pitch: 0.0}
    target: {center: [8.478, 13.497, 14.777], radius: 2.0}
    obstacles:
      - {center: [25.713, 19.054, 18.463], radius: 2.476, velocity: [-0.174, 0.464, -0.07]}
      - {center: [16.688, 23.927, 11.243], radius: 2.163, velocity: [0.085, -0.374, 0.32]}
    oracle: {waypoints: [[39.225, 25.985, 21.188], [8.478, 13.497, 14.777]], planned_length: 33.7998, driven_length: 32.2334, optimal_time: 10.7445, step_limit: 65, oracle_steps: 61, min_clearance: 2.0443, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9764, average_visibility: 6.8802, dispersion: 0.6277, characteristic_dimension: 9.0202, tortuosity: 1.0, trap_depth: 0.0, score: 0.2436}
  - name: crossing3d-easy-027
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [12.047, 43.266, 33.267], heading: 0.339, pitch: 0.0}
    target: {center: [42.65, 44.772, 26.782], radius: 2.0}
    obstacles:
      - {center: [23.562, 46.483, 36.204], radius: 2.018, velocity: [-0.081, -0.228, -0.437]}
      - {center: [33.168, 46.41, 36.71], radius: 2.909, velocity: [-0.093, -0.135, -0.472]}
    oracle: {waypoints: [[12.047, 43.266, 33.267], [21.75, 39.75, 33.25], [32.75, 39.75, 33.25], [34.75, 39.75, 31.75], [42.65, 44.772, 26.782]], planned_length: 34.4181, driven_length: 33.1955, optimal_time: 11.0652, step_limit: 67, oracle_steps: 38, min_clearance: 2.3967, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.5646, average_visibility: 6.8486, dispersion: 1.0695, characteristic_dimension: 9.5662, tortuosity: 1.099, trap_depth: 0.0, score: 0.2425}
  - name: crossing3d-easy-028
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 59
    start: {position: [13.477, 40.41, 8.689], heading: -1.152, pitch: 0.0}
    target: {center: [30.121, 15.313, 6.231], radius: 2.0}
    obstacles:
      - {center: [19.139, 31.352, 3.722], radius: 2.705, velocity: [0.052, -0.014, 0.497]}
      - {center: [21.27, 22.026, 6.738], radius: 2.019, velocity: [0.417, 0.272, 0.047]}
    oracle: {waypoints: [[13.477, 40.41, 8.689], [30.121, 15.313, 6.231]], planned_length: 30.2146, driven_length: 29.2402, optimal_time: 9.7467, step_limit: 59, oracle_steps: 54, min_clearance: 2.0503, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9679, average_visibility: 6.8763, dispersion: 1.1093, characteristic_dimension: 9.0667, tortuosity: 1.0, trap_depth: 0.0, score: 0.2533}
  - name: crossing3d-easy-029
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [31.564, 38.677, 10.204], heading: -1.19, pitch: 0.0}
    target: {center: [40.163, 6.797, 14.241], radius: 2.0}
    obstacles:
      - {center: [33.228, 25.174, 18.228], radius: 2.467, velocity: [0.155, -0.018, -0.475]}
      - {center: [39.277, 15.33, 19.009], radius: 2.347, velocity: [-0.096, -0.087, -0.483]}
    oracle: {waypoints: [[31.564, 38.677, 10.204], [40.163, 6.797, 14.241]], planned_length: 33.2652, driven_length: 31.507, optimal_time: 10.5023, step_limit: 64, oracle_steps: 62, min_clearance: 2.1033, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9736, average_visibility: 6.9086, dispersion: 0.642, characteristic_dimension: 9.0383, tortuosity: 1.0, trap_depth: 0.0, score: 0.243}
  - name: crossing3d-easy-030
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [11.986, 12.899, 32.745], heading: 0.598, pitch: 0.0}
    target: {center: [43.185, 19.174, 24.776], radius: 2.0}
    obstacles:
      - {center: [21.081, 17.854, 32.491], radius: 2.627, velocity: [0.012, -0.415, -0.279]}
      - {center: [30.834, 18.604, 24.115], radius: 2.855, velocity: [0.151, -0.205, 0.43]}
    oracle: {waypoints: [[11.986, 12.899, 32.745], [43.185, 19.174, 24.776]], planned_length: 32.8064, driven_length: 31.5372, optimal_time: 10.5124, step_limit: 64, oracle_steps: 56, min_clearance: 2.0456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9797, average_visibility: 6.9244, dispersion: 0.6466, characteristic_dimension: 9.1037, tortuosity: 1.0, trap_depth: 0.0, score: 0.2416}
  - name: crossing3d-easy-031
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 60
    start: {position: [42.948, 11.93, 43.18], heading: -2.861, pitch: 0.0}
    target: {center: [12.643, 14.447, 37.039], radius: 2.0}
    obstacles:
      - {center: [29.831, 17.268, 37.388], radius: 2.232, velocity: [-0.091, -0.402, 0.283]}
      - {center: [23.224, 19.598, 43.451], radius: 2.21, velocity: [0.024, -0.411, -0.284]}
    oracle: {waypoints: [[42.948, 11.93, 43.18], [12.643, 14.447, 37.039]], planned_length: 31.0232, driven_length: 29.738, optimal_time: 9.9127, step_limit: 60, oracle_steps: 57, min_clearance: 2.0694, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0134, average_visibility: 6.9113, dispersion: 0.5185, characteristic_dimension: 9.1273, tortuosity: 1.0, trap_depth: 0.0, score: 0.2379}
  - name: crossing3d-easy-032
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [9.481, 38.779, 38.296], heading: -1.094, pitch: 0.0}
    target: {center: [20.438, 7.06, 43.98], radius: 2.0}
    obstacles:
      - {center: [16.722, 27.989, 40.052], radius: 2.847, velocity: [-0.473, -0.154, 0.054]}
      - {center: [14.55, 17.563, 45.938], radius: 2.152, velocity: [0.251, 0.009, -0.433]}
    oracle: {waypoints: [[9.481, 38.779, 38.296], [20.438, 7.06, 43.98]], planned_length: 34.0361, driven_length: 32.9915, optimal_time: 10.9972, step_limit: 66, oracle_steps: 54, min_clearance: 2.0437, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9835, average_visibility: 6.8622, dispersion: 0.8357, characteristic_dimension: 9.0527, tortuosity: 1.0, trap_depth: 0.0, score: 0.2477}
  - name: crossing3d-easy-033
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [13.376, 42.673, 30.852], heading: -1.653, pitch: 0.0}
    target: {center: [5.669, 9.095, 34.967], radius: 2.0}
    obstacles:
      - {center: [11.126, 26.543, 26.081], radius: 2.042, velocity: [-0.088, 0.08, 0.486]}
      - {center: [4.547, 20.295, 27.143], radius: 2.135, velocity: [0.248, -0.004, 0.434]}
    oracle: {waypoints: [[13.376, 42.673, 30.852], [5.669, 9.095, 34.967]], planned_length: 34.696, driven_length: 33.2461, optimal_time: 11.082, step_limit: 67, oracle_steps: 62, min_clearance: 2.0454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9709, average_visibility: 6.8969, dispersion: 0.8095, characteristic_dimension: 9.1232, tortuosity: 1.0, trap_depth: 0.0, score: 0.2456}
  - name: crossing3d-easy-034
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [5.82, 7.531, 41.057], heading: 0.016, pitch: 0.0}
    target: {center: [37.446, 17.149, 32.206], radius: 2.0}
    obstacles:
      - {center: [15.441, 11.312, 40.527], radius: 2.409, velocity: [-0.064, -0.205, -0.452]}
      - {center: [27.308, 16.925, 43.319], radius: 2.092, velocity: [-0.071, -0.187, -0.458]}
    oracle: {waypoints: [[5.82, 7.531, 41.057], [37.446, 17.149, 32.206]], planned_length: 34.2206, driven_length: 33.2571, optimal_time: 11.0857, step_limit: 67, oracle_steps: 63, min_clearance: 2.0527, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9754, average_visibility: 6.8618, dispersion: 0.628, characteristic_dimension: 9.0299, tortuosity: 1.0, trap_depth: 0.0, score: 0.2439}
  - name: crossing3d-easy-035
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 61
    start: {position: [39.206, 32.101, 35.102], heading: -2.625, pitch: 0.0}
    target: {center: [9.91, 28.143, 44.752], radius: 2.0}
    obstacles:
      - {center: [30.517, 31.705, 39.016], radius: 2.843, velocity: [-0.083, -0.313, -0.381]}
      - {center: [20.35, 29.726, 44.724], radius: 2.49, velocity: [-0.15, -0.047, -0.475]}
    oracle: {waypoints: [[39.206, 32.101, 35.102], [9.91, 28.143, 44.752]], planned_length: 31.0973, driven_length: 30.0952, optimal_time: 10.0317, step_limit: 61, oracle_steps: 46, min_clearance: 2.084, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9717, average_visibility: 6.8624, dispersion: 1.0476, characteristic_dimension: 9.1905, tortuosity: 1.0, trap_depth: 0.0, score: 0.2503}
  - name: crossing3d-easy-036
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 67
    start: {position: [5.635, 36.957, 33.272], heading: -0.518, pitch: 0.0}
    target: {center: [39.173, 26.7, 34.896], radius: 2.0}
    obstacles:
      - {center: [19.992, 35.658, 34.074], radius: 2.283, velocity: [-0.145, -0.478, -0.025]}
      - {center: [24.865, 27.912, 36.236], radius: 2.662, velocity: [0.134, 0.396, -0.274]}
    oracle: {waypoints: [[5.635, 36.957, 33.272], [39.173, 26.7, 34.896]], planned_length: 35.109, driven_length: 33.3533, optimal_time: 11.1178, step_limit: 67, oracle_steps: 49, min_clearance: 2.0625, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0047, average_visibility: 6.8779, dispersion: 0.7793, characteristic_dimension: 9.0105, tortuosity: 1.0, trap_depth: 0.0, score: 0.2461}
  - name: crossing3d-easy-037
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 66
    start: {position: [13.656, 30.388, 6.681], heading: -0.636, pitch: 0.0}
    target: {center: [36.255, 11.204, 12.141], radius: 2.0}
    obstacles:
      - {center: [26.194, 26.012, 5.311], radius: 2.74, velocity: [-0.3, -0.269, 0.295]}
      - {center: [27.164, 13.486, 5.457], radius: 2.077, velocity: [0.152, 0.287, 0.38]}
    oracle: {waypoints: [[13.656, 30.388, 6.681], [21.75, 24.75, 14.75], [28.75, 17.75, 16.25], [30.25, 16.25, 16.25], [36.255, 11.204, 12.141]], planned_length: 33.7325, driven_length: 32.7236, optimal_time: 10.9079, step_limit: 66, oracle_steps: 42, min_clearance: 2.4089, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.6758, average_visibility: 6.91, dispersion: 0.652, characteristic_dimension: 9.7792, tortuosity: 1.1191, trap_depth: 0.0, score: 0.2285}
  - name: crossing3d-easy-038
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 64
    start: {position: [32.302, 18.467, 20.316], heading: 2.08, pitch: 0.0}
    target: {center: [10.882, 42.181, 12.094], radius: 2.0}
    obstacles:
      - {center: [21.845, 23.669, 18.924], radius: 2.343, velocity: [0.379, 0.291, -0.147]}
      - {center: [19.862, 38.028, 22.2], radius: 2.063, velocity: [-0.096, -0.236, -0.43]}
    oracle: {waypoints: [[32.302, 18.467, 20.316], [10.882, 42.181, 12.094]], planned_length: 32.9965, driven_length: 31.5825, optimal_time: 10.5275, step_limit: 64, oracle_steps: 61, min_clearance: 2.0337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9774, average_visibility: 6.8605, dispersion: 0.6917, characteristic_dimension: 9.0024, tortuosity: 1.0, trap_depth: 0.0, score: 0.2457}
  - name: crossing3d-easy-039
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 62
    start: {position: [42.339, 27.117, 18.702], heading: -2.905, pitch: 0.0}
    target: {center: [11.027, 31.168, 25.097], radius: 2.0}
    obstacles:
      - {center: [29.44, 23.149, 20.906], radius: 2.392, velocity: [0.069, 0.495, 0.024]}
      - {center: [22.639, 24.244, 23.395], radius: 2.901, velocity: [0.049, 0.492, -0.072]}
    oracle: {waypoints: [[42.339, 27.117, 18.702], [11.027, 31.168, 25.097]], planned_length: 32.2141, driven_length: 30.7057, optimal_time: 10.2352, step_limit: 62, oracle_steps: 59, min_clearance: 2.0755, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0259, average_visibility: 6.8475, dispersion: 0.759, characteristic_dimension: 9.0835, tortuosity: 1.0, trap_depth: 0.0, score: 0.2447}
  - name: crossing3d-easy-040
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 69
    start: {position: [33.873, 43.094, 15.079], heading: -1.487, pitch: 0.0}
    target: {center: [39.248, 12.186, 9.54], radius: 2.0}
    obstacles:
      - {center: [41.294, 32.659, 12.872], radius: 2.673, velocity: [-0.492, -0.088, 0.015]}
      - {center: [45.956, 21.885, 13.588], radius: 2.867, velocity: [-0.475, -0.057, -0.144]}
    oracle: {waypoints: [[33.873, 43.094, 15.079], [33.75, 33.75, 8.25], [33.75, 30.25, 7.75], [33.75, 19.75, 7.25], [35.75, 17.25, 7.25], [39.248, 12.186, 9.54]], planned_length: 35.39, driven_length: 34.4541, optimal_time: 11.4847, step_limit: 69, oracle_steps: 44, min_clearance: 2.2744, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.2008, average_visibility: 6.8934, dispersion: 0.6807, characteristic_dimension: 9.4038, tortuosity: 1.1109, trap_depth: 0.0, score: 0.2484}
  - name: crossing3d-easy-041
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 69
    start: {position: [39.573, 16.706, 25.015], heading: -3.015, pitch: 0.0}
    target: {center: [7.553, 7.24, 13.488], radius: 2.0}
    obstacles:
      - {center: [28.565, 19.404, 21.696], radius: 2.644, velocity: [0.143, -0.479, -0.005]}
      - {center: [18.761, 9.946, 11.497], radius: 2.996, velocity: [-0.17, 0.003, 0.47]}
    oracle: {waypoints: [[39.573, 16.706, 25.015], [7.553, 7.24, 13.488]], planned_length: 35.3236, driven_length: 34.2149, optimal_time: 11.405, step_limit: 69, oracle_steps: 66, min_clearance: 2.1013, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0373, average_visibility: 6.8988, dispersion: 0.6107, characteristic_dimension: 9.0579, tortuosity: 1.0, trap_depth: 0.0, score: 0.2404}
  - name: crossing3d-easy-042
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 59
    start: {position: [35.441, 21.606, 43.397], heading: -3.052, pitch: 0.0}
    target: {center: [8.776, 8.737, 36.259], radius: 2.0}
    obstacles:
      - {center: [22.744, 18.233, 35.375], radius: 2.091, velocity: [0.007, -0.253, 0.431]}
      - {center: [19.537, 11.073, 39.134], radius: 2.578, velocity: [-0.204, 0.453, -0.054]}
    oracle: {waypoints: [[35.441, 21.606, 43.397], [8.776, 8.737, 36.259]], planned_length: 30.4563, driven_length: 29.0971, optimal_time: 9.699, step_limit: 59, oracle_steps: 53, min_clearance: 2.1089, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9526, average_visibility: 6.9464, dispersion: 0.5528, characteristic_dimension: 9.0843, tortuosity: 1.0, trap_depth: 0.0, score: 0.2402}
  - name: crossing3d-easy-043
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 59
    start: {position: [23.36, 14.288, 29.795], heading: 1.746, pitch: 0.0}
    target: {center: [30.888, 42.492, 40.065], radius: 2.0}
    obstacles:
      - {center: [25.438, 25.913, 33.577], radius: 2.873, velocity: [0.443, -0.174, 0.152]}
      - {center: [36.91, 34.192, 35.815], radius: 2.895, velocity: [-0.48, 0.089, 0.107]}
    oracle: {waypoints: [[23.36, 14.288, 29.795], [30.888, 42.492, 40.065]], planned_length: 30.9453, driven_length: 29.2184, optimal_time: 9.7395, step_limit: 59, oracle_steps: 59, min_clearance: 2.0409, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9538, average_visibility: 6.795, dispersion: 0.9173, characteristic_dimension: 8.957, tortuosity: 1.0, trap_depth: 0.0, score: 0.2533}
  - name: crossing3d-easy-044
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 65
    start: {position: [8.293, 36.996, 21.022], heading: -1.751, pitch: 0.0}
    target: {center: [18.095, 6.74, 11.712], radius: 2.0}
    obstacles:
      - {center: [8.016, 20.826, 20.301], radius: 2.805, velocity: [0.367, 0.203, -0.272]}
      - {center: [21.202, 18.703, 16.358], radius: 2.407, velocity: [-0.473, -0.12, -0.108]}
    oracle: {waypoints: [[8.293, 36.996, 21.022], [18.095, 6.74, 11.712]], planned_length: 33.1388, driven_length: 32.3652, optimal_time: 10.7884, step_limit: 65, oracle_steps: 63, min_clearance: 2.0691, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0124, average_visibility: 6.9216, dispersion: 0.6965, characteristic_dimension: 9.0967, tortuosity: 1.0, trap_depth: 0.0, score: 0.2418}
  - name: crossing3d-easy-045
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 68
    start: {position: [10.713, 19.826, 15.116], heading: -0.402, pitch: 0.0}
    target: {center: [41.172, 14.095, 19.412], radius: 2.0}
    obstacles:
      - {center: [26.121, 19.142, 10.746], radius: 2.633, velocity: [-0.094, -0.146, 0.469]}
      - {center: [30.859, 11.161, 21.393], radius: 2.399, velocity: [0.114, 0.398, -0.28]}
    oracle: {waypoints: [[10.713, 19.826, 15.116], [23.75, 21.75, 19.75], [34.25, 21.25, 20.25], [36.25, 19.25, 20.25], [41.172, 14.095, 19.412]], planned_length: 34.4979, driven_length: 33.7787, optimal_time: 11.2596, step_limit: 68, oracle_steps: 38, min_clearance: 2.6756, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.6609, average_visibility: 6.9447, dispersion: 0.4221, characteristic_dimension: 10.0878, tortuosity: 1.1025, trap_depth: 0.0, score: 0.2164}
  - name: crossing3d-easy-046
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 58
    start: {position: [20.283, 38.954, 37.161], heading: -0.883, pitch: 0.0}
    target: {center: [36.303, 14.186, 44.539], radius: 2.0}
    obstacles:
      - {center: [27.385, 30.728, 38.714], radius: 2.342, velocity: [-0.377, -0.158, 0.288]}
      - {center: [32.492, 18.959, 35.846], radius: 2.646, velocity: [-0.029, 0.125, 0.483]}
    oracle: {waypoints: [[20.283, 38.954, 37.161], [36.303, 14.186, 44.539]], planned_length: 30.4061, driven_length: 28.9766, optimal_time: 9.6589, step_limit: 58, oracle_steps: 55, min_clearance: 2.0315, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9419, average_visibility: 6.8398, dispersion: 0.9648, characteristic_dimension: 9.0136, tortuosity: 1.0, trap_depth: 0.0, score: 0.2527}
  - name: crossing3d-easy-047
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 61
    start: {position: [29.778, 37.628, 26.086], heading: -1.181, pitch: 0.0}
    target: {center: [32.901, 6.143, 22.824], radius: 2.0}
    obstacles:
      - {center: [31.356, 27.195, 25.05], radius: 2.273, velocity: [-0.496, -0.044, -0.046]}
      - {center: [35.372, 17.064, 17.726], radius: 2.326, velocity: [-0.243, -0.069, 0.431]}
    oracle: {waypoints: [[29.778, 37.628, 26.086], [32.901, 6.143, 22.824]], planned_length: 31.8072, driven_length: 30.1392, optimal_time: 10.0464, step_limit: 61, oracle_steps: 55, min_clearance: 2.0231, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9655, average_visibility: 6.8404, dispersion: 0.8786, characteristic_dimension: 9.0569, tortuosity: 1.0, trap_depth: 0.0, score: 0.2496}
  - name: crossing3d-easy-048
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 58
    start: {position: [29.276, 42.786, 31.374], heading: -1.87, pitch: 0.0}
    target: {center: [28.815, 13.66, 23.859], radius: 2.0}
    obstacles:
      - {center: [27.514, 30.716, 23.839], radius: 2.226, velocity: [0.171, -0.12, 0.454]}
      - {center: [28.205, 24.529, 22.75], radius: 2.391, velocity: [0.099, -0.124, 0.474]}
    oracle: {waypoints: [[29.276, 42.786, 31.374], [28.815, 13.66, 23.859]], planned_length: 30.0834, driven_length: 28.8533, optimal_time: 9.6178, step_limit: 58, oracle_steps: 51, min_clearance: 2.1181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.019, average_visibility: 6.8811, dispersion: 0.765, characteristic_dimension: 9.2933, tortuosity: 1.0, trap_depth: 0.0, score: 0.241}
  - name: crossing3d-easy-049
    dim: 3
    family: crossing3d
    tier: easy
    step_limit: 60
    start: {position: [6.566, 41.745, 16.815], heading: -0.309, pitch: 0.0}
    target: {center: [36.582, 44.238, 21.388], radius: 2.0}
    obstacles:
      - {center: [20.493, 47.491, 19.185], radius: 2.509, velocity: [0.044, -0.498, -0.02]}
      - {center: [26.797, 41.18, 18.294], radius: 2.277, velocity: [-0.077, 0.405, 0.282]}
    oracle: {waypoints: [[6.566, 41.745, 16.815], [36.582, 44.238, 21.388]], planned_length: 30.4645, driven_length: 29.6078, optimal_time: 9.8693, step_limit: 60, oracle_steps: 52, min_clearance: 2.0223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9498, average_visibility: 6.8199, dispersion: 1.4417, characteristic_dimension: 8.9543, tortuosity: 1.0, trap_depth: 0.0, score: 0.2638}
