layouts:
  - name: bowl-hard-000
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [44.887, 35.472, 19.732], heading: 2.712, pitch: 0.0}
    target: {center: [11.151, 42.224, 26.428], radius: 2.0}
    obstacles:
      - {center: [24.667, 40.221, 25.289], radius: 3.0}
      - {center: [24.458, 41.509, 21.849], radius: 3.0}
      - {center: [24.284, 36.932, 24.498], radius: 3.0}
      - {center: [25.95, 43.086, 25.596], radius: 3.0}
      - {center: [24.157, 38.813, 19.777], radius: 3.0}
      - {center: [25.773, 37.818, 27.833], radius: 3.0}
      - {center: [26.11, 44.461, 21.742], radius: 3.0}
      - {center: [24.434, 34.919, 21.831], radius: 3.0}
      - {center: [27.427, 42.172, 28.505], radius: 3.0}
      - {center: [25.382, 41.429, 17.861], radius: 3.0}
      - {center: [25.97, 34.412, 26.809], radius: 3.0}
      - {center: [28.029, 45.88, 24.526], radius: 3.0}
      - {center: [24.962, 35.758, 18.191], radius: 3.0}
      - {center: [28.155, 38.746, 30.173], radius: 3.0}
      - {center: [27.288, 44.857, 18.554], radius: 3.0}
      - {center: [25.933, 32.266, 23.333], radius: 3.0}
      - {center: [29.616, 44.737, 28.224], radius: 3.0}
      - {center: [26.189, 38.987, 15.666], radius: 3.0}
      - {center: [28.213, 34.456, 29.344], radius: 3.0}
      - {center: [29.454, 47.139, 21.713], radius: 3.0}
      - {center: [26.193, 32.641, 18.813], radius: 3.0}
      - {center: [30.512, 41.108, 30.945], radius: 3.0}
      - {center: [28.118, 43.272, 15.612], radius: 3.0}
      - {center: [27.953, 31.146, 25.914], radius: 3.0}
      - {center: [31.374, 46.921, 26.155], radius: 3.0}
      - {center: [27.136, 35.666, 15.061], radius: 3.0}
      - {center: [30.66, 36.145, 31.243], radius: 3.0}
      - {center: [30.448, 46.819, 18.321], radius: 3.0}
      - {center: [27.864, 30.272, 20.898], radius: 3.0}
      - {center: [32.635, 43.885, 30.115], radius: 3.0}
      - {center: [28.871, 40.35, 13.624], radius: 3.0}
      - {center: [30.316, 31.606, 28.635], radius: 3.0}
      - {center: [32.698, 48.063, 22.947], radius: 3.0}
      - {center: [28.393, 32.349, 16.013], radius: 3.0}
      - {center: [33.072, 38.85, 31.943], radius: 3.0}
      - {center: [31.19, 44.985, 15.185], radius: 3.0}
      - {center: [29.946, 29.163, 23.78], radius: 3.0}
      - {center: [34.394, 46.278, 27.842], radius: 3.0}
      - {center: [29.759, 36.756, 13.002], radius: 3.0}
      - {center: [32.836, 33.449, 30.746], radius: 3.0}
      - {center: [33.653, 47.805, 19.298], radius: 3.0}
      - {center: [30.044, 29.752, 18.228], radius: 3.0}
      - {center: [35.258, 41.869, 31.191], radius: 3.0}
      - {center: [31.876, 41.964, 12.963], radius: 3.0}
      - {center: [32.335, 29.513, 26.741], radius: 3.0}
      - {center: [35.749, 47.669, 24.543], radius: 3.0}
      - {center: [30.946, 33.206, 13.836], radius: 3.0}
      - {center: [35.312, 36.223, 31.701], radius: 3.0}
      - {center: [34.376, 46.108, 15.925], radius: 3.0}
      - {center: [32.087, 28.376, 21.184], radius: 3.0}
      - {center: [37.092, 44.496, 29.057], radius: 3.0}
      - {center: [32.699, 38.309, 12.07], radius: 3.0}
      - {center: [34.872, 31.203, 29.095], radius: 3.0}
      - {center: [36.747, 47.689, 20.825], radius: 3.0}
      - {center: [32.52, 30.369, 15.904], radius: 3.0}
      - {center: [37.566, 39.302, 31.229], radius: 3.0}
      - {center: [35.044, 43.245, 13.455], radius: 3.0}
      - {center: [34.434, 28.444, 24.216], radius: 3.0}
      - {center: [38.526, 46.13, 25.905], radius: 3.0}
      - {center: [33.818, 34.698, 12.624], radius: 3.0}
      - {center: [37.367, 33.822, 30.299], radius: 3.0}
      - {center: [37.512, 46.273, 17.379], radius: 3.0}
      - {center: [34.486, 28.753, 18.715], radius: 3.0}
      - {center: [39.467, 41.99, 29.37], radius: 3.0}
      - {center: [35.85, 39.744, 12.319], radius: 3.0}
      - {center: [36.929, 29.859, 26.637], radius: 3.0}
      - {center: [39.598, 46.381, 22.331], radius: 3.0}
      - {center: [35.329, 31.81, 14.425], radius: 3.0}
      - {center: [39.635, 36.745, 30.054], radius: 3.0}
      - {center: [38.222, 43.674, 14.857], radius: 3.0}
      - {center: [36.761, 28.61, 21.595], radius: 3.0}
      - {center: [40.957, 43.651, 26.478], radius: 3.0}
    oracle: {waypoints: [[44.887, 35.472, 19.732], [37.75, 26.25, 14.75], [35.25, 24.75, 14.75], [28.75, 25.25, 14.75], [24.25, 28.75, 14.75], [22.25, 30.75, 15.25], [11.151, 42.224, 26.428]], planned_length: 50.1768, driven_length: 49.0096, optimal_time: 16.3365, step_limit: 99, oracle_steps: 58, min_clearance: 2.4835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.5914, dispersion: 1.4257, characteristic_dimension: 9.5887, tortuosity: 1.4316, trap_depth: 13.6322, score: 0.4595}
  - name: bowl-hard-001
    dim: 3
    family: bowl
    tier: hard
    step_limit: 93
    start: {position: [35.888, 5.528, 35.521], heading: 2.014, pitch: 0.0}
    target: {center: [15.55, 27.947, 38.158], radius: 2.0}
    obstacles:
      - {center: [23.404, 20.958, 38.248], radius: 3.0}
      - {center: [20.83, 18.331, 38.328], radius: 3.0}
      - {center: [24.251, 20.774, 41.54], radius: 3.0}
      - {center: [23.136, 20.227, 35.192], radius: 3.0}
      - {center: [20.778, 17.063, 41.498], radius: 3.0}
      - {center: [26.659, 22.392, 39.151], radius: 3.0}
      - {center: [20.562, 17.042, 35.21], radius: 3.0}
      - {center: [23.884, 18.721, 44.156], radius: 3.0}
      - {center: [26.151, 21.627, 34.537], radius: 3.0}
      - {center: [19.405, 14.65, 39.421], radius: 3.0}
      - {center: [27.847, 21.673, 42.432], radius: 3.0}
      - {center: [22.732, 17.931, 32.392], radius: 3.0}
      - {center: [21.934, 15.505, 44.453], radius: 3.0}
      - {center: [29.151, 22.676, 36.759], radius: 3.0}
      - {center: [19.518, 13.799, 35.532], radius: 3.0}
      - {center: [26.98, 19.114, 45.496], radius: 3.0}
      - {center: [26.351, 19.89, 31.639], radius: 3.0}
      - {center: [19.953, 12.581, 42.039], radius: 3.0}
      - {center: [30.758, 22.247, 40.801], radius: 3.0}
      - {center: [21.659, 14.775, 31.745], radius: 3.0}
      - {center: [24.592, 15.407, 46.585], radius: 3.0}
      - {center: [30.124, 21.667, 33.634], radius: 3.0}
      - {center: [19.285, 11.081, 37.634], radius: 3.0}
      - {center: [30.301, 19.932, 44.951], radius: 3.0}
      - {center: [25.475, 17.052, 29.817], radius: 3.0}
      - {center: [21.854, 11.716, 44.854], radius: 3.0}
      - {center: [32.706, 22.1, 37.863], radius: 3.0}
      - {center: [20.712, 11.529, 32.827], radius: 3.0}
      - {center: [27.987, 16.13, 47.424], radius: 3.0}
      - {center: [29.886, 19.531, 30.755], radius: 3.0}
      - {center: [20.129, 9.236, 40.624], radius: 3.0}
      - {center: [33.202, 20.551, 42.851], radius: 3.0}
      - {center: [24.176, 13.658, 29.439], radius: 3.0}
      - {center: [24.798, 11.87, 47.045], radius: 3.0}
      - {center: [33.519, 20.981, 34.442], radius: 3.0}
      - {center: [20.431, 8.732, 35.244], radius: 3.0}
      - {center: [31.506, 17.143, 46.748], radius: 3.0}
      - {center: [28.807, 16.521, 28.816], radius: 3.0}
      - {center: [22.107, 8.409, 43.706], radius: 3.0}
      - {center: [35.242, 20.516, 39.683], radius: 3.0}
      - {center: [23.037, 10.234, 30.565], radius: 3.0}
      - {center: [28.355, 12.72, 48.047], radius: 3.0}
      - {center: [33.256, 18.853, 31.301], radius: 3.0}
      - {center: [21.149, 6.751, 38.421], radius: 3.0}
      - {center: [34.603, 17.94, 44.656], radius: 3.0}
      - {center: [27.365, 13.022, 28.238], radius: 3.0}
      - {center: [25.048, 8.53, 46.164], radius: 3.0}
      - {center: [36.203, 19.551, 36.093], radius: 3.0}
      - {center: [22.551, 7.254, 32.946], radius: 3.0}
      - {center: [32.011, 13.831, 47.595], radius: 3.0}
      - {center: [32.192, 15.89, 29.085], radius: 3.0}
      - {center: [22.966, 5.758, 41.668], radius: 3.0}
      - {center: [36.856, 18.091, 41.537], radius: 3.0}
      - {center: [26.088, 9.501, 29.128], radius: 3.0}
      - {center: [28.585, 9.327, 47.453], radius: 3.0}
      - {center: [36.107, 17.595, 32.785], radius: 3.0}
      - {center: [23.052, 5.082, 36.072], radius: 3.0}
      - {center: [35.247, 14.726, 45.743], radius: 3.0}
      - {center: [30.77, 12.443, 28.218], radius: 3.0}
      - {center: [25.739, 5.705, 44.296], radius: 3.0}
      - {center: [38.035, 17.319, 37.995], radius: 3.0}
      - {center: [25.463, 6.422, 31.271], radius: 3.0}
      - {center: [32.222, 10.388, 47.287], radius: 3.0}
      - {center: [35.209, 14.801, 30.401], radius: 3.0}
      - {center: [24.655, 3.902, 39.271], radius: 3.0}
      - {center: [37.635, 14.972, 42.856], radius: 3.0}
      - {center: [29.515, 8.974, 28.831], radius: 3.0}
      - {center: [29.113, 6.338, 45.74], radius: 3.0}
      - {center: [38.142, 15.54, 34.743], radius: 3.0}
      - {center: [25.842, 4.167, 34.168], radius: 3.0}
      - {center: [35.425, 11.222, 45.696], radius: 3.0}
      - {center: [33.952, 11.519, 29.404], radius: 3.0}
    oracle: {waypoints: [[35.888, 5.528, 35.521], [28.75, 2.75, 28.75], [27.25, 2.75, 27.25], [25.25, 4.75, 25.75], [23.75, 6.25, 25.25], [22.25, 7.75, 25.25], [20.75, 11.75, 25.25], [19.25, 13.25, 26.75], [19.25, 15.75, 26.75], [15.75, 19.75, 30.75], [15.55, 27.947, 38.158]], planned_length: 46.9194, driven_length: 46.2484, optimal_time: 15.4161, step_limit: 93, oracle_steps: 62, min_clearance: 2.5317, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5092, average_visibility: 6.4218, dispersion: 2.067, characteristic_dimension: 6.0124, tortuosity: 1.5442, trap_depth: 13.4859, score: 0.5393}
  - name: bowl-hard-002
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [6.387, 33.425, 10.17], heading: -0.703, pitch: 0.0}
    target: {center: [29.785, 9.978, 21.183], radius: 2.0}
    obstacles:
      - {center: [21.696, 18.77, 19.171], radius: 3.0}
      - {center: [22.046, 17.774, 15.647], radius: 3.0}
      - {center: [23.809, 21.435, 19.035], radius: 3.0}
      - {center: [19.145, 16.961, 18.758], radius: 3.0}
      - {center: [24.101, 20.053, 14.152], radius: 3.0}
      - {center: [21.346, 21.237, 21.866], radius: 3.0}
      - {center: [19.24, 16.105, 14.754], radius: 3.0}
      - {center: [25.291, 23.4, 16.769], radius: 3.0}
      - {center: [17.671, 18.322, 21.487], radius: 3.0}
      - {center: [22.241, 18.565, 11.634], radius: 3.0}
      - {center: [23.084, 24.315, 21.426], radius: 3.0}
      - {center: [16.283, 15.707, 16.885], radius: 3.0}
      - {center: [25.288, 23.179, 13.003], radius: 3.0}
      - {center: [18.343, 21.523, 23.573], radius: 3.0}
      - {center: [18.802, 16.57, 11.392], radius: 3.0}
      - {center: [24.976, 26.346, 18.429], radius: 3.0}
      - {center: [14.643, 17.272, 20.401], radius: 3.0}
      - {center: [23.269, 21.205, 9.788], radius: 3.0}
      - {center: [20.584, 25.275, 23.497], radius: 3.0}
      - {center: [15.128, 15.537, 13.697], radius: 3.0}
      - {center: [25.631, 26.44, 13.935], radius: 3.0}
      - {center: [15.027, 20.668, 23.514], radius: 3.0}
      - {center: [19.566, 18.535, 8.67], radius: 3.0}
      - {center: [23.222, 28.183, 20.784], radius: 3.0}
      - {center: [12.582, 16.436, 17.718], radius: 3.0}
      - {center: [24.237, 24.57, 9.613], radius: 3.0}
      - {center: [17.258, 24.971, 24.633], radius: 3.0}
      - {center: [15.241, 16.532, 10.292], radius: 3.0}
      - {center: [24.896, 29.197, 16.083], radius: 3.0}
      - {center: [12.079, 19.436, 21.87], radius: 3.0}
      - {center: [20.826, 21.545, 7.117], radius: 3.0}
      - {center: [20.374, 28.838, 22.944], radius: 3.0}
      - {center: [11.661, 16.339, 14.184], radius: 3.0}
      - {center: [24.579, 27.994, 10.895], radius: 3.0}
      - {center: [13.745, 23.855, 24.437], radius: 3.0}
      - {center: [16.247, 18.677, 7.44], radius: 3.0}
      - {center: [23.015, 31.038, 18.717], radius: 3.0}
      - {center: [9.963, 18.435, 18.954], radius: 3.0}
      - {center: [21.981, 25.114, 6.981], radius: 3.0}
      - {center: [16.863, 28.427, 24.247], radius: 3.0}
      - {center: [11.837, 17.277, 10.526], radius: 3.0}
      - {center: [23.942, 30.928, 13.211], radius: 3.0}
      - {center: [10.608, 22.444, 22.817], radius: 3.0}
      - {center: [17.666, 21.751, 5.687], radius: 3.0}
      - {center: [20.142, 31.784, 21.124], radius: 3.0}
      - {center: [8.915, 18.147, 15.283], radius: 3.0}
      - {center: [22.523, 28.709, 8.201], radius: 3.0}
      - {center: [13.202, 27.268, 24.275], radius: 3.0}
      - {center: [12.847, 19.309, 7.423], radius: 3.0}
      - {center: [22.206, 32.972, 15.97], radius: 3.0}
      - {center: [8.281, 21.273, 19.982], radius: 3.0}
      - {center: [18.968, 25.356, 5.311], radius: 3.0}
      - {center: [16.634, 31.498, 22.686], radius: 3.0}
      - {center: [8.936, 18.873, 11.503], radius: 3.0}
      - {center: [22.102, 31.817, 10.43], radius: 3.0}
      - {center: [9.913, 25.824, 22.904], radius: 3.0}
      - {center: [14.262, 22.255, 5.406], radius: 3.0}
      - {center: [19.491, 33.934, 18.502], radius: 3.0}
      - {center: [7.015, 20.807, 16.399], radius: 3.0}
      - {center: [19.663, 28.985, 6.281], radius: 3.0}
      - {center: [12.976, 30.466, 22.98], radius: 3.0}
      - {center: [9.791, 20.691, 8.273], radius: 3.0}
      - {center: [20.582, 34.037, 13.102], radius: 3.0}
      - {center: [7.437, 24.618, 20.315], radius: 3.0}
      - {center: [15.561, 25.734, 4.77], radius: 3.0}
      - {center: [16.136, 33.857, 20.184], radius: 3.0}
      - {center: [6.827, 21.366, 12.706], radius: 3.0}
      - {center: [19.383, 32.122, 8.27], radius: 3.0}
      - {center: [9.698, 29.148, 21.854], radius: 3.0}
      - {center: [11.053, 23.435, 6.153], radius: 3.0}
      - {center: [18.067, 35.151, 15.535], radius: 3.0}
      - {center: [6.049, 24.143, 16.969], radius: 3.0}
    oracle: {waypoints: [[6.387, 33.425, 10.17], [6.25, 24.25, 3.25], [6.25, 21.75, 3.25], [8.75, 18.25, 3.25], [11.25, 15.75, 3.25], [17.25, 9.75, 9.25], [29.785, 9.978, 21.183]], planned_length: 49.5301, driven_length: 49.1434, optimal_time: 16.3811, step_limit: 99, oracle_steps: 61, min_clearance: 2.3216, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.4951, dispersion: 2.25, characteristic_dimension: 6.1175, tortuosity: 1.4189, trap_depth: 14.0096, score: 0.5302}
  - name: bowl-hard-003
    dim: 3
    family: bowl
    tier: hard
    step_limit: 94
    start: {position: [44.003, 23.219, 28.51], heading: -2.23, pitch: 0.0}
    target: {center: [18.847, 5.965, 36.57], radius: 2.0}
    obstacles:
      - {center: [29.828, 11.906, 35.93], radius: 3.0}
      - {center: [28.213, 13.227, 32.9], radius: 3.0}
      - {center: [31.566, 9.416, 34.39], radius: 3.0}
      - {center: [28.943, 14.781, 36.876], radius: 3.0}
      - {center: [29.39, 11.418, 30.256], radius: 3.0}
      - {center: [32.673, 10.538, 37.802], radius: 3.0}
      - {center: [27.465, 16.481, 33.456], radius: 3.0}
      - {center: [32.519, 8.496, 31.319], radius: 3.0}
      - {center: [31.147, 14.674, 39.446], radius: 3.0}
      - {center: [28.226, 14.426, 28.985], radius: 3.0}
      - {center: [34.87, 8.394, 35.993], radius: 3.0}
      - {center: [28.439, 18.364, 36.447], radius: 3.0}
      - {center: [31.701, 10.029, 27.97], radius: 3.0}
      - {center: [34.229, 12.454, 40.235], radius: 3.0}
      - {center: [27.496, 18.068, 30.424], radius: 3.0}
      - {center: [35.628, 7.38, 32.109], radius: 3.0}
      - {center: [31.016, 18.044, 39.727], radius: 3.0}
      - {center: [30.027, 13.572, 26.253], radius: 3.0}
      - {center: [36.94, 9.553, 38.409], radius: 3.0}
      - {center: [28.152, 20.677, 33.978], radius: 3.0}
      - {center: [34.761, 8.536, 27.803], radius: 3.0}
      - {center: [34.543, 15.627, 41.485], radius: 3.0}
      - {center: [28.617, 17.961, 27.169], radius: 3.0}
      - {center: [38.306, 7.546, 34.299], radius: 3.0}
      - {center: [30.499, 21.128, 38.192], radius: 3.0}
      - {center: [32.793, 11.934, 24.854], radius: 3.0}
      - {center: [37.964, 12.128, 40.593], radius: 3.0}
      - {center: [28.481, 21.659, 30.583], radius: 3.0}
      - {center: [37.916, 7.649, 29.223], radius: 3.0}
      - {center: [34.126, 19.19, 41.285], radius: 3.0}
      - {center: [30.73, 16.693, 24.526], radius: 3.0}
      - {center: [40.225, 9.054, 36.992], radius: 3.0}
      - {center: [30.142, 23.351, 35.314], radius: 3.0}
      - {center: [36.062, 10.264, 24.959], radius: 3.0}
      - {center: [38.081, 15.594, 41.854], radius: 3.0}
      - {center: [29.666, 21.344, 27.084], radius: 3.0}
      - {center: [40.686, 7.817, 31.706], radius: 3.0}
      - {center: [33.436, 22.457, 39.602], radius: 3.0}
      - {center: [33.629, 14.823, 23.046], radius: 3.0}
      - {center: [41.239, 11.755, 39.415], radius: 3.0}
      - {center: [30.357, 24.391, 31.686], radius: 3.0}
      - {center: [39.375, 9.179, 26.452], radius: 3.0}
      - {center: [37.566, 19.361, 41.785], radius: 3.0}
      - {center: [31.754, 19.997, 24.192], radius: 3.0}
      - {center: [42.738, 9.227, 34.605], radius: 3.0}
      - {center: [32.923, 24.894, 36.694], radius: 3.0}
      - {center: [36.979, 12.957, 22.984], radius: 3.0}
      - {center: [41.403, 15.276, 40.939], radius: 3.0}
      - {center: [31.395, 24.199, 27.989], radius: 3.0}
      - {center: [42.305, 9.119, 28.945], radius: 3.0}
      - {center: [36.801, 22.825, 40.29], radius: 3.0}
      - {center: [34.595, 18.081, 22.437], radius: 3.0}
      - {center: [43.909, 11.792, 37.227], radius: 3.0}
      - {center: [32.974, 26.172, 33.063], radius: 3.0}
      - {center: [40.366, 11.672, 24.28], radius: 3.0}
      - {center: [40.948, 19.087, 41.154], radius: 3.0}
      - {center: [33.321, 22.992, 24.894], radius: 3.0}
      - {center: [44.524, 10.287, 31.846], radius: 3.0}
      - {center: [36.212, 25.466, 37.582], radius: 3.0}
      - {center: [37.886, 16.17, 22.089], radius: 3.0}
      - {center: [44.234, 15.175, 38.956], radius: 3.0}
      - {center: [33.845, 26.221, 29.362], radius: 3.0}
      - {center: [43.372, 11.409, 26.576], radius: 3.0}
      - {center: [40.242, 22.597, 39.94], radius: 3.0}
      - {center: [36.006, 21.212, 22.939], radius: 3.0}
      - {center: [45.857, 12.617, 34.47], radius: 3.0}
      - {center: [36.192, 26.937, 34.144], radius: 3.0}
      - {center: [41.212, 14.847, 23.115], radius: 3.0}
      - {center: [43.932, 18.849, 39.355], radius: 3.0}
      - {center: [35.619, 25.241, 26.278], radius: 3.0}
      - {center: [45.649, 12.401, 29.281], radius: 3.0}
      - {center: [39.724, 25.255, 37.488], radius: 3.0}
    oracle: {waypoints: [[44.003, 23.219, 28.51], [40.25, 26.25, 23.25], [38.25, 26.25, 21.25], [34.75, 26.25, 20.25], [31.75, 25.75, 20.25], [28.25, 22.25, 20.25], [23.25, 17.75, 24.75], [18.847, 5.965, 36.57]], planned_length: 46.9523, driven_length: 46.7106, optimal_time: 15.5702, step_limit: 94, oracle_steps: 59, min_clearance: 2.2983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.5957, dispersion: 1.5626, characteristic_dimension: 9.532, tortuosity: 1.4881, trap_depth: 13.4107, score: 0.4673}
  - name: bowl-hard-004
    dim: 3
    family: bowl
    tier: hard
    step_limit: 100
    start: {position: [8.537, 24.264, 7.612], heading: 0.375, pitch: 0.0}
    target: {center: [35.451, 43.907, 18.478], radius: 2.0}
    obstacles:
      - {center: [24.588, 38.555, 14.364], radius: 3.0}
      - {center: [26.303, 35.397, 15.152], radius: 3.0}
      - {center: [25.353, 38.597, 11.047], radius: 3.0}
      - {center: [23.247, 37.761, 17.106], radius: 3.0}
      - {center: [27.564, 34.174, 12.224], radius: 3.0}
      - {center: [22.5, 40.72, 12.262], radius: 3.0}
      - {center: [24.819, 34.06, 17.884], radius: 3.0}
      - {center: [26.466, 36.533, 8.662], radius: 3.0}
      - {center: [20.633, 39.825, 16.488], radius: 3.0}
      - {center: [27.285, 31.492, 14.403], radius: 3.0}
      - {center: [22.856, 40.322, 8.74], radius: 3.0}
      - {center: [21.821, 35.415, 19.502], radius: 3.0}
      - {center: [27.625, 32.952, 8.908], radius: 3.0}
      - {center: [19.299, 41.565, 13.288], radius: 3.0}
      - {center: [25.203, 30.665, 17.697], radius: 3.0}
      - {center: [24.504, 37.652, 6.125], radius: 3.0}
      - {center: [18.756, 38.165, 18.762], radius: 3.0}
      - {center: [27.607, 29.627, 11.601], radius: 3.0}
      - {center: [19.708, 41.553, 8.937], radius: 3.0}
      - {center: [21.797, 32.091, 20.195], radius: 3.0}
      - {center: [26.309, 33.495, 5.811], radius: 3.0}
      - {center: [16.8, 40.791, 15.499], radius: 3.0}
      - {center: [25.825, 27.983, 15.628], radius: 3.0}
      - {center: [21.559, 39.223, 5.203], radius: 3.0}
      - {center: [18.08, 35.188, 20.442], radius: 3.0}
      - {center: [27.103, 29.252, 8.152], radius: 3.0}
      - {center: [16.634, 41.848, 10.641], radius: 3.0}
      - {center: [22.451, 28.722, 19.291], radius: 3.0}
      - {center: [23.923, 35.001, 3.621], radius: 3.0}
      - {center: [15.227, 38.641, 17.909], radius: 3.0}
      - {center: [26.112, 26.408, 12.388], radius: 3.0}
      - {center: [18.211, 40.493, 5.825], radius: 3.0}
      - {center: [18.328, 31.582, 20.972], radius: 3.0}
      - {center: [25.62, 30.108, 4.904], radius: 3.0}
      - {center: [14.112, 40.929, 13.174], radius: 3.0}
      - {center: [23.244, 25.952, 16.956], radius: 3.0}
      - {center: [20.786, 36.808, 2.748], radius: 3.0}
      - {center: [14.637, 35.448, 19.765], radius: 3.0}
      - {center: [25.674, 26.09, 8.673], radius: 3.0}
      - {center: [14.973, 40.916, 7.704], radius: 3.0}
      - {center: [19.131, 27.993, 20.095], radius: 3.0}
      - {center: [23.198, 31.777, 2.51], radius: 3.0}
      - {center: [12.441, 38.777, 15.827], radius: 3.0}
      - {center: [23.698, 24.217, 13.592], radius: 3.0}
      - {center: [17.31, 38.296, 3.294], radius: 3.0}
      - {center: [14.893, 31.704, 20.523], radius: 3.0}
      - {center: [24.31, 26.914, 5.185], radius: 3.0}
      - {center: [12.277, 40.18, 10.338], radius: 3.0}
      - {center: [20.046, 24.999, 17.864], radius: 3.0}
      - {center: [20.067, 33.713, 1.39], radius: 3.0}
      - {center: [11.718, 35.632, 17.927], radius: 3.0}
      - {center: [23.442, 23.701, 9.785], radius: 3.0}
      - {center: [13.949, 38.951, 5.057], radius: 3.0}
      - {center: [15.684, 27.988, 19.906], radius: 3.0}
      - {center: [22.028, 28.53, 2.542], radius: 3.0}
      - {center: [10.418, 38.234, 13.083], radius: 3.0}
      - {center: [20.625, 23.026, 14.621], radius: 3.0}
      - {center: [16.602, 35.331, 1.672], radius: 3.0}
      - {center: [11.832, 31.942, 18.939], radius: 3.0}
      - {center: [22.267, 24.319, 6.202], radius: 3.0}
      - {center: [11.127, 38.454, 7.571], radius: 3.0}
      - {center: [16.59, 24.863, 17.937], radius: 3.0}
      - {center: [19.037, 30.414, 1.17], radius: 3.0}
      - {center: [9.51, 35.292, 15.276], radius: 3.0}
      - {center: [20.492, 22.277, 10.93], radius: 3.0}
      - {center: [13.253, 36.112, 3.179], radius: 3.0}
      - {center: [12.487, 28.279, 18.563], radius: 3.0}
      - {center: [20.163, 25.736, 3.475], radius: 3.0}
      - {center: [9.156, 36.728, 10.195], radius: 3.0}
      - {center: [17.149, 22.78, 14.942], radius: 3.0}
      - {center: [15.709, 31.966, 1.23], radius: 3.0}
      - {center: [9.456, 31.799, 16.348], radius: 3.0}
    oracle: {waypoints: [[8.537, 24.264, 7.612], [15.75, 17.25, 13.75], [21.75, 17.25, 14.25], [23.25, 18.25, 15.75], [26.75, 21.75, 18.25], [35.25, 31.25, 18.25], [35.451, 43.907, 18.478]], planned_length: 51.105, driven_length: 49.6295, optimal_time: 16.5432, step_limit: 100, oracle_steps: 62, min_clearance: 2.4381, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.707, dispersion: 1.1456, characteristic_dimension: 9.6005, tortuosity: 1.4582, trap_depth: 13.7374, score: 0.4529}
  - name: bowl-hard-005
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [7.191, 8.222, 27.127], heading: 0.67, pitch: 0.0}
    target: {center: [33.864, 24.884, 36.454], radius: 2.0}
    obstacles:
      - {center: [24.197, 18.43, 32.35], radius: 3.0}
      - {center: [22.009, 21.377, 32.607], radius: 3.0}
      - {center: [23.44, 17.115, 35.398], radius: 3.0}
      - {center: [23.938, 19.304, 29.331], radius: 3.0}
      - {center: [20.346, 21.145, 35.58], radius: 3.0}
      - {center: [24.979, 14.873, 32.804], radius: 3.0}
      - {center: [21.213, 22.358, 29.468], radius: 3.0}
      - {center: [21.131, 17.415, 37.8], radius: 3.0}
      - {center: [24.934, 16.234, 28.3], radius: 3.0}
      - {center: [18.478, 23.23, 33.536], radius: 3.0}
      - {center: [23.646, 13.322, 35.722], radius: 3.0}
      - {center: [22.133, 20.542, 26.419], radius: 3.0}
      - {center: [18.243, 19.823, 38.095], radius: 3.0}
      - {center: [25.198, 12.782, 30.049], radius: 3.0}
      - {center: [18.155, 23.887, 29.62], radius: 3.0}
      - {center: [20.858, 14.124, 38.598], radius: 3.0}
      - {center: [23.598, 16.804, 25.244], radius: 3.0}
      - {center: [16.012, 22.642, 35.774], radius: 3.0}
      - {center: [23.983, 10.652, 33.666], radius: 3.0}
      - {center: [19.297, 22.238, 25.639], radius: 3.0}
      - {center: [17.449, 16.919, 39.693], radius: 3.0}
      - {center: [24.486, 12.51, 26.71], radius: 3.0}
      - {center: [15.246, 24.253, 31.426], radius: 3.0}
      - {center: [21.223, 10.841, 37.557], radius: 3.0}
      - {center: [21.201, 18.439, 23.314], radius: 3.0}
      - {center: [14.491, 20.498, 38.093], radius: 3.0}
      - {center: [23.94, 9.252, 30.429], radius: 3.0}
      - {center: [16.119, 23.553, 26.517], radius: 3.0}
      - {center: [17.521, 13.36, 39.981], radius: 3.0}
      - {center: [22.824, 13.571, 23.707], radius: 3.0}
      - {center: [12.904, 23.28, 33.999], radius: 3.0}
      - {center: [21.67, 8.248, 35.051], radius: 3.0}
      - {center: [18.131, 20.354, 22.812], radius: 3.0}
      - {center: [13.892, 17.262, 39.724], radius: 3.0}
      - {center: [23.185, 9.202, 26.817], radius: 3.0}
      - {center: [13.095, 23.929, 28.629], radius: 3.0}
      - {center: [18.064, 9.87, 38.799], radius: 3.0}
      - {center: [20.307, 15.454, 21.68], radius: 3.0}
      - {center: [11.372, 21.011, 36.569], radius: 3.0}
      - {center: [21.752, 6.776, 31.583], radius: 3.0}
      - {center: [14.801, 21.879, 23.748], radius: 3.0}
      - {center: [14.042, 13.498, 40.158], radius: 3.0}
      - {center: [21.569, 10.328, 23.564], radius: 3.0}
      - {center: [10.614, 23.072, 31.394], radius: 3.0}
      - {center: [18.653, 7.055, 36.283], radius: 3.0}
      - {center: [17.182, 17.557, 20.997], radius: 3.0}
      - {center: [10.704, 17.742, 38.458], radius: 3.0}
      - {center: [21.149, 6.581, 27.796], radius: 3.0}
      - {center: [11.636, 22.492, 25.843], radius: 3.0}
      - {center: [14.63, 9.824, 39.179], radius: 3.0}
      - {center: [19.133, 12.231, 21.268], radius: 3.0}
      - {center: [8.922, 20.964, 34.137], radius: 3.0}
      - {center: [18.88, 5.335, 32.845], radius: 3.0}
      - {center: [13.81, 19.27, 21.717], radius: 3.0}
      - {center: [10.767, 13.961, 39.17], radius: 3.0}
      - {center: [19.698, 7.541, 24.368], radius: 3.0}
      - {center: [9.008, 21.888, 28.577], radius: 3.0}
      - {center: [15.261, 6.817, 36.885], radius: 3.0}
      - {center: [16.096, 14.352, 20.304], radius: 3.0}
      - {center: [8.088, 17.86, 36.204], radius: 3.0}
      - {center: [18.424, 4.888, 29.087], radius: 3.0}
      - {center: [10.602, 20.074, 23.594], radius: 3.0}
      - {center: [11.269, 10.268, 38.47], radius: 3.0}
      - {center: [17.426, 9.28, 21.897], radius: 3.0}
      - {center: [7.172, 20.027, 31.29], radius: 3.0}
      - {center: [15.528, 4.913, 33.66], radius: 3.0}
      - {center: [12.809, 16.079, 20.755], radius: 3.0}
      - {center: [7.993, 14.242, 37.079], radius: 3.0}
      - {center: [17.108, 5.61, 25.697], radius: 3.0}
      - {center: [7.943, 19.638, 26.115], radius: 3.0}
      - {center: [11.81, 7.263, 36.429], radius: 3.0}
      - {center: [14.542, 11.233, 20.794], radius: 3.0}
    oracle: {waypoints: [[7.191, 8.222, 27.127], [13.25, 3.75, 21.75], [16.25, 3.75, 20.25], [21.25, 3.75, 20.25], [25.75, 8.25, 20.25], [33.75, 16.25, 28.25], [33.864, 24.884, 36.454]], planned_length: 49.7384, driven_length: 49.1795, optimal_time: 16.3932, step_limit: 99, oracle_steps: 61, min_clearance: 2.3672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.529, average_visibility: 6.5348, dispersion: 1.88, characteristic_dimension: 6.7728, tortuosity: 1.5163, trap_depth: 14.5685, score: 0.5186}
  - name: bowl-hard-006
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [40.028, 19.468, 13.886], heading: 2.829, pitch: 0.0}
    target: {center: [11.85, 32.264, 6.924], radius: 2.0}
    obstacles:
      - {center: [23.394, 28.69, 11.394], radius: 3.0}
      - {center: [24.437, 28.553, 7.869], radius: 3.0}
      - {center: [22.341, 25.46, 11.615], radius: 3.0}
      - {center: [25.289, 31.202, 11.186], radius: 3.0}
      - {center: [23.951, 25.349, 6.795], radius: 3.0}
      - {center: [23.107, 27.323, 14.788], radius: 3.0}
      - {center: [26.804, 30.924, 7.391], radius: 3.0}
      - {center: [22.613, 22.571, 9.951], radius: 3.0}
      - {center: [25.66, 31.269, 14.553], radius: 3.0}
      - {center: [26.295, 26.779, 4.68], radius: 3.0}
      - {center: [22.619, 23.803, 15.037], radius: 3.0}
      - {center: [28.256, 32.987, 10.052], radius: 3.0}
      - {center: [24.267, 21.831, 6.642], radius: 3.0}
      - {center: [24.968, 28.694, 17.37], radius: 3.0}
      - {center: [28.823, 29.853, 4.844], radius: 3.0}
      - {center: [22.89, 20.51, 12.636], radius: 3.0}
      - {center: [28.464, 33.135, 14.228], radius: 3.0}
      - {center: [26.938, 23.58, 3.793], radius: 3.0}
      - {center: [24.06, 24.47, 18.028], radius: 3.0}
      - {center: [30.644, 32.805, 7.645], radius: 3.0}
      - {center: [24.395, 19.049, 8.607], radius: 3.0}
      - {center: [27.602, 30.759, 18.098], radius: 3.0}
      - {center: [29.914, 27.137, 3.03], radius: 3.0}
      - {center: [23.792, 20.175, 15.963], radius: 3.0}
      - {center: [31.223, 34.029, 12.296], radius: 3.0}
      - {center: [27.061, 20.181, 4.641], radius: 3.0}
      - {center: [26.302, 26.35, 19.999], radius: 3.0}
      - {center: [32.35, 31.036, 5.084], radius: 3.0}
      - {center: [24.759, 17.443, 11.776], radius: 3.0}
      - {center: [30.543, 32.615, 17.198], radius: 3.0}
      - {center: [30.321, 23.592, 2.462], radius: 3.0}
      - {center: [25.41, 21.272, 19.026], radius: 3.0}
      - {center: [33.587, 33.604, 9.543], radius: 3.0}
      - {center: [27.072, 17.341, 6.97], radius: 3.0}
      - {center: [29.099, 28.689, 20.573], radius: 3.0}
      - {center: [33.34, 28.032, 3.149], radius: 3.0}
      - {center: [25.644, 17.225, 15.387], radius: 3.0}
      - {center: [33.413, 33.619, 15.02], radius: 3.0}
      - {center: [30.32, 19.947, 3.362], radius: 3.0}
      - {center: [27.707, 23.361, 21.16], radius: 3.0}
      - {center: [35.339, 31.796, 6.722], radius: 3.0}
      - {center: [27.322, 15.583, 10.32], radius: 3.0}
      - {center: [32.146, 30.784, 19.686], radius: 3.0}
      - {center: [33.719, 24.317, 2.382], radius: 3.0}
      - {center: [27.194, 18.313, 18.705], radius: 3.0}
      - {center: [35.897, 33.379, 12.117], radius: 3.0}
      - {center: [30.233, 16.862, 5.637], radius: 3.0}
      - {center: [30.518, 25.853, 21.959], radius: 3.0}
      - {center: [36.41, 28.828, 4.526], radius: 3.0}
      - {center: [28.08, 15.158, 14.069], radius: 3.0}
      - {center: [35.113, 32.042, 17.581], radius: 3.0}
      - {center: [33.71, 20.522, 3.039], radius: 3.0}
      - {center: [29.404, 20.355, 21.109], radius: 3.0}
      - {center: [37.783, 31.79, 9.161], radius: 3.0}
      - {center: [30.383, 14.841, 8.908], radius: 3.0}
      - {center: [33.571, 28.1, 21.323], radius: 3.0}
      - {center: [36.88, 25.162, 3.483], radius: 3.0}
      - {center: [29.495, 16.023, 17.526], radius: 3.0}
      - {center: [37.699, 32.068, 14.757], radius: 3.0}
      - {center: [33.615, 17.283, 5.064], radius: 3.0}
      - {center: [32.124, 22.799, 22.184], radius: 3.0}
      - {center: [38.988, 29.042, 6.825], radius: 3.0}
      - {center: [31.041, 14.154, 12.579], radius: 3.0}
      - {center: [36.547, 29.51, 19.465], radius: 3.0}
      - {center: [36.958, 21.415, 3.871], radius: 3.0}
      - {center: [31.573, 17.85, 20.063], radius: 3.0}
      - {center: [39.679, 30.732, 11.88], radius: 3.0}
      - {center: [33.761, 15.122, 8.093], radius: 3.0}
      - {center: [35.09, 24.992, 21.804], radius: 3.0}
      - {center: [39.583, 25.589, 5.666], radius: 3.0}
      - {center: [32.37, 14.781, 15.945], radius: 3.0}
      - {center: [39.126, 29.653, 16.881], radius: 3.0}
    oracle: {waypoints: [[40.028, 19.468, 13.886], [36.75, 12.25, 11.75], [35.75, 11.25, 11.75], [34.25, 9.75, 10.25], [30.75, 9.25, 9.75], [28.75, 9.25, 9.75], [25.25, 10.75, 8.25], [21.75, 14.25, 6.75], [11.75, 25.25, 6.75], [11.85, 32.264, 6.924]], planned_length: 48.9409, driven_length: 48.1028, optimal_time: 16.0343, step_limit: 97, oracle_steps: 58, min_clearance: 2.4102, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.6473, dispersion: 1.797, characteristic_dimension: 9.5857, tortuosity: 1.5429, trap_depth: 14.0013, score: 0.4743}
  - name: bowl-hard-007
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [12.848, 33.579, 21.267], heading: -1.372, pitch: 0.0}
    target: {center: [15.29, 5.143, 11.915], radius: 2.0}
    obstacles:
      - {center: [16.34, 16.198, 16.536], radius: 3.0}
      - {center: [12.832, 16.47, 15.463], radius: 3.0}
      - {center: [17.705, 17.661, 13.782], radius: 3.0}
      - {center: [14.802, 15.829, 19.265], radius: 3.0}
      - {center: [12.815, 18.113, 12.47], radius: 3.0}
      - {center: [19.762, 17.466, 16.921], radius: 3.0}
      - {center: [10.894, 16.491, 18.237], radius: 3.0}
      - {center: [16.782, 19.54, 11.173], radius: 3.0}
      - {center: [17.603, 16.596, 21.01], radius: 3.0}
      - {center: [9.656, 18.488, 13.848], radius: 3.0}
      - {center: [20.985, 19.536, 14.291], radius: 3.0}
      - {center: [12.171, 16.571, 21.673], radius: 3.0}
      - {center: [13.349, 20.693, 10.115], radius: 3.0}
      - {center: [20.96, 18.295, 20.066], radius: 3.0}
      - {center: [8.058, 18.254, 17.489], radius: 3.0}
      - {center: [19.505, 21.568, 11.072], radius: 3.0}
      - {center: [15.734, 17.297, 23.743], radius: 3.0}
      - {center: [9.336, 20.969, 11.573], radius: 3.0}
      - {center: [22.876, 20.604, 16.889], radius: 3.0}
      - {center: [9.104, 18.021, 21.816], radius: 3.0}
      - {center: [15.663, 22.984, 9.105], radius: 3.0}
      - {center: [20.044, 18.91, 23.308], radius: 3.0}
      - {center: [6.626, 20.581, 15.393], radius: 3.0}
      - {center: [22.143, 22.981, 12.815], radius: 3.0}
      - {center: [12.688, 18.363, 25.057], radius: 3.0}
      - {center: [10.808, 23.493, 9.635], radius: 3.0}
      - {center: [23.26, 21.265, 20.333], radius: 3.0}
      - {center: [6.544, 20.028, 20.396], radius: 3.0}
      - {center: [18.673, 24.845, 9.587], radius: 3.0}
      - {center: [17.613, 19.624, 25.855], radius: 3.0}
      - {center: [6.763, 23.178, 12.884], radius: 3.0}
      - {center: [23.927, 23.898, 15.844], radius: 3.0}
      - {center: [9.381, 19.903, 24.862], radius: 3.0}
      - {center: [13.503, 25.799, 8.682], radius: 3.0}
      - {center: [22.08, 21.787, 23.79], radius: 3.0}
      - {center: [5.113, 22.457, 17.989], radius: 3.0}
      - {center: [21.542, 26.213, 11.528], radius: 3.0}
      - {center: [14.28, 20.655, 27.2], radius: 3.0}
      - {center: [8.387, 25.787, 10.728], radius: 3.0}
      - {center: [24.385, 24.483, 19.539], radius: 3.0}
      - {center: [6.582, 21.928, 23.327], radius: 3.0}
      - {center: [16.755, 27.71, 9.073], radius: 3.0}
      - {center: [19.563, 22.417, 26.57], radius: 3.0}
      - {center: [5.125, 25.117, 15.257], radius: 3.0}
      - {center: [23.581, 27.13, 14.627], radius: 3.0}
      - {center: [10.749, 22.133, 27.136], radius: 3.0}
      - {center: [11.132, 28.179, 9.524], radius: 3.0}
      - {center: [23.362, 24.948, 23.211], radius: 3.0}
      - {center: [4.878, 24.349, 20.874], radius: 3.0}
      - {center: [19.845, 29.148, 10.859], radius: 3.0}
      - {center: [16.195, 23.358, 28.18], radius: 3.0}
      - {center: [6.573, 27.782, 12.884], radius: 3.0}
      - {center: [24.324, 27.727, 18.358], radius: 3.0}
      - {center: [7.725, 24.084, 25.768], radius: 3.0}
      - {center: [14.415, 30.183, 9.641], radius: 3.0}
      - {center: [21.029, 25.521, 26.212], radius: 3.0}
      - {center: [4.599, 26.996, 18.106], radius: 3.0}
      - {center: [22.113, 30.14, 13.787], radius: 3.0}
      - {center: [12.632, 24.742, 28.394], radius: 3.0}
      - {center: [9.134, 30.232, 11.457], radius: 3.0}
      - {center: [23.593, 28.204, 22.069], radius: 3.0}
      - {center: [5.793, 26.43, 23.483], radius: 3.0}
      - {center: [17.537, 31.714, 11.152], radius: 3.0}
      - {center: [17.841, 26.406, 28.042], radius: 3.0}
      - {center: [5.762, 29.648, 15.695], radius: 3.0}
      - {center: [23.076, 30.81, 17.353], radius: 3.0}
      - {center: [9.581, 26.603, 27.292], radius: 3.0}
      - {center: [12.238, 32.289, 11.366], radius: 3.0}
      - {center: [21.534, 28.792, 25.096], radius: 3.0}
      - {center: [5.311, 29.004, 20.882], radius: 3.0}
      - {center: [19.814, 32.791, 13.824], radius: 3.0}
      - {center: [14.466, 27.745, 28.44], radius: 3.0}
    oracle: {waypoints: [[12.848, 33.579, 21.267], [6.25, 31.25, 26.75], [4.25, 29.25, 28.25], [2.75, 26.75, 28.25], [2.75, 23.25, 28.25], [2.75, 19.75, 26.75], [2.75, 18.25, 25.25], [5.25, 13.75, 21.75], [15.29, 5.143, 11.915]], planned_length: 47.1412, driven_length: 47.089, optimal_time: 15.6963, step_limit: 95, oracle_steps: 57, min_clearance: 2.5364, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5109, average_visibility: 6.2852, dispersion: 2.4351, characteristic_dimension: 5.5483, tortuosity: 1.5696, trap_depth: 13.6593, score: 0.559}
  - name: bowl-hard-008
    dim: 3
    family: bowl
    tier: hard
    step_limit: 98
    start: {position: [7.813, 28.274, 16.252], heading: 0.594, pitch: 0.0}
    target: {center: [41.204, 35.96, 14.263], radius: 2.0}
    obstacles:
      - {center: [29.299, 33.962, 15.803], radius: 3.0}
      - {center: [29.94, 30.584, 17.111], radius: 3.0}
      - {center: [28.887, 33.049, 12.55], radius: 3.0}
      - {center: [28.751, 34.35, 18.885], radius: 3.0}
      - {center: [29.641, 28.413, 14.492], radius: 3.0}
      - {center: [27.545, 36.377, 13.668], radius: 3.0}
      - {center: [29.072, 30.552, 20.382], radius: 3.0}
      - {center: [28.34, 30.301, 10.724], radius: 3.0}
      - {center: [26.992, 37.18, 18.271], radius: 3.0}
      - {center: [29.167, 26.572, 17.391], radius: 3.0}
      - {center: [26.551, 35.212, 10.451], radius: 3.0}
      - {center: [27.464, 33.339, 22.14], radius: 3.0}
      - {center: [28.165, 26.685, 11.785], radius: 3.0}
      - {center: [25.384, 38.689, 15.08], radius: 3.0}
      - {center: [28.141, 27.352, 21.16], radius: 3.0}
      - {center: [26.182, 31.654, 8.477], radius: 3.0}
      - {center: [25.514, 36.945, 21.306], radius: 3.0}
      - {center: [27.862, 24.26, 15.298], radius: 3.0}
      - {center: [24.299, 37.687, 10.967], radius: 3.0}
      - {center: [26.494, 30.542, 23.803], radius: 3.0}
      - {center: [26.182, 27.148, 9.051], radius: 3.0}
      - {center: [23.655, 39.493, 17.926], radius: 3.0}
      - {center: [27.051, 24.327, 19.927], radius: 3.0}
      - {center: [23.858, 34.134, 7.809], radius: 3.0}
      - {center: [24.423, 34.919, 23.923], radius: 3.0}
      - {center: [26.147, 23.498, 12.336], radius: 3.0}
      - {center: [22.278, 39.587, 13.147], radius: 3.0}
      - {center: [25.572, 27.115, 23.85], radius: 3.0}
      - {center: [23.906, 29.091, 7.103], radius: 3.0}
      - {center: [22.313, 38.719, 21.167], radius: 3.0}
      - {center: [25.673, 22.205, 17.348], radius: 3.0}
      - {center: [21.585, 36.808, 8.751], radius: 3.0}
      - {center: [23.536, 31.726, 25.461], radius: 3.0}
      - {center: [24.079, 24.281, 9.404], radius: 3.0}
      - {center: [20.584, 40.331, 16.34], radius: 3.0}
      - {center: [24.513, 23.89, 22.359], radius: 3.0}
      - {center: [21.514, 31.871, 6.451], radius: 3.0}
      - {center: [21.279, 36.499, 23.994], radius: 3.0}
      - {center: [23.949, 21.415, 14.108], radius: 3.0}
      - {center: [19.524, 38.924, 11.09], radius: 3.0}
      - {center: [22.676, 28.046, 25.566], radius: 3.0}
      - {center: [21.761, 26.346, 7.226], radius: 3.0}
      - {center: [19.237, 39.644, 19.829], radius: 3.0}
      - {center: [23.183, 21.53, 19.676], radius: 3.0}
      - {center: [19.181, 34.779, 7.286], radius: 3.0}
      - {center: [20.427, 33.224, 25.783], radius: 3.0}
      - {center: [21.895, 22.074, 10.937], radius: 3.0}
      - {center: [17.776, 39.925, 14.359], radius: 3.0}
      - {center: [21.678, 24.589, 24.212], radius: 3.0}
      - {center: [19.339, 29.189, 6.304], radius: 3.0}
      - {center: [18.184, 37.57, 22.896], radius: 3.0}
      - {center: [21.517, 20.469, 16.37], radius: 3.0}
      - {center: [17.057, 37.131, 9.473], radius: 3.0}
      - {center: [19.597, 29.485, 26.17], radius: 3.0}
      - {center: [19.598, 23.984, 8.513], radius: 3.0}
      - {center: [16.368, 39.518, 17.913], radius: 3.0}
      - {center: [20.413, 21.989, 21.685], radius: 3.0}
      - {center: [16.975, 32.158, 6.851], radius: 3.0}
      - {center: [17.31, 34.45, 24.936], radius: 3.0}
      - {center: [19.524, 20.848, 13.132], radius: 3.0}
      - {center: [15.243, 38.373, 12.588], radius: 3.0}
      - {center: [18.63, 25.966, 25.101], radius: 3.0}
      - {center: [17.195, 26.675, 7.342], radius: 3.0}
      - {center: [15.255, 37.719, 21.047], radius: 3.0}
      - {center: [18.811, 20.693, 18.531], radius: 3.0}
      - {center: [14.821, 34.568, 8.762], radius: 3.0}
      - {center: [16.46, 30.862, 25.56], radius: 3.0}
      - {center: [17.285, 22.491, 10.651], radius: 3.0}
      - {center: [13.776, 38.187, 15.988], radius: 3.0}
      - {center: [17.391, 23.324, 22.842], radius: 3.0}
      - {center: [14.855, 29.486, 7.674], radius: 3.0}
      - {center: [14.324, 34.858, 23.119], radius: 3.0}
    oracle: {waypoints: [[7.813, 28.274, 16.252], [9.25, 36.25, 8.25], [10.75, 37.75, 6.75], [12.25, 39.25, 6.75], [14.75, 41.25, 6.25], [17.25, 41.75, 6.25], [22.75, 41.75, 6.25], [27.75, 41.75, 8.25], [41.204, 35.96, 14.263]], planned_length: 48.6168, driven_length: 48.7525, optimal_time: 16.2508, step_limit: 98, oracle_steps: 60, min_clearance: 2.4233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.6621, dispersion: 1.8639, characteristic_dimension: 9.4155, tortuosity: 1.4165, trap_depth: 14.0426, score: 0.4681}
  - name: bowl-hard-009
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [11.592, 43.019, 31.456], heading: -0.527, pitch: 0.0}
    target: {center: [36.804, 26.937, 21.087], radius: 2.0}
    obstacles:
      - {center: [27.547, 34.261, 24.665], radius: 3.0}
      - {center: [25.336, 31.328, 24.474], radius: 3.0}
      - {center: [26.657, 35.616, 21.671], radius: 3.0}
      - {center: [27.424, 33.352, 27.683], radius: 3.0}
      - {center: [23.539, 31.603, 21.585], radius: 3.0}
      - {center: [28.326, 37.82, 24.217], radius: 3.0}
      - {center: [24.68, 30.312, 27.635], radius: 3.0}
      - {center: [24.239, 35.356, 19.375], radius: 3.0}
      - {center: [28.482, 36.405, 28.702], radius: 3.0}
      - {center: [21.756, 29.502, 23.688], radius: 3.0}
      - {center: [26.868, 39.412, 21.383], radius: 3.0}
      - {center: [25.749, 32.087, 30.66], radius: 3.0}
      - {center: [21.328, 32.964, 19.186], radius: 3.0}
      - {center: [28.683, 39.876, 26.984], radius: 3.0}
      - {center: [21.611, 28.799, 27.606], radius: 3.0}
      - {center: [23.946, 38.657, 18.63], radius: 3.0}
      - {center: [27.286, 35.804, 31.81], radius: 3.0}
      - {center: [19.192, 30.127, 21.573], radius: 3.0}
      - {center: [27.312, 42.055, 23.452], radius: 3.0}
      - {center: [22.943, 30.395, 31.55], radius: 3.0}
      - {center: [20.475, 35.891, 17.661], radius: 3.0}
      - {center: [28.127, 40.111, 30.356], radius: 3.0}
      - {center: [18.619, 28.468, 25.933], radius: 3.0}
      - {center: [24.375, 41.926, 19.691], radius: 3.0}
      - {center: [24.972, 34.157, 33.829], radius: 3.0}
      - {center: [17.577, 32.306, 19.352], radius: 3.0}
      - {center: [27.426, 43.416, 26.705], radius: 3.0}
      - {center: [19.722, 29.105, 30.804], radius: 3.0}
      - {center: [20.552, 39.453, 17.411], radius: 3.0}
      - {center: [26.6, 39.022, 33.42], radius: 3.0}
      - {center: [16.166, 29.482, 23.482], radius: 3.0}
      - {center: [24.95, 44.486, 22.205], radius: 3.0}
      - {center: [21.919, 32.249, 34.45], radius: 3.0}
      - {center: [16.92, 35.564, 17.79], radius: 3.0}
      - {center: [26.838, 43.427, 30.348], radius: 3.0}
      - {center: [16.602, 28.767, 28.83], radius: 3.0}
      - {center: [21.167, 42.925, 18.608], radius: 3.0}
      - {center: [24.169, 37.126, 35.537], radius: 3.0}
      - {center: [14.529, 31.788, 21.013], radius: 3.0}
      - {center: [25.2, 45.916, 25.682], radius: 3.0}
      - {center: [18.541, 30.751, 33.65], radius: 3.0}
      - {center: [17.068, 39.332, 17.394], radius: 3.0}
      - {center: [25.369, 42.268, 33.658], radius: 3.0}
      - {center: [14.0, 29.669, 26.193], radius: 3.0}
      - {center: [21.885, 45.707, 21.127], radius: 3.0}
      - {center: [21.069, 35.029, 36.339], radius: 3.0}
      - {center: [13.791, 35.083, 19.195], radius: 3.0}
      - {center: [24.772, 46.068, 29.495], radius: 3.0}
      - {center: [15.28, 30.177, 31.697], radius: 3.0}
      - {center: [17.719, 42.992, 18.387], radius: 3.0}
      - {center: [23.032, 40.349, 36.041], radius: 3.0}
      - {center: [12.194, 31.818, 23.556], radius: 3.0}
      - {center: [22.279, 47.384, 24.571], radius: 3.0}
      - {center: [17.659, 33.34, 35.756], radius: 3.0}
      - {center: [13.84, 38.872, 18.526], radius: 3.0}
      - {center: [23.477, 45.073, 32.975], radius: 3.0}
      - {center: [12.532, 30.826, 29.095], radius: 3.0}
      - {center: [18.47, 45.968, 20.686], radius: 3.0}
      - {center: [20.032, 38.23, 37.12], radius: 3.0}
      - {center: [11.281, 34.949, 21.567], radius: 3.0}
      - {center: [22.0, 47.789, 28.351], radius: 3.0}
      - {center: [14.363, 32.572, 34.02], radius: 3.0}
      - {center: [14.393, 42.554, 19.246], radius: 3.0}
      - {center: [21.312, 43.315, 35.527], radius: 3.0}
      - {center: [10.582, 32.728, 26.492], radius: 3.0}
      - {center: [18.896, 47.832, 23.917], radius: 3.0}
      - {center: [16.719, 36.523, 36.801], radius: 3.0}
      - {center: [11.164, 38.579, 20.74], radius: 3.0}
      - {center: [20.838, 47.031, 31.79], radius: 3.0}
      - {center: [11.593, 33.051, 31.629], radius: 3.0}
      - {center: [15.042, 45.532, 21.295], radius: 3.0}
      - {center: [18.473, 41.362, 36.739], radius: 3.0}
    oracle: {waypoints: [[11.592, 43.019, 31.456], [11.25, 36.75, 37.75], [11.25, 35.25, 38.25], [12.75, 33.75, 39.75], [14.75, 31.75, 40.25], [16.25, 30.25, 40.25], [18.75, 28.25, 38.75], [20.25, 26.75, 37.25], [24.75, 25.25, 33.25], [36.804, 26.937, 21.087]], planned_length: 47.6083, driven_length: 47.2648, optimal_time: 15.7549, step_limit: 95, oracle_steps: 58, min_clearance: 2.5308, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.6094, dispersion: 1.4757, characteristic_dimension: 9.5323, tortuosity: 1.5042, trap_depth: 14.3728, score: 0.4664}
  - name: bowl-hard-010
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [26.828, 10.839, 23.317], heading: 1.674, pitch: 0.0}
    target: {center: [26.221, 42.484, 27.842], radius: 2.0}
    obstacles:
      - {center: [25.019, 29.92, 25.489], radius: 3.0}
      - {center: [27.53, 29.381, 28.122], radius: 3.0}
      - {center: [27.193, 29.916, 22.869], radius: 3.0}
      - {center: [23.232, 28.912, 27.884], radius: 3.0}
      - {center: [30.554, 29.029, 26.578], radius: 3.0}
      - {center: [23.548, 29.313, 22.181], radius: 3.0}
      - {center: [25.981, 27.923, 30.754], radius: 3.0}
      - {center: [30.34, 29.023, 22.172], radius: 3.0}
      - {center: [20.724, 28.117, 25.75], radius: 3.0}
      - {center: [30.83, 27.536, 29.694], radius: 3.0}
      - {center: [25.838, 28.684, 19.525], radius: 3.0}
      - {center: [22.49, 26.803, 30.76], radius: 3.0}
      - {center: [33.041, 27.697, 24.447], radius: 3.0}
      - {center: [20.542, 27.61, 21.909], radius: 3.0}
      - {center: [28.32, 26.048, 32.405], radius: 3.0}
      - {center: [29.793, 27.774, 19.061], radius: 3.0}
      - {center: [19.362, 26.074, 28.079], radius: 3.0}
      - {center: [33.59, 26.093, 28.376], radius: 3.0}
      - {center: [23.068, 27.111, 18.378], radius: 3.0}
      - {center: [24.076, 24.826, 33.02], radius: 3.0}
      - {center: [33.523, 26.472, 21.303], radius: 3.0}
      - {center: [18.306, 25.642, 23.599], radius: 3.0}
      - {center: [31.364, 24.455, 32.178], radius: 3.0}
      - {center: [27.529, 26.362, 16.852], radius: 3.0}
      - {center: [19.828, 24.003, 30.843], radius: 3.0}
      - {center: [35.297, 24.842, 25.582], radius: 3.0}
      - {center: [20.11, 25.285, 18.978], radius: 3.0}
      - {center: [26.94, 23.04, 34.119], radius: 3.0}
      - {center: [32.304, 25.21, 18.193], radius: 3.0}
      - {center: [17.35, 23.545, 26.356], radius: 3.0}
      - {center: [34.159, 23.087, 30.34], radius: 3.0}
      - {center: [24.392, 24.741, 15.995], radius: 3.0}
      - {center: [21.833, 22.025, 33.169], radius: 3.0}
      - {center: [35.57, 23.659, 22.116], radius: 3.0}
      - {center: [17.779, 23.266, 21.005], radius: 3.0}
      - {center: [30.28, 21.472, 33.752], radius: 3.0}
      - {center: [29.758, 23.81, 15.863], radius: 3.0}
      - {center: [17.905, 21.437, 29.395], radius: 3.0}
      - {center: [36.011, 21.872, 27.309], radius: 3.0}
      - {center: [21.166, 22.903, 16.64], radius: 3.0}
      - {center: [24.904, 20.219, 34.435], radius: 3.0}
      - {center: [34.338, 22.433, 18.745], radius: 3.0}
      - {center: [16.637, 21.14, 23.944], radius: 3.0}
      - {center: [33.337, 20.108, 31.928], radius: 3.0}
      - {center: [26.451, 22.214, 14.805], radius: 3.0}
      - {center: [19.877, 19.421, 31.983], radius: 3.0}
      - {center: [36.501, 20.716, 23.686], radius: 3.0}
      - {center: [18.567, 20.886, 18.62], radius: 3.0}
      - {center: [28.398, 18.622, 34.295], radius: 3.0}
      - {center: [31.849, 21.073, 16.145], radius: 3.0}
      - {center: [16.953, 19.006, 27.132], radius: 3.0}
      - {center: [35.467, 18.889, 28.961], radius: 3.0}
      - {center: [23.074, 20.408, 15.207], radius: 3.0}
      - {center: [22.881, 17.574, 33.528], radius: 3.0}
      - {center: [35.518, 19.517, 20.165], radius: 3.0}
      - {center: [17.14, 18.764, 21.491], radius: 3.0}
      - {center: [31.609, 17.225, 32.72], radius: 3.0}
      - {center: [28.611, 19.519, 14.803], radius: 3.0}
      - {center: [18.675, 16.963, 29.874], radius: 3.0}
      - {center: [36.244, 17.729, 25.405], radius: 3.0}
      - {center: [20.319, 18.423, 16.94], radius: 3.0}
      - {center: [26.309, 15.935, 33.67], radius: 3.0}
      - {center: [33.276, 18.183, 17.412], radius: 3.0}
      - {center: [17.174, 16.634, 24.614], radius: 3.0}
      - {center: [33.892, 15.975, 29.995], radius: 3.0}
      - {center: [25.3, 17.754, 14.931], radius: 3.0}
      - {center: [21.437, 15.091, 31.563], radius: 3.0}
      - {center: [35.531, 16.525, 21.953], radius: 3.0}
      - {center: [18.755, 16.333, 19.573], radius: 3.0}
      - {center: [29.444, 14.5, 32.354], radius: 3.0}
      - {center: [30.277, 16.651, 15.948], radius: 3.0}
      - {center: [18.644, 14.599, 27.268], radius: 3.0}
    oracle: {waypoints: [[26.828, 10.839, 23.317], [38.25, 12.25, 25.75], [40.25, 14.25, 27.75], [41.25, 16.75, 27.75], [41.75, 23.25, 27.75], [39.25, 28.25, 27.75], [26.221, 42.484, 27.842]], planned_length: 49.3261, driven_length: 48.4692, optimal_time: 16.1564, step_limit: 97, oracle_steps: 57, min_clearance: 2.5977, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5056, average_visibility: 6.6279, dispersion: 1.2663, characteristic_dimension: 9.5931, tortuosity: 1.5428, trap_depth: 13.7094, score: 0.4635}
  - name: bowl-hard-011
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [11.362, 32.175, 32.574], heading: -0.503, pitch: 0.0}
    target: {center: [43.332, 23.095, 37.422], radius: 2.0}
    obstacles:
      - {center: [31.974, 27.018, 33.424], radius: 3.0}
      - {center: [30.852, 25.532, 36.596], radius: 3.0}
      - {center: [31.095, 24.4, 31.433], radius: 3.0}
      - {center: [31.757, 29.557, 35.282], radius: 3.0}
      - {center: [29.449, 22.509, 35.855], radius: 3.0}
      - {center: [31.634, 27.763, 29.846], radius: 3.0}
      - {center: [30.151, 28.057, 38.737], radius: 3.0}
      - {center: [29.202, 21.644, 31.537], radius: 3.0}
      - {center: [31.652, 31.595, 32.577], radius: 3.0}
      - {center: [28.169, 23.493, 38.923], radius: 3.0}
      - {center: [30.125, 25.234, 27.842], radius: 3.0}
      - {center: [30.201, 31.615, 37.854], radius: 3.0}
      - {center: [27.25, 20.154, 34.401], radius: 3.0}
      - {center: [30.96, 31.0, 28.807], radius: 3.0}
      - {center: [27.751, 26.926, 40.899], radius: 3.0}
      - {center: [27.975, 21.801, 28.373], radius: 3.0}
      - {center: [30.316, 34.066, 34.465], radius: 3.0}
      - {center: [25.836, 21.121, 38.322], radius: 3.0}
      - {center: [29.437, 28.001, 26.017], radius: 3.0}
      - {center: [27.987, 31.352, 40.415], radius: 3.0}
      - {center: [25.718, 19.354, 31.463], radius: 3.0}
      - {center: [29.928, 34.092, 29.859], radius: 3.0}
      - {center: [25.261, 24.605, 41.423], radius: 3.0}
      - {center: [27.205, 23.798, 25.65], radius: 3.0}
      - {center: [28.405, 34.979, 37.232], radius: 3.0}
      - {center: [23.913, 19.293, 36.03], radius: 3.0}
      - {center: [28.692, 31.445, 25.833], radius: 3.0}
      - {center: [25.465, 29.579, 42.176], radius: 3.0}
      - {center: [24.692, 20.129, 28.131], radius: 3.0}
      - {center: [28.443, 36.312, 32.262], radius: 3.0}
      - {center: [22.951, 22.052, 40.328], radius: 3.0}
      - {center: [26.608, 26.987, 24.014], radius: 3.0}
      - {center: [26.061, 34.349, 39.963], radius: 3.0}
      - {center: [22.464, 18.593, 32.729], radius: 3.0}
      - {center: [27.667, 34.721, 27.186], radius: 3.0}
      - {center: [22.896, 26.946, 42.639], radius: 3.0}
      - {center: [24.014, 22.351, 25.22], radius: 3.0}
      - {center: [26.488, 37.223, 35.316], radius: 3.0}
      - {center: [21.0, 20.022, 37.845], radius: 3.0}
      - {center: [25.94, 30.69, 23.807], radius: 3.0}
      - {center: [23.467, 32.434, 41.936], radius: 3.0}
      - {center: [21.459, 19.305, 29.142], radius: 3.0}
      - {center: [26.226, 37.165, 29.719], radius: 3.0}
      - {center: [20.506, 24.155, 41.623], radius: 3.0}
      - {center: [23.48, 25.638, 23.347], radius: 3.0}
      - {center: [24.137, 36.699, 38.292], radius: 3.0}
      - {center: [19.496, 19.077, 34.446], radius: 3.0}
      - {center: [24.998, 34.2, 25.047], radius: 3.0}
      - {center: [20.837, 29.724, 42.657], radius: 3.0}
      - {center: [20.781, 21.396, 25.985], radius: 3.0}
      - {center: [24.332, 38.338, 32.858], radius: 3.0}
      - {center: [18.468, 21.888, 39.271], radius: 3.0}
      - {center: [22.874, 29.411, 22.868], radius: 3.0}
      - {center: [21.545, 34.926, 40.518], radius: 3.0}
      - {center: [18.426, 19.517, 30.776], radius: 3.0}
      - {center: [23.647, 36.887, 27.441], radius: 3.0}
      - {center: [18.385, 26.862, 41.921], radius: 3.0}
      - {center: [20.246, 24.54, 23.854], radius: 3.0}
      - {center: [22.046, 38.089, 35.919], radius: 3.0}
      - {center: [16.874, 20.697, 36.009], radius: 3.0}
      - {center: [21.995, 32.993, 23.829], radius: 3.0}
      - {center: [18.916, 32.357, 41.496], radius: 3.0}
      - {center: [17.684, 21.337, 27.533], radius: 3.0}
      - {center: [21.842, 38.301, 30.447], radius: 3.0}
      - {center: [16.286, 24.525, 39.84], radius: 3.0}
      - {center: [19.637, 28.172, 23.126], radius: 3.0}
      - {center: [19.517, 36.579, 38.223], radius: 3.0}
      - {center: [15.719, 20.909, 32.475], radius: 3.0}
      - {center: [20.7, 35.738, 25.96], radius: 3.0}
      - {center: [16.47, 29.641, 40.99], radius: 3.0}
      - {center: [17.085, 24.225, 25.345], radius: 3.0}
      - {center: [19.637, 38.258, 33.36], radius: 3.0}
    oracle: {waypoints: [[11.362, 32.175, 32.574], [14.25, 38.75, 38.75], [15.75, 40.25, 40.25], [17.75, 40.25, 42.25], [24.75, 40.25, 42.75], [28.75, 38.75, 42.75], [33.75, 33.75, 41.75], [43.332, 23.095, 37.422]], planned_length: 48.2987, driven_length: 47.7801, optimal_time: 15.9267, step_limit: 96, oracle_steps: 57, min_clearance: 2.563, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.6465, dispersion: 1.4632, characteristic_dimension: 9.5481, tortuosity: 1.4381, trap_depth: 13.6119, score: 0.4601}
  - name: bowl-hard-012
    dim: 3
    family: bowl
    tier: hard
    step_limit: 98
    start: {position: [6.037, 8.306, 43.515], heading: 0.371, pitch: 0.0}
    target: {center: [39.718, 14.337, 35.299], radius: 2.0}
    obstacles:
      - {center: [28.488, 11.179, 37.816], radius: 3.0}
      - {center: [27.272, 12.255, 34.514], radius: 3.0}
      - {center: [27.916, 14.126, 39.421], radius: 3.0}
      - {center: [27.981, 8.414, 36.385], radius: 3.0}
      - {center: [26.129, 15.454, 34.852], radius: 3.0}
      - {center: [28.324, 11.007, 41.478], radius: 3.0}
      - {center: [26.266, 9.499, 32.828], radius: 3.0}
      - {center: [26.214, 16.973, 38.993], radius: 3.0}
      - {center: [27.907, 6.82, 39.373], radius: 3.0}
      - {center: [24.593, 14.122, 32.043], radius: 3.0}
      - {center: [27.121, 13.917, 43.144], radius: 3.0}
      - {center: [26.128, 6.12, 34.245], radius: 3.0}
      - {center: [24.192, 18.163, 36.038], radius: 3.0}
      - {center: [27.497, 8.024, 43.037], radius: 3.0}
      - {center: [23.817, 10.474, 30.645], radius: 3.0}
      - {center: [25.181, 17.387, 42.202], radius: 3.0}
      - {center: [26.289, 4.204, 37.96], radius: 3.0}
      - {center: [22.47, 16.731, 32.392], radius: 3.0}
      - {center: [26.361, 11.516, 45.407], radius: 3.0}
      - {center: [23.78, 6.167, 31.793], radius: 3.0}
      - {center: [22.905, 19.51, 38.893], radius: 3.0}
      - {center: [26.191, 4.898, 42.53], radius: 3.0}
      - {center: [21.464, 12.876, 29.899], radius: 3.0}
      - {center: [24.449, 15.886, 45.237], radius: 3.0}
      - {center: [24.15, 3.036, 35.47], radius: 3.0}
      - {center: [20.825, 19.025, 34.471], radius: 3.0}
      - {center: [25.396, 8.207, 46.158], radius: 3.0}
      - {center: [21.28, 7.844, 29.913], radius: 3.0}
      - {center: [22.041, 19.325, 42.353], radius: 3.0}
      - {center: [24.41, 2.464, 40.578], radius: 3.0}
      - {center: [19.407, 15.735, 30.705], radius: 3.0}
      - {center: [23.74, 13.034, 47.374], radius: 3.0}
      - {center: [21.687, 3.428, 32.8], radius: 3.0}
      - {center: [19.638, 20.321, 37.696], radius: 3.0}
      - {center: [24.065, 4.853, 45.381], radius: 3.0}
      - {center: [18.873, 10.568, 29.183], radius: 3.0}
      - {center: [21.398, 17.623, 45.603], radius: 3.0}
      - {center: [22.208, 1.259, 37.806], radius: 3.0}
      - {center: [17.76, 18.259, 32.944], radius: 3.0}
      - {center: [22.834, 9.468, 48.183], radius: 3.0}
      - {center: [19.11, 5.221, 30.693], radius: 3.0}
      - {center: [18.815, 20.235, 41.397], radius: 3.0}
      - {center: [22.304, 2.176, 43.334], radius: 3.0}
      - {center: [16.748, 13.656, 29.879], radius: 3.0}
      - {center: [20.76, 14.705, 47.986], radius: 3.0}
      - {center: [19.715, 1.511, 34.911], radius: 3.0}
      - {center: [16.542, 19.816, 36.23], radius: 3.0}
      - {center: [21.579, 5.894, 47.55], radius: 3.0}
      - {center: [16.632, 7.986, 29.7], radius: 3.0}
      - {center: [18.196, 18.699, 44.87], radius: 3.0}
      - {center: [20.14, 0.695, 40.515], radius: 3.0}
      - {center: [15.022, 16.401, 31.956], radius: 3.0}
      - {center: [19.928, 11.106, 49.072], radius: 3.0}
      - {center: [17.115, 3.126, 32.576], radius: 3.0}
      - {center: [15.678, 20.015, 39.974], radius: 3.0}
      - {center: [19.899, 2.991, 45.672], radius: 3.0}
      - {center: [14.432, 11.107, 30.113], radius: 3.0}
      - {center: [17.583, 15.962, 47.484], radius: 3.0}
      - {center: [17.688, 0.658, 37.575], radius: 3.0}
      - {center: [13.722, 18.187, 35.074], radius: 3.0}
      - {center: [18.747, 7.498, 48.721], radius: 3.0}
      - {center: [14.612, 5.713, 31.352], radius: 3.0}
      - {center: [15.019, 18.765, 43.493], radius: 3.0}
      - {center: [17.815, 1.286, 43.018], radius: 3.0}
      - {center: [12.633, 13.884, 31.914], radius: 3.0}
      - {center: [16.774, 12.538, 48.794], radius: 3.0}
      - {center: [15.128, 1.996, 35.2], radius: 3.0}
      - {center: [12.78, 18.597, 38.653], radius: 3.0}
      - {center: [17.137, 4.573, 47.109], radius: 3.0}
      - {center: [12.394, 8.656, 31.559], radius: 3.0}
      - {center: [14.363, 16.293, 46.128], radius: 3.0}
      - {center: [15.439, 1.061, 40.251], radius: 3.0}
    oracle: {waypoints: [[6.037, 8.306, 43.515], [9.75, 21.25, 44.25], [11.75, 23.25, 45.25], [14.75, 24.25, 45.25], [24.25, 24.25, 45.25], [28.75, 21.75, 42.75], [39.718, 14.337, 35.299]], planned_length: 50.0621, driven_length: 48.7695, optimal_time: 16.2565, step_limit: 98, oracle_steps: 55, min_clearance: 2.5941, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5644, average_visibility: 6.5417, dispersion: 2.0231, characteristic_dimension: 8.2369, tortuosity: 1.4227, trap_depth: 14.0423, score: 0.491}
  - name: bowl-hard-013
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [7.5, 19.122, 24.421], heading: -0.11, pitch: 0.0}
    target: {center: [40.15, 23.814, 32.461], radius: 2.0}
    obstacles:
      - {center: [27.443, 24.546, 29.968], radius: 3.0}
      - {center: [27.759, 20.881, 29.942], radius: 3.0}
      - {center: [27.773, 24.989, 26.609], radius: 3.0}
      - {center: [26.214, 23.775, 32.769], radius: 3.0}
      - {center: [28.051, 19.914, 26.681], radius: 3.0}
      - {center: [26.226, 27.745, 28.643], radius: 3.0}
      - {center: [26.174, 19.681, 32.681], radius: 3.0}
      - {center: [27.642, 23.211, 23.779], radius: 3.0}
      - {center: [24.65, 26.774, 32.969], radius: 3.0}
      - {center: [26.927, 17.157, 28.456], radius: 3.0}
      - {center: [25.98, 27.995, 25.097], radius: 3.0}
      - {center: [24.222, 21.719, 35.021], radius: 3.0}
      - {center: [27.218, 19.497, 23.271], radius: 3.0}
      - {center: [23.811, 29.53, 30.372], radius: 3.0}
      - {center: [25.079, 16.527, 31.928], radius: 3.0}
      - {center: [26.052, 25.514, 21.853], radius: 3.0}
      - {center: [22.524, 25.533, 35.291], radius: 3.0}
      - {center: [26.12, 15.952, 25.402], radius: 3.0}
      - {center: [23.679, 30.282, 26.069], radius: 3.0}
      - {center: [22.89, 18.602, 35.211], radius: 3.0}
      - {center: [25.906, 21.152, 20.595], radius: 3.0}
      - {center: [21.487, 29.34, 32.881], radius: 3.0}
      - {center: [24.284, 14.319, 29.408], radius: 3.0}
      - {center: [23.949, 28.264, 21.751], radius: 3.0}
      - {center: [20.862, 22.771, 36.614], radius: 3.0}
      - {center: [25.116, 16.543, 22.095], radius: 3.0}
      - {center: [21.226, 31.381, 28.353], radius: 3.0}
      - {center: [21.968, 15.518, 33.715], radius: 3.0}
      - {center: [24.136, 23.893, 19.145], radius: 3.0}
      - {center: [19.444, 27.513, 35.204], radius: 3.0}
      - {center: [23.516, 13.481, 25.979], radius: 3.0}
      - {center: [21.533, 30.572, 23.178], radius: 3.0}
      - {center: [19.639, 19.329, 36.552], radius: 3.0}
      - {center: [23.767, 18.575, 19.35], radius: 3.0}
      - {center: [18.857, 31.001, 31.157], radius: 3.0}
      - {center: [21.261, 13.221, 30.892], radius: 3.0}
      - {center: [21.964, 26.919, 19.16], radius: 3.0}
      - {center: [17.79, 24.487, 36.65], radius: 3.0}
      - {center: [22.566, 14.153, 22.409], radius: 3.0}
      - {center: [19.005, 31.813, 25.682], radius: 3.0}
      - {center: [18.763, 15.985, 35.022], radius: 3.0}
      - {center: [22.009, 21.52, 17.732], radius: 3.0}
      - {center: [16.753, 29.16, 33.735], radius: 3.0}
      - {center: [20.562, 12.2, 27.286], radius: 3.0}
      - {center: [19.514, 29.489, 20.571], radius: 3.0}
      - {center: [16.543, 20.87, 36.789], radius: 3.0}
      - {center: [21.284, 16.161, 19.404], radius: 3.0}
      - {center: [16.567, 31.644, 28.643], radius: 3.0}
      - {center: [18.083, 13.417, 32.243], radius: 3.0}
      - {center: [19.868, 24.711, 17.525], radius: 3.0}
      - {center: [15.027, 26.177, 35.45], radius: 3.0}
      - {center: [19.682, 12.643, 23.563], radius: 3.0}
      - {center: [16.96, 31.01, 23.018], radius: 3.0}
      - {center: [15.633, 17.361, 35.494], radius: 3.0}
      - {center: [19.601, 19.057, 17.51], radius: 3.0}
      - {center: [14.391, 30.041, 31.377], radius: 3.0}
      - {center: [17.412, 12.11, 28.695], radius: 3.0}
      - {center: [17.453, 27.449, 18.696], radius: 3.0}
      - {center: [13.703, 22.609, 35.869], radius: 3.0}
      - {center: [18.474, 14.413, 20.4], radius: 3.0}
      - {center: [14.494, 31.129, 25.924], radius: 3.0}
      - {center: [14.919, 14.624, 32.952], radius: 3.0}
      - {center: [17.536, 22.2, 17.025], radius: 3.0}
      - {center: [12.592, 27.291, 33.248], radius: 3.0}
      - {center: [16.558, 12.272, 25.028], radius: 3.0}
      - {center: [14.932, 29.133, 20.912], radius: 3.0}
      - {center: [12.72, 19.15, 34.842], radius: 3.0}
      - {center: [16.859, 17.08, 18.362], radius: 3.0}
      - {center: [12.296, 29.793, 28.594], radius: 3.0}
      - {center: [14.212, 13.173, 29.633], radius: 3.0}
      - {center: [15.192, 24.873, 17.944], radius: 3.0}
      - {center: [11.206, 23.954, 33.786], radius: 3.0}
    oracle: {waypoints: [[7.5, 19.122, 24.421], [13.75, 12.25, 17.75], [15.75, 12.25, 15.75], [18.25, 12.25, 15.25], [22.25, 12.25, 15.25], [26.75, 12.25, 18.75], [28.75, 12.25, 20.75], [40.15, 23.814, 32.461]], planned_length: 49.3644, driven_length: 49.395, optimal_time: 16.465, step_limit: 99, oracle_steps: 60, min_clearance: 2.5082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.6012, dispersion: 1.4539, characteristic_dimension: 9.5673, tortuosity: 1.454, trap_depth: 13.1504, score: 0.462}
  - name: bowl-hard-014
    dim: 3
    family: bowl
    tier: hard
    step_limit: 91
    start: {position: [36.408, 27.668, 25.551], heading: 3.117, pitch: 0.0}
    target: {center: [5.336, 20.999, 27.302], radius: 2.0}
    obstacles:
      - {center: [16.991, 22.923, 29.374], radius: 3.0}
      - {center: [16.912, 23.329, 25.718], radius: 3.0}
      - {center: [18.109, 19.708, 29.386], radius: 3.0}
      - {center: [16.941, 26.063, 29.076], radius: 3.0}
      - {center: [18.097, 20.432, 24.355], radius: 3.0}
      - {center: [18.486, 21.754, 32.515], radius: 3.0}
      - {center: [17.232, 26.627, 25.031], radius: 3.0}
      - {center: [19.533, 17.498, 27.318], radius: 3.0}
      - {center: [18.106, 26.436, 32.236], radius: 3.0}
      - {center: [18.497, 22.912, 21.966], radius: 3.0}
      - {center: [20.213, 18.641, 32.38], radius: 3.0}
      - {center: [17.882, 29.226, 27.533], radius: 3.0}
      - {center: [20.331, 17.787, 23.642], radius: 3.0}
      - {center: [19.829, 24.037, 34.75], radius: 3.0}
      - {center: [18.709, 26.89, 21.955], radius: 3.0}
      - {center: [21.67, 16.083, 29.548], radius: 3.0}
      - {center: [19.095, 29.592, 31.52], radius: 3.0}
      - {center: [20.598, 20.695, 20.515], radius: 3.0}
      - {center: [21.751, 20.121, 35.009], radius: 3.0}
      - {center: [19.168, 30.427, 24.629], radius: 3.0}
      - {center: [22.573, 15.683, 25.114], radius: 3.0}
      - {center: [20.86, 27.283, 35.116], radius: 3.0}
      - {center: [20.624, 25.3, 19.574], radius: 3.0}
      - {center: [23.465, 16.447, 32.488], radius: 3.0}
      - {center: [20.175, 31.892, 29.136], radius: 3.0}
      - {center: [22.888, 18.06, 20.829], radius: 3.0}
      - {center: [22.928, 23.022, 36.636], radius: 3.0}
      - {center: [20.804, 29.942, 21.517], radius: 3.0}
      - {center: [24.645, 14.701, 27.852], radius: 3.0}
      - {center: [21.805, 30.495, 33.813], radius: 3.0}
      - {center: [22.83, 22.675, 18.438], radius: 3.0}
      - {center: [24.91, 18.38, 35.204], radius: 3.0}
      - {center: [21.487, 32.872, 25.87], radius: 3.0}
      - {center: [25.173, 15.851, 22.67], radius: 3.0}
      - {center: [23.883, 26.579, 36.853], radius: 3.0}
      - {center: [22.774, 28.057, 19.004], radius: 3.0}
      - {center: [26.436, 15.158, 31.085], radius: 3.0}
      - {center: [22.839, 32.942, 31.181], radius: 3.0}
      - {center: [25.181, 19.769, 18.796], radius: 3.0}
      - {center: [26.052, 21.487, 37.004], radius: 3.0}
      - {center: [23.111, 32.376, 22.492], radius: 3.0}
      - {center: [27.295, 14.685, 25.588], radius: 3.0}
      - {center: [24.774, 30.047, 35.572], radius: 3.0}
      - {center: [25.003, 25.272, 17.659], radius: 3.0}
      - {center: [27.905, 17.05, 34.062], radius: 3.0}
      - {center: [24.097, 34.139, 27.769], radius: 3.0}
      - {center: [27.518, 17.304, 20.575], radius: 3.0}
      - {center: [26.991, 25.183, 37.456], radius: 3.0}
      - {center: [25.051, 30.561, 19.714], radius: 3.0}
      - {center: [29.145, 14.903, 28.954], radius: 3.0}
      - {center: [25.756, 32.759, 33.022], radius: 3.0}
      - {center: [27.368, 22.235, 17.765], radius: 3.0}
      - {center: [29.08, 20.075, 36.135], radius: 3.0}
      - {center: [25.659, 33.893, 24.259], radius: 3.0}
      - {center: [29.693, 15.864, 23.403], radius: 3.0}
      - {center: [27.868, 28.784, 36.436], radius: 3.0}
      - {center: [27.246, 27.861, 18.089], radius: 3.0}
      - {center: [30.676, 16.541, 32.065], radius: 3.0}
      - {center: [26.96, 34.232, 29.699], radius: 3.0}
      - {center: [29.719, 19.634, 19.283], radius: 3.0}
      - {center: [30.053, 23.688, 36.867], radius: 3.0}
      - {center: [27.537, 32.331, 21.345], radius: 3.0}
      - {center: [31.597, 15.81, 26.683], radius: 3.0}
      - {center: [28.836, 31.63, 34.142], radius: 3.0}
      - {center: [29.578, 24.906, 17.922], radius: 3.0}
      - {center: [31.911, 19.318, 34.268], radius: 3.0}
      - {center: [28.471, 34.249, 26.278], radius: 3.0}
      - {center: [31.907, 18.072, 21.861], radius: 3.0}
      - {center: [30.964, 27.2, 36.106], radius: 3.0}
      - {center: [29.674, 29.873, 19.609], radius: 3.0}
      - {center: [33.175, 17.202, 29.692], radius: 3.0}
      - {center: [30.033, 33.2, 31.068], radius: 3.0}
    oracle: {waypoints: [[36.408, 27.668, 25.551], [32.25, 35.25, 20.75], [30.75, 36.75, 19.25], [28.25, 37.25, 18.75], [25.75, 37.25, 18.75], [21.25, 36.25, 18.75], [17.25, 33.25, 18.75], [16.25, 32.25, 19.25], [5.336, 20.999, 27.302]], planned_length: 46.3186, driven_length: 45.4813, optimal_time: 15.1604, step_limit: 91, oracle_steps: 53, min_clearance: 2.5014, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5224, average_visibility: 6.5991, dispersion: 1.6221, characteristic_dimension: 9.5631, tortuosity: 1.4553, trap_depth: 13.9338, score: 0.4651}
  - name: bowl-hard-015
    dim: 3
    family: bowl
    tier: hard
    step_limit: 103
    start: {position: [16.069, 43.602, 43.328], heading: -0.662, pitch: 0.0}
    target: {center: [43.862, 22.149, 43.151], radius: 2.0}
    obstacles:
      - {center: [30.804, 29.196, 42.533], radius: 3.0}
      - {center: [32.671, 31.942, 44.116], radius: 3.0}
      - {center: [29.375, 28.003, 45.383], radius: 3.0}
      - {center: [31.432, 31.053, 40.063], radius: 3.0}
      - {center: [31.883, 31.917, 47.438], radius: 3.0}
      - {center: [27.846, 27.072, 42.079], radius: 3.0}
      - {center: [33.186, 34.333, 41.777], radius: 3.0}
      - {center: [28.811, 28.95, 48.541], radius: 3.0}
      - {center: [28.969, 29.582, 38.261], radius: 3.0}
      - {center: [33.023, 35.105, 46.693], radius: 3.0}
      - {center: [25.971, 26.324, 45.015], radius: 3.0}
      - {center: [31.796, 34.266, 38.385], radius: 3.0}
      - {center: [25.938, 27.352, 39.199], radius: 3.0}
      - {center: [33.405, 37.332, 43.412], radius: 3.0}
      - {center: [25.695, 27.639, 48.873], radius: 3.0}
      - {center: [28.896, 32.233, 36.158], radius: 3.0}
      - {center: [31.577, 35.935, 49.635], radius: 3.0}
      - {center: [23.594, 25.991, 42.627], radius: 3.0}
      - {center: [32.232, 37.553, 39.116], radius: 3.0}
      - {center: [25.327, 29.31, 36.456], radius: 3.0}
      - {center: [32.653, 39.061, 46.293], radius: 3.0}
      - {center: [22.789, 26.615, 47.291], radius: 3.0}
      - {center: [29.42, 35.642, 35.667], radius: 3.0}
      - {center: [22.207, 26.948, 39.528], radius: 3.0}
      - {center: [32.226, 40.253, 41.42], radius: 3.0}
      - {center: [25.58, 32.382, 34.611], radius: 3.0}
      - {center: [30.908, 39.503, 49.427], radius: 3.0}
      - {center: [20.513, 26.418, 44.465], radius: 3.0}
      - {center: [29.974, 39.078, 36.778], radius: 3.0}
      - {center: [21.776, 29.142, 36.592], radius: 3.0}
      - {center: [31.447, 41.945, 44.626], radius: 3.0}
      - {center: [20.695, 28.316, 49.568], radius: 3.0}
      - {center: [26.282, 36.022, 34.12], radius: 3.0}
      - {center: [19.104, 27.347, 41.096], radius: 3.0}
      - {center: [30.103, 41.953, 39.229], radius: 3.0}
      - {center: [22.103, 32.309, 34.513], radius: 3.0}
      - {center: [29.759, 42.459, 48.006], radius: 3.0}
      - {center: [18.27, 27.926, 46.641], radius: 3.0}
      - {center: [26.983, 39.651, 35.12], radius: 3.0}
      - {center: [18.595, 29.441, 37.918], radius: 3.0}
      - {center: [29.486, 43.855, 42.513], radius: 3.0}
      - {center: [22.848, 36.008, 33.75], radius: 3.0}
      - {center: [16.69, 28.635, 43.202], radius: 3.0}
      - {center: [27.264, 42.723, 37.423], radius: 3.0}
      - {center: [18.827, 32.49, 35.588], radius: 3.0}
      - {center: [27.973, 44.594, 45.964], radius: 3.0}
      - {center: [16.744, 30.365, 48.551], radius: 3.0}
      - {center: [23.592, 39.695, 34.464], radius: 3.0}
      - {center: [16.006, 30.504, 39.95], radius: 3.0}
      - {center: [26.801, 44.825, 40.558], radius: 3.0}
      - {center: [19.481, 36.073, 34.575], radius: 3.0}
      - {center: [25.612, 44.239, 48.879], radius: 3.0}
      - {center: [15.014, 30.88, 45.258], radius: 3.0}
      - {center: [23.912, 42.821, 36.492], radius: 3.0}
      - {center: [16.074, 33.339, 37.562], radius: 3.0}
      - {center: [25.426, 45.744, 43.857], radius: 3.0}
      - {center: [15.798, 33.564, 49.64], radius: 3.0}
      - {center: [20.128, 39.634, 35.076], radius: 3.0}
    oracle: {waypoints: [[16.069, 43.602, 43.328], [19.75, 46.25, 37.75], [19.25, 46.75, 36.75], [21.25, 47.25, 34.25], [22.25, 47.25, 33.25], [23.75, 45.25, 31.25], [27.75, 41.25, 29.75], [31.75, 35.25, 30.25], [43.862, 22.149, 43.151]], planned_length: 51.3678, driven_length: 51.3968, optimal_time: 17.1323, step_limit: 103, oracle_steps: 72, min_clearance: 1.9384, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.5299, dispersion: 1.942, characteristic_dimension: 6.1129, tortuosity: 1.4631, trap_depth: 13.7351, score: 0.5266}
  - name: bowl-hard-016
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [40.678, 31.605, 32.048], heading: 3.007, pitch: 0.0}
    target: {center: [8.695, 39.076, 21.292], radius: 2.0}
    obstacles:
      - {center: [20.201, 35.548, 24.541], radius: 3.0}
      - {center: [19.026, 34.156, 27.738], radius: 3.0}
      - {center: [20.976, 38.644, 25.726], radius: 3.0}
      - {center: [20.34, 32.447, 23.982], radius: 3.0}
      - {center: [19.466, 36.568, 30.113], radius: 3.0}
      - {center: [22.488, 37.534, 22.469], radius: 3.0}
      - {center: [19.409, 30.796, 27.612], radius: 3.0}
      - {center: [21.486, 40.203, 28.641], radius: 3.0}
      - {center: [22.457, 32.955, 21.387], radius: 3.0}
      - {center: [19.323, 33.528, 31.773], radius: 3.0}
      - {center: [23.803, 40.491, 23.957], radius: 3.0}
      - {center: [21.033, 28.982, 24.871], radius: 3.0}
      - {center: [21.124, 38.918, 32.169], radius: 3.0}
      - {center: [24.656, 35.951, 20.277], radius: 3.0}
      - {center: [19.875, 29.7, 30.821], radius: 3.0}
      - {center: [24.074, 42.176, 27.668], radius: 3.0}
      - {center: [23.452, 29.723, 21.539], radius: 3.0}
      - {center: [20.664, 35.264, 34.347], radius: 3.0}
      - {center: [26.207, 39.789, 21.678], radius: 3.0}
      - {center: [21.454, 27.032, 27.618], radius: 3.0}
      - {center: [23.516, 41.346, 32.099], radius: 3.0}
      - {center: [26.034, 32.93, 19.436], radius: 3.0}
      - {center: [20.806, 30.577, 34.018], radius: 3.0}
      - {center: [26.718, 42.632, 25.478], radius: 3.0}
      - {center: [23.937, 26.859, 23.462], radius: 3.0}
      - {center: [22.695, 37.885, 35.485], radius: 3.0}
      - {center: [28.083, 37.446, 19.825], radius: 3.0}
      - {center: [21.993, 26.646, 31.105], radius: 3.0}
      - {center: [26.24, 43.041, 30.531], radius: 3.0}
      - {center: [26.809, 29.485, 20.094], radius: 3.0}
      - {center: [22.307, 32.792, 36.447], radius: 3.0}
      - {center: [29.102, 41.518, 22.972], radius: 3.0}
      - {center: [24.252, 25.021, 26.604], radius: 3.0}
      - {center: [25.232, 40.515, 35.121], radius: 3.0}
      - {center: [29.372, 34.084, 19.014], radius: 3.0}
      - {center: [22.909, 27.771, 34.517], radius: 3.0}
      - {center: [28.981, 43.489, 28.049], radius: 3.0}
      - {center: [27.187, 26.41, 22.189], radius: 3.0}
      - {center: [24.385, 35.685, 37.634], radius: 3.0}
      - {center: [31.018, 39.024, 20.897], radius: 3.0}
      - {center: [24.695, 24.573, 30.332], radius: 3.0}
      - {center: [28.043, 42.437, 33.453], radius: 3.0}
      - {center: [30.125, 30.398, 19.569], radius: 3.0}
      - {center: [24.353, 30.081, 37.184], radius: 3.0}
      - {center: [31.464, 42.485, 25.324], radius: 3.0}
      - {center: [27.424, 24.325, 25.391], radius: 3.0}
      - {center: [26.93, 38.545, 37.408], radius: 3.0}
      - {center: [32.376, 35.594, 19.831], radius: 3.0}
      - {center: [25.506, 25.558, 33.958], radius: 3.0}
      - {center: [30.859, 43.151, 30.93], radius: 3.0}
      - {center: [30.503, 27.092, 21.504], radius: 3.0}
      - {center: [26.354, 33.032, 38.639], radius: 3.0}
      - {center: [33.489, 40.145, 23.032], radius: 3.0}
      - {center: [27.79, 23.599, 29.154], radius: 3.0}
      - {center: [29.739, 40.705, 35.91], radius: 3.0}
      - {center: [33.209, 31.851, 20.11], radius: 3.0}
      - {center: [26.839, 27.71, 36.846], radius: 3.0}
      - {center: [33.42, 42.429, 28.169], radius: 3.0}
      - {center: [30.741, 24.765, 24.535], radius: 3.0}
      - {center: [28.819, 35.951, 38.692], radius: 3.0}
      - {center: [34.958, 36.872, 21.744], radius: 3.0}
      - {center: [28.523, 24.304, 32.818], radius: 3.0}
      - {center: [32.554, 41.657, 33.555], radius: 3.0}
      - {center: [33.665, 28.486, 21.772], radius: 3.0}
      - {center: [28.731, 30.507, 38.518], radius: 3.0}
      - {center: [35.521, 40.362, 25.843], radius: 3.0}
      - {center: [31.11, 23.812, 28.132], radius: 3.0}
      - {center: [31.551, 38.16, 37.457], radius: 3.0}
      - {center: [35.896, 33.285, 21.82], radius: 3.0}
      - {center: [29.788, 26.193, 35.726], radius: 3.0}
      - {center: [35.106, 41.144, 30.965], radius: 3.0}
      - {center: [33.983, 26.135, 24.549], radius: 3.0}
    oracle: {waypoints: [[40.678, 31.605, 32.048], [41.25, 39.25, 24.75], [40.25, 41.25, 22.75], [36.75, 43.75, 20.25], [34.75, 43.75, 18.75], [29.75, 43.75, 17.75], [24.75, 43.75, 17.75], [8.695, 39.076, 21.292]], planned_length: 48.2511, driven_length: 48.1788, optimal_time: 16.0596, step_limit: 97, oracle_steps: 56, min_clearance: 2.7652, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5128, average_visibility: 6.6617, dispersion: 1.8769, characteristic_dimension: 9.3439, tortuosity: 1.3961, trap_depth: 13.9405, score: 0.4676}
  - name: bowl-hard-017
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [31.184, 35.968, 12.6], heading: -2.143, pitch: 0.0}
    target: {center: [11.427, 11.736, 19.673], radius: 2.0}
    obstacles:
      - {center: [20.816, 19.868, 16.447], radius: 3.0}
      - {center: [19.285, 22.115, 18.925], radius: 3.0}
      - {center: [19.097, 21.033, 13.75], radius: 3.0}
      - {center: [22.881, 19.705, 18.825], radius: 3.0}
      - {center: [17.158, 24.183, 17.236], radius: 3.0}
      - {center: [22.268, 19.103, 13.165], radius: 3.0}
      - {center: [21.461, 22.468, 21.493], radius: 3.0}
      - {center: [17.237, 23.666, 12.856], radius: 3.0}
      - {center: [25.273, 18.523, 16.738], radius: 3.0}
      - {center: [17.964, 25.772, 20.21], radius: 3.0}
      - {center: [20.859, 20.816, 10.376], radius: 3.0}
      - {center: [24.859, 21.093, 21.552], radius: 3.0}
      - {center: [16.058, 26.605, 14.907], radius: 3.0}
      - {center: [25.661, 18.458, 12.879], radius: 3.0}
      - {center: [20.898, 25.54, 22.893], radius: 3.0}
      - {center: [18.396, 24.0, 9.68], radius: 3.0}
      - {center: [27.674, 19.416, 18.951], radius: 3.0}
      - {center: [16.742, 28.523, 18.67], radius: 3.0}
      - {center: [23.971, 20.147, 9.22], radius: 3.0}
      - {center: [24.951, 23.814, 23.58], radius: 3.0}
      - {center: [16.41, 27.574, 11.658], radius: 3.0}
      - {center: [28.672, 18.68, 14.497], radius: 3.0}
      - {center: [19.576, 28.683, 22.416], radius: 3.0}
      - {center: [20.994, 23.438, 7.46], radius: 3.0}
      - {center: [28.697, 21.537, 21.519], radius: 3.0}
      - {center: [16.176, 30.327, 15.718], radius: 3.0}
      - {center: [27.423, 19.703, 9.792], radius: 3.0}
      - {center: [23.918, 27.105, 24.417], radius: 3.0}
      - {center: [18.092, 27.488, 8.509], radius: 3.0}
      - {center: [30.803, 19.911, 17.114], radius: 3.0}
      - {center: [18.269, 31.355, 20.364], radius: 3.0}
      - {center: [24.424, 22.596, 6.605], radius: 3.0}
      - {center: [28.47, 24.533, 23.597], radius: 3.0}
      - {center: [16.656, 31.103, 12.161], radius: 3.0}
      - {center: [30.546, 19.932, 11.745], radius: 3.0}
      - {center: [22.35, 30.406, 23.791], radius: 3.0}
      - {center: [20.897, 26.726, 6.181], radius: 3.0}
      - {center: [31.788, 22.141, 19.95], radius: 3.0}
      - {center: [17.564, 33.203, 17.173], radius: 3.0}
      - {center: [28.09, 21.995, 7.231], radius: 3.0}
      - {center: [27.294, 27.986, 24.589], radius: 3.0}
      - {center: [18.319, 30.958, 8.756], radius: 3.0}
      - {center: [32.843, 21.082, 14.549], radius: 3.0}
      - {center: [20.84, 33.244, 21.742], radius: 3.0}
      - {center: [24.437, 25.74, 5.134], radius: 3.0}
      - {center: [31.616, 25.168, 22.288], radius: 3.0}
      - {center: [17.856, 34.084, 13.452], radius: 3.0}
      - {center: [31.418, 22.046, 9.148], radius: 3.0}
      - {center: [25.63, 31.428, 24.181], radius: 3.0}
      - {center: [21.049, 30.179, 6.159], radius: 3.0}
      - {center: [34.03, 23.193, 17.542], radius: 3.0}
      - {center: [19.925, 35.278, 18.603], radius: 3.0}
      - {center: [28.194, 24.996, 5.528], radius: 3.0}
      - {center: [30.523, 28.634, 23.557], radius: 3.0}
      - {center: [19.309, 34.064, 9.889], radius: 3.0}
      - {center: [33.929, 23.005, 11.896], radius: 3.0}
      - {center: [24.028, 34.411, 22.37], radius: 3.0}
      - {center: [24.504, 29.179, 4.83], radius: 3.0}
      - {center: [34.07, 26.094, 20.04], radius: 3.0}
      - {center: [20.001, 36.351, 14.937], radius: 3.0}
      - {center: [31.615, 24.901, 7.207], radius: 3.0}
      - {center: [28.942, 32.091, 23.429], radius: 3.0}
      - {center: [21.829, 33.41, 7.132], radius: 3.0}
      - {center: [35.329, 24.927, 14.836], radius: 3.0}
      - {center: [23.021, 36.588, 19.464], radius: 3.0}
      - {center: [28.179, 28.422, 4.951], radius: 3.0}
      - {center: [33.182, 29.437, 21.46], radius: 3.0}
      - {center: [21.25, 36.515, 11.432], radius: 3.0}
      - {center: [34.207, 25.728, 9.726], radius: 3.0}
      - {center: [27.428, 35.077, 21.876], radius: 3.0}
      - {center: [25.084, 32.535, 5.674], radius: 3.0}
      - {center: [35.556, 27.653, 17.257], radius: 3.0}
    oracle: {waypoints: [[31.184, 35.968, 12.6], [23.75, 41.75, 17.25], [20.75, 41.75, 17.25], [17.25, 40.25, 18.75], [16.25, 39.25, 19.75], [11.25, 33.75, 19.75], [11.427, 11.736, 19.673]], planned_length: 48.7759, driven_length: 47.9194, optimal_time: 15.9731, step_limit: 96, oracle_steps: 59, min_clearance: 2.5286, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.661, dispersion: 1.3875, characteristic_dimension: 9.6009, tortuosity: 1.5216, trap_depth: 14.1978, score: 0.4637}
  - name: bowl-hard-018
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [12.399, 34.428, 34.22], heading: -1.656, pitch: 0.0}
    target: {center: [19.333, 6.322, 44.156], radius: 2.0}
    obstacles:
      - {center: [17.108, 16.7, 39.611], radius: 3.0}
      - {center: [18.507, 18.328, 42.598], radius: 3.0}
      - {center: [13.863, 16.717, 40.641], radius: 3.0}
      - {center: [19.907, 17.696, 38.55], radius: 3.0}
      - {center: [15.89, 19.09, 44.653], radius: 3.0}
      - {center: [14.586, 16.282, 36.978], radius: 3.0}
      - {center: [21.39, 19.855, 41.697], radius: 3.0}
      - {center: [11.927, 18.186, 42.939], radius: 3.0}
      - {center: [18.844, 17.435, 35.343], radius: 3.0}
      - {center: [18.509, 21.182, 45.535], radius: 3.0}
      - {center: [11.206, 16.913, 37.913], radius: 3.0}
      - {center: [22.643, 20.083, 38.259], radius: 3.0}
      - {center: [12.853, 20.539, 45.738], radius: 3.0}
      - {center: [15.343, 17.126, 33.703], radius: 3.0}
      - {center: [21.833, 22.521, 43.796], radius: 3.0}
      - {center: [9.17, 18.638, 41.006], radius: 3.0}
      - {center: [21.324, 19.504, 34.331], radius: 3.0}
      - {center: [16.103, 22.96, 47.111], radius: 3.0}
      - {center: [11.081, 17.52, 34.585], radius: 3.0}
      - {center: [23.926, 22.784, 39.869], radius: 3.0}
      - {center: [9.67, 21.208, 44.718], radius: 3.0}
      - {center: [17.581, 18.789, 31.714], radius: 3.0}
      - {center: [20.305, 24.723, 45.958], radius: 3.0}
      - {center: [7.89, 19.007, 37.809], radius: 3.0}
      - {center: [23.495, 22.122, 35.09], radius: 3.0}
      - {center: [12.766, 24.017, 47.296], radius: 3.0}
      - {center: [12.609, 18.663, 31.618], radius: 3.0}
      - {center: [23.669, 25.384, 42.271], radius: 3.0}
      - {center: [7.172, 21.511, 42.185], radius: 3.0}
      - {center: [20.291, 21.09, 31.196], radius: 3.0}
      - {center: [17.415, 26.338, 47.407], radius: 3.0}
      - {center: [8.169, 19.629, 34.24], radius: 3.0}
      - {center: [24.677, 24.938, 37.095], radius: 3.0}
      - {center: [9.372, 24.534, 45.99], radius: 3.0}
      - {center: [15.189, 20.417, 29.646], radius: 3.0}
      - {center: [21.9, 27.606, 44.655], radius: 3.0}
      - {center: [5.891, 21.777, 38.698], radius: 3.0}
      - {center: [22.677, 23.819, 32.117], radius: 3.0}
      - {center: [13.808, 27.349, 47.651], radius: 3.0}
      - {center: [9.841, 20.728, 31.047], radius: 3.0}
      - {center: [24.49, 27.639, 39.733], radius: 3.0}
      - {center: [6.643, 24.748, 43.366], radius: 3.0}
      - {center: [18.136, 22.737, 29.016], radius: 3.0}
      - {center: [18.922, 29.283, 46.344], radius: 3.0}
      - {center: [6.052, 22.295, 34.916], radius: 3.0}
      - {center: [24.109, 26.714, 34.173], radius: 3.0}
      - {center: [10.188, 27.862, 46.492], radius: 3.0}
      - {center: [12.48, 22.407, 28.82], radius: 3.0}
      - {center: [22.868, 29.97, 42.324], radius: 3.0}
      - {center: [5.095, 24.937, 39.849], radius: 3.0}
      - {center: [20.748, 25.462, 29.77], radius: 3.0}
      - {center: [15.266, 30.377, 46.855], radius: 3.0}
      - {center: [7.563, 23.28, 31.513], radius: 3.0}
      - {center: [24.2, 29.492, 36.836], radius: 3.0}
      - {center: [7.227, 28.081, 44.045], radius: 3.0}
      - {center: [15.475, 24.64, 27.914], radius: 3.0}
      - {center: [20.056, 31.763, 44.227], radius: 3.0}
      - {center: [4.973, 25.376, 36.041], radius: 3.0}
      - {center: [22.416, 28.352, 31.647], radius: 3.0}
      - {center: [11.596, 30.975, 45.975], radius: 3.0}
      - {center: [10.039, 24.842, 29.071], radius: 3.0}
      - {center: [22.859, 31.902, 39.454], radius: 3.0}
      - {center: [5.446, 28.275, 40.703], radius: 3.0}
      - {center: [18.137, 27.281, 28.395], radius: 3.0}
      - {center: [16.56, 32.971, 44.948], radius: 3.0}
      - {center: [6.211, 26.285, 32.615], radius: 3.0}
      - {center: [22.73, 31.125, 34.137], radius: 3.0}
      - {center: [8.594, 31.278, 43.791], radius: 3.0}
      - {center: [12.871, 26.967, 27.971], radius: 3.0}
      - {center: [20.31, 33.764, 41.366], radius: 3.0}
      - {center: [5.122, 28.727, 37.073], radius: 3.0}
      - {center: [19.822, 30.086, 30.019], radius: 3.0}
    oracle: {waypoints: [[12.399, 34.428, 34.22], [6.75, 30.25, 28.75], [5.25, 28.75, 27.25], [4.75, 23.75, 26.75], [4.75, 20.75, 26.75], [6.25, 16.75, 29.25], [8.25, 12.75, 33.25], [19.333, 6.322, 44.156]], planned_length: 47.3273, driven_length: 47.461, optimal_time: 15.8203, step_limit: 95, oracle_steps: 57, min_clearance: 2.6139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5206, average_visibility: 6.5023, dispersion: 2.2234, characteristic_dimension: 7.892, tortuosity: 1.5463, trap_depth: 13.9519, score: 0.512}
  - name: bowl-hard-019
    dim: 3
    family: bowl
    tier: hard
    step_limit: 98
    start: {position: [18.008, 37.293, 28.697], heading: -0.88, pitch: 0.0}
    target: {center: [44.828, 16.801, 16.812], radius: 2.0}
    obstacles:
      - {center: [33.874, 24.581, 18.382], radius: 3.0}
      - {center: [35.165, 24.636, 21.827], radius: 3.0}
      - {center: [31.615, 22.079, 18.853], radius: 3.0}
      - {center: [35.258, 27.413, 18.505], radius: 3.0}
      - {center: [33.373, 22.345, 23.614], radius: 3.0}
      - {center: [31.196, 24.345, 15.884], radius: 3.0}
      - {center: [36.403, 27.729, 22.424], radius: 3.0}
      - {center: [30.092, 20.456, 21.35], radius: 3.0}
      - {center: [33.478, 28.459, 15.819], radius: 3.0}
      - {center: [34.708, 24.588, 25.896], radius: 3.0}
      - {center: [28.49, 22.165, 16.67], radius: 3.0}
      - {center: [36.15, 30.56, 20.108], radius: 3.0}
      - {center: [30.579, 20.75, 25.08], radius: 3.0}
      - {center: [30.292, 27.139, 14.044], radius: 3.0}
      - {center: [36.115, 28.313, 25.784], radius: 3.0}
      - {center: [27.022, 20.177, 19.923], radius: 3.0}
      - {center: [34.085, 31.684, 16.648], radius: 3.0}
      - {center: [32.415, 23.274, 28.006], radius: 3.0}
      - {center: [26.981, 24.331, 14.549], radius: 3.0}
      - {center: [36.353, 31.941, 23.203], radius: 3.0}
      - {center: [27.363, 19.822, 24.439], radius: 3.0}
      - {center: [30.586, 30.546, 13.849], radius: 3.0}
      - {center: [34.505, 27.428, 28.696], radius: 3.0}
      - {center: [24.755, 21.447, 17.634], radius: 3.0}
      - {center: [34.756, 34.03, 19.135], radius: 3.0}
      - {center: [29.28, 21.789, 28.509], radius: 3.0}
      - {center: [26.645, 27.578, 13.211], radius: 3.0}
      - {center: [35.638, 31.9, 26.68], radius: 3.0}
      - {center: [24.375, 19.954, 22.487], radius: 3.0}
      - {center: [31.425, 33.758, 15.222], radius: 3.0}
      - {center: [31.867, 25.805, 30.558], radius: 3.0}
      - {center: [23.482, 23.999, 15.381], radius: 3.0}
      - {center: [34.953, 35.191, 22.594], radius: 3.0}
      - {center: [25.877, 20.812, 27.534], radius: 3.0}
      - {center: [27.172, 31.23, 13.121], radius: 3.0}
      - {center: [33.901, 30.756, 29.749], radius: 3.0}
      - {center: [22.062, 21.33, 19.913], radius: 3.0}
      - {center: [32.266, 36.201, 17.925], radius: 3.0}
      - {center: [28.558, 24.101, 31.049], radius: 3.0}
      - {center: [23.208, 27.434, 13.857], radius: 3.0}
      - {center: [34.322, 35.114, 26.32], radius: 3.0}
      - {center: [22.719, 20.808, 25.434], radius: 3.0}
      - {center: [28.154, 34.656, 14.446], radius: 3.0}
      - {center: [31.24, 28.98, 31.823], radius: 3.0}
      - {center: [20.677, 23.874, 17.421], radius: 3.0}
      - {center: [32.639, 37.528, 21.497], radius: 3.0}
      - {center: [25.025, 22.903, 30.159], radius: 3.0}
      - {center: [23.736, 31.224, 13.533], radius: 3.0}
      - {center: [32.715, 34.002, 29.631], radius: 3.0}
      - {center: [20.222, 22.0, 22.761], radius: 3.0}
      - {center: [29.122, 37.328, 17.043], radius: 3.0}
      - {center: [27.939, 27.141, 32.565], radius: 3.0}
      - {center: [20.262, 27.268, 15.65], radius: 3.0}
      - {center: [32.199, 37.646, 25.32], radius: 3.0}
      - {center: [21.738, 22.664, 28.173], radius: 3.0}
      - {center: [24.708, 34.788, 14.598], radius: 3.0}
      - {center: [30.198, 32.269, 31.957], radius: 3.0}
      - {center: [18.642, 24.345, 20.17], radius: 3.0}
      - {center: [29.626, 38.893, 20.5], radius: 3.0}
      - {center: [24.415, 25.805, 31.936], radius: 3.0}
      - {center: [20.646, 31.017, 15.072], radius: 3.0}
      - {center: [30.786, 36.73, 28.729], radius: 3.0}
      - {center: [19.11, 23.62, 25.612], radius: 3.0}
      - {center: [25.668, 37.596, 16.94], radius: 3.0}
      - {center: [27.039, 30.471, 32.946], radius: 3.0}
      - {center: [18.039, 27.547, 18.306], radius: 3.0}
      - {center: [29.311, 39.239, 24.21], radius: 3.0}
      - {center: [21.142, 25.438, 30.198], radius: 3.0}
      - {center: [21.478, 34.533, 15.904], radius: 3.0}
      - {center: [28.449, 35.187, 31.133], radius: 3.0}
      - {center: [17.421, 25.752, 23.144], radius: 3.0}
      - {center: [26.144, 39.267, 20.153], radius: 3.0}
    oracle: {waypoints: [[18.008, 37.293, 28.697], [25.75, 37.25, 35.75], [27.75, 37.25, 36.25], [30.75, 37.25, 36.25], [36.25, 34.75, 34.25], [40.75, 30.25, 30.25], [44.828, 16.801, 16.812]], planned_length: 48.8597, driven_length: 48.6932, optimal_time: 16.2311, step_limit: 98, oracle_steps: 59, min_clearance: 2.6603, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5059, average_visibility: 6.6675, dispersion: 1.4822, characteristic_dimension: 9.5175, tortuosity: 1.3654, trap_depth: 13.1049, score: 0.4542}
  - name: bowl-hard-020
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [33.776, 35.192, 39.27], heading: -0.774, pitch: 0.0}
    target: {center: [44.73, 5.999, 32.231], radius: 2.0}
    obstacles:
      - {center: [39.744, 16.498, 33.038], radius: 3.0}
      - {center: [43.012, 18.089, 32.471], radius: 3.0}
      - {center: [40.017, 16.241, 36.421], radius: 3.0}
      - {center: [39.366, 17.735, 30.161], radius: 3.0}
      - {center: [44.445, 18.573, 35.532], radius: 3.0}
      - {center: [36.601, 16.017, 34.871], radius: 3.0}
      - {center: [42.824, 19.854, 29.589], radius: 3.0}
      - {center: [41.859, 17.468, 38.93], radius: 3.0}
      - {center: [35.998, 17.539, 30.459], radius: 3.0}
      - {center: [45.949, 20.805, 33.346], radius: 3.0}
      - {center: [36.768, 16.367, 38.412], radius: 3.0}
      - {center: [39.763, 20.32, 27.625], radius: 3.0}
      - {center: [44.857, 19.756, 38.837], radius: 3.0}
      - {center: [33.604, 17.055, 33.473], radius: 3.0}
      - {center: [45.039, 22.451, 29.835], radius: 3.0}
      - {center: [39.368, 17.807, 41.215], radius: 3.0}
      - {center: [35.625, 19.82, 27.987], radius: 3.0}
      - {center: [46.989, 22.339, 36.175], radius: 3.0}
      - {center: [33.514, 17.108, 37.842], radius: 3.0}
      - {center: [41.691, 23.031, 26.948], radius: 3.0}
      - {center: [43.164, 20.242, 41.756], radius: 3.0}
      - {center: [32.215, 18.958, 30.987], radius: 3.0}
      - {center: [46.859, 24.443, 31.974], radius: 3.0}
      - {center: [35.976, 18.224, 41.777], radius: 3.0}
      - {center: [36.922, 22.55, 26.253], radius: 3.0}
      - {center: [46.446, 23.148, 39.543], radius: 3.0}
      - {center: [30.999, 18.485, 35.787], radius: 3.0}
      - {center: [44.042, 25.5, 27.937], radius: 3.0}
      - {center: [40.143, 20.477, 43.645], radius: 3.0}
      - {center: [32.381, 21.465, 28.419], radius: 3.0}
      - {center: [47.663, 25.784, 35.232], radius: 3.0}
      - {center: [32.579, 19.019, 40.761], radius: 3.0}
      - {center: [39.216, 25.352, 25.771], radius: 3.0}
      - {center: [44.425, 23.479, 42.591], radius: 3.0}
      - {center: [29.705, 20.501, 32.98], radius: 3.0}
      - {center: [46.026, 27.485, 30.361], radius: 3.0}
      - {center: [36.465, 20.804, 44.135], radius: 3.0}
      - {center: [33.888, 24.313, 26.52], radius: 3.0}
      - {center: [47.115, 26.526, 38.871], radius: 3.0}
      - {center: [29.874, 20.371, 38.513], radius: 3.0}
      - {center: [41.816, 27.916, 26.752], radius: 3.0}
      - {center: [41.261, 23.614, 44.676], radius: 3.0}
      - {center: [29.817, 23.048, 30.158], radius: 3.0}
      - {center: [47.045, 28.872, 33.763], radius: 3.0}
      - {center: [32.832, 21.496, 43.178], radius: 3.0}
      - {center: [36.289, 27.209, 25.813], radius: 3.0}
      - {center: [45.186, 26.832, 42.171], radius: 3.0}
      - {center: [28.344, 22.328, 35.584], radius: 3.0}
      - {center: [44.037, 30.011, 29.088], radius: 3.0}
      - {center: [37.492, 23.847, 45.413], radius: 3.0}
      - {center: [31.211, 25.916, 28.002], radius: 3.0}
      - {center: [46.749, 29.681, 37.516], radius: 3.0}
      - {center: [29.884, 22.733, 41.031], radius: 3.0}
      - {center: [38.977, 29.869, 26.536], radius: 3.0}
      - {center: [42.142, 26.947, 44.522], radius: 3.0}
      - {center: [28.195, 24.805, 32.648], radius: 3.0}
      - {center: [45.304, 31.516, 32.386], radius: 3.0}
      - {center: [33.768, 24.442, 44.719], radius: 3.0}
      - {center: [33.492, 28.832, 27.026], radius: 3.0}
      - {center: [45.082, 30.056, 40.933], radius: 3.0}
      - {center: [28.104, 24.572, 38.205], radius: 3.0}
      - {center: [41.29, 32.061, 28.611], radius: 3.0}
      - {center: [38.491, 27.161, 45.524], radius: 3.0}
      - {center: [29.333, 27.604, 30.376], radius: 3.0}
      - {center: [45.252, 32.441, 36.038], radius: 3.0}
      - {center: [30.733, 25.584, 42.826], radius: 3.0}
      - {center: [36.062, 31.509, 27.493], radius: 3.0}
      - {center: [42.287, 30.241, 43.388], radius: 3.0}
      - {center: [27.727, 26.937, 35.375], radius: 3.0}
      - {center: [42.628, 33.653, 31.659], radius: 3.0}
      - {center: [34.895, 27.746, 45.068], radius: 3.0}
      - {center: [31.369, 30.448, 29.321], radius: 3.0}
    oracle: {waypoints: [[33.776, 35.192, 39.27], [27.75, 29.75, 45.25], [26.25, 28.25, 45.25], [25.75, 26.25, 45.25], [25.75, 23.75, 45.25], [26.75, 20.75, 45.25], [29.75, 17.25, 45.25], [31.25, 15.75, 45.25], [35.75, 11.25, 41.25], [44.73, 5.999, 32.231]], planned_length: 47.9449, driven_length: 47.3633, optimal_time: 15.7878, step_limit: 95, oracle_steps: 59, min_clearance: 2.3094, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.486, dispersion: 2.3212, characteristic_dimension: 8.0121, tortuosity: 1.4999, trap_depth: 13.4467, score: 0.5097}
  - name: bowl-hard-021
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [5.649, 22.593, 37.126], heading: 0.249, pitch: 0.0}
    target: {center: [39.406, 21.988, 25.28], radius: 2.0}
    obstacles:
      - {center: [27.954, 22.816, 29.776], radius: 3.0}
      - {center: [28.711, 20.678, 32.672], radius: 3.0}
      - {center: [26.762, 20.342, 27.765], radius: 3.0}
      - {center: [28.147, 24.934, 32.106], radius: 3.0}
      - {center: [27.713, 17.511, 31.878], radius: 3.0}
      - {center: [25.878, 23.903, 26.951], radius: 3.0}
      - {center: [28.616, 22.612, 35.447], radius: 3.0}
      - {center: [25.677, 17.185, 27.978], radius: 3.0}
      - {center: [26.436, 27.201, 30.26], radius: 3.0}
      - {center: [27.827, 17.698, 35.338], radius: 3.0}
      - {center: [24.117, 21.343, 25.208], radius: 3.0}
      - {center: [27.594, 26.133, 35.501], radius: 3.0}
      - {center: [25.572, 14.857, 30.945], radius: 3.0}
      - {center: [24.215, 26.94, 27.091], radius: 3.0}
      - {center: [27.733, 20.597, 38.068], radius: 3.0}
      - {center: [23.13, 17.415, 25.743], radius: 3.0}
      - {center: [25.684, 28.945, 33.062], radius: 3.0}
      - {center: [25.963, 14.879, 35.206], radius: 3.0}
      - {center: [22.168, 24.032, 24.551], radius: 3.0}
      - {center: [26.894, 24.943, 38.603], radius: 3.0}
      - {center: [23.04, 14.062, 28.806], radius: 3.0}
      - {center: [23.227, 29.468, 29.18], radius: 3.0}
      - {center: [26.241, 17.637, 39.002], radius: 3.0}
      - {center: [20.839, 19.465, 24.146], radius: 3.0}
      - {center: [25.124, 28.931, 36.501], radius: 3.0}
      - {center: [23.58, 12.913, 33.549], radius: 3.0}
      - {center: [20.797, 27.135, 25.521], radius: 3.0}
      - {center: [25.841, 22.335, 40.768], radius: 3.0}
      - {center: [20.476, 14.958, 26.487], radius: 3.0}
      - {center: [22.628, 30.864, 32.436], radius: 3.0}
      - {center: [24.205, 14.716, 38.384], radius: 3.0}
      - {center: [18.978, 22.556, 23.718], radius: 3.0}
      - {center: [24.458, 27.334, 39.718], radius: 3.0}
      - {center: [20.936, 12.283, 31.08], radius: 3.0}
      - {center: [19.919, 29.801, 27.917], radius: 3.0}
      - {center: [24.31, 19.064, 41.607], radius: 3.0}
      - {center: [18.138, 17.272, 24.741], radius: 3.0}
      - {center: [22.162, 30.798, 36.146], radius: 3.0}
      - {center: [21.747, 12.575, 36.522], radius: 3.0}
      - {center: [17.616, 25.93, 24.697], radius: 3.0}
      - {center: [23.465, 24.542, 42.066], radius: 3.0}
      - {center: [18.284, 13.157, 28.514], radius: 3.0}
      - {center: [19.376, 31.405, 31.321], radius: 3.0}
      - {center: [22.285, 15.884, 41.035], radius: 3.0}
      - {center: [16.205, 20.505, 24.101], radius: 3.0}
      - {center: [21.583, 29.267, 39.607], radius: 3.0}
      - {center: [19.055, 11.709, 33.931], radius: 3.0}
      - {center: [16.715, 28.856, 27.014], radius: 3.0}
      - {center: [22.014, 21.147, 43.138], radius: 3.0}
      - {center: [15.858, 15.38, 26.52], radius: 3.0}
      - {center: [18.954, 31.595, 35.143], radius: 3.0}
      - {center: [19.855, 13.476, 39.268], radius: 3.0}
      - {center: [14.758, 23.997, 24.832], radius: 3.0}
      - {center: [20.681, 26.578, 42.21], radius: 3.0}
      - {center: [16.36, 12.318, 31.254], radius: 3.0}
      - {center: [16.142, 30.734, 30.319], radius: 3.0}
      - {center: [20.076, 17.847, 42.82], radius: 3.0}
      - {center: [13.832, 18.509, 25.62], radius: 3.0}
      - {center: [18.419, 30.333, 38.718], radius: 3.0}
      - {center: [17.194, 12.334, 36.775], radius: 3.0}
      - {center: [13.771, 27.046, 26.897], radius: 3.0}
      - {center: [19.323, 23.285, 43.541], radius: 3.0}
      - {center: [13.889, 14.275, 29.146], radius: 3.0}
      - {center: [15.691, 31.196, 34.044], radius: 3.0}
      - {center: [17.731, 15.319, 41.3], radius: 3.0}
      - {center: [12.295, 21.9, 26.101], radius: 3.0}
      - {center: [17.559, 27.901, 41.426], radius: 3.0}
      - {center: [14.529, 12.683, 34.197], radius: 3.0}
      - {center: [13.115, 29.03, 29.961], radius: 3.0}
      - {center: [17.47, 20.095, 43.457], radius: 3.0}
      - {center: [11.828, 17.151, 28.161], radius: 3.0}
      - {center: [15.12, 30.172, 37.505], radius: 3.0}
    oracle: {waypoints: [[5.649, 22.593, 37.126], [9.25, 32.75, 31.75], [10.75, 34.25, 30.25], [13.75, 34.75, 27.25], [15.75, 34.75, 26.25], [20.75, 34.75, 25.25], [25.75, 32.75, 25.25], [39.406, 21.988, 25.28]], planned_length: 49.0203, driven_length: 48.4219, optimal_time: 16.1406, step_limit: 97, oracle_steps: 55, min_clearance: 2.3974, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5116, average_visibility: 6.663, dispersion: 1.3434, characteristic_dimension: 9.5435, tortuosity: 1.37, trap_depth: 12.7617, score: 0.4512}
  - name: bowl-hard-022
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [29.088, 15.504, 21.706], heading: 2.048, pitch: 0.0}
    target: {center: [10.317, 43.103, 17.421], radius: 2.0}
    obstacles:
      - {center: [17.468, 32.344, 21.998], radius: 3.0}
      - {center: [18.382, 32.159, 18.439], radius: 3.0}
      - {center: [14.925, 30.086, 21.866], radius: 3.0}
      - {center: [20.377, 33.564, 22.017], radius: 3.0}
      - {center: [16.37, 29.806, 17.001], radius: 3.0}
      - {center: [16.452, 30.881, 25.207], radius: 3.0}
      - {center: [21.633, 33.055, 18.152], radius: 3.0}
      - {center: [13.74, 27.697, 19.846], radius: 3.0}
      - {center: [20.652, 32.997, 25.345], radius: 3.0}
      - {center: [19.165, 30.122, 14.975], radius: 3.0}
      - {center: [14.248, 28.086, 25.041], radius: 3.0}
      - {center: [23.865, 33.742, 20.978], radius: 3.0}
      - {center: [14.872, 26.661, 16.4], radius: 3.0}
      - {center: [18.689, 30.781, 27.852], radius: 3.0}
      - {center: [22.894, 31.455, 15.403], radius: 3.0}
      - {center: [12.875, 25.448, 22.241], radius: 3.0}
      - {center: [24.022, 33.223, 25.127], radius: 3.0}
      - {center: [18.126, 27.18, 13.67], radius: 3.0}
      - {center: [15.758, 27.544, 28.023], radius: 3.0}
      - {center: [25.89, 32.697, 18.462], radius: 3.0}
      - {center: [13.531, 23.965, 17.998], radius: 3.0}
      - {center: [21.987, 31.125, 28.709], radius: 3.0}
      - {center: [22.507, 28.82, 13.219], radius: 3.0}
      - {center: [13.407, 24.277, 25.457], radius: 3.0}
      - {center: [26.899, 32.848, 23.197], radius: 3.0}
      - {center: [16.496, 24.104, 14.086], radius: 3.0}
      - {center: [18.596, 27.765, 30.106], radius: 3.0}
      - {center: [26.529, 30.659, 15.627], radius: 3.0}
      - {center: [12.961, 21.999, 20.924], radius: 3.0}
      - {center: [25.483, 31.347, 27.912], radius: 3.0}
      - {center: [21.082, 25.66, 12.199], radius: 3.0}
      - {center: [15.285, 24.003, 28.555], radius: 3.0}
      - {center: [28.788, 31.652, 20.308], radius: 3.0}
      - {center: [15.018, 21.37, 16.042], radius: 3.0}
      - {center: [22.176, 28.282, 30.838], radius: 3.0}
      - {center: [25.912, 27.845, 13.292], radius: 3.0}
      - {center: [13.53, 20.899, 24.436], radius: 3.0}
      - {center: [28.517, 31.043, 25.747], radius: 3.0}
      - {center: [19.22, 22.43, 12.64], radius: 3.0}
      - {center: [18.273, 24.355, 30.824], radius: 3.0}
      - {center: [29.454, 29.592, 17.209], radius: 3.0}
      - {center: [14.268, 19.308, 19.135], radius: 3.0}
      - {center: [25.884, 28.654, 30.079], radius: 3.0}
      - {center: [24.382, 24.58, 12.055], radius: 3.0}
      - {center: [15.339, 20.618, 27.79], radius: 3.0}
      - {center: [30.608, 29.963, 22.727], radius: 3.0}
      - {center: [17.535, 19.543, 14.518], radius: 3.0}
      - {center: [21.937, 24.966, 31.797], radius: 3.0}
      - {center: [28.932, 26.802, 14.616], radius: 3.0}
      - {center: [14.619, 18.078, 22.764], radius: 3.0}
      - {center: [29.129, 28.508, 28.013], radius: 3.0}
      - {center: [22.443, 21.258, 12.238], radius: 3.0}
      - {center: [18.22, 20.939, 30.325], radius: 3.0}
      - {center: [31.502, 28.04, 19.514], radius: 3.0}
      - {center: [16.568, 17.317, 17.504], radius: 3.0}
      - {center: [25.721, 25.431, 31.305], radius: 3.0}
      - {center: [27.511, 23.569, 13.108], radius: 3.0}
      - {center: [16.196, 17.657, 26.234], radius: 3.0}
      - {center: [31.439, 27.595, 25.1], radius: 3.0}
      - {center: [20.679, 18.276, 13.848], radius: 3.0}
      - {center: [21.776, 21.519, 31.569], radius: 3.0}
      - {center: [31.21, 25.389, 16.804], radius: 3.0}
      - {center: [16.702, 15.923, 21.028], radius: 3.0}
      - {center: [29.044, 25.379, 29.503], radius: 3.0}
      - {center: [25.678, 20.278, 13.025], radius: 3.0}
      - {center: [18.853, 17.843, 28.88], radius: 3.0}
      - {center: [32.541, 25.83, 21.993], radius: 3.0}
      - {center: [19.644, 15.963, 16.578], radius: 3.0}
      - {center: [25.451, 21.949, 31.329], radius: 3.0}
      - {center: [30.007, 22.29, 15.201], radius: 3.0}
      - {center: [18.087, 15.354, 24.382], radius: 3.0}
      - {center: [31.402, 24.538, 26.842], radius: 3.0}
    oracle: {waypoints: [[29.088, 15.504, 21.706], [36.25, 22.75, 17.75], [36.75, 24.75, 17.25], [36.75, 29.25, 17.25], [34.75, 32.25, 17.25], [23.75, 43.25, 17.25], [10.317, 43.103, 17.421]], planned_length: 50.1474, driven_length: 49.331, optimal_time: 16.4437, step_limit: 99, oracle_steps: 57, min_clearance: 2.4169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5231, average_visibility: 6.7015, dispersion: 1.4884, characteristic_dimension: 9.5735, tortuosity: 1.4902, trap_depth: 13.5357, score: 0.4623}
  - name: bowl-hard-023
    dim: 3
    family: bowl
    tier: hard
    step_limit: 98
    start: {position: [8.266, 10.872, 26.04], heading: 1.999, pitch: 0.0}
    target: {center: [7.236, 44.959, 14.764], radius: 2.0}
    obstacles:
      - {center: [7.116, 31.075, 18.766], radius: 3.0}
      - {center: [3.813, 31.287, 20.372], radius: 3.0}
      - {center: [8.954, 31.622, 21.58], radius: 3.0}
      - {center: [5.274, 29.656, 16.636], radius: 3.0}
      - {center: [4.342, 31.75, 23.713], radius: 3.0}
      - {center: [10.633, 30.034, 18.616], radius: 3.0}
      - {center: [1.63, 29.504, 18.499], radius: 3.0}
      - {center: [8.587, 31.613, 24.905], radius: 3.0}
      - {center: [7.967, 28.17, 15.216], radius: 3.0}
      - {center: [1.15, 30.441, 23.366], radius: 3.0}
      - {center: [12.407, 30.012, 21.705], radius: 3.0}
      - {center: [2.552, 27.472, 15.59], radius: 3.0}
      - {center: [5.487, 31.114, 26.997], radius: 3.0}
      - {center: [11.616, 27.57, 16.386], radius: 3.0}
      - {center: [11.576, 30.211, 25.7], radius: 3.0}
      - {center: [5.956, 25.871, 13.759], radius: 3.0}
      - {center: [1.433, 29.786, 26.671], radius: 3.0}
      - {center: [14.164, 27.723, 19.934], radius: 3.0}
      - {center: [8.205, 30.016, 28.738], radius: 3.0}
      - {center: [10.479, 25.093, 14.311], radius: 3.0}
      - {center: [14.205, 28.198, 24.684], radius: 3.0}
      - {center: [2.985, 24.053, 13.843], radius: 3.0}
      - {center: [3.449, 29.004, 29.43], radius: 3.0}
      - {center: [14.292, 25.167, 17.506], radius: 3.0}
      - {center: [11.392, 28.417, 28.923], radius: 3.0}
      - {center: [7.936, 22.861, 13.105], radius: 3.0}
      - {center: [15.79, 25.766, 22.498], radius: 3.0}
      - {center: [6.538, 27.883, 31.071], radius: 3.0}
      - {center: [12.859, 22.622, 15.25], radius: 3.0}
      - {center: [14.222, 26.336, 27.683], radius: 3.0}
      - {center: [4.673, 21.035, 13.193], radius: 3.0}
      - {center: [1.297, 26.371, 30.296], radius: 3.0}
      - {center: [15.954, 23.127, 19.813], radius: 3.0}
      - {center: [9.981, 26.313, 31.316], radius: 3.0}
      - {center: [10.195, 20.313, 13.823], radius: 3.0}
      - {center: [16.051, 23.88, 25.399], radius: 3.0}
      - {center: [1.425, 19.678, 14.696], radius: 3.0}
      - {center: [4.473, 25.334, 32.178], radius: 3.0}
      - {center: [14.647, 20.509, 17.327], radius: 3.0}
      - {center: [13.053, 24.281, 30.204], radius: 3.0}
      - {center: [6.859, 18.4, 13.654], radius: 3.0}
      - {center: [16.493, 21.226, 22.644], radius: 3.0}
      - {center: [7.987, 23.853, 32.692], radius: 3.0}
      - {center: [12.133, 18.125, 15.66], radius: 3.0}
      - {center: [15.136, 21.879, 28.061], radius: 3.0}
      - {center: [3.536, 16.951, 14.886], radius: 3.0}
      - {center: [2.616, 22.419, 32.163], radius: 3.0}
      - {center: [15.47, 18.592, 20.085], radius: 3.0}
      - {center: [11.133, 21.913, 31.847], radius: 3.0}
      - {center: [8.943, 16.137, 15.252], radius: 3.0}
      - {center: [15.823, 19.277, 25.442], radius: 3.0}
      - {center: [0.921, 15.933, 17.358], radius: 3.0}
      - {center: [5.983, 21.009, 32.903], radius: 3.0}
      - {center: [13.226, 16.197, 18.359], radius: 3.0}
      - {center: [13.263, 19.595, 29.955], radius: 3.0}
      - {center: [5.78, 14.626, 16.28], radius: 3.0}
    oracle: {waypoints: [[8.266, 10.872, 26.04], [16.75, 12.75, 21.25], [18.25, 13.75, 19.75], [19.75, 15.25, 18.25], [19.75, 19.25, 15.25], [19.75, 21.75, 15.25], [19.25, 26.75, 14.75], [7.236, 44.959, 14.764]], planned_length: 49.2304, driven_length: 48.9301, optimal_time: 16.31, step_limit: 98, oracle_steps: 58, min_clearance: 2.4958, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.6861, dispersion: 1.2593, characteristic_dimension: 9.5119, tortuosity: 1.3706, trap_depth: 13.7044, score: 0.4497}
  - name: bowl-hard-024
    dim: 3
    family: bowl
    tier: hard
    step_limit: 94
    start: {position: [42.752, 21.624, 34.126], heading: 2.57, pitch: 0.0}
    target: {center: [9.895, 31.937, 28.835], radius: 2.0}
    obstacles:
      - {center: [20.527, 28.036, 32.252], radius: 3.0}
      - {center: [21.01, 27.068, 28.736], radius: 3.0}
      - {center: [19.803, 24.921, 33.418], radius: 3.0}
      - {center: [22.144, 30.498, 31.123], radius: 3.0}
      - {center: [20.637, 23.679, 28.56], radius: 3.0}
      - {center: [20.896, 27.55, 35.871], radius: 3.0}
      - {center: [23.06, 29.346, 27.302], radius: 3.0}
      - {center: [20.056, 21.722, 32.471], radius: 3.0}
      - {center: [23.033, 31.42, 34.259], radius: 3.0}
      - {center: [22.488, 24.637, 25.791], radius: 3.0}
      - {center: [20.757, 24.186, 37.036], radius: 3.0}
      - {center: [24.731, 32.071, 29.098], radius: 3.0}
      - {center: [21.226, 20.252, 29.2], radius: 3.0}
      - {center: [23.016, 29.604, 37.687], radius: 3.0}
      - {center: [24.738, 27.763, 24.774], radius: 3.0}
      - {center: [20.927, 20.412, 35.482], radius: 3.0}
      - {center: [25.581, 33.269, 33.016], radius: 3.0}
      - {center: [23.255, 21.349, 25.596], radius: 3.0}
      - {center: [22.588, 25.643, 39.483], radius: 3.0}
      - {center: [26.717, 31.399, 26.428], radius: 3.0}
      - {center: [21.899, 18.058, 31.72], radius: 3.0}
      - {center: [25.545, 31.9, 37.431], radius: 3.0}
      - {center: [25.758, 24.731, 23.501], radius: 3.0}
      - {center: [22.367, 20.96, 38.583], radius: 3.0}
      - {center: [27.914, 33.771, 30.478], radius: 3.0}
      - {center: [23.801, 18.279, 27.198], radius: 3.0}
      - {center: [24.943, 28.053, 40.527], radius: 3.0}
      - {center: [28.144, 29.123, 24.108], radius: 3.0}
      - {center: [22.893, 17.314, 35.068], radius: 3.0}
      - {center: [28.138, 33.6, 35.616], radius: 3.0}
      - {center: [26.373, 21.177, 23.734], radius: 3.0}
      - {center: [24.347, 22.859, 40.967], radius: 3.0}
      - {center: [29.843, 32.776, 27.538], radius: 3.0}
      - {center: [24.422, 16.115, 30.1], radius: 3.0}
      - {center: [27.584, 30.582, 40.03], radius: 3.0}
      - {center: [29.071, 25.777, 22.805], radius: 3.0}
      - {center: [24.351, 18.045, 38.416], radius: 3.0}
      - {center: [30.532, 34.153, 32.798], radius: 3.0}
      - {center: [26.826, 17.877, 25.466], radius: 3.0}
      - {center: [26.764, 25.515, 42.106], radius: 3.0}
      - {center: [31.278, 30.4, 24.972], radius: 3.0}
      - {center: [25.346, 15.264, 33.678], radius: 3.0}
      - {center: [30.263, 32.522, 38.153], radius: 3.0}
      - {center: [29.641, 22.009, 22.895], radius: 3.0}
      - {center: [26.305, 19.996, 41.058], radius: 3.0}
      - {center: [32.54, 33.304, 29.651], radius: 3.0}
      - {center: [27.362, 15.458, 28.392], radius: 3.0}
      - {center: [29.441, 28.25, 41.786], radius: 3.0}
      - {center: [32.24, 27.028, 23.397], radius: 3.0}
      - {center: [26.717, 15.824, 37.229], radius: 3.0}
      - {center: [32.743, 33.344, 35.326], radius: 3.0}
      - {center: [30.06, 18.503, 24.432], radius: 3.0}
      - {center: [28.683, 22.669, 42.482], radius: 3.0}
      - {center: [34.066, 31.111, 26.879], radius: 3.0}
      - {center: [28.199, 14.329, 31.974], radius: 3.0}
      - {center: [32.153, 30.399, 40.111], radius: 3.0}
      - {center: [32.851, 23.242, 23.196], radius: 3.0}
      - {center: [28.579, 17.588, 40.079], radius: 3.0}
      - {center: [34.84, 32.777, 32.173], radius: 3.0}
      - {center: [30.563, 15.872, 27.156], radius: 3.0}
      - {center: [31.319, 25.423, 42.452], radius: 3.0}
      - {center: [35.119, 27.923, 25.094], radius: 3.0}
      - {center: [29.482, 14.611, 35.531], radius: 3.0}
      - {center: [34.667, 31.429, 37.482], radius: 3.0}
      - {center: [33.311, 19.718, 24.448], radius: 3.0}
      - {center: [30.867, 20.081, 41.705], radius: 3.0}
      - {center: [36.45, 30.853, 29.4], radius: 3.0}
      - {center: [31.369, 14.546, 30.542], radius: 3.0}
      - {center: [33.989, 27.58, 41.05], radius: 3.0}
      - {center: [35.818, 24.319, 24.71], radius: 3.0}
      - {center: [31.265, 16.118, 38.366], radius: 3.0}
      - {center: [36.786, 31.035, 34.532], radius: 3.0}
    oracle: {waypoints: [[42.752, 21.624, 34.126], [40.75, 30.25, 25.75], [37.75, 33.25, 22.75], [35.25, 34.75, 22.75], [30.25, 35.75, 22.75], [25.75, 35.75, 22.75], [9.895, 31.937, 28.835]], planned_length: 47.3051, driven_length: 46.7839, optimal_time: 15.5946, step_limit: 94, oracle_steps: 56, min_clearance: 2.4956, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.6406, dispersion: 1.4485, characteristic_dimension: 9.5566, tortuosity: 1.3577, trap_depth: 13.5244, score: 0.4529}
  - name: bowl-hard-025
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [39.436, 36.576, 6.038], heading: -2.704, pitch: 0.0}
    target: {center: [5.54, 27.932, 10.016], radius: 2.0}
    obstacles:
      - {center: [19.003, 32.208, 7.065], radius: 3.0}
      - {center: [19.821, 31.464, 10.574], radius: 3.0}
      - {center: [18.624, 35.569, 7.457], radius: 3.0}
      - {center: [20.348, 29.366, 6.823], radius: 3.0}
      - {center: [19.907, 34.44, 12.245], radius: 3.0}
      - {center: [19.213, 34.217, 4.001], radius: 3.0}
      - {center: [21.638, 28.609, 10.635], radius: 3.0}
      - {center: [19.352, 37.975, 9.665], radius: 3.0}
      - {center: [20.917, 29.857, 3.519], radius: 3.0}
      - {center: [21.781, 32.186, 14.096], radius: 3.0}
      - {center: [19.446, 37.745, 4.437], radius: 3.0}
      - {center: [22.825, 26.828, 7.658], radius: 3.0}
      - {center: [20.9, 37.724, 13.096], radius: 3.0}
      - {center: [20.931, 33.001, 1.247], radius: 3.0}
      - {center: [23.658, 28.744, 13.394], radius: 3.0}
      - {center: [20.204, 40.402, 7.446], radius: 3.0}
      - {center: [23.271, 27.426, 3.542], radius: 3.0}
      - {center: [22.983, 34.96, 15.612], radius: 3.0}
      - {center: [20.918, 37.368, 1.411], radius: 3.0}
      - {center: [25.04, 26.059, 10.114], radius: 3.0}
      - {center: [21.701, 40.739, 11.721], radius: 3.0}
      - {center: [23.147, 30.612, 0.194], radius: 3.0}
      - {center: [25.143, 30.787, 15.734], radius: 3.0}
      - {center: [21.369, 41.161, 4.274], radius: 3.0}
      - {center: [25.668, 25.637, 5.329], radius: 3.0}
      - {center: [23.828, 38.358, 15.453], radius: 3.0}
      - {center: [26.89, 26.927, 13.016], radius: 3.0}
      - {center: [22.58, 42.8, 8.94], radius: 3.0}
      - {center: [25.6, 28.055, 0.787], radius: 3.0}
      - {center: [26.203, 34.001, 17.0], radius: 3.0}
      - {center: [22.934, 40.349, 1.097], radius: 3.0}
      - {center: [27.885, 25.042, 8.172], radius: 3.0}
      - {center: [24.551, 41.52, 13.73], radius: 3.0}
      - {center: [28.325, 29.244, 15.529], radius: 3.0}
      - {center: [23.724, 43.504, 5.467], radius: 3.0}
      - {center: [28.068, 26.091, 2.796], radius: 3.0}
      - {center: [26.979, 37.671, 16.836], radius: 3.0}
      - {center: [29.771, 25.888, 11.337], radius: 3.0}
      - {center: [25.36, 43.786, 10.799], radius: 3.0}
      - {center: [29.378, 32.59, 17.022], radius: 3.0}
      - {center: [25.242, 42.763, 2.04], radius: 3.0}
      - {center: [30.357, 25.265, 5.752], radius: 3.0}
      - {center: [27.65, 41.079, 15.211], radius: 3.0}
      - {center: [31.261, 28.105, 14.101], radius: 3.0}
      - {center: [26.429, 44.74, 7.228], radius: 3.0}
      - {center: [30.209, 27.735, 0.641], radius: 3.0}
      - {center: [30.16, 36.359, 17.125], radius: 3.0}
      - {center: [32.322, 25.848, 9.011], radius: 3.0}
      - {center: [28.409, 43.602, 12.407], radius: 3.0}
      - {center: [32.375, 31.333, 15.857], radius: 3.0}
      - {center: [27.867, 44.266, 3.705], radius: 3.0}
      - {center: [32.549, 26.648, 3.469], radius: 3.0}
      - {center: [30.838, 39.87, 15.776], radius: 3.0}
      - {center: [33.891, 27.8, 11.872], radius: 3.0}
      - {center: [29.426, 44.815, 8.961], radius: 3.0}
      - {center: [33.217, 34.988, 16.217], radius: 3.0}
      - {center: [29.706, 42.56, 0.912], radius: 3.0}
      - {center: [34.562, 26.982, 6.602], radius: 3.0}
      - {center: [31.605, 42.483, 13.236], radius: 3.0}
      - {center: [35.077, 30.777, 13.703], radius: 3.0}
      - {center: [30.822, 44.571, 5.573], radius: 3.0}
      - {center: [34.56, 29.072, 1.899], radius: 3.0}
    oracle: {waypoints: [[39.436, 36.576, 6.038], [39.25, 26.75, 9.75], [38.25, 24.25, 10.25], [35.75, 21.75, 11.25], [33.25, 20.75, 11.25], [29.25, 20.25, 11.25], [22.75, 20.75, 10.75], [5.54, 27.932, 10.016]], planned_length: 48.8432, driven_length: 48.1647, optimal_time: 16.0549, step_limit: 97, oracle_steps: 53, min_clearance: 2.5831, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.6546, dispersion: 1.2081, characteristic_dimension: 9.5515, tortuosity: 1.3873, trap_depth: 13.6239, score: 0.45}
  - name: bowl-hard-026
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [38.428, 13.493, 15.792], heading: 2.633, pitch: 0.0}
    target: {center: [16.426, 38.489, 24.483], radius: 2.0}
    obstacles:
      - {center: [25.71, 30.623, 23.315], radius: 3.0}
      - {center: [25.311, 31.238, 19.71], radius: 3.0}
      - {center: [23.504, 28.038, 23.515], radius: 3.0}
      - {center: [28.31, 32.281, 22.654], radius: 3.0}
      - {center: [23.144, 28.886, 18.517], radius: 3.0}
      - {center: [26.039, 28.455, 26.258], radius: 3.0}
      - {center: [28.15, 32.695, 18.583], radius: 3.0}
      - {center: [21.903, 25.892, 21.509], radius: 3.0}
      - {center: [29.801, 31.174, 25.488], radius: 3.0}
      - {center: [24.995, 30.02, 15.813], radius: 3.0}
      - {center: [24.186, 25.412, 26.194], radius: 3.0}
      - {center: [31.168, 33.217, 20.599], radius: 3.0}
      - {center: [21.825, 25.699, 17.743], radius: 3.0}
      - {center: [29.069, 28.248, 27.927], radius: 3.0}
      - {center: [28.493, 31.849, 15.285], radius: 3.0}
      - {center: [22.156, 23.135, 23.478], radius: 3.0}
      - {center: [32.837, 31.988, 24.233], radius: 3.0}
      - {center: [23.834, 27.233, 14.29], radius: 3.0}
      - {center: [26.701, 24.595, 28.31], radius: 3.0}
      - {center: [32.254, 32.993, 17.389], radius: 3.0}
      - {center: [21.393, 22.574, 19.035], radius: 3.0}
      - {center: [32.411, 28.97, 27.709], radius: 3.0}
      - {center: [27.599, 29.627, 12.812], radius: 3.0}
      - {center: [23.901, 21.505, 25.986], radius: 3.0}
      - {center: [34.861, 32.448, 21.435], radius: 3.0}
      - {center: [22.748, 23.907, 14.507], radius: 3.0}
      - {center: [30.061, 24.9, 29.34], radius: 3.0}
      - {center: [32.026, 31.636, 14.117], radius: 3.0}
      - {center: [22.083, 20.044, 21.459], radius: 3.0}
      - {center: [35.359, 29.905, 25.881], radius: 3.0}
      - {center: [26.2, 26.513, 11.626], radius: 3.0}
      - {center: [26.775, 20.987, 28.149], radius: 3.0}
      - {center: [35.701, 32.124, 17.894], radius: 3.0}
      - {center: [22.319, 20.658, 16.165], radius: 3.0}
      - {center: [33.604, 25.858, 28.953], radius: 3.0}
      - {center: [30.881, 29.23, 11.54], radius: 3.0}
      - {center: [23.962, 18.435, 24.243], radius: 3.0}
      - {center: [37.439, 30.502, 22.832], radius: 3.0}
      - {center: [24.921, 22.995, 11.908], radius: 3.0}
      - {center: [30.328, 21.41, 29.329], radius: 3.0}
      - {center: [35.408, 30.797, 14.366], radius: 3.0}
      - {center: [22.91, 17.975, 18.779], radius: 3.0}
      - {center: [36.749, 26.967, 27.125], radius: 3.0}
      - {center: [29.317, 26.036, 10.166], radius: 3.0}
      - {center: [26.863, 17.853, 26.661], radius: 3.0}
      - {center: [38.409, 30.348, 19.132], radius: 3.0}
      - {center: [24.286, 19.578, 13.527], radius: 3.0}
      - {center: [34.026, 22.43, 29.158], radius: 3.0}
      - {center: [34.256, 28.476, 11.526], radius: 3.0}
      - {center: [24.639, 16.183, 21.711], radius: 3.0}
      - {center: [39.046, 27.735, 24.133], radius: 3.0}
      - {center: [27.884, 22.462, 10.215], radius: 3.0}
      - {center: [30.415, 18.18, 28.113], radius: 3.0}
      - {center: [38.275, 29.213, 15.455], radius: 3.0}
      - {center: [24.652, 16.719, 16.076], radius: 3.0}
      - {center: [37.329, 23.594, 27.571], radius: 3.0}
      - {center: [32.694, 25.381, 9.875], radius: 3.0}
      - {center: [27.378, 15.406, 24.28], radius: 3.0}
      - {center: [40.243, 27.758, 20.497], radius: 3.0}
      - {center: [27.089, 18.988, 11.593], radius: 3.0}
      - {center: [34.112, 19.103, 28.219], radius: 3.0}
      - {center: [37.283, 27.085, 12.464], radius: 3.0}
      - {center: [26.158, 14.751, 18.947], radius: 3.0}
      - {center: [39.783, 24.418, 24.817], radius: 3.0}
      - {center: [31.262, 21.903, 9.653], radius: 3.0}
      - {center: [30.773, 15.544, 25.877], radius: 3.0}
      - {center: [40.325, 26.792, 16.885], radius: 3.0}
      - {center: [27.308, 16.081, 13.91], radius: 3.0}
      - {center: [37.405, 20.169, 26.89], radius: 3.0}
      - {center: [35.878, 24.173, 10.685], radius: 3.0}
      - {center: [28.69, 13.82, 21.438], radius: 3.0}
      - {center: [41.108, 24.473, 21.412], radius: 3.0}
    oracle: {waypoints: [[38.428, 13.493, 15.792], [29.25, 16.25, 7.25], [27.75, 17.25, 6.25], [26.25, 17.75, 6.25], [24.75, 19.25, 6.25], [21.25, 21.75, 7.75], [16.25, 27.75, 13.75], [16.426, 38.489, 24.483]], planned_length: 48.1896, driven_length: 48.4026, optimal_time: 16.1342, step_limit: 97, oracle_steps: 58, min_clearance: 2.8677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.673, dispersion: 1.4983, characteristic_dimension: 8.9628, tortuosity: 1.4002, trap_depth: 13.9461, score: 0.4659}
  - name: bowl-hard-027
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [13.773, 24.94, 21.123], heading: -0.452, pitch: 0.0}
    target: {center: [42.714, 22.558, 29.857], radius: 2.0}
    obstacles:
      - {center: [32.276, 23.622, 28.783], radius: 3.0}
      - {center: [32.455, 20.629, 26.651], radius: 3.0}
      - {center: [32.776, 25.898, 26.302], radius: 3.0}
      - {center: [30.893, 21.45, 30.605], radius: 3.0}
      - {center: [32.859, 21.702, 23.435], radius: 3.0}
      - {center: [31.243, 27.063, 29.529], radius: 3.0}
      - {center: [30.702, 18.164, 28.169], radius: 3.0}
      - {center: [32.707, 26.085, 22.963], radius: 3.0}
      - {center: [29.436, 23.87, 32.476], radius: 3.0}
      - {center: [31.552, 18.495, 23.275], radius: 3.0}
      - {center: [31.168, 29.323, 26.776], radius: 3.0}
      - {center: [28.724, 18.59, 31.226], radius: 3.0}
      - {center: [32.167, 23.372, 20.397], radius: 3.0}
      - {center: [28.82, 27.661, 31.934], radius: 3.0}
      - {center: [29.525, 16.088, 25.717], radius: 3.0}
      - {center: [31.295, 29.163, 22.696], radius: 3.0}
      - {center: [27.16, 21.643, 33.622], radius: 3.0}
      - {center: [30.84, 19.317, 20.073], radius: 3.0}
      - {center: [28.913, 30.76, 28.853], radius: 3.0}
      - {center: [27.268, 16.014, 29.56], radius: 3.0}
      - {center: [31.042, 26.337, 19.148], radius: 3.0}
      - {center: [26.379, 26.194, 33.837], radius: 3.0}
      - {center: [28.763, 15.783, 22.372], radius: 3.0}
      - {center: [29.304, 31.585, 24.167], radius: 3.0}
      - {center: [25.337, 18.723, 33.081], radius: 3.0}
      - {center: [30.011, 21.76, 17.699], radius: 3.0}
      - {center: [26.401, 30.482, 31.314], radius: 3.0}
      - {center: [26.3, 14.413, 26.544], radius: 3.0}
      - {center: [29.444, 29.51, 19.519], radius: 3.0}
      - {center: [24.165, 23.484, 34.647], radius: 3.0}
      - {center: [28.122, 17.118, 19.077], radius: 3.0}
      - {center: [26.914, 32.784, 26.628], radius: 3.0}
      - {center: [23.989, 16.021, 31.025], radius: 3.0}
      - {center: [28.866, 25.075, 16.61], radius: 3.0}
      - {center: [23.894, 28.692, 33.347], radius: 3.0}
      - {center: [25.636, 14.206, 22.902], radius: 3.0}
      - {center: [27.39, 32.092, 21.245], radius: 3.0}
      - {center: [22.333, 20.277, 34.054], radius: 3.0}
      - {center: [27.361, 19.776, 16.536], radius: 3.0}
      - {center: [24.323, 32.499, 29.349], radius: 3.0}
      - {center: [23.059, 14.225, 27.831], radius: 3.0}
      - {center: [27.296, 28.509, 16.963], radius: 3.0}
      - {center: [21.608, 25.826, 34.356], radius: 3.0}
      - {center: [25.065, 15.49, 19.358], radius: 3.0}
      - {center: [24.977, 33.516, 23.843], radius: 3.0}
      - {center: [20.945, 17.319, 32.06], radius: 3.0}
      - {center: [26.294, 23.217, 15.223], radius: 3.0}
      - {center: [21.747, 30.795, 31.631], radius: 3.0}
      - {center: [22.41, 13.77, 24.069], radius: 3.0}
      - {center: [25.289, 31.353, 18.603], radius: 3.0}
      - {center: [19.693, 22.504, 34.007], radius: 3.0}
      - {center: [24.373, 18.045, 16.562], radius: 3.0}
      - {center: [22.372, 33.494, 26.68], radius: 3.0}
      - {center: [19.964, 15.254, 28.962], radius: 3.0}
      - {center: [24.81, 26.765, 15.322], radius: 3.0}
      - {center: [19.39, 28.037, 32.903], radius: 3.0}
      - {center: [21.852, 14.785, 20.408], radius: 3.0}
      - {center: [22.927, 33.05, 21.103], radius: 3.0}
      - {center: [18.218, 19.429, 32.269], radius: 3.0}
      - {center: [23.377, 21.379, 14.983], radius: 3.0}
      - {center: [19.783, 32.059, 29.082], radius: 3.0}
      - {center: [19.264, 14.526, 25.296], radius: 3.0}
      - {center: [22.889, 29.726, 16.709], radius: 3.0}
      - {center: [17.406, 24.82, 32.815], radius: 3.0}
      - {center: [21.174, 17.076, 17.495], radius: 3.0}
      - {center: [20.374, 33.292, 23.844], radius: 3.0}
      - {center: [17.153, 17.255, 29.418], radius: 3.0}
      - {center: [21.959, 24.819, 14.833], radius: 3.0}
      - {center: [17.416, 29.557, 30.456], radius: 3.0}
      - {center: [18.655, 15.294, 21.738], radius: 3.0}
      - {center: [20.608, 31.511, 18.967], radius: 3.0}
      - {center: [15.872, 21.868, 31.306], radius: 3.0}
    oracle: {waypoints: [[13.773, 24.94, 21.123], [16.75, 29.75, 15.25], [18.75, 31.75, 13.25], [20.75, 33.75, 13.25], [23.75, 34.25, 13.25], [27.75, 34.25, 14.25], [32.25, 34.25, 17.75], [35.25, 32.25, 20.25], [42.75, 24.75, 27.75], [42.714, 22.558, 29.857]], planned_length: 47.7306, driven_length: 48.084, optimal_time: 16.028, step_limit: 97, oracle_steps: 62, min_clearance: 2.3952, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.6125, dispersion: 1.5278, characteristic_dimension: 9.5855, tortuosity: 1.574, trap_depth: 13.3514, score: 0.4715}
  - name: bowl-hard-028
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [42.478, 18.956, 42.058], heading: 2.315, pitch: 0.0}
    target: {center: [11.522, 34.347, 32.995], radius: 2.0}
    obstacles:
      - {center: [23.089, 28.211, 37.978], radius: 3.0}
      - {center: [23.334, 26.354, 34.812], radius: 3.0}
      - {center: [21.768, 25.67, 39.819], radius: 3.0}
      - {center: [25.155, 29.963, 36.363], radius: 3.0}
      - {center: [22.288, 23.163, 35.428], radius: 3.0}
      - {center: [23.39, 28.542, 41.621], radius: 3.0}
      - {center: [25.785, 27.774, 32.96], radius: 3.0}
      - {center: [21.367, 22.353, 39.666], radius: 3.0}
      - {center: [26.242, 31.416, 39.224], radius: 3.0}
      - {center: [24.266, 23.047, 32.584], radius: 3.0}
      - {center: [22.592, 25.649, 43.542], radius: 3.0}
      - {center: [27.985, 30.466, 34.124], radius: 3.0}
      - {center: [22.186, 19.942, 36.882], radius: 3.0}
      - {center: [25.896, 30.513, 42.98], radius: 3.0}
      - {center: [27.086, 25.334, 30.944], radius: 3.0}
      - {center: [21.988, 21.656, 42.931], radius: 3.0}
      - {center: [29.096, 32.374, 37.677], radius: 3.0}
      - {center: [24.357, 19.724, 33.202], radius: 3.0}
      - {center: [24.702, 27.26, 45.644], radius: 3.0}
      - {center: [29.77, 28.797, 31.766], radius: 3.0}
      - {center: [22.431, 18.326, 39.873], radius: 3.0}
      - {center: [28.831, 32.137, 42.287], radius: 3.0}
      - {center: [27.466, 21.945, 30.464], radius: 3.0}
      - {center: [23.539, 22.636, 45.869], radius: 3.0}
      - {center: [31.458, 31.786, 35.184], radius: 3.0}
      - {center: [24.293, 17.081, 35.504], radius: 3.0}
      - {center: [27.503, 29.338, 46.178], radius: 3.0}
      - {center: [30.688, 25.797, 30.107], radius: 3.0}
      - {center: [23.29, 18.224, 43.338], radius: 3.0}
      - {center: [31.693, 32.808, 40.222], radius: 3.0}
      - {center: [27.359, 18.502, 31.554], radius: 3.0}
      - {center: [25.883, 24.622, 47.81], radius: 3.0}
      - {center: [33.118, 29.758, 32.639], radius: 3.0}
      - {center: [24.497, 15.595, 38.856], radius: 3.0}
      - {center: [30.592, 31.104, 45.2], radius: 3.0}
      - {center: [30.914, 22.122, 29.669], radius: 3.0}
      - {center: [24.898, 19.434, 46.472], radius: 3.0}
      - {center: [34.122, 32.189, 37.447], radius: 3.0}
      - {center: [27.159, 15.689, 34.033], radius: 3.0}
      - {center: [28.794, 26.944, 48.382], radius: 3.0}
      - {center: [34.023, 26.602, 30.764], radius: 3.0}
      - {center: [25.268, 15.46, 42.567], radius: 3.0}
      - {center: [33.585, 31.972, 43.021], radius: 3.0}
      - {center: [30.719, 18.448, 30.668], radius: 3.0}
      - {center: [27.229, 21.536, 48.65], radius: 3.0}
      - {center: [35.888, 30.234, 34.669], radius: 3.0}
      - {center: [27.23, 13.984, 37.466], radius: 3.0}
      - {center: [31.961, 28.941, 47.527], radius: 3.0}
      - {center: [34.275, 22.829, 30.069], radius: 3.0}
      - {center: [26.759, 16.572, 45.934], radius: 3.0}
      - {center: [36.152, 31.589, 40.177], radius: 3.0}
      - {center: [30.443, 15.4, 33.005], radius: 3.0}
      - {center: [30.108, 23.951, 49.492], radius: 3.0}
      - {center: [36.916, 27.186, 32.554], radius: 3.0}
      - {center: [27.859, 13.602, 41.243], radius: 3.0}
      - {center: [35.031, 30.05, 45.497], radius: 3.0}
      - {center: [34.114, 19.061, 30.792], radius: 3.0}
      - {center: [28.965, 18.565, 48.356], radius: 3.0}
      - {center: [38.061, 29.884, 37.331], radius: 3.0}
      - {center: [30.436, 13.451, 36.292], radius: 3.0}
      - {center: [33.242, 26.044, 48.914], radius: 3.0}
      - {center: [37.292, 23.52, 31.616], radius: 3.0}
      - {center: [29.208, 14.469, 44.679], radius: 3.0}
      - {center: [37.675, 29.907, 42.798], radius: 3.0}
      - {center: [33.871, 15.92, 32.859], radius: 3.0}
      - {center: [31.722, 20.875, 49.434], radius: 3.0}
      - {center: [39.225, 27.074, 35.155], radius: 3.0}
      - {center: [30.994, 12.842, 39.923], radius: 3.0}
      - {center: [36.275, 27.233, 47.145], radius: 3.0}
      - {center: [37.251, 19.864, 32.121], radius: 3.0}
      - {center: [31.285, 16.229, 47.144], radius: 3.0}
      - {center: [39.642, 28.409, 40.108], radius: 3.0}
    oracle: {waypoints: [[42.478, 18.956, 42.058], [44.75, 26.25, 34.75], [44.75, 27.75, 33.25], [43.25, 29.25, 31.75], [38.25, 34.25, 31.25], [31.75, 35.75, 31.25], [11.522, 34.347, 32.995]], planned_length: 49.4027, driven_length: 49.0075, optimal_time: 16.3358, step_limit: 99, oracle_steps: 59, min_clearance: 2.3665, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5194, average_visibility: 6.6617, dispersion: 1.5343, characteristic_dimension: 7.9057, tortuosity: 1.3823, trap_depth: 14.0268, score: 0.4809}
  - name: bowl-hard-029
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [19.712, 40.741, 40.294], heading: -1.462, pitch: 0.0}
    target: {center: [15.748, 5.717, 38.377], radius: 2.0}
    obstacles:
      - {center: [17.966, 19.413, 38.295], radius: 3.0}
      - {center: [21.013, 19.166, 40.342], radius: 3.0}
      - {center: [15.806, 19.936, 40.873], radius: 3.0}
      - {center: [20.224, 19.905, 36.148], radius: 3.0}
      - {center: [20.1, 19.721, 43.584], radius: 3.0}
      - {center: [14.723, 20.879, 37.4], radius: 3.0}
      - {center: [23.646, 20.024, 38.396], radius: 3.0}
      - {center: [15.855, 20.803, 44.103], radius: 3.0}
      - {center: [17.985, 21.323, 34.039], radius: 3.0}
      - {center: [23.492, 20.4, 43.358], radius: 3.0}
      - {center: [12.699, 22.009, 40.106], radius: 3.0}
      - {center: [23.378, 21.292, 34.966], radius: 3.0}
      - {center: [18.784, 21.396, 46.406], radius: 3.0}
      - {center: [14.409, 22.753, 34.501], radius: 3.0}
      - {center: [26.056, 21.319, 40.451], radius: 3.0}
      - {center: [13.104, 22.795, 44.094], radius: 3.0}
      - {center: [20.502, 22.812, 32.335], radius: 3.0}
      - {center: [23.023, 21.971, 46.316], radius: 3.0}
      - {center: [11.554, 23.957, 37.584], radius: 3.0}
      - {center: [26.277, 22.577, 36.18], radius: 3.0}
      - {center: [16.157, 23.317, 47.417], radius: 3.0}
      - {center: [16.159, 24.369, 32.041], radius: 3.0}
      - {center: [26.712, 22.757, 43.511], radius: 3.0}
      - {center: [10.984, 24.816, 42.245], radius: 3.0}
      - {center: [23.73, 24.125, 32.362], radius: 3.0}
      - {center: [20.93, 23.769, 48.478], radius: 3.0}
      - {center: [12.113, 25.737, 34.59], radius: 3.0}
      - {center: [28.221, 23.891, 38.843], radius: 3.0}
      - {center: [13.303, 25.357, 46.746], radius: 3.0}
      - {center: [19.162, 25.784, 30.667], radius: 3.0}
      - {center: [25.734, 24.379, 46.588], radius: 3.0}
      - {center: [10.071, 26.76, 39.313], radius: 3.0}
      - {center: [26.759, 25.373, 33.978], radius: 3.0}
      - {center: [17.952, 25.739, 49.335], radius: 3.0}
      - {center: [14.183, 27.326, 31.98], radius: 3.0}
      - {center: [28.784, 25.323, 42.217], radius: 3.0}
      - {center: [11.02, 27.411, 44.638], radius: 3.0}
      - {center: [22.676, 27.062, 30.737], radius: 3.0}
      - {center: [23.428, 26.191, 48.932], radius: 3.0}
      - {center: [10.634, 28.555, 36.049], radius: 3.0}
      - {center: [28.899, 26.655, 36.818], radius: 3.0}
      - {center: [14.838, 27.806, 48.694], radius: 3.0}
      - {center: [17.339, 28.735, 30.393], radius: 3.0}
      - {center: [27.859, 26.924, 45.551], radius: 3.0}
      - {center: [9.882, 29.387, 41.573], radius: 3.0}
      - {center: [25.96, 28.286, 32.277], radius: 3.0}
      - {center: [12.616, 30.167, 33.182], radius: 3.0}
      - {center: [29.711, 28.052, 40.307], radius: 3.0}
      - {center: [12.296, 29.884, 46.688], radius: 3.0}
      - {center: [20.964, 30.015, 30.203], radius: 3.0}
      - {center: [25.659, 28.71, 48.158], radius: 3.0}
      - {center: [10.181, 31.218, 38.198], radius: 3.0}
      - {center: [28.367, 29.544, 35.006], radius: 3.0}
      - {center: [17.102, 30.227, 49.658], radius: 3.0}
      - {center: [15.66, 31.604, 31.325], radius: 3.0}
      - {center: [29.056, 29.617, 43.752], radius: 3.0}
      - {center: [10.887, 31.885, 43.736], radius: 3.0}
      - {center: [24.362, 31.241, 31.472], radius: 3.0}
      - {center: [22.668, 30.654, 49.528], radius: 3.0}
      - {center: [11.894, 32.867, 35.218], radius: 3.0}
      - {center: [29.448, 30.917, 38.384], radius: 3.0}
      - {center: [14.447, 32.302, 47.92], radius: 3.0}
      - {center: [19.178, 32.911, 30.867], radius: 3.0}
      - {center: [27.119, 31.367, 46.469], radius: 3.0}
      - {center: [10.924, 33.739, 40.471], radius: 3.0}
      - {center: [26.874, 32.501, 33.939], radius: 3.0}
      - {center: [19.554, 32.692, 49.412], radius: 3.0}
      - {center: [14.681, 34.338, 33.266], radius: 3.0}
      - {center: [29.038, 32.461, 41.71], radius: 3.0}
      - {center: [12.953, 34.299, 45.224], radius: 3.0}
      - {center: [22.45, 34.163, 31.902], radius: 3.0}
    oracle: {waypoints: [[19.712, 40.741, 40.294], [9.25, 38.75, 38.25], [7.25, 36.75, 37.25], [4.75, 33.25, 37.25], [4.75, 25.25, 37.25], [7.25, 20.25, 38.25], [15.748, 5.717, 38.377]], planned_length: 48.6599, driven_length: 47.4933, optimal_time: 15.8311, step_limit: 95, oracle_steps: 54, min_clearance: 2.5807, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5132, average_visibility: 6.6091, dispersion: 1.6735, characteristic_dimension: 7.3349, tortuosity: 1.3785, trap_depth: 13.3937, score: 0.4935}
  - name: bowl-hard-030
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [40.632, 6.861, 36.943], heading: 3.021, pitch: 0.0}
    target: {center: [8.3, 11.349, 29.103], radius: 2.0}
    obstacles:
      - {center: [19.97, 10.672, 31.368], radius: 3.0}
      - {center: [20.966, 10.167, 27.862], radius: 3.0}
      - {center: [19.746, 7.376, 32.188], radius: 3.0}
      - {center: [21.188, 13.487, 30.633], radius: 3.0}
      - {center: [21.267, 6.802, 27.372], radius: 3.0}
      - {center: [20.075, 9.899, 34.954], radius: 3.0}
      - {center: [22.672, 12.913, 26.86], radius: 3.0}
      - {center: [20.696, 4.388, 31.021], radius: 3.0}
      - {center: [21.578, 14.235, 33.914], radius: 3.0}
      - {center: [23.159, 8.354, 24.917], radius: 3.0}
      - {center: [20.47, 6.466, 35.819], radius: 3.0}
      - {center: [23.61, 15.7, 29.049], radius: 3.0}
      - {center: [22.436, 3.492, 27.795], radius: 3.0}
      - {center: [21.577, 12.11, 37.159], radius: 3.0}
      - {center: [24.857, 11.923, 24.419], radius: 3.0}
      - {center: [21.508, 2.961, 33.994], radius: 3.0}
      - {center: [23.833, 16.631, 33.122], radius: 3.0}
      - {center: [24.556, 5.297, 24.546], radius: 3.0}
      - {center: [21.744, 7.977, 38.569], radius: 3.0}
      - {center: [25.936, 15.673, 26.576], radius: 3.0}
      - {center: [23.269, 1.214, 30.19], radius: 3.0}
      - {center: [23.634, 14.841, 37.379], radius: 3.0}
      - {center: [26.556, 9.27, 23.029], radius: 3.0}
      - {center: [22.51, 3.446, 37.274], radius: 3.0}
      - {center: [26.261, 17.802, 30.914], radius: 3.0}
      - {center: [25.521, 2.231, 25.946], radius: 3.0}
      - {center: [23.483, 10.656, 40.065], radius: 3.0}
      - {center: [27.988, 13.938, 24.257], radius: 3.0}
      - {center: [24.06, 0.329, 33.558], radius: 3.0}
      - {center: [26.017, 17.157, 36.014], radius: 3.0}
      - {center: [27.813, 5.882, 23.042], radius: 3.0}
      - {center: [23.851, 5.423, 40.012], radius: 3.0}
      - {center: [28.619, 17.475, 28.142], radius: 3.0}
      - {center: [25.627, 13.66, 40.078], radius: 3.0}
      - {center: [29.659, 10.965, 22.801], radius: 3.0}
      - {center: [25.021, 0.972, 37.098], radius: 3.0}
      - {center: [28.522, 18.416, 33.54], radius: 3.0}
      - {center: [28.72, 2.562, 24.541], radius: 3.0}
      - {center: [25.595, 8.345, 41.631], radius: 3.0}
      - {center: [30.722, 15.669, 25.572], radius: 3.0}
      - {center: [28.054, 16.232, 38.68], radius: 3.0}
      - {center: [30.928, 7.373, 22.65], radius: 3.0}
      - {center: [26.303, 2.968, 40.093], radius: 3.0}
      - {center: [30.949, 18.268, 30.583], radius: 3.0}
      - {center: [27.718, 11.538, 41.839], radius: 3.0}
      - {center: [32.458, 12.704, 23.849], radius: 3.0}
      - {center: [30.593, 17.771, 36.229], radius: 3.0}
      - {center: [31.859, 3.865, 23.935], radius: 3.0}
      - {center: [27.976, 5.872, 41.99], radius: 3.0}
      - {center: [33.125, 16.679, 27.834], radius: 3.0}
      - {center: [30.117, 14.301, 40.662], radius: 3.0}
      - {center: [33.799, 9.132, 23.412], radius: 3.0}
      - {center: [29.078, 1.124, 39.188], radius: 3.0}
      - {center: [33.053, 17.915, 33.3], radius: 3.0}
      - {center: [32.591, 1.108, 26.478], radius: 3.0}
      - {center: [30.028, 9.047, 42.483], radius: 3.0}
      - {center: [34.936, 13.931, 25.929], radius: 3.0}
      - {center: [32.63, 16.031, 38.428], radius: 3.0}
      - {center: [34.801, 5.642, 24.42], radius: 3.0}
      - {center: [30.68, 3.815, 41.259], radius: 3.0}
      - {center: [35.261, 16.605, 30.581], radius: 3.0}
      - {center: [32.359, 11.782, 41.572], radius: 3.0}
      - {center: [36.344, 10.572, 25.336], radius: 3.0}
      - {center: [32.149, 0.346, 37.677], radius: 3.0}
      - {center: [35.059, 16.327, 35.715], radius: 3.0}
    oracle: {waypoints: [[40.632, 6.861, 36.943], [37.25, 13.75, 43.75], [35.25, 15.25, 45.25], [31.25, 15.25, 46.25], [24.75, 15.25, 45.75], [22.25, 15.25, 44.25], [17.25, 15.25, 39.25], [8.3, 11.349, 29.103]], planned_length: 47.8838, driven_length: 47.7056, optimal_time: 15.9019, step_limit: 96, oracle_steps: 57, min_clearance: 2.6488, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.5085, dispersion: 1.8826, characteristic_dimension: 6.4921, tortuosity: 1.4264, trap_depth: 12.9163, score: 0.5175}
  - name: bowl-hard-031
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [43.109, 5.351, 35.115], heading: 1.765, pitch: 0.0}
    target: {center: [36.432, 34.432, 27.803], radius: 2.0}
    obstacles:
      - {center: [40.396, 22.67, 28.199], radius: 3.0}
      - {center: [37.381, 22.279, 30.27], radius: 3.0}
      - {center: [42.537, 23.364, 30.754], radius: 3.0}
      - {center: [38.484, 21.083, 26.257], radius: 3.0}
      - {center: [38.335, 22.656, 33.526], radius: 3.0}
      - {center: [43.964, 22.207, 27.476], radius: 3.0}
      - {center: [35.23, 20.266, 28.605], radius: 3.0}
      - {center: [42.684, 23.136, 34.088], radius: 3.0}
      - {center: [41.122, 20.113, 24.366], radius: 3.0}
      - {center: [35.36, 20.877, 33.544], radius: 3.0}
      - {center: [46.17, 22.316, 30.271], radius: 3.0}
      - {center: [35.992, 18.549, 25.457], radius: 3.0}
      - {center: [40.048, 22.051, 36.559], radius: 3.0}
      - {center: [44.954, 20.041, 24.958], radius: 3.0}
      - {center: [33.32, 18.655, 30.944], radius: 3.0}
      - {center: [45.936, 22.187, 34.347], radius: 3.0}
      - {center: [39.279, 17.598, 23.049], radius: 3.0}
      - {center: [36.235, 20.116, 36.721], radius: 3.0}
      - {center: [47.959, 20.423, 28.108], radius: 3.0}
      - {center: [33.642, 16.632, 26.984], radius: 3.0}
      - {center: [43.131, 21.314, 37.812], radius: 3.0}
      - {center: [43.899, 17.519, 22.895], radius: 3.0}
      - {center: [33.087, 17.668, 34.235], radius: 3.0}
      - {center: [48.65, 20.667, 32.825], radius: 3.0}
      - {center: [36.66, 15.33, 23.426], radius: 3.0}
      - {center: [38.741, 19.53, 39.101], radius: 3.0}
      - {center: [48.098, 18.04, 25.51], radius: 3.0}
      - {center: [32.162, 15.267, 29.907], radius: 3.0}
      - {center: [46.513, 20.233, 37.427], radius: 3.0}
      - {center: [41.564, 14.974, 21.906], radius: 3.0}
      - {center: [34.457, 17.048, 37.52], radius: 3.0}
      - {center: [34.163, 13.479, 25.345], radius: 3.0}
      - {center: [42.176, 18.834, 40.2], radius: 3.0}
      - {center: [46.735, 15.413, 23.306], radius: 3.0}
      - {center: [32.006, 14.375, 33.502], radius: 3.0}
      - {center: [49.4, 18.688, 35.651], radius: 3.0}
      - {center: [38.662, 12.653, 22.328], radius: 3.0}
      - {center: [37.163, 16.551, 40.075], radius: 3.0}
      - {center: [32.483, 12.112, 28.444], radius: 3.0}
      - {center: [45.811, 17.817, 39.84], radius: 3.0}
      - {center: [44.26, 12.784, 22.112], radius: 3.0}
      - {center: [33.312, 13.803, 37.038], radius: 3.0}
      - {center: [35.919, 10.728, 24.178], radius: 3.0}
      - {center: [40.707, 15.938, 41.406], radius: 3.0}
      - {center: [49.113, 13.511, 24.95], radius: 3.0}
      - {center: [32.077, 11.191, 32.154], radius: 3.0}
      - {center: [48.948, 16.354, 38.159], radius: 3.0}
      - {center: [41.26, 10.377, 22.283], radius: 3.0}
      - {center: [35.902, 13.344, 39.85], radius: 3.0}
      - {center: [33.982, 9.275, 27.171], radius: 3.0}
      - {center: [44.439, 15.01, 41.306], radius: 3.0}
      - {center: [46.76, 10.844, 23.492], radius: 3.0}
      - {center: [33.113, 10.585, 35.802], radius: 3.0}
      - {center: [38.418, 8.363, 23.87], radius: 3.0}
      - {center: [39.325, 12.771, 41.447], radius: 3.0}
      - {center: [33.316, 8.268, 30.777], radius: 3.0}
      - {center: [47.675, 13.635, 39.885], radius: 3.0}
      - {center: [43.878, 8.399, 23.402], radius: 3.0}
      - {center: [35.44, 10.094, 38.725], radius: 3.0}
      - {center: [36.39, 6.826, 26.61], radius: 3.0}
      - {center: [42.938, 11.877, 41.598], radius: 3.0}
      - {center: [48.525, 8.984, 25.864], radius: 3.0}
      - {center: [34.117, 7.581, 34.314], radius: 3.0}
      - {center: [49.814, 11.778, 37.548], radius: 3.0}
      - {center: [41.169, 6.357, 24.759], radius: 3.0}
    oracle: {waypoints: [[43.109, 5.351, 35.115], [36.75, 5.25, 41.75], [34.75, 7.25, 43.75], [32.75, 9.75, 43.75], [31.75, 13.75, 43.75], [31.75, 19.75, 41.75], [31.75, 23.75, 37.75], [36.432, 34.432, 27.803]], planned_length: 47.2897, driven_length: 47.1028, optimal_time: 15.7009, step_limit: 95, oracle_steps: 60, min_clearance: 2.6353, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5328, average_visibility: 6.5947, dispersion: 2.3281, characteristic_dimension: 8.7261, tortuosity: 1.5393, trap_depth: 13.645, score: 0.4985}
  - name: bowl-hard-032
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [36.075, 13.075, 22.743], heading: 2.288, pitch: 0.0}
    target: {center: [11.62, 39.366, 23.96], radius: 2.0}
    obstacles:
      - {center: [20.549, 29.492, 24.496], radius: 3.0}
      - {center: [23.284, 31.702, 25.578], radius: 3.0}
      - {center: [21.195, 29.678, 21.159], radius: 3.0}
      - {center: [20.813, 28.742, 27.548], radius: 3.0}
      - {center: [25.026, 32.597, 22.781], radius: 3.0}
      - {center: [19.107, 26.823, 22.431], radius: 3.0}
      - {center: [24.089, 30.879, 28.761], radius: 3.0}
      - {center: [23.642, 30.627, 19.085], radius: 3.0}
      - {center: [19.177, 25.821, 27.028], radius: 3.0}
      - {center: [27.157, 33.03, 25.482], radius: 3.0}
      - {center: [20.262, 26.63, 19.066], radius: 3.0}
      - {center: [22.667, 28.048, 30.606], radius: 3.0}
      - {center: [26.96, 32.255, 19.842], radius: 3.0}
      - {center: [18.332, 23.759, 23.853], radius: 3.0}
      - {center: [27.392, 31.653, 29.212], radius: 3.0}
      - {center: [23.304, 28.141, 16.795], radius: 3.0}
      - {center: [20.434, 24.579, 29.914], radius: 3.0}
      - {center: [29.575, 33.111, 23.119], radius: 3.0}
      - {center: [19.297, 23.43, 19.603], radius: 3.0}
      - {center: [25.736, 28.562, 31.965], radius: 3.0}
      - {center: [27.251, 30.379, 17.011], radius: 3.0}
      - {center: [18.797, 21.786, 26.614], radius: 3.0}
      - {center: [30.409, 32.254, 27.664], radius: 3.0}
      - {center: [22.244, 24.907, 16.15], radius: 3.0}
      - {center: [22.999, 24.578, 32.273], radius: 3.0}
      - {center: [30.765, 32.087, 19.985], radius: 3.0}
      - {center: [18.89, 20.673, 21.766], radius: 3.0}
      - {center: [29.153, 29.477, 31.672], radius: 3.0}
      - {center: [26.494, 27.488, 15.055], radius: 3.0}
      - {center: [20.472, 20.925, 29.673], radius: 3.0}
      - {center: [32.648, 32.19, 24.829], radius: 3.0}
      - {center: [21.162, 21.578, 17.125], radius: 3.0}
      - {center: [26.355, 25.366, 33.482], radius: 3.0}
      - {center: [30.802, 29.982, 16.976], radius: 3.0}
      - {center: [19.425, 18.75, 24.87], radius: 3.0}
      - {center: [32.301, 30.211, 29.855], radius: 3.0}
      - {center: [25.211, 24.045, 14.444], radius: 3.0}
      - {center: [23.199, 21.065, 32.229], radius: 3.0}
      - {center: [33.838, 31.177, 21.415], radius: 3.0}
      - {center: [20.605, 18.674, 19.461], radius: 3.0}
      - {center: [29.965, 26.459, 33.231], radius: 3.0}
      - {center: [29.936, 27.001, 14.798], radius: 3.0}
      - {center: [21.054, 17.835, 28.182], radius: 3.0}
      - {center: [34.709, 30.31, 26.901], radius: 3.0}
      - {center: [23.946, 20.55, 15.326], radius: 3.0}
      - {center: [26.635, 21.917, 33.684], radius: 3.0}
      - {center: [33.949, 29.154, 18.16], radius: 3.0}
      - {center: [20.954, 16.574, 22.657], radius: 3.0}
      - {center: [33.297, 27.358, 31.536], radius: 3.0}
      - {center: [28.585, 23.507, 13.921], radius: 3.0}
      - {center: [23.69, 17.879, 30.988], radius: 3.0}
      - {center: [36.097, 29.485, 23.405], radius: 3.0}
      - {center: [23.201, 17.478, 17.525], radius: 3.0}
      - {center: [30.312, 23.058, 33.712], radius: 3.0}
      - {center: [33.181, 26.274, 15.726], radius: 3.0}
      - {center: [22.38, 15.465, 26.051], radius: 3.0}
      - {center: [35.897, 27.63, 28.724], radius: 3.0}
      - {center: [27.252, 19.961, 14.521], radius: 3.0}
      - {center: [27.03, 18.629, 32.702], radius: 3.0}
      - {center: [36.413, 27.656, 20.065], radius: 3.0}
      - {center: [23.357, 15.204, 20.581], radius: 3.0}
      - {center: [33.712, 24.008, 32.298], radius: 3.0}
      - {center: [31.924, 22.88, 14.593], radius: 3.0}
      - {center: [24.814, 15.319, 28.939], radius: 3.0}
      - {center: [37.473, 26.974, 25.365], radius: 3.0}
      - {center: [26.442, 16.842, 16.446], radius: 3.0}
      - {center: [30.612, 19.67, 32.976], radius: 3.0}
      - {center: [35.84, 24.962, 17.559], radius: 3.0}
      - {center: [24.606, 13.937, 23.835], radius: 3.0}
      - {center: [36.364, 24.316, 29.75], radius: 3.0}
      - {center: [30.693, 19.441, 14.966], radius: 3.0}
      - {center: [27.963, 15.888, 30.702], radius: 3.0}
    oracle: {waypoints: [[36.075, 13.075, 22.743], [25.75, 8.25, 23.25], [23.25, 8.25, 23.25], [17.25, 12.25, 23.75], [11.75, 20.25, 23.75], [11.62, 39.366, 23.96]], planned_length: 49.9623, driven_length: 49.016, optimal_time: 16.3387, step_limit: 99, oracle_steps: 55, min_clearance: 2.4668, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.7172, dispersion: 1.0779, characteristic_dimension: 9.5618, tortuosity: 1.3907, trap_depth: 13.6743, score: 0.4462}
  - name: bowl-hard-033
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [14.988, 21.75, 16.846], heading: 0.822, pitch: 0.0}
    target: {center: [41.022, 44.619, 13.772], radius: 2.0}
    obstacles:
      - {center: [33.078, 34.552, 13.494], radius: 3.0}
      - {center: [31.017, 36.85, 15.495], radius: 3.0}
      - {center: [34.368, 32.803, 16.115], radius: 3.0}
      - {center: [31.042, 35.63, 11.34], radius: 3.0}
      - {center: [31.37, 35.937, 18.765], radius: 3.0}
      - {center: [34.485, 31.258, 12.691], radius: 3.0}
      - {center: [28.46, 37.915, 13.55], radius: 3.0}
      - {center: [33.798, 32.305, 19.373], radius: 3.0}
      - {center: [31.717, 33.004, 9.309], radius: 3.0}
      - {center: [28.397, 37.704, 18.524], radius: 3.0}
      - {center: [35.266, 29.156, 15.459], radius: 3.0}
      - {center: [27.755, 36.679, 10.171], radius: 3.0}
      - {center: [31.264, 33.912, 21.661], radius: 3.0}
      - {center: [33.415, 29.561, 9.865], radius: 3.0}
      - {center: [25.836, 38.645, 15.622], radius: 3.0}
      - {center: [34.5, 28.983, 19.467], radius: 3.0}
      - {center: [28.827, 33.533, 7.63], radius: 3.0}
      - {center: [27.735, 36.328, 21.541], radius: 3.0}
      - {center: [34.769, 26.859, 13.021], radius: 3.0}
      - {center: [24.763, 37.715, 11.396], radius: 3.0}
      - {center: [31.937, 30.759, 22.77], radius: 3.0}
      - {center: [30.995, 29.455, 7.443], radius: 3.0}
      - {center: [24.432, 38.126, 18.723], radius: 3.0}
      - {center: [34.686, 26.0, 17.716], radius: 3.0}
      - {center: [25.554, 34.728, 7.666], radius: 3.0}
      - {center: [28.113, 33.666, 23.79], radius: 3.0}
      - {center: [33.114, 25.813, 10.087], radius: 3.0}
      - {center: [22.481, 38.139, 14.081], radius: 3.0}
      - {center: [32.673, 27.311, 22.206], radius: 3.0}
      - {center: [27.799, 30.375, 6.085], radius: 3.0}
      - {center: [24.115, 36.374, 21.867], radius: 3.0}
      - {center: [34.013, 23.847, 14.867], radius: 3.0}
      - {center: [22.495, 35.893, 9.29], radius: 3.0}
      - {center: [29.011, 30.237, 24.753], radius: 3.0}
      - {center: [30.474, 25.937, 7.511], radius: 3.0}
      - {center: [21.154, 37.573, 17.497], radius: 3.0}
      - {center: [32.954, 24.186, 20.2], radius: 3.0}
      - {center: [24.338, 31.79, 6.159], radius: 3.0}
      - {center: [24.643, 33.565, 24.301], radius: 3.0}
      - {center: [32.342, 22.784, 11.662], radius: 3.0}
      - {center: [20.092, 36.478, 12.149], radius: 3.0}
      - {center: [29.921, 26.594, 24.223], radius: 3.0}
      - {center: [27.166, 26.957, 5.938], radius: 3.0}
      - {center: [20.815, 35.88, 20.896], radius: 3.0}
      - {center: [32.425, 21.853, 17.221], radius: 3.0}
      - {center: [21.106, 33.141, 7.704], radius: 3.0}
      - {center: [25.635, 30.062, 25.505], radius: 3.0}
      - {center: [29.747, 22.822, 8.831], radius: 3.0}
      - {center: [18.606, 36.108, 15.675], radius: 3.0}
      - {center: [30.38, 23.281, 22.321], radius: 3.0}
      - {center: [23.617, 28.436, 5.752], radius: 3.0}
      - {center: [21.286, 33.171, 23.592], radius: 3.0}
      - {center: [30.923, 20.582, 13.911], radius: 3.0}
      - {center: [18.52, 33.919, 10.447], radius: 3.0}
      - {center: [26.633, 26.355, 25.246], radius: 3.0}
      - {center: [26.499, 23.738, 6.991], radius: 3.0}
      - {center: [18.093, 34.628, 19.181], radius: 3.0}
      - {center: [30.037, 20.752, 19.459], radius: 3.0}
      - {center: [20.295, 29.853, 7.023], radius: 3.0}
      - {center: [22.219, 29.771, 25.065], radius: 3.0}
      - {center: [28.501, 20.408, 10.971], radius: 3.0}
      - {center: [16.849, 33.745, 13.858], radius: 3.0}
      - {center: [27.182, 22.976, 23.614], radius: 3.0}
      - {center: [23.007, 25.116, 6.539], radius: 3.0}
      - {center: [18.395, 32.126, 21.982], radius: 3.0}
      - {center: [28.715, 19.292, 16.263], radius: 3.0}
      - {center: [17.625, 30.691, 9.504], radius: 3.0}
      - {center: [23.157, 26.167, 25.058], radius: 3.0}
      - {center: [25.418, 21.123, 9.04], radius: 3.0}
      - {center: [16.167, 32.441, 17.243], radius: 3.0}
      - {center: [26.908, 20.402, 21.009], radius: 3.0}
      - {center: [19.757, 26.421, 7.58], radius: 3.0}
    oracle: {waypoints: [[14.988, 21.75, 16.846], [11.25, 31.25, 14.75], [11.25, 35.25, 14.75], [13.25, 38.25, 13.75], [20.25, 44.75, 13.75], [41.022, 44.619, 13.772]], planned_length: 48.4885, driven_length: 47.8226, optimal_time: 15.9409, step_limit: 96, oracle_steps: 54, min_clearance: 2.651, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.6234, dispersion: 1.7983, characteristic_dimension: 8.8794, tortuosity: 1.3938, trap_depth: 13.4044, score: 0.474}
  - name: bowl-hard-034
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [34.521, 15.87, 21.187], heading: 2.831, pitch: 0.0}
    target: {center: [5.525, 21.661, 31.434], radius: 2.0}
    obstacles:
      - {center: [16.962, 17.863, 29.236], radius: 3.0}
      - {center: [17.872, 21.426, 29.163], radius: 3.0}
      - {center: [16.189, 17.589, 25.932], radius: 3.0}
      - {center: [18.634, 18.154, 31.895], radius: 3.0}
      - {center: [17.61, 22.469, 25.923], radius: 3.0}
      - {center: [16.924, 14.456, 27.873], radius: 3.0}
      - {center: [20.015, 22.005, 31.718], radius: 3.0}
      - {center: [16.633, 19.254, 23.065], radius: 3.0}
      - {center: [19.131, 14.805, 32.013], radius: 3.0}
      - {center: [19.743, 24.681, 27.528], radius: 3.0}
      - {center: [16.738, 14.176, 24.326], radius: 3.0}
      - {center: [21.396, 19.411, 33.91], radius: 3.0}
      - {center: [18.21, 22.624, 22.442], radius: 3.0}
      - {center: [18.766, 11.954, 29.409], radius: 3.0}
      - {center: [22.013, 24.628, 30.8], radius: 3.0}
      - {center: [17.185, 16.576, 21.05], radius: 3.0}
      - {center: [21.757, 15.248, 34.102], radius: 3.0}
      - {center: [20.612, 25.583, 24.387], radius: 3.0}
      - {center: [18.236, 11.247, 25.129], radius: 3.0}
      - {center: [23.694, 21.911, 33.91], radius: 3.0}
      - {center: [18.644, 20.657, 19.692], radius: 3.0}
      - {center: [21.247, 11.338, 31.688], radius: 3.0}
      - {center: [23.252, 26.475, 28.172], radius: 3.0}
      - {center: [18.242, 13.286, 20.812], radius: 3.0}
      - {center: [24.354, 17.291, 35.207], radius: 3.0}
      - {center: [21.049, 24.73, 21.015], radius: 3.0}
      - {center: [20.392, 9.374, 27.199], radius: 3.0}
      - {center: [25.437, 24.533, 32.271], radius: 3.0}
      - {center: [19.265, 17.5, 18.143], radius: 3.0}
      - {center: [23.987, 12.362, 33.774], radius: 3.0}
      - {center: [23.927, 27.049, 24.669], radius: 3.0}
      - {center: [19.884, 10.294, 22.059], radius: 3.0}
      - {center: [26.634, 20.135, 34.961], radius: 3.0}
      - {center: [21.387, 22.395, 18.2], radius: 3.0}
      - {center: [23.007, 8.919, 29.764], radius: 3.0}
      - {center: [26.594, 26.496, 29.346], radius: 3.0}
      - {center: [20.307, 13.927, 18.022], radius: 3.0}
      - {center: [26.676, 14.655, 34.996], radius: 3.0}
      - {center: [24.263, 26.138, 21.042], radius: 3.0}
      - {center: [22.084, 8.26, 24.344], radius: 3.0}
      - {center: [28.416, 23.018, 33.285], radius: 3.0}
      - {center: [21.913, 19.051, 16.49], radius: 3.0}
      - {center: [25.833, 9.934, 32.097], radius: 3.0}
      - {center: [27.248, 27.266, 25.67], radius: 3.0}
      - {center: [21.892, 10.676, 19.255], radius: 3.0}
      - {center: [29.055, 17.654, 34.943], radius: 3.0}
      - {center: [24.521, 23.851, 17.975], radius: 3.0}
      - {center: [24.709, 7.582, 27.064], radius: 3.0}
      - {center: [29.641, 25.246, 30.402], radius: 3.0}
      - {center: [22.851, 15.335, 16.154], radius: 3.0}
      - {center: [28.601, 12.16, 33.582], radius: 3.0}
      - {center: [27.578, 26.597, 21.892], radius: 3.0}
      - {center: [24.019, 8.37, 21.487], radius: 3.0}
      - {center: [30.946, 20.679, 33.496], radius: 3.0}
      - {center: [24.967, 20.582, 15.995], radius: 3.0}
      - {center: [27.539, 8.347, 29.55], radius: 3.0}
      - {center: [30.369, 26.295, 26.78], radius: 3.0}
      - {center: [24.325, 11.939, 17.155], radius: 3.0}
      - {center: [31.061, 15.084, 33.802], radius: 3.0}
      - {center: [27.831, 24.561, 18.669], radius: 3.0}
      - {center: [26.569, 7.412, 24.154], radius: 3.0}
      - {center: [32.281, 23.053, 30.841], radius: 3.0}
      - {center: [25.823, 16.938, 15.387], radius: 3.0}
      - {center: [30.312, 10.327, 31.189], radius: 3.0}
      - {center: [30.772, 25.899, 23.055], radius: 3.0}
      - {center: [26.345, 9.493, 19.163], radius: 3.0}
      - {center: [33.03, 18.034, 32.616], radius: 3.0}
      - {center: [28.275, 21.532, 16.547], radius: 3.0}
      - {center: [29.327, 7.917, 26.581], radius: 3.0}
      - {center: [33.112, 24.223, 27.442], radius: 3.0}
      - {center: [27.229, 13.631, 16.143], radius: 3.0}
      - {center: [32.766, 13.012, 31.526], radius: 3.0}
    oracle: {waypoints: [[34.521, 15.87, 21.187], [33.25, 25.75, 16.75], [31.75, 27.25, 15.75], [29.75, 29.25, 15.75], [26.75, 29.25, 15.75], [22.25, 29.25, 16.75], [19.25, 29.25, 18.25], [17.75, 29.25, 19.75], [5.525, 21.661, 31.434]], planned_length: 47.6991, driven_length: 47.4584, optimal_time: 15.8195, step_limit: 95, oracle_steps: 56, min_clearance: 2.6735, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.6135, dispersion: 1.7153, characteristic_dimension: 9.5881, tortuosity: 1.5242, trap_depth: 13.5512, score: 0.4718}
  - name: bowl-hard-035
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [20.579, 37.59, 25.056], heading: -1.175, pitch: 0.0}
    target: {center: [35.483, 7.302, 19.378], radius: 2.0}
    obstacles:
      - {center: [31.856, 19.772, 19.336], radius: 3.0}
      - {center: [29.608, 18.418, 21.914], radius: 3.0}
      - {center: [29.63, 19.63, 16.764], radius: 3.0}
      - {center: [33.294, 20.689, 21.989], radius: 3.0}
      - {center: [26.572, 17.906, 20.439], radius: 3.0}
      - {center: [32.627, 21.874, 16.427], radius: 3.0}
      - {center: [30.669, 19.554, 24.92], radius: 3.0}
      - {center: [26.342, 19.285, 16.255], radius: 3.0}
      - {center: [35.041, 23.044, 20.292], radius: 3.0}
      - {center: [26.008, 18.167, 23.85], radius: 3.0}
      - {center: [30.038, 22.231, 14.006], radius: 3.0}
      - {center: [33.38, 21.976, 25.396], radius: 3.0}
      - {center: [23.566, 18.633, 18.725], radius: 3.0}
      - {center: [34.633, 24.675, 16.797], radius: 3.0}
      - {center: [27.938, 19.708, 26.976], radius: 3.0}
      - {center: [26.031, 21.495, 13.695], radius: 3.0}
      - {center: [35.665, 24.692, 23.182], radius: 3.0}
      - {center: [22.788, 18.638, 22.932], radius: 3.0}
      - {center: [31.799, 25.077, 13.495], radius: 3.0}
      - {center: [31.348, 22.354, 28.09], radius: 3.0}
      - {center: [22.328, 20.402, 16.087], radius: 3.0}
      - {center: [36.019, 26.811, 19.088], radius: 3.0}
      - {center: [24.501, 19.871, 27.132], radius: 3.0}
      - {center: [27.298, 24.3, 12.106], radius: 3.0}
      - {center: [34.659, 25.473, 26.425], radius: 3.0}
      - {center: [20.46, 19.815, 20.59], radius: 3.0}
      - {center: [33.794, 27.711, 14.731], radius: 3.0}
      - {center: [28.124, 22.373, 29.574], radius: 3.0}
      - {center: [22.621, 22.904, 13.556], radius: 3.0}
      - {center: [36.292, 28.211, 22.385], radius: 3.0}
      - {center: [21.23, 20.414, 25.696], radius: 3.0}
      - {center: [29.4, 27.257, 11.9], radius: 3.0}
      - {center: [32.253, 25.658, 29.168], radius: 3.0}
      - {center: [19.398, 21.729, 17.642], radius: 3.0}
      - {center: [35.278, 29.831, 17.361], radius: 3.0}
      - {center: [24.417, 22.431, 29.579], radius: 3.0}
      - {center: [24.137, 25.852, 11.859], radius: 3.0}
      - {center: [35.218, 28.907, 25.899], radius: 3.0}
      - {center: [18.763, 21.568, 23.112], radius: 3.0}
      - {center: [31.638, 29.999, 13.193], radius: 3.0}
      - {center: [28.848, 25.559, 30.809], radius: 3.0}
      - {center: [19.692, 24.281, 14.852], radius: 3.0}
      - {center: [35.726, 31.282, 20.848], radius: 3.0}
      - {center: [20.91, 22.858, 28.145], radius: 3.0}
      - {center: [26.384, 28.916, 11.46], radius: 3.0}
      - {center: [32.85, 29.063, 28.904], radius: 3.0}
      - {center: [17.499, 23.414, 19.998], radius: 3.0}
      - {center: [33.362, 32.245, 15.787], radius: 3.0}
      - {center: [25.011, 25.512, 31.032], radius: 3.0}
      - {center: [21.147, 27.249, 12.883], radius: 3.0}
      - {center: [34.871, 32.056, 24.521], radius: 3.0}
      - {center: [18.195, 23.88, 25.613], radius: 3.0}
      - {center: [28.749, 31.765, 12.518], radius: 3.0}
      - {center: [29.517, 28.945, 30.825], radius: 3.0}
      - {center: [17.565, 25.883, 17.048], radius: 3.0}
      - {center: [34.064, 33.83, 19.218], radius: 3.0}
      - {center: [21.375, 25.83, 29.84], radius: 3.0}
      - {center: [23.323, 30.332, 12.199], radius: 3.0}
      - {center: [32.735, 32.294, 27.689], radius: 3.0}
      - {center: [16.675, 25.59, 22.553], radius: 3.0}
      - {center: [30.604, 34.12, 14.873], radius: 3.0}
      - {center: [25.748, 28.88, 31.333], radius: 3.0}
      - {center: [18.791, 28.77, 14.916], radius: 3.0}
      - {center: [33.46, 34.738, 22.838], radius: 3.0}
      - {center: [18.532, 26.746, 27.542], radius: 3.0}
      - {center: [25.618, 33.198, 12.981], radius: 3.0}
      - {center: [29.624, 32.258, 29.764], radius: 3.0}
      - {center: [16.5, 27.93, 19.661], radius: 3.0}
      - {center: [31.42, 35.805, 18.073], radius: 3.0}
      - {center: [22.191, 29.187, 30.401], radius: 3.0}
      - {center: [20.747, 31.769, 14.1], radius: 3.0}
      - {center: [31.547, 35.101, 25.93], radius: 3.0}
    oracle: {waypoints: [[20.579, 37.59, 25.056], [17.25, 31.75, 31.25], [17.25, 31.25, 31.75], [17.25, 30.75, 32.25], [17.25, 29.75, 33.25], [17.25, 24.75, 33.75], [20.25, 20.25, 33.25], [23.25, 16.25, 31.25], [32.75, 7.25, 21.75], [35.483, 7.302, 19.378]], planned_length: 47.6008, driven_length: 47.1918, optimal_time: 15.7306, step_limit: 95, oracle_steps: 59, min_clearance: 2.6448, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4998, average_visibility: 6.6617, dispersion: 1.3681, characteristic_dimension: 9.5596, tortuosity: 1.3906, trap_depth: 13.1704, score: 0.4537}
  - name: bowl-hard-036
    dim: 3
    family: bowl
    tier: hard
    step_limit: 92
    start: {position: [22.965, 44.899, 15.799], heading: -2.084, pitch: 0.0}
    target: {center: [12.595, 17.504, 8.923], radius: 2.0}
    obstacles:
      - {center: [15.781, 27.026, 11.429], radius: 3.0}
      - {center: [13.463, 28.711, 9.122], radius: 3.0}
      - {center: [18.463, 26.994, 9.332], radius: 3.0}
      - {center: [13.549, 28.062, 13.402], radius: 3.0}
      - {center: [15.216, 29.445, 6.286], radius: 3.0}
      - {center: [19.053, 26.533, 13.015], radius: 3.0}
      - {center: [11.108, 30.281, 10.977], radius: 3.0}
      - {center: [19.508, 28.451, 6.509], radius: 3.0}
      - {center: [15.656, 27.747, 16.036], radius: 3.0}
      - {center: [12.497, 31.595, 6.38], radius: 3.0}
      - {center: [21.907, 27.112, 10.963], radius: 3.0}
      - {center: [11.136, 30.496, 14.637], radius: 3.0}
      - {center: [17.713, 30.85, 4.216], radius: 3.0}
      - {center: [19.502, 27.356, 16.352], radius: 3.0}
      - {center: [10.017, 32.977, 9.173], radius: 3.0}
      - {center: [22.774, 28.832, 7.36], radius: 3.0}
      - {center: [13.728, 29.85, 17.856], radius: 3.0}
      - {center: [14.24, 33.345, 4.07], radius: 3.0}
      - {center: [23.198, 27.681, 14.041], radius: 3.0}
      - {center: [9.429, 33.236, 13.585], radius: 3.0}
      - {center: [21.066, 31.45, 4.065], radius: 3.0}
      - {center: [18.133, 29.04, 19.002], radius: 3.0}
      - {center: [10.742, 35.173, 6.622], radius: 3.0}
      - {center: [25.095, 29.143, 9.912], radius: 3.0}
      - {center: [11.485, 32.516, 17.911], radius: 3.0}
      - {center: [17.326, 34.342, 2.738], radius: 3.0}
      - {center: [22.823, 28.821, 17.358], radius: 3.0}
      - {center: [8.888, 35.857, 11.253], radius: 3.0}
      - {center: [24.296, 31.68, 5.569], radius: 3.0}
      - {center: [15.822, 31.384, 20.44], radius: 3.0}
      - {center: [12.978, 36.749, 4.262], radius: 3.0}
      - {center: [26.091, 29.732, 13.357], radius: 3.0}
      - {center: [9.737, 35.374, 16.454], radius: 3.0}
      - {center: [20.972, 34.782, 2.78], radius: 3.0}
      - {center: [21.13, 30.601, 20.112], radius: 3.0}
      - {center: [9.761, 38.07, 8.409], radius: 3.0}
      - {center: [26.717, 31.885, 8.392], radius: 3.0}
      - {center: [13.323, 34.166, 20.418], radius: 3.0}
      - {center: [16.295, 37.696, 2.78], radius: 3.0}
      - {center: [25.66, 30.828, 16.936], radius: 3.0}
      - {center: [9.05, 38.099, 13.925], radius: 3.0}
      - {center: [24.448, 34.918, 4.289], radius: 3.0}
      - {center: [18.636, 32.968, 21.738], radius: 3.0}
      - {center: [11.999, 39.71, 5.794], radius: 3.0}
      - {center: [27.895, 32.366, 11.995], radius: 3.0}
      - {center: [11.325, 37.108, 19.001], radius: 3.0}
      - {center: [20.102, 38.13, 2.606], radius: 3.0}
      - {center: [23.997, 32.531, 19.949], radius: 3.0}
      - {center: [9.716, 40.427, 10.939], radius: 3.0}
      - {center: [27.128, 35.042, 7.046], radius: 3.0}
      - {center: [15.983, 35.749, 21.952], radius: 3.0}
      - {center: [15.27, 40.742, 4.044], radius: 3.0}
      - {center: [27.685, 33.343, 15.714], radius: 3.0}
      - {center: [10.37, 39.916, 16.547], radius: 3.0}
      - {center: [23.733, 38.269, 3.868], radius: 3.0}
      - {center: [21.553, 34.81, 21.85], radius: 3.0}
      - {center: [11.726, 42.189, 8.182], radius: 3.0}
      - {center: [28.578, 35.439, 10.574], radius: 3.0}
      - {center: [13.827, 38.689, 20.784], radius: 3.0}
      - {center: [19.028, 41.263, 3.592], radius: 3.0}
      - {center: [26.249, 34.924, 18.871], radius: 3.0}
      - {center: [10.765, 42.328, 13.633], radius: 3.0}
      - {center: [26.571, 38.395, 6.38], radius: 3.0}
      - {center: [18.947, 37.505, 22.337], radius: 3.0}
      - {center: [14.776, 43.339, 6.292], radius: 3.0}
      - {center: [28.631, 36.334, 14.22], radius: 3.0}
      - {center: [12.723, 41.493, 18.569], radius: 3.0}
      - {center: [22.608, 41.487, 4.594], radius: 3.0}
      - {center: [24.022, 37.089, 20.897], radius: 3.0}
      - {center: [12.526, 44.163, 10.959], radius: 3.0}
      - {center: [28.149, 38.802, 9.671], radius: 3.0}
      - {center: [16.86, 40.357, 21.411], radius: 3.0}
    oracle: {waypoints: [[22.965, 44.899, 15.799], [29.25, 39.75, 20.75], [31.25, 36.75, 21.25], [31.25, 33.25, 21.25], [27.75, 27.75, 21.25], [24.75, 24.75, 20.75], [16.25, 17.75, 12.25], [12.595, 17.504, 8.923]], planned_length: 46.3048, driven_length: 45.7269, optimal_time: 15.2423, step_limit: 92, oracle_steps: 56, min_clearance: 2.1944, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.5841, dispersion: 1.6364, characteristic_dimension: 9.5445, tortuosity: 1.539, trap_depth: 13.8492, score: 0.4728}
  - name: bowl-hard-037
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [44.8, 27.948, 16.497], heading: -3.141, pitch: 0.0}
    target: {center: [17.877, 13.002, 10.698], radius: 2.0}
    obstacles:
      - {center: [27.921, 19.544, 13.39], radius: 3.0}
      - {center: [28.739, 19.892, 9.82], radius: 3.0}
      - {center: [29.82, 16.776, 13.957], radius: 3.0}
      - {center: [27.106, 22.539, 12.832], radius: 3.0}
      - {center: [30.991, 17.442, 9.056], radius: 3.0}
      - {center: [28.757, 18.861, 16.897], radius: 3.0}
      - {center: [28.33, 23.143, 8.971], radius: 3.0}
      - {center: [32.3, 15.049, 12.522], radius: 3.0}
      - {center: [27.215, 23.242, 16.145], radius: 3.0}
      - {center: [31.343, 19.923, 6.659], radius: 3.0}
      - {center: [31.232, 16.363, 17.474], radius: 3.0}
      - {center: [27.54, 25.832, 11.335], radius: 3.0}
      - {center: [33.965, 15.535, 9.172], radius: 3.0}
      - {center: [28.766, 21.442, 19.21], radius: 3.0}
      - {center: [30.464, 23.798, 6.378], radius: 3.0}
      - {center: [34.044, 14.308, 15.341], radius: 3.0}
      - {center: [27.468, 26.546, 15.457], radius: 3.0}
      - {center: [34.28, 18.384, 5.995], radius: 3.0}
      - {center: [31.53, 18.231, 20.283], radius: 3.0}
      - {center: [29.197, 27.333, 8.78], radius: 3.0}
      - {center: [36.2, 14.158, 11.346], radius: 3.0}
      - {center: [28.738, 24.848, 19.565], radius: 3.0}
      - {center: [33.314, 22.803, 4.719], radius: 3.0}
      - {center: [34.797, 15.18, 18.608], radius: 3.0}
      - {center: [28.495, 29.045, 13.256], radius: 3.0}
      - {center: [37.021, 16.506, 7.112], radius: 3.0}
      - {center: [31.384, 21.354, 21.917], radius: 3.0}
      - {center: [31.691, 27.315, 6.254], radius: 3.0}
      - {center: [37.629, 13.817, 14.601], radius: 3.0}
      - {center: [29.096, 28.19, 18.295], radius: 3.0}
      - {center: [36.373, 20.904, 4.418], radius: 3.0}
      - {center: [34.863, 17.456, 21.439], radius: 3.0}
      - {center: [30.335, 30.341, 10.379], radius: 3.0}
      - {center: [39.224, 15.044, 9.661], radius: 3.0}
      - {center: [31.243, 25.038, 22.084], radius: 3.0}
      - {center: [34.707, 26.053, 4.507], radius: 3.0}
      - {center: [38.272, 14.777, 18.141], radius: 3.0}
      - {center: [30.108, 30.816, 15.833], radius: 3.0}
      - {center: [39.231, 18.784, 5.615], radius: 3.0}
      - {center: [34.582, 20.768, 23.214], radius: 3.0}
      - {center: [32.893, 30.308, 7.595], radius: 3.0}
      - {center: [40.699, 14.539, 13.118], radius: 3.0}
      - {center: [31.476, 28.61, 20.8], radius: 3.0}
      - {center: [37.887, 24.006, 4.024], radius: 3.0}
      - {center: [38.3, 17.023, 21.233], radius: 3.0}
      - {center: [31.88, 32.304, 12.782], radius: 3.0}
      - {center: [41.568, 17.09, 8.14], radius: 3.0}
      - {center: [34.324, 24.581, 23.591], radius: 3.0}
      - {center: [35.936, 29.103, 5.579], radius: 3.0}
      - {center: [41.425, 15.289, 16.821], radius: 3.0}
      - {center: [32.346, 31.476, 18.381], radius: 3.0}
      - {center: [40.863, 21.763, 4.994], radius: 3.0}
      - {center: [37.997, 20.267, 23.286], radius: 3.0}
      - {center: [34.349, 32.493, 9.835], radius: 3.0}
      - {center: [43.191, 16.339, 11.546], radius: 3.0}
      - {center: [34.437, 28.278, 22.543], radius: 3.0}
      - {center: [39.138, 27.127, 4.812], radius: 3.0}
      - {center: [41.542, 17.308, 20.079], radius: 3.0}
      - {center: [33.968, 33.213, 15.38], radius: 3.0}
      - {center: [43.322, 19.941, 7.281], radius: 3.0}
      - {center: [37.716, 24.01, 23.948], radius: 3.0}
      - {center: [37.304, 31.512, 7.652], radius: 3.0}
      - {center: [44.064, 16.842, 15.202], radius: 3.0}
      - {center: [35.187, 31.27, 20.357], radius: 3.0}
      - {center: [42.136, 24.952, 5.502], radius: 3.0}
      - {center: [41.326, 20.333, 22.292], radius: 3.0}
      - {center: [36.294, 33.64, 12.483], radius: 3.0}
      - {center: [45.058, 19.075, 10.46], radius: 3.0}
      - {center: [37.813, 27.633, 23.165], radius: 3.0}
      - {center: [40.417, 29.751, 6.743], radius: 3.0}
      - {center: [44.319, 18.638, 18.395], radius: 3.0}
      - {center: [36.708, 33.099, 17.584], radius: 3.0}
    oracle: {waypoints: [[44.8, 27.948, 16.497], [39.75, 33.25, 22.75], [39.25, 33.75, 23.25], [37.75, 33.75, 24.75], [35.75, 32.75, 25.75], [32.75, 32.75, 25.75], [28.75, 29.75, 25.75], [25.25, 26.25, 23.75], [24.75, 25.75, 23.25], [24.25, 25.25, 22.75], [17.75, 15.25, 12.75], [17.877, 13.002, 10.698]], planned_length: 48.747, driven_length: 47.9089, optimal_time: 15.9696, step_limit: 96, oracle_steps: 60, min_clearance: 2.6134, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4947, average_visibility: 6.5723, dispersion: 1.6361, characteristic_dimension: 9.5455, tortuosity: 1.5557, trap_depth: 14.0558, score: 0.4745}
  - name: bowl-hard-038
    dim: 3
    family: bowl
    tier: hard
    step_limit: 93
    start: {position: [27.942, 42.786, 5.854], heading: -1.426, pitch: 0.0}
    target: {center: [34.152, 13.185, 6.315], radius: 2.0}
    obstacles:
      - {center: [33.203, 23.404, 5.059], radius: 3.0}
      - {center: [30.211, 23.022, 7.165], radius: 3.0}
      - {center: [31.573, 23.442, 2.07], radius: 3.0}
      - {center: [34.282, 24.313, 7.88], radius: 3.0}
      - {center: [27.501, 23.06, 5.089], radius: 3.0}
      - {center: [35.067, 24.816, 2.231], radius: 3.0}
      - {center: [30.924, 24.284, 10.224], radius: 3.0}
      - {center: [28.481, 23.839, 0.858], radius: 3.0}
      - {center: [36.897, 25.904, 6.427], radius: 3.0}
      - {center: [26.368, 23.936, 8.246], radius: 3.0}
      - {center: [34.037, 26.015, 11.091], radius: 3.0}
      - {center: [25.201, 24.243, 2.679], radius: 3.0}
      - {center: [37.639, 27.068, 2.802], radius: 3.0}
      - {center: [27.985, 25.392, 11.582], radius: 3.0}
      - {center: [37.358, 27.747, 9.227], radius: 3.0}
      - {center: [23.639, 25.041, 6.582], radius: 3.0}
      - {center: [31.692, 27.259, 13.208], radius: 3.0}
      - {center: [39.069, 29.107, 5.154], radius: 3.0}
      - {center: [24.758, 26.408, 10.937], radius: 3.0}
      - {center: [35.981, 29.206, 12.076], radius: 3.0}
      - {center: [22.222, 26.402, 3.678], radius: 3.0}
      - {center: [38.072, 29.888, 0.343], radius: 3.0}
      - {center: [28.365, 28.275, 13.913], radius: 3.0}
      - {center: [39.053, 30.856, 8.292], radius: 3.0}
      - {center: [22.104, 27.52, 8.753], radius: 3.0}
      - {center: [33.221, 30.363, 14.172], radius: 3.0}
      - {center: [22.317, 28.074, 0.41], radius: 3.0}
      - {center: [39.523, 31.937, 3.047], radius: 3.0}
      - {center: [24.885, 29.235, 13.068], radius: 3.0}
      - {center: [37.534, 32.289, 11.394], radius: 3.0}
      - {center: [20.596, 28.858, 5.585], radius: 3.0}
      - {center: [29.661, 31.332, 14.998], radius: 3.0}
      - {center: [39.647, 33.719, 6.405], radius: 3.0}
      - {center: [21.976, 30.294, 10.842], radius: 3.0}
      - {center: [34.752, 33.445, 13.756], radius: 3.0}
      - {center: [20.516, 30.49, 2.116], radius: 3.0}
      - {center: [38.675, 34.493, 0.874], radius: 3.0}
      - {center: [25.986, 32.254, 14.345], radius: 3.0}
      - {center: [38.325, 35.196, 9.705], radius: 3.0}
      - {center: [20.19, 31.573, 7.68], radius: 3.0}
      - {center: [31.198, 34.42, 14.871], radius: 3.0}
      - {center: [39.087, 36.335, 4.223], radius: 3.0}
      - {center: [22.879, 33.274, 12.333], radius: 3.0}
      - {center: [35.751, 36.399, 12.27], radius: 3.0}
      - {center: [19.821, 33.144, 4.217], radius: 3.0}
      - {center: [27.528, 35.348, 14.511], radius: 3.0}
      - {center: [38.048, 37.872, 7.518], radius: 3.0}
      - {center: [20.898, 34.515, 9.378], radius: 3.0}
      - {center: [32.399, 37.419, 13.578], radius: 3.0}
      - {center: [20.855, 35.017, 1.168], radius: 3.0}
      - {center: [37.352, 38.709, 2.339], radius: 3.0}
      - {center: [24.44, 36.376, 12.771], radius: 3.0}
      - {center: [35.733, 39.128, 10.049], radius: 3.0}
    oracle: {waypoints: [[27.942, 42.786, 5.854], [39.75, 43.25, 5.75], [42.75, 40.75, 5.75], [44.75, 37.25, 5.75], [45.25, 33.25, 6.25], [44.25, 26.75, 6.25], [40.75, 21.75, 6.25], [34.152, 13.185, 6.315]], planned_length: 47.3075, driven_length: 46.1925, optimal_time: 15.3975, step_limit: 93, oracle_steps: 53, min_clearance: 2.6352, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5096, average_visibility: 6.4618, dispersion: 2.8691, characteristic_dimension: 7.3607, tortuosity: 1.5639, trap_depth: 13.5128, score: 0.536}
  - name: bowl-hard-039
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [42.38, 41.306, 29.77], heading: -2.437, pitch: 0.0}
    target: {center: [18.434, 17.562, 30.978], radius: 2.0}
    obstacles:
      - {center: [25.657, 28.032, 28.859], radius: 3.0}
      - {center: [28.297, 25.722, 29.965], radius: 3.0}
      - {center: [25.036, 29.406, 31.911], radius: 3.0}
      - {center: [27.087, 27.339, 26.135], radius: 3.0}
      - {center: [28.795, 26.278, 33.297], radius: 3.0}
      - {center: [23.918, 31.265, 28.842], radius: 3.0}
      - {center: [30.284, 25.063, 27.306], radius: 3.0}
      - {center: [26.439, 29.625, 34.94], radius: 3.0}
      - {center: [25.755, 30.089, 24.673], radius: 3.0}
      - {center: [31.678, 24.788, 32.078], radius: 3.0}
      - {center: [23.807, 33.015, 31.944], radius: 3.0}
      - {center: [29.985, 26.678, 24.028], radius: 3.0}
      - {center: [29.575, 28.011, 36.277], radius: 3.0}
      - {center: [24.096, 33.313, 26.052], radius: 3.0}
      - {center: [33.404, 24.347, 28.515], radius: 3.0}
      - {center: [25.619, 32.855, 35.601], radius: 3.0}
      - {center: [28.107, 29.962, 22.242], radius: 3.0}
      - {center: [33.06, 25.91, 34.953], radius: 3.0}
      - {center: [23.509, 35.573, 29.746], radius: 3.0}
      - {center: [33.246, 25.771, 24.294], radius: 3.0}
      - {center: [29.067, 30.974, 37.884], radius: 3.0}
      - {center: [25.762, 33.851, 23.108], radius: 3.0}
      - {center: [35.566, 24.67, 31.176], radius: 3.0}
      - {center: [24.814, 35.97, 34.32], radius: 3.0}
      - {center: [31.324, 29.037, 21.276], radius: 3.0}
      - {center: [33.169, 28.299, 37.517], radius: 3.0}
      - {center: [24.252, 37.033, 26.622], radius: 3.0}
      - {center: [36.188, 25.271, 26.216], radius: 3.0}
      - {center: [28.03, 34.391, 37.938], radius: 3.0}
      - {center: [28.515, 33.329, 20.86], radius: 3.0}
      - {center: [36.631, 26.124, 34.307], radius: 3.0}
      - {center: [24.58, 38.44, 31.665], radius: 3.0}
      - {center: [34.763, 27.968, 21.892], radius: 3.0}
      - {center: [32.389, 31.533, 39.073], radius: 3.0}
      - {center: [26.1, 37.376, 23.446], radius: 3.0}
      - {center: [38.358, 25.604, 29.204], radius: 3.0}
      - {center: [27.057, 37.665, 36.455], radius: 3.0}
      - {center: [31.935, 32.197, 19.855], radius: 3.0}
      - {center: [36.638, 28.628, 37.105], radius: 3.0}
      - {center: [25.265, 39.944, 28.279], radius: 3.0}
      - {center: [37.877, 27.301, 23.929], radius: 3.0}
      - {center: [31.184, 35.125, 39.229], radius: 3.0}
      - {center: [28.909, 36.785, 20.95], radius: 3.0}
      - {center: [39.516, 26.975, 32.567], radius: 3.0}
      - {center: [26.641, 40.315, 33.733], radius: 3.0}
      - {center: [35.529, 30.966, 20.327], radius: 3.0}
      - {center: [35.829, 31.905, 38.926], radius: 3.0}
      - {center: [26.997, 40.394, 24.881], radius: 3.0}
      - {center: [40.239, 27.441, 26.959], radius: 3.0}
      - {center: [30.059, 38.561, 37.914], radius: 3.0}
      - {center: [32.346, 35.622, 19.666], radius: 3.0}
      - {center: [39.653, 29.36, 35.588], radius: 3.0}
      - {center: [27.125, 42.022, 30.316], radius: 3.0}
      - {center: [38.797, 30.133, 22.184], radius: 3.0}
      - {center: [34.609, 35.526, 39.371], radius: 3.0}
      - {center: [29.669, 39.928, 22.158], radius: 3.0}
      - {center: [41.604, 28.605, 30.354], radius: 3.0}
      - {center: [29.485, 41.379, 35.377], radius: 3.0}
      - {center: [35.956, 34.359, 19.844], radius: 3.0}
      - {center: [38.979, 32.512, 37.64], radius: 3.0}
      - {center: [28.649, 42.678, 26.884], radius: 3.0}
      - {center: [41.317, 30.105, 25.031], radius: 3.0}
      - {center: [33.468, 38.994, 38.346], radius: 3.0}
      - {center: [32.974, 38.887, 20.646], radius: 3.0}
      - {center: [41.943, 30.788, 33.407], radius: 3.0}
      - {center: [29.818, 43.248, 32.138], radius: 3.0}
      - {center: [39.236, 33.5, 21.42], radius: 3.0}
      - {center: [37.891, 36.012, 38.299], radius: 3.0}
      - {center: [31.128, 42.407, 24.139], radius: 3.0}
      - {center: [42.82, 31.121, 28.245], radius: 3.0}
      - {center: [32.895, 41.825, 36.078], radius: 3.0}
      - {center: [36.447, 37.753, 20.635], radius: 3.0}
    oracle: {waypoints: [[42.38, 41.306, 29.77], [47.25, 32.75, 31.75], [47.25, 27.75, 31.75], [45.75, 24.75, 31.75], [36.75, 17.75, 30.75], [18.434, 17.562, 30.978]], planned_length: 48.16, driven_length: 47.5159, optimal_time: 15.8386, step_limit: 96, oracle_steps: 54, min_clearance: 2.4302, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5597, average_visibility: 6.5091, dispersion: 1.7766, characteristic_dimension: 5.5558, tortuosity: 1.4272, trap_depth: 13.7205, score: 0.5278}
  - name: bowl-hard-040
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [38.32, 21.921, 14.129], heading: 2.223, pitch: 0.0}
    target: {center: [18.159, 44.755, 23.387], radius: 2.0}
    obstacles:
      - {center: [26.753, 37.179, 20.207], radius: 3.0}
      - {center: [24.097, 34.646, 19.954], radius: 3.0}
      - {center: [27.838, 36.298, 23.311], radius: 3.0}
      - {center: [26.228, 37.106, 17.098], radius: 3.0}
      - {center: [24.237, 32.749, 22.789], radius: 3.0}
      - {center: [30.117, 38.328, 21.118], radius: 3.0}
      - {center: [23.547, 34.04, 16.67], radius: 3.0}
      - {center: [27.593, 33.754, 25.469], radius: 3.0}
      - {center: [29.235, 38.549, 16.502], radius: 3.0}
      - {center: [22.623, 30.849, 20.379], radius: 3.0}
      - {center: [31.522, 36.918, 24.073], radius: 3.0}
      - {center: [25.53, 35.451, 13.928], radius: 3.0}
      - {center: [25.553, 30.588, 25.257], radius: 3.0}
      - {center: [32.431, 39.051, 18.641], radius: 3.0}
      - {center: [22.412, 30.823, 16.402], radius: 3.0}
      - {center: [30.794, 33.796, 26.605], radius: 3.0}
      - {center: [29.152, 37.449, 13.302], radius: 3.0}
      - {center: [23.29, 28.27, 22.462], radius: 3.0}
      - {center: [34.321, 37.758, 22.364], radius: 3.0}
      - {center: [24.296, 32.521, 12.736], radius: 3.0}
      - {center: [28.359, 29.993, 27.1], radius: 3.0}
      - {center: [33.127, 38.694, 15.307], radius: 3.0}
      - {center: [22.238, 27.733, 17.912], radius: 3.0}
      - {center: [34.092, 34.641, 25.972], radius: 3.0}
      - {center: [28.038, 35.07, 11.013], radius: 3.0}
      - {center: [25.365, 26.8, 24.875], radius: 3.0}
      - {center: [36.035, 38.186, 19.31], radius: 3.0}
      - {center: [23.314, 29.142, 13.2], radius: 3.0}
      - {center: [31.832, 30.456, 27.79], radius: 3.0}
      - {center: [32.595, 37.21, 12.079], radius: 3.0}
      - {center: [23.235, 25.29, 20.38], radius: 3.0}
      - {center: [36.847, 35.624, 23.816], radius: 3.0}
      - {center: [26.589, 31.857, 10.052], radius: 3.0}
      - {center: [28.469, 26.434, 26.804], radius: 3.0}
      - {center: [36.546, 37.787, 15.677], radius: 3.0}
      - {center: [23.113, 25.909, 15.005], radius: 3.0}
      - {center: [35.326, 31.516, 27.054], radius: 3.0}
      - {center: [31.262, 34.691, 9.657], radius: 3.0}
      - {center: [25.408, 23.8, 23.055], radius: 3.0}
      - {center: [38.64, 36.206, 20.553], radius: 3.0}
      - {center: [25.412, 28.297, 10.539], radius: 3.0}
      - {center: [32.12, 26.984, 27.667], radius: 3.0}
      - {center: [35.969, 36.364, 12.199], radius: 3.0}
      - {center: [23.995, 23.296, 17.637], radius: 3.0}
      - {center: [38.283, 32.666, 24.926], radius: 3.0}
      - {center: [29.653, 31.419, 8.491], radius: 3.0}
      - {center: [28.528, 23.346, 25.238], radius: 3.0}
      - {center: [39.292, 35.99, 16.775], radius: 3.0}
      - {center: [24.998, 24.899, 12.287], radius: 3.0}
      - {center: [35.77, 28.09, 27.157], radius: 3.0}
      - {center: [34.633, 33.949, 9.514], radius: 3.0}
      - {center: [26.013, 21.613, 20.452], radius: 3.0}
      - {center: [40.299, 33.417, 21.731], radius: 3.0}
      - {center: [28.318, 27.817, 8.739], radius: 3.0}
      - {center: [32.179, 23.786, 26.371], radius: 3.0}
      - {center: [38.876, 34.766, 13.155], radius: 3.0}
      - {center: [25.652, 22.114, 14.849], radius: 3.0}
      - {center: [38.889, 29.284, 25.272], radius: 3.0}
      - {center: [33.024, 30.788, 8.075], radius: 3.0}
      - {center: [28.972, 20.958, 22.779], radius: 3.0}
      - {center: [41.178, 33.373, 18.022], radius: 3.0}
      - {center: [27.743, 24.373, 10.246], radius: 3.0}
      - {center: [35.83, 24.783, 26.132], radius: 3.0}
      - {center: [37.698, 32.549, 10.329], radius: 3.0}
      - {center: [27.447, 20.261, 17.595], radius: 3.0}
      - {center: [41.059, 30.076, 22.313], radius: 3.0}
      - {center: [31.691, 27.293, 8.062], radius: 3.0}
      - {center: [32.466, 21.207, 24.043], radius: 3.0}
      - {center: [40.975, 32.308, 14.477], radius: 3.0}
      - {center: [28.256, 21.558, 12.577], radius: 3.0}
      - {center: [38.932, 25.863, 24.491], radius: 3.0}
      - {center: [36.249, 29.572, 8.783], radius: 3.0}
    oracle: {waypoints: [[38.32, 21.921, 14.129], [30.25, 21.25, 6.25], [28.25, 22.75, 4.75], [25.75, 23.75, 4.75], [21.75, 27.75, 6.25], [18.25, 32.25, 10.75], [18.159, 44.755, 23.387]], planned_length: 47.8003, driven_length: 47.1348, optimal_time: 15.7116, step_limit: 95, oracle_steps: 58, min_clearance: 2.5567, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.5653, dispersion: 1.9413, characteristic_dimension: 7.5532, tortuosity: 1.5014, trap_depth: 14.2482, score: 0.5067}
  - name: bowl-hard-041
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [32.885, 5.626, 19.009], heading: 1.721, pitch: 0.0}
    target: {center: [16.084, 36.827, 13.371], radius: 2.0}
    obstacles:
      - {center: [21.22, 26.192, 18.029], radius: 3.0}
      - {center: [24.433, 27.452, 16.754], radius: 3.0}
      - {center: [20.232, 24.661, 15.154], radius: 3.0}
      - {center: [22.781, 26.797, 20.703], radius: 3.0}
      - {center: [24.757, 26.328, 13.546], radius: 3.0}
      - {center: [18.6, 23.647, 18.384], radius: 3.0}
      - {center: [26.515, 27.852, 19.392], radius: 3.0}
      - {center: [21.519, 23.631, 12.243], radius: 3.0}
      - {center: [20.685, 24.785, 22.445], radius: 3.0}
      - {center: [27.947, 27.055, 14.69], radius: 3.0}
      - {center: [17.986, 21.604, 15.531], radius: 3.0}
      - {center: [25.736, 26.856, 22.833], radius: 3.0}
      - {center: [24.999, 24.055, 10.85], radius: 3.0}
      - {center: [18.149, 22.036, 21.419], radius: 3.0}
      - {center: [29.712, 27.449, 18.24], radius: 3.0}
      - {center: [19.778, 20.727, 11.966], radius: 3.0}
      - {center: [22.958, 24.544, 24.941], radius: 3.0}
      - {center: [28.945, 25.198, 12.047], radius: 3.0}
      - {center: [16.931, 19.569, 18.023], radius: 3.0}
      - {center: [29.12, 26.72, 22.598], radius: 3.0}
      - {center: [23.639, 21.183, 9.616], radius: 3.0}
      - {center: [19.567, 21.436, 24.478], radius: 3.0}
      - {center: [31.691, 26.146, 15.741], radius: 3.0}
      - {center: [18.078, 18.189, 13.599], radius: 3.0}
      - {center: [26.301, 24.604, 25.921], radius: 3.0}
      - {center: [28.349, 22.558, 9.818], radius: 3.0}
      - {center: [17.195, 18.393, 21.339], radius: 3.0}
      - {center: [32.085, 26.067, 20.76], radius: 3.0}
      - {center: [21.633, 18.247, 9.955], radius: 3.0}
      - {center: [22.342, 21.426, 26.76], radius: 3.0}
      - {center: [32.288, 24.033, 12.872], radius: 3.0}
      - {center: [17.11, 16.282, 16.537], radius: 3.0}
      - {center: [29.905, 24.521, 25.327], radius: 3.0}
      - {center: [26.65, 19.516, 8.656], radius: 3.0}
      - {center: [18.844, 17.956, 24.611], radius: 3.0}
      - {center: [34.07, 24.71, 17.938], radius: 3.0}
      - {center: [19.725, 15.637, 11.802], radius: 3.0}
      - {center: [25.939, 21.627, 27.762], radius: 3.0}
      - {center: [31.562, 21.282, 10.422], radius: 3.0}
      - {center: [17.303, 15.116, 20.114], radius: 3.0}
      - {center: [33.085, 23.961, 23.36], radius: 3.0}
      - {center: [24.432, 16.451, 8.909], radius: 3.0}
      - {center: [21.69, 18.027, 27.132], radius: 3.0}
      - {center: [34.782, 22.615, 14.833], radius: 3.0}
      - {center: [18.529, 13.621, 14.819], radius: 3.0}
      - {center: [29.739, 21.672, 27.295], radius: 3.0}
      - {center: [29.823, 18.173, 9.002], radius: 3.0}
      - {center: [18.808, 14.642, 23.615], radius: 3.0}
      - {center: [35.312, 22.723, 20.481], radius: 3.0}
      - {center: [22.331, 13.709, 10.603], radius: 3.0}
      - {center: [25.313, 18.292, 28.407], radius: 3.0}
      - {center: [34.216, 19.909, 12.152], radius: 3.0}
      - {center: [18.469, 12.328, 18.446], radius: 3.0}
      - {center: [33.114, 21.247, 25.494], radius: 3.0}
      - {center: [27.584, 15.044, 8.971], radius: 3.0}
      - {center: [21.488, 14.666, 26.372], radius: 3.0}
      - {center: [36.283, 20.759, 17.327], radius: 3.0}
      - {center: [20.935, 11.555, 13.453], radius: 3.0}
      - {center: [29.135, 18.401, 28.228], radius: 3.0}
      - {center: [32.645, 16.847, 10.494], radius: 3.0}
      - {center: [19.716, 11.724, 21.998], radius: 3.0}
      - {center: [35.54, 20.147, 22.78], radius: 3.0}
      - {center: [25.458, 12.238, 10.382], radius: 3.0}
      - {center: [24.946, 14.885, 27.882], radius: 3.0}
      - {center: [35.97, 18.181, 14.597], radius: 3.0}
      - {center: [20.683, 10.129, 16.917], radius: 3.0}
      - {center: [32.53, 18.036, 26.701], radius: 3.0}
      - {center: [30.568, 13.766, 10.241], radius: 3.0}
      - {center: [22.151, 11.623, 24.791], radius: 3.0}
      - {center: [36.687, 18.308, 19.793], radius: 3.0}
      - {center: [24.06, 10.035, 12.966], radius: 3.0}
      - {center: [28.599, 14.939, 27.901], radius: 3.0}
    oracle: {waypoints: [[32.885, 5.626, 19.009], [37.75, 14.75, 9.25], [37.75, 16.25, 7.75], [35.75, 18.25, 5.75], [31.75, 22.25, 4.75], [28.75, 25.25, 4.75], [16.084, 36.827, 13.371]], planned_length: 48.9942, driven_length: 49.1046, optimal_time: 16.3682, step_limit: 99, oracle_steps: 58, min_clearance: 2.4674, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5165, average_visibility: 6.6009, dispersion: 1.797, characteristic_dimension: 7.5355, tortuosity: 1.3654, trap_depth: 13.2416, score: 0.492}
  - name: bowl-hard-042
    dim: 3
    family: bowl
    tier: hard
    step_limit: 98
    start: {position: [41.739, 9.28, 42.964], heading: 1.932, pitch: 0.0}
    target: {center: [25.106, 38.314, 31.11], radius: 2.0}
    obstacles:
      - {center: [31.065, 29.403, 37.155], radius: 3.0}
      - {center: [32.227, 28.444, 33.799], radius: 3.0}
      - {center: [28.341, 27.361, 37.222], radius: 3.0}
      - {center: [34.063, 30.379, 37.21], radius: 3.0}
      - {center: [30.124, 26.009, 32.658], radius: 3.0}
      - {center: [29.675, 28.689, 40.476], radius: 3.0}
      - {center: [35.559, 29.018, 33.649], radius: 3.0}
      - {center: [27.101, 24.713, 35.598], radius: 3.0}
      - {center: [34.029, 30.468, 40.596], radius: 3.0}
      - {center: [33.083, 25.704, 30.878], radius: 3.0}
      - {center: [27.242, 26.091, 40.645], radius: 3.0}
      - {center: [37.622, 30.085, 36.487], radius: 3.0}
      - {center: [28.393, 22.929, 32.535], radius: 3.0}
      - {center: [31.684, 28.95, 43.287], radius: 3.0}
      - {center: [36.875, 26.811, 31.389], radius: 3.0}
      - {center: [25.851, 23.058, 38.288], radius: 3.0}
      - {center: [37.412, 30.392, 40.654], radius: 3.0}
      - {center: [31.88, 22.648, 30.072], radius: 3.0}
      - {center: [28.463, 26.042, 43.803], radius: 3.0}
      - {center: [39.729, 28.41, 34.418], radius: 3.0}
      - {center: [26.691, 20.714, 34.489], radius: 3.0}
      - {center: [34.924, 29.209, 44.367], radius: 3.0}
      - {center: [36.416, 23.831, 29.725], radius: 3.0}
      - {center: [26.025, 22.515, 41.704], radius: 3.0}
      - {center: [40.381, 29.425, 39.109], radius: 3.0}
      - {center: [29.948, 19.848, 30.917], radius: 3.0}
      - {center: [31.141, 26.46, 46.061], radius: 3.0}
      - {center: [40.393, 25.805, 32.099], radius: 3.0}
      - {center: [25.719, 19.42, 37.672], radius: 3.0}
      - {center: [38.476, 29.004, 43.871], radius: 3.0}
      - {center: [34.789, 20.648, 29.202], radius: 3.0}
      - {center: [27.627, 22.723, 44.959], radius: 3.0}
      - {center: [42.369, 27.539, 36.692], radius: 3.0}
      - {center: [28.078, 17.678, 33.215], radius: 3.0}
      - {center: [34.687, 26.841, 47.01], radius: 3.0}
      - {center: [39.701, 22.637, 30.301], radius: 3.0}
      - {center: [25.914, 19.002, 41.368], radius: 3.0}
      - {center: [41.627, 28.047, 42.098], radius: 3.0}
      - {center: [32.609, 17.72, 30.08], radius: 3.0}
      - {center: [30.451, 23.295, 47.387], radius: 3.0}
      - {center: [43.078, 24.858, 34.122], radius: 3.0}
      - {center: [26.907, 16.336, 36.563], radius: 3.0}
      - {center: [38.46, 26.774, 46.543], radius: 3.0}
      - {center: [37.976, 19.316, 29.577], radius: 3.0}
      - {center: [27.427, 19.26, 44.867], radius: 3.0}
      - {center: [43.835, 26.234, 39.549], radius: 3.0}
      - {center: [30.526, 15.4, 32.312], radius: 3.0}
      - {center: [34.07, 23.81, 48.561], radius: 3.0}
      - {center: [42.501, 21.655, 32.076], radius: 3.0}
      - {center: [26.864, 15.831, 40.377], radius: 3.0}
      - {center: [41.827, 25.976, 44.855], radius: 3.0}
      - {center: [35.732, 16.252, 30.213], radius: 3.0}
      - {center: [30.123, 19.862, 47.55], radius: 3.0}
      - {center: [44.791, 23.648, 36.863], radius: 3.0}
      - {center: [29.132, 13.893, 35.566], radius: 3.0}
      - {center: [37.908, 23.882, 48.345], radius: 3.0}
      - {center: [40.909, 18.302, 31.091], radius: 3.0}
      - {center: [28.125, 15.992, 43.995], radius: 3.0}
      - {center: [44.26, 24.33, 42.4], radius: 3.0}
      - {center: [33.582, 13.792, 32.194], radius: 3.0}
      - {center: [33.611, 20.409, 48.986], radius: 3.0}
      - {center: [44.465, 20.539, 34.698], radius: 3.0}
      - {center: [28.867, 13.223, 39.29], radius: 3.0}
      - {center: [41.34, 23.222, 46.904], radius: 3.0}
      - {center: [38.793, 15.208, 31.472], radius: 3.0}
      - {center: [30.577, 16.501, 46.792], radius: 3.0}
      - {center: [45.43, 21.904, 39.806], radius: 3.0}
      - {center: [32.132, 12.154, 35.208], radius: 3.0}
      - {center: [37.318, 20.505, 49.011], radius: 3.0}
      - {center: [43.109, 17.282, 33.615], radius: 3.0}
      - {center: [29.932, 13.23, 42.804], radius: 3.0}
      - {center: [43.808, 21.693, 44.686], radius: 3.0}
    oracle: {waypoints: [[41.739, 9.28, 42.964], [34.25, 7.25, 33.75], [32.75, 7.25, 32.25], [30.75, 9.25, 30.25], [28.25, 11.75, 28.75], [27.75, 12.25, 28.75], [27.25, 12.75, 28.75], [24.75, 16.25, 28.75], [24.25, 24.25, 28.75], [25.106, 38.314, 31.11]], planned_length: 49.4892, driven_length: 48.9898, optimal_time: 16.3299, step_limit: 98, oracle_steps: 59, min_clearance: 2.0916, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4999, average_visibility: 6.6854, dispersion: 1.3132, characteristic_dimension: 9.5506, tortuosity: 1.3941, trap_depth: 13.9126, score: 0.4524}
  - name: bowl-hard-043
    dim: 3
    family: bowl
    tier: hard
    step_limit: 94
    start: {position: [7.651, 17.39, 23.897], heading: 0.222, pitch: 0.0}
    target: {center: [38.73, 19.242, 28.87], radius: 2.0}
    obstacles:
      - {center: [26.216, 20.254, 27.192], radius: 3.0}
      - {center: [25.608, 18.454, 30.343], radius: 3.0}
      - {center: [26.279, 17.508, 25.181], radius: 3.0}
      - {center: [25.147, 22.563, 29.055], radius: 3.0}
      - {center: [25.295, 15.143, 29.571], radius: 3.0}
      - {center: [25.696, 20.873, 23.612], radius: 3.0}
      - {center: [24.082, 20.588, 32.481], radius: 3.0}
      - {center: [25.404, 14.28, 25.247], radius: 3.0}
      - {center: [24.408, 24.472, 26.356], radius: 3.0}
      - {center: [23.721, 15.624, 32.623], radius: 3.0}
      - {center: [25.135, 18.002, 21.577], radius: 3.0}
      - {center: [22.963, 23.969, 31.61], radius: 3.0}
      - {center: [24.018, 12.205, 28.077], radius: 3.0}
      - {center: [24.002, 23.712, 22.574], radius: 3.0}
      - {center: [22.164, 18.71, 34.603], radius: 3.0}
      - {center: [24.236, 14.047, 22.066], radius: 3.0}
      - {center: [22.306, 26.347, 28.231], radius: 3.0}
      - {center: [22.313, 12.618, 31.979], radius: 3.0}
      - {center: [23.594, 20.401, 19.751], radius: 3.0}
      - {center: [20.928, 22.968, 34.136], radius: 3.0}
      - {center: [22.875, 10.967, 25.114], radius: 3.0}
      - {center: [21.991, 26.28, 23.619], radius: 3.0}
      - {center: [20.576, 15.692, 35.082], radius: 3.0}
      - {center: [22.884, 15.698, 19.338], radius: 3.0}
      - {center: [20.164, 26.554, 30.972], radius: 3.0}
      - {center: [21.134, 10.275, 29.653], radius: 3.0}
      - {center: [21.754, 23.405, 19.567], radius: 3.0}
      - {center: [19.113, 20.447, 35.854], radius: 3.0}
      - {center: [21.695, 11.385, 21.769], radius: 3.0}
      - {center: [19.824, 27.864, 26.007], radius: 3.0}
      - {center: [19.256, 12.526, 33.945], radius: 3.0}
      - {center: [21.286, 18.523, 17.703], radius: 3.0}
      - {center: [18.125, 25.163, 33.665], radius: 3.0}
      - {center: [20.041, 9.162, 26.328], radius: 3.0}
      - {center: [19.684, 26.147, 20.915], radius: 3.0}
      - {center: [17.554, 17.108, 36.27], radius: 3.0}
      - {center: [20.357, 13.28, 18.856], radius: 3.0}
      - {center: [17.637, 28.053, 29.035], radius: 3.0}
      - {center: [18.12, 9.985, 31.426], radius: 3.0}
      - {center: [19.433, 21.797, 17.498], radius: 3.0}
      - {center: [16.286, 22.481, 35.593], radius: 3.0}
      - {center: [18.904, 9.529, 22.729], radius: 3.0}
      - {center: [17.482, 27.956, 23.434], radius: 3.0}
      - {center: [16.237, 13.691, 35.21], radius: 3.0}
      - {center: [18.79, 16.221, 16.985], radius: 3.0}
      - {center: [15.553, 26.756, 31.973], radius: 3.0}
      - {center: [17.058, 8.622, 28.002], radius: 3.0}
      - {center: [17.366, 24.788, 18.734], radius: 3.0}
      - {center: [14.692, 19.048, 36.266], radius: 3.0}
      - {center: [17.613, 11.304, 19.569], radius: 3.0}
      - {center: [15.266, 28.411, 26.548], radius: 3.0}
      - {center: [15.095, 10.896, 32.82], radius: 3.0}
      - {center: [16.976, 19.583, 16.509], radius: 3.0}
      - {center: [13.666, 24.207, 34.154], radius: 3.0}
      - {center: [15.951, 8.713, 24.319], radius: 3.0}
      - {center: [15.171, 26.857, 21.117], radius: 3.0}
      - {center: [13.335, 15.542, 35.484], radius: 3.0}
      - {center: [16.096, 14.109, 17.44], radius: 3.0}
      - {center: [13.152, 27.395, 29.574], radius: 3.0}
      - {center: [14.027, 9.271, 29.531], radius: 3.0}
      - {center: [14.948, 22.666, 17.468], radius: 3.0}
      - {center: [12.023, 20.906, 35.085], radius: 3.0}
      - {center: [14.691, 10.21, 21.071], radius: 3.0}
      - {center: [12.96, 27.57, 24.1], radius: 3.0}
      - {center: [12.155, 12.658, 33.365], radius: 3.0}
      - {center: [14.329, 17.341, 16.715], radius: 3.0}
      - {center: [11.235, 25.115, 31.835], radius: 3.0}
      - {center: [12.914, 9.117, 25.981], radius: 3.0}
      - {center: [12.79, 24.81, 19.588], radius: 3.0}
      - {center: [10.621, 17.537, 34.534], radius: 3.0}
      - {center: [13.198, 12.754, 18.883], radius: 3.0}
      - {center: [10.856, 26.778, 26.979], radius: 3.0}
    oracle: {waypoints: [[7.651, 17.39, 23.897], [9.25, 7.75, 21.75], [11.75, 5.25, 21.75], [14.75, 3.75, 21.75], [19.75, 3.75, 21.75], [26.25, 6.75, 23.75], [27.25, 7.75, 23.75], [38.73, 19.242, 28.87]], planned_length: 47.7732, driven_length: 46.9786, optimal_time: 15.6595, step_limit: 94, oracle_steps: 54, min_clearance: 2.5652, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.499, dispersion: 1.8031, characteristic_dimension: 6.6658, tortuosity: 1.5152, trap_depth: 13.6868, score: 0.5203}
  - name: bowl-hard-044
    dim: 3
    family: bowl
    tier: hard
    step_limit: 92
    start: {position: [35.014, 7.683, 26.084], heading: 1.573, pitch: 0.0}
    target: {center: [44.625, 36.233, 24.633], radius: 2.0}
    obstacles:
      - {center: [38.799, 28.347, 25.15], radius: 3.0}
      - {center: [42.195, 27.007, 25.608], radius: 3.0}
      - {center: [38.613, 27.799, 21.796], radius: 3.0}
      - {center: [38.869, 27.821, 28.26], radius: 3.0}
      - {center: [43.239, 25.841, 22.574], radius: 3.0}
      - {center: [35.422, 28.311, 23.714], radius: 3.0}
      - {center: [42.481, 25.974, 28.818], radius: 3.0}
      - {center: [40.174, 26.052, 19.408], radius: 3.0}
      - {center: [35.485, 27.867, 28.398], radius: 3.0}
      - {center: [45.134, 24.225, 24.985], radius: 3.0}
      - {center: [35.143, 27.134, 20.363], radius: 3.0}
      - {center: [39.734, 25.921, 31.245], radius: 3.0}
      - {center: [43.278, 23.917, 19.609], radius: 3.0}
      - {center: [32.694, 27.57, 25.72], radius: 3.0}
      - {center: [44.782, 23.441, 28.874], radius: 3.0}
      - {center: [37.428, 25.126, 17.636], radius: 3.0}
      - {center: [35.563, 26.231, 31.36], radius: 3.0}
      - {center: [45.877, 22.087, 22.473], radius: 3.0}
      - {center: [32.036, 26.479, 21.54], radius: 3.0}
      - {center: [41.878, 23.49, 32.256], radius: 3.0}
      - {center: [41.247, 22.715, 17.149], radius: 3.0}
      - {center: [31.748, 26.282, 28.749], radius: 3.0}
      - {center: [46.412, 21.038, 27.023], radius: 3.0}
      - {center: [34.019, 24.514, 17.667], radius: 3.0}
      - {center: [37.221, 24.02, 33.481], radius: 3.0}
      - {center: [44.942, 20.49, 19.495], radius: 3.0}
      - {center: [29.89, 25.575, 24.189], radius: 3.0}
      - {center: [44.209, 20.909, 31.549], radius: 3.0}
      - {center: [38.021, 21.972, 15.809], radius: 3.0}
      - {center: [32.384, 24.461, 31.78], radius: 3.0}
      - {center: [46.854, 18.979, 24.087], radius: 3.0}
      - {center: [30.832, 23.91, 19.305], radius: 3.0}
      - {center: [39.707, 21.463, 34.275], radius: 3.0}
      - {center: [42.561, 19.4, 16.921], radius: 3.0}
      - {center: [29.086, 24.256, 27.541], radius: 3.0}
      - {center: [45.962, 18.449, 29.399], radius: 3.0}
      - {center: [34.334, 21.459, 15.928], radius: 3.0}
      - {center: [34.278, 22.179, 34.058], radius: 3.0}
      - {center: [45.875, 17.383, 20.833], radius: 3.0}
      - {center: [28.522, 23.072, 22.161], radius: 3.0}
      - {center: [42.29, 18.796, 33.562], radius: 3.0}
      - {center: [39.162, 18.705, 15.388], radius: 3.0}
      - {center: [29.704, 22.454, 30.832], radius: 3.0}
      - {center: [46.601, 16.316, 26.305], radius: 3.0}
      - {center: [30.9, 20.935, 17.518], radius: 3.0}
      - {center: [36.905, 19.586, 35.075], radius: 3.0}
      - {center: [43.55, 16.261, 17.997], radius: 3.0}
      - {center: [27.496, 21.834, 25.648], radius: 3.0}
      - {center: [44.296, 16.255, 31.489], radius: 3.0}
      - {center: [35.347, 18.223, 15.261], radius: 3.0}
      - {center: [31.521, 20.211, 33.379], radius: 3.0}
      - {center: [45.861, 14.632, 22.921], radius: 3.0}
      - {center: [28.33, 20.18, 20.285], radius: 3.0}
      - {center: [39.615, 16.89, 34.621], radius: 3.0}
      - {center: [40.236, 15.524, 16.188], radius: 3.0}
      - {center: [27.867, 20.122, 29.071], radius: 3.0}
      - {center: [45.201, 14.037, 28.488], radius: 3.0}
      - {center: [31.784, 17.729, 16.588], radius: 3.0}
      - {center: [34.064, 17.661, 34.676], radius: 3.0}
      - {center: [43.783, 13.42, 19.953], radius: 3.0}
      - {center: [27.038, 19.027, 23.681], radius: 3.0}
      - {center: [41.751, 14.318, 32.809], radius: 3.0}
      - {center: [36.502, 15.0, 15.783], radius: 3.0}
      - {center: [29.442, 17.967, 31.749], radius: 3.0}
      - {center: [44.721, 12.271, 25.194], radius: 3.0}
      - {center: [29.09, 17.003, 19.1], radius: 3.0}
      - {center: [36.692, 15.006, 34.489], radius: 3.0}
      - {center: [40.706, 12.598, 18.023], radius: 3.0}
      - {center: [27.162, 17.394, 27.007], radius: 3.0}
      - {center: [42.763, 12.077, 30.058], radius: 3.0}
      - {center: [33.033, 14.462, 16.862], radius: 3.0}
      - {center: [31.75, 15.501, 33.14], radius: 3.0}
    oracle: {waypoints: [[35.014, 7.683, 26.084], [41.75, 7.25, 33.25], [44.25, 10.25, 35.75], [45.25, 11.25, 36.25], [47.25, 15.75, 36.25], [47.25, 22.25, 36.25], [47.25, 23.75, 35.25], [47.25, 28.75, 30.75], [44.625, 36.233, 24.633]], planned_length: 45.9504, driven_length: 45.8731, optimal_time: 15.291, step_limit: 92, oracle_steps: 59, min_clearance: 2.1736, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5276, average_visibility: 6.1848, dispersion: 2.5658, characteristic_dimension: 5.6454, tortuosity: 1.5236, trap_depth: 14.1113, score: 0.5589}
  - name: bowl-hard-045
    dim: 3
    family: bowl
    tier: hard
    step_limit: 100
    start: {position: [44.695, 12.849, 26.021], heading: 1.869, pitch: 0.0}
    target: {center: [21.984, 36.768, 33.321], radius: 2.0}
    obstacles:
      - {center: [30.974, 26.752, 31.243], radius: 3.0}
      - {center: [33.833, 28.95, 31.97], radius: 3.0}
      - {center: [30.984, 27.203, 27.869], radius: 3.0}
      - {center: [31.812, 25.785, 34.126], radius: 3.0}
      - {center: [35.011, 30.099, 28.979], radius: 3.0}
      - {center: [29.209, 24.204, 29.277], radius: 3.0}
      - {center: [35.227, 27.917, 34.875], radius: 3.0}
      - {center: [32.989, 28.37, 25.459], radius: 3.0}
      - {center: [30.147, 22.867, 33.69], radius: 3.0}
      - {center: [37.601, 30.39, 31.264], radius: 3.0}
      - {center: [29.719, 24.294, 25.753], radius: 3.0}
      - {center: [34.213, 24.918, 36.725], radius: 3.0}
      - {center: [36.368, 30.029, 25.715], radius: 3.0}
      - {center: [28.754, 21.023, 30.575], radius: 3.0}
      - {center: [38.546, 28.746, 34.768], radius: 3.0}
      - {center: [32.264, 26.053, 23.084], radius: 3.0}
      - {center: [31.937, 21.449, 36.188], radius: 3.0}
      - {center: [39.535, 30.713, 28.509], radius: 3.0}
      - {center: [28.914, 21.037, 26.207], radius: 3.0}
      - {center: [37.474, 25.415, 37.529], radius: 3.0}
      - {center: [36.151, 28.377, 22.741], radius: 3.0}
      - {center: [29.751, 18.864, 33.04], radius: 3.0}
      - {center: [41.213, 29.544, 32.741], radius: 3.0}
      - {center: [31.146, 22.848, 22.396], radius: 3.0}
      - {center: [34.896, 21.344, 38.025], radius: 3.0}
      - {center: [40.135, 29.957, 25.139], radius: 3.0}
      - {center: [28.954, 18.117, 28.187], radius: 3.0}
      - {center: [40.764, 26.443, 36.682], radius: 3.0}
      - {center: [35.083, 25.62, 20.739], radius: 3.0}
      - {center: [31.979, 17.825, 35.66], radius: 3.0}
      - {center: [42.885, 29.753, 29.545], radius: 3.0}
      - {center: [30.31, 19.427, 23.29], radius: 3.0}
      - {center: [38.407, 22.133, 38.652], radius: 3.0}
      - {center: [39.638, 28.084, 22.02], radius: 3.0}
      - {center: [30.085, 15.984, 30.978], radius: 3.0}
      - {center: [43.508, 27.398, 34.378], radius: 3.0}
      - {center: [33.755, 22.198, 20.109], radius: 3.0}
      - {center: [35.132, 17.851, 37.671], radius: 3.0}
      - {center: [43.432, 29.03, 25.901], radius: 3.0}
      - {center: [30.237, 16.343, 25.455], radius: 3.0}
      - {center: [41.893, 23.342, 37.824], radius: 3.0}
      - {center: [38.423, 25.249, 19.813], radius: 3.0}
      - {center: [32.315, 14.872, 33.85], radius: 3.0}
      - {center: [45.321, 27.782, 31.047], radius: 3.0}
      - {center: [32.723, 18.613, 20.934], radius: 3.0}
      - {center: [38.768, 18.688, 38.529], radius: 3.0}
      - {center: [42.962, 27.257, 22.534], radius: 3.0}
      - {center: [31.204, 14.022, 28.357], radius: 3.0}
      - {center: [44.838, 24.457, 35.619], radius: 3.0}
      - {center: [36.979, 21.793, 18.931], radius: 3.0}
      - {center: [35.427, 14.781, 36.115], radius: 3.0}
      - {center: [46.045, 27.259, 27.301], radius: 3.0}
      - {center: [32.443, 15.366, 22.986], radius: 3.0}
      - {center: [42.369, 19.926, 37.965], radius: 3.0}
      - {center: [41.793, 24.546, 20.067], radius: 3.0}
      - {center: [33.252, 12.705, 31.332], radius: 3.0}
      - {center: [46.864, 25.008, 32.404], radius: 3.0}
      - {center: [35.829, 18.178, 19.488], radius: 3.0}
      - {center: [39.017, 15.494, 37.237], radius: 3.0}
      - {center: [45.758, 25.692, 23.828], radius: 3.0}
      - {center: [33.197, 12.878, 25.773], radius: 3.0}
      - {center: [45.433, 21.072, 36.026], radius: 3.0}
      - {center: [40.393, 21.212, 18.924], radius: 3.0}
      - {center: [36.184, 12.412, 33.701], radius: 3.0}
      - {center: [47.796, 24.648, 28.771], radius: 3.0}
      - {center: [35.435, 14.902, 21.28], radius: 3.0}
      - {center: [42.572, 16.611, 36.924], radius: 3.0}
      - {center: [44.764, 23.176, 21.268], radius: 3.0}
      - {center: [35.046, 11.408, 28.631], radius: 3.0}
      - {center: [47.56, 21.642, 33.064], radius: 3.0}
      - {center: [39.3, 17.722, 19.248], radius: 3.0}
      - {center: [39.598, 12.936, 34.891], radius: 3.0}
    oracle: {waypoints: [[44.695, 12.849, 26.021], [38.75, 7.75, 31.25], [35.25, 6.75, 32.25], [30.75, 7.75, 33.25], [21.75, 17.75, 33.25], [21.984, 36.768, 33.321]], planned_length: 50.3824, driven_length: 49.862, optimal_time: 16.6207, step_limit: 100, oracle_steps: 59, min_clearance: 2.3333, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.6996, dispersion: 1.3793, characteristic_dimension: 9.6224, tortuosity: 1.4914, trap_depth: 13.2341, score: 0.46}
  - name: bowl-hard-046
    dim: 3
    family: bowl
    tier: hard
    step_limit: 95
    start: {position: [36.589, 9.651, 40.199], heading: 2.241, pitch: 0.0}
    target: {center: [7.728, 22.93, 39.01], radius: 2.0}
    obstacles:
      - {center: [17.825, 19.945, 40.767], radius: 3.0}
      - {center: [17.957, 19.407, 37.13], radius: 3.0}
      - {center: [16.805, 16.803, 41.589], radius: 3.0}
      - {center: [19.653, 22.338, 39.829], radius: 3.0}
      - {center: [17.163, 16.135, 36.563], radius: 3.0}
      - {center: [18.367, 18.941, 44.255], radius: 3.0}
      - {center: [20.172, 21.612, 35.832], radius: 3.0}
      - {center: [16.604, 13.752, 40.232], radius: 3.0}
      - {center: [20.85, 22.727, 42.974], radius: 3.0}
      - {center: [18.934, 17.241, 33.795], radius: 3.0}
      - {center: [17.896, 15.489, 44.998], radius: 3.0}
      - {center: [22.276, 23.867, 37.815], radius: 3.0}
      - {center: [17.371, 12.61, 36.72], radius: 3.0}
      - {center: [20.835, 20.483, 46.138], radius: 3.0}
      - {center: [21.476, 20.202, 32.999], radius: 3.0}
      - {center: [17.503, 11.961, 42.976], radius: 3.0}
      - {center: [23.518, 24.427, 41.77], radius: 3.0}
      - {center: [19.28, 13.943, 33.13], radius: 3.0}
      - {center: [20.045, 16.391, 47.453], radius: 3.0}
      - {center: [23.987, 23.339, 34.93], radius: 3.0}
      - {center: [17.934, 10.037, 38.884], radius: 3.0}
      - {center: [23.603, 22.494, 45.969], radius: 3.0}
      - {center: [22.035, 17.271, 31.279], radius: 3.0}
      - {center: [19.198, 11.925, 45.996], radius: 3.0}
      - {center: [25.725, 24.999, 39.136], radius: 3.0}
      - {center: [19.55, 10.645, 34.287], radius: 3.0}
      - {center: [22.74, 18.359, 48.597], radius: 3.0}
      - {center: [24.972, 21.247, 32.237], radius: 3.0}
      - {center: [19.046, 8.745, 42.022], radius: 3.0}
      - {center: [26.26, 24.118, 44.178], radius: 3.0}
      - {center: [22.226, 13.673, 31.017], radius: 3.0}
      - {center: [21.545, 13.254, 48.431], radius: 3.0}
      - {center: [27.323, 24.195, 35.95], radius: 3.0}
      - {center: [20.091, 8.057, 36.835], radius: 3.0}
      - {center: [25.632, 20.62, 48.21], radius: 3.0}
      - {center: [25.397, 18.023, 30.457], radius: 3.0}
      - {center: [20.797, 8.854, 45.307], radius: 3.0}
      - {center: [28.516, 24.77, 41.268], radius: 3.0}
      - {center: [22.384, 10.141, 32.28], radius: 3.0}
      - {center: [24.337, 15.445, 49.696], radius: 3.0}
      - {center: [28.287, 22.037, 33.0], radius: 3.0}
      - {center: [21.135, 6.636, 40.193], radius: 3.0}
      - {center: [28.399, 22.479, 46.381], radius: 3.0}
      - {center: [25.509, 14.236, 30.028], radius: 3.0}
      - {center: [23.142, 10.202, 48.006], radius: 3.0}
      - {center: [30.196, 24.13, 37.888], radius: 3.0}
      - {center: [22.812, 7.308, 34.829], radius: 3.0}
      - {center: [27.301, 17.879, 49.506], radius: 3.0}
      - {center: [28.727, 18.819, 30.943], radius: 3.0}
      - {center: [22.792, 6.56, 43.664], radius: 3.0}
      - {center: [30.771, 23.388, 43.489], radius: 3.0}
      - {center: [25.597, 10.532, 31.076], radius: 3.0}
      - {center: [25.915, 12.377, 49.557], radius: 3.0}
      - {center: [31.259, 22.17, 34.75], radius: 3.0}
      - {center: [23.735, 5.623, 38.162], radius: 3.0}
      - {center: [30.139, 19.915, 47.9], radius: 3.0}
      - {center: [28.858, 15.05, 30.222], radius: 3.0}
      - {center: [25.037, 7.707, 46.554], radius: 3.0}
      - {center: [32.574, 23.015, 40.132], radius: 3.0}
      - {center: [25.952, 7.521, 33.401], radius: 3.0}
      - {center: [28.859, 14.796, 49.66], radius: 3.0}
      - {center: [31.799, 19.15, 32.502], radius: 3.0}
      - {center: [25.272, 5.282, 41.612], radius: 3.0}
      - {center: [32.584, 20.998, 45.227], radius: 3.0}
      - {center: [28.966, 11.361, 30.983], radius: 3.0}
      - {center: [27.713, 9.687, 48.29], radius: 3.0}
      - {center: [33.754, 21.31, 37.019], radius: 3.0}
      - {center: [26.809, 5.672, 36.518], radius: 3.0}
      - {center: [31.675, 16.807, 48.328], radius: 3.0}
      - {center: [32.026, 15.575, 31.615], radius: 3.0}
      - {center: [27.407, 6.186, 44.46], radius: 3.0}
      - {center: [34.442, 20.766, 42.09], radius: 3.0}
    oracle: {waypoints: [[36.589, 9.651, 40.199], [31.25, 3.75, 33.75], [28.75, 3.25, 31.25], [27.25, 3.25, 29.75], [24.75, 3.25, 29.75], [20.75, 7.25, 27.75], [18.75, 9.25, 27.75], [14.75, 13.25, 29.75], [7.728, 22.93, 39.01]], planned_length: 48.3881, driven_length: 47.272, optimal_time: 15.7573, step_limit: 95, oracle_steps: 60, min_clearance: 2.1821, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.4809, dispersion: 2.0991, characteristic_dimension: 6.4161, tortuosity: 1.522, trap_depth: 14.071, score: 0.5311}
  - name: bowl-hard-047
    dim: 3
    family: bowl
    tier: hard
    step_limit: 97
    start: {position: [14.35, 7.471, 26.66], heading: 0.699, pitch: 0.0}
    target: {center: [34.852, 32.358, 21.635], radius: 2.0}
    obstacles:
      - {center: [27.232, 22.355, 24.515], radius: 3.0}
      - {center: [29.712, 19.834, 23.5], radius: 3.0}
      - {center: [25.615, 22.537, 21.525], radius: 3.0}
      - {center: [28.231, 21.276, 27.306], radius: 3.0}
      - {center: [28.997, 18.953, 20.28], radius: 3.0}
      - {center: [23.854, 23.789, 24.601], radius: 3.0}
      - {center: [30.726, 18.194, 26.282], radius: 3.0}
      - {center: [25.34, 20.82, 18.667], radius: 3.0}
      - {center: [25.463, 22.498, 28.83], radius: 3.0}
      - {center: [30.832, 16.354, 21.657], radius: 3.0}
      - {center: [21.909, 23.427, 21.638], radius: 3.0}
      - {center: [29.3, 18.678, 29.625], radius: 3.0}
      - {center: [27.162, 17.722, 17.521], radius: 3.0}
      - {center: [22.014, 23.712, 27.536], radius: 3.0}
      - {center: [31.662, 15.045, 25.326], radius: 3.0}
      - {center: [22.012, 21.276, 18.167], radius: 3.0}
      - {center: [25.97, 20.426, 31.457], radius: 3.0}
      - {center: [29.669, 14.593, 19.015], radius: 3.0}
      - {center: [19.478, 23.717, 23.977], radius: 3.0}
      - {center: [30.499, 15.501, 29.605], radius: 3.0}
      - {center: [24.068, 17.797, 16.092], radius: 3.0}
      - {center: [21.826, 22.312, 30.656], radius: 3.0}
      - {center: [31.381, 12.603, 22.914], radius: 3.0}
      - {center: [18.92, 21.924, 19.588], radius: 3.0}
      - {center: [27.26, 17.419, 32.655], radius: 3.0}
      - {center: [27.144, 14.01, 16.653], radius: 3.0}
      - {center: [18.298, 23.166, 27.255], radius: 3.0}
      - {center: [31.158, 12.437, 27.941], radius: 3.0}
      - {center: [20.571, 18.512, 16.187], radius: 3.0}
      - {center: [22.752, 19.859, 33.112], radius: 3.0}
      - {center: [29.841, 11.1, 20.011], radius: 3.0}
      - {center: [16.613, 22.203, 22.381], radius: 3.0}
      - {center: [28.614, 14.045, 32.294], radius: 3.0}
      - {center: [23.759, 14.334, 15.268], radius: 3.0}
      - {center: [18.336, 21.626, 30.609], radius: 3.0}
      - {center: [30.848, 9.954, 25.204], radius: 3.0}
      - {center: [17.318, 19.333, 17.805], radius: 3.0}
      - {center: [24.27, 16.674, 34.353], radius: 3.0}
      - {center: [27.178, 10.585, 17.416], radius: 3.0}
      - {center: [15.398, 21.732, 25.916], radius: 3.0}
      - {center: [29.449, 10.813, 30.518], radius: 3.0}
      - {center: [20.064, 15.19, 15.259], radius: 3.0}
      - {center: [19.351, 19.15, 33.31], radius: 3.0}
      - {center: [29.384, 8.342, 22.075], radius: 3.0}
      - {center: [14.818, 19.783, 20.659], radius: 3.0}
      - {center: [25.81, 13.176, 34.137], radius: 3.0}
      - {center: [23.73, 10.907, 15.768], radius: 3.0}
      - {center: [15.334, 20.321, 29.487], radius: 3.0}
      - {center: [29.347, 8.153, 27.746], radius: 3.0}
      - {center: [16.625, 16.13, 16.706], radius: 3.0}
      - {center: [20.92, 15.979, 34.828], radius: 3.0}
      - {center: [26.838, 7.687, 19.261], radius: 3.0}
      - {center: [13.385, 19.497, 24.222], radius: 3.0}
      - {center: [26.835, 9.825, 32.544], radius: 3.0}
      - {center: [19.987, 11.746, 15.472], radius: 3.0}
      - {center: [16.226, 17.991, 32.412], radius: 3.0}
      - {center: [28.107, 6.351, 24.589], radius: 3.0}
      - {center: [13.932, 16.702, 19.375], radius: 3.0}
      - {center: [22.511, 12.497, 34.903], radius: 3.0}
      - {center: [23.512, 7.863, 17.389], radius: 3.0}
      - {center: [13.097, 18.276, 27.822], radius: 3.0}
      - {center: [26.926, 7.041, 29.955], radius: 3.0}
      - {center: [16.497, 12.67, 16.633], radius: 3.0}
      - {center: [17.675, 14.964, 34.151], radius: 3.0}
      - {center: [25.778, 5.51, 21.748], radius: 3.0}
      - {center: [12.312, 16.534, 22.758], radius: 3.0}
      - {center: [23.582, 9.164, 33.588], radius: 3.0}
      - {center: [19.889, 8.56, 16.884], radius: 3.0}
      - {center: [13.779, 16.123, 30.763], radius: 3.0}
      - {center: [25.859, 5.135, 26.981], radius: 3.0}
      - {center: [13.773, 13.214, 19.035], radius: 3.0}
      - {center: [19.137, 11.626, 34.41], radius: 3.0}
    oracle: {waypoints: [[14.35, 7.471, 26.66], [8.25, 14.75, 26.25], [7.75, 18.25, 26.25], [7.75, 20.75, 23.75], [9.25, 22.75, 22.25], [18.75, 32.25, 21.75], [34.852, 32.358, 21.635]], planned_length: 49.0395, driven_length: 48.4445, optimal_time: 16.1482, step_limit: 97, oracle_steps: 63, min_clearance: 2.6214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.7177, dispersion: 1.2896, characteristic_dimension: 9.5576, tortuosity: 1.5027, trap_depth: 13.5996, score: 0.4595}
  - name: bowl-hard-048
    dim: 3
    family: bowl
    tier: hard
    step_limit: 96
    start: {position: [34.708, 41.999, 7.343], heading: -2.252, pitch: 0.0}
    target: {center: [7.36, 26.838, 14.002], radius: 2.0}
    obstacles:
      - {center: [18.862, 32.497, 12.402], radius: 3.0}
      - {center: [17.141, 35.552, 11.288], radius: 3.0}
      - {center: [19.335, 31.164, 9.305], radius: 3.0}
      - {center: [19.171, 34.365, 14.924], radius: 3.0}
      - {center: [17.077, 35.487, 7.875], radius: 3.0}
      - {center: [21.452, 29.909, 12.145], radius: 3.0}
      - {center: [17.614, 37.931, 13.647], radius: 3.0}
      - {center: [19.256, 32.091, 6.093], radius: 3.0}
      - {center: [21.725, 32.466, 16.086], radius: 3.0}
      - {center: [16.692, 38.797, 8.832], radius: 3.0}
      - {center: [22.402, 28.946, 8.85], radius: 3.0}
      - {center: [19.761, 37.549, 16.594], radius: 3.0}
      - {center: [18.269, 35.389, 4.549], radius: 3.0}
      - {center: [24.026, 29.799, 14.463], radius: 3.0}
      - {center: [17.496, 40.968, 12.074], radius: 3.0}
      - {center: [21.937, 30.3, 5.024], radius: 3.0}
      - {center: [22.744, 35.013, 18.069], radius: 3.0}
      - {center: [17.49, 39.46, 5.613], radius: 3.0}
      - {center: [25.204, 28.167, 10.584], radius: 3.0}
      - {center: [19.704, 40.881, 15.945], radius: 3.0}
      - {center: [20.578, 33.865, 2.558], radius: 3.0}
      - {center: [25.603, 31.558, 16.943], radius: 3.0}
      - {center: [17.793, 42.628, 9.071], radius: 3.0}
      - {center: [24.933, 28.776, 5.857], radius: 3.0}
      - {center: [22.924, 38.448, 18.625], radius: 3.0}
      - {center: [19.214, 38.58, 2.69], radius: 3.0}
      - {center: [27.444, 28.804, 13.233], radius: 3.0}
      - {center: [19.589, 43.605, 13.672], radius: 3.0}
      - {center: [23.51, 31.882, 2.081], radius: 3.0}
      - {center: [26.316, 34.58, 18.751], radius: 3.0}
      - {center: [18.765, 42.864, 5.599], radius: 3.0}
      - {center: [27.767, 28.137, 8.039], radius: 3.0}
      - {center: [22.686, 41.956, 17.635], radius: 3.0}
      - {center: [21.717, 36.726, 0.745], radius: 3.0}
      - {center: [28.935, 30.819, 15.942], radius: 3.0}
      - {center: [19.826, 45.233, 10.349], radius: 3.0}
      - {center: [26.655, 30.175, 3.111], radius: 3.0}
      - {center: [26.363, 38.272, 19.347], radius: 3.0}
      - {center: [20.52, 41.828, 2.447], radius: 3.0}
      - {center: [30.092, 28.734, 10.944], radius: 3.0}
      - {center: [22.433, 44.879, 15.25], radius: 3.0}
      - {center: [24.747, 34.521, 0.168], radius: 3.0}
      - {center: [29.652, 33.941, 17.991], radius: 3.0}
      - {center: [20.695, 45.555, 6.651], radius: 3.0}
      - {center: [29.625, 29.318, 5.357], radius: 3.0}
      - {center: [26.043, 41.991, 18.498], radius: 3.0}
      - {center: [22.999, 39.903, 0.243], radius: 3.0}
      - {center: [31.7, 30.633, 13.869], radius: 3.0}
      - {center: [22.531, 46.741, 11.888], radius: 3.0}
      - {center: [27.969, 32.603, 1.032], radius: 3.0}
      - {center: [29.733, 37.69, 18.861], radius: 3.0}
      - {center: [22.324, 44.652, 3.281], radius: 3.0}
      - {center: [32.094, 29.669, 8.291], radius: 3.0}
      - {center: [25.715, 45.128, 16.292], radius: 3.0}
      - {center: [32.548, 33.616, 16.141], radius: 3.0}
      - {center: [23.252, 47.317, 8.161], radius: 3.0}
      - {center: [31.017, 31.527, 3.096], radius: 3.0}
      - {center: [29.451, 41.466, 18.3], radius: 3.0}
      - {center: [24.671, 42.866, 0.852], radius: 3.0}
      - {center: [33.85, 31.314, 11.248], radius: 3.0}
      - {center: [25.734, 47.21, 13.109], radius: 3.0}
      - {center: [32.758, 37.229, 17.232], radius: 3.0}
      - {center: [24.737, 46.661, 4.76], radius: 3.0}
      - {center: [33.56, 31.666, 5.855], radius: 3.0}
      - {center: [29.162, 44.656, 16.368], radius: 3.0}
      - {center: [34.835, 34.058, 13.539], radius: 3.0}
      - {center: [26.391, 47.981, 9.56], radius: 3.0}
      - {center: [32.178, 34.558, 1.763], radius: 3.0}
      - {center: [32.602, 40.86, 16.855], radius: 3.0}
    oracle: {waypoints: [[34.708, 41.999, 7.343], [38.75, 32.25, 8.75], [38.75, 28.75, 8.75], [35.75, 25.75, 10.75], [31.25, 23.25, 13.25], [24.75, 23.25, 13.25], [7.36, 26.838, 14.002]], planned_length: 48.8325, driven_length: 47.7997, optimal_time: 15.9332, step_limit: 96, oracle_steps: 56, min_clearance: 2.6101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.6273, dispersion: 1.3503, characteristic_dimension: 9.5168, tortuosity: 1.5274, trap_depth: 14.0116, score: 0.4655}
  - name: bowl-hard-049
    dim: 3
    family: bowl
    tier: hard
    step_limit: 99
    start: {position: [7.611, 6.559, 19.676], heading: 0.387, pitch: 0.0}
    target: {center: [39.193, 5.447, 10.213], radius: 2.0}
    obstacles:
      - {center: [26.478, 7.136, 12.336], radius: 3.0}
      - {center: [27.17, 5.512, 15.564], radius: 3.0}
      - {center: [25.454, 4.331, 10.701], radius: 3.0}
      - {center: [26.502, 9.601, 14.304], radius: 3.0}
      - {center: [26.307, 2.224, 15.247], radius: 3.0}
      - {center: [24.498, 7.683, 9.295], radius: 3.0}
      - {center: [26.891, 7.857, 17.989], radius: 3.0}
      - {center: [24.457, 1.21, 11.373], radius: 3.0}
      - {center: [24.806, 11.482, 12.054], radius: 3.0}
      - {center: [26.26, 2.96, 18.635], radius: 3.0}
      - {center: [22.896, 4.815, 7.916], radius: 3.0}
      - {center: [25.76, 11.3, 17.44], radius: 3.0}
      - {center: [22.738, 10.64, 8.883], radius: 3.0}
      - {center: [25.955, 6.249, 20.861], radius: 3.0}
      - {center: [22.007, 0.987, 9.031], radius: 3.0}
      - {center: [23.876, 13.617, 14.51], radius: 3.0}
      - {center: [24.492, 0.088, 18.882], radius: 3.0}
      - {center: [20.896, 7.292, 6.761], radius: 3.0}
      - {center: [24.96, 10.59, 20.662], radius: 3.0}
      - {center: [21.58, 13.427, 10.502], radius: 3.0}
      - {center: [24.514, 3.421, 22.196], radius: 3.0}
      - {center: [19.728, 2.672, 7.039], radius: 3.0}
      - {center: [23.163, 14.127, 17.882], radius: 3.0}
      - {center: [19.389, 10.455, 7.169], radius: 3.0}
      - {center: [23.891, 8.32, 23.173], radius: 3.0}
      - {center: [20.793, 15.297, 13.467], radius: 3.0}
      - {center: [22.599, 0.365, 21.973], radius: 3.0}
      - {center: [17.794, 5.584, 6.05], radius: 3.0}
      - {center: [22.404, 13.035, 21.285], radius: 3.0}
      - {center: [18.323, 13.432, 9.072], radius: 3.0}
      - {center: [22.426, 5.168, 24.463], radius: 3.0}
      - {center: [17.072, 0.501, 7.87], radius: 3.0}
      - {center: [20.165, 15.802, 17.118], radius: 3.0}
      - {center: [16.286, 9.017, 6.424], radius: 3.0}
      - {center: [21.393, 10.614, 24.007], radius: 3.0}
      - {center: [17.579, 15.533, 12.153], radius: 3.0}
      - {center: [20.528, 1.865, 24.326], radius: 3.0}
      - {center: [15.071, 3.517, 6.647], radius: 3.0}
      - {center: [19.478, 14.817, 20.754], radius: 3.0}
      - {center: [15.193, 12.237, 8.207], radius: 3.0}
      - {center: [20.001, 7.38, 25.55], radius: 3.0}
      - {center: [16.981, 16.309, 15.876], radius: 3.0}
      - {center: [13.486, 7.025, 6.754], radius: 3.0}
      - {center: [18.545, 12.542, 23.715], radius: 3.0}
      - {center: [14.415, 14.592, 11.145], radius: 3.0}
      - {center: [18.182, 4.001, 25.687], radius: 3.0}
      - {center: [12.695, 1.699, 8.371], radius: 3.0}
      - {center: [16.326, 15.609, 19.583], radius: 3.0}
      - {center: [12.314, 10.323, 8.265], radius: 3.0}
      - {center: [17.23, 9.452, 25.501], radius: 3.0}
      - {center: [13.784, 15.619, 14.728], radius: 3.0}
      - {center: [15.986, 1.179, 24.5], radius: 3.0}
      - {center: [11.034, 5.063, 8.243], radius: 3.0}
      - {center: [15.422, 13.607, 22.609], radius: 3.0}
      - {center: [11.461, 12.739, 10.945], radius: 3.0}
      - {center: [15.482, 6.222, 25.855], radius: 3.0}
      - {center: [10.622, 0.686, 11.015], radius: 3.0}
      - {center: [13.091, 15.135, 18.282], radius: 3.0}
    oracle: {waypoints: [[7.611, 6.559, 19.676], [11.25, 13.25, 26.25], [12.75, 14.75, 27.75], [18.25, 16.75, 27.75], [24.25, 16.75, 25.25], [26.25, 16.75, 23.25], [30.75, 13.75, 18.75], [39.193, 5.447, 10.213]], planned_length: 49.4738, driven_length: 49.466, optimal_time: 16.4887, step_limit: 99, oracle_steps: 60, min_clearance: 2.268, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5119, average_visibility: 6.6337, dispersion: 1.5946, characteristic_dimension: 9.5266, tortuosity: 1.4998, trap_depth: 13.8039, score: 0.4679}
