layouts:
  - name: cup-medium-000
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [14.642, 37.856], heading: -0.817}
    target: {center: [36.253, 12.068], radius: 2.0}
    obstacles:
      - {center: [21.944, 18.724], radius: 1.5}
      - {center: [21.087, 19.746], radius: 1.5}
      - {center: [20.231, 20.768], radius: 1.5}
      - {center: [19.375, 21.79], radius: 1.5}
      - {center: [18.518, 22.812], radius: 1.5}
      - {center: [17.662, 23.834], radius: 1.5}
      - {center: [31.141, 26.432], radius: 1.5}
      - {center: [30.285, 27.454], radius: 1.5}
      - {center: [29.428, 28.476], radius: 1.5}
      - {center: [28.572, 29.498], radius: 1.5}
      - {center: [27.715, 30.52], radius: 1.5}
      - {center: [26.859, 31.541], radius: 1.5}
      - {center: [22.8, 17.702], radius: 1.5}
      - {center: [23.95, 18.666], radius: 1.5}
      - {center: [25.099, 19.629], radius: 1.5}
      - {center: [26.249, 20.593], radius: 1.5}
      - {center: [27.399, 21.556], radius: 1.5}
      - {center: [28.549, 22.519], radius: 1.5}
      - {center: [29.698, 23.483], radius: 1.5}
      - {center: [30.848, 24.446], radius: 1.5}
      - {center: [31.998, 25.41], radius: 1.5}
    oracle: {waypoints: [[14.642, 37.856], [28.875, 36.125], [33.25, 31.75], [37.0, 26.125], [36.253, 12.068]], planned_length: 41.3623, driven_length: 39.813, optimal_time: 13.271, step_limit: 80, oracle_steps: 44, min_clearance: 3.0677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0589, average_visibility: 6.6864, dispersion: 1.4132, characteristic_dimension: 10.1185, tortuosity: 1.2293, trap_depth: 8.8913, score: 0.4129}
  - name: cup-medium-001
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [40.988, 30.443], heading: -2.309}
    target: {center: [9.525, 18.315], radius: 2.0}
    obstacles:
      - {center: [21.415, 28.387], radius: 1.5}
      - {center: [22.659, 28.867], radius: 1.5}
      - {center: [23.904, 29.346], radius: 1.5}
      - {center: [25.148, 29.826], radius: 1.5}
      - {center: [26.392, 30.305], radius: 1.5}
      - {center: [27.636, 30.785], radius: 1.5}
      - {center: [25.731, 17.19], radius: 1.5}
      - {center: [26.975, 17.67], radius: 1.5}
      - {center: [28.22, 18.149], radius: 1.5}
      - {center: [29.464, 18.629], radius: 1.5}
      - {center: [30.708, 19.108], radius: 1.5}
      - {center: [31.952, 19.588], radius: 1.5}
      - {center: [20.171, 27.908], radius: 1.5}
      - {center: [20.711, 26.508], radius: 1.5}
      - {center: [21.25, 25.108], radius: 1.5}
      - {center: [21.79, 23.709], radius: 1.5}
      - {center: [22.329, 22.309], radius: 1.5}
      - {center: [22.869, 20.91], radius: 1.5}
      - {center: [23.408, 19.51], radius: 1.5}
      - {center: [23.948, 18.11], radius: 1.5}
      - {center: [24.487, 16.711], radius: 1.5}
    oracle: {waypoints: [[40.988, 30.443], [28.25, 35.75], [25.625, 35.375], [17.25, 32.0], [9.625, 21.875], [9.525, 18.315]], planned_length: 41.7169, driven_length: 40.6991, optimal_time: 13.5664, step_limit: 82, oracle_steps: 47, min_clearance: 3.1006, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.295, average_visibility: 6.7098, dispersion: 1.3214, characteristic_dimension: 10.3195, tortuosity: 1.2372, trap_depth: 8.3514, score: 0.4011}
  - name: cup-medium-002
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
    start: {position: [25.078, 43.694], heading: -1.617}
    target: {center: [25.943, 11.7], radius: 2.0}
    obstacles:
      - {center: [20.627, 24.801], radius: 1.5}
      - {center: [20.591, 26.133], radius: 1.5}
      - {center: [20.555, 27.466], radius: 1.5}
      - {center: [20.519, 28.799], radius: 1.5}
      - {center: [20.483, 30.132], radius: 1.5}
      - {center: [20.447, 31.465], radius: 1.5}
      - {center: [32.622, 25.125], radius: 1.5}
      - {center: [32.586, 26.457], radius: 1.5}
      - {center: [32.55, 27.79], radius: 1.5}
      - {center: [32.514, 29.123], radius: 1.5}
      - {center: [32.478, 30.456], radius: 1.5}
      - {center: [32.442, 31.789], radius: 1.5}
      - {center: [20.663, 23.468], radius: 1.5}
      - {center: [22.162, 23.508], radius: 1.5}
      - {center: [23.661, 23.549], radius: 1.5}
      - {center: [25.161, 23.589], radius: 1.5}
      - {center: [26.66, 23.63], radius: 1.5}
      - {center: [28.16, 23.67], radius: 1.5}
      - {center: [29.659, 23.711], radius: 1.5}
      - {center: [31.159, 23.751], radius: 1.5}
      - {center: [32.658, 23.792], radius: 1.5}
    oracle: {waypoints: [[25.078, 43.694], [15.875, 33.5], [15.375, 31.375], [15.875, 22.0], [17.25, 19.75], [25.943, 11.7]], planned_length: 39.7897, driven_length: 38.4935, optimal_time: 12.8312, step_limit: 77, oracle_steps: 42, min_clearance: 3.0326, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2573, average_visibility: 6.6832, dispersion: 1.5155, characteristic_dimension: 10.2635, tortuosity: 1.2432, trap_depth: 8.7893, score: 0.4084}
  - name: cup-medium-003
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [17.605, 39.061], heading: -1.412}
    target: {center: [34.61, 10.814], radius: 2.0}
    obstacles:
      - {center: [22.152, 20.528], radius: 1.5}
      - {center: [21.464, 21.67], radius: 1.5}
      - {center: [20.776, 22.812], radius: 1.5}
      - {center: [20.089, 23.955], radius: 1.5}
      - {center: [19.401, 25.097], radius: 1.5}
      - {center: [18.713, 26.239], radius: 1.5}
      - {center: [32.432, 26.717], radius: 1.5}
      - {center: [31.745, 27.859], radius: 1.5}
      - {center: [31.057, 29.001], radius: 1.5}
      - {center: [30.369, 30.144], radius: 1.5}
      - {center: [29.682, 31.286], radius: 1.5}
      - {center: [28.994, 32.428], radius: 1.5}
      - {center: [22.839, 19.385], radius: 1.5}
      - {center: [24.124, 20.159], radius: 1.5}
      - {center: [25.41, 20.933], radius: 1.5}
      - {center: [26.695, 21.706], radius: 1.5}
      - {center: [27.98, 22.48], radius: 1.5}
      - {center: [29.265, 23.254], radius: 1.5}
      - {center: [30.55, 24.027], radius: 1.5}
      - {center: [31.835, 24.801], radius: 1.5}
      - {center: [33.12, 25.575], radius: 1.5}
    oracle: {waypoints: [[17.605, 39.061], [13.625, 26.375], [14.125, 24.25], [18.75, 16.5], [26.375, 10.875], [34.61, 10.814]], planned_length: 42.2144, driven_length: 41.2176, optimal_time: 13.7392, step_limit: 83, oracle_steps: 45, min_clearance: 3.1868, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2502, average_visibility: 6.7231, dispersion: 1.3176, characteristic_dimension: 10.2901, tortuosity: 1.2804, trap_depth: 8.7842, score: 0.407}
  - name: cup-medium-004
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [10.026, 28.866], heading: -0.689}
    target: {center: [38.845, 14.911], radius: 2.0}
    obstacles:
      - {center: [22.553, 16.438], radius: 1.5}
      - {center: [21.353, 17.02], radius: 1.5}
      - {center: [20.153, 17.601], radius: 1.5}
      - {center: [18.952, 18.182], radius: 1.5}
      - {center: [17.752, 18.763], radius: 1.5}
      - {center: [16.552, 19.344], radius: 1.5}
      - {center: [27.782, 27.239], radius: 1.5}
      - {center: [26.582, 27.82], radius: 1.5}
      - {center: [25.382, 28.401], radius: 1.5}
      - {center: [24.182, 28.982], radius: 1.5}
      - {center: [22.982, 29.563], radius: 1.5}
      - {center: [21.782, 30.144], radius: 1.5}
      - {center: [23.753, 15.857], radius: 1.5}
      - {center: [24.406, 17.207], radius: 1.5}
      - {center: [25.06, 18.557], radius: 1.5}
      - {center: [25.714, 19.908], radius: 1.5}
      - {center: [26.368, 21.258], radius: 1.5}
      - {center: [27.021, 22.608], radius: 1.5}
      - {center: [27.675, 23.958], radius: 1.5}
      - {center: [28.329, 25.308], radius: 1.5}
      - {center: [28.983, 26.658], radius: 1.5}
    oracle: {waypoints: [[10.026, 28.866], [12.125, 17.0], [14.875, 14.625], [23.25, 10.875], [38.845, 14.911]], planned_length: 40.9689, driven_length: 39.3785, optimal_time: 13.1262, step_limit: 79, oracle_steps: 44, min_clearance: 2.9899, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1691, average_visibility: 6.674, dispersion: 1.4667, characteristic_dimension: 10.1796, tortuosity: 1.2795, trap_depth: 8.8336, score: 0.4154}
  - name: cup-medium-005
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [8.394, 31.45], heading: 0.114}
    target: {center: [38.779, 22.342], radius: 2.0}
    obstacles:
      - {center: [23.669, 20.882], radius: 1.5}
      - {center: [22.392, 21.265], radius: 1.5}
      - {center: [21.115, 21.648], radius: 1.5}
      - {center: [19.838, 22.03], radius: 1.5}
      - {center: [18.561, 22.413], radius: 1.5}
      - {center: [17.284, 22.796], radius: 1.5}
      - {center: [27.115, 32.377], radius: 1.5}
      - {center: [25.838, 32.759], radius: 1.5}
      - {center: [24.561, 33.142], radius: 1.5}
      - {center: [23.283, 33.525], radius: 1.5}
      - {center: [22.006, 33.908], radius: 1.5}
      - {center: [20.729, 34.291], radius: 1.5}
      - {center: [24.947, 20.499], radius: 1.5}
      - {center: [25.377, 21.936], radius: 1.5}
      - {center: [25.808, 23.373], radius: 1.5}
      - {center: [26.239, 24.81], radius: 1.5}
      - {center: [26.669, 26.246], radius: 1.5}
      - {center: [27.1, 27.683], radius: 1.5}
      - {center: [27.531, 29.12], radius: 1.5}
      - {center: [27.961, 30.557], radius: 1.5}
      - {center: [28.392, 31.994], radius: 1.5}
    oracle: {waypoints: [[8.394, 31.45], [13.5, 19.5], [15.5, 18.125], [24.625, 15.5], [26.875, 15.875], [38.779, 22.342]], planned_length: 40.7455, driven_length: 39.7635, optimal_time: 13.2545, step_limit: 80, oracle_steps: 45, min_clearance: 3.0873, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.275, average_visibility: 6.6865, dispersion: 1.4512, characteristic_dimension: 10.2773, tortuosity: 1.2845, trap_depth: 8.6422, score: 0.4106}
  - name: cup-medium-006
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [38.066, 15.736], heading: 2.875}
    target: {center: [11.363, 30.361], radius: 2.0}
    obstacles:
      - {center: [24.627, 29.928], radius: 1.5}
      - {center: [25.797, 29.288], radius: 1.5}
      - {center: [26.966, 28.647], radius: 1.5}
      - {center: [28.136, 28.007], radius: 1.5}
      - {center: [29.305, 27.366], radius: 1.5}
      - {center: [30.474, 26.726], radius: 1.5}
      - {center: [18.863, 19.403], radius: 1.5}
      - {center: [20.032, 18.763], radius: 1.5}
      - {center: [21.201, 18.122], radius: 1.5}
      - {center: [22.371, 17.482], radius: 1.5}
      - {center: [23.54, 16.841], radius: 1.5}
      - {center: [24.71, 16.201], radius: 1.5}
      - {center: [23.458, 30.569], radius: 1.5}
      - {center: [22.737, 29.253], radius: 1.5}
      - {center: [22.017, 27.937], radius: 1.5}
      - {center: [21.296, 26.622], radius: 1.5}
      - {center: [20.576, 25.306], radius: 1.5}
      - {center: [19.855, 23.991], radius: 1.5}
      - {center: [19.134, 22.675], radius: 1.5}
      - {center: [18.414, 21.36], radius: 1.5}
      - {center: [17.693, 20.044], radius: 1.5}
    oracle: {waypoints: [[38.066, 15.736], [25.5, 11.25], [23.375, 11.375], [14.75, 16.0], [11.375, 21.375], [11.363, 30.361]], planned_length: 40.591, driven_length: 39.4027, optimal_time: 13.1342, step_limit: 79, oracle_steps: 44, min_clearance: 3.1743, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1429, average_visibility: 6.691, dispersion: 1.4878, characteristic_dimension: 10.1878, tortuosity: 1.3332, trap_depth: 8.7884, score: 0.4213}
  - name: cup-medium-007
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [8.273, 25.563], heading: -0.182}
    target: {center: [39.269, 32.601], radius: 2.0}
    obstacles:
      - {center: [25.763, 23.658], radius: 1.5}
      - {center: [24.463, 23.362], radius: 1.5}
      - {center: [23.163, 23.067], radius: 1.5}
      - {center: [21.863, 22.772], radius: 1.5}
      - {center: [20.563, 22.477], radius: 1.5}
      - {center: [19.262, 22.181], radius: 1.5}
      - {center: [23.106, 35.36], radius: 1.5}
      - {center: [21.806, 35.064], radius: 1.5}
      - {center: [20.506, 34.769], radius: 1.5}
      - {center: [19.205, 34.474], radius: 1.5}
      - {center: [17.905, 34.179], radius: 1.5}
      - {center: [16.605, 33.883], radius: 1.5}
      - {center: [27.064, 23.953], radius: 1.5}
      - {center: [26.732, 25.416], radius: 1.5}
      - {center: [26.399, 26.878], radius: 1.5}
      - {center: [26.067, 28.341], radius: 1.5}
      - {center: [25.735, 29.804], radius: 1.5}
      - {center: [25.403, 31.267], radius: 1.5}
      - {center: [25.071, 32.729], radius: 1.5}
      - {center: [24.739, 34.192], radius: 1.5}
      - {center: [24.406, 35.655], radius: 1.5}
    oracle: {waypoints: [[8.273, 25.563], [17.5, 17.5], [19.125, 17.125], [21.875, 17.625], [29.125, 19.375], [31.125, 21.0], [39.269, 32.601]], planned_length: 40.9257, driven_length: 40.2342, optimal_time: 13.4114, step_limit: 81, oracle_steps: 44, min_clearance: 3.2158, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1843, average_visibility: 6.6934, dispersion: 1.4545, characteristic_dimension: 10.1924, tortuosity: 1.2876, trap_depth: 8.5744, score: 0.4148}
  - name: cup-medium-008
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [8.699, 20.733], heading: 0.625}
    target: {center: [39.14, 24.423], radius: 2.0}
    obstacles:
      - {center: [26.207, 18.194], radius: 1.5}
      - {center: [24.884, 18.034], radius: 1.5}
      - {center: [23.56, 17.873], radius: 1.5}
      - {center: [22.236, 17.713], radius: 1.5}
      - {center: [20.913, 17.553], radius: 1.5}
      - {center: [19.589, 17.392], radius: 1.5}
      - {center: [24.763, 30.107], radius: 1.5}
      - {center: [23.44, 29.947], radius: 1.5}
      - {center: [22.116, 29.786], radius: 1.5}
      - {center: [20.792, 29.626], radius: 1.5}
      - {center: [19.469, 29.465], radius: 1.5}
      - {center: [18.145, 29.305], radius: 1.5}
      - {center: [27.531, 18.355], radius: 1.5}
      - {center: [27.35, 19.844], radius: 1.5}
      - {center: [27.17, 21.333], radius: 1.5}
      - {center: [26.989, 22.822], radius: 1.5}
      - {center: [26.809, 24.311], radius: 1.5}
      - {center: [26.628, 25.8], radius: 1.5}
      - {center: [26.448, 27.289], radius: 1.5}
      - {center: [26.267, 28.778], radius: 1.5}
      - {center: [26.087, 30.268], radius: 1.5}
    oracle: {waypoints: [[8.699, 20.733], [17.375, 12.875], [19.125, 12.375], [21.875, 12.625], [29.25, 13.625], [31.25, 15.0], [39.14, 24.423]], planned_length: 38.4466, driven_length: 37.7464, optimal_time: 12.5821, step_limit: 76, oracle_steps: 43, min_clearance: 3.1698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3348, average_visibility: 6.6758, dispersion: 1.5226, characteristic_dimension: 10.3408, tortuosity: 1.2538, trap_depth: 8.4804, score: 0.4064}
  - name: cup-medium-009
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
    start: {position: [29.379, 8.679], heading: 2.179}
    target: {center: [25.499, 40.098], radius: 2.0}
    obstacles:
      - {center: [31.881, 26.801], radius: 1.5}
      - {center: [32.044, 25.478], radius: 1.5}
      - {center: [32.207, 24.154], radius: 1.5}
      - {center: [32.371, 22.831], radius: 1.5}
      - {center: [32.534, 21.508], radius: 1.5}
      - {center: [32.698, 20.184], radius: 1.5}
      - {center: [19.971, 25.33], radius: 1.5}
      - {center: [20.134, 24.007], radius: 1.5}
      - {center: [20.298, 22.683], radius: 1.5}
      - {center: [20.461, 21.36], radius: 1.5}
      - {center: [20.625, 20.037], radius: 1.5}
      - {center: [20.788, 18.714], radius: 1.5}
      - {center: [31.717, 28.124], radius: 1.5}
      - {center: [30.228, 27.94], radius: 1.5}
      - {center: [28.74, 27.756], radius: 1.5}
      - {center: [27.251, 27.573], radius: 1.5}
      - {center: [25.762, 27.389], radius: 1.5}
      - {center: [24.274, 27.205], radius: 1.5}
      - {center: [22.785, 27.021], radius: 1.5}
      - {center: [21.296, 26.837], radius: 1.5}
      - {center: [19.808, 26.653], radius: 1.5}
    oracle: {waypoints: [[29.379, 8.679], [37.375, 18.375], [37.625, 21.125], [36.375, 30.0], [35.625, 31.25], [25.499, 40.098]], planned_length: 39.1965, driven_length: 38.4768, optimal_time: 12.8256, step_limit: 77, oracle_steps: 44, min_clearance: 3.1155, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2592, average_visibility: 6.6817, dispersion: 1.4937, characteristic_dimension: 10.2755, tortuosity: 1.2381, trap_depth: 8.6443, score: 0.4072}
  - name: cup-medium-010
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [10.194, 25.606], heading: -0.486}
    target: {center: [42.074, 18.535], radius: 2.0}
    obstacles:
      - {center: [26.689, 16.734], radius: 1.5}
      - {center: [25.387, 17.022], radius: 1.5}
      - {center: [24.086, 17.311], radius: 1.5}
      - {center: [22.784, 17.6], radius: 1.5}
      - {center: [21.482, 17.889], radius: 1.5}
      - {center: [20.18, 18.177], radius: 1.5}
      - {center: [29.287, 28.449], radius: 1.5}
      - {center: [27.986, 28.738], radius: 1.5}
      - {center: [26.684, 29.026], radius: 1.5}
      - {center: [25.382, 29.315], radius: 1.5}
      - {center: [24.081, 29.604], radius: 1.5}
      - {center: [22.779, 29.893], radius: 1.5}
      - {center: [27.991, 16.445], radius: 1.5}
      - {center: [28.315, 17.909], radius: 1.5}
      - {center: [28.64, 19.374], radius: 1.5}
      - {center: [28.965, 20.838], radius: 1.5}
      - {center: [29.29, 22.303], radius: 1.5}
      - {center: [29.615, 23.767], radius: 1.5}
      - {center: [29.94, 25.231], radius: 1.5}
      - {center: [30.264, 26.696], radius: 1.5}
      - {center: [30.589, 28.16], radius: 1.5}
    oracle: {waypoints: [[10.194, 25.606], [16.75, 14.5], [18.75, 13.375], [27.875, 11.375], [29.75, 11.75], [42.074, 18.535]], planned_length: 40.5134, driven_length: 39.6854, optimal_time: 13.2285, step_limit: 80, oracle_steps: 43, min_clearance: 3.1691, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3231, average_visibility: 6.6967, dispersion: 1.439, characteristic_dimension: 10.3576, tortuosity: 1.2407, trap_depth: 0.0396, score: 0.2371}
  - name: cup-medium-011
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [12.719, 36.597], heading: -0.603}
    target: {center: [36.83, 14.912], radius: 2.0}
    obstacles:
      - {center: [22.686, 19.219], radius: 1.5}
      - {center: [21.695, 20.111], radius: 1.5}
      - {center: [20.704, 21.003], radius: 1.5}
      - {center: [19.712, 21.894], radius: 1.5}
      - {center: [18.721, 22.786], radius: 1.5}
      - {center: [17.73, 23.678], radius: 1.5}
      - {center: [30.711, 28.142], radius: 1.5}
      - {center: [29.72, 29.033], radius: 1.5}
      - {center: [28.728, 29.925], radius: 1.5}
      - {center: [27.737, 30.817], radius: 1.5}
      - {center: [26.746, 31.708], radius: 1.5}
      - {center: [25.754, 32.6], radius: 1.5}
      - {center: [23.678, 18.328], radius: 1.5}
      - {center: [24.681, 19.443], radius: 1.5}
      - {center: [25.684, 20.558], radius: 1.5}
      - {center: [26.687, 21.674], radius: 1.5}
      - {center: [27.69, 22.789], radius: 1.5}
      - {center: [28.693, 23.904], radius: 1.5}
      - {center: [29.696, 25.019], radius: 1.5}
      - {center: [30.699, 26.135], radius: 1.5}
      - {center: [31.702, 27.25], radius: 1.5}
    oracle: {waypoints: [[12.719, 36.597], [27.25, 37.375], [29.5, 36.0], [36.625, 28.125], [36.83, 14.912]], planned_length: 41.0231, driven_length: 39.9135, optimal_time: 13.3045, step_limit: 80, oracle_steps: 44, min_clearance: 2.4139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7379, average_visibility: 6.6583, dispersion: 1.3976, characteristic_dimension: 9.744, tortuosity: 1.2651, trap_depth: 8.9897, score: 0.4325}
  - name: cup-medium-012
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [32.617, 37.452], heading: -2.441}
    target: {center: [16.342, 11.766], radius: 2.0}
    obstacles:
      - {center: [19.906, 26.384], radius: 1.5}
      - {center: [20.619, 27.51], radius: 1.5}
      - {center: [21.333, 28.636], radius: 1.5}
      - {center: [22.047, 29.763], radius: 1.5}
      - {center: [22.76, 30.889], radius: 1.5}
      - {center: [23.474, 32.015], radius: 1.5}
      - {center: [30.042, 19.961], radius: 1.5}
      - {center: [30.756, 21.088], radius: 1.5}
      - {center: [31.47, 22.214], radius: 1.5}
      - {center: [32.183, 23.34], radius: 1.5}
      - {center: [32.897, 24.466], radius: 1.5}
      - {center: [33.611, 25.593], radius: 1.5}
      - {center: [19.192, 25.258], radius: 1.5}
      - {center: [20.459, 24.455], radius: 1.5}
      - {center: [21.726, 23.652], radius: 1.5}
      - {center: [22.993, 22.849], radius: 1.5}
      - {center: [24.261, 22.046], radius: 1.5}
      - {center: [25.528, 21.243], radius: 1.5}
      - {center: [26.795, 20.441], radius: 1.5}
      - {center: [28.062, 19.638], radius: 1.5}
      - {center: [29.329, 18.835], radius: 1.5}
    oracle: {waypoints: [[32.617, 37.452], [21.5, 36.625], [19.875, 35.5], [16.0, 29.625], [14.25, 26.125], [14.375, 23.875], [16.342, 11.766]], planned_length: 38.5963, driven_length: 37.8186, optimal_time: 12.6062, step_limit: 76, oracle_steps: 42, min_clearance: 3.2753, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2441, average_visibility: 6.6737, dispersion: 1.5385, characteristic_dimension: 10.2542, tortuosity: 1.2693, trap_depth: 8.7076, score: 0.4124}
  - name: cup-medium-013
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [16.284, 9.589], heading: 0.934}
    target: {center: [29.586, 40.517], radius: 2.0}
    obstacles:
      - {center: [30.135, 23.059], radius: 1.5}
      - {center: [29.609, 21.834], radius: 1.5}
      - {center: [29.082, 20.609], radius: 1.5}
      - {center: [28.555, 19.385], radius: 1.5}
      - {center: [28.028, 18.16], radius: 1.5}
      - {center: [27.501, 16.935], radius: 1.5}
      - {center: [19.112, 27.8], radius: 1.5}
      - {center: [18.585, 26.575], radius: 1.5}
      - {center: [18.058, 25.35], radius: 1.5}
      - {center: [17.531, 24.126], radius: 1.5}
      - {center: [17.005, 22.901], radius: 1.5}
      - {center: [16.478, 21.676], radius: 1.5}
      - {center: [30.662, 24.284], radius: 1.5}
      - {center: [29.284, 24.877], radius: 1.5}
      - {center: [27.906, 25.469], radius: 1.5}
      - {center: [26.528, 26.062], radius: 1.5}
      - {center: [25.15, 26.654], radius: 1.5}
      - {center: [23.772, 27.247], radius: 1.5}
      - {center: [22.394, 27.84], radius: 1.5}
      - {center: [21.016, 28.432], radius: 1.5}
      - {center: [19.638, 29.025], radius: 1.5}
    oracle: {waypoints: [[16.284, 9.589], [11.5, 21.125], [11.875, 23.75], [15.75, 32.25], [29.125, 40.625], [29.586, 40.517]], planned_length: 40.7361, driven_length: 39.5933, optimal_time: 13.1978, step_limit: 80, oracle_steps: 44, min_clearance: 3.0596, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2973, average_visibility: 6.6962, dispersion: 1.3902, characteristic_dimension: 10.3124, tortuosity: 1.21, trap_depth: 8.1727, score: 0.3999}
  - name: cup-medium-014
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [15.147, 39.118], heading: -0.887}
    target: {center: [32.874, 10.871], radius: 2.0}
    obstacles:
      - {center: [20.268, 18.864], radius: 1.5}
      - {center: [19.56, 19.994], radius: 1.5}
      - {center: [18.851, 21.123], radius: 1.5}
      - {center: [18.142, 22.252], radius: 1.5}
      - {center: [17.433, 23.382], radius: 1.5}
      - {center: [16.725, 24.511], radius: 1.5}
      - {center: [30.433, 25.243], radius: 1.5}
      - {center: [29.724, 26.372], radius: 1.5}
      - {center: [29.015, 27.502], radius: 1.5}
      - {center: [28.306, 28.631], radius: 1.5}
      - {center: [27.598, 29.761], radius: 1.5}
      - {center: [26.889, 30.89], radius: 1.5}
      - {center: [20.977, 17.735], radius: 1.5}
      - {center: [22.248, 18.532], radius: 1.5}
      - {center: [23.518, 19.33], radius: 1.5}
      - {center: [24.789, 20.127], radius: 1.5}
      - {center: [26.059, 20.924], radius: 1.5}
      - {center: [27.33, 21.722], radius: 1.5}
      - {center: [28.6, 22.519], radius: 1.5}
      - {center: [29.871, 23.316], radius: 1.5}
      - {center: [31.141, 24.114], radius: 1.5}
    oracle: {waypoints: [[15.147, 39.118], [29.75, 35.0], [33.125, 30.375], [36.125, 24.625], [32.874, 10.871]], planned_length: 41.5166, driven_length: 40.6317, optimal_time: 13.5439, step_limit: 82, oracle_steps: 45, min_clearance: 2.9885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1557, average_visibility: 6.6803, dispersion: 1.4167, characteristic_dimension: 10.1681, tortuosity: 1.2449, trap_depth: 8.8669, score: 0.4111}
  - name: cup-medium-015
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [14.903, 13.154], heading: 1.132}
    target: {center: [32.081, 38.057], radius: 2.0}
    obstacles:
      - {center: [28.929, 22.993], radius: 1.5}
      - {center: [28.172, 21.896], radius: 1.5}
      - {center: [27.415, 20.798], radius: 1.5}
      - {center: [26.658, 19.701], radius: 1.5}
      - {center: [25.901, 18.603], radius: 1.5}
      - {center: [25.143, 17.506], radius: 1.5}
      - {center: [19.051, 29.807], radius: 1.5}
      - {center: [18.294, 28.71], radius: 1.5}
      - {center: [17.537, 27.612], radius: 1.5}
      - {center: [16.78, 26.515], radius: 1.5}
      - {center: [16.023, 25.417], radius: 1.5}
      - {center: [15.266, 24.32], radius: 1.5}
      - {center: [29.686, 24.091], radius: 1.5}
      - {center: [28.451, 24.943], radius: 1.5}
      - {center: [27.217, 25.794], radius: 1.5}
      - {center: [25.982, 26.646], radius: 1.5}
      - {center: [24.747, 27.498], radius: 1.5}
      - {center: [23.512, 28.35], radius: 1.5}
      - {center: [22.278, 29.201], radius: 1.5}
      - {center: [21.043, 30.053], radius: 1.5}
      - {center: [19.808, 30.905], radius: 1.5}
    oracle: {waypoints: [[14.903, 13.154], [26.25, 12.625], [28.5, 13.75], [34.375, 22.25], [34.625, 24.875], [32.081, 38.057]], planned_length: 40.2698, driven_length: 39.5021, optimal_time: 13.1674, step_limit: 80, oracle_steps: 45, min_clearance: 3.1091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3249, average_visibility: 6.6745, dispersion: 1.4847, characteristic_dimension: 10.3278, tortuosity: 1.3311, trap_depth: 8.8122, score: 0.4138}
  - name: cup-medium-016
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [21.444, 42.329], heading: -1.406}
    target: {center: [28.955, 9.337], radius: 2.0}
    obstacles:
      - {center: [20.612, 22.509], radius: 1.5}
      - {center: [20.316, 23.809], radius: 1.5}
      - {center: [20.02, 25.109], radius: 1.5}
      - {center: [19.724, 26.409], radius: 1.5}
      - {center: [19.428, 27.709], radius: 1.5}
      - {center: [19.132, 29.009], radius: 1.5}
      - {center: [32.312, 25.173], radius: 1.5}
      - {center: [32.016, 26.473], radius: 1.5}
      - {center: [31.72, 27.773], radius: 1.5}
      - {center: [31.424, 29.073], radius: 1.5}
      - {center: [31.128, 30.373], radius: 1.5}
      - {center: [30.832, 31.673], radius: 1.5}
      - {center: [20.908, 21.209], radius: 1.5}
      - {center: [22.37, 21.542], radius: 1.5}
      - {center: [23.833, 21.875], radius: 1.5}
      - {center: [25.295, 22.208], radius: 1.5}
      - {center: [26.758, 22.541], radius: 1.5}
      - {center: [28.221, 22.874], radius: 1.5}
      - {center: [29.683, 23.207], radius: 1.5}
      - {center: [31.146, 23.54], radius: 1.5}
      - {center: [32.608, 23.872], radius: 1.5}
    oracle: {waypoints: [[21.444, 42.329], [14.25, 30.125], [14.25, 27.875], [16.375, 19.0], [22.875, 13.375], [28.955, 9.337]], planned_length: 41.4371, driven_length: 39.9752, optimal_time: 13.3251, step_limit: 80, oracle_steps: 44, min_clearance: 3.0676, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1371, average_visibility: 6.7006, dispersion: 1.3653, characteristic_dimension: 10.1475, tortuosity: 1.2246, trap_depth: 8.3361, score: 0.4082}
  - name: cup-medium-017
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [39.851, 26.752], heading: -2.98}
    target: {center: [9.805, 32.053], radius: 2.0}
    obstacles:
      - {center: [24.326, 36.789], radius: 1.5}
      - {center: [25.639, 36.558], radius: 1.5}
      - {center: [26.952, 36.326], radius: 1.5}
      - {center: [28.265, 36.094], radius: 1.5}
      - {center: [29.578, 35.863], radius: 1.5}
      - {center: [30.891, 35.631], radius: 1.5}
      - {center: [22.241, 24.972], radius: 1.5}
      - {center: [23.554, 24.74], radius: 1.5}
      - {center: [24.867, 24.509], radius: 1.5}
      - {center: [26.18, 24.277], radius: 1.5}
      - {center: [27.493, 24.045], radius: 1.5}
      - {center: [28.806, 23.814], radius: 1.5}
      - {center: [23.013, 37.021], radius: 1.5}
      - {center: [22.752, 35.544], radius: 1.5}
      - {center: [22.492, 34.067], radius: 1.5}
      - {center: [22.231, 32.589], radius: 1.5}
      - {center: [21.971, 31.112], radius: 1.5}
      - {center: [21.71, 29.635], radius: 1.5}
      - {center: [21.449, 28.158], radius: 1.5}
      - {center: [21.189, 26.681], radius: 1.5}
      - {center: [20.928, 25.204], radius: 1.5}
    oracle: {waypoints: [[39.851, 26.752], [31.125, 19.375], [28.625, 18.75], [18.875, 20.625], [16.875, 22.25], [9.805, 32.053]], planned_length: 38.5955, driven_length: 37.5266, optimal_time: 12.5089, step_limit: 76, oracle_steps: 41, min_clearance: 3.0758, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.349, average_visibility: 6.6751, dispersion: 1.5256, characteristic_dimension: 10.3682, tortuosity: 1.265, trap_depth: 8.3321, score: 0.4068}
  - name: cup-medium-018
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [38.275, 16.881], heading: 2.374}
    target: {center: [10.627, 32.962], radius: 2.0}
    obstacles:
      - {center: [26.318, 29.637], radius: 1.5}
      - {center: [27.471, 28.966], radius: 1.5}
      - {center: [28.623, 28.296], radius: 1.5}
      - {center: [29.776, 27.625], radius: 1.5}
      - {center: [30.928, 26.955], radius: 1.5}
      - {center: [32.081, 26.285], radius: 1.5}
      - {center: [20.285, 19.264], radius: 1.5}
      - {center: [21.437, 18.593], radius: 1.5}
      - {center: [22.59, 17.923], radius: 1.5}
      - {center: [23.742, 17.252], radius: 1.5}
      - {center: [24.895, 16.582], radius: 1.5}
      - {center: [26.048, 15.912], radius: 1.5}
      - {center: [25.166, 30.307], radius: 1.5}
      - {center: [24.411, 29.01], radius: 1.5}
      - {center: [23.657, 27.714], radius: 1.5}
      - {center: [22.903, 26.417], radius: 1.5}
      - {center: [22.149, 25.12], radius: 1.5}
      - {center: [21.395, 23.824], radius: 1.5}
      - {center: [20.641, 22.527], radius: 1.5}
      - {center: [19.886, 21.231], radius: 1.5}
      - {center: [19.132, 19.934], radius: 1.5}
    oracle: {waypoints: [[38.275, 16.881], [36.625, 28.375], [31.375, 32.875], [26.0, 35.25], [10.627, 32.962]], planned_length: 39.9451, driven_length: 38.8358, optimal_time: 12.9453, step_limit: 78, oracle_steps: 43, min_clearance: 3.222, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0441, average_visibility: 6.6839, dispersion: 1.4783, characteristic_dimension: 10.0531, tortuosity: 1.2489, trap_depth: 8.7246, score: 0.4179}
  - name: cup-medium-019
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [38.936, 15.945], heading: 2.854}
    target: {center: [11.07, 32.206], radius: 2.0}
    obstacles:
      - {center: [25.025, 30.43], radius: 1.5}
      - {center: [26.177, 29.758], radius: 1.5}
      - {center: [27.328, 29.086], radius: 1.5}
      - {center: [28.48, 28.414], radius: 1.5}
      - {center: [29.632, 27.742], radius: 1.5}
      - {center: [30.783, 27.07], radius: 1.5}
      - {center: [18.977, 20.065], radius: 1.5}
      - {center: [20.129, 19.393], radius: 1.5}
      - {center: [21.28, 18.721], radius: 1.5}
      - {center: [22.432, 18.049], radius: 1.5}
      - {center: [23.584, 17.377], radius: 1.5}
      - {center: [24.735, 16.705], radius: 1.5}
      - {center: [23.873, 31.102], radius: 1.5}
      - {center: [23.117, 29.806], radius: 1.5}
      - {center: [22.361, 28.511], radius: 1.5}
      - {center: [21.605, 27.215], radius: 1.5}
      - {center: [20.849, 25.92], radius: 1.5}
      - {center: [20.093, 24.624], radius: 1.5}
      - {center: [19.337, 23.329], radius: 1.5}
      - {center: [18.581, 22.033], radius: 1.5}
      - {center: [17.826, 20.737], radius: 1.5}
    oracle: {waypoints: [[38.936, 15.945], [35.125, 29.625], [31.625, 32.375], [25.0, 36.0], [22.375, 35.875], [11.07, 32.206]], planned_length: 40.7174, driven_length: 39.293, optimal_time: 13.0977, step_limit: 79, oracle_steps: 44, min_clearance: 3.1389, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1919, average_visibility: 6.6843, dispersion: 1.4268, characteristic_dimension: 10.2169, tortuosity: 1.262, trap_depth: 8.8459, score: 0.4112}
  - name: cup-medium-020
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [35.845, 12.366], heading: 2.015}
    target: {center: [16.763, 37.754], radius: 2.0}
    obstacles:
      - {center: [29.718, 30.773], radius: 1.5}
      - {center: [30.519, 29.707], radius: 1.5}
      - {center: [31.32, 28.641], radius: 1.5}
      - {center: [32.121, 27.575], radius: 1.5}
      - {center: [32.922, 26.51], radius: 1.5}
      - {center: [33.723, 25.444], radius: 1.5}
      - {center: [20.125, 23.563], radius: 1.5}
      - {center: [20.926, 22.497], radius: 1.5}
      - {center: [21.727, 21.431], radius: 1.5}
      - {center: [22.529, 20.366], radius: 1.5}
      - {center: [23.33, 19.3], radius: 1.5}
      - {center: [24.131, 18.234], radius: 1.5}
      - {center: [28.917, 31.839], radius: 1.5}
      - {center: [27.718, 30.938], radius: 1.5}
      - {center: [26.519, 30.036], radius: 1.5}
      - {center: [25.32, 29.135], radius: 1.5}
      - {center: [24.12, 28.234], radius: 1.5}
      - {center: [22.921, 27.333], radius: 1.5}
      - {center: [21.722, 26.431], radius: 1.5}
      - {center: [20.523, 25.53], radius: 1.5}
      - {center: [19.324, 24.629], radius: 1.5}
    oracle: {waypoints: [[35.845, 12.366], [22.5, 13.5], [20.25, 15.0], [14.625, 22.875], [14.375, 25.375], [16.763, 37.754]], planned_length: 40.8946, driven_length: 40.098, optimal_time: 13.366, step_limit: 81, oracle_steps: 45, min_clearance: 3.03, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3433, average_visibility: 6.6877, dispersion: 1.4667, characteristic_dimension: 10.3675, tortuosity: 1.2876, trap_depth: 8.863, score: 0.4077}
  - name: cup-medium-021
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [37.855, 34.385], heading: -2.775}
    target: {center: [11.441, 16.546], radius: 2.0}
    obstacles:
      - {center: [19.913, 28.394], radius: 1.5}
      - {center: [21.018, 29.14], radius: 1.5}
      - {center: [22.123, 29.886], radius: 1.5}
      - {center: [23.228, 30.633], radius: 1.5}
      - {center: [24.333, 31.379], radius: 1.5}
      - {center: [25.438, 32.125], radius: 1.5}
      - {center: [26.629, 18.449], radius: 1.5}
      - {center: [27.734, 19.195], radius: 1.5}
      - {center: [28.839, 19.942], radius: 1.5}
      - {center: [29.944, 20.688], radius: 1.5}
      - {center: [31.049, 21.434], radius: 1.5}
      - {center: [32.154, 22.18], radius: 1.5}
      - {center: [18.808, 27.648], radius: 1.5}
      - {center: [19.648, 26.405], radius: 1.5}
      - {center: [20.487, 25.162], radius: 1.5}
      - {center: [21.327, 23.918], radius: 1.5}
      - {center: [22.166, 22.675], radius: 1.5}
      - {center: [23.006, 21.432], radius: 1.5}
      - {center: [23.845, 20.189], radius: 1.5}
      - {center: [24.684, 18.946], radius: 1.5}
      - {center: [25.524, 17.703], radius: 1.5}
    oracle: {waypoints: [[37.855, 34.385], [25.875, 37.125], [23.875, 36.875], [15.75, 31.625], [11.375, 25.875], [11.441, 16.546]], planned_length: 40.5329, driven_length: 39.8909, optimal_time: 13.297, step_limit: 80, oracle_steps: 44, min_clearance: 3.166, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3388, average_visibility: 6.7151, dispersion: 1.4024, characteristic_dimension: 10.3728, tortuosity: 1.2717, trap_depth: 8.4367, score: 0.4042}
  - name: cup-medium-022
    dim: 2
    family: cup
    tier: medium
    step_limit: 75
    start: {position: [22.214, 10.485], heading: 1.224}
    target: {center: [26.259, 41.109], radius: 2.0}
    obstacles:
      - {center: [31.768, 26.961], radius: 1.5}
      - {center: [31.593, 25.64], radius: 1.5}
      - {center: [31.419, 24.318], radius: 1.5}
      - {center: [31.244, 22.996], radius: 1.5}
      - {center: [31.07, 21.674], radius: 1.5}
      - {center: [30.895, 20.352], radius: 1.5}
      - {center: [19.871, 28.533], radius: 1.5}
      - {center: [19.697, 27.211], radius: 1.5}
      - {center: [19.522, 25.889], radius: 1.5}
      - {center: [19.347, 24.567], radius: 1.5}
      - {center: [19.173, 23.245], radius: 1.5}
      - {center: [18.998, 21.923], radius: 1.5}
      - {center: [31.942, 28.283], radius: 1.5}
      - {center: [30.455, 28.48], radius: 1.5}
      - {center: [28.968, 28.676], radius: 1.5}
      - {center: [27.481, 28.872], radius: 1.5}
      - {center: [25.994, 29.069], radius: 1.5}
      - {center: [24.507, 29.265], radius: 1.5}
      - {center: [23.02, 29.462], radius: 1.5}
      - {center: [21.533, 29.658], radius: 1.5}
      - {center: [20.046, 29.855], radius: 1.5}
    oracle: {waypoints: [[22.214, 10.485], [14.375, 20.0], [14.125, 23.125], [15.375, 31.75], [16.375, 33.25], [26.259, 41.109]], planned_length: 38.6087, driven_length: 37.3114, optimal_time: 12.4371, step_limit: 75, oracle_steps: 42, min_clearance: 3.1238, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2622, average_visibility: 6.6729, dispersion: 1.5128, characteristic_dimension: 10.2733, tortuosity: 1.2499, trap_depth: 8.4407, score: 0.409}
  - name: cup-medium-023
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [9.534, 22.531], heading: 0.358}
    target: {center: [40.264, 34.746], radius: 2.0}
    obstacles:
      - {center: [30.022, 24.688], radius: 1.5}
      - {center: [28.783, 24.195], radius: 1.5}
      - {center: [27.544, 23.703], radius: 1.5}
      - {center: [26.305, 23.21], radius: 1.5}
      - {center: [25.065, 22.718], radius: 1.5}
      - {center: [23.826, 22.225], radius: 1.5}
      - {center: [25.589, 35.839], radius: 1.5}
      - {center: [24.35, 35.347], radius: 1.5}
      - {center: [23.111, 34.854], radius: 1.5}
      - {center: [21.872, 34.362], radius: 1.5}
      - {center: [20.633, 33.869], radius: 1.5}
      - {center: [19.394, 33.377], radius: 1.5}
      - {center: [31.261, 25.18], radius: 1.5}
      - {center: [30.707, 26.574], radius: 1.5}
      - {center: [30.153, 27.968], radius: 1.5}
      - {center: [29.598, 29.362], radius: 1.5}
      - {center: [29.044, 30.756], radius: 1.5}
      - {center: [28.49, 32.15], radius: 1.5}
      - {center: [27.936, 33.544], radius: 1.5}
      - {center: [27.382, 34.938], radius: 1.5}
      - {center: [26.828, 36.332], radius: 1.5}
    oracle: {waypoints: [[9.534, 22.531], [23.25, 17.25], [25.5, 17.5], [33.875, 20.875], [40.375, 28.625], [40.264, 34.746]], planned_length: 42.2278, driven_length: 41.2976, optimal_time: 13.7659, step_limit: 83, oracle_steps: 46, min_clearance: 3.1061, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2709, average_visibility: 6.7186, dispersion: 1.2824, characteristic_dimension: 10.2843, tortuosity: 1.277, trap_depth: 8.461, score: 0.4055}
  - name: cup-medium-024
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [11.558, 34.394], heading: -0.739}
    target: {center: [38.442, 14.004], radius: 2.0}
    obstacles:
      - {center: [23.184, 18.921], radius: 1.5}
      - {center: [22.122, 19.726], radius: 1.5}
      - {center: [21.059, 20.532], radius: 1.5}
      - {center: [19.997, 21.338], radius: 1.5}
      - {center: [18.935, 22.144], radius: 1.5}
      - {center: [17.872, 22.949], radius: 1.5}
      - {center: [30.436, 28.482], radius: 1.5}
      - {center: [29.373, 29.287], radius: 1.5}
      - {center: [28.311, 30.093], radius: 1.5}
      - {center: [27.248, 30.899], radius: 1.5}
      - {center: [26.186, 31.705], radius: 1.5}
      - {center: [25.124, 32.51], radius: 1.5}
      - {center: [24.246, 18.115], radius: 1.5}
      - {center: [25.153, 19.31], radius: 1.5}
      - {center: [26.059, 20.505], radius: 1.5}
      - {center: [26.966, 21.7], radius: 1.5}
      - {center: [27.872, 22.895], radius: 1.5}
      - {center: [28.779, 24.091], radius: 1.5}
      - {center: [29.685, 25.286], radius: 1.5}
      - {center: [30.591, 26.481], radius: 1.5}
      - {center: [31.498, 27.676], radius: 1.5}
    oracle: {waypoints: [[11.558, 34.394], [13.375, 20.75], [16.125, 18.0], [22.625, 13.375], [38.442, 14.004]], planned_length: 41.4606, driven_length: 39.8147, optimal_time: 13.2716, step_limit: 80, oracle_steps: 44, min_clearance: 3.0778, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.172, average_visibility: 6.6879, dispersion: 1.4132, characteristic_dimension: 10.177, tortuosity: 1.2288, trap_depth: 8.8058, score: 0.4085}
  - name: cup-medium-025
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [39.133, 22.175], heading: 3.03}
    target: {center: [8.883, 32.601], radius: 2.0}
    obstacles:
      - {center: [22.719, 32.745], radius: 1.5}
      - {center: [23.98, 32.31], radius: 1.5}
      - {center: [25.24, 31.876], radius: 1.5}
      - {center: [26.501, 31.441], radius: 1.5}
      - {center: [27.761, 31.007], radius: 1.5}
      - {center: [29.022, 30.572], radius: 1.5}
      - {center: [18.809, 21.4], radius: 1.5}
      - {center: [20.069, 20.965], radius: 1.5}
      - {center: [21.33, 20.531], radius: 1.5}
      - {center: [22.59, 20.097], radius: 1.5}
      - {center: [23.851, 19.662], radius: 1.5}
      - {center: [25.112, 19.228], radius: 1.5}
      - {center: [21.459, 33.179], radius: 1.5}
      - {center: [20.97, 31.761], radius: 1.5}
      - {center: [20.481, 30.343], radius: 1.5}
      - {center: [19.992, 28.925], radius: 1.5}
      - {center: [19.503, 27.507], radius: 1.5}
      - {center: [19.015, 26.089], radius: 1.5}
      - {center: [18.526, 24.671], radius: 1.5}
      - {center: [18.037, 23.253], radius: 1.5}
      - {center: [17.548, 21.834], radius: 1.5}
    oracle: {waypoints: [[39.133, 22.175], [32.5, 34.25], [29.75, 35.625], [21.625, 38.25], [19.125, 37.625], [8.883, 32.601]], planned_length: 39.3748, driven_length: 38.6379, optimal_time: 12.8793, step_limit: 78, oracle_steps: 43, min_clearance: 3.1059, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3192, average_visibility: 6.6821, dispersion: 1.4843, characteristic_dimension: 10.3426, tortuosity: 1.2306, trap_depth: 0.2175, score: 0.2419}
  - name: cup-medium-026
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [36.736, 14.587], heading: 2.813}
    target: {center: [13.316, 36.813], radius: 2.0}
    obstacles:
      - {center: [28.589, 31.765], radius: 1.5}
      - {center: [29.556, 30.847], radius: 1.5}
      - {center: [30.523, 29.929], radius: 1.5}
      - {center: [31.49, 29.011], radius: 1.5}
      - {center: [32.457, 28.094], radius: 1.5}
      - {center: [33.424, 27.176], radius: 1.5}
      - {center: [20.328, 23.061], radius: 1.5}
      - {center: [21.295, 22.143], radius: 1.5}
      - {center: [22.263, 21.225], radius: 1.5}
      - {center: [23.23, 20.307], radius: 1.5}
      - {center: [24.197, 19.389], radius: 1.5}
      - {center: [25.164, 18.472], radius: 1.5}
      - {center: [27.622, 32.683], radius: 1.5}
      - {center: [26.589, 31.595], radius: 1.5}
      - {center: [25.557, 30.507], radius: 1.5}
      - {center: [24.524, 29.419], radius: 1.5}
      - {center: [23.491, 28.331], radius: 1.5}
      - {center: [22.459, 27.243], radius: 1.5}
      - {center: [21.426, 26.155], radius: 1.5}
      - {center: [20.394, 25.067], radius: 1.5}
      - {center: [19.361, 23.979], radius: 1.5}
    oracle: {waypoints: [[36.736, 14.587], [23.875, 13.625], [21.5, 15.0], [13.375, 24.125], [13.316, 36.813]], planned_length: 40.5474, driven_length: 39.0754, optimal_time: 13.0251, step_limit: 79, oracle_steps: 43, min_clearance: 2.5804, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8749, average_visibility: 6.6877, dispersion: 1.3902, characteristic_dimension: 9.8786, tortuosity: 1.2558, trap_depth: 8.7596, score: 0.4245}
  - name: cup-medium-027
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [6.451, 24.902], heading: -0.063}
    target: {center: [36.993, 27.464], radius: 2.0}
    obstacles:
      - {center: [23.698, 20.79], radius: 1.5}
      - {center: [22.369, 20.679], radius: 1.5}
      - {center: [21.04, 20.567], radius: 1.5}
      - {center: [19.712, 20.456], radius: 1.5}
      - {center: [18.383, 20.344], radius: 1.5}
      - {center: [17.054, 20.233], radius: 1.5}
      - {center: [22.694, 32.748], radius: 1.5}
      - {center: [21.366, 32.637], radius: 1.5}
      - {center: [20.037, 32.525], radius: 1.5}
      - {center: [18.708, 32.414], radius: 1.5}
      - {center: [17.38, 32.302], radius: 1.5}
      - {center: [16.051, 32.191], radius: 1.5}
      - {center: [25.026, 20.901], radius: 1.5}
      - {center: [24.901, 22.396], radius: 1.5}
      - {center: [24.776, 23.891], radius: 1.5}
      - {center: [24.65, 25.386], radius: 1.5}
      - {center: [24.525, 26.88], radius: 1.5}
      - {center: [24.399, 28.375], radius: 1.5}
      - {center: [24.274, 29.87], radius: 1.5}
      - {center: [24.148, 31.365], radius: 1.5}
      - {center: [24.023, 32.859], radius: 1.5}
    oracle: {waypoints: [[6.451, 24.902], [14.0, 16.25], [16.375, 15.25], [26.125, 16.0], [28.5, 17.25], [36.993, 27.464]], planned_length: 39.8057, driven_length: 38.7622, optimal_time: 12.9207, step_limit: 78, oracle_steps: 43, min_clearance: 3.1532, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3489, average_visibility: 6.6801, dispersion: 1.528, characteristic_dimension: 10.3583, tortuosity: 1.2987, trap_depth: 8.7926, score: 0.4103}
  - name: cup-medium-028
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [18.66, 9.356], heading: 1.178}
    target: {center: [29.105, 41.311], radius: 2.0}
    obstacles:
      - {center: [30.095, 24.912], radius: 1.5}
      - {center: [29.681, 23.645], radius: 1.5}
      - {center: [29.267, 22.378], radius: 1.5}
      - {center: [28.852, 21.11], radius: 1.5}
      - {center: [28.438, 19.843], radius: 1.5}
      - {center: [28.024, 18.576], radius: 1.5}
      - {center: [18.689, 28.641], radius: 1.5}
      - {center: [18.275, 27.373], radius: 1.5}
      - {center: [17.86, 26.106], radius: 1.5}
      - {center: [17.446, 24.839], radius: 1.5}
      - {center: [17.032, 23.571], radius: 1.5}
      - {center: [16.618, 22.304], radius: 1.5}
      - {center: [30.509, 26.18], radius: 1.5}
      - {center: [29.084, 26.646], radius: 1.5}
      - {center: [27.658, 27.112], radius: 1.5}
      - {center: [26.232, 27.578], radius: 1.5}
      - {center: [24.806, 28.044], radius: 1.5}
      - {center: [23.38, 28.51], radius: 1.5}
      - {center: [21.955, 28.976], radius: 1.5}
      - {center: [20.529, 29.442], radius: 1.5}
      - {center: [19.103, 29.908], radius: 1.5}
    oracle: {waypoints: [[18.66, 9.356], [11.75, 21.125], [11.625, 22.625], [14.875, 32.625], [25.375, 41.375], [29.105, 41.311]], planned_length: 43.0662, driven_length: 41.6515, optimal_time: 13.8838, step_limit: 84, oracle_steps: 48, min_clearance: 3.1012, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2941, average_visibility: 6.7115, dispersion: 1.3103, characteristic_dimension: 10.3076, tortuosity: 1.281, trap_depth: 8.7833, score: 0.4056}
  - name: cup-medium-029
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [7.476, 30.787], heading: 0.006}
    target: {center: [39.854, 24.316], radius: 2.0}
    obstacles:
      - {center: [24.513, 21.997], radius: 1.5}
      - {center: [23.206, 22.258], radius: 1.5}
      - {center: [21.898, 22.52], radius: 1.5}
      - {center: [20.591, 22.781], radius: 1.5}
      - {center: [19.283, 23.042], radius: 1.5}
      - {center: [17.976, 23.304], radius: 1.5}
      - {center: [26.865, 33.764], radius: 1.5}
      - {center: [25.557, 34.026], radius: 1.5}
      - {center: [24.25, 34.287], radius: 1.5}
      - {center: [22.942, 34.548], radius: 1.5}
      - {center: [21.635, 34.81], radius: 1.5}
      - {center: [20.327, 35.071], radius: 1.5}
      - {center: [25.821, 21.736], radius: 1.5}
      - {center: [26.115, 23.207], radius: 1.5}
      - {center: [26.409, 24.678], radius: 1.5}
      - {center: [26.702, 26.149], radius: 1.5}
      - {center: [26.996, 27.619], radius: 1.5}
      - {center: [27.29, 29.09], radius: 1.5}
      - {center: [27.584, 30.561], radius: 1.5}
      - {center: [27.878, 32.032], radius: 1.5}
      - {center: [28.172, 33.503], radius: 1.5}
    oracle: {waypoints: [[7.476, 30.787], [14.375, 19.75], [16.5, 18.5], [26.25, 16.75], [28.5, 17.5], [39.854, 24.316]], planned_length: 41.0015, driven_length: 39.7176, optimal_time: 13.2392, step_limit: 80, oracle_steps: 44, min_clearance: 3.0175, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3318, average_visibility: 6.6989, dispersion: 1.4096, characteristic_dimension: 10.3749, tortuosity: 1.2418, trap_depth: 0.3252, score: 0.2428}
  - name: cup-medium-030
    dim: 2
    family: cup
    tier: medium
    step_limit: 75
    start: {position: [42.465, 24.623], heading: 2.956}
    target: {center: [12.487, 27.421], radius: 2.0}
    obstacles:
      - {center: [25.449, 30.967], radius: 1.5}
      - {center: [26.777, 30.843], radius: 1.5}
      - {center: [28.104, 30.719], radius: 1.5}
      - {center: [29.432, 30.595], radius: 1.5}
      - {center: [30.759, 30.471], radius: 1.5}
      - {center: [32.087, 30.348], radius: 1.5}
      - {center: [24.334, 19.019], radius: 1.5}
      - {center: [25.662, 18.895], radius: 1.5}
      - {center: [26.989, 18.771], radius: 1.5}
      - {center: [28.317, 18.647], radius: 1.5}
      - {center: [29.644, 18.523], radius: 1.5}
      - {center: [30.972, 18.399], radius: 1.5}
      - {center: [24.122, 31.091], radius: 1.5}
      - {center: [23.982, 29.597], radius: 1.5}
      - {center: [23.843, 28.104], radius: 1.5}
      - {center: [23.703, 26.61], radius: 1.5}
      - {center: [23.564, 25.117], radius: 1.5}
      - {center: [23.425, 23.623], radius: 1.5}
      - {center: [23.285, 22.13], radius: 1.5}
      - {center: [23.146, 20.636], radius: 1.5}
      - {center: [23.007, 19.143], radius: 1.5}
    oracle: {waypoints: [[42.465, 24.623], [34.875, 34.5], [31.75, 35.375], [23.875, 36.125], [22.0, 35.625], [12.487, 27.421]], planned_length: 38.1148, driven_length: 37.1471, optimal_time: 12.3824, step_limit: 75, oracle_steps: 41, min_clearance: 3.2236, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2416, average_visibility: 6.6625, dispersion: 1.5714, characteristic_dimension: 10.2702, tortuosity: 1.2659, trap_depth: 8.5926, score: 0.4129}
  - name: cup-medium-031
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [37.838, 35.246], heading: -2.527}
    target: {center: [12.023, 14.271], radius: 2.0}
    obstacles:
      - {center: [19.656, 29.266], radius: 1.5}
      - {center: [20.691, 30.107], radius: 1.5}
      - {center: [21.726, 30.948], radius: 1.5}
      - {center: [22.761, 31.789], radius: 1.5}
      - {center: [23.796, 32.63], radius: 1.5}
      - {center: [24.831, 33.47], radius: 1.5}
      - {center: [27.223, 19.953], radius: 1.5}
      - {center: [28.258, 20.794], radius: 1.5}
      - {center: [29.293, 21.635], radius: 1.5}
      - {center: [30.328, 22.475], radius: 1.5}
      - {center: [31.363, 23.316], radius: 1.5}
      - {center: [32.398, 24.157], radius: 1.5}
      - {center: [18.622, 28.426], radius: 1.5}
      - {center: [19.567, 27.261], radius: 1.5}
      - {center: [20.513, 26.097], radius: 1.5}
      - {center: [21.459, 24.933], radius: 1.5}
      - {center: [22.405, 23.769], radius: 1.5}
      - {center: [23.351, 22.605], radius: 1.5}
      - {center: [24.297, 21.441], radius: 1.5}
      - {center: [25.243, 20.276], radius: 1.5}
      - {center: [26.189, 19.112], radius: 1.5}
    oracle: {waypoints: [[37.838, 35.246], [37.125, 22.5], [36.0, 20.625], [26.875, 14.125], [12.023, 14.271]], planned_length: 41.0086, driven_length: 40.4169, optimal_time: 13.4723, step_limit: 81, oracle_steps: 45, min_clearance: 2.6796, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.96, average_visibility: 6.6774, dispersion: 1.4096, characteristic_dimension: 10.0018, tortuosity: 1.2329, trap_depth: 8.7958, score: 0.4182}
  - name: cup-medium-032
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [31.997, 8.898], heading: 1.609}
    target: {center: [23.935, 41.226], radius: 2.0}
    obstacles:
      - {center: [33.042, 29.181], radius: 1.5}
      - {center: [33.364, 27.887], radius: 1.5}
      - {center: [33.687, 26.593], radius: 1.5}
      - {center: [34.01, 25.3], radius: 1.5}
      - {center: [34.332, 24.006], radius: 1.5}
      - {center: [34.655, 22.712], radius: 1.5}
      - {center: [21.398, 26.277], radius: 1.5}
      - {center: [21.721, 24.984], radius: 1.5}
      - {center: [22.044, 23.69], radius: 1.5}
      - {center: [22.366, 22.396], radius: 1.5}
      - {center: [22.689, 21.102], radius: 1.5}
      - {center: [23.011, 19.809], radius: 1.5}
      - {center: [32.719, 30.475], radius: 1.5}
      - {center: [31.264, 30.112], radius: 1.5}
      - {center: [29.808, 29.749], radius: 1.5}
      - {center: [28.353, 29.386], radius: 1.5}
      - {center: [26.897, 29.023], radius: 1.5}
      - {center: [25.442, 28.66], radius: 1.5}
      - {center: [23.987, 28.297], radius: 1.5}
      - {center: [22.531, 27.934], radius: 1.5}
      - {center: [21.076, 27.571], radius: 1.5}
    oracle: {waypoints: [[31.997, 8.898], [19.375, 16.375], [18.125, 18.625], [16.0, 27.875], [17.0, 30.5], [23.935, 41.226]], planned_length: 42.317, driven_length: 41.2264, optimal_time: 13.7421, step_limit: 83, oracle_steps: 46, min_clearance: 3.0543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3087, average_visibility: 6.702, dispersion: 1.4035, characteristic_dimension: 10.3465, tortuosity: 1.2701, trap_depth: 0.2347, score: 0.2446}
  - name: cup-medium-033
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [12.608, 36.86], heading: -0.54}
    target: {center: [37.104, 14.236], radius: 2.0}
    obstacles:
      - {center: [22.979, 20.515], radius: 1.5}
      - {center: [21.999, 21.419], radius: 1.5}
      - {center: [21.02, 22.324], radius: 1.5}
      - {center: [20.04, 23.229], radius: 1.5}
      - {center: [19.061, 24.133], radius: 1.5}
      - {center: [18.081, 25.038], radius: 1.5}
      - {center: [31.12, 29.33], radius: 1.5}
      - {center: [30.141, 30.235], radius: 1.5}
      - {center: [29.161, 31.14], radius: 1.5}
      - {center: [28.182, 32.044], radius: 1.5}
      - {center: [27.202, 32.949], radius: 1.5}
      - {center: [26.223, 33.853], radius: 1.5}
      - {center: [23.958, 19.61], radius: 1.5}
      - {center: [24.976, 20.712], radius: 1.5}
      - {center: [25.994, 21.814], radius: 1.5}
      - {center: [27.011, 22.916], radius: 1.5}
      - {center: [28.029, 24.018], radius: 1.5}
      - {center: [29.047, 25.12], radius: 1.5}
      - {center: [30.064, 26.222], radius: 1.5}
      - {center: [31.082, 27.324], radius: 1.5}
      - {center: [32.1, 28.426], radius: 1.5}
    oracle: {waypoints: [[12.608, 36.86], [13.375, 23.25], [15.125, 21.0], [24.125, 14.125], [37.104, 14.236]], planned_length: 40.7869, driven_length: 40.1712, optimal_time: 13.3904, step_limit: 81, oracle_steps: 45, min_clearance: 2.4453, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7575, average_visibility: 6.675, dispersion: 1.3939, characteristic_dimension: 9.7854, tortuosity: 1.2232, trap_depth: 8.6654, score: 0.4263}
  - name: cup-medium-034
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [31.552, 40.725], heading: -2.158}
    target: {center: [22.813, 8.161], radius: 2.0}
    obstacles:
      - {center: [19.902, 23.606], radius: 1.5}
      - {center: [20.247, 24.894], radius: 1.5}
      - {center: [20.593, 26.181], radius: 1.5}
      - {center: [20.938, 27.469], radius: 1.5}
      - {center: [21.284, 28.757], radius: 1.5}
      - {center: [21.63, 30.045], radius: 1.5}
      - {center: [31.492, 20.496], radius: 1.5}
      - {center: [31.837, 21.783], radius: 1.5}
      - {center: [32.183, 23.071], radius: 1.5}
      - {center: [32.528, 24.359], radius: 1.5}
      - {center: [32.874, 25.647], radius: 1.5}
      - {center: [33.22, 26.935], radius: 1.5}
      - {center: [19.556, 22.318], radius: 1.5}
      - {center: [21.005, 21.929], radius: 1.5}
      - {center: [22.454, 21.541], radius: 1.5}
      - {center: [23.902, 21.152], radius: 1.5}
      - {center: [25.351, 20.763], radius: 1.5}
      - {center: [26.8, 20.374], radius: 1.5}
      - {center: [28.249, 19.985], radius: 1.5}
      - {center: [29.697, 19.597], radius: 1.5}
      - {center: [31.146, 19.208], radius: 1.5}
    oracle: {waypoints: [[31.552, 40.725], [38.125, 28.0], [37.625, 24.0], [35.375, 16.5], [23.875, 8.125], [22.813, 8.161]], planned_length: 41.4727, driven_length: 40.0858, optimal_time: 13.3619, step_limit: 81, oracle_steps: 45, min_clearance: 3.1121, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1787, average_visibility: 6.6954, dispersion: 1.3413, characteristic_dimension: 10.2179, tortuosity: 1.2301, trap_depth: 8.3867, score: 0.4061}
  - name: cup-medium-035
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [8.137, 30.763], heading: -0.458}
    target: {center: [40.423, 29.266], radius: 2.0}
    obstacles:
      - {center: [26.76, 24.485], radius: 1.5}
      - {center: [25.428, 24.547], radius: 1.5}
      - {center: [24.097, 24.609], radius: 1.5}
      - {center: [22.765, 24.67], radius: 1.5}
      - {center: [21.433, 24.732], radius: 1.5}
      - {center: [20.101, 24.794], radius: 1.5}
      - {center: [27.316, 36.472], radius: 1.5}
      - {center: [25.984, 36.534], radius: 1.5}
      - {center: [24.652, 36.596], radius: 1.5}
      - {center: [23.32, 36.657], radius: 1.5}
      - {center: [21.989, 36.719], radius: 1.5}
      - {center: [20.657, 36.781], radius: 1.5}
      - {center: [28.092, 24.423], radius: 1.5}
      - {center: [28.162, 25.922], radius: 1.5}
      - {center: [28.231, 27.42], radius: 1.5}
      - {center: [28.301, 28.918], radius: 1.5}
      - {center: [28.37, 30.417], radius: 1.5}
      - {center: [28.44, 31.915], radius: 1.5}
      - {center: [28.509, 33.414], radius: 1.5}
      - {center: [28.579, 34.912], radius: 1.5}
      - {center: [28.648, 36.41], radius: 1.5}
    oracle: {waypoints: [[8.137, 30.763], [17.75, 20.375], [20.375, 19.75], [29.5, 19.625], [31.5, 20.75], [40.423, 29.266]], planned_length: 40.607, driven_length: 39.9098, optimal_time: 13.3033, step_limit: 80, oracle_steps: 43, min_clearance: 2.9888, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2272, average_visibility: 6.6827, dispersion: 1.4146, characteristic_dimension: 10.2311, tortuosity: 1.2564, trap_depth: 8.9487, score: 0.4091}
  - name: cup-medium-036
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [10.348, 29.16], heading: -0.078}
    target: {center: [41.731, 20.894], radius: 2.0}
    obstacles:
      - {center: [25.751, 19.233], radius: 1.5}
      - {center: [24.461, 19.573], radius: 1.5}
      - {center: [23.172, 19.913], radius: 1.5}
      - {center: [21.882, 20.252], radius: 1.5}
      - {center: [20.593, 20.592], radius: 1.5}
      - {center: [19.304, 20.931], radius: 1.5}
      - {center: [28.807, 30.838], radius: 1.5}
      - {center: [27.517, 31.177], radius: 1.5}
      - {center: [26.228, 31.517], radius: 1.5}
      - {center: [24.939, 31.856], radius: 1.5}
      - {center: [23.649, 32.196], radius: 1.5}
      - {center: [22.36, 32.536], radius: 1.5}
      - {center: [27.04, 18.894], radius: 1.5}
      - {center: [27.422, 20.344], radius: 1.5}
      - {center: [27.804, 21.795], radius: 1.5}
      - {center: [28.186, 23.245], radius: 1.5}
      - {center: [28.568, 24.696], radius: 1.5}
      - {center: [28.95, 26.146], radius: 1.5}
      - {center: [29.332, 27.597], radius: 1.5}
      - {center: [29.714, 29.048], radius: 1.5}
      - {center: [30.096, 30.498], radius: 1.5}
    oracle: {waypoints: [[10.348, 29.16], [15.25, 18.0], [16.75, 16.625], [26.0, 14.0], [28.625, 14.125], [41.731, 20.894]], planned_length: 41.218, driven_length: 39.9304, optimal_time: 13.3101, step_limit: 80, oracle_steps: 45, min_clearance: 3.2084, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3397, average_visibility: 6.6934, dispersion: 1.4217, characteristic_dimension: 10.3431, tortuosity: 1.2701, trap_depth: 8.6666, score: 0.4054}
  - name: cup-medium-037
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [9.638, 28.436], heading: -0.7}
    target: {center: [39.662, 20.158], radius: 2.0}
    obstacles:
      - {center: [25.606, 16.933], radius: 1.5}
      - {center: [24.321, 17.288], radius: 1.5}
      - {center: [23.036, 17.642], radius: 1.5}
      - {center: [21.75, 17.996], radius: 1.5}
      - {center: [20.465, 18.351], radius: 1.5}
      - {center: [19.18, 18.705], radius: 1.5}
      - {center: [28.796, 28.502], radius: 1.5}
      - {center: [27.511, 28.856], radius: 1.5}
      - {center: [26.225, 29.21], radius: 1.5}
      - {center: [24.94, 29.565], radius: 1.5}
      - {center: [23.654, 29.919], radius: 1.5}
      - {center: [22.369, 30.274], radius: 1.5}
      - {center: [26.892, 16.579], radius: 1.5}
      - {center: [27.29, 18.025], radius: 1.5}
      - {center: [27.689, 19.471], radius: 1.5}
      - {center: [28.088, 20.917], radius: 1.5}
      - {center: [28.487, 22.363], radius: 1.5}
      - {center: [28.885, 23.809], radius: 1.5}
      - {center: [29.284, 25.255], radius: 1.5}
      - {center: [29.683, 26.701], radius: 1.5}
      - {center: [30.081, 28.147], radius: 1.5}
    oracle: {waypoints: [[9.638, 28.436], [21.625, 35.25], [24.375, 34.875], [32.375, 32.625], [34.125, 31.125], [39.662, 20.158]], planned_length: 39.4646, driven_length: 38.6558, optimal_time: 12.8853, step_limit: 78, oracle_steps: 44, min_clearance: 3.0627, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1936, average_visibility: 6.6744, dispersion: 1.5094, characteristic_dimension: 10.2227, tortuosity: 1.2672, trap_depth: 8.417, score: 0.4136}
  - name: cup-medium-038
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [17.357, 10.448], heading: 1.708}
    target: {center: [22.525, 43.103], radius: 2.0}
    obstacles:
      - {center: [24.965, 28.973], radius: 1.5}
      - {center: [24.757, 27.656], radius: 1.5}
      - {center: [24.549, 26.339], radius: 1.5}
      - {center: [24.34, 25.022], radius: 1.5}
      - {center: [24.132, 23.705], radius: 1.5}
      - {center: [23.923, 22.388], radius: 1.5}
      - {center: [13.113, 30.848], radius: 1.5}
      - {center: [12.904, 29.531], radius: 1.5}
      - {center: [12.696, 28.214], radius: 1.5}
      - {center: [12.488, 26.897], radius: 1.5}
      - {center: [12.279, 25.58], radius: 1.5}
      - {center: [12.071, 24.264], radius: 1.5}
      - {center: [25.174, 30.29], radius: 1.5}
      - {center: [23.692, 30.524], radius: 1.5}
      - {center: [22.211, 30.759], radius: 1.5}
      - {center: [20.729, 30.993], radius: 1.5}
      - {center: [19.248, 31.228], radius: 1.5}
      - {center: [17.766, 31.462], radius: 1.5}
      - {center: [16.284, 31.696], radius: 1.5}
      - {center: [14.803, 31.931], radius: 1.5}
      - {center: [13.321, 32.165], radius: 1.5}
    oracle: {waypoints: [[17.357, 10.448], [28.25, 19.875], [30.125, 29.5], [29.625, 32.625], [22.525, 43.103]], planned_length: 40.0334, driven_length: 38.5641, optimal_time: 12.8547, step_limit: 78, oracle_steps: 43, min_clearance: 3.0104, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2291, average_visibility: 6.6838, dispersion: 1.3951, characteristic_dimension: 10.2424, tortuosity: 1.2109, trap_depth: 0.3659, score: 0.2455}
  - name: cup-medium-039
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
    start: {position: [26.713, 10.309], heading: 1.356}
    target: {center: [20.22, 42.095], radius: 2.0}
    obstacles:
      - {center: [27.331, 30.222], radius: 1.5}
      - {center: [27.598, 28.915], radius: 1.5}
      - {center: [27.864, 27.609], radius: 1.5}
      - {center: [28.131, 26.303], radius: 1.5}
      - {center: [28.398, 24.996], radius: 1.5}
      - {center: [28.665, 23.69], radius: 1.5}
      - {center: [15.573, 27.82], radius: 1.5}
      - {center: [15.84, 26.513], radius: 1.5}
      - {center: [16.107, 25.207], radius: 1.5}
      - {center: [16.374, 23.901], radius: 1.5}
      - {center: [16.641, 22.594], radius: 1.5}
      - {center: [16.908, 21.288], radius: 1.5}
      - {center: [27.064, 31.528], radius: 1.5}
      - {center: [25.594, 31.228], radius: 1.5}
      - {center: [24.124, 30.927], radius: 1.5}
      - {center: [22.655, 30.627], radius: 1.5}
      - {center: [21.185, 30.327], radius: 1.5}
      - {center: [19.716, 30.027], radius: 1.5}
      - {center: [18.246, 29.727], radius: 1.5}
      - {center: [16.776, 29.426], radius: 1.5}
      - {center: [15.307, 29.126], radius: 1.5}
    oracle: {waypoints: [[26.713, 10.309], [33.5, 22.375], [33.625, 24.375], [31.625, 33.625], [30.875, 34.75], [22.125, 42.125], [20.22, 42.095]], planned_length: 40.0123, driven_length: 38.3941, optimal_time: 12.798, step_limit: 77, oracle_steps: 42, min_clearance: 3.0813, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3591, average_visibility: 6.6993, dispersion: 1.3951, characteristic_dimension: 10.3864, tortuosity: 1.2333, trap_depth: 8.2193, score: 0.3995}
  - name: cup-medium-040
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [35.534, 12.3], heading: 2.429}
    target: {center: [15.768, 38.003], radius: 2.0}
    obstacles:
      - {center: [30.583, 30.381], radius: 1.5}
      - {center: [31.396, 29.324], radius: 1.5}
      - {center: [32.209, 28.267], radius: 1.5}
      - {center: [33.021, 27.21], radius: 1.5}
      - {center: [33.834, 26.154], radius: 1.5}
      - {center: [34.647, 25.097], radius: 1.5}
      - {center: [21.071, 23.066], radius: 1.5}
      - {center: [21.883, 22.009], radius: 1.5}
      - {center: [22.696, 20.952], radius: 1.5}
      - {center: [23.509, 19.895], radius: 1.5}
      - {center: [24.322, 18.838], radius: 1.5}
      - {center: [25.135, 17.781], radius: 1.5}
      - {center: [29.77, 31.438], radius: 1.5}
      - {center: [28.581, 30.524], radius: 1.5}
      - {center: [27.392, 29.609], radius: 1.5}
      - {center: [26.203, 28.695], radius: 1.5}
      - {center: [25.014, 27.781], radius: 1.5}
      - {center: [23.825, 26.866], radius: 1.5}
      - {center: [22.636, 25.952], radius: 1.5}
      - {center: [21.447, 25.037], radius: 1.5}
      - {center: [20.258, 24.123], radius: 1.5}
    oracle: {waypoints: [[35.534, 12.3], [23.25, 13.125], [22.0, 13.875], [15.875, 21.375], [15.768, 38.003]], planned_length: 40.081, driven_length: 38.7277, optimal_time: 12.9092, step_limit: 78, oracle_steps: 43, min_clearance: 3.1341, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9007, average_visibility: 6.6778, dispersion: 1.4691, characteristic_dimension: 9.9015, tortuosity: 1.2361, trap_depth: 8.7315, score: 0.4231}
  - name: cup-medium-041
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [37.055, 13.652], heading: 2.047}
    target: {center: [13.985, 35.286], radius: 2.0}
    obstacles:
      - {center: [27.322, 30.654], radius: 1.5}
      - {center: [28.295, 29.742], radius: 1.5}
      - {center: [29.267, 28.83], radius: 1.5}
      - {center: [30.24, 27.918], radius: 1.5}
      - {center: [31.212, 27.006], radius: 1.5}
      - {center: [32.185, 26.094], radius: 1.5}
      - {center: [19.114, 21.901], radius: 1.5}
      - {center: [20.086, 20.989], radius: 1.5}
      - {center: [21.059, 20.077], radius: 1.5}
      - {center: [22.031, 19.165], radius: 1.5}
      - {center: [23.004, 18.253], radius: 1.5}
      - {center: [23.977, 17.34], radius: 1.5}
      - {center: [26.349, 31.566], radius: 1.5}
      - {center: [25.323, 30.472], radius: 1.5}
      - {center: [24.297, 29.378], radius: 1.5}
      - {center: [23.271, 28.284], radius: 1.5}
      - {center: [22.245, 27.189], radius: 1.5}
      - {center: [21.219, 26.095], radius: 1.5}
      - {center: [20.193, 25.001], radius: 1.5}
      - {center: [19.167, 23.907], radius: 1.5}
      - {center: [18.141, 22.813], radius: 1.5}
    oracle: {waypoints: [[37.055, 13.652], [36.875, 27.875], [35.5, 29.875], [28.5, 36.125], [26.375, 36.625], [13.985, 35.286]], planned_length: 40.6805, driven_length: 39.7271, optimal_time: 13.2424, step_limit: 80, oracle_steps: 43, min_clearance: 3.0155, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2122, average_visibility: 6.6824, dispersion: 1.4512, characteristic_dimension: 10.2125, tortuosity: 1.2863, trap_depth: 9.0101, score: 0.4137}
  - name: cup-medium-042
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [40.757, 20.559], heading: 2.955}
    target: {center: [11.825, 29.525], radius: 2.0}
    obstacles:
      - {center: [26.095, 32.171], radius: 1.5}
      - {center: [27.369, 31.776], radius: 1.5}
      - {center: [28.642, 31.382], radius: 1.5}
      - {center: [29.916, 30.987], radius: 1.5}
      - {center: [31.189, 30.592], radius: 1.5}
      - {center: [32.463, 30.198], radius: 1.5}
      - {center: [22.543, 20.709], radius: 1.5}
      - {center: [23.817, 20.314], radius: 1.5}
      - {center: [25.09, 19.919], radius: 1.5}
      - {center: [26.364, 19.525], radius: 1.5}
      - {center: [27.638, 19.13], radius: 1.5}
      - {center: [28.911, 18.735], radius: 1.5}
      - {center: [24.821, 32.566], radius: 1.5}
      - {center: [24.377, 31.133], radius: 1.5}
      - {center: [23.933, 29.7], radius: 1.5}
      - {center: [23.489, 28.267], radius: 1.5}
      - {center: [23.045, 26.834], radius: 1.5}
      - {center: [22.602, 25.402], radius: 1.5}
      - {center: [22.158, 23.969], radius: 1.5}
      - {center: [21.714, 22.536], radius: 1.5}
      - {center: [21.27, 21.103], radius: 1.5}
    oracle: {waypoints: [[40.757, 20.559], [30.125, 13.875], [27.625, 13.875], [19.0, 16.625], [12.875, 23.625], [11.825, 29.525]], planned_length: 39.4054, driven_length: 38.7156, optimal_time: 12.9052, step_limit: 78, oracle_steps: 43, min_clearance: 3.1311, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1574, average_visibility: 6.6888, dispersion: 1.4591, characteristic_dimension: 10.1667, tortuosity: 1.301, trap_depth: 8.5178, score: 0.4176}
  - name: cup-medium-043
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [28.417, 12.069], heading: 2.195}
    target: {center: [23.218, 42.384], radius: 2.0}
    obstacles:
      - {center: [32.155, 30.381], radius: 1.5}
      - {center: [32.38, 29.067], radius: 1.5}
      - {center: [32.605, 27.753], radius: 1.5}
      - {center: [32.831, 26.439], radius: 1.5}
      - {center: [33.056, 25.125], radius: 1.5}
      - {center: [33.281, 23.81], radius: 1.5}
      - {center: [20.327, 28.353], radius: 1.5}
      - {center: [20.552, 27.039], radius: 1.5}
      - {center: [20.778, 25.725], radius: 1.5}
      - {center: [21.003, 24.411], radius: 1.5}
      - {center: [21.228, 23.097], radius: 1.5}
      - {center: [21.454, 21.782], radius: 1.5}
      - {center: [31.929, 31.695], radius: 1.5}
      - {center: [30.451, 31.442], radius: 1.5}
      - {center: [28.972, 31.188], radius: 1.5}
      - {center: [27.494, 30.935], radius: 1.5}
      - {center: [26.015, 30.681], radius: 1.5}
      - {center: [24.537, 30.428], radius: 1.5}
      - {center: [23.059, 30.174], radius: 1.5}
      - {center: [21.58, 29.921], radius: 1.5}
      - {center: [20.102, 29.667], radius: 1.5}
    oracle: {waypoints: [[28.417, 12.069], [17.875, 18.25], [16.875, 19.75], [15.125, 30.25], [15.875, 32.375], [23.218, 42.384]], planned_length: 39.3352, driven_length: 38.5471, optimal_time: 12.849, step_limit: 78, oracle_steps: 42, min_clearance: 3.0545, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.315, average_visibility: 6.6675, dispersion: 1.522, characteristic_dimension: 10.3609, tortuosity: 1.2789, trap_depth: 8.6098, score: 0.4094}
  - name: cup-medium-044
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [29.979, 11.644], heading: 2.002}
    target: {center: [16.125, 39.103], radius: 2.0}
    obstacles:
      - {center: [27.978, 30.527], radius: 1.5}
      - {center: [28.579, 29.337], radius: 1.5}
      - {center: [29.179, 28.146], radius: 1.5}
      - {center: [29.78, 26.956], radius: 1.5}
      - {center: [30.381, 25.765], radius: 1.5}
      - {center: [30.981, 24.575], radius: 1.5}
      - {center: [17.265, 25.122], radius: 1.5}
      - {center: [17.865, 23.931], radius: 1.5}
      - {center: [18.466, 22.741], radius: 1.5}
      - {center: [19.066, 21.551], radius: 1.5}
      - {center: [19.667, 20.36], radius: 1.5}
      - {center: [20.268, 19.17], radius: 1.5}
      - {center: [27.378, 31.718], radius: 1.5}
      - {center: [26.038, 31.042], radius: 1.5}
      - {center: [24.699, 30.366], radius: 1.5}
      - {center: [23.36, 29.69], radius: 1.5}
      - {center: [22.021, 29.015], radius: 1.5}
      - {center: [20.682, 28.339], radius: 1.5}
      - {center: [19.342, 27.663], radius: 1.5}
      - {center: [18.003, 26.988], radius: 1.5}
      - {center: [16.664, 26.312], radius: 1.5}
    oracle: {waypoints: [[29.979, 11.644], [17.5, 15.0], [15.625, 17.25], [11.75, 25.375], [11.875, 27.75], [16.125, 39.103]], planned_length: 39.3537, driven_length: 38.7764, optimal_time: 12.9255, step_limit: 78, oracle_steps: 43, min_clearance: 3.0318, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2474, average_visibility: 6.6709, dispersion: 1.5346, characteristic_dimension: 10.2742, tortuosity: 1.2795, trap_depth: 8.8181, score: 0.4131}
  - name: cup-medium-045
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [41.206, 24.049], heading: 2.512}
    target: {center: [7.984, 28.054], radius: 2.0}
    obstacles:
      - {center: [23.422, 33.513], radius: 1.5}
      - {center: [24.746, 33.353], radius: 1.5}
      - {center: [26.07, 33.193], radius: 1.5}
      - {center: [27.394, 33.034], radius: 1.5}
      - {center: [28.717, 32.874], radius: 1.5}
      - {center: [30.041, 32.715], radius: 1.5}
      - {center: [21.986, 21.599], radius: 1.5}
      - {center: [23.31, 21.439], radius: 1.5}
      - {center: [24.634, 21.28], radius: 1.5}
      - {center: [25.957, 21.12], radius: 1.5}
      - {center: [27.281, 20.961], radius: 1.5}
      - {center: [28.605, 20.801], radius: 1.5}
      - {center: [22.099, 33.672], radius: 1.5}
      - {center: [21.919, 32.183], radius: 1.5}
      - {center: [21.74, 30.694], radius: 1.5}
      - {center: [21.56, 29.205], radius: 1.5}
      - {center: [21.38, 27.715], radius: 1.5}
      - {center: [21.201, 26.226], radius: 1.5}
      - {center: [21.021, 24.737], radius: 1.5}
      - {center: [20.842, 23.248], radius: 1.5}
      - {center: [20.662, 21.758], radius: 1.5}
    oracle: {waypoints: [[41.206, 24.049], [30.5, 16.125], [27.625, 15.875], [18.75, 17.125], [17.5, 17.875], [7.984, 28.054]], planned_length: 40.56, driven_length: 39.1936, optimal_time: 13.0645, step_limit: 79, oracle_steps: 44, min_clearance: 3.0379, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3241, average_visibility: 6.6982, dispersion: 1.4268, characteristic_dimension: 10.3377, tortuosity: 1.2121, trap_depth: 8.6247, score: 0.3996}
  - name: cup-medium-046
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [36.791, 34.914], heading: -2.189}
    target: {center: [13.616, 13.534], radius: 2.0}
    obstacles:
      - {center: [19.684, 27.624], radius: 1.5}
      - {center: [20.664, 28.528], radius: 1.5}
      - {center: [21.644, 29.432], radius: 1.5}
      - {center: [22.624, 30.336], radius: 1.5}
      - {center: [23.604, 31.24], radius: 1.5}
      - {center: [24.584, 32.144], radius: 1.5}
      - {center: [27.821, 18.804], radius: 1.5}
      - {center: [28.801, 19.708], radius: 1.5}
      - {center: [29.781, 20.612], radius: 1.5}
      - {center: [30.761, 21.516], radius: 1.5}
      - {center: [31.741, 22.42], radius: 1.5}
      - {center: [32.721, 23.324], radius: 1.5}
      - {center: [18.704, 26.72], radius: 1.5}
      - {center: [19.721, 25.617], radius: 1.5}
      - {center: [20.738, 24.515], radius: 1.5}
      - {center: [21.755, 23.412], radius: 1.5}
      - {center: [22.772, 22.31], radius: 1.5}
      - {center: [23.789, 21.207], radius: 1.5}
      - {center: [24.806, 20.105], radius: 1.5}
      - {center: [25.823, 19.002], radius: 1.5}
      - {center: [26.841, 17.9], radius: 1.5}
    oracle: {waypoints: [[36.791, 34.914], [37.625, 22.25], [36.5, 20.0], [28.375, 13.125], [13.616, 13.534]], planned_length: 40.615, driven_length: 39.3709, optimal_time: 13.1236, step_limit: 79, oracle_steps: 44, min_clearance: 2.8245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1361, average_visibility: 6.6693, dispersion: 1.439, characteristic_dimension: 10.1469, tortuosity: 1.2881, trap_depth: 8.9864, score: 0.4173}
  - name: cup-medium-047
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [23.1, 9.599], heading: 1.993}
    target: {center: [23.736, 40.415], radius: 2.0}
    obstacles:
      - {center: [29.783, 26.744], radius: 1.5}
      - {center: [29.755, 25.411], radius: 1.5}
      - {center: [29.728, 24.078], radius: 1.5}
      - {center: [29.7, 22.745], radius: 1.5}
      - {center: [29.673, 21.412], radius: 1.5}
      - {center: [29.645, 20.079], radius: 1.5}
      - {center: [17.785, 26.992], radius: 1.5}
      - {center: [17.758, 25.659], radius: 1.5}
      - {center: [17.73, 24.326], radius: 1.5}
      - {center: [17.703, 22.992], radius: 1.5}
      - {center: [17.675, 21.659], radius: 1.5}
      - {center: [17.648, 20.326], radius: 1.5}
      - {center: [29.81, 28.077], radius: 1.5}
      - {center: [28.311, 28.108], radius: 1.5}
      - {center: [26.811, 28.139], radius: 1.5}
      - {center: [25.311, 28.17], radius: 1.5}
      - {center: [23.812, 28.201], radius: 1.5}
      - {center: [22.312, 28.232], radius: 1.5}
      - {center: [20.812, 28.263], radius: 1.5}
      - {center: [19.313, 28.294], radius: 1.5}
      - {center: [17.813, 28.325], radius: 1.5}
    oracle: {waypoints: [[23.1, 9.599], [13.5, 17.5], [12.75, 19.25], [12.875, 29.125], [13.75, 31.25], [23.736, 40.415]], planned_length: 40.0653, driven_length: 39.3008, optimal_time: 13.1003, step_limit: 79, oracle_steps: 43, min_clearance: 3.1368, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3186, average_visibility: 6.675, dispersion: 1.4691, characteristic_dimension: 10.3368, tortuosity: 1.2999, trap_depth: 8.9197, score: 0.4105}
  - name: cup-medium-048
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [41.527, 16.019], heading: 2.593}
    target: {center: [9.039, 24.257], radius: 2.0}
    obstacles:
      - {center: [25.06, 27.026], radius: 1.5}
      - {center: [26.353, 26.698], radius: 1.5}
      - {center: [27.645, 26.37], radius: 1.5}
      - {center: [28.938, 26.043], radius: 1.5}
      - {center: [30.23, 25.715], radius: 1.5}
      - {center: [31.523, 25.387], radius: 1.5}
      - {center: [22.111, 15.394], radius: 1.5}
      - {center: [23.403, 15.066], radius: 1.5}
      - {center: [24.696, 14.738], radius: 1.5}
      - {center: [25.988, 14.411], radius: 1.5}
      - {center: [27.281, 14.083], radius: 1.5}
      - {center: [28.573, 13.755], radius: 1.5}
      - {center: [23.768, 27.353], radius: 1.5}
      - {center: [23.399, 25.899], radius: 1.5}
      - {center: [23.031, 24.445], radius: 1.5}
      - {center: [22.662, 22.991], radius: 1.5}
      - {center: [22.293, 21.538], radius: 1.5}
      - {center: [21.925, 20.084], radius: 1.5}
      - {center: [21.556, 18.63], radius: 1.5}
      - {center: [21.187, 17.176], radius: 1.5}
      - {center: [20.818, 15.722], radius: 1.5}
    oracle: {waypoints: [[41.527, 16.019], [29.75, 8.875], [26.625, 9.125], [18.75, 11.125], [16.25, 13.625], [9.039, 24.257]], planned_length: 41.4166, driven_length: 40.2214, optimal_time: 13.4071, step_limit: 81, oracle_steps: 45, min_clearance: 3.09, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2145, average_visibility: 6.6989, dispersion: 1.4012, characteristic_dimension: 10.2179, tortuosity: 1.2357, trap_depth: 8.461, score: 0.4068}
  - name: cup-medium-049
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [33.403, 12.299], heading: 2.586}
    target: {center: [14.118, 37.919], radius: 2.0}
    obstacles:
      - {center: [26.977, 28.764], radius: 1.5}
      - {center: [27.779, 27.699], radius: 1.5}
      - {center: [28.58, 26.634], radius: 1.5}
      - {center: [29.382, 25.568], radius: 1.5}
      - {center: [30.184, 24.503], radius: 1.5}
      - {center: [30.986, 23.438], radius: 1.5}
      - {center: [17.389, 21.547], radius: 1.5}
      - {center: [18.191, 20.482], radius: 1.5}
      - {center: [18.993, 19.417], radius: 1.5}
      - {center: [19.795, 18.352], radius: 1.5}
      - {center: [20.597, 17.286], radius: 1.5}
      - {center: [21.399, 16.221], radius: 1.5}
      - {center: [26.175, 29.829], radius: 1.5}
      - {center: [24.976, 28.927], radius: 1.5}
      - {center: [23.778, 28.025], radius: 1.5}
      - {center: [22.58, 27.123], radius: 1.5}
      - {center: [21.381, 26.221], radius: 1.5}
      - {center: [20.183, 25.319], radius: 1.5}
      - {center: [18.984, 24.417], radius: 1.5}
      - {center: [17.786, 23.515], radius: 1.5}
      - {center: [16.588, 22.613], radius: 1.5}
    oracle: {waypoints: [[33.403, 12.299], [36.0, 23.875], [35.125, 26.25], [29.5, 33.625], [20.625, 37.875], [14.118, 37.919]], planned_length: 40.0174, driven_length: 38.7116, optimal_time: 12.9039, step_limit: 78, oracle_steps: 44, min_clearance: 3.1629, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2978, average_visibility: 6.7016, dispersion: 1.4074, characteristic_dimension: 10.3479, tortuosity: 1.2479, trap_depth: 8.5676, score: 0.4037}
