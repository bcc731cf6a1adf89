layouts:
  - name: head_on-easy-000
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [39.121, 20.529], heading: 2.421}
    target: {center: [11.32, 39.41], radius: 2.0}
    obstacles:
      - {center: [30.17, 32.91], radius: 2.0, velocity: [0.62, -0.421]}
      - {center: [22.43, 36.923], radius: 2.0, velocity: [0.62, -0.421]}
      - {center: [24.552, 24.637], radius: 2.0, velocity: [0.62, -0.421]}
      - {center: [16.812, 28.651], radius: 2.0, velocity: [0.62, -0.421]}
    oracle: {waypoints: [[39.121, 20.529], [11.32, 39.41]], planned_length: 33.6064, driven_length: 32.4908, optimal_time: 10.8303, step_limit: 65, oracle_steps: 33, min_clearance: 2.0757, buffer: 1.0}
    metrics: {closest_obstacle: 2.1851, average_visibility: 6.6682, dispersion: 2.5, characteristic_dimension: 6.292, tortuosity: 1.0, score: 0.3872}
  - name: head_on-easy-001
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [13.274, 19.473], heading: 0.725}
    target: {center: [38.614, 39.047], radius: 2.0}
    obstacles:
      - {center: [28.306, 23.658], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [34.713, 30.845], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [22.193, 31.572], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [28.599, 38.758], radius: 2.0, velocity: [-0.594, -0.458]}
    oracle: {waypoints: [[13.274, 19.473], [38.614, 39.047]], planned_length: 32.0196, driven_length: 30.4965, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 2.1661, buffer: 1.0}
    metrics: {closest_obstacle: 2.1005, average_visibility: 6.6407, dispersion: 2.5692, characteristic_dimension: 6.1277, tortuosity: 1.0, score: 0.3958}
  - name: head_on-easy-002
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [29.914, 5.862], heading: 1.725}
    target: {center: [27.191, 37.609], radius: 2.0}
    obstacles:
      - {center: [35.33, 28.937], radius: 2.0, velocity: [0.043, -0.498]}
      - {center: [22.377, 27.826], radius: 2.0, velocity: [0.043, -0.498]}
    oracle: {waypoints: [[29.914, 5.862], [27.191, 37.609]], planned_length: 31.8636, driven_length: 30.4965, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 3.566, buffer: 1.0}
    metrics: {closest_obstacle: 3.6309, average_visibility: 6.9149, dispersion: 1.1783, characteristic_dimension: 9.1287, tortuosity: 1.0, score: 0.243}
  - name: head_on-easy-003
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [38.565, 15.48], heading: 2.604}
    target: {center: [17.717, 42.755], radius: 2.0}
    obstacles:
      - {center: [31.559, 30.962], radius: 2.0, velocity: [0.607, -0.794]}
      - {center: [30.269, 34.501], radius: 2.0, velocity: [0.607, -0.794]}
      - {center: [27.925, 38.232], radius: 2.0, velocity: [0.607, -0.794]}
      - {center: [24.409, 25.496], radius: 2.0, velocity: [0.607, -0.794]}
      - {center: [23.118, 29.035], radius: 2.0, velocity: [0.607, -0.794]}
      - {center: [20.775, 32.766], radius: 2.0, velocity: [0.607, -0.794]}
    oracle: {waypoints: [[38.565, 15.48], [17.717, 42.755]], planned_length: 34.3302, driven_length: 33.3958, optimal_time: 11.1319, step_limit: 67, oracle_steps: 50, min_clearance: 1.6318, buffer: 1.0}
    metrics: {closest_obstacle: 1.6521, average_visibility: 6.6654, dispersion: 1.1799, characteristic_dimension: 4.8168, tortuosity: 1.0, score: 0.4005}
  - name: head_on-easy-004
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [41.359, 38.952], heading: -2.638}
    target: {center: [23.478, 12.405], radius: 2.0}
    obstacles:
      - {center: [27.071, 28.012], radius: 2.0, velocity: [0.279, 0.415]}
      - {center: [37.853, 20.749], radius: 2.0, velocity: [0.279, 0.415]}
    oracle: {waypoints: [[41.359, 38.952], [23.478, 12.405]], planned_length: 32.0074, driven_length: 31.1539, optimal_time: 10.3846, step_limit: 63, oracle_steps: 32, min_clearance: 3.5588, buffer: 1.0}
    metrics: {closest_obstacle: 3.744, average_visibility: 6.9192, dispersion: 1.1538, characteristic_dimension: 9.628, tortuosity: 1.0, score: 0.229}
  - name: head_on-easy-005
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [40.418, 30.869], heading: -2.647}
    target: {center: [20.967, 7.403], radius: 2.0}
    obstacles:
      - {center: [27.328, 22.197], radius: 2.0, velocity: [0.638, 0.77]}
      - {center: [25.26, 20.595], radius: 2.0, velocity: [0.638, 0.77]}
      - {center: [22.112, 15.962], radius: 2.0, velocity: [0.638, 0.77]}
      - {center: [34.257, 16.454], radius: 2.0, velocity: [0.638, 0.77]}
      - {center: [32.189, 14.851], radius: 2.0, velocity: [0.638, 0.77]}
      - {center: [29.041, 10.218], radius: 2.0, velocity: [0.638, 0.77]}
    oracle: {waypoints: [[40.418, 30.869], [20.967, 7.403]], planned_length: 30.4794, driven_length: 29.2745, optimal_time: 9.7582, step_limit: 59, oracle_steps: 38, min_clearance: 1.8676, buffer: 1.0}
    metrics: {closest_obstacle: 1.8882, average_visibility: 6.5119, dispersion: 2.1138, characteristic_dimension: 5.0169, tortuosity: 1.0, score: 0.416}
  - name: head_on-easy-006
    dim: 2
    family: head_on
    tier: easy
    step_limit: 68
    start: {position: [36.237, 9.298], heading: 2.259}
    target: {center: [19.545, 40.097], radius: 2.0}
    obstacles:
      - {center: [31.917, 24.961], radius: 2.0, velocity: [0.476, -0.879]}
      - {center: [29.597, 31.389], radius: 2.0, velocity: [0.476, -0.879]}
      - {center: [26.876, 35.935], radius: 2.0, velocity: [0.476, -0.879]}
      - {center: [24.005, 20.673], radius: 2.0, velocity: [0.476, -0.879]}
      - {center: [21.685, 27.1], radius: 2.0, velocity: [0.476, -0.879]}
      - {center: [18.963, 31.647], radius: 2.0, velocity: [0.476, -0.879]}
    oracle: {waypoints: [[36.237, 9.298], [19.545, 40.097]], planned_length: 35.0314, driven_length: 33.8831, optimal_time: 11.2944, step_limit: 68, oracle_steps: 43, min_clearance: 1.6627, buffer: 1.0}
    metrics: {closest_obstacle: 1.6642, average_visibility: 6.4603, dispersion: 2.493, characteristic_dimension: 5.0623, tortuosity: 1.0, score: 0.4343}
  - name: head_on-easy-007
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [13.721, 6.902], heading: 0.293}
    target: {center: [44.434, 21.818], radius: 2.0}
    obstacles:
      - {center: [30.136, 7.935], radius: 2.0, velocity: [-0.45, -0.218]}
      - {center: [24.457, 19.628], radius: 2.0, velocity: [-0.45, -0.218]}
    oracle: {waypoints: [[13.721, 6.902], [44.434, 21.818]], planned_length: 34.1435, driven_length: 32.4754, optimal_time: 10.8251, step_limit: 65, oracle_steps: 33, min_clearance: 4.3163, buffer: 1.0}
    metrics: {closest_obstacle: 4.2387, average_visibility: 6.9258, dispersion: 1.2319, characteristic_dimension: 9.0515, tortuosity: 1.0, score: 0.2233}
  - name: head_on-easy-008
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [13.663, 14.465], heading: 0.906}
    target: {center: [23.005, 43.674], radius: 2.0}
    obstacles:
      - {center: [26.684, 34.714], radius: 2.0, velocity: [-0.152, -0.476]}
      - {center: [14.302, 38.674], radius: 2.0, velocity: [-0.152, -0.476]}
    oracle: {waypoints: [[13.663, 14.465], [23.005, 43.674]], planned_length: 30.6666, driven_length: 29.3125, optimal_time: 9.7708, step_limit: 59, oracle_steps: 30, min_clearance: 4.181, buffer: 1.0}
    metrics: {closest_obstacle: 4.2361, average_visibility: 6.9202, dispersion: 1.2903, characteristic_dimension: 9.1041, tortuosity: 1.0, score: 0.2241}
  - name: head_on-easy-009
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [42.188, 21.29], heading: 2.55}
    target: {center: [13.632, 36.558], radius: 2.0}
    obstacles:
      - {center: [30.227, 32.317], radius: 2.0, velocity: [0.661, -0.354]}
      - {center: [22.45, 36.454], radius: 2.0, velocity: [0.661, -0.354]}
      - {center: [25.512, 23.498], radius: 2.0, velocity: [0.661, -0.354]}
      - {center: [17.735, 27.635], radius: 2.0, velocity: [0.661, -0.354]}
    oracle: {waypoints: [[42.188, 21.29], [13.632, 36.558]], planned_length: 32.3814, driven_length: 31.3003, optimal_time: 10.4334, step_limit: 63, oracle_steps: 33, min_clearance: 1.9911, buffer: 1.0}
    metrics: {closest_obstacle: 2.0611, average_visibility: 6.6408, dispersion: 2.5344, characteristic_dimension: 6.0743, tortuosity: 1.0, score: 0.3973}
  - name: head_on-easy-010
    dim: 2
    family: head_on
    tier: easy
    step_limit: 58
    start: {position: [14.982, 34.893], heading: -1.505}
    target: {center: [7.515, 5.587], radius: 2.0}
    obstacles:
      - {center: [7.462, 23.659], radius: 2.0, velocity: [0.247, 0.969]}
      - {center: [5.764, 19.246], radius: 2.0, velocity: [0.247, 0.969]}
      - {center: [4.509, 12.49], radius: 2.0, velocity: [0.247, 0.969]}
      - {center: [16.184, 21.437], radius: 2.0, velocity: [0.247, 0.969]}
      - {center: [14.485, 17.023], radius: 2.0, velocity: [0.247, 0.969]}
      - {center: [13.23, 10.268], radius: 2.0, velocity: [0.247, 0.969]}
    oracle: {waypoints: [[14.982, 34.893], [7.515, 5.587]], planned_length: 30.2423, driven_length: 28.581, optimal_time: 9.527, step_limit: 58, oracle_steps: 39, min_clearance: 1.9308, buffer: 1.0}
    metrics: {closest_obstacle: 1.9436, average_visibility: 6.477, dispersion: 2.8033, characteristic_dimension: 5.1218, tortuosity: 1.0, score: 0.4303}
  - name: head_on-easy-011
    dim: 2
    family: head_on
    tier: easy
    step_limit: 64
    start: {position: [8.645, 9.092], heading: 1.352}
    target: {center: [25.08, 38.166], radius: 2.0}
    obstacles:
      - {center: [21.969, 20.545], radius: 2.0, velocity: [-0.369, -0.653]}
      - {center: [26.245, 30.107], radius: 2.0, velocity: [-0.369, -0.653]}
      - {center: [13.263, 25.466], radius: 2.0, velocity: [-0.369, -0.653]}
      - {center: [17.539, 35.028], radius: 2.0, velocity: [-0.369, -0.653]}
    oracle: {waypoints: [[8.645, 9.092], [25.08, 38.166]], planned_length: 33.3977, driven_length: 31.7898, optimal_time: 10.5966, step_limit: 64, oracle_steps: 34, min_clearance: 2.1107, buffer: 1.0}
    metrics: {closest_obstacle: 2.0411, average_visibility: 6.6588, dispersion: 2.5037, characteristic_dimension: 6.1222, tortuosity: 1.0, score: 0.3959}
  - name: head_on-easy-012
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [26.733, 11.214], heading: 1.649}
    target: {center: [38.376, 42.124], radius: 2.0}
    obstacles:
      - {center: [37.517, 23.892], radius: 2.0, velocity: [-0.264, -0.702]}
      - {center: [40.534, 31.537], radius: 2.0, velocity: [-0.264, -0.702]}
      - {center: [28.159, 27.417], radius: 2.0, velocity: [-0.264, -0.702]}
      - {center: [31.176, 35.062], radius: 2.0, velocity: [-0.264, -0.702]}
    oracle: {waypoints: [[26.733, 11.214], [38.376, 42.124]], planned_length: 33.0301, driven_length: 31.214, optimal_time: 10.4047, step_limit: 63, oracle_steps: 32, min_clearance: 2.1253, buffer: 1.0}
    metrics: {closest_obstacle: 2.2449, average_visibility: 6.658, dispersion: 2.5075, characteristic_dimension: 6.0079, tortuosity: 1.0, score: 0.3907}
  - name: head_on-easy-013
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [38.073, 43.521], heading: -2.759}
    target: {center: [6.668, 38.953], radius: 2.0}
    obstacles:
      - {center: [21.311, 46.897], radius: 2.0, velocity: [0.495, 0.072]}
      - {center: [23.182, 34.033], radius: 2.0, velocity: [0.495, 0.072]}
    oracle: {waypoints: [[38.073, 43.521], [6.668, 38.953]], planned_length: 31.7355, driven_length: 30.4241, optimal_time: 10.1414, step_limit: 61, oracle_steps: 31, min_clearance: 3.7316, buffer: 1.0}
    metrics: {closest_obstacle: 3.7545, average_visibility: 6.9178, dispersion: 1.4219, characteristic_dimension: 9.3286, tortuosity: 1.0, score: 0.2408}
  - name: head_on-easy-014
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [14.0, 12.638], heading: 0.255}
    target: {center: [42.478, 25.332], radius: 2.0}
    obstacles:
      - {center: [30.464, 12.135], radius: 2.0, velocity: [-0.457, -0.204]}
      - {center: [25.171, 24.009], radius: 2.0, velocity: [-0.457, -0.204]}
    oracle: {waypoints: [[14.0, 12.638], [42.478, 25.332]], planned_length: 31.1791, driven_length: 29.4719, optimal_time: 9.824, step_limit: 59, oracle_steps: 30, min_clearance: 3.7211, buffer: 1.0}
    metrics: {closest_obstacle: 3.8372, average_visibility: 6.9179, dispersion: 1.1587, characteristic_dimension: 9.0185, tortuosity: 1.0, score: 0.2369}
  - name: head_on-easy-015
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [10.719, 40.706], heading: -0.432}
    target: {center: [44.844, 29.536], radius: 2.0}
    obstacles:
      - {center: [22.422, 32.476], radius: 2.0, velocity: [-0.713, 0.233]}
      - {center: [36.466, 26.1], radius: 2.0, velocity: [-0.713, 0.233]}
      - {center: [25.533, 41.98], radius: 2.0, velocity: [-0.713, 0.233]}
      - {center: [39.577, 35.603], radius: 2.0, velocity: [-0.713, 0.233]}
    oracle: {waypoints: [[10.719, 40.706], [44.844, 29.536]], planned_length: 35.9066, driven_length: 34.4937, optimal_time: 11.4979, step_limit: 69, oracle_steps: 35, min_clearance: 2.1101, buffer: 1.0}
    metrics: {closest_obstacle: 2.1281, average_visibility: 6.6727, dispersion: 2.4276, characteristic_dimension: 6.0555, tortuosity: 1.0, score: 0.3916}
  - name: head_on-easy-016
    dim: 2
    family: head_on
    tier: easy
    step_limit: 60
    start: {position: [15.84, 42.853], heading: -1.83}
    target: {center: [11.562, 11.42], radius: 2.0}
    obstacles:
      - {center: [9.991, 28.051], radius: 2.0, velocity: [0.135, 0.991]}
      - {center: [9.642, 24.174], radius: 2.0, velocity: [0.135, 0.991]}
      - {center: [8.367, 18.642], radius: 2.0, velocity: [0.135, 0.991]}
      - {center: [18.909, 26.838], radius: 2.0, velocity: [0.135, 0.991]}
      - {center: [18.559, 22.961], radius: 2.0, velocity: [0.135, 0.991]}
      - {center: [17.285, 17.429], radius: 2.0, velocity: [0.135, 0.991]}
    oracle: {waypoints: [[15.84, 42.853], [11.562, 11.42]], planned_length: 31.7228, driven_length: 29.7961, optimal_time: 9.932, step_limit: 60, oracle_steps: 47, min_clearance: 1.6265, buffer: 1.0}
    metrics: {closest_obstacle: 1.6223, average_visibility: 6.5009, dispersion: 1.9062, characteristic_dimension: 5.108, tortuosity: 1.0, score: 0.4191}
  - name: head_on-easy-017
    dim: 2
    family: head_on
    tier: easy
    step_limit: 70
    start: {position: [6.818, 37.289], heading: -0.79}
    target: {center: [25.244, 6.573], radius: 2.0}
    obstacles:
      - {center: [9.763, 21.059], radius: 2.0, velocity: [-0.386, 0.643]}
      - {center: [14.24, 14.01], radius: 2.0, velocity: [-0.386, 0.643]}
      - {center: [18.338, 26.203], radius: 2.0, velocity: [-0.386, 0.643]}
      - {center: [22.815, 19.154], radius: 2.0, velocity: [-0.386, 0.643]}
    oracle: {waypoints: [[6.818, 37.289], [25.244, 6.573]], planned_length: 35.8189, driven_length: 34.8375, optimal_time: 11.6125, step_limit: 70, oracle_steps: 37, min_clearance: 2.2569, buffer: 1.0}
    metrics: {closest_obstacle: 2.1759, average_visibility: 6.6871, dispersion: 2.331, characteristic_dimension: 6.1712, tortuosity: 1.0, score: 0.385}
  - name: head_on-easy-018
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [8.783, 36.82], heading: 0.267}
    target: {center: [39.844, 41.404], radius: 2.0}
    obstacles:
      - {center: [23.727, 35.29], radius: 2.0, velocity: [-0.989, -0.146]}
      - {center: [29.481, 35.436], radius: 2.0, velocity: [-0.989, -0.146]}
      - {center: [31.768, 36.1], radius: 2.0, velocity: [-0.989, -0.146]}
      - {center: [22.413, 44.194], radius: 2.0, velocity: [-0.989, -0.146]}
      - {center: [28.167, 44.34], radius: 2.0, velocity: [-0.989, -0.146]}
      - {center: [30.454, 45.003], radius: 2.0, velocity: [-0.989, -0.146]}
    oracle: {waypoints: [[8.783, 36.82], [39.844, 41.404]], planned_length: 31.3974, driven_length: 30.1725, optimal_time: 10.0575, step_limit: 61, oracle_steps: 40, min_clearance: 1.7237, buffer: 1.0}
    metrics: {closest_obstacle: 1.6967, average_visibility: 6.4994, dispersion: 2.0315, characteristic_dimension: 4.9963, tortuosity: 1.0, score: 0.4216}
  - name: head_on-easy-019
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [43.055, 6.248], heading: 2.003}
    target: {center: [21.996, 32.806], radius: 2.0}
    obstacles:
      - {center: [37.328, 21.893], radius: 2.0, velocity: [0.466, -0.588]}
      - {center: [31.469, 28.24], radius: 2.0, velocity: [0.466, -0.588]}
      - {center: [29.492, 15.68], radius: 2.0, velocity: [0.466, -0.588]}
      - {center: [23.634, 22.027], radius: 2.0, velocity: [0.466, -0.588]}
    oracle: {waypoints: [[43.055, 6.248], [21.996, 32.806]], planned_length: 33.8941, driven_length: 32.4245, optimal_time: 10.8082, step_limit: 65, oracle_steps: 33, min_clearance: 2.4536, buffer: 1.0}
    metrics: {closest_obstacle: 2.584, average_visibility: 6.675, dispersion: 2.5547, characteristic_dimension: 6.1019, tortuosity: 1.0, score: 0.3773}
  - name: head_on-easy-020
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [20.256, 10.477], heading: 1.131}
    target: {center: [38.758, 39.396], radius: 2.0}
    obstacles:
      - {center: [33.284, 21.478], radius: 2.0, velocity: [-0.404, -0.632]}
      - {center: [37.316, 27.232], radius: 2.0, velocity: [-0.404, -0.632]}
      - {center: [24.861, 26.867], radius: 2.0, velocity: [-0.404, -0.632]}
      - {center: [28.893, 32.622], radius: 2.0, velocity: [-0.404, -0.632]}
    oracle: {waypoints: [[20.256, 10.477], [38.758, 39.396]], planned_length: 34.3312, driven_length: 32.4888, optimal_time: 10.8296, step_limit: 65, oracle_steps: 33, min_clearance: 2.5445, buffer: 1.0}
    metrics: {closest_obstacle: 2.6567, average_visibility: 6.6806, dispersion: 2.518, characteristic_dimension: 6.2521, tortuosity: 1.0, score: 0.3709}
  - name: head_on-easy-021
    dim: 2
    family: head_on
    tier: easy
    step_limit: 57
    start: {position: [44.75, 7.553], heading: 2.069}
    target: {center: [28.01, 32.481], radius: 2.0}
    obstacles:
      - {center: [41.271, 23.048], radius: 2.0, velocity: [0.279, -0.415]}
      - {center: [30.479, 15.801], radius: 2.0, velocity: [0.279, -0.415]}
    oracle: {waypoints: [[44.75, 7.553], [28.01, 32.481]], planned_length: 30.0272, driven_length: 28.4969, optimal_time: 9.499, step_limit: 57, oracle_steps: 29, min_clearance: 3.8354, buffer: 1.0}
    metrics: {closest_obstacle: 3.7528, average_visibility: 6.9031, dispersion: 1.459, characteristic_dimension: 9.6399, tortuosity: 1.0, score: 0.2366}
  - name: head_on-easy-022
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [39.929, 14.647], heading: 2.796}
    target: {center: [5.881, 8.915], radius: 2.0}
    obstacles:
      - {center: [22.829, 17.405], radius: 2.0, velocity: [0.493, 0.083]}
      - {center: [24.987, 4.586], radius: 2.0, velocity: [0.493, 0.083]}
    oracle: {waypoints: [[39.929, 14.647], [5.881, 8.915]], planned_length: 34.5271, driven_length: 33.0771, optimal_time: 11.0257, step_limit: 67, oracle_steps: 34, min_clearance: 3.393, buffer: 1.0}
    metrics: {closest_obstacle: 3.5586, average_visibility: 6.9214, dispersion: 1.1857, characteristic_dimension: 9.4561, tortuosity: 1.0, score: 0.2396}
  - name: head_on-easy-023
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [30.027, 40.47], heading: -1.115}
    target: {center: [41.248, 6.794], radius: 2.0}
    obstacles:
      - {center: [31.168, 20.268], radius: 2.0, velocity: [-0.237, 0.712]}
      - {center: [33.032, 15.047], radius: 2.0, velocity: [-0.237, 0.712]}
      - {center: [40.656, 23.429], radius: 2.0, velocity: [-0.237, 0.712]}
      - {center: [42.519, 18.208], radius: 2.0, velocity: [-0.237, 0.712]}
    oracle: {waypoints: [[30.027, 40.47], [41.248, 6.794]], planned_length: 35.4963, driven_length: 34.4867, optimal_time: 11.4956, step_limit: 69, oracle_steps: 35, min_clearance: 2.6606, buffer: 1.0}
    metrics: {closest_obstacle: 2.6998, average_visibility: 6.6949, dispersion: 1.972, characteristic_dimension: 6.0407, tortuosity: 1.0, score: 0.3591}
  - name: head_on-easy-024
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [9.378, 7.398], heading: 1.51}
    target: {center: [19.639, 39.739], radius: 2.0}
    obstacles:
      - {center: [23.448, 27.975], radius: 2.0, velocity: [-0.151, -0.477]}
      - {center: [11.057, 31.906], radius: 2.0, velocity: [-0.151, -0.477]}
    oracle: {waypoints: [[9.378, 7.398], [19.639, 39.739]], planned_length: 33.9298, driven_length: 32.418, optimal_time: 10.806, step_limit: 65, oracle_steps: 33, min_clearance: 3.7542, buffer: 1.0}
    metrics: {closest_obstacle: 3.8088, average_visibility: 6.9244, dispersion: 1.0803, characteristic_dimension: 9.11, tortuosity: 1.0, score: 0.2341}
  - name: head_on-easy-025
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [33.658, 38.586], heading: -2.977}
    target: {center: [5.445, 21.741], radius: 2.0}
    obstacles:
      - {center: [15.819, 33.044], radius: 2.0, velocity: [0.644, 0.384]}
      - {center: [9.48, 29.213], radius: 2.0, velocity: [0.644, 0.384]}
      - {center: [20.945, 24.458], radius: 2.0, velocity: [0.644, 0.384]}
      - {center: [14.606, 20.627], radius: 2.0, velocity: [0.644, 0.384]}
    oracle: {waypoints: [[33.658, 38.586], [5.445, 21.741]], planned_length: 32.8592, driven_length: 31.2927, optimal_time: 10.4309, step_limit: 63, oracle_steps: 32, min_clearance: 2.2779, buffer: 1.0}
    metrics: {closest_obstacle: 2.3429, average_visibility: 6.6534, dispersion: 2.6316, characteristic_dimension: 6.1697, tortuosity: 1.0, score: 0.3874}
  - name: head_on-easy-026
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [16.336, 25.699], heading: -0.58}
    target: {center: [44.942, 6.605], radius: 2.0}
    obstacles:
      - {center: [29.003, 10.684], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [34.645, 8.501], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [34.555, 19.001], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [40.197, 16.819], radius: 2.0, velocity: [-0.624, 0.416]}
    oracle: {waypoints: [[16.336, 25.699], [44.942, 6.605]], planned_length: 34.3931, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 2.1528, buffer: 1.0}
    metrics: {closest_obstacle: 2.1442, average_visibility: 6.6626, dispersion: 2.3597, characteristic_dimension: 6.3173, tortuosity: 1.0, score: 0.3849}
  - name: head_on-easy-027
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [12.996, 6.389], heading: 0.825}
    target: {center: [35.373, 31.917], radius: 2.0}
    obstacles:
      - {center: [33.296, 18.922], radius: 2.0, velocity: [-0.33, -0.376]}
      - {center: [23.52, 27.491], radius: 2.0, velocity: [-0.33, -0.376]}
    oracle: {waypoints: [[12.996, 6.389], [35.373, 31.917]], planned_length: 33.9471, driven_length: 32.4956, optimal_time: 10.8319, step_limit: 65, oracle_steps: 33, min_clearance: 4.0253, buffer: 1.0}
    metrics: {closest_obstacle: 4.0012, average_visibility: 6.9252, dispersion: 1.1679, characteristic_dimension: 9.0738, tortuosity: 1.0, score: 0.2299}
  - name: head_on-easy-028
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [10.26, 26.792], heading: -0.463}
    target: {center: [39.564, 7.238], radius: 2.0}
    obstacles:
      - {center: [23.448, 11.672], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [30.068, 7.693], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [28.999, 19.99], radius: 2.0, velocity: [-0.624, 0.416]}
      - {center: [35.618, 16.011], radius: 2.0, velocity: [-0.624, 0.416]}
    oracle: {waypoints: [[10.26, 26.792], [39.564, 7.238]], planned_length: 35.229, driven_length: 33.4903, optimal_time: 11.1634, step_limit: 67, oracle_steps: 34, min_clearance: 2.7142, buffer: 1.0}
    metrics: {closest_obstacle: 2.7475, average_visibility: 6.6892, dispersion: 2.4507, characteristic_dimension: 6.3212, tortuosity: 1.0, score: 0.3644}
  - name: head_on-easy-029
    dim: 2
    family: head_on
    tier: easy
    step_limit: 58
    start: {position: [42.807, 36.994], heading: -1.428}
    target: {center: [36.068, 7.443], radius: 2.0}
    obstacles:
      - {center: [34.009, 25.207], radius: 2.0, velocity: [0.167, 0.731]}
      - {center: [32.286, 16.868], radius: 2.0, velocity: [0.167, 0.731]}
      - {center: [43.759, 22.984], radius: 2.0, velocity: [0.167, 0.731]}
      - {center: [42.035, 14.645], radius: 2.0, velocity: [0.167, 0.731]}
    oracle: {waypoints: [[42.807, 36.994], [36.068, 7.443]], planned_length: 30.3097, driven_length: 28.9335, optimal_time: 9.6445, step_limit: 58, oracle_steps: 42, min_clearance: 1.9881, buffer: 1.0}
    metrics: {closest_obstacle: 2.0475, average_visibility: 6.6506, dispersion: 2.3415, characteristic_dimension: 6.2299, tortuosity: 1.0, score: 0.3899}
  - name: head_on-easy-030
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [12.367, 32.936], heading: -1.382}
    target: {center: [34.48, 6.611], radius: 2.0}
    obstacles:
      - {center: [20.464, 13.237], radius: 2.0, velocity: [-0.322, 0.383]}
      - {center: [30.418, 21.598], radius: 2.0, velocity: [-0.322, 0.383]}
    oracle: {waypoints: [[12.367, 32.936], [34.48, 6.611]], planned_length: 34.3801, driven_length: 33.0823, optimal_time: 11.0274, step_limit: 67, oracle_steps: 34, min_clearance: 4.2811, buffer: 1.0}
    metrics: {closest_obstacle: 4.4728, average_visibility: 6.9306, dispersion: 1.1367, characteristic_dimension: 9.1178, tortuosity: 1.0, score: 0.2111}
  - name: head_on-easy-031
    dim: 2
    family: head_on
    tier: easy
    step_limit: 66
    start: {position: [33.905, 7.337], heading: 1.85}
    target: {center: [30.616, 41.349], radius: 2.0}
    obstacles:
      - {center: [37.344, 21.172], radius: 2.0, velocity: [0.096, -0.995]}
      - {center: [35.888, 29.354], radius: 2.0, velocity: [0.096, -0.995]}
      - {center: [36.08, 33.947], radius: 2.0, velocity: [0.096, -0.995]}
      - {center: [28.386, 20.306], radius: 2.0, velocity: [0.096, -0.995]}
      - {center: [26.93, 28.488], radius: 2.0, velocity: [0.096, -0.995]}
      - {center: [27.122, 33.081], radius: 2.0, velocity: [0.096, -0.995]}
    oracle: {waypoints: [[33.905, 7.337], [30.616, 41.349]], planned_length: 34.1707, driven_length: 32.9118, optimal_time: 10.9706, step_limit: 66, oracle_steps: 42, min_clearance: 2.0496, buffer: 1.0}
    metrics: {closest_obstacle: 2.0981, average_visibility: 6.5402, dispersion: 2.2029, characteristic_dimension: 5.053, tortuosity: 1.0, score: 0.4091}
  - name: head_on-easy-032
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [38.822, 25.596], heading: -2.745}
    target: {center: [6.216, 13.33], radius: 2.0}
    obstacles:
      - {center: [15.771, 23.546], radius: 2.0, velocity: [0.468, 0.176]}
      - {center: [20.349, 11.379], radius: 2.0, velocity: [0.468, 0.176]}
    oracle: {waypoints: [[38.822, 25.596], [6.216, 13.33]], planned_length: 34.8368, driven_length: 33.4959, optimal_time: 11.1653, step_limit: 67, oracle_steps: 34, min_clearance: 4.2348, buffer: 1.0}
    metrics: {closest_obstacle: 4.1982, average_visibility: 6.9306, dispersion: 1.1348, characteristic_dimension: 9.0217, tortuosity: 1.0, score: 0.2228}
  - name: head_on-easy-033
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [10.654, 16.295], heading: 0.547}
    target: {center: [30.818, 40.588], radius: 2.0}
    obstacles:
      - {center: [24.962, 26.847], radius: 2.0, velocity: [-0.479, -0.577]}
      - {center: [28.886, 31.024], radius: 2.0, velocity: [-0.479, -0.577]}
      - {center: [17.267, 33.234], radius: 2.0, velocity: [-0.479, -0.577]}
      - {center: [21.191, 37.41], radius: 2.0, velocity: [-0.479, -0.577]}
    oracle: {waypoints: [[10.654, 16.295], [30.818, 40.588]], planned_length: 31.5711, driven_length: 30.3392, optimal_time: 10.1131, step_limit: 61, oracle_steps: 31, min_clearance: 2.2538, buffer: 1.0}
    metrics: {closest_obstacle: 2.2701, average_visibility: 6.6432, dispersion: 2.25, characteristic_dimension: 6.0695, tortuosity: 1.0, score: 0.3826}
  - name: head_on-easy-034
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [38.284, 42.09], heading: -2.844}
    target: {center: [9.491, 22.341], radius: 2.0}
    obstacles:
      - {center: [22.328, 37.129], radius: 2.0, velocity: [0.825, 0.566]}
      - {center: [17.598, 33.678], radius: 2.0, velocity: [0.825, 0.566]}
      - {center: [11.897, 29.566], radius: 2.0, velocity: [0.825, 0.566]}
      - {center: [27.419, 29.707], radius: 2.0, velocity: [0.825, 0.566]}
      - {center: [22.688, 26.256], radius: 2.0, velocity: [0.825, 0.566]}
      - {center: [16.987, 22.144], radius: 2.0, velocity: [0.825, 0.566]}
    oracle: {waypoints: [[38.284, 42.09], [9.491, 22.341]], planned_length: 34.915, driven_length: 33.1678, optimal_time: 11.0559, step_limit: 67, oracle_steps: 36, min_clearance: 1.9537, buffer: 1.0}
    metrics: {closest_obstacle: 2.0741, average_visibility: 6.4542, dispersion: 3.0638, characteristic_dimension: 5.2115, tortuosity: 1.0, score: 0.4311}
  - name: head_on-easy-035
    dim: 2
    family: head_on
    tier: easy
    step_limit: 57
    start: {position: [13.038, 32.467], heading: -1.11}
    target: {center: [26.264, 5.31], radius: 2.0}
    obstacles:
      - {center: [16.316, 15.32], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [16.721, 12.115], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [25.306, 19.699], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [25.712, 16.493], radius: 2.0, velocity: [-0.328, 0.674]}
    oracle: {waypoints: [[13.038, 32.467], [26.264, 5.31]], planned_length: 30.2065, driven_length: 28.4954, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 2.4019, buffer: 1.0}
    metrics: {closest_obstacle: 2.4023, average_visibility: 6.6596, dispersion: 1.8197, characteristic_dimension: 5.5734, tortuosity: 1.0, score: 0.3756}
  - name: head_on-easy-036
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [38.719, 12.632], heading: 1.575}
    target: {center: [44.088, 43.478], radius: 2.0}
    obstacles:
      - {center: [46.092, 26.813], radius: 2.0, velocity: [-0.171, -0.985]}
      - {center: [45.426, 29.711], radius: 2.0, velocity: [-0.171, -0.985]}
      - {center: [46.546, 34.516], radius: 2.0, velocity: [-0.171, -0.985]}
      - {center: [37.225, 28.356], radius: 2.0, velocity: [-0.171, -0.985]}
      - {center: [36.56, 31.254], radius: 2.0, velocity: [-0.171, -0.985]}
      - {center: [37.679, 36.06], radius: 2.0, velocity: [-0.171, -0.985]}
    oracle: {waypoints: [[38.719, 12.632], [44.088, 43.478]], planned_length: 31.3098, driven_length: 30.2705, optimal_time: 10.0902, step_limit: 61, oracle_steps: 44, min_clearance: 1.6929, buffer: 1.0}
    metrics: {closest_obstacle: 1.6904, average_visibility: 6.5215, dispersion: 2.0787, characteristic_dimension: 4.4933, tortuosity: 1.0, score: 0.4316}
  - name: head_on-easy-037
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [36.57, 5.386], heading: 2.583}
    target: {center: [9.449, 21.805], radius: 2.0}
    obstacles:
      - {center: [24.166, 19.579], radius: 2.0, velocity: [0.642, -0.388]}
      - {center: [20.185, 20.333], radius: 2.0, velocity: [0.642, -0.388]}
      - {center: [18.987, 11.025], radius: 2.0, velocity: [0.642, -0.388]}
      - {center: [15.006, 11.778], radius: 2.0, velocity: [0.642, -0.388]}
    oracle: {waypoints: [[36.57, 5.386], [9.449, 21.805]], planned_length: 31.7038, driven_length: 30.4954, optimal_time: 10.1651, step_limit: 61, oracle_steps: 31, min_clearance: 2.2678, buffer: 1.0}
    metrics: {closest_obstacle: 2.2797, average_visibility: 6.639, dispersion: 1.8906, characteristic_dimension: 5.4916, tortuosity: 1.0, score: 0.3839}
  - name: head_on-easy-038
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [41.685, 34.823], heading: 3.136}
    target: {center: [8.696, 21.043], radius: 2.0}
    obstacles:
      - {center: [26.886, 34.873], radius: 2.0, velocity: [0.692, 0.289]}
      - {center: [14.899, 29.024], radius: 2.0, velocity: [0.692, 0.289]}
      - {center: [30.741, 25.645], radius: 2.0, velocity: [0.692, 0.289]}
      - {center: [18.753, 19.796], radius: 2.0, velocity: [0.692, 0.289]}
    oracle: {waypoints: [[41.685, 34.823], [8.696, 21.043]], planned_length: 35.7514, driven_length: 34.259, optimal_time: 11.4197, step_limit: 69, oracle_steps: 35, min_clearance: 2.0065, buffer: 1.0}
    metrics: {closest_obstacle: 2.2543, average_visibility: 6.6916, dispersion: 2.3034, characteristic_dimension: 6.0043, tortuosity: 1.0, score: 0.3843}
  - name: head_on-easy-039
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [6.031, 14.365], heading: 0.807}
    target: {center: [21.221, 42.189], radius: 2.0}
    obstacles:
      - {center: [16.768, 23.404], radius: 2.0, velocity: [-0.479, -0.878]}
      - {center: [19.262, 27.59], radius: 2.0, velocity: [-0.479, -0.878]}
      - {center: [20.894, 33.5], radius: 2.0, velocity: [-0.479, -0.878]}
      - {center: [8.868, 27.717], radius: 2.0, velocity: [-0.479, -0.878]}
      - {center: [11.363, 31.903], radius: 2.0, velocity: [-0.479, -0.878]}
      - {center: [12.995, 37.813], radius: 2.0, velocity: [-0.479, -0.878]}
    oracle: {waypoints: [[6.031, 14.365], [21.221, 42.189]], planned_length: 31.7003, driven_length: 30.1196, optimal_time: 10.0399, step_limit: 61, oracle_steps: 44, min_clearance: 1.7102, buffer: 1.0}
    metrics: {closest_obstacle: 1.7269, average_visibility: 6.577, dispersion: 2.2188, characteristic_dimension: 5.0656, tortuosity: 1.0, score: 0.4217}
  - name: head_on-easy-040
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [40.87, 26.206], heading: 2.354}
    target: {center: [9.528, 43.498], radius: 2.0}
    obstacles:
      - {center: [26.503, 41.225], radius: 2.0, velocity: [0.438, -0.242]}
      - {center: [20.223, 29.842], radius: 2.0, velocity: [0.438, -0.242]}
    oracle: {waypoints: [[40.87, 26.206], [9.528, 43.498]], planned_length: 35.7957, driven_length: 34.3854, optimal_time: 11.4618, step_limit: 69, oracle_steps: 35, min_clearance: 4.0277, buffer: 1.0}
    metrics: {closest_obstacle: 4.2099, average_visibility: 6.9317, dispersion: 1.1034, characteristic_dimension: 9.2156, tortuosity: 1.0, score: 0.218}
  - name: head_on-easy-041
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [39.689, 25.301], heading: -2.303}
    target: {center: [7.761, 11.439], radius: 2.0}
    obstacles:
      - {center: [19.861, 24.147], radius: 2.0, velocity: [0.459, 0.199]}
      - {center: [25.038, 12.223], radius: 2.0, velocity: [0.459, 0.199]}
    oracle: {waypoints: [[39.689, 25.301], [7.761, 11.439]], planned_length: 34.8074, driven_length: 33.225, optimal_time: 11.075, step_limit: 67, oracle_steps: 34, min_clearance: 3.9564, buffer: 1.0}
    metrics: {closest_obstacle: 4.1635, average_visibility: 6.9311, dispersion: 1.1064, characteristic_dimension: 9.0037, tortuosity: 1.0, score: 0.2236}
  - name: head_on-easy-042
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [25.184, 37.582], heading: -1.329}
    target: {center: [42.301, 6.995], radius: 2.0}
    obstacles:
      - {center: [29.834, 20.014], radius: 2.0, velocity: [-0.366, 0.654]}
      - {center: [35.391, 11.065], radius: 2.0, velocity: [-0.366, 0.654]}
      - {center: [38.561, 24.898], radius: 2.0, velocity: [-0.366, 0.654]}
      - {center: [44.117, 15.949], radius: 2.0, velocity: [-0.366, 0.654]}
    oracle: {waypoints: [[25.184, 37.582], [42.301, 6.995]], planned_length: 35.0508, driven_length: 34.1125, optimal_time: 11.3708, step_limit: 69, oracle_steps: 45, min_clearance: 2.0057, buffer: 1.0}
    metrics: {closest_obstacle: 2.0492, average_visibility: 6.7242, dispersion: 1.831, characteristic_dimension: 6.1075, tortuosity: 1.0, score: 0.3772}
  - name: head_on-easy-043
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [32.833, 41.827], heading: -1.448}
    target: {center: [40.046, 7.627], radius: 2.0}
    obstacles:
      - {center: [31.783, 27.525], radius: 2.0, velocity: [-0.206, 0.978]}
      - {center: [33.844, 19.009], radius: 2.0, velocity: [-0.206, 0.978]}
      - {center: [33.883, 14.692], radius: 2.0, velocity: [-0.206, 0.978]}
      - {center: [40.59, 29.382], radius: 2.0, velocity: [-0.206, 0.978]}
      - {center: [42.65, 20.866], radius: 2.0, velocity: [-0.206, 0.978]}
      - {center: [42.69, 16.549], radius: 2.0, velocity: [-0.206, 0.978]}
    oracle: {waypoints: [[32.833, 41.827], [40.046, 7.627]], planned_length: 34.9524, driven_length: 33.0319, optimal_time: 11.0106, step_limit: 67, oracle_steps: 52, min_clearance: 1.7161, buffer: 1.0}
    metrics: {closest_obstacle: 1.7211, average_visibility: 6.5561, dispersion: 1.7447, characteristic_dimension: 5.2059, tortuosity: 1.0, score: 0.4082}
  - name: head_on-easy-044
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [42.113, 38.466], heading: -2.21}
    target: {center: [15.15, 16.931], radius: 2.0}
    obstacles:
      - {center: [28.461, 32.307], radius: 2.0, velocity: [0.781, 0.624]}
      - {center: [21.507, 28.631], radius: 2.0, velocity: [0.781, 0.624]}
      - {center: [18.461, 25.841], radius: 2.0, velocity: [0.781, 0.624]}
      - {center: [34.077, 25.275], radius: 2.0, velocity: [0.781, 0.624]}
      - {center: [27.123, 21.599], radius: 2.0, velocity: [0.781, 0.624]}
      - {center: [24.078, 18.809], radius: 2.0, velocity: [0.781, 0.624]}
    oracle: {waypoints: [[42.113, 38.466], [15.15, 16.931]], planned_length: 34.5074, driven_length: 33.2761, optimal_time: 11.092, step_limit: 67, oracle_steps: 45, min_clearance: 1.7175, buffer: 1.0}
    metrics: {closest_obstacle: 1.7218, average_visibility: 6.5114, dispersion: 2.0429, characteristic_dimension: 5.0709, tortuosity: 1.0, score: 0.4193}
  - name: head_on-easy-045
    dim: 2
    family: head_on
    tier: easy
    step_limit: 66
    start: {position: [10.794, 33.76], heading: -0.765}
    target: {center: [31.971, 6.238], radius: 2.0}
    obstacles:
      - {center: [15.369, 20.268], radius: 2.0, velocity: [-0.61, 0.793]}
      - {center: [20.616, 14.893], radius: 2.0, velocity: [-0.61, 0.793]}
      - {center: [21.799, 10.823], radius: 2.0, velocity: [-0.61, 0.793]}
      - {center: [22.501, 25.756], radius: 2.0, velocity: [-0.61, 0.793]}
      - {center: [27.749, 20.382], radius: 2.0, velocity: [-0.61, 0.793]}
      - {center: [28.931, 16.312], radius: 2.0, velocity: [-0.61, 0.793]}
    oracle: {waypoints: [[10.794, 33.76], [31.971, 6.238]], planned_length: 34.7264, driven_length: 32.902, optimal_time: 10.9673, step_limit: 66, oracle_steps: 43, min_clearance: 1.6401, buffer: 1.0}
    metrics: {closest_obstacle: 1.7202, average_visibility: 6.5579, dispersion: 2.0286, characteristic_dimension: 4.5781, tortuosity: 1.0, score: 0.4266}
  - name: head_on-easy-046
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [40.119, 12.122], heading: 2.323}
    target: {center: [9.694, 27.42], radius: 2.0}
    obstacles:
      - {center: [28.218, 23.261], radius: 2.0, velocity: [0.893, -0.449]}
      - {center: [23.2, 26.306], radius: 2.0, velocity: [0.893, -0.449]}
      - {center: [20.185, 28.147], radius: 2.0, velocity: [0.893, -0.449]}
      - {center: [24.175, 15.22], radius: 2.0, velocity: [0.893, -0.449]}
      - {center: [19.157, 18.265], radius: 2.0, velocity: [0.893, -0.449]}
      - {center: [16.142, 20.106], radius: 2.0, velocity: [0.893, -0.449]}
    oracle: {waypoints: [[40.119, 12.122], [9.694, 27.42]], planned_length: 34.0545, driven_length: 32.3513, optimal_time: 10.7838, step_limit: 65, oracle_steps: 50, min_clearance: 1.5889, buffer: 1.0}
    metrics: {closest_obstacle: 1.6524, average_visibility: 6.718, dispersion: 1.2754, characteristic_dimension: 5.0666, tortuosity: 1.0, score: 0.3968}
  - name: head_on-easy-047
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [18.262, 40.677], heading: -1.102}
    target: {center: [32.792, 13.842], radius: 2.0}
    obstacles:
      - {center: [21.61, 27.025], radius: 2.0, velocity: [-0.476, 0.879]}
      - {center: [23.123, 21.604], radius: 2.0, velocity: [-0.476, 0.879]}
      - {center: [25.276, 18.001], radius: 2.0, velocity: [-0.476, 0.879]}
      - {center: [29.524, 31.31], radius: 2.0, velocity: [-0.476, 0.879]}
      - {center: [31.038, 25.889], radius: 2.0, velocity: [-0.476, 0.879]}
      - {center: [33.191, 22.286], radius: 2.0, velocity: [-0.476, 0.879]}
    oracle: {waypoints: [[18.262, 40.677], [32.792, 13.842]], planned_length: 30.5162, driven_length: 29.3997, optimal_time: 9.7999, step_limit: 59, oracle_steps: 42, min_clearance: 1.5518, buffer: 1.0}
    metrics: {closest_obstacle: 1.5594, average_visibility: 6.4032, dispersion: 2.1935, characteristic_dimension: 5.062, tortuosity: 1.0, score: 0.4322}
  - name: head_on-easy-048
    dim: 2
    family: head_on
    tier: easy
    step_limit: 60
    start: {position: [24.172, 39.909], heading: -2.066}
    target: {center: [11.646, 11.441], radius: 2.0}
    obstacles:
      - {center: [15.574, 29.588], radius: 2.0, velocity: [0.403, 0.915]}
      - {center: [12.647, 24.301], radius: 2.0, velocity: [0.403, 0.915]}
      - {center: [10.885, 19.798], radius: 2.0, velocity: [0.403, 0.915]}
      - {center: [23.812, 25.963], radius: 2.0, velocity: [0.403, 0.915]}
      - {center: [20.885, 20.676], radius: 2.0, velocity: [0.403, 0.915]}
      - {center: [19.123, 16.173], radius: 2.0, velocity: [0.403, 0.915]}
    oracle: {waypoints: [[24.172, 39.909], [11.646, 11.441]], planned_length: 31.1019, driven_length: 29.7996, optimal_time: 9.9332, step_limit: 60, oracle_steps: 40, min_clearance: 1.7131, buffer: 1.0}
    metrics: {closest_obstacle: 1.7151, average_visibility: 6.4152, dispersion: 2.6032, characteristic_dimension: 5.0175, tortuosity: 1.0, score: 0.4373}
  - name: head_on-easy-049
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [35.115, 32.333], heading: -1.955}
    target: {center: [15.425, 5.553], radius: 2.0}
    obstacles:
      - {center: [21.728, 22.578], radius: 2.0, velocity: [0.444, 0.604]}
      - {center: [17.714, 17.98], radius: 2.0, velocity: [0.444, 0.604]}
      - {center: [29.784, 16.654], radius: 2.0, velocity: [0.444, 0.604]}
      - {center: [25.771, 12.056], radius: 2.0, velocity: [0.444, 0.604]}
    oracle: {waypoints: [[35.115, 32.333], [15.425, 5.553]], planned_length: 33.2395, driven_length: 31.4153, optimal_time: 10.4718, step_limit: 63, oracle_steps: 32, min_clearance: 2.314, buffer: 1.0}
    metrics: {closest_obstacle: 2.4846, average_visibility: 6.662, dispersion: 2.4627, characteristic_dimension: 6.1816, tortuosity: 1.0, score: 0.3776}
