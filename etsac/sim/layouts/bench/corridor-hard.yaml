layouts:
  - name: corridor-hard-000
    dim: 2
    family: corridor
    tier: hard
    step_limit: 61
    start: {position: [42.838, 36.573], heading: -2.017}
    target: {center: [44.167, 5.237], radius: 2.0}
    obstacles:
      - {center: [46.843, 15.014], radius: 2.08}
      - {center: [38.407, 25.506], radius: 2.149}
      - {center: [37.459, 17.468], radius: 2.43}
    oracle: {waypoints: [[42.838, 36.573], [43.125, 22.125], [42.125, 14.375], [44.167, 5.237]], planned_length: 31.6285, driven_length: 30.0014, optimal_time: 10.0005, step_limit: 61, oracle_steps: 31, min_clearance: 2.3509, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.4806, dispersion: 3.8906, characteristic_dimension: 5.2975, tortuosity: 1.0084, score: 0.4356}
  - name: corridor-hard-001
    dim: 2
    family: corridor
    tier: hard
    step_limit: 82
    start: {position: [37.998, 31.115], heading: 3.12}
    target: {center: [6.478, 16.585], radius: 2.0}
    obstacles:
      - {center: [29.962, 30.624], radius: 2.685}
      - {center: [12.604, 16.01], radius: 1.661}
      - {center: [20.948, 30.866], radius: 1.912}
      - {center: [15.463, 22.918], radius: 2.119}
      - {center: [24.264, 20.536], radius: 2.894}
    oracle: {waypoints: [[37.998, 31.115], [32.125, 25.375], [26.875, 25.375], [24.625, 26.125], [18.375, 26.625], [16.625, 27.625], [14.375, 27.625], [12.625, 26.625], [6.375, 20.375], [6.478, 16.585]], planned_length: 41.0152, driven_length: 40.8629, optimal_time: 13.621, step_limit: 82, oracle_steps: 44, min_clearance: 2.0837, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.2959, dispersion: 4.0843, characteristic_dimension: 5.8693, tortuosity: 1.1817, score: 0.4641}
  - name: corridor-hard-002
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [16.579, 31.679], heading: -0.86}
    target: {center: [35.415, 8.167], radius: 2.0}
    obstacles:
      - {center: [32.499, 14.17], radius: 1.507}
      - {center: [25.448, 28.857], radius: 1.976}
      - {center: [16.768, 24.526], radius: 1.806}
      - {center: [25.227, 14.959], radius: 2.728}
      - {center: [31.782, 21.95], radius: 2.056}
    oracle: {waypoints: [[16.579, 31.679], [21.125, 26.125], [20.875, 17.875], [20.125, 16.625], [19.875, 13.875], [20.875, 11.875], [24.625, 8.125], [35.415, 8.167]], planned_length: 37.9796, driven_length: 37.4356, optimal_time: 12.4785, step_limit: 75, oracle_steps: 39, min_clearance: 2.2139, buffer: 1.0}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.4691, dispersion: 3.281, characteristic_dimension: 5.962, tortuosity: 1.2607, score: 0.4483}
  - name: corridor-hard-003
    dim: 2
    family: corridor
    tier: hard
    step_limit: 74
    start: {position: [24.224, 41.055], heading: -1.288}
    target: {center: [27.894, 6.656], radius: 2.0}
    obstacles:
      - {center: [21.904, 16.902], radius: 2.028}
      - {center: [28.14, 13.409], radius: 1.682}
      - {center: [26.594, 24.063], radius: 2.155}
    oracle: {waypoints: [[24.224, 41.055], [31.375, 24.875], [32.375, 13.125], [32.125, 11.625], [27.894, 6.656]], planned_length: 37.5293, driven_length: 36.9721, optimal_time: 12.324, step_limit: 74, oracle_steps: 38, min_clearance: 2.2898, buffer: 1.0}
    metrics: {closest_obstacle: 2.5095, average_visibility: 6.6936, dispersion: 1.7632, characteristic_dimension: 9.521, tortuosity: 1.0848, score: 0.3132}
  - name: corridor-hard-004
    dim: 2
    family: corridor
    tier: hard
    step_limit: 72
    start: {position: [39.109, 16.578], heading: -3.069}
    target: {center: [9.864, 5.263], radius: 2.0}
    obstacles:
      - {center: [25.238, 10.287], radius: 2.988}
      - {center: [19.746, 1.859], radius: 1.734}
      - {center: [32.424, 15.123], radius: 1.699}
      - {center: [15.702, 9.075], radius: 1.589}
    oracle: {waypoints: [[39.109, 16.578], [33.375, 19.375], [31.375, 19.375], [13.375, 12.625], [9.875, 8.875], [9.864, 5.263]], planned_length: 36.3454, driven_length: 35.5133, optimal_time: 11.8378, step_limit: 72, oracle_steps: 37, min_clearance: 2.4425, buffer: 1.0}
    metrics: {closest_obstacle: 2.5344, average_visibility: 6.5807, dispersion: 2.7211, characteristic_dimension: 9.5393, tortuosity: 1.1591, score: 0.3509}
  - name: corridor-hard-005
    dim: 2
    family: corridor
    tier: hard
    step_limit: 82
    start: {position: [8.724, 9.252], heading: 1.58}
    target: {center: [11.622, 40.074], radius: 2.0}
    obstacles:
      - {center: [9.726, 21.804], radius: 2.678}
      - {center: [13.874, 29.101], radius: 2.043}
      - {center: [6.356, 28.673], radius: 1.709}
      - {center: [4.761, 16.402], radius: 1.517}
      - {center: [9.578, 34.334], radius: 1.658}
      - {center: [15.323, 15.456], radius: 1.849}
    oracle: {waypoints: [[8.724, 9.252], [17.375, 11.375], [18.625, 12.375], [19.625, 14.125], [19.875, 15.875], [18.375, 30.625], [11.622, 40.074]], planned_length: 40.7319, driven_length: 40.7725, optimal_time: 13.5908, step_limit: 82, oracle_steps: 44, min_clearance: 2.8046, buffer: 1.0}
    metrics: {closest_obstacle: 2.5051, average_visibility: 6.5953, dispersion: 2.5244, characteristic_dimension: 9.5409, tortuosity: 1.3157, score: 0.3672}
  - name: corridor-hard-006
    dim: 2
    family: corridor
    tier: hard
    step_limit: 70
    start: {position: [27.73, 7.823], heading: 2.511}
    target: {center: [14.0, 36.889], radius: 2.0}
    obstacles:
      - {center: [18.418, 16.714], radius: 2.788}
      - {center: [19.57, 29.025], radius: 1.515}
      - {center: [12.415, 24.879], radius: 1.896}
    oracle: {waypoints: [[27.73, 7.823], [23.375, 30.875], [17.625, 36.875], [14.0, 36.889]], planned_length: 35.3952, driven_length: 34.8638, optimal_time: 11.6213, step_limit: 70, oracle_steps: 37, min_clearance: 2.7118, buffer: 1.0}
    metrics: {closest_obstacle: 2.513, average_visibility: 6.8135, dispersion: 1.6783, characteristic_dimension: 9.5172, tortuosity: 1.1011, score: 0.3103}
  - name: corridor-hard-007
    dim: 2
    family: corridor
    tier: hard
    step_limit: 80
    start: {position: [40.865, 9.38], heading: 1.728}
    target: {center: [25.111, 40.1], radius: 2.0}
    obstacles:
      - {center: [23.069, 32.809], radius: 1.911}
      - {center: [28.761, 26.776], radius: 2.812}
      - {center: [30.309, 35.171], radius: 2.623}
      - {center: [39.973, 20.458], radius: 1.921}
      - {center: [30.471, 16.582], radius: 2.186}
    oracle: {waypoints: [[40.865, 9.38], [35.375, 19.625], [35.625, 35.875], [34.625, 38.125], [32.625, 40.125], [29.625, 40.375], [25.111, 40.1]], planned_length: 40.6986, driven_length: 39.9061, optimal_time: 13.302, step_limit: 80, oracle_steps: 41, min_clearance: 2.449, buffer: 1.0}
    metrics: {closest_obstacle: 2.5073, average_visibility: 6.4617, dispersion: 3.2561, characteristic_dimension: 6.1586, tortuosity: 1.1788, score: 0.4331}
  - name: corridor-hard-008
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [5.796, 14.424], heading: 0.243}
    target: {center: [39.755, 9.128], radius: 2.0}
    obstacles:
      - {center: [19.933, 16.755], radius: 2.912}
      - {center: [23.991, 6.88], radius: 2.773}
      - {center: [33.606, 9.336], radius: 1.945}
    oracle: {waypoints: [[5.796, 14.424], [17.875, 21.875], [20.375, 22.375], [23.125, 21.375], [36.375, 12.875], [39.875, 9.375], [39.755, 9.128]], planned_length: 40.6343, driven_length: 40.0794, optimal_time: 13.3598, step_limit: 81, oracle_steps: 41, min_clearance: 2.4322, buffer: 1.0}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.6165, dispersion: 1.8415, characteristic_dimension: 9.5163, tortuosity: 1.1823, score: 0.3325}
  - name: corridor-hard-009
    dim: 2
    family: corridor
    tier: hard
    step_limit: 71
    start: {position: [44.694, 32.877], heading: -2.648}
    target: {center: [16.926, 17.341], radius: 2.0}
    obstacles:
      - {center: [28.531, 21.368], radius: 2.626}
      - {center: [19.394, 25.374], radius: 1.897}
      - {center: [34.283, 30.386], radius: 2.275}
      - {center: [38.588, 23.906], radius: 1.768}
    oracle: {waypoints: [[44.694, 32.877], [34.125, 35.375], [31.875, 34.625], [29.875, 32.875], [22.875, 22.625], [17.625, 17.375], [16.926, 17.341]], planned_length: 36.4261, driven_length: 35.4009, optimal_time: 11.8003, step_limit: 71, oracle_steps: 37, min_clearance: 2.3783, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.4784, dispersion: 2.9796, characteristic_dimension: 5.4568, tortuosity: 1.1448, score: 0.4336}
  - name: corridor-hard-010
    dim: 2
    family: corridor
    tier: hard
    step_limit: 86
    start: {position: [43.84, 5.416], heading: 1.943}
    target: {center: [40.078, 38.728], radius: 2.0}
    obstacles:
      - {center: [35.164, 32.384], radius: 2.035}
      - {center: [36.18, 21.279], radius: 1.525}
      - {center: [42.802, 25.323], radius: 2.124}
      - {center: [48.632, 12.84], radius: 1.79}
      - {center: [36.803, 14.621], radius: 2.151}
      - {center: [46.116, 34.246], radius: 1.973}
      - {center: [45.524, 18.462], radius: 1.612}
    oracle: {waypoints: [[43.84, 5.416], [33.875, 10.875], [32.375, 12.625], [32.125, 14.375], [32.125, 22.375], [33.125, 24.125], [39.625, 30.375], [40.078, 38.728]], planned_length: 42.8331, driven_length: 42.6994, optimal_time: 14.2331, step_limit: 86, oracle_steps: 45, min_clearance: 2.1676, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.433, dispersion: 3.7341, characteristic_dimension: 6.2567, tortuosity: 1.2777, score: 0.4573}
  - name: corridor-hard-011
    dim: 2
    family: corridor
    tier: hard
    step_limit: 69
    start: {position: [27.664, 8.114], heading: 1.21}
    target: {center: [42.204, 38.538], radius: 2.0}
    obstacles:
      - {center: [35.817, 32.564], radius: 2.702}
      - {center: [36.533, 18.843], radius: 2.573}
      - {center: [27.427, 23.012], radius: 1.941}
    oracle: {waypoints: [[27.664, 8.114], [31.875, 21.125], [32.625, 22.125], [42.125, 31.375], [42.204, 38.538]], planned_length: 35.3483, driven_length: 34.0168, optimal_time: 11.3389, step_limit: 69, oracle_steps: 35, min_clearance: 2.5923, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.5052, dispersion: 2.7552, characteristic_dimension: 5.5153, tortuosity: 1.0483, score: 0.41}
  - name: corridor-hard-012
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [23.417, 9.418], heading: 2.383}
    target: {center: [7.361, 38.617], radius: 2.0}
    obstacles:
      - {center: [19.334, 20.894], radius: 2.177}
      - {center: [7.501, 31.627], radius: 2.149}
      - {center: [17.476, 12.484], radius: 1.58}
      - {center: [10.902, 18.15], radius: 1.752}
      - {center: [17.438, 29.635], radius: 1.563}
    oracle: {waypoints: [[23.417, 9.418], [24.125, 21.875], [23.125, 23.875], [20.875, 25.625], [18.125, 25.625], [16.875, 25.375], [15.125, 26.125], [12.375, 29.125], [12.125, 33.125], [11.125, 34.625], [7.361, 38.617]], planned_length: 38.8593, driven_length: 38.6741, optimal_time: 12.8914, step_limit: 78, oracle_steps: 42, min_clearance: 2.0168, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.3954, dispersion: 3.3248, characteristic_dimension: 5.4263, tortuosity: 1.1662, score: 0.4483}
  - name: corridor-hard-013
    dim: 2
    family: corridor
    tier: hard
    step_limit: 79
    start: {position: [36.589, 14.048], heading: 1.403}
    target: {center: [26.491, 44.679], radius: 2.0}
    obstacles:
      - {center: [32.431, 33.613], radius: 1.905}
      - {center: [31.044, 18.638], radius: 2.321}
      - {center: [37.941, 28.559], radius: 2.504}
      - {center: [25.808, 31.838], radius: 1.87}
      - {center: [26.997, 24.893], radius: 1.756}
    oracle: {waypoints: [[36.589, 14.048], [42.875, 27.125], [43.125, 29.375], [42.125, 31.625], [26.491, 44.679]], planned_length: 39.6028, driven_length: 39.0416, optimal_time: 13.0139, step_limit: 79, oracle_steps: 40, min_clearance: 2.4582, buffer: 1.0}
    metrics: {closest_obstacle: 2.5314, average_visibility: 6.6127, dispersion: 2.45, characteristic_dimension: 9.5426, tortuosity: 1.2279, score: 0.353}
  - name: corridor-hard-014
    dim: 2
    family: corridor
    tier: hard
    step_limit: 61
    start: {position: [40.659, 6.812], heading: 1.782}
    target: {center: [39.875, 38.554], radius: 2.0}
    obstacles:
      - {center: [44.087, 31.166], radius: 2.044}
      - {center: [32.626, 18.701], radius: 2.043}
      - {center: [32.832, 28.856], radius: 2.279}
    oracle: {waypoints: [[40.659, 6.812], [39.375, 31.875], [39.875, 38.554]], planned_length: 31.7936, driven_length: 30.4664, optimal_time: 10.1555, step_limit: 61, oracle_steps: 31, min_clearance: 2.5349, buffer: 1.0}
    metrics: {closest_obstacle: 2.6259, average_visibility: 6.7763, dispersion: 2.3101, characteristic_dimension: 7.5453, tortuosity: 1.0013, score: 0.3408}
  - name: corridor-hard-015
    dim: 2
    family: corridor
    tier: hard
    step_limit: 83
    start: {position: [43.044, 27.604], heading: 3.122}
    target: {center: [8.883, 22.029], radius: 2.0}
    obstacles:
      - {center: [31.339, 29.605], radius: 1.834}
      - {center: [21.731, 22.885], radius: 1.744}
      - {center: [35.851, 22.348], radius: 2.876}
      - {center: [14.037, 25.051], radius: 1.84}
      - {center: [23.958, 30.26], radius: 2.511}
    oracle: {waypoints: [[43.044, 27.604], [40.875, 20.125], [39.625, 18.375], [37.875, 17.125], [35.125, 16.875], [20.375, 18.625], [8.883, 22.029]], planned_length: 41.6887, driven_length: 41.0335, optimal_time: 13.6778, step_limit: 83, oracle_steps: 44, min_clearance: 2.3488, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.5238, dispersion: 2.4048, characteristic_dimension: 9.5217, tortuosity: 1.2044, score: 0.3525}
  - name: corridor-hard-016
    dim: 2
    family: corridor
    tier: hard
    step_limit: 73
    start: {position: [9.35, 41.696], heading: -1.013}
    target: {center: [37.158, 21.065], radius: 2.0}
    obstacles:
      - {center: [29.138, 34.545], radius: 2.535}
      - {center: [14.68, 36.225], radius: 2.826}
      - {center: [21.292, 23.067], radius: 2.858}
    oracle: {waypoints: [[9.35, 41.696], [15.875, 41.625], [17.875, 40.625], [24.125, 33.875], [24.375, 32.375], [25.625, 30.875], [37.158, 21.065]], planned_length: 36.5748, driven_length: 36.3085, optimal_time: 12.1028, step_limit: 73, oracle_steps: 39, min_clearance: 2.0491, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.5567, dispersion: 2.3514, characteristic_dimension: 8.9283, tortuosity: 1.0563, score: 0.3376}
  - name: corridor-hard-017
    dim: 2
    family: corridor
    tier: hard
    step_limit: 67
    start: {position: [24.407, 39.725], heading: -1.474}
    target: {center: [17.679, 8.209], radius: 2.0}
    obstacles:
      - {center: [26.777, 18.768], radius: 2.52}
      - {center: [20.539, 27.238], radius: 2.346}
      - {center: [15.253, 18.986], radius: 1.772}
    oracle: {waypoints: [[24.407, 39.725], [25.625, 27.125], [24.875, 24.875], [17.625, 14.375], [17.679, 8.209]], planned_length: 33.9565, driven_length: 33.0993, optimal_time: 11.0331, step_limit: 67, oracle_steps: 34, min_clearance: 2.2842, buffer: 1.0}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.5186, dispersion: 2.7883, characteristic_dimension: 5.7972, tortuosity: 1.0537, score: 0.4059}
  - name: corridor-hard-018
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
    start: {position: [9.065, 11.184], heading: 1.44}
    target: {center: [23.48, 42.387], radius: 2.0}
    obstacles:
      - {center: [18.972, 29.771], radius: 1.831}
      - {center: [7.378, 19.086], radius: 1.892}
      - {center: [16.172, 21.318], radius: 2.632}
      - {center: [14.817, 35.853], radius: 1.886}
      - {center: [10.126, 26.633], radius: 1.826}
      - {center: [16.953, 13.964], radius: 1.673}
    oracle: {waypoints: [[9.065, 11.184], [17.375, 9.625], [19.375, 10.375], [23.375, 14.875], [23.48, 42.387]], planned_length: 44.124, driven_length: 43.9498, optimal_time: 14.6499, step_limit: 88, oracle_steps: 48, min_clearance: 2.8343, buffer: 1.0}
    metrics: {closest_obstacle: 2.5138, average_visibility: 6.7172, dispersion: 2.3034, characteristic_dimension: 9.5267, tortuosity: 1.2837, score: 0.3543}
  - name: corridor-hard-019
    dim: 2
    family: corridor
    tier: hard
    step_limit: 76
    start: {position: [8.173, 30.137], heading: 0.541}
    target: {center: [43.577, 30.865], radius: 2.0}
    obstacles:
      - {center: [36.792, 28.705], radius: 2.345}
      - {center: [22.12, 33.117], radius: 1.668}
      - {center: [17.468, 23.829], radius: 2.741}
      - {center: [15.083, 31.123], radius: 1.551}
      - {center: [26.833, 26.712], radius: 2.882}
    oracle: {waypoints: [[8.173, 30.137], [13.125, 34.875], [21.625, 37.375], [23.875, 37.125], [39.125, 33.125], [43.577, 30.865]], planned_length: 38.7361, driven_length: 37.9567, optimal_time: 12.6522, step_limit: 76, oracle_steps: 39, min_clearance: 2.1655, buffer: 1.0}
    metrics: {closest_obstacle: 2.5099, average_visibility: 6.592, dispersion: 2.7051, characteristic_dimension: 9.5189, tortuosity: 1.0939, score: 0.3412}
  - name: corridor-hard-020
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [40.236, 21.774], heading: 2.714}
    target: {center: [8.87, 34.992], radius: 2.0}
    obstacles:
      - {center: [31.819, 23.984], radius: 2.454}
      - {center: [22.074, 25.896], radius: 1.911}
      - {center: [15.971, 36.568], radius: 2.202}
      - {center: [26.709, 33.959], radius: 2.95}
    oracle: {waypoints: [[40.236, 21.774], [32.375, 18.875], [30.125, 19.125], [19.875, 21.875], [8.875, 32.625], [8.87, 34.992]], planned_length: 39.0024, driven_length: 38.7257, optimal_time: 12.9086, step_limit: 78, oracle_steps: 41, min_clearance: 2.4353, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.6412, dispersion: 2.2658, characteristic_dimension: 9.5038, tortuosity: 1.1459, score: 0.3376}
  - name: corridor-hard-021
    dim: 2
    family: corridor
    tier: hard
    step_limit: 68
    start: {position: [41.042, 37.33], heading: -2.996}
    target: {center: [7.597, 38.084], radius: 2.0}
    obstacles:
      - {center: [26.057, 37.304], radius: 2.734}
      - {center: [34.489, 32.012], radius: 2.478}
      - {center: [16.013, 33.246], radius: 2.638}
    oracle: {waypoints: [[41.042, 37.33], [26.875, 42.625], [24.875, 42.625], [7.597, 38.084]], planned_length: 34.989, driven_length: 33.855, optimal_time: 11.285, step_limit: 68, oracle_steps: 35, min_clearance: 2.319, buffer: 1.0}
    metrics: {closest_obstacle: 2.5367, average_visibility: 6.6734, dispersion: 2.3972, characteristic_dimension: 9.5388, tortuosity: 1.0459, score: 0.3215}
  - name: corridor-hard-022
    dim: 2
    family: corridor
    tier: hard
    step_limit: 71
    start: {position: [40.365, 29.435], heading: 3.045}
    target: {center: [13.615, 44.888], radius: 2.0}
    obstacles:
      - {center: [20.859, 39.966], radius: 1.515}
      - {center: [30.857, 38.587], radius: 2.244}
      - {center: [25.211, 32.043], radius: 2.86}
      - {center: [36.002, 33.551], radius: 1.635}
    oracle: {waypoints: [[40.365, 29.435], [40.125, 34.875], [39.125, 36.375], [33.625, 42.625], [27.625, 44.875], [13.615, 44.888]], planned_length: 35.9915, driven_length: 35.276, optimal_time: 11.7587, step_limit: 71, oracle_steps: 39, min_clearance: 2.1306, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.4628, dispersion: 3.6276, characteristic_dimension: 8.519, tortuosity: 1.165, score: 0.3975}
  - name: corridor-hard-023
    dim: 2
    family: corridor
    tier: hard
    step_limit: 68
    start: {position: [37.103, 33.49], heading: -3.026}
    target: {center: [5.187, 37.029], radius: 2.0}
    obstacles:
      - {center: [30.12, 32.692], radius: 2.884}
      - {center: [22.673, 40.633], radius: 1.848}
      - {center: [20.491, 28.647], radius: 1.932}
    oracle: {waypoints: [[37.103, 33.49], [33.125, 37.375], [30.875, 38.125], [28.875, 38.125], [23.125, 36.125], [5.187, 37.029]], planned_length: 33.9807, driven_length: 33.7519, optimal_time: 11.2506, step_limit: 68, oracle_steps: 36, min_clearance: 2.3425, buffer: 1.0}
    metrics: {closest_obstacle: 2.5093, average_visibility: 6.5443, dispersion: 2.6131, characteristic_dimension: 6.1619, tortuosity: 1.0582, score: 0.3952}
  - name: corridor-hard-024
    dim: 2
    family: corridor
    tier: hard
    step_limit: 77
    start: {position: [10.771, 33.098], heading: -0.494}
    target: {center: [38.634, 13.619], radius: 2.0}
    obstacles:
      - {center: [20.026, 29.595], radius: 2.701}
      - {center: [27.053, 24.317], radius: 2.277}
      - {center: [31.28, 17.452], radius: 2.114}
      - {center: [19.825, 19.666], radius: 1.61}
    oracle: {waypoints: [[10.771, 33.098], [19.875, 34.875], [21.875, 34.625], [23.375, 33.625], [30.875, 27.375], [38.625, 14.125], [38.634, 13.619]], planned_length: 38.7131, driven_length: 38.3644, optimal_time: 12.7881, step_limit: 77, oracle_steps: 40, min_clearance: 2.1801, buffer: 1.0}
    metrics: {closest_obstacle: 2.5101, average_visibility: 6.4732, dispersion: 2.7308, characteristic_dimension: 9.5326, tortuosity: 1.1387, score: 0.3522}
  - name: corridor-hard-025
    dim: 2
    family: corridor
    tier: hard
    step_limit: 83
    start: {position: [35.742, 44.222], heading: -1.705}
    target: {center: [33.626, 9.697], radius: 2.0}
    obstacles:
      - {center: [29.029, 25.471], radius: 2.636}
      - {center: [30.302, 34.883], radius: 1.633}
      - {center: [34.582, 15.578], radius: 2.705}
      - {center: [37.822, 36.418], radius: 1.766}
      - {center: [38.322, 28.948], radius: 1.782}
    oracle: {waypoints: [[35.742, 44.222], [41.125, 39.375], [42.125, 37.375], [42.625, 28.875], [42.625, 27.625], [39.375, 13.125], [37.375, 10.875], [33.626, 9.697]], planned_length: 41.0443, driven_length: 41.4857, optimal_time: 13.8286, step_limit: 83, oracle_steps: 44, min_clearance: 2.1772, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.5235, dispersion: 2.5181, characteristic_dimension: 9.5115, tortuosity: 1.1866, score: 0.353}
  - name: corridor-hard-026
    dim: 2
    family: corridor
    tier: hard
    step_limit: 77
    start: {position: [43.594, 29.992], heading: -2.529}
    target: {center: [12.914, 22.123], radius: 2.0}
    obstacles:
      - {center: [22.217, 19.275], radius: 2.279}
      - {center: [32.864, 26.869], radius: 2.856}
      - {center: [19.782, 27.599], radius: 1.962}
      - {center: [27.28, 32.909], radius: 1.775}
    oracle: {waypoints: [[43.594, 29.992], [35.875, 22.125], [23.875, 14.625], [21.125, 14.375], [18.875, 15.625], [12.914, 22.123]], planned_length: 39.3257, driven_length: 38.1936, optimal_time: 12.7312, step_limit: 77, oracle_steps: 39, min_clearance: 2.5847, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.5978, dispersion: 2.1132, characteristic_dimension: 9.5123, tortuosity: 1.2416, score: 0.3484}
  - name: corridor-hard-027
    dim: 2
    family: corridor
    tier: hard
    step_limit: 80
    start: {position: [14.852, 19.061], heading: 1.022}
    target: {center: [38.758, 37.38], radius: 2.0}
    obstacles:
      - {center: [30.198, 30.367], radius: 2.16}
      - {center: [20.817, 23.262], radius: 2.921}
      - {center: [31.515, 38.47], radius: 2.037}
      - {center: [38.036, 28.674], radius: 1.597}
    oracle: {waypoints: [[14.852, 19.061], [15.375, 24.625], [16.375, 26.625], [28.375, 41.875], [29.875, 42.875], [32.375, 43.125], [34.375, 42.125], [38.758, 37.38]], planned_length: 40.2407, driven_length: 39.589, optimal_time: 13.1963, step_limit: 80, oracle_steps: 41, min_clearance: 2.4024, buffer: 1.0}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.5686, dispersion: 2.2222, characteristic_dimension: 9.4939, tortuosity: 1.3361, score: 0.3634}
  - name: corridor-hard-028
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [7.563, 7.875], heading: 0.337}
    target: {center: [34.058, 22.473], radius: 2.0}
    obstacles:
      - {center: [26.595, 24.808], radius: 1.684}
      - {center: [26.893, 14.856], radius: 1.657}
      - {center: [19.224, 21.001], radius: 2.122}
      - {center: [11.571, 15.698], radius: 2.985}
      - {center: [15.813, 7.596], radius: 1.987}
    oracle: {waypoints: [[7.563, 7.875], [14.375, 3.125], [16.125, 2.875], [18.625, 3.875], [29.875, 11.875], [34.125, 17.625], [34.058, 22.473]], planned_length: 38.568, driven_length: 38.5774, optimal_time: 12.8591, step_limit: 78, oracle_steps: 41, min_clearance: 2.6936, buffer: 1.0}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.4457, dispersion: 3.0256, characteristic_dimension: 5.6097, tortuosity: 1.275, score: 0.4508}
  - name: corridor-hard-029
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [23.334, 13.861], heading: 1.694}
    target: {center: [19.939, 44.185], radius: 2.0}
    obstacles:
      - {center: [14.95, 37.342], radius: 2.668}
      - {center: [24.947, 20.882], radius: 2.214}
      - {center: [24.865, 37.424], radius: 2.99}
      - {center: [18.296, 27.711], radius: 1.88}
      - {center: [26.012, 29.076], radius: 1.51}
      - {center: [17.86, 17.938], radius: 1.524}
    oracle: {waypoints: [[23.334, 13.861], [27.875, 17.125], [29.125, 18.375], [29.875, 20.875], [30.375, 37.875], [30.125, 39.625], [28.375, 41.875], [23.375, 44.125], [19.939, 44.185]], planned_length: 40.5152, driven_length: 40.2642, optimal_time: 13.4214, step_limit: 81, oracle_steps: 43, min_clearance: 2.3385, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.4208, dispersion: 3.1585, characteristic_dimension: 9.5068, tortuosity: 1.3278, score: 0.3901}
  - name: corridor-hard-030
    dim: 2
    family: corridor
    tier: hard
    step_limit: 67
    start: {position: [43.626, 30.192], heading: 2.935}
    target: {center: [13.385, 37.862], radius: 2.0}
    obstacles:
      - {center: [31.848, 40.622], radius: 1.901}
      - {center: [28.539, 31.018], radius: 2.077}
      - {center: [19.826, 36.687], radius: 2.355}
    oracle: {waypoints: [[43.626, 30.192], [24.125, 39.375], [22.625, 40.875], [20.375, 41.625], [17.875, 41.375], [13.385, 37.862]], planned_length: 34.2615, driven_length: 33.0115, optimal_time: 11.0038, step_limit: 67, oracle_steps: 34, min_clearance: 2.2592, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.5232, dispersion: 2.777, characteristic_dimension: 6.2111, tortuosity: 1.0982, score: 0.406}
  - name: corridor-hard-031
    dim: 2
    family: corridor
    tier: hard
    step_limit: 87
    start: {position: [13.13, 10.581], heading: 0.454}
    target: {center: [35.606, 36.472], radius: 2.0}
    obstacles:
      - {center: [20.253, 22.126], radius: 1.651}
      - {center: [19.433, 13.147], radius: 2.255}
      - {center: [32.815, 26.376], radius: 2.886}
      - {center: [24.211, 30.487], radius: 2.233}
      - {center: [25.936, 17.77], radius: 1.815}
      - {center: [13.87, 18.722], radius: 1.541}
    oracle: {waypoints: [[13.13, 10.581], [9.625, 18.125], [10.125, 20.625], [20.625, 33.625], [23.625, 36.375], [35.606, 36.472]], planned_length: 43.6299, driven_length: 43.0953, optimal_time: 14.3651, step_limit: 87, oracle_steps: 47, min_clearance: 2.592, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6776, dispersion: 2.4886, characteristic_dimension: 9.5068, tortuosity: 1.2725, score: 0.3594}
  - name: corridor-hard-032
    dim: 2
    family: corridor
    tier: hard
    step_limit: 74
    start: {position: [25.676, 41.684], heading: -1.83}
    target: {center: [11.579, 11.777], radius: 2.0}
    obstacles:
      - {center: [13.576, 19.914], radius: 2.436}
      - {center: [24.088, 32.142], radius: 2.354}
      - {center: [19.025, 14.095], radius: 2.052}
      - {center: [17.631, 27.93], radius: 1.661}
      - {center: [21.944, 22.373], radius: 1.894}
    oracle: {waypoints: [[25.676, 41.684], [11.625, 27.875], [8.625, 21.125], [8.625, 18.625], [11.579, 11.777]], planned_length: 37.0453, driven_length: 36.6084, optimal_time: 12.2028, step_limit: 74, oracle_steps: 38, min_clearance: 2.2936, buffer: 1.0}
    metrics: {closest_obstacle: 2.5098, average_visibility: 6.5719, dispersion: 2.8533, characteristic_dimension: 9.5098, tortuosity: 1.1205, score: 0.35}
  - name: corridor-hard-033
    dim: 2
    family: corridor
    tier: hard
    step_limit: 72
    start: {position: [9.961, 36.339], heading: -0.824}
    target: {center: [27.494, 9.461], radius: 2.0}
    obstacles:
      - {center: [22.771, 13.618], radius: 1.917}
      - {center: [19.36, 22.892], radius: 1.686}
      - {center: [18.354, 29.772], radius: 1.759}
      - {center: [9.232, 26.892], radius: 2.309}
      - {center: [26.877, 19.135], radius: 1.647}
    oracle: {waypoints: [[9.961, 36.339], [15.125, 25.875], [15.125, 21.625], [18.875, 11.125], [20.875, 9.375], [23.125, 9.125], [27.494, 9.461]], planned_length: 36.3717, driven_length: 35.5045, optimal_time: 11.8348, step_limit: 72, oracle_steps: 37, min_clearance: 1.9674, buffer: 1.0}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.4154, dispersion: 3.4694, characteristic_dimension: 5.5478, tortuosity: 1.1334, score: 0.4439}
  - name: corridor-hard-034
    dim: 2
    family: corridor
    tier: hard
    step_limit: 67
    start: {position: [8.577, 33.108], heading: -0.443}
    target: {center: [30.885, 11.922], radius: 2.0}
    obstacles:
      - {center: [18.248, 23.644], radius: 1.957}
      - {center: [24.915, 17.231], radius: 2.356}
      - {center: [13.495, 29.252], radius: 1.893}
    oracle: {waypoints: [[8.577, 33.108], [9.125, 27.875], [10.125, 26.375], [15.375, 20.125], [22.125, 13.125], [25.125, 11.875], [30.885, 11.922]], planned_length: 33.9613, driven_length: 33.3178, optimal_time: 11.1059, step_limit: 67, oracle_steps: 36, min_clearance: 2.1495, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.4755, dispersion: 2.7591, characteristic_dimension: 9.5029, tortuosity: 1.1039, score: 0.3481}
  - name: corridor-hard-035
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [30.108, 7.458], heading: 2.257}
    target: {center: [15.14, 39.296], radius: 2.0}
    obstacles:
      - {center: [28.216, 17.546], radius: 2.772}
      - {center: [18.316, 24.279], radius: 2.994}
      - {center: [21.744, 12.214], radius: 1.846}
    oracle: {waypoints: [[30.108, 7.458], [33.625, 16.875], [33.375, 19.375], [32.375, 20.875], [15.14, 39.296]], planned_length: 39.5941, driven_length: 38.5799, optimal_time: 12.86, step_limit: 78, oracle_steps: 41, min_clearance: 2.7706, buffer: 1.0}
    metrics: {closest_obstacle: 2.5304, average_visibility: 6.7129, dispersion: 1.65, characteristic_dimension: 9.5315, tortuosity: 1.1254, score: 0.3155}
  - name: corridor-hard-036
    dim: 2
    family: corridor
    tier: hard
    step_limit: 72
    start: {position: [18.343, 36.834], heading: -0.512}
    target: {center: [35.439, 10.603], radius: 2.0}
    obstacles:
      - {center: [29.817, 12.774], radius: 1.922}
      - {center: [27.812, 26.186], radius: 2.308}
      - {center: [22.238, 20.984], radius: 1.829}
      - {center: [18.438, 30.503], radius: 2.316}
      - {center: [33.721, 19.293], radius: 1.562}
    oracle: {waypoints: [[18.343, 36.834], [31.125, 29.875], [37.625, 20.875], [37.875, 18.875], [35.439, 10.603]], planned_length: 36.2942, driven_length: 35.9011, optimal_time: 11.967, step_limit: 72, oracle_steps: 37, min_clearance: 2.2368, buffer: 1.0}
    metrics: {closest_obstacle: 2.5095, average_visibility: 6.5357, dispersion: 2.898, characteristic_dimension: 9.5282, tortuosity: 1.1592, score: 0.3578}
  - name: corridor-hard-037
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [15.086, 24.519], heading: 0.667}
    target: {center: [41.016, 40.562], radius: 2.0}
    obstacles:
      - {center: [29.835, 35.92], radius: 2.008}
      - {center: [16.168, 31.897], radius: 2.327}
      - {center: [30.463, 27.431], radius: 1.594}
      - {center: [36.416, 36.022], radius: 1.559}
      - {center: [22.857, 26.662], radius: 2.884}
    oracle: {waypoints: [[15.086, 24.519], [21.875, 21.125], [24.625, 21.375], [32.875, 23.875], [41.125, 34.125], [41.016, 40.562]], planned_length: 38.5675, driven_length: 38.6925, optimal_time: 12.8975, step_limit: 78, oracle_steps: 42, min_clearance: 2.2214, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.5288, dispersion: 2.7692, characteristic_dimension: 9.5144, tortuosity: 1.2649, score: 0.3695}
  - name: corridor-hard-038
    dim: 2
    family: corridor
    tier: hard
    step_limit: 65
    start: {position: [21.2, 10.99], heading: 1.379}
    target: {center: [11.981, 43.484], radius: 2.0}
    obstacles:
      - {center: [13.783, 20.863], radius: 1.944}
      - {center: [9.237, 28.638], radius: 2.437}
      - {center: [18.277, 39.144], radius: 2.085}
    oracle: {waypoints: [[21.2, 10.99], [17.875, 22.875], [11.981, 43.484]], planned_length: 33.7766, driven_length: 32.1712, optimal_time: 10.7237, step_limit: 65, oracle_steps: 33, min_clearance: 2.4882, buffer: 1.0}
    metrics: {closest_obstacle: 2.5395, average_visibility: 6.6772, dispersion: 2.4526, characteristic_dimension: 9.4201, tortuosity: 1.0, score: 0.316}
  - name: corridor-hard-039
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [23.702, 42.028], heading: -1.252}
    target: {center: [23.808, 6.1], radius: 2.0}
    obstacles:
      - {center: [20.707, 35.012], radius: 2.581}
      - {center: [29.209, 13.601], radius: 1.553}
      - {center: [27.685, 25.292], radius: 2.427}
      - {center: [22.961, 19.08], radius: 2.047}
      - {center: [20.002, 26.681], radius: 2.246}
    oracle: {waypoints: [[23.702, 42.028], [17.875, 39.375], [16.125, 37.625], [15.625, 35.875], [15.125, 25.625], [19.125, 16.375], [23.808, 6.1]], planned_length: 42.3293, driven_length: 42.3459, optimal_time: 14.1153, step_limit: 85, oracle_steps: 46, min_clearance: 2.1928, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.5232, dispersion: 2.5965, characteristic_dimension: 9.5067, tortuosity: 1.1782, score: 0.3539}
  - name: corridor-hard-040
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [18.594, 12.637], heading: 1.634}
    target: {center: [13.283, 43.943], radius: 2.0}
    obstacles:
      - {center: [11.381, 25.37], radius: 2.848}
      - {center: [18.738, 18.353], radius: 1.55}
      - {center: [18.869, 31.232], radius: 2.061}
      - {center: [10.899, 36.319], radius: 2.539}
      - {center: [21.147, 24.116], radius: 1.627}
    oracle: {waypoints: [[18.594, 12.637], [22.125, 15.875], [25.375, 23.375], [25.125, 25.875], [23.125, 33.375], [13.283, 43.943]], planned_length: 37.6805, driven_length: 37.3593, optimal_time: 12.4531, step_limit: 75, oracle_steps: 40, min_clearance: 2.1937, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.531, dispersion: 3.1447, characteristic_dimension: 9.5161, tortuosity: 1.1867, score: 0.3684}
  - name: corridor-hard-041
    dim: 2
    family: corridor
    tier: hard
    step_limit: 73
    start: {position: [33.032, 7.965], heading: 2.858}
    target: {center: [8.199, 27.782], radius: 2.0}
    obstacles:
      - {center: [19.634, 21.564], radius: 2.684}
      - {center: [31.53, 16.684], radius: 1.994}
      - {center: [10.92, 21.5], radius: 1.855}
      - {center: [23.242, 9.748], radius: 2.101}
    oracle: {waypoints: [[33.032, 7.965], [24.875, 17.375], [24.875, 22.875], [23.625, 25.125], [19.625, 27.875], [8.199, 27.782]], planned_length: 36.8077, driven_length: 36.1396, optimal_time: 12.0465, step_limit: 73, oracle_steps: 38, min_clearance: 2.213, buffer: 1.0}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.507, dispersion: 3.302, characteristic_dimension: 6.7832, tortuosity: 1.1585, score: 0.4184}
  - name: corridor-hard-042
    dim: 2
    family: corridor
    tier: hard
    step_limit: 83
    start: {position: [25.661, 12.297], heading: 2.712}
    target: {center: [6.251, 38.942], radius: 2.0}
    obstacles:
      - {center: [22.875, 24.864], radius: 2.473}
      - {center: [14.445, 36.117], radius: 1.678}
      - {center: [12.431, 23.493], radius: 2.695}
      - {center: [19.418, 16.348], radius: 2.628}
      - {center: [6.012, 29.765], radius: 1.747}
    oracle: {waypoints: [[25.661, 12.297], [27.875, 24.375], [27.875, 26.125], [26.625, 28.375], [21.125, 31.875], [13.375, 31.875], [11.625, 32.875], [6.251, 38.942]], planned_length: 40.9928, driven_length: 41.2849, optimal_time: 13.7616, step_limit: 83, oracle_steps: 45, min_clearance: 2.4352, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.534, dispersion: 3.3091, characteristic_dimension: 7.3675, tortuosity: 1.2435, score: 0.4193}
  - name: corridor-hard-043
    dim: 2
    family: corridor
    tier: hard
    step_limit: 69
    start: {position: [10.146, 11.324], heading: 0.663}
    target: {center: [35.68, 35.379], radius: 2.0}
    obstacles:
      - {center: [26.659, 23.332], radius: 2.018}
      - {center: [12.986, 23.06], radius: 1.942}
      - {center: [36.371, 25.113], radius: 2.846}
    oracle: {waypoints: [[10.146, 11.324], [24.625, 27.875], [35.68, 35.379]], planned_length: 35.3516, driven_length: 34.4046, optimal_time: 11.4682, step_limit: 69, oracle_steps: 35, min_clearance: 2.4882, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.7735, dispersion: 2.0559, characteristic_dimension: 9.5116, tortuosity: 1.0077, score: 0.3045}
  - name: corridor-hard-044
    dim: 2
    family: corridor
    tier: hard
    step_limit: 80
    start: {position: [25.743, 44.911], heading: -1.852}
    target: {center: [25.599, 9.288], radius: 2.0}
    obstacles:
      - {center: [23.094, 27.981], radius: 2.218}
      - {center: [32.324, 34.657], radius: 2.26}
      - {center: [28.684, 22.957], radius: 2.051}
      - {center: [21.581, 19.592], radius: 2.186}
    oracle: {waypoints: [[25.743, 44.911], [28.125, 30.125], [32.375, 25.875], [33.375, 23.625], [33.125, 21.375], [25.599, 9.288]], planned_length: 39.9517, driven_length: 39.6849, optimal_time: 13.2283, step_limit: 80, oracle_steps: 41, min_clearance: 2.5078, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.5835, dispersion: 2.795, characteristic_dimension: 7.1519, tortuosity: 1.1215, score: 0.3913}
  - name: corridor-hard-045
    dim: 2
    family: corridor
    tier: hard
    step_limit: 71
    start: {position: [39.751, 15.824], heading: 2.092}
    target: {center: [24.663, 44.225], radius: 2.0}
    obstacles:
      - {center: [27.208, 28.432], radius: 2.453}
      - {center: [33.921, 42.886], radius: 2.833}
      - {center: [36.013, 29.636], radius: 1.914}
    oracle: {waypoints: [[39.751, 15.824], [40.625, 30.125], [39.875, 32.125], [33.875, 37.375], [31.625, 37.875], [30.375, 38.875], [24.663, 44.225]], planned_length: 36.1682, driven_length: 35.2452, optimal_time: 11.7484, step_limit: 71, oracle_steps: 37, min_clearance: 2.059, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.6042, dispersion: 2.1507, characteristic_dimension: 8.9889, tortuosity: 1.1246, score: 0.3419}
  - name: corridor-hard-046
    dim: 2
    family: corridor
    tier: hard
    step_limit: 74
    start: {position: [9.119, 12.566], heading: 2.065}
    target: {center: [9.775, 42.85], radius: 2.0}
    obstacles:
      - {center: [13.785, 22.175], radius: 2.663}
      - {center: [11.347, 30.788], radius: 2.099}
      - {center: [5.203, 25.056], radius: 2.233}
      - {center: [6.644, 18.207], radius: 1.6}
      - {center: [4.856, 37.99], radius: 2.687}
    oracle: {waypoints: [[9.119, 12.566], [17.375, 18.375], [18.625, 19.875], [19.125, 22.625], [15.375, 33.375], [9.775, 42.85]], planned_length: 37.234, driven_length: 36.5471, optimal_time: 12.1824, step_limit: 74, oracle_steps: 40, min_clearance: 2.4264, buffer: 1.0}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.5042, dispersion: 2.92, characteristic_dimension: 9.5325, tortuosity: 1.2292, score: 0.3689}
  - name: corridor-hard-047
    dim: 2
    family: corridor
    tier: hard
    step_limit: 93
    start: {position: [39.775, 5.991], heading: 2.683}
    target: {center: [7.864, 6.946], radius: 2.0}
    obstacles:
      - {center: [15.952, 2.973], radius: 2.78}
      - {center: [22.355, 7.59], radius: 1.902}
      - {center: [30.513, 12.043], radius: 2.825}
      - {center: [32.74, 2.325], radius: 2.991}
      - {center: [13.62, 12.705], radius: 2.557}
      - {center: [24.569, 0.748], radius: 1.94}
    oracle: {waypoints: [[39.775, 5.991], [34.875, 15.375], [33.125, 16.875], [31.375, 17.375], [12.625, 17.875], [10.625, 16.875], [7.875, 14.125], [7.864, 6.946]], planned_length: 46.772, driven_length: 46.2796, optimal_time: 15.4265, step_limit: 93, oracle_steps: 48, min_clearance: 2.5156, buffer: 1.0}
    metrics: {closest_obstacle: 2.5096, average_visibility: 6.5553, dispersion: 2.2011, characteristic_dimension: 9.5097, tortuosity: 1.465, score: 0.3761}
  - name: corridor-hard-048
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [25.961, 7.471], heading: 1.053}
    target: {center: [31.892, 37.903], radius: 2.0}
    obstacles:
      - {center: [30.65, 32.745], radius: 1.745}
      - {center: [28.544, 20.16], radius: 1.952}
      - {center: [21.778, 13.144], radius: 2.464}
      - {center: [34.66, 24.53], radius: 1.795}
      - {center: [25.28, 26.546], radius: 2.093}
      - {center: [33.565, 15.293], radius: 1.884}
    oracle: {waypoints: [[25.961, 7.471], [26.875, 13.625], [26.125, 16.125], [24.375, 18.125], [20.625, 25.375], [20.625, 27.625], [21.875, 29.875], [29.625, 37.875], [31.892, 37.903]], planned_length: 37.8809, driven_length: 37.2404, optimal_time: 12.4135, step_limit: 75, oracle_steps: 39, min_clearance: 1.8889, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.3316, dispersion: 3.7255, characteristic_dimension: 5.3351, tortuosity: 1.2218, score: 0.4697}
  - name: corridor-hard-049
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [9.665, 20.836], heading: -0.689}
    target: {center: [38.927, 8.269], radius: 2.0}
    obstacles:
      - {center: [25.022, 10.004], radius: 2.59}
      - {center: [16.276, 12.115], radius: 1.642}
      - {center: [16.63, 21.144], radius: 2.344}
      - {center: [31.995, 7.889], radius: 1.687}
      - {center: [35.523, 15.868], radius: 1.899}
      - {center: [26.086, 20.195], radius: 1.555}
    oracle: {waypoints: [[9.665, 20.836], [12.375, 10.375], [13.125, 9.375], [14.125, 8.375], [24.125, 4.875], [32.125, 3.625], [33.625, 3.875], [35.625, 5.375], [38.927, 8.269]], planned_length: 40.5738, driven_length: 40.1968, optimal_time: 13.3989, step_limit: 81, oracle_steps: 42, min_clearance: 2.2952, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.3118, dispersion: 4.0244, characteristic_dimension: 6.2038, tortuosity: 1.274, score: 0.4686}
