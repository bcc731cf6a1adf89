layouts:
  - name: offset_walls3d-easy-000
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [15.903, 41.279, 13.994], heading: -1.697, pitch: 0.0}
    target: {center: [7.012, 8.129, 14.162], radius: 2.0}
    obstacles:
      - {center: [17.886, 32.334, 34.82], radius: 3.7}
      - {center: [20.545, 31.6, 30.651], radius: 3.7}
      - {center: [23.205, 30.865, 26.481], radius: 3.7}
      - {center: [25.865, 30.131, 22.311], radius: 3.7}
      - {center: [28.524, 29.396, 18.141], radius: 3.7}
      - {center: [31.184, 28.662, 13.972], radius: 3.7}
      - {center: [33.843, 27.927, 9.802], radius: 3.7}
      - {center: [13.855, 33.401, 32.061], radius: 3.7}
      - {center: [16.514, 32.667, 27.892], radius: 3.7}
      - {center: [19.174, 31.932, 23.722], radius: 3.7}
      - {center: [21.834, 31.198, 19.552], radius: 3.7}
      - {center: [24.493, 30.463, 15.382], radius: 3.7}
      - {center: [27.153, 29.729, 11.213], radius: 3.7}
      - {center: [29.812, 28.994, 7.043], radius: 3.7}
      - {center: [9.824, 34.469, 29.302], radius: 3.7}
      - {center: [12.483, 33.734, 25.133], radius: 3.7}
      - {center: [15.143, 33.0, 20.963], radius: 3.7}
      - {center: [23.122, 30.796, 8.454], radius: 3.7}
      - {center: [25.781, 30.061, 4.284], radius: 3.7}
      - {center: [5.793, 35.536, 26.543], radius: 3.7}
      - {center: [8.452, 34.801, 22.374], radius: 3.7}
      - {center: [19.091, 31.863, 5.694], radius: 3.7}
      - {center: [21.75, 31.128, 1.525], radius: 3.7}
      - {center: [1.762, 36.603, 23.784], radius: 3.7}
      - {center: [4.421, 35.868, 19.614], radius: 3.7}
      - {center: [7.081, 35.134, 15.445], radius: 3.7}
      - {center: [15.06, 32.93, 2.935], radius: 3.7}
      - {center: [0.39, 36.935, 16.855], radius: 3.7}
      - {center: [3.05, 36.201, 12.686], radius: 3.7}
      - {center: [5.71, 35.466, 8.516], radius: 3.7}
      - {center: [8.369, 34.732, 4.346], radius: 3.7}
      - {center: [11.029, 33.997, 0.176], radius: 3.7}
      - {center: [1.679, 36.533, 5.757], radius: 3.7}
      - {center: [4.338, 35.799, 1.587], radius: 3.7}
      - {center: [14.259, 18.812, 34.889], radius: 3.7}
      - {center: [16.919, 18.078, 30.72], radius: 3.7}
      - {center: [19.578, 17.343, 26.55], radius: 3.7}
      - {center: [22.238, 16.609, 22.38], radius: 3.7}
      - {center: [24.897, 15.874, 18.21], radius: 3.7}
      - {center: [27.557, 15.14, 14.04], radius: 3.7}
      - {center: [30.217, 14.405, 9.871], radius: 3.7}
      - {center: [10.228, 19.88, 32.13], radius: 3.7}
      - {center: [12.888, 19.145, 27.96], radius: 3.7}
      - {center: [15.547, 18.41, 23.791], radius: 3.7}
      - {center: [18.207, 17.676, 19.621], radius: 3.7}
      - {center: [20.866, 16.941, 15.451], radius: 3.7}
      - {center: [23.526, 16.207, 11.281], radius: 3.7}
      - {center: [26.186, 15.472, 7.112], radius: 3.7}
      - {center: [6.197, 20.947, 29.371], radius: 3.7}
      - {center: [8.857, 20.212, 25.201], radius: 3.7}
      - {center: [16.835, 18.008, 12.692], radius: 3.7}
      - {center: [19.495, 17.274, 8.522], radius: 3.7}
      - {center: [22.155, 16.539, 4.353], radius: 3.7}
      - {center: [2.166, 22.014, 26.612], radius: 3.7}
      - {center: [4.826, 21.279, 22.442], radius: 3.7}
      - {center: [15.464, 18.341, 5.763], radius: 3.7}
      - {center: [18.124, 17.606, 1.593], radius: 3.7}
      - {center: [0.795, 22.346, 19.683], radius: 3.7}
      - {center: [8.774, 20.143, 7.174], radius: 3.7}
      - {center: [11.433, 19.408, 3.004], radius: 3.7}
      - {center: [2.083, 21.944, 8.585], radius: 3.7}
      - {center: [4.743, 21.21, 4.415], radius: 3.7}
      - {center: [7.402, 20.475, 0.245], radius: 3.7}
      - {center: [0.712, 22.277, 1.656], radius: 3.7}
    oracle: {waypoints: [[15.903, 41.279, 13.994], [7.012, 8.129, 14.162]], planned_length: 34.322, driven_length: 32.4861, optimal_time: 10.8287, step_limit: 65, oracle_steps: 33, min_clearance: 3.2425, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.371, average_visibility: 6.751, dispersion: 1.7746, characteristic_dimension: 10.4952, tortuosity: 1.0, trap_depth: 0.0, score: 0.206}
  - name: offset_walls3d-easy-001
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 57
    start: {position: [22.079, 31.839, 30.233], heading: -1.233, pitch: 0.0}
    target: {center: [40.362, 8.627, 24.745], radius: 2.0}
    obstacles:
      - {center: [39.226, 34.185, 43.94], radius: 3.7}
      - {center: [38.681, 34.919, 39.024], radius: 3.7}
      - {center: [38.136, 35.652, 34.108], radius: 3.7}
      - {center: [37.592, 36.385, 29.192], radius: 3.7}
      - {center: [37.047, 37.119, 24.276], radius: 3.7}
      - {center: [36.503, 37.852, 19.361], radius: 3.7}
      - {center: [35.958, 38.585, 14.445], radius: 3.7}
      - {center: [35.295, 31.095, 43.914], radius: 3.7}
      - {center: [34.75, 31.829, 38.998], radius: 3.7}
      - {center: [34.206, 32.562, 34.083], radius: 3.7}
      - {center: [33.661, 33.295, 29.167], radius: 3.7}
      - {center: [33.116, 34.029, 24.251], radius: 3.7}
      - {center: [32.572, 34.762, 19.335], radius: 3.7}
      - {center: [32.027, 35.495, 14.419], radius: 3.7}
      - {center: [31.364, 28.005, 43.889], radius: 3.7}
      - {center: [30.819, 28.739, 38.973], radius: 3.7}
      - {center: [29.186, 30.938, 24.225], radius: 3.7}
      - {center: [28.641, 31.672, 19.31], radius: 3.7}
      - {center: [28.097, 32.405, 14.394], radius: 3.7}
      - {center: [27.433, 24.915, 43.863], radius: 3.7}
      - {center: [26.889, 25.648, 38.947], radius: 3.7}
      - {center: [24.71, 28.582, 19.284], radius: 3.7}
      - {center: [24.166, 29.315, 14.368], radius: 3.7}
      - {center: [23.503, 21.825, 43.838], radius: 3.7}
      - {center: [22.958, 22.558, 38.922], radius: 3.7}
      - {center: [21.324, 24.758, 24.174], radius: 3.7}
      - {center: [20.78, 25.492, 19.259], radius: 3.7}
      - {center: [20.235, 26.225, 14.343], radius: 3.7}
      - {center: [19.572, 18.735, 43.812], radius: 3.7}
      - {center: [19.027, 19.468, 38.896], radius: 3.7}
      - {center: [18.483, 20.202, 33.981], radius: 3.7}
      - {center: [17.938, 20.935, 29.065], radius: 3.7}
      - {center: [17.394, 21.668, 24.149], radius: 3.7}
      - {center: [16.849, 22.401, 19.233], radius: 3.7}
      - {center: [16.304, 23.135, 14.317], radius: 3.7}
      - {center: [15.641, 15.645, 43.787], radius: 3.7}
      - {center: [15.097, 16.378, 38.871], radius: 3.7}
      - {center: [14.552, 17.111, 33.955], radius: 3.7}
      - {center: [14.007, 17.845, 29.039], radius: 3.7}
      - {center: [13.463, 18.578, 24.123], radius: 3.7}
      - {center: [12.918, 19.311, 19.207], radius: 3.7}
      - {center: [12.374, 20.045, 14.292], radius: 3.7}
      - {center: [47.743, 23.372, 41.383], radius: 3.7}
      - {center: [47.198, 24.106, 36.467], radius: 3.7}
      - {center: [46.654, 24.839, 31.552], radius: 3.7}
      - {center: [46.109, 25.572, 26.636], radius: 3.7}
      - {center: [45.564, 26.306, 21.72], radius: 3.7}
      - {center: [45.02, 27.039, 16.804], radius: 3.7}
      - {center: [44.475, 27.772, 11.888], radius: 3.7}
      - {center: [43.812, 20.282, 41.358], radius: 3.7}
      - {center: [43.267, 21.016, 36.442], radius: 3.7}
      - {center: [42.723, 21.749, 31.526], radius: 3.7}
      - {center: [42.178, 22.482, 26.61], radius: 3.7}
      - {center: [41.634, 23.216, 21.694], radius: 3.7}
      - {center: [41.089, 23.949, 16.778], radius: 3.7}
      - {center: [40.544, 24.682, 11.863], radius: 3.7}
      - {center: [39.881, 17.192, 41.332], radius: 3.7}
      - {center: [39.337, 17.926, 36.416], radius: 3.7}
      - {center: [38.792, 18.659, 31.501], radius: 3.7}
      - {center: [37.158, 20.859, 16.753], radius: 3.7}
      - {center: [36.614, 21.592, 11.837], radius: 3.7}
      - {center: [35.951, 14.102, 41.307], radius: 3.7}
      - {center: [35.406, 14.835, 36.391], radius: 3.7}
      - {center: [33.228, 17.769, 16.727], radius: 3.7}
      - {center: [32.683, 18.502, 11.812], radius: 3.7}
      - {center: [32.02, 11.012, 41.281], radius: 3.7}
      - {center: [31.475, 11.745, 36.365], radius: 3.7}
      - {center: [30.931, 12.479, 31.45], radius: 3.7}
      - {center: [29.297, 14.679, 16.702], radius: 3.7}
      - {center: [28.752, 15.412, 11.786], radius: 3.7}
      - {center: [28.089, 7.922, 41.256], radius: 3.7}
      - {center: [27.544, 8.655, 36.34], radius: 3.7}
      - {center: [27.0, 9.389, 31.424], radius: 3.7}
      - {center: [26.455, 10.122, 26.508], radius: 3.7}
      - {center: [25.911, 10.855, 21.592], radius: 3.7}
      - {center: [25.366, 11.588, 16.676], radius: 3.7}
      - {center: [24.822, 12.322, 11.761], radius: 3.7}
      - {center: [24.158, 4.832, 41.23], radius: 3.7}
      - {center: [23.614, 5.565, 36.314], radius: 3.7}
      - {center: [23.069, 6.298, 31.399], radius: 3.7}
      - {center: [22.525, 7.032, 26.483], radius: 3.7}
      - {center: [21.98, 7.765, 21.567], radius: 3.7}
      - {center: [21.435, 8.498, 16.651], radius: 3.7}
      - {center: [20.891, 9.232, 11.735], radius: 3.7}
    oracle: {waypoints: [[22.079, 31.839, 30.233], [40.362, 8.627, 24.745]], planned_length: 30.053, driven_length: 28.2408, optimal_time: 9.4136, step_limit: 57, oracle_steps: 29, min_clearance: 3.3916, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3707, average_visibility: 6.8354, dispersion: 2.2514, characteristic_dimension: 10.6237, tortuosity: 1.0, trap_depth: 0.0, score: 0.212}
  - name: offset_walls3d-easy-002
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 72
    start: {position: [27.018, 44.86, 31.175], heading: -2.05, pitch: 0.0}
    target: {center: [27.187, 9.206, 35.962], radius: 2.0}
    obstacles:
      - {center: [7.06, 34.782, 25.398], radius: 3.7}
      - {center: [9.215, 35.392, 29.868], radius: 3.7}
      - {center: [11.371, 36.003, 34.338], radius: 3.7}
      - {center: [13.527, 36.613, 38.808], radius: 3.7}
      - {center: [15.682, 37.223, 43.278], radius: 3.7}
      - {center: [17.838, 37.834, 47.747], radius: 3.7}
      - {center: [11.571, 34.516, 23.258], radius: 3.7}
      - {center: [13.727, 35.127, 27.728], radius: 3.7}
      - {center: [15.882, 35.737, 32.198], radius: 3.7}
      - {center: [18.038, 36.347, 36.668], radius: 3.7}
      - {center: [20.194, 36.958, 41.138], radius: 3.7}
      - {center: [22.35, 37.568, 45.608], radius: 3.7}
      - {center: [16.082, 34.25, 21.119], radius: 3.7}
      - {center: [18.238, 34.861, 25.589], radius: 3.7}
      - {center: [24.705, 36.692, 38.999], radius: 3.7}
      - {center: [26.861, 37.302, 43.469], radius: 3.7}
      - {center: [29.017, 37.912, 47.939], radius: 3.7}
      - {center: [20.594, 33.985, 18.98], radius: 3.7}
      - {center: [29.217, 36.426, 36.859], radius: 3.7}
      - {center: [31.372, 37.036, 41.329], radius: 3.7}
      - {center: [33.528, 37.647, 45.799], radius: 3.7}
      - {center: [25.105, 33.719, 16.84], radius: 3.7}
      - {center: [27.261, 34.329, 21.31], radius: 3.7}
      - {center: [33.728, 36.16, 34.72], radius: 3.7}
      - {center: [35.884, 36.77, 39.19], radius: 3.7}
      - {center: [38.039, 37.381, 43.66], radius: 3.7}
      - {center: [29.617, 33.453, 14.701], radius: 3.7}
      - {center: [31.772, 34.063, 19.171], radius: 3.7}
      - {center: [33.928, 34.674, 23.641], radius: 3.7}
      - {center: [36.084, 35.284, 28.111], radius: 3.7}
      - {center: [38.239, 35.894, 32.581], radius: 3.7}
      - {center: [40.395, 36.505, 37.051], radius: 3.7}
      - {center: [42.551, 37.115, 41.521], radius: 3.7}
      - {center: [34.128, 33.187, 12.562], radius: 3.7}
      - {center: [36.284, 33.797, 17.031], radius: 3.7}
      - {center: [38.439, 34.408, 21.501], radius: 3.7}
      - {center: [40.595, 35.018, 25.971], radius: 3.7}
      - {center: [42.751, 35.628, 30.441], radius: 3.7}
      - {center: [44.906, 36.239, 34.911], radius: 3.7}
      - {center: [47.062, 36.849, 39.381], radius: 3.7}
      - {center: [7.125, 20.907, 27.261], radius: 3.7}
      - {center: [9.281, 21.517, 31.731], radius: 3.7}
      - {center: [11.437, 22.127, 36.201], radius: 3.7}
      - {center: [13.593, 22.738, 40.67], radius: 3.7}
      - {center: [15.748, 23.348, 45.14], radius: 3.7}
      - {center: [17.904, 23.958, 49.61], radius: 3.7}
      - {center: [11.637, 20.641, 25.121], radius: 3.7}
      - {center: [13.793, 21.251, 29.591], radius: 3.7}
      - {center: [15.948, 21.862, 34.061], radius: 3.7}
      - {center: [18.104, 22.472, 38.531], radius: 3.7}
      - {center: [20.26, 23.082, 43.001], radius: 3.7}
      - {center: [22.415, 23.693, 47.471], radius: 3.7}
      - {center: [16.148, 20.375, 22.982], radius: 3.7}
      - {center: [18.304, 20.985, 27.452], radius: 3.7}
      - {center: [20.46, 21.596, 31.922], radius: 3.7}
      - {center: [26.927, 23.427, 45.332], radius: 3.7}
      - {center: [29.082, 24.037, 49.802], radius: 3.7}
      - {center: [20.66, 20.109, 20.842], radius: 3.7}
      - {center: [22.815, 20.72, 25.312], radius: 3.7}
      - {center: [24.971, 21.33, 29.782], radius: 3.7}
      - {center: [33.594, 23.771, 47.662], radius: 3.7}
      - {center: [25.171, 19.843, 18.703], radius: 3.7}
      - {center: [27.327, 20.454, 23.173], radius: 3.7}
      - {center: [29.482, 21.064, 27.643], radius: 3.7}
      - {center: [35.949, 22.895, 41.053], radius: 3.7}
      - {center: [38.105, 23.505, 45.523], radius: 3.7}
      - {center: [29.682, 19.578, 16.564], radius: 3.7}
      - {center: [31.838, 20.188, 21.034], radius: 3.7}
      - {center: [33.994, 20.798, 25.504], radius: 3.7}
      - {center: [36.149, 21.409, 29.974], radius: 3.7}
      - {center: [38.305, 22.019, 34.444], radius: 3.7}
      - {center: [40.461, 22.629, 38.914], radius: 3.7}
      - {center: [42.616, 23.24, 43.383], radius: 3.7}
      - {center: [34.194, 19.312, 14.424], radius: 3.7}
      - {center: [36.349, 19.922, 18.894], radius: 3.7}
      - {center: [38.505, 20.532, 23.364], radius: 3.7}
      - {center: [40.661, 21.143, 27.834], radius: 3.7}
      - {center: [42.816, 21.753, 32.304], radius: 3.7}
      - {center: [44.972, 22.363, 36.774], radius: 3.7}
      - {center: [47.128, 22.974, 41.244], radius: 3.7}
    oracle: {waypoints: [[27.018, 44.86, 31.175], [27.25, 34.75, 30.75], [27.25, 22.25, 35.75], [27.187, 9.206, 35.962]], planned_length: 36.6304, driven_length: 35.5126, optimal_time: 11.8375, step_limit: 72, oracle_steps: 39, min_clearance: 2.5052, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.609, average_visibility: 6.7428, dispersion: 1.9685, characteristic_dimension: 9.0563, tortuosity: 1.0182, trap_depth: 0.0, score: 0.2581}
  - name: offset_walls3d-easy-003
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 67
    start: {position: [18.118, 8.635, 10.597], heading: 1.353, pitch: 0.0}
    target: {center: [9.6, 41.571, 17.459], radius: 2.0}
    obstacles:
      - {center: [26.81, 21.819, 3.178], radius: 3.7}
      - {center: [30.026, 21.853, 7.006], radius: 3.7}
      - {center: [33.242, 21.887, 10.834], radius: 3.7}
      - {center: [36.458, 21.921, 14.662], radius: 3.7}
      - {center: [19.967, 20.209, 2.41], radius: 3.7}
      - {center: [23.183, 20.244, 6.238], radius: 3.7}
      - {center: [26.399, 20.278, 10.066], radius: 3.7}
      - {center: [29.615, 20.312, 13.895], radius: 3.7}
      - {center: [32.831, 20.346, 17.723], radius: 3.7}
      - {center: [13.125, 18.6, 1.642], radius: 3.7}
      - {center: [16.341, 18.634, 5.47], radius: 3.7}
      - {center: [22.773, 18.702, 13.127], radius: 3.7}
      - {center: [25.989, 18.736, 16.955], radius: 3.7}
      - {center: [29.205, 18.77, 20.783], radius: 3.7}
      - {center: [6.282, 16.991, 0.874], radius: 3.7}
      - {center: [9.498, 17.025, 4.702], radius: 3.7}
      - {center: [22.362, 17.161, 20.016], radius: 3.7}
      - {center: [25.579, 17.195, 23.844], radius: 3.7}
      - {center: [2.656, 15.415, 3.935], radius: 3.7}
      - {center: [5.872, 15.449, 7.763], radius: 3.7}
      - {center: [18.736, 15.585, 23.076], radius: 3.7}
      - {center: [21.952, 15.619, 26.904], radius: 3.7}
      - {center: [2.245, 13.874, 10.823], radius: 3.7}
      - {center: [5.461, 13.908, 14.652], radius: 3.7}
      - {center: [8.677, 13.942, 18.48], radius: 3.7}
      - {center: [11.893, 13.976, 22.308], radius: 3.7}
      - {center: [15.11, 14.01, 26.137], radius: 3.7}
      - {center: [18.326, 14.044, 29.965], radius: 3.7}
      - {center: [1.835, 12.332, 17.712], radius: 3.7}
      - {center: [5.051, 12.366, 21.541], radius: 3.7}
      - {center: [8.267, 12.4, 25.369], radius: 3.7}
      - {center: [11.483, 12.434, 29.197], radius: 3.7}
      - {center: [14.699, 12.468, 33.025], radius: 3.7}
      - {center: [20.158, 35.071, 2.117], radius: 3.7}
      - {center: [23.374, 35.105, 5.946], radius: 3.7}
      - {center: [26.59, 35.14, 9.774], radius: 3.7}
      - {center: [29.806, 35.174, 13.602], radius: 3.7}
      - {center: [33.022, 35.208, 17.431], radius: 3.7}
      - {center: [13.315, 33.462, 1.35], radius: 3.7}
      - {center: [16.531, 33.496, 5.178], radius: 3.7}
      - {center: [19.748, 33.53, 9.006], radius: 3.7}
      - {center: [22.964, 33.564, 12.835], radius: 3.7}
      - {center: [26.18, 33.598, 16.663], radius: 3.7}
      - {center: [29.396, 33.632, 20.491], radius: 3.7}
      - {center: [6.473, 31.853, 0.582], radius: 3.7}
      - {center: [9.689, 31.887, 4.41], radius: 3.7}
      - {center: [22.553, 32.023, 19.723], radius: 3.7}
      - {center: [25.769, 32.057, 23.552], radius: 3.7}
      - {center: [2.846, 30.277, 3.642], radius: 3.7}
      - {center: [6.062, 30.311, 7.471], radius: 3.7}
      - {center: [18.927, 30.447, 22.784], radius: 3.7}
      - {center: [22.143, 30.481, 26.612], radius: 3.7}
      - {center: [2.436, 28.736, 10.531], radius: 3.7}
      - {center: [5.652, 28.77, 14.359], radius: 3.7}
      - {center: [12.084, 28.838, 22.016], radius: 3.7}
      - {center: [15.3, 28.872, 25.844], radius: 3.7}
      - {center: [18.516, 28.906, 29.673], radius: 3.7}
      - {center: [2.026, 27.194, 17.42], radius: 3.7}
      - {center: [5.242, 27.228, 21.248], radius: 3.7}
      - {center: [8.458, 27.262, 25.077], radius: 3.7}
      - {center: [11.674, 27.296, 28.905], radius: 3.7}
      - {center: [14.89, 27.33, 32.733], radius: 3.7}
      - {center: [1.615, 25.653, 24.309], radius: 3.7}
      - {center: [4.831, 25.687, 28.137], radius: 3.7}
      - {center: [8.047, 25.721, 31.965], radius: 3.7}
      - {center: [11.263, 25.755, 35.794], radius: 3.7}
    oracle: {waypoints: [[18.118, 8.635, 10.597], [9.6, 41.571, 17.459]], planned_length: 34.7048, driven_length: 33.0641, optimal_time: 11.0214, step_limit: 67, oracle_steps: 34, min_clearance: 3.2222, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3712, average_visibility: 6.7278, dispersion: 1.7048, characteristic_dimension: 10.4284, tortuosity: 1.0, trap_depth: 0.0, score: 0.2061}
  - name: offset_walls3d-easy-004
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [11.019, 39.76, 24.207], heading: -1.323, pitch: 0.0}
    target: {center: [17.706, 6.909, 21.71], radius: 2.0}
    obstacles:
      - {center: [2.834, 26.18, 41.688], radius: 3.7}
      - {center: [7.557, 27.237, 40.43], radius: 3.7}
      - {center: [12.279, 28.294, 39.171], radius: 3.7}
      - {center: [17.001, 29.351, 37.913], radius: 3.7}
      - {center: [21.723, 30.408, 36.655], radius: 3.7}
      - {center: [26.446, 31.464, 35.396], radius: 3.7}
      - {center: [31.168, 32.521, 34.138], radius: 3.7}
      - {center: [1.526, 26.281, 36.864], radius: 3.7}
      - {center: [6.248, 27.337, 35.605], radius: 3.7}
      - {center: [10.971, 28.394, 34.347], radius: 3.7}
      - {center: [15.693, 29.451, 33.088], radius: 3.7}
      - {center: [20.415, 30.508, 31.83], radius: 3.7}
      - {center: [25.137, 31.565, 30.571], radius: 3.7}
      - {center: [29.86, 32.622, 29.313], radius: 3.7}
      - {center: [0.218, 26.381, 32.039], radius: 3.7}
      - {center: [4.94, 27.438, 30.78], radius: 3.7}
      - {center: [9.662, 28.495, 29.522], radius: 3.7}
      - {center: [23.829, 31.665, 25.747], radius: 3.7}
      - {center: [28.551, 32.722, 24.488], radius: 3.7}
      - {center: [3.632, 27.538, 25.956], radius: 3.7}
      - {center: [22.521, 31.766, 20.922], radius: 3.7}
      - {center: [27.243, 32.823, 19.664], radius: 3.7}
      - {center: [2.324, 27.639, 21.131], radius: 3.7}
      - {center: [7.046, 28.695, 19.872], radius: 3.7}
      - {center: [21.213, 31.866, 16.097], radius: 3.7}
      - {center: [25.935, 32.923, 14.839], radius: 3.7}
      - {center: [1.016, 27.739, 16.306], radius: 3.7}
      - {center: [5.738, 28.796, 15.048], radius: 3.7}
      - {center: [10.46, 29.853, 13.789], radius: 3.7}
      - {center: [15.182, 30.91, 12.531], radius: 3.7}
      - {center: [19.905, 31.966, 11.272], radius: 3.7}
      - {center: [24.627, 33.023, 10.014], radius: 3.7}
      - {center: [4.43, 28.896, 10.223], radius: 3.7}
      - {center: [9.152, 29.953, 8.964], radius: 3.7}
      - {center: [13.874, 31.01, 7.706], radius: 3.7}
      - {center: [18.596, 32.067, 6.448], radius: 3.7}
      - {center: [23.319, 33.124, 5.189], radius: 3.7}
      - {center: [5.619, 12.499, 40.649], radius: 3.7}
      - {center: [10.341, 13.556, 39.39], radius: 3.7}
      - {center: [15.064, 14.613, 38.132], radius: 3.7}
      - {center: [19.786, 15.67, 36.873], radius: 3.7}
      - {center: [24.508, 16.727, 35.615], radius: 3.7}
      - {center: [29.23, 17.784, 34.357], radius: 3.7}
      - {center: [33.953, 18.841, 33.098], radius: 3.7}
      - {center: [4.311, 12.6, 35.824], radius: 3.7}
      - {center: [9.033, 13.657, 34.565], radius: 3.7}
      - {center: [13.755, 14.713, 33.307], radius: 3.7}
      - {center: [18.478, 15.77, 32.049], radius: 3.7}
      - {center: [23.2, 16.827, 30.79], radius: 3.7}
      - {center: [27.922, 17.884, 29.532], radius: 3.7}
      - {center: [32.644, 18.941, 28.273], radius: 3.7}
      - {center: [3.003, 12.7, 30.999], radius: 3.7}
      - {center: [7.725, 13.757, 29.741], radius: 3.7}
      - {center: [21.892, 16.928, 25.965], radius: 3.7}
      - {center: [26.614, 17.984, 24.707], radius: 3.7}
      - {center: [31.336, 19.041, 23.449], radius: 3.7}
      - {center: [1.695, 12.801, 26.174], radius: 3.7}
      - {center: [6.417, 13.857, 24.916], radius: 3.7}
      - {center: [25.306, 18.085, 19.882], radius: 3.7}
      - {center: [30.028, 19.142, 18.624], radius: 3.7}
      - {center: [0.386, 12.901, 21.349], radius: 3.7}
      - {center: [5.109, 13.958, 20.091], radius: 3.7}
      - {center: [19.275, 17.128, 16.316], radius: 3.7}
      - {center: [23.997, 18.185, 15.057], radius: 3.7}
      - {center: [28.72, 19.242, 13.799], radius: 3.7}
      - {center: [3.8, 14.058, 15.266], radius: 3.7}
      - {center: [8.523, 15.115, 14.008], radius: 3.7}
      - {center: [13.245, 16.172, 12.749], radius: 3.7}
      - {center: [17.967, 17.229, 11.491], radius: 3.7}
      - {center: [22.689, 18.286, 10.233], radius: 3.7}
      - {center: [27.412, 19.342, 8.974], radius: 3.7}
      - {center: [2.492, 14.159, 10.442], radius: 3.7}
      - {center: [7.214, 15.215, 9.183], radius: 3.7}
      - {center: [11.937, 16.272, 7.925], radius: 3.7}
      - {center: [16.659, 17.329, 6.666], radius: 3.7}
      - {center: [21.381, 18.386, 5.408], radius: 3.7}
      - {center: [26.103, 19.443, 4.149], radius: 3.7}
    oracle: {waypoints: [[11.019, 39.76, 24.207], [17.706, 6.909, 21.71]], planned_length: 33.6175, driven_length: 32.4861, optimal_time: 10.8287, step_limit: 65, oracle_steps: 33, min_clearance: 3.2884, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3707, average_visibility: 6.8605, dispersion: 1.2843, characteristic_dimension: 10.4603, tortuosity: 1.0, trap_depth: 0.0, score: 0.1937}
  - name: offset_walls3d-easy-005
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 69
    start: {position: [30.851, 38.9, 41.281], heading: -1.371, pitch: 0.0}
    target: {center: [40.601, 5.506, 40.635], radius: 2.0}
    obstacles:
      - {center: [13.993, 22.452, 45.281], radius: 3.7}
      - {center: [18.006, 23.57, 48.045], radius: 3.7}
      - {center: [16.625, 23.301, 41.115], radius: 3.7}
      - {center: [20.639, 24.419, 43.879], radius: 3.7}
      - {center: [24.652, 25.538, 46.644], radius: 3.7}
      - {center: [28.666, 26.656, 49.408], radius: 3.7}
      - {center: [19.257, 24.15, 36.95], radius: 3.7}
      - {center: [23.271, 25.268, 39.714], radius: 3.7}
      - {center: [35.311, 28.624, 48.006], radius: 3.7}
      - {center: [21.889, 24.999, 32.784], radius: 3.7}
      - {center: [37.943, 29.473, 43.841], radius: 3.7}
      - {center: [41.957, 30.591, 46.605], radius: 3.7}
      - {center: [45.971, 31.71, 49.369], radius: 3.7}
      - {center: [24.521, 25.848, 28.619], radius: 3.7}
      - {center: [28.535, 26.967, 31.383], radius: 3.7}
      - {center: [40.576, 30.322, 39.675], radius: 3.7}
      - {center: [44.589, 31.44, 42.44], radius: 3.7}
      - {center: [48.603, 32.559, 45.204], radius: 3.7}
      - {center: [27.153, 26.697, 24.454], radius: 3.7}
      - {center: [31.167, 27.816, 27.218], radius: 3.7}
      - {center: [35.181, 28.934, 29.982], radius: 3.7}
      - {center: [39.194, 30.053, 32.746], radius: 3.7}
      - {center: [43.208, 31.171, 35.51], radius: 3.7}
      - {center: [47.221, 32.289, 38.274], radius: 3.7}
      - {center: [29.785, 27.546, 20.288], radius: 3.7}
      - {center: [33.799, 28.665, 23.052], radius: 3.7}
      - {center: [37.813, 29.783, 25.816], radius: 3.7}
      - {center: [41.826, 30.902, 28.58], radius: 3.7}
      - {center: [45.84, 32.02, 31.344], radius: 3.7}
      - {center: [49.853, 33.139, 34.109], radius: 3.7}
      - {center: [17.916, 9.015, 45.021], radius: 3.7}
      - {center: [21.93, 10.134, 47.785], radius: 3.7}
      - {center: [20.548, 9.864, 40.855], radius: 3.7}
      - {center: [24.562, 10.983, 43.62], radius: 3.7}
      - {center: [28.575, 12.101, 46.384], radius: 3.7}
      - {center: [32.589, 13.22, 49.148], radius: 3.7}
      - {center: [23.18, 10.713, 36.69], radius: 3.7}
      - {center: [27.194, 11.832, 39.454], radius: 3.7}
      - {center: [31.207, 12.95, 42.218], radius: 3.7}
      - {center: [25.812, 11.563, 32.525], radius: 3.7}
      - {center: [29.826, 12.681, 35.289], radius: 3.7}
      - {center: [33.84, 13.799, 38.053], radius: 3.7}
      - {center: [49.894, 18.273, 49.109], radius: 3.7}
      - {center: [28.445, 12.412, 28.359], radius: 3.7}
      - {center: [32.458, 13.53, 31.123], radius: 3.7}
      - {center: [36.472, 14.649, 33.887], radius: 3.7}
      - {center: [48.512, 18.004, 42.18], radius: 3.7}
      - {center: [31.077, 13.261, 24.194], radius: 3.7}
      - {center: [35.09, 14.379, 26.958], radius: 3.7}
      - {center: [39.104, 15.498, 29.722], radius: 3.7}
      - {center: [43.117, 16.616, 32.486], radius: 3.7}
      - {center: [47.131, 17.735, 35.25], radius: 3.7}
      - {center: [33.709, 14.11, 20.028], radius: 3.7}
      - {center: [37.722, 15.228, 22.792], radius: 3.7}
      - {center: [41.736, 16.347, 25.556], radius: 3.7}
      - {center: [45.749, 17.465, 28.32], radius: 3.7}
      - {center: [49.763, 18.584, 31.085], radius: 3.7}
    oracle: {waypoints: [[30.851, 38.9, 41.281], [32.75, 27.25, 40.75], [40.75, 13.25, 40.75], [40.601, 5.506, 40.635]], planned_length: 35.6865, driven_length: 34.1932, optimal_time: 11.3977, step_limit: 69, oracle_steps: 36, min_clearance: 2.5917, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5636, average_visibility: 6.7406, dispersion: 1.9444, characteristic_dimension: 9.4771, tortuosity: 1.0256, trap_depth: 0.0, score: 0.2538}
  - name: offset_walls3d-easy-006
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [11.478, 31.852, 39.282], heading: -0.229, pitch: 0.0}
    target: {center: [36.498, 10.862, 34.15], radius: 2.0}
    obstacles:
      - {center: [21.542, 36.186, 19.458], radius: 3.7}
      - {center: [18.656, 32.383, 20.944], radius: 3.7}
      - {center: [15.771, 28.58, 22.431], radius: 3.7}
      - {center: [12.885, 24.777, 23.918], radius: 3.7}
      - {center: [10.0, 20.974, 25.405], radius: 3.7}
      - {center: [7.114, 17.171, 26.892], radius: 3.7}
      - {center: [4.229, 13.368, 28.379], radius: 3.7}
      - {center: [23.076, 36.864, 24.168], radius: 3.7}
      - {center: [20.191, 33.061, 25.655], radius: 3.7}
      - {center: [17.305, 29.258, 27.142], radius: 3.7}
      - {center: [14.42, 25.455, 28.629], radius: 3.7}
      - {center: [11.534, 21.652, 30.115], radius: 3.7}
      - {center: [8.649, 17.849, 31.602], radius: 3.7}
      - {center: [5.763, 14.046, 33.089], radius: 3.7}
      - {center: [24.611, 37.541, 28.878], radius: 3.7}
      - {center: [21.725, 33.738, 30.365], radius: 3.7}
      - {center: [18.84, 29.935, 31.852], radius: 3.7}
      - {center: [13.069, 22.329, 34.826], radius: 3.7}
      - {center: [10.183, 18.526, 36.313], radius: 3.7}
      - {center: [7.298, 14.723, 37.8], radius: 3.7}
      - {center: [26.145, 38.219, 33.588], radius: 3.7}
      - {center: [23.26, 34.416, 35.075], radius: 3.7}
      - {center: [11.718, 19.203, 41.023], radius: 3.7}
      - {center: [8.832, 15.4, 42.51], radius: 3.7}
      - {center: [27.679, 38.896, 38.299], radius: 3.7}
      - {center: [24.794, 35.093, 39.786], radius: 3.7}
      - {center: [13.252, 19.881, 45.733], radius: 3.7}
      - {center: [10.367, 16.078, 47.22], radius: 3.7}
      - {center: [29.214, 39.573, 43.009], radius: 3.7}
      - {center: [26.328, 35.77, 44.496], radius: 3.7}
      - {center: [23.443, 31.967, 45.983], radius: 3.7}
      - {center: [20.557, 28.164, 47.47], radius: 3.7}
      - {center: [17.672, 24.361, 48.957], radius: 3.7}
      - {center: [30.748, 40.251, 47.719], radius: 3.7}
      - {center: [27.863, 36.448, 49.206], radius: 3.7}
      - {center: [32.137, 27.298, 17.284], radius: 3.7}
      - {center: [29.252, 23.494, 18.771], radius: 3.7}
      - {center: [26.366, 19.691, 20.258], radius: 3.7}
      - {center: [23.481, 15.888, 21.745], radius: 3.7}
      - {center: [20.596, 12.085, 23.232], radius: 3.7}
      - {center: [17.71, 8.282, 24.719], radius: 3.7}
      - {center: [14.825, 4.479, 26.206], radius: 3.7}
      - {center: [33.672, 27.975, 21.995], radius: 3.7}
      - {center: [30.786, 24.172, 23.482], radius: 3.7}
      - {center: [27.901, 20.369, 24.969], radius: 3.7}
      - {center: [25.015, 16.566, 26.455], radius: 3.7}
      - {center: [22.13, 12.763, 27.942], radius: 3.7}
      - {center: [19.244, 8.96, 29.429], radius: 3.7}
      - {center: [16.359, 5.157, 30.916], radius: 3.7}
      - {center: [35.206, 28.652, 26.705], radius: 3.7}
      - {center: [32.321, 24.849, 28.192], radius: 3.7}
      - {center: [20.779, 9.637, 34.14], radius: 3.7}
      - {center: [17.893, 5.834, 35.626], radius: 3.7}
      - {center: [36.741, 29.33, 31.415], radius: 3.7}
      - {center: [33.855, 25.527, 32.902], radius: 3.7}
      - {center: [22.313, 10.315, 38.85], radius: 3.7}
      - {center: [19.428, 6.512, 40.337], radius: 3.7}
      - {center: [38.275, 30.007, 36.126], radius: 3.7}
      - {center: [35.39, 26.204, 37.612], radius: 3.7}
      - {center: [32.504, 22.401, 39.099], radius: 3.7}
      - {center: [26.733, 14.795, 42.073], radius: 3.7}
      - {center: [23.848, 10.992, 43.56], radius: 3.7}
      - {center: [20.962, 7.189, 45.047], radius: 3.7}
      - {center: [39.809, 30.685, 40.836], radius: 3.7}
      - {center: [36.924, 26.882, 42.323], radius: 3.7}
      - {center: [34.038, 23.079, 43.81], radius: 3.7}
      - {center: [31.153, 19.276, 45.297], radius: 3.7}
      - {center: [28.267, 15.472, 46.783], radius: 3.7}
      - {center: [25.382, 11.669, 48.27], radius: 3.7}
      - {center: [22.497, 7.866, 49.757], radius: 3.7}
      - {center: [41.344, 31.362, 45.546], radius: 3.7}
      - {center: [38.458, 27.559, 47.033], radius: 3.7}
      - {center: [35.573, 23.756, 48.52], radius: 3.7}
    oracle: {waypoints: [[11.478, 31.852, 39.282], [36.498, 10.862, 34.15]], planned_length: 33.0593, driven_length: 32.1052, optimal_time: 10.7017, step_limit: 65, oracle_steps: 33, min_clearance: 3.1968, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3708, average_visibility: 6.82, dispersion: 1.8905, characteristic_dimension: 10.4984, tortuosity: 1.0, trap_depth: 0.0, score: 0.2067}
  - name: offset_walls3d-easy-007
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 62
    start: {position: [28.94, 32.541, 34.848], heading: -2.403, pitch: 0.0}
    target: {center: [13.977, 5.945, 32.872], radius: 2.0}
    obstacles:
      - {center: [40.361, 15.941, 45.371], radius: 3.7}
      - {center: [39.495, 16.789, 40.52], radius: 3.7}
      - {center: [38.63, 17.636, 35.669], radius: 3.7}
      - {center: [37.764, 18.484, 30.818], radius: 3.7}
      - {center: [36.898, 19.331, 25.967], radius: 3.7}
      - {center: [36.033, 20.178, 21.116], radius: 3.7}
      - {center: [35.167, 21.026, 16.265], radius: 3.7}
      - {center: [36.087, 18.259, 46.538], radius: 3.7}
      - {center: [35.222, 19.106, 41.687], radius: 3.7}
      - {center: [34.356, 19.954, 36.836], radius: 3.7}
      - {center: [32.624, 21.649, 27.134], radius: 3.7}
      - {center: [31.759, 22.496, 22.283], radius: 3.7}
      - {center: [30.893, 23.344, 17.432], radius: 3.7}
      - {center: [31.813, 20.576, 47.706], radius: 3.7}
      - {center: [30.948, 21.424, 42.855], radius: 3.7}
      - {center: [27.485, 24.814, 23.451], radius: 3.7}
      - {center: [26.619, 25.661, 18.6], radius: 3.7}
      - {center: [27.54, 22.894, 48.873], radius: 3.7}
      - {center: [26.674, 23.742, 44.022], radius: 3.7}
      - {center: [23.211, 27.131, 24.618], radius: 3.7}
      - {center: [22.345, 27.979, 19.767], radius: 3.7}
      - {center: [22.4, 26.059, 45.19], radius: 3.7}
      - {center: [21.534, 26.907, 40.339], radius: 3.7}
      - {center: [20.669, 27.754, 35.488], radius: 3.7}
      - {center: [19.803, 28.601, 30.637], radius: 3.7}
      - {center: [18.937, 29.449, 25.786], radius: 3.7}
      - {center: [18.072, 30.296, 20.935], radius: 3.7}
      - {center: [18.126, 28.377, 46.358], radius: 3.7}
      - {center: [17.261, 29.224, 41.506], radius: 3.7}
      - {center: [16.395, 30.072, 36.655], radius: 3.7}
      - {center: [15.529, 30.919, 31.804], radius: 3.7}
      - {center: [14.663, 31.766, 26.953], radius: 3.7}
      - {center: [13.798, 32.614, 22.102], radius: 3.7}
      - {center: [13.852, 30.694, 47.525], radius: 3.7}
      - {center: [12.987, 31.542, 42.674], radius: 3.7}
      - {center: [12.121, 32.389, 37.823], radius: 3.7}
      - {center: [11.255, 33.237, 32.972], radius: 3.7}
      - {center: [10.39, 34.084, 28.121], radius: 3.7}
      - {center: [9.524, 34.931, 23.27], radius: 3.7}
      - {center: [33.511, 3.765, 44.466], radius: 3.7}
      - {center: [32.645, 4.613, 39.615], radius: 3.7}
      - {center: [31.78, 5.46, 34.764], radius: 3.7}
      - {center: [30.914, 6.307, 29.913], radius: 3.7}
      - {center: [30.048, 7.155, 25.062], radius: 3.7}
      - {center: [29.183, 8.002, 20.211], radius: 3.7}
      - {center: [28.317, 8.85, 15.36], radius: 3.7}
      - {center: [29.237, 6.083, 45.634], radius: 3.7}
      - {center: [28.372, 6.93, 40.783], radius: 3.7}
      - {center: [27.506, 7.778, 35.932], radius: 3.7}
      - {center: [26.64, 8.625, 31.081], radius: 3.7}
      - {center: [25.774, 9.472, 26.23], radius: 3.7}
      - {center: [24.909, 10.32, 21.379], radius: 3.7}
      - {center: [24.043, 11.167, 16.527], radius: 3.7}
      - {center: [24.963, 8.4, 46.801], radius: 3.7}
      - {center: [24.098, 9.248, 41.95], radius: 3.7}
      - {center: [23.232, 10.095, 37.099], radius: 3.7}
      - {center: [22.366, 10.943, 32.248], radius: 3.7}
      - {center: [21.501, 11.79, 27.397], radius: 3.7}
      - {center: [20.635, 12.637, 22.546], radius: 3.7}
      - {center: [19.769, 13.485, 17.695], radius: 3.7}
      - {center: [20.69, 10.718, 47.969], radius: 3.7}
      - {center: [19.824, 11.565, 43.118], radius: 3.7}
      - {center: [16.361, 14.955, 23.714], radius: 3.7}
      - {center: [15.495, 15.803, 18.863], radius: 3.7}
      - {center: [16.416, 13.036, 49.136], radius: 3.7}
      - {center: [15.55, 13.883, 44.285], radius: 3.7}
      - {center: [12.087, 17.273, 24.881], radius: 3.7}
      - {center: [11.222, 18.12, 20.03], radius: 3.7}
      - {center: [11.276, 16.201, 45.453], radius: 3.7}
      - {center: [10.411, 17.048, 40.602], radius: 3.7}
      - {center: [8.679, 18.743, 30.9], radius: 3.7}
      - {center: [7.813, 19.59, 26.049], radius: 3.7}
      - {center: [6.948, 20.438, 21.198], radius: 3.7}
      - {center: [7.002, 18.518, 46.62], radius: 3.7}
      - {center: [6.137, 19.366, 41.769], radius: 3.7}
      - {center: [5.271, 20.213, 36.918], radius: 3.7}
      - {center: [4.405, 21.06, 32.067], radius: 3.7}
      - {center: [3.54, 21.908, 27.216], radius: 3.7}
      - {center: [2.674, 22.755, 22.365], radius: 3.7}
    oracle: {waypoints: [[28.94, 32.541, 34.848], [25.75, 24.75, 32.75], [13.75, 10.25, 32.75], [13.977, 5.945, 32.872]], planned_length: 31.8105, driven_length: 30.6782, optimal_time: 10.2261, step_limit: 62, oracle_steps: 34, min_clearance: 2.4033, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.517, average_visibility: 6.6777, dispersion: 2.1499, characteristic_dimension: 9.0504, tortuosity: 1.0402, trap_depth: 0.0, score: 0.2698}
  - name: offset_walls3d-easy-008
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 71
    start: {position: [9.701, 41.215, 31.779], heading: -1.32, pitch: 0.0}
    target: {center: [17.483, 8.605, 20.35], radius: 2.0}
    obstacles:
      - {center: [28.554, 32.729, 41.729], radius: 3.7}
      - {center: [27.715, 34.18, 37.018], radius: 3.7}
      - {center: [26.876, 35.631, 32.307], radius: 3.7}
      - {center: [26.037, 37.081, 27.596], radius: 3.7}
      - {center: [25.198, 38.532, 22.886], radius: 3.7}
      - {center: [24.359, 39.983, 18.175], radius: 3.7}
      - {center: [23.52, 41.433, 13.464], radius: 3.7}
      - {center: [23.749, 31.423, 42.182], radius: 3.7}
      - {center: [22.91, 32.874, 37.472], radius: 3.7}
      - {center: [22.071, 34.325, 32.761], radius: 3.7}
      - {center: [21.232, 35.776, 28.05], radius: 3.7}
      - {center: [20.393, 37.226, 23.339], radius: 3.7}
      - {center: [19.554, 38.677, 18.628], radius: 3.7}
      - {center: [18.715, 40.128, 13.918], radius: 3.7}
      - {center: [18.944, 30.118, 42.636], radius: 3.7}
      - {center: [18.105, 31.568, 37.925], radius: 3.7}
      - {center: [17.266, 33.019, 33.214], radius: 3.7}
      - {center: [16.427, 34.47, 28.504], radius: 3.7}
      - {center: [15.588, 35.921, 23.793], radius: 3.7}
      - {center: [14.749, 37.371, 19.082], radius: 3.7}
      - {center: [13.91, 38.822, 14.371], radius: 3.7}
      - {center: [14.139, 28.812, 43.09], radius: 3.7}
      - {center: [13.3, 30.263, 38.379], radius: 3.7}
      - {center: [9.944, 36.066, 19.536], radius: 3.7}
      - {center: [9.105, 37.516, 14.825], radius: 3.7}
      - {center: [9.334, 27.506, 43.543], radius: 3.7}
      - {center: [8.495, 28.957, 38.833], radius: 3.7}
      - {center: [5.139, 34.76, 19.989], radius: 3.7}
      - {center: [4.3, 36.211, 15.279], radius: 3.7}
      - {center: [4.529, 26.201, 43.997], radius: 3.7}
      - {center: [3.69, 27.651, 39.286], radius: 3.7}
      - {center: [2.851, 29.102, 34.575], radius: 3.7}
      - {center: [1.173, 32.004, 25.154], radius: 3.7}
      - {center: [0.334, 33.454, 20.443], radius: 3.7}
      - {center: [31.63, 19.84, 37.211], radius: 3.7}
      - {center: [30.791, 21.291, 32.501], radius: 3.7}
      - {center: [29.952, 22.741, 27.79], radius: 3.7}
      - {center: [29.113, 24.192, 23.079], radius: 3.7}
      - {center: [28.274, 25.643, 18.368], radius: 3.7}
      - {center: [27.435, 27.093, 13.658], radius: 3.7}
      - {center: [26.596, 28.544, 8.947], radius: 3.7}
      - {center: [26.825, 18.534, 37.665], radius: 3.7}
      - {center: [25.986, 19.985, 32.954], radius: 3.7}
      - {center: [25.147, 21.436, 28.244], radius: 3.7}
      - {center: [23.469, 24.337, 18.822], radius: 3.7}
      - {center: [22.63, 25.788, 14.111], radius: 3.7}
      - {center: [21.791, 27.239, 9.4], radius: 3.7}
      - {center: [22.02, 17.228, 38.119], radius: 3.7}
      - {center: [21.181, 18.679, 33.408], radius: 3.7}
      - {center: [17.825, 24.482, 14.565], radius: 3.7}
      - {center: [16.986, 25.933, 9.854], radius: 3.7}
      - {center: [17.215, 15.923, 38.572], radius: 3.7}
      - {center: [16.376, 17.373, 33.862], radius: 3.7}
      - {center: [13.02, 23.176, 15.019], radius: 3.7}
      - {center: [12.181, 24.627, 10.308], radius: 3.7}
      - {center: [12.41, 14.617, 39.026], radius: 3.7}
      - {center: [11.571, 16.068, 34.315], radius: 3.7}
      - {center: [10.732, 17.518, 29.605], radius: 3.7}
      - {center: [9.893, 18.969, 24.894], radius: 3.7}
      - {center: [9.054, 20.42, 20.183], radius: 3.7}
      - {center: [8.215, 21.871, 15.472], radius: 3.7}
      - {center: [7.376, 23.321, 10.761], radius: 3.7}
      - {center: [7.605, 13.311, 39.48], radius: 3.7}
      - {center: [6.766, 14.762, 34.769], radius: 3.7}
      - {center: [5.927, 16.213, 30.058], radius: 3.7}
      - {center: [5.088, 17.664, 25.347], radius: 3.7}
      - {center: [4.249, 19.114, 20.637], radius: 3.7}
      - {center: [3.41, 20.565, 15.926], radius: 3.7}
      - {center: [2.571, 22.016, 11.215], radius: 3.7}
      - {center: [2.799, 12.006, 39.933], radius: 3.7}
      - {center: [1.96, 13.456, 35.223], radius: 3.7}
      - {center: [1.121, 14.907, 30.512], radius: 3.7}
      - {center: [0.282, 16.358, 25.801], radius: 3.7}
    oracle: {waypoints: [[9.701, 41.215, 31.779], [10.25, 32.75, 27.25], [17.25, 16.75, 20.25], [17.483, 8.605, 20.35]], planned_length: 36.5799, driven_length: 35.3575, optimal_time: 11.7858, step_limit: 71, oracle_steps: 40, min_clearance: 2.5868, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5949, average_visibility: 6.695, dispersion: 1.8919, characteristic_dimension: 8.9656, tortuosity: 1.0327, trap_depth: 0.0, score: 0.2617}
  - name: offset_walls3d-easy-009
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [44.317, 7.528, 13.06], heading: 1.915, pitch: 0.0}
    target: {center: [25.675, 34.632, 19.494], radius: 2.0}
    obstacles:
      - {center: [43.611, 21.449, 2.033], radius: 3.7}
      - {center: [47.474, 23.538, 4.424], radius: 3.7}
      - {center: [34.354, 15.199, 1.538], radius: 3.7}
      - {center: [38.217, 17.288, 3.928], radius: 3.7}
      - {center: [42.079, 19.378, 6.319], radius: 3.7}
      - {center: [45.942, 21.467, 8.709], radius: 3.7}
      - {center: [49.805, 23.556, 11.1], radius: 3.7}
      - {center: [28.96, 11.039, 3.433], radius: 3.7}
      - {center: [32.822, 13.128, 5.823], radius: 3.7}
      - {center: [48.273, 21.485, 15.385], radius: 3.7}
      - {center: [27.428, 8.968, 7.718], radius: 3.7}
      - {center: [31.29, 11.057, 10.109], radius: 3.7}
      - {center: [46.741, 19.414, 19.67], radius: 3.7}
      - {center: [25.896, 6.897, 12.004], radius: 3.7}
      - {center: [29.759, 8.986, 14.394], radius: 3.7}
      - {center: [33.621, 11.075, 16.784], radius: 3.7}
      - {center: [41.347, 15.254, 21.565], radius: 3.7}
      - {center: [45.209, 17.343, 23.956], radius: 3.7}
      - {center: [49.072, 19.432, 26.346], radius: 3.7}
      - {center: [24.364, 4.826, 16.289], radius: 3.7}
      - {center: [28.227, 6.915, 18.679], radius: 3.7}
      - {center: [32.09, 9.004, 21.07], radius: 3.7}
      - {center: [35.952, 11.093, 23.46], radius: 3.7}
      - {center: [39.815, 13.183, 25.851], radius: 3.7}
      - {center: [43.678, 15.272, 28.241], radius: 3.7}
      - {center: [47.54, 17.361, 30.632], radius: 3.7}
      - {center: [22.832, 2.755, 20.574], radius: 3.7}
      - {center: [26.695, 4.844, 22.965], radius: 3.7}
      - {center: [30.558, 6.933, 25.355], radius: 3.7}
      - {center: [34.42, 9.022, 27.746], radius: 3.7}
      - {center: [38.283, 11.112, 30.136], radius: 3.7}
      - {center: [42.146, 13.201, 32.527], radius: 3.7}
      - {center: [46.009, 15.29, 34.917], radius: 3.7}
      - {center: [31.962, 30.68, 2.331], radius: 3.7}
      - {center: [35.825, 32.769, 4.721], radius: 3.7}
      - {center: [39.688, 34.858, 7.112], radius: 3.7}
      - {center: [43.55, 36.948, 9.502], radius: 3.7}
      - {center: [47.413, 39.037, 11.892], radius: 3.7}
      - {center: [22.705, 24.43, 1.835], radius: 3.7}
      - {center: [26.568, 26.519, 4.226], radius: 3.7}
      - {center: [30.43, 28.609, 6.616], radius: 3.7}
      - {center: [34.293, 30.698, 9.006], radius: 3.7}
      - {center: [38.156, 32.787, 11.397], radius: 3.7}
      - {center: [42.019, 34.877, 13.787], radius: 3.7}
      - {center: [45.881, 36.966, 16.178], radius: 3.7}
      - {center: [21.173, 22.359, 6.12], radius: 3.7}
      - {center: [25.036, 24.448, 8.511], radius: 3.7}
      - {center: [28.899, 26.538, 10.901], radius: 3.7}
      - {center: [36.624, 30.716, 15.682], radius: 3.7}
      - {center: [40.487, 32.805, 18.073], radius: 3.7}
      - {center: [44.35, 34.895, 20.463], radius: 3.7}
      - {center: [19.641, 20.288, 10.406], radius: 3.7}
      - {center: [23.504, 22.377, 12.796], radius: 3.7}
      - {center: [38.955, 30.734, 22.358], radius: 3.7}
      - {center: [42.818, 32.824, 24.749], radius: 3.7}
      - {center: [18.11, 18.217, 14.691], radius: 3.7}
      - {center: [21.972, 20.306, 17.082], radius: 3.7}
      - {center: [37.423, 28.663, 26.643], radius: 3.7}
      - {center: [41.286, 30.753, 29.034], radius: 3.7}
      - {center: [16.578, 16.146, 18.977], radius: 3.7}
      - {center: [20.44, 18.235, 21.367], radius: 3.7}
      - {center: [24.303, 20.325, 23.757], radius: 3.7}
      - {center: [28.166, 22.414, 26.148], radius: 3.7}
      - {center: [32.029, 24.503, 28.538], radius: 3.7}
      - {center: [35.891, 26.592, 30.929], radius: 3.7}
      - {center: [39.754, 28.682, 33.319], radius: 3.7}
      - {center: [15.046, 14.075, 23.262], radius: 3.7}
      - {center: [18.909, 16.164, 25.652], radius: 3.7}
      - {center: [22.771, 18.253, 28.043], radius: 3.7}
      - {center: [26.634, 20.343, 30.433], radius: 3.7}
      - {center: [30.497, 22.432, 32.824], radius: 3.7}
      - {center: [34.36, 24.521, 35.214], radius: 3.7}
      - {center: [38.222, 26.611, 37.605], radius: 3.7}
    oracle: {waypoints: [[44.317, 7.528, 13.06], [25.675, 34.632, 19.494]], planned_length: 33.5194, driven_length: 32.2928, optimal_time: 10.7643, step_limit: 65, oracle_steps: 33, min_clearance: 3.2012, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.371, average_visibility: 6.7763, dispersion: 1.8382, characteristic_dimension: 10.3794, tortuosity: 1.0, trap_depth: 0.0, score: 0.2085}
  - name: offset_walls3d-easy-010
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 66
    start: {position: [13.856, 33.427, 26.631], heading: -0.403, pitch: 0.0}
    target: {center: [41.449, 18.24, 19.668], radius: 2.0}
    obstacles:
      - {center: [12.524, 10.272, 27.974], radius: 3.7}
      - {center: [15.035, 13.532, 30.815], radius: 3.7}
      - {center: [17.546, 16.791, 33.656], radius: 3.7}
      - {center: [20.057, 20.051, 36.497], radius: 3.7}
      - {center: [22.568, 23.31, 39.338], radius: 3.7}
      - {center: [25.079, 26.569, 42.179], radius: 3.7}
      - {center: [27.59, 29.829, 45.02], radius: 3.7}
      - {center: [13.158, 13.245, 24.004], radius: 3.7}
      - {center: [15.669, 16.504, 26.845], radius: 3.7}
      - {center: [18.18, 19.763, 29.686], radius: 3.7}
      - {center: [23.202, 26.282, 35.368], radius: 3.7}
      - {center: [25.713, 29.542, 38.209], radius: 3.7}
      - {center: [28.224, 32.801, 41.05], radius: 3.7}
      - {center: [13.792, 16.217, 20.034], radius: 3.7}
      - {center: [16.303, 19.476, 22.875], radius: 3.7}
      - {center: [26.347, 32.514, 34.238], radius: 3.7}
      - {center: [28.858, 35.773, 37.079], radius: 3.7}
      - {center: [14.426, 19.189, 16.063], radius: 3.7}
      - {center: [16.937, 22.449, 18.904], radius: 3.7}
      - {center: [26.981, 35.486, 30.268], radius: 3.7}
      - {center: [29.492, 38.746, 33.109], radius: 3.7}
      - {center: [15.06, 22.161, 12.093], radius: 3.7}
      - {center: [17.571, 25.421, 14.934], radius: 3.7}
      - {center: [20.082, 28.68, 17.775], radius: 3.7}
      - {center: [22.593, 31.94, 20.616], radius: 3.7}
      - {center: [25.104, 35.199, 23.457], radius: 3.7}
      - {center: [27.615, 38.458, 26.298], radius: 3.7}
      - {center: [30.126, 41.718, 29.139], radius: 3.7}
      - {center: [15.694, 25.134, 8.123], radius: 3.7}
      - {center: [18.205, 28.393, 10.963], radius: 3.7}
      - {center: [20.716, 31.652, 13.804], radius: 3.7}
      - {center: [23.227, 34.912, 16.645], radius: 3.7}
      - {center: [25.738, 38.171, 19.486], radius: 3.7}
      - {center: [28.249, 41.431, 22.327], radius: 3.7}
      - {center: [30.76, 44.69, 25.168], radius: 3.7}
      - {center: [16.328, 28.106, 4.152], radius: 3.7}
      - {center: [18.839, 31.365, 6.993], radius: 3.7}
      - {center: [21.35, 34.625, 9.834], radius: 3.7}
      - {center: [23.861, 37.884, 12.675], radius: 3.7}
      - {center: [26.372, 41.143, 15.516], radius: 3.7}
      - {center: [28.883, 44.403, 18.357], radius: 3.7}
      - {center: [31.394, 47.662, 21.198], radius: 3.7}
      - {center: [24.5, 3.681, 24.952], radius: 3.7}
      - {center: [27.011, 6.94, 27.793], radius: 3.7}
      - {center: [29.522, 10.2, 30.634], radius: 3.7}
      - {center: [32.033, 13.459, 33.475], radius: 3.7}
      - {center: [34.544, 16.718, 36.316], radius: 3.7}
      - {center: [37.055, 19.978, 39.157], radius: 3.7}
      - {center: [39.566, 23.237, 41.998], radius: 3.7}
      - {center: [25.134, 6.653, 20.982], radius: 3.7}
      - {center: [27.645, 9.912, 23.823], radius: 3.7}
      - {center: [30.156, 13.172, 26.664], radius: 3.7}
      - {center: [32.667, 16.431, 29.505], radius: 3.7}
      - {center: [35.178, 19.691, 32.346], radius: 3.7}
      - {center: [37.689, 22.95, 35.187], radius: 3.7}
      - {center: [40.2, 26.209, 38.028], radius: 3.7}
      - {center: [25.768, 9.625, 17.011], radius: 3.7}
      - {center: [28.279, 12.885, 19.852], radius: 3.7}
      - {center: [30.79, 16.144, 22.693], radius: 3.7}
      - {center: [33.301, 19.403, 25.534], radius: 3.7}
      - {center: [35.812, 22.663, 28.375], radius: 3.7}
      - {center: [38.323, 25.922, 31.216], radius: 3.7}
      - {center: [40.834, 29.182, 34.057], radius: 3.7}
      - {center: [26.402, 12.597, 13.041], radius: 3.7}
      - {center: [28.913, 15.857, 15.882], radius: 3.7}
      - {center: [38.957, 28.894, 27.246], radius: 3.7}
      - {center: [41.468, 32.154, 30.087], radius: 3.7}
      - {center: [27.036, 15.57, 9.071], radius: 3.7}
      - {center: [29.547, 18.829, 11.912], radius: 3.7}
      - {center: [39.591, 31.867, 23.275], radius: 3.7}
      - {center: [42.102, 35.126, 26.116], radius: 3.7}
      - {center: [27.67, 18.542, 5.1], radius: 3.7}
      - {center: [30.181, 21.801, 7.941], radius: 3.7}
      - {center: [32.692, 25.061, 10.782], radius: 3.7}
      - {center: [37.714, 31.58, 16.464], radius: 3.7}
      - {center: [40.225, 34.839, 19.305], radius: 3.7}
      - {center: [42.736, 38.098, 22.146], radius: 3.7}
      - {center: [28.304, 21.514, 1.13], radius: 3.7}
      - {center: [30.815, 24.773, 3.971], radius: 3.7}
      - {center: [33.326, 28.033, 6.812], radius: 3.7}
      - {center: [35.837, 31.292, 9.653], radius: 3.7}
      - {center: [38.348, 34.552, 12.494], radius: 3.7}
      - {center: [40.859, 37.811, 15.335], radius: 3.7}
      - {center: [43.37, 41.071, 18.176], radius: 3.7}
    oracle: {waypoints: [[13.856, 33.427, 26.631], [21.25, 25.75, 23.25], [32.75, 21.75, 19.75], [34.25, 21.75, 19.75], [41.449, 18.24, 19.668]], planned_length: 33.3605, driven_length: 32.546, optimal_time: 10.8487, step_limit: 66, oracle_steps: 35, min_clearance: 2.4761, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5177, average_visibility: 6.6023, dispersion: 2.1926, characteristic_dimension: 8.2863, tortuosity: 1.0342, trap_depth: 0.0, score: 0.2831}
  - name: offset_walls3d-easy-011
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 60
    start: {position: [42.335, 28.789, 27.078], heading: -2.59, pitch: 0.0}
    target: {center: [12.628, 24.314, 24.444], radius: 2.0}
    obstacles:
      - {center: [34.822, 15.335, 43.682], radius: 3.7}
      - {center: [35.376, 14.545, 38.776], radius: 3.7}
      - {center: [35.93, 13.756, 33.87], radius: 3.7}
      - {center: [36.483, 12.966, 28.964], radius: 3.7}
      - {center: [37.037, 12.176, 24.058], radius: 3.7}
      - {center: [37.591, 11.387, 19.152], radius: 3.7}
      - {center: [38.145, 10.597, 14.246], radius: 3.7}
      - {center: [34.163, 20.216, 42.822], radius: 3.7}
      - {center: [34.717, 19.427, 37.916], radius: 3.7}
      - {center: [35.27, 18.637, 33.01], radius: 3.7}
      - {center: [35.824, 17.847, 28.104], radius: 3.7}
      - {center: [36.378, 17.058, 23.198], radius: 3.7}
      - {center: [36.932, 16.268, 18.292], radius: 3.7}
      - {center: [37.486, 15.478, 13.385], radius: 3.7}
      - {center: [33.504, 25.097, 41.962], radius: 3.7}
      - {center: [34.058, 24.308, 37.056], radius: 3.7}
      - {center: [34.611, 23.518, 32.15], radius: 3.7}
      - {center: [36.273, 21.149, 17.432], radius: 3.7}
      - {center: [36.827, 20.36, 12.525], radius: 3.7}
      - {center: [32.845, 29.979, 41.102], radius: 3.7}
      - {center: [33.398, 29.189, 36.196], radius: 3.7}
      - {center: [33.952, 28.399, 31.29], radius: 3.7}
      - {center: [36.168, 25.241, 11.665], radius: 3.7}
      - {center: [32.186, 34.86, 40.242], radius: 3.7}
      - {center: [32.739, 34.07, 35.336], radius: 3.7}
      - {center: [33.293, 33.281, 30.43], radius: 3.7}
      - {center: [34.955, 30.912, 15.711], radius: 3.7}
      - {center: [35.509, 30.122, 10.805], radius: 3.7}
      - {center: [31.527, 39.741, 39.382], radius: 3.7}
      - {center: [32.08, 38.951, 34.476], radius: 3.7}
      - {center: [32.634, 38.162, 29.57], radius: 3.7}
      - {center: [33.188, 37.372, 24.664], radius: 3.7}
      - {center: [33.742, 36.582, 19.757], radius: 3.7}
      - {center: [34.296, 35.793, 14.851], radius: 3.7}
      - {center: [34.85, 35.003, 9.945], radius: 3.7}
      - {center: [30.867, 44.622, 38.522], radius: 3.7}
      - {center: [31.421, 43.833, 33.616], radius: 3.7}
      - {center: [31.975, 43.043, 28.71], radius: 3.7}
      - {center: [32.529, 42.253, 23.804], radius: 3.7}
      - {center: [33.083, 41.464, 18.897], radius: 3.7}
      - {center: [33.637, 40.674, 13.991], radius: 3.7}
      - {center: [34.191, 39.884, 9.085], radius: 3.7}
      - {center: [21.031, 13.258, 42.459], radius: 3.7}
      - {center: [21.585, 12.468, 37.553], radius: 3.7}
      - {center: [22.139, 11.678, 32.647], radius: 3.7}
      - {center: [22.692, 10.889, 27.741], radius: 3.7}
      - {center: [23.246, 10.099, 22.835], radius: 3.7}
      - {center: [23.8, 9.309, 17.929], radius: 3.7}
      - {center: [24.354, 8.52, 13.023], radius: 3.7}
      - {center: [20.372, 18.139, 41.599], radius: 3.7}
      - {center: [20.926, 17.349, 36.693], radius: 3.7}
      - {center: [21.48, 16.56, 31.787], radius: 3.7}
      - {center: [22.033, 15.77, 26.881], radius: 3.7}
      - {center: [22.587, 14.98, 21.975], radius: 3.7}
      - {center: [23.141, 14.191, 17.069], radius: 3.7}
      - {center: [23.695, 13.401, 12.163], radius: 3.7}
      - {center: [19.713, 23.02, 40.739], radius: 3.7}
      - {center: [20.267, 22.23, 35.833], radius: 3.7}
      - {center: [21.928, 19.861, 21.115], radius: 3.7}
      - {center: [22.482, 19.072, 16.209], radius: 3.7}
      - {center: [23.036, 18.282, 11.303], radius: 3.7}
      - {center: [19.054, 27.901, 39.879], radius: 3.7}
      - {center: [21.269, 24.743, 20.255], radius: 3.7}
      - {center: [21.823, 23.953, 15.349], radius: 3.7}
      - {center: [22.377, 23.163, 10.443], radius: 3.7}
      - {center: [18.395, 32.782, 39.019], radius: 3.7}
      - {center: [18.949, 31.993, 34.113], radius: 3.7}
      - {center: [20.61, 29.624, 19.395], radius: 3.7}
      - {center: [21.164, 28.834, 14.489], radius: 3.7}
      - {center: [21.718, 28.045, 9.583], radius: 3.7}
      - {center: [17.736, 37.664, 38.159], radius: 3.7}
      - {center: [18.289, 36.874, 33.253], radius: 3.7}
      - {center: [18.843, 36.084, 28.347], radius: 3.7}
      - {center: [19.397, 35.295, 23.441], radius: 3.7}
      - {center: [19.951, 34.505, 18.535], radius: 3.7}
      - {center: [20.505, 33.715, 13.629], radius: 3.7}
      - {center: [21.059, 32.926, 8.723], radius: 3.7}
      - {center: [17.077, 42.545, 37.299], radius: 3.7}
      - {center: [17.63, 41.755, 32.393], radius: 3.7}
      - {center: [18.184, 40.965, 27.487], radius: 3.7}
      - {center: [18.738, 40.176, 22.581], radius: 3.7}
      - {center: [19.292, 39.386, 17.675], radius: 3.7}
      - {center: [19.846, 38.597, 12.769], radius: 3.7}
      - {center: [20.4, 37.807, 7.863], radius: 3.7}
    oracle: {waypoints: [[42.335, 28.789, 27.078], [34.75, 26.75, 25.25], [23.75, 26.75, 25.75], [21.25, 26.75, 26.25], [18.75, 26.25, 26.25], [12.628, 24.314, 24.444]], planned_length: 30.8446, driven_length: 29.9411, optimal_time: 9.9804, step_limit: 60, oracle_steps: 33, min_clearance: 2.1272, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.6675, dispersion: 1.4613, characteristic_dimension: 9.2621, tortuosity: 1.0228, trap_depth: 0.0, score: 0.25}
  - name: offset_walls3d-easy-012
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 63
    start: {position: [17.7, 37.253, 34.38], heading: -1.072, pitch: 0.0}
    target: {center: [25.495, 5.481, 36.731], radius: 2.0}
    obstacles:
      - {center: [1.514, 25.992, 45.466], radius: 3.7}
      - {center: [6.178, 27.233, 46.772], radius: 3.7}
      - {center: [10.842, 28.473, 48.077], radius: 3.7}
      - {center: [15.507, 29.714, 49.383], radius: 3.7}
      - {center: [2.867, 25.968, 40.653], radius: 3.7}
      - {center: [7.532, 27.209, 41.958], radius: 3.7}
      - {center: [12.196, 28.449, 43.264], radius: 3.7}
      - {center: [16.86, 29.69, 44.57], radius: 3.7}
      - {center: [21.525, 30.931, 45.875], radius: 3.7}
      - {center: [26.189, 32.172, 47.181], radius: 3.7}
      - {center: [30.853, 33.413, 48.486], radius: 3.7}
      - {center: [4.221, 25.944, 35.84], radius: 3.7}
      - {center: [8.885, 27.184, 37.145], radius: 3.7}
      - {center: [22.878, 30.907, 41.062], radius: 3.7}
      - {center: [27.542, 32.148, 42.367], radius: 3.7}
      - {center: [32.207, 33.389, 43.673], radius: 3.7}
      - {center: [5.575, 25.919, 31.026], radius: 3.7}
      - {center: [10.239, 27.16, 32.332], radius: 3.7}
      - {center: [28.896, 32.124, 37.554], radius: 3.7}
      - {center: [33.56, 33.365, 38.86], radius: 3.7}
      - {center: [6.928, 25.895, 26.213], radius: 3.7}
      - {center: [11.592, 27.136, 27.519], radius: 3.7}
      - {center: [25.585, 30.859, 31.435], radius: 3.7}
      - {center: [30.25, 32.1, 32.741], radius: 3.7}
      - {center: [34.914, 33.341, 34.046], radius: 3.7}
      - {center: [8.282, 25.871, 21.4], radius: 3.7}
      - {center: [12.946, 27.112, 22.706], radius: 3.7}
      - {center: [17.61, 28.353, 24.011], radius: 3.7}
      - {center: [22.275, 29.594, 25.317], radius: 3.7}
      - {center: [26.939, 30.835, 26.622], radius: 3.7}
      - {center: [31.603, 32.076, 27.928], radius: 3.7}
      - {center: [36.268, 33.317, 29.233], radius: 3.7}
      - {center: [9.635, 25.847, 16.587], radius: 3.7}
      - {center: [14.3, 27.088, 17.892], radius: 3.7}
      - {center: [18.964, 28.329, 19.198], radius: 3.7}
      - {center: [23.628, 29.57, 20.503], radius: 3.7}
      - {center: [28.293, 30.811, 21.809], radius: 3.7}
      - {center: [32.957, 32.052, 23.114], radius: 3.7}
      - {center: [37.621, 33.292, 24.42], radius: 3.7}
      - {center: [4.841, 12.43, 46.47], radius: 3.7}
      - {center: [9.505, 13.671, 47.775], radius: 3.7}
      - {center: [14.169, 14.912, 49.081], radius: 3.7}
      - {center: [6.194, 12.406, 41.656], radius: 3.7}
      - {center: [10.859, 13.647, 42.962], radius: 3.7}
      - {center: [15.523, 14.888, 44.267], radius: 3.7}
      - {center: [20.187, 16.128, 45.573], radius: 3.7}
      - {center: [24.852, 17.369, 46.879], radius: 3.7}
      - {center: [29.516, 18.61, 48.184], radius: 3.7}
      - {center: [34.18, 19.851, 49.49], radius: 3.7}
      - {center: [7.548, 12.382, 36.843], radius: 3.7}
      - {center: [12.212, 13.623, 38.149], radius: 3.7}
      - {center: [16.877, 14.863, 39.454], radius: 3.7}
      - {center: [30.87, 18.586, 43.371], radius: 3.7}
      - {center: [35.534, 19.827, 44.676], radius: 3.7}
      - {center: [8.902, 12.358, 32.03], radius: 3.7}
      - {center: [13.566, 13.599, 33.335], radius: 3.7}
      - {center: [32.223, 18.562, 38.558], radius: 3.7}
      - {center: [36.887, 19.803, 39.863], radius: 3.7}
      - {center: [10.255, 12.334, 27.217], radius: 3.7}
      - {center: [14.919, 13.574, 28.522], radius: 3.7}
      - {center: [19.584, 14.815, 29.828], radius: 3.7}
      - {center: [33.577, 18.538, 33.744], radius: 3.7}
      - {center: [38.241, 19.779, 35.05], radius: 3.7}
      - {center: [11.609, 12.31, 22.403], radius: 3.7}
      - {center: [16.273, 13.55, 23.709], radius: 3.7}
      - {center: [20.937, 14.791, 25.015], radius: 3.7}
      - {center: [25.602, 16.032, 26.32], radius: 3.7}
      - {center: [30.266, 17.273, 27.626], radius: 3.7}
      - {center: [34.93, 18.514, 28.931], radius: 3.7}
      - {center: [39.595, 19.755, 30.237], radius: 3.7}
      - {center: [12.962, 12.285, 17.59], radius: 3.7}
      - {center: [17.627, 13.526, 18.896], radius: 3.7}
      - {center: [22.291, 14.767, 20.201], radius: 3.7}
      - {center: [26.955, 16.008, 21.507], radius: 3.7}
      - {center: [31.62, 17.249, 22.812], radius: 3.7}
      - {center: [36.284, 18.49, 24.118], radius: 3.7}
      - {center: [40.948, 19.731, 25.423], radius: 3.7}
    oracle: {waypoints: [[17.7, 37.253, 34.38], [25.495, 5.481, 36.731]], planned_length: 32.7986, driven_length: 31.3929, optimal_time: 10.4643, step_limit: 63, oracle_steps: 32, min_clearance: 3.2557, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3706, average_visibility: 6.8443, dispersion: 1.4035, characteristic_dimension: 10.4709, tortuosity: 1.0, trap_depth: 0.0, score: 0.1964}
  - name: offset_walls3d-easy-013
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 63
    start: {position: [24.332, 8.984, 12.656], heading: 2.13, pitch: 0.0}
    target: {center: [22.431, 40.753, 10.511], radius: 2.0}
    obstacles:
      - {center: [37.743, 19.059, 28.016], radius: 3.7}
      - {center: [32.763, 18.739, 27.69], radius: 3.7}
      - {center: [27.784, 18.419, 27.365], radius: 3.7}
      - {center: [22.805, 18.099, 27.039], radius: 3.7}
      - {center: [17.826, 17.779, 26.713], radius: 3.7}
      - {center: [12.847, 17.459, 26.387], radius: 3.7}
      - {center: [7.868, 17.139, 26.062], radius: 3.7}
      - {center: [38.088, 18.743, 23.038], radius: 3.7}
      - {center: [33.109, 18.423, 22.712], radius: 3.7}
      - {center: [28.13, 18.104, 22.387], radius: 3.7}
      - {center: [23.151, 17.784, 22.061], radius: 3.7}
      - {center: [18.172, 17.464, 21.735], radius: 3.7}
      - {center: [13.193, 17.144, 21.409], radius: 3.7}
      - {center: [8.214, 16.824, 21.084], radius: 3.7}
      - {center: [38.434, 18.428, 18.06], radius: 3.7}
      - {center: [33.455, 18.108, 17.734], radius: 3.7}
      - {center: [28.476, 17.788, 17.408], radius: 3.7}
      - {center: [23.497, 17.468, 17.083], radius: 3.7}
      - {center: [18.518, 17.148, 16.757], radius: 3.7}
      - {center: [13.539, 16.828, 16.431], radius: 3.7}
      - {center: [8.56, 16.508, 16.106], radius: 3.7}
      - {center: [38.78, 18.113, 13.082], radius: 3.7}
      - {center: [33.801, 17.793, 12.756], radius: 3.7}
      - {center: [13.885, 16.513, 11.453], radius: 3.7}
      - {center: [8.906, 16.193, 11.128], radius: 3.7}
      - {center: [39.126, 17.797, 8.104], radius: 3.7}
      - {center: [34.147, 17.477, 7.778], radius: 3.7}
      - {center: [14.231, 16.197, 6.475], radius: 3.7}
      - {center: [9.252, 15.877, 6.149], radius: 3.7}
      - {center: [39.472, 17.482, 3.126], radius: 3.7}
      - {center: [34.493, 17.162, 2.8], radius: 3.7}
      - {center: [29.514, 16.842, 2.474], radius: 3.7}
      - {center: [19.556, 16.202, 1.823], radius: 3.7}
      - {center: [14.577, 15.882, 1.497], radius: 3.7}
      - {center: [9.598, 15.562, 1.171], radius: 3.7}
      - {center: [36.908, 33.002, 27.074], radius: 3.7}
      - {center: [31.929, 32.682, 26.749], radius: 3.7}
      - {center: [26.95, 32.362, 26.423], radius: 3.7}
      - {center: [21.971, 32.042, 26.097], radius: 3.7}
      - {center: [16.992, 31.722, 25.771], radius: 3.7}
      - {center: [12.013, 31.402, 25.446], radius: 3.7}
      - {center: [7.033, 31.082, 25.12], radius: 3.7}
      - {center: [37.254, 32.687, 22.096], radius: 3.7}
      - {center: [32.275, 32.367, 21.771], radius: 3.7}
      - {center: [27.296, 32.047, 21.445], radius: 3.7}
      - {center: [17.338, 31.407, 20.793], radius: 3.7}
      - {center: [12.359, 31.087, 20.468], radius: 3.7}
      - {center: [7.379, 30.767, 20.142], radius: 3.7}
      - {center: [37.6, 32.371, 17.118], radius: 3.7}
      - {center: [32.621, 32.051, 16.793], radius: 3.7}
      - {center: [12.704, 30.772, 15.49], radius: 3.7}
      - {center: [7.725, 30.452, 15.164], radius: 3.7}
      - {center: [37.946, 32.056, 12.14], radius: 3.7}
      - {center: [32.967, 31.736, 11.815], radius: 3.7}
      - {center: [13.05, 30.456, 10.512], radius: 3.7}
      - {center: [8.071, 30.136, 10.186], radius: 3.7}
      - {center: [38.292, 31.74, 7.162], radius: 3.7}
      - {center: [33.313, 31.42, 6.837], radius: 3.7}
      - {center: [28.334, 31.1, 6.511], radius: 3.7}
      - {center: [23.355, 30.781, 6.185], radius: 3.7}
      - {center: [18.375, 30.461, 5.859], radius: 3.7}
      - {center: [13.396, 30.141, 5.534], radius: 3.7}
      - {center: [8.417, 29.821, 5.208], radius: 3.7}
      - {center: [38.638, 31.425, 2.184], radius: 3.7}
      - {center: [33.659, 31.105, 1.859], radius: 3.7}
      - {center: [28.68, 30.785, 1.533], radius: 3.7}
      - {center: [23.7, 30.465, 1.207], radius: 3.7}
      - {center: [18.721, 30.145, 0.881], radius: 3.7}
      - {center: [13.742, 29.825, 0.556], radius: 3.7}
      - {center: [8.763, 29.505, 0.23], radius: 3.7}
    oracle: {waypoints: [[24.332, 8.984, 12.656], [22.25, 17.25, 10.75], [21.75, 30.75, 12.25], [21.75, 32.75, 12.25], [22.431, 40.753, 10.511]], planned_length: 32.545, driven_length: 31.2752, optimal_time: 10.4251, step_limit: 63, oracle_steps: 34, min_clearance: 2.2065, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.535, average_visibility: 6.6524, dispersion: 1.7071, characteristic_dimension: 8.6122, tortuosity: 1.0203, trap_depth: 0.0, score: 0.2641}
  - name: offset_walls3d-easy-014
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 60
    start: {position: [21.456, 40.072, 33.597], heading: -1.647, pitch: 0.0}
    target: {center: [24.168, 9.649, 36.128], radius: 2.0}
    obstacles:
      - {center: [0.928, 31.448, 34.165], radius: 3.7}
      - {center: [4.425, 32.053, 37.687], radius: 3.7}
      - {center: [7.922, 32.658, 41.21], radius: 3.7}
      - {center: [11.418, 33.262, 44.732], radius: 3.7}
      - {center: [14.915, 33.867, 48.254], radius: 3.7}
      - {center: [4.474, 31.471, 30.64], radius: 3.7}
      - {center: [7.971, 32.076, 34.163], radius: 3.7}
      - {center: [11.468, 32.681, 37.685], radius: 3.7}
      - {center: [14.965, 33.285, 41.207], radius: 3.7}
      - {center: [18.462, 33.89, 44.729], radius: 3.7}
      - {center: [21.959, 34.495, 48.251], radius: 3.7}
      - {center: [8.02, 31.494, 27.116], radius: 3.7}
      - {center: [11.517, 32.099, 30.638], radius: 3.7}
      - {center: [15.014, 32.703, 34.16], radius: 3.7}
      - {center: [25.505, 34.517, 44.727], radius: 3.7}
      - {center: [29.002, 35.122, 48.249], radius: 3.7}
      - {center: [11.566, 31.517, 23.591], radius: 3.7}
      - {center: [15.063, 32.121, 27.113], radius: 3.7}
      - {center: [18.56, 32.726, 30.635], radius: 3.7}
      - {center: [32.548, 35.145, 44.724], radius: 3.7}
      - {center: [15.113, 31.54, 20.066], radius: 3.7}
      - {center: [18.61, 32.144, 23.589], radius: 3.7}
      - {center: [22.107, 32.749, 27.111], radius: 3.7}
      - {center: [32.597, 34.563, 37.677], radius: 3.7}
      - {center: [36.094, 35.168, 41.2], radius: 3.7}
      - {center: [18.659, 31.562, 16.542], radius: 3.7}
      - {center: [22.156, 32.167, 20.064], radius: 3.7}
      - {center: [25.653, 32.772, 23.586], radius: 3.7}
      - {center: [29.15, 33.376, 27.108], radius: 3.7}
      - {center: [32.647, 33.981, 30.63], radius: 3.7}
      - {center: [36.144, 34.586, 34.153], radius: 3.7}
      - {center: [39.64, 35.19, 37.675], radius: 3.7}
      - {center: [22.205, 31.585, 13.017], radius: 3.7}
      - {center: [25.702, 32.19, 16.539], radius: 3.7}
      - {center: [29.199, 32.795, 20.061], radius: 3.7}
      - {center: [32.696, 33.399, 23.583], radius: 3.7}
      - {center: [36.193, 34.004, 27.106], radius: 3.7}
      - {center: [39.69, 34.609, 30.628], radius: 3.7}
      - {center: [43.187, 35.213, 34.15], radius: 3.7}
      - {center: [2.166, 17.551, 35.321], radius: 3.7}
      - {center: [5.663, 18.156, 38.844], radius: 3.7}
      - {center: [9.16, 18.761, 42.366], radius: 3.7}
      - {center: [12.657, 19.365, 45.888], radius: 3.7}
      - {center: [16.154, 19.97, 49.41], radius: 3.7}
      - {center: [5.712, 17.574, 31.797], radius: 3.7}
      - {center: [9.209, 18.179, 35.319], radius: 3.7}
      - {center: [12.706, 18.783, 38.841], radius: 3.7}
      - {center: [16.203, 19.388, 42.363], radius: 3.7}
      - {center: [19.7, 19.993, 45.885], radius: 3.7}
      - {center: [23.197, 20.597, 49.408], radius: 3.7}
      - {center: [9.259, 17.597, 28.272], radius: 3.7}
      - {center: [12.756, 18.202, 31.794], radius: 3.7}
      - {center: [23.246, 20.016, 42.361], radius: 3.7}
      - {center: [26.743, 20.62, 45.883], radius: 3.7}
      - {center: [30.24, 21.225, 49.405], radius: 3.7}
      - {center: [12.805, 17.62, 24.747], radius: 3.7}
      - {center: [26.793, 20.038, 38.836], radius: 3.7}
      - {center: [30.29, 20.643, 42.358], radius: 3.7}
      - {center: [33.786, 21.248, 45.88], radius: 3.7}
      - {center: [16.351, 17.642, 21.222], radius: 3.7}
      - {center: [19.848, 18.247, 24.745], radius: 3.7}
      - {center: [30.339, 20.061, 35.311], radius: 3.7}
      - {center: [33.836, 20.666, 38.833], radius: 3.7}
      - {center: [37.333, 21.271, 42.356], radius: 3.7}
      - {center: [19.897, 17.665, 17.698], radius: 3.7}
      - {center: [23.394, 18.27, 21.22], radius: 3.7}
      - {center: [26.891, 18.875, 24.742], radius: 3.7}
      - {center: [30.388, 19.479, 28.264], radius: 3.7}
      - {center: [33.885, 20.084, 31.787], radius: 3.7}
      - {center: [37.382, 20.689, 35.309], radius: 3.7}
      - {center: [40.879, 21.293, 38.831], radius: 3.7}
      - {center: [23.444, 17.688, 14.173], radius: 3.7}
      - {center: [26.941, 18.293, 17.695], radius: 3.7}
      - {center: [30.438, 18.897, 21.217], radius: 3.7}
      - {center: [33.934, 19.502, 24.74], radius: 3.7}
      - {center: [37.431, 20.107, 28.262], radius: 3.7}
      - {center: [40.928, 20.711, 31.784], radius: 3.7}
      - {center: [44.425, 21.316, 35.306], radius: 3.7}
    oracle: {waypoints: [[21.456, 40.072, 33.597], [21.25, 33.75, 36.25], [21.25, 21.25, 36.25], [21.25, 19.25, 35.75], [24.168, 9.649, 36.128]], planned_length: 31.4625, driven_length: 29.7077, optimal_time: 9.9026, step_limit: 60, oracle_steps: 34, min_clearance: 2.0912, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.5742, dispersion: 2.0735, characteristic_dimension: 8.5792, tortuosity: 1.0266, trap_depth: 0.0, score: 0.276}
  - name: offset_walls3d-easy-015
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [44.379, 13.891, 34.112], heading: 1.31, pitch: 0.0}
    target: {center: [36.378, 44.407, 23.605], radius: 2.0}
    obstacles:
      - {center: [49.71, 29.639, 43.08], radius: 3.7}
      - {center: [44.966, 28.871, 44.461], radius: 3.7}
      - {center: [40.222, 28.102, 45.842], radius: 3.7}
      - {center: [35.479, 27.334, 47.223], radius: 3.7}
      - {center: [30.735, 26.566, 48.604], radius: 3.7}
      - {center: [48.685, 27.808, 38.541], radius: 3.7}
      - {center: [43.941, 27.04, 39.922], radius: 3.7}
      - {center: [39.198, 26.271, 41.303], radius: 3.7}
      - {center: [34.454, 25.503, 42.684], radius: 3.7}
      - {center: [29.71, 24.735, 44.066], radius: 3.7}
      - {center: [38.173, 24.44, 36.765], radius: 3.7}
      - {center: [33.429, 23.672, 38.146], radius: 3.7}
      - {center: [28.686, 22.904, 39.527], radius: 3.7}
      - {center: [37.148, 22.609, 32.227], radius: 3.7}
      - {center: [32.404, 21.841, 33.608], radius: 3.7}
      - {center: [27.661, 21.072, 34.989], radius: 3.7}
      - {center: [36.123, 20.778, 27.688], radius: 3.7}
      - {center: [31.38, 20.01, 29.069], radius: 3.7}
      - {center: [26.636, 19.241, 30.45], radius: 3.7}
      - {center: [49.33, 21.252, 19.007], radius: 3.7}
      - {center: [44.586, 20.483, 20.388], radius: 3.7}
      - {center: [39.842, 19.715, 21.769], radius: 3.7}
      - {center: [35.099, 18.947, 23.15], radius: 3.7}
      - {center: [30.355, 18.178, 24.531], radius: 3.7}
      - {center: [25.611, 17.41, 25.912], radius: 3.7}
      - {center: [48.305, 19.42, 14.468], radius: 3.7}
      - {center: [43.561, 18.652, 15.849], radius: 3.7}
      - {center: [38.818, 17.884, 17.23], radius: 3.7}
      - {center: [34.074, 17.116, 18.612], radius: 3.7}
      - {center: [29.33, 16.347, 19.993], radius: 3.7}
      - {center: [24.587, 15.579, 21.374], radius: 3.7}
      - {center: [46.341, 42.487, 38.656], radius: 3.7}
      - {center: [41.597, 41.719, 40.037], radius: 3.7}
      - {center: [36.854, 40.951, 41.418], radius: 3.7}
      - {center: [32.11, 40.183, 42.799], radius: 3.7}
      - {center: [27.366, 39.414, 44.18], radius: 3.7}
      - {center: [45.316, 40.656, 34.118], radius: 3.7}
      - {center: [40.573, 39.888, 35.499], radius: 3.7}
      - {center: [35.829, 39.12, 36.88], radius: 3.7}
      - {center: [31.085, 38.352, 38.261], radius: 3.7}
      - {center: [26.342, 37.583, 39.642], radius: 3.7}
      - {center: [49.035, 39.593, 28.198], radius: 3.7}
      - {center: [44.291, 38.825, 29.579], radius: 3.7}
      - {center: [30.06, 36.52, 33.723], radius: 3.7}
      - {center: [25.317, 35.752, 35.104], radius: 3.7}
      - {center: [48.01, 37.762, 23.66], radius: 3.7}
      - {center: [43.267, 36.994, 25.041], radius: 3.7}
      - {center: [24.292, 33.921, 30.565], radius: 3.7}
      - {center: [46.986, 35.931, 19.122], radius: 3.7}
      - {center: [42.242, 35.163, 20.503], radius: 3.7}
      - {center: [28.011, 32.858, 24.646], radius: 3.7}
      - {center: [23.267, 32.09, 26.027], radius: 3.7}
      - {center: [45.961, 34.1, 14.583], radius: 3.7}
      - {center: [41.217, 33.332, 15.964], radius: 3.7}
      - {center: [36.474, 32.564, 17.345], radius: 3.7}
      - {center: [31.73, 31.795, 18.726], radius: 3.7}
      - {center: [26.986, 31.027, 20.107], radius: 3.7}
      - {center: [22.243, 30.259, 21.489], radius: 3.7}
      - {center: [49.68, 33.037, 8.664], radius: 3.7}
      - {center: [44.936, 32.269, 10.045], radius: 3.7}
      - {center: [40.193, 31.501, 11.426], radius: 3.7}
      - {center: [35.449, 30.732, 12.807], radius: 3.7}
      - {center: [30.705, 29.964, 14.188], radius: 3.7}
      - {center: [25.962, 29.196, 15.569], radius: 3.7}
      - {center: [21.218, 28.428, 16.95], radius: 3.7}
    oracle: {waypoints: [[44.379, 13.891, 34.112], [43.25, 24.25, 30.75], [36.25, 36.75, 23.75], [36.378, 44.407, 23.605]], planned_length: 34.5539, driven_length: 33.6698, optimal_time: 11.2233, step_limit: 68, oracle_steps: 37, min_clearance: 2.4933, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5471, average_visibility: 6.6584, dispersion: 2.381, characteristic_dimension: 8.6015, tortuosity: 1.0392, trap_depth: 0.0, score: 0.2808}
  - name: offset_walls3d-easy-016
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 63
    start: {position: [30.962, 41.278, 12.484], heading: -1.636, pitch: 0.0}
    target: {center: [25.796, 9.043, 12.876], radius: 2.0}
    obstacles:
      - {center: [45.184, 27.834, 4.646], radius: 3.7}
      - {center: [40.287, 28.61, 3.997], radius: 3.7}
      - {center: [35.391, 29.387, 3.349], radius: 3.7}
      - {center: [30.494, 30.164, 2.7], radius: 3.7}
      - {center: [25.598, 30.94, 2.052], radius: 3.7}
      - {center: [20.701, 31.717, 1.404], radius: 3.7}
      - {center: [15.805, 32.494, 0.755], radius: 3.7}
      - {center: [44.553, 27.995, 9.603], radius: 3.7}
      - {center: [39.657, 28.772, 8.955], radius: 3.7}
      - {center: [34.76, 29.548, 8.306], radius: 3.7}
      - {center: [20.07, 31.879, 6.361], radius: 3.7}
      - {center: [15.174, 32.655, 5.713], radius: 3.7}
      - {center: [43.922, 28.157, 14.56], radius: 3.7}
      - {center: [39.026, 28.933, 13.912], radius: 3.7}
      - {center: [19.439, 32.04, 11.318], radius: 3.7}
      - {center: [14.543, 32.817, 10.67], radius: 3.7}
      - {center: [43.291, 28.318, 19.518], radius: 3.7}
      - {center: [38.395, 29.095, 18.869], radius: 3.7}
      - {center: [33.498, 29.871, 18.221], radius: 3.7}
      - {center: [18.809, 32.202, 16.276], radius: 3.7}
      - {center: [13.912, 32.978, 15.627], radius: 3.7}
      - {center: [42.66, 28.479, 24.475], radius: 3.7}
      - {center: [37.764, 29.256, 23.827], radius: 3.7}
      - {center: [32.867, 30.033, 23.178], radius: 3.7}
      - {center: [27.971, 30.81, 22.53], radius: 3.7}
      - {center: [23.074, 31.586, 21.882], radius: 3.7}
      - {center: [18.178, 32.363, 21.233], radius: 3.7}
      - {center: [13.281, 33.14, 20.585], radius: 3.7}
      - {center: [42.03, 28.641, 29.433], radius: 3.7}
      - {center: [37.133, 29.418, 28.784], radius: 3.7}
      - {center: [32.236, 30.194, 28.136], radius: 3.7}
      - {center: [27.34, 30.971, 27.487], radius: 3.7}
      - {center: [22.443, 31.748, 26.839], radius: 3.7}
      - {center: [17.547, 32.524, 26.191], radius: 3.7}
      - {center: [12.65, 33.301, 25.542], radius: 3.7}
      - {center: [42.969, 14.011, 4.814], radius: 3.7}
      - {center: [38.072, 14.788, 4.166], radius: 3.7}
      - {center: [33.176, 15.564, 3.517], radius: 3.7}
      - {center: [28.279, 16.341, 2.869], radius: 3.7}
      - {center: [23.383, 17.118, 2.22], radius: 3.7}
      - {center: [18.486, 17.895, 1.572], radius: 3.7}
      - {center: [13.59, 18.671, 0.923], radius: 3.7}
      - {center: [42.338, 14.172, 9.771], radius: 3.7}
      - {center: [37.442, 14.949, 9.123], radius: 3.7}
      - {center: [22.752, 17.279, 7.178], radius: 3.7}
      - {center: [17.855, 18.056, 6.529], radius: 3.7}
      - {center: [12.959, 18.833, 5.881], radius: 3.7}
      - {center: [41.707, 14.334, 14.729], radius: 3.7}
      - {center: [36.811, 15.111, 14.08], radius: 3.7}
      - {center: [17.225, 18.217, 11.487], radius: 3.7}
      - {center: [12.328, 18.994, 10.838], radius: 3.7}
      - {center: [41.076, 14.495, 19.686], radius: 3.7}
      - {center: [36.18, 15.272, 19.038], radius: 3.7}
      - {center: [21.49, 17.602, 17.093], radius: 3.7}
      - {center: [16.594, 18.379, 16.444], radius: 3.7}
      - {center: [11.697, 19.156, 15.796], radius: 3.7}
      - {center: [40.446, 14.657, 24.644], radius: 3.7}
      - {center: [35.549, 15.433, 23.995], radius: 3.7}
      - {center: [30.652, 16.21, 23.347], radius: 3.7}
      - {center: [25.756, 16.987, 22.698], radius: 3.7}
      - {center: [20.859, 17.764, 22.05], radius: 3.7}
      - {center: [15.963, 18.54, 21.402], radius: 3.7}
      - {center: [11.066, 19.317, 20.753], radius: 3.7}
      - {center: [39.815, 14.818, 29.601], radius: 3.7}
      - {center: [34.918, 15.595, 28.953], radius: 3.7}
      - {center: [30.022, 16.372, 28.304], radius: 3.7}
      - {center: [25.125, 17.148, 27.656], radius: 3.7}
      - {center: [20.228, 17.925, 27.007], radius: 3.7}
      - {center: [15.332, 18.702, 26.359], radius: 3.7}
      - {center: [10.435, 19.479, 25.711], radius: 3.7}
    oracle: {waypoints: [[30.962, 41.278, 12.484], [25.796, 9.043, 12.876]], planned_length: 32.6487, driven_length: 31.4968, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 3.3243, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3704, average_visibility: 6.8805, dispersion: 1.697, characteristic_dimension: 10.4396, tortuosity: 1.0, trap_depth: 0.0, score: 0.2021}
  - name: offset_walls3d-easy-017
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [36.742, 32.391, 28.661], heading: -1.847, pitch: 0.0}
    target: {center: [18.678, 7.339, 18.26], radius: 2.0}
    obstacles:
      - {center: [45.247, 11.223, 33.893], radius: 3.7}
      - {center: [44.712, 13.454, 29.45], radius: 3.7}
      - {center: [44.177, 15.684, 25.007], radius: 3.7}
      - {center: [43.643, 17.914, 20.564], radius: 3.7}
      - {center: [43.108, 20.144, 16.121], radius: 3.7}
      - {center: [42.574, 22.374, 11.678], radius: 3.7}
      - {center: [42.039, 24.604, 7.235], radius: 3.7}
      - {center: [41.119, 13.516, 35.54], radius: 3.7}
      - {center: [40.585, 15.746, 31.097], radius: 3.7}
      - {center: [40.05, 17.976, 26.654], radius: 3.7}
      - {center: [39.516, 20.206, 22.211], radius: 3.7}
      - {center: [38.981, 22.436, 17.768], radius: 3.7}
      - {center: [38.446, 24.666, 13.325], radius: 3.7}
      - {center: [37.912, 26.896, 8.882], radius: 3.7}
      - {center: [36.992, 15.808, 37.188], radius: 3.7}
      - {center: [36.458, 18.038, 32.744], radius: 3.7}
      - {center: [34.854, 24.728, 19.415], radius: 3.7}
      - {center: [34.319, 26.958, 14.972], radius: 3.7}
      - {center: [33.785, 29.188, 10.529], radius: 3.7}
      - {center: [32.865, 18.1, 38.835], radius: 3.7}
      - {center: [30.727, 27.02, 21.062], radius: 3.7}
      - {center: [30.192, 29.25, 16.619], radius: 3.7}
      - {center: [29.658, 31.481, 12.176], radius: 3.7}
      - {center: [28.738, 20.392, 40.482], radius: 3.7}
      - {center: [28.203, 22.622, 36.039], radius: 3.7}
      - {center: [26.6, 29.312, 22.709], radius: 3.7}
      - {center: [26.065, 31.542, 18.266], radius: 3.7}
      - {center: [25.53, 33.773, 13.823], radius: 3.7}
      - {center: [24.611, 22.684, 42.129], radius: 3.7}
      - {center: [24.076, 24.914, 37.686], radius: 3.7}
      - {center: [23.542, 27.144, 33.243], radius: 3.7}
      - {center: [23.007, 29.374, 28.8], radius: 3.7}
      - {center: [22.472, 31.604, 24.356], radius: 3.7}
      - {center: [21.938, 33.835, 19.913], radius: 3.7}
      - {center: [21.403, 36.065, 15.47], radius: 3.7}
      - {center: [20.484, 24.976, 43.776], radius: 3.7}
      - {center: [19.949, 27.206, 39.333], radius: 3.7}
      - {center: [19.414, 29.436, 34.89], radius: 3.7}
      - {center: [18.88, 31.666, 30.447], radius: 3.7}
      - {center: [18.345, 33.897, 26.004], radius: 3.7}
      - {center: [17.811, 36.127, 21.56], radius: 3.7}
      - {center: [17.276, 38.357, 17.117], radius: 3.7}
      - {center: [37.487, 0.462, 29.425], radius: 3.7}
      - {center: [36.952, 2.692, 24.982], radius: 3.7}
      - {center: [36.417, 4.922, 20.539], radius: 3.7}
      - {center: [35.883, 7.152, 16.096], radius: 3.7}
      - {center: [35.348, 9.382, 11.653], radius: 3.7}
      - {center: [34.814, 11.612, 7.21], radius: 3.7}
      - {center: [34.279, 13.842, 2.767], radius: 3.7}
      - {center: [33.359, 2.754, 31.072], radius: 3.7}
      - {center: [32.825, 4.984, 26.629], radius: 3.7}
      - {center: [32.29, 7.214, 22.186], radius: 3.7}
      - {center: [31.756, 9.444, 17.743], radius: 3.7}
      - {center: [31.221, 11.674, 13.3], radius: 3.7}
      - {center: [30.686, 13.904, 8.857], radius: 3.7}
      - {center: [30.152, 16.134, 4.414], radius: 3.7}
      - {center: [29.232, 5.046, 32.719], radius: 3.7}
      - {center: [28.698, 7.276, 28.276], radius: 3.7}
      - {center: [28.163, 9.506, 23.833], radius: 3.7}
      - {center: [26.559, 16.196, 10.504], radius: 3.7}
      - {center: [26.025, 18.426, 6.061], radius: 3.7}
      - {center: [25.105, 7.338, 34.366], radius: 3.7}
      - {center: [24.57, 9.568, 29.923], radius: 3.7}
      - {center: [24.036, 11.798, 25.48], radius: 3.7}
      - {center: [21.898, 20.719, 7.708], radius: 3.7}
      - {center: [20.978, 9.63, 36.014], radius: 3.7}
      - {center: [20.443, 11.86, 31.57], radius: 3.7}
      - {center: [19.909, 14.09, 27.127], radius: 3.7}
      - {center: [18.305, 20.781, 13.798], radius: 3.7}
      - {center: [17.77, 23.011, 9.355], radius: 3.7}
      - {center: [16.851, 11.922, 37.661], radius: 3.7}
      - {center: [16.316, 14.152, 33.218], radius: 3.7}
      - {center: [15.782, 16.382, 28.774], radius: 3.7}
      - {center: [15.247, 18.612, 24.331], radius: 3.7}
      - {center: [14.712, 20.843, 19.888], radius: 3.7}
      - {center: [14.178, 23.073, 15.445], radius: 3.7}
      - {center: [13.643, 25.303, 11.002], radius: 3.7}
      - {center: [12.724, 14.214, 39.308], radius: 3.7}
      - {center: [12.189, 16.444, 34.865], radius: 3.7}
      - {center: [11.654, 18.674, 30.422], radius: 3.7}
      - {center: [11.12, 20.905, 25.979], radius: 3.7}
      - {center: [10.585, 23.135, 21.535], radius: 3.7}
      - {center: [10.051, 25.365, 17.092], radius: 3.7}
      - {center: [9.516, 27.595, 12.649], radius: 3.7}
    oracle: {waypoints: [[36.742, 32.391, 28.661], [32.75, 23.75, 26.25], [21.75, 12.75, 18.25], [18.678, 7.339, 18.26]], planned_length: 33.5342, driven_length: 32.0158, optimal_time: 10.6719, step_limit: 65, oracle_steps: 35, min_clearance: 2.7775, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5592, average_visibility: 6.7331, dispersion: 1.8922, characteristic_dimension: 9.6068, tortuosity: 1.029, trap_depth: 0.0, score: 0.2516}
  - name: offset_walls3d-easy-018
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 64
    start: {position: [7.448, 28.281, 39.096], heading: 0.706, pitch: 0.0}
    target: {center: [35.703, 41.173, 44.694], radius: 2.0}
    obstacles:
      - {center: [20.694, 33.688, 20.126], radius: 3.7}
      - {center: [21.535, 30.293, 23.699], radius: 3.7}
      - {center: [22.376, 26.898, 27.272], radius: 3.7}
      - {center: [23.217, 23.504, 30.845], radius: 3.7}
      - {center: [24.058, 20.109, 34.418], radius: 3.7}
      - {center: [24.899, 16.714, 37.992], radius: 3.7}
      - {center: [25.74, 13.319, 41.565], radius: 3.7}
      - {center: [18.632, 36.738, 23.509], radius: 3.7}
      - {center: [19.473, 33.343, 27.082], radius: 3.7}
      - {center: [20.314, 29.948, 30.655], radius: 3.7}
      - {center: [21.155, 26.554, 34.228], radius: 3.7}
      - {center: [21.996, 23.159, 37.802], radius: 3.7}
      - {center: [22.837, 19.764, 41.375], radius: 3.7}
      - {center: [23.679, 16.369, 44.948], radius: 3.7}
      - {center: [16.57, 39.788, 26.892], radius: 3.7}
      - {center: [17.411, 36.393, 30.465], radius: 3.7}
      - {center: [18.252, 32.999, 34.038], radius: 3.7}
      - {center: [20.776, 22.814, 44.758], radius: 3.7}
      - {center: [21.617, 19.419, 48.331], radius: 3.7}
      - {center: [14.508, 42.838, 30.275], radius: 3.7}
      - {center: [15.349, 39.443, 33.848], radius: 3.7}
      - {center: [16.191, 36.049, 37.422], radius: 3.7}
      - {center: [12.447, 45.888, 33.658], radius: 3.7}
      - {center: [13.288, 42.494, 37.232], radius: 3.7}
      - {center: [14.129, 39.099, 40.805], radius: 3.7}
      - {center: [10.385, 48.938, 37.042], radius: 3.7}
      - {center: [11.226, 45.544, 40.615], radius: 3.7}
      - {center: [12.067, 42.149, 44.188], radius: 3.7}
      - {center: [12.908, 38.754, 47.761], radius: 3.7}
      - {center: [9.164, 48.594, 43.998], radius: 3.7}
      - {center: [10.005, 45.199, 47.571], radius: 3.7}
      - {center: [33.229, 39.407, 22.609], radius: 3.7}
      - {center: [34.07, 36.012, 26.182], radius: 3.7}
      - {center: [34.911, 32.617, 29.755], radius: 3.7}
      - {center: [35.752, 29.223, 33.328], radius: 3.7}
      - {center: [36.593, 25.828, 36.902], radius: 3.7}
      - {center: [37.434, 22.433, 40.475], radius: 3.7}
      - {center: [38.275, 19.038, 44.048], radius: 3.7}
      - {center: [31.167, 42.457, 25.992], radius: 3.7}
      - {center: [32.008, 39.062, 29.565], radius: 3.7}
      - {center: [32.849, 35.668, 33.138], radius: 3.7}
      - {center: [33.69, 32.273, 36.711], radius: 3.7}
      - {center: [34.531, 28.878, 40.285], radius: 3.7}
      - {center: [35.372, 25.483, 43.858], radius: 3.7}
      - {center: [36.213, 22.088, 47.431], radius: 3.7}
      - {center: [29.105, 45.507, 29.375], radius: 3.7}
      - {center: [29.946, 42.113, 32.948], radius: 3.7}
      - {center: [32.469, 31.928, 43.668], radius: 3.7}
      - {center: [33.311, 28.533, 47.241], radius: 3.7}
      - {center: [27.043, 48.557, 32.758], radius: 3.7}
      - {center: [30.408, 34.978, 47.051], radius: 3.7}
      - {center: [25.823, 48.213, 39.715], radius: 3.7}
      - {center: [24.602, 47.868, 46.671], radius: 3.7}
    oracle: {waypoints: [[7.448, 28.281, 39.096], [16.75, 34.75, 44.75], [29.75, 41.25, 44.75], [35.703, 41.173, 44.694]], planned_length: 33.1509, driven_length: 31.7911, optimal_time: 10.597, step_limit: 64, oracle_steps: 37, min_clearance: 2.4112, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.561, average_visibility: 6.5723, dispersion: 2.6567, characteristic_dimension: 8.0864, tortuosity: 1.0505, trap_depth: 0.0, score: 0.2977}
  - name: offset_walls3d-easy-019
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [24.14, 39.943, 30.854], heading: -1.413, pitch: 0.0}
    target: {center: [28.858, 7.269, 38.165], radius: 2.0}
    obstacles:
      - {center: [20.662, 34.54, 49.881], radius: 3.7}
      - {center: [25.361, 34.841, 48.198], radius: 3.7}
      - {center: [30.059, 35.143, 46.514], radius: 3.7}
      - {center: [34.758, 35.445, 44.831], radius: 3.7}
      - {center: [39.456, 35.747, 43.148], radius: 3.7}
      - {center: [44.154, 36.048, 41.465], radius: 3.7}
      - {center: [14.402, 32.987, 46.982], radius: 3.7}
      - {center: [19.101, 33.289, 45.299], radius: 3.7}
      - {center: [23.799, 33.59, 43.615], radius: 3.7}
      - {center: [28.498, 33.892, 41.932], radius: 3.7}
      - {center: [33.196, 34.194, 40.249], radius: 3.7}
      - {center: [37.895, 34.496, 38.566], radius: 3.7}
      - {center: [42.593, 34.797, 36.882], radius: 3.7}
      - {center: [12.841, 31.736, 42.4], radius: 3.7}
      - {center: [17.539, 32.038, 40.716], radius: 3.7}
      - {center: [22.238, 32.34, 39.033], radius: 3.7}
      - {center: [26.936, 32.641, 37.35], radius: 3.7}
      - {center: [31.635, 32.943, 35.667], radius: 3.7}
      - {center: [36.333, 33.245, 33.983], radius: 3.7}
      - {center: [41.032, 33.547, 32.3], radius: 3.7}
      - {center: [11.28, 30.485, 37.817], radius: 3.7}
      - {center: [15.978, 30.787, 36.134], radius: 3.7}
      - {center: [34.772, 31.994, 29.401], radius: 3.7}
      - {center: [39.47, 32.296, 27.718], radius: 3.7}
      - {center: [9.718, 29.234, 33.235], radius: 3.7}
      - {center: [14.417, 29.536, 31.552], radius: 3.7}
      - {center: [33.211, 30.743, 24.819], radius: 3.7}
      - {center: [37.909, 31.045, 23.135], radius: 3.7}
      - {center: [8.157, 27.983, 28.653], radius: 3.7}
      - {center: [12.855, 28.285, 26.97], radius: 3.7}
      - {center: [17.554, 28.587, 25.286], radius: 3.7}
      - {center: [26.951, 29.19, 21.92], radius: 3.7}
      - {center: [31.649, 29.492, 20.236], radius: 3.7}
      - {center: [36.348, 29.794, 18.553], radius: 3.7}
      - {center: [6.596, 26.733, 24.071], radius: 3.7}
      - {center: [11.294, 27.034, 22.387], radius: 3.7}
      - {center: [15.993, 27.336, 20.704], radius: 3.7}
      - {center: [20.691, 27.638, 19.021], radius: 3.7}
      - {center: [25.389, 27.94, 17.337], radius: 3.7}
      - {center: [30.088, 28.241, 15.654], radius: 3.7}
      - {center: [34.786, 28.543, 13.971], radius: 3.7}
      - {center: [32.013, 21.615, 49.542], radius: 3.7}
      - {center: [36.711, 21.916, 47.859], radius: 3.7}
      - {center: [41.409, 22.218, 46.175], radius: 3.7}
      - {center: [46.108, 22.52, 44.492], radius: 3.7}
      - {center: [21.054, 19.76, 48.326], radius: 3.7}
      - {center: [25.753, 20.062, 46.643], radius: 3.7}
      - {center: [35.15, 20.665, 43.276], radius: 3.7}
      - {center: [39.848, 20.967, 41.593], radius: 3.7}
      - {center: [44.547, 21.269, 39.91], radius: 3.7}
      - {center: [14.794, 18.208, 45.427], radius: 3.7}
      - {center: [19.493, 18.509, 43.744], radius: 3.7}
      - {center: [38.287, 19.716, 37.011], radius: 3.7}
      - {center: [42.985, 20.018, 35.327], radius: 3.7}
      - {center: [13.233, 16.957, 40.845], radius: 3.7}
      - {center: [17.932, 17.258, 39.162], radius: 3.7}
      - {center: [36.725, 18.465, 32.428], radius: 3.7}
      - {center: [41.424, 18.767, 30.745], radius: 3.7}
      - {center: [11.672, 15.706, 36.263], radius: 3.7}
      - {center: [16.37, 16.008, 34.579], radius: 3.7}
      - {center: [21.069, 16.309, 32.896], radius: 3.7}
      - {center: [25.767, 16.611, 31.213], radius: 3.7}
      - {center: [30.466, 16.913, 29.529], radius: 3.7}
      - {center: [35.164, 17.215, 27.846], radius: 3.7}
      - {center: [39.862, 17.516, 26.163], radius: 3.7}
      - {center: [10.11, 14.455, 31.68], radius: 3.7}
      - {center: [14.809, 14.757, 29.997], radius: 3.7}
      - {center: [19.507, 15.059, 28.314], radius: 3.7}
      - {center: [24.206, 15.36, 26.63], radius: 3.7}
      - {center: [28.904, 15.662, 24.947], radius: 3.7}
      - {center: [33.603, 15.964, 23.264], radius: 3.7}
      - {center: [38.301, 16.265, 21.58], radius: 3.7}
      - {center: [8.549, 13.204, 27.098], radius: 3.7}
      - {center: [13.248, 13.506, 25.415], radius: 3.7}
      - {center: [17.946, 13.808, 23.731], radius: 3.7}
      - {center: [22.644, 14.109, 22.048], radius: 3.7}
      - {center: [27.343, 14.411, 20.365], radius: 3.7}
      - {center: [32.041, 14.713, 18.681], radius: 3.7}
      - {center: [36.74, 15.015, 16.998], radius: 3.7}
    oracle: {waypoints: [[24.14, 39.943, 30.854], [24.75, 30.25, 31.75], [28.75, 15.25, 38.25], [28.858, 7.269, 38.165]], planned_length: 34.5656, driven_length: 33.983, optimal_time: 11.3277, step_limit: 68, oracle_steps: 36, min_clearance: 2.6646, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5246, average_visibility: 6.7566, dispersion: 1.7524, characteristic_dimension: 9.551, tortuosity: 1.0223, trap_depth: 0.0, score: 0.249}
  - name: offset_walls3d-easy-020
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 72
    start: {position: [7.219, 16.229, 33.698], heading: -0.359, pitch: 0.0}
    target: {center: [41.452, 21.479, 25.727], radius: 2.0}
    obstacles:
      - {center: [21.365, 14.704, 48.649], radius: 3.7}
      - {center: [20.247, 19.223, 46.823], radius: 3.7}
      - {center: [19.129, 23.742, 44.997], radius: 3.7}
      - {center: [18.011, 28.26, 43.172], radius: 3.7}
      - {center: [16.893, 32.779, 41.346], radius: 3.7}
      - {center: [15.775, 37.297, 39.52], radius: 3.7}
      - {center: [21.739, 8.177, 45.957], radius: 3.7}
      - {center: [20.621, 12.695, 44.131], radius: 3.7}
      - {center: [19.504, 17.214, 42.305], radius: 3.7}
      - {center: [18.386, 21.732, 40.48], radius: 3.7}
      - {center: [17.268, 26.251, 38.654], radius: 3.7}
      - {center: [16.15, 30.769, 36.828], radius: 3.7}
      - {center: [15.032, 35.288, 35.003], radius: 3.7}
      - {center: [20.996, 6.167, 41.439], radius: 3.7}
      - {center: [19.878, 10.686, 39.613], radius: 3.7}
      - {center: [18.76, 15.204, 37.788], radius: 3.7}
      - {center: [17.642, 19.723, 35.962], radius: 3.7}
      - {center: [16.524, 24.241, 34.136], radius: 3.7}
      - {center: [15.406, 28.76, 32.311], radius: 3.7}
      - {center: [14.288, 33.278, 30.485], radius: 3.7}
      - {center: [20.252, 4.158, 36.921], radius: 3.7}
      - {center: [19.134, 8.676, 35.096], radius: 3.7}
      - {center: [14.662, 26.751, 27.793], radius: 3.7}
      - {center: [13.544, 31.269, 25.967], radius: 3.7}
      - {center: [19.508, 2.149, 32.404], radius: 3.7}
      - {center: [18.39, 6.667, 30.578], radius: 3.7}
      - {center: [13.918, 24.741, 23.275], radius: 3.7}
      - {center: [12.801, 29.26, 21.45], radius: 3.7}
      - {center: [18.764, 0.139, 27.886], radius: 3.7}
      - {center: [17.647, 4.658, 26.06], radius: 3.7}
      - {center: [16.529, 9.176, 24.235], radius: 3.7}
      - {center: [14.293, 18.213, 20.583], radius: 3.7}
      - {center: [13.175, 22.732, 18.758], radius: 3.7}
      - {center: [12.057, 27.25, 16.932], radius: 3.7}
      - {center: [16.903, 2.648, 21.543], radius: 3.7}
      - {center: [15.785, 7.167, 19.717], radius: 3.7}
      - {center: [14.667, 11.686, 17.891], radius: 3.7}
      - {center: [13.549, 16.204, 16.066], radius: 3.7}
      - {center: [12.431, 20.723, 14.24], radius: 3.7}
      - {center: [11.313, 25.241, 12.414], radius: 3.7}
      - {center: [35.969, 12.254, 47.335], radius: 3.7}
      - {center: [34.851, 16.772, 45.509], radius: 3.7}
      - {center: [33.733, 21.291, 43.683], radius: 3.7}
      - {center: [32.615, 25.809, 41.858], radius: 3.7}
      - {center: [31.497, 30.328, 40.032], radius: 3.7}
      - {center: [30.379, 34.847, 38.206], radius: 3.7}
      - {center: [29.261, 39.365, 36.381], radius: 3.7}
      - {center: [35.225, 10.245, 42.817], radius: 3.7}
      - {center: [34.107, 14.763, 40.991], radius: 3.7}
      - {center: [32.989, 19.282, 39.166], radius: 3.7}
      - {center: [30.753, 28.319, 35.514], radius: 3.7}
      - {center: [29.635, 32.837, 33.689], radius: 3.7}
      - {center: [28.517, 37.356, 31.863], radius: 3.7}
      - {center: [34.481, 8.235, 38.299], radius: 3.7}
      - {center: [33.363, 12.754, 36.473], radius: 3.7}
      - {center: [28.892, 30.828, 29.171], radius: 3.7}
      - {center: [27.774, 35.346, 27.345], radius: 3.7}
      - {center: [33.738, 6.226, 33.781], radius: 3.7}
      - {center: [32.62, 10.744, 31.956], radius: 3.7}
      - {center: [28.148, 28.819, 24.653], radius: 3.7}
      - {center: [27.03, 33.337, 22.827], radius: 3.7}
      - {center: [32.994, 4.217, 29.264], radius: 3.7}
      - {center: [31.876, 8.735, 27.438], radius: 3.7}
      - {center: [30.758, 13.254, 25.612], radius: 3.7}
      - {center: [29.64, 17.772, 23.787], radius: 3.7}
      - {center: [28.522, 22.291, 21.961], radius: 3.7}
      - {center: [27.404, 26.809, 20.135], radius: 3.7}
      - {center: [26.286, 31.328, 18.31], radius: 3.7}
      - {center: [32.25, 2.207, 24.746], radius: 3.7}
      - {center: [31.132, 6.726, 22.92], radius: 3.7}
      - {center: [30.014, 11.244, 21.095], radius: 3.7}
      - {center: [28.896, 15.763, 19.269], radius: 3.7}
      - {center: [27.778, 20.281, 17.443], radius: 3.7}
      - {center: [26.66, 24.8, 15.618], radius: 3.7}
      - {center: [25.542, 29.318, 13.792], radius: 3.7}
      - {center: [31.506, 0.198, 20.228], radius: 3.7}
      - {center: [30.389, 4.716, 18.403], radius: 3.7}
      - {center: [29.271, 9.235, 16.577], radius: 3.7}
      - {center: [28.153, 13.753, 14.751], radius: 3.7}
      - {center: [27.035, 18.272, 12.926], radius: 3.7}
      - {center: [25.917, 22.791, 11.1], radius: 3.7}
      - {center: [24.799, 27.309, 9.274], radius: 3.7}
    oracle: {waypoints: [[7.219, 16.229, 33.698], [16.25, 19.75, 29.75], [30.75, 19.75, 29.75], [41.452, 21.479, 25.727]], planned_length: 36.5294, driven_length: 35.5124, optimal_time: 11.8375, step_limit: 72, oracle_steps: 40, min_clearance: 2.4326, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5124, average_visibility: 6.6796, dispersion: 1.8333, characteristic_dimension: 9.0005, tortuosity: 1.0279, trap_depth: 0.0, score: 0.2621}
  - name: offset_walls3d-easy-021
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 63
    start: {position: [7.694, 43.176, 10.079], heading: -0.948, pitch: 0.0}
    target: {center: [29.741, 19.892, 5.263], radius: 2.0}
    obstacles:
      - {center: [6.567, 33.616, 0.67], radius: 3.7}
      - {center: [3.188, 30.155, 1.934], radius: 3.7}
      - {center: [21.507, 47.82, 0.392], radius: 3.7}
      - {center: [18.127, 44.358, 1.657], radius: 3.7}
      - {center: [14.748, 40.897, 2.921], radius: 3.7}
      - {center: [4.61, 30.513, 6.715], radius: 3.7}
      - {center: [1.231, 27.051, 7.979], radius: 3.7}
      - {center: [22.929, 48.177, 5.173], radius: 3.7}
      - {center: [19.549, 44.716, 6.437], radius: 3.7}
      - {center: [6.032, 30.87, 11.495], radius: 3.7}
      - {center: [2.653, 27.409, 12.759], radius: 3.7}
      - {center: [24.351, 48.535, 9.953], radius: 3.7}
      - {center: [20.971, 45.074, 11.217], radius: 3.7}
      - {center: [17.592, 41.612, 12.482], radius: 3.7}
      - {center: [7.454, 31.228, 16.275], radius: 3.7}
      - {center: [4.075, 27.767, 17.539], radius: 3.7}
      - {center: [25.773, 48.893, 14.733], radius: 3.7}
      - {center: [22.393, 45.432, 15.997], radius: 3.7}
      - {center: [19.014, 41.97, 17.262], radius: 3.7}
      - {center: [15.635, 38.509, 18.526], radius: 3.7}
      - {center: [12.255, 35.047, 19.791], radius: 3.7}
      - {center: [8.876, 31.586, 21.055], radius: 3.7}
      - {center: [5.497, 28.125, 22.319], radius: 3.7}
      - {center: [27.195, 49.251, 19.513], radius: 3.7}
      - {center: [23.815, 45.789, 20.777], radius: 3.7}
      - {center: [20.436, 42.328, 22.042], radius: 3.7}
      - {center: [17.057, 38.867, 23.306], radius: 3.7}
      - {center: [13.677, 35.405, 24.571], radius: 3.7}
      - {center: [10.298, 31.944, 25.835], radius: 3.7}
      - {center: [6.919, 28.483, 27.1], radius: 3.7}
      - {center: [9.328, 16.64, 1.12], radius: 3.7}
      - {center: [17.508, 23.921, 3.371], radius: 3.7}
      - {center: [14.129, 20.46, 4.635], radius: 3.7}
      - {center: [10.75, 16.998, 5.9], radius: 3.7}
      - {center: [32.448, 38.124, 3.093], radius: 3.7}
      - {center: [29.068, 34.663, 4.358], radius: 3.7}
      - {center: [15.551, 20.817, 9.415], radius: 3.7}
      - {center: [12.172, 17.356, 10.68], radius: 3.7}
      - {center: [33.87, 38.482, 7.873], radius: 3.7}
      - {center: [30.49, 35.021, 9.138], radius: 3.7}
      - {center: [20.352, 24.637, 12.931], radius: 3.7}
      - {center: [16.973, 21.175, 14.196], radius: 3.7}
      - {center: [13.594, 17.714, 15.46], radius: 3.7}
      - {center: [35.292, 38.84, 12.654], radius: 3.7}
      - {center: [31.913, 35.379, 13.918], radius: 3.7}
      - {center: [28.533, 31.917, 15.182], radius: 3.7}
      - {center: [25.154, 28.456, 16.447], radius: 3.7}
      - {center: [21.775, 24.994, 17.711], radius: 3.7}
      - {center: [18.395, 21.533, 18.976], radius: 3.7}
      - {center: [15.016, 18.072, 20.24], radius: 3.7}
      - {center: [36.714, 39.198, 17.434], radius: 3.7}
      - {center: [33.335, 35.736, 18.698], radius: 3.7}
      - {center: [29.955, 32.275, 19.963], radius: 3.7}
      - {center: [26.576, 28.814, 21.227], radius: 3.7}
      - {center: [23.197, 25.352, 22.491], radius: 3.7}
      - {center: [19.817, 21.891, 23.756], radius: 3.7}
      - {center: [16.438, 18.429, 25.02], radius: 3.7}
    oracle: {waypoints: [[7.694, 43.176, 10.079], [29.741, 19.892, 5.263]], planned_length: 32.4254, driven_length: 31.4114, optimal_time: 10.4705, step_limit: 63, oracle_steps: 32, min_clearance: 3.1632, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.371, average_visibility: 6.7999, dispersion: 2.1476, characteristic_dimension: 10.6414, tortuosity: 1.0, trap_depth: 0.0, score: 0.2104}
  - name: offset_walls3d-easy-022
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 69
    start: {position: [39.936, 36.57, 17.956], heading: -1.702, pitch: 0.0}
    target: {center: [22.846, 5.5, 14.936], radius: 2.0}
    obstacles:
      - {center: [15.906, 35.891, 21.449], radius: 3.7}
      - {center: [19.482, 33.663, 24.141], radius: 3.7}
      - {center: [23.057, 31.434, 26.834], radius: 3.7}
      - {center: [26.633, 29.206, 29.526], radius: 3.7}
      - {center: [30.208, 26.978, 32.219], radius: 3.7}
      - {center: [33.784, 24.749, 34.912], radius: 3.7}
      - {center: [37.359, 22.521, 37.604], radius: 3.7}
      - {center: [18.446, 34.902, 17.257], radius: 3.7}
      - {center: [22.021, 32.673, 19.95], radius: 3.7}
      - {center: [25.597, 30.445, 22.642], radius: 3.7}
      - {center: [29.172, 28.216, 25.335], radius: 3.7}
      - {center: [32.748, 25.988, 28.027], radius: 3.7}
      - {center: [36.323, 23.76, 30.72], radius: 3.7}
      - {center: [39.899, 21.531, 33.412], radius: 3.7}
      - {center: [20.986, 33.912, 13.065], radius: 3.7}
      - {center: [24.561, 31.684, 15.758], radius: 3.7}
      - {center: [28.137, 29.455, 18.451], radius: 3.7}
      - {center: [35.288, 24.998, 23.836], radius: 3.7}
      - {center: [38.863, 22.77, 26.528], radius: 3.7}
      - {center: [42.439, 20.541, 29.221], radius: 3.7}
      - {center: [23.525, 32.922, 8.874], radius: 3.7}
      - {center: [27.101, 30.694, 11.566], radius: 3.7}
      - {center: [41.403, 21.78, 22.337], radius: 3.7}
      - {center: [44.979, 19.552, 25.029], radius: 3.7}
      - {center: [26.065, 31.933, 4.682], radius: 3.7}
      - {center: [29.641, 29.704, 7.375], radius: 3.7}
      - {center: [43.943, 20.791, 18.145], radius: 3.7}
      - {center: [47.518, 18.562, 20.837], radius: 3.7}
      - {center: [28.605, 30.943, 0.49], radius: 3.7}
      - {center: [32.181, 28.715, 3.183], radius: 3.7}
      - {center: [35.756, 26.486, 5.876], radius: 3.7}
      - {center: [39.332, 24.258, 8.568], radius: 3.7}
      - {center: [42.907, 22.029, 11.261], radius: 3.7}
      - {center: [46.483, 19.801, 13.953], radius: 3.7}
      - {center: [38.296, 25.497, 1.684], radius: 3.7}
      - {center: [41.871, 23.268, 4.376], radius: 3.7}
      - {center: [45.447, 21.04, 7.069], radius: 3.7}
      - {center: [49.022, 18.811, 9.762], radius: 3.7}
      - {center: [9.183, 23.669, 20.261], radius: 3.7}
      - {center: [12.759, 21.44, 22.953], radius: 3.7}
      - {center: [16.334, 19.212, 25.646], radius: 3.7}
      - {center: [19.91, 16.983, 28.339], radius: 3.7}
      - {center: [23.485, 14.755, 31.031], radius: 3.7}
      - {center: [27.061, 12.527, 33.724], radius: 3.7}
      - {center: [30.636, 10.298, 36.416], radius: 3.7}
      - {center: [11.723, 22.679, 16.069], radius: 3.7}
      - {center: [15.298, 20.451, 18.762], radius: 3.7}
      - {center: [18.874, 18.222, 21.454], radius: 3.7}
      - {center: [22.449, 15.994, 24.147], radius: 3.7}
      - {center: [26.025, 13.765, 26.839], radius: 3.7}
      - {center: [29.6, 11.537, 29.532], radius: 3.7}
      - {center: [33.176, 9.309, 32.225], radius: 3.7}
      - {center: [14.263, 21.689, 11.877], radius: 3.7}
      - {center: [17.838, 19.461, 14.57], radius: 3.7}
      - {center: [32.14, 10.547, 25.34], radius: 3.7}
      - {center: [35.716, 8.319, 28.033], radius: 3.7}
      - {center: [16.802, 20.7, 7.686], radius: 3.7}
      - {center: [20.378, 18.471, 10.378], radius: 3.7}
      - {center: [34.68, 9.558, 21.149], radius: 3.7}
      - {center: [38.255, 7.329, 23.841], radius: 3.7}
      - {center: [19.342, 19.71, 3.494], radius: 3.7}
      - {center: [22.918, 17.482, 6.187], radius: 3.7}
      - {center: [26.493, 15.253, 8.879], radius: 3.7}
      - {center: [33.644, 10.797, 14.264], radius: 3.7}
      - {center: [37.22, 8.568, 16.957], radius: 3.7}
      - {center: [40.795, 6.34, 19.65], radius: 3.7}
      - {center: [25.458, 16.492, 1.995], radius: 3.7}
      - {center: [29.033, 14.264, 4.688], radius: 3.7}
      - {center: [32.609, 12.035, 7.38], radius: 3.7}
      - {center: [36.184, 9.807, 10.073], radius: 3.7}
      - {center: [39.76, 7.579, 12.765], radius: 3.7}
      - {center: [43.335, 5.35, 15.458], radius: 3.7}
      - {center: [31.573, 13.274, 0.496], radius: 3.7}
      - {center: [35.148, 11.046, 3.189], radius: 3.7}
      - {center: [38.724, 8.817, 5.881], radius: 3.7}
      - {center: [42.299, 6.589, 8.574], radius: 3.7}
      - {center: [45.875, 4.36, 11.266], radius: 3.7}
    oracle: {waypoints: [[39.936, 36.57, 17.956], [22.846, 5.5, 14.936]], planned_length: 35.5884, driven_length: 34.2745, optimal_time: 11.4248, step_limit: 69, oracle_steps: 35, min_clearance: 3.3022, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3705, average_visibility: 6.767, dispersion: 1.7546, characteristic_dimension: 10.4888, tortuosity: 1.0, trap_depth: 0.0, score: 0.2053}
  - name: offset_walls3d-easy-023
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [13.046, 20.892, 33.573], heading: 0.269, pitch: 0.0}
    target: {center: [39.811, 41.817, 33.162], radius: 2.0}
    obstacles:
      - {center: [34.531, 12.577, 25.775], radius: 3.7}
      - {center: [33.329, 14.203, 30.347], radius: 3.7}
      - {center: [32.128, 15.83, 34.92], radius: 3.7}
      - {center: [30.926, 17.456, 39.493], radius: 3.7}
      - {center: [29.725, 19.083, 44.066], radius: 3.7}
      - {center: [28.523, 20.709, 48.639], radius: 3.7}
      - {center: [31.695, 16.164, 23.753], radius: 3.7}
      - {center: [30.493, 17.791, 28.326], radius: 3.7}
      - {center: [29.292, 19.418, 32.899], radius: 3.7}
      - {center: [28.09, 21.044, 37.472], radius: 3.7}
      - {center: [26.889, 22.671, 42.045], radius: 3.7}
      - {center: [25.687, 24.297, 46.617], radius: 3.7}
      - {center: [28.859, 19.752, 21.732], radius: 3.7}
      - {center: [27.657, 21.379, 26.305], radius: 3.7}
      - {center: [26.456, 23.005, 30.878], radius: 3.7}
      - {center: [22.851, 27.885, 44.596], radius: 3.7}
      - {center: [21.65, 29.512, 49.169], radius: 3.7}
      - {center: [26.023, 23.34, 19.711], radius: 3.7}
      - {center: [24.821, 24.966, 24.284], radius: 3.7}
      - {center: [23.62, 26.593, 28.856], radius: 3.7}
      - {center: [18.814, 33.099, 47.148], radius: 3.7}
      - {center: [23.187, 26.928, 17.689], radius: 3.7}
      - {center: [21.985, 28.554, 22.262], radius: 3.7}
      - {center: [20.784, 30.181, 26.835], radius: 3.7}
      - {center: [17.179, 35.06, 40.554], radius: 3.7}
      - {center: [15.978, 36.687, 45.126], radius: 3.7}
      - {center: [20.351, 30.515, 15.668], radius: 3.7}
      - {center: [19.15, 32.142, 20.241], radius: 3.7}
      - {center: [17.948, 33.769, 24.814], radius: 3.7}
      - {center: [16.747, 35.395, 29.387], radius: 3.7}
      - {center: [15.545, 37.022, 33.959], radius: 3.7}
      - {center: [14.344, 38.648, 38.532], radius: 3.7}
      - {center: [13.142, 40.275, 43.105], radius: 3.7}
      - {center: [17.515, 34.103, 13.647], radius: 3.7}
      - {center: [16.314, 35.73, 18.22], radius: 3.7}
      - {center: [15.112, 37.356, 22.792], radius: 3.7}
      - {center: [13.911, 38.983, 27.365], radius: 3.7}
      - {center: [12.709, 40.609, 31.938], radius: 3.7}
      - {center: [11.508, 42.236, 36.511], radius: 3.7}
      - {center: [10.306, 43.863, 41.084], radius: 3.7}
      - {center: [45.559, 21.199, 25.605], radius: 3.7}
      - {center: [44.358, 22.825, 30.178], radius: 3.7}
      - {center: [43.156, 24.452, 34.751], radius: 3.7}
      - {center: [41.955, 26.078, 39.324], radius: 3.7}
      - {center: [40.753, 27.705, 43.897], radius: 3.7}
      - {center: [39.552, 29.332, 48.47], radius: 3.7}
      - {center: [42.723, 24.787, 23.584], radius: 3.7}
      - {center: [41.522, 26.413, 28.157], radius: 3.7}
      - {center: [40.32, 28.04, 32.73], radius: 3.7}
      - {center: [39.119, 29.666, 37.303], radius: 3.7}
      - {center: [37.917, 31.293, 41.875], radius: 3.7}
      - {center: [36.716, 32.919, 46.448], radius: 3.7}
      - {center: [39.887, 28.374, 21.563], radius: 3.7}
      - {center: [38.686, 30.001, 26.136], radius: 3.7}
      - {center: [35.081, 34.881, 39.854], radius: 3.7}
      - {center: [33.88, 36.507, 44.427], radius: 3.7}
      - {center: [32.678, 38.134, 49.0], radius: 3.7}
      - {center: [37.051, 31.962, 19.542], radius: 3.7}
      - {center: [32.245, 38.468, 37.833], radius: 3.7}
      - {center: [31.044, 40.095, 42.406], radius: 3.7}
      - {center: [29.842, 41.721, 46.978], radius: 3.7}
      - {center: [34.216, 35.55, 17.52], radius: 3.7}
      - {center: [33.014, 37.176, 22.093], radius: 3.7}
      - {center: [29.41, 42.056, 35.812], radius: 3.7}
      - {center: [28.208, 43.683, 40.384], radius: 3.7}
      - {center: [27.007, 45.309, 44.957], radius: 3.7}
      - {center: [31.38, 39.138, 15.499], radius: 3.7}
      - {center: [30.178, 40.764, 20.072], radius: 3.7}
      - {center: [28.977, 42.391, 24.645], radius: 3.7}
      - {center: [27.775, 44.017, 29.217], radius: 3.7}
      - {center: [26.574, 45.644, 33.79], radius: 3.7}
      - {center: [25.372, 47.27, 38.363], radius: 3.7}
      - {center: [24.171, 48.897, 42.936], radius: 3.7}
      - {center: [28.544, 42.725, 13.478], radius: 3.7}
      - {center: [27.342, 44.352, 18.05], radius: 3.7}
      - {center: [26.141, 45.978, 22.623], radius: 3.7}
      - {center: [24.939, 47.605, 27.196], radius: 3.7}
      - {center: [23.738, 49.232, 31.769], radius: 3.7}
    oracle: {waypoints: [[13.046, 20.892, 33.573], [22.75, 30.25, 34.25], [33.75, 35.75, 32.25], [39.811, 41.817, 33.162]], planned_length: 34.5822, driven_length: 33.877, optimal_time: 11.2923, step_limit: 68, oracle_steps: 36, min_clearance: 2.5019, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.7369, dispersion: 1.8048, characteristic_dimension: 9.6695, tortuosity: 1.0178, trap_depth: 0.0, score: 0.2486}
  - name: offset_walls3d-easy-024
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [11.978, 25.884, 7.459], heading: 0.558, pitch: 0.0}
    target: {center: [44.456, 35.942, 12.748], radius: 2.0}
    obstacles:
      - {center: [25.005, 10.883, 19.762], radius: 3.7}
      - {center: [23.392, 15.463, 20.957], radius: 3.7}
      - {center: [21.779, 20.042, 22.152], radius: 3.7}
      - {center: [20.167, 24.621, 23.347], radius: 3.7}
      - {center: [18.554, 29.201, 24.543], radius: 3.7}
      - {center: [16.941, 33.78, 25.738], radius: 3.7}
      - {center: [15.328, 38.359, 26.933], radius: 3.7}
      - {center: [25.359, 12.259, 14.968], radius: 3.7}
      - {center: [23.747, 16.839, 16.163], radius: 3.7}
      - {center: [22.134, 21.418, 17.358], radius: 3.7}
      - {center: [20.521, 25.997, 18.553], radius: 3.7}
      - {center: [18.908, 30.577, 19.749], radius: 3.7}
      - {center: [17.295, 35.156, 20.944], radius: 3.7}
      - {center: [15.683, 39.735, 22.139], radius: 3.7}
      - {center: [25.714, 13.635, 10.174], radius: 3.7}
      - {center: [24.101, 18.215, 11.369], radius: 3.7}
      - {center: [19.263, 31.953, 14.955], radius: 3.7}
      - {center: [17.65, 36.532, 16.15], radius: 3.7}
      - {center: [16.037, 41.111, 17.345], radius: 3.7}
      - {center: [26.068, 15.011, 5.38], radius: 3.7}
      - {center: [19.617, 33.329, 10.161], radius: 3.7}
      - {center: [18.004, 37.908, 11.356], radius: 3.7}
      - {center: [16.391, 42.487, 12.551], radius: 3.7}
      - {center: [26.423, 16.387, 0.586], radius: 3.7}
      - {center: [24.81, 20.967, 1.782], radius: 3.7}
      - {center: [19.971, 34.705, 5.367], radius: 3.7}
      - {center: [18.359, 39.284, 6.562], radius: 3.7}
      - {center: [16.746, 43.863, 7.758], radius: 3.7}
      - {center: [20.326, 36.081, 0.573], radius: 3.7}
      - {center: [18.713, 40.66, 1.769], radius: 3.7}
      - {center: [17.1, 45.239, 2.964], radius: 3.7}
      - {center: [38.219, 14.976, 21.913], radius: 3.7}
      - {center: [36.607, 19.555, 23.109], radius: 3.7}
      - {center: [34.994, 24.134, 24.304], radius: 3.7}
      - {center: [33.381, 28.714, 25.499], radius: 3.7}
      - {center: [31.768, 33.293, 26.694], radius: 3.7}
      - {center: [30.156, 37.872, 27.889], radius: 3.7}
      - {center: [28.543, 42.452, 29.085], radius: 3.7}
      - {center: [38.574, 16.352, 17.119], radius: 3.7}
      - {center: [36.961, 20.931, 18.315], radius: 3.7}
      - {center: [35.348, 25.51, 19.51], radius: 3.7}
      - {center: [33.736, 30.09, 20.705], radius: 3.7}
      - {center: [32.123, 34.669, 21.9], radius: 3.7}
      - {center: [30.51, 39.248, 23.096], radius: 3.7}
      - {center: [28.897, 43.828, 24.291], radius: 3.7}
      - {center: [38.928, 17.728, 12.326], radius: 3.7}
      - {center: [37.316, 22.307, 13.521], radius: 3.7}
      - {center: [35.703, 26.886, 14.716], radius: 3.7}
      - {center: [30.864, 40.624, 18.302], radius: 3.7}
      - {center: [29.252, 45.204, 19.497], radius: 3.7}
      - {center: [39.283, 19.104, 7.532], radius: 3.7}
      - {center: [37.67, 23.683, 8.727], radius: 3.7}
      - {center: [36.057, 28.262, 9.922], radius: 3.7}
      - {center: [29.606, 46.58, 14.703], radius: 3.7}
      - {center: [39.637, 20.48, 2.738], radius: 3.7}
      - {center: [38.024, 25.059, 3.933], radius: 3.7}
      - {center: [36.412, 29.638, 5.128], radius: 3.7}
      - {center: [31.573, 43.376, 8.714], radius: 3.7}
      - {center: [29.96, 47.956, 9.909], radius: 3.7}
      - {center: [36.766, 31.014, 0.335], radius: 3.7}
      - {center: [35.153, 35.594, 1.53], radius: 3.7}
      - {center: [33.54, 40.173, 2.725], radius: 3.7}
      - {center: [31.928, 44.753, 3.92], radius: 3.7}
      - {center: [30.315, 49.332, 5.115], radius: 3.7}
    oracle: {waypoints: [[11.978, 25.884, 7.459], [21.75, 27.25, 8.75], [37.25, 35.75, 12.75], [44.456, 35.942, 12.748]], planned_length: 35.2842, driven_length: 33.7447, optimal_time: 11.2482, step_limit: 68, oracle_steps: 36, min_clearance: 2.4358, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5377, average_visibility: 6.7541, dispersion: 1.7436, characteristic_dimension: 9.7486, tortuosity: 1.0254, trap_depth: 0.0, score: 0.246}
  - name: offset_walls3d-easy-025
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 67
    start: {position: [13.299, 12.566, 17.415], heading: 0.827, pitch: 0.0}
    target: {center: [40.956, 32.517, 12.726], radius: 2.0}
    obstacles:
      - {center: [15.848, 28.587, 33.834], radius: 3.7}
      - {center: [14.691, 29.052, 28.992], radius: 3.7}
      - {center: [13.535, 29.517, 24.15], radius: 3.7}
      - {center: [12.379, 29.982, 19.307], radius: 3.7}
      - {center: [11.222, 30.447, 14.465], radius: 3.7}
      - {center: [10.066, 30.912, 9.623], radius: 3.7}
      - {center: [8.909, 31.377, 4.781], radius: 3.7}
      - {center: [18.591, 24.539, 32.79], radius: 3.7}
      - {center: [17.434, 25.004, 27.948], radius: 3.7}
      - {center: [16.278, 25.469, 23.106], radius: 3.7}
      - {center: [15.122, 25.934, 18.264], radius: 3.7}
      - {center: [13.965, 26.399, 13.421], radius: 3.7}
      - {center: [12.809, 26.864, 8.579], radius: 3.7}
      - {center: [11.652, 27.329, 3.737], radius: 3.7}
      - {center: [21.334, 20.491, 31.746], radius: 3.7}
      - {center: [20.177, 20.956, 26.904], radius: 3.7}
      - {center: [19.021, 21.421, 22.062], radius: 3.7}
      - {center: [16.708, 22.351, 12.378], radius: 3.7}
      - {center: [15.552, 22.816, 7.535], radius: 3.7}
      - {center: [14.395, 23.281, 2.693], radius: 3.7}
      - {center: [24.077, 16.443, 30.702], radius: 3.7}
      - {center: [22.92, 16.908, 25.86], radius: 3.7}
      - {center: [18.295, 18.768, 6.492], radius: 3.7}
      - {center: [17.138, 19.233, 1.649], radius: 3.7}
      - {center: [26.82, 12.395, 29.659], radius: 3.7}
      - {center: [25.663, 12.86, 24.816], radius: 3.7}
      - {center: [21.038, 14.72, 5.448], radius: 3.7}
      - {center: [19.881, 15.185, 0.606], radius: 3.7}
      - {center: [29.563, 8.347, 28.615], radius: 3.7}
      - {center: [28.407, 8.812, 23.773], radius: 3.7}
      - {center: [27.25, 9.277, 18.93], radius: 3.7}
      - {center: [26.094, 9.742, 14.088], radius: 3.7}
      - {center: [24.937, 10.207, 9.246], radius: 3.7}
      - {center: [23.781, 10.672, 4.404], radius: 3.7}
      - {center: [32.306, 4.299, 27.571], radius: 3.7}
      - {center: [31.15, 4.764, 22.729], radius: 3.7}
      - {center: [29.993, 5.229, 17.887], radius: 3.7}
      - {center: [28.837, 5.694, 13.044], radius: 3.7}
      - {center: [27.68, 6.159, 8.202], radius: 3.7}
      - {center: [26.524, 6.624, 3.36], radius: 3.7}
      - {center: [27.096, 36.701, 31.927], radius: 3.7}
      - {center: [25.94, 37.166, 27.085], radius: 3.7}
      - {center: [24.783, 37.631, 22.242], radius: 3.7}
      - {center: [23.627, 38.096, 17.4], radius: 3.7}
      - {center: [22.471, 38.561, 12.558], radius: 3.7}
      - {center: [21.314, 39.026, 7.716], radius: 3.7}
      - {center: [20.158, 39.491, 2.874], radius: 3.7}
      - {center: [29.839, 32.653, 30.883], radius: 3.7}
      - {center: [28.683, 33.118, 26.041], radius: 3.7}
      - {center: [27.526, 33.583, 21.199], radius: 3.7}
      - {center: [26.37, 34.048, 16.357], radius: 3.7}
      - {center: [25.214, 34.513, 11.514], radius: 3.7}
      - {center: [24.057, 34.978, 6.672], radius: 3.7}
      - {center: [22.901, 35.443, 1.83], radius: 3.7}
      - {center: [32.582, 28.605, 29.839], radius: 3.7}
      - {center: [31.426, 29.07, 24.997], radius: 3.7}
      - {center: [26.8, 30.93, 5.628], radius: 3.7}
      - {center: [25.644, 31.395, 0.786], radius: 3.7}
      - {center: [35.325, 24.557, 28.795], radius: 3.7}
      - {center: [34.169, 25.022, 23.953], radius: 3.7}
      - {center: [29.543, 26.882, 4.585], radius: 3.7}
      - {center: [38.068, 20.509, 27.751], radius: 3.7}
      - {center: [36.912, 20.974, 22.909], radius: 3.7}
      - {center: [35.755, 21.439, 18.067], radius: 3.7}
      - {center: [33.443, 22.369, 8.383], radius: 3.7}
      - {center: [32.286, 22.834, 3.541], radius: 3.7}
      - {center: [40.811, 16.461, 26.708], radius: 3.7}
      - {center: [39.655, 16.926, 21.865], radius: 3.7}
      - {center: [38.498, 17.391, 17.023], radius: 3.7}
      - {center: [37.342, 17.856, 12.181], radius: 3.7}
      - {center: [36.186, 18.321, 7.339], radius: 3.7}
      - {center: [35.029, 18.786, 2.497], radius: 3.7}
      - {center: [43.554, 12.413, 25.664], radius: 3.7}
      - {center: [42.398, 12.878, 20.822], radius: 3.7}
      - {center: [41.242, 13.343, 15.979], radius: 3.7}
      - {center: [40.085, 13.808, 11.137], radius: 3.7}
      - {center: [38.929, 14.273, 6.295], radius: 3.7}
      - {center: [37.772, 14.738, 1.453], radius: 3.7}
    oracle: {waypoints: [[13.299, 12.566, 17.415], [40.956, 32.517, 12.726]], planned_length: 34.4229, driven_length: 33.3904, optimal_time: 11.1301, step_limit: 67, oracle_steps: 34, min_clearance: 3.2833, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3717, average_visibility: 6.8619, dispersion: 1.9329, characteristic_dimension: 10.5694, tortuosity: 1.0, trap_depth: 0.0, score: 0.2055}
  - name: offset_walls3d-easy-026
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 69
    start: {position: [17.273, 36.651, 18.888], heading: -1.577, pitch: 0.0}
    target: {center: [24.072, 5.741, 7.51], radius: 2.0}
    obstacles:
      - {center: [31.756, 25.047, 32.532], radius: 3.7}
      - {center: [32.389, 26.882, 27.925], radius: 3.7}
      - {center: [33.022, 28.717, 23.317], radius: 3.7}
      - {center: [33.655, 30.553, 18.709], radius: 3.7}
      - {center: [34.288, 32.388, 14.101], radius: 3.7}
      - {center: [34.921, 34.223, 9.494], radius: 3.7}
      - {center: [35.554, 36.059, 4.886], radius: 3.7}
      - {center: [26.9, 24.329, 31.58], radius: 3.7}
      - {center: [27.533, 26.164, 26.972], radius: 3.7}
      - {center: [28.166, 28.0, 22.364], radius: 3.7}
      - {center: [28.799, 29.835, 17.756], radius: 3.7}
      - {center: [29.432, 31.67, 13.149], radius: 3.7}
      - {center: [30.065, 33.506, 8.541], radius: 3.7}
      - {center: [30.698, 35.341, 3.933], radius: 3.7}
      - {center: [22.044, 23.612, 30.627], radius: 3.7}
      - {center: [22.677, 25.447, 26.019], radius: 3.7}
      - {center: [24.576, 30.953, 12.196], radius: 3.7}
      - {center: [25.209, 32.788, 7.588], radius: 3.7}
      - {center: [25.842, 34.624, 2.981], radius: 3.7}
      - {center: [17.189, 22.894, 29.674], radius: 3.7}
      - {center: [19.721, 30.236, 11.243], radius: 3.7}
      - {center: [20.354, 32.071, 6.635], radius: 3.7}
      - {center: [20.986, 33.906, 2.028], radius: 3.7}
      - {center: [12.333, 22.177, 28.721], radius: 3.7}
      - {center: [12.966, 24.012, 24.114], radius: 3.7}
      - {center: [14.865, 29.518, 10.29], radius: 3.7}
      - {center: [15.498, 31.354, 5.683], radius: 3.7}
      - {center: [16.131, 33.189, 1.075], radius: 3.7}
      - {center: [7.477, 21.46, 27.768], radius: 3.7}
      - {center: [8.11, 23.295, 23.161], radius: 3.7}
      - {center: [8.743, 25.13, 18.553], radius: 3.7}
      - {center: [9.376, 26.966, 13.945], radius: 3.7}
      - {center: [10.009, 28.801, 9.338], radius: 3.7}
      - {center: [10.642, 30.636, 4.73], radius: 3.7}
      - {center: [11.275, 32.472, 0.122], radius: 3.7}
      - {center: [2.622, 20.742, 26.816], radius: 3.7}
      - {center: [3.255, 22.577, 22.208], radius: 3.7}
      - {center: [3.888, 24.413, 17.6], radius: 3.7}
      - {center: [4.521, 26.248, 12.993], radius: 3.7}
      - {center: [5.154, 28.083, 8.385], radius: 3.7}
      - {center: [5.787, 29.919, 3.777], radius: 3.7}
      - {center: [34.586, 12.18, 27.796], radius: 3.7}
      - {center: [35.219, 14.015, 23.188], radius: 3.7}
      - {center: [35.852, 15.85, 18.581], radius: 3.7}
      - {center: [36.485, 17.686, 13.973], radius: 3.7}
      - {center: [37.118, 19.521, 9.365], radius: 3.7}
      - {center: [37.751, 21.356, 4.757], radius: 3.7}
      - {center: [38.384, 23.192, 0.15], radius: 3.7}
      - {center: [29.73, 11.462, 26.843], radius: 3.7}
      - {center: [30.363, 13.298, 22.235], radius: 3.7}
      - {center: [30.996, 15.133, 17.628], radius: 3.7}
      - {center: [31.629, 16.968, 13.02], radius: 3.7}
      - {center: [32.262, 18.804, 8.412], radius: 3.7}
      - {center: [32.895, 20.639, 3.805], radius: 3.7}
      - {center: [24.875, 10.745, 25.89], radius: 3.7}
      - {center: [25.508, 12.58, 21.283], radius: 3.7}
      - {center: [26.141, 14.416, 16.675], radius: 3.7}
      - {center: [28.04, 19.922, 2.852], radius: 3.7}
      - {center: [20.019, 10.027, 24.938], radius: 3.7}
      - {center: [20.652, 11.863, 20.33], radius: 3.7}
      - {center: [21.285, 13.698, 15.722], radius: 3.7}
      - {center: [15.163, 9.31, 23.985], radius: 3.7}
      - {center: [15.796, 11.145, 19.377], radius: 3.7}
      - {center: [16.429, 12.981, 14.769], radius: 3.7}
      - {center: [18.328, 18.487, 0.946], radius: 3.7}
      - {center: [10.308, 8.593, 23.032], radius: 3.7}
      - {center: [10.941, 10.428, 18.424], radius: 3.7}
      - {center: [11.574, 12.263, 13.817], radius: 3.7}
      - {center: [12.207, 14.099, 9.209], radius: 3.7}
      - {center: [12.84, 15.934, 4.601], radius: 3.7}
      - {center: [5.452, 7.875, 22.079], radius: 3.7}
      - {center: [6.085, 9.711, 17.472], radius: 3.7}
      - {center: [6.718, 11.546, 12.864], radius: 3.7}
      - {center: [7.351, 13.381, 8.256], radius: 3.7}
      - {center: [7.984, 15.217, 3.649], radius: 3.7}
    oracle: {waypoints: [[17.273, 36.651, 18.888], [18.25, 27.25, 16.75], [24.25, 12.75, 7.75], [24.072, 5.741, 7.51]], planned_length: 34.7958, driven_length: 34.0836, optimal_time: 11.3612, step_limit: 69, oracle_steps: 37, min_clearance: 2.7493, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5496, average_visibility: 6.7397, dispersion: 1.7021, characteristic_dimension: 9.6584, tortuosity: 1.0346, trap_depth: 0.0, score: 0.2479}
  - name: offset_walls3d-easy-027
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 59
    start: {position: [37.021, 43.097, 20.376], heading: -2.042, pitch: 0.0}
    target: {center: [32.039, 13.47, 23.929], radius: 2.0}
    obstacles:
      - {center: [17.437, 40.655, 30.729], radius: 3.7}
      - {center: [22.156, 40.045, 32.267], radius: 3.7}
      - {center: [26.874, 39.436, 33.805], radius: 3.7}
      - {center: [31.593, 38.827, 35.342], radius: 3.7}
      - {center: [36.312, 38.218, 36.88], radius: 3.7}
      - {center: [41.03, 37.609, 38.417], radius: 3.7}
      - {center: [45.749, 37.0, 39.955], radius: 3.7}
      - {center: [18.872, 39.847, 26.008], radius: 3.7}
      - {center: [23.59, 39.238, 27.546], radius: 3.7}
      - {center: [28.309, 38.629, 29.083], radius: 3.7}
      - {center: [33.027, 38.02, 30.621], radius: 3.7}
      - {center: [37.746, 37.411, 32.159], radius: 3.7}
      - {center: [42.464, 36.802, 33.696], radius: 3.7}
      - {center: [47.183, 36.192, 35.234], radius: 3.7}
      - {center: [20.306, 39.04, 21.287], radius: 3.7}
      - {center: [25.025, 38.43, 22.824], radius: 3.7}
      - {center: [39.18, 36.603, 27.437], radius: 3.7}
      - {center: [43.899, 35.994, 28.975], radius: 3.7}
      - {center: [48.617, 35.385, 30.513], radius: 3.7}
      - {center: [21.74, 38.232, 16.565], radius: 3.7}
      - {center: [40.614, 35.796, 22.716], radius: 3.7}
      - {center: [45.333, 35.186, 24.254], radius: 3.7}
      - {center: [23.175, 37.424, 11.844], radius: 3.7}
      - {center: [27.893, 36.815, 13.382], radius: 3.7}
      - {center: [42.049, 34.988, 17.995], radius: 3.7}
      - {center: [46.767, 34.379, 19.532], radius: 3.7}
      - {center: [24.609, 36.617, 7.123], radius: 3.7}
      - {center: [29.327, 36.008, 8.66], radius: 3.7}
      - {center: [34.046, 35.399, 10.198], radius: 3.7}
      - {center: [38.765, 34.79, 11.736], radius: 3.7}
      - {center: [43.483, 34.181, 13.273], radius: 3.7}
      - {center: [48.202, 33.571, 14.811], radius: 3.7}
      - {center: [26.043, 35.809, 2.401], radius: 3.7}
      - {center: [30.762, 35.2, 3.939], radius: 3.7}
      - {center: [35.48, 34.591, 5.477], radius: 3.7}
      - {center: [40.199, 33.982, 7.014], radius: 3.7}
      - {center: [44.917, 33.373, 8.552], radius: 3.7}
      - {center: [49.636, 32.764, 10.09], radius: 3.7}
      - {center: [15.132, 26.944, 32.374], radius: 3.7}
      - {center: [19.85, 26.335, 33.911], radius: 3.7}
      - {center: [24.569, 25.726, 35.449], radius: 3.7}
      - {center: [29.287, 25.117, 36.987], radius: 3.7}
      - {center: [34.006, 24.508, 38.524], radius: 3.7}
      - {center: [38.724, 23.899, 40.062], radius: 3.7}
      - {center: [43.443, 23.289, 41.6], radius: 3.7}
      - {center: [16.566, 26.137, 27.653], radius: 3.7}
      - {center: [21.284, 25.527, 29.19], radius: 3.7}
      - {center: [26.003, 24.918, 30.728], radius: 3.7}
      - {center: [30.722, 24.309, 32.265], radius: 3.7}
      - {center: [35.44, 23.7, 33.803], radius: 3.7}
      - {center: [40.159, 23.091, 35.341], radius: 3.7}
      - {center: [44.877, 22.482, 36.878], radius: 3.7}
      - {center: [18.0, 25.329, 22.931], radius: 3.7}
      - {center: [22.719, 24.72, 24.469], radius: 3.7}
      - {center: [27.437, 24.111, 26.006], radius: 3.7}
      - {center: [41.593, 22.283, 30.619], radius: 3.7}
      - {center: [46.311, 21.674, 32.157], radius: 3.7}
      - {center: [19.435, 24.521, 18.21], radius: 3.7}
      - {center: [24.153, 23.912, 19.748], radius: 3.7}
      - {center: [28.872, 23.303, 21.285], radius: 3.7}
      - {center: [47.746, 20.867, 27.436], radius: 3.7}
      - {center: [20.869, 23.714, 13.489], radius: 3.7}
      - {center: [25.587, 23.105, 15.026], radius: 3.7}
      - {center: [30.306, 22.496, 16.564], radius: 3.7}
      - {center: [44.462, 20.668, 21.177], radius: 3.7}
      - {center: [49.18, 20.059, 22.714], radius: 3.7}
      - {center: [22.303, 22.906, 8.767], radius: 3.7}
      - {center: [27.022, 22.297, 10.305], radius: 3.7}
      - {center: [31.74, 21.688, 11.843], radius: 3.7}
      - {center: [36.459, 21.079, 13.38], radius: 3.7}
      - {center: [41.177, 20.47, 14.918], radius: 3.7}
      - {center: [45.896, 19.861, 16.456], radius: 3.7}
      - {center: [23.737, 22.099, 4.046], radius: 3.7}
      - {center: [28.456, 21.49, 5.584], radius: 3.7}
      - {center: [33.175, 20.881, 7.121], radius: 3.7}
      - {center: [37.893, 20.272, 8.659], radius: 3.7}
      - {center: [42.612, 19.662, 10.197], radius: 3.7}
      - {center: [47.33, 19.053, 11.734], radius: 3.7}
    oracle: {waypoints: [[37.021, 43.097, 20.376], [34.75, 36.25, 20.25], [34.75, 21.75, 23.75], [32.039, 13.47, 23.929]], planned_length: 30.8457, driven_length: 29.3399, optimal_time: 9.78, step_limit: 59, oracle_steps: 31, min_clearance: 2.5326, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.7022, dispersion: 1.6853, characteristic_dimension: 9.1372, tortuosity: 1.0196, trap_depth: 0.0, score: 0.2552}
  - name: offset_walls3d-easy-028
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 62
    start: {position: [14.635, 37.801, 20.775], heading: -1.255, pitch: 0.0}
    target: {center: [21.285, 7.429, 24.34], radius: 2.0}
    obstacles:
      - {center: [20.567, 29.201, 0.906], radius: 3.7}
      - {center: [16.461, 28.631, 3.702], radius: 3.7}
      - {center: [12.356, 28.06, 6.498], radius: 3.7}
      - {center: [8.25, 27.489, 9.294], radius: 3.7}
      - {center: [4.144, 26.919, 12.09], radius: 3.7}
      - {center: [0.039, 26.348, 14.886], radius: 3.7}
      - {center: [23.215, 30.263, 5.012], radius: 3.7}
      - {center: [19.11, 29.693, 7.808], radius: 3.7}
      - {center: [15.004, 29.122, 10.604], radius: 3.7}
      - {center: [10.899, 28.551, 13.4], radius: 3.7}
      - {center: [6.793, 27.98, 16.196], radius: 3.7}
      - {center: [2.687, 27.41, 18.992], radius: 3.7}
      - {center: [25.864, 31.325, 9.117], radius: 3.7}
      - {center: [21.758, 30.754, 11.914], radius: 3.7}
      - {center: [17.653, 30.184, 14.71], radius: 3.7}
      - {center: [5.336, 28.471, 23.098], radius: 3.7}
      - {center: [1.23, 27.901, 25.894], radius: 3.7}
      - {center: [28.513, 32.387, 13.223], radius: 3.7}
      - {center: [24.407, 31.816, 16.019], radius: 3.7}
      - {center: [20.301, 31.245, 18.815], radius: 3.7}
      - {center: [3.879, 28.962, 30.0], radius: 3.7}
      - {center: [31.161, 33.448, 17.329], radius: 3.7}
      - {center: [27.056, 32.878, 20.125], radius: 3.7}
      - {center: [22.95, 32.307, 22.921], radius: 3.7}
      - {center: [10.633, 30.595, 31.309], radius: 3.7}
      - {center: [6.527, 30.024, 34.106], radius: 3.7}
      - {center: [33.81, 34.51, 21.435], radius: 3.7}
      - {center: [29.704, 33.94, 24.231], radius: 3.7}
      - {center: [25.599, 33.369, 27.027], radius: 3.7}
      - {center: [21.493, 32.798, 29.823], radius: 3.7}
      - {center: [17.387, 32.227, 32.619], radius: 3.7}
      - {center: [13.282, 31.657, 35.415], radius: 3.7}
      - {center: [9.176, 31.086, 38.211], radius: 3.7}
      - {center: [36.458, 35.572, 25.541], radius: 3.7}
      - {center: [32.353, 35.001, 28.337], radius: 3.7}
      - {center: [28.247, 34.431, 31.133], radius: 3.7}
      - {center: [24.142, 33.86, 33.929], radius: 3.7}
      - {center: [20.036, 33.289, 36.725], radius: 3.7}
      - {center: [15.93, 32.718, 39.521], radius: 3.7}
      - {center: [11.825, 32.148, 42.317], radius: 3.7}
      - {center: [23.542, 15.614, 2.5], radius: 3.7}
      - {center: [19.436, 15.044, 5.297], radius: 3.7}
      - {center: [15.33, 14.473, 8.093], radius: 3.7}
      - {center: [11.225, 13.902, 10.889], radius: 3.7}
      - {center: [7.119, 13.332, 13.685], radius: 3.7}
      - {center: [3.013, 12.761, 16.481], radius: 3.7}
      - {center: [26.19, 16.676, 6.606], radius: 3.7}
      - {center: [22.085, 16.105, 9.402], radius: 3.7}
      - {center: [17.979, 15.535, 12.198], radius: 3.7}
      - {center: [13.873, 14.964, 14.995], radius: 3.7}
      - {center: [9.768, 14.393, 17.791], radius: 3.7}
      - {center: [5.662, 13.823, 20.587], radius: 3.7}
      - {center: [1.556, 13.252, 23.383], radius: 3.7}
      - {center: [28.839, 17.738, 10.712], radius: 3.7}
      - {center: [24.733, 17.167, 13.508], radius: 3.7}
      - {center: [12.416, 15.455, 21.896], radius: 3.7}
      - {center: [8.311, 14.884, 24.692], radius: 3.7}
      - {center: [4.205, 14.314, 27.489], radius: 3.7}
      - {center: [31.487, 18.8, 14.818], radius: 3.7}
      - {center: [15.065, 16.517, 26.002], radius: 3.7}
      - {center: [10.959, 15.946, 28.798], radius: 3.7}
      - {center: [6.854, 15.375, 31.594], radius: 3.7}
      - {center: [34.136, 19.861, 18.924], radius: 3.7}
      - {center: [30.03, 19.291, 21.72], radius: 3.7}
      - {center: [17.713, 17.579, 30.108], radius: 3.7}
      - {center: [13.608, 17.008, 32.904], radius: 3.7}
      - {center: [9.502, 16.437, 35.7], radius: 3.7}
      - {center: [36.785, 20.923, 23.029], radius: 3.7}
      - {center: [32.679, 20.352, 25.826], radius: 3.7}
      - {center: [28.573, 19.782, 28.622], radius: 3.7}
      - {center: [24.468, 19.211, 31.418], radius: 3.7}
      - {center: [20.362, 18.64, 34.214], radius: 3.7}
      - {center: [16.256, 18.07, 37.01], radius: 3.7}
      - {center: [12.151, 17.499, 39.806], radius: 3.7}
      - {center: [39.433, 21.985, 27.135], radius: 3.7}
      - {center: [35.328, 21.414, 29.931], radius: 3.7}
      - {center: [31.222, 20.843, 32.727], radius: 3.7}
      - {center: [27.116, 20.273, 35.524], radius: 3.7}
      - {center: [23.011, 19.702, 38.32], radius: 3.7}
      - {center: [18.905, 19.131, 41.116], radius: 3.7}
      - {center: [14.799, 18.561, 43.912], radius: 3.7}
    oracle: {waypoints: [[14.635, 37.801, 20.775], [14.75, 30.25, 21.75], [21.25, 17.25, 24.25], [21.285, 7.429, 24.34]], planned_length: 32.1839, driven_length: 30.9674, optimal_time: 10.3225, step_limit: 62, oracle_steps: 33, min_clearance: 2.3209, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5207, average_visibility: 6.6568, dispersion: 2.0974, characteristic_dimension: 8.8804, tortuosity: 1.0284, trap_depth: 0.0, score: 0.2698}
  - name: offset_walls3d-easy-029
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 61
    start: {position: [42.988, 33.085, 23.011], heading: -2.031, pitch: 0.0}
    target: {center: [22.82, 11.008, 25.819], radius: 2.0}
    obstacles:
      - {center: [21.627, 41.046, 22.04], radius: 3.7}
      - {center: [24.252, 39.131, 25.841], radius: 3.7}
      - {center: [26.877, 37.217, 29.641], radius: 3.7}
      - {center: [29.502, 35.302, 33.442], radius: 3.7}
      - {center: [32.127, 33.388, 37.242], radius: 3.7}
      - {center: [34.752, 31.473, 41.043], radius: 3.7}
      - {center: [37.377, 29.558, 44.843], radius: 3.7}
      - {center: [24.242, 38.248, 18.825], radius: 3.7}
      - {center: [26.867, 36.334, 22.626], radius: 3.7}
      - {center: [29.492, 34.419, 26.426], radius: 3.7}
      - {center: [32.117, 32.505, 30.227], radius: 3.7}
      - {center: [34.742, 30.59, 34.027], radius: 3.7}
      - {center: [37.367, 28.675, 37.828], radius: 3.7}
      - {center: [39.992, 26.761, 41.628], radius: 3.7}
      - {center: [26.857, 35.451, 15.61], radius: 3.7}
      - {center: [29.482, 33.536, 19.41], radius: 3.7}
      - {center: [32.107, 31.622, 23.211], radius: 3.7}
      - {center: [39.981, 25.878, 34.613], radius: 3.7}
      - {center: [42.606, 23.963, 38.413], radius: 3.7}
      - {center: [29.471, 32.653, 12.395], radius: 3.7}
      - {center: [32.096, 30.739, 16.195], radius: 3.7}
      - {center: [34.721, 28.824, 19.996], radius: 3.7}
      - {center: [45.221, 21.166, 35.198], radius: 3.7}
      - {center: [32.086, 29.856, 9.18], radius: 3.7}
      - {center: [34.711, 27.941, 12.98], radius: 3.7}
      - {center: [37.336, 26.027, 16.781], radius: 3.7}
      - {center: [45.211, 20.283, 28.182], radius: 3.7}
      - {center: [47.836, 18.368, 31.983], radius: 3.7}
      - {center: [34.701, 27.058, 5.964], radius: 3.7}
      - {center: [37.326, 25.144, 9.765], radius: 3.7}
      - {center: [39.95, 23.229, 13.565], radius: 3.7}
      - {center: [42.575, 21.315, 17.366], radius: 3.7}
      - {center: [45.2, 19.4, 21.166], radius: 3.7}
      - {center: [47.825, 17.485, 24.967], radius: 3.7}
      - {center: [37.315, 24.261, 2.749], radius: 3.7}
      - {center: [39.94, 22.346, 6.55], radius: 3.7}
      - {center: [42.565, 20.432, 10.35], radius: 3.7}
      - {center: [45.19, 18.517, 14.151], radius: 3.7}
      - {center: [47.815, 16.602, 17.951], radius: 3.7}
      - {center: [12.226, 30.755, 23.349], radius: 3.7}
      - {center: [14.851, 28.84, 27.15], radius: 3.7}
      - {center: [17.476, 26.926, 30.95], radius: 3.7}
      - {center: [20.101, 25.011, 34.751], radius: 3.7}
      - {center: [22.726, 23.097, 38.551], radius: 3.7}
      - {center: [25.351, 21.182, 42.352], radius: 3.7}
      - {center: [27.976, 19.267, 46.152], radius: 3.7}
      - {center: [14.841, 27.957, 20.134], radius: 3.7}
      - {center: [17.466, 26.043, 23.935], radius: 3.7}
      - {center: [20.091, 24.128, 27.735], radius: 3.7}
      - {center: [22.716, 22.214, 31.536], radius: 3.7}
      - {center: [25.341, 20.299, 35.336], radius: 3.7}
      - {center: [27.965, 18.384, 39.137], radius: 3.7}
      - {center: [30.59, 16.47, 42.937], radius: 3.7}
      - {center: [17.455, 25.16, 16.919], radius: 3.7}
      - {center: [20.08, 23.245, 20.719], radius: 3.7}
      - {center: [27.955, 17.502, 32.121], radius: 3.7}
      - {center: [30.58, 15.587, 35.921], radius: 3.7}
      - {center: [33.205, 13.672, 39.722], radius: 3.7}
      - {center: [20.07, 22.362, 13.704], radius: 3.7}
      - {center: [30.57, 14.704, 28.906], radius: 3.7}
      - {center: [33.195, 12.789, 32.706], radius: 3.7}
      - {center: [35.82, 10.875, 36.507], radius: 3.7}
      - {center: [22.685, 19.565, 10.488], radius: 3.7}
      - {center: [25.31, 17.65, 14.289], radius: 3.7}
      - {center: [33.184, 11.906, 25.69], radius: 3.7}
      - {center: [35.809, 9.992, 29.491], radius: 3.7}
      - {center: [38.434, 8.077, 33.292], radius: 3.7}
      - {center: [25.299, 16.767, 7.273], radius: 3.7}
      - {center: [27.924, 14.853, 11.074], radius: 3.7}
      - {center: [30.549, 12.938, 14.874], radius: 3.7}
      - {center: [33.174, 11.024, 18.675], radius: 3.7}
      - {center: [35.799, 9.109, 22.475], radius: 3.7}
      - {center: [38.424, 7.194, 26.276], radius: 3.7}
      - {center: [41.049, 5.28, 30.076], radius: 3.7}
      - {center: [27.914, 13.97, 4.058], radius: 3.7}
      - {center: [30.539, 12.055, 7.859], radius: 3.7}
      - {center: [33.164, 10.141, 11.659], radius: 3.7}
      - {center: [35.789, 8.226, 15.46], radius: 3.7}
      - {center: [38.414, 6.311, 19.26], radius: 3.7}
      - {center: [41.039, 4.397, 23.061], radius: 3.7}
      - {center: [43.664, 2.482, 26.861], radius: 3.7}
    oracle: {waypoints: [[42.988, 33.085, 23.011], [37.25, 27.75, 25.75], [24.25, 16.25, 25.75], [22.82, 11.008, 25.819]], planned_length: 31.0905, driven_length: 30.1051, optimal_time: 10.035, step_limit: 61, oracle_steps: 34, min_clearance: 2.2411, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.6125, dispersion: 2.3968, characteristic_dimension: 8.7699, tortuosity: 1.0352, trap_depth: 0.0, score: 0.2802}
  - name: offset_walls3d-easy-030
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 70
    start: {position: [26.708, 42.778, 24.582], heading: -1.842, pitch: 0.0}
    target: {center: [33.774, 9.774, 33.6], radius: 2.0}
    obstacles:
      - {center: [45.04, 38.785, 39.658], radius: 3.7}
      - {center: [44.57, 37.38, 34.883], radius: 3.7}
      - {center: [44.1, 35.974, 30.108], radius: 3.7}
      - {center: [43.63, 34.569, 25.332], radius: 3.7}
      - {center: [43.16, 33.164, 20.557], radius: 3.7}
      - {center: [42.69, 31.758, 15.782], radius: 3.7}
      - {center: [42.22, 30.353, 11.006], radius: 3.7}
      - {center: [40.166, 37.941, 40.387], radius: 3.7}
      - {center: [39.696, 36.535, 35.611], radius: 3.7}
      - {center: [39.226, 35.13, 30.836], radius: 3.7}
      - {center: [38.756, 33.725, 26.061], radius: 3.7}
      - {center: [38.286, 32.319, 21.285], radius: 3.7}
      - {center: [37.816, 30.914, 16.51], radius: 3.7}
      - {center: [37.346, 29.509, 11.735], radius: 3.7}
      - {center: [35.292, 37.096, 41.115], radius: 3.7}
      - {center: [34.822, 35.691, 36.34], radius: 3.7}
      - {center: [33.412, 31.475, 22.014], radius: 3.7}
      - {center: [32.942, 30.069, 17.238], radius: 3.7}
      - {center: [32.472, 28.664, 12.463], radius: 3.7}
      - {center: [30.418, 36.252, 41.843], radius: 3.7}
      - {center: [28.538, 30.63, 22.742], radius: 3.7}
      - {center: [28.068, 29.225, 17.966], radius: 3.7}
      - {center: [27.598, 27.82, 13.191], radius: 3.7}
      - {center: [25.544, 35.407, 42.572], radius: 3.7}
      - {center: [25.074, 34.002, 37.796], radius: 3.7}
      - {center: [23.664, 29.786, 23.47], radius: 3.7}
      - {center: [23.194, 28.381, 18.695], radius: 3.7}
      - {center: [22.724, 26.975, 13.919], radius: 3.7}
      - {center: [20.67, 34.563, 43.3], radius: 3.7}
      - {center: [20.2, 33.158, 38.524], radius: 3.7}
      - {center: [19.73, 31.752, 33.749], radius: 3.7}
      - {center: [19.26, 30.347, 28.974], radius: 3.7}
      - {center: [18.79, 28.942, 24.198], radius: 3.7}
      - {center: [18.32, 27.536, 19.423], radius: 3.7}
      - {center: [17.85, 26.131, 14.648], radius: 3.7}
      - {center: [15.796, 33.718, 44.028], radius: 3.7}
      - {center: [15.326, 32.313, 39.253], radius: 3.7}
      - {center: [14.856, 30.908, 34.477], radius: 3.7}
      - {center: [14.386, 29.502, 29.702], radius: 3.7}
      - {center: [13.916, 28.097, 24.927], radius: 3.7}
      - {center: [13.446, 26.692, 20.151], radius: 3.7}
      - {center: [12.976, 25.286, 15.376], radius: 3.7}
      - {center: [47.872, 25.559, 43.272], radius: 3.7}
      - {center: [47.402, 24.154, 38.497], radius: 3.7}
      - {center: [46.932, 22.748, 33.721], radius: 3.7}
      - {center: [46.462, 21.343, 28.946], radius: 3.7}
      - {center: [45.992, 19.938, 24.171], radius: 3.7}
      - {center: [45.521, 18.532, 19.395], radius: 3.7}
      - {center: [45.051, 17.127, 14.62], radius: 3.7}
      - {center: [42.998, 24.715, 44.0], radius: 3.7}
      - {center: [42.528, 23.309, 39.225], radius: 3.7}
      - {center: [42.058, 21.904, 34.45], radius: 3.7}
      - {center: [41.588, 20.499, 29.674], radius: 3.7}
      - {center: [41.117, 19.093, 24.899], radius: 3.7}
      - {center: [40.647, 17.688, 20.123], radius: 3.7}
      - {center: [40.177, 16.283, 15.348], radius: 3.7}
      - {center: [38.124, 23.87, 44.729], radius: 3.7}
      - {center: [37.654, 22.465, 39.953], radius: 3.7}
      - {center: [37.184, 21.06, 35.178], radius: 3.7}
      - {center: [35.773, 16.844, 20.852], radius: 3.7}
      - {center: [35.303, 15.438, 16.076], radius: 3.7}
      - {center: [33.25, 23.026, 45.457], radius: 3.7}
      - {center: [32.78, 21.62, 40.681], radius: 3.7}
      - {center: [32.309, 20.215, 35.906], radius: 3.7}
      - {center: [30.429, 14.594, 16.805], radius: 3.7}
      - {center: [28.376, 22.181, 46.185], radius: 3.7}
      - {center: [27.905, 20.776, 41.41], radius: 3.7}
      - {center: [27.435, 19.371, 36.634], radius: 3.7}
      - {center: [26.025, 15.155, 22.308], radius: 3.7}
      - {center: [25.555, 13.749, 17.533], radius: 3.7}
      - {center: [23.501, 21.337, 46.913], radius: 3.7}
      - {center: [23.031, 19.932, 42.138], radius: 3.7}
      - {center: [22.561, 18.526, 37.363], radius: 3.7}
      - {center: [22.091, 17.121, 32.587], radius: 3.7}
      - {center: [21.621, 15.716, 27.812], radius: 3.7}
      - {center: [21.151, 14.31, 23.037], radius: 3.7}
      - {center: [20.681, 12.905, 18.261], radius: 3.7}
      - {center: [18.627, 20.493, 47.642], radius: 3.7}
      - {center: [18.157, 19.087, 42.866], radius: 3.7}
      - {center: [17.687, 17.682, 38.091], radius: 3.7}
      - {center: [17.217, 16.277, 33.316], radius: 3.7}
      - {center: [16.747, 14.871, 28.54], radius: 3.7}
      - {center: [16.277, 13.466, 23.765], radius: 3.7}
      - {center: [15.807, 12.06, 18.99], radius: 3.7}
    oracle: {waypoints: [[26.708, 42.778, 24.582], [31.25, 29.25, 29.75], [31.25, 18.25, 29.75], [33.774, 9.774, 33.6]], planned_length: 35.8226, driven_length: 34.6877, optimal_time: 11.5626, step_limit: 70, oracle_steps: 39, min_clearance: 2.5224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5263, average_visibility: 6.734, dispersion: 1.5448, characteristic_dimension: 9.6117, tortuosity: 1.0254, trap_depth: 0.0, score: 0.2447}
  - name: offset_walls3d-easy-031
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [16.645, 7.611, 33.224], heading: 0.509, pitch: 0.0}
    target: {center: [34.182, 33.457, 43.078], radius: 2.0}
    obstacles:
      - {center: [3.653, 26.211, 36.724], radius: 3.7}
      - {center: [7.074, 25.229, 33.212], radius: 3.7}
      - {center: [10.495, 24.247, 29.7], radius: 3.7}
      - {center: [13.915, 23.265, 26.188], radius: 3.7}
      - {center: [17.336, 22.283, 22.676], radius: 3.7}
      - {center: [20.757, 21.301, 19.164], radius: 3.7}
      - {center: [24.177, 20.319, 15.652], radius: 3.7}
      - {center: [6.129, 23.301, 39.95], radius: 3.7}
      - {center: [9.55, 22.319, 36.438], radius: 3.7}
      - {center: [12.971, 21.337, 32.926], radius: 3.7}
      - {center: [16.392, 20.355, 29.414], radius: 3.7}
      - {center: [19.812, 19.374, 25.901], radius: 3.7}
      - {center: [23.233, 18.392, 22.389], radius: 3.7}
      - {center: [26.654, 17.41, 18.877], radius: 3.7}
      - {center: [8.606, 20.392, 43.175], radius: 3.7}
      - {center: [12.026, 19.41, 39.663], radius: 3.7}
      - {center: [15.447, 18.428, 36.151], radius: 3.7}
      - {center: [18.868, 17.446, 32.639], radius: 3.7}
      - {center: [22.288, 16.464, 29.127], radius: 3.7}
      - {center: [25.709, 15.482, 25.615], radius: 3.7}
      - {center: [29.13, 14.5, 22.103], radius: 3.7}
      - {center: [11.082, 17.482, 46.4], radius: 3.7}
      - {center: [14.502, 16.5, 42.888], radius: 3.7}
      - {center: [28.185, 12.572, 28.84], radius: 3.7}
      - {center: [31.606, 11.59, 25.328], radius: 3.7}
      - {center: [13.558, 14.572, 49.626], radius: 3.7}
      - {center: [16.979, 13.59, 46.113], radius: 3.7}
      - {center: [30.661, 9.663, 32.065], radius: 3.7}
      - {center: [34.082, 8.681, 28.553], radius: 3.7}
      - {center: [19.455, 10.681, 49.339], radius: 3.7}
      - {center: [22.875, 9.699, 45.827], radius: 3.7}
      - {center: [29.717, 7.735, 38.803], radius: 3.7}
      - {center: [33.138, 6.753, 35.291], radius: 3.7}
      - {center: [36.558, 5.771, 31.778], radius: 3.7}
      - {center: [25.352, 6.789, 49.052], radius: 3.7}
      - {center: [28.772, 5.807, 45.54], radius: 3.7}
      - {center: [32.193, 4.825, 42.028], radius: 3.7}
      - {center: [35.614, 3.843, 38.516], radius: 3.7}
      - {center: [39.034, 2.861, 35.004], radius: 3.7}
      - {center: [11.149, 37.259, 40.937], radius: 3.7}
      - {center: [14.57, 36.277, 37.425], radius: 3.7}
      - {center: [17.991, 35.295, 33.912], radius: 3.7}
      - {center: [21.412, 34.313, 30.4], radius: 3.7}
      - {center: [24.832, 33.331, 26.888], radius: 3.7}
      - {center: [28.253, 32.35, 23.376], radius: 3.7}
      - {center: [31.674, 31.368, 19.864], radius: 3.7}
      - {center: [13.626, 34.35, 44.162], radius: 3.7}
      - {center: [17.046, 33.368, 40.65], radius: 3.7}
      - {center: [20.467, 32.386, 37.138], radius: 3.7}
      - {center: [27.308, 30.422, 30.114], radius: 3.7}
      - {center: [30.729, 29.44, 26.602], radius: 3.7}
      - {center: [34.15, 28.458, 23.09], radius: 3.7}
      - {center: [16.102, 31.44, 47.387], radius: 3.7}
      - {center: [19.522, 30.458, 43.875], radius: 3.7}
      - {center: [33.205, 26.53, 29.827], radius: 3.7}
      - {center: [36.626, 25.548, 26.315], radius: 3.7}
      - {center: [21.999, 27.548, 47.1], radius: 3.7}
      - {center: [35.681, 23.621, 33.052], radius: 3.7}
      - {center: [39.102, 22.639, 29.54], radius: 3.7}
      - {center: [27.895, 23.657, 46.814], radius: 3.7}
      - {center: [31.316, 22.675, 43.302], radius: 3.7}
      - {center: [34.737, 21.693, 39.789], radius: 3.7}
      - {center: [38.158, 20.711, 36.277], radius: 3.7}
      - {center: [41.578, 19.729, 32.765], radius: 3.7}
      - {center: [33.792, 19.765, 46.527], radius: 3.7}
      - {center: [37.213, 18.783, 43.015], radius: 3.7}
      - {center: [40.634, 17.801, 39.503], radius: 3.7}
      - {center: [44.054, 16.819, 35.991], radius: 3.7}
      - {center: [36.268, 16.855, 49.752], radius: 3.7}
      - {center: [39.689, 15.873, 46.24], radius: 3.7}
      - {center: [43.11, 14.891, 42.728], radius: 3.7}
      - {center: [46.531, 13.91, 39.216], radius: 3.7}
    oracle: {waypoints: [[16.645, 7.611, 33.224], [25.75, 18.75, 40.25], [25.75, 24.25, 40.25], [27.25, 26.25, 40.25], [28.25, 27.25, 40.25], [34.182, 33.457, 43.078]], planned_length: 34.4645, driven_length: 33.6554, optimal_time: 11.2185, step_limit: 68, oracle_steps: 41, min_clearance: 2.3885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.6743, dispersion: 2.0048, characteristic_dimension: 9.6754, tortuosity: 1.0523, trap_depth: 0.0, score: 0.2596}
  - name: offset_walls3d-easy-032
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 64
    start: {position: [37.741, 27.349, 26.862], heading: 2.175, pitch: 0.0}
    target: {center: [11.223, 43.562, 25.597], radius: 2.0}
    obstacles:
      - {center: [23.606, 19.892, 10.35], radius: 3.7}
      - {center: [26.192, 24.152, 10.755], radius: 3.7}
      - {center: [28.777, 28.413, 11.16], radius: 3.7}
      - {center: [31.363, 32.673, 11.564], radius: 3.7}
      - {center: [33.948, 36.934, 11.969], radius: 3.7}
      - {center: [36.534, 41.194, 12.374], radius: 3.7}
      - {center: [39.119, 45.455, 12.779], radius: 3.7}
      - {center: [23.222, 19.652, 15.33], radius: 3.7}
      - {center: [25.808, 23.912, 15.734], radius: 3.7}
      - {center: [28.393, 28.173, 16.139], radius: 3.7}
      - {center: [33.564, 36.694, 16.949], radius: 3.7}
      - {center: [36.149, 40.954, 17.353], radius: 3.7}
      - {center: [38.735, 45.215, 17.758], radius: 3.7}
      - {center: [22.838, 19.412, 20.309], radius: 3.7}
      - {center: [25.423, 23.672, 20.714], radius: 3.7}
      - {center: [35.765, 40.714, 22.333], radius: 3.7}
      - {center: [38.351, 44.975, 22.737], radius: 3.7}
      - {center: [22.454, 19.172, 25.288], radius: 3.7}
      - {center: [25.039, 23.433, 25.693], radius: 3.7}
      - {center: [35.381, 40.474, 27.312], radius: 3.7}
      - {center: [37.967, 44.735, 27.717], radius: 3.7}
      - {center: [22.07, 18.932, 30.268], radius: 3.7}
      - {center: [24.655, 23.193, 30.673], radius: 3.7}
      - {center: [27.241, 27.453, 31.077], radius: 3.7}
      - {center: [29.826, 31.714, 31.482], radius: 3.7}
      - {center: [32.411, 35.974, 31.887], radius: 3.7}
      - {center: [34.997, 40.234, 32.292], radius: 3.7}
      - {center: [37.582, 44.495, 32.696], radius: 3.7}
      - {center: [21.685, 18.692, 35.247], radius: 3.7}
      - {center: [24.271, 22.953, 35.652], radius: 3.7}
      - {center: [26.856, 27.213, 36.057], radius: 3.7}
      - {center: [29.442, 31.474, 36.462], radius: 3.7}
      - {center: [32.027, 35.734, 36.866], radius: 3.7}
      - {center: [34.613, 39.995, 37.271], radius: 3.7}
      - {center: [37.198, 44.255, 37.676], radius: 3.7}
      - {center: [21.301, 18.452, 40.227], radius: 3.7}
      - {center: [23.887, 22.713, 40.631], radius: 3.7}
      - {center: [26.472, 26.973, 41.036], radius: 3.7}
      - {center: [29.058, 31.234, 41.441], radius: 3.7}
      - {center: [31.643, 35.494, 41.846], radius: 3.7}
      - {center: [34.229, 39.755, 42.25], radius: 3.7}
      - {center: [36.814, 44.015, 42.655], radius: 3.7}
      - {center: [11.672, 27.188, 9.781], radius: 3.7}
      - {center: [14.257, 31.449, 10.186], radius: 3.7}
      - {center: [16.843, 35.709, 10.59], radius: 3.7}
      - {center: [19.428, 39.97, 10.995], radius: 3.7}
      - {center: [22.014, 44.23, 11.4], radius: 3.7}
      - {center: [24.599, 48.491, 11.805], radius: 3.7}
      - {center: [11.288, 26.948, 14.76], radius: 3.7}
      - {center: [13.873, 31.209, 15.165], radius: 3.7}
      - {center: [16.458, 35.469, 15.57], radius: 3.7}
      - {center: [19.044, 39.73, 15.974], radius: 3.7}
      - {center: [21.629, 43.99, 16.379], radius: 3.7}
      - {center: [24.215, 48.251, 16.784], radius: 3.7}
      - {center: [10.903, 26.709, 19.74], radius: 3.7}
      - {center: [13.489, 30.969, 20.144], radius: 3.7}
      - {center: [16.074, 35.229, 20.549], radius: 3.7}
      - {center: [18.66, 39.49, 20.954], radius: 3.7}
      - {center: [21.245, 43.75, 21.359], radius: 3.7}
      - {center: [23.831, 48.011, 21.763], radius: 3.7}
      - {center: [10.519, 26.469, 24.719], radius: 3.7}
      - {center: [13.105, 30.729, 25.124], radius: 3.7}
      - {center: [23.446, 47.771, 26.743], radius: 3.7}
      - {center: [10.135, 26.229, 29.699], radius: 3.7}
      - {center: [12.72, 30.489, 30.103], radius: 3.7}
      - {center: [23.062, 47.531, 31.722], radius: 3.7}
      - {center: [9.751, 25.989, 34.678], radius: 3.7}
      - {center: [12.336, 30.249, 35.083], radius: 3.7}
      - {center: [14.922, 34.51, 35.487], radius: 3.7}
      - {center: [20.093, 43.031, 36.297], radius: 3.7}
      - {center: [22.678, 47.291, 36.702], radius: 3.7}
      - {center: [9.367, 25.749, 39.657], radius: 3.7}
      - {center: [11.952, 30.009, 40.062], radius: 3.7}
      - {center: [14.538, 34.27, 40.467], radius: 3.7}
      - {center: [17.123, 38.53, 40.872], radius: 3.7}
      - {center: [19.708, 42.791, 41.276], radius: 3.7}
      - {center: [22.294, 47.051, 41.681], radius: 3.7}
    oracle: {waypoints: [[37.741, 27.349, 26.862], [31.75, 33.25, 25.75], [29.25, 35.25, 25.75], [18.25, 36.75, 26.75], [15.75, 39.25, 26.75], [11.223, 43.562, 25.597]], planned_length: 32.7236, driven_length: 31.8205, optimal_time: 10.6068, step_limit: 64, oracle_steps: 35, min_clearance: 2.2574, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5093, average_visibility: 6.6567, dispersion: 1.9798, characteristic_dimension: 9.0336, tortuosity: 1.052, trap_depth: 0.0, score: 0.269}
  - name: offset_walls3d-easy-033
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 71
    start: {position: [25.419, 11.948, 22.598], heading: 0.547, pitch: 0.0}
    target: {center: [42.369, 41.916, 26.608], radius: 2.0}
    obstacles:
      - {center: [40.925, 16.085, 5.935], radius: 3.7}
      - {center: [41.574, 15.069, 10.787], radius: 3.7}
      - {center: [42.223, 14.052, 15.64], radius: 3.7}
      - {center: [42.872, 13.036, 20.492], radius: 3.7}
      - {center: [43.521, 12.02, 25.345], radius: 3.7}
      - {center: [44.17, 11.004, 30.197], radius: 3.7}
      - {center: [44.819, 9.988, 35.05], radius: 3.7}
      - {center: [36.612, 18.383, 6.993], radius: 3.7}
      - {center: [37.261, 17.366, 11.845], radius: 3.7}
      - {center: [37.91, 16.35, 16.698], radius: 3.7}
      - {center: [38.559, 15.334, 21.55], radius: 3.7}
      - {center: [39.208, 14.318, 26.403], radius: 3.7}
      - {center: [39.857, 13.302, 31.255], radius: 3.7}
      - {center: [40.506, 12.285, 36.108], radius: 3.7}
      - {center: [32.299, 20.68, 8.051], radius: 3.7}
      - {center: [32.948, 19.664, 12.903], radius: 3.7}
      - {center: [34.895, 16.616, 27.461], radius: 3.7}
      - {center: [35.544, 15.599, 32.313], radius: 3.7}
      - {center: [36.193, 14.583, 37.166], radius: 3.7}
      - {center: [27.987, 22.978, 9.109], radius: 3.7}
      - {center: [30.582, 18.913, 28.519], radius: 3.7}
      - {center: [31.231, 17.897, 33.371], radius: 3.7}
      - {center: [31.88, 16.881, 38.224], radius: 3.7}
      - {center: [23.674, 25.276, 10.167], radius: 3.7}
      - {center: [24.323, 24.26, 15.019], radius: 3.7}
      - {center: [26.269, 21.211, 29.577], radius: 3.7}
      - {center: [26.918, 20.195, 34.429], radius: 3.7}
      - {center: [27.567, 19.179, 39.282], radius: 3.7}
      - {center: [19.361, 27.574, 11.225], radius: 3.7}
      - {center: [20.01, 26.558, 16.077], radius: 3.7}
      - {center: [20.659, 25.541, 20.93], radius: 3.7}
      - {center: [21.308, 24.525, 25.782], radius: 3.7}
      - {center: [21.957, 23.509, 30.635], radius: 3.7}
      - {center: [22.605, 22.493, 35.487], radius: 3.7}
      - {center: [23.254, 21.477, 40.34], radius: 3.7}
      - {center: [15.048, 29.872, 12.283], radius: 3.7}
      - {center: [15.697, 28.855, 17.135], radius: 3.7}
      - {center: [16.346, 27.839, 21.988], radius: 3.7}
      - {center: [16.995, 26.823, 26.84], radius: 3.7}
      - {center: [17.644, 25.807, 31.693], radius: 3.7}
      - {center: [18.293, 24.791, 36.545], radius: 3.7}
      - {center: [18.941, 23.774, 41.398], radius: 3.7}
      - {center: [47.771, 28.189, 7.554], radius: 3.7}
      - {center: [48.42, 27.173, 12.407], radius: 3.7}
      - {center: [49.069, 26.157, 17.259], radius: 3.7}
      - {center: [49.718, 25.14, 22.112], radius: 3.7}
      - {center: [43.458, 30.487, 8.612], radius: 3.7}
      - {center: [44.107, 29.471, 13.465], radius: 3.7}
      - {center: [44.756, 28.454, 18.317], radius: 3.7}
      - {center: [45.405, 27.438, 23.17], radius: 3.7}
      - {center: [46.054, 26.422, 28.022], radius: 3.7}
      - {center: [46.703, 25.406, 32.875], radius: 3.7}
      - {center: [47.352, 24.39, 37.727], radius: 3.7}
      - {center: [39.145, 32.785, 9.67], radius: 3.7}
      - {center: [39.794, 31.768, 14.523], radius: 3.7}
      - {center: [40.443, 30.752, 19.375], radius: 3.7}
      - {center: [42.39, 27.704, 33.933], radius: 3.7}
      - {center: [43.039, 26.687, 38.785], radius: 3.7}
      - {center: [34.833, 35.082, 10.728], radius: 3.7}
      - {center: [35.482, 34.066, 15.581], radius: 3.7}
      - {center: [36.13, 33.05, 20.433], radius: 3.7}
      - {center: [38.726, 28.985, 39.843], radius: 3.7}
      - {center: [30.52, 37.38, 11.786], radius: 3.7}
      - {center: [31.169, 36.364, 16.639], radius: 3.7}
      - {center: [31.818, 35.348, 21.491], radius: 3.7}
      - {center: [33.764, 32.299, 36.048], radius: 3.7}
      - {center: [34.413, 31.283, 40.901], radius: 3.7}
      - {center: [26.207, 39.678, 12.844], radius: 3.7}
      - {center: [26.856, 38.662, 17.697], radius: 3.7}
      - {center: [27.505, 37.646, 22.549], radius: 3.7}
      - {center: [28.154, 36.629, 27.402], radius: 3.7}
      - {center: [28.803, 35.613, 32.254], radius: 3.7}
      - {center: [29.451, 34.597, 37.106], radius: 3.7}
      - {center: [30.1, 33.581, 41.959], radius: 3.7}
      - {center: [21.894, 41.976, 13.902], radius: 3.7}
      - {center: [22.543, 40.96, 18.755], radius: 3.7}
      - {center: [23.192, 39.943, 23.607], radius: 3.7}
      - {center: [23.841, 38.927, 28.459], radius: 3.7}
      - {center: [24.49, 37.911, 33.312], radius: 3.7}
      - {center: [25.139, 36.895, 38.164], radius: 3.7}
      - {center: [25.788, 35.879, 43.017], radius: 3.7}
    oracle: {waypoints: [[25.419, 11.948, 22.598], [27.75, 20.75, 23.25], [29.75, 22.75, 23.25], [39.75, 32.75, 26.75], [42.369, 41.916, 26.608]], planned_length: 36.0598, driven_length: 35.2573, optimal_time: 11.7524, step_limit: 71, oracle_steps: 39, min_clearance: 2.339, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.519, average_visibility: 6.7253, dispersion: 1.4886, characteristic_dimension: 9.5994, tortuosity: 1.0403, trap_depth: 0.0, score: 0.2465}
  - name: offset_walls3d-easy-034
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [5.21, 17.433, 31.804], heading: 0.203, pitch: 0.0}
    target: {center: [33.106, 8.73, 22.233], radius: 2.0}
    obstacles:
      - {center: [10.803, 1.478, 35.235], radius: 3.7}
      - {center: [12.782, 3.096, 39.532], radius: 3.7}
      - {center: [14.762, 4.714, 43.829], radius: 3.7}
      - {center: [16.741, 6.332, 48.127], radius: 3.7}
      - {center: [5.579, 1.138, 20.316], radius: 3.7}
      - {center: [7.558, 2.756, 24.613], radius: 3.7}
      - {center: [9.537, 4.374, 28.91], radius: 3.7}
      - {center: [13.495, 7.61, 37.504], radius: 3.7}
      - {center: [15.474, 9.228, 41.801], radius: 3.7}
      - {center: [17.453, 10.846, 46.099], radius: 3.7}
      - {center: [6.291, 5.653, 18.288], radius: 3.7}
      - {center: [8.27, 7.271, 22.585], radius: 3.7}
      - {center: [16.187, 13.743, 39.774], radius: 3.7}
      - {center: [18.166, 15.361, 44.071], radius: 3.7}
      - {center: [7.004, 10.167, 16.26], radius: 3.7}
      - {center: [8.983, 11.785, 20.557], radius: 3.7}
      - {center: [16.899, 18.257, 37.746], radius: 3.7}
      - {center: [18.878, 19.875, 42.043], radius: 3.7}
      - {center: [7.716, 14.682, 14.232], radius: 3.7}
      - {center: [9.695, 16.3, 18.529], radius: 3.7}
      - {center: [11.675, 17.918, 22.826], radius: 3.7}
      - {center: [13.654, 19.536, 27.123], radius: 3.7}
      - {center: [15.633, 21.154, 31.42], radius: 3.7}
      - {center: [17.612, 22.772, 35.718], radius: 3.7}
      - {center: [19.591, 24.39, 40.015], radius: 3.7}
      - {center: [8.429, 19.196, 12.204], radius: 3.7}
      - {center: [10.408, 20.814, 16.501], radius: 3.7}
      - {center: [12.387, 22.432, 20.798], radius: 3.7}
      - {center: [14.366, 24.05, 25.095], radius: 3.7}
      - {center: [16.345, 25.668, 29.392], radius: 3.7}
      - {center: [18.325, 27.286, 33.69], radius: 3.7}
      - {center: [20.304, 28.904, 37.987], radius: 3.7}
      - {center: [9.142, 23.71, 10.176], radius: 3.7}
      - {center: [11.121, 25.328, 14.473], radius: 3.7}
      - {center: [13.1, 26.946, 18.77], radius: 3.7}
      - {center: [15.079, 28.564, 23.067], radius: 3.7}
      - {center: [17.058, 30.182, 27.364], radius: 3.7}
      - {center: [19.037, 31.8, 31.662], radius: 3.7}
      - {center: [21.016, 33.418, 35.959], radius: 3.7}
      - {center: [27.462, 0.752, 39.472], radius: 3.7}
      - {center: [29.442, 2.37, 43.769], radius: 3.7}
      - {center: [22.238, 0.412, 24.553], radius: 3.7}
      - {center: [24.217, 2.03, 28.85], radius: 3.7}
      - {center: [26.196, 3.648, 33.147], radius: 3.7}
      - {center: [28.175, 5.266, 37.444], radius: 3.7}
      - {center: [30.154, 6.884, 41.741], radius: 3.7}
      - {center: [18.992, 1.69, 13.93], radius: 3.7}
      - {center: [20.971, 3.308, 18.227], radius: 3.7}
      - {center: [22.95, 4.926, 22.525], radius: 3.7}
      - {center: [24.929, 6.544, 26.822], radius: 3.7}
      - {center: [26.908, 8.162, 31.119], radius: 3.7}
      - {center: [28.888, 9.78, 35.416], radius: 3.7}
      - {center: [30.867, 11.398, 39.713], radius: 3.7}
      - {center: [19.705, 6.205, 11.902], radius: 3.7}
      - {center: [21.684, 7.823, 16.199], radius: 3.7}
      - {center: [29.6, 14.295, 33.388], radius: 3.7}
      - {center: [31.579, 15.913, 37.685], radius: 3.7}
      - {center: [20.417, 10.719, 9.874], radius: 3.7}
      - {center: [22.396, 12.337, 14.171], radius: 3.7}
      - {center: [30.313, 18.809, 31.36], radius: 3.7}
      - {center: [32.292, 20.427, 35.657], radius: 3.7}
      - {center: [21.13, 15.234, 7.846], radius: 3.7}
      - {center: [23.109, 16.852, 12.143], radius: 3.7}
      - {center: [25.088, 18.469, 16.441], radius: 3.7}
      - {center: [29.046, 21.705, 25.035], radius: 3.7}
      - {center: [31.025, 23.323, 29.332], radius: 3.7}
      - {center: [33.004, 24.941, 33.629], radius: 3.7}
      - {center: [21.842, 19.748, 5.818], radius: 3.7}
      - {center: [23.821, 21.366, 10.115], radius: 3.7}
      - {center: [25.801, 22.984, 14.413], radius: 3.7}
      - {center: [27.78, 24.602, 18.71], radius: 3.7}
      - {center: [29.759, 26.22, 23.007], radius: 3.7}
      - {center: [31.738, 27.838, 27.304], radius: 3.7}
      - {center: [33.717, 29.456, 31.601], radius: 3.7}
    oracle: {waypoints: [[5.21, 17.433, 31.804], [11.75, 12.75, 26.75], [26.75, 12.75, 26.25], [33.106, 8.73, 22.233]], planned_length: 33.0342, driven_length: 32.0237, optimal_time: 10.6746, step_limit: 65, oracle_steps: 40, min_clearance: 2.4722, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5274, average_visibility: 6.5878, dispersion: 2.3682, characteristic_dimension: 8.7207, tortuosity: 1.0743, trap_depth: 0.0, score: 0.2862}
  - name: offset_walls3d-easy-035
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 66
    start: {position: [18.395, 5.744, 31.376], heading: 2.143, pitch: 0.0}
    target: {center: [14.265, 38.079, 30.129], radius: 2.0}
    obstacles:
      - {center: [36.52, 18.813, 39.004], radius: 3.7}
      - {center: [31.937, 18.302, 40.936], radius: 3.7}
      - {center: [27.355, 17.791, 42.869], radius: 3.7}
      - {center: [22.772, 17.28, 44.802], radius: 3.7}
      - {center: [18.189, 16.77, 46.735], radius: 3.7}
      - {center: [13.606, 16.259, 48.668], radius: 3.7}
      - {center: [34.624, 18.393, 34.396], radius: 3.7}
      - {center: [30.041, 17.882, 36.329], radius: 3.7}
      - {center: [25.458, 17.371, 38.262], radius: 3.7}
      - {center: [16.292, 16.35, 42.128], radius: 3.7}
      - {center: [11.709, 15.839, 44.06], radius: 3.7}
      - {center: [7.126, 15.328, 45.993], radius: 3.7}
      - {center: [32.728, 17.973, 29.789], radius: 3.7}
      - {center: [28.145, 17.462, 31.722], radius: 3.7}
      - {center: [9.813, 15.419, 39.453], radius: 3.7}
      - {center: [5.23, 14.908, 41.386], radius: 3.7}
      - {center: [30.831, 17.553, 25.182], radius: 3.7}
      - {center: [26.249, 17.042, 27.114], radius: 3.7}
      - {center: [7.917, 14.999, 34.846], radius: 3.7}
      - {center: [3.334, 14.488, 36.779], radius: 3.7}
      - {center: [28.935, 17.133, 20.574], radius: 3.7}
      - {center: [24.352, 16.622, 22.507], radius: 3.7}
      - {center: [19.769, 16.111, 24.44], radius: 3.7}
      - {center: [15.186, 15.601, 26.373], radius: 3.7}
      - {center: [10.603, 15.09, 28.306], radius: 3.7}
      - {center: [6.02, 14.579, 30.238], radius: 3.7}
      - {center: [1.438, 14.068, 32.171], radius: 3.7}
      - {center: [27.039, 16.713, 15.967], radius: 3.7}
      - {center: [22.456, 16.202, 17.9], radius: 3.7}
      - {center: [17.873, 15.691, 19.832], radius: 3.7}
      - {center: [13.29, 15.181, 21.765], radius: 3.7}
      - {center: [8.707, 14.67, 23.698], radius: 3.7}
      - {center: [4.124, 14.159, 25.631], radius: 3.7}
      - {center: [25.142, 16.293, 11.359], radius: 3.7}
      - {center: [20.56, 15.782, 13.292], radius: 3.7}
      - {center: [15.977, 15.271, 15.225], radius: 3.7}
      - {center: [11.394, 14.761, 17.158], radius: 3.7}
      - {center: [6.811, 14.25, 19.091], radius: 3.7}
      - {center: [2.228, 13.739, 21.024], radius: 3.7}
      - {center: [34.748, 32.69, 38.468], radius: 3.7}
      - {center: [30.165, 32.179, 40.401], radius: 3.7}
      - {center: [25.582, 31.668, 42.334], radius: 3.7}
      - {center: [20.999, 31.157, 44.267], radius: 3.7}
      - {center: [16.416, 30.647, 46.2], radius: 3.7}
      - {center: [11.833, 30.136, 48.132], radius: 3.7}
      - {center: [32.852, 32.27, 33.861], radius: 3.7}
      - {center: [28.269, 31.759, 35.794], radius: 3.7}
      - {center: [23.686, 31.248, 37.727], radius: 3.7}
      - {center: [19.103, 30.737, 39.659], radius: 3.7}
      - {center: [14.52, 30.227, 41.592], radius: 3.7}
      - {center: [9.937, 29.716, 43.525], radius: 3.7}
      - {center: [5.354, 29.205, 45.458], radius: 3.7}
      - {center: [30.955, 31.85, 29.254], radius: 3.7}
      - {center: [26.372, 31.339, 31.186], radius: 3.7}
      - {center: [21.79, 30.828, 33.119], radius: 3.7}
      - {center: [17.207, 30.318, 35.052], radius: 3.7}
      - {center: [12.624, 29.807, 36.985], radius: 3.7}
      - {center: [8.041, 29.296, 38.918], radius: 3.7}
      - {center: [3.458, 28.785, 40.851], radius: 3.7}
      - {center: [29.059, 31.43, 24.646], radius: 3.7}
      - {center: [24.476, 30.919, 26.579], radius: 3.7}
      - {center: [6.144, 28.876, 34.31], radius: 3.7}
      - {center: [1.561, 28.365, 36.243], radius: 3.7}
      - {center: [27.163, 31.01, 20.039], radius: 3.7}
      - {center: [22.58, 30.499, 21.972], radius: 3.7}
      - {center: [4.248, 28.456, 29.703], radius: 3.7}
      - {center: [25.266, 30.59, 15.431], radius: 3.7}
      - {center: [20.683, 30.079, 17.364], radius: 3.7}
      - {center: [16.101, 29.568, 19.297], radius: 3.7}
      - {center: [6.935, 28.547, 23.163], radius: 3.7}
      - {center: [2.352, 28.036, 25.096], radius: 3.7}
      - {center: [23.37, 30.17, 10.824], radius: 3.7}
      - {center: [18.787, 29.659, 12.757], radius: 3.7}
      - {center: [14.204, 29.149, 14.69], radius: 3.7}
      - {center: [9.621, 28.638, 16.623], radius: 3.7}
      - {center: [5.038, 28.127, 18.555], radius: 3.7}
      - {center: [0.455, 27.616, 20.488], radius: 3.7}
    oracle: {waypoints: [[18.395, 5.744, 31.376], [17.25, 15.75, 32.25], [17.25, 18.25, 32.25], [13.75, 29.25, 29.75], [14.265, 38.079, 30.129]], planned_length: 33.2723, driven_length: 32.673, optimal_time: 10.891, step_limit: 66, oracle_steps: 35, min_clearance: 2.5251, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5164, average_visibility: 6.7288, dispersion: 2.0494, characteristic_dimension: 8.7354, tortuosity: 1.0199, trap_depth: 0.0, score: 0.268}
  - name: offset_walls3d-easy-036
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 61
    start: {position: [5.54, 11.579, 17.613], heading: 0.398, pitch: 0.0}
    target: {center: [25.017, 36.385, 13.719], radius: 2.0}
    obstacles:
      - {center: [10.283, 16.042, 0.916], radius: 3.7}
      - {center: [14.072, 13.358, 2.773], radius: 3.7}
      - {center: [17.86, 10.675, 4.629], radius: 3.7}
      - {center: [21.649, 7.992, 6.485], radius: 3.7}
      - {center: [25.438, 5.308, 8.342], radius: 3.7}
      - {center: [1.585, 23.01, 1.806], radius: 3.7}
      - {center: [5.374, 20.327, 3.662], radius: 3.7}
      - {center: [9.163, 17.644, 5.518], radius: 3.7}
      - {center: [12.951, 14.96, 7.375], radius: 3.7}
      - {center: [16.74, 12.277, 9.231], radius: 3.7}
      - {center: [20.529, 9.594, 11.087], radius: 3.7}
      - {center: [24.317, 6.91, 12.944], radius: 3.7}
      - {center: [0.465, 24.612, 6.408], radius: 3.7}
      - {center: [4.254, 21.929, 8.264], radius: 3.7}
      - {center: [8.043, 19.246, 10.12], radius: 3.7}
      - {center: [19.409, 11.196, 15.689], radius: 3.7}
      - {center: [23.197, 8.512, 17.546], radius: 3.7}
      - {center: [3.134, 23.531, 12.866], radius: 3.7}
      - {center: [18.288, 12.798, 20.291], radius: 3.7}
      - {center: [22.077, 10.114, 22.148], radius: 3.7}
      - {center: [2.013, 25.133, 17.468], radius: 3.7}
      - {center: [5.802, 22.45, 19.325], radius: 3.7}
      - {center: [17.168, 14.4, 24.893], radius: 3.7}
      - {center: [20.957, 11.716, 26.75], radius: 3.7}
      - {center: [0.893, 26.735, 22.07], radius: 3.7}
      - {center: [4.682, 24.052, 23.927], radius: 3.7}
      - {center: [8.471, 21.368, 25.783], radius: 3.7}
      - {center: [12.259, 18.685, 27.639], radius: 3.7}
      - {center: [16.048, 16.002, 29.495], radius: 3.7}
      - {center: [19.837, 13.318, 31.352], radius: 3.7}
      - {center: [3.562, 25.654, 28.529], radius: 3.7}
      - {center: [7.35, 22.97, 30.385], radius: 3.7}
      - {center: [11.139, 20.287, 32.241], radius: 3.7}
      - {center: [14.928, 17.604, 34.098], radius: 3.7}
      - {center: [18.716, 14.92, 35.954], radius: 3.7}
      - {center: [22.652, 24.287, 1.057], radius: 3.7}
      - {center: [26.441, 21.603, 2.913], radius: 3.7}
      - {center: [30.23, 18.92, 4.77], radius: 3.7}
      - {center: [34.018, 16.237, 6.626], radius: 3.7}
      - {center: [10.166, 33.939, 0.09], radius: 3.7}
      - {center: [13.955, 31.255, 1.947], radius: 3.7}
      - {center: [17.743, 28.572, 3.803], radius: 3.7}
      - {center: [21.532, 25.889, 5.659], radius: 3.7}
      - {center: [25.321, 23.205, 7.515], radius: 3.7}
      - {center: [29.109, 20.522, 9.372], radius: 3.7}
      - {center: [32.898, 17.839, 11.228], radius: 3.7}
      - {center: [9.046, 35.541, 4.692], radius: 3.7}
      - {center: [12.834, 32.857, 6.549], radius: 3.7}
      - {center: [24.2, 24.807, 12.117], radius: 3.7}
      - {center: [27.989, 22.124, 13.974], radius: 3.7}
      - {center: [31.778, 19.441, 15.83], radius: 3.7}
      - {center: [7.926, 37.143, 9.294], radius: 3.7}
      - {center: [11.714, 34.459, 11.151], radius: 3.7}
      - {center: [26.869, 23.726, 18.576], radius: 3.7}
      - {center: [30.658, 21.043, 20.432], radius: 3.7}
      - {center: [6.805, 38.745, 13.896], radius: 3.7}
      - {center: [10.594, 36.061, 15.753], radius: 3.7}
      - {center: [21.96, 28.011, 21.322], radius: 3.7}
      - {center: [25.749, 25.328, 23.178], radius: 3.7}
      - {center: [29.537, 22.645, 25.034], radius: 3.7}
      - {center: [5.685, 40.347, 18.498], radius: 3.7}
      - {center: [9.474, 37.663, 20.355], radius: 3.7}
      - {center: [13.262, 34.98, 22.211], radius: 3.7}
      - {center: [17.051, 32.297, 24.067], radius: 3.7}
      - {center: [20.84, 29.613, 25.924], radius: 3.7}
      - {center: [24.628, 26.93, 27.78], radius: 3.7}
      - {center: [28.417, 24.247, 29.636], radius: 3.7}
      - {center: [4.565, 41.949, 23.1], radius: 3.7}
      - {center: [8.354, 39.265, 24.957], radius: 3.7}
      - {center: [12.142, 36.582, 26.813], radius: 3.7}
      - {center: [15.931, 33.899, 28.669], radius: 3.7}
      - {center: [19.72, 31.215, 30.526], radius: 3.7}
      - {center: [23.508, 28.532, 32.382], radius: 3.7}
      - {center: [27.297, 25.849, 34.238], radius: 3.7}
    oracle: {waypoints: [[5.54, 11.579, 17.613], [25.017, 36.385, 13.719]], planned_length: 31.7782, driven_length: 30.0554, optimal_time: 10.0185, step_limit: 61, oracle_steps: 31, min_clearance: 3.0198, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3711, average_visibility: 6.7852, dispersion: 2.1499, characteristic_dimension: 10.426, tortuosity: 1.0, trap_depth: 0.0, score: 0.214}
  - name: offset_walls3d-easy-037
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 70
    start: {position: [31.934, 38.842, 21.052], heading: -1.92, pitch: 0.0}
    target: {center: [10.912, 10.407, 16.235], radius: 2.0}
    obstacles:
      - {center: [11.389, 43.269, 10.668], radius: 3.7}
      - {center: [12.355, 41.764, 15.337], radius: 3.7}
      - {center: [13.322, 40.259, 20.006], radius: 3.7}
      - {center: [14.288, 38.753, 24.675], radius: 3.7}
      - {center: [15.255, 37.248, 29.344], radius: 3.7}
      - {center: [16.221, 35.742, 34.013], radius: 3.7}
      - {center: [17.187, 34.237, 38.682], radius: 3.7}
      - {center: [15.312, 40.649, 9.011], radius: 3.7}
      - {center: [16.279, 39.144, 13.681], radius: 3.7}
      - {center: [17.245, 37.639, 18.35], radius: 3.7}
      - {center: [18.211, 36.133, 23.019], radius: 3.7}
      - {center: [19.178, 34.628, 27.688], radius: 3.7}
      - {center: [20.144, 33.123, 32.357], radius: 3.7}
      - {center: [21.111, 31.617, 37.026], radius: 3.7}
      - {center: [19.235, 38.03, 7.355], radius: 3.7}
      - {center: [20.202, 36.524, 12.024], radius: 3.7}
      - {center: [21.168, 35.019, 16.693], radius: 3.7}
      - {center: [24.067, 30.503, 30.7], radius: 3.7}
      - {center: [25.034, 28.997, 35.369], radius: 3.7}
      - {center: [23.159, 35.41, 5.698], radius: 3.7}
      - {center: [24.125, 33.904, 10.367], radius: 3.7}
      - {center: [25.091, 32.399, 15.036], radius: 3.7}
      - {center: [28.957, 26.378, 33.712], radius: 3.7}
      - {center: [27.082, 32.79, 4.041], radius: 3.7}
      - {center: [28.048, 31.285, 8.71], radius: 3.7}
      - {center: [29.015, 29.779, 13.379], radius: 3.7}
      - {center: [31.914, 25.263, 27.386], radius: 3.7}
      - {center: [32.88, 23.758, 32.055], radius: 3.7}
      - {center: [31.005, 30.17, 2.385], radius: 3.7}
      - {center: [31.971, 28.665, 7.054], radius: 3.7}
      - {center: [32.938, 27.159, 11.723], radius: 3.7}
      - {center: [33.904, 25.654, 16.392], radius: 3.7}
      - {center: [34.871, 24.149, 21.061], radius: 3.7}
      - {center: [35.837, 22.643, 25.73], radius: 3.7}
      - {center: [36.804, 21.138, 30.399], radius: 3.7}
      - {center: [34.928, 27.55, 0.728], radius: 3.7}
      - {center: [35.895, 26.045, 5.397], radius: 3.7}
      - {center: [36.861, 24.54, 10.066], radius: 3.7}
      - {center: [37.828, 23.034, 14.735], radius: 3.7}
      - {center: [38.794, 21.529, 19.404], radius: 3.7}
      - {center: [39.76, 20.024, 24.073], radius: 3.7}
      - {center: [40.727, 18.518, 28.742], radius: 3.7}
      - {center: [3.142, 32.115, 8.779], radius: 3.7}
      - {center: [4.109, 30.609, 13.448], radius: 3.7}
      - {center: [5.075, 29.104, 18.117], radius: 3.7}
      - {center: [6.042, 27.599, 22.786], radius: 3.7}
      - {center: [7.008, 26.093, 27.455], radius: 3.7}
      - {center: [7.974, 24.588, 32.124], radius: 3.7}
      - {center: [8.941, 23.082, 36.793], radius: 3.7}
      - {center: [7.066, 29.495, 7.122], radius: 3.7}
      - {center: [8.032, 27.99, 11.791], radius: 3.7}
      - {center: [8.998, 26.484, 16.46], radius: 3.7}
      - {center: [9.965, 24.979, 21.129], radius: 3.7}
      - {center: [10.931, 23.473, 25.798], radius: 3.7}
      - {center: [11.898, 21.968, 30.467], radius: 3.7}
      - {center: [12.864, 20.463, 35.136], radius: 3.7}
      - {center: [10.989, 26.875, 5.465], radius: 3.7}
      - {center: [11.955, 25.37, 10.134], radius: 3.7}
      - {center: [14.854, 20.854, 24.141], radius: 3.7}
      - {center: [15.821, 19.348, 28.81], radius: 3.7}
      - {center: [16.787, 17.843, 33.479], radius: 3.7}
      - {center: [14.912, 24.255, 3.809], radius: 3.7}
      - {center: [18.778, 18.234, 22.485], radius: 3.7}
      - {center: [19.744, 16.728, 27.154], radius: 3.7}
      - {center: [20.711, 15.223, 31.823], radius: 3.7}
      - {center: [18.835, 21.635, 2.152], radius: 3.7}
      - {center: [19.802, 20.13, 6.821], radius: 3.7}
      - {center: [22.701, 15.614, 20.828], radius: 3.7}
      - {center: [23.667, 14.109, 25.497], radius: 3.7}
      - {center: [24.634, 12.603, 30.166], radius: 3.7}
      - {center: [22.758, 19.016, 0.495], radius: 3.7}
      - {center: [23.725, 17.51, 5.164], radius: 3.7}
      - {center: [24.691, 16.005, 9.833], radius: 3.7}
      - {center: [25.658, 14.5, 14.502], radius: 3.7}
      - {center: [26.624, 12.994, 19.171], radius: 3.7}
      - {center: [27.591, 11.489, 23.84], radius: 3.7}
      - {center: [28.557, 9.983, 28.509], radius: 3.7}
      - {center: [27.648, 14.89, 3.507], radius: 3.7}
      - {center: [28.615, 13.385, 8.176], radius: 3.7}
      - {center: [29.581, 11.88, 12.845], radius: 3.7}
      - {center: [30.547, 10.374, 17.514], radius: 3.7}
      - {center: [31.514, 8.869, 22.183], radius: 3.7}
      - {center: [32.48, 7.364, 26.852], radius: 3.7}
    oracle: {waypoints: [[31.934, 38.842, 21.052], [28.25, 29.75, 19.75], [26.75, 28.25, 19.75], [18.25, 19.75, 16.25], [10.912, 10.407, 16.235]], planned_length: 36.4175, driven_length: 34.8909, optimal_time: 11.6303, step_limit: 70, oracle_steps: 37, min_clearance: 2.5038, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.53, average_visibility: 6.7227, dispersion: 1.8095, characteristic_dimension: 8.9631, tortuosity: 1.0204, trap_depth: 0.0, score: 0.2594}
  - name: offset_walls3d-easy-038
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 64
    start: {position: [22.151, 8.454, 14.299], heading: 2.561, pitch: 0.0}
    target: {center: [8.05, 35.913, 11.218], radius: 2.0}
    obstacles:
      - {center: [35.981, 26.072, 7.351], radius: 3.7}
      - {center: [33.652, 25.366, 11.718], radius: 3.7}
      - {center: [31.323, 24.66, 16.086], radius: 3.7}
      - {center: [28.994, 23.954, 20.454], radius: 3.7}
      - {center: [26.665, 23.248, 24.821], radius: 3.7}
      - {center: [24.336, 22.542, 29.189], radius: 3.7}
      - {center: [22.007, 21.836, 33.557], radius: 3.7}
      - {center: [32.185, 23.855, 4.968], radius: 3.7}
      - {center: [29.856, 23.149, 9.336], radius: 3.7}
      - {center: [27.527, 22.443, 13.704], radius: 3.7}
      - {center: [25.198, 21.737, 18.071], radius: 3.7}
      - {center: [22.869, 21.031, 22.439], radius: 3.7}
      - {center: [20.54, 20.325, 26.807], radius: 3.7}
      - {center: [18.211, 19.619, 31.174], radius: 3.7}
      - {center: [28.389, 21.638, 2.586], radius: 3.7}
      - {center: [26.06, 20.933, 6.953], radius: 3.7}
      - {center: [23.731, 20.227, 11.321], radius: 3.7}
      - {center: [21.402, 19.521, 15.689], radius: 3.7}
      - {center: [19.073, 18.815, 20.056], radius: 3.7}
      - {center: [16.744, 18.109, 24.424], radius: 3.7}
      - {center: [14.415, 17.403, 28.792], radius: 3.7}
      - {center: [24.593, 19.422, 0.203], radius: 3.7}
      - {center: [22.264, 18.716, 4.571], radius: 3.7}
      - {center: [12.948, 15.892, 22.041], radius: 3.7}
      - {center: [10.619, 15.186, 26.409], radius: 3.7}
      - {center: [18.468, 16.499, 2.188], radius: 3.7}
      - {center: [9.152, 13.675, 19.659], radius: 3.7}
      - {center: [6.823, 12.969, 24.027], radius: 3.7}
      - {center: [12.343, 13.576, 4.173], radius: 3.7}
      - {center: [7.685, 12.165, 12.909], radius: 3.7}
      - {center: [5.356, 11.459, 17.276], radius: 3.7}
      - {center: [3.027, 10.753, 21.644], radius: 3.7}
      - {center: [8.547, 11.36, 1.791], radius: 3.7}
      - {center: [6.218, 10.654, 6.158], radius: 3.7}
      - {center: [3.889, 9.948, 10.526], radius: 3.7}
      - {center: [1.56, 9.242, 14.894], radius: 3.7}
      - {center: [29.618, 38.464, 5.96], radius: 3.7}
      - {center: [27.289, 37.758, 10.328], radius: 3.7}
      - {center: [24.959, 37.052, 14.696], radius: 3.7}
      - {center: [22.63, 36.346, 19.063], radius: 3.7}
      - {center: [20.301, 35.64, 23.431], radius: 3.7}
      - {center: [17.972, 34.934, 27.799], radius: 3.7}
      - {center: [15.643, 34.228, 32.166], radius: 3.7}
      - {center: [25.822, 36.247, 3.578], radius: 3.7}
      - {center: [23.493, 35.542, 7.945], radius: 3.7}
      - {center: [21.163, 34.836, 12.313], radius: 3.7}
      - {center: [16.505, 33.424, 21.048], radius: 3.7}
      - {center: [14.176, 32.718, 25.416], radius: 3.7}
      - {center: [11.847, 32.012, 29.784], radius: 3.7}
      - {center: [22.026, 34.031, 1.195], radius: 3.7}
      - {center: [19.697, 33.325, 5.563], radius: 3.7}
      - {center: [10.38, 30.501, 23.033], radius: 3.7}
      - {center: [8.051, 29.795, 27.401], radius: 3.7}
      - {center: [15.901, 31.108, 3.18], radius: 3.7}
      - {center: [6.584, 28.284, 20.651], radius: 3.7}
      - {center: [4.255, 27.578, 25.019], radius: 3.7}
      - {center: [12.105, 28.891, 0.798], radius: 3.7}
      - {center: [9.775, 28.185, 5.165], radius: 3.7}
      - {center: [7.446, 27.48, 9.533], radius: 3.7}
      - {center: [5.117, 26.774, 13.901], radius: 3.7}
      - {center: [2.788, 26.068, 18.268], radius: 3.7}
      - {center: [0.459, 25.362, 22.636], radius: 3.7}
      - {center: [5.979, 25.969, 2.783], radius: 3.7}
      - {center: [3.65, 25.263, 7.15], radius: 3.7}
      - {center: [1.321, 24.557, 11.518], radius: 3.7}
      - {center: [2.183, 23.752, 0.4], radius: 3.7}
    oracle: {waypoints: [[22.151, 8.454, 14.299], [13.75, 21.25, 11.25], [13.75, 28.75, 11.25], [12.25, 31.25, 11.25], [8.05, 35.913, 11.218]], planned_length: 32.2992, driven_length: 31.7628, optimal_time: 10.5876, step_limit: 64, oracle_steps: 35, min_clearance: 2.3352, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5981, average_visibility: 6.6891, dispersion: 2.0407, characteristic_dimension: 8.8442, tortuosity: 1.0412, trap_depth: 0.0, score: 0.268}
  - name: offset_walls3d-easy-039
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 69
    start: {position: [12.908, 6.005, 23.013], heading: 1.008, pitch: 0.0}
    target: {center: [22.148, 40.297, 22.922], radius: 2.0}
    obstacles:
      - {center: [0.196, 22.25, 36.313], radius: 3.7}
      - {center: [0.703, 22.1, 31.341], radius: 3.7}
      - {center: [1.209, 21.95, 26.369], radius: 3.7}
      - {center: [1.716, 21.801, 21.397], radius: 3.7}
      - {center: [2.222, 21.651, 16.425], radius: 3.7}
      - {center: [2.729, 21.501, 11.453], radius: 3.7}
      - {center: [3.235, 21.352, 6.481], radius: 3.7}
      - {center: [4.998, 20.957, 36.841], radius: 3.7}
      - {center: [5.504, 20.808, 31.869], radius: 3.7}
      - {center: [6.011, 20.658, 26.897], radius: 3.7}
      - {center: [6.517, 20.508, 21.925], radius: 3.7}
      - {center: [7.024, 20.359, 16.953], radius: 3.7}
      - {center: [7.53, 20.209, 11.981], radius: 3.7}
      - {center: [8.037, 20.059, 7.009], radius: 3.7}
      - {center: [9.799, 19.665, 37.369], radius: 3.7}
      - {center: [10.305, 19.515, 32.397], radius: 3.7}
      - {center: [11.825, 19.066, 17.481], radius: 3.7}
      - {center: [12.331, 18.917, 12.509], radius: 3.7}
      - {center: [12.838, 18.767, 7.537], radius: 3.7}
      - {center: [14.6, 18.373, 37.897], radius: 3.7}
      - {center: [15.106, 18.223, 32.925], radius: 3.7}
      - {center: [17.132, 17.624, 13.037], radius: 3.7}
      - {center: [17.639, 17.475, 8.065], radius: 3.7}
      - {center: [19.401, 17.08, 38.425], radius: 3.7}
      - {center: [19.908, 16.931, 33.453], radius: 3.7}
      - {center: [21.427, 16.482, 18.537], radius: 3.7}
      - {center: [21.934, 16.332, 13.565], radius: 3.7}
      - {center: [22.44, 16.182, 8.593], radius: 3.7}
      - {center: [24.202, 15.788, 38.953], radius: 3.7}
      - {center: [24.709, 15.638, 33.981], radius: 3.7}
      - {center: [25.215, 15.489, 29.009], radius: 3.7}
      - {center: [25.722, 15.339, 24.037], radius: 3.7}
      - {center: [26.228, 15.189, 19.065], radius: 3.7}
      - {center: [26.735, 15.04, 14.093], radius: 3.7}
      - {center: [27.241, 14.89, 9.121], radius: 3.7}
      - {center: [29.003, 14.495, 39.481], radius: 3.7}
      - {center: [29.51, 14.346, 34.509], radius: 3.7}
      - {center: [30.016, 14.196, 29.537], radius: 3.7}
      - {center: [30.523, 14.047, 24.565], radius: 3.7}
      - {center: [31.029, 13.897, 19.593], radius: 3.7}
      - {center: [31.536, 13.747, 14.621], radius: 3.7}
      - {center: [32.042, 13.598, 9.649], radius: 3.7}
      - {center: [3.839, 35.767, 36.278], radius: 3.7}
      - {center: [4.345, 35.618, 31.306], radius: 3.7}
      - {center: [4.852, 35.468, 26.334], radius: 3.7}
      - {center: [5.358, 35.318, 21.362], radius: 3.7}
      - {center: [5.865, 35.169, 16.39], radius: 3.7}
      - {center: [6.371, 35.019, 11.418], radius: 3.7}
      - {center: [6.878, 34.87, 6.445], radius: 3.7}
      - {center: [8.64, 34.475, 36.806], radius: 3.7}
      - {center: [9.147, 34.325, 31.834], radius: 3.7}
      - {center: [9.653, 34.176, 26.862], radius: 3.7}
      - {center: [10.16, 34.026, 21.89], radius: 3.7}
      - {center: [10.666, 33.876, 16.918], radius: 3.7}
      - {center: [11.173, 33.727, 11.945], radius: 3.7}
      - {center: [11.679, 33.577, 6.973], radius: 3.7}
      - {center: [13.441, 33.183, 37.334], radius: 3.7}
      - {center: [13.948, 33.033, 32.362], radius: 3.7}
      - {center: [14.454, 32.883, 27.39], radius: 3.7}
      - {center: [15.974, 32.435, 12.473], radius: 3.7}
      - {center: [16.48, 32.285, 7.501], radius: 3.7}
      - {center: [18.242, 31.89, 37.862], radius: 3.7}
      - {center: [18.749, 31.741, 32.89], radius: 3.7}
      - {center: [20.775, 31.142, 13.001], radius: 3.7}
      - {center: [21.281, 30.993, 8.029], radius: 3.7}
      - {center: [23.044, 30.598, 38.39], radius: 3.7}
      - {center: [23.55, 30.448, 33.418], radius: 3.7}
      - {center: [24.057, 30.299, 28.446], radius: 3.7}
      - {center: [25.576, 29.85, 13.529], radius: 3.7}
      - {center: [26.083, 29.7, 8.557], radius: 3.7}
      - {center: [27.845, 29.306, 38.918], radius: 3.7}
      - {center: [28.351, 29.156, 33.946], radius: 3.7}
      - {center: [28.858, 29.006, 28.973], radius: 3.7}
      - {center: [29.364, 28.857, 24.001], radius: 3.7}
      - {center: [29.871, 28.707, 19.029], radius: 3.7}
      - {center: [30.377, 28.558, 14.057], radius: 3.7}
      - {center: [30.884, 28.408, 9.085], radius: 3.7}
      - {center: [32.646, 28.013, 39.446], radius: 3.7}
      - {center: [33.152, 27.864, 34.473], radius: 3.7}
      - {center: [33.659, 27.714, 29.501], radius: 3.7}
      - {center: [34.165, 27.564, 24.529], radius: 3.7}
      - {center: [34.672, 27.415, 19.557], radius: 3.7}
      - {center: [35.178, 27.265, 14.585], radius: 3.7}
      - {center: [35.685, 27.116, 9.613], radius: 3.7}
    oracle: {waypoints: [[12.908, 6.005, 23.013], [22.148, 40.297, 22.922]], planned_length: 35.5152, driven_length: 34.3701, optimal_time: 11.4567, step_limit: 69, oracle_steps: 35, min_clearance: 3.3483, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3714, average_visibility: 6.8827, dispersion: 1.6759, characteristic_dimension: 10.4547, tortuosity: 1.0, trap_depth: 0.0, score: 0.2014}
  - name: offset_walls3d-easy-040
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 71
    start: {position: [18.882, 37.874, 38.43], heading: -0.728, pitch: 0.0}
    target: {center: [34.126, 6.806, 37.868], radius: 2.0}
    obstacles:
      - {center: [39.248, 37.85, 27.507], radius: 3.7}
      - {center: [34.893, 35.735, 26.258], radius: 3.7}
      - {center: [30.538, 33.621, 25.008], radius: 3.7}
      - {center: [26.182, 31.507, 23.759], radius: 3.7}
      - {center: [21.827, 29.392, 22.509], radius: 3.7}
      - {center: [17.472, 27.278, 21.26], radius: 3.7}
      - {center: [13.117, 25.164, 20.01], radius: 3.7}
      - {center: [38.161, 37.229, 32.348], radius: 3.7}
      - {center: [33.806, 35.114, 31.098], radius: 3.7}
      - {center: [29.45, 33.0, 29.849], radius: 3.7}
      - {center: [25.095, 30.886, 28.599], radius: 3.7}
      - {center: [20.74, 28.771, 27.35], radius: 3.7}
      - {center: [16.385, 26.657, 26.1], radius: 3.7}
      - {center: [12.029, 24.542, 24.851], radius: 3.7}
      - {center: [37.074, 36.608, 37.188], radius: 3.7}
      - {center: [32.718, 34.493, 35.939], radius: 3.7}
      - {center: [28.363, 32.379, 34.689], radius: 3.7}
      - {center: [15.297, 26.036, 30.941], radius: 3.7}
      - {center: [10.942, 23.921, 29.692], radius: 3.7}
      - {center: [35.986, 35.987, 42.029], radius: 3.7}
      - {center: [31.631, 33.872, 40.78], radius: 3.7}
      - {center: [27.276, 31.758, 39.53], radius: 3.7}
      - {center: [9.855, 23.3, 34.532], radius: 3.7}
      - {center: [34.899, 35.366, 46.87], radius: 3.7}
      - {center: [30.544, 33.251, 45.62], radius: 3.7}
      - {center: [26.189, 31.137, 44.371], radius: 3.7}
      - {center: [13.123, 24.794, 40.622], radius: 3.7}
      - {center: [8.768, 22.679, 39.373], radius: 3.7}
      - {center: [25.101, 30.516, 49.212], radius: 3.7}
      - {center: [20.746, 28.402, 47.962], radius: 3.7}
      - {center: [16.391, 26.287, 46.713], radius: 3.7}
      - {center: [12.036, 24.173, 45.463], radius: 3.7}
      - {center: [7.68, 22.058, 44.214], radius: 3.7}
      - {center: [6.593, 21.437, 49.054], radius: 3.7}
      - {center: [45.414, 25.283, 27.28], radius: 3.7}
      - {center: [41.059, 23.168, 26.03], radius: 3.7}
      - {center: [36.704, 21.054, 24.781], radius: 3.7}
      - {center: [32.348, 18.94, 23.531], radius: 3.7}
      - {center: [27.993, 16.825, 22.282], radius: 3.7}
      - {center: [23.638, 14.711, 21.032], radius: 3.7}
      - {center: [19.283, 12.597, 19.783], radius: 3.7}
      - {center: [44.327, 24.662, 32.12], radius: 3.7}
      - {center: [39.972, 22.547, 30.871], radius: 3.7}
      - {center: [35.616, 20.433, 29.622], radius: 3.7}
      - {center: [31.261, 18.319, 28.372], radius: 3.7}
      - {center: [26.906, 16.204, 27.123], radius: 3.7}
      - {center: [22.551, 14.09, 25.873], radius: 3.7}
      - {center: [18.195, 11.976, 24.624], radius: 3.7}
      - {center: [43.24, 24.041, 36.961], radius: 3.7}
      - {center: [38.884, 21.926, 35.712], radius: 3.7}
      - {center: [25.819, 15.583, 31.963], radius: 3.7}
      - {center: [21.463, 13.469, 30.714], radius: 3.7}
      - {center: [17.108, 11.355, 29.464], radius: 3.7}
      - {center: [42.152, 23.42, 41.802], radius: 3.7}
      - {center: [24.731, 14.962, 36.804], radius: 3.7}
      - {center: [20.376, 12.848, 35.555], radius: 3.7}
      - {center: [16.021, 10.734, 34.305], radius: 3.7}
      - {center: [41.065, 22.799, 46.643], radius: 3.7}
      - {center: [36.71, 20.684, 45.393], radius: 3.7}
      - {center: [23.644, 14.341, 41.645], radius: 3.7}
      - {center: [19.289, 12.227, 40.395], radius: 3.7}
      - {center: [14.934, 10.113, 39.146], radius: 3.7}
      - {center: [31.267, 17.949, 48.984], radius: 3.7}
      - {center: [26.912, 15.835, 47.735], radius: 3.7}
      - {center: [22.557, 13.72, 46.485], radius: 3.7}
      - {center: [18.202, 11.606, 45.236], radius: 3.7}
      - {center: [13.846, 9.492, 43.986], radius: 3.7}
      - {center: [12.759, 8.871, 48.827], radius: 3.7}
    oracle: {waypoints: [[18.882, 37.874, 38.43], [21.75, 28.75, 37.75], [34.25, 12.75, 37.75], [34.126, 6.806, 37.868]], planned_length: 35.8387, driven_length: 35.2245, optimal_time: 11.7415, step_limit: 71, oracle_steps: 38, min_clearance: 2.418, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5128, average_visibility: 6.7319, dispersion: 1.8069, characteristic_dimension: 9.1539, tortuosity: 1.0355, trap_depth: 0.0, score: 0.2591}
  - name: offset_walls3d-easy-041
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 66
    start: {position: [41.593, 16.052, 15.594], heading: 1.528, pitch: 0.0}
    target: {center: [31.774, 44.736, 22.681], radius: 2.0}
    obstacles:
      - {center: [48.674, 22.858, 29.982], radius: 3.7}
      - {center: [46.1, 21.02, 33.855], radius: 3.7}
      - {center: [43.527, 19.183, 37.728], radius: 3.7}
      - {center: [49.833, 25.898, 19.285], radius: 3.7}
      - {center: [44.687, 22.222, 27.032], radius: 3.7}
      - {center: [42.114, 20.385, 30.905], radius: 3.7}
      - {center: [39.541, 18.547, 34.778], radius: 3.7}
      - {center: [48.42, 27.099, 12.462], radius: 3.7}
      - {center: [38.127, 19.749, 27.955], radius: 3.7}
      - {center: [35.554, 17.911, 31.828], radius: 3.7}
      - {center: [47.007, 28.301, 5.639], radius: 3.7}
      - {center: [44.433, 26.464, 9.512], radius: 3.7}
      - {center: [34.141, 19.113, 25.005], radius: 3.7}
      - {center: [31.568, 17.275, 28.878], radius: 3.7}
      - {center: [43.02, 27.666, 2.689], radius: 3.7}
      - {center: [40.447, 25.828, 6.562], radius: 3.7}
      - {center: [37.874, 23.99, 10.435], radius: 3.7}
      - {center: [35.301, 22.153, 14.308], radius: 3.7}
      - {center: [32.727, 20.315, 18.182], radius: 3.7}
      - {center: [30.154, 18.477, 22.055], radius: 3.7}
      - {center: [27.581, 16.64, 25.928], radius: 3.7}
      - {center: [36.46, 25.192, 3.612], radius: 3.7}
      - {center: [33.887, 23.354, 7.485], radius: 3.7}
      - {center: [31.314, 21.517, 11.358], radius: 3.7}
      - {center: [28.741, 19.679, 15.231], radius: 3.7}
      - {center: [26.168, 17.841, 19.105], radius: 3.7}
      - {center: [23.595, 16.004, 22.978], radius: 3.7}
      - {center: [32.474, 24.556, 0.662], radius: 3.7}
      - {center: [29.901, 22.719, 4.535], radius: 3.7}
      - {center: [27.327, 20.881, 8.408], radius: 3.7}
      - {center: [24.754, 19.043, 12.281], radius: 3.7}
      - {center: [22.181, 17.206, 16.155], radius: 3.7}
      - {center: [19.608, 15.368, 20.028], radius: 3.7}
      - {center: [49.405, 39.431, 25.422], radius: 3.7}
      - {center: [46.832, 37.594, 29.295], radius: 3.7}
      - {center: [44.259, 35.756, 33.168], radius: 3.7}
      - {center: [41.686, 33.918, 37.042], radius: 3.7}
      - {center: [39.112, 32.081, 40.915], radius: 3.7}
      - {center: [47.992, 40.633, 18.599], radius: 3.7}
      - {center: [45.418, 38.795, 22.472], radius: 3.7}
      - {center: [42.845, 36.958, 26.345], radius: 3.7}
      - {center: [40.272, 35.12, 30.218], radius: 3.7}
      - {center: [37.699, 33.282, 34.091], radius: 3.7}
      - {center: [35.126, 31.445, 37.965], radius: 3.7}
      - {center: [46.578, 41.835, 11.775], radius: 3.7}
      - {center: [44.005, 39.997, 15.648], radius: 3.7}
      - {center: [41.432, 38.16, 19.522], radius: 3.7}
      - {center: [38.859, 36.322, 23.395], radius: 3.7}
      - {center: [36.286, 34.484, 27.268], radius: 3.7}
      - {center: [33.712, 32.647, 31.141], radius: 3.7}
      - {center: [31.139, 30.809, 35.015], radius: 3.7}
      - {center: [42.592, 41.199, 8.825], radius: 3.7}
      - {center: [40.019, 39.362, 12.698], radius: 3.7}
      - {center: [29.726, 32.011, 28.191], radius: 3.7}
      - {center: [27.153, 30.173, 32.064], radius: 3.7}
      - {center: [38.605, 40.563, 5.875], radius: 3.7}
      - {center: [36.032, 38.726, 9.748], radius: 3.7}
      - {center: [25.739, 31.375, 25.241], radius: 3.7}
      - {center: [23.166, 29.537, 29.114], radius: 3.7}
      - {center: [34.619, 39.928, 2.925], radius: 3.7}
      - {center: [32.045, 38.09, 6.798], radius: 3.7}
      - {center: [29.472, 36.252, 10.671], radius: 3.7}
      - {center: [24.326, 32.577, 18.418], radius: 3.7}
      - {center: [21.753, 30.739, 22.291], radius: 3.7}
      - {center: [19.18, 28.902, 26.164], radius: 3.7}
      - {center: [28.059, 37.454, 3.848], radius: 3.7}
      - {center: [25.486, 35.617, 7.721], radius: 3.7}
      - {center: [22.913, 33.779, 11.594], radius: 3.7}
      - {center: [20.339, 31.941, 15.468], radius: 3.7}
      - {center: [17.766, 30.104, 19.341], radius: 3.7}
      - {center: [15.193, 28.266, 23.214], radius: 3.7}
    oracle: {waypoints: [[41.593, 16.052, 15.594], [41.25, 23.75, 16.25], [31.75, 35.75, 22.75], [31.774, 44.736, 22.681]], planned_length: 33.3481, driven_length: 32.5171, optimal_time: 10.839, step_limit: 66, oracle_steps: 37, min_clearance: 2.3351, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5842, average_visibility: 6.5959, dispersion: 2.1333, characteristic_dimension: 8.5569, tortuosity: 1.0711, trap_depth: 0.0, score: 0.2814}
  - name: offset_walls3d-easy-042
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 64
    start: {position: [44.173, 44.156, 18.407], heading: -2.316, pitch: 0.0}
    target: {center: [21.962, 21.907, 23.198], radius: 2.0}
    obstacles:
      - {center: [42.673, 34.851, 40.293], radius: 3.7}
      - {center: [43.978, 32.626, 36.01], radius: 3.7}
      - {center: [45.283, 30.401, 31.726], radius: 3.7}
      - {center: [46.587, 28.176, 27.443], radius: 3.7}
      - {center: [47.892, 25.951, 23.16], radius: 3.7}
      - {center: [49.197, 23.727, 18.876], radius: 3.7}
      - {center: [39.341, 37.646, 37.826], radius: 3.7}
      - {center: [40.646, 35.421, 33.543], radius: 3.7}
      - {center: [41.951, 33.196, 29.26], radius: 3.7}
      - {center: [43.256, 30.971, 24.976], radius: 3.7}
      - {center: [44.56, 28.747, 20.693], radius: 3.7}
      - {center: [45.865, 26.522, 16.41], radius: 3.7}
      - {center: [47.17, 24.297, 12.126], radius: 3.7}
      - {center: [36.009, 40.441, 35.359], radius: 3.7}
      - {center: [37.314, 38.216, 31.076], radius: 3.7}
      - {center: [38.619, 35.992, 26.793], radius: 3.7}
      - {center: [39.924, 33.767, 22.509], radius: 3.7}
      - {center: [41.228, 31.542, 18.226], radius: 3.7}
      - {center: [42.533, 29.317, 13.943], radius: 3.7}
      - {center: [43.838, 27.092, 9.659], radius: 3.7}
      - {center: [32.677, 43.236, 32.892], radius: 3.7}
      - {center: [33.982, 41.012, 28.609], radius: 3.7}
      - {center: [39.201, 32.112, 11.476], radius: 3.7}
      - {center: [40.506, 29.887, 7.192], radius: 3.7}
      - {center: [29.345, 46.032, 30.425], radius: 3.7}
      - {center: [30.65, 43.807, 26.142], radius: 3.7}
      - {center: [35.869, 34.907, 9.009], radius: 3.7}
      - {center: [37.174, 32.682, 4.725], radius: 3.7}
      - {center: [26.013, 48.827, 27.959], radius: 3.7}
      - {center: [27.318, 46.602, 23.675], radius: 3.7}
      - {center: [28.623, 44.377, 19.392], radius: 3.7}
      - {center: [31.233, 39.927, 10.825], radius: 3.7}
      - {center: [32.537, 37.702, 6.542], radius: 3.7}
      - {center: [33.842, 35.477, 2.259], radius: 3.7}
      - {center: [23.986, 49.397, 21.208], radius: 3.7}
      - {center: [25.291, 47.172, 16.925], radius: 3.7}
      - {center: [26.596, 44.947, 12.642], radius: 3.7}
      - {center: [27.901, 42.722, 8.358], radius: 3.7}
      - {center: [29.206, 40.497, 4.075], radius: 3.7}
      - {center: [32.895, 25.056, 42.402], radius: 3.7}
      - {center: [34.2, 22.831, 38.119], radius: 3.7}
      - {center: [35.504, 20.607, 33.836], radius: 3.7}
      - {center: [36.809, 18.382, 29.552], radius: 3.7}
      - {center: [38.114, 16.157, 25.269], radius: 3.7}
      - {center: [39.419, 13.932, 20.986], radius: 3.7}
      - {center: [40.724, 11.707, 16.702], radius: 3.7}
      - {center: [29.563, 27.851, 39.935], radius: 3.7}
      - {center: [30.868, 25.627, 35.652], radius: 3.7}
      - {center: [32.172, 23.402, 31.369], radius: 3.7}
      - {center: [34.782, 18.952, 22.802], radius: 3.7}
      - {center: [36.087, 16.727, 18.519], radius: 3.7}
      - {center: [37.392, 14.502, 14.235], radius: 3.7}
      - {center: [26.231, 30.647, 37.468], radius: 3.7}
      - {center: [27.536, 28.422, 33.185], radius: 3.7}
      - {center: [32.755, 19.522, 16.052], radius: 3.7}
      - {center: [34.06, 17.297, 11.768], radius: 3.7}
      - {center: [22.899, 33.442, 35.001], radius: 3.7}
      - {center: [24.204, 31.217, 30.718], radius: 3.7}
      - {center: [29.423, 22.317, 13.585], radius: 3.7}
      - {center: [30.728, 20.092, 9.301], radius: 3.7}
      - {center: [19.567, 36.237, 32.535], radius: 3.7}
      - {center: [20.872, 34.012, 28.251], radius: 3.7}
      - {center: [22.177, 31.787, 23.968], radius: 3.7}
      - {center: [23.482, 29.562, 19.685], radius: 3.7}
      - {center: [24.786, 27.337, 15.401], radius: 3.7}
      - {center: [26.091, 25.112, 11.118], radius: 3.7}
      - {center: [27.396, 22.887, 6.835], radius: 3.7}
      - {center: [16.235, 39.032, 30.068], radius: 3.7}
      - {center: [17.54, 36.807, 25.784], radius: 3.7}
      - {center: [18.845, 34.582, 21.501], radius: 3.7}
      - {center: [20.15, 32.357, 17.218], radius: 3.7}
      - {center: [21.454, 30.132, 12.934], radius: 3.7}
      - {center: [22.759, 27.907, 8.651], radius: 3.7}
      - {center: [24.064, 25.682, 4.368], radius: 3.7}
      - {center: [12.903, 41.827, 27.601], radius: 3.7}
      - {center: [14.208, 39.602, 23.317], radius: 3.7}
      - {center: [15.513, 37.377, 19.034], radius: 3.7}
      - {center: [16.818, 35.152, 14.751], radius: 3.7}
      - {center: [18.123, 32.927, 10.467], radius: 3.7}
      - {center: [19.427, 30.702, 6.184], radius: 3.7}
      - {center: [20.732, 28.477, 1.901], radius: 3.7}
    oracle: {waypoints: [[44.173, 44.156, 18.407], [35.75, 36.25, 18.25], [27.25, 27.25, 24.25], [25.25, 25.25, 24.25], [21.962, 21.907, 23.198]], planned_length: 32.944, driven_length: 31.8404, optimal_time: 10.6135, step_limit: 64, oracle_steps: 36, min_clearance: 2.6672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5455, average_visibility: 6.641, dispersion: 2.2957, characteristic_dimension: 9.6783, tortuosity: 1.0359, trap_depth: 0.0, score: 0.2626}
  - name: offset_walls3d-easy-043
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 67
    start: {position: [43.956, 27.314, 21.444], heading: -2.612, pitch: 0.0}
    target: {center: [10.767, 19.843, 20.348], radius: 2.0}
    obstacles:
      - {center: [32.38, 26.975, 3.177], radius: 3.7}
      - {center: [31.445, 30.648, 6.438], radius: 3.7}
      - {center: [30.511, 34.321, 9.7], radius: 3.7}
      - {center: [29.577, 37.994, 12.961], radius: 3.7}
      - {center: [28.642, 41.667, 16.222], radius: 3.7}
      - {center: [27.708, 45.34, 19.483], radius: 3.7}
      - {center: [33.912, 20.092, 3.702], radius: 3.7}
      - {center: [32.977, 23.765, 6.964], radius: 3.7}
      - {center: [32.043, 27.438, 10.225], radius: 3.7}
      - {center: [31.108, 31.111, 13.486], radius: 3.7}
      - {center: [30.174, 34.784, 16.747], radius: 3.7}
      - {center: [29.24, 38.457, 20.009], radius: 3.7}
      - {center: [28.305, 42.13, 23.27], radius: 3.7}
      - {center: [34.509, 16.882, 7.489], radius: 3.7}
      - {center: [33.575, 20.555, 10.75], radius: 3.7}
      - {center: [32.64, 24.228, 14.011], radius: 3.7}
      - {center: [31.706, 27.901, 17.273], radius: 3.7}
      - {center: [30.772, 31.574, 20.534], radius: 3.7}
      - {center: [29.837, 35.247, 23.795], radius: 3.7}
      - {center: [28.903, 38.92, 27.056], radius: 3.7}
      - {center: [35.107, 13.672, 11.276], radius: 3.7}
      - {center: [34.172, 17.345, 14.537], radius: 3.7}
      - {center: [30.435, 32.037, 27.582], radius: 3.7}
      - {center: [29.5, 35.71, 30.843], radius: 3.7}
      - {center: [35.704, 10.462, 15.062], radius: 3.7}
      - {center: [34.77, 14.135, 18.323], radius: 3.7}
      - {center: [31.032, 28.827, 31.368], radius: 3.7}
      - {center: [30.098, 32.5, 34.63], radius: 3.7}
      - {center: [36.302, 7.252, 18.849], radius: 3.7}
      - {center: [35.367, 10.925, 22.11], radius: 3.7}
      - {center: [34.433, 14.598, 25.371], radius: 3.7}
      - {center: [32.564, 21.944, 31.894], radius: 3.7}
      - {center: [31.63, 25.617, 35.155], radius: 3.7}
      - {center: [30.695, 29.29, 38.416], radius: 3.7}
      - {center: [36.899, 4.042, 22.635], radius: 3.7}
      - {center: [35.965, 7.715, 25.897], radius: 3.7}
      - {center: [35.03, 11.388, 29.158], radius: 3.7}
      - {center: [34.096, 15.061, 32.419], radius: 3.7}
      - {center: [33.161, 18.734, 35.68], radius: 3.7}
      - {center: [32.227, 22.407, 38.942], radius: 3.7}
      - {center: [31.293, 26.08, 42.203], radius: 3.7}
      - {center: [18.729, 23.903, 2.726], radius: 3.7}
      - {center: [17.794, 27.576, 5.987], radius: 3.7}
      - {center: [16.86, 31.249, 9.249], radius: 3.7}
      - {center: [15.925, 34.922, 12.51], radius: 3.7}
      - {center: [14.991, 38.595, 15.771], radius: 3.7}
      - {center: [14.057, 42.268, 19.032], radius: 3.7}
      - {center: [20.26, 17.019, 3.252], radius: 3.7}
      - {center: [19.326, 20.692, 6.513], radius: 3.7}
      - {center: [18.392, 24.365, 9.774], radius: 3.7}
      - {center: [16.523, 31.712, 16.297], radius: 3.7}
      - {center: [15.588, 35.385, 19.558], radius: 3.7}
      - {center: [14.654, 39.058, 22.819], radius: 3.7}
      - {center: [20.858, 13.809, 7.038], radius: 3.7}
      - {center: [19.924, 17.482, 10.299], radius: 3.7}
      - {center: [16.186, 32.174, 23.344], radius: 3.7}
      - {center: [15.252, 35.847, 26.606], radius: 3.7}
      - {center: [21.455, 10.599, 10.825], radius: 3.7}
      - {center: [20.521, 14.272, 14.086], radius: 3.7}
      - {center: [16.783, 28.964, 27.131], radius: 3.7}
      - {center: [15.849, 32.637, 30.392], radius: 3.7}
      - {center: [22.053, 7.389, 14.611], radius: 3.7}
      - {center: [21.119, 11.062, 17.873], radius: 3.7}
      - {center: [20.184, 14.735, 21.134], radius: 3.7}
      - {center: [19.25, 18.408, 24.395], radius: 3.7}
      - {center: [18.315, 22.081, 27.656], radius: 3.7}
      - {center: [17.381, 25.754, 30.918], radius: 3.7}
      - {center: [16.446, 29.427, 34.179], radius: 3.7}
      - {center: [22.65, 4.179, 18.398], radius: 3.7}
      - {center: [21.716, 7.852, 21.659], radius: 3.7}
      - {center: [20.782, 11.525, 24.92], radius: 3.7}
      - {center: [19.847, 15.198, 28.182], radius: 3.7}
      - {center: [18.913, 18.871, 31.443], radius: 3.7}
      - {center: [17.978, 22.544, 34.704], radius: 3.7}
      - {center: [17.044, 26.217, 37.965], radius: 3.7}
      - {center: [23.248, 0.969, 22.185], radius: 3.7}
      - {center: [22.314, 4.642, 25.446], radius: 3.7}
      - {center: [21.379, 8.315, 28.707], radius: 3.7}
      - {center: [20.445, 11.988, 31.968], radius: 3.7}
      - {center: [19.51, 15.661, 35.23], radius: 3.7}
      - {center: [18.576, 19.334, 38.491], radius: 3.7}
      - {center: [17.641, 23.007, 41.752], radius: 3.7}
    oracle: {waypoints: [[43.956, 27.314, 21.444], [32.75, 22.75, 20.75], [22.25, 22.75, 20.75], [19.75, 22.75, 19.75], [17.25, 22.25, 19.75], [10.767, 19.843, 20.348]], planned_length: 34.803, driven_length: 33.1022, optimal_time: 11.0341, step_limit: 67, oracle_steps: 36, min_clearance: 2.1927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.7066, dispersion: 1.9953, characteristic_dimension: 8.948, tortuosity: 1.0225, trap_depth: 0.0, score: 0.2647}
  - name: offset_walls3d-easy-044
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 62
    start: {position: [39.233, 39.719, 22.187], heading: -1.928, pitch: 0.0}
    target: {center: [17.832, 19.36, 13.379], radius: 2.0}
    obstacles:
      - {center: [37.986, 23.14, 37.34], radius: 3.7}
      - {center: [39.786, 23.266, 32.677], radius: 3.7}
      - {center: [41.585, 23.392, 28.014], radius: 3.7}
      - {center: [43.384, 23.519, 23.35], radius: 3.7}
      - {center: [45.183, 23.645, 18.687], radius: 3.7}
      - {center: [46.983, 23.771, 14.024], radius: 3.7}
      - {center: [48.782, 23.897, 9.36], radius: 3.7}
      - {center: [34.87, 26.892, 36.24], radius: 3.7}
      - {center: [36.669, 27.018, 31.576], radius: 3.7}
      - {center: [38.469, 27.144, 26.913], radius: 3.7}
      - {center: [40.268, 27.27, 22.25], radius: 3.7}
      - {center: [42.067, 27.397, 17.586], radius: 3.7}
      - {center: [43.866, 27.523, 12.923], radius: 3.7}
      - {center: [45.666, 27.649, 8.26], radius: 3.7}
      - {center: [31.754, 30.644, 35.139], radius: 3.7}
      - {center: [33.553, 30.77, 30.476], radius: 3.7}
      - {center: [38.951, 31.149, 16.486], radius: 3.7}
      - {center: [40.75, 31.275, 11.822], radius: 3.7}
      - {center: [42.549, 31.401, 7.159], radius: 3.7}
      - {center: [28.638, 34.396, 34.038], radius: 3.7}
      - {center: [35.835, 34.901, 15.385], radius: 3.7}
      - {center: [37.634, 35.027, 10.721], radius: 3.7}
      - {center: [39.433, 35.153, 6.058], radius: 3.7}
      - {center: [25.521, 38.148, 32.938], radius: 3.7}
      - {center: [27.321, 38.274, 28.274], radius: 3.7}
      - {center: [32.718, 38.653, 14.284], radius: 3.7}
      - {center: [34.518, 38.779, 9.621], radius: 3.7}
      - {center: [36.317, 38.905, 4.957], radius: 3.7}
      - {center: [22.405, 41.899, 31.837], radius: 3.7}
      - {center: [24.204, 42.026, 27.173], radius: 3.7}
      - {center: [26.004, 42.152, 22.51], radius: 3.7}
      - {center: [27.803, 42.278, 17.847], radius: 3.7}
      - {center: [29.602, 42.405, 13.183], radius: 3.7}
      - {center: [31.401, 42.531, 8.52], radius: 3.7}
      - {center: [33.2, 42.657, 3.857], radius: 3.7}
      - {center: [19.289, 45.651, 30.736], radius: 3.7}
      - {center: [21.088, 45.778, 26.073], radius: 3.7}
      - {center: [22.887, 45.904, 21.409], radius: 3.7}
      - {center: [24.687, 46.03, 16.746], radius: 3.7}
      - {center: [26.486, 46.157, 12.083], radius: 3.7}
      - {center: [28.285, 46.283, 7.419], radius: 3.7}
      - {center: [30.084, 46.409, 2.756], radius: 3.7}
      - {center: [28.266, 13.893, 33.34], radius: 3.7}
      - {center: [30.065, 14.019, 28.676], radius: 3.7}
      - {center: [31.865, 14.145, 24.013], radius: 3.7}
      - {center: [33.664, 14.271, 19.35], radius: 3.7}
      - {center: [35.463, 14.398, 14.686], radius: 3.7}
      - {center: [37.262, 14.524, 10.023], radius: 3.7}
      - {center: [39.061, 14.65, 5.359], radius: 3.7}
      - {center: [25.15, 17.644, 32.239], radius: 3.7}
      - {center: [26.949, 17.771, 27.576], radius: 3.7}
      - {center: [28.748, 17.897, 22.912], radius: 3.7}
      - {center: [30.548, 18.023, 18.249], radius: 3.7}
      - {center: [32.347, 18.15, 13.585], radius: 3.7}
      - {center: [34.146, 18.276, 8.922], radius: 3.7}
      - {center: [35.945, 18.402, 4.259], radius: 3.7}
      - {center: [22.034, 21.396, 31.138], radius: 3.7}
      - {center: [23.833, 21.523, 26.475], radius: 3.7}
      - {center: [25.632, 21.649, 21.811], radius: 3.7}
      - {center: [31.03, 22.028, 7.821], radius: 3.7}
      - {center: [32.829, 22.154, 3.158], radius: 3.7}
      - {center: [18.917, 25.148, 30.037], radius: 3.7}
      - {center: [20.717, 25.275, 25.374], radius: 3.7}
      - {center: [22.516, 25.401, 20.711], radius: 3.7}
      - {center: [29.713, 25.906, 2.057], radius: 3.7}
      - {center: [15.801, 28.9, 28.937], radius: 3.7}
      - {center: [17.6, 29.027, 24.273], radius: 3.7}
      - {center: [19.399, 29.153, 19.61], radius: 3.7}
      - {center: [24.797, 29.532, 5.62], radius: 3.7}
      - {center: [26.596, 29.658, 0.957], radius: 3.7}
      - {center: [12.685, 32.652, 27.836], radius: 3.7}
      - {center: [14.484, 32.779, 23.173], radius: 3.7}
      - {center: [16.283, 32.905, 18.509], radius: 3.7}
      - {center: [18.082, 33.031, 13.846], radius: 3.7}
      - {center: [19.882, 33.158, 9.183], radius: 3.7}
      - {center: [21.681, 33.284, 4.519], radius: 3.7}
      - {center: [9.568, 36.404, 26.735], radius: 3.7}
      - {center: [11.368, 36.531, 22.072], radius: 3.7}
      - {center: [13.167, 36.657, 17.409], radius: 3.7}
      - {center: [14.966, 36.783, 12.745], radius: 3.7}
      - {center: [16.765, 36.91, 8.082], radius: 3.7}
      - {center: [18.565, 37.036, 3.419], radius: 3.7}
    oracle: {waypoints: [[39.233, 39.719, 22.187], [33.25, 33.75, 21.25], [23.25, 23.75, 13.25], [17.832, 19.36, 13.379]], planned_length: 31.7257, driven_length: 30.6269, optimal_time: 10.209, step_limit: 62, oracle_steps: 34, min_clearance: 2.7468, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.7327, dispersion: 2.0365, characteristic_dimension: 9.2682, tortuosity: 1.0293, trap_depth: 0.0, score: 0.2615}
  - name: offset_walls3d-easy-045
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 68
    start: {position: [17.185, 43.019, 35.272], heading: -0.597, pitch: 0.0}
    target: {center: [32.225, 13.732, 34.146], radius: 2.0}
    obstacles:
      - {center: [20.316, 34.133, 13.765], radius: 3.7}
      - {center: [17.424, 32.504, 17.505], radius: 3.7}
      - {center: [14.532, 30.875, 21.244], radius: 3.7}
      - {center: [11.64, 29.246, 24.983], radius: 3.7}
      - {center: [8.748, 27.617, 28.722], radius: 3.7}
      - {center: [5.856, 25.988, 32.462], radius: 3.7}
      - {center: [2.964, 24.359, 36.201], radius: 3.7}
      - {center: [23.696, 35.741, 17.08], radius: 3.7}
      - {center: [20.804, 34.112, 20.819], radius: 3.7}
      - {center: [17.912, 32.483, 24.559], radius: 3.7}
      - {center: [15.02, 30.854, 28.298], radius: 3.7}
      - {center: [12.128, 29.225, 32.037], radius: 3.7}
      - {center: [9.236, 27.596, 35.777], radius: 3.7}
      - {center: [6.344, 25.967, 39.516], radius: 3.7}
      - {center: [27.076, 37.349, 20.395], radius: 3.7}
      - {center: [24.184, 35.72, 24.134], radius: 3.7}
      - {center: [21.292, 34.091, 27.874], radius: 3.7}
      - {center: [18.4, 32.463, 31.613], radius: 3.7}
      - {center: [15.508, 30.834, 35.352], radius: 3.7}
      - {center: [12.616, 29.205, 39.092], radius: 3.7}
      - {center: [9.724, 27.576, 42.831], radius: 3.7}
      - {center: [30.456, 38.958, 23.71], radius: 3.7}
      - {center: [27.564, 37.329, 27.449], radius: 3.7}
      - {center: [15.996, 30.813, 42.406], radius: 3.7}
      - {center: [13.104, 29.184, 46.146], radius: 3.7}
      - {center: [33.836, 40.566, 27.025], radius: 3.7}
      - {center: [30.944, 38.937, 30.764], radius: 3.7}
      - {center: [19.376, 32.421, 45.721], radius: 3.7}
      - {center: [16.484, 30.792, 49.461], radius: 3.7}
      - {center: [37.216, 42.174, 30.339], radius: 3.7}
      - {center: [34.324, 40.546, 34.079], radius: 3.7}
      - {center: [31.432, 38.917, 37.818], radius: 3.7}
      - {center: [25.648, 35.659, 45.297], radius: 3.7}
      - {center: [22.756, 34.03, 49.036], radius: 3.7}
      - {center: [40.596, 43.783, 33.654], radius: 3.7}
      - {center: [37.704, 42.154, 37.394], radius: 3.7}
      - {center: [34.812, 40.525, 41.133], radius: 3.7}
      - {center: [31.92, 38.896, 44.872], radius: 3.7}
      - {center: [29.028, 37.267, 48.612], radius: 3.7}
      - {center: [26.708, 21.686, 13.287], radius: 3.7}
      - {center: [23.816, 20.057, 17.026], radius: 3.7}
      - {center: [20.924, 18.428, 20.765], radius: 3.7}
      - {center: [18.032, 16.799, 24.505], radius: 3.7}
      - {center: [15.14, 15.17, 28.244], radius: 3.7}
      - {center: [12.247, 13.541, 31.983], radius: 3.7}
      - {center: [9.355, 11.912, 35.723], radius: 3.7}
      - {center: [30.088, 23.295, 16.602], radius: 3.7}
      - {center: [27.196, 21.666, 20.341], radius: 3.7}
      - {center: [24.304, 20.037, 24.08], radius: 3.7}
      - {center: [18.52, 16.779, 31.559], radius: 3.7}
      - {center: [15.628, 15.15, 35.298], radius: 3.7}
      - {center: [12.736, 13.521, 39.037], radius: 3.7}
      - {center: [33.468, 24.903, 19.916], radius: 3.7}
      - {center: [30.576, 23.274, 23.656], radius: 3.7}
      - {center: [19.008, 16.758, 38.613], radius: 3.7}
      - {center: [16.116, 15.129, 42.352], radius: 3.7}
      - {center: [36.848, 26.511, 23.231], radius: 3.7}
      - {center: [33.956, 24.882, 26.971], radius: 3.7}
      - {center: [22.388, 18.366, 41.928], radius: 3.7}
      - {center: [19.496, 16.738, 45.667], radius: 3.7}
      - {center: [40.228, 28.12, 26.546], radius: 3.7}
      - {center: [37.336, 26.491, 30.285], radius: 3.7}
      - {center: [34.444, 24.862, 34.025], radius: 3.7}
      - {center: [31.552, 23.233, 37.764], radius: 3.7}
      - {center: [28.66, 21.604, 41.503], radius: 3.7}
      - {center: [25.768, 19.975, 45.243], radius: 3.7}
      - {center: [22.876, 18.346, 48.982], radius: 3.7}
      - {center: [43.608, 29.728, 29.861], radius: 3.7}
      - {center: [40.716, 28.099, 33.6], radius: 3.7}
      - {center: [37.824, 26.47, 37.34], radius: 3.7}
      - {center: [34.932, 24.841, 41.079], radius: 3.7}
      - {center: [32.04, 23.212, 44.818], radius: 3.7}
      - {center: [29.148, 21.583, 48.558], radius: 3.7}
      - {center: [46.988, 31.336, 33.176], radius: 3.7}
      - {center: [44.096, 29.707, 36.915], radius: 3.7}
      - {center: [41.204, 28.078, 40.654], radius: 3.7}
      - {center: [38.312, 26.449, 44.394], radius: 3.7}
      - {center: [35.42, 24.821, 48.133], radius: 3.7}
    oracle: {waypoints: [[17.185, 43.019, 35.272], [26.25, 31.25, 34.25], [26.25, 21.75, 34.25], [32.225, 13.732, 34.146]], planned_length: 34.3905, driven_length: 33.7444, optimal_time: 11.2481, step_limit: 68, oracle_steps: 37, min_clearance: 2.3679, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5364, average_visibility: 6.7133, dispersion: 1.8177, characteristic_dimension: 9.7493, tortuosity: 1.044, trap_depth: 0.0, score: 0.2514}
  - name: offset_walls3d-easy-046
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 59
    start: {position: [19.645, 36.343, 33.33], heading: -1.564, pitch: 0.0}
    target: {center: [26.491, 6.301, 30.895], radius: 2.0}
    obstacles:
      - {center: [35.348, 30.694, 48.556], radius: 3.7}
      - {center: [35.559, 31.145, 43.581], radius: 3.7}
      - {center: [35.769, 31.596, 38.606], radius: 3.7}
      - {center: [35.98, 32.047, 33.631], radius: 3.7}
      - {center: [36.19, 32.498, 28.656], radius: 3.7}
      - {center: [36.4, 32.95, 23.681], radius: 3.7}
      - {center: [36.611, 33.401, 18.705], radius: 3.7}
      - {center: [30.477, 29.608, 48.252], radius: 3.7}
      - {center: [30.687, 30.06, 43.277], radius: 3.7}
      - {center: [30.898, 30.511, 38.302], radius: 3.7}
      - {center: [31.108, 30.962, 33.326], radius: 3.7}
      - {center: [31.319, 31.413, 28.351], radius: 3.7}
      - {center: [31.529, 31.864, 23.376], radius: 3.7}
      - {center: [31.74, 32.315, 18.401], radius: 3.7}
      - {center: [25.606, 28.523, 47.947], radius: 3.7}
      - {center: [25.816, 28.974, 42.972], radius: 3.7}
      - {center: [26.658, 30.779, 23.072], radius: 3.7}
      - {center: [26.868, 31.23, 18.097], radius: 3.7}
      - {center: [20.735, 27.437, 47.643], radius: 3.7}
      - {center: [20.945, 27.889, 42.668], radius: 3.7}
      - {center: [21.787, 29.693, 22.767], radius: 3.7}
      - {center: [21.997, 30.144, 17.792], radius: 3.7}
      - {center: [15.863, 26.352, 47.339], radius: 3.7}
      - {center: [16.074, 26.803, 42.363], radius: 3.7}
      - {center: [16.284, 27.254, 37.388], radius: 3.7}
      - {center: [16.915, 28.608, 22.463], radius: 3.7}
      - {center: [17.126, 29.059, 17.488], radius: 3.7}
      - {center: [10.992, 25.267, 47.034], radius: 3.7}
      - {center: [11.202, 25.718, 42.059], radius: 3.7}
      - {center: [11.413, 26.169, 37.084], radius: 3.7}
      - {center: [11.623, 26.62, 32.109], radius: 3.7}
      - {center: [11.834, 27.071, 27.133], radius: 3.7}
      - {center: [12.044, 27.522, 22.158], radius: 3.7}
      - {center: [12.255, 27.973, 17.183], radius: 3.7}
      - {center: [6.121, 24.181, 46.73], radius: 3.7}
      - {center: [6.331, 24.632, 41.754], radius: 3.7}
      - {center: [6.542, 25.083, 36.779], radius: 3.7}
      - {center: [6.752, 25.535, 31.804], radius: 3.7}
      - {center: [6.963, 25.986, 26.829], radius: 3.7}
      - {center: [7.173, 26.437, 21.854], radius: 3.7}
      - {center: [7.383, 26.888, 16.879], radius: 3.7}
      - {center: [38.449, 17.086, 47.454], radius: 3.7}
      - {center: [38.66, 17.537, 42.478], radius: 3.7}
      - {center: [38.87, 17.989, 37.503], radius: 3.7}
      - {center: [39.081, 18.44, 32.528], radius: 3.7}
      - {center: [39.291, 18.891, 27.553], radius: 3.7}
      - {center: [39.502, 19.342, 22.578], radius: 3.7}
      - {center: [39.712, 19.793, 17.603], radius: 3.7}
      - {center: [33.578, 16.001, 47.149], radius: 3.7}
      - {center: [33.789, 16.452, 42.174], radius: 3.7}
      - {center: [33.999, 16.903, 37.199], radius: 3.7}
      - {center: [34.209, 17.354, 32.224], radius: 3.7}
      - {center: [34.42, 17.805, 27.249], radius: 3.7}
      - {center: [34.63, 18.257, 22.273], radius: 3.7}
      - {center: [34.841, 18.708, 17.298], radius: 3.7}
      - {center: [28.707, 14.915, 46.845], radius: 3.7}
      - {center: [28.917, 15.367, 41.87], radius: 3.7}
      - {center: [29.549, 16.72, 26.944], radius: 3.7}
      - {center: [29.759, 17.171, 21.969], radius: 3.7}
      - {center: [29.97, 17.622, 16.994], radius: 3.7}
      - {center: [23.836, 13.83, 46.54], radius: 3.7}
      - {center: [24.046, 14.281, 41.565], radius: 3.7}
      - {center: [24.888, 16.086, 21.664], radius: 3.7}
      - {center: [25.098, 16.537, 16.689], radius: 3.7}
      - {center: [18.964, 12.744, 46.236], radius: 3.7}
      - {center: [19.175, 13.196, 41.261], radius: 3.7}
      - {center: [20.017, 15.0, 21.36], radius: 3.7}
      - {center: [20.227, 15.451, 16.385], radius: 3.7}
      - {center: [14.093, 11.659, 45.931], radius: 3.7}
      - {center: [14.304, 12.11, 40.956], radius: 3.7}
      - {center: [14.514, 12.561, 35.981], radius: 3.7}
      - {center: [14.724, 13.012, 31.006], radius: 3.7}
      - {center: [14.935, 13.464, 26.031], radius: 3.7}
      - {center: [15.145, 13.915, 21.056], radius: 3.7}
      - {center: [15.356, 14.366, 16.08], radius: 3.7}
      - {center: [9.222, 10.573, 45.627], radius: 3.7}
      - {center: [9.432, 11.025, 40.652], radius: 3.7}
      - {center: [9.643, 11.476, 35.677], radius: 3.7}
      - {center: [9.853, 11.927, 30.701], radius: 3.7}
      - {center: [10.064, 12.378, 25.726], radius: 3.7}
      - {center: [10.274, 12.829, 20.751], radius: 3.7}
      - {center: [10.485, 13.28, 15.776], radius: 3.7}
    oracle: {waypoints: [[19.645, 36.343, 33.33], [26.491, 6.301, 30.895]], planned_length: 30.9082, driven_length: 29.4195, optimal_time: 9.8065, step_limit: 59, oracle_steps: 30, min_clearance: 3.2753, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3711, average_visibility: 6.9194, dispersion: 1.808, characteristic_dimension: 10.4631, tortuosity: 1.0, trap_depth: 0.0, score: 0.2031}
  - name: offset_walls3d-easy-047
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 62
    start: {position: [38.271, 21.562, 24.172], heading: 2.033, pitch: 0.0}
    target: {center: [16.659, 44.654, 23.568], radius: 2.0}
    obstacles:
      - {center: [47.715, 42.447, 22.596], radius: 3.7}
      - {center: [45.262, 40.249, 26.358], radius: 3.7}
      - {center: [42.808, 38.051, 30.119], radius: 3.7}
      - {center: [40.355, 35.854, 33.881], radius: 3.7}
      - {center: [37.901, 33.656, 37.643], radius: 3.7}
      - {center: [35.448, 31.458, 41.404], radius: 3.7}
      - {center: [32.994, 29.26, 45.166], radius: 3.7}
      - {center: [45.011, 39.83, 19.303], radius: 3.7}
      - {center: [42.558, 37.632, 23.065], radius: 3.7}
      - {center: [40.104, 35.435, 26.827], radius: 3.7}
      - {center: [37.651, 33.237, 30.588], radius: 3.7}
      - {center: [35.197, 31.039, 34.35], radius: 3.7}
      - {center: [32.744, 28.841, 38.112], radius: 3.7}
      - {center: [30.29, 26.644, 41.873], radius: 3.7}
      - {center: [42.307, 37.213, 16.011], radius: 3.7}
      - {center: [39.854, 35.016, 19.772], radius: 3.7}
      - {center: [37.4, 32.818, 23.534], radius: 3.7}
      - {center: [34.947, 30.62, 27.296], radius: 3.7}
      - {center: [32.493, 28.422, 31.058], radius: 3.7}
      - {center: [30.04, 26.224, 34.819], radius: 3.7}
      - {center: [27.586, 24.027, 38.581], radius: 3.7}
      - {center: [39.603, 34.597, 12.718], radius: 3.7}
      - {center: [37.15, 32.399, 16.48], radius: 3.7}
      - {center: [27.336, 23.608, 31.527], radius: 3.7}
      - {center: [24.882, 21.41, 35.288], radius: 3.7}
      - {center: [36.899, 31.98, 9.426], radius: 3.7}
      - {center: [34.446, 29.782, 13.187], radius: 3.7}
      - {center: [24.632, 20.991, 28.234], radius: 3.7}
      - {center: [22.178, 18.793, 31.996], radius: 3.7}
      - {center: [34.195, 29.363, 6.133], radius: 3.7}
      - {center: [31.742, 27.165, 9.895], radius: 3.7}
      - {center: [29.288, 24.967, 13.657], radius: 3.7}
      - {center: [24.381, 20.572, 21.18], radius: 3.7}
      - {center: [21.928, 18.374, 24.942], radius: 3.7}
      - {center: [19.474, 16.176, 28.703], radius: 3.7}
      - {center: [31.491, 26.746, 2.841], radius: 3.7}
      - {center: [29.038, 24.548, 6.602], radius: 3.7}
      - {center: [26.584, 22.351, 10.364], radius: 3.7}
      - {center: [24.131, 20.153, 14.126], radius: 3.7}
      - {center: [21.677, 17.955, 17.887], radius: 3.7}
      - {center: [19.224, 15.757, 21.649], radius: 3.7}
      - {center: [16.77, 13.559, 25.411], radius: 3.7}
      - {center: [33.244, 48.271, 29.852], radius: 3.7}
      - {center: [30.79, 46.074, 33.613], radius: 3.7}
      - {center: [28.337, 43.876, 37.375], radius: 3.7}
      - {center: [25.883, 41.678, 41.137], radius: 3.7}
      - {center: [23.43, 39.48, 44.898], radius: 3.7}
      - {center: [32.993, 47.852, 22.798], radius: 3.7}
      - {center: [30.54, 45.654, 26.559], radius: 3.7}
      - {center: [25.633, 41.259, 34.083], radius: 3.7}
      - {center: [23.179, 39.061, 37.844], radius: 3.7}
      - {center: [20.726, 36.863, 41.606], radius: 3.7}
      - {center: [32.743, 47.433, 15.743], radius: 3.7}
      - {center: [30.289, 45.235, 19.505], radius: 3.7}
      - {center: [20.475, 36.444, 34.552], radius: 3.7}
      - {center: [18.022, 34.247, 38.313], radius: 3.7}
      - {center: [30.039, 44.816, 12.451], radius: 3.7}
      - {center: [27.585, 42.619, 16.213], radius: 3.7}
      - {center: [17.771, 33.827, 31.259], radius: 3.7}
      - {center: [15.318, 31.63, 35.021], radius: 3.7}
      - {center: [27.335, 42.2, 9.158], radius: 3.7}
      - {center: [24.881, 40.002, 12.92], radius: 3.7}
      - {center: [22.428, 37.804, 16.682], radius: 3.7}
      - {center: [19.974, 35.606, 20.443], radius: 3.7}
      - {center: [17.521, 33.408, 24.205], radius: 3.7}
      - {center: [15.067, 31.211, 27.967], radius: 3.7}
      - {center: [12.614, 29.013, 31.728], radius: 3.7}
      - {center: [24.631, 39.583, 5.866], radius: 3.7}
      - {center: [22.177, 37.385, 9.627], radius: 3.7}
      - {center: [19.724, 35.187, 13.389], radius: 3.7}
      - {center: [17.27, 32.989, 17.151], radius: 3.7}
      - {center: [14.817, 30.792, 20.913], radius: 3.7}
      - {center: [12.363, 28.594, 24.674], radius: 3.7}
      - {center: [9.91, 26.396, 28.436], radius: 3.7}
      - {center: [21.927, 36.966, 2.573], radius: 3.7}
      - {center: [19.473, 34.768, 6.335], radius: 3.7}
      - {center: [17.02, 32.57, 10.097], radius: 3.7}
      - {center: [14.566, 30.373, 13.858], radius: 3.7}
      - {center: [12.113, 28.175, 17.62], radius: 3.7}
      - {center: [9.659, 25.977, 21.382], radius: 3.7}
      - {center: [7.206, 23.779, 25.143], radius: 3.7}
    oracle: {waypoints: [[38.271, 21.562, 24.172], [32.25, 27.25, 22.75], [30.75, 28.75, 22.75], [24.25, 38.75, 23.75], [18.25, 44.75, 23.75], [16.659, 44.654, 23.568]], planned_length: 32.5836, driven_length: 30.8071, optimal_time: 10.269, step_limit: 62, oracle_steps: 33, min_clearance: 2.5578, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.6846, dispersion: 2.1869, characteristic_dimension: 9.8104, tortuosity: 1.03, trap_depth: 0.0, score: 0.2577}
  - name: offset_walls3d-easy-048
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 65
    start: {position: [12.029, 33.589, 28.279], heading: -1.16, pitch: 0.0}
    target: {center: [35.95, 9.763, 24.813], radius: 2.0}
    obstacles:
      - {center: [3.479, 14.998, 18.499], radius: 3.7}
      - {center: [5.019, 15.863, 23.177], radius: 3.7}
      - {center: [6.559, 16.729, 27.854], radius: 3.7}
      - {center: [8.098, 17.594, 32.532], radius: 3.7}
      - {center: [9.638, 18.459, 37.21], radius: 3.7}
      - {center: [11.178, 19.325, 41.887], radius: 3.7}
      - {center: [12.718, 20.19, 46.565], radius: 3.7}
      - {center: [6.674, 18.452, 16.808], radius: 3.7}
      - {center: [8.214, 19.317, 21.486], radius: 3.7}
      - {center: [9.754, 20.183, 26.164], radius: 3.7}
      - {center: [11.294, 21.048, 30.841], radius: 3.7}
      - {center: [12.833, 21.913, 35.519], radius: 3.7}
      - {center: [14.373, 22.779, 40.196], radius: 3.7}
      - {center: [15.913, 23.644, 44.874], radius: 3.7}
      - {center: [9.87, 21.906, 15.117], radius: 3.7}
      - {center: [11.41, 22.771, 19.795], radius: 3.7}
      - {center: [17.569, 26.233, 38.506], radius: 3.7}
      - {center: [19.108, 27.098, 43.183], radius: 3.7}
      - {center: [13.065, 25.36, 13.427], radius: 3.7}
      - {center: [14.605, 26.225, 18.104], radius: 3.7}
      - {center: [20.764, 29.687, 36.815], radius: 3.7}
      - {center: [22.304, 30.552, 41.492], radius: 3.7}
      - {center: [16.26, 28.814, 11.736], radius: 3.7}
      - {center: [17.8, 29.68, 16.413], radius: 3.7}
      - {center: [22.42, 32.276, 30.446], radius: 3.7}
      - {center: [23.959, 33.141, 35.124], radius: 3.7}
      - {center: [25.499, 34.006, 39.801], radius: 3.7}
      - {center: [19.456, 32.268, 10.045], radius: 3.7}
      - {center: [20.996, 33.134, 14.722], radius: 3.7}
      - {center: [22.535, 33.999, 19.4], radius: 3.7}
      - {center: [24.075, 34.864, 24.078], radius: 3.7}
      - {center: [25.615, 35.73, 28.755], radius: 3.7}
      - {center: [27.155, 36.595, 33.433], radius: 3.7}
      - {center: [28.695, 37.461, 38.111], radius: 3.7}
      - {center: [22.651, 35.722, 8.354], radius: 3.7}
      - {center: [24.191, 36.588, 13.032], radius: 3.7}
      - {center: [25.731, 37.453, 17.709], radius: 3.7}
      - {center: [27.271, 38.318, 22.387], radius: 3.7}
      - {center: [28.81, 39.184, 27.064], radius: 3.7}
      - {center: [30.35, 40.049, 31.742], radius: 3.7}
      - {center: [31.89, 40.915, 36.42], radius: 3.7}
      - {center: [13.346, 5.17, 17.069], radius: 3.7}
      - {center: [14.886, 6.035, 21.747], radius: 3.7}
      - {center: [16.426, 6.9, 26.425], radius: 3.7}
      - {center: [17.966, 7.766, 31.102], radius: 3.7}
      - {center: [19.505, 8.631, 35.78], radius: 3.7}
      - {center: [21.045, 9.497, 40.457], radius: 3.7}
      - {center: [22.585, 10.362, 45.135], radius: 3.7}
      - {center: [16.542, 8.624, 15.378], radius: 3.7}
      - {center: [18.081, 9.489, 20.056], radius: 3.7}
      - {center: [19.621, 10.355, 24.734], radius: 3.7}
      - {center: [21.161, 11.22, 29.411], radius: 3.7}
      - {center: [22.701, 12.085, 34.089], radius: 3.7}
      - {center: [24.24, 12.951, 38.767], radius: 3.7}
      - {center: [25.78, 13.816, 43.444], radius: 3.7}
      - {center: [19.737, 12.078, 13.688], radius: 3.7}
      - {center: [21.277, 12.943, 18.365], radius: 3.7}
      - {center: [22.817, 13.809, 23.043], radius: 3.7}
      - {center: [27.436, 16.405, 37.076], radius: 3.7}
      - {center: [28.976, 17.27, 41.753], radius: 3.7}
      - {center: [22.932, 15.532, 11.997], radius: 3.7}
      - {center: [24.472, 16.397, 16.674], radius: 3.7}
      - {center: [30.631, 19.859, 35.385], radius: 3.7}
      - {center: [32.171, 20.724, 40.062], radius: 3.7}
      - {center: [26.128, 18.986, 10.306], radius: 3.7}
      - {center: [27.667, 19.851, 14.983], radius: 3.7}
      - {center: [33.827, 23.313, 33.694], radius: 3.7}
      - {center: [35.366, 24.178, 38.372], radius: 3.7}
      - {center: [29.323, 22.44, 8.615], radius: 3.7}
      - {center: [30.863, 23.305, 13.293], radius: 3.7}
      - {center: [32.403, 24.171, 17.97], radius: 3.7}
      - {center: [33.942, 25.036, 22.648], radius: 3.7}
      - {center: [35.482, 25.902, 27.325], radius: 3.7}
      - {center: [37.022, 26.767, 32.003], radius: 3.7}
      - {center: [38.562, 27.632, 36.681], radius: 3.7}
      - {center: [32.518, 25.894, 6.924], radius: 3.7}
      - {center: [34.058, 26.759, 11.602], radius: 3.7}
      - {center: [35.598, 27.625, 16.279], radius: 3.7}
      - {center: [37.138, 28.49, 20.957], radius: 3.7}
      - {center: [38.678, 29.356, 25.635], radius: 3.7}
      - {center: [40.217, 30.221, 30.312], radius: 3.7}
      - {center: [41.757, 31.086, 34.99], radius: 3.7}
    oracle: {waypoints: [[12.029, 33.589, 28.279], [35.95, 9.763, 24.813]], planned_length: 33.9397, driven_length: 32.2609, optimal_time: 10.7536, step_limit: 65, oracle_steps: 33, min_clearance: 3.044, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3708, average_visibility: 6.9181, dispersion: 1.3431, characteristic_dimension: 11.239, tortuosity: 1.0, trap_depth: 0.0, score: 0.1817}
  - name: offset_walls3d-easy-049
    dim: 3
    family: offset_walls3d
    tier: easy
    step_limit: 61
    start: {position: [7.269, 22.076, 18.964], heading: -0.654, pitch: 0.0}
    target: {center: [36.917, 9.832, 15.621], radius: 2.0}
    obstacles:
      - {center: [19.512, 30.299, 0.716], radius: 3.7}
      - {center: [17.711, 25.71, 1.55], radius: 3.7}
      - {center: [15.909, 21.121, 2.383], radius: 3.7}
      - {center: [14.108, 16.532, 3.217], radius: 3.7}
      - {center: [12.307, 11.943, 4.05], radius: 3.7}
      - {center: [10.505, 7.353, 4.884], radius: 3.7}
      - {center: [8.704, 2.764, 5.717], radius: 3.7}
      - {center: [20.304, 30.879, 5.619], radius: 3.7}
      - {center: [18.503, 26.29, 6.452], radius: 3.7}
      - {center: [16.701, 21.7, 7.286], radius: 3.7}
      - {center: [13.099, 12.522, 8.953], radius: 3.7}
      - {center: [11.297, 7.933, 9.786], radius: 3.7}
      - {center: [9.496, 3.344, 10.62], radius: 3.7}
      - {center: [21.096, 31.458, 10.522], radius: 3.7}
      - {center: [19.295, 26.869, 11.355], radius: 3.7}
      - {center: [12.09, 8.512, 14.689], radius: 3.7}
      - {center: [10.288, 3.923, 15.523], radius: 3.7}
      - {center: [21.888, 32.038, 15.424], radius: 3.7}
      - {center: [20.087, 27.449, 16.258], radius: 3.7}
      - {center: [12.882, 9.092, 19.592], radius: 3.7}
      - {center: [11.08, 4.503, 20.425], radius: 3.7}
      - {center: [22.68, 32.617, 20.327], radius: 3.7}
      - {center: [20.879, 28.028, 21.161], radius: 3.7}
      - {center: [19.078, 23.439, 21.994], radius: 3.7}
      - {center: [15.475, 14.261, 23.661], radius: 3.7}
      - {center: [13.674, 9.671, 24.495], radius: 3.7}
      - {center: [11.873, 5.082, 25.328], radius: 3.7}
      - {center: [23.473, 33.197, 25.23], radius: 3.7}
      - {center: [21.671, 28.608, 26.063], radius: 3.7}
      - {center: [19.87, 24.018, 26.897], radius: 3.7}
      - {center: [18.069, 19.429, 27.73], radius: 3.7}
      - {center: [16.267, 14.84, 28.564], radius: 3.7}
      - {center: [14.466, 10.251, 29.397], radius: 3.7}
      - {center: [12.665, 5.662, 30.231], radius: 3.7}
      - {center: [24.265, 33.776, 30.133], radius: 3.7}
      - {center: [22.463, 29.187, 30.966], radius: 3.7}
      - {center: [20.662, 24.598, 31.8], radius: 3.7}
      - {center: [18.861, 20.009, 32.633], radius: 3.7}
      - {center: [17.059, 15.42, 33.467], radius: 3.7}
      - {center: [15.258, 10.83, 34.3], radius: 3.7}
      - {center: [13.457, 6.241, 35.134], radius: 3.7}
      - {center: [30.581, 20.395, 0.099], radius: 3.7}
      - {center: [28.779, 15.806, 0.932], radius: 3.7}
      - {center: [26.978, 11.216, 1.766], radius: 3.7}
      - {center: [25.177, 6.627, 2.599], radius: 3.7}
      - {center: [23.376, 2.038, 3.433], radius: 3.7}
      - {center: [33.174, 25.564, 4.168], radius: 3.7}
      - {center: [31.373, 20.974, 5.001], radius: 3.7}
      - {center: [29.572, 16.385, 5.835], radius: 3.7}
      - {center: [27.77, 11.796, 6.668], radius: 3.7}
      - {center: [25.969, 7.207, 7.502], radius: 3.7}
      - {center: [24.168, 2.618, 8.335], radius: 3.7}
      - {center: [33.966, 26.143, 9.071], radius: 3.7}
      - {center: [32.165, 21.554, 9.904], radius: 3.7}
      - {center: [30.364, 16.965, 10.738], radius: 3.7}
      - {center: [26.761, 7.786, 12.405], radius: 3.7}
      - {center: [24.96, 3.197, 13.238], radius: 3.7}
      - {center: [34.759, 26.723, 13.973], radius: 3.7}
      - {center: [32.957, 22.133, 14.807], radius: 3.7}
      - {center: [25.752, 3.777, 18.141], radius: 3.7}
      - {center: [35.551, 27.302, 18.876], radius: 3.7}
      - {center: [33.749, 22.713, 19.709], radius: 3.7}
      - {center: [26.544, 4.356, 23.043], radius: 3.7}
      - {center: [36.343, 27.882, 23.779], radius: 3.7}
      - {center: [34.541, 23.292, 24.612], radius: 3.7}
      - {center: [32.74, 18.703, 25.446], radius: 3.7}
      - {center: [29.138, 9.525, 27.113], radius: 3.7}
      - {center: [27.336, 4.936, 27.946], radius: 3.7}
      - {center: [25.535, 0.346, 28.78], radius: 3.7}
      - {center: [37.135, 28.461, 28.681], radius: 3.7}
      - {center: [35.334, 23.872, 29.515], radius: 3.7}
      - {center: [33.532, 19.283, 30.348], radius: 3.7}
      - {center: [31.731, 14.694, 31.182], radius: 3.7}
      - {center: [29.93, 10.104, 32.015], radius: 3.7}
      - {center: [28.128, 5.515, 32.849], radius: 3.7}
      - {center: [26.327, 0.926, 33.682], radius: 3.7}
    oracle: {waypoints: [[7.269, 22.076, 18.964], [36.917, 9.832, 15.621]], planned_length: 32.2505, driven_length: 30.3715, optimal_time: 10.1238, step_limit: 61, oracle_steps: 31, min_clearance: 3.1372, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3709, average_visibility: 6.877, dispersion: 1.5471, characteristic_dimension: 10.48, tortuosity: 1.0, trap_depth: 0.0, score: 0.1985}
