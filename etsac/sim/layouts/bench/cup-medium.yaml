layouts:
  - name: cup-medium-000
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [14.642, 37.856], heading: -0.817}
    target: {center: [36.253, 12.068], radius: 2.0}
    obstacles:
      - {center: [21.177, 18.082], radius: 1.5}
      - {center: [20.321, 19.104], radius: 1.5}
      - {center: [19.464, 20.126], radius: 1.5}
      - {center: [18.608, 21.148], radius: 1.5}
      - {center: [17.752, 22.169], radius: 1.5}
      - {center: [16.895, 23.191], radius: 1.5}
      - {center: [31.908, 27.074], radius: 1.5}
      - {center: [31.051, 28.096], radius: 1.5}
      - {center: [30.195, 29.118], radius: 1.5}
      - {center: [29.338, 30.14], radius: 1.5}
      - {center: [28.482, 31.162], radius: 1.5}
      - {center: [27.625, 32.184], radius: 1.5}
      - {center: [22.034, 17.06], radius: 1.5}
      - {center: [23.107, 17.959], radius: 1.5}
      - {center: [24.18, 18.858], radius: 1.5}
      - {center: [25.253, 19.758], radius: 1.5}
      - {center: [26.326, 20.657], radius: 1.5}
      - {center: [27.399, 21.556], radius: 1.5}
      - {center: [28.472, 22.455], radius: 1.5}
      - {center: [29.545, 23.354], radius: 1.5}
      - {center: [30.618, 24.254], radius: 1.5}
      - {center: [31.691, 25.153], radius: 1.5}
      - {center: [32.764, 26.052], radius: 1.5}
    oracle: {waypoints: [[14.642, 37.856], [29.375, 36.875], [31.0, 35.875], [37.125, 28.5], [37.75, 26.5], [36.253, 12.068]], planned_length: 42.8653, driven_length: 41.8849, optimal_time: 13.9616, step_limit: 84, oracle_steps: 46, min_clearance: 3.0562, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2985, average_visibility: 6.7018, dispersion: 1.3757, characteristic_dimension: 10.3074, tortuosity: 1.274, score: 0.2877}
  - name: cup-medium-001
    dim: 2
    family: cup
    tier: medium
    step_limit: 85
    start: {position: [40.988, 30.443], heading: -2.309}
    target: {center: [9.525, 18.315], radius: 2.0}
    obstacles:
      - {center: [21.056, 29.32], radius: 1.5}
      - {center: [22.3, 29.8], radius: 1.5}
      - {center: [23.544, 30.279], radius: 1.5}
      - {center: [24.788, 30.759], radius: 1.5}
      - {center: [26.032, 31.239], radius: 1.5}
      - {center: [27.276, 31.718], radius: 1.5}
      - {center: [26.091, 16.257], radius: 1.5}
      - {center: [27.335, 16.737], radius: 1.5}
      - {center: [28.579, 17.216], radius: 1.5}
      - {center: [29.823, 17.696], radius: 1.5}
      - {center: [31.067, 18.175], radius: 1.5}
      - {center: [32.312, 18.655], radius: 1.5}
      - {center: [19.812, 28.841], radius: 1.5}
      - {center: [20.315, 27.534], radius: 1.5}
      - {center: [20.819, 26.228], radius: 1.5}
      - {center: [21.322, 24.922], radius: 1.5}
      - {center: [21.826, 23.616], radius: 1.5}
      - {center: [22.329, 22.309], radius: 1.5}
      - {center: [22.833, 21.003], radius: 1.5}
      - {center: [23.336, 19.697], radius: 1.5}
      - {center: [23.84, 18.39], radius: 1.5}
      - {center: [24.343, 17.084], radius: 1.5}
      - {center: [24.847, 15.778], radius: 1.5}
    oracle: {waypoints: [[40.988, 30.443], [28.25, 36.625], [25.75, 36.5], [17.0, 33.0], [9.625, 23.875], [9.525, 18.315]], planned_length: 43.3796, driven_length: 42.0443, optimal_time: 14.0148, step_limit: 85, oracle_steps: 48, min_clearance: 3.0876, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3028, average_visibility: 6.7228, dispersion: 1.2457, characteristic_dimension: 10.3201, tortuosity: 1.2865, score: 0.285}
  - name: cup-medium-002
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [25.078, 43.694], heading: -1.617}
    target: {center: [25.943, 11.7], radius: 2.0}
    obstacles:
      - {center: [19.627, 24.774], radius: 1.5}
      - {center: [19.591, 26.106], radius: 1.5}
      - {center: [19.555, 27.439], radius: 1.5}
      - {center: [19.519, 28.772], radius: 1.5}
      - {center: [19.483, 30.105], radius: 1.5}
      - {center: [19.447, 31.438], radius: 1.5}
      - {center: [33.622, 25.152], radius: 1.5}
      - {center: [33.586, 26.484], radius: 1.5}
      - {center: [33.55, 27.817], radius: 1.5}
      - {center: [33.514, 29.15], radius: 1.5}
      - {center: [33.478, 30.483], radius: 1.5}
      - {center: [33.442, 31.816], radius: 1.5}
      - {center: [19.663, 23.441], radius: 1.5}
      - {center: [21.062, 23.478], radius: 1.5}
      - {center: [22.462, 23.516], radius: 1.5}
      - {center: [23.861, 23.554], radius: 1.5}
      - {center: [25.261, 23.592], radius: 1.5}
      - {center: [26.66, 23.63], radius: 1.5}
      - {center: [28.06, 23.667], radius: 1.5}
      - {center: [29.459, 23.705], radius: 1.5}
      - {center: [30.859, 23.743], radius: 1.5}
      - {center: [32.258, 23.781], radius: 1.5}
      - {center: [33.658, 23.819], radius: 1.5}
    oracle: {waypoints: [[25.078, 43.694], [15.125, 34.0], [14.5, 32.25], [14.875, 22.0], [16.0, 20.0], [25.943, 11.7]], planned_length: 41.2555, driven_length: 40.7984, optimal_time: 13.5995, step_limit: 82, oracle_steps: 45, min_clearance: 3.0638, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3387, average_visibility: 6.6835, dispersion: 1.497, characteristic_dimension: 10.3398, tortuosity: 1.289, score: 0.291}
  - name: cup-medium-003
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [17.605, 39.061], heading: -1.412}
    target: {center: [34.61, 10.814], radius: 2.0}
    obstacles:
      - {center: [21.295, 20.012], radius: 1.5}
      - {center: [20.607, 21.154], radius: 1.5}
      - {center: [19.92, 22.296], radius: 1.5}
      - {center: [19.232, 23.439], radius: 1.5}
      - {center: [18.544, 24.581], radius: 1.5}
      - {center: [17.856, 25.723], radius: 1.5}
      - {center: [33.289, 27.233], radius: 1.5}
      - {center: [32.601, 28.375], radius: 1.5}
      - {center: [31.914, 29.517], radius: 1.5}
      - {center: [31.226, 30.66], radius: 1.5}
      - {center: [30.538, 31.802], radius: 1.5}
      - {center: [29.851, 32.944], radius: 1.5}
      - {center: [21.983, 18.87], radius: 1.5}
      - {center: [23.182, 19.592], radius: 1.5}
      - {center: [24.381, 20.314], radius: 1.5}
      - {center: [25.581, 21.036], radius: 1.5}
      - {center: [26.78, 21.758], radius: 1.5}
      - {center: [27.98, 22.48], radius: 1.5}
      - {center: [29.179, 23.202], radius: 1.5}
      - {center: [30.379, 23.924], radius: 1.5}
      - {center: [31.578, 24.646], radius: 1.5}
      - {center: [32.777, 25.368], radius: 1.5}
      - {center: [33.977, 26.09], radius: 1.5}
    oracle: {waypoints: [[17.605, 39.061], [12.875, 25.25], [13.625, 23.0], [18.5, 15.25], [28.125, 10.875], [34.61, 10.814]], planned_length: 43.1839, driven_length: 41.906, optimal_time: 13.9687, step_limit: 84, oracle_steps: 46, min_clearance: 2.9231, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0594, average_visibility: 6.7069, dispersion: 1.3333, characteristic_dimension: 10.0694, tortuosity: 1.3098, score: 0.3038}
  - name: cup-medium-004
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [10.026, 28.866], heading: -0.689}
    target: {center: [38.845, 14.911], radius: 2.0}
    obstacles:
      - {center: [22.117, 15.538], radius: 1.5}
      - {center: [20.917, 16.12], radius: 1.5}
      - {center: [19.717, 16.701], radius: 1.5}
      - {center: [18.517, 17.282], radius: 1.5}
      - {center: [17.317, 17.863], radius: 1.5}
      - {center: [16.117, 18.444], radius: 1.5}
      - {center: [28.218, 28.139], radius: 1.5}
      - {center: [27.018, 28.72], radius: 1.5}
      - {center: [25.818, 29.301], radius: 1.5}
      - {center: [24.618, 29.882], radius: 1.5}
      - {center: [23.418, 30.463], radius: 1.5}
      - {center: [22.218, 31.044], radius: 1.5}
      - {center: [23.317, 14.957], radius: 1.5}
      - {center: [23.927, 16.217], radius: 1.5}
      - {center: [24.537, 17.477], radius: 1.5}
      - {center: [25.147, 18.737], radius: 1.5}
      - {center: [25.757, 19.998], radius: 1.5}
      - {center: [26.368, 21.258], radius: 1.5}
      - {center: [26.978, 22.518], radius: 1.5}
      - {center: [27.588, 23.778], radius: 1.5}
      - {center: [28.198, 25.038], radius: 1.5}
      - {center: [28.808, 26.298], radius: 1.5}
      - {center: [29.418, 27.558], radius: 1.5}
    oracle: {waypoints: [[10.026, 28.866], [11.5, 16.5], [13.375, 14.25], [22.625, 10.0], [24.625, 10.125], [38.845, 14.911]], planned_length: 42.5697, driven_length: 41.7423, optimal_time: 13.9141, step_limit: 84, oracle_steps: 46, min_clearance: 2.999, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2915, average_visibility: 6.6906, dispersion: 1.4302, characteristic_dimension: 10.2989, tortuosity: 1.3295, score: 0.2963}
  - name: cup-medium-005
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [8.394, 31.45], heading: 0.114}
    target: {center: [38.779, 22.342], radius: 2.0}
    obstacles:
      - {center: [23.382, 19.924], radius: 1.5}
      - {center: [22.105, 20.307], radius: 1.5}
      - {center: [20.828, 20.69], radius: 1.5}
      - {center: [19.551, 21.073], radius: 1.5}
      - {center: [18.274, 21.455], radius: 1.5}
      - {center: [16.996, 21.838], radius: 1.5}
      - {center: [27.402, 33.335], radius: 1.5}
      - {center: [26.125, 33.717], radius: 1.5}
      - {center: [24.848, 34.1], radius: 1.5}
      - {center: [23.571, 34.483], radius: 1.5}
      - {center: [22.293, 34.866], radius: 1.5}
      - {center: [21.016, 35.249], radius: 1.5}
      - {center: [24.66, 19.541], radius: 1.5}
      - {center: [25.061, 20.882], radius: 1.5}
      - {center: [25.463, 22.223], radius: 1.5}
      - {center: [25.865, 23.564], radius: 1.5}
      - {center: [26.267, 24.905], radius: 1.5}
      - {center: [26.669, 26.246], radius: 1.5}
      - {center: [27.071, 27.587], radius: 1.5}
      - {center: [27.473, 28.929], radius: 1.5}
      - {center: [27.875, 30.27], radius: 1.5}
      - {center: [28.277, 31.611], radius: 1.5}
      - {center: [28.679, 32.952], radius: 1.5}
    oracle: {waypoints: [[8.394, 31.45], [12.875, 19.0], [14.5, 17.5], [24.625, 14.5], [27.25, 15.25], [38.779, 22.342]], planned_length: 42.2691, driven_length: 41.2824, optimal_time: 13.7608, step_limit: 83, oracle_steps: 47, min_clearance: 3.0325, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.338, average_visibility: 6.6875, dispersion: 1.4152, characteristic_dimension: 10.3439, tortuosity: 1.3325, score: 0.2939}
  - name: cup-medium-006
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [38.066, 15.736], heading: 2.875}
    target: {center: [11.363, 30.361], radius: 2.0}
    obstacles:
      - {center: [25.108, 30.805], radius: 1.5}
      - {center: [26.277, 30.165], radius: 1.5}
      - {center: [27.447, 29.524], radius: 1.5}
      - {center: [28.616, 28.884], radius: 1.5}
      - {center: [29.785, 28.243], radius: 1.5}
      - {center: [30.955, 27.603], radius: 1.5}
      - {center: [18.382, 18.526], radius: 1.5}
      - {center: [19.552, 17.886], radius: 1.5}
      - {center: [20.721, 17.245], radius: 1.5}
      - {center: [21.89, 16.605], radius: 1.5}
      - {center: [23.06, 15.964], radius: 1.5}
      - {center: [24.229, 15.324], radius: 1.5}
      - {center: [23.938, 31.446], radius: 1.5}
      - {center: [23.266, 30.218], radius: 1.5}
      - {center: [22.593, 28.99], radius: 1.5}
      - {center: [21.921, 27.762], radius: 1.5}
      - {center: [21.248, 26.534], radius: 1.5}
      - {center: [20.576, 25.306], radius: 1.5}
      - {center: [19.903, 24.078], radius: 1.5}
      - {center: [19.23, 22.851], radius: 1.5}
      - {center: [18.558, 21.623], radius: 1.5}
      - {center: [17.885, 20.395], radius: 1.5}
      - {center: [17.213, 19.167], radius: 1.5}
    oracle: {waypoints: [[38.066, 15.736], [24.375, 10.25], [21.875, 10.875], [13.75, 15.5], [11.375, 20.875], [11.363, 30.361]], planned_length: 42.0376, driven_length: 40.6859, optimal_time: 13.562, step_limit: 82, oracle_steps: 45, min_clearance: 3.0352, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1497, average_visibility: 6.6881, dispersion: 1.4706, characteristic_dimension: 10.1537, tortuosity: 1.3807, score: 0.3108}
  - name: cup-medium-007
    dim: 2
    family: cup
    tier: medium
    step_limit: 85
    start: {position: [8.273, 25.563], heading: -0.182}
    target: {center: [39.269, 32.601], radius: 2.0}
    obstacles:
      - {center: [25.985, 22.682], radius: 1.5}
      - {center: [24.685, 22.387], radius: 1.5}
      - {center: [23.384, 22.092], radius: 1.5}
      - {center: [22.084, 21.797], radius: 1.5}
      - {center: [20.784, 21.501], radius: 1.5}
      - {center: [19.484, 21.206], radius: 1.5}
      - {center: [22.885, 36.335], radius: 1.5}
      - {center: [21.584, 36.04], radius: 1.5}
      - {center: [20.284, 35.744], radius: 1.5}
      - {center: [18.984, 35.449], radius: 1.5}
      - {center: [17.684, 35.154], radius: 1.5}
      - {center: [16.384, 34.859], radius: 1.5}
      - {center: [27.285, 22.978], radius: 1.5}
      - {center: [26.975, 24.343], radius: 1.5}
      - {center: [26.665, 25.708], radius: 1.5}
      - {center: [26.355, 27.073], radius: 1.5}
      - {center: [26.045, 28.439], radius: 1.5}
      - {center: [25.735, 29.804], radius: 1.5}
      - {center: [25.425, 31.169], radius: 1.5}
      - {center: [25.115, 32.534], radius: 1.5}
      - {center: [24.805, 33.9], radius: 1.5}
      - {center: [24.495, 35.265], radius: 1.5}
      - {center: [24.185, 36.63], radius: 1.5}
    oracle: {waypoints: [[8.273, 25.563], [16.75, 17.0], [18.75, 16.25], [22.0, 16.625], [29.75, 18.625], [39.375, 29.625], [39.269, 32.601]], planned_length: 43.0551, driven_length: 42.3809, optimal_time: 14.127, step_limit: 85, oracle_steps: 48, min_clearance: 3.1241, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2216, average_visibility: 6.7013, dispersion: 1.3563, characteristic_dimension: 10.2289, tortuosity: 1.3546, score: 0.3008}
  - name: cup-medium-008
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [8.699, 20.733], heading: 0.625}
    target: {center: [39.14, 24.423], radius: 2.0}
    obstacles:
      - {center: [26.327, 17.202], radius: 1.5}
      - {center: [25.004, 17.041], radius: 1.5}
      - {center: [23.68, 16.881], radius: 1.5}
      - {center: [22.357, 16.72], radius: 1.5}
      - {center: [21.033, 16.56], radius: 1.5}
      - {center: [19.709, 16.399], radius: 1.5}
      - {center: [24.643, 31.1], radius: 1.5}
      - {center: [23.319, 30.939], radius: 1.5}
      - {center: [21.996, 30.779], radius: 1.5}
      - {center: [20.672, 30.619], radius: 1.5}
      - {center: [19.348, 30.458], radius: 1.5}
      - {center: [18.025, 30.298], radius: 1.5}
      - {center: [27.651, 17.362], radius: 1.5}
      - {center: [27.483, 18.752], radius: 1.5}
      - {center: [27.314, 20.142], radius: 1.5}
      - {center: [27.146, 21.531], radius: 1.5}
      - {center: [26.977, 22.921], radius: 1.5}
      - {center: [26.809, 24.311], radius: 1.5}
      - {center: [26.64, 25.701], radius: 1.5}
      - {center: [26.472, 27.091], radius: 1.5}
      - {center: [26.304, 28.481], radius: 1.5}
      - {center: [26.135, 29.87], radius: 1.5}
      - {center: [25.967, 31.26], radius: 1.5}
    oracle: {waypoints: [[8.699, 20.733], [17.5, 11.875], [19.375, 11.375], [21.875, 11.625], [28.875, 12.5], [30.5, 13.25], [39.125, 24.125], [39.14, 24.423]], planned_length: 39.9625, driven_length: 38.953, optimal_time: 12.9843, step_limit: 78, oracle_steps: 45, min_clearance: 3.2179, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2566, average_visibility: 6.6779, dispersion: 1.4907, characteristic_dimension: 10.2593, tortuosity: 1.3032, score: 0.2971}
  - name: cup-medium-009
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [29.379, 8.679], heading: 2.179}
    target: {center: [25.499, 40.098], radius: 2.0}
    obstacles:
      - {center: [32.873, 26.923], radius: 1.5}
      - {center: [33.036, 25.6], radius: 1.5}
      - {center: [33.2, 24.277], radius: 1.5}
      - {center: [33.363, 22.954], radius: 1.5}
      - {center: [33.527, 21.63], radius: 1.5}
      - {center: [33.69, 20.307], radius: 1.5}
      - {center: [18.979, 25.207], radius: 1.5}
      - {center: [19.142, 23.884], radius: 1.5}
      - {center: [19.305, 22.561], radius: 1.5}
      - {center: [19.469, 21.238], radius: 1.5}
      - {center: [19.632, 19.914], radius: 1.5}
      - {center: [19.796, 18.591], radius: 1.5}
      - {center: [32.71, 28.247], radius: 1.5}
      - {center: [31.32, 28.075], radius: 1.5}
      - {center: [29.931, 27.903], radius: 1.5}
      - {center: [28.541, 27.732], radius: 1.5}
      - {center: [27.152, 27.56], radius: 1.5}
      - {center: [25.762, 27.389], radius: 1.5}
      - {center: [24.373, 27.217], radius: 1.5}
      - {center: [22.983, 27.045], radius: 1.5}
      - {center: [21.594, 26.874], radius: 1.5}
      - {center: [20.205, 26.702], radius: 1.5}
      - {center: [18.815, 26.531], radius: 1.5}
    oracle: {waypoints: [[29.379, 8.679], [38.0, 17.75], [38.75, 20.625], [37.5, 29.75], [36.25, 31.875], [25.499, 40.098]], planned_length: 40.6962, driven_length: 39.6288, optimal_time: 13.2096, step_limit: 80, oracle_steps: 45, min_clearance: 3.1462, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3166, average_visibility: 6.696, dispersion: 1.4512, characteristic_dimension: 10.348, tortuosity: 1.2855, score: 0.2897}
  - name: cup-medium-010
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [10.194, 25.606], heading: -0.486}
    target: {center: [42.074, 18.535], radius: 2.0}
    obstacles:
      - {center: [26.472, 15.757], radius: 1.5}
      - {center: [25.171, 16.046], radius: 1.5}
      - {center: [23.869, 16.335], radius: 1.5}
      - {center: [22.567, 16.624], radius: 1.5}
      - {center: [21.266, 16.912], radius: 1.5}
      - {center: [19.964, 17.201], radius: 1.5}
      - {center: [29.504, 29.425], radius: 1.5}
      - {center: [28.202, 29.714], radius: 1.5}
      - {center: [26.901, 30.003], radius: 1.5}
      - {center: [25.599, 30.291], radius: 1.5}
      - {center: [24.297, 30.58], radius: 1.5}
      - {center: [22.995, 30.869], radius: 1.5}
      - {center: [27.774, 15.469], radius: 1.5}
      - {center: [28.077, 16.835], radius: 1.5}
      - {center: [28.38, 18.202], radius: 1.5}
      - {center: [28.684, 19.569], radius: 1.5}
      - {center: [28.987, 20.936], radius: 1.5}
      - {center: [29.29, 22.303], radius: 1.5}
      - {center: [29.593, 23.669], radius: 1.5}
      - {center: [29.896, 25.036], radius: 1.5}
      - {center: [30.199, 26.403], radius: 1.5}
      - {center: [30.502, 27.77], radius: 1.5}
      - {center: [30.806, 29.137], radius: 1.5}
    oracle: {waypoints: [[10.194, 25.606], [15.75, 14.5], [17.25, 13.0], [22.125, 11.625], [27.875, 10.375], [29.75, 10.875], [42.074, 18.535]], planned_length: 41.9401, driven_length: 40.862, optimal_time: 13.6207, step_limit: 82, oracle_steps: 45, min_clearance: 3.3026, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2801, average_visibility: 6.6991, dispersion: 1.4201, characteristic_dimension: 10.3066, tortuosity: 1.2843, score: 0.2908}
  - name: cup-medium-011
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [12.719, 36.597], heading: -0.603}
    target: {center: [36.83, 14.912], radius: 2.0}
    obstacles:
      - {center: [22.018, 18.476], radius: 1.5}
      - {center: [21.026, 19.368], radius: 1.5}
      - {center: [20.035, 20.259], radius: 1.5}
      - {center: [19.044, 21.151], radius: 1.5}
      - {center: [18.052, 22.042], radius: 1.5}
      - {center: [17.061, 22.934], radius: 1.5}
      - {center: [31.38, 28.885], radius: 1.5}
      - {center: [30.388, 29.777], radius: 1.5}
      - {center: [29.397, 30.668], radius: 1.5}
      - {center: [28.406, 31.56], radius: 1.5}
      - {center: [27.414, 32.452], radius: 1.5}
      - {center: [26.423, 33.343], radius: 1.5}
      - {center: [23.009, 17.584], radius: 1.5}
      - {center: [23.945, 18.625], radius: 1.5}
      - {center: [24.881, 19.666], radius: 1.5}
      - {center: [25.818, 20.707], radius: 1.5}
      - {center: [26.754, 21.748], radius: 1.5}
      - {center: [27.69, 22.789], radius: 1.5}
      - {center: [28.626, 23.83], radius: 1.5}
      - {center: [29.563, 24.871], radius: 1.5}
      - {center: [30.499, 25.912], radius: 1.5}
      - {center: [31.435, 26.953], radius: 1.5}
      - {center: [32.371, 27.994], radius: 1.5}
    oracle: {waypoints: [[12.719, 36.597], [26.875, 38.375], [29.25, 37.5], [37.125, 29.625], [36.83, 14.912]], planned_length: 42.6512, driven_length: 41.0886, optimal_time: 13.6962, step_limit: 83, oracle_steps: 46, min_clearance: 2.7286, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.015, average_visibility: 6.6722, dispersion: 1.3953, characteristic_dimension: 10.0153, tortuosity: 1.3153, score: 0.3095}
  - name: cup-medium-012
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [32.617, 37.452], heading: -2.441}
    target: {center: [16.342, 11.766], radius: 2.0}
    obstacles:
      - {center: [19.061, 26.919], radius: 1.5}
      - {center: [19.775, 28.045], radius: 1.5}
      - {center: [20.488, 29.172], radius: 1.5}
      - {center: [21.202, 30.298], radius: 1.5}
      - {center: [21.916, 31.424], radius: 1.5}
      - {center: [22.629, 32.55], radius: 1.5}
      - {center: [30.887, 19.426], radius: 1.5}
      - {center: [31.601, 20.552], radius: 1.5}
      - {center: [32.314, 21.679], radius: 1.5}
      - {center: [33.028, 22.805], radius: 1.5}
      - {center: [33.742, 23.931], radius: 1.5}
      - {center: [34.455, 25.057], radius: 1.5}
      - {center: [18.348, 25.793], radius: 1.5}
      - {center: [19.53, 25.043], radius: 1.5}
      - {center: [20.713, 24.294], radius: 1.5}
      - {center: [21.895, 23.545], radius: 1.5}
      - {center: [23.078, 22.796], radius: 1.5}
      - {center: [24.261, 22.046], radius: 1.5}
      - {center: [25.443, 21.297], radius: 1.5}
      - {center: [26.626, 20.548], radius: 1.5}
      - {center: [27.808, 19.798], radius: 1.5}
      - {center: [28.991, 19.049], radius: 1.5}
      - {center: [30.174, 18.3], radius: 1.5}
    oracle: {waypoints: [[32.617, 37.452], [21.25, 37.375], [19.25, 36.25], [15.375, 30.5], [13.5, 27.125], [13.375, 25.25], [16.342, 11.766]], planned_length: 40.1424, driven_length: 38.8948, optimal_time: 12.9649, step_limit: 78, oracle_steps: 43, min_clearance: 3.2522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3345, average_visibility: 6.6803, dispersion: 1.4938, characteristic_dimension: 10.3345, tortuosity: 1.3201, score: 0.2949}
  - name: cup-medium-013
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [16.284, 9.589], heading: 0.934}
    target: {center: [29.586, 40.517], radius: 2.0}
    obstacles:
      - {center: [31.054, 22.664], radius: 1.5}
      - {center: [30.527, 21.439], radius: 1.5}
      - {center: [30.0, 20.214], radius: 1.5}
      - {center: [29.474, 18.989], radius: 1.5}
      - {center: [28.947, 17.765], radius: 1.5}
      - {center: [28.42, 16.54], radius: 1.5}
      - {center: [18.193, 28.195], radius: 1.5}
      - {center: [17.666, 26.97], radius: 1.5}
      - {center: [17.139, 25.746], radius: 1.5}
      - {center: [16.613, 24.521], radius: 1.5}
      - {center: [16.086, 23.296], radius: 1.5}
      - {center: [15.559, 22.071], radius: 1.5}
      - {center: [31.581, 23.889], radius: 1.5}
      - {center: [30.295, 24.442], radius: 1.5}
      - {center: [29.009, 24.995], radius: 1.5}
      - {center: [27.722, 25.548], radius: 1.5}
      - {center: [26.436, 26.101], radius: 1.5}
      - {center: [25.15, 26.654], radius: 1.5}
      - {center: [23.864, 27.208], radius: 1.5}
      - {center: [22.578, 27.761], radius: 1.5}
      - {center: [21.292, 28.314], radius: 1.5}
      - {center: [20.006, 28.867], radius: 1.5}
      - {center: [18.72, 29.42], radius: 1.5}
    oracle: {waypoints: [[16.284, 9.589], [10.625, 21.25], [10.875, 23.875], [14.75, 32.5], [26.375, 40.625], [29.586, 40.517]], planned_length: 42.4497, driven_length: 41.8371, optimal_time: 13.9457, step_limit: 84, oracle_steps: 48, min_clearance: 3.0844, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2977, average_visibility: 6.7096, dispersion: 1.3216, characteristic_dimension: 10.3031, tortuosity: 1.2609, score: 0.2846}
  - name: cup-medium-014
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [15.147, 39.118], heading: -0.887}
    target: {center: [32.874, 10.871], radius: 2.0}
    obstacles:
      - {center: [19.421, 18.333], radius: 1.5}
      - {center: [18.713, 19.462], radius: 1.5}
      - {center: [18.004, 20.591], radius: 1.5}
      - {center: [17.295, 21.721], radius: 1.5}
      - {center: [16.586, 22.85], radius: 1.5}
      - {center: [15.878, 23.98], radius: 1.5}
      - {center: [31.28, 25.775], radius: 1.5}
      - {center: [30.571, 26.904], radius: 1.5}
      - {center: [29.862, 28.033], radius: 1.5}
      - {center: [29.153, 29.163], radius: 1.5}
      - {center: [28.445, 30.292], radius: 1.5}
      - {center: [27.736, 31.421], radius: 1.5}
      - {center: [20.13, 17.203], radius: 1.5}
      - {center: [21.316, 17.948], radius: 1.5}
      - {center: [22.502, 18.692], radius: 1.5}
      - {center: [23.688, 19.436], radius: 1.5}
      - {center: [24.873, 20.18], radius: 1.5}
      - {center: [26.059, 20.924], radius: 1.5}
      - {center: [27.245, 21.669], radius: 1.5}
      - {center: [28.431, 22.413], radius: 1.5}
      - {center: [29.617, 23.157], radius: 1.5}
      - {center: [30.803, 23.901], radius: 1.5}
      - {center: [31.988, 24.645], radius: 1.5}
    oracle: {waypoints: [[15.147, 39.118], [29.75, 36.0], [33.0, 32.375], [36.875, 25.75], [36.625, 22.75], [32.874, 10.871]], planned_length: 42.9433, driven_length: 41.7867, optimal_time: 13.9289, step_limit: 84, oracle_steps: 46, min_clearance: 3.143, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0563, average_visibility: 6.6905, dispersion: 1.3873, characteristic_dimension: 10.0643, tortuosity: 1.2877, score: 0.3032}
  - name: cup-medium-015
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [14.903, 13.154], heading: 1.132}
    target: {center: [32.081, 38.057], radius: 2.0}
    obstacles:
      - {center: [29.752, 22.426], radius: 1.5}
      - {center: [28.995, 21.328], radius: 1.5}
      - {center: [28.238, 20.231], radius: 1.5}
      - {center: [27.481, 19.133], radius: 1.5}
      - {center: [26.724, 18.035], radius: 1.5}
      - {center: [25.967, 16.938], radius: 1.5}
      - {center: [18.228, 30.375], radius: 1.5}
      - {center: [17.471, 29.278], radius: 1.5}
      - {center: [16.714, 28.18], radius: 1.5}
      - {center: [15.957, 27.083], radius: 1.5}
      - {center: [15.2, 25.985], radius: 1.5}
      - {center: [14.442, 24.887], radius: 1.5}
      - {center: [30.509, 23.523], radius: 1.5}
      - {center: [29.357, 24.318], radius: 1.5}
      - {center: [28.204, 25.113], radius: 1.5}
      - {center: [27.052, 25.908], radius: 1.5}
      - {center: [25.9, 26.703], radius: 1.5}
      - {center: [24.747, 27.498], radius: 1.5}
      - {center: [23.595, 28.293], radius: 1.5}
      - {center: [22.442, 29.088], radius: 1.5}
      - {center: [21.29, 29.883], radius: 1.5}
      - {center: [20.137, 30.678], radius: 1.5}
      - {center: [18.985, 31.473], radius: 1.5}
    oracle: {waypoints: [[14.903, 13.154], [27.375, 12.125], [29.25, 13.125], [32.625, 17.75], [35.375, 22.25], [35.125, 25.5], [32.081, 38.057]], planned_length: 41.8189, driven_length: 40.8298, optimal_time: 13.6099, step_limit: 82, oracle_steps: 47, min_clearance: 3.1893, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1809, average_visibility: 6.6789, dispersion: 1.4556, characteristic_dimension: 10.192, tortuosity: 1.3823, score: 0.309}
  - name: cup-medium-016
    dim: 2
    family: cup
    tier: medium
    step_limit: 86
    start: {position: [21.444, 42.329], heading: -1.406}
    target: {center: [28.955, 9.337], radius: 2.0}
    obstacles:
      - {center: [19.637, 22.287], radius: 1.5}
      - {center: [19.341, 23.587], radius: 1.5}
      - {center: [19.045, 24.887], radius: 1.5}
      - {center: [18.749, 26.187], radius: 1.5}
      - {center: [18.453, 27.487], radius: 1.5}
      - {center: [18.157, 28.787], radius: 1.5}
      - {center: [33.287, 25.395], radius: 1.5}
      - {center: [32.991, 26.695], radius: 1.5}
      - {center: [32.695, 27.995], radius: 1.5}
      - {center: [32.399, 29.295], radius: 1.5}
      - {center: [32.103, 30.595], radius: 1.5}
      - {center: [31.807, 31.895], radius: 1.5}
      - {center: [19.933, 20.987], radius: 1.5}
      - {center: [21.298, 21.298], radius: 1.5}
      - {center: [22.663, 21.608], radius: 1.5}
      - {center: [24.028, 21.919], radius: 1.5}
      - {center: [25.393, 22.23], radius: 1.5}
      - {center: [26.758, 22.541], radius: 1.5}
      - {center: [28.123, 22.851], radius: 1.5}
      - {center: [29.488, 23.162], radius: 1.5}
      - {center: [30.853, 23.473], radius: 1.5}
      - {center: [32.218, 23.784], radius: 1.5}
      - {center: [33.583, 24.094], radius: 1.5}
    oracle: {waypoints: [[21.444, 42.329], [13.375, 30.25], [13.375, 27.25], [15.375, 18.875], [16.125, 17.75], [26.125, 9.375], [28.955, 9.337]], planned_length: 43.3628, driven_length: 42.9366, optimal_time: 14.3122, step_limit: 86, oracle_steps: 48, min_clearance: 3.0562, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2822, average_visibility: 6.719, dispersion: 1.3257, characteristic_dimension: 10.2825, tortuosity: 1.2816, score: 0.2879}
  - name: cup-medium-017
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [39.851, 26.752], heading: -2.98}
    target: {center: [9.805, 32.053], radius: 2.0}
    obstacles:
      - {center: [24.5, 37.774], radius: 1.5}
      - {center: [25.813, 37.542], radius: 1.5}
      - {center: [27.126, 37.311], radius: 1.5}
      - {center: [28.439, 37.079], radius: 1.5}
      - {center: [29.752, 36.847], radius: 1.5}
      - {center: [31.065, 36.616], radius: 1.5}
      - {center: [22.067, 23.987], radius: 1.5}
      - {center: [23.381, 23.755], radius: 1.5}
      - {center: [24.694, 23.524], radius: 1.5}
      - {center: [26.007, 23.292], radius: 1.5}
      - {center: [27.32, 23.06], radius: 1.5}
      - {center: [28.633, 22.829], radius: 1.5}
      - {center: [23.187, 38.006], radius: 1.5}
      - {center: [22.944, 36.627], radius: 1.5}
      - {center: [22.7, 35.248], radius: 1.5}
      - {center: [22.457, 33.87], radius: 1.5}
      - {center: [22.214, 32.491], radius: 1.5}
      - {center: [21.971, 31.112], radius: 1.5}
      - {center: [21.727, 29.734], radius: 1.5}
      - {center: [21.484, 28.355], radius: 1.5}
      - {center: [21.241, 26.976], radius: 1.5}
      - {center: [20.998, 25.597], radius: 1.5}
      - {center: [20.754, 24.219], radius: 1.5}
    oracle: {waypoints: [[39.851, 26.752], [30.375, 18.125], [27.875, 17.875], [18.75, 19.625], [17.125, 20.75], [9.805, 32.053]], planned_length: 40.0613, driven_length: 39.2683, optimal_time: 13.0894, step_limit: 79, oracle_steps: 43, min_clearance: 3.0738, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1511, average_visibility: 6.6746, dispersion: 1.4938, characteristic_dimension: 10.1572, tortuosity: 1.3131, score: 0.3042}
  - name: cup-medium-018
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [38.275, 16.881], heading: 2.374}
    target: {center: [10.627, 32.962], radius: 2.0}
    obstacles:
      - {center: [26.821, 30.501], radius: 1.5}
      - {center: [27.974, 29.831], radius: 1.5}
      - {center: [29.126, 29.16], radius: 1.5}
      - {center: [30.279, 28.49], radius: 1.5}
      - {center: [31.431, 27.819], radius: 1.5}
      - {center: [32.584, 27.149], radius: 1.5}
      - {center: [19.782, 18.399], radius: 1.5}
      - {center: [20.935, 17.729], radius: 1.5}
      - {center: [22.087, 17.058], radius: 1.5}
      - {center: [23.24, 16.388], radius: 1.5}
      - {center: [24.392, 15.718], radius: 1.5}
      - {center: [25.545, 15.047], radius: 1.5}
      - {center: [25.668, 31.171], radius: 1.5}
      - {center: [24.965, 29.961], radius: 1.5}
      - {center: [24.261, 28.751], radius: 1.5}
      - {center: [23.557, 27.541], radius: 1.5}
      - {center: [22.853, 26.331], radius: 1.5}
      - {center: [22.149, 25.12], radius: 1.5}
      - {center: [21.445, 23.91], radius: 1.5}
      - {center: [20.741, 22.7], radius: 1.5}
      - {center: [20.037, 21.49], radius: 1.5}
      - {center: [19.333, 20.28], radius: 1.5}
      - {center: [18.629, 19.07], radius: 1.5}
    oracle: {waypoints: [[38.275, 16.881], [37.125, 29.25], [35.5, 31.25], [27.0, 36.0], [24.875, 36.125], [10.627, 32.962]], planned_length: 41.46, driven_length: 40.9985, optimal_time: 13.6662, step_limit: 82, oracle_steps: 45, min_clearance: 3.0492, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.216, average_visibility: 6.692, dispersion: 1.4491, characteristic_dimension: 10.2304, tortuosity: 1.2963, score: 0.2969}
  - name: cup-medium-019
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [38.936, 15.945], heading: 2.854}
    target: {center: [11.07, 32.206], radius: 2.0}
    obstacles:
      - {center: [25.529, 31.294], radius: 1.5}
      - {center: [26.681, 30.622], radius: 1.5}
      - {center: [27.832, 29.95], radius: 1.5}
      - {center: [28.984, 29.278], radius: 1.5}
      - {center: [30.136, 28.606], radius: 1.5}
      - {center: [31.287, 27.934], radius: 1.5}
      - {center: [18.473, 19.202], radius: 1.5}
      - {center: [19.625, 18.53], radius: 1.5}
      - {center: [20.776, 17.858], radius: 1.5}
      - {center: [21.928, 17.186], radius: 1.5}
      - {center: [23.08, 16.514], radius: 1.5}
      - {center: [24.231, 15.842], radius: 1.5}
      - {center: [24.377, 31.966], radius: 1.5}
      - {center: [23.672, 30.756], radius: 1.5}
      - {center: [22.966, 29.547], radius: 1.5}
      - {center: [22.261, 28.338], radius: 1.5}
      - {center: [21.555, 27.129], radius: 1.5}
      - {center: [20.849, 25.92], radius: 1.5}
      - {center: [20.144, 24.71], radius: 1.5}
      - {center: [19.438, 23.501], radius: 1.5}
      - {center: [18.733, 22.292], radius: 1.5}
      - {center: [18.027, 21.083], radius: 1.5}
      - {center: [17.322, 19.874], radius: 1.5}
    oracle: {waypoints: [[38.936, 15.945], [35.625, 30.5], [33.125, 32.625], [25.375, 36.875], [22.5, 36.625], [11.07, 32.206]], planned_length: 42.1871, driven_length: 40.8746, optimal_time: 13.6249, step_limit: 82, oracle_steps: 46, min_clearance: 3.0525, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2656, average_visibility: 6.686, dispersion: 1.4471, characteristic_dimension: 10.2775, tortuosity: 1.3076, score: 0.2957}
  - name: cup-medium-020
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [35.845, 12.366], heading: 2.015}
    target: {center: [16.763, 37.754], radius: 2.0}
    obstacles:
      - {center: [30.517, 31.374], radius: 1.5}
      - {center: [31.318, 30.308], radius: 1.5}
      - {center: [32.119, 29.242], radius: 1.5}
      - {center: [32.921, 28.176], radius: 1.5}
      - {center: [33.722, 27.11], radius: 1.5}
      - {center: [34.523, 26.045], radius: 1.5}
      - {center: [19.326, 22.962], radius: 1.5}
      - {center: [20.127, 21.896], radius: 1.5}
      - {center: [20.928, 20.831], radius: 1.5}
      - {center: [21.729, 19.765], radius: 1.5}
      - {center: [22.53, 18.699], radius: 1.5}
      - {center: [23.331, 17.633], radius: 1.5}
      - {center: [29.716, 32.44], radius: 1.5}
      - {center: [28.597, 31.599], radius: 1.5}
      - {center: [27.478, 30.757], radius: 1.5}
      - {center: [26.359, 29.916], radius: 1.5}
      - {center: [25.24, 29.075], radius: 1.5}
      - {center: [24.12, 28.234], radius: 1.5}
      - {center: [23.001, 27.393], radius: 1.5}
      - {center: [21.882, 26.552], radius: 1.5}
      - {center: [20.763, 25.71], radius: 1.5}
      - {center: [19.644, 24.869], radius: 1.5}
      - {center: [18.525, 24.028], radius: 1.5}
    oracle: {waypoints: [[35.845, 12.366], [21.75, 12.875], [19.875, 14.0], [16.125, 18.875], [13.75, 22.5], [13.625, 25.125], [16.763, 37.754]], planned_length: 42.416, driven_length: 41.871, optimal_time: 13.957, step_limit: 84, oracle_steps: 47, min_clearance: 3.0963, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.312, average_visibility: 6.6928, dispersion: 1.4269, characteristic_dimension: 10.3175, tortuosity: 1.3355, score: 0.2958}
  - name: cup-medium-021
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [37.855, 34.385], heading: -2.775}
    target: {center: [11.441, 16.546], radius: 2.0}
    obstacles:
      - {center: [19.353, 29.223], radius: 1.5}
      - {center: [20.458, 29.969], radius: 1.5}
      - {center: [21.563, 30.715], radius: 1.5}
      - {center: [22.668, 31.461], radius: 1.5}
      - {center: [23.773, 32.208], radius: 1.5}
      - {center: [24.878, 32.954], radius: 1.5}
      - {center: [27.189, 17.621], radius: 1.5}
      - {center: [28.294, 18.367], radius: 1.5}
      - {center: [29.399, 19.113], radius: 1.5}
      - {center: [30.503, 19.859], radius: 1.5}
      - {center: [31.608, 20.605], radius: 1.5}
      - {center: [32.713, 21.352], radius: 1.5}
      - {center: [18.248, 28.476], radius: 1.5}
      - {center: [19.032, 27.316], radius: 1.5}
      - {center: [19.815, 26.156], radius: 1.5}
      - {center: [20.599, 24.996], radius: 1.5}
      - {center: [21.383, 23.836], radius: 1.5}
      - {center: [22.166, 22.675], radius: 1.5}
      - {center: [22.95, 21.515], radius: 1.5}
      - {center: [23.733, 20.355], radius: 1.5}
      - {center: [24.517, 19.195], radius: 1.5}
      - {center: [25.3, 18.035], radius: 1.5}
      - {center: [26.084, 16.874], radius: 1.5}
    oracle: {waypoints: [[37.855, 34.385], [24.625, 38.0], [22.5, 37.375], [14.625, 32.0], [11.375, 25.625], [11.441, 16.546]], planned_length: 41.6994, driven_length: 41.1028, optimal_time: 13.7009, step_limit: 83, oracle_steps: 45, min_clearance: 3.1325, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3018, average_visibility: 6.7116, dispersion: 1.4048, characteristic_dimension: 10.3273, tortuosity: 1.3083, score: 0.2917}
  - name: cup-medium-022
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [22.214, 10.485], heading: 1.224}
    target: {center: [26.259, 41.109], radius: 2.0}
    obstacles:
      - {center: [32.759, 26.83], radius: 1.5}
      - {center: [32.585, 25.509], radius: 1.5}
      - {center: [32.41, 24.187], radius: 1.5}
      - {center: [32.236, 22.865], radius: 1.5}
      - {center: [32.061, 21.543], radius: 1.5}
      - {center: [31.886, 20.221], radius: 1.5}
      - {center: [18.88, 28.664], radius: 1.5}
      - {center: [18.705, 27.342], radius: 1.5}
      - {center: [18.531, 26.02], radius: 1.5}
      - {center: [18.356, 24.698], radius: 1.5}
      - {center: [18.181, 23.376], radius: 1.5}
      - {center: [18.007, 22.054], radius: 1.5}
      - {center: [32.934, 28.152], radius: 1.5}
      - {center: [31.546, 28.336], radius: 1.5}
      - {center: [30.158, 28.519], radius: 1.5}
      - {center: [28.77, 28.702], radius: 1.5}
      - {center: [27.382, 28.886], radius: 1.5}
      - {center: [25.994, 29.069], radius: 1.5}
      - {center: [24.606, 29.252], radius: 1.5}
      - {center: [23.218, 29.436], radius: 1.5}
      - {center: [21.83, 29.619], radius: 1.5}
      - {center: [20.442, 29.802], radius: 1.5}
      - {center: [19.054, 29.985], radius: 1.5}
    oracle: {waypoints: [[22.214, 10.485], [13.625, 19.625], [13.0, 21.875], [14.375, 31.75], [15.75, 33.75], [26.259, 41.109]], planned_length: 40.1043, driven_length: 38.9784, optimal_time: 12.9928, step_limit: 78, oracle_steps: 44, min_clearance: 3.0804, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3569, average_visibility: 6.6783, dispersion: 1.5062, characteristic_dimension: 10.3583, tortuosity: 1.2983, score: 0.2915}
  - name: cup-medium-023
    dim: 2
    family: cup
    tier: medium
    step_limit: 85
    start: {position: [9.534, 22.531], heading: 0.358}
    target: {center: [40.264, 34.746], radius: 2.0}
    obstacles:
      - {center: [30.391, 23.759], radius: 1.5}
      - {center: [29.152, 23.266], radius: 1.5}
      - {center: [27.913, 22.774], radius: 1.5}
      - {center: [26.674, 22.281], radius: 1.5}
      - {center: [25.435, 21.789], radius: 1.5}
      - {center: [24.196, 21.296], radius: 1.5}
      - {center: [25.22, 36.769], radius: 1.5}
      - {center: [23.981, 36.276], radius: 1.5}
      - {center: [22.742, 35.784], radius: 1.5}
      - {center: [21.503, 35.291], radius: 1.5}
      - {center: [20.264, 34.799], radius: 1.5}
      - {center: [19.025, 34.306], radius: 1.5}
      - {center: [31.63, 24.251], radius: 1.5}
      - {center: [31.113, 25.552], radius: 1.5}
      - {center: [30.596, 26.853], radius: 1.5}
      - {center: [30.079, 28.154], radius: 1.5}
      - {center: [29.562, 29.455], radius: 1.5}
      - {center: [29.044, 30.756], radius: 1.5}
      - {center: [28.527, 32.057], radius: 1.5}
      - {center: [28.01, 33.358], radius: 1.5}
      - {center: [27.493, 34.659], radius: 1.5}
      - {center: [26.976, 35.96], radius: 1.5}
      - {center: [26.459, 37.261], radius: 1.5}
    oracle: {waypoints: [[9.534, 22.531], [23.875, 16.25], [26.625, 16.875], [34.5, 20.125], [40.375, 29.375], [40.264, 34.746]], planned_length: 43.3257, driven_length: 42.4337, optimal_time: 14.1446, step_limit: 85, oracle_steps: 48, min_clearance: 2.9915, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1351, average_visibility: 6.708, dispersion: 1.3029, characteristic_dimension: 10.1862, tortuosity: 1.3102, score: 0.2981}
  - name: cup-medium-024
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [11.558, 34.394], heading: -0.739}
    target: {center: [38.442, 14.004], radius: 2.0}
    obstacles:
      - {center: [22.58, 18.124], radius: 1.5}
      - {center: [21.517, 18.93], radius: 1.5}
      - {center: [20.455, 19.735], radius: 1.5}
      - {center: [19.393, 20.541], radius: 1.5}
      - {center: [18.33, 21.347], radius: 1.5}
      - {center: [17.268, 22.153], radius: 1.5}
      - {center: [31.04, 29.279], radius: 1.5}
      - {center: [29.977, 30.084], radius: 1.5}
      - {center: [28.915, 30.89], radius: 1.5}
      - {center: [27.853, 31.696], radius: 1.5}
      - {center: [26.79, 32.501], radius: 1.5}
      - {center: [25.728, 33.307], radius: 1.5}
      - {center: [23.642, 17.318], radius: 1.5}
      - {center: [24.488, 18.434], radius: 1.5}
      - {center: [25.334, 19.549], radius: 1.5}
      - {center: [26.18, 20.665], radius: 1.5}
      - {center: [27.026, 21.78], radius: 1.5}
      - {center: [27.872, 22.895], radius: 1.5}
      - {center: [28.718, 24.011], radius: 1.5}
      - {center: [29.564, 25.126], radius: 1.5}
      - {center: [30.41, 26.242], radius: 1.5}
      - {center: [31.256, 27.357], radius: 1.5}
      - {center: [32.102, 28.473], radius: 1.5}
    oracle: {waypoints: [[11.558, 34.394], [12.625, 20.25], [13.375, 19.0], [19.5, 14.125], [23.875, 12.25], [38.442, 14.004]], planned_length: 42.9022, driven_length: 41.9248, optimal_time: 13.9749, step_limit: 84, oracle_steps: 46, min_clearance: 3.0671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0671, average_visibility: 6.7036, dispersion: 1.3642, characteristic_dimension: 10.0712, tortuosity: 1.2715, score: 0.2997}
  - name: cup-medium-025
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [39.133, 22.175], heading: 3.03}
    target: {center: [8.883, 32.601], radius: 2.0}
    obstacles:
      - {center: [23.045, 33.69], radius: 1.5}
      - {center: [24.306, 33.256], radius: 1.5}
      - {center: [25.566, 32.821], radius: 1.5}
      - {center: [26.827, 32.387], radius: 1.5}
      - {center: [28.087, 31.952], radius: 1.5}
      - {center: [29.348, 31.518], radius: 1.5}
      - {center: [18.483, 20.455], radius: 1.5}
      - {center: [19.743, 20.02], radius: 1.5}
      - {center: [21.004, 19.586], radius: 1.5}
      - {center: [22.265, 19.151], radius: 1.5}
      - {center: [23.525, 18.717], radius: 1.5}
      - {center: [24.786, 18.282], radius: 1.5}
      - {center: [21.785, 34.125], radius: 1.5}
      - {center: [21.328, 32.801], radius: 1.5}
      - {center: [20.872, 31.478], radius: 1.5}
      - {center: [20.416, 30.154], radius: 1.5}
      - {center: [19.96, 28.831], radius: 1.5}
      - {center: [19.503, 27.507], radius: 1.5}
      - {center: [19.047, 26.183], radius: 1.5}
      - {center: [18.591, 24.86], radius: 1.5}
      - {center: [18.135, 23.536], radius: 1.5}
      - {center: [17.679, 22.213], radius: 1.5}
      - {center: [17.222, 20.889], radius: 1.5}
    oracle: {waypoints: [[39.133, 22.175], [33.0, 35.0], [30.625, 36.375], [23.0, 39.0], [20.625, 39.0], [8.883, 32.601]], planned_length: 40.7719, driven_length: 39.9721, optimal_time: 13.324, step_limit: 80, oracle_steps: 45, min_clearance: 3.0831, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2969, average_visibility: 6.6871, dispersion: 1.4667, characteristic_dimension: 10.3022, tortuosity: 1.2743, score: 0.2905}
  - name: cup-medium-026
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [36.736, 14.587], heading: 2.813}
    target: {center: [13.316, 36.813], radius: 2.0}
    obstacles:
      - {center: [29.277, 32.49], radius: 1.5}
      - {center: [30.244, 31.573], radius: 1.5}
      - {center: [31.211, 30.655], radius: 1.5}
      - {center: [32.179, 29.737], radius: 1.5}
      - {center: [33.146, 28.819], radius: 1.5}
      - {center: [34.113, 27.901], radius: 1.5}
      - {center: [19.64, 22.335], radius: 1.5}
      - {center: [20.607, 21.418], radius: 1.5}
      - {center: [21.574, 20.5], radius: 1.5}
      - {center: [22.541, 19.582], radius: 1.5}
      - {center: [23.508, 18.664], radius: 1.5}
      - {center: [24.476, 17.746], radius: 1.5}
      - {center: [28.31, 33.408], radius: 1.5}
      - {center: [27.346, 32.393], radius: 1.5}
      - {center: [26.383, 31.377], radius: 1.5}
      - {center: [25.419, 30.362], radius: 1.5}
      - {center: [24.455, 29.346], radius: 1.5}
      - {center: [23.491, 28.331], radius: 1.5}
      - {center: [22.528, 27.315], radius: 1.5}
      - {center: [21.564, 26.3], radius: 1.5}
      - {center: [20.6, 25.284], radius: 1.5}
      - {center: [19.636, 24.269], radius: 1.5}
      - {center: [18.673, 23.253], radius: 1.5}
    oracle: {waypoints: [[36.736, 14.587], [23.25, 12.875], [21.125, 14.0], [14.625, 20.25], [13.375, 24.875], [13.316, 36.813]], planned_length: 41.7451, driven_length: 40.3586, optimal_time: 13.4529, step_limit: 81, oracle_steps: 44, min_clearance: 3.1357, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1778, average_visibility: 6.6952, dispersion: 1.4286, characteristic_dimension: 10.2055, tortuosity: 1.2929, score: 0.2977}
  - name: cup-medium-027
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [6.451, 24.902], heading: -0.063}
    target: {center: [36.993, 27.464], radius: 2.0}
    obstacles:
      - {center: [23.781, 19.794], radius: 1.5}
      - {center: [22.453, 19.682], radius: 1.5}
      - {center: [21.124, 19.571], radius: 1.5}
      - {center: [19.795, 19.459], radius: 1.5}
      - {center: [18.467, 19.348], radius: 1.5}
      - {center: [17.138, 19.236], radius: 1.5}
      - {center: [22.611, 33.744], radius: 1.5}
      - {center: [21.282, 33.633], radius: 1.5}
      - {center: [19.953, 33.522], radius: 1.5}
      - {center: [18.625, 33.41], radius: 1.5}
      - {center: [17.296, 33.299], radius: 1.5}
      - {center: [15.967, 33.187], radius: 1.5}
      - {center: [25.11, 19.905], radius: 1.5}
      - {center: [24.993, 21.3], radius: 1.5}
      - {center: [24.876, 22.695], radius: 1.5}
      - {center: [24.759, 24.09], radius: 1.5}
      - {center: [24.642, 25.485], radius: 1.5}
      - {center: [24.525, 26.88], radius: 1.5}
      - {center: [24.408, 28.276], radius: 1.5}
      - {center: [24.291, 29.671], radius: 1.5}
      - {center: [24.174, 31.066], radius: 1.5}
      - {center: [24.057, 32.461], radius: 1.5}
      - {center: [23.939, 33.856], radius: 1.5}
    oracle: {waypoints: [[6.451, 24.902], [14.25, 15.125], [16.625, 14.25], [26.625, 15.125], [29.0, 16.75], [36.993, 27.464]], planned_length: 41.3206, driven_length: 40.1325, optimal_time: 13.3775, step_limit: 81, oracle_steps: 45, min_clearance: 3.1108, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3017, average_visibility: 6.6827, dispersion: 1.521, characteristic_dimension: 10.3423, tortuosity: 1.3482, score: 0.2997}
  - name: cup-medium-028
    dim: 2
    family: cup
    tier: medium
    step_limit: 88
    start: {position: [18.66, 9.356], heading: 1.178}
    target: {center: [29.105, 41.311], radius: 2.0}
    obstacles:
      - {center: [31.046, 24.602], radius: 1.5}
      - {center: [30.631, 23.334], radius: 1.5}
      - {center: [30.217, 22.067], radius: 1.5}
      - {center: [29.803, 20.8], radius: 1.5}
      - {center: [29.389, 19.532], radius: 1.5}
      - {center: [28.974, 18.265], radius: 1.5}
      - {center: [17.738, 28.951], radius: 1.5}
      - {center: [17.324, 27.684], radius: 1.5}
      - {center: [16.91, 26.417], radius: 1.5}
      - {center: [16.496, 25.149], radius: 1.5}
      - {center: [16.081, 23.882], radius: 1.5}
      - {center: [15.667, 22.615], radius: 1.5}
      - {center: [31.46, 25.869], radius: 1.5}
      - {center: [30.129, 26.304], radius: 1.5}
      - {center: [28.798, 26.739], radius: 1.5}
      - {center: [27.468, 27.174], radius: 1.5}
      - {center: [26.137, 27.609], radius: 1.5}
      - {center: [24.806, 28.044], radius: 1.5}
      - {center: [23.476, 28.479], radius: 1.5}
      - {center: [22.145, 28.914], radius: 1.5}
      - {center: [20.814, 29.349], radius: 1.5}
      - {center: [19.483, 29.784], radius: 1.5}
      - {center: [18.153, 30.219], radius: 1.5}
    oracle: {waypoints: [[18.66, 9.356], [10.875, 21.125], [10.875, 24.125], [13.875, 32.875], [23.875, 41.375], [29.105, 41.311]], planned_length: 44.7156, driven_length: 43.8583, optimal_time: 14.6194, step_limit: 88, oracle_steps: 50, min_clearance: 3.1018, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2933, average_visibility: 6.7253, dispersion: 1.2889, characteristic_dimension: 10.2962, tortuosity: 1.3301, score: 0.2918}
  - name: cup-medium-029
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [7.476, 30.787], heading: 0.006}
    target: {center: [39.854, 24.316], radius: 2.0}
    obstacles:
      - {center: [24.317, 21.016], radius: 1.5}
      - {center: [23.01, 21.278], radius: 1.5}
      - {center: [21.702, 21.539], radius: 1.5}
      - {center: [20.395, 21.8], radius: 1.5}
      - {center: [19.087, 22.062], radius: 1.5}
      - {center: [17.78, 22.323], radius: 1.5}
      - {center: [27.061, 34.745], radius: 1.5}
      - {center: [25.753, 35.006], radius: 1.5}
      - {center: [24.446, 35.268], radius: 1.5}
      - {center: [23.138, 35.529], radius: 1.5}
      - {center: [21.831, 35.79], radius: 1.5}
      - {center: [20.523, 36.052], radius: 1.5}
      - {center: [25.625, 20.755], radius: 1.5}
      - {center: [25.899, 22.128], radius: 1.5}
      - {center: [26.173, 23.501], radius: 1.5}
      - {center: [26.448, 24.874], radius: 1.5}
      - {center: [26.722, 26.247], radius: 1.5}
      - {center: [26.996, 27.619], radius: 1.5}
      - {center: [27.271, 28.992], radius: 1.5}
      - {center: [27.545, 30.365], radius: 1.5}
      - {center: [27.82, 31.738], radius: 1.5}
      - {center: [28.094, 33.111], radius: 1.5}
      - {center: [28.368, 34.484], radius: 1.5}
    oracle: {waypoints: [[7.476, 30.787], [14.25, 18.75], [16.375, 17.5], [25.875, 15.75], [28.125, 16.375], [39.854, 24.316]], planned_length: 42.437, driven_length: 41.2421, optimal_time: 13.7474, step_limit: 83, oracle_steps: 46, min_clearance: 3.0584, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3289, average_visibility: 6.7003, dispersion: 1.4035, characteristic_dimension: 10.3534, tortuosity: 1.2853, score: 0.2878}
  - name: cup-medium-030
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
    start: {position: [42.465, 24.623], heading: 2.956}
    target: {center: [12.487, 27.421], radius: 2.0}
    obstacles:
      - {center: [25.542, 31.963], radius: 1.5}
      - {center: [26.87, 31.839], radius: 1.5}
      - {center: [28.197, 31.715], radius: 1.5}
      - {center: [29.525, 31.591], radius: 1.5}
      - {center: [30.852, 31.467], radius: 1.5}
      - {center: [32.18, 31.343], radius: 1.5}
      - {center: [24.241, 18.023], radius: 1.5}
      - {center: [25.569, 17.899], radius: 1.5}
      - {center: [26.896, 17.775], radius: 1.5}
      - {center: [28.224, 17.652], radius: 1.5}
      - {center: [29.552, 17.528], radius: 1.5}
      - {center: [30.879, 17.404], radius: 1.5}
      - {center: [24.215, 32.087], radius: 1.5}
      - {center: [24.084, 30.693], radius: 1.5}
      - {center: [23.954, 29.299], radius: 1.5}
      - {center: [23.824, 27.905], radius: 1.5}
      - {center: [23.694, 26.511], radius: 1.5}
      - {center: [23.564, 25.117], radius: 1.5}
      - {center: [23.434, 23.723], radius: 1.5}
      - {center: [23.304, 22.329], radius: 1.5}
      - {center: [23.174, 20.935], radius: 1.5}
      - {center: [23.044, 19.541], radius: 1.5}
      - {center: [22.914, 18.147], radius: 1.5}
    oracle: {waypoints: [[42.465, 24.623], [35.75, 34.875], [34.0, 36.0], [30.875, 36.5], [23.875, 37.125], [22.0, 36.625], [12.487, 27.421]], planned_length: 39.7056, driven_length: 38.3112, optimal_time: 12.7704, step_limit: 77, oracle_steps: 43, min_clearance: 3.2478, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.302, average_visibility: 6.6717, dispersion: 1.55, characteristic_dimension: 10.3067, tortuosity: 1.3188, score: 0.2981}
  - name: cup-medium-031
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [37.838, 35.246], heading: -2.527}
    target: {center: [12.023, 14.271], radius: 2.0}
    obstacles:
      - {center: [19.026, 30.043], radius: 1.5}
      - {center: [20.061, 30.883], radius: 1.5}
      - {center: [21.095, 31.724], radius: 1.5}
      - {center: [22.13, 32.565], radius: 1.5}
      - {center: [23.165, 33.406], radius: 1.5}
      - {center: [24.2, 34.246], radius: 1.5}
      - {center: [27.854, 19.177], radius: 1.5}
      - {center: [28.889, 20.018], radius: 1.5}
      - {center: [29.924, 20.858], radius: 1.5}
      - {center: [30.959, 21.699], radius: 1.5}
      - {center: [31.993, 22.54], radius: 1.5}
      - {center: [33.028, 23.381], radius: 1.5}
      - {center: [17.991, 29.202], radius: 1.5}
      - {center: [18.874, 28.115], radius: 1.5}
      - {center: [19.757, 27.029], radius: 1.5}
      - {center: [20.639, 25.942], radius: 1.5}
      - {center: [21.522, 24.856], radius: 1.5}
      - {center: [22.405, 23.769], radius: 1.5}
      - {center: [23.288, 22.682], radius: 1.5}
      - {center: [24.171, 21.596], radius: 1.5}
      - {center: [25.054, 20.509], radius: 1.5}
      - {center: [25.936, 19.423], radius: 1.5}
      - {center: [26.819, 18.336], radius: 1.5}
    oracle: {waypoints: [[37.838, 35.246], [37.875, 22.125], [36.5, 19.75], [28.5, 13.625], [26.125, 13.375], [12.023, 14.271]], planned_length: 42.4594, driven_length: 41.4509, optimal_time: 13.817, step_limit: 83, oracle_steps: 46, min_clearance: 2.952, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2629, average_visibility: 6.6975, dispersion: 1.3801, characteristic_dimension: 10.2911, tortuosity: 1.2765, score: 0.2898}
  - name: cup-medium-032
    dim: 2
    family: cup
    tier: medium
    step_limit: 85
    start: {position: [31.997, 8.898], heading: 1.609}
    target: {center: [23.935, 41.226], radius: 2.0}
    obstacles:
      - {center: [34.012, 29.423], radius: 1.5}
      - {center: [34.335, 28.129], radius: 1.5}
      - {center: [34.657, 26.835], radius: 1.5}
      - {center: [34.98, 25.542], radius: 1.5}
      - {center: [35.303, 24.248], radius: 1.5}
      - {center: [35.625, 22.954], radius: 1.5}
      - {center: [20.428, 26.035], radius: 1.5}
      - {center: [20.751, 24.742], radius: 1.5}
      - {center: [21.073, 23.448], radius: 1.5}
      - {center: [21.396, 22.154], radius: 1.5}
      - {center: [21.719, 20.861], radius: 1.5}
      - {center: [22.041, 19.567], radius: 1.5}
      - {center: [33.689, 30.717], radius: 1.5}
      - {center: [32.331, 30.378], radius: 1.5}
      - {center: [30.973, 30.039], radius: 1.5}
      - {center: [29.614, 29.7], radius: 1.5}
      - {center: [28.256, 29.362], radius: 1.5}
      - {center: [26.897, 29.023], radius: 1.5}
      - {center: [25.539, 28.684], radius: 1.5}
      - {center: [24.181, 28.345], radius: 1.5}
      - {center: [22.822, 28.007], radius: 1.5}
      - {center: [21.464, 27.668], radius: 1.5}
      - {center: [20.105, 27.329], radius: 1.5}
    oracle: {waypoints: [[31.997, 8.898], [40.375, 21.375], [40.5, 24.125], [38.0, 33.25], [34.375, 35.875], [23.935, 41.226]], planned_length: 43.45, driven_length: 42.3478, optimal_time: 14.1159, step_limit: 85, oracle_steps: 46, min_clearance: 2.9981, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0801, average_visibility: 6.6952, dispersion: 1.3943, characteristic_dimension: 10.1197, tortuosity: 1.3041, score: 0.3033}
  - name: cup-medium-033
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [12.608, 36.86], heading: -0.54}
    target: {center: [37.104, 14.236], radius: 2.0}
    obstacles:
      - {center: [22.3, 19.78], radius: 1.5}
      - {center: [21.321, 20.685], radius: 1.5}
      - {center: [20.341, 21.589], radius: 1.5}
      - {center: [19.362, 22.494], radius: 1.5}
      - {center: [18.382, 23.399], radius: 1.5}
      - {center: [17.403, 24.303], radius: 1.5}
      - {center: [31.799, 30.065], radius: 1.5}
      - {center: [30.819, 30.97], radius: 1.5}
      - {center: [29.84, 31.874], radius: 1.5}
      - {center: [28.86, 32.779], radius: 1.5}
      - {center: [27.881, 33.683], radius: 1.5}
      - {center: [26.901, 34.588], radius: 1.5}
      - {center: [23.28, 18.876], radius: 1.5}
      - {center: [24.23, 19.904], radius: 1.5}
      - {center: [25.179, 20.933], radius: 1.5}
      - {center: [26.129, 21.961], radius: 1.5}
      - {center: [27.079, 22.989], radius: 1.5}
      - {center: [28.029, 24.018], radius: 1.5}
      - {center: [28.979, 25.046], radius: 1.5}
      - {center: [29.929, 26.075], radius: 1.5}
      - {center: [30.879, 27.103], radius: 1.5}
      - {center: [31.829, 28.132], radius: 1.5}
      - {center: [32.778, 29.16], radius: 1.5}
    oracle: {waypoints: [[12.608, 36.86], [12.625, 22.75], [13.625, 21.0], [22.375, 13.875], [37.104, 14.236]], planned_length: 42.143, driven_length: 40.534, optimal_time: 13.5113, step_limit: 82, oracle_steps: 46, min_clearance: 2.681, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9494, average_visibility: 6.6791, dispersion: 1.3882, characteristic_dimension: 9.9652, tortuosity: 1.2638, score: 0.3063}
  - name: cup-medium-034
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [31.552, 40.725], heading: -2.158}
    target: {center: [22.813, 8.161], radius: 2.0}
    obstacles:
      - {center: [18.936, 23.865], radius: 1.5}
      - {center: [19.282, 25.153], radius: 1.5}
      - {center: [19.627, 26.441], radius: 1.5}
      - {center: [19.973, 27.728], radius: 1.5}
      - {center: [20.318, 29.016], radius: 1.5}
      - {center: [20.664, 30.304], radius: 1.5}
      - {center: [32.458, 20.237], radius: 1.5}
      - {center: [32.803, 21.524], radius: 1.5}
      - {center: [33.149, 22.812], radius: 1.5}
      - {center: [33.494, 24.1], radius: 1.5}
      - {center: [33.84, 25.388], radius: 1.5}
      - {center: [34.185, 26.675], radius: 1.5}
      - {center: [18.59, 22.577], radius: 1.5}
      - {center: [19.943, 22.214], radius: 1.5}
      - {center: [21.295, 21.852], radius: 1.5}
      - {center: [22.647, 21.489], radius: 1.5}
      - {center: [23.999, 21.126], radius: 1.5}
      - {center: [25.351, 20.763], radius: 1.5}
      - {center: [26.703, 20.4], radius: 1.5}
      - {center: [28.055, 20.037], radius: 1.5}
      - {center: [29.408, 19.674], radius: 1.5}
      - {center: [30.76, 19.312], radius: 1.5}
      - {center: [32.112, 18.949], radius: 1.5}
    oracle: {waypoints: [[31.552, 40.725], [39.0, 28.125], [39.125, 25.875], [36.625, 16.75], [32.875, 13.875], [22.813, 8.161]], planned_length: 42.6479, driven_length: 41.8823, optimal_time: 13.9608, step_limit: 84, oracle_steps: 47, min_clearance: 3.1199, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9918, average_visibility: 6.6978, dispersion: 1.3837, characteristic_dimension: 10.0171, tortuosity: 1.2649, score: 0.3033}
  - name: cup-medium-035
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [8.137, 30.763], heading: -0.458}
    target: {center: [40.423, 29.266], radius: 2.0}
    obstacles:
      - {center: [26.714, 23.486], radius: 1.5}
      - {center: [25.382, 23.548], radius: 1.5}
      - {center: [24.05, 23.61], radius: 1.5}
      - {center: [22.718, 23.671], radius: 1.5}
      - {center: [21.386, 23.733], radius: 1.5}
      - {center: [20.055, 23.795], radius: 1.5}
      - {center: [27.363, 37.471], radius: 1.5}
      - {center: [26.031, 37.533], radius: 1.5}
      - {center: [24.699, 37.595], radius: 1.5}
      - {center: [23.367, 37.656], radius: 1.5}
      - {center: [22.035, 37.718], radius: 1.5}
      - {center: [20.703, 37.78], radius: 1.5}
      - {center: [28.046, 23.424], radius: 1.5}
      - {center: [28.111, 24.823], radius: 1.5}
      - {center: [28.176, 26.221], radius: 1.5}
      - {center: [28.24, 27.62], radius: 1.5}
      - {center: [28.305, 29.018], radius: 1.5}
      - {center: [28.37, 30.417], radius: 1.5}
      - {center: [28.435, 31.815], radius: 1.5}
      - {center: [28.5, 33.214], radius: 1.5}
      - {center: [28.565, 34.612], radius: 1.5}
      - {center: [28.63, 36.011], radius: 1.5}
      - {center: [28.694, 37.409], radius: 1.5}
    oracle: {waypoints: [[8.137, 30.763], [17.25, 19.625], [19.875, 18.75], [29.5, 18.625], [31.75, 20.0], [40.423, 29.266]], planned_length: 42.1124, driven_length: 40.7793, optimal_time: 13.5931, step_limit: 82, oracle_steps: 44, min_clearance: 2.957, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2808, average_visibility: 6.6906, dispersion: 1.3882, characteristic_dimension: 10.2838, tortuosity: 1.303, score: 0.2929}
  - name: cup-medium-036
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [10.348, 29.16], heading: -0.078}
    target: {center: [41.731, 20.894], radius: 2.0}
    obstacles:
      - {center: [25.496, 18.266], radius: 1.5}
      - {center: [24.206, 18.606], radius: 1.5}
      - {center: [22.917, 18.946], radius: 1.5}
      - {center: [21.628, 19.285], radius: 1.5}
      - {center: [20.338, 19.625], radius: 1.5}
      - {center: [19.049, 19.964], radius: 1.5}
      - {center: [29.062, 31.805], radius: 1.5}
      - {center: [27.772, 32.144], radius: 1.5}
      - {center: [26.483, 32.484], radius: 1.5}
      - {center: [25.193, 32.823], radius: 1.5}
      - {center: [23.904, 33.163], radius: 1.5}
      - {center: [22.615, 33.503], radius: 1.5}
      - {center: [26.785, 17.927], radius: 1.5}
      - {center: [27.142, 19.281], radius: 1.5}
      - {center: [27.498, 20.634], radius: 1.5}
      - {center: [27.855, 21.988], radius: 1.5}
      - {center: [28.211, 23.342], radius: 1.5}
      - {center: [28.568, 24.696], radius: 1.5}
      - {center: [28.925, 26.05], radius: 1.5}
      - {center: [29.281, 27.404], radius: 1.5}
      - {center: [29.638, 28.757], radius: 1.5}
      - {center: [29.994, 30.111], radius: 1.5}
      - {center: [30.351, 31.465], radius: 1.5}
    oracle: {waypoints: [[10.348, 29.16], [15.0, 17.0], [17.0, 15.375], [26.375, 12.875], [28.25, 13.125], [41.731, 20.894]], planned_length: 42.75, driven_length: 41.5814, optimal_time: 13.8605, step_limit: 84, oracle_steps: 47, min_clearance: 3.1882, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3408, average_visibility: 6.7043, dispersion: 1.3873, characteristic_dimension: 10.3459, tortuosity: 1.3173, score: 0.2908}
  - name: cup-medium-037
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [9.638, 28.436], heading: -0.7}
    target: {center: [39.662, 20.158], radius: 2.0}
    obstacles:
      - {center: [25.341, 15.969], radius: 1.5}
      - {center: [24.055, 16.324], radius: 1.5}
      - {center: [22.77, 16.678], radius: 1.5}
      - {center: [21.484, 17.032], radius: 1.5}
      - {center: [20.199, 17.387], radius: 1.5}
      - {center: [18.914, 17.741], radius: 1.5}
      - {center: [29.062, 29.466], radius: 1.5}
      - {center: [27.776, 29.82], radius: 1.5}
      - {center: [26.491, 30.174], radius: 1.5}
      - {center: [25.206, 30.529], radius: 1.5}
      - {center: [23.92, 30.883], radius: 1.5}
      - {center: [22.635, 31.238], radius: 1.5}
      - {center: [26.626, 15.615], radius: 1.5}
      - {center: [26.998, 16.964], radius: 1.5}
      - {center: [27.37, 18.314], radius: 1.5}
      - {center: [27.742, 19.664], radius: 1.5}
      - {center: [28.114, 21.013], radius: 1.5}
      - {center: [28.487, 22.363], radius: 1.5}
      - {center: [28.859, 23.713], radius: 1.5}
      - {center: [29.231, 25.062], radius: 1.5}
      - {center: [29.603, 26.412], radius: 1.5}
      - {center: [29.975, 27.762], radius: 1.5}
      - {center: [30.347, 29.111], radius: 1.5}
    oracle: {waypoints: [[9.638, 28.436], [21.0, 36.0], [23.75, 36.125], [33.0, 33.375], [39.625, 24.375], [39.662, 20.158]], planned_length: 41.4451, driven_length: 40.328, optimal_time: 13.4427, step_limit: 81, oracle_steps: 47, min_clearance: 3.0379, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1646, average_visibility: 6.6937, dispersion: 1.4251, characteristic_dimension: 10.201, tortuosity: 1.3307, score: 0.3026}
  - name: cup-medium-038
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [17.357, 10.448], heading: 1.708}
    target: {center: [22.525, 43.103], radius: 2.0}
    obstacles:
      - {center: [25.953, 28.817], radius: 1.5}
      - {center: [25.745, 27.5], radius: 1.5}
      - {center: [25.536, 26.183], radius: 1.5}
      - {center: [25.328, 24.866], radius: 1.5}
      - {center: [25.12, 23.549], radius: 1.5}
      - {center: [24.911, 22.232], radius: 1.5}
      - {center: [12.125, 31.005], radius: 1.5}
      - {center: [11.917, 29.688], radius: 1.5}
      - {center: [11.708, 28.371], radius: 1.5}
      - {center: [11.5, 27.054], radius: 1.5}
      - {center: [11.292, 25.737], radius: 1.5}
      - {center: [11.083, 24.42], radius: 1.5}
      - {center: [26.162, 30.133], radius: 1.5}
      - {center: [24.779, 30.352], radius: 1.5}
      - {center: [23.396, 30.571], radius: 1.5}
      - {center: [22.013, 30.79], radius: 1.5}
      - {center: [20.63, 31.009], radius: 1.5}
      - {center: [19.248, 31.228], radius: 1.5}
      - {center: [17.865, 31.446], radius: 1.5}
      - {center: [16.482, 31.665], radius: 1.5}
      - {center: [15.099, 31.884], radius: 1.5}
      - {center: [13.716, 32.103], radius: 1.5}
      - {center: [12.334, 32.322], radius: 1.5}
    oracle: {waypoints: [[17.357, 10.448], [29.125, 19.5], [30.0, 22.125], [31.125, 30.75], [30.375, 32.875], [22.525, 43.103]], planned_length: 41.4584, driven_length: 40.4205, optimal_time: 13.4735, step_limit: 81, oracle_steps: 45, min_clearance: 2.9939, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2352, average_visibility: 6.696, dispersion: 1.4251, characteristic_dimension: 10.2661, tortuosity: 1.254, score: 0.2896}
  - name: cup-medium-039
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [26.713, 10.309], heading: 1.356}
    target: {center: [20.22, 42.095], radius: 2.0}
    obstacles:
      - {center: [28.31, 30.422], radius: 1.5}
      - {center: [28.577, 29.115], radius: 1.5}
      - {center: [28.844, 27.809], radius: 1.5}
      - {center: [29.111, 26.503], radius: 1.5}
      - {center: [29.378, 25.196], radius: 1.5}
      - {center: [29.645, 23.89], radius: 1.5}
      - {center: [14.594, 27.62], radius: 1.5}
      - {center: [14.861, 26.313], radius: 1.5}
      - {center: [15.127, 25.007], radius: 1.5}
      - {center: [15.394, 23.701], radius: 1.5}
      - {center: [15.661, 22.394], radius: 1.5}
      - {center: [15.928, 21.088], radius: 1.5}
      - {center: [28.044, 31.728], radius: 1.5}
      - {center: [26.672, 31.448], radius: 1.5}
      - {center: [25.3, 31.168], radius: 1.5}
      - {center: [23.929, 30.887], radius: 1.5}
      - {center: [22.557, 30.607], radius: 1.5}
      - {center: [21.185, 30.327], radius: 1.5}
      - {center: [19.814, 30.047], radius: 1.5}
      - {center: [18.442, 29.767], radius: 1.5}
      - {center: [17.07, 29.486], radius: 1.5}
      - {center: [15.698, 29.206], radius: 1.5}
      - {center: [14.327, 28.926], radius: 1.5}
    oracle: {waypoints: [[26.713, 10.309], [34.375, 22.25], [34.625, 24.375], [32.625, 33.75], [31.5, 35.375], [20.375, 42.125], [20.22, 42.095]], planned_length: 41.0603, driven_length: 39.6278, optimal_time: 13.2093, step_limit: 80, oracle_steps: 43, min_clearance: 3.1034, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3672, average_visibility: 6.6917, dispersion: 1.4458, characteristic_dimension: 10.4127, tortuosity: 1.2656, score: 0.2843}
  - name: cup-medium-040
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [35.534, 12.3], heading: 2.429}
    target: {center: [15.768, 38.003], radius: 2.0}
    obstacles:
      - {center: [31.376, 30.991], radius: 1.5}
      - {center: [32.188, 29.934], radius: 1.5}
      - {center: [33.001, 28.877], radius: 1.5}
      - {center: [33.814, 27.82], radius: 1.5}
      - {center: [34.627, 26.763], radius: 1.5}
      - {center: [35.44, 25.706], radius: 1.5}
      - {center: [20.278, 22.456], radius: 1.5}
      - {center: [21.091, 21.399], radius: 1.5}
      - {center: [21.903, 20.342], radius: 1.5}
      - {center: [22.716, 19.286], radius: 1.5}
      - {center: [23.529, 18.229], radius: 1.5}
      - {center: [24.342, 17.172], radius: 1.5}
      - {center: [30.563, 32.048], radius: 1.5}
      - {center: [29.453, 31.194], radius: 1.5}
      - {center: [28.343, 30.341], radius: 1.5}
      - {center: [27.234, 29.487], radius: 1.5}
      - {center: [26.124, 28.634], radius: 1.5}
      - {center: [25.014, 27.781], radius: 1.5}
      - {center: [23.904, 26.927], radius: 1.5}
      - {center: [22.794, 26.074], radius: 1.5}
      - {center: [21.685, 25.22], radius: 1.5}
      - {center: [20.575, 24.367], radius: 1.5}
      - {center: [19.465, 23.513], radius: 1.5}
    oracle: {waypoints: [[35.534, 12.3], [22.875, 12.375], [20.625, 13.75], [14.875, 21.5], [14.5, 24.125], [15.768, 38.003]], planned_length: 41.5337, driven_length: 40.2328, optimal_time: 13.4109, step_limit: 81, oracle_steps: 44, min_clearance: 3.0745, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3057, average_visibility: 6.6965, dispersion: 1.4048, characteristic_dimension: 10.3057, tortuosity: 1.2809, score: 0.2892}
  - name: cup-medium-041
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [37.055, 13.652], heading: 2.047}
    target: {center: [13.985, 35.286], radius: 2.0}
    obstacles:
      - {center: [28.006, 31.384], radius: 1.5}
      - {center: [28.979, 30.472], radius: 1.5}
      - {center: [29.951, 29.559], radius: 1.5}
      - {center: [30.924, 28.647], radius: 1.5}
      - {center: [31.896, 27.735], radius: 1.5}
      - {center: [32.869, 26.823], radius: 1.5}
      - {center: [18.429, 21.171], radius: 1.5}
      - {center: [19.402, 20.259], radius: 1.5}
      - {center: [20.375, 19.347], radius: 1.5}
      - {center: [21.347, 18.435], radius: 1.5}
      - {center: [22.32, 17.523], radius: 1.5}
      - {center: [23.292, 16.611], radius: 1.5}
      - {center: [27.033, 32.296], radius: 1.5}
      - {center: [26.076, 31.274], radius: 1.5}
      - {center: [25.118, 30.253], radius: 1.5}
      - {center: [24.16, 29.232], radius: 1.5}
      - {center: [23.203, 28.211], radius: 1.5}
      - {center: [22.245, 27.189], radius: 1.5}
      - {center: [21.287, 26.168], radius: 1.5}
      - {center: [20.33, 25.147], radius: 1.5}
      - {center: [19.372, 24.126], radius: 1.5}
      - {center: [18.415, 23.105], radius: 1.5}
      - {center: [17.457, 22.083], radius: 1.5}
    oracle: {waypoints: [[37.055, 13.652], [37.625, 28.375], [36.125, 30.625], [29.75, 36.5], [27.75, 37.25], [13.985, 35.286]], planned_length: 42.1479, driven_length: 41.4085, optimal_time: 13.8028, step_limit: 83, oracle_steps: 45, min_clearance: 3.0137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1925, average_visibility: 6.6835, dispersion: 1.4353, characteristic_dimension: 10.1978, tortuosity: 1.3327, score: 0.3024}
  - name: cup-medium-042
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [40.757, 20.559], heading: 2.955}
    target: {center: [11.825, 29.525], radius: 2.0}
    obstacles:
      - {center: [26.391, 33.126], radius: 1.5}
      - {center: [27.665, 32.731], radius: 1.5}
      - {center: [28.938, 32.337], radius: 1.5}
      - {center: [30.212, 31.942], radius: 1.5}
      - {center: [31.485, 31.548], radius: 1.5}
      - {center: [32.759, 31.153], radius: 1.5}
      - {center: [22.247, 19.753], radius: 1.5}
      - {center: [23.521, 19.359], radius: 1.5}
      - {center: [24.794, 18.964], radius: 1.5}
      - {center: [26.068, 18.569], radius: 1.5}
      - {center: [27.342, 18.175], radius: 1.5}
      - {center: [28.615, 17.78], radius: 1.5}
      - {center: [25.117, 33.521], radius: 1.5}
      - {center: [24.703, 32.183], radius: 1.5}
      - {center: [24.289, 30.846], radius: 1.5}
      - {center: [23.874, 29.509], radius: 1.5}
      - {center: [23.46, 28.172], radius: 1.5}
      - {center: [23.045, 26.834], radius: 1.5}
      - {center: [22.631, 25.497], radius: 1.5}
      - {center: [22.217, 24.16], radius: 1.5}
      - {center: [21.802, 22.823], radius: 1.5}
      - {center: [21.388, 21.485], radius: 1.5}
      - {center: [20.974, 20.148], radius: 1.5}
    oracle: {waypoints: [[40.757, 20.559], [30.5, 13.125], [27.625, 12.875], [18.375, 15.875], [14.125, 21.125], [11.825, 29.525]], planned_length: 40.7417, driven_length: 39.3875, optimal_time: 13.1292, step_limit: 79, oracle_steps: 44, min_clearance: 3.0604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2087, average_visibility: 6.6877, dispersion: 1.4756, characteristic_dimension: 10.2311, tortuosity: 1.3451, score: 0.3035}
  - name: cup-medium-043
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [28.417, 12.069], heading: 2.195}
    target: {center: [23.218, 42.384], radius: 2.0}
    obstacles:
      - {center: [33.14, 30.55], radius: 1.5}
      - {center: [33.365, 29.236], radius: 1.5}
      - {center: [33.591, 27.922], radius: 1.5}
      - {center: [33.816, 26.608], radius: 1.5}
      - {center: [34.041, 25.294], radius: 1.5}
      - {center: [34.267, 23.979], radius: 1.5}
      - {center: [19.342, 28.184], radius: 1.5}
      - {center: [19.567, 26.87], radius: 1.5}
      - {center: [19.792, 25.556], radius: 1.5}
      - {center: [20.018, 24.242], radius: 1.5}
      - {center: [20.243, 22.928], radius: 1.5}
      - {center: [20.468, 21.613], radius: 1.5}
      - {center: [32.915, 31.864], radius: 1.5}
      - {center: [31.535, 31.628], radius: 1.5}
      - {center: [30.155, 31.391], radius: 1.5}
      - {center: [28.775, 31.155], radius: 1.5}
      - {center: [27.395, 30.918], radius: 1.5}
      - {center: [26.015, 30.681], radius: 1.5}
      - {center: [24.636, 30.445], radius: 1.5}
      - {center: [23.256, 30.208], radius: 1.5}
      - {center: [21.876, 29.972], radius: 1.5}
      - {center: [20.496, 29.735], radius: 1.5}
      - {center: [19.116, 29.498], radius: 1.5}
    oracle: {waypoints: [[28.417, 12.069], [17.0, 18.0], [15.875, 19.625], [14.125, 29.875], [14.75, 32.0], [23.218, 42.384]], planned_length: 40.8544, driven_length: 40.0236, optimal_time: 13.3412, step_limit: 81, oracle_steps: 44, min_clearance: 3.0956, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3049, average_visibility: 6.6723, dispersion: 1.4788, characteristic_dimension: 10.3179, tortuosity: 1.3283, score: 0.2971}
  - name: cup-medium-044
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [29.979, 11.644], heading: 2.002}
    target: {center: [16.125, 39.103], radius: 2.0}
    obstacles:
      - {center: [28.871, 30.978], radius: 1.5}
      - {center: [29.472, 29.787], radius: 1.5}
      - {center: [30.072, 28.597], radius: 1.5}
      - {center: [30.673, 27.406], radius: 1.5}
      - {center: [31.273, 26.216], radius: 1.5}
      - {center: [31.874, 25.026], radius: 1.5}
      - {center: [16.372, 24.671], radius: 1.5}
      - {center: [16.972, 23.481], radius: 1.5}
      - {center: [17.573, 22.29], radius: 1.5}
      - {center: [18.174, 21.1], radius: 1.5}
      - {center: [18.774, 19.91], radius: 1.5}
      - {center: [19.375, 18.719], radius: 1.5}
      - {center: [28.27, 32.168], radius: 1.5}
      - {center: [27.02, 31.537], radius: 1.5}
      - {center: [25.771, 30.907], radius: 1.5}
      - {center: [24.521, 30.276], radius: 1.5}
      - {center: [23.271, 29.645], radius: 1.5}
      - {center: [22.021, 29.015], radius: 1.5}
      - {center: [20.771, 28.384], radius: 1.5}
      - {center: [19.521, 27.754], radius: 1.5}
      - {center: [18.271, 27.123], radius: 1.5}
      - {center: [17.021, 26.492], radius: 1.5}
      - {center: [15.771, 25.862], radius: 1.5}
    oracle: {waypoints: [[29.979, 11.644], [17.375, 14.125], [15.5, 15.5], [10.875, 24.75], [11.125, 27.75], [16.125, 39.103]], planned_length: 40.9285, driven_length: 40.0159, optimal_time: 13.3386, step_limit: 81, oracle_steps: 45, min_clearance: 3.0778, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2873, average_visibility: 6.6765, dispersion: 1.503, characteristic_dimension: 10.299, tortuosity: 1.3307, score: 0.2988}
  - name: cup-medium-045
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [41.206, 24.049], heading: 2.512}
    target: {center: [7.984, 28.054], radius: 2.0}
    obstacles:
      - {center: [23.542, 34.505], radius: 1.5}
      - {center: [24.866, 34.346], radius: 1.5}
      - {center: [26.19, 34.186], radius: 1.5}
      - {center: [27.513, 34.027], radius: 1.5}
      - {center: [28.837, 33.867], radius: 1.5}
      - {center: [30.161, 33.708], radius: 1.5}
      - {center: [21.866, 20.606], radius: 1.5}
      - {center: [23.19, 20.447], radius: 1.5}
      - {center: [24.514, 20.287], radius: 1.5}
      - {center: [25.838, 20.127], radius: 1.5}
      - {center: [27.161, 19.968], radius: 1.5}
      - {center: [28.485, 19.808], radius: 1.5}
      - {center: [22.218, 34.665], radius: 1.5}
      - {center: [22.051, 33.275], radius: 1.5}
      - {center: [21.883, 31.885], radius: 1.5}
      - {center: [21.716, 30.495], radius: 1.5}
      - {center: [21.548, 29.105], radius: 1.5}
      - {center: [21.38, 27.715], radius: 1.5}
      - {center: [21.213, 26.325], radius: 1.5}
      - {center: [21.045, 24.935], radius: 1.5}
      - {center: [20.878, 23.546], radius: 1.5}
      - {center: [20.71, 22.156], radius: 1.5}
      - {center: [20.543, 20.766], radius: 1.5}
    oracle: {waypoints: [[41.206, 24.049], [30.25, 15.125], [27.625, 14.875], [19.0, 16.0], [16.75, 17.5], [7.984, 28.054]], planned_length: 41.8893, driven_length: 40.849, optimal_time: 13.6163, step_limit: 82, oracle_steps: 46, min_clearance: 3.082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2462, average_visibility: 6.7015, dispersion: 1.3964, characteristic_dimension: 10.2625, tortuosity: 1.2518, score: 0.2881}
  - name: cup-medium-046
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [36.791, 34.914], heading: -2.189}
    target: {center: [13.616, 13.534], radius: 2.0}
    obstacles:
      - {center: [19.006, 28.359], radius: 1.5}
      - {center: [19.986, 29.263], radius: 1.5}
      - {center: [20.966, 30.167], radius: 1.5}
      - {center: [21.946, 31.071], radius: 1.5}
      - {center: [22.926, 31.975], radius: 1.5}
      - {center: [23.906, 32.879], radius: 1.5}
      - {center: [28.499, 18.069], radius: 1.5}
      - {center: [29.479, 18.973], radius: 1.5}
      - {center: [30.459, 19.877], radius: 1.5}
      - {center: [31.439, 20.781], radius: 1.5}
      - {center: [32.419, 21.685], radius: 1.5}
      - {center: [33.399, 22.589], radius: 1.5}
      - {center: [18.026, 27.455], radius: 1.5}
      - {center: [18.975, 26.426], radius: 1.5}
      - {center: [19.924, 25.397], radius: 1.5}
      - {center: [20.874, 24.368], radius: 1.5}
      - {center: [21.823, 23.339], radius: 1.5}
      - {center: [22.772, 22.31], radius: 1.5}
      - {center: [23.721, 21.281], radius: 1.5}
      - {center: [24.671, 20.252], radius: 1.5}
      - {center: [25.62, 19.223], radius: 1.5}
      - {center: [26.569, 18.194], radius: 1.5}
      - {center: [27.519, 17.165], radius: 1.5}
    oracle: {waypoints: [[36.791, 34.914], [38.375, 22.0], [37.625, 19.875], [30.125, 12.875], [27.875, 12.125], [13.616, 13.534]], planned_length: 42.2235, driven_length: 41.4464, optimal_time: 13.8155, step_limit: 83, oracle_steps: 46, min_clearance: 3.1268, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3676, average_visibility: 6.6902, dispersion: 1.4353, characteristic_dimension: 10.3732, tortuosity: 1.3391, score: 0.2934}
  - name: cup-medium-047
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [23.1, 9.599], heading: 1.993}
    target: {center: [23.736, 40.415], radius: 2.0}
    obstacles:
      - {center: [30.783, 26.723], radius: 1.5}
      - {center: [30.755, 25.39], radius: 1.5}
      - {center: [30.728, 24.057], radius: 1.5}
      - {center: [30.7, 22.724], radius: 1.5}
      - {center: [30.673, 21.391], radius: 1.5}
      - {center: [30.645, 20.058], radius: 1.5}
      - {center: [16.786, 27.012], radius: 1.5}
      - {center: [16.758, 25.679], radius: 1.5}
      - {center: [16.731, 24.346], radius: 1.5}
      - {center: [16.703, 23.013], radius: 1.5}
      - {center: [16.676, 21.68], radius: 1.5}
      - {center: [16.648, 20.347], radius: 1.5}
      - {center: [30.81, 28.056], radius: 1.5}
      - {center: [29.41, 28.085], radius: 1.5}
      - {center: [28.011, 28.114], radius: 1.5}
      - {center: [26.611, 28.143], radius: 1.5}
      - {center: [25.211, 28.172], radius: 1.5}
      - {center: [23.812, 28.201], radius: 1.5}
      - {center: [22.412, 28.23], radius: 1.5}
      - {center: [21.012, 28.259], radius: 1.5}
      - {center: [19.613, 28.288], radius: 1.5}
      - {center: [18.213, 28.316], radius: 1.5}
      - {center: [16.813, 28.345], radius: 1.5}
    oracle: {waypoints: [[23.1, 9.599], [12.625, 17.375], [11.75, 19.25], [11.875, 29.25], [12.625, 31.125], [23.736, 40.415]], planned_length: 41.6181, driven_length: 40.819, optimal_time: 13.6063, step_limit: 82, oracle_steps: 45, min_clearance: 3.1422, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2859, average_visibility: 6.6788, dispersion: 1.5, characteristic_dimension: 10.3242, tortuosity: 1.3502, score: 0.3004}
  - name: cup-medium-048
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [41.527, 16.019], heading: 2.593}
    target: {center: [9.039, 24.257], radius: 2.0}
    obstacles:
      - {center: [25.306, 27.995], radius: 1.5}
      - {center: [26.599, 27.667], radius: 1.5}
      - {center: [27.891, 27.34], radius: 1.5}
      - {center: [29.183, 27.012], radius: 1.5}
      - {center: [30.476, 26.684], radius: 1.5}
      - {center: [31.768, 26.356], radius: 1.5}
      - {center: [21.865, 14.425], radius: 1.5}
      - {center: [23.157, 14.097], radius: 1.5}
      - {center: [24.45, 13.769], radius: 1.5}
      - {center: [25.742, 13.441], radius: 1.5}
      - {center: [27.035, 13.114], radius: 1.5}
      - {center: [28.327, 12.786], radius: 1.5}
      - {center: [24.014, 28.323], radius: 1.5}
      - {center: [23.67, 26.966], radius: 1.5}
      - {center: [23.326, 25.609], radius: 1.5}
      - {center: [22.981, 24.252], radius: 1.5}
      - {center: [22.637, 22.895], radius: 1.5}
      - {center: [22.293, 21.538], radius: 1.5}
      - {center: [21.949, 20.18], radius: 1.5}
      - {center: [21.605, 18.823], radius: 1.5}
      - {center: [21.261, 17.466], radius: 1.5}
      - {center: [20.917, 16.109], radius: 1.5}
      - {center: [20.573, 14.752], radius: 1.5}
    oracle: {waypoints: [[41.527, 16.019], [29.875, 8.0], [27.375, 7.875], [18.125, 10.375], [15.875, 13.0], [9.039, 24.257]], planned_length: 42.8571, driven_length: 41.727, optimal_time: 13.909, step_limit: 84, oracle_steps: 47, min_clearance: 3.0542, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2075, average_visibility: 6.7001, dispersion: 1.3988, characteristic_dimension: 10.2177, tortuosity: 1.2787, score: 0.2938}
  - name: cup-medium-049
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [33.403, 12.299], heading: 2.586}
    target: {center: [14.118, 37.919], radius: 2.0}
    obstacles:
      - {center: [27.776, 29.366], radius: 1.5}
      - {center: [28.578, 28.3], radius: 1.5}
      - {center: [29.379, 27.235], radius: 1.5}
      - {center: [30.181, 26.17], radius: 1.5}
      - {center: [30.983, 25.105], radius: 1.5}
      - {center: [31.785, 24.039], radius: 1.5}
      - {center: [16.59, 20.946], radius: 1.5}
      - {center: [17.392, 19.881], radius: 1.5}
      - {center: [18.194, 18.815], radius: 1.5}
      - {center: [18.996, 17.75], radius: 1.5}
      - {center: [19.798, 16.685], radius: 1.5}
      - {center: [20.6, 15.62], radius: 1.5}
      - {center: [26.974, 30.431], radius: 1.5}
      - {center: [25.855, 29.589], radius: 1.5}
      - {center: [24.737, 28.747], radius: 1.5}
      - {center: [23.618, 27.905], radius: 1.5}
      - {center: [22.5, 27.063], radius: 1.5}
      - {center: [21.381, 26.221], radius: 1.5}
      - {center: [20.263, 25.379], radius: 1.5}
      - {center: [19.144, 24.537], radius: 1.5}
      - {center: [18.026, 23.695], radius: 1.5}
      - {center: [16.907, 22.853], radius: 1.5}
      - {center: [15.789, 22.011], radius: 1.5}
    oracle: {waypoints: [[33.403, 12.299], [36.875, 23.875], [36.5, 25.75], [30.25, 34.25], [20.375, 37.875], [14.118, 37.919]], planned_length: 41.3246, driven_length: 40.3355, optimal_time: 13.4452, step_limit: 81, oracle_steps: 46, min_clearance: 3.1008, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2147, average_visibility: 6.6923, dispersion: 1.4132, characteristic_dimension: 10.2171, tortuosity: 1.2887, score: 0.2954}
