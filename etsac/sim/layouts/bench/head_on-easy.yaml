layouts:
  - name: head_on-easy-000
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [39.121, 20.529], heading: 2.433}
    target: {center: [11.32, 39.41], radius: 2.0}
    obstacles:
      - {center: [29.233, 35.729], radius: 2.0, velocity: [0.414, -0.281]}
      - {center: [21.929, 24.975], radius: 2.0, velocity: [0.414, -0.281]}
    oracle: {waypoints: [[39.121, 20.529], [11.32, 39.41]], planned_length: 33.6064, driven_length: 32.4951, optimal_time: 10.8317, step_limit: 65, oracle_steps: 33, min_clearance: 3.956, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9801, average_visibility: 6.9257, dispersion: 1.0882, characteristic_dimension: 9.6137, tortuosity: 1.0, trap_depth: 0.0, score: 0.1824}
  - name: head_on-easy-001
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [13.274, 19.473], heading: 0.198}
    target: {center: [38.614, 39.047], radius: 2.0}
    obstacles:
      - {center: [30.47, 24.872], radius: 2.0, velocity: [-0.396, -0.306]}
      - {center: [22.522, 35.16], radius: 2.0, velocity: [-0.396, -0.306]}
    oracle: {waypoints: [[13.274, 19.473], [38.614, 39.047]], planned_length: 32.0196, driven_length: 31.1816, optimal_time: 10.3939, step_limit: 63, oracle_steps: 32, min_clearance: 4.0692, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.24, average_visibility: 6.9244, dispersion: 1.1538, characteristic_dimension: 9.2539, tortuosity: 1.0, trap_depth: 0.0, score: 0.1814}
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
    oracle: {waypoints: [[29.914, 5.862], [27.191, 37.609]], planned_length: 31.8636, driven_length: 30.4965, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 3.566, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6309, average_visibility: 6.9149, dispersion: 1.1783, characteristic_dimension: 9.1287, tortuosity: 1.0, trap_depth: 0.0, score: 0.2025}
  - name: head_on-easy-003
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [38.565, 15.48], heading: 1.706}
    target: {center: [17.717, 42.755], radius: 2.0}
    obstacles:
      - {center: [28.357, 39.979], radius: 2.0, velocity: [0.304, -0.397]}
      - {center: [18.029, 32.084], radius: 2.0, velocity: [0.304, -0.397]}
    oracle: {waypoints: [[38.565, 15.48], [17.717, 42.755]], planned_length: 34.3302, driven_length: 33.0667, optimal_time: 11.0222, step_limit: 67, oracle_steps: 34, min_clearance: 4.0866, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2321, average_visibility: 6.9288, dispersion: 1.0791, characteristic_dimension: 9.3089, tortuosity: 1.0, trap_depth: 0.0, score: 0.1791}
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
    oracle: {waypoints: [[41.359, 38.952], [23.478, 12.405]], planned_length: 32.0074, driven_length: 31.1539, optimal_time: 10.3846, step_limit: 63, oracle_steps: 32, min_clearance: 3.5588, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.744, average_visibility: 6.9192, dispersion: 1.1538, characteristic_dimension: 9.628, tortuosity: 1.0, trap_depth: 0.0, score: 0.1909}
  - name: head_on-easy-005
    dim: 2
    family: head_on
    tier: easy
    step_limit: 57
    start: {position: [40.418, 30.869], heading: -2.288}
    target: {center: [20.967, 7.403], radius: 2.0}
    obstacles:
      - {center: [21.36, 19.273], radius: 2.0, velocity: [0.319, 0.385]}
      - {center: [31.369, 10.977], radius: 2.0, velocity: [0.319, 0.385]}
    oracle: {waypoints: [[40.418, 30.869], [20.967, 7.403]], planned_length: 30.4794, driven_length: 28.4956, optimal_time: 9.4985, step_limit: 57, oracle_steps: 29, min_clearance: 3.7514, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7277, average_visibility: 6.9153, dispersion: 1.252, characteristic_dimension: 9.1347, tortuosity: 1.0, trap_depth: 0.0, score: 0.201}
  - name: head_on-easy-006
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [36.237, 9.298], heading: 2.29}
    target: {center: [19.545, 40.097], radius: 2.0}
    obstacles:
      - {center: [30.073, 32.671], radius: 2.0, velocity: [0.238, -0.44]}
      - {center: [18.643, 26.476], radius: 2.0, velocity: [0.238, -0.44]}
    oracle: {waypoints: [[36.237, 9.298], [19.545, 40.097]], planned_length: 35.0314, driven_length: 33.4361, optimal_time: 11.1454, step_limit: 67, oracle_steps: 34, min_clearance: 3.7785, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7146, average_visibility: 6.9261, dispersion: 1.0563, characteristic_dimension: 9.1653, tortuosity: 1.0, trap_depth: 0.0, score: 0.1966}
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
    oracle: {waypoints: [[13.721, 6.902], [44.434, 21.818]], planned_length: 34.1435, driven_length: 32.4754, optimal_time: 10.8251, step_limit: 65, oracle_steps: 33, min_clearance: 4.3163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2387, average_visibility: 6.9258, dispersion: 1.2319, characteristic_dimension: 9.0515, tortuosity: 1.0, trap_depth: 0.0, score: 0.1861}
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
    oracle: {waypoints: [[13.663, 14.465], [23.005, 43.674]], planned_length: 30.6666, driven_length: 29.3125, optimal_time: 9.7708, step_limit: 59, oracle_steps: 30, min_clearance: 4.181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2361, average_visibility: 6.9202, dispersion: 1.2903, characteristic_dimension: 9.1041, tortuosity: 1.0, trap_depth: 0.0, score: 0.1867}
  - name: head_on-easy-009
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [42.188, 21.29], heading: 3.13}
    target: {center: [13.632, 36.558], radius: 2.0}
    obstacles:
      - {center: [27.873, 35.863], radius: 2.0, velocity: [0.441, -0.236]}
      - {center: [21.744, 24.398], radius: 2.0, velocity: [0.441, -0.236]}
    oracle: {waypoints: [[42.188, 21.29], [13.632, 36.558]], planned_length: 32.3814, driven_length: 31.1442, optimal_time: 10.3814, step_limit: 63, oracle_steps: 32, min_clearance: 4.3053, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1005, average_visibility: 6.9242, dispersion: 1.1603, characteristic_dimension: 9.151, tortuosity: 1.0, trap_depth: 0.0, score: 0.1873}
  - name: head_on-easy-010
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [14.982, 34.893], heading: -1.372}
    target: {center: [7.515, 5.587], radius: 2.0}
    obstacles:
      - {center: [4.391, 22.908], radius: 2.0, velocity: [0.123, 0.485]}
      - {center: [16.989, 19.699], radius: 2.0, velocity: [0.123, 0.485]}
    oracle: {waypoints: [[14.982, 34.893], [7.515, 5.587]], planned_length: 30.2423, driven_length: 29.2006, optimal_time: 9.7335, step_limit: 59, oracle_steps: 30, min_clearance: 3.7253, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.693, average_visibility: 6.9095, dispersion: 1.3443, characteristic_dimension: 9.3303, tortuosity: 1.0, trap_depth: 0.0, score: 0.2011}
  - name: head_on-easy-011
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [8.645, 9.092], heading: 0.552}
    target: {center: [25.08, 38.166], radius: 2.0}
    obstacles:
      - {center: [23.818, 24.7], radius: 2.0, velocity: [-0.246, -0.435]}
      - {center: [12.501, 31.097], radius: 2.0, velocity: [-0.246, -0.435]}
    oracle: {waypoints: [[8.645, 9.092], [25.08, 38.166]], planned_length: 33.3977, driven_length: 32.0943, optimal_time: 10.6981, step_limit: 65, oracle_steps: 33, min_clearance: 3.3776, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5282, average_visibility: 6.92, dispersion: 1.0815, characteristic_dimension: 9.2289, tortuosity: 1.0, trap_depth: 0.0, score: 0.2019}
  - name: head_on-easy-012
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [26.733, 11.214], heading: 0.885}
    target: {center: [38.376, 42.124], radius: 2.0}
    obstacles:
      - {center: [39.679, 26.996], radius: 2.0, velocity: [-0.176, -0.468]}
      - {center: [27.514, 31.578], radius: 2.0, velocity: [-0.176, -0.468]}
    oracle: {waypoints: [[26.733, 11.214], [38.376, 42.124]], planned_length: 33.0301, driven_length: 31.3452, optimal_time: 10.4484, step_limit: 63, oracle_steps: 32, min_clearance: 4.3604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4456, average_visibility: 6.9277, dispersion: 1.194, characteristic_dimension: 9.0168, tortuosity: 1.0, trap_depth: 0.0, score: 0.1795}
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
    oracle: {waypoints: [[38.073, 43.521], [6.668, 38.953]], planned_length: 31.7355, driven_length: 30.4241, optimal_time: 10.1414, step_limit: 61, oracle_steps: 31, min_clearance: 3.7316, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7545, average_visibility: 6.9178, dispersion: 1.4219, characteristic_dimension: 9.3286, tortuosity: 1.0, trap_depth: 0.0, score: 0.2007}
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
    oracle: {waypoints: [[14.0, 12.638], [42.478, 25.332]], planned_length: 31.1791, driven_length: 29.4719, optimal_time: 9.824, step_limit: 59, oracle_steps: 30, min_clearance: 3.7211, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8372, average_visibility: 6.9179, dispersion: 1.1587, characteristic_dimension: 9.0185, tortuosity: 1.0, trap_depth: 0.0, score: 0.1974}
  - name: head_on-easy-015
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [10.719, 40.706], heading: 0.113}
    target: {center: [44.844, 29.536], radius: 2.0}
    obstacles:
      - {center: [23.579, 30.603], radius: 2.0, velocity: [-0.475, 0.156]}
      - {center: [27.623, 42.958], radius: 2.0, velocity: [-0.475, 0.156]}
    oracle: {waypoints: [[10.719, 40.706], [44.844, 29.536]], planned_length: 35.9066, driven_length: 34.2243, optimal_time: 11.4081, step_limit: 69, oracle_steps: 35, min_clearance: 3.6119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5989, average_visibility: 6.9172, dispersion: 1.0897, characteristic_dimension: 9.0903, tortuosity: 1.0, trap_depth: 0.0, score: 0.2021}
  - name: head_on-easy-016
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [15.84, 42.853], heading: -1.473}
    target: {center: [11.562, 11.42], radius: 2.0}
    obstacles:
      - {center: [6.373, 21.569], radius: 2.0, velocity: [0.067, 0.495]}
      - {center: [19.254, 19.816], radius: 2.0, velocity: [0.067, 0.495]}
    oracle: {waypoints: [[15.84, 42.853], [11.562, 11.42]], planned_length: 31.7228, driven_length: 30.428, optimal_time: 10.1427, step_limit: 61, oracle_steps: 31, min_clearance: 4.3627, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4876, average_visibility: 6.9237, dispersion: 1.1562, characteristic_dimension: 9.2978, tortuosity: 1.0, trap_depth: 0.0, score: 0.1733}
  - name: head_on-easy-017
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [6.818, 37.289], heading: -1.462}
    target: {center: [25.244, 6.573], radius: 2.0}
    obstacles:
      - {center: [10.311, 17.385], radius: 2.0, velocity: [-0.257, 0.429]}
      - {center: [21.459, 24.073], radius: 2.0, velocity: [-0.257, 0.429]}
    oracle: {waypoints: [[6.818, 37.289], [25.244, 6.573]], planned_length: 35.8189, driven_length: 34.2215, optimal_time: 11.4072, step_limit: 69, oracle_steps: 35, min_clearance: 3.9681, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7593, average_visibility: 6.9288, dispersion: 1.1034, characteristic_dimension: 9.3476, tortuosity: 1.0, trap_depth: 0.0, score: 0.1934}
  - name: head_on-easy-018
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [8.783, 36.82], heading: -0.3}
    target: {center: [39.844, 41.404], radius: 2.0}
    obstacles:
      - {center: [29.103, 33.927], radius: 2.0, velocity: [-0.495, -0.073]}
      - {center: [27.205, 46.788], radius: 2.0, velocity: [-0.495, -0.073]}
    oracle: {waypoints: [[8.783, 36.82], [39.844, 41.404]], planned_length: 31.3974, driven_length: 30.2036, optimal_time: 10.0679, step_limit: 61, oracle_steps: 31, min_clearance: 3.6298, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8327, average_visibility: 6.9194, dispersion: 1.1811, characteristic_dimension: 9.3518, tortuosity: 1.0, trap_depth: 0.0, score: 0.1929}
  - name: head_on-easy-019
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [43.055, 6.248], heading: 2.119}
    target: {center: [21.996, 32.806], radius: 2.0}
    obstacles:
      - {center: [36.015, 25.725], radius: 2.0, velocity: [0.311, -0.392]}
      - {center: [25.829, 17.648], radius: 2.0, velocity: [0.311, -0.392]}
    oracle: {waypoints: [[43.055, 6.248], [21.996, 32.806]], planned_length: 33.8941, driven_length: 32.4915, optimal_time: 10.8305, step_limit: 65, oracle_steps: 33, min_clearance: 4.4934, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4139, average_visibility: 6.9278, dispersion: 1.1387, characteristic_dimension: 9.2061, tortuosity: 1.0, trap_depth: 0.0, score: 0.1764}
  - name: head_on-easy-020
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [20.256, 10.477], heading: 0.978}
    target: {center: [38.758, 39.396], radius: 2.0}
    obstacles:
      - {center: [37.313, 23.991], radius: 2.0, velocity: [-0.269, -0.421]}
      - {center: [26.363, 30.997], radius: 2.0, velocity: [-0.269, -0.421]}
    oracle: {waypoints: [[20.256, 10.477], [38.758, 39.396]], planned_length: 34.3312, driven_length: 32.4956, optimal_time: 10.8319, step_limit: 65, oracle_steps: 33, min_clearance: 3.9333, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9127, average_visibility: 6.9269, dispersion: 1.0791, characteristic_dimension: 9.5152, tortuosity: 1.0, trap_depth: 0.0, score: 0.1857}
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
    oracle: {waypoints: [[44.75, 7.553], [28.01, 32.481]], planned_length: 30.0272, driven_length: 28.4969, optimal_time: 9.499, step_limit: 57, oracle_steps: 29, min_clearance: 3.8354, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7528, average_visibility: 6.9031, dispersion: 1.459, characteristic_dimension: 9.6399, tortuosity: 1.0, trap_depth: 0.0, score: 0.1972}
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
    oracle: {waypoints: [[39.929, 14.647], [5.881, 8.915]], planned_length: 34.5271, driven_length: 33.0771, optimal_time: 11.0257, step_limit: 67, oracle_steps: 34, min_clearance: 3.393, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5586, average_visibility: 6.9214, dispersion: 1.1857, characteristic_dimension: 9.4561, tortuosity: 1.0, trap_depth: 0.0, score: 0.1997}
  - name: head_on-easy-023
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [43.714, 30.356], heading: 2.848}
    target: {center: [10.584, 24.289], radius: 2.0}
    obstacles:
      - {center: [25.584, 34.398], radius: 2.0, velocity: [0.492, 0.09]}
      - {center: [27.926, 21.611], radius: 2.0, velocity: [0.492, 0.09]}
    oracle: {waypoints: [[43.714, 30.356], [10.584, 24.289]], planned_length: 33.6809, driven_length: 32.1527, optimal_time: 10.7176, step_limit: 65, oracle_steps: 33, min_clearance: 3.9309, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7602, average_visibility: 6.9228, dispersion: 1.1471, characteristic_dimension: 9.5942, tortuosity: 1.0, trap_depth: 0.0, score: 0.1907}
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
    oracle: {waypoints: [[9.378, 7.398], [19.639, 39.739]], planned_length: 33.9298, driven_length: 32.418, optimal_time: 10.806, step_limit: 65, oracle_steps: 33, min_clearance: 3.7542, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8088, average_visibility: 6.9244, dispersion: 1.0803, characteristic_dimension: 9.11, tortuosity: 1.0, trap_depth: 0.0, score: 0.1951}
  - name: head_on-easy-025
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [33.658, 38.586], heading: -2.282}
    target: {center: [5.445, 21.741], radius: 2.0}
    obstacles:
      - {center: [9.773, 31.159], radius: 2.0, velocity: [0.429, 0.256]}
      - {center: [16.437, 19.998], radius: 2.0, velocity: [0.429, 0.256]}
    oracle: {waypoints: [[33.658, 38.586], [5.445, 21.741]], planned_length: 32.8592, driven_length: 31.3495, optimal_time: 10.4498, step_limit: 63, oracle_steps: 32, min_clearance: 3.8501, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8672, average_visibility: 6.9167, dispersion: 1.2782, characteristic_dimension: 9.3364, tortuosity: 1.0, trap_depth: 0.0, score: 0.1942}
  - name: head_on-easy-026
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [16.336, 25.699], heading: -0.827}
    target: {center: [44.942, 6.605], radius: 2.0}
    obstacles:
      - {center: [34.088, 5.923], radius: 2.0, velocity: [-0.416, 0.278]}
      - {center: [41.306, 16.735], radius: 2.0, velocity: [-0.416, 0.278]}
    oracle: {waypoints: [[16.336, 25.699], [44.942, 6.605]], planned_length: 34.3931, driven_length: 33.4242, optimal_time: 11.1414, step_limit: 67, oracle_steps: 34, min_clearance: 4.3599, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.41, average_visibility: 6.9183, dispersion: 1.2518, characteristic_dimension: 9.6551, tortuosity: 1.0, trap_depth: 0.0, score: 0.1723}
  - name: head_on-easy-027
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [22.205, 30.796], heading: -0.859}
    target: {center: [44.265, 5.508], radius: 2.0}
    obstacles:
      - {center: [28.364, 14.778], radius: 2.0, velocity: [-0.329, 0.377]}
      - {center: [38.16, 23.324], radius: 2.0, velocity: [-0.329, 0.377]}
    oracle: {waypoints: [[22.205, 30.796], [44.265, 5.508]], planned_length: 33.5578, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 3.8939, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.8895, average_visibility: 6.9157, dispersion: 1.3529, characteristic_dimension: 9.0688, tortuosity: 1.0, trap_depth: 0.0, score: 0.1992}
  - name: head_on-easy-028
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [10.26, 26.792], heading: -0.723}
    target: {center: [39.564, 7.238], radius: 2.0}
    obstacles:
      - {center: [29.14, 6.936], radius: 2.0, velocity: [-0.416, 0.278]}
      - {center: [36.356, 17.75], radius: 2.0, velocity: [-0.416, 0.278]}
    oracle: {waypoints: [[10.26, 26.792], [39.564, 7.238]], planned_length: 35.229, driven_length: 33.4866, optimal_time: 11.1622, step_limit: 67, oracle_steps: 34, min_clearance: 4.0628, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0333, average_visibility: 6.9304, dispersion: 1.0282, characteristic_dimension: 9.6589, tortuosity: 1.0, trap_depth: 0.0, score: 0.1788}
  - name: head_on-easy-029
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [42.807, 36.994], heading: -2.296}
    target: {center: [36.068, 7.443], radius: 2.0}
    obstacles:
      - {center: [33.149, 23.918], radius: 2.0, velocity: [0.111, 0.487]}
      - {center: [45.824, 21.028], radius: 2.0, velocity: [0.111, 0.487]}
    oracle: {waypoints: [[42.807, 36.994], [36.068, 7.443]], planned_length: 30.3097, driven_length: 29.1008, optimal_time: 9.7003, step_limit: 59, oracle_steps: 30, min_clearance: 4.4597, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.491, average_visibility: 6.9186, dispersion: 1.2033, characteristic_dimension: 9.4633, tortuosity: 1.0, trap_depth: 0.0, score: 0.1718}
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
    oracle: {waypoints: [[12.367, 32.936], [34.48, 6.611]], planned_length: 34.3801, driven_length: 33.0823, optimal_time: 11.0274, step_limit: 67, oracle_steps: 34, min_clearance: 4.2811, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4728, average_visibility: 6.9306, dispersion: 1.1367, characteristic_dimension: 9.1178, tortuosity: 1.0, trap_depth: 0.0, score: 0.1759}
  - name: head_on-easy-031
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [33.905, 7.337], heading: 1.659}
    target: {center: [30.616, 41.349], radius: 2.0}
    obstacles:
      - {center: [38.21, 24.149], radius: 2.0, velocity: [0.048, -0.498]}
      - {center: [25.27, 22.897], radius: 2.0, velocity: [0.048, -0.498]}
    oracle: {waypoints: [[33.905, 7.337], [30.616, 41.349]], planned_length: 34.1707, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 3.9082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.903, average_visibility: 6.926, dispersion: 1.087, characteristic_dimension: 9.1419, tortuosity: 1.0, trap_depth: 0.0, score: 0.1919}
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
    oracle: {waypoints: [[38.822, 25.596], [6.216, 13.33]], planned_length: 34.8368, driven_length: 33.4959, optimal_time: 11.1653, step_limit: 67, oracle_steps: 34, min_clearance: 4.2348, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1982, average_visibility: 6.9306, dispersion: 1.1348, characteristic_dimension: 9.0217, tortuosity: 1.0, trap_depth: 0.0, score: 0.1856}
  - name: head_on-easy-033
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [10.654, 16.295], heading: 1.26}
    target: {center: [30.818, 40.588], radius: 2.0}
    obstacles:
      - {center: [30.02, 29.481], radius: 2.0, velocity: [-0.319, -0.385]}
      - {center: [20.017, 37.784], radius: 2.0, velocity: [-0.319, -0.385]}
    oracle: {waypoints: [[10.654, 16.295], [30.818, 40.588]], planned_length: 31.5711, driven_length: 30.2829, optimal_time: 10.0943, step_limit: 61, oracle_steps: 31, min_clearance: 4.4263, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.485, average_visibility: 6.9243, dispersion: 1.1562, characteristic_dimension: 9.1366, tortuosity: 1.0, trap_depth: 0.0, score: 0.1758}
  - name: head_on-easy-034
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [38.284, 42.09], heading: -2.037}
    target: {center: [9.491, 22.341], radius: 2.0}
    obstacles:
      - {center: [15.148, 33.58], radius: 2.0, velocity: [0.412, 0.283]}
      - {center: [22.501, 22.859], radius: 2.0, velocity: [0.412, 0.283]}
    oracle: {waypoints: [[38.284, 42.09], [9.491, 22.341]], planned_length: 34.915, driven_length: 34.0951, optimal_time: 11.365, step_limit: 69, oracle_steps: 35, min_clearance: 4.0118, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0723, average_visibility: 6.9296, dispersion: 1.0355, characteristic_dimension: 9.5669, tortuosity: 1.0, trap_depth: 0.0, score: 0.1791}
  - name: head_on-easy-035
    dim: 2
    family: head_on
    tier: easy
    step_limit: 57
    start: {position: [13.038, 32.467], heading: -0.888}
    target: {center: [26.264, 5.31], radius: 2.0}
    obstacles:
      - {center: [15.882, 9.713], radius: 2.0, velocity: [-0.219, 0.45]}
      - {center: [27.57, 15.405], radius: 2.0, velocity: [-0.219, 0.45]}
    oracle: {waypoints: [[13.038, 32.467], [26.264, 5.31]], planned_length: 30.2065, driven_length: 28.43, optimal_time: 9.4767, step_limit: 57, oracle_steps: 29, min_clearance: 3.4523, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5956, average_visibility: 6.9024, dispersion: 1.3115, characteristic_dimension: 9.0549, tortuosity: 1.0, trap_depth: 0.0, score: 0.2077}
  - name: head_on-easy-036
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [42.553, 10.062], heading: 2.343}
    target: {center: [14.229, 25.775], radius: 2.0}
    obstacles:
      - {center: [26.548, 27.284], radius: 2.0, velocity: [0.437, -0.243]}
      - {center: [20.241, 15.916], radius: 2.0, velocity: [0.437, -0.243]}
    oracle: {waypoints: [[42.553, 10.062], [14.229, 25.775]], planned_length: 32.3905, driven_length: 31.3782, optimal_time: 10.4594, step_limit: 63, oracle_steps: 32, min_clearance: 3.8144, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7115, average_visibility: 6.9209, dispersion: 1.1298, characteristic_dimension: 9.2017, tortuosity: 1.0, trap_depth: 0.0, score: 0.1978}
  - name: head_on-easy-037
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [38.831, 8.041], heading: 2.061}
    target: {center: [16.138, 32.298], radius: 2.0}
    obstacles:
      - {center: [31.202, 25.486], radius: 2.0, velocity: [0.342, -0.365]}
      - {center: [21.708, 16.605], radius: 2.0, velocity: [0.342, -0.365]}
    oracle: {waypoints: [[38.831, 8.041], [16.138, 32.298]], planned_length: 33.2171, driven_length: 31.4052, optimal_time: 10.4684, step_limit: 63, oracle_steps: 32, min_clearance: 4.217, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3498, average_visibility: 6.9278, dispersion: 1.1791, characteristic_dimension: 9.0171, tortuosity: 1.0, trap_depth: 0.0, score: 0.1821}
  - name: head_on-easy-038
    dim: 2
    family: head_on
    tier: easy
    step_limit: 69
    start: {position: [41.685, 34.823], heading: -3.138}
    target: {center: [8.696, 21.043], radius: 2.0}
    obstacles:
      - {center: [25.197, 34.672], radius: 2.0, velocity: [0.461, 0.193]}
      - {center: [30.208, 22.677], radius: 2.0, velocity: [0.461, 0.193]}
    oracle: {waypoints: [[41.685, 34.823], [8.696, 21.043]], planned_length: 35.7514, driven_length: 34.27, optimal_time: 11.4233, step_limit: 69, oracle_steps: 35, min_clearance: 4.1875, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2193, average_visibility: 6.9341, dispersion: 1.0759, characteristic_dimension: 9.0053, tortuosity: 1.0, trap_depth: 0.0, score: 0.1839}
  - name: head_on-easy-039
    dim: 2
    family: head_on
    tier: easy
    step_limit: 61
    start: {position: [6.031, 14.365], heading: 0.964}
    target: {center: [21.221, 42.189], radius: 2.0}
    obstacles:
      - {center: [19.791, 24.212], radius: 2.0, velocity: [-0.24, -0.439]}
      - {center: [8.38, 30.441], radius: 2.0, velocity: [-0.24, -0.439]}
    oracle: {waypoints: [[6.031, 14.365], [21.221, 42.189]], planned_length: 31.7003, driven_length: 30.4963, optimal_time: 10.1654, step_limit: 61, oracle_steps: 31, min_clearance: 3.5614, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6434, average_visibility: 6.9133, dispersion: 1.3281, characteristic_dimension: 9.1795, tortuosity: 1.0, trap_depth: 0.0, score: 0.2045}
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
    oracle: {waypoints: [[40.87, 26.206], [9.528, 43.498]], planned_length: 35.7957, driven_length: 34.3854, optimal_time: 11.4618, step_limit: 69, oracle_steps: 35, min_clearance: 4.0277, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2099, average_visibility: 6.9317, dispersion: 1.1034, characteristic_dimension: 9.2156, tortuosity: 1.0, trap_depth: 0.0, score: 0.1817}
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
    oracle: {waypoints: [[39.689, 25.301], [7.761, 11.439]], planned_length: 34.8074, driven_length: 33.225, optimal_time: 11.075, step_limit: 67, oracle_steps: 34, min_clearance: 3.9564, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.1635, average_visibility: 6.9311, dispersion: 1.1064, characteristic_dimension: 9.0037, tortuosity: 1.0, trap_depth: 0.0, score: 0.1863}
  - name: head_on-easy-042
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [25.184, 37.582], heading: -0.81}
    target: {center: [42.301, 6.995], radius: 2.0}
    obstacles:
      - {center: [31.593, 14.58], radius: 2.0, velocity: [-0.244, 0.436]}
      - {center: [42.937, 20.928], radius: 2.0, velocity: [-0.244, 0.436]}
    oracle: {waypoints: [[25.184, 37.582], [42.301, 6.995]], planned_length: 35.0508, driven_length: 33.4143, optimal_time: 11.1381, step_limit: 67, oracle_steps: 34, min_clearance: 3.7119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6406, average_visibility: 6.9249, dispersion: 1.0704, characteristic_dimension: 9.2123, tortuosity: 1.0, trap_depth: 0.0, score: 0.1984}
  - name: head_on-easy-043
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [32.833, 41.827], heading: -1.413}
    target: {center: [40.046, 7.627], radius: 2.0}
    obstacles:
      - {center: [30.815, 23.686], radius: 2.0, velocity: [-0.103, 0.489]}
      - {center: [43.535, 26.368], radius: 2.0, velocity: [-0.103, 0.489]}
    oracle: {waypoints: [[32.833, 41.827], [40.046, 7.627]], planned_length: 34.9524, driven_length: 33.4962, optimal_time: 11.1654, step_limit: 67, oracle_steps: 34, min_clearance: 3.7233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7183, average_visibility: 6.9263, dispersion: 1.0922, characteristic_dimension: 9.5705, tortuosity: 1.0, trap_depth: 0.0, score: 0.1911}
  - name: head_on-easy-044
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [32.371, 36.52], heading: -2.213}
    target: {center: [13.775, 7.456], radius: 2.0}
    obstacles:
      - {center: [14.009, 20.786], radius: 2.0, velocity: [0.269, 0.421]}
      - {center: [24.96, 13.779], radius: 2.0, velocity: [0.269, 0.421]}
    oracle: {waypoints: [[32.371, 36.52], [13.775, 7.456]], planned_length: 34.504, driven_length: 33.4968, optimal_time: 11.1656, step_limit: 67, oracle_steps: 34, min_clearance: 4.0722, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0109, average_visibility: 6.9289, dispersion: 1.0429, characteristic_dimension: 9.5167, tortuosity: 1.0, trap_depth: 0.0, score: 0.1819}
  - name: head_on-easy-045
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [10.794, 33.76], heading: -1.415}
    target: {center: [31.971, 6.238], radius: 2.0}
    obstacles:
      - {center: [15.705, 16.784], radius: 2.0, velocity: [-0.305, 0.396]}
      - {center: [26.008, 24.712], radius: 2.0, velocity: [-0.305, 0.396]}
    oracle: {waypoints: [[10.794, 33.76], [31.971, 6.238]], planned_length: 34.7264, driven_length: 33.1023, optimal_time: 11.0341, step_limit: 67, oracle_steps: 34, min_clearance: 4.2976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.462, average_visibility: 6.9291, dispersion: 1.1143, characteristic_dimension: 9.2617, tortuosity: 1.0, trap_depth: 0.0, score: 0.1736}
  - name: head_on-easy-046
    dim: 2
    family: head_on
    tier: easy
    step_limit: 67
    start: {position: [5.334, 9.758], heading: 0.547}
    target: {center: [34.454, 29.538], radius: 2.0}
    obstacles:
      - {center: [26.754, 16.949], radius: 2.0, velocity: [-0.414, -0.281]}
      - {center: [19.45, 27.703], radius: 2.0, velocity: [-0.414, -0.281]}
    oracle: {waypoints: [[5.334, 9.758], [34.454, 29.538]], planned_length: 35.2026, driven_length: 33.4962, optimal_time: 11.1654, step_limit: 67, oracle_steps: 34, min_clearance: 4.0354, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0857, average_visibility: 6.9226, dispersion: 1.169, characteristic_dimension: 9.6105, tortuosity: 1.0, trap_depth: 0.0, score: 0.181}
  - name: head_on-easy-047
    dim: 2
    family: head_on
    tier: easy
    step_limit: 65
    start: {position: [44.88, 5.571], heading: 1.66}
    target: {center: [44.686, 39.374], radius: 2.0}
    obstacles:
      - {center: [48.0, 28.609], radius: 2.0, velocity: [0.003, -0.5]}
      - {center: [38.584, 28.535], radius: 2.0, velocity: [0.003, -0.5]}
    oracle: {waypoints: [[44.88, 5.571], [43.25, 19.0], [43.25, 30.5], [44.686, 39.374]], planned_length: 34.017, driven_length: 32.3615, optimal_time: 10.7872, step_limit: 65, oracle_steps: 33, min_clearance: 2.5027, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.6379, average_visibility: 6.7007, dispersion: 2.9855, characteristic_dimension: 5.36, tortuosity: 1.0063, trap_depth: 0.0, score: 0.3335}
  - name: head_on-easy-048
    dim: 2
    family: head_on
    tier: easy
    step_limit: 59
    start: {position: [24.172, 39.909], heading: -1.983}
    target: {center: [11.646, 11.441], radius: 2.0}
    obstacles:
      - {center: [12.219, 29.078], radius: 2.0, velocity: [0.201, 0.458]}
      - {center: [24.118, 23.842], radius: 2.0, velocity: [0.201, 0.458]}
    oracle: {waypoints: [[24.172, 39.909], [11.646, 11.441]], planned_length: 31.1019, driven_length: 29.4953, optimal_time: 9.8318, step_limit: 59, oracle_steps: 30, min_clearance: 4.4215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4186, average_visibility: 6.9239, dispersion: 1.2698, characteristic_dimension: 9.0075, tortuosity: 1.0, trap_depth: 0.0, score: 0.1821}
  - name: head_on-easy-049
    dim: 2
    family: head_on
    tier: easy
    step_limit: 63
    start: {position: [9.898, 28.987], heading: -0.165}
    target: {center: [41.368, 20.244], radius: 2.0}
    obstacles:
      - {center: [24.843, 18.524], radius: 2.0, velocity: [-0.482, 0.134]}
      - {center: [28.323, 31.05], radius: 2.0, velocity: [-0.482, 0.134]}
    oracle: {waypoints: [[9.898, 28.987], [41.368, 20.244]], planned_length: 32.6619, driven_length: 31.4968, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 4.0751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0801, average_visibility: 6.9241, dispersion: 1.1515, characteristic_dimension: 9.2316, tortuosity: 1.0, trap_depth: 0.0, score: 0.1865}
