layouts:
  - name: offset_walls3d-hard-000
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [10.386, 39.762, 41.355], heading: -0.233, pitch: 0.0}
    target: {center: [42.094, 25.809, 37.587], radius: 2.0}
    obstacles:
      - {center: [25.853, 49.193, 25.002], radius: 3.7}
      - {center: [23.843, 44.615, 25.048], radius: 3.7}
      - {center: [21.834, 40.037, 25.093], radius: 3.7}
      - {center: [19.825, 35.459, 25.139], radius: 3.7}
      - {center: [17.815, 30.88, 25.184], radius: 3.7}
      - {center: [15.806, 26.302, 25.23], radius: 3.7}
      - {center: [13.797, 21.724, 25.275], radius: 3.7}
      - {center: [26.366, 49.018, 29.973], radius: 3.7}
      - {center: [24.357, 44.439, 30.018], radius: 3.7}
      - {center: [22.347, 39.861, 30.064], radius: 3.7}
      - {center: [20.338, 35.283, 30.109], radius: 3.7}
      - {center: [16.319, 26.126, 30.2], radius: 3.7}
      - {center: [14.31, 21.548, 30.246], radius: 3.7}
      - {center: [26.879, 48.842, 34.943], radius: 3.7}
      - {center: [24.87, 44.263, 34.989], radius: 3.7}
      - {center: [22.861, 39.685, 35.034], radius: 3.7}
      - {center: [20.851, 35.107, 35.08], radius: 3.7}
      - {center: [14.823, 21.372, 35.216], radius: 3.7}
      - {center: [27.393, 48.666, 39.914], radius: 3.7}
      - {center: [25.383, 44.088, 39.959], radius: 3.7}
      - {center: [23.374, 39.509, 40.005], radius: 3.7}
      - {center: [21.365, 34.931, 40.05], radius: 3.7}
      - {center: [15.337, 21.196, 40.187], radius: 3.7}
      - {center: [27.906, 48.49, 44.884], radius: 3.7}
      - {center: [25.896, 43.912, 44.93], radius: 3.7}
      - {center: [23.887, 39.333, 44.975], radius: 3.7}
      - {center: [21.878, 34.755, 45.021], radius: 3.7}
      - {center: [19.869, 30.177, 45.066], radius: 3.7}
      - {center: [17.859, 25.599, 45.112], radius: 3.7}
      - {center: [15.85, 21.02, 45.157], radius: 3.7}
      - {center: [28.419, 48.314, 49.855], radius: 3.7}
      - {center: [26.41, 43.736, 49.9], radius: 3.7}
      - {center: [24.4, 39.158, 49.946], radius: 3.7}
      - {center: [22.391, 34.579, 49.991], radius: 3.7}
      - {center: [35.862, 44.789, 23.813], radius: 3.7}
      - {center: [33.853, 40.211, 23.858], radius: 3.7}
      - {center: [31.843, 35.632, 23.904], radius: 3.7}
      - {center: [29.834, 31.054, 23.949], radius: 3.7}
      - {center: [27.825, 26.476, 23.995], radius: 3.7}
      - {center: [25.815, 21.897, 24.04], radius: 3.7}
      - {center: [23.806, 17.319, 24.086], radius: 3.7}
      - {center: [36.375, 44.613, 28.783], radius: 3.7}
      - {center: [34.366, 40.035, 28.829], radius: 3.7}
      - {center: [32.357, 35.456, 28.874], radius: 3.7}
      - {center: [30.347, 30.878, 28.92], radius: 3.7}
      - {center: [28.338, 26.3, 28.965], radius: 3.7}
      - {center: [26.329, 21.722, 29.011], radius: 3.7}
      - {center: [24.319, 17.143, 29.056], radius: 3.7}
      - {center: [36.888, 44.437, 33.754], radius: 3.7}
      - {center: [34.879, 39.859, 33.799], radius: 3.7}
      - {center: [32.87, 35.281, 33.845], radius: 3.7}
      - {center: [30.861, 30.702, 33.89], radius: 3.7}
      - {center: [28.851, 26.124, 33.936], radius: 3.7}
      - {center: [26.842, 21.546, 33.981], radius: 3.7}
      - {center: [24.833, 16.967, 34.027], radius: 3.7}
      - {center: [37.402, 44.261, 38.724], radius: 3.7}
      - {center: [31.374, 30.526, 38.861], radius: 3.7}
      - {center: [29.364, 25.948, 38.906], radius: 3.7}
      - {center: [27.355, 21.37, 38.952], radius: 3.7}
      - {center: [25.346, 16.792, 38.997], radius: 3.7}
      - {center: [37.915, 44.085, 43.695], radius: 3.7}
      - {center: [31.887, 30.351, 43.831], radius: 3.7}
      - {center: [29.878, 25.772, 43.877], radius: 3.7}
      - {center: [27.868, 21.194, 43.922], radius: 3.7}
      - {center: [25.859, 16.616, 43.968], radius: 3.7}
      - {center: [38.428, 43.909, 48.665], radius: 3.7}
      - {center: [36.419, 39.331, 48.711], radius: 3.7}
      - {center: [32.4, 30.175, 48.802], radius: 3.7}
      - {center: [30.391, 25.596, 48.847], radius: 3.7}
      - {center: [28.382, 21.018, 48.893], radius: 3.7}
      - {center: [26.372, 16.44, 48.938], radius: 3.7}
    oracle: {waypoints: [[10.386, 39.762, 41.355], [9.25, 20.25, 41.75], [10.25, 17.75, 41.75], [12.25, 15.75, 41.75], [24.25, 10.75, 40.75], [27.25, 10.75, 40.75], [29.25, 12.25, 40.75], [30.25, 13.25, 40.75], [42.094, 25.809, 37.587]], planned_length: 62.573, driven_length: 61.8086, optimal_time: 20.6029, step_limit: 124, oracle_steps: 69, min_clearance: 2.5119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.7251, dispersion: 1.0899, characteristic_dimension: 9.5639, tortuosity: 1.7957, trap_depth: 0.0103, score: 0.3068}
  - name: offset_walls3d-hard-001
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [37.168, 36.708, 19.491], heading: -2.483, pitch: 0.0}
    target: {center: [10.547, 22.183, 13.592], radius: 2.0}
    obstacles:
      - {center: [32.216, 28.712, 0.155], radius: 3.7}
      - {center: [29.679, 32.721, 1.733], radius: 3.7}
      - {center: [27.142, 36.731, 3.311], radius: 3.7}
      - {center: [24.605, 40.74, 4.889], radius: 3.7}
      - {center: [22.068, 44.749, 6.466], radius: 3.7}
      - {center: [19.531, 48.758, 8.044], radius: 3.7}
      - {center: [34.729, 22.859, 3.225], radius: 3.7}
      - {center: [32.192, 26.868, 4.803], radius: 3.7}
      - {center: [29.655, 30.877, 6.381], radius: 3.7}
      - {center: [27.118, 34.887, 7.958], radius: 3.7}
      - {center: [24.581, 38.896, 9.536], radius: 3.7}
      - {center: [22.044, 42.905, 11.114], radius: 3.7}
      - {center: [19.507, 46.914, 12.692], radius: 3.7}
      - {center: [34.706, 21.015, 7.872], radius: 3.7}
      - {center: [32.169, 25.024, 9.45], radius: 3.7}
      - {center: [29.631, 29.033, 11.028], radius: 3.7}
      - {center: [27.094, 33.043, 12.606], radius: 3.7}
      - {center: [24.557, 37.052, 14.184], radius: 3.7}
      - {center: [22.02, 41.061, 15.761], radius: 3.7}
      - {center: [19.483, 45.07, 17.339], radius: 3.7}
      - {center: [34.682, 19.171, 12.52], radius: 3.7}
      - {center: [32.145, 23.18, 14.098], radius: 3.7}
      - {center: [29.608, 27.189, 15.676], radius: 3.7}
      - {center: [27.071, 31.199, 17.253], radius: 3.7}
      - {center: [24.533, 35.208, 18.831], radius: 3.7}
      - {center: [21.996, 39.217, 20.409], radius: 3.7}
      - {center: [19.459, 43.226, 21.987], radius: 3.7}
      - {center: [34.658, 17.327, 17.167], radius: 3.7}
      - {center: [32.121, 21.336, 18.745], radius: 3.7}
      - {center: [24.51, 33.364, 23.479], radius: 3.7}
      - {center: [21.973, 37.373, 25.056], radius: 3.7}
      - {center: [19.435, 41.382, 26.634], radius: 3.7}
      - {center: [34.634, 15.483, 21.815], radius: 3.7}
      - {center: [32.097, 19.492, 23.393], radius: 3.7}
      - {center: [21.949, 35.529, 29.704], radius: 3.7}
      - {center: [19.412, 39.538, 31.282], radius: 3.7}
      - {center: [34.61, 13.639, 26.462], radius: 3.7}
      - {center: [32.073, 17.648, 28.04], radius: 3.7}
      - {center: [29.536, 21.657, 29.618], radius: 3.7}
      - {center: [26.999, 25.666, 31.196], radius: 3.7}
      - {center: [24.462, 29.676, 32.773], radius: 3.7}
      - {center: [21.925, 33.685, 34.351], radius: 3.7}
      - {center: [19.388, 37.694, 35.929], radius: 3.7}
      - {center: [17.663, 31.559, 1.21], radius: 3.7}
      - {center: [15.126, 35.568, 2.788], radius: 3.7}
      - {center: [12.589, 39.578, 4.366], radius: 3.7}
      - {center: [10.052, 43.587, 5.944], radius: 3.7}
      - {center: [25.251, 17.687, 1.124], radius: 3.7}
      - {center: [22.714, 21.697, 2.702], radius: 3.7}
      - {center: [12.565, 37.733, 9.013], radius: 3.7}
      - {center: [10.028, 41.743, 10.591], radius: 3.7}
      - {center: [25.227, 15.843, 5.772], radius: 3.7}
      - {center: [22.69, 19.853, 7.35], radius: 3.7}
      - {center: [20.153, 23.862, 8.927], radius: 3.7}
      - {center: [12.542, 35.889, 13.661], radius: 3.7}
      - {center: [10.005, 39.899, 15.239], radius: 3.7}
      - {center: [25.203, 13.999, 10.419], radius: 3.7}
      - {center: [22.666, 18.009, 11.997], radius: 3.7}
      - {center: [20.129, 22.018, 13.575], radius: 3.7}
      - {center: [17.592, 26.027, 15.153], radius: 3.7}
      - {center: [15.055, 30.036, 16.731], radius: 3.7}
      - {center: [12.518, 34.045, 18.308], radius: 3.7}
      - {center: [9.981, 38.055, 19.886], radius: 3.7}
      - {center: [25.179, 12.155, 15.067], radius: 3.7}
      - {center: [22.642, 16.165, 16.645], radius: 3.7}
      - {center: [20.105, 20.174, 18.222], radius: 3.7}
      - {center: [17.568, 24.183, 19.8], radius: 3.7}
      - {center: [15.031, 28.192, 21.378], radius: 3.7}
      - {center: [12.494, 32.201, 22.956], radius: 3.7}
      - {center: [9.957, 36.211, 24.534], radius: 3.7}
      - {center: [25.156, 10.311, 19.714], radius: 3.7}
      - {center: [22.618, 14.321, 21.292], radius: 3.7}
      - {center: [20.081, 18.33, 22.87], radius: 3.7}
      - {center: [17.544, 22.339, 24.448], radius: 3.7}
      - {center: [15.007, 26.348, 26.025], radius: 3.7}
      - {center: [12.47, 30.357, 27.603], radius: 3.7}
      - {center: [9.933, 34.367, 29.181], radius: 3.7}
      - {center: [25.132, 8.467, 24.362], radius: 3.7}
      - {center: [22.595, 12.477, 25.94], radius: 3.7}
      - {center: [20.058, 16.486, 27.517], radius: 3.7}
      - {center: [17.52, 20.495, 29.095], radius: 3.7}
      - {center: [14.983, 24.504, 30.673], radius: 3.7}
      - {center: [12.446, 28.513, 32.251], radius: 3.7}
      - {center: [9.909, 32.523, 33.828], radius: 3.7}
    oracle: {waypoints: [[37.168, 36.708, 19.491], [40.75, 20.75, 12.25], [40.75, 19.25, 10.75], [40.25, 17.75, 9.75], [37.75, 15.25, 7.25], [26.25, 9.25, 6.25], [23.75, 9.25, 6.25], [21.25, 10.75, 6.75], [20.25, 11.75, 7.25], [10.547, 22.183, 13.592]], planned_length: 61.7717, driven_length: 61.6911, optimal_time: 20.5637, step_limit: 124, oracle_steps: 71, min_clearance: 2.344, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.6168, dispersion: 1.8153, characteristic_dimension: 9.5803, tortuosity: 1.9995, trap_depth: 0.1414, score: 0.3368}
  - name: offset_walls3d-hard-002
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [15.464, 39.821, 35.844], heading: -0.361, pitch: 0.0}
    target: {center: [44.97, 21.387, 28.636], radius: 2.0}
    obstacles:
      - {center: [15.55, 16.575, 41.39], radius: 3.7}
      - {center: [18.325, 20.268, 43.303], radius: 3.7}
      - {center: [21.1, 23.961, 45.217], radius: 3.7}
      - {center: [23.875, 27.654, 47.13], radius: 3.7}
      - {center: [26.65, 31.347, 49.044], radius: 3.7}
      - {center: [15.794, 18.727, 36.883], radius: 3.7}
      - {center: [18.569, 22.42, 38.797], radius: 3.7}
      - {center: [21.344, 26.113, 40.71], radius: 3.7}
      - {center: [24.118, 29.806, 42.624], radius: 3.7}
      - {center: [26.893, 33.499, 44.537], radius: 3.7}
      - {center: [29.668, 37.192, 46.451], radius: 3.7}
      - {center: [32.443, 40.885, 48.365], radius: 3.7}
      - {center: [16.038, 20.879, 32.376], radius: 3.7}
      - {center: [24.362, 31.958, 38.117], radius: 3.7}
      - {center: [27.137, 35.651, 40.031], radius: 3.7}
      - {center: [29.912, 39.344, 41.944], radius: 3.7}
      - {center: [32.687, 43.037, 43.858], radius: 3.7}
      - {center: [16.281, 23.031, 27.87], radius: 3.7}
      - {center: [24.606, 34.11, 33.611], radius: 3.7}
      - {center: [27.381, 37.803, 35.524], radius: 3.7}
      - {center: [30.156, 41.496, 37.438], radius: 3.7}
      - {center: [32.93, 45.189, 39.352], radius: 3.7}
      - {center: [16.525, 25.183, 23.363], radius: 3.7}
      - {center: [22.075, 32.569, 27.19], radius: 3.7}
      - {center: [24.85, 36.262, 29.104], radius: 3.7}
      - {center: [27.625, 39.955, 31.018], radius: 3.7}
      - {center: [30.399, 43.648, 32.931], radius: 3.7}
      - {center: [33.174, 47.341, 34.845], radius: 3.7}
      - {center: [16.769, 27.335, 18.857], radius: 3.7}
      - {center: [19.544, 31.028, 20.77], radius: 3.7}
      - {center: [22.319, 34.721, 22.684], radius: 3.7}
      - {center: [25.093, 38.414, 24.597], radius: 3.7}
      - {center: [27.868, 42.107, 26.511], radius: 3.7}
      - {center: [30.643, 45.8, 28.425], radius: 3.7}
      - {center: [33.418, 49.493, 30.338], radius: 3.7}
      - {center: [17.013, 29.487, 14.35], radius: 3.7}
      - {center: [19.788, 33.18, 16.264], radius: 3.7}
      - {center: [22.562, 36.873, 18.177], radius: 3.7}
      - {center: [25.337, 40.566, 20.091], radius: 3.7}
      - {center: [28.112, 44.259, 22.005], radius: 3.7}
      - {center: [30.887, 47.952, 23.918], radius: 3.7}
      - {center: [24.685, 10.867, 39.158], radius: 3.7}
      - {center: [27.46, 14.56, 41.072], radius: 3.7}
      - {center: [30.235, 18.253, 42.985], radius: 3.7}
      - {center: [33.01, 21.946, 44.899], radius: 3.7}
      - {center: [35.784, 25.639, 46.813], radius: 3.7}
      - {center: [38.559, 29.332, 48.726], radius: 3.7}
      - {center: [24.929, 13.019, 34.652], radius: 3.7}
      - {center: [27.704, 16.712, 36.565], radius: 3.7}
      - {center: [30.479, 20.405, 38.479], radius: 3.7}
      - {center: [33.253, 24.098, 40.392], radius: 3.7}
      - {center: [36.028, 27.791, 42.306], radius: 3.7}
      - {center: [38.803, 31.484, 44.22], radius: 3.7}
      - {center: [41.578, 35.177, 46.133], radius: 3.7}
      - {center: [25.173, 15.171, 30.145], radius: 3.7}
      - {center: [27.947, 18.864, 32.059], radius: 3.7}
      - {center: [30.722, 22.557, 33.972], radius: 3.7}
      - {center: [33.497, 26.25, 35.886], radius: 3.7}
      - {center: [36.272, 29.943, 37.799], radius: 3.7}
      - {center: [41.822, 37.329, 41.627], radius: 3.7}
      - {center: [25.416, 17.323, 25.638], radius: 3.7}
      - {center: [28.191, 21.016, 27.552], radius: 3.7}
      - {center: [30.966, 24.709, 29.466], radius: 3.7}
      - {center: [33.741, 28.402, 31.379], radius: 3.7}
      - {center: [42.065, 39.482, 37.12], radius: 3.7}
      - {center: [25.66, 19.475, 21.132], radius: 3.7}
      - {center: [28.435, 23.168, 23.045], radius: 3.7}
      - {center: [31.21, 26.862, 24.959], radius: 3.7}
      - {center: [33.985, 30.555, 26.873], radius: 3.7}
      - {center: [42.309, 41.634, 32.614], radius: 3.7}
      - {center: [25.904, 21.628, 16.625], radius: 3.7}
      - {center: [28.679, 25.321, 18.539], radius: 3.7}
      - {center: [31.454, 29.014, 20.452], radius: 3.7}
      - {center: [34.228, 32.707, 22.366], radius: 3.7}
      - {center: [37.003, 36.4, 24.28], radius: 3.7}
      - {center: [39.778, 40.093, 26.193], radius: 3.7}
      - {center: [42.553, 43.786, 28.107], radius: 3.7}
      - {center: [26.148, 23.78, 12.119], radius: 3.7}
      - {center: [28.922, 27.473, 14.032], radius: 3.7}
      - {center: [31.697, 31.166, 15.946], radius: 3.7}
      - {center: [34.472, 34.859, 17.859], radius: 3.7}
      - {center: [37.247, 38.552, 19.773], radius: 3.7}
      - {center: [40.022, 42.245, 21.687], radius: 3.7}
      - {center: [42.797, 45.938, 23.6], radius: 3.7}
    oracle: {waypoints: [[15.464, 39.821, 35.844], [10.25, 22.75, 30.25], [10.25, 20.25, 29.75], [11.25, 18.75, 28.75], [13.25, 16.75, 28.25], [22.25, 9.75, 28.25], [24.25, 9.25, 28.25], [27.25, 9.25, 28.25], [44.97, 21.387, 28.636]], planned_length: 64.1337, driven_length: 63.7607, optimal_time: 21.2536, step_limit: 128, oracle_steps: 72, min_clearance: 2.6068, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5177, average_visibility: 6.7513, dispersion: 1.1809, characteristic_dimension: 9.5329, tortuosity: 1.8051, trap_depth: 0.0241, score: 0.3089}
  - name: offset_walls3d-hard-003
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 126
    start: {position: [36.104, 7.185, 32.511], heading: 1.427, pitch: 0.0}
    target: {center: [43.006, 40.364, 24.896], radius: 2.0}
    obstacles:
      - {center: [34.035, 15.525, 9.366], radius: 3.7}
      - {center: [38.178, 15.304, 12.157], radius: 3.7}
      - {center: [42.321, 15.082, 14.947], radius: 3.7}
      - {center: [46.464, 14.861, 17.737], radius: 3.7}
      - {center: [31.418, 16.988, 13.368], radius: 3.7}
      - {center: [43.847, 16.324, 21.739], radius: 3.7}
      - {center: [47.99, 16.102, 24.529], radius: 3.7}
      - {center: [28.801, 18.451, 17.37], radius: 3.7}
      - {center: [45.373, 17.565, 28.531], radius: 3.7}
      - {center: [49.516, 17.344, 31.321], radius: 3.7}
      - {center: [26.184, 19.914, 21.371], radius: 3.7}
      - {center: [30.327, 19.692, 24.161], radius: 3.7}
      - {center: [38.613, 19.249, 29.742], radius: 3.7}
      - {center: [42.756, 19.028, 32.532], radius: 3.7}
      - {center: [46.899, 18.807, 35.323], radius: 3.7}
      - {center: [23.567, 21.376, 25.373], radius: 3.7}
      - {center: [27.71, 21.155, 28.163], radius: 3.7}
      - {center: [31.853, 20.934, 30.953], radius: 3.7}
      - {center: [35.996, 20.712, 33.744], radius: 3.7}
      - {center: [40.14, 20.491, 36.534], radius: 3.7}
      - {center: [44.283, 20.269, 39.324], radius: 3.7}
      - {center: [48.426, 20.048, 42.115], radius: 3.7}
      - {center: [20.95, 22.839, 29.374], radius: 3.7}
      - {center: [25.093, 22.618, 32.164], radius: 3.7}
      - {center: [29.237, 22.396, 34.955], radius: 3.7}
      - {center: [33.38, 22.175, 37.745], radius: 3.7}
      - {center: [37.523, 21.954, 40.535], radius: 3.7}
      - {center: [41.666, 21.732, 43.326], radius: 3.7}
      - {center: [45.809, 21.511, 46.116], radius: 3.7}
      - {center: [18.334, 24.302, 33.376], radius: 3.7}
      - {center: [22.477, 24.081, 36.166], radius: 3.7}
      - {center: [26.62, 23.859, 38.956], radius: 3.7}
      - {center: [30.763, 23.638, 41.747], radius: 3.7}
      - {center: [34.906, 23.416, 44.537], radius: 3.7}
      - {center: [39.049, 23.195, 47.327], radius: 3.7}
      - {center: [36.22, 26.033, 6.955], radius: 3.7}
      - {center: [40.363, 25.811, 9.745], radius: 3.7}
      - {center: [44.507, 25.59, 12.535], radius: 3.7}
      - {center: [48.65, 25.368, 15.326], radius: 3.7}
      - {center: [33.604, 27.495, 10.956], radius: 3.7}
      - {center: [37.747, 27.274, 13.747], radius: 3.7}
      - {center: [41.89, 27.053, 16.537], radius: 3.7}
      - {center: [46.033, 26.831, 19.327], radius: 3.7}
      - {center: [30.987, 28.958, 14.958], radius: 3.7}
      - {center: [35.13, 28.737, 17.748], radius: 3.7}
      - {center: [39.273, 28.515, 20.538], radius: 3.7}
      - {center: [43.416, 28.294, 23.329], radius: 3.7}
      - {center: [47.559, 28.073, 26.119], radius: 3.7}
      - {center: [28.37, 30.421, 18.959], radius: 3.7}
      - {center: [32.513, 30.2, 21.75], radius: 3.7}
      - {center: [36.656, 29.978, 24.54], radius: 3.7}
      - {center: [40.799, 29.757, 27.33], radius: 3.7}
      - {center: [49.085, 29.314, 32.911], radius: 3.7}
      - {center: [25.753, 31.884, 22.961], radius: 3.7}
      - {center: [29.896, 31.662, 25.751], radius: 3.7}
      - {center: [34.039, 31.441, 28.542], radius: 3.7}
      - {center: [23.136, 33.347, 26.962], radius: 3.7}
      - {center: [27.279, 33.125, 29.753], radius: 3.7}
      - {center: [31.422, 32.904, 32.543], radius: 3.7}
      - {center: [35.565, 32.682, 35.333], radius: 3.7}
      - {center: [47.995, 32.018, 43.704], radius: 3.7}
      - {center: [20.519, 34.809, 30.964], radius: 3.7}
      - {center: [24.662, 34.588, 33.754], radius: 3.7}
      - {center: [28.805, 34.367, 36.545], radius: 3.7}
      - {center: [32.948, 34.145, 39.335], radius: 3.7}
      - {center: [37.092, 33.924, 42.125], radius: 3.7}
      - {center: [41.235, 33.703, 44.916], radius: 3.7}
      - {center: [45.378, 33.481, 47.706], radius: 3.7}
    oracle: {waypoints: [[36.104, 7.185, 32.511], [25.75, 20.25, 44.25], [25.25, 23.25, 45.25], [25.75, 26.75, 44.75], [27.25, 37.25, 42.25], [27.25, 38.75, 40.75], [28.75, 40.25, 39.25], [30.25, 40.75, 37.75], [43.006, 40.364, 24.896]], planned_length: 63.0704, driven_length: 62.9918, optimal_time: 20.9973, step_limit: 126, oracle_steps: 73, min_clearance: 2.4082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5199, average_visibility: 6.6471, dispersion: 1.6798, characteristic_dimension: 7.569, tortuosity: 1.8158, trap_depth: 0.0758, score: 0.3533}
  - name: offset_walls3d-hard-004
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [10.087, 26.233, 6.113], heading: -0.268, pitch: 0.0}
    target: {center: [44.153, 22.868, 8.822], radius: 2.0}
    obstacles:
      - {center: [21.237, 16.383, 0.031], radius: 3.7}
      - {center: [20.627, 11.874, 2.105], radius: 3.7}
      - {center: [20.017, 7.365, 4.178], radius: 3.7}
      - {center: [22.305, 27.506, 0.418], radius: 3.7}
      - {center: [21.695, 22.997, 2.491], radius: 3.7}
      - {center: [21.085, 18.488, 4.564], radius: 3.7}
      - {center: [20.475, 13.979, 6.637], radius: 3.7}
      - {center: [19.864, 9.47, 8.71], radius: 3.7}
      - {center: [23.373, 38.628, 0.805], radius: 3.7}
      - {center: [22.763, 34.119, 2.878], radius: 3.7}
      - {center: [22.153, 29.61, 4.951], radius: 3.7}
      - {center: [21.542, 25.101, 7.024], radius: 3.7}
      - {center: [20.932, 20.593, 9.097], radius: 3.7}
      - {center: [20.322, 16.084, 11.17], radius: 3.7}
      - {center: [19.712, 11.575, 13.243], radius: 3.7}
      - {center: [23.22, 40.733, 5.338], radius: 3.7}
      - {center: [20.78, 22.697, 13.63], radius: 3.7}
      - {center: [20.17, 18.188, 15.703], radius: 3.7}
      - {center: [19.559, 13.679, 17.776], radius: 3.7}
      - {center: [23.068, 42.838, 9.871], radius: 3.7}
      - {center: [22.458, 38.329, 11.944], radius: 3.7}
      - {center: [20.627, 24.802, 18.163], radius: 3.7}
      - {center: [20.017, 20.293, 20.236], radius: 3.7}
      - {center: [19.407, 15.784, 22.309], radius: 3.7}
      - {center: [22.915, 44.942, 14.403], radius: 3.7}
      - {center: [22.305, 40.433, 16.477], radius: 3.7}
      - {center: [21.695, 35.925, 18.55], radius: 3.7}
      - {center: [21.085, 31.416, 20.623], radius: 3.7}
      - {center: [20.475, 26.907, 22.696], radius: 3.7}
      - {center: [19.864, 22.398, 24.769], radius: 3.7}
      - {center: [19.254, 17.889, 26.842], radius: 3.7}
      - {center: [31.082, 4.183, 0.513], radius: 3.7}
      - {center: [31.54, 10.796, 2.972], radius: 3.7}
      - {center: [30.93, 6.287, 5.045], radius: 3.7}
      - {center: [33.218, 26.428, 1.286], radius: 3.7}
      - {center: [30.777, 8.392, 9.578], radius: 3.7}
      - {center: [34.286, 37.55, 1.673], radius: 3.7}
      - {center: [33.675, 33.041, 3.746], radius: 3.7}
      - {center: [33.065, 28.532, 5.819], radius: 3.7}
      - {center: [32.455, 24.024, 7.892], radius: 3.7}
      - {center: [31.845, 19.515, 9.965], radius: 3.7}
      - {center: [31.235, 15.006, 12.038], radius: 3.7}
      - {center: [30.625, 10.497, 14.111], radius: 3.7}
      - {center: [34.133, 39.655, 6.206], radius: 3.7}
      - {center: [33.523, 35.146, 8.279], radius: 3.7}
      - {center: [32.913, 30.637, 10.352], radius: 3.7}
      - {center: [32.302, 26.128, 12.425], radius: 3.7}
      - {center: [31.692, 21.619, 14.498], radius: 3.7}
      - {center: [31.082, 17.111, 16.571], radius: 3.7}
      - {center: [30.472, 12.602, 18.644], radius: 3.7}
      - {center: [33.98, 41.76, 10.738], radius: 3.7}
      - {center: [33.37, 37.251, 12.811], radius: 3.7}
      - {center: [32.76, 32.742, 14.885], radius: 3.7}
      - {center: [32.15, 28.233, 16.958], radius: 3.7}
      - {center: [31.54, 23.724, 19.031], radius: 3.7}
      - {center: [30.93, 19.215, 21.104], radius: 3.7}
      - {center: [30.319, 14.706, 23.177], radius: 3.7}
      - {center: [33.828, 43.864, 15.271], radius: 3.7}
      - {center: [33.218, 39.356, 17.344], radius: 3.7}
      - {center: [32.608, 34.847, 19.417], radius: 3.7}
      - {center: [31.997, 30.338, 21.49], radius: 3.7}
      - {center: [31.387, 25.829, 23.564], radius: 3.7}
      - {center: [30.777, 21.32, 25.637], radius: 3.7}
      - {center: [30.167, 16.811, 27.71], radius: 3.7}
    oracle: {waypoints: [[10.087, 26.233, 6.113], [13.75, 10.75, 15.75], [16.75, 7.75, 18.25], [31.25, 6.25, 18.75], [34.25, 7.25, 18.75], [44.25, 18.25, 8.75], [44.153, 22.868, 8.822]], planned_length: 63.8101, driven_length: 63.8699, optimal_time: 21.29, step_limit: 128, oracle_steps: 77, min_clearance: 2.4226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.6696, dispersion: 1.6498, characteristic_dimension: 8.9034, tortuosity: 1.8583, trap_depth: 0.0473, score: 0.3339}
  - name: offset_walls3d-hard-005
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [17.839, 35.474, 29.261], heading: -1.457, pitch: 0.0}
    target: {center: [32.5, 6.901, 20.796], radius: 2.0}
    obstacles:
      - {center: [30.749, 22.681, 45.854], radius: 3.7}
      - {center: [32.438, 24.794, 41.648], radius: 3.7}
      - {center: [34.127, 26.906, 37.443], radius: 3.7}
      - {center: [35.816, 29.018, 33.238], radius: 3.7}
      - {center: [37.505, 31.131, 29.032], radius: 3.7}
      - {center: [39.194, 33.243, 24.827], radius: 3.7}
      - {center: [40.883, 35.355, 20.622], radius: 3.7}
      - {center: [26.592, 21.255, 43.468], radius: 3.7}
      - {center: [28.281, 23.368, 39.263], radius: 3.7}
      - {center: [29.97, 25.48, 35.058], radius: 3.7}
      - {center: [31.659, 27.592, 30.852], radius: 3.7}
      - {center: [36.726, 33.929, 18.236], radius: 3.7}
      - {center: [22.436, 19.829, 41.083], radius: 3.7}
      - {center: [24.125, 21.942, 36.877], radius: 3.7}
      - {center: [25.814, 24.054, 32.672], radius: 3.7}
      - {center: [32.57, 32.504, 15.85], radius: 3.7}
      - {center: [18.279, 18.404, 38.697], radius: 3.7}
      - {center: [19.968, 20.516, 34.492], radius: 3.7}
      - {center: [21.657, 22.628, 30.286], radius: 3.7}
      - {center: [23.346, 24.741, 26.081], radius: 3.7}
      - {center: [26.725, 28.965, 17.67], radius: 3.7}
      - {center: [28.414, 31.078, 13.465], radius: 3.7}
      - {center: [14.123, 16.978, 36.312], radius: 3.7}
      - {center: [15.812, 19.09, 32.106], radius: 3.7}
      - {center: [17.501, 21.202, 27.901], radius: 3.7}
      - {center: [19.19, 23.315, 23.695], radius: 3.7}
      - {center: [20.879, 25.427, 19.49], radius: 3.7}
      - {center: [22.568, 27.539, 15.285], radius: 3.7}
      - {center: [24.257, 29.652, 11.079], radius: 3.7}
      - {center: [9.967, 15.552, 33.926], radius: 3.7}
      - {center: [11.656, 17.664, 29.721], radius: 3.7}
      - {center: [13.345, 19.777, 25.515], radius: 3.7}
      - {center: [15.034, 21.889, 21.31], radius: 3.7}
      - {center: [16.723, 24.001, 17.104], radius: 3.7}
      - {center: [18.412, 26.114, 12.899], radius: 3.7}
      - {center: [20.101, 28.226, 8.694], radius: 3.7}
      - {center: [5.81, 14.126, 31.54], radius: 3.7}
      - {center: [7.499, 16.238, 27.335], radius: 3.7}
      - {center: [9.188, 18.351, 23.13], radius: 3.7}
      - {center: [10.877, 20.463, 18.924], radius: 3.7}
      - {center: [12.566, 22.575, 14.719], radius: 3.7}
      - {center: [14.255, 24.688, 10.514], radius: 3.7}
      - {center: [15.944, 26.8, 6.308], radius: 3.7}
      - {center: [35.604, 13.217, 43.05], radius: 3.7}
      - {center: [37.293, 15.33, 38.845], radius: 3.7}
      - {center: [38.982, 17.442, 34.64], radius: 3.7}
      - {center: [40.671, 19.554, 30.434], radius: 3.7}
      - {center: [42.36, 21.667, 26.229], radius: 3.7}
      - {center: [44.049, 23.779, 22.024], radius: 3.7}
      - {center: [45.738, 25.892, 17.818], radius: 3.7}
      - {center: [31.448, 11.792, 40.665], radius: 3.7}
      - {center: [33.137, 13.904, 36.459], radius: 3.7}
      - {center: [34.826, 16.016, 32.254], radius: 3.7}
      - {center: [36.515, 18.129, 28.049], radius: 3.7}
      - {center: [38.204, 20.241, 23.843], radius: 3.7}
      - {center: [39.893, 22.353, 19.638], radius: 3.7}
      - {center: [41.582, 24.466, 15.433], radius: 3.7}
      - {center: [27.291, 10.366, 38.279], radius: 3.7}
      - {center: [28.98, 12.478, 34.074], radius: 3.7}
      - {center: [30.67, 14.59, 29.869], radius: 3.7}
      - {center: [32.359, 16.703, 25.663], radius: 3.7}
      - {center: [34.048, 18.815, 21.458], radius: 3.7}
      - {center: [35.737, 20.927, 17.252], radius: 3.7}
      - {center: [37.426, 23.04, 13.047], radius: 3.7}
      - {center: [23.135, 8.94, 35.894], radius: 3.7}
      - {center: [24.824, 11.052, 31.688], radius: 3.7}
      - {center: [28.202, 15.277, 23.278], radius: 3.7}
      - {center: [29.891, 17.389, 19.072], radius: 3.7}
      - {center: [31.58, 19.502, 14.867], radius: 3.7}
      - {center: [33.269, 21.614, 10.661], radius: 3.7}
      - {center: [18.979, 7.514, 33.508], radius: 3.7}
      - {center: [25.735, 15.963, 16.687], radius: 3.7}
      - {center: [27.424, 18.076, 12.481], radius: 3.7}
      - {center: [29.113, 20.188, 8.276], radius: 3.7}
      - {center: [14.822, 6.088, 31.123], radius: 3.7}
      - {center: [19.889, 12.425, 18.506], radius: 3.7}
      - {center: [21.578, 14.537, 14.301], radius: 3.7}
      - {center: [23.267, 16.65, 10.096], radius: 3.7}
      - {center: [24.956, 18.762, 5.89], radius: 3.7}
      - {center: [10.666, 4.662, 28.737], radius: 3.7}
      - {center: [12.355, 6.775, 24.532], radius: 3.7}
      - {center: [14.044, 8.887, 20.326], radius: 3.7}
      - {center: [15.733, 10.999, 16.121], radius: 3.7}
      - {center: [17.422, 13.112, 11.915], radius: 3.7}
      - {center: [19.111, 15.224, 7.71], radius: 3.7}
      - {center: [20.8, 17.336, 3.505], radius: 3.7}
    oracle: {waypoints: [[17.839, 35.474, 29.261], [5.75, 24.25, 17.75], [5.75, 21.75, 15.25], [7.75, 18.75, 13.25], [12.25, 8.75, 11.25], [14.25, 7.25, 11.25], [16.75, 6.75, 11.25], [32.5, 6.901, 20.796]], planned_length: 62.3879, driven_length: 62.4184, optimal_time: 20.8061, step_limit: 125, oracle_steps: 74, min_clearance: 2.423, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.6497, dispersion: 2.1461, characteristic_dimension: 8.9924, tortuosity: 1.8785, trap_depth: 0.7164, score: 0.3599}
  - name: offset_walls3d-hard-006
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [43.16, 44.247, 26.285], heading: -2.883, pitch: 0.0}
    target: {center: [18.046, 26.343, 26.26], radius: 2.0}
    obstacles:
      - {center: [25.73, 49.519, 30.44], radius: 3.7}
      - {center: [26.533, 48.386, 35.244], radius: 3.7}
      - {center: [27.335, 47.254, 40.047], radius: 3.7}
      - {center: [28.138, 46.121, 44.851], radius: 3.7}
      - {center: [26.112, 49.005, 14.642], radius: 3.7}
      - {center: [26.915, 47.873, 19.445], radius: 3.7}
      - {center: [27.717, 46.74, 24.249], radius: 3.7}
      - {center: [28.52, 45.608, 29.052], radius: 3.7}
      - {center: [29.322, 44.475, 33.856], radius: 3.7}
      - {center: [30.125, 43.343, 38.659], radius: 3.7}
      - {center: [30.927, 42.21, 43.463], radius: 3.7}
      - {center: [28.901, 45.095, 13.254], radius: 3.7}
      - {center: [29.704, 43.962, 18.057], radius: 3.7}
      - {center: [30.506, 42.83, 22.861], radius: 3.7}
      - {center: [31.309, 41.697, 27.664], radius: 3.7}
      - {center: [33.716, 38.3, 42.075], radius: 3.7}
      - {center: [31.691, 41.184, 11.866], radius: 3.7}
      - {center: [32.493, 40.052, 16.669], radius: 3.7}
      - {center: [33.296, 38.919, 21.473], radius: 3.7}
      - {center: [34.098, 37.787, 26.276], radius: 3.7}
      - {center: [36.506, 34.389, 40.687], radius: 3.7}
      - {center: [34.48, 37.273, 10.478], radius: 3.7}
      - {center: [35.282, 36.141, 15.281], radius: 3.7}
      - {center: [36.085, 35.008, 20.085], radius: 3.7}
      - {center: [36.887, 33.876, 24.888], radius: 3.7}
      - {center: [37.69, 32.743, 29.692], radius: 3.7}
      - {center: [38.492, 31.611, 34.495], radius: 3.7}
      - {center: [39.295, 30.478, 39.299], radius: 3.7}
      - {center: [37.269, 33.363, 9.09], radius: 3.7}
      - {center: [38.072, 32.23, 13.893], radius: 3.7}
      - {center: [38.874, 31.098, 18.697], radius: 3.7}
      - {center: [39.677, 29.965, 23.5], radius: 3.7}
      - {center: [40.479, 28.833, 28.304], radius: 3.7}
      - {center: [41.282, 27.7, 33.107], radius: 3.7}
      - {center: [42.084, 26.568, 37.911], radius: 3.7}
      - {center: [40.058, 29.452, 7.702], radius: 3.7}
      - {center: [40.861, 28.32, 12.505], radius: 3.7}
      - {center: [41.663, 27.187, 17.309], radius: 3.7}
      - {center: [42.466, 26.055, 22.112], radius: 3.7}
      - {center: [43.268, 24.922, 26.916], radius: 3.7}
      - {center: [44.071, 23.79, 31.719], radius: 3.7}
      - {center: [44.874, 22.657, 36.522], radius: 3.7}
      - {center: [14.366, 46.531, 16.021], radius: 3.7}
      - {center: [15.168, 45.398, 20.824], radius: 3.7}
      - {center: [15.971, 44.266, 25.628], radius: 3.7}
      - {center: [16.773, 43.133, 30.431], radius: 3.7}
      - {center: [17.576, 42.001, 35.235], radius: 3.7}
      - {center: [18.378, 40.868, 40.038], radius: 3.7}
      - {center: [19.181, 39.736, 44.842], radius: 3.7}
      - {center: [17.155, 42.62, 14.633], radius: 3.7}
      - {center: [17.958, 41.488, 19.436], radius: 3.7}
      - {center: [18.76, 40.355, 24.24], radius: 3.7}
      - {center: [19.563, 39.223, 29.043], radius: 3.7}
      - {center: [20.365, 38.09, 33.847], radius: 3.7}
      - {center: [21.168, 36.958, 38.65], radius: 3.7}
      - {center: [21.97, 35.825, 43.454], radius: 3.7}
      - {center: [19.944, 38.709, 13.245], radius: 3.7}
      - {center: [20.747, 37.577, 18.048], radius: 3.7}
      - {center: [21.549, 36.444, 22.852], radius: 3.7}
      - {center: [22.352, 35.312, 27.655], radius: 3.7}
      - {center: [23.154, 34.179, 32.459], radius: 3.7}
      - {center: [23.957, 33.047, 37.262], radius: 3.7}
      - {center: [24.759, 31.914, 42.066], radius: 3.7}
      - {center: [22.734, 34.799, 11.857], radius: 3.7}
      - {center: [25.141, 31.401, 26.267], radius: 3.7}
      - {center: [25.944, 30.269, 31.071], radius: 3.7}
      - {center: [26.746, 29.136, 35.874], radius: 3.7}
      - {center: [27.549, 28.004, 40.678], radius: 3.7}
      - {center: [25.523, 30.888, 10.469], radius: 3.7}
      - {center: [27.93, 27.491, 24.879], radius: 3.7}
      - {center: [28.733, 26.358, 29.683], radius: 3.7}
      - {center: [29.535, 25.226, 34.486], radius: 3.7}
      - {center: [30.338, 24.093, 39.289], radius: 3.7}
      - {center: [28.312, 26.977, 9.081], radius: 3.7}
      - {center: [29.115, 25.845, 13.884], radius: 3.7}
      - {center: [29.917, 24.712, 18.688], radius: 3.7}
      - {center: [30.72, 23.58, 23.491], radius: 3.7}
      - {center: [31.522, 22.447, 28.295], radius: 3.7}
      - {center: [32.325, 21.315, 33.098], radius: 3.7}
      - {center: [33.127, 20.182, 37.901], radius: 3.7}
      - {center: [31.101, 23.067, 7.693], radius: 3.7}
      - {center: [31.904, 21.934, 12.496], radius: 3.7}
      - {center: [32.706, 20.802, 17.3], radius: 3.7}
      - {center: [33.509, 19.669, 22.103], radius: 3.7}
      - {center: [34.312, 18.537, 26.906], radius: 3.7}
      - {center: [35.114, 17.404, 31.71], radius: 3.7}
      - {center: [35.917, 16.272, 36.513], radius: 3.7}
    oracle: {waypoints: [[43.16, 44.247, 26.285], [47.25, 29.25, 15.25], [47.25, 27.25, 14.25], [46.75, 25.25, 14.25], [45.25, 23.75, 13.25], [34.25, 15.75, 13.25], [31.25, 15.75, 13.75], [29.25, 15.75, 15.25], [25.75, 18.75, 18.75], [18.046, 26.343, 26.26]], planned_length: 63.8052, driven_length: 63.8249, optimal_time: 21.275, step_limit: 128, oracle_steps: 75, min_clearance: 2.7011, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.4899, dispersion: 2.0493, characteristic_dimension: 5.5719, tortuosity: 2.0687, trap_depth: 0.1009, score: 0.4073}
  - name: offset_walls3d-hard-007
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [24.155, 7.2, 5.384], heading: 1.884, pitch: 0.0}
    target: {center: [7.121, 34.62, 5.298], radius: 2.0}
    obstacles:
      - {center: [0.755, 6.69, 11.995], radius: 3.7}
      - {center: [2.673, 7.868, 7.53], radius: 3.7}
      - {center: [4.591, 9.045, 3.065], radius: 3.7}
      - {center: [4.544, 9.051, 14.245], radius: 3.7}
      - {center: [6.462, 10.229, 9.78], radius: 3.7}
      - {center: [8.38, 11.406, 5.316], radius: 3.7}
      - {center: [10.298, 12.584, 0.851], radius: 3.7}
      - {center: [8.334, 11.412, 16.496], radius: 3.7}
      - {center: [10.252, 12.59, 12.031], radius: 3.7}
      - {center: [12.17, 13.767, 7.566], radius: 3.7}
      - {center: [14.088, 14.945, 3.101], radius: 3.7}
      - {center: [12.123, 13.773, 18.746], radius: 3.7}
      - {center: [14.041, 14.951, 14.282], radius: 3.7}
      - {center: [15.959, 16.129, 9.817], radius: 3.7}
      - {center: [17.877, 17.306, 5.352], radius: 3.7}
      - {center: [15.913, 16.135, 20.997], radius: 3.7}
      - {center: [17.831, 17.312, 16.532], radius: 3.7}
      - {center: [19.749, 18.49, 12.067], radius: 3.7}
      - {center: [21.666, 19.667, 7.603], radius: 3.7}
      - {center: [23.584, 20.845, 3.138], radius: 3.7}
      - {center: [19.702, 18.496, 23.248], radius: 3.7}
      - {center: [21.62, 19.673, 18.783], radius: 3.7}
      - {center: [23.538, 20.851, 14.318], radius: 3.7}
      - {center: [25.456, 22.028, 9.853], radius: 3.7}
      - {center: [27.374, 23.206, 5.388], radius: 3.7}
      - {center: [29.292, 24.383, 0.923], radius: 3.7}
      - {center: [23.491, 20.857, 25.498], radius: 3.7}
      - {center: [25.409, 22.034, 21.033], radius: 3.7}
      - {center: [27.327, 23.212, 16.569], radius: 3.7}
      - {center: [29.245, 24.389, 12.104], radius: 3.7}
      - {center: [31.163, 25.567, 7.639], radius: 3.7}
      - {center: [33.081, 26.745, 3.174], radius: 3.7}
      - {center: [0.658, 19.573, 9.751], radius: 3.7}
      - {center: [2.576, 20.75, 5.286], radius: 3.7}
      - {center: [4.494, 21.928, 0.822], radius: 3.7}
      - {center: [2.529, 20.756, 16.467], radius: 3.7}
      - {center: [4.447, 21.934, 12.002], radius: 3.7}
      - {center: [6.365, 23.111, 7.537], radius: 3.7}
      - {center: [8.283, 24.289, 3.072], radius: 3.7}
      - {center: [6.319, 23.117, 18.717], radius: 3.7}
      - {center: [12.072, 26.65, 5.323], radius: 3.7}
      - {center: [13.99, 27.827, 0.858], radius: 3.7}
      - {center: [10.108, 25.478, 20.968], radius: 3.7}
      - {center: [15.862, 29.011, 7.573], radius: 3.7}
      - {center: [17.78, 30.189, 3.109], radius: 3.7}
      - {center: [13.897, 27.839, 23.218], radius: 3.7}
      - {center: [15.815, 29.017, 18.754], radius: 3.7}
      - {center: [17.733, 30.195, 14.289], radius: 3.7}
      - {center: [19.651, 31.372, 9.824], radius: 3.7}
      - {center: [21.569, 32.55, 5.359], radius: 3.7}
      - {center: [23.487, 33.727, 0.894], radius: 3.7}
      - {center: [17.687, 30.201, 25.469], radius: 3.7}
      - {center: [19.605, 31.378, 21.004], radius: 3.7}
      - {center: [21.523, 32.556, 16.539], radius: 3.7}
      - {center: [23.441, 33.733, 12.075], radius: 3.7}
      - {center: [25.359, 34.911, 7.61], radius: 3.7}
      - {center: [27.277, 36.088, 3.145], radius: 3.7}
    oracle: {waypoints: [[24.155, 7.2, 5.384], [33.75, 20.75, 14.75], [33.75, 22.75, 16.25], [33.75, 25.25, 16.75], [26.75, 36.25, 16.75], [25.25, 37.75, 16.75], [23.75, 38.75, 15.75], [21.75, 38.75, 15.75], [19.75, 38.75, 13.75], [7.121, 34.62, 5.298]], planned_length: 61.9095, driven_length: 61.4906, optimal_time: 20.4969, step_limit: 123, oracle_steps: 72, min_clearance: 2.2684, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.6383, dispersion: 1.66, characteristic_dimension: 9.5581, tortuosity: 1.9179, trap_depth: 5.0135, score: 0.4456}
  - name: offset_walls3d-hard-008
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 126
    start: {position: [7.334, 43.098, 23.012], heading: -1.072, pitch: 0.0}
    target: {center: [20.25, 10.632, 31.421], radius: 2.0}
    obstacles:
      - {center: [2.461, 33.887, 44.874], radius: 3.7}
      - {center: [6.905, 35.162, 42.972], radius: 3.7}
      - {center: [11.35, 36.438, 41.069], radius: 3.7}
      - {center: [15.794, 37.713, 39.167], radius: 3.7}
      - {center: [20.239, 38.989, 37.264], radius: 3.7}
      - {center: [24.683, 40.264, 35.362], radius: 3.7}
      - {center: [29.128, 41.539, 33.459], radius: 3.7}
      - {center: [1.041, 32.163, 40.401], radius: 3.7}
      - {center: [5.485, 33.439, 38.498], radius: 3.7}
      - {center: [9.93, 34.714, 36.596], radius: 3.7}
      - {center: [14.374, 35.99, 34.693], radius: 3.7}
      - {center: [18.819, 37.265, 32.791], radius: 3.7}
      - {center: [23.263, 38.54, 30.888], radius: 3.7}
      - {center: [27.708, 39.816, 28.986], radius: 3.7}
      - {center: [4.065, 31.715, 34.025], radius: 3.7}
      - {center: [8.509, 32.991, 32.122], radius: 3.7}
      - {center: [12.954, 34.266, 30.22], radius: 3.7}
      - {center: [17.398, 35.541, 28.317], radius: 3.7}
      - {center: [21.843, 36.817, 26.415], radius: 3.7}
      - {center: [26.288, 38.092, 24.512], radius: 3.7}
      - {center: [2.645, 29.992, 29.551], radius: 3.7}
      - {center: [7.089, 31.267, 27.649], radius: 3.7}
      - {center: [11.534, 32.542, 25.746], radius: 3.7}
      - {center: [15.978, 33.818, 23.844], radius: 3.7}
      - {center: [20.423, 35.093, 21.941], radius: 3.7}
      - {center: [24.867, 36.369, 20.039], radius: 3.7}
      - {center: [1.224, 28.268, 25.078], radius: 3.7}
      - {center: [5.669, 29.543, 23.175], radius: 3.7}
      - {center: [19.003, 33.37, 17.468], radius: 3.7}
      - {center: [23.447, 34.645, 15.565], radius: 3.7}
      - {center: [4.249, 27.82, 18.702], radius: 3.7}
      - {center: [17.582, 31.646, 12.994], radius: 3.7}
      - {center: [22.027, 32.921, 11.092], radius: 3.7}
      - {center: [2.828, 26.096, 14.228], radius: 3.7}
      - {center: [7.273, 27.371, 12.326], radius: 3.7}
      - {center: [11.718, 28.647, 10.423], radius: 3.7}
      - {center: [16.162, 29.922, 8.521], radius: 3.7}
      - {center: [20.607, 31.198, 6.618], radius: 3.7}
      - {center: [6.414, 23.95, 47.448], radius: 3.7}
      - {center: [10.859, 25.225, 45.545], radius: 3.7}
      - {center: [15.303, 26.501, 43.643], radius: 3.7}
      - {center: [19.748, 27.776, 41.74], radius: 3.7}
      - {center: [24.192, 29.051, 39.838], radius: 3.7}
      - {center: [28.637, 30.327, 37.935], radius: 3.7}
      - {center: [33.081, 31.602, 36.033], radius: 3.7}
      - {center: [4.994, 22.226, 42.974], radius: 3.7}
      - {center: [9.438, 23.502, 41.072], radius: 3.7}
      - {center: [22.772, 27.328, 35.364], radius: 3.7}
      - {center: [27.216, 28.603, 33.462], radius: 3.7}
      - {center: [31.661, 29.879, 31.559], radius: 3.7}
      - {center: [3.574, 20.503, 38.501], radius: 3.7}
      - {center: [8.018, 21.778, 36.598], radius: 3.7}
      - {center: [21.352, 25.604, 30.891], radius: 3.7}
      - {center: [25.796, 26.88, 28.988], radius: 3.7}
      - {center: [30.241, 28.155, 27.086], radius: 3.7}
      - {center: [2.153, 18.779, 34.027], radius: 3.7}
      - {center: [6.598, 20.054, 32.125], radius: 3.7}
      - {center: [11.042, 21.33, 30.222], radius: 3.7}
      - {center: [15.487, 22.605, 28.32], radius: 3.7}
      - {center: [19.931, 23.881, 26.417], radius: 3.7}
      - {center: [24.376, 25.156, 24.515], radius: 3.7}
      - {center: [28.821, 26.431, 22.613], radius: 3.7}
      - {center: [0.733, 17.055, 29.554], radius: 3.7}
      - {center: [5.178, 18.331, 27.651], radius: 3.7}
      - {center: [9.622, 19.606, 25.749], radius: 3.7}
      - {center: [14.067, 20.882, 23.846], radius: 3.7}
      - {center: [18.511, 22.157, 21.944], radius: 3.7}
      - {center: [22.956, 23.432, 20.042], radius: 3.7}
      - {center: [27.4, 24.708, 18.139], radius: 3.7}
      - {center: [3.757, 16.607, 23.178], radius: 3.7}
      - {center: [8.202, 17.882, 21.275], radius: 3.7}
      - {center: [12.646, 19.158, 19.373], radius: 3.7}
      - {center: [17.091, 20.433, 17.471], radius: 3.7}
      - {center: [21.536, 21.709, 15.568], radius: 3.7}
      - {center: [25.98, 22.984, 13.666], radius: 3.7}
      - {center: [2.337, 14.883, 18.704], radius: 3.7}
      - {center: [6.782, 16.159, 16.802], radius: 3.7}
      - {center: [11.226, 17.434, 14.899], radius: 3.7}
      - {center: [15.671, 18.71, 12.997], radius: 3.7}
      - {center: [20.115, 19.985, 11.095], radius: 3.7}
      - {center: [24.56, 21.26, 9.192], radius: 3.7}
    oracle: {waypoints: [[7.334, 43.098, 23.012], [27.25, 42.75, 20.25], [28.25, 41.75, 19.75], [30.75, 39.25, 19.25], [33.75, 27.25, 18.75], [33.75, 23.75, 18.75], [32.25, 21.25, 20.75], [20.25, 10.632, 31.421]], planned_length: 63.8466, driven_length: 62.8661, optimal_time: 20.9554, step_limit: 126, oracle_steps: 71, min_clearance: 2.4674, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.516, average_visibility: 6.6976, dispersion: 1.4475, characteristic_dimension: 9.5289, tortuosity: 1.7766, trap_depth: 0.649, score: 0.3293}
  - name: offset_walls3d-hard-009
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [25.725, 40.439, 43.075], heading: -1.536, pitch: 0.0}
    target: {center: [34.717, 10.527, 35.348], radius: 2.0}
    obstacles:
      - {center: [42.534, 31.297, 46.521], radius: 3.7}
      - {center: [44.334, 32.964, 42.164], radius: 3.7}
      - {center: [46.133, 34.63, 37.807], radius: 3.7}
      - {center: [47.932, 36.297, 33.449], radius: 3.7}
      - {center: [36.284, 28.845, 48.739], radius: 3.7}
      - {center: [38.083, 30.512, 44.382], radius: 3.7}
      - {center: [39.883, 32.178, 40.025], radius: 3.7}
      - {center: [41.682, 33.845, 35.668], radius: 3.7}
      - {center: [43.482, 35.511, 31.311], radius: 3.7}
      - {center: [31.833, 28.06, 46.601], radius: 3.7}
      - {center: [33.633, 29.726, 42.244], radius: 3.7}
      - {center: [35.432, 31.393, 37.887], radius: 3.7}
      - {center: [37.231, 33.059, 33.529], radius: 3.7}
      - {center: [39.031, 34.726, 29.172], radius: 3.7}
      - {center: [25.583, 25.608, 48.819], radius: 3.7}
      - {center: [27.382, 27.274, 44.462], radius: 3.7}
      - {center: [29.182, 28.941, 40.105], radius: 3.7}
      - {center: [30.981, 30.607, 35.748], radius: 3.7}
      - {center: [32.781, 32.274, 31.391], radius: 3.7}
      - {center: [34.58, 33.94, 27.034], radius: 3.7}
      - {center: [21.132, 24.823, 46.681], radius: 3.7}
      - {center: [26.53, 29.822, 33.609], radius: 3.7}
      - {center: [28.33, 31.488, 29.252], radius: 3.7}
      - {center: [30.129, 33.155, 24.895], radius: 3.7}
      - {center: [14.882, 22.371, 48.9], radius: 3.7}
      - {center: [16.681, 24.037, 44.542], radius: 3.7}
      - {center: [23.879, 30.703, 27.114], radius: 3.7}
      - {center: [25.679, 32.369, 22.757], radius: 3.7}
      - {center: [10.431, 21.585, 46.761], radius: 3.7}
      - {center: [12.23, 23.252, 42.404], radius: 3.7}
      - {center: [14.03, 24.918, 38.047], radius: 3.7}
      - {center: [15.829, 26.585, 33.69], radius: 3.7}
      - {center: [17.629, 28.251, 29.332], radius: 3.7}
      - {center: [19.428, 29.918, 24.975], radius: 3.7}
      - {center: [21.228, 31.584, 20.618], radius: 3.7}
      - {center: [43.809, 19.405, 48.236], radius: 3.7}
      - {center: [45.608, 21.071, 43.879], radius: 3.7}
      - {center: [47.408, 22.738, 39.522], radius: 3.7}
      - {center: [49.207, 24.404, 35.165], radius: 3.7}
      - {center: [44.756, 23.619, 33.026], radius: 3.7}
      - {center: [46.556, 25.285, 28.669], radius: 3.7}
      - {center: [33.108, 16.167, 48.316], radius: 3.7}
      - {center: [34.907, 17.834, 43.959], radius: 3.7}
      - {center: [40.305, 22.833, 30.888], radius: 3.7}
      - {center: [42.105, 24.5, 26.531], radius: 3.7}
      - {center: [28.657, 15.382, 46.178], radius: 3.7}
      - {center: [30.456, 17.048, 41.821], radius: 3.7}
      - {center: [32.256, 18.715, 37.464], radius: 3.7}
      - {center: [34.055, 20.381, 33.106], radius: 3.7}
      - {center: [35.855, 22.048, 28.749], radius: 3.7}
      - {center: [37.654, 23.714, 24.392], radius: 3.7}
      - {center: [22.407, 12.93, 48.396], radius: 3.7}
      - {center: [24.206, 14.596, 44.039], radius: 3.7}
      - {center: [26.005, 16.263, 39.682], radius: 3.7}
      - {center: [27.805, 17.929, 35.325], radius: 3.7}
      - {center: [29.604, 19.596, 30.968], radius: 3.7}
      - {center: [31.404, 21.262, 26.611], radius: 3.7}
      - {center: [33.203, 22.929, 22.254], radius: 3.7}
      - {center: [17.956, 12.144, 46.258], radius: 3.7}
      - {center: [19.755, 13.811, 41.901], radius: 3.7}
      - {center: [21.555, 15.477, 37.544], radius: 3.7}
      - {center: [23.354, 17.144, 33.186], radius: 3.7}
      - {center: [25.154, 18.81, 28.829], radius: 3.7}
      - {center: [26.953, 20.477, 24.472], radius: 3.7}
      - {center: [28.753, 22.143, 20.115], radius: 3.7}
      - {center: [13.505, 11.359, 44.119], radius: 3.7}
      - {center: [15.304, 13.025, 39.762], radius: 3.7}
      - {center: [17.104, 14.692, 35.405], radius: 3.7}
      - {center: [18.903, 16.358, 31.048], radius: 3.7}
      - {center: [20.703, 18.025, 26.691], radius: 3.7}
      - {center: [22.502, 19.691, 22.334], radius: 3.7}
      - {center: [24.302, 21.358, 17.976], radius: 3.7}
    oracle: {waypoints: [[25.725, 40.439, 43.075], [12.75, 31.75, 31.75], [11.25, 29.75, 30.25], [11.25, 26.75, 29.25], [14.75, 15.25, 26.25], [16.75, 12.75, 26.25], [18.75, 11.25, 27.25], [20.75, 10.75, 28.75], [34.717, 10.527, 35.348]], planned_length: 61.6496, driven_length: 61.4286, optimal_time: 20.4762, step_limit: 123, oracle_steps: 71, min_clearance: 2.4522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.6543, dispersion: 1.3952, characteristic_dimension: 9.5864, tortuosity: 1.916, trap_depth: 0.5864, score: 0.334}
  - name: offset_walls3d-hard-010
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 122
    start: {position: [12.688, 28.659, 25.202], heading: -1.223, pitch: 0.0}
    target: {center: [32.975, 5.416, 19.761], radius: 2.0}
    obstacles:
      - {center: [7.431, 7.927, 35.092], radius: 3.7}
      - {center: [11.238, 11.029, 36.034], radius: 3.7}
      - {center: [15.044, 14.13, 36.977], radius: 3.7}
      - {center: [18.851, 17.232, 37.919], radius: 3.7}
      - {center: [22.658, 20.334, 38.861], radius: 3.7}
      - {center: [26.465, 23.436, 39.804], radius: 3.7}
      - {center: [30.271, 26.538, 40.746], radius: 3.7}
      - {center: [7.592, 9.198, 30.259], radius: 3.7}
      - {center: [11.398, 12.3, 31.201], radius: 3.7}
      - {center: [15.205, 15.402, 32.144], radius: 3.7}
      - {center: [19.012, 18.504, 33.086], radius: 3.7}
      - {center: [22.818, 21.605, 34.028], radius: 3.7}
      - {center: [26.625, 24.707, 34.971], radius: 3.7}
      - {center: [30.432, 27.809, 35.913], radius: 3.7}
      - {center: [7.752, 10.47, 25.426], radius: 3.7}
      - {center: [11.559, 13.571, 26.368], radius: 3.7}
      - {center: [15.365, 16.673, 27.311], radius: 3.7}
      - {center: [19.172, 19.775, 28.253], radius: 3.7}
      - {center: [22.979, 22.877, 29.195], radius: 3.7}
      - {center: [26.785, 25.979, 30.138], radius: 3.7}
      - {center: [30.592, 29.08, 31.08], radius: 3.7}
      - {center: [7.912, 11.741, 20.593], radius: 3.7}
      - {center: [11.719, 14.843, 21.535], radius: 3.7}
      - {center: [15.526, 17.945, 22.478], radius: 3.7}
      - {center: [19.333, 21.046, 23.42], radius: 3.7}
      - {center: [23.139, 24.148, 24.362], radius: 3.7}
      - {center: [26.946, 27.25, 25.305], radius: 3.7}
      - {center: [30.753, 30.352, 26.247], radius: 3.7}
      - {center: [8.073, 13.012, 15.76], radius: 3.7}
      - {center: [11.88, 16.114, 16.702], radius: 3.7}
      - {center: [15.686, 19.216, 17.645], radius: 3.7}
      - {center: [27.106, 28.521, 20.472], radius: 3.7}
      - {center: [30.913, 31.623, 21.414], radius: 3.7}
      - {center: [8.233, 14.284, 10.927], radius: 3.7}
      - {center: [12.04, 17.386, 11.869], radius: 3.7}
      - {center: [27.267, 29.793, 15.639], radius: 3.7}
      - {center: [31.073, 32.895, 16.581], radius: 3.7}
      - {center: [8.394, 15.555, 6.094], radius: 3.7}
      - {center: [12.2, 18.657, 7.036], radius: 3.7}
      - {center: [16.007, 21.759, 7.979], radius: 3.7}
      - {center: [19.814, 24.861, 8.921], radius: 3.7}
      - {center: [23.621, 27.962, 9.863], radius: 3.7}
      - {center: [27.427, 31.064, 10.806], radius: 3.7}
      - {center: [31.234, 34.166, 11.748], radius: 3.7}
      - {center: [18.361, 2.867, 34.124], radius: 3.7}
      - {center: [22.168, 5.969, 35.066], radius: 3.7}
      - {center: [25.974, 9.071, 36.008], radius: 3.7}
      - {center: [29.781, 12.172, 36.951], radius: 3.7}
      - {center: [33.588, 15.274, 37.893], radius: 3.7}
      - {center: [37.394, 18.376, 38.836], radius: 3.7}
      - {center: [14.715, 1.037, 28.348], radius: 3.7}
      - {center: [18.521, 4.138, 29.291], radius: 3.7}
      - {center: [33.748, 16.546, 33.06], radius: 3.7}
      - {center: [37.555, 19.647, 34.003], radius: 3.7}
      - {center: [14.875, 2.308, 23.515], radius: 3.7}
      - {center: [18.682, 5.41, 24.458], radius: 3.7}
      - {center: [30.102, 14.715, 27.285], radius: 3.7}
      - {center: [33.909, 17.817, 28.227], radius: 3.7}
      - {center: [37.715, 20.919, 29.17], radius: 3.7}
      - {center: [15.036, 3.579, 18.682], radius: 3.7}
      - {center: [18.842, 6.681, 19.625], radius: 3.7}
      - {center: [22.649, 9.783, 20.567], radius: 3.7}
      - {center: [26.456, 12.885, 21.509], radius: 3.7}
      - {center: [30.262, 15.987, 22.452], radius: 3.7}
      - {center: [34.069, 19.088, 23.394], radius: 3.7}
      - {center: [37.876, 22.19, 24.337], radius: 3.7}
      - {center: [15.196, 4.851, 13.849], radius: 3.7}
      - {center: [19.003, 7.953, 14.792], radius: 3.7}
      - {center: [22.809, 11.054, 15.734], radius: 3.7}
      - {center: [26.616, 14.156, 16.676], radius: 3.7}
      - {center: [30.423, 17.258, 17.619], radius: 3.7}
      - {center: [34.229, 20.36, 18.561], radius: 3.7}
      - {center: [38.036, 23.462, 19.504], radius: 3.7}
      - {center: [15.357, 6.122, 9.016], radius: 3.7}
      - {center: [19.163, 9.224, 9.959], radius: 3.7}
      - {center: [22.97, 12.326, 10.901], radius: 3.7}
      - {center: [26.777, 15.428, 11.843], radius: 3.7}
      - {center: [30.583, 18.529, 12.786], radius: 3.7}
      - {center: [34.39, 21.631, 13.728], radius: 3.7}
      - {center: [38.197, 24.733, 14.671], radius: 3.7}
      - {center: [15.517, 7.394, 4.183], radius: 3.7}
      - {center: [19.324, 10.495, 5.126], radius: 3.7}
      - {center: [23.13, 13.597, 6.068], radius: 3.7}
      - {center: [26.937, 16.699, 7.011], radius: 3.7}
      - {center: [30.744, 19.801, 7.953], radius: 3.7}
      - {center: [34.55, 22.903, 8.895], radius: 3.7}
      - {center: [38.357, 26.004, 9.838], radius: 3.7}
    oracle: {waypoints: [[12.688, 28.659, 25.202], [29.75, 36.75, 25.25], [33.25, 36.75, 25.25], [43.25, 25.75, 22.75], [43.75, 22.75, 22.25], [43.75, 20.75, 22.25], [40.75, 17.25, 19.75], [32.975, 5.416, 19.761]], planned_length: 61.944, driven_length: 60.6698, optimal_time: 20.2233, step_limit: 122, oracle_steps: 73, min_clearance: 2.4977, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.6415, dispersion: 1.7189, characteristic_dimension: 9.0708, tortuosity: 1.9773, trap_depth: 0.2446, score: 0.3435}
  - name: offset_walls3d-hard-011
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [40.357, 21.201, 22.208], heading: -2.309, pitch: 0.0}
    target: {center: [8.48, 10.816, 20.388], radius: 2.0}
    obstacles:
      - {center: [21.219, 35.88, 28.867], radius: 3.7}
      - {center: [22.52, 31.522, 30.947], radius: 3.7}
      - {center: [23.82, 27.165, 33.026], radius: 3.7}
      - {center: [25.121, 22.808, 35.106], radius: 3.7}
      - {center: [26.422, 18.451, 37.185], radius: 3.7}
      - {center: [27.723, 14.094, 39.264], radius: 3.7}
      - {center: [29.023, 9.737, 41.344], radius: 3.7}
      - {center: [22.098, 33.976, 24.328], radius: 3.7}
      - {center: [23.399, 29.619, 26.408], radius: 3.7}
      - {center: [24.7, 25.262, 28.487], radius: 3.7}
      - {center: [26.0, 20.905, 30.567], radius: 3.7}
      - {center: [27.301, 16.548, 32.646], radius: 3.7}
      - {center: [28.602, 12.19, 34.725], radius: 3.7}
      - {center: [29.903, 7.833, 36.805], radius: 3.7}
      - {center: [22.978, 32.072, 19.789], radius: 3.7}
      - {center: [24.278, 27.715, 21.869], radius: 3.7}
      - {center: [25.579, 23.358, 23.948], radius: 3.7}
      - {center: [26.88, 19.001, 26.028], radius: 3.7}
      - {center: [28.181, 14.644, 28.107], radius: 3.7}
      - {center: [29.481, 10.287, 30.186], radius: 3.7}
      - {center: [30.782, 5.93, 32.266], radius: 3.7}
      - {center: [23.857, 30.168, 15.25], radius: 3.7}
      - {center: [25.158, 25.811, 17.33], radius: 3.7}
      - {center: [26.458, 21.454, 19.409], radius: 3.7}
      - {center: [27.759, 17.097, 21.489], radius: 3.7}
      - {center: [31.661, 4.026, 27.727], radius: 3.7}
      - {center: [24.736, 28.265, 10.711], radius: 3.7}
      - {center: [26.037, 23.908, 12.791], radius: 3.7}
      - {center: [27.338, 19.55, 14.87], radius: 3.7}
      - {center: [28.639, 15.193, 16.95], radius: 3.7}
      - {center: [32.541, 2.122, 23.188], radius: 3.7}
      - {center: [25.616, 26.361, 6.172], radius: 3.7}
      - {center: [26.916, 22.004, 8.252], radius: 3.7}
      - {center: [28.217, 17.647, 10.331], radius: 3.7}
      - {center: [29.518, 13.29, 12.411], radius: 3.7}
      - {center: [30.819, 8.933, 14.49], radius: 3.7}
      - {center: [32.119, 4.576, 16.569], radius: 3.7}
      - {center: [33.42, 0.218, 18.649], radius: 3.7}
      - {center: [26.495, 24.457, 1.633], radius: 3.7}
      - {center: [27.796, 20.1, 3.713], radius: 3.7}
      - {center: [29.096, 15.743, 5.792], radius: 3.7}
      - {center: [30.397, 11.386, 7.872], radius: 3.7}
      - {center: [31.698, 7.029, 9.951], radius: 3.7}
      - {center: [32.999, 2.672, 12.03], radius: 3.7}
      - {center: [10.775, 32.477, 28.271], radius: 3.7}
      - {center: [12.076, 28.12, 30.351], radius: 3.7}
      - {center: [13.377, 23.763, 32.43], radius: 3.7}
      - {center: [14.678, 19.406, 34.509], radius: 3.7}
      - {center: [15.978, 15.049, 36.589], radius: 3.7}
      - {center: [17.279, 10.692, 38.668], radius: 3.7}
      - {center: [18.58, 6.335, 40.748], radius: 3.7}
      - {center: [11.655, 30.573, 23.732], radius: 3.7}
      - {center: [12.955, 26.216, 25.812], radius: 3.7}
      - {center: [14.256, 21.859, 27.891], radius: 3.7}
      - {center: [15.557, 17.502, 29.97], radius: 3.7}
      - {center: [16.858, 13.145, 32.05], radius: 3.7}
      - {center: [18.158, 8.788, 34.129], radius: 3.7}
      - {center: [19.459, 4.431, 36.209], radius: 3.7}
      - {center: [12.534, 28.67, 19.193], radius: 3.7}
      - {center: [16.436, 15.598, 25.431], radius: 3.7}
      - {center: [17.737, 11.241, 27.511], radius: 3.7}
      - {center: [19.038, 6.884, 29.59], radius: 3.7}
      - {center: [20.339, 2.527, 31.67], radius: 3.7}
      - {center: [13.413, 26.766, 14.654], radius: 3.7}
      - {center: [17.316, 13.695, 20.892], radius: 3.7}
      - {center: [18.616, 9.338, 22.972], radius: 3.7}
      - {center: [19.917, 4.981, 25.051], radius: 3.7}
      - {center: [21.218, 0.624, 27.131], radius: 3.7}
      - {center: [14.293, 24.862, 10.115], radius: 3.7}
      - {center: [15.593, 20.505, 12.194], radius: 3.7}
      - {center: [16.894, 16.148, 14.274], radius: 3.7}
      - {center: [18.195, 11.791, 16.353], radius: 3.7}
      - {center: [19.496, 7.434, 18.433], radius: 3.7}
      - {center: [20.796, 3.077, 20.512], radius: 3.7}
      - {center: [15.172, 22.959, 5.576], radius: 3.7}
      - {center: [16.473, 18.601, 7.655], radius: 3.7}
      - {center: [17.774, 14.244, 9.735], radius: 3.7}
      - {center: [19.074, 9.887, 11.814], radius: 3.7}
      - {center: [20.375, 5.53, 13.894], radius: 3.7}
      - {center: [21.676, 1.173, 15.973], radius: 3.7}
      - {center: [16.051, 21.055, 1.037], radius: 3.7}
      - {center: [17.352, 16.698, 3.116], radius: 3.7}
      - {center: [18.653, 12.341, 5.196], radius: 3.7}
      - {center: [19.954, 7.984, 7.275], radius: 3.7}
      - {center: [21.254, 3.627, 9.355], radius: 3.7}
    oracle: {waypoints: [[40.357, 21.201, 22.208], [28.25, 33.75, 11.75], [24.75, 34.75, 10.75], [21.75, 34.25, 10.75], [10.75, 31.25, 10.75], [8.25, 28.75, 11.25], [7.75, 26.25, 11.75], [8.48, 10.816, 20.388]], planned_length: 62.4216, driven_length: 62.39, optimal_time: 20.7967, step_limit: 125, oracle_steps: 71, min_clearance: 2.4152, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5551, average_visibility: 6.704, dispersion: 1.4555, characteristic_dimension: 9.5925, tortuosity: 1.8592, trap_depth: 0.0122, score: 0.3162}
  - name: offset_walls3d-hard-012
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [15.862, 44.688, 21.287], heading: -1.117, pitch: 0.0}
    target: {center: [30.076, 16.839, 10.288], radius: 2.0}
    obstacles:
      - {center: [3.03, 29.85, 7.094], radius: 3.7}
      - {center: [4.836, 28.964, 11.671], radius: 3.7}
      - {center: [6.642, 28.078, 16.248], radius: 3.7}
      - {center: [8.448, 27.192, 20.826], radius: 3.7}
      - {center: [10.255, 26.306, 25.403], radius: 3.7}
      - {center: [12.061, 25.42, 29.981], radius: 3.7}
      - {center: [13.867, 24.534, 34.558], radius: 3.7}
      - {center: [7.17, 32.412, 5.956], radius: 3.7}
      - {center: [8.976, 31.526, 10.533], radius: 3.7}
      - {center: [10.782, 30.64, 15.111], radius: 3.7}
      - {center: [12.589, 29.754, 19.688], radius: 3.7}
      - {center: [14.395, 28.868, 24.265], radius: 3.7}
      - {center: [16.201, 27.982, 28.843], radius: 3.7}
      - {center: [18.007, 27.096, 33.42], radius: 3.7}
      - {center: [11.31, 34.974, 4.818], radius: 3.7}
      - {center: [13.116, 34.088, 9.396], radius: 3.7}
      - {center: [14.922, 33.202, 13.973], radius: 3.7}
      - {center: [16.729, 32.317, 18.55], radius: 3.7}
      - {center: [18.535, 31.431, 23.128], radius: 3.7}
      - {center: [20.341, 30.545, 27.705], radius: 3.7}
      - {center: [22.147, 29.659, 32.283], radius: 3.7}
      - {center: [15.45, 37.537, 3.68], radius: 3.7}
      - {center: [20.869, 34.879, 17.413], radius: 3.7}
      - {center: [22.675, 33.993, 21.99], radius: 3.7}
      - {center: [24.481, 33.107, 26.568], radius: 3.7}
      - {center: [26.287, 32.221, 31.145], radius: 3.7}
      - {center: [19.59, 40.099, 2.543], radius: 3.7}
      - {center: [25.009, 37.441, 16.275], radius: 3.7}
      - {center: [26.815, 36.555, 20.852], radius: 3.7}
      - {center: [28.621, 35.669, 25.43], radius: 3.7}
      - {center: [30.427, 34.783, 30.007], radius: 3.7}
      - {center: [23.73, 42.661, 1.405], radius: 3.7}
      - {center: [25.536, 41.776, 5.983], radius: 3.7}
      - {center: [27.343, 40.89, 10.56], radius: 3.7}
      - {center: [29.149, 40.004, 15.137], radius: 3.7}
      - {center: [30.955, 39.118, 19.715], radius: 3.7}
      - {center: [32.761, 38.232, 24.292], radius: 3.7}
      - {center: [34.567, 37.346, 28.87], radius: 3.7}
      - {center: [27.87, 45.224, 0.267], radius: 3.7}
      - {center: [29.676, 44.338, 4.845], radius: 3.7}
      - {center: [31.483, 43.452, 9.422], radius: 3.7}
      - {center: [33.289, 42.566, 14.0], radius: 3.7}
      - {center: [35.095, 41.68, 18.577], radius: 3.7}
      - {center: [36.901, 40.794, 23.155], radius: 3.7}
      - {center: [38.707, 39.908, 27.732], radius: 3.7}
      - {center: [7.747, 20.607, 3.443], radius: 3.7}
      - {center: [9.553, 19.721, 8.021], radius: 3.7}
      - {center: [11.36, 18.835, 12.598], radius: 3.7}
      - {center: [13.166, 17.949, 17.176], radius: 3.7}
      - {center: [14.972, 17.063, 21.753], radius: 3.7}
      - {center: [16.778, 16.177, 26.33], radius: 3.7}
      - {center: [18.584, 15.292, 30.908], radius: 3.7}
      - {center: [11.887, 23.17, 2.306], radius: 3.7}
      - {center: [13.693, 22.284, 6.883], radius: 3.7}
      - {center: [15.5, 21.398, 11.46], radius: 3.7}
      - {center: [17.306, 20.512, 16.038], radius: 3.7}
      - {center: [19.112, 19.626, 20.615], radius: 3.7}
      - {center: [20.918, 18.74, 25.193], radius: 3.7}
      - {center: [22.724, 17.854, 29.77], radius: 3.7}
      - {center: [16.027, 25.732, 1.168], radius: 3.7}
      - {center: [17.833, 24.846, 5.745], radius: 3.7}
      - {center: [19.64, 23.96, 10.323], radius: 3.7}
      - {center: [21.446, 23.074, 14.9], radius: 3.7}
      - {center: [26.864, 20.416, 28.632], radius: 3.7}
      - {center: [20.167, 28.294, 0.03], radius: 3.7}
      - {center: [21.973, 27.408, 4.608], radius: 3.7}
      - {center: [23.78, 26.522, 9.185], radius: 3.7}
      - {center: [25.586, 25.636, 13.762], radius: 3.7}
      - {center: [31.004, 22.979, 27.495], radius: 3.7}
      - {center: [26.114, 29.971, 3.47], radius: 3.7}
      - {center: [27.92, 29.085, 8.047], radius: 3.7}
      - {center: [29.726, 28.199, 12.625], radius: 3.7}
      - {center: [31.532, 27.313, 17.202], radius: 3.7}
      - {center: [33.338, 26.427, 21.78], radius: 3.7}
      - {center: [35.145, 25.541, 26.357], radius: 3.7}
      - {center: [30.254, 32.533, 2.332], radius: 3.7}
      - {center: [32.06, 31.647, 6.91], radius: 3.7}
      - {center: [33.866, 30.761, 11.487], radius: 3.7}
      - {center: [35.672, 29.875, 16.065], radius: 3.7}
      - {center: [37.478, 28.989, 20.642], radius: 3.7}
      - {center: [39.285, 28.103, 25.219], radius: 3.7}
      - {center: [34.394, 35.095, 1.195], radius: 3.7}
      - {center: [36.2, 34.209, 5.772], radius: 3.7}
      - {center: [38.006, 33.324, 10.349], radius: 3.7}
      - {center: [39.812, 32.438, 14.927], radius: 3.7}
      - {center: [41.618, 31.552, 19.504], radius: 3.7}
      - {center: [43.425, 30.666, 24.082], radius: 3.7}
    oracle: {waypoints: [[15.862, 44.688, 21.287], [36.25, 47.25, 21.75], [39.25, 46.25, 20.75], [41.25, 43.75, 18.75], [44.25, 35.25, 11.25], [44.25, 32.25, 10.25], [43.75, 30.25, 10.25], [30.076, 16.839, 10.288]], planned_length: 63.7479, driven_length: 63.8854, optimal_time: 21.2951, step_limit: 128, oracle_steps: 72, min_clearance: 2.5492, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5175, average_visibility: 6.452, dispersion: 2.2656, characteristic_dimension: 5.7441, tortuosity: 1.9233, trap_depth: 0.3237, score: 0.4089}
  - name: offset_walls3d-hard-013
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [43.731, 18.215, 18.673], heading: 2.121, pitch: 0.0}
    target: {center: [19.998, 36.927, 27.016], radius: 2.0}
    obstacles:
      - {center: [22.692, 8.115, 18.099], radius: 3.7}
      - {center: [24.578, 11.773, 15.26], radius: 3.7}
      - {center: [26.465, 15.431, 12.421], radius: 3.7}
      - {center: [28.351, 19.089, 9.582], radius: 3.7}
      - {center: [30.237, 22.747, 6.743], radius: 3.7}
      - {center: [32.123, 26.406, 3.904], radius: 3.7}
      - {center: [34.009, 30.064, 1.064], radius: 3.7}
      - {center: [25.36, 9.762, 21.994], radius: 3.7}
      - {center: [27.246, 13.42, 19.155], radius: 3.7}
      - {center: [29.132, 17.078, 16.316], radius: 3.7}
      - {center: [31.019, 20.737, 13.477], radius: 3.7}
      - {center: [32.905, 24.395, 10.637], radius: 3.7}
      - {center: [34.791, 28.053, 7.798], radius: 3.7}
      - {center: [36.677, 31.711, 4.959], radius: 3.7}
      - {center: [28.028, 11.409, 25.889], radius: 3.7}
      - {center: [33.686, 22.384, 17.371], radius: 3.7}
      - {center: [35.572, 26.042, 14.532], radius: 3.7}
      - {center: [37.459, 29.7, 11.693], radius: 3.7}
      - {center: [39.345, 33.358, 8.854], radius: 3.7}
      - {center: [30.696, 13.057, 29.784], radius: 3.7}
      - {center: [36.354, 24.031, 21.266], radius: 3.7}
      - {center: [38.24, 27.689, 18.427], radius: 3.7}
      - {center: [40.126, 31.347, 15.588], radius: 3.7}
      - {center: [42.013, 35.005, 12.749], radius: 3.7}
      - {center: [33.364, 14.704, 33.678], radius: 3.7}
      - {center: [35.25, 18.362, 30.839], radius: 3.7}
      - {center: [37.136, 22.02, 28.0], radius: 3.7}
      - {center: [39.022, 25.678, 25.161], radius: 3.7}
      - {center: [40.908, 29.337, 22.322], radius: 3.7}
      - {center: [42.794, 32.995, 19.483], radius: 3.7}
      - {center: [44.68, 36.653, 16.643], radius: 3.7}
      - {center: [36.032, 16.351, 37.573], radius: 3.7}
      - {center: [37.918, 20.009, 34.734], radius: 3.7}
      - {center: [39.804, 23.668, 31.895], radius: 3.7}
      - {center: [41.69, 27.326, 29.056], radius: 3.7}
      - {center: [43.576, 30.984, 26.216], radius: 3.7}
      - {center: [45.462, 34.642, 23.377], radius: 3.7}
      - {center: [47.348, 38.3, 20.538], radius: 3.7}
      - {center: [38.699, 17.999, 41.468], radius: 3.7}
      - {center: [40.585, 21.657, 38.629], radius: 3.7}
      - {center: [42.472, 25.315, 35.79], radius: 3.7}
      - {center: [44.358, 28.973, 32.95], radius: 3.7}
      - {center: [46.244, 32.631, 30.111], radius: 3.7}
      - {center: [48.13, 36.289, 27.272], radius: 3.7}
      - {center: [14.366, 14.68, 21.026], radius: 3.7}
      - {center: [16.252, 18.338, 18.187], radius: 3.7}
      - {center: [18.138, 21.996, 15.348], radius: 3.7}
      - {center: [20.024, 25.654, 12.509], radius: 3.7}
      - {center: [21.91, 29.312, 9.67], radius: 3.7}
      - {center: [23.796, 32.97, 6.831], radius: 3.7}
      - {center: [25.682, 36.629, 3.991], radius: 3.7}
      - {center: [17.033, 16.327, 24.921], radius: 3.7}
      - {center: [18.92, 19.985, 22.082], radius: 3.7}
      - {center: [20.806, 23.643, 19.243], radius: 3.7}
      - {center: [22.692, 27.301, 16.404], radius: 3.7}
      - {center: [24.578, 30.96, 13.564], radius: 3.7}
      - {center: [26.464, 34.618, 10.725], radius: 3.7}
      - {center: [28.35, 38.276, 7.886], radius: 3.7}
      - {center: [19.701, 17.974, 28.816], radius: 3.7}
      - {center: [21.587, 21.632, 25.977], radius: 3.7}
      - {center: [23.474, 25.291, 23.138], radius: 3.7}
      - {center: [25.36, 28.949, 20.298], radius: 3.7}
      - {center: [27.246, 32.607, 17.459], radius: 3.7}
      - {center: [29.132, 36.265, 14.62], radius: 3.7}
      - {center: [31.018, 39.923, 11.781], radius: 3.7}
      - {center: [22.369, 19.622, 32.711], radius: 3.7}
      - {center: [24.255, 23.28, 29.871], radius: 3.7}
      - {center: [26.141, 26.938, 27.032], radius: 3.7}
      - {center: [28.027, 30.596, 24.193], radius: 3.7}
      - {center: [33.686, 41.57, 15.676], radius: 3.7}
      - {center: [25.037, 21.269, 36.605], radius: 3.7}
      - {center: [26.923, 24.927, 33.766], radius: 3.7}
      - {center: [28.809, 28.585, 30.927], radius: 3.7}
      - {center: [30.695, 32.243, 28.088], radius: 3.7}
      - {center: [36.354, 43.218, 19.57], radius: 3.7}
      - {center: [27.705, 22.916, 40.5], radius: 3.7}
      - {center: [29.591, 26.574, 37.661], radius: 3.7}
      - {center: [31.477, 30.232, 34.822], radius: 3.7}
      - {center: [33.363, 33.891, 31.983], radius: 3.7}
      - {center: [35.249, 37.549, 29.144], radius: 3.7}
      - {center: [37.135, 41.207, 26.304], radius: 3.7}
      - {center: [39.021, 44.865, 23.465], radius: 3.7}
      - {center: [30.373, 24.563, 44.395], radius: 3.7}
      - {center: [32.259, 28.222, 41.556], radius: 3.7}
      - {center: [34.145, 31.88, 38.717], radius: 3.7}
      - {center: [36.031, 35.538, 35.877], radius: 3.7}
      - {center: [37.917, 39.196, 33.038], radius: 3.7}
      - {center: [39.803, 42.854, 30.199], radius: 3.7}
      - {center: [41.689, 46.512, 27.36], radius: 3.7}
    oracle: {waypoints: [[43.731, 18.215, 18.673], [32.75, 6.75, 29.25], [30.25, 6.75, 31.75], [28.25, 8.75, 33.75], [20.25, 16.25, 37.75], [18.75, 18.25, 37.75], [18.75, 21.75, 37.75], [19.998, 36.927, 27.016]], planned_length: 62.3795, driven_length: 62.1894, optimal_time: 20.7298, step_limit: 125, oracle_steps: 74, min_clearance: 2.3839, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.6948, dispersion: 1.6999, characteristic_dimension: 9.5169, tortuosity: 1.9896, trap_depth: 0.3799, score: 0.3388}
  - name: offset_walls3d-hard-014
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [38.104, 35.228, 11.517], heading: -3.128, pitch: 0.0}
    target: {center: [9.102, 18.373, 16.35], radius: 2.0}
    obstacles:
      - {center: [38.317, 19.426, 28.938], radius: 3.7}
      - {center: [37.901, 18.728, 24.004], radius: 3.7}
      - {center: [37.484, 18.029, 19.071], radius: 3.7}
      - {center: [37.068, 17.331, 14.137], radius: 3.7}
      - {center: [36.652, 16.633, 9.204], radius: 3.7}
      - {center: [36.235, 15.934, 4.27], radius: 3.7}
      - {center: [35.764, 23.707, 28.547], radius: 3.7}
      - {center: [35.348, 23.009, 23.614], radius: 3.7}
      - {center: [34.931, 22.31, 18.68], radius: 3.7}
      - {center: [34.515, 21.612, 13.747], radius: 3.7}
      - {center: [34.099, 20.914, 8.813], radius: 3.7}
      - {center: [33.682, 20.216, 3.88], radius: 3.7}
      - {center: [33.211, 27.988, 28.157], radius: 3.7}
      - {center: [32.794, 27.29, 23.223], radius: 3.7}
      - {center: [32.378, 26.592, 18.29], radius: 3.7}
      - {center: [31.962, 25.893, 13.356], radius: 3.7}
      - {center: [31.545, 25.195, 8.423], radius: 3.7}
      - {center: [31.129, 24.497, 3.489], radius: 3.7}
      - {center: [30.657, 32.269, 27.766], radius: 3.7}
      - {center: [30.241, 31.571, 22.833], radius: 3.7}
      - {center: [29.825, 30.873, 17.899], radius: 3.7}
      - {center: [29.408, 30.175, 12.966], radius: 3.7}
      - {center: [28.576, 28.778, 3.099], radius: 3.7}
      - {center: [28.104, 36.551, 27.376], radius: 3.7}
      - {center: [27.688, 35.852, 22.442], radius: 3.7}
      - {center: [27.272, 35.154, 17.509], radius: 3.7}
      - {center: [25.551, 40.832, 26.985], radius: 3.7}
      - {center: [25.135, 40.134, 22.052], radius: 3.7}
      - {center: [24.718, 39.435, 17.118], radius: 3.7}
      - {center: [24.302, 38.737, 12.185], radius: 3.7}
      - {center: [22.998, 45.113, 26.595], radius: 3.7}
      - {center: [22.582, 44.415, 21.661], radius: 3.7}
      - {center: [22.165, 43.716, 16.728], radius: 3.7}
      - {center: [21.749, 43.018, 11.794], radius: 3.7}
      - {center: [21.332, 42.32, 6.861], radius: 3.7}
      - {center: [20.916, 41.622, 1.928], radius: 3.7}
      - {center: [28.904, 13.955, 30.506], radius: 3.7}
      - {center: [28.488, 13.257, 25.573], radius: 3.7}
      - {center: [28.071, 12.558, 20.64], radius: 3.7}
      - {center: [27.655, 11.86, 15.706], radius: 3.7}
      - {center: [27.239, 11.162, 10.773], radius: 3.7}
      - {center: [26.822, 10.464, 5.839], radius: 3.7}
      - {center: [26.406, 9.765, 0.906], radius: 3.7}
      - {center: [26.351, 18.236, 30.116], radius: 3.7}
      - {center: [25.102, 16.141, 15.316], radius: 3.7}
      - {center: [24.685, 15.443, 10.382], radius: 3.7}
      - {center: [24.269, 14.745, 5.449], radius: 3.7}
      - {center: [23.853, 14.047, 0.515], radius: 3.7}
      - {center: [23.797, 22.517, 29.725], radius: 3.7}
      - {center: [22.132, 19.724, 9.992], radius: 3.7}
      - {center: [21.716, 19.026, 5.058], radius: 3.7}
      - {center: [21.299, 18.328, 0.125], radius: 3.7}
      - {center: [21.244, 26.799, 29.335], radius: 3.7}
      - {center: [20.828, 26.1, 24.402], radius: 3.7}
      - {center: [19.995, 24.704, 14.535], radius: 3.7}
      - {center: [19.579, 24.006, 9.601], radius: 3.7}
      - {center: [19.163, 23.307, 4.668], radius: 3.7}
      - {center: [18.691, 31.08, 28.945], radius: 3.7}
      - {center: [18.275, 30.382, 24.011], radius: 3.7}
      - {center: [17.858, 29.683, 19.078], radius: 3.7}
      - {center: [17.442, 28.985, 14.144], radius: 3.7}
      - {center: [17.026, 28.287, 9.211], radius: 3.7}
      - {center: [16.609, 27.588, 4.277], radius: 3.7}
      - {center: [16.138, 35.361, 28.554], radius: 3.7}
      - {center: [15.721, 34.663, 23.621], radius: 3.7}
      - {center: [15.305, 33.964, 18.687], radius: 3.7}
      - {center: [14.889, 33.266, 13.754], radius: 3.7}
      - {center: [14.472, 32.568, 8.82], radius: 3.7}
      - {center: [14.056, 31.87, 3.887], radius: 3.7}
      - {center: [13.585, 39.642, 28.164], radius: 3.7}
      - {center: [13.168, 38.944, 23.23], radius: 3.7}
      - {center: [12.752, 38.246, 18.297], radius: 3.7}
      - {center: [12.336, 37.547, 13.363], radius: 3.7}
      - {center: [11.919, 36.849, 8.43], radius: 3.7}
      - {center: [11.503, 36.151, 3.496], radius: 3.7}
    oracle: {waypoints: [[38.104, 35.228, 11.517], [42.75, 17.75, 11.25], [42.25, 13.75, 11.75], [39.25, 11.25, 13.75], [29.25, 5.75, 14.25], [25.75, 5.75, 14.25], [23.25, 7.25, 15.25], [9.102, 18.373, 16.35]], planned_length: 62.5727, driven_length: 61.9871, optimal_time: 20.6624, step_limit: 124, oracle_steps: 73, min_clearance: 2.4969, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5173, average_visibility: 6.6935, dispersion: 1.4153, characteristic_dimension: 8.4595, tortuosity: 1.8463, trap_depth: 0.6904, score: 0.3494}
  - name: offset_walls3d-hard-015
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [40.906, 17.34, 36.217], heading: 2.715, pitch: 0.0}
    target: {center: [19.268, 37.856, 43.975], radius: 2.0}
    obstacles:
      - {center: [27.777, 27.966, 18.721], radius: 3.7}
      - {center: [30.961, 30.113, 21.923], radius: 3.7}
      - {center: [34.145, 32.261, 25.124], radius: 3.7}
      - {center: [37.329, 34.408, 28.326], radius: 3.7}
      - {center: [40.513, 36.555, 31.527], radius: 3.7}
      - {center: [43.697, 38.703, 34.729], radius: 3.7}
      - {center: [46.881, 40.85, 37.931], radius: 3.7}
      - {center: [26.186, 24.915, 22.349], radius: 3.7}
      - {center: [29.37, 27.063, 25.551], radius: 3.7}
      - {center: [38.922, 33.505, 35.156], radius: 3.7}
      - {center: [42.106, 35.653, 38.357], radius: 3.7}
      - {center: [45.29, 37.8, 41.559], radius: 3.7}
      - {center: [24.595, 21.865, 25.977], radius: 3.7}
      - {center: [27.779, 24.013, 29.179], radius: 3.7}
      - {center: [37.331, 30.455, 38.784], radius: 3.7}
      - {center: [40.515, 32.602, 41.986], radius: 3.7}
      - {center: [43.699, 34.75, 45.187], radius: 3.7}
      - {center: [23.003, 18.815, 29.606], radius: 3.7}
      - {center: [26.187, 20.962, 32.807], radius: 3.7}
      - {center: [29.372, 23.11, 36.009], radius: 3.7}
      - {center: [32.556, 25.257, 39.211], radius: 3.7}
      - {center: [35.74, 27.405, 42.412], radius: 3.7}
      - {center: [38.924, 29.552, 45.614], radius: 3.7}
      - {center: [42.108, 31.7, 48.815], radius: 3.7}
      - {center: [21.412, 15.765, 33.234], radius: 3.7}
      - {center: [24.596, 17.912, 36.436], radius: 3.7}
      - {center: [27.78, 20.06, 39.637], radius: 3.7}
      - {center: [30.964, 22.207, 42.839], radius: 3.7}
      - {center: [34.149, 24.354, 46.04], radius: 3.7}
      - {center: [37.333, 26.502, 49.242], radius: 3.7}
      - {center: [19.821, 12.714, 36.862], radius: 3.7}
      - {center: [23.005, 14.862, 40.064], radius: 3.7}
      - {center: [26.189, 17.009, 43.266], radius: 3.7}
      - {center: [29.373, 19.157, 46.467], radius: 3.7}
      - {center: [32.557, 21.304, 49.669], radius: 3.7}
      - {center: [18.23, 9.664, 40.491], radius: 3.7}
      - {center: [21.414, 11.812, 43.692], radius: 3.7}
      - {center: [24.598, 13.959, 46.894], radius: 3.7}
      - {center: [20.052, 35.29, 21.491], radius: 3.7}
      - {center: [23.236, 37.438, 24.693], radius: 3.7}
      - {center: [26.42, 39.585, 27.894], radius: 3.7}
      - {center: [29.604, 41.733, 31.096], radius: 3.7}
      - {center: [32.788, 43.88, 34.297], radius: 3.7}
      - {center: [35.972, 46.027, 37.499], radius: 3.7}
      - {center: [39.156, 48.175, 40.701], radius: 3.7}
      - {center: [18.46, 32.24, 25.119], radius: 3.7}
      - {center: [21.644, 34.387, 28.321], radius: 3.7}
      - {center: [24.829, 36.535, 31.522], radius: 3.7}
      - {center: [28.013, 38.682, 34.724], radius: 3.7}
      - {center: [31.197, 40.83, 37.926], radius: 3.7}
      - {center: [34.381, 42.977, 41.127], radius: 3.7}
      - {center: [37.565, 45.125, 44.329], radius: 3.7}
      - {center: [16.869, 29.19, 28.747], radius: 3.7}
      - {center: [20.053, 31.337, 31.949], radius: 3.7}
      - {center: [23.237, 33.485, 35.151], radius: 3.7}
      - {center: [26.421, 35.632, 38.352], radius: 3.7}
      - {center: [29.606, 37.779, 41.554], radius: 3.7}
      - {center: [32.79, 39.927, 44.756], radius: 3.7}
      - {center: [35.974, 42.074, 47.957], radius: 3.7}
      - {center: [15.278, 26.139, 32.376], radius: 3.7}
      - {center: [18.462, 28.287, 35.577], radius: 3.7}
      - {center: [21.646, 30.434, 38.779], radius: 3.7}
      - {center: [24.83, 32.582, 41.981], radius: 3.7}
      - {center: [28.014, 34.729, 45.182], radius: 3.7}
      - {center: [31.198, 36.877, 48.384], radius: 3.7}
      - {center: [13.687, 23.089, 36.004], radius: 3.7}
      - {center: [16.871, 25.237, 39.206], radius: 3.7}
      - {center: [20.055, 27.384, 42.407], radius: 3.7}
      - {center: [12.096, 20.039, 39.632], radius: 3.7}
      - {center: [15.28, 22.186, 42.834], radius: 3.7}
      - {center: [18.464, 24.334, 46.035], radius: 3.7}
      - {center: [10.505, 16.989, 43.261], radius: 3.7}
      - {center: [13.689, 19.136, 46.462], radius: 3.7}
      - {center: [16.873, 21.284, 49.664], radius: 3.7}
    oracle: {waypoints: [[40.906, 17.34, 36.217], [24.25, 12.75, 28.25], [21.75, 12.75, 27.75], [20.25, 12.75, 27.75], [18.25, 14.75, 27.75], [9.75, 23.25, 30.75], [8.75, 25.75, 32.75], [9.75, 28.25, 34.75], [19.268, 37.856, 43.975]], planned_length: 61.3707, driven_length: 61.4937, optimal_time: 20.4979, step_limit: 123, oracle_steps: 69, min_clearance: 2.5304, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5242, average_visibility: 6.5782, dispersion: 1.83, characteristic_dimension: 9.5849, tortuosity: 1.9919, trap_depth: 0.3708, score: 0.3425}
  - name: offset_walls3d-hard-016
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [5.345, 42.527, 16.571], heading: 0.246, pitch: 0.0}
    target: {center: [39.806, 44.75, 13.765], radius: 2.0}
    obstacles:
      - {center: [16.532, 24.547, 5.64], radius: 3.7}
      - {center: [16.827, 25.999, 10.416], radius: 3.7}
      - {center: [17.122, 27.451, 15.191], radius: 3.7}
      - {center: [17.418, 28.903, 19.967], radius: 3.7}
      - {center: [17.713, 30.354, 24.742], radius: 3.7}
      - {center: [18.008, 31.806, 29.518], radius: 3.7}
      - {center: [18.303, 33.258, 34.293], radius: 3.7}
      - {center: [16.108, 29.321, 4.215], radius: 3.7}
      - {center: [16.403, 30.773, 8.991], radius: 3.7}
      - {center: [16.698, 32.225, 13.766], radius: 3.7}
      - {center: [16.994, 33.676, 18.542], radius: 3.7}
      - {center: [17.289, 35.128, 23.317], radius: 3.7}
      - {center: [17.584, 36.58, 28.093], radius: 3.7}
      - {center: [17.879, 38.032, 32.868], radius: 3.7}
      - {center: [15.684, 34.095, 2.79], radius: 3.7}
      - {center: [15.979, 35.547, 7.566], radius: 3.7}
      - {center: [16.275, 36.999, 12.341], radius: 3.7}
      - {center: [16.57, 38.45, 17.117], radius: 3.7}
      - {center: [16.865, 39.902, 21.892], radius: 3.7}
      - {center: [17.16, 41.354, 26.668], radius: 3.7}
      - {center: [17.455, 42.805, 31.443], radius: 3.7}
      - {center: [15.26, 38.869, 1.365], radius: 3.7}
      - {center: [16.146, 43.224, 15.692], radius: 3.7}
      - {center: [16.441, 44.676, 20.467], radius: 3.7}
      - {center: [16.736, 46.128, 25.243], radius: 3.7}
      - {center: [17.031, 47.579, 30.018], radius: 3.7}
      - {center: [15.722, 47.998, 14.267], radius: 3.7}
      - {center: [16.017, 49.45, 19.042], radius: 3.7}
      - {center: [14.708, 49.868, 3.291], radius: 3.7}
      - {center: [27.473, 25.253, 4.749], radius: 3.7}
      - {center: [27.768, 26.705, 9.525], radius: 3.7}
      - {center: [28.064, 28.156, 14.3], radius: 3.7}
      - {center: [28.359, 29.608, 19.076], radius: 3.7}
      - {center: [28.654, 31.06, 23.851], radius: 3.7}
      - {center: [28.949, 32.512, 28.627], radius: 3.7}
      - {center: [29.244, 33.963, 33.402], radius: 3.7}
      - {center: [27.049, 30.027, 3.324], radius: 3.7}
      - {center: [27.344, 31.479, 8.1], radius: 3.7}
      - {center: [27.64, 32.93, 12.875], radius: 3.7}
      - {center: [27.935, 34.382, 17.651], radius: 3.7}
      - {center: [28.525, 37.285, 27.202], radius: 3.7}
      - {center: [28.82, 38.737, 31.977], radius: 3.7}
      - {center: [26.625, 34.801, 1.899], radius: 3.7}
      - {center: [26.921, 36.252, 6.675], radius: 3.7}
      - {center: [27.216, 37.704, 11.45], radius: 3.7}
      - {center: [27.511, 39.156, 16.226], radius: 3.7}
      - {center: [28.396, 43.511, 30.552], radius: 3.7}
      - {center: [26.201, 39.575, 0.474], radius: 3.7}
      - {center: [26.497, 41.026, 5.25], radius: 3.7}
      - {center: [26.792, 42.478, 10.025], radius: 3.7}
      - {center: [27.087, 43.93, 14.801], radius: 3.7}
      - {center: [27.972, 48.285, 29.127], radius: 3.7}
      - {center: [26.073, 45.8, 3.825], radius: 3.7}
      - {center: [26.368, 47.252, 8.6], radius: 3.7}
      - {center: [26.663, 48.704, 13.376], radius: 3.7}
    oracle: {waypoints: [[5.345, 42.527, 16.571], [12.25, 24.75, 18.25], [13.75, 23.25, 18.75], [16.25, 22.25, 18.75], [29.25, 22.75, 18.25], [32.25, 24.75, 17.75], [39.75, 35.75, 13.75], [39.806, 44.75, 13.765]], planned_length: 63.5776, driven_length: 63.8138, optimal_time: 21.2713, step_limit: 128, oracle_steps: 72, min_clearance: 2.5732, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5168, average_visibility: 6.7152, dispersion: 1.2109, characteristic_dimension: 9.63, tortuosity: 1.835, trap_depth: 0.027, score: 0.3106}
  - name: offset_walls3d-hard-017
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [40.998, 6.727, 20.208], heading: 2.369, pitch: 0.0}
    target: {center: [28.972, 36.521, 27.333], radius: 2.0}
    obstacles:
      - {center: [31.49, 17.494, 2.043], radius: 3.7}
      - {center: [35.638, 18.55, 4.627], radius: 3.7}
      - {center: [39.787, 19.607, 7.211], radius: 3.7}
      - {center: [43.935, 20.663, 9.794], radius: 3.7}
      - {center: [48.083, 21.72, 12.378], radius: 3.7}
      - {center: [29.38, 15.651, 6.185], radius: 3.7}
      - {center: [33.528, 16.708, 8.768], radius: 3.7}
      - {center: [37.676, 17.764, 11.352], radius: 3.7}
      - {center: [41.824, 18.821, 13.936], radius: 3.7}
      - {center: [45.973, 19.878, 16.52], radius: 3.7}
      - {center: [27.269, 13.809, 10.326], radius: 3.7}
      - {center: [39.714, 16.979, 18.077], radius: 3.7}
      - {center: [43.862, 18.035, 20.661], radius: 3.7}
      - {center: [48.01, 19.092, 23.245], radius: 3.7}
      - {center: [25.159, 11.967, 14.468], radius: 3.7}
      - {center: [37.604, 15.137, 22.219], radius: 3.7}
      - {center: [41.752, 16.193, 24.803], radius: 3.7}
      - {center: [45.9, 17.25, 27.387], radius: 3.7}
      - {center: [23.048, 10.125, 18.609], radius: 3.7}
      - {center: [27.197, 11.181, 21.193], radius: 3.7}
      - {center: [31.345, 12.238, 23.777], radius: 3.7}
      - {center: [35.493, 13.294, 26.361], radius: 3.7}
      - {center: [39.641, 14.351, 28.944], radius: 3.7}
      - {center: [43.79, 15.407, 31.528], radius: 3.7}
      - {center: [47.938, 16.464, 34.112], radius: 3.7}
      - {center: [20.938, 8.282, 22.751], radius: 3.7}
      - {center: [25.086, 9.339, 25.334], radius: 3.7}
      - {center: [29.234, 10.396, 27.918], radius: 3.7}
      - {center: [33.383, 11.452, 30.502], radius: 3.7}
      - {center: [37.531, 12.509, 33.086], radius: 3.7}
      - {center: [41.679, 13.565, 35.67], radius: 3.7}
      - {center: [45.827, 14.622, 38.253], radius: 3.7}
      - {center: [18.828, 6.44, 26.892], radius: 3.7}
      - {center: [22.976, 7.497, 29.476], radius: 3.7}
      - {center: [27.124, 8.553, 32.06], radius: 3.7}
      - {center: [31.272, 9.61, 34.644], radius: 3.7}
      - {center: [35.421, 10.666, 37.227], radius: 3.7}
      - {center: [39.569, 11.723, 39.811], radius: 3.7}
      - {center: [43.717, 12.779, 42.395], radius: 3.7}
      - {center: [27.47, 27.452, 4.424], radius: 3.7}
      - {center: [31.619, 28.509, 7.008], radius: 3.7}
      - {center: [35.767, 29.565, 9.592], radius: 3.7}
      - {center: [39.915, 30.622, 12.176], radius: 3.7}
      - {center: [44.063, 31.678, 14.76], radius: 3.7}
      - {center: [48.212, 32.735, 17.343], radius: 3.7}
      - {center: [25.36, 25.61, 8.566], radius: 3.7}
      - {center: [29.508, 26.666, 11.15], radius: 3.7}
      - {center: [33.656, 27.723, 13.734], radius: 3.7}
      - {center: [37.805, 28.779, 16.317], radius: 3.7}
      - {center: [41.953, 29.836, 18.901], radius: 3.7}
      - {center: [46.101, 30.893, 21.485], radius: 3.7}
      - {center: [23.25, 23.768, 12.707], radius: 3.7}
      - {center: [27.398, 24.824, 15.291], radius: 3.7}
      - {center: [31.546, 25.881, 17.875], radius: 3.7}
      - {center: [35.694, 26.937, 20.459], radius: 3.7}
      - {center: [39.843, 27.994, 23.043], radius: 3.7}
      - {center: [43.991, 29.05, 25.626], radius: 3.7}
      - {center: [48.139, 30.107, 28.21], radius: 3.7}
      - {center: [21.139, 21.925, 16.849], radius: 3.7}
      - {center: [25.287, 22.982, 19.433], radius: 3.7}
      - {center: [29.436, 24.038, 22.017], radius: 3.7}
      - {center: [33.584, 25.095, 24.6], radius: 3.7}
      - {center: [46.029, 28.265, 32.352], radius: 3.7}
      - {center: [19.029, 20.083, 20.991], radius: 3.7}
      - {center: [23.177, 21.14, 23.574], radius: 3.7}
      - {center: [27.325, 22.196, 26.158], radius: 3.7}
      - {center: [31.473, 23.253, 28.742], radius: 3.7}
      - {center: [43.918, 26.422, 36.493], radius: 3.7}
      - {center: [16.918, 18.241, 25.132], radius: 3.7}
      - {center: [21.067, 19.297, 27.716], radius: 3.7}
      - {center: [25.215, 20.354, 30.3], radius: 3.7}
      - {center: [29.363, 21.411, 32.883], radius: 3.7}
      - {center: [33.511, 22.467, 35.467], radius: 3.7}
      - {center: [37.659, 23.524, 38.051], radius: 3.7}
      - {center: [41.808, 24.58, 40.635], radius: 3.7}
      - {center: [14.808, 16.399, 29.274], radius: 3.7}
      - {center: [18.956, 17.455, 31.857], radius: 3.7}
      - {center: [23.104, 18.512, 34.441], radius: 3.7}
      - {center: [27.253, 19.568, 37.025], radius: 3.7}
      - {center: [31.401, 20.625, 39.609], radius: 3.7}
      - {center: [35.549, 21.681, 42.193], radius: 3.7}
      - {center: [39.697, 22.738, 44.776], radius: 3.7}
    oracle: {waypoints: [[40.998, 6.727, 20.208], [25.75, 6.75, 10.75], [24.25, 8.25, 9.25], [22.25, 9.75, 9.25], [21.25, 12.25, 9.25], [16.25, 22.75, 12.75], [16.25, 24.25, 13.75], [16.25, 25.75, 15.25], [27.25, 36.75, 26.25], [28.972, 36.521, 27.333]], planned_length: 62.9025, driven_length: 62.227, optimal_time: 20.7423, step_limit: 125, oracle_steps: 74, min_clearance: 2.3935, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.514, average_visibility: 6.7069, dispersion: 1.7734, characteristic_dimension: 9.5567, tortuosity: 1.9113, trap_depth: 0.0015, score: 0.3267}
  - name: offset_walls3d-hard-018
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [44.684, 22.641, 37.907], heading: 2.942, pitch: 0.0}
    target: {center: [15.271, 16.601, 28.143], radius: 2.0}
    obstacles:
      - {center: [30.27, 20.272, 49.776], radius: 3.7}
      - {center: [31.661, 15.66, 48.438], radius: 3.7}
      - {center: [33.052, 11.047, 47.101], radius: 3.7}
      - {center: [34.443, 6.434, 45.763], radius: 3.7}
      - {center: [35.834, 1.822, 44.426], radius: 3.7}
      - {center: [28.658, 31.174, 47.887], radius: 3.7}
      - {center: [30.049, 26.561, 46.55], radius: 3.7}
      - {center: [31.44, 21.948, 45.213], radius: 3.7}
      - {center: [32.831, 17.336, 43.875], radius: 3.7}
      - {center: [34.223, 12.723, 42.538], radius: 3.7}
      - {center: [35.614, 8.111, 41.2], radius: 3.7}
      - {center: [37.005, 3.498, 39.863], radius: 3.7}
      - {center: [29.829, 32.85, 43.325], radius: 3.7}
      - {center: [31.22, 28.237, 41.987], radius: 3.7}
      - {center: [32.611, 23.624, 40.65], radius: 3.7}
      - {center: [34.002, 19.012, 39.312], radius: 3.7}
      - {center: [35.393, 14.399, 37.975], radius: 3.7}
      - {center: [36.784, 9.787, 36.637], radius: 3.7}
      - {center: [38.175, 5.174, 35.3], radius: 3.7}
      - {center: [30.999, 34.526, 38.762], radius: 3.7}
      - {center: [32.39, 29.913, 37.424], radius: 3.7}
      - {center: [33.781, 25.3, 36.087], radius: 3.7}
      - {center: [35.173, 20.688, 34.749], radius: 3.7}
      - {center: [36.564, 16.075, 33.412], radius: 3.7}
      - {center: [37.955, 11.463, 32.074], radius: 3.7}
      - {center: [39.346, 6.85, 30.737], radius: 3.7}
      - {center: [32.17, 36.202, 34.199], radius: 3.7}
      - {center: [33.561, 31.589, 32.861], radius: 3.7}
      - {center: [37.734, 17.751, 28.849], radius: 3.7}
      - {center: [39.125, 13.139, 27.511], radius: 3.7}
      - {center: [40.517, 8.526, 26.174], radius: 3.7}
      - {center: [33.34, 37.878, 29.636], radius: 3.7}
      - {center: [34.731, 33.265, 28.298], radius: 3.7}
      - {center: [38.905, 19.427, 24.286], radius: 3.7}
      - {center: [40.296, 14.815, 22.949], radius: 3.7}
      - {center: [41.687, 10.202, 21.611], radius: 3.7}
      - {center: [34.511, 39.554, 25.073], radius: 3.7}
      - {center: [35.902, 34.941, 23.735], radius: 3.7}
      - {center: [37.293, 30.329, 22.398], radius: 3.7}
      - {center: [38.684, 25.716, 21.06], radius: 3.7}
      - {center: [40.075, 21.104, 19.723], radius: 3.7}
      - {center: [41.467, 16.491, 18.386], radius: 3.7}
      - {center: [42.858, 11.878, 17.048], radius: 3.7}
      - {center: [17.24, 27.393, 49.049], radius: 3.7}
      - {center: [18.632, 22.781, 47.711], radius: 3.7}
      - {center: [20.023, 18.168, 46.374], radius: 3.7}
      - {center: [21.414, 13.555, 45.036], radius: 3.7}
      - {center: [22.805, 8.943, 43.699], radius: 3.7}
      - {center: [24.196, 4.33, 42.362], radius: 3.7}
      - {center: [18.411, 29.069, 44.486], radius: 3.7}
      - {center: [19.802, 24.457, 43.148], radius: 3.7}
      - {center: [21.193, 19.844, 41.811], radius: 3.7}
      - {center: [25.367, 6.006, 37.799], radius: 3.7}
      - {center: [26.758, 1.394, 36.461], radius: 3.7}
      - {center: [19.582, 30.745, 39.923], radius: 3.7}
      - {center: [20.973, 26.133, 38.585], radius: 3.7}
      - {center: [22.364, 21.52, 37.248], radius: 3.7}
      - {center: [26.537, 7.682, 33.236], radius: 3.7}
      - {center: [27.928, 3.07, 31.898], radius: 3.7}
      - {center: [20.752, 32.421, 35.36], radius: 3.7}
      - {center: [22.143, 27.809, 34.022], radius: 3.7}
      - {center: [23.534, 23.196, 32.685], radius: 3.7}
      - {center: [24.926, 18.584, 31.348], radius: 3.7}
      - {center: [26.317, 13.971, 30.01], radius: 3.7}
      - {center: [27.708, 9.359, 28.673], radius: 3.7}
      - {center: [29.099, 4.746, 27.335], radius: 3.7}
      - {center: [21.923, 34.098, 30.797], radius: 3.7}
      - {center: [23.314, 29.485, 29.46], radius: 3.7}
      - {center: [24.705, 24.872, 28.122], radius: 3.7}
      - {center: [26.096, 20.26, 26.785], radius: 3.7}
      - {center: [27.487, 15.647, 25.447], radius: 3.7}
      - {center: [28.878, 11.035, 24.11], radius: 3.7}
      - {center: [30.27, 6.422, 22.772], radius: 3.7}
      - {center: [23.093, 35.774, 26.234], radius: 3.7}
      - {center: [24.484, 31.161, 24.897], radius: 3.7}
      - {center: [25.876, 26.548, 23.559], radius: 3.7}
      - {center: [27.267, 21.936, 22.222], radius: 3.7}
      - {center: [28.658, 17.323, 20.884], radius: 3.7}
      - {center: [30.049, 12.711, 19.547], radius: 3.7}
      - {center: [31.44, 8.098, 18.209], radius: 3.7}
      - {center: [24.264, 37.45, 21.671], radius: 3.7}
      - {center: [25.655, 32.837, 20.334], radius: 3.7}
      - {center: [27.046, 28.225, 18.996], radius: 3.7}
      - {center: [28.437, 23.612, 17.659], radius: 3.7}
      - {center: [29.828, 18.999, 16.321], radius: 3.7}
      - {center: [31.22, 14.387, 14.984], radius: 3.7}
      - {center: [32.611, 9.774, 13.646], radius: 3.7}
    oracle: {waypoints: [[44.684, 22.641, 37.907], [35.75, 38.75, 38.75], [33.25, 40.75, 38.75], [29.25, 40.75, 38.25], [18.25, 38.25, 34.25], [15.25, 35.75, 31.25], [15.271, 16.601, 28.143]], planned_length: 61.9651, driven_length: 61.8571, optimal_time: 20.619, step_limit: 124, oracle_steps: 70, min_clearance: 2.4067, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.6392, dispersion: 1.5315, characteristic_dimension: 9.5209, tortuosity: 1.9625, trap_depth: 0.0209, score: 0.3268}
  - name: offset_walls3d-hard-019
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [40.625, 6.799, 25.325], heading: 2.281, pitch: 0.0}
    target: {center: [15.059, 26.881, 29.732], radius: 2.0}
    obstacles:
      - {center: [19.336, 2.831, 13.527], radius: 3.7}
      - {center: [22.365, 6.784, 13.088], radius: 3.7}
      - {center: [25.395, 10.737, 12.648], radius: 3.7}
      - {center: [28.425, 14.691, 12.209], radius: 3.7}
      - {center: [31.454, 18.644, 11.769], radius: 3.7}
      - {center: [34.484, 22.597, 11.33], radius: 3.7}
      - {center: [37.513, 26.551, 10.89], radius: 3.7}
      - {center: [20.136, 2.766, 18.462], radius: 3.7}
      - {center: [23.165, 6.72, 18.023], radius: 3.7}
      - {center: [26.195, 10.673, 17.583], radius: 3.7}
      - {center: [29.225, 14.626, 17.144], radius: 3.7}
      - {center: [32.254, 18.579, 16.704], radius: 3.7}
      - {center: [35.284, 22.533, 16.265], radius: 3.7}
      - {center: [38.313, 26.486, 15.825], radius: 3.7}
      - {center: [20.936, 2.702, 23.397], radius: 3.7}
      - {center: [30.025, 14.562, 22.079], radius: 3.7}
      - {center: [33.054, 18.515, 21.64], radius: 3.7}
      - {center: [36.084, 22.468, 21.2], radius: 3.7}
      - {center: [39.113, 26.422, 20.761], radius: 3.7}
      - {center: [21.736, 2.637, 28.333], radius: 3.7}
      - {center: [30.825, 14.497, 27.014], radius: 3.7}
      - {center: [33.854, 18.45, 26.575], radius: 3.7}
      - {center: [36.884, 22.404, 26.135], radius: 3.7}
      - {center: [39.914, 26.357, 25.696], radius: 3.7}
      - {center: [22.536, 2.573, 33.268], radius: 3.7}
      - {center: [25.566, 6.526, 32.828], radius: 3.7}
      - {center: [28.595, 10.479, 32.389], radius: 3.7}
      - {center: [31.625, 14.433, 31.949], radius: 3.7}
      - {center: [34.654, 18.386, 31.51], radius: 3.7}
      - {center: [37.684, 22.339, 31.07], radius: 3.7}
      - {center: [40.714, 26.292, 30.631], radius: 3.7}
      - {center: [23.336, 2.508, 38.203], radius: 3.7}
      - {center: [26.366, 6.462, 37.763], radius: 3.7}
      - {center: [29.395, 10.415, 37.324], radius: 3.7}
      - {center: [32.425, 14.368, 36.884], radius: 3.7}
      - {center: [35.454, 18.321, 36.445], radius: 3.7}
      - {center: [38.484, 22.275, 36.006], radius: 3.7}
      - {center: [41.514, 26.228, 35.566], radius: 3.7}
      - {center: [24.136, 2.444, 43.138], radius: 3.7}
      - {center: [27.166, 6.397, 42.699], radius: 3.7}
      - {center: [30.195, 10.35, 42.259], radius: 3.7}
      - {center: [33.225, 14.304, 41.82], radius: 3.7}
      - {center: [36.255, 18.257, 41.38], radius: 3.7}
      - {center: [39.284, 22.21, 40.941], radius: 3.7}
      - {center: [42.314, 26.163, 40.501], radius: 3.7}
      - {center: [10.764, 9.564, 15.005], radius: 3.7}
      - {center: [13.793, 13.518, 14.565], radius: 3.7}
      - {center: [16.823, 17.471, 14.126], radius: 3.7}
      - {center: [19.853, 21.424, 13.686], radius: 3.7}
      - {center: [22.882, 25.377, 13.247], radius: 3.7}
      - {center: [25.912, 29.331, 12.807], radius: 3.7}
      - {center: [28.941, 33.284, 12.368], radius: 3.7}
      - {center: [11.564, 9.5, 19.94], radius: 3.7}
      - {center: [14.593, 13.453, 19.5], radius: 3.7}
      - {center: [17.623, 17.406, 19.061], radius: 3.7}
      - {center: [20.653, 21.36, 18.622], radius: 3.7}
      - {center: [23.682, 25.313, 18.182], radius: 3.7}
      - {center: [26.712, 29.266, 17.743], radius: 3.7}
      - {center: [29.741, 33.219, 17.303], radius: 3.7}
      - {center: [12.364, 9.435, 24.875], radius: 3.7}
      - {center: [15.394, 13.389, 24.436], radius: 3.7}
      - {center: [18.423, 17.342, 23.996], radius: 3.7}
      - {center: [21.453, 21.295, 23.557], radius: 3.7}
      - {center: [24.482, 25.248, 23.117], radius: 3.7}
      - {center: [27.512, 29.202, 22.678], radius: 3.7}
      - {center: [30.542, 33.155, 22.238], radius: 3.7}
      - {center: [13.164, 9.371, 29.81], radius: 3.7}
      - {center: [16.194, 13.324, 29.371], radius: 3.7}
      - {center: [19.223, 17.277, 28.931], radius: 3.7}
      - {center: [22.253, 21.231, 28.492], radius: 3.7}
      - {center: [31.342, 33.09, 27.173], radius: 3.7}
      - {center: [13.964, 9.306, 34.745], radius: 3.7}
      - {center: [16.994, 13.259, 34.306], radius: 3.7}
      - {center: [20.023, 17.213, 33.866], radius: 3.7}
      - {center: [23.053, 21.166, 33.427], radius: 3.7}
      - {center: [32.142, 33.026, 32.109], radius: 3.7}
      - {center: [14.764, 9.242, 39.681], radius: 3.7}
      - {center: [17.794, 13.195, 39.241], radius: 3.7}
      - {center: [20.823, 17.148, 38.802], radius: 3.7}
      - {center: [23.853, 21.101, 38.362], radius: 3.7}
      - {center: [26.883, 25.055, 37.923], radius: 3.7}
      - {center: [29.912, 29.008, 37.483], radius: 3.7}
      - {center: [32.942, 32.961, 37.044], radius: 3.7}
      - {center: [15.564, 9.177, 44.616], radius: 3.7}
      - {center: [18.594, 13.13, 44.176], radius: 3.7}
      - {center: [21.623, 17.084, 43.737], radius: 3.7}
      - {center: [24.653, 21.037, 43.297], radius: 3.7}
      - {center: [27.683, 24.99, 42.858], radius: 3.7}
      - {center: [30.712, 28.944, 42.418], radius: 3.7}
      - {center: [33.742, 32.897, 41.979], radius: 3.7}
    oracle: {waypoints: [[40.625, 6.799, 25.325], [46.25, 25.75, 27.75], [46.25, 28.25, 27.75], [43.75, 31.25, 27.75], [34.25, 38.25, 29.25], [32.25, 39.25, 29.75], [28.25, 38.25, 29.75], [15.059, 26.881, 29.732]], planned_length: 62.0455, driven_length: 61.6607, optimal_time: 20.5536, step_limit: 124, oracle_steps: 69, min_clearance: 2.3648, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.6527, dispersion: 1.6507, characteristic_dimension: 6.6163, tortuosity: 1.8912, trap_depth: 0.4564, score: 0.3803}
  - name: offset_walls3d-hard-020
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [14.156, 7.162, 8.069], heading: 1.457, pitch: 0.0}
    target: {center: [24.069, 36.638, 17.207], radius: 2.0}
    obstacles:
      - {center: [30.755, 12.635, 3.466], radius: 3.7}
      - {center: [31.081, 11.058, 8.199], radius: 3.7}
      - {center: [31.408, 9.481, 12.933], radius: 3.7}
      - {center: [31.734, 7.904, 17.666], radius: 3.7}
      - {center: [32.061, 6.326, 22.4], radius: 3.7}
      - {center: [26.006, 13.991, 4.245], radius: 3.7}
      - {center: [26.332, 12.414, 8.979], radius: 3.7}
      - {center: [26.659, 10.836, 13.712], radius: 3.7}
      - {center: [26.985, 9.259, 18.445], radius: 3.7}
      - {center: [27.312, 7.682, 23.179], radius: 3.7}
      - {center: [20.93, 16.924, 0.291], radius: 3.7}
      - {center: [21.256, 15.347, 5.024], radius: 3.7}
      - {center: [21.583, 13.769, 9.758], radius: 3.7}
      - {center: [21.909, 12.192, 14.491], radius: 3.7}
      - {center: [22.236, 10.615, 19.225], radius: 3.7}
      - {center: [22.562, 9.037, 23.958], radius: 3.7}
      - {center: [16.181, 18.279, 1.07], radius: 3.7}
      - {center: [16.507, 16.702, 5.804], radius: 3.7}
      - {center: [16.834, 15.125, 10.537], radius: 3.7}
      - {center: [17.16, 13.548, 15.271], radius: 3.7}
      - {center: [17.487, 11.97, 20.004], radius: 3.7}
      - {center: [17.813, 10.393, 24.738], radius: 3.7}
      - {center: [11.431, 19.635, 1.85], radius: 3.7}
      - {center: [12.411, 14.903, 16.05], radius: 3.7}
      - {center: [12.737, 13.326, 20.783], radius: 3.7}
      - {center: [13.064, 11.749, 25.517], radius: 3.7}
      - {center: [6.682, 20.991, 2.629], radius: 3.7}
      - {center: [7.662, 16.259, 16.829], radius: 3.7}
      - {center: [7.988, 14.682, 21.563], radius: 3.7}
      - {center: [8.315, 13.104, 26.296], radius: 3.7}
      - {center: [1.933, 22.346, 3.408], radius: 3.7}
      - {center: [2.259, 20.769, 8.142], radius: 3.7}
      - {center: [2.586, 19.192, 12.875], radius: 3.7}
      - {center: [2.913, 17.614, 17.609], radius: 3.7}
      - {center: [3.239, 16.037, 22.342], radius: 3.7}
      - {center: [3.566, 14.46, 27.076], radius: 3.7}
      - {center: [33.792, 24.216, 1.834], radius: 3.7}
      - {center: [34.119, 22.639, 6.567], radius: 3.7}
      - {center: [34.445, 21.061, 11.3], radius: 3.7}
      - {center: [34.772, 19.484, 16.034], radius: 3.7}
      - {center: [35.098, 17.907, 20.767], radius: 3.7}
      - {center: [35.425, 16.33, 25.501], radius: 3.7}
      - {center: [29.043, 25.572, 2.613], radius: 3.7}
      - {center: [29.37, 23.994, 7.346], radius: 3.7}
      - {center: [30.349, 19.262, 21.547], radius: 3.7}
      - {center: [30.676, 17.685, 26.28], radius: 3.7}
      - {center: [24.294, 26.927, 3.392], radius: 3.7}
      - {center: [24.62, 25.35, 8.126], radius: 3.7}
      - {center: [25.6, 20.618, 22.326], radius: 3.7}
      - {center: [25.927, 19.041, 27.059], radius: 3.7}
      - {center: [19.545, 28.283, 4.172], radius: 3.7}
      - {center: [19.871, 26.705, 8.905], radius: 3.7}
      - {center: [20.198, 25.128, 13.638], radius: 3.7}
      - {center: [20.524, 23.551, 18.372], radius: 3.7}
      - {center: [20.851, 21.974, 23.105], radius: 3.7}
      - {center: [21.177, 20.396, 27.839], radius: 3.7}
      - {center: [14.469, 31.216, 0.217], radius: 3.7}
      - {center: [14.796, 29.638, 4.951], radius: 3.7}
      - {center: [15.122, 28.061, 9.684], radius: 3.7}
      - {center: [15.449, 26.484, 14.418], radius: 3.7}
      - {center: [15.775, 24.906, 19.151], radius: 3.7}
      - {center: [16.102, 23.329, 23.885], radius: 3.7}
      - {center: [16.428, 21.752, 28.618], radius: 3.7}
      - {center: [9.72, 32.571, 0.997], radius: 3.7}
      - {center: [10.046, 30.994, 5.73], radius: 3.7}
      - {center: [10.373, 29.417, 10.464], radius: 3.7}
      - {center: [10.699, 27.839, 15.197], radius: 3.7}
      - {center: [11.026, 26.262, 19.931], radius: 3.7}
      - {center: [11.352, 24.685, 24.664], radius: 3.7}
      - {center: [11.679, 23.108, 29.397], radius: 3.7}
      - {center: [4.971, 33.927, 1.776], radius: 3.7}
      - {center: [5.297, 32.35, 6.51], radius: 3.7}
      - {center: [5.624, 30.772, 11.243], radius: 3.7}
      - {center: [5.95, 29.195, 15.976], radius: 3.7}
      - {center: [6.277, 27.618, 20.71], radius: 3.7}
      - {center: [6.603, 26.04, 25.443], radius: 3.7}
      - {center: [6.93, 24.463, 30.177], radius: 3.7}
    oracle: {waypoints: [[14.156, 7.162, 8.069], [31.25, 4.75, 8.75], [33.75, 4.75, 8.75], [35.75, 6.75, 9.25], [37.25, 8.25, 10.75], [40.75, 19.75, 13.75], [40.25, 22.25, 13.75], [38.75, 24.25, 15.25], [24.069, 36.638, 17.207]], planned_length: 62.4103, driven_length: 61.8309, optimal_time: 20.6103, step_limit: 124, oracle_steps: 74, min_clearance: 2.3103, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.6071, dispersion: 1.6653, characteristic_dimension: 7.3998, tortuosity: 1.9255, trap_depth: 0.7401, score: 0.3781}
  - name: offset_walls3d-hard-021
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [18.851, 13.036, 37.817], heading: 0.686, pitch: 0.0}
    target: {center: [44.961, 26.462, 29.167], radius: 2.0}
    obstacles:
      - {center: [16.332, 26.531, 19.309], radius: 3.7}
      - {center: [18.749, 22.19, 19.867], radius: 3.7}
      - {center: [21.166, 17.849, 20.425], radius: 3.7}
      - {center: [23.584, 13.508, 20.982], radius: 3.7}
      - {center: [26.001, 9.166, 21.54], radius: 3.7}
      - {center: [28.418, 4.825, 22.098], radius: 3.7}
      - {center: [30.835, 0.484, 22.656], radius: 3.7}
      - {center: [17.314, 27.69, 24.072], radius: 3.7}
      - {center: [19.732, 23.349, 24.63], radius: 3.7}
      - {center: [26.983, 10.325, 26.304], radius: 3.7}
      - {center: [29.4, 5.984, 26.862], radius: 3.7}
      - {center: [31.817, 1.643, 27.42], radius: 3.7}
      - {center: [18.297, 28.849, 28.836], radius: 3.7}
      - {center: [20.714, 24.508, 29.394], radius: 3.7}
      - {center: [27.965, 11.484, 31.067], radius: 3.7}
      - {center: [30.382, 7.143, 31.625], radius: 3.7}
      - {center: [32.799, 2.802, 32.183], radius: 3.7}
      - {center: [19.279, 30.008, 33.6], radius: 3.7}
      - {center: [21.696, 25.667, 34.157], radius: 3.7}
      - {center: [24.113, 21.326, 34.715], radius: 3.7}
      - {center: [26.53, 16.985, 35.273], radius: 3.7}
      - {center: [28.947, 12.643, 35.831], radius: 3.7}
      - {center: [31.364, 8.302, 36.389], radius: 3.7}
      - {center: [33.782, 3.961, 36.947], radius: 3.7}
      - {center: [20.261, 31.167, 38.363], radius: 3.7}
      - {center: [22.678, 26.826, 38.921], radius: 3.7}
      - {center: [25.095, 22.485, 39.479], radius: 3.7}
      - {center: [27.512, 18.144, 40.037], radius: 3.7}
      - {center: [29.93, 13.802, 40.595], radius: 3.7}
      - {center: [32.347, 9.461, 41.153], radius: 3.7}
      - {center: [34.764, 5.12, 41.71], radius: 3.7}
      - {center: [21.243, 32.326, 43.127], radius: 3.7}
      - {center: [23.66, 27.985, 43.685], radius: 3.7}
      - {center: [26.077, 23.644, 44.243], radius: 3.7}
      - {center: [28.495, 19.303, 44.8], radius: 3.7}
      - {center: [30.912, 14.961, 45.358], radius: 3.7}
      - {center: [33.329, 10.62, 45.916], radius: 3.7}
      - {center: [35.746, 6.279, 46.474], radius: 3.7}
      - {center: [22.225, 33.485, 47.89], radius: 3.7}
      - {center: [24.643, 29.144, 48.448], radius: 3.7}
      - {center: [27.06, 24.803, 49.006], radius: 3.7}
      - {center: [29.477, 20.462, 49.564], radius: 3.7}
      - {center: [25.716, 31.356, 16.2], radius: 3.7}
      - {center: [28.133, 27.015, 16.758], radius: 3.7}
      - {center: [30.55, 22.674, 17.316], radius: 3.7}
      - {center: [32.967, 18.333, 17.874], radius: 3.7}
      - {center: [35.384, 13.992, 18.431], radius: 3.7}
      - {center: [37.802, 9.65, 18.989], radius: 3.7}
      - {center: [40.219, 5.309, 19.547], radius: 3.7}
      - {center: [26.698, 32.516, 20.964], radius: 3.7}
      - {center: [29.115, 28.174, 21.521], radius: 3.7}
      - {center: [31.532, 23.833, 22.079], radius: 3.7}
      - {center: [33.949, 19.492, 22.637], radius: 3.7}
      - {center: [36.367, 15.151, 23.195], radius: 3.7}
      - {center: [38.784, 10.809, 23.753], radius: 3.7}
      - {center: [41.201, 6.468, 24.311], radius: 3.7}
      - {center: [27.68, 33.675, 25.727], radius: 3.7}
      - {center: [30.097, 29.333, 26.285], radius: 3.7}
      - {center: [32.515, 24.992, 26.843], radius: 3.7}
      - {center: [34.932, 20.651, 27.401], radius: 3.7}
      - {center: [37.349, 16.31, 27.959], radius: 3.7}
      - {center: [39.766, 11.968, 28.517], radius: 3.7}
      - {center: [42.183, 7.627, 29.074], radius: 3.7}
      - {center: [28.662, 34.834, 30.491], radius: 3.7}
      - {center: [31.08, 30.492, 31.049], radius: 3.7}
      - {center: [33.497, 26.151, 31.607], radius: 3.7}
      - {center: [35.914, 21.81, 32.164], radius: 3.7}
      - {center: [38.331, 17.469, 32.722], radius: 3.7}
      - {center: [40.748, 13.127, 33.28], radius: 3.7}
      - {center: [43.165, 8.786, 33.838], radius: 3.7}
      - {center: [29.645, 35.993, 35.254], radius: 3.7}
      - {center: [32.062, 31.651, 35.812], radius: 3.7}
      - {center: [34.479, 27.31, 36.37], radius: 3.7}
      - {center: [41.73, 14.286, 38.044], radius: 3.7}
      - {center: [44.147, 9.945, 38.602], radius: 3.7}
      - {center: [30.627, 37.152, 40.018], radius: 3.7}
      - {center: [33.044, 32.81, 40.576], radius: 3.7}
      - {center: [35.461, 28.469, 41.134], radius: 3.7}
      - {center: [42.713, 15.445, 42.807], radius: 3.7}
      - {center: [45.13, 11.104, 43.365], radius: 3.7}
      - {center: [31.609, 38.311, 44.782], radius: 3.7}
      - {center: [34.026, 33.969, 45.34], radius: 3.7}
      - {center: [36.443, 29.628, 45.897], radius: 3.7}
      - {center: [38.86, 25.287, 46.455], radius: 3.7}
      - {center: [41.278, 20.946, 47.013], radius: 3.7}
      - {center: [43.695, 16.604, 47.571], radius: 3.7}
      - {center: [46.112, 12.263, 48.129], radius: 3.7}
    oracle: {waypoints: [[18.851, 13.036, 37.817], [14.25, 29.25, 37.25], [13.75, 32.25, 36.75], [15.75, 34.75, 35.75], [17.25, 36.25, 34.25], [26.25, 40.25, 28.25], [28.25, 40.25, 27.25], [30.25, 40.25, 27.25], [32.25, 38.75, 27.25], [44.961, 26.462, 29.167]], planned_length: 61.9498, driven_length: 61.6985, optimal_time: 20.5662, step_limit: 124, oracle_steps: 70, min_clearance: 2.4264, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.6685, dispersion: 1.5127, characteristic_dimension: 9.6132, tortuosity: 2.024, trap_depth: 0.5675, score: 0.3401}
  - name: offset_walls3d-hard-022
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 126
    start: {position: [40.968, 13.634, 20.063], heading: 2.767, pitch: 0.0}
    target: {center: [9.69, 30.229, 21.623], radius: 2.0}
    obstacles:
      - {center: [38.711, 36.888, 29.027], radius: 3.7}
      - {center: [36.605, 32.747, 30.875], radius: 3.7}
      - {center: [34.5, 28.605, 32.723], radius: 3.7}
      - {center: [32.395, 24.463, 34.57], radius: 3.7}
      - {center: [30.289, 20.322, 36.418], radius: 3.7}
      - {center: [28.184, 16.18, 38.265], radius: 3.7}
      - {center: [26.079, 12.038, 40.113], radius: 3.7}
      - {center: [37.663, 35.351, 24.386], radius: 3.7}
      - {center: [35.558, 31.209, 26.234], radius: 3.7}
      - {center: [33.453, 27.067, 28.082], radius: 3.7}
      - {center: [31.347, 22.925, 29.929], radius: 3.7}
      - {center: [29.242, 18.784, 31.777], radius: 3.7}
      - {center: [27.137, 14.642, 33.625], radius: 3.7}
      - {center: [25.031, 10.5, 35.472], radius: 3.7}
      - {center: [36.616, 33.813, 19.746], radius: 3.7}
      - {center: [30.3, 21.388, 25.288], radius: 3.7}
      - {center: [28.195, 17.246, 27.136], radius: 3.7}
      - {center: [26.089, 13.104, 28.984], radius: 3.7}
      - {center: [23.984, 8.962, 30.831], radius: 3.7}
      - {center: [35.568, 32.275, 15.105], radius: 3.7}
      - {center: [29.252, 19.85, 20.648], radius: 3.7}
      - {center: [27.147, 15.708, 22.495], radius: 3.7}
      - {center: [25.042, 11.566, 24.343], radius: 3.7}
      - {center: [22.936, 7.424, 26.19], radius: 3.7}
      - {center: [34.521, 30.737, 10.464], radius: 3.7}
      - {center: [32.416, 26.595, 12.311], radius: 3.7}
      - {center: [30.31, 22.454, 14.159], radius: 3.7}
      - {center: [28.205, 18.312, 16.007], radius: 3.7}
      - {center: [26.1, 14.17, 17.854], radius: 3.7}
      - {center: [23.994, 10.028, 19.702], radius: 3.7}
      - {center: [21.889, 5.887, 21.55], radius: 3.7}
      - {center: [33.473, 29.199, 5.823], radius: 3.7}
      - {center: [31.368, 25.057, 7.671], radius: 3.7}
      - {center: [29.263, 20.916, 9.518], radius: 3.7}
      - {center: [27.158, 16.774, 11.366], radius: 3.7}
      - {center: [25.052, 12.632, 13.213], radius: 3.7}
      - {center: [22.947, 8.49, 15.061], radius: 3.7}
      - {center: [20.842, 4.349, 16.909], radius: 3.7}
      - {center: [32.426, 27.661, 1.182], radius: 3.7}
      - {center: [30.321, 23.52, 3.03], radius: 3.7}
      - {center: [28.215, 19.378, 4.877], radius: 3.7}
      - {center: [26.11, 15.236, 6.725], radius: 3.7}
      - {center: [24.005, 11.094, 8.573], radius: 3.7}
      - {center: [21.899, 6.953, 10.42], radius: 3.7}
      - {center: [19.794, 2.811, 12.268], radius: 3.7}
      - {center: [29.003, 42.039, 29.512], radius: 3.7}
      - {center: [26.898, 37.897, 31.359], radius: 3.7}
      - {center: [24.792, 33.756, 33.207], radius: 3.7}
      - {center: [22.687, 29.614, 35.054], radius: 3.7}
      - {center: [20.582, 25.472, 36.902], radius: 3.7}
      - {center: [18.477, 21.33, 38.75], radius: 3.7}
      - {center: [16.371, 17.189, 40.597], radius: 3.7}
      - {center: [27.956, 40.501, 24.871], radius: 3.7}
      - {center: [25.85, 36.359, 26.718], radius: 3.7}
      - {center: [23.745, 32.218, 28.566], radius: 3.7}
      - {center: [21.64, 28.076, 30.414], radius: 3.7}
      - {center: [19.534, 23.934, 32.261], radius: 3.7}
      - {center: [17.429, 19.792, 34.109], radius: 3.7}
      - {center: [15.324, 15.651, 35.956], radius: 3.7}
      - {center: [26.908, 38.963, 20.23], radius: 3.7}
      - {center: [24.803, 34.822, 22.077], radius: 3.7}
      - {center: [22.698, 30.68, 23.925], radius: 3.7}
      - {center: [20.592, 26.538, 25.773], radius: 3.7}
      - {center: [18.487, 22.396, 27.62], radius: 3.7}
      - {center: [16.382, 18.255, 29.468], radius: 3.7}
      - {center: [14.276, 14.113, 31.316], radius: 3.7}
      - {center: [25.861, 37.425, 15.589], radius: 3.7}
      - {center: [23.755, 33.284, 17.437], radius: 3.7}
      - {center: [21.65, 29.142, 19.284], radius: 3.7}
      - {center: [19.545, 25.0, 21.132], radius: 3.7}
      - {center: [13.229, 12.575, 26.675], radius: 3.7}
      - {center: [24.813, 35.888, 10.948], radius: 3.7}
      - {center: [22.708, 31.746, 12.796], radius: 3.7}
      - {center: [20.603, 27.604, 14.643], radius: 3.7}
      - {center: [18.497, 23.462, 16.491], radius: 3.7}
      - {center: [12.181, 11.037, 22.034], radius: 3.7}
      - {center: [23.766, 34.35, 6.307], radius: 3.7}
      - {center: [21.661, 30.208, 8.155], radius: 3.7}
      - {center: [19.555, 26.066, 10.002], radius: 3.7}
      - {center: [17.45, 21.924, 11.85], radius: 3.7}
      - {center: [15.345, 17.783, 13.698], radius: 3.7}
      - {center: [13.239, 13.641, 15.545], radius: 3.7}
      - {center: [11.134, 9.499, 17.393], radius: 3.7}
      - {center: [22.718, 32.812, 1.666], radius: 3.7}
      - {center: [20.613, 28.67, 3.514], radius: 3.7}
      - {center: [18.508, 24.528, 5.362], radius: 3.7}
      - {center: [16.402, 20.387, 7.209], radius: 3.7}
      - {center: [14.297, 16.245, 9.057], radius: 3.7}
      - {center: [12.192, 12.103, 10.904], radius: 3.7}
      - {center: [10.087, 7.961, 12.752], radius: 3.7}
    oracle: {waypoints: [[40.968, 13.634, 20.063], [40.75, 32.25, 11.25], [39.75, 35.25, 11.25], [37.25, 37.25, 11.25], [26.25, 42.25, 11.25], [23.25, 42.25, 11.25], [21.25, 40.75, 12.75], [9.69, 30.229, 21.623]], planned_length: 62.934, driven_length: 62.5561, optimal_time: 20.852, step_limit: 126, oracle_steps: 71, min_clearance: 2.3171, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.532, average_visibility: 6.6991, dispersion: 1.2385, characteristic_dimension: 9.6259, tortuosity: 1.7757, trap_depth: 0.0688, score: 0.3091}
  - name: offset_walls3d-hard-023
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [10.769, 41.114, 28.41], heading: 0.198, pitch: 0.0}
    target: {center: [43.261, 32.34, 34.867], radius: 2.0}
    obstacles:
      - {center: [16.694, 19.492, 21.691], radius: 3.7}
      - {center: [16.303, 21.426, 26.285], radius: 3.7}
      - {center: [15.912, 23.36, 30.88], radius: 3.7}
      - {center: [15.522, 25.294, 35.474], radius: 3.7}
      - {center: [15.131, 27.228, 40.068], radius: 3.7}
      - {center: [14.74, 29.162, 44.662], radius: 3.7}
      - {center: [14.35, 31.096, 49.257], radius: 3.7}
      - {center: [18.235, 23.922, 19.958], radius: 3.7}
      - {center: [17.062, 29.724, 33.74], radius: 3.7}
      - {center: [16.672, 31.658, 38.334], radius: 3.7}
      - {center: [16.281, 33.592, 42.929], radius: 3.7}
      - {center: [15.89, 35.526, 47.523], radius: 3.7}
      - {center: [19.775, 28.351, 18.224], radius: 3.7}
      - {center: [18.212, 36.087, 36.601], radius: 3.7}
      - {center: [17.822, 38.021, 41.195], radius: 3.7}
      - {center: [17.431, 39.955, 45.789], radius: 3.7}
      - {center: [21.316, 32.781, 16.49], radius: 3.7}
      - {center: [20.925, 34.715, 21.085], radius: 3.7}
      - {center: [20.144, 38.583, 30.273], radius: 3.7}
      - {center: [19.753, 40.517, 34.867], radius: 3.7}
      - {center: [19.363, 42.451, 39.461], radius: 3.7}
      - {center: [18.972, 44.385, 44.056], radius: 3.7}
      - {center: [22.857, 37.21, 14.757], radius: 3.7}
      - {center: [22.466, 39.144, 19.351], radius: 3.7}
      - {center: [22.075, 41.078, 23.945], radius: 3.7}
      - {center: [21.685, 43.012, 28.539], radius: 3.7}
      - {center: [21.294, 44.946, 33.134], radius: 3.7}
      - {center: [20.903, 46.88, 37.728], radius: 3.7}
      - {center: [20.513, 48.814, 42.322], radius: 3.7}
      - {center: [24.398, 41.64, 13.023], radius: 3.7}
      - {center: [24.007, 43.574, 17.617], radius: 3.7}
      - {center: [23.616, 45.508, 22.211], radius: 3.7}
      - {center: [23.225, 47.442, 26.806], radius: 3.7}
      - {center: [22.835, 49.376, 31.4], radius: 3.7}
      - {center: [25.938, 46.069, 11.289], radius: 3.7}
      - {center: [25.548, 48.003, 15.884], radius: 3.7}
      - {center: [25.157, 49.937, 20.478], radius: 3.7}
      - {center: [27.123, 16.675, 23.764], radius: 3.7}
      - {center: [26.732, 18.609, 28.358], radius: 3.7}
      - {center: [26.342, 20.544, 32.952], radius: 3.7}
      - {center: [25.951, 22.478, 37.547], radius: 3.7}
      - {center: [25.56, 24.412, 42.141], radius: 3.7}
      - {center: [25.17, 26.346, 46.735], radius: 3.7}
      - {center: [28.664, 21.105, 22.03], radius: 3.7}
      - {center: [28.273, 23.039, 26.624], radius: 3.7}
      - {center: [27.882, 24.973, 31.219], radius: 3.7}
      - {center: [27.492, 26.907, 35.813], radius: 3.7}
      - {center: [27.101, 28.841, 40.407], radius: 3.7}
      - {center: [26.71, 30.775, 45.001], radius: 3.7}
      - {center: [26.32, 32.709, 49.596], radius: 3.7}
      - {center: [30.205, 25.535, 20.297], radius: 3.7}
      - {center: [29.814, 27.469, 24.891], radius: 3.7}
      - {center: [29.423, 29.403, 29.485], radius: 3.7}
      - {center: [29.033, 31.337, 34.079], radius: 3.7}
      - {center: [28.642, 33.271, 38.673], radius: 3.7}
      - {center: [28.251, 35.205, 43.268], radius: 3.7}
      - {center: [27.86, 37.139, 47.862], radius: 3.7}
      - {center: [31.745, 29.964, 18.563], radius: 3.7}
      - {center: [31.355, 31.898, 23.157], radius: 3.7}
      - {center: [30.964, 33.832, 27.751], radius: 3.7}
      - {center: [30.573, 35.766, 32.346], radius: 3.7}
      - {center: [29.792, 39.634, 41.534], radius: 3.7}
      - {center: [29.401, 41.568, 46.128], radius: 3.7}
      - {center: [33.286, 34.394, 16.829], radius: 3.7}
      - {center: [32.895, 36.328, 21.424], radius: 3.7}
      - {center: [32.505, 38.262, 26.018], radius: 3.7}
      - {center: [30.942, 45.998, 44.395], radius: 3.7}
      - {center: [34.827, 38.823, 15.096], radius: 3.7}
      - {center: [34.436, 40.757, 19.69], radius: 3.7}
      - {center: [34.046, 42.691, 24.284], radius: 3.7}
      - {center: [33.655, 44.625, 28.878], radius: 3.7}
      - {center: [36.368, 43.253, 13.362], radius: 3.7}
      - {center: [35.977, 45.187, 17.956], radius: 3.7}
      - {center: [35.586, 47.121, 22.55], radius: 3.7}
      - {center: [35.196, 49.055, 27.145], radius: 3.7}
    oracle: {waypoints: [[10.769, 41.114, 28.41], [9.75, 22.75, 32.75], [11.25, 20.75, 34.25], [13.25, 19.25, 35.25], [25.25, 16.25, 37.75], [28.25, 16.25, 37.75], [31.25, 18.75, 36.75], [43.261, 32.34, 34.867]], planned_length: 62.3905, driven_length: 61.5708, optimal_time: 20.5236, step_limit: 124, oracle_steps: 71, min_clearance: 2.504, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5127, average_visibility: 6.6745, dispersion: 1.4343, characteristic_dimension: 9.5351, tortuosity: 1.8206, trap_depth: 0.1425, score: 0.3198}
  - name: offset_walls3d-hard-024
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 130
    start: {position: [12.64, 42.41, 44.196], heading: -1.797, pitch: 0.0}
    target: {center: [17.568, 9.136, 32.098], radius: 2.0}
    obstacles:
      - {center: [21.415, 38.055, 21.323], radius: 3.7}
      - {center: [16.948, 36.733, 23.141], radius: 3.7}
      - {center: [12.482, 35.411, 24.958], radius: 3.7}
      - {center: [8.015, 34.088, 26.776], radius: 3.7}
      - {center: [3.549, 32.766, 28.593], radius: 3.7}
      - {center: [23.554, 36.794, 25.663], radius: 3.7}
      - {center: [19.087, 35.472, 27.481], radius: 3.7}
      - {center: [14.621, 34.15, 29.298], radius: 3.7}
      - {center: [10.155, 32.827, 31.115], radius: 3.7}
      - {center: [5.688, 31.505, 32.933], radius: 3.7}
      - {center: [1.222, 30.183, 34.75], radius: 3.7}
      - {center: [25.693, 35.533, 30.003], radius: 3.7}
      - {center: [21.227, 34.211, 31.82], radius: 3.7}
      - {center: [16.76, 32.889, 33.638], radius: 3.7}
      - {center: [12.294, 31.566, 35.455], radius: 3.7}
      - {center: [7.827, 30.244, 37.273], radius: 3.7}
      - {center: [3.361, 28.922, 39.09], radius: 3.7}
      - {center: [27.832, 34.272, 34.343], radius: 3.7}
      - {center: [23.366, 32.95, 36.16], radius: 3.7}
      - {center: [18.899, 31.628, 37.978], radius: 3.7}
      - {center: [14.433, 30.305, 39.795], radius: 3.7}
      - {center: [9.967, 28.983, 41.612], radius: 3.7}
      - {center: [5.5, 27.661, 43.43], radius: 3.7}
      - {center: [1.034, 26.339, 45.247], radius: 3.7}
      - {center: [29.971, 33.011, 38.683], radius: 3.7}
      - {center: [25.505, 31.689, 40.5], radius: 3.7}
      - {center: [21.039, 30.367, 42.317], radius: 3.7}
      - {center: [7.639, 26.4, 47.77], radius: 3.7}
      - {center: [3.173, 25.078, 49.587], radius: 3.7}
      - {center: [32.11, 31.75, 43.022], radius: 3.7}
      - {center: [27.644, 30.428, 44.84], radius: 3.7}
      - {center: [23.178, 29.106, 46.657], radius: 3.7}
      - {center: [34.25, 30.489, 47.362], radius: 3.7}
      - {center: [29.783, 29.167, 49.18], radius: 3.7}
      - {center: [22.931, 27.816, 17.601], radius: 3.7}
      - {center: [18.465, 26.494, 19.418], radius: 3.7}
      - {center: [13.998, 25.171, 21.236], radius: 3.7}
      - {center: [9.532, 23.849, 23.053], radius: 3.7}
      - {center: [5.066, 22.527, 24.87], radius: 3.7}
      - {center: [0.599, 21.205, 26.688], radius: 3.7}
      - {center: [25.07, 26.555, 21.941], radius: 3.7}
      - {center: [20.604, 25.233, 23.758], radius: 3.7}
      - {center: [7.205, 21.266, 29.21], radius: 3.7}
      - {center: [2.738, 19.944, 31.027], radius: 3.7}
      - {center: [27.21, 25.294, 26.28], radius: 3.7}
      - {center: [22.743, 23.972, 28.098], radius: 3.7}
      - {center: [9.344, 20.005, 33.55], radius: 3.7}
      - {center: [4.877, 18.683, 35.367], radius: 3.7}
      - {center: [0.411, 17.36, 37.185], radius: 3.7}
      - {center: [29.349, 24.033, 30.62], radius: 3.7}
      - {center: [24.882, 22.711, 32.438], radius: 3.7}
      - {center: [20.416, 21.388, 34.255], radius: 3.7}
      - {center: [15.949, 20.066, 36.072], radius: 3.7}
      - {center: [11.483, 18.744, 37.89], radius: 3.7}
      - {center: [7.017, 17.422, 39.707], radius: 3.7}
      - {center: [2.55, 16.099, 41.524], radius: 3.7}
      - {center: [31.488, 22.772, 34.96], radius: 3.7}
      - {center: [27.021, 21.45, 36.777], radius: 3.7}
      - {center: [22.555, 20.127, 38.595], radius: 3.7}
      - {center: [18.089, 18.805, 40.412], radius: 3.7}
      - {center: [13.622, 17.483, 42.229], radius: 3.7}
      - {center: [9.156, 16.161, 44.047], radius: 3.7}
      - {center: [4.689, 14.839, 45.864], radius: 3.7}
      - {center: [33.627, 21.511, 39.3], radius: 3.7}
      - {center: [29.161, 20.189, 41.117], radius: 3.7}
      - {center: [24.694, 18.866, 42.935], radius: 3.7}
      - {center: [20.228, 17.544, 44.752], radius: 3.7}
      - {center: [15.761, 16.222, 46.569], radius: 3.7}
      - {center: [11.295, 14.9, 48.387], radius: 3.7}
      - {center: [35.766, 20.25, 43.64], radius: 3.7}
      - {center: [31.3, 18.928, 45.457], radius: 3.7}
      - {center: [26.833, 17.605, 47.274], radius: 3.7}
      - {center: [22.367, 16.283, 49.092], radius: 3.7}
    oracle: {waypoints: [[12.64, 42.41, 44.196], [27.75, 41.75, 29.25], [30.25, 39.25, 26.75], [31.75, 25.75, 21.75], [31.25, 23.25, 21.75], [29.25, 21.25, 21.75], [17.568, 9.136, 32.098]], planned_length: 65.2015, driven_length: 64.5236, optimal_time: 21.5079, step_limit: 130, oracle_steps: 76, min_clearance: 2.3707, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5248, average_visibility: 6.7169, dispersion: 1.3613, characteristic_dimension: 9.6152, tortuosity: 1.824, trap_depth: 0.6873, score: 0.3288}
  - name: offset_walls3d-hard-025
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 130
    start: {position: [42.009, 38.376, 19.649], heading: 2.735, pitch: 0.0}
    target: {center: [7.218, 37.535, 20.797], radius: 2.0}
    obstacles:
      - {center: [31.177, 18.43, 12.096], radius: 3.7}
      - {center: [31.001, 23.027, 10.137], radius: 3.7}
      - {center: [30.826, 27.624, 8.179], radius: 3.7}
      - {center: [30.65, 32.221, 6.221], radius: 3.7}
      - {center: [30.475, 36.819, 4.262], radius: 3.7}
      - {center: [30.299, 41.416, 2.304], radius: 3.7}
      - {center: [30.123, 46.013, 0.346], radius: 3.7}
      - {center: [31.281, 20.392, 16.693], radius: 3.7}
      - {center: [31.106, 24.989, 14.735], radius: 3.7}
      - {center: [30.93, 29.587, 12.777], radius: 3.7}
      - {center: [30.754, 34.184, 10.818], radius: 3.7}
      - {center: [30.579, 38.781, 8.86], radius: 3.7}
      - {center: [30.403, 43.378, 6.902], radius: 3.7}
      - {center: [30.228, 47.975, 4.943], radius: 3.7}
      - {center: [31.386, 22.355, 21.291], radius: 3.7}
      - {center: [31.21, 26.952, 19.333], radius: 3.7}
      - {center: [31.034, 31.549, 17.374], radius: 3.7}
      - {center: [30.859, 36.146, 15.416], radius: 3.7}
      - {center: [30.332, 49.938, 9.541], radius: 3.7}
      - {center: [31.49, 24.317, 25.888], radius: 3.7}
      - {center: [31.314, 28.914, 23.93], radius: 3.7}
      - {center: [31.139, 33.512, 21.972], radius: 3.7}
      - {center: [30.963, 38.109, 20.014], radius: 3.7}
      - {center: [31.594, 26.28, 30.486], radius: 3.7}
      - {center: [31.418, 30.877, 28.528], radius: 3.7}
      - {center: [31.243, 35.474, 26.569], radius: 3.7}
      - {center: [31.067, 40.071, 24.611], radius: 3.7}
      - {center: [30.892, 44.668, 22.653], radius: 3.7}
      - {center: [30.716, 49.266, 20.695], radius: 3.7}
      - {center: [31.698, 28.242, 35.084], radius: 3.7}
      - {center: [31.523, 32.839, 33.125], radius: 3.7}
      - {center: [31.347, 37.437, 31.167], radius: 3.7}
      - {center: [31.171, 42.034, 29.209], radius: 3.7}
      - {center: [30.996, 46.631, 27.25], radius: 3.7}
      - {center: [31.803, 30.205, 39.681], radius: 3.7}
      - {center: [31.627, 34.802, 37.723], radius: 3.7}
      - {center: [31.451, 39.399, 35.765], radius: 3.7}
      - {center: [31.276, 43.996, 33.806], radius: 3.7}
      - {center: [31.1, 48.593, 31.848], radius: 3.7}
      - {center: [20.186, 18.164, 12.458], radius: 3.7}
      - {center: [20.011, 22.762, 10.5], radius: 3.7}
      - {center: [19.835, 27.359, 8.542], radius: 3.7}
      - {center: [19.659, 31.956, 6.583], radius: 3.7}
      - {center: [19.484, 36.553, 4.625], radius: 3.7}
      - {center: [19.308, 41.15, 2.667], radius: 3.7}
      - {center: [19.132, 45.748, 0.708], radius: 3.7}
      - {center: [20.29, 20.127, 17.056], radius: 3.7}
      - {center: [20.115, 24.724, 15.097], radius: 3.7}
      - {center: [19.939, 29.321, 13.139], radius: 3.7}
      - {center: [19.764, 33.918, 11.181], radius: 3.7}
      - {center: [19.588, 38.516, 9.223], radius: 3.7}
      - {center: [19.412, 43.113, 7.264], radius: 3.7}
      - {center: [19.237, 47.71, 5.306], radius: 3.7}
      - {center: [20.395, 22.089, 21.653], radius: 3.7}
      - {center: [20.219, 26.686, 19.695], radius: 3.7}
      - {center: [20.043, 31.284, 17.737], radius: 3.7}
      - {center: [19.868, 35.881, 15.778], radius: 3.7}
      - {center: [19.692, 40.478, 13.82], radius: 3.7}
      - {center: [19.517, 45.075, 11.862], radius: 3.7}
      - {center: [19.341, 49.672, 9.904], radius: 3.7}
      - {center: [20.499, 24.052, 26.251], radius: 3.7}
      - {center: [19.972, 37.843, 20.376], radius: 3.7}
      - {center: [19.796, 42.441, 18.418], radius: 3.7}
      - {center: [19.621, 47.038, 16.459], radius: 3.7}
      - {center: [20.603, 26.014, 30.849], radius: 3.7}
      - {center: [20.076, 39.806, 24.974], radius: 3.7}
      - {center: [19.901, 44.403, 23.015], radius: 3.7}
      - {center: [19.725, 49.0, 21.057], radius: 3.7}
      - {center: [20.707, 27.977, 35.446], radius: 3.7}
      - {center: [20.532, 32.574, 33.488], radius: 3.7}
      - {center: [20.356, 37.171, 31.53], radius: 3.7}
      - {center: [20.181, 41.768, 29.571], radius: 3.7}
      - {center: [20.005, 46.365, 27.613], radius: 3.7}
      - {center: [20.812, 29.939, 40.044], radius: 3.7}
      - {center: [20.636, 34.536, 38.085], radius: 3.7}
      - {center: [20.46, 39.134, 36.127], radius: 3.7}
      - {center: [20.285, 43.731, 34.169], radius: 3.7}
      - {center: [20.109, 48.328, 32.211], radius: 3.7}
    oracle: {waypoints: [[42.009, 38.376, 19.649], [36.25, 24.75, 6.25], [33.75, 23.25, 4.25], [31.25, 23.25, 3.75], [18.25, 23.25, 3.75], [15.75, 23.25, 5.75], [7.75, 31.25, 13.75], [7.218, 37.535, 20.797]], planned_length: 65.5597, driven_length: 64.8709, optimal_time: 21.6236, step_limit: 130, oracle_steps: 77, min_clearance: 2.4114, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.5591, dispersion: 1.7626, characteristic_dimension: 6.4456, tortuosity: 1.8828, trap_depth: 0.0658, score: 0.3775}
  - name: offset_walls3d-hard-026
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [9.25, 12.153, 26.925], heading: 1.96, pitch: 0.0}
    target: {center: [13.387, 44.592, 23.024], radius: 2.0}
    obstacles:
      - {center: [8.425, 25.587, 46.561], radius: 3.7}
      - {center: [5.3, 25.516, 42.658], radius: 3.7}
      - {center: [2.175, 25.445, 38.756], radius: 3.7}
      - {center: [12.278, 24.726, 43.491], radius: 3.7}
      - {center: [9.153, 24.656, 39.589], radius: 3.7}
      - {center: [6.028, 24.585, 35.686], radius: 3.7}
      - {center: [2.903, 24.514, 31.784], radius: 3.7}
      - {center: [16.13, 23.866, 40.422], radius: 3.7}
      - {center: [13.005, 23.795, 36.52], radius: 3.7}
      - {center: [9.88, 23.724, 32.617], radius: 3.7}
      - {center: [6.755, 23.653, 28.715], radius: 3.7}
      - {center: [3.63, 23.583, 24.812], radius: 3.7}
      - {center: [0.505, 23.512, 20.91], radius: 3.7}
      - {center: [19.982, 23.006, 37.353], radius: 3.7}
      - {center: [16.857, 22.935, 33.451], radius: 3.7}
      - {center: [13.732, 22.864, 29.548], radius: 3.7}
      - {center: [10.607, 22.793, 25.646], radius: 3.7}
      - {center: [7.482, 22.722, 21.743], radius: 3.7}
      - {center: [4.357, 22.651, 17.841], radius: 3.7}
      - {center: [1.232, 22.581, 13.938], radius: 3.7}
      - {center: [23.834, 22.145, 34.284], radius: 3.7}
      - {center: [11.334, 21.862, 18.674], radius: 3.7}
      - {center: [8.209, 21.791, 14.772], radius: 3.7}
      - {center: [5.084, 21.72, 10.869], radius: 3.7}
      - {center: [27.687, 21.285, 31.215], radius: 3.7}
      - {center: [24.562, 21.214, 27.312], radius: 3.7}
      - {center: [15.186, 21.001, 15.605], radius: 3.7}
      - {center: [12.061, 20.931, 11.702], radius: 3.7}
      - {center: [8.936, 20.86, 7.8], radius: 3.7}
      - {center: [31.539, 20.424, 28.145], radius: 3.7}
      - {center: [28.414, 20.353, 24.243], radius: 3.7}
      - {center: [25.289, 20.283, 20.34], radius: 3.7}
      - {center: [22.164, 20.212, 16.438], radius: 3.7}
      - {center: [19.039, 20.141, 12.536], radius: 3.7}
      - {center: [15.914, 20.07, 8.633], radius: 3.7}
      - {center: [12.789, 19.999, 4.731], radius: 3.7}
      - {center: [9.807, 36.422, 45.257], radius: 3.7}
      - {center: [6.682, 36.351, 41.355], radius: 3.7}
      - {center: [3.557, 36.28, 37.453], radius: 3.7}
      - {center: [0.432, 36.209, 33.55], radius: 3.7}
      - {center: [13.659, 35.561, 42.188], radius: 3.7}
      - {center: [10.534, 35.49, 38.286], radius: 3.7}
      - {center: [7.409, 35.419, 34.383], radius: 3.7}
      - {center: [17.512, 34.701, 39.119], radius: 3.7}
      - {center: [14.387, 34.63, 35.217], radius: 3.7}
      - {center: [11.262, 34.559, 31.314], radius: 3.7}
      - {center: [21.364, 33.84, 36.05], radius: 3.7}
      - {center: [18.239, 33.769, 32.147], radius: 3.7}
      - {center: [15.114, 33.699, 28.245], radius: 3.7}
      - {center: [11.989, 33.628, 24.342], radius: 3.7}
      - {center: [8.864, 33.557, 20.44], radius: 3.7}
      - {center: [5.739, 33.486, 16.538], radius: 3.7}
      - {center: [2.614, 33.415, 12.635], radius: 3.7}
      - {center: [25.216, 32.98, 32.981], radius: 3.7}
      - {center: [22.091, 32.909, 29.078], radius: 3.7}
      - {center: [18.966, 32.838, 25.176], radius: 3.7}
      - {center: [15.841, 32.767, 21.273], radius: 3.7}
      - {center: [12.716, 32.697, 17.371], radius: 3.7}
      - {center: [9.591, 32.626, 13.468], radius: 3.7}
      - {center: [6.466, 32.555, 9.566], radius: 3.7}
      - {center: [29.068, 32.119, 29.911], radius: 3.7}
      - {center: [25.943, 32.049, 26.009], radius: 3.7}
      - {center: [22.818, 31.978, 22.107], radius: 3.7}
      - {center: [19.693, 31.907, 18.204], radius: 3.7}
      - {center: [16.568, 31.836, 14.302], radius: 3.7}
      - {center: [13.443, 31.765, 10.399], radius: 3.7}
      - {center: [10.318, 31.694, 6.497], radius: 3.7}
      - {center: [32.921, 31.259, 26.842], radius: 3.7}
      - {center: [29.795, 31.188, 22.94], radius: 3.7}
      - {center: [26.67, 31.117, 19.037], radius: 3.7}
      - {center: [23.545, 31.047, 15.135], radius: 3.7}
      - {center: [20.42, 30.976, 11.232], radius: 3.7}
      - {center: [17.295, 30.905, 7.33], radius: 3.7}
      - {center: [14.17, 30.834, 3.428], radius: 3.7}
    oracle: {waypoints: [[9.25, 12.153, 26.925], [22.25, 14.25, 13.75], [24.75, 16.75, 11.25], [26.75, 30.75, 9.75], [26.75, 33.25, 9.75], [25.25, 35.75, 11.25], [13.387, 44.592, 23.024]], planned_length: 61.8664, driven_length: 61.1522, optimal_time: 20.3841, step_limit: 123, oracle_steps: 72, min_clearance: 2.3006, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.6454, dispersion: 1.5663, characteristic_dimension: 9.5522, tortuosity: 1.8785, trap_depth: 0.3876, score: 0.3319}
  - name: offset_walls3d-hard-027
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 127
    start: {position: [6.708, 41.107, 28.698], heading: -0.538, pitch: 0.0}
    target: {center: [38.178, 34.914, 36.011], radius: 2.0}
    obstacles:
      - {center: [22.906, 49.326, 20.504], radius: 3.7}
      - {center: [23.451, 46.944, 16.142], radius: 3.7}
      - {center: [23.996, 44.563, 11.779], radius: 3.7}
      - {center: [20.465, 49.795, 31.404], radius: 3.7}
      - {center: [21.01, 47.413, 27.042], radius: 3.7}
      - {center: [21.555, 45.031, 22.68], radius: 3.7}
      - {center: [22.1, 42.65, 18.317], radius: 3.7}
      - {center: [22.645, 40.268, 13.955], radius: 3.7}
      - {center: [18.569, 47.882, 37.943], radius: 3.7}
      - {center: [19.114, 45.5, 33.58], radius: 3.7}
      - {center: [19.659, 43.119, 29.218], radius: 3.7}
      - {center: [20.204, 40.737, 24.855], radius: 3.7}
      - {center: [20.749, 38.355, 20.493], radius: 3.7}
      - {center: [21.294, 35.974, 16.131], radius: 3.7}
      - {center: [16.673, 45.969, 44.481], radius: 3.7}
      - {center: [17.218, 43.588, 40.118], radius: 3.7}
      - {center: [18.308, 38.824, 31.393], radius: 3.7}
      - {center: [18.853, 36.443, 27.031], radius: 3.7}
      - {center: [19.398, 34.061, 22.669], radius: 3.7}
      - {center: [19.943, 31.679, 18.306], radius: 3.7}
      - {center: [15.322, 41.675, 46.656], radius: 3.7}
      - {center: [17.502, 32.148, 29.207], radius: 3.7}
      - {center: [18.047, 29.767, 24.844], radius: 3.7}
      - {center: [18.592, 27.385, 20.482], radius: 3.7}
      - {center: [13.971, 37.381, 48.832], radius: 3.7}
      - {center: [15.606, 30.236, 35.745], radius: 3.7}
      - {center: [16.151, 27.854, 31.382], radius: 3.7}
      - {center: [16.696, 25.472, 27.02], radius: 3.7}
      - {center: [17.241, 23.091, 22.658], radius: 3.7}
      - {center: [13.165, 30.705, 46.645], radius: 3.7}
      - {center: [13.71, 28.323, 42.283], radius: 3.7}
      - {center: [14.255, 25.941, 37.921], radius: 3.7}
      - {center: [14.8, 23.56, 33.558], radius: 3.7}
      - {center: [15.346, 21.178, 29.196], radius: 3.7}
      - {center: [15.891, 18.796, 24.833], radius: 3.7}
      - {center: [32.883, 49.636, 27.312], radius: 3.7}
      - {center: [33.428, 47.255, 22.949], radius: 3.7}
      - {center: [33.973, 44.873, 18.587], radius: 3.7}
      - {center: [34.518, 42.491, 14.225], radius: 3.7}
      - {center: [30.987, 47.724, 33.85], radius: 3.7}
      - {center: [31.532, 45.342, 29.488], radius: 3.7}
      - {center: [33.168, 38.197, 16.4], radius: 3.7}
      - {center: [28.546, 48.193, 44.75], radius: 3.7}
      - {center: [29.092, 45.811, 40.388], radius: 3.7}
      - {center: [29.637, 43.429, 36.026], radius: 3.7}
      - {center: [31.817, 33.903, 18.576], radius: 3.7}
      - {center: [27.196, 43.898, 46.926], radius: 3.7}
      - {center: [27.741, 41.517, 42.564], radius: 3.7}
      - {center: [28.286, 39.135, 38.201], radius: 3.7}
      - {center: [28.831, 36.753, 33.839], radius: 3.7}
      - {center: [29.921, 31.99, 25.114], radius: 3.7}
      - {center: [30.466, 29.608, 20.752], radius: 3.7}
      - {center: [25.845, 39.604, 49.102], radius: 3.7}
      - {center: [26.39, 37.222, 44.739], radius: 3.7}
      - {center: [26.935, 34.841, 40.377], radius: 3.7}
      - {center: [27.48, 32.459, 36.015], radius: 3.7}
      - {center: [28.025, 30.077, 31.652], radius: 3.7}
      - {center: [28.57, 27.696, 27.29], radius: 3.7}
      - {center: [29.115, 25.314, 22.927], radius: 3.7}
      - {center: [25.039, 32.928, 46.915], radius: 3.7}
      - {center: [25.584, 30.546, 42.553], radius: 3.7}
      - {center: [26.129, 28.165, 38.19], radius: 3.7}
      - {center: [26.674, 25.783, 33.828], radius: 3.7}
      - {center: [27.219, 23.401, 29.466], radius: 3.7}
      - {center: [27.764, 21.02, 25.103], radius: 3.7}
      - {center: [23.688, 28.633, 49.091], radius: 3.7}
      - {center: [24.233, 26.252, 44.728], radius: 3.7}
      - {center: [24.778, 23.87, 40.366], radius: 3.7}
      - {center: [25.323, 21.489, 36.004], radius: 3.7}
      - {center: [25.868, 19.107, 31.641], radius: 3.7}
      - {center: [26.413, 16.725, 27.279], radius: 3.7}
    oracle: {waypoints: [[6.708, 41.107, 28.698], [7.25, 27.25, 42.75], [8.75, 25.25, 44.75], [10.25, 23.75, 45.25], [12.75, 22.75, 45.25], [24.75, 19.75, 45.25], [27.75, 20.75, 45.25], [29.75, 22.75, 44.25], [38.178, 34.914, 36.011]], planned_length: 63.2851, driven_length: 63.0191, optimal_time: 21.0064, step_limit: 127, oracle_steps: 74, min_clearance: 2.2789, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.5841, dispersion: 2.0784, characteristic_dimension: 7.9263, tortuosity: 1.9238, trap_depth: 0.0007, score: 0.3615}
  - name: offset_walls3d-hard-028
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [24.199, 37.068, 34.414], heading: -1.727, pitch: 0.0}
    target: {center: [26.828, 7.021, 41.501], radius: 2.0}
    obstacles:
      - {center: [10.021, 27.659, 46.683], radius: 3.7}
      - {center: [15.003, 28.088, 46.656], radius: 3.7}
      - {center: [19.984, 28.518, 46.629], radius: 3.7}
      - {center: [24.965, 28.947, 46.603], radius: 3.7}
      - {center: [29.947, 29.377, 46.576], radius: 3.7}
      - {center: [34.928, 29.806, 46.549], radius: 3.7}
      - {center: [39.91, 30.236, 46.522], radius: 3.7}
      - {center: [10.093, 26.517, 41.816], radius: 3.7}
      - {center: [15.075, 26.947, 41.789], radius: 3.7}
      - {center: [20.056, 27.376, 41.762], radius: 3.7}
      - {center: [25.037, 27.806, 41.735], radius: 3.7}
      - {center: [39.982, 29.094, 41.654], radius: 3.7}
      - {center: [10.165, 25.376, 36.949], radius: 3.7}
      - {center: [15.147, 25.805, 36.922], radius: 3.7}
      - {center: [20.128, 26.235, 36.895], radius: 3.7}
      - {center: [25.11, 26.664, 36.868], radius: 3.7}
      - {center: [40.054, 27.953, 36.787], radius: 3.7}
      - {center: [10.237, 24.234, 32.081], radius: 3.7}
      - {center: [15.219, 24.663, 32.054], radius: 3.7}
      - {center: [20.2, 25.093, 32.027], radius: 3.7}
      - {center: [25.182, 25.522, 32.0], radius: 3.7}
      - {center: [40.126, 26.811, 31.919], radius: 3.7}
      - {center: [10.309, 23.092, 27.214], radius: 3.7}
      - {center: [15.291, 23.522, 27.187], radius: 3.7}
      - {center: [20.272, 23.951, 27.16], radius: 3.7}
      - {center: [25.254, 24.381, 27.133], radius: 3.7}
      - {center: [30.235, 24.81, 27.106], radius: 3.7}
      - {center: [35.217, 25.24, 27.079], radius: 3.7}
      - {center: [40.198, 25.669, 27.052], radius: 3.7}
      - {center: [10.381, 21.951, 22.347], radius: 3.7}
      - {center: [15.363, 22.38, 22.32], radius: 3.7}
      - {center: [20.344, 22.81, 22.293], radius: 3.7}
      - {center: [25.326, 23.239, 22.266], radius: 3.7}
      - {center: [30.307, 23.669, 22.239], radius: 3.7}
      - {center: [35.289, 24.098, 22.212], radius: 3.7}
      - {center: [40.27, 24.528, 22.185], radius: 3.7}
      - {center: [10.954, 16.991, 49.199], radius: 3.7}
      - {center: [15.936, 17.421, 49.172], radius: 3.7}
      - {center: [20.917, 17.85, 49.145], radius: 3.7}
      - {center: [25.899, 18.28, 49.118], radius: 3.7}
      - {center: [30.88, 18.709, 49.091], radius: 3.7}
      - {center: [35.862, 19.139, 49.065], radius: 3.7}
      - {center: [40.843, 19.568, 49.038], radius: 3.7}
      - {center: [11.027, 15.85, 44.332], radius: 3.7}
      - {center: [25.971, 17.138, 44.251], radius: 3.7}
      - {center: [30.952, 17.568, 44.224], radius: 3.7}
      - {center: [35.934, 17.997, 44.197], radius: 3.7}
      - {center: [40.915, 18.427, 44.17], radius: 3.7}
      - {center: [11.099, 14.708, 39.465], radius: 3.7}
      - {center: [26.043, 15.996, 39.384], radius: 3.7}
      - {center: [31.024, 16.426, 39.357], radius: 3.7}
      - {center: [36.006, 16.855, 39.33], radius: 3.7}
      - {center: [40.987, 17.285, 39.303], radius: 3.7}
      - {center: [11.171, 13.566, 34.597], radius: 3.7}
      - {center: [26.115, 14.855, 34.516], radius: 3.7}
      - {center: [31.096, 15.284, 34.489], radius: 3.7}
      - {center: [36.078, 15.714, 34.462], radius: 3.7}
      - {center: [41.059, 16.143, 34.435], radius: 3.7}
      - {center: [11.243, 12.425, 29.73], radius: 3.7}
      - {center: [16.224, 12.854, 29.703], radius: 3.7}
      - {center: [21.206, 13.284, 29.676], radius: 3.7}
      - {center: [26.187, 13.713, 29.649], radius: 3.7}
      - {center: [31.169, 14.143, 29.622], radius: 3.7}
      - {center: [36.15, 14.572, 29.595], radius: 3.7}
      - {center: [41.131, 15.002, 29.568], radius: 3.7}
      - {center: [11.315, 11.283, 24.862], radius: 3.7}
      - {center: [16.296, 11.712, 24.836], radius: 3.7}
      - {center: [21.278, 12.142, 24.809], radius: 3.7}
      - {center: [26.259, 12.571, 24.782], radius: 3.7}
      - {center: [31.241, 13.001, 24.755], radius: 3.7}
      - {center: [36.222, 13.43, 24.728], radius: 3.7}
      - {center: [41.203, 13.86, 24.701], radius: 3.7}
    oracle: {waypoints: [[24.199, 37.068, 34.414], [6.75, 30.75, 38.25], [4.75, 28.75, 39.25], [4.25, 27.25, 39.75], [4.25, 26.75, 39.75], [4.25, 26.25, 39.75], [4.75, 13.25, 40.25], [6.25, 11.25, 41.75], [10.75, 7.25, 41.75], [26.828, 7.021, 41.501]], planned_length: 62.6453, driven_length: 62.4681, optimal_time: 20.8227, step_limit: 125, oracle_steps: 73, min_clearance: 2.5452, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4986, average_visibility: 6.6168, dispersion: 1.6772, characteristic_dimension: 7.0258, tortuosity: 2.0219, trap_depth: 0.1704, score: 0.3744}
  - name: offset_walls3d-hard-029
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [7.061, 13.676, 35.187], heading: 0.991, pitch: 0.0}
    target: {center: [21.021, 42.935, 28.601], radius: 2.0}
    obstacles:
      - {center: [10.151, 18.519, 12.394], radius: 3.7}
      - {center: [13.547, 17.704, 15.972], radius: 3.7}
      - {center: [16.944, 16.888, 19.55], radius: 3.7}
      - {center: [20.34, 16.073, 23.127], radius: 3.7}
      - {center: [23.736, 15.258, 26.705], radius: 3.7}
      - {center: [27.132, 14.443, 30.283], radius: 3.7}
      - {center: [30.529, 13.628, 33.861], radius: 3.7}
      - {center: [7.149, 20.705, 15.742], radius: 3.7}
      - {center: [10.545, 19.89, 19.32], radius: 3.7}
      - {center: [13.941, 19.074, 22.898], radius: 3.7}
      - {center: [17.338, 18.259, 26.475], radius: 3.7}
      - {center: [20.734, 17.444, 30.053], radius: 3.7}
      - {center: [24.13, 16.629, 33.631], radius: 3.7}
      - {center: [27.526, 15.814, 37.209], radius: 3.7}
      - {center: [4.147, 22.891, 19.09], radius: 3.7}
      - {center: [7.543, 22.076, 22.668], radius: 3.7}
      - {center: [10.939, 21.26, 26.245], radius: 3.7}
      - {center: [14.336, 20.445, 29.823], radius: 3.7}
      - {center: [17.732, 19.63, 33.401], radius: 3.7}
      - {center: [21.128, 18.815, 36.979], radius: 3.7}
      - {center: [24.524, 18.0, 40.557], radius: 3.7}
      - {center: [1.145, 25.077, 22.438], radius: 3.7}
      - {center: [11.333, 22.631, 33.171], radius: 3.7}
      - {center: [14.73, 21.816, 36.749], radius: 3.7}
      - {center: [18.126, 21.001, 40.327], radius: 3.7}
      - {center: [21.522, 20.186, 43.905], radius: 3.7}
      - {center: [8.331, 24.817, 36.519], radius: 3.7}
      - {center: [11.728, 24.002, 40.097], radius: 3.7}
      - {center: [15.124, 23.187, 43.675], radius: 3.7}
      - {center: [18.52, 22.372, 47.253], radius: 3.7}
      - {center: [1.933, 27.819, 36.289], radius: 3.7}
      - {center: [5.329, 27.003, 39.867], radius: 3.7}
      - {center: [8.725, 26.188, 43.445], radius: 3.7}
      - {center: [12.122, 25.373, 47.023], radius: 3.7}
      - {center: [2.327, 29.189, 43.215], radius: 3.7}
      - {center: [5.723, 28.374, 46.793], radius: 3.7}
      - {center: [14.793, 28.248, 10.204], radius: 3.7}
      - {center: [18.189, 27.433, 13.782], radius: 3.7}
      - {center: [21.586, 26.617, 17.36], radius: 3.7}
      - {center: [24.982, 25.802, 20.938], radius: 3.7}
      - {center: [28.378, 24.987, 24.515], radius: 3.7}
      - {center: [31.775, 24.172, 28.093], radius: 3.7}
      - {center: [35.171, 23.357, 31.671], radius: 3.7}
      - {center: [11.791, 30.434, 13.552], radius: 3.7}
      - {center: [15.187, 29.619, 17.13], radius: 3.7}
      - {center: [18.584, 28.803, 20.708], radius: 3.7}
      - {center: [21.98, 27.988, 24.285], radius: 3.7}
      - {center: [25.376, 27.173, 27.863], radius: 3.7}
      - {center: [28.772, 26.358, 31.441], radius: 3.7}
      - {center: [32.169, 25.543, 35.019], radius: 3.7}
      - {center: [8.789, 32.62, 16.9], radius: 3.7}
      - {center: [12.185, 31.805, 20.478], radius: 3.7}
      - {center: [15.581, 30.99, 24.056], radius: 3.7}
      - {center: [18.978, 30.174, 27.633], radius: 3.7}
      - {center: [29.167, 27.729, 38.367], radius: 3.7}
      - {center: [5.787, 34.806, 20.248], radius: 3.7}
      - {center: [9.183, 33.991, 23.826], radius: 3.7}
      - {center: [12.579, 33.176, 27.403], radius: 3.7}
      - {center: [15.976, 32.36, 30.981], radius: 3.7}
      - {center: [26.164, 29.915, 41.715], radius: 3.7}
      - {center: [2.785, 36.992, 23.596], radius: 3.7}
      - {center: [6.181, 36.177, 27.174], radius: 3.7}
      - {center: [9.577, 35.362, 30.751], radius: 3.7}
      - {center: [12.973, 34.546, 34.329], radius: 3.7}
      - {center: [16.37, 33.731, 37.907], radius: 3.7}
      - {center: [19.766, 32.916, 41.485], radius: 3.7}
      - {center: [23.162, 32.101, 45.063], radius: 3.7}
      - {center: [3.179, 38.363, 30.521], radius: 3.7}
      - {center: [6.575, 37.548, 34.099], radius: 3.7}
      - {center: [9.971, 36.732, 37.677], radius: 3.7}
      - {center: [13.368, 35.917, 41.255], radius: 3.7}
      - {center: [16.764, 35.102, 44.833], radius: 3.7}
      - {center: [20.16, 34.287, 48.411], radius: 3.7}
      - {center: [0.177, 40.549, 33.869], radius: 3.7}
      - {center: [3.573, 39.734, 37.447], radius: 3.7}
      - {center: [6.969, 38.918, 41.025], radius: 3.7}
      - {center: [10.365, 38.103, 44.603], radius: 3.7}
      - {center: [13.762, 37.288, 48.181], radius: 3.7}
    oracle: {waypoints: [[7.061, 13.676, 35.187], [23.25, 13.75, 45.25], [25.25, 15.25, 46.25], [27.25, 17.25, 46.25], [32.25, 29.25, 43.75], [33.25, 30.75, 42.25], [32.75, 32.75, 40.25], [21.021, 42.935, 28.601]], planned_length: 62.4551, driven_length: 62.2714, optimal_time: 20.7571, step_limit: 125, oracle_steps: 73, min_clearance: 2.08, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.562, dispersion: 1.9628, characteristic_dimension: 6.6778, tortuosity: 1.8879, trap_depth: 0.2728, score: 0.3835}
  - name: offset_walls3d-hard-030
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [35.927, 7.467, 20.054], heading: -3.102, pitch: 0.0}
    target: {center: [5.395, 16.914, 14.739], radius: 2.0}
    obstacles:
      - {center: [26.407, 1.174, 6.556], radius: 3.7}
      - {center: [28.063, 4.894, 3.654], radius: 3.7}
      - {center: [29.719, 8.613, 0.752], radius: 3.7}
      - {center: [24.987, 0.461, 13.446], radius: 3.7}
      - {center: [26.643, 4.181, 10.544], radius: 3.7}
      - {center: [28.299, 7.9, 7.642], radius: 3.7}
      - {center: [29.955, 11.62, 4.74], radius: 3.7}
      - {center: [31.611, 15.34, 1.838], radius: 3.7}
      - {center: [25.223, 3.468, 17.434], radius: 3.7}
      - {center: [26.879, 7.187, 14.532], radius: 3.7}
      - {center: [28.535, 10.907, 11.63], radius: 3.7}
      - {center: [30.191, 14.627, 8.728], radius: 3.7}
      - {center: [31.847, 18.346, 5.826], radius: 3.7}
      - {center: [23.802, 2.755, 24.324], radius: 3.7}
      - {center: [25.458, 6.474, 21.422], radius: 3.7}
      - {center: [27.115, 10.194, 18.52], radius: 3.7}
      - {center: [28.771, 13.914, 15.618], radius: 3.7}
      - {center: [30.427, 17.633, 12.716], radius: 3.7}
      - {center: [32.083, 21.353, 9.814], radius: 3.7}
      - {center: [22.382, 2.042, 31.215], radius: 3.7}
      - {center: [24.038, 5.761, 28.313], radius: 3.7}
      - {center: [25.694, 9.481, 25.41], radius: 3.7}
      - {center: [30.662, 20.64, 16.704], radius: 3.7}
      - {center: [32.319, 24.359, 13.802], radius: 3.7}
      - {center: [22.618, 5.048, 35.203], radius: 3.7}
      - {center: [24.274, 8.768, 32.301], radius: 3.7}
      - {center: [25.93, 12.487, 29.399], radius: 3.7}
      - {center: [30.898, 23.646, 20.692], radius: 3.7}
      - {center: [32.554, 27.366, 17.79], radius: 3.7}
      - {center: [22.854, 8.055, 39.191], radius: 3.7}
      - {center: [24.51, 11.774, 36.289], radius: 3.7}
      - {center: [26.166, 15.494, 33.387], radius: 3.7}
      - {center: [27.822, 19.214, 30.484], radius: 3.7}
      - {center: [29.478, 22.933, 27.582], radius: 3.7}
      - {center: [31.134, 26.653, 24.68], radius: 3.7}
      - {center: [32.79, 30.372, 21.778], radius: 3.7}
      - {center: [14.385, 0.662, 7.653], radius: 3.7}
      - {center: [16.041, 4.381, 4.751], radius: 3.7}
      - {center: [17.697, 8.101, 1.849], radius: 3.7}
      - {center: [17.933, 11.108, 5.837], radius: 3.7}
      - {center: [19.589, 14.827, 2.935], radius: 3.7}
      - {center: [21.245, 18.547, 0.033], radius: 3.7}
      - {center: [13.2, 2.955, 18.532], radius: 3.7}
      - {center: [18.168, 14.114, 9.825], radius: 3.7}
      - {center: [19.824, 17.834, 6.923], radius: 3.7}
      - {center: [21.48, 21.553, 4.021], radius: 3.7}
      - {center: [11.78, 2.242, 25.422], radius: 3.7}
      - {center: [13.436, 5.962, 22.52], radius: 3.7}
      - {center: [15.092, 9.682, 19.618], radius: 3.7}
      - {center: [16.748, 13.401, 16.716], radius: 3.7}
      - {center: [18.404, 17.121, 13.813], radius: 3.7}
      - {center: [20.06, 20.84, 10.911], radius: 3.7}
      - {center: [21.716, 24.56, 8.009], radius: 3.7}
      - {center: [12.016, 5.249, 29.41], radius: 3.7}
      - {center: [13.672, 8.969, 26.508], radius: 3.7}
      - {center: [15.328, 12.688, 23.606], radius: 3.7}
      - {center: [16.984, 16.408, 20.704], radius: 3.7}
      - {center: [18.64, 20.127, 17.802], radius: 3.7}
      - {center: [20.296, 23.847, 14.899], radius: 3.7}
      - {center: [21.952, 27.566, 11.997], radius: 3.7}
      - {center: [12.252, 8.256, 33.398], radius: 3.7}
      - {center: [13.908, 11.975, 30.496], radius: 3.7}
      - {center: [15.564, 15.695, 27.594], radius: 3.7}
      - {center: [17.22, 19.414, 24.692], radius: 3.7}
      - {center: [18.876, 23.134, 21.79], radius: 3.7}
      - {center: [20.532, 26.853, 18.888], radius: 3.7}
      - {center: [22.188, 30.573, 15.985], radius: 3.7}
      - {center: [12.488, 11.262, 37.386], radius: 3.7}
      - {center: [14.144, 14.982, 34.484], radius: 3.7}
      - {center: [15.8, 18.701, 31.582], radius: 3.7}
      - {center: [17.456, 22.421, 28.68], radius: 3.7}
      - {center: [19.112, 26.14, 25.778], radius: 3.7}
      - {center: [20.768, 29.86, 22.876], radius: 3.7}
      - {center: [22.424, 33.58, 19.974], radius: 3.7}
    oracle: {waypoints: [[35.927, 7.467, 20.054], [37.75, 19.25, 8.25], [37.75, 20.25, 7.25], [37.25, 21.75, 6.25], [35.25, 23.75, 4.25], [21.75, 28.25, 2.75], [18.75, 28.25, 3.25], [16.25, 26.25, 5.25], [5.395, 16.914, 14.739]], planned_length: 61.8289, driven_length: 61.6608, optimal_time: 20.5536, step_limit: 124, oracle_steps: 72, min_clearance: 2.2986, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.4138, dispersion: 2.091, characteristic_dimension: 5.7519, tortuosity: 1.9084, trap_depth: 0.1276, score: 0.4012}
  - name: offset_walls3d-hard-031
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [38.492, 41.661, 24.279], heading: -2.51, pitch: 0.0}
    target: {center: [21.212, 12.37, 13.596], radius: 2.0}
    obstacles:
      - {center: [28.14, 42.652, 2.972], radius: 3.7}
      - {center: [26.042, 42.241, 7.492], radius: 3.7}
      - {center: [23.945, 41.83, 12.012], radius: 3.7}
      - {center: [21.847, 41.419, 16.532], radius: 3.7}
      - {center: [19.749, 41.008, 21.052], radius: 3.7}
      - {center: [17.651, 40.597, 25.572], radius: 3.7}
      - {center: [15.554, 40.186, 30.092], radius: 3.7}
      - {center: [31.977, 39.832, 4.496], radius: 3.7}
      - {center: [29.88, 39.421, 9.016], radius: 3.7}
      - {center: [27.782, 39.01, 13.536], radius: 3.7}
      - {center: [25.684, 38.599, 18.057], radius: 3.7}
      - {center: [23.586, 38.188, 22.577], radius: 3.7}
      - {center: [21.489, 37.777, 27.097], radius: 3.7}
      - {center: [19.391, 37.367, 31.617], radius: 3.7}
      - {center: [35.815, 37.013, 6.021], radius: 3.7}
      - {center: [31.619, 36.191, 15.061], radius: 3.7}
      - {center: [29.521, 35.78, 19.581], radius: 3.7}
      - {center: [27.424, 35.369, 24.101], radius: 3.7}
      - {center: [25.326, 34.958, 28.621], radius: 3.7}
      - {center: [23.228, 34.547, 33.141], radius: 3.7}
      - {center: [39.652, 34.193, 7.545], radius: 3.7}
      - {center: [33.359, 32.96, 21.105], radius: 3.7}
      - {center: [31.261, 32.549, 25.625], radius: 3.7}
      - {center: [29.163, 32.138, 30.146], radius: 3.7}
      - {center: [27.066, 31.727, 34.666], radius: 3.7}
      - {center: [43.489, 31.373, 9.07], radius: 3.7}
      - {center: [37.196, 30.14, 22.63], radius: 3.7}
      - {center: [35.098, 29.729, 27.15], radius: 3.7}
      - {center: [33.001, 29.318, 31.67], radius: 3.7}
      - {center: [30.903, 28.907, 36.19], radius: 3.7}
      - {center: [47.326, 28.553, 10.594], radius: 3.7}
      - {center: [45.229, 28.142, 15.114], radius: 3.7}
      - {center: [43.131, 27.731, 19.634], radius: 3.7}
      - {center: [41.033, 27.32, 24.154], radius: 3.7}
      - {center: [38.936, 26.909, 28.674], radius: 3.7}
      - {center: [36.838, 26.498, 33.194], radius: 3.7}
      - {center: [34.74, 26.087, 37.714], radius: 3.7}
      - {center: [49.066, 25.323, 16.639], radius: 3.7}
      - {center: [46.968, 24.912, 21.159], radius: 3.7}
      - {center: [44.871, 24.501, 25.679], radius: 3.7}
      - {center: [42.773, 24.09, 30.199], radius: 3.7}
      - {center: [40.675, 23.679, 34.719], radius: 3.7}
      - {center: [38.577, 23.268, 39.239], radius: 3.7}
      - {center: [20.71, 33.202, 4.195], radius: 3.7}
      - {center: [18.612, 32.791, 8.715], radius: 3.7}
      - {center: [16.515, 32.381, 13.235], radius: 3.7}
      - {center: [14.417, 31.97, 17.756], radius: 3.7}
      - {center: [12.319, 31.559, 22.276], radius: 3.7}
      - {center: [10.221, 31.148, 26.796], radius: 3.7}
      - {center: [26.645, 30.794, 1.2], radius: 3.7}
      - {center: [24.547, 30.383, 5.72], radius: 3.7}
      - {center: [22.45, 29.972, 10.24], radius: 3.7}
      - {center: [20.352, 29.561, 14.76], radius: 3.7}
      - {center: [18.254, 29.15, 19.28], radius: 3.7}
      - {center: [16.156, 28.739, 23.8], radius: 3.7}
      - {center: [14.059, 28.328, 28.32], radius: 3.7}
      - {center: [30.482, 27.974, 2.724], radius: 3.7}
      - {center: [28.385, 27.563, 7.244], radius: 3.7}
      - {center: [26.287, 27.152, 11.764], radius: 3.7}
      - {center: [24.189, 26.741, 16.284], radius: 3.7}
      - {center: [17.896, 25.508, 29.845], radius: 3.7}
      - {center: [34.32, 25.154, 4.249], radius: 3.7}
      - {center: [32.222, 24.743, 8.769], radius: 3.7}
      - {center: [30.124, 24.332, 13.289], radius: 3.7}
      - {center: [28.026, 23.921, 17.809], radius: 3.7}
      - {center: [21.733, 22.688, 31.369], radius: 3.7}
      - {center: [38.157, 22.334, 5.773], radius: 3.7}
      - {center: [36.059, 21.923, 10.293], radius: 3.7}
      - {center: [33.961, 21.512, 14.813], radius: 3.7}
      - {center: [31.864, 21.101, 19.333], radius: 3.7}
      - {center: [29.766, 20.69, 23.853], radius: 3.7}
      - {center: [25.571, 19.868, 32.893], radius: 3.7}
      - {center: [41.994, 19.515, 7.298], radius: 3.7}
      - {center: [39.896, 19.104, 11.818], radius: 3.7}
      - {center: [37.799, 18.693, 16.338], radius: 3.7}
      - {center: [35.701, 18.282, 20.858], radius: 3.7}
      - {center: [33.603, 17.871, 25.378], radius: 3.7}
      - {center: [31.506, 17.46, 29.898], radius: 3.7}
      - {center: [29.408, 17.049, 34.418], radius: 3.7}
      - {center: [45.831, 16.695, 8.822], radius: 3.7}
      - {center: [43.734, 16.284, 13.342], radius: 3.7}
      - {center: [41.636, 15.873, 17.862], radius: 3.7}
      - {center: [39.538, 15.462, 22.382], radius: 3.7}
      - {center: [37.441, 15.051, 26.902], radius: 3.7}
      - {center: [35.343, 14.64, 31.422], radius: 3.7}
      - {center: [33.245, 14.229, 35.942], radius: 3.7}
    oracle: {waypoints: [[38.492, 41.661, 24.279], [22.25, 47.25, 18.75], [19.25, 47.25, 18.75], [16.25, 44.75, 16.25], [10.25, 34.25, 12.75], [10.25, 30.25, 12.75], [21.212, 12.37, 13.596]], planned_length: 63.261, driven_length: 62.029, optimal_time: 20.6763, step_limit: 125, oracle_steps: 70, min_clearance: 2.4004, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.5682, dispersion: 1.7386, characteristic_dimension: 5.517, tortuosity: 1.7747, trap_depth: 0.4128, score: 0.3938}
  - name: offset_walls3d-hard-032
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 122
    start: {position: [10.408, 34.474, 10.802], heading: 0.5, pitch: 0.0}
    target: {center: [40.653, 44.822, 6.649], radius: 2.0}
    obstacles:
      - {center: [25.375, 27.981, 27.533], radius: 3.7}
      - {center: [23.658, 32.525, 26.35], radius: 3.7}
      - {center: [21.941, 37.07, 25.167], radius: 3.7}
      - {center: [20.223, 41.614, 23.984], radius: 3.7}
      - {center: [18.506, 46.159, 22.801], radius: 3.7}
      - {center: [25.169, 26.65, 22.718], radius: 3.7}
      - {center: [23.452, 31.194, 21.535], radius: 3.7}
      - {center: [21.735, 35.739, 20.352], radius: 3.7}
      - {center: [20.018, 40.283, 19.169], radius: 3.7}
      - {center: [18.301, 44.828, 17.986], radius: 3.7}
      - {center: [16.583, 49.372, 16.803], radius: 3.7}
      - {center: [24.963, 25.319, 17.902], radius: 3.7}
      - {center: [23.246, 29.863, 16.72], radius: 3.7}
      - {center: [21.529, 34.408, 15.537], radius: 3.7}
      - {center: [19.812, 38.952, 14.354], radius: 3.7}
      - {center: [18.095, 43.497, 13.171], radius: 3.7}
      - {center: [16.378, 48.041, 11.988], radius: 3.7}
      - {center: [24.757, 23.988, 13.087], radius: 3.7}
      - {center: [23.04, 28.532, 11.904], radius: 3.7}
      - {center: [21.323, 33.077, 10.721], radius: 3.7}
      - {center: [19.606, 37.621, 9.539], radius: 3.7}
      - {center: [24.552, 22.657, 8.272], radius: 3.7}
      - {center: [22.835, 27.201, 7.089], radius: 3.7}
      - {center: [21.117, 31.745, 5.906], radius: 3.7}
      - {center: [19.4, 36.29, 4.723], radius: 3.7}
      - {center: [14.249, 49.923, 1.175], radius: 3.7}
      - {center: [24.346, 21.325, 3.457], radius: 3.7}
      - {center: [22.629, 25.87, 2.274], radius: 3.7}
      - {center: [20.912, 30.414, 1.091], radius: 3.7}
      - {center: [35.696, 31.512, 26.116], radius: 3.7}
      - {center: [33.979, 36.056, 24.933], radius: 3.7}
      - {center: [32.262, 40.601, 23.75], radius: 3.7}
      - {center: [30.544, 45.145, 22.567], radius: 3.7}
      - {center: [28.827, 49.69, 21.384], radius: 3.7}
      - {center: [35.49, 30.181, 21.3], radius: 3.7}
      - {center: [33.773, 34.725, 20.118], radius: 3.7}
      - {center: [32.056, 39.27, 18.935], radius: 3.7}
      - {center: [30.339, 43.814, 17.752], radius: 3.7}
      - {center: [28.622, 48.359, 16.569], radius: 3.7}
      - {center: [35.284, 28.85, 16.485], radius: 3.7}
      - {center: [30.133, 42.483, 12.937], radius: 3.7}
      - {center: [28.416, 47.028, 11.754], radius: 3.7}
      - {center: [35.079, 27.519, 11.67], radius: 3.7}
      - {center: [29.927, 41.152, 8.121], radius: 3.7}
      - {center: [28.21, 45.696, 6.938], radius: 3.7}
      - {center: [34.873, 26.187, 6.855], radius: 3.7}
      - {center: [33.156, 30.732, 5.672], radius: 3.7}
      - {center: [31.438, 35.276, 4.489], radius: 3.7}
      - {center: [29.721, 39.821, 3.306], radius: 3.7}
      - {center: [28.004, 44.365, 2.123], radius: 3.7}
      - {center: [26.287, 48.91, 0.94], radius: 3.7}
      - {center: [34.667, 24.856, 2.04], radius: 3.7}
      - {center: [32.95, 29.401, 0.857], radius: 3.7}
    oracle: {waypoints: [[10.408, 34.474, 10.802], [19.75, 20.25, 12.25], [21.75, 18.25, 12.25], [24.75, 17.75, 12.25], [28.25, 18.25, 11.75], [37.75, 21.25, 9.75], [39.75, 23.25, 9.75], [40.75, 25.75, 9.25], [40.653, 44.822, 6.649]], planned_length: 61.4965, driven_length: 60.6351, optimal_time: 20.2117, step_limit: 122, oracle_steps: 68, min_clearance: 2.485, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5113, average_visibility: 6.6774, dispersion: 1.3792, characteristic_dimension: 9.5557, tortuosity: 1.9078, trap_depth: 0.0986, score: 0.3214}
  - name: offset_walls3d-hard-033
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 127
    start: {position: [34.509, 6.118, 25.108], heading: 2.824, pitch: 0.0}
    target: {center: [8.674, 28.057, 34.741], radius: 2.0}
    obstacles:
      - {center: [34.616, 29.285, 17.236], radius: 3.7}
      - {center: [34.98, 27.646, 21.945], radius: 3.7}
      - {center: [35.345, 26.008, 26.655], radius: 3.7}
      - {center: [35.709, 24.369, 31.365], radius: 3.7}
      - {center: [36.074, 22.731, 36.075], radius: 3.7}
      - {center: [36.439, 21.092, 40.785], radius: 3.7}
      - {center: [36.803, 19.453, 45.494], radius: 3.7}
      - {center: [31.235, 25.732, 16.261], radius: 3.7}
      - {center: [31.6, 24.094, 20.971], radius: 3.7}
      - {center: [31.964, 22.455, 25.681], radius: 3.7}
      - {center: [32.329, 20.816, 30.391], radius: 3.7}
      - {center: [32.694, 19.178, 35.1], radius: 3.7}
      - {center: [33.058, 17.539, 39.81], radius: 3.7}
      - {center: [33.423, 15.9, 44.52], radius: 3.7}
      - {center: [27.855, 22.179, 15.287], radius: 3.7}
      - {center: [28.219, 20.541, 19.997], radius: 3.7}
      - {center: [28.584, 18.902, 24.706], radius: 3.7}
      - {center: [28.948, 17.263, 29.416], radius: 3.7}
      - {center: [29.313, 15.625, 34.126], radius: 3.7}
      - {center: [29.678, 13.986, 38.836], radius: 3.7}
      - {center: [30.042, 12.347, 43.545], radius: 3.7}
      - {center: [24.474, 18.627, 14.312], radius: 3.7}
      - {center: [24.839, 16.988, 19.022], radius: 3.7}
      - {center: [25.203, 15.349, 23.732], radius: 3.7}
      - {center: [25.568, 13.711, 28.442], radius: 3.7}
      - {center: [25.933, 12.072, 33.151], radius: 3.7}
      - {center: [26.297, 10.433, 37.861], radius: 3.7}
      - {center: [26.662, 8.795, 42.571], radius: 3.7}
      - {center: [21.094, 15.074, 13.338], radius: 3.7}
      - {center: [21.458, 13.435, 18.048], radius: 3.7}
      - {center: [21.823, 11.796, 22.757], radius: 3.7}
      - {center: [22.917, 6.88, 36.887], radius: 3.7}
      - {center: [23.281, 5.242, 41.597], radius: 3.7}
      - {center: [17.713, 11.521, 12.363], radius: 3.7}
      - {center: [18.078, 9.882, 17.073], radius: 3.7}
      - {center: [18.442, 8.244, 21.783], radius: 3.7}
      - {center: [19.536, 3.328, 35.912], radius: 3.7}
      - {center: [19.901, 1.689, 40.622], radius: 3.7}
      - {center: [14.333, 7.968, 11.389], radius: 3.7}
      - {center: [14.697, 6.329, 16.099], radius: 3.7}
      - {center: [15.062, 4.691, 20.809], radius: 3.7}
      - {center: [15.426, 3.052, 25.518], radius: 3.7}
      - {center: [15.791, 1.413, 30.228], radius: 3.7}
      - {center: [26.55, 36.134, 20.243], radius: 3.7}
      - {center: [26.915, 34.496, 24.953], radius: 3.7}
      - {center: [27.28, 32.857, 29.663], radius: 3.7}
      - {center: [27.644, 31.218, 34.372], radius: 3.7}
      - {center: [28.009, 29.58, 39.082], radius: 3.7}
      - {center: [28.373, 27.941, 43.792], radius: 3.7}
      - {center: [28.738, 26.302, 48.502], radius: 3.7}
      - {center: [23.17, 32.581, 19.269], radius: 3.7}
      - {center: [23.535, 30.943, 23.978], radius: 3.7}
      - {center: [24.628, 26.027, 38.108], radius: 3.7}
      - {center: [24.993, 24.388, 42.817], radius: 3.7}
      - {center: [25.358, 22.749, 47.527], radius: 3.7}
      - {center: [19.789, 29.029, 18.294], radius: 3.7}
      - {center: [20.154, 27.39, 23.004], radius: 3.7}
      - {center: [21.248, 22.474, 37.133], radius: 3.7}
      - {center: [21.612, 20.835, 41.843], radius: 3.7}
      - {center: [21.977, 19.197, 46.553], radius: 3.7}
      - {center: [16.409, 25.476, 17.32], radius: 3.7}
      - {center: [16.774, 23.837, 22.029], radius: 3.7}
      - {center: [17.138, 22.198, 26.739], radius: 3.7}
      - {center: [17.503, 20.56, 31.449], radius: 3.7}
      - {center: [17.867, 18.921, 36.159], radius: 3.7}
      - {center: [18.232, 17.282, 40.869], radius: 3.7}
      - {center: [18.597, 15.644, 45.578], radius: 3.7}
      - {center: [13.028, 21.923, 16.345], radius: 3.7}
      - {center: [13.393, 20.284, 21.055], radius: 3.7}
      - {center: [13.758, 18.645, 25.765], radius: 3.7}
      - {center: [14.122, 17.007, 30.475], radius: 3.7}
      - {center: [14.487, 15.368, 35.184], radius: 3.7}
      - {center: [14.851, 13.73, 39.894], radius: 3.7}
      - {center: [15.216, 12.091, 44.604], radius: 3.7}
      - {center: [9.648, 18.37, 15.371], radius: 3.7}
      - {center: [10.013, 16.731, 20.081], radius: 3.7}
      - {center: [10.377, 15.093, 24.79], radius: 3.7}
      - {center: [10.742, 13.454, 29.5], radius: 3.7}
      - {center: [11.106, 11.815, 34.21], radius: 3.7}
      - {center: [11.471, 10.177, 38.92], radius: 3.7}
      - {center: [11.836, 8.538, 43.629], radius: 3.7}
      - {center: [6.268, 14.817, 14.396], radius: 3.7}
      - {center: [6.632, 13.178, 19.106], radius: 3.7}
      - {center: [6.997, 11.54, 23.816], radius: 3.7}
      - {center: [7.361, 9.901, 28.526], radius: 3.7}
      - {center: [7.726, 8.262, 33.235], radius: 3.7}
      - {center: [8.091, 6.624, 37.945], radius: 3.7}
      - {center: [8.455, 4.985, 42.655], radius: 3.7}
    oracle: {waypoints: [[34.509, 6.118, 25.108], [41.75, 22.75, 32.25], [41.75, 25.25, 33.25], [40.25, 27.25, 34.75], [31.75, 36.25, 34.75], [28.25, 37.75, 34.75], [24.25, 36.75, 34.75], [8.674, 28.057, 34.741]], planned_length: 63.2513, driven_length: 63.0091, optimal_time: 21.003, step_limit: 127, oracle_steps: 72, min_clearance: 2.5191, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.7218, dispersion: 1.1451, characteristic_dimension: 9.5203, tortuosity: 1.7951, trap_depth: 0.6145, score: 0.3231}
  - name: offset_walls3d-hard-034
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [12.129, 30.665, 21.139], heading: -0.247, pitch: 0.0}
    target: {center: [36.741, 9.743, 15.832], radius: 2.0}
    obstacles:
      - {center: [14.921, 15.082, 38.055], radius: 3.7}
      - {center: [17.846, 18.882, 36.639], radius: 3.7}
      - {center: [20.771, 22.682, 35.224], radius: 3.7}
      - {center: [23.696, 26.482, 33.808], radius: 3.7}
      - {center: [26.621, 30.282, 32.392], radius: 3.7}
      - {center: [29.546, 34.082, 30.976], radius: 3.7}
      - {center: [32.471, 37.882, 29.56], radius: 3.7}
      - {center: [13.4, 14.491, 33.329], radius: 3.7}
      - {center: [16.325, 18.291, 31.913], radius: 3.7}
      - {center: [19.25, 22.091, 30.497], radius: 3.7}
      - {center: [22.175, 25.891, 29.081], radius: 3.7}
      - {center: [25.1, 29.691, 27.665], radius: 3.7}
      - {center: [28.025, 33.491, 26.25], radius: 3.7}
      - {center: [30.95, 37.291, 24.834], radius: 3.7}
      - {center: [11.879, 13.901, 28.602], radius: 3.7}
      - {center: [20.654, 25.301, 24.355], radius: 3.7}
      - {center: [23.579, 29.101, 22.939], radius: 3.7}
      - {center: [26.504, 32.901, 21.523], radius: 3.7}
      - {center: [29.429, 36.701, 20.107], radius: 3.7}
      - {center: [10.358, 13.311, 23.876], radius: 3.7}
      - {center: [19.134, 24.711, 19.629], radius: 3.7}
      - {center: [22.059, 28.511, 18.213], radius: 3.7}
      - {center: [24.984, 32.311, 16.797], radius: 3.7}
      - {center: [27.909, 36.111, 15.381], radius: 3.7}
      - {center: [8.838, 12.72, 19.15], radius: 3.7}
      - {center: [17.613, 24.12, 14.902], radius: 3.7}
      - {center: [20.538, 27.92, 13.486], radius: 3.7}
      - {center: [23.463, 31.72, 12.071], radius: 3.7}
      - {center: [26.388, 35.52, 10.655], radius: 3.7}
      - {center: [7.317, 12.13, 14.423], radius: 3.7}
      - {center: [10.242, 15.93, 13.007], radius: 3.7}
      - {center: [13.167, 19.73, 11.592], radius: 3.7}
      - {center: [16.092, 23.53, 10.176], radius: 3.7}
      - {center: [19.017, 27.33, 8.76], radius: 3.7}
      - {center: [21.942, 31.13, 7.344], radius: 3.7}
      - {center: [24.867, 34.93, 5.928], radius: 3.7}
      - {center: [5.796, 11.54, 9.697], radius: 3.7}
      - {center: [8.721, 15.34, 8.281], radius: 3.7}
      - {center: [11.646, 19.14, 6.865], radius: 3.7}
      - {center: [14.571, 22.94, 5.449], radius: 3.7}
      - {center: [17.496, 26.74, 4.034], radius: 3.7}
      - {center: [20.421, 30.54, 2.618], radius: 3.7}
      - {center: [23.346, 34.339, 1.202], radius: 3.7}
      - {center: [23.191, 8.051, 36.272], radius: 3.7}
      - {center: [26.116, 11.851, 34.856], radius: 3.7}
      - {center: [29.041, 15.651, 33.44], radius: 3.7}
      - {center: [31.966, 19.451, 32.025], radius: 3.7}
      - {center: [34.891, 23.251, 30.609], radius: 3.7}
      - {center: [37.816, 27.051, 29.193], radius: 3.7}
      - {center: [40.741, 30.851, 27.777], radius: 3.7}
      - {center: [21.67, 7.461, 31.546], radius: 3.7}
      - {center: [24.595, 11.261, 30.13], radius: 3.7}
      - {center: [27.52, 15.061, 28.714], radius: 3.7}
      - {center: [30.445, 18.861, 27.298], radius: 3.7}
      - {center: [33.37, 22.661, 25.882], radius: 3.7}
      - {center: [36.295, 26.461, 24.467], radius: 3.7}
      - {center: [39.22, 30.261, 23.051], radius: 3.7}
      - {center: [20.149, 6.871, 26.819], radius: 3.7}
      - {center: [23.074, 10.671, 25.404], radius: 3.7}
      - {center: [25.999, 14.471, 23.988], radius: 3.7}
      - {center: [28.924, 18.271, 22.572], radius: 3.7}
      - {center: [37.7, 29.671, 18.324], radius: 3.7}
      - {center: [18.629, 6.28, 22.093], radius: 3.7}
      - {center: [21.554, 10.08, 20.677], radius: 3.7}
      - {center: [24.479, 13.88, 19.261], radius: 3.7}
      - {center: [27.404, 17.68, 17.846], radius: 3.7}
      - {center: [36.179, 29.08, 13.598], radius: 3.7}
      - {center: [17.108, 5.69, 17.367], radius: 3.7}
      - {center: [20.033, 9.49, 15.951], radius: 3.7}
      - {center: [22.958, 13.29, 14.535], radius: 3.7}
      - {center: [25.883, 17.09, 13.119], radius: 3.7}
      - {center: [34.658, 28.49, 8.872], radius: 3.7}
      - {center: [15.587, 5.1, 12.64], radius: 3.7}
      - {center: [18.512, 8.9, 11.224], radius: 3.7}
      - {center: [21.437, 12.7, 9.809], radius: 3.7}
      - {center: [24.362, 16.5, 8.393], radius: 3.7}
      - {center: [27.287, 20.3, 6.977], radius: 3.7}
      - {center: [30.212, 24.1, 5.561], radius: 3.7}
      - {center: [33.137, 27.9, 4.145], radius: 3.7}
      - {center: [14.066, 4.509, 7.914], radius: 3.7}
      - {center: [16.991, 8.309, 6.498], radius: 3.7}
      - {center: [19.916, 12.109, 5.082], radius: 3.7}
      - {center: [22.841, 15.909, 3.666], radius: 3.7}
      - {center: [25.766, 19.709, 2.251], radius: 3.7}
      - {center: [28.691, 23.509, 0.835], radius: 3.7}
    oracle: {waypoints: [[12.129, 30.665, 21.139], [25.75, 42.25, 16.25], [30.25, 42.25, 16.25], [40.25, 33.75, 14.25], [42.25, 31.75, 14.25], [42.75, 28.25, 14.25], [36.741, 9.743, 15.832]], planned_length: 62.1999, driven_length: 61.2446, optimal_time: 20.4149, step_limit: 123, oracle_steps: 69, min_clearance: 2.399, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5003, average_visibility: 6.6837, dispersion: 1.3333, characteristic_dimension: 9.5361, tortuosity: 1.9, trap_depth: 0.3747, score: 0.3272}
  - name: offset_walls3d-hard-035
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [35.656, 29.305, 18.984], heading: -2.781, pitch: 0.0}
    target: {center: [9.822, 10.019, 21.373], radius: 2.0}
    obstacles:
      - {center: [15.336, 37.733, 29.458], radius: 3.7}
      - {center: [18.272, 33.992, 31.003], radius: 3.7}
      - {center: [21.207, 30.251, 32.548], radius: 3.7}
      - {center: [24.143, 26.51, 34.092], radius: 3.7}
      - {center: [27.079, 22.769, 35.637], radius: 3.7}
      - {center: [30.015, 19.028, 37.182], radius: 3.7}
      - {center: [32.95, 15.287, 38.727], radius: 3.7}
      - {center: [15.981, 36.281, 24.717], radius: 3.7}
      - {center: [18.917, 32.54, 26.262], radius: 3.7}
      - {center: [21.853, 28.799, 27.807], radius: 3.7}
      - {center: [24.788, 25.058, 29.352], radius: 3.7}
      - {center: [30.66, 17.576, 32.441], radius: 3.7}
      - {center: [33.595, 13.835, 33.986], radius: 3.7}
      - {center: [16.626, 34.829, 19.976], radius: 3.7}
      - {center: [19.562, 31.088, 21.521], radius: 3.7}
      - {center: [22.498, 27.347, 23.066], radius: 3.7}
      - {center: [34.241, 12.384, 29.245], radius: 3.7}
      - {center: [17.271, 33.378, 15.235], radius: 3.7}
      - {center: [20.207, 29.637, 16.78], radius: 3.7}
      - {center: [23.143, 25.896, 18.325], radius: 3.7}
      - {center: [26.079, 22.155, 19.87], radius: 3.7}
      - {center: [31.95, 14.673, 22.96], radius: 3.7}
      - {center: [34.886, 10.932, 24.504], radius: 3.7}
      - {center: [17.917, 31.926, 10.494], radius: 3.7}
      - {center: [20.852, 28.185, 12.039], radius: 3.7}
      - {center: [23.788, 24.444, 13.584], radius: 3.7}
      - {center: [26.724, 20.703, 15.129], radius: 3.7}
      - {center: [29.659, 16.962, 16.674], radius: 3.7}
      - {center: [32.595, 13.221, 18.219], radius: 3.7}
      - {center: [35.531, 9.48, 19.764], radius: 3.7}
      - {center: [18.562, 30.475, 5.753], radius: 3.7}
      - {center: [21.497, 26.734, 7.298], radius: 3.7}
      - {center: [24.433, 22.993, 8.843], radius: 3.7}
      - {center: [27.369, 19.252, 10.388], radius: 3.7}
      - {center: [30.305, 15.511, 11.933], radius: 3.7}
      - {center: [33.24, 11.77, 13.478], radius: 3.7}
      - {center: [36.176, 8.029, 15.023], radius: 3.7}
      - {center: [19.207, 29.023, 1.012], radius: 3.7}
      - {center: [22.143, 25.282, 2.557], radius: 3.7}
      - {center: [25.078, 21.541, 4.102], radius: 3.7}
      - {center: [28.014, 17.8, 5.647], radius: 3.7}
      - {center: [30.95, 14.059, 7.192], radius: 3.7}
      - {center: [33.885, 10.318, 8.737], radius: 3.7}
      - {center: [36.821, 6.577, 10.282], radius: 3.7}
      - {center: [6.545, 31.17, 30.271], radius: 3.7}
      - {center: [9.481, 27.429, 31.816], radius: 3.7}
      - {center: [12.417, 23.688, 33.361], radius: 3.7}
      - {center: [15.353, 19.947, 34.906], radius: 3.7}
      - {center: [18.288, 16.206, 36.451], radius: 3.7}
      - {center: [21.224, 12.465, 37.995], radius: 3.7}
      - {center: [24.16, 8.724, 39.54], radius: 3.7}
      - {center: [7.191, 29.719, 25.53], radius: 3.7}
      - {center: [10.126, 25.978, 27.075], radius: 3.7}
      - {center: [13.062, 22.237, 28.62], radius: 3.7}
      - {center: [15.998, 18.496, 30.165], radius: 3.7}
      - {center: [18.933, 14.755, 31.71], radius: 3.7}
      - {center: [21.869, 11.014, 33.255], radius: 3.7}
      - {center: [24.805, 7.273, 34.799], radius: 3.7}
      - {center: [7.836, 28.267, 20.789], radius: 3.7}
      - {center: [10.772, 24.526, 22.334], radius: 3.7}
      - {center: [13.707, 20.785, 23.879], radius: 3.7}
      - {center: [16.643, 17.044, 25.424], radius: 3.7}
      - {center: [19.579, 13.303, 26.969], radius: 3.7}
      - {center: [22.514, 9.562, 28.514], radius: 3.7}
      - {center: [25.45, 5.821, 30.059], radius: 3.7}
      - {center: [8.481, 26.815, 16.048], radius: 3.7}
      - {center: [11.417, 23.074, 17.593], radius: 3.7}
      - {center: [17.288, 15.592, 20.683], radius: 3.7}
      - {center: [20.224, 11.851, 22.228], radius: 3.7}
      - {center: [23.16, 8.11, 23.773], radius: 3.7}
      - {center: [26.095, 4.37, 25.318], radius: 3.7}
      - {center: [9.126, 25.364, 11.307], radius: 3.7}
      - {center: [20.869, 10.4, 17.487], radius: 3.7}
      - {center: [23.805, 6.659, 19.032], radius: 3.7}
      - {center: [26.74, 2.918, 20.577], radius: 3.7}
      - {center: [9.771, 23.912, 6.566], radius: 3.7}
      - {center: [12.707, 20.171, 8.111], radius: 3.7}
      - {center: [18.578, 12.689, 11.201], radius: 3.7}
      - {center: [21.514, 8.948, 12.746], radius: 3.7}
      - {center: [24.45, 5.207, 14.291], radius: 3.7}
      - {center: [27.386, 1.466, 15.836], radius: 3.7}
      - {center: [10.416, 22.46, 1.825], radius: 3.7}
      - {center: [13.352, 18.719, 3.37], radius: 3.7}
      - {center: [16.288, 14.978, 4.915], radius: 3.7}
      - {center: [19.224, 11.238, 6.46], radius: 3.7}
      - {center: [22.159, 7.497, 8.005], radius: 3.7}
      - {center: [25.095, 3.756, 9.55], radius: 3.7}
      - {center: [28.031, 0.015, 11.095], radius: 3.7}
    oracle: {waypoints: [[35.656, 29.305, 18.984], [19.25, 38.25, 11.25], [15.75, 38.25, 11.25], [5.75, 30.75, 11.75], [3.75, 28.75, 12.25], [2.75, 26.75, 13.25], [2.75, 24.25, 14.25], [9.822, 10.019, 21.373]], planned_length: 61.6624, driven_length: 61.2382, optimal_time: 20.4127, step_limit: 123, oracle_steps: 68, min_clearance: 2.59, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.5486, dispersion: 1.8011, characteristic_dimension: 5.6144, tortuosity: 1.9074, trap_depth: 0.1221, score: 0.3938}
  - name: offset_walls3d-hard-036
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 127
    start: {position: [42.456, 11.015, 15.605], heading: -2.975, pitch: 0.0}
    target: {center: [9.595, 5.24, 22.389], radius: 2.0}
    obstacles:
      - {center: [31.445, 2.381, 3.451], radius: 3.7}
      - {center: [30.142, 5.859, 0.104], radius: 3.7}
      - {center: [31.57, 5.872, 7.029], radius: 3.7}
      - {center: [30.267, 9.35, 3.681], radius: 3.7}
      - {center: [28.965, 12.828, 0.334], radius: 3.7}
      - {center: [31.695, 9.362, 10.607], radius: 3.7}
      - {center: [30.392, 12.84, 7.259], radius: 3.7}
      - {center: [29.09, 16.318, 3.911], radius: 3.7}
      - {center: [35.727, 2.419, 24.228], radius: 3.7}
      - {center: [34.425, 5.897, 20.88], radius: 3.7}
      - {center: [33.122, 9.375, 17.532], radius: 3.7}
      - {center: [31.82, 12.853, 14.184], radius: 3.7}
      - {center: [30.518, 16.331, 10.837], radius: 3.7}
      - {center: [29.215, 19.809, 7.489], radius: 3.7}
      - {center: [37.155, 2.432, 31.153], radius: 3.7}
      - {center: [35.852, 5.91, 27.805], radius: 3.7}
      - {center: [34.55, 9.388, 24.458], radius: 3.7}
      - {center: [33.247, 12.866, 21.11], radius: 3.7}
      - {center: [31.945, 16.344, 17.762], radius: 3.7}
      - {center: [30.643, 19.822, 14.414], radius: 3.7}
      - {center: [29.34, 23.299, 11.067], radius: 3.7}
      - {center: [37.28, 5.922, 34.731], radius: 3.7}
      - {center: [35.977, 9.4, 31.383], radius: 3.7}
      - {center: [34.675, 12.878, 28.035], radius: 3.7}
      - {center: [33.373, 16.356, 24.688], radius: 3.7}
      - {center: [32.07, 19.834, 21.34], radius: 3.7}
      - {center: [30.768, 23.312, 17.992], radius: 3.7}
      - {center: [29.465, 26.79, 14.644], radius: 3.7}
      - {center: [37.405, 9.413, 38.309], radius: 3.7}
      - {center: [36.102, 12.891, 34.961], radius: 3.7}
      - {center: [34.8, 16.369, 31.613], radius: 3.7}
      - {center: [33.498, 19.847, 28.265], radius: 3.7}
      - {center: [32.195, 23.325, 24.918], radius: 3.7}
      - {center: [30.893, 26.803, 21.57], radius: 3.7}
      - {center: [29.591, 30.281, 18.222], radius: 3.7}
      - {center: [20.828, 0.515, 5.643], radius: 3.7}
      - {center: [19.526, 3.993, 2.295], radius: 3.7}
      - {center: [22.255, 0.528, 12.569], radius: 3.7}
      - {center: [20.953, 4.006, 9.221], radius: 3.7}
      - {center: [19.651, 7.484, 5.873], radius: 3.7}
      - {center: [18.348, 10.962, 2.525], radius: 3.7}
      - {center: [23.683, 0.541, 19.494], radius: 3.7}
      - {center: [22.38, 4.019, 16.146], radius: 3.7}
      - {center: [21.078, 7.496, 12.799], radius: 3.7}
      - {center: [19.776, 10.974, 9.451], radius: 3.7}
      - {center: [18.473, 14.452, 6.103], radius: 3.7}
      - {center: [25.11, 0.553, 26.42], radius: 3.7}
      - {center: [23.808, 4.031, 23.072], radius: 3.7}
      - {center: [22.506, 7.509, 19.724], radius: 3.7}
      - {center: [21.203, 10.987, 16.376], radius: 3.7}
      - {center: [19.901, 14.465, 13.028], radius: 3.7}
      - {center: [18.599, 17.943, 9.681], radius: 3.7}
      - {center: [26.538, 0.566, 33.345], radius: 3.7}
      - {center: [25.235, 4.044, 29.997], radius: 3.7}
      - {center: [23.933, 7.522, 26.649], radius: 3.7}
      - {center: [20.026, 17.956, 16.606], radius: 3.7}
      - {center: [18.724, 21.434, 13.258], radius: 3.7}
      - {center: [26.663, 4.057, 36.923], radius: 3.7}
      - {center: [25.361, 7.534, 33.575], radius: 3.7}
      - {center: [24.058, 11.012, 30.227], radius: 3.7}
      - {center: [20.151, 21.446, 20.184], radius: 3.7}
      - {center: [18.849, 24.924, 16.836], radius: 3.7}
      - {center: [26.788, 7.547, 40.5], radius: 3.7}
      - {center: [25.486, 11.025, 37.153], radius: 3.7}
      - {center: [24.183, 14.503, 33.805], radius: 3.7}
      - {center: [22.881, 17.981, 30.457], radius: 3.7}
      - {center: [21.579, 21.459, 27.109], radius: 3.7}
      - {center: [20.276, 24.937, 23.761], radius: 3.7}
      - {center: [18.974, 28.415, 20.414], radius: 3.7}
    oracle: {waypoints: [[42.456, 11.015, 15.605], [34.75, 21.75, 5.25], [33.75, 22.75, 4.25], [33.25, 23.25, 4.25], [32.75, 23.75, 4.25], [31.75, 24.75, 4.25], [28.75, 25.25, 4.25], [15.75, 22.75, 6.25], [13.75, 20.75, 6.75], [9.75, 15.75, 11.75], [9.595, 5.24, 22.389]], planned_length: 63.7306, driven_length: 63.21, optimal_time: 21.07, step_limit: 127, oracle_steps: 75, min_clearance: 2.615, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.6275, dispersion: 1.9193, characteristic_dimension: 7.8498, tortuosity: 1.8718, trap_depth: 0.0555, score: 0.3573}
  - name: offset_walls3d-hard-037
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [33.295, 13.928, 30.942], heading: 2.788, pitch: 0.0}
    target: {center: [10.893, 34.031, 40.904], radius: 2.0}
    obstacles:
      - {center: [10.303, 6.995, 29.391], radius: 3.7}
      - {center: [12.597, 10.738, 26.998], radius: 3.7}
      - {center: [14.892, 14.481, 24.605], radius: 3.7}
      - {center: [17.187, 18.224, 22.213], radius: 3.7}
      - {center: [19.482, 21.967, 19.82], radius: 3.7}
      - {center: [21.777, 25.709, 17.428], radius: 3.7}
      - {center: [24.072, 29.452, 15.035], radius: 3.7}
      - {center: [12.996, 7.965, 33.49], radius: 3.7}
      - {center: [15.291, 11.707, 31.098], radius: 3.7}
      - {center: [19.88, 19.193, 26.312], radius: 3.7}
      - {center: [22.175, 22.936, 23.92], radius: 3.7}
      - {center: [24.47, 26.679, 21.527], radius: 3.7}
      - {center: [26.765, 30.422, 19.135], radius: 3.7}
      - {center: [15.689, 8.934, 37.59], radius: 3.7}
      - {center: [22.573, 20.163, 30.412], radius: 3.7}
      - {center: [24.868, 23.906, 28.02], radius: 3.7}
      - {center: [27.163, 27.648, 25.627], radius: 3.7}
      - {center: [29.458, 31.391, 23.234], radius: 3.7}
      - {center: [18.382, 9.903, 41.69], radius: 3.7}
      - {center: [25.267, 21.132, 34.512], radius: 3.7}
      - {center: [27.561, 24.875, 32.119], radius: 3.7}
      - {center: [29.856, 28.618, 29.727], radius: 3.7}
      - {center: [32.151, 32.361, 27.334], radius: 3.7}
      - {center: [21.075, 10.873, 45.789], radius: 3.7}
      - {center: [23.37, 14.616, 43.397], radius: 3.7}
      - {center: [25.665, 18.359, 41.004], radius: 3.7}
      - {center: [27.96, 22.102, 38.611], radius: 3.7}
      - {center: [30.254, 25.844, 36.219], radius: 3.7}
      - {center: [32.549, 29.587, 33.826], radius: 3.7}
      - {center: [34.844, 33.33, 31.434], radius: 3.7}
      - {center: [23.768, 11.842, 49.889], radius: 3.7}
      - {center: [26.063, 15.585, 47.496], radius: 3.7}
      - {center: [28.358, 19.328, 45.104], radius: 3.7}
      - {center: [30.653, 23.071, 42.711], radius: 3.7}
      - {center: [32.948, 26.814, 40.318], radius: 3.7}
      - {center: [35.242, 30.557, 37.926], radius: 3.7}
      - {center: [37.537, 34.3, 35.533], radius: 3.7}
      - {center: [31.051, 20.298, 49.203], radius: 3.7}
      - {center: [33.346, 24.041, 46.811], radius: 3.7}
      - {center: [35.641, 27.783, 44.418], radius: 3.7}
      - {center: [37.936, 31.526, 42.026], radius: 3.7}
      - {center: [40.23, 35.269, 39.633], radius: 3.7}
      - {center: [2.53, 13.97, 32.847], radius: 3.7}
      - {center: [4.825, 17.713, 30.454], radius: 3.7}
      - {center: [7.12, 21.456, 28.062], radius: 3.7}
      - {center: [9.415, 25.198, 25.669], radius: 3.7}
      - {center: [11.71, 28.941, 23.277], radius: 3.7}
      - {center: [14.005, 32.684, 20.884], radius: 3.7}
      - {center: [16.299, 36.427, 18.491], radius: 3.7}
      - {center: [5.224, 14.939, 36.947], radius: 3.7}
      - {center: [7.518, 18.682, 34.554], radius: 3.7}
      - {center: [9.813, 22.425, 32.161], radius: 3.7}
      - {center: [12.108, 26.168, 29.769], radius: 3.7}
      - {center: [14.403, 29.911, 27.376], radius: 3.7}
      - {center: [16.698, 33.654, 24.984], radius: 3.7}
      - {center: [18.993, 37.397, 22.591], radius: 3.7}
      - {center: [7.917, 15.909, 41.046], radius: 3.7}
      - {center: [10.212, 19.652, 38.654], radius: 3.7}
      - {center: [12.506, 23.394, 36.261], radius: 3.7}
      - {center: [14.801, 27.137, 33.868], radius: 3.7}
      - {center: [17.096, 30.88, 31.476], radius: 3.7}
      - {center: [19.391, 34.623, 29.083], radius: 3.7}
      - {center: [21.686, 38.366, 26.691], radius: 3.7}
      - {center: [10.61, 16.878, 45.146], radius: 3.7}
      - {center: [12.905, 20.621, 42.753], radius: 3.7}
      - {center: [15.199, 24.364, 40.361], radius: 3.7}
      - {center: [17.494, 28.107, 37.968], radius: 3.7}
      - {center: [24.379, 39.335, 30.79], radius: 3.7}
      - {center: [13.303, 17.848, 49.246], radius: 3.7}
      - {center: [15.598, 21.591, 46.853], radius: 3.7}
      - {center: [17.893, 25.333, 44.46], radius: 3.7}
      - {center: [20.187, 29.076, 42.068], radius: 3.7}
      - {center: [27.072, 40.305, 34.89], radius: 3.7}
      - {center: [20.586, 26.303, 48.56], radius: 3.7}
      - {center: [22.881, 30.046, 46.167], radius: 3.7}
      - {center: [27.47, 37.532, 41.382], radius: 3.7}
      - {center: [29.765, 41.274, 38.99], radius: 3.7}
      - {center: [27.868, 34.758, 47.874], radius: 3.7}
      - {center: [30.163, 38.501, 45.482], radius: 3.7}
      - {center: [32.458, 42.244, 43.089], radius: 3.7}
    oracle: {waypoints: [[33.295, 13.928, 30.942], [35.75, 30.75, 22.25], [35.75, 33.75, 22.25], [34.25, 35.75, 22.25], [26.25, 43.75, 26.75], [25.25, 44.75, 27.75], [22.75, 45.25, 28.75], [20.75, 44.75, 30.75], [10.893, 34.031, 40.904]], planned_length: 61.8649, driven_length: 61.4591, optimal_time: 20.4864, step_limit: 123, oracle_steps: 70, min_clearance: 2.399, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.6564, dispersion: 1.7751, characteristic_dimension: 7.9257, tortuosity: 1.9513, trap_depth: 0.0783, score: 0.3566}
  - name: offset_walls3d-hard-038
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [17.306, 29.66, 21.983], heading: -0.7, pitch: 0.0}
    target: {center: [40.86, 7.194, 24.329], radius: 2.0}
    obstacles:
      - {center: [25.234, 21.308, 1.552], radius: 3.7}
      - {center: [22.671, 18.999, 5.172], radius: 3.7}
      - {center: [20.109, 16.691, 8.792], radius: 3.7}
      - {center: [17.547, 14.383, 12.412], radius: 3.7}
      - {center: [14.984, 12.074, 16.033], radius: 3.7}
      - {center: [12.422, 9.766, 19.653], radius: 3.7}
      - {center: [9.86, 7.458, 23.273], radius: 3.7}
      - {center: [27.56, 24.105, 4.981], radius: 3.7}
      - {center: [24.998, 21.796, 8.602], radius: 3.7}
      - {center: [22.435, 19.488, 12.222], radius: 3.7}
      - {center: [19.873, 17.18, 15.842], radius: 3.7}
      - {center: [17.311, 14.871, 19.463], radius: 3.7}
      - {center: [14.749, 12.563, 23.083], radius: 3.7}
      - {center: [12.186, 10.255, 26.703], radius: 3.7}
      - {center: [29.886, 26.902, 8.411], radius: 3.7}
      - {center: [27.324, 24.594, 12.032], radius: 3.7}
      - {center: [24.762, 22.285, 15.652], radius: 3.7}
      - {center: [22.199, 19.977, 19.272], radius: 3.7}
      - {center: [19.637, 17.669, 22.893], radius: 3.7}
      - {center: [17.075, 15.36, 26.513], radius: 3.7}
      - {center: [14.513, 13.052, 30.133], radius: 3.7}
      - {center: [32.213, 29.699, 11.841], radius: 3.7}
      - {center: [29.65, 27.391, 15.462], radius: 3.7}
      - {center: [27.088, 25.082, 19.082], radius: 3.7}
      - {center: [24.526, 22.774, 22.702], radius: 3.7}
      - {center: [19.401, 18.157, 29.943], radius: 3.7}
      - {center: [16.839, 15.849, 33.563], radius: 3.7}
      - {center: [34.539, 32.496, 15.271], radius: 3.7}
      - {center: [31.977, 30.188, 18.892], radius: 3.7}
      - {center: [29.414, 27.879, 22.512], radius: 3.7}
      - {center: [19.165, 18.646, 36.993], radius: 3.7}
      - {center: [36.865, 35.293, 18.701], radius: 3.7}
      - {center: [34.303, 32.985, 22.322], radius: 3.7}
      - {center: [31.741, 30.676, 25.942], radius: 3.7}
      - {center: [29.179, 28.368, 29.562], radius: 3.7}
      - {center: [21.492, 21.443, 40.423], radius: 3.7}
      - {center: [39.192, 38.09, 22.131], radius: 3.7}
      - {center: [36.629, 35.782, 25.751], radius: 3.7}
      - {center: [34.067, 33.473, 29.372], radius: 3.7}
      - {center: [31.505, 31.165, 32.992], radius: 3.7}
      - {center: [28.943, 28.857, 36.612], radius: 3.7}
      - {center: [26.38, 26.548, 40.233], radius: 3.7}
      - {center: [23.818, 24.24, 43.853], radius: 3.7}
      - {center: [33.173, 13.735, 2.342], radius: 3.7}
      - {center: [30.61, 11.427, 5.962], radius: 3.7}
      - {center: [28.048, 9.118, 9.583], radius: 3.7}
      - {center: [25.486, 6.81, 13.203], radius: 3.7}
      - {center: [22.924, 4.502, 16.823], radius: 3.7}
      - {center: [20.361, 2.193, 20.444], radius: 3.7}
      - {center: [35.499, 16.532, 5.772], radius: 3.7}
      - {center: [27.812, 9.607, 16.633], radius: 3.7}
      - {center: [25.25, 7.299, 20.253], radius: 3.7}
      - {center: [22.688, 4.991, 23.873], radius: 3.7}
      - {center: [20.125, 2.682, 27.494], radius: 3.7}
      - {center: [37.825, 19.329, 9.202], radius: 3.7}
      - {center: [27.576, 10.096, 23.683], radius: 3.7}
      - {center: [25.014, 7.788, 27.303], radius: 3.7}
      - {center: [22.452, 5.479, 30.924], radius: 3.7}
      - {center: [40.152, 22.126, 12.632], radius: 3.7}
      - {center: [37.59, 19.818, 16.252], radius: 3.7}
      - {center: [32.465, 15.201, 23.493], radius: 3.7}
      - {center: [29.903, 12.893, 27.113], radius: 3.7}
      - {center: [27.34, 10.585, 30.733], radius: 3.7}
      - {center: [24.778, 8.276, 34.354], radius: 3.7}
      - {center: [42.478, 24.923, 16.062], radius: 3.7}
      - {center: [39.916, 22.615, 19.682], radius: 3.7}
      - {center: [37.354, 20.307, 23.302], radius: 3.7}
      - {center: [34.791, 17.998, 26.923], radius: 3.7}
      - {center: [32.229, 15.69, 30.543], radius: 3.7}
      - {center: [29.667, 13.382, 34.163], radius: 3.7}
      - {center: [27.104, 11.073, 37.784], radius: 3.7}
      - {center: [44.805, 27.72, 19.492], radius: 3.7}
      - {center: [42.242, 25.412, 23.112], radius: 3.7}
      - {center: [39.68, 23.104, 26.732], radius: 3.7}
      - {center: [37.118, 20.795, 30.353], radius: 3.7}
      - {center: [34.555, 18.487, 33.973], radius: 3.7}
      - {center: [31.993, 16.179, 37.593], radius: 3.7}
      - {center: [29.431, 13.87, 41.213], radius: 3.7}
      - {center: [47.131, 30.517, 22.922], radius: 3.7}
      - {center: [44.569, 28.209, 26.542], radius: 3.7}
      - {center: [42.006, 25.901, 30.162], radius: 3.7}
      - {center: [39.444, 23.592, 33.783], radius: 3.7}
      - {center: [36.882, 21.284, 37.403], radius: 3.7}
      - {center: [34.319, 18.976, 41.023], radius: 3.7}
      - {center: [31.757, 16.668, 44.643], radius: 3.7}
    oracle: {waypoints: [[17.306, 29.66, 21.983], [29.25, 35.25, 10.75], [30.75, 35.25, 9.25], [33.75, 35.25, 8.75], [35.25, 34.25, 8.75], [35.75, 33.75, 8.75], [36.25, 33.25, 8.75], [44.25, 25.25, 8.75], [46.25, 23.25, 10.75], [46.25, 21.25, 11.75], [46.25, 19.75, 13.25], [40.86, 7.194, 24.329]], planned_length: 62.4291, driven_length: 61.9011, optimal_time: 20.6337, step_limit: 124, oracle_steps: 75, min_clearance: 2.4561, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4932, average_visibility: 6.6026, dispersion: 1.992, characteristic_dimension: 6.3436, tortuosity: 1.913, trap_depth: 0.6907, score: 0.3995}
  - name: offset_walls3d-hard-039
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 127
    start: {position: [5.907, 5.2, 11.739], heading: 1.851, pitch: 0.0}
    target: {center: [7.339, 39.508, 5.797], radius: 2.0}
    obstacles:
      - {center: [18.084, 14.898, 0.527], radius: 3.7}
      - {center: [21.212, 15.437, 4.391], radius: 3.7}
      - {center: [24.341, 15.975, 8.254], radius: 3.7}
      - {center: [27.469, 16.514, 12.117], radius: 3.7}
      - {center: [17.317, 16.129, 7.448], radius: 3.7}
      - {center: [20.445, 16.667, 11.311], radius: 3.7}
      - {center: [23.574, 17.206, 15.174], radius: 3.7}
      - {center: [13.422, 16.821, 10.506], radius: 3.7}
      - {center: [16.55, 17.359, 14.369], radius: 3.7}
      - {center: [19.678, 17.898, 18.232], radius: 3.7}
      - {center: [0.142, 15.897, 1.974], radius: 3.7}
      - {center: [3.27, 16.436, 5.837], radius: 3.7}
      - {center: [6.399, 16.974, 9.7], radius: 3.7}
      - {center: [9.527, 17.513, 13.563], radius: 3.7}
      - {center: [12.655, 18.051, 17.427], radius: 3.7}
      - {center: [15.783, 18.59, 21.29], radius: 3.7}
      - {center: [2.504, 17.666, 12.758], radius: 3.7}
      - {center: [5.632, 18.205, 16.621], radius: 3.7}
      - {center: [8.76, 18.743, 20.484], radius: 3.7}
      - {center: [11.888, 19.282, 24.347], radius: 3.7}
      - {center: [1.737, 18.897, 19.679], radius: 3.7}
      - {center: [4.865, 19.436, 23.542], radius: 3.7}
      - {center: [7.993, 19.974, 27.405], radius: 3.7}
      - {center: [0.97, 20.128, 26.599], radius: 3.7}
      - {center: [4.098, 20.666, 30.463], radius: 3.7}
      - {center: [21.664, 26.266, 2.515], radius: 3.7}
      - {center: [24.792, 26.805, 6.378], radius: 3.7}
      - {center: [27.921, 27.343, 10.241], radius: 3.7}
      - {center: [14.641, 26.42, 1.709], radius: 3.7}
      - {center: [17.769, 26.958, 5.573], radius: 3.7}
      - {center: [20.897, 27.497, 9.436], radius: 3.7}
      - {center: [24.025, 28.035, 13.299], radius: 3.7}
      - {center: [7.617, 26.573, 0.904], radius: 3.7}
      - {center: [10.746, 27.112, 4.767], radius: 3.7}
      - {center: [13.874, 27.65, 8.63], radius: 3.7}
      - {center: [17.002, 28.189, 12.493], radius: 3.7}
      - {center: [20.13, 28.727, 16.357], radius: 3.7}
      - {center: [0.594, 26.727, 0.098], radius: 3.7}
      - {center: [3.722, 27.265, 3.961], radius: 3.7}
      - {center: [6.85, 27.804, 7.825], radius: 3.7}
      - {center: [9.979, 28.342, 11.688], radius: 3.7}
      - {center: [13.107, 28.881, 15.551], radius: 3.7}
      - {center: [16.235, 29.419, 19.414], radius: 3.7}
      - {center: [9.212, 29.573, 18.609], radius: 3.7}
      - {center: [12.34, 30.112, 22.472], radius: 3.7}
      - {center: [5.317, 30.265, 21.666], radius: 3.7}
      - {center: [8.445, 30.804, 25.529], radius: 3.7}
      - {center: [1.421, 30.957, 24.724], radius: 3.7}
      - {center: [4.55, 31.496, 28.587], radius: 3.7}
    oracle: {waypoints: [[5.907, 5.2, 11.739], [18.25, 13.25, 23.75], [19.75, 14.75, 24.25], [21.25, 16.75, 24.25], [21.25, 19.75, 24.25], [21.25, 30.75, 23.25], [21.25, 33.25, 20.75], [15.25, 38.75, 14.75], [7.339, 39.508, 5.797]], planned_length: 63.3546, driven_length: 63.0206, optimal_time: 21.0069, step_limit: 127, oracle_steps: 76, min_clearance: 2.5749, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.6916, dispersion: 1.4614, characteristic_dimension: 9.5409, tortuosity: 1.818, trap_depth: 0.2178, score: 0.3217}
  - name: offset_walls3d-hard-040
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 122
    start: {position: [16.139, 42.333, 15.391], heading: -1.81, pitch: 0.0}
    target: {center: [8.556, 12.574, 10.659], radius: 2.0}
    obstacles:
      - {center: [3.654, 33.073, 26.079], radius: 3.7}
      - {center: [8.145, 31.661, 27.763], radius: 3.7}
      - {center: [12.637, 30.249, 29.446], radius: 3.7}
      - {center: [17.128, 28.837, 31.13], radius: 3.7}
      - {center: [21.619, 27.424, 32.814], radius: 3.7}
      - {center: [0.99, 34.758, 19.749], radius: 3.7}
      - {center: [5.482, 33.346, 21.433], radius: 3.7}
      - {center: [9.973, 31.934, 23.117], radius: 3.7}
      - {center: [14.464, 30.522, 24.8], radius: 3.7}
      - {center: [18.955, 29.11, 26.484], radius: 3.7}
      - {center: [23.447, 27.698, 28.168], radius: 3.7}
      - {center: [2.818, 35.032, 15.103], radius: 3.7}
      - {center: [7.309, 33.619, 16.787], radius: 3.7}
      - {center: [11.801, 32.207, 18.471], radius: 3.7}
      - {center: [16.292, 30.795, 20.154], radius: 3.7}
      - {center: [20.783, 29.383, 21.838], radius: 3.7}
      - {center: [25.274, 27.971, 23.522], radius: 3.7}
      - {center: [0.154, 36.717, 8.774], radius: 3.7}
      - {center: [4.646, 35.305, 10.457], radius: 3.7}
      - {center: [9.137, 33.893, 12.141], radius: 3.7}
      - {center: [13.628, 32.481, 13.825], radius: 3.7}
      - {center: [27.102, 28.244, 18.876], radius: 3.7}
      - {center: [1.982, 36.99, 4.128], radius: 3.7}
      - {center: [6.473, 35.578, 5.811], radius: 3.7}
      - {center: [10.965, 34.166, 7.495], radius: 3.7}
      - {center: [15.456, 32.754, 9.179], radius: 3.7}
      - {center: [28.929, 28.517, 14.23], radius: 3.7}
      - {center: [8.301, 35.851, 1.165], radius: 3.7}
      - {center: [12.792, 34.439, 2.849], radius: 3.7}
      - {center: [17.283, 33.027, 4.533], radius: 3.7}
      - {center: [21.775, 31.615, 6.216], radius: 3.7}
      - {center: [26.266, 30.203, 7.9], radius: 3.7}
      - {center: [30.757, 28.79, 9.584], radius: 3.7}
      - {center: [23.602, 31.888, 1.57], radius: 3.7}
      - {center: [28.093, 30.476, 3.254], radius: 3.7}
      - {center: [32.585, 29.064, 4.938], radius: 3.7}
      - {center: [0.97, 22.538, 24.403], radius: 3.7}
      - {center: [5.461, 21.126, 26.087], radius: 3.7}
      - {center: [9.952, 19.714, 27.771], radius: 3.7}
      - {center: [14.443, 18.302, 29.454], radius: 3.7}
      - {center: [18.935, 16.889, 31.138], radius: 3.7}
      - {center: [2.797, 22.811, 19.757], radius: 3.7}
      - {center: [7.289, 21.399, 21.441], radius: 3.7}
      - {center: [11.78, 19.987, 23.125], radius: 3.7}
      - {center: [16.271, 18.575, 24.809], radius: 3.7}
      - {center: [20.762, 17.163, 26.492], radius: 3.7}
      - {center: [9.116, 21.672, 16.795], radius: 3.7}
      - {center: [13.607, 20.26, 18.479], radius: 3.7}
      - {center: [18.099, 18.848, 20.163], radius: 3.7}
      - {center: [22.59, 17.436, 21.846], radius: 3.7}
      - {center: [10.944, 21.945, 12.149], radius: 3.7}
      - {center: [15.435, 20.533, 13.833], radius: 3.7}
      - {center: [19.926, 19.121, 15.517], radius: 3.7}
      - {center: [24.417, 17.709, 17.2], radius: 3.7}
      - {center: [3.789, 25.043, 4.136], radius: 3.7}
      - {center: [8.28, 23.631, 5.82], radius: 3.7}
      - {center: [12.771, 22.219, 7.503], radius: 3.7}
      - {center: [17.263, 20.807, 9.187], radius: 3.7}
      - {center: [21.754, 19.394, 10.871], radius: 3.7}
      - {center: [26.245, 17.982, 12.554], radius: 3.7}
      - {center: [10.108, 23.904, 1.174], radius: 3.7}
      - {center: [14.599, 22.492, 2.857], radius: 3.7}
      - {center: [19.09, 21.08, 4.541], radius: 3.7}
      - {center: [23.581, 19.668, 6.225], radius: 3.7}
      - {center: [28.073, 18.255, 7.908], radius: 3.7}
      - {center: [25.409, 19.941, 1.579], radius: 3.7}
      - {center: [29.9, 18.529, 3.262], radius: 3.7}
    oracle: {waypoints: [[16.139, 42.333, 15.391], [30.25, 32.25, 23.25], [31.75, 28.75, 23.25], [31.75, 25.75, 23.25], [28.75, 14.75, 20.75], [27.25, 13.25, 20.75], [25.75, 11.75, 19.25], [23.25, 11.75, 18.75], [8.556, 12.574, 10.659]], planned_length: 61.5847, driven_length: 60.6465, optimal_time: 20.2155, step_limit: 122, oracle_steps: 70, min_clearance: 2.4256, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5107, average_visibility: 6.6534, dispersion: 1.422, characteristic_dimension: 9.541, tortuosity: 1.982, trap_depth: 0.7332, score: 0.3415}
  - name: offset_walls3d-hard-041
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 124
    start: {position: [40.717, 28.567, 27.375], heading: -1.923, pitch: 0.0}
    target: {center: [15.508, 5.357, 27.66], radius: 2.0}
    obstacles:
      - {center: [20.434, 35.445, 17.63], radius: 3.7}
      - {center: [21.476, 34.372, 22.402], radius: 3.7}
      - {center: [22.517, 33.299, 27.173], radius: 3.7}
      - {center: [23.559, 32.226, 31.944], radius: 3.7}
      - {center: [24.601, 31.153, 36.715], radius: 3.7}
      - {center: [25.642, 30.081, 41.486], radius: 3.7}
      - {center: [26.684, 29.008, 46.257], radius: 3.7}
      - {center: [23.657, 31.926, 16.136], radius: 3.7}
      - {center: [24.698, 30.853, 20.907], radius: 3.7}
      - {center: [25.74, 29.78, 25.678], radius: 3.7}
      - {center: [26.782, 28.708, 30.449], radius: 3.7}
      - {center: [29.907, 25.489, 44.763], radius: 3.7}
      - {center: [26.879, 28.407, 14.641], radius: 3.7}
      - {center: [27.921, 27.335, 19.412], radius: 3.7}
      - {center: [28.963, 26.262, 24.183], radius: 3.7}
      - {center: [33.129, 21.971, 43.268], radius: 3.7}
      - {center: [30.102, 24.889, 13.146], radius: 3.7}
      - {center: [31.144, 23.816, 17.917], radius: 3.7}
      - {center: [32.185, 22.743, 22.689], radius: 3.7}
      - {center: [33.227, 21.671, 27.46], radius: 3.7}
      - {center: [35.31, 19.525, 37.002], radius: 3.7}
      - {center: [36.352, 18.452, 41.773], radius: 3.7}
      - {center: [33.325, 21.37, 11.651], radius: 3.7}
      - {center: [34.366, 20.298, 16.423], radius: 3.7}
      - {center: [35.408, 19.225, 21.194], radius: 3.7}
      - {center: [36.45, 18.152, 25.965], radius: 3.7}
      - {center: [37.491, 17.079, 30.736], radius: 3.7}
      - {center: [38.533, 16.007, 35.507], radius: 3.7}
      - {center: [39.575, 14.934, 40.279], radius: 3.7}
      - {center: [36.547, 17.852, 10.157], radius: 3.7}
      - {center: [37.589, 16.779, 14.928], radius: 3.7}
      - {center: [38.631, 15.706, 19.699], radius: 3.7}
      - {center: [39.672, 14.633, 24.47], radius: 3.7}
      - {center: [40.714, 13.561, 29.241], radius: 3.7}
      - {center: [41.756, 12.488, 34.013], radius: 3.7}
      - {center: [42.797, 11.415, 38.784], radius: 3.7}
      - {center: [39.77, 14.333, 8.662], radius: 3.7}
      - {center: [40.812, 13.26, 13.433], radius: 3.7}
      - {center: [41.853, 12.188, 18.204], radius: 3.7}
      - {center: [42.895, 11.115, 22.976], radius: 3.7}
      - {center: [43.937, 10.042, 27.747], radius: 3.7}
      - {center: [44.978, 8.969, 32.518], radius: 3.7}
      - {center: [46.02, 7.897, 37.289], radius: 3.7}
      - {center: [12.342, 27.994, 17.722], radius: 3.7}
      - {center: [13.384, 26.921, 22.493], radius: 3.7}
      - {center: [14.425, 25.849, 27.264], radius: 3.7}
      - {center: [15.467, 24.776, 32.035], radius: 3.7}
      - {center: [16.509, 23.703, 36.807], radius: 3.7}
      - {center: [17.55, 22.63, 41.578], radius: 3.7}
      - {center: [18.592, 21.557, 46.349], radius: 3.7}
      - {center: [15.565, 24.476, 16.227], radius: 3.7}
      - {center: [16.606, 23.403, 20.998], radius: 3.7}
      - {center: [17.648, 22.33, 25.769], radius: 3.7}
      - {center: [18.69, 21.257, 30.541], radius: 3.7}
      - {center: [19.731, 20.184, 35.312], radius: 3.7}
      - {center: [20.773, 19.112, 40.083], radius: 3.7}
      - {center: [21.815, 18.039, 44.854], radius: 3.7}
      - {center: [18.787, 20.957, 14.732], radius: 3.7}
      - {center: [19.829, 19.884, 19.504], radius: 3.7}
      - {center: [20.871, 18.811, 24.275], radius: 3.7}
      - {center: [21.912, 17.739, 29.046], radius: 3.7}
      - {center: [22.954, 16.666, 33.817], radius: 3.7}
      - {center: [23.996, 15.593, 38.588], radius: 3.7}
      - {center: [25.037, 14.52, 43.359], radius: 3.7}
      - {center: [22.01, 17.438, 13.238], radius: 3.7}
      - {center: [23.052, 16.366, 18.009], radius: 3.7}
      - {center: [25.135, 14.22, 27.551], radius: 3.7}
      - {center: [26.177, 13.147, 32.322], radius: 3.7}
      - {center: [27.218, 12.075, 37.094], radius: 3.7}
      - {center: [28.26, 11.002, 41.865], radius: 3.7}
      - {center: [25.233, 13.92, 11.743], radius: 3.7}
      - {center: [29.399, 9.629, 30.828], radius: 3.7}
      - {center: [30.441, 8.556, 35.599], radius: 3.7}
      - {center: [31.483, 7.483, 40.37], radius: 3.7}
      - {center: [28.455, 10.401, 10.248], radius: 3.7}
      - {center: [31.58, 7.183, 24.562], radius: 3.7}
      - {center: [32.622, 6.11, 29.333], radius: 3.7}
      - {center: [33.664, 5.037, 34.104], radius: 3.7}
      - {center: [34.705, 3.965, 38.875], radius: 3.7}
      - {center: [31.678, 6.883, 8.754], radius: 3.7}
      - {center: [32.72, 5.81, 13.525], radius: 3.7}
      - {center: [33.761, 4.737, 18.296], radius: 3.7}
      - {center: [34.803, 3.664, 23.067], radius: 3.7}
      - {center: [35.845, 2.592, 27.838], radius: 3.7}
      - {center: [36.886, 1.519, 32.609], radius: 3.7}
      - {center: [37.928, 0.446, 37.381], radius: 3.7}
    oracle: {waypoints: [[40.717, 28.567, 27.375], [24.25, 38.75, 30.25], [20.75, 38.75, 30.25], [18.75, 37.25, 30.25], [9.75, 28.75, 30.75], [9.25, 26.25, 30.75], [9.25, 23.25, 30.75], [15.508, 5.357, 27.66]], planned_length: 62.7185, driven_length: 61.7727, optimal_time: 20.5909, step_limit: 124, oracle_steps: 70, min_clearance: 2.4691, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5221, average_visibility: 6.7194, dispersion: 1.3545, characteristic_dimension: 9.5924, tortuosity: 1.8302, trap_depth: 0.2337, score: 0.3185}
  - name: offset_walls3d-hard-042
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [19.304, 41.291, 38.894], heading: -1.331, pitch: 0.0}
    target: {center: [40.355, 12.454, 34.706], radius: 2.0}
    obstacles:
      - {center: [14.905, 22.447, 47.972], radius: 3.7}
      - {center: [18.93, 25.409, 47.809], radius: 3.7}
      - {center: [22.955, 28.371, 47.645], radius: 3.7}
      - {center: [35.03, 37.256, 47.156], radius: 3.7}
      - {center: [39.055, 40.218, 46.993], radius: 3.7}
      - {center: [14.429, 22.82, 43.008], radius: 3.7}
      - {center: [18.454, 25.782, 42.845], radius: 3.7}
      - {center: [22.479, 28.744, 42.682], radius: 3.7}
      - {center: [38.579, 40.592, 42.03], radius: 3.7}
      - {center: [13.954, 23.194, 38.045], radius: 3.7}
      - {center: [17.979, 26.156, 37.882], radius: 3.7}
      - {center: [22.004, 29.118, 37.719], radius: 3.7}
      - {center: [26.028, 32.08, 37.556], radius: 3.7}
      - {center: [30.053, 35.041, 37.393], radius: 3.7}
      - {center: [34.078, 38.003, 37.23], radius: 3.7}
      - {center: [38.103, 40.965, 37.067], radius: 3.7}
      - {center: [13.478, 23.567, 33.082], radius: 3.7}
      - {center: [17.503, 26.529, 32.919], radius: 3.7}
      - {center: [21.528, 29.491, 32.756], radius: 3.7}
      - {center: [25.553, 32.453, 32.593], radius: 3.7}
      - {center: [29.578, 35.415, 32.43], radius: 3.7}
      - {center: [33.603, 38.377, 32.267], radius: 3.7}
      - {center: [37.628, 41.339, 32.103], radius: 3.7}
      - {center: [13.002, 23.941, 28.119], radius: 3.7}
      - {center: [17.027, 26.903, 27.955], radius: 3.7}
      - {center: [21.052, 29.864, 27.792], radius: 3.7}
      - {center: [25.077, 32.826, 27.629], radius: 3.7}
      - {center: [29.102, 35.788, 27.466], radius: 3.7}
      - {center: [33.127, 38.75, 27.303], radius: 3.7}
      - {center: [37.152, 41.712, 27.14], radius: 3.7}
      - {center: [12.526, 24.314, 23.155], radius: 3.7}
      - {center: [16.551, 27.276, 22.992], radius: 3.7}
      - {center: [20.576, 30.238, 22.829], radius: 3.7}
      - {center: [24.601, 33.2, 22.666], radius: 3.7}
      - {center: [28.626, 36.162, 22.503], radius: 3.7}
      - {center: [32.651, 39.124, 22.34], radius: 3.7}
      - {center: [36.676, 42.086, 22.177], radius: 3.7}
      - {center: [21.347, 13.623, 46.69], radius: 3.7}
      - {center: [25.372, 16.585, 46.527], radius: 3.7}
      - {center: [29.397, 19.547, 46.364], radius: 3.7}
      - {center: [33.422, 22.509, 46.201], radius: 3.7}
      - {center: [37.447, 25.471, 46.038], radius: 3.7}
      - {center: [41.472, 28.432, 45.875], radius: 3.7}
      - {center: [45.497, 31.394, 45.712], radius: 3.7}
      - {center: [20.871, 13.996, 41.727], radius: 3.7}
      - {center: [24.896, 16.958, 41.564], radius: 3.7}
      - {center: [28.921, 19.92, 41.401], radius: 3.7}
      - {center: [32.946, 22.882, 41.238], radius: 3.7}
      - {center: [36.971, 25.844, 41.075], radius: 3.7}
      - {center: [40.996, 28.806, 40.912], radius: 3.7}
      - {center: [45.021, 31.768, 40.748], radius: 3.7}
      - {center: [20.395, 14.37, 36.763], radius: 3.7}
      - {center: [24.42, 17.332, 36.6], radius: 3.7}
      - {center: [28.445, 20.294, 36.437], radius: 3.7}
      - {center: [32.47, 23.255, 36.274], radius: 3.7}
      - {center: [36.495, 26.217, 36.111], radius: 3.7}
      - {center: [40.52, 29.179, 35.948], radius: 3.7}
      - {center: [44.545, 32.141, 35.785], radius: 3.7}
      - {center: [19.919, 14.743, 31.8], radius: 3.7}
      - {center: [36.019, 26.591, 31.148], radius: 3.7}
      - {center: [40.044, 29.553, 30.985], radius: 3.7}
      - {center: [44.069, 32.515, 30.822], radius: 3.7}
      - {center: [19.443, 15.117, 26.837], radius: 3.7}
      - {center: [23.468, 18.079, 26.674], radius: 3.7}
      - {center: [35.543, 26.964, 26.185], radius: 3.7}
      - {center: [39.568, 29.926, 26.022], radius: 3.7}
      - {center: [43.593, 32.888, 25.859], radius: 3.7}
      - {center: [18.968, 15.49, 21.874], radius: 3.7}
      - {center: [22.992, 18.452, 21.711], radius: 3.7}
      - {center: [27.017, 21.414, 21.548], radius: 3.7}
      - {center: [31.042, 24.376, 21.385], radius: 3.7}
      - {center: [35.067, 27.338, 21.221], radius: 3.7}
      - {center: [39.092, 30.3, 21.058], radius: 3.7}
      - {center: [43.117, 33.262, 20.895], radius: 3.7}
    oracle: {waypoints: [[19.304, 41.291, 38.894], [8.25, 25.75, 36.25], [7.75, 21.75, 35.75], [15.75, 10.75, 34.75], [17.25, 9.25, 34.25], [20.25, 8.75, 33.75], [40.355, 12.454, 34.706]], planned_length: 62.6812, driven_length: 62.4183, optimal_time: 20.8061, step_limit: 125, oracle_steps: 69, min_clearance: 2.6264, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5084, average_visibility: 6.7151, dispersion: 1.1746, characteristic_dimension: 9.5322, tortuosity: 1.7437, trap_depth: 0.7539, score: 0.3241}
  - name: offset_walls3d-hard-043
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 126
    start: {position: [9.423, 9.727, 32.423], heading: 0.823, pitch: 0.0}
    target: {center: [22.518, 40.269, 20.81], radius: 2.0}
    obstacles:
      - {center: [33.341, 12.304, 24.888], radius: 3.7}
      - {center: [31.147, 14.692, 28.693], radius: 3.7}
      - {center: [28.953, 17.079, 32.499], radius: 3.7}
      - {center: [26.759, 19.467, 36.305], radius: 3.7}
      - {center: [24.565, 21.855, 40.111], radius: 3.7}
      - {center: [22.371, 24.243, 43.917], radius: 3.7}
      - {center: [20.177, 26.63, 47.723], radius: 3.7}
      - {center: [29.251, 12.996, 22.096], radius: 3.7}
      - {center: [27.057, 15.384, 25.902], radius: 3.7}
      - {center: [24.863, 17.771, 29.708], radius: 3.7}
      - {center: [22.669, 20.159, 33.514], radius: 3.7}
      - {center: [20.475, 22.547, 37.319], radius: 3.7}
      - {center: [18.281, 24.935, 41.125], radius: 3.7}
      - {center: [16.087, 27.322, 44.931], radius: 3.7}
      - {center: [25.161, 13.688, 19.304], radius: 3.7}
      - {center: [22.967, 16.076, 23.11], radius: 3.7}
      - {center: [20.773, 18.463, 26.916], radius: 3.7}
      - {center: [18.579, 20.851, 30.722], radius: 3.7}
      - {center: [11.998, 28.014, 42.14], radius: 3.7}
      - {center: [21.071, 14.38, 16.512], radius: 3.7}
      - {center: [18.878, 16.768, 20.318], radius: 3.7}
      - {center: [16.684, 19.155, 24.124], radius: 3.7}
      - {center: [14.49, 21.543, 27.93], radius: 3.7}
      - {center: [7.908, 28.707, 39.348], radius: 3.7}
      - {center: [16.982, 15.072, 13.72], radius: 3.7}
      - {center: [14.788, 17.46, 17.526], radius: 3.7}
      - {center: [12.594, 19.847, 21.332], radius: 3.7}
      - {center: [10.4, 22.235, 25.138], radius: 3.7}
      - {center: [3.818, 29.399, 36.556], radius: 3.7}
      - {center: [12.892, 15.764, 10.929], radius: 3.7}
      - {center: [10.698, 18.152, 14.735], radius: 3.7}
      - {center: [8.504, 20.539, 18.54], radius: 3.7}
      - {center: [6.31, 22.927, 22.346], radius: 3.7}
      - {center: [4.116, 25.315, 26.152], radius: 3.7}
      - {center: [1.922, 27.703, 29.958], radius: 3.7}
      - {center: [8.802, 16.456, 8.137], radius: 3.7}
      - {center: [6.608, 18.844, 11.943], radius: 3.7}
      - {center: [4.414, 21.231, 15.749], radius: 3.7}
      - {center: [2.22, 23.619, 19.555], radius: 3.7}
      - {center: [0.026, 26.007, 23.361], radius: 3.7}
      - {center: [37.433, 21.848, 21.259], radius: 3.7}
      - {center: [35.239, 24.236, 25.065], radius: 3.7}
      - {center: [33.045, 26.623, 28.871], radius: 3.7}
      - {center: [30.851, 29.011, 32.676], radius: 3.7}
      - {center: [28.657, 31.399, 36.482], radius: 3.7}
      - {center: [26.463, 33.787, 40.288], radius: 3.7}
      - {center: [24.269, 36.174, 44.094], radius: 3.7}
      - {center: [33.343, 22.54, 18.467], radius: 3.7}
      - {center: [31.149, 24.928, 22.273], radius: 3.7}
      - {center: [28.955, 27.315, 26.079], radius: 3.7}
      - {center: [26.761, 29.703, 29.885], radius: 3.7}
      - {center: [24.567, 32.091, 33.691], radius: 3.7}
      - {center: [22.373, 34.479, 37.497], radius: 3.7}
      - {center: [20.179, 36.866, 41.302], radius: 3.7}
      - {center: [29.253, 23.232, 15.675], radius: 3.7}
      - {center: [22.671, 30.395, 27.093], radius: 3.7}
      - {center: [20.477, 32.783, 30.899], radius: 3.7}
      - {center: [18.284, 35.171, 34.705], radius: 3.7}
      - {center: [16.09, 37.558, 38.511], radius: 3.7}
      - {center: [25.163, 23.924, 12.883], radius: 3.7}
      - {center: [18.582, 31.087, 24.301], radius: 3.7}
      - {center: [16.388, 33.475, 28.107], radius: 3.7}
      - {center: [14.194, 35.863, 31.913], radius: 3.7}
      - {center: [12.0, 38.25, 35.719], radius: 3.7}
      - {center: [21.074, 24.616, 10.092], radius: 3.7}
      - {center: [14.492, 31.779, 21.509], radius: 3.7}
      - {center: [12.298, 34.167, 25.315], radius: 3.7}
      - {center: [10.104, 36.555, 29.121], radius: 3.7}
      - {center: [7.91, 38.942, 32.927], radius: 3.7}
      - {center: [16.984, 25.308, 7.3], radius: 3.7}
      - {center: [14.79, 27.696, 11.106], radius: 3.7}
      - {center: [12.596, 30.083, 14.912], radius: 3.7}
      - {center: [10.402, 32.471, 18.718], radius: 3.7}
      - {center: [8.208, 34.859, 22.523], radius: 3.7}
      - {center: [6.014, 37.247, 26.329], radius: 3.7}
      - {center: [3.82, 39.634, 30.135], radius: 3.7}
      - {center: [12.894, 26.0, 4.508], radius: 3.7}
      - {center: [10.7, 28.388, 8.314], radius: 3.7}
      - {center: [8.506, 30.775, 12.12], radius: 3.7}
      - {center: [6.312, 33.163, 15.926], radius: 3.7}
      - {center: [4.118, 35.551, 19.732], radius: 3.7}
      - {center: [1.924, 37.939, 23.538], radius: 3.7}
    oracle: {waypoints: [[9.423, 9.727, 32.423], [23.25, 8.25, 16.75], [24.75, 8.75, 15.25], [26.75, 11.25, 13.25], [30.25, 22.25, 9.25], [30.25, 25.25, 9.25], [30.25, 27.75, 11.25], [22.518, 40.269, 20.81]], planned_length: 62.8725, driven_length: 62.6526, optimal_time: 20.8842, step_limit: 126, oracle_steps: 76, min_clearance: 2.4532, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5195, average_visibility: 6.6979, dispersion: 1.17, characteristic_dimension: 9.5718, tortuosity: 1.7861, trap_depth: 0.3476, score: 0.3161}
  - name: offset_walls3d-hard-044
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 127
    start: {position: [7.581, 44.448, 28.389], heading: -0.086, pitch: 0.0}
    target: {center: [38.822, 38.52, 29.992], radius: 2.0}
    obstacles:
      - {center: [20.676, 49.412, 12.494], radius: 3.7}
      - {center: [19.715, 44.578, 13.339], radius: 3.7}
      - {center: [18.755, 39.745, 14.184], radius: 3.7}
      - {center: [17.794, 34.911, 15.029], radius: 3.7}
      - {center: [16.834, 30.078, 15.874], radius: 3.7}
      - {center: [15.873, 25.244, 16.719], radius: 3.7}
      - {center: [19.629, 45.456, 18.261], radius: 3.7}
      - {center: [18.669, 40.622, 19.106], radius: 3.7}
      - {center: [17.708, 35.789, 19.951], radius: 3.7}
      - {center: [16.748, 30.955, 20.795], radius: 3.7}
      - {center: [15.787, 26.121, 21.64], radius: 3.7}
      - {center: [18.583, 41.5, 24.027], radius: 3.7}
      - {center: [17.622, 36.666, 24.872], radius: 3.7}
      - {center: [16.662, 31.832, 25.717], radius: 3.7}
      - {center: [15.701, 26.999, 26.562], radius: 3.7}
      - {center: [18.497, 42.377, 28.949], radius: 3.7}
      - {center: [17.536, 37.543, 29.794], radius: 3.7}
      - {center: [16.576, 32.71, 30.639], radius: 3.7}
      - {center: [15.615, 27.876, 31.484], radius: 3.7}
      - {center: [19.371, 48.088, 33.026], radius: 3.7}
      - {center: [18.411, 43.254, 33.871], radius: 3.7}
      - {center: [17.45, 38.421, 34.716], radius: 3.7}
      - {center: [16.49, 33.587, 35.56], radius: 3.7}
      - {center: [15.53, 28.753, 36.405], radius: 3.7}
      - {center: [19.285, 48.965, 37.947], radius: 3.7}
      - {center: [18.325, 44.132, 38.792], radius: 3.7}
      - {center: [17.364, 39.298, 39.637], radius: 3.7}
      - {center: [16.404, 34.464, 40.482], radius: 3.7}
      - {center: [15.444, 29.631, 41.327], radius: 3.7}
      - {center: [19.199, 49.842, 42.869], radius: 3.7}
      - {center: [18.239, 45.009, 43.714], radius: 3.7}
      - {center: [17.278, 40.175, 44.559], radius: 3.7}
      - {center: [16.318, 35.342, 45.404], radius: 3.7}
      - {center: [15.358, 30.508, 46.249], radius: 3.7}
      - {center: [31.469, 47.364, 13.048], radius: 3.7}
      - {center: [30.509, 42.531, 13.893], radius: 3.7}
      - {center: [29.548, 37.697, 14.738], radius: 3.7}
      - {center: [28.588, 32.863, 15.582], radius: 3.7}
      - {center: [27.627, 28.03, 16.427], radius: 3.7}
      - {center: [26.667, 23.196, 17.272], radius: 3.7}
      - {center: [31.383, 48.241, 17.97], radius: 3.7}
      - {center: [30.423, 43.408, 18.814], radius: 3.7}
      - {center: [29.462, 38.574, 19.659], radius: 3.7}
      - {center: [28.502, 33.741, 20.504], radius: 3.7}
      - {center: [27.541, 28.907, 21.349], radius: 3.7}
      - {center: [26.581, 24.073, 22.194], radius: 3.7}
      - {center: [31.297, 49.119, 22.891], radius: 3.7}
      - {center: [30.337, 44.285, 23.736], radius: 3.7}
      - {center: [29.376, 39.452, 24.581], radius: 3.7}
      - {center: [28.416, 34.618, 25.426], radius: 3.7}
      - {center: [27.455, 29.784, 26.271], radius: 3.7}
      - {center: [26.495, 24.951, 27.116], radius: 3.7}
      - {center: [31.211, 49.996, 27.813], radius: 3.7}
      - {center: [30.251, 45.163, 28.658], radius: 3.7}
      - {center: [29.29, 40.329, 29.503], radius: 3.7}
      - {center: [26.409, 25.828, 32.037], radius: 3.7}
      - {center: [30.165, 46.04, 33.579], radius: 3.7}
      - {center: [29.204, 41.206, 34.424], radius: 3.7}
      - {center: [26.323, 26.705, 36.959], radius: 3.7}
      - {center: [30.079, 46.917, 38.501], radius: 3.7}
      - {center: [29.118, 42.084, 39.346], radius: 3.7}
      - {center: [28.158, 37.25, 40.191], radius: 3.7}
      - {center: [27.197, 32.416, 41.036], radius: 3.7}
      - {center: [26.237, 27.583, 41.881], radius: 3.7}
      - {center: [29.993, 47.795, 43.423], radius: 3.7}
      - {center: [29.032, 42.961, 44.268], radius: 3.7}
      - {center: [28.072, 38.127, 45.112], radius: 3.7}
      - {center: [27.112, 33.294, 45.957], radius: 3.7}
      - {center: [26.151, 28.46, 46.802], radius: 3.7}
    oracle: {waypoints: [[7.581, 44.448, 28.389], [9.75, 25.75, 29.75], [11.25, 23.75, 29.75], [12.75, 22.25, 29.75], [24.75, 19.25, 29.75], [28.25, 19.25, 29.75], [30.25, 20.75, 29.75], [38.75, 29.75, 29.75], [38.822, 38.52, 29.992]], planned_length: 63.0162, driven_length: 63.0207, optimal_time: 21.0069, step_limit: 127, oracle_steps: 71, min_clearance: 2.5802, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.7341, dispersion: 1.1391, characteristic_dimension: 9.5836, tortuosity: 1.9792, trap_depth: 0.0003, score: 0.3158}
  - name: offset_walls3d-hard-045
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 123
    start: {position: [37.503, 28.272, 32.845], heading: -2.803, pitch: 0.0}
    target: {center: [15.385, 5.261, 35.622], radius: 2.0}
    obstacles:
      - {center: [32.933, 21.233, 49.353], radius: 3.7}
      - {center: [36.099, 17.944, 47.313], radius: 3.7}
      - {center: [39.264, 14.656, 45.273], radius: 3.7}
      - {center: [42.429, 11.367, 43.232], radius: 3.7}
      - {center: [45.595, 8.078, 41.192], radius: 3.7}
      - {center: [24.852, 28.945, 48.89], radius: 3.7}
      - {center: [28.017, 25.656, 46.85], radius: 3.7}
      - {center: [31.183, 22.368, 44.809], radius: 3.7}
      - {center: [34.348, 19.079, 42.769], radius: 3.7}
      - {center: [37.514, 15.79, 40.729], radius: 3.7}
      - {center: [40.679, 12.501, 38.688], radius: 3.7}
      - {center: [43.845, 9.212, 36.648], radius: 3.7}
      - {center: [23.101, 30.08, 44.346], radius: 3.7}
      - {center: [26.267, 26.791, 42.305], radius: 3.7}
      - {center: [29.432, 23.502, 40.265], radius: 3.7}
      - {center: [32.598, 20.213, 38.225], radius: 3.7}
      - {center: [35.763, 16.924, 36.184], radius: 3.7}
      - {center: [38.929, 13.635, 34.144], radius: 3.7}
      - {center: [42.094, 10.346, 32.104], radius: 3.7}
      - {center: [21.351, 31.214, 39.802], radius: 3.7}
      - {center: [24.516, 27.925, 37.761], radius: 3.7}
      - {center: [27.682, 24.636, 35.721], radius: 3.7}
      - {center: [30.847, 21.347, 33.681], radius: 3.7}
      - {center: [40.344, 11.481, 27.56], radius: 3.7}
      - {center: [19.6, 32.348, 35.258], radius: 3.7}
      - {center: [22.766, 29.059, 33.217], radius: 3.7}
      - {center: [25.931, 25.77, 31.177], radius: 3.7}
      - {center: [29.097, 22.482, 29.136], radius: 3.7}
      - {center: [38.593, 12.615, 23.015], radius: 3.7}
      - {center: [17.85, 33.482, 30.713], radius: 3.7}
      - {center: [21.015, 30.194, 28.673], radius: 3.7}
      - {center: [24.181, 26.905, 26.633], radius: 3.7}
      - {center: [27.346, 23.616, 24.592], radius: 3.7}
      - {center: [33.677, 17.038, 20.512], radius: 3.7}
      - {center: [36.843, 13.749, 18.471], radius: 3.7}
      - {center: [16.099, 34.617, 26.169], radius: 3.7}
      - {center: [19.265, 31.328, 24.129], radius: 3.7}
      - {center: [22.43, 28.039, 22.089], radius: 3.7}
      - {center: [25.596, 24.75, 20.048], radius: 3.7}
      - {center: [28.761, 21.461, 18.008], radius: 3.7}
      - {center: [31.927, 18.172, 15.968], radius: 3.7}
      - {center: [35.092, 14.884, 13.927], radius: 3.7}
      - {center: [28.504, 10.044, 48.266], radius: 3.7}
      - {center: [31.67, 6.755, 46.226], radius: 3.7}
      - {center: [34.835, 3.466, 44.186], radius: 3.7}
      - {center: [38.001, 0.177, 42.145], radius: 3.7}
      - {center: [17.257, 21.045, 49.843], radius: 3.7}
      - {center: [20.423, 17.756, 47.803], radius: 3.7}
      - {center: [26.754, 11.178, 43.722], radius: 3.7}
      - {center: [29.919, 7.889, 41.682], radius: 3.7}
      - {center: [33.085, 4.6, 39.642], radius: 3.7}
      - {center: [36.25, 1.311, 37.601], radius: 3.7}
      - {center: [15.507, 22.179, 45.299], radius: 3.7}
      - {center: [25.003, 12.312, 39.178], radius: 3.7}
      - {center: [28.169, 9.023, 37.138], radius: 3.7}
      - {center: [31.334, 5.735, 35.097], radius: 3.7}
      - {center: [34.5, 2.446, 33.057], radius: 3.7}
      - {center: [13.756, 23.313, 40.755], radius: 3.7}
      - {center: [23.253, 13.447, 34.634], radius: 3.7}
      - {center: [26.418, 10.158, 32.594], radius: 3.7}
      - {center: [29.584, 6.869, 30.553], radius: 3.7}
      - {center: [32.749, 3.58, 28.513], radius: 3.7}
      - {center: [12.006, 24.447, 36.211], radius: 3.7}
      - {center: [15.171, 21.159, 34.17], radius: 3.7}
      - {center: [18.337, 17.87, 32.13], radius: 3.7}
      - {center: [21.502, 14.581, 30.09], radius: 3.7}
      - {center: [24.668, 11.292, 28.049], radius: 3.7}
      - {center: [27.833, 8.003, 26.009], radius: 3.7}
      - {center: [30.999, 4.714, 23.969], radius: 3.7}
      - {center: [10.255, 25.582, 31.667], radius: 3.7}
      - {center: [13.421, 22.293, 29.626], radius: 3.7}
      - {center: [16.586, 19.004, 27.586], radius: 3.7}
      - {center: [19.752, 15.715, 25.546], radius: 3.7}
      - {center: [22.917, 12.426, 23.505], radius: 3.7}
      - {center: [26.083, 9.137, 21.465], radius: 3.7}
      - {center: [29.248, 5.849, 19.425], radius: 3.7}
      - {center: [8.505, 26.716, 27.123], radius: 3.7}
      - {center: [11.67, 23.427, 25.082], radius: 3.7}
      - {center: [14.836, 20.138, 23.042], radius: 3.7}
      - {center: [18.001, 16.849, 21.001], radius: 3.7}
      - {center: [21.167, 13.561, 18.961], radius: 3.7}
      - {center: [24.332, 10.272, 16.921], radius: 3.7}
      - {center: [27.498, 6.983, 14.88], radius: 3.7}
    oracle: {waypoints: [[37.503, 28.272, 32.845], [24.75, 36.25, 41.75], [22.25, 36.25, 43.75], [20.25, 36.25, 43.75], [18.75, 34.75, 44.25], [9.75, 25.75, 45.25], [9.25, 22.25, 45.25], [9.25, 20.75, 44.25], [9.25, 19.25, 42.75], [15.385, 5.261, 35.622]], planned_length: 61.9452, driven_length: 61.03, optimal_time: 20.3433, step_limit: 123, oracle_steps: 75, min_clearance: 2.4799, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.6003, dispersion: 1.9465, characteristic_dimension: 8.0292, tortuosity: 1.9335, trap_depth: 0.3107, score: 0.3646}
  - name: offset_walls3d-hard-046
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 125
    start: {position: [32.756, 12.948, 15.516], heading: 1.522, pitch: 0.0}
    target: {center: [32.349, 43.891, 22.002], radius: 2.0}
    obstacles:
      - {center: [31.859, 28.21, 0.311], radius: 3.7}
      - {center: [36.13, 27.73, 2.867], radius: 3.7}
      - {center: [40.401, 27.251, 5.422], radius: 3.7}
      - {center: [44.672, 26.772, 7.977], radius: 3.7}
      - {center: [48.943, 26.292, 10.533], radius: 3.7}
      - {center: [24.989, 27.78, 1.929], radius: 3.7}
      - {center: [29.26, 27.301, 4.485], radius: 3.7}
      - {center: [42.073, 25.863, 12.151], radius: 3.7}
      - {center: [46.344, 25.383, 14.706], radius: 3.7}
      - {center: [22.39, 26.871, 6.103], radius: 3.7}
      - {center: [26.661, 26.392, 8.658], radius: 3.7}
      - {center: [39.474, 24.954, 16.324], radius: 3.7}
      - {center: [43.744, 24.474, 18.88], radius: 3.7}
      - {center: [48.015, 23.995, 21.435], radius: 3.7}
      - {center: [19.791, 25.962, 10.276], radius: 3.7}
      - {center: [24.062, 25.483, 12.832], radius: 3.7}
      - {center: [28.333, 25.003, 15.387], radius: 3.7}
      - {center: [32.604, 24.524, 17.942], radius: 3.7}
      - {center: [36.874, 24.044, 20.498], radius: 3.7}
      - {center: [41.145, 23.565, 23.053], radius: 3.7}
      - {center: [45.416, 23.086, 25.608], radius: 3.7}
      - {center: [17.192, 25.053, 14.45], radius: 3.7}
      - {center: [21.463, 24.574, 17.005], radius: 3.7}
      - {center: [25.734, 24.094, 19.561], radius: 3.7}
      - {center: [30.004, 23.615, 22.116], radius: 3.7}
      - {center: [34.275, 23.135, 24.671], radius: 3.7}
      - {center: [38.546, 22.656, 27.227], radius: 3.7}
      - {center: [42.817, 22.177, 29.782], radius: 3.7}
      - {center: [14.593, 24.144, 18.623], radius: 3.7}
      - {center: [18.864, 23.665, 21.179], radius: 3.7}
      - {center: [23.134, 23.185, 23.734], radius: 3.7}
      - {center: [27.405, 22.706, 26.289], radius: 3.7}
      - {center: [31.676, 22.226, 28.845], radius: 3.7}
      - {center: [35.947, 21.747, 31.4], radius: 3.7}
      - {center: [40.218, 21.268, 33.956], radius: 3.7}
      - {center: [11.994, 23.235, 22.797], radius: 3.7}
      - {center: [16.264, 22.756, 25.352], radius: 3.7}
      - {center: [20.535, 22.276, 27.908], radius: 3.7}
      - {center: [24.806, 21.797, 30.463], radius: 3.7}
      - {center: [29.077, 21.317, 33.018], radius: 3.7}
      - {center: [33.348, 20.838, 35.574], radius: 3.7}
      - {center: [37.619, 20.359, 38.129], radius: 3.7}
      - {center: [27.447, 39.454, 0.012], radius: 3.7}
      - {center: [31.717, 38.975, 2.568], radius: 3.7}
      - {center: [35.988, 38.496, 5.123], radius: 3.7}
      - {center: [40.259, 38.016, 7.678], radius: 3.7}
      - {center: [44.53, 37.537, 10.234], radius: 3.7}
      - {center: [48.801, 37.057, 12.789], radius: 3.7}
      - {center: [24.847, 38.545, 4.186], radius: 3.7}
      - {center: [29.118, 38.066, 6.741], radius: 3.7}
      - {center: [33.389, 37.586, 9.297], radius: 3.7}
      - {center: [37.66, 37.107, 11.852], radius: 3.7}
      - {center: [41.931, 36.628, 14.407], radius: 3.7}
      - {center: [46.202, 36.148, 16.963], radius: 3.7}
      - {center: [22.248, 37.636, 8.359], radius: 3.7}
      - {center: [26.519, 37.157, 10.915], radius: 3.7}
      - {center: [30.79, 36.677, 13.47], radius: 3.7}
      - {center: [35.061, 36.198, 16.025], radius: 3.7}
      - {center: [39.332, 35.719, 18.581], radius: 3.7}
      - {center: [43.603, 35.239, 21.136], radius: 3.7}
      - {center: [47.874, 34.76, 23.691], radius: 3.7}
      - {center: [19.649, 36.727, 12.533], radius: 3.7}
      - {center: [23.92, 36.248, 15.088], radius: 3.7}
      - {center: [28.191, 35.768, 17.644], radius: 3.7}
      - {center: [32.462, 35.289, 20.199], radius: 3.7}
      - {center: [36.733, 34.81, 22.754], radius: 3.7}
      - {center: [41.004, 34.33, 25.31], radius: 3.7}
      - {center: [45.274, 33.851, 27.865], radius: 3.7}
      - {center: [17.05, 35.818, 16.706], radius: 3.7}
      - {center: [21.321, 35.339, 19.262], radius: 3.7}
      - {center: [25.592, 34.859, 21.817], radius: 3.7}
      - {center: [38.404, 33.421, 29.483], radius: 3.7}
      - {center: [42.675, 32.942, 32.039], radius: 3.7}
      - {center: [14.451, 34.909, 20.88], radius: 3.7}
      - {center: [18.722, 34.43, 23.435], radius: 3.7}
      - {center: [22.993, 33.95, 25.991], radius: 3.7}
      - {center: [35.805, 32.512, 33.657], radius: 3.7}
      - {center: [40.076, 32.033, 36.212], radius: 3.7}
      - {center: [11.852, 34.0, 25.053], radius: 3.7}
      - {center: [16.123, 33.521, 27.609], radius: 3.7}
      - {center: [20.394, 33.041, 30.164], radius: 3.7}
      - {center: [24.664, 32.562, 32.719], radius: 3.7}
      - {center: [28.935, 32.082, 35.275], radius: 3.7}
      - {center: [33.206, 31.603, 37.83], radius: 3.7}
      - {center: [37.477, 31.124, 40.386], radius: 3.7}
    oracle: {waypoints: [[32.756, 12.948, 15.516], [19.25, 21.25, 6.25], [18.25, 22.25, 5.25], [16.25, 24.75, 4.75], [16.25, 29.25, 4.75], [16.75, 39.25, 5.75], [16.75, 40.75, 6.75], [19.25, 43.75, 9.75], [32.349, 43.891, 22.002]], planned_length: 62.5612, driven_length: 62.2445, optimal_time: 20.7482, step_limit: 125, oracle_steps: 71, min_clearance: 2.4171, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.559, dispersion: 2.3122, characteristic_dimension: 8.0894, tortuosity: 1.9787, trap_depth: 0.5381, score: 0.3798}
  - name: offset_walls3d-hard-047
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 128
    start: {position: [20.957, 8.885, 39.481], heading: 1.566, pitch: 0.0}
    target: {center: [17.823, 44.035, 33.149], radius: 2.0}
    obstacles:
      - {center: [38.312, 24.762, 47.101], radius: 3.7}
      - {center: [33.522, 24.591, 48.524], radius: 3.7}
      - {center: [28.732, 24.42, 49.948], radius: 3.7}
      - {center: [36.947, 23.791, 42.39], radius: 3.7}
      - {center: [32.157, 23.621, 43.813], radius: 3.7}
      - {center: [27.367, 23.45, 45.237], radius: 3.7}
      - {center: [22.577, 23.279, 46.66], radius: 3.7}
      - {center: [17.787, 23.109, 48.083], radius: 3.7}
      - {center: [12.997, 22.938, 49.507], radius: 3.7}
      - {center: [35.582, 22.821, 37.679], radius: 3.7}
      - {center: [30.792, 22.65, 39.102], radius: 3.7}
      - {center: [26.002, 22.48, 40.526], radius: 3.7}
      - {center: [21.212, 22.309, 41.949], radius: 3.7}
      - {center: [16.421, 22.138, 43.372], radius: 3.7}
      - {center: [11.631, 21.967, 44.796], radius: 3.7}
      - {center: [6.841, 21.797, 46.219], radius: 3.7}
      - {center: [34.217, 21.85, 32.968], radius: 3.7}
      - {center: [29.426, 21.68, 34.391], radius: 3.7}
      - {center: [24.636, 21.509, 35.814], radius: 3.7}
      - {center: [19.846, 21.338, 37.238], radius: 3.7}
      - {center: [15.056, 21.168, 38.661], radius: 3.7}
      - {center: [10.266, 20.997, 40.085], radius: 3.7}
      - {center: [5.476, 20.826, 41.508], radius: 3.7}
      - {center: [32.851, 20.88, 28.257], radius: 3.7}
      - {center: [28.061, 20.709, 29.68], radius: 3.7}
      - {center: [23.271, 20.539, 31.103], radius: 3.7}
      - {center: [8.901, 20.027, 35.373], radius: 3.7}
      - {center: [4.111, 19.856, 36.797], radius: 3.7}
      - {center: [31.486, 19.91, 23.546], radius: 3.7}
      - {center: [26.696, 19.739, 24.969], radius: 3.7}
      - {center: [21.906, 19.568, 26.392], radius: 3.7}
      - {center: [7.535, 19.056, 30.662], radius: 3.7}
      - {center: [2.745, 18.886, 32.086], radius: 3.7}
      - {center: [30.121, 18.939, 18.835], radius: 3.7}
      - {center: [25.331, 18.769, 20.258], radius: 3.7}
      - {center: [20.54, 18.598, 21.681], radius: 3.7}
      - {center: [15.75, 18.427, 23.105], radius: 3.7}
      - {center: [10.96, 18.257, 24.528], radius: 3.7}
      - {center: [6.17, 18.086, 25.951], radius: 3.7}
      - {center: [1.38, 17.915, 27.375], radius: 3.7}
      - {center: [37.351, 35.546, 45.158], radius: 3.7}
      - {center: [32.561, 35.375, 46.582], radius: 3.7}
      - {center: [27.771, 35.205, 48.005], radius: 3.7}
      - {center: [22.981, 35.034, 49.428], radius: 3.7}
      - {center: [35.986, 34.576, 40.447], radius: 3.7}
      - {center: [31.195, 34.405, 41.871], radius: 3.7}
      - {center: [16.825, 33.893, 46.141], radius: 3.7}
      - {center: [12.035, 33.722, 47.564], radius: 3.7}
      - {center: [7.245, 33.552, 48.987], radius: 3.7}
      - {center: [34.62, 33.605, 35.736], radius: 3.7}
      - {center: [29.83, 33.435, 37.159], radius: 3.7}
      - {center: [15.46, 32.922, 41.43], radius: 3.7}
      - {center: [10.67, 32.752, 42.853], radius: 3.7}
      - {center: [5.88, 32.581, 44.276], radius: 3.7}
      - {center: [33.255, 32.635, 31.025], radius: 3.7}
      - {center: [28.465, 32.464, 32.448], radius: 3.7}
      - {center: [23.675, 32.293, 33.872], radius: 3.7}
      - {center: [18.885, 32.123, 35.295], radius: 3.7}
      - {center: [14.095, 31.952, 36.718], radius: 3.7}
      - {center: [9.305, 31.781, 38.142], radius: 3.7}
      - {center: [4.514, 31.611, 39.565], radius: 3.7}
      - {center: [31.89, 31.664, 26.314], radius: 3.7}
      - {center: [27.1, 31.494, 27.737], radius: 3.7}
      - {center: [22.31, 31.323, 29.161], radius: 3.7}
      - {center: [17.519, 31.152, 30.584], radius: 3.7}
      - {center: [12.729, 30.982, 32.007], radius: 3.7}
      - {center: [7.939, 30.811, 33.431], radius: 3.7}
      - {center: [3.149, 30.64, 34.854], radius: 3.7}
      - {center: [30.524, 30.694, 21.603], radius: 3.7}
      - {center: [25.734, 30.523, 23.026], radius: 3.7}
      - {center: [20.944, 30.353, 24.45], radius: 3.7}
      - {center: [16.154, 30.182, 25.873], radius: 3.7}
      - {center: [11.364, 30.011, 27.296], radius: 3.7}
      - {center: [6.574, 29.841, 28.72], radius: 3.7}
      - {center: [1.784, 29.67, 30.143], radius: 3.7}
      - {center: [29.159, 29.724, 16.892], radius: 3.7}
      - {center: [24.369, 29.553, 18.315], radius: 3.7}
      - {center: [19.579, 29.382, 19.739], radius: 3.7}
      - {center: [14.789, 29.212, 21.162], radius: 3.7}
      - {center: [9.999, 29.041, 22.585], radius: 3.7}
      - {center: [5.209, 28.87, 24.009], radius: 3.7}
      - {center: [0.419, 28.7, 25.432], radius: 3.7}
    oracle: {waypoints: [[20.957, 8.885, 39.481], [36.75, 16.25, 31.25], [38.75, 18.75, 29.25], [39.25, 21.75, 29.25], [39.25, 34.75, 29.25], [37.75, 36.75, 29.75], [37.25, 37.25, 29.75], [28.75, 44.25, 33.25], [17.823, 44.035, 33.149]], planned_length: 64.8288, driven_length: 63.6781, optimal_time: 21.226, step_limit: 128, oracle_steps: 73, min_clearance: 2.454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5132, average_visibility: 6.7214, dispersion: 1.2618, characteristic_dimension: 9.5769, tortuosity: 1.8082, trap_depth: 0.9757, score: 0.3336}
  - name: offset_walls3d-hard-048
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 122
    start: {position: [14.055, 21.641, 43.239], heading: 1.149, pitch: 0.0}
    target: {center: [35.41, 44.289, 37.291], radius: 2.0}
    obstacles:
      - {center: [37.029, 17.504, 49.177], radius: 3.7}
      - {center: [35.059, 18.167, 44.629], radius: 3.7}
      - {center: [31.934, 21.601, 46.484], radius: 3.7}
      - {center: [28.808, 25.035, 48.338], radius: 3.7}
      - {center: [33.089, 18.83, 40.082], radius: 3.7}
      - {center: [23.713, 29.132, 45.645], radius: 3.7}
      - {center: [20.588, 32.566, 47.5], radius: 3.7}
      - {center: [17.462, 36.0, 49.355], radius: 3.7}
      - {center: [31.119, 19.493, 35.534], radius: 3.7}
      - {center: [21.743, 29.795, 41.098], radius: 3.7}
      - {center: [18.618, 33.229, 42.953], radius: 3.7}
      - {center: [15.492, 36.663, 44.807], radius: 3.7}
      - {center: [12.367, 40.097, 46.662], radius: 3.7}
      - {center: [29.149, 20.156, 30.987], radius: 3.7}
      - {center: [26.024, 23.59, 32.841], radius: 3.7}
      - {center: [22.899, 27.024, 34.696], radius: 3.7}
      - {center: [19.773, 30.458, 36.55], radius: 3.7}
      - {center: [16.648, 33.893, 38.405], radius: 3.7}
      - {center: [13.523, 37.327, 40.26], radius: 3.7}
      - {center: [10.397, 40.761, 42.114], radius: 3.7}
      - {center: [27.179, 20.82, 26.439], radius: 3.7}
      - {center: [24.054, 24.254, 28.294], radius: 3.7}
      - {center: [20.929, 27.688, 30.148], radius: 3.7}
      - {center: [17.803, 31.122, 32.003], radius: 3.7}
      - {center: [14.678, 34.556, 33.858], radius: 3.7}
      - {center: [11.553, 37.99, 35.712], radius: 3.7}
      - {center: [8.427, 41.424, 37.567], radius: 3.7}
      - {center: [25.209, 21.483, 21.892], radius: 3.7}
      - {center: [22.084, 24.917, 23.746], radius: 3.7}
      - {center: [18.959, 28.351, 25.601], radius: 3.7}
      - {center: [15.833, 31.785, 27.455], radius: 3.7}
      - {center: [12.708, 35.219, 29.31], radius: 3.7}
      - {center: [9.583, 38.653, 31.165], radius: 3.7}
      - {center: [6.457, 42.087, 33.019], radius: 3.7}
      - {center: [44.441, 25.365, 47.112], radius: 3.7}
      - {center: [41.316, 28.799, 48.967], radius: 3.7}
      - {center: [42.471, 26.028, 42.565], radius: 3.7}
      - {center: [39.346, 29.462, 44.419], radius: 3.7}
      - {center: [36.221, 32.896, 46.274], radius: 3.7}
      - {center: [33.095, 36.33, 48.128], radius: 3.7}
      - {center: [29.97, 39.764, 49.983], radius: 3.7}
      - {center: [40.501, 26.691, 38.017], radius: 3.7}
      - {center: [37.376, 30.125, 39.872], radius: 3.7}
      - {center: [34.251, 33.559, 41.726], radius: 3.7}
      - {center: [31.125, 36.993, 43.581], radius: 3.7}
      - {center: [28.0, 40.427, 45.435], radius: 3.7}
      - {center: [24.875, 43.861, 47.29], radius: 3.7}
      - {center: [21.749, 47.295, 49.145], radius: 3.7}
      - {center: [38.531, 27.354, 33.47], radius: 3.7}
      - {center: [35.406, 30.788, 35.324], radius: 3.7}
      - {center: [32.281, 34.222, 37.179], radius: 3.7}
      - {center: [29.155, 37.656, 39.033], radius: 3.7}
      - {center: [19.779, 47.958, 44.597], radius: 3.7}
      - {center: [36.562, 28.017, 28.922], radius: 3.7}
      - {center: [33.436, 31.451, 30.777], radius: 3.7}
      - {center: [30.311, 34.885, 32.631], radius: 3.7}
      - {center: [27.186, 38.319, 34.486], radius: 3.7}
      - {center: [17.809, 48.622, 40.05], radius: 3.7}
      - {center: [34.592, 28.681, 24.375], radius: 3.7}
      - {center: [31.466, 32.115, 26.229], radius: 3.7}
      - {center: [28.341, 35.549, 28.084], radius: 3.7}
      - {center: [25.216, 38.983, 29.938], radius: 3.7}
      - {center: [22.09, 42.417, 31.793], radius: 3.7}
      - {center: [18.965, 45.851, 33.648], radius: 3.7}
      - {center: [15.84, 49.285, 35.502], radius: 3.7}
      - {center: [32.622, 29.344, 19.827], radius: 3.7}
      - {center: [29.496, 32.778, 21.682], radius: 3.7}
      - {center: [26.371, 36.212, 23.536], radius: 3.7}
      - {center: [23.246, 39.646, 25.391], radius: 3.7}
      - {center: [20.12, 43.08, 27.245], radius: 3.7}
      - {center: [16.995, 46.514, 29.1], radius: 3.7}
      - {center: [13.87, 49.948, 30.955], radius: 3.7}
    oracle: {waypoints: [[14.055, 21.641, 43.239], [28.75, 13.75, 34.25], [30.75, 13.75, 32.75], [32.75, 14.75, 31.75], [37.25, 19.25, 29.75], [42.75, 24.75, 29.25], [43.25, 28.25, 29.25], [42.25, 31.75, 30.25], [35.41, 44.289, 37.291]], planned_length: 61.5971, driven_length: 60.8825, optimal_time: 20.2942, step_limit: 122, oracle_steps: 69, min_clearance: 2.5398, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.6835, dispersion: 1.6425, characteristic_dimension: 9.5187, tortuosity: 1.9437, trap_depth: 0.2257, score: 0.3322}
  - name: offset_walls3d-hard-049
    dim: 3
    family: offset_walls3d
    tier: hard
    step_limit: 130
    start: {position: [17.413, 9.094, 8.83], heading: 1.57, pitch: 0.0}
    target: {center: [6.361, 41.491, 18.14], radius: 2.0}
    obstacles:
      - {center: [0.199, 18.432, 3.848], radius: 3.7}
      - {center: [3.628, 20.468, 0.833], radius: 3.7}
      - {center: [0.057, 16.435, 10.63], radius: 3.7}
      - {center: [3.487, 18.471, 7.615], radius: 3.7}
      - {center: [6.916, 20.508, 4.6], radius: 3.7}
      - {center: [10.346, 22.544, 1.585], radius: 3.7}
      - {center: [3.345, 16.474, 14.397], radius: 3.7}
      - {center: [6.775, 18.511, 11.381], radius: 3.7}
      - {center: [10.204, 20.547, 8.366], radius: 3.7}
      - {center: [13.634, 22.584, 5.351], radius: 3.7}
      - {center: [17.063, 24.62, 2.336], radius: 3.7}
      - {center: [3.204, 14.477, 21.178], radius: 3.7}
      - {center: [6.633, 16.514, 18.163], radius: 3.7}
      - {center: [10.063, 18.55, 15.148], radius: 3.7}
      - {center: [13.492, 20.586, 12.133], radius: 3.7}
      - {center: [16.922, 22.623, 9.118], radius: 3.7}
      - {center: [20.352, 24.659, 6.102], radius: 3.7}
      - {center: [23.781, 26.696, 3.087], radius: 3.7}
      - {center: [6.492, 14.517, 24.945], radius: 3.7}
      - {center: [9.922, 16.553, 21.93], radius: 3.7}
      - {center: [23.64, 24.699, 9.869], radius: 3.7}
      - {center: [27.069, 26.735, 6.854], radius: 3.7}
      - {center: [9.78, 14.556, 28.711], radius: 3.7}
      - {center: [13.21, 16.592, 25.696], radius: 3.7}
      - {center: [26.928, 24.738, 13.635], radius: 3.7}
      - {center: [30.357, 26.774, 10.62], radius: 3.7}
      - {center: [13.068, 14.595, 32.478], radius: 3.7}
      - {center: [16.498, 16.632, 29.463], radius: 3.7}
      - {center: [19.927, 18.668, 26.448], radius: 3.7}
      - {center: [23.357, 20.704, 23.432], radius: 3.7}
      - {center: [26.786, 22.741, 20.417], radius: 3.7}
      - {center: [30.216, 24.777, 17.402], radius: 3.7}
      - {center: [33.645, 26.814, 14.387], radius: 3.7}
      - {center: [0.201, 30.514, 3.72], radius: 3.7}
      - {center: [3.631, 32.551, 0.705], radius: 3.7}
      - {center: [10.348, 34.627, 1.456], radius: 3.7}
      - {center: [13.636, 34.666, 5.223], radius: 3.7}
      - {center: [17.066, 36.702, 2.208], radius: 3.7}
      - {center: [3.206, 26.56, 21.05], radius: 3.7}
      - {center: [6.636, 28.596, 18.035], radius: 3.7}
      - {center: [10.065, 30.632, 15.02], radius: 3.7}
      - {center: [13.495, 32.669, 12.004], radius: 3.7}
      - {center: [16.924, 34.705, 8.989], radius: 3.7}
      - {center: [20.354, 36.742, 5.974], radius: 3.7}
      - {center: [3.065, 24.563, 27.832], radius: 3.7}
      - {center: [6.494, 26.599, 24.817], radius: 3.7}
      - {center: [9.924, 28.635, 21.801], radius: 3.7}
      - {center: [13.354, 30.672, 18.786], radius: 3.7}
      - {center: [16.783, 32.708, 15.771], radius: 3.7}
      - {center: [20.213, 34.745, 12.756], radius: 3.7}
      - {center: [23.642, 36.781, 9.741], radius: 3.7}
      - {center: [6.353, 24.602, 31.598], radius: 3.7}
      - {center: [9.783, 26.638, 28.583], radius: 3.7}
      - {center: [13.212, 28.675, 25.568], radius: 3.7}
      - {center: [16.642, 30.711, 22.553], radius: 3.7}
      - {center: [20.071, 32.747, 19.538], radius: 3.7}
      - {center: [23.501, 34.784, 16.522], radius: 3.7}
      - {center: [26.93, 36.82, 13.507], radius: 3.7}
      - {center: [9.641, 24.641, 35.365], radius: 3.7}
      - {center: [13.071, 26.678, 32.35], radius: 3.7}
      - {center: [16.5, 28.714, 29.334], radius: 3.7}
      - {center: [19.93, 30.75, 26.319], radius: 3.7}
      - {center: [23.359, 32.787, 23.304], radius: 3.7}
      - {center: [26.789, 34.823, 20.289], radius: 3.7}
      - {center: [30.218, 36.86, 17.274], radius: 3.7}
    oracle: {waypoints: [[17.413, 9.094, 8.83], [30.25, 17.75, 22.25], [30.75, 18.75, 23.25], [30.75, 20.25, 24.75], [28.75, 22.25, 26.75], [22.25, 30.25, 32.25], [21.25, 32.25, 32.25], [19.75, 34.25, 31.75], [9.75, 41.25, 21.75], [6.361, 41.491, 18.14]], planned_length: 64.7807, driven_length: 64.8073, optimal_time: 21.6024, step_limit: 130, oracle_steps: 77, min_clearance: 2.5431, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.7139, dispersion: 1.3129, characteristic_dimension: 9.5463, tortuosity: 1.8262, trap_depth: 0.5498, score: 0.3261}
