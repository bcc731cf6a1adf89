layouts:
  - name: cup-medium-000
    dim: 2
    family: cup
    tier: medium
    step_limit: 86
    start: {position: [14.642, 37.856], heading: -0.817}
    target: {center: [36.253, 12.068], radius: 2.0}
    obstacles:
      - {center: [19.475, 16.221], radius: 1.5}
      - {center: [18.833, 16.987], radius: 1.5}
      - {center: [34.038, 28.424], radius: 1.5}
      - {center: [33.395, 29.191], radius: 1.5}
      - {center: [20.118, 15.454], radius: 1.5}
      - {center: [21.238, 16.393], radius: 1.5}
      - {center: [22.358, 17.332], radius: 1.5}
      - {center: [23.478, 18.27], radius: 1.5}
      - {center: [24.598, 19.209], radius: 1.5}
      - {center: [25.719, 20.148], radius: 1.5}
      - {center: [26.839, 21.087], radius: 1.5}
      - {center: [27.959, 22.025], radius: 1.5}
      - {center: [29.079, 22.964], radius: 1.5}
      - {center: [30.199, 23.903], radius: 1.5}
      - {center: [31.319, 24.842], radius: 1.5}
      - {center: [32.44, 25.78], radius: 1.5}
      - {center: [33.56, 26.719], radius: 1.5}
      - {center: [34.68, 27.658], radius: 1.5}
    oracle: {waypoints: [[14.642, 37.856], [35.375, 32.875], [37.625, 30.625], [38.625, 28.875], [38.875, 27.125], [36.253, 12.068]], planned_length: 43.5718, driven_length: 42.7026, optimal_time: 14.2342, step_limit: 86, oracle_steps: 44, min_clearance: 2.6994, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.7588, dispersion: 1.0795, characteristic_dimension: 9.5098, tortuosity: 1.295, score: 0.3245}
  - name: cup-medium-001
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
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
    oracle: {waypoints: [[40.988, 30.443], [27.875, 35.875], [25.875, 35.625], [17.625, 32.375], [9.625, 23.875], [9.525, 18.315]], planned_length: 42.3097, driven_length: 41.3029, optimal_time: 13.7676, step_limit: 83, oracle_steps: 45, min_clearance: 2.2148, buffer: 1.0}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.6114, dispersion: 1.2865, characteristic_dimension: 9.5169, tortuosity: 1.2548, score: 0.3285}
  - name: cup-medium-002
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[25.078, 43.694], [15.875, 33.625], [15.375, 31.875], [15.625, 22.375], [16.625, 20.625], [25.943, 11.7]], planned_length: 39.8827, driven_length: 38.93, optimal_time: 12.9767, step_limit: 78, oracle_steps: 41, min_clearance: 2.1633, buffer: 1.0}
    metrics: {closest_obstacle: 2.5358, average_visibility: 6.554, dispersion: 1.4783, characteristic_dimension: 9.5521, tortuosity: 1.2461, score: 0.3324}
  - name: cup-medium-003
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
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
    oracle: {waypoints: [[17.605, 39.061], [13.625, 25.625], [14.375, 23.375], [19.125, 15.875], [28.125, 10.875], [34.61, 10.814]], planned_length: 42.0433, driven_length: 41.3399, optimal_time: 13.78, step_limit: 83, oracle_steps: 43, min_clearance: 2.1709, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.5868, dispersion: 1.3176, characteristic_dimension: 9.5228, tortuosity: 1.2752, score: 0.3327}
  - name: cup-medium-004
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[10.026, 28.866], [12.375, 16.625], [13.875, 14.875], [22.625, 10.875], [24.375, 10.875], [38.845, 14.911]], planned_length: 41.1625, driven_length: 40.9551, optimal_time: 13.6517, step_limit: 82, oracle_steps: 43, min_clearance: 2.1272, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5648, dispersion: 1.4337, characteristic_dimension: 9.5023, tortuosity: 1.2855, score: 0.338}
  - name: cup-medium-005
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [8.394, 31.45], heading: 0.114}
    target: {center: [38.779, 22.342], radius: 2.0}
    obstacles:
      - {center: [23.85, 21.872], radius: 1.5}
      - {center: [22.467, 22.286], radius: 1.5}
      - {center: [21.083, 22.701], radius: 1.5}
      - {center: [19.699, 23.116], radius: 1.5}
      - {center: [18.316, 23.531], radius: 1.5}
      - {center: [16.932, 23.945], radius: 1.5}
      - {center: [15.548, 24.36], radius: 1.5}
      - {center: [14.165, 24.775], radius: 1.5}
      - {center: [12.781, 25.19], radius: 1.5}
      - {center: [26.721, 31.451], radius: 1.5}
      - {center: [25.338, 31.865], radius: 1.5}
      - {center: [23.954, 32.28], radius: 1.5}
      - {center: [22.571, 32.695], radius: 1.5}
      - {center: [21.187, 33.11], radius: 1.5}
      - {center: [19.803, 33.524], radius: 1.5}
      - {center: [18.42, 33.939], radius: 1.5}
      - {center: [17.036, 34.354], radius: 1.5}
      - {center: [15.652, 34.769], radius: 1.5}
      - {center: [25.234, 21.457], radius: 1.5}
      - {center: [25.644, 22.825], radius: 1.5}
      - {center: [26.054, 24.194], radius: 1.5}
      - {center: [26.464, 25.562], radius: 1.5}
      - {center: [26.874, 26.931], radius: 1.5}
      - {center: [27.285, 28.299], radius: 1.5}
      - {center: [27.695, 29.667], radius: 1.5}
      - {center: [28.105, 31.036], radius: 1.5}
    oracle: {waypoints: [[8.394, 31.45], [8.625, 24.375], [9.625, 22.625], [10.625, 21.625], [24.875, 17.375], [26.875, 17.625], [38.779, 22.342]], planned_length: 40.1989, driven_length: 40.0083, optimal_time: 13.3361, step_limit: 81, oracle_steps: 44, min_clearance: 2.1589, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.3766, dispersion: 1.7531, characteristic_dimension: 9.526, tortuosity: 1.2673, score: 0.3486}
  - name: cup-medium-006
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[38.066, 15.736], [24.375, 11.125], [22.375, 11.625], [14.375, 16.125], [11.375, 20.875], [11.363, 30.361]], planned_length: 40.791, driven_length: 40.2263, optimal_time: 13.4088, step_limit: 81, oracle_steps: 42, min_clearance: 2.1767, buffer: 1.0}
    metrics: {closest_obstacle: 2.5257, average_visibility: 6.5693, dispersion: 1.4545, characteristic_dimension: 9.5358, tortuosity: 1.3398, score: 0.3433}
  - name: cup-medium-007
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [8.273, 25.563], heading: -0.182}
    target: {center: [39.269, 32.601], radius: 2.0}
    obstacles:
      - {center: [25.434, 24.608], radius: 1.5}
      - {center: [24.025, 24.288], radius: 1.5}
      - {center: [22.617, 23.968], radius: 1.5}
      - {center: [21.208, 23.649], radius: 1.5}
      - {center: [19.799, 23.329], radius: 1.5}
      - {center: [18.391, 23.009], radius: 1.5}
      - {center: [16.982, 22.689], radius: 1.5}
      - {center: [15.574, 22.369], radius: 1.5}
      - {center: [14.165, 22.049], radius: 1.5}
      - {center: [23.219, 34.36], radius: 1.5}
      - {center: [21.811, 34.04], radius: 1.5}
      - {center: [20.402, 33.72], radius: 1.5}
      - {center: [18.993, 33.4], radius: 1.5}
      - {center: [17.585, 33.08], radius: 1.5}
      - {center: [16.176, 32.761], radius: 1.5}
      - {center: [14.768, 32.441], radius: 1.5}
      - {center: [13.359, 32.121], radius: 1.5}
      - {center: [11.951, 31.801], radius: 1.5}
      - {center: [26.842, 24.928], radius: 1.5}
      - {center: [26.526, 26.321], radius: 1.5}
      - {center: [26.21, 27.714], radius: 1.5}
      - {center: [25.893, 29.107], radius: 1.5}
      - {center: [25.577, 30.5], radius: 1.5}
      - {center: [25.261, 31.894], radius: 1.5}
      - {center: [24.944, 33.287], radius: 1.5}
      - {center: [24.628, 34.68], radius: 1.5}
    oracle: {waypoints: [[8.273, 25.563], [10.625, 19.875], [12.125, 18.375], [14.625, 17.875], [28.625, 21.125], [32.125, 24.375], [39.269, 32.601]], planned_length: 40.8696, driven_length: 40.4526, optimal_time: 13.4842, step_limit: 81, oracle_steps: 43, min_clearance: 2.311, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.3968, dispersion: 1.7576, characteristic_dimension: 9.5046, tortuosity: 1.2858, score: 0.351}
  - name: cup-medium-008
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [8.699, 20.733], heading: 0.625}
    target: {center: [39.14, 24.423], radius: 2.0}
    obstacles:
      - {center: [26.959, 14.76], radius: 1.5}
      - {center: [25.966, 14.64], radius: 1.5}
      - {center: [24.673, 33.622], radius: 1.5}
      - {center: [23.68, 33.501], radius: 1.5}
      - {center: [27.952, 14.88], radius: 1.5}
      - {center: [27.776, 16.331], radius: 1.5}
      - {center: [27.6, 17.782], radius: 1.5}
      - {center: [27.424, 19.233], radius: 1.5}
      - {center: [27.249, 20.684], radius: 1.5}
      - {center: [27.073, 22.135], radius: 1.5}
      - {center: [26.897, 23.586], radius: 1.5}
      - {center: [26.721, 25.037], radius: 1.5}
      - {center: [26.545, 26.488], radius: 1.5}
      - {center: [26.369, 27.938], radius: 1.5}
      - {center: [26.193, 29.389], radius: 1.5}
      - {center: [26.018, 30.84], radius: 1.5}
      - {center: [25.842, 32.291], radius: 1.5}
      - {center: [25.666, 33.742], radius: 1.5}
    oracle: {waypoints: [[8.699, 20.733], [24.625, 10.625], [27.875, 10.625], [30.125, 11.375], [39.125, 20.625], [39.14, 24.423]], planned_length: 41.1886, driven_length: 40.7751, optimal_time: 13.5917, step_limit: 82, oracle_steps: 44, min_clearance: 2.6019, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.7589, dispersion: 1.0964, characteristic_dimension: 9.502, tortuosity: 1.3432, score: 0.3308}
  - name: cup-medium-009
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [29.379, 8.679], heading: 2.179}
    target: {center: [25.499, 40.098], radius: 2.0}
    obstacles:
      - {center: [30.902, 26.568], radius: 1.5}
      - {center: [31.079, 25.134], radius: 1.5}
      - {center: [31.256, 23.701], radius: 1.5}
      - {center: [31.433, 22.267], radius: 1.5}
      - {center: [31.61, 20.834], radius: 1.5}
      - {center: [31.787, 19.4], radius: 1.5}
      - {center: [31.964, 17.967], radius: 1.5}
      - {center: [32.141, 16.533], radius: 1.5}
      - {center: [32.318, 15.1], radius: 1.5}
      - {center: [20.977, 25.342], radius: 1.5}
      - {center: [21.154, 23.909], radius: 1.5}
      - {center: [21.331, 22.475], radius: 1.5}
      - {center: [21.508, 21.042], radius: 1.5}
      - {center: [21.685, 19.608], radius: 1.5}
      - {center: [21.862, 18.174], radius: 1.5}
      - {center: [22.039, 16.741], radius: 1.5}
      - {center: [22.216, 15.307], radius: 1.5}
      - {center: [22.393, 13.874], radius: 1.5}
      - {center: [30.725, 28.002], radius: 1.5}
      - {center: [29.307, 27.826], radius: 1.5}
      - {center: [27.889, 27.651], radius: 1.5}
      - {center: [26.471, 27.476], radius: 1.5}
      - {center: [25.053, 27.301], radius: 1.5}
      - {center: [23.636, 27.126], radius: 1.5}
      - {center: [22.218, 26.951], radius: 1.5}
      - {center: [20.8, 26.776], radius: 1.5}
    oracle: {waypoints: [[29.379, 8.679], [34.875, 11.875], [36.125, 13.375], [36.375, 15.125], [34.625, 29.625], [25.499, 40.098]], planned_length: 38.5745, driven_length: 37.9047, optimal_time: 12.6349, step_limit: 76, oracle_steps: 42, min_clearance: 2.1965, buffer: 1.0}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.357, dispersion: 1.7308, characteristic_dimension: 9.5138, tortuosity: 1.2185, score: 0.3424}
  - name: cup-medium-010
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[10.194, 25.606], [16.625, 14.875], [17.875, 13.625], [22.375, 12.375], [27.875, 11.375], [29.375, 11.625], [42.074, 18.535]], planned_length: 40.5168, driven_length: 39.3965, optimal_time: 13.1322, step_limit: 79, oracle_steps: 41, min_clearance: 2.2563, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.5578, dispersion: 1.4146, characteristic_dimension: 9.5067, tortuosity: 1.2408, score: 0.3319}
  - name: cup-medium-011
    dim: 2
    family: cup
    tier: medium
    step_limit: 86
    start: {position: [12.719, 36.597], heading: -0.603}
    target: {center: [36.83, 14.912], radius: 2.0}
    obstacles:
      - {center: [20.594, 16.394], radius: 1.5}
      - {center: [19.85, 17.063], radius: 1.5}
      - {center: [33.299, 30.521], radius: 1.5}
      - {center: [32.556, 31.19], radius: 1.5}
      - {center: [21.337, 15.726], radius: 1.5}
      - {center: [22.315, 16.812], radius: 1.5}
      - {center: [23.292, 17.899], radius: 1.5}
      - {center: [24.269, 18.986], radius: 1.5}
      - {center: [25.247, 20.072], radius: 1.5}
      - {center: [26.224, 21.159], radius: 1.5}
      - {center: [27.201, 22.246], radius: 1.5}
      - {center: [28.179, 23.332], radius: 1.5}
      - {center: [29.156, 24.419], radius: 1.5}
      - {center: [30.133, 25.506], radius: 1.5}
      - {center: [31.111, 26.592], radius: 1.5}
      - {center: [32.088, 27.679], radius: 1.5}
      - {center: [33.066, 28.766], radius: 1.5}
      - {center: [34.043, 29.852], radius: 1.5}
    oracle: {waypoints: [[12.719, 36.597], [33.875, 35.125], [35.375, 34.125], [37.375, 32.375], [38.125, 30.375], [36.83, 14.912]], planned_length: 43.3206, driven_length: 42.7317, optimal_time: 14.2439, step_limit: 86, oracle_steps: 44, min_clearance: 2.6545, buffer: 1.0}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.7415, dispersion: 1.0971, characteristic_dimension: 9.5115, tortuosity: 1.3359, score: 0.3301}
  - name: cup-medium-012
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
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
    oracle: {waypoints: [[32.617, 37.452], [21.625, 36.625], [19.875, 35.625], [16.125, 30.125], [14.375, 26.875], [14.125, 25.375], [16.342, 11.766]], planned_length: 38.6957, driven_length: 38.2724, optimal_time: 12.7575, step_limit: 77, oracle_steps: 40, min_clearance: 2.3121, buffer: 1.0}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.5364, dispersion: 1.4872, characteristic_dimension: 9.524, tortuosity: 1.2725, score: 0.338}
  - name: cup-medium-013
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [16.284, 9.589], heading: 0.934}
    target: {center: [29.586, 40.517], radius: 2.0}
    obstacles:
      - {center: [29.173, 23.352], radius: 1.5}
      - {center: [28.602, 22.025], radius: 1.5}
      - {center: [28.031, 20.698], radius: 1.5}
      - {center: [27.461, 19.371], radius: 1.5}
      - {center: [26.89, 18.044], radius: 1.5}
      - {center: [26.319, 16.717], radius: 1.5}
      - {center: [25.749, 15.391], radius: 1.5}
      - {center: [25.178, 14.064], radius: 1.5}
      - {center: [24.607, 12.737], radius: 1.5}
      - {center: [19.986, 27.303], radius: 1.5}
      - {center: [19.416, 25.976], radius: 1.5}
      - {center: [18.845, 24.649], radius: 1.5}
      - {center: [18.274, 23.322], radius: 1.5}
      - {center: [17.704, 21.995], radius: 1.5}
      - {center: [17.133, 20.668], radius: 1.5}
      - {center: [16.562, 19.341], radius: 1.5}
      - {center: [15.992, 18.014], radius: 1.5}
      - {center: [15.421, 16.688], radius: 1.5}
      - {center: [29.744, 24.679], radius: 1.5}
      - {center: [28.431, 25.243], radius: 1.5}
      - {center: [27.119, 25.808], radius: 1.5}
      - {center: [25.806, 26.372], radius: 1.5}
      - {center: [24.494, 26.937], radius: 1.5}
      - {center: [23.182, 27.501], radius: 1.5}
      - {center: [21.869, 28.066], radius: 1.5}
      - {center: [20.557, 28.63], radius: 1.5}
    oracle: {waypoints: [[16.284, 9.589], [11.625, 14.875], [11.375, 16.625], [11.375, 17.875], [17.125, 30.875], [27.125, 40.625], [29.586, 40.517]], planned_length: 40.7086, driven_length: 40.2617, optimal_time: 13.4206, step_limit: 81, oracle_steps: 44, min_clearance: 2.2656, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.433, dispersion: 1.5854, characteristic_dimension: 9.506, tortuosity: 1.2091, score: 0.3356}
  - name: cup-medium-014
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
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
    oracle: {waypoints: [[15.147, 39.118], [29.625, 35.125], [32.875, 32.125], [36.125, 25.375], [35.875, 23.125], [32.874, 10.871]], planned_length: 41.8131, driven_length: 41.3759, optimal_time: 13.792, step_limit: 83, oracle_steps: 43, min_clearance: 2.3062, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.5904, dispersion: 1.4083, characteristic_dimension: 9.5064, tortuosity: 1.2538, score: 0.3326}
  - name: cup-medium-015
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [14.903, 13.154], heading: 1.132}
    target: {center: [32.081, 38.057], radius: 2.0}
    obstacles:
      - {center: [31.999, 21.28], radius: 1.5}
      - {center: [31.431, 20.457], radius: 1.5}
      - {center: [16.359, 32.069], radius: 1.5}
      - {center: [15.792, 31.246], radius: 1.5}
      - {center: [32.567, 22.104], radius: 1.5}
      - {center: [31.364, 22.933], radius: 1.5}
      - {center: [30.161, 23.763], radius: 1.5}
      - {center: [28.958, 24.593], radius: 1.5}
      - {center: [27.755, 25.423], radius: 1.5}
      - {center: [26.552, 26.253], radius: 1.5}
      - {center: [25.349, 27.083], radius: 1.5}
      - {center: [24.146, 27.913], radius: 1.5}
      - {center: [22.943, 28.743], radius: 1.5}
      - {center: [21.739, 29.573], radius: 1.5}
      - {center: [20.536, 30.403], radius: 1.5}
      - {center: [19.333, 31.232], radius: 1.5}
      - {center: [18.13, 32.062], radius: 1.5}
      - {center: [16.927, 32.892], radius: 1.5}
    oracle: {waypoints: [[14.903, 13.154], [11.625, 31.625], [12.375, 33.625], [14.375, 36.125], [18.625, 38.125], [32.081, 38.057]], planned_length: 42.2504, driven_length: 41.5586, optimal_time: 13.8529, step_limit: 84, oracle_steps: 43, min_clearance: 2.5048, buffer: 1.0}
    metrics: {closest_obstacle: 2.5126, average_visibility: 6.7588, dispersion: 1.1228, characteristic_dimension: 9.5154, tortuosity: 1.3966, score: 0.3365}
  - name: cup-medium-016
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [21.444, 42.329], heading: -1.406}
    target: {center: [28.955, 9.337], radius: 2.0}
    obstacles:
      - {center: [21.562, 22.839], radius: 1.5}
      - {center: [21.241, 24.248], radius: 1.5}
      - {center: [20.921, 25.656], radius: 1.5}
      - {center: [20.6, 27.064], radius: 1.5}
      - {center: [20.28, 28.473], radius: 1.5}
      - {center: [19.959, 29.881], radius: 1.5}
      - {center: [19.638, 31.29], radius: 1.5}
      - {center: [19.318, 32.698], radius: 1.5}
      - {center: [18.997, 34.106], radius: 1.5}
      - {center: [31.313, 25.059], radius: 1.5}
      - {center: [30.992, 26.467], radius: 1.5}
      - {center: [30.671, 27.876], radius: 1.5}
      - {center: [30.351, 29.284], radius: 1.5}
      - {center: [30.03, 30.693], radius: 1.5}
      - {center: [29.709, 32.101], radius: 1.5}
      - {center: [29.389, 33.509], radius: 1.5}
      - {center: [29.068, 34.918], radius: 1.5}
      - {center: [28.747, 36.326], radius: 1.5}
      - {center: [21.883, 21.431], radius: 1.5}
      - {center: [23.276, 21.748], radius: 1.5}
      - {center: [24.669, 22.065], radius: 1.5}
      - {center: [26.062, 22.382], radius: 1.5}
      - {center: [27.454, 22.699], radius: 1.5}
      - {center: [28.847, 23.016], radius: 1.5}
      - {center: [30.24, 23.333], radius: 1.5}
      - {center: [31.633, 23.651], radius: 1.5}
    oracle: {waypoints: [[21.444, 42.329], [15.375, 36.125], [14.875, 34.125], [18.125, 19.625], [20.375, 17.125], [28.955, 9.337]], planned_length: 40.551, driven_length: 40.7066, optimal_time: 13.5689, step_limit: 82, oracle_steps: 43, min_clearance: 2.1661, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.3963, dispersion: 1.6585, characteristic_dimension: 9.5044, tortuosity: 1.1985, score: 0.3371}
  - name: cup-medium-017
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [39.851, 26.752], heading: -2.98}
    target: {center: [9.805, 32.053], radius: 2.0}
    obstacles:
      - {center: [24.262, 35.785], radius: 1.5}
      - {center: [25.684, 35.534], radius: 1.5}
      - {center: [27.107, 35.283], radius: 1.5}
      - {center: [28.529, 35.032], radius: 1.5}
      - {center: [29.952, 34.781], radius: 1.5}
      - {center: [31.374, 34.53], radius: 1.5}
      - {center: [32.797, 34.279], radius: 1.5}
      - {center: [34.219, 34.028], radius: 1.5}
      - {center: [35.642, 33.778], radius: 1.5}
      - {center: [22.524, 25.937], radius: 1.5}
      - {center: [23.947, 25.686], radius: 1.5}
      - {center: [25.369, 25.435], radius: 1.5}
      - {center: [26.792, 25.184], radius: 1.5}
      - {center: [28.214, 24.933], radius: 1.5}
      - {center: [29.637, 24.683], radius: 1.5}
      - {center: [31.059, 24.432], radius: 1.5}
      - {center: [32.482, 24.181], radius: 1.5}
      - {center: [33.904, 23.93], radius: 1.5}
      - {center: [22.839, 36.036], radius: 1.5}
      - {center: [22.591, 34.629], radius: 1.5}
      - {center: [22.343, 33.223], radius: 1.5}
      - {center: [22.095, 31.816], radius: 1.5}
      - {center: [21.847, 30.409], radius: 1.5}
      - {center: [21.598, 29.002], radius: 1.5}
      - {center: [21.35, 27.595], radius: 1.5}
      - {center: [21.102, 26.188], radius: 1.5}
    oracle: {waypoints: [[39.851, 26.752], [37.125, 21.375], [35.625, 20.125], [33.875, 19.875], [19.375, 22.375], [17.375, 24.125], [9.805, 32.053]], planned_length: 38.082, driven_length: 37.5521, optimal_time: 12.5174, step_limit: 76, oracle_steps: 40, min_clearance: 2.1757, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.3355, dispersion: 1.7403, characteristic_dimension: 9.513, tortuosity: 1.2482, score: 0.3474}
  - name: cup-medium-018
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [38.275, 16.881], heading: 2.374}
    target: {center: [10.627, 32.962], radius: 2.0}
    obstacles:
      - {center: [27.79, 32.83], radius: 1.5}
      - {center: [28.654, 32.327], radius: 1.5}
      - {center: [18.237, 16.406], radius: 1.5}
      - {center: [19.101, 15.903], radius: 1.5}
      - {center: [26.925, 33.332], radius: 1.5}
      - {center: [26.191, 32.069], radius: 1.5}
      - {center: [25.456, 30.806], radius: 1.5}
      - {center: [24.721, 29.542], radius: 1.5}
      - {center: [23.986, 28.279], radius: 1.5}
      - {center: [23.251, 27.015], radius: 1.5}
      - {center: [22.516, 25.752], radius: 1.5}
      - {center: [21.782, 24.489], radius: 1.5}
      - {center: [21.047, 23.225], radius: 1.5}
      - {center: [20.312, 21.962], radius: 1.5}
      - {center: [19.577, 20.699], radius: 1.5}
      - {center: [18.842, 19.435], radius: 1.5}
      - {center: [18.107, 18.172], radius: 1.5}
      - {center: [17.373, 16.908], radius: 1.5}
    oracle: {waypoints: [[38.275, 16.881], [32.125, 34.625], [30.375, 36.125], [27.875, 37.375], [25.875, 37.375], [10.627, 32.962]], planned_length: 41.7533, driven_length: 40.8571, optimal_time: 13.619, step_limit: 82, oracle_steps: 42, min_clearance: 2.4649, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.7501, dispersion: 1.1124, characteristic_dimension: 9.5139, tortuosity: 1.3054, score: 0.3268}
  - name: cup-medium-019
    dim: 2
    family: cup
    tier: medium
    step_limit: 88
    start: {position: [38.936, 15.945], heading: 2.854}
    target: {center: [11.07, 32.206], radius: 2.0}
    obstacles:
      - {center: [26.501, 33.621], radius: 1.5}
      - {center: [27.365, 33.117], radius: 1.5}
      - {center: [16.925, 17.21], radius: 1.5}
      - {center: [17.789, 16.706], radius: 1.5}
      - {center: [25.637, 34.125], radius: 1.5}
      - {center: [24.901, 32.862], radius: 1.5}
      - {center: [24.164, 31.6], radius: 1.5}
      - {center: [23.428, 30.338], radius: 1.5}
      - {center: [22.691, 29.075], radius: 1.5}
      - {center: [21.954, 27.813], radius: 1.5}
      - {center: [21.218, 26.551], radius: 1.5}
      - {center: [20.481, 25.288], radius: 1.5}
      - {center: [19.745, 24.026], radius: 1.5}
      - {center: [19.008, 22.764], radius: 1.5}
      - {center: [18.271, 21.501], radius: 1.5}
      - {center: [17.535, 20.239], radius: 1.5}
      - {center: [16.798, 18.977], radius: 1.5}
      - {center: [16.062, 17.714], radius: 1.5}
    oracle: {waypoints: [[38.936, 15.945], [17.625, 12.625], [16.125, 12.875], [13.375, 14.625], [11.125, 17.625], [11.07, 32.206]], planned_length: 44.6795, driven_length: 43.8757, optimal_time: 14.6252, step_limit: 88, oracle_steps: 45, min_clearance: 2.6418, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.7656, dispersion: 1.1111, characteristic_dimension: 9.5324, tortuosity: 1.3848, score: 0.3348}
  - name: cup-medium-020
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[35.845, 12.366], [22.125, 13.625], [20.625, 14.625], [16.875, 19.125], [14.625, 22.625], [14.375, 24.875], [16.763, 37.754]], planned_length: 40.9613, driven_length: 40.1549, optimal_time: 13.385, step_limit: 81, oracle_steps: 43, min_clearance: 2.3809, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.561, dispersion: 1.4303, characteristic_dimension: 9.5158, tortuosity: 1.2897, score: 0.3383}
  - name: cup-medium-021
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[37.855, 34.385], [24.625, 37.125], [22.875, 36.625], [15.375, 31.375], [11.375, 25.625], [11.441, 16.546]], planned_length: 40.5694, driven_length: 40.3099, optimal_time: 13.4366, step_limit: 81, oracle_steps: 42, min_clearance: 2.157, buffer: 1.0}
    metrics: {closest_obstacle: 2.5149, average_visibility: 6.5847, dispersion: 1.3902, characteristic_dimension: 9.5587, tortuosity: 1.2728, score: 0.3333}
  - name: cup-medium-022
    dim: 2
    family: cup
    tier: medium
    step_limit: 76
    start: {position: [22.214, 10.485], heading: 1.224}
    target: {center: [26.259, 41.109], radius: 2.0}
    obstacles:
      - {center: [30.762, 26.982], radius: 1.5}
      - {center: [30.573, 25.55], radius: 1.5}
      - {center: [30.384, 24.118], radius: 1.5}
      - {center: [30.195, 22.686], radius: 1.5}
      - {center: [30.005, 21.254], radius: 1.5}
      - {center: [29.816, 19.822], radius: 1.5}
      - {center: [29.627, 18.39], radius: 1.5}
      - {center: [29.438, 16.958], radius: 1.5}
      - {center: [29.249, 15.526], radius: 1.5}
      - {center: [20.848, 28.292], radius: 1.5}
      - {center: [20.659, 26.86], radius: 1.5}
      - {center: [20.47, 25.428], radius: 1.5}
      - {center: [20.281, 23.996], radius: 1.5}
      - {center: [20.091, 22.564], radius: 1.5}
      - {center: [19.902, 21.132], radius: 1.5}
      - {center: [19.713, 19.7], radius: 1.5}
      - {center: [19.524, 18.268], radius: 1.5}
      - {center: [19.335, 16.836], radius: 1.5}
      - {center: [30.951, 28.414], radius: 1.5}
      - {center: [29.535, 28.601], radius: 1.5}
      - {center: [28.119, 28.788], radius: 1.5}
      - {center: [26.702, 28.975], radius: 1.5}
      - {center: [25.286, 29.162], radius: 1.5}
      - {center: [23.87, 29.349], radius: 1.5}
      - {center: [22.453, 29.537], radius: 1.5}
      - {center: [21.037, 29.724], radius: 1.5}
    oracle: {waypoints: [[22.214, 10.485], [16.875, 13.625], [15.625, 14.875], [15.125, 17.375], [17.125, 31.125], [18.125, 32.625], [26.259, 41.109]], planned_length: 37.962, driven_length: 37.5478, optimal_time: 12.5159, step_limit: 76, oracle_steps: 41, min_clearance: 2.338, buffer: 1.0}
    metrics: {closest_obstacle: 2.51, average_visibility: 6.3632, dispersion: 1.7647, characteristic_dimension: 9.5101, tortuosity: 1.2289, score: 0.3445}
  - name: cup-medium-023
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [9.534, 22.531], heading: 0.358}
    target: {center: [40.264, 34.746], radius: 2.0}
    obstacles:
      - {center: [29.549, 25.576], radius: 1.5}
      - {center: [28.207, 25.043], radius: 1.5}
      - {center: [26.864, 24.509], radius: 1.5}
      - {center: [25.522, 23.976], radius: 1.5}
      - {center: [24.18, 23.442], radius: 1.5}
      - {center: [22.838, 22.908], radius: 1.5}
      - {center: [21.495, 22.375], radius: 1.5}
      - {center: [20.153, 21.841], radius: 1.5}
      - {center: [18.811, 21.308], radius: 1.5}
      - {center: [25.855, 34.869], radius: 1.5}
      - {center: [24.513, 34.335], radius: 1.5}
      - {center: [23.171, 33.802], radius: 1.5}
      - {center: [21.828, 33.268], radius: 1.5}
      - {center: [20.486, 32.735], radius: 1.5}
      - {center: [19.144, 32.201], radius: 1.5}
      - {center: [17.801, 31.668], radius: 1.5}
      - {center: [16.459, 31.134], radius: 1.5}
      - {center: [15.117, 30.601], radius: 1.5}
      - {center: [30.891, 26.11], radius: 1.5}
      - {center: [30.364, 27.437], radius: 1.5}
      - {center: [29.836, 28.765], radius: 1.5}
      - {center: [29.308, 30.092], radius: 1.5}
      - {center: [28.781, 31.42], radius: 1.5}
      - {center: [28.253, 32.747], radius: 1.5}
      - {center: [27.725, 34.075], radius: 1.5}
      - {center: [27.198, 35.403], radius: 1.5}
    oracle: {waypoints: [[9.534, 22.531], [17.375, 17.375], [19.375, 17.125], [33.125, 22.625], [40.375, 30.375], [40.264, 34.746]], planned_length: 41.194, driven_length: 41.2298, optimal_time: 13.7433, step_limit: 83, oracle_steps: 44, min_clearance: 2.1942, buffer: 1.0}
    metrics: {closest_obstacle: 2.5123, average_visibility: 6.4409, dispersion: 1.6145, characteristic_dimension: 9.5152, tortuosity: 1.2457, score: 0.3405}
  - name: cup-medium-024
    dim: 2
    family: cup
    tier: medium
    step_limit: 86
    start: {position: [11.558, 34.394], heading: -0.739}
    target: {center: [38.442, 14.004], radius: 2.0}
    obstacles:
      - {center: [21.334, 15.931], radius: 1.5}
      - {center: [20.538, 16.535], radius: 1.5}
      - {center: [32.816, 31.069], radius: 1.5}
      - {center: [32.019, 31.673], radius: 1.5}
      - {center: [22.131, 15.326], radius: 1.5}
      - {center: [23.014, 16.491], radius: 1.5}
      - {center: [23.898, 17.655], radius: 1.5}
      - {center: [24.781, 18.82], radius: 1.5}
      - {center: [25.664, 19.984], radius: 1.5}
      - {center: [26.547, 21.149], radius: 1.5}
      - {center: [27.43, 22.313], radius: 1.5}
      - {center: [28.314, 23.478], radius: 1.5}
      - {center: [29.197, 24.642], radius: 1.5}
      - {center: [30.08, 25.807], radius: 1.5}
      - {center: [30.963, 26.971], radius: 1.5}
      - {center: [31.847, 28.136], radius: 1.5}
      - {center: [32.73, 29.3], radius: 1.5}
      - {center: [33.613, 30.465], radius: 1.5}
    oracle: {waypoints: [[11.558, 34.394], [16.875, 14.625], [18.125, 13.125], [20.875, 11.375], [22.625, 11.125], [38.442, 14.004]], planned_length: 43.5283, driven_length: 42.7063, optimal_time: 14.2354, step_limit: 86, oracle_steps: 44, min_clearance: 2.6485, buffer: 1.0}
    metrics: {closest_obstacle: 2.5076, average_visibility: 6.762, dispersion: 1.0682, characteristic_dimension: 9.5473, tortuosity: 1.29, score: 0.3228}
  - name: cup-medium-025
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[39.133, 22.175], [32.375, 34.375], [30.375, 35.625], [22.625, 38.125], [20.625, 38.125], [8.883, 32.601]], planned_length: 39.4249, driven_length: 39.288, optimal_time: 13.096, step_limit: 79, oracle_steps: 42, min_clearance: 2.1946, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.5509, dispersion: 1.4591, characteristic_dimension: 9.5025, tortuosity: 1.2322, score: 0.3324}
  - name: cup-medium-026
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [36.736, 14.587], heading: 2.813}
    target: {center: [13.316, 36.813], radius: 2.0}
    obstacles:
      - {center: [27.981, 30.963], radius: 1.5}
      - {center: [29.029, 29.969], radius: 1.5}
      - {center: [30.076, 28.975], radius: 1.5}
      - {center: [31.124, 27.98], radius: 1.5}
      - {center: [32.172, 26.986], radius: 1.5}
      - {center: [33.22, 25.992], radius: 1.5}
      - {center: [34.267, 24.997], radius: 1.5}
      - {center: [35.315, 24.003], radius: 1.5}
      - {center: [36.363, 23.009], radius: 1.5}
      - {center: [21.097, 23.71], radius: 1.5}
      - {center: [22.145, 22.715], radius: 1.5}
      - {center: [23.193, 21.721], radius: 1.5}
      - {center: [24.24, 20.727], radius: 1.5}
      - {center: [25.288, 19.732], radius: 1.5}
      - {center: [26.336, 18.738], radius: 1.5}
      - {center: [27.384, 17.744], radius: 1.5}
      - {center: [28.431, 16.749], radius: 1.5}
      - {center: [29.479, 15.755], radius: 1.5}
      - {center: [26.933, 31.957], radius: 1.5}
      - {center: [25.95, 30.921], radius: 1.5}
      - {center: [24.967, 29.885], radius: 1.5}
      - {center: [23.983, 28.849], radius: 1.5}
      - {center: [23.0, 27.813], radius: 1.5}
      - {center: [22.016, 26.776], radius: 1.5}
      - {center: [21.033, 25.74], radius: 1.5}
      - {center: [20.05, 24.704], radius: 1.5}
    oracle: {waypoints: [[36.736, 14.587], [30.125, 11.625], [27.875, 11.875], [26.375, 13.125], [15.125, 23.875], [13.316, 36.813]], planned_length: 40.0849, driven_length: 40.0232, optimal_time: 13.3411, step_limit: 81, oracle_steps: 42, min_clearance: 2.1732, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.4132, dispersion: 1.7037, characteristic_dimension: 9.5037, tortuosity: 1.2415, score: 0.3435}
  - name: cup-medium-027
    dim: 2
    family: cup
    tier: medium
    step_limit: 84
    start: {position: [6.451, 24.902], heading: -0.063}
    target: {center: [36.993, 27.464], radius: 2.0}
    obstacles:
      - {center: [24.323, 17.33], radius: 1.5}
      - {center: [23.326, 17.247], radius: 1.5}
      - {center: [22.734, 36.264], radius: 1.5}
      - {center: [21.737, 36.18], radius: 1.5}
      - {center: [25.319, 17.414], radius: 1.5}
      - {center: [25.197, 18.87], radius: 1.5}
      - {center: [25.075, 20.327], radius: 1.5}
      - {center: [24.952, 21.783], radius: 1.5}
      - {center: [24.83, 23.239], radius: 1.5}
      - {center: [24.708, 24.696], radius: 1.5}
      - {center: [24.586, 26.152], radius: 1.5}
      - {center: [24.464, 27.609], radius: 1.5}
      - {center: [24.341, 29.065], radius: 1.5}
      - {center: [24.219, 30.522], radius: 1.5}
      - {center: [24.097, 31.978], radius: 1.5}
      - {center: [23.975, 33.434], radius: 1.5}
      - {center: [23.853, 34.891], radius: 1.5}
      - {center: [23.73, 36.347], radius: 1.5}
    oracle: {waypoints: [[6.451, 24.902], [21.375, 13.625], [23.125, 13.125], [26.375, 13.375], [28.125, 14.375], [36.993, 27.464]], planned_length: 41.6109, driven_length: 41.5903, optimal_time: 13.8634, step_limit: 84, oracle_steps: 43, min_clearance: 2.5626, buffer: 1.0}
    metrics: {closest_obstacle: 2.5198, average_visibility: 6.7311, dispersion: 1.1905, characteristic_dimension: 9.5393, tortuosity: 1.3576, score: 0.3342}
  - name: cup-medium-028
    dim: 2
    family: cup
    tier: medium
    step_limit: 87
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
    oracle: {waypoints: [[18.66, 9.356], [11.625, 21.375], [11.625, 23.875], [14.625, 32.375], [23.875, 41.375], [29.105, 41.311]], planned_length: 43.5767, driven_length: 43.0004, optimal_time: 14.3335, step_limit: 87, oracle_steps: 46, min_clearance: 2.187, buffer: 1.0}
    metrics: {closest_obstacle: 2.5061, average_visibility: 6.6142, dispersion: 1.2841, characteristic_dimension: 9.5062, tortuosity: 1.2962, score: 0.3339}
  - name: cup-medium-029
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [7.476, 30.787], heading: 0.006}
    target: {center: [39.854, 24.316], radius: 2.0}
    obstacles:
      - {center: [24.6, 22.999], radius: 1.5}
      - {center: [23.184, 23.283], radius: 1.5}
      - {center: [21.767, 23.566], radius: 1.5}
      - {center: [20.351, 23.849], radius: 1.5}
      - {center: [18.934, 24.132], radius: 1.5}
      - {center: [17.518, 24.415], radius: 1.5}
      - {center: [16.102, 24.698], radius: 1.5}
      - {center: [14.685, 24.981], radius: 1.5}
      - {center: [13.269, 25.264], radius: 1.5}
      - {center: [26.56, 32.806], radius: 1.5}
      - {center: [25.144, 33.089], radius: 1.5}
      - {center: [23.727, 33.372], radius: 1.5}
      - {center: [22.311, 33.655], radius: 1.5}
      - {center: [20.894, 33.938], radius: 1.5}
      - {center: [19.478, 34.221], radius: 1.5}
      - {center: [18.061, 34.504], radius: 1.5}
      - {center: [16.645, 34.787], radius: 1.5}
      - {center: [15.228, 35.07], radius: 1.5}
      - {center: [26.017, 22.716], radius: 1.5}
      - {center: [26.297, 24.117], radius: 1.5}
      - {center: [26.576, 25.518], radius: 1.5}
      - {center: [26.856, 26.919], radius: 1.5}
      - {center: [27.136, 28.32], radius: 1.5}
      - {center: [27.416, 29.721], radius: 1.5}
      - {center: [27.696, 31.122], radius: 1.5}
      - {center: [27.976, 32.522], radius: 1.5}
    oracle: {waypoints: [[7.476, 30.787], [9.625, 23.375], [10.875, 21.875], [13.625, 20.875], [26.125, 18.625], [27.625, 18.875], [39.854, 24.316]], planned_length: 40.2024, driven_length: 39.8258, optimal_time: 13.2753, step_limit: 80, oracle_steps: 43, min_clearance: 2.3568, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.397, dispersion: 1.6914, characteristic_dimension: 9.508, tortuosity: 1.2176, score: 0.3404}
  - name: cup-medium-030
    dim: 2
    family: cup
    tier: medium
    step_limit: 75
    start: {position: [42.465, 24.623], heading: 2.956}
    target: {center: [12.487, 27.421], radius: 2.0}
    obstacles:
      - {center: [25.467, 29.961], radius: 1.5}
      - {center: [26.905, 29.827], radius: 1.5}
      - {center: [28.343, 29.693], radius: 1.5}
      - {center: [29.781, 29.558], radius: 1.5}
      - {center: [31.22, 29.424], radius: 1.5}
      - {center: [32.658, 29.29], radius: 1.5}
      - {center: [34.096, 29.156], radius: 1.5}
      - {center: [35.534, 29.022], radius: 1.5}
      - {center: [36.972, 28.887], radius: 1.5}
      - {center: [24.538, 20.004], radius: 1.5}
      - {center: [25.976, 19.87], radius: 1.5}
      - {center: [27.414, 19.736], radius: 1.5}
      - {center: [28.852, 19.602], radius: 1.5}
      - {center: [30.291, 19.467], radius: 1.5}
      - {center: [31.729, 19.333], radius: 1.5}
      - {center: [33.167, 19.199], radius: 1.5}
      - {center: [34.605, 19.065], radius: 1.5}
      - {center: [36.043, 18.931], radius: 1.5}
      - {center: [24.029, 30.095], radius: 1.5}
      - {center: [23.896, 28.673], radius: 1.5}
      - {center: [23.763, 27.25], radius: 1.5}
      - {center: [23.63, 25.828], radius: 1.5}
      - {center: [23.498, 24.406], radius: 1.5}
      - {center: [23.365, 22.983], radius: 1.5}
      - {center: [23.232, 21.561], radius: 1.5}
      - {center: [23.1, 20.138], radius: 1.5}
    oracle: {waypoints: [[42.465, 24.623], [40.625, 30.875], [39.625, 32.125], [37.875, 32.875], [23.875, 34.125], [22.375, 33.875], [12.487, 27.421]], planned_length: 37.4062, driven_length: 37.1954, optimal_time: 12.3985, step_limit: 75, oracle_steps: 40, min_clearance: 2.1993, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.3309, dispersion: 1.7881, characteristic_dimension: 9.5135, tortuosity: 1.2424, score: 0.348}
  - name: cup-medium-031
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[37.838, 35.246], [37.125, 22.375], [35.875, 20.375], [28.375, 14.375], [26.375, 14.125], [12.023, 14.271]], planned_length: 41.2222, driven_length: 40.4428, optimal_time: 13.4809, step_limit: 81, oracle_steps: 43, min_clearance: 2.1704, buffer: 1.0}
    metrics: {closest_obstacle: 2.5076, average_visibility: 6.5753, dispersion: 1.3735, characteristic_dimension: 9.5431, tortuosity: 1.2393, score: 0.3295}
  - name: cup-medium-032
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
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
    oracle: {waypoints: [[31.997, 8.898], [39.625, 21.625], [39.625, 24.125], [37.375, 32.625], [34.375, 35.875], [23.935, 41.226]], planned_length: 42.285, driven_length: 41.3979, optimal_time: 13.7993, step_limit: 83, oracle_steps: 43, min_clearance: 2.1857, buffer: 1.0}
    metrics: {closest_obstacle: 2.5, average_visibility: 6.5865, dispersion: 1.3801, characteristic_dimension: 9.5, tortuosity: 1.2691, score: 0.3342}
  - name: cup-medium-033
    dim: 2
    family: cup
    tier: medium
    step_limit: 85
    start: {position: [12.608, 36.86], heading: -0.54}
    target: {center: [37.104, 14.236], radius: 2.0}
    obstacles:
      - {center: [20.849, 17.718], radius: 1.5}
      - {center: [20.114, 18.396], radius: 1.5}
      - {center: [33.74, 31.675], radius: 1.5}
      - {center: [33.005, 32.354], radius: 1.5}
      - {center: [21.584, 17.039], radius: 1.5}
      - {center: [22.575, 18.113], radius: 1.5}
      - {center: [23.567, 19.186], radius: 1.5}
      - {center: [24.558, 20.26], radius: 1.5}
      - {center: [25.55, 21.334], radius: 1.5}
      - {center: [26.542, 22.407], radius: 1.5}
      - {center: [27.533, 23.481], radius: 1.5}
      - {center: [28.525, 24.555], radius: 1.5}
      - {center: [29.516, 25.628], radius: 1.5}
      - {center: [30.508, 26.702], radius: 1.5}
      - {center: [31.5, 27.776], radius: 1.5}
      - {center: [32.491, 28.849], radius: 1.5}
      - {center: [33.483, 29.923], radius: 1.5}
      - {center: [34.475, 30.997], radius: 1.5}
    oracle: {waypoints: [[12.608, 36.86], [16.125, 17.125], [17.125, 15.625], [19.625, 13.375], [21.875, 12.875], [37.104, 14.236]], planned_length: 42.8067, driven_length: 42.0158, optimal_time: 14.0053, step_limit: 85, oracle_steps: 44, min_clearance: 2.7836, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.7569, dispersion: 1.0751, characteristic_dimension: 9.5385, tortuosity: 1.2837, score: 0.3227}
  - name: cup-medium-034
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [31.552, 40.725], heading: -2.158}
    target: {center: [22.813, 8.161], radius: 2.0}
    obstacles:
      - {center: [20.896, 23.454], radius: 1.5}
      - {center: [21.271, 24.849], radius: 1.5}
      - {center: [21.645, 26.244], radius: 1.5}
      - {center: [22.019, 27.639], radius: 1.5}
      - {center: [22.394, 29.034], radius: 1.5}
      - {center: [22.768, 30.429], radius: 1.5}
      - {center: [23.143, 31.825], radius: 1.5}
      - {center: [23.517, 33.22], radius: 1.5}
      - {center: [23.891, 34.615], radius: 1.5}
      - {center: [30.555, 20.862], radius: 1.5}
      - {center: [30.929, 22.257], radius: 1.5}
      - {center: [31.303, 23.652], radius: 1.5}
      - {center: [31.678, 25.047], radius: 1.5}
      - {center: [32.052, 26.443], radius: 1.5}
      - {center: [32.427, 27.838], radius: 1.5}
      - {center: [32.801, 29.233], radius: 1.5}
      - {center: [33.175, 30.628], radius: 1.5}
      - {center: [33.55, 32.023], radius: 1.5}
      - {center: [20.522, 22.059], radius: 1.5}
      - {center: [21.902, 21.689], radius: 1.5}
      - {center: [23.282, 21.318], radius: 1.5}
      - {center: [24.661, 20.948], radius: 1.5}
      - {center: [26.041, 20.578], radius: 1.5}
      - {center: [27.421, 20.208], radius: 1.5}
      - {center: [28.801, 19.837], radius: 1.5}
      - {center: [30.18, 19.467], radius: 1.5}
    oracle: {waypoints: [[31.552, 40.725], [37.125, 34.125], [37.625, 32.375], [37.375, 30.125], [33.875, 17.625], [32.375, 15.875], [22.813, 8.161]], planned_length: 40.2934, driven_length: 39.9156, optimal_time: 13.3052, step_limit: 80, oracle_steps: 43, min_clearance: 2.3052, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.4065, dispersion: 1.6687, characteristic_dimension: 9.5121, tortuosity: 1.1951, score: 0.3364}
  - name: cup-medium-035
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [8.137, 30.763], heading: -0.458}
    target: {center: [40.423, 29.266], radius: 2.0}
    obstacles:
      - {center: [26.696, 25.489], radius: 1.5}
      - {center: [25.253, 25.556], radius: 1.5}
      - {center: [23.81, 25.623], radius: 1.5}
      - {center: [22.367, 25.69], radius: 1.5}
      - {center: [20.924, 25.757], radius: 1.5}
      - {center: [19.481, 25.824], radius: 1.5}
      - {center: [18.038, 25.891], radius: 1.5}
      - {center: [16.595, 25.958], radius: 1.5}
      - {center: [15.153, 26.024], radius: 1.5}
      - {center: [27.159, 35.478], radius: 1.5}
      - {center: [25.716, 35.545], radius: 1.5}
      - {center: [24.273, 35.612], radius: 1.5}
      - {center: [22.83, 35.679], radius: 1.5}
      - {center: [21.387, 35.746], radius: 1.5}
      - {center: [19.944, 35.813], radius: 1.5}
      - {center: [18.502, 35.88], radius: 1.5}
      - {center: [17.059, 35.947], radius: 1.5}
      - {center: [15.616, 36.014], radius: 1.5}
      - {center: [28.139, 25.422], radius: 1.5}
      - {center: [28.205, 26.849], radius: 1.5}
      - {center: [28.271, 28.276], radius: 1.5}
      - {center: [28.337, 29.703], radius: 1.5}
      - {center: [28.403, 31.13], radius: 1.5}
      - {center: [28.469, 32.557], radius: 1.5}
      - {center: [28.536, 33.984], radius: 1.5}
      - {center: [28.602, 35.412], radius: 1.5}
    oracle: {waypoints: [[8.137, 30.763], [11.875, 23.625], [13.125, 22.375], [15.375, 21.875], [29.375, 21.375], [40.423, 29.266]], planned_length: 39.7158, driven_length: 39.3895, optimal_time: 13.1298, step_limit: 79, oracle_steps: 41, min_clearance: 2.2352, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.3845, dispersion: 1.725, characteristic_dimension: 9.5067, tortuosity: 1.2288, score: 0.3433}
  - name: cup-medium-036
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [10.348, 29.16], heading: -0.078}
    target: {center: [41.731, 20.894], radius: 2.0}
    obstacles:
      - {center: [25.898, 20.229], radius: 1.5}
      - {center: [24.501, 20.597], radius: 1.5}
      - {center: [23.104, 20.965], radius: 1.5}
      - {center: [21.707, 21.332], radius: 1.5}
      - {center: [20.311, 21.7], radius: 1.5}
      - {center: [18.914, 22.068], radius: 1.5}
      - {center: [17.517, 22.436], radius: 1.5}
      - {center: [16.12, 22.804], radius: 1.5}
      - {center: [14.723, 23.172], radius: 1.5}
      - {center: [28.445, 29.899], radius: 1.5}
      - {center: [27.048, 30.267], radius: 1.5}
      - {center: [25.651, 30.635], radius: 1.5}
      - {center: [24.254, 31.003], radius: 1.5}
      - {center: [22.857, 31.371], radius: 1.5}
      - {center: [21.461, 31.738], radius: 1.5}
      - {center: [20.064, 32.106], radius: 1.5}
      - {center: [18.667, 32.474], radius: 1.5}
      - {center: [17.27, 32.842], radius: 1.5}
      - {center: [27.295, 19.861], radius: 1.5}
      - {center: [27.658, 21.242], radius: 1.5}
      - {center: [28.022, 22.624], radius: 1.5}
      - {center: [28.386, 24.005], radius: 1.5}
      - {center: [28.75, 25.387], radius: 1.5}
      - {center: [29.114, 26.768], radius: 1.5}
      - {center: [29.478, 28.15], radius: 1.5}
      - {center: [29.842, 29.531], radius: 1.5}
    oracle: {waypoints: [[10.348, 29.16], [10.625, 22.125], [11.875, 20.125], [13.625, 19.125], [27.625, 15.625], [41.731, 20.894]], planned_length: 40.9033, driven_length: 40.3728, optimal_time: 13.4576, step_limit: 81, oracle_steps: 44, min_clearance: 2.2795, buffer: 1.0}
    metrics: {closest_obstacle: 2.5299, average_visibility: 6.3999, dispersion: 1.697, characteristic_dimension: 9.5591, tortuosity: 1.2604, score: 0.3442}
  - name: cup-medium-037
    dim: 2
    family: cup
    tier: medium
    step_limit: 77
    start: {position: [9.638, 28.436], heading: -0.7}
    target: {center: [39.662, 20.158], radius: 2.0}
    obstacles:
      - {center: [25.765, 17.927], radius: 1.5}
      - {center: [24.373, 18.311], radius: 1.5}
      - {center: [22.98, 18.695], radius: 1.5}
      - {center: [21.588, 19.079], radius: 1.5}
      - {center: [20.195, 19.462], radius: 1.5}
      - {center: [18.803, 19.846], radius: 1.5}
      - {center: [17.41, 20.23], radius: 1.5}
      - {center: [16.018, 20.614], radius: 1.5}
      - {center: [14.625, 20.998], radius: 1.5}
      - {center: [28.423, 27.567], radius: 1.5}
      - {center: [27.031, 27.951], radius: 1.5}
      - {center: [25.638, 28.335], radius: 1.5}
      - {center: [24.246, 28.719], radius: 1.5}
      - {center: [22.853, 29.103], radius: 1.5}
      - {center: [21.461, 29.487], radius: 1.5}
      - {center: [20.068, 29.871], radius: 1.5}
      - {center: [18.676, 30.255], radius: 1.5}
      - {center: [17.283, 30.638], radius: 1.5}
      - {center: [27.158, 17.543], radius: 1.5}
      - {center: [27.537, 18.92], radius: 1.5}
      - {center: [27.917, 20.297], radius: 1.5}
      - {center: [28.297, 21.674], radius: 1.5}
      - {center: [28.676, 23.052], radius: 1.5}
      - {center: [29.056, 24.429], radius: 1.5}
      - {center: [29.436, 25.806], radius: 1.5}
      - {center: [29.816, 27.183], radius: 1.5}
    oracle: {waypoints: [[9.638, 28.436], [14.625, 33.875], [16.375, 34.625], [17.375, 34.875], [31.625, 30.875], [32.875, 29.875], [39.662, 20.158]], planned_length: 38.5681, driven_length: 38.2801, optimal_time: 12.76, step_limit: 77, oracle_steps: 42, min_clearance: 2.2014, buffer: 1.0}
    metrics: {closest_obstacle: 2.5148, average_visibility: 6.3573, dispersion: 1.7821, characteristic_dimension: 9.5271, tortuosity: 1.2384, score: 0.3458}
  - name: cup-medium-038
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
    start: {position: [17.357, 10.448], heading: 1.708}
    target: {center: [22.525, 43.103], radius: 2.0}
    obstacles:
      - {center: [23.96, 29.019], radius: 1.5}
      - {center: [23.735, 27.593], radius: 1.5}
      - {center: [23.509, 26.166], radius: 1.5}
      - {center: [23.283, 24.739], radius: 1.5}
      - {center: [23.057, 23.313], radius: 1.5}
      - {center: [22.832, 21.886], radius: 1.5}
      - {center: [22.606, 20.459], radius: 1.5}
      - {center: [22.38, 19.033], radius: 1.5}
      - {center: [22.154, 17.606], radius: 1.5}
      - {center: [14.083, 30.582], radius: 1.5}
      - {center: [13.857, 29.156], radius: 1.5}
      - {center: [13.632, 27.729], radius: 1.5}
      - {center: [13.406, 26.302], radius: 1.5}
      - {center: [13.18, 24.875], radius: 1.5}
      - {center: [12.954, 23.449], radius: 1.5}
      - {center: [12.729, 22.022], radius: 1.5}
      - {center: [12.503, 20.595], radius: 1.5}
      - {center: [12.277, 19.169], radius: 1.5}
      - {center: [24.186, 30.446], radius: 1.5}
      - {center: [22.775, 30.669], radius: 1.5}
      - {center: [21.364, 30.893], radius: 1.5}
      - {center: [19.953, 31.116], radius: 1.5}
      - {center: [18.542, 31.339], radius: 1.5}
      - {center: [17.131, 31.562], radius: 1.5}
      - {center: [15.72, 31.786], radius: 1.5}
      - {center: [14.309, 32.009], radius: 1.5}
    oracle: {waypoints: [[17.357, 10.448], [24.625, 14.375], [25.875, 15.625], [28.375, 30.125], [27.875, 32.375], [22.525, 43.103]], planned_length: 39.0357, driven_length: 39.0432, optimal_time: 13.0144, step_limit: 79, oracle_steps: 42, min_clearance: 2.1869, buffer: 1.0}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.3836, dispersion: 1.7215, characteristic_dimension: 9.5336, tortuosity: 1.1807, score: 0.3359}
  - name: cup-medium-039
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [26.713, 10.309], heading: 1.356}
    target: {center: [20.22, 42.095], radius: 2.0}
    obstacles:
      - {center: [30.693, 31.249], radius: 1.5}
      - {center: [30.893, 30.269], radius: 1.5}
      - {center: [12.078, 27.446], radius: 1.5}
      - {center: [12.278, 26.466], radius: 1.5}
      - {center: [30.493, 32.228], radius: 1.5}
      - {center: [29.061, 31.936], radius: 1.5}
      - {center: [27.629, 31.643], radius: 1.5}
      - {center: [26.197, 31.351], radius: 1.5}
      - {center: [24.765, 31.058], radius: 1.5}
      - {center: [23.333, 30.766], radius: 1.5}
      - {center: [21.901, 30.473], radius: 1.5}
      - {center: [20.469, 30.181], radius: 1.5}
      - {center: [19.037, 29.888], radius: 1.5}
      - {center: [17.605, 29.596], radius: 1.5}
      - {center: [16.173, 29.303], radius: 1.5}
      - {center: [14.741, 29.011], radius: 1.5}
      - {center: [13.309, 28.718], radius: 1.5}
      - {center: [11.877, 28.426], radius: 1.5}
    oracle: {waypoints: [[26.713, 10.309], [34.875, 29.375], [35.125, 30.625], [34.125, 34.125], [32.875, 35.625], [20.22, 42.095]], planned_length: 41.82, driven_length: 41.1351, optimal_time: 13.7117, step_limit: 83, oracle_steps: 42, min_clearance: 2.5041, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.7435, dispersion: 1.1243, characteristic_dimension: 9.5167, tortuosity: 1.2891, score: 0.3252}
  - name: cup-medium-040
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[35.534, 12.3], [23.125, 13.125], [21.375, 14.375], [15.625, 21.875], [15.375, 23.875], [15.768, 38.003]], planned_length: 40.1865, driven_length: 39.1292, optimal_time: 13.0431, step_limit: 79, oracle_steps: 41, min_clearance: 2.1599, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.5542, dispersion: 1.4074, characteristic_dimension: 9.5336, tortuosity: 1.2394, score: 0.3314}
  - name: cup-medium-041
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
    start: {position: [37.055, 13.652], heading: 2.047}
    target: {center: [13.985, 35.286], radius: 2.0}
    obstacles:
      - {center: [26.719, 29.849], radius: 1.5}
      - {center: [27.773, 28.861], radius: 1.5}
      - {center: [28.826, 27.873], radius: 1.5}
      - {center: [29.88, 26.884], radius: 1.5}
      - {center: [30.934, 25.896], radius: 1.5}
      - {center: [31.987, 24.908], radius: 1.5}
      - {center: [33.041, 23.92], radius: 1.5}
      - {center: [34.095, 22.932], radius: 1.5}
      - {center: [35.148, 21.944], radius: 1.5}
      - {center: [19.879, 22.554], radius: 1.5}
      - {center: [20.932, 21.566], radius: 1.5}
      - {center: [21.986, 20.578], radius: 1.5}
      - {center: [23.04, 19.59], radius: 1.5}
      - {center: [24.093, 18.602], radius: 1.5}
      - {center: [25.147, 17.614], radius: 1.5}
      - {center: [26.201, 16.626], radius: 1.5}
      - {center: [27.254, 15.638], radius: 1.5}
      - {center: [28.308, 14.65], radius: 1.5}
      - {center: [25.665, 30.837], radius: 1.5}
      - {center: [24.688, 29.795], radius: 1.5}
      - {center: [23.711, 28.753], radius: 1.5}
      - {center: [22.734, 27.71], radius: 1.5}
      - {center: [21.757, 26.668], radius: 1.5}
      - {center: [20.779, 25.626], radius: 1.5}
      - {center: [19.802, 24.584], radius: 1.5}
      - {center: [18.825, 23.542], radius: 1.5}
    oracle: {waypoints: [[37.055, 13.652], [39.375, 22.125], [38.625, 24.125], [27.375, 35.375], [13.985, 35.286]], planned_length: 40.2211, driven_length: 39.9688, optimal_time: 13.3229, step_limit: 80, oracle_steps: 42, min_clearance: 2.3133, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.4301, dispersion: 1.7531, characteristic_dimension: 9.5039, tortuosity: 1.2717, score: 0.3482}
  - name: cup-medium-042
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [40.757, 20.559], heading: 2.955}
    target: {center: [11.825, 29.525], radius: 2.0}
    obstacles:
      - {center: [25.905, 31.183], radius: 1.5}
      - {center: [27.285, 30.755], radius: 1.5}
      - {center: [28.665, 30.328], radius: 1.5}
      - {center: [30.044, 29.9], radius: 1.5}
      - {center: [31.424, 29.473], radius: 1.5}
      - {center: [32.804, 29.045], radius: 1.5}
      - {center: [34.183, 28.618], radius: 1.5}
      - {center: [35.563, 28.19], radius: 1.5}
      - {center: [36.943, 27.763], radius: 1.5}
      - {center: [22.945, 21.631], radius: 1.5}
      - {center: [24.325, 21.203], radius: 1.5}
      - {center: [25.705, 20.776], radius: 1.5}
      - {center: [27.084, 20.348], radius: 1.5}
      - {center: [28.464, 19.921], radius: 1.5}
      - {center: [29.844, 19.493], radius: 1.5}
      - {center: [31.224, 19.066], radius: 1.5}
      - {center: [32.603, 18.638], radius: 1.5}
      - {center: [33.983, 18.211], radius: 1.5}
      - {center: [24.525, 31.61], radius: 1.5}
      - {center: [24.103, 30.246], radius: 1.5}
      - {center: [23.68, 28.881], radius: 1.5}
      - {center: [23.257, 27.517], radius: 1.5}
      - {center: [22.834, 26.152], radius: 1.5}
      - {center: [22.411, 24.788], radius: 1.5}
      - {center: [21.988, 23.423], radius: 1.5}
      - {center: [21.566, 22.058], radius: 1.5}
    oracle: {waypoints: [[40.757, 20.559], [36.875, 15.375], [35.625, 14.375], [33.625, 14.125], [19.625, 18.375], [13.125, 24.625], [11.825, 29.525]], planned_length: 38.8105, driven_length: 38.9507, optimal_time: 12.9836, step_limit: 78, oracle_steps: 42, min_clearance: 2.2067, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.373, dispersion: 1.7325, characteristic_dimension: 9.5016, tortuosity: 1.2813, score: 0.3506}
  - name: cup-medium-043
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [28.417, 12.069], heading: 2.195}
    target: {center: [23.218, 42.384], radius: 2.0}
    obstacles:
      - {center: [35.548, 31.301], radius: 1.5}
      - {center: [35.717, 30.316], radius: 1.5}
      - {center: [16.821, 28.09], radius: 1.5}
      - {center: [16.99, 27.105], radius: 1.5}
      - {center: [35.379, 32.287], radius: 1.5}
      - {center: [33.938, 32.04], radius: 1.5}
      - {center: [32.498, 31.793], radius: 1.5}
      - {center: [31.057, 31.546], radius: 1.5}
      - {center: [29.617, 31.299], radius: 1.5}
      - {center: [28.176, 31.052], radius: 1.5}
      - {center: [26.736, 30.805], radius: 1.5}
      - {center: [25.295, 30.558], radius: 1.5}
      - {center: [23.855, 30.311], radius: 1.5}
      - {center: [22.414, 30.064], radius: 1.5}
      - {center: [20.974, 29.817], radius: 1.5}
      - {center: [19.533, 29.57], radius: 1.5}
      - {center: [18.093, 29.323], radius: 1.5}
      - {center: [16.652, 29.076], radius: 1.5}
    oracle: {waypoints: [[28.417, 12.069], [13.625, 24.625], [12.875, 26.625], [12.625, 29.125], [12.625, 30.375], [14.125, 32.375], [23.218, 42.384]], planned_length: 41.3236, driven_length: 41.046, optimal_time: 13.682, step_limit: 83, oracle_steps: 42, min_clearance: 2.4838, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.7307, dispersion: 1.1737, characteristic_dimension: 9.5153, tortuosity: 1.3435, score: 0.3333}
  - name: cup-medium-044
    dim: 2
    family: cup
    tier: medium
    step_limit: 78
    start: {position: [29.979, 11.644], heading: 2.002}
    target: {center: [16.125, 39.103], radius: 2.0}
    obstacles:
      - {center: [27.135, 29.977], radius: 1.5}
      - {center: [27.786, 28.688], radius: 1.5}
      - {center: [28.437, 27.398], radius: 1.5}
      - {center: [29.087, 26.109], radius: 1.5}
      - {center: [29.738, 24.819], radius: 1.5}
      - {center: [30.389, 23.529], radius: 1.5}
      - {center: [31.039, 22.24], radius: 1.5}
      - {center: [31.69, 20.95], radius: 1.5}
      - {center: [32.341, 19.661], radius: 1.5}
      - {center: [18.207, 25.473], radius: 1.5}
      - {center: [18.858, 24.183], radius: 1.5}
      - {center: [19.509, 22.894], radius: 1.5}
      - {center: [20.159, 21.604], radius: 1.5}
      - {center: [20.81, 20.315], radius: 1.5}
      - {center: [21.461, 19.025], radius: 1.5}
      - {center: [22.111, 17.735], radius: 1.5}
      - {center: [22.762, 16.446], radius: 1.5}
      - {center: [23.413, 15.156], radius: 1.5}
      - {center: [26.485, 31.267], radius: 1.5}
      - {center: [25.209, 30.624], radius: 1.5}
      - {center: [23.934, 29.98], radius: 1.5}
      - {center: [22.658, 29.337], radius: 1.5}
      - {center: [21.383, 28.693], radius: 1.5}
      - {center: [20.108, 28.05], radius: 1.5}
      - {center: [18.832, 27.406], radius: 1.5}
      - {center: [17.557, 26.763], radius: 1.5}
    oracle: {waypoints: [[29.979, 11.644], [23.375, 11.125], [22.125, 11.125], [20.375, 12.375], [16.125, 20.125], [13.375, 26.125], [13.625, 28.125], [16.125, 39.103]], planned_length: 38.7386, driven_length: 38.9251, optimal_time: 12.975, step_limit: 78, oracle_steps: 42, min_clearance: 2.3411, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.3722, dispersion: 1.7821, characteristic_dimension: 9.5161, tortuosity: 1.2595, score: 0.3488}
  - name: cup-medium-045
    dim: 2
    family: cup
    tier: medium
    step_limit: 80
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
    oracle: {waypoints: [[41.206, 24.049], [29.875, 15.875], [27.875, 15.625], [19.125, 16.875], [17.625, 17.875], [7.984, 28.054]], planned_length: 40.6488, driven_length: 39.6039, optimal_time: 13.2013, step_limit: 80, oracle_steps: 43, min_clearance: 2.1882, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.5686, dispersion: 1.4024, characteristic_dimension: 9.5374, tortuosity: 1.2148, score: 0.3274}
  - name: cup-medium-046
    dim: 2
    family: cup
    tier: medium
    step_limit: 81
    start: {position: [36.791, 34.914], heading: -2.189}
    target: {center: [13.616, 13.534], radius: 2.0}
    obstacles:
      - {center: [20.443, 26.964], radius: 1.5}
      - {center: [21.505, 27.944], radius: 1.5}
      - {center: [22.567, 28.923], radius: 1.5}
      - {center: [23.628, 29.903], radius: 1.5}
      - {center: [24.69, 30.882], radius: 1.5}
      - {center: [25.752, 31.861], radius: 1.5}
      - {center: [26.813, 32.841], radius: 1.5}
      - {center: [27.875, 33.82], radius: 1.5}
      - {center: [28.937, 34.8], radius: 1.5}
      - {center: [27.224, 19.614], radius: 1.5}
      - {center: [28.286, 20.594], radius: 1.5}
      - {center: [29.347, 21.573], radius: 1.5}
      - {center: [30.409, 22.553], radius: 1.5}
      - {center: [31.471, 23.532], radius: 1.5}
      - {center: [32.532, 24.511], radius: 1.5}
      - {center: [33.594, 25.491], radius: 1.5}
      - {center: [34.656, 26.47], radius: 1.5}
      - {center: [35.717, 27.45], radius: 1.5}
      - {center: [19.382, 25.985], radius: 1.5}
      - {center: [20.35, 24.935], radius: 1.5}
      - {center: [21.319, 23.885], radius: 1.5}
      - {center: [22.288, 22.835], radius: 1.5}
      - {center: [23.256, 21.785], radius: 1.5}
      - {center: [24.225, 20.735], radius: 1.5}
      - {center: [25.194, 19.685], radius: 1.5}
      - {center: [26.162, 18.635], radius: 1.5}
    oracle: {waypoints: [[36.791, 34.914], [39.875, 28.125], [39.625, 25.875], [38.375, 24.375], [26.625, 13.625], [13.616, 13.534]], planned_length: 40.608, driven_length: 40.2516, optimal_time: 13.4172, step_limit: 81, oracle_steps: 43, min_clearance: 2.1929, buffer: 1.0}
    metrics: {closest_obstacle: 2.5103, average_visibility: 6.4127, dispersion: 1.7805, characteristic_dimension: 9.5118, tortuosity: 1.2879, score: 0.3509}
  - name: cup-medium-047
    dim: 2
    family: cup
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[23.1, 9.599], [13.375, 17.875], [12.625, 19.375], [12.625, 28.875], [13.375, 30.625], [23.736, 40.415]], planned_length: 40.1054, driven_length: 39.4262, optimal_time: 13.1421, step_limit: 79, oracle_steps: 41, min_clearance: 2.2664, buffer: 1.0}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.5473, dispersion: 1.5062, characteristic_dimension: 9.5171, tortuosity: 1.3012, score: 0.3419}
  - name: cup-medium-048
    dim: 2
    family: cup
    tier: medium
    step_limit: 82
    start: {position: [41.527, 16.019], heading: 2.593}
    target: {center: [9.039, 24.257], radius: 2.0}
    obstacles:
      - {center: [24.922, 26.029], radius: 1.5}
      - {center: [26.322, 25.674], radius: 1.5}
      - {center: [27.723, 25.319], radius: 1.5}
      - {center: [29.123, 24.964], radius: 1.5}
      - {center: [30.523, 24.609], radius: 1.5}
      - {center: [31.923, 24.254], radius: 1.5}
      - {center: [33.323, 23.899], radius: 1.5}
      - {center: [34.723, 23.544], radius: 1.5}
      - {center: [36.123, 23.189], radius: 1.5}
      - {center: [22.464, 16.336], radius: 1.5}
      - {center: [23.864, 15.981], radius: 1.5}
      - {center: [25.265, 15.626], radius: 1.5}
      - {center: [26.665, 15.271], radius: 1.5}
      - {center: [28.065, 14.916], radius: 1.5}
      - {center: [29.465, 14.561], radius: 1.5}
      - {center: [30.865, 14.206], radius: 1.5}
      - {center: [32.265, 13.851], radius: 1.5}
      - {center: [33.665, 13.496], radius: 1.5}
      - {center: [23.522, 26.384], radius: 1.5}
      - {center: [23.171, 24.999], radius: 1.5}
      - {center: [22.82, 23.615], radius: 1.5}
      - {center: [22.469, 22.23], radius: 1.5}
      - {center: [22.118, 20.845], radius: 1.5}
      - {center: [21.766, 19.46], radius: 1.5}
      - {center: [21.415, 18.076], radius: 1.5}
      - {center: [21.064, 16.691], radius: 1.5}
    oracle: {waypoints: [[41.527, 16.019], [36.125, 10.125], [34.125, 9.375], [30.875, 9.875], [18.875, 13.125], [9.039, 24.257]], planned_length: 40.7065, driven_length: 40.6043, optimal_time: 13.5348, step_limit: 82, oracle_steps: 44, min_clearance: 2.3474, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.4036, dispersion: 1.6951, characteristic_dimension: 9.5072, tortuosity: 1.2145, score: 0.34}
  - name: cup-medium-049
    dim: 2
    family: cup
    tier: medium
    step_limit: 83
    start: {position: [33.403, 12.299], heading: 2.586}
    target: {center: [14.118, 37.919], radius: 2.0}
    obstacles:
      - {center: [29.573, 31.135], radius: 1.5}
      - {center: [30.174, 30.336], radius: 1.5}
      - {center: [14.393, 19.709], radius: 1.5}
      - {center: [14.994, 18.91], radius: 1.5}
      - {center: [28.971, 31.934], radius: 1.5}
      - {center: [27.803, 31.055], radius: 1.5}
      - {center: [26.636, 30.176], radius: 1.5}
      - {center: [25.468, 29.297], radius: 1.5}
      - {center: [24.3, 28.418], radius: 1.5}
      - {center: [23.133, 27.539], radius: 1.5}
      - {center: [21.965, 26.66], radius: 1.5}
      - {center: [20.797, 25.781], radius: 1.5}
      - {center: [19.63, 24.903], radius: 1.5}
      - {center: [18.462, 24.024], radius: 1.5}
      - {center: [17.294, 23.145], radius: 1.5}
      - {center: [16.127, 22.266], radius: 1.5}
      - {center: [14.959, 21.387], radius: 1.5}
      - {center: [13.791, 20.508], radius: 1.5}
    oracle: {waypoints: [[33.403, 12.299], [34.375, 30.875], [33.625, 32.625], [31.125, 35.625], [18.125, 37.875], [14.118, 37.919]], planned_length: 41.611, driven_length: 41.3126, optimal_time: 13.7709, step_limit: 83, oracle_steps: 44, min_clearance: 2.6848, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.7518, dispersion: 1.1071, characteristic_dimension: 9.5281, tortuosity: 1.2976, score: 0.3254}
