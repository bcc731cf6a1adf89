layouts:
  - name: cup_mover-easy-000
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 66
    start: {position: [29.774, 7.627], heading: 1.906}
    target: {center: [25.992, 37.71], radius: 2.0}
    obstacles:
      - {center: [30.19, 24.948], radius: 1.5}
      - {center: [30.314, 23.956], radius: 1.5}
      - {center: [22.252, 23.95], radius: 1.5}
      - {center: [22.377, 22.958], radius: 1.5}
      - {center: [30.065, 25.94], radius: 1.5}
      - {center: [28.742, 25.774], radius: 1.5}
      - {center: [27.419, 25.608], radius: 1.5}
      - {center: [26.096, 25.441], radius: 1.5}
      - {center: [24.773, 25.275], radius: 1.5}
      - {center: [23.45, 25.109], radius: 1.5}
      - {center: [22.127, 24.942], radius: 1.5}
      - {center: [36.015, 21.649], radius: 2.5, velocity: [-0.397, -0.05]}
    oracle: {waypoints: [[29.774, 7.627], [35.25, 23.125], [34.875, 27.375], [33.75, 29.375], [25.992, 37.71]], planned_length: 34.385, driven_length: 32.9505, optimal_time: 10.9835, step_limit: 66, oracle_steps: 54, min_clearance: 2.0223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.958, average_visibility: 6.6474, dispersion: 1.4101, characteristic_dimension: 9.015, tortuosity: 1.1341, trap_depth: 2.2647, score: 0.3397}
  - name: cup_mover-easy-001
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [15.006, 35.296], heading: -0.888}
    target: {center: [36.044, 13.821], radius: 2.0}
    obstacles:
      - {center: [24.65, 18.316], radius: 1.5}
      - {center: [23.95, 19.03], radius: 1.5}
      - {center: [30.365, 23.915], radius: 1.5}
      - {center: [29.665, 24.629], radius: 1.5}
      - {center: [25.35, 17.602], radius: 1.5}
      - {center: [26.302, 18.535], radius: 1.5}
      - {center: [27.255, 19.468], radius: 1.5}
      - {center: [28.207, 20.401], radius: 1.5}
      - {center: [29.16, 21.334], radius: 1.5}
      - {center: [30.112, 22.267], radius: 1.5}
      - {center: [31.064, 23.2], radius: 1.5}
      - {center: [31.677, 30.8], radius: 2.5, velocity: [-0.286, -0.28]}
    oracle: {waypoints: [[15.006, 35.296], [32.5, 28.75], [36.125, 23.875], [36.044, 13.821]], planned_length: 34.808, driven_length: 33.8822, optimal_time: 11.2941, step_limit: 68, oracle_steps: 56, min_clearance: 2.0245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9545, average_visibility: 6.6301, dispersion: 1.461, characteristic_dimension: 8.9896, tortuosity: 1.1578, trap_depth: 2.4584, score: 0.3493}
  - name: cup_mover-easy-002
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [10.932, 20.704], heading: -0.114}
    target: {center: [41.143, 31.66], radius: 2.0}
    obstacles:
      - {center: [28.469, 24.149], radius: 1.5}
      - {center: [27.529, 23.808], radius: 1.5}
      - {center: [25.742, 31.67], radius: 1.5}
      - {center: [24.802, 31.329], radius: 1.5}
      - {center: [29.409, 24.49], radius: 1.5}
      - {center: [28.955, 25.744], radius: 1.5}
      - {center: [28.5, 26.997], radius: 1.5}
      - {center: [28.046, 28.251], radius: 1.5}
      - {center: [27.591, 29.504], radius: 1.5}
      - {center: [27.136, 30.757], radius: 1.5}
      - {center: [26.682, 32.011], radius: 1.5}
      - {center: [26.847, 16.891], radius: 2.5, velocity: [-0.136, 0.376]}
    oracle: {waypoints: [[10.932, 20.704], [28.375, 18.875], [32.25, 20.375], [41.143, 31.66]], planned_length: 36.0617, driven_length: 34.88, optimal_time: 11.6267, step_limit: 70, oracle_steps: 61, min_clearance: 2.073, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0341, average_visibility: 6.669, dispersion: 1.3014, characteristic_dimension: 9.0632, tortuosity: 1.1222, trap_depth: 0.0012, score: 0.2784}
  - name: cup_mover-easy-003
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [23.214, 39.227], heading: -2.153}
    target: {center: [18.983, 8.782], radius: 2.0}
    obstacles:
      - {center: [15.751, 22.621], radius: 1.5}
      - {center: [15.889, 23.611], radius: 1.5}
      - {center: [23.675, 21.519], radius: 1.5}
      - {center: [23.813, 22.51], radius: 1.5}
      - {center: [15.614, 21.63], radius: 1.5}
      - {center: [16.934, 21.447], radius: 1.5}
      - {center: [18.255, 21.263], radius: 1.5}
      - {center: [19.576, 21.08], radius: 1.5}
      - {center: [20.896, 20.896], radius: 1.5}
      - {center: [22.217, 20.713], radius: 1.5}
      - {center: [23.538, 20.529], radius: 1.5}
      - {center: [28.749, 24.853], radius: 2.5, velocity: [-0.396, 0.055]}
    oracle: {waypoints: [[23.214, 39.227], [28.875, 22.875], [28.375, 19.25], [27.625, 17.625], [18.983, 8.782]], planned_length: 35.1178, driven_length: 33.8025, optimal_time: 11.2675, step_limit: 68, oracle_steps: 51, min_clearance: 2.0323, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0059, average_visibility: 6.6569, dispersion: 1.3944, characteristic_dimension: 9.0191, tortuosity: 1.1425, trap_depth: 2.1695, score: 0.3365}
  - name: cup_mover-easy-004
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [41.345, 31.738], heading: 2.932}
    target: {center: [11.581, 23.541], radius: 2.0}
    obstacles:
      - {center: [23.252, 29.896], radius: 1.5}
      - {center: [24.216, 30.161], radius: 1.5}
      - {center: [25.376, 22.183], radius: 1.5}
      - {center: [26.34, 22.449], radius: 1.5}
      - {center: [22.288, 29.63], radius: 1.5}
      - {center: [22.642, 28.345], radius: 1.5}
      - {center: [22.996, 27.059], radius: 1.5}
      - {center: [23.35, 25.774], radius: 1.5}
      - {center: [23.704, 24.488], radius: 1.5}
      - {center: [24.058, 23.203], radius: 1.5}
      - {center: [24.412, 21.918], radius: 1.5}
      - {center: [30.192, 19.762], radius: 2.5, velocity: [-0.106, 0.386]}
    oracle: {waypoints: [[41.345, 31.738], [23.5, 35.125], [20.0, 34.125], [11.625, 24.625], [11.581, 23.541]], planned_length: 35.5531, driven_length: 34.4281, optimal_time: 11.476, step_limit: 69, oracle_steps: 37, min_clearance: 3.2647, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.189, average_visibility: 6.8129, dispersion: 1.1667, characteristic_dimension: 10.1979, tortuosity: 1.1516, trap_depth: 0.003, score: 0.2239}
  - name: cup_mover-easy-005
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 72
    start: {position: [28.674, 39.153], heading: -2.386}
    target: {center: [16.007, 9.636], radius: 2.0}
    obstacles:
      - {center: [17.988, 22.708], radius: 1.5}
      - {center: [18.382, 23.627], radius: 1.5}
      - {center: [25.339, 19.553], radius: 1.5}
      - {center: [25.734, 20.472], radius: 1.5}
      - {center: [17.593, 21.789], radius: 1.5}
      - {center: [18.819, 21.263], radius: 1.5}
      - {center: [20.044, 20.737], radius: 1.5}
      - {center: [21.269, 20.211], radius: 1.5}
      - {center: [22.494, 19.685], radius: 1.5}
      - {center: [23.72, 19.16], radius: 1.5}
      - {center: [24.945, 18.634], radius: 1.5}
      - {center: [28.519, 22.541], radius: 2.5, velocity: [-0.368, 0.158]}
    oracle: {waypoints: [[28.674, 39.153], [14.125, 26.25], [12.625, 22.375], [16.007, 9.636]], planned_length: 36.7818, driven_length: 35.6729, optimal_time: 11.891, step_limit: 72, oracle_steps: 38, min_clearance: 3.2581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1522, average_visibility: 6.8126, dispersion: 1.1141, characteristic_dimension: 10.1796, tortuosity: 1.1451, trap_depth: 0.0, score: 0.2233}
  - name: cup_mover-easy-006
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [37.08, 36.889], heading: -2.817}
    target: {center: [12.54, 14.369], radius: 2.0}
    obstacles:
      - {center: [20.053, 28.44], radius: 1.5}
      - {center: [20.79, 29.116], radius: 1.5}
      - {center: [25.462, 22.545], radius: 1.5}
      - {center: [26.199, 23.222], radius: 1.5}
      - {center: [19.317, 27.764], radius: 1.5}
      - {center: [20.218, 26.781], radius: 1.5}
      - {center: [21.12, 25.799], radius: 1.5}
      - {center: [22.021, 24.816], radius: 1.5}
      - {center: [22.923, 23.834], radius: 1.5}
      - {center: [23.824, 22.852], radius: 1.5}
      - {center: [24.726, 21.869], radius: 1.5}
      - {center: [21.378, 32.912], radius: 2.5, velocity: [0.27, -0.295]}
    oracle: {waypoints: [[37.08, 36.889], [30.25, 20.25], [22.375, 14.375], [12.54, 14.369]], planned_length: 37.6463, driven_length: 36.1233, optimal_time: 12.0411, step_limit: 73, oracle_steps: 40, min_clearance: 3.2588, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1008, average_visibility: 6.8488, dispersion: 1.0, characteristic_dimension: 10.1344, tortuosity: 1.1303, trap_depth: 2.3868, score: 0.2772}
  - name: cup_mover-easy-007
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 76
    start: {position: [9.827, 18.5], heading: 0.665}
    target: {center: [39.946, 32.786], radius: 2.0}
    obstacles:
      - {center: [28.076, 23.307], radius: 1.5}
      - {center: [27.172, 22.878], radius: 1.5}
      - {center: [24.647, 30.535], radius: 1.5}
      - {center: [23.744, 30.106], radius: 1.5}
      - {center: [28.979, 23.735], radius: 1.5}
      - {center: [28.408, 24.94], radius: 1.5}
      - {center: [27.836, 26.145], radius: 1.5}
      - {center: [27.265, 27.349], radius: 1.5}
      - {center: [26.694, 28.554], radius: 1.5}
      - {center: [26.122, 29.759], radius: 1.5}
      - {center: [25.551, 30.964], radius: 1.5}
      - {center: [26.538, 17.214], radius: 2.5, velocity: [-0.171, 0.361]}
    oracle: {waypoints: [[9.827, 18.5], [28.75, 18.125], [32.0, 19.75], [39.875, 30.375], [39.946, 32.786]], planned_length: 38.1976, driven_length: 37.5395, optimal_time: 12.5132, step_limit: 76, oracle_steps: 57, min_clearance: 2.0194, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.961, average_visibility: 6.6813, dispersion: 1.2727, characteristic_dimension: 8.9653, tortuosity: 1.1459, trap_depth: 0.0487, score: 0.2855}
  - name: cup_mover-easy-008
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 72
    start: {position: [34.74, 13.832], heading: 2.587}
    target: {center: [13.67, 36.781], radius: 2.0}
    obstacles:
      - {center: [24.665, 30.811], radius: 1.5}
      - {center: [25.341, 30.074], radius: 1.5}
      - {center: [18.772, 25.401], radius: 1.5}
      - {center: [19.448, 24.664], radius: 1.5}
      - {center: [23.989, 31.548], radius: 1.5}
      - {center: [23.006, 30.646], radius: 1.5}
      - {center: [22.024, 29.744], radius: 1.5}
      - {center: [21.042, 28.842], radius: 1.5}
      - {center: [20.06, 27.941], radius: 1.5}
      - {center: [19.078, 27.039], radius: 1.5}
      - {center: [18.096, 26.137], radius: 1.5}
      - {center: [19.393, 20.54], radius: 2.5, velocity: [0.295, 0.271]}
    oracle: {waypoints: [[34.74, 13.832], [16.5, 20.625], [13.25, 24.875], [13.67, 36.781]], planned_length: 36.7275, driven_length: 35.9384, optimal_time: 11.9795, step_limit: 72, oracle_steps: 44, min_clearance: 2.0319, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0181, average_visibility: 6.6458, dispersion: 1.4189, characteristic_dimension: 9.0485, tortuosity: 1.1789, trap_depth: 2.7051, score: 0.3537}
  - name: cup_mover-easy-009
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [21.022, 40.866], heading: -1.116}
    target: {center: [32.372, 9.92], radius: 2.0}
    obstacles:
      - {center: [25.361, 20.721], radius: 1.5}
      - {center: [25.017, 21.66], radius: 1.5}
      - {center: [32.872, 23.475], radius: 1.5}
      - {center: [32.527, 24.414], radius: 1.5}
      - {center: [25.705, 19.782], radius: 1.5}
      - {center: [26.957, 20.241], radius: 1.5}
      - {center: [28.209, 20.7], radius: 1.5}
      - {center: [29.461, 21.159], radius: 1.5}
      - {center: [30.713, 21.618], radius: 1.5}
      - {center: [31.964, 22.077], radius: 1.5}
      - {center: [33.216, 22.537], radius: 1.5}
      - {center: [19.767, 22.93], radius: 2.5, velocity: [0.376, 0.138]}
    oracle: {waypoints: [[21.022, 40.866], [20.125, 20.625], [21.625, 16.875], [30.875, 9.875], [32.372, 9.92]], planned_length: 37.3975, driven_length: 36.2121, optimal_time: 12.0707, step_limit: 73, oracle_steps: 50, min_clearance: 2.0594, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0219, average_visibility: 6.6754, dispersion: 1.3245, characteristic_dimension: 9.0302, tortuosity: 1.1346, trap_depth: 0.0017, score: 0.2813}
  - name: cup_mover-easy-010
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [28.993, 9.346], heading: 1.632}
    target: {center: [17.837, 38.115], radius: 2.0}
    obstacles:
      - {center: [24.566, 27.718], radius: 1.5}
      - {center: [24.928, 26.786], radius: 1.5}
      - {center: [17.107, 24.826], radius: 1.5}
      - {center: [17.469, 23.893], radius: 1.5}
      - {center: [24.204, 28.65], radius: 1.5}
      - {center: [22.961, 28.168], radius: 1.5}
      - {center: [21.718, 27.686], radius: 1.5}
      - {center: [20.475, 27.204], radius: 1.5}
      - {center: [19.232, 26.722], radius: 1.5}
      - {center: [17.989, 26.24], radius: 1.5}
      - {center: [16.746, 25.758], radius: 1.5}
      - {center: [31.617, 26.162], radius: 2.5, velocity: [-0.373, -0.145]}
    oracle: {waypoints: [[28.993, 9.346], [29.875, 27.625], [28.5, 31.25], [20.625, 38.125], [17.837, 38.115]], planned_length: 35.4191, driven_length: 33.8726, optimal_time: 11.2909, step_limit: 68, oracle_steps: 58, min_clearance: 2.0481, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9854, average_visibility: 6.6643, dispersion: 1.3147, characteristic_dimension: 8.9854, tortuosity: 1.1479, trap_depth: 0.018, score: 0.2852}
  - name: cup_mover-easy-011
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [39.969, 17.724], heading: 2.355}
    target: {center: [12.312, 31.075], radius: 2.0}
    obstacles:
      - {center: [25.561, 30.116], radius: 1.5}
      - {center: [26.462, 29.681], radius: 1.5}
      - {center: [22.083, 22.911], radius: 1.5}
      - {center: [22.984, 22.476], radius: 1.5}
      - {center: [24.661, 30.55], radius: 1.5}
      - {center: [24.081, 29.349], radius: 1.5}
      - {center: [23.501, 28.149], radius: 1.5}
      - {center: [22.922, 26.948], radius: 1.5}
      - {center: [22.342, 25.747], radius: 1.5}
      - {center: [21.762, 24.546], radius: 1.5}
      - {center: [21.183, 23.346], radius: 1.5}
      - {center: [23.758, 17.179], radius: 2.5, velocity: [0.174, 0.36]}
    oracle: {waypoints: [[39.969, 17.724], [21.75, 17.625], [18.125, 19.375], [12.375, 27.875], [12.312, 31.075]], planned_length: 35.7074, driven_length: 35.2385, optimal_time: 11.7462, step_limit: 71, oracle_steps: 52, min_clearance: 2.0276, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9725, average_visibility: 6.658, dispersion: 1.375, characteristic_dimension: 9.0376, tortuosity: 1.1627, trap_depth: 0.0492, score: 0.2888}
  - name: cup_mover-easy-012
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 74
    start: {position: [28.822, 8.873], heading: 2.159}
    target: {center: [20.133, 40.75], radius: 2.0}
    obstacles:
      - {center: [28.002, 29.447], radius: 1.5}
      - {center: [28.265, 28.483], radius: 1.5}
      - {center: [20.283, 27.343], radius: 1.5}
      - {center: [20.546, 26.379], radius: 1.5}
      - {center: [27.739, 30.412], radius: 1.5}
      - {center: [26.452, 30.061], radius: 1.5}
      - {center: [25.166, 29.711], radius: 1.5}
      - {center: [23.88, 29.36], radius: 1.5}
      - {center: [22.593, 29.01], radius: 1.5}
      - {center: [21.307, 28.659], radius: 1.5}
      - {center: [20.02, 28.308], radius: 1.5}
      - {center: [30.715, 26.041], radius: 2.5, velocity: [-0.386, -0.105]}
    oracle: {waypoints: [[28.822, 8.873], [15.875, 24.5], [15.0, 28.625], [20.133, 40.75]], planned_length: 37.6771, driven_length: 36.6613, optimal_time: 12.2204, step_limit: 74, oracle_steps: 39, min_clearance: 3.2262, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2465, average_visibility: 6.8185, dispersion: 1.1184, characteristic_dimension: 10.2473, tortuosity: 1.1403, trap_depth: 0.0165, score: 0.2191}
  - name: cup_mover-easy-013
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [38.204, 17.463], heading: 2.547}
    target: {center: [11.183, 35.436], radius: 2.0}
    obstacles:
      - {center: [25.42, 31.823], radius: 1.5}
      - {center: [26.253, 31.27], radius: 1.5}
      - {center: [20.99, 25.162], radius: 1.5}
      - {center: [21.823, 24.609], radius: 1.5}
      - {center: [24.588, 32.377], radius: 1.5}
      - {center: [23.849, 31.267], radius: 1.5}
      - {center: [23.111, 30.157], radius: 1.5}
      - {center: [22.373, 29.047], radius: 1.5}
      - {center: [21.634, 27.937], radius: 1.5}
      - {center: [20.896, 26.826], radius: 1.5}
      - {center: [20.157, 25.716], radius: 1.5}
      - {center: [31.214, 33.311], radius: 2.5, velocity: [-0.222, -0.333]}
    oracle: {waypoints: [[38.204, 17.463], [19.5, 20.125], [15.875, 23.125], [11.183, 35.436]], planned_length: 36.7727, driven_length: 35.3347, optimal_time: 11.7782, step_limit: 71, oracle_steps: 38, min_clearance: 3.1519, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2269, average_visibility: 6.8229, dispersion: 1.1275, characteristic_dimension: 10.2443, tortuosity: 1.1331, trap_depth: 2.2714, score: 0.2726}
  - name: cup_mover-easy-014
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 67
    start: {position: [34.23, 36.984], heading: -1.695}
    target: {center: [17.667, 11.352], radius: 2.0}
    obstacles:
      - {center: [22.459, 23.487], radius: 1.5}
      - {center: [23.002, 24.326], radius: 1.5}
      - {center: [29.179, 19.145], radius: 1.5}
      - {center: [29.721, 19.985], radius: 1.5}
      - {center: [21.917, 22.647], radius: 1.5}
      - {center: [23.037, 21.923], radius: 1.5}
      - {center: [24.156, 21.199], radius: 1.5}
      - {center: [25.276, 20.476], radius: 1.5}
      - {center: [26.396, 19.752], radius: 1.5}
      - {center: [27.516, 19.028], radius: 1.5}
      - {center: [28.636, 18.305], radius: 1.5}
      - {center: [32.808, 21.562], radius: 2.5, velocity: [-0.336, 0.217]}
    oracle: {waypoints: [[34.23, 36.984], [19.75, 28.125], [17.375, 24.75], [17.667, 11.352]], planned_length: 34.5031, driven_length: 33.4734, optimal_time: 11.1578, step_limit: 67, oracle_steps: 37, min_clearance: 3.2471, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9952, average_visibility: 6.8007, dispersion: 1.2143, characteristic_dimension: 9.9988, tortuosity: 1.1306, trap_depth: 0.1725, score: 0.2354}
  - name: cup_mover-easy-015
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [19.118, 8.955], heading: 1.406}
    target: {center: [26.329, 40.112], radius: 2.0}
    obstacles:
      - {center: [26.168, 27.78], radius: 1.5}
      - {center: [25.943, 26.806], radius: 1.5}
      - {center: [18.374, 29.584], radius: 1.5}
      - {center: [18.149, 28.61], radius: 1.5}
      - {center: [26.394, 28.754], radius: 1.5}
      - {center: [25.095, 29.055], radius: 1.5}
      - {center: [23.796, 29.356], radius: 1.5}
      - {center: [22.497, 29.656], radius: 1.5}
      - {center: [21.198, 29.957], radius: 1.5}
      - {center: [19.899, 30.258], radius: 1.5}
      - {center: [18.6, 30.558], radius: 1.5}
      - {center: [30.337, 22.71], radius: 2.5, velocity: [-0.39, 0.09]}
    oracle: {waypoints: [[19.118, 8.955], [30.625, 25.0], [31.375, 29.25], [26.329, 40.112]], planned_length: 36.0372, driven_length: 35.399, optimal_time: 11.7997, step_limit: 71, oracle_steps: 53, min_clearance: 2.0605, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0333, average_visibility: 6.6538, dispersion: 1.3699, characteristic_dimension: 9.0547, tortuosity: 1.1268, trap_depth: 0.0168, score: 0.2814}
  - name: cup_mover-easy-016
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 72
    start: {position: [31.523, 39.264], heading: -1.389}
    target: {center: [22.401, 8.279], radius: 2.0}
    obstacles:
      - {center: [23.31, 21.074], radius: 1.5}
      - {center: [23.592, 22.033], radius: 1.5}
      - {center: [30.984, 18.815], radius: 1.5}
      - {center: [31.267, 19.774], radius: 1.5}
      - {center: [23.027, 20.115], radius: 1.5}
      - {center: [24.307, 19.738], radius: 1.5}
      - {center: [25.586, 19.362], radius: 1.5}
      - {center: [26.865, 18.985], radius: 1.5}
      - {center: [28.144, 18.609], radius: 1.5}
      - {center: [29.423, 18.232], radius: 1.5}
      - {center: [30.702, 17.856], radius: 1.5}
      - {center: [33.125, 22.354], radius: 2.5, velocity: [-0.384, 0.113]}
    oracle: {waypoints: [[31.523, 39.264], [19.125, 24.375], [18.0, 20.125], [18.75, 17.5], [22.401, 8.279]], planned_length: 36.419, driven_length: 35.6316, optimal_time: 11.8772, step_limit: 72, oracle_steps: 39, min_clearance: 3.4653, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3309, average_visibility: 6.8222, dispersion: 1.3333, characteristic_dimension: 10.3562, tortuosity: 1.1275, trap_depth: 0.0023, score: 0.2173}
  - name: cup_mover-easy-017
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [30.712, 44.144], heading: -1.282}
    target: {center: [32.848, 13.347], radius: 2.0}
    obstacles:
      - {center: [27.286, 24.557], radius: 1.5}
      - {center: [27.216, 25.554], radius: 1.5}
      - {center: [35.266, 25.11], radius: 1.5}
      - {center: [35.197, 26.108], radius: 1.5}
      - {center: [27.355, 23.559], radius: 1.5}
      - {center: [28.685, 23.651], radius: 1.5}
      - {center: [30.015, 23.744], radius: 1.5}
      - {center: [31.345, 23.836], radius: 1.5}
      - {center: [32.675, 23.928], radius: 1.5}
      - {center: [34.006, 24.02], radius: 1.5}
      - {center: [35.336, 24.113], radius: 1.5}
      - {center: [23.985, 28.337], radius: 2.5, velocity: [0.399, 0.028]}
    oracle: {waypoints: [[30.712, 44.144], [40.0, 27.5], [40.375, 23.875], [39.875, 22.0], [32.848, 13.347]], planned_length: 35.7919, driven_length: 34.8726, optimal_time: 11.6242, step_limit: 70, oracle_steps: 37, min_clearance: 3.2572, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3556, average_visibility: 6.8101, dispersion: 1.2414, characteristic_dimension: 10.3781, tortuosity: 1.1594, trap_depth: 2.5518, score: 0.2794}
  - name: cup_mover-easy-018
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [13.094, 34.264], heading: -0.394}
    target: {center: [36.665, 14.019], radius: 2.0}
    obstacles:
      - {center: [23.976, 20.005], radius: 1.5}
      - {center: [23.218, 20.657], radius: 1.5}
      - {center: [29.189, 26.074], radius: 1.5}
      - {center: [28.43, 26.725], radius: 1.5}
      - {center: [24.735, 19.354], radius: 1.5}
      - {center: [25.604, 20.365], radius: 1.5}
      - {center: [26.473, 21.377], radius: 1.5}
      - {center: [27.341, 22.388], radius: 1.5}
      - {center: [28.21, 23.399], radius: 1.5}
      - {center: [29.079, 24.411], radius: 1.5}
      - {center: [29.947, 25.422], radius: 1.5}
      - {center: [27.997, 30.826], radius: 2.5, velocity: [-0.261, -0.303]}
    oracle: {waypoints: [[13.094, 34.264], [19.125, 17.75], [24.625, 14.125], [36.665, 14.019]], planned_length: 36.2084, driven_length: 34.839, optimal_time: 11.613, step_limit: 70, oracle_steps: 39, min_clearance: 3.0641, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9275, average_visibility: 6.8109, dispersion: 1.137, characteristic_dimension: 9.9805, tortuosity: 1.1653, trap_depth: 2.6668, score: 0.2996}
  - name: cup_mover-easy-019
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [26.345, 39.073], heading: -2.126}
    target: {center: [16.734, 10.586], radius: 2.0}
    obstacles:
      - {center: [16.512, 23.245], radius: 1.5}
      - {center: [16.832, 24.192], radius: 1.5}
      - {center: [24.092, 20.687], radius: 1.5}
      - {center: [24.412, 21.635], radius: 1.5}
      - {center: [16.193, 22.297], radius: 1.5}
      - {center: [17.456, 21.871], radius: 1.5}
      - {center: [18.719, 21.445], radius: 1.5}
      - {center: [19.983, 21.018], radius: 1.5}
      - {center: [21.246, 20.592], radius: 1.5}
      - {center: [22.509, 20.166], radius: 1.5}
      - {center: [23.773, 19.74], radius: 1.5}
      - {center: [29.608, 23.048], radius: 2.5, velocity: [-0.379, 0.128]}
    oracle: {waypoints: [[26.345, 39.073], [12.875, 27.25], [11.375, 23.75], [11.375, 20.875], [16.734, 10.586]], planned_length: 36.2066, driven_length: 35.4951, optimal_time: 11.8317, step_limit: 71, oracle_steps: 38, min_clearance: 3.2522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3182, average_visibility: 6.8054, dispersion: 1.1918, characteristic_dimension: 10.3185, tortuosity: 1.2043, trap_depth: 0.0035, score: 0.2252}
  - name: cup_mover-easy-020
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [27.333, 39.698], heading: -0.933}
    target: {center: [31.795, 7.434], radius: 2.0}
    obstacles:
      - {center: [24.784, 19.739], radius: 1.5}
      - {center: [24.647, 20.729], radius: 1.5}
      - {center: [32.709, 20.835], radius: 1.5}
      - {center: [32.572, 21.825], radius: 1.5}
      - {center: [24.921, 18.748], radius: 1.5}
      - {center: [26.242, 18.931], radius: 1.5}
      - {center: [27.563, 19.113], radius: 1.5}
      - {center: [28.883, 19.296], radius: 1.5}
      - {center: [30.204, 19.479], radius: 1.5}
      - {center: [31.525, 19.661], radius: 1.5}
      - {center: [32.846, 19.844], radius: 1.5}
      - {center: [20.778, 23.223], radius: 2.5, velocity: [0.396, 0.055]}
    oracle: {waypoints: [[27.333, 39.698], [37.375, 23.25], [37.875, 19.625], [37.5, 18.0], [31.795, 7.434]], planned_length: 36.606, driven_length: 35.0997, optimal_time: 11.6999, step_limit: 71, oracle_steps: 37, min_clearance: 3.4226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3422, average_visibility: 6.8314, dispersion: 1.1216, characteristic_dimension: 10.3849, tortuosity: 1.1239, trap_depth: 0.0956, score: 0.2136}
  - name: cup_mover-easy-021
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [36.379, 33.927], heading: -2.112}
    target: {center: [11.613, 15.924], radius: 2.0}
    obstacles:
      - {center: [20.179, 25.912], radius: 1.5}
      - {center: [20.988, 26.5], radius: 1.5}
      - {center: [24.883, 19.442], radius: 1.5}
      - {center: [25.692, 20.03], radius: 1.5}
      - {center: [19.37, 25.324], radius: 1.5}
      - {center: [20.154, 24.246], radius: 1.5}
      - {center: [20.938, 23.168], radius: 1.5}
      - {center: [21.722, 22.089], radius: 1.5}
      - {center: [22.506, 21.011], radius: 1.5}
      - {center: [23.29, 19.932], radius: 1.5}
      - {center: [24.074, 18.854], radius: 1.5}
      - {center: [19.451, 33.717], radius: 2.5, velocity: [0.235, -0.324]}
    oracle: {waypoints: [[36.379, 33.927], [19.0, 31.125], [15.5, 28.5], [11.625, 17.875], [11.613, 15.924]], planned_length: 35.239, driven_length: 33.9981, optimal_time: 11.3327, step_limit: 68, oracle_steps: 62, min_clearance: 2.0475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9994, average_visibility: 6.6555, dispersion: 1.3521, characteristic_dimension: 9.0105, tortuosity: 1.1509, trap_depth: 2.3209, score: 0.3406}
  - name: cup_mover-easy-022
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 74
    start: {position: [10.112, 15.126], heading: 0.533}
    target: {center: [39.49, 30.147], radius: 2.0}
    obstacles:
      - {center: [28.205, 19.005], radius: 1.5}
      - {center: [27.314, 18.55], radius: 1.5}
      - {center: [24.563, 26.128], radius: 1.5}
      - {center: [23.672, 25.673], radius: 1.5}
      - {center: [29.095, 19.46], radius: 1.5}
      - {center: [28.488, 20.647], radius: 1.5}
      - {center: [27.881, 21.834], radius: 1.5}
      - {center: [27.274, 23.022], radius: 1.5}
      - {center: [26.667, 24.209], radius: 1.5}
      - {center: [26.06, 25.396], radius: 1.5}
      - {center: [25.453, 26.583], radius: 1.5}
      - {center: [17.917, 30.338], radius: 2.5, velocity: [0.182, -0.356]}
    oracle: {waypoints: [[10.112, 15.126], [20.125, 29.25], [22.875, 30.875], [25.125, 31.625], [39.49, 30.147]], planned_length: 37.32, driven_length: 36.5796, optimal_time: 12.1932, step_limit: 74, oracle_steps: 64, min_clearance: 2.0261, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9706, average_visibility: 6.6834, dispersion: 1.245, characteristic_dimension: 8.9752, tortuosity: 1.1311, trap_depth: 0.0, score: 0.2813}
  - name: cup_mover-easy-023
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [12.43, 33.475], heading: -0.481}
    target: {center: [39.956, 20.354], radius: 2.0}
    obstacles:
      - {center: [26.999, 22.963], radius: 1.5}
      - {center: [26.097, 23.393], radius: 1.5}
      - {center: [30.442, 30.185], radius: 1.5}
      - {center: [29.539, 30.615], radius: 1.5}
      - {center: [27.902, 22.533], radius: 1.5}
      - {center: [28.476, 23.736], radius: 1.5}
      - {center: [29.049, 24.94], radius: 1.5}
      - {center: [29.623, 26.143], radius: 1.5}
      - {center: [30.197, 27.347], radius: 1.5}
      - {center: [30.771, 28.551], radius: 1.5}
      - {center: [31.344, 29.754], radius: 1.5}
      - {center: [28.45, 35.303], radius: 2.5, velocity: [-0.172, -0.361]}
    oracle: {waypoints: [[12.43, 33.475], [22.625, 19.75], [25.0, 18.375], [27.625, 17.5], [39.956, 20.354]], planned_length: 35.2655, driven_length: 34.5646, optimal_time: 11.5215, step_limit: 70, oracle_steps: 37, min_clearance: 3.2834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3415, average_visibility: 6.8152, dispersion: 1.2028, characteristic_dimension: 10.3724, tortuosity: 1.1565, trap_depth: 0.0, score: 0.2178}
  - name: cup_mover-easy-024
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [40.513, 31.281], heading: -3.092}
    target: {center: [12.886, 19.11], radius: 2.0}
    obstacles:
      - {center: [21.113, 28.518], radius: 1.5}
      - {center: [22.028, 28.921], radius: 1.5}
      - {center: [24.338, 21.197], radius: 1.5}
      - {center: [25.253, 21.6], radius: 1.5}
      - {center: [20.198, 28.115], radius: 1.5}
      - {center: [20.735, 26.895], radius: 1.5}
      - {center: [21.273, 25.674], radius: 1.5}
      - {center: [21.81, 24.454], radius: 1.5}
      - {center: [22.348, 23.234], radius: 1.5}
      - {center: [22.885, 22.014], radius: 1.5}
      - {center: [23.423, 20.794], radius: 1.5}
      - {center: [23.316, 33.438], radius: 2.5, velocity: [0.161, -0.366]}
    oracle: {waypoints: [[40.513, 31.281], [28.5, 17.75], [23.875, 15.75], [21.625, 16.125], [12.886, 19.11]], planned_length: 34.6489, driven_length: 33.5781, optimal_time: 11.1927, step_limit: 68, oracle_steps: 37, min_clearance: 3.4201, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3103, average_visibility: 6.8081, dispersion: 1.1857, characteristic_dimension: 10.3121, tortuosity: 1.1477, trap_depth: 0.0, score: 0.2184}
  - name: cup_mover-easy-025
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [35.18, 35.746], heading: -2.122}
    target: {center: [13.971, 13.204], radius: 2.0}
    obstacles:
      - {center: [21.704, 25.232], radius: 1.5}
      - {center: [22.39, 25.96], radius: 1.5}
      - {center: [27.531, 19.75], radius: 1.5}
      - {center: [28.216, 20.478], radius: 1.5}
      - {center: [21.019, 24.504], radius: 1.5}
      - {center: [21.99, 23.59], radius: 1.5}
      - {center: [22.961, 22.676], radius: 1.5}
      - {center: [23.932, 21.763], radius: 1.5}
      - {center: [24.903, 20.849], radius: 1.5}
      - {center: [25.874, 19.936], radius: 1.5}
      - {center: [26.846, 19.022], radius: 1.5}
      - {center: [31.646, 21.37], radius: 2.5, velocity: [-0.291, 0.274]}
    oracle: {waypoints: [[35.18, 35.746], [19.75, 30.25], [13.875, 23.125], [13.971, 13.204]], planned_length: 35.5358, driven_length: 34.0289, optimal_time: 11.343, step_limit: 69, oracle_steps: 38, min_clearance: 3.2076, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1362, average_visibility: 6.8445, dispersion: 1.0694, characteristic_dimension: 10.1508, tortuosity: 1.1481, trap_depth: 2.3241, score: 0.2782}
  - name: cup_mover-easy-026
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [31.177, 12.063], heading: 1.842}
    target: {center: [15.036, 37.511], radius: 2.0}
    obstacles:
      - {center: [25.323, 29.632], radius: 1.5}
      - {center: [25.859, 28.787], radius: 1.5}
      - {center: [18.568, 25.347], radius: 1.5}
      - {center: [19.103, 24.502], radius: 1.5}
      - {center: [24.788, 30.476], radius: 1.5}
      - {center: [23.662, 29.762], radius: 1.5}
      - {center: [22.536, 29.048], radius: 1.5}
      - {center: [21.41, 28.334], radius: 1.5}
      - {center: [20.284, 27.62], radius: 1.5}
      - {center: [19.158, 26.905], radius: 1.5}
      - {center: [18.032, 26.191], radius: 1.5}
      - {center: [30.855, 28.404], radius: 2.5, velocity: [-0.338, -0.214]}
    oracle: {waypoints: [[31.177, 12.063], [15.5, 21.0], [13.25, 24.625], [13.125, 27.25], [15.036, 37.511]], planned_length: 35.3774, driven_length: 34.7139, optimal_time: 11.5713, step_limit: 70, oracle_steps: 38, min_clearance: 3.1927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3269, average_visibility: 6.807, dispersion: 1.2168, characteristic_dimension: 10.3535, tortuosity: 1.174, trap_depth: 2.6635, score: 0.2846}
  - name: cup_mover-easy-027
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [15.811, 10.075], heading: 1.075}
    target: {center: [30.353, 38.126], radius: 2.0}
    obstacles:
      - {center: [26.489, 24.738], radius: 1.5}
      - {center: [26.029, 23.85], radius: 1.5}
      - {center: [19.387, 28.42], radius: 1.5}
      - {center: [18.927, 27.532], radius: 1.5}
      - {center: [26.95, 25.626], radius: 1.5}
      - {center: [25.766, 26.24], radius: 1.5}
      - {center: [24.582, 26.853], radius: 1.5}
      - {center: [23.399, 27.467], radius: 1.5}
      - {center: [22.215, 28.081], radius: 1.5}
      - {center: [21.031, 28.694], radius: 1.5}
      - {center: [19.847, 29.308], radius: 1.5}
      - {center: [28.798, 19.036], radius: 2.5, velocity: [-0.355, 0.184]}
    oracle: {waypoints: [[15.811, 10.075], [30.375, 21.375], [31.875, 24.75], [30.353, 38.126]], planned_length: 35.5893, driven_length: 34.4654, optimal_time: 11.4885, step_limit: 69, oracle_steps: 53, min_clearance: 2.0504, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9693, average_visibility: 6.6517, dispersion: 1.375, characteristic_dimension: 8.9778, tortuosity: 1.1264, trap_depth: 0.0, score: 0.2842}
  - name: cup_mover-easy-028
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 77
    start: {position: [35.86, 11.191], heading: 1.717}
    target: {center: [16.183, 38.809], radius: 2.0}
    obstacles:
      - {center: [26.992, 29.599], radius: 1.5}
      - {center: [27.572, 28.785], radius: 1.5}
      - {center: [20.476, 24.957], radius: 1.5}
      - {center: [21.056, 24.143], radius: 1.5}
      - {center: [26.411, 30.414], radius: 1.5}
      - {center: [25.325, 29.64], radius: 1.5}
      - {center: [24.24, 28.867], radius: 1.5}
      - {center: [23.154, 28.093], radius: 1.5}
      - {center: [22.068, 27.319], radius: 1.5}
      - {center: [20.982, 26.546], radius: 1.5}
      - {center: [19.896, 25.772], radius: 1.5}
      - {center: [32.152, 28.365], radius: 2.5, velocity: [-0.326, -0.232]}
    oracle: {waypoints: [[35.86, 11.191], [32.125, 30.875], [30.25, 33.625], [23.375, 38.875], [16.183, 38.809]], planned_length: 39.2062, driven_length: 38.2969, optimal_time: 12.7656, step_limit: 77, oracle_steps: 48, min_clearance: 2.0639, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0019, average_visibility: 6.7102, dispersion: 1.1899, characteristic_dimension: 9.0027, tortuosity: 1.1562, trap_depth: 2.5304, score: 0.3416}
  - name: cup_mover-easy-029
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [18.973, 41.284], heading: -1.666}
    target: {center: [25.343, 11.149], radius: 2.0}
    obstacles:
      - {center: [19.443, 23.004], radius: 1.5}
      - {center: [19.237, 23.982], radius: 1.5}
      - {center: [27.27, 24.659], radius: 1.5}
      - {center: [27.064, 25.637], radius: 1.5}
      - {center: [19.65, 22.026], radius: 1.5}
      - {center: [20.955, 22.301], radius: 1.5}
      - {center: [22.259, 22.577], radius: 1.5}
      - {center: [23.564, 22.853], radius: 1.5}
      - {center: [24.868, 23.129], radius: 1.5}
      - {center: [26.173, 23.405], radius: 1.5}
      - {center: [27.477, 23.68], radius: 1.5}
      - {center: [15.074, 26.169], radius: 2.5, velocity: [0.391, 0.083]}
    oracle: {waypoints: [[18.973, 41.284], [14.25, 24.375], [15.125, 19.875], [15.875, 18.75], [25.343, 11.149]], planned_length: 35.6342, driven_length: 34.3266, optimal_time: 11.4422, step_limit: 69, oracle_steps: 47, min_clearance: 2.0165, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9519, average_visibility: 6.6522, dispersion: 1.4167, characteristic_dimension: 8.9568, tortuosity: 1.1569, trap_depth: 0.4331, score: 0.3001}
  - name: cup_mover-easy-030
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [33.729, 12.635], heading: 1.673}
    target: {center: [15.372, 38.486], radius: 2.0}
    obstacles:
      - {center: [27.111, 30.974], radius: 1.5}
      - {center: [27.69, 30.159], radius: 1.5}
      - {center: [20.589, 26.342], radius: 1.5}
      - {center: [21.168, 25.527], radius: 1.5}
      - {center: [26.532, 31.789], radius: 1.5}
      - {center: [25.445, 31.017], radius: 1.5}
      - {center: [24.358, 30.245], radius: 1.5}
      - {center: [23.271, 29.473], radius: 1.5}
      - {center: [22.184, 28.701], radius: 1.5}
      - {center: [21.097, 27.929], radius: 1.5}
      - {center: [20.01, 27.157], radius: 1.5}
      - {center: [19.945, 20.979], radius: 2.5, velocity: [0.326, 0.232]}
    oracle: {waypoints: [[33.729, 12.635], [17.875, 21.75], [15.125, 25.875], [15.372, 38.486]], planned_length: 35.8585, driven_length: 34.5439, optimal_time: 11.5146, step_limit: 70, oracle_steps: 45, min_clearance: 2.0167, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9933, average_visibility: 6.6544, dispersion: 1.4069, characteristic_dimension: 9.0162, tortuosity: 1.131, trap_depth: 2.4831, score: 0.3432}
  - name: cup_mover-easy-031
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [18.536, 38.999], heading: -1.238}
    target: {center: [22.715, 6.76], radius: 2.0}
    obstacles:
      - {center: [16.551, 18.901], radius: 1.5}
      - {center: [16.423, 19.893], radius: 1.5}
      - {center: [24.485, 19.93], radius: 1.5}
      - {center: [24.356, 20.921], radius: 1.5}
      - {center: [16.68, 17.91], radius: 1.5}
      - {center: [18.002, 18.081], radius: 1.5}
      - {center: [19.324, 18.252], radius: 1.5}
      - {center: [20.647, 18.424], radius: 1.5}
      - {center: [21.969, 18.595], radius: 1.5}
      - {center: [23.291, 18.766], radius: 1.5}
      - {center: [24.613, 18.938], radius: 1.5}
      - {center: [11.215, 22.243], radius: 2.5, velocity: [0.397, 0.051]}
    oracle: {waypoints: [[18.536, 38.999], [29.125, 22.5], [29.625, 19.125], [29.375, 17.375], [22.715, 6.76]], planned_length: 37.3156, driven_length: 36.0137, optimal_time: 12.0046, step_limit: 73, oracle_steps: 38, min_clearance: 3.2728, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3659, average_visibility: 6.8263, dispersion: 1.1788, characteristic_dimension: 10.4131, tortuosity: 1.1479, trap_depth: 0.8836, score: 0.2357}
  - name: cup_mover-easy-032
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 74
    start: {position: [8.724, 19.633], heading: 0.369}
    target: {center: [41.352, 23.117], radius: 2.0}
    obstacles:
      - {center: [27.835, 18.394], radius: 1.5}
      - {center: [26.84, 18.288], radius: 1.5}
      - {center: [26.985, 26.349], radius: 1.5}
      - {center: [25.991, 26.243], radius: 1.5}
      - {center: [28.829, 18.5], radius: 1.5}
      - {center: [28.687, 19.826], radius: 1.5}
      - {center: [28.546, 21.152], radius: 1.5}
      - {center: [28.404, 22.478], radius: 1.5}
      - {center: [28.263, 23.804], radius: 1.5}
      - {center: [28.121, 25.129], radius: 1.5}
      - {center: [27.98, 26.455], radius: 1.5}
      - {center: [24.299, 13.829], radius: 2.5, velocity: [-0.042, 0.398]}
    oracle: {waypoints: [[8.724, 19.633], [26.625, 13.25], [30.75, 13.875], [41.352, 23.117]], planned_length: 37.2418, driven_length: 36.7277, optimal_time: 12.2426, step_limit: 74, oracle_steps: 51, min_clearance: 2.0119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9973, average_visibility: 6.6675, dispersion: 1.32, characteristic_dimension: 9.0114, tortuosity: 1.135, trap_depth: 2.507, score: 0.3421}
  - name: cup_mover-easy-033
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [15.991, 39.147], heading: -1.624}
    target: {center: [27.058, 10.512], radius: 2.0}
    obstacles:
      - {center: [19.803, 21.096], radius: 1.5}
      - {center: [19.443, 22.029], radius: 1.5}
      - {center: [27.265, 23.98], radius: 1.5}
      - {center: [26.905, 24.913], radius: 1.5}
      - {center: [20.164, 20.163], radius: 1.5}
      - {center: [21.407, 20.644], radius: 1.5}
      - {center: [22.651, 21.124], radius: 1.5}
      - {center: [23.895, 21.605], radius: 1.5}
      - {center: [25.138, 22.086], radius: 1.5}
      - {center: [26.382, 22.567], radius: 1.5}
      - {center: [27.626, 23.047], radius: 1.5}
      - {center: [27.985, 28.546], radius: 2.5, velocity: [-0.373, -0.144]}
    oracle: {waypoints: [[15.991, 39.147], [14.625, 20.625], [16.25, 17.0], [26.125, 10.625], [27.058, 10.512]], planned_length: 35.2387, driven_length: 33.7124, optimal_time: 11.2375, step_limit: 68, oracle_steps: 36, min_clearance: 3.1825, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2023, average_visibility: 6.8112, dispersion: 1.1408, characteristic_dimension: 10.2116, tortuosity: 1.1479, trap_depth: 0.0027, score: 0.2223}
  - name: cup_mover-easy-034
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [17.426, 9.503], heading: 1.462}
    target: {center: [30.151, 39.987], radius: 2.0}
    obstacles:
      - {center: [29.463, 25.223], radius: 1.5}
      - {center: [29.078, 24.3], radius: 1.5}
      - {center: [22.08, 28.305], radius: 1.5}
      - {center: [21.695, 27.382], radius: 1.5}
      - {center: [29.848, 26.146], radius: 1.5}
      - {center: [28.618, 26.66], radius: 1.5}
      - {center: [27.387, 27.173], radius: 1.5}
      - {center: [26.157, 27.687], radius: 1.5}
      - {center: [24.926, 28.2], radius: 1.5}
      - {center: [23.696, 28.714], radius: 1.5}
      - {center: [22.465, 29.228], radius: 1.5}
      - {center: [31.862, 19.887], radius: 2.5, velocity: [-0.369, 0.154]}
    oracle: {waypoints: [[17.426, 9.503], [16.875, 28.75], [18.375, 32.125], [28.375, 39.875], [30.151, 39.987]], planned_length: 37.3793, driven_length: 36.2519, optimal_time: 12.084, step_limit: 73, oracle_steps: 39, min_clearance: 3.1722, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2792, average_visibility: 6.8336, dispersion: 1.0464, characteristic_dimension: 10.2835, tortuosity: 1.1316, trap_depth: 0.0013, score: 0.2142}
  - name: cup_mover-easy-035
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [11.226, 18.656], heading: 0.558}
    target: {center: [40.409, 28.333], radius: 2.0}
    obstacles:
      - {center: [29.628, 19.276], radius: 1.5}
      - {center: [28.679, 18.962], radius: 1.5}
      - {center: [27.11, 26.87], radius: 1.5}
      - {center: [26.161, 26.555], radius: 1.5}
      - {center: [30.577, 19.591], radius: 1.5}
      - {center: [30.157, 20.857], radius: 1.5}
      - {center: [29.738, 22.122], radius: 1.5}
      - {center: [29.318, 23.388], radius: 1.5}
      - {center: [28.899, 24.653], radius: 1.5}
      - {center: [28.479, 25.919], radius: 1.5}
      - {center: [28.059, 27.185], radius: 1.5}
      - {center: [26.837, 14.984], radius: 2.5, velocity: [-0.126, 0.38]}
    oracle: {waypoints: [[11.226, 18.656], [24.125, 31.125], [28.125, 32.25], [40.409, 28.333]], planned_length: 34.989, driven_length: 34.0373, optimal_time: 11.3458, step_limit: 69, oracle_steps: 36, min_clearance: 3.0426, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2009, average_visibility: 6.8078, dispersion: 1.1773, characteristic_dimension: 10.203, tortuosity: 1.138, trap_depth: 0.0, score: 0.222}
  - name: cup_mover-easy-036
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [11.154, 16.782], heading: 0.444}
    target: {center: [38.909, 34.928], radius: 2.0}
    obstacles:
      - {center: [30.191, 22.861], radius: 1.5}
      - {center: [29.354, 22.313], radius: 1.5}
      - {center: [25.813, 29.557], radius: 1.5}
      - {center: [24.976, 29.009], radius: 1.5}
      - {center: [31.028, 23.408], radius: 1.5}
      - {center: [30.299, 24.524], radius: 1.5}
      - {center: [29.569, 25.64], radius: 1.5}
      - {center: [28.839, 26.756], radius: 1.5}
      - {center: [28.11, 27.872], radius: 1.5}
      - {center: [27.38, 28.988], radius: 1.5}
      - {center: [26.65, 30.104], radius: 1.5}
      - {center: [18.903, 32.816], radius: 2.5, velocity: [0.219, -0.335]}
    oracle: {waypoints: [[11.154, 16.782], [21.125, 32.25], [25.625, 35.0], [38.909, 34.928]], planned_length: 36.9612, driven_length: 36.1607, optimal_time: 12.0536, step_limit: 73, oracle_steps: 60, min_clearance: 2.028, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9707, average_visibility: 6.6707, dispersion: 1.2886, characteristic_dimension: 8.9709, tortuosity: 1.1146, trap_depth: 0.1365, score: 0.2837}
  - name: cup_mover-easy-037
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 70
    start: {position: [36.643, 13.916], heading: 2.198}
    target: {center: [14.003, 34.863], radius: 2.0}
    obstacles:
      - {center: [26.313, 28.196], radius: 1.5}
      - {center: [27.047, 27.517], radius: 1.5}
      - {center: [20.88, 22.324], radius: 1.5}
      - {center: [21.614, 21.645], radius: 1.5}
      - {center: [25.579, 28.875], radius: 1.5}
      - {center: [24.674, 27.897], radius: 1.5}
      - {center: [23.768, 26.918], radius: 1.5}
      - {center: [22.863, 25.939], radius: 1.5}
      - {center: [21.957, 24.961], radius: 1.5}
      - {center: [21.052, 23.982], radius: 1.5}
      - {center: [20.146, 23.003], radius: 1.5}
      - {center: [21.253, 16.837], radius: 2.5, velocity: [0.272, 0.294]}
    oracle: {waypoints: [[36.643, 13.916], [31.25, 30.25], [25.375, 34.875], [14.003, 34.863]], planned_length: 36.0503, driven_length: 34.866, optimal_time: 11.622, step_limit: 70, oracle_steps: 38, min_clearance: 3.1609, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0889, average_visibility: 6.8309, dispersion: 1.137, characteristic_dimension: 10.111, tortuosity: 1.1688, trap_depth: 2.5146, score: 0.2891}
  - name: cup_mover-easy-038
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 74
    start: {position: [37.862, 14.103], heading: 2.109}
    target: {center: [11.739, 33.845], radius: 2.0}
    obstacles:
      - {center: [26.058, 27.584], radius: 1.5}
      - {center: [26.856, 26.981], radius: 1.5}
      - {center: [21.235, 21.201], radius: 1.5}
      - {center: [22.033, 20.598], radius: 1.5}
      - {center: [25.26, 28.187], radius: 1.5}
      - {center: [24.457, 27.123], radius: 1.5}
      - {center: [23.653, 26.059], radius: 1.5}
      - {center: [22.849, 24.996], radius: 1.5}
      - {center: [22.045, 23.932], radius: 1.5}
      - {center: [21.241, 22.868], radius: 1.5}
      - {center: [20.437, 21.804], radius: 1.5}
      - {center: [31.792, 28.536], radius: 2.5, velocity: [-0.241, -0.319]}
    oracle: {waypoints: [[37.862, 14.103], [31.125, 29.625], [25.625, 33.875], [11.739, 33.845]], planned_length: 37.7577, driven_length: 36.7312, optimal_time: 12.2437, step_limit: 74, oracle_steps: 53, min_clearance: 2.0397, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0031, average_visibility: 6.6902, dispersion: 1.2941, characteristic_dimension: 9.0216, tortuosity: 1.1531, trap_depth: 2.6181, score: 0.3457}
  - name: cup_mover-easy-039
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [11.378, 14.494], heading: 0.392}
    target: {center: [38.622, 34.718], radius: 2.0}
    obstacles:
      - {center: [29.42, 23.101], radius: 1.5}
      - {center: [28.617, 22.505], radius: 1.5}
      - {center: [24.651, 29.525], radius: 1.5}
      - {center: [23.848, 28.929], radius: 1.5}
      - {center: [30.222, 23.697], radius: 1.5}
      - {center: [29.428, 24.768], radius: 1.5}
      - {center: [28.633, 25.839], radius: 1.5}
      - {center: [27.838, 26.909], radius: 1.5}
      - {center: [27.043, 27.98], radius: 1.5}
      - {center: [26.249, 29.05], radius: 1.5}
      - {center: [25.454, 30.121], radius: 1.5}
      - {center: [19.702, 29.481], radius: 2.5, velocity: [0.238, -0.321]}
    oracle: {waypoints: [[11.378, 14.494], [19.875, 32.0], [23.875, 34.875], [38.622, 34.718]], planned_length: 39.133, driven_length: 38.6112, optimal_time: 12.8704, step_limit: 78, oracle_steps: 46, min_clearance: 2.1024, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1109, average_visibility: 6.6824, dispersion: 1.3165, characteristic_dimension: 9.1698, tortuosity: 1.1533, trap_depth: 2.6547, score: 0.3417}
  - name: cup_mover-easy-040
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [14.018, 37.813], heading: -0.874}
    target: {center: [33.479, 11.978], radius: 2.0}
    obstacles:
      - {center: [23.522, 19.864], radius: 1.5}
      - {center: [22.92, 20.662], radius: 1.5}
      - {center: [29.912, 24.677], radius: 1.5}
      - {center: [29.31, 25.476], radius: 1.5}
      - {center: [24.124, 19.065], radius: 1.5}
      - {center: [25.189, 19.867], radius: 1.5}
      - {center: [26.254, 20.669], radius: 1.5}
      - {center: [27.319, 21.472], radius: 1.5}
      - {center: [28.384, 22.274], radius: 1.5}
      - {center: [29.449, 23.076], radius: 1.5}
      - {center: [30.514, 23.878], radius: 1.5}
      - {center: [18.395, 21.009], radius: 2.5, velocity: [0.319, 0.241]}
    oracle: {waypoints: [[14.018, 37.813], [18.375, 18.5], [20.375, 15.75], [26.125, 11.875], [33.479, 11.978]], planned_length: 37.4873, driven_length: 36.2485, optimal_time: 12.0828, step_limit: 73, oracle_steps: 45, min_clearance: 2.0558, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0386, average_visibility: 6.695, dispersion: 1.3113, characteristic_dimension: 9.0402, tortuosity: 1.159, trap_depth: 2.441, score: 0.3411}
  - name: cup_mover-easy-041
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 72
    start: {position: [11.601, 23.917], heading: -0.303}
    target: {center: [43.551, 24.373], radius: 2.0}
    obstacles:
      - {center: [30.397, 19.201], radius: 1.5}
      - {center: [29.397, 19.186], radius: 1.5}
      - {center: [30.283, 27.2], radius: 1.5}
      - {center: [29.283, 27.186], radius: 1.5}
      - {center: [31.397, 19.215], radius: 1.5}
      - {center: [31.378, 20.548], radius: 1.5}
      - {center: [31.359, 21.881], radius: 1.5}
      - {center: [31.34, 23.215], radius: 1.5}
      - {center: [31.321, 24.548], radius: 1.5}
      - {center: [31.302, 25.881], radius: 1.5}
      - {center: [31.282, 27.214], radius: 1.5}
      - {center: [26.189, 33.7], radius: 2.5, velocity: [0.006, -0.4]}
    oracle: {waypoints: [[11.601, 23.917], [28.5, 32.125], [33.125, 31.875], [43.551, 24.373]], planned_length: 36.2632, driven_length: 35.6375, optimal_time: 11.8792, step_limit: 72, oracle_steps: 62, min_clearance: 2.0391, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9856, average_visibility: 6.661, dispersion: 1.3878, characteristic_dimension: 8.987, tortuosity: 1.1349, trap_depth: 2.3484, score: 0.3406}
  - name: cup_mover-easy-042
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [40.393, 29.764], heading: -2.871}
    target: {center: [7.304, 24.243], radius: 2.0}
    obstacles:
      - {center: [19.288, 31.358], radius: 1.5}
      - {center: [20.275, 31.522], radius: 1.5}
      - {center: [20.605, 23.467], radius: 1.5}
      - {center: [21.591, 23.631], radius: 1.5}
      - {center: [18.302, 31.193], radius: 1.5}
      - {center: [18.521, 29.878], radius: 1.5}
      - {center: [18.741, 28.563], radius: 1.5}
      - {center: [18.96, 27.248], radius: 1.5}
      - {center: [19.18, 25.933], radius: 1.5}
      - {center: [19.399, 24.617], radius: 1.5}
      - {center: [19.618, 23.302], radius: 1.5}
      - {center: [25.191, 20.286], radius: 2.5, velocity: [-0.066, 0.395]}
    oracle: {waypoints: [[40.393, 29.764], [23.25, 18.875], [18.75, 18.375], [7.304, 24.243]], planned_length: 37.6991, driven_length: 36.0386, optimal_time: 12.0129, step_limit: 73, oracle_steps: 46, min_clearance: 2.0549, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.037, average_visibility: 6.6721, dispersion: 1.3289, characteristic_dimension: 9.0392, tortuosity: 1.1238, trap_depth: 0.075, score: 0.2812}
  - name: cup_mover-easy-043
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 69
    start: {position: [41.121, 27.975], heading: -2.562}
    target: {center: [12.762, 18.181], radius: 2.0}
    obstacles:
      - {center: [22.752, 25.117], radius: 1.5}
      - {center: [23.697, 25.443], radius: 1.5}
      - {center: [25.363, 17.555], radius: 1.5}
      - {center: [26.308, 17.882], radius: 1.5}
      - {center: [21.807, 24.79], radius: 1.5}
      - {center: [22.242, 23.53], radius: 1.5}
      - {center: [22.677, 22.27], radius: 1.5}
      - {center: [23.112, 21.01], radius: 1.5}
      - {center: [23.548, 19.749], radius: 1.5}
      - {center: [23.983, 18.489], radius: 1.5}
      - {center: [24.418, 17.229], radius: 1.5}
      - {center: [25.209, 30.255], radius: 2.5, velocity: [0.131, -0.378]}
    oracle: {waypoints: [[41.121, 27.975], [22.875, 30.375], [19.25, 29.125], [12.875, 20.875], [12.762, 18.181]], planned_length: 35.3601, driven_length: 34.1687, optimal_time: 11.3896, step_limit: 69, oracle_steps: 50, min_clearance: 2.0197, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9978, average_visibility: 6.6493, dispersion: 1.4126, characteristic_dimension: 9.0079, tortuosity: 1.1786, trap_depth: 0.0144, score: 0.2906}
  - name: cup_mover-easy-044
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 68
    start: {position: [13.726, 36.125], heading: -0.455}
    target: {center: [37.567, 17.58], radius: 2.0}
    obstacles:
      - {center: [26.811, 22.24], radius: 1.5}
      - {center: [26.022, 22.854], radius: 1.5}
      - {center: [31.723, 28.555], radius: 1.5}
      - {center: [30.934, 29.169], radius: 1.5}
      - {center: [27.601, 21.626], radius: 1.5}
      - {center: [28.419, 22.678], radius: 1.5}
      - {center: [29.238, 23.731], radius: 1.5}
      - {center: [30.057, 24.783], radius: 1.5}
      - {center: [30.875, 25.836], radius: 1.5}
      - {center: [31.694, 26.888], radius: 1.5}
      - {center: [32.512, 27.941], radius: 1.5}
      - {center: [20.253, 20.324], radius: 2.5, velocity: [0.246, 0.316]}
    oracle: {waypoints: [[13.726, 36.125], [22.25, 19.5], [26.0, 16.875], [37.567, 17.58]], planned_length: 34.8488, driven_length: 33.7733, optimal_time: 11.2578, step_limit: 68, oracle_steps: 55, min_clearance: 2.0683, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9978, average_visibility: 6.6344, dispersion: 1.4468, characteristic_dimension: 9.0236, tortuosity: 1.1538, trap_depth: 2.5512, score: 0.3488}
  - name: cup_mover-easy-045
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [40.11, 26.496], heading: -2.846}
    target: {center: [7.148, 20.462], radius: 2.0}
    obstacles:
      - {center: [21.166, 28.345], radius: 1.5}
      - {center: [22.15, 28.526], radius: 1.5}
      - {center: [22.607, 20.476], radius: 1.5}
      - {center: [23.591, 20.656], radius: 1.5}
      - {center: [20.183, 28.165], radius: 1.5}
      - {center: [20.423, 26.854], radius: 1.5}
      - {center: [20.663, 25.542], radius: 1.5}
      - {center: [20.903, 24.231], radius: 1.5}
      - {center: [21.143, 22.919], radius: 1.5}
      - {center: [21.383, 21.608], radius: 1.5}
      - {center: [21.623, 20.296], radius: 1.5}
      - {center: [27.155, 17.844], radius: 2.5, velocity: [-0.072, 0.393]}
    oracle: {waypoints: [[40.11, 26.496], [25.125, 15.875], [20.625, 15.375], [7.148, 20.462]], planned_length: 37.3, driven_length: 36.0683, optimal_time: 12.0228, step_limit: 73, oracle_steps: 47, min_clearance: 2.0123, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9872, average_visibility: 6.6771, dispersion: 1.3113, characteristic_dimension: 8.9873, tortuosity: 1.1131, trap_depth: 0.0178, score: 0.2802}
  - name: cup_mover-easy-046
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [9.134, 28.926], heading: -0.408}
    target: {center: [41.188, 18.04], radius: 2.0}
    obstacles:
      - {center: [27.149, 20.152], radius: 1.5}
      - {center: [26.202, 20.473], radius: 1.5}
      - {center: [29.722, 27.727], radius: 1.5}
      - {center: [28.775, 28.048], radius: 1.5}
      - {center: [28.096, 19.83], radius: 1.5}
      - {center: [28.525, 21.092], radius: 1.5}
      - {center: [28.954, 22.355], radius: 1.5}
      - {center: [29.382, 23.617], radius: 1.5}
      - {center: [29.811, 24.88], radius: 1.5}
      - {center: [30.24, 26.142], radius: 1.5}
      - {center: [30.669, 27.405], radius: 1.5}
      - {center: [26.925, 31.931], radius: 2.5, velocity: [-0.129, -0.379]}
    oracle: {waypoints: [[9.134, 28.926], [23.5, 16.25], [28.125, 14.75], [41.188, 18.04]], planned_length: 37.492, driven_length: 36.0578, optimal_time: 12.0193, step_limit: 73, oracle_steps: 38, min_clearance: 3.382, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3238, average_visibility: 6.8357, dispersion: 1.0861, characteristic_dimension: 10.336, tortuosity: 1.1075, trap_depth: 0.0, score: 0.2096}
  - name: cup_mover-easy-047
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 74
    start: {position: [36.627, 34.515], heading: -2.729}
    target: {center: [12.798, 14.218], radius: 2.0}
    obstacles:
      - {center: [19.138, 24.744], radius: 1.5}
      - {center: [19.9, 25.392], radius: 1.5}
      - {center: [24.326, 18.653], radius: 1.5}
      - {center: [25.087, 19.302], radius: 1.5}
      - {center: [18.377, 24.095], radius: 1.5}
      - {center: [19.242, 23.08], radius: 1.5}
      - {center: [20.106, 22.065], radius: 1.5}
      - {center: [20.971, 21.05], radius: 1.5}
      - {center: [21.835, 20.035], radius: 1.5}
      - {center: [22.7, 19.02], radius: 1.5}
      - {center: [23.565, 18.005], radius: 1.5}
      - {center: [19.759, 30.184], radius: 2.5, velocity: [0.259, -0.305]}
    oracle: {waypoints: [[36.627, 34.515], [29.25, 16.5], [25.75, 13.5], [22.375, 13.125], [12.798, 14.218]], planned_length: 37.1116, driven_length: 36.5679, optimal_time: 12.1893, step_limit: 74, oracle_steps: 40, min_clearance: 3.4567, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2197, average_visibility: 6.8095, dispersion: 1.16, characteristic_dimension: 10.2392, tortuosity: 1.1856, trap_depth: 2.7563, score: 0.292}
  - name: cup_mover-easy-048
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 71
    start: {position: [8.978, 22.655], heading: 0.622}
    target: {center: [40.223, 31.756], radius: 2.0}
    obstacles:
      - {center: [28.933, 23.271], radius: 1.5}
      - {center: [27.973, 22.991], radius: 1.5}
      - {center: [26.696, 30.952], radius: 1.5}
      - {center: [25.736, 30.672], radius: 1.5}
      - {center: [29.893, 23.551], radius: 1.5}
      - {center: [29.52, 24.831], radius: 1.5}
      - {center: [29.148, 26.111], radius: 1.5}
      - {center: [28.775, 27.391], radius: 1.5}
      - {center: [28.402, 28.671], radius: 1.5}
      - {center: [28.029, 29.951], radius: 1.5}
      - {center: [27.656, 31.231], radius: 1.5}
      - {center: [25.576, 20.495], radius: 2.5, velocity: [-0.112, 0.384]}
    oracle: {waypoints: [[8.978, 22.655], [23.375, 35.125], [27.625, 36.25], [30.125, 35.625], [40.223, 31.756]], planned_length: 36.8338, driven_length: 35.3729, optimal_time: 11.791, step_limit: 71, oracle_steps: 37, min_clearance: 3.3332, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.36, average_visibility: 6.8268, dispersion: 1.1275, characteristic_dimension: 10.3925, tortuosity: 1.1318, trap_depth: 0.0035, score: 0.2121}
  - name: cup_mover-easy-049
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 73
    start: {position: [35.854, 12.797], heading: 2.245}
    target: {center: [13.558, 36.844], radius: 2.0}
    obstacles:
      - {center: [24.882, 29.442], radius: 1.5}
      - {center: [25.562, 28.709], radius: 1.5}
      - {center: [19.015, 24.003], radius: 1.5}
      - {center: [19.695, 23.27], radius: 1.5}
      - {center: [24.202, 30.176], radius: 1.5}
      - {center: [23.224, 29.269], radius: 1.5}
      - {center: [22.246, 28.363], radius: 1.5}
      - {center: [21.269, 27.456], radius: 1.5}
      - {center: [20.291, 26.55], radius: 1.5}
      - {center: [19.313, 25.643], radius: 1.5}
      - {center: [18.335, 24.737], radius: 1.5}
      - {center: [31.517, 30.139], radius: 2.5, velocity: [-0.293, -0.272]}
    oracle: {waypoints: [[35.854, 12.797], [29.875, 31.25], [23.375, 36.875], [13.558, 36.844]], planned_length: 37.8105, driven_length: 36.1913, optimal_time: 12.0638, step_limit: 73, oracle_steps: 56, min_clearance: 2.0375, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9717, average_visibility: 6.691, dispersion: 1.268, characteristic_dimension: 9.0042, tortuosity: 1.153, trap_depth: 2.4207, score: 0.3416}
