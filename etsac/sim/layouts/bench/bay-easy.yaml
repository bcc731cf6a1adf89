layouts:
  - name: bay-easy-000
    dim: 2
    family: bay
    tier: easy
    step_limit: 86
    start: {position: [36.055, 37.49], heading: -1.828}
    target: {center: [19.91, 19.249], radius: 2.0}
    obstacles:
      - {center: [18.271, 28.713], radius: 1.5}
      - {center: [17.277, 27.59], radius: 1.5}
      - {center: [16.282, 26.467], radius: 1.5}
      - {center: [15.288, 25.344], radius: 1.5}
      - {center: [14.294, 24.22], radius: 1.5}
      - {center: [29.503, 18.771], radius: 1.5}
      - {center: [28.508, 17.648], radius: 1.5}
      - {center: [27.514, 16.525], radius: 1.5}
      - {center: [26.52, 15.402], radius: 1.5}
      - {center: [25.526, 14.278], radius: 1.5}
      - {center: [18.271, 28.713], radius: 1.5}
      - {center: [19.394, 27.719], radius: 1.5}
      - {center: [20.517, 26.725], radius: 1.5}
      - {center: [21.64, 25.731], radius: 1.5}
      - {center: [22.764, 24.736], radius: 1.5}
      - {center: [23.887, 23.742], radius: 1.5}
      - {center: [25.01, 22.748], radius: 1.5}
      - {center: [26.133, 21.754], radius: 1.5}
      - {center: [27.256, 20.76], radius: 1.5}
      - {center: [28.379, 19.765], radius: 1.5}
      - {center: [29.503, 18.771], radius: 1.5}
    oracle: {waypoints: [[36.055, 37.49], [33.375, 16.875], [27.625, 10.625], [25.375, 10.125], [23.625, 10.625], [21.625, 12.375], [19.91, 19.249]], planned_length: 43.1483, driven_length: 42.5125, optimal_time: 14.1708, step_limit: 86, oracle_steps: 44, min_clearance: 2.151, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.5664, dispersion: 1.5517, characteristic_dimension: 9.5114, tortuosity: 1.7713, score: 0.3835}
  - name: bay-easy-001
    dim: 2
    family: bay
    tier: easy
    step_limit: 84
    start: {position: [39.977, 22.246], heading: 2.946}
    target: {center: [18.289, 29.521], radius: 2.0}
    obstacles:
      - {center: [26.362, 34.724], radius: 1.5}
      - {center: [24.94, 35.201], radius: 1.5}
      - {center: [23.518, 35.678], radius: 1.5}
      - {center: [22.096, 36.155], radius: 1.5}
      - {center: [20.674, 36.632], radius: 1.5}
      - {center: [21.592, 20.503], radius: 1.5}
      - {center: [20.17, 20.98], radius: 1.5}
      - {center: [18.748, 21.457], radius: 1.5}
      - {center: [17.325, 21.934], radius: 1.5}
      - {center: [15.903, 22.411], radius: 1.5}
      - {center: [26.362, 34.724], radius: 1.5}
      - {center: [25.885, 33.302], radius: 1.5}
      - {center: [25.408, 31.88], radius: 1.5}
      - {center: [24.931, 30.458], radius: 1.5}
      - {center: [24.454, 29.035], radius: 1.5}
      - {center: [23.977, 27.613], radius: 1.5}
      - {center: [23.5, 26.191], radius: 1.5}
      - {center: [23.023, 24.769], radius: 1.5}
      - {center: [22.546, 23.347], radius: 1.5}
      - {center: [22.069, 21.925], radius: 1.5}
      - {center: [21.592, 20.503], radius: 1.5}
    oracle: {waypoints: [[39.977, 22.246], [29.625, 37.125], [28.375, 38.375], [20.625, 40.875], [18.375, 40.125], [16.875, 38.375], [16.625, 36.625], [16.875, 34.875], [18.289, 29.521]], planned_length: 41.7866, driven_length: 41.5352, optimal_time: 13.8451, step_limit: 84, oracle_steps: 44, min_clearance: 2.1475, buffer: 1.0}
    metrics: {closest_obstacle: 2.5059, average_visibility: 6.5395, dispersion: 1.5976, characteristic_dimension: 9.5072, tortuosity: 1.8267, score: 0.3887}
  - name: bay-easy-002
    dim: 2
    family: bay
    tier: easy
    step_limit: 125
    start: {position: [40.114, 30.697], heading: -2.788}
    target: {center: [17.383, 23.555], radius: 2.0}
    obstacles:
      - {center: [21.458, 30.601], radius: 1.5}
      - {center: [20.027, 30.151], radius: 1.5}
      - {center: [18.596, 29.701], radius: 1.5}
      - {center: [17.165, 29.252], radius: 1.5}
      - {center: [15.734, 28.802], radius: 1.5}
      - {center: [14.303, 28.353], radius: 1.5}
      - {center: [12.872, 27.903], radius: 1.5}
      - {center: [11.441, 27.453], radius: 1.5}
      - {center: [10.01, 27.004], radius: 1.5}
      - {center: [24.755, 20.106], radius: 1.5}
      - {center: [23.324, 19.657], radius: 1.5}
      - {center: [21.893, 19.207], radius: 1.5}
      - {center: [20.462, 18.758], radius: 1.5}
      - {center: [19.031, 18.308], radius: 1.5}
      - {center: [17.6, 17.858], radius: 1.5}
      - {center: [16.169, 17.409], radius: 1.5}
      - {center: [14.738, 16.959], radius: 1.5}
      - {center: [13.307, 16.51], radius: 1.5}
      - {center: [18.461, 40.141], radius: 1.5}
      - {center: [18.904, 38.732], radius: 1.5}
      - {center: [19.346, 37.324], radius: 1.5}
      - {center: [19.789, 35.916], radius: 1.5}
      - {center: [20.231, 34.508], radius: 1.5}
      - {center: [20.673, 33.099], radius: 1.5}
      - {center: [21.116, 31.691], radius: 1.5}
      - {center: [21.558, 30.283], radius: 1.5}
      - {center: [22.001, 28.874], radius: 1.5}
      - {center: [22.443, 27.466], radius: 1.5}
      - {center: [22.886, 26.058], radius: 1.5}
      - {center: [23.328, 24.649], radius: 1.5}
      - {center: [23.771, 23.241], radius: 1.5}
      - {center: [24.213, 21.833], radius: 1.5}
      - {center: [24.656, 20.424], radius: 1.5}
      - {center: [25.098, 19.016], radius: 1.5}
      - {center: [25.54, 17.608], radius: 1.5}
      - {center: [25.983, 16.199], radius: 1.5}
      - {center: [26.425, 14.791], radius: 1.5}
      - {center: [26.868, 13.383], radius: 1.5}
      - {center: [27.31, 11.974], radius: 1.5}
      - {center: [27.753, 10.566], radius: 1.5}
    oracle: {waypoints: [[40.114, 30.697], [19.875, 44.125], [18.125, 44.375], [15.875, 43.375], [14.625, 41.875], [6.125, 28.375], [5.875, 26.125], [6.875, 24.375], [8.375, 23.125], [10.875, 22.875], [17.383, 23.555]], planned_length: 61.7119, driven_length: 62.3009, optimal_time: 20.767, step_limit: 125, oracle_steps: 65, min_clearance: 2.6518, buffer: 1.0}
    metrics: {closest_obstacle: 2.5056, average_visibility: 6.5554, dispersion: 2.1774, characteristic_dimension: 8.118, tortuosity: 2.59, score: 0.4603}
  - name: bay-easy-003
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [40.688, 19.646], heading: -2.9}
    target: {center: [15.871, 22.799], radius: 2.0}
    obstacles:
      - {center: [22.768, 29.483], radius: 1.5}
      - {center: [21.28, 29.672], radius: 1.5}
      - {center: [19.792, 29.862], radius: 1.5}
      - {center: [18.304, 30.051], radius: 1.5}
      - {center: [16.816, 30.24], radius: 1.5}
      - {center: [20.878, 14.603], radius: 1.5}
      - {center: [19.39, 14.792], radius: 1.5}
      - {center: [17.902, 14.981], radius: 1.5}
      - {center: [16.414, 15.17], radius: 1.5}
      - {center: [14.926, 15.359], radius: 1.5}
      - {center: [22.768, 29.483], radius: 1.5}
      - {center: [22.579, 27.995], radius: 1.5}
      - {center: [22.39, 26.507], radius: 1.5}
      - {center: [22.201, 25.019], radius: 1.5}
      - {center: [22.012, 23.531], radius: 1.5}
      - {center: [21.823, 22.043], radius: 1.5}
      - {center: [21.634, 20.555], radius: 1.5}
      - {center: [21.445, 19.067], radius: 1.5}
      - {center: [21.256, 17.579], radius: 1.5}
      - {center: [21.067, 16.091], radius: 1.5}
      - {center: [20.878, 14.603], radius: 1.5}
    oracle: {waypoints: [[40.688, 19.646], [24.375, 33.375], [16.125, 34.375], [14.125, 33.375], [12.875, 31.625], [12.625, 29.625], [15.871, 22.799]], planned_length: 43.5924, driven_length: 44.0955, optimal_time: 14.6985, step_limit: 89, oracle_steps: 47, min_clearance: 2.1589, buffer: 1.0}
    metrics: {closest_obstacle: 2.5076, average_visibility: 6.5635, dispersion: 1.5114, characteristic_dimension: 9.5145, tortuosity: 1.7425, score: 0.3804}
  - name: bay-easy-004
    dim: 2
    family: bay
    tier: easy
    step_limit: 83
    start: {position: [23.349, 6.859], heading: 1.994}
    target: {center: [20.279, 29.529], radius: 2.0}
    obstacles:
      - {center: [28.516, 24.59], radius: 1.5}
      - {center: [28.315, 26.076], radius: 1.5}
      - {center: [28.113, 27.563], radius: 1.5}
      - {center: [27.912, 29.049], radius: 1.5}
      - {center: [27.711, 30.536], radius: 1.5}
      - {center: [13.652, 22.577], radius: 1.5}
      - {center: [13.45, 24.063], radius: 1.5}
      - {center: [13.249, 25.55], radius: 1.5}
      - {center: [13.048, 27.036], radius: 1.5}
      - {center: [12.846, 28.523], radius: 1.5}
      - {center: [28.516, 24.59], radius: 1.5}
      - {center: [27.03, 24.389], radius: 1.5}
      - {center: [25.543, 24.187], radius: 1.5}
      - {center: [24.057, 23.986], radius: 1.5}
      - {center: [22.57, 23.785], radius: 1.5}
      - {center: [21.084, 23.583], radius: 1.5}
      - {center: [19.597, 23.382], radius: 1.5}
      - {center: [18.111, 23.181], radius: 1.5}
      - {center: [16.625, 22.979], radius: 1.5}
      - {center: [15.138, 22.778], radius: 1.5}
      - {center: [13.652, 22.577], radius: 1.5}
    oracle: {waypoints: [[23.349, 6.859], [10.125, 20.375], [9.625, 21.875], [8.625, 28.875], [9.625, 31.125], [11.125, 32.375], [13.625, 32.625], [20.279, 29.529]], planned_length: 41.8276, driven_length: 41.4902, optimal_time: 13.8301, step_limit: 83, oracle_steps: 43, min_clearance: 2.2657, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5442, dispersion: 1.5976, characteristic_dimension: 9.501, tortuosity: 1.8284, score: 0.389}
  - name: bay-easy-005
    dim: 2
    family: bay
    tier: easy
    step_limit: 126
    start: {position: [10.251, 28.006], heading: -0.377}
    target: {center: [34.479, 26.688], radius: 2.0}
    obstacles:
      - {center: [28.19, 21.522], radius: 1.5}
      - {center: [29.687, 21.441], radius: 1.5}
      - {center: [31.185, 21.359], radius: 1.5}
      - {center: [32.683, 21.278], radius: 1.5}
      - {center: [34.181, 21.196], radius: 1.5}
      - {center: [35.679, 21.115], radius: 1.5}
      - {center: [37.176, 21.033], radius: 1.5}
      - {center: [38.674, 20.952], radius: 1.5}
      - {center: [40.172, 20.87], radius: 1.5}
      - {center: [28.787, 32.506], radius: 1.5}
      - {center: [30.285, 32.424], radius: 1.5}
      - {center: [31.783, 32.343], radius: 1.5}
      - {center: [33.28, 32.261], radius: 1.5}
      - {center: [34.778, 32.18], radius: 1.5}
      - {center: [36.276, 32.098], radius: 1.5}
      - {center: [37.774, 32.017], radius: 1.5}
      - {center: [39.271, 31.936], radius: 1.5}
      - {center: [40.769, 31.854], radius: 1.5}
      - {center: [27.647, 11.537], radius: 1.5}
      - {center: [27.727, 13.011], radius: 1.5}
      - {center: [27.807, 14.485], radius: 1.5}
      - {center: [27.887, 15.959], radius: 1.5}
      - {center: [27.967, 17.433], radius: 1.5}
      - {center: [28.047, 18.907], radius: 1.5}
      - {center: [28.128, 20.381], radius: 1.5}
      - {center: [28.208, 21.855], radius: 1.5}
      - {center: [28.288, 23.329], radius: 1.5}
      - {center: [28.368, 24.803], radius: 1.5}
      - {center: [28.448, 26.277], radius: 1.5}
      - {center: [28.528, 27.751], radius: 1.5}
      - {center: [28.609, 29.225], radius: 1.5}
      - {center: [28.689, 30.699], radius: 1.5}
      - {center: [28.769, 32.173], radius: 1.5}
      - {center: [28.849, 33.647], radius: 1.5}
      - {center: [28.929, 35.121], radius: 1.5}
      - {center: [29.009, 36.595], radius: 1.5}
      - {center: [29.089, 38.069], radius: 1.5}
      - {center: [29.17, 39.543], radius: 1.5}
      - {center: [29.25, 41.017], radius: 1.5}
      - {center: [29.33, 42.491], radius: 1.5}
    oracle: {waypoints: [[10.251, 28.006], [26.875, 45.875], [28.875, 46.625], [30.875, 46.375], [31.875, 45.625], [43.875, 34.625], [44.875, 32.625], [44.625, 30.125], [41.375, 26.625], [34.479, 26.688]], planned_length: 62.5076, driven_length: 62.5488, optimal_time: 20.8496, step_limit: 126, oracle_steps: 66, min_clearance: 2.6692, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.4649, dispersion: 2.4603, characteristic_dimension: 6.0126, tortuosity: 2.5762, score: 0.5079}
  - name: bay-easy-006
    dim: 2
    family: bay
    tier: easy
    step_limit: 105
    start: {position: [41.281, 27.593], heading: -3.071}
    target: {center: [17.23, 19.323], radius: 2.0}
    obstacles:
      - {center: [20.79, 27.42], radius: 1.5}
      - {center: [19.372, 26.933], radius: 1.5}
      - {center: [17.953, 26.445], radius: 1.5}
      - {center: [16.535, 25.957], radius: 1.5}
      - {center: [15.116, 25.469], radius: 1.5}
      - {center: [13.698, 24.982], radius: 1.5}
      - {center: [12.279, 24.494], radius: 1.5}
      - {center: [25.017, 15.127], radius: 1.5}
      - {center: [23.599, 14.639], radius: 1.5}
      - {center: [22.18, 14.151], radius: 1.5}
      - {center: [20.762, 13.664], radius: 1.5}
      - {center: [19.343, 13.176], radius: 1.5}
      - {center: [17.925, 12.688], radius: 1.5}
      - {center: [16.507, 12.2], radius: 1.5}
      - {center: [19.164, 32.149], radius: 1.5}
      - {center: [19.632, 30.789], radius: 1.5}
      - {center: [20.099, 29.43], radius: 1.5}
      - {center: [20.567, 28.071], radius: 1.5}
      - {center: [21.034, 26.711], radius: 1.5}
      - {center: [21.501, 25.352], radius: 1.5}
      - {center: [21.969, 23.992], radius: 1.5}
      - {center: [22.436, 22.633], radius: 1.5}
      - {center: [22.904, 21.274], radius: 1.5}
      - {center: [23.371, 19.914], radius: 1.5}
      - {center: [23.839, 18.555], radius: 1.5}
      - {center: [24.306, 17.196], radius: 1.5}
      - {center: [24.774, 15.836], radius: 1.5}
      - {center: [25.241, 14.477], radius: 1.5}
      - {center: [25.708, 13.117], radius: 1.5}
      - {center: [26.176, 11.758], radius: 1.5}
      - {center: [26.643, 10.399], radius: 1.5}
    oracle: {waypoints: [[41.281, 27.593], [29.875, 7.875], [28.375, 6.625], [26.875, 6.375], [25.375, 6.375], [14.875, 8.375], [13.625, 9.375], [12.625, 10.625], [12.375, 13.125], [13.375, 14.875], [17.23, 19.323]], planned_length: 52.057, driven_length: 52.2442, optimal_time: 17.4147, step_limit: 105, oracle_steps: 55, min_clearance: 2.5219, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.6023, dispersion: 1.8762, characteristic_dimension: 8.9013, tortuosity: 2.0468, score: 0.4167}
  - name: bay-easy-007
    dim: 2
    family: bay
    tier: easy
    step_limit: 105
    start: {position: [41.583, 21.926], heading: 2.881}
    target: {center: [16.594, 23.889], radius: 2.0}
    obstacles:
      - {center: [23.084, 29.899], radius: 1.5}
      - {center: [21.589, 30.016], radius: 1.5}
      - {center: [20.093, 30.134], radius: 1.5}
      - {center: [18.598, 30.251], radius: 1.5}
      - {center: [17.102, 30.369], radius: 1.5}
      - {center: [15.607, 30.486], radius: 1.5}
      - {center: [14.112, 30.603], radius: 1.5}
      - {center: [22.066, 16.939], radius: 1.5}
      - {center: [20.571, 17.056], radius: 1.5}
      - {center: [19.076, 17.174], radius: 1.5}
      - {center: [17.58, 17.291], radius: 1.5}
      - {center: [16.085, 17.408], radius: 1.5}
      - {center: [14.589, 17.526], radius: 1.5}
      - {center: [13.094, 17.643], radius: 1.5}
      - {center: [23.475, 34.884], radius: 1.5}
      - {center: [23.363, 33.451], radius: 1.5}
      - {center: [23.25, 32.017], radius: 1.5}
      - {center: [23.138, 30.584], radius: 1.5}
      - {center: [23.025, 29.151], radius: 1.5}
      - {center: [22.913, 27.718], radius: 1.5}
      - {center: [22.8, 26.285], radius: 1.5}
      - {center: [22.688, 24.852], radius: 1.5}
      - {center: [22.575, 23.419], radius: 1.5}
      - {center: [22.463, 21.986], radius: 1.5}
      - {center: [22.35, 20.553], radius: 1.5}
      - {center: [22.238, 19.12], radius: 1.5}
      - {center: [22.125, 17.687], radius: 1.5}
      - {center: [22.013, 16.253], radius: 1.5}
      - {center: [21.9, 14.82], radius: 1.5}
      - {center: [21.788, 13.387], radius: 1.5}
      - {center: [21.675, 11.954], radius: 1.5}
    oracle: {waypoints: [[41.583, 21.926], [26.125, 38.125], [24.375, 38.875], [23.375, 39.125], [21.375, 38.375], [11.625, 33.875], [10.375, 32.375], [9.875, 30.375], [10.625, 28.375], [15.375, 23.875], [16.594, 23.889]], planned_length: 52.1124, driven_length: 52.2824, optimal_time: 17.4275, step_limit: 105, oracle_steps: 54, min_clearance: 2.5857, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.6082, dispersion: 1.6381, characteristic_dimension: 9.5125, tortuosity: 2.079, score: 0.401}
  - name: bay-easy-008
    dim: 2
    family: bay
    tier: easy
    step_limit: 123
    start: {position: [12.308, 34.824], heading: -0.562}
    target: {center: [30.581, 22.174], radius: 2.0}
    obstacles:
      - {center: [22.517, 21.067], radius: 1.5}
      - {center: [23.75, 20.213], radius: 1.5}
      - {center: [24.984, 19.359], radius: 1.5}
      - {center: [26.217, 18.505], radius: 1.5}
      - {center: [27.45, 17.652], radius: 1.5}
      - {center: [28.684, 16.798], radius: 1.5}
      - {center: [29.917, 15.944], radius: 1.5}
      - {center: [31.15, 15.09], radius: 1.5}
      - {center: [32.384, 14.236], radius: 1.5}
      - {center: [28.778, 30.111], radius: 1.5}
      - {center: [30.012, 29.257], radius: 1.5}
      - {center: [31.245, 28.403], radius: 1.5}
      - {center: [32.478, 27.55], radius: 1.5}
      - {center: [33.712, 26.696], radius: 1.5}
      - {center: [34.945, 25.842], radius: 1.5}
      - {center: [36.178, 24.988], radius: 1.5}
      - {center: [37.412, 24.134], radius: 1.5}
      - {center: [38.645, 23.28], radius: 1.5}
      - {center: [16.825, 12.845], radius: 1.5}
      - {center: [17.665, 14.059], radius: 1.5}
      - {center: [18.506, 15.272], radius: 1.5}
      - {center: [19.346, 16.486], radius: 1.5}
      - {center: [20.186, 17.7], radius: 1.5}
      - {center: [21.026, 18.913], radius: 1.5}
      - {center: [21.867, 20.127], radius: 1.5}
      - {center: [22.707, 21.341], radius: 1.5}
      - {center: [23.547, 22.555], radius: 1.5}
      - {center: [24.387, 23.768], radius: 1.5}
      - {center: [25.228, 24.982], radius: 1.5}
      - {center: [26.068, 26.196], radius: 1.5}
      - {center: [26.908, 27.409], radius: 1.5}
      - {center: [27.748, 28.623], radius: 1.5}
      - {center: [28.589, 29.837], radius: 1.5}
      - {center: [29.429, 31.051], radius: 1.5}
      - {center: [30.269, 32.264], radius: 1.5}
      - {center: [31.11, 33.478], radius: 1.5}
      - {center: [31.95, 34.692], radius: 1.5}
      - {center: [32.79, 35.905], radius: 1.5}
      - {center: [33.63, 37.119], radius: 1.5}
      - {center: [34.471, 38.333], radius: 1.5}
    oracle: {waypoints: [[12.308, 34.824], [12.625, 12.375], [13.375, 10.625], [14.875, 9.125], [17.125, 8.625], [33.375, 10.125], [35.375, 11.375], [36.375, 13.125], [36.625, 14.375], [35.875, 16.375], [30.581, 22.174]], planned_length: 60.7373, driven_length: 61.2889, optimal_time: 20.4296, step_limit: 123, oracle_steps: 64, min_clearance: 2.8214, buffer: 1.0}
    metrics: {closest_obstacle: 2.5093, average_visibility: 6.5698, dispersion: 1.7869, characteristic_dimension: 8.1316, tortuosity: 2.7329, score: 0.4538}
  - name: bay-easy-009
    dim: 2
    family: bay
    tier: easy
    step_limit: 85
    start: {position: [39.964, 28.256], heading: -2.872}
    target: {center: [18.545, 20.008], radius: 2.0}
    obstacles:
      - {center: [21.449, 29.163], radius: 1.5}
      - {center: [20.049, 28.624], radius: 1.5}
      - {center: [18.649, 28.085], radius: 1.5}
      - {center: [17.25, 27.546], radius: 1.5}
      - {center: [15.85, 27.007], radius: 1.5}
      - {center: [26.839, 15.165], radius: 1.5}
      - {center: [25.439, 14.626], radius: 1.5}
      - {center: [24.04, 14.087], radius: 1.5}
      - {center: [22.64, 13.548], radius: 1.5}
      - {center: [21.24, 13.009], radius: 1.5}
      - {center: [21.449, 29.163], radius: 1.5}
      - {center: [21.988, 27.763], radius: 1.5}
      - {center: [22.527, 26.364], radius: 1.5}
      - {center: [23.066, 24.964], radius: 1.5}
      - {center: [23.605, 23.564], radius: 1.5}
      - {center: [24.144, 22.164], radius: 1.5}
      - {center: [24.683, 20.764], radius: 1.5}
      - {center: [25.222, 19.365], radius: 1.5}
      - {center: [25.761, 17.965], radius: 1.5}
      - {center: [26.3, 16.565], radius: 1.5}
      - {center: [26.839, 15.165], radius: 1.5}
    oracle: {waypoints: [[39.964, 28.256], [21.375, 33.375], [14.875, 31.125], [12.875, 29.875], [11.875, 28.125], [11.625, 26.625], [12.625, 24.375], [18.545, 20.008]], planned_length: 41.8728, driven_length: 42.2039, optimal_time: 14.068, step_limit: 85, oracle_steps: 44, min_clearance: 2.2935, buffer: 1.0}
    metrics: {closest_obstacle: 2.5057, average_visibility: 6.5423, dispersion: 1.574, characteristic_dimension: 9.5098, tortuosity: 1.8243, score: 0.3879}
  - name: bay-easy-010
    dim: 2
    family: bay
    tier: easy
    step_limit: 84
    start: {position: [23.104, 42.346], heading: -1.96}
    target: {center: [22.945, 19.32], radius: 2.0}
    obstacles:
      - {center: [15.486, 25.372], radius: 1.5}
      - {center: [15.476, 23.872], radius: 1.5}
      - {center: [15.466, 22.372], radius: 1.5}
      - {center: [15.456, 20.872], radius: 1.5}
      - {center: [15.445, 19.372], radius: 1.5}
      - {center: [30.486, 25.268], radius: 1.5}
      - {center: [30.476, 23.768], radius: 1.5}
      - {center: [30.465, 22.268], radius: 1.5}
      - {center: [30.455, 20.768], radius: 1.5}
      - {center: [30.445, 19.268], radius: 1.5}
      - {center: [15.486, 25.372], radius: 1.5}
      - {center: [16.986, 25.361], radius: 1.5}
      - {center: [18.486, 25.351], radius: 1.5}
      - {center: [19.986, 25.341], radius: 1.5}
      - {center: [21.486, 25.33], radius: 1.5}
      - {center: [22.986, 25.32], radius: 1.5}
      - {center: [24.486, 25.31], radius: 1.5}
      - {center: [25.986, 25.299], radius: 1.5}
      - {center: [27.486, 25.289], radius: 1.5}
      - {center: [28.986, 25.279], radius: 1.5}
      - {center: [30.486, 25.268], radius: 1.5}
    oracle: {waypoints: [[23.104, 42.346], [11.875, 27.375], [11.375, 25.625], [11.375, 18.375], [12.375, 16.625], [14.125, 15.375], [15.375, 15.125], [17.625, 15.875], [22.945, 19.32]], planned_length: 41.9349, driven_length: 41.5961, optimal_time: 13.8654, step_limit: 84, oracle_steps: 43, min_clearance: 2.2154, buffer: 1.0}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.5488, dispersion: 1.574, characteristic_dimension: 9.5178, tortuosity: 1.8212, score: 0.3873}
  - name: bay-easy-011
    dim: 2
    family: bay
    tier: easy
    step_limit: 83
    start: {position: [8.933, 31.269], heading: -0.521}
    target: {center: [30.728, 23.997], radius: 2.0}
    obstacles:
      - {center: [22.663, 18.782], radius: 1.5}
      - {center: [24.086, 18.307], radius: 1.5}
      - {center: [25.509, 17.832], radius: 1.5}
      - {center: [26.932, 17.358], radius: 1.5}
      - {center: [28.354, 16.883], radius: 1.5}
      - {center: [27.41, 33.011], radius: 1.5}
      - {center: [28.833, 32.536], radius: 1.5}
      - {center: [30.256, 32.061], radius: 1.5}
      - {center: [31.679, 31.587], radius: 1.5}
      - {center: [33.102, 31.112], radius: 1.5}
      - {center: [22.663, 18.782], radius: 1.5}
      - {center: [23.138, 20.205], radius: 1.5}
      - {center: [23.612, 21.627], radius: 1.5}
      - {center: [24.087, 23.05], radius: 1.5}
      - {center: [24.562, 24.473], radius: 1.5}
      - {center: [25.036, 25.896], radius: 1.5}
      - {center: [25.511, 27.319], radius: 1.5}
      - {center: [25.986, 28.742], radius: 1.5}
      - {center: [26.461, 30.165], radius: 1.5}
      - {center: [26.935, 31.588], radius: 1.5}
      - {center: [27.41, 33.011], radius: 1.5}
    oracle: {waypoints: [[8.933, 31.269], [19.625, 16.125], [20.625, 15.125], [27.625, 12.875], [29.625, 12.875], [31.375, 14.125], [32.375, 15.625], [32.375, 18.125], [30.728, 23.997]], planned_length: 41.857, driven_length: 41.3552, optimal_time: 13.7851, step_limit: 83, oracle_steps: 43, min_clearance: 2.1641, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.5413, dispersion: 1.574, characteristic_dimension: 9.5128, tortuosity: 1.8218, score: 0.3879}
  - name: bay-easy-012
    dim: 2
    family: bay
    tier: easy
    step_limit: 104
    start: {position: [39.79, 19.389], heading: -3.028}
    target: {center: [18.256, 28.366], radius: 2.0}
    obstacles:
      - {center: [26.295, 32.057], radius: 1.5}
      - {center: [24.91, 32.634], radius: 1.5}
      - {center: [23.526, 33.211], radius: 1.5}
      - {center: [22.141, 33.789], radius: 1.5}
      - {center: [20.757, 34.366], radius: 1.5}
      - {center: [19.372, 34.943], radius: 1.5}
      - {center: [17.988, 35.52], radius: 1.5}
      - {center: [21.293, 20.058], radius: 1.5}
      - {center: [19.908, 20.635], radius: 1.5}
      - {center: [18.524, 21.212], radius: 1.5}
      - {center: [17.139, 21.789], radius: 1.5}
      - {center: [15.755, 22.367], radius: 1.5}
      - {center: [14.37, 22.944], radius: 1.5}
      - {center: [12.986, 23.521], radius: 1.5}
      - {center: [28.219, 36.672], radius: 1.5}
      - {center: [27.665, 35.345], radius: 1.5}
      - {center: [27.112, 34.018], radius: 1.5}
      - {center: [26.559, 32.692], radius: 1.5}
      - {center: [26.006, 31.365], radius: 1.5}
      - {center: [25.453, 30.038], radius: 1.5}
      - {center: [24.9, 28.711], radius: 1.5}
      - {center: [24.347, 27.384], radius: 1.5}
      - {center: [23.794, 26.058], radius: 1.5}
      - {center: [23.241, 24.731], radius: 1.5}
      - {center: [22.687, 23.404], radius: 1.5}
      - {center: [22.134, 22.077], radius: 1.5}
      - {center: [21.581, 20.75], radius: 1.5}
      - {center: [21.028, 19.423], radius: 1.5}
      - {center: [20.475, 18.097], radius: 1.5}
      - {center: [19.922, 16.77], radius: 1.5}
      - {center: [19.369, 15.443], radius: 1.5}
    oracle: {waypoints: [[39.79, 19.389], [20.125, 11.375], [18.375, 11.375], [16.625, 12.375], [9.125, 21.875], [8.875, 24.375], [9.625, 25.875], [12.375, 28.375], [18.256, 28.366]], planned_length: 50.8916, driven_length: 51.5952, optimal_time: 17.1984, step_limit: 104, oracle_steps: 53, min_clearance: 2.5633, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5981, dispersion: 1.7073, characteristic_dimension: 9.5078, tortuosity: 2.1814, score: 0.4077}
  - name: bay-easy-013
    dim: 2
    family: bay
    tier: easy
    step_limit: 107
    start: {position: [39.07, 14.635], heading: 2.654}
    target: {center: [18.176, 30.027], radius: 2.0}
    obstacles:
      - {center: [26.862, 31.702], radius: 1.5}
      - {center: [25.654, 32.591], radius: 1.5}
      - {center: [24.446, 33.481], radius: 1.5}
      - {center: [23.239, 34.371], radius: 1.5}
      - {center: [22.031, 35.26], radius: 1.5}
      - {center: [20.823, 36.15], radius: 1.5}
      - {center: [19.616, 37.04], radius: 1.5}
      - {center: [19.151, 21.235], radius: 1.5}
      - {center: [17.944, 22.125], radius: 1.5}
      - {center: [16.736, 23.015], radius: 1.5}
      - {center: [15.528, 23.904], radius: 1.5}
      - {center: [14.321, 24.794], radius: 1.5}
      - {center: [13.113, 25.684], radius: 1.5}
      - {center: [11.905, 26.573], radius: 1.5}
      - {center: [29.827, 35.727], radius: 1.5}
      - {center: [28.975, 34.57], radius: 1.5}
      - {center: [28.122, 33.413], radius: 1.5}
      - {center: [27.27, 32.255], radius: 1.5}
      - {center: [26.417, 31.098], radius: 1.5}
      - {center: [25.564, 29.941], radius: 1.5}
      - {center: [24.712, 28.783], radius: 1.5}
      - {center: [23.859, 27.626], radius: 1.5}
      - {center: [23.007, 26.469], radius: 1.5}
      - {center: [22.154, 25.311], radius: 1.5}
      - {center: [21.301, 24.154], radius: 1.5}
      - {center: [20.449, 22.996], radius: 1.5}
      - {center: [19.596, 21.839], radius: 1.5}
      - {center: [18.744, 20.682], radius: 1.5}
      - {center: [17.891, 19.524], radius: 1.5}
      - {center: [17.038, 18.367], radius: 1.5}
      - {center: [16.186, 17.21], radius: 1.5}
    oracle: {waypoints: [[39.07, 14.635], [15.125, 13.125], [13.125, 14.375], [7.875, 24.875], [7.875, 27.875], [9.375, 29.875], [11.125, 30.625], [13.125, 30.625], [18.176, 30.027]], planned_length: 52.5806, driven_length: 53.2833, optimal_time: 17.7611, step_limit: 107, oracle_steps: 55, min_clearance: 2.6462, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.6162, dispersion: 1.5849, characteristic_dimension: 9.5124, tortuosity: 2.0261, score: 0.3969}
  - name: bay-easy-014
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
    start: {position: [24.457, 7.041], heading: 1.538}
    target: {center: [21.853, 32.124], radius: 2.0}
    obstacles:
      - {center: [29.933, 26.931], radius: 1.5}
      - {center: [29.778, 28.423], radius: 1.5}
      - {center: [29.623, 29.915], radius: 1.5}
      - {center: [29.468, 31.407], radius: 1.5}
      - {center: [29.313, 32.899], radius: 1.5}
      - {center: [15.013, 25.382], radius: 1.5}
      - {center: [14.858, 26.874], radius: 1.5}
      - {center: [14.703, 28.366], radius: 1.5}
      - {center: [14.548, 29.858], radius: 1.5}
      - {center: [14.393, 31.35], radius: 1.5}
      - {center: [29.933, 26.931], radius: 1.5}
      - {center: [28.441, 26.776], radius: 1.5}
      - {center: [26.949, 26.621], radius: 1.5}
      - {center: [25.457, 26.466], radius: 1.5}
      - {center: [23.965, 26.311], radius: 1.5}
      - {center: [22.473, 26.156], radius: 1.5}
      - {center: [20.981, 26.001], radius: 1.5}
      - {center: [19.489, 25.846], radius: 1.5}
      - {center: [17.997, 25.692], radius: 1.5}
      - {center: [16.505, 25.537], radius: 1.5}
      - {center: [15.013, 25.382], radius: 1.5}
    oracle: {waypoints: [[24.457, 7.041], [11.375, 23.375], [10.875, 25.375], [10.375, 31.375], [10.375, 32.625], [11.625, 34.375], [13.125, 35.375], [15.625, 35.375], [21.853, 32.124]], planned_length: 43.7381, driven_length: 43.8781, optimal_time: 14.626, step_limit: 88, oracle_steps: 46, min_clearance: 2.1719, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.5685, dispersion: 1.5114, characteristic_dimension: 9.5153, tortuosity: 1.7344, score: 0.3799}
  - name: bay-easy-015
    dim: 2
    family: bay
    tier: easy
    step_limit: 101
    start: {position: [30.794, 39.484], heading: -1.66}
    target: {center: [21.849, 18.892], radius: 2.0}
    obstacles:
      - {center: [18.277, 26.984], radius: 1.5}
      - {center: [17.68, 25.609], radius: 1.5}
      - {center: [17.082, 24.233], radius: 1.5}
      - {center: [16.485, 22.857], radius: 1.5}
      - {center: [15.887, 21.481], radius: 1.5}
      - {center: [15.289, 20.105], radius: 1.5}
      - {center: [14.692, 18.729], radius: 1.5}
      - {center: [30.201, 21.805], radius: 1.5}
      - {center: [29.604, 20.429], radius: 1.5}
      - {center: [29.006, 19.054], radius: 1.5}
      - {center: [28.408, 17.678], radius: 1.5}
      - {center: [27.811, 16.302], radius: 1.5}
      - {center: [27.213, 14.926], radius: 1.5}
      - {center: [26.616, 13.55], radius: 1.5}
      - {center: [13.691, 28.976], radius: 1.5}
      - {center: [15.01, 28.404], radius: 1.5}
      - {center: [16.328, 27.831], radius: 1.5}
      - {center: [17.647, 27.258], radius: 1.5}
      - {center: [18.965, 26.686], radius: 1.5}
      - {center: [20.284, 26.113], radius: 1.5}
      - {center: [21.602, 25.54], radius: 1.5}
      - {center: [22.921, 24.968], radius: 1.5}
      - {center: [24.239, 24.395], radius: 1.5}
      - {center: [25.558, 23.822], radius: 1.5}
      - {center: [26.876, 23.249], radius: 1.5}
      - {center: [28.195, 22.677], radius: 1.5}
      - {center: [29.513, 22.104], radius: 1.5}
      - {center: [30.832, 21.531], radius: 1.5}
      - {center: [32.15, 20.959], radius: 1.5}
      - {center: [33.469, 20.386], radius: 1.5}
      - {center: [34.787, 19.813], radius: 1.5}
    oracle: {waypoints: [[30.794, 39.484], [38.875, 20.625], [38.875, 18.875], [37.875, 17.125], [28.125, 9.625], [25.875, 9.375], [24.375, 10.125], [21.875, 12.625], [21.849, 18.892]], planned_length: 50.3274, driven_length: 50.2795, optimal_time: 16.7598, step_limit: 101, oracle_steps: 52, min_clearance: 2.5546, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.5894, dispersion: 1.734, characteristic_dimension: 9.5065, tortuosity: 2.2417, score: 0.411}
  - name: bay-easy-016
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
    start: {position: [33.8, 10.991], heading: 1.798}
    target: {center: [19.992, 31.539], radius: 2.0}
    obstacles:
      - {center: [29.564, 30.742], radius: 1.5}
      - {center: [28.727, 31.987], radius: 1.5}
      - {center: [27.891, 33.232], radius: 1.5}
      - {center: [27.054, 34.477], radius: 1.5}
      - {center: [26.217, 35.722], radius: 1.5}
      - {center: [17.114, 22.376], radius: 1.5}
      - {center: [16.277, 23.621], radius: 1.5}
      - {center: [15.44, 24.866], radius: 1.5}
      - {center: [14.604, 26.111], radius: 1.5}
      - {center: [13.767, 27.356], radius: 1.5}
      - {center: [29.564, 30.742], radius: 1.5}
      - {center: [28.319, 29.906], radius: 1.5}
      - {center: [27.074, 29.069], radius: 1.5}
      - {center: [25.829, 28.232], radius: 1.5}
      - {center: [24.584, 27.396], radius: 1.5}
      - {center: [23.339, 26.559], radius: 1.5}
      - {center: [22.094, 25.723], radius: 1.5}
      - {center: [20.849, 24.886], radius: 1.5}
      - {center: [19.604, 24.049], radius: 1.5}
      - {center: [18.359, 23.213], radius: 1.5}
      - {center: [17.114, 22.376], radius: 1.5}
    oracle: {waypoints: [[33.8, 10.991], [33.625, 31.875], [29.125, 38.625], [27.625, 39.625], [25.375, 39.875], [23.625, 38.875], [19.875, 34.375], [19.992, 31.539]], planned_length: 43.7755, driven_length: 43.3408, optimal_time: 14.4469, step_limit: 87, oracle_steps: 45, min_clearance: 2.1571, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.5827, dispersion: 1.5932, characteristic_dimension: 9.5208, tortuosity: 1.7682, score: 0.3834}
  - name: bay-easy-017
    dim: 2
    family: bay
    tier: easy
    step_limit: 84
    start: {position: [37.993, 17.3], heading: 2.202}
    target: {center: [19.078, 29.241], radius: 2.0}
    obstacles:
      - {center: [28.156, 32.38], radius: 1.5}
      - {center: [26.887, 33.181], radius: 1.5}
      - {center: [25.619, 33.981], radius: 1.5}
      - {center: [24.351, 34.782], radius: 1.5}
      - {center: [23.082, 35.583], radius: 1.5}
      - {center: [20.148, 19.696], radius: 1.5}
      - {center: [18.88, 20.497], radius: 1.5}
      - {center: [17.611, 21.298], radius: 1.5}
      - {center: [16.343, 22.098], radius: 1.5}
      - {center: [15.075, 22.899], radius: 1.5}
      - {center: [28.156, 32.38], radius: 1.5}
      - {center: [27.355, 31.111], radius: 1.5}
      - {center: [26.554, 29.843], radius: 1.5}
      - {center: [25.753, 28.575], radius: 1.5}
      - {center: [24.953, 27.306], radius: 1.5}
      - {center: [24.152, 26.038], radius: 1.5}
      - {center: [23.351, 24.77], radius: 1.5}
      - {center: [22.55, 23.501], radius: 1.5}
      - {center: [21.75, 22.233], radius: 1.5}
      - {center: [20.949, 20.964], radius: 1.5}
      - {center: [20.148, 19.696], radius: 1.5}
    oracle: {waypoints: [[37.993, 17.3], [19.625, 15.625], [18.125, 16.125], [12.375, 19.875], [11.375, 20.875], [10.875, 23.375], [11.625, 25.125], [15.625, 29.125], [19.078, 29.241]], planned_length: 41.8696, driven_length: 41.674, optimal_time: 13.8913, step_limit: 84, oracle_steps: 45, min_clearance: 2.1333, buffer: 1.0}
    metrics: {closest_obstacle: 2.5081, average_visibility: 6.5569, dispersion: 1.6805, characteristic_dimension: 9.5137, tortuosity: 1.8718, score: 0.3927}
  - name: bay-easy-018
    dim: 2
    family: bay
    tier: easy
    step_limit: 105
    start: {position: [7.948, 26.03], heading: -0.411}
    target: {center: [32.375, 20.082], radius: 2.0}
    obstacles:
      - {center: [25.008, 15.186], radius: 1.5}
      - {center: [26.465, 14.831], radius: 1.5}
      - {center: [27.923, 14.477], radius: 1.5}
      - {center: [29.38, 14.122], radius: 1.5}
      - {center: [30.838, 13.767], radius: 1.5}
      - {center: [32.295, 13.412], radius: 1.5}
      - {center: [33.752, 13.057], radius: 1.5}
      - {center: [28.084, 27.817], radius: 1.5}
      - {center: [29.541, 27.462], radius: 1.5}
      - {center: [30.998, 27.107], radius: 1.5}
      - {center: [32.456, 26.753], radius: 1.5}
      - {center: [33.913, 26.398], radius: 1.5}
      - {center: [35.371, 26.043], radius: 1.5}
      - {center: [36.828, 25.688], radius: 1.5}
      - {center: [23.825, 10.328], radius: 1.5}
      - {center: [24.165, 11.725], radius: 1.5}
      - {center: [24.505, 13.122], radius: 1.5}
      - {center: [24.845, 14.518], radius: 1.5}
      - {center: [25.185, 15.915], radius: 1.5}
      - {center: [25.525, 17.312], radius: 1.5}
      - {center: [25.866, 18.708], radius: 1.5}
      - {center: [26.206, 20.105], radius: 1.5}
      - {center: [26.546, 21.502], radius: 1.5}
      - {center: [26.886, 22.898], radius: 1.5}
      - {center: [27.226, 24.295], radius: 1.5}
      - {center: [27.566, 25.692], radius: 1.5}
      - {center: [27.906, 27.089], radius: 1.5}
      - {center: [28.246, 28.485], radius: 1.5}
      - {center: [28.586, 29.882], radius: 1.5}
      - {center: [28.927, 31.279], radius: 1.5}
      - {center: [29.267, 32.675], radius: 1.5}
    oracle: {waypoints: [[7.948, 26.03], [20.625, 7.875], [20.875, 7.625], [21.125, 7.375], [21.875, 6.625], [24.375, 6.125], [35.625, 9.375], [37.125, 10.625], [37.875, 12.625], [37.625, 14.625], [36.625, 15.875], [32.375, 20.082]], planned_length: 51.8553, driven_length: 52.2779, optimal_time: 17.426, step_limit: 105, oracle_steps: 54, min_clearance: 2.54, buffer: 1.0}
    metrics: {closest_obstacle: 2.4973, average_visibility: 6.5983, dispersion: 1.8278, characteristic_dimension: 8.8283, tortuosity: 2.0626, score: 0.418}
  - name: bay-easy-019
    dim: 2
    family: bay
    tier: easy
    step_limit: 83
    start: {position: [20.473, 39.213], heading: -0.91}
    target: {center: [29.925, 18.534], radius: 2.0}
    obstacles:
      - {center: [20.61, 20.873], radius: 1.5}
      - {center: [21.233, 19.509], radius: 1.5}
      - {center: [21.857, 18.145], radius: 1.5}
      - {center: [22.48, 16.78], radius: 1.5}
      - {center: [23.104, 15.416], radius: 1.5}
      - {center: [34.252, 27.109], radius: 1.5}
      - {center: [34.876, 25.744], radius: 1.5}
      - {center: [35.499, 24.38], radius: 1.5}
      - {center: [36.123, 23.016], radius: 1.5}
      - {center: [36.746, 21.652], radius: 1.5}
      - {center: [20.61, 20.873], radius: 1.5}
      - {center: [21.974, 21.497], radius: 1.5}
      - {center: [23.338, 22.12], radius: 1.5}
      - {center: [24.702, 22.744], radius: 1.5}
      - {center: [26.067, 23.367], radius: 1.5}
      - {center: [27.431, 23.991], radius: 1.5}
      - {center: [28.795, 24.614], radius: 1.5}
      - {center: [30.159, 25.238], radius: 1.5}
      - {center: [31.524, 25.861], radius: 1.5}
      - {center: [32.888, 26.485], radius: 1.5}
      - {center: [34.252, 27.109], radius: 1.5}
    oracle: {waypoints: [[20.473, 39.213], [16.375, 20.625], [18.875, 14.625], [20.125, 12.625], [21.875, 11.375], [24.375, 11.375], [26.125, 12.625], [29.925, 18.534]], planned_length: 41.7194, driven_length: 41.3528, optimal_time: 13.7843, step_limit: 83, oracle_steps: 44, min_clearance: 2.2651, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5427, dispersion: 1.5714, characteristic_dimension: 9.5057, tortuosity: 1.8349, score: 0.3886}
  - name: bay-easy-020
    dim: 2
    family: bay
    tier: easy
    step_limit: 106
    start: {position: [35.173, 11.162], heading: 2.475}
    target: {center: [20.173, 31.584], radius: 2.0}
    obstacles:
      - {center: [28.964, 30.596], radius: 1.5}
      - {center: [28.076, 31.805], radius: 1.5}
      - {center: [27.188, 33.014], radius: 1.5}
      - {center: [26.3, 34.223], radius: 1.5}
      - {center: [25.412, 35.432], radius: 1.5}
      - {center: [24.524, 36.641], radius: 1.5}
      - {center: [23.636, 37.85], radius: 1.5}
      - {center: [18.486, 22.901], radius: 1.5}
      - {center: [17.598, 24.11], radius: 1.5}
      - {center: [16.71, 25.318], radius: 1.5}
      - {center: [15.822, 26.527], radius: 1.5}
      - {center: [14.934, 27.736], radius: 1.5}
      - {center: [14.047, 28.945], radius: 1.5}
      - {center: [13.159, 30.154], radius: 1.5}
      - {center: [32.994, 33.556], radius: 1.5}
      - {center: [31.835, 32.705], radius: 1.5}
      - {center: [30.676, 31.854], radius: 1.5}
      - {center: [29.518, 31.003], radius: 1.5}
      - {center: [28.359, 30.152], radius: 1.5}
      - {center: [27.201, 29.301], radius: 1.5}
      - {center: [26.042, 28.45], radius: 1.5}
      - {center: [24.884, 27.599], radius: 1.5}
      - {center: [23.725, 26.748], radius: 1.5}
      - {center: [22.566, 25.897], radius: 1.5}
      - {center: [21.408, 25.046], radius: 1.5}
      - {center: [20.249, 24.195], radius: 1.5}
      - {center: [19.091, 23.345], radius: 1.5}
      - {center: [17.932, 22.494], radius: 1.5}
      - {center: [16.774, 21.643], radius: 1.5}
      - {center: [15.615, 20.792], radius: 1.5}
      - {center: [14.456, 19.941], radius: 1.5}
    oracle: {waypoints: [[35.173, 11.162], [37.125, 34.375], [36.375, 35.875], [30.125, 41.875], [22.375, 41.875], [20.625, 40.625], [19.625, 39.125], [19.625, 36.625], [20.173, 31.584]], planned_length: 52.9099, driven_length: 52.5312, optimal_time: 17.5104, step_limit: 106, oracle_steps: 56, min_clearance: 2.228, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.6746, dispersion: 1.6808, characteristic_dimension: 9.5121, tortuosity: 2.0881, score: 0.4005}
  - name: bay-easy-021
    dim: 2
    family: bay
    tier: easy
    step_limit: 84
    start: {position: [18.13, 41.013], heading: -1.554}
    target: {center: [20.565, 18.995], radius: 2.0}
    obstacles:
      - {center: [12.451, 24.135], radius: 1.5}
      - {center: [12.616, 22.644], radius: 1.5}
      - {center: [12.781, 21.153], radius: 1.5}
      - {center: [12.946, 19.662], radius: 1.5}
      - {center: [13.111, 18.171], radius: 1.5}
      - {center: [27.36, 25.783], radius: 1.5}
      - {center: [27.525, 24.292], radius: 1.5}
      - {center: [27.69, 22.802], radius: 1.5}
      - {center: [27.855, 21.311], radius: 1.5}
      - {center: [28.02, 19.82], radius: 1.5}
      - {center: [12.451, 24.135], radius: 1.5}
      - {center: [13.942, 24.299], radius: 1.5}
      - {center: [15.433, 24.464], radius: 1.5}
      - {center: [16.924, 24.629], radius: 1.5}
      - {center: [18.415, 24.794], radius: 1.5}
      - {center: [19.906, 24.959], radius: 1.5}
      - {center: [21.397, 25.124], radius: 1.5}
      - {center: [22.888, 25.289], radius: 1.5}
      - {center: [24.379, 25.454], radius: 1.5}
      - {center: [25.87, 25.619], radius: 1.5}
      - {center: [27.36, 25.783], radius: 1.5}
    oracle: {waypoints: [[18.13, 41.013], [30.625, 28.375], [31.375, 26.625], [32.125, 19.125], [31.375, 17.375], [29.875, 16.125], [27.625, 15.625], [25.625, 16.375], [20.565, 18.995]], planned_length: 41.2088, driven_length: 41.5204, optimal_time: 13.8401, step_limit: 84, oracle_steps: 44, min_clearance: 2.1341, buffer: 1.0}
    metrics: {closest_obstacle: 2.511, average_visibility: 6.535, dispersion: 1.6265, characteristic_dimension: 9.5245, tortuosity: 1.8603, score: 0.391}
  - name: bay-easy-022
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [17.436, 9.888], heading: 0.607}
    target: {center: [29.481, 32.193], radius: 2.0}
    obstacles:
      - {center: [33.23, 23.35], radius: 1.5}
      - {center: [33.942, 24.67], radius: 1.5}
      - {center: [34.655, 25.99], radius: 1.5}
      - {center: [35.368, 27.31], radius: 1.5}
      - {center: [36.08, 28.63], radius: 1.5}
      - {center: [20.031, 30.477], radius: 1.5}
      - {center: [20.744, 31.797], radius: 1.5}
      - {center: [21.456, 33.117], radius: 1.5}
      - {center: [22.169, 34.437], radius: 1.5}
      - {center: [22.882, 35.757], radius: 1.5}
      - {center: [33.23, 23.35], radius: 1.5}
      - {center: [31.91, 24.063], radius: 1.5}
      - {center: [30.59, 24.775], radius: 1.5}
      - {center: [29.27, 25.488], radius: 1.5}
      - {center: [27.95, 26.201], radius: 1.5}
      - {center: [26.63, 26.914], radius: 1.5}
      - {center: [25.31, 27.626], radius: 1.5}
      - {center: [23.991, 28.339], radius: 1.5}
      - {center: [22.671, 29.052], radius: 1.5}
      - {center: [21.351, 29.764], radius: 1.5}
      - {center: [20.031, 30.477], radius: 1.5}
    oracle: {waypoints: [[17.436, 9.888], [15.875, 31.125], [19.125, 37.625], [20.125, 38.875], [22.125, 39.875], [24.375, 39.625], [26.125, 38.375], [29.481, 32.193]], planned_length: 43.847, driven_length: 44.0711, optimal_time: 14.6904, step_limit: 89, oracle_steps: 47, min_clearance: 2.3266, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.5716, dispersion: 1.5028, characteristic_dimension: 9.5136, tortuosity: 1.7297, score: 0.3791}
  - name: bay-easy-023
    dim: 2
    family: bay
    tier: easy
    step_limit: 103
    start: {position: [41.435, 21.494], heading: 2.931}
    target: {center: [18.129, 24.247], radius: 2.0}
    obstacles:
      - {center: [24.85, 29.999], radius: 1.5}
      - {center: [23.36, 30.175], radius: 1.5}
      - {center: [21.87, 30.351], radius: 1.5}
      - {center: [20.381, 30.527], radius: 1.5}
      - {center: [18.891, 30.702], radius: 1.5}
      - {center: [17.401, 30.878], radius: 1.5}
      - {center: [15.912, 31.054], radius: 1.5}
      - {center: [23.325, 17.088], radius: 1.5}
      - {center: [21.835, 17.264], radius: 1.5}
      - {center: [20.345, 17.44], radius: 1.5}
      - {center: [18.856, 17.616], radius: 1.5}
      - {center: [17.366, 17.792], radius: 1.5}
      - {center: [15.876, 17.968], radius: 1.5}
      - {center: [14.387, 18.144], radius: 1.5}
      - {center: [25.436, 34.964], radius: 1.5}
      - {center: [25.268, 33.537], radius: 1.5}
      - {center: [25.099, 32.109], radius: 1.5}
      - {center: [24.93, 30.681], radius: 1.5}
      - {center: [24.762, 29.254], radius: 1.5}
      - {center: [24.593, 27.826], radius: 1.5}
      - {center: [24.424, 26.399], radius: 1.5}
      - {center: [24.256, 24.971], radius: 1.5}
      - {center: [24.087, 23.544], radius: 1.5}
      - {center: [23.919, 22.116], radius: 1.5}
      - {center: [23.75, 20.688], radius: 1.5}
      - {center: [23.581, 19.261], radius: 1.5}
      - {center: [23.413, 17.833], radius: 1.5}
      - {center: [23.244, 16.406], radius: 1.5}
      - {center: [23.075, 14.978], radius: 1.5}
      - {center: [22.907, 13.551], radius: 1.5}
      - {center: [22.738, 12.123], radius: 1.5}
    oracle: {waypoints: [[41.435, 21.494], [24.125, 8.125], [22.625, 7.875], [20.625, 8.625], [11.375, 15.375], [10.375, 16.875], [10.375, 19.375], [11.375, 20.875], [15.375, 24.125], [18.129, 24.247]], planned_length: 50.9954, driven_length: 51.3302, optimal_time: 17.1101, step_limit: 103, oracle_steps: 54, min_clearance: 2.5254, buffer: 1.0}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.5937, dispersion: 1.6976, characteristic_dimension: 9.513, tortuosity: 2.173, score: 0.4068}
  - name: bay-easy-024
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
    start: {position: [41.224, 24.648], heading: 2.915}
    target: {center: [15.749, 25.871], radius: 2.0}
    obstacles:
      - {center: [22.102, 33.074], radius: 1.5}
      - {center: [20.604, 33.146], radius: 1.5}
      - {center: [19.106, 33.218], radius: 1.5}
      - {center: [17.607, 33.29], radius: 1.5}
      - {center: [16.109, 33.362], radius: 1.5}
      - {center: [21.383, 18.092], radius: 1.5}
      - {center: [19.885, 18.164], radius: 1.5}
      - {center: [18.386, 18.235], radius: 1.5}
      - {center: [16.888, 18.307], radius: 1.5}
      - {center: [15.39, 18.379], radius: 1.5}
      - {center: [22.102, 33.074], radius: 1.5}
      - {center: [22.03, 31.576], radius: 1.5}
      - {center: [21.958, 30.078], radius: 1.5}
      - {center: [21.886, 28.58], radius: 1.5}
      - {center: [21.814, 27.081], radius: 1.5}
      - {center: [21.742, 25.583], radius: 1.5}
      - {center: [21.671, 24.085], radius: 1.5}
      - {center: [21.599, 22.586], radius: 1.5}
      - {center: [21.527, 21.088], radius: 1.5}
      - {center: [21.455, 19.59], radius: 1.5}
      - {center: [21.383, 18.092], radius: 1.5}
    oracle: {waypoints: [[41.224, 24.648], [23.875, 36.875], [20.125, 37.375], [14.875, 37.375], [13.375, 36.375], [12.375, 35.125], [11.875, 33.125], [12.625, 31.125], [15.749, 25.871]], planned_length: 43.9716, driven_length: 43.5853, optimal_time: 14.5284, step_limit: 88, oracle_steps: 45, min_clearance: 2.3003, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5755, dispersion: 1.4802, characteristic_dimension: 9.5136, tortuosity: 1.7241, score: 0.3783}
  - name: bay-easy-025
    dim: 2
    family: bay
    tier: easy
    step_limit: 107
    start: {position: [16.703, 9.711], heading: 0.913}
    target: {center: [29.347, 32.426], radius: 2.0}
    obstacles:
      - {center: [32.108, 24.022], radius: 1.5}
      - {center: [32.837, 25.332], radius: 1.5}
      - {center: [33.567, 26.643], radius: 1.5}
      - {center: [34.296, 27.954], radius: 1.5}
      - {center: [35.026, 29.264], radius: 1.5}
      - {center: [35.756, 30.575], radius: 1.5}
      - {center: [36.485, 31.886], radius: 1.5}
      - {center: [20.749, 30.344], radius: 1.5}
      - {center: [21.478, 31.655], radius: 1.5}
      - {center: [22.208, 32.966], radius: 1.5}
      - {center: [22.938, 34.276], radius: 1.5}
      - {center: [23.667, 35.587], radius: 1.5}
      - {center: [24.397, 36.898], radius: 1.5}
      - {center: [25.126, 38.208], radius: 1.5}
      - {center: [36.477, 21.59], radius: 1.5}
      - {center: [35.221, 22.289], radius: 1.5}
      - {center: [33.965, 22.988], radius: 1.5}
      - {center: [32.709, 23.687], radius: 1.5}
      - {center: [31.453, 24.386], radius: 1.5}
      - {center: [30.196, 25.086], radius: 1.5}
      - {center: [28.94, 25.785], radius: 1.5}
      - {center: [27.684, 26.484], radius: 1.5}
      - {center: [26.428, 27.183], radius: 1.5}
      - {center: [25.172, 27.882], radius: 1.5}
      - {center: [23.916, 28.581], radius: 1.5}
      - {center: [22.66, 29.28], radius: 1.5}
      - {center: [21.404, 29.98], radius: 1.5}
      - {center: [20.148, 30.679], radius: 1.5}
      - {center: [18.892, 31.378], radius: 1.5}
      - {center: [17.636, 32.077], radius: 1.5}
      - {center: [16.38, 32.776], radius: 1.5}
    oracle: {waypoints: [[16.703, 9.711], [12.375, 32.375], [12.375, 34.125], [13.875, 36.125], [23.875, 42.125], [25.875, 42.375], [27.375, 41.625], [29.375, 39.625], [29.347, 32.426]], planned_length: 52.7055, driven_length: 53.4102, optimal_time: 17.8034, step_limit: 107, oracle_steps: 56, min_clearance: 2.4861, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.612, dispersion: 1.5755, characteristic_dimension: 9.505, tortuosity: 2.0274, score: 0.3971}
  - name: bay-easy-026
    dim: 2
    family: bay
    tier: easy
    step_limit: 82
    start: {position: [24.993, 40.061], heading: -1.389}
    target: {center: [19.398, 18.701], radius: 2.0}
    obstacles:
      - {center: [13.663, 26.406], radius: 1.5}
      - {center: [13.283, 24.955], radius: 1.5}
      - {center: [12.903, 23.504], radius: 1.5}
      - {center: [12.523, 22.053], radius: 1.5}
      - {center: [12.142, 20.602], radius: 1.5}
      - {center: [28.173, 22.605], radius: 1.5}
      - {center: [27.793, 21.154], radius: 1.5}
      - {center: [27.413, 19.703], radius: 1.5}
      - {center: [27.033, 18.252], radius: 1.5}
      - {center: [26.653, 16.801], radius: 1.5}
      - {center: [13.663, 26.406], radius: 1.5}
      - {center: [15.114, 26.026], radius: 1.5}
      - {center: [16.565, 25.646], radius: 1.5}
      - {center: [18.016, 25.265], radius: 1.5}
      - {center: [19.467, 24.885], radius: 1.5}
      - {center: [20.918, 24.505], radius: 1.5}
      - {center: [22.369, 24.125], radius: 1.5}
      - {center: [23.82, 23.745], radius: 1.5}
      - {center: [25.271, 23.365], radius: 1.5}
      - {center: [26.722, 22.985], radius: 1.5}
      - {center: [28.173, 22.605], radius: 1.5}
    oracle: {waypoints: [[24.993, 40.061], [10.625, 29.125], [9.625, 27.625], [8.125, 21.125], [8.125, 19.375], [9.125, 17.875], [10.375, 16.875], [12.375, 16.375], [19.398, 18.701]], planned_length: 41.1433, driven_length: 40.7276, optimal_time: 13.5759, step_limit: 82, oracle_steps: 44, min_clearance: 2.1557, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.5312, dispersion: 1.6145, characteristic_dimension: 9.522, tortuosity: 1.8633, score: 0.3913}
  - name: bay-easy-027
    dim: 2
    family: bay
    tier: easy
    step_limit: 126
    start: {position: [10.557, 28.122], heading: 0.51}
    target: {center: [33.789, 31.689], radius: 2.0}
    obstacles:
      - {center: [28.693, 25.343], radius: 1.5}
      - {center: [30.175, 25.57], radius: 1.5}
      - {center: [31.658, 25.798], radius: 1.5}
      - {center: [33.141, 26.025], radius: 1.5}
      - {center: [34.623, 26.253], radius: 1.5}
      - {center: [36.106, 26.481], radius: 1.5}
      - {center: [37.589, 26.708], radius: 1.5}
      - {center: [39.071, 26.936], radius: 1.5}
      - {center: [40.554, 27.164], radius: 1.5}
      - {center: [27.023, 36.215], radius: 1.5}
      - {center: [28.506, 36.443], radius: 1.5}
      - {center: [29.989, 36.67], radius: 1.5}
      - {center: [31.471, 36.898], radius: 1.5}
      - {center: [32.954, 37.126], radius: 1.5}
      - {center: [34.437, 37.353], radius: 1.5}
      - {center: [35.919, 37.581], radius: 1.5}
      - {center: [37.402, 37.809], radius: 1.5}
      - {center: [38.884, 38.036], radius: 1.5}
      - {center: [30.21, 15.458], radius: 1.5}
      - {center: [29.986, 16.917], radius: 1.5}
      - {center: [29.762, 18.377], radius: 1.5}
      - {center: [29.538, 19.836], radius: 1.5}
      - {center: [29.314, 21.295], radius: 1.5}
      - {center: [29.09, 22.754], radius: 1.5}
      - {center: [28.866, 24.213], radius: 1.5}
      - {center: [28.642, 25.672], radius: 1.5}
      - {center: [28.418, 27.131], radius: 1.5}
      - {center: [28.194, 28.59], radius: 1.5}
      - {center: [27.97, 30.049], radius: 1.5}
      - {center: [27.746, 31.508], radius: 1.5}
      - {center: [27.522, 32.967], radius: 1.5}
      - {center: [27.298, 34.427], radius: 1.5}
      - {center: [27.074, 35.886], radius: 1.5}
      - {center: [26.85, 37.345], radius: 1.5}
      - {center: [26.626, 38.804], radius: 1.5}
      - {center: [26.402, 40.263], radius: 1.5}
      - {center: [26.178, 41.722], radius: 1.5}
      - {center: [25.954, 43.181], radius: 1.5}
      - {center: [25.73, 44.64], radius: 1.5}
      - {center: [25.506, 46.099], radius: 1.5}
    oracle: {waypoints: [[10.557, 28.122], [28.125, 11.875], [29.875, 11.375], [31.875, 11.625], [33.375, 12.875], [44.375, 25.375], [44.625, 27.375], [44.125, 29.375], [41.625, 31.625], [33.789, 31.689]], planned_length: 61.6448, driven_length: 62.5086, optimal_time: 20.8362, step_limit: 126, oracle_steps: 66, min_clearance: 2.6485, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.5542, dispersion: 2.0323, characteristic_dimension: 7.946, tortuosity: 2.6227, score: 0.461}
  - name: bay-easy-028
    dim: 2
    family: bay
    tier: easy
    step_limit: 84
    start: {position: [29.03, 8.905], heading: 1.361}
    target: {center: [26.007, 31.34], radius: 2.0}
    obstacles:
      - {center: [34.241, 26.395], radius: 1.5}
      - {center: [34.041, 27.882], radius: 1.5}
      - {center: [33.841, 29.368], radius: 1.5}
      - {center: [33.64, 30.855], radius: 1.5}
      - {center: [33.44, 32.341], radius: 1.5}
      - {center: [19.376, 24.392], radius: 1.5}
      - {center: [19.175, 25.879], radius: 1.5}
      - {center: [18.975, 27.365], radius: 1.5}
      - {center: [18.775, 28.852], radius: 1.5}
      - {center: [18.574, 30.338], radius: 1.5}
      - {center: [34.241, 26.395], radius: 1.5}
      - {center: [32.755, 26.195], radius: 1.5}
      - {center: [31.268, 25.994], radius: 1.5}
      - {center: [29.781, 25.794], radius: 1.5}
      - {center: [28.295, 25.594], radius: 1.5}
      - {center: [26.808, 25.394], radius: 1.5}
      - {center: [25.322, 25.193], radius: 1.5}
      - {center: [23.835, 24.993], radius: 1.5}
      - {center: [22.349, 24.793], radius: 1.5}
      - {center: [20.862, 24.592], radius: 1.5}
      - {center: [19.376, 24.392], radius: 1.5}
    oracle: {waypoints: [[29.03, 8.905], [15.875, 22.125], [15.375, 23.625], [14.375, 30.875], [15.125, 32.625], [16.375, 33.875], [18.125, 34.375], [19.625, 34.375], [26.007, 31.34]], planned_length: 41.6084, driven_length: 41.9761, optimal_time: 13.992, step_limit: 84, oracle_steps: 45, min_clearance: 2.2188, buffer: 1.0}
    metrics: {closest_obstacle: 2.5051, average_visibility: 6.5399, dispersion: 1.5952, characteristic_dimension: 9.5229, tortuosity: 1.838, score: 0.3891}
  - name: bay-easy-029
    dim: 2
    family: bay
    tier: easy
    step_limit: 125
    start: {position: [36.755, 13.818], heading: 2.494}
    target: {center: [19.793, 29.852], radius: 2.0}
    obstacles:
      - {center: [27.932, 29.727], radius: 1.5}
      - {center: [26.842, 30.758], radius: 1.5}
      - {center: [25.751, 31.788], radius: 1.5}
      - {center: [24.661, 32.819], radius: 1.5}
      - {center: [23.571, 33.849], radius: 1.5}
      - {center: [22.481, 34.88], radius: 1.5}
      - {center: [21.391, 35.91], radius: 1.5}
      - {center: [20.301, 36.941], radius: 1.5}
      - {center: [19.211, 37.971], radius: 1.5}
      - {center: [20.375, 21.734], radius: 1.5}
      - {center: [19.285, 22.764], radius: 1.5}
      - {center: [18.195, 23.795], radius: 1.5}
      - {center: [17.105, 24.825], radius: 1.5}
      - {center: [16.015, 25.856], radius: 1.5}
      - {center: [14.925, 26.886], radius: 1.5}
      - {center: [13.835, 27.916], radius: 1.5}
      - {center: [12.745, 28.947], radius: 1.5}
      - {center: [11.655, 29.977], radius: 1.5}
      - {center: [34.801, 36.994], radius: 1.5}
      - {center: [33.787, 35.922], radius: 1.5}
      - {center: [32.773, 34.849], radius: 1.5}
      - {center: [31.759, 33.776], radius: 1.5}
      - {center: [30.745, 32.703], radius: 1.5}
      - {center: [29.731, 31.631], radius: 1.5}
      - {center: [28.717, 30.558], radius: 1.5}
      - {center: [27.703, 29.485], radius: 1.5}
      - {center: [26.689, 28.413], radius: 1.5}
      - {center: [25.674, 27.34], radius: 1.5}
      - {center: [24.66, 26.267], radius: 1.5}
      - {center: [23.646, 25.194], radius: 1.5}
      - {center: [22.632, 24.122], radius: 1.5}
      - {center: [21.618, 23.049], radius: 1.5}
      - {center: [20.604, 21.976], radius: 1.5}
      - {center: [19.59, 20.903], radius: 1.5}
      - {center: [18.576, 19.831], radius: 1.5}
      - {center: [17.562, 18.758], radius: 1.5}
      - {center: [16.548, 17.685], radius: 1.5}
      - {center: [15.534, 16.612], radius: 1.5}
      - {center: [14.52, 15.54], radius: 1.5}
      - {center: [13.505, 14.467], radius: 1.5}
    oracle: {waypoints: [[36.755, 13.818], [38.875, 37.625], [38.375, 39.125], [36.875, 40.625], [34.875, 41.125], [18.375, 42.125], [16.625, 41.125], [15.375, 39.625], [15.125, 37.625], [15.625, 35.875], [19.793, 29.852]], planned_length: 61.3237, driven_length: 62.1244, optimal_time: 20.7081, step_limit: 125, oracle_steps: 65, min_clearance: 2.6002, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5673, dispersion: 1.7976, characteristic_dimension: 8.0108, tortuosity: 2.6273, score: 0.4536}
  - name: bay-easy-030
    dim: 2
    family: bay
    tier: easy
    step_limit: 127
    start: {position: [39.931, 34.033], heading: -2.45}
    target: {center: [17.991, 22.2], radius: 2.0}
    obstacles:
      - {center: [20.661, 29.889], radius: 1.5}
      - {center: [19.341, 29.177], radius: 1.5}
      - {center: [18.02, 28.465], radius: 1.5}
      - {center: [16.7, 27.753], radius: 1.5}
      - {center: [15.38, 27.041], radius: 1.5}
      - {center: [14.06, 26.328], radius: 1.5}
      - {center: [12.739, 25.616], radius: 1.5}
      - {center: [11.419, 24.904], radius: 1.5}
      - {center: [10.099, 24.192], radius: 1.5}
      - {center: [25.883, 20.207], radius: 1.5}
      - {center: [24.562, 19.495], radius: 1.5}
      - {center: [23.242, 18.783], radius: 1.5}
      - {center: [21.922, 18.071], radius: 1.5}
      - {center: [20.602, 17.359], radius: 1.5}
      - {center: [19.281, 16.647], radius: 1.5}
      - {center: [17.961, 15.935], radius: 1.5}
      - {center: [16.641, 15.223], radius: 1.5}
      - {center: [15.321, 14.511], radius: 1.5}
      - {center: [15.914, 38.69], radius: 1.5}
      - {center: [16.614, 37.391], radius: 1.5}
      - {center: [17.315, 36.092], radius: 1.5}
      - {center: [18.016, 34.792], radius: 1.5}
      - {center: [18.717, 33.493], radius: 1.5}
      - {center: [19.417, 32.194], radius: 1.5}
      - {center: [20.118, 30.895], radius: 1.5}
      - {center: [20.819, 29.595], radius: 1.5}
      - {center: [21.52, 28.296], radius: 1.5}
      - {center: [22.221, 26.997], radius: 1.5}
      - {center: [22.921, 25.698], radius: 1.5}
      - {center: [23.622, 24.398], radius: 1.5}
      - {center: [24.323, 23.099], radius: 1.5}
      - {center: [25.024, 21.8], radius: 1.5}
      - {center: [25.724, 20.501], radius: 1.5}
      - {center: [26.425, 19.201], radius: 1.5}
      - {center: [27.126, 17.902], radius: 1.5}
      - {center: [27.827, 16.603], radius: 1.5}
      - {center: [28.527, 15.303], radius: 1.5}
      - {center: [29.228, 14.004], radius: 1.5}
      - {center: [29.929, 12.705], radius: 1.5}
      - {center: [30.63, 11.406], radius: 1.5}
    oracle: {waypoints: [[39.931, 34.033], [34.375, 9.625], [32.875, 7.875], [31.125, 7.375], [29.375, 7.375], [13.875, 10.625], [12.125, 11.875], [11.125, 13.875], [11.375, 15.875], [12.625, 17.625], [17.991, 22.2]], planned_length: 62.3487, driven_length: 63.0853, optimal_time: 21.0284, step_limit: 127, oracle_steps: 65, min_clearance: 2.5753, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.5829, dispersion: 1.7371, characteristic_dimension: 8.1183, tortuosity: 2.5012, score: 0.4458}
  - name: bay-easy-031
    dim: 2
    family: bay
    tier: easy
    step_limit: 128
    start: {position: [31.161, 7.532], heading: 1.678}
    target: {center: [30.585, 33.238], radius: 2.0}
    obstacles:
      - {center: [36.218, 27.362], radius: 1.5}
      - {center: [36.184, 28.862], radius: 1.5}
      - {center: [36.15, 30.362], radius: 1.5}
      - {center: [36.117, 31.861], radius: 1.5}
      - {center: [36.083, 33.361], radius: 1.5}
      - {center: [36.05, 34.861], radius: 1.5}
      - {center: [36.016, 36.36], radius: 1.5}
      - {center: [35.982, 37.86], radius: 1.5}
      - {center: [35.949, 39.359], radius: 1.5}
      - {center: [25.22, 27.116], radius: 1.5}
      - {center: [25.187, 28.615], radius: 1.5}
      - {center: [25.153, 30.115], radius: 1.5}
      - {center: [25.12, 31.615], radius: 1.5}
      - {center: [25.086, 33.114], radius: 1.5}
      - {center: [25.052, 34.614], radius: 1.5}
      - {center: [25.019, 36.114], radius: 1.5}
      - {center: [24.985, 37.613], radius: 1.5}
      - {center: [24.951, 39.113], radius: 1.5}
      - {center: [46.215, 27.587], radius: 1.5}
      - {center: [44.739, 27.554], radius: 1.5}
      - {center: [43.264, 27.52], radius: 1.5}
      - {center: [41.788, 27.487], radius: 1.5}
      - {center: [40.312, 27.454], radius: 1.5}
      - {center: [38.836, 27.421], radius: 1.5}
      - {center: [37.36, 27.388], radius: 1.5}
      - {center: [35.884, 27.355], radius: 1.5}
      - {center: [34.409, 27.322], radius: 1.5}
      - {center: [32.933, 27.289], radius: 1.5}
      - {center: [31.457, 27.256], radius: 1.5}
      - {center: [29.981, 27.223], radius: 1.5}
      - {center: [28.505, 27.19], radius: 1.5}
      - {center: [27.03, 27.156], radius: 1.5}
      - {center: [25.554, 27.123], radius: 1.5}
      - {center: [24.078, 27.09], radius: 1.5}
      - {center: [22.602, 27.057], radius: 1.5}
      - {center: [21.126, 27.024], radius: 1.5}
      - {center: [19.65, 26.991], radius: 1.5}
      - {center: [18.175, 26.958], radius: 1.5}
      - {center: [16.699, 26.925], radius: 1.5}
      - {center: [15.223, 26.892], radius: 1.5}
    oracle: {waypoints: [[31.161, 7.532], [11.875, 24.375], [11.125, 26.375], [11.375, 28.625], [22.375, 42.375], [24.125, 43.125], [26.125, 43.125], [27.375, 42.375], [30.625, 39.125], [30.585, 33.238]], planned_length: 63.4588, driven_length: 63.6088, optimal_time: 21.2029, step_limit: 128, oracle_steps: 66, min_clearance: 2.592, buffer: 1.0}
    metrics: {closest_obstacle: 2.513, average_visibility: 6.5897, dispersion: 1.8196, characteristic_dimension: 8.0071, tortuosity: 2.468, score: 0.4483}
  - name: bay-easy-032
    dim: 2
    family: bay
    tier: easy
    step_limit: 103
    start: {position: [32.147, 43.287], heading: -1.957}
    target: {center: [29.992, 18.848], radius: 2.0}
    obstacles:
      - {center: [24.044, 25.396], radius: 1.5}
      - {center: [23.912, 23.902], radius: 1.5}
      - {center: [23.78, 22.408], radius: 1.5}
      - {center: [23.648, 20.914], radius: 1.5}
      - {center: [23.517, 19.419], radius: 1.5}
      - {center: [23.385, 17.925], radius: 1.5}
      - {center: [23.253, 16.431], radius: 1.5}
      - {center: [36.994, 24.254], radius: 1.5}
      - {center: [36.862, 22.76], radius: 1.5}
      - {center: [36.73, 21.266], radius: 1.5}
      - {center: [36.598, 19.772], radius: 1.5}
      - {center: [36.466, 18.277], radius: 1.5}
      - {center: [36.335, 16.783], radius: 1.5}
      - {center: [36.203, 15.289], radius: 1.5}
      - {center: [19.063, 25.835], radius: 1.5}
      - {center: [20.495, 25.709], radius: 1.5}
      - {center: [21.927, 25.583], radius: 1.5}
      - {center: [23.359, 25.457], radius: 1.5}
      - {center: [24.791, 25.33], radius: 1.5}
      - {center: [26.223, 25.204], radius: 1.5}
      - {center: [27.655, 25.078], radius: 1.5}
      - {center: [29.087, 24.952], radius: 1.5}
      - {center: [30.519, 24.825], radius: 1.5}
      - {center: [31.951, 24.699], radius: 1.5}
      - {center: [33.383, 24.573], radius: 1.5}
      - {center: [34.814, 24.446], radius: 1.5}
      - {center: [36.246, 24.32], radius: 1.5}
      - {center: [37.678, 24.194], radius: 1.5}
      - {center: [39.11, 24.068], radius: 1.5}
      - {center: [40.542, 23.941], radius: 1.5}
      - {center: [41.974, 23.815], radius: 1.5}
    oracle: {waypoints: [[32.147, 43.287], [15.625, 28.125], [14.875, 26.125], [15.375, 23.875], [19.875, 14.125], [21.125, 12.875], [22.875, 12.375], [24.375, 12.375], [25.625, 13.125], [29.875, 17.375], [29.992, 18.848]], planned_length: 51.6374, driven_length: 51.4416, optimal_time: 17.1472, step_limit: 103, oracle_steps: 53, min_clearance: 2.5233, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6031, dispersion: 1.6923, characteristic_dimension: 9.5171, tortuosity: 2.1047, score: 0.4036}
  - name: bay-easy-033
    dim: 2
    family: bay
    tier: easy
    step_limit: 123
    start: {position: [20.631, 5.86], heading: 1.217}
    target: {center: [19.143, 28.58], radius: 2.0}
    obstacles:
      - {center: [25.023, 22.952], radius: 1.5}
      - {center: [24.925, 24.449], radius: 1.5}
      - {center: [24.827, 25.946], radius: 1.5}
      - {center: [24.729, 27.443], radius: 1.5}
      - {center: [24.631, 28.939], radius: 1.5}
      - {center: [24.533, 30.436], radius: 1.5}
      - {center: [24.435, 31.933], radius: 1.5}
      - {center: [24.337, 33.43], radius: 1.5}
      - {center: [24.239, 34.926], radius: 1.5}
      - {center: [14.047, 22.233], radius: 1.5}
      - {center: [13.949, 23.73], radius: 1.5}
      - {center: [13.851, 25.227], radius: 1.5}
      - {center: [13.753, 26.724], radius: 1.5}
      - {center: [13.655, 28.22], radius: 1.5}
      - {center: [13.556, 29.717], radius: 1.5}
      - {center: [13.458, 31.214], radius: 1.5}
      - {center: [13.36, 32.711], radius: 1.5}
      - {center: [13.262, 34.207], radius: 1.5}
      - {center: [35.002, 23.606], radius: 1.5}
      - {center: [33.529, 23.509], radius: 1.5}
      - {center: [32.056, 23.413], radius: 1.5}
      - {center: [30.583, 23.316], radius: 1.5}
      - {center: [29.11, 23.22], radius: 1.5}
      - {center: [27.637, 23.123], radius: 1.5}
      - {center: [26.164, 23.027], radius: 1.5}
      - {center: [24.691, 22.93], radius: 1.5}
      - {center: [23.218, 22.834], radius: 1.5}
      - {center: [21.745, 22.737], radius: 1.5}
      - {center: [20.271, 22.641], radius: 1.5}
      - {center: [18.798, 22.544], radius: 1.5}
      - {center: [17.325, 22.448], radius: 1.5}
      - {center: [15.852, 22.351], radius: 1.5}
      - {center: [14.379, 22.255], radius: 1.5}
      - {center: [12.906, 22.158], radius: 1.5}
      - {center: [11.433, 22.062], radius: 1.5}
      - {center: [9.96, 21.965], radius: 1.5}
      - {center: [8.487, 21.869], radius: 1.5}
      - {center: [7.014, 21.772], radius: 1.5}
      - {center: [5.541, 21.676], radius: 1.5}
      - {center: [4.068, 21.579], radius: 1.5}
    oracle: {waypoints: [[20.631, 5.86], [38.375, 21.125], [39.125, 23.125], [38.875, 25.125], [37.375, 27.125], [26.625, 38.375], [24.375, 39.125], [22.375, 38.625], [20.125, 36.625], [19.143, 28.58]], planned_length: 61.1669, driven_length: 61.3583, optimal_time: 20.4528, step_limit: 123, oracle_steps: 63, min_clearance: 2.7231, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.57, dispersion: 1.8699, characteristic_dimension: 8.0634, tortuosity: 2.6865, score: 0.456}
  - name: bay-easy-034
    dim: 2
    family: bay
    tier: easy
    step_limit: 127
    start: {position: [26.36, 7.883], heading: 0.969}
    target: {center: [31.136, 32.357], radius: 2.0}
    obstacles:
      - {center: [35.385, 25.415], radius: 1.5}
      - {center: [35.673, 26.887], radius: 1.5}
      - {center: [35.96, 28.359], radius: 1.5}
      - {center: [36.247, 29.832], radius: 1.5}
      - {center: [36.535, 31.304], radius: 1.5}
      - {center: [36.822, 32.776], radius: 1.5}
      - {center: [37.109, 34.248], radius: 1.5}
      - {center: [37.397, 35.72], radius: 1.5}
      - {center: [37.684, 37.193], radius: 1.5}
      - {center: [24.589, 27.522], radius: 1.5}
      - {center: [24.876, 28.994], radius: 1.5}
      - {center: [25.164, 30.466], radius: 1.5}
      - {center: [25.451, 31.939], radius: 1.5}
      - {center: [25.738, 33.411], radius: 1.5}
      - {center: [26.026, 34.883], radius: 1.5}
      - {center: [26.313, 36.355], radius: 1.5}
      - {center: [26.6, 37.827], radius: 1.5}
      - {center: [26.888, 39.3], radius: 1.5}
      - {center: [45.2, 23.499], radius: 1.5}
      - {center: [43.751, 23.782], radius: 1.5}
      - {center: [42.303, 24.065], radius: 1.5}
      - {center: [40.854, 24.348], radius: 1.5}
      - {center: [39.405, 24.63], radius: 1.5}
      - {center: [37.956, 24.913], radius: 1.5}
      - {center: [36.507, 25.196], radius: 1.5}
      - {center: [35.058, 25.479], radius: 1.5}
      - {center: [33.609, 25.761], radius: 1.5}
      - {center: [32.16, 26.044], radius: 1.5}
      - {center: [30.712, 26.327], radius: 1.5}
      - {center: [29.263, 26.61], radius: 1.5}
      - {center: [27.814, 26.893], radius: 1.5}
      - {center: [26.365, 27.175], radius: 1.5}
      - {center: [24.916, 27.458], radius: 1.5}
      - {center: [23.467, 27.741], radius: 1.5}
      - {center: [22.019, 28.024], radius: 1.5}
      - {center: [20.57, 28.306], radius: 1.5}
      - {center: [19.121, 28.589], radius: 1.5}
      - {center: [17.672, 28.872], radius: 1.5}
      - {center: [16.223, 29.155], radius: 1.5}
      - {center: [14.774, 29.437], radius: 1.5}
    oracle: {waypoints: [[26.36, 7.883], [10.875, 27.875], [10.625, 30.125], [11.625, 32.125], [25.125, 43.125], [27.125, 43.375], [28.625, 43.125], [31.125, 40.875], [31.136, 32.357]], planned_length: 62.6193, driven_length: 63.4166, optimal_time: 21.1389, step_limit: 127, oracle_steps: 67, min_clearance: 2.5809, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.5782, dispersion: 1.8571, characteristic_dimension: 8.1519, tortuosity: 2.5112, score: 0.4486}
  - name: bay-easy-035
    dim: 2
    family: bay
    tier: easy
    step_limit: 106
    start: {position: [22.944, 41.866], heading: -1.7}
    target: {center: [29.694, 16.866], radius: 2.0}
    obstacles:
      - {center: [21.854, 20.964], radius: 1.5}
      - {center: [22.245, 19.516], radius: 1.5}
      - {center: [22.636, 18.068], radius: 1.5}
      - {center: [23.027, 16.62], radius: 1.5}
      - {center: [23.418, 15.172], radius: 1.5}
      - {center: [23.809, 13.724], radius: 1.5}
      - {center: [24.2, 12.276], radius: 1.5}
      - {center: [34.405, 24.353], radius: 1.5}
      - {center: [34.796, 22.905], radius: 1.5}
      - {center: [35.187, 21.457], radius: 1.5}
      - {center: [35.578, 20.009], radius: 1.5}
      - {center: [35.969, 18.56], radius: 1.5}
      - {center: [36.36, 17.112], radius: 1.5}
      - {center: [36.751, 15.664], radius: 1.5}
      - {center: [17.027, 19.661], radius: 1.5}
      - {center: [18.415, 20.036], radius: 1.5}
      - {center: [19.803, 20.411], radius: 1.5}
      - {center: [21.191, 20.785], radius: 1.5}
      - {center: [22.578, 21.16], radius: 1.5}
      - {center: [23.966, 21.535], radius: 1.5}
      - {center: [25.354, 21.909], radius: 1.5}
      - {center: [26.742, 22.284], radius: 1.5}
      - {center: [28.13, 22.659], radius: 1.5}
      - {center: [29.517, 23.033], radius: 1.5}
      - {center: [30.905, 23.408], radius: 1.5}
      - {center: [32.293, 23.783], radius: 1.5}
      - {center: [33.681, 24.158], radius: 1.5}
      - {center: [35.069, 24.532], radius: 1.5}
      - {center: [36.456, 24.907], radius: 1.5}
      - {center: [37.844, 25.282], radius: 1.5}
      - {center: [39.232, 25.656], radius: 1.5}
    oracle: {waypoints: [[22.944, 41.866], [42.375, 28.375], [43.375, 26.375], [43.125, 24.125], [40.375, 13.625], [38.875, 12.125], [37.375, 11.625], [35.625, 11.625], [34.375, 12.375], [29.694, 16.866]], planned_length: 52.4065, driven_length: 52.8717, optimal_time: 17.6239, step_limit: 106, oracle_steps: 56, min_clearance: 2.5384, buffer: 1.0}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.602, dispersion: 1.6872, characteristic_dimension: 9.2705, tortuosity: 2.0238, score: 0.4042}
  - name: bay-easy-036
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
    start: {position: [22.635, 8.078], heading: 1.482}
    target: {center: [24.548, 32.033], radius: 2.0}
    obstacles:
      - {center: [31.547, 25.455], radius: 1.5}
      - {center: [31.666, 26.951], radius: 1.5}
      - {center: [31.786, 28.446], radius: 1.5}
      - {center: [31.905, 29.941], radius: 1.5}
      - {center: [32.024, 31.436], radius: 1.5}
      - {center: [16.595, 26.649], radius: 1.5}
      - {center: [16.714, 28.145], radius: 1.5}
      - {center: [16.833, 29.64], radius: 1.5}
      - {center: [16.953, 31.135], radius: 1.5}
      - {center: [17.072, 32.63], radius: 1.5}
      - {center: [31.547, 25.455], radius: 1.5}
      - {center: [30.052, 25.575], radius: 1.5}
      - {center: [28.556, 25.694], radius: 1.5}
      - {center: [27.061, 25.814], radius: 1.5}
      - {center: [25.566, 25.933], radius: 1.5}
      - {center: [24.071, 26.052], radius: 1.5}
      - {center: [22.575, 26.172], radius: 1.5}
      - {center: [21.08, 26.291], radius: 1.5}
      - {center: [19.585, 26.41], radius: 1.5}
      - {center: [18.09, 26.53], radius: 1.5}
      - {center: [16.595, 26.649], radius: 1.5}
    oracle: {waypoints: [[22.635, 8.078], [35.125, 23.375], [35.625, 25.125], [36.125, 32.375], [35.125, 34.125], [33.875, 35.125], [31.625, 35.625], [29.625, 34.875], [24.548, 32.033]], planned_length: 42.7112, driven_length: 43.0741, optimal_time: 14.358, step_limit: 87, oracle_steps: 45, min_clearance: 2.181, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.5551, dispersion: 1.5465, characteristic_dimension: 9.5283, tortuosity: 1.7773, score: 0.3837}
  - name: bay-easy-037
    dim: 2
    family: bay
    tier: easy
    step_limit: 81
    start: {position: [16.257, 11.766], heading: 0.603}
    target: {center: [26.252, 31.463], radius: 2.0}
    obstacles:
      - {center: [30.225, 22.719], radius: 1.5}
      - {center: [30.904, 24.056], radius: 1.5}
      - {center: [31.583, 25.394], radius: 1.5}
      - {center: [32.261, 26.731], radius: 1.5}
      - {center: [32.94, 28.069], radius: 1.5}
      - {center: [16.849, 29.506], radius: 1.5}
      - {center: [17.527, 30.844], radius: 1.5}
      - {center: [18.206, 32.181], radius: 1.5}
      - {center: [18.885, 33.519], radius: 1.5}
      - {center: [19.564, 34.857], radius: 1.5}
      - {center: [30.225, 22.719], radius: 1.5}
      - {center: [28.887, 23.397], radius: 1.5}
      - {center: [27.55, 24.076], radius: 1.5}
      - {center: [26.212, 24.755], radius: 1.5}
      - {center: [24.875, 25.434], radius: 1.5}
      - {center: [23.537, 26.112], radius: 1.5}
      - {center: [22.199, 26.791], radius: 1.5}
      - {center: [20.862, 27.47], radius: 1.5}
      - {center: [19.524, 28.149], radius: 1.5}
      - {center: [18.186, 28.827], radius: 1.5}
      - {center: [16.849, 29.506], radius: 1.5}
    oracle: {waypoints: [[16.257, 11.766], [32.625, 19.375], [33.875, 20.625], [37.125, 27.375], [36.875, 29.375], [36.125, 30.625], [34.625, 31.875], [32.875, 32.125], [26.252, 31.463]], planned_length: 41.1592, driven_length: 40.4975, optimal_time: 13.4992, step_limit: 81, oracle_steps: 42, min_clearance: 2.2192, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.5364, dispersion: 1.6145, characteristic_dimension: 9.5143, tortuosity: 1.8634, score: 0.3913}
  - name: bay-easy-038
    dim: 2
    family: bay
    tier: easy
    step_limit: 86
    start: {position: [23.513, 41.935], heading: -1.13}
    target: {center: [28.951, 18.548], radius: 2.0}
    obstacles:
      - {center: [20.287, 22.693], radius: 1.5}
      - {center: [20.626, 21.232], radius: 1.5}
      - {center: [20.966, 19.771], radius: 1.5}
      - {center: [21.306, 18.31], radius: 1.5}
      - {center: [21.645, 16.849], radius: 1.5}
      - {center: [34.897, 26.09], radius: 1.5}
      - {center: [35.237, 24.629], radius: 1.5}
      - {center: [35.576, 23.168], radius: 1.5}
      - {center: [35.916, 21.707], radius: 1.5}
      - {center: [36.256, 20.246], radius: 1.5}
      - {center: [20.287, 22.693], radius: 1.5}
      - {center: [21.748, 23.033], radius: 1.5}
      - {center: [23.209, 23.373], radius: 1.5}
      - {center: [24.67, 23.712], radius: 1.5}
      - {center: [26.131, 24.052], radius: 1.5}
      - {center: [27.592, 24.392], radius: 1.5}
      - {center: [29.053, 24.731], radius: 1.5}
      - {center: [30.514, 25.071], radius: 1.5}
      - {center: [31.975, 25.411], radius: 1.5}
      - {center: [33.436, 25.75], radius: 1.5}
      - {center: [34.897, 26.09], radius: 1.5}
    oracle: {waypoints: [[23.513, 41.935], [38.375, 28.375], [39.625, 24.375], [40.375, 19.875], [39.875, 18.125], [38.375, 16.625], [36.375, 16.125], [34.625, 16.375], [28.951, 18.548]], planned_length: 42.7178, driven_length: 42.5938, optimal_time: 14.1979, step_limit: 86, oracle_steps: 44, min_clearance: 2.3057, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5576, dispersion: 1.5233, characteristic_dimension: 9.5123, tortuosity: 1.7791, score: 0.3835}
  - name: bay-easy-039
    dim: 2
    family: bay
    tier: easy
    step_limit: 125
    start: {position: [40.095, 29.62], heading: -2.759}
    target: {center: [18.241, 19.952], radius: 2.0}
    obstacles:
      - {center: [21.503, 27.409], radius: 1.5}
      - {center: [20.131, 26.802], radius: 1.5}
      - {center: [18.759, 26.195], radius: 1.5}
      - {center: [17.387, 25.589], radius: 1.5}
      - {center: [16.016, 24.982], radius: 1.5}
      - {center: [14.644, 24.375], radius: 1.5}
      - {center: [13.272, 23.768], radius: 1.5}
      - {center: [11.9, 23.161], radius: 1.5}
      - {center: [10.528, 22.554], radius: 1.5}
      - {center: [25.953, 17.35], radius: 1.5}
      - {center: [24.581, 16.743], radius: 1.5}
      - {center: [23.209, 16.136], radius: 1.5}
      - {center: [21.837, 15.529], radius: 1.5}
      - {center: [20.466, 14.922], radius: 1.5}
      - {center: [19.094, 14.315], radius: 1.5}
      - {center: [17.722, 13.708], radius: 1.5}
      - {center: [16.35, 13.102], radius: 1.5}
      - {center: [14.979, 12.495], radius: 1.5}
      - {center: [17.457, 36.554], radius: 1.5}
      - {center: [18.054, 35.204], radius: 1.5}
      - {center: [18.651, 33.854], radius: 1.5}
      - {center: [19.249, 32.504], radius: 1.5}
      - {center: [19.846, 31.154], radius: 1.5}
      - {center: [20.443, 29.804], radius: 1.5}
      - {center: [21.04, 28.454], radius: 1.5}
      - {center: [21.637, 27.104], radius: 1.5}
      - {center: [22.235, 25.754], radius: 1.5}
      - {center: [22.832, 24.404], radius: 1.5}
      - {center: [23.429, 23.054], radius: 1.5}
      - {center: [24.026, 21.704], radius: 1.5}
      - {center: [24.624, 20.354], radius: 1.5}
      - {center: [25.221, 19.004], radius: 1.5}
      - {center: [25.818, 17.654], radius: 1.5}
      - {center: [26.415, 16.304], radius: 1.5}
      - {center: [27.012, 14.954], radius: 1.5}
      - {center: [27.61, 13.604], radius: 1.5}
      - {center: [28.207, 12.254], radius: 1.5}
      - {center: [28.804, 10.904], radius: 1.5}
      - {center: [29.401, 9.554], radius: 1.5}
      - {center: [29.998, 8.204], radius: 1.5}
    oracle: {waypoints: [[40.095, 29.62], [33.625, 6.125], [32.125, 4.625], [30.375, 4.125], [28.375, 4.375], [12.875, 8.875], [11.375, 10.375], [10.875, 12.375], [11.125, 14.125], [12.375, 15.625], [18.241, 19.952]], planned_length: 61.6589, driven_length: 62.3355, optimal_time: 20.7785, step_limit: 125, oracle_steps: 65, min_clearance: 2.6305, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.4958, dispersion: 2.3065, characteristic_dimension: 6.7041, tortuosity: 2.5802, score: 0.4908}
  - name: bay-easy-040
    dim: 2
    family: bay
    tier: easy
    step_limit: 102
    start: {position: [11.615, 16.852], heading: 0.795}
    target: {center: [32.445, 24.349], radius: 2.0}
    obstacles:
      - {center: [29.001, 16.201], radius: 1.5}
      - {center: [30.412, 16.709], radius: 1.5}
      - {center: [31.823, 17.217], radius: 1.5}
      - {center: [33.235, 17.725], radius: 1.5}
      - {center: [34.646, 18.233], radius: 1.5}
      - {center: [36.057, 18.741], radius: 1.5}
      - {center: [37.469, 19.249], radius: 1.5}
      - {center: [24.598, 28.433], radius: 1.5}
      - {center: [26.009, 28.941], radius: 1.5}
      - {center: [27.421, 29.449], radius: 1.5}
      - {center: [28.832, 29.957], radius: 1.5}
      - {center: [30.243, 30.465], radius: 1.5}
      - {center: [31.655, 30.973], radius: 1.5}
      - {center: [33.066, 31.481], radius: 1.5}
      - {center: [30.694, 11.497], radius: 1.5}
      - {center: [30.207, 12.849], radius: 1.5}
      - {center: [29.72, 14.202], radius: 1.5}
      - {center: [29.233, 15.554], radius: 1.5}
      - {center: [28.747, 16.907], radius: 1.5}
      - {center: [28.26, 18.259], radius: 1.5}
      - {center: [27.773, 19.612], radius: 1.5}
      - {center: [27.286, 20.964], radius: 1.5}
      - {center: [26.799, 22.317], radius: 1.5}
      - {center: [26.312, 23.669], radius: 1.5}
      - {center: [25.826, 25.022], radius: 1.5}
      - {center: [25.339, 26.375], radius: 1.5}
      - {center: [24.852, 27.727], radius: 1.5}
      - {center: [24.365, 29.08], radius: 1.5}
      - {center: [23.878, 30.432], radius: 1.5}
      - {center: [23.391, 31.785], radius: 1.5}
      - {center: [22.905, 33.137], radius: 1.5}
    oracle: {waypoints: [[11.615, 16.852], [29.875, 7.375], [32.375, 7.625], [34.125, 9.125], [41.125, 17.375], [41.625, 19.375], [41.125, 21.125], [39.875, 22.625], [35.375, 24.375], [32.445, 24.349]], planned_length: 49.8023, driven_length: 50.5115, optimal_time: 16.8372, step_limit: 102, oracle_steps: 54, min_clearance: 2.511, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.5792, dispersion: 1.7413, characteristic_dimension: 9.5092, tortuosity: 2.2496, score: 0.4119}
  - name: bay-easy-041
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [15.473, 10.048], heading: 0.652}
    target: {center: [28.337, 32.172], radius: 2.0}
    obstacles:
      - {center: [31.805, 23.215], radius: 1.5}
      - {center: [32.559, 24.512], radius: 1.5}
      - {center: [33.313, 25.809], radius: 1.5}
      - {center: [34.067, 27.105], radius: 1.5}
      - {center: [34.82, 28.402], radius: 1.5}
      - {center: [18.837, 30.755], radius: 1.5}
      - {center: [19.591, 32.051], radius: 1.5}
      - {center: [20.345, 33.348], radius: 1.5}
      - {center: [21.099, 34.645], radius: 1.5}
      - {center: [21.853, 35.942], radius: 1.5}
      - {center: [31.805, 23.215], radius: 1.5}
      - {center: [30.508, 23.969], radius: 1.5}
      - {center: [29.211, 24.723], radius: 1.5}
      - {center: [27.914, 25.477], radius: 1.5}
      - {center: [26.618, 26.231], radius: 1.5}
      - {center: [25.321, 26.985], radius: 1.5}
      - {center: [24.024, 27.739], radius: 1.5}
      - {center: [22.727, 28.493], radius: 1.5}
      - {center: [21.431, 29.247], radius: 1.5}
      - {center: [20.134, 30.001], radius: 1.5}
      - {center: [18.837, 30.755], radius: 1.5}
    oracle: {waypoints: [[15.473, 10.048], [14.625, 31.125], [15.375, 33.125], [18.625, 38.375], [19.875, 39.625], [22.125, 40.125], [24.125, 39.375], [28.375, 34.875], [28.337, 32.172]], planned_length: 44.5062, driven_length: 44.0961, optimal_time: 14.6987, step_limit: 89, oracle_steps: 47, min_clearance: 2.1973, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.6009, dispersion: 1.5444, characteristic_dimension: 9.5076, tortuosity: 1.7391, score: 0.3802}
  - name: bay-easy-042
    dim: 2
    family: bay
    tier: easy
    step_limit: 126
    start: {position: [9.327, 25.36], heading: 0.048}
    target: {center: [32.351, 22.446], radius: 2.0}
    obstacles:
      - {center: [25.707, 17.743], radius: 1.5}
      - {center: [27.196, 17.555], radius: 1.5}
      - {center: [28.684, 17.366], radius: 1.5}
      - {center: [30.172, 17.178], radius: 1.5}
      - {center: [31.66, 16.99], radius: 1.5}
      - {center: [33.148, 16.801], radius: 1.5}
      - {center: [34.636, 16.613], radius: 1.5}
      - {center: [36.124, 16.424], radius: 1.5}
      - {center: [37.612, 16.236], radius: 1.5}
      - {center: [27.089, 28.656], radius: 1.5}
      - {center: [28.577, 28.468], radius: 1.5}
      - {center: [30.065, 28.279], radius: 1.5}
      - {center: [31.553, 28.091], radius: 1.5}
      - {center: [33.041, 27.902], radius: 1.5}
      - {center: [34.529, 27.714], radius: 1.5}
      - {center: [36.017, 27.526], radius: 1.5}
      - {center: [37.506, 27.337], radius: 1.5}
      - {center: [38.994, 27.149], radius: 1.5}
      - {center: [24.452, 7.822], radius: 1.5}
      - {center: [24.637, 9.287], radius: 1.5}
      - {center: [24.822, 10.751], radius: 1.5}
      - {center: [25.008, 12.216], radius: 1.5}
      - {center: [25.193, 13.68], radius: 1.5}
      - {center: [25.379, 15.145], radius: 1.5}
      - {center: [25.564, 16.609], radius: 1.5}
      - {center: [25.749, 18.074], radius: 1.5}
      - {center: [25.935, 19.538], radius: 1.5}
      - {center: [26.12, 21.003], radius: 1.5}
      - {center: [26.305, 22.467], radius: 1.5}
      - {center: [26.491, 23.932], radius: 1.5}
      - {center: [26.676, 25.396], radius: 1.5}
      - {center: [26.861, 26.861], radius: 1.5}
      - {center: [27.047, 28.325], radius: 1.5}
      - {center: [27.232, 29.79], radius: 1.5}
      - {center: [27.418, 31.254], radius: 1.5}
      - {center: [27.603, 32.719], radius: 1.5}
      - {center: [27.788, 34.183], radius: 1.5}
      - {center: [27.974, 35.648], radius: 1.5}
      - {center: [28.159, 37.112], radius: 1.5}
      - {center: [28.344, 38.577], radius: 1.5}
    oracle: {waypoints: [[9.327, 25.36], [26.125, 42.125], [27.875, 42.625], [29.375, 42.625], [31.125, 41.625], [42.625, 29.125], [43.125, 27.125], [42.625, 25.125], [40.125, 22.375], [32.351, 22.446]], planned_length: 61.6675, driven_length: 62.7427, optimal_time: 20.9142, step_limit: 126, oracle_steps: 65, min_clearance: 2.6159, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.5714, dispersion: 1.8306, characteristic_dimension: 8.1029, tortuosity: 2.6572, score: 0.4535}
  - name: bay-easy-043
    dim: 2
    family: bay
    tier: easy
    step_limit: 126
    start: {position: [40.35, 15.973], heading: 3.009}
    target: {center: [17.841, 26.222], radius: 2.0}
    obstacles:
      - {center: [25.58, 28.741], radius: 1.5}
      - {center: [24.215, 29.363], radius: 1.5}
      - {center: [22.85, 29.984], radius: 1.5}
      - {center: [21.485, 30.606], radius: 1.5}
      - {center: [20.12, 31.227], radius: 1.5}
      - {center: [18.755, 31.849], radius: 1.5}
      - {center: [17.389, 32.471], radius: 1.5}
      - {center: [16.024, 33.092], radius: 1.5}
      - {center: [14.659, 33.714], radius: 1.5}
      - {center: [21.022, 18.73], radius: 1.5}
      - {center: [19.657, 19.352], radius: 1.5}
      - {center: [18.292, 19.973], radius: 1.5}
      - {center: [16.927, 20.595], radius: 1.5}
      - {center: [15.561, 21.216], radius: 1.5}
      - {center: [14.196, 21.838], radius: 1.5}
      - {center: [12.831, 22.459], radius: 1.5}
      - {center: [11.466, 23.081], radius: 1.5}
      - {center: [10.101, 23.703], radius: 1.5}
      - {center: [29.724, 37.842], radius: 1.5}
      - {center: [29.112, 36.499], radius: 1.5}
      - {center: [28.501, 35.155], radius: 1.5}
      - {center: [27.889, 33.812], radius: 1.5}
      - {center: [27.277, 32.468], radius: 1.5}
      - {center: [26.666, 31.125], radius: 1.5}
      - {center: [26.054, 29.781], radius: 1.5}
      - {center: [25.442, 28.438], radius: 1.5}
      - {center: [24.83, 27.094], radius: 1.5}
      - {center: [24.219, 25.751], radius: 1.5}
      - {center: [23.607, 24.407], radius: 1.5}
      - {center: [22.995, 23.064], radius: 1.5}
      - {center: [22.384, 21.72], radius: 1.5}
      - {center: [21.772, 20.377], radius: 1.5}
      - {center: [21.16, 19.033], radius: 1.5}
      - {center: [20.548, 17.69], radius: 1.5}
      - {center: [19.937, 16.346], radius: 1.5}
      - {center: [19.325, 15.003], radius: 1.5}
      - {center: [18.713, 13.659], radius: 1.5}
      - {center: [18.102, 12.316], radius: 1.5}
      - {center: [17.49, 10.972], radius: 1.5}
      - {center: [16.878, 9.629], radius: 1.5}
    oracle: {waypoints: [[40.35, 15.973], [33.375, 39.875], [31.875, 41.375], [30.375, 41.875], [28.625, 41.875], [12.625, 37.375], [11.125, 35.875], [10.625, 34.375], [10.625, 32.625], [11.625, 30.875], [17.841, 26.222]], planned_length: 62.2048, driven_length: 62.8029, optimal_time: 20.9343, step_limit: 126, oracle_steps: 66, min_clearance: 2.6093, buffer: 1.0}
    metrics: {closest_obstacle: 2.5197, average_visibility: 6.5809, dispersion: 1.728, characteristic_dimension: 8.0179, tortuosity: 2.5151, score: 0.4473}
  - name: bay-easy-044
    dim: 2
    family: bay
    tier: easy
    step_limit: 83
    start: {position: [41.638, 21.558], heading: 2.934}
    target: {center: [19.23, 24.559], radius: 2.0}
    obstacles:
      - {center: [26.173, 31.196], radius: 1.5}
      - {center: [24.686, 31.395], radius: 1.5}
      - {center: [23.199, 31.594], radius: 1.5}
      - {center: [21.712, 31.793], radius: 1.5}
      - {center: [20.226, 31.992], radius: 1.5}
      - {center: [24.182, 16.329], radius: 1.5}
      - {center: [22.695, 16.528], radius: 1.5}
      - {center: [21.208, 16.727], radius: 1.5}
      - {center: [19.721, 16.926], radius: 1.5}
      - {center: [18.235, 17.125], radius: 1.5}
      - {center: [26.173, 31.196], radius: 1.5}
      - {center: [25.974, 29.709], radius: 1.5}
      - {center: [25.774, 28.222], radius: 1.5}
      - {center: [25.575, 26.736], radius: 1.5}
      - {center: [25.376, 25.249], radius: 1.5}
      - {center: [25.177, 23.762], radius: 1.5}
      - {center: [24.978, 22.275], radius: 1.5}
      - {center: [24.779, 20.789], radius: 1.5}
      - {center: [24.58, 19.302], radius: 1.5}
      - {center: [24.381, 17.815], radius: 1.5}
      - {center: [24.182, 16.329], radius: 1.5}
    oracle: {waypoints: [[41.638, 21.558], [28.875, 34.375], [26.625, 35.375], [19.375, 36.125], [17.625, 35.125], [16.375, 33.625], [16.125, 31.375], [16.875, 29.625], [19.23, 24.559]], planned_length: 41.5613, driven_length: 41.0835, optimal_time: 13.6945, step_limit: 83, oracle_steps: 43, min_clearance: 2.192, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.5407, dispersion: 1.5952, characteristic_dimension: 9.5055, tortuosity: 1.8383, score: 0.3894}
  - name: bay-easy-045
    dim: 2
    family: bay
    tier: easy
    step_limit: 126
    start: {position: [33.738, 9.985], heading: 1.709}
    target: {center: [24.034, 31.559], radius: 2.0}
    obstacles:
      - {center: [31.511, 28.343], radius: 1.5}
      - {center: [30.896, 29.711], radius: 1.5}
      - {center: [30.281, 31.079], radius: 1.5}
      - {center: [29.665, 32.447], radius: 1.5}
      - {center: [29.05, 33.815], radius: 1.5}
      - {center: [28.435, 35.183], radius: 1.5}
      - {center: [27.819, 36.551], radius: 1.5}
      - {center: [27.204, 37.919], radius: 1.5}
      - {center: [26.589, 39.287], radius: 1.5}
      - {center: [21.479, 23.831], radius: 1.5}
      - {center: [20.864, 25.199], radius: 1.5}
      - {center: [20.249, 26.567], radius: 1.5}
      - {center: [19.633, 27.935], radius: 1.5}
      - {center: [19.018, 29.303], radius: 1.5}
      - {center: [18.403, 30.671], radius: 1.5}
      - {center: [17.787, 32.039], radius: 1.5}
      - {center: [17.172, 33.407], radius: 1.5}
      - {center: [16.557, 34.775], radius: 1.5}
      - {center: [40.631, 32.445], radius: 1.5}
      - {center: [39.285, 31.84], radius: 1.5}
      - {center: [37.939, 31.234], radius: 1.5}
      - {center: [36.592, 30.629], radius: 1.5}
      - {center: [35.246, 30.023], radius: 1.5}
      - {center: [33.9, 29.417], radius: 1.5}
      - {center: [32.553, 28.812], radius: 1.5}
      - {center: [31.207, 28.206], radius: 1.5}
      - {center: [29.861, 27.601], radius: 1.5}
      - {center: [28.515, 26.995], radius: 1.5}
      - {center: [27.168, 26.39], radius: 1.5}
      - {center: [25.822, 25.784], radius: 1.5}
      - {center: [24.476, 25.179], radius: 1.5}
      - {center: [23.13, 24.573], radius: 1.5}
      - {center: [21.783, 23.967], radius: 1.5}
      - {center: [20.437, 23.362], radius: 1.5}
      - {center: [19.091, 22.756], radius: 1.5}
      - {center: [17.745, 22.151], radius: 1.5}
      - {center: [16.398, 21.545], radius: 1.5}
      - {center: [15.052, 20.94], radius: 1.5}
      - {center: [13.706, 20.334], radius: 1.5}
      - {center: [12.359, 19.729], radius: 1.5}
    oracle: {waypoints: [[33.738, 9.985], [10.625, 15.875], [9.125, 17.125], [8.125, 19.375], [12.375, 35.375], [13.375, 37.375], [14.875, 38.625], [17.125, 38.875], [18.625, 38.375], [24.125, 32.875], [24.034, 31.559]], planned_length: 61.9522, driven_length: 62.6238, optimal_time: 20.8746, step_limit: 126, oracle_steps: 66, min_clearance: 2.714, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5701, dispersion: 1.7671, characteristic_dimension: 8.0132, tortuosity: 2.6189, score: 0.4525}
  - name: bay-easy-046
    dim: 2
    family: bay
    tier: easy
    step_limit: 127
    start: {position: [12.09, 36.725], heading: -1.126}
    target: {center: [31.247, 19.326], radius: 2.0}
    obstacles:
      - {center: [23.108, 19.288], radius: 1.5}
      - {center: [24.218, 18.28], radius: 1.5}
      - {center: [25.329, 17.271], radius: 1.5}
      - {center: [26.439, 16.263], radius: 1.5}
      - {center: [27.55, 15.254], radius: 1.5}
      - {center: [28.66, 14.246], radius: 1.5}
      - {center: [29.77, 13.237], radius: 1.5}
      - {center: [30.881, 12.229], radius: 1.5}
      - {center: [31.991, 11.221], radius: 1.5}
      - {center: [30.504, 27.431], radius: 1.5}
      - {center: [31.614, 26.423], radius: 1.5}
      - {center: [32.724, 25.414], radius: 1.5}
      - {center: [33.835, 24.406], radius: 1.5}
      - {center: [34.945, 23.397], radius: 1.5}
      - {center: [36.056, 22.389], radius: 1.5}
      - {center: [37.166, 21.38], radius: 1.5}
      - {center: [38.276, 20.372], radius: 1.5}
      - {center: [39.387, 19.363], radius: 1.5}
      - {center: [16.385, 11.886], radius: 1.5}
      - {center: [17.377, 12.979], radius: 1.5}
      - {center: [18.37, 14.071], radius: 1.5}
      - {center: [19.362, 15.164], radius: 1.5}
      - {center: [20.355, 16.257], radius: 1.5}
      - {center: [21.347, 17.35], radius: 1.5}
      - {center: [22.34, 18.442], radius: 1.5}
      - {center: [23.332, 19.535], radius: 1.5}
      - {center: [24.325, 20.628], radius: 1.5}
      - {center: [25.317, 21.721], radius: 1.5}
      - {center: [26.31, 22.813], radius: 1.5}
      - {center: [27.302, 23.906], radius: 1.5}
      - {center: [28.295, 24.999], radius: 1.5}
      - {center: [29.287, 26.092], radius: 1.5}
      - {center: [30.28, 27.184], radius: 1.5}
      - {center: [31.272, 28.277], radius: 1.5}
      - {center: [32.265, 29.37], radius: 1.5}
      - {center: [33.257, 30.463], radius: 1.5}
      - {center: [34.249, 31.555], radius: 1.5}
      - {center: [35.242, 32.648], radius: 1.5}
      - {center: [36.234, 33.741], radius: 1.5}
      - {center: [37.227, 34.834], radius: 1.5}
    oracle: {waypoints: [[12.09, 36.725], [12.375, 10.625], [13.375, 9.125], [14.625, 8.125], [15.875, 7.875], [32.875, 7.125], [34.375, 7.875], [35.625, 9.125], [36.125, 11.375], [35.625, 13.125], [31.247, 19.326]], planned_length: 62.9569, driven_length: 63.4264, optimal_time: 21.1421, step_limit: 127, oracle_steps: 65, min_clearance: 2.557, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.5834, dispersion: 1.7154, characteristic_dimension: 8.034, tortuosity: 2.4328, score: 0.4446}
  - name: bay-easy-047
    dim: 2
    family: bay
    tier: easy
    step_limit: 106
    start: {position: [36.978, 13.06], heading: 2.72}
    target: {center: [19.396, 30.586], radius: 2.0}
    obstacles:
      - {center: [28.234, 30.954], radius: 1.5}
      - {center: [27.172, 32.013], radius: 1.5}
      - {center: [26.11, 33.072], radius: 1.5}
      - {center: [25.047, 34.131], radius: 1.5}
      - {center: [23.985, 35.19], radius: 1.5}
      - {center: [22.923, 36.249], radius: 1.5}
      - {center: [21.86, 37.308], radius: 1.5}
      - {center: [19.056, 21.747], radius: 1.5}
      - {center: [17.994, 22.806], radius: 1.5}
      - {center: [16.932, 23.865], radius: 1.5}
      - {center: [15.869, 24.924], radius: 1.5}
      - {center: [14.807, 25.983], radius: 1.5}
      - {center: [13.745, 27.042], radius: 1.5}
      - {center: [12.682, 28.101], radius: 1.5}
      - {center: [31.764, 34.495], radius: 1.5}
      - {center: [30.749, 33.477], radius: 1.5}
      - {center: [29.735, 32.459], radius: 1.5}
      - {center: [28.72, 31.441], radius: 1.5}
      - {center: [27.705, 30.423], radius: 1.5}
      - {center: [26.69, 29.405], radius: 1.5}
      - {center: [25.675, 28.386], radius: 1.5}
      - {center: [24.66, 27.368], radius: 1.5}
      - {center: [23.645, 26.35], radius: 1.5}
      - {center: [22.631, 25.332], radius: 1.5}
      - {center: [21.616, 24.314], radius: 1.5}
      - {center: [20.601, 23.296], radius: 1.5}
      - {center: [19.586, 22.278], radius: 1.5}
      - {center: [18.571, 21.26], radius: 1.5}
      - {center: [17.556, 20.242], radius: 1.5}
      - {center: [16.541, 19.224], radius: 1.5}
      - {center: [15.527, 18.206], radius: 1.5}
    oracle: {waypoints: [[36.978, 13.06], [14.625, 14.125], [13.125, 14.875], [11.875, 16.125], [8.625, 27.625], [8.625, 29.125], [9.625, 30.875], [11.375, 32.125], [13.875, 32.125], [19.396, 30.586]], planned_length: 51.6712, driven_length: 52.5984, optimal_time: 17.5328, step_limit: 106, oracle_steps: 54, min_clearance: 2.5694, buffer: 1.0}
    metrics: {closest_obstacle: 2.5245, average_visibility: 6.602, dispersion: 1.6442, characteristic_dimension: 9.5254, tortuosity: 2.0814, score: 0.4005}
  - name: bay-easy-048
    dim: 2
    family: bay
    tier: easy
    step_limit: 86
    start: {position: [12.414, 14.731], heading: 0.747}
    target: {center: [30.626, 29.661], radius: 2.0}
    obstacles:
      - {center: [30.74, 20.057], radius: 1.5}
      - {center: [31.9, 21.008], radius: 1.5}
      - {center: [33.06, 21.959], radius: 1.5}
      - {center: [34.22, 22.91], radius: 1.5}
      - {center: [35.38, 23.861], radius: 1.5}
      - {center: [21.231, 31.657], radius: 1.5}
      - {center: [22.391, 32.608], radius: 1.5}
      - {center: [23.551, 33.559], radius: 1.5}
      - {center: [24.711, 34.51], radius: 1.5}
      - {center: [25.871, 35.461], radius: 1.5}
      - {center: [30.74, 20.057], radius: 1.5}
      - {center: [29.789, 21.217], radius: 1.5}
      - {center: [28.838, 22.377], radius: 1.5}
      - {center: [27.887, 23.537], radius: 1.5}
      - {center: [26.937, 24.697], radius: 1.5}
      - {center: [25.986, 25.857], radius: 1.5}
      - {center: [25.035, 27.017], radius: 1.5}
      - {center: [24.084, 28.177], radius: 1.5}
      - {center: [23.133, 29.337], radius: 1.5}
      - {center: [22.182, 30.497], radius: 1.5}
      - {center: [21.231, 31.657], radius: 1.5}
    oracle: {waypoints: [[12.414, 14.731], [32.125, 16.125], [34.625, 17.875], [38.625, 21.375], [39.375, 22.875], [39.625, 23.875], [38.875, 26.125], [34.875, 29.625], [30.626, 29.661]], planned_length: 42.7707, driven_length: 42.8123, optimal_time: 14.2708, step_limit: 86, oracle_steps: 45, min_clearance: 2.2092, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.5752, dispersion: 1.6301, characteristic_dimension: 9.515, tortuosity: 1.8162, score: 0.3878}
  - name: bay-easy-049
    dim: 2
    family: bay
    tier: easy
    step_limit: 101
    start: {position: [35.579, 36.977], heading: -2.492}
    target: {center: [20.992, 19.841], radius: 2.0}
    obstacles:
      - {center: [19.932, 28.623], radius: 1.5}
      - {center: [18.96, 27.481], radius: 1.5}
      - {center: [17.987, 26.339], radius: 1.5}
      - {center: [17.015, 25.197], radius: 1.5}
      - {center: [16.043, 24.055], radius: 1.5}
      - {center: [15.07, 22.912], radius: 1.5}
      - {center: [14.098, 21.77], radius: 1.5}
      - {center: [29.831, 20.197], radius: 1.5}
      - {center: [28.859, 19.054], radius: 1.5}
      - {center: [27.886, 17.912], radius: 1.5}
      - {center: [26.914, 16.77], radius: 1.5}
      - {center: [25.942, 15.628], radius: 1.5}
      - {center: [24.969, 14.486], radius: 1.5}
      - {center: [23.997, 13.344], radius: 1.5}
      - {center: [16.125, 31.864], radius: 1.5}
      - {center: [17.219, 30.933], radius: 1.5}
      - {center: [18.314, 30.001], radius: 1.5}
      - {center: [19.408, 29.069], radius: 1.5}
      - {center: [20.503, 28.137], radius: 1.5}
      - {center: [21.598, 27.205], radius: 1.5}
      - {center: [22.692, 26.274], radius: 1.5}
      - {center: [23.787, 25.342], radius: 1.5}
      - {center: [24.881, 24.41], radius: 1.5}
      - {center: [25.976, 23.478], radius: 1.5}
      - {center: [27.071, 22.546], radius: 1.5}
      - {center: [28.165, 21.615], radius: 1.5}
      - {center: [29.26, 20.683], radius: 1.5}
      - {center: [30.354, 19.751], radius: 1.5}
      - {center: [31.449, 18.819], radius: 1.5}
      - {center: [32.544, 17.887], radius: 1.5}
      - {center: [33.638, 16.956], radius: 1.5}
    oracle: {waypoints: [[35.579, 36.977], [14.875, 35.875], [13.375, 34.875], [12.375, 33.625], [9.875, 21.375], [10.875, 19.125], [12.625, 17.875], [14.875, 17.625], [20.992, 19.841]], planned_length: 50.022, driven_length: 50.1675, optimal_time: 16.7225, step_limit: 101, oracle_steps: 52, min_clearance: 2.5829, buffer: 1.0}
    metrics: {closest_obstacle: 2.5203, average_visibility: 6.5761, dispersion: 1.6832, characteristic_dimension: 9.5237, tortuosity: 2.2228, score: 0.4085}
