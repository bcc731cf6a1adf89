layouts:
  - name: bowl-easy-000
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [32.594, 8.002, 19.137], heading: 1.139, pitch: 0.0}
    target: {center: [34.68, 40.794, 27.806], radius: 2.0}
    obstacles:
      - {center: [34.363, 27.04, 24.736], radius: 3.0}
      - {center: [34.747, 27.687, 21.219], radius: 3.0}
      - {center: [31.047, 26.746, 24.687], radius: 3.0}
      - {center: [37.296, 26.208, 24.239], radius: 3.0}
      - {center: [31.717, 27.464, 19.848], radius: 3.0}
      - {center: [32.877, 25.133, 27.41], radius: 3.0}
      - {center: [37.688, 26.448, 20.296], radius: 3.0}
      - {center: [28.657, 26.176, 22.52], radius: 3.0}
      - {center: [37.282, 24.215, 26.88], radius: 3.0}
      - {center: [33.898, 26.679, 17.396], radius: 3.0}
      - {center: [29.588, 24.154, 27.003], radius: 3.0}
      - {center: [39.818, 24.479, 22.331], radius: 3.0}
      - {center: [28.775, 25.828, 18.906], radius: 3.0}
      - {center: [34.607, 22.564, 28.871], radius: 3.0}
      - {center: [37.407, 25.222, 17.162], radius: 3.0}
      - {center: [26.978, 23.78, 24.145], radius: 3.0}
    oracle: {waypoints: [[32.594, 8.002, 19.137], [42.75, 22.25, 27.75], [42.75, 26.25, 27.75], [34.68, 40.794, 27.806]], planned_length: 40.1351, driven_length: 38.792, optimal_time: 12.9307, step_limit: 78, oracle_steps: 44, min_clearance: 2.5936, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5369, average_visibility: 6.812, dispersion: 0.9547, characteristic_dimension: 9.5971, tortuosity: 1.181, score: 0.3022}
  - name: bowl-easy-001
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [37.561, 44.182, 44.882], heading: -2.562, pitch: 0.0}
    target: {center: [5.718, 41.91, 44.676], radius: 2.0}
    obstacles:
      - {center: [16.537, 43.863, 44.43], radius: 3.0}
      - {center: [16.998, 41.131, 42.137], radius: 3.0}
      - {center: [17.145, 42.115, 47.197], radius: 3.0}
      - {center: [17.202, 45.332, 41.794], radius: 3.0}
      - {center: [17.927, 38.487, 43.941], radius: 3.0}
      - {center: [17.638, 45.736, 47.307], radius: 3.0}
      - {center: [18.179, 42.4, 39.302], radius: 3.0}
      - {center: [18.593, 39.308, 48.069], radius: 3.0}
      - {center: [18.253, 48.006, 43.435], radius: 3.0}
      - {center: [19.234, 38.011, 40.866], radius: 3.0}
      - {center: [19.003, 43.939, 49.924], radius: 3.0}
      - {center: [19.195, 45.761, 38.823], radius: 3.0}
      - {center: [20.048, 36.669, 46.042], radius: 3.0}
      - {center: [19.44, 48.621, 46.907], radius: 3.0}
      - {center: [20.35, 40.193, 37.954], radius: 3.0}
    oracle: {waypoints: [[37.561, 44.182, 44.882], [22.75, 31.75, 44.75], [20.25, 31.25, 44.75], [18.25, 31.25, 44.75], [13.25, 35.25, 44.75], [5.718, 41.91, 44.676]], planned_length: 40.3446, driven_length: 38.9364, optimal_time: 12.9788, step_limit: 78, oracle_steps: 42, min_clearance: 2.4145, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.6085, dispersion: 2.3313, characteristic_dimension: 9.5768, tortuosity: 1.2637, score: 0.355}
  - name: bowl-easy-002
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [35.363, 12.06, 43.006], heading: 2.066, pitch: 0.0}
    target: {center: [22.014, 39.134, 42.249], radius: 2.0}
    obstacles:
      - {center: [27.063, 28.801, 40.835], radius: 3.0}
      - {center: [28.364, 29.257, 44.157], radius: 3.0}
      - {center: [29.875, 29.586, 39.237], radius: 3.0}
      - {center: [25.146, 27.067, 42.528], radius: 3.0}
      - {center: [31.597, 30.006, 43.845], radius: 3.0}
      - {center: [27.432, 27.496, 37.495], radius: 3.0}
      - {center: [26.769, 27.132, 46.151], radius: 3.0}
      - {center: [33.086, 29.792, 39.857], radius: 3.0}
      - {center: [24.354, 25.209, 39.907], radius: 3.0}
      - {center: [31.278, 28.539, 46.867], radius: 3.0}
      - {center: [30.592, 27.621, 36.1], radius: 3.0}
      - {center: [24.528, 24.603, 45.084], radius: 3.0}
      - {center: [34.924, 29.391, 42.965], radius: 3.0}
      - {center: [25.973, 24.522, 36.629], radius: 3.0}
      - {center: [28.928, 26.031, 48.503], radius: 3.0}
      - {center: [34.28, 28.077, 37.243], radius: 3.0}
    oracle: {waypoints: [[35.363, 12.06, 43.006], [20.75, 21.25, 42.25], [19.25, 24.25, 42.25], [19.75, 29.25, 42.25], [22.014, 39.134, 42.249]], planned_length: 35.7981, driven_length: 35.2071, optimal_time: 11.7357, step_limit: 71, oracle_steps: 38, min_clearance: 2.4315, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.7814, dispersion: 0.8414, characteristic_dimension: 9.522, tortuosity: 1.1855, score: 0.3034}
  - name: bowl-easy-003
    dim: 3
    family: bowl
    tier: easy
    step_limit: 73
    start: {position: [26.684, 36.885, 18.485], heading: -1.811, pitch: 0.0}
    target: {center: [27.512, 7.377, 28.22], radius: 2.0}
    obstacles:
      - {center: [27.194, 19.301, 24.376], radius: 3.0}
      - {center: [30.464, 19.164, 22.885], radius: 3.0}
      - {center: [28.149, 20.786, 27.198], radius: 3.0}
      - {center: [26.527, 19.08, 21.368], radius: 3.0}
      - {center: [32.556, 20.702, 24.974], radius: 3.0}
      - {center: [24.659, 21.137, 26.166], radius: 3.0}
      - {center: [30.065, 19.384, 19.593], radius: 3.0}
      - {center: [30.673, 22.545, 28.324], radius: 3.0}
      - {center: [23.557, 20.464, 21.823], radius: 3.0}
      - {center: [33.906, 21.043, 21.9], radius: 3.0}
      - {center: [25.736, 23.3, 28.637], radius: 3.0}
      - {center: [27.009, 20.068, 17.936], radius: 3.0}
      - {center: [33.826, 23.431, 26.752], radius: 3.0}
      - {center: [22.074, 22.613, 24.474], radius: 3.0}
      - {center: [32.649, 21.139, 18.309], radius: 3.0}
      - {center: [29.011, 25.075, 29.75], radius: 3.0}
    oracle: {waypoints: [[26.684, 36.885, 18.485], [21.25, 21.25, 16.75], [21.25, 18.75, 16.75], [20.75, 17.25, 18.25], [20.75, 16.25, 19.25], [27.512, 7.377, 28.22]], planned_length: 37.0516, driven_length: 36.0393, optimal_time: 12.0131, step_limit: 73, oracle_steps: 42, min_clearance: 2.6968, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5515, average_visibility: 6.7644, dispersion: 1.0933, characteristic_dimension: 9.5758, tortuosity: 1.192, score: 0.3085}
  - name: bowl-easy-004
    dim: 3
    family: bowl
    tier: easy
    step_limit: 80
    start: {position: [31.306, 10.67, 30.615], heading: 2.231, pitch: 0.0}
    target: {center: [5.691, 28.519, 37.924], radius: 2.0}
    obstacles:
      - {center: [16.023, 23.506, 33.535], radius: 3.0}
      - {center: [14.352, 20.389, 34.192], radius: 3.0}
      - {center: [17.608, 23.686, 36.456], radius: 3.0}
      - {center: [15.429, 22.473, 30.684], radius: 3.0}
      - {center: [15.401, 19.328, 37.172], radius: 3.0}
      - {center: [19.014, 25.517, 33.621], radius: 3.0}
      - {center: [13.994, 18.82, 31.285], radius: 3.0}
      - {center: [18.488, 21.698, 38.908], radius: 3.0}
      - {center: [17.89, 24.28, 29.41], radius: 3.0}
      - {center: [14.542, 16.553, 35.454], radius: 3.0}
      - {center: [21.089, 25.129, 36.357], radius: 3.0}
      - {center: [15.403, 19.858, 28.204], radius: 3.0}
      - {center: [17.766, 18.184, 39.478], radius: 3.0}
      - {center: [20.953, 25.854, 30.819], radius: 3.0}
      - {center: [14.332, 15.5, 31.803], radius: 3.0}
      - {center: [21.699, 22.582, 39.231], radius: 3.0}
    oracle: {waypoints: [[31.306, 10.67, 30.615], [19.25, 13.75, 42.75], [18.75, 14.25, 43.25], [18.25, 14.75, 43.75], [17.25, 15.75, 44.75], [15.25, 17.75, 44.75], [5.691, 28.519, 37.924]], planned_length: 39.6088, driven_length: 39.7269, optimal_time: 13.2423, step_limit: 80, oracle_steps: 49, min_clearance: 2.9902, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4987, average_visibility: 6.8421, dispersion: 1.1417, characteristic_dimension: 8.3661, tortuosity: 1.2353, score: 0.3373}
  - name: bowl-easy-005
    dim: 3
    family: bowl
    tier: easy
    step_limit: 79
    start: {position: [13.132, 8.194, 27.723], heading: 0.673, pitch: 0.0}
    target: {center: [25.709, 38.093, 17.603], radius: 2.0}
    obstacles:
      - {center: [20.038, 26.732, 19.261], radius: 3.0}
      - {center: [19.882, 27.686, 22.726], radius: 3.0}
      - {center: [22.895, 25.038, 19.484], radius: 3.0}
      - {center: [17.022, 27.28, 19.65], radius: 3.0}
      - {center: [22.479, 26.258, 24.25], radius: 3.0}
      - {center: [20.617, 24.217, 16.745], radius: 3.0}
      - {center: [16.672, 27.897, 23.556], radius: 3.0}
      - {center: [24.744, 23.619, 21.787], radius: 3.0}
      - {center: [16.238, 25.326, 17.098], radius: 3.0}
      - {center: [20.111, 26.637, 26.624], radius: 3.0}
      - {center: [23.143, 21.939, 17.352], radius: 3.0}
      - {center: [13.952, 26.926, 21.503], radius: 3.0}
      - {center: [24.394, 23.569, 25.402], radius: 3.0}
      - {center: [17.981, 22.567, 15.31], radius: 3.0}
      - {center: [16.313, 26.856, 26.748], radius: 3.0}
      - {center: [25.258, 20.642, 20.346], radius: 3.0}
    oracle: {waypoints: [[13.132, 8.194, 27.723], [22.75, 23.75, 30.75], [24.75, 25.75, 30.75], [26.25, 27.25, 29.25], [25.709, 38.093, 17.603]], planned_length: 39.8867, driven_length: 39.3557, optimal_time: 13.1186, step_limit: 79, oracle_steps: 45, min_clearance: 2.7452, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.7916, dispersion: 0.8075, characteristic_dimension: 9.605, tortuosity: 1.1739, score: 0.2992}
  - name: bowl-easy-006
    dim: 3
    family: bowl
    tier: easy
    step_limit: 80
    start: {position: [21.14, 41.987, 23.95], heading: -1.201, pitch: 0.0}
    target: {center: [35.55, 9.441, 25.171], radius: 2.0}
    obstacles:
      - {center: [30.107, 20.674, 26.923], radius: 3.0}
      - {center: [30.761, 21.105, 23.413], radius: 3.0}
      - {center: [32.73, 22.423, 27.994], radius: 3.0}
      - {center: [27.317, 20.213, 25.681], radius: 3.0}
      - {center: [33.422, 23.094, 23.152], radius: 3.0}
      - {center: [29.87, 22.061, 30.242], radius: 3.0}
      - {center: [27.829, 21.117, 21.849], radius: 3.0}
      - {center: [34.821, 24.673, 26.855], radius: 3.0}
      - {center: [25.813, 21.021, 28.515], radius: 3.0}
      - {center: [31.638, 23.566, 20.326], radius: 3.0}
      - {center: [32.179, 24.484, 31.102], radius: 3.0}
      - {center: [24.659, 21.14, 23.431], radius: 3.0}
      - {center: [35.197, 26.083, 23.528], radius: 3.0}
      - {center: [26.824, 22.95, 31.531], radius: 3.0}
      - {center: [27.995, 23.281, 19.262], radius: 3.0}
      - {center: [34.681, 26.894, 29.355], radius: 3.0}
    oracle: {waypoints: [[21.14, 41.987, 23.95], [22.25, 22.25, 18.25], [22.75, 20.25, 18.25], [25.75, 17.25, 18.25], [35.55, 9.441, 25.171]], planned_length: 41.1928, driven_length: 39.9802, optimal_time: 13.3267, step_limit: 80, oracle_steps: 44, min_clearance: 2.8924, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5354, average_visibility: 6.7787, dispersion: 0.9398, characteristic_dimension: 9.5897, tortuosity: 1.1566, score: 0.2994}
  - name: bowl-easy-007
    dim: 3
    family: bowl
    tier: easy
    step_limit: 82
    start: {position: [40.151, 37.069, 35.343], heading: -2.506, pitch: 0.0}
    target: {center: [9.635, 20.111, 38.444], radius: 2.0}
    obstacles:
      - {center: [20.385, 25.988, 36.439], radius: 3.0}
      - {center: [22.359, 22.987, 36.624], radius: 3.0}
      - {center: [20.788, 26.879, 39.622], radius: 3.0}
      - {center: [21.187, 25.556, 33.487], radius: 3.0}
      - {center: [23.619, 22.834, 39.705], radius: 3.0}
      - {center: [19.954, 29.486, 37.198], radius: 3.0}
      - {center: [23.748, 22.526, 33.641], radius: 3.0}
      - {center: [22.822, 26.258, 42.114], radius: 3.0}
      - {center: [20.77, 28.765, 32.801], radius: 3.0}
      - {center: [25.787, 21.156, 37.739], radius: 3.0}
      - {center: [21.095, 30.579, 40.272], radius: 3.0}
      - {center: [23.634, 24.822, 30.945], radius: 3.0}
      - {center: [25.586, 23.917, 42.384], radius: 3.0}
      - {center: [20.689, 31.869, 34.851], radius: 3.0}
      - {center: [26.825, 21.203, 34.077], radius: 3.0}
      - {center: [23.48, 29.388, 43.101], radius: 3.0}
    oracle: {waypoints: [[40.151, 37.069, 35.343], [20.25, 37.25, 36.75], [18.25, 35.75, 38.25], [9.75, 26.25, 38.25], [9.635, 20.111, 38.444]], planned_length: 41.7577, driven_length: 40.7617, optimal_time: 13.5872, step_limit: 82, oracle_steps: 47, min_clearance: 2.4914, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5261, average_visibility: 6.8416, dispersion: 0.6667, characteristic_dimension: 9.6429, tortuosity: 1.1914, score: 0.2952}
  - name: bowl-easy-008
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [32.574, 11.254, 13.875], heading: 1.743, pitch: 0.0}
    target: {center: [38.403, 41.442, 10.268], radius: 2.0}
    obstacles:
      - {center: [36.089, 31.972, 10.375], radius: 3.0}
      - {center: [32.54, 32.441, 10.715], radius: 3.0}
      - {center: [36.732, 31.724, 13.632], radius: 3.0}
      - {center: [35.047, 31.073, 7.609], radius: 3.0}
      - {center: [31.829, 32.197, 13.962], radius: 3.0}
      - {center: [39.103, 30.217, 11.291], radius: 3.0}
      - {center: [31.099, 31.117, 8.03], radius: 3.0}
      - {center: [35.13, 31.084, 16.417], radius: 3.0}
      - {center: [37.732, 29.211, 7.092], radius: 3.0}
      - {center: [29.026, 31.262, 12.332], radius: 3.0}
      - {center: [39.425, 29.269, 14.599], radius: 3.0}
      - {center: [32.754, 29.217, 5.539], radius: 3.0}
      - {center: [31.59, 30.561, 17.042], radius: 3.0}
      - {center: [40.307, 27.697, 9.31], radius: 3.0}
      - {center: [28.155, 29.744, 8.952], radius: 3.0}
      - {center: [37.182, 28.795, 17.739], radius: 3.0}
    oracle: {waypoints: [[32.574, 11.254, 13.875], [44.25, 26.25, 13.25], [44.75, 29.25, 12.75], [44.25, 32.75, 12.75], [38.403, 41.442, 10.268]], planned_length: 36.3991, driven_length: 35.3435, optimal_time: 11.7812, step_limit: 71, oracle_steps: 39, min_clearance: 2.6227, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5194, average_visibility: 6.7448, dispersion: 1.3651, characteristic_dimension: 8.1984, tortuosity: 1.1758, score: 0.3397}
  - name: bowl-easy-009
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [42.572, 43.091, 29.368], heading: -1.637, pitch: 0.0}
    target: {center: [29.609, 14.539, 22.168], radius: 2.0}
    obstacles:
      - {center: [33.07, 25.151, 24.533], radius: 3.0}
      - {center: [35.944, 24.659, 22.427], radius: 3.0}
      - {center: [34.568, 24.315, 27.386], radius: 3.0}
      - {center: [32.396, 26.918, 22.09], radius: 3.0}
      - {center: [38.488, 23.847, 24.421], radius: 3.0}
      - {center: [31.612, 26.459, 27.56], radius: 3.0}
      - {center: [35.71, 26.81, 19.906], radius: 3.0}
      - {center: [37.605, 24.043, 28.586], radius: 3.0}
      - {center: [30.355, 28.8, 23.89], radius: 3.0}
      - {center: [39.87, 25.31, 21.713], radius: 3.0}
      - {center: [33.524, 26.275, 30.432], radius: 3.0}
      - {center: [33.294, 29.387, 19.623], radius: 3.0}
      - {center: [40.832, 24.397, 26.956], radius: 3.0}
      - {center: [29.971, 29.465, 27.531], radius: 3.0}
      - {center: [38.814, 27.86, 19.091], radius: 3.0}
      - {center: [37.239, 25.741, 31.446], radius: 3.0}
    oracle: {waypoints: [[42.572, 43.091, 29.368], [30.25, 29.75, 33.25], [28.75, 28.25, 33.25], [28.25, 24.75, 32.25], [29.609, 14.539, 22.168]], planned_length: 38.7804, driven_length: 38.5605, optimal_time: 12.8535, step_limit: 78, oracle_steps: 43, min_clearance: 2.6496, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5256, average_visibility: 6.7546, dispersion: 1.0701, characteristic_dimension: 9.5398, tortuosity: 1.2054, score: 0.3116}
  - name: bowl-easy-010
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [41.908, 24.544, 29.01], heading: 2.305, pitch: 0.0}
    target: {center: [13.638, 37.056, 29.698], radius: 2.0}
    obstacles:
      - {center: [22.043, 30.78, 28.496], radius: 3.0}
      - {center: [22.476, 30.945, 32.062], radius: 3.0}
      - {center: [23.788, 33.526, 27.795], radius: 3.0}
      - {center: [21.585, 27.844, 29.343], radius: 3.0}
      - {center: [24.463, 33.547, 32.685], radius: 3.0}
      - {center: [23.428, 31.002, 25.175], radius: 3.0}
      - {center: [22.491, 27.827, 33.208], radius: 3.0}
      - {center: [26.038, 35.443, 29.209], radius: 3.0}
      - {center: [22.392, 26.745, 26.329], radius: 3.0}
      - {center: [24.939, 31.392, 35.238], radius: 3.0}
      - {center: [25.848, 33.41, 24.639], radius: 3.0}
      - {center: [22.516, 24.903, 31.206], radius: 3.0}
      - {center: [27.45, 35.359, 32.555], radius: 3.0}
      - {center: [24.318, 28.163, 23.479], radius: 3.0}
      - {center: [24.658, 27.637, 35.792], radius: 3.0}
      - {center: [28.257, 35.65, 26.712], radius: 3.0}
    oracle: {waypoints: [[41.908, 24.544, 29.01], [31.75, 38.25, 30.25], [29.75, 40.25, 30.25], [26.75, 40.75, 30.75], [24.25, 40.75, 30.75], [13.638, 37.056, 29.698]], planned_length: 36.8012, driven_length: 35.363, optimal_time: 11.7877, step_limit: 71, oracle_steps: 38, min_clearance: 2.5406, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5272, average_visibility: 6.7881, dispersion: 0.8233, characteristic_dimension: 9.5567, tortuosity: 1.1901, score: 0.302}
  - name: bowl-easy-011
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [43.398, 26.887, 31.864], heading: 2.778, pitch: 0.0}
    target: {center: [12.245, 38.903, 25.99], radius: 2.0}
    obstacles:
      - {center: [23.568, 34.015, 31.019], radius: 3.0}
      - {center: [25.151, 36.299, 28.735], radius: 3.0}
      - {center: [23.502, 31.417, 28.939], radius: 3.0}
      - {center: [24.822, 36.088, 32.936], radius: 3.0}
      - {center: [25.831, 34.588, 25.957], radius: 3.0}
      - {center: [23.383, 30.749, 32.532], radius: 3.0}
      - {center: [26.982, 38.402, 30.541], radius: 3.0}
      - {center: [24.993, 30.416, 26.199], radius: 3.0}
      - {center: [24.871, 33.904, 35.422], radius: 3.0}
      - {center: [28.12, 37.064, 26.098], radius: 3.0}
      - {center: [24.079, 28.037, 30.506], radius: 3.0}
      - {center: [27.583, 38.133, 34.023], radius: 3.0}
      - {center: [27.405, 32.102, 24.069], radius: 3.0}
      - {center: [24.763, 30.19, 35.616], radius: 3.0}
      - {center: [29.779, 39.161, 28.807], radius: 3.0}
      - {center: [25.796, 27.294, 27.097], radius: 3.0}
    oracle: {waypoints: [[43.398, 26.887, 31.864], [31.25, 37.25, 21.25], [29.75, 37.75, 20.75], [27.75, 38.75, 20.75], [25.25, 38.75, 21.25], [12.245, 38.903, 25.99]], planned_length: 39.4601, driven_length: 38.5527, optimal_time: 12.8509, step_limit: 78, oracle_steps: 45, min_clearance: 2.8019, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5139, average_visibility: 6.8437, dispersion: 0.8763, characteristic_dimension: 9.5803, tortuosity: 1.1639, score: 0.298}
  - name: bowl-easy-012
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [9.525, 43.27, 31.475], heading: -0.518, pitch: 0.0}
    target: {center: [43.18, 41.288, 36.749], radius: 2.0}
    obstacles:
      - {center: [30.935, 42.535, 31.728], radius: 3.0}
      - {center: [30.384, 44.792, 34.473], radius: 3.0}
      - {center: [30.012, 39.774, 33.343], radius: 3.0}
      - {center: [30.56, 45.238, 30.281], radius: 3.0}
      - {center: [29.125, 42.994, 36.98], radius: 3.0}
      - {center: [29.824, 39.775, 29.692], radius: 3.0}
      - {center: [29.491, 47.723, 33.187], radius: 3.0}
      - {center: [28.28, 38.934, 35.995], radius: 3.0}
      - {center: [29.642, 43.727, 27.485], radius: 3.0}
      - {center: [27.972, 46.133, 37.428], radius: 3.0}
      - {center: [28.154, 37.21, 31.298], radius: 3.0}
      - {center: [28.795, 48.338, 29.767], radius: 3.0}
      - {center: [26.732, 40.992, 38.557], radius: 3.0}
      - {center: [28.302, 40.35, 26.679], radius: 3.0}
      - {center: [27.225, 49.157, 35.24], radius: 3.0}
      - {center: [26.321, 36.569, 34.666], radius: 3.0}
    oracle: {waypoints: [[9.525, 43.27, 31.475], [24.25, 43.25, 43.25], [27.25, 43.25, 43.75], [31.75, 42.75, 42.25], [43.18, 41.288, 36.749]], planned_length: 39.434, driven_length: 38.8729, optimal_time: 12.9576, step_limit: 78, oracle_steps: 47, min_clearance: 2.7756, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5164, average_visibility: 6.8349, dispersion: 1.7317, characteristic_dimension: 9.4421, tortuosity: 1.1556, score: 0.3209}
  - name: bowl-easy-013
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [36.178, 5.19, 16.638], heading: 1.911, pitch: 0.0}
    target: {center: [16.139, 28.546, 6.937], radius: 2.0}
    obstacles:
      - {center: [21.976, 19.347, 9.295], radius: 3.0}
      - {center: [24.579, 21.635, 10.256], radius: 3.0}
      - {center: [23.276, 18.544, 6.338], radius: 3.0}
      - {center: [21.718, 19.369, 12.374], radius: 3.0}
      - {center: [26.877, 21.568, 7.843], radius: 3.0}
      - {center: [20.969, 16.178, 7.902], radius: 3.0}
      - {center: [24.843, 21.509, 13.565], radius: 3.0}
      - {center: [26.17, 18.663, 4.806], radius: 3.0}
      - {center: [20.267, 16.396, 12.372], radius: 3.0}
      - {center: [28.524, 22.425, 10.661], radius: 3.0}
      - {center: [22.837, 14.958, 5.263], radius: 3.0}
      - {center: [23.159, 19.212, 15.673], radius: 3.0}
      - {center: [29.342, 20.092, 5.851], radius: 3.0}
      - {center: [20.15, 13.566, 9.959], radius: 3.0}
      - {center: [28.093, 21.882, 14.404], radius: 3.0}
      - {center: [26.316, 15.535, 3.625], radius: 3.0}
    oracle: {waypoints: [[36.178, 5.19, 16.638], [19.75, 15.25, 17.75], [18.25, 16.75, 17.75], [16.25, 19.25, 15.75], [16.139, 28.546, 6.937]], planned_length: 38.0018, driven_length: 37.1725, optimal_time: 12.3908, step_limit: 75, oracle_steps: 42, min_clearance: 2.5879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.752, dispersion: 1.0952, characteristic_dimension: 9.5783, tortuosity: 1.1777, score: 0.3084}
  - name: bowl-easy-014
    dim: 3
    family: bowl
    tier: easy
    step_limit: 73
    start: {position: [35.653, 24.33, 41.941], heading: -2.648, pitch: 0.0}
    target: {center: [8.576, 7.939, 39.163], radius: 2.0}
    obstacles:
      - {center: [18.18, 16.059, 42.494], radius: 3.0}
      - {center: [18.279, 16.97, 39.016], radius: 3.0}
      - {center: [20.325, 13.524, 42.262], radius: 3.0}
      - {center: [17.267, 19.009, 42.568], radius: 3.0}
      - {center: [20.514, 14.98, 37.548], radius: 3.0}
      - {center: [19.901, 15.126, 45.521], radius: 3.0}
      - {center: [17.779, 20.249, 38.832], radius: 3.0}
      - {center: [22.654, 12.446, 40.224], radius: 3.0}
      - {center: [18.218, 19.327, 45.721], radius: 3.0}
      - {center: [20.455, 17.812, 35.714], radius: 3.0}
      - {center: [22.652, 13.06, 45.192], radius: 3.0}
      - {center: [17.624, 22.461, 41.596], radius: 3.0}
      - {center: [23.707, 13.679, 36.974], radius: 3.0}
      - {center: [20.58, 17.474, 47.919], radius: 3.0}
      - {center: [19.639, 21.483, 36.298], radius: 3.0}
      - {center: [25.115, 11.885, 42.421], radius: 3.0}
    oracle: {waypoints: [[35.653, 24.33, 41.941], [28.75, 10.25, 38.25], [26.75, 8.25, 38.25], [23.25, 7.25, 38.25], [8.576, 7.939, 39.163]], planned_length: 37.2967, driven_length: 36.2543, optimal_time: 12.0848, step_limit: 73, oracle_steps: 39, min_clearance: 2.7096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.7923, dispersion: 0.7815, characteristic_dimension: 9.5155, tortuosity: 1.1738, score: 0.3}
  - name: bowl-easy-015
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [36.741, 9.877, 21.248], heading: 2.106, pitch: 0.0}
    target: {center: [20.798, 38.355, 22.383], radius: 2.0}
    obstacles:
      - {center: [24.862, 28.148, 21.177], radius: 3.0}
      - {center: [27.774, 29.425, 22.858], radius: 3.0}
      - {center: [26.093, 28.387, 18.094], radius: 3.0}
      - {center: [24.531, 26.989, 24.022], radius: 3.0}
      - {center: [30.094, 29.957, 20.525], radius: 3.0}
      - {center: [23.395, 25.993, 18.688], radius: 3.0}
      - {center: [27.927, 27.958, 25.836], radius: 3.0}
      - {center: [29.008, 28.644, 16.619], radius: 3.0}
      - {center: [22.62, 24.531, 22.905], radius: 3.0}
      - {center: [31.782, 29.355, 23.384], radius: 3.0}
      - {center: [25.11, 25.639, 15.709], radius: 3.0}
      - {center: [25.84, 25.313, 26.931], radius: 3.0}
      - {center: [32.34, 29.021, 18.015], radius: 3.0}
      - {center: [22.111, 22.945, 19.577], radius: 3.0}
      - {center: [31.171, 27.45, 26.623], radius: 3.0}
      - {center: [28.679, 26.259, 14.294], radius: 3.0}
    oracle: {waypoints: [[36.741, 9.877, 21.248], [37.25, 30.25, 21.25], [35.75, 32.75, 21.25], [28.75, 38.25, 22.25], [20.798, 38.355, 22.383]], planned_length: 40.2069, driven_length: 38.8037, optimal_time: 12.9346, step_limit: 78, oracle_steps: 43, min_clearance: 2.8394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.8282, dispersion: 0.7778, characteristic_dimension: 9.8498, tortuosity: 1.2312, score: 0.301}
  - name: bowl-easy-016
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [11.205, 26.774, 14.366], heading: -0.639, pitch: 0.0}
    target: {center: [43.604, 20.503, 9.587], radius: 2.0}
    obstacles:
      - {center: [31.583, 24.227, 10.463], radius: 3.0}
      - {center: [30.915, 21.003, 11.911], radius: 3.0}
      - {center: [30.475, 23.486, 7.412], radius: 3.0}
      - {center: [31.385, 24.894, 13.473], radius: 3.0}
      - {center: [29.44, 19.162, 9.557], radius: 3.0}
      - {center: [30.532, 27.001, 8.416], radius: 3.0}
      - {center: [30.195, 21.483, 15.118], radius: 3.0}
      - {center: [28.546, 21.27, 5.963], radius: 3.0}
      - {center: [30.612, 28.045, 12.823], radius: 3.0}
      - {center: [28.351, 17.934, 12.506], radius: 3.0}
      - {center: [28.685, 26.259, 5.591], radius: 3.0}
      - {center: [29.748, 24.636, 16.673], radius: 3.0}
      - {center: [26.89, 18.332, 7.314], radius: 3.0}
      - {center: [29.232, 29.822, 9.86], radius: 3.0}
      - {center: [27.84, 19.246, 16.042], radius: 3.0}
      - {center: [26.613, 23.306, 4.141], radius: 3.0}
    oracle: {waypoints: [[11.205, 26.774, 14.366], [30.25, 30.25, 18.25], [33.75, 28.75, 17.75], [43.604, 20.503, 9.587]], planned_length: 38.8093, driven_length: 38.4122, optimal_time: 12.8041, step_limit: 77, oracle_steps: 43, min_clearance: 2.5994, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.522, average_visibility: 6.7433, dispersion: 1.0446, characteristic_dimension: 9.6541, tortuosity: 1.1639, score: 0.3035}
  - name: bowl-easy-017
    dim: 3
    family: bowl
    tier: easy
    step_limit: 71
    start: {position: [17.302, 23.298, 18.945], heading: -1.006, pitch: 0.0}
    target: {center: [42.634, 8.173, 12.084], radius: 2.0}
    obstacles:
      - {center: [34.81, 15.343, 13.238], radius: 3.0}
      - {center: [34.447, 13.776, 16.454], radius: 3.0}
      - {center: [32.624, 13.404, 11.644], radius: 3.0}
      - {center: [35.763, 17.569, 15.157], radius: 3.0}
      - {center: [32.079, 11.452, 16.146], radius: 3.0}
      - {center: [33.324, 16.711, 10.252], radius: 3.0}
      - {center: [34.97, 16.108, 18.762], radius: 3.0}
      - {center: [30.128, 11.405, 12.357], radius: 3.0}
      - {center: [35.069, 19.919, 12.933], radius: 3.0}
      - {center: [32.026, 12.398, 19.385], radius: 3.0}
      - {center: [30.531, 15.101, 9.007], radius: 3.0}
      - {center: [35.371, 19.571, 18.127], radius: 3.0}
      - {center: [28.834, 10.288, 15.563], radius: 3.0}
      - {center: [32.866, 20.091, 9.94], radius: 3.0}
      - {center: [32.93, 15.507, 21.385], radius: 3.0}
      - {center: [27.842, 12.559, 10.203], radius: 3.0}
    oracle: {waypoints: [[17.302, 23.298, 18.945], [27.25, 9.25, 20.75], [28.75, 7.75, 20.75], [30.75, 6.75, 19.75], [33.75, 6.75, 18.75], [42.634, 8.173, 12.084]], planned_length: 36.2387, driven_length: 35.1863, optimal_time: 11.7288, step_limit: 71, oracle_steps: 38, min_clearance: 2.6535, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.7455, dispersion: 1.1233, characteristic_dimension: 9.3988, tortuosity: 1.1963, score: 0.3154}
  - name: bowl-easy-018
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [8.267, 8.909, 14.903], heading: 0.376, pitch: 0.0}
    target: {center: [36.253, 19.615, 23.35], radius: 2.0}
    obstacles:
      - {center: [26.886, 13.893, 19.031], radius: 3.0}
      - {center: [25.953, 16.932, 17.349], radius: 3.0}
      - {center: [25.237, 14.523, 21.853], radius: 3.0}
      - {center: [27.242, 13.127, 16.059], radius: 3.0}
      - {center: [23.879, 18.573, 19.377], radius: 3.0}
      - {center: [25.982, 11.038, 21.038], radius: 3.0}
      - {center: [25.799, 16.263, 14.098], radius: 3.0}
      - {center: [22.796, 16.439, 22.904], radius: 3.0}
      - {center: [26.875, 9.91, 16.742], radius: 3.0}
      - {center: [23.064, 19.538, 16.248], radius: 3.0}
      - {center: [23.644, 11.547, 23.531], radius: 3.0}
      - {center: [26.079, 13.042, 12.649], radius: 3.0}
      - {center: [20.927, 19.041, 21.191], radius: 3.0}
      - {center: [25.361, 8.011, 19.56], radius: 3.0}
      - {center: [23.292, 18.073, 12.742], radius: 3.0}
      - {center: [20.95, 14.168, 24.526], radius: 3.0}
    oracle: {waypoints: [[8.267, 8.909, 14.903], [17.25, 18.25, 25.25], [18.25, 19.25, 26.25], [20.75, 20.25, 26.75], [23.25, 20.75, 26.75], [36.253, 19.615, 23.35]], planned_length: 37.0916, driven_length: 36.9413, optimal_time: 12.3138, step_limit: 74, oracle_steps: 44, min_clearance: 2.4999, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.7528, dispersion: 1.0933, characteristic_dimension: 9.5192, tortuosity: 1.1914, score: 0.3114}
  - name: bowl-easy-019
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [6.637, 14.926, 31.334], heading: -0.248, pitch: 0.0}
    target: {center: [38.359, 8.591, 41.357], radius: 2.0}
    obstacles:
      - {center: [26.504, 11.335, 34.696], radius: 3.0}
      - {center: [25.158, 11.206, 38.029], radius: 3.0}
      - {center: [25.625, 8.243, 33.834], radius: 3.0}
      - {center: [26.095, 14.327, 35.348], radius: 3.0}
      - {center: [23.661, 8.248, 38.364], radius: 3.0}
      - {center: [26.155, 10.686, 31.167], radius: 3.0}
      - {center: [24.185, 14.281, 38.828], radius: 3.0}
      - {center: [23.523, 5.921, 34.797], radius: 3.0}
      - {center: [25.931, 15.106, 32.137], radius: 3.0}
      - {center: [22.071, 10.332, 40.489], radius: 3.0}
      - {center: [24.527, 7.777, 30.258], radius: 3.0}
      - {center: [24.102, 17.049, 36.617], radius: 3.0}
      - {center: [21.267, 5.806, 37.641], radius: 3.0}
      - {center: [25.193, 13.187, 29.035], radius: 3.0}
      - {center: [21.406, 14.071, 40.735], radius: 3.0}
      - {center: [22.163, 5.128, 31.844], radius: 3.0}
    oracle: {waypoints: [[6.637, 14.926, 31.334], [19.25, 5.75, 43.25], [23.75, 5.75, 43.75], [38.359, 8.591, 41.357]], planned_length: 39.23, driven_length: 38.3919, optimal_time: 12.7973, step_limit: 77, oracle_steps: 46, min_clearance: 2.6937, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5085, average_visibility: 6.768, dispersion: 1.7004, characteristic_dimension: 8.828, tortuosity: 1.1584, score: 0.3339}
  - name: bowl-easy-020
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [6.889, 15.367, 30.67], heading: 0.276, pitch: 0.0}
    target: {center: [32.012, 36.282, 36.575], radius: 2.0}
    obstacles:
      - {center: [21.25, 28.538, 33.734], radius: 3.0}
      - {center: [20.654, 27.873, 37.218], radius: 3.0}
      - {center: [23.021, 25.783, 33.141], radius: 3.0}
      - {center: [18.722, 30.224, 34.295], radius: 3.0}
      - {center: [21.987, 24.893, 37.885], radius: 3.0}
      - {center: [21.351, 27.396, 30.316], radius: 3.0}
      - {center: [17.71, 29.204, 37.995], radius: 3.0}
      - {center: [23.51, 22.833, 34.479], radius: 3.0}
      - {center: [17.861, 30.176, 31.101], radius: 3.0}
      - {center: [19.476, 25.297, 40.103], radius: 3.0}
      - {center: [22.502, 24.184, 29.767], radius: 3.0}
      - {center: [15.422, 30.618, 35.689], radius: 3.0}
      - {center: [22.298, 21.422, 37.6], radius: 3.0}
      - {center: [18.711, 27.984, 28.217], radius: 3.0}
      - {center: [16.191, 27.213, 40.261], radius: 3.0}
      - {center: [23.105, 20.908, 31.773], radius: 3.0}
    oracle: {waypoints: [[6.889, 15.367, 30.67], [20.25, 24.25, 24.25], [22.75, 26.25, 24.25], [27.25, 30.25, 28.25], [32.012, 36.282, 36.575]], planned_length: 39.0411, driven_length: 38.441, optimal_time: 12.8137, step_limit: 77, oracle_steps: 44, min_clearance: 2.834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.8029, dispersion: 0.8565, characteristic_dimension: 9.5729, tortuosity: 1.1753, score: 0.3007}
  - name: bowl-easy-021
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [28.405, 5.558, 6.065], heading: 1.581, pitch: 0.0}
    target: {center: [28.726, 36.841, 7.163], radius: 2.0}
    obstacles:
      - {center: [30.315, 25.483, 5.994], radius: 3.0}
      - {center: [27.43, 25.188, 8.121], radius: 3.0}
      - {center: [32.572, 24.876, 8.364], radius: 3.0}
      - {center: [28.077, 24.827, 3.967], radius: 3.0}
      - {center: [28.53, 24.32, 11.144], radius: 3.0}
      - {center: [33.513, 24.238, 4.889], radius: 3.0}
      - {center: [24.935, 24.028, 6.258], radius: 3.0}
      - {center: [32.712, 23.52, 11.343], radius: 3.0}
      - {center: [30.264, 23.63, 1.791], radius: 3.0}
      - {center: [25.388, 23.109, 10.925], radius: 3.0}
      - {center: [35.588, 22.882, 7.297], radius: 3.0}
      - {center: [25.225, 22.892, 2.915], radius: 3.0}
      - {center: [30.073, 22.221, 13.476], radius: 3.0}
      - {center: [33.742, 22.334, 2.052], radius: 3.0}
      - {center: [23.035, 21.98, 8.155], radius: 3.0}
      - {center: [35.352, 21.506, 10.926], radius: 3.0}
    oracle: {waypoints: [[28.405, 5.558, 6.065], [17.75, 20.25, 6.25], [17.75, 23.75, 6.25], [20.75, 27.75, 7.25], [28.726, 36.841, 7.163]], planned_length: 38.8431, driven_length: 37.8003, optimal_time: 12.6001, step_limit: 76, oracle_steps: 42, min_clearance: 2.4927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.7623, dispersion: 1.8599, characteristic_dimension: 9.6235, tortuosity: 1.2408, score: 0.3351}
  - name: bowl-easy-022
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [10.363, 25.165, 28.536], heading: -0.717, pitch: 0.0}
    target: {center: [40.82, 15.959, 34.419], radius: 2.0}
    obstacles:
      - {center: [29.95, 17.599, 34.731], radius: 3.0}
      - {center: [30.818, 19.463, 31.781], radius: 3.0}
      - {center: [29.814, 20.216, 36.783], radius: 3.0}
      - {center: [29.019, 15.709, 32.471], radius: 3.0}
      - {center: [30.831, 22.685, 32.63], radius: 3.0}
      - {center: [27.934, 17.217, 37.696], radius: 3.0}
      - {center: [29.511, 17.867, 29.176], radius: 3.0}
      - {center: [29.505, 23.473, 36.603], radius: 3.0}
      - {center: [26.852, 14.217, 34.478], radius: 3.0}
      - {center: [30.116, 22.604, 29.333], radius: 3.0}
      - {center: [27.14, 20.094, 39.437], radius: 3.0}
      - {center: [27.31, 15.096, 29.358], radius: 3.0}
      - {center: [29.402, 25.683, 33.722], radius: 3.0}
      - {center: [25.194, 15.163, 37.671], radius: 3.0}
      - {center: [28.518, 20.154, 26.898], radius: 3.0}
      - {center: [27.084, 23.939, 38.866], radius: 3.0}
    oracle: {waypoints: [[10.363, 25.165, 28.536], [29.75, 25.75, 24.75], [32.25, 25.75, 24.75], [34.75, 23.75, 26.25], [40.82, 15.959, 34.419]], planned_length: 38.6145, driven_length: 38.3751, optimal_time: 12.7917, step_limit: 77, oracle_steps: 43, min_clearance: 2.6844, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.8148, dispersion: 1.0085, characteristic_dimension: 9.643, tortuosity: 1.1934, score: 0.3048}
  - name: bowl-easy-023
    dim: 3
    family: bowl
    tier: easy
    step_limit: 72
    start: {position: [10.768, 43.347, 28.842], heading: -1.433, pitch: 0.0}
    target: {center: [17.343, 14.726, 37.598], radius: 2.0}
    obstacles:
      - {center: [14.512, 26.347, 34.195], radius: 3.0}
      - {center: [13.745, 25.403, 30.81], radius: 3.0}
      - {center: [17.608, 27.405, 33.58], radius: 3.0}
      - {center: [11.424, 26.435, 34.179], radius: 3.0}
      - {center: [16.376, 26.239, 28.943], radius: 3.0}
      - {center: [15.896, 28.718, 36.532], radius: 3.0}
      - {center: [10.484, 25.856, 30.366], radius: 3.0}
      - {center: [19.417, 28.378, 31.027], radius: 3.0}
      - {center: [11.373, 28.542, 36.73], radius: 3.0}
      - {center: [13.711, 26.332, 26.875], radius: 3.0}
      - {center: [18.745, 30.41, 35.551], radius: 3.0}
      - {center: [8.291, 27.399, 32.682], radius: 3.0}
      - {center: [18.649, 28.454, 27.477], radius: 3.0}
      - {center: [13.849, 30.899, 38.199], radius: 3.0}
      - {center: [9.963, 26.909, 27.2], radius: 3.0}
      - {center: [20.702, 31.2, 32.286], radius: 3.0}
    oracle: {waypoints: [[10.768, 43.347, 28.842], [5.75, 29.75, 37.25], [5.75, 27.25, 37.75], [8.25, 23.25, 37.75], [17.343, 14.726, 37.598]], planned_length: 36.4867, driven_length: 35.7078, optimal_time: 11.9026, step_limit: 72, oracle_steps: 41, min_clearance: 2.6394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5385, average_visibility: 6.7216, dispersion: 1.4558, characteristic_dimension: 8.469, tortuosity: 1.1907, score: 0.3392}
  - name: bowl-easy-024
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [11.808, 31.093, 15.048], heading: 0.509, pitch: 0.0}
    target: {center: [41.723, 43.477, 13.447], radius: 2.0}
    obstacles:
      - {center: [29.652, 39.197, 12.769], radius: 3.0}
      - {center: [28.327, 41.982, 14.62], radius: 3.0}
      - {center: [30.08, 37.193, 15.392], radius: 3.0}
      - {center: [28.085, 40.737, 10.596], radius: 3.0}
      - {center: [28.085, 41.014, 17.8], radius: 3.0}
      - {center: [29.727, 35.657, 12.094], radius: 3.0}
      - {center: [26.204, 43.581, 12.627], radius: 3.0}
      - {center: [29.008, 36.909, 18.475], radius: 3.0}
      - {center: [27.762, 38.006, 8.755], radius: 3.0}
      - {center: [25.725, 43.389, 17.377], radius: 3.0}
      - {center: [29.396, 33.534, 14.8], radius: 3.0}
      - {center: [25.142, 42.462, 9.437], radius: 3.0}
      - {center: [26.86, 39.08, 20.442], radius: 3.0}
      - {center: [27.956, 34.359, 9.465], radius: 3.0}
      - {center: [23.649, 44.759, 14.496], radius: 3.0}
      - {center: [28.184, 33.665, 18.492], radius: 3.0}
    oracle: {waypoints: [[11.808, 31.093, 15.048], [28.75, 28.25, 13.25], [31.25, 28.25, 13.25], [33.75, 30.25, 13.25], [41.723, 43.477, 13.447]], planned_length: 38.4197, driven_length: 37.7221, optimal_time: 12.574, step_limit: 76, oracle_steps: 41, min_clearance: 2.4563, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.8171, dispersion: 0.8129, characteristic_dimension: 9.5339, tortuosity: 1.1852, score: 0.3014}
  - name: bowl-easy-025
    dim: 3
    family: bowl
    tier: easy
    step_limit: 73
    start: {position: [27.385, 35.264, 43.507], heading: -2.479, pitch: 0.0}
    target: {center: [13.044, 8.266, 41.68], radius: 2.0}
    obstacles:
      - {center: [17.371, 18.246, 42.705], radius: 3.0}
      - {center: [15.751, 19.587, 39.788], radius: 3.0}
      - {center: [20.211, 17.407, 41.186], radius: 3.0}
      - {center: [15.261, 20.134, 43.943], radius: 3.0}
      - {center: [17.954, 19.437, 37.292], radius: 3.0}
      - {center: [20.294, 17.97, 44.797], radius: 3.0}
      - {center: [13.722, 22.014, 40.803], radius: 3.0}
      - {center: [21.848, 18.141, 38.444], radius: 3.0}
      - {center: [17.017, 20.43, 46.731], radius: 3.0}
      - {center: [15.891, 22.001, 36.546], radius: 3.0}
      - {center: [23.36, 17.867, 43.207], radius: 3.0}
      - {center: [13.549, 23.301, 44.1], radius: 3.0}
      - {center: [20.922, 20.242, 35.628], radius: 3.0}
      - {center: [20.59, 19.89, 47.617], radius: 3.0}
      - {center: [13.702, 24.452, 38.466], radius: 3.0}
      - {center: [24.884, 18.71, 39.731], radius: 3.0}
    oracle: {waypoints: [[27.385, 35.264, 43.507], [27.25, 17.75, 47.25], [26.75, 15.75, 47.25], [25.25, 14.25, 47.25], [13.044, 8.266, 41.68]], planned_length: 36.7837, driven_length: 36.4944, optimal_time: 12.1648, step_limit: 73, oracle_steps: 41, min_clearance: 2.5516, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.4397, dispersion: 2.1208, characteristic_dimension: 5.9422, tortuosity: 1.2011, score: 0.4123}
  - name: bowl-easy-026
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [10.592, 13.125, 26.0], heading: 0.448, pitch: 0.0}
    target: {center: [36.707, 30.961, 18.848], radius: 2.0}
    obstacles:
      - {center: [28.093, 23.291, 19.417], radius: 3.0}
      - {center: [25.786, 25.997, 18.873], radius: 3.0}
      - {center: [28.193, 23.566, 22.733], radius: 3.0}
      - {center: [26.894, 22.579, 16.66], radius: 3.0}
      - {center: [24.897, 27.14, 21.875], radius: 3.0}
      - {center: [29.059, 20.339, 21.247], radius: 3.0}
      - {center: [24.002, 25.254, 16.171], radius: 3.0}
      - {center: [26.411, 24.873, 25.151], radius: 3.0}
      - {center: [27.636, 19.379, 17.055], radius: 3.0}
      - {center: [22.31, 27.831, 19.821], radius: 3.0}
      - {center: [28.446, 20.328, 24.648], radius: 3.0}
      - {center: [24.086, 22.164, 14.44], radius: 3.0}
      - {center: [23.421, 26.933, 25.037], radius: 3.0}
      - {center: [28.361, 17.227, 20.002], radius: 3.0}
      - {center: [20.855, 26.4, 16.608], radius: 3.0}
      - {center: [26.283, 22.26, 27.238], radius: 3.0}
    oracle: {waypoints: [[10.592, 13.125, 26.0], [22.75, 24.75, 30.75], [24.75, 26.75, 30.75], [26.75, 28.75, 29.25], [29.75, 30.25, 26.25], [36.707, 30.961, 18.848]], planned_length: 38.1922, driven_length: 37.9595, optimal_time: 12.6532, step_limit: 76, oracle_steps: 42, min_clearance: 2.6671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5202, average_visibility: 6.7836, dispersion: 0.9221, characteristic_dimension: 9.5978, tortuosity: 1.1779, score: 0.3024}
  - name: bowl-easy-027
    dim: 3
    family: bowl
    tier: easy
    step_limit: 84
    start: {position: [28.537, 39.582, 29.947], heading: -2.275, pitch: 0.0}
    target: {center: [6.291, 11.661, 29.402], radius: 2.0}
    obstacles:
      - {center: [13.983, 21.814, 31.149], radius: 3.0}
      - {center: [11.529, 24.113, 29.873], radius: 3.0}
      - {center: [15.522, 21.283, 28.246], radius: 3.0}
      - {center: [13.169, 23.372, 33.69], radius: 3.0}
      - {center: [12.218, 24.586, 26.647], radius: 3.0}
      - {center: [17.402, 20.684, 31.323], radius: 3.0}
      - {center: [10.799, 26.245, 32.315], radius: 3.0}
      - {center: [15.805, 22.713, 25.311], radius: 3.0}
      - {center: [16.04, 22.654, 35.169], radius: 3.0}
      - {center: [10.668, 27.4, 27.681], radius: 3.0}
      - {center: [19.263, 20.856, 28.417], radius: 3.0}
      - {center: [12.473, 26.449, 35.431], radius: 3.0}
      - {center: [14.161, 25.648, 23.942], radius: 3.0}
      - {center: [19.395, 21.603, 33.952], radius: 3.0}
      - {center: [10.228, 29.284, 30.958], radius: 3.0}
      - {center: [19.132, 22.627, 24.958], radius: 3.0}
    oracle: {waypoints: [[28.537, 39.582, 29.947], [17.75, 24.75, 19.75], [15.75, 20.75, 19.75], [6.75, 11.75, 28.75], [6.291, 11.661, 29.402]], planned_length: 41.8469, driven_length: 41.6244, optimal_time: 13.8748, step_limit: 84, oracle_steps: 49, min_clearance: 2.5224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.524, average_visibility: 6.8037, dispersion: 0.8481, characteristic_dimension: 9.5395, tortuosity: 1.1721, score: 0.3}
  - name: bowl-easy-028
    dim: 3
    family: bowl
    tier: easy
    step_limit: 70
    start: {position: [20.563, 41.138, 20.246], heading: -0.916, pitch: 0.0}
    target: {center: [28.36, 13.253, 12.06], radius: 2.0}
    obstacles:
      - {center: [25.433, 22.383, 15.464], radius: 3.0}
      - {center: [28.302, 23.907, 13.922], radius: 3.0}
      - {center: [26.659, 22.357, 18.558], radius: 3.0}
      - {center: [24.22, 23.606, 12.899], radius: 3.0}
      - {center: [30.465, 24.606, 16.36], radius: 3.0}
      - {center: [23.027, 22.271, 18.146], radius: 3.0}
      - {center: [27.212, 25.706, 11.351], radius: 3.0}
      - {center: [29.003, 23.852, 20.292], radius: 3.0}
      - {center: [21.205, 23.713, 14.257], radius: 3.0}
      - {center: [31.08, 26.845, 13.912], radius: 3.0}
      - {center: [24.178, 23.01, 21.32], radius: 3.0}
      - {center: [23.811, 26.331, 10.577], radius: 3.0}
      - {center: [31.56, 26.218, 19.262], radius: 3.0}
      - {center: [19.93, 23.679, 17.753], radius: 3.0}
      - {center: [29.124, 28.477, 11.084], radius: 3.0}
      - {center: [27.238, 24.722, 22.999], radius: 3.0}
    oracle: {waypoints: [[20.563, 41.138, 20.246], [18.25, 26.75, 10.75], [18.25, 25.75, 9.75], [18.75, 23.25, 9.25], [19.75, 21.75, 9.25], [22.25, 19.25, 9.75], [28.36, 13.253, 12.06]], planned_length: 35.6469, driven_length: 34.8181, optimal_time: 11.606, step_limit: 70, oracle_steps: 41, min_clearance: 2.5531, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.7327, dispersion: 1.125, characteristic_dimension: 9.547, tortuosity: 1.1847, score: 0.3114}
  - name: bowl-easy-029
    dim: 3
    family: bowl
    tier: easy
    step_limit: 79
    start: {position: [25.744, 43.887, 7.044], heading: -1.939, pitch: 0.0}
    target: {center: [5.742, 17.997, 14.939], radius: 2.0}
    obstacles:
      - {center: [12.851, 26.76, 13.0], radius: 3.0}
      - {center: [10.123, 29.066, 12.586], radius: 3.0}
      - {center: [13.262, 26.105, 9.763], radius: 3.0}
      - {center: [12.998, 28.416, 15.605], radius: 3.0}
      - {center: [9.633, 29.42, 9.308], radius: 3.0}
      - {center: [16.103, 25.568, 12.001], radius: 3.0}
      - {center: [10.318, 31.291, 15.046], radius: 3.0}
      - {center: [12.504, 27.432, 6.865], radius: 3.0}
      - {center: [16.2, 27.688, 16.003], radius: 3.0}
      - {center: [8.568, 32.297, 10.715], radius: 3.0}
      - {center: [16.821, 25.607, 8.621], radius: 3.0}
      - {center: [12.985, 31.561, 17.363], radius: 3.0}
      - {center: [10.504, 30.355, 6.054], radius: 3.0}
      - {center: [18.902, 26.53, 13.723], radius: 3.0}
      - {center: [9.327, 34.295, 13.864], radius: 3.0}
      - {center: [15.491, 27.267, 5.366], radius: 3.0}
    oracle: {waypoints: [[25.744, 43.887, 7.044], [17.75, 30.25, 20.75], [16.25, 28.75, 21.75], [14.25, 26.75, 21.25], [5.742, 17.997, 14.939]], planned_length: 39.8809, driven_length: 39.2511, optimal_time: 13.0837, step_limit: 79, oracle_steps: 49, min_clearance: 2.4909, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5493, average_visibility: 6.7776, dispersion: 1.06, characteristic_dimension: 9.6279, tortuosity: 1.185, score: 0.3054}
  - name: bowl-easy-030
    dim: 3
    family: bowl
    tier: easy
    step_limit: 82
    start: {position: [6.993, 23.797, 29.18], heading: -0.179, pitch: 0.0}
    target: {center: [38.92, 12.417, 39.964], radius: 2.0}
    obstacles:
      - {center: [25.39, 17.121, 36.976], radius: 3.0}
      - {center: [25.497, 15.278, 33.89], radius: 3.0}
      - {center: [26.313, 20.045, 35.681], radius: 3.0}
      - {center: [23.507, 14.745, 37.572], radius: 3.0}
      - {center: [26.251, 17.452, 31.479], radius: 3.0}
      - {center: [24.428, 20.07, 38.813], radius: 3.0}
      - {center: [23.192, 12.893, 34.075], radius: 3.0}
      - {center: [26.433, 21.515, 32.755], radius: 3.0}
      - {center: [21.93, 16.457, 39.923], radius: 3.0}
      - {center: [24.487, 14.994, 29.985], radius: 3.0}
      - {center: [24.672, 23.097, 37.164], radius: 3.0}
      - {center: [20.8, 12.545, 36.666], radius: 3.0}
      - {center: [25.705, 20.235, 29.434], radius: 3.0}
      - {center: [21.568, 20.079, 40.695], radius: 3.0}
      - {center: [21.843, 12.455, 31.01], radius: 3.0}
      - {center: [24.984, 24.431, 33.526], radius: 3.0}
    oracle: {waypoints: [[6.993, 23.797, 29.18], [17.25, 12.25, 41.25], [20.25, 11.25, 42.25], [25.25, 11.25, 41.75], [38.92, 12.417, 39.964]], planned_length: 41.7787, driven_length: 40.7208, optimal_time: 13.5736, step_limit: 82, oracle_steps: 48, min_clearance: 2.7646, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5387, average_visibility: 6.7972, dispersion: 0.8836, characteristic_dimension: 9.5879, tortuosity: 1.1746, score: 0.3001}
  - name: bowl-easy-031
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [13.416, 28.405, 44.06], heading: -0.152, pitch: 0.0}
    target: {center: [40.889, 17.23, 36.221], radius: 2.0}
    obstacles:
      - {center: [30.627, 23.752, 37.793], radius: 3.0}
      - {center: [30.401, 21.781, 40.792], radius: 3.0}
      - {center: [28.725, 21.768, 35.915], radius: 3.0}
      - {center: [31.261, 25.833, 39.987], radius: 3.0}
      - {center: [28.345, 19.241, 40.14], radius: 3.0}
      - {center: [29.037, 25.277, 34.939], radius: 3.0}
      - {center: [30.59, 23.868, 43.37], radius: 3.0}
      - {center: [26.483, 19.411, 36.31], radius: 3.0}
      - {center: [30.323, 28.33, 38.029], radius: 3.0}
      - {center: [28.117, 19.782, 43.463], radius: 3.0}
      - {center: [26.487, 23.501, 33.426], radius: 3.0}
      - {center: [30.572, 27.405, 43.155], radius: 3.0}
      - {center: [25.28, 17.772, 39.32], radius: 3.0}
      - {center: [28.17, 28.589, 35.006], radius: 3.0}
      - {center: [28.593, 22.717, 45.839], radius: 3.0}
      - {center: [24.112, 20.53, 34.23], radius: 3.0}
    oracle: {waypoints: [[13.416, 28.405, 44.06], [25.25, 16.25, 46.75], [27.25, 15.25, 46.75], [29.25, 15.25, 46.75], [31.75, 15.25, 44.25], [40.889, 17.23, 36.221]], planned_length: 37.2729, driven_length: 37.0143, optimal_time: 12.3381, step_limit: 75, oracle_steps: 43, min_clearance: 2.4706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.5636, dispersion: 1.9912, characteristic_dimension: 7.2588, tortuosity: 1.215, score: 0.3836}
  - name: bowl-easy-032
    dim: 3
    family: bowl
    tier: easy
    step_limit: 83
    start: {position: [34.9, 14.381, 37.697], heading: 2.787, pitch: 0.0}
    target: {center: [7.333, 34.093, 35.318], radius: 2.0}
    obstacles:
      - {center: [19.399, 28.337, 36.667], radius: 3.0}
      - {center: [18.417, 26.204, 33.942], radius: 3.0}
      - {center: [18.36, 26.315, 39.098], radius: 3.0}
      - {center: [21.226, 29.323, 34.378], radius: 3.0}
      - {center: [17.219, 23.397, 35.281], radius: 3.0}
      - {center: [20.962, 28.757, 39.888], radius: 3.0}
      - {center: [20.549, 26.73, 31.449], radius: 3.0}
      - {center: [17.604, 23.154, 39.519], radius: 3.0}
      - {center: [23.438, 30.521, 36.528], radius: 3.0}
      - {center: [18.405, 22.535, 32.242], radius: 3.0}
      - {center: [20.498, 26.233, 42.201], radius: 3.0}
      - {center: [23.485, 28.705, 31.64], radius: 3.0}
      - {center: [17.404, 20.431, 37.123], radius: 3.0}
      - {center: [24.197, 29.86, 40.11], radius: 3.0}
      - {center: [21.064, 23.809, 29.835], radius: 3.0}
      - {center: [19.371, 22.513, 42.287], radius: 3.0}
    oracle: {waypoints: [[34.9, 14.381, 37.697], [16.25, 14.75, 36.75], [14.75, 15.75, 35.75], [14.25, 16.25, 35.25], [7.25, 23.25, 35.25], [7.333, 34.093, 35.318]], planned_length: 42.3483, driven_length: 41.1986, optimal_time: 13.7329, step_limit: 83, oracle_steps: 47, min_clearance: 2.5936, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5152, average_visibility: 6.8852, dispersion: 0.6004, characteristic_dimension: 9.6426, tortuosity: 1.2465, score: 0.3002}
  - name: bowl-easy-033
    dim: 3
    family: bowl
    tier: easy
    step_limit: 83
    start: {position: [8.175, 19.291, 17.815], heading: -0.199, pitch: 0.0}
    target: {center: [41.531, 7.375, 16.365], radius: 2.0}
    obstacles:
      - {center: [30.345, 13.113, 16.712], radius: 3.0}
      - {center: [28.895, 9.85, 16.279], radius: 3.0}
      - {center: [30.019, 14.074, 13.541], radius: 3.0}
      - {center: [29.426, 12.424, 19.58], radius: 3.0}
      - {center: [27.885, 9.642, 13.11], radius: 3.0}
      - {center: [30.259, 16.666, 16.108], radius: 3.0}
      - {center: [27.401, 9.039, 19.134], radius: 3.0}
      - {center: [28.283, 13.256, 10.886], radius: 3.0}
      - {center: [29.277, 15.624, 20.406], radius: 3.0}
      - {center: [25.887, 7.555, 14.852], radius: 3.0}
      - {center: [29.167, 17.706, 12.999], radius: 3.0}
      - {center: [26.964, 11.199, 21.909], radius: 3.0}
      - {center: [25.954, 10.523, 10.332], radius: 3.0}
      - {center: [28.996, 18.793, 18.476], radius: 3.0}
      - {center: [24.612, 7.27, 18.427], radius: 3.0}
      - {center: [27.199, 16.284, 9.962], radius: 3.0}
    oracle: {waypoints: [[8.175, 19.291, 17.815], [28.25, 18.25, 25.25], [30.75, 18.25, 25.25], [32.25, 16.75, 25.25], [41.531, 7.375, 16.365]], planned_length: 41.9593, driven_length: 41.251, optimal_time: 13.7503, step_limit: 83, oracle_steps: 47, min_clearance: 2.6197, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.8514, dispersion: 0.8363, characteristic_dimension: 9.5354, tortuosity: 1.1836, score: 0.3006}
  - name: bowl-easy-034
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [27.846, 40.576, 17.532], heading: -1.538, pitch: 0.0}
    target: {center: [16.054, 12.76, 6.672], radius: 2.0}
    obstacles:
      - {center: [21.832, 23.663, 8.21], radius: 3.0}
      - {center: [20.228, 23.38, 11.416], radius: 3.0}
      - {center: [19.586, 25.717, 6.864], radius: 3.0}
      - {center: [24.176, 22.821, 10.038], radius: 3.0}
      - {center: [17.572, 25.393, 11.36], radius: 3.0}
      - {center: [22.961, 25.701, 5.459], radius: 3.0}
      - {center: [22.612, 22.926, 13.685], radius: 3.0}
      - {center: [17.232, 27.776, 7.843], radius: 3.0}
      - {center: [26.395, 24.133, 7.963], radius: 3.0}
      - {center: [18.499, 25.179, 14.598], radius: 3.0}
      - {center: [20.948, 28.356, 4.541], radius: 3.0}
      - {center: [26.096, 23.131, 13.072], radius: 3.0}
      - {center: [15.932, 28.474, 11.163], radius: 3.0}
      - {center: [26.232, 26.696, 5.271], radius: 3.0}
      - {center: [21.709, 24.507, 16.529], radius: 3.0}
      - {center: [18.029, 30.461, 6.012], radius: 3.0}
    oracle: {waypoints: [[27.846, 40.576, 17.532], [14.75, 28.25, 17.75], [13.75, 25.25, 17.75], [13.75, 23.25, 16.75], [13.75, 21.75, 15.25], [16.054, 12.76, 6.672]], planned_length: 38.143, driven_length: 37.5222, optimal_time: 12.5074, step_limit: 76, oracle_steps: 43, min_clearance: 2.6921, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.8332, dispersion: 1.0476, characteristic_dimension: 9.6194, tortuosity: 1.1881, score: 0.3056}
  - name: bowl-easy-035
    dim: 3
    family: bowl
    tier: easy
    step_limit: 74
    start: {position: [6.039, 22.885, 14.365], heading: -0.368, pitch: 0.0}
    target: {center: [36.845, 14.499, 9.83], radius: 2.0}
    obstacles:
      - {center: [24.952, 18.917, 8.8], radius: 3.0}
      - {center: [25.639, 20.781, 11.798], radius: 3.0}
      - {center: [23.901, 16.153, 10.329], radius: 3.0}
      - {center: [24.814, 21.835, 7.796], radius: 3.0}
      - {center: [24.713, 18.874, 14.369], radius: 3.0}
      - {center: [22.776, 16.757, 6.904], radius: 3.0}
      - {center: [25.104, 23.989, 11.118], radius: 3.0}
      - {center: [22.777, 15.24, 13.268], radius: 3.0}
      - {center: [22.894, 20.971, 5.244], radius: 3.0}
      - {center: [24.43, 22.062, 15.438], radius: 3.0}
      - {center: [21.063, 14.321, 8.657], radius: 3.0}
      - {center: [23.696, 25.246, 8.119], radius: 3.0}
      - {center: [22.435, 17.12, 16.358], radius: 3.0}
      - {center: [20.688, 18.062, 4.524], radius: 3.0}
      - {center: [23.819, 25.474, 13.866], radius: 3.0}
      - {center: [20.073, 13.507, 12.328], radius: 3.0}
    oracle: {waypoints: [[6.039, 22.885, 14.365], [18.75, 13.25, 17.75], [19.75, 12.25, 17.75], [21.75, 11.75, 17.75], [24.75, 11.75, 17.25], [36.845, 14.499, 9.83]], planned_length: 37.2758, driven_length: 36.9968, optimal_time: 12.3323, step_limit: 74, oracle_steps: 40, min_clearance: 2.4405, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.7399, dispersion: 1.1038, characteristic_dimension: 9.546, tortuosity: 1.1559, score: 0.3066}
  - name: bowl-easy-036
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [33.164, 9.171, 21.903], heading: 1.035, pitch: 0.0}
    target: {center: [38.693, 41.458, 20.646], radius: 2.0}
    obstacles:
      - {center: [35.601, 28.758, 23.651], radius: 3.0}
      - {center: [38.468, 27.934, 21.642], radius: 3.0}
      - {center: [33.366, 28.537, 21.193], radius: 3.0}
      - {center: [37.605, 27.735, 25.768], radius: 3.0}
      - {center: [37.35, 27.245, 18.579], radius: 3.0}
      - {center: [32.192, 28.11, 24.629], radius: 3.0}
      - {center: [40.643, 26.369, 23.607], radius: 3.0}
      - {center: [33.105, 27.197, 18.215], radius: 3.0}
      - {center: [35.158, 26.967, 27.857], radius: 3.0}
      - {center: [40.217, 25.499, 18.929], radius: 3.0}
      - {center: [30.005, 27.119, 22.144], radius: 3.0}
      - {center: [40.025, 25.336, 26.94], radius: 3.0}
      - {center: [35.552, 25.43, 16.194], radius: 3.0}
      - {center: [31.518, 26.305, 27.46], radius: 3.0}
      - {center: [42.222, 23.998, 21.795], radius: 3.0}
      - {center: [30.135, 25.687, 18.531], radius: 3.0}
    oracle: {waypoints: [[33.164, 9.171, 21.903], [40.25, 23.25, 13.75], [40.25, 25.25, 13.25], [40.25, 28.75, 13.75], [38.693, 41.458, 20.646]], planned_length: 37.8846, driven_length: 37.2815, optimal_time: 12.4272, step_limit: 75, oracle_steps: 43, min_clearance: 2.7073, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5153, average_visibility: 6.7709, dispersion: 1.0327, characteristic_dimension: 9.5828, tortuosity: 1.1557, score: 0.3027}
  - name: bowl-easy-037
    dim: 3
    family: bowl
    tier: easy
    step_limit: 77
    start: {position: [20.73, 35.4, 6.213], heading: -1.81, pitch: 0.0}
    target: {center: [5.572, 9.69, 12.038], radius: 2.0}
    obstacles:
      - {center: [11.756, 18.029, 9.076], radius: 3.0}
      - {center: [12.399, 18.731, 12.544], radius: 3.0}
      - {center: [9.156, 20.084, 8.769], radius: 3.0}
      - {center: [14.727, 17.229, 9.361], radius: 3.0}
      - {center: [10.247, 21.098, 13.476], radius: 3.0}
      - {center: [11.009, 19.193, 5.747], radius: 3.0}
      - {center: [15.667, 18.394, 13.038], radius: 3.0}
      - {center: [7.866, 22.672, 10.311], radius: 3.0}
      - {center: [15.256, 17.662, 6.124], radius: 3.0}
      - {center: [12.932, 21.449, 15.489], radius: 3.0}
      - {center: [8.853, 21.88, 5.468], radius: 3.0}
      - {center: [18.084, 17.873, 10.5], radius: 3.0}
      - {center: [8.822, 24.29, 13.419], radius: 3.0}
      - {center: [13.513, 19.56, 3.44], radius: 3.0}
      - {center: [16.657, 20.69, 15.308], radius: 3.0}
      - {center: [7.408, 24.716, 7.701], radius: 3.0}
    oracle: {waypoints: [[20.73, 35.4, 6.213], [21.25, 15.75, 5.75], [18.75, 13.25, 7.25], [12.75, 9.75, 12.25], [5.572, 9.69, 12.038]], planned_length: 39.2429, driven_length: 38.3377, optimal_time: 12.7792, step_limit: 77, oracle_steps: 46, min_clearance: 2.5816, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5309, average_visibility: 6.7258, dispersion: 1.7131, characteristic_dimension: 9.009, tortuosity: 1.2905, score: 0.3489}
  - name: bowl-easy-038
    dim: 3
    family: bowl
    tier: easy
    step_limit: 83
    start: {position: [12.268, 39.928, 14.04], heading: -1.567, pitch: 0.0}
    target: {center: [19.87, 5.743, 9.222], radius: 2.0}
    obstacles:
      - {center: [16.369, 17.409, 11.849], radius: 3.0}
      - {center: [14.944, 17.812, 8.572], radius: 3.0}
      - {center: [19.348, 18.693, 11.106], radius: 3.0}
      - {center: [13.339, 17.425, 12.455], radius: 3.0}
      - {center: [17.226, 19.359, 6.699], radius: 3.0}
      - {center: [18.279, 18.738, 14.602], radius: 3.0}
      - {center: [11.684, 18.325, 8.96], radius: 3.0}
      - {center: [20.704, 20.609, 8.82], radius: 3.0}
      - {center: [13.868, 18.396, 15.574], radius: 3.0}
      - {center: [14.234, 20.174, 5.368], radius: 3.0}
      - {center: [20.982, 20.743, 13.816], radius: 3.0}
      - {center: [10.038, 18.815, 12.059], radius: 3.0}
      - {center: [19.301, 22.018, 5.78], radius: 3.0}
      - {center: [16.69, 20.069, 17.328], radius: 3.0}
      - {center: [10.644, 20.496, 6.592], radius: 3.0}
      - {center: [22.343, 22.765, 10.786], radius: 3.0}
    oracle: {waypoints: [[12.268, 39.928, 14.04], [8.75, 18.75, 17.75], [8.75, 16.75, 17.75], [10.25, 14.75, 17.75], [11.75, 13.25, 16.75], [19.87, 5.743, 9.222]], planned_length: 42.0092, driven_length: 41.1168, optimal_time: 13.7056, step_limit: 83, oracle_steps: 45, min_clearance: 2.5778, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.7669, dispersion: 1.0667, characteristic_dimension: 9.5616, tortuosity: 1.1884, score: 0.3092}
  - name: bowl-easy-039
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [13.466, 12.244, 29.549], heading: 0.119, pitch: 0.0}
    target: {center: [43.833, 10.567, 31.617], radius: 2.0}
    obstacles:
      - {center: [31.812, 12.154, 28.393], radius: 3.0}
      - {center: [31.31, 11.993, 31.951], radius: 3.0}
      - {center: [31.173, 8.942, 27.795], radius: 3.0}
      - {center: [31.174, 15.095, 29.093], radius: 3.0}
      - {center: [30.337, 8.885, 32.66], radius: 3.0}
      - {center: [30.739, 11.322, 25.054], radius: 3.0}
      - {center: [30.152, 14.95, 32.927], radius: 3.0}
      - {center: [29.68, 6.415, 29.25], radius: 3.0}
      - {center: [30.164, 15.714, 26.004], radius: 3.0}
      - {center: [29.025, 10.837, 35.08], radius: 3.0}
      - {center: [29.343, 8.196, 24.585], radius: 3.0}
      - {center: [29.19, 17.592, 30.77], radius: 3.0}
      - {center: [28.185, 6.133, 32.549], radius: 3.0}
      - {center: [28.984, 13.592, 23.185], radius: 3.0}
      - {center: [27.947, 14.47, 35.439], radius: 3.0}
      - {center: [27.786, 5.337, 26.711], radius: 3.0}
    oracle: {waypoints: [[13.466, 12.244, 29.549], [25.25, 11.75, 39.75], [28.75, 11.25, 40.75], [31.75, 10.75, 40.25], [43.833, 10.567, 31.617]], planned_length: 37.2016, driven_length: 37.0823, optimal_time: 12.3608, step_limit: 75, oracle_steps: 45, min_clearance: 3.0591, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5519, average_visibility: 6.8152, dispersion: 0.88, characteristic_dimension: 9.5988, tortuosity: 1.2204, score: 0.3052}
  - name: bowl-easy-040
    dim: 3
    family: bowl
    tier: easy
    step_limit: 83
    start: {position: [39.521, 15.129, 35.782], heading: 2.939, pitch: 0.0}
    target: {center: [9.447, 33.926, 30.23], radius: 2.0}
    obstacles:
      - {center: [21.299, 27.792, 33.367], radius: 3.0}
      - {center: [21.757, 27.018, 29.884], radius: 3.0}
      - {center: [19.921, 24.879, 34.203], radius: 3.0}
      - {center: [23.559, 29.737, 32.56], radius: 3.0}
      - {center: [20.764, 23.867, 29.445], radius: 3.0}
      - {center: [21.55, 26.83, 36.832], radius: 3.0}
      - {center: [24.46, 28.65, 28.85], radius: 3.0}
      - {center: [19.719, 21.824, 33.037], radius: 3.0}
      - {center: [24.615, 29.963, 35.688], radius: 3.0}
      - {center: [23.064, 24.452, 27.046], radius: 3.0}
      - {center: [20.841, 23.537, 37.604], radius: 3.0}
      - {center: [26.693, 30.45, 30.93], radius: 3.0}
      - {center: [20.901, 20.405, 29.909], radius: 3.0}
      - {center: [24.222, 27.843, 38.719], radius: 3.0}
      - {center: [26.071, 26.738, 26.58], radius: 3.0}
      - {center: [20.525, 20.109, 35.795], radius: 3.0}
    oracle: {waypoints: [[39.521, 15.129, 35.782], [19.25, 15.25, 32.75], [17.25, 16.75, 32.25], [13.25, 20.75, 30.25], [9.447, 33.926, 30.23]], planned_length: 42.7602, driven_length: 41.2773, optimal_time: 13.7591, step_limit: 83, oracle_steps: 45, min_clearance: 2.6433, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.8413, dispersion: 0.7052, characteristic_dimension: 9.6592, tortuosity: 1.1912, score: 0.2967}
  - name: bowl-easy-041
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [21.771, 8.877, 8.304], heading: 2.181, pitch: 0.0}
    target: {center: [5.804, 36.37, 19.351], radius: 2.0}
    obstacles:
      - {center: [11.34, 24.265, 15.247], radius: 3.0}
      - {center: [11.126, 25.225, 11.788], radius: 3.0}
      - {center: [8.754, 22.17, 15.199], radius: 3.0}
      - {center: [14.211, 25.247, 14.666], radius: 3.0}
      - {center: [8.671, 23.428, 10.426], radius: 3.0}
      - {center: [11.303, 21.696, 17.777], radius: 3.0}
      - {center: [14.209, 25.902, 10.751], radius: 3.0}
      - {center: [6.984, 20.491, 13.012], radius: 3.0}
      - {center: [15.439, 23.434, 17.146], radius: 3.0}
      - {center: [10.797, 24.145, 7.905], radius: 3.0}
      - {center: [9.102, 19.072, 17.319], radius: 3.0}
      - {center: [17.171, 25.343, 12.613], radius: 3.0}
      - {center: [7.099, 20.486, 9.381], radius: 3.0}
      - {center: [14.24, 20.453, 19.023], radius: 3.0}
      - {center: [14.505, 24.918, 7.534], radius: 3.0}
      - {center: [7.007, 17.474, 14.459], radius: 3.0}
    oracle: {waypoints: [[21.771, 8.877, 8.304], [19.75, 22.25, 20.75], [18.25, 23.75, 22.25], [15.75, 26.25, 22.25], [5.804, 36.37, 19.351]], planned_length: 38.9961, driven_length: 38.5639, optimal_time: 12.8546, step_limit: 78, oracle_steps: 47, min_clearance: 2.7991, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5624, average_visibility: 6.8369, dispersion: 0.7389, characteristic_dimension: 9.6745, tortuosity: 1.1586, score: 0.2905}
  - name: bowl-easy-042
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [5.894, 28.282, 39.907], heading: -0.477, pitch: 0.0}
    target: {center: [39.331, 17.862, 40.444], radius: 2.0}
    obstacles:
      - {center: [24.999, 19.285, 39.484], radius: 3.0}
      - {center: [25.62, 21.999, 37.208], radius: 3.0}
      - {center: [25.006, 21.13, 42.254], radius: 3.0}
      - {center: [23.907, 18.163, 36.821], radius: 3.0}
      - {center: [25.677, 24.798, 39.018], radius: 3.0}
      - {center: [23.225, 17.938, 42.319], radius: 3.0}
      - {center: [24.124, 21.252, 34.337], radius: 3.0}
      - {center: [24.661, 24.271, 43.123], radius: 3.0}
      - {center: [21.915, 16.054, 38.412], radius: 3.0}
      - {center: [24.706, 25.722, 35.921], radius: 3.0}
      - {center: [22.549, 20.106, 44.924], radius: 3.0}
      - {center: [21.964, 18.495, 33.804], radius: 3.0}
      - {center: [24.317, 27.262, 41.091], radius: 3.0}
      - {center: [20.505, 15.91, 41.853], radius: 3.0}
      - {center: [22.939, 24.101, 32.965], radius: 3.0}
      - {center: [22.422, 23.935, 45.587], radius: 3.0}
    oracle: {waypoints: [[5.894, 28.282, 39.907], [23.75, 31.25, 37.25], [26.25, 31.25, 37.25], [28.25, 29.75, 37.25], [39.25, 18.75, 40.25], [39.331, 17.862, 40.444]], planned_length: 40.0505, driven_length: 38.896, optimal_time: 12.9653, step_limit: 78, oracle_steps: 42, min_clearance: 2.6002, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5073, average_visibility: 6.8149, dispersion: 0.7654, characteristic_dimension: 9.5381, tortuosity: 1.1434, score: 0.294}
  - name: bowl-easy-043
    dim: 3
    family: bowl
    tier: easy
    step_limit: 78
    start: {position: [14.538, 5.632, 11.997], heading: 0.134, pitch: 0.0}
    target: {center: [43.205, 24.583, 19.397], radius: 2.0}
    obstacles:
      - {center: [33.886, 16.675, 16.911], radius: 3.0}
      - {center: [31.703, 18.741, 18.887], radius: 3.0}
      - {center: [34.27, 14.277, 19.188], radius: 3.0}
      - {center: [32.427, 18.333, 14.75], radius: 3.0}
      - {center: [31.128, 17.108, 21.735], radius: 3.0}
      - {center: [34.823, 13.42, 15.677], radius: 3.0}
      - {center: [29.665, 20.322, 16.794], radius: 3.0}
      - {center: [32.768, 13.178, 21.884], radius: 3.0}
      - {center: [33.012, 16.03, 12.448], radius: 3.0}
      - {center: [28.427, 19.07, 21.235], radius: 3.0}
      - {center: [34.488, 10.758, 17.855], radius: 3.0}
      - {center: [29.43, 19.721, 13.31], radius: 3.0}
      - {center: [29.903, 14.485, 23.695], radius: 3.0}
      - {center: [33.847, 12.406, 12.556], radius: 3.0}
      - {center: [26.637, 20.623, 18.257], radius: 3.0}
      - {center: [32.659, 9.908, 21.179], radius: 3.0}
    oracle: {waypoints: [[14.538, 5.632, 11.997], [31.25, 18.75, 7.75], [32.75, 20.25, 8.75], [40.75, 24.75, 16.75], [43.205, 24.583, 19.397]], planned_length: 39.8009, driven_length: 38.9062, optimal_time: 12.9687, step_limit: 78, oracle_steps: 44, min_clearance: 2.6802, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5201, average_visibility: 6.7929, dispersion: 0.8157, characteristic_dimension: 9.5804, tortuosity: 1.1322, score: 0.2929}
  - name: bowl-easy-044
    dim: 3
    family: bowl
    tier: easy
    step_limit: 80
    start: {position: [10.831, 20.091, 34.859], heading: 0.749, pitch: 0.0}
    target: {center: [41.809, 37.519, 35.612], radius: 2.0}
    obstacles:
      - {center: [30.677, 28.11, 34.124], radius: 3.0}
      - {center: [28.738, 31.01, 35.0], radius: 3.0}
      - {center: [30.766, 26.8, 37.183], radius: 3.0}
      - {center: [29.435, 28.906, 31.409], radius: 3.0}
      - {center: [27.959, 30.725, 38.227], radius: 3.0}
      - {center: [31.238, 24.555, 34.336], radius: 3.0}
      - {center: [26.91, 31.823, 32.346], radius: 3.0}
      - {center: [29.13, 27.036, 40.012], radius: 3.0}
      - {center: [29.762, 25.826, 30.246], radius: 3.0}
      - {center: [25.508, 32.591, 36.848], radius: 3.0}
      - {center: [30.582, 23.04, 37.372], radius: 3.0}
      - {center: [26.628, 29.903, 29.381], radius: 3.0}
      - {center: [26.426, 29.251, 41.002], radius: 3.0}
      - {center: [30.169, 22.483, 31.828], radius: 3.0}
      - {center: [23.928, 32.998, 33.41], radius: 3.0}
      - {center: [28.646, 23.789, 40.659], radius: 3.0}
    oracle: {waypoints: [[10.831, 20.091, 34.859], [20.25, 36.75, 35.75], [23.25, 38.25, 35.75], [41.809, 37.519, 35.612]], planned_length: 41.0861, driven_length: 39.6274, optimal_time: 13.2091, step_limit: 80, oracle_steps: 42, min_clearance: 2.4446, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5221, average_visibility: 6.8281, dispersion: 0.6908, characteristic_dimension: 9.7246, tortuosity: 1.1557, score: 0.2897}
  - name: bowl-easy-045
    dim: 3
    family: bowl
    tier: easy
    step_limit: 81
    start: {position: [7.485, 5.91, 18.006], heading: 1.363, pitch: 0.0}
    target: {center: [20.899, 38.975, 19.671], radius: 2.0}
    obstacles:
      - {center: [13.952, 26.82, 17.228], radius: 3.0}
      - {center: [14.873, 26.007, 20.608], radius: 3.0}
      - {center: [16.537, 25.305, 15.777], radius: 3.0}
      - {center: [11.248, 27.033, 18.707], radius: 3.0}
      - {center: [17.6, 24.098, 20.445], radius: 3.0}
      - {center: [13.511, 25.822, 13.792], radius: 3.0}
      - {center: [12.065, 25.707, 22.359], radius: 3.0}
      - {center: [18.767, 23.013, 16.492], radius: 3.0}
      - {center: [9.564, 26.506, 15.908], radius: 3.0}
      - {center: [16.041, 23.236, 23.311], radius: 3.0}
      - {center: [15.817, 23.601, 12.492], radius: 3.0}
      - {center: [8.789, 25.754, 21.01], radius: 3.0}
      - {center: [19.424, 21.24, 19.594], radius: 3.0}
      - {center: [10.405, 24.98, 12.621], radius: 3.0}
      - {center: [12.479, 23.263, 24.652], radius: 3.0}
      - {center: [18.506, 21.096, 13.762], radius: 3.0}
    oracle: {waypoints: [[7.485, 5.91, 18.006], [20.25, 19.75, 25.25], [21.25, 22.25, 25.25], [21.25, 24.25, 25.25], [20.899, 38.975, 19.671]], planned_length: 40.6164, driven_length: 40.285, optimal_time: 13.4283, step_limit: 81, oracle_steps: 44, min_clearance: 2.8747, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5528, average_visibility: 6.7967, dispersion: 0.9593, characteristic_dimension: 9.5621, tortuosity: 1.137, score: 0.2963}
  - name: bowl-easy-046
    dim: 3
    family: bowl
    tier: easy
    step_limit: 75
    start: {position: [9.251, 27.523, 17.499], heading: -0.272, pitch: 0.0}
    target: {center: [34.595, 11.432, 27.673], radius: 2.0}
    obstacles:
      - {center: [25.485, 17.531, 26.966], radius: 3.0}
      - {center: [24.507, 14.994, 24.613], radius: 3.0}
      - {center: [27.001, 19.506, 24.756], radius: 3.0}
      - {center: [23.111, 16.184, 28.413], radius: 3.0}
      - {center: [25.449, 16.046, 21.594], radius: 3.0}
      - {center: [25.776, 21.013, 27.853], radius: 3.0}
      - {center: [21.663, 13.668, 25.705], radius: 3.0}
      - {center: [27.049, 19.996, 21.517], radius: 3.0}
      - {center: [22.544, 18.897, 30.22], radius: 3.0}
      - {center: [22.803, 14.016, 21.078], radius: 3.0}
      - {center: [26.624, 23.213, 25.327], radius: 3.0}
      - {center: [19.758, 14.863, 28.443], radius: 3.0}
      - {center: [25.414, 18.183, 18.827], radius: 3.0}
      - {center: [23.416, 22.494, 29.844], radius: 3.0}
      - {center: [19.74, 12.893, 23.039], radius: 3.0}
      - {center: [26.69, 23.322, 21.441], radius: 3.0}
    oracle: {waypoints: [[9.251, 27.523, 17.499], [23.25, 14.25, 15.25], [25.25, 12.75, 16.25], [26.75, 11.25, 17.75], [34.595, 11.432, 27.673]], planned_length: 37.3632, driven_length: 37.298, optimal_time: 12.4327, step_limit: 75, oracle_steps: 43, min_clearance: 2.5657, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5108, average_visibility: 6.7911, dispersion: 0.9581, characteristic_dimension: 9.5687, tortuosity: 1.1787, score: 0.3041}
  - name: bowl-easy-047
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [17.747, 40.951, 7.936], heading: -0.878, pitch: 0.0}
    target: {center: [24.081, 8.213, 8.908], radius: 2.0}
    obstacles:
      - {center: [21.318, 19.414, 9.419], radius: 3.0}
      - {center: [18.065, 18.995, 7.943], radius: 3.0}
      - {center: [22.906, 20.146, 6.587], radius: 3.0}
      - {center: [19.444, 19.887, 11.83], radius: 3.0}
      - {center: [18.361, 19.721, 4.704], radius: 3.0}
      - {center: [24.38, 21.289, 9.731], radius: 3.0}
      - {center: [15.817, 19.902, 10.216], radius: 3.0}
      - {center: [22.195, 21.193, 3.565], radius: 3.0}
      - {center: [21.755, 21.655, 13.405], radius: 3.0}
      - {center: [15.155, 20.398, 5.51], radius: 3.0}
      - {center: [25.645, 22.722, 6.852], radius: 3.0}
      - {center: [16.547, 21.409, 13.338], radius: 3.0}
      - {center: [18.991, 21.799, 1.964], radius: 3.0}
      - {center: [24.807, 23.487, 12.323], radius: 3.0}
      - {center: [13.229, 21.392, 8.639], radius: 3.0}
      - {center: [24.441, 23.657, 3.275], radius: 3.0}
    oracle: {waypoints: [[17.747, 40.951, 7.936], [30.25, 25.25, 9.25], [30.75, 22.25, 9.25], [29.75, 19.25, 9.25], [24.081, 8.213, 8.908]], planned_length: 38.7301, driven_length: 37.607, optimal_time: 12.5357, step_limit: 76, oracle_steps: 40, min_clearance: 2.7343, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5085, average_visibility: 6.8253, dispersion: 0.8675, characteristic_dimension: 9.5434, tortuosity: 1.161, score: 0.2988}
  - name: bowl-easy-048
    dim: 3
    family: bowl
    tier: easy
    step_limit: 76
    start: {position: [41.786, 19.59, 33.002], heading: 2.548, pitch: 0.0}
    target: {center: [11.523, 31.434, 40.105], radius: 2.0}
    obstacles:
      - {center: [21.118, 25.118, 37.686], radius: 3.0}
      - {center: [22.673, 26.687, 40.523], radius: 3.0}
      - {center: [22.042, 27.41, 35.456], radius: 3.0}
      - {center: [21.47, 22.743, 39.631], radius: 3.0}
      - {center: [24.284, 29.376, 39.391], radius: 3.0}
      - {center: [21.267, 24.049, 34.246], radius: 3.0}
      - {center: [23.594, 24.275, 42.614], radius: 3.0}
      - {center: [24.275, 29.789, 35.149], radius: 3.0}
      - {center: [21.407, 20.566, 37.14], radius: 3.0}
      - {center: [25.936, 28.416, 42.173], radius: 3.0}
      - {center: [22.929, 26.114, 32.029], radius: 3.0}
      - {center: [23.448, 20.801, 41.933], radius: 3.0}
      - {center: [26.707, 31.069, 37.524], radius: 3.0}
      - {center: [22.011, 20.796, 33.476], radius: 3.0}
      - {center: [26.493, 25.177, 44.093], radius: 3.0}
      - {center: [25.473, 29.054, 32.112], radius: 3.0}
    oracle: {waypoints: [[41.786, 19.59, 33.002], [28.25, 34.25, 32.75], [24.75, 34.75, 32.75], [23.25, 34.75, 32.75], [21.25, 34.75, 34.75], [11.523, 31.434, 40.105]], planned_length: 39.4072, driven_length: 37.8941, optimal_time: 12.6314, step_limit: 76, oracle_steps: 44, min_clearance: 2.4905, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.7828, dispersion: 0.8134, characteristic_dimension: 9.5184, tortuosity: 1.1846, score: 0.3024}
  - name: bowl-easy-049
    dim: 3
    family: bowl
    tier: easy
    step_limit: 73
    start: {position: [36.709, 22.671, 35.118], heading: -2.373, pitch: 0.0}
    target: {center: [5.957, 13.535, 30.389], radius: 2.0}
    obstacles:
      - {center: [17.598, 17.387, 33.137], radius: 3.0}
      - {center: [16.741, 20.816, 33.801], radius: 3.0}
      - {center: [18.477, 17.846, 29.959], radius: 3.0}
      - {center: [17.87, 17.542, 36.21], radius: 3.0}
      - {center: [17.441, 22.55, 31.042], radius: 3.0}
      - {center: [19.855, 14.957, 31.725], radius: 3.0}
      - {center: [17.392, 21.402, 37.006], radius: 3.0}
      - {center: [19.371, 20.3, 27.98], radius: 3.0}
      - {center: [19.947, 14.967, 36.255], radius: 3.0}
      - {center: [17.716, 24.735, 33.598], radius: 3.0}
      - {center: [21.387, 15.782, 28.74], radius: 3.0}
      - {center: [19.036, 19.166, 39.209], radius: 3.0}
      - {center: [19.534, 23.879, 28.577], radius: 3.0}
      - {center: [22.135, 13.353, 33.715], radius: 3.0}
      - {center: [18.511, 24.573, 37.317], radius: 3.0}
      - {center: [22.096, 18.944, 26.59], radius: 3.0}
    oracle: {waypoints: [[36.709, 22.671, 35.118], [24.25, 10.75, 28.75], [22.25, 10.25, 28.75], [18.25, 10.25, 28.75], [5.957, 13.535, 30.389]], planned_length: 37.2728, driven_length: 36.1854, optimal_time: 12.0618, step_limit: 73, oracle_steps: 40, min_clearance: 2.6248, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5324, average_visibility: 6.7884, dispersion: 0.9316, characteristic_dimension: 9.5327, tortuosity: 1.1494, score: 0.299}
