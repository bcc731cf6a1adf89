layouts:
  - name: wall_hole-hard-000
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 75
    start: {position: [26.291, 13.555, 32.857], heading: 2.726, pitch: 0.0}
    target: {center: [8.222, 37.55, 31.446], radius: 2.0}
    obstacles:
      - {center: [6.379, 17.687, 46.985], radius: 3.0}
      - {center: [5.881, 17.082, 43.062], radius: 3.0}
      - {center: [5.383, 16.476, 39.14], radius: 3.0}
      - {center: [4.885, 15.87, 35.217], radius: 3.0}
      - {center: [4.387, 15.265, 31.295], radius: 3.0}
      - {center: [3.889, 14.659, 27.373], radius: 3.0}
      - {center: [3.391, 14.053, 23.45], radius: 3.0}
      - {center: [2.893, 13.448, 19.528], radius: 3.0}
      - {center: [9.537, 20.021, 46.223], radius: 3.0}
      - {center: [9.039, 19.415, 42.301], radius: 3.0}
      - {center: [8.541, 18.81, 38.379], radius: 3.0}
      - {center: [8.043, 18.204, 34.456], radius: 3.0}
      - {center: [6.549, 16.387, 22.689], radius: 3.0}
      - {center: [6.052, 15.781, 18.767], radius: 3.0}
      - {center: [13.193, 22.96, 49.384], radius: 3.0}
      - {center: [12.695, 22.355, 45.462], radius: 3.0}
      - {center: [12.198, 21.749, 41.54], radius: 3.0}
      - {center: [11.7, 21.143, 37.617], radius: 3.0}
      - {center: [9.708, 18.72, 21.928], radius: 3.0}
      - {center: [9.21, 18.115, 18.005], radius: 3.0}
      - {center: [16.352, 25.294, 48.623], radius: 3.0}
      - {center: [15.854, 24.688, 44.701], radius: 3.0}
      - {center: [15.356, 24.083, 40.778], radius: 3.0}
      - {center: [14.858, 23.477, 36.856], radius: 3.0}
      - {center: [14.36, 22.871, 32.934], radius: 3.0}
      - {center: [13.862, 22.265, 29.011], radius: 3.0}
      - {center: [13.364, 21.66, 25.089], radius: 3.0}
      - {center: [12.866, 21.054, 21.166], radius: 3.0}
      - {center: [12.368, 20.448, 17.244], radius: 3.0}
      - {center: [19.51, 27.627, 47.862], radius: 3.0}
      - {center: [19.012, 27.022, 43.939], radius: 3.0}
      - {center: [18.514, 26.416, 40.017], radius: 3.0}
      - {center: [18.016, 25.81, 36.095], radius: 3.0}
      - {center: [17.518, 25.205, 32.172], radius: 3.0}
      - {center: [17.02, 24.599, 28.25], radius: 3.0}
      - {center: [16.522, 23.993, 24.328], radius: 3.0}
      - {center: [16.024, 23.388, 20.405], radius: 3.0}
      - {center: [15.526, 22.782, 16.483], radius: 3.0}
      - {center: [22.668, 29.961, 47.101], radius: 3.0}
      - {center: [22.17, 29.355, 43.178], radius: 3.0}
      - {center: [21.672, 28.75, 39.256], radius: 3.0}
      - {center: [21.174, 28.144, 35.333], radius: 3.0}
      - {center: [20.676, 27.538, 31.411], radius: 3.0}
      - {center: [20.178, 26.933, 27.489], radius: 3.0}
      - {center: [19.681, 26.327, 23.566], radius: 3.0}
      - {center: [19.183, 25.721, 19.644], radius: 3.0}
      - {center: [18.685, 25.116, 15.721], radius: 3.0}
      - {center: [25.827, 32.295, 46.339], radius: 3.0}
      - {center: [25.329, 31.689, 42.417], radius: 3.0}
      - {center: [24.831, 31.083, 38.494], radius: 3.0}
      - {center: [24.333, 30.478, 34.572], radius: 3.0}
      - {center: [23.835, 29.872, 30.65], radius: 3.0}
      - {center: [23.337, 29.266, 26.727], radius: 3.0}
      - {center: [22.839, 28.661, 22.805], radius: 3.0}
      - {center: [22.341, 28.055, 18.883], radius: 3.0}
      - {center: [21.843, 27.449, 14.96], radius: 3.0}
      - {center: [28.985, 34.628, 45.578], radius: 3.0}
      - {center: [28.487, 34.023, 41.656], radius: 3.0}
      - {center: [27.989, 33.417, 37.733], radius: 3.0}
      - {center: [27.491, 32.811, 33.811], radius: 3.0}
      - {center: [26.993, 32.206, 29.888], radius: 3.0}
      - {center: [26.495, 31.6, 25.966], radius: 3.0}
      - {center: [25.997, 30.994, 22.044], radius: 3.0}
      - {center: [25.499, 30.389, 18.121], radius: 3.0}
      - {center: [25.001, 29.783, 14.199], radius: 3.0}
      - {center: [32.143, 36.962, 44.817], radius: 3.0}
      - {center: [31.645, 36.356, 40.894], radius: 3.0}
      - {center: [31.147, 35.751, 36.972], radius: 3.0}
      - {center: [30.649, 35.145, 33.05], radius: 3.0}
      - {center: [30.151, 34.539, 29.127], radius: 3.0}
      - {center: [29.653, 33.933, 25.205], radius: 3.0}
      - {center: [29.155, 33.328, 21.282], radius: 3.0}
      - {center: [28.657, 32.722, 17.36], radius: 3.0}
      - {center: [28.159, 32.116, 13.438], radius: 3.0}
    oracle: {waypoints: [[26.291, 13.555, 32.857], [10.75, 17.25, 29.25], [8.75, 19.75, 28.75], [8.25, 22.25, 30.25], [8.222, 37.55, 31.446]], planned_length: 37.9215, driven_length: 37.1677, optimal_time: 12.3892, step_limit: 75, oracle_steps: 44, min_clearance: 2.5156, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5305, average_visibility: 6.6675, dispersion: 1.4597, characteristic_dimension: 6.981, tortuosity: 1.2611, trap_depth: 0.9813, score: 0.338}
  - name: wall_hole-hard-001
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 74
    start: {position: [12.56, 43.651, 22.539], heading: -0.814, pitch: 0.0}
    target: {center: [37.502, 23.459, 20.283], radius: 2.0}
    obstacles:
      - {center: [12.457, 21.935, 6.549], radius: 3.0}
      - {center: [12.828, 21.948, 10.532], radius: 3.0}
      - {center: [13.198, 21.961, 14.515], radius: 3.0}
      - {center: [13.569, 21.973, 18.497], radius: 3.0}
      - {center: [13.94, 21.986, 22.48], radius: 3.0}
      - {center: [14.31, 21.999, 26.463], radius: 3.0}
      - {center: [14.681, 22.011, 30.446], radius: 3.0}
      - {center: [15.051, 22.024, 34.428], radius: 3.0}
      - {center: [15.422, 22.037, 38.411], radius: 3.0}
      - {center: [14.956, 25.049, 6.307], radius: 3.0}
      - {center: [15.327, 25.062, 10.289], radius: 3.0}
      - {center: [15.697, 25.075, 14.272], radius: 3.0}
      - {center: [16.809, 25.113, 26.221], radius: 3.0}
      - {center: [17.179, 25.125, 30.203], radius: 3.0}
      - {center: [17.55, 25.138, 34.186], radius: 3.0}
      - {center: [17.921, 25.151, 38.169], radius: 3.0}
      - {center: [17.455, 28.163, 6.064], radius: 3.0}
      - {center: [17.826, 28.176, 10.047], radius: 3.0}
      - {center: [18.196, 28.189, 14.03], radius: 3.0}
      - {center: [19.308, 28.227, 25.978], radius: 3.0}
      - {center: [19.678, 28.239, 29.961], radius: 3.0}
      - {center: [20.049, 28.252, 33.944], radius: 3.0}
      - {center: [20.419, 28.265, 37.926], radius: 3.0}
      - {center: [19.954, 31.277, 5.822], radius: 3.0}
      - {center: [20.325, 31.29, 9.805], radius: 3.0}
      - {center: [20.695, 31.302, 13.787], radius: 3.0}
      - {center: [21.436, 31.328, 21.753], radius: 3.0}
      - {center: [21.807, 31.341, 25.736], radius: 3.0}
      - {center: [22.177, 31.353, 29.718], radius: 3.0}
      - {center: [22.548, 31.366, 33.701], radius: 3.0}
      - {center: [22.918, 31.379, 37.684], radius: 3.0}
      - {center: [22.453, 34.391, 5.579], radius: 3.0}
      - {center: [22.824, 34.404, 9.562], radius: 3.0}
      - {center: [23.194, 34.416, 13.545], radius: 3.0}
      - {center: [23.565, 34.429, 17.528], radius: 3.0}
      - {center: [23.935, 34.442, 21.51], radius: 3.0}
      - {center: [24.306, 34.454, 25.493], radius: 3.0}
      - {center: [24.676, 34.467, 29.476], radius: 3.0}
      - {center: [25.047, 34.48, 33.459], radius: 3.0}
      - {center: [25.417, 34.493, 37.442], radius: 3.0}
      - {center: [24.952, 37.505, 5.337], radius: 3.0}
      - {center: [25.323, 37.518, 9.32], radius: 3.0}
      - {center: [25.693, 37.53, 13.303], radius: 3.0}
      - {center: [26.064, 37.543, 17.285], radius: 3.0}
      - {center: [26.434, 37.556, 21.268], radius: 3.0}
      - {center: [26.805, 37.568, 25.251], radius: 3.0}
      - {center: [27.175, 37.581, 29.234], radius: 3.0}
      - {center: [27.546, 37.594, 33.216], radius: 3.0}
      - {center: [27.916, 37.607, 37.199], radius: 3.0}
      - {center: [27.451, 40.619, 5.095], radius: 3.0}
      - {center: [27.821, 40.632, 9.077], radius: 3.0}
      - {center: [28.192, 40.644, 13.06], radius: 3.0}
      - {center: [28.563, 40.657, 17.043], radius: 3.0}
      - {center: [28.933, 40.67, 21.026], radius: 3.0}
      - {center: [29.304, 40.682, 25.008], radius: 3.0}
      - {center: [29.674, 40.695, 28.991], radius: 3.0}
      - {center: [30.045, 40.708, 32.974], radius: 3.0}
      - {center: [30.415, 40.72, 36.957], radius: 3.0}
      - {center: [29.95, 43.733, 4.852], radius: 3.0}
      - {center: [30.32, 43.745, 8.835], radius: 3.0}
      - {center: [30.691, 43.758, 12.818], radius: 3.0}
      - {center: [31.061, 43.771, 16.8], radius: 3.0}
      - {center: [31.432, 43.784, 20.783], radius: 3.0}
      - {center: [31.802, 43.796, 24.766], radius: 3.0}
      - {center: [32.173, 43.809, 28.749], radius: 3.0}
      - {center: [32.544, 43.822, 32.732], radius: 3.0}
      - {center: [32.914, 43.834, 36.714], radius: 3.0}
      - {center: [32.449, 46.847, 4.61], radius: 3.0}
      - {center: [32.819, 46.859, 8.593], radius: 3.0}
      - {center: [33.19, 46.872, 12.575], radius: 3.0}
      - {center: [33.56, 46.885, 16.558], radius: 3.0}
      - {center: [33.931, 46.898, 20.541], radius: 3.0}
      - {center: [34.301, 46.91, 24.524], radius: 3.0}
      - {center: [34.672, 46.923, 28.506], radius: 3.0}
      - {center: [35.042, 46.936, 32.489], radius: 3.0}
      - {center: [35.413, 46.948, 36.472], radius: 3.0}
    oracle: {waypoints: [[12.56, 43.651, 22.539], [16.25, 29.25, 20.25], [18.75, 26.25, 20.25], [37.502, 23.459, 20.283]], planned_length: 37.9051, driven_length: 36.9318, optimal_time: 12.3106, step_limit: 74, oracle_steps: 40, min_clearance: 2.529, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.523, average_visibility: 6.6944, dispersion: 1.5076, characteristic_dimension: 6.629, tortuosity: 1.1783, trap_depth: 0.3319, score: 0.3192}
  - name: wall_hole-hard-002
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 74
    start: {position: [9.143, 39.39, 27.191], heading: 0.197, pitch: 0.0}
    target: {center: [40.952, 38.595, 15.69], radius: 2.0}
    obstacles:
      - {center: [30.105, 27.168, 40.104], radius: 3.0}
      - {center: [29.876, 31.058, 39.202], radius: 3.0}
      - {center: [29.647, 34.948, 38.299], radius: 3.0}
      - {center: [29.418, 38.838, 37.397], radius: 3.0}
      - {center: [29.189, 42.728, 36.494], radius: 3.0}
      - {center: [28.96, 46.619, 35.592], radius: 3.0}
      - {center: [28.761, 26.242, 36.452], radius: 3.0}
      - {center: [28.532, 30.132, 35.55], radius: 3.0}
      - {center: [28.303, 34.022, 34.647], radius: 3.0}
      - {center: [28.074, 37.912, 33.745], radius: 3.0}
      - {center: [27.845, 41.802, 32.842], radius: 3.0}
      - {center: [27.616, 45.692, 31.94], radius: 3.0}
      - {center: [27.387, 49.582, 31.037], radius: 3.0}
      - {center: [27.418, 25.315, 32.8], radius: 3.0}
      - {center: [27.189, 29.205, 31.898], radius: 3.0}
      - {center: [26.96, 33.096, 30.995], radius: 3.0}
      - {center: [26.731, 36.986, 30.093], radius: 3.0}
      - {center: [26.502, 40.876, 29.19], radius: 3.0}
      - {center: [26.273, 44.766, 28.288], radius: 3.0}
      - {center: [26.044, 48.656, 27.385], radius: 3.0}
      - {center: [26.074, 24.389, 29.148], radius: 3.0}
      - {center: [25.845, 28.279, 28.246], radius: 3.0}
      - {center: [25.616, 32.169, 27.343], radius: 3.0}
      - {center: [25.387, 36.059, 26.441], radius: 3.0}
      - {center: [25.158, 39.95, 25.538], radius: 3.0}
      - {center: [24.929, 43.84, 24.636], radius: 3.0}
      - {center: [24.7, 47.73, 23.734], radius: 3.0}
      - {center: [24.73, 23.463, 25.496], radius: 3.0}
      - {center: [24.501, 27.353, 24.594], radius: 3.0}
      - {center: [24.272, 31.243, 23.691], radius: 3.0}
      - {center: [24.044, 35.133, 22.789], radius: 3.0}
      - {center: [23.815, 39.023, 21.886], radius: 3.0}
      - {center: [23.586, 42.913, 20.984], radius: 3.0}
      - {center: [23.357, 46.804, 20.082], radius: 3.0}
      - {center: [23.387, 22.537, 21.844], radius: 3.0}
      - {center: [23.158, 26.427, 20.942], radius: 3.0}
      - {center: [22.929, 30.317, 20.039], radius: 3.0}
      - {center: [22.7, 34.207, 19.137], radius: 3.0}
      - {center: [22.471, 38.097, 18.235], radius: 3.0}
      - {center: [21.784, 49.767, 15.527], radius: 3.0}
      - {center: [22.043, 21.61, 18.192], radius: 3.0}
      - {center: [21.814, 25.5, 17.29], radius: 3.0}
      - {center: [21.585, 29.391, 16.387], radius: 3.0}
      - {center: [21.356, 33.281, 15.485], radius: 3.0}
      - {center: [21.127, 37.171, 14.583], radius: 3.0}
      - {center: [20.44, 48.841, 11.875], radius: 3.0}
      - {center: [20.7, 20.684, 14.54], radius: 3.0}
      - {center: [20.471, 24.574, 13.638], radius: 3.0}
      - {center: [20.242, 28.464, 12.736], radius: 3.0}
      - {center: [20.013, 32.354, 11.833], radius: 3.0}
      - {center: [19.784, 36.245, 10.931], radius: 3.0}
      - {center: [19.097, 47.915, 8.223], radius: 3.0}
      - {center: [19.356, 19.758, 10.888], radius: 3.0}
      - {center: [19.127, 23.648, 9.986], radius: 3.0}
      - {center: [18.898, 27.538, 9.084], radius: 3.0}
      - {center: [18.669, 31.428, 8.181], radius: 3.0}
      - {center: [18.44, 35.318, 7.279], radius: 3.0}
      - {center: [18.211, 39.208, 6.376], radius: 3.0}
      - {center: [17.982, 43.099, 5.474], radius: 3.0}
      - {center: [17.753, 46.989, 4.571], radius: 3.0}
    oracle: {waypoints: [[9.143, 39.39, 27.191], [19.75, 42.75, 16.75], [21.25, 42.75, 15.25], [24.25, 42.75, 15.25], [40.952, 38.595, 15.69]], planned_length: 37.5962, driven_length: 36.6289, optimal_time: 12.2096, step_limit: 74, oracle_steps: 45, min_clearance: 2.7465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5225, average_visibility: 6.7031, dispersion: 1.1447, characteristic_dimension: 6.7237, tortuosity: 1.1112, trap_depth: 0.0176, score: 0.2939}
  - name: wall_hole-hard-003
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 76
    start: {position: [8.193, 19.263, 29.89], heading: 0.756, pitch: 0.0}
    target: {center: [29.14, 44.921, 25.483], radius: 2.0}
    obstacles:
      - {center: [1.298, 46.418, 29.951], radius: 3.0}
      - {center: [3.001, 44.501, 26.881], radius: 3.0}
      - {center: [4.704, 42.583, 23.811], radius: 3.0}
      - {center: [6.407, 40.666, 20.742], radius: 3.0}
      - {center: [8.11, 38.748, 17.672], radius: 3.0}
      - {center: [9.813, 36.831, 14.602], radius: 3.0}
      - {center: [11.516, 34.913, 11.533], radius: 3.0}
      - {center: [13.219, 32.996, 8.463], radius: 3.0}
      - {center: [14.922, 31.078, 5.393], radius: 3.0}
      - {center: [3.908, 44.719, 32.46], radius: 3.0}
      - {center: [5.611, 42.801, 29.391], radius: 3.0}
      - {center: [7.314, 40.884, 26.321], radius: 3.0}
      - {center: [9.017, 38.966, 23.251], radius: 3.0}
      - {center: [15.829, 31.296, 10.973], radius: 3.0}
      - {center: [17.532, 29.379, 7.903], radius: 3.0}
      - {center: [6.518, 43.019, 34.97], radius: 3.0}
      - {center: [8.221, 41.101, 31.901], radius: 3.0}
      - {center: [9.924, 39.184, 28.831], radius: 3.0}
      - {center: [11.627, 37.266, 25.761], radius: 3.0}
      - {center: [16.736, 31.514, 16.552], radius: 3.0}
      - {center: [18.439, 29.596, 13.482], radius: 3.0}
      - {center: [20.142, 27.679, 10.413], radius: 3.0}
      - {center: [9.128, 41.319, 37.48], radius: 3.0}
      - {center: [10.831, 39.401, 34.41], radius: 3.0}
      - {center: [12.534, 37.484, 31.341], radius: 3.0}
      - {center: [14.237, 35.566, 28.271], radius: 3.0}
      - {center: [15.94, 33.649, 25.201], radius: 3.0}
      - {center: [17.643, 31.731, 22.132], radius: 3.0}
      - {center: [19.346, 29.814, 19.062], radius: 3.0}
      - {center: [21.049, 27.896, 15.992], radius: 3.0}
      - {center: [22.752, 25.979, 12.923], radius: 3.0}
      - {center: [11.738, 39.619, 39.99], radius: 3.0}
      - {center: [13.441, 37.702, 36.92], radius: 3.0}
      - {center: [15.144, 35.784, 33.85], radius: 3.0}
      - {center: [16.847, 33.867, 30.781], radius: 3.0}
      - {center: [18.55, 31.949, 27.711], radius: 3.0}
      - {center: [20.253, 30.032, 24.641], radius: 3.0}
      - {center: [21.956, 28.114, 21.572], radius: 3.0}
      - {center: [23.659, 26.197, 18.502], radius: 3.0}
      - {center: [25.362, 24.279, 15.432], radius: 3.0}
      - {center: [14.348, 37.919, 42.499], radius: 3.0}
      - {center: [16.051, 36.002, 39.43], radius: 3.0}
      - {center: [17.754, 34.084, 36.36], radius: 3.0}
      - {center: [19.457, 32.167, 33.29], radius: 3.0}
      - {center: [21.16, 30.249, 30.221], radius: 3.0}
      - {center: [22.863, 28.332, 27.151], radius: 3.0}
      - {center: [24.566, 26.414, 24.081], radius: 3.0}
      - {center: [26.269, 24.497, 21.012], radius: 3.0}
      - {center: [27.972, 22.579, 17.942], radius: 3.0}
      - {center: [16.958, 36.22, 45.009], radius: 3.0}
      - {center: [18.661, 34.302, 41.94], radius: 3.0}
      - {center: [20.364, 32.385, 38.87], radius: 3.0}
      - {center: [22.067, 30.467, 35.8], radius: 3.0}
      - {center: [23.77, 28.55, 32.731], radius: 3.0}
      - {center: [25.473, 26.632, 29.661], radius: 3.0}
      - {center: [27.176, 24.715, 26.591], radius: 3.0}
      - {center: [28.879, 22.797, 23.522], radius: 3.0}
      - {center: [30.582, 20.88, 20.452], radius: 3.0}
      - {center: [19.568, 34.52, 47.519], radius: 3.0}
      - {center: [21.271, 32.602, 44.449], radius: 3.0}
      - {center: [22.974, 30.685, 41.38], radius: 3.0}
      - {center: [24.677, 28.767, 38.31], radius: 3.0}
      - {center: [26.38, 26.85, 35.24], radius: 3.0}
      - {center: [28.083, 24.932, 32.171], radius: 3.0}
      - {center: [29.786, 23.015, 29.101], radius: 3.0}
      - {center: [31.489, 21.097, 26.031], radius: 3.0}
      - {center: [33.192, 19.18, 22.962], radius: 3.0}
      - {center: [23.881, 30.903, 46.959], radius: 3.0}
      - {center: [25.584, 28.985, 43.889], radius: 3.0}
      - {center: [27.287, 27.068, 40.82], radius: 3.0}
      - {center: [28.99, 25.15, 37.75], radius: 3.0}
      - {center: [30.693, 23.233, 34.68], radius: 3.0}
      - {center: [32.396, 21.315, 31.611], radius: 3.0}
      - {center: [34.099, 19.398, 28.541], radius: 3.0}
      - {center: [35.802, 17.48, 25.471], radius: 3.0}
    oracle: {waypoints: [[8.193, 19.263, 29.89], [12.25, 33.75, 20.75], [14.25, 35.75, 20.25], [15.75, 37.25, 20.75], [29.14, 44.921, 25.483]], planned_length: 38.7961, driven_length: 37.8624, optimal_time: 12.6208, step_limit: 76, oracle_steps: 44, min_clearance: 2.7694, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5199, average_visibility: 6.6944, dispersion: 1.6008, characteristic_dimension: 7.4266, tortuosity: 1.1611, trap_depth: 0.8207, score: 0.3186}
  - name: wall_hole-hard-004
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [19.814, 38.504, 31.74], heading: -1.212, pitch: 0.0}
    target: {center: [42.682, 15.951, 39.674], radius: 2.0}
    obstacles:
      - {center: [36.567, 23.433, 14.017], radius: 3.0}
      - {center: [34.032, 21.783, 16.635], radius: 3.0}
      - {center: [31.497, 20.134, 19.252], radius: 3.0}
      - {center: [28.962, 18.484, 21.87], radius: 3.0}
      - {center: [26.426, 16.834, 24.488], radius: 3.0}
      - {center: [23.891, 15.185, 27.105], radius: 3.0}
      - {center: [21.356, 13.535, 29.723], radius: 3.0}
      - {center: [18.821, 11.886, 32.34], radius: 3.0}
      - {center: [16.286, 10.236, 34.958], radius: 3.0}
      - {center: [37.956, 25.85, 16.886], radius: 3.0}
      - {center: [35.421, 24.201, 19.503], radius: 3.0}
      - {center: [32.886, 22.551, 22.121], radius: 3.0}
      - {center: [30.35, 20.901, 24.738], radius: 3.0}
      - {center: [27.815, 19.252, 27.356], radius: 3.0}
      - {center: [25.28, 17.602, 29.974], radius: 3.0}
      - {center: [22.745, 15.952, 32.591], radius: 3.0}
      - {center: [20.21, 14.303, 35.209], radius: 3.0}
      - {center: [17.675, 12.653, 37.827], radius: 3.0}
      - {center: [39.345, 28.268, 19.754], radius: 3.0}
      - {center: [36.81, 26.618, 22.372], radius: 3.0}
      - {center: [34.274, 24.968, 24.989], radius: 3.0}
      - {center: [31.739, 23.319, 27.607], radius: 3.0}
      - {center: [29.204, 21.669, 30.225], radius: 3.0}
      - {center: [26.669, 20.019, 32.842], radius: 3.0}
      - {center: [24.134, 18.37, 35.46], radius: 3.0}
      - {center: [21.599, 16.72, 38.077], radius: 3.0}
      - {center: [19.064, 15.07, 40.695], radius: 3.0}
      - {center: [40.733, 30.685, 22.623], radius: 3.0}
      - {center: [38.198, 29.035, 25.24], radius: 3.0}
      - {center: [35.663, 27.385, 27.858], radius: 3.0}
      - {center: [33.128, 25.736, 30.475], radius: 3.0}
      - {center: [30.593, 24.086, 33.093], radius: 3.0}
      - {center: [28.058, 22.437, 35.711], radius: 3.0}
      - {center: [25.523, 20.787, 38.328], radius: 3.0}
      - {center: [22.988, 19.137, 40.946], radius: 3.0}
      - {center: [20.453, 17.488, 43.563], radius: 3.0}
      - {center: [42.122, 33.102, 25.491], radius: 3.0}
      - {center: [34.517, 28.153, 33.344], radius: 3.0}
      - {center: [31.982, 26.503, 35.961], radius: 3.0}
      - {center: [29.447, 24.854, 38.579], radius: 3.0}
      - {center: [26.912, 23.204, 41.197], radius: 3.0}
      - {center: [24.377, 21.555, 43.814], radius: 3.0}
      - {center: [21.842, 19.905, 46.432], radius: 3.0}
      - {center: [43.511, 35.519, 28.359], radius: 3.0}
      - {center: [35.906, 30.57, 36.212], radius: 3.0}
      - {center: [33.371, 28.921, 38.83], radius: 3.0}
      - {center: [30.836, 27.271, 41.448], radius: 3.0}
      - {center: [28.301, 25.621, 44.065], radius: 3.0}
      - {center: [25.765, 23.972, 46.683], radius: 3.0}
      - {center: [23.23, 22.322, 49.3], radius: 3.0}
      - {center: [44.9, 37.937, 31.228], radius: 3.0}
      - {center: [42.365, 36.287, 33.845], radius: 3.0}
      - {center: [39.83, 34.637, 36.463], radius: 3.0}
      - {center: [37.295, 32.988, 39.081], radius: 3.0}
      - {center: [34.76, 31.338, 41.698], radius: 3.0}
      - {center: [32.225, 29.688, 44.316], radius: 3.0}
      - {center: [29.689, 28.039, 46.934], radius: 3.0}
      - {center: [27.154, 26.389, 49.551], radius: 3.0}
      - {center: [46.289, 40.354, 34.096], radius: 3.0}
      - {center: [43.754, 38.704, 36.714], radius: 3.0}
      - {center: [41.219, 37.054, 39.332], radius: 3.0}
      - {center: [38.684, 35.405, 41.949], radius: 3.0}
      - {center: [36.149, 33.755, 44.567], radius: 3.0}
      - {center: [33.613, 32.106, 47.184], radius: 3.0}
      - {center: [31.078, 30.456, 49.802], radius: 3.0}
      - {center: [47.678, 42.771, 36.965], radius: 3.0}
      - {center: [45.143, 41.121, 39.582], radius: 3.0}
      - {center: [42.608, 39.472, 42.2], radius: 3.0}
      - {center: [40.072, 37.822, 44.818], radius: 3.0}
      - {center: [37.537, 36.172, 47.435], radius: 3.0}
    oracle: {waypoints: [[19.814, 38.504, 31.74], [37.25, 32.75, 31.25], [38.75, 31.25, 31.25], [42.75, 27.25, 35.25], [42.682, 15.951, 39.674]], planned_length: 39.5514, driven_length: 38.9392, optimal_time: 12.9797, step_limit: 78, oracle_steps: 46, min_clearance: 2.543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5285, average_visibility: 6.694, dispersion: 1.3708, characteristic_dimension: 6.9942, tortuosity: 1.1955, trap_depth: 0.6538, score: 0.3203}
  - name: wall_hole-hard-005
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 110
    start: {position: [43.045, 35.539, 36.533], heading: -1.443, pitch: 0.0}
    target: {center: [32.774, 7.279, 44.655], radius: 2.0}
    obstacles:
      - {center: [23.325, 22.344, 23.311], radius: 3.0}
      - {center: [23.241, 23.477, 27.146], radius: 3.0}
      - {center: [23.157, 24.61, 30.981], radius: 3.0}
      - {center: [23.073, 25.743, 34.817], radius: 3.0}
      - {center: [22.988, 26.876, 38.652], radius: 3.0}
      - {center: [22.904, 28.009, 42.487], radius: 3.0}
      - {center: [22.82, 29.142, 46.323], radius: 3.0}
      - {center: [27.1, 21.102, 23.761], radius: 3.0}
      - {center: [27.016, 22.234, 27.596], radius: 3.0}
      - {center: [26.932, 23.367, 31.431], radius: 3.0}
      - {center: [26.848, 24.5, 35.267], radius: 3.0}
      - {center: [26.764, 25.633, 39.102], radius: 3.0}
      - {center: [26.68, 26.766, 42.937], radius: 3.0}
      - {center: [26.595, 27.899, 46.772], radius: 3.0}
      - {center: [30.876, 19.859, 24.211], radius: 3.0}
      - {center: [30.791, 20.992, 28.046], radius: 3.0}
      - {center: [30.707, 22.124, 31.881], radius: 3.0}
      - {center: [30.623, 23.257, 35.717], radius: 3.0}
      - {center: [30.539, 24.39, 39.552], radius: 3.0}
      - {center: [30.455, 25.523, 43.387], radius: 3.0}
      - {center: [30.371, 26.656, 47.222], radius: 3.0}
      - {center: [34.651, 18.616, 24.661], radius: 3.0}
      - {center: [34.567, 19.749, 28.496], radius: 3.0}
      - {center: [34.483, 20.881, 32.331], radius: 3.0}
      - {center: [34.398, 22.014, 36.166], radius: 3.0}
      - {center: [34.314, 23.147, 40.002], radius: 3.0}
      - {center: [34.23, 24.28, 43.837], radius: 3.0}
      - {center: [38.426, 17.373, 25.11], radius: 3.0}
      - {center: [38.342, 18.506, 28.946], radius: 3.0}
      - {center: [38.258, 19.639, 32.781], radius: 3.0}
      - {center: [38.174, 20.771, 36.616], radius: 3.0}
      - {center: [38.09, 21.904, 40.452], radius: 3.0}
      - {center: [38.005, 23.037, 44.287], radius: 3.0}
      - {center: [42.201, 16.13, 25.56], radius: 3.0}
      - {center: [42.117, 17.263, 29.396], radius: 3.0}
      - {center: [42.033, 18.396, 33.231], radius: 3.0}
      - {center: [41.949, 19.529, 37.066], radius: 3.0}
      - {center: [41.865, 20.661, 40.902], radius: 3.0}
      - {center: [41.781, 21.794, 44.737], radius: 3.0}
      - {center: [41.697, 22.927, 48.572], radius: 3.0}
      - {center: [45.977, 14.887, 26.01], radius: 3.0}
      - {center: [45.893, 16.02, 29.846], radius: 3.0}
      - {center: [45.808, 17.153, 33.681], radius: 3.0}
      - {center: [45.724, 18.286, 37.516], radius: 3.0}
      - {center: [45.64, 19.419, 41.352], radius: 3.0}
      - {center: [45.556, 20.551, 45.187], radius: 3.0}
      - {center: [45.472, 21.684, 49.022], radius: 3.0}
      - {center: [49.752, 13.644, 26.46], radius: 3.0}
      - {center: [49.668, 14.777, 30.296], radius: 3.0}
      - {center: [49.584, 15.91, 34.131], radius: 3.0}
      - {center: [49.5, 17.043, 37.966], radius: 3.0}
      - {center: [49.415, 18.176, 41.802], radius: 3.0}
      - {center: [49.331, 19.308, 45.637], radius: 3.0}
      - {center: [49.247, 20.441, 49.472], radius: 3.0}
    oracle: {waypoints: [[43.045, 35.539, 36.533], [20.25, 31.75, 36.75], [17.75, 28.75, 36.75], [17.75, 24.75, 36.75], [19.25, 22.75, 38.25], [32.774, 7.279, 44.655]], planned_length: 55.4532, driven_length: 54.9132, optimal_time: 18.3044, step_limit: 110, oracle_steps: 64, min_clearance: 2.6089, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5378, average_visibility: 6.8141, dispersion: 0.8879, characteristic_dimension: 9.5759, tortuosity: 1.7804, trap_depth: 0.5128, score: 0.3104}
  - name: wall_hole-hard-006
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 81
    start: {position: [26.83, 6.353, 19.963], heading: 2.171, pitch: 0.0}
    target: {center: [18.577, 36.908, 31.007], radius: 2.0}
    obstacles:
      - {center: [22.098, 13.877, 46.734], radius: 3.0}
      - {center: [19.431, 14.226, 43.774], radius: 3.0}
      - {center: [16.764, 14.576, 40.813], radius: 3.0}
      - {center: [14.096, 14.925, 37.853], radius: 3.0}
      - {center: [11.429, 15.275, 34.893], radius: 3.0}
      - {center: [8.762, 15.624, 31.932], radius: 3.0}
      - {center: [6.095, 15.974, 28.972], radius: 3.0}
      - {center: [3.427, 16.323, 26.012], radius: 3.0}
      - {center: [0.76, 16.673, 23.051], radius: 3.0}
      - {center: [24.912, 15.484, 44.389], radius: 3.0}
      - {center: [22.244, 15.834, 41.428], radius: 3.0}
      - {center: [19.577, 16.183, 38.468], radius: 3.0}
      - {center: [16.91, 16.533, 35.508], radius: 3.0}
      - {center: [14.243, 16.882, 32.547], radius: 3.0}
      - {center: [11.575, 17.232, 29.587], radius: 3.0}
      - {center: [8.908, 17.581, 26.627], radius: 3.0}
      - {center: [6.241, 17.931, 23.666], radius: 3.0}
      - {center: [3.574, 18.28, 20.706], radius: 3.0}
      - {center: [27.725, 17.092, 42.044], radius: 3.0}
      - {center: [25.058, 17.441, 39.083], radius: 3.0}
      - {center: [22.391, 17.791, 36.123], radius: 3.0}
      - {center: [19.723, 18.14, 33.163], radius: 3.0}
      - {center: [17.056, 18.49, 30.202], radius: 3.0}
      - {center: [14.389, 18.839, 27.242], radius: 3.0}
      - {center: [11.722, 19.189, 24.282], radius: 3.0}
      - {center: [9.054, 19.538, 21.321], radius: 3.0}
      - {center: [6.387, 19.888, 18.361], radius: 3.0}
      - {center: [30.539, 18.699, 39.698], radius: 3.0}
      - {center: [27.871, 19.049, 36.738], radius: 3.0}
      - {center: [25.204, 19.398, 33.778], radius: 3.0}
      - {center: [22.537, 19.748, 30.817], radius: 3.0}
      - {center: [19.87, 20.097, 27.857], radius: 3.0}
      - {center: [17.202, 20.447, 24.897], radius: 3.0}
      - {center: [14.535, 20.796, 21.936], radius: 3.0}
      - {center: [11.868, 21.146, 18.976], radius: 3.0}
      - {center: [9.201, 21.495, 16.016], radius: 3.0}
      - {center: [33.352, 20.307, 37.353], radius: 3.0}
      - {center: [30.685, 20.656, 34.393], radius: 3.0}
      - {center: [28.018, 21.006, 31.433], radius: 3.0}
      - {center: [25.35, 21.356, 28.472], radius: 3.0}
      - {center: [22.683, 21.705, 25.512], radius: 3.0}
      - {center: [20.016, 22.055, 22.552], radius: 3.0}
      - {center: [17.349, 22.404, 19.591], radius: 3.0}
      - {center: [14.681, 22.754, 16.631], radius: 3.0}
      - {center: [12.014, 23.103, 13.671], radius: 3.0}
      - {center: [36.166, 21.915, 35.008], radius: 3.0}
      - {center: [33.498, 22.264, 32.048], radius: 3.0}
      - {center: [30.831, 22.614, 29.087], radius: 3.0}
      - {center: [28.164, 22.963, 26.127], radius: 3.0}
      - {center: [25.497, 23.313, 23.167], radius: 3.0}
      - {center: [22.829, 23.662, 20.206], radius: 3.0}
      - {center: [20.162, 24.012, 17.246], radius: 3.0}
      - {center: [17.495, 24.361, 14.286], radius: 3.0}
      - {center: [14.828, 24.711, 11.325], radius: 3.0}
      - {center: [38.979, 23.522, 32.663], radius: 3.0}
      - {center: [36.312, 23.872, 29.702], radius: 3.0}
      - {center: [33.645, 24.221, 26.742], radius: 3.0}
      - {center: [30.977, 24.571, 23.782], radius: 3.0}
      - {center: [28.31, 24.92, 20.821], radius: 3.0}
      - {center: [20.308, 25.969, 11.94], radius: 3.0}
      - {center: [17.641, 26.318, 8.98], radius: 3.0}
      - {center: [41.793, 25.13, 30.318], radius: 3.0}
      - {center: [39.125, 25.479, 27.357], radius: 3.0}
      - {center: [36.458, 25.829, 24.397], radius: 3.0}
      - {center: [33.791, 26.178, 21.437], radius: 3.0}
      - {center: [23.122, 27.576, 9.595], radius: 3.0}
      - {center: [20.455, 27.926, 6.635], radius: 3.0}
      - {center: [44.606, 26.737, 27.972], radius: 3.0}
      - {center: [41.939, 27.087, 25.012], radius: 3.0}
      - {center: [39.272, 27.436, 22.052], radius: 3.0}
      - {center: [36.604, 27.786, 19.091], radius: 3.0}
      - {center: [33.937, 28.135, 16.131], radius: 3.0}
      - {center: [31.27, 28.485, 13.171], radius: 3.0}
      - {center: [28.603, 28.834, 10.21], radius: 3.0}
      - {center: [25.935, 29.184, 7.25], radius: 3.0}
      - {center: [23.268, 29.533, 4.29], radius: 3.0}
    oracle: {waypoints: [[26.83, 6.353, 19.963], [26.25, 23.75, 15.75], [25.75, 26.25, 15.75], [23.75, 31.75, 21.25], [18.577, 36.908, 31.007]], planned_length: 40.6786, driven_length: 40.2298, optimal_time: 13.4099, step_limit: 81, oracle_steps: 46, min_clearance: 2.6321, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.7315, dispersion: 1.252, characteristic_dimension: 6.9908, tortuosity: 1.2135, trap_depth: 0.4216, score: 0.3142}
  - name: wall_hole-hard-007
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 83
    start: {position: [33.293, 8.772, 36.654], heading: 2.182, pitch: 0.0}
    target: {center: [22.919, 40.844, 44.356], radius: 2.0}
    obstacles:
      - {center: [45.394, 34.717, 29.667], radius: 3.0}
      - {center: [44.706, 33.588, 33.442], radius: 3.0}
      - {center: [44.018, 32.458, 37.217], radius: 3.0}
      - {center: [43.33, 31.329, 40.992], radius: 3.0}
      - {center: [42.642, 30.2, 44.767], radius: 3.0}
      - {center: [41.953, 29.071, 48.542], radius: 3.0}
      - {center: [41.641, 33.737, 28.69], radius: 3.0}
      - {center: [40.952, 32.608, 32.465], radius: 3.0}
      - {center: [40.264, 31.479, 36.24], radius: 3.0}
      - {center: [39.576, 30.35, 40.015], radius: 3.0}
      - {center: [38.888, 29.221, 43.79], radius: 3.0}
      - {center: [38.2, 28.092, 47.565], radius: 3.0}
      - {center: [37.887, 32.758, 27.713], radius: 3.0}
      - {center: [37.199, 31.629, 31.488], radius: 3.0}
      - {center: [36.511, 30.5, 35.263], radius: 3.0}
      - {center: [35.823, 29.371, 39.038], radius: 3.0}
      - {center: [35.135, 28.241, 42.813], radius: 3.0}
      - {center: [34.447, 27.112, 46.588], radius: 3.0}
      - {center: [34.134, 31.779, 26.736], radius: 3.0}
      - {center: [33.446, 30.649, 30.511], radius: 3.0}
      - {center: [32.758, 29.52, 34.286], radius: 3.0}
      - {center: [32.07, 28.391, 38.061], radius: 3.0}
      - {center: [31.382, 27.262, 41.836], radius: 3.0}
      - {center: [30.694, 26.133, 45.611], radius: 3.0}
      - {center: [30.006, 25.004, 49.386], radius: 3.0}
      - {center: [30.381, 30.799, 25.759], radius: 3.0}
      - {center: [29.693, 29.67, 29.534], radius: 3.0}
      - {center: [29.005, 28.541, 33.309], radius: 3.0}
      - {center: [28.317, 27.412, 37.084], radius: 3.0}
      - {center: [27.629, 26.283, 40.859], radius: 3.0}
      - {center: [26.941, 25.153, 44.634], radius: 3.0}
      - {center: [26.253, 24.024, 48.41], radius: 3.0}
      - {center: [26.628, 29.82, 24.782], radius: 3.0}
      - {center: [25.94, 28.691, 28.557], radius: 3.0}
      - {center: [25.252, 27.562, 32.332], radius: 3.0}
      - {center: [24.564, 26.432, 36.107], radius: 3.0}
      - {center: [23.876, 25.303, 39.882], radius: 3.0}
      - {center: [23.188, 24.174, 43.657], radius: 3.0}
      - {center: [22.5, 23.045, 47.433], radius: 3.0}
      - {center: [22.875, 28.841, 23.805], radius: 3.0}
      - {center: [22.187, 27.711, 27.58], radius: 3.0}
      - {center: [21.499, 26.582, 31.355], radius: 3.0}
      - {center: [20.81, 25.453, 35.13], radius: 3.0}
      - {center: [20.122, 24.324, 38.905], radius: 3.0}
      - {center: [19.121, 27.861, 22.828], radius: 3.0}
      - {center: [18.433, 26.732, 26.603], radius: 3.0}
      - {center: [17.745, 25.603, 30.378], radius: 3.0}
      - {center: [17.057, 24.474, 34.153], radius: 3.0}
      - {center: [16.369, 23.345, 37.928], radius: 3.0}
      - {center: [14.305, 19.957, 49.254], radius: 3.0}
      - {center: [15.368, 26.882, 21.851], radius: 3.0}
      - {center: [14.68, 25.753, 25.626], radius: 3.0}
      - {center: [13.992, 24.624, 29.401], radius: 3.0}
      - {center: [13.304, 23.494, 33.176], radius: 3.0}
      - {center: [12.616, 22.365, 36.951], radius: 3.0}
      - {center: [11.928, 21.236, 40.726], radius: 3.0}
      - {center: [11.24, 20.107, 44.502], radius: 3.0}
      - {center: [10.552, 18.978, 48.277], radius: 3.0}
    oracle: {waypoints: [[33.293, 8.772, 36.654], [19.25, 20.25, 43.75], [17.75, 22.25, 44.25], [17.75, 26.25, 44.75], [22.919, 40.844, 44.356]], planned_length: 41.5437, driven_length: 41.0337, optimal_time: 13.6779, step_limit: 83, oracle_steps: 45, min_clearance: 2.5688, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.6489, dispersion: 1.7024, characteristic_dimension: 6.7227, tortuosity: 1.2015, trap_depth: 0.043, score: 0.3194}
  - name: wall_hole-hard-008
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [43.566, 17.108, 40.126], heading: -2.876, pitch: 0.0}
    target: {center: [10.693, 8.98, 41.894], radius: 2.0}
    obstacles:
      - {center: [32.139, 1.292, 47.91], radius: 3.0}
      - {center: [31.86, 1.558, 43.929], radius: 3.0}
      - {center: [31.58, 1.824, 39.947], radius: 3.0}
      - {center: [31.3, 2.09, 35.966], radius: 3.0}
      - {center: [31.02, 2.357, 31.985], radius: 3.0}
      - {center: [30.74, 2.623, 28.003], radius: 3.0}
      - {center: [30.46, 2.889, 24.022], radius: 3.0}
      - {center: [31.199, 5.166, 48.235], radius: 3.0}
      - {center: [30.919, 5.432, 44.254], radius: 3.0}
      - {center: [30.639, 5.699, 40.272], radius: 3.0}
      - {center: [30.359, 5.965, 36.291], radius: 3.0}
      - {center: [30.079, 6.231, 32.31], radius: 3.0}
      - {center: [29.8, 6.497, 28.329], radius: 3.0}
      - {center: [29.52, 6.763, 24.347], radius: 3.0}
      - {center: [30.258, 9.04, 48.56], radius: 3.0}
      - {center: [29.979, 9.307, 44.579], radius: 3.0}
      - {center: [29.699, 9.573, 40.598], radius: 3.0}
      - {center: [29.419, 9.839, 36.616], radius: 3.0}
      - {center: [28.579, 10.637, 24.672], radius: 3.0}
      - {center: [29.318, 12.915, 48.885], radius: 3.0}
      - {center: [29.038, 13.181, 44.904], radius: 3.0}
      - {center: [28.758, 13.447, 40.923], radius: 3.0}
      - {center: [28.478, 13.713, 36.941], radius: 3.0}
      - {center: [27.639, 14.512, 24.997], radius: 3.0}
      - {center: [28.378, 16.789, 49.21], radius: 3.0}
      - {center: [28.098, 17.055, 45.229], radius: 3.0}
      - {center: [27.818, 17.321, 41.248], radius: 3.0}
      - {center: [27.538, 17.587, 37.266], radius: 3.0}
      - {center: [27.258, 17.854, 33.285], radius: 3.0}
      - {center: [26.978, 18.12, 29.304], radius: 3.0}
      - {center: [26.698, 18.386, 25.323], radius: 3.0}
      - {center: [27.437, 20.663, 49.535], radius: 3.0}
      - {center: [27.157, 20.929, 45.554], radius: 3.0}
      - {center: [26.877, 21.196, 41.573], radius: 3.0}
      - {center: [26.597, 21.462, 37.592], radius: 3.0}
      - {center: [26.318, 21.728, 33.61], radius: 3.0}
      - {center: [26.038, 21.994, 29.629], radius: 3.0}
      - {center: [25.758, 22.26, 25.648], radius: 3.0}
      - {center: [26.497, 24.537, 49.861], radius: 3.0}
      - {center: [26.217, 24.804, 45.879], radius: 3.0}
      - {center: [25.937, 25.07, 41.898], radius: 3.0}
      - {center: [25.657, 25.336, 37.917], radius: 3.0}
      - {center: [25.377, 25.602, 33.935], radius: 3.0}
      - {center: [25.097, 25.868, 29.954], radius: 3.0}
      - {center: [24.817, 26.134, 25.973], radius: 3.0}
      - {center: [25.276, 28.678, 46.204], radius: 3.0}
      - {center: [24.996, 28.944, 42.223], radius: 3.0}
      - {center: [24.716, 29.21, 38.242], radius: 3.0}
      - {center: [24.437, 29.476, 34.26], radius: 3.0}
      - {center: [24.157, 29.742, 30.279], radius: 3.0}
      - {center: [23.877, 30.009, 26.298], radius: 3.0}
    oracle: {waypoints: [[43.566, 17.108, 40.126], [29.75, 12.25, 31.25], [26.75, 11.75, 31.75], [10.693, 8.98, 41.894]], planned_length: 39.401, driven_length: 38.7197, optimal_time: 12.9066, step_limit: 78, oracle_steps: 46, min_clearance: 2.8704, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5392, average_visibility: 6.6673, dispersion: 1.3082, characteristic_dimension: 6.8016, tortuosity: 1.162, trap_depth: 0.0436, score: 0.3037}
  - name: wall_hole-hard-009
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 79
    start: {position: [22.811, 41.223, 43.515], heading: -1.891, pitch: 0.0}
    target: {center: [16.82, 7.094, 40.171], radius: 2.0}
    obstacles:
      - {center: [36.225, 22.588, 49.067], radius: 3.0}
      - {center: [36.064, 23.005, 45.092], radius: 3.0}
      - {center: [35.904, 23.423, 41.117], radius: 3.0}
      - {center: [35.744, 23.84, 37.142], radius: 3.0}
      - {center: [35.583, 24.258, 33.167], radius: 3.0}
      - {center: [35.423, 24.676, 29.192], radius: 3.0}
      - {center: [35.263, 25.093, 25.218], radius: 3.0}
      - {center: [32.288, 23.256, 49.296], radius: 3.0}
      - {center: [32.127, 23.674, 45.321], radius: 3.0}
      - {center: [31.967, 24.091, 41.346], radius: 3.0}
      - {center: [31.807, 24.509, 37.371], radius: 3.0}
      - {center: [31.646, 24.927, 33.396], radius: 3.0}
      - {center: [31.486, 25.344, 29.421], radius: 3.0}
      - {center: [31.326, 25.762, 25.447], radius: 3.0}
      - {center: [28.351, 23.925, 49.525], radius: 3.0}
      - {center: [28.19, 24.343, 45.55], radius: 3.0}
      - {center: [28.03, 24.76, 41.575], radius: 3.0}
      - {center: [27.869, 25.178, 37.6], radius: 3.0}
      - {center: [27.709, 25.595, 33.625], radius: 3.0}
      - {center: [27.549, 26.013, 29.651], radius: 3.0}
      - {center: [27.388, 26.431, 25.676], radius: 3.0}
      - {center: [24.413, 24.594, 49.754], radius: 3.0}
      - {center: [24.253, 25.011, 45.779], radius: 3.0}
      - {center: [24.093, 25.429, 41.804], radius: 3.0}
      - {center: [23.932, 25.847, 37.829], radius: 3.0}
      - {center: [23.772, 26.264, 33.855], radius: 3.0}
      - {center: [23.612, 26.682, 29.88], radius: 3.0}
      - {center: [23.451, 27.099, 25.905], radius: 3.0}
      - {center: [20.476, 25.262, 49.983], radius: 3.0}
      - {center: [20.316, 25.68, 46.008], radius: 3.0}
      - {center: [20.156, 26.098, 42.033], radius: 3.0}
      - {center: [19.995, 26.515, 38.058], radius: 3.0}
      - {center: [19.835, 26.933, 34.084], radius: 3.0}
      - {center: [19.675, 27.35, 30.109], radius: 3.0}
      - {center: [19.514, 27.768, 26.134], radius: 3.0}
      - {center: [16.379, 26.349, 46.237], radius: 3.0}
      - {center: [16.219, 26.766, 42.262], radius: 3.0}
      - {center: [16.058, 27.184, 38.288], radius: 3.0}
      - {center: [15.898, 27.602, 34.313], radius: 3.0}
      - {center: [15.738, 28.019, 30.338], radius: 3.0}
      - {center: [15.577, 28.437, 26.363], radius: 3.0}
      - {center: [12.121, 27.853, 38.517], radius: 3.0}
      - {center: [11.961, 28.27, 34.542], radius: 3.0}
      - {center: [11.801, 28.688, 30.567], radius: 3.0}
      - {center: [11.64, 29.105, 26.592], radius: 3.0}
      - {center: [8.184, 28.521, 38.746], radius: 3.0}
      - {center: [8.024, 28.939, 34.771], radius: 3.0}
      - {center: [7.864, 29.357, 30.796], radius: 3.0}
      - {center: [7.703, 29.774, 26.821], radius: 3.0}
      - {center: [4.568, 28.355, 46.925], radius: 3.0}
      - {center: [4.408, 28.772, 42.95], radius: 3.0}
      - {center: [4.247, 29.19, 38.975], radius: 3.0}
      - {center: [4.087, 29.608, 35.0], radius: 3.0}
      - {center: [3.927, 30.025, 31.025], radius: 3.0}
      - {center: [3.766, 30.443, 27.05], radius: 3.0}
    oracle: {waypoints: [[22.811, 41.223, 43.515], [11.25, 29.25, 44.25], [10.75, 25.75, 44.25], [16.82, 7.094, 40.171]], planned_length: 40.2336, driven_length: 39.211, optimal_time: 13.0703, step_limit: 79, oracle_steps: 42, min_clearance: 2.4482, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6333, average_visibility: 6.696, dispersion: 1.823, characteristic_dimension: 6.7724, tortuosity: 1.1557, trap_depth: 0.1417, score: 0.3129}
  - name: wall_hole-hard-010
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 86
    start: {position: [13.436, 34.103, 32.544], heading: -0.977, pitch: 0.0}
    target: {center: [42.079, 13.507, 30.522], radius: 2.0}
    obstacles:
      - {center: [41.767, 39.485, 40.07], radius: 3.0}
      - {center: [40.701, 38.364, 36.381], radius: 3.0}
      - {center: [39.634, 37.243, 32.693], radius: 3.0}
      - {center: [38.568, 36.122, 29.004], radius: 3.0}
      - {center: [36.436, 33.881, 21.626], radius: 3.0}
      - {center: [35.369, 32.76, 17.937], radius: 3.0}
      - {center: [34.303, 31.64, 14.249], radius: 3.0}
      - {center: [33.237, 30.519, 10.56], radius: 3.0}
      - {center: [39.681, 36.433, 41.6], radius: 3.0}
      - {center: [38.615, 35.313, 37.911], radius: 3.0}
      - {center: [37.548, 34.192, 34.222], radius: 3.0}
      - {center: [33.284, 29.709, 19.467], radius: 3.0}
      - {center: [32.217, 28.589, 15.779], radius: 3.0}
      - {center: [31.151, 27.468, 12.09], radius: 3.0}
      - {center: [37.595, 33.382, 43.13], radius: 3.0}
      - {center: [36.529, 32.262, 39.441], radius: 3.0}
      - {center: [35.463, 31.141, 35.752], radius: 3.0}
      - {center: [34.396, 30.02, 32.064], radius: 3.0}
      - {center: [32.264, 27.779, 24.686], radius: 3.0}
      - {center: [31.198, 26.658, 20.997], radius: 3.0}
      - {center: [30.132, 25.538, 17.308], radius: 3.0}
      - {center: [29.065, 24.417, 13.62], radius: 3.0}
      - {center: [35.509, 30.331, 44.66], radius: 3.0}
      - {center: [34.443, 29.211, 40.971], radius: 3.0}
      - {center: [33.377, 28.09, 37.282], radius: 3.0}
      - {center: [32.311, 26.969, 33.593], radius: 3.0}
      - {center: [31.244, 25.849, 29.905], radius: 3.0}
      - {center: [30.178, 24.728, 26.216], radius: 3.0}
      - {center: [29.112, 23.607, 22.527], radius: 3.0}
      - {center: [28.046, 22.486, 18.838], radius: 3.0}
      - {center: [26.979, 21.366, 15.149], radius: 3.0}
      - {center: [33.423, 27.28, 46.19], radius: 3.0}
      - {center: [32.357, 26.16, 42.501], radius: 3.0}
      - {center: [31.291, 25.039, 38.812], radius: 3.0}
      - {center: [30.225, 23.918, 35.123], radius: 3.0}
      - {center: [29.158, 22.798, 31.434], radius: 3.0}
      - {center: [28.092, 21.677, 27.746], radius: 3.0}
      - {center: [27.026, 20.556, 24.057], radius: 3.0}
      - {center: [25.96, 19.435, 20.368], radius: 3.0}
      - {center: [24.894, 18.315, 16.679], radius: 3.0}
      - {center: [31.338, 24.229, 47.719], radius: 3.0}
      - {center: [30.271, 23.109, 44.031], radius: 3.0}
      - {center: [29.205, 21.988, 40.342], radius: 3.0}
      - {center: [28.139, 20.867, 36.653], radius: 3.0}
      - {center: [27.073, 19.747, 32.964], radius: 3.0}
      - {center: [26.006, 18.626, 29.275], radius: 3.0}
      - {center: [24.94, 17.505, 25.587], radius: 3.0}
      - {center: [23.874, 16.384, 21.898], radius: 3.0}
      - {center: [22.808, 15.264, 18.209], radius: 3.0}
      - {center: [29.252, 21.178, 49.249], radius: 3.0}
      - {center: [28.185, 20.058, 45.561], radius: 3.0}
      - {center: [27.119, 18.937, 41.872], radius: 3.0}
      - {center: [26.053, 17.816, 38.183], radius: 3.0}
      - {center: [24.987, 16.696, 34.494], radius: 3.0}
      - {center: [23.921, 15.575, 30.805], radius: 3.0}
      - {center: [22.854, 14.454, 27.117], radius: 3.0}
      - {center: [21.788, 13.333, 23.428], radius: 3.0}
      - {center: [20.722, 12.213, 19.739], radius: 3.0}
      - {center: [26.1, 17.007, 47.09], radius: 3.0}
      - {center: [25.033, 15.886, 43.402], radius: 3.0}
      - {center: [23.967, 14.765, 39.713], radius: 3.0}
      - {center: [22.901, 13.645, 36.024], radius: 3.0}
      - {center: [21.835, 12.524, 32.335], radius: 3.0}
      - {center: [20.768, 11.403, 28.646], radius: 3.0}
      - {center: [19.702, 10.282, 24.958], radius: 3.0}
      - {center: [18.636, 9.162, 21.269], radius: 3.0}
      - {center: [24.014, 13.956, 48.62], radius: 3.0}
      - {center: [22.947, 12.835, 44.931], radius: 3.0}
      - {center: [21.881, 11.714, 41.243], radius: 3.0}
      - {center: [20.815, 10.593, 37.554], radius: 3.0}
      - {center: [19.749, 9.473, 33.865], radius: 3.0}
      - {center: [18.683, 8.352, 30.176], radius: 3.0}
      - {center: [17.616, 7.231, 26.487], radius: 3.0}
      - {center: [16.55, 6.111, 22.799], radius: 3.0}
    oracle: {waypoints: [[13.436, 34.103, 32.544], [33.75, 32.75, 27.25], [35.75, 31.75, 26.75], [37.75, 29.75, 27.25], [42.079, 13.507, 30.522]], planned_length: 43.3251, driven_length: 42.7753, optimal_time: 14.2584, step_limit: 86, oracle_steps: 47, min_clearance: 2.342, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5276, average_visibility: 6.7475, dispersion: 1.3448, characteristic_dimension: 5.4952, tortuosity: 1.2261, trap_depth: 0.9214, score: 0.3511}
  - name: wall_hole-hard-011
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 81
    start: {position: [6.137, 6.079, 28.949], heading: 0.732, pitch: 0.0}
    target: {center: [31.872, 23.236, 27.039], radius: 2.0}
    obstacles:
      - {center: [17.199, 20.761, 49.715], radius: 3.0}
      - {center: [15.93, 22.276, 46.237], radius: 3.0}
      - {center: [14.662, 23.792, 42.759], radius: 3.0}
      - {center: [13.394, 25.307, 39.281], radius: 3.0}
      - {center: [12.126, 26.822, 35.804], radius: 3.0}
      - {center: [10.857, 28.338, 32.326], radius: 3.0}
      - {center: [9.589, 29.853, 28.848], radius: 3.0}
      - {center: [8.321, 31.369, 25.37], radius: 3.0}
      - {center: [7.052, 32.884, 21.893], radius: 3.0}
      - {center: [19.031, 17.794, 47.754], radius: 3.0}
      - {center: [17.763, 19.31, 44.276], radius: 3.0}
      - {center: [16.494, 20.825, 40.798], radius: 3.0}
      - {center: [15.226, 22.341, 37.321], radius: 3.0}
      - {center: [13.958, 23.856, 33.843], radius: 3.0}
      - {center: [12.689, 25.372, 30.365], radius: 3.0}
      - {center: [11.421, 26.887, 26.887], radius: 3.0}
      - {center: [10.153, 28.402, 23.41], radius: 3.0}
      - {center: [8.884, 29.918, 19.932], radius: 3.0}
      - {center: [20.863, 14.828, 45.793], radius: 3.0}
      - {center: [19.595, 16.343, 42.316], radius: 3.0}
      - {center: [18.326, 17.859, 38.838], radius: 3.0}
      - {center: [17.058, 19.374, 35.36], radius: 3.0}
      - {center: [15.79, 20.89, 31.882], radius: 3.0}
      - {center: [14.521, 22.405, 28.404], radius: 3.0}
      - {center: [13.253, 23.921, 24.927], radius: 3.0}
      - {center: [11.985, 25.436, 21.449], radius: 3.0}
      - {center: [10.717, 26.952, 17.971], radius: 3.0}
      - {center: [22.695, 11.862, 43.833], radius: 3.0}
      - {center: [21.427, 13.377, 40.355], radius: 3.0}
      - {center: [20.158, 14.893, 36.877], radius: 3.0}
      - {center: [18.89, 16.408, 33.399], radius: 3.0}
      - {center: [17.622, 17.923, 29.922], radius: 3.0}
      - {center: [16.353, 19.439, 26.444], radius: 3.0}
      - {center: [15.085, 20.954, 22.966], radius: 3.0}
      - {center: [13.817, 22.47, 19.488], radius: 3.0}
      - {center: [12.549, 23.985, 16.01], radius: 3.0}
      - {center: [24.527, 8.895, 41.872], radius: 3.0}
      - {center: [23.259, 10.411, 38.394], radius: 3.0}
      - {center: [21.99, 11.926, 34.916], radius: 3.0}
      - {center: [20.722, 13.442, 31.439], radius: 3.0}
      - {center: [19.454, 14.957, 27.961], radius: 3.0}
      - {center: [18.185, 16.472, 24.483], radius: 3.0}
      - {center: [16.917, 17.988, 21.005], radius: 3.0}
      - {center: [15.649, 19.503, 17.527], radius: 3.0}
      - {center: [14.381, 21.019, 14.05], radius: 3.0}
      - {center: [26.359, 5.929, 39.911], radius: 3.0}
      - {center: [22.554, 10.475, 29.478], radius: 3.0}
      - {center: [21.286, 11.991, 26.0], radius: 3.0}
      - {center: [20.018, 13.506, 22.522], radius: 3.0}
      - {center: [18.749, 15.022, 19.045], radius: 3.0}
      - {center: [17.481, 16.537, 15.567], radius: 3.0}
      - {center: [16.213, 18.052, 12.089], radius: 3.0}
      - {center: [28.191, 2.963, 37.95], radius: 3.0}
      - {center: [24.386, 7.509, 27.517], radius: 3.0}
      - {center: [23.118, 9.024, 24.039], radius: 3.0}
      - {center: [21.85, 10.54, 20.562], radius: 3.0}
      - {center: [20.581, 12.055, 17.084], radius: 3.0}
      - {center: [19.313, 13.571, 13.606], radius: 3.0}
      - {center: [18.045, 15.086, 10.128], radius: 3.0}
      - {center: [28.755, 1.512, 32.512], radius: 3.0}
      - {center: [27.486, 3.027, 29.034], radius: 3.0}
      - {center: [26.218, 4.543, 25.556], radius: 3.0}
      - {center: [24.95, 6.058, 22.079], radius: 3.0}
      - {center: [23.682, 7.573, 18.601], radius: 3.0}
      - {center: [22.413, 9.089, 15.123], radius: 3.0}
      - {center: [21.145, 10.604, 11.645], radius: 3.0}
      - {center: [19.877, 12.12, 8.168], radius: 3.0}
      - {center: [29.319, 0.061, 27.074], radius: 3.0}
      - {center: [28.05, 1.576, 23.596], radius: 3.0}
      - {center: [26.782, 3.092, 20.118], radius: 3.0}
      - {center: [25.514, 4.607, 16.64], radius: 3.0}
      - {center: [24.245, 6.123, 13.162], radius: 3.0}
      - {center: [22.977, 7.638, 9.685], radius: 3.0}
      - {center: [21.709, 9.153, 6.207], radius: 3.0}
    oracle: {waypoints: [[6.137, 6.079, 28.949], [22.75, 6.25, 33.25], [24.75, 6.75, 33.25], [26.25, 8.25, 33.25], [31.75, 14.25, 27.25], [31.872, 23.236, 27.039]], planned_length: 40.4456, driven_length: 40.1539, optimal_time: 13.3846, step_limit: 81, oracle_steps: 49, min_clearance: 2.5626, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.518, average_visibility: 6.644, dispersion: 1.9673, characteristic_dimension: 7.0509, tortuosity: 1.3052, trap_depth: 0.7291, score: 0.3469}
  - name: wall_hole-hard-012
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [31.428, 40.049, 24.836], heading: -1.827, pitch: 0.0}
    target: {center: [11.18, 11.708, 27.215], radius: 2.0}
    obstacles:
      - {center: [10.136, 34.106, 8.092], radius: 3.0}
      - {center: [9.886, 34.617, 12.051], radius: 3.0}
      - {center: [9.635, 35.128, 16.011], radius: 3.0}
      - {center: [9.385, 35.64, 19.97], radius: 3.0}
      - {center: [9.134, 36.151, 23.929], radius: 3.0}
      - {center: [8.884, 36.662, 27.888], radius: 3.0}
      - {center: [8.633, 37.174, 31.848], radius: 3.0}
      - {center: [8.383, 37.685, 35.807], radius: 3.0}
      - {center: [8.132, 38.196, 39.766], radius: 3.0}
      - {center: [13.385, 31.826, 8.592], radius: 3.0}
      - {center: [13.135, 32.338, 12.551], radius: 3.0}
      - {center: [12.884, 32.849, 16.511], radius: 3.0}
      - {center: [12.634, 33.361, 20.47], radius: 3.0}
      - {center: [12.383, 33.872, 24.429], radius: 3.0}
      - {center: [12.133, 34.383, 28.388], radius: 3.0}
      - {center: [11.882, 34.895, 32.348], radius: 3.0}
      - {center: [11.631, 35.406, 36.307], radius: 3.0}
      - {center: [11.381, 35.917, 40.266], radius: 3.0}
      - {center: [16.634, 29.547, 9.092], radius: 3.0}
      - {center: [16.384, 30.059, 13.051], radius: 3.0}
      - {center: [16.133, 30.57, 17.01], radius: 3.0}
      - {center: [15.883, 31.081, 20.97], radius: 3.0}
      - {center: [15.632, 31.593, 24.929], radius: 3.0}
      - {center: [15.381, 32.104, 28.888], radius: 3.0}
      - {center: [15.131, 32.615, 32.848], radius: 3.0}
      - {center: [14.88, 33.127, 36.807], radius: 3.0}
      - {center: [14.63, 33.638, 40.766], radius: 3.0}
      - {center: [19.883, 27.268, 9.592], radius: 3.0}
      - {center: [19.633, 27.78, 13.551], radius: 3.0}
      - {center: [19.382, 28.291, 17.51], radius: 3.0}
      - {center: [19.131, 28.802, 21.47], radius: 3.0}
      - {center: [18.881, 29.314, 25.429], radius: 3.0}
      - {center: [18.63, 29.825, 29.388], radius: 3.0}
      - {center: [18.38, 30.336, 33.347], radius: 3.0}
      - {center: [18.129, 30.848, 37.307], radius: 3.0}
      - {center: [17.879, 31.359, 41.266], radius: 3.0}
      - {center: [23.132, 24.989, 10.092], radius: 3.0}
      - {center: [22.881, 25.5, 14.051], radius: 3.0}
      - {center: [22.631, 26.012, 18.01], radius: 3.0}
      - {center: [22.38, 26.523, 21.97], radius: 3.0}
      - {center: [22.13, 27.034, 25.929], radius: 3.0}
      - {center: [21.879, 27.546, 29.888], radius: 3.0}
      - {center: [21.629, 28.057, 33.847], radius: 3.0}
      - {center: [21.378, 28.568, 37.807], radius: 3.0}
      - {center: [21.128, 29.08, 41.766], radius: 3.0}
      - {center: [26.381, 22.71, 10.592], radius: 3.0}
      - {center: [26.13, 23.221, 14.551], radius: 3.0}
      - {center: [25.88, 23.733, 18.51], radius: 3.0}
      - {center: [25.629, 24.244, 22.47], radius: 3.0}
      - {center: [25.379, 24.755, 26.429], radius: 3.0}
      - {center: [25.128, 25.267, 30.388], radius: 3.0}
      - {center: [24.878, 25.778, 34.347], radius: 3.0}
      - {center: [24.627, 26.289, 38.307], radius: 3.0}
      - {center: [24.377, 26.801, 42.266], radius: 3.0}
      - {center: [29.63, 20.431, 11.092], radius: 3.0}
      - {center: [29.379, 20.942, 15.051], radius: 3.0}
      - {center: [29.129, 21.453, 19.01], radius: 3.0}
      - {center: [28.377, 22.987, 30.888], radius: 3.0}
      - {center: [28.127, 23.499, 34.847], radius: 3.0}
      - {center: [27.876, 24.01, 38.807], radius: 3.0}
      - {center: [27.625, 24.521, 42.766], radius: 3.0}
      - {center: [32.879, 18.151, 11.592], radius: 3.0}
      - {center: [32.628, 18.663, 15.551], radius: 3.0}
      - {center: [32.378, 19.174, 19.51], radius: 3.0}
      - {center: [31.626, 20.708, 31.388], radius: 3.0}
      - {center: [31.375, 21.22, 35.347], radius: 3.0}
      - {center: [31.125, 21.731, 39.307], radius: 3.0}
      - {center: [30.874, 22.242, 43.266], radius: 3.0}
      - {center: [36.128, 15.872, 12.092], radius: 3.0}
      - {center: [35.877, 16.384, 16.051], radius: 3.0}
      - {center: [35.627, 16.895, 20.01], radius: 3.0}
      - {center: [35.376, 17.406, 23.969], radius: 3.0}
      - {center: [35.125, 17.918, 27.929], radius: 3.0}
      - {center: [34.875, 18.429, 31.888], radius: 3.0}
      - {center: [34.624, 18.94, 35.847], radius: 3.0}
      - {center: [34.374, 19.452, 39.807], radius: 3.0}
      - {center: [34.123, 19.963, 43.766], radius: 3.0}
    oracle: {waypoints: [[31.428, 40.049, 24.836], [30.75, 22.75, 25.25], [28.75, 20.25, 25.75], [11.18, 11.708, 27.215]], planned_length: 40.1488, driven_length: 38.6502, optimal_time: 12.8834, step_limit: 78, oracle_steps: 41, min_clearance: 2.4235, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.519, average_visibility: 6.6744, dispersion: 1.2757, characteristic_dimension: 6.7289, tortuosity: 1.15, trap_depth: 0.833, score: 0.3219}
  - name: wall_hole-hard-013
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 76
    start: {position: [35.075, 13.139, 13.64], heading: 2.601, pitch: 0.0}
    target: {center: [9.568, 37.794, 8.447], radius: 2.0}
    obstacles:
      - {center: [11.736, 17.912, 29.564], radius: 3.0}
      - {center: [11.635, 16.988, 25.673], radius: 3.0}
      - {center: [11.534, 16.064, 21.783], radius: 3.0}
      - {center: [11.433, 15.14, 17.893], radius: 3.0}
      - {center: [11.331, 14.215, 14.002], radius: 3.0}
      - {center: [11.23, 13.291, 10.112], radius: 3.0}
      - {center: [11.129, 12.367, 6.221], radius: 3.0}
      - {center: [11.028, 11.443, 2.331], radius: 3.0}
      - {center: [14.546, 20.665, 28.837], radius: 3.0}
      - {center: [14.444, 19.741, 24.946], radius: 3.0}
      - {center: [14.343, 18.817, 21.056], radius: 3.0}
      - {center: [14.242, 17.893, 17.165], radius: 3.0}
      - {center: [14.141, 16.969, 13.275], radius: 3.0}
      - {center: [14.039, 16.045, 9.385], radius: 3.0}
      - {center: [13.938, 15.12, 5.494], radius: 3.0}
      - {center: [13.837, 14.196, 1.604], radius: 3.0}
      - {center: [17.355, 23.418, 28.11], radius: 3.0}
      - {center: [17.253, 22.494, 24.219], radius: 3.0}
      - {center: [17.152, 21.57, 20.329], radius: 3.0}
      - {center: [17.051, 20.646, 16.438], radius: 3.0}
      - {center: [16.95, 19.722, 12.548], radius: 3.0}
      - {center: [16.646, 16.949, 0.876], radius: 3.0}
      - {center: [20.164, 26.172, 27.383], radius: 3.0}
      - {center: [20.063, 25.247, 23.492], radius: 3.0}
      - {center: [19.961, 24.323, 19.602], radius: 3.0}
      - {center: [19.86, 23.399, 15.711], radius: 3.0}
      - {center: [19.759, 22.475, 11.821], radius: 3.0}
      - {center: [19.455, 19.703, 0.149], radius: 3.0}
      - {center: [22.973, 28.925, 26.656], radius: 3.0}
      - {center: [22.872, 28.001, 22.765], radius: 3.0}
      - {center: [22.771, 27.076, 18.875], radius: 3.0}
      - {center: [22.669, 26.152, 14.984], radius: 3.0}
      - {center: [22.568, 25.228, 11.094], radius: 3.0}
      - {center: [22.467, 24.304, 7.203], radius: 3.0}
      - {center: [22.366, 23.38, 3.313], radius: 3.0}
      - {center: [25.782, 31.678, 25.928], radius: 3.0}
      - {center: [25.681, 30.754, 22.038], radius: 3.0}
      - {center: [25.58, 29.83, 18.148], radius: 3.0}
      - {center: [25.478, 28.905, 14.257], radius: 3.0}
      - {center: [25.377, 27.981, 10.367], radius: 3.0}
      - {center: [25.276, 27.057, 6.476], radius: 3.0}
      - {center: [25.175, 26.133, 2.586], radius: 3.0}
      - {center: [28.591, 34.431, 25.201], radius: 3.0}
      - {center: [28.49, 33.507, 21.311], radius: 3.0}
      - {center: [28.389, 32.583, 17.42], radius: 3.0}
      - {center: [28.288, 31.659, 13.53], radius: 3.0}
      - {center: [28.186, 30.734, 9.639], radius: 3.0}
      - {center: [28.085, 29.81, 5.749], radius: 3.0}
      - {center: [27.984, 28.886, 1.859], radius: 3.0}
      - {center: [31.401, 37.184, 24.474], radius: 3.0}
      - {center: [31.299, 36.26, 20.584], radius: 3.0}
      - {center: [31.198, 35.336, 16.693], radius: 3.0}
      - {center: [31.097, 34.412, 12.803], radius: 3.0}
      - {center: [30.996, 33.488, 8.912], radius: 3.0}
      - {center: [30.894, 32.563, 5.022], radius: 3.0}
      - {center: [30.793, 31.639, 1.131], radius: 3.0}
      - {center: [34.21, 39.937, 23.747], radius: 3.0}
      - {center: [34.108, 39.013, 19.857], radius: 3.0}
      - {center: [34.007, 38.089, 15.966], radius: 3.0}
      - {center: [33.906, 37.165, 12.076], radius: 3.0}
      - {center: [33.805, 36.241, 8.185], radius: 3.0}
      - {center: [33.703, 35.317, 4.295], radius: 3.0}
      - {center: [33.602, 34.393, 0.404], radius: 3.0}
    oracle: {waypoints: [[35.075, 13.139, 13.64], [19.75, 19.25, 7.25], [18.75, 20.25, 6.75], [16.75, 22.25, 6.75], [9.568, 37.794, 8.447]], planned_length: 39.228, driven_length: 37.8652, optimal_time: 12.6217, step_limit: 76, oracle_steps: 41, min_clearance: 2.6751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5139, average_visibility: 6.6951, dispersion: 1.3924, characteristic_dimension: 6.8547, tortuosity: 1.0941, trap_depth: 0.6646, score: 0.3106}
  - name: wall_hole-hard-014
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 115
    start: {position: [7.803, 32.077, 25.407], heading: -0.855, pitch: 0.0}
    target: {center: [37.587, 13.098, 32.148], radius: 2.0}
    obstacles:
      - {center: [28.514, 25.757, 7.123], radius: 3.0}
      - {center: [26.337, 23.042, 9.096], radius: 3.0}
      - {center: [24.161, 20.328, 11.069], radius: 3.0}
      - {center: [21.984, 17.613, 13.043], radius: 3.0}
      - {center: [19.808, 14.898, 15.016], radius: 3.0}
      - {center: [17.631, 12.184, 16.99], radius: 3.0}
      - {center: [15.455, 9.469, 18.963], radius: 3.0}
      - {center: [13.278, 6.755, 20.936], radius: 3.0}
      - {center: [11.102, 4.04, 22.91], radius: 3.0}
      - {center: [29.046, 27.799, 10.52], radius: 3.0}
      - {center: [26.87, 25.085, 12.494], radius: 3.0}
      - {center: [22.517, 19.656, 16.44], radius: 3.0}
      - {center: [20.341, 16.941, 18.414], radius: 3.0}
      - {center: [18.164, 14.227, 20.387], radius: 3.0}
      - {center: [15.988, 11.512, 22.361], radius: 3.0}
      - {center: [13.811, 8.798, 24.334], radius: 3.0}
      - {center: [11.635, 6.083, 26.307], radius: 3.0}
      - {center: [29.579, 29.842, 13.918], radius: 3.0}
      - {center: [20.873, 18.984, 21.811], radius: 3.0}
      - {center: [18.697, 16.269, 23.785], radius: 3.0}
      - {center: [16.52, 13.555, 25.758], radius: 3.0}
      - {center: [14.344, 10.84, 27.731], radius: 3.0}
      - {center: [12.168, 8.126, 29.705], radius: 3.0}
      - {center: [30.112, 31.885, 17.315], radius: 3.0}
      - {center: [27.936, 29.17, 19.289], radius: 3.0}
      - {center: [23.583, 23.741, 23.235], radius: 3.0}
      - {center: [21.406, 21.027, 25.209], radius: 3.0}
      - {center: [19.23, 18.312, 27.182], radius: 3.0}
      - {center: [17.053, 15.598, 29.156], radius: 3.0}
      - {center: [14.877, 12.883, 31.129], radius: 3.0}
      - {center: [12.7, 10.168, 33.102], radius: 3.0}
      - {center: [30.645, 33.928, 20.713], radius: 3.0}
      - {center: [28.468, 31.213, 22.686], radius: 3.0}
      - {center: [26.292, 28.498, 24.66], radius: 3.0}
      - {center: [24.115, 25.784, 26.633], radius: 3.0}
      - {center: [21.939, 23.069, 28.606], radius: 3.0}
      - {center: [19.763, 20.355, 30.58], radius: 3.0}
      - {center: [17.586, 17.64, 32.553], radius: 3.0}
      - {center: [15.41, 14.926, 34.527], radius: 3.0}
      - {center: [13.233, 12.211, 36.5], radius: 3.0}
      - {center: [31.178, 35.97, 24.11], radius: 3.0}
      - {center: [29.001, 33.256, 26.084], radius: 3.0}
      - {center: [26.825, 30.541, 28.057], radius: 3.0}
      - {center: [24.648, 27.827, 30.031], radius: 3.0}
      - {center: [22.472, 25.112, 32.004], radius: 3.0}
      - {center: [20.295, 22.398, 33.977], radius: 3.0}
      - {center: [18.119, 19.683, 35.951], radius: 3.0}
      - {center: [15.942, 16.968, 37.924], radius: 3.0}
      - {center: [13.766, 14.254, 39.898], radius: 3.0}
      - {center: [31.71, 38.013, 27.508], radius: 3.0}
      - {center: [29.534, 35.299, 29.481], radius: 3.0}
      - {center: [27.357, 32.584, 31.455], radius: 3.0}
      - {center: [25.181, 29.869, 33.428], radius: 3.0}
      - {center: [23.005, 27.155, 35.401], radius: 3.0}
      - {center: [20.828, 24.44, 37.375], radius: 3.0}
      - {center: [18.652, 21.726, 39.348], radius: 3.0}
      - {center: [16.475, 19.011, 41.322], radius: 3.0}
      - {center: [14.299, 16.297, 43.295], radius: 3.0}
      - {center: [32.243, 40.056, 30.905], radius: 3.0}
      - {center: [30.067, 37.341, 32.879], radius: 3.0}
      - {center: [27.89, 34.627, 34.852], radius: 3.0}
      - {center: [25.714, 31.912, 36.826], radius: 3.0}
      - {center: [23.537, 29.198, 38.799], radius: 3.0}
      - {center: [21.361, 26.483, 40.772], radius: 3.0}
      - {center: [19.184, 23.769, 42.746], radius: 3.0}
      - {center: [17.008, 21.054, 44.719], radius: 3.0}
      - {center: [14.832, 18.339, 46.693], radius: 3.0}
      - {center: [32.776, 42.099, 34.303], radius: 3.0}
      - {center: [30.599, 39.384, 36.276], radius: 3.0}
      - {center: [28.423, 36.669, 38.25], radius: 3.0}
      - {center: [26.247, 33.955, 40.223], radius: 3.0}
      - {center: [24.07, 31.24, 42.197], radius: 3.0}
      - {center: [21.894, 28.526, 44.17], radius: 3.0}
      - {center: [19.717, 25.811, 46.143], radius: 3.0}
      - {center: [17.541, 23.097, 48.117], radius: 3.0}
    oracle: {waypoints: [[7.803, 32.077, 25.407], [15.25, 13.75, 11.75], [16.25, 12.75, 11.25], [18.25, 10.75, 11.25], [20.25, 8.75, 13.25], [37.587, 13.098, 32.148]], planned_length: 57.8428, driven_length: 57.3447, optimal_time: 19.1149, step_limit: 115, oracle_steps: 69, min_clearance: 2.4861, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5001, average_visibility: 6.8263, dispersion: 0.8498, characteristic_dimension: 9.5817, tortuosity: 1.6088, trap_depth: 0.8243, score: 0.3078}
  - name: wall_hole-hard-015
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [32.89, 40.043, 40.359], heading: -1.651, pitch: 0.0}
    target: {center: [33.851, 7.585, 30.165], radius: 2.0}
    obstacles:
      - {center: [10.748, 23.353, 35.605], radius: 3.0}
      - {center: [13.633, 22.601, 38.272], radius: 3.0}
      - {center: [16.518, 21.849, 40.938], radius: 3.0}
      - {center: [19.403, 21.097, 43.605], radius: 3.0}
      - {center: [22.287, 20.345, 46.272], radius: 3.0}
      - {center: [25.172, 19.593, 48.939], radius: 3.0}
      - {center: [13.517, 24.293, 32.875], radius: 3.0}
      - {center: [16.402, 23.541, 35.542], radius: 3.0}
      - {center: [19.286, 22.789, 38.209], radius: 3.0}
      - {center: [22.171, 22.036, 40.875], radius: 3.0}
      - {center: [25.056, 21.284, 43.542], radius: 3.0}
      - {center: [27.941, 20.532, 46.209], radius: 3.0}
      - {center: [30.826, 19.78, 48.876], radius: 3.0}
      - {center: [16.285, 25.232, 30.145], radius: 3.0}
      - {center: [19.17, 24.48, 32.812], radius: 3.0}
      - {center: [22.055, 23.728, 35.479], radius: 3.0}
      - {center: [24.94, 22.976, 38.146], radius: 3.0}
      - {center: [27.825, 22.224, 40.812], radius: 3.0}
      - {center: [30.709, 21.472, 43.479], radius: 3.0}
      - {center: [33.594, 20.719, 46.146], radius: 3.0}
      - {center: [36.479, 19.967, 48.813], radius: 3.0}
      - {center: [19.054, 26.172, 27.415], radius: 3.0}
      - {center: [21.939, 25.42, 30.082], radius: 3.0}
      - {center: [24.824, 24.667, 32.749], radius: 3.0}
      - {center: [27.708, 23.915, 35.416], radius: 3.0}
      - {center: [30.593, 23.163, 38.083], radius: 3.0}
      - {center: [33.478, 22.411, 40.749], radius: 3.0}
      - {center: [36.363, 21.659, 43.416], radius: 3.0}
      - {center: [39.248, 20.907, 46.083], radius: 3.0}
      - {center: [42.132, 20.155, 48.75], radius: 3.0}
      - {center: [21.823, 27.111, 24.685], radius: 3.0}
      - {center: [30.477, 24.855, 32.686], radius: 3.0}
      - {center: [33.362, 24.103, 35.353], radius: 3.0}
      - {center: [36.247, 23.35, 38.02], radius: 3.0}
      - {center: [39.131, 22.598, 40.686], radius: 3.0}
      - {center: [42.016, 21.846, 43.353], radius: 3.0}
      - {center: [44.901, 21.094, 46.02], radius: 3.0}
      - {center: [24.591, 28.051, 21.955], radius: 3.0}
      - {center: [33.246, 25.794, 29.956], radius: 3.0}
      - {center: [36.13, 25.042, 32.623], radius: 3.0}
      - {center: [39.015, 24.29, 35.29], radius: 3.0}
      - {center: [41.9, 23.538, 37.957], radius: 3.0}
      - {center: [44.785, 22.786, 40.623], radius: 3.0}
      - {center: [47.67, 22.033, 43.29], radius: 3.0}
      - {center: [27.36, 28.99, 19.225], radius: 3.0}
      - {center: [30.245, 28.238, 21.892], radius: 3.0}
      - {center: [33.13, 27.486, 24.559], radius: 3.0}
      - {center: [36.014, 26.734, 27.226], radius: 3.0}
      - {center: [38.899, 25.981, 29.893], radius: 3.0}
      - {center: [41.784, 25.229, 32.56], radius: 3.0}
      - {center: [44.669, 24.477, 35.227], radius: 3.0}
      - {center: [47.553, 23.725, 37.894], radius: 3.0}
      - {center: [30.129, 29.929, 16.495], radius: 3.0}
      - {center: [33.013, 29.177, 19.162], radius: 3.0}
      - {center: [35.898, 28.425, 21.829], radius: 3.0}
      - {center: [38.783, 27.673, 24.496], radius: 3.0}
      - {center: [41.668, 26.921, 27.163], radius: 3.0}
      - {center: [44.553, 26.169, 29.83], radius: 3.0}
      - {center: [47.437, 25.417, 32.497], radius: 3.0}
      - {center: [32.897, 30.869, 13.766], radius: 3.0}
      - {center: [35.782, 30.117, 16.432], radius: 3.0}
      - {center: [38.667, 29.365, 19.099], radius: 3.0}
      - {center: [41.552, 28.612, 21.766], radius: 3.0}
      - {center: [44.436, 27.86, 24.433], radius: 3.0}
      - {center: [47.321, 27.108, 27.1], radius: 3.0}
    oracle: {waypoints: [[32.89, 40.043, 40.359], [28.25, 27.75, 28.25], [28.25, 25.25, 27.25], [33.851, 7.585, 30.165]], planned_length: 39.3204, driven_length: 38.7271, optimal_time: 12.909, step_limit: 78, oracle_steps: 47, min_clearance: 2.6152, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.6782, dispersion: 1.2746, characteristic_dimension: 6.7459, tortuosity: 1.1553, trap_depth: 0.0065, score: 0.3029}
  - name: wall_hole-hard-016
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 73
    start: {position: [44.998, 39.325, 16.765], heading: -2.532, pitch: 0.0}
    target: {center: [30.966, 12.559, 14.621], radius: 2.0}
    obstacles:
      - {center: [23.733, 33.67, 31.538], radius: 3.0}
      - {center: [27.274, 31.81, 31.59], radius: 3.0}
      - {center: [30.814, 29.95, 31.643], radius: 3.0}
      - {center: [34.355, 28.089, 31.695], radius: 3.0}
      - {center: [37.896, 26.229, 31.747], radius: 3.0}
      - {center: [41.436, 24.369, 31.799], radius: 3.0}
      - {center: [44.977, 22.508, 31.852], radius: 3.0}
      - {center: [48.518, 20.648, 31.904], radius: 3.0}
      - {center: [23.911, 33.897, 27.548], radius: 3.0}
      - {center: [27.451, 32.036, 27.601], radius: 3.0}
      - {center: [30.992, 30.176, 27.653], radius: 3.0}
      - {center: [34.533, 28.316, 27.705], radius: 3.0}
      - {center: [38.073, 26.455, 27.757], radius: 3.0}
      - {center: [41.614, 24.595, 27.81], radius: 3.0}
      - {center: [45.155, 22.735, 27.862], radius: 3.0}
      - {center: [48.696, 20.874, 27.914], radius: 3.0}
      - {center: [24.089, 34.123, 23.559], radius: 3.0}
      - {center: [27.629, 32.263, 23.611], radius: 3.0}
      - {center: [31.17, 30.402, 23.663], radius: 3.0}
      - {center: [34.711, 28.542, 23.716], radius: 3.0}
      - {center: [38.251, 26.682, 23.768], radius: 3.0}
      - {center: [41.792, 24.821, 23.82], radius: 3.0}
      - {center: [45.333, 22.961, 23.872], radius: 3.0}
      - {center: [48.873, 21.101, 23.925], radius: 3.0}
      - {center: [24.266, 34.349, 19.569], radius: 3.0}
      - {center: [27.807, 32.489, 19.621], radius: 3.0}
      - {center: [31.348, 30.629, 19.674], radius: 3.0}
      - {center: [34.888, 28.768, 19.726], radius: 3.0}
      - {center: [38.429, 26.908, 19.778], radius: 3.0}
      - {center: [41.97, 25.048, 19.83], radius: 3.0}
      - {center: [45.51, 23.187, 19.883], radius: 3.0}
      - {center: [49.051, 21.327, 19.935], radius: 3.0}
      - {center: [24.444, 34.576, 15.579], radius: 3.0}
      - {center: [27.985, 32.715, 15.632], radius: 3.0}
      - {center: [31.525, 30.855, 15.684], radius: 3.0}
      - {center: [35.066, 28.995, 15.736], radius: 3.0}
      - {center: [38.607, 27.134, 15.788], radius: 3.0}
      - {center: [42.147, 25.274, 15.841], radius: 3.0}
      - {center: [45.688, 23.414, 15.893], radius: 3.0}
      - {center: [49.229, 21.553, 15.945], radius: 3.0}
      - {center: [24.622, 34.802, 11.59], radius: 3.0}
      - {center: [28.162, 32.942, 11.642], radius: 3.0}
      - {center: [31.703, 31.081, 11.694], radius: 3.0}
      - {center: [35.244, 29.221, 11.747], radius: 3.0}
      - {center: [38.785, 27.361, 11.799], radius: 3.0}
      - {center: [42.325, 25.5, 11.851], radius: 3.0}
      - {center: [45.866, 23.64, 11.903], radius: 3.0}
      - {center: [49.407, 21.78, 11.956], radius: 3.0}
      - {center: [24.8, 35.028, 7.6], radius: 3.0}
      - {center: [28.34, 33.168, 7.652], radius: 3.0}
      - {center: [31.881, 31.307, 7.705], radius: 3.0}
      - {center: [35.422, 29.447, 7.757], radius: 3.0}
      - {center: [49.584, 22.006, 7.966], radius: 3.0}
      - {center: [24.977, 35.254, 3.611], radius: 3.0}
      - {center: [28.518, 33.394, 3.663], radius: 3.0}
      - {center: [32.059, 31.534, 3.715], radius: 3.0}
      - {center: [35.599, 29.673, 3.767], radius: 3.0}
      - {center: [46.221, 24.092, 3.924], radius: 3.0}
      - {center: [49.762, 22.232, 3.976], radius: 3.0}
    oracle: {waypoints: [[44.998, 39.325, 16.765], [42.25, 29.25, 7.75], [40.75, 27.25, 6.25], [38.75, 24.75, 6.75], [30.966, 12.559, 14.621]], planned_length: 36.4188, driven_length: 36.2646, optimal_time: 12.0882, step_limit: 73, oracle_steps: 45, min_clearance: 2.9606, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5414, average_visibility: 6.6777, dispersion: 1.7914, characteristic_dimension: 7.6688, tortuosity: 1.2021, trap_depth: 0.9363, score: 0.3263}
  - name: wall_hole-hard-017
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 69
    start: {position: [6.375, 37.785, 37.018], heading: 0.271, pitch: 0.0}
    target: {center: [37.457, 35.007, 34.985], radius: 2.0}
    obstacles:
      - {center: [23.011, 46.274, 49.179], radius: 3.0}
      - {center: [23.034, 48.795, 46.073], radius: 3.0}
      - {center: [22.55, 40.668, 49.777], radius: 3.0}
      - {center: [22.572, 43.188, 46.671], radius: 3.0}
      - {center: [22.594, 45.709, 43.566], radius: 3.0}
      - {center: [22.616, 48.23, 40.46], radius: 3.0}
      - {center: [22.11, 37.582, 47.269], radius: 3.0}
      - {center: [22.132, 40.103, 44.164], radius: 3.0}
      - {center: [22.154, 42.624, 41.058], radius: 3.0}
      - {center: [22.176, 45.145, 37.953], radius: 3.0}
      - {center: [22.198, 47.666, 34.847], radius: 3.0}
      - {center: [21.648, 31.976, 47.868], radius: 3.0}
      - {center: [21.67, 34.497, 44.762], radius: 3.0}
      - {center: [21.692, 37.018, 41.656], radius: 3.0}
      - {center: [21.714, 39.539, 38.551], radius: 3.0}
      - {center: [21.736, 42.059, 35.445], radius: 3.0}
      - {center: [21.758, 44.58, 32.34], radius: 3.0}
      - {center: [21.781, 47.101, 29.234], radius: 3.0}
      - {center: [21.803, 49.622, 26.128], radius: 3.0}
      - {center: [21.186, 26.37, 48.466], radius: 3.0}
      - {center: [21.208, 28.891, 45.36], radius: 3.0}
      - {center: [21.231, 31.412, 42.255], radius: 3.0}
      - {center: [21.253, 33.932, 39.149], radius: 3.0}
      - {center: [21.275, 36.453, 36.043], radius: 3.0}
      - {center: [21.297, 38.974, 32.938], radius: 3.0}
      - {center: [21.319, 41.495, 29.832], radius: 3.0}
      - {center: [21.341, 44.016, 26.726], radius: 3.0}
      - {center: [21.363, 46.537, 23.621], radius: 3.0}
      - {center: [20.747, 23.285, 45.958], radius: 3.0}
      - {center: [20.769, 25.805, 42.853], radius: 3.0}
      - {center: [20.791, 28.326, 39.747], radius: 3.0}
      - {center: [20.813, 30.847, 36.641], radius: 3.0}
      - {center: [20.835, 33.368, 33.536], radius: 3.0}
      - {center: [20.923, 43.451, 21.113], radius: 3.0}
      - {center: [20.307, 20.199, 43.451], radius: 3.0}
      - {center: [20.329, 22.72, 40.345], radius: 3.0}
      - {center: [20.351, 25.241, 37.24], radius: 3.0}
      - {center: [20.373, 27.762, 34.134], radius: 3.0}
      - {center: [20.395, 30.283, 31.028], radius: 3.0}
      - {center: [20.483, 40.366, 18.606], radius: 3.0}
      - {center: [19.867, 17.114, 40.943], radius: 3.0}
      - {center: [19.889, 19.635, 37.838], radius: 3.0}
      - {center: [19.911, 22.156, 34.732], radius: 3.0}
      - {center: [19.933, 24.677, 31.626], radius: 3.0}
      - {center: [19.955, 27.197, 28.521], radius: 3.0}
      - {center: [19.978, 29.718, 25.415], radius: 3.0}
      - {center: [20.0, 32.239, 22.31], radius: 3.0}
      - {center: [20.022, 34.76, 19.204], radius: 3.0}
      - {center: [20.044, 37.281, 16.098], radius: 3.0}
      - {center: [19.428, 14.029, 38.436], radius: 3.0}
      - {center: [19.45, 16.55, 35.33], radius: 3.0}
      - {center: [19.472, 19.07, 32.225], radius: 3.0}
      - {center: [19.494, 21.591, 29.119], radius: 3.0}
      - {center: [19.516, 24.112, 26.013], radius: 3.0}
      - {center: [19.538, 26.633, 22.908], radius: 3.0}
      - {center: [19.56, 29.154, 19.802], radius: 3.0}
      - {center: [19.582, 31.675, 16.697], radius: 3.0}
      - {center: [19.604, 34.195, 13.591], radius: 3.0}
    oracle: {waypoints: [[6.375, 37.785, 37.018], [18.75, 35.75, 28.75], [21.25, 35.25, 28.25], [23.25, 35.25, 28.75], [37.457, 35.007, 34.985]], planned_length: 35.1979, driven_length: 34.3636, optimal_time: 11.4545, step_limit: 69, oracle_steps: 41, min_clearance: 3.0845, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.7048, dispersion: 1.3991, characteristic_dimension: 6.798, tortuosity: 1.1255, trap_depth: 0.3929, score: 0.3088}
  - name: wall_hole-hard-018
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 110
    start: {position: [8.093, 39.92, 23.363], heading: -1.501, pitch: 0.0}
    target: {center: [17.931, 10.505, 27.496], radius: 2.0}
    obstacles:
      - {center: [8.561, 22.19, 3.402], radius: 3.0}
      - {center: [6.422, 21.948, 6.773], radius: 3.0}
      - {center: [4.282, 21.706, 10.144], radius: 3.0}
      - {center: [2.142, 21.464, 13.515], radius: 3.0}
      - {center: [0.003, 21.222, 16.886], radius: 3.0}
      - {center: [11.698, 23.532, 5.489], radius: 3.0}
      - {center: [9.559, 23.29, 8.86], radius: 3.0}
      - {center: [7.419, 23.049, 12.231], radius: 3.0}
      - {center: [5.279, 22.807, 15.602], radius: 3.0}
      - {center: [3.14, 22.565, 18.973], radius: 3.0}
      - {center: [1.0, 22.323, 22.344], radius: 3.0}
      - {center: [14.835, 24.875, 7.577], radius: 3.0}
      - {center: [12.696, 24.633, 10.948], radius: 3.0}
      - {center: [10.556, 24.391, 14.319], radius: 3.0}
      - {center: [8.416, 24.149, 17.69], radius: 3.0}
      - {center: [6.277, 23.907, 21.061], radius: 3.0}
      - {center: [4.137, 23.665, 24.432], radius: 3.0}
      - {center: [1.997, 23.423, 27.803], radius: 3.0}
      - {center: [17.972, 26.217, 9.664], radius: 3.0}
      - {center: [15.833, 25.975, 13.035], radius: 3.0}
      - {center: [13.693, 25.733, 16.406], radius: 3.0}
      - {center: [11.553, 25.492, 19.777], radius: 3.0}
      - {center: [9.414, 25.25, 23.148], radius: 3.0}
      - {center: [7.274, 25.008, 26.519], radius: 3.0}
      - {center: [5.134, 24.766, 29.89], radius: 3.0}
      - {center: [2.995, 24.524, 33.261], radius: 3.0}
      - {center: [0.855, 24.282, 36.632], radius: 3.0}
      - {center: [21.109, 27.56, 11.752], radius: 3.0}
      - {center: [18.969, 27.318, 15.123], radius: 3.0}
      - {center: [16.83, 27.076, 18.493], radius: 3.0}
      - {center: [14.69, 26.834, 21.864], radius: 3.0}
      - {center: [12.551, 26.592, 25.235], radius: 3.0}
      - {center: [10.411, 26.35, 28.606], radius: 3.0}
      - {center: [8.271, 26.108, 31.977], radius: 3.0}
      - {center: [6.132, 25.866, 35.348], radius: 3.0}
      - {center: [3.992, 25.625, 38.719], radius: 3.0}
      - {center: [24.246, 28.902, 13.839], radius: 3.0}
      - {center: [22.106, 28.66, 17.21], radius: 3.0}
      - {center: [17.827, 28.176, 23.952], radius: 3.0}
      - {center: [15.688, 27.935, 27.323], radius: 3.0}
      - {center: [13.548, 27.693, 30.694], radius: 3.0}
      - {center: [11.408, 27.451, 34.065], radius: 3.0}
      - {center: [9.269, 27.209, 37.436], radius: 3.0}
      - {center: [7.129, 26.967, 40.807], radius: 3.0}
      - {center: [27.383, 30.245, 15.926], radius: 3.0}
      - {center: [18.825, 29.277, 29.41], radius: 3.0}
      - {center: [16.685, 29.035, 32.781], radius: 3.0}
      - {center: [14.545, 28.793, 36.152], radius: 3.0}
      - {center: [12.406, 28.551, 39.523], radius: 3.0}
      - {center: [10.266, 28.309, 42.894], radius: 3.0}
      - {center: [30.52, 31.587, 18.014], radius: 3.0}
      - {center: [28.38, 31.345, 21.385], radius: 3.0}
      - {center: [24.101, 30.861, 28.127], radius: 3.0}
      - {center: [21.961, 30.62, 31.498], radius: 3.0}
      - {center: [19.822, 30.378, 34.869], radius: 3.0}
      - {center: [17.682, 30.136, 38.24], radius: 3.0}
      - {center: [15.543, 29.894, 41.611], radius: 3.0}
      - {center: [13.403, 29.652, 44.982], radius: 3.0}
      - {center: [33.657, 32.93, 20.101], radius: 3.0}
      - {center: [31.517, 32.688, 23.472], radius: 3.0}
      - {center: [29.378, 32.446, 26.843], radius: 3.0}
      - {center: [27.238, 32.204, 30.214], radius: 3.0}
      - {center: [25.098, 31.962, 33.585], radius: 3.0}
      - {center: [22.959, 31.72, 36.956], radius: 3.0}
      - {center: [20.819, 31.478, 40.327], radius: 3.0}
      - {center: [18.68, 31.236, 43.698], radius: 3.0}
      - {center: [16.54, 30.994, 47.069], radius: 3.0}
    oracle: {waypoints: [[8.093, 39.92, 23.363], [22.25, 32.75, 9.75], [23.75, 31.25, 8.25], [25.75, 28.25, 8.25], [25.75, 25.75, 9.25], [25.75, 24.25, 10.75], [17.931, 10.505, 27.496]], planned_length: 54.9579, driven_length: 54.5545, optimal_time: 18.1848, step_limit: 110, oracle_steps: 65, min_clearance: 2.7167, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.7939, dispersion: 0.8929, characteristic_dimension: 9.6552, tortuosity: 1.7564, trap_depth: 0.1193, score: 0.3002}
  - name: wall_hole-hard-019
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 75
    start: {position: [18.98, 9.07, 7.549], heading: 1.383, pitch: 0.0}
    target: {center: [13.456, 42.176, 12.61], radius: 2.0}
    obstacles:
      - {center: [5.68, 21.977, 29.799], radius: 3.0}
      - {center: [4.503, 22.362, 25.996], radius: 3.0}
      - {center: [3.326, 22.747, 22.193], radius: 3.0}
      - {center: [2.148, 23.132, 18.389], radius: 3.0}
      - {center: [0.971, 23.517, 14.586], radius: 3.0}
      - {center: [9.447, 22.772, 28.714], radius: 3.0}
      - {center: [8.27, 23.157, 24.91], radius: 3.0}
      - {center: [5.915, 23.927, 17.304], radius: 3.0}
      - {center: [4.738, 24.312, 13.5], radius: 3.0}
      - {center: [3.561, 24.697, 9.697], radius: 3.0}
      - {center: [2.383, 25.082, 5.894], radius: 3.0}
      - {center: [1.206, 25.467, 2.09], radius: 3.0}
      - {center: [13.214, 23.566, 27.628], radius: 3.0}
      - {center: [12.037, 23.951, 23.825], radius: 3.0}
      - {center: [8.505, 25.106, 12.415], radius: 3.0}
      - {center: [7.328, 25.491, 8.611], radius: 3.0}
      - {center: [6.15, 25.877, 4.808], radius: 3.0}
      - {center: [4.973, 26.262, 1.005], radius: 3.0}
      - {center: [16.981, 24.361, 26.543], radius: 3.0}
      - {center: [15.804, 24.746, 22.739], radius: 3.0}
      - {center: [12.272, 25.901, 11.329], radius: 3.0}
      - {center: [11.095, 26.286, 7.526], radius: 3.0}
      - {center: [9.917, 26.671, 3.722], radius: 3.0}
      - {center: [20.748, 25.155, 25.457], radius: 3.0}
      - {center: [19.571, 25.54, 21.654], radius: 3.0}
      - {center: [18.394, 25.925, 17.85], radius: 3.0}
      - {center: [17.216, 26.31, 14.047], radius: 3.0}
      - {center: [16.039, 26.695, 10.243], radius: 3.0}
      - {center: [14.862, 27.08, 6.44], radius: 3.0}
      - {center: [13.684, 27.466, 2.637], radius: 3.0}
      - {center: [24.515, 25.949, 24.371], radius: 3.0}
      - {center: [23.338, 26.335, 20.568], radius: 3.0}
      - {center: [22.161, 26.72, 16.765], radius: 3.0}
      - {center: [20.983, 27.105, 12.961], radius: 3.0}
      - {center: [19.806, 27.49, 9.158], radius: 3.0}
      - {center: [18.629, 27.875, 5.354], radius: 3.0}
      - {center: [17.451, 28.26, 1.551], radius: 3.0}
      - {center: [28.282, 26.744, 23.286], radius: 3.0}
      - {center: [27.105, 27.129, 19.482], radius: 3.0}
      - {center: [25.928, 27.514, 15.679], radius: 3.0}
      - {center: [24.75, 27.899, 11.876], radius: 3.0}
      - {center: [23.573, 28.284, 8.072], radius: 3.0}
      - {center: [22.396, 28.669, 4.269], radius: 3.0}
      - {center: [21.218, 29.054, 0.465], radius: 3.0}
      - {center: [32.049, 27.538, 22.2], radius: 3.0}
      - {center: [30.872, 27.923, 18.397], radius: 3.0}
      - {center: [29.695, 28.309, 14.593], radius: 3.0}
      - {center: [28.517, 28.694, 10.79], radius: 3.0}
      - {center: [27.34, 29.079, 6.987], radius: 3.0}
      - {center: [26.163, 29.464, 3.183], radius: 3.0}
      - {center: [35.816, 28.333, 21.114], radius: 3.0}
      - {center: [34.639, 28.718, 17.311], radius: 3.0}
      - {center: [33.462, 29.103, 13.508], radius: 3.0}
      - {center: [32.284, 29.488, 9.704], radius: 3.0}
      - {center: [31.107, 29.873, 5.901], radius: 3.0}
      - {center: [29.93, 30.258, 2.098], radius: 3.0}
    oracle: {waypoints: [[18.98, 9.07, 7.549], [12.25, 24.25, 16.75], [12.25, 26.75, 17.25], [13.456, 42.176, 12.61]], planned_length: 37.6871, driven_length: 37.0091, optimal_time: 12.3364, step_limit: 75, oracle_steps: 43, min_clearance: 2.7, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5124, average_visibility: 6.6791, dispersion: 1.3553, characteristic_dimension: 6.8306, tortuosity: 1.1103, trap_depth: 0.0428, score: 0.2981}
  - name: wall_hole-hard-020
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 77
    start: {position: [44.456, 13.338, 13.435], heading: 1.512, pitch: 0.0}
    target: {center: [32.713, 42.005, 18.895], radius: 2.0}
    obstacles:
      - {center: [46.353, 29.554, 32.249], radius: 3.0}
      - {center: [42.65, 28.041, 32.225], radius: 3.0}
      - {center: [38.947, 26.529, 32.201], radius: 3.0}
      - {center: [35.244, 25.017, 32.177], radius: 3.0}
      - {center: [31.541, 23.505, 32.153], radius: 3.0}
      - {center: [27.838, 21.992, 32.128], radius: 3.0}
      - {center: [24.135, 20.48, 32.104], radius: 3.0}
      - {center: [49.815, 31.718, 28.334], radius: 3.0}
      - {center: [46.112, 30.206, 28.31], radius: 3.0}
      - {center: [42.409, 28.693, 28.286], radius: 3.0}
      - {center: [38.706, 27.181, 28.262], radius: 3.0}
      - {center: [35.003, 25.669, 28.237], radius: 3.0}
      - {center: [31.3, 24.156, 28.213], radius: 3.0}
      - {center: [27.597, 22.644, 28.189], radius: 3.0}
      - {center: [23.894, 21.132, 28.165], radius: 3.0}
      - {center: [49.575, 32.37, 24.395], radius: 3.0}
      - {center: [45.872, 30.857, 24.371], radius: 3.0}
      - {center: [42.169, 29.345, 24.347], radius: 3.0}
      - {center: [38.466, 27.833, 24.322], radius: 3.0}
      - {center: [34.763, 26.32, 24.298], radius: 3.0}
      - {center: [23.654, 21.784, 24.226], radius: 3.0}
      - {center: [49.334, 33.022, 20.456], radius: 3.0}
      - {center: [45.631, 31.509, 20.432], radius: 3.0}
      - {center: [41.928, 29.997, 20.407], radius: 3.0}
      - {center: [38.225, 28.485, 20.383], radius: 3.0}
      - {center: [23.413, 22.435, 20.287], radius: 3.0}
      - {center: [49.094, 33.673, 16.516], radius: 3.0}
      - {center: [45.391, 32.161, 16.492], radius: 3.0}
      - {center: [41.688, 30.649, 16.468], radius: 3.0}
      - {center: [37.985, 29.136, 16.444], radius: 3.0}
      - {center: [34.282, 27.624, 16.42], radius: 3.0}
      - {center: [30.579, 26.112, 16.396], radius: 3.0}
      - {center: [26.876, 24.6, 16.372], radius: 3.0}
      - {center: [23.173, 23.087, 16.347], radius: 3.0}
      - {center: [48.853, 34.325, 12.577], radius: 3.0}
      - {center: [45.15, 32.813, 12.553], radius: 3.0}
      - {center: [41.447, 31.301, 12.529], radius: 3.0}
      - {center: [37.744, 29.788, 12.505], radius: 3.0}
      - {center: [34.041, 28.276, 12.481], radius: 3.0}
      - {center: [30.338, 26.764, 12.457], radius: 3.0}
      - {center: [26.635, 25.251, 12.432], radius: 3.0}
      - {center: [22.932, 23.739, 12.408], radius: 3.0}
      - {center: [48.613, 34.977, 8.638], radius: 3.0}
      - {center: [44.91, 33.465, 8.614], radius: 3.0}
      - {center: [41.207, 31.952, 8.59], radius: 3.0}
      - {center: [37.504, 30.44, 8.566], radius: 3.0}
      - {center: [33.801, 28.928, 8.541], radius: 3.0}
      - {center: [30.098, 27.415, 8.517], radius: 3.0}
      - {center: [26.395, 25.903, 8.493], radius: 3.0}
      - {center: [22.692, 24.391, 8.469], radius: 3.0}
      - {center: [48.372, 35.629, 4.699], radius: 3.0}
      - {center: [44.669, 34.117, 4.675], radius: 3.0}
      - {center: [40.966, 32.604, 4.651], radius: 3.0}
      - {center: [37.263, 31.092, 4.626], radius: 3.0}
      - {center: [33.56, 29.58, 4.602], radius: 3.0}
      - {center: [29.857, 28.067, 4.578], radius: 3.0}
      - {center: [26.154, 26.555, 4.554], radius: 3.0}
      - {center: [22.451, 25.043, 4.53], radius: 3.0}
      - {center: [48.132, 36.281, 0.76], radius: 3.0}
      - {center: [44.429, 34.768, 0.736], radius: 3.0}
      - {center: [40.726, 33.256, 0.711], radius: 3.0}
      - {center: [37.023, 31.744, 0.687], radius: 3.0}
      - {center: [33.32, 30.231, 0.663], radius: 3.0}
      - {center: [29.617, 28.719, 0.639], radius: 3.0}
      - {center: [25.914, 27.207, 0.615], radius: 3.0}
      - {center: [22.211, 25.694, 0.591], radius: 3.0}
    oracle: {waypoints: [[44.456, 13.338, 13.435], [30.25, 23.75, 21.75], [29.25, 25.75, 21.75], [29.25, 26.75, 21.75], [32.713, 42.005, 18.895]], planned_length: 38.6147, driven_length: 38.2541, optimal_time: 12.7514, step_limit: 77, oracle_steps: 44, min_clearance: 2.703, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5168, average_visibility: 6.7217, dispersion: 1.5256, characteristic_dimension: 6.7637, tortuosity: 1.2276, trap_depth: 0.8595, score: 0.3353}
  - name: wall_hole-hard-021
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 69
    start: {position: [11.179, 26.07, 37.455], heading: -0.425, pitch: 0.0}
    target: {center: [37.913, 11.282, 42.795], radius: 2.0}
    obstacles:
      - {center: [28.985, 32.281, 48.414], radius: 3.0}
      - {center: [30.79, 34.549, 45.657], radius: 3.0}
      - {center: [32.595, 36.816, 42.899], radius: 3.0}
      - {center: [34.4, 39.083, 40.142], radius: 3.0}
      - {center: [26.256, 27.327, 48.357], radius: 3.0}
      - {center: [28.061, 29.594, 45.599], radius: 3.0}
      - {center: [29.866, 31.861, 42.842], radius: 3.0}
      - {center: [31.67, 34.128, 40.085], radius: 3.0}
      - {center: [33.475, 36.395, 37.327], radius: 3.0}
      - {center: [23.527, 22.372, 48.299], radius: 3.0}
      - {center: [25.332, 24.639, 45.542], radius: 3.0}
      - {center: [27.136, 26.906, 42.785], radius: 3.0}
      - {center: [28.941, 29.173, 40.027], radius: 3.0}
      - {center: [30.746, 31.441, 37.27], radius: 3.0}
      - {center: [32.551, 33.708, 34.513], radius: 3.0}
      - {center: [20.798, 17.418, 48.242], radius: 3.0}
      - {center: [22.602, 19.685, 45.485], radius: 3.0}
      - {center: [24.407, 21.952, 42.727], radius: 3.0}
      - {center: [26.212, 24.219, 39.97], radius: 3.0}
      - {center: [28.017, 26.486, 37.213], radius: 3.0}
      - {center: [29.822, 28.753, 34.455], radius: 3.0}
      - {center: [31.626, 31.02, 31.698], radius: 3.0}
      - {center: [18.068, 12.463, 48.185], radius: 3.0}
      - {center: [19.873, 14.73, 45.427], radius: 3.0}
      - {center: [21.678, 16.997, 42.67], radius: 3.0}
      - {center: [23.483, 19.264, 39.913], radius: 3.0}
      - {center: [25.288, 21.531, 37.155], radius: 3.0}
      - {center: [27.092, 23.798, 34.398], radius: 3.0}
      - {center: [28.897, 26.065, 31.641], radius: 3.0}
      - {center: [30.702, 28.332, 28.883], radius: 3.0}
      - {center: [15.339, 7.508, 48.127], radius: 3.0}
      - {center: [17.144, 9.775, 45.37], radius: 3.0}
      - {center: [22.558, 16.577, 37.098], radius: 3.0}
      - {center: [24.363, 18.844, 34.341], radius: 3.0}
      - {center: [26.168, 21.111, 31.583], radius: 3.0}
      - {center: [27.973, 23.378, 28.826], radius: 3.0}
      - {center: [29.778, 25.645, 26.068], radius: 3.0}
      - {center: [14.415, 4.821, 45.313], radius: 3.0}
      - {center: [16.22, 7.088, 42.555], radius: 3.0}
      - {center: [21.634, 13.889, 34.283], radius: 3.0}
      - {center: [23.439, 16.156, 31.526], radius: 3.0}
      - {center: [25.244, 18.423, 28.769], radius: 3.0}
      - {center: [27.048, 20.69, 26.011], radius: 3.0}
      - {center: [28.853, 22.957, 23.254], radius: 3.0}
      - {center: [13.491, 2.133, 42.498], radius: 3.0}
      - {center: [15.295, 4.4, 39.741], radius: 3.0}
      - {center: [17.1, 6.667, 36.983], radius: 3.0}
      - {center: [18.905, 8.934, 34.226], radius: 3.0}
      - {center: [20.71, 11.202, 31.469], radius: 3.0}
      - {center: [22.515, 13.469, 28.711], radius: 3.0}
      - {center: [24.319, 15.736, 25.954], radius: 3.0}
      - {center: [26.124, 18.003, 23.196], radius: 3.0}
      - {center: [27.929, 20.27, 20.439], radius: 3.0}
      - {center: [14.371, 1.713, 36.926], radius: 3.0}
      - {center: [16.176, 3.98, 34.169], radius: 3.0}
      - {center: [17.981, 6.247, 31.411], radius: 3.0}
      - {center: [19.785, 8.514, 28.654], radius: 3.0}
      - {center: [21.59, 10.781, 25.896], radius: 3.0}
      - {center: [23.395, 13.048, 23.139], radius: 3.0}
      - {center: [25.2, 15.315, 20.382], radius: 3.0}
      - {center: [27.004, 17.582, 17.624], radius: 3.0}
    oracle: {waypoints: [[11.179, 26.07, 37.455], [18.25, 13.75, 39.75], [19.25, 12.75, 39.75], [21.75, 11.25, 41.25], [37.913, 11.282, 42.795]], planned_length: 35.3188, driven_length: 34.1963, optimal_time: 11.3988, step_limit: 69, oracle_steps: 38, min_clearance: 2.2589, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5164, average_visibility: 6.6692, dispersion: 1.3846, characteristic_dimension: 6.8784, tortuosity: 1.1388, trap_depth: 0.4537, score: 0.3116}
  - name: wall_hole-hard-022
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 75
    start: {position: [22.032, 7.967, 32.34], heading: 1.795, pitch: 0.0}
    target: {center: [7.802, 39.144, 30.152], radius: 2.0}
    obstacles:
      - {center: [14.72, 26.65, 48.952], radius: 3.0}
      - {center: [11.413, 25.031, 47.391], radius: 3.0}
      - {center: [8.105, 23.411, 45.83], radius: 3.0}
      - {center: [4.797, 21.792, 44.269], radius: 3.0}
      - {center: [1.489, 20.173, 42.708], radius: 3.0}
      - {center: [22.856, 30.325, 48.399], radius: 3.0}
      - {center: [19.549, 28.705, 46.838], radius: 3.0}
      - {center: [16.241, 27.086, 45.277], radius: 3.0}
      - {center: [12.933, 25.467, 43.717], radius: 3.0}
      - {center: [9.625, 23.847, 42.156], radius: 3.0}
      - {center: [6.318, 22.228, 40.595], radius: 3.0}
      - {center: [3.01, 20.609, 39.034], radius: 3.0}
      - {center: [24.377, 30.761, 44.725], radius: 3.0}
      - {center: [21.069, 29.141, 43.164], radius: 3.0}
      - {center: [17.761, 27.522, 41.603], radius: 3.0}
      - {center: [14.453, 25.903, 40.043], radius: 3.0}
      - {center: [11.146, 24.283, 38.482], radius: 3.0}
      - {center: [7.838, 22.664, 36.921], radius: 3.0}
      - {center: [4.53, 21.045, 35.36], radius: 3.0}
      - {center: [1.222, 19.425, 33.799], radius: 3.0}
      - {center: [25.897, 31.197, 41.051], radius: 3.0}
      - {center: [22.589, 29.577, 39.49], radius: 3.0}
      - {center: [19.281, 27.958, 37.929], radius: 3.0}
      - {center: [15.974, 26.339, 36.368], radius: 3.0}
      - {center: [12.666, 24.719, 34.808], radius: 3.0}
      - {center: [9.358, 23.1, 33.247], radius: 3.0}
      - {center: [6.05, 21.481, 31.686], radius: 3.0}
      - {center: [2.743, 19.861, 30.125], radius: 3.0}
      - {center: [27.417, 31.633, 37.377], radius: 3.0}
      - {center: [24.11, 30.013, 35.816], radius: 3.0}
      - {center: [20.802, 28.394, 34.255], radius: 3.0}
      - {center: [17.494, 26.775, 32.694], radius: 3.0}
      - {center: [14.186, 25.155, 31.134], radius: 3.0}
      - {center: [10.879, 23.536, 29.573], radius: 3.0}
      - {center: [7.571, 21.917, 28.012], radius: 3.0}
      - {center: [4.263, 20.297, 26.451], radius: 3.0}
      - {center: [0.955, 18.678, 24.89], radius: 3.0}
      - {center: [28.938, 32.069, 33.703], radius: 3.0}
      - {center: [25.63, 30.449, 32.142], radius: 3.0}
      - {center: [15.707, 25.591, 27.46], radius: 3.0}
      - {center: [12.399, 23.972, 25.899], radius: 3.0}
      - {center: [9.091, 22.353, 24.338], radius: 3.0}
      - {center: [5.783, 20.733, 22.777], radius: 3.0}
      - {center: [2.476, 19.114, 21.216], radius: 3.0}
      - {center: [30.458, 32.505, 30.029], radius: 3.0}
      - {center: [27.15, 30.885, 28.468], radius: 3.0}
      - {center: [17.227, 26.027, 23.785], radius: 3.0}
      - {center: [13.919, 24.408, 22.225], radius: 3.0}
      - {center: [10.611, 22.789, 20.664], radius: 3.0}
      - {center: [7.304, 21.169, 19.103], radius: 3.0}
      - {center: [3.996, 19.55, 17.542], radius: 3.0}
      - {center: [31.978, 32.941, 26.355], radius: 3.0}
      - {center: [28.671, 31.321, 24.794], radius: 3.0}
      - {center: [18.747, 26.463, 20.111], radius: 3.0}
      - {center: [15.44, 24.844, 18.551], radius: 3.0}
      - {center: [12.132, 23.225, 16.99], radius: 3.0}
      - {center: [8.824, 21.605, 15.429], radius: 3.0}
      - {center: [5.516, 19.986, 13.868], radius: 3.0}
      - {center: [33.499, 33.377, 22.681], radius: 3.0}
      - {center: [30.191, 31.757, 21.12], radius: 3.0}
      - {center: [26.883, 30.138, 19.559], radius: 3.0}
      - {center: [23.575, 28.519, 17.998], radius: 3.0}
      - {center: [20.268, 26.899, 16.437], radius: 3.0}
      - {center: [16.96, 25.28, 14.876], radius: 3.0}
      - {center: [13.652, 23.661, 13.316], radius: 3.0}
      - {center: [10.344, 22.041, 11.755], radius: 3.0}
      - {center: [7.037, 20.422, 10.194], radius: 3.0}
    oracle: {waypoints: [[22.032, 7.967, 32.34], [21.75, 27.25, 28.75], [20.25, 28.75, 28.25], [18.75, 30.25, 28.25], [7.802, 39.144, 30.152]], planned_length: 38.1502, driven_length: 37.1209, optimal_time: 12.3736, step_limit: 75, oracle_steps: 40, min_clearance: 2.6215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.7104, dispersion: 1.1299, characteristic_dimension: 6.7965, tortuosity: 1.1109, trap_depth: 0.2085, score: 0.2974}
  - name: wall_hole-hard-023
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 77
    start: {position: [28.538, 11.894, 22.497], heading: 1.762, pitch: 0.0}
    target: {center: [32.631, 43.628, 29.553], radius: 2.0}
    obstacles:
      - {center: [46.869, 30.787, 10.524], radius: 3.0}
      - {center: [46.817, 29.925, 14.429], radius: 3.0}
      - {center: [46.765, 29.063, 18.335], radius: 3.0}
      - {center: [46.713, 28.202, 22.241], radius: 3.0}
      - {center: [46.661, 27.34, 26.147], radius: 3.0}
      - {center: [46.609, 26.478, 30.052], radius: 3.0}
      - {center: [46.557, 25.617, 33.958], radius: 3.0}
      - {center: [46.504, 24.755, 37.864], radius: 3.0}
      - {center: [46.452, 23.893, 41.77], radius: 3.0}
      - {center: [42.901, 31.286, 10.581], radius: 3.0}
      - {center: [42.849, 30.424, 14.487], radius: 3.0}
      - {center: [42.797, 29.563, 18.392], radius: 3.0}
      - {center: [42.745, 28.701, 22.298], radius: 3.0}
      - {center: [42.693, 27.839, 26.204], radius: 3.0}
      - {center: [42.64, 26.977, 30.109], radius: 3.0}
      - {center: [42.588, 26.116, 34.015], radius: 3.0}
      - {center: [42.536, 25.254, 37.921], radius: 3.0}
      - {center: [42.484, 24.392, 41.827], radius: 3.0}
      - {center: [38.933, 31.785, 10.638], radius: 3.0}
      - {center: [38.881, 30.923, 14.544], radius: 3.0}
      - {center: [38.828, 30.062, 18.449], radius: 3.0}
      - {center: [38.776, 29.2, 22.355], radius: 3.0}
      - {center: [38.724, 28.338, 26.261], radius: 3.0}
      - {center: [38.672, 27.476, 30.167], radius: 3.0}
      - {center: [38.62, 26.615, 34.072], radius: 3.0}
      - {center: [38.568, 25.753, 37.978], radius: 3.0}
      - {center: [38.516, 24.891, 41.884], radius: 3.0}
      - {center: [34.964, 32.284, 10.695], radius: 3.0}
      - {center: [34.912, 31.422, 14.601], radius: 3.0}
      - {center: [34.86, 30.561, 18.507], radius: 3.0}
      - {center: [34.808, 29.699, 22.412], radius: 3.0}
      - {center: [34.756, 28.837, 26.318], radius: 3.0}
      - {center: [34.704, 27.976, 30.224], radius: 3.0}
      - {center: [34.652, 27.114, 34.129], radius: 3.0}
      - {center: [34.599, 26.252, 38.035], radius: 3.0}
      - {center: [34.547, 25.39, 41.941], radius: 3.0}
      - {center: [30.996, 32.783, 10.752], radius: 3.0}
      - {center: [30.944, 31.922, 14.658], radius: 3.0}
      - {center: [30.892, 31.06, 18.564], radius: 3.0}
      - {center: [30.84, 30.198, 22.469], radius: 3.0}
      - {center: [30.788, 29.336, 26.375], radius: 3.0}
      - {center: [30.735, 28.475, 30.281], radius: 3.0}
      - {center: [30.683, 27.613, 34.187], radius: 3.0}
      - {center: [30.631, 26.751, 38.092], radius: 3.0}
      - {center: [30.579, 25.889, 41.998], radius: 3.0}
      - {center: [27.028, 33.282, 10.809], radius: 3.0}
      - {center: [26.976, 32.421, 14.715], radius: 3.0}
      - {center: [26.923, 31.559, 18.621], radius: 3.0}
      - {center: [26.871, 30.697, 22.527], radius: 3.0}
      - {center: [26.819, 29.835, 26.432], radius: 3.0}
      - {center: [26.767, 28.974, 30.338], radius: 3.0}
      - {center: [26.715, 28.112, 34.244], radius: 3.0}
      - {center: [26.663, 27.25, 38.149], radius: 3.0}
      - {center: [26.611, 26.389, 42.055], radius: 3.0}
      - {center: [23.059, 33.782, 10.867], radius: 3.0}
      - {center: [23.007, 32.92, 14.772], radius: 3.0}
      - {center: [22.955, 32.058, 18.678], radius: 3.0}
      - {center: [22.903, 31.196, 22.584], radius: 3.0}
      - {center: [22.747, 28.611, 34.301], radius: 3.0}
      - {center: [22.694, 27.749, 38.207], radius: 3.0}
      - {center: [22.642, 26.888, 42.112], radius: 3.0}
      - {center: [19.091, 34.281, 10.924], radius: 3.0}
      - {center: [19.039, 33.419, 14.829], radius: 3.0}
      - {center: [18.987, 32.557, 18.735], radius: 3.0}
      - {center: [18.935, 31.695, 22.641], radius: 3.0}
      - {center: [18.778, 29.11, 34.358], radius: 3.0}
      - {center: [18.726, 28.248, 38.264], radius: 3.0}
      - {center: [18.674, 27.387, 42.169], radius: 3.0}
      - {center: [15.123, 34.78, 10.981], radius: 3.0}
      - {center: [15.071, 33.918, 14.886], radius: 3.0}
      - {center: [15.018, 33.056, 18.792], radius: 3.0}
      - {center: [14.966, 32.195, 22.698], radius: 3.0}
      - {center: [14.914, 31.333, 26.604], radius: 3.0}
      - {center: [14.81, 29.609, 34.415], radius: 3.0}
      - {center: [14.758, 28.748, 38.321], radius: 3.0}
      - {center: [14.706, 27.886, 42.227], radius: 3.0}
    oracle: {waypoints: [[28.538, 11.894, 22.497], [21.25, 28.75, 28.75], [21.75, 31.75, 28.75], [32.631, 43.628, 29.553]], planned_length: 38.5693, driven_length: 38.0364, optimal_time: 12.6788, step_limit: 77, oracle_steps: 42, min_clearance: 2.4855, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5812, average_visibility: 6.6738, dispersion: 1.3889, characteristic_dimension: 6.9284, tortuosity: 1.1771, trap_depth: 0.0275, score: 0.3035}
  - name: wall_hole-hard-024
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 76
    start: {position: [5.419, 17.405, 16.889], heading: 0.351, pitch: 0.0}
    target: {center: [35.3, 27.108, 26.672], radius: 2.0}
    obstacles:
      - {center: [24.466, 23.219, 2.145], radius: 3.0}
      - {center: [24.746, 19.99, 4.49], radius: 3.0}
      - {center: [25.027, 16.762, 6.835], radius: 3.0}
      - {center: [25.307, 13.534, 9.18], radius: 3.0}
      - {center: [25.588, 10.305, 11.525], radius: 3.0}
      - {center: [25.869, 7.077, 13.87], radius: 3.0}
      - {center: [26.149, 3.849, 16.215], radius: 3.0}
      - {center: [26.43, 0.62, 18.56], radius: 3.0}
      - {center: [22.534, 28.493, 2.815], radius: 3.0}
      - {center: [22.814, 25.265, 5.16], radius: 3.0}
      - {center: [23.095, 22.037, 7.505], radius: 3.0}
      - {center: [23.376, 18.808, 9.85], radius: 3.0}
      - {center: [23.656, 15.58, 12.195], radius: 3.0}
      - {center: [23.937, 12.352, 14.54], radius: 3.0}
      - {center: [24.217, 9.123, 16.885], radius: 3.0}
      - {center: [24.498, 5.895, 19.23], radius: 3.0}
      - {center: [24.778, 2.667, 21.575], radius: 3.0}
      - {center: [20.883, 30.539, 5.829], radius: 3.0}
      - {center: [21.163, 27.311, 8.174], radius: 3.0}
      - {center: [21.444, 24.083, 10.519], radius: 3.0}
      - {center: [21.724, 20.854, 12.864], radius: 3.0}
      - {center: [22.005, 17.626, 15.209], radius: 3.0}
      - {center: [22.285, 14.398, 17.554], radius: 3.0}
      - {center: [22.566, 11.169, 19.899], radius: 3.0}
      - {center: [22.847, 7.941, 22.244], radius: 3.0}
      - {center: [23.127, 4.713, 24.589], radius: 3.0}
      - {center: [19.231, 32.585, 8.843], radius: 3.0}
      - {center: [19.512, 29.357, 11.188], radius: 3.0}
      - {center: [19.792, 26.129, 13.533], radius: 3.0}
      - {center: [20.073, 22.9, 15.878], radius: 3.0}
      - {center: [20.354, 19.672, 18.223], radius: 3.0}
      - {center: [20.634, 16.444, 20.569], radius: 3.0}
      - {center: [20.915, 13.215, 22.914], radius: 3.0}
      - {center: [21.195, 9.987, 25.259], radius: 3.0}
      - {center: [21.476, 6.759, 27.604], radius: 3.0}
      - {center: [17.58, 34.632, 11.858], radius: 3.0}
      - {center: [18.422, 24.947, 18.893], radius: 3.0}
      - {center: [18.702, 21.718, 21.238], radius: 3.0}
      - {center: [18.983, 18.49, 23.583], radius: 3.0}
      - {center: [19.263, 15.262, 25.928], radius: 3.0}
      - {center: [19.544, 12.033, 28.273], radius: 3.0}
      - {center: [19.825, 8.805, 30.618], radius: 3.0}
      - {center: [15.929, 36.678, 14.872], radius: 3.0}
      - {center: [16.77, 26.993, 21.907], radius: 3.0}
      - {center: [17.051, 23.764, 24.252], radius: 3.0}
      - {center: [17.332, 20.536, 26.597], radius: 3.0}
      - {center: [17.612, 17.308, 28.942], radius: 3.0}
      - {center: [17.893, 14.079, 31.287], radius: 3.0}
      - {center: [18.173, 10.851, 33.632], radius: 3.0}
      - {center: [14.277, 38.724, 17.887], radius: 3.0}
      - {center: [14.839, 32.267, 22.577], radius: 3.0}
      - {center: [15.119, 29.039, 24.922], radius: 3.0}
      - {center: [15.4, 25.81, 27.267], radius: 3.0}
      - {center: [15.68, 22.582, 29.612], radius: 3.0}
      - {center: [15.961, 19.354, 31.957], radius: 3.0}
      - {center: [16.241, 16.125, 34.302], radius: 3.0}
      - {center: [16.522, 12.897, 36.647], radius: 3.0}
      - {center: [12.626, 40.77, 20.901], radius: 3.0}
      - {center: [12.907, 37.542, 23.246], radius: 3.0}
      - {center: [13.187, 34.313, 25.591], radius: 3.0}
      - {center: [13.468, 31.085, 27.936], radius: 3.0}
      - {center: [13.748, 27.857, 30.281], radius: 3.0}
      - {center: [14.029, 24.628, 32.626], radius: 3.0}
      - {center: [14.31, 21.4, 34.971], radius: 3.0}
      - {center: [14.59, 18.172, 37.316], radius: 3.0}
      - {center: [14.871, 14.943, 39.661], radius: 3.0}
      - {center: [10.975, 42.816, 23.915], radius: 3.0}
      - {center: [11.255, 39.588, 26.26], radius: 3.0}
      - {center: [11.536, 36.359, 28.606], radius: 3.0}
      - {center: [11.817, 33.131, 30.951], radius: 3.0}
      - {center: [12.097, 29.903, 33.296], radius: 3.0}
      - {center: [12.378, 26.674, 35.641], radius: 3.0}
      - {center: [12.658, 23.446, 37.986], radius: 3.0}
      - {center: [12.939, 20.218, 40.331], radius: 3.0}
      - {center: [13.219, 16.989, 42.676], radius: 3.0}
    oracle: {waypoints: [[5.419, 17.405, 16.889], [15.75, 29.75, 16.75], [18.25, 30.25, 17.25], [19.75, 30.25, 17.75], [35.3, 27.108, 26.672]], planned_length: 38.4783, driven_length: 37.5567, optimal_time: 12.5189, step_limit: 76, oracle_steps: 41, min_clearance: 2.3464, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5133, average_visibility: 6.681, dispersion: 1.4237, characteristic_dimension: 6.8834, tortuosity: 1.1694, trap_depth: 0.2491, score: 0.3111}
  - name: wall_hole-hard-025
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 82
    start: {position: [6.764, 28.264, 20.78], heading: -0.423, pitch: 0.0}
    target: {center: [37.764, 30.613, 31.385], radius: 2.0}
    obstacles:
      - {center: [16.356, 36.425, 46.841], radius: 3.0}
      - {center: [17.383, 38.254, 43.435], radius: 3.0}
      - {center: [18.41, 40.082, 40.029], radius: 3.0}
      - {center: [19.437, 41.911, 36.622], radius: 3.0}
      - {center: [20.463, 43.739, 33.216], radius: 3.0}
      - {center: [21.49, 45.568, 29.81], radius: 3.0}
      - {center: [22.517, 47.396, 26.404], radius: 3.0}
      - {center: [23.543, 49.225, 22.997], radius: 3.0}
      - {center: [17.19, 32.879, 45.189], radius: 3.0}
      - {center: [18.217, 34.708, 41.783], radius: 3.0}
      - {center: [19.244, 36.536, 38.376], radius: 3.0}
      - {center: [20.271, 38.365, 34.97], radius: 3.0}
      - {center: [21.297, 40.193, 31.564], radius: 3.0}
      - {center: [22.324, 42.022, 28.158], radius: 3.0}
      - {center: [23.351, 43.85, 24.751], radius: 3.0}
      - {center: [24.377, 45.679, 21.345], radius: 3.0}
      - {center: [25.404, 47.507, 17.939], radius: 3.0}
      - {center: [18.024, 29.333, 43.537], radius: 3.0}
      - {center: [19.051, 31.162, 40.131], radius: 3.0}
      - {center: [20.078, 32.99, 36.724], radius: 3.0}
      - {center: [21.104, 34.819, 33.318], radius: 3.0}
      - {center: [22.131, 36.647, 29.912], radius: 3.0}
      - {center: [23.158, 38.476, 26.506], radius: 3.0}
      - {center: [24.185, 40.304, 23.099], radius: 3.0}
      - {center: [25.211, 42.132, 19.693], radius: 3.0}
      - {center: [26.238, 43.961, 16.287], radius: 3.0}
      - {center: [18.858, 25.787, 41.885], radius: 3.0}
      - {center: [19.885, 27.616, 38.478], radius: 3.0}
      - {center: [20.912, 29.444, 35.072], radius: 3.0}
      - {center: [21.938, 31.272, 31.666], radius: 3.0}
      - {center: [22.965, 33.101, 28.26], radius: 3.0}
      - {center: [23.992, 34.929, 24.853], radius: 3.0}
      - {center: [25.019, 36.758, 21.447], radius: 3.0}
      - {center: [26.045, 38.586, 18.041], radius: 3.0}
      - {center: [27.072, 40.415, 14.635], radius: 3.0}
      - {center: [19.692, 22.241, 40.233], radius: 3.0}
      - {center: [20.719, 24.069, 36.826], radius: 3.0}
      - {center: [21.746, 25.898, 33.42], radius: 3.0}
      - {center: [22.772, 27.726, 30.014], radius: 3.0}
      - {center: [23.799, 29.555, 26.607], radius: 3.0}
      - {center: [24.826, 31.383, 23.201], radius: 3.0}
      - {center: [25.853, 33.212, 19.795], radius: 3.0}
      - {center: [27.906, 36.869, 12.982], radius: 3.0}
      - {center: [20.526, 18.695, 38.58], radius: 3.0}
      - {center: [21.553, 20.523, 35.174], radius: 3.0}
      - {center: [22.58, 22.352, 31.768], radius: 3.0}
      - {center: [23.606, 24.18, 28.362], radius: 3.0}
      - {center: [24.633, 26.009, 24.955], radius: 3.0}
      - {center: [25.66, 27.837, 21.549], radius: 3.0}
      - {center: [28.74, 33.323, 11.33], radius: 3.0}
      - {center: [21.36, 15.149, 36.928], radius: 3.0}
      - {center: [22.387, 16.977, 33.522], radius: 3.0}
      - {center: [23.414, 18.806, 30.116], radius: 3.0}
      - {center: [24.44, 20.634, 26.709], radius: 3.0}
      - {center: [25.467, 22.463, 23.303], radius: 3.0}
      - {center: [26.494, 24.291, 19.897], radius: 3.0}
      - {center: [29.574, 29.776, 9.678], radius: 3.0}
      - {center: [22.194, 11.603, 35.276], radius: 3.0}
      - {center: [23.221, 13.431, 31.87], radius: 3.0}
      - {center: [24.248, 15.26, 28.464], radius: 3.0}
      - {center: [25.274, 17.088, 25.057], radius: 3.0}
      - {center: [26.301, 18.917, 21.651], radius: 3.0}
      - {center: [27.328, 20.745, 18.245], radius: 3.0}
      - {center: [28.354, 22.573, 14.838], radius: 3.0}
      - {center: [29.381, 24.402, 11.432], radius: 3.0}
      - {center: [30.408, 26.23, 8.026], radius: 3.0}
      - {center: [23.028, 8.057, 33.624], radius: 3.0}
      - {center: [24.055, 9.885, 30.218], radius: 3.0}
      - {center: [25.082, 11.713, 26.811], radius: 3.0}
      - {center: [26.108, 13.542, 23.405], radius: 3.0}
      - {center: [27.135, 15.37, 19.999], radius: 3.0}
      - {center: [28.162, 17.199, 16.593], radius: 3.0}
      - {center: [29.188, 19.027, 13.186], radius: 3.0}
      - {center: [30.215, 20.856, 9.78], radius: 3.0}
      - {center: [31.242, 22.684, 6.374], radius: 3.0}
    oracle: {waypoints: [[6.764, 28.264, 20.78], [25.75, 28.25, 15.75], [28.25, 28.25, 16.25], [35.75, 28.75, 24.25], [37.75, 30.75, 28.25], [37.25, 30.75, 28.75], [37.75, 30.75, 29.25], [37.25, 30.75, 29.75], [37.75, 30.75, 30.25], [37.25, 30.75, 30.75], [37.764, 30.613, 31.385]], planned_length: 42.4306, driven_length: 40.9151, optimal_time: 13.6384, step_limit: 82, oracle_steps: 53, min_clearance: 2.8018, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5159, average_visibility: 6.7197, dispersion: 1.0994, characteristic_dimension: 6.8937, tortuosity: 1.2917, trap_depth: 0.0872, score: 0.3128}
  - name: wall_hole-hard-026
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 81
    start: {position: [40.303, 44.536, 20.252], heading: -1.864, pitch: 0.0}
    target: {center: [24.676, 14.245, 26.153], radius: 2.0}
    obstacles:
      - {center: [17.802, 38.987, 37.508], radius: 3.0}
      - {center: [21.371, 37.219, 37.884], radius: 3.0}
      - {center: [24.939, 35.451, 38.26], radius: 3.0}
      - {center: [28.508, 33.684, 38.636], radius: 3.0}
      - {center: [32.076, 31.916, 39.011], radius: 3.0}
      - {center: [35.645, 30.148, 39.387], radius: 3.0}
      - {center: [39.213, 28.38, 39.763], radius: 3.0}
      - {center: [42.781, 26.613, 40.138], radius: 3.0}
      - {center: [46.35, 24.845, 40.514], radius: 3.0}
      - {center: [17.83, 38.208, 33.585], radius: 3.0}
      - {center: [21.398, 36.441, 33.961], radius: 3.0}
      - {center: [24.967, 34.673, 34.336], radius: 3.0}
      - {center: [28.535, 32.905, 34.712], radius: 3.0}
      - {center: [32.104, 31.137, 35.088], radius: 3.0}
      - {center: [35.672, 29.37, 35.464], radius: 3.0}
      - {center: [39.24, 27.602, 35.839], radius: 3.0}
      - {center: [42.809, 25.834, 36.215], radius: 3.0}
      - {center: [46.377, 24.066, 36.591], radius: 3.0}
      - {center: [17.857, 37.43, 29.662], radius: 3.0}
      - {center: [21.426, 35.662, 30.037], radius: 3.0}
      - {center: [24.994, 33.894, 30.413], radius: 3.0}
      - {center: [28.562, 32.127, 30.789], radius: 3.0}
      - {center: [32.131, 30.359, 31.164], radius: 3.0}
      - {center: [35.699, 28.591, 31.54], radius: 3.0}
      - {center: [39.268, 26.823, 31.916], radius: 3.0}
      - {center: [42.836, 25.056, 32.291], radius: 3.0}
      - {center: [46.405, 23.288, 32.667], radius: 3.0}
      - {center: [17.885, 36.651, 25.738], radius: 3.0}
      - {center: [21.453, 34.884, 26.114], radius: 3.0}
      - {center: [25.021, 33.116, 26.49], radius: 3.0}
      - {center: [28.59, 31.348, 26.865], radius: 3.0}
      - {center: [32.158, 29.58, 27.241], radius: 3.0}
      - {center: [35.727, 27.813, 27.617], radius: 3.0}
      - {center: [39.295, 26.045, 27.992], radius: 3.0}
      - {center: [42.864, 24.277, 28.368], radius: 3.0}
      - {center: [46.432, 22.509, 28.744], radius: 3.0}
      - {center: [17.912, 35.873, 21.815], radius: 3.0}
      - {center: [21.48, 34.105, 22.19], radius: 3.0}
      - {center: [25.049, 32.337, 22.566], radius: 3.0}
      - {center: [28.617, 30.57, 22.942], radius: 3.0}
      - {center: [32.186, 28.802, 23.318], radius: 3.0}
      - {center: [35.754, 27.034, 23.693], radius: 3.0}
      - {center: [46.46, 21.731, 24.82], radius: 3.0}
      - {center: [17.939, 35.094, 17.891], radius: 3.0}
      - {center: [21.508, 33.327, 18.267], radius: 3.0}
      - {center: [25.076, 31.559, 18.643], radius: 3.0}
      - {center: [28.645, 29.791, 19.018], radius: 3.0}
      - {center: [32.213, 28.023, 19.394], radius: 3.0}
      - {center: [35.782, 26.256, 19.77], radius: 3.0}
      - {center: [46.487, 20.952, 20.897], radius: 3.0}
      - {center: [17.967, 34.316, 13.968], radius: 3.0}
      - {center: [21.535, 32.548, 14.344], radius: 3.0}
      - {center: [25.104, 30.78, 14.719], radius: 3.0}
      - {center: [28.672, 29.013, 15.095], radius: 3.0}
      - {center: [32.241, 27.245, 15.471], radius: 3.0}
      - {center: [35.809, 25.477, 15.846], radius: 3.0}
      - {center: [39.377, 23.709, 16.222], radius: 3.0}
      - {center: [42.946, 21.942, 16.598], radius: 3.0}
      - {center: [46.514, 20.174, 16.974], radius: 3.0}
      - {center: [17.994, 33.537, 10.045], radius: 3.0}
      - {center: [21.563, 31.77, 10.42], radius: 3.0}
      - {center: [25.131, 30.002, 10.796], radius: 3.0}
      - {center: [28.7, 28.234, 11.172], radius: 3.0}
      - {center: [32.268, 26.466, 11.547], radius: 3.0}
      - {center: [35.836, 24.699, 11.923], radius: 3.0}
      - {center: [39.405, 22.931, 12.299], radius: 3.0}
      - {center: [42.973, 21.163, 12.674], radius: 3.0}
      - {center: [46.542, 19.395, 13.05], radius: 3.0}
      - {center: [18.022, 32.759, 6.121], radius: 3.0}
      - {center: [21.59, 30.991, 6.497], radius: 3.0}
      - {center: [25.158, 29.223, 6.873], radius: 3.0}
      - {center: [28.727, 27.456, 7.248], radius: 3.0}
      - {center: [32.295, 25.688, 7.624], radius: 3.0}
      - {center: [35.864, 23.92, 8.0], radius: 3.0}
      - {center: [39.432, 22.152, 8.375], radius: 3.0}
      - {center: [43.001, 20.385, 8.751], radius: 3.0}
      - {center: [46.569, 18.617, 9.127], radius: 3.0}
    oracle: {waypoints: [[40.303, 44.536, 20.252], [41.25, 25.25, 21.25], [39.75, 23.25, 22.75], [28.75, 14.25, 26.25], [24.676, 14.245, 26.153]], planned_length: 40.9629, driven_length: 40.0508, optimal_time: 13.3503, step_limit: 81, oracle_steps: 46, min_clearance: 2.5202, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5108, average_visibility: 6.6852, dispersion: 1.2889, characteristic_dimension: 6.8541, tortuosity: 1.1842, trap_depth: 0.8122, score: 0.3239}
  - name: wall_hole-hard-027
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 75
    start: {position: [26.458, 36.382, 42.024], heading: -2.123, pitch: 0.0}
    target: {center: [23.095, 6.384, 32.979], radius: 2.0}
    obstacles:
      - {center: [33.788, 24.83, 16.968], radius: 3.0}
      - {center: [30.073, 24.8, 18.449], radius: 3.0}
      - {center: [26.357, 24.77, 19.93], radius: 3.0}
      - {center: [22.642, 24.739, 21.411], radius: 3.0}
      - {center: [18.926, 24.709, 22.892], radius: 3.0}
      - {center: [15.211, 24.679, 24.373], radius: 3.0}
      - {center: [11.495, 24.649, 25.854], radius: 3.0}
      - {center: [7.779, 24.619, 27.335], radius: 3.0}
      - {center: [4.064, 24.589, 28.816], radius: 3.0}
      - {center: [35.207, 23.605, 20.502], radius: 3.0}
      - {center: [31.491, 23.575, 21.983], radius: 3.0}
      - {center: [27.776, 23.545, 23.464], radius: 3.0}
      - {center: [24.06, 23.515, 24.945], radius: 3.0}
      - {center: [20.345, 23.485, 26.426], radius: 3.0}
      - {center: [16.629, 23.455, 27.907], radius: 3.0}
      - {center: [12.913, 23.425, 29.388], radius: 3.0}
      - {center: [9.198, 23.395, 30.869], radius: 3.0}
      - {center: [5.482, 23.364, 32.35], radius: 3.0}
      - {center: [36.626, 22.381, 24.036], radius: 3.0}
      - {center: [32.91, 22.351, 25.517], radius: 3.0}
      - {center: [29.194, 22.321, 26.998], radius: 3.0}
      - {center: [25.479, 22.29, 28.479], radius: 3.0}
      - {center: [21.763, 22.26, 29.96], radius: 3.0}
      - {center: [18.048, 22.23, 31.441], radius: 3.0}
      - {center: [14.332, 22.2, 32.922], radius: 3.0}
      - {center: [10.616, 22.17, 34.403], radius: 3.0}
      - {center: [6.901, 22.14, 35.884], radius: 3.0}
      - {center: [38.044, 21.156, 27.569], radius: 3.0}
      - {center: [34.329, 21.126, 29.05], radius: 3.0}
      - {center: [30.613, 21.096, 30.531], radius: 3.0}
      - {center: [26.897, 21.066, 32.013], radius: 3.0}
      - {center: [23.182, 21.036, 33.494], radius: 3.0}
      - {center: [19.466, 21.006, 34.975], radius: 3.0}
      - {center: [15.751, 20.976, 36.456], radius: 3.0}
      - {center: [12.035, 20.945, 37.937], radius: 3.0}
      - {center: [8.319, 20.915, 39.418], radius: 3.0}
      - {center: [39.463, 19.932, 31.103], radius: 3.0}
      - {center: [35.747, 19.902, 32.584], radius: 3.0}
      - {center: [32.031, 19.871, 34.065], radius: 3.0}
      - {center: [28.316, 19.841, 35.546], radius: 3.0}
      - {center: [24.6, 19.811, 37.027], radius: 3.0}
      - {center: [20.885, 19.781, 38.508], radius: 3.0}
      - {center: [17.169, 19.751, 39.99], radius: 3.0}
      - {center: [13.454, 19.721, 41.471], radius: 3.0}
      - {center: [9.738, 19.691, 42.952], radius: 3.0}
      - {center: [40.881, 18.707, 34.637], radius: 3.0}
      - {center: [37.166, 18.677, 36.118], radius: 3.0}
      - {center: [33.45, 18.647, 37.599], radius: 3.0}
      - {center: [29.734, 18.617, 39.08], radius: 3.0}
      - {center: [26.019, 18.587, 40.561], radius: 3.0}
      - {center: [22.303, 18.557, 42.042], radius: 3.0}
      - {center: [18.588, 18.527, 43.523], radius: 3.0}
      - {center: [14.872, 18.496, 45.004], radius: 3.0}
      - {center: [11.156, 18.466, 46.486], radius: 3.0}
      - {center: [42.3, 17.483, 38.171], radius: 3.0}
      - {center: [38.584, 17.453, 39.652], radius: 3.0}
      - {center: [34.869, 17.422, 41.133], radius: 3.0}
      - {center: [31.153, 17.392, 42.614], radius: 3.0}
      - {center: [20.006, 17.302, 47.057], radius: 3.0}
      - {center: [16.291, 17.272, 48.538], radius: 3.0}
      - {center: [43.718, 16.258, 41.705], radius: 3.0}
      - {center: [40.003, 16.228, 43.186], radius: 3.0}
      - {center: [36.287, 16.198, 44.667], radius: 3.0}
      - {center: [32.571, 16.168, 46.148], radius: 3.0}
      - {center: [45.137, 15.034, 45.239], radius: 3.0}
      - {center: [41.421, 15.003, 46.72], radius: 3.0}
      - {center: [37.706, 14.973, 48.201], radius: 3.0}
      - {center: [33.99, 14.943, 49.682], radius: 3.0}
    oracle: {waypoints: [[26.458, 36.382, 42.024], [26.25, 18.75, 46.25], [25.75, 15.75, 45.75], [23.75, 6.75, 34.75], [22.75, 6.25, 33.25], [23.095, 6.384, 32.979]], planned_length: 37.897, driven_length: 37.0114, optimal_time: 12.3371, step_limit: 75, oracle_steps: 44, min_clearance: 2.7818, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.5651, dispersion: 1.8344, characteristic_dimension: 6.4479, tortuosity: 1.2026, trap_depth: 0.0973, score: 0.3294}
  - name: wall_hole-hard-028
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 80
    start: {position: [12.853, 43.743, 21.201], heading: -2.048, pitch: 0.0}
    target: {center: [9.846, 9.855, 14.35], radius: 2.0}
    obstacles:
      - {center: [33.824, 25.117, 19.914], radius: 3.0}
      - {center: [31.325, 25.948, 16.903], radius: 3.0}
      - {center: [28.827, 26.778, 13.892], radius: 3.0}
      - {center: [26.328, 27.609, 10.882], radius: 3.0}
      - {center: [23.829, 28.439, 7.871], radius: 3.0}
      - {center: [21.33, 29.27, 4.86], radius: 3.0}
      - {center: [18.831, 30.1, 1.849], radius: 3.0}
      - {center: [30.72, 24.885, 22.426], radius: 3.0}
      - {center: [28.221, 25.715, 19.416], radius: 3.0}
      - {center: [25.722, 26.546, 16.405], radius: 3.0}
      - {center: [23.224, 27.376, 13.394], radius: 3.0}
      - {center: [15.727, 29.868, 4.361], radius: 3.0}
      - {center: [13.228, 30.698, 1.35], radius: 3.0}
      - {center: [27.616, 24.653, 24.939], radius: 3.0}
      - {center: [25.117, 25.483, 21.928], radius: 3.0}
      - {center: [22.618, 26.313, 18.917], radius: 3.0}
      - {center: [20.119, 27.144, 15.906], radius: 3.0}
      - {center: [12.623, 29.635, 6.873], radius: 3.0}
      - {center: [10.124, 30.466, 3.862], radius: 3.0}
      - {center: [7.625, 31.296, 0.851], radius: 3.0}
      - {center: [24.512, 24.42, 27.451], radius: 3.0}
      - {center: [22.013, 25.251, 24.44], radius: 3.0}
      - {center: [19.514, 26.081, 21.429], radius: 3.0}
      - {center: [17.015, 26.912, 18.418], radius: 3.0}
      - {center: [14.516, 27.742, 15.407], radius: 3.0}
      - {center: [12.018, 28.572, 12.396], radius: 3.0}
      - {center: [9.519, 29.403, 9.385], radius: 3.0}
      - {center: [7.02, 30.233, 6.374], radius: 3.0}
      - {center: [4.521, 31.064, 3.363], radius: 3.0}
      - {center: [21.408, 24.188, 29.963], radius: 3.0}
      - {center: [18.909, 25.018, 26.952], radius: 3.0}
      - {center: [16.41, 25.849, 23.941], radius: 3.0}
      - {center: [13.911, 26.679, 20.93], radius: 3.0}
      - {center: [11.412, 27.51, 17.919], radius: 3.0}
      - {center: [8.913, 28.34, 14.908], radius: 3.0}
      - {center: [6.415, 29.17, 11.897], radius: 3.0}
      - {center: [3.916, 30.001, 8.886], radius: 3.0}
      - {center: [1.417, 30.831, 5.876], radius: 3.0}
      - {center: [18.304, 23.955, 32.475], radius: 3.0}
      - {center: [15.805, 24.786, 29.464], radius: 3.0}
      - {center: [13.306, 25.616, 26.453], radius: 3.0}
      - {center: [10.807, 26.447, 23.442], radius: 3.0}
      - {center: [8.308, 27.277, 20.431], radius: 3.0}
      - {center: [5.809, 28.108, 17.42], radius: 3.0}
      - {center: [3.31, 28.938, 14.41], radius: 3.0}
      - {center: [0.812, 29.769, 11.399], radius: 3.0}
      - {center: [15.2, 23.723, 34.987], radius: 3.0}
      - {center: [12.701, 24.554, 31.976], radius: 3.0}
      - {center: [10.202, 25.384, 28.965], radius: 3.0}
      - {center: [7.703, 26.214, 25.954], radius: 3.0}
      - {center: [5.204, 27.045, 22.943], radius: 3.0}
      - {center: [2.705, 27.875, 19.933], radius: 3.0}
      - {center: [0.206, 28.706, 16.922], radius: 3.0}
      - {center: [12.096, 23.491, 37.499], radius: 3.0}
      - {center: [9.597, 24.321, 34.488], radius: 3.0}
      - {center: [7.098, 25.152, 31.477], radius: 3.0}
      - {center: [4.599, 25.982, 28.467], radius: 3.0}
      - {center: [2.1, 26.812, 25.456], radius: 3.0}
      - {center: [8.992, 23.258, 40.011], radius: 3.0}
      - {center: [6.493, 24.089, 37.001], radius: 3.0}
      - {center: [3.994, 24.919, 33.99], radius: 3.0}
      - {center: [1.495, 25.75, 30.979], radius: 3.0}
    oracle: {waypoints: [[12.853, 43.743, 21.201], [17.25, 30.75, 11.25], [17.25, 27.25, 10.25], [9.846, 9.855, 14.35]], planned_length: 39.9309, driven_length: 39.5419, optimal_time: 13.1806, step_limit: 80, oracle_steps: 46, min_clearance: 2.8061, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.697, dispersion: 1.3168, characteristic_dimension: 6.669, tortuosity: 1.1506, trap_depth: 0.0065, score: 0.304}
  - name: wall_hole-hard-029
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [35.266, 8.761, 10.582], heading: 2.15, pitch: 0.0}
    target: {center: [26.412, 41.914, 20.261], radius: 2.0}
    obstacles:
      - {center: [35.039, 21.713, 37.414], radius: 3.0}
      - {center: [31.786, 21.521, 35.093], radius: 3.0}
      - {center: [28.534, 21.33, 32.772], radius: 3.0}
      - {center: [25.281, 21.139, 30.452], radius: 3.0}
      - {center: [22.029, 20.948, 28.131], radius: 3.0}
      - {center: [18.776, 20.757, 25.811], radius: 3.0}
      - {center: [15.524, 20.566, 23.49], radius: 3.0}
      - {center: [12.272, 20.375, 21.17], radius: 3.0}
      - {center: [9.019, 20.184, 18.849], radius: 3.0}
      - {center: [37.145, 23.172, 34.342], radius: 3.0}
      - {center: [33.892, 22.981, 32.021], radius: 3.0}
      - {center: [30.64, 22.79, 29.701], radius: 3.0}
      - {center: [27.387, 22.599, 27.38], radius: 3.0}
      - {center: [24.135, 22.408, 25.059], radius: 3.0}
      - {center: [14.378, 21.834, 18.098], radius: 3.0}
      - {center: [11.125, 21.643, 15.777], radius: 3.0}
      - {center: [39.251, 24.631, 31.27], radius: 3.0}
      - {center: [35.998, 24.44, 28.949], radius: 3.0}
      - {center: [32.746, 24.249, 26.629], radius: 3.0}
      - {center: [29.493, 24.058, 24.308], radius: 3.0}
      - {center: [16.483, 23.294, 15.026], radius: 3.0}
      - {center: [13.231, 23.102, 12.705], radius: 3.0}
      - {center: [41.357, 26.09, 28.198], radius: 3.0}
      - {center: [38.104, 25.899, 25.878], radius: 3.0}
      - {center: [34.852, 25.708, 23.557], radius: 3.0}
      - {center: [31.599, 25.517, 21.237], radius: 3.0}
      - {center: [28.347, 25.326, 18.916], radius: 3.0}
      - {center: [21.842, 24.944, 14.275], radius: 3.0}
      - {center: [18.589, 24.753, 11.954], radius: 3.0}
      - {center: [15.337, 24.562, 9.634], radius: 3.0}
      - {center: [43.462, 27.549, 25.126], radius: 3.0}
      - {center: [40.21, 27.358, 22.806], radius: 3.0}
      - {center: [36.958, 27.167, 20.485], radius: 3.0}
      - {center: [33.705, 26.976, 18.165], radius: 3.0}
      - {center: [30.453, 26.785, 15.844], radius: 3.0}
      - {center: [27.2, 26.594, 13.524], radius: 3.0}
      - {center: [23.948, 26.403, 11.203], radius: 3.0}
      - {center: [20.695, 26.212, 8.882], radius: 3.0}
      - {center: [17.443, 26.021, 6.562], radius: 3.0}
      - {center: [45.568, 29.009, 22.055], radius: 3.0}
      - {center: [42.316, 28.818, 19.734], radius: 3.0}
      - {center: [39.063, 28.627, 17.414], radius: 3.0}
      - {center: [35.811, 28.435, 15.093], radius: 3.0}
      - {center: [32.559, 28.244, 12.772], radius: 3.0}
      - {center: [29.306, 28.053, 10.452], radius: 3.0}
      - {center: [26.054, 27.862, 8.131], radius: 3.0}
      - {center: [22.801, 27.671, 5.811], radius: 3.0}
      - {center: [19.549, 27.48, 3.49], radius: 3.0}
      - {center: [47.674, 30.468, 18.983], radius: 3.0}
      - {center: [44.422, 30.277, 16.662], radius: 3.0}
      - {center: [41.169, 30.086, 14.342], radius: 3.0}
      - {center: [37.917, 29.895, 12.021], radius: 3.0}
      - {center: [34.665, 29.704, 9.701], radius: 3.0}
      - {center: [31.412, 29.513, 7.38], radius: 3.0}
      - {center: [28.16, 29.321, 5.06], radius: 3.0}
      - {center: [24.907, 29.13, 2.739], radius: 3.0}
      - {center: [21.655, 28.939, 0.418], radius: 3.0}
      - {center: [49.78, 31.927, 15.911], radius: 3.0}
      - {center: [46.528, 31.736, 13.591], radius: 3.0}
      - {center: [43.275, 31.545, 11.27], radius: 3.0}
      - {center: [40.023, 31.354, 8.949], radius: 3.0}
      - {center: [36.77, 31.163, 6.629], radius: 3.0}
      - {center: [33.518, 30.972, 4.308], radius: 3.0}
      - {center: [30.266, 30.781, 1.988], radius: 3.0}
      - {center: [48.634, 33.195, 10.519], radius: 3.0}
      - {center: [45.381, 33.004, 8.198], radius: 3.0}
      - {center: [42.129, 32.813, 5.878], radius: 3.0}
      - {center: [38.876, 32.622, 3.557], radius: 3.0}
      - {center: [35.624, 32.431, 1.237], radius: 3.0}
    oracle: {waypoints: [[35.266, 8.761, 10.582], [22.75, 23.25, 19.75], [22.75, 26.75, 19.75], [26.412, 41.914, 20.261]], planned_length: 40.3364, driven_length: 38.9927, optimal_time: 12.9976, step_limit: 78, oracle_steps: 44, min_clearance: 2.5997, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5498, average_visibility: 6.7308, dispersion: 1.2393, characteristic_dimension: 5.7093, tortuosity: 1.1313, trap_depth: 0.0202, score: 0.3125}
  - name: wall_hole-hard-030
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 74
    start: {position: [28.013, 44.234, 11.296], heading: -1.865, pitch: 0.0}
    target: {center: [23.069, 13.145, 18.021], radius: 2.0}
    obstacles:
      - {center: [15.756, 28.823, 1.308], radius: 3.0}
      - {center: [12.141, 29.714, 2.768], radius: 3.0}
      - {center: [8.525, 30.605, 4.229], radius: 3.0}
      - {center: [4.909, 31.496, 5.689], radius: 3.0}
      - {center: [28.2, 26.682, 0.556], radius: 3.0}
      - {center: [24.585, 27.573, 2.016], radius: 3.0}
      - {center: [13.737, 30.245, 6.397], radius: 3.0}
      - {center: [10.122, 31.136, 7.858], radius: 3.0}
      - {center: [6.506, 32.027, 9.318], radius: 3.0}
      - {center: [37.028, 25.431, 1.264], radius: 3.0}
      - {center: [33.413, 26.322, 2.724], radius: 3.0}
      - {center: [29.797, 27.213, 4.185], radius: 3.0}
      - {center: [26.181, 28.104, 5.645], radius: 3.0}
      - {center: [11.718, 31.667, 11.486], radius: 3.0}
      - {center: [8.102, 32.558, 12.947], radius: 3.0}
      - {center: [38.625, 25.962, 4.893], radius: 3.0}
      - {center: [35.009, 26.853, 6.353], radius: 3.0}
      - {center: [31.393, 27.744, 7.813], radius: 3.0}
      - {center: [27.778, 28.635, 9.274], radius: 3.0}
      - {center: [24.162, 29.526, 10.734], radius: 3.0}
      - {center: [20.546, 30.416, 12.195], radius: 3.0}
      - {center: [16.93, 31.307, 13.655], radius: 3.0}
      - {center: [13.315, 32.198, 15.115], radius: 3.0}
      - {center: [9.699, 33.089, 16.576], radius: 3.0}
      - {center: [40.221, 26.493, 8.522], radius: 3.0}
      - {center: [36.606, 27.384, 9.982], radius: 3.0}
      - {center: [32.99, 28.275, 11.442], radius: 3.0}
      - {center: [29.374, 29.166, 12.903], radius: 3.0}
      - {center: [25.758, 30.057, 14.363], radius: 3.0}
      - {center: [22.143, 30.948, 15.824], radius: 3.0}
      - {center: [18.527, 31.838, 17.284], radius: 3.0}
      - {center: [14.911, 32.729, 18.744], radius: 3.0}
      - {center: [11.295, 33.62, 20.205], radius: 3.0}
      - {center: [41.818, 27.025, 12.151], radius: 3.0}
      - {center: [38.202, 27.915, 13.611], radius: 3.0}
      - {center: [34.586, 28.806, 15.071], radius: 3.0}
      - {center: [30.971, 29.697, 16.532], radius: 3.0}
      - {center: [27.355, 30.588, 17.992], radius: 3.0}
      - {center: [23.739, 31.479, 19.452], radius: 3.0}
      - {center: [20.123, 32.37, 20.913], radius: 3.0}
      - {center: [16.508, 33.26, 22.373], radius: 3.0}
      - {center: [12.892, 34.151, 23.834], radius: 3.0}
      - {center: [43.415, 27.556, 15.779], radius: 3.0}
      - {center: [39.799, 28.447, 17.24], radius: 3.0}
      - {center: [36.183, 29.337, 18.7], radius: 3.0}
      - {center: [32.567, 30.228, 20.161], radius: 3.0}
      - {center: [28.952, 31.119, 21.621], radius: 3.0}
      - {center: [25.336, 32.01, 23.081], radius: 3.0}
      - {center: [21.72, 32.901, 24.542], radius: 3.0}
      - {center: [18.104, 33.792, 26.002], radius: 3.0}
      - {center: [14.488, 34.682, 27.462], radius: 3.0}
      - {center: [45.011, 28.087, 19.408], radius: 3.0}
      - {center: [41.395, 28.978, 20.869], radius: 3.0}
      - {center: [37.78, 29.869, 22.329], radius: 3.0}
      - {center: [34.164, 30.759, 23.789], radius: 3.0}
      - {center: [30.548, 31.65, 25.25], radius: 3.0}
      - {center: [26.932, 32.541, 26.71], radius: 3.0}
      - {center: [23.317, 33.432, 28.171], radius: 3.0}
      - {center: [19.701, 34.323, 29.631], radius: 3.0}
      - {center: [16.085, 35.214, 31.091], radius: 3.0}
      - {center: [46.608, 28.618, 23.037], radius: 3.0}
      - {center: [42.992, 29.509, 24.498], radius: 3.0}
      - {center: [39.376, 30.4, 25.958], radius: 3.0}
      - {center: [35.76, 31.291, 27.418], radius: 3.0}
      - {center: [32.145, 32.181, 28.879], radius: 3.0}
      - {center: [28.529, 33.072, 30.339], radius: 3.0}
      - {center: [24.913, 33.963, 31.8], radius: 3.0}
      - {center: [21.297, 34.854, 33.26], radius: 3.0}
      - {center: [17.682, 35.745, 34.72], radius: 3.0}
    oracle: {waypoints: [[28.013, 44.234, 11.296], [21.75, 31.75, 6.25], [20.75, 30.25, 6.25], [20.25, 28.25, 6.75], [20.25, 25.75, 8.75], [23.069, 13.145, 18.021]], planned_length: 37.8754, driven_length: 36.9494, optimal_time: 12.3165, step_limit: 74, oracle_steps: 42, min_clearance: 2.5573, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5155, average_visibility: 6.6828, dispersion: 1.4858, characteristic_dimension: 6.6983, tortuosity: 1.1766, trap_depth: 0.2345, score: 0.3156}
  - name: wall_hole-hard-031
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [9.097, 14.542, 21.195], heading: 1.283, pitch: 0.0}
    target: {center: [28.917, 41.527, 14.504], radius: 2.0}
    obstacles:
      - {center: [3.054, 41.204, 27.043], radius: 3.0}
      - {center: [3.77, 39.769, 23.378], radius: 3.0}
      - {center: [4.486, 38.335, 19.713], radius: 3.0}
      - {center: [5.202, 36.9, 16.049], radius: 3.0}
      - {center: [5.917, 35.466, 12.384], radius: 3.0}
      - {center: [6.633, 34.031, 8.719], radius: 3.0}
      - {center: [7.349, 32.597, 5.054], radius: 3.0}
      - {center: [8.065, 31.162, 1.39], radius: 3.0}
      - {center: [6.232, 39.217, 28.441], radius: 3.0}
      - {center: [6.947, 37.782, 24.776], radius: 3.0}
      - {center: [7.663, 36.348, 21.112], radius: 3.0}
      - {center: [10.527, 30.61, 6.453], radius: 3.0}
      - {center: [11.242, 29.176, 2.788], radius: 3.0}
      - {center: [9.409, 37.23, 29.839], radius: 3.0}
      - {center: [10.125, 35.795, 26.175], radius: 3.0}
      - {center: [10.841, 34.361, 22.51], radius: 3.0}
      - {center: [11.557, 32.926, 18.845], radius: 3.0}
      - {center: [13.704, 28.623, 7.851], radius: 3.0}
      - {center: [14.42, 27.189, 4.187], radius: 3.0}
      - {center: [15.136, 25.754, 0.522], radius: 3.0}
      - {center: [12.587, 35.243, 31.238], radius: 3.0}
      - {center: [13.302, 33.808, 27.573], radius: 3.0}
      - {center: [14.018, 32.374, 23.908], radius: 3.0}
      - {center: [14.734, 30.939, 20.244], radius: 3.0}
      - {center: [15.45, 29.505, 16.579], radius: 3.0}
      - {center: [16.166, 28.07, 12.914], radius: 3.0}
      - {center: [16.882, 26.636, 9.25], radius: 3.0}
      - {center: [17.597, 25.202, 5.585], radius: 3.0}
      - {center: [18.313, 23.767, 1.92], radius: 3.0}
      - {center: [15.764, 33.256, 32.636], radius: 3.0}
      - {center: [16.48, 31.821, 28.972], radius: 3.0}
      - {center: [17.196, 30.387, 25.307], radius: 3.0}
      - {center: [17.912, 28.952, 21.642], radius: 3.0}
      - {center: [18.627, 27.518, 17.977], radius: 3.0}
      - {center: [19.343, 26.084, 14.313], radius: 3.0}
      - {center: [20.059, 24.649, 10.648], radius: 3.0}
      - {center: [20.775, 23.215, 6.983], radius: 3.0}
      - {center: [21.491, 21.78, 3.319], radius: 3.0}
      - {center: [18.942, 31.269, 34.035], radius: 3.0}
      - {center: [19.657, 29.834, 30.37], radius: 3.0}
      - {center: [20.373, 28.4, 26.705], radius: 3.0}
      - {center: [21.089, 26.965, 23.041], radius: 3.0}
      - {center: [21.805, 25.531, 19.376], radius: 3.0}
      - {center: [22.521, 24.097, 15.711], radius: 3.0}
      - {center: [23.236, 22.662, 12.046], radius: 3.0}
      - {center: [23.952, 21.228, 8.382], radius: 3.0}
      - {center: [24.668, 19.793, 4.717], radius: 3.0}
      - {center: [22.119, 29.282, 35.433], radius: 3.0}
      - {center: [22.835, 27.847, 31.768], radius: 3.0}
      - {center: [23.551, 26.413, 28.104], radius: 3.0}
      - {center: [24.267, 24.978, 24.439], radius: 3.0}
      - {center: [24.982, 23.544, 20.774], radius: 3.0}
      - {center: [25.698, 22.11, 17.11], radius: 3.0}
      - {center: [26.414, 20.675, 13.445], radius: 3.0}
      - {center: [27.13, 19.241, 9.78], radius: 3.0}
      - {center: [27.846, 17.806, 6.116], radius: 3.0}
      - {center: [25.297, 27.295, 36.831], radius: 3.0}
      - {center: [26.012, 25.86, 33.167], radius: 3.0}
      - {center: [26.728, 24.426, 29.502], radius: 3.0}
      - {center: [27.444, 22.992, 25.837], radius: 3.0}
      - {center: [28.16, 21.557, 22.173], radius: 3.0}
      - {center: [28.876, 20.123, 18.508], radius: 3.0}
      - {center: [29.591, 18.688, 14.843], radius: 3.0}
      - {center: [30.307, 17.254, 11.179], radius: 3.0}
      - {center: [31.023, 15.819, 7.514], radius: 3.0}
      - {center: [28.474, 25.308, 38.23], radius: 3.0}
      - {center: [29.19, 23.873, 34.565], radius: 3.0}
      - {center: [29.906, 22.439, 30.9], radius: 3.0}
      - {center: [30.621, 21.005, 27.236], radius: 3.0}
      - {center: [31.337, 19.57, 23.571], radius: 3.0}
      - {center: [32.053, 18.136, 19.906], radius: 3.0}
      - {center: [32.769, 16.701, 16.242], radius: 3.0}
      - {center: [33.485, 15.267, 12.577], radius: 3.0}
      - {center: [34.201, 13.832, 8.912], radius: 3.0}
    oracle: {waypoints: [[9.097, 14.542, 21.195], [10.25, 29.75, 14.25], [11.25, 31.75, 13.25], [13.25, 33.75, 13.25], [28.917, 41.527, 14.504]], planned_length: 39.5723, driven_length: 38.8513, optimal_time: 12.9504, step_limit: 78, oracle_steps: 43, min_clearance: 2.7222, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5993, average_visibility: 6.6968, dispersion: 1.325, characteristic_dimension: 6.9681, tortuosity: 1.159, trap_depth: 0.877, score: 0.3185}
  - name: wall_hole-hard-032
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 114
    start: {position: [36.217, 9.007, 31.342], heading: 2.125, pitch: 0.0}
    target: {center: [7.549, 28.693, 24.756], radius: 2.0}
    obstacles:
      - {center: [14.233, 10.855, 47.881], radius: 3.0}
      - {center: [14.193, 9.533, 44.106], radius: 3.0}
      - {center: [14.153, 8.212, 40.331], radius: 3.0}
      - {center: [14.113, 6.891, 36.555], radius: 3.0}
      - {center: [14.073, 5.569, 32.78], radius: 3.0}
      - {center: [14.033, 4.248, 29.005], radius: 3.0}
      - {center: [13.993, 2.926, 25.23], radius: 3.0}
      - {center: [13.953, 1.605, 21.454], radius: 3.0}
      - {center: [13.913, 0.284, 17.679], radius: 3.0}
      - {center: [16.579, 13.905, 46.788], radius: 3.0}
      - {center: [16.538, 12.584, 43.013], radius: 3.0}
      - {center: [16.498, 11.262, 39.238], radius: 3.0}
      - {center: [16.458, 9.941, 35.463], radius: 3.0}
      - {center: [16.418, 8.619, 31.688], radius: 3.0}
      - {center: [16.378, 7.298, 27.912], radius: 3.0}
      - {center: [16.338, 5.977, 24.137], radius: 3.0}
      - {center: [16.298, 4.655, 20.362], radius: 3.0}
      - {center: [16.258, 3.334, 16.587], radius: 3.0}
      - {center: [18.924, 16.955, 45.696], radius: 3.0}
      - {center: [18.884, 15.634, 41.921], radius: 3.0}
      - {center: [18.804, 12.991, 34.37], radius: 3.0}
      - {center: [18.764, 11.67, 30.595], radius: 3.0}
      - {center: [18.724, 10.348, 26.82], radius: 3.0}
      - {center: [18.684, 9.027, 23.045], radius: 3.0}
      - {center: [18.644, 7.706, 19.269], radius: 3.0}
      - {center: [18.604, 6.384, 15.494], radius: 3.0}
      - {center: [21.27, 20.006, 44.603], radius: 3.0}
      - {center: [21.11, 14.72, 29.503], radius: 3.0}
      - {center: [21.07, 13.399, 25.727], radius: 3.0}
      - {center: [21.03, 12.077, 21.952], radius: 3.0}
      - {center: [20.99, 10.756, 18.177], radius: 3.0}
      - {center: [20.95, 9.435, 14.402], radius: 3.0}
      - {center: [23.616, 23.056, 43.511], radius: 3.0}
      - {center: [23.575, 21.734, 39.736], radius: 3.0}
      - {center: [23.495, 19.092, 32.185], radius: 3.0}
      - {center: [23.455, 17.77, 28.41], radius: 3.0}
      - {center: [23.415, 16.449, 24.635], radius: 3.0}
      - {center: [23.375, 15.128, 20.86], radius: 3.0}
      - {center: [23.335, 13.806, 17.084], radius: 3.0}
      - {center: [23.295, 12.485, 13.309], radius: 3.0}
      - {center: [25.961, 26.106, 42.418], radius: 3.0}
      - {center: [25.921, 24.785, 38.643], radius: 3.0}
      - {center: [25.881, 23.463, 34.868], radius: 3.0}
      - {center: [25.841, 22.142, 31.093], radius: 3.0}
      - {center: [25.801, 20.821, 27.318], radius: 3.0}
      - {center: [25.761, 19.499, 23.542], radius: 3.0}
      - {center: [25.721, 18.178, 19.767], radius: 3.0}
      - {center: [25.681, 16.857, 15.992], radius: 3.0}
      - {center: [25.641, 15.535, 12.217], radius: 3.0}
      - {center: [28.307, 29.156, 41.326], radius: 3.0}
      - {center: [28.267, 27.835, 37.551], radius: 3.0}
      - {center: [28.227, 26.514, 33.775], radius: 3.0}
      - {center: [28.187, 25.192, 30.0], radius: 3.0}
      - {center: [28.147, 23.871, 26.225], radius: 3.0}
      - {center: [28.107, 22.55, 22.45], radius: 3.0}
      - {center: [28.067, 21.228, 18.675], radius: 3.0}
      - {center: [28.027, 19.907, 14.899], radius: 3.0}
      - {center: [27.987, 18.585, 11.124], radius: 3.0}
      - {center: [30.653, 32.207, 40.233], radius: 3.0}
      - {center: [30.612, 30.885, 36.458], radius: 3.0}
      - {center: [30.572, 29.564, 32.683], radius: 3.0}
      - {center: [30.532, 28.243, 28.908], radius: 3.0}
      - {center: [30.492, 26.921, 25.132], radius: 3.0}
      - {center: [30.452, 25.6, 21.357], radius: 3.0}
      - {center: [30.412, 24.278, 17.582], radius: 3.0}
      - {center: [30.372, 22.957, 13.807], radius: 3.0}
      - {center: [30.332, 21.636, 10.032], radius: 3.0}
      - {center: [32.998, 35.257, 39.141], radius: 3.0}
      - {center: [32.958, 33.936, 35.366], radius: 3.0}
      - {center: [32.918, 32.614, 31.59], radius: 3.0}
      - {center: [32.878, 31.293, 27.815], radius: 3.0}
      - {center: [32.838, 29.972, 24.04], radius: 3.0}
      - {center: [32.798, 28.65, 20.265], radius: 3.0}
      - {center: [32.758, 27.329, 16.489], radius: 3.0}
      - {center: [32.718, 26.007, 12.714], radius: 3.0}
      - {center: [32.678, 24.686, 8.939], radius: 3.0}
    oracle: {waypoints: [[36.217, 9.007, 31.342], [38.25, 31.25, 26.25], [37.75, 33.25, 25.75], [36.25, 34.75, 24.25], [32.75, 35.75, 24.25], [7.549, 28.693, 24.756]], planned_length: 57.4436, driven_length: 56.6866, optimal_time: 18.8955, step_limit: 114, oracle_steps: 63, min_clearance: 2.6708, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5176, average_visibility: 6.8246, dispersion: 0.6984, characteristic_dimension: 9.5567, tortuosity: 1.623, trap_depth: 0.5318, score: 0.2985}
  - name: wall_hole-hard-033
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 73
    start: {position: [36.515, 42.956, 38.671], heading: -3.03, pitch: 0.0}
    target: {center: [7.264, 31.126, 41.427], radius: 2.0}
    obstacles:
      - {center: [15.852, 49.347, 44.741], radius: 3.0}
      - {center: [17.235, 46.496, 47.181], radius: 3.0}
      - {center: [18.618, 43.644, 49.621], radius: 3.0}
      - {center: [15.132, 49.825, 39.15], radius: 3.0}
      - {center: [16.515, 46.974, 41.591], radius: 3.0}
      - {center: [17.898, 44.122, 44.031], radius: 3.0}
      - {center: [19.282, 41.27, 46.471], radius: 3.0}
      - {center: [20.665, 38.418, 48.911], radius: 3.0}
      - {center: [19.945, 38.896, 43.32], radius: 3.0}
      - {center: [21.328, 36.044, 45.76], radius: 3.0}
      - {center: [22.711, 33.193, 48.2], radius: 3.0}
      - {center: [15.075, 47.93, 30.41], radius: 3.0}
      - {center: [19.225, 39.374, 37.73], radius: 3.0}
      - {center: [20.608, 36.522, 40.17], radius: 3.0}
      - {center: [21.991, 33.671, 42.61], radius: 3.0}
      - {center: [23.375, 30.819, 45.05], radius: 3.0}
      - {center: [24.758, 27.967, 47.49], radius: 3.0}
      - {center: [26.141, 25.115, 49.93], radius: 3.0}
      - {center: [15.739, 45.556, 27.259], radius: 3.0}
      - {center: [17.122, 42.704, 29.699], radius: 3.0}
      - {center: [18.505, 39.852, 32.139], radius: 3.0}
      - {center: [19.888, 37.0, 34.579], radius: 3.0}
      - {center: [21.272, 34.149, 37.019], radius: 3.0}
      - {center: [22.655, 31.297, 39.46], radius: 3.0}
      - {center: [24.038, 28.445, 41.9], radius: 3.0}
      - {center: [25.421, 25.593, 44.34], radius: 3.0}
      - {center: [26.804, 22.741, 46.78], radius: 3.0}
      - {center: [16.402, 43.182, 24.109], radius: 3.0}
      - {center: [17.785, 40.33, 26.549], radius: 3.0}
      - {center: [19.168, 37.478, 28.989], radius: 3.0}
      - {center: [20.552, 34.627, 31.429], radius: 3.0}
      - {center: [21.935, 31.775, 33.869], radius: 3.0}
      - {center: [23.318, 28.923, 36.309], radius: 3.0}
      - {center: [24.701, 26.071, 38.749], radius: 3.0}
      - {center: [26.085, 23.219, 41.189], radius: 3.0}
      - {center: [27.468, 20.367, 43.629], radius: 3.0}
      - {center: [17.065, 40.808, 20.958], radius: 3.0}
      - {center: [18.448, 37.956, 23.398], radius: 3.0}
      - {center: [19.832, 35.105, 25.839], radius: 3.0}
      - {center: [21.215, 32.253, 28.279], radius: 3.0}
      - {center: [22.598, 29.401, 30.719], radius: 3.0}
      - {center: [23.981, 26.549, 33.159], radius: 3.0}
      - {center: [25.365, 23.697, 35.599], radius: 3.0}
      - {center: [26.748, 20.845, 38.039], radius: 3.0}
      - {center: [28.131, 17.994, 40.479], radius: 3.0}
      - {center: [17.729, 38.434, 17.808], radius: 3.0}
      - {center: [19.112, 35.583, 20.248], radius: 3.0}
      - {center: [20.495, 32.731, 22.688], radius: 3.0}
      - {center: [21.878, 29.879, 25.128], radius: 3.0}
      - {center: [23.261, 27.027, 27.568], radius: 3.0}
      - {center: [24.645, 24.175, 30.008], radius: 3.0}
      - {center: [26.028, 21.323, 32.448], radius: 3.0}
      - {center: [27.411, 18.472, 34.888], radius: 3.0}
      - {center: [28.794, 15.62, 37.328], radius: 3.0}
    oracle: {waypoints: [[36.515, 42.956, 38.671], [19.25, 44.75, 36.25], [17.25, 44.75, 36.25], [15.25, 43.25, 37.25], [7.25, 32.75, 41.25], [7.264, 31.126, 41.427]], planned_length: 37.6454, driven_length: 36.4859, optimal_time: 12.162, step_limit: 73, oracle_steps: 41, min_clearance: 2.437, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5176, average_visibility: 6.6674, dispersion: 2.0219, characteristic_dimension: 6.7755, tortuosity: 1.1886, trap_depth: 0.2665, score: 0.3281}
  - name: wall_hole-hard-034
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 78
    start: {position: [19.498, 40.369, 19.193], heading: -1.274, pitch: 0.0}
    target: {center: [30.747, 9.794, 26.195], radius: 2.0}
    obstacles:
      - {center: [44.864, 34.994, 27.781], radius: 3.0}
      - {center: [43.182, 33.607, 24.427], radius: 3.0}
      - {center: [41.501, 32.22, 21.073], radius: 3.0}
      - {center: [39.819, 30.834, 17.718], radius: 3.0}
      - {center: [38.138, 29.447, 14.364], radius: 3.0}
      - {center: [36.457, 28.06, 11.01], radius: 3.0}
      - {center: [34.775, 26.673, 7.656], radius: 3.0}
      - {center: [33.094, 25.287, 4.302], radius: 3.0}
      - {center: [31.413, 23.9, 0.948], radius: 3.0}
      - {center: [41.495, 34.215, 29.792], radius: 3.0}
      - {center: [39.813, 32.828, 26.437], radius: 3.0}
      - {center: [38.132, 31.442, 23.083], radius: 3.0}
      - {center: [36.451, 30.055, 19.729], radius: 3.0}
      - {center: [34.769, 28.668, 16.375], radius: 3.0}
      - {center: [33.088, 27.281, 13.021], radius: 3.0}
      - {center: [31.406, 25.895, 9.667], radius: 3.0}
      - {center: [29.725, 24.508, 6.313], radius: 3.0}
      - {center: [28.044, 23.121, 2.959], radius: 3.0}
      - {center: [38.126, 33.436, 31.802], radius: 3.0}
      - {center: [36.444, 32.049, 28.448], radius: 3.0}
      - {center: [34.763, 30.663, 25.094], radius: 3.0}
      - {center: [33.082, 29.276, 21.74], radius: 3.0}
      - {center: [31.4, 27.889, 18.386], radius: 3.0}
      - {center: [29.719, 26.502, 15.032], radius: 3.0}
      - {center: [28.038, 25.116, 11.678], radius: 3.0}
      - {center: [26.356, 23.729, 8.324], radius: 3.0}
      - {center: [24.675, 22.342, 4.97], radius: 3.0}
      - {center: [34.757, 32.657, 33.813], radius: 3.0}
      - {center: [33.075, 31.271, 30.459], radius: 3.0}
      - {center: [31.394, 29.884, 27.105], radius: 3.0}
      - {center: [29.713, 28.497, 23.751], radius: 3.0}
      - {center: [28.031, 27.11, 20.397], radius: 3.0}
      - {center: [26.35, 25.724, 17.043], radius: 3.0}
      - {center: [24.669, 24.337, 13.689], radius: 3.0}
      - {center: [22.987, 22.95, 10.335], radius: 3.0}
      - {center: [21.306, 21.563, 6.98], radius: 3.0}
      - {center: [31.388, 31.878, 35.824], radius: 3.0}
      - {center: [26.344, 27.718, 25.762], radius: 3.0}
      - {center: [24.662, 26.331, 22.408], radius: 3.0}
      - {center: [22.981, 24.945, 19.054], radius: 3.0}
      - {center: [21.3, 23.558, 15.7], radius: 3.0}
      - {center: [19.618, 22.171, 12.345], radius: 3.0}
      - {center: [17.937, 20.784, 8.991], radius: 3.0}
      - {center: [28.019, 31.099, 37.835], radius: 3.0}
      - {center: [22.975, 26.939, 27.773], radius: 3.0}
      - {center: [21.293, 25.552, 24.419], radius: 3.0}
      - {center: [19.612, 24.166, 21.064], radius: 3.0}
      - {center: [17.931, 22.779, 17.71], radius: 3.0}
      - {center: [16.249, 21.392, 14.356], radius: 3.0}
      - {center: [14.568, 20.005, 11.002], radius: 3.0}
      - {center: [24.65, 30.321, 39.846], radius: 3.0}
      - {center: [21.287, 27.547, 33.138], radius: 3.0}
      - {center: [19.606, 26.16, 29.783], radius: 3.0}
      - {center: [17.924, 24.774, 26.429], radius: 3.0}
      - {center: [16.243, 23.387, 23.075], radius: 3.0}
      - {center: [14.562, 22.0, 19.721], radius: 3.0}
      - {center: [12.88, 20.613, 16.367], radius: 3.0}
      - {center: [11.199, 19.227, 13.013], radius: 3.0}
      - {center: [21.281, 29.542, 41.857], radius: 3.0}
      - {center: [19.6, 28.155, 38.503], radius: 3.0}
      - {center: [17.918, 26.768, 35.148], radius: 3.0}
      - {center: [16.237, 25.381, 31.794], radius: 3.0}
      - {center: [14.555, 23.995, 28.44], radius: 3.0}
      - {center: [12.874, 22.608, 25.086], radius: 3.0}
      - {center: [11.193, 21.221, 21.732], radius: 3.0}
      - {center: [9.511, 19.834, 18.378], radius: 3.0}
      - {center: [7.83, 18.448, 15.024], radius: 3.0}
      - {center: [17.912, 28.763, 43.867], radius: 3.0}
      - {center: [16.231, 27.376, 40.513], radius: 3.0}
      - {center: [14.549, 25.989, 37.159], radius: 3.0}
      - {center: [12.868, 24.603, 33.805], radius: 3.0}
      - {center: [11.187, 23.216, 30.451], radius: 3.0}
      - {center: [9.505, 21.829, 27.097], radius: 3.0}
      - {center: [7.824, 20.442, 23.743], radius: 3.0}
      - {center: [6.142, 19.056, 20.389], radius: 3.0}
      - {center: [4.461, 17.669, 17.035], radius: 3.0}
    oracle: {waypoints: [[19.498, 40.369, 19.193], [27.25, 30.75, 30.75], [27.75, 27.25, 31.25], [30.747, 9.794, 26.195]], planned_length: 38.9063, driven_length: 38.7074, optimal_time: 12.9025, step_limit: 78, oracle_steps: 47, min_clearance: 2.8883, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.6762, dispersion: 1.3461, characteristic_dimension: 6.9236, tortuosity: 1.1676, trap_depth: 0.0351, score: 0.304}
  - name: wall_hole-hard-035
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 74
    start: {position: [35.47, 6.67, 19.149], heading: 2.368, pitch: 0.0}
    target: {center: [25.064, 35.996, 29.172], radius: 2.0}
    obstacles:
      - {center: [19.847, 25.635, 4.507], radius: 3.0}
      - {center: [23.473, 26.407, 6.011], radius: 3.0}
      - {center: [27.098, 27.18, 7.514], radius: 3.0}
      - {center: [30.723, 27.952, 9.018], radius: 3.0}
      - {center: [34.349, 28.725, 10.521], radius: 3.0}
      - {center: [37.974, 29.497, 12.025], radius: 3.0}
      - {center: [41.599, 30.27, 13.528], radius: 3.0}
      - {center: [45.224, 31.042, 15.032], radius: 3.0}
      - {center: [48.85, 31.815, 16.535], radius: 3.0}
      - {center: [18.736, 24.045, 8.005], radius: 3.0}
      - {center: [22.361, 24.817, 9.509], radius: 3.0}
      - {center: [25.986, 25.59, 11.012], radius: 3.0}
      - {center: [29.611, 26.362, 12.516], radius: 3.0}
      - {center: [33.237, 27.135, 14.019], radius: 3.0}
      - {center: [44.113, 29.452, 18.53], radius: 3.0}
      - {center: [47.738, 30.225, 20.033], radius: 3.0}
      - {center: [17.624, 22.454, 11.503], radius: 3.0}
      - {center: [21.249, 23.227, 13.007], radius: 3.0}
      - {center: [24.874, 23.999, 14.51], radius: 3.0}
      - {center: [28.5, 24.772, 16.013], radius: 3.0}
      - {center: [32.125, 25.544, 17.517], radius: 3.0}
      - {center: [43.001, 27.862, 22.027], radius: 3.0}
      - {center: [46.626, 28.635, 23.531], radius: 3.0}
      - {center: [16.512, 20.864, 15.001], radius: 3.0}
      - {center: [20.137, 21.637, 16.504], radius: 3.0}
      - {center: [23.763, 22.409, 18.008], radius: 3.0}
      - {center: [27.388, 23.182, 19.511], radius: 3.0}
      - {center: [31.013, 23.954, 21.015], radius: 3.0}
      - {center: [41.889, 26.272, 25.525], radius: 3.0}
      - {center: [45.514, 27.044, 27.029], radius: 3.0}
      - {center: [15.4, 19.274, 18.499], radius: 3.0}
      - {center: [19.025, 20.047, 20.002], radius: 3.0}
      - {center: [22.651, 20.819, 21.506], radius: 3.0}
      - {center: [26.276, 21.592, 23.009], radius: 3.0}
      - {center: [29.901, 22.364, 24.513], radius: 3.0}
      - {center: [33.527, 23.137, 26.016], radius: 3.0}
      - {center: [37.152, 23.909, 27.52], radius: 3.0}
      - {center: [40.777, 24.682, 29.023], radius: 3.0}
      - {center: [44.402, 25.454, 30.527], radius: 3.0}
      - {center: [14.288, 17.684, 21.997], radius: 3.0}
      - {center: [17.914, 18.456, 23.5], radius: 3.0}
      - {center: [21.539, 19.229, 25.004], radius: 3.0}
      - {center: [25.164, 20.001, 26.507], radius: 3.0}
      - {center: [28.789, 20.774, 28.011], radius: 3.0}
      - {center: [32.415, 21.547, 29.514], radius: 3.0}
      - {center: [36.04, 22.319, 31.018], radius: 3.0}
      - {center: [39.665, 23.092, 32.521], radius: 3.0}
      - {center: [43.291, 23.864, 34.025], radius: 3.0}
      - {center: [13.176, 16.094, 25.495], radius: 3.0}
      - {center: [16.802, 16.866, 26.998], radius: 3.0}
      - {center: [20.427, 17.639, 28.502], radius: 3.0}
      - {center: [24.052, 18.411, 30.005], radius: 3.0}
      - {center: [27.678, 19.184, 31.509], radius: 3.0}
      - {center: [31.303, 19.956, 33.012], radius: 3.0}
      - {center: [34.928, 20.729, 34.516], radius: 3.0}
      - {center: [38.553, 21.501, 36.019], radius: 3.0}
      - {center: [42.179, 22.274, 37.523], radius: 3.0}
      - {center: [12.065, 14.504, 28.992], radius: 3.0}
      - {center: [15.69, 15.276, 30.496], radius: 3.0}
      - {center: [19.315, 16.049, 31.999], radius: 3.0}
      - {center: [22.941, 16.821, 33.503], radius: 3.0}
      - {center: [26.566, 17.594, 35.006], radius: 3.0}
      - {center: [30.191, 18.366, 36.51], radius: 3.0}
      - {center: [33.816, 19.139, 38.013], radius: 3.0}
      - {center: [37.442, 19.911, 39.517], radius: 3.0}
      - {center: [41.067, 20.684, 41.02], radius: 3.0}
      - {center: [10.953, 12.913, 32.49], radius: 3.0}
      - {center: [14.578, 13.686, 33.994], radius: 3.0}
      - {center: [18.203, 14.459, 35.497], radius: 3.0}
      - {center: [21.829, 15.231, 37.001], radius: 3.0}
      - {center: [25.454, 16.004, 38.504], radius: 3.0}
      - {center: [29.079, 16.776, 40.008], radius: 3.0}
      - {center: [32.705, 17.549, 41.511], radius: 3.0}
      - {center: [36.33, 18.321, 43.015], radius: 3.0}
      - {center: [39.955, 19.094, 44.518], radius: 3.0}
    oracle: {waypoints: [[35.47, 6.67, 19.149], [36.75, 25.25, 20.75], [35.75, 26.75, 21.75], [27.75, 34.75, 29.25], [25.064, 35.996, 29.172]], planned_length: 37.2901, driven_length: 36.7648, optimal_time: 12.2549, step_limit: 74, oracle_steps: 44, min_clearance: 2.5378, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.7127, dispersion: 1.2671, characteristic_dimension: 6.7549, tortuosity: 1.1407, trap_depth: 0.0937, score: 0.3021}
  - name: wall_hole-hard-036
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 73
    start: {position: [8.294, 44.6, 30.602], heading: 0.01, pitch: 0.0}
    target: {center: [40.689, 42.753, 36.178], radius: 2.0}
    obstacles:
      - {center: [21.738, 22.783, 41.63], radius: 3.0}
      - {center: [21.68, 26.468, 43.186], radius: 3.0}
      - {center: [21.622, 30.152, 44.742], radius: 3.0}
      - {center: [21.565, 33.836, 46.298], radius: 3.0}
      - {center: [21.507, 37.521, 47.855], radius: 3.0}
      - {center: [21.449, 41.205, 49.411], radius: 3.0}
      - {center: [22.449, 24.324, 38.008], radius: 3.0}
      - {center: [22.392, 28.009, 39.564], radius: 3.0}
      - {center: [22.334, 31.693, 41.12], radius: 3.0}
      - {center: [22.276, 35.377, 42.676], radius: 3.0}
      - {center: [22.218, 39.062, 44.233], radius: 3.0}
      - {center: [22.16, 42.746, 45.789], radius: 3.0}
      - {center: [22.103, 46.431, 47.345], radius: 3.0}
      - {center: [23.161, 25.865, 34.386], radius: 3.0}
      - {center: [23.103, 29.55, 35.942], radius: 3.0}
      - {center: [23.045, 33.234, 37.498], radius: 3.0}
      - {center: [22.987, 36.918, 39.054], radius: 3.0}
      - {center: [22.929, 40.603, 40.61], radius: 3.0}
      - {center: [22.872, 44.287, 42.167], radius: 3.0}
      - {center: [22.814, 47.972, 43.723], radius: 3.0}
      - {center: [23.872, 27.406, 30.764], radius: 3.0}
      - {center: [23.814, 31.091, 32.32], radius: 3.0}
      - {center: [23.756, 34.775, 33.876], radius: 3.0}
      - {center: [23.699, 38.459, 35.432], radius: 3.0}
      - {center: [23.641, 42.144, 36.988], radius: 3.0}
      - {center: [23.583, 45.828, 38.545], radius: 3.0}
      - {center: [23.525, 49.513, 40.101], radius: 3.0}
      - {center: [24.583, 28.947, 27.142], radius: 3.0}
      - {center: [24.525, 32.632, 28.698], radius: 3.0}
      - {center: [24.468, 36.316, 30.254], radius: 3.0}
      - {center: [24.41, 40.0, 31.81], radius: 3.0}
      - {center: [24.352, 43.685, 33.366], radius: 3.0}
      - {center: [24.294, 47.369, 34.922], radius: 3.0}
      - {center: [25.295, 30.488, 23.52], radius: 3.0}
      - {center: [25.237, 34.172, 25.076], radius: 3.0}
      - {center: [25.063, 45.226, 29.744], radius: 3.0}
      - {center: [25.006, 48.91, 31.3], radius: 3.0}
      - {center: [26.006, 32.029, 19.898], radius: 3.0}
      - {center: [25.948, 35.713, 21.454], radius: 3.0}
      - {center: [25.775, 46.767, 26.122], radius: 3.0}
      - {center: [26.717, 33.57, 16.275], radius: 3.0}
      - {center: [26.659, 37.254, 17.832], radius: 3.0}
      - {center: [26.486, 48.308, 22.5], radius: 3.0}
      - {center: [27.428, 35.111, 12.653], radius: 3.0}
      - {center: [27.371, 38.795, 14.21], radius: 3.0}
      - {center: [27.313, 42.48, 15.766], radius: 3.0}
      - {center: [27.255, 46.164, 17.322], radius: 3.0}
      - {center: [27.197, 49.849, 18.878], radius: 3.0}
    oracle: {waypoints: [[8.294, 44.6, 30.602], [24.25, 40.75, 26.25], [27.25, 40.75, 26.75], [40.689, 42.753, 36.178]], planned_length: 36.5605, driven_length: 36.2242, optimal_time: 12.0747, step_limit: 73, oracle_steps: 40, min_clearance: 2.6771, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.6929, dispersion: 1.4189, characteristic_dimension: 6.6157, tortuosity: 1.1105, trap_depth: 0.3205, score: 0.3092}
  - name: wall_hole-hard-037
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 77
    start: {position: [35.671, 37.816, 9.329], heading: -2.017, pitch: 0.0}
    target: {center: [30.427, 6.686, 5.522], radius: 2.0}
    obstacles:
      - {center: [14.254, 25.656, 1.479], radius: 3.0}
      - {center: [11.011, 25.917, 3.806], radius: 3.0}
      - {center: [22.986, 24.361, 0.042], radius: 3.0}
      - {center: [19.744, 24.622, 2.369], radius: 3.0}
      - {center: [16.501, 24.884, 4.696], radius: 3.0}
      - {center: [13.258, 25.145, 7.024], radius: 3.0}
      - {center: [28.476, 23.327, 0.932], radius: 3.0}
      - {center: [25.233, 23.589, 3.26], radius: 3.0}
      - {center: [21.991, 23.85, 5.587], radius: 3.0}
      - {center: [18.748, 24.112, 7.914], radius: 3.0}
      - {center: [15.505, 24.373, 10.242], radius: 3.0}
      - {center: [33.966, 22.293, 1.823], radius: 3.0}
      - {center: [30.723, 22.555, 4.15], radius: 3.0}
      - {center: [27.48, 22.817, 6.478], radius: 3.0}
      - {center: [24.238, 23.078, 8.805], radius: 3.0}
      - {center: [20.995, 23.34, 11.132], radius: 3.0}
      - {center: [17.752, 23.601, 13.459], radius: 3.0}
      - {center: [42.699, 20.998, 0.386], radius: 3.0}
      - {center: [39.456, 21.26, 2.714], radius: 3.0}
      - {center: [36.213, 21.521, 5.041], radius: 3.0}
      - {center: [32.97, 21.783, 7.368], radius: 3.0}
      - {center: [29.728, 22.045, 9.695], radius: 3.0}
      - {center: [26.485, 22.306, 12.023], radius: 3.0}
      - {center: [23.242, 22.568, 14.35], radius: 3.0}
      - {center: [19.999, 22.83, 16.677], radius: 3.0}
      - {center: [48.188, 19.965, 1.277], radius: 3.0}
      - {center: [38.46, 20.749, 8.259], radius: 3.0}
      - {center: [35.217, 21.011, 10.586], radius: 3.0}
      - {center: [31.975, 21.273, 12.913], radius: 3.0}
      - {center: [28.732, 21.534, 15.241], radius: 3.0}
      - {center: [25.489, 21.796, 17.568], radius: 3.0}
      - {center: [22.247, 22.058, 19.895], radius: 3.0}
      - {center: [40.707, 19.977, 11.477], radius: 3.0}
      - {center: [37.465, 20.239, 13.804], radius: 3.0}
      - {center: [34.222, 20.501, 16.131], radius: 3.0}
      - {center: [30.979, 20.762, 18.458], radius: 3.0}
      - {center: [27.736, 21.024, 20.786], radius: 3.0}
      - {center: [24.494, 21.286, 23.113], radius: 3.0}
      - {center: [49.44, 18.682, 10.04], radius: 3.0}
      - {center: [46.197, 18.944, 12.367], radius: 3.0}
      - {center: [42.954, 19.205, 14.694], radius: 3.0}
      - {center: [39.712, 19.467, 17.022], radius: 3.0}
      - {center: [36.469, 19.729, 19.349], radius: 3.0}
      - {center: [33.226, 19.99, 21.676], radius: 3.0}
      - {center: [29.984, 20.252, 24.003], radius: 3.0}
      - {center: [26.741, 20.514, 26.331], radius: 3.0}
      - {center: [48.444, 18.172, 15.585], radius: 3.0}
      - {center: [45.202, 18.433, 17.912], radius: 3.0}
      - {center: [41.959, 18.695, 20.239], radius: 3.0}
      - {center: [38.716, 18.957, 22.567], radius: 3.0}
      - {center: [35.473, 19.218, 24.894], radius: 3.0}
      - {center: [32.231, 19.48, 27.221], radius: 3.0}
      - {center: [28.988, 19.742, 29.549], radius: 3.0}
    oracle: {waypoints: [[35.671, 37.816, 9.329], [43.75, 22.25, 6.25], [43.75, 19.25, 6.25], [41.25, 16.25, 5.75], [30.427, 6.686, 5.522]], planned_length: 39.188, driven_length: 38.2736, optimal_time: 12.7579, step_limit: 77, oracle_steps: 43, min_clearance: 2.5398, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5156, average_visibility: 6.6284, dispersion: 1.827, characteristic_dimension: 6.9592, tortuosity: 1.2324, trap_depth: 1.1367, score: 0.348}
  - name: wall_hole-hard-038
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 80
    start: {position: [41.874, 13.615, 30.658], heading: 2.054, pitch: 0.0}
    target: {center: [27.667, 43.339, 21.905], radius: 2.0}
    obstacles:
      - {center: [48.553, 35.949, 31.431], radius: 3.0}
      - {center: [46.248, 35.809, 34.697], radius: 3.0}
      - {center: [43.943, 35.669, 37.963], radius: 3.0}
      - {center: [41.638, 35.529, 41.229], radius: 3.0}
      - {center: [39.333, 35.389, 44.495], radius: 3.0}
      - {center: [37.027, 35.249, 47.761], radius: 3.0}
      - {center: [48.047, 34.136, 26.097], radius: 3.0}
      - {center: [41.131, 33.716, 35.894], radius: 3.0}
      - {center: [38.826, 33.576, 39.16], radius: 3.0}
      - {center: [36.521, 33.436, 42.426], radius: 3.0}
      - {center: [34.216, 33.296, 45.692], radius: 3.0}
      - {center: [49.845, 32.462, 17.496], radius: 3.0}
      - {center: [47.54, 32.322, 20.762], radius: 3.0}
      - {center: [45.235, 32.182, 24.028], radius: 3.0}
      - {center: [38.319, 31.762, 33.826], radius: 3.0}
      - {center: [36.014, 31.622, 37.092], radius: 3.0}
      - {center: [33.709, 31.482, 40.358], radius: 3.0}
      - {center: [31.404, 31.342, 43.624], radius: 3.0}
      - {center: [47.033, 30.509, 15.428], radius: 3.0}
      - {center: [44.728, 30.369, 18.694], radius: 3.0}
      - {center: [42.423, 30.229, 21.96], radius: 3.0}
      - {center: [40.118, 30.089, 25.226], radius: 3.0}
      - {center: [37.812, 29.949, 28.492], radius: 3.0}
      - {center: [35.507, 29.809, 31.758], radius: 3.0}
      - {center: [33.202, 29.669, 35.024], radius: 3.0}
      - {center: [30.897, 29.529, 38.29], radius: 3.0}
      - {center: [28.592, 29.389, 41.556], radius: 3.0}
      - {center: [44.221, 28.556, 13.359], radius: 3.0}
      - {center: [41.916, 28.416, 16.625], radius: 3.0}
      - {center: [39.611, 28.276, 19.891], radius: 3.0}
      - {center: [37.306, 28.136, 23.157], radius: 3.0}
      - {center: [35.0, 27.996, 26.423], radius: 3.0}
      - {center: [32.695, 27.856, 29.689], radius: 3.0}
      - {center: [30.39, 27.716, 32.955], radius: 3.0}
      - {center: [28.085, 27.576, 36.221], radius: 3.0}
      - {center: [25.78, 27.436, 39.487], radius: 3.0}
      - {center: [41.409, 26.603, 11.291], radius: 3.0}
      - {center: [39.104, 26.463, 14.557], radius: 3.0}
      - {center: [36.799, 26.323, 17.823], radius: 3.0}
      - {center: [34.494, 26.183, 21.089], radius: 3.0}
      - {center: [32.189, 26.043, 24.355], radius: 3.0}
      - {center: [29.883, 25.903, 27.621], radius: 3.0}
      - {center: [27.578, 25.763, 30.887], radius: 3.0}
      - {center: [25.273, 25.623, 34.153], radius: 3.0}
      - {center: [22.968, 25.483, 37.419], radius: 3.0}
      - {center: [38.597, 24.65, 9.223], radius: 3.0}
      - {center: [36.292, 24.51, 12.489], radius: 3.0}
      - {center: [33.987, 24.37, 15.754], radius: 3.0}
      - {center: [31.682, 24.23, 19.02], radius: 3.0}
      - {center: [29.377, 24.09, 22.286], radius: 3.0}
      - {center: [27.071, 23.95, 25.552], radius: 3.0}
      - {center: [24.766, 23.81, 28.818], radius: 3.0}
      - {center: [22.461, 23.67, 32.084], radius: 3.0}
      - {center: [20.156, 23.53, 35.35], radius: 3.0}
      - {center: [35.785, 22.697, 7.154], radius: 3.0}
      - {center: [33.48, 22.557, 10.42], radius: 3.0}
      - {center: [31.175, 22.417, 13.686], radius: 3.0}
      - {center: [28.87, 22.277, 16.952], radius: 3.0}
      - {center: [26.565, 22.137, 20.218], radius: 3.0}
      - {center: [24.26, 21.997, 23.484], radius: 3.0}
      - {center: [21.954, 21.857, 26.75], radius: 3.0}
      - {center: [19.649, 21.717, 30.016], radius: 3.0}
      - {center: [17.344, 21.577, 33.282], radius: 3.0}
      - {center: [32.974, 20.744, 5.086], radius: 3.0}
      - {center: [30.668, 20.604, 8.352], radius: 3.0}
      - {center: [28.363, 20.464, 11.618], radius: 3.0}
      - {center: [26.058, 20.324, 14.884], radius: 3.0}
      - {center: [23.753, 20.183, 18.15], radius: 3.0}
      - {center: [21.448, 20.043, 21.416], radius: 3.0}
      - {center: [19.143, 19.903, 24.682], radius: 3.0}
      - {center: [16.837, 19.763, 27.948], radius: 3.0}
      - {center: [14.532, 19.623, 31.214], radius: 3.0}
    oracle: {waypoints: [[41.874, 13.615, 30.658], [43.25, 30.75, 29.75], [42.75, 32.75, 29.75], [41.75, 33.75, 29.25], [32.25, 43.25, 21.75], [27.667, 43.339, 21.905]], planned_length: 40.7488, driven_length: 39.668, optimal_time: 13.2227, step_limit: 80, oracle_steps: 47, min_clearance: 2.3225, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.6996, dispersion: 1.5488, characteristic_dimension: 6.8835, tortuosity: 1.1954, trap_depth: 0.2221, score: 0.3161}
  - name: wall_hole-hard-039
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 77
    start: {position: [34.135, 9.117, 15.795], heading: 1.683, pitch: 0.0}
    target: {center: [30.504, 43.615, 20.302], radius: 2.0}
    obstacles:
      - {center: [11.741, 24.948, 8.736], radius: 3.0}
      - {center: [15.445, 25.52, 7.337], radius: 3.0}
      - {center: [19.148, 26.093, 5.938], radius: 3.0}
      - {center: [22.852, 26.665, 4.54], radius: 3.0}
      - {center: [26.555, 27.238, 3.141], radius: 3.0}
      - {center: [30.259, 27.81, 1.742], radius: 3.0}
      - {center: [33.962, 28.383, 0.344], radius: 3.0}
      - {center: [13.194, 24.616, 12.448], radius: 3.0}
      - {center: [16.898, 25.188, 11.049], radius: 3.0}
      - {center: [20.601, 25.761, 9.65], radius: 3.0}
      - {center: [24.305, 26.333, 8.252], radius: 3.0}
      - {center: [28.008, 26.906, 6.853], radius: 3.0}
      - {center: [31.712, 27.478, 5.454], radius: 3.0}
      - {center: [35.415, 28.051, 4.056], radius: 3.0}
      - {center: [39.119, 28.623, 2.657], radius: 3.0}
      - {center: [42.822, 29.196, 1.258], radius: 3.0}
      - {center: [14.647, 24.284, 16.16], radius: 3.0}
      - {center: [18.351, 24.856, 14.761], radius: 3.0}
      - {center: [22.054, 25.429, 13.362], radius: 3.0}
      - {center: [25.758, 26.001, 11.964], radius: 3.0}
      - {center: [29.461, 26.574, 10.565], radius: 3.0}
      - {center: [33.165, 27.146, 9.166], radius: 3.0}
      - {center: [36.868, 27.719, 7.768], radius: 3.0}
      - {center: [40.572, 28.291, 6.369], radius: 3.0}
      - {center: [44.275, 28.864, 4.97], radius: 3.0}
      - {center: [16.101, 23.952, 19.871], radius: 3.0}
      - {center: [19.804, 24.524, 18.473], radius: 3.0}
      - {center: [23.508, 25.097, 17.074], radius: 3.0}
      - {center: [27.211, 25.669, 15.675], radius: 3.0}
      - {center: [30.915, 26.242, 14.277], radius: 3.0}
      - {center: [34.618, 26.814, 12.878], radius: 3.0}
      - {center: [38.322, 27.387, 11.479], radius: 3.0}
      - {center: [42.025, 27.959, 10.081], radius: 3.0}
      - {center: [45.729, 28.532, 8.682], radius: 3.0}
      - {center: [17.554, 23.62, 23.583], radius: 3.0}
      - {center: [21.257, 24.192, 22.185], radius: 3.0}
      - {center: [24.961, 24.765, 20.786], radius: 3.0}
      - {center: [28.664, 25.337, 19.387], radius: 3.0}
      - {center: [32.368, 25.91, 17.989], radius: 3.0}
      - {center: [36.071, 26.482, 16.59], radius: 3.0}
      - {center: [39.775, 27.055, 15.191], radius: 3.0}
      - {center: [43.478, 27.627, 13.793], radius: 3.0}
      - {center: [47.182, 28.2, 12.394], radius: 3.0}
      - {center: [19.007, 23.288, 27.295], radius: 3.0}
      - {center: [33.821, 25.578, 21.701], radius: 3.0}
      - {center: [37.524, 26.15, 20.302], radius: 3.0}
      - {center: [41.228, 26.723, 18.903], radius: 3.0}
      - {center: [44.931, 27.295, 17.505], radius: 3.0}
      - {center: [48.635, 27.868, 16.106], radius: 3.0}
      - {center: [20.46, 22.956, 31.007], radius: 3.0}
      - {center: [35.274, 25.246, 25.412], radius: 3.0}
      - {center: [38.978, 25.818, 24.014], radius: 3.0}
      - {center: [42.681, 26.391, 22.615], radius: 3.0}
      - {center: [46.385, 26.963, 21.216], radius: 3.0}
      - {center: [21.913, 22.624, 34.719], radius: 3.0}
      - {center: [25.617, 23.196, 33.32], radius: 3.0}
      - {center: [29.32, 23.769, 31.922], radius: 3.0}
      - {center: [33.024, 24.341, 30.523], radius: 3.0}
      - {center: [36.727, 24.914, 29.124], radius: 3.0}
      - {center: [40.431, 25.486, 27.726], radius: 3.0}
      - {center: [44.134, 26.059, 26.327], radius: 3.0}
      - {center: [47.838, 26.631, 24.928], radius: 3.0}
      - {center: [23.366, 22.292, 38.431], radius: 3.0}
      - {center: [27.07, 22.864, 37.032], radius: 3.0}
      - {center: [30.773, 23.437, 35.634], radius: 3.0}
      - {center: [34.477, 24.009, 34.235], radius: 3.0}
      - {center: [38.18, 24.582, 32.836], radius: 3.0}
      - {center: [41.884, 25.154, 31.438], radius: 3.0}
      - {center: [45.587, 25.727, 30.039], radius: 3.0}
      - {center: [49.291, 26.299, 28.64], radius: 3.0}
    oracle: {waypoints: [[34.135, 9.117, 15.795], [29.25, 23.25, 24.75], [29.25, 26.25, 25.25], [30.504, 43.615, 20.302]], planned_length: 38.5708, driven_length: 38.0909, optimal_time: 12.697, step_limit: 77, oracle_steps: 44, min_clearance: 2.967, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6638, average_visibility: 6.7318, dispersion: 1.2009, characteristic_dimension: 6.8075, tortuosity: 1.1026, trap_depth: 0.0091, score: 0.2875}
  - name: wall_hole-hard-040
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 72
    start: {position: [12.902, 12.271, 19.684], heading: 1.406, pitch: 0.0}
    target: {center: [23.198, 40.957, 19.805], radius: 2.0}
    obstacles:
      - {center: [39.991, 20.813, 18.88], radius: 3.0}
      - {center: [37.429, 21.72, 21.815], radius: 3.0}
      - {center: [34.868, 22.627, 24.751], radius: 3.0}
      - {center: [32.307, 23.534, 27.686], radius: 3.0}
      - {center: [29.745, 24.441, 30.621], radius: 3.0}
      - {center: [27.184, 25.348, 33.557], radius: 3.0}
      - {center: [24.622, 26.255, 36.492], radius: 3.0}
      - {center: [22.061, 27.162, 39.427], radius: 3.0}
      - {center: [19.499, 28.069, 42.363], radius: 3.0}
      - {center: [37.232, 21.815, 16.163], radius: 3.0}
      - {center: [34.67, 22.722, 19.098], radius: 3.0}
      - {center: [32.109, 23.629, 22.033], radius: 3.0}
      - {center: [21.863, 27.257, 33.775], radius: 3.0}
      - {center: [19.301, 28.164, 36.71], radius: 3.0}
      - {center: [16.74, 29.071, 39.645], radius: 3.0}
      - {center: [34.473, 22.817, 13.445], radius: 3.0}
      - {center: [31.911, 23.724, 16.381], radius: 3.0}
      - {center: [29.35, 24.631, 19.316], radius: 3.0}
      - {center: [26.788, 25.538, 22.251], radius: 3.0}
      - {center: [19.104, 28.259, 31.058], radius: 3.0}
      - {center: [16.542, 29.166, 33.993], radius: 3.0}
      - {center: [13.981, 30.073, 36.928], radius: 3.0}
      - {center: [31.713, 23.819, 10.728], radius: 3.0}
      - {center: [29.152, 24.726, 13.663], radius: 3.0}
      - {center: [26.59, 25.633, 16.599], radius: 3.0}
      - {center: [24.029, 26.54, 19.534], radius: 3.0}
      - {center: [21.468, 27.447, 22.47], radius: 3.0}
      - {center: [18.906, 28.354, 25.405], radius: 3.0}
      - {center: [16.345, 29.261, 28.34], radius: 3.0}
      - {center: [13.783, 30.168, 31.276], radius: 3.0}
      - {center: [11.222, 31.074, 34.211], radius: 3.0}
      - {center: [28.954, 24.821, 8.011], radius: 3.0}
      - {center: [26.393, 25.728, 10.946], radius: 3.0}
      - {center: [23.831, 26.635, 13.882], radius: 3.0}
      - {center: [21.27, 27.542, 16.817], radius: 3.0}
      - {center: [18.708, 28.448, 19.752], radius: 3.0}
      - {center: [16.147, 29.355, 22.688], radius: 3.0}
      - {center: [13.585, 30.262, 25.623], radius: 3.0}
      - {center: [11.024, 31.169, 28.558], radius: 3.0}
      - {center: [8.463, 32.076, 31.494], radius: 3.0}
      - {center: [26.195, 25.823, 5.294], radius: 3.0}
      - {center: [23.634, 26.729, 8.229], radius: 3.0}
      - {center: [21.072, 27.636, 11.164], radius: 3.0}
      - {center: [18.511, 28.543, 14.1], radius: 3.0}
      - {center: [15.949, 29.45, 17.035], radius: 3.0}
      - {center: [13.388, 30.357, 19.97], radius: 3.0}
      - {center: [10.826, 31.264, 22.906], radius: 3.0}
      - {center: [8.265, 32.171, 25.841], radius: 3.0}
      - {center: [5.703, 33.078, 28.777], radius: 3.0}
      - {center: [23.436, 26.824, 2.576], radius: 3.0}
      - {center: [20.874, 27.731, 5.512], radius: 3.0}
      - {center: [18.313, 28.638, 8.447], radius: 3.0}
      - {center: [15.752, 29.545, 11.382], radius: 3.0}
      - {center: [13.19, 30.452, 14.318], radius: 3.0}
      - {center: [10.629, 31.359, 17.253], radius: 3.0}
      - {center: [8.067, 32.266, 20.189], radius: 3.0}
      - {center: [5.506, 33.173, 23.124], radius: 3.0}
      - {center: [2.944, 34.08, 26.059], radius: 3.0}
      - {center: [18.115, 28.733, 2.795], radius: 3.0}
      - {center: [15.554, 29.64, 5.73], radius: 3.0}
      - {center: [12.992, 30.547, 8.665], radius: 3.0}
      - {center: [10.431, 31.454, 11.601], radius: 3.0}
      - {center: [7.869, 32.361, 14.536], radius: 3.0}
      - {center: [5.308, 33.268, 17.471], radius: 3.0}
      - {center: [2.747, 34.175, 20.407], radius: 3.0}
      - {center: [0.185, 35.082, 23.342], radius: 3.0}
      - {center: [15.356, 29.735, 0.077], radius: 3.0}
      - {center: [12.795, 30.642, 3.013], radius: 3.0}
      - {center: [10.233, 31.549, 5.948], radius: 3.0}
      - {center: [7.672, 32.456, 8.883], radius: 3.0}
      - {center: [5.11, 33.363, 11.819], radius: 3.0}
      - {center: [2.549, 34.27, 14.754], radius: 3.0}
    oracle: {waypoints: [[12.902, 12.271, 19.684], [22.75, 24.75, 27.25], [24.25, 26.25, 27.25], [24.25, 29.25, 27.25], [23.198, 40.957, 19.805]], planned_length: 36.6404, driven_length: 35.85, optimal_time: 11.95, step_limit: 72, oracle_steps: 42, min_clearance: 2.6475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5307, average_visibility: 6.6713, dispersion: 1.4595, characteristic_dimension: 6.8323, tortuosity: 1.2022, trap_depth: 0.7739, score: 0.3287}
  - name: wall_hole-hard-041
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 79
    start: {position: [42.11, 13.349, 29.043], heading: 1.818, pitch: 0.0}
    target: {center: [38.933, 44.725, 36.445], radius: 2.0}
    obstacles:
      - {center: [32.436, 24.619, 48.077], radius: 3.0}
      - {center: [30.072, 25.131, 44.891], radius: 3.0}
      - {center: [27.708, 25.643, 41.705], radius: 3.0}
      - {center: [25.344, 26.155, 38.519], radius: 3.0}
      - {center: [22.98, 26.668, 35.333], radius: 3.0}
      - {center: [20.617, 27.18, 32.147], radius: 3.0}
      - {center: [18.253, 27.692, 28.962], radius: 3.0}
      - {center: [38.003, 24.959, 49.023], radius: 3.0}
      - {center: [35.639, 25.471, 45.837], radius: 3.0}
      - {center: [33.275, 25.983, 42.652], radius: 3.0}
      - {center: [30.911, 26.496, 39.466], radius: 3.0}
      - {center: [28.547, 27.008, 36.28], radius: 3.0}
      - {center: [26.183, 27.52, 33.094], radius: 3.0}
      - {center: [23.82, 28.032, 29.908], radius: 3.0}
      - {center: [21.456, 28.545, 26.722], radius: 3.0}
      - {center: [43.569, 25.299, 49.97], radius: 3.0}
      - {center: [41.205, 25.811, 46.784], radius: 3.0}
      - {center: [38.842, 26.324, 43.598], radius: 3.0}
      - {center: [36.478, 26.836, 40.412], radius: 3.0}
      - {center: [34.114, 27.348, 37.226], radius: 3.0}
      - {center: [24.659, 29.397, 24.483], radius: 3.0}
      - {center: [46.772, 26.152, 47.73], radius: 3.0}
      - {center: [44.408, 26.664, 44.545], radius: 3.0}
      - {center: [42.044, 27.176, 41.359], radius: 3.0}
      - {center: [39.681, 27.689, 38.173], radius: 3.0}
      - {center: [37.317, 28.201, 34.987], radius: 3.0}
      - {center: [34.953, 28.713, 31.801], radius: 3.0}
      - {center: [27.861, 30.25, 22.243], radius: 3.0}
      - {center: [49.975, 27.004, 45.491], radius: 3.0}
      - {center: [47.611, 27.517, 42.305], radius: 3.0}
      - {center: [45.247, 28.029, 39.119], radius: 3.0}
      - {center: [42.883, 28.541, 35.933], radius: 3.0}
      - {center: [40.52, 29.053, 32.748], radius: 3.0}
      - {center: [38.156, 29.566, 29.562], radius: 3.0}
      - {center: [35.792, 30.078, 26.376], radius: 3.0}
      - {center: [33.428, 30.59, 23.19], radius: 3.0}
      - {center: [31.064, 31.102, 20.004], radius: 3.0}
      - {center: [48.45, 28.882, 36.88], radius: 3.0}
      - {center: [46.086, 29.394, 33.694], radius: 3.0}
      - {center: [43.723, 29.906, 30.508], radius: 3.0}
      - {center: [41.359, 30.418, 27.322], radius: 3.0}
      - {center: [38.995, 30.931, 24.136], radius: 3.0}
      - {center: [36.631, 31.443, 20.951], radius: 3.0}
      - {center: [34.267, 31.955, 17.765], radius: 3.0}
      - {center: [49.289, 30.246, 31.455], radius: 3.0}
      - {center: [46.925, 30.759, 28.269], radius: 3.0}
      - {center: [44.562, 31.271, 25.083], radius: 3.0}
      - {center: [42.198, 31.783, 21.897], radius: 3.0}
      - {center: [39.834, 32.295, 18.711], radius: 3.0}
      - {center: [37.47, 32.808, 15.525], radius: 3.0}
      - {center: [47.764, 32.124, 22.844], radius: 3.0}
      - {center: [45.401, 32.636, 19.658], radius: 3.0}
      - {center: [43.037, 33.148, 16.472], radius: 3.0}
      - {center: [40.673, 33.66, 13.286], radius: 3.0}
      - {center: [48.603, 33.488, 17.418], radius: 3.0}
      - {center: [46.24, 34.001, 14.233], radius: 3.0}
      - {center: [43.876, 34.513, 11.047], radius: 3.0}
    oracle: {waypoints: [[42.11, 13.349, 29.043], [30.75, 26.25, 28.75], [30.25, 28.75, 28.75], [30.75, 31.75, 28.75], [38.933, 44.725, 36.445]], planned_length: 39.9448, driven_length: 39.4983, optimal_time: 13.1661, step_limit: 79, oracle_steps: 43, min_clearance: 2.5218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5238, average_visibility: 6.7521, dispersion: 1.4658, characteristic_dimension: 6.8817, tortuosity: 1.2331, trap_depth: 0.2703, score: 0.3179}
  - name: wall_hole-hard-042
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 84
    start: {position: [24.742, 44.649, 24.464], heading: -2.38, pitch: 0.0}
    target: {center: [12.745, 14.902, 34.965], radius: 2.0}
    obstacles:
      - {center: [38.88, 20.06, 26.217], radius: 3.0}
      - {center: [35.586, 20.612, 24.017], radius: 3.0}
      - {center: [32.292, 21.163, 21.816], radius: 3.0}
      - {center: [28.997, 21.715, 19.615], radius: 3.0}
      - {center: [25.703, 22.267, 17.414], radius: 3.0}
      - {center: [22.409, 22.819, 15.214], radius: 3.0}
      - {center: [19.114, 23.371, 13.013], radius: 3.0}
      - {center: [15.82, 23.922, 10.812], radius: 3.0}
      - {center: [12.526, 24.474, 8.611], radius: 3.0}
      - {center: [37.112, 21.867, 29.317], radius: 3.0}
      - {center: [33.818, 22.419, 27.116], radius: 3.0}
      - {center: [23.935, 24.074, 20.514], radius: 3.0}
      - {center: [20.641, 24.626, 18.313], radius: 3.0}
      - {center: [17.346, 25.178, 16.113], radius: 3.0}
      - {center: [14.052, 25.73, 13.912], radius: 3.0}
      - {center: [10.758, 26.281, 11.711], radius: 3.0}
      - {center: [35.344, 23.675, 32.417], radius: 3.0}
      - {center: [32.05, 24.226, 30.216], radius: 3.0}
      - {center: [22.167, 25.882, 23.614], radius: 3.0}
      - {center: [18.873, 26.433, 21.413], radius: 3.0}
      - {center: [15.578, 26.985, 19.212], radius: 3.0}
      - {center: [12.284, 27.537, 17.012], radius: 3.0}
      - {center: [8.99, 28.089, 14.811], radius: 3.0}
      - {center: [33.576, 25.482, 35.516], radius: 3.0}
      - {center: [30.282, 26.034, 33.315], radius: 3.0}
      - {center: [26.988, 26.585, 31.115], radius: 3.0}
      - {center: [23.693, 27.137, 28.914], radius: 3.0}
      - {center: [20.399, 27.689, 26.713], radius: 3.0}
      - {center: [17.105, 28.241, 24.513], radius: 3.0}
      - {center: [13.81, 28.792, 22.312], radius: 3.0}
      - {center: [10.516, 29.344, 20.111], radius: 3.0}
      - {center: [7.222, 29.896, 17.91], radius: 3.0}
      - {center: [31.808, 27.289, 38.616], radius: 3.0}
      - {center: [28.514, 27.841, 36.415], radius: 3.0}
      - {center: [25.22, 28.393, 34.214], radius: 3.0}
      - {center: [21.925, 28.945, 32.014], radius: 3.0}
      - {center: [18.631, 29.496, 29.813], radius: 3.0}
      - {center: [15.337, 30.048, 27.612], radius: 3.0}
      - {center: [12.042, 30.6, 25.412], radius: 3.0}
      - {center: [8.748, 31.152, 23.211], radius: 3.0}
      - {center: [5.454, 31.703, 21.01], radius: 3.0}
      - {center: [30.04, 29.097, 41.715], radius: 3.0}
      - {center: [26.746, 29.648, 39.515], radius: 3.0}
      - {center: [23.452, 30.2, 37.314], radius: 3.0}
      - {center: [20.157, 30.752, 35.113], radius: 3.0}
      - {center: [16.863, 31.304, 32.913], radius: 3.0}
      - {center: [13.569, 31.855, 30.712], radius: 3.0}
      - {center: [10.274, 32.407, 28.511], radius: 3.0}
      - {center: [6.98, 32.959, 26.31], radius: 3.0}
      - {center: [3.686, 33.511, 24.11], radius: 3.0}
      - {center: [28.272, 30.904, 44.815], radius: 3.0}
      - {center: [24.978, 31.456, 42.614], radius: 3.0}
      - {center: [21.684, 32.007, 40.414], radius: 3.0}
      - {center: [18.389, 32.559, 38.213], radius: 3.0}
      - {center: [15.095, 33.111, 36.012], radius: 3.0}
      - {center: [11.801, 33.663, 33.812], radius: 3.0}
      - {center: [8.506, 34.214, 31.611], radius: 3.0}
      - {center: [5.212, 34.766, 29.41], radius: 3.0}
      - {center: [1.918, 35.318, 27.209], radius: 3.0}
      - {center: [26.504, 32.711, 47.915], radius: 3.0}
      - {center: [23.21, 33.263, 45.714], radius: 3.0}
      - {center: [19.916, 33.815, 43.513], radius: 3.0}
      - {center: [16.621, 34.366, 41.313], radius: 3.0}
      - {center: [13.327, 34.918, 39.112], radius: 3.0}
      - {center: [10.033, 35.47, 36.911], radius: 3.0}
      - {center: [6.739, 36.022, 34.71], radius: 3.0}
      - {center: [3.444, 36.573, 32.51], radius: 3.0}
      - {center: [0.15, 37.125, 30.309], radius: 3.0}
      - {center: [21.442, 35.07, 48.814], radius: 3.0}
      - {center: [18.148, 35.622, 46.613], radius: 3.0}
      - {center: [14.853, 36.174, 44.412], radius: 3.0}
      - {center: [11.559, 36.726, 42.212], radius: 3.0}
      - {center: [8.265, 37.277, 40.011], radius: 3.0}
      - {center: [4.971, 37.829, 37.81], radius: 3.0}
      - {center: [1.676, 38.381, 35.609], radius: 3.0}
    oracle: {waypoints: [[24.742, 44.649, 24.464], [27.75, 25.25, 24.75], [26.75, 23.25, 26.25], [17.75, 14.75, 34.75], [12.745, 14.902, 34.965]], planned_length: 42.3541, driven_length: 41.7887, optimal_time: 13.9296, step_limit: 84, oracle_steps: 51, min_clearance: 2.558, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5003, average_visibility: 6.6999, dispersion: 1.2554, characteristic_dimension: 6.8062, tortuosity: 1.2549, trap_depth: 0.1349, score: 0.3157}
  - name: wall_hole-hard-043
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 79
    start: {position: [11.576, 16.067, 24.586], heading: 0.441, pitch: 0.0}
    target: {center: [41.387, 32.881, 19.78], radius: 2.0}
    obstacles:
      - {center: [32.382, 18.786, 43.283], radius: 3.0}
      - {center: [30.395, 21.838, 41.628], radius: 3.0}
      - {center: [28.407, 24.889, 39.973], radius: 3.0}
      - {center: [26.419, 27.94, 38.318], radius: 3.0}
      - {center: [24.431, 30.991, 36.664], radius: 3.0}
      - {center: [22.443, 34.043, 35.009], radius: 3.0}
      - {center: [20.455, 37.094, 33.354], radius: 3.0}
      - {center: [18.468, 40.145, 31.699], radius: 3.0}
      - {center: [16.48, 43.196, 30.045], radius: 3.0}
      - {center: [32.763, 17.083, 39.684], radius: 3.0}
      - {center: [30.775, 20.134, 38.029], radius: 3.0}
      - {center: [28.788, 23.185, 36.374], radius: 3.0}
      - {center: [26.8, 26.236, 34.719], radius: 3.0}
      - {center: [20.836, 35.39, 29.755], radius: 3.0}
      - {center: [18.848, 38.441, 28.1], radius: 3.0}
      - {center: [16.861, 41.493, 26.446], radius: 3.0}
      - {center: [33.144, 15.379, 36.085], radius: 3.0}
      - {center: [31.156, 18.43, 34.43], radius: 3.0}
      - {center: [29.168, 21.481, 32.775], radius: 3.0}
      - {center: [27.18, 24.533, 31.12], radius: 3.0}
      - {center: [21.217, 33.686, 26.156], radius: 3.0}
      - {center: [19.229, 36.738, 24.501], radius: 3.0}
      - {center: [17.241, 39.789, 22.847], radius: 3.0}
      - {center: [33.525, 13.675, 32.486], radius: 3.0}
      - {center: [31.537, 16.726, 30.831], radius: 3.0}
      - {center: [29.549, 19.778, 29.176], radius: 3.0}
      - {center: [27.561, 22.829, 27.522], radius: 3.0}
      - {center: [25.573, 25.88, 25.867], radius: 3.0}
      - {center: [23.586, 28.931, 24.212], radius: 3.0}
      - {center: [21.598, 31.983, 22.557], radius: 3.0}
      - {center: [19.61, 35.034, 20.902], radius: 3.0}
      - {center: [17.622, 38.085, 19.248], radius: 3.0}
      - {center: [33.905, 11.971, 28.887], radius: 3.0}
      - {center: [31.918, 15.023, 27.232], radius: 3.0}
      - {center: [29.93, 18.074, 25.577], radius: 3.0}
      - {center: [27.942, 21.125, 23.923], radius: 3.0}
      - {center: [25.954, 24.176, 22.268], radius: 3.0}
      - {center: [23.966, 27.228, 20.613], radius: 3.0}
      - {center: [21.978, 30.279, 18.958], radius: 3.0}
      - {center: [19.991, 33.33, 17.304], radius: 3.0}
      - {center: [18.003, 36.382, 15.649], radius: 3.0}
      - {center: [34.286, 10.268, 25.288], radius: 3.0}
      - {center: [32.298, 13.319, 23.633], radius: 3.0}
      - {center: [30.311, 16.37, 21.978], radius: 3.0}
      - {center: [28.323, 19.421, 20.324], radius: 3.0}
      - {center: [26.335, 22.473, 18.669], radius: 3.0}
      - {center: [24.347, 25.524, 17.014], radius: 3.0}
      - {center: [22.359, 28.575, 15.359], radius: 3.0}
      - {center: [20.371, 31.627, 13.705], radius: 3.0}
      - {center: [18.384, 34.678, 12.05], radius: 3.0}
      - {center: [34.667, 8.564, 21.689], radius: 3.0}
      - {center: [32.679, 11.615, 20.034], radius: 3.0}
      - {center: [30.691, 14.666, 18.38], radius: 3.0}
      - {center: [28.703, 17.718, 16.725], radius: 3.0}
      - {center: [26.716, 20.769, 15.07], radius: 3.0}
      - {center: [24.728, 23.82, 13.415], radius: 3.0}
      - {center: [22.74, 26.872, 11.76], radius: 3.0}
      - {center: [20.752, 29.923, 10.106], radius: 3.0}
      - {center: [18.764, 32.974, 8.451], radius: 3.0}
      - {center: [35.048, 6.86, 18.09], radius: 3.0}
      - {center: [33.06, 9.911, 16.435], radius: 3.0}
      - {center: [31.072, 12.963, 14.781], radius: 3.0}
      - {center: [29.084, 16.014, 13.126], radius: 3.0}
      - {center: [27.096, 19.065, 11.471], radius: 3.0}
      - {center: [25.109, 22.117, 9.816], radius: 3.0}
      - {center: [23.121, 25.168, 8.162], radius: 3.0}
      - {center: [21.133, 28.219, 6.507], radius: 3.0}
      - {center: [19.145, 31.27, 4.852], radius: 3.0}
      - {center: [35.428, 5.156, 14.491], radius: 3.0}
      - {center: [33.441, 8.208, 12.836], radius: 3.0}
      - {center: [31.453, 11.259, 11.182], radius: 3.0}
      - {center: [29.465, 14.31, 9.527], radius: 3.0}
      - {center: [27.477, 17.362, 7.872], radius: 3.0}
      - {center: [25.489, 20.413, 6.217], radius: 3.0}
      - {center: [23.501, 23.464, 4.563], radius: 3.0}
      - {center: [21.514, 26.515, 2.908], radius: 3.0}
      - {center: [19.526, 29.567, 1.253], radius: 3.0}
    oracle: {waypoints: [[11.576, 16.067, 24.586], [22.25, 28.25, 29.75], [23.75, 29.75, 29.75], [25.75, 30.75, 29.25], [41.387, 32.881, 19.78]], planned_length: 39.8182, driven_length: 39.3852, optimal_time: 13.1284, step_limit: 79, oracle_steps: 43, min_clearance: 2.694, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5563, average_visibility: 6.6949, dispersion: 1.3251, characteristic_dimension: 6.8834, tortuosity: 1.1521, trap_depth: 0.3912, score: 0.3087}
  - name: wall_hole-hard-044
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 74
    start: {position: [42.34, 32.252, 26.198], heading: 3.051, pitch: 0.0}
    target: {center: [12.514, 19.648, 24.964], radius: 2.0}
    obstacles:
      - {center: [25.426, 32.219, 47.277], radius: 3.0}
      - {center: [26.865, 28.999, 45.39], radius: 3.0}
      - {center: [28.304, 25.779, 43.503], radius: 3.0}
      - {center: [29.743, 22.558, 41.617], radius: 3.0}
      - {center: [31.182, 19.338, 39.73], radius: 3.0}
      - {center: [32.621, 16.118, 37.844], radius: 3.0}
      - {center: [34.06, 12.898, 35.957], radius: 3.0}
      - {center: [35.499, 9.677, 34.07], radius: 3.0}
      - {center: [36.938, 6.457, 32.184], radius: 3.0}
      - {center: [24.815, 34.011, 43.753], radius: 3.0}
      - {center: [26.254, 30.79, 41.866], radius: 3.0}
      - {center: [27.693, 27.57, 39.98], radius: 3.0}
      - {center: [29.132, 24.35, 38.093], radius: 3.0}
      - {center: [30.571, 21.129, 36.206], radius: 3.0}
      - {center: [32.01, 17.909, 34.32], radius: 3.0}
      - {center: [33.449, 14.689, 32.433], radius: 3.0}
      - {center: [34.888, 11.469, 30.547], radius: 3.0}
      - {center: [36.326, 8.248, 28.66], radius: 3.0}
      - {center: [24.204, 35.802, 40.229], radius: 3.0}
      - {center: [25.643, 32.582, 38.342], radius: 3.0}
      - {center: [27.082, 29.361, 36.456], radius: 3.0}
      - {center: [28.521, 26.141, 34.569], radius: 3.0}
      - {center: [29.959, 22.921, 32.682], radius: 3.0}
      - {center: [31.398, 19.7, 30.796], radius: 3.0}
      - {center: [32.837, 16.48, 28.909], radius: 3.0}
      - {center: [34.276, 13.26, 27.023], radius: 3.0}
      - {center: [35.715, 10.04, 25.136], radius: 3.0}
      - {center: [23.593, 37.593, 36.705], radius: 3.0}
      - {center: [27.909, 27.932, 31.045], radius: 3.0}
      - {center: [29.348, 24.712, 29.159], radius: 3.0}
      - {center: [30.787, 21.492, 27.272], radius: 3.0}
      - {center: [32.226, 18.272, 25.385], radius: 3.0}
      - {center: [33.665, 15.051, 23.499], radius: 3.0}
      - {center: [35.104, 11.831, 21.612], radius: 3.0}
      - {center: [22.981, 39.385, 33.181], radius: 3.0}
      - {center: [27.298, 29.724, 27.521], radius: 3.0}
      - {center: [28.737, 26.503, 25.635], radius: 3.0}
      - {center: [30.176, 23.283, 23.748], radius: 3.0}
      - {center: [31.615, 20.063, 21.862], radius: 3.0}
      - {center: [33.054, 16.843, 19.975], radius: 3.0}
      - {center: [34.493, 13.622, 18.088], radius: 3.0}
      - {center: [22.37, 41.176, 29.657], radius: 3.0}
      - {center: [23.809, 37.956, 27.771], radius: 3.0}
      - {center: [25.248, 34.735, 25.884], radius: 3.0}
      - {center: [26.687, 31.515, 23.997], radius: 3.0}
      - {center: [28.126, 28.295, 22.111], radius: 3.0}
      - {center: [29.565, 25.074, 20.224], radius: 3.0}
      - {center: [31.004, 21.854, 18.338], radius: 3.0}
      - {center: [32.443, 18.634, 16.451], radius: 3.0}
      - {center: [33.882, 15.414, 14.565], radius: 3.0}
      - {center: [21.759, 42.967, 26.133], radius: 3.0}
      - {center: [23.198, 39.747, 24.247], radius: 3.0}
      - {center: [24.637, 36.527, 22.36], radius: 3.0}
      - {center: [26.076, 33.306, 20.474], radius: 3.0}
      - {center: [27.515, 30.086, 18.587], radius: 3.0}
      - {center: [28.954, 26.866, 16.7], radius: 3.0}
      - {center: [30.393, 23.645, 14.814], radius: 3.0}
      - {center: [31.831, 20.425, 12.927], radius: 3.0}
      - {center: [33.27, 17.205, 11.041], radius: 3.0}
      - {center: [21.148, 44.758, 22.61], radius: 3.0}
      - {center: [22.587, 41.538, 20.723], radius: 3.0}
      - {center: [24.026, 38.318, 18.836], radius: 3.0}
      - {center: [25.464, 35.098, 16.95], radius: 3.0}
      - {center: [26.903, 31.877, 15.063], radius: 3.0}
      - {center: [28.342, 28.657, 13.177], radius: 3.0}
      - {center: [29.781, 25.437, 11.29], radius: 3.0}
      - {center: [31.22, 22.217, 9.403], radius: 3.0}
      - {center: [32.659, 18.996, 7.517], radius: 3.0}
      - {center: [20.536, 46.55, 19.086], radius: 3.0}
      - {center: [21.975, 43.33, 17.199], radius: 3.0}
      - {center: [23.414, 40.109, 15.313], radius: 3.0}
      - {center: [24.853, 36.889, 13.426], radius: 3.0}
      - {center: [26.292, 33.669, 11.539], radius: 3.0}
      - {center: [27.731, 30.448, 9.653], radius: 3.0}
      - {center: [29.17, 27.228, 7.766], radius: 3.0}
      - {center: [30.609, 24.008, 5.88], radius: 3.0}
      - {center: [32.048, 20.788, 3.993], radius: 3.0}
    oracle: {waypoints: [[42.34, 32.252, 26.198], [27.25, 33.75, 31.75], [24.25, 32.25, 31.75], [12.514, 19.648, 24.964]], planned_length: 38.012, driven_length: 36.8806, optimal_time: 12.2935, step_limit: 74, oracle_steps: 41, min_clearance: 2.7256, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.532, average_visibility: 6.6585, dispersion: 1.29, characteristic_dimension: 6.75, tortuosity: 1.1731, trap_depth: 0.3319, score: 0.3127}
  - name: wall_hole-hard-045
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 79
    start: {position: [21.419, 15.772, 9.335], heading: 1.188, pitch: 0.0}
    target: {center: [38.08, 42.949, 11.446], radius: 2.0}
    obstacles:
      - {center: [45.804, 19.271, 22.753], radius: 3.0}
      - {center: [42.439, 21.27, 23.578], radius: 3.0}
      - {center: [39.074, 23.269, 24.402], radius: 3.0}
      - {center: [35.708, 25.268, 25.227], radius: 3.0}
      - {center: [32.343, 27.267, 26.051], radius: 3.0}
      - {center: [28.978, 29.266, 26.876], radius: 3.0}
      - {center: [25.613, 31.265, 27.7], radius: 3.0}
      - {center: [22.248, 33.264, 28.525], radius: 3.0}
      - {center: [18.883, 35.263, 29.349], radius: 3.0}
      - {center: [45.235, 19.924, 18.848], radius: 3.0}
      - {center: [41.869, 21.923, 19.673], radius: 3.0}
      - {center: [38.504, 23.922, 20.497], radius: 3.0}
      - {center: [35.139, 25.92, 21.322], radius: 3.0}
      - {center: [31.774, 27.919, 22.146], radius: 3.0}
      - {center: [21.678, 33.916, 24.62], radius: 3.0}
      - {center: [18.313, 35.915, 25.444], radius: 3.0}
      - {center: [44.665, 20.576, 14.943], radius: 3.0}
      - {center: [41.3, 22.575, 15.768], radius: 3.0}
      - {center: [37.935, 24.574, 16.592], radius: 3.0}
      - {center: [34.57, 26.573, 17.417], radius: 3.0}
      - {center: [31.205, 28.572, 18.241], radius: 3.0}
      - {center: [17.744, 36.568, 21.539], radius: 3.0}
      - {center: [44.096, 21.228, 11.038], radius: 3.0}
      - {center: [40.731, 23.227, 11.862], radius: 3.0}
      - {center: [37.366, 25.226, 12.687], radius: 3.0}
      - {center: [34.0, 27.225, 13.511], radius: 3.0}
      - {center: [30.635, 29.224, 14.336], radius: 3.0}
      - {center: [27.27, 31.223, 15.16], radius: 3.0}
      - {center: [23.905, 33.222, 15.985], radius: 3.0}
      - {center: [20.54, 35.221, 16.809], radius: 3.0}
      - {center: [17.175, 37.22, 17.634], radius: 3.0}
      - {center: [43.527, 21.881, 7.133], radius: 3.0}
      - {center: [40.161, 23.879, 7.957], radius: 3.0}
      - {center: [36.796, 25.878, 8.782], radius: 3.0}
      - {center: [33.431, 27.877, 9.606], radius: 3.0}
      - {center: [30.066, 29.876, 10.431], radius: 3.0}
      - {center: [26.701, 31.875, 11.255], radius: 3.0}
      - {center: [23.336, 33.874, 12.08], radius: 3.0}
      - {center: [19.97, 35.873, 12.904], radius: 3.0}
      - {center: [16.605, 37.872, 13.729], radius: 3.0}
      - {center: [42.957, 22.533, 3.228], radius: 3.0}
      - {center: [39.592, 24.532, 4.052], radius: 3.0}
      - {center: [36.227, 26.531, 4.877], radius: 3.0}
      - {center: [32.862, 28.53, 5.701], radius: 3.0}
      - {center: [29.497, 30.529, 6.526], radius: 3.0}
      - {center: [26.131, 32.528, 7.35], radius: 3.0}
      - {center: [22.766, 34.527, 8.175], radius: 3.0}
      - {center: [19.401, 36.525, 8.999], radius: 3.0}
      - {center: [16.036, 38.524, 9.824], radius: 3.0}
      - {center: [39.023, 25.184, 0.147], radius: 3.0}
      - {center: [35.658, 27.183, 0.971], radius: 3.0}
      - {center: [32.292, 29.182, 1.796], radius: 3.0}
      - {center: [28.927, 31.181, 2.62], radius: 3.0}
      - {center: [25.562, 33.18, 3.445], radius: 3.0}
      - {center: [22.197, 35.179, 4.269], radius: 3.0}
      - {center: [18.832, 37.178, 5.094], radius: 3.0}
      - {center: [15.467, 39.177, 5.918], radius: 3.0}
      - {center: [21.628, 35.831, 0.364], radius: 3.0}
      - {center: [18.262, 37.83, 1.189], radius: 3.0}
      - {center: [14.897, 39.829, 2.013], radius: 3.0}
    oracle: {waypoints: [[21.419, 15.772, 9.335], [25.75, 29.25, 20.25], [26.75, 31.25, 20.75], [28.25, 32.75, 20.75], [38.08, 42.949, 11.446]], planned_length: 39.236, driven_length: 39.1093, optimal_time: 13.0364, step_limit: 79, oracle_steps: 48, min_clearance: 2.7364, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5222, average_visibility: 6.6745, dispersion: 1.27, characteristic_dimension: 6.8013, tortuosity: 1.2281, trap_depth: 1.3781, score: 0.3427}
  - name: wall_hole-hard-046
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 81
    start: {position: [20.526, 43.765, 25.903], heading: -0.938, pitch: 0.0}
    target: {center: [30.253, 9.707, 19.507], radius: 2.0}
    obstacles:
      - {center: [3.577, 20.768, 23.562], radius: 3.0}
      - {center: [6.524, 21.105, 26.246], radius: 3.0}
      - {center: [9.471, 21.443, 28.929], radius: 3.0}
      - {center: [12.418, 21.781, 31.612], radius: 3.0}
      - {center: [15.365, 22.118, 34.296], radius: 3.0}
      - {center: [18.312, 22.456, 36.979], radius: 3.0}
      - {center: [21.26, 22.794, 39.662], radius: 3.0}
      - {center: [24.207, 23.132, 42.346], radius: 3.0}
      - {center: [27.154, 23.469, 45.029], radius: 3.0}
      - {center: [6.056, 22.017, 20.682], radius: 3.0}
      - {center: [9.003, 22.354, 23.366], radius: 3.0}
      - {center: [11.95, 22.692, 26.049], radius: 3.0}
      - {center: [14.897, 23.03, 28.732], radius: 3.0}
      - {center: [17.844, 23.367, 31.416], radius: 3.0}
      - {center: [20.792, 23.705, 34.099], radius: 3.0}
      - {center: [23.739, 24.043, 36.782], radius: 3.0}
      - {center: [26.686, 24.38, 39.466], radius: 3.0}
      - {center: [29.633, 24.718, 42.149], radius: 3.0}
      - {center: [8.535, 23.265, 17.802], radius: 3.0}
      - {center: [11.482, 23.603, 20.486], radius: 3.0}
      - {center: [14.429, 23.941, 23.169], radius: 3.0}
      - {center: [17.376, 24.279, 25.852], radius: 3.0}
      - {center: [20.324, 24.616, 28.536], radius: 3.0}
      - {center: [23.271, 24.954, 31.219], radius: 3.0}
      - {center: [26.218, 25.292, 33.903], radius: 3.0}
      - {center: [29.165, 25.629, 36.586], radius: 3.0}
      - {center: [32.112, 25.967, 39.269], radius: 3.0}
      - {center: [11.014, 24.514, 14.922], radius: 3.0}
      - {center: [19.856, 25.527, 22.972], radius: 3.0}
      - {center: [22.803, 25.865, 25.656], radius: 3.0}
      - {center: [25.75, 26.203, 28.339], radius: 3.0}
      - {center: [28.697, 26.541, 31.023], radius: 3.0}
      - {center: [31.644, 26.878, 33.706], radius: 3.0}
      - {center: [34.591, 27.216, 36.389], radius: 3.0}
      - {center: [13.493, 25.763, 12.042], radius: 3.0}
      - {center: [22.335, 26.776, 20.092], radius: 3.0}
      - {center: [25.282, 27.114, 22.776], radius: 3.0}
      - {center: [28.229, 27.452, 25.459], radius: 3.0}
      - {center: [31.176, 27.79, 28.143], radius: 3.0}
      - {center: [34.123, 28.127, 30.826], radius: 3.0}
      - {center: [37.07, 28.465, 33.509], radius: 3.0}
      - {center: [15.972, 27.012, 9.162], radius: 3.0}
      - {center: [18.919, 27.35, 11.846], radius: 3.0}
      - {center: [21.867, 27.688, 14.529], radius: 3.0}
      - {center: [24.814, 28.025, 17.213], radius: 3.0}
      - {center: [27.761, 28.363, 19.896], radius: 3.0}
      - {center: [30.708, 28.701, 22.579], radius: 3.0}
      - {center: [33.655, 29.038, 25.263], radius: 3.0}
      - {center: [36.602, 29.376, 27.946], radius: 3.0}
      - {center: [39.549, 29.714, 30.629], radius: 3.0}
      - {center: [18.451, 28.261, 6.282], radius: 3.0}
      - {center: [21.399, 28.599, 8.966], radius: 3.0}
      - {center: [24.346, 28.937, 11.649], radius: 3.0}
      - {center: [27.293, 29.274, 14.333], radius: 3.0}
      - {center: [30.24, 29.612, 17.016], radius: 3.0}
      - {center: [33.187, 29.95, 19.699], radius: 3.0}
      - {center: [36.134, 30.287, 22.383], radius: 3.0}
      - {center: [39.081, 30.625, 25.066], radius: 3.0}
      - {center: [42.028, 30.963, 27.749], radius: 3.0}
      - {center: [20.931, 29.51, 3.403], radius: 3.0}
      - {center: [23.878, 29.848, 6.086], radius: 3.0}
      - {center: [26.825, 30.185, 8.769], radius: 3.0}
      - {center: [29.772, 30.523, 11.453], radius: 3.0}
      - {center: [32.719, 30.861, 14.136], radius: 3.0}
      - {center: [35.666, 31.199, 16.819], radius: 3.0}
      - {center: [38.613, 31.536, 19.503], radius: 3.0}
      - {center: [41.56, 31.874, 22.186], radius: 3.0}
      - {center: [44.508, 32.212, 24.869], radius: 3.0}
      - {center: [23.41, 30.759, 0.523], radius: 3.0}
      - {center: [26.357, 31.097, 3.206], radius: 3.0}
      - {center: [29.304, 31.434, 5.889], radius: 3.0}
      - {center: [32.251, 31.772, 8.573], radius: 3.0}
      - {center: [35.198, 32.11, 11.256], radius: 3.0}
      - {center: [38.145, 32.447, 13.939], radius: 3.0}
      - {center: [41.092, 32.785, 16.623], radius: 3.0}
      - {center: [44.04, 33.123, 19.306], radius: 3.0}
      - {center: [46.987, 33.461, 21.989], radius: 3.0}
    oracle: {waypoints: [[20.526, 43.765, 25.903], [17.25, 27.75, 17.75], [17.25, 25.25, 17.75], [18.75, 23.25, 17.75], [30.253, 9.707, 19.507]], planned_length: 41.1225, driven_length: 40.2109, optimal_time: 13.4036, step_limit: 81, oracle_steps: 45, min_clearance: 2.5992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.703, dispersion: 1.257, characteristic_dimension: 6.8576, tortuosity: 1.1425, trap_depth: 0.1357, score: 0.3016}
  - name: wall_hole-hard-047
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 83
    start: {position: [12.026, 8.071, 38.115], heading: 0.788, pitch: 0.0}
    target: {center: [40.667, 28.262, 33.513], radius: 2.0}
    obstacles:
      - {center: [11.878, 35.393, 32.95], radius: 3.0}
      - {center: [13.457, 32.606, 30.555], radius: 3.0}
      - {center: [15.037, 29.819, 28.159], radius: 3.0}
      - {center: [16.617, 27.033, 25.763], radius: 3.0}
      - {center: [18.196, 24.246, 23.368], radius: 3.0}
      - {center: [19.776, 21.459, 20.972], radius: 3.0}
      - {center: [21.356, 18.673, 18.576], radius: 3.0}
      - {center: [22.935, 15.886, 16.181], radius: 3.0}
      - {center: [24.515, 13.099, 13.785], radius: 3.0}
      - {center: [13.609, 33.657, 36.111], radius: 3.0}
      - {center: [15.189, 30.871, 33.715], radius: 3.0}
      - {center: [16.769, 28.084, 31.32], radius: 3.0}
      - {center: [18.348, 25.297, 28.924], radius: 3.0}
      - {center: [19.928, 22.51, 26.528], radius: 3.0}
      - {center: [21.508, 19.724, 24.133], radius: 3.0}
      - {center: [23.087, 16.937, 21.737], radius: 3.0}
      - {center: [24.667, 14.15, 19.342], radius: 3.0}
      - {center: [26.247, 11.364, 16.946], radius: 3.0}
      - {center: [15.341, 31.922, 39.271], radius: 3.0}
      - {center: [16.92, 29.135, 36.876], radius: 3.0}
      - {center: [18.5, 26.348, 34.48], radius: 3.0}
      - {center: [20.08, 23.562, 32.085], radius: 3.0}
      - {center: [21.659, 20.775, 29.689], radius: 3.0}
      - {center: [23.239, 17.988, 27.293], radius: 3.0}
      - {center: [24.819, 15.201, 24.898], radius: 3.0}
      - {center: [26.398, 12.415, 22.502], radius: 3.0}
      - {center: [27.978, 9.628, 20.107], radius: 3.0}
      - {center: [17.072, 30.186, 42.432], radius: 3.0}
      - {center: [18.652, 27.399, 40.037], radius: 3.0}
      - {center: [20.231, 24.613, 37.641], radius: 3.0}
      - {center: [21.811, 21.826, 35.245], radius: 3.0}
      - {center: [23.391, 19.039, 32.85], radius: 3.0}
      - {center: [24.97, 16.253, 30.454], radius: 3.0}
      - {center: [26.55, 13.466, 28.058], radius: 3.0}
      - {center: [28.13, 10.679, 25.663], radius: 3.0}
      - {center: [29.709, 7.892, 23.267], radius: 3.0}
      - {center: [18.803, 28.45, 45.593], radius: 3.0}
      - {center: [20.383, 25.664, 43.197], radius: 3.0}
      - {center: [21.963, 22.877, 40.802], radius: 3.0}
      - {center: [23.542, 20.09, 38.406], radius: 3.0}
      - {center: [25.122, 17.304, 36.01], radius: 3.0}
      - {center: [26.702, 14.517, 33.615], radius: 3.0}
      - {center: [28.281, 11.73, 31.219], radius: 3.0}
      - {center: [29.861, 8.943, 28.824], radius: 3.0}
      - {center: [31.441, 6.157, 26.428], radius: 3.0}
      - {center: [20.535, 26.715, 48.753], radius: 3.0}
      - {center: [26.854, 15.568, 39.171], radius: 3.0}
      - {center: [28.433, 12.781, 36.775], radius: 3.0}
      - {center: [30.013, 9.995, 34.38], radius: 3.0}
      - {center: [31.593, 7.208, 31.984], radius: 3.0}
      - {center: [33.172, 4.421, 29.589], radius: 3.0}
      - {center: [27.005, 16.619, 44.727], radius: 3.0}
      - {center: [28.585, 13.832, 42.332], radius: 3.0}
      - {center: [30.165, 11.046, 39.936], radius: 3.0}
      - {center: [31.744, 8.259, 37.54], radius: 3.0}
      - {center: [33.324, 5.472, 35.145], radius: 3.0}
      - {center: [34.904, 2.686, 32.749], radius: 3.0}
      - {center: [28.737, 14.883, 47.888], radius: 3.0}
      - {center: [30.316, 12.097, 45.492], radius: 3.0}
      - {center: [31.896, 9.31, 43.097], radius: 3.0}
      - {center: [33.476, 6.523, 40.701], radius: 3.0}
      - {center: [35.055, 3.737, 38.306], radius: 3.0}
      - {center: [36.635, 0.95, 35.91], radius: 3.0}
      - {center: [32.048, 10.361, 48.653], radius: 3.0}
      - {center: [33.628, 7.574, 46.257], radius: 3.0}
      - {center: [35.207, 4.788, 43.862], radius: 3.0}
      - {center: [36.787, 2.001, 41.466], radius: 3.0}
    oracle: {waypoints: [[12.026, 8.071, 38.115], [22.75, 20.25, 45.75], [24.75, 21.75, 45.75], [40.667, 28.262, 33.513]], planned_length: 41.5408, driven_length: 41.2101, optimal_time: 13.7367, step_limit: 83, oracle_steps: 48, min_clearance: 2.7195, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5528, average_visibility: 6.6905, dispersion: 1.631, characteristic_dimension: 7.035, tortuosity: 1.1753, trap_depth: 0.1967, score: 0.3112}
  - name: wall_hole-hard-048
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 75
    start: {position: [42.111, 6.546, 29.095], heading: 2.107, pitch: 0.0}
    target: {center: [33.125, 35.641, 40.161], radius: 2.0}
    obstacles:
      - {center: [49.64, 20.532, 45.173], radius: 3.0}
      - {center: [47.225, 18.775, 47.833], radius: 3.0}
      - {center: [49.066, 22.377, 39.856], radius: 3.0}
      - {center: [46.651, 20.619, 42.517], radius: 3.0}
      - {center: [44.236, 18.862, 45.177], radius: 3.0}
      - {center: [41.821, 17.104, 47.837], radius: 3.0}
      - {center: [48.493, 24.222, 34.54], radius: 3.0}
      - {center: [46.077, 22.464, 37.2], radius: 3.0}
      - {center: [43.662, 20.706, 39.86], radius: 3.0}
      - {center: [41.247, 18.949, 42.52], radius: 3.0}
      - {center: [38.831, 17.191, 45.18], radius: 3.0}
      - {center: [36.416, 15.433, 47.841], radius: 3.0}
      - {center: [47.919, 26.066, 29.223], radius: 3.0}
      - {center: [45.503, 24.309, 31.883], radius: 3.0}
      - {center: [43.088, 22.551, 34.543], radius: 3.0}
      - {center: [40.673, 20.793, 37.204], radius: 3.0}
      - {center: [38.257, 19.036, 39.864], radius: 3.0}
      - {center: [31.012, 13.763, 47.844], radius: 3.0}
      - {center: [47.345, 27.911, 23.906], radius: 3.0}
      - {center: [44.929, 26.154, 26.566], radius: 3.0}
      - {center: [42.514, 24.396, 29.227], radius: 3.0}
      - {center: [40.099, 22.638, 31.887], radius: 3.0}
      - {center: [37.684, 20.88, 34.547], radius: 3.0}
      - {center: [35.268, 19.123, 37.207], radius: 3.0}
      - {center: [28.022, 13.85, 45.188], radius: 3.0}
      - {center: [44.356, 27.998, 21.25], radius: 3.0}
      - {center: [41.94, 26.241, 23.91], radius: 3.0}
      - {center: [39.525, 24.483, 26.57], radius: 3.0}
      - {center: [37.11, 22.725, 29.23], radius: 3.0}
      - {center: [34.694, 20.967, 31.891], radius: 3.0}
      - {center: [32.279, 19.21, 34.551], radius: 3.0}
      - {center: [29.864, 17.452, 37.211], radius: 3.0}
      - {center: [27.448, 15.694, 39.871], radius: 3.0}
      - {center: [25.033, 13.937, 42.531], radius: 3.0}
      - {center: [41.366, 28.085, 18.593], radius: 3.0}
      - {center: [38.951, 26.328, 21.253], radius: 3.0}
      - {center: [36.536, 24.57, 23.914], radius: 3.0}
      - {center: [34.12, 22.812, 26.574], radius: 3.0}
      - {center: [31.705, 21.055, 29.234], radius: 3.0}
      - {center: [29.29, 19.297, 31.894], radius: 3.0}
      - {center: [26.875, 17.539, 34.554], radius: 3.0}
      - {center: [24.459, 15.781, 37.215], radius: 3.0}
      - {center: [22.044, 14.024, 39.875], radius: 3.0}
      - {center: [38.377, 28.172, 15.937], radius: 3.0}
      - {center: [35.962, 26.415, 18.597], radius: 3.0}
      - {center: [33.547, 24.657, 21.257], radius: 3.0}
      - {center: [31.131, 22.899, 23.917], radius: 3.0}
      - {center: [28.716, 21.142, 26.578], radius: 3.0}
      - {center: [26.301, 19.384, 29.238], radius: 3.0}
      - {center: [23.885, 17.626, 31.898], radius: 3.0}
      - {center: [21.47, 15.868, 34.558], radius: 3.0}
      - {center: [19.055, 14.111, 37.218], radius: 3.0}
      - {center: [35.388, 28.259, 13.28], radius: 3.0}
      - {center: [32.973, 26.502, 15.94], radius: 3.0}
      - {center: [30.557, 24.744, 18.601], radius: 3.0}
      - {center: [28.142, 22.986, 21.261], radius: 3.0}
      - {center: [25.727, 21.229, 23.921], radius: 3.0}
      - {center: [23.311, 19.471, 26.581], radius: 3.0}
      - {center: [20.896, 17.713, 29.241], radius: 3.0}
      - {center: [18.481, 15.955, 31.902], radius: 3.0}
      - {center: [16.065, 14.198, 34.562], radius: 3.0}
    oracle: {waypoints: [[42.111, 6.546, 29.095], [33.25, 15.25, 41.25], [32.75, 18.25, 42.25], [32.75, 20.75, 42.25], [33.125, 35.641, 40.161]], planned_length: 38.1218, driven_length: 37.4459, optimal_time: 12.482, step_limit: 75, oracle_steps: 45, min_clearance: 2.9137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5549, average_visibility: 6.6856, dispersion: 1.3377, characteristic_dimension: 6.8023, tortuosity: 1.1766, trap_depth: 0.0, score: 0.3041}
  - name: wall_hole-hard-049
    dim: 3
    family: wall_hole
    tier: hard
    step_limit: 113
    start: {position: [20.405, 6.945, 43.965], heading: 1.039, pitch: 0.0}
    target: {center: [33.182, 38.787, 36.115], radius: 2.0}
    obstacles:
      - {center: [10.875, 23.487, 23.89], radius: 3.0}
      - {center: [14.601, 22.05, 24.125], radius: 3.0}
      - {center: [18.326, 20.613, 24.361], radius: 3.0}
      - {center: [22.052, 19.176, 24.596], radius: 3.0}
      - {center: [25.777, 17.739, 24.831], radius: 3.0}
      - {center: [29.503, 16.302, 25.067], radius: 3.0}
      - {center: [33.228, 14.865, 25.302], radius: 3.0}
      - {center: [36.954, 13.429, 25.538], radius: 3.0}
      - {center: [40.68, 11.992, 25.773], radius: 3.0}
      - {center: [10.983, 24.403, 27.782], radius: 3.0}
      - {center: [14.708, 22.966, 28.017], radius: 3.0}
      - {center: [18.434, 21.529, 28.253], radius: 3.0}
      - {center: [22.159, 20.093, 28.488], radius: 3.0}
      - {center: [25.885, 18.656, 28.724], radius: 3.0}
      - {center: [29.61, 17.219, 28.959], radius: 3.0}
      - {center: [33.336, 15.782, 29.194], radius: 3.0}
      - {center: [37.062, 14.345, 29.43], radius: 3.0}
      - {center: [40.787, 12.908, 29.665], radius: 3.0}
      - {center: [11.09, 25.32, 31.674], radius: 3.0}
      - {center: [14.816, 23.883, 31.909], radius: 3.0}
      - {center: [18.541, 22.446, 32.145], radius: 3.0}
      - {center: [22.267, 21.009, 32.38], radius: 3.0}
      - {center: [25.992, 19.572, 32.616], radius: 3.0}
      - {center: [29.718, 18.135, 32.851], radius: 3.0}
      - {center: [37.169, 15.261, 33.322], radius: 3.0}
      - {center: [40.895, 13.824, 33.558], radius: 3.0}
      - {center: [11.197, 26.236, 35.566], radius: 3.0}
      - {center: [14.923, 24.799, 35.801], radius: 3.0}
      - {center: [18.649, 23.362, 36.037], radius: 3.0}
      - {center: [22.374, 21.925, 36.272], radius: 3.0}
      - {center: [26.1, 20.488, 36.508], radius: 3.0}
      - {center: [41.002, 14.741, 37.45], radius: 3.0}
      - {center: [11.305, 27.152, 39.458], radius: 3.0}
      - {center: [15.03, 25.715, 39.694], radius: 3.0}
      - {center: [18.756, 24.279, 39.929], radius: 3.0}
      - {center: [22.482, 22.842, 40.165], radius: 3.0}
      - {center: [26.207, 21.405, 40.4], radius: 3.0}
      - {center: [29.933, 19.968, 40.635], radius: 3.0}
      - {center: [37.384, 17.094, 41.106], radius: 3.0}
      - {center: [41.109, 15.657, 41.342], radius: 3.0}
      - {center: [11.412, 28.069, 43.35], radius: 3.0}
      - {center: [15.138, 26.632, 43.586], radius: 3.0}
      - {center: [18.863, 25.195, 43.821], radius: 3.0}
      - {center: [22.589, 23.758, 44.057], radius: 3.0}
      - {center: [26.315, 22.321, 44.292], radius: 3.0}
      - {center: [30.04, 20.884, 44.528], radius: 3.0}
      - {center: [33.766, 19.447, 44.763], radius: 3.0}
      - {center: [37.491, 18.01, 44.998], radius: 3.0}
      - {center: [41.217, 16.573, 45.234], radius: 3.0}
      - {center: [11.52, 28.985, 47.242], radius: 3.0}
      - {center: [15.245, 27.548, 47.478], radius: 3.0}
      - {center: [18.971, 26.111, 47.713], radius: 3.0}
      - {center: [22.696, 24.674, 47.949], radius: 3.0}
      - {center: [26.422, 23.237, 48.184], radius: 3.0}
      - {center: [30.148, 21.801, 48.42], radius: 3.0}
      - {center: [33.873, 20.364, 48.655], radius: 3.0}
      - {center: [37.599, 18.927, 48.891], radius: 3.0}
      - {center: [41.324, 17.49, 49.126], radius: 3.0}
    oracle: {waypoints: [[20.405, 6.945, 43.965], [6.75, 23.75, 38.25], [5.75, 26.25, 37.25], [6.25, 28.75, 37.25], [9.25, 32.25, 36.25], [33.182, 38.787, 36.115]], planned_length: 57.3427, driven_length: 56.2284, optimal_time: 18.7428, step_limit: 113, oracle_steps: 63, min_clearance: 2.8531, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5269, average_visibility: 6.8352, dispersion: 0.9062, characteristic_dimension: 8.7203, tortuosity: 1.6292, trap_depth: 0.0, score: 0.3027}
