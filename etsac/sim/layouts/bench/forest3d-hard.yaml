layouts:
  - name: forest3d-hard-000
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 64
    start: {position: [15.245, 29.429, 32.793], heading: -0.428, pitch: 0.0}
    target: {center: [43.878, 20.703, 42.283], radius: 2.0}
    obstacles:
      - {center: [34.238, 26.95, 41.739], radius: 2.033}
      - {center: [39.984, 23.861, 39.617], radius: 1.687}
      - {center: [27.508, 30.329, 25.552], radius: 1.734}
      - {center: [43.744, 24.76, 31.845], radius: 2.363}
      - {center: [15.31, 23.9, 41.756], radius: 1.857}
      - {center: [24.766, 13.612, 34.373], radius: 2.531}
      - {center: [25.338, 30.415, 46.733], radius: 1.818}
      - {center: [33.252, 26.058, 33.555], radius: 1.956}
      - {center: [24.598, 22.394, 43.093], radius: 2.698}
      - {center: [39.668, 32.787, 43.979], radius: 1.957}
      - {center: [19.004, 10.902, 28.908], radius: 2.353}
      - {center: [38.095, 34.091, 33.186], radius: 1.521}
      - {center: [27.173, 41.404, 42.136], radius: 2.413}
      - {center: [38.741, 29.108, 28.653], radius: 1.597}
      - {center: [21.615, 26.729, 29.532], radius: 2.724}
      - {center: [28.016, 38.311, 29.906], radius: 2.6}
      - {center: [29.972, 17.9, 39.15], radius: 1.904}
      - {center: [33.219, 9.177, 41.914], radius: 1.939}
      - {center: [33.309, 26.833, 21.507], radius: 1.966}
      - {center: [30.528, 35.311, 37.258], radius: 2.691}
      - {center: [16.139, 16.373, 40.746], radius: 2.026}
      - {center: [31.851, 13.811, 49.806], radius: 1.519}
      - {center: [21.296, 30.016, 38.969], radius: 2.897}
      - {center: [24.611, 23.041, 22.783], radius: 1.765}
      - {center: [41.375, 13.27, 34.394], radius: 1.936}
      - {center: [45.825, 34.164, 38.775], radius: 2.6}
      - {center: [18.161, 22.018, 49.665], radius: 2.617}
      - {center: [36.992, 18.574, 45.558], radius: 1.508}
      - {center: [43.124, 26.2, 23.493], radius: 2.605}
      - {center: [38.544, 17.432, 27.144], radius: 1.617}
      - {center: [31.487, 23.359, 47.45], radius: 1.775}
      - {center: [20.01, 19.702, 33.676], radius: 1.956}
      - {center: [33.575, 35.439, 46.837], radius: 2.113}
    oracle: {waypoints: [[15.245, 29.429, 32.793], [20.75, 24.25, 37.75], [27.25, 23.75, 38.25], [38.75, 20.25, 41.75], [40.75, 20.25, 41.75], [43.878, 20.703, 42.283]], planned_length: 33.3023, driven_length: 31.9876, optimal_time: 10.6625, step_limit: 64, oracle_steps: 40, min_clearance: 1.976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5069, average_visibility: 6.7092, dispersion: 2.3704, characteristic_dimension: 7.3478, tortuosity: 1.0605, trap_depth: 0.0, score: 0.3028}
  - name: forest3d-hard-001
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 73
    start: {position: [5.089, 19.527, 23.549], heading: 1.031, pitch: 0.0}
    target: {center: [30.641, 43.054, 14.538], radius: 2.0}
    obstacles:
      - {center: [24.311, 35.667, 15.785], radius: 2.905}
      - {center: [14.083, 34.612, 22.925], radius: 1.727}
      - {center: [3.266, 32.323, 22.409], radius: 1.627}
      - {center: [36.733, 30.742, 15.71], radius: 2.347}
      - {center: [15.509, 27.142, 26.769], radius: 2.684}
      - {center: [20.976, 26.881, 13.355], radius: 2.013}
      - {center: [23.541, 32.014, 29.89], radius: 2.488}
      - {center: [9.784, 29.918, 18.49], radius: 2.903}
      - {center: [17.211, 37.639, 11.071], radius: 1.562}
      - {center: [22.341, 40.745, 28.648], radius: 2.016}
      - {center: [13.484, 38.125, 28.416], radius: 1.734}
      - {center: [9.683, 25.178, 5.475], radius: 1.848}
      - {center: [17.883, 41.077, 22.46], radius: 2.233}
      - {center: [19.699, 41.412, 5.957], radius: 1.85}
      - {center: [31.256, 32.375, 8.958], radius: 2.622}
      - {center: [26.666, 17.369, 14.146], radius: 2.134}
      - {center: [35.431, 25.046, 11.052], radius: 1.571}
      - {center: [31.373, 23.457, 18.437], radius: 2.045}
      - {center: [11.831, 49.198, 19.571], radius: 2.12}
      - {center: [11.199, 32.069, 33.214], radius: 2.696}
      - {center: [4.188, 39.443, 23.34], radius: 2.06}
      - {center: [13.746, 18.888, 22.561], radius: 2.7}
      - {center: [17.098, 31.556, 6.939], radius: 2.465}
      - {center: [15.588, 19.426, 12.816], radius: 2.423}
      - {center: [30.539, 40.669, 26.834], radius: 1.5}
      - {center: [33.1, 31.418, 24.549], radius: 2.265}
      - {center: [4.534, 22.983, 10.239], radius: 2.093}
      - {center: [18.966, 26.739, 37.884], radius: 1.768}
      - {center: [23.038, 22.986, 23.926], radius: 1.707}
      - {center: [22.583, 45.416, 12.706], radius: 2.909}
      - {center: [16.452, 16.185, 30.056], radius: 2.385}
      - {center: [14.328, 45.319, 13.466], radius: 1.866}
      - {center: [1.41, 31.598, 15.342], radius: 2.152}
      - {center: [26.931, 37.447, 0.77], radius: 1.884}
      - {center: [1.247, 35.903, 28.448], radius: 1.644}
    oracle: {waypoints: [[5.089, 19.527, 23.549], [17.25, 31.25, 21.25], [23.25, 37.25, 21.25], [24.75, 38.75, 20.25], [29.25, 43.25, 15.75], [30.641, 43.054, 14.538]], planned_length: 37.5272, driven_length: 36.2816, optimal_time: 12.0939, step_limit: 73, oracle_steps: 41, min_clearance: 2.5493, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.7607, dispersion: 2.1228, characteristic_dimension: 6.3793, tortuosity: 1.0458, trap_depth: 0.0, score: 0.3087}
  - name: forest3d-hard-002
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [5.844, 24.077, 33.883], heading: -0.497, pitch: 0.0}
    target: {center: [35.57, 9.013, 32.108], radius: 2.0}
    obstacles:
      - {center: [16.221, 19.765, 43.224], radius: 1.549}
      - {center: [21.979, 9.061, 45.032], radius: 2.412}
      - {center: [29.264, 3.886, 21.532], radius: 2.0}
      - {center: [13.094, 8.117, 40.111], radius: 2.412}
      - {center: [23.087, 18.817, 30.857], radius: 2.3}
      - {center: [25.938, 2.776, 29.21], radius: 2.127}
      - {center: [19.632, 28.139, 28.328], radius: 1.538}
      - {center: [26.117, 4.992, 37.265], radius: 2.345}
      - {center: [25.393, 11.646, 26.77], radius: 2.376}
      - {center: [31.437, 17.577, 20.932], radius: 2.098}
      - {center: [19.183, 20.435, 20.752], radius: 2.739}
      - {center: [19.262, 3.208, 19.416], radius: 2.506}
      - {center: [31.443, 26.519, 30.496], radius: 1.595}
      - {center: [29.853, 8.459, 45.952], radius: 2.224}
      - {center: [11.496, 23.425, 27.975], radius: 1.943}
      - {center: [8.398, 17.819, 42.671], radius: 2.434}
      - {center: [15.783, 14.321, 32.75], radius: 2.919}
      - {center: [26.827, 24.112, 45.619], radius: 2.595}
      - {center: [14.655, 12.497, 19.794], radius: 2.86}
      - {center: [25.699, 15.11, 40.027], radius: 2.013}
      - {center: [10.214, 7.982, 29.076], radius: 2.964}
      - {center: [35.212, 24.194, 24.631], radius: 2.037}
      - {center: [35.596, 17.93, 38.423], radius: 2.631}
      - {center: [6.361, 12.463, 23.326], radius: 1.522}
      - {center: [22.212, 0.934, 44.679], radius: 2.628}
      - {center: [18.296, 27.395, 45.525], radius: 1.89}
      - {center: [13.528, 29.43, 36.297], radius: 2.636}
      - {center: [4.753, 10.393, 43.64], radius: 1.695}
      - {center: [31.624, 11.383, 35.648], radius: 2.165}
      - {center: [18.915, 32.597, 22.876], radius: 2.203}
      - {center: [32.477, 10.755, 21.159], radius: 1.749}
      - {center: [21.718, 25.675, 35.94], radius: 2.079}
      - {center: [5.856, 13.543, 35.769], radius: 1.565}
      - {center: [8.525, 7.166, 21.171], radius: 1.571}
    oracle: {waypoints: [[5.844, 24.077, 33.883], [18.25, 19.25, 33.75], [20.75, 16.75, 34.75], [22.25, 15.25, 34.25], [30.25, 10.25, 31.25], [31.25, 9.75, 31.25], [32.75, 9.75, 31.25], [35.57, 9.013, 32.108]], planned_length: 34.7222, driven_length: 33.2765, optimal_time: 11.0922, step_limit: 67, oracle_steps: 39, min_clearance: 2.0606, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.7191, dispersion: 2.0571, characteristic_dimension: 6.6332, tortuosity: 1.0405, trap_depth: 0.0, score: 0.3039}
  - name: forest3d-hard-003
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 66
    start: {position: [10.951, 43.872, 27.788], heading: -0.271, pitch: 0.0}
    target: {center: [35.387, 26.739, 36.221], radius: 2.0}
    obstacles:
      - {center: [31.115, 43.717, 26.746], radius: 1.716}
      - {center: [13.515, 30.686, 29.375], radius: 2.543}
      - {center: [33.551, 35.522, 23.267], radius: 2.214}
      - {center: [31.747, 41.902, 45.253], radius: 2.959}
      - {center: [30.293, 42.997, 34.982], radius: 2.53}
      - {center: [25.321, 35.394, 27.592], radius: 2.348}
      - {center: [19.95, 49.943, 37.053], radius: 2.126}
      - {center: [27.411, 22.51, 28.151], radius: 1.585}
      - {center: [19.736, 24.999, 42.619], radius: 2.765}
      - {center: [17.289, 40.826, 25.214], radius: 2.752}
      - {center: [36.223, 46.011, 22.001], radius: 1.721}
      - {center: [26.875, 40.813, 21.724], radius: 1.565}
      - {center: [14.87, 24.317, 36.479], radius: 1.998}
      - {center: [19.388, 32.297, 35.285], radius: 2.12}
      - {center: [9.279, 36.287, 37.721], radius: 1.756}
      - {center: [20.009, 29.159, 18.416], radius: 2.714}
      - {center: [23.179, 36.501, 45.243], radius: 2.006}
      - {center: [24.85, 18.887, 35.895], radius: 2.222}
      - {center: [28.7, 31.339, 47.335], radius: 2.128}
      - {center: [19.892, 39.725, 18.126], radius: 1.604}
      - {center: [28.628, 27.1, 33.946], radius: 2.539}
      - {center: [21.942, 44.961, 44.544], radius: 2.795}
      - {center: [29.121, 27.492, 41.678], radius: 1.721}
      - {center: [25.564, 24.098, 19.324], radius: 1.826}
      - {center: [31.836, 27.054, 20.863], radius: 1.896}
      - {center: [13.241, 31.69, 20.773], radius: 1.555}
      - {center: [40.439, 38.592, 29.389], radius: 2.098}
      - {center: [12.346, 29.413, 42.692], radius: 2.178}
      - {center: [15.001, 36.656, 43.901], radius: 2.317}
      - {center: [25.13, 38.688, 38.35], radius: 1.886}
      - {center: [21.189, 47.559, 23.493], radius: 1.762}
      - {center: [35.417, 34.756, 41.359], radius: 2.133}
      - {center: [30.211, 34.798, 34.636], radius: 2.102}
    oracle: {waypoints: [[10.951, 43.872, 27.788], [17.25, 37.25, 31.25], [24.75, 31.75, 31.25], [31.25, 31.25, 31.25], [34.75, 27.75, 34.75], [35.387, 26.739, 36.221]], planned_length: 33.5502, driven_length: 32.753, optimal_time: 10.9177, step_limit: 66, oracle_steps: 41, min_clearance: 2.2333, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.7638, dispersion: 1.5882, characteristic_dimension: 6.732, tortuosity: 1.0818, trap_depth: 0.0, score: 0.2977}
  - name: forest3d-hard-004
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 70
    start: {position: [25.737, 10.025, 32.483], heading: 1.055, pitch: 0.0}
    target: {center: [42.764, 37.406, 23.616], radius: 2.0}
    obstacles:
      - {center: [44.177, 30.311, 28.169], radius: 1.504}
      - {center: [20.685, 24.301, 36.828], radius: 2.92}
      - {center: [26.038, 29.07, 26.07], radius: 2.341}
      - {center: [35.065, 34.646, 37.501], radius: 2.562}
      - {center: [29.232, 21.419, 10.229], radius: 2.3}
      - {center: [40.016, 23.715, 42.953], radius: 2.749}
      - {center: [47.12, 24.408, 24.276], radius: 2.208}
      - {center: [30.214, 39.401, 28.24], radius: 2.112}
      - {center: [33.364, 18.02, 23.631], radius: 2.992}
      - {center: [42.217, 6.014, 31.572], radius: 2.99}
      - {center: [47.517, 27.752, 14.261], radius: 1.506}
      - {center: [40.337, 21.281, 23.231], radius: 1.654}
      - {center: [35.596, 35.132, 22.583], radius: 1.953}
      - {center: [27.999, 9.932, 15.705], radius: 1.724}
      - {center: [43.806, 36.608, 39.774], radius: 2.08}
      - {center: [35.171, 24.134, 32.046], radius: 2.15}
      - {center: [31.182, 33.294, 15.398], radius: 2.486}
      - {center: [36.517, 21.51, 16.659], radius: 1.875}
      - {center: [35.834, 30.02, 9.618], radius: 2.601}
      - {center: [21.787, 16.097, 26.086], radius: 2.101}
      - {center: [31.085, 8.948, 23.201], radius: 2.901}
      - {center: [43.397, 22.174, 32.032], radius: 2.205}
      - {center: [40.646, 31.291, 17.186], radius: 2.471}
      - {center: [19.449, 32.641, 29.948], radius: 2.985}
      - {center: [27.549, 21.925, 42.179], radius: 2.327}
      - {center: [30.286, 25.588, 17.164], radius: 2.306}
      - {center: [26.018, 31.096, 36.693], radius: 1.871}
      - {center: [42.327, 14.673, 32.637], radius: 1.825}
      - {center: [46.635, 15.913, 25.794], radius: 1.743}
      - {center: [34.771, 16.255, 44.404], radius: 1.706}
      - {center: [34.55, 15.827, 32.741], radius: 1.593}
      - {center: [26.797, 16.921, 30.915], radius: 1.886}
      - {center: [22.694, 24.586, 20.921], radius: 1.562}
    oracle: {waypoints: [[25.737, 10.025, 32.483], [29.25, 13.75, 28.75], [31.25, 16.25, 28.75], [31.25, 18.75, 28.75], [33.25, 20.75, 28.75], [40.75, 28.25, 23.75], [42.764, 37.406, 23.616]], planned_length: 35.9684, driven_length: 34.8354, optimal_time: 11.6118, step_limit: 70, oracle_steps: 51, min_clearance: 1.7579, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.7574, dispersion: 1.9816, characteristic_dimension: 5.8466, tortuosity: 1.0756, trap_depth: 0.0, score: 0.3184}
  - name: forest3d-hard-005
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [33.059, 14.085, 24.126], heading: 2.295, pitch: 0.0}
    target: {center: [10.953, 36.883, 18.223], radius: 2.0}
    obstacles:
      - {center: [2.515, 24.22, 24.066], radius: 2.785}
      - {center: [27.348, 13.884, 19.548], radius: 1.954}
      - {center: [15.777, 33.879, 27.186], radius: 2.501}
      - {center: [35.806, 24.99, 16.998], radius: 1.609}
      - {center: [16.841, 11.074, 26.125], radius: 2.092}
      - {center: [30.746, 22.901, 9.115], radius: 2.798}
      - {center: [32.027, 21.506, 30.358], radius: 1.882}
      - {center: [19.294, 25.383, 4.259], radius: 1.842}
      - {center: [30.54, 28.461, 18.94], radius: 1.952}
      - {center: [25.205, 30.279, 34.82], radius: 2.541}
      - {center: [22.338, 25.124, 28.359], radius: 2.403}
      - {center: [8.928, 28.629, 18.93], radius: 2.394}
      - {center: [19.746, 19.479, 31.958], radius: 1.509}
      - {center: [19.677, 24.379, 18.153], radius: 2.931}
      - {center: [25.649, 40.423, 24.635], radius: 1.605}
      - {center: [36.412, 31.703, 23.771], radius: 2.453}
      - {center: [20.063, 11.608, 15.962], radius: 1.852}
      - {center: [25.01, 37.038, 13.55], radius: 2.213}
      - {center: [31.75, 39.624, 18.799], radius: 2.616}
      - {center: [12.849, 25.908, 26.605], radius: 2.657}
      - {center: [23.112, 31.48, 22.323], radius: 1.863}
      - {center: [17.212, 35.93, 7.985], radius: 2.037}
      - {center: [10.135, 12.651, 20.697], radius: 1.519}
      - {center: [12.594, 37.827, 32.471], radius: 1.651}
      - {center: [30.733, 21.793, 20.738], radius: 1.657}
      - {center: [13.002, 30.059, 2.289], radius: 2.571}
      - {center: [13.729, 34.699, 14.003], radius: 1.546}
      - {center: [11.085, 20.277, 12.515], radius: 2.012}
      - {center: [24.32, 22.598, 38.617], radius: 2.793}
      - {center: [22.488, 18.853, 11.714], radius: 2.17}
      - {center: [18.968, 38.821, 20.18], radius: 1.528}
      - {center: [17.568, 17.224, 18.994], radius: 1.514}
      - {center: [24.986, 11.641, 10.95], radius: 1.875}
    oracle: {waypoints: [[33.059, 14.085, 24.126], [20.75, 26.75, 23.25], [10.953, 36.883, 18.223]], planned_length: 32.6471, driven_length: 30.9716, optimal_time: 10.3239, step_limit: 62, oracle_steps: 32, min_clearance: 2.6449, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5873, average_visibility: 6.7501, dispersion: 2.202, characteristic_dimension: 5.9654, tortuosity: 1.0108, trap_depth: 0.0, score: 0.3091}
  - name: forest3d-hard-006
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [40.531, 26.279, 20.956], heading: 2.449, pitch: 0.0}
    target: {center: [12.182, 38.287, 29.551], radius: 2.0}
    obstacles:
      - {center: [20.389, 35.488, 33.406], radius: 2.115}
      - {center: [9.312, 32.588, 12.346], radius: 2.781}
      - {center: [12.675, 24.13, 23.954], radius: 1.771}
      - {center: [19.859, 24.543, 14.453], radius: 2.35}
      - {center: [19.518, 26.257, 33.02], radius: 2.361}
      - {center: [25.645, 45.397, 32.385], radius: 2.192}
      - {center: [25.668, 37.096, 41.957], radius: 2.881}
      - {center: [26.492, 16.258, 29.905], radius: 1.741}
      - {center: [29.009, 22.949, 20.229], radius: 1.59}
      - {center: [37.334, 37.841, 27.433], radius: 1.664}
      - {center: [19.05, 34.949, 23.588], radius: 2.372}
      - {center: [31.101, 37.965, 24.013], radius: 1.935}
      - {center: [22.606, 45.96, 18.715], radius: 2.038}
      - {center: [34.364, 29.647, 24.881], radius: 2.202}
      - {center: [25.9, 29.177, 20.779], radius: 1.733}
      - {center: [16.155, 43.237, 19.401], radius: 1.672}
      - {center: [38.322, 42.992, 20.703], radius: 2.355}
      - {center: [16.244, 34.286, 40.937], radius: 1.926}
      - {center: [28.251, 31.08, 34.951], radius: 2.479}
      - {center: [11.503, 33.031, 26.519], radius: 1.804}
      - {center: [28.469, 26.663, 8.902], radius: 2.581}
      - {center: [11.737, 24.468, 31.099], radius: 1.719}
      - {center: [32.617, 21.276, 31.914], radius: 2.923}
      - {center: [24.514, 37.561, 16.375], radius: 2.116}
      - {center: [31.043, 48.655, 18.617], radius: 2.284}
      - {center: [25.42, 21.948, 26.858], radius: 1.668}
      - {center: [32.652, 33.411, 15.346], radius: 2.898}
      - {center: [16.664, 36.356, 15.903], radius: 1.711}
      - {center: [36.122, 32.447, 32.629], radius: 2.459}
      - {center: [17.642, 45.861, 25.7], radius: 2.15}
      - {center: [32.222, 44.936, 25.616], radius: 1.981}
    oracle: {waypoints: [[40.531, 26.279, 20.956], [33.25, 27.25, 20.75], [31.75, 28.75, 20.75], [21.25, 37.75, 29.25], [12.182, 38.287, 29.551]], planned_length: 34.7912, driven_length: 34.173, optimal_time: 11.391, step_limit: 69, oracle_steps: 41, min_clearance: 2.1887, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5242, average_visibility: 6.8369, dispersion: 1.6312, characteristic_dimension: 6.112, tortuosity: 1.0884, trap_depth: 0.0, score: 0.3066}
  - name: forest3d-hard-007
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [24.275, 35.155, 36.095], heading: -1.726, pitch: 0.0}
    target: {center: [27.327, 5.492, 43.534], radius: 2.0}
    obstacles:
      - {center: [13.438, 9.474, 34.685], radius: 1.654}
      - {center: [19.669, 18.254, 27.635], radius: 2.465}
      - {center: [30.79, 17.305, 44.515], radius: 2.358}
      - {center: [39.08, 25.519, 43.382], radius: 2.674}
      - {center: [23.138, 28.793, 40.589], radius: 2.775}
      - {center: [31.145, 8.5, 33.013], radius: 2.493}
      - {center: [12.975, 26.157, 42.214], radius: 1.865}
      - {center: [38.858, 9.268, 41.822], radius: 2.342}
      - {center: [33.387, 24.964, 31.222], radius: 2.079}
      - {center: [11.568, 15.34, 28.163], radius: 2.385}
      - {center: [38.346, 18.408, 36.438], radius: 2.088}
      - {center: [35.611, 21.122, 24.616], radius: 1.857}
      - {center: [14.114, 8.25, 42.429], radius: 1.728}
      - {center: [25.143, 17.198, 35.881], radius: 2.64}
      - {center: [18.151, 13.738, 45.709], radius: 2.308}
      - {center: [21.968, 27.373, 32.206], radius: 1.896}
      - {center: [26.65, 25.963, 26.298], radius: 1.76}
      - {center: [22.842, 10.035, 40.555], radius: 2.361}
      - {center: [30.573, 30.549, 37.847], radius: 2.276}
      - {center: [38.907, 13.554, 30.208], radius: 2.436}
      - {center: [12.77, 20.361, 34.031], radius: 1.917}
      - {center: [14.682, 23.792, 49.045], radius: 1.637}
      - {center: [18.56, 20.861, 44.207], radius: 1.605}
      - {center: [23.818, 5.758, 33.785], radius: 2.065}
      - {center: [12.839, 27.77, 28.055], radius: 2.425}
      - {center: [28.792, 19.183, 26.286], radius: 2.21}
      - {center: [34.215, 32.353, 45.627], radius: 1.603}
    oracle: {waypoints: [[24.275, 35.155, 36.095], [25.25, 29.25, 35.75], [25.25, 27.75, 35.75], [27.25, 18.75, 40.75], [27.327, 5.492, 43.534]], planned_length: 31.5303, driven_length: 30.8793, optimal_time: 10.2931, step_limit: 62, oracle_steps: 35, min_clearance: 1.9158, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.7288, dispersion: 2.0781, characteristic_dimension: 6.1555, tortuosity: 1.0259, trap_depth: 0.0, score: 0.309}
  - name: forest3d-hard-008
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 71
    start: {position: [10.453, 9.527, 17.556], heading: -0.315, pitch: 0.0}
    target: {center: [44.484, 16.154, 18.618], radius: 2.0}
    obstacles:
      - {center: [28.494, 2.0, 13.051], radius: 1.623}
      - {center: [38.296, 9.849, 7.915], radius: 1.795}
      - {center: [27.831, 20.46, 22.686], radius: 2.567}
      - {center: [21.609, 16.016, 10.015], radius: 2.936}
      - {center: [23.972, 14.47, 30.899], radius: 1.78}
      - {center: [28.913, 10.674, 5.43], radius: 1.505}
      - {center: [39.046, 18.5, 17.174], radius: 1.903}
      - {center: [27.479, 22.749, 14.546], radius: 2.879}
      - {center: [22.86, 29.443, 12.898], radius: 1.632}
      - {center: [32.998, 13.705, 16.535], radius: 2.597}
      - {center: [40.279, 4.728, 20.216], radius: 2.2}
      - {center: [38.356, 20.038, 35.724], radius: 1.695}
      - {center: [15.288, 14.309, 19.71], radius: 2.857}
      - {center: [32.591, 8.515, 28.809], radius: 2.689}
      - {center: [17.193, 7.635, 27.597], radius: 1.719}
      - {center: [34.354, 21.994, 26.965], radius: 2.07}
      - {center: [16.83, 24.903, 9.223], radius: 2.518}
      - {center: [17.335, 18.517, 26.906], radius: 2.288}
      - {center: [41.441, 20.834, 5.706], radius: 2.048}
      - {center: [14.422, 24.588, 17.525], radius: 1.878}
      - {center: [25.477, 5.083, 23.666], radius: 2.586}
      - {center: [16.947, 4.801, 15.469], radius: 2.586}
      - {center: [39.544, 3.857, 28.691], radius: 1.637}
      - {center: [16.265, 15.516, 34.783], radius: 2.386}
      - {center: [15.876, 5.984, 4.824], radius: 1.643}
      - {center: [34.219, 27.236, 13.642], radius: 2.045}
      - {center: [25.469, 5.679, 8.873], radius: 1.691}
      - {center: [41.59, 12.906, 31.522], radius: 1.588}
      - {center: [30.187, 20.988, 33.574], radius: 1.955}
      - {center: [33.953, 4.737, 5.756], radius: 1.774}
      - {center: [32.771, 18.422, 6.683], radius: 2.805}
    oracle: {waypoints: [[10.453, 9.527, 17.556], [22.25, 8.75, 18.75], [33.75, 8.75, 18.75], [36.25, 10.25, 18.75], [44.484, 16.154, 18.618]], planned_length: 36.431, driven_length: 35.4247, optimal_time: 11.8082, step_limit: 71, oracle_steps: 37, min_clearance: 2.4264, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.8013, dispersion: 1.5964, characteristic_dimension: 5.4049, tortuosity: 1.0503, trap_depth: 0.0, score: 0.3124}
  - name: forest3d-hard-009
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 71
    start: {position: [13.168, 12.485, 10.24], heading: 1.136, pitch: 0.0}
    target: {center: [40.791, 34.022, 10.02], radius: 2.0}
    obstacles:
      - {center: [30.144, 14.752, 20.891], radius: 2.878}
      - {center: [28.778, 40.761, 7.426], radius: 1.695}
      - {center: [17.458, 34.142, 5.918], radius: 2.97}
      - {center: [26.704, 18.842, 11.497], radius: 2.927}
      - {center: [31.913, 31.126, 23.292], radius: 1.825}
      - {center: [32.824, 19.323, 5.288], radius: 2.731}
      - {center: [19.539, 33.194, 17.926], radius: 2.201}
      - {center: [20.17, 30.615, 25.71], radius: 2.179}
      - {center: [14.714, 20.702, 6.123], radius: 2.74}
      - {center: [36.885, 19.471, 17.501], radius: 1.787}
      - {center: [26.754, 11.861, 6.267], radius: 2.617}
      - {center: [26.881, 31.949, 1.693], radius: 1.809}
      - {center: [28.33, 4.269, 17.809], radius: 2.972}
      - {center: [36.781, 15.047, 11.902], radius: 1.633}
      - {center: [30.178, 12.252, 13.182], radius: 1.71}
      - {center: [11.232, 26.875, 11.065], radius: 2.221}
      - {center: [17.098, 17.123, 22.867], radius: 1.716}
      - {center: [25.199, 25.466, 18.434], radius: 1.792}
      - {center: [22.931, 18.607, 0.987], radius: 2.026}
      - {center: [20.406, 15.177, 9.522], radius: 1.597}
      - {center: [29.942, 30.563, 14.696], radius: 2.255}
      - {center: [31.342, 41.24, 14.855], radius: 2.769}
      - {center: [15.036, 24.637, 20.04], radius: 2.562}
      - {center: [37.968, 24.379, 10.802], radius: 2.4}
      - {center: [35.305, 32.401, 6.036], radius: 2.643}
      - {center: [21.088, 12.034, 20.534], radius: 1.609}
      - {center: [29.976, 40.011, 23.386], radius: 2.576}
      - {center: [45.06, 19.675, 18.037], radius: 2.467}
      - {center: [16.441, 18.933, 14.241], radius: 1.626}
      - {center: [40.247, 21.93, 0.676], radius: 1.779}
    oracle: {waypoints: [[13.168, 12.485, 10.24], [17.25, 17.75, 10.25], [28.75, 28.75, 10.25], [35.75, 29.25, 10.25], [37.75, 31.25, 10.75], [40.791, 34.022, 10.02]], planned_length: 36.6451, driven_length: 35.1714, optimal_time: 11.7238, step_limit: 71, oracle_steps: 40, min_clearance: 2.4352, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.6931, dispersion: 2.1847, characteristic_dimension: 9.0343, tortuosity: 1.0462, trap_depth: 0.0, score: 0.2715}
  - name: forest3d-hard-010
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 64
    start: {position: [28.574, 36.044, 30.885], heading: -2.132, pitch: 0.0}
    target: {center: [5.809, 14.166, 32.879], radius: 2.0}
    obstacles:
      - {center: [2.106, 31.953, 40.334], radius: 1.847}
      - {center: [10.008, 20.884, 23.446], radius: 2.472}
      - {center: [15.852, 30.02, 20.986], radius: 1.75}
      - {center: [19.22, 21.108, 42.704], radius: 1.713}
      - {center: [7.936, 25.797, 36.559], radius: 1.7}
      - {center: [30.498, 25.622, 26.086], radius: 1.958}
      - {center: [16.477, 24.146, 29.776], radius: 2.292}
      - {center: [17.844, 29.551, 41.934], radius: 1.639}
      - {center: [21.807, 32.264, 35.09], radius: 2.893}
      - {center: [14.967, 8.355, 31.337], radius: 2.774}
      - {center: [20.586, 18.095, 35.671], radius: 2.595}
      - {center: [29.038, 16.717, 24.658], radius: 2.511}
      - {center: [36.019, 20.338, 22.195], radius: 2.006}
      - {center: [30.289, 20.845, 33.565], radius: 2.56}
      - {center: [15.473, 37.694, 22.512], radius: 1.627}
      - {center: [25.757, 23.183, 40.534], radius: 1.949}
      - {center: [4.601, 19.71, 32.753], radius: 1.911}
      - {center: [17.285, 7.938, 22.537], radius: 1.829}
      - {center: [23.456, 11.002, 32.16], radius: 1.662}
      - {center: [7.76, 38.805, 38.916], radius: 2.625}
      - {center: [22.627, 27.304, 46.198], radius: 1.695}
      - {center: [9.738, 31.268, 40.817], radius: 2.316}
      - {center: [4.238, 22.873, 17.9], radius: 2.689}
      - {center: [11.972, 18.758, 46.397], radius: 2.888}
      - {center: [15.37, 13.716, 41.72], radius: 1.523}
      - {center: [18.715, 15.801, 26.701], radius: 1.929}
      - {center: [15.616, 35.253, 29.029], radius: 1.557}
      - {center: [30.262, 25.097, 47.892], radius: 2.206}
      - {center: [23.612, 31.298, 21.941], radius: 2.663}
      - {center: [17.068, 39.1, 41.72], radius: 1.977}
      - {center: [21.633, 22.59, 21.712], radius: 1.912}
      - {center: [8.04, 30.812, 26.344], radius: 2.708}
    oracle: {waypoints: [[28.574, 36.044, 30.885], [23.75, 30.75, 30.25], [22.25, 29.25, 30.25], [17.75, 24.75, 34.75], [5.809, 14.166, 32.879]], planned_length: 33.1716, driven_length: 31.8259, optimal_time: 10.6086, step_limit: 64, oracle_steps: 41, min_clearance: 2.0678, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.785, dispersion: 1.6119, characteristic_dimension: 9.0266, tortuosity: 1.0485, trap_depth: 0.0, score: 0.2579}
  - name: forest3d-hard-011
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 64
    start: {position: [8.68, 39.176, 41.539], heading: -0.047, pitch: 0.0}
    target: {center: [36.691, 28.507, 33.181], radius: 2.0}
    obstacles:
      - {center: [15.091, 31.899, 21.759], radius: 2.653}
      - {center: [21.444, 40.64, 38.194], radius: 2.371}
      - {center: [18.213, 23.622, 29.22], radius: 2.06}
      - {center: [38.32, 41.299, 32.096], radius: 1.653}
      - {center: [34.64, 31.977, 45.776], radius: 2.005}
      - {center: [27.891, 21.79, 25.26], radius: 2.589}
      - {center: [32.804, 19.485, 41.409], radius: 1.749}
      - {center: [22.516, 23.504, 45.676], radius: 1.807}
      - {center: [8.632, 23.88, 39.521], radius: 2.608}
      - {center: [25.53, 38.442, 45.808], radius: 1.624}
      - {center: [13.589, 33.752, 36.452], radius: 2.363}
      - {center: [27.973, 34.02, 36.276], radius: 2.12}
      - {center: [25.406, 16.871, 35.495], radius: 2.764}
      - {center: [29.829, 43.906, 29.78], radius: 2.955}
      - {center: [15.576, 45.297, 36.59], radius: 1.536}
      - {center: [26.539, 48.553, 36.159], radius: 2.162}
      - {center: [18.046, 39.248, 29.351], radius: 1.612}
      - {center: [25.086, 26.735, 37.683], radius: 2.044}
      - {center: [17.111, 24.667, 36.931], radius: 2.507}
      - {center: [16.926, 45.583, 45.984], radius: 1.868}
      - {center: [19.233, 33.304, 46.615], radius: 2.172}
      - {center: [8.12, 36.718, 24.243], radius: 2.525}
      - {center: [7.341, 28.667, 32.017], radius: 2.578}
      - {center: [24.002, 28.53, 21.758], radius: 2.877}
      - {center: [32.24, 31.664, 28.145], radius: 2.686}
      - {center: [34.862, 30.422, 38.392], radius: 2.147}
      - {center: [24.146, 47.496, 43.865], radius: 2.523}
      - {center: [32.639, 39.327, 47.039], radius: 1.947}
      - {center: [23.965, 37.596, 24.58], radius: 2.588}
      - {center: [15.986, 18.441, 41.995], radius: 2.18}
      - {center: [19.907, 31.258, 29.972], radius: 2.122}
      - {center: [34.381, 40.313, 38.18], radius: 1.691}
    oracle: {waypoints: [[8.68, 39.176, 41.539], [16.75, 35.75, 40.25], [27.75, 28.75, 33.25], [36.691, 28.507, 33.181]], planned_length: 32.6046, driven_length: 31.7408, optimal_time: 10.5803, step_limit: 64, oracle_steps: 35, min_clearance: 2.5649, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5456, average_visibility: 6.8041, dispersion: 2.0202, characteristic_dimension: 9.5841, tortuosity: 1.0478, trap_depth: 0.0, score: 0.2562}
  - name: forest3d-hard-012
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [11.43, 20.986, 18.485], heading: 0.989, pitch: 0.0}
    target: {center: [31.841, 42.992, 11.321], radius: 2.0}
    obstacles:
      - {center: [22.64, 47.985, 11.773], radius: 2.993}
      - {center: [9.813, 36.079, 7.148], radius: 2.35}
      - {center: [22.385, 31.377, 9.976], radius: 2.252}
      - {center: [21.842, 26.405, 24.344], radius: 2.502}
      - {center: [24.343, 35.185, 27.624], radius: 2.516}
      - {center: [31.693, 30.41, 2.609], radius: 2.238}
      - {center: [22.416, 39.417, 0.863], radius: 2.846}
      - {center: [16.453, 22.458, 10.149], radius: 2.262}
      - {center: [21.813, 42.663, 23.654], radius: 1.99}
      - {center: [28.686, 36.404, 5.649], radius: 1.523}
      - {center: [20.517, 32.434, 19.285], radius: 2.055}
      - {center: [23.437, 24.732, 17.131], radius: 1.634}
      - {center: [36.637, 36.603, 23.142], radius: 1.769}
      - {center: [30.625, 29.156, 16.961], radius: 1.714}
      - {center: [14.904, 39.56, 16.887], radius: 1.577}
      - {center: [32.455, 19.904, 20.695], radius: 1.744}
      - {center: [40.954, 33.159, 16.171], radius: 1.717}
      - {center: [30.633, 45.504, 25.388], radius: 2.394}
      - {center: [9.151, 33.156, 24.981], radius: 2.904}
      - {center: [21.991, 23.952, 1.743], radius: 1.717}
      - {center: [30.521, 37.391, 12.606], radius: 1.79}
      - {center: [7.54, 31.831, 15.356], radius: 2.438}
      - {center: [12.277, 44.918, 7.197], radius: 2.148}
      - {center: [18.182, 41.405, 9.535], radius: 1.818}
      - {center: [14.861, 31.989, 14.405], radius: 1.712}
      - {center: [16.48, 29.322, 3.793], radius: 2.902}
      - {center: [37.345, 28.837, 9.987], radius: 2.729}
      - {center: [12.225, 21.847, 2.63], radius: 1.718}
      - {center: [38.344, 24.175, 19.638], radius: 1.527}
      - {center: [15.278, 31.696, 31.074], radius: 2.614}
      - {center: [28.738, 21.393, 10.628], radius: 1.97}
      - {center: [25.376, 14.593, 17.184], radius: 2.633}
    oracle: {waypoints: [[11.43, 20.986, 18.485], [22.25, 31.75, 14.75], [27.25, 39.75, 14.25], [28.25, 40.75, 14.25], [30.75, 42.75, 11.75], [31.841, 42.992, 11.321]], planned_length: 31.8331, driven_length: 30.5838, optimal_time: 10.1946, step_limit: 62, oracle_steps: 35, min_clearance: 2.2312, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.8103, dispersion: 1.6848, characteristic_dimension: 5.8465, tortuosity: 1.0316, trap_depth: 0.0, score: 0.3045}
  - name: forest3d-hard-013
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 68
    start: {position: [38.733, 17.234, 34.482], heading: 2.861, pitch: 0.0}
    target: {center: [12.15, 36.743, 40.213], radius: 2.0}
    obstacles:
      - {center: [25.985, 37.133, 38.994], radius: 2.072}
      - {center: [21.059, 28.617, 44.322], radius: 2.414}
      - {center: [24.675, 19.831, 29.025], radius: 2.2}
      - {center: [27.886, 11.117, 31.84], radius: 2.36}
      - {center: [37.664, 36.363, 36.648], radius: 2.47}
      - {center: [29.522, 28.124, 41.37], radius: 1.699}
      - {center: [27.541, 18.191, 46.539], radius: 1.81}
      - {center: [10.332, 19.179, 43.35], radius: 2.157}
      - {center: [16.438, 22.573, 25.535], radius: 2.848}
      - {center: [39.524, 25.079, 38.346], radius: 2.952}
      - {center: [26.572, 17.78, 37.629], radius: 2.228}
      - {center: [22.625, 40.054, 30.0], radius: 1.661}
      - {center: [27.442, 34.152, 30.749], radius: 2.567}
      - {center: [20.069, 40.302, 47.826], radius: 2.056}
      - {center: [29.868, 20.748, 22.871], radius: 1.864}
      - {center: [13.676, 38.249, 28.978], radius: 1.736}
      - {center: [27.449, 13.561, 23.714], radius: 2.507}
      - {center: [23.906, 11.939, 43.53], radius: 1.653}
      - {center: [36.844, 29.114, 24.396], radius: 1.65}
      - {center: [33.613, 20.134, 37.419], radius: 1.783}
      - {center: [18.303, 37.912, 36.445], radius: 2.407}
      - {center: [15.454, 22.001, 38.966], radius: 1.578}
      - {center: [9.932, 24.025, 33.644], radius: 2.764}
      - {center: [28.437, 45.318, 32.944], radius: 1.595}
      - {center: [26.439, 25.219, 34.028], radius: 2.198}
      - {center: [33.114, 32.992, 46.04], radius: 2.548}
      - {center: [32.434, 25.267, 28.59], radius: 2.135}
      - {center: [17.276, 31.528, 30.964], radius: 1.675}
      - {center: [24.189, 45.034, 42.873], radius: 1.747}
      - {center: [19.225, 17.787, 43.062], radius: 1.611}
      - {center: [10.711, 30.694, 28.509], radius: 1.747}
      - {center: [19.294, 17.615, 34.759], radius: 1.879}
    oracle: {waypoints: [[38.733, 17.234, 34.482], [35.75, 21.25, 33.75], [34.25, 22.75, 33.75], [29.75, 27.25, 37.25], [29.25, 27.25, 37.25], [28.75, 27.75, 37.25], [27.75, 28.75, 37.25], [16.75, 34.75, 40.25], [12.15, 36.743, 40.213]], planned_length: 34.9589, driven_length: 33.5132, optimal_time: 11.1711, step_limit: 68, oracle_steps: 41, min_clearance: 2.1447, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.7837, dispersion: 1.9669, characteristic_dimension: 7.5454, tortuosity: 1.0445, trap_depth: 0.0, score: 0.2873}
  - name: forest3d-hard-014
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 66
    start: {position: [40.659, 44.127, 35.878], heading: -2.948, pitch: 0.0}
    target: {center: [16.175, 25.621, 25.523], radius: 2.0}
    obstacles:
      - {center: [35.224, 39.863, 23.721], radius: 2.957}
      - {center: [18.294, 35.377, 27.051], radius: 1.795}
      - {center: [33.375, 27.723, 34.613], radius: 2.952}
      - {center: [27.001, 34.951, 25.203], radius: 2.639}
      - {center: [16.512, 31.859, 38.995], radius: 2.328}
      - {center: [27.321, 46.298, 42.669], radius: 2.793}
      - {center: [32.572, 35.643, 38.94], radius: 2.361}
      - {center: [21.7, 40.228, 15.55], radius: 1.735}
      - {center: [29.819, 27.93, 43.883], radius: 1.935}
      - {center: [41.689, 31.074, 33.331], radius: 2.298}
      - {center: [35.128, 36.186, 48.003], radius: 2.005}
      - {center: [20.252, 32.459, 20.033], radius: 2.53}
      - {center: [22.628, 27.299, 29.605], radius: 2.619}
      - {center: [40.3, 23.105, 23.025], radius: 2.27}
      - {center: [21.527, 24.072, 42.144], radius: 1.889}
      - {center: [16.624, 42.927, 37.269], radius: 2.982}
      - {center: [7.828, 38.76, 33.153], radius: 2.1}
      - {center: [36.844, 48.52, 19.742], radius: 1.899}
      - {center: [29.143, 46.352, 32.299], radius: 2.922}
      - {center: [32.473, 32.806, 18.734], radius: 1.735}
      - {center: [49.821, 30.042, 26.744], radius: 1.904}
      - {center: [30.311, 23.737, 26.655], radius: 1.852}
      - {center: [17.124, 36.989, 11.15], radius: 2.101}
      - {center: [21.137, 44.082, 27.031], radius: 1.674}
      - {center: [23.944, 21.864, 23.287], radius: 1.937}
      - {center: [25.113, 45.178, 17.503], radius: 1.52}
      - {center: [33.825, 21.282, 21.776], radius: 1.529}
      - {center: [28.09, 20.53, 37.576], radius: 2.326}
      - {center: [20.445, 18.574, 37.868], radius: 2.004}
      - {center: [40.419, 29.644, 41.952], radius: 2.356}
      - {center: [24.334, 32.25, 35.803], radius: 2.124}
      - {center: [21.495, 36.081, 41.769], radius: 1.54}
    oracle: {waypoints: [[40.659, 44.127, 35.878], [25.75, 32.75, 29.75], [24.75, 32.25, 29.25], [22.75, 32.25, 27.25], [21.25, 30.75, 25.75], [16.175, 25.621, 25.523]], planned_length: 33.6001, driven_length: 32.859, optimal_time: 10.953, step_limit: 66, oracle_steps: 41, min_clearance: 2.1852, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.7494, dispersion: 2.0637, characteristic_dimension: 6.9851, tortuosity: 1.0373, trap_depth: 0.0, score: 0.2975}
  - name: forest3d-hard-015
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 72
    start: {position: [31.829, 10.235, 17.75], heading: 2.424, pitch: 0.0}
    target: {center: [7.971, 32.784, 29.322], radius: 2.0}
    obstacles:
      - {center: [3.605, 20.778, 13.845], radius: 2.203}
      - {center: [20.41, 14.858, 8.082], radius: 1.512}
      - {center: [30.192, 28.905, 18.538], radius: 1.789}
      - {center: [25.472, 11.49, 23.041], radius: 2.627}
      - {center: [19.201, 12.238, 34.058], radius: 2.539}
      - {center: [31.282, 20.922, 12.942], radius: 2.861}
      - {center: [20.617, 3.987, 20.539], radius: 2.64}
      - {center: [15.207, 16.105, 23.128], radius: 2.796}
      - {center: [9.493, 21.454, 36.78], radius: 2.192}
      - {center: [18.28, 33.07, 23.723], radius: 2.631}
      - {center: [10.523, 33.424, 20.674], radius: 1.65}
      - {center: [23.549, 34.269, 37.869], radius: 1.778}
      - {center: [11.452, 13.13, 8.447], radius: 2.491}
      - {center: [32.507, 20.057, 24.434], radius: 2.003}
      - {center: [15.971, 24.363, 22.543], radius: 1.918}
      - {center: [22.133, 33.211, 30.871], radius: 2.068}
      - {center: [25.391, 10.76, 30.259], radius: 1.559}
      - {center: [4.886, 18.017, 28.262], radius: 2.304}
      - {center: [21.828, 31.688, 12.722], radius: 2.727}
      - {center: [3.049, 28.064, 22.306], radius: 2.479}
      - {center: [24.105, 26.436, 35.747], radius: 2.112}
      - {center: [23.661, 24.042, 25.519], radius: 2.915}
      - {center: [9.277, 27.404, 27.958], radius: 2.088}
      - {center: [31.282, 27.309, 37.253], radius: 2.107}
      - {center: [9.095, 30.603, 13.592], radius: 2.482}
      - {center: [14.34, 28.069, 37.448], radius: 2.358}
      - {center: [11.031, 10.226, 30.723], radius: 2.948}
      - {center: [37.576, 21.577, 29.348], radius: 2.122}
      - {center: [23.151, 23.989, 8.866], radius: 1.895}
      - {center: [15.135, 19.792, 12.89], radius: 2.918}
      - {center: [14.113, 40.799, 17.942], radius: 1.896}
      - {center: [14.393, 35.825, 30.087], radius: 1.612}
      - {center: [17.646, 36.235, 36.29], radius: 1.621}
    oracle: {waypoints: [[31.829, 10.235, 17.75], [27.25, 14.75, 19.25], [19.25, 20.75, 24.75], [14.25, 25.75, 29.25], [13.25, 29.75, 29.25], [10.25, 32.75, 29.25], [7.971, 32.784, 29.322]], planned_length: 37.0436, driven_length: 35.9467, optimal_time: 11.9822, step_limit: 72, oracle_steps: 42, min_clearance: 2.5769, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.7256, dispersion: 2.1644, characteristic_dimension: 6.4254, tortuosity: 1.0642, trap_depth: 0.0, score: 0.3127}
  - name: forest3d-hard-016
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 66
    start: {position: [33.837, 31.687, 22.554], heading: -2.364, pitch: 0.0}
    target: {center: [6.597, 23.27, 13.146], radius: 2.0}
    obstacles:
      - {center: [32.272, 21.053, 11.662], radius: 2.317}
      - {center: [21.71, 32.892, 7.435], radius: 1.843}
      - {center: [9.052, 32.128, 5.819], radius: 1.727}
      - {center: [10.525, 26.981, 22.838], radius: 2.978}
      - {center: [14.022, 21.491, 13.104], radius: 2.168}
      - {center: [11.837, 36.815, 18.546], radius: 1.927}
      - {center: [18.519, 41.038, 21.121], radius: 1.995}
      - {center: [24.475, 40.34, 26.06], radius: 2.62}
      - {center: [19.502, 24.797, 28.881], radius: 2.14}
      - {center: [19.828, 18.961, 19.666], radius: 2.463}
      - {center: [28.709, 20.293, 31.273], radius: 2.014}
      - {center: [26.99, 28.218, 20.712], radius: 2.851}
      - {center: [9.586, 18.034, 24.831], radius: 2.405}
      - {center: [19.058, 32.826, 29.044], radius: 2.614}
      - {center: [27.266, 16.457, 19.795], radius: 2.184}
      - {center: [18.197, 30.04, 16.253], radius: 2.99}
      - {center: [17.691, 22.691, 2.661], radius: 1.676}
      - {center: [28.476, 41.058, 5.254], radius: 2.754}
      - {center: [23.328, 19.127, 7.56], radius: 2.863}
      - {center: [24.01, 39.437, 14.687], radius: 1.969}
      - {center: [12.583, 40.725, 24.825], radius: 1.612}
      - {center: [7.171, 32.887, 14.81], radius: 1.867}
      - {center: [18.922, 13.423, 12.827], radius: 2.712}
      - {center: [17.268, 14.237, 27.082], radius: 2.558}
      - {center: [12.901, 38.796, 10.076], radius: 2.861}
      - {center: [27.593, 27.883, 5.77], radius: 2.985}
      - {center: [21.056, 16.43, 34.356], radius: 1.564}
      - {center: [6.383, 34.322, 26.188], radius: 2.221}
      - {center: [14.875, 33.324, 0.947], radius: 2.26}
    oracle: {waypoints: [[33.837, 31.687, 22.554], [27.75, 33.25, 22.75], [25.25, 33.25, 22.75], [17.25, 28.25, 21.75], [12.75, 23.75, 17.25], [6.597, 23.27, 13.146]], planned_length: 33.4802, driven_length: 32.9274, optimal_time: 10.9758, step_limit: 66, oracle_steps: 39, min_clearance: 2.1342, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5214, average_visibility: 6.7021, dispersion: 2.2815, characteristic_dimension: 7.5742, tortuosity: 1.1152, trap_depth: 0.0, score: 0.3049}
  - name: forest3d-hard-017
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [10.596, 25.044, 40.988], heading: -0.711, pitch: 0.0}
    target: {center: [37.996, 6.196, 29.153], radius: 2.0}
    obstacles:
      - {center: [16.531, 18.526, 29.816], radius: 1.877}
      - {center: [38.937, 9.562, 36.197], radius: 1.861}
      - {center: [31.93, 19.136, 27.181], radius: 1.914}
      - {center: [33.616, 24.003, 36.933], radius: 2.515}
      - {center: [30.969, 15.396, 42.016], radius: 2.285}
      - {center: [15.083, 3.802, 44.482], radius: 1.967}
      - {center: [15.473, 13.285, 23.458], radius: 2.619}
      - {center: [27.142, 25.434, 23.356], radius: 2.501}
      - {center: [24.223, 6.15, 33.631], radius: 2.029}
      - {center: [10.645, 21.038, 35.354], radius: 2.115}
      - {center: [23.982, 5.247, 43.507], radius: 1.67}
      - {center: [21.714, 3.977, 26.405], radius: 1.791}
      - {center: [19.258, 25.393, 41.55], radius: 2.791}
      - {center: [21.071, 17.026, 41.333], radius: 1.676}
      - {center: [10.54, 13.028, 37.777], radius: 2.884}
      - {center: [17.907, 32.643, 28.656], radius: 1.874}
      - {center: [18.957, 14.224, 47.721], radius: 2.394}
      - {center: [35.655, 11.418, 25.524], radius: 1.678}
      - {center: [26.347, 31.886, 35.574], radius: 2.999}
      - {center: [35.203, 18.529, 48.692], radius: 2.811}
      - {center: [27.481, 27.469, 45.393], radius: 2.428}
      - {center: [22.442, 9.288, 22.825], radius: 1.591}
      - {center: [28.383, 16.77, 19.922], radius: 1.601}
      - {center: [43.994, 16.821, 36.535], radius: 2.403}
      - {center: [26.305, 3.943, 16.677], radius: 2.744}
      - {center: [8.872, 8.399, 47.273], radius: 1.534}
      - {center: [40.197, 18.399, 24.409], radius: 2.772}
      - {center: [33.396, 4.975, 38.504], radius: 2.029}
      - {center: [8.51, 17.338, 28.996], radius: 2.429}
      - {center: [11.636, 25.034, 26.211], radius: 1.588}
      - {center: [27.647, 12.894, 27.547], radius: 2.289}
      - {center: [17.912, 24.997, 31.456], radius: 1.625}
    oracle: {waypoints: [[10.596, 25.044, 40.988], [37.996, 6.196, 29.153]], planned_length: 35.2998, driven_length: 34.366, optimal_time: 11.4553, step_limit: 69, oracle_steps: 36, min_clearance: 2.9096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1144, average_visibility: 6.8747, dispersion: 1.4406, characteristic_dimension: 10.2951, tortuosity: 1.0, trap_depth: 0.0, score: 0.2069}
  - name: forest3d-hard-018
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 75
    start: {position: [38.792, 32.182, 41.017], heading: -2.156, pitch: 0.0}
    target: {center: [16.985, 6.838, 29.465], radius: 2.0}
    obstacles:
      - {center: [31.777, 16.054, 25.256], radius: 1.503}
      - {center: [41.367, 21.186, 30.078], radius: 2.831}
      - {center: [15.486, 23.355, 29.454], radius: 1.747}
      - {center: [36.754, 20.592, 45.198], radius: 2.147}
      - {center: [24.135, 14.389, 34.271], radius: 2.557}
      - {center: [30.252, 7.42, 20.849], radius: 1.846}
      - {center: [24.513, 19.743, 22.49], radius: 2.972}
      - {center: [20.24, 8.009, 43.214], radius: 1.543}
      - {center: [12.429, 10.931, 37.519], radius: 2.046}
      - {center: [28.08, 22.525, 34.29], radius: 2.85}
      - {center: [23.846, 14.985, 42.389], radius: 2.41}
      - {center: [32.214, 16.251, 18.952], radius: 1.687}
      - {center: [29.179, 35.892, 38.125], radius: 1.684}
      - {center: [30.742, 8.046, 39.075], radius: 1.694}
      - {center: [42.254, 14.701, 37.332], radius: 2.11}
      - {center: [15.717, 20.885, 44.992], radius: 2.74}
      - {center: [17.459, 27.499, 34.924], radius: 1.758}
      - {center: [30.554, 11.194, 31.691], radius: 1.593}
      - {center: [8.705, 21.676, 21.458], radius: 2.669}
      - {center: [33.154, 28.626, 30.494], radius: 1.931}
      - {center: [22.856, 35.523, 33.424], radius: 2.009}
      - {center: [39.914, 22.077, 21.918], radius: 2.462}
      - {center: [24.569, 31.5, 43.678], radius: 2.571}
      - {center: [38.293, 10.363, 43.438], radius: 1.675}
      - {center: [20.243, 21.892, 37.74], radius: 1.86}
      - {center: [24.086, 8.09, 27.245], radius: 2.894}
      - {center: [26.605, 2.601, 32.871], radius: 1.637}
      - {center: [14.238, 15.67, 29.392], radius: 2.017}
      - {center: [22.404, 30.181, 26.672], radius: 1.995}
      - {center: [13.555, 19.406, 36.138], radius: 1.997}
      - {center: [22.237, 1.563, 39.591], radius: 1.952}
      - {center: [45.751, 17.357, 46.137], radius: 1.577}
      - {center: [37.095, 13.15, 27.89], radius: 1.907}
    oracle: {waypoints: [[38.792, 32.182, 41.017], [27.25, 20.75, 39.75], [22.75, 17.75, 38.25], [20.75, 15.75, 38.25], [16.75, 10.25, 32.75], [16.985, 6.838, 29.465]], planned_length: 38.2241, driven_length: 37.148, optimal_time: 12.3827, step_limit: 75, oracle_steps: 41, min_clearance: 2.3001, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5294, average_visibility: 6.7865, dispersion: 1.5108, characteristic_dimension: 9.2359, tortuosity: 1.0806, trap_depth: 0.0, score: 0.2566}
  - name: forest3d-hard-019
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [18.601, 10.006, 15.181], heading: 0.868, pitch: 0.0}
    target: {center: [26.481, 41.332, 8.898], radius: 2.0}
    obstacles:
      - {center: [17.875, 41.668, 16.071], radius: 2.415}
      - {center: [15.919, 33.167, 12.096], radius: 2.277}
      - {center: [15.119, 21.124, 4.179], radius: 2.284}
      - {center: [32.787, 34.122, 14.018], radius: 2.806}
      - {center: [13.242, 22.267, 17.205], radius: 1.959}
      - {center: [34.154, 28.867, 4.246], radius: 1.699}
      - {center: [24.007, 20.589, 1.439], radius: 2.661}
      - {center: [22.103, 28.645, 7.119], radius: 2.823}
      - {center: [32.204, 35.529, 0.197], radius: 2.593}
      - {center: [18.571, 28.394, 21.372], radius: 2.189}
      - {center: [30.468, 15.765, 11.663], radius: 2.772}
      - {center: [30.41, 16.423, 23.226], radius: 2.067}
      - {center: [21.879, 24.639, 15.141], radius: 1.735}
      - {center: [24.716, 34.915, 12.476], radius: 2.209}
      - {center: [33.136, 22.619, 16.299], radius: 2.786}
      - {center: [28.387, 19.942, 30.723], radius: 2.577}
      - {center: [24.018, 13.483, 5.233], radius: 2.371}
      - {center: [15.164, 38.338, 7.256], radius: 1.576}
      - {center: [29.687, 40.772, 23.191], radius: 2.406}
      - {center: [32.445, 32.979, 25.547], radius: 1.637}
      - {center: [8.812, 18.61, 12.925], radius: 1.736}
      - {center: [7.554, 18.803, 20.512], radius: 1.97}
      - {center: [16.583, 18.772, 24.608], radius: 2.758}
      - {center: [38.223, 20.546, 4.248], radius: 2.766}
      - {center: [7.6, 37.828, 16.775], radius: 2.458}
      - {center: [5.263, 30.109, 18.877], radius: 2.857}
      - {center: [39.65, 31.535, 9.638], radius: 1.687}
      - {center: [17.458, 17.152, 12.918], radius: 2.017}
      - {center: [24.516, 34.67, 23.034], radius: 2.365}
      - {center: [25.982, 23.012, 22.398], radius: 1.796}
      - {center: [11.235, 26.906, 9.095], radius: 2.2}
      - {center: [15.026, 13.511, 2.406], radius: 2.143}
    oracle: {waypoints: [[18.601, 10.006, 15.181], [23.25, 17.75, 11.75], [25.75, 29.75, 11.25], [26.25, 32.75, 8.25], [26.25, 36.25, 7.75], [26.481, 41.332, 8.898]], planned_length: 34.9526, driven_length: 34.1638, optimal_time: 11.3879, step_limit: 69, oracle_steps: 47, min_clearance: 1.7104, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5095, average_visibility: 6.7776, dispersion: 1.7872, characteristic_dimension: 8.6109, tortuosity: 1.0622, trap_depth: 0.0, score: 0.27}
  - name: forest3d-hard-020
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [9.322, 16.676, 27.571], heading: -0.415, pitch: 0.0}
    target: {center: [38.348, 7.293, 17.613], radius: 2.0}
    obstacles:
      - {center: [34.459, 18.726, 13.925], radius: 1.524}
      - {center: [23.16, 15.004, 24.67], radius: 1.677}
      - {center: [15.734, 23.747, 10.178], radius: 2.898}
      - {center: [26.258, 5.606, 35.673], radius: 2.481}
      - {center: [26.527, 1.946, 12.838], radius: 2.252}
      - {center: [29.448, 3.941, 19.712], radius: 1.768}
      - {center: [20.885, 27.247, 31.688], radius: 2.678}
      - {center: [17.902, 1.596, 13.467], radius: 2.486}
      - {center: [25.644, 18.04, 31.371], radius: 2.649}
      - {center: [42.248, 13.939, 29.625], radius: 2.823}
      - {center: [37.765, 21.586, 26.665], radius: 2.921}
      - {center: [14.741, 5.451, 30.398], radius: 2.569}
      - {center: [24.449, 19.822, 12.177], radius: 2.202}
      - {center: [33.032, 7.699, 26.253], radius: 1.933}
      - {center: [14.809, 17.078, 16.408], radius: 2.844}
      - {center: [31.508, 10.585, 3.717], radius: 2.956}
      - {center: [31.791, 14.781, 28.841], radius: 1.649}
      - {center: [28.01, 25.125, 25.8], radius: 2.972}
      - {center: [14.049, 13.145, 23.852], radius: 1.654}
      - {center: [28.705, 11.072, 20.691], radius: 1.99}
      - {center: [10.248, 3.95, 17.129], radius: 1.942}
      - {center: [38.933, 0.981, 31.97], radius: 2.333}
      - {center: [17.756, 18.499, 34.629], radius: 1.582}
      - {center: [32.956, 7.554, 14.063], radius: 2.556}
      - {center: [21.344, 11.753, 14.251], radius: 1.72}
      - {center: [22.152, 7.585, 24.226], radius: 1.921}
      - {center: [14.556, 21.75, 24.918], radius: 2.784}
      - {center: [15.297, 27.076, 18.531], radius: 2.266}
      - {center: [17.609, 7.099, 18.94], radius: 1.601}
      - {center: [29.246, 12.167, 35.36], radius: 1.57}
      - {center: [23.512, 13.873, 8.572], radius: 1.581}
      - {center: [34.975, 13.7, 18.877], radius: 1.923}
      - {center: [23.729, 21.166, 19.878], radius: 1.965}
    oracle: {waypoints: [[9.322, 16.676, 27.571], [17.75, 15.25, 26.75], [21.75, 11.25, 26.75], [24.25, 11.25, 26.75], [28.75, 8.25, 24.25], [29.75, 7.25, 23.25], [34.25, 7.25, 19.25], [38.348, 7.293, 17.613]], planned_length: 34.8681, driven_length: 34.2108, optimal_time: 11.4036, step_limit: 69, oracle_steps: 43, min_clearance: 1.698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.6949, dispersion: 2.5154, characteristic_dimension: 7.7757, tortuosity: 1.0866, trap_depth: 0.0, score: 0.3032}
  - name: forest3d-hard-021
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 63
    start: {position: [20.958, 39.264, 19.341], heading: -1.439, pitch: 0.0}
    target: {center: [25.333, 10.436, 27.539], radius: 2.0}
    obstacles:
      - {center: [35.275, 13.064, 13.842], radius: 1.567}
      - {center: [32.143, 23.305, 17.539], radius: 1.586}
      - {center: [22.97, 25.068, 22.113], radius: 1.72}
      - {center: [27.495, 20.193, 25.293], radius: 1.788}
      - {center: [32.827, 26.899, 33.458], radius: 2.696}
      - {center: [9.63, 32.844, 17.909], radius: 2.684}
      - {center: [11.013, 23.29, 20.149], radius: 2.995}
      - {center: [29.404, 29.662, 15.867], radius: 1.597}
      - {center: [28.713, 34.523, 35.047], radius: 2.17}
      - {center: [29.961, 10.322, 17.211], radius: 2.103}
      - {center: [23.222, 25.651, 30.847], radius: 1.514}
      - {center: [15.38, 18.375, 35.812], radius: 2.593}
      - {center: [21.395, 13.068, 14.553], radius: 2.128}
      - {center: [18.031, 32.765, 21.687], radius: 1.719}
      - {center: [34.427, 25.907, 24.957], radius: 2.31}
      - {center: [35.279, 18.875, 38.554], radius: 1.531}
      - {center: [14.725, 29.566, 36.439], radius: 2.948}
      - {center: [35.028, 15.579, 21.607], radius: 2.919}
      - {center: [16.513, 27.255, 12.467], radius: 2.713}
      - {center: [25.202, 20.202, 15.772], radius: 2.035}
      - {center: [9.517, 18.268, 12.296], radius: 2.477}
      - {center: [16.951, 19.823, 16.239], radius: 1.714}
      - {center: [22.035, 34.383, 29.538], radius: 2.899}
      - {center: [16.212, 11.4, 27.609], radius: 2.568}
      - {center: [37.623, 17.797, 30.826], radius: 2.091}
      - {center: [12.022, 13.386, 19.814], radius: 1.972}
      - {center: [35.25, 35.334, 15.114], radius: 2.941}
      - {center: [28.59, 26.572, 8.988], radius: 2.243}
      - {center: [23.025, 21.161, 36.117], radius: 1.931}
      - {center: [10.619, 30.066, 25.506], radius: 2.435}
      - {center: [35.85, 34.97, 26.35], radius: 2.761}
      - {center: [17.767, 20.571, 28.103], radius: 2.178}
      - {center: [8.583, 28.04, 11.075], radius: 2.059}
      - {center: [24.354, 31.566, 22.186], radius: 1.597}
    oracle: {waypoints: [[20.958, 39.264, 19.341], [21.25, 26.75, 18.25], [21.25, 23.25, 18.25], [25.333, 10.436, 27.539]], planned_length: 32.4097, driven_length: 31.4636, optimal_time: 10.4879, step_limit: 63, oracle_steps: 35, min_clearance: 2.3848, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.9078, dispersion: 1.0636, characteristic_dimension: 8.7525, tortuosity: 1.07, trap_depth: 0.0, score: 0.2509}
  - name: forest3d-hard-022
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 76
    start: {position: [27.489, 40.241, 14.9], heading: -1.422, pitch: 0.0}
    target: {center: [44.056, 9.856, 9.768], radius: 2.0}
    obstacles:
      - {center: [31.456, 37.913, 10.35], radius: 1.593}
      - {center: [42.044, 33.337, 26.697], radius: 1.545}
      - {center: [48.09, 12.416, 22.883], radius: 2.443}
      - {center: [45.546, 24.557, 22.907], radius: 1.931}
      - {center: [35.818, 35.469, 29.498], radius: 1.508}
      - {center: [37.634, 15.497, 2.423], radius: 2.63}
      - {center: [39.649, 9.929, 20.428], radius: 2.696}
      - {center: [30.383, 32.755, 22.18], radius: 2.573}
      - {center: [31.918, 6.946, 3.413], radius: 2.048}
      - {center: [45.981, 30.924, 5.754], radius: 2.214}
      - {center: [34.493, 24.261, 20.792], radius: 2.166}
      - {center: [41.944, 43.242, 5.437], radius: 2.064}
      - {center: [28.681, 18.82, 3.248], radius: 2.346}
      - {center: [33.225, 10.43, 14.562], radius: 2.35}
      - {center: [38.283, 24.654, 0.641], radius: 2.398}
      - {center: [44.303, 17.822, 26.311], radius: 1.92}
      - {center: [20.135, 30.133, 5.973], radius: 2.611}
      - {center: [42.087, 15.857, 10.169], radius: 2.596}
      - {center: [33.529, 23.02, 11.333], radius: 2.155}
      - {center: [25.363, 28.481, 16.691], radius: 2.689}
      - {center: [30.39, 27.324, 1.685], radius: 2.614}
      - {center: [47.66, 25.762, 12.491], radius: 1.512}
      - {center: [23.087, 30.317, 25.302], radius: 1.601}
      - {center: [38.446, 35.488, 15.104], radius: 2.157}
      - {center: [48.708, 21.203, 1.112], radius: 2.521}
      - {center: [41.159, 19.585, 19.223], radius: 2.351}
      - {center: [20.024, 22.664, 14.694], radius: 1.705}
      - {center: [36.332, 36.919, 4.433], radius: 2.146}
      - {center: [38.508, 29.351, 11.17], radius: 1.916}
      - {center: [39.635, 24.323, 27.889], radius: 2.131}
      - {center: [30.902, 4.081, 16.268], radius: 1.529}
      - {center: [29.528, 15.543, 20.751], radius: 1.652}
    oracle: {waypoints: [[27.489, 40.241, 14.9], [38.25, 23.25, 13.75], [38.25, 14.75, 13.75], [40.25, 12.25, 13.75], [43.75, 9.75, 10.25], [44.056, 9.856, 9.768]], planned_length: 37.9724, driven_length: 37.6371, optimal_time: 12.5457, step_limit: 76, oracle_steps: 44, min_clearance: 2.5892, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.8079, dispersion: 2.0436, characteristic_dimension: 9.2436, tortuosity: 1.0853, trap_depth: 0.0, score: 0.2686}
  - name: forest3d-hard-023
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 68
    start: {position: [44.629, 27.45, 13.744], heading: 2.496, pitch: 0.0}
    target: {center: [13.293, 40.775, 17.755], radius: 2.0}
    obstacles:
      - {center: [17.432, 35.2, 12.867], radius: 2.651}
      - {center: [27.153, 31.742, 24.77], radius: 2.813}
      - {center: [34.966, 24.138, 12.818], radius: 2.083}
      - {center: [34.725, 34.85, 16.1], radius: 2.946}
      - {center: [30.765, 31.388, 2.017], radius: 2.736}
      - {center: [32.89, 46.968, 15.883], radius: 2.698}
      - {center: [30.253, 15.746, 6.034], radius: 1.745}
      - {center: [22.013, 45.042, 14.353], radius: 2.855}
      - {center: [29.389, 40.229, 20.169], radius: 1.746}
      - {center: [39.467, 34.333, 25.83], radius: 2.6}
      - {center: [33.067, 43.033, 3.462], radius: 2.575}
      - {center: [41.017, 32.581, 7.832], radius: 2.852}
      - {center: [10.408, 31.484, 7.408], radius: 2.446}
      - {center: [25.494, 19.566, 12.988], radius: 2.368}
      - {center: [21.809, 47.204, 23.689], radius: 1.685}
      - {center: [40.305, 43.708, 17.129], radius: 2.265}
      - {center: [28.373, 47.513, 25.975], radius: 2.127}
      - {center: [18.076, 26.993, 10.374], radius: 2.29}
      - {center: [30.983, 21.934, 29.906], radius: 1.69}
      - {center: [36.282, 18.122, 19.073], radius: 2.775}
      - {center: [16.873, 24.964, 20.836], radius: 2.752}
      - {center: [18.584, 43.353, 29.847], radius: 2.089}
      - {center: [19.999, 28.078, 33.418], radius: 2.743}
      - {center: [29.45, 29.716, 11.762], radius: 2.255}
      - {center: [26.08, 26.21, 18.02], radius: 1.948}
      - {center: [24.918, 43.98, 2.859], radius: 2.154}
      - {center: [14.511, 34.835, 26.394], radius: 1.913}
      - {center: [24.343, 33.157, 7.629], radius: 1.749}
      - {center: [44.059, 39.975, 11.024], radius: 2.445}
      - {center: [37.473, 46.689, 23.084], radius: 1.805}
      - {center: [38.618, 23.64, 28.958], radius: 2.198}
      - {center: [32.943, 23.966, 23.132], radius: 1.626}
    oracle: {waypoints: [[44.629, 27.45, 13.744], [32.25, 29.75, 16.25], [13.293, 40.775, 17.755]], planned_length: 34.8193, driven_length: 33.589, optimal_time: 11.1963, step_limit: 68, oracle_steps: 35, min_clearance: 2.3119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5233, average_visibility: 6.7571, dispersion: 1.9102, characteristic_dimension: 6.8556, tortuosity: 1.0155, trap_depth: 0.0, score: 0.292}
  - name: forest3d-hard-024
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 65
    start: {position: [10.983, 7.06, 34.398], heading: 1.048, pitch: 0.0}
    target: {center: [38.028, 24.613, 34.276], radius: 2.0}
    obstacles:
      - {center: [17.508, 21.54, 39.15], radius: 1.812}
      - {center: [24.238, 4.746, 32.256], radius: 2.138}
      - {center: [9.169, 28.114, 37.691], radius: 1.917}
      - {center: [29.037, 22.902, 17.301], radius: 2.218}
      - {center: [18.436, 14.872, 23.868], radius: 2.244}
      - {center: [24.111, 31.579, 29.963], radius: 2.448}
      - {center: [40.638, 13.893, 38.592], radius: 1.613}
      - {center: [31.324, 20.39, 24.232], radius: 1.817}
      - {center: [35.763, 5.655, 28.812], radius: 2.611}
      - {center: [21.415, 22.054, 24.685], radius: 2.347}
      - {center: [15.909, 7.322, 24.328], radius: 2.503}
      - {center: [27.135, 24.365, 38.491], radius: 2.438}
      - {center: [26.634, 16.078, 33.271], radius: 1.62}
      - {center: [20.922, 33.534, 37.96], radius: 2.63}
      - {center: [19.474, 12.751, 39.262], radius: 2.845}
      - {center: [8.838, 18.372, 34.61], radius: 2.958}
      - {center: [14.294, 15.779, 46.973], radius: 2.043}
      - {center: [24.795, 13.177, 47.831], radius: 2.29}
      - {center: [35.178, 18.842, 43.184], radius: 1.535}
      - {center: [27.248, 8.867, 41.288], radius: 1.815}
      - {center: [28.512, 33.769, 36.326], radius: 1.847}
      - {center: [21.37, 19.888, 46.837], radius: 1.81}
      - {center: [31.813, 26.951, 25.865], radius: 1.686}
      - {center: [34.602, 17.498, 31.077], radius: 2.854}
      - {center: [24.589, 16.69, 19.428], radius: 2.37}
      - {center: [22.334, 5.097, 43.313], radius: 1.69}
      - {center: [32.595, 29.015, 45.832], radius: 2.058}
      - {center: [13.665, 11.999, 18.316], radius: 2.012}
      - {center: [30.205, 11.464, 23.725], radius: 1.952}
      - {center: [41.801, 12.052, 30.626], radius: 2.341}
    oracle: {waypoints: [[10.983, 7.06, 34.398], [25.25, 21.75, 34.25], [28.25, 21.75, 34.25], [38.028, 24.613, 34.276]], planned_length: 33.667, driven_length: 32.1392, optimal_time: 10.7131, step_limit: 65, oracle_steps: 35, min_clearance: 2.4377, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5296, average_visibility: 6.8563, dispersion: 1.1275, characteristic_dimension: 9.6149, tortuosity: 1.0442, trap_depth: 0.0, score: 0.2359}
  - name: forest3d-hard-025
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [6.104, 13.569, 36.033], heading: 1.118, pitch: 0.0}
    target: {center: [20.059, 41.443, 30.245], radius: 2.0}
    obstacles:
      - {center: [10.695, 18.022, 42.453], radius: 1.755}
      - {center: [13.909, 31.639, 41.63], radius: 2.547}
      - {center: [8.226, 44.637, 31.313], radius: 1.837}
      - {center: [26.852, 20.836, 36.056], radius: 2.769}
      - {center: [11.587, 24.192, 25.607], radius: 2.245}
      - {center: [6.769, 24.478, 32.501], radius: 2.758}
      - {center: [12.913, 23.983, 46.635], radius: 1.954}
      - {center: [5.431, 31.584, 25.882], radius: 2.076}
      - {center: [0.973, 23.258, 26.775], radius: 1.503}
      - {center: [23.447, 28.235, 25.987], radius: 2.676}
      - {center: [1.442, 38.207, 27.652], radius: 2.669}
      - {center: [25.859, 36.924, 33.636], radius: 1.917}
      - {center: [19.315, 26.939, 34.723], radius: 1.904}
      - {center: [2.228, 34.92, 35.246], radius: 1.675}
      - {center: [4.24, 30.382, 42.383], radius: 2.247}
      - {center: [21.86, 39.958, 44.544], radius: 2.463}
      - {center: [13.887, 34.735, 30.991], radius: 1.839}
      - {center: [8.608, 17.801, 28.022], radius: 1.536}
      - {center: [23.377, 12.391, 37.964], radius: 2.687}
      - {center: [11.39, 36.491, 20.904], radius: 1.987}
      - {center: [17.533, 18.186, 34.635], radius: 2.846}
      - {center: [15.99, 38.662, 36.813], radius: 2.378}
      - {center: [14.422, 15.636, 22.882], radius: 2.082}
      - {center: [9.765, 44.529, 39.819], radius: 2.965}
      - {center: [19.662, 33.674, 20.319], radius: 2.061}
      - {center: [4.982, 22.161, 45.262], radius: 2.065}
      - {center: [8.999, 17.441, 17.276], radius: 2.405}
      - {center: [14.922, 27.049, 19.01], radius: 2.304}
      - {center: [18.889, 11.322, 28.511], radius: 1.845}
      - {center: [30.645, 31.258, 32.809], radius: 2.296}
    oracle: {waypoints: [[6.104, 13.569, 36.033], [20.25, 36.75, 30.25], [20.059, 41.443, 30.245]], planned_length: 32.4622, driven_length: 30.9519, optimal_time: 10.3173, step_limit: 62, oracle_steps: 33, min_clearance: 2.6002, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.555, average_visibility: 6.8165, dispersion: 2.1985, characteristic_dimension: 7.5378, tortuosity: 1.0239, trap_depth: 0.0, score: 0.2867}
  - name: forest3d-hard-026
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [36.363, 39.157, 11.543], heading: -2.684, pitch: 0.0}
    target: {center: [9.635, 19.614, 12.389], radius: 2.0}
    obstacles:
      - {center: [18.777, 13.868, 9.669], radius: 1.937}
      - {center: [22.495, 11.087, 3.261], radius: 1.799}
      - {center: [10.621, 30.839, 8.947], radius: 1.549}
      - {center: [29.218, 40.496, 5.933], radius: 2.097}
      - {center: [22.23, 29.552, 16.31], radius: 1.526}
      - {center: [26.799, 40.729, 21.773], radius: 1.509}
      - {center: [24.842, 45.141, 10.357], radius: 1.78}
      - {center: [16.475, 24.62, 18.191], radius: 2.965}
      - {center: [29.684, 26.486, 10.579], radius: 1.823}
      - {center: [31.284, 24.867, 20.123], radius: 2.266}
      - {center: [28.99, 35.574, 12.734], radius: 2.765}
      - {center: [20.743, 35.426, 11.703], radius: 2.138}
      - {center: [18.364, 12.851, 24.815], radius: 2.317}
      - {center: [23.676, 34.089, 23.3], radius: 2.56}
      - {center: [19.121, 42.03, 4.495], radius: 2.833}
      - {center: [19.841, 26.974, 6.284], radius: 1.699}
      - {center: [9.401, 37.129, 20.526], radius: 2.294}
      - {center: [39.164, 27.623, 23.237], radius: 2.245}
      - {center: [38.473, 23.672, 8.076], radius: 2.803}
      - {center: [18.478, 41.807, 14.648], radius: 1.85}
      - {center: [21.74, 47.799, 20.325], radius: 2.836}
      - {center: [27.497, 19.833, 10.785], radius: 2.115}
      - {center: [12.294, 19.42, 5.055], radius: 2.206}
      - {center: [25.436, 26.797, 25.612], radius: 1.666}
      - {center: [6.041, 30.792, 0.1], radius: 1.605}
      - {center: [33.203, 17.594, 2.964], radius: 2.203}
      - {center: [20.334, 21.574, 0.643], radius: 2.971}
      - {center: [9.358, 24.785, 8.373], radius: 1.598}
      - {center: [33.235, 33.719, 20.534], radius: 2.618}
      - {center: [9.021, 24.959, 14.971], radius: 1.727}
      - {center: [22.522, 17.981, 19.615], radius: 2.226}
      - {center: [38.22, 25.238, 16.894], radius: 1.553}
    oracle: {waypoints: [[36.363, 39.157, 11.543], [31.75, 34.25, 8.25], [29.75, 32.25, 8.25], [12.25, 19.75, 12.25], [9.635, 19.614, 12.389]], planned_length: 34.8221, driven_length: 33.4986, optimal_time: 11.1662, step_limit: 67, oracle_steps: 40, min_clearance: 2.277, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5313, average_visibility: 6.8375, dispersion: 1.5272, characteristic_dimension: 9.5677, tortuosity: 1.0513, trap_depth: 0.0, score: 0.2464}
  - name: forest3d-hard-027
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [7.965, 21.769, 34.599], heading: -0.306, pitch: 0.0}
    target: {center: [36.085, 27.831, 43.753], radius: 2.0}
    obstacles:
      - {center: [25.568, 35.831, 33.47], radius: 1.548}
      - {center: [30.739, 17.35, 29.865], radius: 2.188}
      - {center: [26.242, 30.175, 37.127], radius: 2.167}
      - {center: [19.748, 25.855, 35.366], radius: 2.43}
      - {center: [28.563, 27.086, 47.441], radius: 2.317}
      - {center: [10.571, 35.102, 32.457], radius: 1.629}
      - {center: [21.465, 8.887, 39.052], radius: 2.098}
      - {center: [15.892, 22.24, 46.118], radius: 2.632}
      - {center: [28.364, 23.11, 40.95], radius: 2.095}
      - {center: [26.552, 26.136, 26.568], radius: 1.601}
      - {center: [17.583, 43.026, 36.419], radius: 2.571}
      - {center: [28.302, 14.154, 49.269], radius: 2.03}
      - {center: [35.869, 12.301, 41.927], radius: 1.931}
      - {center: [34.514, 24.147, 34.454], radius: 2.206}
      - {center: [24.761, 39.96, 39.279], radius: 2.392}
      - {center: [18.982, 18.966, 29.474], radius: 2.149}
      - {center: [9.53, 32.29, 44.361], radius: 2.393}
      - {center: [18.152, 33.868, 35.988], radius: 1.561}
      - {center: [13.931, 28.53, 28.448], radius: 2.517}
      - {center: [21.7, 20.696, 22.039], radius: 2.736}
      - {center: [13.454, 11.742, 38.36], radius: 1.592}
      - {center: [30.026, 34.922, 44.805], radius: 2.673}
      - {center: [21.574, 31.025, 48.67], radius: 2.397}
      - {center: [8.587, 21.368, 49.192], radius: 2.182}
      - {center: [34.033, 19.118, 46.9], radius: 1.821}
      - {center: [39.097, 21.686, 29.401], radius: 1.586}
      - {center: [36.242, 31.389, 28.505], radius: 1.915}
      - {center: [21.069, 16.093, 41.443], radius: 2.032}
      - {center: [24.76, 12.56, 32.392], radius: 2.724}
      - {center: [17.62, 37.576, 44.049], radius: 2.219}
    oracle: {waypoints: [[7.965, 21.769, 34.599], [21.75, 27.75, 42.25], [30.75, 27.75, 42.75], [36.085, 27.831, 43.753]], planned_length: 31.3052, driven_length: 30.967, optimal_time: 10.3223, step_limit: 62, oracle_steps: 35, min_clearance: 2.2355, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5348, average_visibility: 6.7814, dispersion: 1.9423, characteristic_dimension: 7.3179, tortuosity: 1.037, trap_depth: 0.0, score: 0.2882}
  - name: forest3d-hard-028
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 65
    start: {position: [8.002, 42.706, 15.365], heading: -1.528, pitch: 0.0}
    target: {center: [7.706, 10.822, 26.862], radius: 2.0}
    obstacles:
      - {center: [15.732, 21.899, 9.374], radius: 2.7}
      - {center: [1.774, 36.817, 20.682], radius: 2.066}
      - {center: [17.025, 36.767, 23.706], radius: 2.969}
      - {center: [13.454, 26.285, 19.909], radius: 2.96}
      - {center: [4.576, 28.217, 33.773], radius: 2.151}
      - {center: [14.419, 17.437, 22.495], radius: 2.904}
      - {center: [7.863, 33.529, 4.713], radius: 1.905}
      - {center: [22.645, 16.57, 32.317], radius: 2.879}
      - {center: [9.344, 28.861, 12.389], radius: 2.529}
      - {center: [4.493, 22.803, 7.793], radius: 1.571}
      - {center: [13.1, 28.478, 31.053], radius: 1.723}
      - {center: [4.766, 21.706, 25.85], radius: 2.74}
      - {center: [5.343, 16.093, 14.028], radius: 2.551}
      - {center: [2.409, 29.061, 8.308], radius: 1.738}
      - {center: [11.376, 21.318, 31.43], radius: 2.408}
      - {center: [0.883, 10.903, 18.07], radius: 2.086}
      - {center: [15.173, 36.549, 10.765], radius: 2.219}
      - {center: [25.554, 27.881, 25.412], radius: 2.01}
      - {center: [6.981, 38.036, 27.197], radius: 2.42}
      - {center: [16.032, 14.839, 14.115], radius: 2.475}
      - {center: [2.251, 27.294, 19.073], radius: 2.0}
      - {center: [19.377, 31.798, 17.759], radius: 1.726}
      - {center: [18.198, 23.672, 32.119], radius: 1.618}
    oracle: {waypoints: [[8.002, 42.706, 15.365], [7.75, 19.75, 21.75], [7.706, 10.822, 26.862]], planned_length: 34.1168, driven_length: 32.4425, optimal_time: 10.8142, step_limit: 65, oracle_steps: 34, min_clearance: 2.6476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6432, average_visibility: 6.7852, dispersion: 1.628, characteristic_dimension: 6.4783, tortuosity: 1.0065, trap_depth: 0.0, score: 0.2861}
  - name: forest3d-hard-029
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 72
    start: {position: [34.357, 6.929, 17.381], heading: 1.604, pitch: 0.0}
    target: {center: [31.99, 41.297, 9.284], radius: 2.0}
    obstacles:
      - {center: [30.191, 10.178, 1.217], radius: 2.427}
      - {center: [38.228, 17.376, 23.508], radius: 1.696}
      - {center: [25.378, 34.128, 6.28], radius: 1.74}
      - {center: [44.143, 24.995, 14.454], radius: 2.065}
      - {center: [37.254, 26.712, 14.293], radius: 1.975}
      - {center: [18.635, 18.108, 20.716], radius: 1.726}
      - {center: [36.032, 20.238, 1.662], radius: 1.74}
      - {center: [33.518, 33.135, 18.764], radius: 1.887}
      - {center: [38.835, 28.032, 27.531], radius: 1.599}
      - {center: [28.878, 17.071, 22.848], radius: 1.949}
      - {center: [47.696, 32.2, 13.484], radius: 2.879}
      - {center: [27.095, 29.61, 11.536], radius: 2.295}
      - {center: [30.037, 35.938, 0.249], radius: 2.705}
      - {center: [35.803, 39.358, 28.904], radius: 1.564}
      - {center: [24.029, 24.957, 3.996], radius: 1.877}
      - {center: [42.305, 31.712, 5.05], radius: 2.777}
      - {center: [26.574, 27.379, 19.12], radius: 2.038}
      - {center: [45.297, 16.67, 15.437], radius: 2.648}
      - {center: [24.05, 22.2, 11.944], radius: 2.435}
      - {center: [31.733, 16.609, 11.402], radius: 2.261}
      - {center: [42.882, 11.808, 7.735], radius: 2.986}
      - {center: [34.342, 25.913, 21.64], radius: 2.349}
      - {center: [41.242, 30.583, 19.477], radius: 1.591}
      - {center: [32.385, 13.904, 28.352], radius: 2.279}
      - {center: [19.822, 25.006, 18.82], radius: 1.658}
      - {center: [24.908, 10.583, 7.863], radius: 1.853}
      - {center: [23.284, 39.34, 13.71], radius: 2.097}
      - {center: [15.865, 32.319, 12.055], radius: 1.978}
      - {center: [39.909, 20.501, 8.808], radius: 1.992}
      - {center: [21.215, 11.38, 16.983], radius: 2.985}
      - {center: [34.659, 13.208, 18.528], radius: 1.68}
      - {center: [26.977, 40.628, 22.956], radius: 2.819}
      - {center: [40.266, 35.545, 11.119], radius: 1.502}
      - {center: [29.245, 24.129, 27.198], radius: 1.833}
      - {center: [45.17, 13.225, 22.865], radius: 1.686}
    oracle: {waypoints: [[34.357, 6.929, 17.381], [31.25, 12.25, 15.75], [31.25, 17.25, 16.25], [31.75, 19.25, 15.75], [31.99, 41.297, 9.284]], planned_length: 36.497, driven_length: 35.6017, optimal_time: 11.8672, step_limit: 72, oracle_steps: 39, min_clearance: 1.9906, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5237, average_visibility: 6.8124, dispersion: 1.5556, characteristic_dimension: 7.4721, tortuosity: 1.0313, trap_depth: 0.0, score: 0.2765}
  - name: forest3d-hard-030
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 71
    start: {position: [10.593, 44.039, 17.322], heading: -1.718, pitch: 0.0}
    target: {center: [21.613, 10.224, 17.884], radius: 2.0}
    obstacles:
      - {center: [9.696, 28.804, 29.366], radius: 1.617}
      - {center: [20.799, 15.433, 29.533], radius: 2.854}
      - {center: [16.94, 32.977, 17.339], radius: 2.054}
      - {center: [21.772, 16.39, 18.788], radius: 2.725}
      - {center: [16.706, 10.689, 11.889], radius: 2.061}
      - {center: [20.993, 32.447, 25.447], radius: 2.583}
      - {center: [13.946, 41.08, 30.983], radius: 1.798}
      - {center: [7.09, 20.374, 15.908], radius: 1.99}
      - {center: [7.273, 32.991, 22.572], radius: 2.81}
      - {center: [19.452, 22.452, 13.742], radius: 1.581}
      - {center: [13.343, 24.28, 25.209], radius: 2.051}
      - {center: [26.285, 16.767, 5.461], radius: 1.96}
      - {center: [16.524, 28.891, 5.246], radius: 2.233}
      - {center: [25.67, 40.953, 19.187], radius: 2.446}
      - {center: [35.824, 20.324, 19.201], radius: 2.664}
      - {center: [7.529, 12.778, 16.953], radius: 2.16}
      - {center: [17.015, 40.817, 12.792], radius: 2.108}
      - {center: [15.755, 41.32, 21.612], radius: 1.858}
      - {center: [16.541, 12.99, 2.205], radius: 2.675}
      - {center: [21.669, 25.177, 32.844], radius: 1.506}
      - {center: [28.299, 26.575, 22.205], radius: 1.867}
      - {center: [14.462, 18.429, 10.408], radius: 2.549}
      - {center: [14.152, 10.497, 27.138], radius: 2.547}
      - {center: [21.837, 29.319, 11.266], radius: 2.338}
      - {center: [7.381, 36.37, 15.362], radius: 1.731}
      - {center: [14.861, 37.193, 3.297], radius: 1.903}
      - {center: [9.736, 23.837, 5.825], radius: 2.139}
      - {center: [8.167, 17.083, 23.407], radius: 2.505}
      - {center: [20.881, 43.02, 26.881], radius: 2.429}
      - {center: [4.497, 27.756, 12.664], radius: 2.563}
      - {center: [19.746, 22.348, 4.705], radius: 1.65}
      - {center: [24.85, 40.889, 10.598], radius: 1.922}
      - {center: [13.421, 18.303, 31.448], radius: 1.568}
      - {center: [14.459, 32.881, 36.592], radius: 2.627}
      - {center: [31.786, 35.526, 18.666], radius: 2.463}
    oracle: {waypoints: [[10.593, 44.039, 17.322], [12.25, 31.25, 17.25], [17.25, 13.75, 17.25], [20.75, 10.25, 17.75], [21.613, 10.224, 17.884]], planned_length: 36.945, driven_length: 35.3804, optimal_time: 11.7935, step_limit: 71, oracle_steps: 37, min_clearance: 2.7142, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5298, average_visibility: 6.7859, dispersion: 1.8837, characteristic_dimension: 9.6984, tortuosity: 1.0387, trap_depth: 0.0376, score: 0.2521}
  - name: forest3d-hard-031
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 71
    start: {position: [26.355, 6.302, 43.142], heading: 2.146, pitch: 0.0}
    target: {center: [24.147, 41.136, 38.224], radius: 2.0}
    obstacles:
      - {center: [28.701, 30.922, 36.114], radius: 1.536}
      - {center: [14.756, 13.8, 46.271], radius: 2.683}
      - {center: [35.415, 32.012, 46.076], radius: 2.553}
      - {center: [35.876, 19.385, 43.026], radius: 2.243}
      - {center: [27.562, 17.609, 38.379], radius: 2.729}
      - {center: [24.908, 40.656, 49.925], radius: 2.809}
      - {center: [18.494, 35.359, 39.922], radius: 1.615}
      - {center: [14.26, 18.652, 34.494], radius: 2.058}
      - {center: [41.519, 12.237, 33.9], radius: 2.357}
      - {center: [15.449, 26.892, 44.897], radius: 2.278}
      - {center: [14.26, 30.151, 31.123], radius: 2.86}
      - {center: [20.15, 13.257, 30.597], radius: 2.378}
      - {center: [30.045, 11.099, 42.612], radius: 1.658}
      - {center: [23.859, 21.195, 43.885], radius: 1.792}
      - {center: [25.881, 16.515, 27.734], radius: 1.547}
      - {center: [32.021, 38.771, 35.342], radius: 2.958}
      - {center: [11.761, 37.335, 43.716], radius: 2.982}
      - {center: [24.634, 37.125, 29.883], radius: 2.437}
      - {center: [21.949, 30.452, 45.439], radius: 1.686}
      - {center: [38.401, 27.69, 33.468], radius: 1.773}
      - {center: [35.605, 33.219, 29.742], radius: 1.682}
      - {center: [36.01, 13.312, 48.792], radius: 2.616}
      - {center: [20.722, 28.335, 38.181], radius: 2.455}
      - {center: [37.955, 35.393, 40.003], radius: 1.505}
      - {center: [22.69, 24.583, 30.468], radius: 2.734}
      - {center: [36.058, 18.765, 35.446], radius: 2.342}
      - {center: [20.964, 11.948, 38.121], radius: 1.603}
    oracle: {waypoints: [[26.355, 6.302, 43.142], [25.75, 13.75, 43.75], [27.75, 19.25, 43.75], [28.25, 21.25, 42.25], [24.147, 41.136, 38.224]], planned_length: 36.5992, driven_length: 35.3059, optimal_time: 11.7686, step_limit: 71, oracle_steps: 41, min_clearance: 2.3399, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.7697, dispersion: 2.5, characteristic_dimension: 8.7023, tortuosity: 1.0383, trap_depth: 0.0, score: 0.2802}
  - name: forest3d-hard-032
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 72
    start: {position: [29.327, 8.231, 29.448], heading: 2.097, pitch: 0.0}
    target: {center: [26.818, 42.494, 29.0], radius: 2.0}
    obstacles:
      - {center: [36.654, 40.081, 23.494], radius: 2.135}
      - {center: [23.243, 20.842, 23.29], radius: 1.539}
      - {center: [38.162, 17.652, 21.751], radius: 2.498}
      - {center: [31.145, 27.288, 19.232], radius: 1.606}
      - {center: [28.96, 35.508, 18.591], radius: 2.665}
      - {center: [15.516, 26.31, 28.22], radius: 2.328}
      - {center: [19.984, 24.082, 36.51], radius: 2.046}
      - {center: [37.24, 32.424, 20.393], radius: 2.398}
      - {center: [19.842, 20.064, 16.724], radius: 2.836}
      - {center: [26.249, 22.646, 32.128], radius: 2.03}
      - {center: [18.781, 32.265, 19.725], radius: 2.138}
      - {center: [16.139, 11.744, 34.043], radius: 2.68}
      - {center: [37.157, 23.828, 32.962], radius: 2.135}
      - {center: [22.838, 36.509, 41.409], radius: 2.692}
      - {center: [35.263, 37.081, 31.25], radius: 2.882}
      - {center: [30.974, 22.119, 24.784], radius: 1.974}
      - {center: [28.29, 14.357, 18.688], radius: 1.869}
      - {center: [20.744, 14.136, 25.314], radius: 1.951}
      - {center: [14.915, 34.433, 32.553], radius: 1.82}
      - {center: [15.552, 33.473, 42.079], radius: 2.195}
      - {center: [16.529, 16.481, 41.124], radius: 1.956}
      - {center: [26.512, 26.323, 40.357], radius: 2.684}
      - {center: [24.497, 18.206, 38.824], radius: 1.821}
      - {center: [38.707, 15.58, 32.136], radius: 2.665}
      - {center: [40.122, 35.781, 36.808], radius: 1.531}
      - {center: [25.288, 31.795, 27.773], radius: 1.669}
      - {center: [35.494, 13.455, 41.28], radius: 2.42}
      - {center: [33.328, 40.261, 40.88], radius: 2.107}
      - {center: [15.202, 19.573, 33.887], radius: 1.661}
      - {center: [29.219, 14.785, 30.445], radius: 1.939}
    oracle: {waypoints: [[29.327, 8.231, 29.448], [29.25, 13.75, 25.75], [29.25, 16.75, 26.25], [29.25, 20.25, 28.75], [29.75, 22.25, 29.25], [29.75, 24.25, 29.25], [29.25, 33.25, 29.25], [26.818, 42.494, 29.0]], planned_length: 36.6834, driven_length: 35.8427, optimal_time: 11.9476, step_limit: 72, oracle_steps: 51, min_clearance: 1.93, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.7953, dispersion: 1.8153, characteristic_dimension: 6.5526, tortuosity: 1.0677, trap_depth: 0.0, score: 0.3024}
  - name: forest3d-hard-033
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 63
    start: {position: [38.321, 38.004, 26.831], heading: -2.86, pitch: 0.0}
    target: {center: [6.224, 35.632, 33.693], radius: 2.0}
    obstacles:
      - {center: [22.32, 27.889, 36.763], radius: 2.972}
      - {center: [23.987, 23.397, 21.823], radius: 1.861}
      - {center: [11.866, 26.256, 26.451], radius: 2.781}
      - {center: [29.519, 40.72, 22.681], radius: 1.937}
      - {center: [28.006, 40.914, 34.652], radius: 2.068}
      - {center: [34.439, 44.222, 39.836], radius: 2.208}
      - {center: [32.081, 32.023, 29.786], radius: 2.258}
      - {center: [17.279, 47.286, 25.716], radius: 2.142}
      - {center: [15.463, 38.555, 23.856], radius: 2.922}
      - {center: [23.45, 38.926, 20.575], radius: 1.574}
      - {center: [16.972, 37.346, 37.044], radius: 2.374}
      - {center: [8.082, 31.242, 19.254], radius: 1.784}
      - {center: [23.671, 31.5, 18.419], radius: 2.279}
      - {center: [23.173, 45.123, 40.558], radius: 2.366}
      - {center: [28.039, 37.801, 15.153], radius: 2.435}
      - {center: [10.0, 25.958, 37.274], radius: 1.544}
      - {center: [15.073, 28.017, 42.853], radius: 2.454}
      - {center: [10.206, 32.198, 38.654], radius: 1.746}
      - {center: [30.192, 47.088, 17.342], radius: 1.571}
      - {center: [12.224, 46.956, 34.308], radius: 2.154}
      - {center: [8.004, 42.727, 28.022], radius: 1.897}
      - {center: [16.74, 32.07, 30.193], radius: 2.096}
      - {center: [12.119, 45.711, 19.803], radius: 2.744}
      - {center: [35.821, 30.656, 41.3], radius: 2.056}
      - {center: [13.541, 36.511, 45.301], radius: 1.778}
      - {center: [28.538, 24.955, 32.087], radius: 1.54}
      - {center: [21.59, 49.294, 33.517], radius: 2.359}
      - {center: [23.033, 45.9, 20.895], radius: 1.566}
      - {center: [13.618, 43.894, 45.218], radius: 1.924}
      - {center: [32.248, 24.278, 15.611], radius: 2.858}
      - {center: [28.492, 35.338, 40.882], radius: 2.624}
    oracle: {waypoints: [[38.321, 38.004, 26.831], [6.75, 35.75, 33.75], [6.224, 35.632, 33.693]], planned_length: 32.9409, driven_length: 31.2072, optimal_time: 10.4024, step_limit: 63, oracle_steps: 32, min_clearance: 2.5991, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.8411, dispersion: 1.4687, characteristic_dimension: 9.2824, tortuosity: 1.001, trap_depth: 0.0, score: 0.2422}
  - name: forest3d-hard-034
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [7.778, 17.066, 27.758], heading: 0.35, pitch: 0.0}
    target: {center: [36.374, 37.552, 24.949], radius: 2.0}
    obstacles:
      - {center: [24.041, 35.716, 33.803], radius: 2.875}
      - {center: [20.185, 39.224, 24.382], radius: 2.036}
      - {center: [15.089, 33.969, 26.274], radius: 1.821}
      - {center: [16.283, 35.074, 33.799], radius: 1.743}
      - {center: [13.14, 25.117, 22.802], radius: 1.506}
      - {center: [28.686, 31.666, 8.482], radius: 1.948}
      - {center: [17.06, 10.28, 20.723], radius: 1.93}
      - {center: [35.97, 33.315, 34.198], radius: 2.563}
      - {center: [23.27, 15.582, 24.834], radius: 2.111}
      - {center: [36.928, 27.148, 15.486], radius: 2.977}
      - {center: [22.946, 28.141, 30.941], radius: 1.784}
      - {center: [16.342, 18.26, 15.718], radius: 1.598}
      - {center: [35.577, 36.374, 43.155], radius: 1.672}
      - {center: [15.607, 22.886, 38.536], radius: 2.294}
      - {center: [34.459, 17.009, 24.502], radius: 2.465}
      - {center: [23.473, 32.162, 21.71], radius: 2.126}
      - {center: [22.651, 22.842, 18.684], radius: 2.625}
      - {center: [14.144, 27.117, 30.099], radius: 2.055}
      - {center: [20.072, 30.918, 13.167], radius: 1.903}
      - {center: [31.671, 37.546, 14.004], radius: 2.386}
      - {center: [12.914, 24.703, 12.574], radius: 2.15}
      - {center: [30.04, 23.473, 34.422], radius: 1.74}
      - {center: [13.41, 33.412, 18.928], radius: 1.644}
      - {center: [18.103, 12.698, 35.904], radius: 2.371}
      - {center: [6.139, 27.282, 29.63], radius: 2.427}
      - {center: [43.422, 21.88, 23.812], radius: 1.908}
      - {center: [24.815, 20.338, 30.917], radius: 1.681}
      - {center: [39.304, 30.033, 26.226], radius: 2.518}
      - {center: [8.117, 36.651, 25.319], radius: 1.875}
      - {center: [28.1, 42.236, 20.85], radius: 1.956}
      - {center: [28.942, 30.589, 16.177], radius: 2.005}
      - {center: [23.052, 48.162, 22.931], radius: 1.675}
      - {center: [11.978, 29.7, 37.964], radius: 2.308}
      - {center: [21.462, 28.806, 37.511], radius: 1.52}
      - {center: [30.385, 41.052, 37.224], radius: 2.205}
      - {center: [22.177, 38.433, 15.615], radius: 2.901}
      - {center: [25.819, 10.18, 29.932], radius: 2.084}
      - {center: [28.298, 43.811, 28.122], radius: 2.004}
    oracle: {waypoints: [[7.778, 17.066, 27.758], [36.374, 37.552, 24.949]], planned_length: 35.2888, driven_length: 34.3772, optimal_time: 11.4591, step_limit: 69, oracle_steps: 35, min_clearance: 2.9836, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8875, average_visibility: 6.9176, dispersion: 0.8904, characteristic_dimension: 8.1055, tortuosity: 1.0, trap_depth: 0.0, score: 0.2344}
  - name: forest3d-hard-035
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [40.324, 44.27, 21.864], heading: -2.139, pitch: 0.0}
    target: {center: [34.631, 10.222, 18.15], radius: 2.0}
    obstacles:
      - {center: [29.848, 29.06, 11.487], radius: 2.095}
      - {center: [38.398, 16.83, 29.822], radius: 1.82}
      - {center: [24.976, 30.595, 17.884], radius: 1.981}
      - {center: [39.844, 38.813, 8.904], radius: 2.319}
      - {center: [26.593, 14.905, 12.055], radius: 2.881}
      - {center: [48.107, 19.695, 17.684], radius: 1.794}
      - {center: [40.305, 25.429, 32.054], radius: 1.886}
      - {center: [41.104, 22.429, 16.127], radius: 2.37}
      - {center: [31.879, 12.675, 21.895], radius: 2.237}
      - {center: [35.668, 38.581, 26.422], radius: 2.402}
      - {center: [44.742, 34.772, 18.634], radius: 2.817}
      - {center: [33.148, 29.914, 24.666], radius: 2.485}
      - {center: [42.275, 14.98, 9.735], radius: 2.696}
      - {center: [29.514, 27.742, 31.021], radius: 1.566}
      - {center: [29.876, 20.781, 17.884], radius: 2.737}
      - {center: [22.226, 13.544, 26.226], radius: 1.683}
      - {center: [36.033, 21.476, 7.652], radius: 1.924}
      - {center: [28.454, 35.337, 23.216], radius: 1.594}
      - {center: [35.119, 22.637, 23.399], radius: 2.036}
      - {center: [45.98, 37.393, 37.088], radius: 2.146}
      - {center: [46.761, 17.611, 33.978], radius: 2.706}
      - {center: [43.222, 11.097, 18.926], radius: 2.139}
      - {center: [48.924, 37.523, 25.613], radius: 2.108}
      - {center: [47.394, 32.501, 31.058], radius: 1.518}
      - {center: [36.444, 28.683, 5.84], radius: 1.611}
      - {center: [22.364, 26.29, 30.217], radius: 1.958}
      - {center: [23.08, 24.615, 22.061], radius: 1.704}
      - {center: [32.821, 41.18, 12.476], radius: 2.726}
      - {center: [33.978, 14.441, 8.92], radius: 1.735}
      - {center: [41.765, 17.278, 24.018], radius: 1.568}
      - {center: [37.264, 33.881, 33.236], radius: 1.653}
      - {center: [26.204, 19.239, 2.783], radius: 2.804}
    oracle: {waypoints: [[40.324, 44.27, 21.864], [35.25, 17.25, 18.25], [34.631, 10.222, 18.15]], planned_length: 34.7847, driven_length: 33.1504, optimal_time: 11.0501, step_limit: 67, oracle_steps: 34, min_clearance: 2.5998, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.8081, dispersion: 1.5508, characteristic_dimension: 9.5484, tortuosity: 1.0019, trap_depth: 0.0, score: 0.2407}
  - name: forest3d-hard-036
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [12.436, 6.192, 16.755], heading: 1.561, pitch: 0.0}
    target: {center: [14.305, 38.447, 26.38], radius: 2.0}
    obstacles:
      - {center: [26.873, 34.666, 22.203], radius: 2.686}
      - {center: [2.198, 15.492, 5.016], radius: 2.167}
      - {center: [23.299, 16.404, 24.128], radius: 2.523}
      - {center: [8.644, 27.377, 18.023], radius: 2.904}
      - {center: [7.251, 18.073, 30.069], radius: 2.007}
      - {center: [11.294, 12.545, 24.672], radius: 1.669}
      - {center: [14.814, 25.661, 25.921], radius: 2.592}
      - {center: [2.846, 22.543, 13.404], radius: 2.726}
      - {center: [15.554, 15.391, 14.56], radius: 2.462}
      - {center: [5.371, 15.289, 11.305], radius: 1.794}
      - {center: [16.547, 25.137, 13.182], radius: 1.766}
      - {center: [0.431, 12.881, 20.315], radius: 1.87}
      - {center: [26.278, 26.342, 22.374], radius: 2.615}
      - {center: [22.539, 28.275, 39.711], radius: 2.135}
      - {center: [8.706, 39.246, 11.285], radius: 1.603}
      - {center: [7.292, 32.076, 35.943], radius: 1.884}
      - {center: [11.328, 38.235, 20.348], radius: 2.681}
      - {center: [20.477, 21.03, 37.345], radius: 2.57}
      - {center: [21.021, 37.598, 15.116], radius: 2.004}
      - {center: [24.916, 29.915, 14.296], radius: 2.466}
      - {center: [6.808, 35.621, 27.586], radius: 1.742}
      - {center: [11.647, 32.037, 11.043], radius: 1.833}
      - {center: [17.938, 30.24, 19.056], radius: 1.808}
      - {center: [27.76, 11.749, 12.686], radius: 2.379}
      - {center: [11.418, 23.237, 8.622], radius: 1.724}
      - {center: [22.486, 30.004, 30.185], radius: 1.941}
      - {center: [17.108, 10.339, 21.839], radius: 1.616}
      - {center: [19.793, 13.93, 7.059], radius: 2.537}
      - {center: [3.809, 36.095, 13.957], radius: 1.786}
      - {center: [12.67, 14.853, 33.97], radius: 2.179}
      - {center: [16.334, 7.844, 27.691], radius: 1.561}
      - {center: [11.499, 15.432, 6.242], radius: 2.83}
      - {center: [4.084, 26.553, 6.334], radius: 2.078}
    oracle: {waypoints: [[12.436, 6.192, 16.755], [14.25, 21.25, 20.75], [14.25, 27.25, 20.75], [14.305, 38.447, 26.38]], planned_length: 34.2171, driven_length: 33.3448, optimal_time: 11.1149, step_limit: 67, oracle_steps: 37, min_clearance: 1.972, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.8028, dispersion: 1.4976, characteristic_dimension: 8.1091, tortuosity: 1.015, trap_depth: 0.018, score: 0.2643}
  - name: forest3d-hard-037
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 70
    start: {position: [42.439, 9.903, 25.247], heading: 2.753, pitch: 0.0}
    target: {center: [7.82, 10.964, 26.332], radius: 2.0}
    obstacles:
      - {center: [33.9, 20.663, 29.533], radius: 2.775}
      - {center: [19.186, 12.697, 23.038], radius: 2.216}
      - {center: [10.367, 4.759, 11.188], radius: 1.712}
      - {center: [14.881, 9.971, 35.736], radius: 1.815}
      - {center: [23.741, 13.867, 29.703], radius: 2.355}
      - {center: [37.607, 13.61, 40.442], radius: 2.373}
      - {center: [36.735, 0.515, 34.134], radius: 1.517}
      - {center: [20.362, 19.082, 36.057], radius: 1.915}
      - {center: [14.632, 1.995, 16.687], radius: 1.973}
      - {center: [29.504, 23.166, 19.381], radius: 1.863}
      - {center: [26.153, 17.615, 15.556], radius: 2.346}
      - {center: [21.019, 0.275, 34.454], radius: 1.556}
      - {center: [36.517, 11.835, 29.973], radius: 2.927}
      - {center: [34.064, 1.063, 26.671], radius: 2.585}
      - {center: [36.354, 4.402, 20.041], radius: 2.019}
      - {center: [25.094, 9.619, 17.764], radius: 2.726}
      - {center: [28.56, 7.933, 9.191], radius: 1.553}
      - {center: [26.358, 5.621, 36.084], radius: 2.966}
      - {center: [28.249, 11.674, 42.42], radius: 2.471}
      - {center: [23.588, 0.297, 20.258], radius: 2.155}
      - {center: [29.684, 19.163, 36.141], radius: 1.616}
      - {center: [12.503, 11.23, 12.532], radius: 1.655}
      - {center: [19.455, 23.439, 24.439], radius: 2.035}
      - {center: [19.12, 19.881, 18.074], radius: 2.01}
      - {center: [11.765, 17.584, 34.761], radius: 2.023}
      - {center: [11.611, 27.166, 23.773], radius: 2.153}
      - {center: [26.781, 16.921, 24.178], radius: 1.535}
      - {center: [32.838, 1.201, 14.23], radius: 1.654}
      - {center: [15.486, 13.019, 42.8], radius: 2.851}
      - {center: [25.875, 5.246, 27.219], radius: 2.195}
      - {center: [38.378, 27.94, 22.271], radius: 1.567}
      - {center: [12.71, 7.454, 25.866], radius: 2.101}
      - {center: [37.132, 15.458, 17.074], radius: 2.569}
    oracle: {waypoints: [[42.439, 9.903, 25.247], [35.25, 9.75, 24.75], [21.25, 9.75, 26.25], [19.75, 9.75, 26.75], [17.75, 9.75, 26.75], [13.75, 12.25, 26.25], [10.25, 11.75, 26.25], [7.82, 10.964, 26.332]], planned_length: 35.7033, driven_length: 34.6776, optimal_time: 11.5592, step_limit: 70, oracle_steps: 39, min_clearance: 2.3945, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5141, average_visibility: 6.7465, dispersion: 1.8148, characteristic_dimension: 8.3503, tortuosity: 1.0303, trap_depth: 0.0, score: 0.2703}
  - name: forest3d-hard-038
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 62
    start: {position: [33.923, 14.844, 34.952], heading: 1.83, pitch: 0.0}
    target: {center: [13.974, 38.657, 29.593], radius: 2.0}
    obstacles:
      - {center: [39.246, 27.804, 35.409], radius: 2.572}
      - {center: [19.923, 32.257, 42.662], radius: 2.437}
      - {center: [14.535, 25.216, 45.239], radius: 2.461}
      - {center: [33.344, 23.037, 18.936], radius: 1.776}
      - {center: [30.568, 24.762, 41.203], radius: 1.558}
      - {center: [38.144, 29.857, 43.805], radius: 2.429}
      - {center: [19.734, 18.029, 40.029], radius: 2.836}
      - {center: [12.949, 26.278, 32.397], radius: 1.597}
      - {center: [27.243, 14.115, 22.503], radius: 2.523}
      - {center: [33.452, 37.225, 41.442], radius: 2.59}
      - {center: [26.107, 25.688, 29.28], radius: 2.777}
      - {center: [20.921, 16.648, 49.396], radius: 1.601}
      - {center: [12.762, 36.337, 41.349], radius: 2.417}
      - {center: [38.036, 23.031, 29.605], radius: 1.649}
      - {center: [31.415, 33.207, 23.219], radius: 1.972}
      - {center: [21.644, 11.595, 32.421], radius: 2.706}
      - {center: [27.139, 44.825, 29.43], radius: 1.721}
      - {center: [20.334, 6.759, 24.2], radius: 2.093}
      - {center: [21.607, 37.342, 37.004], radius: 1.517}
      - {center: [23.506, 36.346, 19.755], radius: 2.405}
      - {center: [17.089, 29.956, 23.907], radius: 2.965}
      - {center: [31.508, 34.664, 30.65], radius: 2.469}
      - {center: [23.259, 31.575, 34.954], radius: 1.703}
      - {center: [25.559, 29.218, 18.435], radius: 2.079}
      - {center: [10.601, 32.88, 32.554], radius: 2.166}
      - {center: [6.661, 30.967, 44.487], radius: 2.168}
      - {center: [13.681, 16.727, 29.402], radius: 1.89}
      - {center: [20.115, 38.034, 30.844], radius: 1.797}
      - {center: [32.728, 19.402, 25.094], radius: 2.373}
      - {center: [17.865, 21.595, 22.024], radius: 2.123}
      - {center: [9.784, 18.629, 22.699], radius: 1.761}
      - {center: [8.542, 27.198, 22.603], radius: 1.862}
      - {center: [13.043, 20.979, 35.946], radius: 1.757}
      - {center: [24.673, 23.08, 46.945], radius: 2.05}
      - {center: [10.092, 28.339, 38.711], radius: 1.888}
    oracle: {waypoints: [[33.923, 14.844, 34.952], [23.75, 24.75, 34.25], [13.75, 38.25, 29.75], [13.974, 38.657, 29.593]], planned_length: 32.0995, driven_length: 30.6393, optimal_time: 10.2131, step_limit: 62, oracle_steps: 32, min_clearance: 2.5388, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5613, average_visibility: 6.8435, dispersion: 1.5231, characteristic_dimension: 8.0738, tortuosity: 1.0183, trap_depth: 0.0, score: 0.2627}
  - name: forest3d-hard-039
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 68
    start: {position: [42.674, 10.131, 33.785], heading: 1.314, pitch: 0.0}
    target: {center: [35.381, 39.694, 43.429], radius: 2.0}
    obstacles:
      - {center: [27.828, 16.868, 45.909], radius: 2.193}
      - {center: [32.976, 12.73, 49.696], radius: 1.536}
      - {center: [44.715, 14.063, 49.279], radius: 2.211}
      - {center: [44.192, 17.385, 36.883], radius: 1.651}
      - {center: [25.012, 35.902, 36.439], radius: 1.967}
      - {center: [27.304, 18.443, 28.895], radius: 1.548}
      - {center: [38.062, 26.057, 25.891], radius: 1.973}
      - {center: [37.591, 17.94, 37.476], radius: 1.563}
      - {center: [39.162, 33.936, 36.456], radius: 1.863}
      - {center: [48.706, 23.644, 43.486], radius: 2.181}
      - {center: [39.079, 10.632, 44.964], radius: 2.672}
      - {center: [27.206, 36.363, 28.496], radius: 2.142}
      - {center: [37.906, 30.58, 44.144], radius: 2.145}
      - {center: [37.125, 23.782, 34.102], radius: 1.94}
      - {center: [45.318, 34.768, 29.529], radius: 1.949}
      - {center: [29.414, 11.663, 32.832], radius: 2.97}
      - {center: [41.444, 42.557, 32.548], radius: 2.073}
      - {center: [39.662, 16.754, 26.772], radius: 2.693}
      - {center: [31.914, 11.597, 42.029], radius: 1.836}
      - {center: [38.431, 36.194, 49.115], radius: 1.68}
      - {center: [40.643, 22.93, 45.987], radius: 2.824}
      - {center: [48.733, 41.289, 40.654], radius: 2.609}
      - {center: [48.734, 23.618, 26.624], radius: 1.647}
      - {center: [27.345, 19.418, 38.125], radius: 1.957}
      - {center: [25.645, 27.311, 31.026], radius: 1.824}
      - {center: [44.649, 27.835, 33.708], radius: 1.507}
      - {center: [29.585, 25.845, 25.178], radius: 1.657}
      - {center: [30.879, 24.761, 43.015], radius: 2.333}
    oracle: {waypoints: [[42.674, 10.131, 33.785], [40.75, 18.25, 34.25], [40.75, 20.75, 36.25], [37.75, 23.75, 39.25], [36.25, 31.75, 39.75], [35.381, 39.694, 43.429]], planned_length: 33.7068, driven_length: 33.5538, optimal_time: 11.1846, step_limit: 68, oracle_steps: 43, min_clearance: 2.1456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5124, average_visibility: 6.7979, dispersion: 1.902, characteristic_dimension: 7.4023, tortuosity: 1.0553, trap_depth: 0.0, score: 0.2891}
  - name: forest3d-hard-040
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 73
    start: {position: [12.859, 40.889, 18.93], heading: -0.76, pitch: 0.0}
    target: {center: [27.669, 9.273, 11.954], radius: 2.0}
    obstacles:
      - {center: [11.124, 36.859, 8.627], radius: 2.256}
      - {center: [22.794, 41.544, 11.915], radius: 2.708}
      - {center: [32.609, 12.747, 18.674], radius: 1.791}
      - {center: [33.613, 27.208, 12.969], radius: 2.651}
      - {center: [40.303, 19.439, 19.929], radius: 2.119}
      - {center: [25.368, 17.521, 7.195], radius: 2.052}
      - {center: [15.783, 15.028, 8.992], radius: 2.2}
      - {center: [20.178, 12.911, 29.644], radius: 2.995}
      - {center: [23.096, 35.611, 24.458], radius: 1.729}
      - {center: [17.984, 23.764, 4.512], radius: 2.032}
      - {center: [19.415, 30.447, 30.139], radius: 1.556}
      - {center: [10.436, 31.053, 14.348], radius: 1.652}
      - {center: [2.859, 31.224, 18.872], radius: 2.728}
      - {center: [21.324, 32.0, 16.399], radius: 1.755}
      - {center: [23.811, 32.841, 2.553], radius: 1.863}
      - {center: [31.997, 36.302, 18.071], radius: 2.703}
      - {center: [25.059, 25.223, 8.022], radius: 1.996}
      - {center: [11.027, 27.634, 6.621], radius: 2.622}
      - {center: [19.634, 9.396, 5.321], radius: 1.637}
      - {center: [19.416, 28.151, 22.681], radius: 1.976}
      - {center: [13.414, 8.011, 9.971], radius: 1.991}
      - {center: [25.537, 20.835, 13.887], radius: 1.812}
      - {center: [15.328, 14.555, 21.678], radius: 2.546}
      - {center: [18.171, 39.512, 5.406], radius: 1.602}
      - {center: [18.617, 24.777, 13.633], radius: 1.999}
      - {center: [30.464, 19.962, 19.959], radius: 1.978}
      - {center: [17.381, 9.657, 16.217], radius: 1.968}
      - {center: [32.821, 16.328, 7.947], radius: 1.861}
      - {center: [6.4, 21.582, 16.893], radius: 2.203}
      - {center: [13.907, 22.237, 33.377], radius: 2.715}
      - {center: [13.119, 30.699, 25.646], radius: 1.83}
      - {center: [29.756, 40.741, 26.107], radius: 2.861}
      - {center: [2.042, 30.766, 9.949], radius: 2.635}
      - {center: [23.888, 11.282, 9.673], radius: 1.514}
      - {center: [30.297, 13.422, 26.127], radius: 2.919}
      - {center: [23.613, 19.48, 23.621], radius: 2.786}
      - {center: [10.199, 20.33, 23.526], radius: 2.112}
    oracle: {waypoints: [[12.859, 40.889, 18.93], [15.75, 22.75, 16.75], [26.25, 12.25, 13.25], [27.669, 9.273, 11.954]], planned_length: 37.2964, driven_length: 36.2378, optimal_time: 12.0793, step_limit: 73, oracle_steps: 39, min_clearance: 2.4456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5156, average_visibility: 6.9111, dispersion: 1.2759, characteristic_dimension: 9.6007, tortuosity: 1.0476, trap_depth: 0.0, score: 0.2388}
  - name: forest3d-hard-041
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [17.175, 11.269, 37.643], heading: 0.855, pitch: 0.0}
    target: {center: [40.948, 34.247, 28.327], radius: 2.0}
    obstacles:
      - {center: [37.487, 39.034, 41.33], radius: 2.159}
      - {center: [31.653, 21.281, 46.894], radius: 1.904}
      - {center: [37.372, 30.833, 24.539], radius: 2.477}
      - {center: [39.845, 24.781, 45.818], radius: 2.539}
      - {center: [37.573, 20.679, 34.609], radius: 2.506}
      - {center: [30.069, 28.936, 38.846], radius: 1.559}
      - {center: [24.374, 22.904, 21.415], radius: 1.973}
      - {center: [25.897, 15.994, 43.41], radius: 2.557}
      - {center: [33.217, 25.533, 17.986], radius: 1.944}
      - {center: [20.147, 21.724, 46.894], radius: 2.404}
      - {center: [25.661, 18.642, 28.508], radius: 2.554}
      - {center: [49.416, 20.639, 24.387], radius: 2.436}
      - {center: [45.704, 13.389, 27.878], radius: 1.893}
      - {center: [38.221, 15.514, 40.554], radius: 2.206}
      - {center: [15.005, 20.834, 37.469], radius: 1.969}
      - {center: [39.357, 7.871, 30.838], radius: 2.649}
      - {center: [22.955, 38.645, 30.291], radius: 2.533}
      - {center: [10.695, 29.157, 37.167], radius: 1.804}
      - {center: [27.584, 9.784, 34.693], radius: 2.047}
      - {center: [31.635, 14.544, 24.134], radius: 2.369}
      - {center: [28.21, 16.93, 35.743], radius: 1.874}
      - {center: [13.297, 26.011, 32.15], radius: 1.558}
      - {center: [29.739, 33.285, 25.242], radius: 2.234}
      - {center: [21.883, 28.694, 30.396], radius: 1.801}
      - {center: [29.767, 8.582, 43.532], radius: 2.664}
      - {center: [36.454, 29.352, 35.291], radius: 1.671}
      - {center: [36.902, 20.937, 25.593], radius: 2.468}
      - {center: [23.086, 22.849, 39.199], radius: 2.097}
      - {center: [28.784, 44.879, 31.427], radius: 1.51}
      - {center: [17.599, 28.887, 39.018], radius: 2.213}
      - {center: [33.704, 30.248, 45.102], radius: 2.309}
      - {center: [43.449, 24.775, 22.485], radius: 2.017}
      - {center: [16.933, 15.063, 28.255], radius: 1.668}
      - {center: [34.45, 36.424, 35.444], radius: 1.521}
      - {center: [19.699, 12.907, 19.323], radius: 2.191}
      - {center: [46.739, 19.379, 33.629], radius: 1.839}
    oracle: {waypoints: [[17.175, 11.269, 37.643], [33.75, 28.25, 29.75], [37.75, 32.25, 29.75], [40.948, 34.247, 28.327]], planned_length: 34.6944, driven_length: 33.0919, optimal_time: 11.0306, step_limit: 67, oracle_steps: 36, min_clearance: 2.2103, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.8262, dispersion: 1.3286, characteristic_dimension: 7.5884, tortuosity: 1.01, trap_depth: 0.0, score: 0.2668}
  - name: forest3d-hard-042
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 67
    start: {position: [10.949, 14.305, 18.44], heading: 0.874, pitch: 0.0}
    target: {center: [29.807, 40.324, 29.836], radius: 2.0}
    obstacles:
      - {center: [33.326, 35.675, 16.2], radius: 2.963}
      - {center: [24.457, 24.026, 10.563], radius: 2.635}
      - {center: [16.169, 15.209, 21.292], radius: 1.572}
      - {center: [23.666, 15.485, 9.779], radius: 2.029}
      - {center: [14.113, 26.309, 26.573], radius: 2.328}
      - {center: [30.751, 36.061, 24.818], radius: 2.177}
      - {center: [18.437, 14.631, 34.879], radius: 2.076}
      - {center: [20.72, 21.052, 23.022], radius: 1.869}
      - {center: [19.354, 41.911, 26.914], radius: 1.733}
      - {center: [11.775, 34.317, 32.154], radius: 2.662}
      - {center: [6.098, 25.914, 14.645], radius: 2.425}
      - {center: [16.753, 25.384, 14.264], radius: 2.329}
      - {center: [16.717, 42.15, 37.135], radius: 2.304}
      - {center: [27.128, 27.353, 23.794], radius: 2.551}
      - {center: [29.856, 20.705, 19.472], radius: 2.633}
      - {center: [26.591, 32.682, 33.341], radius: 2.179}
      - {center: [19.662, 33.654, 34.499], radius: 1.713}
      - {center: [20.376, 36.685, 13.202], radius: 1.573}
      - {center: [16.687, 33.844, 24.716], radius: 2.355}
      - {center: [13.119, 26.682, 36.256], radius: 1.622}
      - {center: [34.314, 27.015, 32.676], radius: 2.416}
      - {center: [24.18, 20.344, 33.822], radius: 2.85}
      - {center: [2.85, 25.71, 34.471], radius: 2.291}
      - {center: [23.912, 31.057, 13.781], radius: 1.884}
      - {center: [16.06, 43.789, 17.038], radius: 1.976}
      - {center: [8.836, 18.556, 24.505], radius: 2.233}
      - {center: [29.337, 15.992, 26.629], radius: 1.75}
      - {center: [22.952, 31.412, 40.507], radius: 1.702}
      - {center: [23.862, 41.435, 19.354], radius: 2.054}
      - {center: [3.145, 24.754, 23.014], radius: 2.236}
      - {center: [11.368, 20.338, 34.259], radius: 2.218}
      - {center: [22.065, 7.455, 30.276], radius: 2.439}
      - {center: [11.032, 37.667, 38.657], radius: 1.544}
      - {center: [39.866, 32.095, 24.064], radius: 2.494}
      - {center: [8.692, 34.084, 15.295], radius: 2.582}
    oracle: {waypoints: [[10.949, 14.305, 18.44], [13.25, 18.25, 20.75], [25.75, 35.25, 29.25], [29.807, 40.324, 29.836]], planned_length: 34.3895, driven_length: 33.4528, optimal_time: 11.1509, step_limit: 67, oracle_steps: 37, min_clearance: 2.4976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5069, average_visibility: 6.7918, dispersion: 1.9664, characteristic_dimension: 9.0635, tortuosity: 1.0086, trap_depth: 0.0, score: 0.2583}
  - name: forest3d-hard-043
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 68
    start: {position: [18.006, 16.752, 26.254], heading: 0.635, pitch: 0.0}
    target: {center: [37.557, 43.723, 33.205], radius: 2.0}
    obstacles:
      - {center: [28.522, 20.912, 34.173], radius: 2.964}
      - {center: [29.71, 39.569, 40.34], radius: 2.004}
      - {center: [30.931, 46.66, 28.452], radius: 2.567}
      - {center: [27.329, 19.377, 44.637], radius: 1.526}
      - {center: [28.953, 33.512, 24.692], radius: 2.687}
      - {center: [23.571, 44.432, 40.927], radius: 2.761}
      - {center: [21.155, 29.645, 17.503], radius: 1.846}
      - {center: [41.89, 32.576, 34.648], radius: 2.158}
      - {center: [41.944, 38.039, 26.594], radius: 2.866}
      - {center: [33.26, 27.463, 30.886], radius: 2.243}
      - {center: [22.476, 31.236, 38.69], radius: 2.331}
      - {center: [22.864, 24.494, 40.406], radius: 1.525}
      - {center: [15.672, 27.361, 23.403], radius: 2.949}
      - {center: [35.769, 40.954, 17.325], radius: 2.969}
      - {center: [36.327, 24.126, 40.571], radius: 1.777}
      - {center: [41.198, 26.895, 29.965], radius: 1.534}
      - {center: [12.895, 39.171, 34.992], radius: 2.077}
      - {center: [25.292, 17.057, 27.016], radius: 2.233}
      - {center: [17.857, 20.233, 34.345], radius: 2.813}
      - {center: [22.453, 47.154, 30.842], radius: 2.084}
      - {center: [30.014, 32.547, 41.967], radius: 1.786}
      - {center: [42.466, 21.925, 22.182], radius: 1.724}
      - {center: [37.011, 29.173, 45.388], radius: 2.215}
      - {center: [22.506, 26.732, 29.696], radius: 2.878}
      - {center: [31.368, 48.152, 21.266], radius: 1.505}
      - {center: [18.421, 35.113, 25.167], radius: 2.009}
      - {center: [33.438, 19.804, 24.543], radius: 2.867}
      - {center: [22.033, 38.865, 34.44], radius: 2.762}
      - {center: [23.274, 37.932, 16.719], radius: 2.921}
      - {center: [28.296, 23.296, 18.65], radius: 2.032}
      - {center: [25.376, 41.12, 25.624], radius: 2.746}
      - {center: [11.09, 26.168, 37.357], radius: 2.283}
      - {center: [41.822, 29.781, 22.279], radius: 2.435}
      - {center: [30.537, 12.276, 30.355], radius: 2.388}
    oracle: {waypoints: [[18.006, 16.752, 26.254], [26.25, 24.25, 26.25], [29.75, 30.25, 29.25], [37.557, 43.723, 33.205]], planned_length: 34.776, driven_length: 33.8753, optimal_time: 11.2918, step_limit: 68, oracle_steps: 36, min_clearance: 2.4199, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.7536, dispersion: 2.0615, characteristic_dimension: 9.5814, tortuosity: 1.0219, trap_depth: 0.0, score: 0.2555}
  - name: forest3d-hard-044
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 63
    start: {position: [6.015, 37.168, 37.382], heading: -1.774, pitch: 0.0}
    target: {center: [7.605, 7.111, 42.457], radius: 2.0}
    obstacles:
      - {center: [0.848, 11.436, 39.208], radius: 2.083}
      - {center: [9.369, 13.68, 40.119], radius: 1.666}
      - {center: [10.487, 16.598, 30.263], radius: 2.83}
      - {center: [13.569, 32.552, 43.167], radius: 2.157}
      - {center: [12.976, 23.823, 34.892], radius: 2.455}
      - {center: [3.284, 32.728, 45.001], radius: 1.907}
      - {center: [3.215, 11.931, 28.093], radius: 2.288}
      - {center: [10.207, 24.511, 45.279], radius: 2.132}
      - {center: [20.526, 19.056, 37.299], radius: 2.11}
      - {center: [14.461, 30.56, 26.589], radius: 1.882}
      - {center: [1.696, 22.148, 42.109], radius: 2.316}
      - {center: [5.616, 30.628, 26.82], radius: 2.453}
      - {center: [14.81, 10.017, 44.44], radius: 1.866}
      - {center: [19.18, 22.03, 48.814], radius: 1.636}
      - {center: [17.161, 10.908, 37.131], radius: 1.611}
      - {center: [7.597, 30.222, 38.981], radius: 2.102}
      - {center: [3.656, 22.51, 33.082], radius: 2.239}
      - {center: [12.842, 7.307, 29.53], radius: 1.631}
      - {center: [14.74, 18.698, 42.245], radius: 1.924}
      - {center: [22.298, 12.77, 32.238], radius: 2.423}
      - {center: [18.57, 23.757, 28.103], radius: 1.849}
      - {center: [8.258, 10.384, 49.435], radius: 2.457}
    oracle: {waypoints: [[6.015, 37.168, 37.382], [3.25, 31.25, 37.25], [3.25, 28.25, 37.25], [5.25, 20.75, 38.75], [5.25, 13.25, 39.25], [5.25, 11.75, 40.75], [7.605, 7.111, 42.457]], planned_length: 32.5525, driven_length: 31.3784, optimal_time: 10.4595, step_limit: 63, oracle_steps: 36, min_clearance: 2.2834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.512, average_visibility: 6.4846, dispersion: 2.803, characteristic_dimension: 5.3128, tortuosity: 1.0665, trap_depth: 0.0, score: 0.3487}
  - name: forest3d-hard-045
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 74
    start: {position: [41.896, 19.698, 7.088], heading: 3.138, pitch: 0.0}
    target: {center: [8.363, 25.759, 10.635], radius: 2.0}
    obstacles:
      - {center: [23.567, 37.806, 16.836], radius: 2.078}
      - {center: [33.884, 20.121, 0.545], radius: 2.742}
      - {center: [18.993, 9.727, 8.977], radius: 1.958}
      - {center: [38.887, 25.27, 17.5], radius: 2.123}
      - {center: [32.07, 11.469, 16.731], radius: 2.745}
      - {center: [34.497, 30.709, 9.975], radius: 2.394}
      - {center: [12.623, 17.06, 2.461], radius: 2.584}
      - {center: [21.87, 25.799, 3.047], radius: 1.645}
      - {center: [30.072, 31.059, 18.051], radius: 2.823}
      - {center: [12.247, 24.901, 16.39], radius: 2.061}
      - {center: [10.194, 11.028, 11.745], radius: 1.571}
      - {center: [17.241, 16.355, 15.644], radius: 1.637}
      - {center: [41.065, 34.365, 13.605], radius: 1.739}
      - {center: [18.826, 33.044, 3.368], radius: 2.548}
      - {center: [15.024, 27.025, 23.791], radius: 2.56}
      - {center: [30.111, 20.939, 8.298], radius: 2.38}
      - {center: [30.013, 15.55, 25.345], radius: 2.317}
      - {center: [19.576, 30.687, 16.459], radius: 1.612}
      - {center: [12.076, 26.278, 6.667], radius: 2.238}
      - {center: [13.025, 18.41, 22.851], radius: 1.635}
      - {center: [30.323, 13.444, 4.054], radius: 1.664}
      - {center: [31.116, 5.731, 3.618], radius: 2.512}
      - {center: [20.231, 13.363, 2.29], radius: 2.307}
      - {center: [16.33, 42.186, 17.605], radius: 1.688}
      - {center: [25.417, 23.95, 22.102], radius: 2.685}
      - {center: [17.701, 27.708, 10.446], radius: 1.514}
      - {center: [19.095, 20.917, 9.97], radius: 1.801}
      - {center: [21.764, 5.843, 3.419], radius: 1.825}
      - {center: [24.356, 25.791, 13.635], radius: 1.511}
    oracle: {waypoints: [[41.896, 19.698, 7.088], [31.75, 25.75, 7.25], [19.25, 25.75, 7.25], [18.25, 25.25, 7.25], [17.75, 25.25, 7.25], [17.25, 24.75, 7.75], [16.75, 24.25, 8.25], [14.25, 24.25, 10.75], [11.75, 24.75, 11.25], [8.363, 25.759, 10.635]], planned_length: 37.3859, driven_length: 36.5194, optimal_time: 12.1731, step_limit: 74, oracle_steps: 48, min_clearance: 2.1107, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4926, average_visibility: 6.6972, dispersion: 2.3885, characteristic_dimension: 6.1028, tortuosity: 1.0912, trap_depth: 0.0, score: 0.3271}
  - name: forest3d-hard-046
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [25.881, 38.683, 32.61], heading: -1.458, pitch: 0.0}
    target: {center: [43.692, 10.941, 40.12], radius: 2.0}
    obstacles:
      - {center: [41.421, 42.046, 34.139], radius: 1.931}
      - {center: [43.459, 11.331, 26.194], radius: 2.044}
      - {center: [22.802, 26.571, 48.612], radius: 2.221}
      - {center: [44.11, 25.801, 37.444], radius: 2.555}
      - {center: [35.745, 29.606, 22.427], radius: 1.957}
      - {center: [34.32, 30.141, 37.37], radius: 2.581}
      - {center: [45.731, 24.033, 47.13], radius: 1.765}
      - {center: [30.431, 29.731, 28.6], radius: 2.7}
      - {center: [31.769, 17.484, 38.286], radius: 1.828}
      - {center: [19.358, 16.741, 29.097], radius: 2.127}
      - {center: [40.219, 17.505, 34.984], radius: 2.185}
      - {center: [18.742, 29.095, 42.043], radius: 2.376}
      - {center: [39.377, 42.438, 41.357], radius: 1.536}
      - {center: [48.826, 17.769, 32.485], radius: 2.289}
      - {center: [36.799, 20.541, 23.305], radius: 2.606}
      - {center: [48.295, 30.258, 42.56], radius: 2.099}
      - {center: [31.16, 11.271, 49.032], radius: 2.888}
      - {center: [40.143, 29.942, 43.407], radius: 1.917}
      - {center: [24.525, 19.971, 39.863], radius: 1.641}
      - {center: [36.037, 37.999, 26.232], radius: 1.535}
      - {center: [42.828, 35.582, 29.093], radius: 2.396}
      - {center: [28.226, 17.724, 30.434], radius: 2.823}
      - {center: [32.337, 17.866, 44.683], radius: 1.576}
      - {center: [25.381, 34.062, 37.946], radius: 2.31}
      - {center: [29.765, 33.084, 46.02], radius: 2.906}
      - {center: [44.129, 23.702, 20.16], radius: 1.688}
      - {center: [31.847, 9.098, 30.784], radius: 2.104}
      - {center: [47.726, 16.909, 22.622], radius: 1.999}
      - {center: [38.36, 10.241, 38.979], radius: 1.517}
      - {center: [44.778, 16.397, 47.816], radius: 2.49}
      - {center: [30.293, 24.021, 39.993], radius: 2.087}
      - {center: [25.674, 28.547, 21.595], radius: 2.534}
      - {center: [43.654, 26.975, 26.852], radius: 2.296}
      - {center: [34.297, 21.953, 33.135], radius: 1.576}
      - {center: [37.883, 25.631, 49.871], radius: 2.532}
    oracle: {waypoints: [[25.881, 38.683, 32.61], [31.25, 26.75, 34.75], [38.75, 19.25, 40.25], [43.692, 10.941, 40.12]], planned_length: 34.8753, driven_length: 34.1845, optimal_time: 11.3948, step_limit: 69, oracle_steps: 38, min_clearance: 2.1052, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.7169, dispersion: 2.1891, characteristic_dimension: 8.3469, tortuosity: 1.0314, trap_depth: 0.0, score: 0.2793}
  - name: forest3d-hard-047
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 69
    start: {position: [31.006, 41.858, 35.68], heading: -1.252, pitch: 0.0}
    target: {center: [43.688, 10.308, 38.016], radius: 2.0}
    obstacles:
      - {center: [47.209, 22.692, 48.202], radius: 1.823}
      - {center: [43.14, 18.781, 42.066], radius: 2.586}
      - {center: [42.523, 27.998, 44.84], radius: 1.601}
      - {center: [19.975, 32.891, 40.824], radius: 2.409}
      - {center: [40.51, 26.743, 20.555], radius: 2.939}
      - {center: [27.789, 26.806, 47.72], radius: 2.822}
      - {center: [36.535, 13.106, 38.009], radius: 2.968}
      - {center: [31.425, 7.584, 32.891], radius: 2.948}
      - {center: [32.492, 32.435, 24.829], radius: 2.149}
      - {center: [44.567, 16.491, 28.079], radius: 1.537}
      - {center: [38.256, 22.828, 47.492], radius: 2.26}
      - {center: [36.544, 32.163, 48.576], radius: 1.952}
      - {center: [46.484, 28.531, 38.383], radius: 2.118}
      - {center: [38.116, 15.641, 30.521], radius: 1.844}
      - {center: [25.039, 18.953, 39.528], radius: 1.65}
      - {center: [29.639, 29.569, 33.469], radius: 2.844}
      - {center: [23.989, 11.285, 35.156], radius: 2.643}
      - {center: [44.632, 30.376, 28.548], radius: 2.146}
      - {center: [44.808, 38.704, 34.196], radius: 2.524}
      - {center: [31.021, 36.818, 40.253], radius: 1.899}
      - {center: [41.519, 13.769, 47.931], radius: 1.85}
      - {center: [31.756, 18.206, 25.875], radius: 1.921}
      - {center: [49.66, 23.158, 32.325], radius: 1.706}
      - {center: [39.836, 22.832, 34.406], radius: 1.783}
      - {center: [27.126, 35.919, 49.591], radius: 2.277}
      - {center: [38.44, 39.421, 23.935], radius: 2.296}
      - {center: [35.187, 28.336, 40.523], radius: 2.023}
      - {center: [22.717, 24.762, 36.227], radius: 2.181}
      - {center: [38.223, 14.075, 22.068], radius: 2.385}
      - {center: [42.419, 39.716, 45.416], radius: 2.029}
    oracle: {waypoints: [[31.006, 41.858, 35.68], [35.75, 26.25, 35.75], [35.75, 21.75, 35.75], [37.75, 19.75, 37.75], [43.75, 13.75, 38.25], [43.688, 10.308, 38.016]], planned_length: 36.2278, driven_length: 34.4531, optimal_time: 11.4844, step_limit: 69, oracle_steps: 43, min_clearance: 1.9695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5184, average_visibility: 6.6796, dispersion: 2.2831, characteristic_dimension: 9.5356, tortuosity: 1.0629, trap_depth: 0.0, score: 0.2685}
  - name: forest3d-hard-048
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 72
    start: {position: [38.891, 19.521, 28.428], heading: 2.251, pitch: 0.0}
    target: {center: [10.211, 38.23, 31.106], radius: 2.0}
    obstacles:
      - {center: [21.63, 20.398, 23.104], radius: 1.522}
      - {center: [21.489, 46.674, 33.279], radius: 2.709}
      - {center: [19.749, 40.934, 17.031], radius: 2.996}
      - {center: [27.594, 13.424, 24.634], radius: 2.24}
      - {center: [27.505, 43.32, 41.604], radius: 1.847}
      - {center: [34.174, 27.919, 18.587], radius: 1.982}
      - {center: [17.943, 42.467, 41.297], radius: 1.805}
      - {center: [6.971, 25.385, 41.593], radius: 2.336}
      - {center: [35.628, 26.259, 42.424], radius: 2.699}
      - {center: [22.611, 36.749, 37.927], radius: 2.318}
      - {center: [33.789, 38.884, 27.547], radius: 2.357}
      - {center: [13.252, 33.515, 40.615], radius: 2.885}
      - {center: [34.625, 36.896, 39.383], radius: 2.542}
      - {center: [17.354, 32.388, 30.974], radius: 2.587}
      - {center: [26.117, 21.487, 38.938], radius: 2.269}
      - {center: [25.915, 28.569, 31.364], radius: 2.727}
      - {center: [7.591, 29.244, 19.962], radius: 1.802}
      - {center: [29.147, 28.64, 24.276], radius: 1.76}
      - {center: [22.183, 28.753, 23.308], radius: 2.21}
      - {center: [22.572, 16.466, 16.546], radius: 1.796}
      - {center: [11.949, 23.668, 28.038], radius: 2.771}
      - {center: [25.801, 37.813, 21.837], radius: 2.11}
      - {center: [37.504, 31.474, 29.308], radius: 1.537}
      - {center: [20.521, 22.243, 30.782], radius: 2.232}
      - {center: [28.069, 21.97, 16.472], radius: 2.819}
      - {center: [15.736, 30.867, 16.821], radius: 2.858}
      - {center: [33.822, 24.742, 33.068], radius: 1.749}
      - {center: [18.937, 38.908, 24.983], radius: 2.008}
      - {center: [16.219, 21.818, 43.685], radius: 2.591}
      - {center: [25.337, 12.022, 35.351], radius: 1.911}
      - {center: [39.483, 36.109, 18.407], radius: 2.355}
      - {center: [42.052, 31.358, 41.682], radius: 1.927}
      - {center: [13.102, 21.748, 18.502], radius: 1.858}
    oracle: {waypoints: [[38.891, 19.521, 28.428], [28.75, 31.75, 28.25], [28.25, 32.25, 28.25], [17.25, 38.25, 31.25], [10.211, 38.23, 31.106]], planned_length: 36.5194, driven_length: 35.7337, optimal_time: 11.9112, step_limit: 72, oracle_steps: 38, min_clearance: 2.3416, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.78, dispersion: 1.8018, characteristic_dimension: 9.5469, tortuosity: 1.0632, trap_depth: 0.0, score: 0.2563}
  - name: forest3d-hard-049
    dim: 3
    family: forest3d
    tier: hard
    step_limit: 74
    start: {position: [9.579, 36.666, 22.603], heading: 0.56, pitch: 0.0}
    target: {center: [39.712, 42.193, 11.914], radius: 2.0}
    obstacles:
      - {center: [31.138, 44.963, 27.345], radius: 2.878}
      - {center: [36.696, 35.158, 21.216], radius: 2.304}
      - {center: [33.932, 40.52, 14.132], radius: 2.74}
      - {center: [12.696, 46.79, 9.978], radius: 1.573}
      - {center: [31.029, 27.402, 22.469], radius: 1.59}
      - {center: [38.651, 29.112, 11.737], radius: 1.705}
      - {center: [24.544, 38.734, 7.03], radius: 2.575}
      - {center: [11.293, 37.449, 5.431], radius: 2.539}
      - {center: [23.113, 49.885, 6.91], radius: 2.476}
      - {center: [22.909, 31.384, 22.304], radius: 2.929}
      - {center: [23.952, 49.281, 25.107], radius: 2.061}
      - {center: [12.406, 41.11, 18.15], radius: 2.385}
      - {center: [17.14, 31.454, 12.65], radius: 2.609}
      - {center: [29.373, 33.984, 11.81], radius: 1.529}
      - {center: [19.619, 42.966, 32.063], radius: 2.723}
      - {center: [17.829, 41.38, 24.356], radius: 1.652}
      - {center: [25.473, 28.548, 12.8], radius: 2.164}
      - {center: [22.08, 49.392, 15.145], radius: 2.033}
      - {center: [27.66, 37.868, 18.098], radius: 2.073}
      - {center: [26.481, 32.006, 1.398], radius: 2.26}
      - {center: [18.649, 23.34, 26.67], radius: 1.854}
      - {center: [29.9, 47.03, 18.667], radius: 1.729}
      - {center: [41.769, 41.65, 25.06], radius: 2.154}
      - {center: [19.439, 38.386, 18.154], radius: 2.073}
      - {center: [18.529, 31.201, 31.182], radius: 1.636}
      - {center: [32.141, 45.456, 6.711], radius: 2.594}
      - {center: [15.764, 33.847, 23.475], radius: 1.571}
      - {center: [25.611, 38.012, 25.734], radius: 1.726}
    oracle: {waypoints: [[9.579, 36.666, 22.603], [15.25, 37.75, 22.25], [17.25, 37.75, 22.25], [19.25, 37.25, 22.75], [21.25, 37.75, 22.75], [26.25, 42.25, 19.25], [31.75, 42.75, 18.75], [32.75, 43.75, 18.25], [33.25, 44.25, 17.75], [33.75, 44.75, 17.25], [34.75, 45.25, 16.75], [36.75, 45.25, 14.75], [39.712, 42.193, 11.914]], planned_length: 37.4955, driven_length: 36.787, optimal_time: 12.2623, step_limit: 74, oracle_steps: 49, min_clearance: 1.9616, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4908, average_visibility: 6.5895, dispersion: 2.8256, characteristic_dimension: 6.0832, tortuosity: 1.1556, trap_depth: 0.0, score: 0.3477}
