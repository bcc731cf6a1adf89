layouts:
  - name: forest-easy-000
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [13.448, 10.072], heading: 0.456}
    target: {center: [44.524, 27.776], radius: 2.0}
    obstacles:
      - {center: [29.86, 10.644], radius: 1.46}
      - {center: [34.268, 32.648], radius: 1.193}
      - {center: [43.094, 14.515], radius: 2.233}
      - {center: [17.654, 23.744], radius: 1.779}
    oracle: {waypoints: [[13.448, 10.072], [44.524, 27.776]], planned_length: 35.7652, driven_length: 34.4965, optimal_time: 11.4988, step_limit: 69, oracle_steps: 35, min_clearance: 6.1465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 6.1678, average_visibility: 6.9905, dispersion: 0.3862, characteristic_dimension: 12.476, tortuosity: 1.0, trap_depth: 0.0, score: 0.0566}
  - name: forest-easy-001
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [12.468, 31.899], heading: -0.796}
    target: {center: [42.954, 19.86], radius: 2.0}
    obstacles:
      - {center: [35.837, 13.316], radius: 1.314}
      - {center: [15.194, 25.468], radius: 2.074}
      - {center: [35.821, 25.133], radius: 1.512}
      - {center: [27.834, 34.567], radius: 1.81}
      - {center: [9.471, 12.694], radius: 1.058}
    oracle: {waypoints: [[12.468, 31.899], [37.375, 19.875], [42.954, 19.86]], planned_length: 33.2365, driven_length: 31.7893, optimal_time: 10.5964, step_limit: 64, oracle_steps: 33, min_clearance: 2.4065, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5323, average_visibility: 6.7327, dispersion: 2.0448, characteristic_dimension: 8.9924, tortuosity: 1.014, trap_depth: 0.0, score: 0.2625}
  - name: forest-easy-002
    dim: 2
    family: forest
    tier: easy
    step_limit: 70
    start: {position: [9.285, 12.583], heading: 1.645}
    target: {center: [23.733, 44.209], radius: 2.0}
    obstacles:
      - {center: [30.589, 15.259], radius: 1.77}
      - {center: [7.259, 45.562], radius: 1.487}
      - {center: [23.106, 25.592], radius: 1.781}
      - {center: [11.166, 22.62], radius: 1.131}
    oracle: {waypoints: [[9.285, 12.583], [23.625, 35.875], [23.733, 44.209]], planned_length: 35.6871, driven_length: 34.8745, optimal_time: 11.6248, step_limit: 70, oracle_steps: 37, min_clearance: 2.7102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5297, average_visibility: 6.8206, dispersion: 1.6528, characteristic_dimension: 9.5625, tortuosity: 1.0264, trap_depth: 0.0, score: 0.2457}
  - name: forest-easy-003
    dim: 2
    family: forest
    tier: easy
    step_limit: 75
    start: {position: [32.105, 42.823], heading: -1.392}
    target: {center: [32.067, 7.699], radius: 2.0}
    obstacles:
      - {center: [39.36, 23.0], radius: 1.061}
      - {center: [32.094, 13.535], radius: 2.22}
      - {center: [17.618, 22.407], radius: 1.66}
      - {center: [17.826, 37.232], radius: 1.08}
      - {center: [47.842, 12.956], radius: 2.252}
    oracle: {waypoints: [[32.105, 42.823], [37.5, 12.875], [37.375, 11.25], [36.375, 9.75], [32.875, 7.625], [32.067, 7.699]], planned_length: 38.7686, driven_length: 37.4232, optimal_time: 12.4744, step_limit: 75, oracle_steps: 41, min_clearance: 2.5644, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5655, average_visibility: 6.7605, dispersion: 1.6051, characteristic_dimension: 8.9446, tortuosity: 1.1038, trap_depth: 0.0335, score: 0.2666}
  - name: forest-easy-004
    dim: 2
    family: forest
    tier: easy
    step_limit: 66
    start: {position: [10.328, 24.631], heading: 0.169}
    target: {center: [41.049, 29.01], radius: 2.0}
    obstacles:
      - {center: [27.111, 7.319], radius: 1.789}
      - {center: [39.411, 15.372], radius: 2.306}
      - {center: [20.53, 26.462], radius: 2.386}
      - {center: [17.225, 45.065], radius: 2.322}
      - {center: [31.367, 38.979], radius: 1.001}
    oracle: {waypoints: [[10.328, 24.631], [17.625, 31.625], [19.875, 32.375], [22.25, 32.125], [41.049, 29.01]], planned_length: 33.9227, driven_length: 32.8031, optimal_time: 10.9344, step_limit: 66, oracle_steps: 35, min_clearance: 3.6539, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3523, average_visibility: 6.8311, dispersion: 1.1533, characteristic_dimension: 10.3536, tortuosity: 1.0932, trap_depth: 0.0, score: 0.208}
  - name: forest-easy-005
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [8.628, 24.227], heading: 0.136}
    target: {center: [39.989, 31.619], radius: 2.0}
    obstacles:
      - {center: [32.159, 44.23], radius: 1.945}
      - {center: [16.783, 29.154], radius: 2.25}
      - {center: [25.173, 13.097], radius: 1.002}
      - {center: [18.13, 46.613], radius: 1.937}
      - {center: [38.042, 11.523], radius: 1.743}
    oracle: {waypoints: [[8.628, 24.227], [18.375, 23.625], [39.989, 31.619]], planned_length: 32.8105, driven_length: 31.956, optimal_time: 10.652, step_limit: 64, oracle_steps: 33, min_clearance: 3.3096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1716, average_visibility: 6.8635, dispersion: 0.9925, characteristic_dimension: 10.1777, tortuosity: 1.0183, trap_depth: 0.069, score: 0.2025}
  - name: forest-easy-006
    dim: 2
    family: forest
    tier: easy
    step_limit: 68
    start: {position: [37.716, 13.939], heading: 2.477}
    target: {center: [7.329, 30.323], radius: 2.0}
    obstacles:
      - {center: [16.323, 36.466], radius: 1.935}
      - {center: [14.332, 18.17], radius: 1.971}
      - {center: [33.363, 19.791], radius: 1.88}
      - {center: [28.327, 33.861], radius: 1.516}
      - {center: [13.732, 4.26], radius: 2.477}
    oracle: {waypoints: [[37.716, 13.939], [30.625, 15.125], [7.329, 30.323]], planned_length: 35.0047, driven_length: 33.5583, optimal_time: 11.1861, step_limit: 68, oracle_steps: 35, min_clearance: 3.1072, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1739, average_visibility: 6.8465, dispersion: 1.4648, characteristic_dimension: 10.2179, tortuosity: 1.014, trap_depth: 0.0, score: 0.2097}
  - name: forest-easy-007
    dim: 2
    family: forest
    tier: easy
    step_limit: 62
    start: {position: [13.323, 30.868], heading: 0.702}
    target: {center: [43.614, 41.104], radius: 2.0}
    obstacles:
      - {center: [15.621, 47.928], radius: 1.345}
      - {center: [32.969, 27.343], radius: 1.971}
      - {center: [21.536, 37.427], radius: 1.66}
      - {center: [44.598, 21.606], radius: 2.149}
    oracle: {waypoints: [[13.323, 30.868], [24.0, 32.875], [43.614, 41.104]], planned_length: 32.1343, driven_length: 30.9409, optimal_time: 10.3136, step_limit: 62, oracle_steps: 32, min_clearance: 3.5151, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2693, average_visibility: 6.9005, dispersion: 1.1077, characteristic_dimension: 10.3269, tortuosity: 1.005, trap_depth: 0.05, score: 0.1962}
  - name: forest-easy-008
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [11.089, 21.189], heading: 1.044}
    target: {center: [34.824, 42.147], radius: 2.0}
    obstacles:
      - {center: [21.903, 16.893], radius: 1.602}
      - {center: [42.924, 23.741], radius: 2.054}
      - {center: [36.475, 37.156], radius: 2.098}
      - {center: [5.177, 41.699], radius: 1.582}
    oracle: {waypoints: [[11.089, 21.189], [34.824, 42.147]], planned_length: 31.6637, driven_length: 30.3499, optimal_time: 10.1166, step_limit: 61, oracle_steps: 31, min_clearance: 2.8338, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7366, average_visibility: 6.895, dispersion: 0.5938, characteristic_dimension: 9.7413, tortuosity: 1.0, trap_depth: 0.0, score: 0.2086}
  - name: forest-easy-009
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [9.246, 9.379], heading: 0.748}
    target: {center: [38.662, 22.407], radius: 2.0}
    obstacles:
      - {center: [18.088, 21.385], radius: 1.642}
      - {center: [26.364, 1.877], radius: 2.266}
      - {center: [26.005, 13.999], radius: 1.042}
      - {center: [28.353, 30.705], radius: 1.908}
      - {center: [38.549, 5.922], radius: 1.445}
    oracle: {waypoints: [[9.246, 9.379], [34.375, 22.375], [38.662, 22.407]], planned_length: 32.5778, driven_length: 31.703, optimal_time: 10.5677, step_limit: 64, oracle_steps: 33, min_clearance: 2.7021, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5543, average_visibility: 6.8896, dispersion: 1.4242, characteristic_dimension: 8.1647, tortuosity: 1.0126, trap_depth: 0.0, score: 0.2575}
  - name: forest-easy-010
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [11.281, 44.403], heading: -1.53}
    target: {center: [17.385, 12.658], radius: 2.0}
    obstacles:
      - {center: [3.571, 26.032], radius: 1.628}
      - {center: [11.122, 14.605], radius: 1.927}
      - {center: [31.794, 29.32], radius: 1.627}
      - {center: [15.969, 35.028], radius: 1.62}
    oracle: {waypoints: [[11.281, 44.403], [11.125, 33.25], [17.385, 12.658]], planned_length: 32.6766, driven_length: 31.2458, optimal_time: 10.4153, step_limit: 63, oracle_steps: 32, min_clearance: 3.2666, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1993, average_visibility: 6.8192, dispersion: 1.6667, characteristic_dimension: 10.2037, tortuosity: 1.0108, trap_depth: 0.0011, score: 0.2135}
  - name: forest-easy-011
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [31.479, 7.72], heading: 1.349}
    target: {center: [39.705, 37.923], radius: 2.0}
    obstacles:
      - {center: [39.595, 23.528], radius: 1.364}
      - {center: [46.781, 8.886], radius: 1.244}
      - {center: [27.183, 30.115], radius: 2.338}
      - {center: [30.633, 16.148], radius: 1.258}
    oracle: {waypoints: [[31.479, 7.72], [35.625, 18.625], [34.875, 24.75], [39.705, 37.923]], planned_length: 31.8679, driven_length: 31.0943, optimal_time: 10.3648, step_limit: 63, oracle_steps: 33, min_clearance: 2.6054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5294, average_visibility: 6.7951, dispersion: 1.8915, characteristic_dimension: 9.1856, tortuosity: 1.018, trap_depth: 0.0243, score: 0.2562}
  - name: forest-easy-012
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [41.08, 43.734], heading: -2.024}
    target: {center: [17.997, 19.688], radius: 2.0}
    obstacles:
      - {center: [23.458, 31.325], radius: 1.84}
      - {center: [26.001, 17.583], radius: 1.261}
      - {center: [42.202, 27.139], radius: 2.176}
      - {center: [19.383, 46.835], radius: 1.266}
      - {center: [10.216, 39.9], radius: 2.175}
    oracle: {waypoints: [[41.08, 43.734], [23.125, 24.625], [17.997, 19.688]], planned_length: 33.3392, driven_length: 32.3632, optimal_time: 10.7877, step_limit: 65, oracle_steps: 33, min_clearance: 2.396, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.8587, dispersion: 1.363, characteristic_dimension: 9.5069, tortuosity: 1.0002, trap_depth: 0.0, score: 0.2361}
  - name: forest-easy-013
    dim: 2
    family: forest
    tier: easy
    step_limit: 70
    start: {position: [23.949, 43.215], heading: -0.82}
    target: {center: [37.921, 14.618], radius: 2.0}
    obstacles:
      - {center: [18.782, 12.824], radius: 1.163}
      - {center: [36.699, 21.289], radius: 1.529}
      - {center: [25.967, 35.148], radius: 2.139}
      - {center: [12.331, 25.753], radius: 2.18}
      - {center: [48.209, 37.235], radius: 1.121}
    oracle: {waypoints: [[23.949, 43.215], [30.625, 38.375], [32.625, 31.125], [31.875, 19.75], [32.875, 18.0], [37.921, 14.618]], planned_length: 35.2565, driven_length: 34.7281, optimal_time: 11.576, step_limit: 70, oracle_steps: 39, min_clearance: 3.1801, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1833, average_visibility: 6.7321, dispersion: 1.972, characteristic_dimension: 10.191, tortuosity: 1.1077, trap_depth: 0.0021, score: 0.2371}
  - name: forest-easy-014
    dim: 2
    family: forest
    tier: easy
    step_limit: 70
    start: {position: [6.158, 30.989], heading: -0.17}
    target: {center: [41.512, 33.131], radius: 2.0}
    obstacles:
      - {center: [20.732, 14.947], radius: 1.43}
      - {center: [26.943, 33.594], radius: 1.839}
      - {center: [30.68, 49.643], radius: 2.462}
      - {center: [10.06, 35.092], radius: 1.5}
      - {center: [35.583, 13.375], radius: 2.084}
    oracle: {waypoints: [[6.158, 30.989], [28.125, 28.375], [41.512, 33.131]], planned_length: 36.3287, driven_length: 34.9778, optimal_time: 11.6593, step_limit: 70, oracle_steps: 36, min_clearance: 3.1319, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0363, average_visibility: 6.8213, dispersion: 1.5238, characteristic_dimension: 10.0569, tortuosity: 1.0257, trap_depth: 0.016, score: 0.2204}
  - name: forest-easy-015
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [42.269, 29.885], heading: -2.663}
    target: {center: [15.043, 8.681], radius: 2.0}
    obstacles:
      - {center: [34.612, 28.932], radius: 1.317}
      - {center: [30.83, 4.506], radius: 2.104}
      - {center: [44.002, 14.615], radius: 1.825}
      - {center: [17.718, 13.519], radius: 2.113}
      - {center: [22.498, 28.473], radius: 1.76}
    oracle: {waypoints: [[42.269, 29.885], [19.375, 8.125], [15.043, 8.681]], planned_length: 35.9529, driven_length: 34.4155, optimal_time: 11.4718, step_limit: 69, oracle_steps: 38, min_clearance: 2.8469, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9394, average_visibility: 6.7906, dispersion: 1.4759, characteristic_dimension: 9.9395, tortuosity: 1.0418, trap_depth: 0.0, score: 0.227}
  - name: forest-easy-016
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [16.696, 10.401], heading: 1.871}
    target: {center: [17.147, 43.369], radius: 2.0}
    obstacles:
      - {center: [7.821, 19.062], radius: 2.467}
      - {center: [28.879, 28.75], radius: 2.405}
      - {center: [0.878, 34.221], radius: 1.099}
      - {center: [33.482, 14.176], radius: 1.985}
      - {center: [14.846, 38.057], radius: 1.79}
    oracle: {waypoints: [[16.696, 10.401], [20.125, 38.5], [19.25, 41.0], [17.147, 43.369]], planned_length: 34.1239, driven_length: 33.1493, optimal_time: 11.0498, step_limit: 67, oracle_steps: 35, min_clearance: 3.3193, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.339, average_visibility: 6.8875, dispersion: 0.8116, characteristic_dimension: 10.3456, tortuosity: 1.035, trap_depth: 0.0, score: 0.1915}
  - name: forest-easy-017
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [39.737, 25.898], heading: -2.595}
    target: {center: [8.05, 23.729], radius: 2.0}
    obstacles:
      - {center: [31.925, 25.291], radius: 1.525}
      - {center: [16.109, 36.068], radius: 1.753}
      - {center: [34.069, 39.343], radius: 1.635}
      - {center: [15.427, 21.057], radius: 1.705}
      - {center: [20.17, 9.427], radius: 1.935}
    oracle: {waypoints: [[39.737, 25.898], [32.875, 30.25], [30.5, 30.125], [8.05, 23.729]], planned_length: 33.8473, driven_length: 33.2288, optimal_time: 11.0763, step_limit: 67, oracle_steps: 37, min_clearance: 2.9592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8873, average_visibility: 6.7785, dispersion: 1.8394, characteristic_dimension: 9.9062, tortuosity: 1.0657, trap_depth: 0.0, score: 0.2405}
  - name: forest-easy-018
    dim: 2
    family: forest
    tier: easy
    step_limit: 72
    start: {position: [23.041, 13.691], heading: 0.807}
    target: {center: [42.028, 44.056], radius: 2.0}
    obstacles:
      - {center: [18.323, 41.846], radius: 1.472}
      - {center: [47.636, 36.839], radius: 1.91}
      - {center: [40.354, 13.623], radius: 2.173}
      - {center: [35.971, 31.03], radius: 2.447}
      - {center: [22.123, 28.492], radius: 2.442}
    oracle: {waypoints: [[23.041, 13.691], [31.125, 34.5], [42.028, 44.056]], planned_length: 36.8221, driven_length: 35.5927, optimal_time: 11.8642, step_limit: 72, oracle_steps: 37, min_clearance: 3.4483, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3269, average_visibility: 6.7865, dispersion: 1.7852, characteristic_dimension: 9.6723, tortuosity: 1.0282, trap_depth: 0.0, score: 0.2237}
  - name: forest-easy-019
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [33.179, 38.432], heading: -2.79}
    target: {center: [8.529, 18.912], radius: 2.0}
    obstacles:
      - {center: [23.057, 5.992], radius: 2.394}
      - {center: [14.139, 15.552], radius: 1.389}
      - {center: [9.116, 30.175], radius: 2.408}
      - {center: [41.403, 19.806], radius: 2.086}
      - {center: [24.616, 28.952], radius: 1.517}
    oracle: {waypoints: [[33.179, 38.432], [21.0, 32.5], [8.529, 18.912]], planned_length: 31.9902, driven_length: 31.0103, optimal_time: 10.3368, step_limit: 63, oracle_steps: 32, min_clearance: 3.1658, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2573, average_visibility: 6.8446, dispersion: 1.969, characteristic_dimension: 10.2651, tortuosity: 1.0174, trap_depth: 0.0, score: 0.2176}
  - name: forest-easy-020
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [25.71, 11.348], heading: 1.221}
    target: {center: [38.752, 39.459], radius: 2.0}
    obstacles:
      - {center: [42.634, 19.799], radius: 1.86}
      - {center: [35.014, 33.698], radius: 1.845}
      - {center: [19.938, 28.737], radius: 1.386}
      - {center: [21.155, 41.862], radius: 1.002}
    oracle: {waypoints: [[25.71, 11.348], [40.125, 32.125], [40.25, 34.875], [38.752, 39.459]], planned_length: 32.8633, driven_length: 31.9559, optimal_time: 10.652, step_limit: 64, oracle_steps: 34, min_clearance: 3.3695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.251, average_visibility: 6.8604, dispersion: 0.9925, characteristic_dimension: 10.3052, tortuosity: 1.0605, trap_depth: 0.0, score: 0.2031}
  - name: forest-easy-021
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [40.535, 21.776], heading: -2.767}
    target: {center: [6.295, 17.531], radius: 2.0}
    obstacles:
      - {center: [26.467, 3.055], radius: 2.046}
      - {center: [20.652, 30.093], radius: 1.525}
      - {center: [35.197, 14.449], radius: 1.391}
      - {center: [12.33, 7.811], radius: 2.414}
      - {center: [23.091, 18.013], radius: 2.021}
    oracle: {waypoints: [[40.535, 21.776], [21.75, 23.375], [6.295, 17.531]], planned_length: 35.3759, driven_length: 34.4634, optimal_time: 11.4878, step_limit: 69, oracle_steps: 36, min_clearance: 3.082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2094, average_visibility: 6.869, dispersion: 1.4965, characteristic_dimension: 9.4598, tortuosity: 1.0253, trap_depth: 0.0104, score: 0.2223}
  - name: forest-easy-022
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [14.799, 44.072], heading: -1.566}
    target: {center: [5.824, 10.089], radius: 2.0}
    obstacles:
      - {center: [18.955, 35.702], radius: 1.94}
      - {center: [7.448, 39.58], radius: 1.561}
      - {center: [18.04, 13.495], radius: 1.358}
      - {center: [3.748, 26.269], radius: 2.017}
    oracle: {waypoints: [[14.799, 44.072], [5.824, 10.089]], planned_length: 35.1482, driven_length: 33.4039, optimal_time: 11.1346, step_limit: 67, oracle_steps: 34, min_clearance: 4.0792, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1224, average_visibility: 6.8445, dispersion: 2.338, characteristic_dimension: 8.715, tortuosity: 1.0, trap_depth: 0.0, score: 0.2197}
  - name: forest-easy-023
    dim: 2
    family: forest
    tier: easy
    step_limit: 70
    start: {position: [6.852, 22.035], heading: -0.883}
    target: {center: [36.941, 10.186], radius: 2.0}
    obstacles:
      - {center: [16.983, 15.262], radius: 1.339}
      - {center: [39.334, 28.589], radius: 1.006}
      - {center: [17.246, 29.657], radius: 1.535}
      - {center: [29.277, 13.785], radius: 1.643}
    oracle: {waypoints: [[6.852, 22.035], [19.125, 19.625], [20.125, 18.75], [26.625, 9.375], [28.625, 8.625], [30.875, 8.875], [36.941, 10.186]], planned_length: 35.85, driven_length: 34.8398, optimal_time: 11.6133, step_limit: 70, oracle_steps: 40, min_clearance: 3.29, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0492, average_visibility: 6.7654, dispersion: 2.0966, characteristic_dimension: 9.7043, tortuosity: 1.1086, trap_depth: 0.0, score: 0.2504}
  - name: forest-easy-024
    dim: 2
    family: forest
    tier: easy
    step_limit: 59
    start: {position: [5.556, 33.249], heading: 0.162}
    target: {center: [36.106, 38.088], radius: 2.0}
    obstacles:
      - {center: [20.76, 43.767], radius: 1.181}
      - {center: [11.826, 23.646], radius: 1.655}
      - {center: [30.833, 18.698], radius: 1.362}
      - {center: [26.366, 30.201], radius: 1.114}
    oracle: {waypoints: [[5.556, 33.249], [36.106, 38.088]], planned_length: 30.9309, driven_length: 29.4954, optimal_time: 9.8318, step_limit: 59, oracle_steps: 30, min_clearance: 5.1551, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.1533, average_visibility: 6.9766, dispersion: 0.72, characteristic_dimension: 12.218, tortuosity: 1.0, trap_depth: 0.0, score: 0.0985}
  - name: forest-easy-025
    dim: 2
    family: forest
    tier: easy
    step_limit: 68
    start: {position: [9.243, 38.891], heading: -0.157}
    target: {center: [39.794, 21.935], radius: 2.0}
    obstacles:
      - {center: [43.117, 33.771], radius: 1.792}
      - {center: [31.17, 31.005], radius: 1.625}
      - {center: [27.156, 44.215], radius: 1.447}
      - {center: [12.376, 29.38], radius: 2.139}
      - {center: [12.461, 16.09], radius: 2.101}
    oracle: {waypoints: [[9.243, 38.891], [38.625, 21.875], [39.794, 21.935]], planned_length: 35.1241, driven_length: 33.95, optimal_time: 11.3167, step_limit: 68, oracle_steps: 35, min_clearance: 2.6728, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5396, average_visibility: 6.8408, dispersion: 1.493, characteristic_dimension: 9.565, tortuosity: 1.0052, trap_depth: 0.0, score: 0.2381}
  - name: forest-easy-026
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [42.557, 26.86], heading: -3.038}
    target: {center: [12.278, 39.985], radius: 2.0}
    obstacles:
      - {center: [18.429, 28.129], radius: 1.516}
      - {center: [30.853, 35.921], radius: 1.125}
      - {center: [15.974, 42.238], radius: 1.115}
    oracle: {waypoints: [[42.557, 26.86], [13.25, 38.5], [12.278, 39.985]], planned_length: 33.3088, driven_length: 31.603, optimal_time: 10.5343, step_limit: 64, oracle_steps: 33, min_clearance: 3.1899, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9762, average_visibility: 6.8699, dispersion: 1.6, characteristic_dimension: 9.9804, tortuosity: 1.0093, trap_depth: 0.0, score: 0.2208}
  - name: forest-easy-027
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [12.025, 13.316], heading: 1.346}
    target: {center: [28.359, 39.239], radius: 2.0}
    obstacles:
      - {center: [8.265, 42.34], radius: 1.985}
      - {center: [23.981, 37.422], radius: 1.696}
      - {center: [20.397, 23.925], radius: 2.093}
      - {center: [27.773, 10.446], radius: 2.25}
      - {center: [2.406, 30.41], radius: 1.372}
    oracle: {waypoints: [[12.025, 13.316], [15.375, 26.5], [22.625, 32.375], [25.25, 32.375], [26.75, 33.0], [28.875, 35.625], [28.359, 39.239]], planned_length: 34.2125, driven_length: 33.3088, optimal_time: 11.1029, step_limit: 67, oracle_steps: 40, min_clearance: 2.9866, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8954, average_visibility: 6.7164, dispersion: 1.942, characteristic_dimension: 9.9269, tortuosity: 1.1166, trap_depth: 0.112, score: 0.2534}
  - name: forest-easy-028
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [28.55, 18.186], heading: 1.076}
    target: {center: [43.87, 44.108], radius: 2.0}
    obstacles:
      - {center: [18.784, 30.658], radius: 2.258}
      - {center: [44.904, 31.733], radius: 1.252}
      - {center: [24.397, 43.877], radius: 1.64}
      - {center: [31.336, 26.175], radius: 1.929}
      - {center: [43.293, 18.22], radius: 1.367}
    oracle: {waypoints: [[28.55, 18.186], [35.25, 22.375], [40.5, 33.5], [43.87, 44.108]], planned_length: 31.3337, driven_length: 30.0507, optimal_time: 10.0169, step_limit: 61, oracle_steps: 32, min_clearance: 3.3174, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2325, average_visibility: 6.799, dispersion: 2.126, characteristic_dimension: 10.2401, tortuosity: 1.0406, trap_depth: 0.0, score: 0.2267}
  - name: forest-easy-029
    dim: 2
    family: forest
    tier: easy
    step_limit: 72
    start: {position: [7.009, 8.722], heading: -0.094}
    target: {center: [41.65, 12.396], radius: 2.0}
    obstacles:
      - {center: [29.004, 17.576], radius: 2.274}
      - {center: [18.117, 10.001], radius: 2.062}
      - {center: [18.752, 29.952], radius: 1.493}
    oracle: {waypoints: [[7.009, 8.722], [16.625, 15.375], [20.125, 14.5], [30.625, 12.0], [41.65, 12.396]], planned_length: 37.1265, driven_length: 35.6229, optimal_time: 11.8743, step_limit: 72, oracle_steps: 40, min_clearance: 2.8271, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7752, average_visibility: 6.7071, dispersion: 1.9067, characteristic_dimension: 9.4055, tortuosity: 1.0658, trap_depth: 0.0, score: 0.2546}
  - name: forest-easy-030
    dim: 2
    family: forest
    tier: easy
    step_limit: 76
    start: {position: [16.876, 39.997], heading: -1.249}
    target: {center: [26.386, 5.808], radius: 2.0}
    obstacles:
      - {center: [18.64, 34.341], radius: 1.827}
      - {center: [30.199, 21.948], radius: 2.373}
      - {center: [17.519, 9.686], radius: 1.635}
      - {center: [5.782, 32.156], radius: 1.03}
      - {center: [32.347, 39.782], radius: 1.367}
    oracle: {waypoints: [[16.876, 39.997], [22.0, 38.5], [25.125, 33.125], [24.375, 21.125], [26.386, 5.808]], planned_length: 39.0275, driven_length: 37.6178, optimal_time: 12.5393, step_limit: 76, oracle_steps: 43, min_clearance: 2.6984, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1076, average_visibility: 6.7772, dispersion: 1.8228, characteristic_dimension: 10.1291, tortuosity: 1.0998, trap_depth: 0.0, score: 0.235}
  - name: forest-easy-031
    dim: 2
    family: forest
    tier: easy
    step_limit: 73
    start: {position: [8.95, 35.278], heading: -0.582}
    target: {center: [39.367, 16.282], radius: 2.0}
    obstacles:
      - {center: [13.499, 15.713], radius: 2.201}
      - {center: [11.854, 28.827], radius: 1.889}
      - {center: [22.8, 42.725], radius: 1.854}
      - {center: [25.713, 26.142], radius: 1.316}
      - {center: [25.581, 4.06], radius: 1.093}
    oracle: {waypoints: [[8.95, 35.278], [14.0, 33.0], [26.125, 20.125], [39.367, 16.282]], planned_length: 37.014, driven_length: 36.1668, optimal_time: 12.0556, step_limit: 73, oracle_steps: 38, min_clearance: 2.4327, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5098, average_visibility: 6.7677, dispersion: 1.6133, characteristic_dimension: 9.5104, tortuosity: 1.0321, trap_depth: 0.0, score: 0.2484}
  - name: forest-easy-032
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [31.826, 6.163], heading: 1.374}
    target: {center: [36.504, 36.647], radius: 2.0}
    obstacles:
      - {center: [31.259, 26.41], radius: 2.257}
      - {center: [49.077, 14.93], radius: 2.212}
      - {center: [19.054, 32.228], radius: 1.292}
      - {center: [34.248, 12.519], radius: 2.411}
      - {center: [14.216, 16.626], radius: 2.255}
    oracle: {waypoints: [[31.826, 6.163], [28.5, 11.125], [28.375, 13.25], [30.125, 16.125], [37.0, 25.875], [36.504, 36.647]], planned_length: 34.1815, driven_length: 33.2006, optimal_time: 11.0669, step_limit: 67, oracle_steps: 39, min_clearance: 2.731, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7436, average_visibility: 6.6253, dispersion: 2.2174, characteristic_dimension: 9.7858, tortuosity: 1.1083, trap_depth: 0.111, score: 0.2669}
  - name: forest-easy-033
    dim: 2
    family: forest
    tier: easy
    step_limit: 59
    start: {position: [33.037, 41.083], heading: -2.771}
    target: {center: [6.41, 25.797], radius: 2.0}
    obstacles:
      - {center: [12.662, 23.309], radius: 2.026}
      - {center: [19.548, 49.388], radius: 2.171}
      - {center: [20.48, 11.102], radius: 1.145}
      - {center: [4.41, 36.832], radius: 1.694}
      - {center: [34.411, 20.244], radius: 2.319}
    oracle: {waypoints: [[33.037, 41.083], [6.41, 25.797]], planned_length: 30.7028, driven_length: 29.4788, optimal_time: 9.8263, step_limit: 59, oracle_steps: 30, min_clearance: 3.2096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2448, average_visibility: 6.8983, dispersion: 0.8065, characteristic_dimension: 10.2744, tortuosity: 1.0, trap_depth: 0.0, score: 0.1895}
  - name: forest-easy-034
    dim: 2
    family: forest
    tier: easy
    step_limit: 73
    start: {position: [34.085, 41.382], heading: -2.692}
    target: {center: [13.539, 12.942], radius: 2.0}
    obstacles:
      - {center: [32.259, 34.96], radius: 1.231}
      - {center: [35.751, 22.067], radius: 1.004}
      - {center: [18.928, 25.709], radius: 1.27}
      - {center: [11.255, 34.465], radius: 1.907}
      - {center: [19.31, 44.055], radius: 1.633}
    oracle: {waypoints: [[34.085, 41.382], [29.0, 38.375], [22.875, 29.625], [23.625, 24.875], [22.5, 22.5], [13.539, 12.942]], planned_length: 37.1268, driven_length: 36.1718, optimal_time: 12.0573, step_limit: 73, oracle_steps: 41, min_clearance: 3.1038, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2404, average_visibility: 6.8393, dispersion: 1.6133, characteristic_dimension: 10.2821, tortuosity: 1.0582, trap_depth: 0.0, score: 0.2169}
  - name: forest-easy-035
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [41.687, 30.066], heading: -2.851}
    target: {center: [7.197, 23.062], radius: 2.0}
    obstacles:
      - {center: [26.646, 33.583], radius: 2.173}
      - {center: [32.194, 17.099], radius: 1.436}
      - {center: [20.921, 17.935], radius: 1.786}
      - {center: [11.272, 38.252], radius: 1.754}
    oracle: {waypoints: [[41.687, 30.066], [7.197, 23.062]], planned_length: 35.194, driven_length: 33.4972, optimal_time: 11.1657, step_limit: 67, oracle_steps: 34, min_clearance: 4.2728, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2673, average_visibility: 6.9391, dispersion: 1.0, characteristic_dimension: 11.3472, tortuosity: 1.0, trap_depth: 0.0, score: 0.1453}
  - name: forest-easy-036
    dim: 2
    family: forest
    tier: easy
    step_limit: 63
    start: {position: [5.924, 42.852], heading: -0.46}
    target: {center: [30.197, 22.257], radius: 2.0}
    obstacles:
      - {center: [10.728, 35.85], radius: 1.009}
      - {center: [10.786, 12.568], radius: 2.262}
      - {center: [32.628, 28.699], radius: 1.199}
      - {center: [1.726, 26.72], radius: 1.796}
    oracle: {waypoints: [[5.924, 42.852], [14.0, 39.0], [30.197, 22.257]], planned_length: 32.2429, driven_length: 31.1149, optimal_time: 10.3716, step_limit: 63, oracle_steps: 32, min_clearance: 3.2458, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.244, average_visibility: 6.9097, dispersion: 1.3385, characteristic_dimension: 10.2495, tortuosity: 1.0129, trap_depth: 0.0, score: 0.2028}
  - name: forest-easy-037
    dim: 2
    family: forest
    tier: easy
    step_limit: 60
    start: {position: [28.556, 44.084], heading: -2.288}
    target: {center: [18.326, 15.385], radius: 2.0}
    obstacles:
      - {center: [34.188, 15.997], radius: 1.179}
      - {center: [12.598, 43.628], radius: 1.055}
      - {center: [35.984, 33.282], radius: 1.481}
      - {center: [25.607, 24.872], radius: 1.842}
      - {center: [7.007, 23.695], radius: 1.094}
    oracle: {waypoints: [[28.556, 44.084], [18.375, 18.625], [18.326, 15.385]], planned_length: 30.6596, driven_length: 29.8978, optimal_time: 9.9659, step_limit: 60, oracle_steps: 31, min_clearance: 2.5538, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5534, average_visibility: 6.8593, dispersion: 1.0, characteristic_dimension: 9.5541, tortuosity: 1.0063, trap_depth: 0.0, score: 0.2273}
  - name: forest-easy-038
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [31.229, 31.611], heading: -2.344}
    target: {center: [8.793, 9.665], radius: 2.0}
    obstacles:
      - {center: [28.003, 23.027], radius: 1.512}
      - {center: [16.736, 17.701], radius: 2.383}
      - {center: [4.825, 32.179], radius: 1.857}
      - {center: [39.085, 13.646], radius: 1.824}
      - {center: [25.855, 8.739], radius: 1.358}
    oracle: {waypoints: [[31.229, 31.611], [23.875, 25.875], [21.875, 14.75], [15.375, 9.625], [8.793, 9.665]], planned_length: 35.4894, driven_length: 34.207, optimal_time: 11.4023, step_limit: 69, oracle_steps: 40, min_clearance: 3.2214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0558, average_visibility: 6.7127, dispersion: 2.4615, characteristic_dimension: 8.6057, tortuosity: 1.1308, trap_depth: 0.0204, score: 0.2791}
  - name: forest-easy-039
    dim: 2
    family: forest
    tier: easy
    step_limit: 61
    start: {position: [10.685, 34.356], heading: -0.143}
    target: {center: [41.751, 27.462], radius: 2.0}
    obstacles:
      - {center: [14.439, 26.845], radius: 1.137}
      - {center: [22.011, 40.277], radius: 2.406}
      - {center: [28.255, 19.297], radius: 1.425}
      - {center: [40.164, 34.613], radius: 2.48}
      - {center: [37.23, 47.777], radius: 1.382}
    oracle: {waypoints: [[10.685, 34.356], [41.751, 27.462]], planned_length: 31.8217, driven_length: 30.4966, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 4.145, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1584, average_visibility: 6.914, dispersion: 1.6124, characteristic_dimension: 11.2235, tortuosity: 1.0, trap_depth: 0.0, score: 0.1638}
  - name: forest-easy-040
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [26.663, 44.872], heading: -1.61}
    target: {center: [23.982, 10.324], radius: 2.0}
    obstacles:
      - {center: [5.365, 26.902], radius: 1.148}
      - {center: [21.288, 25.652], radius: 1.959}
      - {center: [31.811, 39.49], radius: 2.295}
      - {center: [44.96, 32.54], radius: 1.053}
      - {center: [12.32, 40.033], radius: 1.178}
    oracle: {waypoints: [[26.663, 44.872], [26.625, 24.5], [23.982, 10.324]], planned_length: 34.7923, driven_length: 33.4136, optimal_time: 11.1379, step_limit: 67, oracle_steps: 34, min_clearance: 2.9037, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8639, average_visibility: 6.7755, dispersion: 1.6879, characteristic_dimension: 9.8648, tortuosity: 1.0041, trap_depth: 0.0, score: 0.2292}
  - name: forest-easy-041
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [6.353, 42.644], heading: -0.4}
    target: {center: [35.999, 29.686], radius: 2.0}
    obstacles:
      - {center: [33.729, 49.837], radius: 2.325}
      - {center: [18.371, 27.044], radius: 1.753}
      - {center: [27.963, 35.607], radius: 1.022}
      - {center: [6.962, 20.768], radius: 1.91}
      - {center: [28.67, 21.218], radius: 1.848}
    oracle: {waypoints: [[6.353, 42.644], [31.875, 29.625], [35.999, 29.686]], planned_length: 32.7752, driven_length: 31.8092, optimal_time: 10.6031, step_limit: 64, oracle_steps: 33, min_clearance: 2.5619, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5306, average_visibility: 6.9146, dispersion: 0.9474, characteristic_dimension: 9.5384, tortuosity: 1.013, trap_depth: 0.0, score: 0.2269}
  - name: forest-easy-042
    dim: 2
    family: forest
    tier: easy
    step_limit: 62
    start: {position: [6.269, 6.793], heading: 1.747}
    target: {center: [15.643, 37.14], radius: 2.0}
    obstacles:
      - {center: [1.003, 28.675], radius: 2.496}
      - {center: [16.465, 27.504], radius: 2.287}
      - {center: [30.487, 23.52], radius: 2.165}
      - {center: [23.686, 11.941], radius: 1.73}
    oracle: {waypoints: [[6.269, 6.793], [11.5, 30.5], [15.643, 37.14]], planned_length: 32.1038, driven_length: 30.8675, optimal_time: 10.2892, step_limit: 62, oracle_steps: 32, min_clearance: 3.0641, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.207, average_visibility: 6.8654, dispersion: 1.2308, characteristic_dimension: 10.259, tortuosity: 1.0108, trap_depth: 0.0195, score: 0.2027}
  - name: forest-easy-043
    dim: 2
    family: forest
    tier: easy
    step_limit: 68
    start: {position: [8.063, 14.492], heading: 0.358}
    target: {center: [41.681, 18.389], radius: 2.0}
    obstacles:
      - {center: [32.542, 8.215], radius: 1.925}
      - {center: [30.877, 31.949], radius: 1.306}
      - {center: [19.416, 18.965], radius: 1.276}
      - {center: [16.976, 30.568], radius: 1.792}
      - {center: [34.127, 19.827], radius: 1.537}
    oracle: {waypoints: [[8.063, 14.492], [35.125, 14.875], [41.681, 18.389]], planned_length: 34.5031, driven_length: 33.5788, optimal_time: 11.1929, step_limit: 68, oracle_steps: 35, min_clearance: 3.0991, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0359, average_visibility: 6.7935, dispersion: 2.1429, characteristic_dimension: 8.5358, tortuosity: 1.0195, trap_depth: 0.0053, score: 0.2558}
  - name: forest-easy-044
    dim: 2
    family: forest
    tier: easy
    step_limit: 71
    start: {position: [8.702, 7.234], heading: 0.786}
    target: {center: [37.881, 26.996], radius: 2.0}
    obstacles:
      - {center: [13.903, 22.836], radius: 2.338}
      - {center: [25.952, 16.076], radius: 1.197}
      - {center: [29.287, 33.061], radius: 1.033}
      - {center: [38.394, 6.07], radius: 1.138}
      - {center: [16.196, 5.706], radius: 1.41}
    oracle: {waypoints: [[8.702, 7.234], [33.625, 26.875], [37.881, 26.996]], planned_length: 35.9898, driven_length: 35.03, optimal_time: 11.6767, step_limit: 71, oracle_steps: 37, min_clearance: 2.5952, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5355, average_visibility: 6.8763, dispersion: 1.5862, characteristic_dimension: 9.5534, tortuosity: 1.0212, trap_depth: 0.0, score: 0.2421}
  - name: forest-easy-045
    dim: 2
    family: forest
    tier: easy
    step_limit: 67
    start: {position: [27.301, 8.484], heading: 2.162}
    target: {center: [6.754, 34.499], radius: 2.0}
    obstacles:
      - {center: [6.62, 18.922], radius: 1.267}
      - {center: [33.552, 27.014], radius: 1.602}
      - {center: [26.805, 40.447], radius: 2.414}
      - {center: [26.78, 14.855], radius: 2.169}
      - {center: [16.057, 30.339], radius: 1.574}
    oracle: {waypoints: [[27.301, 8.484], [23.0, 10.625], [6.875, 30.125], [6.754, 34.499]], planned_length: 34.4836, driven_length: 33.1823, optimal_time: 11.0608, step_limit: 67, oracle_steps: 36, min_clearance: 2.8879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3025, average_visibility: 6.8725, dispersion: 1.7842, characteristic_dimension: 10.3116, tortuosity: 1.0402, trap_depth: 0.0, score: 0.2146}
  - name: forest-easy-046
    dim: 2
    family: forest
    tier: easy
    step_limit: 65
    start: {position: [44.153, 23.866], heading: 2.749}
    target: {center: [15.99, 42.28], radius: 2.0}
    obstacles:
      - {center: [20.829, 27.357], radius: 1.738}
      - {center: [31.628, 38.462], radius: 2.486}
      - {center: [35.272, 24.023], radius: 1.817}
      - {center: [44.112, 35.945], radius: 1.494}
    oracle: {waypoints: [[44.153, 23.866], [15.99, 42.28]], planned_length: 33.6486, driven_length: 32.4603, optimal_time: 10.8201, step_limit: 65, oracle_steps: 33, min_clearance: 2.9564, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8763, average_visibility: 6.7469, dispersion: 1.8824, characteristic_dimension: 9.927, tortuosity: 1.0, trap_depth: 0.0, score: 0.2319}
  - name: forest-easy-047
    dim: 2
    family: forest
    tier: easy
    step_limit: 69
    start: {position: [6.57, 10.0], heading: 0.674}
    target: {center: [33.043, 33.293], radius: 2.0}
    obstacles:
      - {center: [39.84, 18.691], radius: 2.474}
      - {center: [5.396, 23.764], radius: 1.936}
      - {center: [18.913, 26.321], radius: 1.512}
      - {center: [15.235, 13.293], radius: 1.337}
    oracle: {waypoints: [[6.57, 10.0], [14.5, 18.125], [22.875, 23.25], [33.043, 33.293]], planned_length: 35.4637, driven_length: 34.2527, optimal_time: 11.4176, step_limit: 69, oracle_steps: 35, min_clearance: 2.6791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5649, average_visibility: 6.8151, dispersion: 1.7063, characteristic_dimension: 9.5652, tortuosity: 1.0057, trap_depth: 0.0, score: 0.2425}
  - name: forest-easy-048
    dim: 2
    family: forest
    tier: easy
    step_limit: 71
    start: {position: [38.398, 38.859], heading: -1.435}
    target: {center: [25.691, 5.295], radius: 2.0}
    obstacles:
      - {center: [43.822, 19.78], radius: 2.459}
      - {center: [27.139, 15.233], radius: 2.085}
      - {center: [12.238, 18.304], radius: 1.85}
      - {center: [19.085, 33.255], radius: 1.534}
      - {center: [43.715, 5.086], radius: 2.135}
    oracle: {waypoints: [[38.398, 38.859], [32.125, 12.625], [25.691, 5.295]], planned_length: 36.7268, driven_length: 35.486, optimal_time: 11.8287, step_limit: 71, oracle_steps: 37, min_clearance: 3.3483, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.372, average_visibility: 6.8777, dispersion: 1.0405, characteristic_dimension: 10.3902, tortuosity: 1.0233, trap_depth: 0.0084, score: 0.1932}
  - name: forest-easy-049
    dim: 2
    family: forest
    tier: easy
    step_limit: 64
    start: {position: [5.96, 38.805], heading: -0.915}
    target: {center: [16.749, 8.471], radius: 2.0}
    obstacles:
      - {center: [11.542, 18.663], radius: 1.139}
      - {center: [29.956, 18.856], radius: 2.208}
      - {center: [14.983, 31.703], radius: 1.899}
      - {center: [1.235, 25.86], radius: 1.155}
    oracle: {waypoints: [[5.96, 38.805], [16.625, 16.625], [16.749, 8.471]], planned_length: 32.7658, driven_length: 31.8583, optimal_time: 10.6194, step_limit: 64, oracle_steps: 33, min_clearance: 2.5186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5589, average_visibility: 6.7993, dispersion: 1.8647, characteristic_dimension: 9.5682, tortuosity: 1.0177, trap_depth: 0.0, score: 0.2483}
