layouts:
  - name: bay-medium-000
    dim: 2
    family: bay
    tier: medium
    step_limit: 103
    start: {position: [13.409, 13.763], heading: 0.474}
    target: {center: [30.075, 29.904], radius: 2.0}
    obstacles:
      - {center: [30.287, 21.061], radius: 1.5}
      - {center: [31.365, 22.104], radius: 1.5}
      - {center: [32.442, 23.148], radius: 1.5}
      - {center: [33.52, 24.191], radius: 1.5}
      - {center: [34.597, 25.235], radius: 1.5}
      - {center: [35.675, 26.278], radius: 1.5}
      - {center: [36.752, 27.322], radius: 1.5}
      - {center: [21.243, 30.399], radius: 1.5}
      - {center: [22.321, 31.443], radius: 1.5}
      - {center: [23.398, 32.486], radius: 1.5}
      - {center: [24.476, 33.53], radius: 1.5}
      - {center: [25.553, 34.573], radius: 1.5}
      - {center: [26.631, 35.617], radius: 1.5}
      - {center: [27.708, 36.66], radius: 1.5}
      - {center: [33.766, 17.469], radius: 1.5}
      - {center: [32.766, 18.501], radius: 1.5}
      - {center: [31.766, 19.534], radius: 1.5}
      - {center: [30.766, 20.567], radius: 1.5}
      - {center: [29.765, 21.599], radius: 1.5}
      - {center: [28.765, 22.632], radius: 1.5}
      - {center: [27.765, 23.665], radius: 1.5}
      - {center: [26.765, 24.697], radius: 1.5}
      - {center: [25.765, 25.73], radius: 1.5}
      - {center: [24.765, 26.762], radius: 1.5}
      - {center: [23.765, 27.795], radius: 1.5}
      - {center: [22.765, 28.828], radius: 1.5}
      - {center: [21.765, 29.86], radius: 1.5}
      - {center: [20.765, 30.893], radius: 1.5}
      - {center: [19.765, 31.925], radius: 1.5}
      - {center: [18.765, 32.958], radius: 1.5}
      - {center: [17.765, 33.991], radius: 1.5}
    oracle: {waypoints: [[13.409, 13.763], [34.625, 13.375], [36.125, 14.125], [37.375, 15.375], [40.875, 27.125], [40.625, 28.875], [39.875, 29.875], [38.875, 30.875], [37.375, 31.375], [35.625, 31.375], [30.075, 29.904]], planned_length: 50.4293, driven_length: 51.3923, optimal_time: 17.1308, step_limit: 103, oracle_steps: 53, min_clearance: 2.5336, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.5843, dispersion: 1.7044, characteristic_dimension: 9.5167, tortuosity: 2.1736, score: 0.4073}
  - name: bay-medium-001
    dim: 2
    family: bay
    tier: medium
    step_limit: 89
    start: {position: [15.193, 10.306], heading: 0.928}
    target: {center: [29.106, 32.107], radius: 2.0}
    obstacles:
      - {center: [32.201, 23.014], radius: 1.5}
      - {center: [33.008, 24.279], radius: 1.5}
      - {center: [33.815, 25.543], radius: 1.5}
      - {center: [34.621, 26.808], radius: 1.5}
      - {center: [35.428, 28.072], radius: 1.5}
      - {center: [19.556, 31.084], radius: 1.5}
      - {center: [20.363, 32.348], radius: 1.5}
      - {center: [21.17, 33.613], radius: 1.5}
      - {center: [21.977, 34.877], radius: 1.5}
      - {center: [22.784, 36.142], radius: 1.5}
      - {center: [32.201, 23.014], radius: 1.5}
      - {center: [30.936, 23.821], radius: 1.5}
      - {center: [29.672, 24.628], radius: 1.5}
      - {center: [28.407, 25.435], radius: 1.5}
      - {center: [27.143, 26.242], radius: 1.5}
      - {center: [25.878, 27.049], radius: 1.5}
      - {center: [24.614, 27.856], radius: 1.5}
      - {center: [23.35, 28.663], radius: 1.5}
      - {center: [22.085, 29.47], radius: 1.5}
      - {center: [20.821, 30.277], radius: 1.5}
      - {center: [19.556, 31.084], radius: 1.5}
    oracle: {waypoints: [[15.193, 10.306], [15.375, 31.625], [16.125, 33.375], [20.125, 39.375], [21.875, 40.125], [23.125, 40.375], [25.375, 39.375], [29.125, 34.375], [29.106, 32.107]], planned_length: 44.5938, driven_length: 44.0244, optimal_time: 14.6748, step_limit: 89, oracle_steps: 46, min_clearance: 2.1813, buffer: 1.0}
    metrics: {closest_obstacle: 2.5064, average_visibility: 6.5944, dispersion: 1.5778, characteristic_dimension: 9.5096, tortuosity: 1.7243, score: 0.3801}
  - name: bay-medium-002
    dim: 2
    family: bay
    tier: medium
    step_limit: 127
    start: {position: [35.951, 11.509], heading: 2.455}
    target: {center: [19.721, 31.503], radius: 2.0}
    obstacles:
      - {center: [27.773, 30.311], radius: 1.5}
      - {center: [26.827, 31.476], radius: 1.5}
      - {center: [25.882, 32.64], radius: 1.5}
      - {center: [24.937, 33.805], radius: 1.5}
      - {center: [23.991, 34.97], radius: 1.5}
      - {center: [23.046, 36.134], radius: 1.5}
      - {center: [22.101, 37.299], radius: 1.5}
      - {center: [21.155, 38.464], radius: 1.5}
      - {center: [20.21, 39.628], radius: 1.5}
      - {center: [19.232, 23.379], radius: 1.5}
      - {center: [18.287, 24.543], radius: 1.5}
      - {center: [17.341, 25.708], radius: 1.5}
      - {center: [16.396, 26.873], radius: 1.5}
      - {center: [15.451, 28.037], radius: 1.5}
      - {center: [14.505, 29.202], radius: 1.5}
      - {center: [13.56, 30.366], radius: 1.5}
      - {center: [12.615, 31.531], radius: 1.5}
      - {center: [11.669, 32.696], radius: 1.5}
      - {center: [35.537, 36.614], radius: 1.5}
      - {center: [34.391, 35.683], radius: 1.5}
      - {center: [33.244, 34.753], radius: 1.5}
      - {center: [32.098, 33.823], radius: 1.5}
      - {center: [30.952, 32.892], radius: 1.5}
      - {center: [29.806, 31.962], radius: 1.5}
      - {center: [28.66, 31.032], radius: 1.5}
      - {center: [27.514, 30.101], radius: 1.5}
      - {center: [26.368, 29.171], radius: 1.5}
      - {center: [25.222, 28.24], radius: 1.5}
      - {center: [24.075, 27.31], radius: 1.5}
      - {center: [22.929, 26.38], radius: 1.5}
      - {center: [21.783, 25.449], radius: 1.5}
      - {center: [20.637, 24.519], radius: 1.5}
      - {center: [19.491, 23.589], radius: 1.5}
      - {center: [18.345, 22.658], radius: 1.5}
      - {center: [17.199, 21.728], radius: 1.5}
      - {center: [16.053, 20.798], radius: 1.5}
      - {center: [14.906, 19.867], radius: 1.5}
      - {center: [13.76, 18.937], radius: 1.5}
      - {center: [12.614, 18.007], radius: 1.5}
      - {center: [11.468, 17.076], radius: 1.5}
    oracle: {waypoints: [[35.951, 11.509], [10.125, 13.125], [8.625, 14.125], [7.625, 15.625], [7.375, 17.375], [7.625, 33.875], [8.625, 35.375], [10.125, 36.625], [12.375, 36.875], [14.375, 35.875], [19.721, 31.503]], planned_length: 62.9131, driven_length: 63.0773, optimal_time: 21.0258, step_limit: 127, oracle_steps: 65, min_clearance: 2.5175, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.5856, dispersion: 1.7233, characteristic_dimension: 8.117, tortuosity: 2.443, score: 0.4435}
  - name: bay-medium-003
    dim: 2
    family: bay
    tier: medium
    step_limit: 125
    start: {position: [40.055, 19.357], heading: 2.506}
    target: {center: [18.816, 25.425], radius: 2.0}
    obstacles:
      - {center: [26.096, 29.065], radius: 1.5}
      - {center: [24.654, 29.477], radius: 1.5}
      - {center: [23.211, 29.89], radius: 1.5}
      - {center: [21.769, 30.302], radius: 1.5}
      - {center: [20.327, 30.714], radius: 1.5}
      - {center: [18.884, 31.126], radius: 1.5}
      - {center: [17.442, 31.538], radius: 1.5}
      - {center: [16.0, 31.95], radius: 1.5}
      - {center: [14.558, 32.362], radius: 1.5}
      - {center: [23.074, 18.489], radius: 1.5}
      - {center: [21.632, 18.901], radius: 1.5}
      - {center: [20.189, 19.313], radius: 1.5}
      - {center: [18.747, 19.725], radius: 1.5}
      - {center: [17.305, 20.137], radius: 1.5}
      - {center: [15.862, 20.549], radius: 1.5}
      - {center: [14.42, 20.961], radius: 1.5}
      - {center: [12.978, 21.373], radius: 1.5}
      - {center: [11.536, 21.785], radius: 1.5}
      - {center: [28.843, 38.681], radius: 1.5}
      - {center: [28.437, 37.261], radius: 1.5}
      - {center: [28.032, 35.842], radius: 1.5}
      - {center: [27.626, 34.422], radius: 1.5}
      - {center: [27.221, 33.003], radius: 1.5}
      - {center: [26.815, 31.584], radius: 1.5}
      - {center: [26.41, 30.164], radius: 1.5}
      - {center: [26.004, 28.745], radius: 1.5}
      - {center: [25.599, 27.325], radius: 1.5}
      - {center: [25.193, 25.906], radius: 1.5}
      - {center: [24.788, 24.487], radius: 1.5}
      - {center: [24.382, 23.067], radius: 1.5}
      - {center: [23.977, 21.648], radius: 1.5}
      - {center: [23.571, 20.228], radius: 1.5}
      - {center: [23.165, 18.809], radius: 1.5}
      - {center: [22.76, 17.39], radius: 1.5}
      - {center: [22.354, 15.97], radius: 1.5}
      - {center: [21.949, 14.551], radius: 1.5}
      - {center: [21.543, 13.132], radius: 1.5}
      - {center: [21.138, 11.712], radius: 1.5}
      - {center: [20.732, 10.293], radius: 1.5}
      - {center: [20.327, 8.873], radius: 1.5}
    oracle: {waypoints: [[40.055, 19.357], [22.125, 5.125], [20.375, 4.625], [18.125, 5.375], [8.375, 15.625], [7.375, 22.375], [8.125, 24.125], [9.375, 25.375], [11.375, 25.875], [18.816, 25.425]], planned_length: 61.2416, driven_length: 62.0824, optimal_time: 20.6941, step_limit: 125, oracle_steps: 66, min_clearance: 2.2874, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.5669, dispersion: 2.0407, characteristic_dimension: 7.3731, tortuosity: 2.7725, score: 0.4751}
  - name: bay-medium-004
    dim: 2
    family: bay
    tier: medium
    step_limit: 86
    start: {position: [11.186, 15.784], heading: 0.716}
    target: {center: [31.196, 28.37], radius: 2.0}
    obstacles:
      - {center: [30.11, 18.827], radius: 1.5}
      - {center: [31.38, 19.625], radius: 1.5}
      - {center: [32.65, 20.424], radius: 1.5}
      - {center: [33.919, 21.222], radius: 1.5}
      - {center: [35.189, 22.021], radius: 1.5}
      - {center: [22.124, 31.524], radius: 1.5}
      - {center: [23.394, 32.322], radius: 1.5}
      - {center: [24.663, 33.121], radius: 1.5}
      - {center: [25.933, 33.92], radius: 1.5}
      - {center: [27.203, 34.718], radius: 1.5}
      - {center: [30.11, 18.827], radius: 1.5}
      - {center: [29.312, 20.096], radius: 1.5}
      - {center: [28.513, 21.366], radius: 1.5}
      - {center: [27.714, 22.636], radius: 1.5}
      - {center: [26.916, 23.905], radius: 1.5}
      - {center: [26.117, 25.175], radius: 1.5}
      - {center: [25.318, 26.445], radius: 1.5}
      - {center: [24.52, 27.715], radius: 1.5}
      - {center: [23.721, 28.984], radius: 1.5}
      - {center: [22.923, 30.254], radius: 1.5}
      - {center: [22.124, 31.524], radius: 1.5}
    oracle: {waypoints: [[11.186, 15.784], [30.625, 14.625], [32.375, 15.375], [38.125, 19.125], [39.125, 20.625], [39.375, 22.625], [38.375, 24.625], [33.625, 28.375], [31.196, 28.37]], planned_length: 42.7775, driven_length: 42.5445, optimal_time: 14.1815, step_limit: 86, oracle_steps: 45, min_clearance: 2.1606, buffer: 1.0}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.5738, dispersion: 1.6532, characteristic_dimension: 9.5248, tortuosity: 1.8096, score: 0.3875}
  - name: bay-medium-005
    dim: 2
    family: bay
    tier: medium
    step_limit: 86
    start: {position: [39.584, 17.498], heading: 2.751}
    target: {center: [16.339, 19.72], radius: 2.0}
    obstacles:
      - {center: [23.025, 26.615], radius: 1.5}
      - {center: [21.532, 26.758], radius: 1.5}
      - {center: [20.039, 26.901], radius: 1.5}
      - {center: [18.546, 27.044], radius: 1.5}
      - {center: [17.053, 27.186], radius: 1.5}
      - {center: [21.598, 11.683], radius: 1.5}
      - {center: [20.104, 11.826], radius: 1.5}
      - {center: [18.611, 11.969], radius: 1.5}
      - {center: [17.118, 12.112], radius: 1.5}
      - {center: [15.625, 12.255], radius: 1.5}
      - {center: [23.025, 26.615], radius: 1.5}
      - {center: [22.883, 25.122], radius: 1.5}
      - {center: [22.74, 23.629], radius: 1.5}
      - {center: [22.597, 22.136], radius: 1.5}
      - {center: [22.454, 20.643], radius: 1.5}
      - {center: [22.311, 19.149], radius: 1.5}
      - {center: [22.169, 17.656], radius: 1.5}
      - {center: [22.026, 16.163], radius: 1.5}
      - {center: [21.883, 14.67], radius: 1.5}
      - {center: [21.74, 13.177], radius: 1.5}
      - {center: [21.598, 11.683], radius: 1.5}
    oracle: {waypoints: [[39.584, 17.498], [24.875, 30.375], [20.125, 31.125], [16.375, 31.375], [14.375, 30.375], [13.125, 28.625], [12.875, 26.625], [13.625, 24.875], [16.339, 19.72]], planned_length: 42.2483, driven_length: 42.528, optimal_time: 14.176, step_limit: 86, oracle_steps: 44, min_clearance: 2.3732, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.5508, dispersion: 1.5882, characteristic_dimension: 9.5349, tortuosity: 1.8093, score: 0.3867}
  - name: bay-medium-006
    dim: 2
    family: bay
    tier: medium
    step_limit: 128
    start: {position: [27.627, 40.894], heading: -1.46}
    target: {center: [31.451, 15.994], radius: 2.0}
    obstacles:
      - {center: [25.104, 21.09], radius: 1.5}
      - {center: [25.332, 19.607], radius: 1.5}
      - {center: [25.56, 18.125], radius: 1.5}
      - {center: [25.787, 16.642], radius: 1.5}
      - {center: [26.015, 15.159], radius: 1.5}
      - {center: [26.243, 13.677], radius: 1.5}
      - {center: [26.47, 12.194], radius: 1.5}
      - {center: [26.698, 10.712], radius: 1.5}
      - {center: [26.926, 9.229], radius: 1.5}
      - {center: [35.977, 22.76], radius: 1.5}
      - {center: [36.204, 21.277], radius: 1.5}
      - {center: [36.432, 19.795], radius: 1.5}
      - {center: [36.66, 18.312], radius: 1.5}
      - {center: [36.887, 16.829], radius: 1.5}
      - {center: [37.115, 15.347], radius: 1.5}
      - {center: [37.343, 13.864], radius: 1.5}
      - {center: [37.571, 12.382], radius: 1.5}
      - {center: [37.798, 10.899], radius: 1.5}
      - {center: [15.22, 19.572], radius: 1.5}
      - {center: [16.679, 19.796], radius: 1.5}
      - {center: [18.138, 20.02], radius: 1.5}
      - {center: [19.597, 20.244], radius: 1.5}
      - {center: [21.056, 20.468], radius: 1.5}
      - {center: [22.515, 20.692], radius: 1.5}
      - {center: [23.974, 20.916], radius: 1.5}
      - {center: [25.434, 21.14], radius: 1.5}
      - {center: [26.893, 21.365], radius: 1.5}
      - {center: [28.352, 21.589], radius: 1.5}
      - {center: [29.811, 21.813], radius: 1.5}
      - {center: [31.27, 22.037], radius: 1.5}
      - {center: [32.729, 22.261], radius: 1.5}
      - {center: [34.188, 22.485], radius: 1.5}
      - {center: [35.647, 22.709], radius: 1.5}
      - {center: [37.106, 22.933], radius: 1.5}
      - {center: [38.565, 23.157], radius: 1.5}
      - {center: [40.024, 23.382], radius: 1.5}
      - {center: [41.483, 23.606], radius: 1.5}
      - {center: [42.942, 23.83], radius: 1.5}
      - {center: [44.402, 24.054], radius: 1.5}
      - {center: [45.861, 24.278], radius: 1.5}
    oracle: {waypoints: [[27.627, 40.894], [11.625, 21.625], [11.125, 19.875], [11.375, 17.875], [13.125, 15.875], [24.875, 5.625], [26.625, 5.125], [28.625, 5.375], [31.125, 7.625], [31.451, 15.994]], planned_length: 62.7071, driven_length: 63.5928, optimal_time: 21.1976, step_limit: 128, oracle_steps: 66, min_clearance: 2.5982, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.5628, dispersion: 1.9921, characteristic_dimension: 7.7295, tortuosity: 2.4892, score: 0.4595}
  - name: bay-medium-007
    dim: 2
    family: bay
    tier: medium
    step_limit: 82
    start: {position: [16.241, 39.17], heading: -1.104}
    target: {center: [25.92, 19.339], radius: 2.0}
    obstacles:
      - {center: [16.548, 21.442], radius: 1.5}
      - {center: [17.206, 20.094], radius: 1.5}
      - {center: [17.864, 18.746], radius: 1.5}
      - {center: [18.522, 17.398], radius: 1.5}
      - {center: [19.18, 16.05], radius: 1.5}
      - {center: [30.028, 28.021], radius: 1.5}
      - {center: [30.686, 26.673], radius: 1.5}
      - {center: [31.344, 25.325], radius: 1.5}
      - {center: [32.002, 23.977], radius: 1.5}
      - {center: [32.66, 22.629], radius: 1.5}
      - {center: [16.548, 21.442], radius: 1.5}
      - {center: [17.896, 22.1], radius: 1.5}
      - {center: [19.244, 22.757], radius: 1.5}
      - {center: [20.592, 23.415], radius: 1.5}
      - {center: [21.94, 24.073], radius: 1.5}
      - {center: [23.288, 24.731], radius: 1.5}
      - {center: [24.636, 25.389], radius: 1.5}
      - {center: [25.984, 26.047], radius: 1.5}
      - {center: [27.332, 26.705], radius: 1.5}
      - {center: [28.68, 27.363], radius: 1.5}
      - {center: [30.028, 28.021], radius: 1.5}
    oracle: {waypoints: [[16.241, 39.17], [12.375, 21.125], [13.375, 18.375], [15.875, 13.625], [17.125, 12.375], [19.625, 11.875], [21.375, 12.625], [25.125, 16.125], [25.92, 19.339]], planned_length: 41.41, driven_length: 40.8252, optimal_time: 13.6084, step_limit: 82, oracle_steps: 43, min_clearance: 2.2578, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.5518, dispersion: 1.6766, characteristic_dimension: 9.5072, tortuosity: 1.8766, score: 0.3934}
  - name: bay-medium-008
    dim: 2
    family: bay
    tier: medium
    step_limit: 87
    start: {position: [34.342, 39.133], heading: -1.937}
    target: {center: [20.335, 18.333], radius: 2.0}
    obstacles:
      - {center: [17.466, 27.499], radius: 1.5}
      - {center: [16.628, 26.254], radius: 1.5}
      - {center: [15.79, 25.01], radius: 1.5}
      - {center: [14.952, 23.766], radius: 1.5}
      - {center: [14.114, 22.522], radius: 1.5}
      - {center: [29.907, 19.12], radius: 1.5}
      - {center: [29.069, 17.876], radius: 1.5}
      - {center: [28.232, 16.632], radius: 1.5}
      - {center: [27.394, 15.387], radius: 1.5}
      - {center: [26.556, 14.143], radius: 1.5}
      - {center: [17.466, 27.499], radius: 1.5}
      - {center: [18.71, 26.661], radius: 1.5}
      - {center: [19.954, 25.823], radius: 1.5}
      - {center: [21.198, 24.985], radius: 1.5}
      - {center: [22.442, 24.147], radius: 1.5}
      - {center: [23.686, 23.309], radius: 1.5}
      - {center: [24.931, 22.471], radius: 1.5}
      - {center: [26.175, 21.634], radius: 1.5}
      - {center: [27.419, 20.796], radius: 1.5}
      - {center: [28.663, 19.958], radius: 1.5}
      - {center: [29.907, 19.12], radius: 1.5}
    oracle: {waypoints: [[34.342, 39.133], [34.125, 18.625], [33.375, 16.875], [29.375, 11.125], [27.625, 10.125], [25.375, 10.125], [24.125, 10.875], [20.375, 14.875], [20.335, 18.333]], planned_length: 44.082, driven_length: 43.3438, optimal_time: 14.4479, step_limit: 87, oracle_steps: 45, min_clearance: 2.1818, buffer: 1.0}
    metrics: {closest_obstacle: 2.5086, average_visibility: 6.5961, dispersion: 1.573, characteristic_dimension: 9.5122, tortuosity: 1.7579, score: 0.382}
  - name: bay-medium-009
    dim: 2
    family: bay
    tier: medium
    step_limit: 101
    start: {position: [27.087, 7.444], heading: 2.202}
    target: {center: [23.674, 29.352], radius: 2.0}
    obstacles:
      - {center: [31.02, 24.424], radius: 1.5}
      - {center: [30.79, 25.906], radius: 1.5}
      - {center: [30.559, 27.388], radius: 1.5}
      - {center: [30.328, 28.87], radius: 1.5}
      - {center: [30.097, 30.352], radius: 1.5}
      - {center: [29.866, 31.834], radius: 1.5}
      - {center: [29.635, 33.316], radius: 1.5}
      - {center: [18.175, 22.423], radius: 1.5}
      - {center: [17.944, 23.905], radius: 1.5}
      - {center: [17.714, 25.387], radius: 1.5}
      - {center: [17.483, 26.869], radius: 1.5}
      - {center: [17.252, 28.351], radius: 1.5}
      - {center: [17.021, 29.833], radius: 1.5}
      - {center: [16.79, 31.316], radius: 1.5}
      - {center: [35.961, 25.193], radius: 1.5}
      - {center: [34.54, 24.972], radius: 1.5}
      - {center: [33.12, 24.751], radius: 1.5}
      - {center: [31.7, 24.529], radius: 1.5}
      - {center: [30.279, 24.308], radius: 1.5}
      - {center: [28.859, 24.087], radius: 1.5}
      - {center: [27.439, 23.866], radius: 1.5}
      - {center: [26.018, 23.644], radius: 1.5}
      - {center: [24.598, 23.423], radius: 1.5}
      - {center: [23.178, 23.202], radius: 1.5}
      - {center: [21.757, 22.981], radius: 1.5}
      - {center: [20.337, 22.759], radius: 1.5}
      - {center: [18.916, 22.538], radius: 1.5}
      - {center: [17.496, 22.317], radius: 1.5}
      - {center: [16.076, 22.096], radius: 1.5}
      - {center: [14.655, 21.874], radius: 1.5}
      - {center: [13.235, 21.653], radius: 1.5}
    oracle: {waypoints: [[27.087, 7.444], [39.875, 23.625], [40.125, 25.875], [39.125, 27.875], [32.125, 36.625], [30.375, 37.375], [28.625, 37.375], [26.875, 36.375], [23.625, 31.625], [23.674, 29.352]], planned_length: 50.0281, driven_length: 50.3638, optimal_time: 16.7879, step_limit: 101, oracle_steps: 54, min_clearance: 2.5037, buffer: 1.0}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.5839, dispersion: 1.7426, characteristic_dimension: 9.5225, tortuosity: 2.2563, score: 0.4116}
  - name: bay-medium-010
    dim: 2
    family: bay
    tier: medium
    step_limit: 125
    start: {position: [8.214, 30.912], heading: -0.361}
    target: {center: [31.376, 24.756], radius: 2.0}
    obstacles:
      - {center: [24.165, 20.982], radius: 1.5}
      - {center: [25.615, 20.596], radius: 1.5}
      - {center: [27.064, 20.211], radius: 1.5}
      - {center: [28.514, 19.826], radius: 1.5}
      - {center: [29.964, 19.441], radius: 1.5}
      - {center: [31.413, 19.055], radius: 1.5}
      - {center: [32.863, 18.67], radius: 1.5}
      - {center: [34.313, 18.285], radius: 1.5}
      - {center: [35.762, 17.9], radius: 1.5}
      - {center: [26.99, 31.613], radius: 1.5}
      - {center: [28.44, 31.227], radius: 1.5}
      - {center: [29.89, 30.842], radius: 1.5}
      - {center: [31.339, 30.457], radius: 1.5}
      - {center: [32.789, 30.072], radius: 1.5}
      - {center: [34.239, 29.686], radius: 1.5}
      - {center: [35.688, 29.301], radius: 1.5}
      - {center: [37.138, 28.916], radius: 1.5}
      - {center: [38.588, 28.531], radius: 1.5}
      - {center: [21.596, 11.317], radius: 1.5}
      - {center: [21.976, 12.744], radius: 1.5}
      - {center: [22.355, 14.171], radius: 1.5}
      - {center: [22.734, 15.597], radius: 1.5}
      - {center: [23.113, 17.024], radius: 1.5}
      - {center: [23.492, 18.451], radius: 1.5}
      - {center: [23.871, 19.877], radius: 1.5}
      - {center: [24.25, 21.304], radius: 1.5}
      - {center: [24.63, 22.731], radius: 1.5}
      - {center: [25.009, 24.157], radius: 1.5}
      - {center: [25.388, 25.584], radius: 1.5}
      - {center: [25.767, 27.011], radius: 1.5}
      - {center: [26.146, 28.437], radius: 1.5}
      - {center: [26.525, 29.864], radius: 1.5}
      - {center: [26.905, 31.291], radius: 1.5}
      - {center: [27.284, 32.717], radius: 1.5}
      - {center: [27.663, 34.144], radius: 1.5}
      - {center: [28.042, 35.571], radius: 1.5}
      - {center: [28.421, 36.997], radius: 1.5}
      - {center: [28.8, 38.424], radius: 1.5}
      - {center: [29.179, 39.851], radius: 1.5}
      - {center: [29.559, 41.277], radius: 1.5}
    oracle: {waypoints: [[8.214, 30.912], [27.875, 45.125], [30.125, 45.375], [31.625, 44.875], [33.125, 43.375], [42.375, 30.125], [42.625, 28.875], [42.625, 27.375], [41.625, 25.875], [40.625, 24.875], [38.375, 24.375], [31.376, 24.756]], planned_length: 61.692, driven_length: 62.2005, optimal_time: 20.7335, step_limit: 125, oracle_steps: 65, min_clearance: 2.6262, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.5336, dispersion: 2.0968, characteristic_dimension: 7.2231, tortuosity: 2.5741, score: 0.4749}
  - name: bay-medium-011
    dim: 2
    family: bay
    tier: medium
    step_limit: 125
    start: {position: [42.451, 21.32], heading: 3.023}
    target: {center: [18.791, 22.782], radius: 2.0}
    obstacles:
      - {center: [25.119, 27.901], radius: 1.5}
      - {center: [23.622, 27.994], radius: 1.5}
      - {center: [22.124, 28.086], radius: 1.5}
      - {center: [20.627, 28.179], radius: 1.5}
      - {center: [19.13, 28.271], radius: 1.5}
      - {center: [17.633, 28.364], radius: 1.5}
      - {center: [16.136, 28.456], radius: 1.5}
      - {center: [14.639, 28.549], radius: 1.5}
      - {center: [13.142, 28.641], radius: 1.5}
      - {center: [24.44, 16.922], radius: 1.5}
      - {center: [22.943, 17.014], radius: 1.5}
      - {center: [21.446, 17.107], radius: 1.5}
      - {center: [19.949, 17.199], radius: 1.5}
      - {center: [18.452, 17.292], radius: 1.5}
      - {center: [16.955, 17.384], radius: 1.5}
      - {center: [15.457, 17.477], radius: 1.5}
      - {center: [13.96, 17.569], radius: 1.5}
      - {center: [12.463, 17.662], radius: 1.5}
      - {center: [25.735, 37.882], radius: 1.5}
      - {center: [25.644, 36.409], radius: 1.5}
      - {center: [25.553, 34.935], radius: 1.5}
      - {center: [25.462, 33.462], radius: 1.5}
      - {center: [25.371, 31.989], radius: 1.5}
      - {center: [25.28, 30.515], radius: 1.5}
      - {center: [25.189, 29.042], radius: 1.5}
      - {center: [25.098, 27.568], radius: 1.5}
      - {center: [25.007, 26.095], radius: 1.5}
      - {center: [24.916, 24.622], radius: 1.5}
      - {center: [24.825, 23.148], radius: 1.5}
      - {center: [24.734, 21.675], radius: 1.5}
      - {center: [24.643, 20.201], radius: 1.5}
      - {center: [24.552, 18.728], radius: 1.5}
      - {center: [24.461, 17.255], radius: 1.5}
      - {center: [24.37, 15.781], radius: 1.5}
      - {center: [24.279, 14.308], radius: 1.5}
      - {center: [24.188, 12.835], radius: 1.5}
      - {center: [24.097, 11.361], radius: 1.5}
      - {center: [24.006, 9.888], radius: 1.5}
      - {center: [23.915, 8.414], radius: 1.5}
      - {center: [23.824, 6.941], radius: 1.5}
    oracle: {waypoints: [[42.451, 21.32], [26.375, 3.625], [24.375, 2.875], [22.625, 2.875], [20.875, 4.125], [9.125, 15.125], [8.375, 17.125], [8.625, 19.375], [10.625, 21.625], [18.791, 22.782]], planned_length: 61.6969, driven_length: 62.2532, optimal_time: 20.7511, step_limit: 125, oracle_steps: 65, min_clearance: 2.6997, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.441, dispersion: 2.25, characteristic_dimension: 5.4456, tortuosity: 2.6027, score: 0.5145}
  - name: bay-medium-012
    dim: 2
    family: bay
    tier: medium
    step_limit: 83
    start: {position: [10.079, 17.853], heading: 0.466}
    target: {center: [31.227, 25.264], radius: 2.0}
    obstacles:
      - {center: [28.046, 16.202], radius: 1.5}
      - {center: [29.461, 16.698], radius: 1.5}
      - {center: [30.877, 17.194], radius: 1.5}
      - {center: [32.292, 17.69], radius: 1.5}
      - {center: [33.708, 18.186], radius: 1.5}
      - {center: [23.084, 30.358], radius: 1.5}
      - {center: [24.5, 30.854], radius: 1.5}
      - {center: [25.916, 31.35], radius: 1.5}
      - {center: [27.331, 31.846], radius: 1.5}
      - {center: [28.747, 32.342], radius: 1.5}
      - {center: [28.046, 16.202], radius: 1.5}
      - {center: [27.549, 17.617], radius: 1.5}
      - {center: [27.053, 19.033], radius: 1.5}
      - {center: [26.557, 20.449], radius: 1.5}
      - {center: [26.061, 21.864], radius: 1.5}
      - {center: [25.565, 23.28], radius: 1.5}
      - {center: [25.069, 24.695], radius: 1.5}
      - {center: [24.573, 26.111], radius: 1.5}
      - {center: [24.077, 27.527], radius: 1.5}
      - {center: [23.581, 28.942], radius: 1.5}
      - {center: [23.084, 30.358], radius: 1.5}
    oracle: {waypoints: [[10.079, 17.853], [19.875, 32.875], [20.875, 33.875], [28.125, 36.375], [29.875, 36.375], [31.125, 35.625], [32.375, 34.375], [32.875, 32.375], [31.227, 25.264]], planned_length: 41.3535, driven_length: 41.0522, optimal_time: 13.6841, step_limit: 83, oracle_steps: 43, min_clearance: 2.1264, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.5281, dispersion: 1.5928, characteristic_dimension: 9.5032, tortuosity: 1.8454, score: 0.3902}
  - name: bay-medium-013
    dim: 2
    family: bay
    tier: medium
    step_limit: 104
    start: {position: [43.556, 21.315], heading: -2.751}
    target: {center: [19.869, 23.508], radius: 2.0}
    obstacles:
      - {center: [26.443, 29.427], radius: 1.5}
      - {center: [24.95, 29.566], radius: 1.5}
      - {center: [23.456, 29.704], radius: 1.5}
      - {center: [21.962, 29.842], radius: 1.5}
      - {center: [20.469, 29.981], radius: 1.5}
      - {center: [18.975, 30.119], radius: 1.5}
      - {center: [17.482, 30.257], radius: 1.5}
      - {center: [25.244, 16.483], radius: 1.5}
      - {center: [23.751, 16.621], radius: 1.5}
      - {center: [22.257, 16.759], radius: 1.5}
      - {center: [20.764, 16.898], radius: 1.5}
      - {center: [19.27, 17.036], radius: 1.5}
      - {center: [17.776, 17.174], radius: 1.5}
      - {center: [16.283, 17.313], radius: 1.5}
      - {center: [26.904, 34.406], radius: 1.5}
      - {center: [26.772, 32.975], radius: 1.5}
      - {center: [26.639, 31.543], radius: 1.5}
      - {center: [26.507, 30.112], radius: 1.5}
      - {center: [26.374, 28.681], radius: 1.5}
      - {center: [26.241, 27.249], radius: 1.5}
      - {center: [26.109, 25.818], radius: 1.5}
      - {center: [25.976, 24.387], radius: 1.5}
      - {center: [25.844, 22.955], radius: 1.5}
      - {center: [25.711, 21.524], radius: 1.5}
      - {center: [25.579, 20.092], radius: 1.5}
      - {center: [25.446, 18.661], radius: 1.5}
      - {center: [25.314, 17.23], radius: 1.5}
      - {center: [25.181, 15.798], radius: 1.5}
      - {center: [25.048, 14.367], radius: 1.5}
      - {center: [24.916, 12.936], radius: 1.5}
      - {center: [24.783, 11.504], radius: 1.5}
    oracle: {waypoints: [[43.556, 21.315], [29.625, 37.375], [28.375, 38.375], [26.625, 38.625], [24.625, 37.875], [15.125, 33.625], [13.875, 32.375], [13.375, 30.375], [13.625, 28.625], [14.875, 27.125], [19.869, 23.508]], planned_length: 50.888, driven_length: 51.5268, optimal_time: 17.1756, step_limit: 104, oracle_steps: 55, min_clearance: 2.5974, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.5876, dispersion: 1.6878, characteristic_dimension: 9.5074, tortuosity: 2.1392, score: 0.4057}
  - name: bay-medium-014
    dim: 2
    family: bay
    tier: medium
    step_limit: 86
    start: {position: [19.656, 40.377], heading: -1.499}
    target: {center: [25.322, 16.768], radius: 2.0}
    obstacles:
      - {center: [16.629, 20.852], radius: 1.5}
      - {center: [16.979, 19.393], radius: 1.5}
      - {center: [17.329, 17.935], radius: 1.5}
      - {center: [17.679, 16.476], radius: 1.5}
      - {center: [18.029, 15.017], radius: 1.5}
      - {center: [31.215, 24.353], radius: 1.5}
      - {center: [31.565, 22.894], radius: 1.5}
      - {center: [31.915, 21.435], radius: 1.5}
      - {center: [32.265, 19.977], radius: 1.5}
      - {center: [32.615, 18.518], radius: 1.5}
      - {center: [16.629, 20.852], radius: 1.5}
      - {center: [18.088, 21.202], radius: 1.5}
      - {center: [19.546, 21.552], radius: 1.5}
      - {center: [21.005, 21.902], radius: 1.5}
      - {center: [22.463, 22.252], radius: 1.5}
      - {center: [23.922, 22.602], radius: 1.5}
      - {center: [25.38, 22.952], radius: 1.5}
      - {center: [26.839, 23.302], radius: 1.5}
      - {center: [28.298, 23.652], radius: 1.5}
      - {center: [29.756, 24.003], radius: 1.5}
      - {center: [31.215, 24.353], radius: 1.5}
    oracle: {waypoints: [[19.656, 40.377], [34.125, 27.125], [35.125, 25.875], [36.625, 19.125], [36.625, 17.375], [35.375, 15.375], [33.375, 14.375], [31.125, 14.625], [25.322, 16.768]], planned_length: 42.9305, driven_length: 42.756, optimal_time: 14.252, step_limit: 86, oracle_steps: 45, min_clearance: 2.1878, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.5588, dispersion: 1.5145, characteristic_dimension: 9.5105, tortuosity: 1.7682, score: 0.3825}
  - name: bay-medium-015
    dim: 2
    family: bay
    tier: medium
    step_limit: 126
    start: {position: [41.627, 32.305], heading: -2.89}
    target: {center: [18.093, 25.522], radius: 2.0}
    obstacles:
      - {center: [22.335, 32.469], radius: 1.5}
      - {center: [20.894, 32.053], radius: 1.5}
      - {center: [19.453, 31.638], radius: 1.5}
      - {center: [18.011, 31.223], radius: 1.5}
      - {center: [16.57, 30.807], radius: 1.5}
      - {center: [15.129, 30.392], radius: 1.5}
      - {center: [13.687, 29.976], radius: 1.5}
      - {center: [12.246, 29.561], radius: 1.5}
      - {center: [10.805, 29.146], radius: 1.5}
      - {center: [25.382, 21.899], radius: 1.5}
      - {center: [23.94, 21.484], radius: 1.5}
      - {center: [22.499, 21.068], radius: 1.5}
      - {center: [21.058, 20.653], radius: 1.5}
      - {center: [19.616, 20.237], radius: 1.5}
      - {center: [18.175, 19.822], radius: 1.5}
      - {center: [16.734, 19.407], radius: 1.5}
      - {center: [15.292, 18.991], radius: 1.5}
      - {center: [13.851, 18.576], radius: 1.5}
      - {center: [19.566, 42.078], radius: 1.5}
      - {center: [19.975, 40.659], radius: 1.5}
      - {center: [20.384, 39.241], radius: 1.5}
      - {center: [20.793, 37.822], radius: 1.5}
      - {center: [21.201, 36.404], radius: 1.5}
      - {center: [21.61, 34.985], radius: 1.5}
      - {center: [22.019, 33.567], radius: 1.5}
      - {center: [22.428, 32.149], radius: 1.5}
      - {center: [22.837, 30.73], radius: 1.5}
      - {center: [23.245, 29.312], radius: 1.5}
      - {center: [23.654, 27.893], radius: 1.5}
      - {center: [24.063, 26.475], radius: 1.5}
      - {center: [24.472, 25.056], radius: 1.5}
      - {center: [24.881, 23.638], radius: 1.5}
      - {center: [25.289, 22.219], radius: 1.5}
      - {center: [25.698, 20.801], radius: 1.5}
      - {center: [26.107, 19.382], radius: 1.5}
      - {center: [26.516, 17.964], radius: 1.5}
      - {center: [26.925, 16.545], radius: 1.5}
      - {center: [27.333, 15.127], radius: 1.5}
      - {center: [27.742, 13.709], radius: 1.5}
      - {center: [28.151, 12.29], radius: 1.5}
    oracle: {waypoints: [[41.627, 32.305], [21.125, 45.875], [19.625, 46.125], [18.375, 46.125], [16.875, 45.125], [7.625, 33.625], [6.625, 28.875], [7.375, 26.875], [8.625, 25.625], [10.125, 25.125], [12.125, 25.125], [18.093, 25.522]], planned_length: 62.2383, driven_length: 62.5926, optimal_time: 20.8642, step_limit: 126, oracle_steps: 65, min_clearance: 2.5831, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.5239, dispersion: 2.216, characteristic_dimension: 6.4241, tortuosity: 2.5412, score: 0.4916}
  - name: bay-medium-016
    dim: 2
    family: bay
    tier: medium
    step_limit: 102
    start: {position: [36.934, 35.83], heading: -2.795}
    target: {center: [19.871, 20.9], radius: 2.0}
    obstacles:
      - {center: [20.106, 29.742], radius: 1.5}
      - {center: [18.977, 28.755], radius: 1.5}
      - {center: [17.848, 27.767], radius: 1.5}
      - {center: [16.719, 26.779], radius: 1.5}
      - {center: [15.59, 25.791], radius: 1.5}
      - {center: [14.462, 24.804], radius: 1.5}
      - {center: [13.333, 23.816], radius: 1.5}
      - {center: [28.666, 19.959], radius: 1.5}
      - {center: [27.538, 18.971], radius: 1.5}
      - {center: [26.409, 17.983], radius: 1.5}
      - {center: [25.28, 16.996], radius: 1.5}
      - {center: [24.151, 16.008], radius: 1.5}
      - {center: [23.022, 15.02], radius: 1.5}
      - {center: [21.893, 14.032], radius: 1.5}
      - {center: [16.813, 33.505], radius: 1.5}
      - {center: [17.76, 32.423], radius: 1.5}
      - {center: [18.706, 31.342], radius: 1.5}
      - {center: [19.653, 30.26], radius: 1.5}
      - {center: [20.6, 29.178], radius: 1.5}
      - {center: [21.546, 28.096], radius: 1.5}
      - {center: [22.493, 27.014], radius: 1.5}
      - {center: [23.44, 25.932], radius: 1.5}
      - {center: [24.386, 24.851], radius: 1.5}
      - {center: [25.333, 23.769], radius: 1.5}
      - {center: [26.279, 22.687], radius: 1.5}
      - {center: [27.226, 21.605], radius: 1.5}
      - {center: [28.173, 20.523], radius: 1.5}
      - {center: [29.119, 19.442], radius: 1.5}
      - {center: [30.066, 18.36], radius: 1.5}
      - {center: [31.012, 17.278], radius: 1.5}
      - {center: [31.959, 16.196], radius: 1.5}
    oracle: {waypoints: [[36.934, 35.83], [36.125, 15.625], [35.375, 13.875], [34.125, 12.625], [23.625, 9.875], [20.375, 10.125], [19.375, 10.875], [18.375, 11.875], [17.875, 13.375], [17.875, 15.125], [19.871, 20.9]], planned_length: 50.1122, driven_length: 50.8226, optimal_time: 16.9409, step_limit: 102, oracle_steps: 54, min_clearance: 2.8239, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.5921, dispersion: 1.703, characteristic_dimension: 9.5143, tortuosity: 2.2102, score: 0.4088}
  - name: bay-medium-017
    dim: 2
    family: bay
    tier: medium
    step_limit: 101
    start: {position: [9.278, 27.83], heading: -0.078}
    target: {center: [30.515, 19.938], radius: 2.0}
    obstacles:
      - {center: [22.627, 15.935], radius: 1.5}
      - {center: [24.033, 15.412], radius: 1.5}
      - {center: [25.439, 14.89], radius: 1.5}
      - {center: [26.845, 14.367], radius: 1.5}
      - {center: [28.251, 13.845], radius: 1.5}
      - {center: [29.657, 13.322], radius: 1.5}
      - {center: [31.063, 12.8], radius: 1.5}
      - {center: [27.155, 28.121], radius: 1.5}
      - {center: [28.561, 27.598], radius: 1.5}
      - {center: [29.967, 27.076], radius: 1.5}
      - {center: [31.373, 26.553], radius: 1.5}
      - {center: [32.779, 26.03], radius: 1.5}
      - {center: [34.185, 25.508], radius: 1.5}
      - {center: [35.592, 24.985], radius: 1.5}
      - {center: [20.885, 11.248], radius: 1.5}
      - {center: [21.385, 12.596], radius: 1.5}
      - {center: [21.886, 13.943], radius: 1.5}
      - {center: [22.387, 15.291], radius: 1.5}
      - {center: [22.888, 16.638], radius: 1.5}
      - {center: [23.389, 17.985], radius: 1.5}
      - {center: [23.889, 19.333], radius: 1.5}
      - {center: [24.39, 20.68], radius: 1.5}
      - {center: [24.891, 22.028], radius: 1.5}
      - {center: [25.392, 23.375], radius: 1.5}
      - {center: [25.892, 24.723], radius: 1.5}
      - {center: [26.393, 26.07], radius: 1.5}
      - {center: [26.894, 27.418], radius: 1.5}
      - {center: [27.395, 28.765], radius: 1.5}
      - {center: [27.896, 30.113], radius: 1.5}
      - {center: [28.396, 31.46], radius: 1.5}
      - {center: [28.897, 32.807], radius: 1.5}
    oracle: {waypoints: [[9.278, 27.83], [28.125, 36.875], [29.875, 36.875], [31.625, 35.875], [39.125, 27.125], [39.625, 25.625], [39.625, 23.875], [38.375, 21.875], [34.375, 19.875], [30.515, 19.938]], planned_length: 50.2173, driven_length: 50.3359, optimal_time: 16.7786, step_limit: 101, oracle_steps: 52, min_clearance: 2.5782, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.5858, dispersion: 1.7426, characteristic_dimension: 9.5053, tortuosity: 2.2165, score: 0.4104}
  - name: bay-medium-018
    dim: 2
    family: bay
    tier: medium
    step_limit: 102
    start: {position: [34.964, 11.8], heading: 2.162}
    target: {center: [22.538, 30.496], radius: 2.0}
    obstacles:
      - {center: [31.272, 29.097], radius: 1.5}
      - {center: [30.442, 30.347], radius: 1.5}
      - {center: [29.611, 31.596], radius: 1.5}
      - {center: [28.781, 32.845], radius: 1.5}
      - {center: [27.951, 34.094], radius: 1.5}
      - {center: [27.121, 35.343], radius: 1.5}
      - {center: [26.29, 36.593], radius: 1.5}
      - {center: [20.445, 21.901], radius: 1.5}
      - {center: [19.615, 23.151], radius: 1.5}
      - {center: [18.785, 24.4], radius: 1.5}
      - {center: [17.954, 25.649], radius: 1.5}
      - {center: [17.124, 26.898], radius: 1.5}
      - {center: [16.294, 28.147], radius: 1.5}
      - {center: [15.464, 29.397], radius: 1.5}
      - {center: [35.436, 31.865], radius: 1.5}
      - {center: [34.239, 31.069], radius: 1.5}
      - {center: [33.042, 30.274], radius: 1.5}
      - {center: [31.845, 29.478], radius: 1.5}
      - {center: [30.647, 28.682], radius: 1.5}
      - {center: [29.45, 27.886], radius: 1.5}
      - {center: [28.253, 27.091], radius: 1.5}
      - {center: [27.056, 26.295], radius: 1.5}
      - {center: [25.859, 25.499], radius: 1.5}
      - {center: [24.662, 24.704], radius: 1.5}
      - {center: [23.464, 23.908], radius: 1.5}
      - {center: [22.267, 23.112], radius: 1.5}
      - {center: [21.07, 22.316], radius: 1.5}
      - {center: [19.873, 21.521], radius: 1.5}
      - {center: [18.676, 20.725], radius: 1.5}
      - {center: [17.479, 19.929], radius: 1.5}
      - {center: [16.281, 19.134], radius: 1.5}
    oracle: {waypoints: [[34.964, 11.8], [14.375, 15.375], [12.625, 17.125], [12.125, 19.375], [11.375, 30.375], [12.375, 32.125], [14.125, 33.375], [15.875, 33.625], [22.538, 30.496]], planned_length: 49.9974, driven_length: 50.5203, optimal_time: 16.8401, step_limit: 102, oracle_steps: 53, min_clearance: 2.5138, buffer: 1.0}
    metrics: {closest_obstacle: 2.5022, average_visibility: 6.5757, dispersion: 1.6716, characteristic_dimension: 9.5053, tortuosity: 2.2272, score: 0.4094}
  - name: bay-medium-019
    dim: 2
    family: bay
    tier: medium
    step_limit: 126
    start: {position: [9.814, 31.454], heading: -0.204}
    target: {center: [31.995, 21.354], radius: 2.0}
    obstacles:
      - {center: [24.255, 18.835], radius: 1.5}
      - {center: [25.62, 18.213], radius: 1.5}
      - {center: [26.986, 17.592], radius: 1.5}
      - {center: [28.351, 16.97], radius: 1.5}
      - {center: [29.716, 16.348], radius: 1.5}
      - {center: [31.081, 15.727], radius: 1.5}
      - {center: [32.446, 15.105], radius: 1.5}
      - {center: [33.811, 14.484], radius: 1.5}
      - {center: [35.176, 13.862], radius: 1.5}
      - {center: [28.814, 28.846], radius: 1.5}
      - {center: [30.179, 28.224], radius: 1.5}
      - {center: [31.544, 27.603], radius: 1.5}
      - {center: [32.909, 26.981], radius: 1.5}
      - {center: [34.274, 26.359], radius: 1.5}
      - {center: [35.64, 25.738], radius: 1.5}
      - {center: [37.005, 25.116], radius: 1.5}
      - {center: [38.37, 24.494], radius: 1.5}
      - {center: [39.735, 23.873], radius: 1.5}
      - {center: [20.111, 9.734], radius: 1.5}
      - {center: [20.723, 11.078], radius: 1.5}
      - {center: [21.335, 12.421], radius: 1.5}
      - {center: [21.946, 13.764], radius: 1.5}
      - {center: [22.558, 15.108], radius: 1.5}
      - {center: [23.17, 16.451], radius: 1.5}
      - {center: [23.782, 17.795], radius: 1.5}
      - {center: [24.393, 19.138], radius: 1.5}
      - {center: [25.005, 20.482], radius: 1.5}
      - {center: [25.617, 21.825], radius: 1.5}
      - {center: [26.229, 23.169], radius: 1.5}
      - {center: [26.84, 24.512], radius: 1.5}
      - {center: [27.452, 25.856], radius: 1.5}
      - {center: [28.064, 27.199], radius: 1.5}
      - {center: [28.676, 28.543], radius: 1.5}
      - {center: [29.287, 29.886], radius: 1.5}
      - {center: [29.899, 31.229], radius: 1.5}
      - {center: [30.511, 32.573], radius: 1.5}
      - {center: [31.123, 33.916], radius: 1.5}
      - {center: [31.735, 35.26], radius: 1.5}
      - {center: [32.346, 36.603], radius: 1.5}
      - {center: [32.958, 37.947], radius: 1.5}
    oracle: {waypoints: [[9.814, 31.454], [16.375, 7.875], [17.625, 6.375], [19.625, 5.625], [21.625, 5.875], [37.125, 10.125], [38.875, 11.875], [39.375, 14.375], [38.625, 16.125], [33.125, 21.375], [31.995, 21.354]], planned_length: 62.313, driven_length: 62.876, optimal_time: 20.9587, step_limit: 126, oracle_steps: 66, min_clearance: 2.6382, buffer: 1.0}
    metrics: {closest_obstacle: 2.5169, average_visibility: 6.5624, dispersion: 2.0398, characteristic_dimension: 8.0174, tortuosity: 2.5567, score: 0.4571}
  - name: bay-medium-020
    dim: 2
    family: bay
    tier: medium
    step_limit: 102
    start: {position: [38.426, 15.225], heading: 2.598}
    target: {center: [19.181, 27.772], radius: 2.0}
    obstacles:
      - {center: [27.757, 29.94], radius: 1.5}
      - {center: [26.501, 30.759], radius: 1.5}
      - {center: [25.244, 31.578], radius: 1.5}
      - {center: [23.987, 32.398], radius: 1.5}
      - {center: [22.731, 33.217], radius: 1.5}
      - {center: [21.474, 34.036], radius: 1.5}
      - {center: [20.218, 34.855], radius: 1.5}
      - {center: [20.657, 19.05], radius: 1.5}
      - {center: [19.401, 19.869], radius: 1.5}
      - {center: [18.144, 20.688], radius: 1.5}
      - {center: [16.888, 21.507], radius: 1.5}
      - {center: [15.631, 22.327], radius: 1.5}
      - {center: [14.375, 23.146], radius: 1.5}
      - {center: [13.118, 23.965], radius: 1.5}
      - {center: [30.488, 34.129], radius: 1.5}
      - {center: [29.703, 32.924], radius: 1.5}
      - {center: [28.918, 31.72], radius: 1.5}
      - {center: [28.133, 30.516], radius: 1.5}
      - {center: [27.347, 29.312], radius: 1.5}
      - {center: [26.562, 28.108], radius: 1.5}
      - {center: [25.777, 26.903], radius: 1.5}
      - {center: [24.992, 25.699], radius: 1.5}
      - {center: [24.207, 24.495], radius: 1.5}
      - {center: [23.422, 23.291], radius: 1.5}
      - {center: [22.637, 22.087], radius: 1.5}
      - {center: [21.852, 20.882], radius: 1.5}
      - {center: [21.067, 19.678], radius: 1.5}
      - {center: [20.282, 18.474], radius: 1.5}
      - {center: [19.497, 17.27], radius: 1.5}
      - {center: [18.712, 16.066], radius: 1.5}
      - {center: [17.927, 14.861], radius: 1.5}
    oracle: {waypoints: [[38.426, 15.225], [34.375, 35.625], [33.125, 37.375], [31.375, 38.125], [20.125, 38.875], [19.125, 38.875], [17.375, 37.875], [16.125, 35.875], [16.125, 33.875], [19.181, 27.772]], planned_length: 50.3273, driven_length: 50.5532, optimal_time: 16.8511, step_limit: 102, oracle_steps: 53, min_clearance: 2.5327, buffer: 1.0}
    metrics: {closest_obstacle: 2.5064, average_visibility: 6.5804, dispersion: 1.6453, characteristic_dimension: 9.5116, tortuosity: 2.1906, score: 0.4068}
  - name: bay-medium-021
    dim: 2
    family: bay
    tier: medium
    step_limit: 128
    start: {position: [6.804, 31.893], heading: 0.17}
    target: {center: [31.659, 29.856], radius: 2.0}
    obstacles:
      - {center: [25.23, 24.864], radius: 1.5}
      - {center: [26.725, 24.742], radius: 1.5}
      - {center: [28.22, 24.619], radius: 1.5}
      - {center: [29.715, 24.497], radius: 1.5}
      - {center: [31.21, 24.374], radius: 1.5}
      - {center: [32.705, 24.252], radius: 1.5}
      - {center: [34.2, 24.129], radius: 1.5}
      - {center: [35.695, 24.006], radius: 1.5}
      - {center: [37.19, 23.884], radius: 1.5}
      - {center: [26.129, 35.828], radius: 1.5}
      - {center: [27.624, 35.705], radius: 1.5}
      - {center: [29.119, 35.582], radius: 1.5}
      - {center: [30.614, 35.46], radius: 1.5}
      - {center: [32.109, 35.337], radius: 1.5}
      - {center: [33.604, 35.215], radius: 1.5}
      - {center: [35.099, 35.092], radius: 1.5}
      - {center: [36.594, 34.97], radius: 1.5}
      - {center: [38.089, 34.847], radius: 1.5}
      - {center: [24.413, 14.898], radius: 1.5}
      - {center: [24.534, 16.369], radius: 1.5}
      - {center: [24.654, 17.84], radius: 1.5}
      - {center: [24.775, 19.312], radius: 1.5}
      - {center: [24.896, 20.783], radius: 1.5}
      - {center: [25.016, 22.254], radius: 1.5}
      - {center: [25.137, 23.725], radius: 1.5}
      - {center: [25.257, 25.197], radius: 1.5}
      - {center: [25.378, 26.668], radius: 1.5}
      - {center: [25.499, 28.139], radius: 1.5}
      - {center: [25.619, 29.61], radius: 1.5}
      - {center: [25.74, 31.082], radius: 1.5}
      - {center: [25.86, 32.553], radius: 1.5}
      - {center: [25.981, 34.024], radius: 1.5}
      - {center: [26.102, 35.495], radius: 1.5}
      - {center: [26.222, 36.967], radius: 1.5}
      - {center: [26.343, 38.438], radius: 1.5}
      - {center: [26.464, 39.909], radius: 1.5}
      - {center: [26.584, 41.38], radius: 1.5}
      - {center: [26.705, 42.852], radius: 1.5}
      - {center: [26.825, 44.323], radius: 1.5}
      - {center: [26.946, 45.794], radius: 1.5}
    oracle: {waypoints: [[6.804, 31.893], [21.625, 11.875], [23.375, 10.875], [25.625, 10.875], [27.125, 11.875], [39.875, 20.875], [40.875, 21.875], [41.375, 24.375], [40.625, 26.125], [36.875, 29.875], [31.659, 29.856]], planned_length: 62.9693, driven_length: 63.6376, optimal_time: 21.2125, step_limit: 128, oracle_steps: 67, min_clearance: 2.5518, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.5759, dispersion: 1.7708, characteristic_dimension: 8.1009, tortuosity: 2.525, score: 0.4478}
  - name: bay-medium-022
    dim: 2
    family: bay
    tier: medium
    step_limit: 84
    start: {position: [33.459, 11.627], heading: 2.435}
    target: {center: [21.825, 30.618], radius: 2.0}
    obstacles:
      - {center: [31.354, 29.419], radius: 1.5}
      - {center: [30.571, 30.698], radius: 1.5}
      - {center: [29.787, 31.977], radius: 1.5}
      - {center: [29.004, 33.257], radius: 1.5}
      - {center: [28.22, 34.536], radius: 1.5}
      - {center: [18.564, 21.584], radius: 1.5}
      - {center: [17.78, 22.863], radius: 1.5}
      - {center: [16.997, 24.142], radius: 1.5}
      - {center: [16.213, 25.421], radius: 1.5}
      - {center: [15.429, 26.7], radius: 1.5}
      - {center: [31.354, 29.419], radius: 1.5}
      - {center: [30.075, 28.636], radius: 1.5}
      - {center: [28.796, 27.852], radius: 1.5}
      - {center: [27.517, 27.069], radius: 1.5}
      - {center: [26.238, 26.285], radius: 1.5}
      - {center: [24.959, 25.501], radius: 1.5}
      - {center: [23.68, 24.718], radius: 1.5}
      - {center: [22.401, 23.934], radius: 1.5}
      - {center: [21.122, 23.151], radius: 1.5}
      - {center: [19.843, 22.367], radius: 1.5}
      - {center: [18.564, 21.584], radius: 1.5}
    oracle: {waypoints: [[33.459, 11.627], [35.375, 29.375], [35.375, 30.625], [31.375, 37.125], [29.875, 38.375], [27.875, 38.625], [26.125, 38.125], [21.875, 33.875], [21.825, 30.618]], planned_length: 41.7892, driven_length: 41.7741, optimal_time: 13.9247, step_limit: 84, oracle_steps: 45, min_clearance: 2.1544, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5564, dispersion: 1.6686, characteristic_dimension: 9.5188, tortuosity: 1.8764, score: 0.3928}
  - name: bay-medium-023
    dim: 2
    family: bay
    tier: medium
    step_limit: 85
    start: {position: [35.876, 12.971], heading: 2.074}
    target: {center: [20.583, 30.257], radius: 2.0}
    obstacles:
      - {center: [30.175, 30.733], radius: 1.5}
      - {center: [29.181, 31.856], radius: 1.5}
      - {center: [28.187, 32.979], radius: 1.5}
      - {center: [27.194, 34.103], radius: 1.5}
      - {center: [26.2, 35.226], radius: 1.5}
      - {center: [18.941, 20.793], radius: 1.5}
      - {center: [17.947, 21.917], radius: 1.5}
      - {center: [16.953, 23.04], radius: 1.5}
      - {center: [15.959, 24.163], radius: 1.5}
      - {center: [14.965, 25.287], radius: 1.5}
      - {center: [30.175, 30.733], radius: 1.5}
      - {center: [29.052, 29.739], radius: 1.5}
      - {center: [27.929, 28.745], radius: 1.5}
      - {center: [26.805, 27.751], radius: 1.5}
      - {center: [25.682, 26.757], radius: 1.5}
      - {center: [24.558, 25.763], radius: 1.5}
      - {center: [23.435, 24.769], radius: 1.5}
      - {center: [22.312, 23.775], radius: 1.5}
      - {center: [21.188, 22.781], radius: 1.5}
      - {center: [20.065, 21.787], radius: 1.5}
      - {center: [18.941, 20.793], radius: 1.5}
    oracle: {waypoints: [[35.876, 12.971], [34.125, 32.125], [32.875, 33.875], [28.625, 38.625], [26.625, 39.375], [24.625, 39.125], [23.125, 37.875], [20.625, 33.875], [20.583, 30.257]], planned_length: 42.1976, driven_length: 42.362, optimal_time: 14.1207, step_limit: 85, oracle_steps: 44, min_clearance: 2.2243, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.5648, dispersion: 1.6588, characteristic_dimension: 9.5143, tortuosity: 1.8283, score: 0.3896}
  - name: bay-medium-024
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [12.152, 13.451], heading: 0.644}
    target: {center: [31.155, 30.532], radius: 2.0}
    obstacles:
      - {center: [31.038, 21.687], radius: 1.5}
      - {center: [32.153, 22.69], radius: 1.5}
      - {center: [33.269, 23.692], radius: 1.5}
      - {center: [34.384, 24.695], radius: 1.5}
      - {center: [35.5, 25.698], radius: 1.5}
      - {center: [36.615, 26.701], radius: 1.5}
      - {center: [37.731, 27.703], radius: 1.5}
      - {center: [22.347, 31.355], radius: 1.5}
      - {center: [23.463, 32.358], radius: 1.5}
      - {center: [24.578, 33.361], radius: 1.5}
      - {center: [25.694, 34.364], radius: 1.5}
      - {center: [26.81, 35.366], radius: 1.5}
      - {center: [27.925, 36.369], radius: 1.5}
      - {center: [29.041, 37.372], radius: 1.5}
      - {center: [34.38, 17.968], radius: 1.5}
      - {center: [33.419, 19.038], radius: 1.5}
      - {center: [32.458, 20.107], radius: 1.5}
      - {center: [31.497, 21.176], radius: 1.5}
      - {center: [30.536, 22.245], radius: 1.5}
      - {center: [29.575, 23.314], radius: 1.5}
      - {center: [28.614, 24.383], radius: 1.5}
      - {center: [27.653, 25.452], radius: 1.5}
      - {center: [26.692, 26.521], radius: 1.5}
      - {center: [25.731, 27.59], radius: 1.5}
      - {center: [24.77, 28.659], radius: 1.5}
      - {center: [23.81, 29.728], radius: 1.5}
      - {center: [22.849, 30.798], radius: 1.5}
      - {center: [21.888, 31.867], radius: 1.5}
      - {center: [20.927, 32.936], radius: 1.5}
      - {center: [19.966, 34.005], radius: 1.5}
      - {center: [19.005, 35.074], radius: 1.5}
    oracle: {waypoints: [[12.152, 13.451], [35.375, 13.875], [37.125, 14.875], [41.875, 21.875], [41.875, 28.375], [40.875, 30.375], [39.125, 31.625], [37.125, 31.875], [31.155, 30.532]], planned_length: 52.7233, driven_length: 52.8672, optimal_time: 17.6224, step_limit: 106, oracle_steps: 55, min_clearance: 2.5191, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.6641, dispersion: 1.6887, characteristic_dimension: 9.5141, tortuosity: 2.0634, score: 0.4}
  - name: bay-medium-025
    dim: 2
    family: bay
    tier: medium
    step_limit: 126
    start: {position: [9.653, 32.427], heading: -0.219}
    target: {center: [32.243, 24.297], radius: 2.0}
    obstacles:
      - {center: [24.735, 21.154], radius: 1.5}
      - {center: [26.147, 20.646], radius: 1.5}
      - {center: [27.558, 20.138], radius: 1.5}
      - {center: [28.969, 19.63], radius: 1.5}
      - {center: [30.381, 19.122], radius: 1.5}
      - {center: [31.792, 18.614], radius: 1.5}
      - {center: [33.203, 18.106], radius: 1.5}
      - {center: [34.615, 17.598], radius: 1.5}
      - {center: [36.026, 17.09], radius: 1.5}
      - {center: [28.46, 31.504], radius: 1.5}
      - {center: [29.872, 30.996], radius: 1.5}
      - {center: [31.283, 30.488], radius: 1.5}
      - {center: [32.695, 29.98], radius: 1.5}
      - {center: [34.106, 29.472], radius: 1.5}
      - {center: [35.517, 28.964], radius: 1.5}
      - {center: [36.929, 28.456], radius: 1.5}
      - {center: [38.34, 27.948], radius: 1.5}
      - {center: [39.751, 27.44], radius: 1.5}
      - {center: [21.349, 11.745], radius: 1.5}
      - {center: [21.849, 13.133], radius: 1.5}
      - {center: [22.349, 14.522], radius: 1.5}
      - {center: [22.848, 15.911], radius: 1.5}
      - {center: [23.348, 17.3], radius: 1.5}
      - {center: [23.848, 18.689], radius: 1.5}
      - {center: [24.348, 20.078], radius: 1.5}
      - {center: [24.848, 21.467], radius: 1.5}
      - {center: [25.348, 22.856], radius: 1.5}
      - {center: [25.848, 24.245], radius: 1.5}
      - {center: [26.348, 25.634], radius: 1.5}
      - {center: [26.848, 27.023], radius: 1.5}
      - {center: [27.348, 28.412], radius: 1.5}
      - {center: [27.848, 29.801], radius: 1.5}
      - {center: [28.348, 31.19], radius: 1.5}
      - {center: [28.847, 32.579], radius: 1.5}
      - {center: [29.347, 33.968], radius: 1.5}
      - {center: [29.847, 35.357], radius: 1.5}
      - {center: [30.347, 36.746], radius: 1.5}
      - {center: [30.847, 38.135], radius: 1.5}
      - {center: [31.347, 39.524], radius: 1.5}
      - {center: [31.847, 40.913], radius: 1.5}
    oracle: {waypoints: [[9.653, 32.427], [30.625, 44.875], [32.375, 45.125], [34.375, 44.125], [35.375, 43.125], [43.875, 28.375], [43.625, 25.875], [42.625, 24.625], [41.875, 23.875], [40.125, 23.375], [38.625, 23.375], [32.243, 24.297]], planned_length: 61.7722, driven_length: 62.7822, optimal_time: 20.9274, step_limit: 126, oracle_steps: 65, min_clearance: 2.6119, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5416, dispersion: 2.2249, characteristic_dimension: 7.5874, tortuosity: 2.5729, score: 0.4711}
  - name: bay-medium-026
    dim: 2
    family: bay
    tier: medium
    step_limit: 103
    start: {position: [29.372, 9.463], heading: 2.137}
    target: {center: [21.72, 31.283], radius: 2.0}
    obstacles:
      - {center: [29.839, 27.772], radius: 1.5}
      - {center: [29.343, 29.187], radius: 1.5}
      - {center: [28.847, 30.603], radius: 1.5}
      - {center: [28.35, 32.018], radius: 1.5}
      - {center: [27.854, 33.434], radius: 1.5}
      - {center: [27.358, 34.849], radius: 1.5}
      - {center: [26.861, 36.265], radius: 1.5}
      - {center: [17.572, 23.47], radius: 1.5}
      - {center: [17.075, 24.885], radius: 1.5}
      - {center: [16.579, 26.301], radius: 1.5}
      - {center: [16.083, 27.716], radius: 1.5}
      - {center: [15.586, 29.132], radius: 1.5}
      - {center: [15.09, 30.547], radius: 1.5}
      - {center: [14.594, 31.963], radius: 1.5}
      - {center: [34.558, 29.426], radius: 1.5}
      - {center: [33.201, 28.95], radius: 1.5}
      - {center: [31.845, 28.475], radius: 1.5}
      - {center: [30.488, 27.999], radius: 1.5}
      - {center: [29.132, 27.523], radius: 1.5}
      - {center: [27.775, 27.048], radius: 1.5}
      - {center: [26.419, 26.572], radius: 1.5}
      - {center: [25.062, 26.096], radius: 1.5}
      - {center: [23.706, 25.621], radius: 1.5}
      - {center: [22.349, 25.145], radius: 1.5}
      - {center: [20.993, 24.669], radius: 1.5}
      - {center: [19.636, 24.194], radius: 1.5}
      - {center: [18.28, 23.718], radius: 1.5}
      - {center: [16.923, 23.242], radius: 1.5}
      - {center: [15.566, 22.767], radius: 1.5}
      - {center: [14.21, 22.291], radius: 1.5}
      - {center: [12.853, 21.815], radius: 1.5}
    oracle: {waypoints: [[29.372, 9.463], [38.625, 28.625], [38.625, 30.375], [37.625, 32.125], [28.875, 39.875], [27.125, 40.375], [25.375, 40.125], [23.625, 38.875], [21.625, 34.375], [21.72, 31.283]], planned_length: 50.4896, driven_length: 51.1091, optimal_time: 17.0364, step_limit: 103, oracle_steps: 54, min_clearance: 2.5514, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.5879, dispersion: 1.7143, characteristic_dimension: 9.5196, tortuosity: 2.1835, score: 0.4081}
  - name: bay-medium-027
    dim: 2
    family: bay
    tier: medium
    step_limit: 85
    start: {position: [10.899, 30.014], heading: 0.074}
    target: {center: [33.938, 25.769], radius: 2.0}
    obstacles:
      - {center: [26.678, 19.481], radius: 1.5}
      - {center: [28.153, 19.209], radius: 1.5}
      - {center: [29.629, 18.937], radius: 1.5}
      - {center: [31.104, 18.665], radius: 1.5}
      - {center: [32.579, 18.394], radius: 1.5}
      - {center: [29.396, 34.232], radius: 1.5}
      - {center: [30.871, 33.961], radius: 1.5}
      - {center: [32.346, 33.689], radius: 1.5}
      - {center: [33.821, 33.417], radius: 1.5}
      - {center: [35.296, 33.145], radius: 1.5}
      - {center: [26.678, 19.481], radius: 1.5}
      - {center: [26.95, 20.956], radius: 1.5}
      - {center: [27.222, 22.431], radius: 1.5}
      - {center: [27.493, 23.906], radius: 1.5}
      - {center: [27.765, 25.381], radius: 1.5}
      - {center: [28.037, 26.856], radius: 1.5}
      - {center: [28.309, 28.332], radius: 1.5}
      - {center: [28.58, 29.807], radius: 1.5}
      - {center: [28.852, 31.282], radius: 1.5}
      - {center: [29.124, 32.757], radius: 1.5}
      - {center: [29.396, 34.232], radius: 1.5}
    oracle: {waypoints: [[10.899, 30.014], [23.875, 16.625], [24.625, 15.875], [27.375, 15.125], [32.375, 14.375], [33.875, 14.375], [35.625, 15.625], [36.625, 17.375], [36.625, 19.625], [33.938, 25.769]], planned_length: 42.2342, driven_length: 42.3997, optimal_time: 14.1332, step_limit: 85, oracle_steps: 45, min_clearance: 2.205, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5464, dispersion: 1.5412, characteristic_dimension: 9.5035, tortuosity: 1.8028, score: 0.3859}
  - name: bay-medium-028
    dim: 2
    family: bay
    tier: medium
    step_limit: 104
    start: {position: [7.368, 17.202], heading: 0.013}
    target: {center: [31.461, 18.784], radius: 2.0}
    obstacles:
      - {center: [25.9, 11.905], radius: 1.5}
      - {center: [27.397, 12.003], radius: 1.5}
      - {center: [28.894, 12.102], radius: 1.5}
      - {center: [30.39, 12.2], radius: 1.5}
      - {center: [31.887, 12.298], radius: 1.5}
      - {center: [33.384, 12.396], radius: 1.5}
      - {center: [34.881, 12.495], radius: 1.5}
      - {center: [25.048, 24.877], radius: 1.5}
      - {center: [26.545, 24.975], radius: 1.5}
      - {center: [28.042, 25.074], radius: 1.5}
      - {center: [29.539, 25.172], radius: 1.5}
      - {center: [31.035, 25.27], radius: 1.5}
      - {center: [32.532, 25.368], radius: 1.5}
      - {center: [34.029, 25.467], radius: 1.5}
      - {center: [26.228, 6.916], radius: 1.5}
      - {center: [26.134, 8.35], radius: 1.5}
      - {center: [26.039, 9.785], radius: 1.5}
      - {center: [25.945, 11.219], radius: 1.5}
      - {center: [25.851, 12.653], radius: 1.5}
      - {center: [25.757, 14.088], radius: 1.5}
      - {center: [25.663, 15.522], radius: 1.5}
      - {center: [25.568, 16.957], radius: 1.5}
      - {center: [25.474, 18.391], radius: 1.5}
      - {center: [25.38, 19.825], radius: 1.5}
      - {center: [25.286, 21.26], radius: 1.5}
      - {center: [25.192, 22.694], radius: 1.5}
      - {center: [25.097, 24.129], radius: 1.5}
      - {center: [25.003, 25.563], radius: 1.5}
      - {center: [24.909, 26.997], radius: 1.5}
      - {center: [24.815, 28.432], radius: 1.5}
      - {center: [24.721, 29.866], radius: 1.5}
    oracle: {waypoints: [[7.368, 17.202], [22.125, 33.125], [23.875, 33.875], [25.875, 33.875], [36.375, 28.875], [37.625, 27.625], [38.125, 25.625], [37.875, 23.875], [37.125, 22.875], [32.875, 18.875], [31.461, 18.784]], planned_length: 51.3437, driven_length: 51.6424, optimal_time: 17.2141, step_limit: 104, oracle_steps: 54, min_clearance: 2.5772, buffer: 1.0}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.6047, dispersion: 1.6715, characteristic_dimension: 9.5094, tortuosity: 2.1265, score: 0.404}
  - name: bay-medium-029
    dim: 2
    family: bay
    tier: medium
    step_limit: 124
    start: {position: [34.548, 38.739], heading: -1.81}
    target: {center: [22.481, 18.939], radius: 2.0}
    obstacles:
      - {center: [20.907, 26.925], radius: 1.5}
      - {center: [20.126, 25.644], radius: 1.5}
      - {center: [19.345, 24.363], radius: 1.5}
      - {center: [18.565, 23.082], radius: 1.5}
      - {center: [17.784, 21.801], radius: 1.5}
      - {center: [17.003, 20.521], radius: 1.5}
      - {center: [16.223, 19.24], radius: 1.5}
      - {center: [15.442, 17.959], radius: 1.5}
      - {center: [14.662, 16.678], radius: 1.5}
      - {center: [30.3, 21.2], radius: 1.5}
      - {center: [29.519, 19.919], radius: 1.5}
      - {center: [28.738, 18.639], radius: 1.5}
      - {center: [27.958, 17.358], radius: 1.5}
      - {center: [27.177, 16.077], radius: 1.5}
      - {center: [26.397, 14.796], radius: 1.5}
      - {center: [25.616, 13.515], radius: 1.5}
      - {center: [24.835, 12.234], radius: 1.5}
      - {center: [24.055, 10.953], radius: 1.5}
      - {center: [12.367, 32.129], radius: 1.5}
      - {center: [13.628, 31.361], radius: 1.5}
      - {center: [14.889, 30.593], radius: 1.5}
      - {center: [16.149, 29.824], radius: 1.5}
      - {center: [17.41, 29.056], radius: 1.5}
      - {center: [18.67, 28.288], radius: 1.5}
      - {center: [19.931, 27.52], radius: 1.5}
      - {center: [21.191, 26.751], radius: 1.5}
      - {center: [22.452, 25.983], radius: 1.5}
      - {center: [23.712, 25.215], radius: 1.5}
      - {center: [24.973, 24.447], radius: 1.5}
      - {center: [26.233, 23.678], radius: 1.5}
      - {center: [27.494, 22.91], radius: 1.5}
      - {center: [28.754, 22.142], radius: 1.5}
      - {center: [30.015, 21.374], radius: 1.5}
      - {center: [31.276, 20.605], radius: 1.5}
      - {center: [32.536, 19.837], radius: 1.5}
      - {center: [33.797, 19.069], radius: 1.5}
      - {center: [35.057, 18.301], radius: 1.5}
      - {center: [36.318, 17.533], radius: 1.5}
      - {center: [37.578, 16.764], radius: 1.5}
      - {center: [38.839, 15.996], radius: 1.5}
    oracle: {waypoints: [[34.548, 38.739], [11.125, 36.125], [9.625, 35.125], [8.625, 33.875], [8.125, 32.125], [10.875, 14.875], [12.125, 13.375], [13.875, 12.625], [15.875, 12.625], [17.625, 13.875], [22.481, 18.939]], planned_length: 61.2829, driven_length: 61.6396, optimal_time: 20.5465, step_limit: 124, oracle_steps: 65, min_clearance: 2.6362, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.5689, dispersion: 1.7895, characteristic_dimension: 8.1078, tortuosity: 2.6429, score: 0.452}
  - name: bay-medium-030
    dim: 2
    family: bay
    tier: medium
    step_limit: 106
    start: {position: [33.273, 9.257], heading: 1.953}
    target: {center: [23.529, 32.446], radius: 2.0}
    obstacles:
      - {center: [31.846, 29.432], radius: 1.5}
      - {center: [31.265, 30.815], radius: 1.5}
      - {center: [30.684, 32.198], radius: 1.5}
      - {center: [30.103, 33.581], radius: 1.5}
      - {center: [29.522, 34.964], radius: 1.5}
      - {center: [28.94, 36.346], radius: 1.5}
      - {center: [28.359, 37.729], radius: 1.5}
      - {center: [19.861, 24.396], radius: 1.5}
      - {center: [19.28, 25.779], radius: 1.5}
      - {center: [18.699, 27.162], radius: 1.5}
      - {center: [18.118, 28.545], radius: 1.5}
      - {center: [17.537, 29.927], radius: 1.5}
      - {center: [16.956, 31.31], radius: 1.5}
      - {center: [16.374, 32.693], radius: 1.5}
      - {center: [36.455, 31.369], radius: 1.5}
      - {center: [35.13, 30.812], radius: 1.5}
      - {center: [33.805, 30.255], radius: 1.5}
      - {center: [32.48, 29.698], radius: 1.5}
      - {center: [31.154, 29.142], radius: 1.5}
      - {center: [29.829, 28.585], radius: 1.5}
      - {center: [28.504, 28.028], radius: 1.5}
      - {center: [27.179, 27.471], radius: 1.5}
      - {center: [25.854, 26.914], radius: 1.5}
      - {center: [24.528, 26.357], radius: 1.5}
      - {center: [23.203, 25.8], radius: 1.5}
      - {center: [21.878, 25.243], radius: 1.5}
      - {center: [20.553, 24.686], radius: 1.5}
      - {center: [19.227, 24.13], radius: 1.5}
      - {center: [17.902, 23.573], radius: 1.5}
      - {center: [16.577, 23.016], radius: 1.5}
      - {center: [15.252, 22.459], radius: 1.5}
    oracle: {waypoints: [[33.273, 9.257], [40.625, 31.125], [40.125, 33.375], [38.375, 35.125], [29.875, 41.625], [27.625, 41.875], [25.625, 40.875], [23.625, 37.875], [23.529, 32.446]], planned_length: 52.0863, driven_length: 52.9534, optimal_time: 17.6511, step_limit: 106, oracle_steps: 55, min_clearance: 2.5263, buffer: 1.0}
    metrics: {closest_obstacle: 2.5152, average_visibility: 6.6117, dispersion: 1.6381, characteristic_dimension: 9.5179, tortuosity: 2.0708, score: 0.4}
  - name: bay-medium-031
    dim: 2
    family: bay
    tier: medium
    step_limit: 126
    start: {position: [39.108, 15.797], heading: 2.447}
    target: {center: [18.503, 28.802], radius: 2.0}
    obstacles:
      - {center: [26.512, 30.25], radius: 1.5}
      - {center: [25.244, 31.051], radius: 1.5}
      - {center: [23.975, 31.852], radius: 1.5}
      - {center: [22.707, 32.652], radius: 1.5}
      - {center: [21.438, 33.453], radius: 1.5}
      - {center: [20.17, 34.253], radius: 1.5}
      - {center: [18.901, 35.054], radius: 1.5}
      - {center: [17.633, 35.855], radius: 1.5}
      - {center: [16.364, 36.655], radius: 1.5}
      - {center: [20.641, 20.948], radius: 1.5}
      - {center: [19.373, 21.749], radius: 1.5}
      - {center: [18.104, 22.549], radius: 1.5}
      - {center: [16.836, 23.35], radius: 1.5}
      - {center: [15.567, 24.151], radius: 1.5}
      - {center: [14.299, 24.951], radius: 1.5}
      - {center: [13.03, 25.752], radius: 1.5}
      - {center: [11.762, 26.552], radius: 1.5}
      - {center: [10.493, 27.353], radius: 1.5}
      - {center: [31.85, 38.707], radius: 1.5}
      - {center: [31.062, 37.459], radius: 1.5}
      - {center: [30.274, 36.21], radius: 1.5}
      - {center: [29.486, 34.962], radius: 1.5}
      - {center: [28.698, 33.714], radius: 1.5}
      - {center: [27.91, 32.465], radius: 1.5}
      - {center: [27.122, 31.217], radius: 1.5}
      - {center: [26.334, 29.969], radius: 1.5}
      - {center: [25.546, 28.72], radius: 1.5}
      - {center: [24.759, 27.472], radius: 1.5}
      - {center: [23.971, 26.223], radius: 1.5}
      - {center: [23.183, 24.975], radius: 1.5}
      - {center: [22.395, 23.727], radius: 1.5}
      - {center: [21.607, 22.478], radius: 1.5}
      - {center: [20.819, 21.23], radius: 1.5}
      - {center: [20.031, 19.982], radius: 1.5}
      - {center: [19.243, 18.733], radius: 1.5}
      - {center: [18.455, 17.485], radius: 1.5}
      - {center: [17.668, 16.237], radius: 1.5}
      - {center: [16.88, 14.988], radius: 1.5}
      - {center: [16.092, 13.74], radius: 1.5}
      - {center: [15.304, 12.492], radius: 1.5}
    oracle: {waypoints: [[39.108, 15.797], [35.875, 39.875], [35.125, 41.125], [33.875, 42.375], [31.625, 42.875], [15.125, 40.625], [13.875, 39.875], [12.875, 38.875], [12.125, 36.625], [12.875, 34.375], [18.503, 28.802]], planned_length: 62.0129, driven_length: 62.857, optimal_time: 20.9523, step_limit: 126, oracle_steps: 65, min_clearance: 2.7101, buffer: 1.0}
    metrics: {closest_obstacle: 2.5122, average_visibility: 6.5794, dispersion: 1.736, characteristic_dimension: 8.1205, tortuosity: 2.5451, score: 0.4469}
  - name: bay-medium-032
    dim: 2
    family: bay
    tier: medium
    step_limit: 104
    start: {position: [25.493, 41.162], heading: -1.59}
    target: {center: [29.111, 18.035], radius: 2.0}
    obstacles:
      - {center: [21.762, 22.958], radius: 1.5}
      - {center: [21.994, 21.476], radius: 1.5}
      - {center: [22.226, 19.994], radius: 1.5}
      - {center: [22.458, 18.512], radius: 1.5}
      - {center: [22.69, 17.03], radius: 1.5}
      - {center: [22.921, 15.548], radius: 1.5}
      - {center: [23.153, 14.066], radius: 1.5}
      - {center: [34.606, 24.967], radius: 1.5}
      - {center: [34.838, 23.485], radius: 1.5}
      - {center: [35.07, 22.003], radius: 1.5}
      - {center: [35.301, 20.521], radius: 1.5}
      - {center: [35.533, 19.039], radius: 1.5}
      - {center: [35.765, 17.558], radius: 1.5}
      - {center: [35.997, 16.076], radius: 1.5}
      - {center: [16.822, 22.185], radius: 1.5}
      - {center: [18.242, 22.407], radius: 1.5}
      - {center: [19.663, 22.63], radius: 1.5}
      - {center: [21.083, 22.852], radius: 1.5}
      - {center: [22.503, 23.074], radius: 1.5}
      - {center: [23.923, 23.296], radius: 1.5}
      - {center: [25.344, 23.518], radius: 1.5}
      - {center: [26.764, 23.74], radius: 1.5}
      - {center: [28.184, 23.963], radius: 1.5}
      - {center: [29.604, 24.185], radius: 1.5}
      - {center: [31.024, 24.407], radius: 1.5}
      - {center: [32.445, 24.629], radius: 1.5}
      - {center: [33.865, 24.851], radius: 1.5}
      - {center: [35.285, 25.074], radius: 1.5}
      - {center: [36.705, 25.296], radius: 1.5}
      - {center: [38.126, 25.518], radius: 1.5}
      - {center: [39.546, 25.74], radius: 1.5}
    oracle: {waypoints: [[25.493, 41.162], [12.875, 23.625], [12.625, 21.625], [13.625, 19.625], [20.375, 11.125], [21.625, 10.125], [23.625, 9.875], [25.375, 10.625], [29.125, 14.375], [29.111, 18.035]], planned_length: 51.194, driven_length: 51.9349, optimal_time: 17.3116, step_limit: 104, oracle_steps: 54, min_clearance: 2.5126, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.6023, dispersion: 1.7379, characteristic_dimension: 9.5084, tortuosity: 2.187, score: 0.4085}
  - name: bay-medium-033
    dim: 2
    family: bay
    tier: medium
    step_limit: 128
    start: {position: [10.583, 15.397], heading: 0.374}
    target: {center: [31.978, 29.97], radius: 2.0}
    obstacles:
      - {center: [30.115, 22.046], radius: 1.5}
      - {center: [31.355, 22.891], radius: 1.5}
      - {center: [32.595, 23.735], radius: 1.5}
      - {center: [33.835, 24.579], radius: 1.5}
      - {center: [35.074, 25.424], radius: 1.5}
      - {center: [36.314, 26.268], radius: 1.5}
      - {center: [37.554, 27.113], radius: 1.5}
      - {center: [38.794, 27.957], radius: 1.5}
      - {center: [40.033, 28.801], radius: 1.5}
      - {center: [23.923, 31.138], radius: 1.5}
      - {center: [25.163, 31.982], radius: 1.5}
      - {center: [26.403, 32.826], radius: 1.5}
      - {center: [27.642, 33.671], radius: 1.5}
      - {center: [28.882, 34.515], radius: 1.5}
      - {center: [30.122, 35.36], radius: 1.5}
      - {center: [31.362, 36.204], radius: 1.5}
      - {center: [32.601, 37.048], radius: 1.5}
      - {center: [33.841, 37.893], radius: 1.5}
      - {center: [35.745, 13.781], radius: 1.5}
      - {center: [34.914, 15.001], radius: 1.5}
      - {center: [34.083, 16.221], radius: 1.5}
      - {center: [33.252, 17.441], radius: 1.5}
      - {center: [32.421, 18.661], radius: 1.5}
      - {center: [31.59, 19.882], radius: 1.5}
      - {center: [30.759, 21.102], radius: 1.5}
      - {center: [29.928, 22.322], radius: 1.5}
      - {center: [29.097, 23.542], radius: 1.5}
      - {center: [28.266, 24.762], radius: 1.5}
      - {center: [27.435, 25.982], radius: 1.5}
      - {center: [26.604, 27.202], radius: 1.5}
      - {center: [25.773, 28.422], radius: 1.5}
      - {center: [24.942, 29.642], radius: 1.5}
      - {center: [24.111, 30.862], radius: 1.5}
      - {center: [23.28, 32.082], radius: 1.5}
      - {center: [22.449, 33.302], radius: 1.5}
      - {center: [21.618, 34.522], radius: 1.5}
      - {center: [20.787, 35.742], radius: 1.5}
      - {center: [19.956, 36.963], radius: 1.5}
      - {center: [19.125, 38.183], radius: 1.5}
      - {center: [18.294, 39.403], radius: 1.5}
    oracle: {waypoints: [[10.583, 15.397], [14.375, 40.875], [15.625, 42.625], [17.875, 43.625], [35.125, 41.875], [36.625, 40.875], [37.625, 39.625], [37.875, 38.125], [37.875, 36.625], [36.625, 34.875], [31.978, 29.97]], planned_length: 63.0416, driven_length: 63.9797, optimal_time: 21.3266, step_limit: 128, oracle_steps: 67, min_clearance: 2.5632, buffer: 1.0}
    metrics: {closest_obstacle: 2.5191, average_visibility: 6.5873, dispersion: 1.937, characteristic_dimension: 8.1427, tortuosity: 2.4353, score: 0.4475}
  - name: bay-medium-034
    dim: 2
    family: bay
    tier: medium
    step_limit: 85
    start: {position: [40.129, 17.827], heading: 3.085}
    target: {center: [18.339, 26.847], radius: 2.0}
    obstacles:
      - {center: [26.751, 31.482], radius: 1.5}
      - {center: [25.365, 32.056], radius: 1.5}
      - {center: [23.979, 32.629], radius: 1.5}
      - {center: [22.593, 33.203], radius: 1.5}
      - {center: [21.207, 33.777], radius: 1.5}
      - {center: [21.014, 17.622], radius: 1.5}
      - {center: [19.628, 18.196], radius: 1.5}
      - {center: [18.242, 18.77], radius: 1.5}
      - {center: [16.856, 19.344], radius: 1.5}
      - {center: [15.47, 19.917], radius: 1.5}
      - {center: [26.751, 31.482], radius: 1.5}
      - {center: [26.177, 30.096], radius: 1.5}
      - {center: [25.604, 28.71], radius: 1.5}
      - {center: [25.03, 27.324], radius: 1.5}
      - {center: [24.456, 25.938], radius: 1.5}
      - {center: [23.883, 24.552], radius: 1.5}
      - {center: [23.309, 23.166], radius: 1.5}
      - {center: [22.735, 21.78], radius: 1.5}
      - {center: [22.161, 20.394], radius: 1.5}
      - {center: [21.588, 19.008], radius: 1.5}
      - {center: [21.014, 17.622], radius: 1.5}
    oracle: {waypoints: [[40.129, 17.827], [29.875, 34.125], [28.375, 35.375], [21.875, 37.875], [20.125, 37.875], [18.625, 36.875], [17.625, 35.875], [17.125, 34.125], [17.375, 32.125], [18.339, 26.847]], planned_length: 42.34, driven_length: 42.134, optimal_time: 14.0447, step_limit: 85, oracle_steps: 45, min_clearance: 2.2164, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.5509, dispersion: 1.5439, characteristic_dimension: 9.5169, tortuosity: 1.7954, score: 0.3849}
  - name: bay-medium-035
    dim: 2
    family: bay
    tier: medium
    step_limit: 128
    start: {position: [40.336, 17.565], heading: 2.908}
    target: {center: [17.561, 30.018], radius: 2.0}
    obstacles:
      - {center: [25.464, 31.965], radius: 1.5}
      - {center: [24.148, 32.685], radius: 1.5}
      - {center: [22.832, 33.404], radius: 1.5}
      - {center: [21.516, 34.124], radius: 1.5}
      - {center: [20.199, 34.844], radius: 1.5}
      - {center: [18.883, 35.563], radius: 1.5}
      - {center: [17.567, 36.283], radius: 1.5}
      - {center: [16.251, 37.003], radius: 1.5}
      - {center: [14.935, 37.722], radius: 1.5}
      - {center: [20.186, 22.314], radius: 1.5}
      - {center: [18.87, 23.033], radius: 1.5}
      - {center: [17.554, 23.753], radius: 1.5}
      - {center: [16.238, 24.473], radius: 1.5}
      - {center: [14.922, 25.192], radius: 1.5}
      - {center: [13.606, 25.912], radius: 1.5}
      - {center: [12.29, 26.632], radius: 1.5}
      - {center: [10.974, 27.351], radius: 1.5}
      - {center: [9.658, 28.071], radius: 1.5}
      - {center: [30.261, 40.739], radius: 1.5}
      - {center: [29.553, 39.444], radius: 1.5}
      - {center: [28.845, 38.149], radius: 1.5}
      - {center: [28.137, 36.853], radius: 1.5}
      - {center: [27.429, 35.558], radius: 1.5}
      - {center: [26.72, 34.263], radius: 1.5}
      - {center: [26.012, 32.968], radius: 1.5}
      - {center: [25.304, 31.673], radius: 1.5}
      - {center: [24.596, 30.377], radius: 1.5}
      - {center: [23.888, 29.082], radius: 1.5}
      - {center: [23.179, 27.787], radius: 1.5}
      - {center: [22.471, 26.492], radius: 1.5}
      - {center: [21.763, 25.197], radius: 1.5}
      - {center: [21.055, 23.901], radius: 1.5}
      - {center: [20.346, 22.606], radius: 1.5}
      - {center: [19.638, 21.311], radius: 1.5}
      - {center: [18.93, 20.016], radius: 1.5}
      - {center: [18.222, 18.721], radius: 1.5}
      - {center: [17.514, 17.425], radius: 1.5}
      - {center: [16.805, 16.13], radius: 1.5}
      - {center: [16.097, 14.835], radius: 1.5}
      - {center: [15.389, 13.54], radius: 1.5}
    oracle: {waypoints: [[40.336, 17.565], [33.875, 42.875], [32.375, 44.375], [30.125, 44.875], [13.375, 41.625], [12.125, 40.625], [11.125, 39.375], [10.875, 37.625], [11.125, 36.125], [11.875, 35.125], [16.875, 30.125], [17.561, 30.018]], planned_length: 63.1156, driven_length: 63.8756, optimal_time: 21.2919, step_limit: 128, oracle_steps: 67, min_clearance: 2.4916, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.5559, dispersion: 2.126, characteristic_dimension: 7.7612, tortuosity: 2.4315, score: 0.4606}
  - name: bay-medium-036
    dim: 2
    family: bay
    tier: medium
    step_limit: 85
    start: {position: [12.654, 35.621], heading: -0.584}
    target: {center: [30.49, 20.455], radius: 2.0}
    obstacles:
      - {center: [21.06, 18.628], radius: 1.5}
      - {center: [22.203, 17.656], radius: 1.5}
      - {center: [23.346, 16.685], radius: 1.5}
      - {center: [24.489, 15.713], radius: 1.5}
      - {center: [25.631, 14.741], radius: 1.5}
      - {center: [30.777, 30.055], radius: 1.5}
      - {center: [31.92, 29.084], radius: 1.5}
      - {center: [33.063, 28.112], radius: 1.5}
      - {center: [34.205, 27.14], radius: 1.5}
      - {center: [35.348, 26.169], radius: 1.5}
      - {center: [21.06, 18.628], radius: 1.5}
      - {center: [22.032, 19.771], radius: 1.5}
      - {center: [23.004, 20.913], radius: 1.5}
      - {center: [23.975, 22.056], radius: 1.5}
      - {center: [24.947, 23.199], radius: 1.5}
      - {center: [25.919, 24.342], radius: 1.5}
      - {center: [26.89, 25.484], radius: 1.5}
      - {center: [27.862, 26.627], radius: 1.5}
      - {center: [28.834, 27.77], radius: 1.5}
      - {center: [29.805, 28.913], radius: 1.5}
      - {center: [30.777, 30.055], radius: 1.5}
    oracle: {waypoints: [[12.654, 35.621], [31.875, 34.125], [33.125, 33.375], [38.625, 28.625], [39.375, 27.125], [39.375, 24.875], [38.125, 23.125], [33.125, 20.375], [30.49, 20.455]], planned_length: 42.4243, driven_length: 42.1726, optimal_time: 14.0575, step_limit: 85, oracle_steps: 44, min_clearance: 2.1167, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5651, dispersion: 1.6608, characteristic_dimension: 9.5115, tortuosity: 1.8121, score: 0.3888}
  - name: bay-medium-037
    dim: 2
    family: bay
    tier: medium
    step_limit: 103
    start: {position: [29.013, 40.363], heading: -2.117}
    target: {center: [21.317, 18.714], radius: 2.0}
    obstacles:
      - {center: [17.203, 26.545], radius: 1.5}
      - {center: [16.7, 25.131], radius: 1.5}
      - {center: [16.198, 23.718], radius: 1.5}
      - {center: [15.695, 22.305], radius: 1.5}
      - {center: [15.193, 20.891], radius: 1.5}
      - {center: [14.69, 19.478], radius: 1.5}
      - {center: [14.188, 18.065], radius: 1.5}
      - {center: [29.452, 22.19], radius: 1.5}
      - {center: [28.949, 20.777], radius: 1.5}
      - {center: [28.447, 19.364], radius: 1.5}
      - {center: [27.944, 17.95], radius: 1.5}
      - {center: [27.442, 16.537], radius: 1.5}
      - {center: [26.939, 15.123], radius: 1.5}
      - {center: [26.437, 13.71], radius: 1.5}
      - {center: [12.491, 28.219], radius: 1.5}
      - {center: [13.846, 27.738], radius: 1.5}
      - {center: [15.2, 27.256], radius: 1.5}
      - {center: [16.555, 26.775], radius: 1.5}
      - {center: [17.909, 26.293], radius: 1.5}
      - {center: [19.264, 25.812], radius: 1.5}
      - {center: [20.618, 25.33], radius: 1.5}
      - {center: [21.973, 24.849], radius: 1.5}
      - {center: [23.327, 24.367], radius: 1.5}
      - {center: [24.682, 23.886], radius: 1.5}
      - {center: [26.036, 23.404], radius: 1.5}
      - {center: [27.391, 22.923], radius: 1.5}
      - {center: [28.745, 22.441], radius: 1.5}
      - {center: [30.099, 21.96], radius: 1.5}
      - {center: [31.454, 21.478], radius: 1.5}
      - {center: [32.808, 20.997], radius: 1.5}
      - {center: [34.163, 20.515], radius: 1.5}
    oracle: {waypoints: [[29.013, 40.363], [38.125, 21.625], [38.375, 20.125], [37.375, 17.875], [28.125, 9.875], [26.125, 9.625], [24.375, 10.125], [21.375, 12.875], [21.317, 18.714]], planned_length: 50.7931, driven_length: 51.023, optimal_time: 17.0077, step_limit: 103, oracle_steps: 54, min_clearance: 2.4936, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.5974, dispersion: 1.7366, characteristic_dimension: 9.5082, tortuosity: 2.2107, score: 0.4096}
  - name: bay-medium-038
    dim: 2
    family: bay
    tier: medium
    step_limit: 127
    start: {position: [40.155, 31.75], heading: -2.801}
    target: {center: [17.964, 21.139], radius: 2.0}
    obstacles:
      - {center: [21.005, 28.689], radius: 1.5}
      - {center: [19.651, 28.042], radius: 1.5}
      - {center: [18.298, 27.395], radius: 1.5}
      - {center: [16.945, 26.748], radius: 1.5}
      - {center: [15.592, 26.101], radius: 1.5}
      - {center: [14.238, 25.454], radius: 1.5}
      - {center: [12.885, 24.806], radius: 1.5}
      - {center: [11.532, 24.159], radius: 1.5}
      - {center: [10.179, 23.512], radius: 1.5}
      - {center: [25.75, 18.765], radius: 1.5}
      - {center: [24.397, 18.118], radius: 1.5}
      - {center: [23.043, 17.471], radius: 1.5}
      - {center: [21.69, 16.824], radius: 1.5}
      - {center: [20.337, 16.177], radius: 1.5}
      - {center: [18.984, 15.53], radius: 1.5}
      - {center: [17.63, 14.883], radius: 1.5}
      - {center: [16.277, 14.236], radius: 1.5}
      - {center: [14.924, 13.589], radius: 1.5}
      - {center: [16.691, 37.711], radius: 1.5}
      - {center: [17.327, 36.379], radius: 1.5}
      - {center: [17.964, 35.047], radius: 1.5}
      - {center: [18.601, 33.715], radius: 1.5}
      - {center: [19.238, 32.384], radius: 1.5}
      - {center: [19.875, 31.052], radius: 1.5}
      - {center: [20.512, 29.72], radius: 1.5}
      - {center: [21.148, 28.388], radius: 1.5}
      - {center: [21.785, 27.057], radius: 1.5}
      - {center: [22.422, 25.725], radius: 1.5}
      - {center: [23.059, 24.393], radius: 1.5}
      - {center: [23.696, 23.061], radius: 1.5}
      - {center: [24.333, 21.73], radius: 1.5}
      - {center: [24.969, 20.398], radius: 1.5}
      - {center: [25.606, 19.066], radius: 1.5}
      - {center: [26.243, 17.734], radius: 1.5}
      - {center: [26.88, 16.402], radius: 1.5}
      - {center: [27.517, 15.071], radius: 1.5}
      - {center: [28.153, 13.739], radius: 1.5}
      - {center: [28.79, 12.407], radius: 1.5}
      - {center: [29.427, 11.075], radius: 1.5}
      - {center: [30.064, 9.744], radius: 1.5}
    oracle: {waypoints: [[40.155, 31.75], [33.875, 8.125], [33.125, 7.125], [32.125, 6.125], [30.125, 5.625], [28.375, 5.875], [13.125, 9.875], [11.625, 11.125], [10.875, 12.875], [10.875, 14.625], [11.875, 16.375], [17.964, 21.139]], planned_length: 62.0581, driven_length: 63.2582, optimal_time: 21.0861, step_limit: 127, oracle_steps: 66, min_clearance: 2.6416, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.5638, dispersion: 2.024, characteristic_dimension: 8.0415, tortuosity: 2.523, score: 0.4557}
  - name: bay-medium-039
    dim: 2
    family: bay
    tier: medium
    step_limit: 88
    start: {position: [19.43, 40.771], heading: -1.031}
    target: {center: [29.226, 17.523], radius: 2.0}
    obstacles:
      - {center: [19.984, 20.14], radius: 1.5}
      - {center: [20.567, 18.757], radius: 1.5}
      - {center: [21.149, 17.375], radius: 1.5}
      - {center: [21.732, 15.993], radius: 1.5}
      - {center: [22.314, 14.61], radius: 1.5}
      - {center: [33.807, 25.964], radius: 1.5}
      - {center: [34.39, 24.582], radius: 1.5}
      - {center: [34.972, 23.199], radius: 1.5}
      - {center: [35.555, 21.817], radius: 1.5}
      - {center: [36.137, 20.435], radius: 1.5}
      - {center: [19.984, 20.14], radius: 1.5}
      - {center: [21.367, 20.722], radius: 1.5}
      - {center: [22.749, 21.305], radius: 1.5}
      - {center: [24.131, 21.887], radius: 1.5}
      - {center: [25.514, 22.469], radius: 1.5}
      - {center: [26.896, 23.052], radius: 1.5}
      - {center: [28.278, 23.634], radius: 1.5}
      - {center: [29.661, 24.217], radius: 1.5}
      - {center: [31.043, 24.799], radius: 1.5}
      - {center: [32.425, 25.382], radius: 1.5}
      - {center: [33.807, 25.964], radius: 1.5}
    oracle: {waypoints: [[19.43, 40.771], [15.875, 19.875], [16.625, 17.375], [18.875, 12.375], [20.375, 10.875], [22.625, 10.375], [24.625, 11.125], [29.125, 16.375], [29.226, 17.523]], planned_length: 43.9186, driven_length: 43.9496, optimal_time: 14.6499, step_limit: 88, oracle_steps: 46, min_clearance: 2.2811, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.5822, dispersion: 1.5706, characteristic_dimension: 9.5131, tortuosity: 1.7409, score: 0.3813}
  - name: bay-medium-040
    dim: 2
    family: bay
    tier: medium
    step_limit: 123
    start: {position: [16.352, 38.723], heading: -0.571}
    target: {center: [28.248, 18.944], radius: 2.0}
    obstacles:
      - {center: [20.442, 21.251], radius: 1.5}
      - {center: [21.216, 19.965], radius: 1.5}
      - {center: [21.989, 18.68], radius: 1.5}
      - {center: [22.762, 17.394], radius: 1.5}
      - {center: [23.535, 16.109], radius: 1.5}
      - {center: [24.308, 14.824], radius: 1.5}
      - {center: [25.081, 13.538], radius: 1.5}
      - {center: [25.854, 12.253], radius: 1.5}
      - {center: [26.627, 10.967], radius: 1.5}
      - {center: [29.869, 26.92], radius: 1.5}
      - {center: [30.642, 25.635], radius: 1.5}
      - {center: [31.415, 24.349], radius: 1.5}
      - {center: [32.188, 23.064], radius: 1.5}
      - {center: [32.961, 21.778], radius: 1.5}
      - {center: [33.734, 20.493], radius: 1.5}
      - {center: [34.508, 19.207], radius: 1.5}
      - {center: [35.281, 17.922], radius: 1.5}
      - {center: [36.054, 16.637], radius: 1.5}
      - {center: [11.873, 16.097], radius: 1.5}
      - {center: [13.138, 16.858], radius: 1.5}
      - {center: [14.403, 17.618], radius: 1.5}
      - {center: [15.668, 18.379], radius: 1.5}
      - {center: [16.933, 19.14], radius: 1.5}
      - {center: [18.198, 19.901], radius: 1.5}
      - {center: [19.463, 20.662], radius: 1.5}
      - {center: [20.728, 21.422], radius: 1.5}
      - {center: [21.993, 22.183], radius: 1.5}
      - {center: [23.258, 22.944], radius: 1.5}
      - {center: [24.523, 23.705], radius: 1.5}
      - {center: [25.788, 24.466], radius: 1.5}
      - {center: [27.053, 25.227], radius: 1.5}
      - {center: [28.318, 25.987], radius: 1.5}
      - {center: [29.583, 26.748], radius: 1.5}
      - {center: [30.848, 27.509], radius: 1.5}
      - {center: [32.113, 28.27], radius: 1.5}
      - {center: [33.378, 29.031], radius: 1.5}
      - {center: [34.643, 29.792], radius: 1.5}
      - {center: [35.908, 30.552], radius: 1.5}
      - {center: [37.173, 31.313], radius: 1.5}
      - {center: [38.438, 32.074], radius: 1.5}
    oracle: {waypoints: [[16.352, 38.723], [39.625, 36.125], [41.125, 35.125], [42.375, 33.625], [42.625, 31.375], [39.875, 14.875], [38.625, 13.375], [36.875, 12.625], [34.875, 12.625], [33.625, 13.375], [28.248, 18.944]], planned_length: 61.2198, driven_length: 61.4708, optimal_time: 20.4903, step_limit: 123, oracle_steps: 63, min_clearance: 2.6815, buffer: 1.0}
    metrics: {closest_obstacle: 2.5111, average_visibility: 6.5706, dispersion: 1.7967, characteristic_dimension: 8.1049, tortuosity: 2.6524, score: 0.4522}
  - name: bay-medium-041
    dim: 2
    family: bay
    tier: medium
    step_limit: 102
    start: {position: [23.186, 41.305], heading: -1.035}
    target: {center: [29.327, 19.056], radius: 2.0}
    obstacles:
      - {center: [21.465, 23.111], radius: 1.5}
      - {center: [21.864, 21.665], radius: 1.5}
      - {center: [22.263, 20.219], radius: 1.5}
      - {center: [22.662, 18.773], radius: 1.5}
      - {center: [23.061, 17.327], radius: 1.5}
      - {center: [23.46, 15.881], radius: 1.5}
      - {center: [23.859, 14.435], radius: 1.5}
      - {center: [33.996, 26.57], radius: 1.5}
      - {center: [34.395, 25.124], radius: 1.5}
      - {center: [34.794, 23.678], radius: 1.5}
      - {center: [35.193, 22.232], radius: 1.5}
      - {center: [35.592, 20.786], radius: 1.5}
      - {center: [35.992, 19.34], radius: 1.5}
      - {center: [36.391, 17.894], radius: 1.5}
      - {center: [16.645, 21.78], radius: 1.5}
      - {center: [18.031, 22.163], radius: 1.5}
      - {center: [19.416, 22.545], radius: 1.5}
      - {center: [20.802, 22.928], radius: 1.5}
      - {center: [22.188, 23.31], radius: 1.5}
      - {center: [23.573, 23.693], radius: 1.5}
      - {center: [24.959, 24.075], radius: 1.5}
      - {center: [26.345, 24.458], radius: 1.5}
      - {center: [27.73, 24.84], radius: 1.5}
      - {center: [29.116, 25.223], radius: 1.5}
      - {center: [30.502, 25.605], radius: 1.5}
      - {center: [31.887, 25.988], radius: 1.5}
      - {center: [33.273, 26.37], radius: 1.5}
      - {center: [34.659, 26.753], radius: 1.5}
      - {center: [36.044, 27.135], radius: 1.5}
      - {center: [37.43, 27.517], radius: 1.5}
      - {center: [38.816, 27.9], radius: 1.5}
    oracle: {waypoints: [[23.186, 41.305], [12.625, 22.875], [12.625, 20.625], [13.375, 19.375], [21.625, 10.875], [23.375, 10.375], [24.875, 10.375], [26.625, 11.375], [29.375, 15.375], [29.327, 19.056]], planned_length: 50.6656, driven_length: 50.9525, optimal_time: 16.9842, step_limit: 102, oracle_steps: 54, min_clearance: 2.6452, buffer: 1.0}
    metrics: {closest_obstacle: 2.514, average_visibility: 6.5944, dispersion: 1.6961, characteristic_dimension: 9.524, tortuosity: 2.1951, score: 0.4074}
  - name: bay-medium-042
    dim: 2
    family: bay
    tier: medium
    step_limit: 103
    start: {position: [22.48, 7.794], heading: 1.435}
    target: {center: [19.302, 30.901], radius: 2.0}
    obstacles:
      - {center: [26.559, 25.843], radius: 1.5}
      - {center: [26.354, 27.329], radius: 1.5}
      - {center: [26.15, 28.815], radius: 1.5}
      - {center: [25.946, 30.301], radius: 1.5}
      - {center: [25.741, 31.787], radius: 1.5}
      - {center: [25.537, 33.273], radius: 1.5}
      - {center: [25.332, 34.759], radius: 1.5}
      - {center: [13.68, 24.071], radius: 1.5}
      - {center: [13.476, 25.557], radius: 1.5}
      - {center: [13.271, 27.043], radius: 1.5}
      - {center: [13.067, 28.529], radius: 1.5}
      - {center: [12.863, 30.015], radius: 1.5}
      - {center: [12.658, 31.501], radius: 1.5}
      - {center: [12.454, 32.987], radius: 1.5}
      - {center: [31.512, 26.524], radius: 1.5}
      - {center: [30.088, 26.328], radius: 1.5}
      - {center: [28.664, 26.132], radius: 1.5}
      - {center: [27.24, 25.936], radius: 1.5}
      - {center: [25.816, 25.741], radius: 1.5}
      - {center: [24.392, 25.545], radius: 1.5}
      - {center: [22.968, 25.349], radius: 1.5}
      - {center: [21.544, 25.153], radius: 1.5}
      - {center: [20.12, 24.957], radius: 1.5}
      - {center: [18.695, 24.761], radius: 1.5}
      - {center: [17.271, 24.565], radius: 1.5}
      - {center: [15.847, 24.369], radius: 1.5}
      - {center: [14.423, 24.173], radius: 1.5}
      - {center: [12.999, 23.978], radius: 1.5}
      - {center: [11.575, 23.782], radius: 1.5}
      - {center: [10.151, 23.586], radius: 1.5}
      - {center: [8.727, 23.39], radius: 1.5}
    oracle: {waypoints: [[22.48, 7.794], [35.375, 24.875], [35.625, 27.375], [34.875, 28.875], [28.375, 37.375], [27.375, 38.375], [25.375, 38.875], [23.625, 38.625], [20.625, 35.875], [19.302, 30.901]], planned_length: 50.7521, driven_length: 51.3911, optimal_time: 17.1304, step_limit: 103, oracle_steps: 53, min_clearance: 2.5377, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.5952, dispersion: 1.6878, characteristic_dimension: 9.5017, tortuosity: 2.1759, score: 0.4072}
  - name: bay-medium-043
    dim: 2
    family: bay
    tier: medium
    step_limit: 83
    start: {position: [11.508, 33.703], heading: -0.894}
    target: {center: [31.317, 23.744], radius: 2.0}
    obstacles:
      - {center: [22.588, 19.738], radius: 1.5}
      - {center: [23.928, 19.064], radius: 1.5}
      - {center: [25.268, 18.39], radius: 1.5}
      - {center: [26.608, 17.717], radius: 1.5}
      - {center: [27.949, 17.043], radius: 1.5}
      - {center: [29.326, 33.14], radius: 1.5}
      - {center: [30.666, 32.466], radius: 1.5}
      - {center: [32.006, 31.792], radius: 1.5}
      - {center: [33.346, 31.118], radius: 1.5}
      - {center: [34.686, 30.445], radius: 1.5}
      - {center: [22.588, 19.738], radius: 1.5}
      - {center: [23.262, 21.078], radius: 1.5}
      - {center: [23.935, 22.418], radius: 1.5}
      - {center: [24.609, 23.758], radius: 1.5}
      - {center: [25.283, 25.099], radius: 1.5}
      - {center: [25.957, 26.439], radius: 1.5}
      - {center: [26.631, 27.779], radius: 1.5}
      - {center: [27.304, 29.119], radius: 1.5}
      - {center: [27.978, 30.459], radius: 1.5}
      - {center: [28.652, 31.799], radius: 1.5}
      - {center: [29.326, 33.14], radius: 1.5}
    oracle: {waypoints: [[11.508, 33.703], [19.375, 17.125], [20.875, 15.875], [27.375, 12.875], [29.375, 13.125], [31.125, 14.375], [32.125, 16.375], [31.317, 23.744]], planned_length: 41.2768, driven_length: 41.4589, optimal_time: 13.8196, step_limit: 83, oracle_steps: 43, min_clearance: 2.1857, buffer: 1.0}
    metrics: {closest_obstacle: 2.5171, average_visibility: 6.539, dispersion: 1.6168, characteristic_dimension: 9.5271, tortuosity: 1.8617, score: 0.3905}
  - name: bay-medium-044
    dim: 2
    family: bay
    tier: medium
    step_limit: 103
    start: {position: [16.262, 38.982], heading: -0.778}
    target: {center: [28.07, 18.787], radius: 2.0}
    obstacles:
      - {center: [19.43, 20.686], radius: 1.5}
      - {center: [20.187, 19.391], radius: 1.5}
      - {center: [20.944, 18.096], radius: 1.5}
      - {center: [21.701, 16.801], radius: 1.5}
      - {center: [22.458, 15.506], radius: 1.5}
      - {center: [23.215, 14.211], radius: 1.5}
      - {center: [23.972, 12.917], radius: 1.5}
      - {center: [30.653, 27.247], radius: 1.5}
      - {center: [31.41, 25.953], radius: 1.5}
      - {center: [32.167, 24.658], radius: 1.5}
      - {center: [32.924, 23.363], radius: 1.5}
      - {center: [33.681, 22.068], radius: 1.5}
      - {center: [34.438, 20.773], radius: 1.5}
      - {center: [35.195, 19.478], radius: 1.5}
      - {center: [15.114, 18.162], radius: 1.5}
      - {center: [16.354, 18.888], radius: 1.5}
      - {center: [17.595, 19.613], radius: 1.5}
      - {center: [18.836, 20.339], radius: 1.5}
      - {center: [20.077, 21.065], radius: 1.5}
      - {center: [21.318, 21.79], radius: 1.5}
      - {center: [22.559, 22.516], radius: 1.5}
      - {center: [23.8, 23.241], radius: 1.5}
      - {center: [25.041, 23.967], radius: 1.5}
      - {center: [26.282, 24.692], radius: 1.5}
      - {center: [27.523, 25.418], radius: 1.5}
      - {center: [28.764, 26.143], radius: 1.5}
      - {center: [30.005, 26.869], radius: 1.5}
      - {center: [31.246, 27.594], radius: 1.5}
      - {center: [32.487, 28.32], radius: 1.5}
      - {center: [33.728, 29.046], radius: 1.5}
      - {center: [34.969, 29.771], radius: 1.5}
    oracle: {waypoints: [[16.262, 38.982], [37.125, 33.375], [38.375, 32.125], [39.125, 30.125], [39.375, 18.875], [38.375, 16.875], [36.875, 15.625], [34.375, 15.375], [32.875, 16.125], [28.07, 18.787]], planned_length: 50.6311, driven_length: 51.3296, optimal_time: 17.1099, step_limit: 103, oracle_steps: 53, min_clearance: 2.6299, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.593, dispersion: 1.6275, characteristic_dimension: 9.5147, tortuosity: 2.1643, score: 0.405}
  - name: bay-medium-045
    dim: 2
    family: bay
    tier: medium
    step_limit: 128
    start: {position: [6.687, 22.795], heading: -0.562}
    target: {center: [31.896, 19.305], radius: 2.0}
    obstacles:
      - {center: [25.198, 14.68], radius: 1.5}
      - {center: [26.684, 14.474], radius: 1.5}
      - {center: [28.17, 14.268], radius: 1.5}
      - {center: [29.656, 14.063], radius: 1.5}
      - {center: [31.142, 13.857], radius: 1.5}
      - {center: [32.627, 13.651], radius: 1.5}
      - {center: [34.113, 13.446], radius: 1.5}
      - {center: [35.599, 13.24], radius: 1.5}
      - {center: [37.085, 13.034], radius: 1.5}
      - {center: [26.707, 25.576], radius: 1.5}
      - {center: [28.193, 25.37], radius: 1.5}
      - {center: [29.678, 25.165], radius: 1.5}
      - {center: [31.164, 24.959], radius: 1.5}
      - {center: [32.65, 24.753], radius: 1.5}
      - {center: [34.136, 24.547], radius: 1.5}
      - {center: [35.622, 24.342], radius: 1.5}
      - {center: [37.108, 24.136], radius: 1.5}
      - {center: [38.593, 23.93], radius: 1.5}
      - {center: [23.827, 4.774], radius: 1.5}
      - {center: [24.029, 6.237], radius: 1.5}
      - {center: [24.232, 7.699], radius: 1.5}
      - {center: [24.434, 9.161], radius: 1.5}
      - {center: [24.637, 10.623], radius: 1.5}
      - {center: [24.839, 12.086], radius: 1.5}
      - {center: [25.041, 13.548], radius: 1.5}
      - {center: [25.244, 15.01], radius: 1.5}
      - {center: [25.446, 16.472], radius: 1.5}
      - {center: [25.649, 17.935], radius: 1.5}
      - {center: [25.851, 19.397], radius: 1.5}
      - {center: [26.054, 20.859], radius: 1.5}
      - {center: [26.256, 22.321], radius: 1.5}
      - {center: [26.459, 23.784], radius: 1.5}
      - {center: [26.661, 25.246], radius: 1.5}
      - {center: [26.863, 26.708], radius: 1.5}
      - {center: [27.066, 28.17], radius: 1.5}
      - {center: [27.268, 29.632], radius: 1.5}
      - {center: [27.471, 31.095], radius: 1.5}
      - {center: [27.673, 32.557], radius: 1.5}
      - {center: [27.876, 34.019], radius: 1.5}
      - {center: [28.078, 35.481], radius: 1.5}
    oracle: {waypoints: [[6.687, 22.795], [26.125, 39.125], [28.125, 39.625], [30.125, 39.125], [31.875, 37.375], [42.125, 26.125], [42.625, 24.625], [42.625, 22.875], [41.625, 21.125], [39.125, 19.375], [31.896, 19.305]], planned_length: 62.832, driven_length: 63.5251, optimal_time: 21.175, step_limit: 128, oracle_steps: 67, min_clearance: 2.5648, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.5876, dispersion: 1.7312, characteristic_dimension: 8.1012, tortuosity: 2.4689, score: 0.4446}
  - name: bay-medium-046
    dim: 2
    family: bay
    tier: medium
    step_limit: 105
    start: {position: [35.541, 11.638], heading: 2.419}
    target: {center: [20.206, 31.269], radius: 2.0}
    obstacles:
      - {center: [29.022, 30.542], radius: 1.5}
      - {center: [28.099, 31.724], radius: 1.5}
      - {center: [27.175, 32.906], radius: 1.5}
      - {center: [26.252, 34.089], radius: 1.5}
      - {center: [25.329, 35.271], radius: 1.5}
      - {center: [24.405, 36.453], radius: 1.5}
      - {center: [23.482, 37.635], radius: 1.5}
      - {center: [18.777, 22.54], radius: 1.5}
      - {center: [17.854, 23.722], radius: 1.5}
      - {center: [16.931, 24.904], radius: 1.5}
      - {center: [16.007, 26.086], radius: 1.5}
      - {center: [15.084, 27.268], radius: 1.5}
      - {center: [14.16, 28.45], radius: 1.5}
      - {center: [13.237, 29.632], radius: 1.5}
      - {center: [32.963, 33.62], radius: 1.5}
      - {center: [31.83, 32.735], radius: 1.5}
      - {center: [30.697, 31.85], radius: 1.5}
      - {center: [29.564, 30.966], radius: 1.5}
      - {center: [28.431, 30.081], radius: 1.5}
      - {center: [27.298, 29.196], radius: 1.5}
      - {center: [26.166, 28.311], radius: 1.5}
      - {center: [25.033, 27.426], radius: 1.5}
      - {center: [23.9, 26.541], radius: 1.5}
      - {center: [22.767, 25.656], radius: 1.5}
      - {center: [21.634, 24.771], radius: 1.5}
      - {center: [20.501, 23.886], radius: 1.5}
      - {center: [19.368, 23.001], radius: 1.5}
      - {center: [18.236, 22.116], radius: 1.5}
      - {center: [17.103, 21.231], radius: 1.5}
      - {center: [15.97, 20.346], radius: 1.5}
      - {center: [14.837, 19.462], radius: 1.5}
    oracle: {waypoints: [[35.541, 11.638], [37.125, 34.375], [36.375, 35.875], [34.875, 37.375], [24.375, 41.625], [23.375, 41.875], [21.375, 41.125], [20.125, 40.125], [19.375, 38.125], [20.206, 31.269]], planned_length: 51.7277, driven_length: 52.3275, optimal_time: 17.4425, step_limit: 105, oracle_steps: 55, min_clearance: 2.4783, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.606, dispersion: 1.5673, characteristic_dimension: 9.5079, tortuosity: 2.0765, score: 0.3992}
  - name: bay-medium-047
    dim: 2
    family: bay
    tier: medium
    step_limit: 127
    start: {position: [40.203, 32.746], heading: -2.913}
    target: {center: [17.977, 22.547], radius: 2.0}
    obstacles:
      - {center: [21.136, 30.048], radius: 1.5}
      - {center: [19.773, 29.422], radius: 1.5}
      - {center: [18.41, 28.797], radius: 1.5}
      - {center: [17.046, 28.171], radius: 1.5}
      - {center: [15.683, 27.545], radius: 1.5}
      - {center: [14.32, 26.92], radius: 1.5}
      - {center: [12.956, 26.294], radius: 1.5}
      - {center: [11.593, 25.668], radius: 1.5}
      - {center: [10.23, 25.043], radius: 1.5}
      - {center: [25.724, 20.05], radius: 1.5}
      - {center: [24.361, 19.425], radius: 1.5}
      - {center: [22.997, 18.799], radius: 1.5}
      - {center: [21.634, 18.173], radius: 1.5}
      - {center: [20.271, 17.548], radius: 1.5}
      - {center: [18.908, 16.922], radius: 1.5}
      - {center: [17.544, 16.296], radius: 1.5}
      - {center: [16.181, 15.671], radius: 1.5}
      - {center: [14.818, 15.045], radius: 1.5}
      - {center: [16.965, 39.136], radius: 1.5}
      - {center: [17.581, 37.795], radius: 1.5}
      - {center: [18.197, 36.453], radius: 1.5}
      - {center: [18.812, 35.111], radius: 1.5}
      - {center: [19.428, 33.77], radius: 1.5}
      - {center: [20.044, 32.428], radius: 1.5}
      - {center: [20.66, 31.086], radius: 1.5}
      - {center: [21.275, 29.745], radius: 1.5}
      - {center: [21.891, 28.403], radius: 1.5}
      - {center: [22.507, 27.061], radius: 1.5}
      - {center: [23.122, 25.72], radius: 1.5}
      - {center: [23.738, 24.378], radius: 1.5}
      - {center: [24.354, 23.036], radius: 1.5}
      - {center: [24.969, 21.695], radius: 1.5}
      - {center: [25.585, 20.353], radius: 1.5}
      - {center: [26.201, 19.011], radius: 1.5}
      - {center: [26.816, 17.67], radius: 1.5}
      - {center: [27.432, 16.328], radius: 1.5}
      - {center: [28.048, 14.986], radius: 1.5}
      - {center: [28.664, 13.645], radius: 1.5}
      - {center: [29.279, 12.303], radius: 1.5}
      - {center: [29.895, 10.962], radius: 1.5}
    oracle: {waypoints: [[40.203, 32.746], [33.625, 9.125], [32.375, 7.625], [30.625, 6.875], [28.875, 6.875], [12.875, 11.375], [11.625, 12.375], [10.625, 14.625], [11.125, 16.875], [12.375, 18.375], [17.977, 22.547]], planned_length: 62.0524, driven_length: 63.0174, optimal_time: 21.0058, step_limit: 127, oracle_steps: 66, min_clearance: 2.6255, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.58, dispersion: 1.824, characteristic_dimension: 8.0203, tortuosity: 2.5375, score: 0.4511}
  - name: bay-medium-048
    dim: 2
    family: bay
    tier: medium
    step_limit: 104
    start: {position: [8.903, 16.471], heading: 0.771}
    target: {center: [32.434, 24.542], radius: 2.0}
    obstacles:
      - {center: [28.868, 16.447], radius: 1.5}
      - {center: [30.287, 16.934], radius: 1.5}
      - {center: [31.705, 17.42], radius: 1.5}
      - {center: [33.124, 17.907], radius: 1.5}
      - {center: [34.543, 18.394], radius: 1.5}
      - {center: [35.962, 18.88], radius: 1.5}
      - {center: [37.381, 19.367], radius: 1.5}
      - {center: [24.65, 28.744], radius: 1.5}
      - {center: [26.069, 29.231], radius: 1.5}
      - {center: [27.488, 29.717], radius: 1.5}
      - {center: [28.907, 30.204], radius: 1.5}
      - {center: [30.325, 30.691], radius: 1.5}
      - {center: [31.744, 31.177], radius: 1.5}
      - {center: [33.163, 31.664], radius: 1.5}
      - {center: [30.49, 11.718], radius: 1.5}
      - {center: [30.024, 13.077], radius: 1.5}
      - {center: [29.557, 14.437], radius: 1.5}
      - {center: [29.091, 15.797], radius: 1.5}
      - {center: [28.624, 17.157], radius: 1.5}
      - {center: [28.158, 18.516], radius: 1.5}
      - {center: [27.692, 19.876], radius: 1.5}
      - {center: [27.225, 21.236], radius: 1.5}
      - {center: [26.759, 22.595], radius: 1.5}
      - {center: [26.293, 23.955], radius: 1.5}
      - {center: [25.826, 25.315], radius: 1.5}
      - {center: [25.36, 26.675], radius: 1.5}
      - {center: [24.893, 28.034], radius: 1.5}
      - {center: [24.427, 29.394], radius: 1.5}
      - {center: [23.961, 30.754], radius: 1.5}
      - {center: [23.494, 32.114], radius: 1.5}
      - {center: [23.028, 33.473], radius: 1.5}
    oracle: {waypoints: [[8.903, 16.471], [19.875, 36.125], [21.125, 37.125], [23.125, 37.625], [35.125, 35.375], [36.875, 33.625], [37.375, 31.125], [36.375, 29.125], [32.434, 24.542]], planned_length: 51.6856, driven_length: 51.6449, optimal_time: 17.215, step_limit: 104, oracle_steps: 53, min_clearance: 2.5066, buffer: 1.0}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.5962, dispersion: 1.6154, characteristic_dimension: 9.5137, tortuosity: 2.0777, score: 0.4007}
  - name: bay-medium-049
    dim: 2
    family: bay
    tier: medium
    step_limit: 124
    start: {position: [28.713, 9.238], heading: 1.584}
    target: {center: [22.827, 31.262], radius: 2.0}
    obstacles:
      - {center: [29.69, 26.885], radius: 1.5}
      - {center: [29.303, 28.335], radius: 1.5}
      - {center: [28.915, 29.784], radius: 1.5}
      - {center: [28.528, 31.233], radius: 1.5}
      - {center: [28.141, 32.682], radius: 1.5}
      - {center: [27.754, 34.131], radius: 1.5}
      - {center: [27.366, 35.58], radius: 1.5}
      - {center: [26.979, 37.03], radius: 1.5}
      - {center: [26.592, 38.479], radius: 1.5}
      - {center: [19.063, 24.046], radius: 1.5}
      - {center: [18.676, 25.495], radius: 1.5}
      - {center: [18.288, 26.944], radius: 1.5}
      - {center: [17.901, 28.393], radius: 1.5}
      - {center: [17.514, 29.842], radius: 1.5}
      - {center: [17.127, 31.291], radius: 1.5}
      - {center: [16.739, 32.741], radius: 1.5}
      - {center: [16.352, 34.19], radius: 1.5}
      - {center: [15.965, 35.639], radius: 1.5}
      - {center: [39.351, 29.467], radius: 1.5}
      - {center: [37.925, 29.086], radius: 1.5}
      - {center: [36.499, 28.705], radius: 1.5}
      - {center: [35.072, 28.324], radius: 1.5}
      - {center: [33.646, 27.943], radius: 1.5}
      - {center: [32.22, 27.562], radius: 1.5}
      - {center: [30.794, 27.181], radius: 1.5}
      - {center: [29.368, 26.799], radius: 1.5}
      - {center: [27.942, 26.418], radius: 1.5}
      - {center: [26.516, 26.037], radius: 1.5}
      - {center: [25.089, 25.656], radius: 1.5}
      - {center: [23.663, 25.275], radius: 1.5}
      - {center: [22.237, 24.894], radius: 1.5}
      - {center: [20.811, 24.513], radius: 1.5}
      - {center: [19.385, 24.132], radius: 1.5}
      - {center: [17.959, 23.751], radius: 1.5}
      - {center: [16.532, 23.37], radius: 1.5}
      - {center: [15.106, 22.988], radius: 1.5}
      - {center: [13.68, 22.607], radius: 1.5}
      - {center: [12.254, 22.226], radius: 1.5}
      - {center: [10.828, 21.845], radius: 1.5}
      - {center: [9.402, 21.464], radius: 1.5}
    oracle: {waypoints: [[28.713, 9.238], [43.125, 27.625], [43.375, 29.125], [43.375, 30.625], [42.625, 31.875], [32.375, 41.625], [26.125, 42.625], [24.125, 41.875], [22.625, 39.875], [22.375, 38.125], [22.827, 31.262]], planned_length: 61.5982, driven_length: 61.737, optimal_time: 20.579, step_limit: 124, oracle_steps: 64, min_clearance: 2.3735, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.6051, dispersion: 1.8468, characteristic_dimension: 8.1022, tortuosity: 2.702, score: 0.4542}
