layouts:
  - name: convoy-medium-000
    dim: 2
    family: convoy
    tier: medium
    step_limit: 78
    start: {position: [28.616, 40.826], heading: -1.277}
    target: {center: [28.616, 5.421], radius: 2.0}
    obstacles:
      - {center: [26.357, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [29.063, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [31.768, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [34.473, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [37.179, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.884, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.589, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.295, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.357, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.518, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.679, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.839, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 21.074], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[28.616, 40.826], [21.375, 33.5], [20.75, 30.125], [21.125, 19.375], [28.616, 5.421]], planned_length: 40.3271, driven_length: 38.8999, optimal_time: 12.9666, step_limit: 78, oracle_steps: 43, min_clearance: 3.6507, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4894, average_visibility: 6.9273, dispersion: 0.9816, characteristic_dimension: 9.0035, tortuosity: 1.139, trap_depth: 0.0, score: 0.2246}
  - name: convoy-medium-001
    dim: 2
    family: convoy
    tier: medium
    step_limit: 57
    start: {position: [34.635, 41.933], heading: -1.624}
    target: {center: [34.635, 11.727], radius: 2.0}
    obstacles:
      - {center: [43.457, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.728, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.457, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.611, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [24.765, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [21.92, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [19.074, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [16.228, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.383, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.537, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.691, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.846, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 23.933], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[34.635, 41.933], [34.635, 11.727]], planned_length: 30.206, driven_length: 28.4962, optimal_time: 9.4987, step_limit: 57, oracle_steps: 29, min_clearance: 2.1774, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1815, average_visibility: 6.856, dispersion: 0.8689, characteristic_dimension: 9.0145, tortuosity: 1.0, trap_depth: 0.0, score: 0.2431}
  - name: convoy-medium-002
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [36.78, 40.61], heading: 2.856}
    target: {center: [6.246, 40.61], radius: 2.0}
    obstacles:
      - {center: [20.688, 34.52], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 31.563], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 28.607], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 25.651], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 22.694], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 19.738], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 16.782], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 13.825], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 10.869], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 7.913], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 4.956], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 47.52], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.688, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[36.78, 40.61], [6.246, 40.61]], planned_length: 30.534, driven_length: 29.3831, optimal_time: 9.7944, step_limit: 59, oracle_steps: 30, min_clearance: 4.063, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0909, average_visibility: 6.921, dispersion: 1.2903, characteristic_dimension: 9.0055, tortuosity: 1.0, trap_depth: 0.0, score: 0.1926}
  - name: convoy-medium-003
    dim: 2
    family: convoy
    tier: medium
    step_limit: 69
    start: {position: [44.932, 33.197], heading: 2.953}
    target: {center: [10.303, 33.197], radius: 2.0}
    obstacles:
      - {center: [23.668, 30.359], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 27.523], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 24.687], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 21.851], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 19.015], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 16.18], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 13.344], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 10.508], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 7.672], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 4.836], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 43.359], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 45.68], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.668, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[44.932, 33.197], [34.125, 35.875], [22.0, 35.625], [10.303, 33.197]], planned_length: 35.2078, driven_length: 34.1637, optimal_time: 11.3879, step_limit: 69, oracle_steps: 35, min_clearance: 3.4006, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4039, average_visibility: 6.9115, dispersion: 1.0986, characteristic_dimension: 9.0175, tortuosity: 1.0167, trap_depth: 0.0, score: 0.2122}
  - name: convoy-medium-004
    dim: 2
    family: convoy
    tier: medium
    step_limit: 66
    start: {position: [41.821, 17.813], heading: 2.788}
    target: {center: [7.651, 17.813], radius: 2.0}
    obstacles:
      - {center: [24.989, 8.434], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 6.289], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 4.145], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 21.434], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 24.386], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 27.337], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 30.289], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 33.241], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 36.193], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 39.145], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 42.096], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 45.048], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.989, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[41.821, 17.813], [7.651, 17.813]], planned_length: 34.17, driven_length: 32.8511, optimal_time: 10.9504, step_limit: 66, oracle_steps: 51, min_clearance: 1.6618, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6254, average_visibility: 6.8748, dispersion: 0.5652, characteristic_dimension: 8.629, tortuosity: 1.0, trap_depth: 0.0, score: 0.259}
  - name: convoy-medium-005
    dim: 2
    family: convoy
    tier: medium
    step_limit: 83
    start: {position: [42.76, 16.548], heading: 2.967}
    target: {center: [11.279, 16.548], radius: 2.0}
    obstacles:
      - {center: [25.498, 21.73], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 18.911], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 16.093], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 13.274], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 10.456], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 7.637], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 4.819], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 34.73], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 37.384], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 40.038], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 42.692], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 45.346], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.498, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[42.76, 16.548], [38.625, 25.375], [36.5, 26.875], [32.875, 27.25], [24.375, 27.125], [22.0, 26.0], [11.279, 16.548]], planned_length: 41.4145, driven_length: 41.1694, optimal_time: 13.7231, step_limit: 83, oracle_steps: 46, min_clearance: 3.5508, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5003, average_visibility: 6.9327, dispersion: 0.8503, characteristic_dimension: 9.0056, tortuosity: 1.3155, trap_depth: 0.0, score: 0.241}
  - name: convoy-medium-006
    dim: 2
    family: convoy
    tier: medium
    step_limit: 95
    start: {position: [40.307, 6.906], heading: 1.667}
    target: {center: [40.307, 42.722], radius: 2.0}
    obstacles:
      - {center: [20.954, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.246, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.539, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.831, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.123, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.415, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.708, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.954, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.763, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.572, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.382, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.191, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 23.114], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[40.307, 6.906], [31.375, 8.25], [29.25, 10.25], [28.375, 12.875], [28.625, 24.5], [29.75, 26.75], [40.307, 42.722]], planned_length: 48.0066, driven_length: 47.2177, optimal_time: 15.7392, step_limit: 95, oracle_steps: 53, min_clearance: 3.6255, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4999, average_visibility: 6.9434, dispersion: 0.7526, characteristic_dimension: 9.0012, tortuosity: 1.3404, trap_depth: 0.0, score: 0.2412}
  - name: convoy-medium-007
    dim: 2
    family: convoy
    tier: medium
    step_limit: 81
    start: {position: [34.516, 41.246], heading: -1.308}
    target: {center: [34.516, 8.211], radius: 2.0}
    obstacles:
      - {center: [29.825, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [32.421, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [35.018, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [37.614, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [40.211, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.807, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.404, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [16.825, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.86, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.895, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.93, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.965, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 22.208], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[34.516, 41.246], [26.0, 35.5], [24.875, 33.0], [24.875, 21.5], [25.875, 19.125], [34.516, 8.211]], planned_length: 41.0122, driven_length: 40.0091, optimal_time: 13.3364, step_limit: 81, oracle_steps: 45, min_clearance: 2.9194, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.9512, average_visibility: 6.9226, dispersion: 0.8072, characteristic_dimension: 9.0059, tortuosity: 1.2415, trap_depth: 0.0, score: 0.2494}
  - name: convoy-medium-008
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [8.076, 38.272], heading: -1.206}
    target: {center: [8.076, 7.244], radius: 2.0}
    obstacles:
      - {center: [14.576, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [17.361, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [20.147, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.932, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [25.717, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [28.503, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [31.288, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [34.073, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.859, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.644, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.429, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.215, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 20.97], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[8.076, 38.272], [8.076, 7.244]], planned_length: 31.028, driven_length: 29.3019, optimal_time: 9.7673, step_limit: 59, oracle_steps: 30, min_clearance: 4.1878, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0762, average_visibility: 6.9105, dispersion: 1.2857, characteristic_dimension: 8.5771, tortuosity: 1.0, trap_depth: 0.0, score: 0.1997}
  - name: convoy-medium-009
    dim: 2
    family: convoy
    tier: medium
    step_limit: 76
    start: {position: [36.15, 7.501], heading: 1.099}
    target: {center: [36.15, 39.219], radius: 2.0}
    obstacles:
      - {center: [19.879, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.899, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.919, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.939, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.96, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.98, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [32.879, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [35.399, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [37.919, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [40.439, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.96, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.48, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 26.093], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[36.15, 7.501], [28.125, 14.25], [27.375, 16.375], [27.625, 27.75], [28.75, 29.75], [36.15, 39.219]], planned_length: 38.4292, driven_length: 37.5417, optimal_time: 12.5139, step_limit: 76, oracle_steps: 43, min_clearance: 3.5756, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4255, average_visibility: 6.9264, dispersion: 0.9032, characteristic_dimension: 9.0228, tortuosity: 1.2116, trap_depth: 0.0, score: 0.2334}
  - name: convoy-medium-010
    dim: 2
    family: convoy
    tier: medium
    step_limit: 91
    start: {position: [41.897, 44.399], heading: 2.699}
    target: {center: [6.807, 44.399], radius: 2.0}
    obstacles:
      - {center: [23.097, 24.997], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 22.123], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 19.248], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 16.373], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 13.499], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 10.624], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 7.749], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 4.875], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 37.997], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 40.498], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 42.999], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 45.499], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.097, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[41.897, 44.399], [37.75, 35.0], [35.875, 33.25], [32.875, 32.5], [21.875, 32.625], [19.25, 34.0], [6.807, 44.399]], planned_length: 46.1106, driven_length: 45.1479, optimal_time: 15.0493, step_limit: 91, oracle_steps: 51, min_clearance: 3.6402, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4639, average_visibility: 6.931, dispersion: 0.9462, characteristic_dimension: 9.006, tortuosity: 1.3141, trap_depth: 0.0, score: 0.244}
  - name: convoy-medium-011
    dim: 2
    family: convoy
    tier: medium
    step_limit: 68
    start: {position: [41.602, 5.309], heading: -2.977}
    target: {center: [7.557, 5.309], radius: 2.0}
    obstacles:
      - {center: [25.977, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 11.809], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 14.593], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 17.377], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 20.161], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 22.945], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 25.729], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 28.513], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 31.297], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 34.08], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 36.864], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 39.648], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 42.432], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 45.216], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.977, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[41.602, 5.309], [37.0, 6.875], [24.25, 6.875], [7.557, 5.309]], planned_length: 34.3774, driven_length: 33.5967, optimal_time: 11.1989, step_limit: 68, oracle_steps: 35, min_clearance: 2.6066, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8756, average_visibility: 6.7463, dispersion: 2.8633, characteristic_dimension: 5.8119, tortuosity: 1.0098, trap_depth: 0.0, score: 0.3163}
  - name: convoy-medium-012
    dim: 2
    family: convoy
    tier: medium
    step_limit: 102
    start: {position: [43.172, 9.435], heading: 1.503}
    target: {center: [43.172, 43.54], radius: 2.0}
    obstacles:
      - {center: [20.145, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [17.553, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [14.961, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.369, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [9.776, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.184, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.592, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.145, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.116, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.087, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.058, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.029, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 28.896], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[43.172, 9.435], [30.0, 14.375], [28.125, 16.625], [27.625, 18.625], [27.875, 30.5], [28.875, 32.375], [43.172, 43.54]], planned_length: 51.201, driven_length: 50.8615, optimal_time: 16.9538, step_limit: 102, oracle_steps: 57, min_clearance: 3.608, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.459, average_visibility: 6.945, dispersion: 0.7573, characteristic_dimension: 9.0027, tortuosity: 1.5013, trap_depth: 0.0, score: 0.2558}
  - name: convoy-medium-013
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [5.512, 9.298], heading: 0.039}
    target: {center: [39.07, 9.298], radius: 2.0}
    obstacles:
      - {center: [20.803, 15.558], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 18.507], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 21.456], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 24.406], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 27.355], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 30.304], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 33.253], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 36.203], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 39.152], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 42.101], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 45.051], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 2.558], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.803, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[5.512, 9.298], [39.07, 9.298]], planned_length: 33.558, driven_length: 32.4959, optimal_time: 10.832, step_limit: 65, oracle_steps: 33, min_clearance: 4.3017, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2603, average_visibility: 6.9251, dispersion: 1.2353, characteristic_dimension: 9.0018, tortuosity: 1.0, trap_depth: 0.0, score: 0.1863}
  - name: convoy-medium-014
    dim: 2
    family: convoy
    tier: medium
    step_limit: 90
    start: {position: [8.807, 6.36], heading: -0.456}
    target: {center: [43.609, 6.36], radius: 2.0}
    obstacles:
      - {center: [28.494, 25.647], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 28.441], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 31.235], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 34.029], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 36.824], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 39.618], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 42.412], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 45.206], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 12.647], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 9.985], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 7.324], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 4.662], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [28.494, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[8.807, 6.36], [14.75, 16.75], [17.125, 18.0], [29.0, 18.125], [31.375, 17.375], [43.609, 6.36]], planned_length: 45.4818, driven_length: 44.7106, optimal_time: 14.9035, step_limit: 90, oracle_steps: 51, min_clearance: 3.485, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4009, average_visibility: 6.9361, dispersion: 0.8962, characteristic_dimension: 9.0045, tortuosity: 1.3069, trap_depth: 0.0, score: 0.2441}
  - name: convoy-medium-015
    dim: 2
    family: convoy
    tier: medium
    step_limit: 84
    start: {position: [40.654, 35.524], heading: -2.842}
    target: {center: [7.838, 35.524], radius: 2.0}
    obstacles:
      - {center: [23.055, 17.149], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 14.624], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 12.099], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 9.574], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 7.05], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 4.525], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 30.149], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 33.124], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 36.099], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 39.074], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 42.05], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 45.025], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.055, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[40.654, 35.524], [36.75, 26.75], [34.625, 25.375], [21.5, 25.375], [7.838, 35.524]], planned_length: 42.2786, driven_length: 41.6932, optimal_time: 13.8977, step_limit: 84, oracle_steps: 47, min_clearance: 2.664, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.774, average_visibility: 6.9218, dispersion: 0.7719, characteristic_dimension: 9.0, tortuosity: 1.2884, trap_depth: 0.0, score: 0.2591}
  - name: convoy-medium-016
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [38.395, 24.929], heading: 2.894}
    target: {center: [6.469, 24.929], radius: 2.0}
    obstacles:
      - {center: [19.411, 23.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 20.94], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 18.235], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 15.529], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 12.823], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 10.117], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 7.412], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 4.706], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 36.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 39.485], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 42.323], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 45.162], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.411, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[38.395, 24.929], [29.0, 29.125], [17.625, 28.875], [6.469, 24.929]], planned_length: 33.5005, driven_length: 32.4286, optimal_time: 10.8095, step_limit: 65, oracle_steps: 34, min_clearance: 3.3047, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3701, average_visibility: 6.9149, dispersion: 1.0882, characteristic_dimension: 9.0023, tortuosity: 1.0493, trap_depth: 0.0, score: 0.2183}
  - name: convoy-medium-017
    dim: 2
    family: convoy
    tier: medium
    step_limit: 72
    start: {position: [44.976, 23.532], heading: 2.937}
    target: {center: [13.663, 23.532], radius: 2.0}
    obstacles:
      - {center: [31.117, 9.864], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 7.242], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 4.621], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 22.864], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 25.657], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 28.45], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 31.242], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 34.035], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 36.828], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 39.621], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 42.414], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 45.207], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [31.117, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[44.976, 23.532], [45.125, 20.5], [43.5, 18.5], [41.375, 17.5], [30.75, 17.375], [13.663, 23.532]], planned_length: 36.7493, driven_length: 35.8729, optimal_time: 11.9576, step_limit: 72, oracle_steps: 44, min_clearance: 3.3988, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4218, average_visibility: 6.881, dispersion: 1.2838, characteristic_dimension: 9.0242, tortuosity: 1.1736, trap_depth: 0.0, score: 0.2381}
  - name: convoy-medium-018
    dim: 2
    family: convoy
    tier: medium
    step_limit: 99
    start: {position: [8.968, 6.53], heading: -0.461}
    target: {center: [43.741, 6.53], radius: 2.0}
    obstacles:
      - {center: [25.714, 27.822], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 30.704], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 33.587], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 36.469], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 39.352], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 42.235], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 45.117], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 14.822], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 12.257], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 9.693], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 7.129], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 4.564], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.714, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[8.968, 6.53], [10.875, 17.5], [13.0, 19.625], [14.75, 20.25], [27.25, 20.125], [29.0, 19.25], [43.741, 6.53]], planned_length: 49.9255, driven_length: 49.0776, optimal_time: 16.3592, step_limit: 99, oracle_steps: 57, min_clearance: 3.5432, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3937, average_visibility: 6.943, dispersion: 0.796, characteristic_dimension: 9.0022, tortuosity: 1.4358, trap_depth: 0.0, score: 0.2535}
  - name: convoy-medium-019
    dim: 2
    family: convoy
    tier: medium
    step_limit: 78
    start: {position: [28.601, 7.907], heading: 2.072}
    target: {center: [28.601, 43.164], radius: 2.0}
    obstacles:
      - {center: [13.618, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.713, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.809, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.904, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [26.618, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [29.29, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.963, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.636, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [37.309, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.982, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.654, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.327, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 28.261], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[28.601, 7.907], [21.625, 15.875], [21.125, 18.875], [21.375, 30.0], [28.601, 43.164]], planned_length: 39.7763, driven_length: 38.8775, optimal_time: 12.9592, step_limit: 78, oracle_steps: 41, min_clearance: 3.4023, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4046, average_visibility: 6.9288, dispersion: 0.882, characteristic_dimension: 9.0102, tortuosity: 1.1282, trap_depth: 0.0, score: 0.2236}
  - name: convoy-medium-020
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [42.988, 30.858], heading: 2.862}
    target: {center: [9.483, 30.858], radius: 2.0}
    obstacles:
      - {center: [23.835, 28.097], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 25.197], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 22.298], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 19.398], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 16.498], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 13.599], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 10.699], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 7.799], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 4.9], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 41.097], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 43.398], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 45.699], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.835, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[42.988, 30.858], [34.375, 33.625], [22.25, 33.375], [9.483, 30.858]], planned_length: 34.1869, driven_length: 33.047, optimal_time: 11.0157, step_limit: 67, oracle_steps: 34, min_clearance: 3.3127, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4008, average_visibility: 6.9183, dispersion: 1.029, characteristic_dimension: 9.0006, tortuosity: 1.0204, trap_depth: 0.0, score: 0.2115}
  - name: convoy-medium-021
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [39.516, 13.831], heading: 2.661}
    target: {center: [5.624, 13.831], radius: 2.0}
    obstacles:
      - {center: [19.716, 5.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 3.823], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 18.646], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 21.582], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 24.517], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 27.452], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 30.388], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 33.323], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 36.259], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 39.194], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 42.129], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 45.065], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [19.716, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[39.516, 13.831], [5.624, 13.831]], planned_length: 33.892, driven_length: 32.1414, optimal_time: 10.7138, step_limit: 65, oracle_steps: 33, min_clearance: 2.6029, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8153, average_visibility: 6.8992, dispersion: 1.0657, characteristic_dimension: 9.0013, tortuosity: 1.0, trap_depth: 0.0, score: 0.2271}
  - name: convoy-medium-022
    dim: 2
    family: convoy
    tier: medium
    step_limit: 74
    start: {position: [42.034, 34.748], heading: -3.128}
    target: {center: [8.979, 34.748], radius: 2.0}
    obstacles:
      - {center: [25.438, 20.37], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 17.746], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 15.121], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 12.497], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 9.873], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 7.249], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 4.624], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 33.37], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 36.296], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 39.222], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 42.148], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 45.074], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.438, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[42.034, 34.748], [39.5, 29.625], [37.75, 28.375], [34.125, 27.875], [23.75, 28.125], [8.979, 34.748]], planned_length: 38.0912, driven_length: 36.8943, optimal_time: 12.2981, step_limit: 74, oracle_steps: 42, min_clearance: 3.5221, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4174, average_visibility: 6.9274, dispersion: 0.9221, characteristic_dimension: 9.0003, tortuosity: 1.1524, trap_depth: 0.0, score: 0.2273}
  - name: convoy-medium-023
    dim: 2
    family: convoy
    tier: medium
    step_limit: 102
    start: {position: [8.214, 6.369], heading: 0.013}
    target: {center: [43.874, 6.369], radius: 2.0}
    obstacles:
      - {center: [29.134, 28.999], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 31.714], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 34.428], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 37.142], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 39.857], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 42.571], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 45.286], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 15.999], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 13.199], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 10.4], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 7.6], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 4.8], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.134, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[8.214, 6.369], [14.5, 19.0], [16.5, 20.875], [19.125, 21.5], [30.375, 21.375], [32.5, 20.375], [43.875, 7.625], [43.874, 6.369]], planned_length: 51.4904, driven_length: 50.6162, optimal_time: 16.8721, step_limit: 102, oracle_steps: 56, min_clearance: 3.624, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4722, average_visibility: 6.9406, dispersion: 0.8406, characteristic_dimension: 9.0064, tortuosity: 1.4439, trap_depth: 0.0, score: 0.2527}
  - name: convoy-medium-024
    dim: 2
    family: convoy
    tier: medium
    step_limit: 71
    start: {position: [5.445, 17.774], heading: 0.483}
    target: {center: [40.769, 17.774], radius: 2.0}
    obstacles:
      - {center: [25.93, 20.357], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 23.121], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 25.885], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 28.65], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 31.414], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 34.178], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 36.943], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 39.707], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 42.471], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 45.236], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 7.357], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 4.678], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [25.93, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[5.445, 17.774], [16.375, 14.875], [27.75, 15.125], [40.769, 17.774]], planned_length: 35.9714, driven_length: 35.2077, optimal_time: 11.7359, step_limit: 71, oracle_steps: 37, min_clearance: 3.5339, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3797, average_visibility: 6.9158, dispersion: 1.0621, characteristic_dimension: 9.0027, tortuosity: 1.0183, trap_depth: 0.0, score: 0.2126}
  - name: convoy-medium-025
    dim: 2
    family: convoy
    tier: medium
    step_limit: 80
    start: {position: [37.572, 8.254], heading: 1.476}
    target: {center: [37.572, 39.444], radius: 2.0}
    obstacles:
      - {center: [18.927, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.106, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.284, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.463, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.642, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.821, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.927, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.606, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [37.284, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.963, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.642, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.321, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.15], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[37.572, 8.254], [28.0, 15.0], [27.0, 17.25], [27.125, 28.625], [28.375, 30.75], [37.572, 39.444]], planned_length: 40.6695, driven_length: 39.9923, optimal_time: 13.3308, step_limit: 80, oracle_steps: 45, min_clearance: 3.055, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.8857, average_visibility: 6.919, dispersion: 0.8659, characteristic_dimension: 9.0017, tortuosity: 1.3039, trap_depth: 0.0, score: 0.2592}
  - name: convoy-medium-026
    dim: 2
    family: convoy
    tier: medium
    step_limit: 77
    start: {position: [25.651, 43.368], heading: -1.94}
    target: {center: [25.651, 10.266], radius: 2.0}
    obstacles:
      - {center: [24.329, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.288, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.246, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.205, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.164, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.123, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.082, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.041, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [11.329, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [8.996, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [6.664, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.332, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 28.246], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[25.651, 43.368], [21.75, 43.125], [19.875, 41.5], [18.875, 39.0], [18.875, 27.5], [25.651, 10.266]], planned_length: 39.1006, driven_length: 38.0566, optimal_time: 12.6855, step_limit: 77, oracle_steps: 44, min_clearance: 3.3669, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4551, average_visibility: 6.9267, dispersion: 1.1013, characteristic_dimension: 9.0059, tortuosity: 1.1812, trap_depth: 0.0, score: 0.2333}
  - name: convoy-medium-027
    dim: 2
    family: convoy
    tier: medium
    step_limit: 66
    start: {position: [23.67, 39.292], heading: -1.966}
    target: {center: [23.67, 8.366], radius: 2.0}
    obstacles:
      - {center: [23.288, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [26.034, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [28.78, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [31.525, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [34.271, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [37.017, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.763, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.508, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.254, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.288, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.525, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.763, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 20.761], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[23.67, 39.292], [18.125, 31.75], [17.75, 27.125], [17.875, 19.75], [23.67, 8.366]], planned_length: 34.1514, driven_length: 32.8634, optimal_time: 10.9545, step_limit: 66, oracle_steps: 35, min_clearance: 3.4123, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5092, average_visibility: 6.9202, dispersion: 1.029, characteristic_dimension: 9.0001, tortuosity: 1.1043, trap_depth: 0.0, score: 0.2206}
  - name: convoy-medium-028
    dim: 2
    family: convoy
    tier: medium
    step_limit: 84
    start: {position: [5.63, 37.893], heading: -0.209}
    target: {center: [35.951, 37.893], radius: 2.0}
    obstacles:
      - {center: [21.717, 31.177], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 33.981], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 36.785], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 39.588], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 42.392], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 45.196], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 18.177], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 15.481], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 12.785], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 10.088], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 7.392], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 4.696], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.717, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[5.63, 37.893], [8.375, 28.625], [9.25, 27.5], [11.75, 26.25], [23.125, 26.375], [25.0, 27.375], [35.951, 37.893]], planned_length: 42.5709, driven_length: 41.5787, optimal_time: 13.8596, step_limit: 84, oracle_steps: 47, min_clearance: 2.979, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.8876, average_visibility: 6.9148, dispersion: 1.0581, characteristic_dimension: 9.0108, tortuosity: 1.404, trap_depth: 0.0, score: 0.2722}
  - name: convoy-medium-029
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [6.026, 10.016], heading: 0.305}
    target: {center: [38.07, 10.016], radius: 2.0}
    obstacles:
      - {center: [21.594, 16.032], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 18.939], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 21.845], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 24.751], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 27.657], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 30.563], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 33.469], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 36.375], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 39.282], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 42.188], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 45.094], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 3.032], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [21.594, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[6.026, 10.016], [38.07, 10.016]], planned_length: 32.044, driven_length: 30.3654, optimal_time: 10.1218, step_limit: 61, oracle_steps: 31, min_clearance: 4.0366, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0164, average_visibility: 6.9222, dispersion: 1.1538, characteristic_dimension: 9.0024, tortuosity: 1.0, trap_depth: 0.0, score: 0.192}
  - name: convoy-medium-030
    dim: 2
    family: convoy
    tier: medium
    step_limit: 85
    start: {position: [39.912, 9.562], heading: 2.678}
    target: {center: [7.624, 9.562], radius: 2.0}
    obstacles:
      - {center: [20.018, 15.735], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 12.988], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 10.241], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 7.494], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 4.747], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 28.735], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 31.487], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 34.24], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 36.992], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 39.744], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 42.496], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 45.248], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [20.018, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[39.912, 9.562], [32.5, 20.0], [30.125, 21.125], [18.875, 21.125], [16.5, 20.0], [7.624, 9.562]], planned_length: 43.0095, driven_length: 42.3085, optimal_time: 14.1028, step_limit: 85, oracle_steps: 46, min_clearance: 3.5217, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3908, average_visibility: 6.9338, dispersion: 0.8046, characteristic_dimension: 9.0045, tortuosity: 1.3321, trap_depth: 0.0, score: 0.2449}
  - name: convoy-medium-031
    dim: 2
    family: convoy
    tier: medium
    step_limit: 108
    start: {position: [38.957, 44.85], heading: 2.716}
    target: {center: [6.784, 44.85], radius: 2.0}
    obstacles:
      - {center: [24.691, 20.224], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 17.621], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 15.017], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 12.414], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 9.81], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 7.207], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 4.603], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 33.224], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 36.179], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 39.134], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 42.09], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 45.045], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.691, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[38.957, 44.85], [38.875, 31.375], [37.25, 29.0], [35.0, 27.875], [23.375, 27.875], [21.125, 29.0], [6.784, 44.85]], planned_length: 54.384, driven_length: 53.8252, optimal_time: 17.9417, step_limit: 108, oracle_steps: 62, min_clearance: 3.7019, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.349, average_visibility: 6.9339, dispersion: 0.895, characteristic_dimension: 9.0, tortuosity: 1.6904, trap_depth: 0.0, score: 0.2747}
  - name: convoy-medium-032
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [10.571, 44.604], heading: -0.181}
    target: {center: [42.899, 44.604], radius: 2.0}
    obstacles:
      - {center: [29.696, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 38.104], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 35.327], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 32.55], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 29.772], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 26.995], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 24.218], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 21.441], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 18.663], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 15.886], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 13.109], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 10.332], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 7.554], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 4.777], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.696, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[10.571, 44.604], [21.25, 43.0], [31.5, 43.0], [42.899, 44.604]], planned_length: 32.5601, driven_length: 31.3588, optimal_time: 10.4529, step_limit: 63, oracle_steps: 32, min_clearance: 2.6611, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8965, average_visibility: 6.748, dispersion: 2.7121, characteristic_dimension: 5.8983, tortuosity: 1.0072, trap_depth: 0.0, score: 0.3108}
  - name: convoy-medium-033
    dim: 2
    family: convoy
    tier: medium
    step_limit: 70
    start: {position: [24.171, 8.655], heading: 1.694}
    target: {center: [24.171, 41.386], radius: 2.0}
    obstacles:
      - {center: [24.465, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.657, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.849, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.041, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.233, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.424, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.616, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.808, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [37.465, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [40.099, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.733, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.366, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.33], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[24.171, 8.655], [29.625, 15.375], [30.0, 19.875], [29.875, 28.375], [24.171, 41.386]], planned_length: 35.8777, driven_length: 34.651, optimal_time: 11.5503, step_limit: 70, oracle_steps: 38, min_clearance: 3.3604, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5017, average_visibility: 6.9231, dispersion: 0.9793, characteristic_dimension: 9.0011, tortuosity: 1.0961, trap_depth: 0.0, score: 0.2186}
  - name: convoy-medium-034
    dim: 2
    family: convoy
    tier: medium
    step_limit: 67
    start: {position: [40.408, 34.049], heading: -2.642}
    target: {center: [5.782, 34.049], radius: 2.0}
    obstacles:
      - {center: [23.364, 30.417], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 27.576], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 24.734], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 21.892], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 19.05], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 16.209], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 13.367], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 10.525], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 7.683], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 4.842], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 43.417], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 45.709], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.364, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[40.408, 34.049], [5.782, 34.049]], planned_length: 34.626, driven_length: 33.3339, optimal_time: 11.1113, step_limit: 67, oracle_steps: 50, min_clearance: 1.6841, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6333, average_visibility: 6.8691, dispersion: 0.6429, characteristic_dimension: 8.6343, tortuosity: 1.0, trap_depth: 0.0, score: 0.2604}
  - name: convoy-medium-035
    dim: 2
    family: convoy
    tier: medium
    step_limit: 81
    start: {position: [42.67, 16.624], heading: 2.807}
    target: {center: [8.584, 16.624], radius: 2.0}
    obstacles:
      - {center: [25.855, 20.086], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 17.502], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 14.918], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 12.335], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 9.751], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 7.167], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 4.584], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 33.086], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 36.068], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 39.051], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 42.034], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 45.017], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [25.855, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[42.67, 16.624], [39.625, 23.375], [37.375, 24.875], [24.375, 24.875], [8.584, 16.624]], planned_length: 40.9268, driven_length: 40.0962, optimal_time: 13.3654, step_limit: 81, oracle_steps: 45, min_clearance: 2.6356, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.7904, average_visibility: 6.9181, dispersion: 0.7758, characteristic_dimension: 9.0068, tortuosity: 1.2007, trap_depth: 0.0, score: 0.2492}
  - name: convoy-medium-036
    dim: 2
    family: convoy
    tier: medium
    step_limit: 64
    start: {position: [5.898, 9.26], heading: 1.385}
    target: {center: [5.898, 42.32], radius: 2.0}
    obstacles:
      - {center: [2.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.398, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.365, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.332, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.299, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.266, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.232, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.199, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.166, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.133, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.1, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.066, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.033, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.846], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[5.898, 9.26], [5.898, 42.32]], planned_length: 33.06, driven_length: 31.7249, optimal_time: 10.575, step_limit: 64, oracle_steps: 46, min_clearance: 1.8035, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9037, average_visibility: 6.724, dispersion: 2.5373, characteristic_dimension: 6.4204, tortuosity: 1.0, trap_depth: 0.0, score: 0.3287}
  - name: convoy-medium-037
    dim: 2
    family: convoy
    tier: medium
    step_limit: 89
    start: {position: [5.515, 5.146], heading: -0.062}
    target: {center: [37.828, 5.146], radius: 2.0}
    obstacles:
      - {center: [20.948, 24.336], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 27.294], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 30.252], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 33.21], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 36.168], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 39.126], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 42.084], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 45.042], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 11.336], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 9.002], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 6.668], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 4.334], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [20.948, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[5.515, 5.146], [7.125, 14.0], [7.875, 15.0], [8.25, 15.375], [9.0, 16.0], [11.375, 16.875], [22.5, 16.625], [24.25, 15.75], [37.828, 5.146]], planned_length: 44.5993, driven_length: 44.0109, optimal_time: 14.6703, step_limit: 89, oracle_steps: 50, min_clearance: 3.673, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4647, average_visibility: 6.906, dispersion: 1.3889, characteristic_dimension: 9.0045, tortuosity: 1.3802, trap_depth: 0.0, score: 0.2599}
  - name: convoy-medium-038
    dim: 2
    family: convoy
    tier: medium
    step_limit: 83
    start: {position: [39.068, 40.646], heading: -1.994}
    target: {center: [39.068, 5.686], radius: 2.0}
    obstacles:
      - {center: [35.975, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [38.38, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [40.785, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [43.19, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.595, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [22.975, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [19.978, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [16.982, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [13.986, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.989, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.993, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.996, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 24.133], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[39.068, 40.646], [32.625, 38.5], [31.625, 37.5], [30.5, 34.875], [30.625, 22.75], [39.068, 5.686]], planned_length: 42.2253, driven_length: 41.3841, optimal_time: 13.7947, step_limit: 83, oracle_steps: 46, min_clearance: 3.3757, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4243, average_visibility: 6.9315, dispersion: 0.9059, characteristic_dimension: 9.0007, tortuosity: 1.2078, trap_depth: 0.0, score: 0.2333}
  - name: convoy-medium-039
    dim: 2
    family: convoy
    tier: medium
    step_limit: 81
    start: {position: [43.071, 15.642], heading: -3.028}
    target: {center: [7.381, 15.642], radius: 2.0}
    obstacles:
      - {center: [23.807, 18.755], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 15.963], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 13.17], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 10.378], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 7.585], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 4.793], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 31.755], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 34.463], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 37.17], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 39.878], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 42.585], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 45.293], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [23.807, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[43.071, 15.642], [36.25, 23.125], [34.125, 23.75], [22.625, 23.625], [7.381, 15.642]], planned_length: 41.0488, driven_length: 40.2877, optimal_time: 13.4292, step_limit: 81, oracle_steps: 44, min_clearance: 2.9394, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.9506, average_visibility: 6.9251, dispersion: 0.8313, characteristic_dimension: 9.0293, tortuosity: 1.1501, trap_depth: 0.0, score: 0.2389}
  - name: convoy-medium-040
    dim: 2
    family: convoy
    tier: medium
    step_limit: 90
    start: {position: [38.841, 7.27], heading: 1.833}
    target: {center: [38.841, 37.981], radius: 2.0}
    obstacles:
      - {center: [17.36, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [14.8, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.24, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [9.68, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.12, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.56, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.36, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.3, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.24, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.18, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.12, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.06, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 26.411], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[38.841, 7.27], [26.875, 13.75], [25.875, 15.125], [25.375, 18.0], [25.5, 27.625], [26.375, 29.5], [36.875, 37.875], [38.841, 37.981]], planned_length: 45.321, driven_length: 44.7257, optimal_time: 14.9086, step_limit: 90, oracle_steps: 51, min_clearance: 3.3466, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.9615, average_visibility: 6.9282, dispersion: 0.7978, characteristic_dimension: 9.0067, tortuosity: 1.4757, trap_depth: 0.0, score: 0.2701}
  - name: convoy-medium-041
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [36.524, 6.539], heading: 1.577}
    target: {center: [36.524, 39.521], radius: 2.0}
    obstacles:
      - {center: [31.917, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.925, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [25.934, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [22.942, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [19.95, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [16.959, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.967, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.975, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.983, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.992, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [44.917, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [46.459, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.647], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[36.524, 6.539], [36.524, 39.521]], planned_length: 32.982, driven_length: 31.4954, optimal_time: 10.4985, step_limit: 63, oracle_steps: 32, min_clearance: 2.6079, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6143, average_visibility: 6.8962, dispersion: 0.9023, characteristic_dimension: 9.0337, tortuosity: 1.0, trap_depth: 0.0, score: 0.2294}
  - name: convoy-medium-042
    dim: 2
    family: convoy
    tier: medium
    step_limit: 63
    start: {position: [37.3, 7.633], heading: 1.427}
    target: {center: [37.3, 40.516], radius: 2.0}
    obstacles:
      - {center: [32.234, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [29.485, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [26.737, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [23.988, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.24, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.491, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.743, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [12.994, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.246, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.497, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.749, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.234, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 24.661], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[37.3, 7.633], [37.3, 40.516]], planned_length: 32.883, driven_length: 31.4825, optimal_time: 10.4942, step_limit: 63, oracle_steps: 32, min_clearance: 3.0486, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0661, average_visibility: 6.9059, dispersion: 1.0376, characteristic_dimension: 9.0003, tortuosity: 1.0, trap_depth: 0.0, score: 0.2188}
  - name: convoy-medium-043
    dim: 2
    family: convoy
    tier: medium
    step_limit: 59
    start: {position: [12.654, 14.378], heading: -0.003}
    target: {center: [43.98, 14.378], radius: 2.0}
    obstacles:
      - {center: [29.089, 17.951], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 20.682], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 23.414], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 26.146], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 28.878], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 31.609], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 34.341], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 37.073], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 39.805], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 42.536], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 45.268], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 4.951], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [29.089, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[12.654, 14.378], [43.98, 14.378]], planned_length: 31.326, driven_length: 29.3985, optimal_time: 9.7995, step_limit: 59, oracle_steps: 48, min_clearance: 1.573, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5795, average_visibility: 6.8582, dispersion: 0.6457, characteristic_dimension: 8.5846, tortuosity: 1.0, trap_depth: 0.0, score: 0.2631}
  - name: convoy-medium-044
    dim: 2
    family: convoy
    tier: medium
    step_limit: 65
    start: {position: [9.646, 6.36], heading: 1.968}
    target: {center: [9.646, 40.153], radius: 2.0}
    obstacles:
      - {center: [2.685, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [15.685, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [18.622, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [21.56, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [24.498, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [27.436, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [30.373, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [33.311, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [36.249, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.187, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.124, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.062, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 27.239], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[9.646, 6.36], [9.646, 40.153]], planned_length: 33.793, driven_length: 32.2648, optimal_time: 10.7549, step_limit: 65, oracle_steps: 33, min_clearance: 4.2139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0392, average_visibility: 6.928, dispersion: 1.0803, characteristic_dimension: 9.0014, tortuosity: 1.0, trap_depth: 0.0, score: 0.1897}
  - name: convoy-medium-045
    dim: 2
    family: convoy
    tier: medium
    step_limit: 88
    start: {position: [11.365, 40.438], heading: -1.323}
    target: {center: [11.365, 7.858], radius: 2.0}
    obstacles:
      - {center: [31.387, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [34.156, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.925, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.694, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.462, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.231, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [18.387, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [15.656, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [12.925, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [10.194, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [7.462, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.731, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 23.563], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[11.365, 40.438], [21.5, 36.5], [23.0, 34.5], [23.375, 32.0], [23.25, 22.375], [22.25, 20.375], [11.365, 7.858]], planned_length: 44.3509, driven_length: 43.9955, optimal_time: 14.6652, step_limit: 88, oracle_steps: 49, min_clearance: 3.1118, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.9614, average_visibility: 6.9277, dispersion: 0.8045, characteristic_dimension: 9.0027, tortuosity: 1.3613, trap_depth: 0.0, score: 0.2608}
  - name: convoy-medium-046
    dim: 2
    family: convoy
    tier: medium
    step_limit: 66
    start: {position: [7.008, 30.183], heading: 0.279}
    target: {center: [40.948, 30.183], radius: 2.0}
    obstacles:
      - {center: [23.585, 40.238], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 42.825], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 45.413], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 48.0], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 27.238], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 24.434], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 21.629], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 18.825], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 16.021], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 13.217], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 10.413], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 7.608], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 4.804], radius: 2.0, velocity: [-0.55, 0.0]}
      - {center: [23.585, 2.0], radius: 2.0, velocity: [-0.55, 0.0]}
    oracle: {waypoints: [[7.008, 30.183], [13.375, 32.75], [24.75, 32.625], [40.948, 30.183]], planned_length: 34.6217, driven_length: 32.9138, optimal_time: 10.9713, step_limit: 66, oracle_steps: 34, min_clearance: 3.2988, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4424, average_visibility: 6.9213, dispersion: 1.0143, characteristic_dimension: 9.0003, tortuosity: 1.0201, trap_depth: 0.0, score: 0.2098}
  - name: convoy-medium-047
    dim: 2
    family: convoy
    tier: medium
    step_limit: 74
    start: {position: [13.56, 10.192], heading: 1.72}
    target: {center: [13.56, 40.222], radius: 2.0}
    obstacles:
      - {center: [15.99, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [13.192, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [10.394, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [7.596, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [4.798, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [2.0, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [28.99, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [31.705, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [34.421, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [37.137, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [39.853, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [42.568, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [45.284, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
      - {center: [48.0, 23.997], radius: 2.0, velocity: [0.0, -0.55]}
    oracle: {waypoints: [[13.56, 10.192], [18.0, 9.875], [20.25, 11.5], [21.125, 13.0], [21.5, 16.375], [21.375, 25.125], [13.56, 40.222]], planned_length: 38.1098, driven_length: 36.9822, optimal_time: 12.3274, step_limit: 74, oracle_steps: 45, min_clearance: 3.6049, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4873, average_visibility: 6.9281, dispersion: 0.9221, characteristic_dimension: 9.0002, tortuosity: 1.2691, trap_depth: 0.0, score: 0.2385}
  - name: convoy-medium-048
    dim: 2
    family: convoy
    tier: medium
    step_limit: 61
    start: {position: [14.975, 38.285], heading: -1.398}
    target: {center: [14.975, 5.964], radius: 2.0}
    obstacles:
      - {center: [19.098, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [21.988, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [24.878, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [27.768, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [30.659, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [33.549, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [36.439, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [39.329, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [42.22, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [45.11, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [48.0, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [6.098, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [4.049, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
      - {center: [2.0, 20.747], radius: 2.0, velocity: [-0.0, 0.55]}
    oracle: {waypoints: [[14.975, 38.285], [14.975, 5.964]], planned_length: 32.321, driven_length: 30.4676, optimal_time: 10.1559, step_limit: 61, oracle_steps: 31, min_clearance: 2.088, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.123, average_visibility: 6.8618, dispersion: 0.8855, characteristic_dimension: 9.0001, tortuosity: 1.0, trap_depth: 0.0, score: 0.2453}
  - name: convoy-medium-049
    dim: 2
    family: convoy
    tier: medium
    step_limit: 70
    start: {position: [43.264, 16.265], heading: 3.037}
    target: {center: [8.059, 16.265], radius: 2.0}
    obstacles:
      - {center: [24.648, 6.411], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 4.205], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 2.0], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 19.411], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 22.27], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 25.129], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 27.988], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 30.847], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 33.705], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 36.564], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 39.423], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 42.282], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 45.141], radius: 2.0, velocity: [0.55, 0.0]}
      - {center: [24.648, 48.0], radius: 2.0, velocity: [0.55, 0.0]}
    oracle: {waypoints: [[43.264, 16.265], [34.875, 13.875], [23.125, 14.125], [8.059, 16.265]], planned_length: 35.6927, driven_length: 34.9734, optimal_time: 11.6578, step_limit: 70, oracle_steps: 36, min_clearance: 3.2209, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4111, average_visibility: 6.9221, dispersion: 1.0, characteristic_dimension: 9.0028, tortuosity: 1.0139, trap_depth: 0.0, score: 0.2094}
