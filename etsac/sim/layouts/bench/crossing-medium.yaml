layouts:
  - name: crossing-medium-000
    dim: 2
    family: crossing
    tier: medium
    step_limit: 66
    start: {position: [15.98, 43.168], heading: -1.714}
    target: {center: [26.296, 10.385], radius: 2.0}
    obstacles:
      - {center: [12.565, 32.491], radius: 2.033, velocity: [0.715, 0.225]}
      - {center: [16.753, 24.384], radius: 2.569, velocity: [0.715, 0.225]}
      - {center: [12.605, 14.108], radius: 2.756, velocity: [0.715, 0.225]}
    oracle: {waypoints: [[15.98, 43.168], [26.296, 10.385]], planned_length: 34.3678, driven_length: 32.8617, optimal_time: 10.9539, step_limit: 66, oracle_steps: 53, min_clearance: 2.0762, buffer: 1.0}
    metrics: {closest_obstacle: 2.0205, average_visibility: 6.6723, dispersion: 1.9281, characteristic_dimension: 9.0338, tortuosity: 1.0, score: 0.3289}
  - name: crossing-medium-001
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [13.501, 22.312], heading: 1.047}
    target: {center: [36.813, 42.814], radius: 2.0}
    obstacles:
      - {center: [18.494, 35.247], radius: 2.518, velocity: [0.495, -0.563]}
      - {center: [28.778, 30.152], radius: 2.423, velocity: [-0.495, 0.563]}
      - {center: [22.888, 45.406], radius: 2.978, velocity: [0.495, -0.563]}
    oracle: {waypoints: [[13.501, 22.312], [36.813, 42.814]], planned_length: 31.0448, driven_length: 29.1877, optimal_time: 9.7292, step_limit: 59, oracle_steps: 51, min_clearance: 2.0242, buffer: 1.0}
    metrics: {closest_obstacle: 1.9486, average_visibility: 6.5722, dispersion: 2.1746, characteristic_dimension: 8.9487, tortuosity: 1.0, score: 0.3421}
  - name: crossing-medium-002
    dim: 2
    family: crossing
    tier: medium
    step_limit: 58
    start: {position: [36.878, 10.736], heading: 1.913}
    target: {center: [39.445, 41.118], radius: 2.0}
    obstacles:
      - {center: [34.644, 24.417], radius: 2.023, velocity: [0.498, -0.042]}
      - {center: [40.847, 28.887], radius: 2.778, velocity: [-0.498, 0.042]}
    oracle: {waypoints: [[36.878, 10.736], [39.445, 41.118]], planned_length: 30.4903, driven_length: 28.8607, optimal_time: 9.6202, step_limit: 58, oracle_steps: 46, min_clearance: 2.1152, buffer: 1.0}
    metrics: {closest_obstacle: 2.0274, average_visibility: 6.6812, dispersion: 1.935, characteristic_dimension: 6.7816, tortuosity: 1.0, score: 0.3695}
  - name: crossing-medium-003
    dim: 2
    family: crossing
    tier: medium
    step_limit: 57
    start: {position: [28.775, 16.613], heading: 2.476}
    target: {center: [8.137, 38.511], radius: 2.0}
    obstacles:
      - {center: [19.371, 23.789], radius: 2.967, velocity: [0.546, 0.514]}
      - {center: [23.646, 32.731], radius: 2.604, velocity: [-0.546, -0.514]}
      - {center: [5.345, 25.223], radius: 2.135, velocity: [0.546, 0.514]}
    oracle: {waypoints: [[28.775, 16.613], [8.137, 38.511]], planned_length: 30.0907, driven_length: 28.397, optimal_time: 9.4657, step_limit: 57, oracle_steps: 48, min_clearance: 2.1431, buffer: 1.0}
    metrics: {closest_obstacle: 2.0681, average_visibility: 6.5016, dispersion: 2.4426, characteristic_dimension: 8.4545, tortuosity: 1.0, score: 0.3555}
  - name: crossing-medium-004
    dim: 2
    family: crossing
    tier: medium
    step_limit: 58
    start: {position: [12.031, 27.042], heading: 0.716}
    target: {center: [40.848, 36.782], radius: 2.0}
    obstacles:
      - {center: [24.493, 23.328], radius: 2.329, velocity: [-0.32, 0.947]}
      - {center: [21.465, 38.213], radius: 2.648, velocity: [0.32, -0.947]}
      - {center: [28.847, 26.33], radius: 2.152, velocity: [-0.32, 0.947]}
      - {center: [26.291, 42.695], radius: 2.606, velocity: [0.32, -0.947]}
      - {center: [28.485, 47.209], radius: 2.214, velocity: [0.32, -0.947]}
    oracle: {waypoints: [[12.031, 27.042], [40.848, 36.782]], planned_length: 30.4185, driven_length: 28.7508, optimal_time: 9.5836, step_limit: 58, oracle_steps: 44, min_clearance: 2.1407, buffer: 1.0}
    metrics: {closest_obstacle: 2.0012, average_visibility: 6.3858, dispersion: 2.374, characteristic_dimension: 5.4961, tortuosity: 1.0, score: 0.4133}
  - name: crossing-medium-005
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [27.113, 31.202], heading: -2.222}
    target: {center: [6.692, 5.319], radius: 2.0}
    obstacles:
      - {center: [19.513, 25.451], radius: 2.685, velocity: [0.785, -0.619]}
      - {center: [11.859, 24.893], radius: 2.257, velocity: [0.785, -0.619]}
      - {center: [22.231, 13.012], radius: 2.403, velocity: [-0.785, 0.619]}
      - {center: [5.351, 19.67], radius: 2.632, velocity: [0.785, -0.619]}
      - {center: [22.509, 3.492], radius: 2.26, velocity: [-0.785, 0.619]}
    oracle: {waypoints: [[27.113, 31.202], [6.692, 5.319]], planned_length: 32.9689, driven_length: 31.7124, optimal_time: 10.5708, step_limit: 64, oracle_steps: 44, min_clearance: 2.0758, buffer: 1.0}
    metrics: {closest_obstacle: 1.9171, average_visibility: 6.3782, dispersion: 3.6992, characteristic_dimension: 6.6683, tortuosity: 1.0, score: 0.4284}
  - name: crossing-medium-006
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [39.753, 38.764], heading: -2.449}
    target: {center: [25.193, 11.457], radius: 2.0}
    obstacles:
      - {center: [30.325, 32.422], radius: 2.944, velocity: [0.882, -0.47]}
      - {center: [26.485, 31.773], radius: 2.285, velocity: [0.882, -0.47]}
      - {center: [22.446, 28.459], radius: 2.951, velocity: [0.882, -0.47]}
      - {center: [40.147, 17.212], radius: 2.487, velocity: [-0.882, 0.47]}
      - {center: [40.872, 11.057], radius: 2.801, velocity: [-0.882, 0.47]}
    oracle: {waypoints: [[39.753, 38.764], [25.193, 11.457]], planned_length: 30.9462, driven_length: 29.81, optimal_time: 9.9367, step_limit: 60, oracle_steps: 45, min_clearance: 2.1548, buffer: 1.0}
    metrics: {closest_obstacle: 1.9829, average_visibility: 6.1805, dispersion: 2.544, characteristic_dimension: 6.0318, tortuosity: 1.0, score: 0.4143}
  - name: crossing-medium-007
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [11.982, 25.256], heading: -0.475}
    target: {center: [36.635, 6.478], radius: 2.0}
    obstacles:
      - {center: [24.789, 19.149], radius: 2.745, velocity: [-0.303, -0.398]}
      - {center: [23.674, 9.026], radius: 2.144, velocity: [0.303, 0.398]}
    oracle: {waypoints: [[11.982, 25.256], [36.635, 6.478]], planned_length: 30.9901, driven_length: 29.383, optimal_time: 9.7943, step_limit: 59, oracle_steps: 51, min_clearance: 2.0596, buffer: 1.0}
    metrics: {closest_obstacle: 2.0005, average_visibility: 6.581, dispersion: 2.0, characteristic_dimension: 6.3816, tortuosity: 1.0, score: 0.3823}
  - name: crossing-medium-008
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [9.12, 22.806], heading: -0.244}
    target: {center: [43.434, 13.769], radius: 2.0}
    obstacles:
      - {center: [24.064, 27.045], radius: 2.867, velocity: [-0.191, -0.725]}
      - {center: [30.314, 25.998], radius: 2.324, velocity: [-0.191, -0.725]}
      - {center: [34.979, 27.634], radius: 2.713, velocity: [-0.191, -0.725]}
    oracle: {waypoints: [[9.12, 22.806], [43.434, 13.769]], planned_length: 35.4841, driven_length: 33.8988, optimal_time: 11.2996, step_limit: 68, oracle_steps: 56, min_clearance: 2.0575, buffer: 1.0}
    metrics: {closest_obstacle: 1.9884, average_visibility: 6.6141, dispersion: 1.5105, characteristic_dimension: 8.9925, tortuosity: 1.0, score: 0.3221}
  - name: crossing-medium-009
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [41.413, 5.268], heading: 1.651}
    target: {center: [34.3, 37.097], radius: 2.0}
    obstacles:
      - {center: [46.332, 16.14], radius: 2.237, velocity: [-0.976, -0.218]}
      - {center: [43.418, 20.153], radius: 2.766, velocity: [-0.976, -0.218]}
      - {center: [47.328, 25.276], radius: 2.672, velocity: [-0.976, -0.218]}
      - {center: [47.703, 27.697], radius: 2.297, velocity: [-0.976, -0.218]}
      - {center: [23.654, 25.762], radius: 2.062, velocity: [0.976, 0.218]}
    oracle: {waypoints: [[41.413, 5.268], [34.3, 37.097]], planned_length: 32.6141, driven_length: 31.4013, optimal_time: 10.4671, step_limit: 63, oracle_steps: 46, min_clearance: 2.1517, buffer: 1.0}
    metrics: {closest_obstacle: 1.967, average_visibility: 6.5666, dispersion: 2.3636, characteristic_dimension: 8.6057, tortuosity: 1.0, score: 0.3526}
  - name: crossing-medium-010
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [41.534, 40.379], heading: -2.077}
    target: {center: [21.415, 17.592], radius: 2.0}
    obstacles:
      - {center: [29.147, 37.816], radius: 2.13, velocity: [0.75, -0.662]}
      - {center: [29.282, 33.463], radius: 2.992, velocity: [0.75, -0.662]}
      - {center: [35.756, 23.823], radius: 2.41, velocity: [-0.75, 0.662]}
      - {center: [23.368, 31.592], radius: 2.051, velocity: [0.75, -0.662]}
      - {center: [34.653, 17.481], radius: 2.785, velocity: [-0.75, 0.662]}
    oracle: {waypoints: [[41.534, 40.379], [21.415, 17.592]], planned_length: 30.3977, driven_length: 29.3744, optimal_time: 9.7915, step_limit: 59, oracle_steps: 44, min_clearance: 2.1359, buffer: 1.0}
    metrics: {closest_obstacle: 2.0269, average_visibility: 6.7367, dispersion: 2.374, characteristic_dimension: 9.0521, tortuosity: 1.0, score: 0.3377}
  - name: crossing-medium-011
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [20.443, 12.014], heading: 1.606}
    target: {center: [14.349, 42.779], radius: 2.0}
    obstacles:
      - {center: [19.686, 26.228], radius: 2.854, velocity: [-0.49, -0.097]}
      - {center: [22.617, 33.714], radius: 2.135, velocity: [-0.49, -0.097]}
    oracle: {waypoints: [[20.443, 12.014], [14.349, 42.779]], planned_length: 31.3627, driven_length: 30.2897, optimal_time: 10.0966, step_limit: 61, oracle_steps: 52, min_clearance: 2.0292, buffer: 1.0}
    metrics: {closest_obstacle: 1.9371, average_visibility: 6.6063, dispersion: 1.9213, characteristic_dimension: 8.9573, tortuosity: 1.0, score: 0.3351}
  - name: crossing-medium-012
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [37.199, 11.509], heading: 1.521}
    target: {center: [30.558, 43.732], radius: 2.0}
    obstacles:
      - {center: [39.647, 23.076], radius: 2.063, velocity: [-0.979, -0.202]}
      - {center: [27.077, 22.889], radius: 2.186, velocity: [0.979, 0.202]}
      - {center: [23.587, 26.73], radius: 2.367, velocity: [0.979, 0.202]}
      - {center: [46.149, 36.064], radius: 2.478, velocity: [-0.979, -0.202]}
      - {center: [15.247, 33.668], radius: 2.841, velocity: [0.979, 0.202]}
    oracle: {waypoints: [[37.199, 11.509], [30.558, 43.732]], planned_length: 32.9002, driven_length: 31.0653, optimal_time: 10.3551, step_limit: 63, oracle_steps: 50, min_clearance: 2.0926, buffer: 1.0}
    metrics: {closest_obstacle: 1.9409, average_visibility: 6.3483, dispersion: 2.8722, characteristic_dimension: 7.0562, tortuosity: 1.0, score: 0.4006}
  - name: crossing-medium-013
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [15.845, 44.749], heading: -1.428}
    target: {center: [20.717, 10.134], radius: 2.0}
    obstacles:
      - {center: [22.146, 31.892], radius: 2.494, velocity: [-0.743, -0.105]}
      - {center: [13.067, 23.352], radius: 2.962, velocity: [0.743, 0.105]}
      - {center: [32.802, 19.948], radius: 2.86, velocity: [-0.743, -0.105]}
    oracle: {waypoints: [[15.845, 44.749], [20.717, 10.134]], planned_length: 34.9562, driven_length: 33.2981, optimal_time: 11.0994, step_limit: 67, oracle_steps: 56, min_clearance: 2.0679, buffer: 1.0}
    metrics: {closest_obstacle: 1.9695, average_visibility: 6.5369, dispersion: 2.3404, characteristic_dimension: 8.3005, tortuosity: 1.0, score: 0.3583}
  - name: crossing-medium-014
    dim: 2
    family: crossing
    tier: medium
    step_limit: 66
    start: {position: [44.83, 16.736], heading: -2.623}
    target: {center: [11.854, 9.556], radius: 2.0}
    obstacles:
      - {center: [36.611, 8.488], radius: 2.095, velocity: [-0.213, 0.977]}
      - {center: [28.995, 22.289], radius: 2.766, velocity: [0.213, -0.977]}
      - {center: [29.365, 2.246], radius: 2.064, velocity: [-0.213, 0.977]}
      - {center: [22.436, 20.756], radius: 2.231, velocity: [0.213, -0.977]}
      - {center: [21.781, 2.035], radius: 2.035, velocity: [-0.213, 0.977]}
    oracle: {waypoints: [[44.83, 16.736], [11.854, 9.556]], planned_length: 33.7486, driven_length: 32.5457, optimal_time: 10.8486, step_limit: 66, oracle_steps: 47, min_clearance: 2.0749, buffer: 1.0}
    metrics: {closest_obstacle: 1.9623, average_visibility: 6.5395, dispersion: 2.5441, characteristic_dimension: 6.6742, tortuosity: 1.0, score: 0.3931}
  - name: crossing-medium-015
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [31.558, 38.175], heading: -1.989}
    target: {center: [5.972, 18.569], radius: 2.0}
    obstacles:
      - {center: [28.373, 27.139], radius: 2.014, velocity: [-0.456, 0.595]}
      - {center: [12.631, 31.927], radius: 2.34, velocity: [0.456, -0.595]}
      - {center: [18.855, 14.075], radius: 2.649, velocity: [-0.456, 0.595]}
    oracle: {waypoints: [[31.558, 38.175], [5.972, 18.569]], planned_length: 32.2341, driven_length: 31.1243, optimal_time: 10.3748, step_limit: 63, oracle_steps: 52, min_clearance: 2.0343, buffer: 1.0}
    metrics: {closest_obstacle: 1.9176, average_visibility: 6.656, dispersion: 2.3385, characteristic_dimension: 8.9225, tortuosity: 1.0, score: 0.3454}
  - name: crossing-medium-016
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [17.072, 44.474], heading: -2.088}
    target: {center: [7.665, 10.334], radius: 2.0}
    obstacles:
      - {center: [17.154, 34.672], radius: 2.69, velocity: [-0.723, 0.199]}
      - {center: [22.436, 23.837], radius: 2.882, velocity: [-0.723, 0.199]}
      - {center: [22.098, 14.767], radius: 2.525, velocity: [-0.723, 0.199]}
    oracle: {waypoints: [[17.072, 44.474], [7.665, 10.334]], planned_length: 35.4123, driven_length: 33.6884, optimal_time: 11.2295, step_limit: 68, oracle_steps: 58, min_clearance: 2.1263, buffer: 1.0}
    metrics: {closest_obstacle: 2.0174, average_visibility: 6.5534, dispersion: 2.4755, characteristic_dimension: 9.0328, tortuosity: 1.0, score: 0.3461}
  - name: crossing-medium-017
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [41.161, 31.172], heading: -2.494}
    target: {center: [8.876, 23.692], radius: 2.0}
    obstacles:
      - {center: [31.514, 28.236], radius: 2.13, velocity: [-0.113, 0.487]}
      - {center: [20.929, 19.581], radius: 2.771, velocity: [-0.113, 0.487]}
    oracle: {waypoints: [[41.161, 31.172], [8.876, 23.692]], planned_length: 33.1402, driven_length: 31.6741, optimal_time: 10.558, step_limit: 64, oracle_steps: 56, min_clearance: 2.0332, buffer: 1.0}
    metrics: {closest_obstacle: 1.9637, average_visibility: 6.593, dispersion: 1.8358, characteristic_dimension: 8.9805, tortuosity: 1.0, score: 0.3319}
  - name: crossing-medium-018
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [19.258, 41.656], heading: -1.277}
    target: {center: [34.93, 12.618], radius: 2.0}
    obstacles:
      - {center: [28.975, 36.237], radius: 2.735, velocity: [-0.88, -0.475]}
      - {center: [18.901, 26.118], radius: 2.267, velocity: [0.88, 0.475]}
      - {center: [17.106, 21.169], radius: 2.71, velocity: [0.88, 0.475]}
      - {center: [38.026, 27.899], radius: 2.245, velocity: [-0.88, -0.475]}
      - {center: [18.719, 13.461], radius: 2.92, velocity: [0.88, 0.475]}
    oracle: {waypoints: [[19.258, 41.656], [34.93, 12.618]], planned_length: 32.9972, driven_length: 31.7929, optimal_time: 10.5976, step_limit: 64, oracle_steps: 49, min_clearance: 2.1339, buffer: 1.0}
    metrics: {closest_obstacle: 1.9807, average_visibility: 6.4697, dispersion: 2.812, characteristic_dimension: 8.984, tortuosity: 1.0, score: 0.3592}
  - name: crossing-medium-019
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [42.358, 14.081], heading: 2.497}
    target: {center: [17.056, 37.689], radius: 2.0}
    obstacles:
      - {center: [37.608, 23.89], radius: 2.436, velocity: [-0.512, -0.548]}
      - {center: [32.661, 30.186], radius: 2.721, velocity: [-0.512, -0.548]}
      - {center: [16.222, 25.114], radius: 2.016, velocity: [0.512, 0.548]}
    oracle: {waypoints: [[42.358, 14.081], [17.056, 37.689]], planned_length: 34.6053, driven_length: 33.6051, optimal_time: 11.2017, step_limit: 68, oracle_steps: 47, min_clearance: 2.1447, buffer: 1.0}
    metrics: {closest_obstacle: 2.0392, average_visibility: 6.6072, dispersion: 2.3571, characteristic_dimension: 9.0942, tortuosity: 1.0, score: 0.3397}
  - name: crossing-medium-020
    dim: 2
    family: crossing
    tier: medium
    step_limit: 69
    start: {position: [10.049, 36.238], heading: 0.604}
    target: {center: [44.775, 43.589], radius: 2.0}
    obstacles:
      - {center: [19.116, 43.229], radius: 2.121, velocity: [0.155, -0.734]}
      - {center: [28.362, 47.153], radius: 2.847, velocity: [0.155, -0.734]}
      - {center: [32.837, 47.288], radius: 2.712, velocity: [0.155, -0.734]}
    oracle: {waypoints: [[10.049, 36.238], [44.775, 43.589]], planned_length: 35.4955, driven_length: 34.0891, optimal_time: 11.363, step_limit: 69, oracle_steps: 49, min_clearance: 2.0804, buffer: 1.0}
    metrics: {closest_obstacle: 1.9692, average_visibility: 6.6807, dispersion: 1.9301, characteristic_dimension: 8.9957, tortuosity: 1.0, score: 0.3313}
  - name: crossing-medium-021
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [11.457, 14.005], heading: 0.764}
    target: {center: [41.246, 28.771], radius: 2.0}
    obstacles:
      - {center: [23.126, 13.759], radius: 2.327, velocity: [-0.444, 0.896]}
      - {center: [19.036, 27.764], radius: 2.5, velocity: [0.444, -0.896]}
      - {center: [31.461, 12.026], radius: 2.364, velocity: [-0.444, 0.896]}
      - {center: [24.78, 35.066], radius: 2.791, velocity: [0.444, -0.896]}
      - {center: [39.029, 12.98], radius: 2.152, velocity: [-0.444, 0.896]}
    oracle: {waypoints: [[11.457, 14.005], [41.246, 28.771]], planned_length: 33.2478, driven_length: 31.6459, optimal_time: 10.5486, step_limit: 64, oracle_steps: 47, min_clearance: 2.0289, buffer: 1.0}
    metrics: {closest_obstacle: 1.8585, average_visibility: 6.329, dispersion: 3.5075, characteristic_dimension: 6.0959, tortuosity: 1.0, score: 0.4375}
  - name: crossing-medium-022
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [42.598, 36.07], heading: -1.435}
    target: {center: [40.184, 5.463], radius: 2.0}
    obstacles:
      - {center: [34.169, 27.347], radius: 2.332, velocity: [0.997, -0.079]}
      - {center: [47.67, 21.777], radius: 2.33, velocity: [-0.997, 0.079]}
      - {center: [47.286, 18.347], radius: 2.714, velocity: [-0.997, 0.079]}
      - {center: [47.277, 15.07], radius: 2.723, velocity: [-0.997, 0.079]}
      - {center: [47.342, 12.162], radius: 2.658, velocity: [-0.997, 0.079]}
    oracle: {waypoints: [[42.598, 36.07], [40.184, 5.463]], planned_length: 30.702, driven_length: 29.6864, optimal_time: 9.8955, step_limit: 60, oracle_steps: 46, min_clearance: 2.1744, buffer: 1.0}
    metrics: {closest_obstacle: 2.0078, average_visibility: 6.7462, dispersion: 1.7097, characteristic_dimension: 9.0318, tortuosity: 1.0, score: 0.3219}
  - name: crossing-medium-023
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [14.261, 13.983], heading: 0.89}
    target: {center: [26.951, 41.893], radius: 2.0}
    obstacles:
      - {center: [16.559, 25.534], radius: 2.194, velocity: [0.683, -0.31]}
      - {center: [28.802, 25.935], radius: 2.071, velocity: [-0.683, 0.31]}
      - {center: [33.781, 28.466], radius: 2.19, velocity: [-0.683, 0.31]}
    oracle: {waypoints: [[14.261, 13.983], [26.951, 41.893]], planned_length: 30.6595, driven_length: 29.6654, optimal_time: 9.8885, step_limit: 60, oracle_steps: 52, min_clearance: 2.0989, buffer: 1.0}
    metrics: {closest_obstacle: 1.9588, average_visibility: 6.556, dispersion: 2.0161, characteristic_dimension: 9.0002, tortuosity: 1.0, score: 0.3373}
  - name: crossing-medium-024
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [40.178, 23.176], heading: 2.62}
    target: {center: [11.121, 39.29], radius: 2.0}
    obstacles:
      - {center: [34.51, 32.512], radius: 2.258, velocity: [-0.485, -0.875]}
      - {center: [30.814, 36.295], radius: 2.376, velocity: [-0.485, -0.875]}
      - {center: [17.464, 21.143], radius: 2.708, velocity: [0.485, 0.875]}
      - {center: [14.952, 21.571], radius: 2.064, velocity: [0.485, 0.875]}
      - {center: [24.179, 45.569], radius: 2.107, velocity: [-0.485, -0.875]}
    oracle: {waypoints: [[40.178, 23.176], [11.121, 39.29]], planned_length: 33.226, driven_length: 31.3111, optimal_time: 10.437, step_limit: 63, oracle_steps: 49, min_clearance: 2.0501, buffer: 1.0}
    metrics: {closest_obstacle: 1.9646, average_visibility: 6.5628, dispersion: 2.0597, characteristic_dimension: 8.9774, tortuosity: 1.0, score: 0.3384}
  - name: crossing-medium-025
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [14.742, 41.886], heading: -1.079}
    target: {center: [28.845, 14.341], radius: 2.0}
    obstacles:
      - {center: [22.857, 32.135], radius: 2.051, velocity: [-0.668, -0.342]}
      - {center: [16.768, 22.452], radius: 2.379, velocity: [0.668, 0.342]}
      - {center: [33.357, 28.544], radius: 2.6, velocity: [-0.668, -0.342]}
    oracle: {waypoints: [[14.742, 41.886], [28.845, 14.341]], planned_length: 30.9455, driven_length: 29.897, optimal_time: 9.9657, step_limit: 60, oracle_steps: 51, min_clearance: 2.1156, buffer: 0.5}
    metrics: {closest_obstacle: 1.9562, average_visibility: 6.592, dispersion: 2.192, characteristic_dimension: 7.9401, tortuosity: 1.0, score: 0.36}
  - name: crossing-medium-026
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [22.807, 37.671], heading: -2.084}
    target: {center: [7.576, 8.085], radius: 2.0}
    obstacles:
      - {center: [12.462, 27.093], radius: 2.354, velocity: [0.445, -0.229]}
      - {center: [17.337, 14.343], radius: 2.834, velocity: [-0.445, 0.229]}
    oracle: {waypoints: [[22.807, 37.671], [7.576, 8.085]], planned_length: 33.2763, driven_length: 31.4008, optimal_time: 10.4669, step_limit: 63, oracle_steps: 53, min_clearance: 2.0705, buffer: 1.0}
    metrics: {closest_obstacle: 1.9749, average_visibility: 6.5967, dispersion: 1.8963, characteristic_dimension: 8.5139, tortuosity: 1.0, score: 0.3414}
  - name: crossing-medium-027
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [14.513, 10.507], heading: 1.932}
    target: {center: [14.874, 44.795], radius: 2.0}
    obstacles:
      - {center: [10.693, 20.06], radius: 2.021, velocity: [1.0, -0.011]}
      - {center: [7.21, 24.539], radius: 2.231, velocity: [1.0, -0.011]}
      - {center: [25.249, 27.746], radius: 2.35, velocity: [-1.0, 0.011]}
      - {center: [26.662, 33.405], radius: 2.673, velocity: [-1.0, 0.011]}
      - {center: [2.319, 36.475], radius: 2.319, velocity: [1.0, -0.011]}
    oracle: {waypoints: [[14.513, 10.507], [14.874, 44.795]], planned_length: 34.2899, driven_length: 33.0095, optimal_time: 11.0032, step_limit: 67, oracle_steps: 47, min_clearance: 2.0782, buffer: 1.0}
    metrics: {closest_obstacle: 1.9787, average_visibility: 6.4277, dispersion: 2.9065, characteristic_dimension: 7.1953, tortuosity: 1.0, score: 0.3953}
  - name: crossing-medium-028
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [29.246, 41.684], heading: -1.059}
    target: {center: [31.726, 8.387], radius: 2.0}
    obstacles:
      - {center: [38.483, 31.525], radius: 2.354, velocity: [-0.997, -0.074]}
      - {center: [21.888, 26.913], radius: 2.509, velocity: [0.997, 0.074]}
      - {center: [38.798, 25.321], radius: 2.424, velocity: [-0.997, -0.074]}
      - {center: [42.398, 20.945], radius: 2.307, velocity: [-0.997, -0.074]}
      - {center: [15.11, 15.011], radius: 2.19, velocity: [0.997, 0.074]}
    oracle: {waypoints: [[29.246, 41.684], [31.726, 8.387]], planned_length: 33.3892, driven_length: 31.8711, optimal_time: 10.6237, step_limit: 64, oracle_steps: 48, min_clearance: 2.0689, buffer: 1.0}
    metrics: {closest_obstacle: 1.9643, average_visibility: 6.4912, dispersion: 2.9185, characteristic_dimension: 6.6856, tortuosity: 1.0, score: 0.4036}
  - name: crossing-medium-029
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [8.784, 39.283], heading: -1.384}
    target: {center: [29.4, 14.142], radius: 2.0}
    obstacles:
      - {center: [10.345, 28.388], radius: 2.54, velocity: [0.773, 0.634]}
      - {center: [9.592, 23.233], radius: 2.208, velocity: [0.773, 0.634]}
      - {center: [28.529, 32.765], radius: 2.048, velocity: [-0.773, -0.634]}
      - {center: [31.011, 31.861], radius: 2.456, velocity: [-0.773, -0.634]}
      - {center: [14.63, 11.44], radius: 2.65, velocity: [0.773, 0.634]}
    oracle: {waypoints: [[8.784, 39.283], [29.4, 14.142]], planned_length: 32.5129, driven_length: 31.124, optimal_time: 10.3747, step_limit: 63, oracle_steps: 47, min_clearance: 2.1298, buffer: 1.0}
    metrics: {closest_obstacle: 1.9915, average_visibility: 6.4128, dispersion: 2.6515, characteristic_dimension: 6.7831, tortuosity: 1.0, score: 0.3964}
  - name: crossing-medium-030
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [16.363, 33.423], heading: -0.502}
    target: {center: [44.84, 18.64], radius: 2.0}
    obstacles:
      - {center: [26.711, 32.731], radius: 2.612, velocity: [-0.346, -0.666]}
      - {center: [36.627, 33.433], radius: 2.743, velocity: [-0.346, -0.666]}
      - {center: [31.19, 11.448], radius: 2.789, velocity: [0.346, 0.666]}
    oracle: {waypoints: [[16.363, 33.423], [44.84, 18.64]], planned_length: 32.0855, driven_length: 30.411, optimal_time: 10.137, step_limit: 61, oracle_steps: 55, min_clearance: 1.9958, buffer: 1.0}
    metrics: {closest_obstacle: 1.8732, average_visibility: 6.3807, dispersion: 2.6769, characteristic_dimension: 6.916, tortuosity: 1.0, score: 0.3998}
  - name: crossing-medium-031
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [36.284, 16.133], heading: 1.682}
    target: {center: [23.953, 44.222], radius: 2.0}
    obstacles:
      - {center: [34.515, 28.289], radius: 2.191, velocity: [-0.687, -0.301]}
      - {center: [26.214, 28.406], radius: 2.56, velocity: [0.687, 0.301]}
      - {center: [19.629, 33.958], radius: 2.195, velocity: [0.687, 0.301]}
    oracle: {waypoints: [[36.284, 16.133], [23.953, 44.222]], planned_length: 30.6765, driven_length: 29.0441, optimal_time: 9.6814, step_limit: 59, oracle_steps: 40, min_clearance: 2.16, buffer: 1.0}
    metrics: {closest_obstacle: 2.0196, average_visibility: 6.4522, dispersion: 2.7258, characteristic_dimension: 5.0713, tortuosity: 1.0, score: 0.4272}
  - name: crossing-medium-032
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [36.67, 40.131], heading: -2.833}
    target: {center: [13.153, 17.63], radius: 2.0}
    obstacles:
      - {center: [24.7, 38.722], radius: 2.305, velocity: [0.691, -0.723]}
      - {center: [23.077, 34.215], radius: 2.269, velocity: [0.691, -0.723]}
      - {center: [15.455, 36.67], radius: 2.479, velocity: [0.691, -0.723]}
      - {center: [14.857, 34.161], radius: 2.851, velocity: [0.691, -0.723]}
      - {center: [28.256, 13.539], radius: 2.363, velocity: [-0.691, 0.723]}
    oracle: {waypoints: [[36.67, 40.131], [13.153, 17.63]], planned_length: 32.5476, driven_length: 31.1566, optimal_time: 10.3855, step_limit: 63, oracle_steps: 48, min_clearance: 2.0776, buffer: 1.0}
    metrics: {closest_obstacle: 1.8977, average_visibility: 6.5961, dispersion: 2.3485, characteristic_dimension: 8.9073, tortuosity: 1.0, score: 0.3484}
  - name: crossing-medium-033
    dim: 2
    family: crossing
    tier: medium
    step_limit: 57
    start: {position: [27.199, 36.594], heading: -2.447}
    target: {center: [14.496, 9.146], radius: 2.0}
    obstacles:
      - {center: [16.575, 28.144], radius: 2.524, velocity: [0.681, -0.315]}
      - {center: [16.649, 25.096], radius: 2.406, velocity: [0.681, -0.315]}
      - {center: [27.769, 10.647], radius: 2.647, velocity: [-0.681, 0.315]}
    oracle: {waypoints: [[27.199, 36.594], [14.496, 9.146]], planned_length: 30.245, driven_length: 28.4597, optimal_time: 9.4866, step_limit: 57, oracle_steps: 49, min_clearance: 2.1082, buffer: 1.0}
    metrics: {closest_obstacle: 1.9681, average_visibility: 6.5741, dispersion: 1.9344, characteristic_dimension: 8.9813, tortuosity: 1.0, score: 0.3348}
  - name: crossing-medium-034
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [9.123, 10.71], heading: 1.317}
    target: {center: [21.289, 38.858], radius: 2.0}
    obstacles:
      - {center: [16.963, 18.299], radius: 2.692, velocity: [-0.918, 0.397]}
      - {center: [21.855, 19.503], radius: 2.051, velocity: [-0.918, 0.397]}
      - {center: [8.623, 28.506], radius: 2.231, velocity: [0.918, -0.397]}
      - {center: [9.693, 31.384], radius: 2.028, velocity: [0.918, -0.397]}
      - {center: [30.898, 25.959], radius: 2.53, velocity: [-0.918, 0.397]}
    oracle: {waypoints: [[9.123, 10.71], [21.289, 38.858]], planned_length: 30.6647, driven_length: 29.1007, optimal_time: 9.7002, step_limit: 59, oracle_steps: 45, min_clearance: 2.1826, buffer: 1.0}
    metrics: {closest_obstacle: 2.0351, average_visibility: 6.4937, dispersion: 2.5161, characteristic_dimension: 9.0765, tortuosity: 1.0, score: 0.3474}
  - name: crossing-medium-035
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [20.155, 43.317], heading: -1.592}
    target: {center: [15.537, 7.971], radius: 2.0}
    obstacles:
      - {center: [10.23, 33.478], radius: 2.819, velocity: [0.992, -0.13]}
      - {center: [24.884, 28.188], radius: 2.828, velocity: [-0.992, 0.13]}
      - {center: [30.316, 22.259], radius: 2.496, velocity: [-0.992, 0.13]}
      - {center: [31.388, 17.819], radius: 2.941, velocity: [-0.992, 0.13]}
      - {center: [32.23, 15.162], radius: 2.343, velocity: [-0.992, 0.13]}
    oracle: {waypoints: [[20.155, 43.317], [15.537, 7.971]], planned_length: 35.6464, driven_length: 33.8068, optimal_time: 11.2689, step_limit: 68, oracle_steps: 51, min_clearance: 2.1405, buffer: 1.0}
    metrics: {closest_obstacle: 1.9805, average_visibility: 6.4668, dispersion: 2.3194, characteristic_dimension: 8.5605, tortuosity: 1.0, score: 0.3546}
  - name: crossing-medium-036
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [35.756, 12.031], heading: 1.433}
    target: {center: [26.75, 41.296], radius: 2.0}
    obstacles:
      - {center: [30.52, 23.013], radius: 2.287, velocity: [0.478, 0.147]}
      - {center: [22.207, 30.577], radius: 2.93, velocity: [0.478, 0.147]}
    oracle: {waypoints: [[35.756, 12.031], [26.75, 41.296]], planned_length: 30.6194, driven_length: 29.1623, optimal_time: 9.7208, step_limit: 59, oracle_steps: 58, min_clearance: 2.0476, buffer: 1.0}
    metrics: {closest_obstacle: 1.9798, average_visibility: 6.5527, dispersion: 1.9355, characteristic_dimension: 8.9806, tortuosity: 1.0, score: 0.335}
  - name: crossing-medium-037
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [18.911, 14.935], heading: 2.155}
    target: {center: [8.664, 44.436], radius: 2.0}
    obstacles:
      - {center: [18.492, 28.017], radius: 2.796, velocity: [-0.472, -0.164]}
      - {center: [16.9, 37.848], radius: 2.615, velocity: [-0.472, -0.164]}
    oracle: {waypoints: [[18.911, 14.935], [8.664, 44.436]], planned_length: 31.23, driven_length: 29.6602, optimal_time: 9.8867, step_limit: 60, oracle_steps: 53, min_clearance: 2.1005, buffer: 1.0}
    metrics: {closest_obstacle: 2.0409, average_visibility: 6.5993, dispersion: 2.0794, characteristic_dimension: 9.0415, tortuosity: 1.0, score: 0.3339}
  - name: crossing-medium-038
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [30.438, 8.845], heading: 2.889}
    target: {center: [5.092, 26.267], radius: 2.0}
    obstacles:
      - {center: [23.384, 19.87], radius: 2.671, velocity: [-0.425, -0.618]}
      - {center: [21.063, 25.46], radius: 2.139, velocity: [-0.425, -0.618]}
      - {center: [9.012, 15.094], radius: 2.689, velocity: [0.425, 0.618]}
    oracle: {waypoints: [[30.438, 8.845], [5.092, 26.267]], planned_length: 30.7562, driven_length: 29.6177, optimal_time: 9.8726, step_limit: 60, oracle_steps: 47, min_clearance: 2.1519, buffer: 1.0}
    metrics: {closest_obstacle: 2.0445, average_visibility: 6.5494, dispersion: 2.368, characteristic_dimension: 7.5542, tortuosity: 1.0, score: 0.3695}
  - name: crossing-medium-039
    dim: 2
    family: crossing
    tier: medium
    step_limit: 65
    start: {position: [44.192, 9.813], heading: 1.571}
    target: {center: [38.568, 42.892], radius: 2.0}
    obstacles:
      - {center: [41.334, 21.819], radius: 2.171, velocity: [0.493, 0.084]}
      - {center: [34.572, 29.868], radius: 2.621, velocity: [0.493, 0.084]}
    oracle: {waypoints: [[44.192, 9.813], [38.568, 42.892]], planned_length: 33.5537, driven_length: 32.3904, optimal_time: 10.7968, step_limit: 65, oracle_steps: 55, min_clearance: 2.1071, buffer: 1.0}
    metrics: {closest_obstacle: 2.0097, average_visibility: 6.542, dispersion: 2.5294, characteristic_dimension: 9.0301, tortuosity: 1.0, score: 0.3481}
  - name: crossing-medium-040
    dim: 2
    family: crossing
    tier: medium
    step_limit: 66
    start: {position: [12.384, 11.051], heading: 0.119}
    target: {center: [43.242, 25.764], radius: 2.0}
    obstacles:
      - {center: [18.952, 20.526], radius: 2.034, velocity: [0.43, -0.903]}
      - {center: [20.068, 26.019], radius: 2.951, velocity: [0.43, -0.903]}
      - {center: [32.262, 8.81], radius: 2.166, velocity: [-0.43, 0.903]}
      - {center: [37.763, 10.846], radius: 2.792, velocity: [-0.43, 0.903]}
      - {center: [30.267, 32.647], radius: 2.991, velocity: [0.43, -0.903]}
    oracle: {waypoints: [[12.384, 11.051], [43.242, 25.764]], planned_length: 34.1861, driven_length: 32.6347, optimal_time: 10.8782, step_limit: 66, oracle_steps: 51, min_clearance: 2.137, buffer: 1.0}
    metrics: {closest_obstacle: 1.9678, average_visibility: 6.6664, dispersion: 2.3913, characteristic_dimension: 7.3409, tortuosity: 1.0, score: 0.3734}
  - name: crossing-medium-041
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [38.435, 29.095], heading: -2.886}
    target: {center: [5.908, 33.061], radius: 2.0}
    obstacles:
      - {center: [28.704, 24.557], radius: 2.97, velocity: [0.121, 0.993]}
      - {center: [24.856, 22.872], radius: 2.208, velocity: [0.121, 0.993]}
      - {center: [18.657, 18.482], radius: 2.813, velocity: [0.121, 0.993]}
      - {center: [14.63, 17.35], radius: 2.569, velocity: [0.121, 0.993]}
      - {center: [15.96, 44.919], radius: 2.514, velocity: [-0.121, -0.993]}
    oracle: {waypoints: [[38.435, 29.095], [5.908, 33.061]], planned_length: 32.7679, driven_length: 31.2558, optimal_time: 10.4186, step_limit: 63, oracle_steps: 50, min_clearance: 2.1202, buffer: 1.0}
    metrics: {closest_obstacle: 1.9992, average_visibility: 6.44, dispersion: 2.6015, characteristic_dimension: 8.6001, tortuosity: 1.0, score: 0.3611}
  - name: crossing-medium-042
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [42.593, 23.404], heading: 3.099}
    target: {center: [11.87, 32.584], radius: 2.0}
    obstacles:
      - {center: [36.018, 31.561], radius: 2.621, velocity: [-0.286, -0.958]}
      - {center: [26.997, 21.08], radius: 2.963, velocity: [0.286, 0.958]}
      - {center: [28.007, 37.592], radius: 2.997, velocity: [-0.286, -0.958]}
      - {center: [26.505, 39.102], radius: 2.933, velocity: [-0.286, -0.958]}
      - {center: [16.559, 19.016], radius: 2.596, velocity: [0.286, 0.958]}
    oracle: {waypoints: [[42.593, 23.404], [11.87, 32.584]], planned_length: 32.0652, driven_length: 30.1904, optimal_time: 10.0635, step_limit: 61, oracle_steps: 44, min_clearance: 2.1156, buffer: 1.0}
    metrics: {closest_obstacle: 1.9843, average_visibility: 6.4042, dispersion: 3.2462, characteristic_dimension: 7.6187, tortuosity: 1.0, score: 0.3966}
  - name: crossing-medium-043
    dim: 2
    family: crossing
    tier: medium
    step_limit: 62
    start: {position: [9.02, 12.378], heading: 0.793}
    target: {center: [20.306, 42.292], radius: 2.0}
    obstacles:
      - {center: [14.699, 22.995], radius: 2.886, velocity: [-0.468, 0.176]}
      - {center: [10.02, 32.591], radius: 2.705, velocity: [0.468, -0.176]}
    oracle: {waypoints: [[9.02, 12.378], [20.306, 42.292]], planned_length: 31.9722, driven_length: 30.6754, optimal_time: 10.2251, step_limit: 62, oracle_steps: 56, min_clearance: 2.0599, buffer: 1.0}
    metrics: {closest_obstacle: 1.9536, average_visibility: 6.5711, dispersion: 1.907, characteristic_dimension: 8.9546, tortuosity: 1.0, score: 0.3352}
  - name: crossing-medium-044
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [41.948, 15.704], heading: 2.567}
    target: {center: [9.597, 28.129], radius: 2.0}
    obstacles:
      - {center: [30.904, 26.205], radius: 2.62, velocity: [-0.179, -0.467]}
      - {center: [14.88, 18.638], radius: 2.329, velocity: [0.179, 0.467]}
    oracle: {waypoints: [[41.948, 15.704], [9.597, 28.129]], planned_length: 34.655, driven_length: 33.0727, optimal_time: 11.0242, step_limit: 67, oracle_steps: 62, min_clearance: 2.0504, buffer: 1.0}
    metrics: {closest_obstacle: 1.9869, average_visibility: 6.7311, dispersion: 1.5714, characteristic_dimension: 8.9965, tortuosity: 1.0, score: 0.3202}
  - name: crossing-medium-045
    dim: 2
    family: crossing
    tier: medium
    step_limit: 65
    start: {position: [14.81, 38.614], heading: -0.724}
    target: {center: [42.825, 19.96], radius: 2.0}
    obstacles:
      - {center: [26.259, 35.603], radius: 2.004, velocity: [-0.277, -0.416]}
      - {center: [31.729, 22.529], radius: 2.224, velocity: [0.277, 0.416]}
    oracle: {waypoints: [[14.81, 38.614], [42.825, 19.96]], planned_length: 33.6573, driven_length: 32.1027, optimal_time: 10.7009, step_limit: 65, oracle_steps: 53, min_clearance: 2.0562, buffer: 1.0}
    metrics: {closest_obstacle: 1.9706, average_visibility: 6.7741, dispersion: 1.5735, characteristic_dimension: 8.9708, tortuosity: 1.0, score: 0.3201}
  - name: crossing-medium-046
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [38.257, 29.433], heading: -2.517}
    target: {center: [8.846, 10.301], radius: 2.0}
    obstacles:
      - {center: [30.942, 19.909], radius: 2.649, velocity: [-0.409, 0.629]}
      - {center: [18.04, 27.047], radius: 2.251, velocity: [0.409, -0.629]}
      - {center: [24.883, 6.057], radius: 2.731, velocity: [-0.409, 0.629]}
    oracle: {waypoints: [[38.257, 29.433], [8.846, 10.301]], planned_length: 35.0862, driven_length: 33.4103, optimal_time: 11.1368, step_limit: 67, oracle_steps: 56, min_clearance: 2.0232, buffer: 1.0}
    metrics: {closest_obstacle: 1.949, average_visibility: 6.4878, dispersion: 2.3239, characteristic_dimension: 7.6905, tortuosity: 1.0, score: 0.3711}
  - name: crossing-medium-047
    dim: 2
    family: crossing
    tier: medium
    step_limit: 58
    start: {position: [24.038, 43.882], heading: -0.99}
    target: {center: [34.597, 15.667], radius: 2.0}
    obstacles:
      - {center: [30.636, 35.685], radius: 2.017, velocity: [-0.937, -0.35]}
      - {center: [19.716, 29.161], radius: 2.012, velocity: [0.937, 0.35]}
      - {center: [22.945, 26.463], radius: 2.405, velocity: [0.937, 0.35]}
      - {center: [21.251, 21.854], radius: 2.527, velocity: [0.937, 0.35]}
      - {center: [45.019, 26.592], radius: 2.115, velocity: [-0.937, -0.35]}
    oracle: {waypoints: [[24.038, 43.882], [34.597, 15.667]], planned_length: 30.126, driven_length: 28.6769, optimal_time: 9.559, step_limit: 58, oracle_steps: 44, min_clearance: 2.0746, buffer: 1.0}
    metrics: {closest_obstacle: 1.8807, average_visibility: 6.5735, dispersion: 2.459, characteristic_dimension: 8.9494, tortuosity: 1.0, score: 0.3516}
  - name: crossing-medium-048
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [36.766, 30.435], heading: 2.997}
    target: {center: [5.749, 30.92], radius: 2.0}
    obstacles:
      - {center: [27.959, 33.291], radius: 2.416, velocity: [-0.016, -1.0]}
      - {center: [24.009, 36.617], radius: 2.843, velocity: [-0.016, -1.0]}
      - {center: [21.197, 41.31], radius: 2.277, velocity: [-0.016, -1.0]}
      - {center: [17.262, 21.86], radius: 2.004, velocity: [0.016, 1.0]}
      - {center: [14.742, 43.182], radius: 2.787, velocity: [-0.016, -1.0]}
    oracle: {waypoints: [[36.766, 30.435], [5.749, 30.92]], planned_length: 31.0208, driven_length: 29.7055, optimal_time: 9.9018, step_limit: 60, oracle_steps: 45, min_clearance: 2.091, buffer: 1.0}
    metrics: {closest_obstacle: 1.911, average_visibility: 6.421, dispersion: 2.5556, characteristic_dimension: 8.3699, tortuosity: 1.0, score: 0.3679}
  - name: crossing-medium-049
    dim: 2
    family: crossing
    tier: medium
    step_limit: 69
    start: {position: [39.677, 42.786], heading: -2.636}
    target: {center: [5.46, 32.696], radius: 2.0}
    obstacles:
      - {center: [32.342, 34.026], radius: 2.305, velocity: [-0.283, 0.959]}
      - {center: [28.655, 32.788], radius: 2.023, velocity: [-0.283, 0.959]}
      - {center: [17.193, 47.171], radius: 2.829, velocity: [0.283, -0.959]}
      - {center: [12.412, 47.059], radius: 2.941, velocity: [0.283, -0.959]}
      - {center: [7.562, 47.295], radius: 2.705, velocity: [0.283, -0.959]}
    oracle: {waypoints: [[39.677, 42.786], [5.46, 32.696]], planned_length: 35.6737, driven_length: 34.0855, optimal_time: 11.3618, step_limit: 69, oracle_steps: 47, min_clearance: 2.0774, buffer: 1.0}
    metrics: {closest_obstacle: 1.8906, average_visibility: 6.4972, dispersion: 2.1389, characteristic_dimension: 8.8907, tortuosity: 1.0, score: 0.3465}
