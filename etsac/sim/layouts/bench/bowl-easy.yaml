layouts:
  - name: bowl-easy-000
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [32.594, 8.002, 19.137], heading: 1.139, pitch: 0.0}
    target: {center: [34.68, 40.794, 27.806], radius: 2.0}
    obstacles:
      - {center: [34.312, 27.066, 24.608], radius: 3.0}
      - {center: [34.653, 27.602, 21.436], radius: 3.0}
      - {center: [31.34, 26.714, 24.531], radius: 3.0}
      - {center: [36.91, 26.188, 24.115], radius: 3.0}
    oracle: {waypoints: [[32.594, 8.002, 19.137], [33.75, 25.75, 30.25], [33.75, 28.75, 30.25], [34.68, 40.794, 27.806]], planned_length: 36.2967, driven_length: 35.1026, optimal_time: 11.7009, step_limit: 71, oracle_steps: 41, min_clearance: 2.5551, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5205, average_visibility: 6.8564, dispersion: 0.6077, characteristic_dimension: 9.5867, tortuosity: 1.0681, trap_depth: 0.0, score: 0.2293}
  - name: bowl-easy-001
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [37.561, 44.182, 44.882], heading: -2.562, pitch: 0.0}
    target: {center: [5.718, 41.91, 44.676], radius: 2.0}
    obstacles:
      - {center: [16.558, 43.728, 44.4], radius: 3.0}
      - {center: [17.018, 41.275, 42.341], radius: 3.0}
      - {center: [17.197, 42.163, 46.871], radius: 3.0}
      - {center: [17.296, 45.032, 42.051], radius: 3.0}
    oracle: {waypoints: [[37.561, 44.182, 44.882], [18.25, 36.25, 44.75], [15.25, 36.25, 44.75], [5.718, 41.91, 44.676]], planned_length: 34.963, driven_length: 34.1408, optimal_time: 11.3803, step_limit: 69, oracle_steps: 36, min_clearance: 2.6503, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5738, average_visibility: 6.688, dispersion: 2.1418, characteristic_dimension: 9.582, tortuosity: 1.0952, trap_depth: 0.1776, score: 0.2718}
  - name: bowl-easy-002
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [35.363, 12.06, 43.006], heading: 2.066, pitch: 0.0}
    target: {center: [22.014, 39.134, 42.249], radius: 2.0}
    obstacles:
      - {center: [27.162, 28.841, 40.926], radius: 3.0}
      - {center: [28.354, 29.209, 43.911], radius: 3.0}
      - {center: [29.724, 29.46, 39.506], radius: 3.0}
      - {center: [25.53, 27.171, 42.447], radius: 3.0}
    oracle: {waypoints: [[35.363, 12.06, 43.006], [33.75, 31.25, 43.25], [31.75, 33.75, 42.75], [22.014, 39.134, 42.249]], planned_length: 33.6364, driven_length: 32.7904, optimal_time: 10.9301, step_limit: 66, oracle_steps: 35, min_clearance: 2.493, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.532, average_visibility: 6.7954, dispersion: 1.5882, characteristic_dimension: 9.5974, tortuosity: 1.114, trap_depth: 0.0, score: 0.2571}
  - name: bowl-easy-003
    dim: 3
    family: bowl
    tier: easy
    step_limit: 65
    start: {position: [26.684, 36.885, 18.485], heading: -1.811, pitch: 0.0}
    target: {center: [27.512, 7.377, 28.22], radius: 2.0}
    obstacles:
      - {center: [27.333, 19.317, 24.379], radius: 3.0}
      - {center: [30.271, 19.239, 23.026], radius: 3.0}
      - {center: [28.194, 20.736, 26.872], radius: 3.0}
      - {center: [26.75, 19.26, 21.655], radius: 3.0}
    oracle: {waypoints: [[26.684, 36.885, 18.485], [22.75, 21.75, 27.25], [22.75, 20.75, 27.75], [22.75, 19.25, 27.75], [23.75, 17.25, 28.25], [27.512, 7.377, 28.22]], planned_length: 33.4016, driven_length: 32.2041, optimal_time: 10.7347, step_limit: 65, oracle_steps: 37, min_clearance: 2.5393, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.8441, dispersion: 0.716, characteristic_dimension: 9.5503, tortuosity: 1.0746, trap_depth: 0.0, score: 0.2339}
  - name: bowl-easy-004
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [31.306, 10.67, 30.615], heading: 2.231, pitch: 0.0}
    target: {center: [5.691, 28.519, 37.924], radius: 2.0}
    obstacles:
      - {center: [15.986, 23.399, 33.618], radius: 3.0}
      - {center: [14.522, 20.573, 34.2], radius: 3.0}
      - {center: [17.476, 23.5, 36.214], radius: 3.0}
      - {center: [15.569, 22.388, 31.056], radius: 3.0}
    oracle: {waypoints: [[31.306, 10.67, 30.615], [15.25, 19.25, 39.75], [12.75, 21.75, 39.75], [5.691, 28.519, 37.924]], planned_length: 33.8527, driven_length: 32.838, optimal_time: 10.946, step_limit: 66, oracle_steps: 37, min_clearance: 2.6938, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5666, average_visibility: 6.8391, dispersion: 0.7299, characteristic_dimension: 9.5809, tortuosity: 1.0558, trap_depth: 0.0, score: 0.2291}
  - name: bowl-easy-005
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [13.132, 8.194, 27.723], heading: 0.673, pitch: 0.0}
    target: {center: [25.709, 38.093, 17.603], radius: 2.0}
    obstacles:
      - {center: [20.091, 26.742, 19.391], radius: 3.0}
      - {center: [19.936, 27.557, 22.518], radius: 3.0}
      - {center: [22.613, 25.144, 19.627], radius: 3.0}
      - {center: [17.358, 27.103, 19.793], radius: 3.0}
    oracle: {waypoints: [[13.132, 8.194, 27.723], [25.25, 26.25, 24.75], [25.709, 38.093, 17.603]], planned_length: 35.7878, driven_length: 34.7741, optimal_time: 11.5914, step_limit: 70, oracle_steps: 37, min_clearance: 2.5079, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5267, average_visibility: 6.8307, dispersion: 0.7678, characteristic_dimension: 9.5931, tortuosity: 1.0532, trap_depth: 0.0, score: 0.2308}
  - name: bowl-easy-006
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [21.14, 41.987, 23.95], heading: -1.201, pitch: 0.0}
    target: {center: [35.55, 9.441, 25.171], radius: 2.0}
    obstacles:
      - {center: [30.186, 20.717, 26.815], radius: 3.0}
      - {center: [30.756, 21.147, 23.66], radius: 3.0}
      - {center: [32.497, 22.369, 27.761], radius: 3.0}
      - {center: [27.651, 20.442, 25.692], radius: 3.0}
    oracle: {waypoints: [[21.14, 41.987, 23.95], [36.25, 24.25, 23.75], [36.75, 21.75, 24.25], [35.55, 9.441, 25.171]], planned_length: 38.301, driven_length: 37.1692, optimal_time: 12.3897, step_limit: 75, oracle_steps: 39, min_clearance: 2.8218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.8589, dispersion: 0.6151, characteristic_dimension: 9.5092, tortuosity: 1.0754, trap_depth: 0.0, score: 0.2323}
  - name: bowl-easy-007
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [40.151, 37.069, 35.343], heading: -2.506, pitch: 0.0}
    target: {center: [9.635, 20.111, 38.444], radius: 2.0}
    obstacles:
      - {center: [20.459, 25.891, 36.509], radius: 3.0}
      - {center: [22.273, 23.218, 36.673], radius: 3.0}
      - {center: [20.906, 26.726, 39.35], radius: 3.0}
      - {center: [21.307, 25.566, 33.875], radius: 3.0}
    oracle: {waypoints: [[40.151, 37.069, 35.343], [17.75, 30.75, 35.25], [14.75, 28.25, 37.25], [9.635, 20.111, 38.444]], planned_length: 37.3496, driven_length: 36.7035, optimal_time: 12.2345, step_limit: 74, oracle_steps: 40, min_clearance: 2.699, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5069, average_visibility: 6.8545, dispersion: 0.6093, characteristic_dimension: 9.5285, tortuosity: 1.0656, trap_depth: 0.0, score: 0.2303}
  - name: bowl-easy-008
    dim: 3
    family: bowl
    tier: easy
    step_limit: 68
    start: {position: [32.574, 11.254, 13.875], heading: 1.743, pitch: 0.0}
    target: {center: [38.403, 41.442, 10.268], radius: 2.0}
    obstacles:
      - {center: [35.972, 31.992, 10.451], radius: 3.0}
      - {center: [32.775, 32.369, 10.764], radius: 3.0}
      - {center: [36.522, 31.68, 13.378], radius: 3.0}
      - {center: [35.005, 31.053, 8.012], radius: 3.0}
    oracle: {waypoints: [[32.574, 11.254, 13.875], [31.75, 31.75, 16.25], [32.25, 34.75, 16.25], [38.403, 41.442, 10.268]], planned_length: 34.5734, driven_length: 33.5527, optimal_time: 11.1842, step_limit: 68, oracle_steps: 37, min_clearance: 2.6003, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.524, average_visibility: 6.784, dispersion: 0.9762, characteristic_dimension: 9.6027, tortuosity: 1.1168, trap_depth: 0.0, score: 0.2452}
  - name: bowl-easy-009
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [42.572, 43.091, 29.368], heading: -1.637, pitch: 0.0}
    target: {center: [29.609, 14.539, 22.168], radius: 2.0}
    obstacles:
      - {center: [33.202, 25.109, 24.509], radius: 3.0}
      - {center: [35.804, 24.708, 22.63], radius: 3.0}
      - {center: [34.588, 24.444, 27.079], radius: 3.0}
      - {center: [32.674, 26.807, 22.364], radius: 3.0}
    oracle: {waypoints: [[42.572, 43.091, 29.368], [29.75, 26.75, 29.25], [29.25, 24.25, 28.75], [29.609, 14.539, 22.168]], planned_length: 35.1063, driven_length: 34.4662, optimal_time: 11.4887, step_limit: 69, oracle_steps: 38, min_clearance: 2.7798, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5181, average_visibility: 6.8355, dispersion: 0.7606, characteristic_dimension: 9.5548, tortuosity: 1.0912, trap_depth: 0.0, score: 0.2369}
  - name: bowl-easy-010
    dim: 3
    family: bowl
    tier: easy
    step_limit: 64
    start: {position: [41.908, 24.544, 29.01], heading: 2.305, pitch: 0.0}
    target: {center: [13.638, 37.056, 29.698], radius: 2.0}
    obstacles:
      - {center: [22.085, 30.843, 28.614], radius: 3.0}
      - {center: [22.518, 30.975, 31.817], radius: 3.0}
      - {center: [23.735, 33.264, 27.993], radius: 3.0}
      - {center: [21.814, 28.177, 29.377], radius: 3.0}
    oracle: {waypoints: [[41.908, 24.544, 29.01], [26.25, 38.25, 29.75], [22.25, 38.75, 29.75], [13.638, 37.056, 29.698]], planned_length: 33.6308, driven_length: 31.9927, optimal_time: 10.6642, step_limit: 64, oracle_steps: 34, min_clearance: 2.7316, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5452, average_visibility: 6.8709, dispersion: 0.6814, characteristic_dimension: 9.5757, tortuosity: 1.0876, trap_depth: 0.0, score: 0.2327}
  - name: bowl-easy-011
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [43.398, 26.887, 31.864], heading: 2.778, pitch: 0.0}
    target: {center: [12.245, 38.903, 25.99], radius: 2.0}
    obstacles:
      - {center: [23.617, 34.052, 30.892], radius: 3.0}
      - {center: [25.083, 36.085, 28.847], radius: 3.0}
      - {center: [23.649, 31.698, 29.042], radius: 3.0}
      - {center: [24.872, 35.849, 32.612], radius: 3.0}
    oracle: {waypoints: [[43.398, 26.887, 31.864], [25.25, 33.75, 23.75], [23.75, 34.25, 23.75], [12.245, 38.903, 25.99]], planned_length: 35.2226, driven_length: 34.2825, optimal_time: 11.4275, step_limit: 69, oracle_steps: 38, min_clearance: 2.5657, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.8613, dispersion: 0.6291, characteristic_dimension: 9.5594, tortuosity: 1.0389, trap_depth: 0.0, score: 0.2261}
  - name: bowl-easy-012
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [9.525, 43.27, 31.475], heading: -0.518, pitch: 0.0}
    target: {center: [43.18, 41.288, 36.749], radius: 2.0}
    obstacles:
      - {center: [30.904, 42.564, 31.862], radius: 3.0}
      - {center: [30.363, 44.593, 34.322], radius: 3.0}
      - {center: [29.984, 40.103, 33.3], radius: 3.0}
      - {center: [30.425, 44.982, 30.565], radius: 3.0}
    oracle: {waypoints: [[9.525, 43.27, 31.475], [29.25, 41.25, 38.75], [32.25, 41.25, 38.75], [43.18, 41.288, 36.749]], planned_length: 35.2324, driven_length: 34.168, optimal_time: 11.3893, step_limit: 69, oracle_steps: 37, min_clearance: 2.5905, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.8724, dispersion: 0.6761, characteristic_dimension: 9.5947, tortuosity: 1.0325, trap_depth: 0.0, score: 0.2251}
  - name: bowl-easy-013
    dim: 3
    family: bowl
    tier: easy
    step_limit: 68
    start: {position: [36.178, 5.19, 16.638], heading: 1.911, pitch: 0.0}
    target: {center: [16.139, 28.546, 6.937], radius: 2.0}
    obstacles:
      - {center: [22.092, 19.422, 9.27], radius: 3.0}
      - {center: [24.461, 21.443, 10.145], radius: 3.0}
      - {center: [23.321, 18.64, 6.654], radius: 3.0}
      - {center: [21.965, 19.344, 12.052], radius: 3.0}
    oracle: {waypoints: [[36.178, 5.19, 16.638], [24.25, 23.25, 15.75], [19.75, 27.75, 11.25], [16.139, 28.546, 6.937]], planned_length: 35.137, driven_length: 33.5613, optimal_time: 11.1871, step_limit: 68, oracle_steps: 37, min_clearance: 2.5026, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5173, average_visibility: 6.8392, dispersion: 0.7277, characteristic_dimension: 9.6666, tortuosity: 1.0889, trap_depth: 0.0038, score: 0.2342}
  - name: bowl-easy-014
    dim: 3
    family: bowl
    tier: easy
    step_limit: 67
    start: {position: [35.653, 24.33, 41.941], heading: -2.648, pitch: 0.0}
    target: {center: [8.576, 7.939, 39.163], radius: 2.0}
    obstacles:
      - {center: [18.219, 16.039, 42.36], radius: 3.0}
      - {center: [18.348, 16.879, 39.239], radius: 3.0}
      - {center: [20.219, 13.82, 42.152], radius: 3.0}
      - {center: [17.533, 18.738, 42.426], radius: 3.0}
    oracle: {waypoints: [[35.653, 24.33, 41.941], [24.25, 11.25, 39.25], [23.75, 10.75, 39.25], [23.25, 10.25, 39.25], [20.25, 7.75, 39.25], [8.576, 7.939, 39.163]], planned_length: 34.5553, driven_length: 33.2568, optimal_time: 11.0856, step_limit: 67, oracle_steps: 36, min_clearance: 2.6056, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4964, average_visibility: 6.9203, dispersion: 0.6524, characteristic_dimension: 10.0792, tortuosity: 1.0876, trap_depth: 0.0, score: 0.2248}
  - name: bowl-easy-015
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [36.741, 9.877, 21.248], heading: 2.106, pitch: 0.0}
    target: {center: [20.798, 38.355, 22.383], radius: 2.0}
    obstacles:
      - {center: [24.989, 28.207, 21.18], radius: 3.0}
      - {center: [27.629, 29.314, 22.686], radius: 3.0}
      - {center: [26.145, 28.342, 18.42], radius: 3.0}
      - {center: [24.778, 27.055, 23.708], radius: 3.0}
    oracle: {waypoints: [[36.741, 9.877, 21.248], [20.25, 24.25, 21.25], [19.25, 28.25, 21.75], [20.798, 38.355, 22.383]], planned_length: 36.2712, driven_length: 34.6475, optimal_time: 11.5492, step_limit: 70, oracle_steps: 37, min_clearance: 2.7098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.548, average_visibility: 6.8397, dispersion: 0.6576, characteristic_dimension: 9.5903, tortuosity: 1.1107, trap_depth: 0.0, score: 0.2358}
  - name: bowl-easy-016
    dim: 3
    family: bowl
    tier: easy
    step_limit: 72
    start: {position: [11.205, 26.774, 14.366], heading: -0.639, pitch: 0.0}
    target: {center: [43.604, 20.503, 9.587], radius: 2.0}
    obstacles:
      - {center: [31.545, 24.091, 10.455], radius: 3.0}
      - {center: [30.899, 21.203, 11.761], radius: 3.0}
      - {center: [30.46, 23.439, 7.742], radius: 3.0}
      - {center: [31.223, 24.7, 13.155], radius: 3.0}
    oracle: {waypoints: [[11.205, 26.774, 14.366], [30.75, 29.75, 10.75], [33.25, 29.75, 10.75], [35.25, 28.25, 9.75], [43.604, 20.503, 9.587]], planned_length: 36.6852, driven_length: 35.7832, optimal_time: 11.9277, step_limit: 72, oracle_steps: 40, min_clearance: 2.7162, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5677, average_visibility: 6.839, dispersion: 0.6982, characteristic_dimension: 9.6019, tortuosity: 1.1002, trap_depth: 0.0, score: 0.2345}
  - name: bowl-easy-017
    dim: 3
    family: bowl
    tier: easy
    step_limit: 63
    start: {position: [17.302, 23.298, 18.945], heading: -1.006, pitch: 0.0}
    target: {center: [42.634, 8.173, 12.084], radius: 2.0}
    obstacles:
      - {center: [34.761, 15.243, 13.323], radius: 3.0}
      - {center: [34.395, 13.857, 16.223], radius: 3.0}
      - {center: [32.724, 13.551, 11.926], radius: 3.0}
      - {center: [35.483, 17.288, 15.074], radius: 3.0}
    oracle: {waypoints: [[17.302, 23.298, 18.945], [30.25, 10.25, 15.75], [31.75, 8.75, 14.75], [33.25, 8.25, 13.75], [42.634, 8.173, 12.084]], planned_length: 32.4048, driven_length: 31.0501, optimal_time: 10.35, step_limit: 63, oracle_steps: 34, min_clearance: 2.5354, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.8089, dispersion: 0.7837, characteristic_dimension: 9.542, tortuosity: 1.0698, trap_depth: 0.0, score: 0.2352}
  - name: bowl-easy-018
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [8.267, 8.909, 14.903], heading: 0.376, pitch: 0.0}
    target: {center: [36.253, 19.615, 23.35], radius: 2.0}
    obstacles:
      - {center: [26.827, 14.02, 19.026], radius: 3.0}
      - {center: [25.946, 16.735, 17.504], radius: 3.0}
      - {center: [25.263, 14.559, 21.522], radius: 3.0}
      - {center: [27.007, 13.301, 16.34], radius: 3.0}
    oracle: {waypoints: [[8.267, 8.909, 14.903], [22.75, 19.25, 23.75], [25.75, 19.75, 23.75], [36.253, 19.615, 23.35]], planned_length: 33.4265, driven_length: 32.8356, optimal_time: 10.9452, step_limit: 66, oracle_steps: 37, min_clearance: 2.604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.8583, dispersion: 0.7605, characteristic_dimension: 9.5411, tortuosity: 1.0737, trap_depth: 0.0, score: 0.2342}
  - name: bowl-easy-019
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [6.637, 14.926, 31.334], heading: -0.248, pitch: 0.0}
    target: {center: [38.359, 8.591, 41.357], radius: 2.0}
    obstacles:
      - {center: [26.445, 11.268, 34.805], radius: 3.0}
      - {center: [25.192, 11.159, 37.785], radius: 3.0}
      - {center: [25.566, 8.517, 34.014], radius: 3.0}
      - {center: [25.939, 13.953, 35.353], radius: 3.0}
    oracle: {waypoints: [[6.637, 14.926, 31.334], [23.25, 8.75, 42.75], [27.25, 8.75, 42.75], [38.359, 8.591, 41.357]], planned_length: 36.2793, driven_length: 35.3741, optimal_time: 11.7914, step_limit: 71, oracle_steps: 41, min_clearance: 2.5668, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5192, average_visibility: 6.9003, dispersion: 0.6032, characteristic_dimension: 9.5279, tortuosity: 1.0713, trap_depth: 0.0, score: 0.2296}
  - name: bowl-easy-020
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [6.889, 15.367, 30.67], heading: 0.276, pitch: 0.0}
    target: {center: [32.012, 36.282, 36.575], radius: 2.0}
    obstacles:
      - {center: [21.269, 28.465, 33.853], radius: 3.0}
      - {center: [20.699, 27.837, 36.974], radius: 3.0}
      - {center: [22.782, 25.938, 33.313], radius: 3.0}
      - {center: [18.911, 29.868, 34.338], radius: 3.0}
    oracle: {waypoints: [[6.889, 15.367, 30.67], [21.25, 27.75, 28.25], [22.75, 28.25, 28.25], [23.75, 28.25, 28.25], [32.012, 36.282, 36.575]], planned_length: 35.9129, driven_length: 34.779, optimal_time: 11.593, step_limit: 70, oracle_steps: 40, min_clearance: 2.6705, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5219, average_visibility: 6.8458, dispersion: 0.6391, characteristic_dimension: 9.5452, tortuosity: 1.0811, trap_depth: 0.0237, score: 0.2333}
  - name: bowl-easy-021
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [28.405, 5.558, 6.065], heading: 1.581, pitch: 0.0}
    target: {center: [28.726, 36.841, 7.163], radius: 2.0}
    obstacles:
      - {center: [30.253, 25.469, 6.119], radius: 3.0}
      - {center: [27.662, 25.157, 8.03], radius: 3.0}
      - {center: [32.265, 24.831, 8.243], radius: 3.0}
      - {center: [28.253, 24.738, 4.322], radius: 3.0}
    oracle: {waypoints: [[28.405, 5.558, 6.065], [22.25, 24.25, 6.75], [22.25, 27.25, 6.75], [28.726, 36.841, 7.163]], planned_length: 34.2712, driven_length: 32.9534, optimal_time: 10.9845, step_limit: 66, oracle_steps: 35, min_clearance: 2.5316, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5613, average_visibility: 6.8378, dispersion: 1.8561, characteristic_dimension: 9.6245, tortuosity: 1.0948, trap_depth: 0.1493, score: 0.2613}
  - name: bowl-easy-022
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [10.363, 25.165, 28.536], heading: -0.717, pitch: 0.0}
    target: {center: [40.82, 15.959, 34.419], radius: 2.0}
    obstacles:
      - {center: [29.988, 17.716, 34.664], radius: 3.0}
      - {center: [30.724, 19.406, 32.006], radius: 3.0}
      - {center: [29.779, 20.091, 36.476], radius: 3.0}
      - {center: [29.026, 16.087, 32.619], radius: 3.0}
    oracle: {waypoints: [[10.363, 25.165, 28.536], [32.75, 23.75, 28.75], [34.75, 21.75, 28.75], [40.82, 15.959, 34.419]], planned_length: 35.3862, driven_length: 34.4475, optimal_time: 11.4825, step_limit: 69, oracle_steps: 40, min_clearance: 2.6769, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5345, average_visibility: 6.9154, dispersion: 0.4569, characteristic_dimension: 9.5962, tortuosity: 1.0936, trap_depth: 0.0, score: 0.2278}
  - name: bowl-easy-023
    dim: 3
    family: bowl
    tier: easy
    step_limit: 65
    start: {position: [10.768, 43.347, 28.842], heading: -1.433, pitch: 0.0}
    target: {center: [17.343, 14.726, 37.598], radius: 2.0}
    obstacles:
      - {center: [14.546, 26.325, 34.06], radius: 3.0}
      - {center: [13.849, 25.52, 31.006], radius: 3.0}
      - {center: [17.295, 27.358, 33.474], radius: 3.0}
      - {center: [11.769, 26.537, 33.991], radius: 3.0}
    oracle: {waypoints: [[10.768, 43.347, 28.842], [16.25, 29.25, 38.75], [16.75, 26.75, 39.25], [17.343, 14.726, 37.598]], planned_length: 32.8312, driven_length: 32.2082, optimal_time: 10.7361, step_limit: 65, oracle_steps: 38, min_clearance: 2.7948, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5624, average_visibility: 6.842, dispersion: 0.7068, characteristic_dimension: 9.5777, tortuosity: 1.0714, trap_depth: 0.0, score: 0.2311}
  - name: bowl-easy-024
    dim: 3
    family: bowl
    tier: easy
    step_limit: 68
    start: {position: [11.808, 31.093, 15.048], heading: 0.509, pitch: 0.0}
    target: {center: [41.723, 43.477, 13.447], radius: 2.0}
    obstacles:
      - {center: [29.619, 39.264, 12.888], radius: 3.0}
      - {center: [28.386, 41.747, 14.555], radius: 3.0}
      - {center: [29.912, 37.441, 15.245], radius: 3.0}
      - {center: [28.087, 40.586, 10.972], radius: 3.0}
    oracle: {waypoints: [[11.808, 31.093, 15.048], [31.25, 31.75, 14.75], [33.25, 33.25, 13.25], [41.723, 43.477, 13.447]], planned_length: 35.6533, driven_length: 33.9519, optimal_time: 11.3173, step_limit: 68, oracle_steps: 39, min_clearance: 2.632, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5983, average_visibility: 6.8629, dispersion: 0.6991, characteristic_dimension: 9.7295, tortuosity: 1.0998, trap_depth: 0.0, score: 0.231}
  - name: bowl-easy-025
    dim: 3
    family: bowl
    tier: easy
    step_limit: 65
    start: {position: [27.385, 35.264, 43.507], heading: -2.479, pitch: 0.0}
    target: {center: [13.044, 8.266, 41.68], radius: 2.0}
    obstacles:
      - {center: [17.362, 18.272, 42.568], radius: 3.0}
      - {center: [15.931, 19.517, 39.948], radius: 3.0}
      - {center: [19.945, 17.608, 41.206], radius: 3.0}
      - {center: [15.551, 20.083, 43.664], radius: 3.0}
    oracle: {waypoints: [[27.385, 35.264, 43.507], [22.25, 16.75, 46.25], [20.25, 14.75, 46.25], [13.044, 8.266, 41.68]], planned_length: 32.9531, driven_length: 32.3545, optimal_time: 10.7848, step_limit: 65, oracle_steps: 36, min_clearance: 2.667, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5178, average_visibility: 6.6271, dispersion: 2.0501, characteristic_dimension: 6.7061, tortuosity: 1.076, trap_depth: 0.0, score: 0.3097}
  - name: bowl-easy-026
    dim: 3
    family: bowl
    tier: easy
    step_limit: 68
    start: {position: [10.592, 13.125, 26.0], heading: 0.448, pitch: 0.0}
    target: {center: [36.707, 30.961, 18.848], radius: 2.0}
    obstacles:
      - {center: [28.017, 23.401, 19.46], radius: 3.0}
      - {center: [25.907, 25.806, 18.984], radius: 3.0}
      - {center: [28.025, 23.602, 22.448], radius: 3.0}
      - {center: [26.824, 22.698, 17.042], radius: 3.0}
    oracle: {waypoints: [[10.592, 13.125, 26.0], [25.25, 27.75, 25.25], [29.25, 30.75, 21.25], [36.707, 30.961, 18.848]], planned_length: 34.9601, driven_length: 33.5949, optimal_time: 11.1983, step_limit: 68, oracle_steps: 39, min_clearance: 2.6763, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5123, average_visibility: 6.8476, dispersion: 0.7045, characteristic_dimension: 9.76, tortuosity: 1.0782, trap_depth: 0.0, score: 0.2306}
  - name: bowl-easy-027
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [28.537, 39.582, 29.947], heading: -2.275, pitch: 0.0}
    target: {center: [6.291, 11.661, 29.402], radius: 2.0}
    obstacles:
      - {center: [13.917, 21.882, 31.045], radius: 3.0}
      - {center: [11.742, 23.984, 29.898], radius: 3.0}
      - {center: [15.347, 21.486, 28.444], radius: 3.0}
      - {center: [13.276, 23.389, 33.299], radius: 3.0}
    oracle: {waypoints: [[28.537, 39.582, 29.947], [12.75, 24.25, 24.25], [11.25, 22.75, 24.25], [6.291, 11.661, 29.402]], planned_length: 38.0483, driven_length: 36.6917, optimal_time: 12.2306, step_limit: 74, oracle_steps: 40, min_clearance: 2.6104, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5681, average_visibility: 6.8599, dispersion: 0.697, characteristic_dimension: 9.6942, tortuosity: 1.0657, trap_depth: 0.103, score: 0.2301}
  - name: bowl-easy-028
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [20.563, 41.138, 20.246], heading: -0.916, pitch: 0.0}
    target: {center: [28.36, 13.253, 12.06], radius: 2.0}
    obstacles:
      - {center: [25.565, 22.431, 15.465], radius: 3.0}
      - {center: [28.132, 23.844, 14.095], radius: 3.0}
      - {center: [26.645, 22.499, 18.257], radius: 3.0}
      - {center: [24.461, 23.659, 13.221], radius: 3.0}
    oracle: {waypoints: [[20.563, 41.138, 20.246], [21.25, 20.25, 19.25], [22.75, 18.25, 17.75], [27.75, 13.25, 12.75], [28.36, 13.253, 12.06]], planned_length: 33.4197, driven_length: 32.5877, optimal_time: 10.8626, step_limit: 66, oracle_steps: 36, min_clearance: 2.6443, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.8198, dispersion: 0.7556, characteristic_dimension: 9.6724, tortuosity: 1.1107, trap_depth: 0.0, score: 0.2383}
  - name: bowl-easy-029
    dim: 3
    family: bowl
    tier: easy
    step_limit: 72
    start: {position: [25.744, 43.887, 7.044], heading: -1.939, pitch: 0.0}
    target: {center: [5.742, 17.997, 14.939], radius: 2.0}
    obstacles:
      - {center: [12.753, 26.826, 12.924], radius: 3.0}
      - {center: [10.33, 28.933, 12.538], radius: 3.0}
      - {center: [13.171, 26.318, 10.002], radius: 3.0}
      - {center: [12.96, 28.418, 15.201], radius: 3.0}
    oracle: {waypoints: [[25.744, 43.887, 7.044], [9.75, 29.25, 6.75], [7.75, 27.25, 7.75], [5.742, 17.997, 14.939]], planned_length: 36.5709, driven_length: 35.9104, optimal_time: 11.9701, step_limit: 72, oracle_steps: 39, min_clearance: 2.6517, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.8152, dispersion: 1.6937, characteristic_dimension: 9.6048, tortuosity: 1.0866, trap_depth: 0.0, score: 0.2558}
  - name: bowl-easy-030
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [6.993, 23.797, 29.18], heading: -0.179, pitch: 0.0}
    target: {center: [38.92, 12.417, 39.964], radius: 2.0}
    obstacles:
      - {center: [25.42, 17.107, 36.839], radius: 3.0}
      - {center: [25.475, 15.468, 34.051], radius: 3.0}
      - {center: [26.161, 19.751, 35.643], radius: 3.0}
      - {center: [23.616, 15.037, 37.312], radius: 3.0}
    oracle: {waypoints: [[6.993, 23.797, 29.18], [27.75, 21.75, 30.25], [30.25, 20.25, 31.75], [38.92, 12.417, 39.964]], planned_length: 38.4465, driven_length: 37.7247, optimal_time: 12.5749, step_limit: 76, oracle_steps: 40, min_clearance: 2.7946, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5591, average_visibility: 6.886, dispersion: 0.6151, characteristic_dimension: 9.6419, tortuosity: 1.0809, trap_depth: 0.0, score: 0.2286}
  - name: bowl-easy-031
    dim: 3
    family: bowl
    tier: easy
    step_limit: 63
    start: {position: [13.416, 28.405, 44.06], heading: -0.152, pitch: 0.0}
    target: {center: [40.889, 17.23, 36.221], radius: 2.0}
    obstacles:
      - {center: [30.589, 23.638, 37.864], radius: 3.0}
      - {center: [30.344, 21.882, 40.57], radius: 3.0}
      - {center: [28.801, 21.89, 36.215], radius: 3.0}
      - {center: [31.02, 25.531, 39.862], radius: 3.0}
    oracle: {waypoints: [[13.416, 28.405, 44.06], [26.75, 17.25, 38.75], [28.25, 16.75, 38.25], [29.75, 16.75, 38.25], [40.889, 17.23, 36.221]], planned_length: 32.6684, driven_length: 31.2948, optimal_time: 10.4316, step_limit: 63, oracle_steps: 34, min_clearance: 2.5028, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5285, average_visibility: 6.8317, dispersion: 0.8485, characteristic_dimension: 9.5294, tortuosity: 1.0649, trap_depth: 0.0, score: 0.2351}
  - name: bowl-easy-032
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [34.9, 14.381, 37.697], heading: 2.787, pitch: 0.0}
    target: {center: [7.333, 34.093, 35.318], radius: 2.0}
    obstacles:
      - {center: [19.336, 28.223, 36.613], radius: 3.0}
      - {center: [18.49, 26.279, 34.17], radius: 3.0}
      - {center: [18.479, 26.353, 38.789], radius: 3.0}
      - {center: [21.073, 29.005, 34.58], radius: 3.0}
    oracle: {waypoints: [[34.9, 14.381, 37.697], [15.75, 21.75, 36.75], [7.25, 31.75, 35.25], [7.333, 34.093, 35.318]], planned_length: 36.096, driven_length: 34.8108, optimal_time: 11.6036, step_limit: 70, oracle_steps: 38, min_clearance: 2.6756, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5286, average_visibility: 6.8565, dispersion: 0.6301, characteristic_dimension: 9.7943, tortuosity: 1.0625, trap_depth: 0.0, score: 0.2256}
  - name: bowl-easy-033
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [8.175, 19.291, 17.815], heading: -0.199, pitch: 0.0}
    target: {center: [41.531, 7.375, 16.365], radius: 2.0}
    obstacles:
      - {center: [30.293, 13.008, 16.633], radius: 3.0}
      - {center: [28.946, 10.093, 16.245], radius: 3.0}
      - {center: [29.908, 13.892, 13.798], radius: 3.0}
      - {center: [29.333, 12.433, 19.185], radius: 3.0}
    oracle: {waypoints: [[8.175, 19.291, 17.815], [31.25, 18.75, 17.75], [33.75, 17.25, 17.75], [41.75, 8.75, 16.25], [41.531, 7.375, 16.365]], planned_length: 39.1626, driven_length: 37.4421, optimal_time: 12.4807, step_limit: 75, oracle_steps: 40, min_clearance: 2.8491, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5197, average_visibility: 6.8586, dispersion: 0.6118, characteristic_dimension: 9.6081, tortuosity: 1.1047, trap_depth: 0.0, score: 0.2342}
  - name: bowl-easy-034
    dim: 3
    family: bowl
    tier: easy
    step_limit: 68
    start: {position: [27.846, 40.576, 17.532], heading: -1.538, pitch: 0.0}
    target: {center: [16.054, 12.76, 6.672], radius: 2.0}
    obstacles:
      - {center: [21.726, 23.685, 8.299], radius: 3.0}
      - {center: [20.3, 23.472, 11.194], radius: 3.0}
      - {center: [19.746, 25.606, 7.134], radius: 3.0}
      - {center: [23.856, 23.063, 9.985], radius: 3.0}
    oracle: {waypoints: [[27.846, 40.576, 17.532], [24.75, 20.75, 15.25], [21.75, 17.25, 12.25], [16.054, 12.76, 6.672]], planned_length: 34.8454, driven_length: 33.6666, optimal_time: 11.2222, step_limit: 68, oracle_steps: 36, min_clearance: 2.4994, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5056, average_visibility: 6.8433, dispersion: 0.7092, characteristic_dimension: 9.5236, tortuosity: 1.0854, trap_depth: 0.0, score: 0.2356}
  - name: bowl-easy-035
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [6.039, 22.885, 14.365], heading: -0.368, pitch: 0.0}
    target: {center: [36.845, 14.499, 9.83], radius: 2.0}
    obstacles:
      - {center: [24.965, 18.929, 8.939], radius: 3.0}
      - {center: [25.537, 20.615, 11.64], radius: 3.0}
      - {center: [23.936, 16.485, 10.329], radius: 3.0}
      - {center: [24.705, 21.567, 8.08], radius: 3.0}
    oracle: {waypoints: [[6.039, 22.885, 14.365], [23.75, 15.25, 15.75], [25.25, 15.25, 15.75], [36.845, 14.499, 9.83]], planned_length: 33.8768, driven_length: 32.5226, optimal_time: 10.8409, step_limit: 66, oracle_steps: 35, min_clearance: 2.604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5183, average_visibility: 6.8642, dispersion: 0.6861, characteristic_dimension: 9.6314, tortuosity: 1.0505, trap_depth: 0.0, score: 0.2275}
  - name: bowl-easy-036
    dim: 3
    family: bowl
    tier: easy
    step_limit: 67
    start: {position: [33.164, 9.171, 21.903], heading: 1.035, pitch: 0.0}
    target: {center: [38.693, 41.458, 20.646], radius: 2.0}
    obstacles:
      - {center: [35.664, 28.731, 23.528], radius: 3.0}
      - {center: [38.231, 27.946, 21.724], radius: 3.0}
      - {center: [33.655, 28.439, 21.327], radius: 3.0}
      - {center: [37.431, 27.675, 25.406], radius: 3.0}
    oracle: {waypoints: [[33.164, 9.171, 21.903], [36.75, 27.75, 16.25], [37.25, 30.75, 16.75], [38.693, 41.458, 20.646]], planned_length: 34.3162, driven_length: 33.2079, optimal_time: 11.0693, step_limit: 67, oracle_steps: 36, min_clearance: 2.7471, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5192, average_visibility: 6.8705, dispersion: 0.5036, characteristic_dimension: 9.6239, tortuosity: 1.0468, trap_depth: 0.0171, score: 0.2235}
  - name: bowl-easy-037
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [20.73, 35.4, 6.213], heading: -1.81, pitch: 0.0}
    target: {center: [5.572, 9.69, 12.038], radius: 2.0}
    obstacles:
      - {center: [11.725, 18.088, 9.199], radius: 3.0}
      - {center: [12.324, 18.759, 12.306], radius: 3.0}
      - {center: [9.445, 20.009, 8.915], radius: 3.0}
      - {center: [14.439, 17.504, 9.438], radius: 3.0}
    oracle: {waypoints: [[20.73, 35.4, 6.213], [8.25, 22.75, 13.75], [6.75, 21.25, 13.75], [6.75, 19.25, 13.75], [5.572, 9.69, 12.038]], planned_length: 33.2069, driven_length: 32.5186, optimal_time: 10.8395, step_limit: 66, oracle_steps: 37, min_clearance: 2.8116, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5356, average_visibility: 6.7709, dispersion: 1.4428, characteristic_dimension: 9.5678, tortuosity: 1.092, trap_depth: 0.0, score: 0.252}
  - name: bowl-easy-038
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [12.268, 39.928, 14.04], heading: -1.567, pitch: 0.0}
    target: {center: [19.87, 5.743, 9.222], radius: 2.0}
    obstacles:
      - {center: [16.376, 17.441, 11.713], radius: 3.0}
      - {center: [15.088, 17.849, 8.774], radius: 3.0}
      - {center: [19.02, 18.683, 11.052], radius: 3.0}
      - {center: [13.648, 17.599, 12.258], radius: 3.0}
    oracle: {waypoints: [[12.268, 39.928, 14.04], [18.75, 18.25, 16.75], [18.75, 16.75, 16.75], [19.75, 15.25, 15.75], [19.87, 5.743, 9.222]], planned_length: 37.8827, driven_length: 36.935, optimal_time: 12.3117, step_limit: 74, oracle_steps: 41, min_clearance: 2.6686, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5562, average_visibility: 6.8479, dispersion: 0.6885, characteristic_dimension: 9.5749, tortuosity: 1.0716, trap_depth: 0.0, score: 0.2308}
  - name: bowl-easy-039
    dim: 3
    family: bowl
    tier: easy
    step_limit: 63
    start: {position: [13.466, 12.244, 29.549], heading: 0.119, pitch: 0.0}
    target: {center: [43.833, 10.567, 31.617], radius: 2.0}
    obstacles:
      - {center: [31.789, 12.085, 28.513], radius: 3.0}
      - {center: [31.292, 11.941, 31.706], radius: 3.0}
      - {center: [31.122, 9.215, 27.98], radius: 3.0}
      - {center: [31.074, 14.704, 29.139], radius: 3.0}
    oracle: {waypoints: [[13.466, 12.244, 29.549], [30.25, 6.25, 32.75], [33.75, 6.75, 32.75], [43.833, 10.567, 31.617]], planned_length: 32.4836, driven_length: 31.1704, optimal_time: 10.3901, step_limit: 63, oracle_steps: 33, min_clearance: 2.6931, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.538, average_visibility: 6.8017, dispersion: 1.2417, characteristic_dimension: 9.1296, tortuosity: 1.0656, trap_depth: 0.0, score: 0.2499}
  - name: bowl-easy-040
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [39.521, 15.129, 35.782], heading: 2.939, pitch: 0.0}
    target: {center: [9.447, 33.926, 30.23], radius: 2.0}
    obstacles:
      - {center: [21.282, 27.711, 33.253], radius: 3.0}
      - {center: [21.731, 26.989, 30.132], radius: 3.0}
      - {center: [20.129, 25.052, 34.008], radius: 3.0}
      - {center: [23.414, 29.359, 32.546], radius: 3.0}
    oracle: {waypoints: [[39.521, 15.129, 35.782], [19.25, 21.75, 29.25], [16.75, 24.25, 29.25], [9.447, 33.926, 30.23]], planned_length: 38.0006, driven_length: 36.5381, optimal_time: 12.1794, step_limit: 74, oracle_steps: 39, min_clearance: 2.753, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5303, average_visibility: 6.8368, dispersion: 0.658, characteristic_dimension: 9.5928, tortuosity: 1.0586, trap_depth: 0.0, score: 0.229}
  - name: bowl-easy-041
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [21.771, 8.877, 8.304], heading: 2.181, pitch: 0.0}
    target: {center: [5.804, 36.37, 19.351], radius: 2.0}
    obstacles:
      - {center: [11.277, 24.266, 15.121], radius: 3.0}
      - {center: [11.106, 25.089, 11.998], radius: 3.0}
      - {center: [9.006, 22.316, 15.039], radius: 3.0}
      - {center: [13.896, 25.023, 14.544], radius: 3.0}
    oracle: {waypoints: [[21.771, 8.877, 8.304], [16.25, 23.25, 19.25], [15.75, 24.25, 19.75], [15.75, 25.75, 19.75], [5.804, 36.37, 19.351]], planned_length: 36.1716, driven_length: 34.8238, optimal_time: 11.6079, step_limit: 70, oracle_steps: 42, min_clearance: 2.5897, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.8803, dispersion: 0.6393, characteristic_dimension: 9.533, tortuosity: 1.0747, trap_depth: 0.0, score: 0.2317}
  - name: bowl-easy-042
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [5.894, 28.282, 39.907], heading: -0.477, pitch: 0.0}
    target: {center: [39.331, 17.862, 40.444], radius: 2.0}
    obstacles:
      - {center: [25.03, 19.419, 39.454], radius: 3.0}
      - {center: [25.544, 21.873, 37.411], radius: 3.0}
      - {center: [24.948, 21.105, 41.927], radius: 3.0}
      - {center: [23.922, 18.476, 37.078], radius: 3.0}
    oracle: {waypoints: [[5.894, 28.282, 39.907], [27.25, 26.75, 40.25], [39.331, 17.862, 40.444]], planned_length: 36.4131, driven_length: 35.4196, optimal_time: 11.8065, step_limit: 71, oracle_steps: 37, min_clearance: 2.8078, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7071, average_visibility: 6.8876, dispersion: 0.6213, characteristic_dimension: 9.772, tortuosity: 1.0396, trap_depth: 0.0, score: 0.2161}
  - name: bowl-easy-043
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [14.538, 5.632, 11.997], heading: 0.134, pitch: 0.0}
    target: {center: [43.205, 24.583, 19.397], radius: 2.0}
    obstacles:
      - {center: [33.819, 16.709, 17.03], radius: 3.0}
      - {center: [31.821, 18.538, 18.797], radius: 3.0}
      - {center: [34.081, 14.517, 19.053], radius: 3.0}
      - {center: [32.396, 18.111, 15.088], radius: 3.0}
    oracle: {waypoints: [[14.538, 5.632, 11.997], [30.25, 22.25, 11.75], [33.75, 24.75, 15.25], [43.205, 24.583, 19.397]], planned_length: 38.7422, driven_length: 38.1359, optimal_time: 12.712, step_limit: 77, oracle_steps: 44, min_clearance: 2.6616, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.8988, dispersion: 0.5855, characteristic_dimension: 9.585, tortuosity: 1.1021, trap_depth: 0.0, score: 0.2331}
  - name: bowl-easy-044
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [10.831, 20.091, 34.859], heading: 0.749, pitch: 0.0}
    target: {center: [41.809, 37.519, 35.612], radius: 2.0}
    obstacles:
      - {center: [30.615, 28.196, 34.216], radius: 3.0}
      - {center: [28.832, 30.777, 35.004], radius: 3.0}
      - {center: [30.607, 26.984, 36.955], radius: 3.0}
      - {center: [29.376, 28.842, 31.805], radius: 3.0}
    oracle: {waypoints: [[10.831, 20.091, 34.859], [27.75, 37.75, 35.75], [41.809, 37.519, 35.612]], planned_length: 38.5337, driven_length: 37.2506, optimal_time: 12.4169, step_limit: 75, oracle_steps: 40, min_clearance: 2.6186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6363, average_visibility: 6.9096, dispersion: 0.5812, characteristic_dimension: 9.6659, tortuosity: 1.0839, trap_depth: 0.0, score: 0.2251}
  - name: bowl-easy-045
    dim: 3
    family: bowl
    tier: easy
    step_limit: 72
    start: {position: [7.485, 5.91, 18.006], heading: 1.363, pitch: 0.0}
    target: {center: [20.899, 38.975, 19.671], radius: 2.0}
    obstacles:
      - {center: [14.04, 26.768, 17.325], radius: 3.0}
      - {center: [14.851, 25.993, 20.358], radius: 3.0}
      - {center: [16.32, 25.322, 16.03], radius: 3.0}
      - {center: [11.587, 26.818, 18.645], radius: 3.0}
    oracle: {waypoints: [[7.485, 5.91, 18.006], [20.75, 24.25, 19.75], [20.899, 38.975, 19.671]], planned_length: 37.4274, driven_length: 35.9887, optimal_time: 11.9962, step_limit: 72, oracle_steps: 38, min_clearance: 2.6604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5299, average_visibility: 6.861, dispersion: 0.6623, characteristic_dimension: 9.8113, tortuosity: 1.0478, trap_depth: 0.0, score: 0.2236}
  - name: bowl-easy-046
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [9.251, 27.523, 17.499], heading: -0.272, pitch: 0.0}
    target: {center: [34.595, 11.432, 27.673], radius: 2.0}
    obstacles:
      - {center: [25.485, 17.472, 26.839], radius: 3.0}
      - {center: [24.57, 15.217, 24.708], radius: 3.0}
      - {center: [26.764, 19.281, 24.824], radius: 3.0}
      - {center: [23.256, 16.34, 28.067], radius: 3.0}
    oracle: {waypoints: [[9.251, 27.523, 17.499], [26.25, 14.25, 19.25], [29.75, 11.25, 22.75], [34.595, 11.432, 27.673]], planned_length: 34.3356, driven_length: 32.8562, optimal_time: 10.9521, step_limit: 66, oracle_steps: 37, min_clearance: 2.53, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5107, average_visibility: 6.8841, dispersion: 0.5947, characteristic_dimension: 9.6168, tortuosity: 1.0832, trap_depth: 0.0, score: 0.2304}
  - name: bowl-easy-047
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [17.747, 40.951, 7.936], heading: -0.878, pitch: 0.0}
    target: {center: [24.081, 8.213, 8.908], radius: 2.0}
    obstacles:
      - {center: [21.23, 19.405, 9.31], radius: 3.0}
      - {center: [18.3, 19.075, 7.98], radius: 3.0}
      - {center: [22.626, 20.152, 6.768], radius: 3.0}
      - {center: [19.525, 19.967, 11.441], radius: 3.0}
    oracle: {waypoints: [[17.747, 40.951, 7.936], [27.25, 21.75, 9.75], [27.25, 18.25, 9.75], [24.081, 8.213, 8.908]], planned_length: 35.5596, driven_length: 34.4805, optimal_time: 11.4935, step_limit: 69, oracle_steps: 36, min_clearance: 2.6525, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.8853, dispersion: 0.6019, characteristic_dimension: 9.5798, tortuosity: 1.066, trap_depth: 0.0, score: 0.2289}
  - name: bowl-easy-048
    dim: 3
    family: bowl
    tier: easy
    step_limit: 69
    start: {position: [41.786, 19.59, 33.002], heading: 2.548, pitch: 0.0}
    target: {center: [11.523, 31.434, 40.105], radius: 2.0}
    obstacles:
      - {center: [21.186, 25.223, 37.749], radius: 3.0}
      - {center: [22.626, 26.619, 40.287], radius: 3.0}
      - {center: [22.103, 27.246, 35.74], radius: 3.0}
      - {center: [21.638, 23.068, 39.456], radius: 3.0}
    oracle: {waypoints: [[41.786, 19.59, 33.002], [23.75, 32.25, 39.25], [11.523, 31.434, 40.105]], planned_length: 35.1884, driven_length: 34.0893, optimal_time: 11.3631, step_limit: 69, oracle_steps: 37, min_clearance: 2.4846, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.8568, dispersion: 0.6479, characteristic_dimension: 9.7029, tortuosity: 1.0578, trap_depth: 0.0, score: 0.2274}
  - name: bowl-easy-049
    dim: 3
    family: bowl
    tier: easy
    step_limit: 66
    start: {position: [36.709, 22.671, 35.118], heading: -2.373, pitch: 0.0}
    target: {center: [5.957, 13.535, 30.389], radius: 2.0}
    obstacles:
      - {center: [17.575, 17.52, 33.098], radius: 3.0}
      - {center: [16.85, 20.615, 33.699], radius: 3.0}
      - {center: [18.45, 17.966, 30.269], radius: 3.0}
      - {center: [17.953, 17.713, 35.852], radius: 3.0}
    oracle: {waypoints: [[36.709, 22.671, 35.118], [19.75, 12.25, 30.25], [5.957, 13.535, 30.389]], planned_length: 34.3449, driven_length: 32.5579, optimal_time: 10.8526, step_limit: 66, oracle_steps: 35, min_clearance: 2.5834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5672, average_visibility: 6.8596, dispersion: 0.6715, characteristic_dimension: 9.5828, tortuosity: 1.0591, trap_depth: 0.0, score: 0.2279}
