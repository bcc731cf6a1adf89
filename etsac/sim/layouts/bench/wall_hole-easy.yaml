layouts:
  - name: wall_hole-easy-000
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 59
    start: {position: [31.959, 37.762, 10.677], heading: -0.891, pitch: 0.0}
    target: {center: [40.988, 9.71, 21.048], radius: 2.0}
    obstacles:
      - {center: [24.557, 11.998, 0.494], radius: 3.0}
      - {center: [23.907, 13.18, 4.26], radius: 3.0}
      - {center: [23.256, 14.363, 8.025], radius: 3.0}
      - {center: [22.606, 15.546, 11.791], radius: 3.0}
      - {center: [21.956, 16.728, 15.556], radius: 3.0}
      - {center: [21.305, 17.911, 19.321], radius: 3.0}
      - {center: [20.655, 19.094, 23.087], radius: 3.0}
      - {center: [20.004, 20.276, 26.852], radius: 3.0}
      - {center: [19.354, 21.459, 30.618], radius: 3.0}
      - {center: [28.331, 13.302, 0.737], radius: 3.0}
      - {center: [27.68, 14.485, 4.502], radius: 3.0}
      - {center: [27.03, 15.667, 8.267], radius: 3.0}
      - {center: [26.38, 16.85, 12.033], radius: 3.0}
      - {center: [25.729, 18.033, 15.798], radius: 3.0}
      - {center: [25.079, 19.215, 19.564], radius: 3.0}
      - {center: [24.428, 20.398, 23.329], radius: 3.0}
      - {center: [23.778, 21.581, 27.094], radius: 3.0}
      - {center: [23.128, 22.763, 30.86], radius: 3.0}
      - {center: [32.105, 14.606, 0.979], radius: 3.0}
      - {center: [31.454, 15.789, 4.744], radius: 3.0}
      - {center: [30.804, 16.971, 8.51], radius: 3.0}
      - {center: [30.153, 18.154, 12.275], radius: 3.0}
      - {center: [29.503, 19.337, 16.04], radius: 3.0}
      - {center: [28.852, 20.519, 19.806], radius: 3.0}
      - {center: [28.202, 21.702, 23.571], radius: 3.0}
      - {center: [27.552, 22.885, 27.337], radius: 3.0}
      - {center: [26.901, 24.068, 31.102], radius: 3.0}
      - {center: [35.878, 15.91, 1.221], radius: 3.0}
      - {center: [35.228, 17.093, 4.986], radius: 3.0}
      - {center: [34.577, 18.276, 8.752], radius: 3.0}
      - {center: [31.976, 23.006, 23.813], radius: 3.0}
      - {center: [31.325, 24.189, 27.579], radius: 3.0}
      - {center: [30.675, 25.372, 31.344], radius: 3.0}
      - {center: [39.652, 17.215, 1.463], radius: 3.0}
      - {center: [39.001, 18.397, 5.229], radius: 3.0}
      - {center: [38.351, 19.58, 8.994], radius: 3.0}
      - {center: [35.099, 25.493, 27.821], radius: 3.0}
      - {center: [34.449, 26.676, 31.586], radius: 3.0}
      - {center: [43.425, 18.519, 1.705], radius: 3.0}
      - {center: [42.775, 19.701, 5.471], radius: 3.0}
      - {center: [42.125, 20.884, 9.236], radius: 3.0}
      - {center: [41.474, 22.067, 13.002], radius: 3.0}
      - {center: [39.523, 25.615, 24.298], radius: 3.0}
      - {center: [38.873, 26.798, 28.063], radius: 3.0}
      - {center: [38.222, 27.98, 31.829], radius: 3.0}
      - {center: [47.199, 19.823, 1.948], radius: 3.0}
      - {center: [46.549, 21.006, 5.713], radius: 3.0}
      - {center: [45.898, 22.188, 9.478], radius: 3.0}
      - {center: [45.248, 23.371, 13.244], radius: 3.0}
      - {center: [44.597, 24.554, 17.009], radius: 3.0}
      - {center: [43.947, 25.736, 20.775], radius: 3.0}
      - {center: [43.297, 26.919, 24.54], radius: 3.0}
      - {center: [42.646, 28.102, 28.305], radius: 3.0}
      - {center: [41.996, 29.284, 32.071], radius: 3.0}
      - {center: [49.672, 23.493, 9.72], radius: 3.0}
      - {center: [49.021, 24.675, 13.486], radius: 3.0}
      - {center: [48.371, 25.858, 17.251], radius: 3.0}
      - {center: [47.721, 27.041, 21.017], radius: 3.0}
      - {center: [47.07, 28.223, 24.782], radius: 3.0}
      - {center: [46.42, 29.406, 28.547], radius: 3.0}
      - {center: [45.769, 30.589, 32.313], radius: 3.0}
      - {center: [49.543, 31.893, 32.555], radius: 3.0}
    oracle: {waypoints: [[31.959, 37.762, 10.677], [40.988, 9.71, 21.048]], planned_length: 31.2409, driven_length: 29.4434, optimal_time: 9.8145, step_limit: 59, oracle_steps: 31, min_clearance: 2.8022, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6578, average_visibility: 6.9021, dispersion: 1.2487, characteristic_dimension: 9.0541, tortuosity: 1.0, trap_depth: 0.0, score: 0.2349}
  - name: wall_hole-easy-001
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [20.423, 40.58, 27.533], heading: -1.218, pitch: 0.0}
    target: {center: [42.144, 15.759, 27.602], radius: 2.0}
    obstacles:
      - {center: [37.675, 32.418, 6.259], radius: 3.0}
      - {center: [34.953, 30.04, 7.972], radius: 3.0}
      - {center: [32.23, 27.662, 9.685], radius: 3.0}
      - {center: [29.507, 25.285, 11.398], radius: 3.0}
      - {center: [26.785, 22.907, 13.111], radius: 3.0}
      - {center: [24.062, 20.529, 14.824], radius: 3.0}
      - {center: [21.34, 18.151, 16.536], radius: 3.0}
      - {center: [18.617, 15.774, 18.249], radius: 3.0}
      - {center: [15.895, 13.396, 19.962], radius: 3.0}
      - {center: [38.959, 33.552, 9.874], radius: 3.0}
      - {center: [36.237, 31.174, 11.587], radius: 3.0}
      - {center: [33.514, 28.796, 13.3], radius: 3.0}
      - {center: [30.791, 26.418, 15.013], radius: 3.0}
      - {center: [28.069, 24.041, 16.725], radius: 3.0}
      - {center: [25.346, 21.663, 18.438], radius: 3.0}
      - {center: [22.624, 19.285, 20.151], radius: 3.0}
      - {center: [19.901, 16.907, 21.864], radius: 3.0}
      - {center: [17.178, 14.53, 23.577], radius: 3.0}
      - {center: [40.243, 34.685, 13.489], radius: 3.0}
      - {center: [37.52, 32.308, 15.202], radius: 3.0}
      - {center: [34.798, 29.93, 16.915], radius: 3.0}
      - {center: [32.075, 27.552, 18.627], radius: 3.0}
      - {center: [29.353, 25.174, 20.34], radius: 3.0}
      - {center: [26.63, 22.797, 22.053], radius: 3.0}
      - {center: [23.908, 20.419, 23.766], radius: 3.0}
      - {center: [21.185, 18.041, 25.479], radius: 3.0}
      - {center: [18.462, 15.663, 27.192], radius: 3.0}
      - {center: [41.527, 35.819, 17.104], radius: 3.0}
      - {center: [38.804, 33.441, 18.816], radius: 3.0}
      - {center: [36.082, 31.064, 20.529], radius: 3.0}
      - {center: [33.359, 28.686, 22.242], radius: 3.0}
      - {center: [25.192, 21.553, 27.381], radius: 3.0}
      - {center: [22.469, 19.175, 29.093], radius: 3.0}
      - {center: [19.746, 16.797, 30.806], radius: 3.0}
      - {center: [42.811, 36.953, 20.718], radius: 3.0}
      - {center: [40.088, 34.575, 22.431], radius: 3.0}
      - {center: [37.366, 32.197, 24.144], radius: 3.0}
      - {center: [23.753, 20.309, 32.708], radius: 3.0}
      - {center: [21.03, 17.931, 34.421], radius: 3.0}
      - {center: [44.095, 38.087, 24.333], radius: 3.0}
      - {center: [41.372, 35.709, 26.046], radius: 3.0}
      - {center: [38.65, 33.331, 27.759], radius: 3.0}
      - {center: [25.037, 21.442, 36.323], radius: 3.0}
      - {center: [22.314, 19.064, 38.036], radius: 3.0}
      - {center: [45.379, 39.22, 27.948], radius: 3.0}
      - {center: [42.656, 36.843, 29.661], radius: 3.0}
      - {center: [39.934, 34.465, 31.373], radius: 3.0}
      - {center: [37.211, 32.087, 33.086], radius: 3.0}
      - {center: [29.043, 24.954, 38.225], radius: 3.0}
      - {center: [26.321, 22.576, 39.938], radius: 3.0}
      - {center: [23.598, 20.198, 41.65], radius: 3.0}
      - {center: [46.663, 40.354, 31.562], radius: 3.0}
      - {center: [43.94, 37.976, 33.275], radius: 3.0}
      - {center: [41.218, 35.599, 34.988], radius: 3.0}
      - {center: [38.495, 33.221, 36.701], radius: 3.0}
      - {center: [35.772, 30.843, 38.414], radius: 3.0}
      - {center: [33.05, 28.465, 40.127], radius: 3.0}
      - {center: [30.327, 26.087, 41.839], radius: 3.0}
      - {center: [27.605, 23.71, 43.552], radius: 3.0}
      - {center: [24.882, 21.332, 45.265], radius: 3.0}
      - {center: [47.947, 41.488, 35.177], radius: 3.0}
      - {center: [45.224, 39.11, 36.89], radius: 3.0}
      - {center: [42.502, 36.732, 38.603], radius: 3.0}
      - {center: [39.779, 34.354, 40.316], radius: 3.0}
      - {center: [37.056, 31.977, 42.028], radius: 3.0}
      - {center: [34.334, 29.599, 43.741], radius: 3.0}
      - {center: [31.611, 27.221, 45.454], radius: 3.0}
      - {center: [28.889, 24.843, 47.167], radius: 3.0}
      - {center: [26.166, 22.466, 48.88], radius: 3.0}
    oracle: {waypoints: [[20.423, 40.58, 27.533], [42.144, 15.759, 27.602]], planned_length: 32.9832, driven_length: 31.3013, optimal_time: 10.4338, step_limit: 63, oracle_steps: 32, min_clearance: 2.696, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.657, average_visibility: 6.9135, dispersion: 0.802, characteristic_dimension: 9.7486, tortuosity: 1.0, trap_depth: 0.0, score: 0.2148}
  - name: wall_hole-easy-002
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [19.882, 6.972, 28.522], heading: 0.749, pitch: 0.0}
    target: {center: [40.828, 34.456, 20.195], radius: 2.0}
    obstacles:
      - {center: [24.63, 16.365, 2.837], radius: 3.0}
      - {center: [27.429, 14.992, 5.344], radius: 3.0}
      - {center: [30.227, 13.619, 7.85], radius: 3.0}
      - {center: [33.025, 12.246, 10.357], radius: 3.0}
      - {center: [35.823, 10.873, 12.864], radius: 3.0}
      - {center: [38.622, 9.5, 15.371], radius: 3.0}
      - {center: [41.42, 8.126, 17.878], radius: 3.0}
      - {center: [44.218, 6.753, 20.385], radius: 3.0}
      - {center: [47.016, 5.38, 22.892], radius: 3.0}
      - {center: [23.014, 18.498, 5.81], radius: 3.0}
      - {center: [25.812, 17.125, 8.316], radius: 3.0}
      - {center: [28.61, 15.752, 10.823], radius: 3.0}
      - {center: [31.409, 14.379, 13.33], radius: 3.0}
      - {center: [34.207, 13.006, 15.837], radius: 3.0}
      - {center: [37.005, 11.632, 18.344], radius: 3.0}
      - {center: [39.803, 10.259, 20.851], radius: 3.0}
      - {center: [42.602, 8.886, 23.357], radius: 3.0}
      - {center: [45.4, 7.513, 25.864], radius: 3.0}
      - {center: [21.397, 20.631, 8.782], radius: 3.0}
      - {center: [24.195, 19.258, 11.289], radius: 3.0}
      - {center: [26.994, 17.885, 13.796], radius: 3.0}
      - {center: [29.792, 16.512, 16.303], radius: 3.0}
      - {center: [32.59, 15.138, 18.81], radius: 3.0}
      - {center: [35.388, 13.765, 21.317], radius: 3.0}
      - {center: [38.187, 12.392, 23.823], radius: 3.0}
      - {center: [40.985, 11.019, 26.33], radius: 3.0}
      - {center: [43.783, 9.646, 28.837], radius: 3.0}
      - {center: [19.781, 22.764, 11.755], radius: 3.0}
      - {center: [22.579, 21.391, 14.262], radius: 3.0}
      - {center: [25.377, 20.018, 16.769], radius: 3.0}
      - {center: [36.57, 14.525, 26.796], radius: 3.0}
      - {center: [39.368, 13.152, 29.303], radius: 3.0}
      - {center: [42.167, 11.779, 31.81], radius: 3.0}
      - {center: [18.164, 24.897, 14.728], radius: 3.0}
      - {center: [20.962, 23.524, 17.235], radius: 3.0}
      - {center: [34.954, 16.658, 29.769], radius: 3.0}
      - {center: [37.752, 15.285, 32.276], radius: 3.0}
      - {center: [40.55, 13.912, 34.783], radius: 3.0}
      - {center: [16.547, 27.029, 17.701], radius: 3.0}
      - {center: [19.346, 25.656, 20.208], radius: 3.0}
      - {center: [22.144, 24.283, 22.715], radius: 3.0}
      - {center: [30.539, 20.164, 30.235], radius: 3.0}
      - {center: [33.337, 18.791, 32.742], radius: 3.0}
      - {center: [36.135, 17.418, 35.249], radius: 3.0}
      - {center: [38.933, 16.045, 37.756], radius: 3.0}
      - {center: [14.931, 29.162, 20.674], radius: 3.0}
      - {center: [17.729, 27.789, 23.18], radius: 3.0}
      - {center: [20.527, 26.416, 25.687], radius: 3.0}
      - {center: [23.326, 25.043, 28.194], radius: 3.0}
      - {center: [26.124, 23.67, 30.701], radius: 3.0}
      - {center: [28.922, 22.297, 33.208], radius: 3.0}
      - {center: [31.72, 20.924, 35.715], radius: 3.0}
      - {center: [34.519, 19.55, 38.222], radius: 3.0}
      - {center: [37.317, 18.177, 40.728], radius: 3.0}
      - {center: [13.314, 31.295, 23.646], radius: 3.0}
      - {center: [16.112, 29.922, 26.153], radius: 3.0}
      - {center: [18.911, 28.549, 28.66], radius: 3.0}
      - {center: [21.709, 27.176, 31.167], radius: 3.0}
      - {center: [24.507, 25.803, 33.674], radius: 3.0}
      - {center: [27.305, 24.43, 36.181], radius: 3.0}
      - {center: [30.104, 23.056, 38.687], radius: 3.0}
      - {center: [32.902, 21.683, 41.194], radius: 3.0}
      - {center: [35.7, 20.31, 43.701], radius: 3.0}
      - {center: [11.698, 33.428, 26.619], radius: 3.0}
      - {center: [14.496, 32.055, 29.126], radius: 3.0}
      - {center: [17.294, 30.682, 31.633], radius: 3.0}
      - {center: [20.092, 29.309, 34.14], radius: 3.0}
      - {center: [22.891, 27.936, 36.647], radius: 3.0}
      - {center: [25.689, 26.562, 39.153], radius: 3.0}
      - {center: [28.487, 25.189, 41.66], radius: 3.0}
      - {center: [31.285, 23.816, 44.167], radius: 3.0}
      - {center: [34.084, 22.443, 46.674], radius: 3.0}
    oracle: {waypoints: [[19.882, 6.972, 28.522], [40.828, 34.456, 20.195]], planned_length: 35.545, driven_length: 34.0687, optimal_time: 11.3562, step_limit: 69, oracle_steps: 35, min_clearance: 2.8964, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6575, average_visibility: 6.9163, dispersion: 0.9444, characteristic_dimension: 8.8249, tortuosity: 1.0, trap_depth: 0.0, score: 0.2317}
  - name: wall_hole-easy-003
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [7.061, 24.111, 21.521], heading: 0.35, pitch: 0.0}
    target: {center: [38.733, 32.911, 18.135], radius: 2.0}
    obstacles:
      - {center: [27.793, 9.427, 31.061], radius: 3.0}
      - {center: [26.867, 13.169, 32.126], radius: 3.0}
      - {center: [25.941, 16.912, 33.191], radius: 3.0}
      - {center: [25.015, 20.655, 34.256], radius: 3.0}
      - {center: [24.089, 24.398, 35.321], radius: 3.0}
      - {center: [23.163, 28.141, 36.386], radius: 3.0}
      - {center: [22.237, 31.883, 37.451], radius: 3.0}
      - {center: [21.311, 35.626, 38.516], radius: 3.0}
      - {center: [20.385, 39.369, 39.581], radius: 3.0}
      - {center: [27.126, 10.352, 27.228], radius: 3.0}
      - {center: [26.2, 14.095, 28.293], radius: 3.0}
      - {center: [25.274, 17.838, 29.357], radius: 3.0}
      - {center: [24.348, 21.581, 30.422], radius: 3.0}
      - {center: [23.422, 25.324, 31.487], radius: 3.0}
      - {center: [22.496, 29.066, 32.552], radius: 3.0}
      - {center: [21.57, 32.809, 33.617], radius: 3.0}
      - {center: [20.644, 36.552, 34.682], radius: 3.0}
      - {center: [19.718, 40.295, 35.747], radius: 3.0}
      - {center: [26.459, 11.278, 23.394], radius: 3.0}
      - {center: [25.533, 15.021, 24.459], radius: 3.0}
      - {center: [24.607, 18.764, 25.524], radius: 3.0}
      - {center: [23.681, 22.507, 26.589], radius: 3.0}
      - {center: [22.755, 26.249, 27.654], radius: 3.0}
      - {center: [21.829, 29.992, 28.719], radius: 3.0}
      - {center: [20.903, 33.735, 29.783], radius: 3.0}
      - {center: [19.977, 37.478, 30.848], radius: 3.0}
      - {center: [19.051, 41.22, 31.913], radius: 3.0}
      - {center: [25.792, 12.204, 19.56], radius: 3.0}
      - {center: [24.866, 15.947, 20.625], radius: 3.0}
      - {center: [23.94, 19.69, 21.69], radius: 3.0}
      - {center: [23.014, 23.432, 22.755], radius: 3.0}
      - {center: [20.236, 34.661, 25.95], radius: 3.0}
      - {center: [19.31, 38.403, 27.015], radius: 3.0}
      - {center: [18.384, 42.146, 28.08], radius: 3.0}
      - {center: [25.125, 13.13, 15.726], radius: 3.0}
      - {center: [24.199, 16.873, 16.791], radius: 3.0}
      - {center: [23.273, 20.615, 17.856], radius: 3.0}
      - {center: [18.643, 39.329, 23.181], radius: 3.0}
      - {center: [17.717, 43.072, 24.246], radius: 3.0}
      - {center: [24.458, 14.056, 11.892], radius: 3.0}
      - {center: [23.532, 17.798, 12.957], radius: 3.0}
      - {center: [22.606, 21.541, 14.022], radius: 3.0}
      - {center: [21.68, 25.284, 15.087], radius: 3.0}
      - {center: [17.976, 40.255, 19.347], radius: 3.0}
      - {center: [17.05, 43.998, 20.412], radius: 3.0}
      - {center: [23.791, 14.981, 8.059], radius: 3.0}
      - {center: [22.865, 18.724, 9.124], radius: 3.0}
      - {center: [21.939, 22.467, 10.189], radius: 3.0}
      - {center: [21.013, 26.21, 11.254], radius: 3.0}
      - {center: [20.087, 29.952, 12.318], radius: 3.0}
      - {center: [19.161, 33.695, 13.383], radius: 3.0}
      - {center: [18.235, 37.438, 14.448], radius: 3.0}
      - {center: [17.309, 41.181, 15.513], radius: 3.0}
      - {center: [16.383, 44.924, 16.578], radius: 3.0}
      - {center: [23.123, 15.907, 4.225], radius: 3.0}
      - {center: [22.197, 19.65, 5.29], radius: 3.0}
      - {center: [21.271, 23.393, 6.355], radius: 3.0}
      - {center: [20.345, 27.135, 7.42], radius: 3.0}
      - {center: [19.42, 30.878, 8.485], radius: 3.0}
      - {center: [18.494, 34.621, 9.55], radius: 3.0}
      - {center: [17.568, 38.364, 10.615], radius: 3.0}
      - {center: [16.642, 42.107, 11.679], radius: 3.0}
      - {center: [15.716, 45.849, 12.744], radius: 3.0}
      - {center: [22.456, 16.833, 0.391], radius: 3.0}
      - {center: [21.53, 20.576, 1.456], radius: 3.0}
      - {center: [20.604, 24.318, 2.521], radius: 3.0}
      - {center: [19.678, 28.061, 3.586], radius: 3.0}
      - {center: [18.752, 31.804, 4.651], radius: 3.0}
      - {center: [17.826, 35.547, 5.716], radius: 3.0}
      - {center: [16.9, 39.29, 6.781], radius: 3.0}
      - {center: [15.974, 43.032, 7.846], radius: 3.0}
      - {center: [15.048, 46.775, 8.911], radius: 3.0}
    oracle: {waypoints: [[7.061, 24.111, 21.521], [38.733, 32.911, 18.135]], planned_length: 33.0457, driven_length: 31.4684, optimal_time: 10.4895, step_limit: 63, oracle_steps: 32, min_clearance: 2.5732, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6574, average_visibility: 6.8731, dispersion: 0.9801, characteristic_dimension: 8.9794, tortuosity: 1.0, trap_depth: 0.0, score: 0.2311}
  - name: wall_hole-easy-004
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [14.01, 36.948, 23.523], heading: -0.309, pitch: 0.0}
    target: {center: [43.653, 24.185, 14.776], radius: 2.0}
    obstacles:
      - {center: [18.853, 10.255, 20.579], radius: 3.0}
      - {center: [20.67, 12.697, 23.175], radius: 3.0}
      - {center: [22.487, 15.138, 25.771], radius: 3.0}
      - {center: [24.304, 17.579, 28.367], radius: 3.0}
      - {center: [26.121, 20.02, 30.964], radius: 3.0}
      - {center: [27.938, 22.461, 33.56], radius: 3.0}
      - {center: [29.755, 24.902, 36.156], radius: 3.0}
      - {center: [31.572, 27.343, 38.752], radius: 3.0}
      - {center: [33.389, 29.784, 41.348], radius: 3.0}
      - {center: [19.205, 13.032, 17.722], radius: 3.0}
      - {center: [21.022, 15.473, 20.318], radius: 3.0}
      - {center: [22.839, 17.914, 22.914], radius: 3.0}
      - {center: [24.656, 20.355, 25.51], radius: 3.0}
      - {center: [26.473, 22.796, 28.106], radius: 3.0}
      - {center: [28.29, 25.238, 30.702], radius: 3.0}
      - {center: [30.107, 27.679, 33.298], radius: 3.0}
      - {center: [31.924, 30.12, 35.894], radius: 3.0}
      - {center: [33.741, 32.561, 38.49], radius: 3.0}
      - {center: [19.558, 15.809, 14.864], radius: 3.0}
      - {center: [21.375, 18.25, 17.46], radius: 3.0}
      - {center: [23.192, 20.691, 20.056], radius: 3.0}
      - {center: [25.009, 23.132, 22.652], radius: 3.0}
      - {center: [28.643, 28.014, 27.845], radius: 3.0}
      - {center: [30.46, 30.455, 30.441], radius: 3.0}
      - {center: [32.277, 32.896, 33.037], radius: 3.0}
      - {center: [34.094, 35.337, 35.633], radius: 3.0}
      - {center: [19.91, 18.586, 12.007], radius: 3.0}
      - {center: [21.727, 21.027, 14.603], radius: 3.0}
      - {center: [23.544, 23.468, 17.199], radius: 3.0}
      - {center: [30.812, 33.232, 27.583], radius: 3.0}
      - {center: [32.629, 35.673, 30.179], radius: 3.0}
      - {center: [34.446, 38.114, 32.775], radius: 3.0}
      - {center: [20.262, 21.362, 9.149], radius: 3.0}
      - {center: [22.079, 23.803, 11.745], radius: 3.0}
      - {center: [23.896, 26.245, 14.341], radius: 3.0}
      - {center: [31.164, 36.009, 24.726], radius: 3.0}
      - {center: [32.981, 38.45, 27.322], radius: 3.0}
      - {center: [34.798, 40.891, 29.918], radius: 3.0}
      - {center: [20.615, 24.139, 6.291], radius: 3.0}
      - {center: [22.432, 26.58, 8.888], radius: 3.0}
      - {center: [24.249, 29.021, 11.484], radius: 3.0}
      - {center: [26.066, 31.462, 14.08], radius: 3.0}
      - {center: [29.7, 36.344, 19.272], radius: 3.0}
      - {center: [31.517, 38.786, 21.868], radius: 3.0}
      - {center: [33.334, 41.227, 24.464], radius: 3.0}
      - {center: [35.151, 43.668, 27.06], radius: 3.0}
      - {center: [20.967, 26.916, 3.434], radius: 3.0}
      - {center: [22.784, 29.357, 6.03], radius: 3.0}
      - {center: [24.601, 31.798, 8.626], radius: 3.0}
      - {center: [26.418, 34.239, 11.222], radius: 3.0}
      - {center: [28.235, 36.68, 13.818], radius: 3.0}
      - {center: [30.052, 39.121, 16.414], radius: 3.0}
      - {center: [31.869, 41.562, 19.01], radius: 3.0}
      - {center: [33.686, 44.003, 21.607], radius: 3.0}
      - {center: [35.503, 46.444, 24.203], radius: 3.0}
      - {center: [21.32, 29.693, 0.576], radius: 3.0}
      - {center: [23.137, 32.134, 3.172], radius: 3.0}
      - {center: [24.954, 34.575, 5.769], radius: 3.0}
      - {center: [26.771, 37.016, 8.365], radius: 3.0}
      - {center: [28.588, 39.457, 10.961], radius: 3.0}
      - {center: [30.405, 41.898, 13.557], radius: 3.0}
      - {center: [32.222, 44.339, 16.153], radius: 3.0}
      - {center: [34.039, 46.78, 18.749], radius: 3.0}
      - {center: [35.856, 49.221, 21.345], radius: 3.0}
      - {center: [23.489, 34.91, 0.315], radius: 3.0}
      - {center: [25.306, 37.351, 2.911], radius: 3.0}
      - {center: [27.123, 39.793, 5.507], radius: 3.0}
      - {center: [28.94, 42.234, 8.103], radius: 3.0}
      - {center: [30.757, 44.675, 10.699], radius: 3.0}
      - {center: [32.574, 47.116, 13.295], radius: 3.0}
      - {center: [34.391, 49.557, 15.891], radius: 3.0}
    oracle: {waypoints: [[14.01, 36.948, 23.523], [43.653, 24.185, 14.776]], planned_length: 33.4382, driven_length: 31.9026, optimal_time: 10.6342, step_limit: 64, oracle_steps: 33, min_clearance: 2.4103, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6566, average_visibility: 6.8199, dispersion: 1.1556, characteristic_dimension: 9.2414, tortuosity: 1.0, trap_depth: 0.0, score: 0.2321}
  - name: wall_hole-easy-005
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [41.64, 21.334, 14.729], heading: 2.32, pitch: 0.0}
    target: {center: [7.836, 32.312, 10.918], radius: 2.0}
    obstacles:
      - {center: [16.962, 12.036, 28.13], radius: 3.0}
      - {center: [17.404, 12.017, 24.154], radius: 3.0}
      - {center: [17.846, 11.997, 20.179], radius: 3.0}
      - {center: [18.288, 11.978, 16.203], radius: 3.0}
      - {center: [18.73, 11.959, 12.228], radius: 3.0}
      - {center: [19.172, 11.939, 8.252], radius: 3.0}
      - {center: [19.614, 11.92, 4.277], radius: 3.0}
      - {center: [20.056, 11.901, 0.301], radius: 3.0}
      - {center: [18.185, 15.842, 28.247], radius: 3.0}
      - {center: [18.627, 15.823, 24.272], radius: 3.0}
      - {center: [19.069, 15.804, 20.296], radius: 3.0}
      - {center: [19.511, 15.785, 16.321], radius: 3.0}
      - {center: [19.953, 15.765, 12.345], radius: 3.0}
      - {center: [20.395, 15.746, 8.37], radius: 3.0}
      - {center: [20.837, 15.727, 4.394], radius: 3.0}
      - {center: [21.279, 15.708, 0.419], radius: 3.0}
      - {center: [19.408, 19.649, 28.365], radius: 3.0}
      - {center: [19.85, 19.63, 24.389], radius: 3.0}
      - {center: [20.292, 19.611, 20.414], radius: 3.0}
      - {center: [20.734, 19.591, 16.438], radius: 3.0}
      - {center: [21.176, 19.572, 12.463], radius: 3.0}
      - {center: [21.618, 19.553, 8.487], radius: 3.0}
      - {center: [22.06, 19.533, 4.512], radius: 3.0}
      - {center: [22.502, 19.514, 0.536], radius: 3.0}
      - {center: [20.631, 23.456, 28.482], radius: 3.0}
      - {center: [21.073, 23.436, 24.507], radius: 3.0}
      - {center: [21.515, 23.417, 20.531], radius: 3.0}
      - {center: [23.283, 23.34, 4.629], radius: 3.0}
      - {center: [23.725, 23.321, 0.654], radius: 3.0}
      - {center: [21.854, 27.262, 28.6], radius: 3.0}
      - {center: [22.296, 27.243, 24.624], radius: 3.0}
      - {center: [22.738, 27.224, 20.649], radius: 3.0}
      - {center: [24.506, 27.147, 4.747], radius: 3.0}
      - {center: [24.948, 27.127, 0.771], radius: 3.0}
      - {center: [23.077, 31.069, 28.717], radius: 3.0}
      - {center: [23.519, 31.05, 24.742], radius: 3.0}
      - {center: [23.961, 31.03, 20.766], radius: 3.0}
      - {center: [25.729, 30.953, 4.864], radius: 3.0}
      - {center: [26.171, 30.934, 0.889], radius: 3.0}
      - {center: [24.3, 34.876, 28.835], radius: 3.0}
      - {center: [24.742, 34.856, 24.859], radius: 3.0}
      - {center: [25.184, 34.837, 20.884], radius: 3.0}
      - {center: [25.626, 34.818, 16.908], radius: 3.0}
      - {center: [26.068, 34.799, 12.933], radius: 3.0}
      - {center: [26.51, 34.779, 8.957], radius: 3.0}
      - {center: [26.952, 34.76, 4.982], radius: 3.0}
      - {center: [27.394, 34.741, 1.007], radius: 3.0}
      - {center: [25.523, 38.682, 28.952], radius: 3.0}
      - {center: [25.965, 38.663, 24.977], radius: 3.0}
      - {center: [26.407, 38.644, 21.001], radius: 3.0}
      - {center: [26.849, 38.624, 17.026], radius: 3.0}
      - {center: [27.291, 38.605, 13.05], radius: 3.0}
      - {center: [27.733, 38.586, 9.075], radius: 3.0}
      - {center: [28.175, 38.567, 5.1], radius: 3.0}
      - {center: [28.617, 38.547, 1.124], radius: 3.0}
      - {center: [26.746, 42.489, 29.07], radius: 3.0}
      - {center: [27.188, 42.47, 25.094], radius: 3.0}
      - {center: [27.63, 42.45, 21.119], radius: 3.0}
      - {center: [28.072, 42.431, 17.143], radius: 3.0}
      - {center: [28.514, 42.412, 13.168], radius: 3.0}
      - {center: [28.956, 42.393, 9.192], radius: 3.0}
      - {center: [29.398, 42.373, 5.217], radius: 3.0}
      - {center: [29.84, 42.354, 1.242], radius: 3.0}
    oracle: {waypoints: [[41.64, 21.334, 14.729], [7.836, 32.312, 10.918]], planned_length: 35.7456, driven_length: 34.0617, optimal_time: 11.3539, step_limit: 69, oracle_steps: 35, min_clearance: 4.9087, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0, average_visibility: 6.9278, dispersion: 1.2222, characteristic_dimension: 10.1042, tortuosity: 1.0, trap_depth: 0.0, score: 0.1468}
  - name: wall_hole-easy-006
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [12.058, 29.668, 35.066], heading: -0.656, pitch: 0.0}
    target: {center: [44.901, 19.417, 39.852], radius: 2.0}
    obstacles:
      - {center: [27.12, 14.057, 17.431], radius: 3.0}
      - {center: [26.259, 13.059, 21.208], radius: 3.0}
      - {center: [25.397, 12.061, 24.984], radius: 3.0}
      - {center: [24.535, 11.063, 28.761], radius: 3.0}
      - {center: [23.673, 10.066, 32.537], radius: 3.0}
      - {center: [22.812, 9.068, 36.314], radius: 3.0}
      - {center: [21.95, 8.07, 40.09], radius: 3.0}
      - {center: [21.088, 7.072, 43.866], radius: 3.0}
      - {center: [20.226, 6.074, 47.643], radius: 3.0}
      - {center: [28.097, 17.746, 18.629], radius: 3.0}
      - {center: [27.236, 16.748, 22.405], radius: 3.0}
      - {center: [26.374, 15.751, 26.182], radius: 3.0}
      - {center: [25.512, 14.753, 29.958], radius: 3.0}
      - {center: [24.65, 13.755, 33.735], radius: 3.0}
      - {center: [23.789, 12.757, 37.511], radius: 3.0}
      - {center: [22.927, 11.759, 41.288], radius: 3.0}
      - {center: [22.065, 10.761, 45.064], radius: 3.0}
      - {center: [21.203, 9.764, 48.841], radius: 3.0}
      - {center: [29.074, 21.436, 19.827], radius: 3.0}
      - {center: [28.213, 20.438, 23.603], radius: 3.0}
      - {center: [27.351, 19.44, 27.38], radius: 3.0}
      - {center: [26.489, 18.442, 31.156], radius: 3.0}
      - {center: [25.627, 17.444, 34.933], radius: 3.0}
      - {center: [24.766, 16.446, 38.709], radius: 3.0}
      - {center: [23.904, 15.449, 42.485], radius: 3.0}
      - {center: [23.042, 14.451, 46.262], radius: 3.0}
      - {center: [30.051, 25.125, 21.024], radius: 3.0}
      - {center: [29.189, 24.127, 24.801], radius: 3.0}
      - {center: [28.328, 23.129, 28.577], radius: 3.0}
      - {center: [24.881, 19.138, 43.683], radius: 3.0}
      - {center: [24.019, 18.14, 47.46], radius: 3.0}
      - {center: [31.028, 28.814, 22.222], radius: 3.0}
      - {center: [30.166, 27.816, 25.999], radius: 3.0}
      - {center: [29.305, 26.819, 29.775], radius: 3.0}
      - {center: [25.858, 22.827, 44.881], radius: 3.0}
      - {center: [24.996, 21.829, 48.657], radius: 3.0}
      - {center: [32.005, 32.504, 23.42], radius: 3.0}
      - {center: [31.143, 31.506, 27.196], radius: 3.0}
      - {center: [30.282, 30.508, 30.973], radius: 3.0}
      - {center: [26.835, 26.516, 46.079], radius: 3.0}
      - {center: [25.973, 25.519, 49.855], radius: 3.0}
      - {center: [32.982, 36.193, 24.618], radius: 3.0}
      - {center: [32.12, 35.195, 28.394], radius: 3.0}
      - {center: [31.258, 34.197, 32.171], radius: 3.0}
      - {center: [30.397, 33.199, 35.947], radius: 3.0}
      - {center: [29.535, 32.201, 39.724], radius: 3.0}
      - {center: [28.673, 31.204, 43.5], radius: 3.0}
      - {center: [27.811, 30.206, 47.276], radius: 3.0}
      - {center: [33.959, 39.882, 25.815], radius: 3.0}
      - {center: [33.097, 38.884, 29.592], radius: 3.0}
      - {center: [32.235, 37.887, 33.368], radius: 3.0}
      - {center: [31.374, 36.889, 37.145], radius: 3.0}
      - {center: [30.512, 35.891, 40.921], radius: 3.0}
      - {center: [29.65, 34.893, 44.698], radius: 3.0}
      - {center: [28.788, 33.895, 48.474], radius: 3.0}
      - {center: [34.936, 43.572, 27.013], radius: 3.0}
      - {center: [34.074, 42.574, 30.79], radius: 3.0}
      - {center: [33.212, 41.576, 34.566], radius: 3.0}
      - {center: [32.351, 40.578, 38.343], radius: 3.0}
      - {center: [31.489, 39.58, 42.119], radius: 3.0}
      - {center: [30.627, 38.582, 45.895], radius: 3.0}
      - {center: [29.765, 37.584, 49.672], radius: 3.0}
    oracle: {waypoints: [[12.058, 29.668, 35.066], [44.901, 19.417, 39.852]], planned_length: 34.7369, driven_length: 33.2612, optimal_time: 11.0871, step_limit: 67, oracle_steps: 34, min_clearance: 4.7966, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0, average_visibility: 6.9436, dispersion: 1.0952, characteristic_dimension: 11.0451, tortuosity: 1.0, trap_depth: 0.0, score: 0.1295}
  - name: wall_hole-easy-007
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 66
    start: {position: [37.425, 14.38, 29.517], heading: 2.889, pitch: 0.0}
    target: {center: [6.192, 22.141, 39.492], radius: 2.0}
    obstacles:
      - {center: [14.85, 2.976, 23.641], radius: 3.0}
      - {center: [15.393, 6.743, 22.411], radius: 3.0}
      - {center: [15.937, 10.51, 21.181], radius: 3.0}
      - {center: [16.48, 14.277, 19.951], radius: 3.0}
      - {center: [17.023, 18.045, 18.721], radius: 3.0}
      - {center: [17.566, 21.812, 17.491], radius: 3.0}
      - {center: [18.11, 25.579, 16.261], radius: 3.0}
      - {center: [18.653, 29.346, 15.031], radius: 3.0}
      - {center: [15.705, 0.188, 28.488], radius: 3.0}
      - {center: [16.249, 3.955, 27.258], radius: 3.0}
      - {center: [16.792, 7.722, 26.028], radius: 3.0}
      - {center: [17.335, 11.49, 24.798], radius: 3.0}
      - {center: [17.878, 15.257, 23.568], radius: 3.0}
      - {center: [18.422, 19.024, 22.338], radius: 3.0}
      - {center: [18.965, 22.791, 21.108], radius: 3.0}
      - {center: [19.508, 26.558, 19.878], radius: 3.0}
      - {center: [20.051, 30.326, 18.648], radius: 3.0}
      - {center: [17.104, 1.167, 32.105], radius: 3.0}
      - {center: [17.647, 4.934, 30.875], radius: 3.0}
      - {center: [18.19, 8.702, 29.645], radius: 3.0}
      - {center: [18.734, 12.469, 28.415], radius: 3.0}
      - {center: [19.277, 16.236, 27.185], radius: 3.0}
      - {center: [19.82, 20.003, 25.955], radius: 3.0}
      - {center: [20.364, 23.771, 24.725], radius: 3.0}
      - {center: [20.907, 27.538, 23.495], radius: 3.0}
      - {center: [21.45, 31.305, 22.265], radius: 3.0}
      - {center: [18.502, 2.147, 35.723], radius: 3.0}
      - {center: [19.046, 5.914, 34.493], radius: 3.0}
      - {center: [19.589, 9.681, 33.263], radius: 3.0}
      - {center: [21.762, 24.75, 28.343], radius: 3.0}
      - {center: [22.305, 28.517, 27.113], radius: 3.0}
      - {center: [22.849, 32.284, 25.883], radius: 3.0}
      - {center: [19.901, 3.126, 39.34], radius: 3.0}
      - {center: [20.444, 6.893, 38.11], radius: 3.0}
      - {center: [20.988, 10.66, 36.88], radius: 3.0}
      - {center: [23.161, 25.729, 31.96], radius: 3.0}
      - {center: [23.704, 29.497, 30.73], radius: 3.0}
      - {center: [24.247, 33.264, 29.5], radius: 3.0}
      - {center: [21.3, 4.105, 42.957], radius: 3.0}
      - {center: [21.843, 7.873, 41.727], radius: 3.0}
      - {center: [22.386, 11.64, 40.497], radius: 3.0}
      - {center: [24.559, 26.709, 35.577], radius: 3.0}
      - {center: [25.103, 30.476, 34.347], radius: 3.0}
      - {center: [25.646, 34.243, 33.117], radius: 3.0}
      - {center: [22.698, 5.085, 46.574], radius: 3.0}
      - {center: [23.241, 8.852, 45.345], radius: 3.0}
      - {center: [23.785, 12.619, 44.115], radius: 3.0}
      - {center: [24.328, 16.386, 42.885], radius: 3.0}
      - {center: [24.871, 20.154, 41.655], radius: 3.0}
      - {center: [25.415, 23.921, 40.425], radius: 3.0}
      - {center: [25.958, 27.688, 39.195], radius: 3.0}
      - {center: [26.501, 31.455, 37.965], radius: 3.0}
      - {center: [27.044, 35.222, 36.735], radius: 3.0}
      - {center: [24.64, 9.831, 48.962], radius: 3.0}
      - {center: [25.183, 13.598, 47.732], radius: 3.0}
      - {center: [25.727, 17.366, 46.502], radius: 3.0}
      - {center: [26.27, 21.133, 45.272], radius: 3.0}
      - {center: [26.813, 24.9, 44.042], radius: 3.0}
      - {center: [27.356, 28.667, 42.812], radius: 3.0}
      - {center: [27.9, 32.435, 41.582], radius: 3.0}
      - {center: [28.443, 36.202, 40.352], radius: 3.0}
      - {center: [27.668, 22.112, 48.889], radius: 3.0}
      - {center: [28.212, 25.879, 47.659], radius: 3.0}
      - {center: [28.755, 29.647, 46.429], radius: 3.0}
      - {center: [29.298, 33.414, 45.199], radius: 3.0}
      - {center: [29.842, 37.181, 43.969], radius: 3.0}
    oracle: {waypoints: [[37.425, 14.38, 29.517], [6.192, 22.141, 39.492]], planned_length: 33.6932, driven_length: 32.6977, optimal_time: 10.8992, step_limit: 66, oracle_steps: 34, min_clearance: 4.7561, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0005, average_visibility: 6.9464, dispersion: 1.0588, characteristic_dimension: 10.35, tortuosity: 1.0, trap_depth: 0.0, score: 0.1392}
  - name: wall_hole-easy-008
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 68
    start: {position: [25.654, 10.485, 21.02], heading: 1.305, pitch: 0.0}
    target: {center: [24.362, 44.112, 30.559], radius: 2.0}
    obstacles:
      - {center: [36.434, 31.235, 6.568], radius: 3.0}
      - {center: [37.458, 30.217, 10.298], radius: 3.0}
      - {center: [38.483, 29.198, 14.028], radius: 3.0}
      - {center: [39.507, 28.179, 17.758], radius: 3.0}
      - {center: [40.532, 27.16, 21.487], radius: 3.0}
      - {center: [41.557, 26.141, 25.217], radius: 3.0}
      - {center: [42.581, 25.123, 28.947], radius: 3.0}
      - {center: [43.606, 24.104, 32.677], radius: 3.0}
      - {center: [44.63, 23.085, 36.407], radius: 3.0}
      - {center: [32.57, 30.818, 7.515], radius: 3.0}
      - {center: [33.595, 29.799, 11.245], radius: 3.0}
      - {center: [34.619, 28.781, 14.975], radius: 3.0}
      - {center: [35.644, 27.762, 18.705], radius: 3.0}
      - {center: [36.668, 26.743, 22.435], radius: 3.0}
      - {center: [37.693, 25.724, 26.165], radius: 3.0}
      - {center: [38.717, 24.705, 29.895], radius: 3.0}
      - {center: [39.742, 23.687, 33.625], radius: 3.0}
      - {center: [40.767, 22.668, 37.354], radius: 3.0}
      - {center: [28.706, 30.401, 8.463], radius: 3.0}
      - {center: [29.731, 29.382, 12.192], radius: 3.0}
      - {center: [30.755, 28.363, 15.922], radius: 3.0}
      - {center: [31.78, 27.345, 19.652], radius: 3.0}
      - {center: [32.805, 26.326, 23.382], radius: 3.0}
      - {center: [33.829, 25.307, 27.112], radius: 3.0}
      - {center: [34.854, 24.288, 30.842], radius: 3.0}
      - {center: [35.878, 23.269, 34.572], radius: 3.0}
      - {center: [36.903, 22.251, 38.302], radius: 3.0}
      - {center: [24.843, 29.984, 9.41], radius: 3.0}
      - {center: [25.867, 28.965, 13.14], radius: 3.0}
      - {center: [26.892, 27.946, 16.87], radius: 3.0}
      - {center: [27.916, 26.927, 20.6], radius: 3.0}
      - {center: [29.965, 24.89, 28.059], radius: 3.0}
      - {center: [30.99, 23.871, 31.789], radius: 3.0}
      - {center: [32.015, 22.852, 35.519], radius: 3.0}
      - {center: [33.039, 21.833, 39.249], radius: 3.0}
      - {center: [20.979, 29.567, 10.357], radius: 3.0}
      - {center: [22.003, 28.548, 14.087], radius: 3.0}
      - {center: [23.028, 27.529, 17.817], radius: 3.0}
      - {center: [27.126, 23.454, 32.737], radius: 3.0}
      - {center: [28.151, 22.435, 36.467], radius: 3.0}
      - {center: [29.175, 21.416, 40.197], radius: 3.0}
      - {center: [17.115, 29.149, 11.305], radius: 3.0}
      - {center: [18.14, 28.131, 15.035], radius: 3.0}
      - {center: [19.164, 27.112, 18.764], radius: 3.0}
      - {center: [23.262, 23.037, 33.684], radius: 3.0}
      - {center: [24.287, 22.018, 37.414], radius: 3.0}
      - {center: [25.312, 20.999, 41.144], radius: 3.0}
      - {center: [13.251, 28.732, 12.252], radius: 3.0}
      - {center: [14.276, 27.713, 15.982], radius: 3.0}
      - {center: [15.3, 26.695, 19.712], radius: 3.0}
      - {center: [16.325, 25.676, 23.442], radius: 3.0}
      - {center: [18.374, 23.638, 30.902], radius: 3.0}
      - {center: [19.399, 22.619, 34.631], radius: 3.0}
      - {center: [20.423, 21.6, 38.361], radius: 3.0}
      - {center: [21.448, 20.582, 42.091], radius: 3.0}
      - {center: [9.388, 28.315, 13.199], radius: 3.0}
      - {center: [10.412, 27.296, 16.929], radius: 3.0}
      - {center: [11.437, 26.277, 20.659], radius: 3.0}
      - {center: [12.461, 25.258, 24.389], radius: 3.0}
      - {center: [13.486, 24.24, 28.119], radius: 3.0}
      - {center: [14.51, 23.221, 31.849], radius: 3.0}
      - {center: [15.535, 22.202, 35.579], radius: 3.0}
      - {center: [16.56, 21.183, 39.309], radius: 3.0}
      - {center: [17.584, 20.164, 43.039], radius: 3.0}
      - {center: [5.524, 27.898, 14.147], radius: 3.0}
      - {center: [6.548, 26.879, 17.877], radius: 3.0}
      - {center: [7.573, 25.86, 21.607], radius: 3.0}
      - {center: [8.598, 24.841, 25.336], radius: 3.0}
      - {center: [9.622, 23.822, 29.066], radius: 3.0}
      - {center: [10.647, 22.804, 32.796], radius: 3.0}
      - {center: [11.671, 21.785, 36.526], radius: 3.0}
      - {center: [12.696, 20.766, 40.256], radius: 3.0}
      - {center: [13.72, 19.747, 43.986], radius: 3.0}
    oracle: {waypoints: [[25.654, 10.485, 21.02], [24.362, 44.112, 30.559]], planned_length: 34.9777, driven_length: 33.8662, optimal_time: 11.2887, step_limit: 68, oracle_steps: 35, min_clearance: 2.4132, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6572, average_visibility: 6.8807, dispersion: 1.0591, characteristic_dimension: 9.0104, tortuosity: 1.0, trap_depth: 0.0, score: 0.2321}
  - name: wall_hole-easy-009
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [38.985, 20.515, 5.865], heading: -2.898, pitch: 0.0}
    target: {center: [6.919, 7.301, 5.085], radius: 2.0}
    obstacles:
      - {center: [28.598, 0.755, 3.701], radius: 3.0}
      - {center: [27.272, 4.077, 1.91], radius: 3.0}
      - {center: [25.947, 7.399, 0.119], radius: 3.0}
      - {center: [27.841, 2.381, 7.276], radius: 3.0}
      - {center: [26.515, 5.703, 5.485], radius: 3.0}
      - {center: [22.539, 15.669, 0.112], radius: 3.0}
      - {center: [28.409, 0.684, 12.643], radius: 3.0}
      - {center: [27.084, 4.006, 10.852], radius: 3.0}
      - {center: [20.457, 20.616, 1.896], radius: 3.0}
      - {center: [19.132, 23.938, 0.105], radius: 3.0}
      - {center: [27.652, 2.31, 16.218], radius: 3.0}
      - {center: [26.327, 5.632, 14.427], radius: 3.0}
      - {center: [21.026, 18.92, 7.263], radius: 3.0}
      - {center: [19.7, 22.242, 5.472], radius: 3.0}
      - {center: [18.375, 25.564, 3.681], radius: 3.0}
      - {center: [17.049, 28.886, 1.89], radius: 3.0}
      - {center: [26.895, 3.936, 19.794], radius: 3.0}
      - {center: [25.57, 7.258, 18.003], radius: 3.0}
      - {center: [24.245, 10.58, 16.211], radius: 3.0}
      - {center: [22.919, 13.902, 14.42], radius: 3.0}
      - {center: [21.594, 17.224, 12.629], radius: 3.0}
      - {center: [20.269, 20.546, 10.838], radius: 3.0}
      - {center: [18.943, 23.868, 9.047], radius: 3.0}
      - {center: [17.618, 27.19, 7.256], radius: 3.0}
      - {center: [16.293, 30.512, 5.465], radius: 3.0}
      - {center: [26.138, 5.562, 23.369], radius: 3.0}
      - {center: [24.813, 8.884, 21.578], radius: 3.0}
      - {center: [23.488, 12.206, 19.787], radius: 3.0}
      - {center: [22.162, 15.528, 17.996], radius: 3.0}
      - {center: [20.837, 18.85, 16.205], radius: 3.0}
      - {center: [19.512, 22.171, 14.414], radius: 3.0}
      - {center: [18.186, 25.493, 12.623], radius: 3.0}
      - {center: [16.861, 28.815, 10.832], radius: 3.0}
      - {center: [15.536, 32.137, 9.041], radius: 3.0}
      - {center: [25.382, 7.187, 26.945], radius: 3.0}
      - {center: [24.056, 10.509, 25.153], radius: 3.0}
      - {center: [22.731, 13.831, 23.362], radius: 3.0}
      - {center: [21.405, 17.153, 21.571], radius: 3.0}
      - {center: [20.08, 20.475, 19.78], radius: 3.0}
      - {center: [18.755, 23.797, 17.989], radius: 3.0}
      - {center: [17.429, 27.119, 16.198], radius: 3.0}
      - {center: [16.104, 30.441, 14.407], radius: 3.0}
      - {center: [14.779, 33.763, 12.616], radius: 3.0}
    oracle: {waypoints: [[38.985, 20.515, 5.865], [6.919, 7.301, 5.085]], planned_length: 34.6907, driven_length: 33.4795, optimal_time: 11.1598, step_limit: 67, oracle_steps: 34, min_clearance: 2.5533, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6568, average_visibility: 6.7104, dispersion: 2.1238, characteristic_dimension: 8.9006, tortuosity: 1.0, trap_depth: 0.0, score: 0.26}
  - name: wall_hole-easy-010
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [35.159, 26.639, 30.102], heading: 2.366, pitch: 0.0}
    target: {center: [7.363, 41.993, 39.145], radius: 2.0}
    obstacles:
      - {center: [24.281, 27.51, 49.432], radius: 3.0}
      - {center: [22.126, 24.737, 47.516], radius: 3.0}
      - {center: [19.971, 21.965, 45.601], radius: 3.0}
      - {center: [17.817, 19.192, 43.685], radius: 3.0}
      - {center: [15.662, 16.419, 41.77], radius: 3.0}
      - {center: [13.507, 13.646, 39.854], radius: 3.0}
      - {center: [28.722, 35.258, 49.926], radius: 3.0}
      - {center: [26.567, 32.486, 48.011], radius: 3.0}
      - {center: [24.412, 29.713, 46.095], radius: 3.0}
      - {center: [22.257, 26.94, 44.18], radius: 3.0}
      - {center: [20.103, 24.167, 42.264], radius: 3.0}
      - {center: [17.948, 21.395, 40.349], radius: 3.0}
      - {center: [15.793, 18.622, 38.434], radius: 3.0}
      - {center: [13.639, 15.849, 36.518], radius: 3.0}
      - {center: [31.008, 40.234, 48.505], radius: 3.0}
      - {center: [28.853, 37.461, 46.59], radius: 3.0}
      - {center: [26.698, 34.688, 44.674], radius: 3.0}
      - {center: [24.543, 31.916, 42.759], radius: 3.0}
      - {center: [18.079, 23.597, 37.013], radius: 3.0}
      - {center: [15.925, 20.825, 35.097], radius: 3.0}
      - {center: [13.77, 18.052, 33.182], radius: 3.0}
      - {center: [31.139, 42.437, 45.169], radius: 3.0}
      - {center: [28.984, 39.664, 43.254], radius: 3.0}
      - {center: [26.829, 36.891, 41.338], radius: 3.0}
      - {center: [16.056, 23.027, 31.761], radius: 3.0}
      - {center: [13.901, 20.255, 29.846], radius: 3.0}
      - {center: [31.27, 44.639, 41.833], radius: 3.0}
      - {center: [29.115, 41.867, 39.917], radius: 3.0}
      - {center: [26.961, 39.094, 38.002], radius: 3.0}
      - {center: [18.342, 28.003, 30.34], radius: 3.0}
      - {center: [16.187, 25.23, 28.425], radius: 3.0}
      - {center: [14.032, 22.457, 26.509], radius: 3.0}
      - {center: [31.401, 46.842, 38.496], radius: 3.0}
      - {center: [29.247, 44.069, 36.581], radius: 3.0}
      - {center: [27.092, 41.297, 34.666], radius: 3.0}
      - {center: [24.937, 38.524, 32.75], radius: 3.0}
      - {center: [20.628, 32.978, 28.919], radius: 3.0}
      - {center: [18.473, 30.205, 27.004], radius: 3.0}
      - {center: [16.318, 27.433, 25.088], radius: 3.0}
      - {center: [14.164, 24.66, 23.173], radius: 3.0}
      - {center: [31.533, 49.045, 35.16], radius: 3.0}
      - {center: [29.378, 46.272, 33.245], radius: 3.0}
      - {center: [27.223, 43.499, 31.329], radius: 3.0}
      - {center: [25.069, 40.726, 29.414], radius: 3.0}
      - {center: [22.914, 37.954, 27.498], radius: 3.0}
      - {center: [20.759, 35.181, 25.583], radius: 3.0}
      - {center: [18.604, 32.408, 23.668], radius: 3.0}
      - {center: [16.45, 29.635, 21.752], radius: 3.0}
      - {center: [14.295, 26.863, 19.837], radius: 3.0}
      - {center: [29.509, 48.475, 29.908], radius: 3.0}
      - {center: [27.355, 45.702, 27.993], radius: 3.0}
      - {center: [25.2, 42.929, 26.078], radius: 3.0}
      - {center: [23.045, 40.156, 24.162], radius: 3.0}
      - {center: [20.89, 37.384, 22.247], radius: 3.0}
      - {center: [18.736, 34.611, 20.331], radius: 3.0}
      - {center: [16.581, 31.838, 18.416], radius: 3.0}
      - {center: [14.426, 29.065, 16.5], radius: 3.0}
      - {center: [27.486, 47.905, 24.657], radius: 3.0}
      - {center: [25.331, 45.132, 22.741], radius: 3.0}
      - {center: [23.176, 42.359, 20.826], radius: 3.0}
      - {center: [21.022, 39.586, 18.91], radius: 3.0}
      - {center: [18.867, 36.814, 16.995], radius: 3.0}
      - {center: [16.712, 34.041, 15.08], radius: 3.0}
      - {center: [14.558, 31.268, 13.164], radius: 3.0}
    oracle: {waypoints: [[35.159, 26.639, 30.102], [7.363, 41.993, 39.145]], planned_length: 33.0172, driven_length: 31.8543, optimal_time: 10.6181, step_limit: 64, oracle_steps: 33, min_clearance: 2.6046, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6573, average_visibility: 6.8406, dispersion: 1.0448, characteristic_dimension: 9.3381, tortuosity: 1.0, trap_depth: 0.0, score: 0.2278}
  - name: wall_hole-easy-011
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [37.743, 38.093, 12.203], heading: -3.052, pitch: 0.0}
    target: {center: [9.836, 21.355, 16.268], radius: 2.0}
    obstacles:
      - {center: [34.087, 12.861, 25.33], radius: 3.0}
      - {center: [33.117, 13.551, 21.512], radius: 3.0}
      - {center: [32.147, 14.242, 17.693], radius: 3.0}
      - {center: [31.176, 14.932, 13.874], radius: 3.0}
      - {center: [30.206, 15.623, 10.056], radius: 3.0}
      - {center: [29.236, 16.313, 6.237], radius: 3.0}
      - {center: [28.265, 17.004, 2.419], radius: 3.0}
      - {center: [32.224, 16.231, 26.413], radius: 3.0}
      - {center: [31.253, 16.921, 22.594], radius: 3.0}
      - {center: [30.283, 17.612, 18.776], radius: 3.0}
      - {center: [29.313, 18.302, 14.957], radius: 3.0}
      - {center: [28.342, 18.993, 11.139], radius: 3.0}
      - {center: [27.372, 19.683, 7.32], radius: 3.0}
      - {center: [26.402, 20.373, 3.501], radius: 3.0}
      - {center: [30.36, 19.601, 27.496], radius: 3.0}
      - {center: [29.39, 20.291, 23.677], radius: 3.0}
      - {center: [28.42, 20.981, 19.859], radius: 3.0}
      - {center: [27.449, 21.672, 16.04], radius: 3.0}
      - {center: [26.479, 22.362, 12.221], radius: 3.0}
      - {center: [25.509, 23.053, 8.403], radius: 3.0}
      - {center: [24.538, 23.743, 4.584], radius: 3.0}
      - {center: [23.568, 24.434, 0.766], radius: 3.0}
      - {center: [28.497, 22.97, 28.579], radius: 3.0}
      - {center: [27.527, 23.661, 24.76], radius: 3.0}
      - {center: [26.556, 24.351, 20.941], radius: 3.0}
      - {center: [25.586, 25.042, 17.123], radius: 3.0}
      - {center: [23.645, 26.422, 9.486], radius: 3.0}
      - {center: [22.675, 27.113, 5.667], radius: 3.0}
      - {center: [21.705, 27.803, 1.848], radius: 3.0}
      - {center: [26.633, 26.34, 29.661], radius: 3.0}
      - {center: [25.663, 27.03, 25.843], radius: 3.0}
      - {center: [24.693, 27.721, 22.024], radius: 3.0}
      - {center: [20.812, 30.483, 6.75], radius: 3.0}
      - {center: [19.841, 31.173, 2.931], radius: 3.0}
      - {center: [24.77, 29.71, 30.744], radius: 3.0}
      - {center: [23.8, 30.4, 26.926], radius: 3.0}
      - {center: [22.829, 31.091, 23.107], radius: 3.0}
      - {center: [18.948, 33.852, 7.832], radius: 3.0}
      - {center: [17.978, 34.543, 4.014], radius: 3.0}
      - {center: [17.007, 35.233, 0.195], radius: 3.0}
      - {center: [22.907, 33.08, 31.827], radius: 3.0}
      - {center: [21.936, 33.77, 28.008], radius: 3.0}
      - {center: [20.966, 34.46, 24.19], radius: 3.0}
      - {center: [17.085, 37.222, 8.915], radius: 3.0}
      - {center: [16.114, 37.913, 5.097], radius: 3.0}
      - {center: [15.144, 38.603, 1.278], radius: 3.0}
      - {center: [21.043, 36.449, 32.91], radius: 3.0}
      - {center: [20.073, 37.14, 29.091], radius: 3.0}
      - {center: [19.102, 37.83, 25.272], radius: 3.0}
      - {center: [18.132, 38.521, 21.454], radius: 3.0}
      - {center: [17.162, 39.211, 17.635], radius: 3.0}
      - {center: [16.192, 39.901, 13.817], radius: 3.0}
      - {center: [15.221, 40.592, 9.998], radius: 3.0}
      - {center: [14.251, 41.282, 6.179], radius: 3.0}
      - {center: [13.281, 41.973, 2.361], radius: 3.0}
      - {center: [19.18, 39.819, 33.992], radius: 3.0}
      - {center: [18.209, 40.509, 30.174], radius: 3.0}
      - {center: [17.239, 41.2, 26.355], radius: 3.0}
      - {center: [16.269, 41.89, 22.537], radius: 3.0}
      - {center: [15.298, 42.581, 18.718], radius: 3.0}
      - {center: [14.328, 43.271, 14.899], radius: 3.0}
      - {center: [13.358, 43.962, 11.081], radius: 3.0}
      - {center: [12.387, 44.652, 7.262], radius: 3.0}
      - {center: [11.417, 45.342, 3.444], radius: 3.0}
    oracle: {waypoints: [[37.743, 38.093, 12.203], [9.836, 21.355, 16.268]], planned_length: 32.7946, driven_length: 31.1596, optimal_time: 10.3865, step_limit: 63, oracle_steps: 32, min_clearance: 2.6357, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6564, average_visibility: 6.863, dispersion: 1.0977, characteristic_dimension: 8.9706, tortuosity: 1.0, trap_depth: 0.0, score: 0.234}
  - name: wall_hole-easy-012
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [9.81, 21.757, 28.906], heading: 0.311, pitch: 0.0}
    target: {center: [41.853, 25.053, 34.212], radius: 2.0}
    obstacles:
      - {center: [29.075, 1.15, 34.422], radius: 3.0}
      - {center: [28.354, 4.235, 36.864], radius: 3.0}
      - {center: [27.632, 7.32, 39.306], radius: 3.0}
      - {center: [26.91, 10.405, 41.748], radius: 3.0}
      - {center: [26.189, 13.49, 44.19], radius: 3.0}
      - {center: [25.467, 16.574, 46.632], radius: 3.0}
      - {center: [24.745, 19.659, 49.074], radius: 3.0}
      - {center: [29.33, 3.665, 31.321], radius: 3.0}
      - {center: [28.608, 6.749, 33.763], radius: 3.0}
      - {center: [27.887, 9.834, 36.205], radius: 3.0}
      - {center: [27.165, 12.919, 38.647], radius: 3.0}
      - {center: [26.444, 16.004, 41.089], radius: 3.0}
      - {center: [25.722, 19.089, 43.531], radius: 3.0}
      - {center: [25.0, 22.173, 45.973], radius: 3.0}
      - {center: [24.279, 25.258, 48.415], radius: 3.0}
      - {center: [29.585, 6.179, 28.22], radius: 3.0}
      - {center: [28.863, 9.264, 30.662], radius: 3.0}
      - {center: [28.142, 12.348, 33.104], radius: 3.0}
      - {center: [27.42, 15.433, 35.546], radius: 3.0}
      - {center: [26.698, 18.518, 37.988], radius: 3.0}
      - {center: [25.977, 21.603, 40.43], radius: 3.0}
      - {center: [25.255, 24.687, 42.872], radius: 3.0}
      - {center: [24.533, 27.772, 45.314], radius: 3.0}
      - {center: [23.812, 30.857, 47.756], radius: 3.0}
      - {center: [29.84, 8.693, 25.12], radius: 3.0}
      - {center: [29.118, 11.778, 27.562], radius: 3.0}
      - {center: [28.396, 14.863, 30.004], radius: 3.0}
      - {center: [25.51, 27.202, 39.772], radius: 3.0}
      - {center: [24.788, 30.286, 42.214], radius: 3.0}
      - {center: [24.067, 33.371, 44.656], radius: 3.0}
      - {center: [30.095, 11.207, 22.019], radius: 3.0}
      - {center: [29.373, 14.292, 24.461], radius: 3.0}
      - {center: [28.651, 17.377, 26.903], radius: 3.0}
      - {center: [25.765, 29.716, 36.671], radius: 3.0}
      - {center: [25.043, 32.801, 39.113], radius: 3.0}
      - {center: [24.321, 35.885, 41.555], radius: 3.0}
      - {center: [30.349, 13.721, 18.918], radius: 3.0}
      - {center: [29.628, 16.806, 21.36], radius: 3.0}
      - {center: [28.906, 19.891, 23.802], radius: 3.0}
      - {center: [26.019, 32.23, 33.571], radius: 3.0}
      - {center: [25.298, 35.315, 36.013], radius: 3.0}
      - {center: [24.576, 38.4, 38.455], radius: 3.0}
      - {center: [30.604, 16.236, 15.818], radius: 3.0}
      - {center: [29.883, 19.32, 18.26], radius: 3.0}
      - {center: [29.161, 22.405, 20.702], radius: 3.0}
      - {center: [28.439, 25.49, 23.144], radius: 3.0}
      - {center: [27.718, 28.575, 25.586], radius: 3.0}
      - {center: [26.996, 31.659, 28.028], radius: 3.0}
      - {center: [26.274, 34.744, 30.47], radius: 3.0}
      - {center: [25.553, 37.829, 32.912], radius: 3.0}
      - {center: [24.831, 40.914, 35.354], radius: 3.0}
      - {center: [30.859, 18.75, 12.717], radius: 3.0}
      - {center: [30.137, 21.835, 15.159], radius: 3.0}
      - {center: [29.416, 24.919, 17.601], radius: 3.0}
      - {center: [28.694, 28.004, 20.043], radius: 3.0}
      - {center: [27.972, 31.089, 22.485], radius: 3.0}
      - {center: [27.251, 34.174, 24.927], radius: 3.0}
      - {center: [26.529, 37.258, 27.369], radius: 3.0}
      - {center: [25.807, 40.343, 29.811], radius: 3.0}
      - {center: [25.086, 43.428, 32.253], radius: 3.0}
      - {center: [31.114, 21.264, 9.617], radius: 3.0}
      - {center: [30.392, 24.349, 12.059], radius: 3.0}
      - {center: [29.671, 27.433, 14.501], radius: 3.0}
      - {center: [28.949, 30.518, 16.943], radius: 3.0}
      - {center: [28.227, 33.603, 19.385], radius: 3.0}
      - {center: [27.506, 36.688, 21.827], radius: 3.0}
      - {center: [26.784, 39.773, 24.269], radius: 3.0}
      - {center: [26.062, 42.857, 26.711], radius: 3.0}
      - {center: [25.341, 45.942, 29.153], radius: 3.0}
    oracle: {waypoints: [[9.81, 21.757, 28.906], [41.853, 25.053, 34.212]], planned_length: 32.6461, driven_length: 31.3602, optimal_time: 10.4534, step_limit: 63, oracle_steps: 32, min_clearance: 4.7905, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9999, average_visibility: 6.9578, dispersion: 0.6364, characteristic_dimension: 10.2059, tortuosity: 1.0, trap_depth: 0.0, score: 0.1324}
  - name: wall_hole-easy-013
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 58
    start: {position: [16.743, 38.821, 22.968], heading: -0.491, pitch: 0.0}
    target: {center: [32.528, 13.823, 16.34], radius: 2.0}
    obstacles:
      - {center: [41.744, 32.324, 33.228], radius: 3.0}
      - {center: [40.906, 32.823, 29.348], radius: 3.0}
      - {center: [40.068, 33.322, 25.469], radius: 3.0}
      - {center: [39.23, 33.821, 21.59], radius: 3.0}
      - {center: [38.392, 34.321, 17.711], radius: 3.0}
      - {center: [37.553, 34.82, 13.831], radius: 3.0}
      - {center: [36.715, 35.319, 9.952], radius: 3.0}
      - {center: [35.877, 35.818, 6.073], radius: 3.0}
      - {center: [35.039, 36.317, 2.194], radius: 3.0}
      - {center: [38.435, 30.119, 33.659], radius: 3.0}
      - {center: [37.596, 30.619, 29.78], radius: 3.0}
      - {center: [36.758, 31.118, 25.901], radius: 3.0}
      - {center: [35.92, 31.617, 22.021], radius: 3.0}
      - {center: [35.082, 32.116, 18.142], radius: 3.0}
      - {center: [34.244, 32.615, 14.263], radius: 3.0}
      - {center: [33.405, 33.115, 10.384], radius: 3.0}
      - {center: [32.567, 33.614, 6.505], radius: 3.0}
      - {center: [31.729, 34.113, 2.625], radius: 3.0}
      - {center: [35.125, 27.915, 34.09], radius: 3.0}
      - {center: [34.287, 28.414, 30.211], radius: 3.0}
      - {center: [33.448, 28.913, 26.332], radius: 3.0}
      - {center: [32.61, 29.413, 22.453], radius: 3.0}
      - {center: [31.772, 29.912, 18.574], radius: 3.0}
      - {center: [30.934, 30.411, 14.694], radius: 3.0}
      - {center: [30.096, 30.91, 10.815], radius: 3.0}
      - {center: [29.257, 31.409, 6.936], radius: 3.0}
      - {center: [28.419, 31.909, 3.057], radius: 3.0}
      - {center: [31.815, 25.711, 34.522], radius: 3.0}
      - {center: [30.977, 26.21, 30.643], radius: 3.0}
      - {center: [30.139, 26.709, 26.764], radius: 3.0}
      - {center: [26.786, 28.706, 11.247], radius: 3.0}
      - {center: [25.948, 29.205, 7.368], radius: 3.0}
      - {center: [25.11, 29.704, 3.488], radius: 3.0}
      - {center: [28.505, 23.506, 34.953], radius: 3.0}
      - {center: [27.667, 24.006, 31.074], radius: 3.0}
      - {center: [26.829, 24.505, 27.195], radius: 3.0}
      - {center: [23.476, 26.501, 11.678], radius: 3.0}
      - {center: [22.638, 27.001, 7.799], radius: 3.0}
      - {center: [21.8, 27.5, 3.92], radius: 3.0}
      - {center: [25.195, 21.302, 35.385], radius: 3.0}
      - {center: [24.357, 21.801, 31.506], radius: 3.0}
      - {center: [23.519, 22.3, 27.627], radius: 3.0}
      - {center: [20.166, 24.297, 12.11], radius: 3.0}
      - {center: [19.328, 24.796, 8.231], radius: 3.0}
      - {center: [18.49, 25.296, 4.351], radius: 3.0}
      - {center: [21.886, 19.098, 35.816], radius: 3.0}
      - {center: [21.048, 19.597, 31.937], radius: 3.0}
      - {center: [20.209, 20.096, 28.058], radius: 3.0}
      - {center: [19.371, 20.595, 24.179], radius: 3.0}
      - {center: [18.533, 21.094, 20.3], radius: 3.0}
      - {center: [17.695, 21.594, 16.42], radius: 3.0}
      - {center: [16.857, 22.093, 12.541], radius: 3.0}
      - {center: [16.018, 22.592, 8.662], radius: 3.0}
      - {center: [15.18, 23.091, 4.783], radius: 3.0}
      - {center: [18.576, 16.893, 36.248], radius: 3.0}
      - {center: [17.738, 17.392, 32.369], radius: 3.0}
      - {center: [16.9, 17.892, 28.49], radius: 3.0}
      - {center: [16.061, 18.391, 24.61], radius: 3.0}
      - {center: [15.223, 18.89, 20.731], radius: 3.0}
      - {center: [14.385, 19.389, 16.852], radius: 3.0}
      - {center: [13.547, 19.888, 12.973], radius: 3.0}
      - {center: [12.709, 20.388, 9.093], radius: 3.0}
      - {center: [11.87, 20.887, 5.214], radius: 3.0}
      - {center: [15.266, 14.689, 36.679], radius: 3.0}
      - {center: [14.428, 15.188, 32.8], radius: 3.0}
      - {center: [13.59, 15.687, 28.921], radius: 3.0}
      - {center: [12.752, 16.186, 25.042], radius: 3.0}
      - {center: [11.913, 16.686, 21.163], radius: 3.0}
      - {center: [11.075, 17.185, 17.283], radius: 3.0}
      - {center: [10.237, 17.684, 13.404], radius: 3.0}
      - {center: [9.399, 18.183, 9.525], radius: 3.0}
      - {center: [8.561, 18.682, 5.646], radius: 3.0}
    oracle: {waypoints: [[16.743, 38.821, 22.968], [32.528, 13.823, 16.34]], planned_length: 30.2985, driven_length: 28.9617, optimal_time: 9.6539, step_limit: 58, oracle_steps: 30, min_clearance: 4.812, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9997, average_visibility: 6.9341, dispersion: 1.3442, characteristic_dimension: 10.7253, tortuosity: 1.0, trap_depth: 0.0, score: 0.1398}
  - name: wall_hole-easy-014
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [11.226, 21.769, 15.644], heading: 0.015, pitch: 0.0}
    target: {center: [43.239, 7.73, 13.924], radius: 2.0}
    obstacles:
      - {center: [37.074, 34.32, 8.936], radius: 3.0}
      - {center: [35.595, 31.193, 6.927], radius: 3.0}
      - {center: [34.116, 28.067, 4.918], radius: 3.0}
      - {center: [32.636, 24.94, 2.909], radius: 3.0}
      - {center: [31.157, 21.813, 0.9], radius: 3.0}
      - {center: [36.422, 32.41, 12.389], radius: 3.0}
      - {center: [34.942, 29.283, 10.38], radius: 3.0}
      - {center: [33.463, 26.156, 8.371], radius: 3.0}
      - {center: [31.984, 23.03, 6.362], radius: 3.0}
      - {center: [30.505, 19.903, 4.353], radius: 3.0}
      - {center: [29.026, 16.776, 2.344], radius: 3.0}
      - {center: [27.547, 13.65, 0.335], radius: 3.0}
      - {center: [35.769, 30.5, 15.843], radius: 3.0}
      - {center: [34.29, 27.373, 13.834], radius: 3.0}
      - {center: [32.811, 24.246, 11.825], radius: 3.0}
      - {center: [31.332, 21.119, 9.816], radius: 3.0}
      - {center: [29.853, 17.993, 7.807], radius: 3.0}
      - {center: [28.374, 14.866, 5.798], radius: 3.0}
      - {center: [26.895, 11.739, 3.789], radius: 3.0}
      - {center: [25.416, 8.613, 1.78], radius: 3.0}
      - {center: [35.117, 28.589, 19.296], radius: 3.0}
      - {center: [33.638, 25.463, 17.287], radius: 3.0}
      - {center: [32.159, 22.336, 15.278], radius: 3.0}
      - {center: [27.722, 12.956, 9.251], radius: 3.0}
      - {center: [26.243, 9.829, 7.242], radius: 3.0}
      - {center: [24.763, 6.702, 5.233], radius: 3.0}
      - {center: [23.284, 3.576, 3.224], radius: 3.0}
      - {center: [34.465, 26.679, 22.749], radius: 3.0}
      - {center: [32.986, 23.552, 20.74], radius: 3.0}
      - {center: [25.59, 7.919, 10.695], radius: 3.0}
      - {center: [24.111, 4.792, 8.686], radius: 3.0}
      - {center: [22.632, 1.665, 6.677], radius: 3.0}
      - {center: [33.813, 24.769, 26.202], radius: 3.0}
      - {center: [32.334, 21.642, 24.193], radius: 3.0}
      - {center: [26.417, 9.135, 16.158], radius: 3.0}
      - {center: [24.938, 6.008, 14.149], radius: 3.0}
      - {center: [23.459, 2.882, 12.14], radius: 3.0}
      - {center: [33.161, 22.858, 29.656], radius: 3.0}
      - {center: [31.682, 19.732, 27.647], radius: 3.0}
      - {center: [30.203, 16.605, 25.638], radius: 3.0}
      - {center: [28.724, 13.478, 23.629], radius: 3.0}
      - {center: [27.244, 10.351, 21.62], radius: 3.0}
      - {center: [25.765, 7.225, 19.611], radius: 3.0}
      - {center: [24.286, 4.098, 17.602], radius: 3.0}
      - {center: [22.807, 0.971, 15.593], radius: 3.0}
      - {center: [32.509, 20.948, 33.109], radius: 3.0}
      - {center: [31.03, 17.821, 31.1], radius: 3.0}
      - {center: [29.55, 14.695, 29.091], radius: 3.0}
      - {center: [28.071, 11.568, 27.082], radius: 3.0}
      - {center: [26.592, 8.441, 25.073], radius: 3.0}
      - {center: [25.113, 5.314, 23.064], radius: 3.0}
      - {center: [23.634, 2.188, 21.055], radius: 3.0}
      - {center: [31.857, 19.038, 36.562], radius: 3.0}
      - {center: [30.377, 15.911, 34.553], radius: 3.0}
      - {center: [28.898, 12.784, 32.544], radius: 3.0}
      - {center: [27.419, 9.658, 30.536], radius: 3.0}
      - {center: [25.94, 6.531, 28.527], radius: 3.0}
      - {center: [24.461, 3.404, 26.518], radius: 3.0}
      - {center: [22.982, 0.277, 24.509], radius: 3.0}
    oracle: {waypoints: [[11.226, 21.769, 15.644], [43.239, 7.73, 13.924]], planned_length: 34.9983, driven_length: 33.22, optimal_time: 11.0733, step_limit: 67, oracle_steps: 34, min_clearance: 2.599, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6571, average_visibility: 6.836, dispersion: 1.0827, characteristic_dimension: 8.826, tortuosity: 1.0, trap_depth: 0.0, score: 0.2365}
  - name: wall_hole-easy-015
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [15.29, 36.024, 35.548], heading: -0.787, pitch: 0.0}
    target: {center: [37.201, 8.467, 40.416], radius: 2.0}
    obstacles:
      - {center: [41.975, 37.866, 42.843], radius: 3.0}
      - {center: [40.613, 36.188, 39.477], radius: 3.0}
      - {center: [39.251, 34.51, 36.111], radius: 3.0}
      - {center: [37.888, 32.832, 32.745], radius: 3.0}
      - {center: [36.526, 31.155, 29.38], radius: 3.0}
      - {center: [35.163, 29.477, 26.014], radius: 3.0}
      - {center: [33.801, 27.799, 22.648], radius: 3.0}
      - {center: [32.438, 26.121, 19.282], radius: 3.0}
      - {center: [31.076, 24.443, 15.916], radius: 3.0}
      - {center: [39.136, 35.978, 44.933], radius: 3.0}
      - {center: [37.774, 34.3, 41.568], radius: 3.0}
      - {center: [36.411, 32.622, 38.202], radius: 3.0}
      - {center: [35.049, 30.944, 34.836], radius: 3.0}
      - {center: [33.686, 29.266, 31.47], radius: 3.0}
      - {center: [32.324, 27.588, 28.105], radius: 3.0}
      - {center: [30.961, 25.91, 24.739], radius: 3.0}
      - {center: [29.599, 24.233, 21.373], radius: 3.0}
      - {center: [28.236, 22.555, 18.007], radius: 3.0}
      - {center: [36.296, 34.089, 47.024], radius: 3.0}
      - {center: [34.934, 32.411, 43.658], radius: 3.0}
      - {center: [33.572, 30.733, 40.293], radius: 3.0}
      - {center: [32.209, 29.056, 36.927], radius: 3.0}
      - {center: [30.847, 27.378, 33.561], radius: 3.0}
      - {center: [29.484, 25.7, 30.195], radius: 3.0}
      - {center: [28.122, 24.022, 26.83], radius: 3.0}
      - {center: [26.759, 22.344, 23.464], radius: 3.0}
      - {center: [25.397, 20.666, 20.098], radius: 3.0}
      - {center: [33.457, 32.201, 49.115], radius: 3.0}
      - {center: [32.095, 30.523, 45.749], radius: 3.0}
      - {center: [30.732, 28.845, 42.383], radius: 3.0}
      - {center: [25.282, 22.134, 28.92], radius: 3.0}
      - {center: [23.92, 20.456, 25.555], radius: 3.0}
      - {center: [22.557, 18.778, 22.189], radius: 3.0}
      - {center: [29.255, 28.635, 47.84], radius: 3.0}
      - {center: [27.893, 26.957, 44.474], radius: 3.0}
      - {center: [22.443, 20.245, 31.011], radius: 3.0}
      - {center: [21.08, 18.567, 27.645], radius: 3.0}
      - {center: [19.718, 16.889, 24.28], radius: 3.0}
      - {center: [26.416, 26.746, 49.931], radius: 3.0}
      - {center: [25.053, 25.068, 46.565], radius: 3.0}
      - {center: [19.603, 18.357, 33.102], radius: 3.0}
      - {center: [18.241, 16.679, 29.736], radius: 3.0}
      - {center: [16.878, 15.001, 26.37], radius: 3.0}
      - {center: [22.214, 23.18, 48.656], radius: 3.0}
      - {center: [20.851, 21.502, 45.29], radius: 3.0}
      - {center: [19.489, 19.824, 41.924], radius: 3.0}
      - {center: [18.126, 18.146, 38.558], radius: 3.0}
      - {center: [16.764, 16.468, 35.193], radius: 3.0}
      - {center: [15.401, 14.791, 31.827], radius: 3.0}
      - {center: [14.039, 13.113, 28.461], radius: 3.0}
      - {center: [18.012, 19.614, 47.381], radius: 3.0}
      - {center: [16.649, 17.936, 44.015], radius: 3.0}
      - {center: [15.287, 16.258, 40.649], radius: 3.0}
      - {center: [13.924, 14.58, 37.284], radius: 3.0}
      - {center: [12.562, 12.902, 33.918], radius: 3.0}
      - {center: [11.2, 11.224, 30.552], radius: 3.0}
      - {center: [15.172, 17.725, 49.472], radius: 3.0}
      - {center: [13.81, 16.047, 46.106], radius: 3.0}
      - {center: [12.447, 14.369, 42.74], radius: 3.0}
      - {center: [11.085, 12.692, 39.374], radius: 3.0}
      - {center: [9.723, 11.014, 36.009], radius: 3.0}
      - {center: [8.36, 9.336, 32.643], radius: 3.0}
    oracle: {waypoints: [[15.29, 36.024, 35.548], [37.201, 8.467, 40.416]], planned_length: 35.5412, driven_length: 34.4309, optimal_time: 11.477, step_limit: 69, oracle_steps: 35, min_clearance: 4.7998, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0007, average_visibility: 6.9667, dispersion: 1.0, characteristic_dimension: 12.3581, tortuosity: 1.0, trap_depth: 0.0, score: 0.1071}
  - name: wall_hole-easy-016
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [28.375, 13.952, 21.041], heading: 0.925, pitch: 0.0}
    target: {center: [44.076, 42.037, 17.415], radius: 2.0}
    obstacles:
      - {center: [48.503, 20.607, 27.51], radius: 3.0}
      - {center: [46.245, 22.239, 30.381], radius: 3.0}
      - {center: [43.988, 23.872, 33.251], radius: 3.0}
      - {center: [41.731, 25.504, 36.122], radius: 3.0}
      - {center: [39.474, 27.137, 38.992], radius: 3.0}
      - {center: [37.216, 28.769, 41.862], radius: 3.0}
      - {center: [48.088, 20.113, 21.89], radius: 3.0}
      - {center: [45.83, 21.746, 24.761], radius: 3.0}
      - {center: [43.573, 23.378, 27.631], radius: 3.0}
      - {center: [41.316, 25.011, 30.502], radius: 3.0}
      - {center: [39.058, 26.644, 33.372], radius: 3.0}
      - {center: [36.801, 28.276, 36.242], radius: 3.0}
      - {center: [34.544, 29.909, 39.113], radius: 3.0}
      - {center: [49.93, 17.988, 13.4], radius: 3.0}
      - {center: [47.672, 19.62, 16.27], radius: 3.0}
      - {center: [45.415, 21.253, 19.141], radius: 3.0}
      - {center: [43.158, 22.885, 22.011], radius: 3.0}
      - {center: [40.9, 24.518, 24.882], radius: 3.0}
      - {center: [38.643, 26.15, 27.752], radius: 3.0}
      - {center: [36.386, 27.783, 30.622], radius: 3.0}
      - {center: [34.129, 29.415, 33.493], radius: 3.0}
      - {center: [31.871, 31.048, 36.363], radius: 3.0}
      - {center: [47.257, 19.127, 10.65], radius: 3.0}
      - {center: [45.0, 20.759, 13.521], radius: 3.0}
      - {center: [42.743, 22.392, 16.391], radius: 3.0}
      - {center: [40.485, 24.024, 19.262], radius: 3.0}
      - {center: [35.971, 27.289, 25.002], radius: 3.0}
      - {center: [33.713, 28.922, 27.873], radius: 3.0}
      - {center: [31.456, 30.554, 30.743], radius: 3.0}
      - {center: [29.199, 32.187, 33.614], radius: 3.0}
      - {center: [44.585, 20.266, 7.901], radius: 3.0}
      - {center: [42.327, 21.898, 10.771], radius: 3.0}
      - {center: [40.07, 23.531, 13.642], radius: 3.0}
      - {center: [31.041, 30.061, 25.123], radius: 3.0}
      - {center: [28.784, 31.694, 27.994], radius: 3.0}
      - {center: [26.526, 33.326, 30.864], radius: 3.0}
      - {center: [41.912, 21.405, 5.151], radius: 3.0}
      - {center: [39.655, 23.038, 8.022], radius: 3.0}
      - {center: [37.398, 24.67, 10.892], radius: 3.0}
      - {center: [28.368, 31.2, 22.374], radius: 3.0}
      - {center: [26.111, 32.833, 25.244], radius: 3.0}
      - {center: [23.854, 34.465, 28.115], radius: 3.0}
      - {center: [39.24, 22.544, 2.402], radius: 3.0}
      - {center: [36.982, 24.177, 5.272], radius: 3.0}
      - {center: [34.725, 25.809, 8.143], radius: 3.0}
      - {center: [32.468, 27.442, 11.013], radius: 3.0}
      - {center: [25.696, 32.339, 19.624], radius: 3.0}
      - {center: [23.439, 33.972, 22.495], radius: 3.0}
      - {center: [21.181, 35.605, 25.365], radius: 3.0}
      - {center: [34.31, 25.316, 2.523], radius: 3.0}
      - {center: [32.052, 26.948, 5.393], radius: 3.0}
      - {center: [29.795, 28.581, 8.263], radius: 3.0}
      - {center: [27.538, 30.214, 11.134], radius: 3.0}
      - {center: [25.281, 31.846, 14.004], radius: 3.0}
      - {center: [23.023, 33.479, 16.875], radius: 3.0}
      - {center: [20.766, 35.111, 19.745], radius: 3.0}
      - {center: [18.509, 36.744, 22.616], radius: 3.0}
      - {center: [29.38, 28.088, 2.643], radius: 3.0}
      - {center: [27.123, 29.72, 5.514], radius: 3.0}
      - {center: [24.865, 31.353, 8.384], radius: 3.0}
      - {center: [22.608, 32.985, 11.255], radius: 3.0}
      - {center: [20.351, 34.618, 14.125], radius: 3.0}
      - {center: [18.093, 36.25, 16.996], radius: 3.0}
      - {center: [15.836, 37.883, 19.866], radius: 3.0}
    oracle: {waypoints: [[28.375, 13.952, 21.041], [44.076, 42.037, 17.415]], planned_length: 32.3796, driven_length: 30.4435, optimal_time: 10.1478, step_limit: 61, oracle_steps: 31, min_clearance: 2.5758, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6573, average_visibility: 6.8101, dispersion: 1.2163, characteristic_dimension: 8.9803, tortuosity: 1.0, trap_depth: 0.0, score: 0.2375}
  - name: wall_hole-easy-017
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 58
    start: {position: [20.502, 41.272, 17.225], heading: -0.97, pitch: 0.0}
    target: {center: [44.979, 25.922, 25.652], radius: 2.0}
    obstacles:
      - {center: [36.347, 48.239, 38.31], radius: 3.0}
      - {center: [37.503, 47.986, 34.49], radius: 3.0}
      - {center: [38.66, 47.732, 30.669], radius: 3.0}
      - {center: [39.816, 47.479, 26.848], radius: 3.0}
      - {center: [40.973, 47.226, 23.027], radius: 3.0}
      - {center: [42.129, 46.972, 19.206], radius: 3.0}
      - {center: [43.286, 46.719, 15.386], radius: 3.0}
      - {center: [44.442, 46.466, 11.565], radius: 3.0}
      - {center: [45.599, 46.212, 7.744], radius: 3.0}
      - {center: [34.327, 44.808, 37.926], radius: 3.0}
      - {center: [35.484, 44.554, 34.106], radius: 3.0}
      - {center: [36.64, 44.301, 30.285], radius: 3.0}
      - {center: [37.797, 44.048, 26.464], radius: 3.0}
      - {center: [38.953, 43.794, 22.643], radius: 3.0}
      - {center: [40.11, 43.541, 18.823], radius: 3.0}
      - {center: [41.266, 43.288, 15.002], radius: 3.0}
      - {center: [42.423, 43.034, 11.181], radius: 3.0}
      - {center: [43.579, 42.781, 7.36], radius: 3.0}
      - {center: [32.307, 41.376, 37.543], radius: 3.0}
      - {center: [33.464, 41.123, 33.722], radius: 3.0}
      - {center: [34.62, 40.87, 29.901], radius: 3.0}
      - {center: [35.777, 40.616, 26.08], radius: 3.0}
      - {center: [36.934, 40.363, 22.26], radius: 3.0}
      - {center: [38.09, 40.11, 18.439], radius: 3.0}
      - {center: [39.247, 39.857, 14.618], radius: 3.0}
      - {center: [40.403, 39.603, 10.797], radius: 3.0}
      - {center: [41.56, 39.35, 6.976], radius: 3.0}
      - {center: [30.288, 37.945, 37.159], radius: 3.0}
      - {center: [31.444, 37.692, 33.338], radius: 3.0}
      - {center: [32.601, 37.438, 29.517], radius: 3.0}
      - {center: [36.07, 36.679, 18.055], radius: 3.0}
      - {center: [37.227, 36.425, 14.234], radius: 3.0}
      - {center: [38.383, 36.172, 10.413], radius: 3.0}
      - {center: [39.54, 35.919, 6.593], radius: 3.0}
      - {center: [28.268, 34.514, 36.775], radius: 3.0}
      - {center: [29.425, 34.261, 32.954], radius: 3.0}
      - {center: [35.207, 32.994, 13.85], radius: 3.0}
      - {center: [36.364, 32.741, 10.03], radius: 3.0}
      - {center: [37.52, 32.487, 6.209], radius: 3.0}
      - {center: [26.248, 31.083, 36.391], radius: 3.0}
      - {center: [27.405, 30.829, 32.57], radius: 3.0}
      - {center: [28.561, 30.576, 28.749], radius: 3.0}
      - {center: [33.188, 29.563, 13.466], radius: 3.0}
      - {center: [34.344, 29.309, 9.646], radius: 3.0}
      - {center: [35.501, 29.056, 5.825], radius: 3.0}
      - {center: [24.229, 27.651, 36.007], radius: 3.0}
      - {center: [25.385, 27.398, 32.186], radius: 3.0}
      - {center: [26.542, 27.145, 28.366], radius: 3.0}
      - {center: [27.698, 26.891, 24.545], radius: 3.0}
      - {center: [30.011, 26.385, 16.903], radius: 3.0}
      - {center: [31.168, 26.131, 13.083], radius: 3.0}
      - {center: [32.324, 25.878, 9.262], radius: 3.0}
      - {center: [33.481, 25.625, 5.441], radius: 3.0}
      - {center: [22.209, 24.22, 35.623], radius: 3.0}
      - {center: [23.366, 23.967, 31.803], radius: 3.0}
      - {center: [24.522, 23.713, 27.982], radius: 3.0}
      - {center: [25.679, 23.46, 24.161], radius: 3.0}
      - {center: [26.835, 23.207, 20.34], radius: 3.0}
      - {center: [27.992, 22.954, 16.519], radius: 3.0}
      - {center: [29.148, 22.7, 12.699], radius: 3.0}
      - {center: [30.305, 22.447, 8.878], radius: 3.0}
      - {center: [31.461, 22.194, 5.057], radius: 3.0}
      - {center: [20.189, 20.789, 35.239], radius: 3.0}
      - {center: [21.346, 20.535, 31.419], radius: 3.0}
      - {center: [22.502, 20.282, 27.598], radius: 3.0}
      - {center: [23.659, 20.029, 23.777], radius: 3.0}
      - {center: [24.816, 19.776, 19.956], radius: 3.0}
      - {center: [25.972, 19.522, 16.136], radius: 3.0}
      - {center: [27.129, 19.269, 12.315], radius: 3.0}
      - {center: [28.285, 19.016, 8.494], radius: 3.0}
      - {center: [29.442, 18.762, 4.673], radius: 3.0}
    oracle: {waypoints: [[20.502, 41.272, 17.225], [44.979, 25.922, 25.652]], planned_length: 30.0959, driven_length: 28.8385, optimal_time: 9.6128, step_limit: 58, oracle_steps: 30, min_clearance: 2.938, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6569, average_visibility: 6.9018, dispersion: 1.1475, characteristic_dimension: 10.2249, tortuosity: 1.0, trap_depth: 0.0, score: 0.2151}
  - name: wall_hole-easy-018
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [34.613, 15.184, 29.319], heading: 3.053, pitch: 0.0}
    target: {center: [7.297, 30.233, 33.068], radius: 2.0}
    obstacles:
      - {center: [10.811, 3.022, 26.402], radius: 3.0}
      - {center: [12.201, 6.084, 24.236], radius: 3.0}
      - {center: [13.59, 9.146, 22.07], radius: 3.0}
      - {center: [14.98, 12.208, 19.904], radius: 3.0}
      - {center: [16.37, 15.271, 17.738], radius: 3.0}
      - {center: [17.759, 18.333, 15.572], radius: 3.0}
      - {center: [19.149, 21.395, 13.405], radius: 3.0}
      - {center: [20.539, 24.457, 11.239], radius: 3.0}
      - {center: [21.928, 27.519, 9.073], radius: 3.0}
      - {center: [12.214, 4.74, 29.731], radius: 3.0}
      - {center: [13.604, 7.802, 27.565], radius: 3.0}
      - {center: [14.994, 10.864, 25.399], radius: 3.0}
      - {center: [16.383, 13.926, 23.232], radius: 3.0}
      - {center: [17.773, 16.988, 21.066], radius: 3.0}
      - {center: [19.163, 20.051, 18.9], radius: 3.0}
      - {center: [20.552, 23.113, 16.734], radius: 3.0}
      - {center: [21.942, 26.175, 14.568], radius: 3.0}
      - {center: [23.332, 29.237, 12.402], radius: 3.0}
      - {center: [13.618, 6.458, 33.06], radius: 3.0}
      - {center: [15.007, 9.52, 30.893], radius: 3.0}
      - {center: [16.397, 12.582, 28.727], radius: 3.0}
      - {center: [17.787, 15.644, 26.561], radius: 3.0}
      - {center: [19.176, 18.706, 24.395], radius: 3.0}
      - {center: [20.566, 21.768, 22.229], radius: 3.0}
      - {center: [21.956, 24.831, 20.063], radius: 3.0}
      - {center: [23.345, 27.893, 17.896], radius: 3.0}
      - {center: [24.735, 30.955, 15.73], radius: 3.0}
      - {center: [15.021, 8.176, 36.388], radius: 3.0}
      - {center: [16.411, 11.238, 34.222], radius: 3.0}
      - {center: [17.8, 14.3, 32.056], radius: 3.0}
      - {center: [23.359, 26.548, 23.391], radius: 3.0}
      - {center: [24.749, 29.611, 21.225], radius: 3.0}
      - {center: [26.138, 32.673, 19.059], radius: 3.0}
      - {center: [16.424, 9.894, 39.717], radius: 3.0}
      - {center: [17.814, 12.956, 37.551], radius: 3.0}
      - {center: [19.204, 16.018, 35.385], radius: 3.0}
      - {center: [24.762, 28.266, 26.72], radius: 3.0}
      - {center: [26.152, 31.328, 24.554], radius: 3.0}
      - {center: [27.541, 34.391, 22.387], radius: 3.0}
      - {center: [17.828, 11.611, 43.046], radius: 3.0}
      - {center: [19.217, 14.674, 40.879], radius: 3.0}
      - {center: [20.607, 17.736, 38.713], radius: 3.0}
      - {center: [26.165, 29.984, 30.048], radius: 3.0}
      - {center: [27.555, 33.046, 27.882], radius: 3.0}
      - {center: [28.945, 36.108, 25.716], radius: 3.0}
      - {center: [19.231, 13.329, 46.374], radius: 3.0}
      - {center: [20.62, 16.391, 44.208], radius: 3.0}
      - {center: [22.01, 19.454, 42.042], radius: 3.0}
      - {center: [23.4, 22.516, 39.876], radius: 3.0}
      - {center: [24.789, 25.578, 37.709], radius: 3.0}
      - {center: [26.179, 28.64, 35.543], radius: 3.0}
      - {center: [27.569, 31.702, 33.377], radius: 3.0}
      - {center: [28.958, 34.764, 31.211], radius: 3.0}
      - {center: [30.348, 37.826, 29.045], radius: 3.0}
      - {center: [20.634, 15.047, 49.703], radius: 3.0}
      - {center: [22.024, 18.109, 47.537], radius: 3.0}
      - {center: [23.413, 21.171, 45.37], radius: 3.0}
      - {center: [24.803, 24.234, 43.204], radius: 3.0}
      - {center: [26.193, 27.296, 41.038], radius: 3.0}
      - {center: [27.582, 30.358, 38.872], radius: 3.0}
      - {center: [28.972, 33.42, 36.706], radius: 3.0}
      - {center: [30.362, 36.482, 34.54], radius: 3.0}
      - {center: [31.751, 39.544, 32.373], radius: 3.0}
      - {center: [24.817, 22.889, 48.699], radius: 3.0}
      - {center: [26.206, 25.951, 46.533], radius: 3.0}
      - {center: [27.596, 29.014, 44.367], radius: 3.0}
      - {center: [28.986, 32.076, 42.201], radius: 3.0}
      - {center: [30.375, 35.138, 40.034], radius: 3.0}
      - {center: [31.765, 38.2, 37.868], radius: 3.0}
      - {center: [33.155, 41.262, 35.702], radius: 3.0}
    oracle: {waypoints: [[34.613, 15.184, 29.319], [7.297, 30.233, 33.068]], planned_length: 31.4116, driven_length: 30.206, optimal_time: 10.0687, step_limit: 61, oracle_steps: 31, min_clearance: 4.7701, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9996, average_visibility: 6.9583, dispersion: 1.1286, characteristic_dimension: 12.309, tortuosity: 1.0, trap_depth: 0.0, score: 0.1107}
  - name: wall_hole-easy-019
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 68
    start: {position: [37.993, 37.143, 16.569], heading: -2.542, pitch: 0.0}
    target: {center: [16.879, 10.513, 25.914], radius: 2.0}
    obstacles:
      - {center: [20.596, 23.485, 2.44], radius: 3.0}
      - {center: [19.175, 25.676, 5.47], radius: 3.0}
      - {center: [17.753, 27.866, 8.5], radius: 3.0}
      - {center: [16.332, 30.056, 11.531], radius: 3.0}
      - {center: [14.91, 32.247, 14.561], radius: 3.0}
      - {center: [13.489, 34.437, 17.591], radius: 3.0}
      - {center: [12.067, 36.627, 20.621], radius: 3.0}
      - {center: [10.646, 38.818, 23.651], radius: 3.0}
      - {center: [24.888, 19.857, 1.796], radius: 3.0}
      - {center: [23.466, 22.047, 4.826], radius: 3.0}
      - {center: [22.045, 24.238, 7.856], radius: 3.0}
      - {center: [20.623, 26.428, 10.887], radius: 3.0}
      - {center: [19.202, 28.618, 13.917], radius: 3.0}
      - {center: [17.78, 30.808, 16.947], radius: 3.0}
      - {center: [16.359, 32.999, 19.977], radius: 3.0}
      - {center: [14.937, 35.189, 23.007], radius: 3.0}
      - {center: [13.516, 37.379, 26.037], radius: 3.0}
      - {center: [27.758, 18.419, 4.182], radius: 3.0}
      - {center: [26.337, 20.609, 7.212], radius: 3.0}
      - {center: [24.915, 22.799, 10.242], radius: 3.0}
      - {center: [23.494, 24.99, 13.273], radius: 3.0}
      - {center: [22.072, 27.18, 16.303], radius: 3.0}
      - {center: [20.651, 29.37, 19.333], radius: 3.0}
      - {center: [19.229, 31.56, 22.363], radius: 3.0}
      - {center: [17.808, 33.751, 25.393], radius: 3.0}
      - {center: [16.386, 35.941, 28.423], radius: 3.0}
      - {center: [30.628, 16.98, 6.568], radius: 3.0}
      - {center: [29.207, 19.171, 9.598], radius: 3.0}
      - {center: [27.785, 21.361, 12.629], radius: 3.0}
      - {center: [22.099, 30.122, 24.749], radius: 3.0}
      - {center: [20.678, 32.313, 27.779], radius: 3.0}
      - {center: [19.256, 34.503, 30.809], radius: 3.0}
      - {center: [33.498, 15.542, 8.954], radius: 3.0}
      - {center: [32.077, 17.732, 11.985], radius: 3.0}
      - {center: [30.655, 19.923, 15.015], radius: 3.0}
      - {center: [24.969, 28.684, 27.135], radius: 3.0}
      - {center: [23.548, 30.874, 30.165], radius: 3.0}
      - {center: [22.126, 33.065, 33.196], radius: 3.0}
      - {center: [36.369, 14.104, 11.341], radius: 3.0}
      - {center: [34.947, 16.294, 14.371], radius: 3.0}
      - {center: [33.526, 18.484, 17.401], radius: 3.0}
      - {center: [27.839, 27.246, 29.521], radius: 3.0}
      - {center: [26.418, 29.436, 32.552], radius: 3.0}
      - {center: [24.996, 31.626, 35.582], radius: 3.0}
      - {center: [39.239, 12.665, 13.727], radius: 3.0}
      - {center: [37.817, 14.856, 16.757], radius: 3.0}
      - {center: [36.396, 17.046, 19.787], radius: 3.0}
      - {center: [34.974, 19.236, 22.817], radius: 3.0}
      - {center: [33.553, 21.427, 25.847], radius: 3.0}
      - {center: [32.131, 23.617, 28.877], radius: 3.0}
      - {center: [30.71, 25.807, 31.908], radius: 3.0}
      - {center: [29.288, 27.998, 34.938], radius: 3.0}
      - {center: [27.867, 30.188, 37.968], radius: 3.0}
      - {center: [42.109, 11.227, 16.113], radius: 3.0}
      - {center: [40.687, 13.417, 19.143], radius: 3.0}
      - {center: [39.266, 15.608, 22.173], radius: 3.0}
      - {center: [37.844, 17.798, 25.203], radius: 3.0}
      - {center: [36.423, 19.988, 28.233], radius: 3.0}
      - {center: [35.001, 22.179, 31.264], radius: 3.0}
      - {center: [33.58, 24.369, 34.294], radius: 3.0}
      - {center: [32.158, 26.559, 37.324], radius: 3.0}
      - {center: [30.737, 28.75, 40.354], radius: 3.0}
      - {center: [44.979, 9.789, 18.499], radius: 3.0}
      - {center: [43.557, 11.979, 21.529], radius: 3.0}
      - {center: [42.136, 14.169, 24.559], radius: 3.0}
      - {center: [40.714, 16.36, 27.589], radius: 3.0}
      - {center: [39.293, 18.55, 30.62], radius: 3.0}
      - {center: [37.871, 20.74, 33.65], radius: 3.0}
      - {center: [36.45, 22.931, 36.68], radius: 3.0}
      - {center: [35.028, 25.121, 39.71], radius: 3.0}
      - {center: [33.607, 27.311, 42.74], radius: 3.0}
    oracle: {waypoints: [[37.993, 37.143, 16.569], [16.879, 10.513, 25.914]], planned_length: 35.2461, driven_length: 33.9134, optimal_time: 11.3045, step_limit: 68, oracle_steps: 35, min_clearance: 4.7504, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9991, average_visibility: 6.9716, dispersion: 0.9859, characteristic_dimension: 11.9471, tortuosity: 1.0, trap_depth: 0.0, score: 0.113}
  - name: wall_hole-easy-020
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [19.067, 39.318, 33.099], heading: -1.011, pitch: 0.0}
    target: {center: [34.163, 11.271, 24.575], radius: 2.0}
    obstacles:
      - {center: [12.955, 14.524, 43.332], radius: 3.0}
      - {center: [16.504, 16.348, 43.616], radius: 3.0}
      - {center: [20.052, 18.172, 43.9], radius: 3.0}
      - {center: [23.601, 19.996, 44.184], radius: 3.0}
      - {center: [27.15, 21.819, 44.469], radius: 3.0}
      - {center: [30.699, 23.643, 44.753], radius: 3.0}
      - {center: [34.247, 25.467, 45.037], radius: 3.0}
      - {center: [37.796, 27.291, 45.321], radius: 3.0}
      - {center: [41.345, 29.114, 45.605], radius: 3.0}
      - {center: [12.725, 15.572, 39.478], radius: 3.0}
      - {center: [16.274, 17.396, 39.763], radius: 3.0}
      - {center: [19.823, 19.219, 40.047], radius: 3.0}
      - {center: [23.371, 21.043, 40.331], radius: 3.0}
      - {center: [26.92, 22.867, 40.615], radius: 3.0}
      - {center: [30.469, 24.691, 40.899], radius: 3.0}
      - {center: [34.017, 26.514, 41.183], radius: 3.0}
      - {center: [37.566, 28.338, 41.467], radius: 3.0}
      - {center: [41.115, 30.162, 41.752], radius: 3.0}
      - {center: [12.496, 16.619, 35.625], radius: 3.0}
      - {center: [16.044, 18.443, 35.909], radius: 3.0}
      - {center: [19.593, 20.267, 36.193], radius: 3.0}
      - {center: [23.142, 22.091, 36.477], radius: 3.0}
      - {center: [26.69, 23.914, 36.761], radius: 3.0}
      - {center: [30.239, 25.738, 37.046], radius: 3.0}
      - {center: [33.788, 27.562, 37.33], radius: 3.0}
      - {center: [37.336, 29.386, 37.614], radius: 3.0}
      - {center: [40.885, 31.209, 37.898], radius: 3.0}
      - {center: [12.266, 17.667, 31.771], radius: 3.0}
      - {center: [15.814, 19.491, 32.055], radius: 3.0}
      - {center: [19.363, 21.314, 32.34], radius: 3.0}
      - {center: [33.558, 28.609, 33.476], radius: 3.0}
      - {center: [37.107, 30.433, 33.76], radius: 3.0}
      - {center: [40.655, 32.257, 34.044], radius: 3.0}
      - {center: [12.036, 18.714, 27.918], radius: 3.0}
      - {center: [15.585, 20.538, 28.202], radius: 3.0}
      - {center: [19.133, 22.362, 28.486], radius: 3.0}
      - {center: [33.328, 29.657, 29.623], radius: 3.0}
      - {center: [36.877, 31.481, 29.907], radius: 3.0}
      - {center: [40.425, 33.304, 30.191], radius: 3.0}
      - {center: [11.806, 19.762, 24.064], radius: 3.0}
      - {center: [15.355, 21.585, 24.348], radius: 3.0}
      - {center: [18.904, 23.409, 24.632], radius: 3.0}
      - {center: [33.098, 30.704, 25.769], radius: 3.0}
      - {center: [36.647, 32.528, 26.053], radius: 3.0}
      - {center: [40.196, 34.352, 26.337], radius: 3.0}
      - {center: [11.576, 20.809, 20.211], radius: 3.0}
      - {center: [15.125, 22.633, 20.495], radius: 3.0}
      - {center: [18.674, 24.457, 20.779], radius: 3.0}
      - {center: [22.223, 26.28, 21.063], radius: 3.0}
      - {center: [25.771, 28.104, 21.347], radius: 3.0}
      - {center: [29.32, 29.928, 21.631], radius: 3.0}
      - {center: [32.869, 31.752, 21.915], radius: 3.0}
      - {center: [36.417, 33.575, 22.2], radius: 3.0}
      - {center: [39.966, 35.399, 22.484], radius: 3.0}
      - {center: [11.347, 21.857, 16.357], radius: 3.0}
      - {center: [14.895, 23.68, 16.641], radius: 3.0}
      - {center: [18.444, 25.504, 16.925], radius: 3.0}
      - {center: [21.993, 27.328, 17.209], radius: 3.0}
      - {center: [25.541, 29.152, 17.494], radius: 3.0}
      - {center: [29.09, 30.975, 17.778], radius: 3.0}
      - {center: [32.639, 32.799, 18.062], radius: 3.0}
      - {center: [36.187, 34.623, 18.346], radius: 3.0}
      - {center: [39.736, 36.447, 18.63], radius: 3.0}
      - {center: [11.117, 22.904, 12.503], radius: 3.0}
      - {center: [14.666, 24.728, 12.788], radius: 3.0}
      - {center: [18.214, 26.552, 13.072], radius: 3.0}
      - {center: [21.763, 28.375, 13.356], radius: 3.0}
      - {center: [25.312, 30.199, 13.64], radius: 3.0}
      - {center: [28.86, 32.023, 13.924], radius: 3.0}
      - {center: [32.409, 33.847, 14.208], radius: 3.0}
      - {center: [35.958, 35.67, 14.492], radius: 3.0}
      - {center: [39.506, 37.494, 14.777], radius: 3.0}
    oracle: {waypoints: [[19.067, 39.318, 33.099], [34.163, 11.271, 24.575]], planned_length: 32.9724, driven_length: 31.9159, optimal_time: 10.6386, step_limit: 64, oracle_steps: 33, min_clearance: 4.7458, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0002, average_visibility: 6.936, dispersion: 1.208, characteristic_dimension: 10.1649, tortuosity: 1.0, trap_depth: 0.0, score: 0.1454}
  - name: wall_hole-easy-021
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [18.994, 37.411, 18.344], heading: -0.601, pitch: 0.0}
    target: {center: [34.037, 9.756, 23.789], radius: 2.0}
    obstacles:
      - {center: [47.084, 33.122, 21.591], radius: 3.0}
      - {center: [44.862, 31.358, 18.771], radius: 3.0}
      - {center: [42.64, 29.594, 15.951], radius: 3.0}
      - {center: [40.419, 27.83, 13.131], radius: 3.0}
      - {center: [38.197, 26.067, 10.311], radius: 3.0}
      - {center: [35.975, 24.303, 7.491], radius: 3.0}
      - {center: [33.753, 22.539, 4.67], radius: 3.0}
      - {center: [31.532, 20.776, 1.85], radius: 3.0}
      - {center: [44.342, 32.173, 24.345], radius: 3.0}
      - {center: [42.12, 30.409, 21.525], radius: 3.0}
      - {center: [39.899, 28.645, 18.704], radius: 3.0}
      - {center: [37.677, 26.881, 15.884], radius: 3.0}
      - {center: [35.455, 25.118, 13.064], radius: 3.0}
      - {center: [33.233, 23.354, 10.244], radius: 3.0}
      - {center: [31.012, 21.59, 7.424], radius: 3.0}
      - {center: [28.79, 19.826, 4.604], radius: 3.0}
      - {center: [26.568, 18.063, 1.784], radius: 3.0}
      - {center: [41.601, 31.223, 27.098], radius: 3.0}
      - {center: [39.379, 29.46, 24.278], radius: 3.0}
      - {center: [37.157, 27.696, 21.458], radius: 3.0}
      - {center: [30.492, 22.405, 12.998], radius: 3.0}
      - {center: [28.27, 20.641, 10.178], radius: 3.0}
      - {center: [26.048, 18.877, 7.358], radius: 3.0}
      - {center: [23.826, 17.113, 4.538], radius: 3.0}
      - {center: [38.859, 30.274, 29.852], radius: 3.0}
      - {center: [36.637, 28.511, 27.032], radius: 3.0}
      - {center: [25.528, 19.692, 12.931], radius: 3.0}
      - {center: [23.306, 17.928, 10.111], radius: 3.0}
      - {center: [21.085, 16.164, 7.291], radius: 3.0}
      - {center: [36.117, 29.325, 32.605], radius: 3.0}
      - {center: [33.895, 27.561, 29.785], radius: 3.0}
      - {center: [22.787, 18.743, 15.685], radius: 3.0}
      - {center: [20.565, 16.979, 12.865], radius: 3.0}
      - {center: [18.343, 15.215, 10.045], radius: 3.0}
      - {center: [33.376, 28.376, 35.359], radius: 3.0}
      - {center: [31.154, 26.612, 32.539], radius: 3.0}
      - {center: [28.932, 24.848, 29.719], radius: 3.0}
      - {center: [22.267, 19.557, 21.259], radius: 3.0}
      - {center: [20.045, 17.793, 18.439], radius: 3.0}
      - {center: [17.823, 16.03, 15.618], radius: 3.0}
      - {center: [15.601, 14.266, 12.798], radius: 3.0}
      - {center: [30.634, 27.427, 38.113], radius: 3.0}
      - {center: [28.412, 25.663, 35.293], radius: 3.0}
      - {center: [26.19, 23.899, 32.473], radius: 3.0}
      - {center: [23.969, 22.136, 29.652], radius: 3.0}
      - {center: [21.747, 20.372, 26.832], radius: 3.0}
      - {center: [19.525, 18.608, 24.012], radius: 3.0}
      - {center: [17.303, 16.844, 21.192], radius: 3.0}
      - {center: [15.081, 15.081, 18.372], radius: 3.0}
      - {center: [12.86, 13.317, 15.552], radius: 3.0}
      - {center: [27.892, 26.478, 40.866], radius: 3.0}
      - {center: [25.67, 24.714, 38.046], radius: 3.0}
      - {center: [23.449, 22.95, 35.226], radius: 3.0}
      - {center: [21.227, 21.186, 32.406], radius: 3.0}
      - {center: [19.005, 19.423, 29.586], radius: 3.0}
      - {center: [16.783, 17.659, 26.766], radius: 3.0}
      - {center: [14.562, 15.895, 23.946], radius: 3.0}
      - {center: [12.34, 14.131, 21.126], radius: 3.0}
      - {center: [10.118, 12.368, 18.306], radius: 3.0}
      - {center: [25.151, 25.528, 43.62], radius: 3.0}
      - {center: [22.929, 23.765, 40.8], radius: 3.0}
      - {center: [20.707, 22.001, 37.98], radius: 3.0}
      - {center: [18.485, 20.237, 35.16], radius: 3.0}
      - {center: [16.263, 18.473, 32.34], radius: 3.0}
      - {center: [14.042, 16.71, 29.519], radius: 3.0}
      - {center: [11.82, 14.946, 26.699], radius: 3.0}
      - {center: [9.598, 13.182, 23.879], radius: 3.0}
      - {center: [7.376, 11.418, 21.059], radius: 3.0}
    oracle: {waypoints: [[18.994, 37.411, 18.344], [34.037, 9.756, 23.789]], planned_length: 31.949, driven_length: 31.0887, optimal_time: 10.3629, step_limit: 63, oracle_steps: 32, min_clearance: 2.7047, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6565, average_visibility: 6.8952, dispersion: 0.9871, characteristic_dimension: 9.6736, tortuosity: 1.0, trap_depth: 0.0, score: 0.2202}
  - name: wall_hole-easy-022
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [9.295, 19.948, 16.645], heading: 0.347, pitch: 0.0}
    target: {center: [36.316, 36.997, 6.671], radius: 2.0}
    obstacles:
      - {center: [12.973, 41.187, 3.754], radius: 3.0}
      - {center: [15.107, 37.804, 3.754], radius: 3.0}
      - {center: [17.242, 34.421, 3.755], radius: 3.0}
      - {center: [19.376, 31.038, 3.755], radius: 3.0}
      - {center: [21.511, 27.655, 3.755], radius: 3.0}
      - {center: [23.646, 24.272, 3.755], radius: 3.0}
      - {center: [25.78, 20.89, 3.755], radius: 3.0}
      - {center: [27.915, 17.507, 3.756], radius: 3.0}
      - {center: [30.049, 14.124, 3.756], radius: 3.0}
      - {center: [13.981, 41.823, 7.572], radius: 3.0}
      - {center: [16.115, 38.44, 7.573], radius: 3.0}
      - {center: [18.25, 35.057, 7.573], radius: 3.0}
      - {center: [20.384, 31.674, 7.573], radius: 3.0}
      - {center: [24.654, 24.909, 7.574], radius: 3.0}
      - {center: [26.788, 21.526, 7.574], radius: 3.0}
      - {center: [28.923, 18.143, 7.574], radius: 3.0}
      - {center: [31.057, 14.76, 7.574], radius: 3.0}
      - {center: [14.989, 42.459, 11.391], radius: 3.0}
      - {center: [17.123, 39.076, 11.391], radius: 3.0}
      - {center: [19.258, 35.694, 11.391], radius: 3.0}
      - {center: [27.796, 22.162, 11.392], radius: 3.0}
      - {center: [29.931, 18.779, 11.392], radius: 3.0}
      - {center: [32.065, 15.396, 11.392], radius: 3.0}
      - {center: [15.997, 43.096, 15.209], radius: 3.0}
      - {center: [18.131, 39.713, 15.209], radius: 3.0}
      - {center: [28.804, 22.798, 15.21], radius: 3.0}
      - {center: [30.939, 19.416, 15.21], radius: 3.0}
      - {center: [33.073, 16.033, 15.211], radius: 3.0}
      - {center: [17.005, 43.732, 19.027], radius: 3.0}
      - {center: [19.139, 40.349, 19.027], radius: 3.0}
      - {center: [21.274, 36.966, 19.028], radius: 3.0}
      - {center: [27.678, 26.818, 19.028], radius: 3.0}
      - {center: [29.812, 23.435, 19.029], radius: 3.0}
      - {center: [31.947, 20.052, 19.029], radius: 3.0}
      - {center: [34.081, 16.669, 19.029], radius: 3.0}
      - {center: [18.013, 44.368, 22.845], radius: 3.0}
      - {center: [20.147, 40.985, 22.846], radius: 3.0}
      - {center: [22.282, 37.602, 22.846], radius: 3.0}
      - {center: [24.416, 34.22, 22.846], radius: 3.0}
      - {center: [26.551, 30.837, 22.846], radius: 3.0}
      - {center: [28.686, 27.454, 22.847], radius: 3.0}
      - {center: [30.82, 24.071, 22.847], radius: 3.0}
      - {center: [32.955, 20.688, 22.847], radius: 3.0}
      - {center: [35.089, 17.305, 22.847], radius: 3.0}
      - {center: [19.021, 45.004, 26.664], radius: 3.0}
      - {center: [21.155, 41.622, 26.664], radius: 3.0}
      - {center: [23.29, 38.239, 26.664], radius: 3.0}
      - {center: [25.424, 34.856, 26.664], radius: 3.0}
      - {center: [27.559, 31.473, 26.665], radius: 3.0}
      - {center: [29.694, 28.09, 26.665], radius: 3.0}
      - {center: [31.828, 24.707, 26.665], radius: 3.0}
      - {center: [33.963, 21.324, 26.665], radius: 3.0}
      - {center: [36.097, 17.942, 26.666], radius: 3.0}
    oracle: {waypoints: [[9.295, 19.948, 16.645], [36.316, 36.997, 6.671]], planned_length: 33.4706, driven_length: 31.7055, optimal_time: 10.5685, step_limit: 64, oracle_steps: 33, min_clearance: 2.4632, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6574, average_visibility: 6.8695, dispersion: 1.2889, characteristic_dimension: 9.7351, tortuosity: 1.0, trap_depth: 0.0, score: 0.2262}
  - name: wall_hole-easy-023
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 59
    start: {position: [40.508, 9.394, 38.923], heading: -2.905, pitch: 0.0}
    target: {center: [10.001, 7.989, 42.768], radius: 2.0}
    obstacles:
      - {center: [26.547, 3.901, 48.288], radius: 3.0}
      - {center: [26.211, 1.845, 44.873], radius: 3.0}
      - {center: [26.47, 9.383, 49.68], radius: 3.0}
      - {center: [26.134, 7.327, 46.266], radius: 3.0}
      - {center: [25.127, 1.16, 36.021], radius: 3.0}
      - {center: [26.058, 12.809, 47.658], radius: 3.0}
      - {center: [24.379, 2.531, 30.584], radius: 3.0}
      - {center: [24.043, 0.475, 27.169], radius: 3.0}
      - {center: [25.981, 18.291, 49.051], radius: 3.0}
      - {center: [25.645, 16.236, 45.636], radius: 3.0}
      - {center: [25.309, 14.18, 42.221], radius: 3.0}
      - {center: [23.966, 5.957, 28.562], radius: 3.0}
      - {center: [23.63, 3.901, 25.147], radius: 3.0}
      - {center: [25.568, 21.718, 47.029], radius: 3.0}
      - {center: [25.232, 19.662, 43.614], radius: 3.0}
      - {center: [24.897, 17.606, 40.199], radius: 3.0}
      - {center: [24.561, 15.551, 36.784], radius: 3.0}
      - {center: [24.225, 13.495, 33.369], radius: 3.0}
      - {center: [23.889, 11.439, 29.955], radius: 3.0}
      - {center: [23.553, 9.383, 26.54], radius: 3.0}
      - {center: [23.218, 7.328, 23.125], radius: 3.0}
      - {center: [25.491, 27.2, 48.422], radius: 3.0}
      - {center: [25.155, 25.144, 45.007], radius: 3.0}
      - {center: [24.82, 23.089, 41.592], radius: 3.0}
      - {center: [24.484, 21.033, 38.177], radius: 3.0}
      - {center: [24.148, 18.977, 34.762], radius: 3.0}
      - {center: [23.812, 16.921, 31.347], radius: 3.0}
      - {center: [23.477, 14.866, 27.932], radius: 3.0}
      - {center: [23.141, 12.81, 24.518], radius: 3.0}
      - {center: [22.805, 10.754, 21.103], radius: 3.0}
      - {center: [25.079, 30.627, 46.399], radius: 3.0}
      - {center: [24.743, 28.571, 42.985], radius: 3.0}
      - {center: [24.407, 26.515, 39.57], radius: 3.0}
      - {center: [24.071, 24.459, 36.155], radius: 3.0}
      - {center: [23.735, 22.404, 32.74], radius: 3.0}
      - {center: [23.4, 20.348, 29.325], radius: 3.0}
      - {center: [23.064, 18.292, 25.91], radius: 3.0}
      - {center: [22.728, 16.236, 22.495], radius: 3.0}
      - {center: [22.392, 14.181, 19.081], radius: 3.0}
    oracle: {waypoints: [[40.508, 9.394, 38.923], [10.001, 7.989, 42.768]], planned_length: 30.7804, driven_length: 29.4056, optimal_time: 9.8019, step_limit: 59, oracle_steps: 30, min_clearance: 2.4774, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.658, average_visibility: 6.8086, dispersion: 0.928, characteristic_dimension: 8.969, tortuosity: 1.0, trap_depth: 0.0, score: 0.2317}
  - name: wall_hole-easy-024
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 58
    start: {position: [37.139, 44.401, 44.008], heading: -2.063, pitch: 0.0}
    target: {center: [38.08, 14.542, 38.864], radius: 2.0}
    obstacles:
      - {center: [49.503, 33.692, 30.64], radius: 3.0}
      - {center: [46.13, 33.953, 28.507], radius: 3.0}
      - {center: [42.756, 34.214, 26.374], radius: 3.0}
      - {center: [39.382, 34.475, 24.241], radius: 3.0}
      - {center: [36.008, 34.736, 22.109], radius: 3.0}
      - {center: [32.634, 34.997, 19.976], radius: 3.0}
      - {center: [47.358, 33.053, 33.955], radius: 3.0}
      - {center: [43.984, 33.314, 31.822], radius: 3.0}
      - {center: [40.611, 33.575, 29.689], radius: 3.0}
      - {center: [37.237, 33.836, 27.557], radius: 3.0}
      - {center: [33.863, 34.097, 25.424], radius: 3.0}
      - {center: [30.489, 34.358, 23.291], radius: 3.0}
      - {center: [48.587, 32.153, 39.403], radius: 3.0}
      - {center: [45.213, 32.414, 37.27], radius: 3.0}
      - {center: [35.092, 33.197, 30.872], radius: 3.0}
      - {center: [31.718, 33.458, 28.739], radius: 3.0}
      - {center: [28.344, 33.719, 26.606], radius: 3.0}
      - {center: [49.815, 31.253, 44.851], radius: 3.0}
      - {center: [46.442, 31.514, 42.718], radius: 3.0}
      - {center: [32.946, 32.558, 34.187], radius: 3.0}
      - {center: [29.572, 32.819, 32.054], radius: 3.0}
      - {center: [26.199, 33.08, 29.921], radius: 3.0}
      - {center: [47.67, 30.614, 48.166], radius: 3.0}
      - {center: [44.296, 30.875, 46.033], radius: 3.0}
      - {center: [27.427, 32.181, 35.369], radius: 3.0}
      - {center: [24.053, 32.442, 33.236], radius: 3.0}
      - {center: [42.151, 30.237, 49.349], radius: 3.0}
      - {center: [38.777, 30.498, 47.216], radius: 3.0}
      - {center: [28.656, 31.281, 40.817], radius: 3.0}
      - {center: [25.282, 31.542, 38.684], radius: 3.0}
      - {center: [21.908, 31.803, 36.551], radius: 3.0}
      - {center: [33.258, 30.12, 48.398], radius: 3.0}
      - {center: [29.885, 30.381, 46.265], radius: 3.0}
      - {center: [26.511, 30.642, 44.132], radius: 3.0}
      - {center: [23.137, 30.903, 41.999], radius: 3.0}
      - {center: [19.763, 31.164, 39.866], radius: 3.0}
      - {center: [27.739, 29.742, 49.58], radius: 3.0}
      - {center: [24.366, 30.003, 47.447], radius: 3.0}
      - {center: [20.992, 30.264, 45.314], radius: 3.0}
      - {center: [17.618, 30.525, 43.182], radius: 3.0}
      - {center: [18.847, 29.625, 48.63], radius: 3.0}
      - {center: [15.473, 29.886, 46.497], radius: 3.0}
    oracle: {waypoints: [[37.139, 44.401, 44.008], [38.08, 14.542, 38.864]], planned_length: 30.3135, driven_length: 28.9909, optimal_time: 9.6636, step_limit: 58, oracle_steps: 30, min_clearance: 2.7925, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.657, average_visibility: 6.874, dispersion: 1.2575, characteristic_dimension: 9.1258, tortuosity: 1.0, trap_depth: 0.0, score: 0.2347}
  - name: wall_hole-easy-025
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [40.625, 29.62, 37.925], heading: -2.655, pitch: 0.0}
    target: {center: [9.419, 13.525, 30.681], radius: 2.0}
    obstacles:
      - {center: [19.279, 38.944, 20.989], radius: 3.0}
      - {center: [18.823, 38.082, 24.869], radius: 3.0}
      - {center: [18.367, 37.221, 28.748], radius: 3.0}
      - {center: [17.911, 36.359, 32.627], radius: 3.0}
      - {center: [17.455, 35.497, 36.507], radius: 3.0}
      - {center: [16.998, 34.635, 40.386], radius: 3.0}
      - {center: [16.542, 33.773, 44.265], radius: 3.0}
      - {center: [16.086, 32.912, 48.145], radius: 3.0}
      - {center: [21.195, 35.475, 20.444], radius: 3.0}
      - {center: [20.738, 34.614, 24.323], radius: 3.0}
      - {center: [20.282, 33.752, 28.203], radius: 3.0}
      - {center: [19.826, 32.89, 32.082], radius: 3.0}
      - {center: [19.37, 32.028, 35.961], radius: 3.0}
      - {center: [18.914, 31.166, 39.841], radius: 3.0}
      - {center: [18.458, 30.305, 43.72], radius: 3.0}
      - {center: [18.002, 29.443, 47.599], radius: 3.0}
      - {center: [23.11, 32.007, 19.899], radius: 3.0}
      - {center: [22.654, 31.145, 23.778], radius: 3.0}
      - {center: [22.198, 30.283, 27.657], radius: 3.0}
      - {center: [21.742, 29.421, 31.537], radius: 3.0}
      - {center: [20.374, 26.836, 43.175], radius: 3.0}
      - {center: [19.918, 25.974, 47.054], radius: 3.0}
      - {center: [25.026, 28.538, 19.353], radius: 3.0}
      - {center: [24.57, 27.676, 23.232], radius: 3.0}
      - {center: [24.114, 26.814, 27.112], radius: 3.0}
      - {center: [22.289, 23.367, 42.629], radius: 3.0}
      - {center: [21.833, 22.505, 46.508], radius: 3.0}
      - {center: [26.942, 25.069, 18.808], radius: 3.0}
      - {center: [26.486, 24.207, 22.687], radius: 3.0}
      - {center: [26.029, 23.345, 26.566], radius: 3.0}
      - {center: [24.205, 19.898, 42.084], radius: 3.0}
      - {center: [23.749, 19.036, 45.963], radius: 3.0}
      - {center: [23.293, 18.174, 49.842], radius: 3.0}
      - {center: [28.857, 21.6, 18.262], radius: 3.0}
      - {center: [28.401, 20.738, 22.142], radius: 3.0}
      - {center: [27.945, 19.876, 26.021], radius: 3.0}
      - {center: [27.489, 19.015, 29.9], radius: 3.0}
      - {center: [26.577, 17.291, 37.659], radius: 3.0}
      - {center: [26.121, 16.429, 41.538], radius: 3.0}
      - {center: [25.665, 15.567, 45.418], radius: 3.0}
      - {center: [25.209, 14.706, 49.297], radius: 3.0}
      - {center: [30.773, 18.131, 17.717], radius: 3.0}
      - {center: [30.317, 17.269, 21.596], radius: 3.0}
      - {center: [29.861, 16.408, 25.476], radius: 3.0}
      - {center: [29.405, 15.546, 29.355], radius: 3.0}
      - {center: [28.949, 14.684, 33.234], radius: 3.0}
      - {center: [28.492, 13.822, 37.114], radius: 3.0}
      - {center: [28.036, 12.96, 40.993], radius: 3.0}
      - {center: [27.58, 12.099, 44.872], radius: 3.0}
      - {center: [27.124, 11.237, 48.752], radius: 3.0}
      - {center: [32.689, 14.662, 17.172], radius: 3.0}
      - {center: [32.233, 13.801, 21.051], radius: 3.0}
      - {center: [31.776, 12.939, 24.93], radius: 3.0}
      - {center: [31.32, 12.077, 28.81], radius: 3.0}
      - {center: [30.864, 11.215, 32.689], radius: 3.0}
      - {center: [30.408, 10.353, 36.568], radius: 3.0}
      - {center: [29.952, 9.492, 40.448], radius: 3.0}
      - {center: [29.496, 8.63, 44.327], radius: 3.0}
      - {center: [29.04, 7.768, 48.206], radius: 3.0}
      - {center: [34.604, 11.194, 16.626], radius: 3.0}
      - {center: [34.148, 10.332, 20.506], radius: 3.0}
      - {center: [33.692, 9.47, 24.385], radius: 3.0}
      - {center: [33.236, 8.608, 28.264], radius: 3.0}
      - {center: [32.78, 7.746, 32.144], radius: 3.0}
      - {center: [32.324, 6.885, 36.023], radius: 3.0}
      - {center: [31.868, 6.023, 39.902], radius: 3.0}
      - {center: [31.412, 5.161, 43.782], radius: 3.0}
      - {center: [30.956, 4.299, 47.661], radius: 3.0}
    oracle: {waypoints: [[40.625, 29.62, 37.925], [9.419, 13.525, 30.681]], planned_length: 35.8516, driven_length: 34.2687, optimal_time: 11.4229, step_limit: 69, oracle_steps: 35, min_clearance: 2.4793, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6579, average_visibility: 6.8799, dispersion: 1.0069, characteristic_dimension: 9.2001, tortuosity: 1.0, trap_depth: 0.0, score: 0.2281}
  - name: wall_hole-easy-026
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [9.26, 37.612, 37.735], heading: -0.215, pitch: 0.0}
    target: {center: [36.786, 24.455, 30.468], radius: 2.0}
    obstacles:
      - {center: [26.011, 44.768, 16.342], radius: 3.0}
      - {center: [24.416, 41.138, 16.87], radius: 3.0}
      - {center: [22.82, 37.509, 17.398], radius: 3.0}
      - {center: [21.225, 33.879, 17.926], radius: 3.0}
      - {center: [19.629, 30.249, 18.454], radius: 3.0}
      - {center: [18.034, 26.619, 18.983], radius: 3.0}
      - {center: [16.438, 22.989, 19.511], radius: 3.0}
      - {center: [14.843, 19.359, 20.039], radius: 3.0}
      - {center: [13.247, 15.73, 20.567], radius: 3.0}
      - {center: [27.074, 44.862, 20.197], radius: 3.0}
      - {center: [25.478, 41.232, 20.725], radius: 3.0}
      - {center: [23.883, 37.602, 21.253], radius: 3.0}
      - {center: [22.287, 33.973, 21.782], radius: 3.0}
      - {center: [20.692, 30.343, 22.31], radius: 3.0}
      - {center: [19.096, 26.713, 22.838], radius: 3.0}
      - {center: [17.501, 23.083, 23.366], radius: 3.0}
      - {center: [15.905, 19.453, 23.894], radius: 3.0}
      - {center: [14.31, 15.823, 24.422], radius: 3.0}
      - {center: [28.136, 44.956, 24.052], radius: 3.0}
      - {center: [26.541, 41.326, 24.58], radius: 3.0}
      - {center: [24.945, 37.696, 25.109], radius: 3.0}
      - {center: [23.35, 34.066, 25.637], radius: 3.0}
      - {center: [21.754, 30.437, 26.165], radius: 3.0}
      - {center: [20.159, 26.807, 26.693], radius: 3.0}
      - {center: [18.563, 23.177, 27.221], radius: 3.0}
      - {center: [16.968, 19.547, 27.749], radius: 3.0}
      - {center: [15.372, 15.917, 28.277], radius: 3.0}
      - {center: [29.199, 45.05, 27.907], radius: 3.0}
      - {center: [27.603, 41.42, 28.436], radius: 3.0}
      - {center: [26.008, 37.79, 28.964], radius: 3.0}
      - {center: [24.412, 34.16, 29.492], radius: 3.0}
      - {center: [19.626, 23.271, 31.076], radius: 3.0}
      - {center: [18.03, 19.641, 31.604], radius: 3.0}
      - {center: [16.435, 16.011, 32.132], radius: 3.0}
      - {center: [30.261, 45.143, 31.763], radius: 3.0}
      - {center: [28.666, 41.514, 32.291], radius: 3.0}
      - {center: [27.071, 37.884, 32.819], radius: 3.0}
      - {center: [20.689, 23.365, 34.931], radius: 3.0}
      - {center: [19.093, 19.735, 35.459], radius: 3.0}
      - {center: [17.498, 16.105, 35.987], radius: 3.0}
      - {center: [31.324, 45.237, 35.618], radius: 3.0}
      - {center: [29.729, 41.607, 36.146], radius: 3.0}
      - {center: [28.133, 37.978, 36.674], radius: 3.0}
      - {center: [21.751, 23.458, 38.786], radius: 3.0}
      - {center: [20.156, 19.829, 39.314], radius: 3.0}
      - {center: [18.56, 16.199, 39.843], radius: 3.0}
      - {center: [32.387, 45.331, 39.473], radius: 3.0}
      - {center: [30.791, 41.701, 40.001], radius: 3.0}
      - {center: [29.196, 38.071, 40.529], radius: 3.0}
      - {center: [27.6, 34.442, 41.057], radius: 3.0}
      - {center: [24.409, 27.182, 42.113], radius: 3.0}
      - {center: [22.814, 23.552, 42.641], radius: 3.0}
      - {center: [21.218, 19.922, 43.17], radius: 3.0}
      - {center: [19.623, 16.293, 43.698], radius: 3.0}
      - {center: [33.449, 45.425, 43.328], radius: 3.0}
      - {center: [31.854, 41.795, 43.856], radius: 3.0}
      - {center: [30.258, 38.165, 44.384], radius: 3.0}
      - {center: [28.663, 34.535, 44.912], radius: 3.0}
      - {center: [27.067, 30.906, 45.44], radius: 3.0}
      - {center: [25.472, 27.276, 45.969], radius: 3.0}
      - {center: [23.876, 23.646, 46.497], radius: 3.0}
      - {center: [22.281, 20.016, 47.025], radius: 3.0}
      - {center: [20.685, 16.386, 47.553], radius: 3.0}
      - {center: [34.512, 45.519, 47.183], radius: 3.0}
      - {center: [32.916, 41.889, 47.711], radius: 3.0}
      - {center: [31.321, 38.259, 48.239], radius: 3.0}
      - {center: [29.725, 34.629, 48.767], radius: 3.0}
      - {center: [28.13, 30.999, 49.296], radius: 3.0}
      - {center: [26.534, 27.37, 49.824], radius: 3.0}
    oracle: {waypoints: [[9.26, 37.612, 37.735], [36.786, 24.455, 30.468]], planned_length: 31.3623, driven_length: 30.0961, optimal_time: 10.032, step_limit: 61, oracle_steps: 31, min_clearance: 2.393, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6569, average_visibility: 6.9025, dispersion: 1.0919, characteristic_dimension: 8.889, tortuosity: 1.0, trap_depth: 0.0, score: 0.2341}
  - name: wall_hole-easy-027
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 60
    start: {position: [18.544, 22.153, 36.91], heading: -0.184, pitch: 0.0}
    target: {center: [43.324, 6.25, 26.953], radius: 2.0}
    obstacles:
      - {center: [23.538, 0.688, 41.233], radius: 3.0}
      - {center: [25.939, 3.149, 43.278], radius: 3.0}
      - {center: [28.34, 5.61, 45.322], radius: 3.0}
      - {center: [30.74, 8.071, 47.366], radius: 3.0}
      - {center: [33.141, 10.532, 49.41], radius: 3.0}
      - {center: [21.395, 0.626, 35.999], radius: 3.0}
      - {center: [23.796, 3.087, 38.043], radius: 3.0}
      - {center: [26.196, 5.548, 40.087], radius: 3.0}
      - {center: [28.597, 8.009, 42.131], radius: 3.0}
      - {center: [30.998, 10.47, 44.176], radius: 3.0}
      - {center: [33.399, 12.931, 46.22], radius: 3.0}
      - {center: [35.8, 15.392, 48.264], radius: 3.0}
      - {center: [19.251, 0.563, 30.764], radius: 3.0}
      - {center: [21.652, 3.024, 32.808], radius: 3.0}
      - {center: [24.053, 5.485, 34.852], radius: 3.0}
      - {center: [26.454, 7.947, 36.897], radius: 3.0}
      - {center: [28.855, 10.408, 38.941], radius: 3.0}
      - {center: [31.256, 12.869, 40.985], radius: 3.0}
      - {center: [33.656, 15.33, 43.029], radius: 3.0}
      - {center: [36.057, 17.791, 45.074], radius: 3.0}
      - {center: [38.458, 20.252, 47.118], radius: 3.0}
      - {center: [19.509, 2.962, 27.573], radius: 3.0}
      - {center: [21.91, 5.423, 29.618], radius: 3.0}
      - {center: [24.311, 7.884, 31.662], radius: 3.0}
      - {center: [33.914, 17.729, 39.839], radius: 3.0}
      - {center: [36.315, 20.19, 41.883], radius: 3.0}
      - {center: [38.716, 22.651, 43.927], radius: 3.0}
      - {center: [19.767, 5.361, 24.383], radius: 3.0}
      - {center: [22.167, 7.822, 26.427], radius: 3.0}
      - {center: [24.568, 10.283, 28.471], radius: 3.0}
      - {center: [34.171, 20.128, 36.648], radius: 3.0}
      - {center: [36.572, 22.589, 38.693], radius: 3.0}
      - {center: [38.973, 25.05, 40.737], radius: 3.0}
      - {center: [20.024, 7.76, 21.192], radius: 3.0}
      - {center: [22.425, 10.221, 23.237], radius: 3.0}
      - {center: [24.826, 12.682, 25.281], radius: 3.0}
      - {center: [34.429, 22.526, 33.458], radius: 3.0}
      - {center: [36.83, 24.988, 35.502], radius: 3.0}
      - {center: [39.231, 27.449, 37.546], radius: 3.0}
      - {center: [20.282, 10.158, 18.002], radius: 3.0}
      - {center: [22.683, 12.62, 20.046], radius: 3.0}
      - {center: [25.083, 15.081, 22.09], radius: 3.0}
      - {center: [27.484, 17.542, 24.135], radius: 3.0}
      - {center: [29.885, 20.003, 26.179], radius: 3.0}
      - {center: [32.286, 22.464, 28.223], radius: 3.0}
      - {center: [34.687, 24.925, 30.267], radius: 3.0}
      - {center: [37.087, 27.386, 32.312], radius: 3.0}
      - {center: [39.488, 29.848, 34.356], radius: 3.0}
      - {center: [20.539, 12.557, 14.811], radius: 3.0}
      - {center: [22.94, 15.018, 16.856], radius: 3.0}
      - {center: [25.341, 17.48, 18.9], radius: 3.0}
      - {center: [27.742, 19.941, 20.944], radius: 3.0}
      - {center: [30.143, 22.402, 22.988], radius: 3.0}
      - {center: [32.543, 24.863, 25.033], radius: 3.0}
      - {center: [34.944, 27.324, 27.077], radius: 3.0}
      - {center: [37.345, 29.785, 29.121], radius: 3.0}
      - {center: [39.746, 32.246, 31.165], radius: 3.0}
      - {center: [20.797, 14.956, 11.621], radius: 3.0}
      - {center: [23.198, 17.417, 13.665], radius: 3.0}
      - {center: [25.599, 19.878, 15.709], radius: 3.0}
      - {center: [27.999, 22.34, 17.754], radius: 3.0}
      - {center: [30.4, 24.801, 19.798], radius: 3.0}
      - {center: [32.801, 27.262, 21.842], radius: 3.0}
      - {center: [35.202, 29.723, 23.886], radius: 3.0}
      - {center: [37.603, 32.184, 25.931], radius: 3.0}
      - {center: [40.003, 34.645, 27.975], radius: 3.0}
    oracle: {waypoints: [[18.544, 22.153, 36.91], [43.324, 6.25, 26.953]], planned_length: 31.0821, driven_length: 29.5547, optimal_time: 9.8516, step_limit: 60, oracle_steps: 31, min_clearance: 4.7161, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0003, average_visibility: 6.9674, dispersion: 1.1164, characteristic_dimension: 10.3424, tortuosity: 1.0, trap_depth: 0.0, score: 0.1401}
  - name: wall_hole-easy-028
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [5.197, 21.76, 8.442], heading: 0.258, pitch: 0.0}
    target: {center: [40.444, 18.886, 13.49], radius: 2.0}
    obstacles:
      - {center: [17.641, 13.575, 31.994], radius: 3.0}
      - {center: [18.184, 17.119, 30.222], radius: 3.0}
      - {center: [18.727, 20.664, 28.449], radius: 3.0}
      - {center: [19.27, 24.208, 26.677], radius: 3.0}
      - {center: [19.813, 27.753, 24.904], radius: 3.0}
      - {center: [20.356, 31.298, 23.132], radius: 3.0}
      - {center: [20.898, 34.842, 21.36], radius: 3.0}
      - {center: [21.441, 38.387, 19.587], radius: 3.0}
      - {center: [21.984, 41.931, 17.815], radius: 3.0}
      - {center: [18.0, 11.749, 28.453], radius: 3.0}
      - {center: [18.542, 15.294, 26.68], radius: 3.0}
      - {center: [19.085, 18.838, 24.908], radius: 3.0}
      - {center: [19.628, 22.383, 23.136], radius: 3.0}
      - {center: [20.171, 25.927, 21.363], radius: 3.0}
      - {center: [20.714, 29.472, 19.591], radius: 3.0}
      - {center: [21.257, 33.017, 17.819], radius: 3.0}
      - {center: [21.8, 36.561, 16.046], radius: 3.0}
      - {center: [22.342, 40.106, 14.274], radius: 3.0}
      - {center: [18.358, 9.924, 24.912], radius: 3.0}
      - {center: [18.901, 13.468, 23.139], radius: 3.0}
      - {center: [19.444, 17.013, 21.367], radius: 3.0}
      - {center: [19.986, 20.557, 19.595], radius: 3.0}
      - {center: [20.529, 24.102, 17.822], radius: 3.0}
      - {center: [21.072, 27.647, 16.05], radius: 3.0}
      - {center: [21.615, 31.191, 14.278], radius: 3.0}
      - {center: [22.158, 34.736, 12.505], radius: 3.0}
      - {center: [22.701, 38.28, 10.733], radius: 3.0}
      - {center: [18.716, 8.098, 21.371], radius: 3.0}
      - {center: [19.259, 11.643, 19.598], radius: 3.0}
      - {center: [19.802, 15.187, 17.826], radius: 3.0}
      - {center: [21.973, 29.366, 10.737], radius: 3.0}
      - {center: [22.516, 32.91, 8.964], radius: 3.0}
      - {center: [23.059, 36.455, 7.192], radius: 3.0}
      - {center: [19.074, 6.273, 17.83], radius: 3.0}
      - {center: [19.617, 9.817, 16.057], radius: 3.0}
      - {center: [20.16, 13.362, 14.285], radius: 3.0}
      - {center: [22.332, 27.54, 7.195], radius: 3.0}
      - {center: [22.874, 31.085, 5.423], radius: 3.0}
      - {center: [23.417, 34.629, 3.651], radius: 3.0}
      - {center: [19.433, 4.447, 14.289], radius: 3.0}
      - {center: [19.976, 7.992, 12.516], radius: 3.0}
      - {center: [20.518, 11.536, 10.744], radius: 3.0}
      - {center: [22.69, 25.715, 3.654], radius: 3.0}
      - {center: [23.233, 29.259, 1.882], radius: 3.0}
      - {center: [23.776, 32.804, 0.11], radius: 3.0}
      - {center: [19.791, 2.622, 10.747], radius: 3.0}
      - {center: [20.334, 6.166, 8.975], radius: 3.0}
      - {center: [20.877, 9.711, 7.203], radius: 3.0}
      - {center: [21.42, 13.256, 5.43], radius: 3.0}
      - {center: [22.505, 20.345, 1.886], radius: 3.0}
      - {center: [23.048, 23.889, 0.113], radius: 3.0}
      - {center: [20.149, 0.796, 7.206], radius: 3.0}
      - {center: [20.692, 4.341, 5.434], radius: 3.0}
      - {center: [21.235, 7.885, 3.662], radius: 3.0}
      - {center: [21.778, 11.43, 1.889], radius: 3.0}
      - {center: [22.321, 14.975, 0.117], radius: 3.0}
      - {center: [21.05, 2.515, 1.893], radius: 3.0}
      - {center: [21.593, 6.06, 0.121], radius: 3.0}
    oracle: {waypoints: [[5.197, 21.76, 8.442], [40.444, 18.886, 13.49]], planned_length: 35.7224, driven_length: 34.2723, optimal_time: 11.4241, step_limit: 69, oracle_steps: 35, min_clearance: 4.7718, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9993, average_visibility: 6.9547, dispersion: 0.9769, characteristic_dimension: 10.3335, tortuosity: 1.0, trap_depth: 0.0, score: 0.1376}
  - name: wall_hole-easy-029
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [43.817, 40.272, 32.062], heading: -2.362, pitch: 0.0}
    target: {center: [23.614, 16.302, 28.526], radius: 2.0}
    obstacles:
      - {center: [48.286, 15.228, 41.68], radius: 3.0}
      - {center: [47.783, 16.218, 37.837], radius: 3.0}
      - {center: [47.281, 17.208, 33.994], radius: 3.0}
      - {center: [46.779, 18.198, 30.151], radius: 3.0}
      - {center: [46.277, 19.188, 26.308], radius: 3.0}
      - {center: [45.775, 20.178, 22.465], radius: 3.0}
      - {center: [45.273, 21.168, 18.623], radius: 3.0}
      - {center: [44.77, 22.158, 14.78], radius: 3.0}
      - {center: [44.268, 23.148, 10.937], radius: 3.0}
      - {center: [45.255, 17.632, 42.695], radius: 3.0}
      - {center: [44.753, 18.622, 38.853], radius: 3.0}
      - {center: [44.25, 19.612, 35.01], radius: 3.0}
      - {center: [43.748, 20.603, 31.167], radius: 3.0}
      - {center: [43.246, 21.593, 27.324], radius: 3.0}
      - {center: [42.744, 22.583, 23.481], radius: 3.0}
      - {center: [42.242, 23.573, 19.638], radius: 3.0}
      - {center: [41.74, 24.563, 15.795], radius: 3.0}
      - {center: [41.237, 25.553, 11.952], radius: 3.0}
      - {center: [42.224, 20.037, 43.711], radius: 3.0}
      - {center: [41.722, 21.027, 39.868], radius: 3.0}
      - {center: [41.22, 22.017, 36.025], radius: 3.0}
      - {center: [40.717, 23.007, 32.182], radius: 3.0}
      - {center: [40.215, 23.997, 28.34], radius: 3.0}
      - {center: [39.713, 24.987, 24.497], radius: 3.0}
      - {center: [39.211, 25.977, 20.654], radius: 3.0}
      - {center: [38.709, 26.968, 16.811], radius: 3.0}
      - {center: [38.207, 27.958, 12.968], radius: 3.0}
      - {center: [39.193, 22.442, 44.727], radius: 3.0}
      - {center: [38.691, 23.432, 40.884], radius: 3.0}
      - {center: [38.189, 24.422, 37.041], radius: 3.0}
      - {center: [36.18, 28.382, 21.669], radius: 3.0}
      - {center: [35.678, 29.372, 17.827], radius: 3.0}
      - {center: [35.176, 30.362, 13.984], radius: 3.0}
      - {center: [36.162, 24.846, 45.742], radius: 3.0}
      - {center: [35.66, 25.837, 41.899], radius: 3.0}
      - {center: [35.158, 26.827, 38.056], radius: 3.0}
      - {center: [33.149, 30.787, 22.685], radius: 3.0}
      - {center: [32.647, 31.777, 18.842], radius: 3.0}
      - {center: [32.145, 32.767, 14.999], radius: 3.0}
      - {center: [33.131, 27.251, 46.758], radius: 3.0}
      - {center: [32.629, 28.241, 42.915], radius: 3.0}
      - {center: [32.127, 29.231, 39.072], radius: 3.0}
      - {center: [30.118, 33.192, 23.701], radius: 3.0}
      - {center: [29.616, 34.182, 19.858], radius: 3.0}
      - {center: [29.114, 35.172, 16.015], radius: 3.0}
      - {center: [30.101, 29.656, 47.773], radius: 3.0}
      - {center: [29.598, 30.646, 43.931], radius: 3.0}
      - {center: [29.096, 31.636, 40.088], radius: 3.0}
      - {center: [28.594, 32.626, 36.245], radius: 3.0}
      - {center: [28.092, 33.616, 32.402], radius: 3.0}
      - {center: [27.59, 34.606, 28.559], radius: 3.0}
      - {center: [27.088, 35.596, 24.716], radius: 3.0}
      - {center: [26.585, 36.586, 20.873], radius: 3.0}
      - {center: [26.083, 37.576, 17.031], radius: 3.0}
      - {center: [27.07, 32.061, 48.789], radius: 3.0}
      - {center: [26.568, 33.051, 44.946], radius: 3.0}
      - {center: [26.065, 34.041, 41.103], radius: 3.0}
      - {center: [25.563, 35.031, 37.26], radius: 3.0}
      - {center: [25.061, 36.021, 33.418], radius: 3.0}
      - {center: [24.559, 37.011, 29.575], radius: 3.0}
      - {center: [24.057, 38.001, 25.732], radius: 3.0}
      - {center: [23.555, 38.991, 21.889], radius: 3.0}
      - {center: [23.052, 39.981, 18.046], radius: 3.0}
      - {center: [24.039, 34.465, 49.805], radius: 3.0}
      - {center: [23.537, 35.455, 45.962], radius: 3.0}
      - {center: [23.035, 36.445, 42.119], radius: 3.0}
      - {center: [22.532, 37.435, 38.276], radius: 3.0}
      - {center: [22.03, 38.426, 34.433], radius: 3.0}
      - {center: [21.528, 39.416, 30.59], radius: 3.0}
      - {center: [21.026, 40.406, 26.747], radius: 3.0}
      - {center: [20.524, 41.396, 22.905], radius: 3.0}
      - {center: [20.022, 42.386, 19.062], radius: 3.0}
    oracle: {waypoints: [[43.817, 40.272, 32.062], [23.614, 16.302, 28.526]], planned_length: 31.5472, driven_length: 30.458, optimal_time: 10.1527, step_limit: 61, oracle_steps: 31, min_clearance: 4.8526, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9998, average_visibility: 6.9512, dispersion: 1.2656, characteristic_dimension: 10.5203, tortuosity: 1.0, trap_depth: 0.0, score: 0.1409}
  - name: wall_hole-easy-030
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [25.335, 19.646, 27.128], heading: 2.117, pitch: 0.0}
    target: {center: [7.113, 43.918, 34.099], radius: 2.0}
    obstacles:
      - {center: [0.768, 19.146, 31.917], radius: 3.0}
      - {center: [2.043, 21.046, 28.637], radius: 3.0}
      - {center: [3.319, 22.946, 25.356], radius: 3.0}
      - {center: [4.595, 24.846, 22.075], radius: 3.0}
      - {center: [5.87, 26.746, 18.794], radius: 3.0}
      - {center: [7.146, 28.646, 15.514], radius: 3.0}
      - {center: [8.421, 30.545, 12.233], radius: 3.0}
      - {center: [9.697, 32.445, 8.952], radius: 3.0}
      - {center: [2.475, 18.88, 37.304], radius: 3.0}
      - {center: [3.75, 20.78, 34.023], radius: 3.0}
      - {center: [5.026, 22.68, 30.743], radius: 3.0}
      - {center: [6.301, 24.58, 27.462], radius: 3.0}
      - {center: [7.577, 26.48, 24.181], radius: 3.0}
      - {center: [8.853, 28.38, 20.9], radius: 3.0}
      - {center: [10.128, 30.28, 17.62], radius: 3.0}
      - {center: [11.404, 32.18, 14.339], radius: 3.0}
      - {center: [12.679, 34.08, 11.058], radius: 3.0}
      - {center: [5.457, 20.514, 39.41], radius: 3.0}
      - {center: [6.733, 22.414, 36.129], radius: 3.0}
      - {center: [8.008, 24.314, 32.848], radius: 3.0}
      - {center: [9.284, 26.214, 29.568], radius: 3.0}
      - {center: [10.559, 28.114, 26.287], radius: 3.0}
      - {center: [11.835, 30.014, 23.006], radius: 3.0}
      - {center: [13.11, 31.914, 19.725], radius: 3.0}
      - {center: [14.386, 33.814, 16.445], radius: 3.0}
      - {center: [15.662, 35.714, 13.164], radius: 3.0}
      - {center: [8.439, 22.149, 41.516], radius: 3.0}
      - {center: [9.715, 24.049, 38.235], radius: 3.0}
      - {center: [10.991, 25.948, 34.954], radius: 3.0}
      - {center: [16.093, 33.548, 21.831], radius: 3.0}
      - {center: [17.368, 35.448, 18.551], radius: 3.0}
      - {center: [18.644, 37.348, 15.27], radius: 3.0}
      - {center: [11.422, 23.783, 43.622], radius: 3.0}
      - {center: [12.697, 25.683, 40.341], radius: 3.0}
      - {center: [13.973, 27.583, 37.06], radius: 3.0}
      - {center: [19.075, 35.182, 23.937], radius: 3.0}
      - {center: [20.351, 37.082, 20.656], radius: 3.0}
      - {center: [21.626, 38.982, 17.376], radius: 3.0}
      - {center: [14.404, 25.417, 45.728], radius: 3.0}
      - {center: [15.68, 27.317, 42.447], radius: 3.0}
      - {center: [16.955, 29.217, 39.166], radius: 3.0}
      - {center: [22.058, 36.816, 26.043], radius: 3.0}
      - {center: [23.333, 38.716, 22.762], radius: 3.0}
      - {center: [24.609, 40.616, 19.482], radius: 3.0}
      - {center: [17.387, 27.051, 47.834], radius: 3.0}
      - {center: [18.662, 28.951, 44.553], radius: 3.0}
      - {center: [19.938, 30.851, 41.272], radius: 3.0}
      - {center: [21.213, 32.751, 37.991], radius: 3.0}
      - {center: [22.489, 34.651, 34.711], radius: 3.0}
      - {center: [23.765, 36.551, 31.43], radius: 3.0}
      - {center: [25.04, 38.45, 28.149], radius: 3.0}
      - {center: [26.316, 40.35, 24.868], radius: 3.0}
      - {center: [27.591, 42.25, 21.588], radius: 3.0}
      - {center: [20.369, 28.685, 49.939], radius: 3.0}
      - {center: [21.645, 30.585, 46.659], radius: 3.0}
      - {center: [22.92, 32.485, 43.378], radius: 3.0}
      - {center: [24.196, 34.385, 40.097], radius: 3.0}
      - {center: [25.471, 36.285, 36.816], radius: 3.0}
      - {center: [26.747, 38.185, 33.536], radius: 3.0}
      - {center: [28.023, 40.085, 30.255], radius: 3.0}
      - {center: [29.298, 41.984, 26.974], radius: 3.0}
      - {center: [30.574, 43.884, 23.693], radius: 3.0}
      - {center: [24.627, 32.219, 48.765], radius: 3.0}
      - {center: [25.903, 34.119, 45.484], radius: 3.0}
      - {center: [27.178, 36.019, 42.203], radius: 3.0}
      - {center: [28.454, 37.919, 38.922], radius: 3.0}
      - {center: [29.729, 39.819, 35.642], radius: 3.0}
      - {center: [31.005, 41.719, 32.361], radius: 3.0}
      - {center: [32.28, 43.619, 29.08], radius: 3.0}
      - {center: [33.556, 45.518, 25.799], radius: 3.0}
    oracle: {waypoints: [[25.335, 19.646, 27.128], [7.113, 43.918, 34.099]], planned_length: 31.1411, driven_length: 30.1268, optimal_time: 10.0423, step_limit: 61, oracle_steps: 31, min_clearance: 4.8242, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0003, average_visibility: 6.9612, dispersion: 1.1799, characteristic_dimension: 12.3555, tortuosity: 1.0, trap_depth: 0.0, score: 0.111}
  - name: wall_hole-easy-031
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 68
    start: {position: [43.445, 43.934, 34.722], heading: -2.943, pitch: 0.0}
    target: {center: [11.319, 34.746, 24.916], radius: 2.0}
    obstacles:
      - {center: [34.674, 40.41, 8.403], radius: 3.0}
      - {center: [33.132, 43.035, 10.998], radius: 3.0}
      - {center: [31.589, 45.66, 13.592], radius: 3.0}
      - {center: [30.046, 48.284, 16.186], radius: 3.0}
      - {center: [34.619, 37.582, 11.232], radius: 3.0}
      - {center: [33.077, 40.207, 13.826], radius: 3.0}
      - {center: [31.534, 42.832, 16.42], radius: 3.0}
      - {center: [29.992, 45.457, 19.015], radius: 3.0}
      - {center: [28.449, 48.082, 21.609], radius: 3.0}
      - {center: [34.565, 34.754, 14.061], radius: 3.0}
      - {center: [33.022, 37.379, 16.655], radius: 3.0}
      - {center: [31.479, 40.004, 19.249], radius: 3.0}
      - {center: [29.937, 42.629, 21.843], radius: 3.0}
      - {center: [28.394, 45.254, 24.438], radius: 3.0}
      - {center: [26.852, 47.879, 27.032], radius: 3.0}
      - {center: [34.51, 31.927, 16.889], radius: 3.0}
      - {center: [32.967, 34.551, 19.483], radius: 3.0}
      - {center: [31.425, 37.176, 22.078], radius: 3.0}
      - {center: [25.254, 47.676, 32.455], radius: 3.0}
      - {center: [34.455, 29.099, 19.718], radius: 3.0}
      - {center: [32.913, 31.724, 22.312], radius: 3.0}
      - {center: [31.37, 34.349, 24.906], radius: 3.0}
      - {center: [25.2, 44.848, 35.283], radius: 3.0}
      - {center: [23.657, 47.473, 37.878], radius: 3.0}
      - {center: [34.401, 26.271, 22.546], radius: 3.0}
      - {center: [32.858, 28.896, 25.141], radius: 3.0}
      - {center: [31.315, 31.521, 27.735], radius: 3.0}
      - {center: [25.145, 42.02, 38.112], radius: 3.0}
      - {center: [23.602, 44.645, 40.706], radius: 3.0}
      - {center: [22.06, 47.27, 43.3], radius: 3.0}
      - {center: [34.346, 23.443, 25.375], radius: 3.0}
      - {center: [32.803, 26.068, 27.969], radius: 3.0}
      - {center: [31.261, 28.693, 30.563], radius: 3.0}
      - {center: [29.718, 31.318, 33.158], radius: 3.0}
      - {center: [28.175, 33.943, 35.752], radius: 3.0}
      - {center: [26.633, 36.568, 38.346], radius: 3.0}
      - {center: [25.09, 39.193, 40.94], radius: 3.0}
      - {center: [23.547, 41.818, 43.535], radius: 3.0}
      - {center: [22.005, 44.443, 46.129], radius: 3.0}
      - {center: [34.291, 20.616, 28.204], radius: 3.0}
      - {center: [32.749, 23.241, 30.798], radius: 3.0}
      - {center: [31.206, 25.865, 33.392], radius: 3.0}
      - {center: [29.663, 28.49, 35.986], radius: 3.0}
      - {center: [28.121, 31.115, 38.581], radius: 3.0}
      - {center: [26.578, 33.74, 41.175], radius: 3.0}
      - {center: [25.035, 36.365, 43.769], radius: 3.0}
      - {center: [23.493, 38.99, 46.363], radius: 3.0}
      - {center: [21.95, 41.615, 48.958], radius: 3.0}
      - {center: [34.237, 17.788, 31.032], radius: 3.0}
      - {center: [32.694, 20.413, 33.626], radius: 3.0}
      - {center: [31.151, 23.038, 36.221], radius: 3.0}
      - {center: [29.609, 25.663, 38.815], radius: 3.0}
      - {center: [28.066, 28.288, 41.409], radius: 3.0}
      - {center: [26.523, 30.912, 44.003], radius: 3.0}
      - {center: [24.981, 33.537, 46.598], radius: 3.0}
      - {center: [23.438, 36.162, 49.192], radius: 3.0}
    oracle: {waypoints: [[43.445, 43.934, 34.722], [11.319, 34.746, 24.916]], planned_length: 34.8232, driven_length: 33.781, optimal_time: 11.2603, step_limit: 68, oracle_steps: 35, min_clearance: 4.786, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9996, average_visibility: 6.9691, dispersion: 0.8747, characteristic_dimension: 10.0024, tortuosity: 1.0, trap_depth: 0.0, score: 0.1401}
  - name: wall_hole-easy-032
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [25.614, 5.74, 13.307], heading: 1.886, pitch: 0.0}
    target: {center: [30.837, 36.723, 11.377], radius: 2.0}
    obstacles:
      - {center: [6.051, 23.431, 16.658], radius: 3.0}
      - {center: [8.238, 22.857, 13.358], radius: 3.0}
      - {center: [10.425, 22.283, 10.059], radius: 3.0}
      - {center: [12.613, 21.709, 6.759], radius: 3.0}
      - {center: [14.8, 21.134, 3.46], radius: 3.0}
      - {center: [16.987, 20.56, 0.16], radius: 3.0}
      - {center: [9.334, 23.018, 18.906], radius: 3.0}
      - {center: [11.521, 22.444, 15.606], radius: 3.0}
      - {center: [13.708, 21.87, 12.307], radius: 3.0}
      - {center: [15.895, 21.295, 9.007], radius: 3.0}
      - {center: [18.082, 20.721, 5.708], radius: 3.0}
      - {center: [20.27, 20.147, 2.408], radius: 3.0}
      - {center: [12.617, 22.605, 21.153], radius: 3.0}
      - {center: [14.804, 22.031, 17.854], radius: 3.0}
      - {center: [16.991, 21.456, 14.554], radius: 3.0}
      - {center: [19.178, 20.882, 11.255], radius: 3.0}
      - {center: [23.552, 19.734, 4.656], radius: 3.0}
      - {center: [25.739, 19.159, 1.356], radius: 3.0}
      - {center: [15.899, 22.191, 23.401], radius: 3.0}
      - {center: [18.086, 21.617, 20.102], radius: 3.0}
      - {center: [20.274, 21.043, 16.802], radius: 3.0}
      - {center: [29.022, 18.746, 3.604], radius: 3.0}
      - {center: [31.209, 18.172, 0.305], radius: 3.0}
      - {center: [19.182, 21.778, 25.649], radius: 3.0}
      - {center: [21.369, 21.204, 22.35], radius: 3.0}
      - {center: [23.556, 20.63, 19.05], radius: 3.0}
      - {center: [32.305, 18.333, 5.852], radius: 3.0}
      - {center: [34.492, 17.758, 2.553], radius: 3.0}
      - {center: [22.465, 21.365, 27.897], radius: 3.0}
      - {center: [24.652, 20.791, 24.598], radius: 3.0}
      - {center: [26.839, 20.216, 21.298], radius: 3.0}
      - {center: [35.587, 17.919, 8.1], radius: 3.0}
      - {center: [37.775, 17.345, 4.801], radius: 3.0}
      - {center: [39.962, 16.771, 1.501], radius: 3.0}
      - {center: [25.747, 20.952, 30.145], radius: 3.0}
      - {center: [27.934, 20.377, 26.846], radius: 3.0}
      - {center: [30.122, 19.803, 23.546], radius: 3.0}
      - {center: [32.309, 19.229, 20.247], radius: 3.0}
      - {center: [34.496, 18.655, 16.947], radius: 3.0}
      - {center: [36.683, 18.08, 13.648], radius: 3.0}
      - {center: [38.87, 17.506, 10.348], radius: 3.0}
      - {center: [41.057, 16.932, 7.049], radius: 3.0}
      - {center: [43.244, 16.358, 3.749], radius: 3.0}
      - {center: [29.03, 20.538, 32.393], radius: 3.0}
      - {center: [31.217, 19.964, 29.094], radius: 3.0}
      - {center: [33.404, 19.39, 25.794], radius: 3.0}
      - {center: [35.591, 18.816, 22.495], radius: 3.0}
      - {center: [37.779, 18.241, 19.195], radius: 3.0}
      - {center: [39.966, 17.667, 15.896], radius: 3.0}
      - {center: [42.153, 17.093, 12.596], radius: 3.0}
      - {center: [44.34, 16.519, 9.297], radius: 3.0}
      - {center: [46.527, 15.944, 5.997], radius: 3.0}
      - {center: [32.313, 20.125, 34.641], radius: 3.0}
      - {center: [34.5, 19.551, 31.341], radius: 3.0}
      - {center: [36.687, 18.976, 28.042], radius: 3.0}
      - {center: [38.874, 18.402, 24.742], radius: 3.0}
      - {center: [41.061, 17.828, 21.443], radius: 3.0}
      - {center: [43.248, 17.254, 18.143], radius: 3.0}
      - {center: [45.436, 16.68, 14.844], radius: 3.0}
      - {center: [47.623, 16.105, 11.544], radius: 3.0}
      - {center: [49.81, 15.531, 8.245], radius: 3.0}
    oracle: {waypoints: [[25.614, 5.74, 13.307], [30.837, 36.723, 11.377]], planned_length: 31.4794, driven_length: 30.1301, optimal_time: 10.0434, step_limit: 61, oracle_steps: 31, min_clearance: 4.9208, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0002, average_visibility: 6.9515, dispersion: 0.7717, characteristic_dimension: 10.902, tortuosity: 1.0, trap_depth: 0.0, score: 0.1248}
  - name: wall_hole-easy-033
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 70
    start: {position: [21.616, 12.602, 26.412], heading: 1.193, pitch: 0.0}
    target: {center: [35.192, 44.116, 16.397], radius: 2.0}
    obstacles:
      - {center: [29.643, 20.934, 0.065], radius: 3.0}
      - {center: [32.095, 20.882, 3.225], radius: 3.0}
      - {center: [34.547, 20.83, 6.385], radius: 3.0}
      - {center: [36.999, 20.778, 9.545], radius: 3.0}
      - {center: [39.452, 20.725, 12.705], radius: 3.0}
      - {center: [41.904, 20.673, 15.865], radius: 3.0}
      - {center: [44.356, 20.621, 19.024], radius: 3.0}
      - {center: [46.808, 20.569, 22.184], radius: 3.0}
      - {center: [49.26, 20.517, 25.344], radius: 3.0}
      - {center: [26.872, 22.821, 2.247], radius: 3.0}
      - {center: [29.324, 22.769, 5.407], radius: 3.0}
      - {center: [31.776, 22.717, 8.567], radius: 3.0}
      - {center: [34.228, 22.665, 11.727], radius: 3.0}
      - {center: [36.68, 22.613, 14.886], radius: 3.0}
      - {center: [39.133, 22.56, 18.046], radius: 3.0}
      - {center: [41.585, 22.508, 21.206], radius: 3.0}
      - {center: [44.037, 22.456, 24.366], radius: 3.0}
      - {center: [46.489, 22.404, 27.526], radius: 3.0}
      - {center: [24.101, 24.709, 4.429], radius: 3.0}
      - {center: [26.553, 24.656, 7.589], radius: 3.0}
      - {center: [29.005, 24.604, 10.748], radius: 3.0}
      - {center: [31.457, 24.552, 13.908], radius: 3.0}
      - {center: [33.909, 24.5, 17.068], radius: 3.0}
      - {center: [36.361, 24.448, 20.228], radius: 3.0}
      - {center: [38.814, 24.395, 23.388], radius: 3.0}
      - {center: [41.266, 24.343, 26.547], radius: 3.0}
      - {center: [43.718, 24.291, 29.707], radius: 3.0}
      - {center: [21.33, 26.596, 6.61], radius: 3.0}
      - {center: [23.782, 26.544, 9.77], radius: 3.0}
      - {center: [26.234, 26.491, 12.93], radius: 3.0}
      - {center: [36.042, 26.282, 25.569], radius: 3.0}
      - {center: [38.495, 26.23, 28.729], radius: 3.0}
      - {center: [40.947, 26.178, 31.889], radius: 3.0}
      - {center: [18.559, 28.483, 8.792], radius: 3.0}
      - {center: [21.011, 28.431, 11.952], radius: 3.0}
      - {center: [23.463, 28.378, 15.112], radius: 3.0}
      - {center: [33.271, 28.17, 27.751], radius: 3.0}
      - {center: [35.723, 28.117, 30.911], radius: 3.0}
      - {center: [38.176, 28.065, 34.071], radius: 3.0}
      - {center: [15.787, 30.37, 10.974], radius: 3.0}
      - {center: [18.24, 30.318, 14.134], radius: 3.0}
      - {center: [20.692, 30.266, 17.293], radius: 3.0}
      - {center: [30.5, 30.057, 29.933], radius: 3.0}
      - {center: [32.952, 30.005, 33.092], radius: 3.0}
      - {center: [35.404, 29.952, 36.252], radius: 3.0}
      - {center: [13.016, 32.257, 13.155], radius: 3.0}
      - {center: [15.469, 32.205, 16.315], radius: 3.0}
      - {center: [17.921, 32.153, 19.475], radius: 3.0}
      - {center: [20.373, 32.101, 22.635], radius: 3.0}
      - {center: [22.825, 32.048, 25.795], radius: 3.0}
      - {center: [25.277, 31.996, 28.954], radius: 3.0}
      - {center: [27.729, 31.944, 32.114], radius: 3.0}
      - {center: [30.181, 31.892, 35.274], radius: 3.0}
      - {center: [32.633, 31.839, 38.434], radius: 3.0}
      - {center: [10.245, 34.144, 15.337], radius: 3.0}
      - {center: [12.697, 34.092, 18.497], radius: 3.0}
      - {center: [15.15, 34.04, 21.657], radius: 3.0}
      - {center: [17.602, 33.988, 24.817], radius: 3.0}
      - {center: [20.054, 33.935, 27.976], radius: 3.0}
      - {center: [22.506, 33.883, 31.136], radius: 3.0}
      - {center: [24.958, 33.831, 34.296], radius: 3.0}
      - {center: [27.41, 33.779, 37.456], radius: 3.0}
      - {center: [29.862, 33.727, 40.616], radius: 3.0}
      - {center: [7.474, 36.031, 17.519], radius: 3.0}
      - {center: [9.926, 35.979, 20.679], radius: 3.0}
      - {center: [12.378, 35.927, 23.838], radius: 3.0}
      - {center: [14.831, 35.875, 26.998], radius: 3.0}
      - {center: [17.283, 35.823, 30.158], radius: 3.0}
      - {center: [19.735, 35.77, 33.318], radius: 3.0}
      - {center: [22.187, 35.718, 36.478], radius: 3.0}
      - {center: [24.639, 35.666, 39.637], radius: 3.0}
      - {center: [27.091, 35.614, 42.797], radius: 3.0}
    oracle: {waypoints: [[21.616, 12.602, 26.412], [35.192, 44.116, 16.397]], planned_length: 35.7455, driven_length: 34.7858, optimal_time: 11.5953, step_limit: 70, oracle_steps: 36, min_clearance: 4.8106, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9996, average_visibility: 6.9676, dispersion: 0.7963, characteristic_dimension: 10.2203, tortuosity: 1.0, trap_depth: 0.0, score: 0.1352}
  - name: wall_hole-easy-034
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [5.177, 44.043, 27.152], heading: -0.139, pitch: 0.0}
    target: {center: [38.555, 35.897, 29.919], radius: 2.0}
    obstacles:
      - {center: [26.962, 48.251, 15.079], radius: 3.0}
      - {center: [26.178, 44.575, 13.71], radius: 3.0}
      - {center: [25.395, 40.9, 12.34], radius: 3.0}
      - {center: [24.611, 37.224, 10.971], radius: 3.0}
      - {center: [23.828, 33.548, 9.601], radius: 3.0}
      - {center: [23.044, 29.873, 8.231], radius: 3.0}
      - {center: [26.343, 46.988, 18.824], radius: 3.0}
      - {center: [25.56, 43.312, 17.454], radius: 3.0}
      - {center: [24.776, 39.636, 16.085], radius: 3.0}
      - {center: [23.992, 35.961, 14.715], radius: 3.0}
      - {center: [23.209, 32.285, 13.345], radius: 3.0}
      - {center: [22.425, 28.609, 11.976], radius: 3.0}
      - {center: [26.508, 49.4, 23.938], radius: 3.0}
      - {center: [24.157, 38.373, 19.829], radius: 3.0}
      - {center: [23.374, 34.697, 18.459], radius: 3.0}
      - {center: [22.59, 31.022, 17.09], radius: 3.0}
      - {center: [21.807, 27.346, 15.72], radius: 3.0}
      - {center: [22.755, 33.434, 22.204], radius: 3.0}
      - {center: [21.971, 29.758, 20.834], radius: 3.0}
      - {center: [21.188, 26.083, 19.465], radius: 3.0}
      - {center: [22.136, 32.171, 25.948], radius: 3.0}
      - {center: [21.352, 28.495, 24.579], radius: 3.0}
      - {center: [20.569, 24.819, 23.209], radius: 3.0}
      - {center: [25.435, 49.285, 36.541], radius: 3.0}
      - {center: [24.651, 45.61, 35.171], radius: 3.0}
      - {center: [22.301, 34.583, 31.062], radius: 3.0}
      - {center: [21.517, 30.907, 29.693], radius: 3.0}
      - {center: [20.734, 27.232, 28.323], radius: 3.0}
      - {center: [19.95, 23.556, 26.954], radius: 3.0}
      - {center: [24.816, 48.022, 40.285], radius: 3.0}
      - {center: [24.032, 44.346, 38.916], radius: 3.0}
      - {center: [23.249, 40.671, 37.546], radius: 3.0}
      - {center: [22.465, 36.995, 36.177], radius: 3.0}
      - {center: [21.682, 33.32, 34.807], radius: 3.0}
      - {center: [20.898, 29.644, 33.437], radius: 3.0}
      - {center: [20.115, 25.968, 32.068], radius: 3.0}
      - {center: [19.331, 22.293, 30.698], radius: 3.0}
      - {center: [24.197, 46.759, 44.03], radius: 3.0}
      - {center: [23.414, 43.083, 42.66], radius: 3.0}
      - {center: [22.63, 39.407, 41.291], radius: 3.0}
      - {center: [21.847, 35.732, 39.921], radius: 3.0}
      - {center: [21.063, 32.056, 38.551], radius: 3.0}
      - {center: [20.28, 28.381, 37.182], radius: 3.0}
      - {center: [19.496, 24.705, 35.812], radius: 3.0}
      - {center: [18.713, 21.029, 34.443], radius: 3.0}
      - {center: [24.362, 49.171, 49.144], radius: 3.0}
      - {center: [23.578, 45.495, 47.774], radius: 3.0}
      - {center: [22.795, 41.82, 46.405], radius: 3.0}
      - {center: [22.011, 38.144, 45.035], radius: 3.0}
      - {center: [21.228, 34.468, 43.665], radius: 3.0}
      - {center: [20.444, 30.793, 42.296], radius: 3.0}
      - {center: [19.661, 27.117, 40.926], radius: 3.0}
      - {center: [18.877, 23.442, 39.557], radius: 3.0}
      - {center: [18.094, 19.766, 38.187], radius: 3.0}
    oracle: {waypoints: [[5.177, 44.043, 27.152], [38.555, 35.897, 29.919]], planned_length: 34.4689, driven_length: 33.4775, optimal_time: 11.1592, step_limit: 67, oracle_steps: 34, min_clearance: 2.665, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6571, average_visibility: 6.9094, dispersion: 1.1079, characteristic_dimension: 9.7493, tortuosity: 1.0, trap_depth: 0.0, score: 0.2212}
  - name: wall_hole-easy-035
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [24.979, 40.585, 43.367], heading: -1.584, pitch: 0.0}
    target: {center: [31.959, 9.913, 33.88], radius: 2.0}
    obstacles:
      - {center: [17.746, 29.317, 19.113], radius: 3.0}
      - {center: [16.651, 27.955, 22.711], radius: 3.0}
      - {center: [15.556, 26.593, 26.309], radius: 3.0}
      - {center: [14.461, 25.23, 29.907], radius: 3.0}
      - {center: [13.366, 23.868, 33.505], radius: 3.0}
      - {center: [12.272, 22.506, 37.103], radius: 3.0}
      - {center: [11.177, 21.144, 40.702], radius: 3.0}
      - {center: [10.082, 19.782, 44.3], radius: 3.0}
      - {center: [8.987, 18.42, 47.898], radius: 3.0}
      - {center: [21.498, 29.765, 20.425], radius: 3.0}
      - {center: [20.403, 28.403, 24.023], radius: 3.0}
      - {center: [19.308, 27.041, 27.621], radius: 3.0}
      - {center: [18.214, 25.679, 31.219], radius: 3.0}
      - {center: [17.119, 24.317, 34.817], radius: 3.0}
      - {center: [16.024, 22.954, 38.415], radius: 3.0}
      - {center: [14.929, 21.592, 42.013], radius: 3.0}
      - {center: [13.834, 20.23, 45.611], radius: 3.0}
      - {center: [12.739, 18.868, 49.209], radius: 3.0}
      - {center: [25.25, 30.213, 21.736], radius: 3.0}
      - {center: [24.155, 28.851, 25.334], radius: 3.0}
      - {center: [23.061, 27.489, 28.932], radius: 3.0}
      - {center: [21.966, 26.127, 32.53], radius: 3.0}
      - {center: [20.871, 24.765, 36.128], radius: 3.0}
      - {center: [19.776, 23.403, 39.726], radius: 3.0}
      - {center: [18.681, 22.041, 43.324], radius: 3.0}
      - {center: [17.586, 20.679, 46.922], radius: 3.0}
      - {center: [29.003, 30.661, 23.047], radius: 3.0}
      - {center: [27.908, 29.299, 26.645], radius: 3.0}
      - {center: [26.813, 27.937, 30.243], radius: 3.0}
      - {center: [22.434, 22.489, 44.636], radius: 3.0}
      - {center: [21.339, 21.127, 48.234], radius: 3.0}
      - {center: [32.755, 31.11, 24.359], radius: 3.0}
      - {center: [31.66, 29.747, 27.957], radius: 3.0}
      - {center: [30.565, 28.385, 31.555], radius: 3.0}
      - {center: [25.091, 21.575, 49.545], radius: 3.0}
      - {center: [36.507, 31.558, 25.67], radius: 3.0}
      - {center: [35.412, 30.196, 29.268], radius: 3.0}
      - {center: [34.317, 28.834, 32.866], radius: 3.0}
      - {center: [29.938, 23.385, 47.259], radius: 3.0}
      - {center: [40.259, 32.006, 26.982], radius: 3.0}
      - {center: [39.164, 30.644, 30.58], radius: 3.0}
      - {center: [38.07, 29.282, 34.178], radius: 3.0}
      - {center: [36.975, 27.92, 37.776], radius: 3.0}
      - {center: [35.88, 26.558, 41.374], radius: 3.0}
      - {center: [34.785, 25.196, 44.972], radius: 3.0}
      - {center: [33.69, 23.833, 48.57], radius: 3.0}
      - {center: [44.011, 32.454, 28.293], radius: 3.0}
      - {center: [42.917, 31.092, 31.891], radius: 3.0}
      - {center: [41.822, 29.73, 35.489], radius: 3.0}
      - {center: [40.727, 28.368, 39.087], radius: 3.0}
      - {center: [39.632, 27.006, 42.685], radius: 3.0}
      - {center: [38.537, 25.644, 46.283], radius: 3.0}
      - {center: [37.442, 24.282, 49.881], radius: 3.0}
      - {center: [47.764, 32.902, 29.604], radius: 3.0}
      - {center: [46.669, 31.54, 33.203], radius: 3.0}
      - {center: [45.574, 30.178, 36.801], radius: 3.0}
      - {center: [44.479, 28.816, 40.399], radius: 3.0}
      - {center: [43.384, 27.454, 43.997], radius: 3.0}
      - {center: [42.29, 26.092, 47.595], radius: 3.0}
    oracle: {waypoints: [[24.979, 40.585, 43.367], [31.959, 9.913, 33.88]], planned_length: 32.8557, driven_length: 31.7597, optimal_time: 10.5866, step_limit: 64, oracle_steps: 33, min_clearance: 4.7905, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0, average_visibility: 6.9561, dispersion: 1.1429, characteristic_dimension: 10.2201, tortuosity: 1.0, trap_depth: 0.0, score: 0.1427}
  - name: wall_hole-easy-036
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [42.172, 23.68, 41.787], heading: 2.674, pitch: 0.0}
    target: {center: [8.312, 35.571, 43.861], radius: 2.0}
    obstacles:
      - {center: [29.71, 46.296, 47.791], radius: 3.0}
      - {center: [28.448, 42.574, 48.534], radius: 3.0}
      - {center: [27.187, 38.851, 49.277], radius: 3.0}
      - {center: [29.249, 45.669, 43.867], radius: 3.0}
      - {center: [27.988, 41.947, 44.61], radius: 3.0}
      - {center: [26.726, 38.224, 45.353], radius: 3.0}
      - {center: [21.679, 23.335, 48.326], radius: 3.0}
      - {center: [20.417, 19.613, 49.069], radius: 3.0}
      - {center: [19.156, 15.89, 49.812], radius: 3.0}
      - {center: [28.789, 45.042, 39.943], radius: 3.0}
      - {center: [27.527, 41.319, 40.687], radius: 3.0}
      - {center: [26.265, 37.597, 41.43], radius: 3.0}
      - {center: [21.219, 22.708, 44.402], radius: 3.0}
      - {center: [19.957, 18.985, 45.145], radius: 3.0}
      - {center: [18.695, 15.263, 45.888], radius: 3.0}
      - {center: [28.328, 44.415, 36.02], radius: 3.0}
      - {center: [27.066, 40.692, 36.763], radius: 3.0}
      - {center: [25.805, 36.97, 37.506], radius: 3.0}
      - {center: [20.758, 22.081, 40.479], radius: 3.0}
      - {center: [19.496, 18.358, 41.222], radius: 3.0}
      - {center: [18.234, 14.636, 41.965], radius: 3.0}
      - {center: [27.867, 43.787, 32.096], radius: 3.0}
      - {center: [26.606, 40.065, 32.839], radius: 3.0}
      - {center: [25.344, 36.343, 33.583], radius: 3.0}
      - {center: [24.082, 32.62, 34.326], radius: 3.0}
      - {center: [22.821, 28.898, 35.069], radius: 3.0}
      - {center: [21.559, 25.176, 35.812], radius: 3.0}
      - {center: [20.297, 21.453, 36.555], radius: 3.0}
      - {center: [19.035, 17.731, 37.298], radius: 3.0}
      - {center: [17.774, 14.009, 38.041], radius: 3.0}
      - {center: [27.407, 43.16, 28.173], radius: 3.0}
      - {center: [26.145, 39.438, 28.916], radius: 3.0}
      - {center: [24.883, 35.716, 29.659], radius: 3.0}
      - {center: [23.622, 31.993, 30.402], radius: 3.0}
      - {center: [22.36, 28.271, 31.145], radius: 3.0}
      - {center: [21.098, 24.549, 31.888], radius: 3.0}
      - {center: [19.837, 20.826, 32.631], radius: 3.0}
      - {center: [18.575, 17.104, 33.375], radius: 3.0}
      - {center: [17.313, 13.382, 34.118], radius: 3.0}
      - {center: [26.946, 42.533, 24.249], radius: 3.0}
      - {center: [25.684, 38.811, 24.992], radius: 3.0}
      - {center: [24.423, 35.089, 25.735], radius: 3.0}
      - {center: [23.161, 31.366, 26.478], radius: 3.0}
      - {center: [21.899, 27.644, 27.222], radius: 3.0}
      - {center: [20.638, 23.921, 27.965], radius: 3.0}
      - {center: [19.376, 20.199, 28.708], radius: 3.0}
      - {center: [18.114, 16.477, 29.451], radius: 3.0}
      - {center: [16.852, 12.754, 30.194], radius: 3.0}
    oracle: {waypoints: [[42.172, 23.68, 41.787], [8.312, 35.571, 43.861]], planned_length: 35.9471, driven_length: 34.4777, optimal_time: 11.4926, step_limit: 69, oracle_steps: 35, min_clearance: 4.9673, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0, average_visibility: 6.9426, dispersion: 1.3011, characteristic_dimension: 10.582, tortuosity: 1.0, trap_depth: 0.0, score: 0.1409}
  - name: wall_hole-easy-037
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 61
    start: {position: [5.173, 43.7, 12.183], heading: -0.268, pitch: 0.0}
    target: {center: [36.729, 37.608, 12.297], radius: 2.0}
    obstacles:
      - {center: [23.245, 48.971, 0.666], radius: 3.0}
      - {center: [22.489, 45.048, 0.462], radius: 3.0}
      - {center: [21.732, 41.126, 0.258], radius: 3.0}
      - {center: [20.976, 37.203, 0.054], radius: 3.0}
      - {center: [23.193, 48.773, 4.66], radius: 3.0}
      - {center: [22.436, 44.851, 4.457], radius: 3.0}
      - {center: [20.923, 37.006, 4.049], radius: 3.0}
      - {center: [20.167, 33.083, 3.845], radius: 3.0}
      - {center: [19.41, 29.161, 3.641], radius: 3.0}
      - {center: [18.654, 25.238, 3.437], radius: 3.0}
      - {center: [23.14, 48.576, 8.655], radius: 3.0}
      - {center: [20.114, 32.886, 7.84], radius: 3.0}
      - {center: [19.358, 28.963, 7.636], radius: 3.0}
      - {center: [18.601, 25.041, 7.432], radius: 3.0}
      - {center: [23.088, 48.378, 12.65], radius: 3.0}
      - {center: [20.062, 32.688, 11.834], radius: 3.0}
      - {center: [19.305, 28.766, 11.631], radius: 3.0}
      - {center: [18.549, 24.843, 11.427], radius: 3.0}
      - {center: [23.035, 48.181, 16.645], radius: 3.0}
      - {center: [20.009, 32.491, 15.829], radius: 3.0}
      - {center: [19.253, 28.568, 15.625], radius: 3.0}
      - {center: [18.496, 24.646, 15.421], radius: 3.0}
      - {center: [22.983, 47.983, 20.639], radius: 3.0}
      - {center: [22.226, 44.061, 20.436], radius: 3.0}
      - {center: [21.47, 40.138, 20.232], radius: 3.0}
      - {center: [20.713, 36.216, 20.028], radius: 3.0}
      - {center: [19.957, 32.293, 19.824], radius: 3.0}
      - {center: [19.2, 28.371, 19.62], radius: 3.0}
      - {center: [18.444, 24.448, 19.416], radius: 3.0}
      - {center: [22.93, 47.786, 24.634], radius: 3.0}
      - {center: [22.174, 43.863, 24.43], radius: 3.0}
      - {center: [21.417, 39.941, 24.227], radius: 3.0}
      - {center: [20.661, 36.018, 24.023], radius: 3.0}
      - {center: [19.904, 32.096, 23.819], radius: 3.0}
      - {center: [19.148, 28.173, 23.615], radius: 3.0}
      - {center: [18.391, 24.251, 23.411], radius: 3.0}
      - {center: [22.878, 47.588, 28.629], radius: 3.0}
      - {center: [22.121, 43.666, 28.425], radius: 3.0}
      - {center: [21.365, 39.743, 28.221], radius: 3.0}
      - {center: [20.608, 35.821, 28.017], radius: 3.0}
      - {center: [19.852, 31.898, 27.814], radius: 3.0}
      - {center: [19.095, 27.976, 27.61], radius: 3.0}
      - {center: [18.339, 24.053, 27.406], radius: 3.0}
    oracle: {waypoints: [[5.173, 43.7, 12.183], [36.729, 37.608, 12.297]], planned_length: 32.1389, driven_length: 30.4966, optimal_time: 10.1655, step_limit: 61, oracle_steps: 31, min_clearance: 4.9281, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9995, average_visibility: 6.9248, dispersion: 1.3436, characteristic_dimension: 10.5737, tortuosity: 1.0, trap_depth: 0.0, score: 0.1423}
  - name: wall_hole-easy-038
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 68
    start: {position: [38.837, 32.484, 41.09], heading: -2.189, pitch: 0.0}
    target: {center: [15.124, 8.051, 32.151], radius: 2.0}
    obstacles:
      - {center: [11.635, 36.612, 40.237], radius: 3.0}
      - {center: [13.51, 33.944, 42.554], radius: 3.0}
      - {center: [15.385, 31.277, 44.87], radius: 3.0}
      - {center: [17.261, 28.609, 47.187], radius: 3.0}
      - {center: [19.136, 25.941, 49.504], radius: 3.0}
      - {center: [13.92, 35.527, 37.138], radius: 3.0}
      - {center: [15.796, 32.86, 39.455], radius: 3.0}
      - {center: [17.671, 30.192, 41.772], radius: 3.0}
      - {center: [19.546, 27.525, 44.089], radius: 3.0}
      - {center: [21.421, 24.857, 46.405], radius: 3.0}
      - {center: [23.297, 22.189, 48.722], radius: 3.0}
      - {center: [16.206, 34.443, 34.04], radius: 3.0}
      - {center: [18.081, 31.775, 36.357], radius: 3.0}
      - {center: [19.956, 29.108, 38.673], radius: 3.0}
      - {center: [21.831, 26.44, 40.99], radius: 3.0}
      - {center: [23.707, 23.773, 43.307], radius: 3.0}
      - {center: [25.582, 21.105, 45.624], radius: 3.0}
      - {center: [27.457, 18.437, 47.94], radius: 3.0}
      - {center: [18.491, 33.359, 30.941], radius: 3.0}
      - {center: [20.366, 30.691, 33.258], radius: 3.0}
      - {center: [22.242, 28.023, 35.575], radius: 3.0}
      - {center: [29.743, 17.353, 44.842], radius: 3.0}
      - {center: [31.618, 14.685, 47.158], radius: 3.0}
      - {center: [33.493, 12.018, 49.475], radius: 3.0}
      - {center: [20.776, 32.274, 27.843], radius: 3.0}
      - {center: [22.652, 29.607, 30.159], radius: 3.0}
      - {center: [24.527, 26.939, 32.476], radius: 3.0}
      - {center: [32.028, 16.269, 41.743], radius: 3.0}
      - {center: [33.903, 13.601, 44.06], radius: 3.0}
      - {center: [35.779, 10.933, 46.377], radius: 3.0}
      - {center: [23.062, 31.19, 24.744], radius: 3.0}
      - {center: [24.937, 28.522, 27.061], radius: 3.0}
      - {center: [26.812, 25.855, 29.378], radius: 3.0}
      - {center: [34.314, 15.184, 38.645], radius: 3.0}
      - {center: [36.189, 12.517, 40.961], radius: 3.0}
      - {center: [38.064, 9.849, 43.278], radius: 3.0}
      - {center: [25.347, 30.105, 21.646], radius: 3.0}
      - {center: [27.223, 27.438, 23.962], radius: 3.0}
      - {center: [29.098, 24.77, 26.279], radius: 3.0}
      - {center: [30.973, 22.103, 28.596], radius: 3.0}
      - {center: [32.848, 19.435, 30.913], radius: 3.0}
      - {center: [34.724, 16.767, 33.229], radius: 3.0}
      - {center: [36.599, 14.1, 35.546], radius: 3.0}
      - {center: [38.474, 11.432, 37.863], radius: 3.0}
      - {center: [40.35, 8.765, 40.18], radius: 3.0}
      - {center: [27.633, 29.021, 18.547], radius: 3.0}
      - {center: [29.508, 26.353, 20.864], radius: 3.0}
      - {center: [31.383, 23.686, 23.181], radius: 3.0}
      - {center: [33.259, 21.018, 25.497], radius: 3.0}
      - {center: [35.134, 18.351, 27.814], radius: 3.0}
      - {center: [37.009, 15.683, 30.131], radius: 3.0}
      - {center: [38.884, 13.015, 32.448], radius: 3.0}
      - {center: [40.76, 10.348, 34.764], radius: 3.0}
      - {center: [42.635, 7.68, 37.081], radius: 3.0}
      - {center: [29.918, 27.937, 15.449], radius: 3.0}
      - {center: [31.793, 25.269, 17.765], radius: 3.0}
      - {center: [33.669, 22.601, 20.082], radius: 3.0}
      - {center: [35.544, 19.934, 22.399], radius: 3.0}
      - {center: [37.419, 17.266, 24.716], radius: 3.0}
      - {center: [39.295, 14.599, 27.032], radius: 3.0}
      - {center: [41.17, 11.931, 29.349], radius: 3.0}
      - {center: [43.045, 9.263, 31.666], radius: 3.0}
      - {center: [44.92, 6.596, 33.982], radius: 3.0}
    oracle: {waypoints: [[38.837, 32.484, 41.09], [15.124, 8.051, 32.151]], planned_length: 35.202, driven_length: 33.9494, optimal_time: 11.3165, step_limit: 68, oracle_steps: 35, min_clearance: 4.7465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9995, average_visibility: 6.9742, dispersion: 0.9906, characteristic_dimension: 11.7836, tortuosity: 1.0, trap_depth: 0.0, score: 0.1155}
  - name: wall_hole-easy-039
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [38.704, 26.931, 26.149], heading: -2.793, pitch: 0.0}
    target: {center: [5.814, 24.069, 29.912], radius: 2.0}
    obstacles:
      - {center: [19.85, 36.643, 8.469], radius: 3.0}
      - {center: [20.196, 37.713, 12.308], radius: 3.0}
      - {center: [20.542, 38.783, 16.146], radius: 3.0}
      - {center: [20.889, 39.853, 19.985], radius: 3.0}
      - {center: [21.235, 40.923, 23.824], radius: 3.0}
      - {center: [21.581, 41.993, 27.662], radius: 3.0}
      - {center: [21.927, 43.063, 31.501], radius: 3.0}
      - {center: [22.273, 44.133, 35.34], radius: 3.0}
      - {center: [22.619, 45.203, 39.178], radius: 3.0}
      - {center: [20.302, 32.805, 9.498], radius: 3.0}
      - {center: [20.648, 33.875, 13.337], radius: 3.0}
      - {center: [20.994, 34.945, 17.176], radius: 3.0}
      - {center: [21.34, 36.015, 21.014], radius: 3.0}
      - {center: [21.687, 37.084, 24.853], radius: 3.0}
      - {center: [22.033, 38.154, 28.692], radius: 3.0}
      - {center: [22.379, 39.224, 32.53], radius: 3.0}
      - {center: [22.725, 40.294, 36.369], radius: 3.0}
      - {center: [23.071, 41.364, 40.208], radius: 3.0}
      - {center: [20.754, 28.966, 10.528], radius: 3.0}
      - {center: [21.1, 30.036, 14.366], radius: 3.0}
      - {center: [21.446, 31.106, 18.205], radius: 3.0}
      - {center: [21.792, 32.176, 22.044], radius: 3.0}
      - {center: [22.138, 33.246, 25.882], radius: 3.0}
      - {center: [22.485, 34.316, 29.721], radius: 3.0}
      - {center: [22.831, 35.386, 33.56], radius: 3.0}
      - {center: [23.177, 36.456, 37.398], radius: 3.0}
      - {center: [23.523, 37.525, 41.237], radius: 3.0}
      - {center: [21.205, 25.127, 11.557], radius: 3.0}
      - {center: [21.552, 26.197, 15.396], radius: 3.0}
      - {center: [21.898, 27.267, 19.234], radius: 3.0}
      - {center: [23.283, 31.547, 34.589], radius: 3.0}
      - {center: [23.629, 32.617, 38.428], radius: 3.0}
      - {center: [23.975, 33.687, 42.266], radius: 3.0}
      - {center: [21.657, 21.288, 12.586], radius: 3.0}
      - {center: [22.003, 22.358, 16.425], radius: 3.0}
      - {center: [22.35, 23.428, 20.263], radius: 3.0}
      - {center: [23.734, 27.708, 35.618], radius: 3.0}
      - {center: [24.08, 28.778, 39.457], radius: 3.0}
      - {center: [24.427, 29.848, 43.295], radius: 3.0}
      - {center: [22.109, 17.449, 13.615], radius: 3.0}
      - {center: [22.455, 18.519, 17.454], radius: 3.0}
      - {center: [22.801, 19.589, 21.293], radius: 3.0}
      - {center: [24.186, 23.869, 36.647], radius: 3.0}
      - {center: [24.532, 24.939, 40.486], radius: 3.0}
      - {center: [24.878, 26.009, 44.325], radius: 3.0}
      - {center: [22.561, 13.611, 14.645], radius: 3.0}
      - {center: [22.907, 14.681, 18.483], radius: 3.0}
      - {center: [23.253, 15.75, 22.322], radius: 3.0}
      - {center: [23.599, 16.82, 26.161], radius: 3.0}
      - {center: [23.946, 17.89, 29.999], radius: 3.0}
      - {center: [24.292, 18.96, 33.838], radius: 3.0}
      - {center: [24.638, 20.03, 37.677], radius: 3.0}
      - {center: [24.984, 21.1, 41.515], radius: 3.0}
      - {center: [25.33, 22.17, 45.354], radius: 3.0}
      - {center: [23.013, 9.772, 15.674], radius: 3.0}
      - {center: [23.359, 10.842, 19.513], radius: 3.0}
      - {center: [23.705, 11.912, 23.351], radius: 3.0}
      - {center: [24.051, 12.982, 27.19], radius: 3.0}
      - {center: [24.397, 14.052, 31.029], radius: 3.0}
      - {center: [24.744, 15.122, 34.867], radius: 3.0}
      - {center: [25.09, 16.191, 38.706], radius: 3.0}
      - {center: [25.436, 17.261, 42.545], radius: 3.0}
      - {center: [25.782, 18.331, 46.383], radius: 3.0}
      - {center: [23.464, 5.933, 16.703], radius: 3.0}
      - {center: [23.811, 7.003, 20.542], radius: 3.0}
      - {center: [24.157, 8.073, 24.38], radius: 3.0}
      - {center: [24.503, 9.143, 28.219], radius: 3.0}
      - {center: [24.849, 10.213, 32.058], radius: 3.0}
      - {center: [25.195, 11.283, 35.896], radius: 3.0}
      - {center: [25.542, 12.353, 39.735], radius: 3.0}
      - {center: [25.888, 13.423, 43.574], radius: 3.0}
      - {center: [26.234, 14.493, 47.412], radius: 3.0}
    oracle: {waypoints: [[38.704, 26.931, 26.149], [5.814, 24.069, 29.912]], planned_length: 33.2281, driven_length: 31.366, optimal_time: 10.4553, step_limit: 63, oracle_steps: 32, min_clearance: 4.8011, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0002, average_visibility: 6.9376, dispersion: 0.9303, characteristic_dimension: 10.3139, tortuosity: 1.0, trap_depth: 0.0, score: 0.1373}
  - name: wall_hole-easy-040
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 66
    start: {position: [42.473, 25.926, 27.83], heading: -2.419, pitch: 0.0}
    target: {center: [10.788, 18.386, 38.399], radius: 2.0}
    obstacles:
      - {center: [29.689, 1.454, 24.455], radius: 3.0}
      - {center: [28.379, 4.952, 23.022], radius: 3.0}
      - {center: [27.069, 8.449, 21.589], radius: 3.0}
      - {center: [25.759, 11.946, 20.157], radius: 3.0}
      - {center: [24.449, 15.444, 18.724], radius: 3.0}
      - {center: [23.139, 18.941, 17.291], radius: 3.0}
      - {center: [21.829, 22.438, 15.859], radius: 3.0}
      - {center: [20.519, 25.936, 14.426], radius: 3.0}
      - {center: [19.209, 29.433, 12.993], radius: 3.0}
      - {center: [30.453, 3.185, 27.979], radius: 3.0}
      - {center: [29.143, 6.682, 26.547], radius: 3.0}
      - {center: [27.833, 10.179, 25.114], radius: 3.0}
      - {center: [26.523, 13.676, 23.681], radius: 3.0}
      - {center: [25.213, 17.174, 22.249], radius: 3.0}
      - {center: [23.903, 20.671, 20.816], radius: 3.0}
      - {center: [22.593, 24.168, 19.383], radius: 3.0}
      - {center: [21.283, 27.666, 17.951], radius: 3.0}
      - {center: [19.973, 31.163, 16.518], radius: 3.0}
      - {center: [31.217, 4.915, 31.504], radius: 3.0}
      - {center: [29.907, 8.412, 30.071], radius: 3.0}
      - {center: [28.597, 11.909, 28.639], radius: 3.0}
      - {center: [27.287, 15.407, 27.206], radius: 3.0}
      - {center: [25.977, 18.904, 25.773], radius: 3.0}
      - {center: [24.667, 22.401, 24.341], radius: 3.0}
      - {center: [23.357, 25.899, 22.908], radius: 3.0}
      - {center: [22.047, 29.396, 21.475], radius: 3.0}
      - {center: [20.737, 32.893, 20.043], radius: 3.0}
      - {center: [31.981, 6.645, 35.029], radius: 3.0}
      - {center: [30.671, 10.142, 33.596], radius: 3.0}
      - {center: [29.361, 13.639, 32.163], radius: 3.0}
      - {center: [24.121, 27.629, 26.433], radius: 3.0}
      - {center: [22.811, 31.126, 25.0], radius: 3.0}
      - {center: [21.501, 34.623, 23.567], radius: 3.0}
      - {center: [32.745, 8.375, 38.553], radius: 3.0}
      - {center: [31.435, 11.872, 37.121], radius: 3.0}
      - {center: [30.125, 15.369, 35.688], radius: 3.0}
      - {center: [23.575, 32.856, 28.525], radius: 3.0}
      - {center: [22.265, 36.353, 27.092], radius: 3.0}
      - {center: [33.509, 10.105, 42.078], radius: 3.0}
      - {center: [32.199, 13.602, 40.645], radius: 3.0}
      - {center: [30.889, 17.099, 39.213], radius: 3.0}
      - {center: [25.649, 31.089, 33.482], radius: 3.0}
      - {center: [24.339, 34.586, 32.049], radius: 3.0}
      - {center: [23.029, 38.083, 30.617], radius: 3.0}
      - {center: [34.273, 11.835, 45.603], radius: 3.0}
      - {center: [32.963, 15.332, 44.17], radius: 3.0}
      - {center: [31.653, 18.83, 42.737], radius: 3.0}
      - {center: [30.343, 22.327, 41.305], radius: 3.0}
      - {center: [29.033, 25.824, 39.872], radius: 3.0}
      - {center: [27.723, 29.321, 38.439], radius: 3.0}
      - {center: [26.413, 32.819, 37.007], radius: 3.0}
      - {center: [25.103, 36.316, 35.574], radius: 3.0}
      - {center: [23.793, 39.813, 34.141], radius: 3.0}
      - {center: [35.037, 13.565, 49.127], radius: 3.0}
      - {center: [33.727, 17.062, 47.695], radius: 3.0}
      - {center: [32.417, 20.56, 46.262], radius: 3.0}
      - {center: [31.107, 24.057, 44.829], radius: 3.0}
      - {center: [29.797, 27.554, 43.397], radius: 3.0}
      - {center: [28.487, 31.052, 41.964], radius: 3.0}
      - {center: [27.177, 34.549, 40.531], radius: 3.0}
      - {center: [25.867, 38.046, 39.099], radius: 3.0}
      - {center: [24.557, 41.543, 37.666], radius: 3.0}
      - {center: [33.181, 22.29, 49.787], radius: 3.0}
      - {center: [31.871, 25.787, 48.354], radius: 3.0}
      - {center: [30.561, 29.284, 46.921], radius: 3.0}
      - {center: [29.251, 32.782, 45.489], radius: 3.0}
      - {center: [27.941, 36.279, 44.056], radius: 3.0}
      - {center: [26.631, 39.776, 42.623], radius: 3.0}
      - {center: [25.321, 43.274, 41.191], radius: 3.0}
    oracle: {waypoints: [[42.473, 25.926, 27.83], [10.788, 18.386, 38.399]], planned_length: 34.2417, driven_length: 32.6896, optimal_time: 10.8965, step_limit: 66, oracle_steps: 34, min_clearance: 4.7949, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0001, average_visibility: 6.963, dispersion: 1.0531, characteristic_dimension: 10.6105, tortuosity: 1.0, trap_depth: 0.0, score: 0.1348}
  - name: wall_hole-easy-041
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [5.579, 31.459, 6.587], heading: -0.293, pitch: 0.0}
    target: {center: [39.713, 32.363, 13.997], radius: 2.0}
    obstacles:
      - {center: [24.273, 16.027, 2.211], radius: 3.0}
      - {center: [23.857, 12.791, 4.526], radius: 3.0}
      - {center: [23.44, 9.556, 6.841], radius: 3.0}
      - {center: [24.361, 24.847, 0.73], radius: 3.0}
      - {center: [23.944, 21.612, 3.045], radius: 3.0}
      - {center: [23.527, 18.377, 5.36], radius: 3.0}
      - {center: [23.111, 15.142, 7.676], radius: 3.0}
      - {center: [22.694, 11.907, 9.991], radius: 3.0}
      - {center: [24.032, 30.432, 1.564], radius: 3.0}
      - {center: [23.615, 27.197, 3.88], radius: 3.0}
      - {center: [23.198, 23.962, 6.195], radius: 3.0}
      - {center: [22.782, 20.727, 8.51], radius: 3.0}
      - {center: [22.365, 17.492, 10.825], radius: 3.0}
      - {center: [21.948, 14.257, 13.141], radius: 3.0}
      - {center: [24.12, 39.253, 0.083], radius: 3.0}
      - {center: [23.703, 36.017, 2.399], radius: 3.0}
      - {center: [22.036, 23.077, 11.66], radius: 3.0}
      - {center: [21.619, 19.842, 13.975], radius: 3.0}
      - {center: [21.202, 16.607, 16.29], radius: 3.0}
      - {center: [23.791, 44.838, 0.918], radius: 3.0}
      - {center: [23.374, 41.603, 3.233], radius: 3.0}
      - {center: [22.957, 38.368, 5.548], radius: 3.0}
      - {center: [21.29, 25.427, 14.809], radius: 3.0}
      - {center: [20.873, 22.192, 17.125], radius: 3.0}
      - {center: [20.456, 18.957, 19.44], radius: 3.0}
      - {center: [23.045, 47.188, 4.067], radius: 3.0}
      - {center: [22.628, 43.953, 6.383], radius: 3.0}
      - {center: [22.211, 40.718, 8.698], radius: 3.0}
      - {center: [20.544, 27.778, 17.959], radius: 3.0}
      - {center: [20.127, 24.542, 20.274], radius: 3.0}
      - {center: [19.71, 21.307, 22.589], radius: 3.0}
      - {center: [22.299, 49.538, 7.217], radius: 3.0}
      - {center: [21.882, 46.303, 9.532], radius: 3.0}
      - {center: [21.466, 43.068, 11.848], radius: 3.0}
      - {center: [21.049, 39.833, 14.163], radius: 3.0}
      - {center: [20.632, 36.598, 16.478], radius: 3.0}
      - {center: [20.215, 33.363, 18.793], radius: 3.0}
      - {center: [19.798, 30.128, 21.109], radius: 3.0}
      - {center: [19.381, 26.893, 23.424], radius: 3.0}
      - {center: [18.964, 23.658, 25.739], radius: 3.0}
      - {center: [21.136, 48.653, 12.682], radius: 3.0}
      - {center: [20.72, 45.418, 14.997], radius: 3.0}
      - {center: [20.303, 42.183, 17.312], radius: 3.0}
      - {center: [19.886, 38.948, 19.628], radius: 3.0}
      - {center: [19.469, 35.713, 21.943], radius: 3.0}
      - {center: [19.052, 32.478, 24.258], radius: 3.0}
      - {center: [18.635, 29.243, 26.573], radius: 3.0}
      - {center: [18.218, 26.008, 28.889], radius: 3.0}
      - {center: [19.974, 47.769, 18.147], radius: 3.0}
      - {center: [19.557, 44.533, 20.462], radius: 3.0}
      - {center: [19.14, 41.298, 22.777], radius: 3.0}
      - {center: [18.723, 38.063, 25.093], radius: 3.0}
      - {center: [18.306, 34.828, 27.408], radius: 3.0}
      - {center: [17.889, 31.593, 29.723], radius: 3.0}
      - {center: [17.472, 28.358, 32.038], radius: 3.0}
    oracle: {waypoints: [[5.579, 31.459, 6.587], [39.713, 32.363, 13.997]], planned_length: 34.9407, driven_length: 33.2146, optimal_time: 11.0715, step_limit: 67, oracle_steps: 34, min_clearance: 4.7512, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9993, average_visibility: 6.9522, dispersion: 0.7423, characteristic_dimension: 10.5568, tortuosity: 1.0, trap_depth: 0.0, score: 0.1294}
  - name: wall_hole-easy-042
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 59
    start: {position: [10.423, 14.584, 38.029], heading: -0.444, pitch: 0.0}
    target: {center: [39.676, 13.158, 31.519], radius: 2.0}
    obstacles:
      - {center: [28.381, 36.188, 37.15], radius: 3.0}
      - {center: [27.577, 33.769, 34.068], radius: 3.0}
      - {center: [26.773, 31.349, 30.986], radius: 3.0}
      - {center: [25.969, 28.929, 27.904], radius: 3.0}
      - {center: [25.165, 26.51, 24.822], radius: 3.0}
      - {center: [24.361, 24.09, 21.74], radius: 3.0}
      - {center: [23.557, 21.67, 18.657], radius: 3.0}
      - {center: [22.754, 19.251, 15.575], radius: 3.0}
      - {center: [21.95, 16.831, 12.493], radius: 3.0}
      - {center: [28.759, 33.009, 39.547], radius: 3.0}
      - {center: [27.956, 30.589, 36.465], radius: 3.0}
      - {center: [27.152, 28.17, 33.383], radius: 3.0}
      - {center: [26.348, 25.75, 30.301], radius: 3.0}
      - {center: [25.544, 23.33, 27.219], radius: 3.0}
      - {center: [24.74, 20.911, 24.137], radius: 3.0}
      - {center: [23.936, 18.491, 21.055], radius: 3.0}
      - {center: [23.132, 16.071, 17.973], radius: 3.0}
      - {center: [22.328, 13.652, 14.891], radius: 3.0}
      - {center: [29.138, 29.83, 41.944], radius: 3.0}
      - {center: [28.334, 27.41, 38.862], radius: 3.0}
      - {center: [27.53, 24.99, 35.78], radius: 3.0}
      - {center: [26.726, 22.57, 32.698], radius: 3.0}
      - {center: [25.923, 20.151, 29.616], radius: 3.0}
      - {center: [25.119, 17.731, 26.534], radius: 3.0}
      - {center: [24.315, 15.311, 23.452], radius: 3.0}
      - {center: [23.511, 12.892, 20.37], radius: 3.0}
      - {center: [22.707, 10.472, 17.288], radius: 3.0}
      - {center: [29.517, 26.65, 44.342], radius: 3.0}
      - {center: [28.713, 24.23, 41.26], radius: 3.0}
      - {center: [27.909, 21.811, 38.178], radius: 3.0}
      - {center: [24.693, 12.132, 25.85], radius: 3.0}
      - {center: [23.889, 9.712, 22.768], radius: 3.0}
      - {center: [23.086, 7.293, 19.686], radius: 3.0}
      - {center: [29.895, 23.471, 46.739], radius: 3.0}
      - {center: [29.091, 21.051, 43.657], radius: 3.0}
      - {center: [28.288, 18.631, 40.575], radius: 3.0}
      - {center: [25.072, 8.952, 28.247], radius: 3.0}
      - {center: [24.268, 6.533, 25.165], radius: 3.0}
      - {center: [23.464, 4.113, 22.083], radius: 3.0}
      - {center: [30.274, 20.291, 49.137], radius: 3.0}
      - {center: [29.47, 17.871, 46.055], radius: 3.0}
      - {center: [28.666, 15.452, 42.973], radius: 3.0}
      - {center: [25.451, 5.773, 30.645], radius: 3.0}
      - {center: [24.647, 3.353, 27.563], radius: 3.0}
      - {center: [23.843, 0.934, 24.481], radius: 3.0}
      - {center: [29.849, 14.692, 48.452], radius: 3.0}
      - {center: [29.045, 12.272, 45.37], radius: 3.0}
      - {center: [28.241, 9.853, 42.288], radius: 3.0}
      - {center: [27.437, 7.433, 39.206], radius: 3.0}
      - {center: [26.633, 5.013, 36.124], radius: 3.0}
      - {center: [25.829, 2.594, 33.042], radius: 3.0}
      - {center: [25.025, 0.174, 29.96], radius: 3.0}
      - {center: [29.424, 9.093, 47.768], radius: 3.0}
      - {center: [28.62, 6.673, 44.685], radius: 3.0}
      - {center: [27.816, 4.253, 41.603], radius: 3.0}
      - {center: [27.012, 1.834, 38.521], radius: 3.0}
      - {center: [28.998, 3.494, 47.083], radius: 3.0}
      - {center: [28.194, 1.074, 44.001], radius: 3.0}
    oracle: {waypoints: [[10.423, 14.584, 38.029], [39.676, 13.158, 31.519]], planned_length: 30.0025, driven_length: 29.1368, optimal_time: 9.7123, step_limit: 59, oracle_steps: 30, min_clearance: 4.7338, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9999, average_visibility: 6.9518, dispersion: 0.6995, characteristic_dimension: 10.4076, tortuosity: 1.0, trap_depth: 0.0, score: 0.1308}
  - name: wall_hole-easy-043
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [30.993, 35.558, 23.66], heading: -2.49, pitch: 0.0}
    target: {center: [9.834, 10.317, 27.216], radius: 2.0}
    obstacles:
      - {center: [12.38, 30.275, 45.349], radius: 3.0}
      - {center: [15.245, 27.716, 44.233], radius: 3.0}
      - {center: [18.11, 25.158, 43.118], radius: 3.0}
      - {center: [20.975, 22.599, 42.002], radius: 3.0}
      - {center: [23.84, 20.04, 40.887], radius: 3.0}
      - {center: [26.705, 17.481, 39.772], radius: 3.0}
      - {center: [29.57, 14.922, 38.656], radius: 3.0}
      - {center: [32.435, 12.363, 37.541], radius: 3.0}
      - {center: [35.3, 9.805, 36.425], radius: 3.0}
      - {center: [11.256, 30.68, 41.532], radius: 3.0}
      - {center: [14.121, 28.121, 40.416], radius: 3.0}
      - {center: [16.986, 25.563, 39.301], radius: 3.0}
      - {center: [19.851, 23.004, 38.185], radius: 3.0}
      - {center: [22.716, 20.445, 37.07], radius: 3.0}
      - {center: [25.581, 17.886, 35.954], radius: 3.0}
      - {center: [28.446, 15.327, 34.839], radius: 3.0}
      - {center: [31.311, 12.768, 33.723], radius: 3.0}
      - {center: [34.176, 10.21, 32.608], radius: 3.0}
      - {center: [10.131, 31.085, 37.714], radius: 3.0}
      - {center: [12.996, 28.526, 36.599], radius: 3.0}
      - {center: [15.861, 25.967, 35.483], radius: 3.0}
      - {center: [18.726, 23.409, 34.368], radius: 3.0}
      - {center: [21.591, 20.85, 33.253], radius: 3.0}
      - {center: [24.456, 18.291, 32.137], radius: 3.0}
      - {center: [27.321, 15.732, 31.022], radius: 3.0}
      - {center: [30.186, 13.173, 29.906], radius: 3.0}
      - {center: [33.051, 10.614, 28.791], radius: 3.0}
      - {center: [9.007, 31.49, 33.897], radius: 3.0}
      - {center: [11.872, 28.931, 32.782], radius: 3.0}
      - {center: [14.737, 26.372, 31.666], radius: 3.0}
      - {center: [23.331, 18.696, 28.32], radius: 3.0}
      - {center: [26.196, 16.137, 27.204], radius: 3.0}
      - {center: [29.061, 13.578, 26.089], radius: 3.0}
      - {center: [31.926, 11.019, 24.974], radius: 3.0}
      - {center: [7.882, 31.895, 30.08], radius: 3.0}
      - {center: [10.747, 29.336, 28.964], radius: 3.0}
      - {center: [13.612, 26.777, 27.849], radius: 3.0}
      - {center: [25.072, 16.542, 23.387], radius: 3.0}
      - {center: [27.937, 13.983, 22.272], radius: 3.0}
      - {center: [30.802, 11.424, 21.156], radius: 3.0}
      - {center: [6.757, 32.3, 26.262], radius: 3.0}
      - {center: [9.622, 29.741, 25.147], radius: 3.0}
      - {center: [12.487, 27.182, 24.032], radius: 3.0}
      - {center: [23.947, 16.947, 19.57], radius: 3.0}
      - {center: [26.812, 14.388, 18.454], radius: 3.0}
      - {center: [29.677, 11.829, 17.339], radius: 3.0}
      - {center: [5.633, 32.705, 22.445], radius: 3.0}
      - {center: [8.498, 30.146, 21.33], radius: 3.0}
      - {center: [11.363, 27.587, 20.214], radius: 3.0}
      - {center: [14.228, 25.028, 19.099], radius: 3.0}
      - {center: [19.958, 19.911, 16.868], radius: 3.0}
      - {center: [22.823, 17.352, 15.753], radius: 3.0}
      - {center: [25.688, 14.793, 14.637], radius: 3.0}
      - {center: [28.553, 12.234, 13.522], radius: 3.0}
      - {center: [4.508, 33.11, 18.628], radius: 3.0}
      - {center: [7.373, 30.551, 17.513], radius: 3.0}
      - {center: [10.238, 27.992, 16.397], radius: 3.0}
      - {center: [13.103, 25.433, 15.282], radius: 3.0}
      - {center: [15.968, 22.874, 14.166], radius: 3.0}
      - {center: [18.833, 20.315, 13.051], radius: 3.0}
      - {center: [21.698, 17.757, 11.935], radius: 3.0}
      - {center: [24.563, 15.198, 10.82], radius: 3.0}
      - {center: [27.428, 12.639, 9.704], radius: 3.0}
      - {center: [3.384, 33.515, 14.811], radius: 3.0}
      - {center: [6.249, 30.956, 13.695], radius: 3.0}
      - {center: [9.114, 28.397, 12.58], radius: 3.0}
      - {center: [11.979, 25.838, 11.464], radius: 3.0}
      - {center: [14.844, 23.279, 10.349], radius: 3.0}
      - {center: [17.709, 20.72, 9.234], radius: 3.0}
      - {center: [20.574, 18.162, 8.118], radius: 3.0}
      - {center: [23.439, 15.603, 7.003], radius: 3.0}
      - {center: [26.304, 13.044, 5.887], radius: 3.0}
    oracle: {waypoints: [[30.993, 35.558, 23.66], [9.834, 10.317, 27.216]], planned_length: 33.1279, driven_length: 31.4006, optimal_time: 10.4669, step_limit: 63, oracle_steps: 32, min_clearance: 2.6703, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6566, average_visibility: 6.9173, dispersion: 1.194, characteristic_dimension: 9.5443, tortuosity: 1.0, trap_depth: 0.0, score: 0.226}
  - name: wall_hole-easy-044
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 60
    start: {position: [35.468, 11.13, 7.155], heading: 2.167, pitch: 0.0}
    target: {center: [17.378, 34.484, 16.189], radius: 2.0}
    obstacles:
      - {center: [39.563, 35.527, 3.564], radius: 3.0}
      - {center: [39.594, 34.105, 7.303], radius: 3.0}
      - {center: [39.624, 32.683, 11.041], radius: 3.0}
      - {center: [39.655, 31.261, 14.78], radius: 3.0}
      - {center: [39.686, 29.838, 18.518], radius: 3.0}
      - {center: [39.716, 28.416, 22.257], radius: 3.0}
      - {center: [39.747, 26.994, 25.995], radius: 3.0}
      - {center: [39.778, 25.571, 29.733], radius: 3.0}
      - {center: [36.321, 33.329, 2.754], radius: 3.0}
      - {center: [36.351, 31.907, 6.493], radius: 3.0}
      - {center: [36.382, 30.485, 10.231], radius: 3.0}
      - {center: [36.413, 29.062, 13.97], radius: 3.0}
      - {center: [36.443, 27.64, 17.708], radius: 3.0}
      - {center: [36.474, 26.218, 21.447], radius: 3.0}
      - {center: [36.505, 24.795, 25.185], radius: 3.0}
      - {center: [36.535, 23.373, 28.924], radius: 3.0}
      - {center: [33.078, 31.131, 1.945], radius: 3.0}
      - {center: [33.109, 29.709, 5.683], radius: 3.0}
      - {center: [33.14, 28.287, 9.422], radius: 3.0}
      - {center: [33.17, 26.864, 13.16], radius: 3.0}
      - {center: [33.201, 25.442, 16.899], radius: 3.0}
      - {center: [33.232, 24.02, 20.637], radius: 3.0}
      - {center: [33.262, 22.597, 24.376], radius: 3.0}
      - {center: [33.293, 21.175, 28.114], radius: 3.0}
      - {center: [29.836, 28.933, 1.135], radius: 3.0}
      - {center: [29.867, 27.511, 4.873], radius: 3.0}
      - {center: [29.898, 26.088, 8.612], radius: 3.0}
      - {center: [29.989, 21.821, 19.827], radius: 3.0}
      - {center: [30.02, 20.399, 23.566], radius: 3.0}
      - {center: [30.051, 18.977, 27.304], radius: 3.0}
      - {center: [26.594, 26.735, 0.325], radius: 3.0}
      - {center: [26.625, 25.312, 4.064], radius: 3.0}
      - {center: [26.778, 18.201, 22.756], radius: 3.0}
      - {center: [26.808, 16.779, 26.495], radius: 3.0}
      - {center: [23.382, 23.114, 3.254], radius: 3.0}
      - {center: [23.505, 17.425, 18.208], radius: 3.0}
      - {center: [23.536, 16.003, 21.946], radius: 3.0}
      - {center: [23.566, 14.58, 25.685], radius: 3.0}
      - {center: [20.14, 20.916, 2.444], radius: 3.0}
      - {center: [20.171, 19.494, 6.183], radius: 3.0}
      - {center: [20.201, 18.072, 9.921], radius: 3.0}
      - {center: [20.232, 16.649, 13.66], radius: 3.0}
      - {center: [20.263, 15.227, 17.398], radius: 3.0}
      - {center: [20.293, 13.805, 21.137], radius: 3.0}
      - {center: [20.324, 12.382, 24.875], radius: 3.0}
      - {center: [16.898, 18.718, 1.635], radius: 3.0}
      - {center: [16.928, 17.296, 5.373], radius: 3.0}
      - {center: [16.959, 15.873, 9.111], radius: 3.0}
      - {center: [16.99, 14.451, 12.85], radius: 3.0}
      - {center: [17.02, 13.029, 16.588], radius: 3.0}
      - {center: [17.051, 11.606, 20.327], radius: 3.0}
      - {center: [17.082, 10.184, 24.065], radius: 3.0}
      - {center: [13.655, 16.52, 0.825], radius: 3.0}
      - {center: [13.686, 15.098, 4.563], radius: 3.0}
      - {center: [13.717, 13.675, 8.302], radius: 3.0}
      - {center: [13.747, 12.253, 12.04], radius: 3.0}
      - {center: [13.778, 10.831, 15.779], radius: 3.0}
      - {center: [13.809, 9.408, 19.517], radius: 3.0}
      - {center: [13.839, 7.986, 23.256], radius: 3.0}
    oracle: {waypoints: [[35.468, 11.13, 7.155], [17.378, 34.484, 16.189]], planned_length: 30.8913, driven_length: 29.7185, optimal_time: 9.9062, step_limit: 60, oracle_steps: 31, min_clearance: 2.7768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6573, average_visibility: 6.9026, dispersion: 1.2427, characteristic_dimension: 9.8661, tortuosity: 1.0, trap_depth: 0.0, score: 0.2224}
  - name: wall_hole-easy-045
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 67
    start: {position: [7.228, 21.126, 20.083], heading: 0.126, pitch: 0.0}
    target: {center: [41.091, 27.99, 25.606], radius: 2.0}
    obstacles:
      - {center: [26.04, 2.555, 28.055], radius: 3.0}
      - {center: [25.04, 5.858, 30.078], radius: 3.0}
      - {center: [24.041, 9.16, 32.102], radius: 3.0}
      - {center: [23.041, 12.463, 34.125], radius: 3.0}
      - {center: [22.042, 15.765, 36.149], radius: 3.0}
      - {center: [21.042, 19.067, 38.173], radius: 3.0}
      - {center: [20.043, 22.37, 40.196], radius: 3.0}
      - {center: [19.044, 25.672, 42.22], radius: 3.0}
      - {center: [18.044, 28.975, 44.243], radius: 3.0}
      - {center: [26.164, 4.671, 24.663], radius: 3.0}
      - {center: [25.164, 7.974, 26.686], radius: 3.0}
      - {center: [24.165, 11.276, 28.71], radius: 3.0}
      - {center: [23.166, 14.579, 30.733], radius: 3.0}
      - {center: [22.166, 17.881, 32.757], radius: 3.0}
      - {center: [21.167, 21.184, 34.78], radius: 3.0}
      - {center: [20.167, 24.486, 36.804], radius: 3.0}
      - {center: [19.168, 27.789, 38.828], radius: 3.0}
      - {center: [18.169, 31.091, 40.851], radius: 3.0}
      - {center: [26.288, 6.787, 21.27], radius: 3.0}
      - {center: [25.289, 10.09, 23.294], radius: 3.0}
      - {center: [24.289, 13.392, 25.318], radius: 3.0}
      - {center: [23.29, 16.695, 27.341], radius: 3.0}
      - {center: [22.29, 19.997, 29.365], radius: 3.0}
      - {center: [21.291, 23.3, 31.388], radius: 3.0}
      - {center: [20.292, 26.602, 33.412], radius: 3.0}
      - {center: [19.292, 29.905, 35.435], radius: 3.0}
      - {center: [18.293, 33.207, 37.459], radius: 3.0}
      - {center: [26.412, 8.903, 17.878], radius: 3.0}
      - {center: [25.413, 12.206, 19.902], radius: 3.0}
      - {center: [24.414, 15.508, 21.925], radius: 3.0}
      - {center: [20.416, 28.718, 30.02], radius: 3.0}
      - {center: [19.416, 32.021, 32.043], radius: 3.0}
      - {center: [18.417, 35.323, 34.067], radius: 3.0}
      - {center: [26.537, 11.02, 14.486], radius: 3.0}
      - {center: [25.537, 14.322, 16.51], radius: 3.0}
      - {center: [24.538, 17.625, 18.533], radius: 3.0}
      - {center: [20.54, 30.834, 26.628], radius: 3.0}
      - {center: [19.541, 34.137, 28.651], radius: 3.0}
      - {center: [18.541, 37.439, 30.675], radius: 3.0}
      - {center: [26.661, 13.136, 11.094], radius: 3.0}
      - {center: [25.661, 16.438, 13.118], radius: 3.0}
      - {center: [24.662, 19.741, 15.141], radius: 3.0}
      - {center: [20.664, 32.951, 23.235], radius: 3.0}
      - {center: [19.665, 36.253, 25.259], radius: 3.0}
      - {center: [18.666, 39.556, 27.283], radius: 3.0}
      - {center: [26.785, 15.252, 7.702], radius: 3.0}
      - {center: [25.786, 18.554, 9.725], radius: 3.0}
      - {center: [24.786, 21.857, 11.749], radius: 3.0}
      - {center: [23.787, 25.159, 13.773], radius: 3.0}
      - {center: [22.787, 28.462, 15.796], radius: 3.0}
      - {center: [21.788, 31.764, 17.82], radius: 3.0}
      - {center: [20.789, 35.067, 19.843], radius: 3.0}
      - {center: [19.789, 38.369, 21.867], radius: 3.0}
      - {center: [18.79, 41.672, 23.89], radius: 3.0}
      - {center: [26.909, 17.368, 4.31], radius: 3.0}
      - {center: [25.91, 20.67, 6.333], radius: 3.0}
      - {center: [24.911, 23.973, 8.357], radius: 3.0}
      - {center: [23.911, 27.275, 10.38], radius: 3.0}
      - {center: [22.912, 30.578, 12.404], radius: 3.0}
      - {center: [21.912, 33.88, 14.428], radius: 3.0}
      - {center: [20.913, 37.183, 16.451], radius: 3.0}
      - {center: [19.914, 40.485, 18.475], radius: 3.0}
      - {center: [18.914, 43.788, 20.498], radius: 3.0}
      - {center: [27.034, 19.484, 0.918], radius: 3.0}
      - {center: [26.034, 22.787, 2.941], radius: 3.0}
      - {center: [25.035, 26.089, 4.965], radius: 3.0}
      - {center: [24.035, 29.391, 6.988], radius: 3.0}
      - {center: [23.036, 32.694, 9.012], radius: 3.0}
      - {center: [22.037, 35.996, 11.035], radius: 3.0}
      - {center: [21.037, 39.299, 13.059], radius: 3.0}
      - {center: [20.038, 42.601, 15.083], radius: 3.0}
      - {center: [19.038, 45.904, 17.106], radius: 3.0}
    oracle: {waypoints: [[7.228, 21.126, 20.083], [41.091, 27.99, 25.606]], planned_length: 34.9903, driven_length: 33.4187, optimal_time: 11.1396, step_limit: 67, oracle_steps: 34, min_clearance: 4.7962, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0001, average_visibility: 6.9527, dispersion: 0.6998, characteristic_dimension: 10.4068, tortuosity: 1.0, trap_depth: 0.0, score: 0.1308}
  - name: wall_hole-easy-046
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 65
    start: {position: [10.253, 8.877, 36.795], heading: 0.608, pitch: 0.0}
    target: {center: [37.822, 28.103, 39.401], radius: 2.0}
    obstacles:
      - {center: [11.653, 33.912, 49.099], radius: 3.0}
      - {center: [21.053, 20.369, 49.578], radius: 3.0}
      - {center: [18.919, 23.575, 48.498], radius: 3.0}
      - {center: [16.785, 26.781, 47.419], radius: 3.0}
      - {center: [14.651, 29.988, 46.339], radius: 3.0}
      - {center: [12.517, 33.194, 45.259], radius: 3.0}
      - {center: [28.318, 10.032, 48.978], radius: 3.0}
      - {center: [26.184, 13.238, 47.898], radius: 3.0}
      - {center: [24.05, 16.444, 46.819], radius: 3.0}
      - {center: [21.916, 19.651, 45.739], radius: 3.0}
      - {center: [19.782, 22.857, 44.659], radius: 3.0}
      - {center: [17.648, 26.063, 43.58], radius: 3.0}
      - {center: [15.514, 29.27, 42.5], radius: 3.0}
      - {center: [13.38, 32.476, 41.42], radius: 3.0}
      - {center: [31.315, 6.107, 46.218], radius: 3.0}
      - {center: [29.182, 9.314, 45.139], radius: 3.0}
      - {center: [27.048, 12.52, 44.059], radius: 3.0}
      - {center: [18.512, 25.345, 39.741], radius: 3.0}
      - {center: [16.378, 28.552, 38.661], radius: 3.0}
      - {center: [14.244, 31.758, 37.581], radius: 3.0}
      - {center: [32.179, 5.389, 42.379], radius: 3.0}
      - {center: [30.045, 8.596, 41.3], radius: 3.0}
      - {center: [27.911, 11.802, 40.22], radius: 3.0}
      - {center: [19.375, 24.627, 35.901], radius: 3.0}
      - {center: [17.242, 27.834, 34.822], radius: 3.0}
      - {center: [15.108, 31.04, 33.742], radius: 3.0}
      - {center: [33.043, 4.671, 38.54], radius: 3.0}
      - {center: [30.909, 7.878, 37.461], radius: 3.0}
      - {center: [28.775, 11.084, 36.381], radius: 3.0}
      - {center: [20.239, 23.909, 32.062], radius: 3.0}
      - {center: [18.105, 27.116, 30.983], radius: 3.0}
      - {center: [15.971, 30.322, 29.903], radius: 3.0}
      - {center: [33.906, 3.953, 34.701], radius: 3.0}
      - {center: [31.772, 7.16, 33.621], radius: 3.0}
      - {center: [29.638, 10.366, 32.542], radius: 3.0}
      - {center: [27.504, 13.572, 31.462], radius: 3.0}
      - {center: [25.37, 16.779, 30.383], radius: 3.0}
      - {center: [23.237, 19.985, 29.303], radius: 3.0}
      - {center: [21.103, 23.191, 28.223], radius: 3.0}
      - {center: [18.969, 26.398, 27.144], radius: 3.0}
      - {center: [16.835, 29.604, 26.064], radius: 3.0}
      - {center: [34.77, 3.235, 30.862], radius: 3.0}
      - {center: [32.636, 6.442, 29.782], radius: 3.0}
      - {center: [30.502, 9.648, 28.703], radius: 3.0}
      - {center: [28.368, 12.854, 27.623], radius: 3.0}
      - {center: [26.234, 16.061, 26.543], radius: 3.0}
      - {center: [24.1, 19.267, 25.464], radius: 3.0}
      - {center: [21.966, 22.473, 24.384], radius: 3.0}
      - {center: [19.832, 25.68, 23.304], radius: 3.0}
      - {center: [17.698, 28.886, 22.225], radius: 3.0}
      - {center: [35.633, 2.517, 27.023], radius: 3.0}
      - {center: [33.499, 5.724, 25.943], radius: 3.0}
      - {center: [31.365, 8.93, 24.864], radius: 3.0}
      - {center: [29.232, 12.136, 23.784], radius: 3.0}
      - {center: [27.098, 15.343, 22.704], radius: 3.0}
      - {center: [24.964, 18.549, 21.625], radius: 3.0}
      - {center: [22.83, 21.755, 20.545], radius: 3.0}
      - {center: [20.696, 24.962, 19.465], radius: 3.0}
      - {center: [18.562, 28.168, 18.386], radius: 3.0}
    oracle: {waypoints: [[10.253, 8.877, 36.795], [37.822, 28.103, 39.401]], planned_length: 33.7117, driven_length: 32.4844, optimal_time: 10.8281, step_limit: 65, oracle_steps: 33, min_clearance: 4.8985, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0002, average_visibility: 6.9534, dispersion: 1.0882, characteristic_dimension: 10.9851, tortuosity: 1.0, trap_depth: 0.0, score: 0.1301}
  - name: wall_hole-easy-047
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 69
    start: {position: [8.244, 17.845, 28.798], heading: 1.252, pitch: 0.0}
    target: {center: [32.498, 43.509, 26.341], radius: 2.0}
    obstacles:
      - {center: [36.332, 15.397, 22.69], radius: 3.0}
      - {center: [34.929, 17.046, 26.053], radius: 3.0}
      - {center: [33.526, 18.694, 29.417], radius: 3.0}
      - {center: [32.122, 20.342, 32.781], radius: 3.0}
      - {center: [30.719, 21.991, 36.144], radius: 3.0}
      - {center: [29.315, 23.639, 39.508], radius: 3.0}
      - {center: [27.912, 25.288, 42.871], radius: 3.0}
      - {center: [26.508, 26.936, 46.235], radius: 3.0}
      - {center: [25.105, 28.584, 49.598], radius: 3.0}
      - {center: [33.779, 17.605, 20.543], radius: 3.0}
      - {center: [32.376, 19.253, 23.906], radius: 3.0}
      - {center: [30.972, 20.901, 27.27], radius: 3.0}
      - {center: [29.569, 22.55, 30.633], radius: 3.0}
      - {center: [28.165, 24.198, 33.997], radius: 3.0}
      - {center: [26.762, 25.846, 37.36], radius: 3.0}
      - {center: [25.359, 27.495, 40.724], radius: 3.0}
      - {center: [23.955, 29.143, 44.087], radius: 3.0}
      - {center: [22.552, 30.792, 47.451], radius: 3.0}
      - {center: [31.226, 19.812, 18.396], radius: 3.0}
      - {center: [29.823, 21.46, 21.759], radius: 3.0}
      - {center: [28.419, 23.108, 25.123], radius: 3.0}
      - {center: [27.016, 24.757, 28.486], radius: 3.0}
      - {center: [25.612, 26.405, 31.85], radius: 3.0}
      - {center: [24.209, 28.054, 35.213], radius: 3.0}
      - {center: [22.805, 29.702, 38.577], radius: 3.0}
      - {center: [21.402, 31.35, 41.94], radius: 3.0}
      - {center: [19.999, 32.999, 45.304], radius: 3.0}
      - {center: [28.673, 22.019, 16.249], radius: 3.0}
      - {center: [27.27, 23.667, 19.612], radius: 3.0}
      - {center: [25.866, 25.316, 22.976], radius: 3.0}
      - {center: [24.463, 26.964, 26.339], radius: 3.0}
      - {center: [21.656, 30.261, 33.066], radius: 3.0}
      - {center: [20.252, 31.909, 36.43], radius: 3.0}
      - {center: [18.849, 33.558, 39.793], radius: 3.0}
      - {center: [17.445, 35.206, 43.157], radius: 3.0}
      - {center: [26.12, 24.226, 14.102], radius: 3.0}
      - {center: [24.716, 25.875, 17.465], radius: 3.0}
      - {center: [23.313, 27.523, 20.829], radius: 3.0}
      - {center: [17.699, 34.116, 34.283], radius: 3.0}
      - {center: [16.296, 35.765, 37.646], radius: 3.0}
      - {center: [14.892, 37.413, 41.01], radius: 3.0}
      - {center: [23.567, 26.433, 11.955], radius: 3.0}
      - {center: [22.163, 28.082, 15.318], radius: 3.0}
      - {center: [20.76, 29.73, 18.682], radius: 3.0}
      - {center: [15.146, 36.324, 32.136], radius: 3.0}
      - {center: [13.743, 37.972, 35.499], radius: 3.0}
      - {center: [12.339, 39.62, 38.863], radius: 3.0}
      - {center: [21.014, 28.641, 9.808], radius: 3.0}
      - {center: [19.61, 30.289, 13.171], radius: 3.0}
      - {center: [18.207, 31.937, 16.535], radius: 3.0}
      - {center: [16.803, 33.586, 19.898], radius: 3.0}
      - {center: [12.593, 38.531, 29.989], radius: 3.0}
      - {center: [11.19, 40.179, 33.352], radius: 3.0}
      - {center: [9.786, 41.828, 36.716], radius: 3.0}
      - {center: [18.461, 30.848, 7.661], radius: 3.0}
      - {center: [17.057, 32.496, 11.024], radius: 3.0}
      - {center: [15.654, 34.145, 14.388], radius: 3.0}
      - {center: [14.25, 35.793, 17.751], radius: 3.0}
      - {center: [12.847, 37.441, 21.115], radius: 3.0}
      - {center: [11.443, 39.09, 24.478], radius: 3.0}
      - {center: [10.04, 40.738, 27.842], radius: 3.0}
      - {center: [8.636, 42.386, 31.205], radius: 3.0}
      - {center: [7.233, 44.035, 34.569], radius: 3.0}
      - {center: [15.907, 33.055, 5.514], radius: 3.0}
      - {center: [14.504, 34.703, 8.877], radius: 3.0}
      - {center: [13.101, 36.352, 12.241], radius: 3.0}
      - {center: [11.697, 38.0, 15.604], radius: 3.0}
      - {center: [10.294, 39.649, 18.968], radius: 3.0}
      - {center: [8.89, 41.297, 22.331], radius: 3.0}
      - {center: [7.487, 42.945, 25.695], radius: 3.0}
      - {center: [6.083, 44.594, 29.058], radius: 3.0}
      - {center: [4.68, 46.242, 32.422], radius: 3.0}
    oracle: {waypoints: [[8.244, 17.845, 28.798], [32.498, 43.509, 26.341]], planned_length: 35.3968, driven_length: 34.201, optimal_time: 11.4003, step_limit: 69, oracle_steps: 35, min_clearance: 2.6726, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6568, average_visibility: 6.8344, dispersion: 1.1049, characteristic_dimension: 8.8853, tortuosity: 1.0, trap_depth: 0.0, score: 0.2361}
  - name: wall_hole-easy-048
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 63
    start: {position: [21.847, 6.614, 24.548], heading: 1.45, pitch: 0.0}
    target: {center: [39.524, 32.936, 18.949], radius: 2.0}
    obstacles:
      - {center: [11.581, 31.469, 18.522], radius: 3.0}
      - {center: [14.019, 29.333, 16.178], radius: 3.0}
      - {center: [16.458, 27.197, 13.835], radius: 3.0}
      - {center: [18.896, 25.061, 11.491], radius: 3.0}
      - {center: [21.335, 22.925, 9.148], radius: 3.0}
      - {center: [23.773, 20.789, 6.804], radius: 3.0}
      - {center: [26.212, 18.653, 4.461], radius: 3.0}
      - {center: [28.65, 16.517, 2.117], radius: 3.0}
      - {center: [13.868, 30.607, 21.688], radius: 3.0}
      - {center: [16.307, 28.471, 19.344], radius: 3.0}
      - {center: [18.745, 26.335, 17.001], radius: 3.0}
      - {center: [21.184, 24.199, 14.657], radius: 3.0}
      - {center: [23.622, 22.063, 12.314], radius: 3.0}
      - {center: [26.06, 19.927, 9.97], radius: 3.0}
      - {center: [28.499, 17.791, 7.627], radius: 3.0}
      - {center: [30.937, 15.655, 5.284], radius: 3.0}
      - {center: [33.376, 13.519, 2.94], radius: 3.0}
      - {center: [16.156, 29.744, 24.854], radius: 3.0}
      - {center: [18.594, 27.608, 22.51], radius: 3.0}
      - {center: [21.032, 25.472, 20.167], radius: 3.0}
      - {center: [23.471, 23.336, 17.823], radius: 3.0}
      - {center: [25.909, 21.2, 15.48], radius: 3.0}
      - {center: [28.348, 19.064, 13.137], radius: 3.0}
      - {center: [30.786, 16.928, 10.793], radius: 3.0}
      - {center: [33.224, 14.792, 8.45], radius: 3.0}
      - {center: [35.663, 12.656, 6.106], radius: 3.0}
      - {center: [18.443, 28.881, 28.02], radius: 3.0}
      - {center: [20.881, 26.745, 25.677], radius: 3.0}
      - {center: [23.32, 24.609, 23.333], radius: 3.0}
      - {center: [25.758, 22.473, 20.99], radius: 3.0}
      - {center: [33.073, 16.066, 13.959], radius: 3.0}
      - {center: [35.512, 13.93, 11.616], radius: 3.0}
      - {center: [37.95, 11.794, 9.272], radius: 3.0}
      - {center: [20.73, 28.019, 31.186], radius: 3.0}
      - {center: [23.169, 25.883, 28.843], radius: 3.0}
      - {center: [25.607, 23.747, 26.499], radius: 3.0}
      - {center: [37.799, 13.067, 14.782], radius: 3.0}
      - {center: [40.237, 10.931, 12.438], radius: 3.0}
      - {center: [23.017, 27.156, 34.352], radius: 3.0}
      - {center: [25.456, 25.02, 32.009], radius: 3.0}
      - {center: [27.894, 22.884, 29.665], radius: 3.0}
      - {center: [30.333, 20.748, 27.322], radius: 3.0}
      - {center: [40.086, 12.204, 17.948], radius: 3.0}
      - {center: [42.525, 10.068, 15.605], radius: 3.0}
      - {center: [25.305, 26.294, 37.518], radius: 3.0}
      - {center: [27.743, 24.158, 35.175], radius: 3.0}
      - {center: [30.181, 22.022, 32.831], radius: 3.0}
      - {center: [32.62, 19.886, 30.488], radius: 3.0}
      - {center: [35.058, 17.75, 28.145], radius: 3.0}
      - {center: [37.497, 15.614, 25.801], radius: 3.0}
      - {center: [39.935, 13.478, 23.458], radius: 3.0}
      - {center: [42.373, 11.342, 21.114], radius: 3.0}
      - {center: [44.812, 9.206, 18.771], radius: 3.0}
      - {center: [27.592, 25.431, 40.685], radius: 3.0}
      - {center: [30.03, 23.295, 38.341], radius: 3.0}
      - {center: [32.469, 21.159, 35.998], radius: 3.0}
      - {center: [34.907, 19.023, 33.654], radius: 3.0}
      - {center: [37.345, 16.887, 31.311], radius: 3.0}
      - {center: [39.784, 14.751, 28.967], radius: 3.0}
      - {center: [42.222, 12.615, 26.624], radius: 3.0}
      - {center: [44.661, 10.479, 24.28], radius: 3.0}
      - {center: [47.099, 8.343, 21.937], radius: 3.0}
      - {center: [29.879, 24.569, 43.851], radius: 3.0}
      - {center: [32.318, 22.433, 41.507], radius: 3.0}
      - {center: [34.756, 20.297, 39.164], radius: 3.0}
      - {center: [37.194, 18.161, 36.82], radius: 3.0}
      - {center: [39.633, 16.025, 34.477], radius: 3.0}
      - {center: [42.071, 13.889, 32.133], radius: 3.0}
      - {center: [44.51, 11.753, 29.79], radius: 3.0}
      - {center: [46.948, 9.617, 27.446], radius: 3.0}
      - {center: [49.386, 7.481, 25.103], radius: 3.0}
    oracle: {waypoints: [[21.847, 6.614, 24.548], [39.524, 32.936, 18.949]], planned_length: 32.1974, driven_length: 31.0875, optimal_time: 10.3625, step_limit: 63, oracle_steps: 32, min_clearance: 2.4501, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6568, average_visibility: 6.8187, dispersion: 1.2, characteristic_dimension: 9.3457, tortuosity: 1.0, trap_depth: 0.0, score: 0.2314}
  - name: wall_hole-easy-049
    dim: 3
    family: wall_hole
    tier: easy
    step_limit: 64
    start: {position: [13.408, 42.688, 33.589], heading: -0.818, pitch: 0.0}
    target: {center: [42.437, 32.151, 44.093], radius: 2.0}
    obstacles:
      - {center: [30.793, 22.743, 21.766], radius: 3.0}
      - {center: [29.354, 22.49, 25.489], radius: 3.0}
      - {center: [27.915, 22.237, 29.213], radius: 3.0}
      - {center: [26.476, 21.984, 32.936], radius: 3.0}
      - {center: [25.036, 21.731, 36.66], radius: 3.0}
      - {center: [23.597, 21.478, 40.383], radius: 3.0}
      - {center: [22.158, 21.225, 44.107], radius: 3.0}
      - {center: [20.718, 20.972, 47.83], radius: 3.0}
      - {center: [31.915, 26.52, 22.456], radius: 3.0}
      - {center: [30.475, 26.267, 26.179], radius: 3.0}
      - {center: [29.036, 26.014, 29.903], radius: 3.0}
      - {center: [27.597, 25.761, 33.626], radius: 3.0}
      - {center: [26.158, 25.508, 37.35], radius: 3.0}
      - {center: [24.718, 25.255, 41.073], radius: 3.0}
      - {center: [23.279, 25.002, 44.797], radius: 3.0}
      - {center: [21.84, 24.749, 48.52], radius: 3.0}
      - {center: [33.036, 30.297, 23.146], radius: 3.0}
      - {center: [31.597, 30.044, 26.869], radius: 3.0}
      - {center: [30.157, 29.791, 30.593], radius: 3.0}
      - {center: [28.718, 29.538, 34.316], radius: 3.0}
      - {center: [27.279, 29.285, 38.04], radius: 3.0}
      - {center: [25.84, 29.032, 41.763], radius: 3.0}
      - {center: [24.4, 28.779, 45.487], radius: 3.0}
      - {center: [22.961, 28.526, 49.21], radius: 3.0}
      - {center: [34.157, 34.074, 23.836], radius: 3.0}
      - {center: [32.718, 33.821, 27.559], radius: 3.0}
      - {center: [31.279, 33.568, 31.283], radius: 3.0}
      - {center: [29.84, 33.315, 35.006], radius: 3.0}
      - {center: [25.522, 32.556, 46.177], radius: 3.0}
      - {center: [24.082, 32.303, 49.9], radius: 3.0}
      - {center: [35.279, 37.851, 24.526], radius: 3.0}
      - {center: [33.839, 37.598, 28.249], radius: 3.0}
      - {center: [32.4, 37.345, 31.973], radius: 3.0}
      - {center: [36.4, 41.628, 25.216], radius: 3.0}
      - {center: [34.961, 41.375, 28.939], radius: 3.0}
      - {center: [33.522, 41.122, 32.663], radius: 3.0}
      - {center: [37.521, 45.405, 25.906], radius: 3.0}
      - {center: [36.082, 45.152, 29.629], radius: 3.0}
      - {center: [34.643, 44.899, 33.353], radius: 3.0}
      - {center: [33.204, 44.646, 37.076], radius: 3.0}
      - {center: [28.886, 43.887, 48.247], radius: 3.0}
      - {center: [38.643, 49.182, 26.596], radius: 3.0}
      - {center: [37.203, 48.929, 30.319], radius: 3.0}
      - {center: [35.764, 48.676, 34.043], radius: 3.0}
      - {center: [34.325, 48.423, 37.766], radius: 3.0}
      - {center: [32.886, 48.17, 41.49], radius: 3.0}
      - {center: [31.446, 47.917, 45.213], radius: 3.0}
      - {center: [30.007, 47.664, 48.937], radius: 3.0}
    oracle: {waypoints: [[13.408, 42.688, 33.589], [42.437, 32.151, 44.093]], planned_length: 32.6197, driven_length: 31.5631, optimal_time: 10.521, step_limit: 64, oracle_steps: 33, min_clearance: 2.848, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6573, average_visibility: 6.9232, dispersion: 1.0, characteristic_dimension: 9.6977, tortuosity: 1.0, trap_depth: 0.0, score: 0.2194}
