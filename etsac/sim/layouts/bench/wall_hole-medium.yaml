layouts:
  - name: wall_hole-medium-000
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 66
    start: {position: [22.93, 5.238, 10.679], heading: 0.569, pitch: 0.0}
    target: {center: [41.785, 31.909, 7.31], radius: 2.0}
    obstacles:
      - {center: [43.192, 7.912, 3.655], radius: 3.0}
      - {center: [44.55, 7.423, 7.386], radius: 3.0}
      - {center: [45.908, 6.935, 11.117], radius: 3.0}
      - {center: [47.265, 6.446, 14.848], radius: 3.0}
      - {center: [48.623, 5.958, 18.578], radius: 3.0}
      - {center: [38.855, 10.681, 1.308], radius: 3.0}
      - {center: [40.212, 10.193, 5.039], radius: 3.0}
      - {center: [41.57, 9.705, 8.769], radius: 3.0}
      - {center: [42.927, 9.216, 12.5], radius: 3.0}
      - {center: [44.285, 8.728, 16.231], radius: 3.0}
      - {center: [45.643, 8.239, 19.961], radius: 3.0}
      - {center: [35.874, 12.963, 2.691], radius: 3.0}
      - {center: [37.232, 12.474, 6.422], radius: 3.0}
      - {center: [38.59, 11.986, 10.153], radius: 3.0}
      - {center: [39.947, 11.497, 13.883], radius: 3.0}
      - {center: [41.305, 11.009, 17.614], radius: 3.0}
      - {center: [42.662, 10.52, 21.345], radius: 3.0}
      - {center: [31.537, 15.733, 0.344], radius: 3.0}
      - {center: [32.894, 15.244, 4.074], radius: 3.0}
      - {center: [34.252, 14.756, 7.805], radius: 3.0}
      - {center: [35.609, 14.267, 11.536], radius: 3.0}
      - {center: [36.967, 13.779, 15.266], radius: 3.0}
      - {center: [38.325, 13.29, 18.997], radius: 3.0}
      - {center: [39.682, 12.802, 22.728], radius: 3.0}
      - {center: [32.629, 16.549, 12.919], radius: 3.0}
      - {center: [33.987, 16.06, 16.65], radius: 3.0}
      - {center: [35.344, 15.572, 20.38], radius: 3.0}
      - {center: [36.702, 15.083, 24.111], radius: 3.0}
      - {center: [29.649, 18.83, 14.302], radius: 3.0}
      - {center: [31.007, 18.342, 18.033], radius: 3.0}
      - {center: [32.364, 17.853, 21.764], radius: 3.0}
      - {center: [33.722, 17.365, 25.494], radius: 3.0}
      - {center: [21.238, 23.066, 0.762], radius: 3.0}
      - {center: [25.311, 21.6, 11.955], radius: 3.0}
      - {center: [26.669, 21.112, 15.685], radius: 3.0}
      - {center: [28.026, 20.623, 19.416], radius: 3.0}
      - {center: [29.384, 20.135, 23.147], radius: 3.0}
      - {center: [30.742, 19.646, 26.878], radius: 3.0}
      - {center: [18.258, 25.347, 2.146], radius: 3.0}
      - {center: [19.616, 24.859, 5.876], radius: 3.0}
      - {center: [20.973, 24.37, 9.607], radius: 3.0}
      - {center: [22.331, 23.882, 13.338], radius: 3.0}
      - {center: [23.689, 23.393, 17.069], radius: 3.0}
      - {center: [25.046, 22.905, 20.799], radius: 3.0}
      - {center: [26.404, 22.416, 24.53], radius: 3.0}
      - {center: [27.761, 21.928, 28.261], radius: 3.0}
      - {center: [15.278, 27.629, 3.529], radius: 3.0}
      - {center: [16.636, 27.14, 7.26], radius: 3.0}
      - {center: [17.993, 26.652, 10.99], radius: 3.0}
      - {center: [19.351, 26.163, 14.721], radius: 3.0}
      - {center: [20.708, 25.675, 18.452], radius: 3.0}
      - {center: [22.066, 25.186, 22.183], radius: 3.0}
      - {center: [23.424, 24.698, 25.913], radius: 3.0}
      - {center: [24.781, 24.209, 29.644], radius: 3.0}
    oracle: {waypoints: [[22.93, 5.238, 10.679], [30.25, 19.25, 7.25], [41.785, 31.909, 7.31]], planned_length: 33.3027, driven_length: 32.5308, optimal_time: 10.8436, step_limit: 66, oracle_steps: 34, min_clearance: 2.2393, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5292, average_visibility: 6.7669, dispersion: 1.1753, characteristic_dimension: 9.5067, tortuosity: 1.0142, trap_depth: 0.0, score: 0.2359}
  - name: wall_hole-medium-001
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 67
    start: {position: [41.57, 38.006, 25.989], heading: -2.826, pitch: 0.0}
    target: {center: [18.328, 14.293, 30.877], radius: 2.0}
    obstacles:
      - {center: [25.991, 36.543, 48.214], radius: 3.0}
      - {center: [28.571, 33.755, 46.959], radius: 3.0}
      - {center: [31.151, 30.968, 45.704], radius: 3.0}
      - {center: [33.731, 28.181, 44.45], radius: 3.0}
      - {center: [36.311, 25.393, 43.195], radius: 3.0}
      - {center: [38.891, 22.606, 41.94], radius: 3.0}
      - {center: [41.47, 19.818, 40.686], radius: 3.0}
      - {center: [44.05, 17.031, 39.431], radius: 3.0}
      - {center: [46.63, 14.244, 38.176], radius: 3.0}
      - {center: [24.698, 37.036, 44.461], radius: 3.0}
      - {center: [27.278, 34.249, 43.206], radius: 3.0}
      - {center: [29.858, 31.461, 41.951], radius: 3.0}
      - {center: [32.438, 28.674, 40.696], radius: 3.0}
      - {center: [35.018, 25.886, 39.442], radius: 3.0}
      - {center: [37.598, 23.099, 38.187], radius: 3.0}
      - {center: [40.178, 20.312, 36.932], radius: 3.0}
      - {center: [42.758, 17.524, 35.678], radius: 3.0}
      - {center: [45.338, 14.737, 34.423], radius: 3.0}
      - {center: [23.406, 37.529, 40.707], radius: 3.0}
      - {center: [25.986, 34.742, 39.453], radius: 3.0}
      - {center: [28.566, 31.954, 38.198], radius: 3.0}
      - {center: [36.306, 23.592, 34.434], radius: 3.0}
      - {center: [38.886, 20.805, 33.179], radius: 3.0}
      - {center: [41.466, 18.017, 31.925], radius: 3.0}
      - {center: [44.046, 15.23, 30.67], radius: 3.0}
      - {center: [22.114, 38.022, 36.954], radius: 3.0}
      - {center: [24.693, 35.235, 35.699], radius: 3.0}
      - {center: [27.273, 32.448, 34.445], radius: 3.0}
      - {center: [35.013, 24.085, 30.681], radius: 3.0}
      - {center: [37.593, 21.298, 29.426], radius: 3.0}
      - {center: [40.173, 18.511, 28.171], radius: 3.0}
      - {center: [42.753, 15.723, 26.917], radius: 3.0}
      - {center: [20.821, 38.516, 33.201], radius: 3.0}
      - {center: [23.401, 35.728, 31.946], radius: 3.0}
      - {center: [25.981, 32.941, 30.692], radius: 3.0}
      - {center: [33.721, 24.579, 26.928], radius: 3.0}
      - {center: [36.301, 21.791, 25.673], radius: 3.0}
      - {center: [38.881, 19.004, 24.418], radius: 3.0}
      - {center: [41.461, 16.216, 23.163], radius: 3.0}
      - {center: [19.529, 39.009, 29.448], radius: 3.0}
      - {center: [22.109, 36.221, 28.193], radius: 3.0}
      - {center: [24.689, 33.434, 26.938], radius: 3.0}
      - {center: [27.269, 30.647, 25.684], radius: 3.0}
      - {center: [29.848, 27.859, 24.429], radius: 3.0}
      - {center: [32.428, 25.072, 23.174], radius: 3.0}
      - {center: [35.008, 22.284, 21.92], radius: 3.0}
      - {center: [37.588, 19.497, 20.665], radius: 3.0}
      - {center: [40.168, 16.709, 19.41], radius: 3.0}
      - {center: [18.236, 39.502, 25.695], radius: 3.0}
      - {center: [20.816, 36.714, 24.44], radius: 3.0}
      - {center: [23.396, 33.927, 23.185], radius: 3.0}
      - {center: [25.976, 31.14, 21.931], radius: 3.0}
      - {center: [28.556, 28.352, 20.676], radius: 3.0}
      - {center: [31.136, 25.565, 19.421], radius: 3.0}
      - {center: [33.716, 22.777, 18.166], radius: 3.0}
      - {center: [36.296, 19.99, 16.912], radius: 3.0}
      - {center: [38.876, 17.203, 15.657], radius: 3.0}
      - {center: [16.944, 39.995, 21.941], radius: 3.0}
      - {center: [19.524, 37.208, 20.687], radius: 3.0}
      - {center: [22.104, 34.42, 19.432], radius: 3.0}
      - {center: [24.684, 31.633, 18.177], radius: 3.0}
      - {center: [27.264, 28.845, 16.923], radius: 3.0}
      - {center: [29.844, 26.058, 15.668], radius: 3.0}
      - {center: [32.424, 23.271, 14.413], radius: 3.0}
      - {center: [35.003, 20.483, 13.159], radius: 3.0}
      - {center: [37.583, 17.696, 11.904], radius: 3.0}
      - {center: [15.651, 40.488, 18.188], radius: 3.0}
      - {center: [18.231, 37.701, 16.934], radius: 3.0}
      - {center: [20.811, 34.913, 15.679], radius: 3.0}
      - {center: [23.391, 32.126, 14.424], radius: 3.0}
      - {center: [25.971, 29.339, 13.169], radius: 3.0}
      - {center: [28.551, 26.551, 11.915], radius: 3.0}
      - {center: [31.131, 23.764, 10.66], radius: 3.0}
      - {center: [33.711, 20.976, 9.405], radius: 3.0}
      - {center: [36.291, 18.189, 8.151], radius: 3.0}
    oracle: {waypoints: [[41.57, 38.006, 25.989], [30.25, 27.25, 30.75], [18.328, 14.293, 30.877]], planned_length: 33.9326, driven_length: 33.3301, optimal_time: 11.11, step_limit: 67, oracle_steps: 35, min_clearance: 2.7299, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5403, average_visibility: 6.7554, dispersion: 1.2701, characteristic_dimension: 6.6724, tortuosity: 1.0111, trap_depth: 0.0, score: 0.2803}
  - name: wall_hole-medium-002
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 64
    start: {position: [23.721, 35.774, 23.468], heading: -1.027, pitch: 0.0}
    target: {center: [25.645, 6.431, 32.877], radius: 2.0}
    obstacles:
      - {center: [2.177, 22.313, 30.828], radius: 3.0}
      - {center: [5.339, 23.247, 33.094], radius: 3.0}
      - {center: [8.5, 24.181, 35.359], radius: 3.0}
      - {center: [11.661, 25.115, 37.625], radius: 3.0}
      - {center: [14.822, 26.049, 39.891], radius: 3.0}
      - {center: [17.983, 26.983, 42.157], radius: 3.0}
      - {center: [21.145, 27.917, 44.423], radius: 3.0}
      - {center: [24.306, 28.851, 46.689], radius: 3.0}
      - {center: [27.467, 29.785, 48.955], radius: 3.0}
      - {center: [4.615, 21.491, 27.765], radius: 3.0}
      - {center: [7.777, 22.425, 30.031], radius: 3.0}
      - {center: [10.938, 23.359, 32.297], radius: 3.0}
      - {center: [14.099, 24.293, 34.563], radius: 3.0}
      - {center: [17.26, 25.227, 36.829], radius: 3.0}
      - {center: [20.422, 26.161, 39.095], radius: 3.0}
      - {center: [23.583, 27.095, 41.361], radius: 3.0}
      - {center: [26.744, 28.028, 43.627], radius: 3.0}
      - {center: [29.905, 28.962, 45.892], radius: 3.0}
      - {center: [7.054, 20.669, 24.702], radius: 3.0}
      - {center: [10.215, 21.603, 26.968], radius: 3.0}
      - {center: [13.376, 22.537, 29.234], radius: 3.0}
      - {center: [16.537, 23.471, 31.5], radius: 3.0}
      - {center: [19.699, 24.405, 33.766], radius: 3.0}
      - {center: [22.86, 25.338, 36.032], radius: 3.0}
      - {center: [26.021, 26.272, 38.298], radius: 3.0}
      - {center: [29.182, 27.206, 40.564], radius: 3.0}
      - {center: [32.343, 28.14, 42.83], radius: 3.0}
      - {center: [9.492, 19.847, 21.64], radius: 3.0}
      - {center: [12.653, 20.781, 23.906], radius: 3.0}
      - {center: [15.814, 21.714, 26.172], radius: 3.0}
      - {center: [18.975, 22.648, 28.438], radius: 3.0}
      - {center: [22.137, 23.582, 30.704], radius: 3.0}
      - {center: [25.298, 24.516, 32.97], radius: 3.0}
      - {center: [28.459, 25.45, 35.235], radius: 3.0}
      - {center: [31.62, 26.384, 37.501], radius: 3.0}
      - {center: [34.782, 27.318, 39.767], radius: 3.0}
      - {center: [11.93, 19.024, 18.577], radius: 3.0}
      - {center: [15.091, 19.958, 20.843], radius: 3.0}
      - {center: [18.252, 20.892, 23.109], radius: 3.0}
      - {center: [21.414, 21.826, 25.375], radius: 3.0}
      - {center: [24.575, 22.76, 27.641], radius: 3.0}
      - {center: [27.736, 23.694, 29.907], radius: 3.0}
      - {center: [30.897, 24.628, 32.173], radius: 3.0}
      - {center: [34.058, 25.562, 34.439], radius: 3.0}
      - {center: [37.22, 26.496, 36.705], radius: 3.0}
      - {center: [14.368, 18.202, 15.515], radius: 3.0}
      - {center: [17.529, 19.136, 17.781], radius: 3.0}
      - {center: [20.69, 20.07, 20.047], radius: 3.0}
      - {center: [23.852, 21.004, 22.312], radius: 3.0}
      - {center: [33.335, 23.806, 29.11], radius: 3.0}
      - {center: [36.497, 24.74, 31.376], radius: 3.0}
      - {center: [39.658, 25.673, 33.642], radius: 3.0}
      - {center: [16.806, 17.38, 12.452], radius: 3.0}
      - {center: [19.967, 18.314, 14.718], radius: 3.0}
      - {center: [23.129, 19.248, 16.984], radius: 3.0}
      - {center: [26.29, 20.182, 19.25], radius: 3.0}
      - {center: [35.774, 22.983, 26.048], radius: 3.0}
      - {center: [38.935, 23.917, 28.314], radius: 3.0}
      - {center: [42.096, 24.851, 30.58], radius: 3.0}
      - {center: [19.244, 16.558, 9.389], radius: 3.0}
      - {center: [22.406, 17.492, 11.655], radius: 3.0}
      - {center: [25.567, 18.426, 13.921], radius: 3.0}
      - {center: [28.728, 19.359, 16.187], radius: 3.0}
      - {center: [38.212, 22.161, 22.985], radius: 3.0}
      - {center: [41.373, 23.095, 25.251], radius: 3.0}
      - {center: [44.534, 24.029, 27.517], radius: 3.0}
      - {center: [21.682, 15.736, 6.327], radius: 3.0}
      - {center: [24.844, 16.669, 8.593], radius: 3.0}
      - {center: [28.005, 17.603, 10.859], radius: 3.0}
      - {center: [31.166, 18.537, 13.125], radius: 3.0}
      - {center: [34.327, 19.471, 15.391], radius: 3.0}
      - {center: [37.489, 20.405, 17.657], radius: 3.0}
      - {center: [40.65, 21.339, 19.923], radius: 3.0}
      - {center: [43.811, 22.273, 22.188], radius: 3.0}
      - {center: [46.972, 23.207, 24.454], radius: 3.0}
    oracle: {waypoints: [[23.721, 35.774, 23.468], [29.25, 22.75, 24.25], [29.25, 20.25, 25.75], [25.645, 6.431, 32.877]], planned_length: 33.0471, driven_length: 31.8192, optimal_time: 10.6064, step_limit: 64, oracle_steps: 34, min_clearance: 2.4791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.6803, dispersion: 1.5473, characteristic_dimension: 7.0273, tortuosity: 1.0704, trap_depth: 0.5623, score: 0.306}
  - name: wall_hole-medium-003
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [40.539, 34.988, 10.575], heading: -1.979, pitch: 0.0}
    target: {center: [36.495, 5.034, 17.075], radius: 2.0}
    obstacles:
      - {center: [22.828, 25.956, 29.016], radius: 3.0}
      - {center: [26.794, 25.439, 29.101], radius: 3.0}
      - {center: [30.759, 24.922, 29.186], radius: 3.0}
      - {center: [34.725, 24.405, 29.271], radius: 3.0}
      - {center: [38.69, 23.888, 29.356], radius: 3.0}
      - {center: [42.656, 23.371, 29.44], radius: 3.0}
      - {center: [46.622, 22.854, 29.525], radius: 3.0}
      - {center: [22.802, 25.111, 25.107], radius: 3.0}
      - {center: [26.767, 24.594, 25.191], radius: 3.0}
      - {center: [30.733, 24.077, 25.276], radius: 3.0}
      - {center: [34.698, 23.56, 25.361], radius: 3.0}
      - {center: [38.664, 23.043, 25.446], radius: 3.0}
      - {center: [42.629, 22.526, 25.531], radius: 3.0}
      - {center: [46.595, 22.009, 25.616], radius: 3.0}
      - {center: [22.775, 24.266, 21.197], radius: 3.0}
      - {center: [26.741, 23.749, 21.282], radius: 3.0}
      - {center: [30.706, 23.232, 21.367], radius: 3.0}
      - {center: [34.672, 22.715, 21.451], radius: 3.0}
      - {center: [46.569, 21.164, 21.706], radius: 3.0}
      - {center: [22.749, 23.421, 17.287], radius: 3.0}
      - {center: [26.714, 22.904, 17.372], radius: 3.0}
      - {center: [30.68, 22.387, 17.457], radius: 3.0}
      - {center: [34.645, 21.87, 17.542], radius: 3.0}
      - {center: [46.542, 20.319, 17.796], radius: 3.0}
      - {center: [22.722, 22.576, 13.378], radius: 3.0}
      - {center: [26.688, 22.059, 13.463], radius: 3.0}
      - {center: [30.653, 21.542, 13.547], radius: 3.0}
      - {center: [34.619, 21.025, 13.632], radius: 3.0}
      - {center: [38.584, 20.508, 13.717], radius: 3.0}
      - {center: [42.55, 19.992, 13.802], radius: 3.0}
      - {center: [46.515, 19.475, 13.887], radius: 3.0}
      - {center: [22.696, 21.731, 9.468], radius: 3.0}
      - {center: [26.661, 21.214, 9.553], radius: 3.0}
      - {center: [30.627, 20.697, 9.638], radius: 3.0}
      - {center: [34.592, 20.181, 9.722], radius: 3.0}
      - {center: [38.558, 19.664, 9.807], radius: 3.0}
      - {center: [42.523, 19.147, 9.892], radius: 3.0}
      - {center: [46.489, 18.63, 9.977], radius: 3.0}
      - {center: [22.669, 20.887, 5.558], radius: 3.0}
      - {center: [26.635, 20.37, 5.643], radius: 3.0}
      - {center: [30.6, 19.853, 5.728], radius: 3.0}
      - {center: [34.566, 19.336, 5.813], radius: 3.0}
      - {center: [38.531, 18.819, 5.898], radius: 3.0}
      - {center: [42.497, 18.302, 5.982], radius: 3.0}
      - {center: [46.462, 17.785, 6.067], radius: 3.0}
      - {center: [22.643, 20.042, 1.649], radius: 3.0}
      - {center: [26.608, 19.525, 1.734], radius: 3.0}
      - {center: [30.574, 19.008, 1.818], radius: 3.0}
      - {center: [34.539, 18.491, 1.903], radius: 3.0}
      - {center: [38.505, 17.974, 1.988], radius: 3.0}
      - {center: [42.47, 17.457, 2.073], radius: 3.0}
      - {center: [46.436, 16.94, 2.158], radius: 3.0}
    oracle: {waypoints: [[40.539, 34.988, 10.575], [40.75, 22.25, 18.75], [39.75, 19.75, 19.25], [36.495, 5.034, 17.075]], planned_length: 33.1035, driven_length: 32.3313, optimal_time: 10.7771, step_limit: 65, oracle_steps: 38, min_clearance: 2.9541, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.561, average_visibility: 6.6355, dispersion: 1.5025, characteristic_dimension: 6.7106, tortuosity: 1.0707, trap_depth: 0.0, score: 0.2959}
  - name: wall_hole-medium-004
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [27.383, 42.405, 20.688], heading: -1.413, pitch: 0.0}
    target: {center: [17.998, 8.648, 22.987], radius: 2.0}
    obstacles:
      - {center: [22.757, 27.752, 44.366], radius: 3.0}
      - {center: [25.497, 26.803, 41.611], radius: 3.0}
      - {center: [28.237, 25.853, 38.855], radius: 3.0}
      - {center: [30.977, 24.904, 36.1], radius: 3.0}
      - {center: [33.717, 23.955, 33.345], radius: 3.0}
      - {center: [36.457, 23.005, 30.59], radius: 3.0}
      - {center: [39.197, 22.056, 27.835], radius: 3.0}
      - {center: [41.937, 21.106, 25.079], radius: 3.0}
      - {center: [44.677, 20.157, 22.324], radius: 3.0}
      - {center: [20.046, 28.309, 41.478], radius: 3.0}
      - {center: [22.786, 27.36, 38.723], radius: 3.0}
      - {center: [25.526, 26.41, 35.967], radius: 3.0}
      - {center: [28.266, 25.461, 33.212], radius: 3.0}
      - {center: [31.006, 24.511, 30.457], radius: 3.0}
      - {center: [33.746, 23.562, 27.702], radius: 3.0}
      - {center: [36.486, 22.613, 24.947], radius: 3.0}
      - {center: [39.226, 21.663, 22.192], radius: 3.0}
      - {center: [41.966, 20.714, 19.436], radius: 3.0}
      - {center: [17.335, 28.866, 38.59], radius: 3.0}
      - {center: [20.075, 27.917, 35.835], radius: 3.0}
      - {center: [22.815, 26.967, 33.079], radius: 3.0}
      - {center: [25.555, 26.018, 30.324], radius: 3.0}
      - {center: [28.295, 25.068, 27.569], radius: 3.0}
      - {center: [31.035, 24.119, 24.814], radius: 3.0}
      - {center: [33.775, 23.17, 22.059], radius: 3.0}
      - {center: [36.515, 22.22, 19.304], radius: 3.0}
      - {center: [39.255, 21.271, 16.548], radius: 3.0}
      - {center: [14.624, 29.423, 35.702], radius: 3.0}
      - {center: [17.364, 28.474, 32.947], radius: 3.0}
      - {center: [20.104, 27.524, 30.192], radius: 3.0}
      - {center: [22.844, 26.575, 27.436], radius: 3.0}
      - {center: [25.584, 25.625, 24.681], radius: 3.0}
      - {center: [33.804, 22.777, 16.416], radius: 3.0}
      - {center: [36.544, 21.828, 13.66], radius: 3.0}
      - {center: [11.913, 29.98, 32.814], radius: 3.0}
      - {center: [14.653, 29.03, 30.059], radius: 3.0}
      - {center: [17.393, 28.081, 27.304], radius: 3.0}
      - {center: [20.133, 27.132, 24.548], radius: 3.0}
      - {center: [22.873, 26.182, 21.793], radius: 3.0}
      - {center: [33.833, 22.385, 10.772], radius: 3.0}
      - {center: [9.202, 30.537, 29.926], radius: 3.0}
      - {center: [11.942, 29.587, 27.171], radius: 3.0}
      - {center: [14.682, 28.638, 24.416], radius: 3.0}
      - {center: [17.422, 27.689, 21.66], radius: 3.0}
      - {center: [20.162, 26.739, 18.905], radius: 3.0}
      - {center: [28.382, 23.891, 10.64], radius: 3.0}
      - {center: [31.122, 22.942, 7.884], radius: 3.0}
      - {center: [6.491, 31.094, 27.038], radius: 3.0}
      - {center: [9.231, 30.144, 24.283], radius: 3.0}
      - {center: [11.971, 29.195, 21.528], radius: 3.0}
      - {center: [14.711, 28.246, 18.772], radius: 3.0}
      - {center: [17.451, 27.296, 16.017], radius: 3.0}
      - {center: [20.191, 26.347, 13.262], radius: 3.0}
      - {center: [22.931, 25.397, 10.507], radius: 3.0}
      - {center: [25.671, 24.448, 7.752], radius: 3.0}
      - {center: [28.411, 23.499, 4.997], radius: 3.0}
      - {center: [3.78, 31.651, 24.15], radius: 3.0}
      - {center: [6.52, 30.701, 21.395], radius: 3.0}
      - {center: [9.26, 29.752, 18.64], radius: 3.0}
      - {center: [12.0, 28.803, 15.884], radius: 3.0}
      - {center: [14.74, 27.853, 13.129], radius: 3.0}
      - {center: [17.48, 26.904, 10.374], radius: 3.0}
      - {center: [20.22, 25.954, 7.619], radius: 3.0}
      - {center: [22.96, 25.005, 4.864], radius: 3.0}
      - {center: [25.7, 24.056, 2.109], radius: 3.0}
      - {center: [1.069, 32.208, 21.262], radius: 3.0}
      - {center: [3.809, 31.258, 18.507], radius: 3.0}
      - {center: [6.549, 30.309, 15.752], radius: 3.0}
      - {center: [9.289, 29.36, 12.996], radius: 3.0}
      - {center: [12.029, 28.41, 10.241], radius: 3.0}
      - {center: [14.769, 27.461, 7.486], radius: 3.0}
      - {center: [17.509, 26.511, 4.731], radius: 3.0}
      - {center: [20.249, 25.562, 1.976], radius: 3.0}
    oracle: {waypoints: [[27.383, 42.405, 20.688], [27.75, 26.75, 19.25], [27.75, 24.25, 19.25], [17.998, 8.648, 22.987]], planned_length: 36.9999, driven_length: 36.2938, optimal_time: 12.0979, step_limit: 73, oracle_steps: 38, min_clearance: 2.6739, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5003, average_visibility: 6.7917, dispersion: 1.2036, characteristic_dimension: 7.2826, tortuosity: 1.0537, trap_depth: 0.0001, score: 0.2767}
  - name: wall_hole-medium-005
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [18.193, 5.211, 26.826], heading: 2.027, pitch: 0.0}
    target: {center: [16.972, 39.568, 16.284], radius: 2.0}
    obstacles:
      - {center: [1.298, 20.446, 19.658], radius: 3.0}
      - {center: [2.818, 19.41, 16.106], radius: 3.0}
      - {center: [4.338, 18.374, 12.554], radius: 3.0}
      - {center: [5.858, 17.338, 9.002], radius: 3.0}
      - {center: [7.378, 16.302, 5.45], radius: 3.0}
      - {center: [8.897, 15.266, 1.898], radius: 3.0}
      - {center: [0.436, 24.12, 31.731], radius: 3.0}
      - {center: [1.956, 23.084, 28.179], radius: 3.0}
      - {center: [3.476, 22.048, 24.627], radius: 3.0}
      - {center: [8.035, 18.94, 13.971], radius: 3.0}
      - {center: [9.555, 17.904, 10.419], radius: 3.0}
      - {center: [11.075, 16.868, 6.867], radius: 3.0}
      - {center: [12.595, 15.833, 3.315], radius: 3.0}
      - {center: [4.133, 24.686, 33.148], radius: 3.0}
      - {center: [5.653, 23.65, 29.596], radius: 3.0}
      - {center: [7.173, 22.614, 26.044], radius: 3.0}
      - {center: [13.253, 18.471, 11.836], radius: 3.0}
      - {center: [14.773, 17.435, 8.284], radius: 3.0}
      - {center: [16.292, 16.399, 4.732], radius: 3.0}
      - {center: [7.831, 25.253, 34.565], radius: 3.0}
      - {center: [9.351, 24.217, 31.013], radius: 3.0}
      - {center: [10.871, 23.181, 27.461], radius: 3.0}
      - {center: [15.43, 20.073, 16.805], radius: 3.0}
      - {center: [16.95, 19.037, 13.253], radius: 3.0}
      - {center: [18.47, 18.001, 9.701], radius: 3.0}
      - {center: [19.99, 16.965, 6.149], radius: 3.0}
      - {center: [11.528, 25.819, 35.982], radius: 3.0}
      - {center: [13.048, 24.783, 32.43], radius: 3.0}
      - {center: [14.568, 23.747, 28.878], radius: 3.0}
      - {center: [16.088, 22.711, 25.326], radius: 3.0}
      - {center: [17.608, 21.675, 21.774], radius: 3.0}
      - {center: [19.128, 20.639, 18.222], radius: 3.0}
      - {center: [20.648, 19.603, 14.67], radius: 3.0}
      - {center: [22.168, 18.567, 11.118], radius: 3.0}
      - {center: [23.687, 17.531, 7.566], radius: 3.0}
      - {center: [15.226, 26.385, 37.399], radius: 3.0}
      - {center: [16.746, 25.349, 33.847], radius: 3.0}
      - {center: [18.266, 24.313, 30.295], radius: 3.0}
      - {center: [19.786, 23.277, 26.743], radius: 3.0}
      - {center: [21.305, 22.241, 23.191], radius: 3.0}
      - {center: [22.825, 21.205, 19.639], radius: 3.0}
      - {center: [24.345, 20.169, 16.087], radius: 3.0}
      - {center: [25.865, 19.133, 12.535], radius: 3.0}
      - {center: [27.385, 18.097, 8.983], radius: 3.0}
      - {center: [18.923, 26.951, 38.816], radius: 3.0}
      - {center: [20.443, 25.915, 35.264], radius: 3.0}
      - {center: [21.963, 24.879, 31.712], radius: 3.0}
      - {center: [23.483, 23.843, 28.16], radius: 3.0}
      - {center: [25.003, 22.807, 24.608], radius: 3.0}
      - {center: [26.523, 21.772, 21.056], radius: 3.0}
      - {center: [28.043, 20.736, 17.504], radius: 3.0}
      - {center: [29.563, 19.7, 13.952], radius: 3.0}
      - {center: [31.082, 18.664, 10.4], radius: 3.0}
      - {center: [22.621, 27.517, 40.233], radius: 3.0}
      - {center: [24.141, 26.482, 36.681], radius: 3.0}
      - {center: [25.661, 25.446, 33.129], radius: 3.0}
      - {center: [27.181, 24.41, 29.577], radius: 3.0}
      - {center: [28.7, 23.374, 26.025], radius: 3.0}
      - {center: [30.22, 22.338, 22.473], radius: 3.0}
      - {center: [31.74, 21.302, 18.921], radius: 3.0}
      - {center: [33.26, 20.266, 15.369], radius: 3.0}
      - {center: [34.78, 19.23, 11.817], radius: 3.0}
      - {center: [26.318, 28.084, 41.65], radius: 3.0}
      - {center: [27.838, 27.048, 38.098], radius: 3.0}
      - {center: [29.358, 26.012, 34.546], radius: 3.0}
      - {center: [30.878, 24.976, 30.994], radius: 3.0}
      - {center: [32.398, 23.94, 27.442], radius: 3.0}
      - {center: [33.918, 22.904, 23.89], radius: 3.0}
      - {center: [35.438, 21.868, 20.338], radius: 3.0}
      - {center: [36.958, 20.832, 16.786], radius: 3.0}
      - {center: [38.477, 19.796, 13.234], radius: 3.0}
    oracle: {waypoints: [[18.193, 5.211, 26.826], [11.75, 21.25, 21.25], [16.972, 39.568, 16.284]], planned_length: 37.8464, driven_length: 36.3307, optimal_time: 12.1102, step_limit: 73, oracle_steps: 39, min_clearance: 2.6099, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5956, average_visibility: 6.7801, dispersion: 1.1721, characteristic_dimension: 6.9971, tortuosity: 1.0525, trap_depth: 0.1008, score: 0.2799}
  - name: wall_hole-medium-006
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 62
    start: {position: [16.47, 26.442, 17.605], heading: 0.979, pitch: 0.0}
    target: {center: [44.77, 40.468, 15.542], radius: 2.0}
    obstacles:
      - {center: [23.082, 46.615, 3.534], radius: 3.0}
      - {center: [24.768, 43.088, 2.682], radius: 3.0}
      - {center: [26.453, 39.562, 1.831], radius: 3.0}
      - {center: [28.138, 36.036, 0.979], radius: 3.0}
      - {center: [29.824, 32.51, 0.127], radius: 3.0}
      - {center: [22.004, 49.489, 8.286], radius: 3.0}
      - {center: [23.689, 45.963, 7.434], radius: 3.0}
      - {center: [25.375, 42.437, 6.582], radius: 3.0}
      - {center: [27.06, 38.91, 5.73], radius: 3.0}
      - {center: [28.746, 35.384, 4.878], radius: 3.0}
      - {center: [30.431, 31.858, 4.027], radius: 3.0}
      - {center: [32.117, 28.332, 3.175], radius: 3.0}
      - {center: [33.802, 24.806, 2.323], radius: 3.0}
      - {center: [35.487, 21.28, 1.471], radius: 3.0}
      - {center: [22.611, 48.837, 12.185], radius: 3.0}
      - {center: [24.297, 45.311, 11.333], radius: 3.0}
      - {center: [25.982, 41.785, 10.482], radius: 3.0}
      - {center: [27.668, 38.259, 9.63], radius: 3.0}
      - {center: [29.353, 34.733, 8.778], radius: 3.0}
      - {center: [31.038, 31.206, 7.926], radius: 3.0}
      - {center: [32.724, 27.68, 7.074], radius: 3.0}
      - {center: [34.409, 24.154, 6.222], radius: 3.0}
      - {center: [36.095, 20.628, 5.371], radius: 3.0}
      - {center: [23.219, 48.185, 16.085], radius: 3.0}
      - {center: [24.904, 44.659, 15.233], radius: 3.0}
      - {center: [26.589, 41.133, 14.381], radius: 3.0}
      - {center: [28.275, 37.607, 13.529], radius: 3.0}
      - {center: [29.96, 34.081, 12.677], radius: 3.0}
      - {center: [31.646, 30.555, 11.826], radius: 3.0}
      - {center: [33.331, 27.028, 10.974], radius: 3.0}
      - {center: [35.016, 23.502, 10.122], radius: 3.0}
      - {center: [36.702, 19.976, 9.27], radius: 3.0}
      - {center: [23.826, 47.534, 19.984], radius: 3.0}
      - {center: [25.511, 44.007, 19.132], radius: 3.0}
      - {center: [27.197, 40.481, 18.281], radius: 3.0}
      - {center: [28.882, 36.955, 17.429], radius: 3.0}
      - {center: [33.938, 26.377, 14.873], radius: 3.0}
      - {center: [35.624, 22.851, 14.022], radius: 3.0}
      - {center: [37.309, 19.324, 13.17], radius: 3.0}
      - {center: [24.433, 46.882, 23.884], radius: 3.0}
      - {center: [26.118, 43.356, 23.032], radius: 3.0}
      - {center: [27.804, 39.83, 22.18], radius: 3.0}
      - {center: [29.489, 36.303, 21.328], radius: 3.0}
      - {center: [36.231, 22.199, 17.921], radius: 3.0}
      - {center: [37.916, 18.673, 17.069], radius: 3.0}
      - {center: [25.04, 46.23, 27.783], radius: 3.0}
      - {center: [26.726, 42.704, 26.932], radius: 3.0}
      - {center: [28.411, 39.178, 26.08], radius: 3.0}
      - {center: [30.097, 35.652, 25.228], radius: 3.0}
      - {center: [36.838, 21.547, 21.821], radius: 3.0}
      - {center: [38.524, 18.021, 20.969], radius: 3.0}
      - {center: [25.648, 45.578, 31.683], radius: 3.0}
      - {center: [27.333, 42.052, 30.831], radius: 3.0}
      - {center: [29.018, 38.526, 29.979], radius: 3.0}
      - {center: [30.704, 35.0, 29.127], radius: 3.0}
      - {center: [32.389, 31.474, 28.276], radius: 3.0}
      - {center: [34.075, 27.948, 27.424], radius: 3.0}
      - {center: [35.76, 24.421, 26.572], radius: 3.0}
      - {center: [37.446, 20.895, 25.72], radius: 3.0}
      - {center: [39.131, 17.369, 24.868], radius: 3.0}
      - {center: [26.255, 44.927, 35.582], radius: 3.0}
      - {center: [27.94, 41.4, 34.731], radius: 3.0}
      - {center: [29.626, 37.874, 33.879], radius: 3.0}
      - {center: [31.311, 34.348, 33.027], radius: 3.0}
      - {center: [32.997, 30.822, 32.175], radius: 3.0}
      - {center: [34.682, 27.296, 31.323], radius: 3.0}
      - {center: [36.367, 23.77, 30.472], radius: 3.0}
      - {center: [38.053, 20.244, 29.62], radius: 3.0}
      - {center: [39.738, 16.717, 28.768], radius: 3.0}
    oracle: {waypoints: [[16.47, 26.442, 17.605], [32.25, 32.25, 17.75], [44.77, 40.468, 15.542]], planned_length: 31.9536, driven_length: 30.5115, optimal_time: 10.1705, step_limit: 62, oracle_steps: 32, min_clearance: 2.3698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5875, average_visibility: 6.7335, dispersion: 1.2558, characteristic_dimension: 7.9005, tortuosity: 1.0095, trap_depth: 0.0, score: 0.2602}
  - name: wall_hole-medium-007
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 67
    start: {position: [10.099, 18.216, 15.975], heading: -0.406, pitch: 0.0}
    target: {center: [38.818, 5.483, 13.285], radius: 2.0}
    obstacles:
      - {center: [18.331, 0.362, 24.094], radius: 3.0}
      - {center: [19.531, 2.387, 27.328], radius: 3.0}
      - {center: [20.732, 4.411, 30.562], radius: 3.0}
      - {center: [21.932, 6.435, 33.797], radius: 3.0}
      - {center: [23.133, 8.459, 37.031], radius: 3.0}
      - {center: [18.264, 1.387, 18.531], radius: 3.0}
      - {center: [19.464, 3.411, 21.765], radius: 3.0}
      - {center: [20.665, 5.435, 24.999], radius: 3.0}
      - {center: [21.865, 7.459, 28.234], radius: 3.0}
      - {center: [23.066, 9.484, 31.468], radius: 3.0}
      - {center: [24.266, 11.508, 34.703], radius: 3.0}
      - {center: [16.996, 0.387, 9.733], radius: 3.0}
      - {center: [18.197, 2.411, 12.968], radius: 3.0}
      - {center: [19.397, 4.435, 16.202], radius: 3.0}
      - {center: [24.199, 12.532, 29.14], radius: 3.0}
      - {center: [25.4, 14.556, 32.374], radius: 3.0}
      - {center: [16.929, 1.411, 4.17], radius: 3.0}
      - {center: [18.13, 3.435, 7.405], radius: 3.0}
      - {center: [19.33, 5.459, 10.639], radius: 3.0}
      - {center: [20.531, 7.483, 13.873], radius: 3.0}
      - {center: [25.333, 15.58, 26.811], radius: 3.0}
      - {center: [26.533, 17.605, 30.045], radius: 3.0}
      - {center: [18.063, 4.459, 1.842], radius: 3.0}
      - {center: [19.263, 6.483, 5.076], radius: 3.0}
      - {center: [20.464, 8.508, 8.31], radius: 3.0}
      - {center: [21.664, 10.532, 11.545], radius: 3.0}
      - {center: [22.865, 12.556, 14.779], radius: 3.0}
      - {center: [26.466, 18.629, 24.482], radius: 3.0}
      - {center: [27.667, 20.653, 27.717], radius: 3.0}
      - {center: [20.397, 9.532, 2.747], radius: 3.0}
      - {center: [21.597, 11.556, 5.982], radius: 3.0}
      - {center: [22.798, 13.58, 9.216], radius: 3.0}
      - {center: [23.998, 15.605, 12.451], radius: 3.0}
      - {center: [25.199, 17.629, 15.685], radius: 3.0}
      - {center: [26.399, 19.653, 18.919], radius: 3.0}
      - {center: [27.6, 21.677, 22.154], radius: 3.0}
      - {center: [28.8, 23.701, 25.388], radius: 3.0}
      - {center: [21.53, 12.58, 0.419], radius: 3.0}
      - {center: [22.731, 14.604, 3.653], radius: 3.0}
      - {center: [23.931, 16.629, 6.888], radius: 3.0}
      - {center: [25.132, 18.653, 10.122], radius: 3.0}
      - {center: [26.332, 20.677, 13.356], radius: 3.0}
      - {center: [27.533, 22.701, 16.591], radius: 3.0}
      - {center: [28.733, 24.726, 19.825], radius: 3.0}
      - {center: [29.934, 26.75, 23.06], radius: 3.0}
      - {center: [23.864, 17.653, 1.325], radius: 3.0}
      - {center: [25.065, 19.677, 4.559], radius: 3.0}
      - {center: [26.265, 21.701, 7.794], radius: 3.0}
      - {center: [27.466, 23.726, 11.028], radius: 3.0}
      - {center: [28.666, 25.75, 14.262], radius: 3.0}
      - {center: [29.867, 27.774, 17.497], radius: 3.0}
      - {center: [31.067, 29.798, 20.731], radius: 3.0}
      - {center: [26.198, 22.726, 2.231], radius: 3.0}
      - {center: [27.399, 24.75, 5.465], radius: 3.0}
      - {center: [28.599, 26.774, 8.699], radius: 3.0}
      - {center: [29.8, 28.798, 11.934], radius: 3.0}
      - {center: [31.0, 30.822, 15.168], radius: 3.0}
      - {center: [32.201, 32.847, 18.403], radius: 3.0}
    oracle: {waypoints: [[10.099, 18.216, 15.975], [20.75, 9.75, 19.25], [22.25, 9.25, 19.25], [24.75, 7.75, 17.75], [38.818, 5.483, 13.285]], planned_length: 33.7869, driven_length: 33.0218, optimal_time: 11.0073, step_limit: 67, oracle_steps: 38, min_clearance: 2.6619, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.762, dispersion: 1.5377, characteristic_dimension: 7.1426, tortuosity: 1.0716, trap_depth: 0.0323, score: 0.2897}
  - name: wall_hole-medium-008
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 67
    start: {position: [7.632, 22.761, 23.446], heading: 0.334, pitch: 0.0}
    target: {center: [39.785, 33.322, 24.159], radius: 2.0}
    obstacles:
      - {center: [22.73, 32.206, 1.583], radius: 3.0}
      - {center: [23.719, 29.046, 3.827], radius: 3.0}
      - {center: [24.707, 25.886, 6.072], radius: 3.0}
      - {center: [25.695, 22.726, 8.317], radius: 3.0}
      - {center: [26.683, 19.566, 10.561], radius: 3.0}
      - {center: [27.671, 16.406, 12.806], radius: 3.0}
      - {center: [28.66, 13.246, 15.05], radius: 3.0}
      - {center: [29.648, 10.086, 17.295], radius: 3.0}
      - {center: [30.636, 6.926, 19.539], radius: 3.0}
      - {center: [21.963, 34.317, 4.893], radius: 3.0}
      - {center: [22.952, 31.157, 7.137], radius: 3.0}
      - {center: [23.94, 27.997, 9.382], radius: 3.0}
      - {center: [24.928, 24.837, 11.626], radius: 3.0}
      - {center: [25.916, 21.677, 13.871], radius: 3.0}
      - {center: [26.904, 18.518, 16.115], radius: 3.0}
      - {center: [27.893, 15.358, 18.36], radius: 3.0}
      - {center: [28.881, 12.198, 20.605], radius: 3.0}
      - {center: [29.869, 9.038, 22.849], radius: 3.0}
      - {center: [21.197, 36.429, 8.203], radius: 3.0}
      - {center: [22.185, 33.269, 10.447], radius: 3.0}
      - {center: [23.173, 30.109, 12.692], radius: 3.0}
      - {center: [26.138, 20.629, 19.425], radius: 3.0}
      - {center: [27.126, 17.469, 21.67], radius: 3.0}
      - {center: [28.114, 14.309, 23.914], radius: 3.0}
      - {center: [29.102, 11.149, 26.159], radius: 3.0}
      - {center: [20.43, 38.54, 11.512], radius: 3.0}
      - {center: [21.418, 35.38, 13.757], radius: 3.0}
      - {center: [25.371, 22.74, 22.735], radius: 3.0}
      - {center: [26.359, 19.58, 24.98], radius: 3.0}
      - {center: [27.347, 16.42, 27.224], radius: 3.0}
      - {center: [28.335, 13.26, 29.469], radius: 3.0}
      - {center: [19.663, 40.651, 14.822], radius: 3.0}
      - {center: [20.651, 37.491, 17.067], radius: 3.0}
      - {center: [21.639, 34.331, 19.311], radius: 3.0}
      - {center: [24.604, 24.851, 26.045], radius: 3.0}
      - {center: [25.592, 21.691, 28.289], radius: 3.0}
      - {center: [26.58, 18.531, 30.534], radius: 3.0}
      - {center: [27.568, 15.371, 32.779], radius: 3.0}
      - {center: [18.896, 42.762, 18.132], radius: 3.0}
      - {center: [19.884, 39.602, 20.377], radius: 3.0}
      - {center: [20.872, 36.442, 22.621], radius: 3.0}
      - {center: [21.861, 33.282, 24.866], radius: 3.0}
      - {center: [22.849, 30.122, 27.11], radius: 3.0}
      - {center: [23.837, 26.962, 29.355], radius: 3.0}
      - {center: [24.825, 23.802, 31.599], radius: 3.0}
      - {center: [25.813, 20.642, 33.844], radius: 3.0}
      - {center: [26.802, 17.482, 36.088], radius: 3.0}
      - {center: [18.129, 44.873, 21.442], radius: 3.0}
      - {center: [19.117, 41.713, 23.686], radius: 3.0}
      - {center: [20.106, 38.553, 25.931], radius: 3.0}
      - {center: [21.094, 35.393, 28.176], radius: 3.0}
      - {center: [22.082, 32.233, 30.42], radius: 3.0}
      - {center: [23.07, 29.073, 32.665], radius: 3.0}
      - {center: [24.058, 25.913, 34.909], radius: 3.0}
      - {center: [25.047, 22.753, 37.154], radius: 3.0}
      - {center: [26.035, 19.593, 39.398], radius: 3.0}
      - {center: [17.362, 46.984, 24.752], radius: 3.0}
      - {center: [18.351, 43.824, 26.996], radius: 3.0}
      - {center: [19.339, 40.664, 29.241], radius: 3.0}
      - {center: [20.327, 37.504, 31.485], radius: 3.0}
      - {center: [21.315, 34.344, 33.73], radius: 3.0}
      - {center: [22.303, 31.184, 35.974], radius: 3.0}
      - {center: [23.292, 28.024, 38.219], radius: 3.0}
      - {center: [24.28, 24.864, 40.463], radius: 3.0}
      - {center: [25.268, 21.704, 42.708], radius: 3.0}
      - {center: [16.595, 49.096, 28.062], radius: 3.0}
      - {center: [17.584, 45.936, 30.306], radius: 3.0}
      - {center: [18.572, 42.776, 32.551], radius: 3.0}
      - {center: [19.56, 39.616, 34.795], radius: 3.0}
      - {center: [20.548, 36.456, 37.04], radius: 3.0}
      - {center: [21.536, 33.296, 39.284], radius: 3.0}
      - {center: [22.525, 30.136, 41.529], radius: 3.0}
      - {center: [23.513, 26.976, 43.773], radius: 3.0}
      - {center: [24.501, 23.816, 46.018], radius: 3.0}
    oracle: {waypoints: [[7.632, 22.761, 23.446], [23.75, 28.75, 21.75], [39.785, 33.322, 24.159]], planned_length: 34.1253, driven_length: 33.2174, optimal_time: 11.0725, step_limit: 67, oracle_steps: 34, min_clearance: 2.668, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5347, average_visibility: 6.7676, dispersion: 1.2271, characteristic_dimension: 7.6787, tortuosity: 1.0081, trap_depth: 0.0663, score: 0.2651}
  - name: wall_hole-medium-009
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 72
    start: {position: [9.906, 23.222, 28.523], heading: 0.868, pitch: 0.0}
    target: {center: [36.926, 42.764, 38.955], radius: 2.0}
    obstacles:
      - {center: [18.672, 30.562, 49.351], radius: 3.0}
      - {center: [16.709, 33.867, 48.244], radius: 3.0}
      - {center: [14.746, 37.172, 47.138], radius: 3.0}
      - {center: [12.783, 40.477, 46.031], radius: 3.0}
      - {center: [10.82, 43.781, 44.924], radius: 3.0}
      - {center: [8.857, 47.086, 43.818], radius: 3.0}
      - {center: [26.167, 20.378, 49.017], radius: 3.0}
      - {center: [24.204, 23.683, 47.911], radius: 3.0}
      - {center: [22.241, 26.988, 46.804], radius: 3.0}
      - {center: [20.278, 30.292, 45.697], radius: 3.0}
      - {center: [18.315, 33.597, 44.591], radius: 3.0}
      - {center: [16.352, 36.902, 43.484], radius: 3.0}
      - {center: [14.389, 40.207, 42.377], radius: 3.0}
      - {center: [12.426, 43.512, 41.271], radius: 3.0}
      - {center: [10.463, 46.817, 40.164], radius: 3.0}
      - {center: [27.773, 20.108, 45.364], radius: 3.0}
      - {center: [25.81, 23.413, 44.257], radius: 3.0}
      - {center: [23.847, 26.718, 43.15], radius: 3.0}
      - {center: [21.884, 30.023, 42.044], radius: 3.0}
      - {center: [19.921, 33.328, 40.937], radius: 3.0}
      - {center: [14.032, 43.242, 37.617], radius: 3.0}
      - {center: [12.069, 46.547, 36.51], radius: 3.0}
      - {center: [29.378, 19.839, 41.71], radius: 3.0}
      - {center: [27.415, 23.143, 40.603], radius: 3.0}
      - {center: [25.452, 26.448, 39.497], radius: 3.0}
      - {center: [23.489, 29.753, 38.39], radius: 3.0}
      - {center: [15.637, 42.972, 33.963], radius: 3.0}
      - {center: [13.674, 46.277, 32.857], radius: 3.0}
      - {center: [30.984, 19.569, 38.056], radius: 3.0}
      - {center: [29.021, 22.874, 36.95], radius: 3.0}
      - {center: [27.058, 26.179, 35.843], radius: 3.0}
      - {center: [25.095, 29.483, 34.736], radius: 3.0}
      - {center: [23.132, 32.788, 33.63], radius: 3.0}
      - {center: [17.243, 42.703, 30.31], radius: 3.0}
      - {center: [15.28, 46.008, 29.203], radius: 3.0}
      - {center: [32.59, 19.299, 34.403], radius: 3.0}
      - {center: [30.627, 22.604, 33.296], radius: 3.0}
      - {center: [28.664, 25.909, 32.189], radius: 3.0}
      - {center: [26.701, 29.214, 31.083], radius: 3.0}
      - {center: [24.738, 32.518, 29.976], radius: 3.0}
      - {center: [22.775, 35.823, 28.869], radius: 3.0}
      - {center: [20.812, 39.128, 27.763], radius: 3.0}
      - {center: [18.849, 42.433, 26.656], radius: 3.0}
      - {center: [16.886, 45.738, 25.549], radius: 3.0}
      - {center: [34.195, 19.029, 30.749], radius: 3.0}
      - {center: [32.232, 22.334, 29.642], radius: 3.0}
      - {center: [30.269, 25.639, 28.536], radius: 3.0}
      - {center: [28.306, 28.944, 27.429], radius: 3.0}
      - {center: [26.343, 32.249, 26.322], radius: 3.0}
      - {center: [24.38, 35.554, 25.216], radius: 3.0}
      - {center: [22.417, 38.858, 24.109], radius: 3.0}
      - {center: [20.454, 42.163, 23.002], radius: 3.0}
      - {center: [18.491, 45.468, 21.896], radius: 3.0}
      - {center: [35.801, 18.76, 27.095], radius: 3.0}
      - {center: [33.838, 22.065, 25.989], radius: 3.0}
      - {center: [31.875, 25.369, 24.882], radius: 3.0}
      - {center: [29.912, 28.674, 23.775], radius: 3.0}
      - {center: [27.949, 31.979, 22.669], radius: 3.0}
      - {center: [25.986, 35.284, 21.562], radius: 3.0}
      - {center: [24.023, 38.589, 20.455], radius: 3.0}
      - {center: [22.06, 41.894, 19.349], radius: 3.0}
      - {center: [20.097, 45.198, 18.242], radius: 3.0}
      - {center: [37.407, 18.49, 23.442], radius: 3.0}
      - {center: [35.444, 21.795, 22.335], radius: 3.0}
      - {center: [33.481, 25.1, 21.228], radius: 3.0}
      - {center: [31.518, 28.405, 20.122], radius: 3.0}
      - {center: [29.555, 31.709, 19.015], radius: 3.0}
      - {center: [27.592, 35.014, 17.909], radius: 3.0}
      - {center: [25.629, 38.319, 16.802], radius: 3.0}
      - {center: [23.666, 41.624, 15.695], radius: 3.0}
      - {center: [21.703, 44.929, 14.589], radius: 3.0}
    oracle: {waypoints: [[9.906, 23.222, 28.523], [19.25, 36.25, 36.25], [35.25, 42.75, 38.75], [36.926, 42.764, 38.955]], planned_length: 36.9358, driven_length: 35.8798, optimal_time: 11.9599, step_limit: 72, oracle_steps: 40, min_clearance: 2.3698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.8204, dispersion: 1.1588, characteristic_dimension: 8.9157, tortuosity: 1.0571, trap_depth: 0.3968, score: 0.26}
  - name: wall_hole-medium-010
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 72
    start: {position: [33.44, 44.977, 18.557], heading: -1.947, pitch: 0.0}
    target: {center: [29.862, 10.294, 22.064], radius: 2.0}
    obstacles:
      - {center: [16.423, 28.94, 37.109], radius: 3.0}
      - {center: [20.396, 28.512, 36.934], radius: 3.0}
      - {center: [24.369, 28.085, 36.759], radius: 3.0}
      - {center: [28.343, 27.657, 36.584], radius: 3.0}
      - {center: [32.316, 27.23, 36.41], radius: 3.0}
      - {center: [36.289, 26.802, 36.235], radius: 3.0}
      - {center: [40.262, 26.375, 36.06], radius: 3.0}
      - {center: [44.236, 25.947, 35.885], radius: 3.0}
      - {center: [48.209, 25.52, 35.71], radius: 3.0}
      - {center: [16.207, 28.56, 33.133], radius: 3.0}
      - {center: [20.18, 28.133, 32.958], radius: 3.0}
      - {center: [24.154, 27.705, 32.783], radius: 3.0}
      - {center: [28.127, 27.278, 32.608], radius: 3.0}
      - {center: [32.1, 26.85, 32.433], radius: 3.0}
      - {center: [36.073, 26.422, 32.259], radius: 3.0}
      - {center: [40.047, 25.995, 32.084], radius: 3.0}
      - {center: [44.02, 25.567, 31.909], radius: 3.0}
      - {center: [47.993, 25.14, 31.734], radius: 3.0}
      - {center: [15.991, 28.18, 29.156], radius: 3.0}
      - {center: [19.965, 27.753, 28.982], radius: 3.0}
      - {center: [23.938, 27.325, 28.807], radius: 3.0}
      - {center: [27.911, 26.898, 28.632], radius: 3.0}
      - {center: [31.884, 26.47, 28.457], radius: 3.0}
      - {center: [35.858, 26.043, 28.283], radius: 3.0}
      - {center: [39.831, 25.615, 28.108], radius: 3.0}
      - {center: [43.804, 25.188, 27.933], radius: 3.0}
      - {center: [47.777, 24.76, 27.758], radius: 3.0}
      - {center: [15.776, 27.801, 25.18], radius: 3.0}
      - {center: [19.749, 27.373, 25.006], radius: 3.0}
      - {center: [23.722, 26.946, 24.831], radius: 3.0}
      - {center: [27.695, 26.518, 24.656], radius: 3.0}
      - {center: [31.669, 26.091, 24.481], radius: 3.0}
      - {center: [35.642, 25.663, 24.306], radius: 3.0}
      - {center: [39.615, 25.235, 24.132], radius: 3.0}
      - {center: [43.588, 24.808, 23.957], radius: 3.0}
      - {center: [47.562, 24.38, 23.782], radius: 3.0}
      - {center: [15.56, 27.421, 21.204], radius: 3.0}
      - {center: [19.533, 26.993, 21.029], radius: 3.0}
      - {center: [31.453, 25.711, 20.505], radius: 3.0}
      - {center: [35.426, 25.283, 20.33], radius: 3.0}
      - {center: [39.399, 24.856, 20.156], radius: 3.0}
      - {center: [43.373, 24.428, 19.981], radius: 3.0}
      - {center: [47.346, 24.001, 19.806], radius: 3.0}
      - {center: [15.344, 27.041, 17.228], radius: 3.0}
      - {center: [19.317, 26.614, 17.053], radius: 3.0}
      - {center: [35.21, 24.904, 16.354], radius: 3.0}
      - {center: [39.184, 24.476, 16.18], radius: 3.0}
      - {center: [43.157, 24.049, 16.005], radius: 3.0}
      - {center: [47.13, 23.621, 15.83], radius: 3.0}
      - {center: [15.128, 26.662, 13.252], radius: 3.0}
      - {center: [19.102, 26.234, 13.077], radius: 3.0}
      - {center: [31.021, 24.951, 12.553], radius: 3.0}
      - {center: [34.995, 24.524, 12.378], radius: 3.0}
      - {center: [38.968, 24.096, 12.203], radius: 3.0}
      - {center: [42.941, 23.669, 12.029], radius: 3.0}
      - {center: [46.914, 23.241, 11.854], radius: 3.0}
      - {center: [14.913, 26.282, 9.276], radius: 3.0}
      - {center: [18.886, 25.854, 9.101], radius: 3.0}
      - {center: [22.859, 25.427, 8.926], radius: 3.0}
      - {center: [26.832, 24.999, 8.752], radius: 3.0}
      - {center: [30.806, 24.572, 8.577], radius: 3.0}
      - {center: [34.779, 24.144, 8.402], radius: 3.0}
      - {center: [38.752, 23.717, 8.227], radius: 3.0}
      - {center: [42.725, 23.289, 8.053], radius: 3.0}
      - {center: [46.699, 22.862, 7.878], radius: 3.0}
      - {center: [14.697, 25.902, 5.3], radius: 3.0}
      - {center: [18.67, 25.475, 5.125], radius: 3.0}
      - {center: [22.643, 25.047, 4.95], radius: 3.0}
      - {center: [26.617, 24.62, 4.776], radius: 3.0}
      - {center: [30.59, 24.192, 4.601], radius: 3.0}
      - {center: [34.563, 23.764, 4.426], radius: 3.0}
      - {center: [38.536, 23.337, 4.251], radius: 3.0}
      - {center: [42.51, 22.909, 4.077], radius: 3.0}
      - {center: [46.483, 22.482, 3.902], radius: 3.0}
    oracle: {waypoints: [[33.44, 44.977, 18.557], [26.25, 26.25, 18.25], [26.25, 23.25, 18.75], [29.862, 10.294, 22.064]], planned_length: 36.9559, driven_length: 35.7279, optimal_time: 11.9093, step_limit: 72, oracle_steps: 37, min_clearance: 2.5409, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5228, average_visibility: 6.7984, dispersion: 1.1678, characteristic_dimension: 7.0268, tortuosity: 1.0546, trap_depth: 0.0032, score: 0.2792}
  - name: wall_hole-medium-011
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 63
    start: {position: [34.489, 37.488, 24.932], heading: -3.14, pitch: 0.0}
    target: {center: [5.846, 26.853, 25.725], radius: 2.0}
    obstacles:
      - {center: [16.93, 39.459, 46.53], radius: 3.0}
      - {center: [18.158, 36.03, 44.878], radius: 3.0}
      - {center: [19.385, 32.6, 43.226], radius: 3.0}
      - {center: [20.613, 29.17, 41.573], radius: 3.0}
      - {center: [21.841, 25.74, 39.921], radius: 3.0}
      - {center: [23.069, 22.311, 38.269], radius: 3.0}
      - {center: [24.297, 18.881, 36.617], radius: 3.0}
      - {center: [25.524, 15.451, 34.965], radius: 3.0}
      - {center: [26.752, 12.021, 33.313], radius: 3.0}
      - {center: [16.266, 40.976, 42.888], radius: 3.0}
      - {center: [17.494, 37.546, 41.236], radius: 3.0}
      - {center: [18.722, 34.116, 39.584], radius: 3.0}
      - {center: [19.949, 30.686, 37.932], radius: 3.0}
      - {center: [21.177, 27.257, 36.28], radius: 3.0}
      - {center: [22.405, 23.827, 34.628], radius: 3.0}
      - {center: [23.633, 20.397, 32.976], radius: 3.0}
      - {center: [24.86, 16.967, 31.324], radius: 3.0}
      - {center: [26.088, 13.538, 29.672], radius: 3.0}
      - {center: [15.602, 42.492, 39.247], radius: 3.0}
      - {center: [16.83, 39.062, 37.595], radius: 3.0}
      - {center: [18.058, 35.633, 35.943], radius: 3.0}
      - {center: [19.285, 32.203, 34.291], radius: 3.0}
      - {center: [20.513, 28.773, 32.639], radius: 3.0}
      - {center: [21.741, 25.343, 30.986], radius: 3.0}
      - {center: [22.969, 21.914, 29.334], radius: 3.0}
      - {center: [24.197, 18.484, 27.682], radius: 3.0}
      - {center: [25.424, 15.054, 26.03], radius: 3.0}
      - {center: [14.938, 44.008, 35.605], radius: 3.0}
      - {center: [16.166, 40.579, 33.953], radius: 3.0}
      - {center: [19.849, 30.289, 28.997], radius: 3.0}
      - {center: [21.077, 26.86, 27.345], radius: 3.0}
      - {center: [22.305, 23.43, 25.693], radius: 3.0}
      - {center: [23.533, 20.0, 24.041], radius: 3.0}
      - {center: [24.761, 16.57, 22.389], radius: 3.0}
      - {center: [14.274, 45.525, 31.964], radius: 3.0}
      - {center: [15.502, 42.095, 30.312], radius: 3.0}
      - {center: [20.413, 28.376, 23.704], radius: 3.0}
      - {center: [21.641, 24.946, 22.052], radius: 3.0}
      - {center: [22.869, 21.517, 20.4], radius: 3.0}
      - {center: [24.097, 18.087, 18.747], radius: 3.0}
      - {center: [13.611, 47.041, 28.323], radius: 3.0}
      - {center: [14.838, 43.611, 26.67], radius: 3.0}
      - {center: [18.522, 33.322, 21.714], radius: 3.0}
      - {center: [19.75, 29.892, 20.062], radius: 3.0}
      - {center: [20.977, 26.463, 18.41], radius: 3.0}
      - {center: [22.205, 23.033, 16.758], radius: 3.0}
      - {center: [23.433, 19.603, 15.106], radius: 3.0}
      - {center: [12.947, 48.558, 24.681], radius: 3.0}
      - {center: [14.175, 45.128, 23.029], radius: 3.0}
      - {center: [15.402, 41.698, 21.377], radius: 3.0}
      - {center: [16.63, 38.268, 19.725], radius: 3.0}
      - {center: [17.858, 34.839, 18.073], radius: 3.0}
      - {center: [19.086, 31.409, 16.421], radius: 3.0}
      - {center: [20.314, 27.979, 14.769], radius: 3.0}
      - {center: [21.541, 24.549, 13.117], radius: 3.0}
      - {center: [22.769, 21.12, 11.465], radius: 3.0}
      - {center: [13.511, 46.644, 19.388], radius: 3.0}
      - {center: [14.739, 43.214, 17.736], radius: 3.0}
      - {center: [15.966, 39.785, 16.084], radius: 3.0}
      - {center: [17.194, 36.355, 14.431], radius: 3.0}
      - {center: [18.422, 32.925, 12.779], radius: 3.0}
      - {center: [19.65, 29.495, 11.127], radius: 3.0}
      - {center: [20.878, 26.066, 9.475], radius: 3.0}
      - {center: [22.105, 22.636, 7.823], radius: 3.0}
      - {center: [12.847, 48.161, 15.746], radius: 3.0}
      - {center: [14.075, 44.731, 14.094], radius: 3.0}
      - {center: [15.302, 41.301, 12.442], radius: 3.0}
      - {center: [16.53, 37.871, 10.79], radius: 3.0}
      - {center: [17.758, 34.442, 9.138], radius: 3.0}
      - {center: [18.986, 31.012, 7.486], radius: 3.0}
      - {center: [20.214, 27.582, 5.834], radius: 3.0}
      - {center: [21.441, 24.152, 4.182], radius: 3.0}
    oracle: {waypoints: [[34.489, 37.488, 24.932], [17.25, 37.25, 25.75], [5.846, 26.853, 25.725]], planned_length: 32.6921, driven_length: 31.0082, optimal_time: 10.3361, step_limit: 63, oracle_steps: 33, min_clearance: 2.6537, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5138, average_visibility: 6.8226, dispersion: 1.0859, characteristic_dimension: 7.1258, tortuosity: 1.0696, trap_depth: 0.1663, score: 0.2818}
  - name: wall_hole-medium-012
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [5.246, 8.649, 43.167], heading: 1.306, pitch: 0.0}
    target: {center: [16.047, 35.053, 33.201], radius: 2.0}
    obstacles:
      - {center: [9.451, 14.669, 16.757], radius: 3.0}
      - {center: [12.253, 14.6, 19.611], radius: 3.0}
      - {center: [15.055, 14.531, 22.464], radius: 3.0}
      - {center: [17.857, 14.462, 25.318], radius: 3.0}
      - {center: [20.66, 14.393, 28.172], radius: 3.0}
      - {center: [23.462, 14.324, 31.025], radius: 3.0}
      - {center: [26.264, 14.254, 33.879], radius: 3.0}
      - {center: [29.066, 14.185, 36.733], radius: 3.0}
      - {center: [31.868, 14.116, 39.587], radius: 3.0}
      - {center: [6.981, 16.613, 19.23], radius: 3.0}
      - {center: [9.783, 16.544, 22.084], radius: 3.0}
      - {center: [12.585, 16.475, 24.937], radius: 3.0}
      - {center: [15.387, 16.406, 27.791], radius: 3.0}
      - {center: [18.189, 16.337, 30.645], radius: 3.0}
      - {center: [20.991, 16.268, 33.499], radius: 3.0}
      - {center: [23.793, 16.199, 36.352], radius: 3.0}
      - {center: [26.595, 16.13, 39.206], radius: 3.0}
      - {center: [29.397, 16.06, 42.06], radius: 3.0}
      - {center: [4.51, 18.557, 21.703], radius: 3.0}
      - {center: [7.312, 18.488, 24.557], radius: 3.0}
      - {center: [15.718, 18.281, 33.118], radius: 3.0}
      - {center: [18.52, 18.212, 35.972], radius: 3.0}
      - {center: [21.322, 18.143, 38.825], radius: 3.0}
      - {center: [24.124, 18.074, 41.679], radius: 3.0}
      - {center: [26.926, 18.005, 44.533], radius: 3.0}
      - {center: [2.039, 20.502, 24.176], radius: 3.0}
      - {center: [13.248, 20.225, 35.591], radius: 3.0}
      - {center: [16.05, 20.156, 38.445], radius: 3.0}
      - {center: [18.852, 20.087, 41.298], radius: 3.0}
      - {center: [21.654, 20.018, 44.152], radius: 3.0}
      - {center: [24.456, 19.949, 47.006], radius: 3.0}
      - {center: [2.371, 22.377, 29.503], radius: 3.0}
      - {center: [10.777, 22.169, 38.064], radius: 3.0}
      - {center: [13.579, 22.1, 40.918], radius: 3.0}
      - {center: [16.381, 22.031, 43.771], radius: 3.0}
      - {center: [19.183, 21.962, 46.625], radius: 3.0}
      - {center: [21.985, 21.893, 49.479], radius: 3.0}
      - {center: [2.702, 24.252, 34.83], radius: 3.0}
      - {center: [5.504, 24.183, 37.683], radius: 3.0}
      - {center: [8.306, 24.114, 40.537], radius: 3.0}
      - {center: [11.108, 24.045, 43.391], radius: 3.0}
      - {center: [13.91, 23.975, 46.244], radius: 3.0}
      - {center: [16.712, 23.906, 49.098], radius: 3.0}
      - {center: [0.231, 26.196, 37.303], radius: 3.0}
      - {center: [3.033, 26.127, 40.156], radius: 3.0}
      - {center: [5.836, 26.058, 43.01], radius: 3.0}
      - {center: [8.638, 25.989, 45.864], radius: 3.0}
      - {center: [11.44, 25.92, 48.717], radius: 3.0}
      - {center: [0.563, 28.071, 42.629], radius: 3.0}
      - {center: [3.365, 28.002, 45.483], radius: 3.0}
      - {center: [6.167, 27.933, 48.337], radius: 3.0}
      - {center: [0.894, 29.946, 47.956], radius: 3.0}
    oracle: {waypoints: [[5.246, 8.649, 43.167], [7.75, 19.75, 33.75], [8.75, 22.25, 32.75], [16.047, 35.053, 33.201]], planned_length: 32.3866, driven_length: 32.3608, optimal_time: 10.7869, step_limit: 65, oracle_steps: 39, min_clearance: 2.9959, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5568, average_visibility: 6.6946, dispersion: 1.8728, characteristic_dimension: 7.003, tortuosity: 1.0718, trap_depth: 0.065, score: 0.2997}
  - name: wall_hole-medium-013
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [7.182, 43.691, 11.14], heading: -1.088, pitch: 0.0}
    target: {center: [25.181, 16.223, 10.843], radius: 2.0}
    obstacles:
      - {center: [6.232, 22.671, 29.968], radius: 3.0}
      - {center: [9.5, 24.821, 29.135], radius: 3.0}
      - {center: [12.768, 26.972, 28.302], radius: 3.0}
      - {center: [16.037, 29.122, 27.469], radius: 3.0}
      - {center: [19.305, 31.273, 26.636], radius: 3.0}
      - {center: [22.573, 33.423, 25.802], radius: 3.0}
      - {center: [25.841, 35.574, 24.969], radius: 3.0}
      - {center: [29.109, 37.724, 24.136], radius: 3.0}
      - {center: [32.377, 39.875, 23.303], radius: 3.0}
      - {center: [5.516, 22.244, 26.056], radius: 3.0}
      - {center: [8.784, 24.394, 25.223], radius: 3.0}
      - {center: [12.052, 26.545, 24.39], radius: 3.0}
      - {center: [15.32, 28.695, 23.557], radius: 3.0}
      - {center: [18.588, 30.846, 22.723], radius: 3.0}
      - {center: [21.857, 32.996, 21.89], radius: 3.0}
      - {center: [25.125, 35.147, 21.057], radius: 3.0}
      - {center: [28.393, 37.297, 20.224], radius: 3.0}
      - {center: [31.661, 39.448, 19.39], radius: 3.0}
      - {center: [4.799, 21.816, 22.144], radius: 3.0}
      - {center: [8.068, 23.967, 21.311], radius: 3.0}
      - {center: [11.336, 26.117, 20.478], radius: 3.0}
      - {center: [14.604, 28.268, 19.645], radius: 3.0}
      - {center: [17.872, 30.418, 18.811], radius: 3.0}
      - {center: [21.14, 32.569, 17.978], radius: 3.0}
      - {center: [24.408, 34.719, 17.145], radius: 3.0}
      - {center: [27.677, 36.87, 16.312], radius: 3.0}
      - {center: [30.945, 39.021, 15.478], radius: 3.0}
      - {center: [4.083, 21.389, 18.232], radius: 3.0}
      - {center: [7.351, 23.54, 17.399], radius: 3.0}
      - {center: [10.619, 25.69, 16.566], radius: 3.0}
      - {center: [13.888, 27.841, 15.732], radius: 3.0}
      - {center: [17.156, 29.991, 14.899], radius: 3.0}
      - {center: [20.424, 32.142, 14.066], radius: 3.0}
      - {center: [23.692, 34.292, 13.233], radius: 3.0}
      - {center: [26.96, 36.443, 12.4], radius: 3.0}
      - {center: [30.228, 38.593, 11.566], radius: 3.0}
      - {center: [3.367, 20.962, 14.32], radius: 3.0}
      - {center: [6.635, 23.112, 13.487], radius: 3.0}
      - {center: [9.903, 25.263, 12.654], radius: 3.0}
      - {center: [19.708, 31.715, 10.154], radius: 3.0}
      - {center: [22.976, 33.865, 9.321], radius: 3.0}
      - {center: [26.244, 36.016, 8.487], radius: 3.0}
      - {center: [29.512, 38.166, 7.654], radius: 3.0}
      - {center: [2.65, 20.535, 10.408], radius: 3.0}
      - {center: [5.919, 22.685, 9.575], radius: 3.0}
      - {center: [18.991, 31.287, 6.242], radius: 3.0}
      - {center: [22.26, 33.438, 5.409], radius: 3.0}
      - {center: [25.528, 35.588, 4.575], radius: 3.0}
      - {center: [28.796, 37.739, 3.742], radius: 3.0}
      - {center: [1.934, 20.108, 6.496], radius: 3.0}
      - {center: [5.202, 22.258, 5.663], radius: 3.0}
      - {center: [8.471, 24.409, 4.829], radius: 3.0}
      - {center: [18.275, 30.86, 2.33], radius: 3.0}
      - {center: [21.543, 33.011, 1.497], radius: 3.0}
      - {center: [24.811, 35.161, 0.663], radius: 3.0}
      - {center: [1.218, 19.68, 2.584], radius: 3.0}
      - {center: [4.486, 21.831, 1.751], radius: 3.0}
      - {center: [7.754, 23.981, 0.917], radius: 3.0}
      - {center: [11.022, 26.132, 0.084], radius: 3.0}
    oracle: {waypoints: [[7.182, 43.691, 11.14], [14.25, 28.75, 10.25], [25.181, 16.223, 10.843]], planned_length: 33.1886, driven_length: 32.1851, optimal_time: 10.7284, step_limit: 65, oracle_steps: 33, min_clearance: 2.6311, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.7357, dispersion: 1.2488, characteristic_dimension: 7.2404, tortuosity: 1.0106, trap_depth: 0.0, score: 0.2727}
  - name: wall_hole-medium-014
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 66
    start: {position: [5.107, 43.972, 44.246], heading: -1.762, pitch: 0.0}
    target: {center: [8.603, 12.627, 41.648], radius: 2.0}
    obstacles:
      - {center: [22.614, 31.197, 47.121], radius: 3.0}
      - {center: [24.468, 31.695, 43.611], radius: 3.0}
      - {center: [26.321, 32.192, 40.101], radius: 3.0}
      - {center: [28.174, 32.69, 36.592], radius: 3.0}
      - {center: [17.244, 30.464, 48.739], radius: 3.0}
      - {center: [19.097, 30.961, 45.23], radius: 3.0}
      - {center: [20.951, 31.459, 41.72], radius: 3.0}
      - {center: [22.804, 31.957, 38.211], radius: 3.0}
      - {center: [24.657, 32.454, 34.701], radius: 3.0}
      - {center: [13.727, 30.228, 46.849], radius: 3.0}
      - {center: [15.58, 30.726, 43.339], radius: 3.0}
      - {center: [17.434, 31.224, 39.83], radius: 3.0}
      - {center: [19.287, 31.721, 36.32], radius: 3.0}
      - {center: [21.14, 32.219, 32.81], radius: 3.0}
      - {center: [8.356, 29.495, 48.468], radius: 3.0}
      - {center: [10.21, 29.993, 44.958], radius: 3.0}
      - {center: [12.063, 30.49, 41.449], radius: 3.0}
      - {center: [13.916, 30.988, 37.939], radius: 3.0}
      - {center: [15.77, 31.486, 34.429], radius: 3.0}
      - {center: [17.623, 31.983, 30.92], radius: 3.0}
      - {center: [6.693, 29.757, 43.067], radius: 3.0}
      - {center: [8.546, 30.255, 39.558], radius: 3.0}
      - {center: [10.399, 30.753, 36.048], radius: 3.0}
      - {center: [12.253, 31.25, 32.539], radius: 3.0}
      - {center: [14.106, 31.748, 29.029], radius: 3.0}
      - {center: [5.029, 30.019, 37.667], radius: 3.0}
      - {center: [6.882, 30.517, 34.158], radius: 3.0}
      - {center: [8.736, 31.015, 30.648], radius: 3.0}
      - {center: [10.589, 31.512, 27.138], radius: 3.0}
      - {center: [1.512, 29.784, 35.777], radius: 3.0}
      - {center: [3.365, 30.282, 32.267], radius: 3.0}
      - {center: [5.219, 30.779, 28.757], radius: 3.0}
      - {center: [7.072, 31.277, 25.248], radius: 3.0}
      - {center: [1.701, 30.544, 26.867], radius: 3.0}
      - {center: [3.555, 31.041, 23.357], radius: 3.0}
      - {center: [0.038, 30.806, 21.466], radius: 3.0}
    oracle: {waypoints: [[5.107, 43.972, 44.246], [2.75, 29.75, 47.25], [3.75, 26.25, 46.75], [8.603, 12.627, 41.648]], planned_length: 33.7351, driven_length: 32.8053, optimal_time: 10.9351, step_limit: 66, oracle_steps: 35, min_clearance: 2.6581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.2066, dispersion: 2.4755, characteristic_dimension: 5.6258, tortuosity: 1.066, trap_depth: 0.1006, score: 0.3461}
  - name: wall_hole-medium-015
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 70
    start: {position: [28.97, 40.808, 33.481], heading: -2.3, pitch: 0.0}
    target: {center: [6.22, 17.088, 25.5], radius: 2.0}
    obstacles:
      - {center: [16.156, 37.248, 8.489], radius: 3.0}
      - {center: [14.241, 37.925, 11.935], radius: 3.0}
      - {center: [12.326, 38.602, 15.381], radius: 3.0}
      - {center: [10.412, 39.279, 18.827], radius: 3.0}
      - {center: [8.497, 39.955, 22.274], radius: 3.0}
      - {center: [6.582, 40.632, 25.72], radius: 3.0}
      - {center: [4.668, 41.309, 29.166], radius: 3.0}
      - {center: [2.753, 41.986, 32.612], radius: 3.0}
      - {center: [0.838, 42.663, 36.058], radius: 3.0}
      - {center: [18.413, 34.478, 10.287], radius: 3.0}
      - {center: [16.498, 35.155, 13.733], radius: 3.0}
      - {center: [14.583, 35.832, 17.179], radius: 3.0}
      - {center: [12.669, 36.509, 20.626], radius: 3.0}
      - {center: [10.754, 37.185, 24.072], radius: 3.0}
      - {center: [8.839, 37.862, 27.518], radius: 3.0}
      - {center: [6.925, 38.539, 30.964], radius: 3.0}
      - {center: [5.01, 39.216, 34.41], radius: 3.0}
      - {center: [3.095, 39.893, 37.856], radius: 3.0}
      - {center: [20.67, 31.708, 12.085], radius: 3.0}
      - {center: [18.755, 32.385, 15.531], radius: 3.0}
      - {center: [13.011, 34.416, 25.87], radius: 3.0}
      - {center: [11.097, 35.092, 29.316], radius: 3.0}
      - {center: [9.182, 35.769, 32.762], radius: 3.0}
      - {center: [7.267, 36.446, 36.208], radius: 3.0}
      - {center: [5.353, 37.123, 39.654], radius: 3.0}
      - {center: [22.927, 28.938, 13.883], radius: 3.0}
      - {center: [15.268, 31.646, 27.668], radius: 3.0}
      - {center: [13.354, 32.323, 31.114], radius: 3.0}
      - {center: [11.439, 32.999, 34.56], radius: 3.0}
      - {center: [9.524, 33.676, 38.006], radius: 3.0}
      - {center: [7.61, 34.353, 41.452], radius: 3.0}
      - {center: [25.184, 26.169, 15.681], radius: 3.0}
      - {center: [23.27, 26.845, 19.127], radius: 3.0}
      - {center: [17.526, 28.876, 29.466], radius: 3.0}
      - {center: [15.611, 29.553, 32.912], radius: 3.0}
      - {center: [13.696, 30.229, 36.358], radius: 3.0}
      - {center: [11.782, 30.906, 39.804], radius: 3.0}
      - {center: [9.867, 31.583, 43.251], radius: 3.0}
      - {center: [27.441, 23.399, 17.479], radius: 3.0}
      - {center: [25.527, 24.075, 20.925], radius: 3.0}
      - {center: [23.612, 24.752, 24.372], radius: 3.0}
      - {center: [21.697, 25.429, 27.818], radius: 3.0}
      - {center: [19.783, 26.106, 31.264], radius: 3.0}
      - {center: [17.868, 26.783, 34.71], radius: 3.0}
      - {center: [15.953, 27.46, 38.156], radius: 3.0}
      - {center: [14.039, 28.136, 41.602], radius: 3.0}
      - {center: [12.124, 28.813, 45.049], radius: 3.0}
      - {center: [29.698, 20.629, 19.277], radius: 3.0}
      - {center: [27.784, 21.306, 22.724], radius: 3.0}
      - {center: [25.869, 21.982, 26.17], radius: 3.0}
      - {center: [23.954, 22.659, 29.616], radius: 3.0}
      - {center: [22.04, 23.336, 33.062], radius: 3.0}
      - {center: [20.125, 24.013, 36.508], radius: 3.0}
      - {center: [18.211, 24.69, 39.954], radius: 3.0}
      - {center: [16.296, 25.367, 43.4], radius: 3.0}
      - {center: [14.381, 26.043, 46.847], radius: 3.0}
      - {center: [31.956, 17.859, 21.075], radius: 3.0}
      - {center: [30.041, 18.536, 24.522], radius: 3.0}
      - {center: [28.126, 19.213, 27.968], radius: 3.0}
      - {center: [26.212, 19.889, 31.414], radius: 3.0}
      - {center: [24.297, 20.566, 34.86], radius: 3.0}
      - {center: [22.382, 21.243, 38.306], radius: 3.0}
      - {center: [20.468, 21.92, 41.752], radius: 3.0}
      - {center: [18.553, 22.597, 45.199], radius: 3.0}
      - {center: [16.638, 23.273, 48.645], radius: 3.0}
      - {center: [34.213, 15.089, 22.874], radius: 3.0}
      - {center: [32.298, 15.766, 26.32], radius: 3.0}
      - {center: [30.383, 16.443, 29.766], radius: 3.0}
      - {center: [28.469, 17.119, 33.212], radius: 3.0}
      - {center: [26.554, 17.796, 36.658], radius: 3.0}
      - {center: [24.639, 18.473, 40.104], radius: 3.0}
      - {center: [22.725, 19.15, 43.55], radius: 3.0}
      - {center: [20.81, 19.827, 46.997], radius: 3.0}
    oracle: {waypoints: [[28.97, 40.808, 33.481], [19.75, 30.25, 24.25], [17.25, 27.75, 23.75], [6.22, 17.088, 25.5]], planned_length: 35.7946, driven_length: 34.7972, optimal_time: 11.5991, step_limit: 70, oracle_steps: 40, min_clearance: 2.9683, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5539, average_visibility: 6.7623, dispersion: 1.3471, characteristic_dimension: 8.1345, tortuosity: 1.0583, trap_depth: 0.0, score: 0.2665}
  - name: wall_hole-medium-016
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 72
    start: {position: [9.081, 17.845, 37.459], heading: 0.385, pitch: 0.0}
    target: {center: [44.324, 16.776, 30.68], radius: 2.0}
    obstacles:
      - {center: [27.819, 2.054, 40.247], radius: 3.0}
      - {center: [28.496, 4.427, 43.395], radius: 3.0}
      - {center: [29.174, 6.8, 46.543], radius: 3.0}
      - {center: [29.851, 9.174, 49.691], radius: 3.0}
      - {center: [26.11, 0.526, 31.601], radius: 3.0}
      - {center: [26.787, 2.899, 34.749], radius: 3.0}
      - {center: [27.465, 5.272, 37.897], radius: 3.0}
      - {center: [28.142, 7.645, 41.045], radius: 3.0}
      - {center: [28.82, 10.018, 44.193], radius: 3.0}
      - {center: [29.497, 12.391, 47.341], radius: 3.0}
      - {center: [25.078, 1.371, 26.104], radius: 3.0}
      - {center: [25.755, 3.744, 29.252], radius: 3.0}
      - {center: [28.465, 13.236, 41.844], radius: 3.0}
      - {center: [29.143, 15.609, 44.992], radius: 3.0}
      - {center: [29.82, 17.982, 48.14], radius: 3.0}
      - {center: [24.723, 4.589, 23.754], radius: 3.0}
      - {center: [25.401, 6.962, 26.902], radius: 3.0}
      - {center: [28.111, 16.454, 39.494], radius: 3.0}
      - {center: [28.788, 18.827, 42.642], radius: 3.0}
      - {center: [29.466, 21.2, 45.79], radius: 3.0}
      - {center: [30.143, 23.573, 48.938], radius: 3.0}
      - {center: [24.369, 7.807, 21.405], radius: 3.0}
      - {center: [25.047, 10.18, 24.553], radius: 3.0}
      - {center: [27.757, 19.672, 37.145], radius: 3.0}
      - {center: [28.434, 22.045, 40.293], radius: 3.0}
      - {center: [29.112, 24.418, 43.441], radius: 3.0}
      - {center: [29.789, 26.791, 46.589], radius: 3.0}
      - {center: [24.015, 11.025, 19.056], radius: 3.0}
      - {center: [24.692, 13.398, 22.203], radius: 3.0}
      - {center: [25.37, 15.771, 25.351], radius: 3.0}
      - {center: [26.047, 18.144, 28.499], radius: 3.0}
      - {center: [26.725, 20.517, 31.647], radius: 3.0}
      - {center: [27.402, 22.89, 34.795], radius: 3.0}
      - {center: [28.08, 25.263, 37.943], radius: 3.0}
      - {center: [28.757, 27.636, 41.091], radius: 3.0}
      - {center: [29.435, 30.009, 44.239], radius: 3.0}
      - {center: [23.66, 14.242, 16.706], radius: 3.0}
      - {center: [24.338, 16.615, 19.854], radius: 3.0}
      - {center: [25.015, 18.988, 23.002], radius: 3.0}
      - {center: [25.693, 21.362, 26.15], radius: 3.0}
      - {center: [26.37, 23.735, 29.298], radius: 3.0}
      - {center: [27.048, 26.108, 32.446], radius: 3.0}
      - {center: [27.725, 28.481, 35.594], radius: 3.0}
      - {center: [28.403, 30.854, 38.742], radius: 3.0}
      - {center: [29.08, 33.227, 41.89], radius: 3.0}
      - {center: [23.306, 17.46, 14.357], radius: 3.0}
      - {center: [23.984, 19.833, 17.505], radius: 3.0}
      - {center: [24.661, 22.206, 20.653], radius: 3.0}
      - {center: [25.339, 24.579, 23.801], radius: 3.0}
      - {center: [26.016, 26.952, 26.949], radius: 3.0}
      - {center: [26.694, 29.325, 30.096], radius: 3.0}
      - {center: [27.371, 31.698, 33.244], radius: 3.0}
      - {center: [28.049, 34.071, 36.392], radius: 3.0}
      - {center: [28.726, 36.445, 39.54], radius: 3.0}
      - {center: [22.952, 20.678, 12.007], radius: 3.0}
      - {center: [23.629, 23.051, 15.155], radius: 3.0}
      - {center: [24.307, 25.424, 18.303], radius: 3.0}
      - {center: [24.984, 27.797, 21.451], radius: 3.0}
      - {center: [25.662, 30.17, 24.599], radius: 3.0}
      - {center: [26.339, 32.543, 27.747], radius: 3.0}
      - {center: [27.017, 34.916, 30.895], radius: 3.0}
      - {center: [27.694, 37.289, 34.043], radius: 3.0}
      - {center: [28.372, 39.662, 37.191], radius: 3.0}
    oracle: {waypoints: [[9.081, 17.845, 37.459], [26.25, 15.25, 33.25], [27.75, 15.25, 33.25], [44.324, 16.776, 30.68]], planned_length: 36.2082, driven_length: 35.5654, optimal_time: 11.8551, step_limit: 72, oracle_steps: 37, min_clearance: 2.4063, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.7975, dispersion: 1.0959, characteristic_dimension: 8.1394, tortuosity: 1.0084, trap_depth: 0.0, score: 0.254}
  - name: wall_hole-medium-017
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [9.342, 36.407, 43.402], heading: -0.833, pitch: 0.0}
    target: {center: [31.032, 12.774, 36.085], radius: 2.0}
    obstacles:
      - {center: [26.024, 37.166, 21.821], radius: 3.0}
      - {center: [23.237, 34.387, 22.534], radius: 3.0}
      - {center: [20.45, 31.608, 23.247], radius: 3.0}
      - {center: [17.663, 28.829, 23.961], radius: 3.0}
      - {center: [14.875, 26.05, 24.674], radius: 3.0}
      - {center: [12.088, 23.271, 25.387], radius: 3.0}
      - {center: [9.301, 20.492, 26.101], radius: 3.0}
      - {center: [6.514, 17.713, 26.814], radius: 3.0}
      - {center: [3.726, 14.934, 27.527], radius: 3.0}
      - {center: [27.155, 37.016, 25.655], radius: 3.0}
      - {center: [24.367, 34.237, 26.368], radius: 3.0}
      - {center: [21.58, 31.458, 27.081], radius: 3.0}
      - {center: [18.793, 28.68, 27.795], radius: 3.0}
      - {center: [16.006, 25.901, 28.508], radius: 3.0}
      - {center: [13.218, 23.122, 29.221], radius: 3.0}
      - {center: [10.431, 20.343, 29.935], radius: 3.0}
      - {center: [7.644, 17.564, 30.648], radius: 3.0}
      - {center: [4.857, 14.785, 31.361], radius: 3.0}
      - {center: [28.285, 36.867, 29.489], radius: 3.0}
      - {center: [25.498, 34.088, 30.202], radius: 3.0}
      - {center: [22.71, 31.309, 30.915], radius: 3.0}
      - {center: [14.349, 22.972, 33.055], radius: 3.0}
      - {center: [11.562, 20.193, 33.769], radius: 3.0}
      - {center: [8.774, 17.414, 34.482], radius: 3.0}
      - {center: [5.987, 14.635, 35.195], radius: 3.0}
      - {center: [29.415, 36.717, 33.323], radius: 3.0}
      - {center: [26.628, 33.938, 34.036], radius: 3.0}
      - {center: [23.841, 31.159, 34.75], radius: 3.0}
      - {center: [12.692, 20.043, 37.603], radius: 3.0}
      - {center: [9.905, 17.265, 38.316], radius: 3.0}
      - {center: [7.118, 14.486, 39.029], radius: 3.0}
      - {center: [30.546, 36.568, 37.157], radius: 3.0}
      - {center: [27.758, 33.789, 37.87], radius: 3.0}
      - {center: [24.971, 31.01, 38.584], radius: 3.0}
      - {center: [16.61, 22.673, 40.724], radius: 3.0}
      - {center: [13.822, 19.894, 41.437], radius: 3.0}
      - {center: [11.035, 17.115, 42.15], radius: 3.0}
      - {center: [8.248, 14.336, 42.864], radius: 3.0}
      - {center: [31.676, 36.418, 40.991], radius: 3.0}
      - {center: [28.889, 33.639, 41.704], radius: 3.0}
      - {center: [26.102, 30.86, 42.418], radius: 3.0}
      - {center: [23.314, 28.081, 43.131], radius: 3.0}
      - {center: [20.527, 25.302, 43.844], radius: 3.0}
      - {center: [17.74, 22.523, 44.558], radius: 3.0}
      - {center: [14.953, 19.744, 45.271], radius: 3.0}
      - {center: [12.166, 16.965, 45.984], radius: 3.0}
      - {center: [9.378, 14.186, 46.698], radius: 3.0}
      - {center: [32.806, 36.269, 44.825], radius: 3.0}
      - {center: [30.019, 33.49, 45.538], radius: 3.0}
      - {center: [27.232, 30.711, 46.252], radius: 3.0}
      - {center: [24.445, 27.932, 46.965], radius: 3.0}
      - {center: [21.658, 25.153, 47.678], radius: 3.0}
      - {center: [18.87, 22.374, 48.392], radius: 3.0}
      - {center: [16.083, 19.595, 49.105], radius: 3.0}
      - {center: [13.296, 16.816, 49.818], radius: 3.0}
      - {center: [33.937, 36.119, 48.659], radius: 3.0}
      - {center: [31.15, 33.34, 49.372], radius: 3.0}
    oracle: {waypoints: [[9.342, 36.407, 43.402], [21.25, 24.25, 36.25], [31.032, 12.774, 36.085]], planned_length: 33.5395, driven_length: 32.143, optimal_time: 10.7143, step_limit: 65, oracle_steps: 35, min_clearance: 2.6915, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5176, average_visibility: 6.8425, dispersion: 1.4412, characteristic_dimension: 9.8686, tortuosity: 1.0194, trap_depth: 0.0, score: 0.2354}
  - name: wall_hole-medium-018
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 114
    start: {position: [42.819, 17.613, 6.709], heading: -2.882, pitch: 0.0}
    target: {center: [8.222, 8.204, 5.747], radius: 2.0}
    obstacles:
      - {center: [29.182, 0.305, 0.25], radius: 3.0}
      - {center: [28.913, 0.893, 4.197], radius: 3.0}
      - {center: [27.893, 4.708, 3.559], radius: 3.0}
      - {center: [23.814, 19.967, 1.006], radius: 3.0}
      - {center: [22.794, 23.782, 0.367], radius: 3.0}
      - {center: [28.643, 1.482, 8.145], radius: 3.0}
      - {center: [27.623, 5.296, 7.506], radius: 3.0}
      - {center: [26.603, 9.111, 6.868], radius: 3.0}
      - {center: [24.564, 16.741, 5.591], radius: 3.0}
      - {center: [23.544, 20.556, 4.953], radius: 3.0}
      - {center: [22.524, 24.37, 4.315], radius: 3.0}
      - {center: [21.504, 28.185, 3.676], radius: 3.0}
      - {center: [28.373, 2.07, 12.092], radius: 3.0}
      - {center: [27.353, 5.885, 11.454], radius: 3.0}
      - {center: [26.333, 9.7, 10.815], radius: 3.0}
      - {center: [25.314, 13.514, 10.177], radius: 3.0}
      - {center: [24.294, 17.329, 9.539], radius: 3.0}
      - {center: [23.274, 21.144, 8.9], radius: 3.0}
      - {center: [22.254, 24.959, 8.262], radius: 3.0}
      - {center: [21.235, 28.774, 7.623], radius: 3.0}
      - {center: [28.103, 2.659, 16.039], radius: 3.0}
      - {center: [27.083, 6.473, 15.401], radius: 3.0}
      - {center: [26.064, 10.288, 14.763], radius: 3.0}
      - {center: [25.044, 14.103, 14.124], radius: 3.0}
      - {center: [24.024, 17.918, 13.486], radius: 3.0}
      - {center: [23.004, 21.732, 12.847], radius: 3.0}
      - {center: [21.985, 25.547, 12.209], radius: 3.0}
      - {center: [20.965, 29.362, 11.571], radius: 3.0}
      - {center: [27.833, 3.247, 19.987], radius: 3.0}
      - {center: [26.814, 7.062, 19.348], radius: 3.0}
      - {center: [25.794, 10.877, 18.71], radius: 3.0}
      - {center: [24.774, 14.691, 18.071], radius: 3.0}
      - {center: [23.754, 18.506, 17.433], radius: 3.0}
      - {center: [22.735, 22.321, 16.795], radius: 3.0}
      - {center: [21.715, 26.136, 16.156], radius: 3.0}
      - {center: [20.695, 29.95, 15.518], radius: 3.0}
      - {center: [28.583, 0.021, 24.572], radius: 3.0}
      - {center: [27.564, 3.835, 23.934], radius: 3.0}
      - {center: [26.544, 7.65, 23.295], radius: 3.0}
      - {center: [25.524, 11.465, 22.657], radius: 3.0}
      - {center: [24.504, 15.28, 22.019], radius: 3.0}
      - {center: [23.485, 19.095, 21.38], radius: 3.0}
      - {center: [22.465, 22.909, 20.742], radius: 3.0}
      - {center: [21.445, 26.724, 20.104], radius: 3.0}
      - {center: [20.425, 30.539, 19.465], radius: 3.0}
    oracle: {waypoints: [[42.819, 17.613, 6.709], [23.25, 33.75, 5.25], [19.25, 33.75, 5.25], [14.75, 29.75, 5.75], [8.222, 8.204, 5.747]], planned_length: 57.961, driven_length: 56.9015, optimal_time: 18.9672, step_limit: 114, oracle_steps: 63, min_clearance: 2.6508, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5033, average_visibility: 6.759, dispersion: 1.9256, characteristic_dimension: 9.5198, tortuosity: 1.616, trap_depth: 0.0356, score: 0.3144}
  - name: wall_hole-medium-019
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 68
    start: {position: [42.17, 42.423, 29.772], heading: -2.495, pitch: 0.0}
    target: {center: [13.448, 28.019, 31.638], radius: 2.0}
    obstacles:
      - {center: [35.414, 16.897, 19.797], radius: 3.0}
      - {center: [33.633, 20.305, 18.696], radius: 3.0}
      - {center: [31.852, 23.714, 17.596], radius: 3.0}
      - {center: [30.072, 27.122, 16.496], radius: 3.0}
      - {center: [28.291, 30.531, 15.396], radius: 3.0}
      - {center: [26.51, 33.939, 14.295], radius: 3.0}
      - {center: [24.729, 37.348, 13.195], radius: 3.0}
      - {center: [22.948, 40.756, 12.095], radius: 3.0}
      - {center: [21.167, 44.165, 10.995], radius: 3.0}
      - {center: [35.119, 17.982, 23.635], radius: 3.0}
      - {center: [33.338, 21.39, 22.535], radius: 3.0}
      - {center: [31.558, 24.799, 21.435], radius: 3.0}
      - {center: [29.777, 28.208, 20.335], radius: 3.0}
      - {center: [27.996, 31.616, 19.234], radius: 3.0}
      - {center: [26.215, 35.025, 18.134], radius: 3.0}
      - {center: [24.434, 38.433, 17.034], radius: 3.0}
      - {center: [22.653, 41.842, 15.934], radius: 3.0}
      - {center: [20.872, 45.25, 14.833], radius: 3.0}
      - {center: [34.825, 19.067, 27.474], radius: 3.0}
      - {center: [33.044, 22.476, 26.374], radius: 3.0}
      - {center: [27.701, 32.701, 23.073], radius: 3.0}
      - {center: [25.92, 36.11, 21.973], radius: 3.0}
      - {center: [24.139, 39.518, 20.873], radius: 3.0}
      - {center: [22.359, 42.927, 19.772], radius: 3.0}
      - {center: [20.578, 46.335, 18.672], radius: 3.0}
      - {center: [34.53, 20.152, 31.313], radius: 3.0}
      - {center: [32.749, 23.561, 30.212], radius: 3.0}
      - {center: [25.625, 37.195, 25.811], radius: 3.0}
      - {center: [23.845, 40.603, 24.711], radius: 3.0}
      - {center: [22.064, 44.012, 23.611], radius: 3.0}
      - {center: [20.283, 47.42, 22.511], radius: 3.0}
      - {center: [34.235, 21.237, 35.151], radius: 3.0}
      - {center: [32.454, 24.646, 34.051], radius: 3.0}
      - {center: [27.112, 34.871, 30.75], radius: 3.0}
      - {center: [25.331, 38.28, 29.65], radius: 3.0}
      - {center: [23.55, 41.688, 28.55], radius: 3.0}
      - {center: [21.769, 45.097, 27.45], radius: 3.0}
      - {center: [19.988, 48.505, 26.349], radius: 3.0}
      - {center: [33.94, 22.322, 38.99], radius: 3.0}
      - {center: [32.159, 25.731, 37.89], radius: 3.0}
      - {center: [30.379, 29.139, 36.79], radius: 3.0}
      - {center: [28.598, 32.548, 35.689], radius: 3.0}
      - {center: [26.817, 35.956, 34.589], radius: 3.0}
      - {center: [25.036, 39.365, 33.489], radius: 3.0}
      - {center: [23.255, 42.773, 32.389], radius: 3.0}
      - {center: [21.474, 46.182, 31.288], radius: 3.0}
      - {center: [19.693, 49.59, 30.188], radius: 3.0}
      - {center: [33.645, 23.407, 42.829], radius: 3.0}
      - {center: [31.865, 26.816, 41.729], radius: 3.0}
      - {center: [30.084, 30.224, 40.628], radius: 3.0}
      - {center: [28.303, 33.633, 39.528], radius: 3.0}
      - {center: [26.522, 37.041, 38.428], radius: 3.0}
      - {center: [24.741, 40.45, 37.328], radius: 3.0}
      - {center: [22.96, 43.859, 36.227], radius: 3.0}
      - {center: [21.179, 47.267, 35.127], radius: 3.0}
      - {center: [33.351, 24.492, 46.668], radius: 3.0}
      - {center: [31.57, 27.901, 45.567], radius: 3.0}
      - {center: [29.789, 31.31, 44.467], radius: 3.0}
      - {center: [28.008, 34.718, 43.367], radius: 3.0}
      - {center: [26.227, 38.127, 42.267], radius: 3.0}
      - {center: [24.446, 41.535, 41.166], radius: 3.0}
      - {center: [22.666, 44.944, 40.066], radius: 3.0}
      - {center: [20.885, 48.352, 38.966], radius: 3.0}
      - {center: [31.275, 28.986, 49.406], radius: 3.0}
      - {center: [29.494, 32.395, 48.306], radius: 3.0}
      - {center: [27.713, 35.803, 47.206], radius: 3.0}
      - {center: [25.932, 39.212, 46.105], radius: 3.0}
      - {center: [24.152, 42.62, 45.005], radius: 3.0}
      - {center: [22.371, 46.029, 43.905], radius: 3.0}
      - {center: [20.59, 49.437, 42.805], radius: 3.0}
    oracle: {waypoints: [[42.17, 42.423, 29.772], [30.75, 30.75, 30.25], [27.75, 28.25, 31.75], [13.448, 28.019, 31.638]], planned_length: 34.8248, driven_length: 33.7318, optimal_time: 11.2439, step_limit: 68, oracle_steps: 37, min_clearance: 2.3812, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.734, dispersion: 1.4184, characteristic_dimension: 6.7248, tortuosity: 1.082, trap_depth: 0.0, score: 0.2949}
  - name: wall_hole-medium-020
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 67
    start: {position: [5.417, 36.309, 23.043], heading: -0.812, pitch: 0.0}
    target: {center: [23.293, 13.212, 13.269], radius: 2.0}
    obstacles:
      - {center: [13.481, 16.097, 39.051], radius: 3.0}
      - {center: [15.846, 18.721, 37.175], radius: 3.0}
      - {center: [18.212, 21.346, 35.299], radius: 3.0}
      - {center: [20.577, 23.97, 33.423], radius: 3.0}
      - {center: [22.942, 26.594, 31.547], radius: 3.0}
      - {center: [25.307, 29.219, 29.671], radius: 3.0}
      - {center: [27.672, 31.843, 27.795], radius: 3.0}
      - {center: [30.037, 34.467, 25.919], radius: 3.0}
      - {center: [32.402, 37.092, 24.044], radius: 3.0}
      - {center: [11.242, 15.759, 35.754], radius: 3.0}
      - {center: [13.607, 18.383, 33.878], radius: 3.0}
      - {center: [15.972, 21.007, 32.002], radius: 3.0}
      - {center: [18.337, 23.632, 30.126], radius: 3.0}
      - {center: [20.702, 26.256, 28.25], radius: 3.0}
      - {center: [25.432, 31.505, 24.498], radius: 3.0}
      - {center: [27.797, 34.129, 22.623], radius: 3.0}
      - {center: [30.163, 36.753, 20.747], radius: 3.0}
      - {center: [9.002, 15.42, 32.457], radius: 3.0}
      - {center: [11.367, 18.045, 30.581], radius: 3.0}
      - {center: [13.732, 20.669, 28.705], radius: 3.0}
      - {center: [16.097, 23.293, 26.829], radius: 3.0}
      - {center: [25.558, 33.791, 19.326], radius: 3.0}
      - {center: [27.923, 36.415, 17.45], radius: 3.0}
      - {center: [6.762, 15.082, 29.16], radius: 3.0}
      - {center: [9.127, 17.706, 27.284], radius: 3.0}
      - {center: [11.493, 20.331, 25.408], radius: 3.0}
      - {center: [13.858, 22.955, 23.533], radius: 3.0}
      - {center: [23.318, 33.452, 16.029], radius: 3.0}
      - {center: [25.683, 36.077, 14.153], radius: 3.0}
      - {center: [4.523, 14.744, 25.863], radius: 3.0}
      - {center: [6.888, 17.368, 23.987], radius: 3.0}
      - {center: [9.253, 19.993, 22.112], radius: 3.0}
      - {center: [11.618, 22.617, 20.236], radius: 3.0}
      - {center: [13.983, 25.241, 18.36], radius: 3.0}
      - {center: [16.348, 27.866, 16.484], radius: 3.0}
      - {center: [18.713, 30.49, 14.608], radius: 3.0}
      - {center: [21.078, 33.114, 12.732], radius: 3.0}
      - {center: [23.444, 35.739, 10.856], radius: 3.0}
      - {center: [2.283, 14.406, 22.567], radius: 3.0}
      - {center: [4.648, 17.03, 20.691], radius: 3.0}
      - {center: [7.013, 19.654, 18.815], radius: 3.0}
      - {center: [9.378, 22.279, 16.939], radius: 3.0}
      - {center: [11.743, 24.903, 15.063], radius: 3.0}
      - {center: [14.109, 27.527, 13.187], radius: 3.0}
      - {center: [16.474, 30.152, 11.311], radius: 3.0}
      - {center: [18.839, 32.776, 9.435], radius: 3.0}
      - {center: [21.204, 35.4, 7.559], radius: 3.0}
      - {center: [0.043, 14.067, 19.27], radius: 3.0}
      - {center: [2.408, 16.692, 17.394], radius: 3.0}
      - {center: [4.774, 19.316, 15.518], radius: 3.0}
      - {center: [7.139, 21.94, 13.642], radius: 3.0}
      - {center: [9.504, 24.565, 11.766], radius: 3.0}
      - {center: [11.869, 27.189, 9.89], radius: 3.0}
      - {center: [14.234, 29.813, 8.014], radius: 3.0}
      - {center: [16.599, 32.438, 6.138], radius: 3.0}
      - {center: [18.964, 35.062, 4.262], radius: 3.0}
      - {center: [0.169, 16.354, 14.097], radius: 3.0}
      - {center: [2.534, 18.978, 12.221], radius: 3.0}
      - {center: [4.899, 21.602, 10.345], radius: 3.0}
      - {center: [7.264, 24.227, 8.469], radius: 3.0}
      - {center: [9.629, 26.851, 6.593], radius: 3.0}
      - {center: [11.994, 29.475, 4.717], radius: 3.0}
      - {center: [14.359, 32.1, 2.841], radius: 3.0}
      - {center: [16.724, 34.724, 0.965], radius: 3.0}
      - {center: [0.294, 18.64, 8.924], radius: 3.0}
      - {center: [2.659, 21.264, 7.048], radius: 3.0}
      - {center: [5.024, 23.888, 5.172], radius: 3.0}
      - {center: [7.389, 26.513, 3.296], radius: 3.0}
      - {center: [9.755, 29.137, 1.42], radius: 3.0}
    oracle: {waypoints: [[5.417, 36.309, 23.043], [17.25, 27.25, 22.75], [23.25, 21.25, 16.75], [23.293, 13.212, 13.269]], planned_length: 34.0572, driven_length: 33.3598, optimal_time: 11.1199, step_limit: 67, oracle_steps: 38, min_clearance: 2.4374, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5285, average_visibility: 6.7134, dispersion: 1.3382, characteristic_dimension: 6.8776, tortuosity: 1.1058, trap_depth: 0.2814, score: 0.3008}
  - name: wall_hole-medium-021
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [11.299, 9.32, 14.778], heading: 0.489, pitch: 0.0}
    target: {center: [38.216, 30.179, 6.61], radius: 2.0}
    obstacles:
      - {center: [11.633, 30.761, 0.316], radius: 3.0}
      - {center: [14.03, 27.569, 0.064], radius: 3.0}
      - {center: [12.527, 31.127, 4.197], radius: 3.0}
      - {center: [14.925, 27.935, 3.945], radius: 3.0}
      - {center: [17.322, 24.742, 3.693], radius: 3.0}
      - {center: [26.911, 11.974, 2.686], radius: 3.0}
      - {center: [29.308, 8.782, 2.434], radius: 3.0}
      - {center: [31.706, 5.59, 2.182], radius: 3.0}
      - {center: [13.422, 31.492, 8.079], radius: 3.0}
      - {center: [15.819, 28.3, 7.827], radius: 3.0}
      - {center: [18.216, 25.108, 7.575], radius: 3.0}
      - {center: [27.806, 12.34, 6.567], radius: 3.0}
      - {center: [30.203, 9.147, 6.316], radius: 3.0}
      - {center: [32.6, 5.955, 6.064], radius: 3.0}
      - {center: [14.316, 31.858, 11.96], radius: 3.0}
      - {center: [16.714, 28.666, 11.708], radius: 3.0}
      - {center: [19.111, 25.474, 11.456], radius: 3.0}
      - {center: [21.508, 22.281, 11.204], radius: 3.0}
      - {center: [23.906, 19.089, 10.953], radius: 3.0}
      - {center: [26.303, 15.897, 10.701], radius: 3.0}
      - {center: [28.7, 12.705, 10.449], radius: 3.0}
      - {center: [31.097, 9.513, 10.197], radius: 3.0}
      - {center: [33.495, 6.321, 9.945], radius: 3.0}
      - {center: [15.211, 32.223, 15.842], radius: 3.0}
      - {center: [17.608, 29.031, 15.59], radius: 3.0}
      - {center: [20.006, 25.839, 15.338], radius: 3.0}
      - {center: [22.403, 22.647, 15.086], radius: 3.0}
      - {center: [24.8, 19.455, 14.834], radius: 3.0}
      - {center: [27.197, 16.263, 14.582], radius: 3.0}
      - {center: [29.595, 13.071, 14.33], radius: 3.0}
      - {center: [31.992, 9.879, 14.079], radius: 3.0}
      - {center: [34.389, 6.687, 13.827], radius: 3.0}
      - {center: [16.106, 32.589, 19.723], radius: 3.0}
      - {center: [18.503, 29.397, 19.471], radius: 3.0}
      - {center: [20.9, 26.205, 19.219], radius: 3.0}
      - {center: [23.297, 23.013, 18.967], radius: 3.0}
      - {center: [25.695, 19.821, 18.716], radius: 3.0}
      - {center: [28.092, 16.628, 18.464], radius: 3.0}
      - {center: [30.489, 13.436, 18.212], radius: 3.0}
      - {center: [32.887, 10.244, 17.96], radius: 3.0}
      - {center: [35.284, 7.052, 17.708], radius: 3.0}
      - {center: [17.0, 32.955, 23.605], radius: 3.0}
      - {center: [19.397, 29.762, 23.353], radius: 3.0}
      - {center: [21.795, 26.57, 23.101], radius: 3.0}
      - {center: [24.192, 23.378, 22.849], radius: 3.0}
      - {center: [26.589, 20.186, 22.597], radius: 3.0}
      - {center: [28.987, 16.994, 22.345], radius: 3.0}
      - {center: [31.384, 13.802, 22.093], radius: 3.0}
      - {center: [33.781, 10.61, 21.842], radius: 3.0}
      - {center: [36.179, 7.418, 21.59], radius: 3.0}
      - {center: [17.895, 33.32, 27.486], radius: 3.0}
      - {center: [20.292, 30.128, 27.234], radius: 3.0}
      - {center: [22.689, 26.936, 26.982], radius: 3.0}
      - {center: [25.087, 23.744, 26.73], radius: 3.0}
      - {center: [27.484, 20.552, 26.479], radius: 3.0}
      - {center: [29.881, 17.36, 26.227], radius: 3.0}
      - {center: [32.279, 14.167, 25.975], radius: 3.0}
      - {center: [34.676, 10.975, 25.723], radius: 3.0}
      - {center: [37.073, 7.783, 25.471], radius: 3.0}
    oracle: {waypoints: [[11.299, 9.32, 14.778], [21.25, 19.25, 5.75], [23.75, 21.75, 5.75], [38.216, 30.179, 6.61]], planned_length: 37.0074, driven_length: 36.3274, optimal_time: 12.1091, step_limit: 73, oracle_steps: 42, min_clearance: 2.9931, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.572, average_visibility: 6.7855, dispersion: 1.7911, characteristic_dimension: 8.7116, tortuosity: 1.0568, trap_depth: 0.0, score: 0.2657}
  - name: wall_hole-medium-022
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 68
    start: {position: [6.73, 44.497, 30.308], heading: -0.772, pitch: 0.0}
    target: {center: [21.985, 15.065, 28.659], radius: 2.0}
    obstacles:
      - {center: [33.55, 38.73, 37.473], radius: 3.0}
      - {center: [32.009, 38.135, 33.83], radius: 3.0}
      - {center: [30.468, 37.541, 30.186], radius: 3.0}
      - {center: [28.927, 36.946, 26.543], radius: 3.0}
      - {center: [27.386, 36.352, 22.9], radius: 3.0}
      - {center: [25.845, 35.757, 19.257], radius: 3.0}
      - {center: [24.304, 35.163, 15.614], radius: 3.0}
      - {center: [22.763, 34.568, 11.971], radius: 3.0}
      - {center: [21.222, 33.974, 8.328], radius: 3.0}
      - {center: [30.349, 36.979, 39.112], radius: 3.0}
      - {center: [28.808, 36.384, 35.469], radius: 3.0}
      - {center: [27.267, 35.79, 31.826], radius: 3.0}
      - {center: [25.726, 35.195, 28.183], radius: 3.0}
      - {center: [24.185, 34.601, 24.54], radius: 3.0}
      - {center: [22.644, 34.006, 20.897], radius: 3.0}
      - {center: [21.103, 33.412, 17.254], radius: 3.0}
      - {center: [19.562, 32.817, 13.611], radius: 3.0}
      - {center: [18.021, 32.223, 9.968], radius: 3.0}
      - {center: [27.148, 35.228, 40.752], radius: 3.0}
      - {center: [25.607, 34.633, 37.109], radius: 3.0}
      - {center: [24.066, 34.039, 33.466], radius: 3.0}
      - {center: [22.525, 33.444, 29.823], radius: 3.0}
      - {center: [20.984, 32.85, 26.18], radius: 3.0}
      - {center: [19.443, 32.255, 22.537], radius: 3.0}
      - {center: [17.902, 31.661, 18.894], radius: 3.0}
      - {center: [16.361, 31.066, 15.251], radius: 3.0}
      - {center: [14.82, 30.472, 11.608], radius: 3.0}
      - {center: [23.947, 33.477, 42.392], radius: 3.0}
      - {center: [22.406, 32.883, 38.749], radius: 3.0}
      - {center: [17.783, 31.099, 27.819], radius: 3.0}
      - {center: [16.242, 30.504, 24.176], radius: 3.0}
      - {center: [14.701, 29.91, 20.533], radius: 3.0}
      - {center: [13.16, 29.315, 16.89], radius: 3.0}
      - {center: [11.619, 28.721, 13.247], radius: 3.0}
      - {center: [20.746, 31.726, 44.031], radius: 3.0}
      - {center: [14.582, 29.348, 29.459], radius: 3.0}
      - {center: [13.041, 28.754, 25.816], radius: 3.0}
      - {center: [11.5, 28.159, 22.173], radius: 3.0}
      - {center: [9.959, 27.565, 18.53], radius: 3.0}
      - {center: [8.418, 26.97, 14.887], radius: 3.0}
      - {center: [17.545, 29.975, 45.671], radius: 3.0}
      - {center: [16.004, 29.381, 42.028], radius: 3.0}
      - {center: [11.381, 27.597, 31.099], radius: 3.0}
      - {center: [9.84, 27.003, 27.456], radius: 3.0}
      - {center: [8.299, 26.408, 23.813], radius: 3.0}
      - {center: [6.758, 25.814, 20.17], radius: 3.0}
      - {center: [5.217, 25.219, 16.527], radius: 3.0}
      - {center: [14.344, 28.224, 47.311], radius: 3.0}
      - {center: [12.803, 27.63, 43.668], radius: 3.0}
      - {center: [11.262, 27.035, 40.025], radius: 3.0}
      - {center: [9.721, 26.441, 36.382], radius: 3.0}
      - {center: [8.18, 25.846, 32.739], radius: 3.0}
      - {center: [6.639, 25.252, 29.095], radius: 3.0}
      - {center: [5.098, 24.657, 25.452], radius: 3.0}
      - {center: [3.557, 24.063, 21.809], radius: 3.0}
      - {center: [2.016, 23.468, 18.166], radius: 3.0}
      - {center: [11.143, 26.473, 48.95], radius: 3.0}
      - {center: [9.602, 25.879, 45.307], radius: 3.0}
      - {center: [8.061, 25.284, 41.664], radius: 3.0}
      - {center: [6.52, 24.69, 38.021], radius: 3.0}
      - {center: [4.979, 24.095, 34.378], radius: 3.0}
      - {center: [3.438, 23.501, 30.735], radius: 3.0}
      - {center: [1.897, 22.906, 27.092], radius: 3.0}
      - {center: [0.356, 22.312, 23.449], radius: 3.0}
      - {center: [6.401, 24.128, 46.947], radius: 3.0}
      - {center: [4.86, 23.533, 43.304], radius: 3.0}
      - {center: [3.319, 22.939, 39.661], radius: 3.0}
      - {center: [1.778, 22.344, 36.018], radius: 3.0}
      - {center: [0.238, 21.75, 32.375], radius: 3.0}
    oracle: {waypoints: [[6.73, 44.497, 30.308], [17.25, 31.75, 33.75], [18.25, 30.25, 33.75], [21.985, 15.065, 28.659]], planned_length: 35.1303, driven_length: 33.7641, optimal_time: 11.2547, step_limit: 68, oracle_steps: 36, min_clearance: 2.7894, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5478, average_visibility: 6.7927, dispersion: 1.4742, characteristic_dimension: 7.4082, tortuosity: 1.0584, trap_depth: 0.422, score: 0.2897}
  - name: wall_hole-medium-023
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 63
    start: {position: [5.329, 23.0, 8.641], heading: -0.019, pitch: 0.0}
    target: {center: [35.605, 18.557, 9.878], radius: 2.0}
    obstacles:
      - {center: [19.08, 1.778, 3.068], radius: 3.0}
      - {center: [19.114, 3.068, 6.854], radius: 3.0}
      - {center: [19.149, 4.358, 10.64], radius: 3.0}
      - {center: [19.184, 5.648, 14.426], radius: 3.0}
      - {center: [19.218, 6.938, 18.212], radius: 3.0}
      - {center: [19.253, 8.228, 21.998], radius: 3.0}
      - {center: [19.288, 9.518, 25.785], radius: 3.0}
      - {center: [19.322, 10.808, 29.571], radius: 3.0}
      - {center: [19.681, 5.52, 1.787], radius: 3.0}
      - {center: [19.716, 6.81, 5.574], radius: 3.0}
      - {center: [19.751, 8.1, 9.36], radius: 3.0}
      - {center: [19.854, 11.969, 20.718], radius: 3.0}
      - {center: [19.889, 13.259, 24.504], radius: 3.0}
      - {center: [19.924, 14.549, 28.29], radius: 3.0}
      - {center: [20.283, 9.261, 0.507], radius: 3.0}
      - {center: [20.317, 10.551, 4.293], radius: 3.0}
      - {center: [20.456, 15.711, 19.438], radius: 3.0}
      - {center: [20.49, 17.001, 23.224], radius: 3.0}
      - {center: [20.525, 18.291, 27.01], radius: 3.0}
      - {center: [20.919, 14.293, 3.013], radius: 3.0}
      - {center: [21.057, 19.452, 18.158], radius: 3.0}
      - {center: [21.092, 20.742, 21.944], radius: 3.0}
      - {center: [21.127, 22.032, 25.73], radius: 3.0}
      - {center: [21.52, 18.034, 1.733], radius: 3.0}
      - {center: [21.555, 19.324, 5.519], radius: 3.0}
      - {center: [21.589, 20.614, 9.305], radius: 3.0}
      - {center: [21.624, 21.904, 13.091], radius: 3.0}
      - {center: [21.659, 23.194, 16.877], radius: 3.0}
      - {center: [21.693, 24.484, 20.664], radius: 3.0}
      - {center: [21.728, 25.774, 24.45], radius: 3.0}
      - {center: [22.121, 21.776, 0.453], radius: 3.0}
      - {center: [22.156, 23.066, 4.239], radius: 3.0}
      - {center: [22.191, 24.356, 8.025], radius: 3.0}
      - {center: [22.225, 25.646, 11.811], radius: 3.0}
      - {center: [22.26, 26.936, 15.597], radius: 3.0}
      - {center: [22.295, 28.226, 19.383], radius: 3.0}
      - {center: [22.329, 29.515, 23.169], radius: 3.0}
      - {center: [22.758, 26.807, 2.958], radius: 3.0}
      - {center: [22.792, 28.097, 6.745], radius: 3.0}
      - {center: [22.827, 29.387, 10.531], radius: 3.0}
      - {center: [22.861, 30.677, 14.317], radius: 3.0}
      - {center: [22.896, 31.967, 18.103], radius: 3.0}
      - {center: [22.931, 33.257, 21.889], radius: 3.0}
      - {center: [23.359, 30.549, 1.678], radius: 3.0}
      - {center: [23.394, 31.839, 5.464], radius: 3.0}
      - {center: [23.428, 33.129, 9.25], radius: 3.0}
      - {center: [23.463, 34.419, 13.037], radius: 3.0}
      - {center: [23.498, 35.709, 16.823], radius: 3.0}
      - {center: [23.532, 36.999, 20.609], radius: 3.0}
      - {center: [23.96, 34.29, 0.398], radius: 3.0}
      - {center: [23.995, 35.58, 4.184], radius: 3.0}
      - {center: [24.03, 36.87, 7.97], radius: 3.0}
      - {center: [24.064, 38.16, 11.756], radius: 3.0}
      - {center: [24.099, 39.45, 15.543], radius: 3.0}
      - {center: [24.134, 40.74, 19.329], radius: 3.0}
    oracle: {waypoints: [[5.329, 23.0, 8.641], [20.75, 14.75, 9.75], [24.75, 15.75, 9.75], [35.605, 18.557, 9.878]], planned_length: 32.8602, driven_length: 31.4791, optimal_time: 10.493, step_limit: 63, oracle_steps: 34, min_clearance: 2.3732, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.7413, dispersion: 1.3233, characteristic_dimension: 6.8623, tortuosity: 1.073, trap_depth: 0.0, score: 0.2894}
  - name: wall_hole-medium-024
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 77
    start: {position: [41.441, 9.091, 26.924], heading: 3.028, pitch: 0.0}
    target: {center: [9.778, 23.214, 36.227], radius: 2.0}
    obstacles:
      - {center: [17.851, 0.857, 26.465], radius: 3.0}
      - {center: [18.281, 3.671, 23.654], radius: 3.0}
      - {center: [18.71, 6.485, 20.844], radius: 3.0}
      - {center: [19.139, 9.298, 18.033], radius: 3.0}
      - {center: [19.568, 12.112, 15.223], radius: 3.0}
      - {center: [19.998, 14.926, 12.412], radius: 3.0}
      - {center: [20.427, 17.739, 9.601], radius: 3.0}
      - {center: [19.257, 0.411, 31.926], radius: 3.0}
      - {center: [19.686, 3.225, 29.115], radius: 3.0}
      - {center: [20.116, 6.039, 26.305], radius: 3.0}
      - {center: [20.545, 8.852, 23.494], radius: 3.0}
      - {center: [20.974, 11.666, 20.684], radius: 3.0}
      - {center: [21.403, 14.48, 17.873], radius: 3.0}
      - {center: [21.833, 17.293, 15.063], radius: 3.0}
      - {center: [22.262, 20.107, 12.252], radius: 3.0}
      - {center: [21.092, 2.779, 34.577], radius: 3.0}
      - {center: [21.521, 5.593, 31.766], radius: 3.0}
      - {center: [21.951, 8.407, 28.956], radius: 3.0}
      - {center: [22.38, 11.22, 26.145], radius: 3.0}
      - {center: [22.809, 14.034, 23.334], radius: 3.0}
      - {center: [23.238, 16.848, 20.524], radius: 3.0}
      - {center: [23.667, 19.661, 17.713], radius: 3.0}
      - {center: [24.097, 22.475, 14.903], radius: 3.0}
      - {center: [22.498, 2.333, 40.038], radius: 3.0}
      - {center: [22.927, 5.147, 37.227], radius: 3.0}
      - {center: [23.356, 7.961, 34.417], radius: 3.0}
      - {center: [23.785, 10.774, 31.606], radius: 3.0}
      - {center: [24.215, 13.588, 28.796], radius: 3.0}
      - {center: [24.644, 16.402, 25.985], radius: 3.0}
      - {center: [25.073, 19.215, 23.175], radius: 3.0}
      - {center: [25.502, 22.029, 20.364], radius: 3.0}
      - {center: [25.932, 24.843, 17.554], radius: 3.0}
      - {center: [24.333, 4.701, 42.689], radius: 3.0}
      - {center: [24.762, 7.515, 39.878], radius: 3.0}
      - {center: [25.191, 10.329, 37.068], radius: 3.0}
      - {center: [25.62, 13.142, 34.257], radius: 3.0}
      - {center: [26.05, 15.956, 31.446], radius: 3.0}
      - {center: [26.479, 18.77, 28.636], radius: 3.0}
      - {center: [26.908, 21.583, 25.825], radius: 3.0}
      - {center: [27.337, 24.397, 23.015], radius: 3.0}
      - {center: [27.767, 27.211, 20.204], radius: 3.0}
      - {center: [26.168, 7.069, 45.339], radius: 3.0}
      - {center: [26.597, 9.883, 42.529], radius: 3.0}
      - {center: [27.026, 12.696, 39.718], radius: 3.0}
      - {center: [27.455, 15.51, 36.908], radius: 3.0}
      - {center: [28.743, 23.951, 28.476], radius: 3.0}
      - {center: [29.172, 26.765, 25.666], radius: 3.0}
      - {center: [29.601, 29.578, 22.855], radius: 3.0}
      - {center: [28.003, 9.437, 47.99], radius: 3.0}
      - {center: [28.432, 12.251, 45.179], radius: 3.0}
      - {center: [28.861, 15.064, 42.369], radius: 3.0}
      - {center: [29.29, 17.878, 39.558], radius: 3.0}
      - {center: [30.578, 26.319, 31.127], radius: 3.0}
      - {center: [31.007, 29.133, 28.316], radius: 3.0}
      - {center: [31.436, 31.946, 25.506], radius: 3.0}
      - {center: [30.267, 14.618, 47.83], radius: 3.0}
      - {center: [30.696, 17.432, 45.02], radius: 3.0}
      - {center: [31.125, 20.246, 42.209], radius: 3.0}
      - {center: [31.554, 23.059, 39.399], radius: 3.0}
      - {center: [31.984, 25.873, 36.588], radius: 3.0}
      - {center: [32.413, 28.687, 33.778], radius: 3.0}
      - {center: [32.842, 31.5, 30.967], radius: 3.0}
      - {center: [33.271, 34.314, 28.157], radius: 3.0}
      - {center: [32.531, 19.8, 47.67], radius: 3.0}
      - {center: [32.96, 22.614, 44.86], radius: 3.0}
      - {center: [33.389, 25.427, 42.049], radius: 3.0}
      - {center: [33.819, 28.241, 39.239], radius: 3.0}
      - {center: [34.248, 31.055, 36.428], radius: 3.0}
      - {center: [34.677, 33.868, 33.618], radius: 3.0}
      - {center: [35.106, 36.682, 30.807], radius: 3.0}
    oracle: {waypoints: [[41.441, 9.091, 26.924], [25.75, 23.25, 36.25], [9.778, 23.214, 36.227]], planned_length: 39.0731, driven_length: 38.2508, optimal_time: 12.7503, step_limit: 77, oracle_steps: 43, min_clearance: 2.4976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6107, average_visibility: 6.7248, dispersion: 1.2911, characteristic_dimension: 6.7807, tortuosity: 1.0885, trap_depth: 0.0, score: 0.2894}
  - name: wall_hole-medium-025
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 68
    start: {position: [27.224, 38.853, 42.762], heading: -2.077, pitch: 0.0}
    target: {center: [16.974, 8.266, 41.374], radius: 2.0}
    obstacles:
      - {center: [35.8, 18.675, 49.841], radius: 3.0}
      - {center: [38.387, 17.942, 46.88], radius: 3.0}
      - {center: [40.974, 17.21, 43.918], radius: 3.0}
      - {center: [43.561, 16.477, 40.956], radius: 3.0}
      - {center: [33.026, 19.726, 47.158], radius: 3.0}
      - {center: [35.613, 18.993, 44.197], radius: 3.0}
      - {center: [38.2, 18.261, 41.235], radius: 3.0}
      - {center: [40.787, 17.528, 38.273], radius: 3.0}
      - {center: [27.665, 21.51, 47.437], radius: 3.0}
      - {center: [30.252, 20.777, 44.475], radius: 3.0}
      - {center: [32.839, 20.045, 41.513], radius: 3.0}
      - {center: [35.426, 19.312, 38.552], radius: 3.0}
      - {center: [38.013, 18.58, 35.59], radius: 3.0}
      - {center: [22.304, 23.294, 47.715], radius: 3.0}
      - {center: [24.891, 22.561, 44.754], radius: 3.0}
      - {center: [27.478, 21.829, 41.792], radius: 3.0}
      - {center: [30.065, 21.096, 38.83], radius: 3.0}
      - {center: [32.652, 20.364, 35.869], radius: 3.0}
      - {center: [35.239, 19.631, 32.907], radius: 3.0}
      - {center: [22.117, 23.613, 42.07], radius: 3.0}
      - {center: [24.704, 22.88, 39.109], radius: 3.0}
      - {center: [27.291, 22.148, 36.147], radius: 3.0}
      - {center: [29.878, 21.415, 33.185], radius: 3.0}
      - {center: [32.465, 20.682, 30.224], radius: 3.0}
      - {center: [11.582, 26.862, 48.272], radius: 3.0}
      - {center: [21.93, 23.931, 36.426], radius: 3.0}
      - {center: [24.517, 23.199, 33.464], radius: 3.0}
      - {center: [27.104, 22.466, 30.502], radius: 3.0}
      - {center: [29.691, 21.734, 27.541], radius: 3.0}
      - {center: [6.221, 28.645, 48.551], radius: 3.0}
      - {center: [8.808, 27.913, 45.589], radius: 3.0}
      - {center: [16.569, 25.715, 36.704], radius: 3.0}
      - {center: [19.156, 24.983, 33.742], radius: 3.0}
      - {center: [21.743, 24.25, 30.781], radius: 3.0}
      - {center: [24.33, 23.518, 27.819], radius: 3.0}
      - {center: [26.917, 22.785, 24.858], radius: 3.0}
      - {center: [3.447, 29.697, 45.868], radius: 3.0}
      - {center: [6.034, 28.964, 42.906], radius: 3.0}
      - {center: [8.621, 28.232, 39.944], radius: 3.0}
      - {center: [11.208, 27.499, 36.983], radius: 3.0}
      - {center: [13.795, 26.767, 34.021], radius: 3.0}
      - {center: [16.382, 26.034, 31.059], radius: 3.0}
      - {center: [18.969, 25.302, 28.098], radius: 3.0}
      - {center: [21.556, 24.569, 25.136], radius: 3.0}
      - {center: [24.143, 23.837, 22.174], radius: 3.0}
      - {center: [0.673, 30.748, 43.184], radius: 3.0}
      - {center: [3.26, 30.016, 40.223], radius: 3.0}
      - {center: [5.847, 29.283, 37.261], radius: 3.0}
      - {center: [8.434, 28.551, 34.299], radius: 3.0}
      - {center: [11.021, 27.818, 31.338], radius: 3.0}
      - {center: [13.608, 27.086, 28.376], radius: 3.0}
      - {center: [16.195, 26.353, 25.415], radius: 3.0}
      - {center: [18.782, 25.621, 22.453], radius: 3.0}
      - {center: [21.369, 24.888, 19.491], radius: 3.0}
    oracle: {waypoints: [[27.224, 38.853, 42.762], [16.75, 25.75, 42.75], [16.25, 22.75, 41.75], [16.974, 8.266, 41.374]], planned_length: 34.4833, driven_length: 33.5612, optimal_time: 11.1871, step_limit: 68, oracle_steps: 36, min_clearance: 2.454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5693, average_visibility: 6.7754, dispersion: 1.1127, characteristic_dimension: 9.6217, tortuosity: 1.068, trap_depth: 0.0, score: 0.2397}
  - name: wall_hole-medium-026
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [29.901, 42.334, 41.242], heading: -1.583, pitch: 0.0}
    target: {center: [38.661, 8.67, 36.117], radius: 2.0}
    obstacles:
      - {center: [47.102, 29.071, 48.561], radius: 3.0}
      - {center: [49.985, 30.206, 46.03], radius: 3.0}
      - {center: [41.632, 27.725, 48.049], radius: 3.0}
      - {center: [44.514, 28.861, 45.519], radius: 3.0}
      - {center: [47.396, 29.996, 42.988], radius: 3.0}
      - {center: [36.161, 26.38, 47.537], radius: 3.0}
      - {center: [39.043, 27.515, 45.007], radius: 3.0}
      - {center: [41.925, 28.65, 42.476], radius: 3.0}
      - {center: [44.808, 29.785, 39.946], radius: 3.0}
      - {center: [47.69, 30.921, 37.415], radius: 3.0}
      - {center: [27.808, 23.899, 49.556], radius: 3.0}
      - {center: [30.691, 25.034, 47.026], radius: 3.0}
      - {center: [33.573, 26.169, 44.495], radius: 3.0}
      - {center: [36.455, 27.305, 41.964], radius: 3.0}
      - {center: [39.337, 28.44, 39.434], radius: 3.0}
      - {center: [42.219, 29.575, 36.903], radius: 3.0}
      - {center: [45.101, 30.71, 34.373], radius: 3.0}
      - {center: [47.984, 31.846, 31.842], radius: 3.0}
      - {center: [22.338, 22.553, 49.045], radius: 3.0}
      - {center: [25.22, 23.689, 46.514], radius: 3.0}
      - {center: [28.102, 24.824, 43.983], radius: 3.0}
      - {center: [30.984, 25.959, 41.453], radius: 3.0}
      - {center: [33.866, 27.094, 38.922], radius: 3.0}
      - {center: [39.631, 29.365, 33.861], radius: 3.0}
      - {center: [42.513, 30.5, 31.33], radius: 3.0}
      - {center: [45.395, 31.635, 28.8], radius: 3.0}
      - {center: [19.749, 22.343, 46.002], radius: 3.0}
      - {center: [22.631, 23.478, 43.472], radius: 3.0}
      - {center: [25.514, 24.613, 40.941], radius: 3.0}
      - {center: [28.396, 25.749, 38.41], radius: 3.0}
      - {center: [39.925, 30.29, 28.288], radius: 3.0}
      - {center: [42.807, 31.425, 25.757], radius: 3.0}
      - {center: [17.161, 22.133, 42.96], radius: 3.0}
      - {center: [20.043, 23.268, 40.429], radius: 3.0}
      - {center: [22.925, 24.403, 37.899], radius: 3.0}
      - {center: [25.807, 25.538, 35.368], radius: 3.0}
      - {center: [37.336, 30.079, 25.246], radius: 3.0}
      - {center: [40.218, 31.215, 22.715], radius: 3.0}
      - {center: [14.572, 21.922, 39.918], radius: 3.0}
      - {center: [17.455, 23.058, 37.387], radius: 3.0}
      - {center: [20.337, 24.193, 34.856], radius: 3.0}
      - {center: [23.219, 25.328, 32.326], radius: 3.0}
      - {center: [26.101, 26.463, 29.795], radius: 3.0}
      - {center: [28.983, 27.599, 27.265], radius: 3.0}
      - {center: [31.865, 28.734, 24.734], radius: 3.0}
      - {center: [34.748, 29.869, 22.203], radius: 3.0}
      - {center: [37.63, 31.004, 19.673], radius: 3.0}
      - {center: [11.984, 21.712, 36.875], radius: 3.0}
      - {center: [14.866, 22.847, 34.345], radius: 3.0}
      - {center: [17.748, 23.983, 31.814], radius: 3.0}
      - {center: [20.631, 25.118, 29.284], radius: 3.0}
      - {center: [23.513, 26.253, 26.753], radius: 3.0}
      - {center: [26.395, 27.388, 24.222], radius: 3.0}
      - {center: [29.277, 28.524, 21.692], radius: 3.0}
      - {center: [32.159, 29.659, 19.161], radius: 3.0}
      - {center: [35.041, 30.794, 16.63], radius: 3.0}
    oracle: {waypoints: [[29.901, 42.334, 41.242], [31.75, 28.25, 33.75], [31.75, 26.25, 33.75], [38.661, 8.67, 36.117]], planned_length: 37.0969, driven_length: 36.044, optimal_time: 12.0147, step_limit: 73, oracle_steps: 41, min_clearance: 2.9218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5882, average_visibility: 6.7933, dispersion: 1.2978, characteristic_dimension: 6.661, tortuosity: 1.0551, trap_depth: 0.0, score: 0.2855}
  - name: wall_hole-medium-027
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [9.402, 39.38, 24.207], heading: -0.74, pitch: 0.0}
    target: {center: [23.014, 12.786, 16.684], radius: 2.0}
    obstacles:
      - {center: [19.968, 35.676, 0.23], radius: 3.0}
      - {center: [16.931, 33.656, 1.873], radius: 3.0}
      - {center: [13.894, 31.637, 3.516], radius: 3.0}
      - {center: [10.856, 29.618, 5.159], radius: 3.0}
      - {center: [7.819, 27.599, 6.801], radius: 3.0}
      - {center: [4.782, 25.579, 8.444], radius: 3.0}
      - {center: [1.745, 23.56, 10.087], radius: 3.0}
      - {center: [21.879, 35.66, 3.744], radius: 3.0}
      - {center: [18.842, 33.641, 5.387], radius: 3.0}
      - {center: [15.805, 31.621, 7.029], radius: 3.0}
      - {center: [12.768, 29.602, 8.672], radius: 3.0}
      - {center: [9.731, 27.583, 10.315], radius: 3.0}
      - {center: [6.694, 25.564, 11.958], radius: 3.0}
      - {center: [3.657, 23.544, 13.601], radius: 3.0}
      - {center: [0.62, 21.525, 15.244], radius: 3.0}
      - {center: [23.79, 35.644, 7.258], radius: 3.0}
      - {center: [20.753, 33.625, 8.9], radius: 3.0}
      - {center: [17.716, 31.606, 10.543], radius: 3.0}
      - {center: [14.679, 29.586, 12.186], radius: 3.0}
      - {center: [5.568, 23.529, 17.115], radius: 3.0}
      - {center: [2.531, 21.509, 18.758], radius: 3.0}
      - {center: [25.701, 35.628, 10.771], radius: 3.0}
      - {center: [22.664, 33.609, 12.414], radius: 3.0}
      - {center: [19.627, 31.59, 14.057], radius: 3.0}
      - {center: [16.59, 29.571, 15.7], radius: 3.0}
      - {center: [7.479, 23.513, 20.629], radius: 3.0}
      - {center: [4.442, 21.494, 22.271], radius: 3.0}
      - {center: [1.405, 19.474, 23.914], radius: 3.0}
      - {center: [27.613, 35.613, 14.285], radius: 3.0}
      - {center: [24.576, 33.593, 15.928], radius: 3.0}
      - {center: [21.539, 31.574, 17.571], radius: 3.0}
      - {center: [18.501, 29.555, 19.214], radius: 3.0}
      - {center: [15.464, 27.536, 20.857], radius: 3.0}
      - {center: [12.427, 25.516, 22.5], radius: 3.0}
      - {center: [9.39, 23.497, 24.142], radius: 3.0}
      - {center: [6.353, 21.478, 25.785], radius: 3.0}
      - {center: [3.316, 19.459, 27.428], radius: 3.0}
      - {center: [29.524, 35.597, 17.799], radius: 3.0}
      - {center: [26.487, 33.578, 19.442], radius: 3.0}
      - {center: [23.45, 31.558, 21.085], radius: 3.0}
      - {center: [20.413, 29.539, 22.728], radius: 3.0}
      - {center: [17.376, 27.52, 24.37], radius: 3.0}
      - {center: [14.339, 25.501, 26.013], radius: 3.0}
      - {center: [11.302, 23.481, 27.656], radius: 3.0}
      - {center: [8.265, 21.462, 29.299], radius: 3.0}
      - {center: [5.228, 19.443, 30.942], radius: 3.0}
      - {center: [31.435, 35.581, 21.313], radius: 3.0}
      - {center: [28.398, 33.562, 22.956], radius: 3.0}
      - {center: [25.361, 31.543, 24.599], radius: 3.0}
      - {center: [22.324, 29.523, 26.241], radius: 3.0}
      - {center: [19.287, 27.504, 27.884], radius: 3.0}
      - {center: [16.25, 25.485, 29.527], radius: 3.0}
      - {center: [13.213, 23.466, 31.17], radius: 3.0}
      - {center: [10.176, 21.446, 32.813], radius: 3.0}
      - {center: [7.139, 19.427, 34.456], radius: 3.0}
      - {center: [33.346, 35.566, 24.827], radius: 3.0}
      - {center: [30.309, 33.546, 26.469], radius: 3.0}
      - {center: [27.272, 31.527, 28.112], radius: 3.0}
      - {center: [24.235, 29.508, 29.755], radius: 3.0}
      - {center: [21.198, 27.489, 31.398], radius: 3.0}
      - {center: [18.161, 25.469, 33.041], radius: 3.0}
      - {center: [15.124, 23.45, 34.684], radius: 3.0}
      - {center: [12.087, 21.431, 36.327], radius: 3.0}
      - {center: [9.05, 19.411, 37.97], radius: 3.0}
      - {center: [35.258, 35.55, 28.34], radius: 3.0}
      - {center: [32.221, 33.531, 29.983], radius: 3.0}
      - {center: [29.184, 31.511, 31.626], radius: 3.0}
      - {center: [26.146, 29.492, 33.269], radius: 3.0}
      - {center: [23.109, 27.473, 34.912], radius: 3.0}
      - {center: [20.072, 25.454, 36.555], radius: 3.0}
      - {center: [17.035, 23.434, 38.198], radius: 3.0}
      - {center: [13.998, 21.415, 39.841], radius: 3.0}
      - {center: [10.961, 19.396, 41.483], radius: 3.0}
    oracle: {waypoints: [[9.402, 39.38, 24.207], [10.75, 28.25, 17.75], [11.75, 26.25, 16.75], [23.014, 12.786, 16.684]], planned_length: 32.9418, driven_length: 32.3353, optimal_time: 10.7784, step_limit: 65, oracle_steps: 37, min_clearance: 2.7518, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5145, average_visibility: 6.6466, dispersion: 1.4837, characteristic_dimension: 6.8285, tortuosity: 1.0693, trap_depth: 0.0, score: 0.2947}
  - name: wall_hole-medium-028
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [9.138, 28.184, 30.023], heading: 0.253, pitch: 0.0}
    target: {center: [42.364, 22.929, 18.472], radius: 2.0}
    obstacles:
      - {center: [25.572, 3.425, 29.188], radius: 3.0}
      - {center: [26.759, 6.733, 31.097], radius: 3.0}
      - {center: [27.946, 10.041, 33.006], radius: 3.0}
      - {center: [29.133, 13.35, 34.916], radius: 3.0}
      - {center: [30.32, 16.658, 36.825], radius: 3.0}
      - {center: [31.507, 19.967, 38.734], radius: 3.0}
      - {center: [32.694, 23.275, 40.644], radius: 3.0}
      - {center: [33.881, 26.584, 42.553], radius: 3.0}
      - {center: [35.068, 29.892, 44.462], radius: 3.0}
      - {center: [24.779, 5.594, 25.922], radius: 3.0}
      - {center: [25.966, 8.902, 27.831], radius: 3.0}
      - {center: [27.153, 12.211, 29.74], radius: 3.0}
      - {center: [28.34, 15.519, 31.65], radius: 3.0}
      - {center: [29.528, 18.827, 33.559], radius: 3.0}
      - {center: [30.715, 22.136, 35.468], radius: 3.0}
      - {center: [31.902, 25.444, 37.378], radius: 3.0}
      - {center: [33.089, 28.753, 39.287], radius: 3.0}
      - {center: [34.276, 32.061, 41.196], radius: 3.0}
      - {center: [23.987, 7.763, 22.656], radius: 3.0}
      - {center: [25.174, 11.071, 24.565], radius: 3.0}
      - {center: [26.361, 14.38, 26.474], radius: 3.0}
      - {center: [27.548, 17.688, 28.384], radius: 3.0}
      - {center: [28.735, 20.996, 30.293], radius: 3.0}
      - {center: [29.922, 24.305, 32.202], radius: 3.0}
      - {center: [31.109, 27.613, 34.111], radius: 3.0}
      - {center: [32.296, 30.922, 36.021], radius: 3.0}
      - {center: [33.483, 34.23, 37.93], radius: 3.0}
      - {center: [23.195, 9.932, 19.39], radius: 3.0}
      - {center: [24.382, 13.24, 21.299], radius: 3.0}
      - {center: [25.569, 16.549, 23.208], radius: 3.0}
      - {center: [26.756, 19.857, 25.118], radius: 3.0}
      - {center: [27.943, 23.166, 27.027], radius: 3.0}
      - {center: [29.13, 26.474, 28.936], radius: 3.0}
      - {center: [30.317, 29.782, 30.845], radius: 3.0}
      - {center: [31.504, 33.091, 32.755], radius: 3.0}
      - {center: [32.691, 36.399, 34.664], radius: 3.0}
      - {center: [22.402, 12.101, 16.124], radius: 3.0}
      - {center: [23.589, 15.409, 18.033], radius: 3.0}
      - {center: [24.776, 18.718, 19.942], radius: 3.0}
      - {center: [25.963, 22.026, 21.851], radius: 3.0}
      - {center: [27.15, 25.335, 23.761], radius: 3.0}
      - {center: [28.338, 28.643, 25.67], radius: 3.0}
      - {center: [29.525, 31.952, 27.579], radius: 3.0}
      - {center: [30.712, 35.26, 29.489], radius: 3.0}
      - {center: [31.899, 38.568, 31.398], radius: 3.0}
      - {center: [21.61, 14.27, 12.858], radius: 3.0}
      - {center: [22.797, 17.579, 14.767], radius: 3.0}
      - {center: [23.984, 20.887, 16.676], radius: 3.0}
      - {center: [27.545, 30.812, 22.404], radius: 3.0}
      - {center: [28.732, 34.121, 24.313], radius: 3.0}
      - {center: [29.919, 37.429, 26.223], radius: 3.0}
      - {center: [31.106, 40.738, 28.132], radius: 3.0}
      - {center: [20.818, 16.439, 9.592], radius: 3.0}
      - {center: [22.005, 19.748, 11.501], radius: 3.0}
      - {center: [23.192, 23.056, 13.41], radius: 3.0}
      - {center: [27.94, 36.29, 21.047], radius: 3.0}
      - {center: [29.127, 39.598, 22.957], radius: 3.0}
      - {center: [30.314, 42.907, 24.866], radius: 3.0}
      - {center: [20.025, 18.608, 6.325], radius: 3.0}
      - {center: [21.212, 21.917, 8.235], radius: 3.0}
      - {center: [22.399, 25.225, 10.144], radius: 3.0}
      - {center: [25.96, 35.15, 15.872], radius: 3.0}
      - {center: [27.148, 38.459, 17.781], radius: 3.0}
      - {center: [28.335, 41.767, 19.69], radius: 3.0}
      - {center: [29.522, 45.076, 21.6], radius: 3.0}
      - {center: [19.233, 20.777, 3.059], radius: 3.0}
      - {center: [20.42, 24.086, 4.969], radius: 3.0}
      - {center: [21.607, 27.394, 6.878], radius: 3.0}
      - {center: [22.794, 30.703, 8.787], radius: 3.0}
      - {center: [23.981, 34.011, 10.697], radius: 3.0}
      - {center: [25.168, 37.32, 12.606], radius: 3.0}
      - {center: [26.355, 40.628, 14.515], radius: 3.0}
      - {center: [27.542, 43.936, 16.424], radius: 3.0}
      - {center: [28.729, 47.245, 18.334], radius: 3.0}
    oracle: {waypoints: [[9.138, 28.184, 30.023], [24.75, 26.25, 18.25], [27.75, 26.25, 18.25], [42.364, 22.929, 18.472]], planned_length: 37.6371, driven_length: 36.353, optimal_time: 12.1177, step_limit: 73, oracle_steps: 43, min_clearance: 2.5762, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5511, average_visibility: 6.7649, dispersion: 1.057, characteristic_dimension: 7.7246, tortuosity: 1.0582, trap_depth: 0.0, score: 0.2667}
  - name: wall_hole-medium-029
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 63
    start: {position: [30.532, 10.882, 33.422], heading: 1.995, pitch: 0.0}
    target: {center: [22.483, 39.433, 28.83], radius: 2.0}
    obstacles:
      - {center: [40.135, 28.166, 13.209], radius: 3.0}
      - {center: [40.439, 28.882, 17.132], radius: 3.0}
      - {center: [40.743, 29.599, 21.056], radius: 3.0}
      - {center: [41.047, 30.316, 24.979], radius: 3.0}
      - {center: [41.351, 31.033, 28.903], radius: 3.0}
      - {center: [41.655, 31.749, 32.826], radius: 3.0}
      - {center: [41.959, 32.466, 36.75], radius: 3.0}
      - {center: [42.263, 33.183, 40.673], radius: 3.0}
      - {center: [42.567, 33.9, 44.597], radius: 3.0}
      - {center: [36.294, 27.16, 13.69], radius: 3.0}
      - {center: [36.598, 27.877, 17.614], radius: 3.0}
      - {center: [36.902, 28.593, 21.537], radius: 3.0}
      - {center: [37.206, 29.31, 25.461], radius: 3.0}
      - {center: [37.51, 30.027, 29.384], radius: 3.0}
      - {center: [37.814, 30.744, 33.308], radius: 3.0}
      - {center: [38.118, 31.46, 37.231], radius: 3.0}
      - {center: [38.422, 32.177, 41.155], radius: 3.0}
      - {center: [38.725, 32.894, 45.078], radius: 3.0}
      - {center: [32.452, 26.154, 14.171], radius: 3.0}
      - {center: [32.756, 26.871, 18.095], radius: 3.0}
      - {center: [33.06, 27.588, 22.019], radius: 3.0}
      - {center: [33.364, 28.305, 25.942], radius: 3.0}
      - {center: [33.668, 29.021, 29.866], radius: 3.0}
      - {center: [34.58, 31.171, 41.636], radius: 3.0}
      - {center: [34.884, 31.888, 45.56], radius: 3.0}
      - {center: [28.611, 25.149, 14.653], radius: 3.0}
      - {center: [28.915, 25.865, 18.576], radius: 3.0}
      - {center: [29.219, 26.582, 22.5], radius: 3.0}
      - {center: [29.523, 27.299, 26.423], radius: 3.0}
      - {center: [30.739, 30.166, 42.117], radius: 3.0}
      - {center: [31.043, 30.882, 46.041], radius: 3.0}
      - {center: [24.769, 24.143, 15.134], radius: 3.0}
      - {center: [25.073, 24.86, 19.058], radius: 3.0}
      - {center: [25.377, 25.576, 22.981], radius: 3.0}
      - {center: [25.681, 26.293, 26.905], radius: 3.0}
      - {center: [25.985, 27.01, 30.828], radius: 3.0}
      - {center: [26.897, 29.16, 42.599], radius: 3.0}
      - {center: [27.201, 29.877, 46.522], radius: 3.0}
      - {center: [20.928, 23.137, 15.615], radius: 3.0}
      - {center: [21.232, 23.854, 19.539], radius: 3.0}
      - {center: [21.536, 24.571, 23.462], radius: 3.0}
      - {center: [21.84, 25.287, 27.386], radius: 3.0}
      - {center: [22.144, 26.004, 31.309], radius: 3.0}
      - {center: [22.448, 26.721, 35.233], radius: 3.0}
      - {center: [22.752, 27.438, 39.156], radius: 3.0}
      - {center: [23.056, 28.154, 43.08], radius: 3.0}
      - {center: [23.36, 28.871, 47.003], radius: 3.0}
      - {center: [17.086, 22.132, 16.097], radius: 3.0}
      - {center: [17.39, 22.848, 20.02], radius: 3.0}
      - {center: [17.694, 23.565, 23.944], radius: 3.0}
      - {center: [17.998, 24.282, 27.867], radius: 3.0}
      - {center: [18.302, 24.998, 31.791], radius: 3.0}
      - {center: [18.606, 25.715, 35.714], radius: 3.0}
      - {center: [18.91, 26.432, 39.638], radius: 3.0}
      - {center: [19.214, 27.149, 43.561], radius: 3.0}
      - {center: [19.518, 27.865, 47.485], radius: 3.0}
      - {center: [13.245, 21.126, 16.578], radius: 3.0}
      - {center: [13.549, 21.843, 20.502], radius: 3.0}
      - {center: [13.853, 22.559, 24.425], radius: 3.0}
      - {center: [14.157, 23.276, 28.349], radius: 3.0}
      - {center: [14.461, 23.993, 32.272], radius: 3.0}
      - {center: [14.765, 24.709, 36.196], radius: 3.0}
      - {center: [15.069, 25.426, 40.119], radius: 3.0}
      - {center: [15.373, 26.143, 44.043], radius: 3.0}
      - {center: [15.677, 26.86, 47.966], radius: 3.0}
      - {center: [9.404, 20.12, 17.059], radius: 3.0}
      - {center: [9.708, 20.837, 20.983], radius: 3.0}
      - {center: [10.011, 21.554, 24.906], radius: 3.0}
      - {center: [10.315, 22.27, 28.83], radius: 3.0}
      - {center: [10.619, 22.987, 32.753], radius: 3.0}
      - {center: [10.923, 23.704, 36.677], radius: 3.0}
      - {center: [11.227, 24.421, 40.6], radius: 3.0}
      - {center: [11.531, 25.137, 44.524], radius: 3.0}
      - {center: [11.835, 25.854, 48.447], radius: 3.0}
    oracle: {waypoints: [[30.532, 10.882, 33.422], [30.75, 27.25, 34.25], [29.25, 30.25, 34.25], [22.483, 39.433, 28.83]], planned_length: 32.3737, driven_length: 31.192, optimal_time: 10.3973, step_limit: 63, oracle_steps: 34, min_clearance: 2.5314, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5491, average_visibility: 6.8151, dispersion: 1.3028, characteristic_dimension: 8.9437, tortuosity: 1.0785, trap_depth: 0.0748, score: 0.2569}
  - name: wall_hole-medium-030
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 71
    start: {position: [12.401, 28.375, 30.392], heading: -0.555, pitch: 0.0}
    target: {center: [37.912, 5.602, 35.037], radius: 2.0}
    obstacles:
      - {center: [11.599, 1.283, 23.641], radius: 3.0}
      - {center: [12.2, 2.709, 27.33], radius: 3.0}
      - {center: [12.801, 4.134, 31.019], radius: 3.0}
      - {center: [13.402, 5.559, 34.708], radius: 3.0}
      - {center: [14.002, 6.985, 38.396], radius: 3.0}
      - {center: [14.603, 8.41, 42.085], radius: 3.0}
      - {center: [15.204, 9.836, 45.774], radius: 3.0}
      - {center: [15.805, 11.261, 49.463], radius: 3.0}
      - {center: [14.225, 3.929, 22.191], radius: 3.0}
      - {center: [14.826, 5.355, 25.88], radius: 3.0}
      - {center: [15.427, 6.78, 29.569], radius: 3.0}
      - {center: [16.028, 8.205, 33.257], radius: 3.0}
      - {center: [16.628, 9.631, 36.946], radius: 3.0}
      - {center: [17.229, 11.056, 40.635], radius: 3.0}
      - {center: [17.83, 12.481, 44.324], radius: 3.0}
      - {center: [18.431, 13.907, 48.013], radius: 3.0}
      - {center: [16.851, 6.575, 20.741], radius: 3.0}
      - {center: [17.452, 8.001, 24.43], radius: 3.0}
      - {center: [18.053, 9.426, 28.118], radius: 3.0}
      - {center: [18.654, 10.851, 31.807], radius: 3.0}
      - {center: [19.255, 12.277, 35.496], radius: 3.0}
      - {center: [19.855, 13.702, 39.185], radius: 3.0}
      - {center: [20.456, 15.127, 42.874], radius: 3.0}
      - {center: [21.057, 16.553, 46.563], radius: 3.0}
      - {center: [19.477, 9.221, 19.291], radius: 3.0}
      - {center: [20.078, 10.646, 22.98], radius: 3.0}
      - {center: [20.679, 12.072, 26.668], radius: 3.0}
      - {center: [21.28, 13.497, 30.357], radius: 3.0}
      - {center: [21.881, 14.923, 34.046], radius: 3.0}
      - {center: [22.481, 16.348, 37.735], radius: 3.0}
      - {center: [23.082, 17.773, 41.424], radius: 3.0}
      - {center: [23.683, 19.199, 45.112], radius: 3.0}
      - {center: [24.284, 20.624, 48.801], radius: 3.0}
      - {center: [22.103, 11.867, 17.841], radius: 3.0}
      - {center: [22.704, 13.292, 21.529], radius: 3.0}
      - {center: [24.507, 17.569, 32.596], radius: 3.0}
      - {center: [25.108, 18.994, 36.285], radius: 3.0}
      - {center: [25.708, 20.419, 39.973], radius: 3.0}
      - {center: [26.309, 21.845, 43.662], radius: 3.0}
      - {center: [26.91, 23.27, 47.351], radius: 3.0}
      - {center: [24.729, 14.513, 16.39], radius: 3.0}
      - {center: [27.133, 20.214, 31.146], radius: 3.0}
      - {center: [27.734, 21.64, 34.835], radius: 3.0}
      - {center: [28.334, 23.065, 38.523], radius: 3.0}
      - {center: [28.935, 24.491, 42.212], radius: 3.0}
      - {center: [29.536, 25.916, 45.901], radius: 3.0}
      - {center: [27.356, 17.159, 14.94], radius: 3.0}
      - {center: [27.956, 18.584, 18.629], radius: 3.0}
      - {center: [29.759, 22.86, 29.696], radius: 3.0}
      - {center: [30.36, 24.286, 33.384], radius: 3.0}
      - {center: [30.96, 25.711, 37.073], radius: 3.0}
      - {center: [31.561, 27.136, 40.762], radius: 3.0}
      - {center: [32.162, 28.562, 44.451], radius: 3.0}
      - {center: [29.982, 19.805, 13.49], radius: 3.0}
      - {center: [30.582, 21.23, 17.179], radius: 3.0}
      - {center: [31.183, 22.656, 20.868], radius: 3.0}
      - {center: [31.784, 24.081, 24.557], radius: 3.0}
      - {center: [32.385, 25.506, 28.245], radius: 3.0}
      - {center: [32.986, 26.932, 31.934], radius: 3.0}
      - {center: [33.587, 28.357, 35.623], radius: 3.0}
      - {center: [34.187, 29.782, 39.312], radius: 3.0}
      - {center: [34.788, 31.208, 43.001], radius: 3.0}
      - {center: [32.608, 22.451, 12.04], radius: 3.0}
      - {center: [33.208, 23.876, 15.729], radius: 3.0}
      - {center: [33.809, 25.301, 19.418], radius: 3.0}
      - {center: [34.41, 26.727, 23.107], radius: 3.0}
      - {center: [35.011, 28.152, 26.795], radius: 3.0}
      - {center: [35.612, 29.578, 30.484], radius: 3.0}
      - {center: [36.213, 31.003, 34.173], radius: 3.0}
      - {center: [36.813, 32.428, 37.862], radius: 3.0}
      - {center: [37.414, 33.854, 41.551], radius: 3.0}
    oracle: {waypoints: [[12.401, 28.375, 30.392], [24.75, 16.75, 26.75], [37.912, 5.602, 35.037]], planned_length: 36.4826, driven_length: 35.3024, optimal_time: 11.7675, step_limit: 71, oracle_steps: 39, min_clearance: 2.8086, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5781, average_visibility: 6.751, dispersion: 1.3515, characteristic_dimension: 7.4062, tortuosity: 1.0571, trap_depth: 0.3379, score: 0.285}
  - name: wall_hole-medium-031
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 71
    start: {position: [24.074, 42.7, 10.9], heading: -1.528, pitch: 0.0}
    target: {center: [23.705, 7.19, 9.087], radius: 2.0}
    obstacles:
      - {center: [10.269, 24.962, 0.676], radius: 3.0}
      - {center: [8.88, 24.785, 4.422], radius: 3.0}
      - {center: [7.491, 24.608, 8.169], radius: 3.0}
      - {center: [6.102, 24.432, 11.916], radius: 3.0}
      - {center: [4.713, 24.255, 15.663], radius: 3.0}
      - {center: [3.324, 24.078, 19.41], radius: 3.0}
      - {center: [14.02, 24.853, 2.061], radius: 3.0}
      - {center: [12.631, 24.676, 5.808], radius: 3.0}
      - {center: [11.242, 24.499, 9.555], radius: 3.0}
      - {center: [9.853, 24.322, 13.302], radius: 3.0}
      - {center: [8.464, 24.145, 17.049], radius: 3.0}
      - {center: [7.075, 23.968, 20.796], radius: 3.0}
      - {center: [17.77, 24.743, 3.446], radius: 3.0}
      - {center: [16.382, 24.566, 7.193], radius: 3.0}
      - {center: [14.993, 24.389, 10.94], radius: 3.0}
      - {center: [13.604, 24.212, 14.687], radius: 3.0}
      - {center: [12.215, 24.035, 18.434], radius: 3.0}
      - {center: [10.826, 23.859, 22.181], radius: 3.0}
      - {center: [22.91, 24.81, 1.084], radius: 3.0}
      - {center: [21.521, 24.633, 4.831], radius: 3.0}
      - {center: [20.132, 24.456, 8.578], radius: 3.0}
      - {center: [15.966, 23.926, 19.819], radius: 3.0}
      - {center: [14.577, 23.749, 23.566], radius: 3.0}
      - {center: [26.661, 24.7, 2.469], radius: 3.0}
      - {center: [25.272, 24.523, 6.216], radius: 3.0}
      - {center: [19.717, 23.816, 21.204], radius: 3.0}
      - {center: [18.328, 23.639, 24.951], radius: 3.0}
      - {center: [31.801, 24.768, 0.107], radius: 3.0}
      - {center: [30.412, 24.591, 3.854], radius: 3.0}
      - {center: [29.023, 24.414, 7.601], radius: 3.0}
      - {center: [27.634, 24.237, 11.348], radius: 3.0}
      - {center: [23.468, 23.706, 22.589], radius: 3.0}
      - {center: [22.079, 23.53, 26.336], radius: 3.0}
      - {center: [35.552, 24.658, 1.492], radius: 3.0}
      - {center: [34.163, 24.481, 5.239], radius: 3.0}
      - {center: [32.774, 24.304, 8.986], radius: 3.0}
      - {center: [31.385, 24.127, 12.733], radius: 3.0}
      - {center: [29.996, 23.95, 16.48], radius: 3.0}
      - {center: [28.608, 23.774, 20.227], radius: 3.0}
      - {center: [27.219, 23.597, 23.974], radius: 3.0}
      - {center: [25.83, 23.42, 27.721], radius: 3.0}
      - {center: [39.303, 24.548, 2.878], radius: 3.0}
      - {center: [37.914, 24.371, 6.625], radius: 3.0}
      - {center: [36.525, 24.194, 10.372], radius: 3.0}
      - {center: [35.136, 24.018, 14.119], radius: 3.0}
      - {center: [33.747, 23.841, 17.865], radius: 3.0}
      - {center: [32.358, 23.664, 21.612], radius: 3.0}
      - {center: [30.97, 23.487, 25.359], radius: 3.0}
      - {center: [29.581, 23.31, 29.106], radius: 3.0}
      - {center: [44.443, 24.615, 0.516], radius: 3.0}
      - {center: [43.054, 24.438, 4.263], radius: 3.0}
      - {center: [41.665, 24.262, 8.01], radius: 3.0}
      - {center: [40.276, 24.085, 11.757], radius: 3.0}
      - {center: [38.887, 23.908, 15.504], radius: 3.0}
      - {center: [37.498, 23.731, 19.251], radius: 3.0}
      - {center: [36.109, 23.554, 22.998], radius: 3.0}
      - {center: [34.72, 23.377, 26.745], radius: 3.0}
      - {center: [33.332, 23.2, 30.492], radius: 3.0}
    oracle: {waypoints: [[24.074, 42.7, 10.9], [22.25, 24.25, 13.75], [23.705, 7.19, 9.087]], planned_length: 36.5033, driven_length: 35.2997, optimal_time: 11.7666, step_limit: 71, oracle_steps: 37, min_clearance: 2.7411, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5061, average_visibility: 6.8247, dispersion: 1.0405, characteristic_dimension: 8.9753, tortuosity: 1.0266, trap_depth: 0.0449, score: 0.2435}
  - name: wall_hole-medium-032
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 64
    start: {position: [9.688, 34.152, 18.893], heading: -1.886, pitch: 0.0}
    target: {center: [5.34, 5.169, 8.465], radius: 2.0}
    obstacles:
      - {center: [29.829, 16.677, 16.24], radius: 3.0}
      - {center: [27.484, 18.079, 13.319], radius: 3.0}
      - {center: [25.139, 19.482, 10.398], radius: 3.0}
      - {center: [22.794, 20.885, 7.477], radius: 3.0}
      - {center: [20.449, 22.287, 4.556], radius: 3.0}
      - {center: [18.103, 23.69, 1.635], radius: 3.0}
      - {center: [26.637, 16.299, 18.621], radius: 3.0}
      - {center: [24.292, 17.701, 15.7], radius: 3.0}
      - {center: [21.947, 19.104, 12.779], radius: 3.0}
      - {center: [19.602, 20.507, 9.858], radius: 3.0}
      - {center: [17.257, 21.91, 6.937], radius: 3.0}
      - {center: [14.912, 23.312, 4.016], radius: 3.0}
      - {center: [12.566, 24.715, 1.095], radius: 3.0}
      - {center: [23.445, 15.921, 21.002], radius: 3.0}
      - {center: [21.1, 17.324, 18.081], radius: 3.0}
      - {center: [16.41, 20.129, 12.239], radius: 3.0}
      - {center: [14.065, 21.532, 9.318], radius: 3.0}
      - {center: [11.72, 22.934, 6.397], radius: 3.0}
      - {center: [9.375, 24.337, 3.476], radius: 3.0}
      - {center: [7.029, 25.74, 0.555], radius: 3.0}
      - {center: [20.254, 15.543, 23.383], radius: 3.0}
      - {center: [10.873, 21.154, 11.699], radius: 3.0}
      - {center: [8.528, 22.557, 8.778], radius: 3.0}
      - {center: [6.183, 23.959, 5.857], radius: 3.0}
      - {center: [3.838, 25.362, 2.936], radius: 3.0}
      - {center: [1.492, 26.765, 0.015], radius: 3.0}
      - {center: [17.062, 15.165, 25.764], radius: 3.0}
      - {center: [7.681, 20.776, 14.08], radius: 3.0}
      - {center: [5.336, 22.179, 11.159], radius: 3.0}
      - {center: [2.991, 23.581, 8.238], radius: 3.0}
      - {center: [0.646, 24.984, 5.317], radius: 3.0}
      - {center: [13.87, 14.787, 28.146], radius: 3.0}
      - {center: [11.525, 16.19, 25.224], radius: 3.0}
      - {center: [9.18, 17.593, 22.303], radius: 3.0}
      - {center: [6.835, 18.995, 19.382], radius: 3.0}
      - {center: [4.489, 20.398, 16.461], radius: 3.0}
      - {center: [2.144, 21.801, 13.54], radius: 3.0}
      - {center: [10.678, 14.409, 30.527], radius: 3.0}
      - {center: [8.333, 15.812, 27.606], radius: 3.0}
      - {center: [5.988, 17.215, 24.684], radius: 3.0}
      - {center: [3.643, 18.618, 21.763], radius: 3.0}
      - {center: [1.298, 20.02, 18.842], radius: 3.0}
      - {center: [7.486, 14.032, 32.908], radius: 3.0}
      - {center: [5.141, 15.434, 29.987], radius: 3.0}
      - {center: [2.796, 16.837, 27.066], radius: 3.0}
      - {center: [0.451, 18.24, 24.144], radius: 3.0}
      - {center: [4.295, 13.654, 35.289], radius: 3.0}
      - {center: [1.949, 15.056, 32.368], radius: 3.0}
    oracle: {waypoints: [[9.688, 34.152, 18.893], [12.25, 20.25, 17.25], [12.25, 17.75, 16.25], [5.34, 5.169, 8.465]], planned_length: 33.2528, driven_length: 31.9504, optimal_time: 10.6501, step_limit: 64, oracle_steps: 34, min_clearance: 2.3023, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.7116, dispersion: 1.6938, characteristic_dimension: 6.7798, tortuosity: 1.069, trap_depth: 0.1946, score: 0.3032}
  - name: wall_hole-medium-033
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [30.959, 20.825, 17.028], heading: 2.937, pitch: 0.0}
    target: {center: [7.499, 41.387, 19.414], radius: 2.0}
    obstacles:
      - {center: [4.334, 14.74, 23.005], radius: 3.0}
      - {center: [5.574, 16.543, 19.657], radius: 3.0}
      - {center: [6.814, 18.346, 16.309], radius: 3.0}
      - {center: [8.054, 20.149, 12.96], radius: 3.0}
      - {center: [9.294, 21.952, 9.612], radius: 3.0}
      - {center: [10.534, 23.756, 6.264], radius: 3.0}
      - {center: [11.774, 25.559, 2.915], radius: 3.0}
      - {center: [6.672, 17.156, 25.172], radius: 3.0}
      - {center: [7.912, 18.959, 21.824], radius: 3.0}
      - {center: [9.152, 20.762, 18.476], radius: 3.0}
      - {center: [10.392, 22.565, 15.127], radius: 3.0}
      - {center: [11.632, 24.369, 11.779], radius: 3.0}
      - {center: [14.112, 27.975, 5.083], radius: 3.0}
      - {center: [15.352, 29.778, 1.734], radius: 3.0}
      - {center: [9.01, 19.572, 27.339], radius: 3.0}
      - {center: [10.25, 21.375, 23.991], radius: 3.0}
      - {center: [11.49, 23.178, 20.643], radius: 3.0}
      - {center: [12.73, 24.981, 17.294], radius: 3.0}
      - {center: [17.69, 32.194, 3.901], radius: 3.0}
      - {center: [18.93, 33.997, 0.553], radius: 3.0}
      - {center: [11.348, 21.988, 29.506], radius: 3.0}
      - {center: [12.588, 23.791, 26.158], radius: 3.0}
      - {center: [13.828, 25.594, 22.81], radius: 3.0}
      - {center: [15.068, 27.398, 19.461], radius: 3.0}
      - {center: [20.028, 34.61, 6.068], radius: 3.0}
      - {center: [21.268, 36.413, 2.72], radius: 3.0}
      - {center: [13.686, 24.404, 31.673], radius: 3.0}
      - {center: [14.926, 26.207, 28.325], radius: 3.0}
      - {center: [16.166, 28.011, 24.977], radius: 3.0}
      - {center: [17.406, 29.814, 21.628], radius: 3.0}
      - {center: [18.646, 31.617, 18.28], radius: 3.0}
      - {center: [19.886, 33.42, 14.932], radius: 3.0}
      - {center: [21.126, 35.223, 11.584], radius: 3.0}
      - {center: [22.366, 37.026, 8.235], radius: 3.0}
      - {center: [23.606, 38.83, 4.887], radius: 3.0}
      - {center: [16.024, 26.82, 33.84], radius: 3.0}
      - {center: [17.264, 28.623, 30.492], radius: 3.0}
      - {center: [18.504, 30.427, 27.144], radius: 3.0}
      - {center: [19.744, 32.23, 23.796], radius: 3.0}
      - {center: [20.984, 34.033, 20.447], radius: 3.0}
      - {center: [22.224, 35.836, 17.099], radius: 3.0}
      - {center: [23.464, 37.639, 13.751], radius: 3.0}
      - {center: [24.704, 39.443, 10.402], radius: 3.0}
      - {center: [25.944, 41.246, 7.054], radius: 3.0}
      - {center: [18.362, 29.236, 36.007], radius: 3.0}
      - {center: [19.602, 31.04, 32.659], radius: 3.0}
      - {center: [20.842, 32.843, 29.311], radius: 3.0}
      - {center: [22.082, 34.646, 25.963], radius: 3.0}
      - {center: [23.322, 36.449, 22.614], radius: 3.0}
      - {center: [24.562, 38.252, 19.266], radius: 3.0}
      - {center: [25.802, 40.055, 15.918], radius: 3.0}
      - {center: [27.042, 41.859, 12.57], radius: 3.0}
      - {center: [28.282, 43.662, 9.221], radius: 3.0}
      - {center: [20.7, 31.653, 38.174], radius: 3.0}
      - {center: [21.94, 33.456, 34.826], radius: 3.0}
      - {center: [23.18, 35.259, 31.478], radius: 3.0}
      - {center: [24.42, 37.062, 28.13], radius: 3.0}
      - {center: [25.66, 38.865, 24.781], radius: 3.0}
      - {center: [26.9, 40.668, 21.433], radius: 3.0}
      - {center: [28.14, 42.472, 18.085], radius: 3.0}
      - {center: [29.38, 44.275, 14.737], radius: 3.0}
      - {center: [30.62, 46.078, 11.388], radius: 3.0}
      - {center: [23.038, 34.069, 40.342], radius: 3.0}
      - {center: [24.278, 35.872, 36.993], radius: 3.0}
      - {center: [25.518, 37.675, 33.645], radius: 3.0}
      - {center: [26.758, 39.478, 30.297], radius: 3.0}
      - {center: [27.998, 41.281, 26.948], radius: 3.0}
      - {center: [29.238, 43.085, 23.6], radius: 3.0}
      - {center: [30.478, 44.888, 20.252], radius: 3.0}
      - {center: [31.718, 46.691, 16.904], radius: 3.0}
      - {center: [32.958, 48.494, 13.555], radius: 3.0}
    oracle: {waypoints: [[30.959, 20.825, 17.028], [16.75, 28.75, 13.75], [15.25, 30.25, 13.75], [7.499, 41.387, 19.414]], planned_length: 33.4214, driven_length: 32.3484, optimal_time: 10.7828, step_limit: 65, oracle_steps: 35, min_clearance: 2.8571, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5692, average_visibility: 6.7309, dispersion: 1.3877, characteristic_dimension: 7.2523, tortuosity: 1.0682, trap_depth: 0.308, score: 0.2898}
  - name: wall_hole-medium-034
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 68
    start: {position: [10.898, 10.692, 13.743], heading: 1.913, pitch: 0.0}
    target: {center: [5.899, 43.965, 7.753], radius: 2.0}
    obstacles:
      - {center: [15.644, 31.111, 31.876], radius: 3.0}
      - {center: [12.104, 30.279, 30.209], radius: 3.0}
      - {center: [8.564, 29.447, 28.543], radius: 3.0}
      - {center: [5.024, 28.615, 26.877], radius: 3.0}
      - {center: [1.484, 27.783, 25.21], radius: 3.0}
      - {center: [17.412, 30.734, 28.308], radius: 3.0}
      - {center: [13.872, 29.902, 26.641], radius: 3.0}
      - {center: [10.332, 29.07, 24.975], radius: 3.0}
      - {center: [6.792, 28.239, 23.308], radius: 3.0}
      - {center: [3.252, 27.407, 21.642], radius: 3.0}
      - {center: [19.18, 30.358, 24.739], radius: 3.0}
      - {center: [15.64, 29.526, 23.073], radius: 3.0}
      - {center: [12.1, 28.694, 21.407], radius: 3.0}
      - {center: [8.56, 27.862, 19.74], radius: 3.0}
      - {center: [5.02, 27.03, 18.074], radius: 3.0}
      - {center: [1.481, 26.198, 16.407], radius: 3.0}
      - {center: [20.948, 29.981, 21.171], radius: 3.0}
      - {center: [17.408, 29.149, 19.505], radius: 3.0}
      - {center: [13.869, 28.317, 17.839], radius: 3.0}
      - {center: [10.329, 27.485, 16.172], radius: 3.0}
      - {center: [6.789, 26.653, 14.506], radius: 3.0}
      - {center: [22.717, 29.604, 17.603], radius: 3.0}
      - {center: [19.177, 28.772, 15.937], radius: 3.0}
      - {center: [15.637, 27.94, 14.27], radius: 3.0}
      - {center: [12.097, 27.109, 12.604], radius: 3.0}
      - {center: [24.485, 29.228, 14.035], radius: 3.0}
      - {center: [20.945, 28.396, 12.369], radius: 3.0}
      - {center: [17.405, 27.564, 10.702], radius: 3.0}
      - {center: [13.865, 26.732, 9.036], radius: 3.0}
      - {center: [10.325, 25.9, 7.369], radius: 3.0}
      - {center: [26.253, 28.851, 10.467], radius: 3.0}
      - {center: [22.713, 28.019, 8.8], radius: 3.0}
      - {center: [19.173, 27.187, 7.134], radius: 3.0}
      - {center: [15.633, 26.355, 5.468], radius: 3.0}
      - {center: [12.093, 25.523, 3.801], radius: 3.0}
      - {center: [8.553, 24.692, 2.135], radius: 3.0}
      - {center: [5.013, 23.86, 0.469], radius: 3.0}
      - {center: [28.021, 28.474, 6.899], radius: 3.0}
      - {center: [24.481, 27.642, 5.232], radius: 3.0}
      - {center: [20.941, 26.81, 3.566], radius: 3.0}
      - {center: [17.401, 25.979, 1.9], radius: 3.0}
      - {center: [13.861, 25.147, 0.233], radius: 3.0}
      - {center: [29.789, 28.098, 3.331], radius: 3.0}
      - {center: [26.249, 27.266, 1.664], radius: 3.0}
    oracle: {waypoints: [[10.898, 10.692, 13.743], [4.75, 25.75, 8.75], [5.899, 43.965, 7.753]], planned_length: 35.2923, driven_length: 33.9808, optimal_time: 11.3269, step_limit: 68, oracle_steps: 36, min_clearance: 2.4434, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5538, average_visibility: 6.7142, dispersion: 1.9068, characteristic_dimension: 7.658, tortuosity: 1.0327, trap_depth: 0.0, score: 0.2826}
  - name: wall_hole-medium-035
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 66
    start: {position: [10.139, 9.147, 25.359], heading: 1.306, pitch: 0.0}
    target: {center: [25.645, 34.345, 14.615], radius: 2.0}
    obstacles:
      - {center: [2.004, 25.83, 4.383], radius: 3.0}
      - {center: [5.425, 23.758, 4.46], radius: 3.0}
      - {center: [8.845, 21.685, 4.536], radius: 3.0}
      - {center: [12.266, 19.613, 4.612], radius: 3.0}
      - {center: [15.686, 17.541, 4.689], radius: 3.0}
      - {center: [19.107, 15.469, 4.765], radius: 3.0}
      - {center: [22.527, 13.396, 4.841], radius: 3.0}
      - {center: [25.948, 11.324, 4.918], radius: 3.0}
      - {center: [29.368, 9.252, 4.994], radius: 3.0}
      - {center: [2.65, 27.035, 8.142], radius: 3.0}
      - {center: [6.071, 24.963, 8.218], radius: 3.0}
      - {center: [9.491, 22.891, 8.295], radius: 3.0}
      - {center: [12.912, 20.818, 8.371], radius: 3.0}
      - {center: [16.332, 18.746, 8.448], radius: 3.0}
      - {center: [19.753, 16.674, 8.524], radius: 3.0}
      - {center: [23.173, 14.601, 8.6], radius: 3.0}
      - {center: [26.594, 12.529, 8.677], radius: 3.0}
      - {center: [30.014, 10.457, 8.753], radius: 3.0}
      - {center: [3.297, 28.24, 11.901], radius: 3.0}
      - {center: [6.717, 26.168, 11.977], radius: 3.0}
      - {center: [20.399, 17.879, 12.283], radius: 3.0}
      - {center: [23.82, 15.807, 12.359], radius: 3.0}
      - {center: [27.24, 13.734, 12.436], radius: 3.0}
      - {center: [30.661, 11.662, 12.512], radius: 3.0}
      - {center: [3.943, 29.446, 15.66], radius: 3.0}
      - {center: [7.363, 27.373, 15.736], radius: 3.0}
      - {center: [21.045, 19.084, 16.042], radius: 3.0}
      - {center: [24.466, 17.012, 16.118], radius: 3.0}
      - {center: [27.886, 14.94, 16.195], radius: 3.0}
      - {center: [31.307, 12.867, 16.271], radius: 3.0}
      - {center: [4.589, 30.651, 19.419], radius: 3.0}
      - {center: [8.01, 28.579, 19.495], radius: 3.0}
      - {center: [11.43, 26.506, 19.572], radius: 3.0}
      - {center: [18.271, 22.362, 19.725], radius: 3.0}
      - {center: [21.692, 20.289, 19.801], radius: 3.0}
      - {center: [25.112, 18.217, 19.877], radius: 3.0}
      - {center: [28.533, 16.145, 19.954], radius: 3.0}
      - {center: [31.953, 14.072, 20.03], radius: 3.0}
      - {center: [5.235, 31.856, 23.178], radius: 3.0}
      - {center: [8.656, 29.784, 23.254], radius: 3.0}
      - {center: [12.076, 27.711, 23.331], radius: 3.0}
      - {center: [15.497, 25.639, 23.407], radius: 3.0}
      - {center: [18.917, 23.567, 23.484], radius: 3.0}
      - {center: [22.338, 21.495, 23.56], radius: 3.0}
      - {center: [25.758, 19.422, 23.636], radius: 3.0}
      - {center: [29.179, 17.35, 23.713], radius: 3.0}
      - {center: [32.599, 15.278, 23.789], radius: 3.0}
      - {center: [5.882, 33.061, 26.937], radius: 3.0}
      - {center: [9.302, 30.989, 27.013], radius: 3.0}
      - {center: [12.722, 28.917, 27.09], radius: 3.0}
      - {center: [16.143, 26.844, 27.166], radius: 3.0}
      - {center: [19.563, 24.772, 27.243], radius: 3.0}
      - {center: [22.984, 22.7, 27.319], radius: 3.0}
      - {center: [26.404, 20.627, 27.395], radius: 3.0}
      - {center: [29.825, 18.555, 27.472], radius: 3.0}
      - {center: [33.245, 16.483, 27.548], radius: 3.0}
      - {center: [6.528, 34.266, 30.696], radius: 3.0}
      - {center: [9.948, 32.194, 30.772], radius: 3.0}
      - {center: [13.369, 30.122, 30.849], radius: 3.0}
      - {center: [16.789, 28.049, 30.925], radius: 3.0}
      - {center: [20.21, 25.977, 31.002], radius: 3.0}
      - {center: [23.63, 23.905, 31.078], radius: 3.0}
      - {center: [27.051, 21.833, 31.154], radius: 3.0}
      - {center: [30.471, 19.76, 31.231], radius: 3.0}
      - {center: [33.892, 17.688, 31.307], radius: 3.0}
      - {center: [7.174, 35.472, 34.455], radius: 3.0}
      - {center: [10.594, 33.399, 34.531], radius: 3.0}
      - {center: [14.015, 31.327, 34.608], radius: 3.0}
      - {center: [17.435, 29.255, 34.684], radius: 3.0}
      - {center: [20.856, 27.182, 34.76], radius: 3.0}
      - {center: [24.276, 25.11, 34.837], radius: 3.0}
      - {center: [27.697, 23.038, 34.913], radius: 3.0}
      - {center: [31.117, 20.965, 34.99], radius: 3.0}
      - {center: [34.538, 18.893, 35.066], radius: 3.0}
    oracle: {waypoints: [[10.139, 9.147, 25.359], [15.75, 20.75, 14.75], [15.75, 23.25, 14.75], [25.645, 34.345, 14.615]], planned_length: 34.0602, driven_length: 32.8252, optimal_time: 10.9417, step_limit: 66, oracle_steps: 42, min_clearance: 2.7681, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5637, average_visibility: 6.7594, dispersion: 1.2802, characteristic_dimension: 6.7845, tortuosity: 1.0821, trap_depth: 0.0, score: 0.2888}
  - name: wall_hole-medium-036
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 62
    start: {position: [6.779, 24.306, 39.324], heading: -1.097, pitch: 0.0}
    target: {center: [30.396, 7.229, 30.905], radius: 2.0}
    obstacles:
      - {center: [32.113, 32.9, 41.128], radius: 3.0}
      - {center: [30.175, 31.868, 37.784], radius: 3.0}
      - {center: [28.237, 30.836, 34.441], radius: 3.0}
      - {center: [26.299, 29.803, 31.097], radius: 3.0}
      - {center: [24.361, 28.771, 27.754], radius: 3.0}
      - {center: [22.423, 27.739, 24.41], radius: 3.0}
      - {center: [20.484, 26.707, 21.067], radius: 3.0}
      - {center: [18.546, 25.675, 17.723], radius: 3.0}
      - {center: [16.608, 24.643, 14.38], radius: 3.0}
      - {center: [30.517, 29.759, 43.022], radius: 3.0}
      - {center: [28.579, 28.727, 39.679], radius: 3.0}
      - {center: [26.641, 27.695, 36.335], radius: 3.0}
      - {center: [24.703, 26.663, 32.992], radius: 3.0}
      - {center: [22.765, 25.631, 29.648], radius: 3.0}
      - {center: [20.827, 24.599, 26.305], radius: 3.0}
      - {center: [18.889, 23.567, 22.961], radius: 3.0}
      - {center: [16.951, 22.535, 19.618], radius: 3.0}
      - {center: [15.013, 21.502, 16.274], radius: 3.0}
      - {center: [28.922, 26.618, 44.917], radius: 3.0}
      - {center: [26.984, 25.586, 41.573], radius: 3.0}
      - {center: [25.045, 24.554, 38.23], radius: 3.0}
      - {center: [23.107, 23.522, 34.886], radius: 3.0}
      - {center: [21.169, 22.49, 31.543], radius: 3.0}
      - {center: [19.231, 21.458, 28.199], radius: 3.0}
      - {center: [17.293, 20.426, 24.856], radius: 3.0}
      - {center: [15.355, 19.394, 21.512], radius: 3.0}
      - {center: [13.417, 18.362, 18.169], radius: 3.0}
      - {center: [27.326, 23.477, 46.811], radius: 3.0}
      - {center: [25.388, 22.445, 43.468], radius: 3.0}
      - {center: [23.45, 21.413, 40.124], radius: 3.0}
      - {center: [21.512, 20.381, 36.781], radius: 3.0}
      - {center: [19.574, 19.349, 33.437], radius: 3.0}
      - {center: [17.635, 18.317, 30.094], radius: 3.0}
      - {center: [15.697, 17.285, 26.75], radius: 3.0}
      - {center: [13.759, 16.253, 23.407], radius: 3.0}
      - {center: [11.821, 15.221, 20.063], radius: 3.0}
      - {center: [25.73, 20.336, 48.706], radius: 3.0}
      - {center: [23.792, 19.304, 45.362], radius: 3.0}
      - {center: [21.854, 18.272, 42.019], radius: 3.0}
      - {center: [19.916, 17.24, 38.675], radius: 3.0}
      - {center: [12.164, 13.112, 25.301], radius: 3.0}
      - {center: [10.225, 12.08, 21.958], radius: 3.0}
      - {center: [22.196, 16.163, 47.257], radius: 3.0}
      - {center: [20.258, 15.131, 43.913], radius: 3.0}
      - {center: [18.32, 14.099, 40.57], radius: 3.0}
      - {center: [10.568, 9.971, 27.196], radius: 3.0}
      - {center: [8.63, 8.939, 23.852], radius: 3.0}
      - {center: [20.601, 13.023, 49.151], radius: 3.0}
      - {center: [18.663, 11.991, 45.808], radius: 3.0}
      - {center: [16.725, 10.959, 42.464], radius: 3.0}
      - {center: [14.786, 9.927, 39.121], radius: 3.0}
      - {center: [10.91, 7.862, 32.434], radius: 3.0}
      - {center: [8.972, 6.83, 29.09], radius: 3.0}
      - {center: [7.034, 5.798, 25.747], radius: 3.0}
      - {center: [17.067, 8.85, 47.702], radius: 3.0}
      - {center: [15.129, 7.818, 44.359], radius: 3.0}
      - {center: [13.191, 6.786, 41.015], radius: 3.0}
      - {center: [11.253, 5.754, 37.672], radius: 3.0}
      - {center: [9.315, 4.722, 34.328], radius: 3.0}
      - {center: [7.376, 3.69, 30.985], radius: 3.0}
      - {center: [5.438, 2.658, 27.641], radius: 3.0}
      - {center: [15.471, 5.709, 49.596], radius: 3.0}
      - {center: [13.533, 4.677, 46.253], radius: 3.0}
      - {center: [11.595, 3.645, 42.91], radius: 3.0}
      - {center: [9.657, 2.613, 39.566], radius: 3.0}
      - {center: [7.719, 1.581, 36.223], radius: 3.0}
      - {center: [5.781, 0.549, 32.879], radius: 3.0}
    oracle: {waypoints: [[6.779, 24.306, 39.324], [24.25, 7.25, 30.75], [30.396, 7.229, 30.905]], planned_length: 32.0257, driven_length: 30.7896, optimal_time: 10.2632, step_limit: 62, oracle_steps: 35, min_clearance: 2.6285, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5635, average_visibility: 6.7666, dispersion: 1.2923, characteristic_dimension: 7.1709, tortuosity: 1.0557, trap_depth: 0.0, score: 0.2792}
  - name: wall_hole-medium-037
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 64
    start: {position: [24.653, 39.632, 16.87], heading: -2.497, pitch: 0.0}
    target: {center: [10.463, 10.011, 16.931], radius: 2.0}
    obstacles:
      - {center: [8.779, 27.911, 1.593], radius: 3.0}
      - {center: [6.855, 28.84, 4.974], radius: 3.0}
      - {center: [4.931, 29.769, 8.355], radius: 3.0}
      - {center: [3.006, 30.698, 11.737], radius: 3.0}
      - {center: [1.082, 31.627, 15.118], radius: 3.0}
      - {center: [13.755, 25.525, 0.348], radius: 3.0}
      - {center: [11.831, 26.454, 3.729], radius: 3.0}
      - {center: [9.906, 27.383, 7.111], radius: 3.0}
      - {center: [7.982, 28.312, 10.492], radius: 3.0}
      - {center: [6.057, 29.24, 13.874], radius: 3.0}
      - {center: [4.133, 30.169, 17.255], radius: 3.0}
      - {center: [2.209, 31.098, 20.637], radius: 3.0}
      - {center: [0.284, 32.027, 24.018], radius: 3.0}
      - {center: [16.806, 24.068, 2.485], radius: 3.0}
      - {center: [14.882, 24.997, 5.866], radius: 3.0}
      - {center: [12.957, 25.926, 9.248], radius: 3.0}
      - {center: [11.033, 26.854, 12.629], radius: 3.0}
      - {center: [9.109, 27.783, 16.01], radius: 3.0}
      - {center: [7.184, 28.712, 19.392], radius: 3.0}
      - {center: [5.26, 29.641, 22.773], radius: 3.0}
      - {center: [3.336, 30.569, 26.155], radius: 3.0}
      - {center: [21.782, 21.682, 1.24], radius: 3.0}
      - {center: [19.857, 22.611, 4.621], radius: 3.0}
      - {center: [17.933, 23.539, 8.003], radius: 3.0}
      - {center: [16.009, 24.468, 11.384], radius: 3.0}
      - {center: [14.084, 25.397, 14.766], radius: 3.0}
      - {center: [12.16, 26.326, 18.147], radius: 3.0}
      - {center: [10.236, 27.254, 21.529], radius: 3.0}
      - {center: [8.311, 28.183, 24.91], radius: 3.0}
      - {center: [6.387, 29.112, 28.292], radius: 3.0}
      - {center: [24.833, 20.225, 3.377], radius: 3.0}
      - {center: [22.909, 21.153, 6.758], radius: 3.0}
      - {center: [20.984, 22.082, 10.14], radius: 3.0}
      - {center: [19.06, 23.011, 13.521], radius: 3.0}
      - {center: [13.287, 25.797, 23.665], radius: 3.0}
      - {center: [11.363, 26.726, 27.047], radius: 3.0}
      - {center: [9.438, 27.655, 30.428], radius: 3.0}
      - {center: [27.884, 18.767, 5.513], radius: 3.0}
      - {center: [25.96, 19.696, 8.895], radius: 3.0}
      - {center: [24.036, 20.625, 12.276], radius: 3.0}
      - {center: [22.111, 21.553, 15.658], radius: 3.0}
      - {center: [14.414, 25.269, 29.184], radius: 3.0}
      - {center: [12.49, 26.197, 32.565], radius: 3.0}
      - {center: [30.936, 17.31, 7.65], radius: 3.0}
      - {center: [29.011, 18.239, 11.032], radius: 3.0}
      - {center: [27.087, 19.167, 14.413], radius: 3.0}
      - {center: [25.163, 20.096, 17.795], radius: 3.0}
      - {center: [19.39, 22.882, 27.939], radius: 3.0}
      - {center: [17.465, 23.811, 31.32], radius: 3.0}
      - {center: [15.541, 24.74, 34.702], radius: 3.0}
      - {center: [33.987, 15.852, 9.787], radius: 3.0}
      - {center: [32.063, 16.781, 13.168], radius: 3.0}
      - {center: [30.138, 17.71, 16.55], radius: 3.0}
      - {center: [28.214, 18.639, 19.931], radius: 3.0}
      - {center: [26.29, 19.568, 23.313], radius: 3.0}
      - {center: [24.365, 20.496, 26.694], radius: 3.0}
      - {center: [22.441, 21.425, 30.076], radius: 3.0}
      - {center: [20.517, 22.354, 33.457], radius: 3.0}
      - {center: [18.592, 23.283, 36.839], radius: 3.0}
      - {center: [37.038, 14.395, 11.924], radius: 3.0}
      - {center: [35.114, 15.324, 15.305], radius: 3.0}
      - {center: [33.19, 16.253, 18.687], radius: 3.0}
      - {center: [31.265, 17.181, 22.068], radius: 3.0}
      - {center: [29.341, 18.11, 25.45], radius: 3.0}
      - {center: [27.417, 19.039, 28.831], radius: 3.0}
      - {center: [25.492, 19.968, 32.212], radius: 3.0}
      - {center: [23.568, 20.896, 35.594], radius: 3.0}
      - {center: [21.643, 21.825, 38.975], radius: 3.0}
    oracle: {waypoints: [[24.653, 39.632, 16.87], [17.25, 23.75, 19.25], [10.463, 10.011, 16.931]], planned_length: 33.1819, driven_length: 31.6684, optimal_time: 10.5561, step_limit: 64, oracle_steps: 33, min_clearance: 2.7169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6807, average_visibility: 6.7718, dispersion: 1.3582, characteristic_dimension: 7.5481, tortuosity: 1.0103, trap_depth: 0.0, score: 0.2641}
  - name: wall_hole-medium-038
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 73
    start: {position: [5.544, 41.892, 13.649], heading: -0.795, pitch: 0.0}
    target: {center: [34.512, 21.625, 18.519], radius: 2.0}
    obstacles:
      - {center: [31.202, 44.555, 1.136], radius: 3.0}
      - {center: [28.938, 41.265, 0.909], radius: 3.0}
      - {center: [26.674, 37.975, 0.682], radius: 3.0}
      - {center: [24.411, 34.685, 0.454], radius: 3.0}
      - {center: [22.147, 31.395, 0.227], radius: 3.0}
      - {center: [19.883, 28.105, 0.0], radius: 3.0}
      - {center: [30.624, 44.68, 5.092], radius: 3.0}
      - {center: [28.36, 41.389, 4.865], radius: 3.0}
      - {center: [26.096, 38.099, 4.638], radius: 3.0}
      - {center: [23.833, 34.809, 4.41], radius: 3.0}
      - {center: [19.305, 28.229, 3.956], radius: 3.0}
      - {center: [17.042, 24.939, 3.729], radius: 3.0}
      - {center: [14.778, 21.649, 3.502], radius: 3.0}
      - {center: [12.515, 18.359, 3.275], radius: 3.0}
      - {center: [30.046, 44.804, 9.048], radius: 3.0}
      - {center: [27.782, 41.514, 8.821], radius: 3.0}
      - {center: [25.518, 38.224, 8.594], radius: 3.0}
      - {center: [16.464, 25.064, 7.685], radius: 3.0}
      - {center: [14.2, 21.774, 7.458], radius: 3.0}
      - {center: [11.937, 18.484, 7.231], radius: 3.0}
      - {center: [29.468, 44.929, 13.004], radius: 3.0}
      - {center: [27.204, 41.639, 12.777], radius: 3.0}
      - {center: [24.94, 38.349, 12.55], radius: 3.0}
      - {center: [22.677, 35.059, 12.323], radius: 3.0}
      - {center: [15.886, 25.188, 11.641], radius: 3.0}
      - {center: [13.622, 21.898, 11.414], radius: 3.0}
      - {center: [11.359, 18.608, 11.187], radius: 3.0}
      - {center: [28.89, 45.053, 16.96], radius: 3.0}
      - {center: [26.626, 41.763, 16.733], radius: 3.0}
      - {center: [24.362, 38.473, 16.506], radius: 3.0}
      - {center: [22.099, 35.183, 16.279], radius: 3.0}
      - {center: [19.835, 31.893, 16.052], radius: 3.0}
      - {center: [17.572, 28.603, 15.824], radius: 3.0}
      - {center: [15.308, 25.313, 15.597], radius: 3.0}
      - {center: [13.044, 22.023, 15.37], radius: 3.0}
      - {center: [10.781, 18.733, 15.143], radius: 3.0}
      - {center: [28.312, 45.178, 20.916], radius: 3.0}
      - {center: [26.048, 41.888, 20.689], radius: 3.0}
      - {center: [23.784, 38.598, 20.462], radius: 3.0}
      - {center: [21.521, 35.308, 20.235], radius: 3.0}
      - {center: [19.257, 32.018, 20.008], radius: 3.0}
      - {center: [16.994, 28.728, 19.78], radius: 3.0}
      - {center: [14.73, 25.438, 19.553], radius: 3.0}
      - {center: [12.466, 22.147, 19.326], radius: 3.0}
      - {center: [10.203, 18.857, 19.099], radius: 3.0}
      - {center: [27.734, 45.302, 24.872], radius: 3.0}
      - {center: [25.47, 42.012, 24.645], radius: 3.0}
      - {center: [23.206, 38.722, 24.418], radius: 3.0}
      - {center: [20.943, 35.432, 24.191], radius: 3.0}
      - {center: [18.679, 32.142, 23.964], radius: 3.0}
      - {center: [16.416, 28.852, 23.737], radius: 3.0}
      - {center: [14.152, 25.562, 23.509], radius: 3.0}
      - {center: [11.888, 22.272, 23.282], radius: 3.0}
      - {center: [9.625, 18.982, 23.055], radius: 3.0}
      - {center: [27.156, 45.427, 28.828], radius: 3.0}
      - {center: [24.892, 42.137, 28.601], radius: 3.0}
      - {center: [22.628, 38.847, 28.374], radius: 3.0}
      - {center: [20.365, 35.557, 28.147], radius: 3.0}
      - {center: [18.101, 32.267, 27.92], radius: 3.0}
      - {center: [15.838, 28.977, 27.693], radius: 3.0}
      - {center: [13.574, 25.687, 27.465], radius: 3.0}
      - {center: [11.31, 22.397, 27.238], radius: 3.0}
      - {center: [9.047, 19.107, 27.011], radius: 3.0}
      - {center: [26.578, 45.552, 32.784], radius: 3.0}
      - {center: [24.314, 42.261, 32.557], radius: 3.0}
      - {center: [22.05, 38.971, 32.33], radius: 3.0}
      - {center: [19.787, 35.681, 32.103], radius: 3.0}
      - {center: [17.523, 32.391, 31.876], radius: 3.0}
      - {center: [15.26, 29.101, 31.649], radius: 3.0}
      - {center: [12.996, 25.811, 31.422], radius: 3.0}
      - {center: [10.732, 22.521, 31.194], radius: 3.0}
      - {center: [8.469, 19.231, 30.967], radius: 3.0}
    oracle: {waypoints: [[5.544, 41.892, 13.649], [18.25, 30.75, 10.75], [20.25, 29.75, 10.75], [34.512, 21.625, 18.519]], planned_length: 37.542, driven_length: 36.3551, optimal_time: 12.1184, step_limit: 73, oracle_steps: 39, min_clearance: 2.7231, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5407, average_visibility: 6.7148, dispersion: 1.3947, characteristic_dimension: 6.755, tortuosity: 1.052, trap_depth: 0.692, score: 0.3055}
  - name: wall_hole-medium-039
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 70
    start: {position: [10.355, 8.834, 10.302], heading: 1.068, pitch: 0.0}
    target: {center: [32.849, 34.103, 15.226], radius: 2.0}
    obstacles:
      - {center: [9.156, 31.202, 29.017], radius: 3.0}
      - {center: [9.496, 31.671, 25.059], radius: 3.0}
      - {center: [9.836, 32.139, 21.101], radius: 3.0}
      - {center: [10.176, 32.608, 17.143], radius: 3.0}
      - {center: [10.516, 33.076, 13.185], radius: 3.0}
      - {center: [10.856, 33.545, 9.227], radius: 3.0}
      - {center: [11.196, 34.013, 5.27], radius: 3.0}
      - {center: [11.537, 34.482, 1.312], radius: 3.0}
      - {center: [12.149, 28.549, 28.96], radius: 3.0}
      - {center: [12.489, 29.017, 25.002], radius: 3.0}
      - {center: [12.829, 29.486, 21.044], radius: 3.0}
      - {center: [13.169, 29.954, 17.086], radius: 3.0}
      - {center: [13.509, 30.423, 13.128], radius: 3.0}
      - {center: [13.849, 30.891, 9.171], radius: 3.0}
      - {center: [14.189, 31.36, 5.213], radius: 3.0}
      - {center: [14.53, 31.829, 1.255], radius: 3.0}
      - {center: [15.142, 25.896, 28.903], radius: 3.0}
      - {center: [15.482, 26.364, 24.945], radius: 3.0}
      - {center: [15.822, 26.833, 20.987], radius: 3.0}
      - {center: [16.162, 27.301, 17.029], radius: 3.0}
      - {center: [16.502, 27.77, 13.072], radius: 3.0}
      - {center: [16.842, 28.238, 9.114], radius: 3.0}
      - {center: [17.182, 28.707, 5.156], radius: 3.0}
      - {center: [17.522, 29.175, 1.198], radius: 3.0}
      - {center: [18.134, 23.243, 28.846], radius: 3.0}
      - {center: [18.475, 23.711, 24.888], radius: 3.0}
      - {center: [18.815, 24.18, 20.93], radius: 3.0}
      - {center: [19.155, 24.648, 16.973], radius: 3.0}
      - {center: [19.495, 25.117, 13.015], radius: 3.0}
      - {center: [19.835, 25.585, 9.057], radius: 3.0}
      - {center: [20.175, 26.054, 5.099], radius: 3.0}
      - {center: [20.515, 26.522, 1.141], radius: 3.0}
      - {center: [21.127, 20.589, 28.789], radius: 3.0}
      - {center: [22.488, 22.464, 12.958], radius: 3.0}
      - {center: [22.828, 22.932, 9.0], radius: 3.0}
      - {center: [23.168, 23.401, 5.042], radius: 3.0}
      - {center: [23.508, 23.869, 1.084], radius: 3.0}
      - {center: [24.12, 17.936, 28.733], radius: 3.0}
      - {center: [25.481, 19.81, 12.901], radius: 3.0}
      - {center: [25.821, 20.279, 8.943], radius: 3.0}
      - {center: [26.161, 20.747, 4.985], radius: 3.0}
      - {center: [26.501, 21.216, 1.027], radius: 3.0}
      - {center: [27.113, 15.283, 28.676], radius: 3.0}
      - {center: [27.453, 15.752, 24.718], radius: 3.0}
      - {center: [27.794, 16.22, 20.76], radius: 3.0}
      - {center: [28.134, 16.689, 16.802], radius: 3.0}
      - {center: [28.474, 17.157, 12.844], radius: 3.0}
      - {center: [28.814, 17.626, 8.886], radius: 3.0}
      - {center: [29.154, 18.094, 4.928], radius: 3.0}
      - {center: [29.494, 18.563, 0.97], radius: 3.0}
      - {center: [30.106, 12.63, 28.619], radius: 3.0}
      - {center: [30.446, 13.099, 24.661], radius: 3.0}
      - {center: [30.786, 13.567, 20.703], radius: 3.0}
      - {center: [31.127, 14.036, 16.745], radius: 3.0}
      - {center: [31.467, 14.504, 12.787], radius: 3.0}
      - {center: [31.807, 14.973, 8.829], radius: 3.0}
      - {center: [32.147, 15.441, 4.872], radius: 3.0}
      - {center: [32.487, 15.91, 0.914], radius: 3.0}
      - {center: [33.099, 9.977, 28.562], radius: 3.0}
      - {center: [33.439, 10.445, 24.604], radius: 3.0}
      - {center: [33.779, 10.914, 20.646], radius: 3.0}
      - {center: [34.119, 11.382, 16.688], radius: 3.0}
      - {center: [34.46, 11.851, 12.73], radius: 3.0}
      - {center: [34.8, 12.319, 8.773], radius: 3.0}
      - {center: [35.14, 12.788, 4.815], radius: 3.0}
      - {center: [35.48, 13.257, 0.857], radius: 3.0}
    oracle: {waypoints: [[10.355, 8.834, 10.302], [22.75, 20.25, 18.25], [24.75, 22.25, 18.25], [32.849, 34.103, 15.226]], planned_length: 36.1307, driven_length: 34.9591, optimal_time: 11.653, step_limit: 70, oracle_steps: 39, min_clearance: 2.8383, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5746, average_visibility: 6.726, dispersion: 1.2237, characteristic_dimension: 6.6893, tortuosity: 1.0569, trap_depth: 0.0, score: 0.2859}
  - name: wall_hole-medium-040
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 71
    start: {position: [29.834, 5.803, 9.083], heading: 1.851, pitch: 0.0}
    target: {center: [8.93, 34.648, 11.276], radius: 2.0}
    obstacles:
      - {center: [8.787, 12.846, 28.813], radius: 3.0}
      - {center: [8.071, 12.626, 24.884], radius: 3.0}
      - {center: [7.354, 12.405, 20.955], radius: 3.0}
      - {center: [6.638, 12.185, 17.026], radius: 3.0}
      - {center: [5.922, 11.965, 13.096], radius: 3.0}
      - {center: [5.206, 11.744, 9.167], radius: 3.0}
      - {center: [4.489, 11.524, 5.238], radius: 3.0}
      - {center: [3.773, 11.303, 1.309], radius: 3.0}
      - {center: [11.949, 15.191, 28.105], radius: 3.0}
      - {center: [11.233, 14.971, 24.176], radius: 3.0}
      - {center: [10.516, 14.751, 20.247], radius: 3.0}
      - {center: [9.8, 14.53, 16.318], radius: 3.0}
      - {center: [9.084, 14.31, 12.389], radius: 3.0}
      - {center: [8.368, 14.09, 8.459], radius: 3.0}
      - {center: [7.651, 13.869, 4.53], radius: 3.0}
      - {center: [6.935, 13.649, 0.601], radius: 3.0}
      - {center: [15.111, 17.537, 27.397], radius: 3.0}
      - {center: [14.394, 17.316, 23.468], radius: 3.0}
      - {center: [13.678, 17.096, 19.539], radius: 3.0}
      - {center: [12.962, 16.876, 15.61], radius: 3.0}
      - {center: [12.246, 16.655, 11.681], radius: 3.0}
      - {center: [11.53, 16.435, 7.751], radius: 3.0}
      - {center: [10.813, 16.215, 3.822], radius: 3.0}
      - {center: [18.273, 19.882, 26.689], radius: 3.0}
      - {center: [17.556, 19.662, 22.76], radius: 3.0}
      - {center: [16.84, 19.441, 18.831], radius: 3.0}
      - {center: [16.124, 19.221, 14.902], radius: 3.0}
      - {center: [15.408, 19.001, 10.973], radius: 3.0}
      - {center: [14.692, 18.78, 7.044], radius: 3.0}
      - {center: [13.975, 18.56, 3.114], radius: 3.0}
      - {center: [21.435, 22.228, 25.981], radius: 3.0}
      - {center: [20.718, 22.007, 22.052], radius: 3.0}
      - {center: [20.002, 21.787, 18.123], radius: 3.0}
      - {center: [19.286, 21.566, 14.194], radius: 3.0}
      - {center: [24.597, 24.573, 25.274], radius: 3.0}
      - {center: [23.88, 24.353, 21.344], radius: 3.0}
      - {center: [23.164, 24.132, 17.415], radius: 3.0}
      - {center: [22.448, 23.912, 13.486], radius: 3.0}
      - {center: [27.759, 26.918, 24.566], radius: 3.0}
      - {center: [27.042, 26.698, 20.636], radius: 3.0}
      - {center: [26.326, 26.478, 16.707], radius: 3.0}
      - {center: [25.61, 26.257, 12.778], radius: 3.0}
      - {center: [24.894, 26.037, 8.849], radius: 3.0}
      - {center: [24.178, 25.816, 4.92], radius: 3.0}
      - {center: [23.461, 25.596, 0.991], radius: 3.0}
      - {center: [30.921, 29.264, 23.858], radius: 3.0}
      - {center: [30.204, 29.043, 19.929], radius: 3.0}
      - {center: [29.488, 28.823, 15.999], radius: 3.0}
      - {center: [28.772, 28.603, 12.07], radius: 3.0}
      - {center: [28.056, 28.382, 8.141], radius: 3.0}
      - {center: [27.339, 28.162, 4.212], radius: 3.0}
      - {center: [26.623, 27.941, 0.283], radius: 3.0}
      - {center: [34.083, 31.609, 23.15], radius: 3.0}
      - {center: [33.366, 31.389, 19.221], radius: 3.0}
      - {center: [32.65, 31.168, 15.291], radius: 3.0}
      - {center: [31.934, 30.948, 11.362], radius: 3.0}
      - {center: [31.218, 30.727, 7.433], radius: 3.0}
      - {center: [30.501, 30.507, 3.504], radius: 3.0}
    oracle: {waypoints: [[29.834, 5.803, 9.083], [20.25, 21.75, 8.75], [18.75, 23.25, 8.75], [8.93, 34.648, 11.276]], planned_length: 35.9851, driven_length: 35.1, optimal_time: 11.7, step_limit: 71, oracle_steps: 36, min_clearance: 2.5555, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.7558, dispersion: 1.2092, characteristic_dimension: 6.9838, tortuosity: 1.0083, trap_depth: 0.0, score: 0.2749}
  - name: wall_hole-medium-041
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 71
    start: {position: [37.766, 13.199, 30.592], heading: 2.338, pitch: 0.0}
    target: {center: [5.097, 23.352, 23.666], radius: 2.0}
    obstacles:
      - {center: [24.82, 34.298, 42.828], radius: 3.0}
      - {center: [23.618, 30.483, 42.904], radius: 3.0}
      - {center: [22.417, 26.669, 42.979], radius: 3.0}
      - {center: [21.215, 22.854, 43.055], radius: 3.0}
      - {center: [20.014, 19.04, 43.131], radius: 3.0}
      - {center: [18.812, 15.225, 43.207], radius: 3.0}
      - {center: [17.611, 11.411, 43.282], radius: 3.0}
      - {center: [16.409, 7.596, 43.358], radius: 3.0}
      - {center: [15.208, 3.782, 43.434], radius: 3.0}
      - {center: [25.555, 33.989, 38.908], radius: 3.0}
      - {center: [24.353, 30.174, 38.984], radius: 3.0}
      - {center: [23.152, 26.36, 39.06], radius: 3.0}
      - {center: [21.95, 22.545, 39.135], radius: 3.0}
      - {center: [20.749, 18.731, 39.211], radius: 3.0}
      - {center: [19.547, 14.916, 39.287], radius: 3.0}
      - {center: [18.346, 11.102, 39.362], radius: 3.0}
      - {center: [17.144, 7.287, 39.438], radius: 3.0}
      - {center: [15.943, 3.472, 39.514], radius: 3.0}
      - {center: [26.29, 33.679, 34.989], radius: 3.0}
      - {center: [25.088, 29.865, 35.064], radius: 3.0}
      - {center: [23.887, 26.05, 35.14], radius: 3.0}
      - {center: [22.685, 22.236, 35.216], radius: 3.0}
      - {center: [21.484, 18.421, 35.291], radius: 3.0}
      - {center: [20.282, 14.607, 35.367], radius: 3.0}
      - {center: [19.081, 10.792, 35.443], radius: 3.0}
      - {center: [17.879, 6.978, 35.518], radius: 3.0}
      - {center: [16.678, 3.163, 35.594], radius: 3.0}
      - {center: [27.025, 33.37, 31.069], radius: 3.0}
      - {center: [25.823, 29.556, 31.144], radius: 3.0}
      - {center: [24.622, 25.741, 31.22], radius: 3.0}
      - {center: [23.42, 21.927, 31.296], radius: 3.0}
      - {center: [22.219, 18.112, 31.372], radius: 3.0}
      - {center: [21.017, 14.298, 31.447], radius: 3.0}
      - {center: [19.815, 10.483, 31.523], radius: 3.0}
      - {center: [18.614, 6.669, 31.599], radius: 3.0}
      - {center: [17.412, 2.854, 31.674], radius: 3.0}
      - {center: [27.759, 33.061, 27.149], radius: 3.0}
      - {center: [26.558, 29.246, 27.225], radius: 3.0}
      - {center: [25.356, 25.432, 27.3], radius: 3.0}
      - {center: [24.155, 21.617, 27.376], radius: 3.0}
      - {center: [21.752, 13.988, 27.528], radius: 3.0}
      - {center: [20.55, 10.174, 27.603], radius: 3.0}
      - {center: [19.349, 6.359, 27.679], radius: 3.0}
      - {center: [18.147, 2.545, 27.755], radius: 3.0}
      - {center: [28.494, 32.752, 23.229], radius: 3.0}
      - {center: [27.293, 28.937, 23.305], radius: 3.0}
      - {center: [26.091, 25.123, 23.381], radius: 3.0}
      - {center: [21.285, 9.865, 23.684], radius: 3.0}
      - {center: [20.084, 6.05, 23.759], radius: 3.0}
      - {center: [18.882, 2.235, 23.835], radius: 3.0}
      - {center: [29.229, 32.442, 19.31], radius: 3.0}
      - {center: [28.028, 28.628, 19.385], radius: 3.0}
      - {center: [26.826, 24.813, 19.461], radius: 3.0}
      - {center: [22.02, 9.555, 19.764], radius: 3.0}
      - {center: [20.819, 5.741, 19.84], radius: 3.0}
      - {center: [19.617, 1.926, 19.915], radius: 3.0}
      - {center: [29.964, 32.133, 15.39], radius: 3.0}
      - {center: [28.763, 28.319, 15.466], radius: 3.0}
      - {center: [27.561, 24.504, 15.541], radius: 3.0}
      - {center: [26.36, 20.69, 15.617], radius: 3.0}
      - {center: [25.158, 16.875, 15.693], radius: 3.0}
      - {center: [23.957, 13.061, 15.768], radius: 3.0}
      - {center: [22.755, 9.246, 15.844], radius: 3.0}
      - {center: [21.553, 5.431, 15.92], radius: 3.0}
      - {center: [20.352, 1.617, 15.995], radius: 3.0}
      - {center: [30.699, 31.824, 11.47], radius: 3.0}
      - {center: [29.497, 28.009, 11.546], radius: 3.0}
      - {center: [28.296, 24.195, 11.622], radius: 3.0}
      - {center: [27.094, 20.38, 11.697], radius: 3.0}
      - {center: [25.893, 16.566, 11.773], radius: 3.0}
      - {center: [24.691, 12.751, 11.849], radius: 3.0}
      - {center: [23.49, 8.937, 11.924], radius: 3.0}
      - {center: [22.288, 5.122, 12.0], radius: 3.0}
      - {center: [21.087, 1.308, 12.076], radius: 3.0}
    oracle: {waypoints: [[37.766, 13.199, 30.592], [23.25, 17.75, 23.25], [5.097, 23.352, 23.666]], planned_length: 35.894, driven_length: 35.3294, optimal_time: 11.7765, step_limit: 71, oracle_steps: 39, min_clearance: 2.6778, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5196, average_visibility: 6.8324, dispersion: 1.3609, characteristic_dimension: 9.2499, tortuosity: 1.0284, trap_depth: 0.0, score: 0.2447}
  - name: wall_hole-medium-042
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 63
    start: {position: [7.787, 34.506, 31.172], heading: -0.851, pitch: 0.0}
    target: {center: [36.165, 22.779, 28.997], radius: 2.0}
    obstacles:
      - {center: [12.28, 8.216, 31.618], radius: 3.0}
      - {center: [13.6, 10.921, 34.253], radius: 3.0}
      - {center: [14.919, 13.626, 36.888], radius: 3.0}
      - {center: [16.239, 16.33, 39.523], radius: 3.0}
      - {center: [17.559, 19.035, 42.158], radius: 3.0}
      - {center: [18.878, 21.739, 44.793], radius: 3.0}
      - {center: [20.198, 24.444, 47.428], radius: 3.0}
      - {center: [13.093, 10.739, 28.622], radius: 3.0}
      - {center: [14.413, 13.443, 31.257], radius: 3.0}
      - {center: [15.732, 16.148, 33.892], radius: 3.0}
      - {center: [17.052, 18.853, 36.527], radius: 3.0}
      - {center: [18.371, 21.557, 39.162], radius: 3.0}
      - {center: [19.691, 24.262, 41.797], radius: 3.0}
      - {center: [21.011, 26.967, 44.432], radius: 3.0}
      - {center: [22.33, 29.671, 47.067], radius: 3.0}
      - {center: [23.65, 32.376, 49.703], radius: 3.0}
      - {center: [13.906, 13.261, 25.626], radius: 3.0}
      - {center: [15.225, 15.966, 28.261], radius: 3.0}
      - {center: [16.545, 18.671, 30.896], radius: 3.0}
      - {center: [17.865, 21.375, 33.531], radius: 3.0}
      - {center: [19.184, 24.08, 36.166], radius: 3.0}
      - {center: [20.504, 26.784, 38.801], radius: 3.0}
      - {center: [21.823, 29.489, 41.436], radius: 3.0}
      - {center: [23.143, 32.194, 44.071], radius: 3.0}
      - {center: [24.463, 34.898, 46.706], radius: 3.0}
      - {center: [14.719, 15.784, 22.63], radius: 3.0}
      - {center: [16.038, 18.488, 25.265], radius: 3.0}
      - {center: [17.358, 21.193, 27.9], radius: 3.0}
      - {center: [18.677, 23.898, 30.535], radius: 3.0}
      - {center: [19.997, 26.602, 33.17], radius: 3.0}
      - {center: [23.956, 34.716, 41.075], radius: 3.0}
      - {center: [25.276, 37.421, 43.71], radius: 3.0}
      - {center: [15.531, 18.306, 19.634], radius: 3.0}
      - {center: [16.851, 21.011, 22.269], radius: 3.0}
      - {center: [18.171, 23.715, 24.904], radius: 3.0}
      - {center: [19.49, 26.42, 27.539], radius: 3.0}
      - {center: [24.769, 37.239, 38.079], radius: 3.0}
      - {center: [26.088, 39.943, 40.714], radius: 3.0}
      - {center: [16.344, 20.829, 16.638], radius: 3.0}
      - {center: [17.664, 23.533, 19.273], radius: 3.0}
      - {center: [18.983, 26.238, 21.908], radius: 3.0}
      - {center: [20.303, 28.943, 24.543], radius: 3.0}
      - {center: [21.623, 31.647, 27.178], radius: 3.0}
      - {center: [25.582, 39.761, 35.083], radius: 3.0}
      - {center: [26.901, 42.466, 37.718], radius: 3.0}
      - {center: [17.157, 23.351, 13.641], radius: 3.0}
      - {center: [18.477, 26.056, 16.277], radius: 3.0}
      - {center: [19.796, 28.76, 18.912], radius: 3.0}
      - {center: [21.116, 31.465, 21.547], radius: 3.0}
      - {center: [22.436, 34.17, 24.182], radius: 3.0}
      - {center: [23.755, 36.874, 26.817], radius: 3.0}
      - {center: [25.075, 39.579, 29.452], radius: 3.0}
      - {center: [26.394, 42.283, 32.087], radius: 3.0}
      - {center: [27.714, 44.988, 34.722], radius: 3.0}
      - {center: [17.97, 25.874, 10.645], radius: 3.0}
      - {center: [19.289, 28.578, 13.28], radius: 3.0}
      - {center: [20.609, 31.283, 15.916], radius: 3.0}
      - {center: [21.929, 33.987, 18.551], radius: 3.0}
      - {center: [23.248, 36.692, 21.186], radius: 3.0}
      - {center: [24.568, 39.397, 23.821], radius: 3.0}
      - {center: [25.888, 42.101, 26.456], radius: 3.0}
      - {center: [27.207, 44.806, 29.091], radius: 3.0}
      - {center: [28.527, 47.511, 31.726], radius: 3.0}
      - {center: [18.783, 28.396, 7.649], radius: 3.0}
      - {center: [20.102, 31.101, 10.284], radius: 3.0}
      - {center: [21.422, 33.805, 12.919], radius: 3.0}
      - {center: [22.742, 36.51, 15.555], radius: 3.0}
      - {center: [24.061, 39.215, 18.19], radius: 3.0}
      - {center: [25.381, 41.919, 20.825], radius: 3.0}
      - {center: [26.7, 44.624, 23.46], radius: 3.0}
      - {center: [28.02, 47.328, 26.095], radius: 3.0}
    oracle: {waypoints: [[7.787, 34.506, 31.172], [22.75, 34.25, 32.25], [36.165, 22.779, 28.997]], planned_length: 32.9519, driven_length: 31.3054, optimal_time: 10.4351, step_limit: 63, oracle_steps: 35, min_clearance: 2.5419, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5445, average_visibility: 6.8087, dispersion: 1.213, characteristic_dimension: 7.24, tortuosity: 1.0705, trap_depth: 0.0, score: 0.2782}
  - name: wall_hole-medium-043
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 65
    start: {position: [38.949, 27.343, 32.579], heading: 2.345, pitch: 0.0}
    target: {center: [10.536, 40.362, 42.293], radius: 2.0}
    obstacles:
      - {center: [24.378, 44.572, 17.467], radius: 3.0}
      - {center: [25.96, 45.346, 21.058], radius: 3.0}
      - {center: [27.543, 46.12, 24.649], radius: 3.0}
      - {center: [29.125, 46.893, 28.241], radius: 3.0}
      - {center: [30.707, 47.667, 31.832], radius: 3.0}
      - {center: [32.289, 48.44, 35.423], radius: 3.0}
      - {center: [33.872, 49.214, 39.015], radius: 3.0}
      - {center: [35.454, 49.988, 42.606], radius: 3.0}
      - {center: [23.179, 40.985, 18.768], radius: 3.0}
      - {center: [24.761, 41.758, 22.359], radius: 3.0}
      - {center: [26.344, 42.532, 25.95], radius: 3.0}
      - {center: [27.926, 43.306, 29.542], radius: 3.0}
      - {center: [29.508, 44.079, 33.133], radius: 3.0}
      - {center: [31.09, 44.853, 36.724], radius: 3.0}
      - {center: [32.673, 45.627, 40.316], radius: 3.0}
      - {center: [34.255, 46.4, 43.907], radius: 3.0}
      - {center: [35.837, 47.174, 47.499], radius: 3.0}
      - {center: [21.98, 37.397, 20.069], radius: 3.0}
      - {center: [23.562, 38.171, 23.66], radius: 3.0}
      - {center: [25.145, 38.945, 27.251], radius: 3.0}
      - {center: [31.474, 42.039, 41.617], radius: 3.0}
      - {center: [33.056, 42.813, 45.208], radius: 3.0}
      - {center: [34.638, 43.586, 48.8], radius: 3.0}
      - {center: [20.781, 33.81, 21.37], radius: 3.0}
      - {center: [22.363, 34.583, 24.961], radius: 3.0}
      - {center: [23.946, 35.357, 28.552], radius: 3.0}
      - {center: [30.275, 38.452, 42.918], radius: 3.0}
      - {center: [31.857, 39.225, 46.509], radius: 3.0}
      - {center: [19.582, 30.222, 22.671], radius: 3.0}
      - {center: [21.165, 30.996, 26.262], radius: 3.0}
      - {center: [22.747, 31.77, 29.853], radius: 3.0}
      - {center: [24.329, 32.543, 33.445], radius: 3.0}
      - {center: [27.494, 34.091, 40.628], radius: 3.0}
      - {center: [29.076, 34.864, 44.219], radius: 3.0}
      - {center: [30.658, 35.638, 47.81], radius: 3.0}
      - {center: [18.383, 26.635, 23.972], radius: 3.0}
      - {center: [19.966, 27.409, 27.563], radius: 3.0}
      - {center: [21.548, 28.182, 31.154], radius: 3.0}
      - {center: [23.13, 28.956, 34.746], radius: 3.0}
      - {center: [24.712, 29.729, 38.337], radius: 3.0}
      - {center: [26.295, 30.503, 41.929], radius: 3.0}
      - {center: [27.877, 31.277, 45.52], radius: 3.0}
      - {center: [29.459, 32.05, 49.111], radius: 3.0}
      - {center: [17.184, 23.047, 25.273], radius: 3.0}
      - {center: [18.767, 23.821, 28.864], radius: 3.0}
      - {center: [20.349, 24.595, 32.455], radius: 3.0}
      - {center: [21.931, 25.368, 36.047], radius: 3.0}
      - {center: [23.513, 26.142, 39.638], radius: 3.0}
      - {center: [25.096, 26.916, 43.23], radius: 3.0}
      - {center: [26.678, 27.689, 46.821], radius: 3.0}
      - {center: [15.985, 19.46, 26.574], radius: 3.0}
      - {center: [17.568, 20.234, 30.165], radius: 3.0}
      - {center: [19.15, 21.007, 33.756], radius: 3.0}
      - {center: [20.732, 21.781, 37.348], radius: 3.0}
      - {center: [22.314, 22.555, 40.939], radius: 3.0}
      - {center: [23.897, 23.328, 44.531], radius: 3.0}
      - {center: [25.479, 24.102, 48.122], radius: 3.0}
      - {center: [14.786, 15.873, 27.875], radius: 3.0}
      - {center: [16.369, 16.646, 31.466], radius: 3.0}
      - {center: [17.951, 17.42, 35.057], radius: 3.0}
      - {center: [19.533, 18.193, 38.649], radius: 3.0}
      - {center: [21.116, 18.967, 42.24], radius: 3.0}
      - {center: [22.698, 19.741, 45.832], radius: 3.0}
      - {center: [24.28, 20.514, 49.423], radius: 3.0}
    oracle: {waypoints: [[38.949, 27.343, 32.579], [26.75, 37.25, 35.75], [10.536, 40.362, 42.293]], planned_length: 33.791, driven_length: 32.4032, optimal_time: 10.8011, step_limit: 65, oracle_steps: 34, min_clearance: 2.4676, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5697, average_visibility: 6.8172, dispersion: 1.3528, characteristic_dimension: 8.8961, tortuosity: 1.0325, trap_depth: 0.0, score: 0.2494}
  - name: wall_hole-medium-044
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 66
    start: {position: [21.981, 36.303, 19.558], heading: -0.943, pitch: 0.0}
    target: {center: [41.899, 12.344, 22.929], radius: 2.0}
    obstacles:
      - {center: [18.509, 16.836, 37.875], radius: 3.0}
      - {center: [21.595, 19.371, 37.66], radius: 3.0}
      - {center: [24.681, 21.907, 37.446], radius: 3.0}
      - {center: [27.768, 24.443, 37.232], radius: 3.0}
      - {center: [30.854, 26.978, 37.018], radius: 3.0}
      - {center: [33.94, 29.514, 36.803], radius: 3.0}
      - {center: [37.026, 32.049, 36.589], radius: 3.0}
      - {center: [40.113, 34.585, 36.375], radius: 3.0}
      - {center: [43.199, 37.121, 36.161], radius: 3.0}
      - {center: [18.618, 16.368, 33.903], radius: 3.0}
      - {center: [21.704, 18.903, 33.689], radius: 3.0}
      - {center: [24.79, 21.439, 33.475], radius: 3.0}
      - {center: [27.877, 23.974, 33.261], radius: 3.0}
      - {center: [30.963, 26.51, 33.047], radius: 3.0}
      - {center: [34.049, 29.046, 32.832], radius: 3.0}
      - {center: [37.135, 31.581, 32.618], radius: 3.0}
      - {center: [40.222, 34.117, 32.404], radius: 3.0}
      - {center: [43.308, 36.653, 32.19], radius: 3.0}
      - {center: [18.727, 15.9, 29.932], radius: 3.0}
      - {center: [21.813, 18.435, 29.718], radius: 3.0}
      - {center: [24.899, 20.971, 29.504], radius: 3.0}
      - {center: [27.986, 23.506, 29.29], radius: 3.0}
      - {center: [31.072, 26.042, 29.075], radius: 3.0}
      - {center: [40.33, 33.649, 28.433], radius: 3.0}
      - {center: [43.417, 36.184, 28.218], radius: 3.0}
      - {center: [18.836, 15.431, 25.961], radius: 3.0}
      - {center: [21.922, 17.967, 25.747], radius: 3.0}
      - {center: [25.008, 20.503, 25.533], radius: 3.0}
      - {center: [28.094, 23.038, 25.319], radius: 3.0}
      - {center: [31.181, 25.574, 25.104], radius: 3.0}
      - {center: [43.526, 35.716, 24.247], radius: 3.0}
      - {center: [18.945, 14.963, 21.99], radius: 3.0}
      - {center: [22.031, 17.499, 21.776], radius: 3.0}
      - {center: [25.117, 20.035, 21.562], radius: 3.0}
      - {center: [28.203, 22.57, 21.348], radius: 3.0}
      - {center: [31.29, 25.106, 21.133], radius: 3.0}
      - {center: [40.548, 32.713, 20.491], radius: 3.0}
      - {center: [43.635, 35.248, 20.276], radius: 3.0}
      - {center: [19.054, 14.495, 18.019], radius: 3.0}
      - {center: [22.14, 17.031, 17.805], radius: 3.0}
      - {center: [25.226, 19.566, 17.591], radius: 3.0}
      - {center: [28.312, 22.102, 17.377], radius: 3.0}
      - {center: [31.399, 24.638, 17.162], radius: 3.0}
      - {center: [34.485, 27.173, 16.948], radius: 3.0}
      - {center: [37.571, 29.709, 16.734], radius: 3.0}
      - {center: [40.657, 32.244, 16.52], radius: 3.0}
      - {center: [43.743, 34.78, 16.305], radius: 3.0}
      - {center: [19.162, 14.027, 14.048], radius: 3.0}
      - {center: [22.249, 16.563, 13.834], radius: 3.0}
      - {center: [25.335, 19.098, 13.62], radius: 3.0}
      - {center: [28.421, 21.634, 13.406], radius: 3.0}
      - {center: [31.507, 24.17, 13.191], radius: 3.0}
      - {center: [34.594, 26.705, 12.977], radius: 3.0}
      - {center: [37.68, 29.241, 12.763], radius: 3.0}
      - {center: [40.766, 31.776, 12.549], radius: 3.0}
      - {center: [43.852, 34.312, 12.334], radius: 3.0}
      - {center: [19.271, 13.559, 10.077], radius: 3.0}
      - {center: [22.358, 16.095, 9.863], radius: 3.0}
      - {center: [25.444, 18.63, 9.649], radius: 3.0}
      - {center: [28.53, 21.166, 9.435], radius: 3.0}
      - {center: [31.616, 23.701, 9.22], radius: 3.0}
      - {center: [34.703, 26.237, 9.006], radius: 3.0}
      - {center: [37.789, 28.773, 8.792], radius: 3.0}
      - {center: [40.875, 31.308, 8.578], radius: 3.0}
      - {center: [43.961, 33.844, 8.363], radius: 3.0}
      - {center: [19.38, 13.091, 6.106], radius: 3.0}
      - {center: [22.467, 15.627, 5.892], radius: 3.0}
      - {center: [25.553, 18.162, 5.678], radius: 3.0}
      - {center: [28.639, 20.698, 5.464], radius: 3.0}
      - {center: [31.725, 23.233, 5.249], radius: 3.0}
      - {center: [34.811, 25.769, 5.035], radius: 3.0}
      - {center: [37.898, 28.305, 4.821], radius: 3.0}
      - {center: [40.984, 30.84, 4.607], radius: 3.0}
      - {center: [44.07, 33.376, 4.392], radius: 3.0}
    oracle: {waypoints: [[21.981, 36.303, 19.558], [34.25, 29.75, 22.75], [41.75, 21.25, 22.75], [41.899, 12.344, 22.929]], planned_length: 34.5157, driven_length: 32.8399, optimal_time: 10.9466, step_limit: 66, oracle_steps: 36, min_clearance: 2.4284, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5345, average_visibility: 6.7522, dispersion: 1.1333, characteristic_dimension: 7.5786, tortuosity: 1.1014, trap_depth: 0.2621, score: 0.2837}
  - name: wall_hole-medium-045
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 69
    start: {position: [40.039, 36.501, 6.114], heading: -2.344, pitch: 0.0}
    target: {center: [26.624, 7.077, 17.592], radius: 2.0}
    obstacles:
      - {center: [40.058, 25.116, 33.266], radius: 3.0}
      - {center: [41.569, 23.192, 30.101], radius: 3.0}
      - {center: [43.08, 21.269, 26.936], radius: 3.0}
      - {center: [44.592, 19.345, 23.772], radius: 3.0}
      - {center: [46.103, 17.421, 20.607], radius: 3.0}
      - {center: [47.614, 15.498, 17.442], radius: 3.0}
      - {center: [49.126, 13.574, 14.277], radius: 3.0}
      - {center: [36.7, 25.847, 31.218], radius: 3.0}
      - {center: [38.212, 23.924, 28.053], radius: 3.0}
      - {center: [39.723, 22.0, 24.888], radius: 3.0}
      - {center: [41.234, 20.077, 21.724], radius: 3.0}
      - {center: [42.746, 18.153, 18.559], radius: 3.0}
      - {center: [44.257, 16.23, 15.394], radius: 3.0}
      - {center: [45.768, 14.306, 12.229], radius: 3.0}
      - {center: [47.28, 12.383, 9.065], radius: 3.0}
      - {center: [48.791, 10.459, 5.9], radius: 3.0}
      - {center: [33.343, 26.579, 29.17], radius: 3.0}
      - {center: [34.855, 24.656, 26.005], radius: 3.0}
      - {center: [39.389, 18.885, 16.511], radius: 3.0}
      - {center: [40.9, 16.961, 13.346], radius: 3.0}
      - {center: [42.411, 15.038, 10.181], radius: 3.0}
      - {center: [43.923, 13.114, 7.017], radius: 3.0}
      - {center: [45.434, 11.191, 3.852], radius: 3.0}
      - {center: [29.986, 27.311, 27.122], radius: 3.0}
      - {center: [31.497, 25.387, 23.957], radius: 3.0}
      - {center: [37.543, 17.693, 11.298], radius: 3.0}
      - {center: [39.054, 15.77, 8.133], radius: 3.0}
      - {center: [40.566, 13.846, 4.969], radius: 3.0}
      - {center: [42.077, 11.922, 1.804], radius: 3.0}
      - {center: [26.629, 28.043, 25.074], radius: 3.0}
      - {center: [28.14, 26.119, 21.909], radius: 3.0}
      - {center: [34.186, 18.425, 9.25], radius: 3.0}
      - {center: [35.697, 16.501, 6.085], radius: 3.0}
      - {center: [37.208, 14.578, 2.921], radius: 3.0}
      - {center: [23.272, 28.774, 23.026], radius: 3.0}
      - {center: [24.783, 26.851, 19.861], radius: 3.0}
      - {center: [26.294, 24.927, 16.697], radius: 3.0}
      - {center: [27.806, 23.004, 13.532], radius: 3.0}
      - {center: [29.317, 21.08, 10.367], radius: 3.0}
      - {center: [30.829, 19.157, 7.202], radius: 3.0}
      - {center: [32.34, 17.233, 4.038], radius: 3.0}
      - {center: [33.851, 15.309, 0.873], radius: 3.0}
      - {center: [19.915, 29.506, 20.978], radius: 3.0}
      - {center: [21.426, 27.582, 17.813], radius: 3.0}
      - {center: [22.937, 25.659, 14.649], radius: 3.0}
      - {center: [24.449, 23.735, 11.484], radius: 3.0}
      - {center: [25.96, 21.812, 8.319], radius: 3.0}
      - {center: [27.471, 19.888, 5.154], radius: 3.0}
      - {center: [28.983, 17.965, 1.99], radius: 3.0}
      - {center: [16.557, 30.238, 18.93], radius: 3.0}
      - {center: [18.069, 28.314, 15.766], radius: 3.0}
      - {center: [19.58, 26.391, 12.601], radius: 3.0}
      - {center: [21.092, 24.467, 9.436], radius: 3.0}
      - {center: [22.603, 22.544, 6.271], radius: 3.0}
      - {center: [24.114, 20.62, 3.106], radius: 3.0}
      - {center: [13.2, 30.969, 16.882], radius: 3.0}
      - {center: [14.712, 29.046, 13.718], radius: 3.0}
      - {center: [16.223, 27.122, 10.553], radius: 3.0}
      - {center: [17.734, 25.199, 7.388], radius: 3.0}
      - {center: [19.246, 23.275, 4.223], radius: 3.0}
      - {center: [20.757, 21.352, 1.058], radius: 3.0}
    oracle: {waypoints: [[40.039, 36.501, 6.114], [33.25, 21.25, 14.25], [29.75, 17.75, 17.75], [26.624, 7.077, 17.592]], planned_length: 35.7556, driven_length: 34.1353, optimal_time: 11.3784, step_limit: 69, oracle_steps: 40, min_clearance: 2.6778, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.7812, dispersion: 1.2966, characteristic_dimension: 7.2481, tortuosity: 1.042, trap_depth: 0.0, score: 0.2775}
  - name: wall_hole-medium-046
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 63
    start: {position: [14.746, 43.448, 12.709], heading: -0.433, pitch: 0.0}
    target: {center: [42.092, 27.818, 10.72], radius: 2.0}
    obstacles:
      - {center: [35.485, 47.551, 0.361], radius: 3.0}
      - {center: [36.772, 49.131, 5.638], radius: 3.0}
      - {center: [34.871, 46.014, 4.002], radius: 3.0}
      - {center: [32.971, 42.897, 2.367], radius: 3.0}
      - {center: [31.071, 39.781, 0.731], radius: 3.0}
      - {center: [36.158, 47.593, 9.28], radius: 3.0}
      - {center: [34.258, 44.477, 7.644], radius: 3.0}
      - {center: [32.357, 41.36, 6.008], radius: 3.0}
      - {center: [37.445, 49.173, 14.557], radius: 3.0}
      - {center: [35.545, 46.056, 12.921], radius: 3.0}
      - {center: [33.644, 42.94, 11.285], radius: 3.0}
      - {center: [31.744, 39.823, 9.65], radius: 3.0}
      - {center: [24.142, 27.357, 3.107], radius: 3.0}
      - {center: [22.242, 24.24, 1.471], radius: 3.0}
      - {center: [36.831, 47.636, 18.198], radius: 3.0}
      - {center: [34.931, 44.519, 16.563], radius: 3.0}
      - {center: [33.031, 41.403, 14.927], radius: 3.0}
      - {center: [31.13, 38.286, 13.291], radius: 3.0}
      - {center: [23.529, 25.82, 6.749], radius: 3.0}
      - {center: [21.628, 22.703, 5.113], radius: 3.0}
      - {center: [36.218, 46.099, 21.84], radius: 3.0}
      - {center: [34.317, 42.982, 20.204], radius: 3.0}
      - {center: [32.417, 39.866, 18.569], radius: 3.0}
      - {center: [30.517, 36.749, 16.933], radius: 3.0}
      - {center: [28.616, 33.632, 15.297], radius: 3.0}
      - {center: [26.716, 30.516, 13.661], radius: 3.0}
      - {center: [24.816, 27.399, 12.026], radius: 3.0}
      - {center: [22.915, 24.283, 10.39], radius: 3.0}
      - {center: [21.015, 21.166, 8.754], radius: 3.0}
      - {center: [35.604, 44.562, 25.481], radius: 3.0}
      - {center: [33.704, 41.445, 23.846], radius: 3.0}
      - {center: [31.803, 38.329, 22.21], radius: 3.0}
      - {center: [29.903, 35.212, 20.574], radius: 3.0}
      - {center: [28.003, 32.095, 18.939], radius: 3.0}
      - {center: [26.102, 28.979, 17.303], radius: 3.0}
      - {center: [24.202, 25.862, 15.667], radius: 3.0}
      - {center: [22.302, 22.746, 14.032], radius: 3.0}
      - {center: [20.401, 19.629, 12.396], radius: 3.0}
      - {center: [34.99, 43.025, 29.123], radius: 3.0}
      - {center: [33.09, 39.908, 27.487], radius: 3.0}
      - {center: [31.19, 36.792, 25.852], radius: 3.0}
      - {center: [29.289, 33.675, 24.216], radius: 3.0}
      - {center: [27.389, 30.558, 22.58], radius: 3.0}
      - {center: [25.489, 27.442, 20.945], radius: 3.0}
      - {center: [23.588, 24.325, 19.309], radius: 3.0}
      - {center: [21.688, 21.209, 17.673], radius: 3.0}
      - {center: [19.788, 18.092, 16.038], radius: 3.0}
      - {center: [34.377, 41.488, 32.765], radius: 3.0}
      - {center: [32.477, 38.371, 31.129], radius: 3.0}
      - {center: [30.576, 35.255, 29.493], radius: 3.0}
      - {center: [28.676, 32.138, 27.858], radius: 3.0}
      - {center: [26.775, 29.021, 26.222], radius: 3.0}
      - {center: [24.875, 25.905, 24.586], radius: 3.0}
      - {center: [22.975, 22.788, 22.95], radius: 3.0}
      - {center: [21.074, 19.672, 21.315], radius: 3.0}
      - {center: [19.174, 16.555, 19.679], radius: 3.0}
    oracle: {waypoints: [[14.746, 43.448, 12.709], [28.75, 34.25, 9.75], [42.092, 27.818, 10.72]], planned_length: 31.857, driven_length: 31.0886, optimal_time: 10.3629, step_limit: 63, oracle_steps: 32, min_clearance: 2.7672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5344, average_visibility: 6.7732, dispersion: 1.1835, characteristic_dimension: 9.369, tortuosity: 1.0094, trap_depth: 0.0, score: 0.2371}
  - name: wall_hole-medium-047
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 74
    start: {position: [10.189, 7.398, 38.841], heading: 1.616, pitch: 0.0}
    target: {center: [21.101, 41.422, 34.771], radius: 2.0}
    obstacles:
      - {center: [4.87, 28.104, 48.092], radius: 3.0}
      - {center: [2.096, 28.656, 45.263], radius: 3.0}
      - {center: [10.258, 26.381, 48.129], radius: 3.0}
      - {center: [7.484, 26.932, 45.3], radius: 3.0}
      - {center: [4.71, 27.484, 42.471], radius: 3.0}
      - {center: [1.936, 28.035, 39.642], radius: 3.0}
      - {center: [15.646, 24.657, 48.166], radius: 3.0}
      - {center: [12.872, 25.209, 45.337], radius: 3.0}
      - {center: [10.098, 25.76, 42.508], radius: 3.0}
      - {center: [7.324, 26.311, 39.679], radius: 3.0}
      - {center: [4.55, 26.863, 36.851], radius: 3.0}
      - {center: [1.776, 27.414, 34.022], radius: 3.0}
      - {center: [21.034, 22.934, 48.203], radius: 3.0}
      - {center: [18.26, 23.485, 45.374], radius: 3.0}
      - {center: [15.486, 24.036, 42.545], radius: 3.0}
      - {center: [12.712, 24.588, 39.716], radius: 3.0}
      - {center: [9.938, 25.139, 36.888], radius: 3.0}
      - {center: [7.164, 25.69, 34.059], radius: 3.0}
      - {center: [4.39, 26.242, 31.23], radius: 3.0}
      - {center: [1.616, 26.793, 28.402], radius: 3.0}
      - {center: [26.421, 21.21, 48.24], radius: 3.0}
      - {center: [23.648, 21.762, 45.411], radius: 3.0}
      - {center: [20.874, 22.313, 42.582], radius: 3.0}
      - {center: [18.1, 22.864, 39.753], radius: 3.0}
      - {center: [15.326, 23.416, 36.925], radius: 3.0}
      - {center: [12.552, 23.967, 34.096], radius: 3.0}
      - {center: [9.778, 24.518, 31.267], radius: 3.0}
      - {center: [7.004, 25.069, 28.439], radius: 3.0}
      - {center: [4.23, 25.621, 25.61], radius: 3.0}
      - {center: [29.035, 20.038, 45.448], radius: 3.0}
      - {center: [26.261, 20.589, 42.619], radius: 3.0}
      - {center: [23.488, 21.141, 39.79], radius: 3.0}
      - {center: [15.166, 22.795, 31.304], radius: 3.0}
      - {center: [12.392, 23.346, 28.476], radius: 3.0}
      - {center: [9.618, 23.897, 25.647], radius: 3.0}
      - {center: [6.844, 24.449, 22.818], radius: 3.0}
      - {center: [31.649, 18.866, 42.656], radius: 3.0}
      - {center: [28.875, 19.417, 39.827], radius: 3.0}
      - {center: [26.101, 19.969, 36.999], radius: 3.0}
      - {center: [15.006, 22.174, 25.684], radius: 3.0}
      - {center: [12.232, 22.725, 22.855], radius: 3.0}
      - {center: [9.458, 23.276, 20.027], radius: 3.0}
      - {center: [34.263, 17.694, 39.864], radius: 3.0}
      - {center: [31.489, 18.245, 37.036], radius: 3.0}
      - {center: [28.715, 18.796, 34.207], radius: 3.0}
      - {center: [20.394, 20.45, 25.721], radius: 3.0}
      - {center: [17.62, 21.001, 22.892], radius: 3.0}
      - {center: [14.846, 21.553, 20.064], radius: 3.0}
      - {center: [12.072, 22.104, 17.235], radius: 3.0}
      - {center: [36.877, 16.521, 37.073], radius: 3.0}
      - {center: [34.103, 17.073, 34.244], radius: 3.0}
      - {center: [31.329, 17.624, 31.415], radius: 3.0}
      - {center: [28.555, 18.175, 28.587], radius: 3.0}
      - {center: [25.781, 18.727, 25.758], radius: 3.0}
      - {center: [23.007, 19.278, 22.929], radius: 3.0}
      - {center: [20.234, 19.829, 20.101], radius: 3.0}
      - {center: [17.46, 20.381, 17.272], radius: 3.0}
      - {center: [14.686, 20.932, 14.443], radius: 3.0}
    oracle: {waypoints: [[10.189, 7.398, 38.841], [21.25, 21.75, 34.75], [21.101, 41.422, 34.771]], planned_length: 38.2484, driven_length: 36.9025, optimal_time: 12.3008, step_limit: 74, oracle_steps: 40, min_clearance: 2.6465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5431, average_visibility: 6.7651, dispersion: 1.2554, characteristic_dimension: 7.0959, tortuosity: 1.0636, trap_depth: 0.0, score: 0.2814}
  - name: wall_hole-medium-048
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 64
    start: {position: [36.117, 5.678, 43.825], heading: 2.693, pitch: 0.0}
    target: {center: [9.879, 20.84, 33.957], radius: 2.0}
    obstacles:
      - {center: [34.249, 32.191, 33.508], radius: 3.0}
      - {center: [32.284, 30.898, 36.744], radius: 3.0}
      - {center: [30.32, 29.605, 39.979], radius: 3.0}
      - {center: [28.356, 28.312, 43.215], radius: 3.0}
      - {center: [26.392, 27.019, 46.45], radius: 3.0}
      - {center: [24.427, 25.726, 49.686], radius: 3.0}
      - {center: [33.11, 28.919, 31.509], radius: 3.0}
      - {center: [31.146, 27.626, 34.744], radius: 3.0}
      - {center: [29.181, 26.333, 37.98], radius: 3.0}
      - {center: [27.217, 25.04, 41.216], radius: 3.0}
      - {center: [25.253, 23.747, 44.451], radius: 3.0}
      - {center: [23.288, 22.454, 47.687], radius: 3.0}
      - {center: [31.971, 25.647, 29.51], radius: 3.0}
      - {center: [30.007, 24.354, 32.745], radius: 3.0}
      - {center: [28.042, 23.061, 35.981], radius: 3.0}
      - {center: [26.078, 21.768, 39.216], radius: 3.0}
      - {center: [24.114, 20.475, 42.452], radius: 3.0}
      - {center: [22.149, 19.181, 45.688], radius: 3.0}
      - {center: [20.185, 17.888, 48.923], radius: 3.0}
      - {center: [30.832, 22.375, 27.51], radius: 3.0}
      - {center: [28.868, 21.082, 30.746], radius: 3.0}
      - {center: [26.903, 19.789, 33.982], radius: 3.0}
      - {center: [24.939, 18.496, 37.217], radius: 3.0}
      - {center: [22.975, 17.203, 40.453], radius: 3.0}
      - {center: [21.01, 15.909, 43.689], radius: 3.0}
      - {center: [19.046, 14.616, 46.924], radius: 3.0}
      - {center: [29.693, 19.103, 25.511], radius: 3.0}
      - {center: [27.729, 17.81, 28.747], radius: 3.0}
      - {center: [25.764, 16.517, 31.983], radius: 3.0}
      - {center: [23.8, 15.224, 35.218], radius: 3.0}
      - {center: [19.872, 12.637, 41.689], radius: 3.0}
      - {center: [17.907, 11.344, 44.925], radius: 3.0}
      - {center: [15.943, 10.051, 48.161], radius: 3.0}
      - {center: [28.554, 15.831, 23.512], radius: 3.0}
      - {center: [26.59, 14.538, 26.748], radius: 3.0}
      - {center: [24.626, 13.245, 29.983], radius: 3.0}
      - {center: [16.768, 8.072, 42.926], radius: 3.0}
      - {center: [14.804, 6.779, 46.161], radius: 3.0}
      - {center: [12.84, 5.486, 49.397], radius: 3.0}
      - {center: [27.415, 12.559, 21.513], radius: 3.0}
      - {center: [25.451, 11.266, 24.749], radius: 3.0}
      - {center: [23.487, 9.973, 27.984], radius: 3.0}
      - {center: [15.629, 4.8, 40.927], radius: 3.0}
      - {center: [13.665, 3.507, 44.162], radius: 3.0}
      - {center: [11.701, 2.214, 47.398], radius: 3.0}
      - {center: [26.276, 9.287, 19.514], radius: 3.0}
      - {center: [24.312, 7.994, 22.749], radius: 3.0}
      - {center: [22.348, 6.701, 25.985], radius: 3.0}
      - {center: [20.383, 5.408, 29.221], radius: 3.0}
      - {center: [18.419, 4.114, 32.456], radius: 3.0}
      - {center: [16.455, 2.821, 35.692], radius: 3.0}
      - {center: [14.49, 1.528, 38.928], radius: 3.0}
      - {center: [12.526, 0.235, 42.163], radius: 3.0}
      - {center: [25.137, 6.015, 17.515], radius: 3.0}
      - {center: [23.173, 4.722, 20.75], radius: 3.0}
      - {center: [21.209, 3.429, 23.986], radius: 3.0}
      - {center: [19.244, 2.136, 27.222], radius: 3.0}
      - {center: [17.28, 0.842, 30.457], radius: 3.0}
    oracle: {waypoints: [[36.117, 5.678, 43.825], [20.25, 10.75, 36.25], [9.879, 20.84, 33.957]], planned_length: 32.9494, driven_length: 31.7399, optimal_time: 10.58, step_limit: 64, oracle_steps: 35, min_clearance: 2.5314, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5973, average_visibility: 6.7869, dispersion: 1.6792, characteristic_dimension: 9.0, tortuosity: 1.0339, trap_depth: 0.0, score: 0.2547}
  - name: wall_hole-medium-049
    dim: 3
    family: wall_hole
    tier: medium
    step_limit: 71
    start: {position: [6.605, 40.602, 27.566], heading: -0.197, pitch: 0.0}
    target: {center: [39.066, 32.107, 20.044], radius: 2.0}
    obstacles:
      - {center: [15.163, 30.764, 3.221], radius: 3.0}
      - {center: [15.479, 28.866, 6.727], radius: 3.0}
      - {center: [15.795, 26.968, 10.234], radius: 3.0}
      - {center: [16.111, 25.07, 13.741], radius: 3.0}
      - {center: [16.426, 23.172, 17.248], radius: 3.0}
      - {center: [16.742, 21.274, 20.755], radius: 3.0}
      - {center: [17.058, 19.376, 24.262], radius: 3.0}
      - {center: [17.374, 17.478, 27.769], radius: 3.0}
      - {center: [17.69, 15.58, 31.276], radius: 3.0}
      - {center: [16.444, 34.143, 4.934], radius: 3.0}
      - {center: [16.76, 32.245, 8.441], radius: 3.0}
      - {center: [17.076, 30.347, 11.948], radius: 3.0}
      - {center: [17.392, 28.449, 15.455], radius: 3.0}
      - {center: [17.708, 26.552, 18.962], radius: 3.0}
      - {center: [18.024, 24.654, 22.469], radius: 3.0}
      - {center: [18.34, 22.756, 25.975], radius: 3.0}
      - {center: [18.656, 20.858, 29.482], radius: 3.0}
      - {center: [18.972, 18.96, 32.989], radius: 3.0}
      - {center: [17.726, 37.523, 6.648], radius: 3.0}
      - {center: [18.042, 35.625, 10.155], radius: 3.0}
      - {center: [18.358, 33.727, 13.661], radius: 3.0}
      - {center: [18.674, 31.829, 17.168], radius: 3.0}
      - {center: [18.99, 29.931, 20.675], radius: 3.0}
      - {center: [19.305, 28.033, 24.182], radius: 3.0}
      - {center: [19.621, 26.135, 27.689], radius: 3.0}
      - {center: [19.937, 24.237, 31.196], radius: 3.0}
      - {center: [20.253, 22.339, 34.703], radius: 3.0}
      - {center: [19.008, 40.902, 8.361], radius: 3.0}
      - {center: [19.323, 39.004, 11.868], radius: 3.0}
      - {center: [19.639, 37.106, 15.375], radius: 3.0}
      - {center: [19.955, 35.209, 18.882], radius: 3.0}
      - {center: [20.271, 33.311, 22.389], radius: 3.0}
      - {center: [20.587, 31.413, 25.896], radius: 3.0}
      - {center: [20.903, 29.515, 29.403], radius: 3.0}
      - {center: [21.219, 27.617, 32.909], radius: 3.0}
      - {center: [21.535, 25.719, 36.416], radius: 3.0}
      - {center: [20.289, 44.282, 10.075], radius: 3.0}
      - {center: [21.553, 36.69, 24.102], radius: 3.0}
      - {center: [21.869, 34.792, 27.609], radius: 3.0}
      - {center: [22.184, 32.894, 31.116], radius: 3.0}
      - {center: [22.5, 30.996, 34.623], radius: 3.0}
      - {center: [22.816, 29.099, 38.13], radius: 3.0}
      - {center: [21.571, 47.661, 11.788], radius: 3.0}
      - {center: [22.834, 40.07, 25.816], radius: 3.0}
      - {center: [23.15, 38.172, 29.323], radius: 3.0}
      - {center: [23.466, 36.274, 32.83], radius: 3.0}
      - {center: [23.782, 34.376, 36.337], radius: 3.0}
      - {center: [24.098, 32.478, 39.843], radius: 3.0}
      - {center: [23.168, 49.143, 17.009], radius: 3.0}
      - {center: [23.8, 45.347, 24.023], radius: 3.0}
      - {center: [24.116, 43.449, 27.529], radius: 3.0}
      - {center: [24.432, 41.551, 31.036], radius: 3.0}
      - {center: [24.748, 39.653, 34.543], radius: 3.0}
      - {center: [25.063, 37.756, 38.05], radius: 3.0}
      - {center: [25.379, 35.858, 41.557], radius: 3.0}
      - {center: [25.081, 48.727, 25.736], radius: 3.0}
      - {center: [25.397, 46.829, 29.243], radius: 3.0}
      - {center: [25.713, 44.931, 32.75], radius: 3.0}
      - {center: [26.029, 43.033, 36.257], radius: 3.0}
      - {center: [26.345, 41.135, 39.764], radius: 3.0}
      - {center: [26.661, 39.237, 43.271], radius: 3.0}
      - {center: [26.995, 48.31, 34.463], radius: 3.0}
      - {center: [27.311, 46.413, 37.97], radius: 3.0}
      - {center: [27.627, 44.515, 41.477], radius: 3.0}
      - {center: [27.942, 42.617, 44.984], radius: 3.0}
    oracle: {waypoints: [[6.605, 40.602, 27.566], [20.75, 40.75, 20.25], [22.75, 40.75, 20.25], [39.066, 32.107, 20.044]], planned_length: 36.3907, driven_length: 35.3886, optimal_time: 11.7962, step_limit: 71, oracle_steps: 40, min_clearance: 2.6343, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5484, average_visibility: 6.7497, dispersion: 1.2381, characteristic_dimension: 7.6448, tortuosity: 1.0583, trap_depth: 0.2018, score: 0.2769}
