layouts:
  - name: bowl-medium-000
    dim: 3
    family: bowl
    tier: medium
    step_limit: 92
    start: {position: [41.204, 42.107, 40.574], heading: -2.937, pitch: 0.0}
    target: {center: [9.196, 28.839, 31.276], radius: 2.0}
    obstacles:
      - {center: [21.284, 31.368, 35.121], radius: 3.0}
      - {center: [20.02, 34.738, 35.534], radius: 3.0}
      - {center: [22.507, 31.802, 32.029], radius: 3.0}
      - {center: [21.05, 31.591, 38.214], radius: 3.0}
      - {center: [20.865, 36.459, 32.774], radius: 3.0}
      - {center: [23.828, 29.016, 34.064], radius: 3.0}
      - {center: [20.042, 35.438, 38.799], radius: 3.0}
      - {center: [23.341, 34.259, 29.994], radius: 3.0}
      - {center: [23.224, 29.096, 38.63], radius: 3.0}
      - {center: [20.452, 38.755, 35.259], radius: 3.0}
      - {center: [25.598, 29.824, 31.157], radius: 3.0}
      - {center: [21.438, 33.325, 41.35], radius: 3.0}
      - {center: [22.972, 37.913, 30.391], radius: 3.0}
      - {center: [25.812, 27.465, 36.389], radius: 3.0}
      - {center: [20.582, 38.76, 39.145], radius: 3.0}
      - {center: [26.222, 32.993, 28.829], radius: 3.0}
      - {center: [23.916, 30.118, 41.734], radius: 3.0}
      - {center: [22.197, 40.796, 33.283], radius: 3.0}
      - {center: [27.905, 28.012, 32.743], radius: 3.0}
      - {center: [21.824, 36.417, 42.553], radius: 3.0}
      - {center: [25.744, 37.352, 28.595], radius: 3.0}
      - {center: [26.866, 27.554, 39.58], radius: 3.0}
      - {center: [21.852, 41.551, 37.735], radius: 3.0}
      - {center: [28.901, 30.996, 29.398], radius: 3.0}
      - {center: [24.225, 32.688, 43.948], radius: 3.0}
      - {center: [24.688, 41.266, 30.984], radius: 3.0}
      - {center: [29.483, 27.043, 35.64], radius: 3.0}
      - {center: [22.575, 39.763, 42.137], radius: 3.0}
      - {center: [28.673, 35.614, 27.934], radius: 3.0}
      - {center: [27.334, 29.142, 42.647], radius: 3.0}
      - {center: [23.836, 43.259, 35.413], radius: 3.0}
      - {center: [31.087, 29.156, 31.444], radius: 3.0}
      - {center: [24.574, 36.078, 44.855], radius: 3.0}
      - {center: [27.602, 40.36, 29.192], radius: 3.0}
      - {center: [30.391, 27.323, 39.061], radius: 3.0}
      - {center: [23.912, 42.594, 40.441], radius: 3.0}
      - {center: [31.388, 33.417, 28.671], radius: 3.0}
      - {center: [27.548, 31.924, 44.885], radius: 3.0}
      - {center: [26.415, 43.631, 32.951], radius: 3.0}
      - {center: [32.635, 28.134, 34.517], radius: 3.0}
    oracle: {waypoints: [[41.204, 42.107, 40.574], [29.75, 46.25, 29.25], [28.25, 46.25, 28.25], [25.75, 45.25, 27.25], [24.25, 43.75, 25.75], [19.75, 39.25, 25.75], [9.196, 28.839, 31.276]], planned_length: 46.0894, driven_length: 45.81, optimal_time: 15.27, step_limit: 92, oracle_steps: 54, min_clearance: 2.864, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5119, average_visibility: 6.6248, dispersion: 1.7634, characteristic_dimension: 6.8551, tortuosity: 1.2847, trap_depth: 7.5706, score: 0.4935}
  - name: bowl-medium-001
    dim: 3
    family: bowl
    tier: medium
    step_limit: 85
    start: {position: [25.893, 38.784, 40.007], heading: -1.738, pitch: 0.0}
    target: {center: [12.396, 9.752, 42.269], radius: 2.0}
    obstacles:
      - {center: [16.556, 20.0, 40.461], radius: 3.0}
      - {center: [16.112, 20.73, 43.983], radius: 3.0}
      - {center: [13.853, 21.671, 39.388], radius: 3.0}
      - {center: [19.413, 19.506, 41.585], radius: 3.0}
      - {center: [13.433, 22.743, 44.247], radius: 3.0}
      - {center: [16.559, 20.971, 36.972], radius: 3.0}
      - {center: [19.126, 20.684, 45.418], radius: 3.0}
      - {center: [11.751, 23.975, 40.458], radius: 3.0}
      - {center: [20.749, 19.892, 38.553], radius: 3.0}
      - {center: [15.349, 23.311, 47.009], radius: 3.0}
      - {center: [14.117, 23.273, 35.983], radius: 3.0}
      - {center: [22.242, 20.343, 43.657], radius: 3.0}
      - {center: [11.479, 25.603, 43.762], radius: 3.0}
      - {center: [19.525, 21.453, 35.322], radius: 3.0}
      - {center: [19.09, 22.891, 47.981], radius: 3.0}
      - {center: [11.574, 25.83, 37.668], radius: 3.0}
      - {center: [23.734, 20.598, 39.878], radius: 3.0}
      - {center: [13.601, 26.136, 47.297], radius: 3.0}
      - {center: [16.501, 23.981, 33.76], radius: 3.0}
      - {center: [23.018, 22.181, 46.336], radius: 3.0}
      - {center: [10.563, 27.838, 41.441], radius: 3.0}
      - {center: [22.827, 21.939, 35.719], radius: 3.0}
      - {center: [17.646, 25.653, 49.277], radius: 3.0}
      - {center: [13.111, 26.885, 34.836], radius: 3.0}
      - {center: [25.535, 21.95, 42.433], radius: 3.0}
      - {center: [11.976, 28.767, 45.832], radius: 3.0}
      - {center: [19.819, 24.365, 32.945], radius: 3.0}
      - {center: [22.304, 24.68, 48.612], radius: 3.0}
      - {center: [10.951, 29.408, 38.371], radius: 3.0}
      - {center: [25.633, 22.772, 37.611], radius: 3.0}
      - {center: [15.679, 28.542, 49.079], radius: 3.0}
      - {center: [15.905, 27.415, 32.773], radius: 3.0}
      - {center: [25.974, 23.959, 45.298], radius: 3.0}
      - {center: [11.153, 30.931, 43.156], radius: 3.0}
      - {center: [23.274, 24.803, 33.634], radius: 3.0}
      - {center: [20.599, 27.557, 49.83], radius: 3.0}
      - {center: [12.687, 30.36, 35.401], radius: 3.0}
      - {center: [27.4, 24.158, 40.396], radius: 3.0}
      - {center: [13.937, 31.215, 47.446], radius: 3.0}
      - {center: [19.391, 27.722, 31.976], radius: 3.0}
    oracle: {waypoints: [[25.893, 38.784, 40.007], [28.25, 26.75, 32.25], [28.25, 25.75, 31.25], [28.25, 22.75, 31.25], [24.25, 18.75, 31.25], [18.75, 13.75, 35.75], [12.396, 9.752, 42.269]], planned_length: 43.2128, driven_length: 42.0242, optimal_time: 14.0081, step_limit: 85, oracle_steps: 51, min_clearance: 2.4544, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.7167, dispersion: 1.318, characteristic_dimension: 9.5258, tortuosity: 1.3464, trap_depth: 8.2012, score: 0.4479}
  - name: bowl-medium-002
    dim: 3
    family: bowl
    tier: medium
    step_limit: 84
    start: {position: [13.053, 10.529, 37.771], heading: 1.594, pitch: 0.0}
    target: {center: [24.006, 40.066, 35.16], radius: 2.0}
    obstacles:
      - {center: [20.851, 27.58, 36.504], radius: 3.0}
      - {center: [21.304, 26.86, 32.982], radius: 3.0}
      - {center: [17.579, 28.296, 36.323], radius: 3.0}
      - {center: [23.461, 25.892, 36.525], radius: 3.0}
      - {center: [18.289, 27.126, 31.52], radius: 3.0}
      - {center: [18.989, 27.34, 39.602], radius: 3.0}
      - {center: [23.831, 24.694, 32.705], radius: 3.0}
      - {center: [15.035, 27.854, 34.273], radius: 3.0}
      - {center: [23.03, 25.132, 39.744], radius: 3.0}
      - {center: [20.146, 25.059, 29.544], radius: 3.0}
      - {center: [15.501, 27.407, 39.343], radius: 3.0}
      - {center: [25.503, 23.115, 35.467], radius: 3.0}
      - {center: [14.93, 26.389, 30.884], radius: 3.0}
      - {center: [20.054, 25.239, 42.092], radius: 3.0}
      - {center: [23.239, 22.748, 30.002], radius: 3.0}
      - {center: [12.711, 26.989, 36.534], radius: 3.0}
      - {center: [24.999, 22.45, 39.452], radius: 3.0}
      - {center: [17.216, 24.106, 28.268], radius: 3.0}
      - {center: [15.831, 25.605, 42.13], radius: 3.0}
      - {center: [25.734, 20.884, 32.992], radius: 3.0}
      - {center: [12.03, 25.672, 32.4], radius: 3.0}
      - {center: [22.056, 22.633, 42.801], radius: 3.0}
      - {center: [20.904, 21.503, 27.906], radius: 3.0}
      - {center: [12.038, 25.579, 39.542], radius: 3.0}
      - {center: [26.187, 19.912, 37.517], radius: 3.0}
      - {center: [13.883, 23.453, 28.687], radius: 3.0}
      - {center: [17.486, 23.228, 43.983], radius: 3.0}
      - {center: [24.4, 19.212, 30.279], radius: 3.0}
      - {center: [10.171, 24.679, 35.157], radius: 3.0}
      - {center: [24.021, 19.899, 41.903], radius: 3.0}
      - {center: [17.618, 20.714, 26.996], radius: 3.0}
      - {center: [12.813, 23.613, 42.349], radius: 3.0}
      - {center: [26.147, 17.754, 34.728], radius: 3.0}
      - {center: [10.968, 22.774, 30.575], radius: 3.0}
      - {center: [19.722, 20.517, 44.481], radius: 3.0}
      - {center: [21.789, 18.066, 28.148], radius: 3.0}
      - {center: [9.65, 23.23, 38.377], radius: 3.0}
      - {center: [25.244, 17.327, 39.738], radius: 3.0}
      - {center: [14.121, 20.131, 27.524], radius: 3.0}
      - {center: [14.638, 21.179, 44.255], radius: 3.0}
    oracle: {waypoints: [[13.053, 10.529, 37.771], [9.25, 19.75, 44.75], [9.25, 22.25, 46.75], [9.25, 24.75, 46.75], [11.75, 27.25, 46.75], [14.75, 30.75, 44.75], [24.006, 40.066, 35.16]], planned_length: 42.6969, driven_length: 41.9069, optimal_time: 13.969, step_limit: 84, oracle_steps: 51, min_clearance: 2.5082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5161, average_visibility: 6.5372, dispersion: 1.8876, characteristic_dimension: 6.4144, tortuosity: 1.3507, trap_depth: 7.523, score: 0.5111}
  - name: bowl-medium-003
    dim: 3
    family: bowl
    tier: medium
    step_limit: 89
    start: {position: [40.39, 9.883, 23.588], heading: 2.119, pitch: 0.0}
    target: {center: [24.683, 37.469, 15.735], radius: 2.0}
    obstacles:
      - {center: [31.321, 26.125, 16.721], radius: 3.0}
      - {center: [28.938, 25.236, 19.302], radius: 3.0}
      - {center: [33.606, 27.476, 18.771], radius: 3.0}
      - {center: [29.617, 23.949, 15.298], radius: 3.0}
      - {center: [30.318, 26.062, 22.253], radius: 3.0}
      - {center: [34.697, 26.345, 15.427], radius: 3.0}
      - {center: [27.198, 22.602, 18.213], radius: 3.0}
      - {center: [34.387, 27.499, 21.974], radius: 3.0}
      - {center: [32.055, 23.377, 13.095], radius: 3.0}
      - {center: [28.036, 23.613, 22.901], radius: 3.0}
      - {center: [37.214, 27.102, 17.735], radius: 3.0}
      - {center: [27.879, 20.793, 15.182], radius: 3.0}
      - {center: [32.645, 25.996, 24.863], radius: 3.0}
      - {center: [35.769, 24.14, 13.032], radius: 3.0}
      - {center: [26.335, 20.743, 20.905], radius: 3.0}
      - {center: [37.714, 27.177, 21.684], radius: 3.0}
      - {center: [30.826, 20.348, 12.409], radius: 3.0}
      - {center: [29.677, 23.233, 25.779], radius: 3.0}
      - {center: [38.983, 25.345, 15.52], radius: 3.0}
      - {center: [26.571, 18.496, 17.225], radius: 3.0}
      - {center: [35.934, 25.914, 25.495], radius: 3.0}
      - {center: [35.115, 21.206, 11.527], radius: 3.0}
      - {center: [27.066, 19.935, 24.099], radius: 3.0}
      - {center: [40.323, 26.01, 19.861], radius: 3.0}
      - {center: [29.165, 17.573, 13.478], radius: 3.0}
      - {center: [32.615, 23.271, 27.531], radius: 3.0}
      - {center: [39.257, 22.735, 13.299], radius: 3.0}
      - {center: [26.226, 17.055, 20.345], radius: 3.0}
      - {center: [39.229, 25.387, 24.545], radius: 3.0}
      - {center: [33.526, 18.111, 11.327], radius: 3.0}
      - {center: [29.177, 19.797, 26.887], radius: 3.0}
      - {center: [41.789, 24.004, 17.377], radius: 3.0}
      - {center: [27.862, 15.394, 15.925], radius: 3.0}
      - {center: [36.137, 23.241, 27.875], radius: 3.0}
      - {center: [38.312, 19.645, 11.829], radius: 3.0}
      - {center: [27.131, 16.398, 23.725], radius: 3.0}
      - {center: [41.857, 24.158, 22.466], radius: 3.0}
      - {center: [31.704, 15.29, 12.559], radius: 3.0}
      - {center: [32.297, 19.94, 28.646], radius: 3.0}
      - {center: [41.976, 21.305, 15.017], radius: 3.0}
    oracle: {waypoints: [[40.39, 9.883, 23.588], [31.25, 15.75, 32.25], [30.25, 16.75, 32.75], [28.75, 18.25, 32.75], [26.75, 21.25, 31.75], [24.75, 24.25, 28.75], [24.683, 37.469, 15.735]], planned_length: 44.4965, driven_length: 44.3959, optimal_time: 14.7986, step_limit: 89, oracle_steps: 53, min_clearance: 2.7888, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.746, dispersion: 1.1061, characteristic_dimension: 9.531, tortuosity: 1.3607, trap_depth: 7.8562, score: 0.4439}
  - name: bowl-medium-004
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [41.55, 15.943, 14.355], heading: 2.318, pitch: 0.0}
    target: {center: [21.525, 38.791, 25.361], radius: 2.0}
    obstacles:
      - {center: [28.244, 30.369, 21.822], radius: 3.0}
      - {center: [28.564, 31.905, 18.556], radius: 3.0}
      - {center: [25.919, 28.115, 20.95], radius: 3.0}
      - {center: [31.022, 31.749, 22.031], radius: 3.0}
      - {center: [26.561, 30.205, 16.46], radius: 3.0}
      - {center: [27.939, 27.473, 23.976], radius: 3.0}
      - {center: [31.657, 33.141, 18.314], radius: 3.0}
      - {center: [24.669, 26.74, 18.226], radius: 3.0}
      - {center: [31.914, 29.733, 24.535], radius: 3.0}
      - {center: [28.972, 31.654, 14.534], radius: 3.0}
      - {center: [26.037, 24.804, 22.753], radius: 3.0}
      - {center: [34.263, 32.663, 20.743], radius: 3.0}
      - {center: [25.347, 27.458, 14.667], radius: 3.0}
      - {center: [30.629, 26.401, 25.81], radius: 3.0}
      - {center: [32.589, 32.977, 15.066], radius: 3.0}
      - {center: [24.527, 23.56, 19.286], radius: 3.0}
      - {center: [35.151, 30.309, 23.944], radius: 3.0}
      - {center: [28.068, 29.431, 12.22], radius: 3.0}
      - {center: [28.138, 23.142, 24.74], radius: 3.0}
      - {center: [35.896, 32.946, 17.843], radius: 3.0}
      - {center: [24.672, 24.188, 14.942], radius: 3.0}
      - {center: [33.967, 26.617, 26.151], radius: 3.0}
      - {center: [32.119, 31.451, 12.092], radius: 3.0}
      - {center: [25.812, 21.164, 21.312], radius: 3.0}
      - {center: [37.619, 31.006, 21.702], radius: 3.0}
      - {center: [26.953, 26.299, 11.408], radius: 3.0}
      - {center: [31.272, 22.697, 26.083], radius: 3.0}
      - {center: [36.211, 32.305, 14.463], radius: 3.0}
      - {center: [24.953, 21.12, 16.538], radius: 3.0}
      - {center: [37.155, 27.421, 24.998], radius: 3.0}
      - {center: [30.945, 28.857, 10.057], radius: 3.0}
      - {center: [28.284, 19.784, 23.391], radius: 3.0}
      - {center: [39.002, 31.232, 18.466], radius: 3.0}
      - {center: [26.293, 22.877, 12.024], radius: 3.0}
      - {center: [34.788, 23.144, 26.268], radius: 3.0}
      - {center: [35.508, 30.614, 11.41], radius: 3.0}
      - {center: [26.38, 18.742, 18.785], radius: 3.0}
      - {center: [39.635, 28.228, 22.55], radius: 3.0}
      - {center: [29.702, 25.578, 9.319], radius: 3.0}
      - {center: [31.562, 19.427, 24.811], radius: 3.0}
    oracle: {waypoints: [[41.55, 15.943, 14.355], [42.25, 33.25, 13.75], [40.25, 36.25, 15.75], [37.75, 38.75, 18.25], [21.525, 38.791, 25.361]], planned_length: 43.4999, driven_length: 42.931, optimal_time: 14.3103, step_limit: 86, oracle_steps: 49, min_clearance: 2.5012, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5643, average_visibility: 6.7187, dispersion: 1.0324, characteristic_dimension: 9.6222, tortuosity: 1.3462, trap_depth: 7.7956, score: 0.4385}
  - name: bowl-medium-005
    dim: 3
    family: bowl
    tier: medium
    step_limit: 90
    start: {position: [27.251, 40.628, 37.22], heading: -1.724, pitch: 0.0}
    target: {center: [8.751, 11.837, 32.621], radius: 2.0}
    obstacles:
      - {center: [15.008, 22.152, 34.071], radius: 3.0}
      - {center: [16.296, 22.135, 30.684], radius: 3.0}
      - {center: [17.693, 20.739, 35.501], radius: 3.0}
      - {center: [13.243, 24.315, 32.702], radius: 3.0}
      - {center: [19.424, 20.913, 30.82], radius: 3.0}
      - {center: [15.389, 22.688, 37.633], radius: 3.0}
      - {center: [14.866, 24.666, 29.041], radius: 3.0}
      - {center: [20.867, 20.156, 34.826], radius: 3.0}
      - {center: [12.493, 25.674, 35.655], radius: 3.0}
      - {center: [19.251, 22.824, 28.002], radius: 3.0}
      - {center: [18.481, 21.828, 39.025], radius: 3.0}
      - {center: [12.734, 27.147, 30.531], radius: 3.0}
      - {center: [22.797, 20.759, 31.735], radius: 3.0}
      - {center: [14.045, 25.475, 39.108], radius: 3.0}
      - {center: [17.069, 25.779, 26.728], radius: 3.0}
      - {center: [22.177, 20.998, 37.798], radius: 3.0}
      - {center: [11.7, 28.575, 34.201], radius: 3.0}
      - {center: [22.583, 22.821, 28.132], radius: 3.0}
      - {center: [17.56, 24.242, 41.134], radius: 3.0}
      - {center: [14.217, 28.757, 28.007], radius: 3.0}
      - {center: [24.87, 21.17, 34.334], radius: 3.0}
      - {center: [12.784, 28.536, 38.529], radius: 3.0}
      - {center: [20.316, 25.995, 25.83], radius: 3.0}
      - {center: [21.912, 22.879, 40.607], radius: 3.0}
      - {center: [12.222, 30.801, 31.676], radius: 3.0}
      - {center: [25.468, 22.832, 29.972], radius: 3.0}
      - {center: [16.053, 27.271, 41.746], radius: 3.0}
      - {center: [16.983, 29.449, 26.057], radius: 3.0}
      - {center: [25.61, 22.346, 37.513], radius: 3.0}
      - {center: [12.262, 31.349, 36.538], radius: 3.0}
      - {center: [23.754, 25.843, 26.464], radius: 3.0}
      - {center: [20.646, 25.547, 42.51], radius: 3.0}
      - {center: [14.048, 32.213, 29.01], radius: 3.0}
      - {center: [27.389, 23.287, 32.909], radius: 3.0}
      - {center: [14.708, 30.435, 40.861], radius: 3.0}
      - {center: [20.454, 29.504, 25.267], radius: 3.0}
      - {center: [25.137, 24.342, 40.434], radius: 3.0}
      - {center: [12.86, 33.562, 33.792], radius: 3.0}
      - {center: [26.715, 25.777, 28.483], radius: 3.0}
      - {center: [18.989, 28.679, 43.083], radius: 3.0}
    oracle: {waypoints: [[27.251, 40.628, 37.22], [17.25, 32.75, 46.75], [14.75, 30.25, 46.75], [13.75, 27.75, 46.75], [13.75, 26.25, 46.75], [8.75, 21.25, 41.75], [8.751, 11.837, 32.621]], planned_length: 45.404, driven_length: 44.9533, optimal_time: 14.9844, step_limit: 90, oracle_steps: 56, min_clearance: 2.7884, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.6072, dispersion: 1.5592, characteristic_dimension: 6.0312, tortuosity: 1.3149, trap_depth: 8.2434, score: 0.5053}
  - name: bowl-medium-006
    dim: 3
    family: bowl
    tier: medium
    step_limit: 92
    start: {position: [34.225, 16.583, 24.733], heading: 2.278, pitch: 0.0}
    target: {center: [13.092, 42.758, 25.931], radius: 2.0}
    obstacles:
      - {center: [21.048, 31.932, 24.832], radius: 3.0}
      - {center: [22.035, 32.281, 28.301], radius: 3.0}
      - {center: [23.685, 33.542, 23.528], radius: 3.0}
      - {center: [19.404, 29.674, 26.197], radius: 3.0}
      - {center: [25.021, 33.822, 28.331], radius: 3.0}
      - {center: [21.783, 31.238, 21.354], radius: 3.0}
      - {center: [20.737, 29.709, 29.99], radius: 3.0}
      - {center: [26.714, 34.5, 24.41], radius: 3.0}
      - {center: [19.051, 28.075, 23.291], radius: 3.0}
      - {center: [24.806, 32.068, 31.246], radius: 3.0}
      - {center: [24.878, 32.344, 20.155], radius: 3.0}
      - {center: [19.005, 26.932, 28.504], radius: 3.0}
      - {center: [28.426, 34.286, 27.676], radius: 3.0}
      - {center: [20.862, 28.243, 19.964], radius: 3.0}
      - {center: [22.838, 28.974, 32.537], radius: 3.0}
      - {center: [28.351, 33.635, 21.612], radius: 3.0}
      - {center: [18.438, 25.194, 24.866], radius: 3.0}
      - {center: [28.119, 32.422, 31.379], radius: 3.0}
      - {center: [24.391, 29.729, 18.145], radius: 3.0}
      - {center: [20.425, 25.638, 31.237], radius: 3.0}
      - {center: [30.744, 33.952, 25.281], radius: 3.0}
      - {center: [19.877, 25.101, 20.643], radius: 3.0}
      - {center: [26.002, 29.16, 33.699], radius: 3.0}
      - {center: [28.52, 31.58, 18.92], radius: 3.0}
      - {center: [18.97, 23.184, 27.564], radius: 3.0}
      - {center: [31.136, 32.616, 29.776], radius: 3.0}
      - {center: [23.26, 26.525, 17.617], radius: 3.0}
      - {center: [23.072, 25.359, 33.439], radius: 3.0}
      - {center: [31.868, 32.683, 22.253], radius: 3.0}
      - {center: [19.478, 22.368, 22.768], radius: 3.0}
      - {center: [29.448, 29.644, 33.329], radius: 3.0}
      - {center: [27.7, 28.686, 17.104], radius: 3.0}
      - {center: [20.697, 22.132, 30.453], radius: 3.0}
      - {center: [33.336, 32.203, 27.035], radius: 3.0}
      - {center: [22.177, 23.29, 18.599], radius: 3.0}
      - {center: [26.45, 25.723, 34.501], radius: 3.0}
      - {center: [31.852, 30.484, 19.442], radius: 3.0}
      - {center: [20.064, 20.392, 25.692], radius: 3.0}
      - {center: [32.547, 29.913, 31.548], radius: 3.0}
      - {center: [26.428, 25.367, 16.609], radius: 3.0}
    oracle: {waypoints: [[34.225, 16.583, 24.733], [32.25, 27.75, 13.75], [30.75, 29.25, 12.25], [29.25, 31.25, 12.25], [27.25, 32.25, 12.75], [23.25, 35.25, 15.75], [13.092, 42.758, 25.931]], planned_length: 45.231, driven_length: 45.5863, optimal_time: 15.1954, step_limit: 92, oracle_steps: 55, min_clearance: 2.6488, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5087, average_visibility: 6.6982, dispersion: 1.1648, characteristic_dimension: 9.6018, tortuosity: 1.3437, trap_depth: 7.9677, score: 0.4435}
  - name: bowl-medium-007
    dim: 3
    family: bowl
    tier: medium
    step_limit: 91
    start: {position: [44.331, 12.866, 25.21], heading: -2.69, pitch: 0.0}
    target: {center: [12.166, 8.798, 35.85], radius: 2.0}
    obstacles:
      - {center: [24.896, 9.502, 31.54], radius: 3.0}
      - {center: [25.326, 12.632, 33.315], radius: 3.0}
      - {center: [24.213, 10.858, 28.549], radius: 3.0}
      - {center: [26.545, 8.611, 34.02], radius: 3.0}
      - {center: [24.985, 15.103, 31.063], radius: 3.0}
      - {center: [25.408, 7.363, 28.661], radius: 3.0}
      - {center: [27.428, 12.081, 35.85], radius: 3.0}
      - {center: [24.523, 13.743, 26.984], radius: 3.0}
      - {center: [27.565, 5.855, 32.442], radius: 3.0}
      - {center: [26.862, 16.367, 33.613], radius: 3.0}
      - {center: [25.368, 8.917, 25.527], radius: 3.0}
      - {center: [29.201, 9.007, 36.426], radius: 3.0}
      - {center: [25.714, 17.012, 28.224], radius: 3.0}
      - {center: [27.687, 4.807, 28.8], radius: 3.0}
      - {center: [29.159, 14.934, 36.403], radius: 3.0}
      - {center: [25.598, 12.595, 24.02], radius: 3.0}
      - {center: [30.189, 5.565, 34.489], radius: 3.0}
      - {center: [27.749, 18.719, 31.422], radius: 3.0}
      - {center: [27.383, 6.345, 24.861], radius: 3.0}
      - {center: [31.223, 11.358, 37.667], radius: 3.0}
      - {center: [26.589, 16.76, 25.001], radius: 3.0}
      - {center: [30.314, 3.574, 30.498], radius: 3.0}
      - {center: [30.265, 17.837, 35.083], radius: 3.0}
      - {center: [27.253, 10.17, 22.325], radius: 3.0}
      - {center: [32.548, 7.077, 36.426], radius: 3.0}
      - {center: [28.479, 19.638, 28.208], radius: 3.0}
      - {center: [29.877, 4.171, 25.798], radius: 3.0}
      - {center: [32.69, 14.482, 37.524], radius: 3.0}
      - {center: [27.825, 14.986, 22.286], radius: 3.0}
      - {center: [32.941, 3.849, 32.771], radius: 3.0}
      - {center: [31.023, 19.975, 32.418], radius: 3.0}
      - {center: [29.427, 7.421, 22.071], radius: 3.0}
      - {center: [34.476, 9.816, 37.53], radius: 3.0}
      - {center: [29.346, 19.046, 24.828], radius: 3.0}
      - {center: [32.589, 3.052, 27.796], radius: 3.0}
      - {center: [33.698, 17.516, 35.958], radius: 3.0}
      - {center: [29.533, 12.311, 20.654], radius: 3.0}
      - {center: [35.314, 5.561, 34.828], radius: 3.0}
      - {center: [31.693, 20.851, 29.008], radius: 3.0}
      - {center: [31.981, 5.139, 23.147], radius: 3.0}
    oracle: {waypoints: [[44.331, 12.866, 25.21], [35.75, 22.75, 34.25], [33.75, 23.25, 36.25], [30.25, 23.25, 37.25], [27.25, 22.25, 37.25], [23.25, 19.25, 36.75], [12.166, 8.798, 35.85]], planned_length: 45.8684, driven_length: 45.0695, optimal_time: 15.0232, step_limit: 91, oracle_steps: 52, min_clearance: 2.4901, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.7071, dispersion: 1.2829, characteristic_dimension: 9.6315, tortuosity: 1.3442, trap_depth: 7.8695, score: 0.4452}
  - name: bowl-medium-008
    dim: 3
    family: bowl
    tier: medium
    step_limit: 91
    start: {position: [44.723, 19.365, 38.613], heading: -2.788, pitch: 0.0}
    target: {center: [13.25, 6.86, 40.525], radius: 2.0}
    obstacles:
      - {center: [24.515, 11.918, 40.82], radius: 3.0}
      - {center: [24.608, 11.741, 37.201], radius: 3.0}
      - {center: [26.171, 9.056, 41.378], radius: 3.0}
      - {center: [24.017, 14.88, 40.019], radius: 3.0}
      - {center: [26.375, 9.0, 36.388], radius: 3.0}
      - {center: [26.062, 11.576, 44.077], radius: 3.0}
      - {center: [24.508, 14.866, 36.029], radius: 3.0}
      - {center: [28.125, 6.944, 39.767], radius: 3.0}
      - {center: [24.994, 15.933, 43.029], radius: 3.0}
      - {center: [26.586, 11.115, 33.723], radius: 3.0}
      - {center: [28.341, 8.95, 44.462], radius: 3.0}
      - {center: [24.665, 17.832, 38.053], radius: 3.0}
      - {center: [29.149, 6.876, 36.218], radius: 3.0}
      - {center: [27.001, 14.363, 45.837], radius: 3.0}
      - {center: [26.241, 14.941, 33.125], radius: 3.0}
      - {center: [30.412, 6.439, 42.17], radius: 3.0}
      - {center: [25.65, 18.982, 41.832], radius: 3.0}
      - {center: [29.206, 9.264, 32.816], radius: 3.0}
      - {center: [29.563, 11.098, 46.701], radius: 3.0}
      - {center: [26.067, 18.744, 35.161], radius: 3.0}
      - {center: [31.683, 5.658, 38.039], radius: 3.0}
      - {center: [27.617, 17.66, 45.613], radius: 3.0}
      - {center: [28.648, 13.481, 31.263], radius: 3.0}
      - {center: [32.025, 7.675, 44.883], radius: 3.0}
      - {center: [26.659, 20.927, 39.225], radius: 3.0}
      - {center: [31.941, 7.394, 33.673], radius: 3.0}
      - {center: [30.286, 14.312, 47.686], radius: 3.0}
      - {center: [28.094, 18.108, 32.438], radius: 3.0}
      - {center: [33.773, 5.706, 40.809], radius: 3.0}
      - {center: [28.291, 20.573, 43.823], radius: 3.0}
      - {center: [31.4, 11.368, 30.805], radius: 3.0}
      - {center: [33.071, 10.254, 47.028], radius: 3.0}
      - {center: [28.176, 21.511, 36.096], radius: 3.0}
      - {center: [34.472, 6.242, 35.862], radius: 3.0}
      - {center: [30.815, 17.787, 47.196], radius: 3.0}
      - {center: [30.611, 16.375, 30.612], radius: 3.0}
      - {center: [35.32, 7.134, 43.691], radius: 3.0}
      - {center: [29.292, 22.502, 40.982], radius: 3.0}
      - {center: [34.197, 9.365, 31.811], radius: 3.0}
      - {center: [33.725, 13.641, 48.021], radius: 3.0}
    oracle: {waypoints: [[44.723, 19.365, 38.613], [31.75, 21.75, 29.75], [29.25, 21.75, 28.25], [26.75, 21.75, 28.25], [24.75, 20.25, 28.25], [20.25, 15.75, 32.25], [13.25, 6.86, 40.525]], planned_length: 45.3417, driven_length: 45.3465, optimal_time: 15.1155, step_limit: 91, oracle_steps: 53, min_clearance: 2.5441, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5101, average_visibility: 6.7127, dispersion: 1.2532, characteristic_dimension: 9.5618, tortuosity: 1.3367, trap_depth: 8.0419, score: 0.4449}
  - name: bowl-medium-009
    dim: 3
    family: bowl
    tier: medium
    step_limit: 83
    start: {position: [39.765, 7.072, 31.202], heading: 2.02, pitch: 0.0}
    target: {center: [15.459, 25.478, 38.492], radius: 2.0}
    obstacles:
      - {center: [24.654, 18.945, 36.54], radius: 3.0}
      - {center: [23.101, 17.713, 33.507], radius: 3.0}
      - {center: [23.833, 16.33, 38.471], radius: 3.0}
      - {center: [26.119, 20.598, 34.351], radius: 3.0}
      - {center: [21.868, 14.663, 34.194], radius: 3.0}
      - {center: [26.647, 18.478, 39.528], radius: 3.0}
      - {center: [24.759, 19.012, 30.916], radius: 3.0}
      - {center: [22.823, 13.207, 38.152], radius: 3.0}
      - {center: [28.661, 21.219, 36.42], radius: 3.0}
      - {center: [22.385, 14.763, 30.826], radius: 3.0}
      - {center: [26.283, 15.423, 41.192], radius: 3.0}
      - {center: [27.765, 20.967, 31.165], radius: 3.0}
      - {center: [21.917, 11.292, 35.127], radius: 3.0}
      - {center: [29.874, 19.629, 39.641], radius: 3.0}
      - {center: [24.629, 16.782, 28.376], radius: 3.0}
      - {center: [24.782, 11.803, 40.487], radius: 3.0}
      - {center: [30.695, 21.857, 33.848], radius: 3.0}
      - {center: [22.234, 11.436, 30.984], radius: 3.0}
      - {center: [29.422, 16.164, 42.043], radius: 3.0}
      - {center: [28.036, 19.429, 28.212], radius: 3.0}
      - {center: [23.28, 9.158, 37.32], radius: 3.0}
      - {center: [32.458, 20.711, 37.784], radius: 3.0}
      - {center: [24.239, 13.542, 27.512], radius: 3.0}
      - {center: [27.701, 11.911, 42.208], radius: 3.0}
      - {center: [31.58, 21.24, 30.618], radius: 3.0}
      - {center: [22.86, 8.528, 32.675], radius: 3.0}
      - {center: [32.505, 17.476, 41.271], radius: 3.0}
      - {center: [27.651, 16.656, 26.188], radius: 3.0}
      - {center: [25.663, 8.3, 39.692], radius: 3.0}
      - {center: [34.164, 21.093, 34.769], radius: 3.0}
      - {center: [24.165, 10.11, 28.192], radius: 3.0}
      - {center: [31.001, 12.984, 42.76], radius: 3.0}
      - {center: [31.59, 19.373, 27.626], radius: 3.0}
      - {center: [24.418, 6.538, 35.153], radius: 3.0}
      - {center: [35.055, 18.64, 39.093], radius: 3.0}
      - {center: [27.148, 13.201, 25.493], radius: 3.0}
      - {center: [28.747, 8.606, 41.461], radius: 3.0}
      - {center: [34.938, 20.405, 31.345], radius: 3.0}
      - {center: [24.794, 7.128, 30.079], radius: 3.0}
      - {center: [34.17, 14.44, 41.908], radius: 3.0}
    oracle: {waypoints: [[39.765, 7.072, 31.202], [39.75, 21.25, 36.75], [37.75, 23.75, 38.25], [34.25, 26.25, 38.75], [26.75, 26.25, 38.75], [15.459, 25.478, 38.492]], planned_length: 41.9108, driven_length: 41.4034, optimal_time: 13.8011, step_limit: 83, oracle_steps: 46, min_clearance: 2.3668, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.6955, dispersion: 1.0178, characteristic_dimension: 9.5483, tortuosity: 1.3369, trap_depth: 8.1955, score: 0.4409}
  - name: bowl-medium-010
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [44.041, 33.571, 40.789], heading: 3.124, pitch: 0.0}
    target: {center: [12.412, 35.265, 42.193], radius: 2.0}
    obstacles:
      - {center: [24.518, 33.397, 41.813], radius: 3.0}
      - {center: [24.951, 36.98, 42.143], radius: 3.0}
      - {center: [24.816, 33.29, 38.474], radius: 3.0}
      - {center: [25.342, 33.672, 44.798], radius: 3.0}
      - {center: [25.556, 38.193, 39.068], radius: 3.0}
      - {center: [25.411, 30.188, 40.391], radius: 3.0}
      - {center: [26.244, 37.573, 45.164], radius: 3.0}
      - {center: [25.934, 35.165, 36.003], radius: 3.0}
      - {center: [26.304, 30.48, 44.901], radius: 3.0}
      - {center: [26.9, 40.42, 41.27], radius: 3.0}
      - {center: [26.389, 30.179, 37.032], radius: 3.0}
      - {center: [27.339, 35.041, 47.469], radius: 3.0}
      - {center: [27.248, 38.616, 36.036], radius: 3.0}
      - {center: [27.176, 27.913, 42.25], radius: 3.0}
      - {center: [28.186, 40.333, 44.938], radius: 3.0}
      - {center: [27.534, 32.791, 34.253], radius: 3.0}
      - {center: [28.257, 31.076, 47.544], radius: 3.0}
      - {center: [28.648, 41.526, 38.655], radius: 3.0}
      - {center: [28.101, 27.536, 38.13], radius: 3.0}
      - {center: [29.312, 37.654, 48.131], radius: 3.0}
      - {center: [28.855, 36.932, 33.628], radius: 3.0}
      - {center: [29.081, 27.51, 44.991], radius: 3.0}
      - {center: [30.006, 42.316, 42.902], radius: 3.0}
      - {center: [29.181, 29.828, 34.301], radius: 3.0}
      - {center: [30.253, 33.241, 49.255], radius: 3.0}
      - {center: [30.288, 40.897, 35.718], radius: 3.0}
      - {center: [29.929, 25.955, 40.575], radius: 3.0}
      - {center: [31.216, 40.352, 47.118], radius: 3.0}
      - {center: [30.454, 34.106, 32.402], radius: 3.0}
      - {center: [31.065, 28.712, 47.591], radius: 3.0}
      - {center: [31.717, 43.022, 39.931], radius: 3.0}
      - {center: [30.915, 27.207, 35.873], radius: 3.0}
      - {center: [32.229, 36.141, 49.609], radius: 3.0}
      - {center: [31.876, 38.839, 33.317], radius: 3.0}
      - {center: [31.856, 25.786, 43.552], radius: 3.0}
      - {center: [33.024, 42.344, 44.786], radius: 3.0}
      - {center: [32.099, 30.947, 32.625], radius: 3.0}
      - {center: [33.074, 31.11, 49.325], radius: 3.0}
      - {center: [33.343, 42.268, 36.828], radius: 3.0}
      - {center: [32.75, 25.59, 38.501], radius: 3.0}
    oracle: {waypoints: [[44.041, 33.571, 40.789], [36.25, 22.75, 41.75], [34.25, 20.75, 41.75], [29.75, 20.25, 42.25], [26.25, 21.75, 42.25], [22.75, 24.25, 42.25], [12.412, 35.265, 42.193]], planned_length: 43.9678, driven_length: 43.2654, optimal_time: 14.4218, step_limit: 87, oracle_steps: 48, min_clearance: 2.3657, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.7058, dispersion: 1.1827, characteristic_dimension: 9.5396, tortuosity: 1.3868, trap_depth: 7.9762, score: 0.4486}
  - name: bowl-medium-011
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [40.62, 25.946, 41.073], heading: 2.767, pitch: 0.0}
    target: {center: [10.504, 40.513, 37.075], radius: 2.0}
    obstacles:
      - {center: [23.159, 35.166, 36.346], radius: 3.0}
      - {center: [22.287, 33.722, 39.554], radius: 3.0}
      - {center: [24.79, 37.83, 37.565], radius: 3.0}
      - {center: [22.584, 32.207, 35.584], radius: 3.0}
      - {center: [23.667, 35.665, 41.923], radius: 3.0}
      - {center: [25.495, 36.776, 34.095], radius: 3.0}
      - {center: [22.004, 30.421, 39.139], radius: 3.0}
      - {center: [26.164, 38.844, 40.386], radius: 3.0}
      - {center: [24.362, 32.509, 32.777], radius: 3.0}
      - {center: [23.25, 32.583, 43.319], radius: 3.0}
      - {center: [27.69, 39.101, 35.515], radius: 3.0}
      - {center: [22.806, 28.648, 36.116], radius: 3.0}
      - {center: [26.212, 37.256, 43.72], radius: 3.0}
      - {center: [26.975, 34.981, 31.578], radius: 3.0}
      - {center: [22.911, 28.929, 42.036], radius: 3.0}
      - {center: [28.982, 40.162, 39.128], radius: 3.0}
      - {center: [24.798, 29.202, 32.609], radius: 3.0}
      - {center: [25.463, 33.618, 45.588], radius: 3.0}
      - {center: [29.544, 38.065, 32.943], radius: 3.0}
      - {center: [23.43, 26.441, 38.545], radius: 3.0}
      - {center: [29.087, 38.933, 43.343], radius: 3.0}
      - {center: [27.64, 31.883, 30.453], radius: 3.0}
      - {center: [24.682, 29.211, 44.895], radius: 3.0}
      - {center: [31.302, 40.116, 36.656], radius: 3.0}
      - {center: [25.159, 26.23, 34.233], radius: 3.0}
      - {center: [28.251, 35.437, 46.38], radius: 3.0}
      - {center: [30.627, 35.565, 30.846], radius: 3.0}
      - {center: [24.64, 25.64, 41.68], radius: 3.0}
      - {center: [31.833, 39.935, 41.474], radius: 3.0}
      - {center: [27.931, 28.434, 30.859], radius: 3.0}
      - {center: [27.13, 30.667, 46.929], radius: 3.0}
      - {center: [32.977, 38.668, 33.928], radius: 3.0}
      - {center: [25.819, 24.202, 37.042], radius: 3.0}
      - {center: [31.222, 37.218, 45.657], radius: 3.0}
      - {center: [31.145, 32.198, 29.848], radius: 3.0}
      - {center: [26.516, 26.172, 44.658], radius: 3.0}
      - {center: [34.142, 39.798, 38.755], radius: 3.0}
      - {center: [28.222, 25.374, 32.689], radius: 3.0}
      - {center: [30.012, 32.665, 47.669], radius: 3.0}
      - {center: [34.004, 36.023, 31.729], radius: 3.0}
    oracle: {waypoints: [[40.62, 25.946, 41.073], [26.25, 20.25, 41.25], [24.25, 19.75, 40.75], [21.25, 21.25, 40.75], [19.25, 23.25, 40.25], [10.75, 35.25, 37.25], [10.504, 40.513, 37.075]], planned_length: 44.0864, driven_length: 43.4073, optimal_time: 14.4691, step_limit: 87, oracle_steps: 49, min_clearance: 2.3812, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.7586, dispersion: 0.9551, characteristic_dimension: 9.5969, tortuosity: 1.3085, trap_depth: 7.7836, score: 0.4346}
  - name: bowl-medium-012
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [29.655, 36.677, 11.595], heading: -2.632, pitch: 0.0}
    target: {center: [10.025, 9.189, 20.188], radius: 2.0}
    obstacles:
      - {center: [17.49, 20.748, 15.294], radius: 3.0}
      - {center: [16.509, 22.649, 18.22], radius: 3.0}
      - {center: [15.335, 22.193, 13.169], radius: 3.0}
      - {center: [19.969, 20.411, 17.14], radius: 3.0}
      - {center: [14.179, 24.859, 17.23], radius: 3.0}
      - {center: [18.304, 20.493, 11.774], radius: 3.0}
      - {center: [19.153, 22.822, 20.252], radius: 3.0}
      - {center: [13.458, 24.897, 12.966], radius: 3.0}
      - {center: [21.898, 19.643, 14.529], radius: 3.0}
      - {center: [15.604, 26.148, 20.046], radius: 3.0}
      - {center: [16.486, 22.536, 9.593], radius: 3.0}
      - {center: [22.451, 21.641, 19.446], radius: 3.0}
      - {center: [12.827, 27.552, 15.455], radius: 3.0}
      - {center: [21.566, 20.136, 10.784], radius: 3.0}
      - {center: [18.981, 25.753, 21.932], radius: 3.0}
      - {center: [14.104, 25.721, 9.779], radius: 3.0}
      - {center: [24.651, 20.488, 16.221], radius: 3.0}
      - {center: [14.3, 29.048, 19.043], radius: 3.0}
      - {center: [19.327, 22.25, 7.87], radius: 3.0}
      - {center: [22.987, 24.193, 21.534], radius: 3.0}
      - {center: [12.728, 28.954, 12.414], radius: 3.0}
      - {center: [24.769, 20.436, 11.76], radius: 3.0}
      - {center: [17.771, 28.904, 21.948], radius: 3.0}
      - {center: [16.295, 25.631, 7.192], radius: 3.0}
      - {center: [26.128, 22.453, 18.578], radius: 3.0}
      - {center: [13.415, 31.17, 16.508], radius: 3.0}
      - {center: [22.758, 22.049, 7.762], radius: 3.0}
      - {center: [22.259, 27.361, 22.703], radius: 3.0}
      - {center: [13.931, 29.368, 9.185], radius: 3.0}
      - {center: [27.262, 21.605, 13.896], radius: 3.0}
      - {center: [16.357, 31.72, 20.426], radius: 3.0}
      - {center: [19.476, 25.195, 5.766], radius: 3.0}
      - {center: [26.328, 25.258, 20.707], radius: 3.0}
      - {center: [13.463, 32.378, 13.182], radius: 3.0}
      - {center: [26.045, 22.388, 9.057], radius: 3.0}
      - {center: [20.829, 30.618, 22.552], radius: 3.0}
      - {center: [16.324, 29.117, 6.549], radius: 3.0}
      - {center: [28.667, 23.682, 16.447], radius: 3.0}
      - {center: [15.397, 33.835, 17.696], radius: 3.0}
      - {center: [23.055, 24.913, 5.737], radius: 3.0}
    oracle: {waypoints: [[29.655, 36.677, 11.595], [31.75, 26.25, 21.25], [31.75, 25.25, 21.75], [31.75, 23.75, 22.25], [30.25, 22.25, 23.25], [27.25, 19.25, 23.25], [10.025, 9.189, 20.188]], planned_length: 43.8329, driven_length: 42.8472, optimal_time: 14.2824, step_limit: 86, oracle_steps: 51, min_clearance: 2.4475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.7377, dispersion: 1.1073, characteristic_dimension: 9.5616, tortuosity: 1.2576, trap_depth: 7.162, score: 0.4337}
  - name: bowl-medium-013
    dim: 3
    family: bowl
    tier: medium
    step_limit: 90
    start: {position: [44.046, 12.141, 11.713], heading: 3.026, pitch: 0.0}
    target: {center: [11.977, 25.101, 15.063], radius: 2.0}
    obstacles:
      - {center: [23.158, 20.151, 13.096], radius: 3.0}
      - {center: [24.697, 22.889, 14.905], radius: 3.0}
      - {center: [23.799, 21.326, 10.021], radius: 3.0}
      - {center: [23.664, 18.874, 15.885], radius: 3.0}
      - {center: [26.028, 24.962, 12.619], radius: 3.0}
      - {center: [23.113, 17.717, 10.415], radius: 3.0}
      - {center: [25.743, 21.702, 17.845], radius: 3.0}
      - {center: [25.756, 23.533, 8.547], radius: 3.0}
      - {center: [23.508, 15.805, 14.588], radius: 3.0}
      - {center: [27.755, 25.472, 15.513], radius: 3.0}
      - {center: [24.427, 18.747, 7.341], radius: 3.0}
      - {center: [25.666, 18.242, 18.816], radius: 3.0}
      - {center: [28.114, 25.975, 10.001], radius: 3.0}
      - {center: [23.801, 14.423, 11.069], radius: 3.0}
      - {center: [28.495, 23.45, 18.75], radius: 3.0}
      - {center: [26.686, 21.692, 5.9], radius: 3.0}
      - {center: [25.219, 14.547, 17.165], radius: 3.0}
      - {center: [30.067, 26.871, 13.56], radius: 3.0}
      - {center: [25.035, 15.474, 7.151], radius: 3.0}
      - {center: [28.292, 19.49, 20.46], radius: 3.0}
      - {center: [29.356, 24.984, 7.052], radius: 3.0}
      - {center: [25.127, 12.3, 13.312], radius: 3.0}
      - {center: [31.093, 25.326, 17.691], radius: 3.0}
      - {center: [27.255, 18.602, 4.627], radius: 3.0}
      - {center: [27.595, 14.98, 19.567], radius: 3.0}
      - {center: [31.748, 26.975, 10.581], radius: 3.0}
      - {center: [25.939, 12.504, 8.628], radius: 3.0}
      - {center: [31.081, 21.522, 20.627], radius: 3.0}
      - {center: [30.075, 22.548, 4.688], radius: 3.0}
      - {center: [27.071, 11.56, 16.108], radius: 3.0}
      - {center: [33.281, 26.546, 15.247], radius: 3.0}
      - {center: [27.834, 15.145, 4.875], radius: 3.0}
      - {center: [30.354, 16.596, 21.054], radius: 3.0}
      - {center: [32.848, 25.672, 7.48], radius: 3.0}
      - {center: [27.336, 10.473, 11.183], radius: 3.0}
      - {center: [33.706, 23.531, 19.305], radius: 3.0}
      - {center: [30.555, 19.22, 3.489], radius: 3.0}
      - {center: [29.533, 12.175, 18.629], radius: 3.0}
      - {center: [34.928, 26.617, 12.065], radius: 3.0}
      - {center: [28.711, 12.068, 6.502], radius: 3.0}
    oracle: {waypoints: [[44.046, 12.141, 11.713], [32.25, 11.75, 23.75], [29.25, 11.75, 24.25], [26.25, 12.25, 24.25], [25.75, 12.75, 24.25], [25.25, 13.25, 24.25], [24.25, 14.25, 24.25], [11.977, 25.101, 15.063]], planned_length: 44.5513, driven_length: 44.8156, optimal_time: 14.9385, step_limit: 90, oracle_steps: 55, min_clearance: 2.877, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4985, average_visibility: 6.7159, dispersion: 1.1519, characteristic_dimension: 9.5504, tortuosity: 1.282, trap_depth: 7.4722, score: 0.4379}
  - name: bowl-medium-014
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [25.503, 37.765, 41.881], heading: -1.955, pitch: 0.0}
    target: {center: [14.333, 5.161, 37.347], radius: 2.0}
    obstacles:
      - {center: [18.65, 16.191, 37.424], radius: 3.0}
      - {center: [20.649, 15.343, 40.326], radius: 3.0}
      - {center: [15.997, 17.344, 39.121], radius: 3.0}
      - {center: [21.516, 16.096, 36.223], radius: 3.0}
      - {center: [18.904, 16.282, 43.04], radius: 3.0}
      - {center: [16.43, 18.403, 35.608], radius: 3.0}
      - {center: [23.862, 15.564, 39.445], radius: 3.0}
      - {center: [15.23, 18.384, 42.155], radius: 3.0}
      - {center: [20.572, 17.978, 33.637], radius: 3.0}
      - {center: [22.184, 16.229, 43.966], radius: 3.0}
      - {center: [14.064, 20.15, 37.502], radius: 3.0}
      - {center: [25.052, 16.795, 36.284], radius: 3.0}
      - {center: [17.266, 18.458, 45.235], radius: 3.0}
      - {center: [17.625, 20.276, 32.998], radius: 3.0}
      - {center: [25.625, 16.499, 42.176], radius: 3.0}
      - {center: [13.378, 21.054, 41.318], radius: 3.0}
      - {center: [23.731, 18.896, 33.057], radius: 3.0}
      - {center: [21.204, 18.128, 46.525], radius: 3.0}
      - {center: [14.457, 22.286, 34.972], radius: 3.0}
      - {center: [27.486, 17.581, 38.433], radius: 3.0}
      - {center: [15.182, 21.079, 45.323], radius: 3.0}
      - {center: [20.408, 21.447, 31.521], radius: 3.0}
      - {center: [25.528, 18.034, 45.181], radius: 3.0}
      - {center: [12.752, 23.502, 39.058], radius: 3.0}
      - {center: [26.833, 19.581, 34.286], radius: 3.0}
      - {center: [19.163, 20.572, 47.779], radius: 3.0}
      - {center: [16.456, 23.844, 32.648], radius: 3.0}
      - {center: [28.565, 18.702, 41.517], radius: 3.0}
      - {center: [13.56, 23.761, 43.834], radius: 3.0}
      - {center: [23.809, 22.207, 31.476], radius: 3.0}
      - {center: [24.069, 20.118, 47.583], radius: 3.0}
      - {center: [13.549, 25.531, 36.302], radius: 3.0}
      - {center: [29.141, 20.354, 36.837], radius: 3.0}
      - {center: [16.914, 23.294, 47.546], radius: 3.0}
      - {center: [19.542, 24.9, 31.248], radius: 3.0}
      - {center: [28.226, 20.297, 44.682], radius: 3.0}
      - {center: [12.989, 26.225, 41.316], radius: 3.0}
      - {center: [27.036, 22.824, 32.891], radius: 3.0}
      - {center: [21.832, 22.632, 48.817], radius: 3.0}
      - {center: [15.684, 27.059, 33.854], radius: 3.0}
    oracle: {waypoints: [[25.503, 37.765, 41.881], [10.75, 30.25, 37.75], [9.25, 28.75, 37.75], [8.25, 27.25, 37.25], [7.75, 24.25, 36.75], [7.75, 21.75, 36.75], [9.25, 16.75, 37.25], [14.333, 5.161, 37.347]], planned_length: 44.5378, driven_length: 43.4268, optimal_time: 14.4756, step_limit: 87, oracle_steps: 47, min_clearance: 2.565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.7207, dispersion: 1.0037, characteristic_dimension: 9.5124, tortuosity: 1.2812, trap_depth: 7.9151, score: 0.4349}
  - name: bowl-medium-015
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [13.543, 28.229, 30.918], heading: -0.803, pitch: 0.0}
    target: {center: [39.134, 10.998, 26.74], radius: 2.0}
    obstacles:
      - {center: [28.718, 17.318, 30.103], radius: 3.0}
      - {center: [29.382, 19.41, 27.219], radius: 3.0}
      - {center: [29.965, 19.428, 32.392], radius: 3.0}
      - {center: [26.761, 16.142, 27.992], radius: 3.0}
      - {center: [30.686, 22.289, 28.362], radius: 3.0}
      - {center: [27.58, 16.836, 33.508], radius: 3.0}
      - {center: [27.124, 18.657, 24.877], radius: 3.0}
      - {center: [30.784, 22.61, 32.674], radius: 3.0}
      - {center: [24.874, 14.792, 30.389], radius: 3.0}
      - {center: [29.295, 22.991, 25.331], radius: 3.0}
      - {center: [28.306, 19.395, 35.78], radius: 3.0}
      - {center: [24.336, 16.436, 25.341], radius: 3.0}
      - {center: [30.812, 25.298, 30.141], radius: 3.0}
      - {center: [24.526, 15.404, 34.115], radius: 3.0}
      - {center: [26.525, 21.457, 23.075], radius: 3.0}
      - {center: [29.486, 23.197, 35.712], radius: 3.0}
      - {center: [22.245, 14.637, 28.335], radius: 3.0}
      - {center: [29.409, 26.171, 26.327], radius: 3.0}
      - {center: [25.523, 18.18, 37.16], radius: 3.0}
      - {center: [23.256, 18.636, 23.07], radius: 3.0}
      - {center: [30.034, 26.679, 33.092], radius: 3.0}
      - {center: [21.565, 14.592, 32.745], radius: 3.0}
      - {center: [26.601, 24.831, 23.036], radius: 3.0}
      - {center: [27.132, 22.395, 38.016], radius: 3.0}
      - {center: [20.52, 15.963, 25.714], radius: 3.0}
      - {center: [29.191, 28.492, 28.832], radius: 3.0}
      - {center: [22.376, 16.829, 36.865], radius: 3.0}
      - {center: [23.029, 21.851, 21.829], radius: 3.0}
      - {center: [28.349, 26.693, 36.125], radius: 3.0}
      - {center: [19.128, 14.826, 30.265], radius: 3.0}
      - {center: [26.777, 27.974, 24.565], radius: 3.0}
      - {center: [24.122, 20.921, 39.07], radius: 3.0}
      - {center: [19.674, 18.512, 23.43], radius: 3.0}
      - {center: [28.303, 29.644, 32.058], radius: 3.0}
      - {center: [19.365, 16.022, 35.166], radius: 3.0}
      - {center: [23.253, 25.401, 21.976], radius: 3.0}
      - {center: [25.853, 25.671, 38.463], radius: 3.0}
      - {center: [17.458, 16.279, 27.455], radius: 3.0}
      - {center: [26.606, 30.316, 27.273], radius: 3.0}
      - {center: [20.873, 19.442, 38.683], radius: 3.0}
    oracle: {waypoints: [[13.543, 28.229, 30.918], [13.75, 17.75, 23.25], [14.25, 15.75, 22.75], [15.75, 13.75, 22.75], [18.75, 10.75, 23.75], [23.75, 10.75, 24.25], [39.134, 10.998, 26.74]], planned_length: 42.5779, driven_length: 42.6747, optimal_time: 14.2249, step_limit: 86, oracle_steps: 51, min_clearance: 2.4935, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.6944, dispersion: 1.0116, characteristic_dimension: 9.5197, tortuosity: 1.3676, trap_depth: 7.6496, score: 0.4438}
  - name: bowl-medium-016
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [13.61, 40.704, 24.509], heading: -0.328, pitch: 0.0}
    target: {center: [40.185, 21.397, 17.365], radius: 2.0}
    obstacles:
      - {center: [30.451, 29.386, 20.29], radius: 3.0}
      - {center: [31.187, 29.478, 23.837], radius: 3.0}
      - {center: [28.153, 26.948, 20.447], radius: 3.0}
      - {center: [31.729, 32.202, 20.607], radius: 3.0}
      - {center: [29.136, 27.276, 25.333], radius: 3.0}
      - {center: [28.138, 29.189, 17.51], radius: 3.0}
      - {center: [32.21, 32.569, 24.582], radius: 3.0}
      - {center: [26.245, 25.453, 22.682], radius: 3.0}
      - {center: [30.304, 33.246, 17.778], radius: 3.0}
      - {center: [30.009, 29.557, 27.711], radius: 3.0}
      - {center: [25.339, 27.135, 17.942], radius: 3.0}
      - {center: [32.194, 35.349, 22.304], radius: 3.0}
      - {center: [26.104, 25.86, 26.351], radius: 3.0}
      - {center: [27.405, 31.993, 15.679], radius: 3.0}
      - {center: [31.271, 33.234, 27.763], radius: 3.0}
      - {center: [23.399, 25.325, 20.91], radius: 3.0}
      - {center: [30.598, 36.437, 18.72], radius: 3.0}
      - {center: [27.355, 28.421, 29.378], radius: 3.0}
      - {center: [24.091, 29.351, 15.784], radius: 3.0}
      - {center: [31.741, 36.75, 25.302], radius: 3.0}
      - {center: [23.013, 25.136, 25.281], radius: 3.0}
      - {center: [27.558, 35.351, 15.64], radius: 3.0}
      - {center: [29.128, 32.493, 30.263], radius: 3.0}
      - {center: [21.478, 26.713, 18.485], radius: 3.0}
      - {center: [30.665, 38.733, 21.235], radius: 3.0}
      - {center: [24.168, 27.174, 29.362], radius: 3.0}
      - {center: [23.837, 32.571, 14.607], radius: 3.0}
      - {center: [30.334, 36.78, 28.456], radius: 3.0}
      - {center: [20.381, 25.475, 23.045], radius: 3.0}
      - {center: [27.949, 38.454, 17.176], radius: 3.0}
      - {center: [26.187, 31.101, 31.553], radius: 3.0}
      - {center: [20.51, 29.313, 16.329], radius: 3.0}
      - {center: [30.091, 39.858, 24.528], radius: 3.0}
      - {center: [21.007, 26.488, 27.927], radius: 3.0}
      - {center: [24.173, 36.101, 14.786], radius: 3.0}
      - {center: [28.02, 35.797, 30.978], radius: 3.0}
      - {center: [18.523, 27.022, 20.42], radius: 3.0}
      - {center: [28.075, 40.748, 19.919], radius: 3.0}
      - {center: [22.879, 29.73, 31.423], radius: 3.0}
      - {center: [20.355, 32.685, 15.108], radius: 3.0}
    oracle: {waypoints: [[13.61, 40.704, 24.509], [25.25, 41.75, 13.25], [27.75, 39.25, 11.25], [30.25, 36.75, 10.75], [40.185, 21.397, 17.365]], planned_length: 43.3075, driven_length: 43.144, optimal_time: 14.3813, step_limit: 87, oracle_steps: 52, min_clearance: 2.4885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5209, average_visibility: 6.7181, dispersion: 1.1657, characteristic_dimension: 9.5449, tortuosity: 1.2883, trap_depth: 8.0521, score: 0.4382}
  - name: bowl-medium-017
    dim: 3
    family: bowl
    tier: medium
    step_limit: 88
    start: {position: [29.937, 28.136, 31.615], heading: -2.484, pitch: 0.0}
    target: {center: [6.88, 5.187, 25.687], radius: 2.0}
    obstacles:
      - {center: [15.664, 13.628, 27.576], radius: 3.0}
      - {center: [16.733, 12.079, 30.673], radius: 3.0}
      - {center: [13.663, 15.925, 28.978], radius: 3.0}
      - {center: [18.282, 12.195, 26.706], radius: 3.0}
      - {center: [15.329, 13.813, 33.186], radius: 3.0}
      - {center: [14.905, 16.535, 25.553], radius: 3.0}
      - {center: [19.768, 10.782, 30.164], radius: 3.0}
      - {center: [13.134, 17.318, 31.92], radius: 3.0}
      - {center: [18.583, 14.199, 24.056], radius: 3.0}
      - {center: [18.104, 12.312, 34.476], radius: 3.0}
      - {center: [13.407, 19.238, 27.192], radius: 3.0}
      - {center: [21.719, 11.214, 27.176], radius: 3.0}
      - {center: [14.637, 16.578, 35.212], radius: 3.0}
      - {center: [17.093, 17.558, 23.121], radius: 3.0}
      - {center: [21.46, 10.92, 33.09], radius: 3.0}
      - {center: [12.803, 20.503, 30.918], radius: 3.0}
      - {center: [21.855, 13.558, 23.85], radius: 3.0}
      - {center: [17.829, 14.547, 36.935], radius: 3.0}
      - {center: [14.998, 20.862, 24.752], radius: 3.0}
      - {center: [23.998, 10.893, 29.598], radius: 3.0}
      - {center: [13.98, 19.861, 35.1], radius: 3.0}
      - {center: [20.245, 17.278, 21.985], radius: 3.0}
      - {center: [21.751, 12.447, 36.086], radius: 3.0}
      - {center: [13.607, 22.878, 28.636], radius: 3.0}
      - {center: [24.776, 12.808, 25.432], radius: 3.0}
      - {center: [17.004, 17.698, 37.984], radius: 3.0}
      - {center: [17.724, 21.25, 22.692], radius: 3.0}
      - {center: [25.132, 11.52, 32.8], radius: 3.0}
      - {center: [13.927, 22.927, 33.476], radius: 3.0}
      - {center: [23.602, 16.409, 22.336], radius: 3.0}
      - {center: [21.153, 15.059, 38.338], radius: 3.0}
      - {center: [15.532, 24.214, 26.018], radius: 3.0}
      - {center: [26.896, 12.547, 28.239], radius: 3.0}
      - {center: [16.282, 21.134, 37.537], radius: 3.0}
      - {center: [21.082, 20.735, 21.665], radius: 3.0}
      - {center: [25.22, 13.217, 35.928], radius: 3.0}
      - {center: [14.815, 25.282, 30.945], radius: 3.0}
      - {center: [26.583, 15.547, 24.116], radius: 3.0}
      - {center: [20.19, 18.361, 39.346], radius: 3.0}
      - {center: [18.377, 24.51, 23.849], radius: 3.0}
    oracle: {waypoints: [[29.937, 28.136, 31.615], [14.75, 29.75, 27.25], [12.75, 29.25, 26.75], [6.75, 23.25, 25.75], [6.88, 5.187, 25.687]], planned_length: 44.613, driven_length: 43.6873, optimal_time: 14.5624, step_limit: 88, oracle_steps: 49, min_clearance: 2.3849, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5545, average_visibility: 6.7703, dispersion: 1.5519, characteristic_dimension: 9.5773, tortuosity: 1.3492, trap_depth: 7.9212, score: 0.4493}
  - name: bowl-medium-018
    dim: 3
    family: bowl
    tier: medium
    step_limit: 82
    start: {position: [33.315, 19.953, 21.143], heading: 2.094, pitch: 0.0}
    target: {center: [14.267, 44.485, 31.178], radius: 2.0}
    obstacles:
      - {center: [23.645, 37.154, 28.011], radius: 3.0}
      - {center: [21.932, 36.824, 24.835], radius: 3.0}
      - {center: [22.029, 34.663, 29.569], radius: 3.0}
      - {center: [25.613, 38.578, 26.07], radius: 3.0}
      - {center: [19.849, 34.2, 25.1], radius: 3.0}
      - {center: [25.294, 35.75, 30.914], radius: 3.0}
      - {center: [24.001, 37.91, 22.448], radius: 3.0}
      - {center: [20.181, 32.034, 28.829], radius: 3.0}
      - {center: [28.137, 38.165, 28.211], radius: 3.0}
      - {center: [20.514, 34.579, 21.778], radius: 3.0}
      - {center: [24.001, 32.744, 32.15], radius: 3.0}
      - {center: [27.428, 38.861, 22.968], radius: 3.0}
      - {center: [18.891, 30.869, 25.57], radius: 3.0}
      - {center: [28.707, 35.892, 31.192], radius: 3.0}
      - {center: [23.344, 36.158, 19.63], radius: 3.0}
      - {center: [21.556, 29.836, 30.958], radius: 3.0}
      - {center: [30.374, 38.512, 25.755], radius: 3.0}
      - {center: [19.41, 31.446, 21.485], radius: 3.0}
      - {center: [27.181, 32.429, 33.102], radius: 3.0}
      - {center: [27.37, 37.703, 19.835], radius: 3.0}
      - {center: [19.492, 28.169, 27.458], radius: 3.0}
      - {center: [31.569, 36.409, 29.505], radius: 3.0}
      - {center: [22.078, 33.309, 18.336], radius: 3.0}
      - {center: [24.308, 28.871, 32.686], radius: 3.0}
      - {center: [31.18, 38.086, 22.474], radius: 3.0}
      - {center: [19.105, 28.289, 22.77], radius: 3.0}
      - {center: [30.54, 32.879, 32.524], radius: 3.0}
      - {center: [26.292, 35.445, 17.454], radius: 3.0}
      - {center: [21.428, 26.36, 29.699], radius: 3.0}
      - {center: [33.438, 36.664, 26.574], radius: 3.0}
      - {center: [20.995, 29.988, 18.545], radius: 3.0}
      - {center: [27.751, 28.863, 33.387], radius: 3.0}
      - {center: [30.781, 36.696, 19.257], radius: 3.0}
      - {center: [19.922, 25.632, 24.96], radius: 3.0}
      - {center: [33.406, 33.524, 30.531], radius: 3.0}
      - {center: [24.849, 32.403, 16.298], radius: 3.0}
      - {center: [24.394, 25.53, 31.503], radius: 3.0}
      - {center: [34.124, 36.227, 23.091], radius: 3.0}
      - {center: [20.664, 26.735, 20.014], radius: 3.0}
      - {center: [31.237, 29.436, 32.749], radius: 3.0}
    oracle: {waypoints: [[33.315, 19.953, 21.143], [19.75, 20.75, 27.75], [17.75, 22.25, 29.25], [14.25, 25.75, 31.25], [14.267, 44.485, 31.178]], planned_length: 42.0987, driven_length: 40.5929, optimal_time: 13.531, step_limit: 82, oracle_steps: 47, min_clearance: 2.4455, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5138, average_visibility: 6.7647, dispersion: 1.0196, characteristic_dimension: 9.5225, tortuosity: 1.2898, trap_depth: 7.5386, score: 0.4347}
  - name: bowl-medium-019
    dim: 3
    family: bowl
    tier: medium
    step_limit: 88
    start: {position: [22.333, 5.49, 10.291], heading: 1.358, pitch: 0.0}
    target: {center: [30.109, 36.266, 16.986], radius: 2.0}
    obstacles:
      - {center: [25.656, 24.338, 15.615], radius: 3.0}
      - {center: [28.39, 23.919, 13.274], radius: 3.0}
      - {center: [23.29, 24.96, 13.321], radius: 3.0}
      - {center: [27.713, 22.738, 17.311], radius: 3.0}
      - {center: [27.101, 24.206, 10.184], radius: 3.0}
      - {center: [22.232, 23.789, 16.662], radius: 3.0}
      - {center: [30.62, 21.865, 14.674], radius: 3.0}
      - {center: [22.796, 24.604, 10.081], radius: 3.0}
      - {center: [25.312, 21.708, 19.384], radius: 3.0}
      - {center: [29.954, 22.366, 9.877], radius: 3.0}
      - {center: [19.807, 23.765, 14.141], radius: 3.0}
      - {center: [30.149, 20.122, 17.782], radius: 3.0}
      - {center: [25.085, 23.415, 7.437], radius: 3.0}
      - {center: [21.532, 21.529, 19.142], radius: 3.0}
      - {center: [32.128, 20.126, 12.195], radius: 3.0}
      - {center: [19.634, 23.486, 10.173], radius: 3.0}
      - {center: [27.178, 19.122, 20.379], radius: 3.0}
      - {center: [28.7, 21.425, 6.934], radius: 3.0}
      - {center: [18.34, 21.755, 16.361], radius: 3.0}
      - {center: [32.14, 18.107, 16.012], radius: 3.0}
      - {center: [21.978, 22.486, 6.596], radius: 3.0}
      - {center: [22.75, 18.94, 20.907], radius: 3.0}
      - {center: [31.883, 18.979, 9.03], radius: 3.0}
      - {center: [17.244, 21.816, 11.903], radius: 3.0}
      - {center: [29.545, 16.788, 19.638], radius: 3.0}
      - {center: [25.996, 20.634, 4.992], radius: 3.0}
      - {center: [18.523, 19.291, 18.752], radius: 3.0}
      - {center: [33.082, 16.618, 13.041], radius: 3.0}
      - {center: [18.842, 21.214, 7.363], radius: 3.0}
      - {center: [25.02, 16.352, 21.447], radius: 3.0}
      - {center: [30.108, 18.162, 6.127], radius: 3.0}
      - {center: [16.107, 19.656, 14.43], radius: 3.0}
      - {center: [31.536, 14.862, 17.456], radius: 3.0}
      - {center: [22.628, 19.712, 4.419], radius: 3.0}
      - {center: [20.064, 16.621, 20.513], radius: 3.0}
      - {center: [32.647, 15.564, 9.668], radius: 3.0}
      - {center: [16.427, 19.494, 9.35], radius: 3.0}
      - {center: [27.569, 14.004, 20.558], radius: 3.0}
      - {center: [27.204, 17.426, 4.159], radius: 3.0}
      - {center: [16.385, 17.136, 16.971], radius: 3.0}
    oracle: {waypoints: [[22.333, 5.49, 10.291], [32.75, 13.75, 3.75], [34.75, 15.75, 3.75], [35.25, 18.25, 3.75], [35.25, 22.25, 5.75], [34.75, 25.25, 8.75], [30.109, 36.266, 16.986]], planned_length: 43.4548, driven_length: 43.584, optimal_time: 14.528, step_limit: 88, oracle_steps: 50, min_clearance: 2.6434, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.526, average_visibility: 6.5671, dispersion: 1.9505, characteristic_dimension: 6.992, tortuosity: 1.3395, trap_depth: 8.0929, score: 0.5016}
  - name: bowl-medium-020
    dim: 3
    family: bowl
    tier: medium
    step_limit: 83
    start: {position: [23.08, 42.315, 33.16], heading: -1.093, pitch: 0.0}
    target: {center: [43.405, 19.513, 42.317], radius: 2.0}
    obstacles:
      - {center: [33.79, 25.986, 37.888], radius: 3.0}
      - {center: [36.318, 27.814, 36.045], radius: 3.0}
      - {center: [33.928, 27.855, 40.669], radius: 3.0}
      - {center: [33.152, 25.182, 34.953], radius: 3.0}
      - {center: [37.282, 30.392, 37.974], radius: 3.0}
      - {center: [30.89, 25.845, 40.054], radius: 3.0}
      - {center: [35.644, 27.48, 32.791], radius: 3.0}
      - {center: [35.032, 30.805, 41.645], radius: 3.0}
      - {center: [30.04, 24.319, 35.791], radius: 3.0}
      - {center: [37.965, 31.282, 34.755], radius: 3.0}
      - {center: [30.699, 28.261, 42.576], radius: 3.0}
      - {center: [32.709, 25.897, 31.447], radius: 3.0}
      - {center: [36.962, 33.358, 39.8], radius: 3.0}
      - {center: [27.808, 25.093, 38.756], radius: 3.0}
      - {center: [36.681, 30.291, 31.222], radius: 3.0}
      - {center: [32.406, 31.733, 43.516], radius: 3.0}
      - {center: [29.017, 24.654, 32.629], radius: 3.0}
      - {center: [38.101, 34.396, 35.939], radius: 3.0}
      - {center: [27.45, 27.687, 42.091], radius: 3.0}
      - {center: [33.504, 28.208, 29.17], radius: 3.0}
      - {center: [34.955, 34.952, 41.957], radius: 3.0}
      - {center: [26.014, 24.873, 35.922], radius: 3.0}
      - {center: [37.396, 33.574, 31.542], radius: 3.0}
      - {center: [29.07, 31.499, 44.071], radius: 3.0}
      - {center: [29.318, 26.234, 29.627], radius: 3.0}
      - {center: [36.971, 36.78, 38.118], radius: 3.0}
      - {center: [24.807, 27.008, 39.998], radius: 3.0}
      - {center: [34.61, 31.366, 28.309], radius: 3.0}
      - {center: [31.909, 35.398, 43.559], radius: 3.0}
      - {center: [25.456, 25.537, 32.546], radius: 3.0}
      - {center: [37.281, 36.655, 33.199], radius: 3.0}
      - {center: [25.768, 30.71, 43.165], radius: 3.0}
      - {center: [30.376, 28.839, 27.497], radius: 3.0}
      - {center: [34.679, 38.181, 40.422], radius: 3.0}
      - {center: [23.155, 26.794, 36.864], radius: 3.0}
      - {center: [35.375, 34.795, 28.881], radius: 3.0}
      - {center: [28.398, 34.981, 44.045], radius: 3.0}
      - {center: [25.93, 27.225, 29.428], radius: 3.0}
      - {center: [36.08, 39.055, 35.574], radius: 3.0}
      - {center: [23.071, 29.925, 40.93], radius: 3.0}
    oracle: {waypoints: [[23.08, 42.315, 33.16], [33.25, 42.75, 43.75], [35.25, 40.75, 45.75], [39.25, 36.75, 45.25], [43.405, 19.513, 42.317]], planned_length: 41.8037, driven_length: 41.4417, optimal_time: 13.8139, step_limit: 83, oracle_steps: 52, min_clearance: 2.6893, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.6559, dispersion: 1.9408, characteristic_dimension: 7.5233, tortuosity: 1.3109, trap_depth: 7.9088, score: 0.489}
  - name: bowl-medium-021
    dim: 3
    family: bowl
    tier: medium
    step_limit: 89
    start: {position: [7.649, 18.244, 12.75], heading: -0.71, pitch: 0.0}
    target: {center: [41.7, 6.927, 14.478], radius: 2.0}
    obstacles:
      - {center: [28.157, 9.576, 16.254], radius: 3.0}
      - {center: [27.702, 8.403, 12.856], radius: 3.0}
      - {center: [28.786, 12.775, 15.465], radius: 3.0}
      - {center: [26.55, 6.951, 16.691], radius: 3.0}
      - {center: [27.981, 11.076, 10.838], radius: 3.0}
      - {center: [27.643, 12.003, 18.893], radius: 3.0}
      - {center: [25.639, 5.779, 12.955], radius: 3.0}
      - {center: [28.414, 14.841, 12.922], radius: 3.0}
      - {center: [25.552, 7.979, 19.703], radius: 3.0}
      - {center: [26.116, 8.777, 9.149], radius: 3.0}
      - {center: [27.623, 15.37, 17.943], radius: 3.0}
      - {center: [23.918, 4.621, 15.891], radius: 3.0}
      - {center: [27.191, 14.208, 9.495], radius: 3.0}
      - {center: [25.403, 11.363, 21.407], radius: 3.0}
      - {center: [23.872, 5.738, 10.07], radius: 3.0}
      - {center: [27.322, 17.527, 14.61], radius: 3.0}
      - {center: [22.958, 5.876, 19.643], radius: 3.0}
      - {center: [25.169, 11.351, 7.252], radius: 3.0}
      - {center: [25.639, 15.522, 20.619], radius: 3.0}
      - {center: [21.876, 3.807, 13.376], radius: 3.0}
      - {center: [26.282, 17.317, 10.349], radius: 3.0}
      - {center: [22.815, 9.43, 22.337], radius: 3.0}
      - {center: [22.709, 7.555, 7.474], radius: 3.0}
      - {center: [25.682, 18.721, 17.327], radius: 3.0}
      - {center: [20.6, 4.218, 17.828], radius: 3.0}
      - {center: [24.388, 14.669, 6.951], radius: 3.0}
      - {center: [23.188, 14.165, 22.613], radius: 3.0}
      - {center: [20.362, 4.503, 10.35], radius: 3.0}
      - {center: [25.04, 19.64, 12.607], radius: 3.0}
      - {center: [20.211, 7.209, 21.68], radius: 3.0}
      - {center: [21.889, 10.557, 5.874], radius: 3.0}
      - {center: [23.547, 18.433, 20.102], radius: 3.0}
      - {center: [18.645, 3.611, 14.957], radius: 3.0}
      - {center: [23.49, 17.868, 8.168], radius: 3.0}
      - {center: [20.516, 11.956, 23.377], radius: 3.0}
      - {center: [19.291, 6.587, 7.669], radius: 3.0}
      - {center: [23.352, 20.726, 15.559], radius: 3.0}
      - {center: [17.837, 5.47, 19.647], radius: 3.0}
      - {center: [21.166, 14.06, 5.651], radius: 3.0}
      - {center: [21.039, 16.919, 22.177], radius: 3.0}
    oracle: {waypoints: [[7.649, 18.244, 12.75], [20.75, 19.25, 3.25], [23.25, 19.25, 2.75], [26.75, 18.25, 2.75], [31.25, 15.25, 5.75], [41.7, 6.927, 14.478]], planned_length: 44.5462, driven_length: 44.2143, optimal_time: 14.7381, step_limit: 89, oracle_steps: 51, min_clearance: 2.6017, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5352, average_visibility: 6.5308, dispersion: 1.7889, characteristic_dimension: 5.447, tortuosity: 1.24, trap_depth: 6.9673, score: 0.5115}
  - name: bowl-medium-022
    dim: 3
    family: bowl
    tier: medium
    step_limit: 82
    start: {position: [29.435, 15.139, 31.258], heading: 2.248, pitch: 0.0}
    target: {center: [17.333, 42.417, 20.421], radius: 2.0}
    obstacles:
      - {center: [22.566, 33.078, 27.186], radius: 3.0}
      - {center: [24.896, 32.755, 24.43], radius: 3.0}
      - {center: [20.227, 31.022, 25.942], radius: 3.0}
      - {center: [25.235, 33.995, 28.491], radius: 3.0}
      - {center: [23.584, 30.532, 22.278], radius: 3.0}
      - {center: [20.231, 31.683, 29.578], radius: 3.0}
      - {center: [27.968, 33.284, 25.629], radius: 3.0}
      - {center: [19.929, 28.67, 23.65], radius: 3.0}
      - {center: [24.042, 33.368, 31.542], radius: 3.0}
      - {center: [26.953, 30.511, 21.759], radius: 3.0}
      - {center: [18.231, 29.041, 28.457], radius: 3.0}
      - {center: [28.777, 33.715, 29.105], radius: 3.0}
      - {center: [22.366, 27.451, 21.156], radius: 3.0}
      - {center: [21.15, 31.298, 32.857], radius: 3.0}
      - {center: [30.128, 31.424, 23.808], radius: 3.0}
      - {center: [18.113, 26.471, 25.417], radius: 3.0}
      - {center: [27.134, 33.139, 32.785], radius: 3.0}
      - {center: [26.422, 27.583, 20.255], radius: 3.0}
      - {center: [18.38, 28.303, 31.705], radius: 3.0}
      - {center: [31.514, 32.315, 27.798], radius: 3.0}
      - {center: [20.442, 24.862, 22.06], radius: 3.0}
      - {center: [23.761, 31.202, 34.972], radius: 3.0}
      - {center: [30.513, 28.715, 21.832], radius: 3.0}
      - {center: [17.306, 25.23, 28.467], radius: 3.0}
      - {center: [30.403, 32.307, 32.314], radius: 3.0}
      - {center: [24.69, 24.638, 20.049], radius: 3.0}
      - {center: [20.119, 28.156, 34.668], radius: 3.0}
      - {center: [33.055, 30.063, 25.681], radius: 3.0}
      - {center: [18.765, 22.966, 24.434], radius: 3.0}
      - {center: [27.158, 30.9, 35.693], radius: 3.0}
      - {center: [29.496, 25.641, 20.503], radius: 3.0}
      - {center: [17.82, 24.73, 31.907], radius: 3.0}
      - {center: [33.071, 30.728, 30.633], radius: 3.0}
      - {center: [22.565, 22.084, 21.266], radius: 3.0}
      - {center: [23.035, 28.159, 36.693], radius: 3.0}
      - {center: [33.226, 27.204, 23.567], radius: 3.0}
      - {center: [17.979, 21.829, 27.724], radius: 3.0}
      - {center: [30.573, 30.06, 35.039], radius: 3.0}
      - {center: [27.572, 22.623, 20.328], radius: 3.0}
      - {center: [19.674, 24.678, 34.98], radius: 3.0}
    oracle: {waypoints: [[29.435, 15.139, 31.258], [18.75, 17.75, 21.75], [16.75, 20.25, 19.75], [15.25, 23.75, 19.75], [17.333, 42.417, 20.421]], planned_length: 40.9169, driven_length: 40.8877, optimal_time: 13.6292, step_limit: 82, oracle_steps: 49, min_clearance: 2.2844, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.6817, dispersion: 1.2242, characteristic_dimension: 9.5369, tortuosity: 1.2888, trap_depth: 7.6752, score: 0.4409}
  - name: bowl-medium-023
    dim: 3
    family: bowl
    tier: medium
    step_limit: 85
    start: {position: [23.816, 10.963, 19.336], heading: 1.101, pitch: 0.0}
    target: {center: [24.204, 43.671, 11.231], radius: 2.0}
    obstacles:
      - {center: [22.701, 31.468, 13.963], radius: 3.0}
      - {center: [21.294, 32.067, 17.248], radius: 3.0}
      - {center: [25.892, 31.214, 14.962], radius: 3.0}
      - {center: [19.718, 30.702, 13.533], radius: 3.0}
      - {center: [23.821, 31.889, 19.456], radius: 3.0}
      - {center: [24.944, 29.726, 11.716], radius: 3.0}
      - {center: [18.15, 30.94, 17.228], radius: 3.0}
      - {center: [27.611, 30.721, 17.732], radius: 3.0}
      - {center: [20.5, 28.87, 10.857], radius: 3.0}
      - {center: [20.969, 31.193, 21.189], radius: 3.0}
      - {center: [28.078, 28.848, 13.0], radius: 3.0}
      - {center: [16.628, 29.129, 14.521], radius: 3.0}
      - {center: [26.465, 30.443, 21.232], radius: 3.0}
      - {center: [23.725, 27.353, 9.564], radius: 3.0}
      - {center: [17.411, 29.868, 20.35], radius: 3.0}
      - {center: [29.871, 28.545, 16.542], radius: 3.0}
      - {center: [17.669, 27.119, 11.137], radius: 3.0}
      - {center: [23.01, 29.881, 23.476], radius: 3.0}
      - {center: [27.697, 26.435, 10.729], radius: 3.0}
      - {center: [15.086, 27.968, 17.248], radius: 3.0}
      - {center: [29.146, 28.467, 20.873], radius: 3.0}
      - {center: [21.101, 25.362, 8.89], radius: 3.0}
      - {center: [18.636, 28.725, 23.28], radius: 3.0}
      - {center: [30.588, 26.122, 14.282], radius: 3.0}
      - {center: [15.258, 25.79, 13.143], radius: 3.0}
      - {center: [25.88, 28.183, 24.248], radius: 3.0}
      - {center: [25.708, 24.188, 9.05], radius: 3.0}
      - {center: [15.119, 26.929, 20.542], radius: 3.0}
      - {center: [31.04, 26.154, 19.111], radius: 3.0}
      - {center: [18.129, 23.755, 9.744], radius: 3.0}
      - {center: [21.137, 27.341, 25.299], radius: 3.0}
      - {center: [29.747, 23.685, 11.894], radius: 3.0}
      - {center: [13.924, 24.715, 16.225], radius: 3.0}
      - {center: [28.667, 26.121, 23.541], radius: 3.0}
      - {center: [22.789, 22.238, 8.524], radius: 3.0}
      - {center: [16.623, 25.806, 23.567], radius: 3.0}
      - {center: [31.65, 23.674, 16.618], radius: 3.0}
      - {center: [15.626, 22.478, 11.959], radius: 3.0}
      - {center: [24.204, 25.625, 26.005], radius: 3.0}
      - {center: [27.596, 21.419, 10.128], radius: 3.0}
    oracle: {waypoints: [[23.816, 10.963, 19.336], [34.75, 20.75, 11.25], [35.25, 23.25, 11.25], [35.25, 27.75, 11.25], [24.204, 43.671, 11.231]], planned_length: 43.1819, driven_length: 42.4029, optimal_time: 14.1343, step_limit: 85, oracle_steps: 49, min_clearance: 2.3922, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5196, average_visibility: 6.7129, dispersion: 1.1916, characteristic_dimension: 9.536, tortuosity: 1.2814, trap_depth: 8.2095, score: 0.4383}
  - name: bowl-medium-024
    dim: 3
    family: bowl
    tier: medium
    step_limit: 91
    start: {position: [7.685, 42.744, 12.259], heading: -1.042, pitch: 0.0}
    target: {center: [8.287, 7.575, 8.707], radius: 2.0}
    obstacles:
      - {center: [6.491, 21.263, 10.98], radius: 3.0}
      - {center: [9.855, 21.676, 9.698], radius: 3.0}
      - {center: [7.308, 21.401, 14.229], radius: 3.0}
      - {center: [5.956, 22.226, 8.072], radius: 3.0}
      - {center: [11.876, 22.122, 12.346], radius: 3.0}
      - {center: [3.814, 22.117, 13.265], radius: 3.0}
      - {center: [9.627, 23.107, 6.69], radius: 3.0}
      - {center: [9.812, 22.382, 16.137], radius: 3.0}
      - {center: [2.88, 23.221, 8.891], radius: 3.0}
      - {center: [13.445, 23.549, 9.677], radius: 3.0}
      - {center: [4.747, 22.933, 16.536], radius: 3.0}
      - {center: [6.586, 24.334, 5.217], radius: 3.0}
      - {center: [13.151, 23.663, 15.215], radius: 3.0}
      - {center: [1.156, 23.991, 12.18], radius: 3.0}
      - {center: [12.386, 25.01, 6.233], radius: 3.0}
      - {center: [8.044, 23.918, 18.539], radius: 3.0}
      - {center: [2.773, 25.293, 6.274], radius: 3.0}
      - {center: [15.264, 25.159, 11.962], radius: 3.0}
      - {center: [1.943, 24.721, 16.282], radius: 3.0}
      - {center: [8.961, 26.312, 3.95], radius: 3.0}
      - {center: [12.227, 25.169, 18.061], radius: 3.0}
      - {center: [0.062, 26.028, 9.74], radius: 3.0}
      - {center: [14.891, 26.711, 7.724], radius: 3.0}
      - {center: [5.219, 25.595, 19.377], radius: 3.0}
      - {center: [4.431, 27.348, 4.122], radius: 3.0}
      - {center: [15.499, 26.663, 15.027], radius: 3.0}
      - {center: [11.876, 28.14, 4.266], radius: 3.0}
      - {center: [9.88, 26.734, 20.082], radius: 3.0}
      - {center: [0.55, 28.122, 6.998], radius: 3.0}
      - {center: [16.421, 28.271, 10.458], radius: 3.0}
      - {center: [2.307, 27.427, 18.662], radius: 3.0}
      - {center: [7.167, 29.311, 3.072], radius: 3.0}
      - {center: [14.213, 28.153, 17.967], radius: 3.0}
      - {center: [14.47, 29.815, 6.037], radius: 3.0}
      - {center: [6.818, 28.418, 20.807], radius: 3.0}
      - {center: [2.426, 30.19, 4.762], radius: 3.0}
      - {center: [16.581, 29.754, 13.717], radius: 3.0}
      - {center: [0.074, 29.4, 16.66], radius: 3.0}
    oracle: {waypoints: [[7.685, 42.744, 12.259], [18.75, 32.75, 8.25], [19.25, 32.25, 7.75], [21.25, 30.25, 7.75], [21.25, 26.25, 7.75], [17.25, 19.25, 8.75], [8.287, 7.575, 8.707]], planned_length: 45.977, driven_length: 45.2372, optimal_time: 15.0791, step_limit: 91, oracle_steps: 50, min_clearance: 2.3706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.7271, dispersion: 1.0595, characteristic_dimension: 9.5725, tortuosity: 1.3005, trap_depth: 7.0866, score: 0.4369}
  - name: bowl-medium-025
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [9.976, 15.173, 41.524], heading: -0.169, pitch: 0.0}
    target: {center: [41.626, 6.298, 32.436], radius: 2.0}
    obstacles:
      - {center: [29.371, 8.735, 35.167], radius: 3.0}
      - {center: [30.101, 8.57, 38.713], radius: 3.0}
      - {center: [27.967, 5.698, 34.932], radius: 3.0}
      - {center: [29.696, 11.74, 35.896], radius: 3.0}
      - {center: [28.879, 5.65, 39.842], radius: 3.0}
      - {center: [27.192, 8.198, 32.324], radius: 3.0}
      - {center: [30.104, 11.693, 39.896], radius: 3.0}
      - {center: [26.67, 3.386, 36.892], radius: 3.0}
      - {center: [27.965, 12.656, 33.196], radius: 3.0}
      - {center: [29.025, 7.743, 42.528], radius: 3.0}
      - {center: [25.196, 5.326, 32.399], radius: 3.0}
      - {center: [29.169, 14.61, 38.014], radius: 3.0}
      - {center: [26.47, 3.223, 40.577], radius: 3.0}
      - {center: [25.578, 10.849, 30.869], radius: 3.0}
      - {center: [29.058, 11.587, 43.111], radius: 3.0}
      - {center: [23.981, 2.608, 35.042], radius: 3.0}
      - {center: [27.249, 15.616, 34.567], radius: 3.0}
      - {center: [26.896, 5.609, 43.954], radius: 3.0}
      - {center: [23.274, 7.307, 30.527], radius: 3.0}
      - {center: [28.347, 15.373, 41.16], radius: 3.0}
      - {center: [23.75, 1.712, 39.335], radius: 3.0}
      - {center: [24.658, 14.055, 31.288], radius: 3.0}
      - {center: [27.303, 9.872, 45.428], radius: 3.0}
      - {center: [21.678, 3.636, 32.775], radius: 3.0}
      - {center: [26.629, 17.449, 37.37], radius: 3.0}
      - {center: [24.269, 3.433, 43.684], radius: 3.0}
      - {center: [21.993, 10.41, 29.788], radius: 3.0}
      - {center: [27.057, 14.524, 44.25], radius: 3.0}
      - {center: [21.108, 1.503, 37.095], radius: 3.0}
      - {center: [24.071, 16.883, 33.239], radius: 3.0}
      - {center: [24.977, 7.46, 46.439], radius: 3.0}
      - {center: [19.9, 6.064, 30.964], radius: 3.0}
      - {center: [25.784, 17.874, 40.768], radius: 3.0}
      - {center: [21.464, 1.985, 42.084], radius: 3.0}
      - {center: [21.196, 13.805, 30.451], radius: 3.0}
      - {center: [25.218, 12.526, 46.552], radius: 3.0}
      - {center: [18.811, 2.727, 34.653], radius: 3.0}
      - {center: [23.511, 18.701, 36.268], radius: 3.0}
      - {center: [22.272, 5.143, 46.035], radius: 3.0}
      - {center: [18.663, 9.348, 30.205], radius: 3.0}
    oracle: {waypoints: [[9.976, 15.173, 41.524], [20.25, 21.75, 32.75], [23.75, 21.75, 30.25], [26.25, 21.25, 30.25], [30.75, 17.25, 30.25], [41.626, 6.298, 32.436]], planned_length: 43.4868, driven_length: 42.689, optimal_time: 14.2297, step_limit: 86, oracle_steps: 50, min_clearance: 2.7336, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5279, average_visibility: 6.7531, dispersion: 1.2, characteristic_dimension: 9.6625, tortuosity: 1.2751, trap_depth: 7.9488, score: 0.4347}
  - name: bowl-medium-026
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [35.139, 21.788, 35.171], heading: -2.134, pitch: 0.0}
    target: {center: [6.166, 6.263, 39.699], radius: 2.0}
    obstacles:
      - {center: [16.743, 12.033, 36.331], radius: 3.0}
      - {center: [16.585, 13.74, 39.523], radius: 3.0}
      - {center: [15.601, 14.588, 34.483], radius: 3.0}
      - {center: [18.694, 10.34, 38.061], radius: 3.0}
      - {center: [15.577, 16.887, 38.916], radius: 3.0}
      - {center: [17.535, 11.929, 32.798], radius: 3.0}
      - {center: [18.906, 12.393, 41.511], radius: 3.0}
      - {center: [15.178, 17.85, 34.718], radius: 3.0}
      - {center: [20.195, 9.148, 35.331], radius: 3.0}
      - {center: [17.283, 16.969, 41.866], radius: 3.0}
      - {center: [16.968, 14.862, 30.977], radius: 3.0}
      - {center: [21.339, 9.956, 40.48], radius: 3.0}
      - {center: [15.698, 20.12, 37.585], radius: 3.0}
      - {center: [20.322, 10.257, 31.707], radius: 3.0}
      - {center: [20.002, 14.807, 43.612], radius: 3.0}
      - {center: [16.296, 18.723, 31.678], radius: 3.0}
      - {center: [22.937, 8.387, 37.08], radius: 3.0}
      - {center: [17.501, 20.252, 41.329], radius: 3.0}
      - {center: [19.452, 13.549, 29.181], radius: 3.0}
      - {center: [22.87, 11.656, 42.914], radius: 3.0}
      - {center: [16.411, 21.821, 34.789], radius: 3.0}
      - {center: [23.252, 8.914, 32.66], radius: 3.0}
      - {center: [20.365, 18.124, 44.118], radius: 3.0}
      - {center: [18.337, 18.001, 29.068], radius: 3.0}
      - {center: [25.021, 9.102, 39.677], radius: 3.0}
      - {center: [17.817, 22.875, 39.154], radius: 3.0}
      - {center: [22.413, 11.812, 28.982], radius: 3.0}
      - {center: [23.608, 14.605, 44.555], radius: 3.0}
      - {center: [17.838, 22.086, 31.637], radius: 3.0}
      - {center: [25.888, 8.495, 34.901], radius: 3.0}
      - {center: [20.475, 21.458, 43.057], radius: 3.0}
      - {center: [21.039, 16.359, 27.536], radius: 3.0}
      - {center: [26.367, 11.171, 42.195], radius: 3.0}
      - {center: [18.586, 24.38, 36.045], radius: 3.0}
      - {center: [25.419, 10.419, 30.255], radius: 3.0}
      - {center: [23.832, 18.139, 44.916], radius: 3.0}
      - {center: [19.988, 21.137, 28.95], radius: 3.0}
      - {center: [27.95, 9.313, 37.707], radius: 3.0}
      - {center: [20.73, 24.137, 40.69], radius: 3.0}
      - {center: [24.09, 14.473, 27.401], radius: 3.0}
    oracle: {waypoints: [[35.139, 21.788, 35.171], [31.25, 10.75, 45.25], [29.75, 9.25, 46.25], [27.75, 7.25, 46.25], [20.25, 6.25, 44.75], [6.166, 6.263, 39.699]], planned_length: 43.2946, driven_length: 43.3168, optimal_time: 14.4389, step_limit: 87, oracle_steps: 52, min_clearance: 2.3566, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5242, average_visibility: 6.6293, dispersion: 2.4419, characteristic_dimension: 7.412, tortuosity: 1.3048, trap_depth: 7.4088, score: 0.5007}
  - name: bowl-medium-027
    dim: 3
    family: bowl
    tier: medium
    step_limit: 92
    start: {position: [28.773, 18.175, 20.629], heading: 1.865, pitch: 0.0}
    target: {center: [8.203, 43.411, 25.044], radius: 2.0}
    obstacles:
      - {center: [15.561, 32.558, 22.046], radius: 3.0}
      - {center: [15.321, 31.466, 25.493], radius: 3.0}
      - {center: [18.434, 34.254, 22.389], radius: 3.0}
      - {center: [13.622, 30.138, 21.819], radius: 3.0}
      - {center: [18.078, 32.559, 27.073], radius: 3.0}
      - {center: [17.437, 33.155, 19.005], radius: 3.0}
      - {center: [13.609, 28.599, 25.533], radius: 3.0}
      - {center: [20.964, 34.484, 24.491], radius: 3.0}
      - {center: [14.308, 29.801, 18.572], radius: 3.0}
      - {center: [16.952, 29.868, 28.836], radius: 3.0}
      - {center: [20.721, 34.299, 19.389], radius: 3.0}
      - {center: [12.556, 26.787, 22.612], radius: 3.0}
      - {center: [21.491, 32.874, 27.773], radius: 3.0}
      - {center: [17.122, 31.02, 16.342], radius: 3.0}
      - {center: [14.758, 26.74, 28.115], radius: 3.0}
      - {center: [23.467, 34.571, 22.258], radius: 3.0}
      - {center: [13.289, 26.62, 18.611], radius: 3.0}
      - {center: [20.018, 29.794, 30.145], radius: 3.0}
      - {center: [21.011, 32.702, 16.475], radius: 3.0}
      - {center: [13.017, 24.416, 24.92], radius: 3.0}
      - {center: [24.485, 33.227, 26.313], radius: 3.0}
      - {center: [16.059, 27.977, 15.386], radius: 3.0}
      - {center: [17.343, 26.14, 30.2], radius: 3.0}
      - {center: [24.587, 33.678, 19.185], radius: 3.0}
      - {center: [12.946, 23.697, 20.326], radius: 3.0}
      - {center: [23.39, 30.26, 29.798], radius: 3.0}
      - {center: [20.217, 30.073, 14.408], radius: 3.0}
      - {center: [14.782, 23.05, 27.556], radius: 3.0}
      - {center: [26.593, 33.083, 23.561], radius: 3.0}
      - {center: [15.054, 24.702, 16.027], radius: 3.0}
      - {center: [20.699, 26.362, 31.167], radius: 3.0}
      - {center: [24.507, 31.788, 16.225], radius: 3.0}
      - {center: [13.639, 21.457, 22.96], radius: 3.0}
      - {center: [26.391, 30.682, 27.971], radius: 3.0}
      - {center: [18.962, 26.84, 13.647], radius: 3.0}
      - {center: [17.598, 22.628, 29.693], radius: 3.0}
      - {center: [27.583, 32.122, 20.269], radius: 3.0}
      - {center: [14.685, 21.72, 17.966], radius: 3.0}
      - {center: [24.206, 26.955, 30.722], radius: 3.0}
      - {center: [23.571, 29.054, 14.094], radius: 3.0}
    oracle: {waypoints: [[28.773, 18.175, 20.629], [28.25, 27.75, 11.25], [27.25, 30.25, 9.75], [24.75, 32.75, 9.75], [21.25, 36.25, 12.25], [20.75, 36.75, 12.75], [12.25, 43.25, 21.25], [8.203, 43.411, 25.044]], planned_length: 45.6577, driven_length: 45.5652, optimal_time: 15.1884, step_limit: 92, oracle_steps: 55, min_clearance: 2.6581, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4977, average_visibility: 6.7753, dispersion: 1.1159, characteristic_dimension: 9.4988, tortuosity: 1.3897, trap_depth: 7.7826, score: 0.4466}
  - name: bowl-medium-028
    dim: 3
    family: bowl
    tier: medium
    step_limit: 92
    start: {position: [40.559, 5.232, 15.764], heading: 2.905, pitch: 0.0}
    target: {center: [7.544, 7.65, 10.363], radius: 2.0}
    obstacles:
      - {center: [20.943, 8.932, 11.374], radius: 3.0}
      - {center: [20.65, 5.794, 13.163], radius: 3.0}
      - {center: [21.101, 10.897, 14.088], radius: 3.0}
      - {center: [21.832, 6.878, 9.216], radius: 3.0}
      - {center: [20.851, 6.5, 16.442], radius: 3.0}
      - {center: [22.406, 12.21, 10.89], radius: 3.0}
      - {center: [21.934, 3.397, 11.225], radius: 3.0}
      - {center: [21.696, 10.649, 17.321], radius: 3.0}
      - {center: [23.429, 9.256, 7.507], radius: 3.0}
      - {center: [21.813, 3.249, 16.09], radius: 3.0}
      - {center: [23.208, 14.011, 13.781], radius: 3.0}
      - {center: [23.628, 3.957, 8.104], radius: 3.0}
      - {center: [22.278, 7.663, 19.416], radius: 3.0}
      - {center: [24.683, 12.726, 8.381], radius: 3.0}
      - {center: [23.259, 1.028, 13.244], radius: 3.0}
      - {center: [23.664, 13.343, 17.679], radius: 3.0}
      - {center: [25.34, 6.98, 5.982], radius: 3.0}
      - {center: [23.174, 3.615, 19.111], radius: 3.0}
      - {center: [25.472, 15.268, 11.68], radius: 3.0}
      - {center: [25.056, 1.192, 9.322], radius: 3.0}
      - {center: [24.082, 10.179, 20.696], radius: 3.0}
      - {center: [26.755, 11.206, 6.213], radius: 3.0}
      - {center: [24.539, 0.344, 16.292], radius: 3.0}
      - {center: [25.882, 15.471, 16.248], radius: 3.0}
      - {center: [26.929, 3.97, 6.097], radius: 3.0}
      - {center: [24.77, 5.58, 21.414], radius: 3.0}
      - {center: [27.696, 14.878, 9.087], radius: 3.0}
      - {center: [26.165, 12.935, 20.374], radius: 3.0}
      - {center: [28.57, 8.461, 5.065], radius: 3.0}
      - {center: [25.929, 1.243, 19.375], radius: 3.0}
      - {center: [28.186, 16.434, 13.777], radius: 3.0}
      - {center: [28.285, 1.151, 7.726], radius: 3.0}
      - {center: [26.631, 8.396, 22.478], radius: 3.0}
      - {center: [29.754, 13.031, 6.861], radius: 3.0}
      - {center: [28.429, 15.122, 18.691], radius: 3.0}
      - {center: [30.126, 5.249, 5.293], radius: 3.0}
      - {center: [27.529, 3.407, 21.743], radius: 3.0}
      - {center: [30.432, 15.967, 11.016], radius: 3.0}
    oracle: {waypoints: [[40.559, 5.232, 15.764], [30.25, 5.75, 26.25], [27.25, 5.25, 27.25], [22.25, 5.75, 26.75], [9.25, 5.75, 13.75], [7.544, 7.65, 10.363]], planned_length: 45.5918, driven_length: 45.769, optimal_time: 15.2563, step_limit: 92, oracle_steps: 57, min_clearance: 2.7891, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5461, average_visibility: 6.6001, dispersion: 2.192, characteristic_dimension: 9.5602, tortuosity: 1.3593, trap_depth: 8.2388, score: 0.4681}
  - name: bowl-medium-029
    dim: 3
    family: bowl
    tier: medium
    step_limit: 88
    start: {position: [40.775, 11.797, 12.334], heading: 2.425, pitch: 0.0}
    target: {center: [21.217, 37.019, 7.155], radius: 2.0}
    obstacles:
      - {center: [27.795, 28.254, 9.726], radius: 3.0}
      - {center: [27.933, 27.352, 6.219], radius: 3.0}
      - {center: [25.44, 26.029, 10.593], radius: 3.0}
      - {center: [30.573, 29.37, 8.884], radius: 3.0}
      - {center: [25.831, 24.767, 5.777], radius: 3.0}
      - {center: [27.622, 27.399, 13.241], radius: 3.0}
      - {center: [31.001, 28.061, 5.107], radius: 3.0}
      - {center: [24.055, 23.273, 9.427], radius: 3.0}
      - {center: [31.608, 29.381, 12.055], radius: 3.0}
      - {center: [28.128, 24.589, 3.264], radius: 3.0}
      - {center: [25.673, 24.619, 14.084], radius: 3.0}
      - {center: [33.735, 29.161, 7.166], radius: 3.0}
      - {center: [24.539, 21.544, 6.199], radius: 3.0}
      - {center: [30.412, 27.66, 15.215], radius: 3.0}
      - {center: [31.76, 25.842, 2.67], radius: 3.0}
      - {center: [23.989, 21.499, 12.274], radius: 3.0}
      - {center: [34.806, 29.355, 11.089], radius: 3.0}
      - {center: [27.115, 21.429, 2.938], radius: 3.0}
      - {center: [27.887, 24.54, 16.578], radius: 3.0}
      - {center: [35.21, 27.487, 4.68], radius: 3.0}
      - {center: [23.899, 19.217, 8.522], radius: 3.0}
      - {center: [33.762, 27.945, 15.192], radius: 3.0}
      - {center: [31.141, 22.788, 1.372], radius: 3.0}
      - {center: [25.393, 20.902, 15.301], radius: 3.0}
      - {center: [37.146, 28.394, 8.809], radius: 3.0}
      - {center: [25.977, 18.53, 4.356], radius: 3.0}
      - {center: [31.09, 24.958, 17.755], radius: 3.0}
      - {center: [35.349, 24.833, 2.472], radius: 3.0}
      - {center: [24.283, 17.858, 11.692], radius: 3.0}
      - {center: [36.88, 27.739, 13.649], radius: 3.0}
      - {center: [29.876, 19.527, 1.509], radius: 3.0}
      - {center: [27.981, 21.087, 17.671], radius: 3.0}
      - {center: [38.355, 26.47, 6.112], radius: 3.0}
      - {center: [25.37, 16.303, 7.038], radius: 3.0}
      - {center: [34.609, 25.317, 17.455], radius: 3.0}
      - {center: [34.495, 21.609, 1.229], radius: 3.0}
      - {center: [25.84, 17.411, 14.872], radius: 3.0}
      - {center: [39.222, 26.732, 11.14], radius: 3.0}
      - {center: [28.615, 16.565, 3.084], radius: 3.0}
      - {center: [31.332, 21.619, 18.844], radius: 3.0}
    oracle: {waypoints: [[40.775, 11.797, 12.334], [40.25, 27.25, 18.25], [38.75, 29.25, 18.75], [36.25, 31.75, 18.75], [29.75, 37.25, 12.25], [21.217, 37.019, 7.155]], planned_length: 43.2933, driven_length: 43.5444, optimal_time: 14.5148, step_limit: 88, oracle_steps: 51, min_clearance: 2.4983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5124, average_visibility: 6.7166, dispersion: 1.2267, characteristic_dimension: 9.5816, tortuosity: 1.3389, trap_depth: 8.201, score: 0.4441}
  - name: bowl-medium-030
    dim: 3
    family: bowl
    tier: medium
    step_limit: 92
    start: {position: [17.405, 43.366, 24.442], heading: -1.31, pitch: 0.0}
    target: {center: [32.371, 11.308, 22.593], radius: 2.0}
    obstacles:
      - {center: [25.906, 21.423, 23.837], radius: 3.0}
      - {center: [27.017, 22.381, 20.523], radius: 3.0}
      - {center: [28.361, 22.969, 25.518], radius: 3.0}
      - {center: [23.314, 21.055, 22.159], radius: 3.0}
      - {center: [29.705, 24.36, 20.913], radius: 3.0}
      - {center: [25.241, 22.155, 27.321], radius: 3.0}
      - {center: [24.331, 22.485, 18.542], radius: 3.0}
      - {center: [30.638, 25.304, 25.03], radius: 3.0}
      - {center: [21.425, 21.258, 24.901], radius: 3.0}
      - {center: [28.354, 25.147, 17.885], radius: 3.0}
      - {center: [27.459, 24.341, 28.914], radius: 3.0}
      - {center: [20.936, 22.079, 19.651], radius: 3.0}
      - {center: [31.542, 27.146, 21.959], radius: 3.0}
      - {center: [22.017, 22.576, 28.407], radius: 3.0}
      - {center: [24.865, 24.859, 16.192], radius: 3.0}
      - {center: [30.288, 26.962, 27.925], radius: 3.0}
      - {center: [18.751, 22.104, 23.086], radius: 3.0}
      - {center: [30.136, 27.954, 18.131], radius: 3.0}
      - {center: [24.698, 24.939, 30.687], radius: 3.0}
      - {center: [20.692, 24.107, 17.007], radius: 3.0}
      - {center: [32.008, 29.203, 24.562], radius: 3.0}
      - {center: [18.853, 23.145, 27.424], radius: 3.0}
      - {center: [26.541, 27.677, 15.391], radius: 3.0}
      - {center: [28.244, 27.85, 30.48], radius: 3.0}
      - {center: [17.476, 23.657, 20.336], radius: 3.0}
      - {center: [31.463, 30.451, 20.058], radius: 3.0}
      - {center: [21.287, 25.325, 30.882], radius: 3.0}
      - {center: [21.837, 26.741, 15.089], radius: 3.0}
      - {center: [31.048, 30.568, 27.604], radius: 3.0}
      - {center: [16.463, 24.153, 25.096], radius: 3.0}
      - {center: [28.446, 30.511, 16.159], radius: 3.0}
      - {center: [25.11, 28.288, 32.007], radius: 3.0}
      - {center: [17.6, 25.862, 17.587], radius: 3.0}
      - {center: [31.769, 32.414, 22.986], radius: 3.0}
      - {center: [18.029, 25.868, 29.581], radius: 3.0}
      - {center: [23.755, 29.665, 14.42], radius: 3.0}
      - {center: [28.782, 31.347, 30.249], radius: 3.0}
      - {center: [15.266, 25.754, 22.13], radius: 3.0}
      - {center: [29.856, 33.036, 18.275], radius: 3.0}
      - {center: [21.536, 28.601, 32.146], radius: 3.0}
    oracle: {waypoints: [[17.405, 43.366, 24.442], [25.75, 33.75, 34.25], [27.25, 32.25, 35.75], [30.25, 28.25, 35.75], [30.75, 26.25, 35.25], [32.25, 23.75, 32.75], [32.371, 11.308, 22.593]], planned_length: 45.6936, driven_length: 45.8852, optimal_time: 15.2951, step_limit: 92, oracle_steps: 55, min_clearance: 2.7386, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.7134, dispersion: 1.1449, characteristic_dimension: 9.5566, tortuosity: 1.2898, trap_depth: 7.903, score: 0.4383}
  - name: bowl-medium-031
    dim: 3
    family: bowl
    tier: medium
    step_limit: 89
    start: {position: [10.628, 40.603, 29.715], heading: -1.557, pitch: 0.0}
    target: {center: [14.347, 11.096, 37.27], radius: 2.0}
    obstacles:
      - {center: [11.936, 21.592, 33.638], radius: 3.0}
      - {center: [15.452, 22.083, 32.911], radius: 3.0}
      - {center: [12.013, 22.864, 36.74], radius: 3.0}
      - {center: [11.968, 21.503, 30.53], radius: 3.0}
      - {center: [16.806, 23.636, 35.566], radius: 3.0}
      - {center: [8.765, 22.708, 34.987], radius: 3.0}
      - {center: [15.765, 22.446, 29.606], radius: 3.0}
      - {center: [13.953, 24.759, 38.616], radius: 3.0}
      - {center: [8.715, 22.231, 30.405], radius: 3.0}
      - {center: [18.793, 24.372, 32.896], radius: 3.0}
      - {center: [8.894, 24.64, 37.9], radius: 3.0}
      - {center: [13.025, 22.678, 27.29], radius: 3.0}
      - {center: [17.294, 26.173, 37.924], radius: 3.0}
      - {center: [6.26, 23.725, 32.879], radius: 3.0}
      - {center: [18.389, 24.502, 29.031], radius: 3.0}
      - {center: [11.584, 26.688, 40.004], radius: 3.0}
      - {center: [9.007, 23.336, 27.266], radius: 3.0}
      - {center: [19.931, 26.872, 34.787], radius: 3.0}
      - {center: [6.073, 25.814, 36.563], radius: 3.0}
      - {center: [15.446, 24.492, 25.873], radius: 3.0}
      - {center: [15.651, 28.339, 39.881], radius: 3.0}
      - {center: [5.556, 24.704, 29.741], radius: 3.0}
      - {center: [20.36, 26.942, 30.279], radius: 3.0}
      - {center: [8.514, 28.098, 39.711], radius: 3.0}
      - {center: [10.916, 24.836, 24.878], radius: 3.0}
      - {center: [19.369, 29.279, 37.153], radius: 3.0}
      - {center: [4.22, 26.751, 33.823], radius: 3.0}
      - {center: [18.059, 26.742, 26.065], radius: 3.0}
      - {center: [12.8, 30.088, 40.805], radius: 3.0}
      - {center: [6.452, 25.881, 26.586], radius: 3.0}
      - {center: [21.124, 29.491, 32.551], radius: 3.0}
      - {center: [5.686, 29.153, 37.913], radius: 3.0}
      - {center: [13.641, 26.758, 23.73], radius: 3.0}
      - {center: [17.355, 31.405, 39.139], radius: 3.0}
      - {center: [3.732, 27.694, 30.436], radius: 3.0}
      - {center: [20.058, 29.259, 27.597], radius: 3.0}
      - {center: [9.524, 31.434, 40.362], radius: 3.0}
      - {center: [8.591, 27.4, 24.153], radius: 3.0}
      - {center: [20.449, 31.929, 35.091], radius: 3.0}
      - {center: [3.784, 30.039, 35.001], radius: 3.0}
    oracle: {waypoints: [[10.628, 40.603, 29.715], [20.25, 31.25, 22.25], [21.75, 29.25, 22.25], [22.75, 25.75, 22.75], [22.75, 21.25, 27.25], [14.347, 11.096, 37.27]], planned_length: 44.45, driven_length: 44.0697, optimal_time: 14.6899, step_limit: 89, oracle_steps: 52, min_clearance: 2.7688, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5076, average_visibility: 6.7127, dispersion: 1.2924, characteristic_dimension: 9.5681, tortuosity: 1.4486, trap_depth: 8.217, score: 0.4553}
  - name: bowl-medium-032
    dim: 3
    family: bowl
    tier: medium
    step_limit: 91
    start: {position: [16.932, 9.464, 30.8], heading: 1.649, pitch: 0.0}
    target: {center: [10.463, 43.137, 33.665], radius: 2.0}
    obstacles:
      - {center: [13.759, 29.982, 31.323], radius: 3.0}
      - {center: [10.249, 29.083, 31.253], radius: 3.0}
      - {center: [14.246, 29.338, 34.578], radius: 3.0}
      - {center: [13.291, 29.46, 28.294], radius: 3.0}
      - {center: [9.448, 27.978, 34.324], radius: 3.0}
      - {center: [17.187, 29.404, 32.343], radius: 3.0}
      - {center: [9.525, 28.058, 28.158], radius: 3.0}
      - {center: [12.797, 27.7, 37.046], radius: 3.0}
      - {center: [16.555, 28.979, 27.799], radius: 3.0}
      - {center: [7.202, 26.58, 32.173], radius: 3.0}
      - {center: [17.667, 28.074, 35.542], radius: 3.0}
      - {center: [11.929, 27.594, 25.526], radius: 3.0}
      - {center: [9.562, 25.921, 37.15], radius: 3.0}
      - {center: [19.471, 28.195, 30.091], radius: 3.0}
      - {center: [7.081, 25.73, 28.381], radius: 3.0}
      - {center: [15.526, 26.273, 38.375], radius: 3.0}
      - {center: [15.952, 27.263, 24.998], radius: 3.0}
      - {center: [6.608, 24.417, 34.64], radius: 3.0}
      - {center: [20.386, 26.887, 34.019], radius: 3.0}
      - {center: [9.544, 25.354, 24.855], radius: 3.0}
      - {center: [11.68, 24.315, 39.188], radius: 3.0}
      - {center: [19.838, 26.679, 27.113], radius: 3.0}
      - {center: [5.572, 23.434, 30.342], radius: 3.0}
      - {center: [18.659, 25.078, 37.87], radius: 3.0}
      - {center: [13.904, 25.179, 23.248], radius: 3.0}
      - {center: [7.744, 22.571, 37.288], radius: 3.0}
      - {center: [21.934, 25.581, 31.24], radius: 3.0}
      - {center: [7.237, 22.986, 25.856], radius: 3.0}
      - {center: [14.801, 23.01, 39.96], radius: 3.0}
      - {center: [18.646, 24.842, 24.402], radius: 3.0}
      - {center: [5.405, 21.326, 33.131], radius: 3.0}
      - {center: [21.31, 23.917, 35.876], radius: 3.0}
      - {center: [11.267, 22.862, 22.906], radius: 3.0}
      - {center: [10.227, 21.038, 39.29], radius: 3.0}
      - {center: [22.049, 24.036, 28.047], radius: 3.0}
      - {center: [5.748, 20.669, 28.112], radius: 3.0}
      - {center: [18.11, 21.865, 39.265], radius: 3.0}
      - {center: [16.367, 22.714, 22.648], radius: 3.0}
      - {center: [6.68, 19.493, 35.934], radius: 3.0}
      - {center: [22.875, 22.631, 32.913], radius: 3.0}
    oracle: {waypoints: [[16.932, 9.464, 30.8], [27.25, 19.75, 30.75], [28.25, 21.25, 31.75], [28.25, 22.25, 31.75], [28.25, 22.75, 31.75], [28.25, 24.75, 31.75], [26.25, 28.75, 33.25], [11.75, 43.25, 33.75], [10.463, 43.137, 33.665]], planned_length: 46.6548, driven_length: 45.3005, optimal_time: 15.1002, step_limit: 91, oracle_steps: 52, min_clearance: 2.3297, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4996, average_visibility: 6.7327, dispersion: 1.0284, characteristic_dimension: 9.5466, tortuosity: 1.3559, trap_depth: 7.2819, score: 0.4421}
  - name: bowl-medium-033
    dim: 3
    family: bowl
    tier: medium
    step_limit: 87
    start: {position: [41.673, 26.964, 8.437], heading: 2.515, pitch: 0.0}
    target: {center: [8.495, 33.471, 15.564], radius: 2.0}
    obstacles:
      - {center: [20.302, 31.198, 13.841], radius: 3.0}
      - {center: [21.435, 34.404, 15.095], radius: 3.0}
      - {center: [20.244, 32.062, 10.601], radius: 3.0}
      - {center: [21.452, 30.429, 16.626], radius: 3.0}
      - {center: [21.953, 36.384, 12.429], radius: 3.0}
      - {center: [20.428, 28.473, 11.459], radius: 3.0}
      - {center: [23.107, 33.852, 17.932], radius: 3.0}
      - {center: [21.449, 34.404, 8.617], radius: 3.0}
      - {center: [21.798, 27.248, 15.684], radius: 3.0}
      - {center: [23.905, 37.61, 14.94], radius: 3.0}
      - {center: [21.052, 29.332, 8.126], radius: 3.0}
      - {center: [23.924, 30.607, 19.244], radius: 3.0}
      - {center: [23.389, 37.442, 9.42], radius: 3.0}
      - {center: [21.904, 25.502, 12.32], radius: 3.0}
      - {center: [25.505, 36.223, 18.202], radius: 3.0}
      - {center: [22.391, 32.456, 6.052], radius: 3.0}
      - {center: [24.079, 26.713, 18.064], radius: 3.0}
      - {center: [25.564, 39.176, 12.51], radius: 3.0}
      - {center: [22.332, 26.253, 8.169], radius: 3.0}
      - {center: [26.412, 32.566, 20.309], radius: 3.0}
      - {center: [24.404, 36.341, 6.424], radius: 3.0}
      - {center: [23.958, 24.005, 14.52], radius: 3.0}
      - {center: [27.458, 38.429, 16.555], radius: 3.0}
      - {center: [23.445, 29.403, 5.021], radius: 3.0}
      - {center: [26.607, 27.93, 19.996], radius: 3.0}
      - {center: [26.759, 39.223, 9.303], radius: 3.0}
      - {center: [24.059, 23.748, 9.771], radius: 3.0}
      - {center: [28.683, 35.122, 19.82], radius: 3.0}
      - {center: [25.311, 33.81, 4.23], radius: 3.0}
      - {center: [26.38, 24.049, 17.026], radius: 3.0}
      - {center: [28.971, 39.732, 13.68], radius: 3.0}
      - {center: [24.798, 26.199, 5.516], radius: 3.0}
      - {center: [29.12, 30.252, 20.849], radius: 3.0}
      - {center: [27.685, 37.771, 6.212], radius: 3.0}
      - {center: [26.203, 22.397, 12.257], radius: 3.0}
      - {center: [30.597, 37.428, 17.898], radius: 3.0}
      - {center: [26.343, 30.52, 3.309], radius: 3.0}
      - {center: [28.967, 25.476, 19.042], radius: 3.0}
      - {center: [30.112, 39.714, 10.283], radius: 3.0}
      - {center: [26.542, 23.604, 7.28], radius: 3.0}
    oracle: {waypoints: [[41.673, 26.964, 8.437], [28.75, 18.75, 16.25], [25.25, 18.25, 16.25], [21.25, 19.25, 16.25], [8.25, 32.75, 15.75], [8.495, 33.471, 15.564]], planned_length: 44.3814, driven_length: 43.2975, optimal_time: 14.4325, step_limit: 87, oracle_steps: 49, min_clearance: 2.7444, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5137, average_visibility: 6.7394, dispersion: 1.0652, characteristic_dimension: 9.6327, tortuosity: 1.2844, trap_depth: 7.8986, score: 0.4341}
  - name: bowl-medium-034
    dim: 3
    family: bowl
    tier: medium
    step_limit: 83
    start: {position: [42.804, 14.114, 16.828], heading: 2.449, pitch: 0.0}
    target: {center: [21.798, 35.63, 26.11], radius: 2.0}
    obstacles:
      - {center: [28.188, 25.283, 21.215], radius: 3.0}
      - {center: [30.147, 25.557, 24.251], radius: 3.0}
      - {center: [30.106, 27.303, 19.348], radius: 3.0}
      - {center: [27.298, 22.751, 22.784], radius: 3.0}
      - {center: [32.812, 27.478, 23.541], radius: 3.0}
      - {center: [27.893, 24.898, 17.626], radius: 3.0}
      - {center: [29.719, 22.741, 25.994], radius: 3.0}
      - {center: [33.136, 28.603, 19.378], radius: 3.0}
      - {center: [26.248, 21.292, 19.975], radius: 3.0}
      - {center: [33.694, 25.544, 26.206], radius: 3.0}
      - {center: [30.331, 26.474, 15.674], radius: 3.0}
      - {center: [27.928, 19.85, 24.83], radius: 3.0}
      - {center: [35.78, 28.428, 21.952], radius: 3.0}
      - {center: [26.922, 21.893, 16.292], radius: 3.0}
      - {center: [32.567, 22.144, 27.72], radius: 3.0}
      - {center: [33.921, 28.128, 16.15], radius: 3.0}
      - {center: [26.466, 18.267, 21.376], radius: 3.0}
      - {center: [36.829, 26.327, 25.382], radius: 3.0}
      - {center: [29.539, 23.939, 13.658], radius: 3.0}
      - {center: [30.25, 18.599, 26.881], radius: 3.0}
      - {center: [37.274, 28.546, 18.956], radius: 3.0}
      - {center: [26.541, 18.614, 16.928], radius: 3.0}
      - {center: [35.894, 22.682, 27.902], radius: 3.0}
      - {center: [33.48, 26.275, 13.346], radius: 3.0}
      - {center: [28.015, 16.192, 23.588], radius: 3.0}
      - {center: [39.169, 27.014, 22.982], radius: 3.0}
      - {center: [28.657, 20.649, 13.184], radius: 3.0}
      - {center: [33.458, 18.547, 28.16], radius: 3.0}
      - {center: [37.546, 27.617, 15.624], radius: 3.0}
      - {center: [27.114, 15.732, 18.802], radius: 3.0}
      - {center: [38.986, 23.641, 26.573], radius: 3.0}
      - {center: [32.463, 23.409, 11.586], radius: 3.0}
      - {center: [30.649, 15.212, 25.719], radius: 3.0}
      - {center: [40.453, 27.058, 19.685], radius: 3.0}
      - {center: [28.287, 17.248, 14.129], radius: 3.0}
      - {center: [36.938, 19.294, 28.201], radius: 3.0}
      - {center: [36.909, 25.604, 12.747], radius: 3.0}
      - {center: [28.78, 13.685, 21.216], radius: 3.0}
      - {center: [41.341, 24.423, 23.987], radius: 3.0}
      - {center: [31.47, 19.984, 11.175], radius: 3.0}
    oracle: {waypoints: [[42.804, 14.114, 16.828], [43.75, 26.75, 15.25], [43.75, 29.25, 15.25], [39.75, 33.25, 17.25], [35.75, 35.75, 21.25], [21.798, 35.63, 26.11]], planned_length: 42.2286, driven_length: 41.0481, optimal_time: 13.6827, step_limit: 83, oracle_steps: 48, min_clearance: 2.4217, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.7543, dispersion: 1.5255, characteristic_dimension: 9.4793, tortuosity: 1.3419, trap_depth: 7.8902, score: 0.4514}
  - name: bowl-medium-035
    dim: 3
    family: bowl
    tier: medium
    step_limit: 84
    start: {position: [28.492, 15.219, 21.087], heading: 0.94, pitch: 0.0}
    target: {center: [38.348, 43.928, 29.142], radius: 2.0}
    obstacles:
      - {center: [34.726, 35.4, 24.399], radius: 3.0}
      - {center: [34.381, 34.308, 27.837], radius: 3.0}
      - {center: [37.737, 34.023, 23.868], radius: 3.0}
      - {center: [31.653, 35.596, 24.829], radius: 3.0}
      - {center: [37.08, 32.44, 28.559], radius: 3.0}
      - {center: [35.634, 34.828, 20.939], radius: 3.0}
      - {center: [31.119, 34.015, 28.487], radius: 3.0}
      - {center: [39.711, 31.741, 25.198], radius: 3.0}
      - {center: [31.112, 35.474, 21.54], radius: 3.0}
      - {center: [34.618, 31.454, 30.7], radius: 3.0}
      - {center: [38.426, 32.8, 20.366], radius: 3.0}
      - {center: [28.494, 34.367, 26.056], radius: 3.0}
      - {center: [39.327, 29.772, 28.3], radius: 3.0}
      - {center: [33.197, 34.359, 18.575], radius: 3.0}
      - {center: [30.731, 31.541, 30.761], radius: 3.0}
      - {center: [40.703, 30.224, 22.375], radius: 3.0}
      - {center: [27.969, 34.449, 22.02], radius: 3.0}
      - {center: [36.479, 28.723, 31.14], radius: 3.0}
      - {center: [36.707, 32.205, 17.571], radius: 3.0}
      - {center: [27.261, 32.198, 28.278], radius: 3.0}
      - {center: [40.954, 27.87, 26.073], radius: 3.0}
      - {center: [29.947, 33.638, 18.103], radius: 3.0}
      - {center: [32.054, 28.741, 32.104], radius: 3.0}
      - {center: [39.977, 29.405, 19.166], radius: 3.0}
      - {center: [25.733, 32.716, 23.916], radius: 3.0}
      - {center: [38.622, 26.372, 29.877], radius: 3.0}
      - {center: [33.723, 31.72, 15.935], radius: 3.0}
      - {center: [27.621, 29.506, 30.412], radius: 3.0}
      - {center: [41.44, 26.633, 22.868], radius: 3.0}
      - {center: [26.853, 32.435, 19.162], radius: 3.0}
      - {center: [34.247, 26.014, 32.122], radius: 3.0}
      - {center: [37.809, 28.945, 16.44], radius: 3.0}
      - {center: [24.797, 30.376, 26.383], radius: 3.0}
      - {center: [40.236, 24.575, 27.292], radius: 3.0}
      - {center: [30.253, 31.005, 15.711], radius: 3.0}
      - {center: [29.225, 26.616, 31.734], radius: 3.0}
      - {center: [40.546, 25.919, 19.487], radius: 3.0}
      - {center: [24.599, 30.644, 21.285], radius: 3.0}
      - {center: [36.547, 23.648, 30.722], radius: 3.0}
      - {center: [34.65, 28.524, 14.787], radius: 3.0}
    oracle: {waypoints: [[28.492, 15.219, 21.087], [23.25, 26.25, 32.25], [23.25, 27.75, 33.75], [24.75, 29.75, 35.25], [25.75, 31.75, 35.25], [29.25, 35.25, 34.75], [38.348, 43.928, 29.142]], planned_length: 42.5609, driven_length: 41.9532, optimal_time: 13.9844, step_limit: 84, oracle_steps: 51, min_clearance: 2.522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5061, average_visibility: 6.7185, dispersion: 1.2984, characteristic_dimension: 9.5534, tortuosity: 1.3553, trap_depth: 8.3344, score: 0.4477}
  - name: bowl-medium-036
    dim: 3
    family: bowl
    tier: medium
    step_limit: 84
    start: {position: [38.152, 37.144, 24.335], heading: -2.514, pitch: 0.0}
    target: {center: [8.585, 29.92, 19.471], radius: 2.0}
    obstacles:
      - {center: [19.852, 32.429, 19.206], radius: 3.0}
      - {center: [20.361, 29.721, 21.559], radius: 3.0}
      - {center: [19.358, 34.829, 21.496], radius: 3.0}
      - {center: [21.353, 30.338, 17.463], radius: 3.0}
      - {center: [20.232, 31.051, 24.643], radius: 3.0}
      - {center: [20.376, 35.835, 18.091], radius: 3.0}
      - {center: [22.328, 27.457, 20.092], radius: 3.0}
      - {center: [19.872, 35.36, 24.71], radius: 3.0}
      - {center: [22.301, 32.705, 15.312], radius: 3.0}
      - {center: [22.063, 28.187, 24.898], radius: 3.0}
      - {center: [20.539, 38.291, 20.577], radius: 3.0}
      - {center: [23.924, 27.875, 16.898], radius: 3.0}
      - {center: [21.169, 33.094, 27.323], radius: 3.0}
      - {center: [22.52, 36.486, 15.497], radius: 3.0}
      - {center: [24.173, 25.965, 22.503], radius: 3.0}
      - {center: [21.009, 38.511, 24.524], radius: 3.0}
      - {center: [24.822, 30.806, 14.218], radius: 3.0}
      - {center: [23.153, 29.469, 27.776], radius: 3.0}
      - {center: [22.452, 39.714, 18.244], radius: 3.0}
      - {center: [26.007, 25.89, 18.595], radius: 3.0}
      - {center: [22.161, 36.203, 28.078], radius: 3.0}
      - {center: [25.012, 35.225, 13.626], radius: 3.0}
      - {center: [25.471, 26.24, 25.607], radius: 3.0}
      - {center: [22.613, 40.866, 22.686], radius: 3.0}
      - {center: [27.171, 28.429, 14.877], radius: 3.0}
      - {center: [24.057, 32.191, 29.643], radius: 3.0}
      - {center: [24.797, 39.481, 15.741], radius: 3.0}
      - {center: [27.629, 24.972, 21.504], radius: 3.0}
      - {center: [23.419, 39.319, 27.212], radius: 3.0}
      - {center: [27.554, 32.927, 12.992], radius: 3.0}
      - {center: [26.44, 28.045, 28.445], radius: 3.0}
      - {center: [24.658, 41.954, 20.044], radius: 3.0}
      - {center: [29.183, 26.449, 16.99], radius: 3.0}
      - {center: [25.031, 35.558, 30.129], radius: 3.0}
      - {center: [27.368, 37.896, 13.875], radius: 3.0}
      - {center: [28.846, 25.44, 24.816], radius: 3.0}
      - {center: [25.06, 41.695, 25.114], radius: 3.0}
      - {center: [29.922, 30.371, 13.801], radius: 3.0}
      - {center: [27.291, 30.966, 30.338], radius: 3.0}
      - {center: [27.052, 41.623, 17.389], radius: 3.0}
    oracle: {waypoints: [[38.152, 37.144, 24.335], [26.75, 40.75, 31.75], [23.75, 40.75, 32.75], [20.75, 40.25, 32.25], [18.25, 39.75, 30.25], [11.25, 33.25, 23.25], [8.585, 29.92, 19.471]], planned_length: 41.0969, driven_length: 41.5861, optimal_time: 13.862, step_limit: 84, oracle_steps: 49, min_clearance: 2.2387, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.6413, dispersion: 1.3173, characteristic_dimension: 9.6137, tortuosity: 1.3333, trap_depth: 7.522, score: 0.4471}
  - name: bowl-medium-037
    dim: 3
    family: bowl
    tier: medium
    step_limit: 89
    start: {position: [40.003, 8.657, 6.83], heading: 1.872, pitch: 0.0}
    target: {center: [43.066, 43.938, 10.157], radius: 2.0}
    obstacles:
      - {center: [43.269, 31.171, 11.469], radius: 3.0}
      - {center: [41.709, 31.388, 8.206], radius: 3.0}
      - {center: [40.431, 30.799, 13.218], radius: 3.0}
      - {center: [45.634, 30.464, 9.579], radius: 3.0}
      - {center: [38.407, 30.952, 8.655], radius: 3.0}
      - {center: [43.602, 29.698, 14.761], radius: 3.0}
      - {center: [43.908, 30.275, 5.953], radius: 3.0}
      - {center: [37.275, 29.986, 12.716], radius: 3.0}
      - {center: [47.264, 28.954, 12.067], radius: 3.0}
      - {center: [39.072, 30.063, 5.432], radius: 3.0}
      - {center: [40.646, 28.673, 16.326], radius: 3.0}
      - {center: [47.087, 28.791, 6.735], radius: 3.0}
      - {center: [35.46, 29.306, 9.572], radius: 3.0}
      - {center: [46.218, 27.591, 15.447], radius: 3.0}
      - {center: [42.172, 28.85, 3.423], radius: 3.0}
      - {center: [36.851, 27.959, 15.356], radius: 3.0}
      - {center: [49.087, 27.185, 9.897], radius: 3.0}
      - {center: [36.134, 28.493, 5.552], radius: 3.0}
      - {center: [42.798, 26.54, 17.72], radius: 3.0}
      - {center: [46.186, 27.325, 3.872], radius: 3.0}
      - {center: [34.12, 27.382, 11.965], radius: 3.0}
      - {center: [48.634, 25.696, 14.079], radius: 3.0}
      - {center: [39.282, 27.373, 2.495], radius: 3.0}
      - {center: [38.267, 25.813, 17.566], radius: 3.0}
      - {center: [49.313, 25.636, 6.872], radius: 3.0}
      - {center: [33.804, 26.713, 7.318], radius: 3.0}
      - {center: [45.561, 24.505, 17.51], radius: 3.0}
      - {center: [43.808, 25.911, 1.804], radius: 3.0}
      - {center: [34.376, 25.285, 14.718], radius: 3.0}
      - {center: [36.243, 25.761, 3.141], radius: 3.0}
      - {center: [40.812, 23.671, 18.696], radius: 3.0}
      - {center: [48.002, 24.213, 3.924], radius: 3.0}
      - {center: [32.662, 24.743, 10.026], radius: 3.0}
      - {center: [48.059, 22.633, 15.821], radius: 3.0}
      - {center: [40.66, 24.444, 1.021], radius: 3.0}
      - {center: [36.041, 23.11, 17.006], radius: 3.0}
      - {center: [33.835, 23.971, 5.1], radius: 3.0}
      - {center: [43.751, 21.627, 18.422], radius: 3.0}
    oracle: {waypoints: [[40.003, 8.657, 6.83], [28.75, 21.75, 6.75], [28.25, 25.75, 6.25], [28.25, 28.25, 6.25], [30.25, 31.25, 7.25], [32.25, 33.25, 7.25], [43.066, 43.938, 10.157]], planned_length: 45.8779, driven_length: 44.3939, optimal_time: 14.798, step_limit: 89, oracle_steps: 48, min_clearance: 2.3654, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.702, dispersion: 1.8378, characteristic_dimension: 9.5537, tortuosity: 1.2898, trap_depth: 8.3693, score: 0.4532}
  - name: bowl-medium-038
    dim: 3
    family: bowl
    tier: medium
    step_limit: 80
    start: {position: [21.613, 11.1, 23.271], heading: 2.032, pitch: 0.0}
    target: {center: [23.043, 41.129, 32.18], radius: 2.0}
    obstacles:
      - {center: [22.084, 30.079, 25.701], radius: 3.0}
      - {center: [19.686, 29.196, 28.27], radius: 3.0}
      - {center: [24.803, 28.994, 27.337], radius: 3.0}
      - {center: [19.426, 29.978, 24.09], radius: 3.0}
      - {center: [21.39, 27.678, 30.737], radius: 3.0}
      - {center: [24.996, 29.369, 23.666], radius: 3.0}
      - {center: [16.762, 28.605, 26.769], radius: 3.0}
      - {center: [25.578, 27.031, 29.87], radius: 3.0}
      - {center: [21.092, 29.573, 21.229], radius: 3.0}
      - {center: [18.169, 26.587, 30.97], radius: 3.0}
      - {center: [27.597, 27.612, 25.211], radius: 3.0}
      - {center: [16.253, 28.51, 23.212], radius: 3.0}
      - {center: [23.395, 25.251, 32.26], radius: 3.0}
      - {center: [24.622, 28.483, 20.376], radius: 3.0}
      - {center: [15.119, 26.267, 28.58], radius: 3.0}
      - {center: [28.188, 25.436, 28.492], radius: 3.0}
      - {center: [18.396, 28.258, 19.76], radius: 3.0}
      - {center: [19.436, 24.105, 32.8], radius: 3.0}
      - {center: [28.057, 26.648, 22.052], radius: 3.0}
      - {center: [13.978, 26.382, 24.417], radius: 3.0}
      - {center: [26.135, 23.381, 31.786], radius: 3.0}
      - {center: [22.434, 27.392, 18.069], radius: 3.0}
      - {center: [15.402, 23.722, 30.779], radius: 3.0}
      - {center: [29.687, 24.325, 25.661], radius: 3.0}
      - {center: [15.533, 26.433, 20.035], radius: 3.0}
      - {center: [21.983, 21.912, 33.445], radius: 3.0}
      - {center: [26.8, 25.739, 18.984], radius: 3.0}
      - {center: [13.011, 23.897, 26.613], radius: 3.0}
      - {center: [28.585, 21.985, 29.765], radius: 3.0}
      - {center: [19.416, 25.944, 17.099], radius: 3.0}
      - {center: [17.192, 21.249, 32.49], radius: 3.0}
      - {center: [29.749, 23.452, 22.258], radius: 3.0}
      - {center: [13.339, 24.183, 21.636], radius: 3.0}
      - {center: [24.936, 20.121, 32.674], radius: 3.0}
      - {center: [24.283, 24.647, 16.73], radius: 3.0}
      - {center: [13.528, 21.29, 28.982], radius: 3.0}
      - {center: [30.058, 20.95, 26.683], radius: 3.0}
      - {center: [16.398, 24.076, 17.545], radius: 3.0}
      - {center: [19.948, 19.049, 33.129], radius: 3.0}
      - {center: [28.365, 22.587, 19.061], radius: 3.0}
    oracle: {waypoints: [[21.613, 11.1, 23.271], [30.25, 17.25, 32.25], [30.75, 18.25, 33.25], [30.75, 19.75, 34.75], [30.75, 24.25, 35.25], [23.043, 41.129, 32.18]], planned_length: 40.8505, driven_length: 39.7629, optimal_time: 13.2543, step_limit: 80, oracle_steps: 48, min_clearance: 2.5585, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5214, average_visibility: 6.6911, dispersion: 1.2929, characteristic_dimension: 9.6479, tortuosity: 1.3028, trap_depth: 7.0255, score: 0.4414}
  - name: bowl-medium-039
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [36.145, 21.698, 39.065], heading: 2.613, pitch: 0.0}
    target: {center: [9.361, 41.692, 35.941], radius: 2.0}
    obstacles:
      - {center: [18.13, 32.765, 37.446], radius: 3.0}
      - {center: [20.27, 34.95, 35.502], radius: 3.0}
      - {center: [17.4, 30.642, 34.955], radius: 3.0}
      - {center: [19.78, 34.188, 39.665], radius: 3.0}
      - {center: [20.492, 33.632, 32.418], radius: 3.0}
      - {center: [16.972, 29.479, 38.436], radius: 3.0}
      - {center: [22.473, 36.338, 37.593], radius: 3.0}
      - {center: [18.532, 29.803, 31.974], radius: 3.0}
      - {center: [19.111, 31.742, 41.831], radius: 3.0}
      - {center: [23.279, 35.545, 32.858], radius: 3.0}
      - {center: [16.853, 27.039, 35.932], radius: 3.0}
      - {center: [22.839, 35.483, 41.065], radius: 3.0}
      - {center: [21.265, 31.263, 29.965], radius: 3.0}
      - {center: [17.897, 28.169, 41.466], radius: 3.0}
      - {center: [25.335, 36.883, 35.875], radius: 3.0}
      - {center: [18.267, 26.47, 32.254], radius: 3.0}
      - {center: [21.763, 32.562, 43.69], radius: 3.0}
      - {center: [24.535, 33.807, 30.305], radius: 3.0}
      - {center: [17.348, 25.096, 38.597], radius: 3.0}
      - {center: [25.905, 36.422, 40.13], radius: 3.0}
      - {center: [21.149, 27.981, 29.304], radius: 3.0}
      - {center: [20.064, 28.449, 44.02], radius: 3.0}
      - {center: [27.226, 35.98, 33.228], radius: 3.0}
      - {center: [18.266, 23.766, 34.299], radius: 3.0}
      - {center: [24.929, 33.807, 43.849], radius: 3.0}
      - {center: [24.796, 30.864, 28.578], radius: 3.0}
      - {center: [18.815, 24.517, 41.652], radius: 3.0}
      - {center: [28.487, 36.501, 37.836], radius: 3.0}
      - {center: [20.817, 24.665, 30.273], radius: 3.0}
      - {center: [23.015, 29.607, 45.469], radius: 3.0}
      - {center: [28.164, 33.811, 30.647], radius: 3.0}
      - {center: [18.922, 22.094, 37.319], radius: 3.0}
      - {center: [28.047, 34.749, 42.495], radius: 3.0}
      - {center: [24.489, 27.365, 28.155], radius: 3.0}
      - {center: [21.177, 25.064, 44.244], radius: 3.0}
      - {center: [30.29, 35.443, 34.954], radius: 3.0}
      - {center: [20.769, 21.939, 32.576], radius: 3.0}
      - {center: [26.309, 31.002, 45.502], radius: 3.0}
      - {center: [28.307, 30.703, 28.868], radius: 3.0}
      - {center: [20.428, 21.593, 40.539], radius: 3.0}
    oracle: {waypoints: [[36.145, 21.698, 39.065], [33.75, 38.25, 39.75], [31.25, 41.25, 39.75], [28.75, 41.75, 39.75], [26.25, 41.75, 38.75], [21.75, 41.75, 38.75], [9.361, 41.692, 35.941]], planned_length: 43.0892, driven_length: 42.5607, optimal_time: 14.1869, step_limit: 86, oracle_steps: 48, min_clearance: 2.3479, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.7198, dispersion: 0.9234, characteristic_dimension: 9.5472, tortuosity: 1.2836, trap_depth: 7.2772, score: 0.4331}
  - name: bowl-medium-040
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [28.436, 31.362, 22.574], heading: -2.501, pitch: 0.0}
    target: {center: [8.812, 9.346, 32.087], radius: 2.0}
    obstacles:
      - {center: [18.11, 16.152, 26.758], radius: 3.0}
      - {center: [17.283, 18.386, 29.489], radius: 3.0}
      - {center: [16.108, 17.587, 24.481], radius: 3.0}
      - {center: [20.536, 15.763, 28.662], radius: 3.0}
      - {center: [15.167, 20.697, 28.273], radius: 3.0}
      - {center: [18.922, 15.512, 23.286], radius: 3.0}
      - {center: [19.918, 18.505, 31.536], radius: 3.0}
      - {center: [14.482, 20.417, 24.012], radius: 3.0}
      - {center: [22.406, 14.597, 26.158], radius: 3.0}
      - {center: [16.683, 22.101, 30.985], radius: 3.0}
      - {center: [17.309, 17.505, 20.906], radius: 3.0}
      - {center: [23.103, 16.97, 30.887], radius: 3.0}
      - {center: [14.074, 23.33, 26.246], radius: 3.0}
      - {center: [22.146, 14.78, 22.38], radius: 3.0}
      - {center: [19.997, 21.578, 32.948], radius: 3.0}
      - {center: [15.221, 20.892, 20.774], radius: 3.0}
      - {center: [25.213, 15.343, 27.809], radius: 3.0}
      - {center: [15.65, 25.004, 29.709], radius: 3.0}
      - {center: [20.125, 16.816, 19.258], radius: 3.0}
      - {center: [23.851, 19.641, 32.749], radius: 3.0}
      - {center: [14.122, 24.457, 23.092], radius: 3.0}
      - {center: [25.356, 14.882, 23.373], radius: 3.0}
      - {center: [19.075, 24.813, 32.667], radius: 3.0}
      - {center: [17.412, 20.377, 18.239], radius: 3.0}
      - {center: [26.843, 17.372, 30.006], radius: 3.0}
      - {center: [14.977, 26.96, 26.984], radius: 3.0}
      - {center: [23.525, 16.302, 19.218], radius: 3.0}
      - {center: [23.401, 22.953, 33.623], radius: 3.0}
      - {center: [15.379, 24.473, 19.858], radius: 3.0}
      - {center: [27.929, 16.012, 25.434], radius: 3.0}
      - {center: [17.929, 27.596, 30.881], radius: 3.0}
      - {center: [20.552, 19.536, 16.904], radius: 3.0}
      - {center: [27.279, 20.327, 31.881], radius: 3.0}
      - {center: [15.156, 27.858, 23.566], radius: 3.0}
      - {center: [26.82, 16.463, 20.527], radius: 3.0}
      - {center: [22.27, 26.296, 33.163], radius: 3.0}
      - {center: [17.758, 23.776, 17.29], radius: 3.0}
      - {center: [29.497, 18.175, 27.812], radius: 3.0}
      - {center: [17.181, 29.535, 27.961], radius: 3.0}
      - {center: [24.091, 18.936, 16.952], radius: 3.0}
    oracle: {waypoints: [[28.436, 31.362, 22.574], [20.25, 33.25, 30.75], [18.25, 33.25, 32.25], [15.25, 32.75, 32.25], [8.75, 24.75, 32.25], [8.812, 9.346, 32.087]], planned_length: 42.9769, driven_length: 42.8338, optimal_time: 14.2779, step_limit: 86, oracle_steps: 55, min_clearance: 2.5766, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.7544, dispersion: 1.052, characteristic_dimension: 9.5693, tortuosity: 1.3869, trap_depth: 8.0258, score: 0.4443}
  - name: bowl-medium-041
    dim: 3
    family: bowl
    tier: medium
    step_limit: 88
    start: {position: [43.364, 18.809, 32.487], heading: -2.892, pitch: 0.0}
    target: {center: [9.669, 25.865, 28.237], radius: 2.0}
    obstacles:
      - {center: [20.939, 23.966, 30.544], radius: 3.0}
      - {center: [21.999, 26.491, 28.17], radius: 3.0}
      - {center: [21.124, 21.366, 28.433], radius: 3.0}
      - {center: [21.877, 26.259, 32.422], radius: 3.0}
      - {center: [22.725, 24.907, 25.296], radius: 3.0}
      - {center: [21.22, 20.69, 32.064], radius: 3.0}
      - {center: [23.456, 28.954, 29.891], radius: 3.0}
      - {center: [22.487, 20.595, 25.531], radius: 3.0}
      - {center: [22.269, 24.122, 34.953], radius: 3.0}
      - {center: [24.496, 27.82, 25.272], radius: 3.0}
      - {center: [22.092, 18.048, 29.944], radius: 3.0}
      - {center: [24.152, 28.873, 33.417], radius: 3.0}
      - {center: [24.384, 22.694, 23.156], radius: 3.0}
      - {center: [22.609, 20.352, 35.179], radius: 3.0}
      - {center: [25.844, 30.323, 27.924], radius: 3.0}
      - {center: [23.6, 17.524, 26.297], radius: 3.0}
      - {center: [24.366, 26.216, 36.494], radius: 3.0}
      - {center: [26.34, 26.354, 22.912], radius: 3.0}
      - {center: [23.344, 16.909, 32.818], radius: 3.0}
      - {center: [26.569, 30.803, 32.154], radius: 3.0}
      - {center: [25.608, 19.581, 22.976], radius: 3.0}
      - {center: [24.486, 21.874, 37.516], radius: 3.0}
      - {center: [27.927, 29.852, 25.311], radius: 3.0}
      - {center: [24.706, 15.403, 28.7], radius: 3.0}
      - {center: [26.754, 28.633, 36.263], radius: 3.0}
      - {center: [27.766, 23.531, 21.606], radius: 3.0}
      - {center: [24.932, 17.452, 35.818], radius: 3.0}
      - {center: [28.887, 31.549, 29.704], radius: 3.0}
      - {center: [26.656, 16.606, 24.424], radius: 3.0}
      - {center: [26.718, 24.328, 38.586], radius: 3.0}
      - {center: [29.655, 27.865, 23.006], radius: 3.0}
      - {center: [25.997, 14.63, 31.875], radius: 3.0}
      - {center: [29.214, 30.521, 34.583], radius: 3.0}
      - {center: [28.906, 20.183, 21.703], radius: 3.0}
      - {center: [26.879, 19.299, 38.142], radius: 3.0}
      - {center: [30.952, 30.865, 26.886], radius: 3.0}
      - {center: [27.729, 14.488, 27.088], radius: 3.0}
      - {center: [29.161, 26.912, 38.199], radius: 3.0}
      - {center: [31.042, 24.838, 21.679], radius: 3.0}
      - {center: [27.59, 15.285, 35.024], radius: 3.0}
    oracle: {waypoints: [[43.364, 18.809, 32.487], [28.75, 14.25, 40.75], [23.25, 14.25, 40.25], [21.25, 14.75, 39.25], [17.75, 17.75, 36.25], [9.669, 25.865, 28.237]], planned_length: 44.6875, driven_length: 43.8727, optimal_time: 14.6242, step_limit: 88, oracle_steps: 50, min_clearance: 2.5098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.6812, dispersion: 1.2704, characteristic_dimension: 9.6127, tortuosity: 1.2883, trap_depth: 7.5556, score: 0.4406}
  - name: bowl-medium-042
    dim: 3
    family: bowl
    tier: medium
    step_limit: 85
    start: {position: [8.22, 7.97, 16.924], heading: 0.918, pitch: 0.0}
    target: {center: [33.231, 29.422, 15.974], radius: 2.0}
    obstacles:
      - {center: [24.679, 21.106, 17.793], radius: 3.0}
      - {center: [22.646, 23.029, 15.491], radius: 3.0}
      - {center: [23.23, 22.228, 20.601], radius: 3.0}
      - {center: [25.044, 19.526, 15.14], radius: 3.0}
      - {center: [20.387, 24.707, 17.328], radius: 3.0}
      - {center: [25.084, 19.035, 20.737], radius: 3.0}
      - {center: [22.5, 21.343, 12.612], radius: 3.0}
      - {center: [20.469, 23.761, 21.548], radius: 3.0}
      - {center: [25.97, 16.792, 16.811], radius: 3.0}
      - {center: [19.055, 24.392, 14.206], radius: 3.0}
      - {center: [23.052, 19.798, 23.48], radius: 3.0}
      - {center: [23.827, 18.044, 12.087], radius: 3.0}
      - {center: [17.709, 25.161, 19.532], radius: 3.0}
      - {center: [25.594, 15.661, 20.411], radius: 3.0}
      - {center: [19.509, 22.001, 11.175], radius: 3.0}
      - {center: [19.778, 21.921, 24.267], radius: 3.0}
      - {center: [25.169, 14.845, 14.218], radius: 3.0}
      - {center: [16.146, 25.084, 15.68], radius: 3.0}
      - {center: [23.5, 16.533, 23.993], radius: 3.0}
      - {center: [21.226, 18.218, 9.998], radius: 3.0}
      - {center: [16.409, 24.038, 22.408], radius: 3.0}
      - {center: [25.377, 13.054, 18.3], radius: 3.0}
      - {center: [16.317, 22.978, 11.675], radius: 3.0}
      - {center: [20.036, 18.923, 25.829], radius: 3.0}
      - {center: [23.179, 14.279, 11.512], radius: 3.0}
      - {center: [14.081, 24.846, 18.399], radius: 3.0}
      - {center: [23.83, 13.329, 22.79], radius: 3.0}
      - {center: [17.996, 19.185, 9.248], radius: 3.0}
      - {center: [16.149, 21.687, 24.947], radius: 3.0}
      - {center: [24.227, 11.5, 15.4], radius: 3.0}
      - {center: [13.505, 23.579, 13.669], radius: 3.0}
      - {center: [20.636, 15.463, 25.936], radius: 3.0}
      - {center: [20.313, 14.766, 9.516], radius: 3.0}
      - {center: [12.99, 23.489, 21.479], radius: 3.0}
      - {center: [23.566, 10.762, 20.353], radius: 3.0}
      - {center: [14.696, 20.299, 9.988], radius: 3.0}
      - {center: [16.577, 18.491, 26.475], radius: 3.0}
      - {center: [22.117, 11.068, 12.544], radius: 3.0}
      - {center: [11.451, 23.338, 16.596], radius: 3.0}
      - {center: [21.049, 12.156, 24.603], radius: 3.0}
    oracle: {waypoints: [[8.22, 7.97, 16.924], [15.75, 14.75, 6.25], [17.25, 15.75, 4.75], [18.75, 16.75, 4.25], [21.75, 19.25, 4.25], [23.25, 20.25, 5.25], [33.231, 29.422, 15.974]], planned_length: 42.1846, driven_length: 42.3111, optimal_time: 14.1037, step_limit: 85, oracle_steps: 52, min_clearance: 2.8083, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6223, dispersion: 1.5647, characteristic_dimension: 7.0337, tortuosity: 1.2797, trap_depth: 7.3028, score: 0.4865}
  - name: bowl-medium-043
    dim: 3
    family: bowl
    tier: medium
    step_limit: 85
    start: {position: [8.287, 38.591, 13.834], heading: -1.497, pitch: 0.0}
    target: {center: [21.834, 10.414, 11.806], radius: 2.0}
    obstacles:
      - {center: [18.853, 20.222, 10.872], radius: 3.0}
      - {center: [16.496, 19.156, 13.41], radius: 3.0}
      - {center: [16.766, 19.907, 8.266], radius: 3.0}
      - {center: [20.12, 21.395, 13.457], radius: 3.0}
      - {center: [13.561, 18.607, 11.868], radius: 3.0}
      - {center: [19.715, 22.101, 7.898], radius: 3.0}
      - {center: [17.367, 20.619, 16.283], radius: 3.0}
      - {center: [13.533, 19.646, 7.67], radius: 3.0}
      - {center: [21.866, 23.614, 11.681], radius: 3.0}
      - {center: [12.832, 19.272, 15.131], radius: 3.0}
      - {center: [17.25, 22.345, 5.428], radius: 3.0}
      - {center: [19.955, 23.089, 16.636], radius: 3.0}
      - {center: [10.693, 19.363, 10.014], radius: 3.0}
      - {center: [21.567, 24.975, 8.154], radius: 3.0}
      - {center: [14.548, 21.136, 18.08], radius: 3.0}
      - {center: [13.332, 21.739, 5.055], radius: 3.0}
      - {center: [22.213, 25.59, 14.351], radius: 3.0}
      - {center: [9.742, 19.867, 14.03], radius: 3.0}
      - {center: [18.906, 25.183, 4.861], radius: 3.0}
      - {center: [17.759, 23.862, 19.031], radius: 3.0}
      - {center: [9.633, 21.049, 7.32], radius: 3.0}
      - {center: [22.655, 27.347, 10.273], radius: 3.0}
      - {center: [11.198, 21.534, 17.981], radius: 3.0}
      - {center: [14.59, 24.459, 3.471], radius: 3.0}
      - {center: [20.94, 26.768, 17.283], radius: 3.0}
      - {center: [7.65, 21.039, 11.588], radius: 3.0}
      - {center: [20.627, 27.929, 6.01], radius: 3.0}
      - {center: [14.52, 24.224, 20.177], radius: 3.0}
      - {center: [10.05, 23.429, 4.83], radius: 3.0}
      - {center: [22.563, 29.086, 13.292], radius: 3.0}
      - {center: [8.173, 22.198, 16.351], radius: 3.0}
      - {center: [16.509, 27.397, 3.286], radius: 3.0}
      - {center: [18.366, 27.364, 19.619], radius: 3.0}
      - {center: [6.85, 22.866, 8.665], radius: 3.0}
      - {center: [21.693, 30.267, 8.459], radius: 3.0}
      - {center: [10.99, 24.551, 19.853], radius: 3.0}
      - {center: [11.545, 26.263, 3.258], radius: 3.0}
      - {center: [21.143, 30.183, 16.387], radius: 3.0}
      - {center: [6.069, 23.378, 13.701], radius: 3.0}
      - {center: [18.362, 30.198, 4.555], radius: 3.0}
    oracle: {waypoints: [[8.287, 38.591, 13.834], [15.25, 28.25, 24.25], [17.25, 25.25, 25.25], [19.75, 22.75, 24.25], [21.75, 20.75, 22.25], [21.834, 10.414, 11.806]], planned_length: 41.8195, driven_length: 42.2582, optimal_time: 14.0861, step_limit: 85, oracle_steps: 51, min_clearance: 2.9125, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.6864, dispersion: 1.2821, characteristic_dimension: 9.5488, tortuosity: 1.3348, trap_depth: 7.7127, score: 0.4464}
  - name: bowl-medium-044
    dim: 3
    family: bowl
    tier: medium
    step_limit: 86
    start: {position: [30.964, 24.376, 18.566], heading: -2.748, pitch: 0.0}
    target: {center: [6.786, 6.039, 16.538], radius: 2.0}
    obstacles:
      - {center: [15.224, 12.141, 18.451], radius: 3.0}
      - {center: [16.042, 11.824, 14.935], radius: 3.0}
      - {center: [17.425, 9.864, 19.555], radius: 3.0}
      - {center: [14.14, 14.817, 17.296], radius: 3.0}
      - {center: [18.576, 9.629, 14.701], radius: 3.0}
      - {center: [16.161, 12.386, 21.941], radius: 3.0}
      - {center: [15.364, 14.746, 13.467], radius: 3.0}
      - {center: [20.124, 8.286, 18.509], radius: 3.0}
      - {center: [14.226, 16.237, 20.313], radius: 3.0}
      - {center: [18.735, 11.593, 11.919], radius: 3.0}
      - {center: [18.924, 10.496, 22.958], radius: 3.0}
      - {center: [14.366, 17.737, 15.194], radius: 3.0}
      - {center: [21.783, 8.329, 15.209], radius: 3.0}
      - {center: [16.001, 15.403, 23.559], radius: 3.0}
      - {center: [17.537, 15.15, 10.906], radius: 3.0}
      - {center: [21.966, 8.533, 21.303], radius: 3.0}
      - {center: [14.289, 19.289, 18.957], radius: 3.0}
      - {center: [21.866, 10.479, 11.652], radius: 3.0}
      - {center: [19.106, 12.999, 25.155], radius: 3.0}
      - {center: [16.007, 18.856, 12.508], radius: 3.0}
      - {center: [24.154, 7.931, 17.542], radius: 3.0}
      - {center: [15.778, 18.73, 23.126], radius: 3.0}
      - {center: [20.546, 14.309, 9.629], radius: 3.0}
      - {center: [22.664, 10.288, 24.119], radius: 3.0}
      - {center: [15.237, 21.308, 16.384], radius: 3.0}
      - {center: [24.777, 9.462, 13.137], radius: 3.0}
      - {center: [18.777, 16.331, 25.935], radius: 3.0}
      - {center: [18.607, 18.664, 10.242], radius: 3.0}
      - {center: [25.597, 8.674, 20.609], radius: 3.0}
      - {center: [16.005, 21.628, 21.205], radius: 3.0}
      - {center: [23.784, 13.001, 9.85], radius: 3.0}
      - {center: [22.585, 13.152, 26.152], radius: 3.0}
      - {center: [17.117, 22.132, 13.516], radius: 3.0}
      - {center: [27.058, 9.144, 15.824], radius: 3.0}
      - {center: [18.477, 19.793, 25.209], radius: 3.0}
      - {center: [21.784, 17.593, 9.045], radius: 3.0}
      - {center: [26.151, 10.603, 23.561], radius: 3.0}
      - {center: [16.995, 23.619, 18.402], radius: 3.0}
      - {center: [26.76, 11.88, 11.504], radius: 3.0}
      - {center: [22.145, 16.633, 26.911], radius: 3.0}
    oracle: {waypoints: [[30.964, 24.376, 18.566], [18.75, 24.25, 8.25], [16.25, 23.25, 7.75], [13.25, 20.25, 7.75], [13.25, 19.25, 7.75], [13.25, 18.75, 7.75], [13.25, 17.75, 7.75], [6.75, 11.25, 14.25], [6.786, 6.039, 16.538]], planned_length: 42.4189, driven_length: 42.6009, optimal_time: 14.2003, step_limit: 86, oracle_steps: 56, min_clearance: 2.6403, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4998, average_visibility: 6.6519, dispersion: 1.5828, characteristic_dimension: 9.5415, tortuosity: 1.3948, trap_depth: 8.2362, score: 0.459}
  - name: bowl-medium-045
    dim: 3
    family: bowl
    tier: medium
    step_limit: 88
    start: {position: [39.514, 19.304, 33.05], heading: -2.591, pitch: 0.0}
    target: {center: [8.176, 5.322, 32.055], radius: 2.0}
    obstacles:
      - {center: [19.893, 11.009, 30.279], radius: 3.0}
      - {center: [21.456, 7.972, 31.492], radius: 3.0}
      - {center: [19.622, 12.51, 33.265], radius: 3.0}
      - {center: [21.214, 9.89, 27.696], radius: 3.0}
      - {center: [21.922, 8.351, 34.799], radius: 3.0}
      - {center: [19.52, 14.611, 30.228], radius: 3.0}
      - {center: [23.321, 6.731, 29.016], radius: 3.0}
      - {center: [20.867, 12.264, 36.308], radius: 3.0}
      - {center: [21.146, 12.905, 26.27], radius: 3.0}
      - {center: [24.213, 6.053, 33.754], radius: 3.0}
      - {center: [19.915, 16.271, 33.282], radius: 3.0}
      - {center: [23.924, 8.365, 25.872], radius: 3.0}
      - {center: [23.171, 9.76, 37.746], radius: 3.0}
      - {center: [20.762, 16.433, 27.604], radius: 3.0}
      - {center: [25.961, 5.135, 30.404], radius: 3.0}
      - {center: [21.364, 15.526, 36.915], radius: 3.0}
      - {center: [23.573, 12.036, 24.146], radius: 3.0}
      - {center: [25.789, 6.736, 36.611], radius: 3.0}
      - {center: [20.875, 18.687, 31.193], radius: 3.0}
      - {center: [26.685, 6.559, 26.393], radius: 3.0}
      - {center: [23.786, 12.695, 39.24], radius: 3.0}
      - {center: [22.85, 16.361, 24.97], radius: 3.0}
      - {center: [27.966, 4.869, 33.107], radius: 3.0}
      - {center: [22.004, 18.603, 35.643], radius: 3.0}
      - {center: [26.38, 10.208, 23.527], radius: 3.0}
      - {center: [26.679, 8.989, 39.029], radius: 3.0}
      - {center: [22.482, 19.709, 28.33], radius: 3.0}
      - {center: [29.148, 5.312, 28.47], radius: 3.0}
      - {center: [24.224, 16.136, 39.18], radius: 3.0}
      - {center: [25.486, 15.002, 23.14], radius: 3.0}
      - {center: [29.328, 6.02, 36.118], radius: 3.0}
      - {center: [23.065, 20.822, 33.134], radius: 3.0}
      - {center: [29.184, 8.278, 24.449], radius: 3.0}
      - {center: [27.161, 12.233, 40.359], radius: 3.0}
      - {center: [24.7, 19.353, 25.581], radius: 3.0}
      - {center: [31.098, 5.149, 31.444], radius: 3.0}
      - {center: [24.827, 19.312, 37.667], radius: 3.0}
      - {center: [28.381, 12.972, 22.599], radius: 3.0}
      - {center: [30.141, 8.44, 38.634], radius: 3.0}
      - {center: [24.695, 21.805, 30.09], radius: 3.0}
    oracle: {waypoints: [[39.514, 19.304, 33.05], [26.75, 19.25, 43.25], [24.75, 19.25, 43.75], [22.75, 19.25, 43.75], [20.75, 17.25, 43.75], [8.176, 5.322, 32.055]], planned_length: 44.1372, driven_length: 43.8474, optimal_time: 14.6158, step_limit: 88, oracle_steps: 53, min_clearance: 2.7836, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5114, average_visibility: 6.7076, dispersion: 1.4794, characteristic_dimension: 9.3358, tortuosity: 1.2857, trap_depth: 7.7413, score: 0.4482}
  - name: bowl-medium-046
    dim: 3
    family: bowl
    tier: medium
    step_limit: 89
    start: {position: [18.383, 9.16, 19.868], heading: 1.084, pitch: 0.0}
    target: {center: [40.299, 33.839, 9.299], radius: 2.0}
    obstacles:
      - {center: [31.753, 25.933, 11.604], radius: 3.0}
      - {center: [33.779, 25.046, 14.474], radius: 3.0}
      - {center: [32.843, 23.474, 9.601], radius: 3.0}
      - {center: [30.228, 27.333, 13.924], radius: 3.0}
      - {center: [35.468, 22.254, 13.67], radius: 3.0}
      - {center: [29.603, 25.069, 8.819], radius: 3.0}
      - {center: [32.166, 26.071, 17.212], radius: 3.0}
      - {center: [34.421, 20.587, 9.819], radius: 3.0}
      - {center: [27.433, 27.457, 12.107], radius: 3.0}
      - {center: [35.261, 22.315, 17.072], radius: 3.0}
      - {center: [30.35, 22.101, 7.125], radius: 3.0}
      - {center: [28.849, 27.455, 17.253], radius: 3.0}
      - {center: [35.936, 18.914, 12.743], radius: 3.0}
      - {center: [26.227, 25.624, 9.015], radius: 3.0}
      - {center: [32.931, 23.941, 19.726], radius: 3.0}
      - {center: [32.534, 18.819, 7.681], radius: 3.0}
      - {center: [25.568, 27.764, 14.862], radius: 3.0}
      - {center: [35.989, 19.066, 16.897], radius: 3.0}
      - {center: [27.064, 22.257, 6.579], radius: 3.0}
      - {center: [29.136, 25.941, 20.217], radius: 3.0}
      - {center: [34.777, 16.535, 10.688], radius: 3.0}
      - {center: [23.676, 26.259, 11.111], radius: 3.0}
      - {center: [33.975, 20.838, 20.546], radius: 3.0}
      - {center: [29.495, 18.376, 6.246], radius: 3.0}
      - {center: [25.115, 27.052, 18.161], radius: 3.0}
      - {center: [35.737, 16.066, 15.271], radius: 3.0}
      - {center: [23.882, 23.01, 7.642], radius: 3.0}
      - {center: [30.2, 23.315, 22.192], radius: 3.0}
      - {center: [32.374, 15.228, 8.554], radius: 3.0}
      - {center: [22.221, 26.379, 14.276], radius: 3.0}
      - {center: [34.598, 17.463, 19.86], radius: 3.0}
      - {center: [26.019, 18.835, 6.013], radius: 3.0}
      - {center: [25.721, 25.262, 21.139], radius: 3.0}
      - {center: [34.335, 13.79, 12.952], radius: 3.0}
      - {center: [21.381, 23.736, 10.054], radius: 3.0}
      - {center: [31.377, 20.017, 22.833], radius: 3.0}
      - {center: [29.132, 14.951, 7.087], radius: 3.0}
      - {center: [21.908, 25.62, 17.757], radius: 3.0}
      - {center: [34.338, 14.387, 18.039], radius: 3.0}
      - {center: [22.735, 19.717, 7.165], radius: 3.0}
    oracle: {waypoints: [[18.383, 9.16, 19.868], [33.75, 15.25, 25.25], [36.75, 17.75, 25.25], [40.25, 21.25, 21.75], [40.299, 33.839, 9.299]], planned_length: 45.0575, driven_length: 44.2509, optimal_time: 14.7503, step_limit: 89, oracle_steps: 50, min_clearance: 2.7024, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.7113, dispersion: 1.0989, characteristic_dimension: 9.6163, tortuosity: 1.3001, trap_depth: 7.8405, score: 0.4373}
  - name: bowl-medium-047
    dim: 3
    family: bowl
    tier: medium
    step_limit: 82
    start: {position: [38.476, 8.011, 17.392], heading: 1.115, pitch: 0.0}
    target: {center: [44.771, 37.513, 15.543], radius: 2.0}
    obstacles:
      - {center: [42.201, 26.058, 17.663], radius: 3.0}
      - {center: [45.661, 25.063, 17.247], radius: 3.0}
      - {center: [41.29, 25.591, 14.469], radius: 3.0}
      - {center: [43.028, 25.373, 20.581], radius: 3.0}
      - {center: [46.035, 24.091, 14.051], radius: 3.0}
      - {center: [38.656, 25.624, 17.06], radius: 3.0}
      - {center: [46.733, 23.865, 20.174], radius: 3.0}
      - {center: [42.364, 24.04, 11.765], radius: 3.0}
      - {center: [39.838, 24.956, 21.463], radius: 3.0}
      - {center: [48.485, 22.528, 15.833], radius: 3.0}
      - {center: [37.735, 24.469, 13.889], radius: 3.0}
      - {center: [44.663, 23.335, 23.065], radius: 3.0}
      - {center: [45.5, 22.181, 11.17], radius: 3.0}
      - {center: [36.633, 24.366, 19.524], radius: 3.0}
      - {center: [49.052, 21.486, 19.536], radius: 3.0}
      - {center: [39.444, 22.754, 10.728], radius: 3.0}
      - {center: [40.729, 23.086, 24.083], radius: 3.0}
      - {center: [48.693, 20.475, 13.214], radius: 3.0}
      - {center: [35.191, 23.281, 15.688], radius: 3.0}
      - {center: [47.039, 21.001, 23.324], radius: 3.0}
      - {center: [43.091, 20.737, 9.345], radius: 3.0}
      - {center: [36.593, 22.714, 22.452], radius: 3.0}
      - {center: [36.362, 21.621, 11.571], radius: 3.0}
      - {center: [42.911, 20.863, 25.461], radius: 3.0}
      - {center: [47.174, 18.795, 10.649], radius: 3.0}
      - {center: [33.961, 21.881, 18.577], radius: 3.0}
      - {center: [49.123, 18.625, 21.931], radius: 3.0}
      - {center: [39.857, 19.556, 8.916], radius: 3.0}
      - {center: [38.053, 20.712, 24.902], radius: 3.0}
      - {center: [49.973, 17.281, 14.414], radius: 3.0}
      - {center: [33.944, 20.434, 13.828], radius: 3.0}
      - {center: [45.492, 18.462, 25.359], radius: 3.0}
      - {center: [44.411, 17.431, 8.909], radius: 3.0}
      - {center: [34.196, 20.181, 21.685], radius: 3.0}
      - {center: [36.625, 18.468, 9.97], radius: 3.0}
      - {center: [40.462, 18.439, 26.254], radius: 3.0}
      - {center: [48.298, 15.625, 11.713], radius: 3.0}
      - {center: [32.72, 19.044, 16.903], radius: 3.0}
    oracle: {waypoints: [[38.476, 8.011, 17.392], [31.25, 16.25, 10.25], [30.75, 19.75, 9.25], [31.25, 23.25, 9.25], [33.25, 25.75, 9.25], [35.75, 28.75, 10.75], [44.771, 37.513, 15.543]], planned_length: 41.1342, driven_length: 40.6561, optimal_time: 13.552, step_limit: 82, oracle_steps: 47, min_clearance: 2.457, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5098, average_visibility: 6.6525, dispersion: 1.4618, characteristic_dimension: 9.611, tortuosity: 1.361, trap_depth: 7.6275, score: 0.4522}
  - name: bowl-medium-048
    dim: 3
    family: bowl
    tier: medium
    step_limit: 84
    start: {position: [40.299, 21.675, 29.831], heading: -2.626, pitch: 0.0}
    target: {center: [8.12, 15.752, 26.362], radius: 2.0}
    obstacles:
      - {center: [18.21, 19.751, 27.489], radius: 3.0}
      - {center: [19.144, 17.497, 24.809], radius: 3.0}
      - {center: [18.794, 17.607, 30.002], radius: 3.0}
      - {center: [18.788, 21.728, 25.16], radius: 3.0}
      - {center: [20.205, 14.646, 26.237], radius: 3.0}
      - {center: [18.737, 21.224, 30.756], radius: 3.0}
      - {center: [20.228, 19.353, 22.254], radius: 3.0}
      - {center: [20.405, 14.784, 30.555], radius: 3.0}
      - {center: [19.244, 24.238, 27.309], radius: 3.0}
      - {center: [21.661, 14.789, 23.158], radius: 3.0}
      - {center: [20.008, 19.114, 33.24], radius: 3.0}
      - {center: [20.713, 22.913, 22.352], radius: 3.0}
      - {center: [22.214, 12.574, 28.213], radius: 3.0}
      - {center: [19.961, 24.414, 31.028], radius: 3.0}
      - {center: [22.576, 17.568, 20.597], radius: 3.0}
      - {center: [21.783, 15.561, 33.513], radius: 3.0}
      - {center: [21.014, 25.948, 25.05], radius: 3.0}
      - {center: [23.789, 12.523, 24.366], radius: 3.0}
      - {center: [21.194, 22.039, 34.316], radius: 3.0}
      - {center: [22.988, 21.843, 20.152], radius: 3.0}
      - {center: [23.765, 12.413, 31.178], radius: 3.0}
      - {center: [21.523, 26.894, 29.381], radius: 3.0}
      - {center: [24.854, 15.083, 20.785], radius: 3.0}
      - {center: [22.955, 17.988, 35.569], radius: 3.0}
      - {center: [23.147, 25.914, 22.395], radius: 3.0}
      - {center: [25.579, 11.257, 26.993], radius: 3.0}
      - {center: [22.531, 25.144, 33.688], radius: 3.0}
      - {center: [25.361, 19.559, 19.11], radius: 3.0}
      - {center: [25.026, 13.868, 34.064], radius: 3.0}
      - {center: [23.418, 28.148, 26.738], radius: 3.0}
      - {center: [26.917, 12.855, 22.525], radius: 3.0}
      - {center: [24.123, 21.224, 36.286], radius: 3.0}
      - {center: [25.495, 24.429, 20.222], radius: 3.0}
      - {center: [27.053, 11.364, 30.208], radius: 3.0}
      - {center: [24.129, 27.622, 31.711], radius: 3.0}
      - {center: [27.654, 16.865, 19.507], radius: 3.0}
      - {center: [26.149, 16.555, 36.128], radius: 3.0}
      - {center: [25.597, 27.966, 23.907], radius: 3.0}
      - {center: [28.69, 11.562, 25.358], radius: 3.0}
      - {center: [25.443, 24.48, 35.55], radius: 3.0}
    oracle: {waypoints: [[40.299, 21.675, 29.831], [29.25, 10.25, 35.25], [27.25, 8.75, 35.25], [23.75, 8.25, 35.25], [20.25, 8.25, 33.75], [8.12, 15.752, 26.362]], planned_length: 42.6979, driven_length: 41.6494, optimal_time: 13.8831, step_limit: 84, oracle_steps: 46, min_clearance: 2.6887, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.7044, dispersion: 1.1705, characteristic_dimension: 9.5942, tortuosity: 1.2977, trap_depth: 7.7474, score: 0.4393}
  - name: bowl-medium-049
    dim: 3
    family: bowl
    tier: medium
    step_limit: 84
    start: {position: [13.912, 13.943, 41.702], heading: -0.221, pitch: 0.0}
    target: {center: [44.784, 16.877, 44.936], radius: 2.0}
    obstacles:
      - {center: [34.026, 15.773, 45.106], radius: 3.0}
      - {center: [34.059, 16.842, 41.644], radius: 3.0}
      - {center: [33.153, 18.739, 46.406], radius: 3.0}
      - {center: [33.759, 13.068, 43.596], radius: 3.0}
      - {center: [33.078, 20.056, 41.589], radius: 3.0}
      - {center: [32.55, 15.696, 48.413], radius: 3.0}
      - {center: [33.375, 14.177, 39.751], radius: 3.0}
      - {center: [31.846, 21.606, 45.434], radius: 3.0}
      - {center: [32.479, 11.601, 46.304], radius: 3.0}
      - {center: [32.386, 18.779, 38.505], radius: 3.0}
      - {center: [31.019, 18.642, 49.515], radius: 3.0}
      - {center: [32.413, 10.949, 41.008], radius: 3.0}
      - {center: [30.951, 22.794, 42.053], radius: 3.0}
      - {center: [30.885, 12.9, 49.49], radius: 3.0}
      - {center: [31.743, 15.256, 36.991], radius: 3.0}
      - {center: [29.717, 22.079, 47.983], radius: 3.0}
      - {center: [31.084, 9.207, 44.439], radius: 3.0}
      - {center: [30.353, 21.401, 38.182], radius: 3.0}
      - {center: [30.886, 11.157, 38.044], radius: 3.0}
      - {center: [28.779, 24.138, 44.219], radius: 3.0}
      - {center: [29.443, 10.027, 48.507], radius: 3.0}
      - {center: [29.836, 17.69, 35.639], radius: 3.0}
      - {center: [29.663, 8.278, 41.486], radius: 3.0}
      - {center: [28.176, 23.642, 39.579], radius: 3.0}
      - {center: [29.151, 12.933, 35.643], radius: 3.0}
      - {center: [26.689, 23.954, 46.983], radius: 3.0}
      - {center: [28.079, 7.909, 46.099], radius: 3.0}
      - {center: [27.734, 20.482, 35.82], radius: 3.0}
      - {center: [28.114, 8.88, 38.375], radius: 3.0}
      - {center: [25.982, 24.834, 42.086], radius: 3.0}
      - {center: [27.207, 15.642, 34.395], radius: 3.0}
      - {center: [24.763, 22.313, 49.501], radius: 3.0}
      - {center: [26.675, 7.05, 42.923], radius: 3.0}
      - {center: [25.528, 22.827, 37.396], radius: 3.0}
    oracle: {waypoints: [[13.912, 13.943, 41.702], [26.25, 8.25, 32.75], [30.75, 8.25, 32.75], [33.75, 8.25, 34.25], [35.25, 8.25, 35.75], [44.784, 16.877, 44.936]], planned_length: 42.0494, driven_length: 41.8809, optimal_time: 13.9603, step_limit: 84, oracle_steps: 50, min_clearance: 2.6795, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.66, dispersion: 1.5333, characteristic_dimension: 9.5658, tortuosity: 1.3486, trap_depth: 7.7136, score: 0.4532}
