layouts:
  - name: crossing-easy-000
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [34.911, 31.02], heading: -2.597}
    target: {center: [11.268, 6.02], radius: 2.0}
    obstacles:
      - {center: [30.784, 20.784], radius: 2.187, velocity: [-0.727, 0.687]}
      - {center: [30.051, 16.283], radius: 2.279, velocity: [-0.727, 0.687]}
      - {center: [15.263, 25.956], radius: 2.942, velocity: [0.727, -0.687]}
      - {center: [29.184, 4.679], radius: 2.785, velocity: [-0.727, 0.687]}
      - {center: [6.233, 23.519], radius: 2.486, velocity: [0.727, -0.687]}
    oracle: {waypoints: [[34.911, 31.02], [11.268, 6.02]], planned_length: 34.4092, driven_length: 33.3592, optimal_time: 11.1197, step_limit: 67, oracle_steps: 50, min_clearance: 2.1223, buffer: 1.0}
    metrics: {closest_obstacle: 1.9629, average_visibility: 6.3334, dispersion: 2.9496, characteristic_dimension: 5.5978, tortuosity: 1.0, score: 0.4287}
  - name: crossing-easy-001
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [8.077, 34.728], heading: -1.051}
    target: {center: [23.823, 7.955], radius: 2.0}
    obstacles:
      - {center: [10.775, 24.661], radius: 2.07, velocity: [0.646, 0.38]}
      - {center: [9.658, 17.648], radius: 2.257, velocity: [0.646, 0.38]}
      - {center: [29.201, 20.165], radius: 2.867, velocity: [-0.646, -0.38]}
    oracle: {waypoints: [[8.077, 34.728], [23.823, 7.955]], planned_length: 31.0601, driven_length: 29.1115, optimal_time: 9.7038, step_limit: 59, oracle_steps: 49, min_clearance: 2.1382, buffer: 1.0}
    metrics: {closest_obstacle: 2.0203, average_visibility: 6.4851, dispersion: 2.619, characteristic_dimension: 8.9559, tortuosity: 1.0, score: 0.353}
  - name: crossing-easy-002
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [18.331, 7.946], heading: 1.463}
    target: {center: [12.515, 39.083], radius: 2.0}
    obstacles:
      - {center: [23.339, 18.675], radius: 2.238, velocity: [-0.983, -0.184]}
      - {center: [20.65, 20.863], radius: 2.086, velocity: [-0.983, -0.184]}
      - {center: [6.848, 23.677], radius: 2.745, velocity: [0.983, 0.184]}
      - {center: [2.59, 25.801], radius: 2.59, velocity: [0.983, 0.184]}
      - {center: [2.15, 30.081], radius: 2.15, velocity: [0.983, 0.184]}
    oracle: {waypoints: [[18.331, 7.946], [12.515, 39.083]], planned_length: 31.6755, driven_length: 30.5525, optimal_time: 10.1842, step_limit: 62, oracle_steps: 45, min_clearance: 2.1149, buffer: 1.0}
    metrics: {closest_obstacle: 1.9572, average_visibility: 6.5373, dispersion: 1.9688, characteristic_dimension: 8.9591, tortuosity: 1.0, score: 0.3375}
  - name: crossing-easy-003
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [12.83, 21.937], heading: 0.869}
    target: {center: [42.839, 41.123], radius: 2.0}
    obstacles:
      - {center: [24.033, 23.474], radius: 2.036, velocity: [-0.539, 0.843]}
      - {center: [21.466, 33.35], radius: 2.536, velocity: [0.539, -0.843]}
      - {center: [35.692, 22.934], radius: 2.889, velocity: [-0.539, 0.843]}
      - {center: [41.205, 22.46], radius: 2.096, velocity: [-0.539, 0.843]}
      - {center: [45.757, 21.521], radius: 2.735, velocity: [-0.539, 0.843]}
    oracle: {waypoints: [[12.83, 21.937], [42.839, 41.123]], planned_length: 35.618, driven_length: 34.4451, optimal_time: 11.4817, step_limit: 69, oracle_steps: 54, min_clearance: 2.1261, buffer: 1.0}
    metrics: {closest_obstacle: 1.9555, average_visibility: 6.3801, dispersion: 2.3889, characteristic_dimension: 7.1645, tortuosity: 1.0, score: 0.3852}
  - name: crossing-easy-004
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [19.536, 35.305], heading: -1.129}
    target: {center: [33.46, 6.884], radius: 2.0}
    obstacles:
      - {center: [27.889, 25.55], radius: 2.541, velocity: [-0.674, -0.33]}
      - {center: [33.206, 22.024], radius: 2.287, velocity: [-0.674, -0.33]}
      - {center: [39.252, 21.023], radius: 2.603, velocity: [-0.674, -0.33]}
    oracle: {waypoints: [[19.536, 35.305], [33.46, 6.884]], planned_length: 31.6486, driven_length: 29.7114, optimal_time: 9.9038, step_limit: 60, oracle_steps: 52, min_clearance: 2.0834, buffer: 0.5}
    metrics: {closest_obstacle: 1.9282, average_visibility: 6.5381, dispersion: 1.8438, characteristic_dimension: 8.9305, tortuosity: 1.0, score: 0.3359}
  - name: crossing-easy-005
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [8.34, 44.402], heading: -0.537}
    target: {center: [33.716, 22.62], radius: 2.0}
    obstacles:
      - {center: [12.902, 33.86], radius: 2.966, velocity: [0.489, 0.569]}
      - {center: [18.246, 29.446], radius: 2.325, velocity: [0.489, 0.569]}
      - {center: [34.561, 35.78], radius: 2.265, velocity: [-0.489, -0.569]}
    oracle: {waypoints: [[8.34, 44.402], [33.716, 22.62]], planned_length: 33.4424, driven_length: 31.6, optimal_time: 10.5333, step_limit: 64, oracle_steps: 49, min_clearance: 2.0598, buffer: 1.0}
    metrics: {closest_obstacle: 1.9483, average_visibility: 6.6175, dispersion: 2.2222, characteristic_dimension: 8.9783, tortuosity: 1.0, score: 0.3415}
  - name: crossing-easy-006
    dim: 2
    family: crossing
    tier: easy
    step_limit: 58
    start: {position: [13.23, 38.147], heading: -0.551}
    target: {center: [37.29, 20.036], radius: 2.0}
    obstacles:
      - {center: [24.791, 36.679], radius: 2.771, velocity: [-0.451, -0.599]}
      - {center: [29.352, 31.655], radius: 2.778, velocity: [-0.451, -0.599]}
      - {center: [23.562, 18.052], radius: 2.966, velocity: [0.451, 0.599]}
    oracle: {waypoints: [[13.23, 38.147], [37.29, 20.036]], planned_length: 30.1146, driven_length: 28.809, optimal_time: 9.603, step_limit: 58, oracle_steps: 49, min_clearance: 2.0465, buffer: 1.0}
    metrics: {closest_obstacle: 1.946, average_visibility: 6.5138, dispersion: 2.2787, characteristic_dimension: 8.955, tortuosity: 1.0, score: 0.3464}
  - name: crossing-easy-007
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [10.693, 29.982], heading: 0.253}
    target: {center: [44.434, 24.84], radius: 2.0}
    obstacles:
      - {center: [27.023, 31.514], radius: 2.571, velocity: [-0.075, -0.494]}
      - {center: [33.93, 19.453], radius: 2.248, velocity: [0.075, 0.494]}
    oracle: {waypoints: [[10.693, 29.982], [44.434, 24.84]], planned_length: 34.1306, driven_length: 32.281, optimal_time: 10.7603, step_limit: 65, oracle_steps: 53, min_clearance: 2.0537, buffer: 1.0}
    metrics: {closest_obstacle: 1.991, average_visibility: 6.6172, dispersion: 1.913, characteristic_dimension: 8.4814, tortuosity: 1.0, score: 0.3412}
  - name: crossing-easy-008
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [43.453, 18.986], heading: 2.238}
    target: {center: [24.522, 43.574], radius: 2.0}
    obstacles:
      - {center: [35.99, 25.162], radius: 2.713, velocity: [0.594, 0.458]}
      - {center: [40.519, 38.931], radius: 2.894, velocity: [-0.594, -0.458]}
      - {center: [35.575, 42.649], radius: 2.791, velocity: [-0.594, -0.458]}
    oracle: {waypoints: [[43.453, 18.986], [24.522, 43.574]], planned_length: 31.0315, driven_length: 29.2115, optimal_time: 9.7372, step_limit: 59, oracle_steps: 52, min_clearance: 2.0669, buffer: 1.0}
    metrics: {closest_obstacle: 1.9239, average_visibility: 6.5818, dispersion: 1.9524, characteristic_dimension: 8.9617, tortuosity: 1.0, score: 0.3369}
  - name: crossing-easy-009
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [36.036, 12.774], heading: 2.041}
    target: {center: [14.165, 40.582], radius: 2.0}
    obstacles:
      - {center: [23.743, 16.877], radius: 2.272, velocity: [0.786, 0.618]}
      - {center: [31.913, 27.567], radius: 2.111, velocity: [-0.786, -0.618]}
      - {center: [17.631, 21.749], radius: 2.834, velocity: [0.786, 0.618]}
      - {center: [11.519, 21.894], radius: 2.77, velocity: [0.786, 0.618]}
      - {center: [30.548, 42.644], radius: 2.7, velocity: [-0.786, -0.618]}
    oracle: {waypoints: [[36.036, 12.774], [14.165, 40.582]], planned_length: 35.3783, driven_length: 34.1859, optimal_time: 11.3953, step_limit: 69, oracle_steps: 50, min_clearance: 2.0962, buffer: 1.0}
    metrics: {closest_obstacle: 1.9873, average_visibility: 6.5245, dispersion: 2.8671, characteristic_dimension: 7.3667, tortuosity: 1.0, score: 0.3881}
  - name: crossing-easy-010
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [26.342, 39.043], heading: -1.509}
    target: {center: [29.126, 7.173], radius: 2.0}
    obstacles:
      - {center: [31.361, 30.161], radius: 2.977, velocity: [-0.747, -0.065]}
      - {center: [36.932, 21.645], radius: 2.741, velocity: [-0.747, -0.065]}
      - {center: [18.952, 15.181], radius: 2.024, velocity: [0.747, 0.065]}
    oracle: {waypoints: [[26.342, 39.043], [29.126, 7.173]], planned_length: 31.9914, driven_length: 30.2116, optimal_time: 10.0705, step_limit: 61, oracle_steps: 50, min_clearance: 2.1515, buffer: 1.0}
    metrics: {closest_obstacle: 2.0523, average_visibility: 6.538, dispersion: 2.5271, characteristic_dimension: 7.6524, tortuosity: 1.0, score: 0.3717}
  - name: crossing-easy-011
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [38.278, 23.569], heading: 2.525}
    target: {center: [5.619, 37.756], radius: 2.0}
    obstacles:
      - {center: [30.658, 34.586], radius: 2.52, velocity: [-0.299, -0.688]}
      - {center: [23.33, 36.542], radius: 2.625, velocity: [-0.299, -0.688]}
      - {center: [18.971, 40.776], radius: 2.898, velocity: [-0.299, -0.688]}
    oracle: {waypoints: [[38.278, 23.569], [5.619, 37.756]], planned_length: 35.6073, driven_length: 34.2813, optimal_time: 11.4271, step_limit: 69, oracle_steps: 55, min_clearance: 2.0359, buffer: 1.0}
    metrics: {closest_obstacle: 1.9835, average_visibility: 6.769, dispersion: 1.6944, characteristic_dimension: 8.9845, tortuosity: 1.0, score: 0.3226}
  - name: crossing-easy-012
    dim: 2
    family: crossing
    tier: easy
    step_limit: 68
    start: {position: [44.935, 24.675], heading: -3.039}
    target: {center: [11.823, 35.963], radius: 2.0}
    obstacles:
      - {center: [37.06, 36.589], radius: 2.158, velocity: [-0.323, -0.947]}
      - {center: [30.466, 23.14], radius: 2.044, velocity: [0.323, 0.947]}
      - {center: [32.049, 41.766], radius: 2.746, velocity: [-0.323, -0.947]}
      - {center: [27.537, 44.757], radius: 2.309, velocity: [-0.323, -0.947]}
      - {center: [24.998, 47.996], radius: 2.004, velocity: [-0.323, -0.947]}
    oracle: {waypoints: [[44.935, 24.675], [11.823, 35.963]], planned_length: 34.9832, driven_length: 33.6661, optimal_time: 11.222, step_limit: 68, oracle_steps: 51, min_clearance: 2.1761, buffer: 1.0}
    metrics: {closest_obstacle: 2.0589, average_visibility: 6.5366, dispersion: 2.2128, characteristic_dimension: 9.0782, tortuosity: 1.0, score: 0.3377}
  - name: crossing-easy-013
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [7.19, 25.051], heading: 0.577}
    target: {center: [38.289, 31.726], radius: 2.0}
    obstacles:
      - {center: [18.343, 25.342], radius: 2.693, velocity: [-0.105, 0.489]}
      - {center: [26.032, 32.124], radius: 2.12, velocity: [0.105, -0.489]}
    oracle: {waypoints: [[7.19, 25.051], [38.289, 31.726]], planned_length: 31.8073, driven_length: 30.008, optimal_time: 10.0027, step_limit: 61, oracle_steps: 47, min_clearance: 2.0913, buffer: 1.0}
    metrics: {closest_obstacle: 2.0063, average_visibility: 6.6896, dispersion: 1.814, characteristic_dimension: 9.0313, tortuosity: 1.0, score: 0.3261}
  - name: crossing-easy-014
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [15.469, 8.714], heading: 1.404}
    target: {center: [20.404, 42.68], radius: 2.0}
    obstacles:
      - {center: [18.226, 18.497], radius: 2.049, velocity: [-0.495, 0.072]}
      - {center: [13.47, 31.928], radius: 2.001, velocity: [0.495, -0.072]}
    oracle: {waypoints: [[15.469, 8.714], [20.404, 42.68]], planned_length: 34.3226, driven_length: 32.7119, optimal_time: 10.904, step_limit: 66, oracle_steps: 48, min_clearance: 2.0559, buffer: 1.0}
    metrics: {closest_obstacle: 1.9749, average_visibility: 6.6697, dispersion: 1.7122, characteristic_dimension: 8.9749, tortuosity: 1.0, score: 0.3263}
  - name: crossing-easy-015
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [36.177, 18.78], heading: 2.088}
    target: {center: [14.165, 44.198], radius: 2.0}
    obstacles:
      - {center: [27.165, 24.458], radius: 2.957, velocity: [0.756, 0.655]}
      - {center: [30.773, 33.963], radius: 2.237, velocity: [-0.756, -0.655]}
      - {center: [15.057, 25.007], radius: 2.319, velocity: [0.756, 0.655]}
      - {center: [30.681, 43.64], radius: 2.884, velocity: [-0.756, -0.655]}
      - {center: [7.311, 28.2], radius: 2.132, velocity: [0.756, 0.655]}
    oracle: {waypoints: [[36.177, 18.78], [14.165, 44.198]], planned_length: 33.6244, driven_length: 31.7931, optimal_time: 10.5977, step_limit: 64, oracle_steps: 47, min_clearance: 2.1079, buffer: 1.0}
    metrics: {closest_obstacle: 1.9916, average_visibility: 6.3536, dispersion: 3.4265, characteristic_dimension: 6.1536, tortuosity: 1.0, score: 0.4289}
  - name: crossing-easy-016
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [41.512, 37.225], heading: -1.64}
    target: {center: [26.706, 8.331], radius: 2.0}
    obstacles:
      - {center: [38.074, 26.396], radius: 2.757, velocity: [-0.445, 0.228]}
      - {center: [27.501, 20.177], radius: 2.551, velocity: [0.445, -0.228]}
    oracle: {waypoints: [[41.512, 37.225], [26.706, 8.331]], planned_length: 32.4666, driven_length: 30.5831, optimal_time: 10.1944, step_limit: 62, oracle_steps: 47, min_clearance: 2.078, buffer: 1.0}
    metrics: {closest_obstacle: 2.0216, average_visibility: 6.5552, dispersion: 1.9542, characteristic_dimension: 9.0388, tortuosity: 1.0, score: 0.3328}
  - name: crossing-easy-017
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [41.632, 23.57], heading: 3.133}
    target: {center: [7.599, 18.48], radius: 2.0}
    obstacles:
      - {center: [33.46, 16.497], radius: 2.07, velocity: [-0.148, 0.989]}
      - {center: [27.59, 14.238], radius: 2.997, velocity: [-0.148, 0.989]}
      - {center: [24.642, 13.208], radius: 2.979, velocity: [-0.148, 0.989]}
      - {center: [22.912, 6.109], radius: 2.94, velocity: [-0.148, 0.989]}
      - {center: [13.213, 32.085], radius: 2.545, velocity: [0.148, -0.989]}
    oracle: {waypoints: [[41.632, 23.57], [7.599, 18.48]], planned_length: 34.4115, driven_length: 32.801, optimal_time: 10.9337, step_limit: 66, oracle_steps: 52, min_clearance: 2.1039, buffer: 1.0}
    metrics: {closest_obstacle: 1.9441, average_visibility: 6.561, dispersion: 1.8849, characteristic_dimension: 8.9838, tortuosity: 1.0, score: 0.3347}
  - name: crossing-easy-018
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [6.821, 11.724], heading: 1.259}
    target: {center: [28.598, 38.733], radius: 2.0}
    obstacles:
      - {center: [15.083, 17.627], radius: 2.465, velocity: [-0.584, 0.471]}
      - {center: [25.541, 21.997], radius: 2.06, velocity: [-0.584, 0.471]}
      - {center: [14.236, 38.379], radius: 2.909, velocity: [0.584, -0.471]}
    oracle: {waypoints: [[6.821, 11.724], [28.598, 38.733]], planned_length: 34.6947, driven_length: 33.0237, optimal_time: 11.0079, step_limit: 67, oracle_steps: 51, min_clearance: 2.0874, buffer: 1.0}
    metrics: {closest_obstacle: 1.9199, average_visibility: 6.5241, dispersion: 2.4286, characteristic_dimension: 7.7518, tortuosity: 1.0, score: 0.3726}
  - name: crossing-easy-019
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [38.964, 40.099], heading: -1.55}
    target: {center: [30.674, 8.62], radius: 2.0}
    obstacles:
      - {center: [43.245, 28.685], radius: 2.011, velocity: [-0.967, 0.255]}
      - {center: [26.943, 30.178], radius: 2.671, velocity: [0.967, -0.255]}
      - {center: [23.283, 25.471], radius: 2.262, velocity: [0.967, -0.255]}
      - {center: [44.251, 17.755], radius: 2.127, velocity: [-0.967, 0.255]}
      - {center: [19.661, 20.542], radius: 2.802, velocity: [0.967, -0.255]}
    oracle: {waypoints: [[38.964, 40.099], [30.674, 8.62]], planned_length: 32.5523, driven_length: 30.6576, optimal_time: 10.2192, step_limit: 62, oracle_steps: 47, min_clearance: 2.1466, buffer: 1.0}
    metrics: {closest_obstacle: 1.9484, average_visibility: 6.4131, dispersion: 2.8939, characteristic_dimension: 6.3475, tortuosity: 1.0, score: 0.4119}
  - name: crossing-easy-020
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [10.036, 29.679], heading: -0.678}
    target: {center: [41.635, 22.869], radius: 2.0}
    obstacles:
      - {center: [17.992, 25.435], radius: 2.445, velocity: [0.211, 0.978]}
      - {center: [22.122, 16.584], radius: 2.073, velocity: [0.211, 0.978]}
      - {center: [25.337, 19.136], radius: 2.244, velocity: [0.211, 0.978]}
      - {center: [28.15, 17.293], radius: 2.164, velocity: [0.211, 0.978]}
      - {center: [37.43, 37.051], radius: 2.843, velocity: [-0.211, -0.978]}
    oracle: {waypoints: [[10.036, 29.679], [41.635, 22.869]], planned_length: 32.3245, driven_length: 30.7209, optimal_time: 10.2403, step_limit: 62, oracle_steps: 46, min_clearance: 2.0243, buffer: 1.0}
    metrics: {closest_obstacle: 1.9312, average_visibility: 6.6057, dispersion: 2.2901, characteristic_dimension: 8.9715, tortuosity: 1.0, score: 0.3443}
  - name: crossing-easy-021
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [13.796, 42.68], heading: -0.851}
    target: {center: [27.215, 14.894], radius: 2.0}
    obstacles:
      - {center: [25.018, 33.696], radius: 2.371, velocity: [-0.45, -0.217]}
      - {center: [17.729, 20.774], radius: 2.22, velocity: [0.45, 0.217]}
    oracle: {waypoints: [[13.796, 42.68], [27.215, 14.894]], planned_length: 30.8566, driven_length: 29.8316, optimal_time: 9.9439, step_limit: 60, oracle_steps: 60, min_clearance: 2.0867, buffer: 1.0}
    metrics: {closest_obstacle: 1.9907, average_visibility: 6.7232, dispersion: 1.68, characteristic_dimension: 9.0378, tortuosity: 1.0, score: 0.3223}
  - name: crossing-easy-022
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [36.206, 7.582], heading: 1.48}
    target: {center: [26.651, 38.964], radius: 2.0}
    obstacles:
      - {center: [30.519, 20.078], radius: 2.744, velocity: [0.478, 0.146]}
      - {center: [25.573, 28.864], radius: 2.916, velocity: [0.478, 0.146]}
    oracle: {waypoints: [[36.206, 7.582], [26.651, 38.964]], planned_length: 32.8044, driven_length: 31.5204, optimal_time: 10.5068, step_limit: 64, oracle_steps: 45, min_clearance: 2.0928, buffer: 1.0}
    metrics: {closest_obstacle: 2.0122, average_visibility: 6.5594, dispersion: 2.0, characteristic_dimension: 9.0409, tortuosity: 1.0, score: 0.3341}
  - name: crossing-easy-023
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [41.266, 14.126], heading: -2.897}
    target: {center: [11.32, 10.007], radius: 2.0}
    obstacles:
      - {center: [30.812, 14.662], radius: 2.386, velocity: [0.068, -0.495]}
      - {center: [23.008, 16.502], radius: 2.869, velocity: [0.068, -0.495]}
    oracle: {waypoints: [[41.266, 14.126], [11.32, 10.007]], planned_length: 30.228, driven_length: 29.1052, optimal_time: 9.7017, step_limit: 59, oracle_steps: 51, min_clearance: 2.0481, buffer: 1.0}
    metrics: {closest_obstacle: 1.9548, average_visibility: 6.5429, dispersion: 2.0164, characteristic_dimension: 8.9837, tortuosity: 1.0, score: 0.3381}
  - name: crossing-easy-024
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [34.978, 41.448], heading: -2.04}
    target: {center: [30.858, 9.096], radius: 2.0}
    obstacles:
      - {center: [38.108, 31.476], radius: 2.33, velocity: [-0.744, 0.095]}
      - {center: [41.978, 23.164], radius: 2.722, velocity: [-0.744, 0.095]}
      - {center: [39.89, 15.228], radius: 2.925, velocity: [-0.744, 0.095]}
    oracle: {waypoints: [[34.978, 41.448], [30.858, 9.096]], planned_length: 32.6133, driven_length: 30.7361, optimal_time: 10.2454, step_limit: 62, oracle_steps: 52, min_clearance: 2.0858, buffer: 1.0}
    metrics: {closest_obstacle: 1.9935, average_visibility: 6.6059, dispersion: 2.197, characteristic_dimension: 9.0072, tortuosity: 1.0, score: 0.339}
  - name: crossing-easy-025
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [6.749, 14.016], heading: 1.299}
    target: {center: [21.255, 41.992], radius: 2.0}
    obstacles:
      - {center: [5.623, 26.404], radius: 2.755, velocity: [0.888, -0.46]}
      - {center: [17.256, 23.843], radius: 2.3, velocity: [-0.888, 0.46]}
      - {center: [24.973, 24.113], radius: 2.57, velocity: [-0.888, 0.46]}
      - {center: [4.316, 37.114], radius: 2.354, velocity: [0.888, -0.46]}
      - {center: [32.297, 27.964], radius: 2.665, velocity: [-0.888, 0.46]}
    oracle: {waypoints: [[6.749, 14.016], [21.255, 41.992]], planned_length: 31.5132, driven_length: 29.685, optimal_time: 9.895, step_limit: 60, oracle_steps: 49, min_clearance: 2.1029, buffer: 1.0}
    metrics: {closest_obstacle: 1.9589, average_visibility: 6.3857, dispersion: 3.5, characteristic_dimension: 7.5929, tortuosity: 1.0, score: 0.4049}
  - name: crossing-easy-026
    dim: 2
    family: crossing
    tier: easy
    step_limit: 69
    start: {position: [26.411, 40.991], heading: -1.629}
    target: {center: [12.265, 8.072], radius: 2.0}
    obstacles:
      - {center: [19.99, 29.66], radius: 2.066, velocity: [0.459, -0.197]}
      - {center: [8.536, 18.579], radius: 2.757, velocity: [0.459, -0.197]}
    oracle: {waypoints: [[26.411, 40.991], [12.265, 8.072]], planned_length: 35.8297, driven_length: 34.4627, optimal_time: 11.4876, step_limit: 69, oracle_steps: 57, min_clearance: 2.0378, buffer: 1.0}
    metrics: {closest_obstacle: 1.9519, average_visibility: 6.6174, dispersion: 1.7793, characteristic_dimension: 8.9596, tortuosity: 1.0, score: 0.3306}
  - name: crossing-easy-027
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [37.031, 7.53], heading: 1.347}
    target: {center: [30.476, 40.182], radius: 2.0}
    obstacles:
      - {center: [36.502, 18.486], radius: 2.121, velocity: [-0.735, -0.148]}
      - {center: [40.172, 24.3], radius: 2.538, velocity: [-0.735, -0.148]}
      - {center: [41.318, 34.264], radius: 2.378, velocity: [-0.735, -0.148]}
    oracle: {waypoints: [[37.031, 7.53], [30.476, 40.182]], planned_length: 33.3035, driven_length: 31.4718, optimal_time: 10.4906, step_limit: 63, oracle_steps: 46, min_clearance: 2.1329, buffer: 1.0}
    metrics: {closest_obstacle: 1.9954, average_visibility: 6.5785, dispersion: 2.3407, characteristic_dimension: 9.0415, tortuosity: 1.0, score: 0.3427}
  - name: crossing-easy-028
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [10.847, 26.299], heading: -0.121}
    target: {center: [41.082, 35.143], radius: 2.0}
    obstacles:
      - {center: [22.946, 25.845], radius: 2.51, velocity: [-0.211, 0.72]}
      - {center: [24.287, 36.26], radius: 2.075, velocity: [0.211, -0.72]}
      - {center: [28.796, 40.716], radius: 2.481, velocity: [0.211, -0.72]}
    oracle: {waypoints: [[10.847, 26.299], [41.082, 35.143]], planned_length: 31.5019, driven_length: 29.7835, optimal_time: 9.9278, step_limit: 60, oracle_steps: 45, min_clearance: 2.1216, buffer: 1.0}
    metrics: {closest_obstacle: 2.0112, average_visibility: 6.5021, dispersion: 2.4062, characteristic_dimension: 7.0414, tortuosity: 1.0, score: 0.3823}
  - name: crossing-easy-029
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [13.075, 37.224], heading: -0.85}
    target: {center: [26.263, 5.955], radius: 2.0}
    obstacles:
      - {center: [20.196, 28.079], radius: 2.111, velocity: [-0.691, -0.291]}
      - {center: [27.235, 23.344], radius: 2.226, velocity: [-0.691, -0.291]}
      - {center: [33.947, 16.944], radius: 2.693, velocity: [-0.691, -0.291]}
    oracle: {waypoints: [[13.075, 37.224], [26.263, 5.955]], planned_length: 33.9363, driven_length: 32.8334, optimal_time: 10.9445, step_limit: 66, oracle_steps: 50, min_clearance: 2.1123, buffer: 1.0}
    metrics: {closest_obstacle: 1.9792, average_visibility: 6.5048, dispersion: 2.5693, characteristic_dimension: 8.9819, tortuosity: 1.0, score: 0.3522}
  - name: crossing-easy-030
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [27.381, 13.816], heading: 1.608}
    target: {center: [18.656, 43.848], radius: 2.0}
    obstacles:
      - {center: [22.692, 26.63], radius: 2.518, velocity: [0.48, 0.139]}
      - {center: [18.044, 31.311], radius: 2.818, velocity: [0.48, 0.139]}
    oracle: {waypoints: [[27.381, 13.816], [18.656, 43.848]], planned_length: 31.2737, driven_length: 30.0464, optimal_time: 10.0155, step_limit: 61, oracle_steps: 47, min_clearance: 2.0499, buffer: 0.25}
    metrics: {closest_obstacle: 1.9543, average_visibility: 6.5915, dispersion: 1.6063, characteristic_dimension: 8.9738, tortuosity: 1.0, score: 0.3267}
  - name: crossing-easy-031
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [31.9, 39.771], heading: -1.587}
    target: {center: [24.893, 7.023], radius: 2.0}
    obstacles:
      - {center: [32.165, 30.347], radius: 2.09, velocity: [-0.978, 0.209]}
      - {center: [21.914, 26.751], radius: 2.317, velocity: [0.978, -0.209]}
      - {center: [36.896, 20.745], radius: 2.248, velocity: [-0.978, 0.209]}
      - {center: [39.798, 14.774], radius: 2.522, velocity: [-0.978, 0.209]}
      - {center: [41.723, 12.362], radius: 2.054, velocity: [-0.978, 0.209]}
    oracle: {waypoints: [[31.9, 39.771], [24.893, 7.023]], planned_length: 33.4892, driven_length: 31.7853, optimal_time: 10.5951, step_limit: 64, oracle_steps: 47, min_clearance: 2.1097, buffer: 1.0}
    metrics: {closest_obstacle: 1.9061, average_visibility: 6.3587, dispersion: 2.6815, characteristic_dimension: 6.5247, tortuosity: 1.0, score: 0.4065}
  - name: crossing-easy-032
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [42.598, 22.259], heading: 2.633}
    target: {center: [15.116, 43.471], radius: 2.0}
    obstacles:
      - {center: [32.441, 25.689], radius: 2.167, velocity: [0.611, 0.792]}
      - {center: [36.601, 36.047], radius: 2.848, velocity: [-0.611, -0.792]}
      - {center: [33.16, 37.942], radius: 2.598, velocity: [-0.611, -0.792]}
      - {center: [15.764, 24.405], radius: 2.33, velocity: [0.611, 0.792]}
      - {center: [11.837, 26.308], radius: 2.003, velocity: [0.611, 0.792]}
    oracle: {waypoints: [[42.598, 22.259], [15.116, 43.471]], planned_length: 34.7161, driven_length: 33.2971, optimal_time: 11.099, step_limit: 67, oracle_steps: 50, min_clearance: 2.0925, buffer: 1.0}
    metrics: {closest_obstacle: 1.8944, average_visibility: 6.5317, dispersion: 2.1857, characteristic_dimension: 8.2765, tortuosity: 1.0, score: 0.3577}
  - name: crossing-easy-033
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [16.75, 38.624], heading: -2.203}
    target: {center: [8.317, 5.805], radius: 2.0}
    obstacles:
      - {center: [9.438, 27.917], radius: 2.114, velocity: [0.726, -0.187]}
      - {center: [20.528, 18.167], radius: 2.036, velocity: [-0.726, 0.187]}
      - {center: [3.234, 18.746], radius: 2.51, velocity: [0.726, -0.187]}
    oracle: {waypoints: [[16.75, 38.624], [8.317, 5.805]], planned_length: 33.8851, driven_length: 32.8513, optimal_time: 10.9504, step_limit: 66, oracle_steps: 49, min_clearance: 2.0529, buffer: 1.0}
    metrics: {closest_obstacle: 1.9521, average_visibility: 6.5878, dispersion: 2.3358, characteristic_dimension: 6.5885, tortuosity: 1.0, score: 0.3885}
  - name: crossing-easy-034
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [41.601, 15.066], heading: 2.503}
    target: {center: [27.151, 42.971], radius: 2.0}
    obstacles:
      - {center: [35.917, 24.874], radius: 2.255, velocity: [0.444, 0.23]}
      - {center: [34.276, 37.35], radius: 2.746, velocity: [-0.444, -0.23]}
    oracle: {waypoints: [[41.601, 15.066], [27.151, 42.971]], planned_length: 31.4244, driven_length: 30.4491, optimal_time: 10.1497, step_limit: 61, oracle_steps: 42, min_clearance: 2.0581, buffer: 1.0}
    metrics: {closest_obstacle: 1.9921, average_visibility: 6.5788, dispersion: 1.9685, characteristic_dimension: 9.0288, tortuosity: 1.0, score: 0.3337}
  - name: crossing-easy-035
    dim: 2
    family: crossing
    tier: easy
    step_limit: 59
    start: {position: [34.807, 25.11], heading: 2.911}
    target: {center: [5.641, 33.97], radius: 2.0}
    obstacles:
      - {center: [23.437, 25.071], radius: 2.837, velocity: [0.145, 0.478]}
      - {center: [18.629, 35.241], radius: 2.616, velocity: [-0.145, -0.478]}
    oracle: {waypoints: [[34.807, 25.11], [5.641, 33.97]], planned_length: 30.482, driven_length: 29.1125, optimal_time: 9.7042, step_limit: 59, oracle_steps: 52, min_clearance: 2.0326, buffer: 1.0}
    metrics: {closest_obstacle: 1.9465, average_visibility: 6.5445, dispersion: 2.1626, characteristic_dimension: 7.5336, tortuosity: 1.0, score: 0.3684}
  - name: crossing-easy-036
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [17.481, 16.527], heading: 1.182}
    target: {center: [32.074, 43.749], radius: 2.0}
    obstacles:
      - {center: [15.957, 27.404], radius: 2.715, velocity: [0.881, -0.472]}
      - {center: [30.221, 24.214], radius: 2.834, velocity: [-0.881, 0.472]}
      - {center: [35.354, 26.622], radius: 2.216, velocity: [-0.881, 0.472]}
      - {center: [37.741, 27.631], radius: 2.575, velocity: [-0.881, 0.472]}
      - {center: [38.068, 30.665], radius: 2.727, velocity: [-0.881, 0.472]}
    oracle: {waypoints: [[17.481, 16.527], [32.074, 43.749]], planned_length: 30.8868, driven_length: 29.6124, optimal_time: 9.8708, step_limit: 60, oracle_steps: 46, min_clearance: 2.0675, buffer: 1.0}
    metrics: {closest_obstacle: 1.9565, average_visibility: 6.3997, dispersion: 2.144, characteristic_dimension: 6.3699, tortuosity: 1.0, score: 0.3929}
  - name: crossing-easy-037
    dim: 2
    family: crossing
    tier: easy
    step_limit: 66
    start: {position: [41.864, 17.907], heading: 2.851}
    target: {center: [7.174, 18.367], radius: 2.0}
    obstacles:
      - {center: [29.759, 15.707], radius: 2.936, velocity: [0.01, 0.75]}
      - {center: [24.654, 24.107], radius: 2.348, velocity: [-0.01, -0.75]}
      - {center: [16.334, 6.362], radius: 2.092, velocity: [0.01, 0.75]}
    oracle: {waypoints: [[41.864, 17.907], [7.174, 18.367]], planned_length: 34.693, driven_length: 32.855, optimal_time: 10.9517, step_limit: 66, oracle_steps: 51, min_clearance: 2.0716, buffer: 1.0}
    metrics: {closest_obstacle: 1.948, average_visibility: 6.5102, dispersion: 2.3857, characteristic_dimension: 7.309, tortuosity: 1.0, score: 0.379}
  - name: crossing-easy-038
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [18.954, 42.32], heading: -1.169}
    target: {center: [22.889, 11.153], radius: 2.0}
    obstacles:
      - {center: [23.484, 28.355], radius: 2.812, velocity: [-0.496, -0.063]}
      - {center: [17.883, 23.77], radius: 2.426, velocity: [0.496, 0.063]}
    oracle: {waypoints: [[18.954, 42.32], [22.889, 11.153]], planned_length: 31.4144, driven_length: 30.3156, optimal_time: 10.1052, step_limit: 61, oracle_steps: 47, min_clearance: 2.079, buffer: 1.0}
    metrics: {closest_obstacle: 1.9962, average_visibility: 6.5944, dispersion: 1.9055, characteristic_dimension: 5.6638, tortuosity: 1.0, score: 0.3927}
  - name: crossing-easy-039
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [5.285, 24.07], heading: -0.692}
    target: {center: [36.896, 14.823], radius: 2.0}
    obstacles:
      - {center: [19.272, 27.74], radius: 2.07, velocity: [-0.211, -0.72]}
      - {center: [25.241, 28.819], radius: 2.16, velocity: [-0.211, -0.72]}
      - {center: [32.331, 26.368], radius: 2.756, velocity: [-0.211, -0.72]}
    oracle: {waypoints: [[5.285, 24.07], [36.896, 14.823]], planned_length: 32.9357, driven_length: 31.4877, optimal_time: 10.4959, step_limit: 63, oracle_steps: 53, min_clearance: 2.0884, buffer: 1.0}
    metrics: {closest_obstacle: 1.979, average_visibility: 6.6189, dispersion: 2.1353, characteristic_dimension: 8.982, tortuosity: 1.0, score: 0.3381}
  - name: crossing-easy-040
    dim: 2
    family: crossing
    tier: easy
    step_limit: 62
    start: {position: [24.199, 38.439], heading: -2.451}
    target: {center: [7.806, 10.877], radius: 2.0}
    obstacles:
      - {center: [21.795, 27.482], radius: 2.588, velocity: [-0.645, 0.383]}
      - {center: [23.016, 18.546], radius: 2.178, velocity: [-0.645, 0.383]}
      - {center: [2.508, 23.774], radius: 2.508, velocity: [0.645, -0.383]}
    oracle: {waypoints: [[24.199, 38.439], [7.806, 10.877]], planned_length: 32.0686, driven_length: 30.6254, optimal_time: 10.2085, step_limit: 62, oracle_steps: 50, min_clearance: 2.1896, buffer: 1.0}
    metrics: {closest_obstacle: 2.0731, average_visibility: 6.4739, dispersion: 2.6462, characteristic_dimension: 6.8839, tortuosity: 1.0, score: 0.3897}
  - name: crossing-easy-041
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [44.764, 32.872], heading: -2.155}
    target: {center: [16.724, 15.318], radius: 2.0}
    obstacles:
      - {center: [33.561, 34.078], radius: 2.977, velocity: [0.531, -0.848]}
      - {center: [37.356, 20.091], radius: 2.612, velocity: [-0.531, 0.848]}
      - {center: [26.386, 30.498], radius: 2.018, velocity: [0.531, -0.848]}
      - {center: [18.352, 33.053], radius: 2.07, velocity: [0.531, -0.848]}
      - {center: [15.033, 33.173], radius: 2.582, velocity: [0.531, -0.848]}
    oracle: {waypoints: [[44.764, 32.872], [16.724, 15.318]], planned_length: 33.0815, driven_length: 31.6101, optimal_time: 10.5367, step_limit: 64, oracle_steps: 49, min_clearance: 2.1107, buffer: 1.0}
    metrics: {closest_obstacle: 1.9434, average_visibility: 6.4852, dispersion: 2.9254, characteristic_dimension: 8.0654, tortuosity: 1.0, score: 0.3796}
  - name: crossing-easy-042
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [42.949, 23.137], heading: -2.482}
    target: {center: [9.369, 18.484], radius: 2.0}
    obstacles:
      - {center: [32.742, 23.291], radius: 2.493, velocity: [0.103, -0.743]}
      - {center: [27.597, 11.543], radius: 2.956, velocity: [-0.103, 0.743]}
      - {center: [18.273, 6.471], radius: 2.707, velocity: [-0.103, 0.743]}
    oracle: {waypoints: [[42.949, 23.137], [9.369, 18.484]], planned_length: 33.9008, driven_length: 32.2821, optimal_time: 10.7607, step_limit: 65, oracle_steps: 55, min_clearance: 2.1349, buffer: 1.0}
    metrics: {closest_obstacle: 2.0063, average_visibility: 6.4821, dispersion: 2.365, characteristic_dimension: 9.0552, tortuosity: 1.0, score: 0.3454}
  - name: crossing-easy-043
    dim: 2
    family: crossing
    tier: easy
    step_limit: 65
    start: {position: [27.082, 42.305], heading: -2.04}
    target: {center: [5.27, 16.331], radius: 2.0}
    obstacles:
      - {center: [16.002, 39.567], radius: 2.86, velocity: [0.766, -0.643]}
      - {center: [23.483, 28.42], radius: 2.525, velocity: [-0.766, 0.643]}
      - {center: [24.167, 19.944], radius: 2.16, velocity: [-0.766, 0.643]}
      - {center: [21.535, 16.656], radius: 2.304, velocity: [-0.766, 0.643]}
      - {center: [2.787, 30.731], radius: 2.787, velocity: [0.766, -0.643]}
    oracle: {waypoints: [[27.082, 42.305], [5.27, 16.331]], planned_length: 33.9177, driven_length: 32.3892, optimal_time: 10.7964, step_limit: 65, oracle_steps: 48, min_clearance: 2.1271, buffer: 1.0}
    metrics: {closest_obstacle: 1.9541, average_visibility: 6.5442, dispersion: 2.9635, characteristic_dimension: 7.859, tortuosity: 1.0, score: 0.3823}
  - name: crossing-easy-044
    dim: 2
    family: crossing
    tier: easy
    step_limit: 58
    start: {position: [13.184, 12.609], heading: 1.546}
    target: {center: [20.634, 42.086], radius: 2.0}
    obstacles:
      - {center: [14.945, 26.93], radius: 2.396, velocity: [0.485, -0.123]}
      - {center: [15.571, 33.611], radius: 2.674, velocity: [0.485, -0.123]}
    oracle: {waypoints: [[13.184, 12.609], [20.634, 42.086]], planned_length: 30.4039, driven_length: 28.7543, optimal_time: 9.5848, step_limit: 58, oracle_steps: 40, min_clearance: 2.0825, buffer: 1.0}
    metrics: {closest_obstacle: 2.0185, average_visibility: 6.5855, dispersion: 1.6911, characteristic_dimension: 9.0261, tortuosity: 1.0, score: 0.3257}
  - name: crossing-easy-045
    dim: 2
    family: crossing
    tier: easy
    step_limit: 63
    start: {position: [40.301, 21.649], heading: 2.346}
    target: {center: [14.326, 41.714], radius: 2.0}
    obstacles:
      - {center: [36.956, 34.786], radius: 2.222, velocity: [-0.611, -0.791]}
      - {center: [23.387, 21.883], radius: 2.252, velocity: [0.611, 0.791]}
      - {center: [21.178, 23.837], radius: 2.366, velocity: [0.611, 0.791]}
      - {center: [30.645, 45.371], radius: 2.123, velocity: [-0.611, -0.791]}
      - {center: [28.77, 47.368], radius: 2.632, velocity: [-0.611, -0.791]}
    oracle: {waypoints: [[40.301, 21.649], [14.326, 41.714]], planned_length: 32.8223, driven_length: 31.2997, optimal_time: 10.4332, step_limit: 63, oracle_steps: 48, min_clearance: 2.1223, buffer: 1.0}
    metrics: {closest_obstacle: 1.935, average_visibility: 6.5264, dispersion: 2.3609, characteristic_dimension: 5.6161, tortuosity: 1.0, score: 0.4092}
  - name: crossing-easy-046
    dim: 2
    family: crossing
    tier: easy
    step_limit: 64
    start: {position: [34.278, 5.37], heading: 1.297}
    target: {center: [39.09, 38.282], radius: 2.0}
    obstacles:
      - {center: [41.089, 13.844], radius: 2.798, velocity: [-0.989, 0.145]}
      - {center: [45.003, 18.364], radius: 2.998, velocity: [-0.989, 0.145]}
      - {center: [44.98, 20.933], radius: 2.92, velocity: [-0.989, 0.145]}
      - {center: [47.687, 25.263], radius: 2.313, velocity: [-0.989, 0.145]}
      - {center: [25.946, 31.826], radius: 2.862, velocity: [0.989, -0.145]}
    oracle: {waypoints: [[34.278, 5.37], [39.09, 38.282]], planned_length: 33.2619, driven_length: 31.5048, optimal_time: 10.5016, step_limit: 64, oracle_steps: 46, min_clearance: 2.1201, buffer: 1.0}
    metrics: {closest_obstacle: 1.9429, average_visibility: 6.4816, dispersion: 2.2519, characteristic_dimension: 8.9624, tortuosity: 1.0, score: 0.3466}
  - name: crossing-easy-047
    dim: 2
    family: crossing
    tier: easy
    step_limit: 67
    start: {position: [7.353, 19.376], heading: 0.064}
    target: {center: [39.457, 31.769], radius: 2.0}
    obstacles:
      - {center: [18.103, 15.821], radius: 2.902, velocity: [-0.36, 0.933]}
      - {center: [22.263, 18.535], radius: 2.815, velocity: [-0.36, 0.933]}
      - {center: [27.855, 16.725], radius: 2.697, velocity: [-0.36, 0.933]}
      - {center: [31.255, 18.635], radius: 2.974, velocity: [-0.36, 0.933]}
      - {center: [37.568, 17.775], radius: 2.217, velocity: [-0.36, 0.933]}
    oracle: {waypoints: [[7.353, 19.376], [39.457, 31.769]], planned_length: 34.413, driven_length: 33.1698, optimal_time: 11.0566, step_limit: 67, oracle_steps: 50, min_clearance: 2.134, buffer: 1.0}
    metrics: {closest_obstacle: 1.97, average_visibility: 6.7221, dispersion: 1.4245, characteristic_dimension: 8.9924, tortuosity: 1.0, score: 0.3175}
  - name: crossing-easy-048
    dim: 2
    family: crossing
    tier: easy
    step_limit: 60
    start: {position: [39.844, 6.997], heading: 2.238}
    target: {center: [18.796, 30.089], radius: 2.0}
    obstacles:
      - {center: [34.097, 14.808], radius: 2.047, velocity: [-0.37, -0.337]}
      - {center: [18.542, 18.508], radius: 2.62, velocity: [0.37, 0.337]}
    oracle: {waypoints: [[39.844, 6.997], [18.796, 30.089]], planned_length: 31.2451, driven_length: 29.5099, optimal_time: 9.8366, step_limit: 60, oracle_steps: 58, min_clearance: 2.066, buffer: 0.25}
    metrics: {closest_obstacle: 1.9829, average_visibility: 6.5655, dispersion: 1.9524, characteristic_dimension: 9.0182, tortuosity: 1.0, score: 0.3342}
  - name: crossing-easy-049
    dim: 2
    family: crossing
    tier: easy
    step_limit: 61
    start: {position: [40.056, 34.48], heading: 2.896}
    target: {center: [8.605, 34.42], radius: 2.0}
    obstacles:
      - {center: [30.035, 33.049], radius: 2.077, velocity: [-0.001, 0.5]}
      - {center: [21.013, 26.664], radius: 2.471, velocity: [-0.001, 0.5]}
    oracle: {waypoints: [[40.056, 34.48], [8.605, 34.42]], planned_length: 31.4511, driven_length: 30.1719, optimal_time: 10.0573, step_limit: 61, oracle_steps: 61, min_clearance: 2.0707, buffer: 1.0}
    metrics: {closest_obstacle: 1.956, average_visibility: 6.6108, dispersion: 1.7953, characteristic_dimension: 8.9684, tortuosity: 1.0, score: 0.3309}
