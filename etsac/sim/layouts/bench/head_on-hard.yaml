layouts:
  - name: head_on-hard-000
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [43.773, 23.622], heading: 2.49}
    target: {center: [17.326, 38.283], radius: 2.0}
    obstacles:
      - {center: [33.019, 33.809], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [29.649, 37.028], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [25.48, 38.136], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [28.656, 25.938], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [25.286, 29.157], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [21.117, 30.265], radius: 2.0, velocity: [0.875, -0.485]}
    oracle: {waypoints: [[43.773, 23.622], [17.326, 38.283]], planned_length: 30.2389, driven_length: 28.7059, optimal_time: 9.5686, step_limit: 58, oracle_steps: 48, min_clearance: 1.665, buffer: 1.0}
    metrics: {closest_obstacle: 1.7119, average_visibility: 6.5712, dispersion: 1.5574, characteristic_dimension: 4.9839, tortuosity: 1.0, score: 0.4074}
  - name: head_on-hard-001
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [35.725, 34.424], heading: -2.467}
    target: {center: [13.937, 8.779], radius: 2.0}
    obstacles:
      - {center: [22.6, 26.646], radius: 2.0, velocity: [0.486, 0.572]}
      - {center: [15.705, 17.306], radius: 2.0, velocity: [0.486, 0.572]}
      - {center: [30.22, 20.171], radius: 2.0, velocity: [0.486, 0.572]}
      - {center: [23.326, 10.831], radius: 2.0, velocity: [0.486, 0.572]}
    oracle: {waypoints: [[35.725, 34.424], [13.937, 8.779]], planned_length: 33.6509, driven_length: 32.457, optimal_time: 10.819, step_limit: 65, oracle_steps: 33, min_clearance: 2.0978, buffer: 1.0}
    metrics: {closest_obstacle: 2.1774, average_visibility: 6.6735, dispersion: 2.4706, characteristic_dimension: 6.0525, tortuosity: 1.0, score: 0.391}
  - name: head_on-hard-002
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [20.265, 41.207], heading: -1.668}
    target: {center: [23.837, 7.038], radius: 2.0}
    obstacles:
      - {center: [16.269, 15.54], radius: 2.0, velocity: [-0.052, 0.497]}
      - {center: [29.198, 16.892], radius: 2.0, velocity: [-0.052, 0.497]}
    oracle: {waypoints: [[20.265, 41.207], [23.837, 7.038]], planned_length: 34.3552, driven_length: 32.4509, optimal_time: 10.817, step_limit: 65, oracle_steps: 33, min_clearance: 4.3497, buffer: 1.0}
    metrics: {closest_obstacle: 4.3562, average_visibility: 6.9297, dispersion: 1.0647, characteristic_dimension: 9.1652, tortuosity: 1.0, score: 0.2127}
  - name: head_on-hard-003
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [16.925, 23.641], heading: -0.731}
    target: {center: [44.975, 6.739], radius: 2.0}
    obstacles:
      - {center: [26.147, 11.786], radius: 2.0, velocity: [-0.642, 0.387]}
      - {center: [37.37, 6.585], radius: 2.0, velocity: [-0.642, 0.387]}
      - {center: [31.308, 20.352], radius: 2.0, velocity: [-0.642, 0.387]}
      - {center: [42.531, 15.15], radius: 2.0, velocity: [-0.642, 0.387]}
    oracle: {waypoints: [[16.925, 23.641], [44.975, 6.739]], planned_length: 32.7487, driven_length: 31.7076, optimal_time: 10.5692, step_limit: 64, oracle_steps: 36, min_clearance: 1.9768, buffer: 1.0}
    metrics: {closest_obstacle: 2.0561, average_visibility: 6.6611, dispersion: 2.6061, characteristic_dimension: 6.1935, tortuosity: 1.0, score: 0.3965}
  - name: head_on-hard-004
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [44.56, 41.148], heading: -2.828}
    target: {center: [8.885, 37.476], radius: 2.0}
    obstacles:
      - {center: [28.059, 45.565], radius: 2.0, velocity: [0.497, 0.051]}
      - {center: [29.391, 32.633], radius: 2.0, velocity: [0.497, 0.051]}
    oracle: {waypoints: [[44.56, 41.148], [8.885, 37.476]], planned_length: 35.8635, driven_length: 34.4439, optimal_time: 11.4813, step_limit: 69, oracle_steps: 35, min_clearance: 4.0397, buffer: 1.0}
    metrics: {closest_obstacle: 4.0823, average_visibility: 6.9263, dispersion: 1.1448, characteristic_dimension: 9.1608, tortuosity: 1.0, score: 0.2248}
  - name: head_on-hard-005
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [43.668, 42.881], heading: 2.966}
    target: {center: [9.4, 35.254], radius: 2.0}
    obstacles:
      - {center: [24.089, 44.459], radius: 2.0, velocity: [0.732, 0.163]}
      - {center: [15.979, 41.481], radius: 2.0, velocity: [0.732, 0.163]}
      - {center: [26.261, 34.698], radius: 2.0, velocity: [0.732, 0.163]}
      - {center: [18.152, 31.72], radius: 2.0, velocity: [0.732, 0.163]}
    oracle: {waypoints: [[43.668, 42.881], [9.4, 35.254]], planned_length: 35.1065, driven_length: 34.1032, optimal_time: 11.3677, step_limit: 69, oracle_steps: 43, min_clearance: 2.1455, buffer: 1.0}
    metrics: {closest_obstacle: 2.2056, average_visibility: 6.7041, dispersion: 2.169, characteristic_dimension: 6.2457, tortuosity: 1.0, score: 0.378}
  - name: head_on-hard-006
    dim: 2
    family: head_on
    tier: hard
    step_limit: 70
    start: {position: [42.635, 26.983], heading: 2.985}
    target: {center: [7.079, 21.683], radius: 2.0}
    obstacles:
      - {center: [28.753, 28.91], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [20.955, 28.905], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [12.521, 26.789], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [30.08, 20.008], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [22.282, 20.004], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [13.848, 17.888], radius: 2.0, velocity: [0.989, 0.147]}
    oracle: {waypoints: [[42.635, 26.983], [7.079, 21.683]], planned_length: 35.9488, driven_length: 34.9941, optimal_time: 11.6647, step_limit: 70, oracle_steps: 52, min_clearance: 1.8749, buffer: 1.0}
    metrics: {closest_obstacle: 1.9211, average_visibility: 6.5524, dispersion: 2.6621, characteristic_dimension: 5.1288, tortuosity: 1.0, score: 0.4253}
  - name: head_on-hard-007
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [10.774, 43.796], heading: -0.365}
    target: {center: [43.881, 43.906], radius: 2.0}
    obstacles:
      - {center: [25.977, 39.525], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [31.995, 38.384], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [35.815, 38.544], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [25.947, 48.0], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [31.966, 47.384], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [35.785, 47.544], radius: 2.0, velocity: [-1.0, -0.003]}
    oracle: {waypoints: [[10.774, 43.796], [43.881, 43.906]], planned_length: 33.1072, driven_length: 31.3393, optimal_time: 10.4464, step_limit: 63, oracle_steps: 46, min_clearance: 1.5023, buffer: 1.0}
    metrics: {closest_obstacle: 1.5298, average_visibility: 6.494, dispersion: 3.0448, characteristic_dimension: 5.0308, tortuosity: 1.0, score: 0.4526}
  - name: head_on-hard-008
    dim: 2
    family: head_on
    tier: hard
    step_limit: 60
    start: {position: [17.013, 40.418], heading: -0.405}
    target: {center: [37.063, 17.118], radius: 2.0}
    obstacles:
      - {center: [23.037, 26.488], radius: 2.0, velocity: [-0.652, 0.758]}
      - {center: [25.715, 24.705], radius: 2.0, velocity: [-0.652, 0.758]}
      - {center: [29.699, 19.416], radius: 2.0, velocity: [-0.652, 0.758]}
      - {center: [29.859, 32.359], radius: 2.0, velocity: [-0.652, 0.758]}
      - {center: [32.537, 30.575], radius: 2.0, velocity: [-0.652, 0.758]}
      - {center: [36.521, 25.287], radius: 2.0, velocity: [-0.652, 0.758]}
    oracle: {waypoints: [[17.013, 40.418], [37.063, 17.118]], planned_length: 30.7391, driven_length: 29.7731, optimal_time: 9.9244, step_limit: 60, oracle_steps: 40, min_clearance: 1.6393, buffer: 1.0}
    metrics: {closest_obstacle: 1.6545, average_visibility: 6.501, dispersion: 2.3387, characteristic_dimension: 4.7597, tortuosity: 1.0, score: 0.4351}
  - name: head_on-hard-009
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [39.924, 34.876], heading: 3.012}
    target: {center: [7.373, 41.317], radius: 2.0}
    obstacles:
      - {center: [26.734, 42.149], radius: 2.0, velocity: [0.981, -0.194]}
      - {center: [19.292, 43.341], radius: 2.0, velocity: [0.981, -0.194]}
      - {center: [15.204, 45.146], radius: 2.0, velocity: [0.981, -0.194]}
      - {center: [24.987, 33.32], radius: 2.0, velocity: [0.981, -0.194]}
      - {center: [17.545, 34.512], radius: 2.0, velocity: [0.981, -0.194]}
      - {center: [13.457, 36.317], radius: 2.0, velocity: [0.981, -0.194]}
    oracle: {waypoints: [[39.924, 34.876], [7.373, 41.317]], planned_length: 33.1821, driven_length: 31.3867, optimal_time: 10.4622, step_limit: 63, oracle_steps: 42, min_clearance: 1.7283, buffer: 1.0}
    metrics: {closest_obstacle: 1.7325, average_visibility: 6.5667, dispersion: 2.0896, characteristic_dimension: 5.1824, tortuosity: 1.0, score: 0.4165}
  - name: head_on-hard-010
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [7.812, 34.563], heading: 0.087}
    target: {center: [40.381, 25.483], radius: 2.0}
    obstacles:
      - {center: [22.616, 24.28], radius: 2.0, velocity: [-0.482, 0.134]}
      - {center: [26.107, 36.802], radius: 2.0, velocity: [-0.482, 0.134]}
    oracle: {waypoints: [[7.812, 34.563], [40.381, 25.483]], planned_length: 33.811, driven_length: 32.3092, optimal_time: 10.7697, step_limit: 65, oracle_steps: 33, min_clearance: 4.0462, buffer: 1.0}
    metrics: {closest_obstacle: 3.9329, average_visibility: 6.9253, dispersion: 1.0949, characteristic_dimension: 9.2248, tortuosity: 1.0, score: 0.2279}
  - name: head_on-hard-011
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [21.655, 37.646], heading: -1.452}
    target: {center: [11.976, 8.232], radius: 2.0}
    obstacles:
      - {center: [11.064, 22.573], radius: 2.0, velocity: [0.234, 0.712]}
      - {center: [9.671, 18.029], radius: 2.0, velocity: [0.234, 0.712]}
      - {center: [20.563, 19.447], radius: 2.0, velocity: [0.234, 0.712]}
      - {center: [19.17, 14.904], radius: 2.0, velocity: [0.234, 0.712]}
    oracle: {waypoints: [[21.655, 37.646], [11.976, 8.232]], planned_length: 30.9656, driven_length: 29.2155, optimal_time: 9.7385, step_limit: 59, oracle_steps: 30, min_clearance: 2.548, buffer: 1.0}
    metrics: {closest_obstacle: 2.6573, average_visibility: 6.6501, dispersion: 1.952, characteristic_dimension: 6.0435, tortuosity: 1.0, score: 0.3614}
  - name: head_on-hard-012
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [5.271, 19.7], heading: 0.726}
    target: {center: [30.322, 41.457], radius: 2.0}
    obstacles:
      - {center: [19.747, 26.509], radius: 2.0, velocity: [-0.566, -0.492]}
      - {center: [26.446, 31.346], radius: 2.0, velocity: [-0.566, -0.492]}
      - {center: [13.19, 34.059], radius: 2.0, velocity: [-0.566, -0.492]}
      - {center: [19.889, 38.896], radius: 2.0, velocity: [-0.566, -0.492]}
    oracle: {waypoints: [[5.271, 19.7], [30.322, 41.457]], planned_length: 33.1801, driven_length: 31.4954, optimal_time: 10.4985, step_limit: 63, oracle_steps: 32, min_clearance: 2.3381, buffer: 1.0}
    metrics: {closest_obstacle: 2.3631, average_visibility: 6.6651, dispersion: 2.6418, characteristic_dimension: 6.0779, tortuosity: 1.0, score: 0.3883}
  - name: head_on-hard-013
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [31.122, 42.072], heading: -1.167}
    target: {center: [35.808, 12.104], radius: 2.0}
    obstacles:
      - {center: [29.558, 27.727], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [30.665, 21.871], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [29.696, 19.313], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [38.45, 29.117], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [39.557, 23.261], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [38.588, 20.703], radius: 2.0, velocity: [-0.155, 0.988]}
    oracle: {waypoints: [[31.122, 42.072], [35.808, 12.104]], planned_length: 30.3322, driven_length: 28.7615, optimal_time: 9.5872, step_limit: 58, oracle_steps: 44, min_clearance: 1.578, buffer: 1.0}
    metrics: {closest_obstacle: 1.5828, average_visibility: 6.5919, dispersion: 1.7724, characteristic_dimension: 4.1016, tortuosity: 1.0, score: 0.4329}
  - name: head_on-hard-014
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [23.677, 37.991], heading: -2.338}
    target: {center: [6.903, 8.575], radius: 2.0}
    obstacles:
      - {center: [12.919, 28.267], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [8.187, 21.507], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [6.056, 16.168], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [20.738, 23.808], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [16.006, 17.048], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [13.874, 11.71], radius: 2.0, velocity: [0.495, 0.869]}
    oracle: {waypoints: [[23.677, 37.991], [6.903, 8.575]], planned_length: 33.8625, driven_length: 32.5566, optimal_time: 10.8522, step_limit: 66, oracle_steps: 43, min_clearance: 1.6912, buffer: 1.0}
    metrics: {closest_obstacle: 1.7056, average_visibility: 6.5373, dispersion: 2.5693, characteristic_dimension: 5.0947, tortuosity: 1.0, score: 0.4319}
  - name: head_on-hard-015
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [22.223, 12.797], heading: 1.615}
    target: {center: [6.73, 43.267], radius: 2.0}
    obstacles:
      - {center: [18.363, 28.507], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [16.79, 34.444], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [15.52, 36.816], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [10.341, 24.428], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [8.768, 30.364], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [7.497, 32.737], radius: 2.0, velocity: [0.453, -0.891]}
    oracle: {waypoints: [[22.223, 12.797], [6.73, 43.267]], planned_length: 34.1827, driven_length: 32.869, optimal_time: 10.9563, step_limit: 66, oracle_steps: 45, min_clearance: 1.6768, buffer: 1.0}
    metrics: {closest_obstacle: 1.6794, average_visibility: 6.5104, dispersion: 2.0725, characteristic_dimension: 5.0348, tortuosity: 1.0, score: 0.4223}
  - name: head_on-hard-016
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [25.652, 14.718], heading: 0.374}
    target: {center: [44.625, 38.351], radius: 2.0}
    obstacles:
      - {center: [39.422, 21.903], radius: 2.0, velocity: [-0.313, -0.39]}
      - {center: [29.285, 30.042], radius: 2.0, velocity: [-0.313, -0.39]}
    oracle: {waypoints: [[25.652, 14.718], [44.625, 38.351]], planned_length: 30.3067, driven_length: 29.0612, optimal_time: 9.6871, step_limit: 59, oracle_steps: 30, min_clearance: 4.2482, buffer: 1.0}
    metrics: {closest_obstacle: 4.2404, average_visibility: 6.9101, dispersion: 1.3984, characteristic_dimension: 9.181, tortuosity: 1.0, score: 0.2255}
  - name: head_on-hard-017
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [38.018, 34.403], heading: -2.37}
    target: {center: [9.795, 20.138], radius: 2.0}
    obstacles:
      - {center: [23.585, 33.429], radius: 2.0, velocity: [0.669, 0.338]}
      - {center: [16.756, 28.487], radius: 2.0, velocity: [0.669, 0.338]}
      - {center: [28.096, 24.504], radius: 2.0, velocity: [0.669, 0.338]}
      - {center: [21.267, 19.563], radius: 2.0, velocity: [0.669, 0.338]}
    oracle: {waypoints: [[38.018, 34.403], [9.795, 20.138]], planned_length: 31.6232, driven_length: 30.5804, optimal_time: 10.1935, step_limit: 62, oracle_steps: 32, min_clearance: 2.4806, buffer: 1.0}
    metrics: {closest_obstacle: 2.311, average_visibility: 6.6413, dispersion: 2.625, characteristic_dimension: 6.043, tortuosity: 1.0, score: 0.3911}
  - name: head_on-hard-018
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [37.083, 15.246], heading: 2.831}
    target: {center: [5.35, 20.253], radius: 2.0}
    obstacles:
      - {center: [22.176, 24.665], radius: 2.0, velocity: [0.494, -0.078]}
      - {center: [20.15, 11.824], radius: 2.0, velocity: [0.494, -0.078]}
    oracle: {waypoints: [[37.083, 15.246], [5.35, 20.253]], planned_length: 32.1256, driven_length: 30.4774, optimal_time: 10.1591, step_limit: 61, oracle_steps: 31, min_clearance: 3.9762, buffer: 1.0}
    metrics: {closest_obstacle: 4.0245, average_visibility: 6.9159, dispersion: 1.2769, characteristic_dimension: 9.413, tortuosity: 1.0, score: 0.2259}
  - name: head_on-hard-019
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [5.397, 18.531], heading: -0.003}
    target: {center: [35.259, 12.471], radius: 2.0}
    obstacles:
      - {center: [17.061, 11.332], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [24.134, 10.957], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [27.83, 9.357], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [18.851, 20.152], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [25.924, 19.777], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [29.62, 18.177], radius: 2.0, velocity: [-0.98, 0.199]}
    oracle: {waypoints: [[5.397, 18.531], [35.259, 12.471]], planned_length: 30.4707, driven_length: 28.927, optimal_time: 9.6423, step_limit: 58, oracle_steps: 44, min_clearance: 1.694, buffer: 1.0}
    metrics: {closest_obstacle: 1.6971, average_visibility: 6.5101, dispersion: 2.2276, characteristic_dimension: 5.2236, tortuosity: 1.0, score: 0.4221}
  - name: head_on-hard-020
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [36.189, 41.107], heading: -2.159}
    target: {center: [8.758, 20.321], radius: 2.0}
    obstacles:
      - {center: [18.89, 36.757], radius: 2.0, velocity: [0.399, 0.302]}
      - {center: [26.741, 26.396], radius: 2.0, velocity: [0.399, 0.302]}
    oracle: {waypoints: [[36.189, 41.107], [8.758, 20.321]], planned_length: 34.4168, driven_length: 33.3356, optimal_time: 11.1119, step_limit: 67, oracle_steps: 34, min_clearance: 3.9334, buffer: 1.0}
    metrics: {closest_obstacle: 4.0211, average_visibility: 6.9276, dispersion: 1.0791, characteristic_dimension: 9.3034, tortuosity: 1.0, score: 0.2228}
  - name: head_on-hard-021
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [32.938, 14.273], heading: 2.046}
    target: {center: [8.686, 34.996], radius: 2.0}
    obstacles:
      - {center: [19.259, 34.537], radius: 2.0, velocity: [0.38, -0.325]}
      - {center: [10.814, 24.654], radius: 2.0, velocity: [0.38, -0.325]}
    oracle: {waypoints: [[32.938, 14.273], [8.686, 34.996]], planned_length: 31.8999, driven_length: 30.2753, optimal_time: 10.0918, step_limit: 61, oracle_steps: 31, min_clearance: 4.4799, buffer: 1.0}
    metrics: {closest_obstacle: 4.4836, average_visibility: 6.9257, dispersion: 1.1938, characteristic_dimension: 9.1001, tortuosity: 1.0, score: 0.2126}
  - name: head_on-hard-022
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [26.042, 7.475], heading: 1.388}
    target: {center: [44.337, 33.978], radius: 2.0}
    obstacles:
      - {center: [37.915, 15.758], radius: 2.0, velocity: [-0.426, -0.617]}
      - {center: [43.692, 22.769], radius: 2.0, velocity: [-0.426, -0.617]}
      - {center: [29.685, 21.439], radius: 2.0, velocity: [-0.426, -0.617]}
      - {center: [35.463, 28.45], radius: 2.0, velocity: [-0.426, -0.617]}
    oracle: {waypoints: [[26.042, 7.475], [44.337, 33.978]], planned_length: 32.2043, driven_length: 30.5407, optimal_time: 10.1802, step_limit: 62, oracle_steps: 32, min_clearance: 1.9798, buffer: 1.0}
    metrics: {closest_obstacle: 2.1647, average_visibility: 6.649, dispersion: 2.7385, characteristic_dimension: 6.2658, tortuosity: 1.0, score: 0.3949}
  - name: head_on-hard-023
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [5.029, 6.918], heading: 0.79}
    target: {center: [35.374, 21.36], radius: 2.0}
    obstacles:
      - {center: [19.838, 8.002], radius: 2.0, velocity: [-0.677, -0.322]}
      - {center: [29.339, 12.699], radius: 2.0, velocity: [-0.677, -0.322]}
      - {center: [15.54, 17.032], radius: 2.0, velocity: [-0.677, -0.322]}
      - {center: [25.042, 21.729], radius: 2.0, velocity: [-0.677, -0.322]}
    oracle: {waypoints: [[5.029, 6.918], [35.374, 21.36]], planned_length: 33.6064, driven_length: 32.3236, optimal_time: 10.7745, step_limit: 65, oracle_steps: 33, min_clearance: 2.6578, buffer: 1.0}
    metrics: {closest_obstacle: 2.6165, average_visibility: 6.669, dispersion: 2.5588, characteristic_dimension: 6.0206, tortuosity: 1.0, score: 0.3779}
  - name: head_on-hard-024
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [40.429, 41.998], heading: -1.712}
    target: {center: [34.082, 6.954], radius: 2.0}
    obstacles:
      - {center: [34.333, 28.234], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [31.903, 23.795], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [30.565, 14.207], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [43.189, 26.63], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [40.759, 22.191], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [39.421, 12.603], radius: 2.0, velocity: [0.178, 0.984]}
    oracle: {waypoints: [[40.429, 41.998], [34.082, 6.954]], planned_length: 35.6141, driven_length: 34.3865, optimal_time: 11.4622, step_limit: 69, oracle_steps: 46, min_clearance: 1.5549, buffer: 1.0}
    metrics: {closest_obstacle: 1.5506, average_visibility: 6.4821, dispersion: 2.4861, characteristic_dimension: 4.8268, tortuosity: 1.0, score: 0.4419}
  - name: head_on-hard-025
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [41.025, 5.35], heading: 2.619}
    target: {center: [15.214, 25.971], radius: 2.0}
    obstacles:
      - {center: [29.605, 19.772], radius: 2.0, velocity: [0.586, -0.468]}
      - {center: [23.445, 25.303], radius: 2.0, velocity: [0.586, -0.468]}
      - {center: [23.363, 11.959], radius: 2.0, velocity: [0.586, -0.468]}
      - {center: [17.203, 17.49], radius: 2.0, velocity: [0.586, -0.468]}
    oracle: {waypoints: [[41.025, 5.35], [15.214, 25.971]], planned_length: 33.0368, driven_length: 31.479, optimal_time: 10.493, step_limit: 63, oracle_steps: 32, min_clearance: 2.1033, buffer: 1.0}
    metrics: {closest_obstacle: 2.1424, average_visibility: 6.6534, dispersion: 2.6418, characteristic_dimension: 6.0965, tortuosity: 1.0, score: 0.3963}
  - name: head_on-hard-026
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [35.332, 27.0], heading: -2.688}
    target: {center: [8.482, 5.013], radius: 2.0}
    obstacles:
      - {center: [17.839, 19.559], radius: 2.0, velocity: [0.58, 0.475]}
      - {center: [15.115, 15.876], radius: 2.0, velocity: [0.58, 0.475]}
      - {center: [24.175, 11.822], radius: 2.0, velocity: [0.58, 0.475]}
      - {center: [21.45, 8.139], radius: 2.0, velocity: [0.58, 0.475]}
    oracle: {waypoints: [[35.332, 27.0], [8.482, 5.013]], planned_length: 34.7038, driven_length: 33.4286, optimal_time: 11.1429, step_limit: 67, oracle_steps: 34, min_clearance: 2.037, buffer: 1.0}
    metrics: {closest_obstacle: 2.2034, average_visibility: 6.6624, dispersion: 1.8571, characteristic_dimension: 5.9545, tortuosity: 1.0, score: 0.3768}
  - name: head_on-hard-027
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [13.755, 7.012], heading: 1.316}
    target: {center: [19.742, 42.412], radius: 2.0}
    obstacles:
      - {center: [21.183, 24.755], radius: 2.0, velocity: [-0.125, -0.74]}
      - {center: [23.157, 33.086], radius: 2.0, velocity: [-0.125, -0.74]}
      - {center: [11.323, 26.423], radius: 2.0, velocity: [-0.125, -0.74]}
      - {center: [13.297, 34.753], radius: 2.0, velocity: [-0.125, -0.74]}
    oracle: {waypoints: [[13.755, 7.012], [19.742, 42.412]], planned_length: 35.9027, driven_length: 34.497, optimal_time: 11.499, step_limit: 69, oracle_steps: 35, min_clearance: 2.3772, buffer: 1.0}
    metrics: {closest_obstacle: 2.3663, average_visibility: 6.6934, dispersion: 2.3448, characteristic_dimension: 6.2289, tortuosity: 1.0, score: 0.3772}
  - name: head_on-hard-028
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [8.046, 23.792], heading: 0.737}
    target: {center: [32.624, 44.905], radius: 2.0}
    obstacles:
      - {center: [25.391, 29.994], radius: 2.0, velocity: [-0.379, -0.326]}
      - {center: [16.92, 39.856], radius: 2.0, velocity: [-0.379, -0.326]}
    oracle: {waypoints: [[8.046, 23.792], [32.624, 44.905]], planned_length: 32.4012, driven_length: 30.4956, optimal_time: 10.1652, step_limit: 61, oracle_steps: 31, min_clearance: 4.4082, buffer: 1.0}
    metrics: {closest_obstacle: 4.4007, average_visibility: 6.9143, dispersion: 1.3435, characteristic_dimension: 9.0864, tortuosity: 1.0, score: 0.2199}
  - name: head_on-hard-029
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [8.279, 27.63], heading: 0.626}
    target: {center: [36.854, 43.146], radius: 2.0}
    obstacles:
      - {center: [25.822, 30.657], radius: 2.0, velocity: [-0.659, -0.358]}
      - {center: [30.599, 33.634], radius: 2.0, velocity: [-0.659, -0.358]}
      - {center: [21.05, 39.445], radius: 2.0, velocity: [-0.659, -0.358]}
      - {center: [25.828, 42.422], radius: 2.0, velocity: [-0.659, -0.358]}
    oracle: {waypoints: [[8.279, 27.63], [36.854, 43.146]], planned_length: 32.5158, driven_length: 31.4889, optimal_time: 10.4963, step_limit: 63, oracle_steps: 32, min_clearance: 2.366, buffer: 1.0}
    metrics: {closest_obstacle: 2.2916, average_visibility: 6.659, dispersion: 2.197, characteristic_dimension: 6.0838, tortuosity: 1.0, score: 0.3798}
  - name: head_on-hard-030
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [33.518, 42.09], heading: -2.377}
    target: {center: [11.321, 17.694], radius: 2.0}
    obstacles:
      - {center: [19.622, 33.901], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [16.808, 29.614], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [13.378, 27.769], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [26.278, 27.844], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [23.464, 23.557], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [20.035, 21.712], radius: 2.0, velocity: [0.673, 0.74]}
    oracle: {waypoints: [[33.518, 42.09], [11.321, 17.694]], planned_length: 32.9829, driven_length: 31.7018, optimal_time: 10.5673, step_limit: 64, oracle_steps: 43, min_clearance: 1.7373, buffer: 1.0}
    metrics: {closest_obstacle: 1.74, average_visibility: 6.6146, dispersion: 1.5489, characteristic_dimension: 4.5909, tortuosity: 1.0, score: 0.4121}
  - name: head_on-hard-031
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [43.938, 9.855], heading: 1.901}
    target: {center: [20.487, 34.488], radius: 2.0}
    obstacles:
      - {center: [35.454, 26.587], radius: 2.0, velocity: [0.517, -0.543]}
      - {center: [30.932, 31.524], radius: 2.0, velocity: [0.517, -0.543]}
      - {center: [28.212, 19.692], radius: 2.0, velocity: [0.517, -0.543]}
      - {center: [23.689, 24.629], radius: 2.0, velocity: [0.517, -0.543]}
    oracle: {waypoints: [[43.938, 9.855], [20.487, 34.488]], planned_length: 34.0108, driven_length: 32.2236, optimal_time: 10.7412, step_limit: 65, oracle_steps: 33, min_clearance: 2.5427, buffer: 1.0}
    metrics: {closest_obstacle: 2.4793, average_visibility: 6.6773, dispersion: 2.4203, characteristic_dimension: 6.0051, tortuosity: 1.0, score: 0.3795}
  - name: head_on-hard-032
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [9.536, 8.714], heading: 1.772}
    target: {center: [8.079, 43.369], radius: 2.0}
    obstacles:
      - {center: [13.088, 25.219], radius: 2.0, velocity: [0.042, -0.999]}
      - {center: [12.958, 31.05], radius: 2.0, velocity: [0.042, -0.999]}
      - {center: [12.086, 34.525], radius: 2.0, velocity: [0.042, -0.999]}
      - {center: [4.095, 24.841], radius: 2.0, velocity: [0.042, -0.999]}
      - {center: [3.966, 30.672], radius: 2.0, velocity: [0.042, -0.999]}
      - {center: [3.094, 34.147], radius: 2.0, velocity: [0.042, -0.999]}
    oracle: {waypoints: [[9.536, 8.714], [8.079, 43.369]], planned_length: 34.6856, driven_length: 33.1712, optimal_time: 11.0571, step_limit: 67, oracle_steps: 44, min_clearance: 1.6225, buffer: 1.0}
    metrics: {closest_obstacle: 1.6379, average_visibility: 6.6373, dispersion: 1.6429, characteristic_dimension: 5.0104, tortuosity: 1.0, score: 0.4099}
  - name: head_on-hard-033
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [14.143, 30.052], heading: -0.566}
    target: {center: [39.536, 10.064], radius: 2.0}
    obstacles:
      - {center: [25.725, 12.073], radius: 2.0, velocity: [-0.393, 0.309]}
      - {center: [33.766, 22.288], radius: 2.0, velocity: [-0.393, 0.309]}
    oracle: {waypoints: [[14.143, 30.052], [39.536, 10.064]], planned_length: 32.316, driven_length: 30.4969, optimal_time: 10.1656, step_limit: 61, oracle_steps: 31, min_clearance: 3.949, buffer: 1.0}
    metrics: {closest_obstacle: 4.037, average_visibility: 6.925, dispersion: 1.1603, characteristic_dimension: 9.2269, tortuosity: 1.0, score: 0.2257}
  - name: head_on-hard-034
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [22.103, 6.011], heading: 2.019}
    target: {center: [8.801, 39.219], radius: 2.0}
    obstacles:
      - {center: [21.271, 28.221], radius: 2.0, velocity: [0.186, -0.464]}
      - {center: [9.203, 23.387], radius: 2.0, velocity: [0.186, -0.464]}
    oracle: {waypoints: [[22.103, 6.011], [8.801, 39.219]], planned_length: 35.7731, driven_length: 34.4967, optimal_time: 11.4989, step_limit: 69, oracle_steps: 35, min_clearance: 3.4491, buffer: 1.0}
    metrics: {closest_obstacle: 3.5129, average_visibility: 6.9207, dispersion: 1.0621, characteristic_dimension: 9.0024, tortuosity: 1.0, score: 0.2465}
  - name: head_on-hard-035
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [26.259, 36.937], heading: -1.74}
    target: {center: [17.584, 7.717], radius: 2.0}
    obstacles:
      - {center: [16.554, 24.904], radius: 2.0, velocity: [0.213, 0.719]}
      - {center: [14.991, 17.342], radius: 2.0, velocity: [0.213, 0.719]}
      - {center: [26.14, 22.058], radius: 2.0, velocity: [0.213, 0.719]}
      - {center: [24.577, 14.496], radius: 2.0, velocity: [0.213, 0.719]}
    oracle: {waypoints: [[26.259, 36.937], [17.584, 7.717]], planned_length: 30.4806, driven_length: 28.8834, optimal_time: 9.6278, step_limit: 58, oracle_steps: 34, min_clearance: 2.1747, buffer: 1.0}
    metrics: {closest_obstacle: 2.1179, average_visibility: 6.6308, dispersion: 2.6341, characteristic_dimension: 6.0831, tortuosity: 1.0, score: 0.3979}
  - name: head_on-hard-036
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [7.301, 34.945], heading: -1.221}
    target: {center: [25.347, 5.603], radius: 2.0}
    obstacles:
      - {center: [10.715, 21.589], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [13.87, 14.476], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [16.362, 10.1], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [18.382, 26.304], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [21.536, 19.191], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [24.028, 14.815], radius: 2.0, velocity: [-0.524, 0.852]}
    oracle: {waypoints: [[7.301, 34.945], [25.347, 5.603]], planned_length: 34.4472, driven_length: 33.4865, optimal_time: 11.1622, step_limit: 67, oracle_steps: 56, min_clearance: 1.7082, buffer: 1.0}
    metrics: {closest_obstacle: 1.7063, average_visibility: 6.6266, dispersion: 1.8417, characteristic_dimension: 5.202, tortuosity: 1.0, score: 0.4092}
  - name: head_on-hard-037
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [8.786, 24.38], heading: 0.236}
    target: {center: [39.89, 17.362], radius: 2.0}
    obstacles:
      - {center: [27.835, 13.613], radius: 2.0, velocity: [-0.488, 0.11]}
      - {center: [30.697, 26.294], radius: 2.0, velocity: [-0.488, 0.11]}
    oracle: {waypoints: [[8.786, 24.38], [39.89, 17.362]], planned_length: 31.8859, driven_length: 30.1847, optimal_time: 10.0616, step_limit: 61, oracle_steps: 31, min_clearance: 4.4496, buffer: 1.0}
    metrics: {closest_obstacle: 4.3159, average_visibility: 6.9239, dispersion: 1.1473, characteristic_dimension: 9.5195, tortuosity: 1.0, score: 0.2099}
  - name: head_on-hard-038
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [42.266, 12.132], heading: 1.522}
    target: {center: [34.362, 44.833], radius: 2.0}
    obstacles:
      - {center: [44.582, 28.607], radius: 2.0, velocity: [0.117, -0.486]}
      - {center: [31.946, 25.553], radius: 2.0, velocity: [0.117, -0.486]}
    oracle: {waypoints: [[42.266, 12.132], [34.362, 44.833]], planned_length: 33.6427, driven_length: 32.3839, optimal_time: 10.7946, step_limit: 65, oracle_steps: 33, min_clearance: 4.131, buffer: 1.0}
    metrics: {closest_obstacle: 4.1189, average_visibility: 6.9197, dispersion: 1.1912, characteristic_dimension: 9.3905, tortuosity: 1.0, score: 0.2207}
  - name: head_on-hard-039
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [30.971, 8.553], heading: 2.016}
    target: {center: [10.244, 34.28], radius: 2.0}
    obstacles:
      - {center: [26.094, 24.508], radius: 2.0, velocity: [0.314, -0.389]}
      - {center: [15.97, 16.352], radius: 2.0, velocity: [0.314, -0.389]}
    oracle: {waypoints: [[30.971, 8.553], [10.244, 34.28]], planned_length: 33.0377, driven_length: 31.4285, optimal_time: 10.4762, step_limit: 63, oracle_steps: 32, min_clearance: 4.2524, buffer: 1.0}
    metrics: {closest_obstacle: 4.2153, average_visibility: 6.9273, dispersion: 1.1343, characteristic_dimension: 9.1811, tortuosity: 1.0, score: 0.2193}
  - name: head_on-hard-040
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [15.051, 28.518], heading: -0.755}
    target: {center: [43.789, 9.43], radius: 2.0}
    obstacles:
      - {center: [27.477, 14.862], radius: 2.0, velocity: [-0.625, 0.415]}
      - {center: [32.597, 10.148], radius: 2.0, velocity: [-0.625, 0.415]}
      - {center: [33.01, 23.192], radius: 2.0, velocity: [-0.625, 0.415]}
      - {center: [38.13, 18.478], radius: 2.0, velocity: [-0.625, 0.415]}
    oracle: {waypoints: [[15.051, 28.518], [43.789, 9.43]], planned_length: 34.4996, driven_length: 33.4704, optimal_time: 11.1568, step_limit: 67, oracle_steps: 34, min_clearance: 2.5137, buffer: 1.0}
    metrics: {closest_obstacle: 2.4137, average_visibility: 6.6711, dispersion: 2.518, characteristic_dimension: 6.3251, tortuosity: 1.0, score: 0.3787}
  - name: head_on-hard-041
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [34.003, 5.607], heading: 2.334}
    target: {center: [24.833, 37.237], radius: 2.0}
    obstacles:
      - {center: [33.998, 23.93], radius: 2.0, velocity: [0.209, -0.72]}
      - {center: [30.844, 31.001], radius: 2.0, velocity: [0.209, -0.72]}
      - {center: [24.393, 21.146], radius: 2.0, velocity: [0.209, -0.72]}
      - {center: [21.24, 28.217], radius: 2.0, velocity: [0.209, -0.72]}
    oracle: {waypoints: [[34.003, 5.607], [24.833, 37.237]], planned_length: 32.9324, driven_length: 31.3474, optimal_time: 10.4491, step_limit: 63, oracle_steps: 33, min_clearance: 2.0638, buffer: 1.0}
    metrics: {closest_obstacle: 2.0398, average_visibility: 6.6637, dispersion: 2.5564, characteristic_dimension: 6.0974, tortuosity: 1.0, score: 0.3976}
  - name: head_on-hard-042
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [11.524, 15.483], heading: 0.512}
    target: {center: [42.573, 18.3], radius: 2.0}
    obstacles:
      - {center: [29.907, 10.38], radius: 2.0, velocity: [-0.498, -0.045]}
      - {center: [28.732, 23.326], radius: 2.0, velocity: [-0.498, -0.045]}
    oracle: {waypoints: [[11.524, 15.483], [42.573, 18.3]], planned_length: 31.1765, driven_length: 30.2353, optimal_time: 10.0784, step_limit: 61, oracle_steps: 31, min_clearance: 4.0617, buffer: 1.0}
    metrics: {closest_obstacle: 4.2586, average_visibility: 6.922, dispersion: 1.2063, characteristic_dimension: 9.128, tortuosity: 1.0, score: 0.2207}
  - name: head_on-hard-043
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [5.585, 30.062], heading: 0.671}
    target: {center: [38.658, 37.506], radius: 2.0}
    obstacles:
      - {center: [23.241, 26.724], radius: 2.0, velocity: [-0.488, -0.11]}
      - {center: [20.386, 39.407], radius: 2.0, velocity: [-0.488, -0.11]}
    oracle: {waypoints: [[5.585, 30.062], [38.658, 37.506]], planned_length: 33.9004, driven_length: 32.1992, optimal_time: 10.7331, step_limit: 65, oracle_steps: 33, min_clearance: 3.7185, buffer: 1.0}
    metrics: {closest_obstacle: 3.8658, average_visibility: 6.922, dispersion: 1.1971, characteristic_dimension: 9.4856, tortuosity: 1.0, score: 0.2282}
  - name: head_on-hard-044
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [14.94, 28.516], heading: 0.735}
    target: {center: [44.997, 36.364], radius: 2.0}
    obstacles:
      - {center: [29.241, 27.48], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [33.635, 27.83], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [37.996, 30.789], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [26.968, 36.188], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [31.362, 36.539], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [35.723, 39.497], radius: 2.0, velocity: [-0.968, -0.253]}
    oracle: {waypoints: [[14.94, 28.516], [44.997, 36.364]], planned_length: 31.0647, driven_length: 29.4965, optimal_time: 9.8322, step_limit: 59, oracle_steps: 45, min_clearance: 1.5676, buffer: 1.0}
    metrics: {closest_obstacle: 1.6116, average_visibility: 6.5145, dispersion: 1.9683, characteristic_dimension: 4.8074, tortuosity: 1.0, score: 0.4262}
  - name: head_on-hard-045
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [43.264, 37.434], heading: 2.976}
    target: {center: [9.35, 30.977], radius: 2.0}
    obstacles:
      - {center: [28.35, 39.605], radius: 2.0, velocity: [0.737, 0.14]}
      - {center: [20.088, 38.808], radius: 2.0, velocity: [0.737, 0.14]}
      - {center: [30.22, 29.782], radius: 2.0, velocity: [0.737, 0.14]}
      - {center: [21.958, 28.985], radius: 2.0, velocity: [0.737, 0.14]}
    oracle: {waypoints: [[43.264, 37.434], [9.35, 30.977]], planned_length: 34.5232, driven_length: 33.3144, optimal_time: 11.1048, step_limit: 67, oracle_steps: 34, min_clearance: 2.5019, buffer: 1.0}
    metrics: {closest_obstacle: 2.3177, average_visibility: 6.6789, dispersion: 2.4857, characteristic_dimension: 6.2914, tortuosity: 1.0, score: 0.3817}
  - name: head_on-hard-046
    dim: 2
    family: head_on
    tier: hard
    step_limit: 68
    start: {position: [41.539, 12.265], heading: 2.879}
    target: {center: [7.203, 7.672], radius: 2.0}
    obstacles:
      - {center: [27.091, 16.317], radius: 2.0, velocity: [0.743, 0.099]}
      - {center: [14.827, 13.536], radius: 2.0, velocity: [0.743, 0.099]}
      - {center: [28.417, 6.406], radius: 2.0, velocity: [0.743, 0.099]}
      - {center: [16.153, 3.625], radius: 2.0, velocity: [0.743, 0.099]}
    oracle: {waypoints: [[41.539, 12.265], [7.203, 7.672]], planned_length: 34.6418, driven_length: 33.5764, optimal_time: 11.1921, step_limit: 68, oracle_steps: 38, min_clearance: 1.9591, buffer: 1.0}
    metrics: {closest_obstacle: 2.0743, average_visibility: 6.6892, dispersion: 2.2857, characteristic_dimension: 6.1846, tortuosity: 1.0, score: 0.3872}
  - name: head_on-hard-047
    dim: 2
    family: head_on
    tier: hard
    step_limit: 57
    start: {position: [18.201, 5.019], heading: 0.726}
    target: {center: [40.003, 25.829], radius: 2.0}
    obstacles:
      - {center: [33.201, 11.581], radius: 2.0, velocity: [-0.543, -0.518]}
      - {center: [36.828, 15.619], radius: 2.0, velocity: [-0.543, -0.518]}
      - {center: [26.296, 18.815], radius: 2.0, velocity: [-0.543, -0.518]}
      - {center: [29.924, 22.853], radius: 2.0, velocity: [-0.543, -0.518]}
    oracle: {waypoints: [[18.201, 5.019], [40.003, 25.829]], planned_length: 30.1394, driven_length: 28.4958, optimal_time: 9.4986, step_limit: 57, oracle_steps: 29, min_clearance: 2.3439, buffer: 1.0}
    metrics: {closest_obstacle: 2.4014, average_visibility: 6.6247, dispersion: 2.459, characteristic_dimension: 6.0273, tortuosity: 1.0, score: 0.3844}
  - name: head_on-hard-048
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [41.338, 19.66], heading: 3.007}
    target: {center: [7.886, 16.285], radius: 2.0}
    obstacles:
      - {center: [25.594, 21.792], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [22.337, 22.88], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [16.777, 20.846], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [26.498, 12.837], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [23.24, 13.926], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [17.681, 11.892], radius: 2.0, velocity: [0.995, 0.1]}
    oracle: {waypoints: [[41.338, 19.66], [7.886, 16.285]], planned_length: 33.6218, driven_length: 32.2495, optimal_time: 10.7498, step_limit: 65, oracle_steps: 52, min_clearance: 1.6374, buffer: 1.0}
    metrics: {closest_obstacle: 1.6414, average_visibility: 6.633, dispersion: 1.5, characteristic_dimension: 4.2802, tortuosity: 1.0, score: 0.4196}
  - name: head_on-hard-049
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [11.468, 27.58], heading: -0.425}
    target: {center: [35.567, 7.507], radius: 2.0}
    obstacles:
      - {center: [22.234, 11.094], radius: 2.0, velocity: [-0.384, 0.32]}
      - {center: [30.554, 21.083], radius: 2.0, velocity: [-0.384, 0.32]}
    oracle: {waypoints: [[11.468, 27.58], [35.567, 7.507]], planned_length: 31.3638, driven_length: 30.3982, optimal_time: 10.1327, step_limit: 61, oracle_steps: 31, min_clearance: 3.9343, buffer: 1.0}
    metrics: {closest_obstacle: 3.7772, average_visibility: 6.9187, dispersion: 1.1969, characteristic_dimension: 9.1423, tortuosity: 1.0, score: 0.2378}
