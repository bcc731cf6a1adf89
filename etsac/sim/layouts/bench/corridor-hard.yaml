layouts:
  - name: corridor-hard-000
    dim: 2
    family: corridor
    tier: hard
    step_limit: 90
    start: {position: [42.838, 36.573], heading: -1.274}
    target: {center: [44.167, 5.237], radius: 2.0}
    obstacles:
      - {center: [49.206, 22.312], radius: 2.811}
      - {center: [40.554, 29.168], radius: 2.12}
      - {center: [38.019, 20.945], radius: 2.613}
      - {center: [48.223, 12.473], radius: 2.153}
      - {center: [40.076, 10.587], radius: 2.967}
      - {center: [48.493, 31.721], radius: 1.733}
    oracle: {waypoints: [[42.838, 36.573], [36.625, 33.25], [35.375, 31.375], [32.0, 22.125], [32.125, 19.25], [34.125, 8.0], [35.75, 5.75], [38.25, 4.375], [40.375, 4.125], [44.167, 5.237]], planned_length: 45.1699, driven_length: 44.8246, optimal_time: 14.9415, step_limit: 90, oracle_steps: 52, min_clearance: 3.2224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3185, average_visibility: 6.5028, dispersion: 3.1099, characteristic_dimension: 7.62, tortuosity: 1.4402, trap_depth: 0.0, score: 0.3358}
  - name: corridor-hard-001
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [37.998, 31.115], heading: -2.353}
    target: {center: [6.478, 16.585], radius: 2.0}
    obstacles:
      - {center: [30.137, 30.246], radius: 2.685}
      - {center: [12.419, 16.411], radius: 1.661}
      - {center: [21.361, 29.969], radius: 1.912}
      - {center: [15.582, 22.66], radius: 2.119}
      - {center: [24.033, 21.036], radius: 2.894}
    oracle: {waypoints: [[37.998, 31.115], [28.5, 16.375], [26.5, 15.125], [12.625, 11.25], [10.75, 11.5], [8.5, 13.0], [6.478, 16.585]], planned_length: 43.0112, driven_length: 42.3554, optimal_time: 14.1185, step_limit: 85, oracle_steps: 46, min_clearance: 3.2307, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.351, average_visibility: 6.6722, dispersion: 2.2989, characteristic_dimension: 10.3938, tortuosity: 1.2392, trap_depth: 0.1863, score: 0.2575}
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
    oracle: {waypoints: [[16.579, 31.679], [21.625, 25.375], [20.125, 18.5], [19.25, 16.75], [19.125, 13.625], [20.125, 11.375], [24.625, 8.125], [35.415, 8.167]], planned_length: 38.9988, driven_length: 37.497, optimal_time: 12.499, step_limit: 75, oracle_steps: 44, min_clearance: 2.5477, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5167, average_visibility: 6.527, dispersion: 3.2484, characteristic_dimension: 5.9635, tortuosity: 1.2945, trap_depth: 0.1195, score: 0.3773}
  - name: corridor-hard-003
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [24.224, 41.055], heading: -1.94}
    target: {center: [27.894, 6.656], radius: 2.0}
    obstacles:
      - {center: [23.114, 17.031], radius: 2.028}
      - {center: [28.78, 30.109], radius: 2.166}
      - {center: [30.163, 13.985], radius: 2.057}
      - {center: [28.741, 22.25], radius: 1.522}
      - {center: [18.972, 34.878], radius: 1.55}
      - {center: [20.302, 26.683], radius: 1.717}
    oracle: {waypoints: [[24.224, 41.055], [23.625, 30.75], [25.125, 26.125], [24.25, 23.75], [18.75, 20.5], [17.75, 18.375], [17.625, 16.375], [18.375, 14.125], [26.875, 6.625], [27.894, 6.656]], planned_length: 43.1835, driven_length: 42.042, optimal_time: 14.014, step_limit: 85, oracle_steps: 50, min_clearance: 2.2609, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.54, average_visibility: 6.4379, dispersion: 4.1724, characteristic_dimension: 5.2691, tortuosity: 1.2483, trap_depth: 0.0096, score: 0.4011}
  - name: corridor-hard-004
    dim: 2
    family: corridor
    tier: hard
    step_limit: 74
    start: {position: [39.109, 16.578], heading: -2.824}
    target: {center: [9.864, 5.263], radius: 2.0}
    obstacles:
      - {center: [25.193, 10.402], radius: 2.988}
      - {center: [19.399, 2.757], radius: 1.734}
      - {center: [32.479, 14.982], radius: 1.699}
      - {center: [15.777, 8.882], radius: 1.589}
    oracle: {waypoints: [[39.109, 16.578], [33.25, 20.125], [31.0, 20.0], [12.75, 13.0], [9.875, 8.375], [9.864, 5.263]], planned_length: 37.2067, driven_length: 36.6022, optimal_time: 12.2007, step_limit: 74, oracle_steps: 42, min_clearance: 2.9857, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1009, average_visibility: 6.684, dispersion: 2.6133, characteristic_dimension: 10.1376, tortuosity: 1.1865, trap_depth: 0.0, score: 0.2648}
  - name: corridor-hard-005
    dim: 2
    family: corridor
    tier: hard
    step_limit: 83
    start: {position: [8.724, 9.252], heading: 1.58}
    target: {center: [11.622, 40.074], radius: 2.0}
    obstacles:
      - {center: [9.726, 21.804], radius: 2.678}
      - {center: [13.874, 29.101], radius: 2.043}
      - {center: [6.356, 28.673], radius: 1.709}
      - {center: [4.761, 16.402], radius: 1.517}
      - {center: [9.578, 34.334], radius: 1.658}
      - {center: [15.323, 15.456], radius: 1.849}
    oracle: {waypoints: [[8.724, 9.252], [17.625, 10.625], [19.25, 11.75], [20.5, 14.0], [20.625, 16.25], [19.125, 31.0], [11.622, 40.074]], planned_length: 42.4104, driven_length: 41.4648, optimal_time: 13.8216, step_limit: 83, oracle_steps: 48, min_clearance: 3.341, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2146, average_visibility: 6.7044, dispersion: 2.2924, characteristic_dimension: 10.2311, tortuosity: 1.3699, trap_depth: 0.0072, score: 0.2718}
  - name: corridor-hard-006
    dim: 2
    family: corridor
    tier: hard
    step_limit: 84
    start: {position: [27.73, 7.823], heading: 1.96}
    target: {center: [14.0, 36.889], radius: 2.0}
    obstacles:
      - {center: [19.463, 17.208], radius: 2.788}
      - {center: [19.191, 28.846], radius: 1.515}
      - {center: [21.357, 34.583], radius: 1.565}
      - {center: [29.288, 17.653], radius: 1.86}
      - {center: [14.644, 23.181], radius: 1.62}
      - {center: [12.414, 30.198], radius: 1.508}
    oracle: {waypoints: [[27.73, 7.823], [24.875, 16.5], [25.625, 36.125], [25.5, 37.5], [24.25, 38.75], [21.375, 39.75], [14.0, 36.889]], planned_length: 42.8768, driven_length: 41.9505, optimal_time: 13.9835, step_limit: 84, oracle_steps: 48, min_clearance: 2.4397, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.5759, dispersion: 3.1561, characteristic_dimension: 5.2039, tortuosity: 1.3338, trap_depth: 0.0813, score: 0.389}
  - name: corridor-hard-007
    dim: 2
    family: corridor
    tier: hard
    step_limit: 91
    start: {position: [40.865, 9.38], heading: 2.433}
    target: {center: [25.111, 40.1], radius: 2.0}
    obstacles:
      - {center: [23.723, 33.144], radius: 1.911}
      - {center: [29.121, 26.96], radius: 2.812}
      - {center: [32.21, 36.383], radius: 2.096}
      - {center: [39.431, 20.18], radius: 1.921}
      - {center: [31.229, 16.971], radius: 2.186}
    oracle: {waypoints: [[40.865, 9.38], [44.75, 19.125], [44.625, 21.75], [36.875, 39.5], [34.75, 41.375], [32.125, 42.0], [25.111, 40.1]], planned_length: 45.2861, driven_length: 45.1903, optimal_time: 15.0634, step_limit: 91, oracle_steps: 51, min_clearance: 3.3995, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3283, average_visibility: 6.7171, dispersion: 2.3388, characteristic_dimension: 8.6507, tortuosity: 1.3117, trap_depth: 0.0778, score: 0.2892}
  - name: corridor-hard-008
    dim: 2
    family: corridor
    tier: hard
    step_limit: 79
    start: {position: [5.796, 14.424], heading: -0.589}
    target: {center: [39.755, 9.128], radius: 2.0}
    obstacles:
      - {center: [19.76, 15.648], radius: 2.912}
      - {center: [24.171, 8.028], radius: 2.773}
      - {center: [33.634, 9.519], radius: 1.945}
      - {center: [12.939, 7.706], radius: 1.821}
    oracle: {waypoints: [[5.796, 14.424], [18.125, 21.875], [21.375, 21.875], [36.75, 14.0], [39.875, 9.375], [39.755, 9.128]], planned_length: 40.7864, driven_length: 39.3697, optimal_time: 13.1232, step_limit: 79, oracle_steps: 44, min_clearance: 3.061, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1464, average_visibility: 6.722, dispersion: 1.7697, characteristic_dimension: 10.2041, tortuosity: 1.1867, trap_depth: 0.1273, score: 0.247}
  - name: corridor-hard-009
    dim: 2
    family: corridor
    tier: hard
    step_limit: 74
    start: {position: [44.694, 32.877], heading: -2.648}
    target: {center: [16.926, 17.341], radius: 2.0}
    obstacles:
      - {center: [28.531, 21.368], radius: 2.626}
      - {center: [19.394, 25.374], radius: 1.897}
      - {center: [34.283, 30.386], radius: 2.275}
      - {center: [38.588, 23.906], radius: 1.768}
    oracle: {waypoints: [[44.694, 32.877], [34.125, 36.25], [31.5, 35.5], [29.25, 33.25], [22.875, 21.75], [17.625, 17.375], [16.926, 17.341]], planned_length: 37.6888, driven_length: 36.7659, optimal_time: 12.2553, step_limit: 74, oracle_steps: 41, min_clearance: 2.4208, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5061, average_visibility: 6.551, dispersion: 2.9474, characteristic_dimension: 5.4562, tortuosity: 1.1845, trap_depth: 0.1707, score: 0.3677}
  - name: corridor-hard-010
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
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
    oracle: {waypoints: [[43.84, 5.416], [33.375, 10.125], [31.625, 12.25], [31.125, 14.375], [31.375, 22.75], [32.5, 23.5], [40.375, 30.5], [40.078, 38.728]], planned_length: 44.9121, driven_length: 43.8888, optimal_time: 14.6296, step_limit: 88, oracle_steps: 53, min_clearance: 2.6695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.58, average_visibility: 6.5163, dispersion: 3.7127, characteristic_dimension: 6.2587, tortuosity: 1.3397, trap_depth: 0.0, score: 0.3824}
  - name: corridor-hard-011
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
    start: {position: [27.664, 8.114], heading: 1.151}
    target: {center: [42.204, 38.538], radius: 2.0}
    obstacles:
      - {center: [36.536, 32.221], radius: 2.702}
      - {center: [35.772, 19.207], radius: 2.573}
      - {center: [26.903, 15.161], radius: 2.112}
      - {center: [43.008, 26.587], radius: 2.322}
      - {center: [33.197, 11.977], radius: 1.687}
    oracle: {waypoints: [[27.664, 8.114], [22.25, 12.0], [21.375, 14.125], [21.625, 17.125], [31.75, 36.25], [36.375, 38.625], [42.204, 38.538]], planned_length: 44.6414, driven_length: 43.8179, optimal_time: 14.606, step_limit: 88, oracle_steps: 51, min_clearance: 3.0574, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0695, average_visibility: 6.699, dispersion: 1.9, characteristic_dimension: 10.0812, tortuosity: 1.3239, trap_depth: 0.0, score: 0.266}
  - name: corridor-hard-012
    dim: 2
    family: corridor
    tier: hard
    step_limit: 77
    start: {position: [23.417, 9.418], heading: 2.352}
    target: {center: [7.361, 38.617], radius: 2.0}
    obstacles:
      - {center: [19.089, 20.76], radius: 2.177}
      - {center: [7.907, 31.851], radius: 2.149}
      - {center: [17.943, 12.74], radius: 1.58}
      - {center: [11.748, 18.615], radius: 1.752}
      - {center: [16.874, 29.325], radius: 1.563}
    oracle: {waypoints: [[23.417, 9.418], [24.625, 22.125], [21.125, 32.125], [12.875, 38.625], [7.361, 38.617]], planned_length: 39.3761, driven_length: 38.1773, optimal_time: 12.7258, step_limit: 77, oracle_steps: 43, min_clearance: 3.1388, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2056, average_visibility: 6.7434, dispersion: 2.5157, characteristic_dimension: 10.2196, tortuosity: 1.1817, trap_depth: 0.0112, score: 0.2567}
  - name: corridor-hard-013
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [36.589, 14.048], heading: 1.403}
    target: {center: [26.491, 44.679], radius: 2.0}
    obstacles:
      - {center: [32.431, 33.613], radius: 1.905}
      - {center: [31.044, 18.638], radius: 2.321}
      - {center: [37.941, 28.559], radius: 2.504}
      - {center: [25.808, 31.838], radius: 1.87}
      - {center: [26.997, 24.893], radius: 1.756}
    oracle: {waypoints: [[36.589, 14.048], [43.75, 27.0], [43.875, 29.5], [42.875, 32.0], [26.491, 44.679]], planned_length: 40.7125, driven_length: 40.1683, optimal_time: 13.3894, step_limit: 81, oracle_steps: 43, min_clearance: 2.992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2112, average_visibility: 6.6945, dispersion: 2.561, characteristic_dimension: 9.5581, tortuosity: 1.2623, trap_depth: 3.2591, score: 0.355}
  - name: corridor-hard-014
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
    start: {position: [40.659, 6.812], heading: 1.79}
    target: {center: [39.875, 38.554], radius: 2.0}
    obstacles:
      - {center: [43.081, 31.141], radius: 2.044}
      - {center: [34.56, 18.749], radius: 2.043}
      - {center: [34.651, 28.901], radius: 2.279}
      - {center: [44.948, 15.368], radius: 1.546}
      - {center: [44.285, 24.422], radius: 1.619}
      - {center: [35.247, 12.042], radius: 1.679}
    oracle: {waypoints: [[40.659, 6.812], [39.625, 21.125], [36.75, 23.625], [32.0, 23.75], [30.625, 24.75], [29.625, 26.0], [28.875, 28.625], [29.75, 32.0], [37.375, 38.625], [39.875, 38.554]], planned_length: 45.0315, driven_length: 43.9369, optimal_time: 14.6456, step_limit: 88, oracle_steps: 55, min_clearance: 2.6766, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8894, average_visibility: 6.4934, dispersion: 3.5934, characteristic_dimension: 5.835, tortuosity: 1.4182, trap_depth: 0.0, score: 0.3844}
  - name: corridor-hard-015
    dim: 2
    family: corridor
    tier: hard
    step_limit: 86
    start: {position: [43.044, 27.604], heading: 3.122}
    target: {center: [8.883, 22.029], radius: 2.0}
    obstacles:
      - {center: [31.339, 29.605], radius: 1.834}
      - {center: [21.731, 22.885], radius: 1.744}
      - {center: [35.851, 22.348], radius: 2.876}
      - {center: [14.037, 25.051], radius: 1.84}
      - {center: [23.958, 30.26], radius: 2.511}
    oracle: {waypoints: [[43.044, 27.604], [41.625, 19.625], [40.0, 17.5], [38.125, 16.375], [35.125, 16.0], [20.125, 17.875], [8.883, 22.029]], planned_length: 43.0909, driven_length: 42.6258, optimal_time: 14.2086, step_limit: 86, oracle_steps: 48, min_clearance: 2.5386, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7813, average_visibility: 6.6512, dispersion: 2.2989, characteristic_dimension: 9.784, tortuosity: 1.2449, trap_depth: 0.022, score: 0.2812}
  - name: corridor-hard-016
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [9.35, 41.696], heading: -0.657}
    target: {center: [37.158, 21.065], radius: 2.0}
    obstacles:
      - {center: [28.237, 33.33], radius: 2.535}
      - {center: [14.862, 36.47], radius: 2.826}
      - {center: [22.46, 24.642], radius: 2.858}
      - {center: [32.259, 25.24], radius: 2.551}
      - {center: [22.477, 38.589], radius: 1.967}
    oracle: {waypoints: [[9.35, 41.696], [22.875, 44.125], [25.125, 43.375], [32.5, 37.625], [37.125, 29.875], [38.125, 23.75], [37.158, 21.065]], planned_length: 43.5498, driven_length: 42.289, optimal_time: 14.0963, step_limit: 85, oracle_steps: 47, min_clearance: 3.0481, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9984, average_visibility: 6.5729, dispersion: 3.2386, characteristic_dimension: 9.4465, tortuosity: 1.2577, trap_depth: 1.5007, score: 0.3378}
  - name: corridor-hard-017
    dim: 2
    family: corridor
    tier: hard
    step_limit: 83
    start: {position: [24.407, 39.725], heading: -1.611}
    target: {center: [17.679, 8.209], radius: 2.0}
    obstacles:
      - {center: [25.141, 19.118], radius: 2.52}
      - {center: [20.826, 27.177], radius: 2.346}
      - {center: [16.383, 18.744], radius: 1.772}
      - {center: [20.445, 35.284], radius: 1.842}
      - {center: [28.201, 29.568], radius: 2.149}
    oracle: {waypoints: [[24.407, 39.725], [18.75, 40.375], [17.0, 39.375], [16.0, 38.25], [15.0, 35.375], [11.125, 18.25], [11.875, 16.0], [17.679, 8.209]], planned_length: 41.9038, driven_length: 41.1603, optimal_time: 13.7201, step_limit: 83, oracle_steps: 49, min_clearance: 2.7217, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0226, average_visibility: 6.7363, dispersion: 2.2722, characteristic_dimension: 10.0425, tortuosity: 1.3003, trap_depth: 0.0013, score: 0.2726}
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
    oracle: {waypoints: [[9.065, 11.184], [17.375, 8.75], [20.0, 9.75], [23.375, 14.875], [23.48, 42.387]], planned_length: 45.1168, driven_length: 43.8985, optimal_time: 14.6328, step_limit: 88, oracle_steps: 51, min_clearance: 2.7671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6295, average_visibility: 6.7518, dispersion: 2.2857, characteristic_dimension: 9.631, tortuosity: 1.3126, trap_depth: 0.1669, score: 0.2958}
  - name: corridor-hard-019
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
    start: {position: [8.173, 30.137], heading: 0.41}
    target: {center: [43.577, 30.865], radius: 2.0}
    obstacles:
      - {center: [36.786, 28.993], radius: 2.345}
      - {center: [22.128, 32.733], radius: 1.668}
      - {center: [17.449, 24.757], radius: 2.741}
      - {center: [27.286, 27.152], radius: 2.868}
      - {center: [32.59, 35.384], radius: 2.27}
      - {center: [13.545, 35.164], radius: 1.64}
    oracle: {waypoints: [[8.173, 30.137], [16.25, 30.875], [17.5, 32.75], [18.375, 36.0], [19.75, 37.375], [32.625, 41.25], [35.5, 40.375], [43.625, 31.125], [43.577, 30.865]], planned_length: 44.7012, driven_length: 43.6398, optimal_time: 14.5466, step_limit: 88, oracle_steps: 52, min_clearance: 2.4472, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8057, average_visibility: 6.5325, dispersion: 3.4222, characteristic_dimension: 5.7291, tortuosity: 1.2623, trap_depth: 1.3184, score: 0.4009}
  - name: corridor-hard-020
    dim: 2
    family: corridor
    tier: hard
    step_limit: 79
    start: {position: [40.236, 21.774], heading: 2.714}
    target: {center: [8.87, 34.992], radius: 2.0}
    obstacles:
      - {center: [31.819, 23.984], radius: 2.454}
      - {center: [22.074, 25.896], radius: 1.911}
      - {center: [15.971, 36.568], radius: 2.202}
      - {center: [26.709, 33.959], radius: 2.95}
    oracle: {waypoints: [[40.236, 21.774], [32.375, 18.0], [29.75, 18.375], [19.5, 21.125], [8.875, 32.625], [8.87, 34.992]], planned_length: 40.0081, driven_length: 39.2108, optimal_time: 13.0703, step_limit: 79, oracle_steps: 45, min_clearance: 3.3174, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1817, average_visibility: 6.7387, dispersion: 2.1728, characteristic_dimension: 10.1879, tortuosity: 1.1754, trap_depth: 0.0429, score: 0.2508}
  - name: corridor-hard-021
    dim: 2
    family: corridor
    tier: hard
    step_limit: 91
    start: {position: [41.042, 37.33], heading: 3.103}
    target: {center: [7.597, 38.084], radius: 2.0}
    obstacles:
      - {center: [26.059, 37.395], radius: 2.734}
      - {center: [34.52, 33.378], radius: 2.478}
      - {center: [16.039, 34.408], radius: 2.638}
      - {center: [33.235, 43.183], radius: 2.013}
    oracle: {waypoints: [[41.042, 37.33], [39.625, 30.25], [38.0, 28.5], [35.625, 27.5], [32.875, 27.625], [14.875, 28.375], [12.5, 29.375], [7.625, 36.625], [7.597, 38.084]], planned_length: 45.7267, driven_length: 45.1679, optimal_time: 15.056, step_limit: 91, oracle_steps: 53, min_clearance: 3.1131, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1072, average_visibility: 6.6864, dispersion: 1.9348, characteristic_dimension: 10.1685, tortuosity: 1.3669, trap_depth: 0.0018, score: 0.2686}
  - name: corridor-hard-022
    dim: 2
    family: corridor
    tier: hard
    step_limit: 72
    start: {position: [40.365, 29.435], heading: 3.045}
    target: {center: [13.615, 44.888], radius: 2.0}
    obstacles:
      - {center: [20.859, 39.966], radius: 1.515}
      - {center: [30.857, 38.587], radius: 2.244}
      - {center: [25.211, 32.043], radius: 2.86}
      - {center: [36.002, 33.551], radius: 1.635}
    oracle: {waypoints: [[40.365, 29.435], [40.875, 35.25], [39.75, 37.125], [34.25, 43.25], [27.625, 44.875], [13.615, 44.888]], planned_length: 37.0873, driven_length: 35.6472, optimal_time: 11.8824, step_limit: 72, oracle_steps: 42, min_clearance: 2.8431, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0709, average_visibility: 6.5485, dispersion: 3.6133, characteristic_dimension: 8.5192, tortuosity: 1.2005, trap_depth: 0.0, score: 0.316}
  - name: corridor-hard-023
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [37.103, 33.49], heading: 2.514}
    target: {center: [5.187, 37.029], radius: 2.0}
    obstacles:
      - {center: [30.163, 33.08], radius: 2.884}
      - {center: [22.521, 39.264], radius: 1.848}
      - {center: [20.674, 30.298], radius: 1.932}
      - {center: [11.953, 39.546], radius: 2.329}
      - {center: [12.71, 31.318], radius: 2.248}
    oracle: {waypoints: [[37.103, 33.49], [33.75, 38.375], [24.125, 44.375], [12.125, 45.375], [10.25, 45.125], [8.5, 44.25], [5.125, 39.125], [5.187, 37.029]], planned_length: 41.3901, driven_length: 40.256, optimal_time: 13.4187, step_limit: 81, oracle_steps: 45, min_clearance: 2.7101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0707, average_visibility: 6.4802, dispersion: 3.6168, characteristic_dimension: 8.1258, tortuosity: 1.2889, trap_depth: 0.0, score: 0.3332}
  - name: corridor-hard-024
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [10.771, 33.098], heading: -0.494}
    target: {center: [38.634, 13.619], radius: 2.0}
    obstacles:
      - {center: [20.026, 29.595], radius: 2.701}
      - {center: [27.053, 24.317], radius: 2.277}
      - {center: [31.28, 17.452], radius: 2.114}
      - {center: [19.825, 19.666], radius: 1.61}
    oracle: {waypoints: [[10.771, 33.098], [19.875, 35.875], [22.0, 35.5], [24.0, 34.375], [31.625, 27.875], [38.625, 14.125], [38.634, 13.619]], planned_length: 39.9255, driven_length: 38.7042, optimal_time: 12.9014, step_limit: 78, oracle_steps: 42, min_clearance: 2.6181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9226, average_visibility: 6.6275, dispersion: 2.5714, characteristic_dimension: 9.9329, tortuosity: 1.1744, trap_depth: 0.0, score: 0.2724}
  - name: corridor-hard-025
    dim: 2
    family: corridor
    tier: hard
    step_limit: 86
    start: {position: [35.742, 44.222], heading: -1.705}
    target: {center: [33.626, 9.697], radius: 2.0}
    obstacles:
      - {center: [29.029, 25.471], radius: 2.636}
      - {center: [30.302, 34.883], radius: 1.633}
      - {center: [34.582, 15.578], radius: 2.705}
      - {center: [37.822, 36.418], radius: 1.766}
      - {center: [38.322, 28.948], radius: 1.782}
    oracle: {waypoints: [[35.742, 44.222], [41.75, 40.0], [43.0, 37.5], [43.625, 28.875], [43.375, 27.375], [40.125, 12.75], [37.625, 10.125], [33.626, 9.697]], planned_length: 42.9351, driven_length: 42.6816, optimal_time: 14.2272, step_limit: 86, oracle_steps: 49, min_clearance: 3.2214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0414, average_visibility: 6.6622, dispersion: 2.9595, characteristic_dimension: 9.896, tortuosity: 1.2413, trap_depth: 0.0252, score: 0.2848}
  - name: corridor-hard-026
    dim: 2
    family: corridor
    tier: hard
    step_limit: 79
    start: {position: [43.594, 29.992], heading: -2.533}
    target: {center: [12.914, 22.123], radius: 2.0}
    obstacles:
      - {center: [22.037, 19.977], radius: 2.279}
      - {center: [32.851, 26.918], radius: 2.856}
      - {center: [19.91, 27.101], radius: 1.962}
      - {center: [26.142, 31.027], radius: 1.553}
    oracle: {waypoints: [[43.594, 29.992], [36.0, 21.375], [24.0, 14.5], [21.875, 14.125], [19.75, 14.625], [18.25, 15.625], [12.914, 22.123]], planned_length: 39.8674, driven_length: 39.1295, optimal_time: 13.0432, step_limit: 79, oracle_steps: 42, min_clearance: 3.4077, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1716, average_visibility: 6.7094, dispersion: 2.0745, characteristic_dimension: 10.1797, tortuosity: 1.2587, trap_depth: 3.601, score: 0.344}
  - name: corridor-hard-027
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [14.852, 19.061], heading: 1.087}
    target: {center: [38.758, 37.38], radius: 2.0}
    obstacles:
      - {center: [30.166, 30.407], radius: 2.16}
      - {center: [20.792, 23.296], radius: 2.921}
      - {center: [31.973, 37.873], radius: 2.037}
      - {center: [37.474, 29.407], radius: 1.597}
      - {center: [22.041, 31.652], radius: 2.213}
      - {center: [29.168, 22.941], radius: 2.269}
    oracle: {waypoints: [[14.852, 19.061], [20.125, 16.875], [20.625, 16.875], [20.875, 16.875], [30.75, 17.375], [32.75, 18.375], [41.75, 26.625], [42.5, 28.5], [42.375, 30.875], [38.758, 37.38]], planned_length: 42.6317, driven_length: 42.1524, optimal_time: 14.0508, step_limit: 85, oracle_steps: 49, min_clearance: 2.9997, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2672, average_visibility: 6.6475, dispersion: 2.5814, characteristic_dimension: 10.2685, tortuosity: 1.4155, trap_depth: 0.0539, score: 0.282}
  - name: corridor-hard-028
    dim: 2
    family: corridor
    tier: hard
    step_limit: 79
    start: {position: [7.563, 7.875], heading: 0.337}
    target: {center: [34.058, 22.473], radius: 2.0}
    obstacles:
      - {center: [26.595, 24.808], radius: 1.684}
      - {center: [26.893, 14.856], radius: 1.657}
      - {center: [19.224, 21.001], radius: 2.122}
      - {center: [11.571, 15.698], radius: 2.985}
      - {center: [15.813, 7.596], radius: 1.987}
    oracle: {waypoints: [[7.563, 7.875], [14.125, 2.375], [16.25, 2.125], [19.0, 3.125], [30.5, 11.125], [34.125, 17.625], [34.058, 22.473]], planned_length: 39.9278, driven_length: 39.3595, optimal_time: 13.1198, step_limit: 79, oracle_steps: 45, min_clearance: 3.4081, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0987, average_visibility: 6.4282, dispersion: 3.0186, characteristic_dimension: 5.6092, tortuosity: 1.3199, trap_depth: 0.0, score: 0.3623}
  - name: corridor-hard-029
    dim: 2
    family: corridor
    tier: hard
    step_limit: 85
    start: {position: [23.334, 13.861], heading: 1.694}
    target: {center: [19.939, 44.185], radius: 2.0}
    obstacles:
      - {center: [14.95, 37.342], radius: 2.668}
      - {center: [24.947, 20.882], radius: 2.214}
      - {center: [24.865, 37.424], radius: 2.99}
      - {center: [18.296, 27.711], radius: 1.88}
      - {center: [26.012, 29.076], radius: 1.51}
      - {center: [17.86, 17.938], radius: 1.524}
    oracle: {waypoints: [[23.334, 13.861], [28.5, 16.375], [29.75, 17.75], [30.75, 20.875], [31.375, 37.875], [30.875, 39.875], [28.75, 42.625], [23.375, 44.125], [19.939, 44.185]], planned_length: 42.4499, driven_length: 42.3017, optimal_time: 14.1006, step_limit: 85, oracle_steps: 49, min_clearance: 3.2489, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0643, average_visibility: 6.5813, dispersion: 3.1111, characteristic_dimension: 9.586, tortuosity: 1.3912, trap_depth: 0.0008, score: 0.3078}
  - name: corridor-hard-030
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [43.626, 30.192], heading: 2.592}
    target: {center: [13.385, 37.862], radius: 2.0}
    obstacles:
      - {center: [31.404, 38.874], radius: 1.901}
      - {center: [28.718, 31.723], radius: 2.077}
      - {center: [19.798, 36.58], radius: 2.355}
      - {center: [40.285, 36.865], radius: 2.565}
      - {center: [37.589, 26.999], radius: 1.779}
    oracle: {waypoints: [[43.626, 30.192], [36.875, 32.0], [35.0, 31.625], [31.5, 26.875], [29.375, 26.125], [27.125, 26.375], [16.125, 32.0], [13.375, 36.125], [13.385, 37.862]], planned_length: 38.368, driven_length: 37.3283, optimal_time: 12.4428, step_limit: 75, oracle_steps: 45, min_clearance: 2.8166, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8671, average_visibility: 6.4554, dispersion: 3.5226, characteristic_dimension: 5.9989, tortuosity: 1.2298, trap_depth: 0.0097, score: 0.3642}
  - name: corridor-hard-031
    dim: 2
    family: corridor
    tier: hard
    step_limit: 88
    start: {position: [13.13, 10.581], heading: 0.454}
    target: {center: [35.606, 36.472], radius: 2.0}
    obstacles:
      - {center: [20.253, 22.126], radius: 1.651}
      - {center: [19.433, 13.147], radius: 2.255}
      - {center: [32.815, 26.376], radius: 2.886}
      - {center: [24.211, 30.487], radius: 2.233}
      - {center: [25.936, 17.77], radius: 1.815}
      - {center: [13.87, 18.722], radius: 1.541}
    oracle: {waypoints: [[13.13, 10.581], [8.875, 18.0], [9.25, 20.75], [19.875, 34.25], [23.625, 36.375], [35.606, 36.472]], planned_length: 44.7993, driven_length: 43.7021, optimal_time: 14.5674, step_limit: 88, oracle_steps: 51, min_clearance: 3.4361, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1512, average_visibility: 6.761, dispersion: 2.1547, characteristic_dimension: 10.1817, tortuosity: 1.3066, trap_depth: 0.0, score: 0.2642}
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
    oracle: {waypoints: [[25.676, 41.684], [11.625, 27.875], [7.75, 21.125], [7.875, 18.25], [11.579, 11.777]], planned_length: 37.8195, driven_length: 36.9638, optimal_time: 12.3213, step_limit: 74, oracle_steps: 40, min_clearance: 2.2936, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5099, average_visibility: 6.6225, dispersion: 2.7974, characteristic_dimension: 9.5099, tortuosity: 1.1439, trap_depth: 0.0017, score: 0.2924}
  - name: corridor-hard-033
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [9.961, 36.339], heading: -0.824}
    target: {center: [27.494, 9.461], radius: 2.0}
    obstacles:
      - {center: [22.771, 13.618], radius: 1.917}
      - {center: [19.36, 22.892], radius: 1.686}
      - {center: [18.354, 29.772], radius: 1.759}
      - {center: [9.232, 26.892], radius: 2.309}
      - {center: [26.877, 19.135], radius: 1.647}
    oracle: {waypoints: [[9.961, 36.339], [15.25, 25.75], [14.375, 21.375], [18.25, 10.625], [20.625, 8.625], [23.5, 8.25], [27.494, 9.461]], planned_length: 37.903, driven_length: 37.4645, optimal_time: 12.4882, step_limit: 75, oracle_steps: 43, min_clearance: 2.3139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5656, average_visibility: 6.4985, dispersion: 3.3725, characteristic_dimension: 5.548, tortuosity: 1.1811, trap_depth: 0.0862, score: 0.3722}
  - name: corridor-hard-034
    dim: 2
    family: corridor
    tier: hard
    step_limit: 68
    start: {position: [8.577, 33.108], heading: -0.443}
    target: {center: [30.885, 11.922], radius: 2.0}
    obstacles:
      - {center: [18.248, 23.644], radius: 1.957}
      - {center: [24.915, 17.231], radius: 2.356}
      - {center: [13.495, 29.252], radius: 1.893}
    oracle: {waypoints: [[8.577, 33.108], [8.375, 27.5], [9.375, 25.75], [15.0, 19.25], [21.625, 12.375], [25.125, 11.375], [30.885, 11.922]], planned_length: 35.1967, driven_length: 33.9309, optimal_time: 11.3103, step_limit: 68, oracle_steps: 39, min_clearance: 2.8885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1611, average_visibility: 6.6306, dispersion: 2.6197, characteristic_dimension: 10.1632, tortuosity: 1.144, trap_depth: 0.0117, score: 0.2591}
  - name: corridor-hard-035
    dim: 2
    family: corridor
    tier: hard
    step_limit: 81
    start: {position: [30.108, 7.458], heading: 1.562}
    target: {center: [15.14, 39.296], radius: 2.0}
    obstacles:
      - {center: [27.632, 17.272], radius: 2.772}
      - {center: [19.111, 24.652], radius: 2.994}
      - {center: [12.138, 31.933], radius: 1.693}
      - {center: [21.392, 12.246], radius: 1.778}
      - {center: [21.493, 35.023], radius: 1.975}
    oracle: {waypoints: [[30.108, 7.458], [34.0, 17.125], [33.5, 19.5], [32.0, 21.875], [22.0, 30.0], [18.25, 30.875], [16.375, 34.375], [15.14, 39.296]], planned_length: 41.4368, driven_length: 40.4148, optimal_time: 13.4716, step_limit: 81, oracle_steps: 46, min_clearance: 2.3108, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8015, average_visibility: 6.4538, dispersion: 3.2455, characteristic_dimension: 5.8505, tortuosity: 1.1778, trap_depth: 0.0, score: 0.3565}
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
    oracle: {waypoints: [[18.343, 36.834], [31.75, 30.5], [38.5, 21.0], [38.75, 18.625], [35.439, 10.603]], planned_length: 37.5483, driven_length: 35.9692, optimal_time: 11.9897, step_limit: 72, oracle_steps: 39, min_clearance: 3.0992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2752, average_visibility: 6.6577, dispersion: 2.7763, characteristic_dimension: 10.2788, tortuosity: 1.1992, trap_depth: 0.1205, score: 0.2658}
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
    oracle: {waypoints: [[15.086, 24.519], [21.625, 20.375], [25.0, 20.625], [33.375, 23.25], [41.125, 34.125], [41.016, 40.562]], planned_length: 39.6944, driven_length: 38.9988, optimal_time: 12.9996, step_limit: 78, oracle_steps: 46, min_clearance: 3.1228, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0864, average_visibility: 6.6294, dispersion: 2.6375, characteristic_dimension: 10.1178, tortuosity: 1.3018, trap_depth: 0.0, score: 0.2798}
  - name: corridor-hard-038
    dim: 2
    family: corridor
    tier: hard
    step_limit: 82
    start: {position: [21.2, 10.99], heading: 2.104}
    target: {center: [11.981, 43.484], radius: 2.0}
    obstacles:
      - {center: [14.851, 21.166], radius: 1.944}
      - {center: [10.847, 29.095], radius: 2.437}
      - {center: [17.105, 38.811], radius: 2.085}
      - {center: [21.383, 25.861], radius: 2.08}
      - {center: [22.24, 17.831], radius: 2.086}
    oracle: {waypoints: [[21.2, 10.99], [10.75, 17.5], [5.25, 27.0], [4.875, 28.875], [5.125, 30.75], [11.981, 43.484]], planned_length: 41.5552, driven_length: 40.978, optimal_time: 13.6593, step_limit: 82, oracle_steps: 44, min_clearance: 3.2203, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3365, average_visibility: 6.6468, dispersion: 3.0952, characteristic_dimension: 8.4104, tortuosity: 1.2303, trap_depth: 0.0003, score: 0.2998}
  - name: corridor-hard-039
    dim: 2
    family: corridor
    tier: hard
    step_limit: 87
    start: {position: [23.702, 42.028], heading: -1.252}
    target: {center: [23.808, 6.1], radius: 2.0}
    obstacles:
      - {center: [20.707, 35.012], radius: 2.581}
      - {center: [29.209, 13.601], radius: 1.553}
      - {center: [27.685, 25.292], radius: 2.427}
      - {center: [22.961, 19.08], radius: 2.047}
      - {center: [20.002, 26.681], radius: 2.246}
    oracle: {waypoints: [[23.702, 42.028], [17.375, 40.125], [15.375, 38.0], [14.75, 36.25], [14.375, 25.5], [18.5, 15.75], [23.808, 6.1]], planned_length: 43.7401, driven_length: 43.0282, optimal_time: 14.3427, step_limit: 87, oracle_steps: 49, min_clearance: 3.0726, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2761, average_visibility: 6.6618, dispersion: 2.4091, characteristic_dimension: 10.2918, tortuosity: 1.2174, trap_depth: 3.4437, score: 0.339}
  - name: corridor-hard-040
    dim: 2
    family: corridor
    tier: hard
    step_limit: 77
    start: {position: [18.594, 12.637], heading: 1.634}
    target: {center: [13.283, 43.943], radius: 2.0}
    obstacles:
      - {center: [11.381, 25.37], radius: 2.848}
      - {center: [18.738, 18.353], radius: 1.55}
      - {center: [18.869, 31.232], radius: 2.061}
      - {center: [10.899, 36.319], radius: 2.539}
      - {center: [21.147, 24.116], radius: 1.627}
    oracle: {waypoints: [[18.594, 12.637], [22.75, 15.25], [26.25, 23.375], [25.875, 26.125], [23.875, 33.75], [13.283, 43.943]], planned_length: 39.1143, driven_length: 38.1835, optimal_time: 12.7278, step_limit: 77, oracle_steps: 44, min_clearance: 2.8411, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.213, average_visibility: 6.6646, dispersion: 2.9367, characteristic_dimension: 10.2258, tortuosity: 1.2318, trap_depth: 0.0052, score: 0.2726}
  - name: corridor-hard-041
    dim: 2
    family: corridor
    tier: hard
    step_limit: 75
    start: {position: [33.032, 7.965], heading: 2.858}
    target: {center: [8.199, 27.782], radius: 2.0}
    obstacles:
      - {center: [19.634, 21.564], radius: 2.684}
      - {center: [31.53, 16.684], radius: 1.994}
      - {center: [10.92, 21.5], radius: 1.855}
      - {center: [23.242, 9.748], radius: 2.101}
    oracle: {waypoints: [[33.032, 7.965], [24.875, 17.375], [25.625, 23.125], [24.25, 25.75], [19.625, 27.875], [8.199, 27.782]], planned_length: 37.7315, driven_length: 37.1847, optimal_time: 12.3949, step_limit: 75, oracle_steps: 44, min_clearance: 2.224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5827, average_visibility: 6.5455, dispersion: 3.3158, characteristic_dimension: 6.7838, tortuosity: 1.1876, trap_depth: 0.0, score: 0.3494}
  - name: corridor-hard-042
    dim: 2
    family: corridor
    tier: hard
    step_limit: 86
    start: {position: [25.661, 12.297], heading: 2.712}
    target: {center: [6.251, 38.942], radius: 2.0}
    obstacles:
      - {center: [22.875, 24.864], radius: 2.473}
      - {center: [14.445, 36.117], radius: 1.678}
      - {center: [12.431, 23.493], radius: 2.695}
      - {center: [19.418, 16.348], radius: 2.628}
      - {center: [6.012, 29.765], radius: 1.747}
    oracle: {waypoints: [[25.661, 12.297], [28.875, 24.375], [28.625, 26.5], [27.25, 29.0], [21.125, 31.875], [13.0, 31.125], [11.0, 32.25], [6.251, 38.942]], planned_length: 42.9174, driven_length: 42.507, optimal_time: 14.169, step_limit: 86, oracle_steps: 51, min_clearance: 3.04, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1301, average_visibility: 6.6149, dispersion: 3.341, characteristic_dimension: 7.365, tortuosity: 1.3019, trap_depth: 0.0, score: 0.3352}
  - name: corridor-hard-043
    dim: 2
    family: corridor
    tier: hard
    step_limit: 89
    start: {position: [10.146, 11.324], heading: 0.866}
    target: {center: [35.68, 35.379], radius: 2.0}
    obstacles:
      - {center: [26.216, 23.802], radius: 2.018}
      - {center: [14.117, 21.86], radius: 1.942}
      - {center: [35.009, 26.559], radius: 2.846}
      - {center: [29.327, 32.949], radius: 1.681}
      - {center: [18.918, 26.8], radius: 1.904}
      - {center: [16.05, 14.012], radius: 1.841}
    oracle: {waypoints: [[10.146, 11.324], [8.75, 22.875], [9.5, 24.75], [18.375, 32.625], [28.125, 38.0], [29.625, 38.125], [35.68, 35.379]], planned_length: 44.8068, driven_length: 44.1118, optimal_time: 14.7039, step_limit: 89, oracle_steps: 50, min_clearance: 2.5633, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8144, average_visibility: 6.6663, dispersion: 2.6519, characteristic_dimension: 9.8185, tortuosity: 1.2773, trap_depth: 0.0, score: 0.2896}
  - name: corridor-hard-044
    dim: 2
    family: corridor
    tier: hard
    step_limit: 86
    start: {position: [25.743, 44.911], heading: -2.081}
    target: {center: [25.599, 9.288], radius: 2.0}
    obstacles:
      - {center: [23.462, 27.98], radius: 2.218}
      - {center: [31.378, 34.661], radius: 2.26}
      - {center: [26.863, 17.588], radius: 2.29}
      - {center: [24.26, 35.262], radius: 1.592}
      - {center: [19.917, 20.721], radius: 1.86}
    oracle: {waypoints: [[25.743, 44.911], [19.625, 37.375], [14.5, 20.875], [15.125, 18.25], [24.125, 10.125], [25.599, 9.288]], planned_length: 43.5028, driven_length: 42.9193, optimal_time: 14.3064, step_limit: 86, oracle_steps: 46, min_clearance: 3.5002, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1853, average_visibility: 6.727, dispersion: 2.7386, characteristic_dimension: 10.1921, tortuosity: 1.2212, trap_depth: 0.0013, score: 0.2671}
  - name: corridor-hard-045
    dim: 2
    family: corridor
    tier: hard
    step_limit: 89
    start: {position: [39.751, 15.824], heading: 2.153}
    target: {center: [24.663, 44.225], radius: 2.0}
    obstacles:
      - {center: [28.348, 29.038], radius: 2.453}
      - {center: [32.254, 42.001], radius: 2.833}
      - {center: [36.262, 30.07], radius: 2.262}
      - {center: [32.548, 18.348], radius: 1.94}
      - {center: [23.641, 38.116], radius: 2.061}
      - {center: [41.675, 23.105], radius: 2.611}
    oracle: {waypoints: [[39.751, 15.824], [35.875, 22.375], [32.875, 23.875], [26.5, 23.375], [24.625, 24.375], [23.125, 26.125], [18.25, 36.75], [18.125, 38.875], [19.125, 41.375], [23.375, 44.125], [24.663, 44.225]], planned_length: 44.6556, driven_length: 44.199, optimal_time: 14.733, step_limit: 89, oracle_steps: 51, min_clearance: 2.8049, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7527, average_visibility: 6.4428, dispersion: 3.7556, characteristic_dimension: 5.7927, tortuosity: 1.3885, trap_depth: 0.0749, score: 0.393}
  - name: corridor-hard-046
    dim: 2
    family: corridor
    tier: hard
    step_limit: 77
    start: {position: [9.119, 12.566], heading: 2.065}
    target: {center: [9.775, 42.85], radius: 2.0}
    obstacles:
      - {center: [13.785, 22.175], radius: 2.663}
      - {center: [11.347, 30.788], radius: 2.099}
      - {center: [5.203, 25.056], radius: 2.233}
      - {center: [6.644, 18.207], radius: 1.6}
      - {center: [4.856, 37.99], radius: 2.687}
    oracle: {waypoints: [[9.119, 12.566], [18.0, 17.625], [19.375, 19.5], [20.0, 22.625], [16.125, 33.75], [9.775, 42.85]], planned_length: 38.6099, driven_length: 38.0801, optimal_time: 12.6934, step_limit: 77, oracle_steps: 44, min_clearance: 3.2801, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3443, average_visibility: 6.6435, dispersion: 2.7308, characteristic_dimension: 10.362, tortuosity: 1.2746, trap_depth: 0.0045, score: 0.2673}
  - name: corridor-hard-047
    dim: 2
    family: corridor
    tier: hard
    step_limit: 97
    start: {position: [39.775, 5.991], heading: 2.683}
    target: {center: [7.864, 6.946], radius: 2.0}
    obstacles:
      - {center: [15.952, 2.973], radius: 2.78}
      - {center: [22.355, 7.59], radius: 1.902}
      - {center: [30.513, 12.043], radius: 2.825}
      - {center: [32.74, 2.325], radius: 2.991}
      - {center: [13.62, 12.705], radius: 2.557}
      - {center: [24.569, 0.748], radius: 1.94}
    oracle: {waypoints: [[39.775, 5.991], [35.5, 16.0], [33.5, 17.625], [31.75, 18.25], [12.25, 18.625], [10.25, 17.75], [7.75, 14.25], [7.864, 6.946]], planned_length: 48.6116, driven_length: 48.2826, optimal_time: 16.0942, step_limit: 97, oracle_steps: 54, min_clearance: 3.3117, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1176, average_visibility: 6.6618, dispersion: 2.1327, characteristic_dimension: 10.1606, tortuosity: 1.5227, trap_depth: 0.0161, score: 0.2859}
  - name: corridor-hard-048
    dim: 2
    family: corridor
    tier: hard
    step_limit: 78
    start: {position: [25.961, 7.471], heading: 1.053}
    target: {center: [31.892, 37.903], radius: 2.0}
    obstacles:
      - {center: [30.65, 32.745], radius: 1.745}
      - {center: [28.544, 20.16], radius: 1.952}
      - {center: [21.778, 13.144], radius: 2.464}
      - {center: [34.66, 24.53], radius: 1.795}
      - {center: [25.28, 26.546], radius: 2.093}
      - {center: [33.565, 15.293], radius: 1.884}
    oracle: {waypoints: [[25.961, 7.471], [27.75, 13.625], [26.75, 15.5], [23.625, 18.5], [19.875, 25.0], [19.875, 28.0], [21.25, 30.5], [29.5, 37.875], [31.892, 37.903]], planned_length: 39.6811, driven_length: 38.7607, optimal_time: 12.9202, step_limit: 78, oracle_steps: 46, min_clearance: 2.2642, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6521, average_visibility: 6.4272, dispersion: 3.6875, characteristic_dimension: 5.3329, tortuosity: 1.2798, trap_depth: 1.1484, score: 0.4173}
  - name: corridor-hard-049
    dim: 2
    family: corridor
    tier: hard
    step_limit: 84
    start: {position: [9.665, 20.836], heading: -0.689}
    target: {center: [38.927, 8.269], radius: 2.0}
    obstacles:
      - {center: [25.022, 10.004], radius: 2.59}
      - {center: [16.276, 12.115], radius: 1.642}
      - {center: [16.63, 21.144], radius: 2.344}
      - {center: [31.995, 7.889], radius: 1.687}
      - {center: [35.523, 15.868], radius: 1.899}
      - {center: [26.086, 20.195], radius: 1.555}
    oracle: {waypoints: [[9.665, 20.836], [11.625, 9.875], [12.375, 8.75], [13.75, 7.625], [24.0, 4.0], [32.125, 2.625], [33.75, 3.0], [36.125, 4.75], [38.927, 8.269]], planned_length: 42.4923, driven_length: 41.999, optimal_time: 13.9997, step_limit: 84, oracle_steps: 47, min_clearance: 3.1964, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2901, average_visibility: 6.3277, dispersion: 3.9415, characteristic_dimension: 6.202, tortuosity: 1.3343, trap_depth: 0.052, score: 0.3717}
