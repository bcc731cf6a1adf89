layouts:
  - name: crossing3d-hard-000
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 59
    start: {position: [26.182, 9.882, 24.994], heading: 1.953, pitch: 0.0}
    target: {center: [23.809, 40.417, 21.086], radius: 2.0}
    obstacles:
      - {center: [19.274, 19.491, 20.129], radius: 2.368, velocity: [0.859, 0.13, 0.496]}
      - {center: [27.778, 20.793, 14.89], radius: 2.479, velocity: [-0.279, 0.1, 0.955]}
      - {center: [17.474, 25.063, 24.989], radius: 2.077, velocity: [0.966, 0.042, -0.255]}
      - {center: [16.146, 29.015, 29.497], radius: 2.219, velocity: [0.778, -0.02, -0.628]}
      - {center: [11.191, 31.623, 28.407], radius: 2.89, velocity: [0.905, 0.016, -0.424]}
    oracle: {waypoints: [[26.182, 9.882, 24.994], [23.809, 40.417, 21.086]], planned_length: 30.8754, driven_length: 29.3302, optimal_time: 9.7767, step_limit: 59, oracle_steps: 48, min_clearance: 2.126, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9594, average_visibility: 6.8036, dispersion: 1.1627, characteristic_dimension: 9.0995, tortuosity: 1.0, trap_depth: 0.0, score: 0.2559}
  - name: crossing3d-hard-001
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 60
    start: {position: [11.187, 37.659, 36.751], heading: -0.135, pitch: 0.0}
    target: {center: [42.362, 35.46, 34.768], radius: 2.0}
    obstacles:
      - {center: [20.398, 34.421, 33.897], radius: 2.381, velocity: [0.095, 0.749, 0.656]}
      - {center: [23.76, 29.96, 35.29], radius: 2.737, velocity: [0.076, 0.993, 0.092]}
      - {center: [29.217, 44.009, 38.417], radius: 2.423, velocity: [-0.088, -0.936, -0.342]}
      - {center: [31.135, 40.691, 41.959], radius: 2.365, velocity: [-0.092, -0.561, -0.823]}
      - {center: [35.527, 27.219, 47.384], radius: 2.616, velocity: [-0.014, 0.554, -0.832]}
    oracle: {waypoints: [[11.187, 37.659, 36.751], [42.362, 35.46, 34.768]], planned_length: 31.3153, driven_length: 29.5075, optimal_time: 9.8358, step_limit: 60, oracle_steps: 46, min_clearance: 2.1014, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8802, average_visibility: 6.7737, dispersion: 1.3071, characteristic_dimension: 7.9765, tortuosity: 1.0, trap_depth: 0.0, score: 0.279}
  - name: crossing3d-hard-002
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 60
    start: {position: [10.745, 38.499, 33.986], heading: -0.25, pitch: 0.0}
    target: {center: [33.614, 17.381, 31.722], radius: 2.0}
    obstacles:
      - {center: [21.435, 35.446, 26.849], radius: 2.927, velocity: [-0.376, -0.492, 0.785]}
      - {center: [14.458, 22.743, 31.781], radius: 2.611, velocity: [0.679, 0.721, 0.134]}
      - {center: [17.916, 22.094, 32.956], radius: 2.141, velocity: [0.677, 0.736, -0.022]}
      - {center: [27.336, 24.899, 43.115], radius: 2.72, velocity: [-0.133, -0.038, -0.99]}
      - {center: [36.344, 31.494, 37.003], radius: 2.849, velocity: [-0.652, -0.668, -0.359]}
    oracle: {waypoints: [[10.745, 38.499, 33.986], [33.614, 17.381, 31.722]], planned_length: 31.2104, driven_length: 29.838, optimal_time: 9.946, step_limit: 60, oracle_steps: 47, min_clearance: 2.1816, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.076, average_visibility: 6.8314, dispersion: 1.1799, characteristic_dimension: 9.0878, tortuosity: 1.0, trap_depth: 0.0, score: 0.2522}
  - name: crossing3d-hard-003
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 64
    start: {position: [41.839, 11.381, 33.651], heading: -2.809, pitch: 0.0}
    target: {center: [8.927, 10.354, 27.265], radius: 2.0}
    obstacles:
      - {center: [31.247, 13.348, 33.344], radius: 2.547, velocity: [0.138, -0.799, -0.585]}
      - {center: [30.424, 12.131, 23.535], radius: 2.938, velocity: [-0.184, -0.147, 0.972]}
      - {center: [24.497, 19.717, 25.74], radius: 2.481, velocity: [-0.059, -0.893, 0.445]}
      - {center: [21.649, 2.72, 27.232], radius: 2.72, velocity: [-0.07, 0.977, 0.202]}
      - {center: [16.816, 2.396, 25.184], radius: 2.396, velocity: [-0.084, 0.957, 0.278]}
    oracle: {waypoints: [[41.839, 11.381, 33.651], [8.927, 10.354, 27.265]], planned_length: 33.5415, driven_length: 31.9062, optimal_time: 10.6354, step_limit: 64, oracle_steps: 46, min_clearance: 2.2189, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0043, average_visibility: 6.8488, dispersion: 1.0833, characteristic_dimension: 9.0394, tortuosity: 1.0, trap_depth: 0.0, score: 0.2527}
  - name: crossing3d-hard-004
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [15.724, 38.55, 19.925], heading: -1.548, pitch: 0.0}
    target: {center: [27.386, 8.316, 23.393], radius: 2.0}
    obstacles:
      - {center: [21.563, 29.902, 14.881], radius: 2.843, velocity: [-0.369, -0.036, 0.929]}
      - {center: [24.358, 27.627, 23.984], radius: 2.032, velocity: [-0.767, -0.357, -0.533]}
      - {center: [16.707, 20.802, 32.907], radius: 2.976, velocity: [0.447, 0.07, -0.892]}
      - {center: [28.338, 18.367, 10.287], radius: 2.424, velocity: [-0.362, -0.033, 0.932]}
      - {center: [21.264, 17.184, 36.385], radius: 2.234, velocity: [0.203, -0.034, -0.979]}
    oracle: {waypoints: [[15.724, 38.55, 19.925], [27.386, 8.316, 23.393]], planned_length: 32.5902, driven_length: 31.1421, optimal_time: 10.3807, step_limit: 63, oracle_steps: 49, min_clearance: 2.1163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9759, average_visibility: 6.8266, dispersion: 1.2121, characteristic_dimension: 8.0511, tortuosity: 1.0, trap_depth: 0.0, score: 0.2718}
  - name: crossing3d-hard-005
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 65
    start: {position: [36.259, 20.232, 39.334], heading: 2.609, pitch: 0.0}
    target: {center: [8.191, 35.53, 30.291], radius: 2.0}
    obstacles:
      - {center: [26.312, 21.661, 39.469], radius: 2.968, velocity: [0.525, 0.617, -0.586]}
      - {center: [28.63, 28.727, 29.777], radius: 2.717, velocity: [-0.453, -0.345, 0.822]}
      - {center: [23.811, 35.576, 36.14], radius: 2.42, velocity: [-0.405, -0.883, -0.236]}
      - {center: [23.712, 36.494, 26.937], radius: 2.755, velocity: [-0.521, -0.595, 0.612]}
      - {center: [10.656, 18.729, 25.205], radius: 2.116, velocity: [0.299, 0.829, 0.473]}
    oracle: {waypoints: [[36.259, 20.232, 39.334], [8.191, 35.53, 30.291]], planned_length: 33.2207, driven_length: 32.1509, optimal_time: 10.717, step_limit: 65, oracle_steps: 48, min_clearance: 2.0375, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8866, average_visibility: 6.817, dispersion: 1.0846, characteristic_dimension: 8.9608, tortuosity: 1.0, trap_depth: 0.0, score: 0.2583}
  - name: crossing3d-hard-006
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [10.257, 24.798, 16.105], heading: -0.37, pitch: 0.0}
    target: {center: [40.706, 21.735, 26.959], radius: 2.0}
    obstacles:
      - {center: [22.019, 23.602, 14.093], radius: 2.315, velocity: [-0.332, 0.036, 0.942]}
      - {center: [20.783, 21.833, 29.557], radius: 2.849, velocity: [0.346, 0.171, -0.923]}
      - {center: [31.129, 26.289, 10.819], radius: 2.583, velocity: [-0.347, -0.255, 0.903]}
      - {center: [31.887, 12.074, 15.823], radius: 2.816, velocity: [-0.12, 0.816, 0.566]}
      - {center: [32.395, 8.401, 22.154], radius: 2.694, velocity: [0.047, 0.988, 0.146]}
    oracle: {waypoints: [[10.257, 24.798, 16.105], [40.706, 21.735, 26.959]], planned_length: 32.4705, driven_length: 31.202, optimal_time: 10.4007, step_limit: 63, oracle_steps: 49, min_clearance: 2.0419, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9146, average_visibility: 6.7285, dispersion: 1.4656, characteristic_dimension: 6.8651, tortuosity: 1.0, trap_depth: 0.0, score: 0.2992}
  - name: crossing3d-hard-007
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 59
    start: {position: [19.028, 8.264, 13.568], heading: 1.626, pitch: 0.0}
    target: {center: [25.714, 38.822, 13.794], radius: 2.0}
    obstacles:
      - {center: [18.347, 18.726, 8.413], radius: 2.458, velocity: [0.473, -0.11, 0.874]}
      - {center: [20.135, 20.779, 5.439], radius: 2.953, velocity: [0.184, -0.048, 0.982]}
      - {center: [28.159, 23.07, 17.94], radius: 2.087, velocity: [-0.785, 0.176, -0.594]}
      - {center: [36.425, 25.956, 15.538], radius: 2.092, velocity: [-0.968, 0.213, -0.136]}
      - {center: [23.454, 31.297, 2.337], radius: 2.337, velocity: [0.036, -0.015, 0.999]}
    oracle: {waypoints: [[19.028, 8.264, 13.568], [25.714, 38.822, 13.794]], planned_length: 31.2817, driven_length: 29.4609, optimal_time: 9.8203, step_limit: 59, oracle_steps: 45, min_clearance: 2.0674, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.907, average_visibility: 6.7775, dispersion: 1.3543, characteristic_dimension: 9.0353, tortuosity: 1.0, trap_depth: 0.0, score: 0.2631}
  - name: crossing3d-hard-008
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 65
    start: {position: [10.838, 35.38, 14.109], heading: 0.019, pitch: 0.0}
    target: {center: [44.027, 34.444, 18.897], radius: 2.0}
    obstacles:
      - {center: [21.128, 36.325, 8.766], radius: 2.757, velocity: [-0.145, -0.176, 0.974]}
      - {center: [24.002, 34.777, 22.797], radius: 2.302, velocity: [0.144, 0.03, -0.989]}
      - {center: [29.574, 32.834, 7.392], radius: 2.852, velocity: [-0.133, 0.215, 0.967]}
      - {center: [33.304, 44.729, 8.617], radius: 2.549, velocity: [-0.115, -0.754, 0.646]}
      - {center: [34.443, 37.442, 32.568], radius: 2.286, velocity: [0.135, -0.184, -0.974]}
    oracle: {waypoints: [[10.838, 35.38, 14.109], [44.027, 34.444, 18.897]], planned_length: 33.5457, driven_length: 32.3417, optimal_time: 10.7806, step_limit: 65, oracle_steps: 48, min_clearance: 2.0758, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9187, average_visibility: 6.7623, dispersion: 1.6569, characteristic_dimension: 8.9784, tortuosity: 1.0, trap_depth: 0.0, score: 0.2702}
  - name: crossing3d-hard-009
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [36.617, 12.191, 28.572], heading: 2.625, pitch: 0.0}
    target: {center: [5.639, 23.869, 29.631], radius: 2.0}
    obstacles:
      - {center: [25.377, 11.608, 29.664], radius: 2.625, velocity: [0.343, 0.925, -0.166]}
      - {center: [21.628, 8.854, 31.052], radius: 2.305, velocity: [0.335, 0.911, -0.239]}
      - {center: [23.222, 26.958, 24.136], radius: 2.647, velocity: [-0.295, -0.825, 0.482]}
      - {center: [17.977, 26.063, 15.981], radius: 2.305, velocity: [-0.126, -0.416, 0.9]}
      - {center: [11.386, 17.817, 15.119], radius: 2.346, velocity: [0.116, 0.22, 0.969]}
    oracle: {waypoints: [[36.617, 12.191, 28.572], [5.639, 23.869, 29.631]], planned_length: 33.123, driven_length: 31.496, optimal_time: 10.4987, step_limit: 63, oracle_steps: 49, min_clearance: 2.1329, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9252, average_visibility: 6.7941, dispersion: 1.2786, characteristic_dimension: 9.0713, tortuosity: 1.0, trap_depth: 0.0, score: 0.26}
  - name: crossing3d-hard-010
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 68
    start: {position: [39.329, 7.957, 6.085], heading: 2.046, pitch: 0.0}
    target: {center: [17.606, 33.799, 15.664], radius: 2.0}
    obstacles:
      - {center: [35.089, 17.091, 12.102], radius: 2.884, velocity: [-0.627, -0.254, -0.737]}
      - {center: [27.043, 14.15, 18.869], radius: 2.173, velocity: [0.25, 0.514, -0.82]}
      - {center: [27.099, 17.153, 19.533], radius: 2.088, velocity: [0.113, 0.428, -0.897]}
      - {center: [34.121, 34.853, 9.245], radius: 2.905, velocity: [-0.696, -0.675, 0.244]}
      - {center: [13.303, 18.325, 20.053], radius: 2.896, velocity: [0.604, 0.669, -0.434]}
    oracle: {waypoints: [[39.329, 7.957, 6.085], [17.606, 33.799, 15.664]], planned_length: 35.0921, driven_length: 33.8837, optimal_time: 11.2946, step_limit: 68, oracle_steps: 49, min_clearance: 2.091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9456, average_visibility: 6.7859, dispersion: 1.2629, characteristic_dimension: 6.8193, tortuosity: 1.0, trap_depth: 0.0, score: 0.2934}
  - name: crossing3d-hard-011
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 62
    start: {position: [37.386, 8.43, 25.428], heading: 2.667, pitch: 0.0}
    target: {center: [7.857, 14.642, 15.072], radius: 2.0}
    obstacles:
      - {center: [27.051, 14.248, 26.142], radius: 2.826, velocity: [0.115, -0.672, -0.731]}
      - {center: [25.142, 14.308, 25.077], radius: 2.46, velocity: [0.116, -0.671, -0.732]}
      - {center: [18.222, 15.819, 30.722], radius: 2.136, velocity: [0.249, -0.331, -0.91]}
      - {center: [15.815, 15.421, 29.899], radius: 2.761, velocity: [0.269, -0.265, -0.926]}
      - {center: [17.06, 5.994, 5.749], radius: 2.425, velocity: [-0.183, 0.519, 0.835]}
    oracle: {waypoints: [[37.386, 8.43, 25.428], [7.857, 14.642, 15.072]], planned_length: 31.9029, driven_length: 30.626, optimal_time: 10.2087, step_limit: 62, oracle_steps: 47, min_clearance: 1.9982, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8509, average_visibility: 6.8383, dispersion: 0.8786, characteristic_dimension: 9.1217, tortuosity: 1.0, trap_depth: 0.0, score: 0.2521}
  - name: crossing3d-hard-012
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 61
    start: {position: [17.819, 34.484, 24.521], heading: -0.972, pitch: 0.0}
    target: {center: [44.198, 17.302, 27.701], radius: 2.0}
    obstacles:
      - {center: [25.443, 27.395, 22.857], radius: 2.711, velocity: [0.231, 0.508, 0.83]}
      - {center: [28.56, 26.154, 19.174], radius: 2.655, velocity: [0.007, 0.192, 0.981]}
      - {center: [28.431, 21.113, 30.729], radius: 2.306, velocity: [0.472, 0.606, -0.64]}
      - {center: [40.989, 31.059, 27.807], radius: 2.57, velocity: [-0.532, -0.839, -0.114]}
      - {center: [45.605, 34.19, 31.649], radius: 2.883, velocity: [-0.495, -0.815, -0.301]}
    oracle: {waypoints: [[17.819, 34.484, 24.521], [44.198, 17.302, 27.701]], planned_length: 31.6415, driven_length: 30.4867, optimal_time: 10.1622, step_limit: 61, oracle_steps: 49, min_clearance: 2.0465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9042, average_visibility: 6.7727, dispersion: 1.2656, characteristic_dimension: 9.0148, tortuosity: 1.0, trap_depth: 0.0, score: 0.2617}
  - name: crossing3d-hard-013
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [41.312, 9.893, 21.516], heading: 2.337, pitch: 0.0}
    target: {center: [10.251, 19.716, 23.474], radius: 2.0}
    obstacles:
      - {center: [33.689, 19.12, 25.235], radius: 2.696, velocity: [-0.297, -0.852, -0.431]}
      - {center: [29.442, 19.647, 27.324], radius: 2.596, velocity: [-0.266, -0.71, -0.653]}
      - {center: [21.961, 9.187, 19.489], radius: 2.4, velocity: [0.297, 0.852, 0.431]}
      - {center: [21.851, 18.007, 13.993], radius: 2.586, velocity: [-0.007, -0.216, 0.976]}
      - {center: [15.032, 12.499, 13.121], radius: 2.337, velocity: [0.195, 0.442, 0.875]}
    oracle: {waypoints: [[41.312, 9.893, 21.516], [10.251, 19.716, 23.474]], planned_length: 32.636, driven_length: 31.1083, optimal_time: 10.3694, step_limit: 63, oracle_steps: 46, min_clearance: 2.1249, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9566, average_visibility: 6.898, dispersion: 0.8485, characteristic_dimension: 9.247, tortuosity: 1.0, trap_depth: 0.0, score: 0.245}
  - name: crossing3d-hard-014
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 67
    start: {position: [12.465, 39.474, 43.922], heading: -1.125, pitch: 0.0}
    target: {center: [31.856, 12.817, 32.658], radius: 2.0}
    obstacles:
      - {center: [18.814, 34.107, 37.491], radius: 2.378, velocity: [-0.235, -0.518, 0.822]}
      - {center: [19.362, 31.778, 30.151], radius: 2.68, velocity: [0.102, -0.323, 0.941]}
      - {center: [27.247, 27.524, 43.207], radius: 2.016, velocity: [-0.691, -0.211, -0.691]}
      - {center: [15.841, 20.182, 29.823], radius: 2.848, velocity: [0.731, 0.266, 0.628]}
      - {center: [22.065, 10.302, 42.986], radius: 2.65, velocity: [0.469, 0.611, -0.638]}
    oracle: {waypoints: [[12.465, 39.474, 43.922], [31.856, 12.817, 32.658]], planned_length: 34.8351, driven_length: 33.0243, optimal_time: 11.0081, step_limit: 67, oracle_steps: 49, min_clearance: 2.1413, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8996, average_visibility: 6.8624, dispersion: 0.9504, characteristic_dimension: 9.1033, tortuosity: 1.0, trap_depth: 0.0, score: 0.2518}
  - name: crossing3d-hard-015
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [25.911, 13.715, 26.65], heading: 1.134, pitch: 0.0}
    target: {center: [34.191, 44.756, 19.825], radius: 2.0}
    obstacles:
      - {center: [30.624, 22.184, 26.096], radius: 2.083, velocity: [-0.858, 0.119, -0.5]}
      - {center: [27.02, 25.008, 18.05], radius: 2.588, velocity: [0.331, 0.118, 0.936]}
      - {center: [32.335, 27.965, 12.827], radius: 2.598, velocity: [-0.179, 0.256, 0.95]}
      - {center: [23.318, 34.748, 11.349], radius: 2.437, velocity: [0.612, 0.011, 0.791]}
      - {center: [39.382, 32.444, 12.1], radius: 2.844, velocity: [-0.58, 0.32, 0.749]}
    oracle: {waypoints: [[25.911, 13.715, 26.65], [34.191, 44.756, 19.825]], planned_length: 32.8433, driven_length: 31.2887, optimal_time: 10.4296, step_limit: 63, oracle_steps: 46, min_clearance: 2.0963, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.969, average_visibility: 6.7658, dispersion: 1.4837, characteristic_dimension: 9.2387, tortuosity: 1.0, trap_depth: 0.0, score: 0.2611}
  - name: crossing3d-hard-016
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 66
    start: {position: [42.951, 34.762, 43.501], heading: 2.694, pitch: 0.0}
    target: {center: [9.601, 39.292, 37.206], radius: 2.0}
    obstacles:
      - {center: [31.793, 36.788, 46.194], radius: 2.504, velocity: [0.167, -0.13, -0.977]}
      - {center: [29.22, 39.024, 47.263], radius: 2.737, velocity: [0.14, -0.284, -0.948]}
      - {center: [24.518, 37.969, 47.297], radius: 2.703, velocity: [0.168, -0.12, -0.978]}
      - {center: [22.975, 45.999, 43.036], radius: 2.561, velocity: [-0.055, -0.926, -0.373]}
      - {center: [20.236, 37.844, 26.993], radius: 2.084, velocity: [-0.182, 0.025, 0.983]}
    oracle: {waypoints: [[42.951, 34.762, 43.501], [9.601, 39.292, 37.206]], planned_length: 34.2399, driven_length: 32.8012, optimal_time: 10.9337, step_limit: 66, oracle_steps: 44, min_clearance: 2.0053, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9312, average_visibility: 6.7941, dispersion: 1.2077, characteristic_dimension: 8.9939, tortuosity: 1.0, trap_depth: 0.0, score: 0.2595}
  - name: crossing3d-hard-017
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 58
    start: {position: [15.092, 24.522, 33.682], heading: -0.432, pitch: 0.0}
    target: {center: [44.419, 17.281, 32.13], radius: 2.0}
    obstacles:
      - {center: [24.512, 23.67, 25.363], radius: 2.06, velocity: [0.006, -0.187, 0.982]}
      - {center: [26.03, 15.71, 29.131], radius: 2.86, velocity: [0.228, 0.805, 0.548]}
      - {center: [28.639, 15.202, 25.5], radius: 2.374, velocity: [0.187, 0.59, 0.785]}
      - {center: [35.71, 22.345, 44.922], radius: 2.554, velocity: [-0.102, -0.206, -0.973]}
      - {center: [38.482, 28.159, 23.918], radius: 2.124, velocity: [-0.14, -0.714, 0.686]}
    oracle: {waypoints: [[15.092, 24.522, 33.682], [44.419, 17.281, 32.13]], planned_length: 30.2475, driven_length: 28.5312, optimal_time: 9.5104, step_limit: 58, oracle_steps: 44, min_clearance: 2.0134, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9162, average_visibility: 6.7848, dispersion: 1.3989, characteristic_dimension: 8.3547, tortuosity: 1.0, trap_depth: 0.0, score: 0.2739}
  - name: crossing3d-hard-018
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 65
    start: {position: [37.228, 5.588, 12.72], heading: 1.271, pitch: 0.0}
    target: {center: [34.398, 38.123, 22.57], radius: 2.0}
    obstacles:
      - {center: [38.591, 14.375, 18.587], radius: 2.53, velocity: [-0.58, 0.189, -0.792]}
      - {center: [39.257, 17.096, 25.268], radius: 2.891, velocity: [-0.348, 0.244, -0.905]}
      - {center: [28.348, 21.988, 21.44], radius: 2.655, velocity: [0.895, 0.199, -0.399]}
      - {center: [44.32, 23.515, 29.857], radius: 2.413, velocity: [-0.62, 0.177, -0.764]}
      - {center: [24.686, 33.484, 6.886], radius: 2.894, velocity: [0.604, -0.182, 0.776]}
    oracle: {waypoints: [[37.228, 5.588, 12.72], [34.398, 38.123, 22.57]], planned_length: 34.111, driven_length: 32.451, optimal_time: 10.817, step_limit: 65, oracle_steps: 52, min_clearance: 2.1473, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0021, average_visibility: 6.8221, dispersion: 1.2512, characteristic_dimension: 7.7486, tortuosity: 1.0, trap_depth: 0.0, score: 0.2765}
  - name: crossing3d-hard-019
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 64
    start: {position: [13.244, 13.338, 23.077], heading: 0.326, pitch: 0.0}
    target: {center: [39.878, 31.691, 16.037], radius: 2.0}
    obstacles:
      - {center: [24.526, 12.973, 20.64], radius: 2.993, velocity: [-0.554, 0.83, 0.065]}
      - {center: [19.976, 25.464, 14.427], radius: 2.142, velocity: [0.533, -0.517, 0.67]}
      - {center: [22.192, 26.977, 15.329], radius: 2.077, velocity: [0.564, -0.602, 0.565]}
      - {center: [36.826, 17.204, 26.565], radius: 2.493, velocity: [-0.554, 0.573, -0.603]}
      - {center: [29.276, 29.325, 6.217], radius: 2.082, velocity: [0.351, -0.156, 0.923]}
    oracle: {waypoints: [[13.244, 13.338, 23.077], [39.878, 31.691, 16.037]], planned_length: 33.1023, driven_length: 31.9322, optimal_time: 10.6441, step_limit: 64, oracle_steps: 48, min_clearance: 2.0696, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9319, average_visibility: 6.8483, dispersion: 0.8209, characteristic_dimension: 8.9474, tortuosity: 1.0, trap_depth: 0.0, score: 0.2508}
  - name: crossing3d-hard-020
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 67
    start: {position: [38.096, 8.54, 11.329], heading: 2.113, pitch: 0.0}
    target: {center: [20.289, 36.859, 19.832], radius: 2.0}
    obstacles:
      - {center: [32.209, 17.038, 8.449], radius: 2.36, velocity: [0.203, -0.162, 0.966]}
      - {center: [33.826, 21.516, 19.464], radius: 2.241, velocity: [-0.598, -0.139, -0.789]}
      - {center: [33.565, 25.343, 21.5], radius: 2.218, velocity: [-0.66, -0.197, -0.725]}
      - {center: [18.598, 20.704, 23.111], radius: 2.62, velocity: [0.646, 0.561, -0.517]}
      - {center: [15.296, 22.164, 26.788], radius: 2.033, velocity: [0.595, 0.55, -0.586]}
    oracle: {waypoints: [[38.096, 8.54, 11.329], [20.289, 36.859, 19.832]], planned_length: 34.516, driven_length: 33.1656, optimal_time: 11.0552, step_limit: 67, oracle_steps: 46, min_clearance: 1.991, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8497, average_visibility: 6.8202, dispersion: 1.0667, characteristic_dimension: 8.8852, tortuosity: 1.0, trap_depth: 0.0, score: 0.2601}
  - name: crossing3d-hard-021
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 60
    start: {position: [37.627, 12.324, 20.917], heading: 2.477, pitch: 0.0}
    target: {center: [11.099, 28.126, 26.005], radius: 2.0}
    obstacles:
      - {center: [28.0, 14.286, 22.109], radius: 2.083, velocity: [0.523, 0.846, 0.101]}
      - {center: [22.0, 11.702, 18.996], radius: 2.167, velocity: [0.522, 0.741, 0.421]}
      - {center: [19.791, 13.72, 23.38], radius: 2.011, velocity: [0.515, 0.857, 0.022]}
      - {center: [15.621, 16.035, 15.075], radius: 2.071, velocity: [0.443, 0.506, 0.74]}
      - {center: [23.653, 36.842, 17.838], radius: 2.787, velocity: [-0.394, -0.804, 0.445]}
    oracle: {waypoints: [[37.627, 12.324, 20.917], [11.099, 28.126, 26.005]], planned_length: 31.2942, driven_length: 29.5791, optimal_time: 9.8597, step_limit: 60, oracle_steps: 48, min_clearance: 2.1433, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0045, average_visibility: 6.8336, dispersion: 1.1496, characteristic_dimension: 9.0204, tortuosity: 1.0, trap_depth: 0.0, score: 0.2547}
  - name: crossing3d-hard-022
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 59
    start: {position: [21.48, 22.113, 21.274], heading: 0.799, pitch: 0.0}
    target: {center: [41.933, 42.935, 30.479], radius: 2.0}
    obstacles:
      - {center: [30.35, 26.282, 22.892], radius: 2.536, velocity: [-0.743, 0.587, 0.322]}
      - {center: [36.68, 24.959, 26.889], radius: 2.05, velocity: [-0.667, 0.727, -0.164]}
      - {center: [26.881, 34.861, 37.232], radius: 2.249, velocity: [0.484, -0.091, -0.87]}
      - {center: [44.004, 27.692, 23.872], radius: 2.804, velocity: [-0.744, 0.615, 0.262]}
      - {center: [47.337, 27.426, 30.347], radius: 2.076, velocity: [-0.677, 0.724, -0.132]}
    oracle: {waypoints: [[21.48, 22.113, 21.274], [41.933, 42.935, 30.479]], planned_length: 30.6041, driven_length: 29.2985, optimal_time: 9.7662, step_limit: 59, oracle_steps: 47, min_clearance: 2.1574, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0487, average_visibility: 6.7656, dispersion: 1.2903, characteristic_dimension: 9.0909, tortuosity: 1.0, trap_depth: 0.0, score: 0.2569}
  - name: crossing3d-hard-023
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 59
    start: {position: [35.408, 6.386, 33.608], heading: 3.047, pitch: 0.0}
    target: {center: [5.335, 10.451, 39.782], radius: 2.0}
    obstacles:
      - {center: [26.287, 5.555, 35.294], radius: 2.577, velocity: [0.146, 0.987, 0.061]}
      - {center: [23.725, 9.967, 40.262], radius: 2.638, velocity: [-0.236, -0.406, -0.883]}
      - {center: [21.559, 13.033, 42.161], radius: 2.341, velocity: [-0.237, -0.628, -0.741]}
      - {center: [17.084, 20.792, 35.289], radius: 2.492, velocity: [-0.093, -0.977, 0.192]}
      - {center: [15.263, 12.029, 47.513], radius: 2.487, velocity: [-0.218, -0.15, -0.964]}
    oracle: {waypoints: [[35.408, 6.386, 33.608], [5.335, 10.451, 39.782]], planned_length: 30.9682, driven_length: 29.4046, optimal_time: 9.8015, step_limit: 59, oracle_steps: 44, min_clearance: 2.1154, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.944, average_visibility: 6.7367, dispersion: 1.824, characteristic_dimension: 9.0575, tortuosity: 1.0, trap_depth: 0.0, score: 0.2724}
  - name: crossing3d-hard-024
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 64
    start: {position: [31.617, 16.926, 36.831], heading: 2.003, pitch: 0.0}
    target: {center: [13.563, 44.943, 33.892], radius: 2.0}
    obstacles:
      - {center: [19.76, 21.756, 38.39], radius: 2.429, velocity: [0.812, 0.49, -0.318]}
      - {center: [30.272, 32.106, 40.953], radius: 2.136, velocity: [-0.645, -0.478, -0.596]}
      - {center: [13.34, 27.384, 36.156], radius: 2.358, velocity: [0.841, 0.532, -0.099]}
      - {center: [12.174, 30.149, 25.967], radius: 2.682, velocity: [0.57, 0.44, 0.694]}
      - {center: [22.705, 43.452, 46.582], radius: 2.294, velocity: [-0.374, -0.332, -0.866]}
    oracle: {waypoints: [[31.617, 16.926, 36.831], [13.563, 44.943, 33.892]], planned_length: 33.4595, driven_length: 31.7221, optimal_time: 10.574, step_limit: 64, oracle_steps: 47, min_clearance: 2.1001, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9764, average_visibility: 6.8298, dispersion: 1.2346, characteristic_dimension: 8.4499, tortuosity: 1.0, trap_depth: 0.0, score: 0.2661}
  - name: crossing3d-hard-025
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 67
    start: {position: [12.51, 44.862, 15.142], heading: -1.384, pitch: 0.0}
    target: {center: [25.632, 13.702, 8.47], radius: 2.0}
    obstacles:
      - {center: [15.305, 33.14, 16.47], radius: 2.299, velocity: [0.377, 0.343, -0.861]}
      - {center: [13.244, 32.205, 7.525], radius: 2.076, velocity: [0.643, 0.108, 0.758]}
      - {center: [29.02, 32.288, 17.929], radius: 2.682, velocity: [-0.828, -0.241, -0.506]}
      - {center: [14.897, 24.916, 3.455], radius: 2.657, velocity: [0.598, 0.081, 0.797]}
      - {center: [29.486, 25.466, 2.923], radius: 2.923, velocity: [-0.41, -0.353, 0.841]}
    oracle: {waypoints: [[12.51, 44.862, 15.142], [25.632, 13.702, 8.47]], planned_length: 34.4623, driven_length: 33.1312, optimal_time: 11.0437, step_limit: 67, oracle_steps: 51, min_clearance: 2.1542, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0478, average_visibility: 6.9116, dispersion: 0.6715, characteristic_dimension: 9.2911, tortuosity: 1.0, trap_depth: 0.0, score: 0.2375}
  - name: crossing3d-hard-026
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 60
    start: {position: [12.117, 39.116, 12.952], heading: -1.334, pitch: 0.0}
    target: {center: [23.794, 11.528, 6.196], radius: 2.0}
    obstacles:
      - {center: [19.169, 31.488, 15.024], radius: 2.859, velocity: [-0.659, -0.097, -0.745]}
      - {center: [10.438, 23.241, 14.157], radius: 2.552, velocity: [0.766, 0.439, -0.47]}
      - {center: [24.025, 24.986, 17.301], radius: 2.336, velocity: [-0.585, -0.049, -0.81]}
      - {center: [8.407, 17.541, 7.812], radius: 2.715, velocity: [0.925, 0.372, 0.079]}
      - {center: [16.362, 14.606, 17.414], radius: 2.593, velocity: [0.39, 0.371, -0.843]}
    oracle: {waypoints: [[12.117, 39.116, 12.952], [23.794, 11.528, 6.196]], planned_length: 30.7098, driven_length: 29.6343, optimal_time: 9.8781, step_limit: 60, oracle_steps: 45, min_clearance: 2.0999, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9364, average_visibility: 6.7527, dispersion: 1.4839, characteristic_dimension: 8.9486, tortuosity: 1.0, trap_depth: 0.0, score: 0.2668}
  - name: crossing3d-hard-027
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 58
    start: {position: [12.173, 38.334, 12.248], heading: -0.795, pitch: 0.0}
    target: {center: [30.794, 14.862, 18.847], radius: 2.0}
    obstacles:
      - {center: [23.928, 35.307, 14.936], radius: 2.06, velocity: [-0.771, -0.632, -0.072]}
      - {center: [16.49, 24.281, 9.081], radius: 2.278, velocity: [0.42, 0.538, 0.731]}
      - {center: [28.913, 29.736, 10.747], radius: 2.018, velocity: [-0.727, -0.425, 0.54]}
      - {center: [17.76, 19.356, 25.436], radius: 2.398, velocity: [0.603, 0.267, -0.751]}
      - {center: [31.449, 22.535, 3.612], radius: 2.543, velocity: [-0.407, -0.067, 0.911]}
    oracle: {waypoints: [[12.173, 38.334, 12.248], [30.794, 14.862, 18.847]], planned_length: 30.6794, driven_length: 28.8765, optimal_time: 9.6255, step_limit: 58, oracle_steps: 47, min_clearance: 2.181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0063, average_visibility: 6.8352, dispersion: 0.914, characteristic_dimension: 9.0122, tortuosity: 1.0, trap_depth: 0.0, score: 0.2499}
  - name: crossing3d-hard-028
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 64
    start: {position: [22.828, 39.05, 30.717], heading: -1.922, pitch: 0.0}
    target: {center: [24.205, 6.074, 31.7], radius: 2.0}
    obstacles:
      - {center: [23.414, 28.489, 38.446], radius: 2.556, velocity: [-0.018, -0.031, -0.999]}
      - {center: [19.413, 26.384, 30.254], radius: 2.185, velocity: [0.977, 0.047, 0.207]}
      - {center: [22.483, 21.931, 20.838], radius: 2.887, velocity: [0.1, 0.034, 0.994]}
      - {center: [20.575, 17.559, 39.945], radius: 2.13, velocity: [0.345, -0.014, -0.939]}
      - {center: [40.563, 13.541, 36.095], radius: 2.903, velocity: [-0.963, -0.048, -0.266]}
    oracle: {waypoints: [[22.828, 39.05, 30.717], [24.205, 6.074, 31.7]], planned_length: 33.0194, driven_length: 31.6911, optimal_time: 10.5637, step_limit: 64, oracle_steps: 51, min_clearance: 2.0983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9047, average_visibility: 6.7337, dispersion: 1.398, characteristic_dimension: 7.3006, tortuosity: 1.0, trap_depth: 0.0, score: 0.2914}
  - name: crossing3d-hard-029
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 62
    start: {position: [25.977, 7.451, 11.96], heading: 2.222, pitch: 0.0}
    target: {center: [19.15, 39.226, 10.004], radius: 2.0}
    obstacles:
      - {center: [17.325, 15.986, 11.811], radius: 2.92, velocity: [0.976, 0.206, -0.069]}
      - {center: [19.365, 19.688, 15.994], radius: 2.791, velocity: [0.624, 0.086, -0.777]}
      - {center: [24.67, 26.178, 22.655], radius: 2.233, velocity: [-0.203, -0.103, -0.974]}
      - {center: [15.996, 26.922, 22.328], radius: 2.444, velocity: [0.44, 0.039, -0.897]}
      - {center: [32.408, 33.609, 9.857], radius: 2.378, velocity: [-0.977, -0.207, 0.055]}
    oracle: {waypoints: [[25.977, 7.451, 11.96], [19.15, 39.226, 10.004]], planned_length: 32.5589, driven_length: 30.9741, optimal_time: 10.3247, step_limit: 62, oracle_steps: 47, min_clearance: 2.1508, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9655, average_visibility: 6.7756, dispersion: 1.3232, characteristic_dimension: 9.0902, tortuosity: 1.0, trap_depth: 0.0, score: 0.2599}
  - name: crossing3d-hard-030
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [44.211, 8.113, 37.243], heading: 3.018, pitch: 0.0}
    target: {center: [17.172, 26.234, 37.367], radius: 2.0}
    obstacles:
      - {center: [37.258, 17.476, 33.442], radius: 2.358, velocity: [-0.395, -0.594, 0.701]}
      - {center: [27.694, 9.197, 43.682], radius: 2.343, velocity: [0.439, 0.66, -0.61]}
      - {center: [26.766, 11.607, 35.798], radius: 2.222, velocity: [0.544, 0.811, 0.216]}
      - {center: [31.293, 27.132, 45.308], radius: 2.852, velocity: [-0.41, -0.608, -0.68]}
      - {center: [23.468, 21.748, 47.77], radius: 2.23, velocity: [0.007, 0.017, -1.0]}
    oracle: {waypoints: [[44.211, 8.113, 37.243], [17.172, 26.234, 37.367]], planned_length: 32.5499, driven_length: 31.3359, optimal_time: 10.4453, step_limit: 63, oracle_steps: 48, min_clearance: 2.1886, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0295, average_visibility: 6.9154, dispersion: 0.6111, characteristic_dimension: 9.1141, tortuosity: 1.0, trap_depth: 0.0, score: 0.2394}
  - name: crossing3d-hard-031
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 69
    start: {position: [43.165, 24.179, 25.594], heading: 3.139, pitch: 0.0}
    target: {center: [9.506, 34.601, 24.645], radius: 2.0}
    obstacles:
      - {center: [35.576, 33.218, 25.843], radius: 2.193, velocity: [-0.293, -0.953, -0.08]}
      - {center: [27.484, 22.366, 29.038], radius: 2.253, velocity: [0.267, 0.814, -0.515]}
      - {center: [28.093, 33.919, 15.063], radius: 2.18, velocity: [-0.152, -0.407, 0.901]}
      - {center: [24.219, 40.341, 34.641], radius: 2.356, velocity: [-0.193, -0.687, -0.7]}
      - {center: [21.5, 44.842, 34.567], radius: 2.178, velocity: [-0.224, -0.777, -0.588]}
    oracle: {waypoints: [[43.165, 24.179, 25.594], [9.506, 34.601, 24.645]], planned_length: 35.2484, driven_length: 34.0502, optimal_time: 11.3501, step_limit: 69, oracle_steps: 50, min_clearance: 2.1107, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8951, average_visibility: 6.7981, dispersion: 1.3239, characteristic_dimension: 9.0979, tortuosity: 1.0, trap_depth: 0.0, score: 0.2614}
  - name: crossing3d-hard-032
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 58
    start: {position: [6.618, 9.512, 34.794], heading: 1.028, pitch: 0.0}
    target: {center: [17.363, 37.043, 27.862], radius: 2.0}
    obstacles:
      - {center: [9.916, 21.444, 40.348], radius: 2.044, velocity: [0.06, -0.266, -0.962]}
      - {center: [13.542, 21.605, 37.646], radius: 2.414, velocity: [-0.384, -0.082, -0.92]}
      - {center: [6.863, 24.947, 27.625], radius: 2.164, velocity: [0.816, -0.18, 0.549]}
      - {center: [2.818, 31.759, 35.864], radius: 2.68, velocity: [0.808, -0.42, -0.414]}
      - {center: [6.367, 32.399, 23.984], radius: 2.984, velocity: [0.822, -0.185, 0.538]}
    oracle: {waypoints: [[6.618, 9.512, 34.794], [17.363, 37.043, 27.862]], planned_length: 30.3556, driven_length: 28.9162, optimal_time: 9.6387, step_limit: 58, oracle_steps: 47, min_clearance: 1.9793, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8014, average_visibility: 6.8749, dispersion: 0.878, characteristic_dimension: 8.9969, tortuosity: 1.0, trap_depth: 0.0, score: 0.2546}
  - name: crossing3d-hard-033
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 60
    start: {position: [20.858, 32.677, 24.389], heading: -2.0, pitch: 0.0}
    target: {center: [6.427, 6.888, 15.961], radius: 2.0}
    obstacles:
      - {center: [20.095, 24.418, 17.716], radius: 2.993, velocity: [-0.641, 0.11, 0.76]}
      - {center: [17.407, 22.358, 14.122], radius: 2.155, velocity: [-0.373, -0.093, 0.923]}
      - {center: [10.8, 17.607, 27.297], radius: 2.098, velocity: [0.289, 0.148, -0.946]}
      - {center: [12.408, 18.866, 11.392], radius: 2.089, velocity: [-0.066, -0.277, 0.959]}
      - {center: [17.084, 6.819, 23.185], radius: 2.506, velocity: [-0.682, 0.542, -0.491]}
    oracle: {waypoints: [[20.858, 32.677, 24.389], [6.427, 6.888, 15.961]], planned_length: 30.7304, driven_length: 29.6452, optimal_time: 9.8817, step_limit: 60, oracle_steps: 43, min_clearance: 2.1335, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9943, average_visibility: 6.8864, dispersion: 0.9516, characteristic_dimension: 9.1565, tortuosity: 1.0, trap_depth: 0.0, score: 0.2476}
  - name: crossing3d-hard-034
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 66
    start: {position: [13.796, 40.066, 30.316], heading: -1.406, pitch: 0.0}
    target: {center: [34.784, 13.262, 33.487], radius: 2.0}
    obstacles:
      - {center: [14.92, 29.783, 31.339], radius: 2.427, velocity: [0.789, 0.613, -0.037]}
      - {center: [26.163, 29.61, 21.372], radius: 2.496, velocity: [-0.293, -0.117, 0.949]}
      - {center: [18.289, 20.909, 27.669], radius: 2.678, velocity: [0.673, 0.581, 0.458]}
      - {center: [16.519, 12.75, 31.954], radius: 2.131, velocity: [0.785, 0.619, 0.035]}
      - {center: [25.85, 19.397, 47.883], radius: 2.117, velocity: [0.21, 0.049, -0.977]}
    oracle: {waypoints: [[13.796, 40.066, 30.316], [34.784, 13.262, 33.487]], planned_length: 34.1907, driven_length: 32.7047, optimal_time: 10.9016, step_limit: 66, oracle_steps: 50, min_clearance: 2.1939, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0335, average_visibility: 6.7884, dispersion: 1.2222, characteristic_dimension: 9.0802, tortuosity: 1.0, trap_depth: 0.0, score: 0.2555}
  - name: crossing3d-hard-035
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 66
    start: {position: [41.832, 42.856, 25.816], heading: -1.781, pitch: 0.0}
    target: {center: [32.309, 12.296, 36.643], radius: 2.0}
    obstacles:
      - {center: [41.253, 35.859, 34.177], radius: 2.259, velocity: [-0.338, -0.219, -0.915]}
      - {center: [36.701, 27.818, 24.151], radius: 2.816, velocity: [0.156, 0.286, 0.945]}
      - {center: [47.937, 23.05, 32.386], radius: 2.063, velocity: [-0.959, 0.277, -0.061]}
      - {center: [27.661, 24.032, 24.918], radius: 2.331, velocity: [0.741, 0.007, 0.671]}
      - {center: [31.192, 15.917, 21.969], radius: 2.197, velocity: [0.251, 0.253, 0.934]}
    oracle: {waypoints: [[41.832, 42.856, 25.816], [32.309, 12.296, 36.643]], planned_length: 33.7909, driven_length: 32.6294, optimal_time: 10.8765, step_limit: 66, oracle_steps: 47, min_clearance: 2.0746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9473, average_visibility: 6.8178, dispersion: 1.3869, characteristic_dimension: 8.959, tortuosity: 1.0, trap_depth: 0.0, score: 0.2627}
  - name: crossing3d-hard-036
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 59
    start: {position: [25.523, 40.303, 22.26], heading: -1.186, pitch: 0.0}
    target: {center: [33.688, 13.036, 12.427], radius: 2.0}
    obstacles:
      - {center: [24.713, 28.605, 23.421], radius: 2.973, velocity: [0.564, 0.424, -0.709]}
      - {center: [24.85, 27.676, 19.187], radius: 2.482, velocity: [0.913, 0.35, -0.212]}
      - {center: [35.363, 29.375, 12.275], radius: 2.832, velocity: [-0.685, -0.42, 0.595]}
      - {center: [25.244, 19.353, 22.786], radius: 2.75, velocity: [0.568, 0.424, -0.705]}
      - {center: [39.357, 24.006, 11.95], radius: 2.783, velocity: [-0.858, -0.381, 0.344]}
    oracle: {waypoints: [[25.523, 40.303, 22.26], [33.688, 13.036, 12.427]], planned_length: 30.1139, driven_length: 29.1152, optimal_time: 9.7051, step_limit: 59, oracle_steps: 43, min_clearance: 2.0725, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9826, average_visibility: 6.8811, dispersion: 0.9727, characteristic_dimension: 8.313, tortuosity: 1.0, trap_depth: 0.0, score: 0.2613}
  - name: crossing3d-hard-037
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 62
    start: {position: [36.345, 39.578, 31.023], heading: -1.13, pitch: 0.0}
    target: {center: [43.757, 9.193, 24.391], radius: 2.0}
    obstacles:
      - {center: [32.018, 29.043, 32.703], radius: 2.093, velocity: [0.835, 0.304, -0.458]}
      - {center: [33.168, 26.131, 27.782], radius: 2.214, velocity: [0.972, 0.216, 0.096]}
      - {center: [34.93, 23.366, 16.841], radius: 2.761, velocity: [0.471, -0.077, 0.879]}
      - {center: [47.772, 22.99, 25.696], radius: 2.228, velocity: [-0.957, -0.261, 0.127]}
      - {center: [34.956, 12.899, 33.533], radius: 2.046, velocity: [0.648, 0.31, -0.696]}
    oracle: {waypoints: [[36.345, 39.578, 31.023], [43.757, 9.193, 24.391]], planned_length: 31.9714, driven_length: 30.6896, optimal_time: 10.2299, step_limit: 62, oracle_steps: 47, min_clearance: 2.09, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8356, average_visibility: 6.871, dispersion: 1.1576, characteristic_dimension: 9.1065, tortuosity: 1.0, trap_depth: 0.0, score: 0.2578}
  - name: crossing3d-hard-038
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 70
    start: {position: [17.307, 7.822, 22.904], heading: 0.968, pitch: 0.0}
    target: {center: [41.81, 34.15, 23.72], radius: 2.0}
    obstacles:
      - {center: [21.255, 17.121, 22.406], radius: 2.955, velocity: [0.714, -0.67, 0.203]}
      - {center: [30.791, 17.242, 16.562], radius: 2.624, velocity: [-0.349, 0.297, 0.889]}
      - {center: [30.716, 21.623, 32.358], radius: 2.167, velocity: [-0.018, 0.048, -0.999]}
      - {center: [24.527, 31.964, 30.525], radius: 2.796, velocity: [0.626, -0.566, -0.537]}
      - {center: [31.993, 30.021, 39.886], radius: 2.672, velocity: [0.204, -0.16, -0.966]}
    oracle: {waypoints: [[17.307, 7.822, 22.904], [41.81, 34.15, 23.72]], planned_length: 35.9754, driven_length: 34.9038, optimal_time: 11.6346, step_limit: 70, oracle_steps: 53, min_clearance: 2.1378, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0252, average_visibility: 6.7819, dispersion: 1.2322, characteristic_dimension: 9.0943, tortuosity: 1.0, trap_depth: 0.0, score: 0.2559}
  - name: crossing3d-hard-039
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 67
    start: {position: [41.27, 14.542, 29.37], heading: 3.027, pitch: 0.0}
    target: {center: [11.928, 30.689, 35.748], radius: 2.0}
    obstacles:
      - {center: [30.635, 16.865, 23.746], radius: 2.001, velocity: [0.336, 0.251, 0.908]}
      - {center: [32.844, 22.835, 40.978], radius: 2.597, velocity: [-0.312, -0.201, -0.929]}
      - {center: [28.723, 26.306, 38.571], radius: 2.197, velocity: [-0.415, -0.438, -0.798]}
      - {center: [24.478, 22.872, 41.957], radius: 2.974, velocity: [-0.12, 0.168, -0.978]}
      - {center: [25.223, 36.921, 31.676], radius: 2.736, velocity: [-0.44, -0.877, 0.193]}
    oracle: {waypoints: [[41.27, 14.542, 29.37], [11.928, 30.689, 35.748]], planned_length: 34.0934, driven_length: 33.2161, optimal_time: 11.072, step_limit: 67, oracle_steps: 50, min_clearance: 2.0993, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9423, average_visibility: 6.8798, dispersion: 0.8019, characteristic_dimension: 6.1572, tortuosity: 1.0, trap_depth: 0.0, score: 0.2917}
  - name: crossing3d-hard-040
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 61
    start: {position: [40.497, 11.65, 43.808], heading: 1.826, pitch: 0.0}
    target: {center: [38.071, 43.535, 44.588], radius: 2.0}
    obstacles:
      - {center: [36.044, 22.003, 42.436], radius: 2.852, velocity: [0.911, 0.059, 0.408]}
      - {center: [31.797, 23.937, 39.651], radius: 2.515, velocity: [0.864, 0.054, 0.5]}
      - {center: [33.849, 28.662, 47.768], radius: 2.232, velocity: [0.777, 0.074, -0.625]}
      - {center: [38.158, 32.161, 47.167], radius: 2.833, velocity: [0.08, 0.03, -0.996]}
      - {center: [39.023, 37.256, 33.053], radius: 2.52, velocity: [-0.04, -0.027, 0.999]}
    oracle: {waypoints: [[40.497, 11.65, 43.808], [38.071, 43.535, 44.588]], planned_length: 31.9867, driven_length: 30.4926, optimal_time: 10.1642, step_limit: 61, oracle_steps: 51, min_clearance: 2.0985, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9945, average_visibility: 6.6678, dispersion: 2.5685, characteristic_dimension: 8.0146, tortuosity: 1.0, trap_depth: 0.0, score: 0.3038}
  - name: crossing3d-hard-041
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [26.234, 39.575, 39.398], heading: -1.372, pitch: 0.0}
    target: {center: [34.244, 9.649, 30.447], radius: 2.0}
    obstacles:
      - {center: [29.455, 33.186, 28.918], radius: 2.01, velocity: [-0.1, -0.31, 0.946]}
      - {center: [27.888, 28.457, 27.91], radius: 2.89, velocity: [0.224, -0.224, 0.948]}
      - {center: [30.309, 20.985, 41.796], radius: 2.155, velocity: [0.039, 0.296, -0.954]}
      - {center: [27.523, 21.362, 23.861], radius: 2.469, velocity: [0.385, -0.168, 0.907]}
      - {center: [41.032, 21.348, 23.266], radius: 2.219, velocity: [-0.634, -0.372, 0.678]}
    oracle: {waypoints: [[26.234, 39.575, 39.398], [34.244, 9.649, 30.447]], planned_length: 32.2466, driven_length: 31.4508, optimal_time: 10.4836, step_limit: 63, oracle_steps: 48, min_clearance: 2.4266, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3107, average_visibility: 6.9095, dispersion: 0.841, characteristic_dimension: 9.3166, tortuosity: 1.0, trap_depth: 0.0, score: 0.2327}
  - name: crossing3d-hard-042
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 66
    start: {position: [10.815, 9.952, 8.347], heading: 0.583, pitch: 0.0}
    target: {center: [44.155, 19.191, 7.267], radius: 2.0}
    obstacles:
      - {center: [21.086, 13.91, 5.044], radius: 2.099, velocity: [0.119, -0.32, 0.94]}
      - {center: [22.121, 18.259, 14.07], radius: 2.461, velocity: [0.145, -0.615, -0.775]}
      - {center: [25.658, 20.515, 4.462], radius: 2.317, velocity: [0.249, -0.844, 0.474]}
      - {center: [32.681, 13.333, 2.002], radius: 2.002, velocity: [-0.033, 0.233, 0.972]}
      - {center: [41.376, 4.68, 17.574], radius: 2.136, velocity: [-0.231, 0.761, -0.606]}
    oracle: {waypoints: [[10.815, 9.952, 8.347], [44.155, 19.191, 7.267]], planned_length: 34.6133, driven_length: 32.9383, optimal_time: 10.9794, step_limit: 66, oracle_steps: 48, min_clearance: 2.0887, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9013, average_visibility: 6.9006, dispersion: 0.6905, characteristic_dimension: 9.1325, tortuosity: 1.0, trap_depth: 0.0, score: 0.245}
  - name: crossing3d-hard-043
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 57
    start: {position: [15.673, 30.937, 31.559], heading: -0.179, pitch: 0.0}
    target: {center: [40.311, 13.911, 27.938], radius: 2.0}
    obstacles:
      - {center: [26.426, 28.244, 30.826], radius: 2.657, velocity: [-0.577, -0.807, -0.131]}
      - {center: [22.291, 19.71, 29.307], radius: 2.231, velocity: [0.577, 0.804, 0.146]}
      - {center: [28.099, 24.018, 21.768], radius: 2.31, velocity: [0.001, -0.206, 0.979]}
      - {center: [38.673, 30.962, 27.29], radius: 2.508, velocity: [-0.548, -0.824, 0.148]}
      - {center: [28.437, 12.988, 20.255], radius: 2.394, velocity: [0.445, 0.485, 0.753]}
    oracle: {waypoints: [[15.673, 30.937, 31.559], [40.311, 13.911, 27.938]], planned_length: 30.1667, driven_length: 28.4556, optimal_time: 9.4852, step_limit: 57, oracle_steps: 46, min_clearance: 2.0497, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9186, average_visibility: 6.7434, dispersion: 1.1639, characteristic_dimension: 5.7004, tortuosity: 1.0, trap_depth: 0.0, score: 0.3101}
  - name: crossing3d-hard-044
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 65
    start: {position: [24.771, 37.605, 25.372], heading: -1.321, pitch: 0.0}
    target: {center: [38.795, 7.169, 20.116], radius: 2.0}
    obstacles:
      - {center: [32.893, 30.282, 27.288], radius: 2.202, velocity: [-0.75, -0.239, -0.617]}
      - {center: [22.785, 21.725, 16.415], radius: 2.268, velocity: [0.75, 0.239, 0.616]}
      - {center: [41.556, 23.867, 25.254], radius: 2.351, velocity: [-0.887, -0.359, -0.289]}
      - {center: [44.119, 24.096, 21.101], radius: 2.375, velocity: [-0.899, -0.429, 0.088]}
      - {center: [47.052, 19.244, 30.045], radius: 2.948, velocity: [-0.817, -0.29, -0.498]}
    oracle: {waypoints: [[24.771, 37.605, 25.372], [38.795, 7.169, 20.116]], planned_length: 33.9212, driven_length: 32.4744, optimal_time: 10.8248, step_limit: 65, oracle_steps: 49, min_clearance: 2.1215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9706, average_visibility: 6.8085, dispersion: 1.1241, characteristic_dimension: 9.1047, tortuosity: 1.0, trap_depth: 0.0, score: 0.2546}
  - name: crossing3d-hard-045
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 63
    start: {position: [43.135, 26.903, 38.334], heading: -2.328, pitch: 0.0}
    target: {center: [14.209, 14.872, 31.251], radius: 2.0}
    obstacles:
      - {center: [34.241, 21.99, 43.904], radius: 2.021, velocity: [0.146, 0.217, -0.965]}
      - {center: [33.057, 17.652, 34.513], radius: 2.995, velocity: [-0.415, 0.891, 0.183]}
      - {center: [29.506, 12.844, 36.063], radius: 2.656, velocity: [-0.33, 0.919, -0.215]}
      - {center: [28.054, 12.503, 25.704], radius: 2.383, velocity: [-0.411, 0.569, 0.713]}
      - {center: [25.067, 14.58, 21.86], radius: 2.864, velocity: [-0.33, 0.258, 0.908]}
    oracle: {waypoints: [[43.135, 26.903, 38.334], [14.209, 14.872, 31.251]], planned_length: 32.119, driven_length: 31.0369, optimal_time: 10.3456, step_limit: 63, oracle_steps: 47, min_clearance: 2.0786, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9769, average_visibility: 6.9151, dispersion: 0.8, characteristic_dimension: 9.0304, tortuosity: 1.0, trap_depth: 0.0, score: 0.2462}
  - name: crossing3d-hard-046
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 69
    start: {position: [14.431, 7.274, 29.038], heading: 1.142, pitch: 0.0}
    target: {center: [31.14, 37.548, 19.851], radius: 2.0}
    obstacles:
      - {center: [26.415, 13.487, 28.955], radius: 2.492, velocity: [-0.863, 0.374, -0.339]}
      - {center: [23.042, 21.365, 34.324], radius: 2.553, velocity: [-0.192, -0.186, -0.964]}
      - {center: [33.201, 16.194, 20.912], radius: 2.25, velocity: [-0.806, 0.527, 0.269]}
      - {center: [17.313, 28.734, 13.097], radius: 2.96, velocity: [0.631, -0.116, 0.767]}
      - {center: [44.286, 22.483, 20.804], radius: 2.761, velocity: [-0.869, 0.493, 0.043]}
    oracle: {waypoints: [[14.431, 7.274, 29.038], [31.14, 37.548, 19.851]], planned_length: 35.7786, driven_length: 34.2241, optimal_time: 11.408, step_limit: 69, oracle_steps: 54, min_clearance: 2.1843, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0054, average_visibility: 6.7451, dispersion: 1.5448, characteristic_dimension: 9.1109, tortuosity: 1.0, trap_depth: 0.0, score: 0.2637}
  - name: crossing3d-hard-047
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 67
    start: {position: [9.199, 27.894, 9.788], heading: -0.467, pitch: 0.0}
    target: {center: [40.145, 13.815, 18.361], radius: 2.0}
    obstacles:
      - {center: [17.979, 26.083, 11.816], radius: 2.862, velocity: [-0.432, -0.898, 0.083]}
      - {center: [20.709, 23.458, 18.05], radius: 2.968, velocity: [0.161, -0.231, -0.96]}
      - {center: [27.396, 28.453, 15.714], radius: 2.998, velocity: [-0.357, -0.911, -0.206]}
      - {center: [33.614, 28.125, 16.73], radius: 2.679, velocity: [-0.383, -0.916, -0.123]}
      - {center: [36.731, 18.856, 4.428], radius: 2.462, velocity: [-0.319, -0.131, 0.939]}
    oracle: {waypoints: [[9.199, 27.894, 9.788], [40.145, 13.815, 18.361]], planned_length: 35.0624, driven_length: 33.1938, optimal_time: 11.0646, step_limit: 67, oracle_steps: 44, min_clearance: 2.0169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8615, average_visibility: 6.6978, dispersion: 1.4272, characteristic_dimension: 8.9365, tortuosity: 1.0, trap_depth: 0.0, score: 0.2694}
  - name: crossing3d-hard-048
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 61
    start: {position: [35.438, 37.183, 14.66], heading: -1.826, pitch: 0.0}
    target: {center: [25.156, 7.007, 13.019], radius: 2.0}
    obstacles:
      - {center: [34.599, 27.027, 16.735], radius: 2.933, velocity: [-0.644, 0.259, -0.72]}
      - {center: [21.862, 28.3, 14.671], radius: 2.625, velocity: [0.946, -0.319, -0.067]}
      - {center: [31.967, 20.727, 23.239], radius: 2.208, velocity: [-0.182, 0.115, -0.976]}
      - {center: [31.172, 16.578, 25.782], radius: 2.424, velocity: [-0.182, 0.115, -0.977]}
      - {center: [39.721, 9.64, 7.832], radius: 2.557, velocity: [-0.876, 0.277, 0.394]}
    oracle: {waypoints: [[35.438, 37.183, 14.66], [25.156, 7.007, 13.019]], planned_length: 31.9218, driven_length: 30.0078, optimal_time: 10.0026, step_limit: 61, oracle_steps: 48, min_clearance: 2.0984, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.989, average_visibility: 6.822, dispersion: 1.3695, characteristic_dimension: 9.0084, tortuosity: 1.0, trap_depth: 0.0, score: 0.2602}
  - name: crossing3d-hard-049
    dim: 3
    family: crossing3d
    tier: hard
    step_limit: 69
    start: {position: [20.639, 8.111, 29.639], heading: 0.538, pitch: 0.0}
    target: {center: [43.543, 34.122, 38.77], radius: 2.0}
    obstacles:
      - {center: [29.583, 14.356, 28.345], radius: 2.727, velocity: [-0.552, 0.202, 0.809]}
      - {center: [34.839, 15.734, 25.882], radius: 2.612, velocity: [-0.585, 0.244, 0.773]}
      - {center: [29.486, 20.638, 45.24], radius: 2.142, velocity: [0.275, 0.093, -0.957]}
      - {center: [25.935, 33.329, 35.712], radius: 2.619, velocity: [0.753, -0.658, -0.012]}
      - {center: [31.477, 28.094, 47.673], radius: 2.327, velocity: [0.382, -0.012, -0.924]}
    oracle: {waypoints: [[20.639, 8.111, 29.639], [43.543, 34.122, 38.77]], planned_length: 35.8405, driven_length: 34.3766, optimal_time: 11.4589, step_limit: 69, oracle_steps: 50, min_clearance: 2.1069, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9646, average_visibility: 6.8633, dispersion: 1.1218, characteristic_dimension: 9.0895, tortuosity: 1.0, trap_depth: 0.0, score: 0.2536}
