layouts:
  - name: cup_mover-hard-000
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [16.431, 11.387], heading: 0.712}
    target: {center: [33.373, 36.308], radius: 2.0}
    obstacles:
      - {center: [30.553, 22.826], radius: 1.5}
      - {center: [29.741, 21.632], radius: 1.5}
      - {center: [28.929, 20.437], radius: 1.5}
      - {center: [28.117, 19.243], radius: 1.5}
      - {center: [27.305, 18.048], radius: 1.5}
      - {center: [26.493, 16.854], radius: 1.5}
      - {center: [25.681, 15.659], radius: 1.5}
      - {center: [24.868, 14.465], radius: 1.5}
      - {center: [24.056, 13.27], radius: 1.5}
      - {center: [22.283, 28.448], radius: 1.5}
      - {center: [21.471, 27.254], radius: 1.5}
      - {center: [20.659, 26.059], radius: 1.5}
      - {center: [19.847, 24.865], radius: 1.5}
      - {center: [19.035, 23.67], radius: 1.5}
      - {center: [18.223, 22.476], radius: 1.5}
      - {center: [17.411, 21.281], radius: 1.5}
      - {center: [16.598, 20.087], radius: 1.5}
      - {center: [15.786, 18.892], radius: 1.5}
      - {center: [31.365, 24.021], radius: 1.5}
      - {center: [30.184, 24.824], radius: 1.5}
      - {center: [29.002, 25.627], radius: 1.5}
      - {center: [27.821, 26.43], radius: 1.5}
      - {center: [26.639, 27.234], radius: 1.5}
      - {center: [25.458, 28.037], radius: 1.5}
      - {center: [24.277, 28.84], radius: 1.5}
      - {center: [23.095, 29.643], radius: 1.5}
      - {center: [24.406, 9.405], radius: 2.5, velocity: [-0.579, 0.394]}
    oracle: {waypoints: [[16.431, 11.387], [11.125, 17.0], [10.875, 19.875], [12.5, 23.0], [19.125, 32.75], [24.375, 36.375], [33.373, 36.308]], planned_length: 41.298, driven_length: 40.25, optimal_time: 13.4167, step_limit: 81, oracle_steps: 48, min_clearance: 3.3595, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1875, average_visibility: 6.5857, dispersion: 1.9641, characteristic_dimension: 10.1906, tortuosity: 1.3705, score: 0.3229}
  - name: cup_mover-hard-001
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [20.89, 9.614], heading: 0.946}
    target: {center: [28.701, 41.92], radius: 2.0}
    obstacles:
      - {center: [29.675, 28.244], radius: 1.5}
      - {center: [29.335, 26.84], radius: 1.5}
      - {center: [28.996, 25.436], radius: 1.5}
      - {center: [28.656, 24.032], radius: 1.5}
      - {center: [28.317, 22.628], radius: 1.5}
      - {center: [27.977, 21.224], radius: 1.5}
      - {center: [27.638, 19.82], radius: 1.5}
      - {center: [27.298, 18.416], radius: 1.5}
      - {center: [26.959, 17.012], radius: 1.5}
      - {center: [19.955, 30.594], radius: 1.5}
      - {center: [19.615, 29.19], radius: 1.5}
      - {center: [19.276, 27.786], radius: 1.5}
      - {center: [18.936, 26.382], radius: 1.5}
      - {center: [18.597, 24.978], radius: 1.5}
      - {center: [18.257, 23.574], radius: 1.5}
      - {center: [17.918, 22.17], radius: 1.5}
      - {center: [17.578, 20.766], radius: 1.5}
      - {center: [17.239, 19.362], radius: 1.5}
      - {center: [30.014, 29.648], radius: 1.5}
      - {center: [28.626, 29.983], radius: 1.5}
      - {center: [27.237, 30.319], radius: 1.5}
      - {center: [25.848, 30.655], radius: 1.5}
      - {center: [24.46, 30.991], radius: 1.5}
      - {center: [23.071, 31.326], radius: 1.5}
      - {center: [21.683, 31.662], radius: 1.5}
      - {center: [20.294, 31.998], radius: 1.5}
      - {center: [13.201, 17.252], radius: 2.5, velocity: [0.68, -0.165]}
    oracle: {waypoints: [[20.89, 9.614], [30.0, 13.0], [31.375, 14.625], [35.0, 29.25], [34.625, 31.625], [28.701, 41.92]], planned_length: 41.1973, driven_length: 40.2898, optimal_time: 13.4299, step_limit: 81, oracle_steps: 44, min_clearance: 3.1417, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3202, average_visibility: 6.5827, dispersion: 1.6627, characteristic_dimension: 10.3257, tortuosity: 1.2395, score: 0.2928}
  - name: cup_mover-hard-002
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [38.001, 21.32], heading: 3.035}
    target: {center: [6.752, 21.731], radius: 2.0}
    obstacles:
      - {center: [21.524, 25.229], radius: 1.5}
      - {center: [22.969, 25.21], radius: 1.5}
      - {center: [24.413, 25.191], radius: 1.5}
      - {center: [25.857, 25.172], radius: 1.5}
      - {center: [27.302, 25.153], radius: 1.5}
      - {center: [28.746, 25.134], radius: 1.5}
      - {center: [30.19, 25.115], radius: 1.5}
      - {center: [31.634, 25.096], radius: 1.5}
      - {center: [33.079, 25.077], radius: 1.5}
      - {center: [21.392, 15.23], radius: 1.5}
      - {center: [22.837, 15.211], radius: 1.5}
      - {center: [24.281, 15.192], radius: 1.5}
      - {center: [25.725, 15.173], radius: 1.5}
      - {center: [27.17, 15.154], radius: 1.5}
      - {center: [28.614, 15.135], radius: 1.5}
      - {center: [30.058, 15.116], radius: 1.5}
      - {center: [31.503, 15.097], radius: 1.5}
      - {center: [32.947, 15.078], radius: 1.5}
      - {center: [20.08, 25.248], radius: 1.5}
      - {center: [20.061, 23.82], radius: 1.5}
      - {center: [20.042, 22.391], radius: 1.5}
      - {center: [20.023, 20.963], radius: 1.5}
      - {center: [20.005, 19.534], radius: 1.5}
      - {center: [19.986, 18.106], radius: 1.5}
      - {center: [19.967, 16.677], radius: 1.5}
      - {center: [19.948, 15.249], radius: 1.5}
      - {center: [35.941, 14.602], radius: 2.5, velocity: [0.009, 0.7]}
    oracle: {waypoints: [[38.001, 21.32], [37.625, 27.25], [36.25, 29.0], [34.0, 30.0], [18.875, 30.125], [6.752, 21.731]], planned_length: 40.5006, driven_length: 39.6613, optimal_time: 13.2204, step_limit: 80, oracle_steps: 47, min_clearance: 2.9497, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1752, average_visibility: 6.5272, dispersion: 2.0732, characteristic_dimension: 10.1853, tortuosity: 1.2959, score: 0.3195}
  - name: cup_mover-hard-003
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 101
    start: {position: [15.678, 37.155], heading: -0.434}
    target: {center: [34.543, 12.958], radius: 2.0}
    obstacles:
      - {center: [22.148, 20.305], radius: 1.5}
      - {center: [21.26, 21.445], radius: 1.5}
      - {center: [20.372, 22.584], radius: 1.5}
      - {center: [19.483, 23.723], radius: 1.5}
      - {center: [18.595, 24.862], radius: 1.5}
      - {center: [17.707, 26.001], radius: 1.5}
      - {center: [16.819, 27.14], radius: 1.5}
      - {center: [15.931, 28.279], radius: 1.5}
      - {center: [15.043, 29.419], radius: 1.5}
      - {center: [30.034, 26.454], radius: 1.5}
      - {center: [29.146, 27.593], radius: 1.5}
      - {center: [28.258, 28.732], radius: 1.5}
      - {center: [27.37, 29.871], radius: 1.5}
      - {center: [26.482, 31.011], radius: 1.5}
      - {center: [25.594, 32.15], radius: 1.5}
      - {center: [24.705, 33.289], radius: 1.5}
      - {center: [23.817, 34.428], radius: 1.5}
      - {center: [22.929, 35.567], radius: 1.5}
      - {center: [23.036, 19.166], radius: 1.5}
      - {center: [24.163, 20.045], radius: 1.5}
      - {center: [25.289, 20.923], radius: 1.5}
      - {center: [26.416, 21.801], radius: 1.5}
      - {center: [27.543, 22.68], radius: 1.5}
      - {center: [28.669, 23.558], radius: 1.5}
      - {center: [29.796, 24.437], radius: 1.5}
      - {center: [30.922, 25.315], radius: 1.5}
      - {center: [22.81, 39.279], radius: 2.5, velocity: [-0.552, -0.43]}
    oracle: {waypoints: [[15.678, 37.155], [15.125, 39.625], [16.125, 41.5], [17.75, 43.0], [20.625, 44.875], [23.625, 45.25], [26.0, 44.375], [34.625, 33.875], [35.875, 24.625], [34.543, 12.958]], planned_length: 50.5195, driven_length: 50.0989, optimal_time: 16.6996, step_limit: 101, oracle_steps: 61, min_clearance: 2.7169, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.0306, average_visibility: 6.7888, dispersion: 1.8824, characteristic_dimension: 10.119, tortuosity: 1.6466, score: 0.3465}
  - name: cup_mover-hard-004
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [9.506, 16.529], heading: -0.167}
    target: {center: [40.853, 19.405], radius: 2.0}
    obstacles:
      - {center: [27.511, 11.704], radius: 1.5}
      - {center: [26.073, 11.572], radius: 1.5}
      - {center: [24.634, 11.44], radius: 1.5}
      - {center: [23.196, 11.308], radius: 1.5}
      - {center: [21.757, 11.176], radius: 1.5}
      - {center: [20.319, 11.044], radius: 1.5}
      - {center: [18.881, 10.912], radius: 1.5}
      - {center: [17.442, 10.78], radius: 1.5}
      - {center: [16.004, 10.648], radius: 1.5}
      - {center: [26.597, 21.662], radius: 1.5}
      - {center: [25.159, 21.53], radius: 1.5}
      - {center: [23.721, 21.398], radius: 1.5}
      - {center: [22.282, 21.266], radius: 1.5}
      - {center: [20.844, 21.134], radius: 1.5}
      - {center: [19.405, 21.002], radius: 1.5}
      - {center: [17.967, 20.87], radius: 1.5}
      - {center: [16.529, 20.738], radius: 1.5}
      - {center: [15.09, 20.606], radius: 1.5}
      - {center: [28.949, 11.836], radius: 1.5}
      - {center: [28.819, 13.258], radius: 1.5}
      - {center: [28.688, 14.681], radius: 1.5}
      - {center: [28.558, 16.104], radius: 1.5}
      - {center: [28.427, 17.526], radius: 1.5}
      - {center: [28.297, 18.949], radius: 1.5}
      - {center: [28.166, 20.371], radius: 1.5}
      - {center: [28.036, 21.794], radius: 1.5}
      - {center: [13.314, 7.131], radius: 2.5, velocity: [-0.064, 0.697]}
    oracle: {waypoints: [[9.506, 16.529], [11.0, 23.5], [12.25, 24.75], [14.0, 25.5], [28.75, 26.75], [30.75, 26.0], [40.853, 19.405]], planned_length: 39.8049, driven_length: 39.3189, optimal_time: 13.1063, step_limit: 79, oracle_steps: 46, min_clearance: 3.1435, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1061, average_visibility: 6.5612, dispersion: 1.7516, characteristic_dimension: 10.1576, tortuosity: 1.2645, score: 0.3096}
  - name: cup_mover-hard-005
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [35.059, 11.998], heading: 2.384}
    target: {center: [14.268, 37.826], radius: 2.0}
    obstacles:
      - {center: [27.186, 28.892], radius: 1.5}
      - {center: [28.091, 27.767], radius: 1.5}
      - {center: [28.997, 26.642], radius: 1.5}
      - {center: [29.903, 25.517], radius: 1.5}
      - {center: [30.809, 24.392], radius: 1.5}
      - {center: [31.714, 23.266], radius: 1.5}
      - {center: [32.62, 22.141], radius: 1.5}
      - {center: [33.526, 21.016], radius: 1.5}
      - {center: [34.432, 19.891], radius: 1.5}
      - {center: [19.396, 22.622], radius: 1.5}
      - {center: [20.302, 21.497], radius: 1.5}
      - {center: [21.207, 20.371], radius: 1.5}
      - {center: [22.113, 19.246], radius: 1.5}
      - {center: [23.019, 18.121], radius: 1.5}
      - {center: [23.925, 16.996], radius: 1.5}
      - {center: [24.83, 15.871], radius: 1.5}
      - {center: [25.736, 14.746], radius: 1.5}
      - {center: [26.642, 13.62], radius: 1.5}
      - {center: [26.28, 30.018], radius: 1.5}
      - {center: [25.167, 29.122], radius: 1.5}
      - {center: [24.054, 28.226], radius: 1.5}
      - {center: [22.941, 27.33], radius: 1.5}
      - {center: [21.829, 26.434], radius: 1.5}
      - {center: [20.716, 25.539], radius: 1.5}
      - {center: [19.603, 24.643], radius: 1.5}
      - {center: [18.49, 23.747], radius: 1.5}
      - {center: [27.012, 10.067], radius: 2.5, velocity: [0.545, 0.439]}
    oracle: {waypoints: [[35.059, 11.998], [39.25, 18.5], [39.375, 20.75], [38.625, 22.625], [29.75, 33.625], [22.875, 37.875], [14.268, 37.826]], planned_length: 42.8321, driven_length: 41.9108, optimal_time: 13.9703, step_limit: 84, oracle_steps: 48, min_clearance: 3.1974, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3037, average_visibility: 6.6089, dispersion: 1.8266, characteristic_dimension: 10.3594, tortuosity: 1.2918, score: 0.3026}
  - name: cup_mover-hard-006
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [28.361, 39.435], heading: -1.344}
    target: {center: [21.339, 9.818], radius: 2.0}
    obstacles:
      - {center: [18.694, 23.676], radius: 1.5}
      - {center: [19.027, 25.082], radius: 1.5}
      - {center: [19.36, 26.487], radius: 1.5}
      - {center: [19.693, 27.893], radius: 1.5}
      - {center: [20.027, 29.298], radius: 1.5}
      - {center: [20.36, 30.704], radius: 1.5}
      - {center: [20.693, 32.109], radius: 1.5}
      - {center: [21.026, 33.514], radius: 1.5}
      - {center: [21.36, 34.92], radius: 1.5}
      - {center: [28.424, 21.369], radius: 1.5}
      - {center: [28.757, 22.775], radius: 1.5}
      - {center: [29.091, 24.18], radius: 1.5}
      - {center: [29.424, 25.586], radius: 1.5}
      - {center: [29.757, 26.991], radius: 1.5}
      - {center: [30.09, 28.397], radius: 1.5}
      - {center: [30.423, 29.802], radius: 1.5}
      - {center: [30.757, 31.208], radius: 1.5}
      - {center: [31.09, 32.613], radius: 1.5}
      - {center: [18.361, 22.271], radius: 1.5}
      - {center: [19.751, 21.941], radius: 1.5}
      - {center: [21.141, 21.611], radius: 1.5}
      - {center: [22.531, 21.282], radius: 1.5}
      - {center: [23.921, 20.952], radius: 1.5}
      - {center: [25.311, 20.623], radius: 1.5}
      - {center: [26.701, 20.293], radius: 1.5}
      - {center: [28.091, 19.964], radius: 1.5}
      - {center: [19.674, 38.403], radius: 2.5, velocity: [0.681, -0.161]}
    oracle: {waypoints: [[28.361, 39.435], [35.0, 35.75], [36.0, 33.625], [35.875, 31.125], [32.625, 17.75], [25.125, 11.125], [21.339, 9.818]], planned_length: 40.2213, driven_length: 39.2347, optimal_time: 13.0782, step_limit: 79, oracle_steps: 45, min_clearance: 3.2369, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1406, average_visibility: 6.5607, dispersion: 1.8765, characteristic_dimension: 10.1637, tortuosity: 1.3214, score: 0.3182}
  - name: cup_mover-hard-007
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [20.901, 7.719], heading: 1.471}
    target: {center: [28.721, 39.007], radius: 2.0}
    obstacles:
      - {center: [30.126, 25.387], radius: 1.5}
      - {center: [29.776, 23.986], radius: 1.5}
      - {center: [29.426, 22.585], radius: 1.5}
      - {center: [29.075, 21.183], radius: 1.5}
      - {center: [28.725, 19.782], radius: 1.5}
      - {center: [28.375, 18.381], radius: 1.5}
      - {center: [28.025, 16.979], radius: 1.5}
      - {center: [27.674, 15.578], radius: 1.5}
      - {center: [27.324, 14.177], radius: 1.5}
      - {center: [20.425, 27.812], radius: 1.5}
      - {center: [20.074, 26.411], radius: 1.5}
      - {center: [19.724, 25.01], radius: 1.5}
      - {center: [19.374, 23.608], radius: 1.5}
      - {center: [19.024, 22.207], radius: 1.5}
      - {center: [18.673, 20.806], radius: 1.5}
      - {center: [18.323, 19.404], radius: 1.5}
      - {center: [17.973, 18.003], radius: 1.5}
      - {center: [17.623, 16.602], radius: 1.5}
      - {center: [30.476, 26.789], radius: 1.5}
      - {center: [29.09, 27.135], radius: 1.5}
      - {center: [27.705, 27.482], radius: 1.5}
      - {center: [26.319, 27.828], radius: 1.5}
      - {center: [24.933, 28.174], radius: 1.5}
      - {center: [23.547, 28.521], radius: 1.5}
      - {center: [22.161, 28.867], radius: 1.5}
      - {center: [20.775, 29.214], radius: 1.5}
      - {center: [30.861, 10.2], radius: 2.5, velocity: [-0.679, 0.17]}
    oracle: {waypoints: [[20.901, 7.719], [29.875, 9.875], [31.25, 11.0], [32.375, 13.75], [35.5, 26.875], [34.875, 29.25], [28.721, 39.007]], planned_length: 41.4605, driven_length: 40.4948, optimal_time: 13.4983, step_limit: 81, oracle_steps: 71, min_clearance: 1.8245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2824, average_visibility: 6.5263, dispersion: 2.0599, characteristic_dimension: 9.3142, tortuosity: 1.2856, score: 0.3662}
  - name: cup_mover-hard-008
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 96
    start: {position: [10.643, 33.532], heading: -0.19}
    target: {center: [40.399, 20.986], radius: 2.0}
    obstacles:
      - {center: [25.252, 20.732], radius: 1.5}
      - {center: [23.921, 21.293], radius: 1.5}
      - {center: [22.59, 21.854], radius: 1.5}
      - {center: [21.259, 22.415], radius: 1.5}
      - {center: [19.928, 22.976], radius: 1.5}
      - {center: [18.597, 23.538], radius: 1.5}
      - {center: [17.266, 24.099], radius: 1.5}
      - {center: [15.935, 24.66], radius: 1.5}
      - {center: [14.604, 25.221], radius: 1.5}
      - {center: [29.137, 29.946], radius: 1.5}
      - {center: [27.806, 30.508], radius: 1.5}
      - {center: [26.475, 31.069], radius: 1.5}
      - {center: [25.144, 31.63], radius: 1.5}
      - {center: [23.813, 32.191], radius: 1.5}
      - {center: [22.482, 32.752], radius: 1.5}
      - {center: [21.151, 33.313], radius: 1.5}
      - {center: [19.82, 33.874], radius: 1.5}
      - {center: [18.489, 34.436], radius: 1.5}
      - {center: [26.583, 20.171], radius: 1.5}
      - {center: [27.138, 21.487], radius: 1.5}
      - {center: [27.693, 22.803], radius: 1.5}
      - {center: [28.248, 24.12], radius: 1.5}
      - {center: [28.803, 25.436], radius: 1.5}
      - {center: [29.358, 26.752], radius: 1.5}
      - {center: [29.913, 28.069], radius: 1.5}
      - {center: [30.468, 29.385], radius: 1.5}
      - {center: [17.502, 39.817], radius: 2.5, velocity: [-0.272, -0.645]}
    oracle: {waypoints: [[10.643, 33.532], [7.375, 31.25], [6.25, 28.25], [6.375, 25.5], [7.75, 23.0], [12.625, 20.625], [25.625, 15.25], [28.0, 15.375], [40.399, 20.986]], planned_length: 48.2738, driven_length: 47.7637, optimal_time: 15.9212, step_limit: 96, oracle_steps: 58, min_clearance: 3.3137, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3647, average_visibility: 6.6666, dispersion: 1.7128, characteristic_dimension: 10.3686, tortuosity: 1.4949, score: 0.3168}
  - name: cup_mover-hard-009
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [39.568, 20.103], heading: 2.764}
    target: {center: [5.786, 18.052], radius: 2.0}
    obstacles:
      - {center: [19.567, 24.304], radius: 1.5}
      - {center: [21.009, 24.392], radius: 1.5}
      - {center: [22.45, 24.479], radius: 1.5}
      - {center: [23.892, 24.567], radius: 1.5}
      - {center: [25.334, 24.654], radius: 1.5}
      - {center: [26.776, 24.742], radius: 1.5}
      - {center: [28.217, 24.829], radius: 1.5}
      - {center: [29.659, 24.917], radius: 1.5}
      - {center: [31.101, 25.004], radius: 1.5}
      - {center: [20.173, 14.322], radius: 1.5}
      - {center: [21.614, 14.41], radius: 1.5}
      - {center: [23.056, 14.498], radius: 1.5}
      - {center: [24.498, 14.585], radius: 1.5}
      - {center: [25.94, 14.673], radius: 1.5}
      - {center: [27.382, 14.76], radius: 1.5}
      - {center: [28.823, 14.848], radius: 1.5}
      - {center: [30.265, 14.935], radius: 1.5}
      - {center: [31.707, 15.023], radius: 1.5}
      - {center: [18.125, 24.217], radius: 1.5}
      - {center: [18.212, 22.791], radius: 1.5}
      - {center: [18.298, 21.365], radius: 1.5}
      - {center: [18.385, 19.939], radius: 1.5}
      - {center: [18.471, 18.513], radius: 1.5}
      - {center: [18.558, 17.087], radius: 1.5}
      - {center: [18.644, 15.661], radius: 1.5}
      - {center: [18.731, 14.235], radius: 1.5}
      - {center: [34.797, 13.626], radius: 2.5, velocity: [-0.042, 0.699]}
    oracle: {waypoints: [[39.568, 20.103], [35.375, 11.625], [33.25, 10.25], [24.125, 9.5], [17.5, 9.375], [15.875, 10.125], [5.786, 18.052]], planned_length: 42.3916, driven_length: 41.0604, optimal_time: 13.6868, step_limit: 83, oracle_steps: 60, min_clearance: 2.0337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0331, average_visibility: 6.5005, dispersion: 2.0468, characteristic_dimension: 9.0384, tortuosity: 1.2526, score: 0.3766}
  - name: cup_mover-hard-010
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [41.028, 28.049], heading: 2.894}
    target: {center: [7.458, 24.105], radius: 2.0}
    obstacles:
      - {center: [21.683, 31.893], radius: 1.5}
      - {center: [23.117, 32.062], radius: 1.5}
      - {center: [24.552, 32.23], radius: 1.5}
      - {center: [25.986, 32.399], radius: 1.5}
      - {center: [27.421, 32.567], radius: 1.5}
      - {center: [28.855, 32.736], radius: 1.5}
      - {center: [30.29, 32.904], radius: 1.5}
      - {center: [31.725, 33.073], radius: 1.5}
      - {center: [33.159, 33.241], radius: 1.5}
      - {center: [22.85, 21.961], radius: 1.5}
      - {center: [24.284, 22.13], radius: 1.5}
      - {center: [25.719, 22.298], radius: 1.5}
      - {center: [27.153, 22.467], radius: 1.5}
      - {center: [28.588, 22.636], radius: 1.5}
      - {center: [30.022, 22.804], radius: 1.5}
      - {center: [31.457, 22.973], radius: 1.5}
      - {center: [32.892, 23.141], radius: 1.5}
      - {center: [34.326, 23.31], radius: 1.5}
      - {center: [20.248, 31.724], radius: 1.5}
      - {center: [20.415, 30.306], radius: 1.5}
      - {center: [20.581, 28.887], radius: 1.5}
      - {center: [20.748, 27.468], radius: 1.5}
      - {center: [20.915, 26.049], radius: 1.5}
      - {center: [21.082, 24.63], radius: 1.5}
      - {center: [21.248, 23.212], radius: 1.5}
      - {center: [21.415, 21.793], radius: 1.5}
      - {center: [37.69, 20.388], radius: 2.5, velocity: [-0.082, 0.695]}
    oracle: {waypoints: [[41.028, 28.049], [38.375, 20.375], [36.875, 19.0], [34.0, 18.25], [20.5, 16.875], [7.458, 24.105]], planned_length: 41.6075, driven_length: 40.1333, optimal_time: 13.3778, step_limit: 81, oracle_steps: 68, min_clearance: 1.7127, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9591, average_visibility: 6.5173, dispersion: 1.9167, characteristic_dimension: 8.9636, tortuosity: 1.231, score: 0.3741}
  - name: cup_mover-hard-011
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [11.848, 14.889], heading: 1.016}
    target: {center: [38.744, 29.436], radius: 2.0}
    obstacles:
      - {center: [29.914, 20.227], radius: 1.5}
      - {center: [28.644, 19.54], radius: 1.5}
      - {center: [27.373, 18.852], radius: 1.5}
      - {center: [26.103, 18.165], radius: 1.5}
      - {center: [24.832, 17.478], radius: 1.5}
      - {center: [23.562, 16.791], radius: 1.5}
      - {center: [22.291, 16.104], radius: 1.5}
      - {center: [21.021, 15.416], radius: 1.5}
      - {center: [19.75, 14.729], radius: 1.5}
      - {center: [25.157, 29.023], radius: 1.5}
      - {center: [23.886, 28.335], radius: 1.5}
      - {center: [22.616, 27.648], radius: 1.5}
      - {center: [21.345, 26.961], radius: 1.5}
      - {center: [20.075, 26.274], radius: 1.5}
      - {center: [18.804, 25.587], radius: 1.5}
      - {center: [17.534, 24.899], radius: 1.5}
      - {center: [16.263, 24.212], radius: 1.5}
      - {center: [14.993, 23.525], radius: 1.5}
      - {center: [31.185, 20.914], radius: 1.5}
      - {center: [30.505, 22.17], radius: 1.5}
      - {center: [29.826, 23.427], radius: 1.5}
      - {center: [29.146, 24.684], radius: 1.5}
      - {center: [28.466, 25.94], radius: 1.5}
      - {center: [27.787, 27.197], radius: 1.5}
      - {center: [27.107, 28.453], radius: 1.5}
      - {center: [26.427, 29.71], radius: 1.5}
      - {center: [12.181, 22.418], radius: 2.5, velocity: [0.333, -0.616]}
    oracle: {waypoints: [[11.848, 14.889], [18.125, 10.0], [20.25, 9.75], [22.25, 10.375], [34.0, 16.75], [38.625, 23.125], [38.744, 29.436]], planned_length: 39.7475, driven_length: 39.4221, optimal_time: 13.1407, step_limit: 79, oracle_steps: 47, min_clearance: 3.2704, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2238, average_visibility: 6.5523, dispersion: 2.175, characteristic_dimension: 10.2558, tortuosity: 1.2999, score: 0.3187}
  - name: cup_mover-hard-012
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 99
    start: {position: [37.845, 36.059], heading: -2.092}
    target: {center: [12.323, 16.143], radius: 2.0}
    obstacles:
      - {center: [20.096, 30.079], radius: 1.5}
      - {center: [21.234, 30.968], radius: 1.5}
      - {center: [22.373, 31.857], radius: 1.5}
      - {center: [23.512, 32.745], radius: 1.5}
      - {center: [24.651, 33.634], radius: 1.5}
      - {center: [25.789, 34.522], radius: 1.5}
      - {center: [26.928, 35.411], radius: 1.5}
      - {center: [28.067, 36.3], radius: 1.5}
      - {center: [29.206, 37.188], radius: 1.5}
      - {center: [26.248, 22.196], radius: 1.5}
      - {center: [27.386, 23.084], radius: 1.5}
      - {center: [28.525, 23.973], radius: 1.5}
      - {center: [29.664, 24.861], radius: 1.5}
      - {center: [30.803, 25.75], radius: 1.5}
      - {center: [31.941, 26.639], radius: 1.5}
      - {center: [33.08, 27.527], radius: 1.5}
      - {center: [34.219, 28.416], radius: 1.5}
      - {center: [35.358, 29.304], radius: 1.5}
      - {center: [18.957, 29.191], radius: 1.5}
      - {center: [19.836, 28.064], radius: 1.5}
      - {center: [20.715, 26.938], radius: 1.5}
      - {center: [21.593, 25.812], radius: 1.5}
      - {center: [22.472, 24.686], radius: 1.5}
      - {center: [23.351, 23.559], radius: 1.5}
      - {center: [24.23, 22.433], radius: 1.5}
      - {center: [25.109, 21.307], radius: 1.5}
      - {center: [40.724, 27.304], radius: 2.5, velocity: [-0.431, 0.552]}
    oracle: {waypoints: [[37.845, 36.059], [38.0, 40.0], [36.75, 42.125], [35.25, 43.375], [31.75, 44.125], [29.25, 43.375], [15.0, 32.25], [12.375, 25.625], [12.323, 16.143]], planned_length: 49.2382, driven_length: 49.0601, optimal_time: 16.3534, step_limit: 99, oracle_steps: 60, min_clearance: 3.089, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3056, average_visibility: 6.6678, dispersion: 1.7172, characteristic_dimension: 10.3062, tortuosity: 1.521, score: 0.3224}
  - name: cup_mover-hard-013
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [18.236, 7.639], heading: 1.881}
    target: {center: [23.509, 39.925], radius: 2.0}
    obstacles:
      - {center: [25.929, 26.512], radius: 1.5}
      - {center: [25.696, 25.086], radius: 1.5}
      - {center: [25.463, 23.661], radius: 1.5}
      - {center: [25.23, 22.235], radius: 1.5}
      - {center: [24.997, 20.809], radius: 1.5}
      - {center: [24.764, 19.384], radius: 1.5}
      - {center: [24.532, 17.958], radius: 1.5}
      - {center: [24.299, 16.533], radius: 1.5}
      - {center: [24.066, 15.107], radius: 1.5}
      - {center: [16.059, 28.124], radius: 1.5}
      - {center: [15.827, 26.698], radius: 1.5}
      - {center: [15.594, 25.272], radius: 1.5}
      - {center: [15.361, 23.847], radius: 1.5}
      - {center: [15.128, 22.421], radius: 1.5}
      - {center: [14.895, 20.996], radius: 1.5}
      - {center: [14.662, 19.57], radius: 1.5}
      - {center: [14.43, 18.145], radius: 1.5}
      - {center: [14.197, 16.719], radius: 1.5}
      - {center: [26.161, 27.937], radius: 1.5}
      - {center: [24.752, 28.167], radius: 1.5}
      - {center: [23.342, 28.398], radius: 1.5}
      - {center: [21.932, 28.628], radius: 1.5}
      - {center: [20.522, 28.858], radius: 1.5}
      - {center: [19.112, 29.089], radius: 1.5}
      - {center: [17.702, 29.319], radius: 1.5}
      - {center: [16.292, 29.549], radius: 1.5}
      - {center: [12.439, 13.966], radius: 2.5, velocity: [0.691, -0.113]}
    oracle: {waypoints: [[18.236, 7.639], [27.25, 11.25], [28.625, 13.0], [31.125, 28.625], [30.5, 30.5], [23.509, 39.925]], planned_length: 41.4709, driven_length: 40.9449, optimal_time: 13.6483, step_limit: 82, oracle_steps: 47, min_clearance: 3.0368, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2647, average_visibility: 6.5523, dispersion: 2.0599, characteristic_dimension: 10.2647, tortuosity: 1.2677, score: 0.3103}
  - name: cup_mover-hard-014
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [19.521, 39.297], heading: -0.647}
    target: {center: [32.96, 10.673], radius: 2.0}
    obstacles:
      - {center: [21.017, 20.846], radius: 1.5}
      - {center: [20.403, 22.153], radius: 1.5}
      - {center: [19.789, 23.461], radius: 1.5}
      - {center: [19.175, 24.768], radius: 1.5}
      - {center: [18.562, 26.076], radius: 1.5}
      - {center: [17.948, 27.383], radius: 1.5}
      - {center: [17.334, 28.691], radius: 1.5}
      - {center: [16.72, 29.998], radius: 1.5}
      - {center: [16.106, 31.306], radius: 1.5}
      - {center: [30.069, 25.096], radius: 1.5}
      - {center: [29.455, 26.403], radius: 1.5}
      - {center: [28.841, 27.711], radius: 1.5}
      - {center: [28.227, 29.018], radius: 1.5}
      - {center: [27.613, 30.326], radius: 1.5}
      - {center: [27.0, 31.633], radius: 1.5}
      - {center: [26.386, 32.941], radius: 1.5}
      - {center: [25.772, 34.248], radius: 1.5}
      - {center: [25.158, 35.556], radius: 1.5}
      - {center: [21.631, 19.538], radius: 1.5}
      - {center: [22.924, 20.145], radius: 1.5}
      - {center: [24.217, 20.752], radius: 1.5}
      - {center: [25.51, 21.36], radius: 1.5}
      - {center: [26.804, 21.967], radius: 1.5}
      - {center: [28.097, 22.574], radius: 1.5}
      - {center: [29.39, 23.181], radius: 1.5}
      - {center: [30.683, 23.788], radius: 1.5}
      - {center: [12.218, 32.794], radius: 2.5, velocity: [0.634, 0.298]}
    oracle: {waypoints: [[19.521, 39.297], [26.5, 40.375], [28.25, 39.5], [32.875, 31.875], [35.75, 23.625], [32.96, 10.673]], planned_length: 39.922, driven_length: 39.3834, optimal_time: 13.1278, step_limit: 79, oracle_steps: 45, min_clearance: 2.9791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0577, average_visibility: 6.5766, dispersion: 1.7267, characteristic_dimension: 10.094, tortuosity: 1.2625, score: 0.3112}
  - name: cup_mover-hard-015
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [21.342, 39.778], heading: -1.789}
    target: {center: [16.715, 8.444], radius: 2.0}
    obstacles:
      - {center: [12.742, 22.103], radius: 1.5}
      - {center: [12.953, 23.532], radius: 1.5}
      - {center: [13.164, 24.961], radius: 1.5}
      - {center: [13.375, 26.39], radius: 1.5}
      - {center: [13.586, 27.819], radius: 1.5}
      - {center: [13.797, 29.248], radius: 1.5}
      - {center: [14.008, 30.677], radius: 1.5}
      - {center: [14.219, 32.106], radius: 1.5}
      - {center: [14.43, 33.535], radius: 1.5}
      - {center: [22.635, 20.642], radius: 1.5}
      - {center: [22.846, 22.071], radius: 1.5}
      - {center: [23.057, 23.5], radius: 1.5}
      - {center: [23.268, 24.929], radius: 1.5}
      - {center: [23.479, 26.358], radius: 1.5}
      - {center: [23.69, 27.787], radius: 1.5}
      - {center: [23.901, 29.216], radius: 1.5}
      - {center: [24.112, 30.645], radius: 1.5}
      - {center: [24.323, 32.074], radius: 1.5}
      - {center: [12.531, 20.674], radius: 1.5}
      - {center: [13.944, 20.466], radius: 1.5}
      - {center: [15.358, 20.257], radius: 1.5}
      - {center: [16.771, 20.048], radius: 1.5}
      - {center: [18.184, 19.84], radius: 1.5}
      - {center: [19.597, 19.631], radius: 1.5}
      - {center: [21.011, 19.422], radius: 1.5}
      - {center: [22.424, 19.214], radius: 1.5}
      - {center: [12.916, 36.791], radius: 2.5, velocity: [0.692, -0.102]}
    oracle: {waypoints: [[21.342, 39.778], [28.25, 35.25], [29.25, 33.0], [29.125, 30.625], [27.125, 17.5], [26.0, 15.625], [16.715, 8.444]], planned_length: 40.3012, driven_length: 39.5657, optimal_time: 13.1886, step_limit: 80, oracle_steps: 45, min_clearance: 3.2126, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.309, average_visibility: 6.5688, dispersion: 1.9509, characteristic_dimension: 10.3727, tortuosity: 1.2724, score: 0.3041}
  - name: cup_mover-hard-016
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [11.329, 34.394], heading: -0.395}
    target: {center: [37.271, 17.382], radius: 2.0}
    obstacles:
      - {center: [22.604, 20.091], radius: 1.5}
      - {center: [21.396, 20.884], radius: 1.5}
      - {center: [20.189, 21.676], radius: 1.5}
      - {center: [18.981, 22.468], radius: 1.5}
      - {center: [17.773, 23.26], radius: 1.5}
      - {center: [16.565, 24.052], radius: 1.5}
      - {center: [15.357, 24.844], radius: 1.5}
      - {center: [14.149, 25.636], radius: 1.5}
      - {center: [12.941, 26.428], radius: 1.5}
      - {center: [28.088, 28.454], radius: 1.5}
      - {center: [26.88, 29.246], radius: 1.5}
      - {center: [25.672, 30.038], radius: 1.5}
      - {center: [24.465, 30.83], radius: 1.5}
      - {center: [23.257, 31.622], radius: 1.5}
      - {center: [22.049, 32.414], radius: 1.5}
      - {center: [20.841, 33.206], radius: 1.5}
      - {center: [19.633, 33.998], radius: 1.5}
      - {center: [18.425, 34.791], radius: 1.5}
      - {center: [23.812, 19.299], radius: 1.5}
      - {center: [24.596, 20.494], radius: 1.5}
      - {center: [25.379, 21.688], radius: 1.5}
      - {center: [26.162, 22.883], radius: 1.5}
      - {center: [26.946, 24.078], radius: 1.5}
      - {center: [27.729, 25.272], radius: 1.5}
      - {center: [28.513, 26.467], radius: 1.5}
      - {center: [29.296, 27.662], radius: 1.5}
      - {center: [9.176, 26.158], radius: 2.5, velocity: [0.384, 0.585]}
    oracle: {waypoints: [[11.329, 34.394], [15.875, 39.125], [17.75, 39.75], [20.5, 39.375], [32.75, 31.375], [37.375, 22.875], [37.271, 17.382]], planned_length: 41.1147, driven_length: 40.94, optimal_time: 13.6467, step_limit: 82, oracle_steps: 48, min_clearance: 3.2029, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3097, average_visibility: 6.583, dispersion: 1.8434, characteristic_dimension: 10.3271, tortuosity: 1.3253, score: 0.3081}
  - name: cup_mover-hard-017
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 95
    start: {position: [22.892, 7.072], heading: 2.096}
    target: {center: [19.295, 38.619], radius: 2.0}
    obstacles:
      - {center: [26.827, 25.272], radius: 1.5}
      - {center: [26.991, 23.836], radius: 1.5}
      - {center: [27.154, 22.401], radius: 1.5}
      - {center: [27.318, 20.966], radius: 1.5}
      - {center: [27.482, 19.531], radius: 1.5}
      - {center: [27.645, 18.096], radius: 1.5}
      - {center: [27.809, 16.661], radius: 1.5}
      - {center: [27.973, 15.226], radius: 1.5}
      - {center: [28.136, 13.79], radius: 1.5}
      - {center: [16.891, 24.139], radius: 1.5}
      - {center: [17.055, 22.703], radius: 1.5}
      - {center: [17.219, 21.268], radius: 1.5}
      - {center: [17.382, 19.833], radius: 1.5}
      - {center: [17.546, 18.398], radius: 1.5}
      - {center: [17.71, 16.963], radius: 1.5}
      - {center: [17.873, 15.528], radius: 1.5}
      - {center: [18.037, 14.093], radius: 1.5}
      - {center: [18.201, 12.657], radius: 1.5}
      - {center: [26.663, 26.707], radius: 1.5}
      - {center: [25.244, 26.545], radius: 1.5}
      - {center: [23.825, 26.383], radius: 1.5}
      - {center: [22.405, 26.221], radius: 1.5}
      - {center: [20.986, 26.059], radius: 1.5}
      - {center: [19.566, 25.897], radius: 1.5}
      - {center: [18.147, 25.736], radius: 1.5}
      - {center: [16.728, 25.574], radius: 1.5}
      - {center: [13.954, 9.154], radius: 2.5, velocity: [0.695, 0.079]}
    oracle: {waypoints: [[22.892, 7.072], [26.875, 4.75], [30.125, 5.25], [32.875, 7.75], [33.625, 10.125], [33.375, 12.5], [31.375, 28.5], [29.625, 30.75], [19.295, 38.619]], planned_length: 48.4546, driven_length: 47.3704, optimal_time: 15.7901, step_limit: 95, oracle_steps: 59, min_clearance: 3.2411, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3218, average_visibility: 6.6363, dispersion: 1.9179, characteristic_dimension: 10.3467, tortuosity: 1.5261, score: 0.3275}
  - name: cup_mover-hard-018
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [39.057, 16.342], heading: 2.283}
    target: {center: [10.86, 33.756], radius: 2.0}
    obstacles:
      - {center: [24.39, 30.402], radius: 1.5}
      - {center: [25.619, 29.643], radius: 1.5}
      - {center: [26.848, 28.884], radius: 1.5}
      - {center: [28.077, 28.125], radius: 1.5}
      - {center: [29.306, 27.366], radius: 1.5}
      - {center: [30.535, 26.607], radius: 1.5}
      - {center: [31.764, 25.848], radius: 1.5}
      - {center: [32.993, 25.089], radius: 1.5}
      - {center: [34.222, 24.33], radius: 1.5}
      - {center: [19.136, 21.894], radius: 1.5}
      - {center: [20.365, 21.135], radius: 1.5}
      - {center: [21.594, 20.376], radius: 1.5}
      - {center: [22.823, 19.617], radius: 1.5}
      - {center: [24.052, 18.858], radius: 1.5}
      - {center: [25.28, 18.099], radius: 1.5}
      - {center: [26.509, 17.34], radius: 1.5}
      - {center: [27.738, 16.581], radius: 1.5}
      - {center: [28.967, 15.822], radius: 1.5}
      - {center: [23.161, 31.161], radius: 1.5}
      - {center: [22.411, 29.946], radius: 1.5}
      - {center: [21.66, 28.73], radius: 1.5}
      - {center: [20.909, 27.515], radius: 1.5}
      - {center: [20.159, 26.299], radius: 1.5}
      - {center: [19.408, 25.084], radius: 1.5}
      - {center: [18.657, 23.868], radius: 1.5}
      - {center: [17.907, 22.653], radius: 1.5}
      - {center: [30.317, 12.298], radius: 2.5, velocity: [0.368, 0.596]}
    oracle: {waypoints: [[39.057, 16.342], [38.875, 26.25], [37.75, 27.875], [28.875, 33.875], [22.5, 36.125], [10.86, 33.756]], planned_length: 41.238, driven_length: 40.79, optimal_time: 13.5967, step_limit: 82, oracle_steps: 45, min_clearance: 3.2414, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.962, average_visibility: 6.5957, dispersion: 1.7229, characteristic_dimension: 9.9667, tortuosity: 1.2443, score: 0.3141}
  - name: cup_mover-hard-019
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [33.906, 38.762], heading: -1.892}
    target: {center: [14.133, 11.238], radius: 2.0}
    obstacles:
      - {center: [17.413, 26.718], radius: 1.5}
      - {center: [18.256, 27.891], radius: 1.5}
      - {center: [19.099, 29.064], radius: 1.5}
      - {center: [19.941, 30.237], radius: 1.5}
      - {center: [20.784, 31.41], radius: 1.5}
      - {center: [21.627, 32.583], radius: 1.5}
      - {center: [22.47, 33.756], radius: 1.5}
      - {center: [23.312, 34.93], radius: 1.5}
      - {center: [24.155, 36.103], radius: 1.5}
      - {center: [25.535, 20.883], radius: 1.5}
      - {center: [26.377, 22.056], radius: 1.5}
      - {center: [27.22, 23.23], radius: 1.5}
      - {center: [28.063, 24.403], radius: 1.5}
      - {center: [28.906, 25.576], radius: 1.5}
      - {center: [29.748, 26.749], radius: 1.5}
      - {center: [30.591, 27.922], radius: 1.5}
      - {center: [31.434, 29.095], radius: 1.5}
      - {center: [32.277, 30.268], radius: 1.5}
      - {center: [16.57, 25.545], radius: 1.5}
      - {center: [17.731, 24.711], radius: 1.5}
      - {center: [18.891, 23.878], radius: 1.5}
      - {center: [20.051, 23.044], radius: 1.5}
      - {center: [21.211, 22.211], radius: 1.5}
      - {center: [22.371, 21.377], radius: 1.5}
      - {center: [23.532, 20.544], radius: 1.5}
      - {center: [24.692, 19.71], radius: 1.5}
      - {center: [23.841, 40.022], radius: 2.5, velocity: [0.569, -0.408]}
    oracle: {waypoints: [[33.906, 38.762], [37.25, 30.875], [36.875, 28.25], [28.25, 16.125], [19.375, 11.125], [14.133, 11.238]], planned_length: 41.5278, driven_length: 41.3677, optimal_time: 13.7892, step_limit: 83, oracle_steps: 46, min_clearance: 3.1815, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3155, average_visibility: 6.6055, dispersion: 1.6071, characteristic_dimension: 10.3155, tortuosity: 1.2254, score: 0.2892}
  - name: cup_mover-hard-020
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 86
    start: {position: [20.338, 9.308], heading: 1.012}
    target: {center: [30.967, 40.241], radius: 2.0}
    obstacles:
      - {center: [31.094, 25.274], radius: 1.5}
      - {center: [30.624, 23.908], radius: 1.5}
      - {center: [30.155, 22.542], radius: 1.5}
      - {center: [29.686, 21.176], radius: 1.5}
      - {center: [29.216, 19.81], radius: 1.5}
      - {center: [28.747, 18.444], radius: 1.5}
      - {center: [28.277, 17.078], radius: 1.5}
      - {center: [27.808, 15.712], radius: 1.5}
      - {center: [27.339, 14.346], radius: 1.5}
      - {center: [21.637, 28.524], radius: 1.5}
      - {center: [21.167, 27.158], radius: 1.5}
      - {center: [20.698, 25.792], radius: 1.5}
      - {center: [20.228, 24.426], radius: 1.5}
      - {center: [19.759, 23.06], radius: 1.5}
      - {center: [19.29, 21.694], radius: 1.5}
      - {center: [18.82, 20.328], radius: 1.5}
      - {center: [18.351, 18.962], radius: 1.5}
      - {center: [17.881, 17.596], radius: 1.5}
      - {center: [31.563, 26.64], radius: 1.5}
      - {center: [30.212, 27.105], radius: 1.5}
      - {center: [28.861, 27.569], radius: 1.5}
      - {center: [27.51, 28.033], radius: 1.5}
      - {center: [26.159, 28.497], radius: 1.5}
      - {center: [24.808, 28.962], radius: 1.5}
      - {center: [23.457, 29.426], radius: 1.5}
      - {center: [22.106, 29.89], radius: 1.5}
      - {center: [13.305, 15.996], radius: 2.5, velocity: [0.662, -0.227]}
    oracle: {waypoints: [[20.338, 9.308], [13.75, 14.75], [13.0, 16.5], [13.125, 19.25], [18.0, 32.75], [27.125, 40.125], [30.967, 40.241]], planned_length: 43.1315, driven_length: 42.6151, optimal_time: 14.205, step_limit: 86, oracle_steps: 75, min_clearance: 1.5167, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7644, average_visibility: 6.5429, dispersion: 1.8506, characteristic_dimension: 8.7651, tortuosity: 1.3187, score: 0.3932}
  - name: cup_mover-hard-021
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 99
    start: {position: [6.995, 26.903], heading: -0.05}
    target: {center: [39.745, 23.058], radius: 2.0}
    obstacles:
      - {center: [24.665, 19.535], radius: 1.5}
      - {center: [23.23, 19.703], radius: 1.5}
      - {center: [21.795, 19.872], radius: 1.5}
      - {center: [20.361, 20.04], radius: 1.5}
      - {center: [18.926, 20.209], radius: 1.5}
      - {center: [17.492, 20.377], radius: 1.5}
      - {center: [16.057, 20.545], radius: 1.5}
      - {center: [14.622, 20.714], radius: 1.5}
      - {center: [13.188, 20.882], radius: 1.5}
      - {center: [25.831, 29.467], radius: 1.5}
      - {center: [24.396, 29.635], radius: 1.5}
      - {center: [22.961, 29.804], radius: 1.5}
      - {center: [21.527, 29.972], radius: 1.5}
      - {center: [20.092, 30.14], radius: 1.5}
      - {center: [18.658, 30.309], radius: 1.5}
      - {center: [17.223, 30.477], radius: 1.5}
      - {center: [15.788, 30.646], radius: 1.5}
      - {center: [14.354, 30.814], radius: 1.5}
      - {center: [26.099, 19.367], radius: 1.5}
      - {center: [26.266, 20.785], radius: 1.5}
      - {center: [26.432, 22.204], radius: 1.5}
      - {center: [26.599, 23.623], radius: 1.5}
      - {center: [26.765, 25.042], radius: 1.5}
      - {center: [26.932, 26.461], radius: 1.5}
      - {center: [27.099, 27.879], radius: 1.5}
      - {center: [27.265, 29.298], radius: 1.5}
      - {center: [11.629, 33.335], radius: 2.5, velocity: [-0.082, -0.695]}
    oracle: {waypoints: [[6.995, 26.903], [5.375, 31.625], [6.125, 35.75], [8.0, 38.125], [10.5, 39.25], [13.25, 39.125], [30.0, 33.5], [39.745, 23.058]], planned_length: 49.6572, driven_length: 49.0917, optimal_time: 16.3639, step_limit: 99, oracle_steps: 57, min_clearance: 2.5296, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8904, average_visibility: 6.7402, dispersion: 1.85, characteristic_dimension: 8.8035, tortuosity: 1.5059, score: 0.3648}
  - name: cup_mover-hard-022
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [8.258, 26.333], heading: -0.31}
    target: {center: [40.976, 31.527], radius: 2.0}
    obstacles:
      - {center: [27.592, 23.47], radius: 1.5}
      - {center: [26.165, 23.244], radius: 1.5}
      - {center: [24.739, 23.017], radius: 1.5}
      - {center: [23.312, 22.791], radius: 1.5}
      - {center: [21.886, 22.564], radius: 1.5}
      - {center: [20.459, 22.338], radius: 1.5}
      - {center: [19.032, 22.112], radius: 1.5}
      - {center: [17.606, 21.885], radius: 1.5}
      - {center: [16.179, 21.659], radius: 1.5}
      - {center: [26.024, 33.347], radius: 1.5}
      - {center: [24.598, 33.12], radius: 1.5}
      - {center: [23.171, 32.894], radius: 1.5}
      - {center: [21.745, 32.667], radius: 1.5}
      - {center: [20.318, 32.441], radius: 1.5}
      - {center: [18.891, 32.214], radius: 1.5}
      - {center: [17.465, 31.988], radius: 1.5}
      - {center: [16.038, 31.761], radius: 1.5}
      - {center: [14.612, 31.535], radius: 1.5}
      - {center: [29.019, 23.697], radius: 1.5}
      - {center: [28.795, 25.108], radius: 1.5}
      - {center: [28.571, 26.519], radius: 1.5}
      - {center: [28.347, 27.929], radius: 1.5}
      - {center: [28.123, 29.34], radius: 1.5}
      - {center: [27.899, 30.751], radius: 1.5}
      - {center: [27.675, 32.162], radius: 1.5}
      - {center: [27.451, 33.573], radius: 1.5}
      - {center: [10.96, 35.404], radius: 2.5, velocity: [0.11, -0.691]}
    oracle: {waypoints: [[8.258, 26.333], [10.375, 34.25], [12.625, 36.125], [27.375, 38.625], [29.25, 38.25], [40.976, 31.527]], planned_length: 41.5131, driven_length: 40.4212, optimal_time: 13.4737, step_limit: 81, oracle_steps: 72, min_clearance: 1.5945, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9066, average_visibility: 6.5265, dispersion: 1.9643, characteristic_dimension: 8.9132, tortuosity: 1.2531, score: 0.3807}
  - name: cup_mover-hard-023
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [41.153, 29.892], heading: -2.626}
    target: {center: [8.945, 21.939], radius: 2.0}
    obstacles:
      - {center: [20.991, 31.558], radius: 1.5}
      - {center: [22.393, 31.904], radius: 1.5}
      - {center: [23.796, 32.251], radius: 1.5}
      - {center: [25.198, 32.597], radius: 1.5}
      - {center: [26.6, 32.943], radius: 1.5}
      - {center: [28.003, 33.289], radius: 1.5}
      - {center: [29.405, 33.636], radius: 1.5}
      - {center: [30.807, 33.982], radius: 1.5}
      - {center: [32.21, 34.328], radius: 1.5}
      - {center: [23.388, 21.85], radius: 1.5}
      - {center: [24.79, 22.196], radius: 1.5}
      - {center: [26.193, 22.542], radius: 1.5}
      - {center: [27.595, 22.888], radius: 1.5}
      - {center: [28.997, 23.235], radius: 1.5}
      - {center: [30.4, 23.581], radius: 1.5}
      - {center: [31.802, 23.927], radius: 1.5}
      - {center: [33.204, 24.273], radius: 1.5}
      - {center: [34.607, 24.62], radius: 1.5}
      - {center: [19.589, 31.212], radius: 1.5}
      - {center: [19.931, 29.825], radius: 1.5}
      - {center: [20.274, 28.438], radius: 1.5}
      - {center: [20.616, 27.051], radius: 1.5}
      - {center: [20.958, 25.664], radius: 1.5}
      - {center: [21.301, 24.277], radius: 1.5}
      - {center: [21.643, 22.89], radius: 1.5}
      - {center: [21.986, 21.503], radius: 1.5}
      - {center: [34.665, 36.897], radius: 2.5, velocity: [0.168, -0.68]}
    oracle: {waypoints: [[41.153, 29.892], [38.875, 22.0], [37.25, 20.375], [33.25, 19.125], [21.875, 16.5], [19.5, 17.125], [8.945, 21.939]], planned_length: 40.4338, driven_length: 40.0764, optimal_time: 13.3588, step_limit: 81, oracle_steps: 44, min_clearance: 3.2803, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3284, average_visibility: 6.5822, dispersion: 1.7423, characteristic_dimension: 10.3481, tortuosity: 1.2188, score: 0.2913}
  - name: cup_mover-hard-024
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [15.836, 13.178], heading: 0.505}
    target: {center: [35.686, 36.601], radius: 2.0}
    obstacles:
      - {center: [30.568, 21.744], radius: 1.5}
      - {center: [29.634, 20.642], radius: 1.5}
      - {center: [28.7, 19.54], radius: 1.5}
      - {center: [27.766, 18.438], radius: 1.5}
      - {center: [26.832, 17.336], radius: 1.5}
      - {center: [25.898, 16.234], radius: 1.5}
      - {center: [24.965, 15.132], radius: 1.5}
      - {center: [24.031, 14.03], radius: 1.5}
      - {center: [23.097, 12.928], radius: 1.5}
      - {center: [22.939, 28.209], radius: 1.5}
      - {center: [22.005, 27.107], radius: 1.5}
      - {center: [21.071, 26.005], radius: 1.5}
      - {center: [20.137, 24.903], radius: 1.5}
      - {center: [19.203, 23.801], radius: 1.5}
      - {center: [18.269, 22.699], radius: 1.5}
      - {center: [17.335, 21.597], radius: 1.5}
      - {center: [16.402, 20.495], radius: 1.5}
      - {center: [15.468, 19.393], radius: 1.5}
      - {center: [31.501, 22.846], radius: 1.5}
      - {center: [30.412, 23.77], radius: 1.5}
      - {center: [29.322, 24.693], radius: 1.5}
      - {center: [28.232, 25.617], radius: 1.5}
      - {center: [27.142, 26.54], radius: 1.5}
      - {center: [26.052, 27.464], radius: 1.5}
      - {center: [24.962, 28.388], radius: 1.5}
      - {center: [23.872, 29.311], radius: 1.5}
      - {center: [24.306, 7.971], radius: 2.5, velocity: [-0.534, 0.453]}
    oracle: {waypoints: [[15.836, 13.178], [11.375, 16.5], [10.5, 18.75], [10.875, 21.375], [21.125, 33.5], [35.686, 36.601]], planned_length: 41.3923, driven_length: 41.1334, optimal_time: 13.7111, step_limit: 83, oracle_steps: 50, min_clearance: 3.0346, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1705, average_visibility: 6.5425, dispersion: 1.7844, characteristic_dimension: 10.2241, tortuosity: 1.3482, score: 0.3172}
  - name: cup_mover-hard-025
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [13.554, 37.626], heading: -0.561}
    target: {center: [35.57, 12.708], radius: 2.0}
    obstacles:
      - {center: [22.033, 19.121], radius: 1.5}
      - {center: [21.077, 20.204], radius: 1.5}
      - {center: [20.121, 21.286], radius: 1.5}
      - {center: [19.164, 22.369], radius: 1.5}
      - {center: [18.208, 23.451], radius: 1.5}
      - {center: [17.251, 24.534], radius: 1.5}
      - {center: [16.295, 25.616], radius: 1.5}
      - {center: [15.339, 26.698], radius: 1.5}
      - {center: [14.382, 27.781], radius: 1.5}
      - {center: [29.527, 25.743], radius: 1.5}
      - {center: [28.571, 26.825], radius: 1.5}
      - {center: [27.615, 27.907], radius: 1.5}
      - {center: [26.658, 28.99], radius: 1.5}
      - {center: [25.702, 30.072], radius: 1.5}
      - {center: [24.745, 31.155], radius: 1.5}
      - {center: [23.789, 32.237], radius: 1.5}
      - {center: [22.833, 33.32], radius: 1.5}
      - {center: [21.876, 34.402], radius: 1.5}
      - {center: [22.99, 18.039], radius: 1.5}
      - {center: [24.06, 18.985], radius: 1.5}
      - {center: [25.131, 19.931], radius: 1.5}
      - {center: [26.202, 20.877], radius: 1.5}
      - {center: [27.272, 21.822], radius: 1.5}
      - {center: [28.343, 22.768], radius: 1.5}
      - {center: [29.413, 23.714], radius: 1.5}
      - {center: [30.484, 24.66], radius: 1.5}
      - {center: [24.018, 40.298], radius: 2.5, velocity: [-0.525, -0.463]}
    oracle: {waypoints: [[13.554, 37.626], [22.5, 39.375], [24.75, 38.5], [35.625, 25.375], [35.57, 12.708]], planned_length: 41.2416, driven_length: 39.9951, optimal_time: 13.3317, step_limit: 80, oracle_steps: 73, min_clearance: 1.7896, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.214, average_visibility: 6.4879, dispersion: 1.988, characteristic_dimension: 9.2349, tortuosity: 1.2403, score: 0.3638}
  - name: cup_mover-hard-026
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 105
    start: {position: [13.456, 12.505], heading: 1.235}
    target: {center: [34.259, 36.593], radius: 2.0}
    obstacles:
      - {center: [28.192, 21.596], radius: 1.5}
      - {center: [27.248, 20.503], radius: 1.5}
      - {center: [26.304, 19.41], radius: 1.5}
      - {center: [25.36, 18.317], radius: 1.5}
      - {center: [24.416, 17.224], radius: 1.5}
      - {center: [23.472, 16.13], radius: 1.5}
      - {center: [22.528, 15.037], radius: 1.5}
      - {center: [21.584, 13.944], radius: 1.5}
      - {center: [20.64, 12.851], radius: 1.5}
      - {center: [20.624, 28.132], radius: 1.5}
      - {center: [19.68, 27.039], radius: 1.5}
      - {center: [18.736, 25.946], radius: 1.5}
      - {center: [17.792, 24.853], radius: 1.5}
      - {center: [16.848, 23.76], radius: 1.5}
      - {center: [15.904, 22.666], radius: 1.5}
      - {center: [14.959, 21.573], radius: 1.5}
      - {center: [14.015, 20.48], radius: 1.5}
      - {center: [13.071, 19.387], radius: 1.5}
      - {center: [29.136, 22.69], radius: 1.5}
      - {center: [28.055, 23.623], radius: 1.5}
      - {center: [26.974, 24.557], radius: 1.5}
      - {center: [25.893, 25.491], radius: 1.5}
      - {center: [24.812, 26.425], radius: 1.5}
      - {center: [23.73, 27.358], radius: 1.5}
      - {center: [22.649, 28.292], radius: 1.5}
      - {center: [21.568, 29.226], radius: 1.5}
      - {center: [8.768, 19.139], radius: 2.5, velocity: [0.53, -0.458]}
    oracle: {waypoints: [[13.456, 12.505], [12.25, 11.625], [12.625, 8.75], [13.875, 6.75], [17.5, 3.875], [20.875, 3.375], [23.5, 4.375], [34.375, 18.625], [34.259, 36.593]], planned_length: 53.4923, driven_length: 52.2086, optimal_time: 17.4029, step_limit: 105, oracle_steps: 68, min_clearance: 2.6923, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.5318, average_visibility: 6.7113, dispersion: 1.9721, characteristic_dimension: 9.5432, tortuosity: 1.6807, score: 0.3821}
  - name: cup_mover-hard-027
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 96
    start: {position: [40.225, 19.003], heading: -3.1}
    target: {center: [11.144, 31.045], radius: 2.0}
    obstacles:
      - {center: [26.119, 29.448], radius: 1.5}
      - {center: [27.454, 28.895], radius: 1.5}
      - {center: [28.788, 28.343], radius: 1.5}
      - {center: [30.123, 27.79], radius: 1.5}
      - {center: [31.458, 27.237], radius: 1.5}
      - {center: [32.792, 26.685], radius: 1.5}
      - {center: [34.127, 26.132], radius: 1.5}
      - {center: [35.461, 25.579], radius: 1.5}
      - {center: [36.796, 25.027], radius: 1.5}
      - {center: [22.294, 20.209], radius: 1.5}
      - {center: [23.628, 19.656], radius: 1.5}
      - {center: [24.963, 19.103], radius: 1.5}
      - {center: [26.297, 18.551], radius: 1.5}
      - {center: [27.632, 17.998], radius: 1.5}
      - {center: [28.966, 17.445], radius: 1.5}
      - {center: [30.301, 16.893], radius: 1.5}
      - {center: [31.635, 16.34], radius: 1.5}
      - {center: [32.97, 15.788], radius: 1.5}
      - {center: [24.785, 30.0], radius: 1.5}
      - {center: [24.238, 28.68], radius: 1.5}
      - {center: [23.692, 27.361], radius: 1.5}
      - {center: [23.145, 26.041], radius: 1.5}
      - {center: [22.599, 24.721], radius: 1.5}
      - {center: [22.052, 23.401], radius: 1.5}
      - {center: [21.506, 22.081], radius: 1.5}
      - {center: [20.959, 20.761], radius: 1.5}
      - {center: [41.041, 27.438], radius: 2.5, velocity: [-0.268, -0.647]}
    oracle: {waypoints: [[40.225, 19.003], [41.75, 15.5], [41.125, 13.25], [40.25, 11.5], [39.0, 10.25], [36.375, 9.25], [34.0, 9.5], [18.125, 17.25], [11.125, 25.875], [11.144, 31.045]], planned_length: 49.0211, driven_length: 47.8241, optimal_time: 15.9414, step_limit: 96, oracle_steps: 59, min_clearance: 3.0183, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.8999, average_visibility: 6.6666, dispersion: 1.5354, characteristic_dimension: 9.9045, tortuosity: 1.5574, score: 0.3431}
  - name: cup_mover-hard-028
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 100
    start: {position: [36.793, 34.87], heading: -1.999}
    target: {center: [12.931, 14.2], radius: 2.0}
    obstacles:
      - {center: [21.743, 27.196], radius: 1.5}
      - {center: [22.835, 28.142], radius: 1.5}
      - {center: [23.926, 29.087], radius: 1.5}
      - {center: [25.018, 30.033], radius: 1.5}
      - {center: [26.11, 30.979], radius: 1.5}
      - {center: [27.202, 31.925], radius: 1.5}
      - {center: [28.294, 32.871], radius: 1.5}
      - {center: [29.385, 33.816], radius: 1.5}
      - {center: [30.477, 34.762], radius: 1.5}
      - {center: [28.291, 19.638], radius: 1.5}
      - {center: [29.382, 20.583], radius: 1.5}
      - {center: [30.474, 21.529], radius: 1.5}
      - {center: [31.566, 22.475], radius: 1.5}
      - {center: [32.658, 23.421], radius: 1.5}
      - {center: [33.749, 24.366], radius: 1.5}
      - {center: [34.841, 25.312], radius: 1.5}
      - {center: [35.933, 26.258], radius: 1.5}
      - {center: [37.025, 27.204], radius: 1.5}
      - {center: [20.651, 26.25], radius: 1.5}
      - {center: [21.587, 25.17], radius: 1.5}
      - {center: [22.522, 24.091], radius: 1.5}
      - {center: [23.457, 23.011], radius: 1.5}
      - {center: [24.393, 21.931], radius: 1.5}
      - {center: [25.328, 20.851], radius: 1.5}
      - {center: [26.263, 19.772], radius: 1.5}
      - {center: [27.199, 18.692], radius: 1.5}
      - {center: [29.7, 40.241], radius: 2.5, velocity: [0.458, -0.529]}
    oracle: {waypoints: [[36.793, 34.87], [40.375, 35.625], [42.5, 34.5], [44.125, 32.5], [44.75, 29.375], [43.875, 26.75], [29.125, 14.0], [12.931, 14.2]], planned_length: 50.288, driven_length: 49.6625, optimal_time: 16.5542, step_limit: 100, oracle_steps: 61, min_clearance: 3.0468, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.1679, average_visibility: 6.6329, dispersion: 1.9113, characteristic_dimension: 10.1693, tortuosity: 1.5929, score: 0.3417}
  - name: cup_mover-hard-029
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [34.44, 12.793], heading: 2.026}
    target: {center: [13.75, 37.976], radius: 2.0}
    obstacles:
      - {center: [25.59, 30.848], radius: 1.5}
      - {center: [26.507, 29.732], radius: 1.5}
      - {center: [27.424, 28.616], radius: 1.5}
      - {center: [28.341, 27.5], radius: 1.5}
      - {center: [29.258, 26.383], radius: 1.5}
      - {center: [30.175, 25.267], radius: 1.5}
      - {center: [31.092, 24.151], radius: 1.5}
      - {center: [32.009, 23.035], radius: 1.5}
      - {center: [32.926, 21.919], radius: 1.5}
      - {center: [17.863, 24.5], radius: 1.5}
      - {center: [18.78, 23.384], radius: 1.5}
      - {center: [19.697, 22.268], radius: 1.5}
      - {center: [20.614, 21.151], radius: 1.5}
      - {center: [21.531, 20.035], radius: 1.5}
      - {center: [22.448, 18.919], radius: 1.5}
      - {center: [23.365, 17.803], radius: 1.5}
      - {center: [24.282, 16.687], radius: 1.5}
      - {center: [25.199, 15.571], radius: 1.5}
      - {center: [24.673, 31.964], radius: 1.5}
      - {center: [23.569, 31.057], radius: 1.5}
      - {center: [22.465, 30.15], radius: 1.5}
      - {center: [21.362, 29.243], radius: 1.5}
      - {center: [20.258, 28.336], radius: 1.5}
      - {center: [19.154, 27.429], radius: 1.5}
      - {center: [18.05, 26.523], radius: 1.5}
      - {center: [16.946, 25.616], radius: 1.5}
      - {center: [24.522, 11.132], radius: 2.5, velocity: [0.541, 0.444]}
    oracle: {waypoints: [[34.44, 12.793], [38.0, 21.875], [37.375, 24.25], [26.875, 36.5], [13.75, 37.976]], planned_length: 41.5526, driven_length: 41.0686, optimal_time: 13.6895, step_limit: 83, oracle_steps: 47, min_clearance: 2.9804, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1241, average_visibility: 6.5535, dispersion: 1.7024, characteristic_dimension: 10.1339, tortuosity: 1.2749, score: 0.3097}
  - name: cup_mover-hard-030
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 98
    start: {position: [19.48, 40.276], heading: -1.754}
    target: {center: [27.592, 9.764], radius: 2.0}
    obstacles:
      - {center: [18.299, 22.389], radius: 1.5}
      - {center: [17.928, 23.785], radius: 1.5}
      - {center: [17.557, 25.181], radius: 1.5}
      - {center: [17.186, 26.577], radius: 1.5}
      - {center: [16.815, 27.972], radius: 1.5}
      - {center: [16.444, 29.368], radius: 1.5}
      - {center: [16.073, 30.764], radius: 1.5}
      - {center: [15.701, 32.16], radius: 1.5}
      - {center: [15.33, 33.556], radius: 1.5}
      - {center: [27.964, 24.958], radius: 1.5}
      - {center: [27.593, 26.354], radius: 1.5}
      - {center: [27.221, 27.75], radius: 1.5}
      - {center: [26.85, 29.146], radius: 1.5}
      - {center: [26.479, 30.542], radius: 1.5}
      - {center: [26.108, 31.938], radius: 1.5}
      - {center: [25.737, 33.334], radius: 1.5}
      - {center: [25.366, 34.73], radius: 1.5}
      - {center: [24.995, 36.126], radius: 1.5}
      - {center: [18.67, 20.993], radius: 1.5}
      - {center: [20.051, 21.36], radius: 1.5}
      - {center: [21.432, 21.727], radius: 1.5}
      - {center: [22.812, 22.094], radius: 1.5}
      - {center: [24.193, 22.461], radius: 1.5}
      - {center: [25.574, 22.828], radius: 1.5}
      - {center: [26.954, 23.195], radius: 1.5}
      - {center: [28.335, 23.562], radius: 1.5}
      - {center: [29.6, 40.454], radius: 2.5, velocity: [-0.677, -0.18]}
    oracle: {waypoints: [[19.48, 40.276], [16.25, 42.5], [13.375, 42.375], [10.75, 40.75], [9.375, 38.5], [9.125, 36.0], [14.375, 18.375], [24.125, 9.875], [27.592, 9.764]], planned_length: 49.83, driven_length: 48.9742, optimal_time: 16.3247, step_limit: 98, oracle_steps: 60, min_clearance: 3.3442, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2962, average_visibility: 6.7128, dispersion: 1.4229, characteristic_dimension: 10.3059, tortuosity: 1.5783, score: 0.3189}
  - name: cup_mover-hard-031
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [30.666, 10.063], heading: 2.023}
    target: {center: [15.335, 39.931], radius: 2.0}
    obstacles:
      - {center: [27.143, 29.798], radius: 1.5}
      - {center: [27.802, 28.513], radius: 1.5}
      - {center: [28.462, 27.228], radius: 1.5}
      - {center: [29.122, 25.943], radius: 1.5}
      - {center: [29.781, 24.658], radius: 1.5}
      - {center: [30.441, 23.373], radius: 1.5}
      - {center: [31.101, 22.088], radius: 1.5}
      - {center: [31.76, 20.803], radius: 1.5}
      - {center: [32.42, 19.518], radius: 1.5}
      - {center: [18.246, 25.232], radius: 1.5}
      - {center: [18.906, 23.947], radius: 1.5}
      - {center: [19.566, 22.662], radius: 1.5}
      - {center: [20.225, 21.377], radius: 1.5}
      - {center: [20.885, 20.092], radius: 1.5}
      - {center: [21.545, 18.807], radius: 1.5}
      - {center: [22.204, 17.522], radius: 1.5}
      - {center: [22.864, 16.237], radius: 1.5}
      - {center: [23.523, 14.951], radius: 1.5}
      - {center: [26.483, 31.083], radius: 1.5}
      - {center: [25.212, 30.431], radius: 1.5}
      - {center: [23.941, 29.779], radius: 1.5}
      - {center: [22.67, 29.126], radius: 1.5}
      - {center: [21.4, 28.474], radius: 1.5}
      - {center: [20.129, 27.822], radius: 1.5}
      - {center: [18.858, 27.169], radius: 1.5}
      - {center: [17.587, 26.517], radius: 1.5}
      - {center: [35.913, 17.939], radius: 2.5, velocity: [-0.623, -0.32]}
    oracle: {waypoints: [[30.666, 10.063], [22.125, 10.125], [20.125, 11.25], [15.375, 18.375], [12.625, 27.25], [15.335, 39.931]], planned_length: 41.6577, driven_length: 41.2584, optimal_time: 13.7528, step_limit: 83, oracle_steps: 46, min_clearance: 2.955, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0234, average_visibility: 6.6193, dispersion: 1.7976, characteristic_dimension: 10.0365, tortuosity: 1.2408, score: 0.3113}
  - name: cup_mover-hard-032
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [30.271, 7.335], heading: 2.092}
    target: {center: [27.842, 40.551], radius: 2.0}
    obstacles:
      - {center: [33.371, 26.647], radius: 1.5}
      - {center: [33.477, 25.207], radius: 1.5}
      - {center: [33.582, 23.766], radius: 1.5}
      - {center: [33.687, 22.325], radius: 1.5}
      - {center: [33.793, 20.885], radius: 1.5}
      - {center: [33.898, 19.444], radius: 1.5}
      - {center: [34.003, 18.004], radius: 1.5}
      - {center: [34.109, 16.563], radius: 1.5}
      - {center: [34.214, 15.122], radius: 1.5}
      - {center: [23.398, 25.918], radius: 1.5}
      - {center: [23.503, 24.477], radius: 1.5}
      - {center: [23.609, 23.037], radius: 1.5}
      - {center: [23.714, 21.596], radius: 1.5}
      - {center: [23.819, 20.155], radius: 1.5}
      - {center: [23.925, 18.715], radius: 1.5}
      - {center: [24.03, 17.274], radius: 1.5}
      - {center: [24.135, 15.834], radius: 1.5}
      - {center: [24.241, 14.393], radius: 1.5}
      - {center: [33.266, 28.088], radius: 1.5}
      - {center: [31.841, 27.984], radius: 1.5}
      - {center: [30.416, 27.879], radius: 1.5}
      - {center: [28.992, 27.775], radius: 1.5}
      - {center: [27.567, 27.671], radius: 1.5}
      - {center: [26.142, 27.567], radius: 1.5}
      - {center: [24.717, 27.463], radius: 1.5}
      - {center: [23.292, 27.358], radius: 1.5}
      - {center: [38.657, 12.439], radius: 2.5, velocity: [-0.698, -0.051]}
    oracle: {waypoints: [[30.271, 7.335], [37.25, 11.125], [38.625, 12.75], [39.25, 15.375], [38.125, 29.375], [36.75, 31.75], [27.842, 40.551]], planned_length: 42.0806, driven_length: 41.2986, optimal_time: 13.7662, step_limit: 83, oracle_steps: 72, min_clearance: 1.8442, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1638, average_visibility: 6.5452, dispersion: 1.9529, characteristic_dimension: 9.181, tortuosity: 1.2635, score: 0.367}
  - name: cup_mover-hard-033
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [39.652, 19.669], heading: 2.599}
    target: {center: [11.11, 34.282], radius: 2.0}
    obstacles:
      - {center: [25.199, 33.59], radius: 1.5}
      - {center: [26.484, 32.932], radius: 1.5}
      - {center: [27.77, 32.274], radius: 1.5}
      - {center: [29.056, 31.615], radius: 1.5}
      - {center: [30.342, 30.957], radius: 1.5}
      - {center: [31.627, 30.299], radius: 1.5}
      - {center: [32.913, 29.641], radius: 1.5}
      - {center: [34.199, 28.982], radius: 1.5}
      - {center: [35.485, 28.324], radius: 1.5}
      - {center: [20.642, 24.689], radius: 1.5}
      - {center: [21.927, 24.031], radius: 1.5}
      - {center: [23.213, 23.372], radius: 1.5}
      - {center: [24.499, 22.714], radius: 1.5}
      - {center: [25.784, 22.056], radius: 1.5}
      - {center: [27.07, 21.398], radius: 1.5}
      - {center: [28.356, 20.739], radius: 1.5}
      - {center: [29.642, 20.081], radius: 1.5}
      - {center: [30.927, 19.423], radius: 1.5}
      - {center: [23.913, 34.248], radius: 1.5}
      - {center: [23.262, 32.977], radius: 1.5}
      - {center: [22.611, 31.705], radius: 1.5}
      - {center: [21.96, 30.434], radius: 1.5}
      - {center: [21.309, 29.162], radius: 1.5}
      - {center: [20.658, 27.89], radius: 1.5}
      - {center: [20.007, 26.619], radius: 1.5}
      - {center: [19.356, 25.347], radius: 1.5}
      - {center: [31.432, 13.825], radius: 2.5, velocity: [0.319, 0.623]}
    oracle: {waypoints: [[39.652, 19.669], [31.875, 14.5], [29.5, 14.625], [16.125, 21.5], [11.125, 28.375], [11.11, 34.282]], planned_length: 41.1628, driven_length: 39.9771, optimal_time: 13.3257, step_limit: 80, oracle_steps: 73, min_clearance: 1.7244, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3177, average_visibility: 6.5358, dispersion: 1.9518, characteristic_dimension: 9.3649, tortuosity: 1.2837, score: 0.3608}
  - name: cup_mover-hard-034
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [31.873, 12.806], heading: 2.365}
    target: {center: [14.681, 38.097], radius: 2.0}
    obstacles:
      - {center: [27.896, 29.727], radius: 1.5}
      - {center: [28.708, 28.533], radius: 1.5}
      - {center: [29.52, 27.338], radius: 1.5}
      - {center: [30.332, 26.144], radius: 1.5}
      - {center: [31.144, 24.949], radius: 1.5}
      - {center: [31.956, 23.755], radius: 1.5}
      - {center: [32.768, 22.56], radius: 1.5}
      - {center: [33.58, 21.365], radius: 1.5}
      - {center: [34.392, 20.171], radius: 1.5}
      - {center: [19.626, 24.106], radius: 1.5}
      - {center: [20.438, 22.911], radius: 1.5}
      - {center: [21.25, 21.717], radius: 1.5}
      - {center: [22.062, 20.522], radius: 1.5}
      - {center: [22.874, 19.327], radius: 1.5}
      - {center: [23.686, 18.133], radius: 1.5}
      - {center: [24.498, 16.938], radius: 1.5}
      - {center: [25.31, 15.744], radius: 1.5}
      - {center: [26.122, 14.549], radius: 1.5}
      - {center: [27.084, 30.922], radius: 1.5}
      - {center: [25.903, 30.119], radius: 1.5}
      - {center: [24.721, 29.316], radius: 1.5}
      - {center: [23.54, 28.513], radius: 1.5}
      - {center: [22.358, 27.71], radius: 1.5}
      - {center: [21.177, 26.907], radius: 1.5}
      - {center: [19.995, 26.103], radius: 1.5}
      - {center: [18.814, 25.3], radius: 1.5}
      - {center: [24.634, 9.91], radius: 2.5, velocity: [0.579, 0.394]}
    oracle: {waypoints: [[31.873, 12.806], [34.125, 11.0], [36.5, 11.125], [39.5, 12.75], [41.125, 14.5], [42.0, 17.125], [41.625, 19.75], [40.5, 21.625], [30.5, 34.625], [23.625, 38.125], [14.681, 38.097]], planned_length: 51.7301, driven_length: 50.6332, optimal_time: 16.8777, step_limit: 102, oracle_steps: 64, min_clearance: 3.3499, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2304, average_visibility: 6.717, dispersion: 1.5481, characteristic_dimension: 10.3013, tortuosity: 1.6916, score: 0.3329}
  - name: cup_mover-hard-035
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [32.091, 7.994], heading: 1.879}
    target: {center: [33.255, 39.795], radius: 2.0}
    obstacles:
      - {center: [37.712, 25.797], radius: 1.5}
      - {center: [37.659, 24.353], radius: 1.5}
      - {center: [37.606, 22.91], radius: 1.5}
      - {center: [37.554, 21.466], radius: 1.5}
      - {center: [37.501, 20.023], radius: 1.5}
      - {center: [37.448, 18.579], radius: 1.5}
      - {center: [37.395, 17.136], radius: 1.5}
      - {center: [37.342, 15.692], radius: 1.5}
      - {center: [37.29, 14.249], radius: 1.5}
      - {center: [27.719, 26.162], radius: 1.5}
      - {center: [27.666, 24.719], radius: 1.5}
      - {center: [27.613, 23.275], radius: 1.5}
      - {center: [27.56, 21.832], radius: 1.5}
      - {center: [27.507, 20.389], radius: 1.5}
      - {center: [27.455, 18.945], radius: 1.5}
      - {center: [27.402, 17.502], radius: 1.5}
      - {center: [27.349, 16.058], radius: 1.5}
      - {center: [27.296, 14.615], radius: 1.5}
      - {center: [37.765, 27.24], radius: 1.5}
      - {center: [36.337, 27.292], radius: 1.5}
      - {center: [34.91, 27.345], radius: 1.5}
      - {center: [33.482, 27.397], radius: 1.5}
      - {center: [32.054, 27.449], radius: 1.5}
      - {center: [30.627, 27.501], radius: 1.5}
      - {center: [29.199, 27.554], radius: 1.5}
      - {center: [27.772, 27.606], radius: 1.5}
      - {center: [25.07, 11.694], radius: 2.5, velocity: [0.7, -0.026]}
    oracle: {waypoints: [[32.091, 7.994], [39.625, 10.375], [41.375, 12.25], [41.875, 16.625], [42.125, 28.375], [41.5, 29.75], [33.255, 39.795]], planned_length: 41.1281, driven_length: 39.9351, optimal_time: 13.3117, step_limit: 80, oracle_steps: 47, min_clearance: 2.8686, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.7856, average_visibility: 6.4608, dispersion: 2.012, characteristic_dimension: 9.8066, tortuosity: 1.2924, score: 0.3405}
  - name: cup_mover-hard-036
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 101
    start: {position: [12.206, 36.293], heading: -0.411}
    target: {center: [36.038, 16.43], radius: 2.0}
    obstacles:
      - {center: [21.999, 22.105], radius: 1.5}
      - {center: [20.89, 23.03], radius: 1.5}
      - {center: [19.78, 23.955], radius: 1.5}
      - {center: [18.67, 24.88], radius: 1.5}
      - {center: [17.561, 25.805], radius: 1.5}
      - {center: [16.451, 26.729], radius: 1.5}
      - {center: [15.342, 27.654], radius: 1.5}
      - {center: [14.232, 28.579], radius: 1.5}
      - {center: [13.122, 29.504], radius: 1.5}
      - {center: [28.402, 29.787], radius: 1.5}
      - {center: [27.292, 30.712], radius: 1.5}
      - {center: [26.182, 31.637], radius: 1.5}
      - {center: [25.073, 32.562], radius: 1.5}
      - {center: [23.963, 33.486], radius: 1.5}
      - {center: [22.854, 34.411], radius: 1.5}
      - {center: [21.744, 35.336], radius: 1.5}
      - {center: [20.634, 36.261], radius: 1.5}
      - {center: [19.525, 37.185], radius: 1.5}
      - {center: [23.109, 21.181], radius: 1.5}
      - {center: [24.023, 22.278], radius: 1.5}
      - {center: [24.938, 23.375], radius: 1.5}
      - {center: [25.853, 24.473], radius: 1.5}
      - {center: [26.767, 25.57], radius: 1.5}
      - {center: [27.682, 26.668], radius: 1.5}
      - {center: [28.597, 27.765], radius: 1.5}
      - {center: [29.511, 28.862], radius: 1.5}
      - {center: [8.162, 28.238], radius: 2.5, velocity: [0.448, 0.538]}
    oracle: {waypoints: [[12.206, 36.293], [11.0, 39.5], [11.625, 41.625], [14.0, 44.5], [16.875, 45.75], [20.0, 45.375], [22.25, 43.75], [36.125, 27.875], [36.038, 16.43]], planned_length: 50.9575, driven_length: 50.2458, optimal_time: 16.7486, step_limit: 101, oracle_steps: 62, min_clearance: 2.9566, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8308, average_visibility: 6.6865, dispersion: 1.8829, characteristic_dimension: 9.8368, tortuosity: 1.6425, score: 0.3616}
  - name: cup_mover-hard-037
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 94
    start: {position: [17.06, 11.898], heading: 0.756}
    target: {center: [31.353, 38.896], radius: 2.0}
    obstacles:
      - {center: [28.652, 25.888], radius: 1.5}
      - {center: [27.976, 24.611], radius: 1.5}
      - {center: [27.3, 23.334], radius: 1.5}
      - {center: [26.624, 22.058], radius: 1.5}
      - {center: [25.948, 20.781], radius: 1.5}
      - {center: [25.272, 19.505], radius: 1.5}
      - {center: [24.597, 18.228], radius: 1.5}
      - {center: [23.921, 16.951], radius: 1.5}
      - {center: [23.245, 15.675], radius: 1.5}
      - {center: [19.814, 30.566], radius: 1.5}
      - {center: [19.138, 29.29], radius: 1.5}
      - {center: [18.462, 28.013], radius: 1.5}
      - {center: [17.786, 26.737], radius: 1.5}
      - {center: [17.11, 25.46], radius: 1.5}
      - {center: [16.434, 24.184], radius: 1.5}
      - {center: [15.759, 22.907], radius: 1.5}
      - {center: [15.083, 21.63], radius: 1.5}
      - {center: [14.407, 20.354], radius: 1.5}
      - {center: [29.327, 27.164], radius: 1.5}
      - {center: [28.065, 27.833], radius: 1.5}
      - {center: [26.802, 28.501], radius: 1.5}
      - {center: [25.54, 29.169], radius: 1.5}
      - {center: [24.277, 29.838], radius: 1.5}
      - {center: [23.015, 30.506], radius: 1.5}
      - {center: [21.752, 31.175], radius: 1.5}
      - {center: [20.49, 31.843], radius: 1.5}
      - {center: [27.135, 10.221], radius: 2.5, velocity: [-0.619, 0.328]}
    oracle: {waypoints: [[17.06, 11.898], [15.125, 10.625], [13.375, 10.875], [11.5, 11.75], [9.875, 13.5], [9.0, 16.125], [9.625, 21.875], [16.75, 35.25], [24.125, 38.875], [31.353, 38.896]], planned_length: 47.6922, driven_length: 46.8874, optimal_time: 15.6291, step_limit: 94, oracle_steps: 60, min_clearance: 3.1957, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2086, average_visibility: 6.658, dispersion: 1.4896, characteristic_dimension: 10.2172, tortuosity: 1.5612, score: 0.3256}
  - name: cup_mover-hard-038
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [7.645, 19.93], heading: -0.047}
    target: {center: [39.809, 24.737], radius: 2.0}
    obstacles:
      - {center: [27.791, 16.944], radius: 1.5}
      - {center: [26.363, 16.731], radius: 1.5}
      - {center: [24.934, 16.517], radius: 1.5}
      - {center: [23.506, 16.304], radius: 1.5}
      - {center: [22.077, 16.09], radius: 1.5}
      - {center: [20.648, 15.877], radius: 1.5}
      - {center: [19.22, 15.663], radius: 1.5}
      - {center: [17.791, 15.45], radius: 1.5}
      - {center: [16.363, 15.236], radius: 1.5}
      - {center: [26.313, 26.835], radius: 1.5}
      - {center: [24.885, 26.621], radius: 1.5}
      - {center: [23.456, 26.408], radius: 1.5}
      - {center: [22.028, 26.194], radius: 1.5}
      - {center: [20.599, 25.981], radius: 1.5}
      - {center: [19.17, 25.767], radius: 1.5}
      - {center: [17.742, 25.554], radius: 1.5}
      - {center: [16.313, 25.34], radius: 1.5}
      - {center: [14.885, 25.127], radius: 1.5}
      - {center: [29.22, 17.158], radius: 1.5}
      - {center: [29.009, 18.571], radius: 1.5}
      - {center: [28.798, 19.984], radius: 1.5}
      - {center: [28.586, 21.397], radius: 1.5}
      - {center: [28.375, 22.81], radius: 1.5}
      - {center: [28.164, 24.222], radius: 1.5}
      - {center: [27.953, 25.635], radius: 1.5}
      - {center: [27.742, 27.048], radius: 1.5}
      - {center: [11.062, 30.411], radius: 2.5, velocity: [0.103, -0.692]}
    oracle: {waypoints: [[7.645, 19.93], [10.875, 28.125], [12.625, 29.625], [21.125, 31.125], [28.5, 32.0], [30.25, 31.375], [39.809, 24.737]], planned_length: 40.6675, driven_length: 39.2569, optimal_time: 13.0856, step_limit: 79, oracle_steps: 72, min_clearance: 1.8573, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2555, average_visibility: 6.5168, dispersion: 2.0, characteristic_dimension: 9.2563, tortuosity: 1.2505, score: 0.3626}
  - name: cup_mover-hard-039
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [13.293, 12.731], heading: 1.11}
    target: {center: [35.969, 37.201], radius: 2.0}
    obstacles:
      - {center: [29.239, 23.908], radius: 1.5}
      - {center: [28.257, 22.848], radius: 1.5}
      - {center: [27.275, 21.789], radius: 1.5}
      - {center: [26.293, 20.729], radius: 1.5}
      - {center: [25.311, 19.67], radius: 1.5}
      - {center: [24.33, 18.61], radius: 1.5}
      - {center: [23.348, 17.551], radius: 1.5}
      - {center: [22.366, 16.491], radius: 1.5}
      - {center: [21.384, 15.432], radius: 1.5}
      - {center: [21.904, 30.705], radius: 1.5}
      - {center: [20.922, 29.645], radius: 1.5}
      - {center: [19.94, 28.586], radius: 1.5}
      - {center: [18.958, 27.526], radius: 1.5}
      - {center: [17.977, 26.467], radius: 1.5}
      - {center: [16.995, 25.407], radius: 1.5}
      - {center: [16.013, 24.348], radius: 1.5}
      - {center: [15.031, 23.288], radius: 1.5}
      - {center: [14.049, 22.229], radius: 1.5}
      - {center: [30.22, 24.967], radius: 1.5}
      - {center: [29.173, 25.938], radius: 1.5}
      - {center: [28.125, 26.909], radius: 1.5}
      - {center: [27.077, 27.88], radius: 1.5}
      - {center: [26.029, 28.851], radius: 1.5}
      - {center: [24.981, 29.822], radius: 1.5}
      - {center: [23.933, 30.793], radius: 1.5}
      - {center: [22.886, 31.764], radius: 1.5}
      - {center: [11.262, 20.722], radius: 2.5, velocity: [0.513, -0.476]}
    oracle: {waypoints: [[13.293, 12.731], [21.375, 10.375], [23.5, 10.875], [26.0, 13.0], [35.875, 25.125], [35.969, 37.201]], planned_length: 41.5964, driven_length: 40.3327, optimal_time: 13.4442, step_limit: 81, oracle_steps: 47, min_clearance: 2.795, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7857, average_visibility: 6.5497, dispersion: 1.9524, characteristic_dimension: 9.8039, tortuosity: 1.2468, score: 0.3308}
  - name: cup_mover-hard-040
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [15.792, 12.334], heading: 1.026}
    target: {center: [31.459, 39.202], radius: 2.0}
    obstacles:
      - {center: [29.837, 26.211], radius: 1.5}
      - {center: [29.109, 24.963], radius: 1.5}
      - {center: [28.381, 23.715], radius: 1.5}
      - {center: [27.654, 22.468], radius: 1.5}
      - {center: [26.926, 21.22], radius: 1.5}
      - {center: [26.199, 19.972], radius: 1.5}
      - {center: [25.471, 18.724], radius: 1.5}
      - {center: [24.743, 17.476], radius: 1.5}
      - {center: [24.016, 16.228], radius: 1.5}
      - {center: [21.198, 31.248], radius: 1.5}
      - {center: [20.47, 30.0], radius: 1.5}
      - {center: [19.743, 28.753], radius: 1.5}
      - {center: [19.015, 27.505], radius: 1.5}
      - {center: [18.288, 26.257], radius: 1.5}
      - {center: [17.56, 25.009], radius: 1.5}
      - {center: [16.832, 23.761], radius: 1.5}
      - {center: [16.105, 22.514], radius: 1.5}
      - {center: [15.377, 21.266], radius: 1.5}
      - {center: [30.564, 27.459], radius: 1.5}
      - {center: [29.33, 28.178], radius: 1.5}
      - {center: [28.096, 28.898], radius: 1.5}
      - {center: [26.862, 29.618], radius: 1.5}
      - {center: [25.628, 30.337], radius: 1.5}
      - {center: [24.394, 31.057], radius: 1.5}
      - {center: [23.16, 31.776], radius: 1.5}
      - {center: [21.926, 32.496], radius: 1.5}
      - {center: [12.681, 19.365], radius: 2.5, velocity: [0.605, -0.353]}
    oracle: {waypoints: [[15.792, 12.334], [10.5, 20.125], [10.625, 22.875], [17.75, 35.25], [22.875, 39.125], [31.459, 39.202]], planned_length: 41.4601, driven_length: 40.0115, optimal_time: 13.3372, step_limit: 81, oracle_steps: 64, min_clearance: 2.005, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0529, average_visibility: 6.5227, dispersion: 2.0719, characteristic_dimension: 9.0867, tortuosity: 1.333, score: 0.3846}
  - name: cup_mover-hard-041
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 85
    start: {position: [33.199, 40.042], heading: -1.612}
    target: {center: [21.514, 9.818], radius: 2.0}
    obstacles:
      - {center: [21.759, 25.697], radius: 1.5}
      - {center: [22.28, 27.045], radius: 1.5}
      - {center: [22.801, 28.392], radius: 1.5}
      - {center: [23.322, 29.739], radius: 1.5}
      - {center: [23.843, 31.086], radius: 1.5}
      - {center: [24.364, 32.434], radius: 1.5}
      - {center: [24.884, 33.781], radius: 1.5}
      - {center: [25.405, 35.128], radius: 1.5}
      - {center: [25.926, 36.476], radius: 1.5}
      - {center: [31.086, 22.091], radius: 1.5}
      - {center: [31.607, 23.439], radius: 1.5}
      - {center: [32.128, 24.786], radius: 1.5}
      - {center: [32.649, 26.133], radius: 1.5}
      - {center: [33.17, 27.48], radius: 1.5}
      - {center: [33.691, 28.828], radius: 1.5}
      - {center: [34.212, 30.175], radius: 1.5}
      - {center: [34.732, 31.522], radius: 1.5}
      - {center: [35.253, 32.869], radius: 1.5}
      - {center: [21.238, 24.35], radius: 1.5}
      - {center: [22.571, 23.835], radius: 1.5}
      - {center: [23.903, 23.32], radius: 1.5}
      - {center: [25.236, 22.805], radius: 1.5}
      - {center: [26.568, 22.29], radius: 1.5}
      - {center: [27.901, 21.774], radius: 1.5}
      - {center: [29.233, 21.259], radius: 1.5}
      - {center: [30.565, 20.744], radius: 1.5}
      - {center: [22.953, 40.841], radius: 2.5, velocity: [0.653, -0.252]}
    oracle: {waypoints: [[33.199, 40.042], [39.0, 36.25], [40.125, 34.0], [40.0, 31.25], [34.75, 18.0], [25.125, 9.875], [21.514, 9.818]], planned_length: 42.6584, driven_length: 42.0186, optimal_time: 14.0062, step_limit: 85, oracle_steps: 49, min_clearance: 3.1751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2967, average_visibility: 6.5973, dispersion: 1.6395, characteristic_dimension: 10.3108, tortuosity: 1.3164, score: 0.3023}
  - name: cup_mover-hard-042
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [21.648, 8.514], heading: 0.904}
    target: {center: [31.539, 38.35], radius: 2.0}
    obstacles:
      - {center: [31.8, 24.738], radius: 1.5}
      - {center: [31.345, 23.367], radius: 1.5}
      - {center: [30.891, 21.996], radius: 1.5}
      - {center: [30.436, 20.625], radius: 1.5}
      - {center: [29.982, 19.254], radius: 1.5}
      - {center: [29.527, 17.883], radius: 1.5}
      - {center: [29.073, 16.512], radius: 1.5}
      - {center: [28.618, 15.141], radius: 1.5}
      - {center: [28.164, 13.77], radius: 1.5}
      - {center: [22.308, 27.885], radius: 1.5}
      - {center: [21.853, 26.514], radius: 1.5}
      - {center: [21.399, 25.143], radius: 1.5}
      - {center: [20.944, 23.772], radius: 1.5}
      - {center: [20.49, 22.401], radius: 1.5}
      - {center: [20.035, 21.03], radius: 1.5}
      - {center: [19.581, 19.659], radius: 1.5}
      - {center: [19.126, 18.288], radius: 1.5}
      - {center: [18.672, 16.917], radius: 1.5}
      - {center: [32.254, 26.109], radius: 1.5}
      - {center: [30.898, 26.559], radius: 1.5}
      - {center: [29.542, 27.008], radius: 1.5}
      - {center: [28.186, 27.458], radius: 1.5}
      - {center: [26.83, 27.908], radius: 1.5}
      - {center: [25.474, 28.357], radius: 1.5}
      - {center: [24.118, 28.807], radius: 1.5}
      - {center: [22.762, 29.256], radius: 1.5}
      - {center: [28.724, 10.423], radius: 2.5, velocity: [-0.664, 0.22]}
    oracle: {waypoints: [[21.648, 8.514], [29.75, 9.0], [32.0, 10.5], [33.375, 13.5], [37.25, 25.875], [37.0, 27.75], [31.539, 38.35]], planned_length: 40.904, driven_length: 39.98, optimal_time: 13.3267, step_limit: 80, oracle_steps: 64, min_clearance: 1.5376, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7066, average_visibility: 6.495, dispersion: 2.0485, characteristic_dimension: 8.7083, tortuosity: 1.3013, score: 0.4007}
  - name: cup_mover-hard-043
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [16.549, 11.355], heading: 0.749}
    target: {center: [35.678, 38.597], radius: 2.0}
    obstacles:
      - {center: [32.323, 23.119], radius: 1.5}
      - {center: [31.493, 21.937], radius: 1.5}
      - {center: [30.663, 20.755], radius: 1.5}
      - {center: [29.833, 19.573], radius: 1.5}
      - {center: [29.003, 18.391], radius: 1.5}
      - {center: [28.173, 17.209], radius: 1.5}
      - {center: [27.343, 16.027], radius: 1.5}
      - {center: [26.513, 14.845], radius: 1.5}
      - {center: [25.683, 13.663], radius: 1.5}
      - {center: [24.139, 28.866], radius: 1.5}
      - {center: [23.309, 27.684], radius: 1.5}
      - {center: [22.479, 26.502], radius: 1.5}
      - {center: [21.649, 25.32], radius: 1.5}
      - {center: [20.819, 24.138], radius: 1.5}
      - {center: [19.989, 22.956], radius: 1.5}
      - {center: [19.159, 21.773], radius: 1.5}
      - {center: [18.329, 20.591], radius: 1.5}
      - {center: [17.499, 19.409], radius: 1.5}
      - {center: [33.153, 24.302], radius: 1.5}
      - {center: [31.984, 25.123], radius: 1.5}
      - {center: [30.815, 25.943], radius: 1.5}
      - {center: [29.646, 26.764], radius: 1.5}
      - {center: [28.477, 27.585], radius: 1.5}
      - {center: [27.308, 28.406], radius: 1.5}
      - {center: [26.138, 29.227], radius: 1.5}
      - {center: [24.969, 30.048], radius: 1.5}
      - {center: [13.711, 18.403], radius: 2.5, velocity: [0.573, -0.402]}
    oracle: {waypoints: [[16.549, 11.355], [12.5, 18.875], [12.75, 21.0], [21.125, 33.25], [28.125, 38.625], [35.678, 38.597]], planned_length: 41.8983, driven_length: 40.3717, optimal_time: 13.4572, step_limit: 81, oracle_steps: 67, min_clearance: 1.6398, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9541, average_visibility: 6.5382, dispersion: 1.8462, characteristic_dimension: 8.9635, tortuosity: 1.2587, score: 0.3755}
  - name: cup_mover-hard-044
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 99
    start: {position: [42.005, 29.044], heading: -2.85}
    target: {center: [10.276, 23.568], radius: 2.0}
    obstacles:
      - {center: [23.96, 31.553], radius: 1.5}
      - {center: [25.383, 31.798], radius: 1.5}
      - {center: [26.806, 32.044], radius: 1.5}
      - {center: [28.23, 32.29], radius: 1.5}
      - {center: [29.653, 32.535], radius: 1.5}
      - {center: [31.077, 32.781], radius: 1.5}
      - {center: [32.5, 33.027], radius: 1.5}
      - {center: [33.923, 33.272], radius: 1.5}
      - {center: [35.347, 33.518], radius: 1.5}
      - {center: [25.66, 21.698], radius: 1.5}
      - {center: [27.084, 21.944], radius: 1.5}
      - {center: [28.507, 22.19], radius: 1.5}
      - {center: [29.93, 22.435], radius: 1.5}
      - {center: [31.354, 22.681], radius: 1.5}
      - {center: [32.777, 22.927], radius: 1.5}
      - {center: [34.201, 23.172], radius: 1.5}
      - {center: [35.624, 23.418], radius: 1.5}
      - {center: [37.047, 23.664], radius: 1.5}
      - {center: [22.536, 31.307], radius: 1.5}
      - {center: [22.779, 29.899], radius: 1.5}
      - {center: [23.022, 28.492], radius: 1.5}
      - {center: [23.265, 27.084], radius: 1.5}
      - {center: [23.508, 25.676], radius: 1.5}
      - {center: [23.751, 24.268], radius: 1.5}
      - {center: [23.994, 22.86], radius: 1.5}
      - {center: [24.237, 21.453], radius: 1.5}
      - {center: [40.701, 20.133], radius: 2.5, velocity: [-0.119, 0.69]}
    oracle: {waypoints: [[42.005, 29.044], [44.25, 32.5], [44.125, 35.5], [43.0, 38.5], [40.75, 40.375], [37.375, 40.875], [20.0, 35.625], [10.375, 24.125], [10.276, 23.568]], planned_length: 50.3814, driven_length: 49.4389, optimal_time: 16.4796, step_limit: 99, oracle_steps: 60, min_clearance: 3.4875, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.217, average_visibility: 6.7588, dispersion: 1.7044, characteristic_dimension: 10.2297, tortuosity: 1.5647, score: 0.3278}
  - name: cup_mover-hard-045
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [8.148, 30.193], heading: 0.152}
    target: {center: [40.758, 23.096], radius: 2.0}
    obstacles:
      - {center: [25.41, 20.82], radius: 1.5}
      - {center: [23.999, 21.127], radius: 1.5}
      - {center: [22.588, 21.434], radius: 1.5}
      - {center: [21.176, 21.741], radius: 1.5}
      - {center: [19.765, 22.049], radius: 1.5}
      - {center: [18.353, 22.356], radius: 1.5}
      - {center: [16.942, 22.663], radius: 1.5}
      - {center: [15.531, 22.97], radius: 1.5}
      - {center: [14.119, 23.277], radius: 1.5}
      - {center: [27.537, 30.591], radius: 1.5}
      - {center: [26.126, 30.898], radius: 1.5}
      - {center: [24.714, 31.206], radius: 1.5}
      - {center: [23.303, 31.513], radius: 1.5}
      - {center: [21.891, 31.82], radius: 1.5}
      - {center: [20.48, 32.127], radius: 1.5}
      - {center: [19.068, 32.434], radius: 1.5}
      - {center: [17.657, 32.741], radius: 1.5}
      - {center: [16.246, 33.049], radius: 1.5}
      - {center: [26.822, 20.513], radius: 1.5}
      - {center: [27.126, 21.909], radius: 1.5}
      - {center: [27.429, 23.305], radius: 1.5}
      - {center: [27.733, 24.7], radius: 1.5}
      - {center: [28.037, 26.096], radius: 1.5}
      - {center: [28.341, 27.492], radius: 1.5}
      - {center: [28.645, 28.888], radius: 1.5}
      - {center: [28.948, 30.284], radius: 1.5}
      - {center: [11.029, 23.186], radius: 2.5, velocity: [0.149, 0.684]}
    oracle: {waypoints: [[8.148, 30.193], [12.875, 36.75], [14.875, 37.875], [17.625, 37.875], [31.0, 34.875], [33.0, 33.25], [40.758, 23.096]], planned_length: 42.1907, driven_length: 41.7382, optimal_time: 13.9127, step_limit: 84, oracle_steps: 46, min_clearance: 3.2523, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.326, average_visibility: 6.5834, dispersion: 2.0, characteristic_dimension: 10.3261, tortuosity: 1.2642, score: 0.3041}
  - name: cup_mover-hard-046
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [38.891, 33.84], heading: -2.546}
    target: {center: [10.506, 19.303], radius: 2.0}
    obstacles:
      - {center: [19.191, 30.036], radius: 1.5}
      - {center: [20.477, 30.695], radius: 1.5}
      - {center: [21.762, 31.353], radius: 1.5}
      - {center: [23.048, 32.012], radius: 1.5}
      - {center: [24.334, 32.67], radius: 1.5}
      - {center: [25.619, 33.329], radius: 1.5}
      - {center: [26.905, 33.987], radius: 1.5}
      - {center: [28.191, 34.645], radius: 1.5}
      - {center: [29.476, 35.304], radius: 1.5}
      - {center: [23.75, 21.136], radius: 1.5}
      - {center: [25.035, 21.794], radius: 1.5}
      - {center: [26.321, 22.453], radius: 1.5}
      - {center: [27.606, 23.111], radius: 1.5}
      - {center: [28.892, 23.77], radius: 1.5}
      - {center: [30.178, 24.428], radius: 1.5}
      - {center: [31.463, 25.086], radius: 1.5}
      - {center: [32.749, 25.745], radius: 1.5}
      - {center: [34.035, 26.403], radius: 1.5}
      - {center: [17.906, 29.378], radius: 1.5}
      - {center: [18.557, 28.107], radius: 1.5}
      - {center: [19.208, 26.835], radius: 1.5}
      - {center: [19.859, 25.563], radius: 1.5}
      - {center: [20.51, 24.292], radius: 1.5}
      - {center: [21.161, 23.02], radius: 1.5}
      - {center: [21.813, 21.749], radius: 1.5}
      - {center: [22.464, 20.477], radius: 1.5}
      - {center: [30.413, 40.055], radius: 2.5, velocity: [0.319, -0.623]}
    oracle: {waypoints: [[38.891, 33.84], [38.875, 25.125], [37.5, 22.75], [24.5, 15.875], [21.875, 15.5], [10.506, 19.303]], planned_length: 40.8052, driven_length: 40.0533, optimal_time: 13.3511, step_limit: 81, oracle_steps: 45, min_clearance: 3.1706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3297, average_visibility: 6.5708, dispersion: 1.7576, characteristic_dimension: 10.3425, tortuosity: 1.2795, score: 0.2999}
  - name: cup_mover-hard-047
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [9.651, 22.818], heading: 0.27}
    target: {center: [38.765, 34.59], radius: 2.0}
    obstacles:
      - {center: [27.392, 25.431], radius: 1.5}
      - {center: [26.053, 24.89], radius: 1.5}
      - {center: [24.714, 24.348], radius: 1.5}
      - {center: [23.375, 23.807], radius: 1.5}
      - {center: [22.036, 23.265], radius: 1.5}
      - {center: [20.696, 22.724], radius: 1.5}
      - {center: [19.357, 22.183], radius: 1.5}
      - {center: [18.018, 21.641], radius: 1.5}
      - {center: [16.679, 21.1], radius: 1.5}
      - {center: [23.644, 34.702], radius: 1.5}
      - {center: [22.304, 34.161], radius: 1.5}
      - {center: [20.965, 33.619], radius: 1.5}
      - {center: [19.626, 33.078], radius: 1.5}
      - {center: [18.287, 32.536], radius: 1.5}
      - {center: [16.948, 31.995], radius: 1.5}
      - {center: [15.609, 31.453], radius: 1.5}
      - {center: [14.27, 30.912], radius: 1.5}
      - {center: [12.931, 30.371], radius: 1.5}
      - {center: [28.731, 25.973], radius: 1.5}
      - {center: [28.196, 27.297], radius: 1.5}
      - {center: [27.66, 28.621], radius: 1.5}
      - {center: [27.125, 29.946], radius: 1.5}
      - {center: [26.589, 31.27], radius: 1.5}
      - {center: [26.054, 32.595], radius: 1.5}
      - {center: [25.518, 33.919], radius: 1.5}
      - {center: [24.983, 35.243], radius: 1.5}
      - {center: [9.71, 30.332], radius: 2.5, velocity: [0.262, -0.649]}
    oracle: {waypoints: [[9.651, 22.818], [14.0, 16.875], [16.625, 16.0], [20.25, 17.125], [31.625, 21.875], [38.875, 31.375], [38.765, 34.59]], planned_length: 41.4211, driven_length: 41.0652, optimal_time: 13.6884, step_limit: 83, oracle_steps: 49, min_clearance: 3.2558, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1573, average_visibility: 6.5688, dispersion: 1.8922, characteristic_dimension: 10.1951, tortuosity: 1.319, score: 0.3169}
  - name: cup_mover-hard-048
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [9.635, 34.866], heading: -0.506}
    target: {center: [40.132, 20.703], radius: 2.0}
    obstacles:
      - {center: [25.681, 21.687], radius: 1.5}
      - {center: [24.371, 22.295], radius: 1.5}
      - {center: [23.061, 22.904], radius: 1.5}
      - {center: [21.751, 23.512], radius: 1.5}
      - {center: [20.441, 24.12], radius: 1.5}
      - {center: [19.131, 24.729], radius: 1.5}
      - {center: [17.821, 25.337], radius: 1.5}
      - {center: [16.511, 25.946], radius: 1.5}
      - {center: [15.201, 26.554], radius: 1.5}
      - {center: [29.893, 30.757], radius: 1.5}
      - {center: [28.583, 31.365], radius: 1.5}
      - {center: [27.273, 31.973], radius: 1.5}
      - {center: [25.963, 32.582], radius: 1.5}
      - {center: [24.653, 33.19], radius: 1.5}
      - {center: [23.343, 33.799], radius: 1.5}
      - {center: [22.033, 34.407], radius: 1.5}
      - {center: [20.723, 35.015], radius: 1.5}
      - {center: [19.413, 35.624], radius: 1.5}
      - {center: [26.991, 21.078], radius: 1.5}
      - {center: [27.593, 22.374], radius: 1.5}
      - {center: [28.195, 23.67], radius: 1.5}
      - {center: [28.797, 24.965], radius: 1.5}
      - {center: [29.398, 26.261], radius: 1.5}
      - {center: [30.0, 27.557], radius: 1.5}
      - {center: [30.602, 28.852], radius: 1.5}
      - {center: [31.204, 30.148], radius: 1.5}
      - {center: [11.812, 26.38], radius: 2.5, velocity: [0.295, 0.635]}
    oracle: {waypoints: [[9.635, 34.866], [18.25, 40.5], [21.0, 40.375], [34.25, 34.125], [40.125, 23.875], [40.132, 20.703]], planned_length: 42.6829, driven_length: 41.5928, optimal_time: 13.8643, step_limit: 84, oracle_steps: 48, min_clearance: 3.1529, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1209, average_visibility: 6.5822, dispersion: 1.907, characteristic_dimension: 10.1482, tortuosity: 1.2694, score: 0.3131}
  - name: cup_mover-hard-049
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [39.8, 34.183], heading: -2.444}
    target: {center: [9.871, 19.411], radius: 2.0}
    obstacles:
      - {center: [21.116, 31.945], radius: 1.5}
      - {center: [22.411, 32.584], radius: 1.5}
      - {center: [23.706, 33.223], radius: 1.5}
      - {center: [25.002, 33.863], radius: 1.5}
      - {center: [26.297, 34.502], radius: 1.5}
      - {center: [27.592, 35.141], radius: 1.5}
      - {center: [28.887, 35.781], radius: 1.5}
      - {center: [30.183, 36.42], radius: 1.5}
      - {center: [31.478, 37.059], radius: 1.5}
      - {center: [25.542, 22.978], radius: 1.5}
      - {center: [26.837, 23.617], radius: 1.5}
      - {center: [28.132, 24.256], radius: 1.5}
      - {center: [29.428, 24.896], radius: 1.5}
      - {center: [30.723, 25.535], radius: 1.5}
      - {center: [32.018, 26.174], radius: 1.5}
      - {center: [33.313, 26.813], radius: 1.5}
      - {center: [34.609, 27.453], radius: 1.5}
      - {center: [35.904, 28.092], radius: 1.5}
      - {center: [19.821, 31.306], radius: 1.5}
      - {center: [20.453, 30.025], radius: 1.5}
      - {center: [21.085, 28.743], radius: 1.5}
      - {center: [21.717, 27.462], radius: 1.5}
      - {center: [22.35, 26.181], radius: 1.5}
      - {center: [22.982, 24.9], radius: 1.5}
      - {center: [23.614, 23.619], radius: 1.5}
      - {center: [24.246, 22.338], radius: 1.5}
      - {center: [41.027, 24.49], radius: 2.5, velocity: [-0.31, 0.628]}
    oracle: {waypoints: [[39.8, 34.183], [40.875, 37.75], [39.25, 41.5], [38.0, 42.75], [35.375, 43.875], [32.875, 43.75], [16.875, 35.375], [9.875, 25.625], [9.871, 19.411]], planned_length: 51.2152, driven_length: 50.6502, optimal_time: 16.8834, step_limit: 102, oracle_steps: 62, min_clearance: 3.4219, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2674, average_visibility: 6.7219, dispersion: 1.5534, characteristic_dimension: 10.3117, tortuosity: 1.5345, score: 0.3192}
