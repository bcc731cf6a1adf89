layouts:
  - name: cup-hard-000
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [10.036, 19.728], heading: 0.644}
    target: {center: [38.119, 33.411], radius: 2.0}
    obstacles:
      - {center: [27.905, 24.117], radius: 1.5}
      - {center: [26.606, 23.484], radius: 1.5}
      - {center: [25.308, 22.852], radius: 1.5}
      - {center: [24.009, 22.219], radius: 1.5}
      - {center: [22.711, 21.586], radius: 1.5}
      - {center: [21.412, 20.954], radius: 1.5}
      - {center: [20.114, 20.321], radius: 1.5}
      - {center: [18.815, 19.688], radius: 1.5}
      - {center: [17.517, 19.055], radius: 1.5}
      - {center: [23.524, 33.107], radius: 1.5}
      - {center: [22.226, 32.474], radius: 1.5}
      - {center: [20.927, 31.841], radius: 1.5}
      - {center: [19.629, 31.209], radius: 1.5}
      - {center: [18.33, 30.576], radius: 1.5}
      - {center: [17.032, 29.943], radius: 1.5}
      - {center: [15.733, 29.31], radius: 1.5}
      - {center: [14.435, 28.678], radius: 1.5}
      - {center: [13.136, 28.045], radius: 1.5}
      - {center: [29.203, 24.75], radius: 1.5}
      - {center: [28.577, 26.034], radius: 1.5}
      - {center: [27.952, 27.318], radius: 1.5}
      - {center: [27.326, 28.602], radius: 1.5}
      - {center: [26.7, 29.887], radius: 1.5}
      - {center: [26.074, 31.171], radius: 1.5}
      - {center: [25.449, 32.455], radius: 1.5}
      - {center: [24.823, 33.739], radius: 1.5}
    oracle: {waypoints: [[10.036, 19.728], [15.125, 14.625], [17.875, 14.0], [22.5, 15.875], [32.25, 20.75], [38.125, 29.375], [38.119, 33.411]], planned_length: 40.3902, driven_length: 39.3177, optimal_time: 13.1059, step_limit: 79, oracle_steps: 47, min_clearance: 3.4205, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2709, average_visibility: 6.5802, dispersion: 1.7055, characteristic_dimension: 10.3222, tortuosity: 1.2929, score: 0.3024}
  - name: cup-hard-001
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [38.115, 18.056], heading: -2.84}
    target: {center: [7.123, 23.917], radius: 2.0}
    obstacles:
      - {center: [20.191, 26.588], radius: 1.5}
      - {center: [21.61, 26.32], radius: 1.5}
      - {center: [23.029, 26.052], radius: 1.5}
      - {center: [24.449, 25.783], radius: 1.5}
      - {center: [25.868, 25.515], radius: 1.5}
      - {center: [27.287, 25.246], radius: 1.5}
      - {center: [28.707, 24.978], radius: 1.5}
      - {center: [30.126, 24.71], radius: 1.5}
      - {center: [31.545, 24.441], radius: 1.5}
      - {center: [18.333, 16.763], radius: 1.5}
      - {center: [19.752, 16.494], radius: 1.5}
      - {center: [21.171, 16.226], radius: 1.5}
      - {center: [22.59, 15.957], radius: 1.5}
      - {center: [24.01, 15.689], radius: 1.5}
      - {center: [25.429, 15.421], radius: 1.5}
      - {center: [26.848, 15.152], radius: 1.5}
      - {center: [28.268, 14.884], radius: 1.5}
      - {center: [29.687, 14.615], radius: 1.5}
      - {center: [18.772, 26.857], radius: 1.5}
      - {center: [18.506, 25.453], radius: 1.5}
      - {center: [18.241, 24.05], radius: 1.5}
      - {center: [17.975, 22.646], radius: 1.5}
      - {center: [17.71, 21.242], radius: 1.5}
      - {center: [17.444, 19.838], radius: 1.5}
      - {center: [17.179, 18.435], radius: 1.5}
      - {center: [16.913, 17.031], radius: 1.5}
    oracle: {waypoints: [[38.115, 18.056], [33.375, 11.25], [32.0, 10.125], [29.25, 9.625], [15.0, 12.375], [13.5, 13.375], [7.125, 22.375], [7.123, 23.917]], planned_length: 41.7524, driven_length: 41.0711, optimal_time: 13.6904, step_limit: 83, oracle_steps: 46, min_clearance: 3.1985, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3326, average_visibility: 6.588, dispersion: 1.7278, characteristic_dimension: 10.3862, tortuosity: 1.3237, score: 0.3029}
  - name: cup-hard-002
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [37.846, 17.75], heading: 2.631}
    target: {center: [11.04, 35.317], radius: 2.0}
    obstacles:
      - {center: [25.865, 31.699], radius: 1.5}
      - {center: [27.073, 30.908], radius: 1.5}
      - {center: [28.281, 30.116], radius: 1.5}
      - {center: [29.489, 29.324], radius: 1.5}
      - {center: [30.697, 28.532], radius: 1.5}
      - {center: [31.905, 27.741], radius: 1.5}
      - {center: [33.113, 26.949], radius: 1.5}
      - {center: [34.322, 26.157], radius: 1.5}
      - {center: [35.53, 25.366], radius: 1.5}
      - {center: [20.383, 23.335], radius: 1.5}
      - {center: [21.592, 22.544], radius: 1.5}
      - {center: [22.8, 21.752], radius: 1.5}
      - {center: [24.008, 20.96], radius: 1.5}
      - {center: [25.216, 20.168], radius: 1.5}
      - {center: [26.424, 19.377], radius: 1.5}
      - {center: [27.632, 18.585], radius: 1.5}
      - {center: [28.84, 17.793], radius: 1.5}
      - {center: [30.049, 17.002], radius: 1.5}
      - {center: [24.657, 32.491], radius: 1.5}
      - {center: [23.873, 31.296], radius: 1.5}
      - {center: [23.09, 30.101], radius: 1.5}
      - {center: [22.307, 28.907], radius: 1.5}
      - {center: [21.524, 27.712], radius: 1.5}
      - {center: [20.741, 26.517], radius: 1.5}
      - {center: [19.958, 25.322], radius: 1.5}
      - {center: [19.175, 24.127], radius: 1.5}
    oracle: {waypoints: [[37.846, 17.75], [40.5, 24.75], [40.125, 27.375], [38.75, 29.25], [26.25, 37.25], [23.5, 37.375], [11.04, 35.317]], planned_length: 42.6855, driven_length: 42.2252, optimal_time: 14.0751, step_limit: 85, oracle_steps: 49, min_clearance: 3.1902, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3265, average_visibility: 6.5868, dispersion: 1.7209, characteristic_dimension: 10.335, tortuosity: 1.3319, score: 0.3049}
  - name: cup-hard-003
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [14.448, 11.881], heading: 1.192}
    target: {center: [32.355, 38.52], radius: 2.0}
    obstacles:
      - {center: [27.264, 23.85], radius: 1.5}
      - {center: [26.458, 22.651], radius: 1.5}
      - {center: [25.653, 21.452], radius: 1.5}
      - {center: [24.847, 20.253], radius: 1.5}
      - {center: [24.041, 19.055], radius: 1.5}
      - {center: [23.235, 17.856], radius: 1.5}
      - {center: [22.429, 16.657], radius: 1.5}
      - {center: [21.623, 15.458], radius: 1.5}
      - {center: [20.817, 14.259], radius: 1.5}
      - {center: [18.965, 29.429], radius: 1.5}
      - {center: [18.159, 28.23], radius: 1.5}
      - {center: [17.353, 27.031], radius: 1.5}
      - {center: [16.548, 25.832], radius: 1.5}
      - {center: [15.742, 24.633], radius: 1.5}
      - {center: [14.936, 23.435], radius: 1.5}
      - {center: [14.13, 22.236], radius: 1.5}
      - {center: [13.324, 21.037], radius: 1.5}
      - {center: [12.518, 19.838], radius: 1.5}
      - {center: [28.07, 25.048], radius: 1.5}
      - {center: [26.884, 25.845], radius: 1.5}
      - {center: [25.699, 26.642], radius: 1.5}
      - {center: [24.513, 27.439], radius: 1.5}
      - {center: [23.328, 28.236], radius: 1.5}
      - {center: [22.142, 29.033], radius: 1.5}
      - {center: [20.956, 29.83], radius: 1.5}
      - {center: [19.771, 30.627], radius: 1.5}
    oracle: {waypoints: [[14.448, 11.881], [20.625, 9.25], [22.75, 9.625], [24.25, 10.625], [32.375, 21.875], [32.355, 38.52]], planned_length: 41.1969, driven_length: 40.4041, optimal_time: 13.468, step_limit: 81, oracle_steps: 48, min_clearance: 2.9112, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8012, average_visibility: 6.5818, dispersion: 1.6867, characteristic_dimension: 9.8012, tortuosity: 1.2835, score: 0.3273}
  - name: cup-hard-004
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [35.503, 36.94], heading: -1.829}
    target: {center: [13.282, 12.481], radius: 2.0}
    obstacles:
      - {center: [19.495, 27.993], radius: 1.5}
      - {center: [20.466, 29.062], radius: 1.5}
      - {center: [21.437, 30.131], radius: 1.5}
      - {center: [22.409, 31.2], radius: 1.5}
      - {center: [23.38, 32.269], radius: 1.5}
      - {center: [24.351, 33.339], radius: 1.5}
      - {center: [25.323, 34.408], radius: 1.5}
      - {center: [26.294, 35.477], radius: 1.5}
      - {center: [27.265, 36.546], radius: 1.5}
      - {center: [26.896, 21.269], radius: 1.5}
      - {center: [27.868, 22.338], radius: 1.5}
      - {center: [28.839, 23.407], radius: 1.5}
      - {center: [29.81, 24.476], radius: 1.5}
      - {center: [30.782, 25.545], radius: 1.5}
      - {center: [31.753, 26.614], radius: 1.5}
      - {center: [32.724, 27.683], radius: 1.5}
      - {center: [33.695, 28.752], radius: 1.5}
      - {center: [34.667, 29.822], radius: 1.5}
      - {center: [18.524, 26.924], radius: 1.5}
      - {center: [19.581, 25.963], radius: 1.5}
      - {center: [20.638, 25.003], radius: 1.5}
      - {center: [21.696, 24.042], radius: 1.5}
      - {center: [22.753, 23.081], radius: 1.5}
      - {center: [23.81, 22.121], radius: 1.5}
      - {center: [24.868, 21.16], radius: 1.5}
      - {center: [25.925, 20.2], radius: 1.5}
    oracle: {waypoints: [[35.503, 36.94], [39.5, 31.125], [39.625, 29.125], [39.0, 27.25], [28.0, 15.625], [13.282, 12.481]], planned_length: 42.091, driven_length: 41.8989, optimal_time: 13.9663, step_limit: 84, oracle_steps: 47, min_clearance: 2.9894, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1517, average_visibility: 6.5673, dispersion: 1.6824, characteristic_dimension: 10.1548, tortuosity: 1.2737, score: 0.3073}
  - name: cup-hard-005
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [38.657, 18.676], heading: -3.077}
    target: {center: [9.634, 31.149], radius: 2.0}
    obstacles:
      - {center: [23.077, 29.688], radius: 1.5}
      - {center: [24.404, 29.117], radius: 1.5}
      - {center: [25.731, 28.547], radius: 1.5}
      - {center: [27.058, 27.977], radius: 1.5}
      - {center: [28.385, 27.407], radius: 1.5}
      - {center: [29.712, 26.836], radius: 1.5}
      - {center: [31.039, 26.266], radius: 1.5}
      - {center: [32.366, 25.696], radius: 1.5}
      - {center: [33.693, 25.125], radius: 1.5}
      - {center: [19.128, 20.5], radius: 1.5}
      - {center: [20.456, 19.93], radius: 1.5}
      - {center: [21.783, 19.36], radius: 1.5}
      - {center: [23.11, 18.789], radius: 1.5}
      - {center: [24.437, 18.219], radius: 1.5}
      - {center: [25.764, 17.649], radius: 1.5}
      - {center: [27.091, 17.078], radius: 1.5}
      - {center: [28.418, 16.508], radius: 1.5}
      - {center: [29.745, 15.938], radius: 1.5}
      - {center: [21.75, 30.258], radius: 1.5}
      - {center: [21.186, 28.946], radius: 1.5}
      - {center: [20.621, 27.633], radius: 1.5}
      - {center: [20.057, 26.321], radius: 1.5}
      - {center: [19.493, 25.008], radius: 1.5}
      - {center: [18.929, 23.696], radius: 1.5}
      - {center: [18.365, 22.383], radius: 1.5}
      - {center: [17.801, 21.07], radius: 1.5}
    oracle: {waypoints: [[38.657, 18.676], [38.375, 27.0], [37.375, 28.5], [33.125, 31.125], [22.125, 35.25], [19.75, 34.875], [9.634, 31.149]], planned_length: 40.0597, driven_length: 39.5128, optimal_time: 13.1709, step_limit: 80, oracle_steps: 46, min_clearance: 3.2182, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.244, average_visibility: 6.5772, dispersion: 1.7901, characteristic_dimension: 10.2451, tortuosity: 1.2681, score: 0.304}
  - name: cup-hard-006
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [25.782, 9.586], heading: 1.549}
    target: {center: [30.62, 39.728], radius: 2.0}
    obstacles:
      - {center: [32.082, 24.693], radius: 1.5}
      - {center: [31.853, 23.267], radius: 1.5}
      - {center: [31.624, 21.841], radius: 1.5}
      - {center: [31.395, 20.415], radius: 1.5}
      - {center: [31.166, 18.988], radius: 1.5}
      - {center: [30.937, 17.562], radius: 1.5}
      - {center: [30.709, 16.136], radius: 1.5}
      - {center: [30.48, 14.71], radius: 1.5}
      - {center: [30.251, 13.284], radius: 1.5}
      - {center: [22.208, 26.278], radius: 1.5}
      - {center: [21.98, 24.852], radius: 1.5}
      - {center: [21.751, 23.426], radius: 1.5}
      - {center: [21.522, 21.999], radius: 1.5}
      - {center: [21.293, 20.573], radius: 1.5}
      - {center: [21.064, 19.147], radius: 1.5}
      - {center: [20.835, 17.721], radius: 1.5}
      - {center: [20.606, 16.295], radius: 1.5}
      - {center: [20.377, 14.868], radius: 1.5}
      - {center: [32.311, 26.119], radius: 1.5}
      - {center: [30.9, 26.346], radius: 1.5}
      - {center: [29.49, 26.572], radius: 1.5}
      - {center: [28.079, 26.799], radius: 1.5}
      - {center: [26.669, 27.025], radius: 1.5}
      - {center: [25.258, 27.251], radius: 1.5}
      - {center: [23.848, 27.478], radius: 1.5}
      - {center: [22.437, 27.704], radius: 1.5}
    oracle: {waypoints: [[25.782, 9.586], [31.25, 8.375], [33.25, 9.25], [34.875, 11.375], [37.375, 26.125], [36.875, 28.25], [30.62, 39.728]], planned_length: 40.6737, driven_length: 39.9242, optimal_time: 13.3081, step_limit: 80, oracle_steps: 48, min_clearance: 2.7628, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0774, average_visibility: 6.5628, dispersion: 1.7439, characteristic_dimension: 10.1247, tortuosity: 1.3324, score: 0.3191}
  - name: cup-hard-007
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [15.832, 38.724], heading: -0.816}
    target: {center: [32.765, 12.435], radius: 2.0}
    obstacles:
      - {center: [21.435, 21.896], radius: 1.5}
      - {center: [20.653, 23.11], radius: 1.5}
      - {center: [19.87, 24.324], radius: 1.5}
      - {center: [19.088, 25.539], radius: 1.5}
      - {center: [18.306, 26.753], radius: 1.5}
      - {center: [17.524, 27.967], radius: 1.5}
      - {center: [16.742, 29.182], radius: 1.5}
      - {center: [15.96, 30.396], radius: 1.5}
      - {center: [15.177, 31.61], radius: 1.5}
      - {center: [29.842, 27.311], radius: 1.5}
      - {center: [29.06, 28.525], radius: 1.5}
      - {center: [28.277, 29.739], radius: 1.5}
      - {center: [27.495, 30.954], radius: 1.5}
      - {center: [26.713, 32.168], radius: 1.5}
      - {center: [25.931, 33.382], radius: 1.5}
      - {center: [25.149, 34.597], radius: 1.5}
      - {center: [24.367, 35.811], radius: 1.5}
      - {center: [23.584, 37.025], radius: 1.5}
      - {center: [22.217, 20.681], radius: 1.5}
      - {center: [23.418, 21.455], radius: 1.5}
      - {center: [24.619, 22.228], radius: 1.5}
      - {center: [25.82, 23.002], radius: 1.5}
      - {center: [27.021, 23.776], radius: 1.5}
      - {center: [28.222, 24.549], radius: 1.5}
      - {center: [29.423, 25.323], radius: 1.5}
      - {center: [30.624, 26.096], radius: 1.5}
    oracle: {waypoints: [[15.832, 38.724], [10.625, 33.75], [10.125, 31.625], [10.625, 29.5], [18.75, 17.0], [29.875, 12.375], [32.765, 12.435]], planned_length: 41.4143, driven_length: 40.6504, optimal_time: 13.5501, step_limit: 82, oracle_steps: 48, min_clearance: 3.1432, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1928, average_visibility: 6.5757, dispersion: 1.7006, characteristic_dimension: 10.1928, tortuosity: 1.3244, score: 0.3113}
  - name: cup-hard-008
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [37.157, 34.023], heading: -2.844}
    target: {center: [12.604, 16.054], radius: 2.0}
    obstacles:
      - {center: [20.091, 28.721], radius: 1.5}
      - {center: [21.256, 29.574], radius: 1.5}
      - {center: [22.422, 30.427], radius: 1.5}
      - {center: [23.587, 31.28], radius: 1.5}
      - {center: [24.753, 32.133], radius: 1.5}
      - {center: [25.919, 32.986], radius: 1.5}
      - {center: [27.084, 33.839], radius: 1.5}
      - {center: [28.25, 34.692], radius: 1.5}
      - {center: [29.416, 35.545], radius: 1.5}
      - {center: [25.996, 20.651], radius: 1.5}
      - {center: [27.162, 21.504], radius: 1.5}
      - {center: [28.328, 22.357], radius: 1.5}
      - {center: [29.493, 23.21], radius: 1.5}
      - {center: [30.659, 24.063], radius: 1.5}
      - {center: [31.825, 24.916], radius: 1.5}
      - {center: [32.99, 25.769], radius: 1.5}
      - {center: [34.156, 26.622], radius: 1.5}
      - {center: [35.321, 27.476], radius: 1.5}
      - {center: [18.925, 27.868], radius: 1.5}
      - {center: [19.769, 26.715], radius: 1.5}
      - {center: [20.612, 25.562], radius: 1.5}
      - {center: [21.456, 24.409], radius: 1.5}
      - {center: [22.3, 23.256], radius: 1.5}
      - {center: [23.143, 22.104], radius: 1.5}
      - {center: [23.987, 20.951], radius: 1.5}
      - {center: [24.831, 19.798], radius: 1.5}
    oracle: {waypoints: [[37.157, 34.023], [40.25, 28.375], [40.125, 26.0], [38.75, 23.75], [26.625, 15.125], [23.875, 14.875], [12.604, 16.054]], planned_length: 40.4282, driven_length: 40.3253, optimal_time: 13.4418, step_limit: 81, oracle_steps: 48, min_clearance: 3.1278, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2565, average_visibility: 6.5605, dispersion: 1.7423, characteristic_dimension: 10.2744, tortuosity: 1.3287, score: 0.3095}
  - name: cup-hard-009
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [10.58, 31.125], heading: 0.383}
    target: {center: [42.207, 29.622], radius: 2.0}
    obstacles:
      - {center: [28.442, 24.408], radius: 1.5}
      - {center: [26.999, 24.476], radius: 1.5}
      - {center: [25.557, 24.545], radius: 1.5}
      - {center: [24.114, 24.614], radius: 1.5}
      - {center: [22.671, 24.682], radius: 1.5}
      - {center: [21.228, 24.751], radius: 1.5}
      - {center: [19.785, 24.819], radius: 1.5}
      - {center: [18.342, 24.888], radius: 1.5}
      - {center: [16.9, 24.956], radius: 1.5}
      - {center: [28.917, 34.396], radius: 1.5}
      - {center: [27.474, 34.465], radius: 1.5}
      - {center: [26.031, 34.534], radius: 1.5}
      - {center: [24.589, 34.602], radius: 1.5}
      - {center: [23.146, 34.671], radius: 1.5}
      - {center: [21.703, 34.739], radius: 1.5}
      - {center: [20.26, 34.808], radius: 1.5}
      - {center: [18.817, 34.877], radius: 1.5}
      - {center: [17.374, 34.945], radius: 1.5}
      - {center: [29.885, 24.339], radius: 1.5}
      - {center: [29.953, 25.766], radius: 1.5}
      - {center: [30.021, 27.193], radius: 1.5}
      - {center: [30.088, 28.62], radius: 1.5}
      - {center: [30.156, 30.047], radius: 1.5}
      - {center: [30.224, 31.474], radius: 1.5}
      - {center: [30.292, 32.901], radius: 1.5}
      - {center: [30.36, 34.328], radius: 1.5}
    oracle: {waypoints: [[10.58, 31.125], [13.375, 38.0], [15.0, 39.375], [18.25, 39.875], [31.375, 39.25], [33.625, 38.125], [42.207, 29.622]], planned_length: 40.5748, driven_length: 40.4529, optimal_time: 13.4843, step_limit: 81, oracle_steps: 45, min_clearance: 3.3318, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2395, average_visibility: 6.5704, dispersion: 1.7561, characteristic_dimension: 10.2777, tortuosity: 1.2815, score: 0.3045}
  - name: cup-hard-010
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [41.09, 33.457], heading: 2.905}
    target: {center: [10.194, 32.351], radius: 2.0}
    obstacles:
      - {center: [24.582, 37.526], radius: 1.5}
      - {center: [26.025, 37.577], radius: 1.5}
      - {center: [27.469, 37.629], radius: 1.5}
      - {center: [28.912, 37.681], radius: 1.5}
      - {center: [30.356, 37.732], radius: 1.5}
      - {center: [31.8, 37.784], radius: 1.5}
      - {center: [33.243, 37.836], radius: 1.5}
      - {center: [34.687, 37.887], radius: 1.5}
      - {center: [36.13, 37.939], radius: 1.5}
      - {center: [24.94, 27.532], radius: 1.5}
      - {center: [26.383, 27.584], radius: 1.5}
      - {center: [27.827, 27.635], radius: 1.5}
      - {center: [29.27, 27.687], radius: 1.5}
      - {center: [30.714, 27.739], radius: 1.5}
      - {center: [32.157, 27.79], radius: 1.5}
      - {center: [33.601, 27.842], radius: 1.5}
      - {center: [35.044, 27.894], radius: 1.5}
      - {center: [36.488, 27.945], radius: 1.5}
      - {center: [23.138, 37.474], radius: 1.5}
      - {center: [23.189, 36.046], radius: 1.5}
      - {center: [23.241, 34.619], radius: 1.5}
      - {center: [23.292, 33.191], radius: 1.5}
      - {center: [23.343, 31.763], radius: 1.5}
      - {center: [23.394, 30.336], radius: 1.5}
      - {center: [23.445, 28.908], radius: 1.5}
      - {center: [23.496, 27.48], radius: 1.5}
    oracle: {waypoints: [[41.09, 33.457], [40.5, 40.375], [38.5, 42.375], [35.25, 42.875], [22.125, 42.375], [20.5, 41.75], [10.194, 32.351]], planned_length: 41.8836, driven_length: 40.8014, optimal_time: 13.6005, step_limit: 82, oracle_steps: 48, min_clearance: 3.0129, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0623, average_visibility: 6.565, dispersion: 1.7515, characteristic_dimension: 10.0764, tortuosity: 1.3548, score: 0.3231}
  - name: cup-hard-011
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [42.27, 27.221], heading: 2.867}
    target: {center: [10.605, 27.517], radius: 2.0}
    obstacles:
      - {center: [25.291, 32.807], radius: 1.5}
      - {center: [26.735, 32.793], radius: 1.5}
      - {center: [28.18, 32.78], radius: 1.5}
      - {center: [29.624, 32.766], radius: 1.5}
      - {center: [31.069, 32.753], radius: 1.5}
      - {center: [32.513, 32.739], radius: 1.5}
      - {center: [33.957, 32.726], radius: 1.5}
      - {center: [35.402, 32.712], radius: 1.5}
      - {center: [36.846, 32.699], radius: 1.5}
      - {center: [25.198, 22.807], radius: 1.5}
      - {center: [26.642, 22.794], radius: 1.5}
      - {center: [28.086, 22.78], radius: 1.5}
      - {center: [29.531, 22.767], radius: 1.5}
      - {center: [30.975, 22.753], radius: 1.5}
      - {center: [32.42, 22.74], radius: 1.5}
      - {center: [33.864, 22.726], radius: 1.5}
      - {center: [35.308, 22.713], radius: 1.5}
      - {center: [36.753, 22.699], radius: 1.5}
      - {center: [23.847, 32.82], radius: 1.5}
      - {center: [23.833, 31.392], radius: 1.5}
      - {center: [23.82, 29.963], radius: 1.5}
      - {center: [23.807, 28.535], radius: 1.5}
      - {center: [23.793, 27.106], radius: 1.5}
      - {center: [23.78, 25.678], radius: 1.5}
      - {center: [23.767, 24.249], radius: 1.5}
      - {center: [23.753, 22.821], radius: 1.5}
    oracle: {waypoints: [[42.27, 27.221], [41.125, 20.25], [39.5, 18.5], [37.5, 17.75], [23.0, 17.875], [20.5, 19.0], [10.605, 27.517]], planned_length: 41.8862, driven_length: 40.8337, optimal_time: 13.6112, step_limit: 82, oracle_steps: 48, min_clearance: 3.2069, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2127, average_visibility: 6.5773, dispersion: 1.7396, characteristic_dimension: 10.257, tortuosity: 1.3227, score: 0.3101}
  - name: cup-hard-012
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [40.181, 17.844], heading: 2.749}
    target: {center: [9.738, 32.175], radius: 2.0}
    obstacles:
      - {center: [26.538, 29.92], radius: 1.5}
      - {center: [27.845, 29.305], radius: 1.5}
      - {center: [29.152, 28.69], radius: 1.5}
      - {center: [30.459, 28.074], radius: 1.5}
      - {center: [31.765, 27.459], radius: 1.5}
      - {center: [33.072, 26.844], radius: 1.5}
      - {center: [34.379, 26.229], radius: 1.5}
      - {center: [35.686, 25.613], radius: 1.5}
      - {center: [36.993, 24.998], radius: 1.5}
      - {center: [22.279, 20.872], radius: 1.5}
      - {center: [23.586, 20.257], radius: 1.5}
      - {center: [24.892, 19.642], radius: 1.5}
      - {center: [26.199, 19.027], radius: 1.5}
      - {center: [27.506, 18.412], radius: 1.5}
      - {center: [28.813, 17.796], radius: 1.5}
      - {center: [30.12, 17.181], radius: 1.5}
      - {center: [31.427, 16.566], radius: 1.5}
      - {center: [32.734, 15.951], radius: 1.5}
      - {center: [25.231, 30.535], radius: 1.5}
      - {center: [24.623, 29.243], radius: 1.5}
      - {center: [24.014, 27.95], radius: 1.5}
      - {center: [23.406, 26.658], radius: 1.5}
      - {center: [22.797, 25.365], radius: 1.5}
      - {center: [22.189, 24.073], radius: 1.5}
      - {center: [21.58, 22.78], radius: 1.5}
      - {center: [20.972, 21.488], radius: 1.5}
    oracle: {waypoints: [[40.181, 17.844], [35.25, 11.625], [33.5, 11.0], [31.375, 11.125], [18.125, 17.375], [9.625, 27.875], [9.738, 32.175]], planned_length: 44.3844, driven_length: 43.8098, optimal_time: 14.6033, step_limit: 88, oracle_steps: 51, min_clearance: 3.1565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1608, average_visibility: 6.612, dispersion: 1.6089, characteristic_dimension: 10.1802, tortuosity: 1.3191, score: 0.3087}
  - name: cup-hard-013
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [19.005, 39.141], heading: -0.746}
    target: {center: [29.676, 8.799], radius: 2.0}
    obstacles:
      - {center: [20.408, 21.77], radius: 1.5}
      - {center: [19.929, 23.132], radius: 1.5}
      - {center: [19.45, 24.495], radius: 1.5}
      - {center: [18.971, 25.858], radius: 1.5}
      - {center: [18.492, 27.22], radius: 1.5}
      - {center: [18.012, 28.583], radius: 1.5}
      - {center: [17.533, 29.946], radius: 1.5}
      - {center: [17.054, 31.308], radius: 1.5}
      - {center: [16.575, 32.671], radius: 1.5}
      - {center: [29.842, 25.088], radius: 1.5}
      - {center: [29.363, 26.45], radius: 1.5}
      - {center: [28.884, 27.813], radius: 1.5}
      - {center: [28.404, 29.176], radius: 1.5}
      - {center: [27.925, 30.538], radius: 1.5}
      - {center: [27.446, 31.901], radius: 1.5}
      - {center: [26.967, 33.263], radius: 1.5}
      - {center: [26.487, 34.626], radius: 1.5}
      - {center: [26.008, 35.989], radius: 1.5}
      - {center: [20.888, 20.407], radius: 1.5}
      - {center: [22.235, 20.881], radius: 1.5}
      - {center: [23.583, 21.355], radius: 1.5}
      - {center: [24.931, 21.829], radius: 1.5}
      - {center: [26.278, 22.303], radius: 1.5}
      - {center: [27.626, 22.777], radius: 1.5}
      - {center: [28.974, 23.251], radius: 1.5}
      - {center: [30.321, 23.725], radius: 1.5}
    oracle: {waypoints: [[19.005, 39.141], [13.5, 36.625], [13.25, 36.375], [12.875, 36.0], [12.125, 35.0], [11.625, 31.875], [16.625, 17.75], [28.375, 8.875], [29.676, 8.799]], planned_length: 42.3635, driven_length: 41.6492, optimal_time: 13.8831, step_limit: 84, oracle_steps: 50, min_clearance: 3.1351, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1896, average_visibility: 6.5776, dispersion: 1.7193, characteristic_dimension: 10.2207, tortuosity: 1.3171, score: 0.3105}
  - name: cup-hard-014
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [34.856, 38.826], heading: -2.049}
    target: {center: [17.002, 10.956], radius: 2.0}
    obstacles:
      - {center: [20.989, 25.462], radius: 1.5}
      - {center: [21.768, 26.679], radius: 1.5}
      - {center: [22.547, 27.895], radius: 1.5}
      - {center: [23.326, 29.111], radius: 1.5}
      - {center: [24.106, 30.327], radius: 1.5}
      - {center: [24.885, 31.544], radius: 1.5}
      - {center: [25.664, 32.76], radius: 1.5}
      - {center: [26.443, 33.976], radius: 1.5}
      - {center: [27.222, 35.193], radius: 1.5}
      - {center: [29.409, 20.068], radius: 1.5}
      - {center: [30.189, 21.284], radius: 1.5}
      - {center: [30.968, 22.501], radius: 1.5}
      - {center: [31.747, 23.717], radius: 1.5}
      - {center: [32.526, 24.933], radius: 1.5}
      - {center: [33.305, 26.15], radius: 1.5}
      - {center: [34.084, 27.366], radius: 1.5}
      - {center: [34.864, 28.582], radius: 1.5}
      - {center: [35.643, 29.798], radius: 1.5}
      - {center: [20.21, 24.246], radius: 1.5}
      - {center: [21.413, 23.475], radius: 1.5}
      - {center: [22.616, 22.705], radius: 1.5}
      - {center: [23.819, 21.934], radius: 1.5}
      - {center: [25.022, 21.164], radius: 1.5}
      - {center: [26.224, 20.393], radius: 1.5}
      - {center: [27.427, 19.622], radius: 1.5}
      - {center: [28.63, 18.852], radius: 1.5}
    oracle: {waypoints: [[34.856, 38.826], [26.375, 40.125], [24.125, 39.125], [17.125, 28.875], [15.125, 24.375], [17.002, 10.956]], planned_length: 41.9284, driven_length: 40.9316, optimal_time: 13.6439, step_limit: 82, oracle_steps: 47, min_clearance: 3.2162, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1992, average_visibility: 6.5871, dispersion: 1.6923, characteristic_dimension: 10.2013, tortuosity: 1.2668, score: 0.3035}
  - name: cup-hard-015
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [38.271, 35.31], heading: -2.729}
    target: {center: [11.44, 17.182], radius: 2.0}
    obstacles:
      - {center: [19.999, 29.194], radius: 1.5}
      - {center: [21.196, 30.002], radius: 1.5}
      - {center: [22.393, 30.811], radius: 1.5}
      - {center: [23.59, 31.62], radius: 1.5}
      - {center: [24.786, 32.428], radius: 1.5}
      - {center: [25.983, 33.237], radius: 1.5}
      - {center: [27.18, 34.045], radius: 1.5}
      - {center: [28.377, 34.854], radius: 1.5}
      - {center: [29.574, 35.663], radius: 1.5}
      - {center: [25.597, 20.908], radius: 1.5}
      - {center: [26.794, 21.716], radius: 1.5}
      - {center: [27.991, 22.525], radius: 1.5}
      - {center: [29.188, 23.333], radius: 1.5}
      - {center: [30.385, 24.142], radius: 1.5}
      - {center: [31.582, 24.951], radius: 1.5}
      - {center: [32.779, 25.759], radius: 1.5}
      - {center: [33.975, 26.568], radius: 1.5}
      - {center: [35.172, 27.377], radius: 1.5}
      - {center: [18.802, 28.385], radius: 1.5}
      - {center: [19.602, 27.201], radius: 1.5}
      - {center: [20.402, 26.018], radius: 1.5}
      - {center: [21.201, 24.834], radius: 1.5}
      - {center: [22.001, 23.65], radius: 1.5}
      - {center: [22.801, 22.466], radius: 1.5}
      - {center: [23.601, 21.283], radius: 1.5}
      - {center: [24.4, 20.099], radius: 1.5}
    oracle: {waypoints: [[38.271, 35.31], [40.125, 26.625], [39.375, 24.625], [30.125, 17.125], [23.875, 15.125], [11.44, 17.182]], planned_length: 42.0914, driven_length: 41.6914, optimal_time: 13.8971, step_limit: 84, oracle_steps: 48, min_clearance: 3.2067, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.078, average_visibility: 6.6152, dispersion: 1.7176, characteristic_dimension: 10.0895, tortuosity: 1.2999, score: 0.3138}
  - name: cup-hard-016
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [15.975, 11.69], heading: 1.504}
    target: {center: [31.174, 39.44], radius: 2.0}
    obstacles:
      - {center: [29.551, 25.538], radius: 1.5}
      - {center: [28.857, 24.272], radius: 1.5}
      - {center: [28.163, 23.005], radius: 1.5}
      - {center: [27.469, 21.738], radius: 1.5}
      - {center: [26.775, 20.471], radius: 1.5}
      - {center: [26.081, 19.204], radius: 1.5}
      - {center: [25.387, 17.937], radius: 1.5}
      - {center: [24.693, 16.67], radius: 1.5}
      - {center: [23.999, 15.404], radius: 1.5}
      - {center: [20.78, 30.342], radius: 1.5}
      - {center: [20.086, 29.075], radius: 1.5}
      - {center: [19.392, 27.809], radius: 1.5}
      - {center: [18.698, 26.542], radius: 1.5}
      - {center: [18.004, 25.275], radius: 1.5}
      - {center: [17.311, 24.008], radius: 1.5}
      - {center: [16.617, 22.741], radius: 1.5}
      - {center: [15.923, 21.474], radius: 1.5}
      - {center: [15.229, 20.207], radius: 1.5}
      - {center: [30.244, 26.805], radius: 1.5}
      - {center: [28.992, 27.492], radius: 1.5}
      - {center: [27.739, 28.178], radius: 1.5}
      - {center: [26.486, 28.864], radius: 1.5}
      - {center: [25.233, 29.55], radius: 1.5}
      - {center: [23.98, 30.237], radius: 1.5}
      - {center: [22.727, 30.923], radius: 1.5}
      - {center: [21.474, 31.609], radius: 1.5}
    oracle: {waypoints: [[15.975, 11.69], [10.625, 18.25], [10.25, 20.875], [12.125, 25.0], [17.75, 35.0], [26.125, 39.375], [31.174, 39.44]], planned_length: 41.6196, driven_length: 41.1763, optimal_time: 13.7254, step_limit: 83, oracle_steps: 46, min_clearance: 3.3671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2302, average_visibility: 6.5879, dispersion: 1.7024, characteristic_dimension: 10.2428, tortuosity: 1.3154, score: 0.3077}
  - name: cup-hard-017
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [38.145, 32.52], heading: -2.84}
    target: {center: [11.509, 14.706], radius: 2.0}
    obstacles:
      - {center: [19.487, 27.34], radius: 1.5}
      - {center: [20.687, 28.143], radius: 1.5}
      - {center: [21.888, 28.946], radius: 1.5}
      - {center: [23.089, 29.749], radius: 1.5}
      - {center: [24.29, 30.552], radius: 1.5}
      - {center: [25.49, 31.355], radius: 1.5}
      - {center: [26.691, 32.158], radius: 1.5}
      - {center: [27.892, 32.961], radius: 1.5}
      - {center: [29.092, 33.764], radius: 1.5}
      - {center: [25.046, 19.027], radius: 1.5}
      - {center: [26.246, 19.83], radius: 1.5}
      - {center: [27.447, 20.633], radius: 1.5}
      - {center: [28.648, 21.436], radius: 1.5}
      - {center: [29.849, 22.239], radius: 1.5}
      - {center: [31.049, 23.042], radius: 1.5}
      - {center: [32.25, 23.845], radius: 1.5}
      - {center: [33.451, 24.648], radius: 1.5}
      - {center: [34.651, 25.451], radius: 1.5}
      - {center: [18.286, 26.537], radius: 1.5}
      - {center: [19.08, 25.349], radius: 1.5}
      - {center: [19.874, 24.162], radius: 1.5}
      - {center: [20.668, 22.974], radius: 1.5}
      - {center: [21.463, 21.787], radius: 1.5}
      - {center: [22.257, 20.599], radius: 1.5}
      - {center: [23.051, 19.412], radius: 1.5}
      - {center: [23.845, 18.224], radius: 1.5}
    oracle: {waypoints: [[38.145, 32.52], [39.625, 24.875], [38.875, 22.75], [27.875, 14.625], [23.125, 13.25], [11.509, 14.706]], planned_length: 40.3677, driven_length: 39.836, optimal_time: 13.2787, step_limit: 80, oracle_steps: 46, min_clearance: 3.1853, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0783, average_visibility: 6.5701, dispersion: 1.7423, characteristic_dimension: 10.0988, tortuosity: 1.2598, score: 0.3106}
  - name: cup-hard-018
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [38.991, 30.534], heading: -2.241}
    target: {center: [10.47, 14.918], radius: 2.0}
    obstacles:
      - {center: [21.139, 27.053], radius: 1.5}
      - {center: [22.406, 27.746], radius: 1.5}
      - {center: [23.673, 28.44], radius: 1.5}
      - {center: [24.94, 29.134], radius: 1.5}
      - {center: [26.207, 29.827], radius: 1.5}
      - {center: [27.474, 30.521], radius: 1.5}
      - {center: [28.741, 31.215], radius: 1.5}
      - {center: [30.008, 31.909], radius: 1.5}
      - {center: [31.275, 32.602], radius: 1.5}
      - {center: [25.941, 18.281], radius: 1.5}
      - {center: [27.208, 18.975], radius: 1.5}
      - {center: [28.475, 19.669], radius: 1.5}
      - {center: [29.742, 20.362], radius: 1.5}
      - {center: [31.009, 21.056], radius: 1.5}
      - {center: [32.276, 21.75], radius: 1.5}
      - {center: [33.543, 22.443], radius: 1.5}
      - {center: [34.81, 23.137], radius: 1.5}
      - {center: [36.077, 23.831], radius: 1.5}
      - {center: [19.872, 26.359], radius: 1.5}
      - {center: [20.558, 25.106], radius: 1.5}
      - {center: [21.244, 23.853], radius: 1.5}
      - {center: [21.93, 22.6], radius: 1.5}
      - {center: [22.616, 21.347], radius: 1.5}
      - {center: [23.302, 20.094], radius: 1.5}
      - {center: [23.988, 18.841], radius: 1.5}
      - {center: [24.674, 17.588], radius: 1.5}
    oracle: {waypoints: [[38.991, 30.534], [41.125, 24.125], [40.875, 22.375], [39.75, 20.375], [31.125, 14.875], [24.0, 12.625], [10.47, 14.918]], planned_length: 42.2416, driven_length: 41.6467, optimal_time: 13.8822, step_limit: 84, oracle_steps: 47, min_clearance: 3.1481, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0311, average_visibility: 6.6078, dispersion: 1.7176, characteristic_dimension: 10.0461, tortuosity: 1.2991, score: 0.3164}
  - name: cup-hard-019
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [9.533, 30.415], heading: 0.072}
    target: {center: [38.814, 21.629], radius: 2.0}
    obstacles:
      - {center: [25.574, 21.23], radius: 1.5}
      - {center: [24.191, 21.646], radius: 1.5}
      - {center: [22.807, 22.061], radius: 1.5}
      - {center: [21.424, 22.476], radius: 1.5}
      - {center: [20.04, 22.891], radius: 1.5}
      - {center: [18.657, 23.306], radius: 1.5}
      - {center: [17.273, 23.721], radius: 1.5}
      - {center: [15.89, 24.136], radius: 1.5}
      - {center: [14.506, 24.552], radius: 1.5}
      - {center: [28.448, 30.809], radius: 1.5}
      - {center: [27.065, 31.224], radius: 1.5}
      - {center: [25.681, 31.639], radius: 1.5}
      - {center: [24.298, 32.054], radius: 1.5}
      - {center: [22.914, 32.469], radius: 1.5}
      - {center: [21.531, 32.884], radius: 1.5}
      - {center: [20.147, 33.299], radius: 1.5}
      - {center: [18.764, 33.715], radius: 1.5}
      - {center: [17.38, 34.13], radius: 1.5}
      - {center: [26.958, 20.815], radius: 1.5}
      - {center: [27.368, 22.184], radius: 1.5}
      - {center: [27.779, 23.552], radius: 1.5}
      - {center: [28.189, 24.92], radius: 1.5}
      - {center: [28.6, 26.288], radius: 1.5}
      - {center: [29.011, 27.657], radius: 1.5}
      - {center: [29.421, 29.025], radius: 1.5}
      - {center: [29.832, 30.393], radius: 1.5}
    oracle: {waypoints: [[9.533, 30.415], [9.875, 22.625], [11.75, 20.375], [20.125, 17.625], [27.125, 15.75], [29.0, 16.25], [38.814, 21.629]], planned_length: 39.92, driven_length: 39.0221, optimal_time: 13.0074, step_limit: 79, oracle_steps: 46, min_clearance: 3.2831, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2119, average_visibility: 6.5552, dispersion: 1.8012, characteristic_dimension: 10.2151, tortuosity: 1.3058, score: 0.3111}
  - name: cup-hard-020
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
    start: {position: [22.988, 39.436], heading: -1.697}
    target: {center: [32.448, 9.901], radius: 2.0}
    obstacles:
      - {center: [22.64, 19.867], radius: 1.5}
      - {center: [22.199, 21.243], radius: 1.5}
      - {center: [21.759, 22.619], radius: 1.5}
      - {center: [21.318, 23.994], radius: 1.5}
      - {center: [20.877, 25.37], radius: 1.5}
      - {center: [20.437, 26.745], radius: 1.5}
      - {center: [19.996, 28.121], radius: 1.5}
      - {center: [19.556, 29.497], radius: 1.5}
      - {center: [19.115, 30.872], radius: 1.5}
      - {center: [32.163, 22.918], radius: 1.5}
      - {center: [31.723, 24.293], radius: 1.5}
      - {center: [31.282, 25.669], radius: 1.5}
      - {center: [30.841, 27.044], radius: 1.5}
      - {center: [30.401, 28.42], radius: 1.5}
      - {center: [29.96, 29.796], radius: 1.5}
      - {center: [29.52, 31.171], radius: 1.5}
      - {center: [29.079, 32.547], radius: 1.5}
      - {center: [28.638, 33.923], radius: 1.5}
      - {center: [23.08, 18.492], radius: 1.5}
      - {center: [24.441, 18.928], radius: 1.5}
      - {center: [25.801, 19.363], radius: 1.5}
      - {center: [27.162, 19.799], radius: 1.5}
      - {center: [28.522, 20.235], radius: 1.5}
      - {center: [29.883, 20.671], radius: 1.5}
      - {center: [31.243, 21.106], radius: 1.5}
      - {center: [32.604, 21.542], radius: 1.5}
    oracle: {waypoints: [[22.988, 39.436], [31.0, 38.375], [33.0, 36.375], [37.625, 22.125], [37.375, 20.0], [32.448, 9.901]], planned_length: 39.2686, driven_length: 38.3209, optimal_time: 12.7736, step_limit: 77, oracle_steps: 45, min_clearance: 3.186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2249, average_visibility: 6.554, dispersion: 1.8113, characteristic_dimension: 10.2532, tortuosity: 1.2662, score: 0.3055}
  - name: cup-hard-021
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [15.704, 12.613], heading: 1.312}
    target: {center: [35.136, 37.549], radius: 2.0}
    obstacles:
      - {center: [32.311, 23.978], radius: 1.5}
      - {center: [31.424, 22.839], radius: 1.5}
      - {center: [30.536, 21.699], radius: 1.5}
      - {center: [29.648, 20.56], radius: 1.5}
      - {center: [28.76, 19.421], radius: 1.5}
      - {center: [27.872, 18.281], radius: 1.5}
      - {center: [26.984, 17.142], radius: 1.5}
      - {center: [26.096, 16.003], radius: 1.5}
      - {center: [25.209, 14.863], radius: 1.5}
      - {center: [24.424, 30.125], radius: 1.5}
      - {center: [23.536, 28.986], radius: 1.5}
      - {center: [22.648, 27.846], radius: 1.5}
      - {center: [21.76, 26.707], radius: 1.5}
      - {center: [20.872, 25.567], radius: 1.5}
      - {center: [19.984, 24.428], radius: 1.5}
      - {center: [19.096, 23.289], radius: 1.5}
      - {center: [18.209, 22.149], radius: 1.5}
      - {center: [17.321, 21.01], radius: 1.5}
      - {center: [33.199, 25.118], radius: 1.5}
      - {center: [32.072, 25.996], radius: 1.5}
      - {center: [30.946, 26.874], radius: 1.5}
      - {center: [29.819, 27.752], radius: 1.5}
      - {center: [28.692, 28.63], radius: 1.5}
      - {center: [27.565, 29.508], radius: 1.5}
      - {center: [26.438, 30.386], radius: 1.5}
      - {center: [25.311, 31.264], radius: 1.5}
    oracle: {waypoints: [[15.704, 12.613], [12.25, 20.875], [12.875, 23.375], [22.125, 35.125], [28.625, 37.625], [35.136, 37.549]], planned_length: 39.9616, driven_length: 39.1673, optimal_time: 13.0558, step_limit: 79, oracle_steps: 44, min_clearance: 3.1833, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2322, average_visibility: 6.5747, dispersion: 1.7391, characteristic_dimension: 10.2347, tortuosity: 1.2641, score: 0.3029}
  - name: cup-hard-022
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [10.848, 29.864], heading: -0.861}
    target: {center: [40.068, 19.191], radius: 2.0}
    obstacles:
      - {center: [25.286, 19.528], radius: 1.5}
      - {center: [23.929, 20.023], radius: 1.5}
      - {center: [22.572, 20.519], radius: 1.5}
      - {center: [21.216, 21.015], radius: 1.5}
      - {center: [19.859, 21.51], radius: 1.5}
      - {center: [18.502, 22.006], radius: 1.5}
      - {center: [17.145, 22.501], radius: 1.5}
      - {center: [15.789, 22.997], radius: 1.5}
      - {center: [14.432, 23.493], radius: 1.5}
      - {center: [28.717, 28.921], radius: 1.5}
      - {center: [27.36, 29.416], radius: 1.5}
      - {center: [26.003, 29.912], radius: 1.5}
      - {center: [24.647, 30.408], radius: 1.5}
      - {center: [23.29, 30.903], radius: 1.5}
      - {center: [21.933, 31.399], radius: 1.5}
      - {center: [20.576, 31.894], radius: 1.5}
      - {center: [19.22, 32.39], radius: 1.5}
      - {center: [17.863, 32.886], radius: 1.5}
      - {center: [26.643, 19.032], radius: 1.5}
      - {center: [27.133, 20.374], radius: 1.5}
      - {center: [27.623, 21.716], radius: 1.5}
      - {center: [28.113, 23.058], radius: 1.5}
      - {center: [28.603, 24.4], radius: 1.5}
      - {center: [29.093, 25.742], radius: 1.5}
      - {center: [29.584, 27.083], radius: 1.5}
      - {center: [30.074, 28.425], radius: 1.5}
    oracle: {waypoints: [[10.848, 29.864], [9.5, 22.625], [10.25, 20.75], [13.125, 18.625], [26.375, 14.0], [28.5, 14.375], [40.068, 19.191]], planned_length: 41.6803, driven_length: 41.5656, optimal_time: 13.8552, step_limit: 84, oracle_steps: 47, min_clearance: 3.1445, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1912, average_visibility: 6.5688, dispersion: 1.7738, characteristic_dimension: 10.2304, tortuosity: 1.3398, score: 0.3144}
  - name: cup-hard-023
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
    start: {position: [8.509, 32.619], heading: 0.301}
    target: {center: [38.747, 26.857], radius: 2.0}
    obstacles:
      - {center: [26.314, 25.279], radius: 1.5}
      - {center: [24.895, 25.55], radius: 1.5}
      - {center: [23.476, 25.82], radius: 1.5}
      - {center: [22.057, 26.09], radius: 1.5}
      - {center: [20.638, 26.361], radius: 1.5}
      - {center: [19.219, 26.631], radius: 1.5}
      - {center: [17.8, 26.901], radius: 1.5}
      - {center: [16.381, 27.172], radius: 1.5}
      - {center: [14.962, 27.442], radius: 1.5}
      - {center: [28.185, 35.103], radius: 1.5}
      - {center: [26.766, 35.373], radius: 1.5}
      - {center: [25.348, 35.643], radius: 1.5}
      - {center: [23.929, 35.914], radius: 1.5}
      - {center: [22.51, 36.184], radius: 1.5}
      - {center: [21.091, 36.454], radius: 1.5}
      - {center: [19.672, 36.725], radius: 1.5}
      - {center: [18.253, 36.995], radius: 1.5}
      - {center: [16.834, 37.265], radius: 1.5}
      - {center: [27.733, 25.009], radius: 1.5}
      - {center: [28.0, 26.412], radius: 1.5}
      - {center: [28.267, 27.816], radius: 1.5}
      - {center: [28.535, 29.219], radius: 1.5}
      - {center: [28.802, 30.622], radius: 1.5}
      - {center: [29.07, 32.025], radius: 1.5}
      - {center: [29.337, 33.429], radius: 1.5}
      - {center: [29.604, 34.832], radius: 1.5}
    oracle: {waypoints: [[8.509, 32.619], [10.625, 24.875], [11.5, 23.75], [14.125, 22.5], [28.125, 20.0], [30.75, 21.0], [38.747, 26.857]], planned_length: 39.3035, driven_length: 38.2511, optimal_time: 12.7504, step_limit: 77, oracle_steps: 45, min_clearance: 3.1767, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3217, average_visibility: 6.5578, dispersion: 1.8239, characteristic_dimension: 10.3218, tortuosity: 1.2768, score: 0.3022}
  - name: cup-hard-024
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [11.965, 26.219], heading: -0.86}
    target: {center: [40.035, 15.447], radius: 2.0}
    obstacles:
      - {center: [25.485, 15.784], radius: 1.5}
      - {center: [24.137, 16.301], radius: 1.5}
      - {center: [22.788, 16.819], radius: 1.5}
      - {center: [21.44, 17.336], radius: 1.5}
      - {center: [20.091, 17.854], radius: 1.5}
      - {center: [18.743, 18.371], radius: 1.5}
      - {center: [17.394, 18.889], radius: 1.5}
      - {center: [16.046, 19.406], radius: 1.5}
      - {center: [14.697, 19.924], radius: 1.5}
      - {center: [29.068, 25.12], radius: 1.5}
      - {center: [27.72, 25.638], radius: 1.5}
      - {center: [26.371, 26.155], radius: 1.5}
      - {center: [25.022, 26.673], radius: 1.5}
      - {center: [23.674, 27.19], radius: 1.5}
      - {center: [22.325, 27.708], radius: 1.5}
      - {center: [20.977, 28.225], radius: 1.5}
      - {center: [19.628, 28.743], radius: 1.5}
      - {center: [18.28, 29.26], radius: 1.5}
      - {center: [26.834, 15.266], radius: 1.5}
      - {center: [27.346, 16.6], radius: 1.5}
      - {center: [27.858, 17.934], radius: 1.5}
      - {center: [28.369, 19.268], radius: 1.5}
      - {center: [28.881, 20.601], radius: 1.5}
      - {center: [29.393, 21.935], radius: 1.5}
      - {center: [29.905, 23.269], radius: 1.5}
      - {center: [30.417, 24.603], radius: 1.5}
    oracle: {waypoints: [[11.965, 26.219], [9.625, 20.125], [10.125, 17.875], [13.25, 15.125], [26.625, 10.25], [28.75, 10.625], [40.035, 15.447]], planned_length: 41.661, driven_length: 40.8478, optimal_time: 13.6159, step_limit: 82, oracle_steps: 48, min_clearance: 3.116, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0591, average_visibility: 6.5535, dispersion: 1.7976, characteristic_dimension: 10.0649, tortuosity: 1.3857, score: 0.3282}
  - name: cup-hard-025
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [20.786, 7.144], heading: 1.395}
    target: {center: [26.78, 39.831], radius: 2.0}
    obstacles:
      - {center: [28.956, 23.214], radius: 1.5}
      - {center: [28.695, 21.793], radius: 1.5}
      - {center: [28.435, 20.372], radius: 1.5}
      - {center: [28.174, 18.952], radius: 1.5}
      - {center: [27.914, 17.531], radius: 1.5}
      - {center: [27.653, 16.11], radius: 1.5}
      - {center: [27.393, 14.689], radius: 1.5}
      - {center: [27.132, 13.269], radius: 1.5}
      - {center: [26.872, 11.848], radius: 1.5}
      - {center: [19.12, 25.017], radius: 1.5}
      - {center: [18.859, 23.597], radius: 1.5}
      - {center: [18.599, 22.176], radius: 1.5}
      - {center: [18.338, 20.755], radius: 1.5}
      - {center: [18.078, 19.334], radius: 1.5}
      - {center: [17.817, 17.914], radius: 1.5}
      - {center: [17.557, 16.493], radius: 1.5}
      - {center: [17.296, 15.072], radius: 1.5}
      - {center: [17.036, 13.651], radius: 1.5}
      - {center: [29.216, 24.635], radius: 1.5}
      - {center: [27.811, 24.892], radius: 1.5}
      - {center: [26.406, 25.15], radius: 1.5}
      - {center: [25.001, 25.408], radius: 1.5}
      - {center: [23.596, 25.665], radius: 1.5}
      - {center: [22.191, 25.923], radius: 1.5}
      - {center: [20.786, 26.181], radius: 1.5}
      - {center: [19.38, 26.438], radius: 1.5}
    oracle: {waypoints: [[20.786, 7.144], [13.875, 9.75], [12.625, 11.25], [12.0, 13.875], [14.875, 28.625], [15.625, 29.75], [26.78, 39.831]], planned_length: 43.4519, driven_length: 42.5773, optimal_time: 14.1924, step_limit: 86, oracle_steps: 49, min_clearance: 3.1128, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2658, average_visibility: 6.5945, dispersion: 1.6686, characteristic_dimension: 10.2694, tortuosity: 1.3075, score: 0.304}
  - name: cup-hard-026
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [23.38, 9.917], heading: 2.008}
    target: {center: [25.599, 42.488], radius: 2.0}
    obstacles:
      - {center: [30.917, 28.486], radius: 1.5}
      - {center: [30.819, 27.045], radius: 1.5}
      - {center: [30.721, 25.604], radius: 1.5}
      - {center: [30.622, 24.163], radius: 1.5}
      - {center: [30.524, 22.722], radius: 1.5}
      - {center: [30.426, 21.281], radius: 1.5}
      - {center: [30.328, 19.84], radius: 1.5}
      - {center: [30.23, 18.399], radius: 1.5}
      - {center: [30.132, 16.957], radius: 1.5}
      - {center: [20.94, 29.166], radius: 1.5}
      - {center: [20.842, 27.725], radius: 1.5}
      - {center: [20.744, 26.284], radius: 1.5}
      - {center: [20.645, 24.843], radius: 1.5}
      - {center: [20.547, 23.401], radius: 1.5}
      - {center: [20.449, 21.96], radius: 1.5}
      - {center: [20.351, 20.519], radius: 1.5}
      - {center: [20.253, 19.078], radius: 1.5}
      - {center: [20.155, 17.637], radius: 1.5}
      - {center: [31.015, 29.927], radius: 1.5}
      - {center: [29.59, 30.024], radius: 1.5}
      - {center: [28.164, 30.122], radius: 1.5}
      - {center: [26.739, 30.219], radius: 1.5}
      - {center: [25.314, 30.316], radius: 1.5}
      - {center: [23.889, 30.413], radius: 1.5}
      - {center: [22.463, 30.51], radius: 1.5}
      - {center: [21.038, 30.607], radius: 1.5}
    oracle: {waypoints: [[23.38, 9.917], [16.25, 14.5], [15.25, 16.625], [15.625, 24.375], [16.375, 32.5], [17.375, 34.0], [25.599, 42.488]], planned_length: 40.3645, driven_length: 39.2316, optimal_time: 13.0772, step_limit: 79, oracle_steps: 43, min_clearance: 3.235, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2512, average_visibility: 6.5719, dispersion: 1.7546, characteristic_dimension: 10.3046, tortuosity: 1.2364, score: 0.2978}
  - name: cup-hard-027
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [11.731, 15.193], heading: 0.116}
    target: {center: [37.931, 34.639], radius: 2.0}
    obstacles:
      - {center: [30.034, 21.309], radius: 1.5}
      - {center: [28.874, 20.449], radius: 1.5}
      - {center: [27.714, 19.588], radius: 1.5}
      - {center: [26.554, 18.727], radius: 1.5}
      - {center: [25.394, 17.866], radius: 1.5}
      - {center: [24.234, 17.005], radius: 1.5}
      - {center: [23.074, 16.144], radius: 1.5}
      - {center: [21.914, 15.283], radius: 1.5}
      - {center: [20.755, 14.422], radius: 1.5}
      - {center: [24.074, 29.339], radius: 1.5}
      - {center: [22.914, 28.479], radius: 1.5}
      - {center: [21.754, 27.618], radius: 1.5}
      - {center: [20.594, 26.757], radius: 1.5}
      - {center: [19.434, 25.896], radius: 1.5}
      - {center: [18.274, 25.035], radius: 1.5}
      - {center: [17.114, 24.174], radius: 1.5}
      - {center: [15.955, 23.313], radius: 1.5}
      - {center: [14.795, 22.452], radius: 1.5}
      - {center: [31.193, 22.17], radius: 1.5}
      - {center: [30.342, 23.317], radius: 1.5}
      - {center: [29.491, 24.465], radius: 1.5}
      - {center: [28.639, 25.612], radius: 1.5}
      - {center: [27.788, 26.759], radius: 1.5}
      - {center: [26.936, 27.906], radius: 1.5}
      - {center: [26.085, 29.053], radius: 1.5}
      - {center: [25.234, 30.2], radius: 1.5}
    oracle: {waypoints: [[11.731, 15.193], [9.875, 23.375], [11.0, 25.75], [24.25, 35.125], [37.931, 34.639]], planned_length: 40.9387, driven_length: 40.5865, optimal_time: 13.5288, step_limit: 82, oracle_steps: 48, min_clearance: 2.983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0888, average_visibility: 6.5438, dispersion: 1.7212, characteristic_dimension: 10.1341, tortuosity: 1.2547, score: 0.3092}
  - name: cup-hard-028
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [38.966, 23.994], heading: -3.099}
    target: {center: [7.954, 19.935], radius: 2.0}
    obstacles:
      - {center: [20.939, 25.743], radius: 1.5}
      - {center: [22.371, 25.93], radius: 1.5}
      - {center: [23.803, 26.118], radius: 1.5}
      - {center: [25.236, 26.305], radius: 1.5}
      - {center: [26.668, 26.493], radius: 1.5}
      - {center: [28.1, 26.68], radius: 1.5}
      - {center: [29.532, 26.868], radius: 1.5}
      - {center: [30.965, 27.055], radius: 1.5}
      - {center: [32.397, 27.243], radius: 1.5}
      - {center: [22.237, 15.828], radius: 1.5}
      - {center: [23.669, 16.015], radius: 1.5}
      - {center: [25.101, 16.203], radius: 1.5}
      - {center: [26.534, 16.39], radius: 1.5}
      - {center: [27.966, 16.577], radius: 1.5}
      - {center: [29.398, 16.765], radius: 1.5}
      - {center: [30.83, 16.952], radius: 1.5}
      - {center: [32.263, 17.14], radius: 1.5}
      - {center: [33.695, 17.327], radius: 1.5}
      - {center: [19.507, 25.556], radius: 1.5}
      - {center: [19.692, 24.139], radius: 1.5}
      - {center: [19.878, 22.723], radius: 1.5}
      - {center: [20.063, 21.306], radius: 1.5}
      - {center: [20.248, 19.89], radius: 1.5}
      - {center: [20.434, 18.473], radius: 1.5}
      - {center: [20.619, 17.057], radius: 1.5}
      - {center: [20.805, 15.64], radius: 1.5}
    oracle: {waypoints: [[38.966, 23.994], [36.0, 30.75], [34.0, 32.0], [31.25, 32.125], [17.75, 30.25], [15.875, 29.0], [7.954, 19.935]], planned_length: 40.4109, driven_length: 39.5824, optimal_time: 13.1941, step_limit: 80, oracle_steps: 46, min_clearance: 3.2323, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2104, average_visibility: 6.5692, dispersion: 1.7423, characteristic_dimension: 10.2108, tortuosity: 1.2921, score: 0.3078}
  - name: cup-hard-029
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [33.518, 10.802], heading: 1.423}
    target: {center: [23.706, 40.86], radius: 2.0}
    obstacles:
      - {center: [31.574, 29.519], radius: 1.5}
      - {center: [32.023, 28.146], radius: 1.5}
      - {center: [32.471, 26.773], radius: 1.5}
      - {center: [32.919, 25.4], radius: 1.5}
      - {center: [33.367, 24.027], radius: 1.5}
      - {center: [33.815, 22.654], radius: 1.5}
      - {center: [34.264, 21.28], radius: 1.5}
      - {center: [34.712, 19.907], radius: 1.5}
      - {center: [35.16, 18.534], radius: 1.5}
      - {center: [22.068, 26.416], radius: 1.5}
      - {center: [22.516, 25.043], radius: 1.5}
      - {center: [22.964, 23.67], radius: 1.5}
      - {center: [23.413, 22.297], radius: 1.5}
      - {center: [23.861, 20.924], radius: 1.5}
      - {center: [24.309, 19.55], radius: 1.5}
      - {center: [24.757, 18.177], radius: 1.5}
      - {center: [25.206, 16.804], radius: 1.5}
      - {center: [25.654, 15.431], radius: 1.5}
      - {center: [31.126, 30.892], radius: 1.5}
      - {center: [29.768, 30.449], radius: 1.5}
      - {center: [28.41, 30.006], radius: 1.5}
      - {center: [27.052, 29.562], radius: 1.5}
      - {center: [25.694, 29.119], radius: 1.5}
      - {center: [24.336, 28.676], radius: 1.5}
      - {center: [22.978, 28.233], radius: 1.5}
      - {center: [21.62, 27.789], radius: 1.5}
    oracle: {waypoints: [[33.518, 10.802], [39.625, 16.25], [40.125, 19.125], [35.25, 33.75], [26.125, 40.875], [23.706, 40.86]], planned_length: 40.5144, driven_length: 39.9454, optimal_time: 13.3151, step_limit: 80, oracle_steps: 46, min_clearance: 3.1069, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1776, average_visibility: 6.5647, dispersion: 1.6829, characteristic_dimension: 10.1847, tortuosity: 1.2813, score: 0.3068}
  - name: cup-hard-030
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [17.807, 39.415], heading: -1.026}
    target: {center: [31.457, 10.944], radius: 2.0}
    obstacles:
      - {center: [19.73, 21.56], radius: 1.5}
      - {center: [19.105, 22.863], radius: 1.5}
      - {center: [18.481, 24.165], radius: 1.5}
      - {center: [17.856, 25.468], radius: 1.5}
      - {center: [17.232, 26.77], radius: 1.5}
      - {center: [16.608, 28.073], radius: 1.5}
      - {center: [15.983, 29.375], radius: 1.5}
      - {center: [15.359, 30.678], radius: 1.5}
      - {center: [14.734, 31.98], radius: 1.5}
      - {center: [28.747, 25.883], radius: 1.5}
      - {center: [28.123, 27.186], radius: 1.5}
      - {center: [27.498, 28.488], radius: 1.5}
      - {center: [26.874, 29.791], radius: 1.5}
      - {center: [26.249, 31.093], radius: 1.5}
      - {center: [25.625, 32.396], radius: 1.5}
      - {center: [25.0, 33.698], radius: 1.5}
      - {center: [24.376, 35.001], radius: 1.5}
      - {center: [23.752, 36.303], radius: 1.5}
      - {center: [20.354, 20.258], radius: 1.5}
      - {center: [21.642, 20.875], radius: 1.5}
      - {center: [22.931, 21.493], radius: 1.5}
      - {center: [24.219, 22.111], radius: 1.5}
      - {center: [25.507, 22.728], radius: 1.5}
      - {center: [26.795, 23.346], radius: 1.5}
      - {center: [28.083, 23.963], radius: 1.5}
      - {center: [29.372, 24.581], radius: 1.5}
    oracle: {waypoints: [[17.807, 39.415], [23.875, 41.375], [25.5, 41.0], [27.0, 40.125], [31.375, 33.875], [34.375, 25.125], [34.125, 23.0], [31.457, 10.944]], planned_length: 41.1474, driven_length: 40.4237, optimal_time: 13.4746, step_limit: 81, oracle_steps: 47, min_clearance: 3.1814, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2888, average_visibility: 6.6228, dispersion: 1.747, characteristic_dimension: 10.3002, tortuosity: 1.3032, score: 0.3032}
  - name: cup-hard-031
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [33.399, 9.552], heading: 1.551}
    target: {center: [31.711, 40.766], radius: 2.0}
    obstacles:
      - {center: [38.685, 27.306], radius: 1.5}
      - {center: [38.763, 25.864], radius: 1.5}
      - {center: [38.841, 24.422], radius: 1.5}
      - {center: [38.92, 22.979], radius: 1.5}
      - {center: [38.998, 21.537], radius: 1.5}
      - {center: [39.076, 20.095], radius: 1.5}
      - {center: [39.154, 18.652], radius: 1.5}
      - {center: [39.232, 17.21], radius: 1.5}
      - {center: [39.31, 15.768], radius: 1.5}
      - {center: [28.7, 26.766], radius: 1.5}
      - {center: [28.778, 25.324], radius: 1.5}
      - {center: [28.856, 23.882], radius: 1.5}
      - {center: [28.934, 22.439], radius: 1.5}
      - {center: [29.012, 20.997], radius: 1.5}
      - {center: [29.09, 19.555], radius: 1.5}
      - {center: [29.168, 18.112], radius: 1.5}
      - {center: [29.246, 16.67], radius: 1.5}
      - {center: [29.324, 15.228], radius: 1.5}
      - {center: [38.607, 28.749], radius: 1.5}
      - {center: [37.181, 28.672], radius: 1.5}
      - {center: [35.754, 28.594], radius: 1.5}
      - {center: [34.328, 28.517], radius: 1.5}
      - {center: [32.901, 28.44], radius: 1.5}
      - {center: [31.475, 28.363], radius: 1.5}
      - {center: [30.049, 28.286], radius: 1.5}
      - {center: [28.622, 28.209], radius: 1.5}
    oracle: {waypoints: [[33.399, 9.552], [27.0, 10.75], [25.125, 12.5], [24.25, 15.125], [23.625, 28.0], [24.375, 30.875], [31.711, 40.766]], planned_length: 40.0179, driven_length: 39.8689, optimal_time: 13.2896, step_limit: 80, oracle_steps: 46, min_clearance: 3.2951, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2834, average_visibility: 6.5755, dispersion: 1.7407, characteristic_dimension: 10.3147, tortuosity: 1.2802, score: 0.3016}
  - name: cup-hard-032
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [17.58, 38.902], heading: -1.169}
    target: {center: [28.528, 10.079], radius: 2.0}
    obstacles:
      - {center: [17.496, 20.883], radius: 1.5}
      - {center: [16.983, 22.233], radius: 1.5}
      - {center: [16.47, 23.583], radius: 1.5}
      - {center: [15.957, 24.934], radius: 1.5}
      - {center: [15.444, 26.284], radius: 1.5}
      - {center: [14.931, 27.634], radius: 1.5}
      - {center: [14.418, 28.985], radius: 1.5}
      - {center: [13.905, 30.335], radius: 1.5}
      - {center: [13.392, 31.685], radius: 1.5}
      - {center: [26.844, 24.433], radius: 1.5}
      - {center: [26.331, 25.784], radius: 1.5}
      - {center: [25.818, 27.134], radius: 1.5}
      - {center: [25.305, 28.484], radius: 1.5}
      - {center: [24.792, 29.835], radius: 1.5}
      - {center: [24.28, 31.185], radius: 1.5}
      - {center: [23.767, 32.535], radius: 1.5}
      - {center: [23.254, 33.886], radius: 1.5}
      - {center: [22.741, 35.236], radius: 1.5}
      - {center: [18.008, 19.532], radius: 1.5}
      - {center: [19.344, 20.04], radius: 1.5}
      - {center: [20.679, 20.547], radius: 1.5}
      - {center: [22.015, 21.054], radius: 1.5}
      - {center: [23.35, 21.561], radius: 1.5}
      - {center: [24.686, 22.069], radius: 1.5}
      - {center: [26.021, 22.576], radius: 1.5}
      - {center: [27.357, 23.083], radius: 1.5}
    oracle: {waypoints: [[17.58, 38.902], [23.875, 40.125], [25.75, 39.25], [28.625, 34.375], [32.375, 23.625], [32.125, 21.5], [28.528, 10.079]], planned_length: 39.6404, driven_length: 39.1865, optimal_time: 13.0622, step_limit: 79, oracle_steps: 47, min_clearance: 2.9148, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0846, average_visibility: 6.5661, dispersion: 1.725, characteristic_dimension: 10.1408, tortuosity: 1.2857, score: 0.3125}
  - name: cup-hard-033
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [15.192, 11.375], heading: 1.224}
    target: {center: [34.412, 38.451], radius: 2.0}
    obstacles:
      - {center: [30.277, 24.359], radius: 1.5}
      - {center: [29.441, 23.181], radius: 1.5}
      - {center: [28.605, 22.003], radius: 1.5}
      - {center: [27.769, 20.825], radius: 1.5}
      - {center: [26.933, 19.647], radius: 1.5}
      - {center: [26.097, 18.469], radius: 1.5}
      - {center: [25.261, 17.291], radius: 1.5}
      - {center: [24.425, 16.114], radius: 1.5}
      - {center: [23.589, 14.936], radius: 1.5}
      - {center: [22.123, 30.147], radius: 1.5}
      - {center: [21.287, 28.969], radius: 1.5}
      - {center: [20.451, 27.791], radius: 1.5}
      - {center: [19.615, 26.613], radius: 1.5}
      - {center: [18.779, 25.435], radius: 1.5}
      - {center: [17.942, 24.258], radius: 1.5}
      - {center: [17.106, 23.08], radius: 1.5}
      - {center: [16.27, 21.902], radius: 1.5}
      - {center: [15.434, 20.724], radius: 1.5}
      - {center: [31.113, 25.536], radius: 1.5}
      - {center: [29.949, 26.363], radius: 1.5}
      - {center: [28.784, 27.19], radius: 1.5}
      - {center: [27.619, 28.017], radius: 1.5}
      - {center: [26.454, 28.844], radius: 1.5}
      - {center: [25.289, 29.671], radius: 1.5}
      - {center: [24.124, 30.498], radius: 1.5}
      - {center: [22.959, 31.325], radius: 1.5}
    oracle: {waypoints: [[15.192, 11.375], [25.0, 10.125], [27.0, 11.25], [35.625, 23.375], [36.125, 25.125], [35.875, 27.125], [34.412, 38.451]], planned_length: 42.3174, driven_length: 41.4614, optimal_time: 13.8205, step_limit: 83, oracle_steps: 48, min_clearance: 3.1995, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0948, average_visibility: 6.5879, dispersion: 1.6842, characteristic_dimension: 10.1202, tortuosity: 1.2745, score: 0.3095}
  - name: cup-hard-034
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [36.112, 35.116], heading: -2.643}
    target: {center: [12.191, 15.09], radius: 2.0}
    obstacles:
      - {center: [20.396, 27.93], radius: 1.5}
      - {center: [21.503, 28.857], radius: 1.5}
      - {center: [22.611, 29.784], radius: 1.5}
      - {center: [23.719, 30.711], radius: 1.5}
      - {center: [24.826, 31.639], radius: 1.5}
      - {center: [25.934, 32.566], radius: 1.5}
      - {center: [27.041, 33.493], radius: 1.5}
      - {center: [28.149, 34.42], radius: 1.5}
      - {center: [29.256, 35.347], radius: 1.5}
      - {center: [26.815, 20.262], radius: 1.5}
      - {center: [27.923, 21.189], radius: 1.5}
      - {center: [29.03, 22.116], radius: 1.5}
      - {center: [30.138, 23.044], radius: 1.5}
      - {center: [31.245, 23.971], radius: 1.5}
      - {center: [32.353, 24.898], radius: 1.5}
      - {center: [33.46, 25.825], radius: 1.5}
      - {center: [34.568, 26.752], radius: 1.5}
      - {center: [35.676, 27.68], radius: 1.5}
      - {center: [19.288, 27.002], radius: 1.5}
      - {center: [20.205, 25.907], radius: 1.5}
      - {center: [21.122, 24.812], radius: 1.5}
      - {center: [22.039, 23.716], radius: 1.5}
      - {center: [22.956, 22.621], radius: 1.5}
      - {center: [23.873, 21.525], radius: 1.5}
      - {center: [24.791, 20.43], radius: 1.5}
      - {center: [25.708, 19.335], radius: 1.5}
    oracle: {waypoints: [[36.112, 35.116], [31.5, 39.875], [29.375, 40.375], [27.75, 40.125], [26.125, 39.25], [15.25, 30.0], [12.125, 18.625], [12.191, 15.09]], planned_length: 41.9088, driven_length: 41.0141, optimal_time: 13.6714, step_limit: 83, oracle_steps: 48, min_clearance: 3.19, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1881, average_visibility: 6.5762, dispersion: 1.7515, characteristic_dimension: 10.214, tortuosity: 1.3434, score: 0.3145}
  - name: cup-hard-035
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [6.826, 23.753], heading: -0.539}
    target: {center: [39.646, 19.209], radius: 2.0}
    obstacles:
      - {center: [24.871, 17.088], radius: 1.5}
      - {center: [23.441, 17.286], radius: 1.5}
      - {center: [22.01, 17.484], radius: 1.5}
      - {center: [20.579, 17.682], radius: 1.5}
      - {center: [19.148, 17.88], radius: 1.5}
      - {center: [17.717, 18.079], radius: 1.5}
      - {center: [16.287, 18.277], radius: 1.5}
      - {center: [14.856, 18.475], radius: 1.5}
      - {center: [13.425, 18.673], radius: 1.5}
      - {center: [26.243, 26.994], radius: 1.5}
      - {center: [24.812, 27.192], radius: 1.5}
      - {center: [23.381, 27.39], radius: 1.5}
      - {center: [21.95, 27.588], radius: 1.5}
      - {center: [20.52, 27.786], radius: 1.5}
      - {center: [19.089, 27.984], radius: 1.5}
      - {center: [17.658, 28.182], radius: 1.5}
      - {center: [16.227, 28.38], radius: 1.5}
      - {center: [14.796, 28.578], radius: 1.5}
      - {center: [26.302, 16.89], radius: 1.5}
      - {center: [26.498, 18.305], radius: 1.5}
      - {center: [26.694, 19.72], radius: 1.5}
      - {center: [26.89, 21.135], radius: 1.5}
      - {center: [27.086, 22.55], radius: 1.5}
      - {center: [27.282, 23.965], radius: 1.5}
      - {center: [27.478, 25.38], radius: 1.5}
      - {center: [27.674, 26.796], radius: 1.5}
    oracle: {waypoints: [[6.826, 23.753], [9.5, 15.5], [11.25, 14.125], [26.125, 11.875], [27.875, 12.125], [39.646, 19.209]], planned_length: 41.4512, driven_length: 40.3776, optimal_time: 13.4592, step_limit: 81, oracle_steps: 45, min_clearance: 3.177, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2136, average_visibility: 6.5825, dispersion: 1.7006, characteristic_dimension: 10.2268, tortuosity: 1.2511, score: 0.3009}
  - name: cup-hard-036
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [8.566, 32.774], heading: -0.156}
    target: {center: [42.246, 30.48], radius: 2.0}
    obstacles:
      - {center: [27.421, 25.264], radius: 1.5}
      - {center: [25.98, 25.362], radius: 1.5}
      - {center: [24.539, 25.46], radius: 1.5}
      - {center: [23.098, 25.558], radius: 1.5}
      - {center: [21.657, 25.656], radius: 1.5}
      - {center: [20.216, 25.755], radius: 1.5}
      - {center: [18.775, 25.853], radius: 1.5}
      - {center: [17.334, 25.951], radius: 1.5}
      - {center: [15.892, 26.049], radius: 1.5}
      - {center: [28.101, 35.241], radius: 1.5}
      - {center: [26.66, 35.339], radius: 1.5}
      - {center: [25.219, 35.437], radius: 1.5}
      - {center: [23.778, 35.535], radius: 1.5}
      - {center: [22.336, 35.633], radius: 1.5}
      - {center: [20.895, 35.732], radius: 1.5}
      - {center: [19.454, 35.83], radius: 1.5}
      - {center: [18.013, 35.928], radius: 1.5}
      - {center: [16.572, 36.026], radius: 1.5}
      - {center: [28.862, 25.166], radius: 1.5}
      - {center: [28.96, 26.591], radius: 1.5}
      - {center: [29.057, 28.016], radius: 1.5}
      - {center: [29.154, 29.441], radius: 1.5}
      - {center: [29.251, 30.867], radius: 1.5}
      - {center: [29.348, 32.292], radius: 1.5}
      - {center: [29.445, 33.717], radius: 1.5}
      - {center: [29.542, 35.143], radius: 1.5}
    oracle: {waypoints: [[8.566, 32.774], [13.5, 40.0], [15.875, 41.0], [31.25, 39.875], [33.25, 38.5], [42.246, 30.48]], planned_length: 41.2218, driven_length: 40.5751, optimal_time: 13.525, step_limit: 82, oracle_steps: 46, min_clearance: 3.126, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2781, average_visibility: 6.5791, dispersion: 1.6988, characteristic_dimension: 10.3375, tortuosity: 1.2211, score: 0.2926}
  - name: cup-hard-037
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [39.407, 34.472], heading: -2.255}
    target: {center: [10.884, 17.99], radius: 2.0}
    obstacles:
      - {center: [21.35, 29.647], radius: 1.5}
      - {center: [22.6, 30.369], radius: 1.5}
      - {center: [23.851, 31.092], radius: 1.5}
      - {center: [25.102, 31.815], radius: 1.5}
      - {center: [26.352, 32.537], radius: 1.5}
      - {center: [27.603, 33.26], radius: 1.5}
      - {center: [28.854, 33.983], radius: 1.5}
      - {center: [30.104, 34.705], radius: 1.5}
      - {center: [31.355, 35.428], radius: 1.5}
      - {center: [26.353, 20.988], radius: 1.5}
      - {center: [27.604, 21.711], radius: 1.5}
      - {center: [28.854, 22.434], radius: 1.5}
      - {center: [30.105, 23.156], radius: 1.5}
      - {center: [31.356, 23.879], radius: 1.5}
      - {center: [32.606, 24.602], radius: 1.5}
      - {center: [33.857, 25.324], radius: 1.5}
      - {center: [35.108, 26.047], radius: 1.5}
      - {center: [36.358, 26.77], radius: 1.5}
      - {center: [20.099, 28.924], radius: 1.5}
      - {center: [20.814, 27.687], radius: 1.5}
      - {center: [21.529, 26.45], radius: 1.5}
      - {center: [22.243, 25.213], radius: 1.5}
      - {center: [22.958, 23.976], radius: 1.5}
      - {center: [23.673, 22.739], radius: 1.5}
      - {center: [24.387, 21.503], radius: 1.5}
      - {center: [25.102, 20.266], radius: 1.5}
    oracle: {waypoints: [[39.407, 34.472], [41.375, 27.125], [41.125, 25.25], [40.25, 23.625], [33.125, 17.875], [24.875, 15.25], [10.884, 17.99]], planned_length: 43.4133, driven_length: 42.8471, optimal_time: 14.2824, step_limit: 86, oracle_steps: 48, min_clearance: 3.098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2111, average_visibility: 6.6554, dispersion: 1.7029, characteristic_dimension: 10.2234, tortuosity: 1.3178, score: 0.3071}
  - name: cup-hard-038
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [40.583, 31.591], heading: -2.873}
    target: {center: [12.397, 20.208], radius: 2.0}
    obstacles:
      - {center: [22.705, 29.66], radius: 1.5}
      - {center: [24.045, 30.201], radius: 1.5}
      - {center: [25.384, 30.742], radius: 1.5}
      - {center: [26.723, 31.282], radius: 1.5}
      - {center: [28.063, 31.823], radius: 1.5}
      - {center: [29.402, 32.364], radius: 1.5}
      - {center: [30.741, 32.905], radius: 1.5}
      - {center: [32.081, 33.446], radius: 1.5}
      - {center: [33.42, 33.987], radius: 1.5}
      - {center: [26.45, 20.387], radius: 1.5}
      - {center: [27.789, 20.928], radius: 1.5}
      - {center: [29.129, 21.469], radius: 1.5}
      - {center: [30.468, 22.01], radius: 1.5}
      - {center: [31.807, 22.551], radius: 1.5}
      - {center: [33.147, 23.092], radius: 1.5}
      - {center: [34.486, 23.633], radius: 1.5}
      - {center: [35.825, 24.174], radius: 1.5}
      - {center: [37.165, 24.715], radius: 1.5}
      - {center: [21.366, 29.119], radius: 1.5}
      - {center: [21.901, 27.794], radius: 1.5}
      - {center: [22.436, 26.47], radius: 1.5}
      - {center: [22.971, 25.145], radius: 1.5}
      - {center: [23.506, 23.82], radius: 1.5}
      - {center: [24.041, 22.496], radius: 1.5}
      - {center: [24.576, 21.171], radius: 1.5}
      - {center: [25.111, 19.846], radius: 1.5}
    oracle: {waypoints: [[40.583, 31.591], [36.25, 38.125], [33.875, 39.0], [31.5, 38.625], [18.5, 33.25], [12.375, 25.125], [12.397, 20.208]], planned_length: 41.9351, driven_length: 41.6363, optimal_time: 13.8788, step_limit: 84, oracle_steps: 49, min_clearance: 3.2224, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1456, average_visibility: 6.5852, dispersion: 1.7515, characteristic_dimension: 10.2082, tortuosity: 1.3795, score: 0.3198}
  - name: cup-hard-039
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [40.927, 34.171], heading: -2.617}
    target: {center: [12.593, 23.423], radius: 2.0}
    obstacles:
      - {center: [24.111, 31.791], radius: 1.5}
      - {center: [25.461, 32.303], radius: 1.5}
      - {center: [26.812, 32.816], radius: 1.5}
      - {center: [28.162, 33.328], radius: 1.5}
      - {center: [29.513, 33.84], radius: 1.5}
      - {center: [30.863, 34.353], radius: 1.5}
      - {center: [32.214, 34.865], radius: 1.5}
      - {center: [33.564, 35.377], radius: 1.5}
      - {center: [34.915, 35.889], radius: 1.5}
      - {center: [27.657, 22.441], radius: 1.5}
      - {center: [29.008, 22.953], radius: 1.5}
      - {center: [30.358, 23.466], radius: 1.5}
      - {center: [31.709, 23.978], radius: 1.5}
      - {center: [33.06, 24.49], radius: 1.5}
      - {center: [34.41, 25.003], radius: 1.5}
      - {center: [35.761, 25.515], radius: 1.5}
      - {center: [37.111, 26.027], radius: 1.5}
      - {center: [38.462, 26.54], radius: 1.5}
      - {center: [22.76, 31.279], radius: 1.5}
      - {center: [23.267, 29.943], radius: 1.5}
      - {center: [23.773, 28.607], radius: 1.5}
      - {center: [24.28, 27.272], radius: 1.5}
      - {center: [24.787, 25.936], radius: 1.5}
      - {center: [25.293, 24.6], radius: 1.5}
      - {center: [25.8, 23.265], radius: 1.5}
      - {center: [26.307, 21.929], radius: 1.5}
    oracle: {waypoints: [[40.927, 34.171], [38.75, 39.125], [37.125, 40.375], [34.5, 40.875], [20.25, 35.625], [12.625, 26.125], [12.593, 23.423]], planned_length: 40.2037, driven_length: 39.4515, optimal_time: 13.1505, step_limit: 79, oracle_steps: 49, min_clearance: 3.0857, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1785, average_visibility: 6.555, dispersion: 1.716, characteristic_dimension: 10.1985, tortuosity: 1.3267, score: 0.3129}
  - name: cup-hard-040
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [23.234, 9.068], heading: 1.559}
    target: {center: [19.441, 40.11], radius: 2.0}
    obstacles:
      - {center: [26.439, 28.296], radius: 1.5}
      - {center: [26.615, 26.862], radius: 1.5}
      - {center: [26.79, 25.428], radius: 1.5}
      - {center: [26.965, 23.994], radius: 1.5}
      - {center: [27.14, 22.56], radius: 1.5}
      - {center: [27.315, 21.127], radius: 1.5}
      - {center: [27.491, 19.693], radius: 1.5}
      - {center: [27.666, 18.259], radius: 1.5}
      - {center: [27.841, 16.825], radius: 1.5}
      - {center: [16.513, 27.083], radius: 1.5}
      - {center: [16.688, 25.649], radius: 1.5}
      - {center: [16.864, 24.215], radius: 1.5}
      - {center: [17.039, 22.781], radius: 1.5}
      - {center: [17.214, 21.348], radius: 1.5}
      - {center: [17.389, 19.914], radius: 1.5}
      - {center: [17.564, 18.48], radius: 1.5}
      - {center: [17.74, 17.046], radius: 1.5}
      - {center: [17.915, 15.612], radius: 1.5}
      - {center: [26.264, 29.729], radius: 1.5}
      - {center: [24.846, 29.556], radius: 1.5}
      - {center: [23.428, 29.383], radius: 1.5}
      - {center: [22.01, 29.209], radius: 1.5}
      - {center: [20.592, 29.036], radius: 1.5}
      - {center: [19.174, 28.863], radius: 1.5}
      - {center: [17.756, 28.69], radius: 1.5}
      - {center: [16.338, 28.516], radius: 1.5}
    oracle: {waypoints: [[23.234, 9.068], [15.25, 11.375], [13.375, 13.5], [11.875, 23.875], [11.375, 29.125], [12.125, 31.25], [19.441, 40.11]], planned_length: 40.6448, driven_length: 40.3282, optimal_time: 13.4427, step_limit: 81, oracle_steps: 46, min_clearance: 3.1661, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2969, average_visibility: 6.5651, dispersion: 1.7683, characteristic_dimension: 10.3087, tortuosity: 1.2997, score: 0.3045}
  - name: cup-hard-041
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [14.73, 12.619], heading: 1.454}
    target: {center: [31.047, 38.506], radius: 2.0}
    obstacles:
      - {center: [27.293, 24.37], radius: 1.5}
      - {center: [26.523, 23.148], radius: 1.5}
      - {center: [25.753, 21.926], radius: 1.5}
      - {center: [24.983, 20.704], radius: 1.5}
      - {center: [24.213, 19.482], radius: 1.5}
      - {center: [23.442, 18.26], radius: 1.5}
      - {center: [22.672, 17.038], radius: 1.5}
      - {center: [21.902, 15.816], radius: 1.5}
      - {center: [21.132, 14.594], radius: 1.5}
      - {center: [18.834, 29.702], radius: 1.5}
      - {center: [18.063, 28.48], radius: 1.5}
      - {center: [17.293, 27.258], radius: 1.5}
      - {center: [16.523, 26.036], radius: 1.5}
      - {center: [15.753, 24.814], radius: 1.5}
      - {center: [14.983, 23.592], radius: 1.5}
      - {center: [14.212, 22.37], radius: 1.5}
      - {center: [13.442, 21.148], radius: 1.5}
      - {center: [12.672, 19.926], radius: 1.5}
      - {center: [28.064, 25.591], radius: 1.5}
      - {center: [26.855, 26.353], radius: 1.5}
      - {center: [25.647, 27.115], radius: 1.5}
      - {center: [24.438, 27.877], radius: 1.5}
      - {center: [23.229, 28.638], radius: 1.5}
      - {center: [22.021, 29.4], radius: 1.5}
      - {center: [20.812, 30.162], radius: 1.5}
      - {center: [19.604, 30.924], radius: 1.5}
    oracle: {waypoints: [[14.73, 12.619], [20.5, 9.625], [23.375, 10.125], [24.5, 10.875], [31.125, 20.375], [33.125, 25.375], [31.047, 38.506]], planned_length: 41.0323, driven_length: 40.4039, optimal_time: 13.468, step_limit: 81, oracle_steps: 48, min_clearance: 3.1367, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2019, average_visibility: 6.5901, dispersion: 1.7952, characteristic_dimension: 10.2154, tortuosity: 1.3409, score: 0.3144}
  - name: cup-hard-042
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [14.782, 13.603], heading: 0.73}
    target: {center: [34.633, 38.049], radius: 2.0}
    obstacles:
      - {center: [30.518, 25.541], radius: 1.5}
      - {center: [29.608, 24.42], radius: 1.5}
      - {center: [28.697, 23.299], radius: 1.5}
      - {center: [27.787, 22.177], radius: 1.5}
      - {center: [26.876, 21.056], radius: 1.5}
      - {center: [25.966, 19.935], radius: 1.5}
      - {center: [25.055, 18.813], radius: 1.5}
      - {center: [24.144, 17.692], radius: 1.5}
      - {center: [23.234, 16.571], radius: 1.5}
      - {center: [22.755, 31.845], radius: 1.5}
      - {center: [21.845, 30.724], radius: 1.5}
      - {center: [20.934, 29.602], radius: 1.5}
      - {center: [20.024, 28.481], radius: 1.5}
      - {center: [19.113, 27.36], radius: 1.5}
      - {center: [18.203, 26.238], radius: 1.5}
      - {center: [17.292, 25.117], radius: 1.5}
      - {center: [16.381, 23.996], radius: 1.5}
      - {center: [15.471, 22.874], radius: 1.5}
      - {center: [31.429, 26.663], radius: 1.5}
      - {center: [30.32, 27.563], radius: 1.5}
      - {center: [29.211, 28.464], radius: 1.5}
      - {center: [28.102, 29.364], radius: 1.5}
      - {center: [26.993, 30.265], radius: 1.5}
      - {center: [25.884, 31.165], radius: 1.5}
      - {center: [24.775, 32.066], radius: 1.5}
      - {center: [23.666, 32.966], radius: 1.5}
    oracle: {waypoints: [[14.782, 13.603], [24.0, 11.625], [26.5, 12.75], [35.875, 24.375], [36.5, 26.875], [34.633, 38.049]], planned_length: 41.0094, driven_length: 40.6406, optimal_time: 13.5469, step_limit: 82, oracle_steps: 46, min_clearance: 3.1556, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1756, average_visibility: 6.5695, dispersion: 1.7831, characteristic_dimension: 10.2315, tortuosity: 1.3023, score: 0.3109}
  - name: cup-hard-043
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [24.818, 40.359], heading: -1.82}
    target: {center: [16.377, 11.151], radius: 2.0}
    obstacles:
      - {center: [16.557, 25.557], radius: 1.5}
      - {center: [16.958, 26.944], radius: 1.5}
      - {center: [17.359, 28.332], radius: 1.5}
      - {center: [17.76, 29.72], radius: 1.5}
      - {center: [18.161, 31.107], radius: 1.5}
      - {center: [18.562, 32.495], radius: 1.5}
      - {center: [18.963, 33.883], radius: 1.5}
      - {center: [19.364, 35.27], radius: 1.5}
      - {center: [19.765, 36.658], radius: 1.5}
      - {center: [26.164, 22.781], radius: 1.5}
      - {center: [26.565, 24.168], radius: 1.5}
      - {center: [26.966, 25.556], radius: 1.5}
      - {center: [27.367, 26.944], radius: 1.5}
      - {center: [27.768, 28.331], radius: 1.5}
      - {center: [28.169, 29.719], radius: 1.5}
      - {center: [28.57, 31.107], radius: 1.5}
      - {center: [28.971, 32.494], radius: 1.5}
      - {center: [29.372, 33.882], radius: 1.5}
      - {center: [16.156, 24.169], radius: 1.5}
      - {center: [17.529, 23.773], radius: 1.5}
      - {center: [18.901, 23.376], radius: 1.5}
      - {center: [20.274, 22.979], radius: 1.5}
      - {center: [21.646, 22.583], radius: 1.5}
      - {center: [23.018, 22.186], radius: 1.5}
      - {center: [24.391, 21.79], radius: 1.5}
      - {center: [25.763, 21.393], radius: 1.5}
    oracle: {waypoints: [[24.818, 40.359], [19.125, 41.625], [16.5, 40.5], [15.0, 38.25], [11.125, 24.625], [11.375, 22.625], [16.377, 11.151]], planned_length: 40.0899, driven_length: 39.8686, optimal_time: 13.2895, step_limit: 80, oracle_steps: 47, min_clearance: 3.0454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2108, average_visibility: 6.5682, dispersion: 1.7407, characteristic_dimension: 10.2609, tortuosity: 1.3186, score: 0.31}
  - name: cup-hard-044
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [35.171, 12.156], heading: 2.054}
    target: {center: [14.48, 37.244], radius: 2.0}
    obstacles:
      - {center: [27.3, 27.74], radius: 1.5}
      - {center: [28.219, 26.626], radius: 1.5}
      - {center: [29.138, 25.512], radius: 1.5}
      - {center: [30.057, 24.397], radius: 1.5}
      - {center: [30.976, 23.283], radius: 1.5}
      - {center: [31.895, 22.169], radius: 1.5}
      - {center: [32.814, 21.054], radius: 1.5}
      - {center: [33.733, 19.94], radius: 1.5}
      - {center: [34.652, 18.826], radius: 1.5}
      - {center: [19.585, 21.378], radius: 1.5}
      - {center: [20.504, 20.264], radius: 1.5}
      - {center: [21.423, 19.149], radius: 1.5}
      - {center: [22.342, 18.035], radius: 1.5}
      - {center: [23.261, 16.921], radius: 1.5}
      - {center: [24.18, 15.806], radius: 1.5}
      - {center: [25.099, 14.692], radius: 1.5}
      - {center: [26.018, 13.577], radius: 1.5}
      - {center: [26.937, 12.463], radius: 1.5}
      - {center: [26.381, 28.855], radius: 1.5}
      - {center: [25.278, 27.946], radius: 1.5}
      - {center: [24.176, 27.037], radius: 1.5}
      - {center: [23.074, 26.128], radius: 1.5}
      - {center: [21.972, 25.219], radius: 1.5}
      - {center: [20.87, 24.31], radius: 1.5}
      - {center: [19.768, 23.401], radius: 1.5}
      - {center: [18.666, 22.492], radius: 1.5}
    oracle: {waypoints: [[35.171, 12.156], [39.5, 17.5], [39.625, 19.375], [38.75, 21.75], [29.375, 32.875], [17.625, 37.125], [14.48, 37.244]], planned_length: 41.4783, driven_length: 40.6308, optimal_time: 13.5436, step_limit: 82, oracle_steps: 47, min_clearance: 3.0784, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.103, average_visibility: 6.5809, dispersion: 1.6527, characteristic_dimension: 10.1191, tortuosity: 1.2755, score: 0.3088}
  - name: cup-hard-045
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [37.713, 15.629], heading: 2.173}
    target: {center: [12.603, 36.453], radius: 2.0}
    obstacles:
      - {center: [26.588, 29.635], radius: 1.5}
      - {center: [27.7, 28.713], radius: 1.5}
      - {center: [28.812, 27.791], radius: 1.5}
      - {center: [29.924, 26.869], radius: 1.5}
      - {center: [31.036, 25.947], radius: 1.5}
      - {center: [32.148, 25.024], radius: 1.5}
      - {center: [33.259, 24.102], radius: 1.5}
      - {center: [34.371, 23.18], radius: 1.5}
      - {center: [35.483, 22.258], radius: 1.5}
      - {center: [20.205, 21.937], radius: 1.5}
      - {center: [21.317, 21.015], radius: 1.5}
      - {center: [22.429, 20.093], radius: 1.5}
      - {center: [23.54, 19.171], radius: 1.5}
      - {center: [24.652, 18.249], radius: 1.5}
      - {center: [25.764, 17.327], radius: 1.5}
      - {center: [26.876, 16.405], radius: 1.5}
      - {center: [27.988, 15.483], radius: 1.5}
      - {center: [29.1, 14.561], radius: 1.5}
      - {center: [25.476, 30.557], radius: 1.5}
      - {center: [24.565, 29.457], radius: 1.5}
      - {center: [23.653, 28.358], radius: 1.5}
      - {center: [22.741, 27.258], radius: 1.5}
      - {center: [21.829, 26.158], radius: 1.5}
      - {center: [20.917, 25.059], radius: 1.5}
      - {center: [20.005, 23.959], radius: 1.5}
      - {center: [19.093, 22.859], radius: 1.5}
    oracle: {waypoints: [[37.713, 15.629], [40.5, 22.125], [39.75, 24.875], [25.625, 36.375], [12.603, 36.453]], planned_length: 41.1557, driven_length: 40.7737, optimal_time: 13.5912, step_limit: 82, oracle_steps: 47, min_clearance: 2.9338, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1073, average_visibility: 6.5584, dispersion: 1.6747, characteristic_dimension: 10.1234, tortuosity: 1.2616, score: 0.308}
  - name: cup-hard-046
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
    start: {position: [28.555, 38.054], heading: -1.892}
    target: {center: [25.255, 7.521], radius: 2.0}
    obstacles:
      - {center: [22.934, 20.254], radius: 1.5}
      - {center: [23.089, 21.69], radius: 1.5}
      - {center: [23.245, 23.126], radius: 1.5}
      - {center: [23.4, 24.563], radius: 1.5}
      - {center: [23.555, 25.999], radius: 1.5}
      - {center: [23.71, 27.435], radius: 1.5}
      - {center: [23.866, 28.871], radius: 1.5}
      - {center: [24.021, 30.307], radius: 1.5}
      - {center: [24.176, 31.743], radius: 1.5}
      - {center: [32.876, 19.18], radius: 1.5}
      - {center: [33.032, 20.616], radius: 1.5}
      - {center: [33.187, 22.052], radius: 1.5}
      - {center: [33.342, 23.488], radius: 1.5}
      - {center: [33.497, 24.924], radius: 1.5}
      - {center: [33.652, 26.36], radius: 1.5}
      - {center: [33.808, 27.796], radius: 1.5}
      - {center: [33.963, 29.232], radius: 1.5}
      - {center: [34.118, 30.668], radius: 1.5}
      - {center: [22.779, 18.818], radius: 1.5}
      - {center: [24.199, 18.665], radius: 1.5}
      - {center: [25.62, 18.511], radius: 1.5}
      - {center: [27.04, 18.358], radius: 1.5}
      - {center: [28.46, 18.204], radius: 1.5}
      - {center: [29.881, 18.051], radius: 1.5}
      - {center: [31.301, 17.897], radius: 1.5}
      - {center: [32.721, 17.744], radius: 1.5}
    oracle: {waypoints: [[28.555, 38.054], [21.5, 36.0], [20.0, 34.5], [19.125, 32.125], [17.875, 17.75], [19.0, 15.5], [25.255, 7.521]], planned_length: 39.0836, driven_length: 38.9724, optimal_time: 12.9908, step_limit: 78, oracle_steps: 44, min_clearance: 3.144, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2933, average_visibility: 6.554, dispersion: 1.8101, characteristic_dimension: 10.3079, tortuosity: 1.2726, score: 0.3028}
  - name: cup-hard-047
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [31.218, 38.942], heading: -1.815}
    target: {center: [15.405, 10.333], radius: 2.0}
    obstacles:
      - {center: [18.451, 25.251], radius: 1.5}
      - {center: [19.15, 26.515], radius: 1.5}
      - {center: [19.849, 27.779], radius: 1.5}
      - {center: [20.547, 29.043], radius: 1.5}
      - {center: [21.246, 30.307], radius: 1.5}
      - {center: [21.945, 31.572], radius: 1.5}
      - {center: [22.644, 32.836], radius: 1.5}
      - {center: [23.342, 34.1], radius: 1.5}
      - {center: [24.041, 35.364], radius: 1.5}
      - {center: [27.203, 20.413], radius: 1.5}
      - {center: [27.902, 21.677], radius: 1.5}
      - {center: [28.601, 22.941], radius: 1.5}
      - {center: [29.299, 24.206], radius: 1.5}
      - {center: [29.998, 25.47], radius: 1.5}
      - {center: [30.697, 26.734], radius: 1.5}
      - {center: [31.396, 27.998], radius: 1.5}
      - {center: [32.094, 29.262], radius: 1.5}
      - {center: [32.793, 30.527], radius: 1.5}
      - {center: [17.752, 23.987], radius: 1.5}
      - {center: [19.003, 23.295], radius: 1.5}
      - {center: [20.253, 22.604], radius: 1.5}
      - {center: [21.503, 21.913], radius: 1.5}
      - {center: [22.753, 21.222], radius: 1.5}
      - {center: [24.004, 20.531], radius: 1.5}
      - {center: [25.254, 19.84], radius: 1.5}
      - {center: [26.504, 19.149], radius: 1.5}
    oracle: {waypoints: [[31.218, 38.942], [24.125, 40.375], [22.5, 40.125], [20.875, 39.25], [15.375, 32.125], [12.75, 23.875], [15.405, 10.333]], planned_length: 42.1843, driven_length: 41.4752, optimal_time: 13.8251, step_limit: 83, oracle_steps: 48, min_clearance: 3.1054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2329, average_visibility: 6.6452, dispersion: 1.7059, characteristic_dimension: 10.2445, tortuosity: 1.2905, score: 0.3031}
  - name: cup-hard-048
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
    start: {position: [21.921, 39.743], heading: -1.649}
    target: {center: [15.894, 7.813], radius: 2.0}
    obstacles:
      - {center: [14.64, 21.017], radius: 1.5}
      - {center: [14.908, 22.436], radius: 1.5}
      - {center: [15.176, 23.855], radius: 1.5}
      - {center: [15.444, 25.275], radius: 1.5}
      - {center: [15.712, 26.694], radius: 1.5}
      - {center: [15.98, 28.114], radius: 1.5}
      - {center: [16.248, 29.533], radius: 1.5}
      - {center: [16.516, 30.952], radius: 1.5}
      - {center: [16.784, 32.372], radius: 1.5}
      - {center: [24.467, 19.162], radius: 1.5}
      - {center: [24.734, 20.581], radius: 1.5}
      - {center: [25.002, 22.0], radius: 1.5}
      - {center: [25.27, 23.42], radius: 1.5}
      - {center: [25.538, 24.839], radius: 1.5}
      - {center: [25.806, 26.259], radius: 1.5}
      - {center: [26.074, 27.678], radius: 1.5}
      - {center: [26.342, 29.097], radius: 1.5}
      - {center: [26.61, 30.517], radius: 1.5}
      - {center: [14.372, 19.597], radius: 1.5}
      - {center: [15.776, 19.332], radius: 1.5}
      - {center: [17.18, 19.067], radius: 1.5}
      - {center: [18.584, 18.802], radius: 1.5}
      - {center: [19.987, 18.537], radius: 1.5}
      - {center: [21.391, 18.272], radius: 1.5}
      - {center: [22.795, 18.007], radius: 1.5}
      - {center: [24.199, 17.742], radius: 1.5}
    oracle: {waypoints: [[21.921, 39.743], [13.625, 36.25], [12.375, 34.75], [10.625, 26.625], [9.375, 19.375], [10.25, 16.75], [15.894, 7.813]], planned_length: 39.9592, driven_length: 38.8438, optimal_time: 12.9479, step_limit: 78, oracle_steps: 44, min_clearance: 3.2717, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3011, average_visibility: 6.5697, dispersion: 1.7267, characteristic_dimension: 10.3023, tortuosity: 1.2297, score: 0.2946}
  - name: cup-hard-049
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [27.552, 40.457], heading: -1.562}
    target: {center: [29.599, 7.293], radius: 2.0}
    obstacles:
      - {center: [22.726, 20.614], radius: 1.5}
      - {center: [22.637, 22.056], radius: 1.5}
      - {center: [22.548, 23.498], radius: 1.5}
      - {center: [22.459, 24.939], radius: 1.5}
      - {center: [22.37, 26.381], radius: 1.5}
      - {center: [22.281, 27.823], radius: 1.5}
      - {center: [22.192, 29.265], radius: 1.5}
      - {center: [22.103, 30.706], radius: 1.5}
      - {center: [22.014, 32.148], radius: 1.5}
      - {center: [32.707, 21.23], radius: 1.5}
      - {center: [32.618, 22.672], radius: 1.5}
      - {center: [32.529, 24.114], radius: 1.5}
      - {center: [32.44, 25.555], radius: 1.5}
      - {center: [32.351, 26.997], radius: 1.5}
      - {center: [32.262, 28.439], radius: 1.5}
      - {center: [32.173, 29.881], radius: 1.5}
      - {center: [32.084, 31.322], radius: 1.5}
      - {center: [31.995, 32.764], radius: 1.5}
      - {center: [22.815, 19.173], radius: 1.5}
      - {center: [24.241, 19.261], radius: 1.5}
      - {center: [25.667, 19.349], radius: 1.5}
      - {center: [27.092, 19.437], radius: 1.5}
      - {center: [28.518, 19.525], radius: 1.5}
      - {center: [29.944, 19.613], radius: 1.5}
      - {center: [31.37, 19.701], radius: 1.5}
      - {center: [32.796, 19.789], radius: 1.5}
    oracle: {waypoints: [[27.552, 40.457], [35.25, 36.625], [36.625, 34.75], [37.5, 25.375], [37.75, 18.875], [36.875, 16.875], [29.599, 7.293]], planned_length: 41.0592, driven_length: 40.7744, optimal_time: 13.5915, step_limit: 82, oracle_steps: 46, min_clearance: 3.1961, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2946, average_visibility: 6.5855, dispersion: 1.7108, characteristic_dimension: 10.3114, tortuosity: 1.2357, score: 0.2946}
