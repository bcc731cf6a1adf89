layouts:
  - name: wall_gap-easy-000
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 108
    start: {position: [18.716, 5.859], heading: 1.193}
    target: {center: [42.998, 31.228], radius: 2.0}
    obstacles:
      - {center: [11.243, 35.429], radius: 3.0}
      - {center: [9.076, 37.503], radius: 3.0}
      - {center: [6.908, 39.578], radius: 3.0}
      - {center: [4.741, 41.652], radius: 3.0}
      - {center: [2.574, 43.726], radius: 3.0}
      - {center: [0.407, 45.801], radius: 3.0}
      - {center: [19.189, 27.823], radius: 3.0}
      - {center: [21.357, 25.748], radius: 3.0}
      - {center: [23.524, 23.674], radius: 3.0}
      - {center: [25.691, 21.599], radius: 3.0}
      - {center: [27.858, 19.525], radius: 3.0}
      - {center: [30.025, 17.451], radius: 3.0}
      - {center: [32.193, 15.376], radius: 3.0}
      - {center: [34.36, 13.302], radius: 3.0}
      - {center: [36.527, 11.227], radius: 3.0}
      - {center: [38.694, 9.153], radius: 3.0}
      - {center: [40.861, 7.079], radius: 3.0}
      - {center: [43.029, 5.004], radius: 3.0}
      - {center: [45.196, 2.93], radius: 3.0}
      - {center: [47.363, 0.855], radius: 3.0}
    oracle: {waypoints: [[18.716, 5.859], [14.125, 27.375], [14.125, 29.125], [15.125, 30.875], [16.375, 32.125], [18.375, 32.875], [20.375, 32.875], [42.998, 31.228]], planned_length: 54.3526, driven_length: 53.6773, optimal_time: 17.8924, step_limit: 108, oracle_steps: 55, min_clearance: 2.2166, buffer: 0.5}
    metrics: {closest_obstacle: 2.0162, average_visibility: 6.586, dispersion: 1.5342, characteristic_dimension: 5.0032, tortuosity: 1.5478, score: 0.4658}
  - name: wall_gap-easy-001
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 94
    start: {position: [37.336, 39.98], heading: -2.468}
    target: {center: [19.995, 9.257], radius: 2.0}
    obstacles:
      - {center: [20.465, 31.158], radius: 3.0}
      - {center: [23.078, 29.683], radius: 3.0}
      - {center: [25.69, 28.209], radius: 3.0}
      - {center: [28.303, 26.734], radius: 3.0}
      - {center: [30.915, 25.259], radius: 3.0}
      - {center: [33.528, 23.785], radius: 3.0}
      - {center: [36.14, 22.31], radius: 3.0}
      - {center: [38.753, 20.835], radius: 3.0}
      - {center: [41.365, 19.361], radius: 3.0}
      - {center: [43.978, 17.886], radius: 3.0}
      - {center: [46.591, 16.411], radius: 3.0}
      - {center: [49.203, 14.937], radius: 3.0}
      - {center: [10.886, 36.565], radius: 3.0}
      - {center: [8.273, 38.04], radius: 3.0}
      - {center: [5.661, 39.514], radius: 3.0}
      - {center: [3.048, 40.989], radius: 3.0}
      - {center: [0.435, 42.463], radius: 3.0}
    oracle: {waypoints: [[37.336, 39.98], [18.375, 35.875], [16.625, 34.625], [15.375, 32.375], [15.375, 30.125], [19.995, 9.257]], planned_length: 47.7481, driven_length: 46.8998, optimal_time: 15.6333, step_limit: 94, oracle_steps: 48, min_clearance: 2.0288, buffer: 0.5}
    metrics: {closest_obstacle: 2.0406, average_visibility: 6.5769, dispersion: 1.5417, characteristic_dimension: 5.0735, tortuosity: 1.3534, score: 0.4455}
  - name: wall_gap-easy-002
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 148
    start: {position: [36.451, 9.648], heading: 1.399}
    target: {center: [38.41, 43.096], radius: 2.0}
    obstacles:
      - {center: [1.689, 31.081], radius: 3.0}
      - {center: [12.171, 30.467], radius: 3.0}
      - {center: [15.166, 30.292], radius: 3.0}
      - {center: [18.161, 30.116], radius: 3.0}
      - {center: [21.156, 29.941], radius: 3.0}
      - {center: [24.15, 29.766], radius: 3.0}
      - {center: [27.145, 29.59], radius: 3.0}
      - {center: [30.14, 29.415], radius: 3.0}
      - {center: [33.135, 29.239], radius: 3.0}
      - {center: [36.13, 29.064], radius: 3.0}
      - {center: [39.125, 28.889], radius: 3.0}
      - {center: [42.12, 28.713], radius: 3.0}
      - {center: [45.114, 28.538], radius: 3.0}
      - {center: [48.109, 28.362], radius: 3.0}
    oracle: {waypoints: [[36.451, 9.648], [9.125, 26.375], [7.875, 27.625], [7.125, 29.625], [7.125, 31.875], [8.375, 33.875], [20.625, 43.125], [38.41, 43.096]], planned_length: 73.6865, driven_length: 73.8876, optimal_time: 24.6292, step_limit: 148, oracle_steps: 77, min_clearance: 1.8746, buffer: 0.5}
    metrics: {closest_obstacle: 2.0076, average_visibility: 6.6575, dispersion: 1.6419, characteristic_dimension: 4.5187, tortuosity: 2.1992, score: 0.5138}
  - name: wall_gap-easy-003
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 68
    start: {position: [8.365, 31.697], heading: -0.186}
    target: {center: [41.021, 37.468], radius: 2.0}
    obstacles:
      - {center: [25.06, 45.578], radius: 3.0}
      - {center: [24.538, 48.532], radius: 3.0}
      - {center: [26.974, 34.746], radius: 3.0}
      - {center: [27.496, 31.792], radius: 3.0}
      - {center: [28.018, 28.838], radius: 3.0}
      - {center: [28.541, 25.883], radius: 3.0}
      - {center: [29.063, 22.929], radius: 3.0}
      - {center: [29.585, 19.975], radius: 3.0}
      - {center: [30.107, 17.021], radius: 3.0}
      - {center: [30.629, 14.067], radius: 3.0}
      - {center: [31.151, 11.112], radius: 3.0}
      - {center: [31.673, 8.158], radius: 3.0}
      - {center: [32.195, 5.204], radius: 3.0}
      - {center: [32.717, 2.25], radius: 3.0}
    oracle: {waypoints: [[8.365, 31.697], [26.125, 39.875], [28.625, 39.625], [41.021, 37.468]], planned_length: 34.6472, driven_length: 33.6183, optimal_time: 11.2061, step_limit: 68, oracle_steps: 35, min_clearance: 2.0269, buffer: 0.5}
    metrics: {closest_obstacle: 2.0139, average_visibility: 6.5725, dispersion: 1.9, characteristic_dimension: 5.1455, tortuosity: 1.0448, score: 0.4106}
  - name: wall_gap-easy-004
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [43.372, 40.099], heading: 2.538}
    target: {center: [9.41, 43.542], radius: 2.0}
    obstacles:
      - {center: [27.991, 37.796], radius: 3.0}
      - {center: [27.689, 34.811], radius: 3.0}
      - {center: [27.386, 31.827], radius: 3.0}
      - {center: [27.084, 28.842], radius: 3.0}
      - {center: [26.781, 25.857], radius: 3.0}
      - {center: [26.479, 22.873], radius: 3.0}
      - {center: [26.176, 19.888], radius: 3.0}
      - {center: [25.873, 16.903], radius: 3.0}
      - {center: [25.571, 13.918], radius: 3.0}
      - {center: [25.268, 10.934], radius: 3.0}
      - {center: [24.966, 7.949], radius: 3.0}
      - {center: [24.663, 4.964], radius: 3.0}
      - {center: [24.361, 1.98], radius: 3.0}
      - {center: [29.101, 48.74], radius: 3.0}
    oracle: {waypoints: [[43.372, 40.099], [23.875, 43.625], [9.41, 43.542]], planned_length: 34.2785, driven_length: 33.224, optimal_time: 11.0747, step_limit: 67, oracle_steps: 34, min_clearance: 2.2087, buffer: 0.5}
    metrics: {closest_obstacle: 2.004, average_visibility: 6.5948, dispersion: 2.6043, characteristic_dimension: 5.0501, tortuosity: 1.0042, score: 0.4219}
  - name: wall_gap-easy-005
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [5.865, 37.625], heading: -0.03}
    target: {center: [36.199, 24.171], radius: 2.0}
    obstacles:
      - {center: [23.538, 39.71], radius: 3.0}
      - {center: [24.754, 42.453], radius: 3.0}
      - {center: [25.971, 45.195], radius: 3.0}
      - {center: [27.187, 47.938], radius: 3.0}
      - {center: [17.051, 25.085], radius: 3.0}
      - {center: [15.835, 22.342], radius: 3.0}
      - {center: [14.618, 19.6], radius: 3.0}
      - {center: [13.402, 16.857], radius: 3.0}
      - {center: [12.186, 14.115], radius: 3.0}
      - {center: [10.969, 11.373], radius: 3.0}
      - {center: [9.753, 8.63], radius: 3.0}
      - {center: [8.537, 5.888], radius: 3.0}
      - {center: [7.32, 3.146], radius: 3.0}
      - {center: [6.104, 0.403], radius: 3.0}
    oracle: {waypoints: [[5.865, 37.625], [36.199, 24.171]], planned_length: 33.1838, driven_length: 32.2765, optimal_time: 10.7588, step_limit: 65, oracle_steps: 33, min_clearance: 4.1294, buffer: 1.0}
    metrics: {closest_obstacle: 3.9284, average_visibility: 6.8987, dispersion: 1.4478, characteristic_dimension: 10.0119, tortuosity: 1.0, score: 0.2233}
  - name: wall_gap-easy-006
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 82
    start: {position: [21.013, 39.096], heading: -0.34}
    target: {center: [43.045, 14.787], radius: 2.0}
    obstacles:
      - {center: [43.354, 40.456], radius: 3.0}
      - {center: [45.577, 42.47], radius: 3.0}
      - {center: [47.8, 44.485], radius: 3.0}
      - {center: [35.203, 33.069], radius: 3.0}
      - {center: [32.98, 31.054], radius: 3.0}
      - {center: [30.757, 29.04], radius: 3.0}
      - {center: [28.534, 27.025], radius: 3.0}
      - {center: [26.311, 25.011], radius: 3.0}
      - {center: [24.088, 22.996], radius: 3.0}
      - {center: [21.866, 20.981], radius: 3.0}
      - {center: [19.643, 18.967], radius: 3.0}
      - {center: [17.42, 16.952], radius: 3.0}
      - {center: [15.197, 14.938], radius: 3.0}
      - {center: [12.974, 12.923], radius: 3.0}
      - {center: [10.751, 10.908], radius: 3.0}
      - {center: [8.528, 8.894], radius: 3.0}
      - {center: [6.305, 6.879], radius: 3.0}
      - {center: [4.082, 4.865], radius: 3.0}
      - {center: [1.859, 2.85], radius: 3.0}
    oracle: {waypoints: [[21.013, 39.096], [36.375, 38.125], [38.375, 37.125], [43.125, 31.125], [43.045, 14.787]], planned_length: 41.6195, driven_length: 40.6636, optimal_time: 13.5545, step_limit: 82, oracle_steps: 42, min_clearance: 1.9698, buffer: 0.5}
    metrics: {closest_obstacle: 2.0056, average_visibility: 6.6007, dispersion: 2.5238, characteristic_dimension: 5.014, tortuosity: 1.2686, score: 0.4618}
  - name: wall_gap-easy-007
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [39.987, 44.657], heading: -1.894}
    target: {center: [44.79, 9.655], radius: 2.0}
    obstacles:
      - {center: [34.488, 25.886], radius: 3.0}
      - {center: [31.516, 25.478], radius: 3.0}
      - {center: [28.543, 25.07], radius: 3.0}
      - {center: [25.571, 24.662], radius: 3.0}
      - {center: [22.599, 24.255], radius: 3.0}
      - {center: [19.627, 23.847], radius: 3.0}
      - {center: [16.655, 23.439], radius: 3.0}
      - {center: [13.683, 23.031], radius: 3.0}
      - {center: [10.71, 22.623], radius: 3.0}
      - {center: [7.738, 22.215], radius: 3.0}
      - {center: [4.766, 21.807], radius: 3.0}
      - {center: [1.794, 21.4], radius: 3.0}
    oracle: {waypoints: [[39.987, 44.657], [44.79, 9.655]], planned_length: 35.33, driven_length: 34.1803, optimal_time: 11.3934, step_limit: 69, oracle_steps: 35, min_clearance: 4.924, buffer: 1.0}
    metrics: {closest_obstacle: 5.0001, average_visibility: 6.914, dispersion: 1.5105, characteristic_dimension: 12.0493, tortuosity: 1.0, score: 0.1484}
  - name: wall_gap-easy-008
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 91
    start: {position: [12.931, 31.437], heading: -1.198}
    target: {center: [33.698, 6.467], radius: 2.0}
    obstacles:
      - {center: [39.055, 33.142], radius: 3.0}
      - {center: [41.362, 35.061], radius: 3.0}
      - {center: [43.668, 36.979], radius: 3.0}
      - {center: [45.975, 38.897], radius: 3.0}
      - {center: [48.281, 40.815], radius: 3.0}
      - {center: [30.598, 26.109], radius: 3.0}
      - {center: [28.291, 24.191], radius: 3.0}
      - {center: [25.984, 22.272], radius: 3.0}
      - {center: [23.678, 20.354], radius: 3.0}
      - {center: [21.371, 18.436], radius: 3.0}
      - {center: [19.065, 16.518], radius: 3.0}
      - {center: [16.758, 14.599], radius: 3.0}
      - {center: [14.451, 12.681], radius: 3.0}
      - {center: [12.145, 10.763], radius: 3.0}
      - {center: [9.838, 8.845], radius: 3.0}
      - {center: [7.532, 6.926], radius: 3.0}
      - {center: [5.225, 5.008], radius: 3.0}
      - {center: [2.919, 3.09], radius: 3.0}
      - {center: [0.612, 1.172], radius: 3.0}
    oracle: {waypoints: [[12.931, 31.437], [31.875, 31.125], [34.125, 29.875], [35.375, 28.125], [35.625, 26.375], [35.625, 24.875], [33.698, 6.467]], planned_length: 45.4474, driven_length: 45.1787, optimal_time: 15.0596, step_limit: 91, oracle_steps: 48, min_clearance: 2.0187, buffer: 0.5}
    metrics: {closest_obstacle: 2.0051, average_visibility: 6.5416, dispersion: 1.694, characteristic_dimension: 5.0383, tortuosity: 1.3994, score: 0.4571}
  - name: wall_gap-easy-009
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 82
    start: {position: [25.644, 41.842], heading: -1.31}
    target: {center: [34.253, 8.71], radius: 2.0}
    obstacles:
      - {center: [24.48, 22.953], radius: 3.0}
      - {center: [27.384, 23.708], radius: 3.0}
      - {center: [30.287, 24.462], radius: 3.0}
      - {center: [33.191, 25.217], radius: 3.0}
      - {center: [36.094, 25.971], radius: 3.0}
      - {center: [38.998, 26.726], radius: 3.0}
      - {center: [41.902, 27.48], radius: 3.0}
      - {center: [44.805, 28.235], radius: 3.0}
      - {center: [47.709, 28.989], radius: 3.0}
      - {center: [13.834, 20.187], radius: 3.0}
      - {center: [10.93, 19.433], radius: 3.0}
      - {center: [8.027, 18.678], radius: 3.0}
      - {center: [5.123, 17.924], radius: 3.0}
      - {center: [2.219, 17.169], radius: 3.0}
    oracle: {waypoints: [[25.644, 41.842], [19.375, 23.625], [19.625, 21.125], [20.875, 19.375], [34.253, 8.71]], planned_length: 41.0374, driven_length: 40.642, optimal_time: 13.5473, step_limit: 82, oracle_steps: 42, min_clearance: 2.0541, buffer: 0.5}
    metrics: {closest_obstacle: 2.013, average_visibility: 6.5621, dispersion: 1.6867, characteristic_dimension: 5.0896, tortuosity: 1.1988, score: 0.4312}
  - name: wall_gap-easy-010
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 116
    start: {position: [15.973, 32.728], heading: -0.352}
    target: {center: [43.641, 16.469], radius: 2.0}
    obstacles:
      - {center: [42.018, 49.861], radius: 3.0}
      - {center: [36.698, 40.808], radius: 3.0}
      - {center: [35.179, 38.222], radius: 3.0}
      - {center: [33.659, 35.635], radius: 3.0}
      - {center: [32.139, 33.049], radius: 3.0}
      - {center: [30.619, 30.462], radius: 3.0}
      - {center: [29.099, 27.876], radius: 3.0}
      - {center: [27.579, 25.29], radius: 3.0}
      - {center: [26.059, 22.703], radius: 3.0}
      - {center: [24.539, 20.117], radius: 3.0}
      - {center: [23.019, 17.53], radius: 3.0}
      - {center: [21.499, 14.944], radius: 3.0}
      - {center: [19.979, 12.357], radius: 3.0}
      - {center: [18.459, 9.771], radius: 3.0}
      - {center: [16.939, 7.184], radius: 3.0}
      - {center: [15.419, 4.598], radius: 3.0}
      - {center: [13.899, 2.011], radius: 3.0}
    oracle: {waypoints: [[15.973, 32.728], [34.875, 45.625], [36.875, 45.875], [38.625, 45.625], [40.625, 44.125], [43.625, 38.375], [43.641, 16.469]], planned_length: 57.5576, driven_length: 57.6479, optimal_time: 19.216, step_limit: 116, oracle_steps: 60, min_clearance: 1.8482, buffer: 0.5}
    metrics: {closest_obstacle: 2.0065, average_visibility: 6.5034, dispersion: 2.4397, characteristic_dimension: 4.5795, tortuosity: 1.7935, score: 0.5165}
  - name: wall_gap-easy-011
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 126
    start: {position: [16.335, 23.063], heading: -0.355}
    target: {center: [43.622, 5.033], radius: 2.0}
    obstacles:
      - {center: [48.019, 39.409], radius: 3.0}
      - {center: [49.673, 41.912], radius: 3.0}
      - {center: [42.23, 30.649], radius: 3.0}
      - {center: [40.576, 28.146], radius: 3.0}
      - {center: [38.923, 25.643], radius: 3.0}
      - {center: [37.269, 23.14], radius: 3.0}
      - {center: [35.615, 20.637], radius: 3.0}
      - {center: [33.961, 18.134], radius: 3.0}
      - {center: [32.307, 15.631], radius: 3.0}
      - {center: [30.653, 13.128], radius: 3.0}
      - {center: [29.0, 10.625], radius: 3.0}
      - {center: [27.346, 8.122], radius: 3.0}
      - {center: [25.692, 5.619], radius: 3.0}
      - {center: [24.038, 3.116], radius: 3.0}
      - {center: [22.384, 0.613], radius: 3.0}
    oracle: {waypoints: [[16.335, 23.063], [40.875, 35.625], [42.625, 35.875], [44.875, 35.125], [46.625, 33.375], [47.375, 31.125], [43.622, 5.033]], planned_length: 62.915, driven_length: 62.9001, optimal_time: 20.9667, step_limit: 126, oracle_steps: 65, min_clearance: 1.8121, buffer: 0.5}
    metrics: {closest_obstacle: 2.0252, average_visibility: 6.2573, dispersion: 2.3636, characteristic_dimension: 4.6508, tortuosity: 1.9237, score: 0.5272}
  - name: wall_gap-easy-012
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 104
    start: {position: [44.918, 21.973], heading: -2.801}
    target: {center: [13.18, 9.225], radius: 2.0}
    obstacles:
      - {center: [21.857, 26.474], radius: 3.0}
      - {center: [22.975, 23.691], radius: 3.0}
      - {center: [24.093, 20.907], radius: 3.0}
      - {center: [25.212, 18.123], radius: 3.0}
      - {center: [26.33, 15.339], radius: 3.0}
      - {center: [27.448, 12.555], radius: 3.0}
      - {center: [28.566, 9.771], radius: 3.0}
      - {center: [29.685, 6.988], radius: 3.0}
      - {center: [30.803, 4.204], radius: 3.0}
      - {center: [31.921, 1.42], radius: 3.0}
      - {center: [17.757, 36.682], radius: 3.0}
      - {center: [16.639, 39.465], radius: 3.0}
      - {center: [15.52, 42.249], radius: 3.0}
      - {center: [14.402, 45.033], radius: 3.0}
      - {center: [13.284, 47.817], radius: 3.0}
    oracle: {waypoints: [[44.918, 21.973], [22.625, 31.625], [20.125, 31.375], [18.625, 30.375], [13.125, 24.125], [13.18, 9.225]], planned_length: 51.8335, driven_length: 51.7469, optimal_time: 17.249, step_limit: 104, oracle_steps: 54, min_clearance: 2.1411, buffer: 0.5}
    metrics: {closest_obstacle: 2.0034, average_visibility: 6.6378, dispersion: 1.5024, characteristic_dimension: 5.0052, tortuosity: 1.5155, score: 0.4612}
  - name: wall_gap-easy-013
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 119
    start: {position: [10.466, 21.421], heading: 0.506}
    target: {center: [44.834, 21.259], radius: 2.0}
    obstacles:
      - {center: [26.982, 49.232], radius: 3.0}
      - {center: [26.933, 38.733], radius: 3.0}
      - {center: [26.919, 35.733], radius: 3.0}
      - {center: [26.905, 32.733], radius: 3.0}
      - {center: [26.891, 29.733], radius: 3.0}
      - {center: [26.876, 26.733], radius: 3.0}
      - {center: [26.862, 23.733], radius: 3.0}
      - {center: [26.848, 20.733], radius: 3.0}
      - {center: [26.834, 17.733], radius: 3.0}
      - {center: [26.82, 14.733], radius: 3.0}
      - {center: [26.806, 11.733], radius: 3.0}
      - {center: [26.792, 8.733], radius: 3.0}
      - {center: [26.777, 5.733], radius: 3.0}
      - {center: [26.763, 2.733], radius: 3.0}
    oracle: {waypoints: [[10.466, 21.421], [23.125, 42.125], [24.625, 43.375], [27.125, 43.875], [29.125, 43.375], [30.125, 42.625], [44.875, 27.375], [44.834, 21.259]], planned_length: 59.4133, driven_length: 59.3719, optimal_time: 19.7906, step_limit: 119, oracle_steps: 61, min_clearance: 1.8533, buffer: 0.5}
    metrics: {closest_obstacle: 2.0004, average_visibility: 6.5579, dispersion: 1.682, characteristic_dimension: 4.503, tortuosity: 1.7287, score: 0.4935}
  - name: wall_gap-easy-014
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [28.628, 40.877], heading: -2.118}
    target: {center: [23.742, 5.915], radius: 2.0}
    obstacles:
      - {center: [33.232, 24.438], radius: 3.0}
      - {center: [36.203, 24.023], radius: 3.0}
      - {center: [39.174, 23.608], radius: 3.0}
      - {center: [42.145, 23.193], radius: 3.0}
      - {center: [45.117, 22.777], radius: 3.0}
      - {center: [48.088, 22.362], radius: 3.0}
      - {center: [17.386, 26.653], radius: 3.0}
      - {center: [14.415, 27.068], radius: 3.0}
      - {center: [11.444, 27.483], radius: 3.0}
      - {center: [8.473, 27.898], radius: 3.0}
      - {center: [5.502, 28.314], radius: 3.0}
      - {center: [2.53, 28.729], radius: 3.0}
    oracle: {waypoints: [[28.628, 40.877], [23.742, 5.915]], planned_length: 35.3018, driven_length: 34.2503, optimal_time: 11.4168, step_limit: 69, oracle_steps: 35, min_clearance: 4.0287, buffer: 1.0}
    metrics: {closest_obstacle: 3.835, average_visibility: 6.9035, dispersion: 1.2448, characteristic_dimension: 10.2717, tortuosity: 1.0, score: 0.2168}
  - name: wall_gap-easy-015
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 103
    start: {position: [5.464, 15.699], heading: 1.057}
    target: {center: [28.132, 38.705], radius: 2.0}
    obstacles:
      - {center: [27.567, 17.976], radius: 3.0}
      - {center: [25.43, 20.081], radius: 3.0}
      - {center: [23.293, 22.187], radius: 3.0}
      - {center: [21.156, 24.293], radius: 3.0}
      - {center: [19.019, 26.398], radius: 3.0}
      - {center: [16.882, 28.504], radius: 3.0}
      - {center: [14.745, 30.609], radius: 3.0}
      - {center: [12.608, 32.715], radius: 3.0}
      - {center: [10.471, 34.82], radius: 3.0}
      - {center: [8.334, 36.926], radius: 3.0}
      - {center: [6.197, 39.032], radius: 3.0}
      - {center: [4.06, 41.137], radius: 3.0}
      - {center: [1.924, 43.243], radius: 3.0}
      - {center: [35.402, 10.256], radius: 3.0}
      - {center: [37.539, 8.15], radius: 3.0}
      - {center: [39.676, 6.044], radius: 3.0}
      - {center: [41.813, 3.939], radius: 3.0}
      - {center: [43.95, 1.833], radius: 3.0}
    oracle: {waypoints: [[5.464, 15.699], [27.875, 12.875], [29.875, 13.375], [31.375, 14.625], [32.625, 16.625], [32.625, 19.125], [28.132, 38.705]], planned_length: 51.5497, driven_length: 51.1909, optimal_time: 17.0636, step_limit: 103, oracle_steps: 54, min_clearance: 2.1769, buffer: 0.5}
    metrics: {closest_obstacle: 2.0053, average_visibility: 6.5499, dispersion: 1.6538, characteristic_dimension: 5.0016, tortuosity: 1.5961, score: 0.4741}
  - name: wall_gap-easy-016
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 110
    start: {position: [38.595, 18.597], heading: 2.034}
    target: {center: [13.946, 44.702], radius: 2.0}
    obstacles:
      - {center: [37.182, 42.205], radius: 3.0}
      - {center: [35.0, 40.146], radius: 3.0}
      - {center: [32.819, 38.086], radius: 3.0}
      - {center: [30.638, 36.026], radius: 3.0}
      - {center: [28.457, 33.967], radius: 3.0}
      - {center: [26.275, 31.907], radius: 3.0}
      - {center: [24.094, 29.847], radius: 3.0}
      - {center: [21.913, 27.788], radius: 3.0}
      - {center: [19.731, 25.728], radius: 3.0}
      - {center: [17.55, 23.669], radius: 3.0}
      - {center: [15.369, 21.609], radius: 3.0}
      - {center: [13.188, 19.549], radius: 3.0}
      - {center: [11.006, 17.49], radius: 3.0}
      - {center: [8.825, 15.43], radius: 3.0}
      - {center: [6.644, 13.371], radius: 3.0}
      - {center: [4.462, 11.311], radius: 3.0}
      - {center: [2.281, 9.251], radius: 3.0}
      - {center: [0.1, 7.192], radius: 3.0}
      - {center: [44.816, 49.414], radius: 3.0}
    oracle: {waypoints: [[38.595, 18.597], [42.375, 42.875], [41.375, 45.125], [39.875, 46.625], [37.375, 47.375], [13.946, 44.702]], planned_length: 55.3451, driven_length: 54.5874, optimal_time: 18.1958, step_limit: 110, oracle_steps: 56, min_clearance: 1.8184, buffer: 0.5}
    metrics: {closest_obstacle: 2.0077, average_visibility: 6.2063, dispersion: 2.2332, characteristic_dimension: 4.5072, tortuosity: 1.5415, score: 0.5029}
  - name: wall_gap-easy-017
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [14.939, 38.106], heading: -1.093}
    target: {center: [34.675, 14.818], radius: 2.0}
    obstacles:
      - {center: [34.008, 30.79], radius: 3.0}
      - {center: [36.297, 32.729], radius: 3.0}
      - {center: [38.586, 34.669], radius: 3.0}
      - {center: [40.875, 36.608], radius: 3.0}
      - {center: [43.163, 38.548], radius: 3.0}
      - {center: [45.452, 40.488], radius: 3.0}
      - {center: [47.741, 42.427], radius: 3.0}
      - {center: [21.802, 20.445], radius: 3.0}
      - {center: [19.513, 18.506], radius: 3.0}
      - {center: [17.225, 16.566], radius: 3.0}
      - {center: [14.936, 14.627], radius: 3.0}
      - {center: [12.647, 12.687], radius: 3.0}
      - {center: [10.359, 10.748], radius: 3.0}
      - {center: [8.07, 8.808], radius: 3.0}
      - {center: [5.781, 6.869], radius: 3.0}
      - {center: [3.493, 4.929], radius: 3.0}
      - {center: [1.204, 2.989], radius: 3.0}
    oracle: {waypoints: [[14.939, 38.106], [34.675, 14.818]], planned_length: 30.5261, driven_length: 29.4333, optimal_time: 9.8111, step_limit: 59, oracle_steps: 30, min_clearance: 3.0639, buffer: 1.0}
    metrics: {closest_obstacle: 3.1828, average_visibility: 6.8515, dispersion: 1.129, characteristic_dimension: 10.0932, tortuosity: 1.0, score: 0.2423}
  - name: wall_gap-easy-018
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 75
    start: {position: [28.446, 5.827], heading: 1.808}
    target: {center: [23.013, 39.49], radius: 2.0}
    obstacles:
      - {center: [11.827, 21.211], radius: 3.0}
      - {center: [8.866, 20.733], radius: 3.0}
      - {center: [5.904, 20.255], radius: 3.0}
      - {center: [2.942, 19.777], radius: 3.0}
      - {center: [22.687, 22.964], radius: 3.0}
      - {center: [25.649, 23.442], radius: 3.0}
      - {center: [28.61, 23.92], radius: 3.0}
      - {center: [31.572, 24.398], radius: 3.0}
      - {center: [34.534, 24.876], radius: 3.0}
      - {center: [37.495, 25.354], radius: 3.0}
      - {center: [40.457, 25.832], radius: 3.0}
      - {center: [43.419, 26.31], radius: 3.0}
      - {center: [46.38, 26.788], radius: 3.0}
      - {center: [49.342, 27.266], radius: 3.0}
    oracle: {waypoints: [[28.446, 5.827], [17.875, 21.125], [17.625, 23.125], [17.875, 24.875], [23.013, 39.49]], planned_length: 37.8702, driven_length: 37.0102, optimal_time: 12.3367, step_limit: 75, oracle_steps: 38, min_clearance: 1.8759, buffer: 0.5}
    metrics: {closest_obstacle: 2.0041, average_visibility: 6.5705, dispersion: 1.8562, characteristic_dimension: 5.127, tortuosity: 1.1106, score: 0.4216}
  - name: wall_gap-easy-019
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [44.899, 24.716], heading: 2.777}
    target: {center: [9.875, 28.305], radius: 2.0}
    obstacles:
      - {center: [23.893, 18.23], radius: 3.0}
      - {center: [23.587, 15.246], radius: 3.0}
      - {center: [23.281, 12.261], radius: 3.0}
      - {center: [22.976, 9.277], radius: 3.0}
      - {center: [22.67, 6.292], radius: 3.0}
      - {center: [22.364, 3.308], radius: 3.0}
      - {center: [22.058, 0.324], radius: 3.0}
      - {center: [25.524, 34.147], radius: 3.0}
      - {center: [25.83, 37.131], radius: 3.0}
      - {center: [26.136, 40.115], radius: 3.0}
      - {center: [26.442, 43.1], radius: 3.0}
      - {center: [26.747, 46.084], radius: 3.0}
      - {center: [27.053, 49.068], radius: 3.0}
    oracle: {waypoints: [[44.899, 24.716], [9.875, 28.305]], planned_length: 35.2074, driven_length: 33.4044, optimal_time: 11.1348, step_limit: 67, oracle_steps: 34, min_clearance: 4.4346, buffer: 1.0}
    metrics: {closest_obstacle: 4.4068, average_visibility: 6.9144, dispersion: 1.3662, characteristic_dimension: 10.1448, tortuosity: 1.0, score: 0.201}
  - name: wall_gap-easy-020
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 165
    start: {position: [41.671, 44.111], heading: -1.445}
    target: {center: [40.782, 12.032], radius: 2.0}
    obstacles:
      - {center: [10.912, 31.891], radius: 3.0}
      - {center: [13.91, 31.808], radius: 3.0}
      - {center: [16.909, 31.724], radius: 3.0}
      - {center: [19.908, 31.641], radius: 3.0}
      - {center: [22.907, 31.558], radius: 3.0}
      - {center: [25.906, 31.475], radius: 3.0}
      - {center: [28.905, 31.392], radius: 3.0}
      - {center: [31.904, 31.309], radius: 3.0}
      - {center: [34.902, 31.226], radius: 3.0}
      - {center: [37.901, 31.142], radius: 3.0}
      - {center: [40.9, 31.059], radius: 3.0}
      - {center: [43.899, 30.976], radius: 3.0}
      - {center: [46.898, 30.893], radius: 3.0}
      - {center: [49.897, 30.81], radius: 3.0}
      - {center: [0.416, 32.182], radius: 3.0}
    oracle: {waypoints: [[41.671, 44.111], [8.875, 36.625], [6.875, 35.125], [5.875, 32.875], [5.875, 30.625], [7.125, 28.375], [32.625, 12.125], [40.782, 12.032]], planned_length: 81.8208, driven_length: 82.2543, optimal_time: 27.4181, step_limit: 165, oracle_steps: 86, min_clearance: 1.9335, buffer: 0.5}
    metrics: {closest_obstacle: 2.0009, average_visibility: 6.5925, dispersion: 1.4772, characteristic_dimension: 4.5033, tortuosity: 2.5496, score: 0.5246}
  - name: wall_gap-easy-021
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [34.576, 12.498], heading: 2.311}
    target: {center: [5.703, 27.828], radius: 2.0}
    obstacles:
      - {center: [13.97, 13.511], radius: 3.0}
      - {center: [12.563, 10.861], radius: 3.0}
      - {center: [11.156, 8.211], radius: 3.0}
      - {center: [9.749, 5.562], radius: 3.0}
      - {center: [8.342, 2.912], radius: 3.0}
      - {center: [6.935, 0.262], radius: 3.0}
      - {center: [21.473, 27.642], radius: 3.0}
      - {center: [22.88, 30.292], radius: 3.0}
      - {center: [24.287, 32.942], radius: 3.0}
      - {center: [25.693, 35.591], radius: 3.0}
      - {center: [27.1, 38.241], radius: 3.0}
      - {center: [28.507, 40.891], radius: 3.0}
      - {center: [29.914, 43.54], radius: 3.0}
      - {center: [31.321, 46.19], radius: 3.0}
      - {center: [32.728, 48.84], radius: 3.0}
    oracle: {waypoints: [[34.576, 12.498], [5.703, 27.828]], planned_length: 32.6904, driven_length: 31.3274, optimal_time: 10.4425, step_limit: 63, oracle_steps: 32, min_clearance: 4.18, buffer: 1.0}
    metrics: {closest_obstacle: 4.2311, average_visibility: 6.9079, dispersion: 1.4697, characteristic_dimension: 10.1238, tortuosity: 1.0, score: 0.2105}
  - name: wall_gap-easy-022
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 140
    start: {position: [42.158, 11.806], heading: 2.81}
    target: {center: [13.71, 31.471], radius: 2.0}
    obstacles:
      - {center: [42.197, 41.107], radius: 3.0}
      - {center: [40.491, 38.64], radius: 3.0}
      - {center: [38.785, 36.172], radius: 3.0}
      - {center: [37.079, 33.704], radius: 3.0}
      - {center: [35.373, 31.236], radius: 3.0}
      - {center: [33.667, 28.769], radius: 3.0}
      - {center: [31.961, 26.301], radius: 3.0}
      - {center: [30.255, 23.833], radius: 3.0}
      - {center: [28.549, 21.365], radius: 3.0}
      - {center: [26.843, 18.898], radius: 3.0}
      - {center: [25.137, 16.43], radius: 3.0}
      - {center: [23.431, 13.962], radius: 3.0}
      - {center: [21.725, 11.494], radius: 3.0}
      - {center: [20.02, 9.027], radius: 3.0}
      - {center: [18.314, 6.559], radius: 3.0}
      - {center: [16.608, 4.091], radius: 3.0}
      - {center: [14.902, 1.624], radius: 3.0}
      - {center: [48.168, 49.744], radius: 3.0}
    oracle: {waypoints: [[42.158, 11.806], [47.375, 41.625], [46.375, 44.125], [44.625, 45.625], [42.875, 46.125], [40.875, 46.125], [13.71, 31.471]], planned_length: 69.9549, driven_length: 69.5112, optimal_time: 23.1704, step_limit: 140, oracle_steps: 73, min_clearance: 1.884, buffer: 0.5}
    metrics: {closest_obstacle: 2.0001, average_visibility: 6.301, dispersion: 2.1851, characteristic_dimension: 4.6333, tortuosity: 2.0228, score: 0.5278}
  - name: wall_gap-easy-023
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 111
    start: {position: [43.733, 21.437], heading: 2.889}
    target: {center: [9.196, 23.657], radius: 2.0}
    obstacles:
      - {center: [25.284, 37.459], radius: 3.0}
      - {center: [25.092, 34.465], radius: 3.0}
      - {center: [24.899, 31.471], radius: 3.0}
      - {center: [24.707, 28.477], radius: 3.0}
      - {center: [24.514, 25.484], radius: 3.0}
      - {center: [24.322, 22.49], radius: 3.0}
      - {center: [24.129, 19.496], radius: 3.0}
      - {center: [23.937, 16.502], radius: 3.0}
      - {center: [23.744, 13.508], radius: 3.0}
      - {center: [23.552, 10.514], radius: 3.0}
      - {center: [23.359, 7.521], radius: 3.0}
      - {center: [23.167, 4.527], radius: 3.0}
      - {center: [22.974, 1.533], radius: 3.0}
      - {center: [25.958, 47.937], radius: 3.0}
    oracle: {waypoints: [[43.733, 21.437], [28.625, 41.375], [26.875, 42.375], [24.375, 42.625], [22.375, 41.625], [9.125, 28.375], [9.196, 23.657]], planned_length: 55.2365, driven_length: 55.1131, optimal_time: 18.371, step_limit: 111, oracle_steps: 57, min_clearance: 1.7948, buffer: 0.5}
    metrics: {closest_obstacle: 2.0033, average_visibility: 6.5878, dispersion: 1.4595, characteristic_dimension: 4.5168, tortuosity: 1.596, score: 0.4771}
  - name: wall_gap-easy-024
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [20.9, 12.027], heading: 0.635}
    target: {center: [37.682, 37.334], radius: 2.0}
    obstacles:
      - {center: [22.953, 29.315], radius: 3.0}
      - {center: [20.453, 30.973], radius: 3.0}
      - {center: [17.953, 32.631], radius: 3.0}
      - {center: [15.452, 34.289], radius: 3.0}
      - {center: [12.952, 35.947], radius: 3.0}
      - {center: [10.452, 37.605], radius: 3.0}
      - {center: [7.952, 39.263], radius: 3.0}
      - {center: [5.452, 40.921], radius: 3.0}
      - {center: [2.951, 42.579], radius: 3.0}
      - {center: [0.451, 44.237], radius: 3.0}
      - {center: [36.288, 20.473], radius: 3.0}
      - {center: [38.788, 18.815], radius: 3.0}
      - {center: [41.288, 17.157], radius: 3.0}
      - {center: [43.788, 15.499], radius: 3.0}
      - {center: [46.288, 13.841], radius: 3.0}
      - {center: [48.789, 12.183], radius: 3.0}
    oracle: {waypoints: [[20.9, 12.027], [37.682, 37.334]], planned_length: 30.3658, driven_length: 29.3179, optimal_time: 9.7726, step_limit: 59, oracle_steps: 30, min_clearance: 4.9608, buffer: 1.0}
    metrics: {closest_obstacle: 4.8442, average_visibility: 6.9144, dispersion: 1.5447, characteristic_dimension: 10.5493, tortuosity: 1.0, score: 0.1822}
  - name: wall_gap-easy-025
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [31.206, 44.782], heading: -1.917}
    target: {center: [15.522, 15.249], radius: 2.0}
    obstacles:
      - {center: [30.662, 24.557], radius: 3.0}
      - {center: [33.311, 23.15], radius: 3.0}
      - {center: [35.961, 21.743], radius: 3.0}
      - {center: [38.61, 20.336], radius: 3.0}
      - {center: [41.26, 18.929], radius: 3.0}
      - {center: [43.909, 17.522], radius: 3.0}
      - {center: [46.559, 16.115], radius: 3.0}
      - {center: [49.208, 14.708], radius: 3.0}
      - {center: [16.531, 32.061], radius: 3.0}
      - {center: [13.881, 33.468], radius: 3.0}
      - {center: [11.231, 34.876], radius: 3.0}
      - {center: [8.582, 36.283], radius: 3.0}
      - {center: [5.932, 37.69], radius: 3.0}
      - {center: [3.283, 39.097], radius: 3.0}
      - {center: [0.633, 40.504], radius: 3.0}
    oracle: {waypoints: [[31.206, 44.782], [15.522, 15.249]], planned_length: 33.4393, driven_length: 31.4833, optimal_time: 10.4944, step_limit: 63, oracle_steps: 32, min_clearance: 4.0879, buffer: 1.0}
    metrics: {closest_obstacle: 3.9949, average_visibility: 6.898, dispersion: 1.4519, characteristic_dimension: 10.1241, tortuosity: 1.0, score: 0.219}
  - name: wall_gap-easy-026
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 70
    start: {position: [35.9, 38.428], heading: -1.634}
    target: {center: [35.312, 7.702], radius: 2.0}
    obstacles:
      - {center: [49.534, 23.563], radius: 3.0}
      - {center: [39.036, 23.764], radius: 3.0}
      - {center: [36.037, 23.822], radius: 3.0}
      - {center: [33.037, 23.879], radius: 3.0}
      - {center: [30.038, 23.937], radius: 3.0}
      - {center: [27.038, 23.994], radius: 3.0}
      - {center: [24.039, 24.052], radius: 3.0}
      - {center: [21.04, 24.109], radius: 3.0}
      - {center: [18.04, 24.166], radius: 3.0}
      - {center: [15.041, 24.224], radius: 3.0}
      - {center: [12.041, 24.281], radius: 3.0}
      - {center: [9.042, 24.339], radius: 3.0}
      - {center: [6.042, 24.396], radius: 3.0}
      - {center: [3.043, 24.454], radius: 3.0}
      - {center: [0.043, 24.511], radius: 3.0}
    oracle: {waypoints: [[35.9, 38.428], [43.875, 25.625], [44.125, 23.125], [43.625, 21.375], [35.312, 7.702]], planned_length: 35.418, driven_length: 34.5145, optimal_time: 11.5048, step_limit: 70, oracle_steps: 36, min_clearance: 1.8495, buffer: 0.5}
    metrics: {closest_obstacle: 2.0002, average_visibility: 6.4845, dispersion: 1.972, characteristic_dimension: 4.5043, tortuosity: 1.1525, score: 0.445}
  - name: wall_gap-easy-027
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 78
    start: {position: [6.534, 32.532], heading: -0.655}
    target: {center: [33.596, 10.464], radius: 2.0}
    obstacles:
      - {center: [19.117, 18.264], radius: 3.0}
      - {center: [21.013, 20.589], radius: 3.0}
      - {center: [22.908, 22.914], radius: 3.0}
      - {center: [24.804, 25.239], radius: 3.0}
      - {center: [26.7, 27.564], radius: 3.0}
      - {center: [28.596, 29.889], radius: 3.0}
      - {center: [30.492, 32.214], radius: 3.0}
      - {center: [32.388, 34.539], radius: 3.0}
      - {center: [34.284, 36.864], radius: 3.0}
      - {center: [36.18, 39.189], radius: 3.0}
      - {center: [38.076, 41.514], radius: 3.0}
      - {center: [39.972, 43.839], radius: 3.0}
      - {center: [41.868, 46.164], radius: 3.0}
      - {center: [43.764, 48.489], radius: 3.0}
      - {center: [12.165, 9.739], radius: 3.0}
      - {center: [10.269, 7.414], radius: 3.0}
      - {center: [8.373, 5.089], radius: 3.0}
      - {center: [6.477, 2.764], radius: 3.0}
      - {center: [4.581, 0.439], radius: 3.0}
    oracle: {waypoints: [[6.534, 32.532], [14.875, 15.375], [20.125, 10.375], [33.596, 10.464]], planned_length: 39.7984, driven_length: 38.7285, optimal_time: 12.9095, step_limit: 78, oracle_steps: 40, min_clearance: 2.0548, buffer: 0.5}
    metrics: {closest_obstacle: 2.0176, average_visibility: 6.6323, dispersion: 1.8012, characteristic_dimension: 5.049, tortuosity: 1.1397, score: 0.424}
  - name: wall_gap-easy-028
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [23.984, 7.226], heading: 0.88}
    target: {center: [41.701, 32.181], radius: 2.0}
    obstacles:
      - {center: [27.291, 27.016], radius: 3.0}
      - {center: [24.845, 28.753], radius: 3.0}
      - {center: [22.398, 30.489], radius: 3.0}
      - {center: [19.952, 32.226], radius: 3.0}
      - {center: [17.506, 33.962], radius: 3.0}
      - {center: [15.06, 35.699], radius: 3.0}
      - {center: [12.613, 37.436], radius: 3.0}
      - {center: [10.167, 39.172], radius: 3.0}
      - {center: [7.721, 40.909], radius: 3.0}
      - {center: [5.275, 42.646], radius: 3.0}
      - {center: [2.828, 44.382], radius: 3.0}
      - {center: [0.382, 46.119], radius: 3.0}
      - {center: [40.338, 17.754], radius: 3.0}
      - {center: [42.784, 16.017], radius: 3.0}
      - {center: [45.23, 14.281], radius: 3.0}
      - {center: [47.676, 12.544], radius: 3.0}
    oracle: {waypoints: [[23.984, 7.226], [41.701, 32.181]], planned_length: 30.6046, driven_length: 29.4966, optimal_time: 9.8322, step_limit: 59, oracle_steps: 30, min_clearance: 4.1742, buffer: 1.0}
    metrics: {closest_obstacle: 4.2413, average_visibility: 6.9066, dispersion: 1.4194, characteristic_dimension: 10.4049, tortuosity: 1.0, score: 0.2038}
  - name: wall_gap-easy-029
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [42.145, 43.341], heading: -2.827}
    target: {center: [15.588, 23.226], radius: 2.0}
    obstacles:
      - {center: [36.883, 27.224], radius: 3.0}
      - {center: [38.694, 24.833], radius: 3.0}
      - {center: [40.505, 22.441], radius: 3.0}
      - {center: [42.316, 20.05], radius: 3.0}
      - {center: [44.128, 17.658], radius: 3.0}
      - {center: [45.939, 15.267], radius: 3.0}
      - {center: [47.75, 12.875], radius: 3.0}
      - {center: [49.562, 10.484], radius: 3.0}
      - {center: [27.222, 39.979], radius: 3.0}
      - {center: [25.411, 42.37], radius: 3.0}
      - {center: [23.6, 44.762], radius: 3.0}
      - {center: [21.788, 47.153], radius: 3.0}
      - {center: [19.977, 49.545], radius: 3.0}
    oracle: {waypoints: [[42.145, 43.341], [15.588, 23.226]], planned_length: 33.315, driven_length: 32.3367, optimal_time: 10.7789, step_limit: 65, oracle_steps: 33, min_clearance: 3.1708, buffer: 1.0}
    metrics: {closest_obstacle: 3.3302, average_visibility: 6.8738, dispersion: 1.1852, characteristic_dimension: 10.2637, tortuosity: 1.0, score: 0.2346}
  - name: wall_gap-easy-030
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 81
    start: {position: [10.62, 33.404], heading: -0.06}
    target: {center: [42.783, 37.409], radius: 2.0}
    obstacles:
      - {center: [25.132, 28.064], radius: 3.0}
      - {center: [24.761, 31.041], radius: 3.0}
      - {center: [24.39, 34.018], radius: 3.0}
      - {center: [24.02, 36.995], radius: 3.0}
      - {center: [23.649, 39.972], radius: 3.0}
      - {center: [23.278, 42.949], radius: 3.0}
      - {center: [22.908, 45.926], radius: 3.0}
      - {center: [22.537, 48.903], radius: 3.0}
      - {center: [26.491, 17.149], radius: 3.0}
      - {center: [26.861, 14.172], radius: 3.0}
      - {center: [27.232, 11.194], radius: 3.0}
      - {center: [27.602, 8.217], radius: 3.0}
      - {center: [27.973, 5.24], radius: 3.0}
      - {center: [28.344, 2.263], radius: 3.0}
    oracle: {waypoints: [[10.62, 33.404], [22.875, 23.375], [25.625, 22.875], [28.125, 23.875], [42.783, 37.409]], planned_length: 41.2738, driven_length: 40.4726, optimal_time: 13.4909, step_limit: 81, oracle_steps: 42, min_clearance: 1.8142, buffer: 0.5}
    metrics: {closest_obstacle: 2.0011, average_visibility: 6.5382, dispersion: 1.7365, characteristic_dimension: 5.0722, tortuosity: 1.2734, score: 0.4437}
  - name: wall_gap-easy-031
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 142
    start: {position: [13.378, 37.503], heading: -1.506}
    target: {center: [13.11, 6.077], radius: 2.0}
    obstacles:
      - {center: [48.26, 22.105], radius: 3.0}
      - {center: [37.761, 22.194], radius: 3.0}
      - {center: [34.761, 22.22], radius: 3.0}
      - {center: [31.761, 22.246], radius: 3.0}
      - {center: [28.761, 22.271], radius: 3.0}
      - {center: [25.761, 22.297], radius: 3.0}
      - {center: [22.761, 22.322], radius: 3.0}
      - {center: [19.762, 22.348], radius: 3.0}
      - {center: [16.762, 22.373], radius: 3.0}
      - {center: [13.762, 22.399], radius: 3.0}
      - {center: [10.762, 22.424], radius: 3.0}
      - {center: [7.762, 22.45], radius: 3.0}
      - {center: [4.762, 22.476], radius: 3.0}
      - {center: [1.762, 22.501], radius: 3.0}
    oracle: {waypoints: [[13.378, 37.503], [40.375, 26.625], [41.625, 25.625], [42.625, 23.875], [42.875, 21.375], [41.875, 19.125], [26.625, 6.125], [13.11, 6.077]], planned_length: 71.2513, driven_length: 70.8762, optimal_time: 23.6254, step_limit: 142, oracle_steps: 74, min_clearance: 1.9029, buffer: 0.5}
    metrics: {closest_obstacle: 2.0045, average_visibility: 6.5983, dispersion: 1.7003, characteristic_dimension: 4.5016, tortuosity: 2.2672, score: 0.5201}
  - name: wall_gap-easy-032
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 81
    start: {position: [35.94, 42.094], heading: -1.957}
    target: {center: [31.611, 7.251], radius: 2.0}
    obstacles:
      - {center: [48.936, 21.093], radius: 3.0}
      - {center: [38.516, 22.388], radius: 3.0}
      - {center: [35.539, 22.758], radius: 3.0}
      - {center: [32.562, 23.127], radius: 3.0}
      - {center: [29.585, 23.497], radius: 3.0}
      - {center: [26.608, 23.867], radius: 3.0}
      - {center: [23.631, 24.237], radius: 3.0}
      - {center: [20.654, 24.607], radius: 3.0}
      - {center: [17.677, 24.977], radius: 3.0}
      - {center: [14.699, 25.347], radius: 3.0}
      - {center: [11.722, 25.716], radius: 3.0}
      - {center: [8.745, 26.086], radius: 3.0}
      - {center: [5.768, 26.456], radius: 3.0}
      - {center: [2.791, 26.826], radius: 3.0}
    oracle: {waypoints: [[35.94, 42.094], [43.625, 23.125], [43.375, 20.625], [42.375, 19.125], [31.611, 7.251]], planned_length: 40.8086, driven_length: 40.223, optimal_time: 13.4077, step_limit: 81, oracle_steps: 42, min_clearance: 1.8814, buffer: 0.5}
    metrics: {closest_obstacle: 2.0107, average_visibility: 6.5509, dispersion: 1.7212, characteristic_dimension: 4.562, tortuosity: 1.1623, score: 0.4368}
  - name: wall_gap-easy-033
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 128
    start: {position: [20.5, 9.353], heading: 1.857}
    target: {center: [13.72, 41.727], radius: 2.0}
    obstacles:
      - {center: [37.045, 28.112], radius: 3.0}
      - {center: [34.109, 27.497], radius: 3.0}
      - {center: [31.173, 26.882], radius: 3.0}
      - {center: [28.236, 26.267], radius: 3.0}
      - {center: [25.3, 25.652], radius: 3.0}
      - {center: [22.364, 25.037], radius: 3.0}
      - {center: [19.427, 24.422], radius: 3.0}
      - {center: [16.491, 23.807], radius: 3.0}
      - {center: [13.555, 23.192], radius: 3.0}
      - {center: [10.618, 22.577], radius: 3.0}
      - {center: [7.682, 21.962], radius: 3.0}
      - {center: [4.746, 21.347], radius: 3.0}
      - {center: [1.81, 20.733], radius: 3.0}
      - {center: [47.322, 30.264], radius: 3.0}
    oracle: {waypoints: [[20.5, 9.353], [40.875, 24.625], [42.125, 26.875], [42.125, 29.375], [41.125, 31.125], [30.375, 41.625], [13.72, 41.727]], planned_length: 64.235, driven_length: 63.7657, optimal_time: 21.2552, step_limit: 128, oracle_steps: 67, min_clearance: 1.7751, buffer: 0.5}
    metrics: {closest_obstacle: 2.0078, average_visibility: 6.6285, dispersion: 1.3101, characteristic_dimension: 4.6444, tortuosity: 1.942, score: 0.492}
  - name: wall_gap-easy-034
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 97
    start: {position: [37.547, 6.289], heading: 2.613}
    target: {center: [7.721, 26.336], radius: 2.0}
    obstacles:
      - {center: [9.887, 0.525], radius: 3.0}
      - {center: [15.744, 9.239], radius: 3.0}
      - {center: [17.418, 11.729], radius: 3.0}
      - {center: [19.091, 14.219], radius: 3.0}
      - {center: [20.765, 16.709], radius: 3.0}
      - {center: [22.438, 19.199], radius: 3.0}
      - {center: [24.112, 21.688], radius: 3.0}
      - {center: [25.785, 24.178], radius: 3.0}
      - {center: [27.459, 26.668], radius: 3.0}
      - {center: [29.132, 29.158], radius: 3.0}
      - {center: [30.806, 31.648], radius: 3.0}
      - {center: [32.479, 34.138], radius: 3.0}
      - {center: [34.153, 36.628], radius: 3.0}
      - {center: [35.826, 39.117], radius: 3.0}
      - {center: [37.5, 41.607], radius: 3.0}
      - {center: [39.173, 44.097], radius: 3.0}
      - {center: [40.847, 46.587], radius: 3.0}
      - {center: [42.52, 49.077], radius: 3.0}
    oracle: {waypoints: [[37.547, 6.289], [14.875, 4.125], [12.625, 5.125], [7.625, 11.375], [7.721, 26.336]], planned_length: 48.2025, driven_length: 48.1473, optimal_time: 16.0491, step_limit: 97, oracle_steps: 50, min_clearance: 1.8057, buffer: 0.5}
    metrics: {closest_obstacle: 2.0056, average_visibility: 6.4631, dispersion: 2.2887, characteristic_dimension: 4.6551, tortuosity: 1.3413, score: 0.475}
  - name: wall_gap-easy-035
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 87
    start: {position: [25.136, 7.837], heading: 1.562}
    target: {center: [40.682, 34.556], radius: 2.0}
    obstacles:
      - {center: [39.814, 14.354], radius: 3.0}
      - {center: [37.221, 15.863], radius: 3.0}
      - {center: [34.628, 17.372], radius: 3.0}
      - {center: [32.035, 18.88], radius: 3.0}
      - {center: [29.442, 20.389], radius: 3.0}
      - {center: [26.849, 21.898], radius: 3.0}
      - {center: [24.256, 23.407], radius: 3.0}
      - {center: [21.663, 24.915], radius: 3.0}
      - {center: [19.07, 26.424], radius: 3.0}
      - {center: [16.477, 27.933], radius: 3.0}
      - {center: [13.884, 29.442], radius: 3.0}
      - {center: [11.291, 30.95], radius: 3.0}
      - {center: [8.698, 32.459], radius: 3.0}
      - {center: [6.105, 33.968], radius: 3.0}
      - {center: [3.512, 35.476], radius: 3.0}
      - {center: [0.919, 36.985], radius: 3.0}
      - {center: [48.889, 9.074], radius: 3.0}
    oracle: {waypoints: [[25.136, 7.837], [41.875, 9.375], [43.875, 11.125], [44.875, 13.375], [44.875, 15.625], [40.682, 34.556]], planned_length: 43.5691, driven_length: 43.424, optimal_time: 14.4747, step_limit: 87, oracle_steps: 47, min_clearance: 1.813, buffer: 0.5}
    metrics: {closest_obstacle: 2.0235, average_visibility: 6.4562, dispersion: 2.1477, characteristic_dimension: 4.5719, tortuosity: 1.4094, score: 0.4797}
  - name: wall_gap-easy-036
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 95
    start: {position: [30.506, 6.272], heading: 1.93}
    target: {center: [6.432, 28.175], radius: 2.0}
    obstacles:
      - {center: [1.623, 2.758], radius: 3.0}
      - {center: [8.69, 10.525], radius: 3.0}
      - {center: [10.709, 12.744], radius: 3.0}
      - {center: [12.728, 14.963], radius: 3.0}
      - {center: [14.747, 17.182], radius: 3.0}
      - {center: [16.766, 19.401], radius: 3.0}
      - {center: [18.785, 21.62], radius: 3.0}
      - {center: [20.804, 23.838], radius: 3.0}
      - {center: [22.823, 26.057], radius: 3.0}
      - {center: [24.842, 28.276], radius: 3.0}
      - {center: [26.861, 30.495], radius: 3.0}
      - {center: [28.88, 32.714], radius: 3.0}
      - {center: [30.898, 34.933], radius: 3.0}
      - {center: [32.917, 37.152], radius: 3.0}
      - {center: [34.936, 39.371], radius: 3.0}
      - {center: [36.955, 41.59], radius: 3.0}
      - {center: [38.974, 43.809], radius: 3.0}
      - {center: [40.993, 46.028], radius: 3.0}
      - {center: [43.012, 48.247], radius: 3.0}
    oracle: {waypoints: [[30.506, 6.272], [7.875, 5.375], [5.625, 6.375], [4.125, 8.125], [3.625, 10.125], [3.625, 11.625], [6.432, 28.175]], planned_length: 47.7638, driven_length: 47.089, optimal_time: 15.6963, step_limit: 95, oracle_steps: 50, min_clearance: 1.8084, buffer: 0.5}
    metrics: {closest_obstacle: 2.0109, average_visibility: 6.2378, dispersion: 3.2953, characteristic_dimension: 4.5097, tortuosity: 1.4675, score: 0.5219}
  - name: wall_gap-easy-037
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 166
    start: {position: [5.128, 39.395], heading: -0.983}
    target: {center: [13.393, 5.992], radius: 2.0}
    obstacles:
      - {center: [49.012, 34.325], radius: 3.0}
      - {center: [38.82, 31.803], radius: 3.0}
      - {center: [35.907, 31.083], radius: 3.0}
      - {center: [32.995, 30.362], radius: 3.0}
      - {center: [30.083, 29.642], radius: 3.0}
      - {center: [27.171, 28.921], radius: 3.0}
      - {center: [24.259, 28.201], radius: 3.0}
      - {center: [21.346, 27.48], radius: 3.0}
      - {center: [18.434, 26.759], radius: 3.0}
      - {center: [15.522, 26.039], radius: 3.0}
      - {center: [12.61, 25.318], radius: 3.0}
      - {center: [9.698, 24.598], radius: 3.0}
      - {center: [6.786, 23.877], radius: 3.0}
      - {center: [3.873, 23.157], radius: 3.0}
      - {center: [0.961, 22.436], radius: 3.0}
    oracle: {waypoints: [[5.128, 39.395], [40.125, 36.875], [41.875, 35.875], [43.125, 34.625], [43.875, 32.625], [43.875, 30.625], [42.875, 28.625], [13.875, 5.875], [13.393, 5.992]], planned_length: 82.5977, driven_length: 82.7494, optimal_time: 27.5831, step_limit: 166, oracle_steps: 85, min_clearance: 1.9126, buffer: 0.5}
    metrics: {closest_obstacle: 2.0036, average_visibility: 6.6077, dispersion: 1.3855, characteristic_dimension: 4.5917, tortuosity: 2.4004, score: 0.5153}
  - name: wall_gap-easy-038
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 72
    start: {position: [30.323, 10.732], heading: 1.719}
    target: {center: [26.958, 42.995], radius: 2.0}
    obstacles:
      - {center: [31.249, 28.646], radius: 3.0}
      - {center: [28.265, 28.335], radius: 3.0}
      - {center: [25.282, 28.023], radius: 3.0}
      - {center: [22.298, 27.712], radius: 3.0}
      - {center: [19.314, 27.401], radius: 3.0}
      - {center: [16.33, 27.09], radius: 3.0}
      - {center: [13.346, 26.779], radius: 3.0}
      - {center: [10.363, 26.467], radius: 3.0}
      - {center: [7.379, 26.156], radius: 3.0}
      - {center: [4.395, 25.845], radius: 3.0}
      - {center: [1.411, 25.534], radius: 3.0}
      - {center: [42.19, 29.787], radius: 3.0}
      - {center: [45.174, 30.098], radius: 3.0}
      - {center: [48.158, 30.409], radius: 3.0}
    oracle: {waypoints: [[30.323, 10.732], [36.375, 28.125], [36.125, 30.375], [35.125, 31.875], [26.958, 42.995]], planned_length: 36.2794, driven_length: 35.793, optimal_time: 11.931, step_limit: 72, oracle_steps: 37, min_clearance: 1.8993, buffer: 0.5}
    metrics: {closest_obstacle: 2.0131, average_visibility: 6.5468, dispersion: 1.8503, characteristic_dimension: 5.0552, tortuosity: 1.1184, score: 0.4244}
  - name: wall_gap-easy-039
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 101
    start: {position: [39.998, 9.143], heading: 1.481}
    target: {center: [39.012, 40.268], radius: 2.0}
    obstacles:
      - {center: [14.768, 25.512], radius: 3.0}
      - {center: [11.769, 25.417], radius: 3.0}
      - {center: [8.771, 25.322], radius: 3.0}
      - {center: [5.772, 25.227], radius: 3.0}
      - {center: [2.774, 25.132], radius: 3.0}
      - {center: [25.762, 25.861], radius: 3.0}
      - {center: [28.761, 25.956], radius: 3.0}
      - {center: [31.759, 26.051], radius: 3.0}
      - {center: [34.758, 26.146], radius: 3.0}
      - {center: [37.756, 26.241], radius: 3.0}
      - {center: [40.755, 26.336], radius: 3.0}
      - {center: [43.753, 26.431], radius: 3.0}
      - {center: [46.752, 26.526], radius: 3.0}
      - {center: [49.75, 26.621], radius: 3.0}
    oracle: {waypoints: [[39.998, 9.143], [22.375, 22.125], [21.375, 23.125], [20.625, 25.375], [20.875, 27.625], [22.125, 29.375], [36.375, 40.375], [39.012, 40.268]], planned_length: 50.7297, driven_length: 50.3535, optimal_time: 16.7845, step_limit: 101, oracle_steps: 53, min_clearance: 2.1847, buffer: 0.5}
    metrics: {closest_obstacle: 2.0031, average_visibility: 6.5481, dispersion: 1.5588, characteristic_dimension: 5.0042, tortuosity: 1.6291, score: 0.4744}
  - name: wall_gap-easy-040
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 82
    start: {position: [15.017, 42.724], heading: -1.9}
    target: {center: [20.209, 12.767], radius: 2.0}
    obstacles:
      - {center: [36.864, 31.219], radius: 3.0}
      - {center: [39.82, 31.731], radius: 3.0}
      - {center: [42.776, 32.244], radius: 3.0}
      - {center: [45.732, 32.756], radius: 3.0}
      - {center: [48.688, 33.268], radius: 3.0}
      - {center: [26.026, 29.341], radius: 3.0}
      - {center: [23.07, 28.828], radius: 3.0}
      - {center: [20.114, 28.316], radius: 3.0}
      - {center: [17.158, 27.804], radius: 3.0}
      - {center: [14.202, 27.291], radius: 3.0}
      - {center: [11.246, 26.779], radius: 3.0}
      - {center: [8.29, 26.267], radius: 3.0}
      - {center: [5.334, 25.755], radius: 3.0}
      - {center: [2.378, 25.242], radius: 3.0}
    oracle: {waypoints: [[15.017, 42.724], [29.375, 33.125], [30.375, 32.125], [31.125, 29.875], [30.875, 27.625], [29.625, 25.625], [20.209, 12.767]], planned_length: 41.6165, driven_length: 40.83, optimal_time: 13.61, step_limit: 82, oracle_steps: 44, min_clearance: 1.8749, buffer: 0.5}
    metrics: {closest_obstacle: 2.0062, average_visibility: 6.5027, dispersion: 1.7738, characteristic_dimension: 5.1405, tortuosity: 1.3688, score: 0.4551}
  - name: wall_gap-easy-041
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 134
    start: {position: [17.793, 11.986], heading: 1.106}
    target: {center: [42.682, 29.5], radius: 2.0}
    obstacles:
      - {center: [13.038, 49.487], radius: 3.0}
      - {center: [19.081, 40.899], radius: 3.0}
      - {center: [20.807, 38.446], radius: 3.0}
      - {center: [22.534, 35.993], radius: 3.0}
      - {center: [24.26, 33.539], radius: 3.0}
      - {center: [25.986, 31.086], radius: 3.0}
      - {center: [27.713, 28.632], radius: 3.0}
      - {center: [29.439, 26.179], radius: 3.0}
      - {center: [31.166, 23.725], radius: 3.0}
      - {center: [32.892, 21.272], radius: 3.0}
      - {center: [34.619, 18.818], radius: 3.0}
      - {center: [36.345, 16.365], radius: 3.0}
      - {center: [38.071, 13.911], radius: 3.0}
      - {center: [39.798, 11.458], radius: 3.0}
      - {center: [41.524, 9.005], radius: 3.0}
      - {center: [43.251, 6.551], radius: 3.0}
      - {center: [44.977, 4.098], radius: 3.0}
      - {center: [46.704, 1.644], radius: 3.0}
    oracle: {waypoints: [[17.793, 11.986], [13.875, 41.375], [14.875, 43.875], [16.875, 45.625], [19.375, 46.125], [21.625, 45.375], [42.682, 29.5]], planned_length: 66.291, driven_length: 66.5136, optimal_time: 22.1712, step_limit: 134, oracle_steps: 68, min_clearance: 1.8651, buffer: 0.5}
    metrics: {closest_obstacle: 2.0103, average_visibility: 6.4785, dispersion: 1.6779, characteristic_dimension: 4.6222, tortuosity: 2.1782, score: 0.517}
  - name: wall_gap-easy-042
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [16.886, 38.832], heading: -1.477}
    target: {center: [14.119, 7.038], radius: 2.0}
    obstacles:
      - {center: [23.384, 22.127], radius: 3.0}
      - {center: [26.373, 21.867], radius: 3.0}
      - {center: [29.362, 21.607], radius: 3.0}
      - {center: [32.35, 21.346], radius: 3.0}
      - {center: [35.339, 21.086], radius: 3.0}
      - {center: [38.328, 20.826], radius: 3.0}
      - {center: [41.317, 20.566], radius: 3.0}
      - {center: [44.305, 20.306], radius: 3.0}
      - {center: [47.294, 20.046], radius: 3.0}
      - {center: [7.445, 23.514], radius: 3.0}
      - {center: [4.456, 23.774], radius: 3.0}
      - {center: [1.467, 24.035], radius: 3.0}
    oracle: {waypoints: [[16.886, 38.832], [14.119, 7.038]], planned_length: 31.9142, driven_length: 30.4632, optimal_time: 10.1544, step_limit: 61, oracle_steps: 31, min_clearance: 4.7815, buffer: 1.0}
    metrics: {closest_obstacle: 4.9228, average_visibility: 6.9206, dispersion: 1.4264, characteristic_dimension: 10.1063, tortuosity: 1.0, score: 0.1843}
  - name: wall_gap-easy-043
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 80
    start: {position: [36.589, 18.809], heading: 2.735}
    target: {center: [12.181, 44.131], radius: 2.0}
    obstacles:
      - {center: [25.485, 35.184], radius: 3.0}
      - {center: [23.325, 33.102], radius: 3.0}
      - {center: [21.165, 31.02], radius: 3.0}
      - {center: [19.005, 28.938], radius: 3.0}
      - {center: [16.845, 26.856], radius: 3.0}
      - {center: [14.685, 24.774], radius: 3.0}
      - {center: [12.525, 22.692], radius: 3.0}
      - {center: [10.365, 20.61], radius: 3.0}
      - {center: [8.205, 18.528], radius: 3.0}
      - {center: [6.045, 16.446], radius: 3.0}
      - {center: [3.885, 14.364], radius: 3.0}
      - {center: [1.726, 12.282], radius: 3.0}
      - {center: [33.404, 42.818], radius: 3.0}
      - {center: [35.564, 44.9], radius: 3.0}
      - {center: [37.724, 46.982], radius: 3.0}
      - {center: [39.884, 49.064], radius: 3.0}
    oracle: {waypoints: [[36.589, 18.809], [29.875, 37.875], [23.625, 44.125], [12.181, 44.131]], planned_length: 40.4964, driven_length: 39.6154, optimal_time: 13.2051, step_limit: 80, oracle_steps: 42, min_clearance: 2.1372, buffer: 0.5}
    metrics: {closest_obstacle: 2.0077, average_visibility: 6.5966, dispersion: 2.3313, characteristic_dimension: 5.0025, tortuosity: 1.1514, score: 0.4412}
  - name: wall_gap-easy-044
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 76
    start: {position: [19.938, 39.66], heading: -2.046}
    target: {center: [15.694, 9.792], radius: 2.0}
    obstacles:
      - {center: [11.174, 26.287], radius: 3.0}
      - {center: [14.144, 25.865], radius: 3.0}
      - {center: [17.114, 25.443], radius: 3.0}
      - {center: [20.084, 25.021], radius: 3.0}
      - {center: [23.054, 24.599], radius: 3.0}
      - {center: [26.024, 24.177], radius: 3.0}
      - {center: [28.995, 23.755], radius: 3.0}
      - {center: [31.965, 23.333], radius: 3.0}
      - {center: [34.935, 22.91], radius: 3.0}
      - {center: [37.905, 22.488], radius: 3.0}
      - {center: [40.875, 22.066], radius: 3.0}
      - {center: [43.845, 21.644], radius: 3.0}
      - {center: [46.816, 21.222], radius: 3.0}
      - {center: [49.786, 20.8], radius: 3.0}
      - {center: [0.778, 27.764], radius: 3.0}
    oracle: {waypoints: [[19.938, 39.66], [7.625, 29.875], [6.625, 28.625], [6.125, 26.875], [6.125, 25.125], [7.125, 23.125], [15.694, 9.792]], planned_length: 38.9836, driven_length: 37.8995, optimal_time: 12.6332, step_limit: 76, oracle_steps: 39, min_clearance: 1.8093, buffer: 0.5}
    metrics: {closest_obstacle: 2.0132, average_visibility: 6.4701, dispersion: 1.9108, characteristic_dimension: 4.5806, tortuosity: 1.2922, score: 0.4607}
  - name: wall_gap-easy-045
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 123
    start: {position: [31.629, 32.763], heading: -2.433}
    target: {center: [5.306, 8.737], radius: 2.0}
    obstacles:
      - {center: [39.547, 0.342], radius: 3.0}
      - {center: [32.469, 8.097], radius: 3.0}
      - {center: [30.446, 10.313], radius: 3.0}
      - {center: [28.424, 12.529], radius: 3.0}
      - {center: [26.401, 14.745], radius: 3.0}
      - {center: [24.379, 16.961], radius: 3.0}
      - {center: [22.357, 19.176], radius: 3.0}
      - {center: [20.334, 21.392], radius: 3.0}
      - {center: [18.312, 23.608], radius: 3.0}
      - {center: [16.289, 25.824], radius: 3.0}
      - {center: [14.267, 28.04], radius: 3.0}
      - {center: [12.244, 30.255], radius: 3.0}
      - {center: [10.222, 32.471], radius: 3.0}
      - {center: [8.2, 34.687], radius: 3.0}
      - {center: [6.177, 36.903], radius: 3.0}
      - {center: [4.155, 39.119], radius: 3.0}
      - {center: [2.132, 41.334], radius: 3.0}
      - {center: [0.11, 43.55], radius: 3.0}
    oracle: {waypoints: [[31.629, 32.763], [37.625, 8.125], [37.125, 5.875], [36.125, 4.625], [34.625, 3.375], [32.125, 2.875], [5.306, 8.737]], planned_length: 61.217, driven_length: 61.2977, optimal_time: 20.4326, step_limit: 123, oracle_steps: 64, min_clearance: 1.8731, buffer: 0.5}
    metrics: {closest_obstacle: 2.0091, average_visibility: 6.3846, dispersion: 2.0407, characteristic_dimension: 4.511, tortuosity: 1.7177, score: 0.5062}
  - name: wall_gap-easy-046
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [41.076, 38.113], heading: -1.63}
    target: {center: [24.661, 10.98], radius: 2.0}
    obstacles:
      - {center: [42.933, 18.284], radius: 3.0}
      - {center: [45.499, 16.731], radius: 3.0}
      - {center: [48.066, 15.178], radius: 3.0}
      - {center: [33.521, 23.978], radius: 3.0}
      - {center: [30.954, 25.531], radius: 3.0}
      - {center: [28.387, 27.083], radius: 3.0}
      - {center: [25.82, 28.636], radius: 3.0}
      - {center: [23.254, 30.189], radius: 3.0}
      - {center: [20.687, 31.742], radius: 3.0}
      - {center: [18.12, 33.295], radius: 3.0}
      - {center: [15.553, 34.848], radius: 3.0}
      - {center: [12.986, 36.401], radius: 3.0}
      - {center: [10.42, 37.954], radius: 3.0}
      - {center: [7.853, 39.506], radius: 3.0}
      - {center: [5.286, 41.059], radius: 3.0}
      - {center: [2.719, 42.612], radius: 3.0}
      - {center: [0.152, 44.165], radius: 3.0}
    oracle: {waypoints: [[41.076, 38.113], [38.375, 22.125], [37.125, 20.375], [24.661, 10.98]], planned_length: 33.9734, driven_length: 33.2722, optimal_time: 11.0907, step_limit: 67, oracle_steps: 34, min_clearance: 2.1626, buffer: 0.5}
    metrics: {closest_obstacle: 2.0271, average_visibility: 6.5449, dispersion: 1.9708, characteristic_dimension: 5.1086, tortuosity: 1.0713, score: 0.4181}
  - name: wall_gap-easy-047
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 154
    start: {position: [44.71, 7.38], heading: 2.348}
    target: {center: [32.561, 36.864], radius: 2.0}
    obstacles:
      - {center: [3.337, 6.108], radius: 3.0}
      - {center: [0.563, 4.965], radius: 3.0}
      - {center: [13.045, 10.108], radius: 3.0}
      - {center: [15.819, 11.251], radius: 3.0}
      - {center: [18.592, 12.394], radius: 3.0}
      - {center: [21.366, 13.536], radius: 3.0}
      - {center: [24.14, 14.679], radius: 3.0}
      - {center: [26.914, 15.822], radius: 3.0}
      - {center: [29.687, 16.965], radius: 3.0}
      - {center: [32.461, 18.108], radius: 3.0}
      - {center: [35.235, 19.251], radius: 3.0}
      - {center: [38.009, 20.394], radius: 3.0}
      - {center: [40.783, 21.537], radius: 3.0}
      - {center: [43.556, 22.679], radius: 3.0}
      - {center: [46.33, 23.822], radius: 3.0}
      - {center: [49.104, 24.965], radius: 3.0}
    oracle: {waypoints: [[44.71, 7.38], [12.875, 4.875], [10.625, 5.625], [9.375, 6.625], [8.125, 8.375], [7.875, 10.875], [8.875, 13.125], [32.561, 36.864]], planned_length: 76.5657, driven_length: 76.87, optimal_time: 25.6233, step_limit: 154, oracle_steps: 79, min_clearance: 1.9184, buffer: 0.5}
    metrics: {closest_obstacle: 2.0112, average_visibility: 6.5174, dispersion: 2.2532, characteristic_dimension: 4.5042, tortuosity: 2.401, score: 0.5409}
  - name: wall_gap-easy-048
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 76
    start: {position: [27.218, 5.452], heading: 1.512}
    target: {center: [20.844, 37.343], radius: 2.0}
    obstacles:
      - {center: [29.386, 19.756], radius: 3.0}
      - {center: [26.445, 19.168], radius: 3.0}
      - {center: [23.503, 18.58], radius: 3.0}
      - {center: [20.561, 17.992], radius: 3.0}
      - {center: [17.619, 17.404], radius: 3.0}
      - {center: [14.677, 16.816], radius: 3.0}
      - {center: [11.736, 16.228], radius: 3.0}
      - {center: [8.794, 15.64], radius: 3.0}
      - {center: [5.852, 15.052], radius: 3.0}
      - {center: [2.91, 14.464], radius: 3.0}
      - {center: [40.173, 21.912], radius: 3.0}
      - {center: [43.115, 22.5], radius: 3.0}
      - {center: [46.057, 23.088], radius: 3.0}
      - {center: [48.998, 23.676], radius: 3.0}
    oracle: {waypoints: [[27.218, 5.452], [34.375, 18.375], [34.625, 19.875], [33.875, 22.375], [20.844, 37.343]], planned_length: 38.7489, driven_length: 37.826, optimal_time: 12.6087, step_limit: 76, oracle_steps: 39, min_clearance: 1.8547, buffer: 0.5}
    metrics: {closest_obstacle: 2.0339, average_visibility: 6.5308, dispersion: 1.9103, characteristic_dimension: 5.1885, tortuosity: 1.1915, score: 0.4341}
  - name: wall_gap-easy-049
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [20.241, 43.523], heading: -2.219}
    target: {center: [10.813, 10.489], radius: 2.0}
    obstacles:
      - {center: [14.949, 24.159], radius: 3.0}
      - {center: [17.834, 23.335], radius: 3.0}
      - {center: [20.719, 22.512], radius: 3.0}
      - {center: [23.603, 21.689], radius: 3.0}
      - {center: [26.488, 20.865], radius: 3.0}
      - {center: [29.373, 20.042], radius: 3.0}
      - {center: [32.258, 19.219], radius: 3.0}
      - {center: [35.143, 18.395], radius: 3.0}
      - {center: [38.028, 17.572], radius: 3.0}
      - {center: [40.912, 16.749], radius: 3.0}
      - {center: [43.797, 15.925], radius: 3.0}
      - {center: [46.682, 15.102], radius: 3.0}
      - {center: [49.567, 14.279], radius: 3.0}
      - {center: [4.371, 27.178], radius: 3.0}
      - {center: [1.487, 28.001], radius: 3.0}
    oracle: {waypoints: [[20.241, 43.523], [9.875, 25.375], [9.875, 22.875], [10.813, 10.489]], planned_length: 35.8213, driven_length: 34.305, optimal_time: 11.435, step_limit: 69, oracle_steps: 35, min_clearance: 2.0534, buffer: 0.5}
    metrics: {closest_obstacle: 2.0092, average_visibility: 6.5923, dispersion: 1.8897, characteristic_dimension: 5.063, tortuosity: 1.0427, score: 0.4111}
