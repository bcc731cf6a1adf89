layouts:
  - name: v_pocket-easy-000
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 79
    start: {position: [24.794, 42.444], heading: -1.965}
    target: {center: [19.142, 9.165], radius: 2.0}
    obstacles:
      - {center: [21.478, 22.442], radius: 1.5}
      - {center: [20.114, 23.067], radius: 1.5}
      - {center: [18.751, 23.693], radius: 1.5}
      - {center: [17.388, 24.318], radius: 1.5}
      - {center: [16.024, 24.943], radius: 1.5}
      - {center: [22.971, 22.582], radius: 1.5}
      - {center: [24.465, 22.722], radius: 1.5}
      - {center: [25.958, 22.862], radius: 1.5}
      - {center: [27.452, 23.002], radius: 1.5}
    oracle: {waypoints: [[24.794, 42.444], [31.625, 23.375], [31.375, 21.625], [30.375, 20.125], [19.142, 9.165]], planned_length: 39.5202, driven_length: 39.2402, optimal_time: 13.0801, step_limit: 79, oracle_steps: 41, min_clearance: 2.6639, buffer: 1.0}
    metrics: {closest_obstacle: 2.5284, average_visibility: 6.8098, dispersion: 1.0, characteristic_dimension: 9.5587, tortuosity: 1.1708, score: 0.303}
  - name: v_pocket-easy-001
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [18.523, 39.92], heading: -0.957}
    target: {center: [25.212, 6.807], radius: 2.0}
    obstacles:
      - {center: [23.566, 17.725], radius: 1.5}
      - {center: [22.069, 17.818], radius: 1.5}
      - {center: [20.572, 17.912], radius: 1.5}
      - {center: [19.074, 18.006], radius: 1.5}
      - {center: [17.577, 18.099], radius: 1.5}
      - {center: [24.909, 18.392], radius: 1.5}
      - {center: [26.252, 19.059], radius: 1.5}
      - {center: [27.596, 19.727], radius: 1.5}
      - {center: [28.939, 20.394], radius: 1.5}
    oracle: {waypoints: [[18.523, 39.92], [13.375, 17.875], [14.125, 15.875], [23.375, 6.875], [25.212, 6.807]], planned_length: 39.5183, driven_length: 38.73, optimal_time: 12.91, step_limit: 78, oracle_steps: 41, min_clearance: 2.7165, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.8122, dispersion: 1.1, characteristic_dimension: 9.5028, tortuosity: 1.1698, score: 0.3072}
  - name: v_pocket-easy-002
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 73
    start: {position: [27.508, 42.643], heading: -2.128}
    target: {center: [22.367, 11.46], radius: 2.0}
    obstacles:
      - {center: [22.753, 21.495], radius: 1.5}
      - {center: [21.387, 22.114], radius: 1.5}
      - {center: [20.02, 22.732], radius: 1.5}
      - {center: [18.654, 23.351], radius: 1.5}
      - {center: [17.287, 23.97], radius: 1.5}
      - {center: [24.246, 21.642], radius: 1.5}
      - {center: [25.738, 21.79], radius: 1.5}
      - {center: [27.231, 21.937], radius: 1.5}
      - {center: [28.724, 22.084], radius: 1.5}
    oracle: {waypoints: [[27.508, 42.643], [32.875, 22.125], [32.375, 20.125], [28.375, 15.875], [22.367, 11.46]], planned_length: 36.5619, driven_length: 36.0487, optimal_time: 12.0162, step_limit: 73, oracle_steps: 38, min_clearance: 2.6961, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.7968, dispersion: 1.1081, characteristic_dimension: 9.5032, tortuosity: 1.1569, score: 0.306}
  - name: v_pocket-easy-003
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [22.462, 39.141], heading: -1.265}
    target: {center: [29.477, 7.843], radius: 2.0}
    obstacles:
      - {center: [26.559, 20.523], radius: 1.5}
      - {center: [25.06, 20.585], radius: 1.5}
      - {center: [23.562, 20.647], radius: 1.5}
      - {center: [22.063, 20.709], radius: 1.5}
      - {center: [20.564, 20.771], radius: 1.5}
      - {center: [27.888, 21.219], radius: 1.5}
      - {center: [29.217, 21.914], radius: 1.5}
      - {center: [30.546, 22.61], radius: 1.5}
      - {center: [31.875, 23.306], radius: 1.5}
    oracle: {waypoints: [[22.462, 39.141], [35.375, 25.625], [35.875, 23.875], [35.875, 22.125], [29.477, 7.843]], planned_length: 37.9126, driven_length: 36.8477, optimal_time: 12.2826, step_limit: 74, oracle_steps: 38, min_clearance: 2.5818, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.8012, dispersion: 1.0588, characteristic_dimension: 9.5047, tortuosity: 1.182, score: 0.3083}
  - name: v_pocket-easy-004
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 86
    start: {position: [34.755, 38.638], heading: -1.839}
    target: {center: [13.041, 14.087], radius: 2.0}
    obstacles:
      - {center: [21.488, 22.634], radius: 1.5}
      - {center: [21.85, 24.09], radius: 1.5}
      - {center: [22.213, 25.545], radius: 1.5}
      - {center: [22.576, 27.001], radius: 1.5}
      - {center: [22.938, 28.456], radius: 1.5}
      - {center: [23.301, 29.912], radius: 1.5}
      - {center: [23.664, 31.367], radius: 1.5}
      - {center: [24.026, 32.823], radius: 1.5}
      - {center: [24.389, 34.278], radius: 1.5}
      - {center: [24.752, 35.734], radius: 1.5}
      - {center: [25.114, 37.189], radius: 1.5}
      - {center: [22.888, 23.172], radius: 1.5}
      - {center: [24.288, 23.71], radius: 1.5}
      - {center: [25.689, 24.247], radius: 1.5}
      - {center: [27.089, 24.785], radius: 1.5}
      - {center: [28.489, 25.323], radius: 1.5}
      - {center: [29.889, 25.861], radius: 1.5}
      - {center: [31.29, 26.398], radius: 1.5}
      - {center: [32.69, 26.936], radius: 1.5}
      - {center: [34.09, 27.474], radius: 1.5}
      - {center: [35.491, 28.012], radius: 1.5}
    oracle: {waypoints: [[34.755, 38.638], [25.125, 41.375], [23.125, 40.875], [13.125, 30.875], [13.041, 14.087]], planned_length: 43.0033, driven_length: 42.9218, optimal_time: 14.3073, step_limit: 86, oracle_steps: 47, min_clearance: 2.7535, buffer: 1.0}
    metrics: {closest_obstacle: 2.514, average_visibility: 6.8115, dispersion: 1.023, characteristic_dimension: 9.5161, tortuosity: 1.312, score: 0.3232}
  - name: v_pocket-easy-005
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [9.206, 19.345], heading: -0.14}
    target: {center: [41.529, 28.414], radius: 2.0}
    obstacles:
      - {center: [28.969, 26.181], radius: 1.5}
      - {center: [28.194, 25.045], radius: 1.5}
      - {center: [27.418, 23.91], radius: 1.5}
      - {center: [26.643, 22.774], radius: 1.5}
      - {center: [25.867, 21.639], radius: 1.5}
      - {center: [25.092, 20.503], radius: 1.5}
      - {center: [24.317, 19.368], radius: 1.5}
      - {center: [23.541, 18.232], radius: 1.5}
      - {center: [22.766, 17.097], radius: 1.5}
      - {center: [27.716, 26.747], radius: 1.5}
      - {center: [26.463, 27.314], radius: 1.5}
      - {center: [25.21, 27.88], radius: 1.5}
      - {center: [23.957, 28.446], radius: 1.5}
      - {center: [22.704, 29.013], radius: 1.5}
      - {center: [21.452, 29.579], radius: 1.5}
      - {center: [20.199, 30.146], radius: 1.5}
      - {center: [18.946, 30.712], radius: 1.5}
    oracle: {waypoints: [[9.206, 19.345], [21.625, 13.125], [23.125, 12.875], [25.375, 13.875], [41.529, 28.414]], planned_length: 39.6057, driven_length: 38.9657, optimal_time: 12.9886, step_limit: 78, oracle_steps: 40, min_clearance: 2.4733, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.6905, dispersion: 1.3875, characteristic_dimension: 9.5054, tortuosity: 1.1798, score: 0.3192}
  - name: v_pocket-easy-006
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [33.096, 37.509], heading: -2.059}
    target: {center: [13.027, 12.112], radius: 2.0}
    obstacles:
      - {center: [20.262, 23.146], radius: 1.5}
      - {center: [19.366, 24.349], radius: 1.5}
      - {center: [18.47, 25.552], radius: 1.5}
      - {center: [17.574, 26.755], radius: 1.5}
      - {center: [16.678, 27.957], radius: 1.5}
      - {center: [21.64, 22.552], radius: 1.5}
      - {center: [23.017, 21.958], radius: 1.5}
      - {center: [24.395, 21.365], radius: 1.5}
      - {center: [25.772, 20.771], radius: 1.5}
    oracle: {waypoints: [[33.096, 37.509], [29.625, 19.125], [28.375, 17.625], [18.125, 12.125], [13.027, 12.112]], planned_length: 37.3918, driven_length: 36.7872, optimal_time: 12.2624, step_limit: 74, oracle_steps: 38, min_clearance: 2.4805, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.8251, dispersion: 0.9801, characteristic_dimension: 9.5157, tortuosity: 1.1552, score: 0.3014}
  - name: v_pocket-easy-007
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [14.514, 16.418], heading: 1.177}
    target: {center: [39.417, 35.523], radius: 2.0}
    obstacles:
      - {center: [29.121, 28.691], radius: 1.5}
      - {center: [29.695, 27.305], radius: 1.5}
      - {center: [30.269, 25.919], radius: 1.5}
      - {center: [30.843, 24.533], radius: 1.5}
      - {center: [31.416, 23.147], radius: 1.5}
      - {center: [27.931, 29.604], radius: 1.5}
      - {center: [26.741, 30.517], radius: 1.5}
      - {center: [25.551, 31.431], radius: 1.5}
      - {center: [24.361, 32.344], radius: 1.5}
    oracle: {waypoints: [[14.514, 16.418], [32.625, 19.125], [34.125, 20.125], [39.375, 26.625], [39.417, 35.523]], planned_length: 37.3684, driven_length: 37.0596, optimal_time: 12.3532, step_limit: 75, oracle_steps: 40, min_clearance: 2.6571, buffer: 1.0}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.844, dispersion: 0.9404, characteristic_dimension: 9.522, tortuosity: 1.1906, score: 0.3048}
  - name: v_pocket-easy-008
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [12.136, 34.163], heading: 0.038}
    target: {center: [43.72, 35.957], radius: 2.0}
    obstacles:
      - {center: [33.105, 33.998], radius: 1.5}
      - {center: [32.104, 33.056], radius: 1.5}
      - {center: [31.102, 32.113], radius: 1.5}
      - {center: [30.101, 31.171], radius: 1.5}
      - {center: [29.099, 30.229], radius: 1.5}
      - {center: [28.097, 29.287], radius: 1.5}
      - {center: [27.096, 28.345], radius: 1.5}
      - {center: [26.094, 27.403], radius: 1.5}
      - {center: [25.093, 26.461], radius: 1.5}
      - {center: [32.003, 34.82], radius: 1.5}
      - {center: [30.902, 35.643], radius: 1.5}
      - {center: [29.8, 36.466], radius: 1.5}
      - {center: [28.698, 37.288], radius: 1.5}
      - {center: [27.597, 38.111], radius: 1.5}
      - {center: [26.495, 38.934], radius: 1.5}
      - {center: [25.393, 39.757], radius: 1.5}
      - {center: [24.291, 40.579], radius: 1.5}
    oracle: {waypoints: [[12.136, 34.163], [22.125, 44.125], [23.875, 44.625], [25.375, 44.625], [43.72, 35.957]], planned_length: 37.7173, driven_length: 37.089, optimal_time: 12.363, step_limit: 75, oracle_steps: 39, min_clearance: 2.311, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.6154, dispersion: 2.0, characteristic_dimension: 7.9249, tortuosity: 1.1923, score: 0.3672}
  - name: v_pocket-easy-009
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [9.706, 14.961], heading: 0.008}
    target: {center: [39.385, 30.094], radius: 2.0}
    obstacles:
      - {center: [29.061, 23.546], radius: 1.5}
      - {center: [28.524, 22.281], radius: 1.5}
      - {center: [27.987, 21.015], radius: 1.5}
      - {center: [27.45, 19.749], radius: 1.5}
      - {center: [26.913, 18.483], radius: 1.5}
      - {center: [26.376, 17.217], radius: 1.5}
      - {center: [25.839, 15.951], radius: 1.5}
      - {center: [25.303, 14.685], radius: 1.5}
      - {center: [24.766, 13.42], radius: 1.5}
      - {center: [27.721, 23.855], radius: 1.5}
      - {center: [26.381, 24.164], radius: 1.5}
      - {center: [25.041, 24.473], radius: 1.5}
      - {center: [23.702, 24.782], radius: 1.5}
      - {center: [22.362, 25.091], radius: 1.5}
      - {center: [21.022, 25.4], radius: 1.5}
      - {center: [19.682, 25.709], radius: 1.5}
      - {center: [18.342, 26.018], radius: 1.5}
    oracle: {waypoints: [[9.706, 14.961], [14.875, 28.375], [16.875, 30.125], [39.385, 30.094]], planned_length: 39.543, driven_length: 38.9255, optimal_time: 12.9752, step_limit: 78, oracle_steps: 42, min_clearance: 2.3681, buffer: 1.0}
    metrics: {closest_obstacle: 2.5569, average_visibility: 6.6809, dispersion: 1.3875, characteristic_dimension: 9.5653, tortuosity: 1.187, score: 0.3175}
  - name: v_pocket-easy-010
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [21.176, 40.284], heading: -0.855}
    target: {center: [37.307, 13.974], radius: 2.0}
    obstacles:
      - {center: [30.8, 24.319], radius: 1.5}
      - {center: [29.362, 23.892], radius: 1.5}
      - {center: [27.924, 23.466], radius: 1.5}
      - {center: [26.485, 23.04], radius: 1.5}
      - {center: [25.047, 22.613], radius: 1.5}
      - {center: [31.832, 25.407], radius: 1.5}
      - {center: [32.864, 26.495], radius: 1.5}
      - {center: [33.897, 27.584], radius: 1.5}
      - {center: [34.929, 28.672], radius: 1.5}
    oracle: {waypoints: [[21.176, 40.284], [20.875, 21.875], [21.625, 20.375], [28.125, 13.875], [37.307, 13.974]], planned_length: 38.4634, driven_length: 37.594, optimal_time: 12.5313, step_limit: 76, oracle_steps: 40, min_clearance: 2.6236, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.8466, dispersion: 0.9032, characteristic_dimension: 9.5032, tortuosity: 1.2463, score: 0.3118}
  - name: v_pocket-easy-011
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [15.714, 37.752], heading: -1.307}
    target: {center: [19.942, 6.522], radius: 2.0}
    obstacles:
      - {center: [17.427, 19.045], radius: 1.5}
      - {center: [15.939, 19.236], radius: 1.5}
      - {center: [14.451, 19.426], radius: 1.5}
      - {center: [12.963, 19.616], radius: 1.5}
      - {center: [11.476, 19.807], radius: 1.5}
      - {center: [18.811, 19.624], radius: 1.5}
      - {center: [20.195, 20.203], radius: 1.5}
      - {center: [21.578, 20.782], radius: 1.5}
      - {center: [22.962, 21.362], radius: 1.5}
    oracle: {waypoints: [[15.714, 37.752], [26.875, 22.875], [27.125, 20.625], [19.942, 6.522]], planned_length: 36.6889, driven_length: 35.8364, optimal_time: 11.9455, step_limit: 72, oracle_steps: 37, min_clearance: 2.42, buffer: 1.0}
    metrics: {closest_obstacle: 2.5381, average_visibility: 6.7932, dispersion: 1.1216, characteristic_dimension: 9.5535, tortuosity: 1.1642, score: 0.3053}
  - name: v_pocket-easy-012
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 73
    start: {position: [27.194, 13.067], heading: 1.457}
    target: {center: [23.36, 43.233], radius: 2.0}
    obstacles:
      - {center: [24.576, 34.014], radius: 1.5}
      - {center: [26.062, 33.812], radius: 1.5}
      - {center: [27.549, 33.609], radius: 1.5}
      - {center: [29.035, 33.407], radius: 1.5}
      - {center: [30.521, 33.204], radius: 1.5}
      - {center: [23.188, 33.446], radius: 1.5}
      - {center: [21.799, 32.879], radius: 1.5}
      - {center: [20.411, 32.311], radius: 1.5}
      - {center: [19.023, 31.743], radius: 1.5}
    oracle: {waypoints: [[27.194, 13.067], [15.125, 30.125], [14.875, 32.625], [15.875, 34.375], [23.36, 43.233]], planned_length: 37.0208, driven_length: 36.2685, optimal_time: 12.0895, step_limit: 73, oracle_steps: 38, min_clearance: 2.7736, buffer: 1.0}
    metrics: {closest_obstacle: 2.5397, average_visibility: 6.7569, dispersion: 1.24, characteristic_dimension: 9.5524, tortuosity: 1.2174, score: 0.3167}
  - name: v_pocket-easy-013
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [38.587, 34.579], heading: -2.577}
    target: {center: [12.58, 14.43], radius: 2.0}
    obstacles:
      - {center: [20.977, 22.13], radius: 1.5}
      - {center: [20.397, 23.513], radius: 1.5}
      - {center: [19.816, 24.897], radius: 1.5}
      - {center: [19.236, 26.28], radius: 1.5}
      - {center: [18.656, 27.663], radius: 1.5}
      - {center: [22.172, 21.223], radius: 1.5}
      - {center: [23.366, 20.315], radius: 1.5}
      - {center: [24.56, 19.407], radius: 1.5}
      - {center: [25.754, 18.5], radius: 1.5}
    oracle: {waypoints: [[38.587, 34.579], [29.125, 16.125], [27.125, 14.375], [12.58, 14.43]], planned_length: 37.941, driven_length: 37.7026, optimal_time: 12.5675, step_limit: 76, oracle_steps: 39, min_clearance: 2.7209, buffer: 1.0}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.8051, dispersion: 1.0458, characteristic_dimension: 9.5148, tortuosity: 1.1533, score: 0.3032}
  - name: v_pocket-easy-014
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [8.026, 27.567], heading: 0.133}
    target: {center: [38.875, 18.056], radius: 2.0}
    obstacles:
      - {center: [28.089, 22.059], radius: 1.5}
      - {center: [26.614, 21.79], radius: 1.5}
      - {center: [25.138, 21.52], radius: 1.5}
      - {center: [23.663, 21.25], radius: 1.5}
      - {center: [22.187, 20.98], radius: 1.5}
      - {center: [20.712, 20.71], radius: 1.5}
      - {center: [19.236, 20.44], radius: 1.5}
      - {center: [17.761, 20.17], radius: 1.5}
      - {center: [16.285, 19.9], radius: 1.5}
      - {center: [14.81, 19.63], radius: 1.5}
      - {center: [13.334, 19.36], radius: 1.5}
      - {center: [27.022, 23.113], radius: 1.5}
      - {center: [25.954, 24.167], radius: 1.5}
      - {center: [24.887, 25.221], radius: 1.5}
      - {center: [23.82, 26.275], radius: 1.5}
      - {center: [22.752, 27.329], radius: 1.5}
      - {center: [21.685, 28.383], radius: 1.5}
      - {center: [20.617, 29.436], radius: 1.5}
      - {center: [19.55, 30.49], radius: 1.5}
      - {center: [18.483, 31.544], radius: 1.5}
      - {center: [17.415, 32.598], radius: 1.5}
    oracle: {waypoints: [[8.026, 27.567], [9.375, 17.625], [11.375, 15.625], [13.625, 15.125], [38.875, 18.056]], planned_length: 40.586, driven_length: 40.3385, optimal_time: 13.4462, step_limit: 81, oracle_steps: 44, min_clearance: 2.8262, buffer: 1.0}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.4977, dispersion: 1.6829, characteristic_dimension: 9.5294, tortuosity: 1.2572, score: 0.3413}
  - name: v_pocket-easy-015
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [12.378, 32.063], heading: -0.235}
    target: {center: [43.892, 35.647], radius: 2.0}
    obstacles:
      - {center: [32.64, 33.851], radius: 1.5}
      - {center: [31.693, 32.854], radius: 1.5}
      - {center: [30.747, 31.857], radius: 1.5}
      - {center: [29.8, 30.859], radius: 1.5}
      - {center: [28.853, 29.862], radius: 1.5}
      - {center: [27.907, 28.865], radius: 1.5}
      - {center: [26.96, 27.868], radius: 1.5}
      - {center: [26.013, 26.87], radius: 1.5}
      - {center: [25.067, 25.873], radius: 1.5}
      - {center: [31.494, 34.61], radius: 1.5}
      - {center: [30.347, 35.369], radius: 1.5}
      - {center: [29.201, 36.128], radius: 1.5}
      - {center: [28.054, 36.887], radius: 1.5}
      - {center: [26.908, 37.647], radius: 1.5}
      - {center: [25.761, 38.406], radius: 1.5}
      - {center: [24.615, 39.165], radius: 1.5}
      - {center: [23.468, 39.924], radius: 1.5}
    oracle: {waypoints: [[12.378, 32.063], [20.875, 43.125], [22.875, 44.125], [25.375, 43.625], [43.892, 35.647]], planned_length: 38.8968, driven_length: 38.0641, optimal_time: 12.688, step_limit: 77, oracle_steps: 41, min_clearance: 2.2946, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.6242, dispersion: 1.8981, characteristic_dimension: 8.5783, tortuosity: 1.2264, score: 0.3571}
  - name: v_pocket-easy-016
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [8.93, 30.885], heading: 0.378}
    target: {center: [40.949, 34.692], radius: 2.0}
    obstacles:
      - {center: [28.867, 33.85], radius: 1.5}
      - {center: [28.653, 32.365], radius: 1.5}
      - {center: [28.438, 30.881], radius: 1.5}
      - {center: [28.224, 29.396], radius: 1.5}
      - {center: [28.009, 27.911], radius: 1.5}
      - {center: [28.311, 35.243], radius: 1.5}
      - {center: [27.754, 36.636], radius: 1.5}
      - {center: [27.197, 38.028], radius: 1.5}
      - {center: [26.641, 39.421], radius: 1.5}
    oracle: {waypoints: [[8.93, 30.885], [27.125, 23.875], [29.125, 23.875], [31.125, 25.125], [40.949, 34.692]], planned_length: 37.5699, driven_length: 37.2364, optimal_time: 12.4121, step_limit: 75, oracle_steps: 39, min_clearance: 2.6675, buffer: 1.0}
    metrics: {closest_obstacle: 2.5143, average_visibility: 6.8019, dispersion: 1.0526, characteristic_dimension: 9.5361, tortuosity: 1.1652, score: 0.3046}
  - name: v_pocket-easy-017
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [19.626, 7.012], heading: 1.988}
    target: {center: [20.227, 38.643], radius: 2.0}
    obstacles:
      - {center: [19.583, 27.819], radius: 1.5}
      - {center: [21.024, 27.403], radius: 1.5}
      - {center: [22.465, 26.987], radius: 1.5}
      - {center: [23.906, 26.572], radius: 1.5}
      - {center: [25.348, 26.156], radius: 1.5}
      - {center: [18.127, 27.458], radius: 1.5}
      - {center: [16.671, 27.097], radius: 1.5}
      - {center: [15.215, 26.737], radius: 1.5}
      - {center: [13.759, 26.376], radius: 1.5}
    oracle: {waypoints: [[19.626, 7.012], [29.375, 25.125], [29.375, 27.375], [28.375, 28.875], [20.227, 38.643]], planned_length: 37.343, driven_length: 36.7697, optimal_time: 12.2566, step_limit: 74, oracle_steps: 39, min_clearance: 2.6752, buffer: 1.0}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.7802, dispersion: 1.1391, characteristic_dimension: 9.5281, tortuosity: 1.1804, score: 0.3093}
  - name: v_pocket-easy-018
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [41.62, 22.832], heading: 2.689}
    target: {center: [10.113, 34.918], radius: 2.0}
    obstacles:
      - {center: [22.398, 29.983], radius: 1.5}
      - {center: [23.698, 30.431], radius: 1.5}
      - {center: [24.998, 30.878], radius: 1.5}
      - {center: [26.298, 31.326], radius: 1.5}
      - {center: [27.598, 31.774], radius: 1.5}
      - {center: [28.898, 32.222], radius: 1.5}
      - {center: [30.198, 32.67], radius: 1.5}
      - {center: [31.498, 33.118], radius: 1.5}
      - {center: [32.798, 33.566], radius: 1.5}
      - {center: [23.065, 28.78], radius: 1.5}
      - {center: [23.732, 27.578], radius: 1.5}
      - {center: [24.398, 26.375], radius: 1.5}
      - {center: [25.065, 25.173], radius: 1.5}
      - {center: [25.732, 23.97], radius: 1.5}
      - {center: [26.399, 22.768], radius: 1.5}
      - {center: [27.066, 21.565], radius: 1.5}
      - {center: [27.733, 20.363], radius: 1.5}
    oracle: {waypoints: [[41.62, 22.832], [36.375, 35.625], [35.375, 36.875], [33.375, 37.625], [31.625, 37.625], [10.113, 34.918]], planned_length: 40.9949, driven_length: 40.1514, optimal_time: 13.3838, step_limit: 81, oracle_steps: 42, min_clearance: 2.3567, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.6823, dispersion: 1.3818, characteristic_dimension: 9.5076, tortuosity: 1.2148, score: 0.3242}
  - name: v_pocket-easy-019
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [9.303, 33.89], heading: -0.715}
    target: {center: [39.126, 20.89], radius: 2.0}
    obstacles:
      - {center: [27.651, 26.827], radius: 1.5}
      - {center: [26.332, 26.438], radius: 1.5}
      - {center: [25.013, 26.048], radius: 1.5}
      - {center: [23.695, 25.659], radius: 1.5}
      - {center: [22.376, 25.27], radius: 1.5}
      - {center: [21.057, 24.88], radius: 1.5}
      - {center: [19.739, 24.491], radius: 1.5}
      - {center: [18.42, 24.102], radius: 1.5}
      - {center: [17.101, 23.712], radius: 1.5}
      - {center: [27.039, 28.058], radius: 1.5}
      - {center: [26.426, 29.289], radius: 1.5}
      - {center: [25.814, 30.52], radius: 1.5}
      - {center: [25.201, 31.751], radius: 1.5}
      - {center: [24.589, 32.982], radius: 1.5}
      - {center: [23.977, 34.214], radius: 1.5}
      - {center: [23.364, 35.445], radius: 1.5}
      - {center: [22.752, 36.676], radius: 1.5}
    oracle: {waypoints: [[9.303, 33.89], [13.625, 21.375], [15.375, 19.875], [17.625, 19.625], [39.126, 20.89]], planned_length: 39.3472, driven_length: 38.6427, optimal_time: 12.8809, step_limit: 78, oracle_steps: 40, min_clearance: 2.4444, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.6735, dispersion: 1.4465, characteristic_dimension: 9.5211, tortuosity: 1.2094, score: 0.325}
  - name: v_pocket-easy-020
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [41.624, 27.956], heading: -2.866}
    target: {center: [10.506, 24.382], radius: 2.0}
    obstacles:
      - {center: [21.358, 25.81], radius: 1.5}
      - {center: [21.578, 27.294], radius: 1.5}
      - {center: [21.799, 28.778], radius: 1.5}
      - {center: [22.019, 30.261], radius: 1.5}
      - {center: [22.24, 31.745], radius: 1.5}
      - {center: [21.909, 24.415], radius: 1.5}
      - {center: [22.46, 23.02], radius: 1.5}
      - {center: [23.011, 21.625], radius: 1.5}
      - {center: [23.562, 20.23], radius: 1.5}
    oracle: {waypoints: [[41.624, 27.956], [25.125, 16.375], [22.875, 16.125], [21.125, 16.875], [10.506, 24.382]], planned_length: 37.3301, driven_length: 36.9943, optimal_time: 12.3314, step_limit: 74, oracle_steps: 38, min_clearance: 2.5538, buffer: 1.0}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.7802, dispersion: 1.1258, characteristic_dimension: 9.522, tortuosity: 1.1918, score: 0.3115}
  - name: v_pocket-easy-021
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [15.921, 14.43], heading: 1.073}
    target: {center: [31.715, 40.044], radius: 2.0}
    obstacles:
      - {center: [27.325, 31.29], radius: 1.5}
      - {center: [27.216, 29.794], radius: 1.5}
      - {center: [27.107, 28.298], radius: 1.5}
      - {center: [26.999, 26.802], radius: 1.5}
      - {center: [26.89, 25.306], radius: 1.5}
      - {center: [26.781, 23.81], radius: 1.5}
      - {center: [26.672, 22.314], radius: 1.5}
      - {center: [26.564, 20.818], radius: 1.5}
      - {center: [26.455, 19.322], radius: 1.5}
      - {center: [26.346, 17.826], radius: 1.5}
      - {center: [26.237, 16.33], radius: 1.5}
      - {center: [26.037, 30.521], radius: 1.5}
      - {center: [24.749, 29.752], radius: 1.5}
      - {center: [23.461, 28.983], radius: 1.5}
      - {center: [22.173, 28.214], radius: 1.5}
      - {center: [20.886, 27.445], radius: 1.5}
      - {center: [19.598, 26.676], radius: 1.5}
      - {center: [18.31, 25.907], radius: 1.5}
      - {center: [17.022, 25.139], radius: 1.5}
      - {center: [15.734, 24.37], radius: 1.5}
      - {center: [14.446, 23.601], radius: 1.5}
    oracle: {waypoints: [[15.921, 14.43], [10.625, 21.875], [10.375, 23.875], [10.625, 25.375], [14.375, 29.375], [31.715, 40.044]], planned_length: 38.515, driven_length: 38.3498, optimal_time: 12.7833, step_limit: 77, oracle_steps: 41, min_clearance: 2.8966, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.5012, dispersion: 1.8462, characteristic_dimension: 9.5049, tortuosity: 1.2799, score: 0.3495}
  - name: v_pocket-easy-022
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [35.566, 38.153], heading: -2.391}
    target: {center: [18.719, 11.977], radius: 2.0}
    obstacles:
      - {center: [24.684, 20.921], radius: 1.5}
      - {center: [24.822, 22.415], radius: 1.5}
      - {center: [24.959, 23.908], radius: 1.5}
      - {center: [25.097, 25.402], radius: 1.5}
      - {center: [25.235, 26.896], radius: 1.5}
      - {center: [25.372, 28.389], radius: 1.5}
      - {center: [25.51, 29.883], radius: 1.5}
      - {center: [25.648, 31.377], radius: 1.5}
      - {center: [25.785, 32.87], radius: 1.5}
      - {center: [25.923, 34.364], radius: 1.5}
      - {center: [26.061, 35.858], radius: 1.5}
      - {center: [25.987, 21.665], radius: 1.5}
      - {center: [27.289, 22.409], radius: 1.5}
      - {center: [28.592, 23.153], radius: 1.5}
      - {center: [29.894, 23.897], radius: 1.5}
      - {center: [31.197, 24.641], radius: 1.5}
      - {center: [32.499, 25.385], radius: 1.5}
      - {center: [33.802, 26.129], radius: 1.5}
      - {center: [35.104, 26.873], radius: 1.5}
      - {center: [36.407, 27.617], radius: 1.5}
      - {center: [37.709, 28.361], radius: 1.5}
    oracle: {waypoints: [[35.566, 38.153], [26.375, 39.875], [24.875, 39.875], [23.375, 38.875], [18.625, 33.375], [18.719, 11.977]], planned_length: 41.3191, driven_length: 40.3731, optimal_time: 13.4577, step_limit: 81, oracle_steps: 43, min_clearance: 2.7636, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.7069, dispersion: 1.7725, characteristic_dimension: 9.5125, tortuosity: 1.3274, score: 0.3472}
  - name: v_pocket-easy-023
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [8.849, 16.324], heading: 0.43}
    target: {center: [39.476, 26.104], radius: 2.0}
    obstacles:
      - {center: [29.378, 23.088], radius: 1.5}
      - {center: [28.321, 22.024], radius: 1.5}
      - {center: [27.265, 20.959], radius: 1.5}
      - {center: [26.208, 19.895], radius: 1.5}
      - {center: [25.151, 18.83], radius: 1.5}
      - {center: [24.094, 17.766], radius: 1.5}
      - {center: [23.038, 16.701], radius: 1.5}
      - {center: [21.981, 15.637], radius: 1.5}
      - {center: [20.924, 14.572], radius: 1.5}
      - {center: [19.867, 13.508], radius: 1.5}
      - {center: [18.81, 12.443], radius: 1.5}
      - {center: [27.9, 23.344], radius: 1.5}
      - {center: [26.422, 23.599], radius: 1.5}
      - {center: [24.944, 23.854], radius: 1.5}
      - {center: [23.466, 24.109], radius: 1.5}
      - {center: [21.987, 24.364], radius: 1.5}
      - {center: [20.509, 24.619], radius: 1.5}
      - {center: [19.031, 24.874], radius: 1.5}
      - {center: [17.553, 25.129], radius: 1.5}
      - {center: [16.075, 25.384], radius: 1.5}
      - {center: [14.597, 25.639], radius: 1.5}
    oracle: {waypoints: [[8.849, 16.324], [16.625, 8.875], [18.375, 8.375], [19.875, 8.375], [21.875, 9.625], [39.476, 26.104]], planned_length: 40.558, driven_length: 40.1341, optimal_time: 13.378, step_limit: 81, oracle_steps: 43, min_clearance: 2.5701, buffer: 1.0}
    metrics: {closest_obstacle: 2.515, average_visibility: 6.4459, dispersion: 1.6707, characteristic_dimension: 9.5491, tortuosity: 1.2615, score: 0.3431}
  - name: v_pocket-easy-024
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [12.211, 35.632], heading: -0.864}
    target: {center: [34.154, 14.989], radius: 2.0}
    obstacles:
      - {center: [27.789, 22.257], radius: 1.5}
      - {center: [26.346, 22.665], radius: 1.5}
      - {center: [24.902, 23.072], radius: 1.5}
      - {center: [23.458, 23.479], radius: 1.5}
      - {center: [22.015, 23.886], radius: 1.5}
      - {center: [20.571, 24.293], radius: 1.5}
      - {center: [19.127, 24.701], radius: 1.5}
      - {center: [17.684, 25.108], radius: 1.5}
      - {center: [16.24, 25.515], radius: 1.5}
      - {center: [14.796, 25.922], radius: 1.5}
      - {center: [13.353, 26.33], radius: 1.5}
      - {center: [27.295, 23.673], radius: 1.5}
      - {center: [26.8, 25.09], radius: 1.5}
      - {center: [26.306, 26.506], radius: 1.5}
      - {center: [25.811, 27.922], radius: 1.5}
      - {center: [25.317, 29.338], radius: 1.5}
      - {center: [24.822, 30.754], radius: 1.5}
      - {center: [24.328, 32.17], radius: 1.5}
      - {center: [23.834, 33.587], radius: 1.5}
      - {center: [23.339, 35.003], radius: 1.5}
      - {center: [22.845, 36.419], radius: 1.5}
    oracle: {waypoints: [[12.211, 35.632], [9.125, 26.375], [9.625, 24.375], [19.375, 14.875], [34.154, 14.989]], planned_length: 40.2118, driven_length: 40.1455, optimal_time: 13.3818, step_limit: 81, oracle_steps: 43, min_clearance: 2.8152, buffer: 1.0}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.7742, dispersion: 1.5062, characteristic_dimension: 9.5058, tortuosity: 1.3347, score: 0.3395}
  - name: v_pocket-easy-025
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [25.836, 11.723], heading: 1.515}
    target: {center: [17.326, 40.771], radius: 2.0}
    obstacles:
      - {center: [20.246, 32.036], radius: 1.5}
      - {center: [21.39, 31.274], radius: 1.5}
      - {center: [22.535, 30.512], radius: 1.5}
      - {center: [23.679, 29.749], radius: 1.5}
      - {center: [24.823, 28.987], radius: 1.5}
      - {center: [25.967, 28.225], radius: 1.5}
      - {center: [27.112, 27.462], radius: 1.5}
      - {center: [28.256, 26.7], radius: 1.5}
      - {center: [29.4, 25.938], radius: 1.5}
      - {center: [19.694, 30.777], radius: 1.5}
      - {center: [19.142, 29.518], radius: 1.5}
      - {center: [18.59, 28.258], radius: 1.5}
      - {center: [18.038, 26.999], radius: 1.5}
      - {center: [17.486, 25.74], radius: 1.5}
      - {center: [16.934, 24.481], radius: 1.5}
      - {center: [16.381, 23.221], radius: 1.5}
      - {center: [15.829, 21.962], radius: 1.5}
    oracle: {waypoints: [[25.836, 11.723], [13.125, 18.875], [12.125, 20.125], [11.625, 22.375], [17.326, 40.771]], planned_length: 37.7497, driven_length: 37.1413, optimal_time: 12.3804, step_limit: 75, oracle_steps: 40, min_clearance: 2.2827, buffer: 1.0}
    metrics: {closest_obstacle: 2.515, average_visibility: 6.5715, dispersion: 1.5789, characteristic_dimension: 9.5357, tortuosity: 1.2471, score: 0.3356}
  - name: v_pocket-easy-026
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [41.137, 29.943], heading: 3.122}
    target: {center: [8.977, 30.367], radius: 2.0}
    obstacles:
      - {center: [19.663, 29.543], radius: 1.5}
      - {center: [20.07, 30.987], radius: 1.5}
      - {center: [20.478, 32.43], radius: 1.5}
      - {center: [20.885, 33.874], radius: 1.5}
      - {center: [21.292, 35.318], radius: 1.5}
      - {center: [20.032, 28.089], radius: 1.5}
      - {center: [20.401, 26.635], radius: 1.5}
      - {center: [20.77, 25.181], radius: 1.5}
      - {center: [21.139, 23.727], radius: 1.5}
    oracle: {waypoints: [[41.137, 29.943], [22.125, 39.375], [20.125, 39.375], [18.625, 38.375], [8.977, 30.367]], planned_length: 37.5643, driven_length: 36.8549, optimal_time: 12.285, step_limit: 74, oracle_steps: 38, min_clearance: 2.6126, buffer: 1.0}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.7838, dispersion: 1.1184, characteristic_dimension: 9.5116, tortuosity: 1.1679, score: 0.308}
  - name: v_pocket-easy-027
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 82
    start: {position: [33.255, 10.738], heading: 1.791}
    target: {center: [14.184, 38.073], radius: 2.0}
    obstacles:
      - {center: [20.168, 28.146], radius: 1.5}
      - {center: [21.496, 27.788], radius: 1.5}
      - {center: [22.824, 27.43], radius: 1.5}
      - {center: [24.151, 27.072], radius: 1.5}
      - {center: [25.479, 26.713], radius: 1.5}
      - {center: [26.806, 26.355], radius: 1.5}
      - {center: [28.134, 25.997], radius: 1.5}
      - {center: [29.461, 25.639], radius: 1.5}
      - {center: [30.789, 25.281], radius: 1.5}
      - {center: [20.046, 26.776], radius: 1.5}
      - {center: [19.924, 25.407], radius: 1.5}
      - {center: [19.802, 24.037], radius: 1.5}
      - {center: [19.68, 22.668], radius: 1.5}
      - {center: [19.558, 21.298], radius: 1.5}
      - {center: [19.435, 19.929], radius: 1.5}
      - {center: [19.313, 18.559], radius: 1.5}
      - {center: [19.191, 17.189], radius: 1.5}
    oracle: {waypoints: [[33.255, 10.738], [34.875, 25.625], [34.375, 27.375], [23.375, 38.125], [14.184, 38.073]], planned_length: 41.3666, driven_length: 40.6231, optimal_time: 13.541, step_limit: 82, oracle_steps: 42, min_clearance: 2.3638, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.804, dispersion: 1.018, characteristic_dimension: 9.506, tortuosity: 1.2411, score: 0.3151}
  - name: v_pocket-easy-028
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [17.313, 14.119], heading: 1.332}
    target: {center: [36.903, 37.824], radius: 2.0}
    obstacles:
      - {center: [29.481, 29.658], radius: 1.5}
      - {center: [29.491, 28.283], radius: 1.5}
      - {center: [29.501, 26.908], radius: 1.5}
      - {center: [29.512, 25.533], radius: 1.5}
      - {center: [29.522, 24.158], radius: 1.5}
      - {center: [29.532, 22.783], radius: 1.5}
      - {center: [29.542, 21.408], radius: 1.5}
      - {center: [29.553, 20.033], radius: 1.5}
      - {center: [29.563, 18.658], radius: 1.5}
      - {center: [28.128, 29.409], radius: 1.5}
      - {center: [26.776, 29.16], radius: 1.5}
      - {center: [25.424, 28.911], radius: 1.5}
      - {center: [24.071, 28.662], radius: 1.5}
      - {center: [22.719, 28.413], radius: 1.5}
      - {center: [21.367, 28.165], radius: 1.5}
      - {center: [20.015, 27.916], radius: 1.5}
      - {center: [18.662, 27.667], radius: 1.5}
    oracle: {waypoints: [[17.313, 14.119], [30.625, 14.625], [32.375, 15.625], [36.875, 22.625], [36.903, 37.824]], planned_length: 38.8579, driven_length: 38.4172, optimal_time: 12.8057, step_limit: 77, oracle_steps: 42, min_clearance: 2.4265, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.7744, dispersion: 1.465, characteristic_dimension: 9.5507, tortuosity: 1.2636, score: 0.3291}
  - name: v_pocket-easy-029
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [36.305, 36.999], heading: -2.892}
    target: {center: [11.934, 18.281], radius: 2.0}
    obstacles:
      - {center: [20.002, 24.383], radius: 1.5}
      - {center: [20.299, 25.725], radius: 1.5}
      - {center: [20.596, 27.068], radius: 1.5}
      - {center: [20.893, 28.411], radius: 1.5}
      - {center: [21.19, 29.753], radius: 1.5}
      - {center: [21.487, 31.096], radius: 1.5}
      - {center: [21.784, 32.438], radius: 1.5}
      - {center: [22.081, 33.781], radius: 1.5}
      - {center: [22.378, 35.123], radius: 1.5}
      - {center: [21.376, 24.324], radius: 1.5}
      - {center: [22.75, 24.264], radius: 1.5}
      - {center: [24.123, 24.205], radius: 1.5}
      - {center: [25.497, 24.145], radius: 1.5}
      - {center: [26.871, 24.086], radius: 1.5}
      - {center: [28.245, 24.027], radius: 1.5}
      - {center: [29.618, 23.967], radius: 1.5}
      - {center: [30.992, 23.908], radius: 1.5}
    oracle: {waypoints: [[36.305, 36.999], [34.875, 22.375], [34.125, 21.375], [31.125, 18.375], [11.934, 18.281]], planned_length: 39.3776, driven_length: 38.8705, optimal_time: 12.9568, step_limit: 78, oracle_steps: 42, min_clearance: 2.3008, buffer: 1.0}
    metrics: {closest_obstacle: 2.5073, average_visibility: 6.6978, dispersion: 1.5472, characteristic_dimension: 9.5086, tortuosity: 1.2814, score: 0.3363}
  - name: v_pocket-easy-030
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [22.689, 40.749], heading: -1.557}
    target: {center: [28.269, 8.835], radius: 2.0}
    obstacles:
      - {center: [25.095, 19.392], radius: 1.5}
      - {center: [24.043, 20.278], radius: 1.5}
      - {center: [22.991, 21.163], radius: 1.5}
      - {center: [21.939, 22.048], radius: 1.5}
      - {center: [20.887, 22.934], radius: 1.5}
      - {center: [19.835, 23.819], radius: 1.5}
      - {center: [18.783, 24.704], radius: 1.5}
      - {center: [17.731, 25.59], radius: 1.5}
      - {center: [16.679, 26.475], radius: 1.5}
      - {center: [25.784, 20.582], radius: 1.5}
      - {center: [26.473, 21.772], radius: 1.5}
      - {center: [27.162, 22.962], radius: 1.5}
      - {center: [27.852, 24.151], radius: 1.5}
      - {center: [28.541, 25.341], radius: 1.5}
      - {center: [29.23, 26.531], radius: 1.5}
      - {center: [29.919, 27.721], radius: 1.5}
      - {center: [30.608, 28.911], radius: 1.5}
    oracle: {waypoints: [[22.689, 40.749], [33.625, 31.625], [34.625, 30.125], [34.625, 27.625], [28.269, 8.835]], planned_length: 38.381, driven_length: 37.8037, optimal_time: 12.6012, step_limit: 76, oracle_steps: 40, min_clearance: 2.2672, buffer: 1.0}
    metrics: {closest_obstacle: 2.517, average_visibility: 6.6611, dispersion: 1.4452, characteristic_dimension: 9.5183, tortuosity: 1.1847, score: 0.3215}
  - name: v_pocket-easy-031
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [12.95, 37.496], heading: -0.28}
    target: {center: [36.008, 14.03], radius: 2.0}
    obstacles:
      - {center: [26.571, 21.502], radius: 1.5}
      - {center: [25.265, 20.763], radius: 1.5}
      - {center: [23.959, 20.024], radius: 1.5}
      - {center: [22.654, 19.286], radius: 1.5}
      - {center: [21.348, 18.547], radius: 1.5}
      - {center: [27.332, 22.794], radius: 1.5}
      - {center: [28.093, 24.086], radius: 1.5}
      - {center: [28.855, 25.379], radius: 1.5}
      - {center: [29.616, 26.671], radius: 1.5}
    oracle: {waypoints: [[12.95, 37.496], [31.875, 30.125], [36.125, 25.625], [36.008, 14.03]], planned_length: 38.0951, driven_length: 37.2013, optimal_time: 12.4004, step_limit: 75, oracle_steps: 38, min_clearance: 2.5865, buffer: 1.0}
    metrics: {closest_obstacle: 2.5153, average_visibility: 6.8641, dispersion: 0.974, characteristic_dimension: 9.5153, tortuosity: 1.158, score: 0.3001}
  - name: v_pocket-easy-032
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [19.088, 6.04], heading: 2.071}
    target: {center: [17.151, 36.385], radius: 2.0}
    obstacles:
      - {center: [19.129, 26.489], radius: 1.5}
      - {center: [19.905, 25.205], radius: 1.5}
      - {center: [20.681, 23.921], radius: 1.5}
      - {center: [21.457, 22.638], radius: 1.5}
      - {center: [22.233, 21.354], radius: 1.5}
      - {center: [23.009, 20.07], radius: 1.5}
      - {center: [23.785, 18.786], radius: 1.5}
      - {center: [24.561, 17.503], radius: 1.5}
      - {center: [25.337, 16.219], radius: 1.5}
      - {center: [26.113, 14.935], radius: 1.5}
      - {center: [26.889, 13.652], radius: 1.5}
      - {center: [18.523, 25.117], radius: 1.5}
      - {center: [17.916, 23.745], radius: 1.5}
      - {center: [17.31, 22.373], radius: 1.5}
      - {center: [16.703, 21.001], radius: 1.5}
      - {center: [16.097, 19.629], radius: 1.5}
      - {center: [15.49, 18.257], radius: 1.5}
      - {center: [14.884, 16.885], radius: 1.5}
      - {center: [14.277, 15.513], radius: 1.5}
      - {center: [13.671, 14.141], radius: 1.5}
      - {center: [13.064, 12.769], radius: 1.5}
    oracle: {waypoints: [[19.088, 6.04], [10.625, 9.375], [9.375, 10.875], [8.875, 13.125], [17.151, 36.385]], planned_length: 38.0423, driven_length: 37.4168, optimal_time: 12.4723, step_limit: 75, oracle_steps: 39, min_clearance: 2.6405, buffer: 1.0}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.4418, dispersion: 1.974, characteristic_dimension: 9.5509, tortuosity: 1.2511, score: 0.3495}
  - name: v_pocket-easy-033
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [5.901, 25.998], heading: 0.058}
    target: {center: [38.756, 25.209], radius: 2.0}
    obstacles:
      - {center: [25.974, 25.623], radius: 1.5}
      - {center: [25.552, 24.184], radius: 1.5}
      - {center: [25.129, 22.744], radius: 1.5}
      - {center: [24.706, 21.305], radius: 1.5}
      - {center: [24.283, 19.866], radius: 1.5}
      - {center: [25.621, 27.081], radius: 1.5}
      - {center: [25.268, 28.538], radius: 1.5}
      - {center: [24.914, 29.996], radius: 1.5}
      - {center: [24.561, 31.454], radius: 1.5}
    oracle: {waypoints: [[5.901, 25.998], [23.125, 15.875], [24.375, 15.625], [26.625, 16.375], [38.756, 25.209]], planned_length: 38.6317, driven_length: 37.5753, optimal_time: 12.5251, step_limit: 76, oracle_steps: 39, min_clearance: 2.604, buffer: 1.0}
    metrics: {closest_obstacle: 2.5275, average_visibility: 6.8002, dispersion: 1.1282, characteristic_dimension: 9.5566, tortuosity: 1.1755, score: 0.3072}
  - name: v_pocket-easy-034
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 83
    start: {position: [26.853, 10.107], heading: 1.18}
    target: {center: [35.888, 42.177], radius: 2.0}
    obstacles:
      - {center: [33.021, 31.125], radius: 1.5}
      - {center: [33.327, 29.657], radius: 1.5}
      - {center: [33.633, 28.189], radius: 1.5}
      - {center: [33.939, 26.72], radius: 1.5}
      - {center: [34.244, 25.252], radius: 1.5}
      - {center: [34.55, 23.783], radius: 1.5}
      - {center: [34.856, 22.315], radius: 1.5}
      - {center: [35.162, 20.846], radius: 1.5}
      - {center: [35.468, 19.378], radius: 1.5}
      - {center: [35.774, 17.909], radius: 1.5}
      - {center: [36.079, 16.441], radius: 1.5}
      - {center: [31.993, 30.033], radius: 1.5}
      - {center: [30.966, 28.94], radius: 1.5}
      - {center: [29.938, 27.847], radius: 1.5}
      - {center: [28.911, 26.754], radius: 1.5}
      - {center: [27.884, 25.661], radius: 1.5}
      - {center: [26.856, 24.569], radius: 1.5}
      - {center: [25.829, 23.476], radius: 1.5}
      - {center: [24.801, 22.383], radius: 1.5}
      - {center: [23.774, 21.29], radius: 1.5}
      - {center: [22.746, 20.197], radius: 1.5}
    oracle: {waypoints: [[26.853, 10.107], [19.125, 18.125], [18.625, 20.125], [18.875, 21.875], [35.888, 42.177]], planned_length: 41.4533, driven_length: 41.1572, optimal_time: 13.7191, step_limit: 83, oracle_steps: 44, min_clearance: 2.4968, buffer: 1.0}
    metrics: {closest_obstacle: 2.5155, average_visibility: 6.4687, dispersion: 1.6527, characteristic_dimension: 9.5461, tortuosity: 1.2442, score: 0.3398}
  - name: v_pocket-easy-035
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [10.717, 18.824], heading: 0.847}
    target: {center: [40.819, 31.933], radius: 2.0}
    obstacles:
      - {center: [31.357, 26.443], radius: 1.5}
      - {center: [30.744, 25.212], radius: 1.5}
      - {center: [30.131, 23.981], radius: 1.5}
      - {center: [29.518, 22.75], radius: 1.5}
      - {center: [28.905, 21.519], radius: 1.5}
      - {center: [28.293, 20.289], radius: 1.5}
      - {center: [27.68, 19.058], radius: 1.5}
      - {center: [27.067, 17.827], radius: 1.5}
      - {center: [26.454, 16.596], radius: 1.5}
      - {center: [30.038, 26.833], radius: 1.5}
      - {center: [28.72, 27.223], radius: 1.5}
      - {center: [27.401, 27.612], radius: 1.5}
      - {center: [26.082, 28.002], radius: 1.5}
      - {center: [24.764, 28.392], radius: 1.5}
      - {center: [23.445, 28.782], radius: 1.5}
      - {center: [22.127, 29.172], radius: 1.5}
      - {center: [20.808, 29.561], radius: 1.5}
    oracle: {waypoints: [[10.717, 18.824], [17.625, 32.125], [19.125, 33.375], [20.875, 33.625], [40.819, 31.933]], planned_length: 38.7239, driven_length: 37.9977, optimal_time: 12.6659, step_limit: 76, oracle_steps: 39, min_clearance: 2.3903, buffer: 1.0}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.6486, dispersion: 1.4359, characteristic_dimension: 9.5161, tortuosity: 1.1794, score: 0.3213}
  - name: v_pocket-easy-036
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 71
    start: {position: [17.015, 7.737], heading: 1.122}
    target: {center: [15.328, 38.345], radius: 2.0}
    obstacles:
      - {center: [16.531, 26.346], radius: 1.5}
      - {center: [17.999, 26.038], radius: 1.5}
      - {center: [19.467, 25.73], radius: 1.5}
      - {center: [20.935, 25.422], radius: 1.5}
      - {center: [22.403, 25.114], radius: 1.5}
      - {center: [15.106, 25.878], radius: 1.5}
      - {center: [13.681, 25.411], radius: 1.5}
      - {center: [12.255, 24.944], radius: 1.5}
      - {center: [10.83, 24.476], radius: 1.5}
    oracle: {waypoints: [[17.015, 7.737], [6.875, 23.125], [6.625, 24.875], [7.625, 27.125], [15.328, 38.345]], planned_length: 36.2682, driven_length: 35.4147, optimal_time: 11.8049, step_limit: 71, oracle_steps: 38, min_clearance: 2.5132, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.7848, dispersion: 1.2925, characteristic_dimension: 9.3321, tortuosity: 1.1831, score: 0.3177}
  - name: v_pocket-easy-037
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [10.251, 14.554], heading: 0.839}
    target: {center: [36.961, 32.993], radius: 2.0}
    obstacles:
      - {center: [26.916, 25.169], radius: 1.5}
      - {center: [27.42, 23.756], radius: 1.5}
      - {center: [27.923, 22.343], radius: 1.5}
      - {center: [28.427, 20.93], radius: 1.5}
      - {center: [28.93, 19.517], radius: 1.5}
      - {center: [25.773, 26.141], radius: 1.5}
      - {center: [24.631, 27.113], radius: 1.5}
      - {center: [23.488, 28.084], radius: 1.5}
      - {center: [22.345, 29.056], radius: 1.5}
    oracle: {waypoints: [[10.251, 14.554], [19.125, 31.625], [20.625, 32.875], [22.625, 33.125], [36.961, 32.993]], planned_length: 37.5445, driven_length: 37.0247, optimal_time: 12.3416, step_limit: 75, oracle_steps: 38, min_clearance: 2.4597, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.8013, dispersion: 1.0395, characteristic_dimension: 9.5266, tortuosity: 1.1568, score: 0.3036}
  - name: v_pocket-easy-038
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 86
    start: {position: [11.792, 19.02], heading: 0.201}
    target: {center: [39.56, 36.694], radius: 2.0}
    obstacles:
      - {center: [28.925, 29.344], radius: 1.5}
      - {center: [28.175, 28.045], radius: 1.5}
      - {center: [27.424, 26.747], radius: 1.5}
      - {center: [26.673, 25.448], radius: 1.5}
      - {center: [25.923, 24.149], radius: 1.5}
      - {center: [25.172, 22.85], radius: 1.5}
      - {center: [24.422, 21.552], radius: 1.5}
      - {center: [23.671, 20.253], radius: 1.5}
      - {center: [22.921, 18.954], radius: 1.5}
      - {center: [22.17, 17.655], radius: 1.5}
      - {center: [21.42, 16.357], radius: 1.5}
      - {center: [27.431, 29.214], radius: 1.5}
      - {center: [25.936, 29.084], radius: 1.5}
      - {center: [24.442, 28.954], radius: 1.5}
      - {center: [22.948, 28.824], radius: 1.5}
      - {center: [21.453, 28.693], radius: 1.5}
      - {center: [19.959, 28.563], radius: 1.5}
      - {center: [18.465, 28.433], radius: 1.5}
      - {center: [16.97, 28.303], radius: 1.5}
      - {center: [15.476, 28.173], radius: 1.5}
      - {center: [13.982, 28.043], radius: 1.5}
    oracle: {waypoints: [[11.792, 19.02], [9.875, 28.125], [10.375, 30.125], [17.125, 36.625], [39.56, 36.694]], planned_length: 43.1721, driven_length: 42.7549, optimal_time: 14.2516, step_limit: 86, oracle_steps: 47, min_clearance: 2.7698, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.8068, dispersion: 1.6322, characteristic_dimension: 9.5021, tortuosity: 1.3116, score: 0.3392}
  - name: v_pocket-easy-039
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 82
    start: {position: [20.655, 40.743], heading: -0.957}
    target: {center: [33.616, 9.535], radius: 2.0}
    obstacles:
      - {center: [28.785, 21.208], radius: 1.5}
      - {center: [27.565, 21.842], radius: 1.5}
      - {center: [26.345, 22.476], radius: 1.5}
      - {center: [25.125, 23.11], radius: 1.5}
      - {center: [23.904, 23.743], radius: 1.5}
      - {center: [22.684, 24.377], radius: 1.5}
      - {center: [21.464, 25.011], radius: 1.5}
      - {center: [20.244, 25.645], radius: 1.5}
      - {center: [19.023, 26.278], radius: 1.5}
      - {center: [29.198, 22.52], radius: 1.5}
      - {center: [29.61, 23.832], radius: 1.5}
      - {center: [30.022, 25.144], radius: 1.5}
      - {center: [30.434, 26.455], radius: 1.5}
      - {center: [30.847, 27.767], radius: 1.5}
      - {center: [31.259, 29.079], radius: 1.5}
      - {center: [31.671, 30.391], radius: 1.5}
      - {center: [32.083, 31.702], radius: 1.5}
    oracle: {waypoints: [[20.655, 40.743], [34.375, 35.125], [35.625, 33.875], [36.125, 32.125], [36.125, 30.625], [33.616, 9.535]], planned_length: 41.1522, driven_length: 40.5178, optimal_time: 13.5059, step_limit: 82, oracle_steps: 42, min_clearance: 2.3032, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.665, dispersion: 1.3976, characteristic_dimension: 9.5196, tortuosity: 1.2178, score: 0.3253}
  - name: v_pocket-easy-040
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [16.235, 40.702], heading: -1.524}
    target: {center: [24.608, 8.016], radius: 2.0}
    obstacles:
      - {center: [21.368, 21.329], radius: 1.5}
      - {center: [20.25, 22.13], radius: 1.5}
      - {center: [19.133, 22.931], radius: 1.5}
      - {center: [18.015, 23.732], radius: 1.5}
      - {center: [16.898, 24.533], radius: 1.5}
      - {center: [15.78, 25.335], radius: 1.5}
      - {center: [14.663, 26.136], radius: 1.5}
      - {center: [13.545, 26.937], radius: 1.5}
      - {center: [12.428, 27.738], radius: 1.5}
      - {center: [21.963, 22.569], radius: 1.5}
      - {center: [22.558, 23.809], radius: 1.5}
      - {center: [23.152, 25.048], radius: 1.5}
      - {center: [23.747, 26.288], radius: 1.5}
      - {center: [24.342, 27.528], radius: 1.5}
      - {center: [24.937, 28.767], radius: 1.5}
      - {center: [25.532, 30.007], radius: 1.5}
      - {center: [26.127, 31.247], radius: 1.5}
    oracle: {waypoints: [[16.235, 40.702], [8.375, 28.875], [8.375, 26.625], [9.125, 25.375], [24.608, 8.016]], planned_length: 41.169, driven_length: 40.3078, optimal_time: 13.4359, step_limit: 81, oracle_steps: 42, min_clearance: 2.2943, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.6703, dispersion: 1.3494, characteristic_dimension: 9.5422, tortuosity: 1.2201, score: 0.3237}
  - name: v_pocket-easy-041
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 82
    start: {position: [31.875, 11.841], heading: 2.382}
    target: {center: [13.988, 37.298], radius: 2.0}
    obstacles:
      - {center: [20.316, 26.559], radius: 1.5}
      - {center: [21.647, 25.869], radius: 1.5}
      - {center: [22.979, 25.178], radius: 1.5}
      - {center: [24.311, 24.488], radius: 1.5}
      - {center: [25.642, 23.797], radius: 1.5}
      - {center: [26.974, 23.107], radius: 1.5}
      - {center: [28.306, 22.416], radius: 1.5}
      - {center: [29.637, 21.726], radius: 1.5}
      - {center: [30.969, 21.036], radius: 1.5}
      - {center: [32.3, 20.345], radius: 1.5}
      - {center: [33.632, 19.655], radius: 1.5}
      - {center: [20.514, 25.072], radius: 1.5}
      - {center: [20.712, 23.585], radius: 1.5}
      - {center: [20.91, 22.099], radius: 1.5}
      - {center: [21.109, 20.612], radius: 1.5}
      - {center: [21.307, 19.125], radius: 1.5}
      - {center: [21.505, 17.638], radius: 1.5}
      - {center: [21.703, 16.151], radius: 1.5}
      - {center: [21.901, 14.664], radius: 1.5}
      - {center: [22.1, 13.178], radius: 1.5}
      - {center: [22.298, 11.691], radius: 1.5}
    oracle: {waypoints: [[31.875, 11.841], [37.125, 17.375], [37.875, 19.875], [37.125, 21.875], [20.375, 37.375], [13.988, 37.298]], planned_length: 41.5829, driven_length: 40.9082, optimal_time: 13.6361, step_limit: 82, oracle_steps: 45, min_clearance: 2.9176, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.681, dispersion: 1.4643, characteristic_dimension: 9.508, tortuosity: 1.3365, score: 0.3413}
  - name: v_pocket-easy-042
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 79
    start: {position: [9.03, 17.117], heading: -0.303}
    target: {center: [39.213, 21.876], radius: 2.0}
    obstacles:
      - {center: [28.139, 21.03], radius: 1.5}
      - {center: [26.933, 20.138], radius: 1.5}
      - {center: [25.727, 19.247], radius: 1.5}
      - {center: [24.52, 18.356], radius: 1.5}
      - {center: [23.314, 17.464], radius: 1.5}
      - {center: [22.107, 16.573], radius: 1.5}
      - {center: [20.901, 15.681], radius: 1.5}
      - {center: [19.695, 14.79], radius: 1.5}
      - {center: [18.488, 13.899], radius: 1.5}
      - {center: [17.282, 13.007], radius: 1.5}
      - {center: [16.076, 12.116], radius: 1.5}
      - {center: [26.717, 21.507], radius: 1.5}
      - {center: [25.295, 21.984], radius: 1.5}
      - {center: [23.873, 22.461], radius: 1.5}
      - {center: [22.451, 22.937], radius: 1.5}
      - {center: [21.029, 23.414], radius: 1.5}
      - {center: [19.607, 23.891], radius: 1.5}
      - {center: [18.184, 24.368], radius: 1.5}
      - {center: [16.762, 24.845], radius: 1.5}
      - {center: [15.34, 25.322], radius: 1.5}
      - {center: [13.918, 25.799], radius: 1.5}
    oracle: {waypoints: [[9.03, 17.117], [12.625, 9.875], [14.125, 8.375], [16.125, 7.875], [18.375, 8.625], [39.213, 21.876]], planned_length: 39.3341, driven_length: 39.1588, optimal_time: 13.0529, step_limit: 79, oracle_steps: 41, min_clearance: 2.8062, buffer: 1.0}
    metrics: {closest_obstacle: 2.5249, average_visibility: 6.4643, dispersion: 1.7484, characteristic_dimension: 9.525, tortuosity: 1.2873, score: 0.3477}
  - name: v_pocket-easy-043
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 73
    start: {position: [42.994, 21.127], heading: 2.562}
    target: {center: [11.781, 25.126], radius: 2.0}
    obstacles:
      - {center: [23.019, 22.937], radius: 1.5}
      - {center: [23.588, 24.325], radius: 1.5}
      - {center: [24.158, 25.712], radius: 1.5}
      - {center: [24.727, 27.1], radius: 1.5}
      - {center: [25.296, 28.488], radius: 1.5}
      - {center: [23.22, 21.45], radius: 1.5}
      - {center: [23.421, 19.964], radius: 1.5}
      - {center: [23.622, 18.477], radius: 1.5}
      - {center: [23.823, 16.991], radius: 1.5}
    oracle: {waypoints: [[42.994, 21.127], [26.875, 32.375], [24.375, 32.625], [11.781, 25.126]], planned_length: 36.8255, driven_length: 36.0966, optimal_time: 12.0322, step_limit: 73, oracle_steps: 37, min_clearance: 2.5683, buffer: 1.0}
    metrics: {closest_obstacle: 2.5253, average_visibility: 6.7858, dispersion: 1.1141, characteristic_dimension: 9.5385, tortuosity: 1.1702, score: 0.3069}
  - name: v_pocket-easy-044
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [39.238, 30.213], heading: -2.571}
    target: {center: [9.474, 19.598], radius: 2.0}
    obstacles:
      - {center: [21.562, 23.016], radius: 1.5}
      - {center: [22.582, 24.115], radius: 1.5}
      - {center: [23.603, 25.214], radius: 1.5}
      - {center: [24.623, 26.314], radius: 1.5}
      - {center: [25.644, 27.413], radius: 1.5}
      - {center: [26.664, 28.512], radius: 1.5}
      - {center: [27.685, 29.612], radius: 1.5}
      - {center: [28.705, 30.711], radius: 1.5}
      - {center: [29.726, 31.81], radius: 1.5}
      - {center: [30.747, 32.909], radius: 1.5}
      - {center: [31.767, 34.009], radius: 1.5}
      - {center: [23.048, 22.81], radius: 1.5}
      - {center: [24.533, 22.605], radius: 1.5}
      - {center: [26.019, 22.399], radius: 1.5}
      - {center: [27.505, 22.194], radius: 1.5}
      - {center: [28.991, 21.988], radius: 1.5}
      - {center: [30.477, 21.783], radius: 1.5}
      - {center: [31.963, 21.578], radius: 1.5}
      - {center: [33.449, 21.372], radius: 1.5}
      - {center: [34.935, 21.167], radius: 1.5}
      - {center: [36.42, 20.961], radius: 1.5}
    oracle: {waypoints: [[39.238, 30.213], [34.875, 36.625], [33.875, 37.625], [31.875, 38.125], [30.125, 37.875], [28.375, 36.375], [9.474, 19.598]], planned_length: 40.5769, driven_length: 40.3432, optimal_time: 13.4477, step_limit: 81, oracle_steps: 44, min_clearance: 2.6809, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.489, dispersion: 1.7439, characteristic_dimension: 9.5115, tortuosity: 1.2841, score: 0.3475}
  - name: v_pocket-easy-045
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [31.799, 34.824], heading: -2.081}
    target: {center: [13.911, 10.687], radius: 2.0}
    obstacles:
      - {center: [21.185, 19.049], radius: 1.5}
      - {center: [21.102, 20.421], radius: 1.5}
      - {center: [21.019, 21.794], radius: 1.5}
      - {center: [20.936, 23.166], radius: 1.5}
      - {center: [20.853, 24.539], radius: 1.5}
      - {center: [20.77, 25.911], radius: 1.5}
      - {center: [20.687, 27.284], radius: 1.5}
      - {center: [20.604, 28.656], radius: 1.5}
      - {center: [20.521, 30.029], radius: 1.5}
      - {center: [22.522, 19.369], radius: 1.5}
      - {center: [23.859, 19.689], radius: 1.5}
      - {center: [25.197, 20.009], radius: 1.5}
      - {center: [26.534, 20.329], radius: 1.5}
      - {center: [27.871, 20.649], radius: 1.5}
      - {center: [29.208, 20.969], radius: 1.5}
      - {center: [30.546, 21.289], radius: 1.5}
      - {center: [31.883, 21.609], radius: 1.5}
    oracle: {waypoints: [[31.799, 34.824], [19.625, 34.125], [17.875, 33.125], [13.875, 28.125], [13.911, 10.687]], planned_length: 38.0508, driven_length: 37.3146, optimal_time: 12.4382, step_limit: 75, oracle_steps: 40, min_clearance: 2.533, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.7756, dispersion: 1.5065, characteristic_dimension: 9.5158, tortuosity: 1.2665, score: 0.3313}
  - name: v_pocket-easy-046
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [10.174, 20.317], heading: 0.401}
    target: {center: [39.042, 31.955], radius: 2.0}
    obstacles:
      - {center: [28.003, 25.941], radius: 1.5}
      - {center: [27.357, 24.727], radius: 1.5}
      - {center: [26.71, 23.514], radius: 1.5}
      - {center: [26.064, 22.3], radius: 1.5}
      - {center: [25.417, 21.087], radius: 1.5}
      - {center: [24.771, 19.873], radius: 1.5}
      - {center: [24.125, 18.66], radius: 1.5}
      - {center: [23.478, 17.446], radius: 1.5}
      - {center: [22.832, 16.232], radius: 1.5}
      - {center: [26.696, 26.367], radius: 1.5}
      - {center: [25.388, 26.793], radius: 1.5}
      - {center: [24.081, 27.219], radius: 1.5}
      - {center: [22.774, 27.644], radius: 1.5}
      - {center: [21.466, 28.07], radius: 1.5}
      - {center: [20.159, 28.496], radius: 1.5}
      - {center: [18.852, 28.922], radius: 1.5}
      - {center: [17.544, 29.348], radius: 1.5}
    oracle: {waypoints: [[10.174, 20.317], [13.875, 31.375], [15.375, 32.875], [16.875, 33.375], [18.625, 33.375], [39.042, 31.955]], planned_length: 37.5797, driven_length: 36.9439, optimal_time: 12.3146, step_limit: 74, oracle_steps: 39, min_clearance: 2.6147, buffer: 1.0}
    metrics: {closest_obstacle: 2.5284, average_visibility: 6.6672, dispersion: 1.4737, characteristic_dimension: 9.5306, tortuosity: 1.2074, score: 0.3246}
  - name: v_pocket-easy-047
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 88
    start: {position: [13.205, 13.577], heading: 1.35}
    target: {center: [34.596, 37.593], radius: 2.0}
    obstacles:
      - {center: [26.251, 28.348], radius: 1.5}
      - {center: [25.883, 26.893], radius: 1.5}
      - {center: [25.515, 25.439], radius: 1.5}
      - {center: [25.147, 23.985], radius: 1.5}
      - {center: [24.78, 22.531], radius: 1.5}
      - {center: [24.412, 21.076], radius: 1.5}
      - {center: [24.044, 19.622], radius: 1.5}
      - {center: [23.676, 18.168], radius: 1.5}
      - {center: [23.309, 16.714], radius: 1.5}
      - {center: [22.941, 15.26], radius: 1.5}
      - {center: [22.573, 13.805], radius: 1.5}
      - {center: [24.849, 27.815], radius: 1.5}
      - {center: [23.446, 27.282], radius: 1.5}
      - {center: [22.044, 26.749], radius: 1.5}
      - {center: [20.642, 26.216], radius: 1.5}
      - {center: [19.24, 25.683], radius: 1.5}
      - {center: [17.838, 25.151], radius: 1.5}
      - {center: [16.436, 24.618], radius: 1.5}
      - {center: [15.033, 24.085], radius: 1.5}
      - {center: [13.631, 23.552], radius: 1.5}
      - {center: [12.229, 23.019], radius: 1.5}
    oracle: {waypoints: [[13.205, 13.577], [8.375, 21.625], [8.125, 23.375], [8.625, 25.125], [21.875, 37.625], [34.596, 37.593]], planned_length: 43.9107, driven_length: 43.9379, optimal_time: 14.646, step_limit: 88, oracle_steps: 46, min_clearance: 2.8342, buffer: 1.0}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.7627, dispersion: 1.1525, characteristic_dimension: 9.5098, tortuosity: 1.3653, score: 0.3342}
  - name: v_pocket-easy-048
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [30.734, 9.515], heading: 1.853}
    target: {center: [16.94, 37.527], radius: 2.0}
    obstacles:
      - {center: [22.051, 29.274], radius: 1.5}
      - {center: [23.523, 29.566], radius: 1.5}
      - {center: [24.994, 29.858], radius: 1.5}
      - {center: [26.465, 30.15], radius: 1.5}
      - {center: [27.937, 30.441], radius: 1.5}
      - {center: [20.923, 28.286], radius: 1.5}
      - {center: [19.795, 27.298], radius: 1.5}
      - {center: [18.666, 26.309], radius: 1.5}
      - {center: [17.538, 25.321], radius: 1.5}
    oracle: {waypoints: [[30.734, 9.515], [14.125, 22.875], [13.375, 25.125], [13.875, 27.375], [16.94, 37.527]], planned_length: 36.5966, driven_length: 35.5616, optimal_time: 11.8539, step_limit: 72, oracle_steps: 37, min_clearance: 2.7045, buffer: 1.0}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.7754, dispersion: 1.1757, characteristic_dimension: 9.5179, tortuosity: 1.1721, score: 0.3098}
  - name: v_pocket-easy-049
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 82
    start: {position: [23.519, 39.5], heading: -2.164}
    target: {center: [16.745, 6.944], radius: 2.0}
    obstacles:
      - {center: [19.006, 17.425], radius: 1.5}
      - {center: [18.599, 18.868], radius: 1.5}
      - {center: [18.192, 20.312], radius: 1.5}
      - {center: [17.785, 21.756], radius: 1.5}
      - {center: [17.378, 23.2], radius: 1.5}
      - {center: [16.971, 24.643], radius: 1.5}
      - {center: [16.564, 26.087], radius: 1.5}
      - {center: [16.157, 27.531], radius: 1.5}
      - {center: [15.75, 28.974], radius: 1.5}
      - {center: [15.343, 30.418], radius: 1.5}
      - {center: [14.936, 31.862], radius: 1.5}
      - {center: [19.955, 18.586], radius: 1.5}
      - {center: [20.904, 19.748], radius: 1.5}
      - {center: [21.854, 20.909], radius: 1.5}
      - {center: [22.803, 22.071], radius: 1.5}
      - {center: [23.752, 23.232], radius: 1.5}
      - {center: [24.701, 24.394], radius: 1.5}
      - {center: [25.65, 25.555], radius: 1.5}
      - {center: [26.599, 26.717], radius: 1.5}
      - {center: [27.549, 27.878], radius: 1.5}
      - {center: [28.498, 29.04], radius: 1.5}
    oracle: {waypoints: [[23.519, 39.5], [32.125, 31.125], [32.625, 29.125], [32.375, 27.375], [16.745, 6.944]], planned_length: 41.5618, driven_length: 40.5949, optimal_time: 13.5316, step_limit: 82, oracle_steps: 44, min_clearance: 2.3988, buffer: 1.0}
    metrics: {closest_obstacle: 2.5246, average_visibility: 6.433, dispersion: 1.7024, characteristic_dimension: 9.525, tortuosity: 1.2499, score: 0.3428}
