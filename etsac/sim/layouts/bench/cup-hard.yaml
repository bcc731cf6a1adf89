layouts:
  - name: cup-hard-000
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
    start: {position: [10.036, 19.728], heading: 0.644}
    target: {center: [38.119, 33.411], radius: 2.0}
    obstacles:
      - {center: [28.881, 22.368], radius: 1.5}
      - {center: [27.682, 21.784], radius: 1.5}
      - {center: [26.483, 21.2], radius: 1.5}
      - {center: [25.285, 20.616], radius: 1.5}
      - {center: [24.086, 20.032], radius: 1.5}
      - {center: [22.887, 19.448], radius: 1.5}
      - {center: [22.748, 34.953], radius: 1.5}
      - {center: [21.55, 34.369], radius: 1.5}
      - {center: [20.351, 33.785], radius: 1.5}
      - {center: [19.152, 33.201], radius: 1.5}
      - {center: [17.954, 32.617], radius: 1.5}
      - {center: [16.755, 32.033], radius: 1.5}
      - {center: [30.079, 22.952], radius: 1.5}
      - {center: [29.466, 24.21], radius: 1.5}
      - {center: [28.853, 25.469], radius: 1.5}
      - {center: [28.24, 26.727], radius: 1.5}
      - {center: [27.626, 27.986], radius: 1.5}
      - {center: [27.013, 29.244], radius: 1.5}
      - {center: [26.4, 30.503], radius: 1.5}
      - {center: [25.787, 31.762], radius: 1.5}
      - {center: [25.173, 33.02], radius: 1.5}
      - {center: [24.56, 34.279], radius: 1.5}
      - {center: [23.947, 35.537], radius: 1.5}
    oracle: {waypoints: [[10.036, 19.728], [22.375, 15.375], [23.875, 15.375], [32.875, 19.875], [38.125, 28.125], [38.119, 33.411]], planned_length: 39.7114, driven_length: 38.922, optimal_time: 12.974, step_limit: 78, oracle_steps: 42, min_clearance: 2.1199, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5626, dispersion: 1.375, characteristic_dimension: 9.5134, tortuosity: 1.2712, score: 0.3346}
  - name: cup-hard-001
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [38.115, 18.056], heading: -2.84}
    target: {center: [7.123, 23.917], radius: 2.0}
    obstacles:
      - {center: [20.453, 28.574], radius: 1.5}
      - {center: [21.763, 28.327], radius: 1.5}
      - {center: [23.074, 28.079], radius: 1.5}
      - {center: [24.384, 27.831], radius: 1.5}
      - {center: [25.694, 27.583], radius: 1.5}
      - {center: [27.004, 27.335], radius: 1.5}
      - {center: [17.852, 14.818], radius: 1.5}
      - {center: [19.162, 14.57], radius: 1.5}
      - {center: [20.472, 14.323], radius: 1.5}
      - {center: [21.782, 14.075], radius: 1.5}
      - {center: [23.092, 13.827], radius: 1.5}
      - {center: [24.402, 13.579], radius: 1.5}
      - {center: [19.143, 28.822], radius: 1.5}
      - {center: [18.883, 27.446], radius: 1.5}
      - {center: [18.623, 26.071], radius: 1.5}
      - {center: [18.363, 24.695], radius: 1.5}
      - {center: [18.103, 23.32], radius: 1.5}
      - {center: [17.842, 21.944], radius: 1.5}
      - {center: [17.582, 20.568], radius: 1.5}
      - {center: [17.322, 19.193], radius: 1.5}
      - {center: [17.062, 17.817], radius: 1.5}
      - {center: [16.802, 16.442], radius: 1.5}
      - {center: [16.542, 15.066], radius: 1.5}
    oracle: {waypoints: [[38.115, 18.056], [30.125, 29.875], [29.125, 30.875], [26.625, 31.625], [19.375, 32.875], [18.125, 32.875], [16.375, 31.875], [7.123, 23.917]], planned_length: 41.1168, driven_length: 40.4582, optimal_time: 13.4861, step_limit: 81, oracle_steps: 44, min_clearance: 2.1975, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.5393, dispersion: 1.4699, characteristic_dimension: 9.5031, tortuosity: 1.3036, score: 0.3419}
  - name: cup-hard-002
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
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
    oracle: {waypoints: [[37.846, 17.75], [39.625, 25.125], [39.375, 26.875], [38.125, 28.625], [26.125, 36.375], [23.875, 36.625], [11.04, 35.317]], planned_length: 40.9552, driven_length: 40.8146, optimal_time: 13.6049, step_limit: 82, oracle_steps: 44, min_clearance: 2.2623, buffer: 1.0}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.3929, dispersion: 1.7333, characteristic_dimension: 9.541, tortuosity: 1.2779, score: 0.3486}
  - name: cup-hard-003
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
    start: {position: [14.448, 11.881], heading: 1.192}
    target: {center: [32.355, 38.52], radius: 2.0}
    obstacles:
      - {center: [28.986, 22.826], radius: 1.5}
      - {center: [28.242, 21.72], radius: 1.5}
      - {center: [27.498, 20.613], radius: 1.5}
      - {center: [26.754, 19.506], radius: 1.5}
      - {center: [26.011, 18.4], radius: 1.5}
      - {center: [25.267, 17.293], radius: 1.5}
      - {center: [17.367, 30.637], radius: 1.5}
      - {center: [16.623, 29.53], radius: 1.5}
      - {center: [15.88, 28.423], radius: 1.5}
      - {center: [15.136, 27.317], radius: 1.5}
      - {center: [14.392, 26.21], radius: 1.5}
      - {center: [13.648, 25.104], radius: 1.5}
      - {center: [29.73, 23.933], radius: 1.5}
      - {center: [28.568, 24.714], radius: 1.5}
      - {center: [27.406, 25.495], radius: 1.5}
      - {center: [26.244, 26.276], radius: 1.5}
      - {center: [25.082, 27.057], radius: 1.5}
      - {center: [23.92, 27.838], radius: 1.5}
      - {center: [22.759, 28.619], radius: 1.5}
      - {center: [21.597, 29.4], radius: 1.5}
      - {center: [20.435, 30.181], radius: 1.5}
      - {center: [19.273, 30.962], radius: 1.5}
      - {center: [18.111, 31.743], radius: 1.5}
    oracle: {waypoints: [[14.448, 11.881], [26.625, 13.375], [28.125, 14.375], [33.625, 22.375], [33.875, 24.625], [32.355, 38.52]], planned_length: 40.0211, driven_length: 39.0317, optimal_time: 13.0106, step_limit: 79, oracle_steps: 42, min_clearance: 2.1865, buffer: 1.0}
    metrics: {closest_obstacle: 2.5087, average_visibility: 6.5505, dispersion: 1.4321, characteristic_dimension: 9.5511, tortuosity: 1.2468, score: 0.3324}
  - name: cup-hard-004
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [35.503, 36.94], heading: -1.829}
    target: {center: [13.282, 12.481], radius: 2.0}
    obstacles:
      - {center: [15.865, 30.69], radius: 1.5}
      - {center: [16.538, 31.43], radius: 1.5}
      - {center: [29.928, 17.914], radius: 1.5}
      - {center: [30.601, 18.654], radius: 1.5}
      - {center: [15.193, 29.95], radius: 1.5}
      - {center: [16.275, 28.967], radius: 1.5}
      - {center: [17.356, 27.984], radius: 1.5}
      - {center: [18.438, 27.001], radius: 1.5}
      - {center: [19.52, 26.019], radius: 1.5}
      - {center: [20.602, 25.036], radius: 1.5}
      - {center: [21.683, 24.053], radius: 1.5}
      - {center: [22.765, 23.07], radius: 1.5}
      - {center: [23.847, 22.088], radius: 1.5}
      - {center: [24.929, 21.105], radius: 1.5}
      - {center: [26.01, 20.122], radius: 1.5}
      - {center: [27.092, 19.139], radius: 1.5}
      - {center: [28.174, 18.156], radius: 1.5}
      - {center: [29.256, 17.174], radius: 1.5}
    oracle: {waypoints: [[35.503, 36.94], [34.625, 17.375], [33.375, 15.625], [30.125, 12.375], [13.282, 12.481]], planned_length: 43.1748, driven_length: 41.8768, optimal_time: 13.9589, step_limit: 84, oracle_steps: 43, min_clearance: 2.49, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.7797, dispersion: 1.046, characteristic_dimension: 9.5108, tortuosity: 1.3065, score: 0.3243}
  - name: cup-hard-005
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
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
    oracle: {waypoints: [[38.657, 18.676], [37.625, 26.625], [36.625, 27.875], [33.125, 31.125], [22.125, 34.375], [20.125, 34.125], [9.634, 31.149]], planned_length: 38.7833, driven_length: 38.2447, optimal_time: 12.7482, step_limit: 77, oracle_steps: 42, min_clearance: 2.2873, buffer: 1.0}
    metrics: {closest_obstacle: 2.5087, average_visibility: 6.463, dispersion: 1.7962, characteristic_dimension: 9.5157, tortuosity: 1.2277, score: 0.3422}
  - name: cup-hard-006
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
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
    oracle: {waypoints: [[25.782, 9.586], [30.875, 9.125], [32.625, 9.875], [34.125, 11.625], [36.375, 26.125], [36.125, 27.875], [30.62, 39.728]], planned_length: 38.8329, driven_length: 38.8766, optimal_time: 12.9589, step_limit: 78, oracle_steps: 43, min_clearance: 2.1987, buffer: 1.0}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.3549, dispersion: 1.7452, characteristic_dimension: 9.5317, tortuosity: 1.2721, score: 0.3492}
  - name: cup-hard-007
    dim: 2
    family: cup
    tier: hard
    step_limit: 86
    start: {position: [15.832, 38.724], heading: -0.816}
    target: {center: [32.765, 12.435], radius: 2.0}
    obstacles:
      - {center: [17.892, 19.085], radius: 1.5}
      - {center: [17.351, 19.926], radius: 1.5}
      - {center: [33.866, 29.374], radius: 1.5}
      - {center: [33.324, 30.214], radius: 1.5}
      - {center: [18.434, 18.245], radius: 1.5}
      - {center: [19.662, 19.036], radius: 1.5}
      - {center: [20.891, 19.827], radius: 1.5}
      - {center: [22.12, 20.619], radius: 1.5}
      - {center: [23.349, 21.41], radius: 1.5}
      - {center: [24.577, 22.202], radius: 1.5}
      - {center: [25.806, 22.993], radius: 1.5}
      - {center: [27.035, 23.785], radius: 1.5}
      - {center: [28.263, 24.576], radius: 1.5}
      - {center: [29.492, 25.367], radius: 1.5}
      - {center: [30.721, 26.159], radius: 1.5}
      - {center: [31.95, 26.95], radius: 1.5}
      - {center: [33.178, 27.742], radius: 1.5}
      - {center: [34.407, 28.533], radius: 1.5}
    oracle: {waypoints: [[15.832, 38.724], [13.125, 19.625], [13.875, 17.625], [15.375, 15.625], [18.875, 12.375], [32.765, 12.435]], planned_length: 42.5923, driven_length: 42.5495, optimal_time: 14.1832, step_limit: 86, oracle_steps: 45, min_clearance: 2.6895, buffer: 1.0}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.786, dispersion: 1.093, characteristic_dimension: 9.5078, tortuosity: 1.3621, score: 0.3319}
  - name: cup-hard-008
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [37.157, 34.023], heading: -2.844}
    target: {center: [12.604, 16.054], radius: 2.0}
    obstacles:
      - {center: [17.074, 32.09], radius: 1.5}
      - {center: [17.881, 32.68], radius: 1.5}
      - {center: [28.295, 16.757], radius: 1.5}
      - {center: [29.102, 17.348], radius: 1.5}
      - {center: [16.267, 31.499], radius: 1.5}
      - {center: [17.13, 30.32], radius: 1.5}
      - {center: [17.994, 29.14], radius: 1.5}
      - {center: [18.857, 27.961], radius: 1.5}
      - {center: [19.72, 26.781], radius: 1.5}
      - {center: [20.583, 25.602], radius: 1.5}
      - {center: [21.446, 24.423], radius: 1.5}
      - {center: [22.309, 23.243], radius: 1.5}
      - {center: [23.173, 22.064], radius: 1.5}
      - {center: [24.036, 20.884], radius: 1.5}
      - {center: [24.899, 19.705], radius: 1.5}
      - {center: [25.762, 18.525], radius: 1.5}
      - {center: [26.625, 17.346], radius: 1.5}
      - {center: [27.488, 16.167], radius: 1.5}
    oracle: {waypoints: [[37.157, 34.023], [32.875, 15.625], [31.625, 14.125], [29.125, 12.375], [27.625, 12.125], [26.375, 12.125], [12.604, 16.054]], planned_length: 40.9851, driven_length: 40.4653, optimal_time: 13.4884, step_limit: 81, oracle_steps: 43, min_clearance: 2.5997, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.7304, dispersion: 1.1758, characteristic_dimension: 9.5122, tortuosity: 1.347, score: 0.3338}
  - name: cup-hard-009
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [10.58, 31.125], heading: 0.383}
    target: {center: [42.207, 29.622], radius: 2.0}
    obstacles:
      - {center: [28.458, 22.405], radius: 1.5}
      - {center: [27.126, 22.468], radius: 1.5}
      - {center: [25.795, 22.531], radius: 1.5}
      - {center: [24.463, 22.595], radius: 1.5}
      - {center: [23.131, 22.658], radius: 1.5}
      - {center: [21.799, 22.721], radius: 1.5}
      - {center: [29.123, 36.389], radius: 1.5}
      - {center: [27.791, 36.452], radius: 1.5}
      - {center: [26.459, 36.516], radius: 1.5}
      - {center: [25.127, 36.579], radius: 1.5}
      - {center: [23.796, 36.642], radius: 1.5}
      - {center: [22.464, 36.705], radius: 1.5}
      - {center: [29.79, 22.341], radius: 1.5}
      - {center: [29.856, 23.74], radius: 1.5}
      - {center: [29.923, 25.138], radius: 1.5}
      - {center: [29.989, 26.537], radius: 1.5}
      - {center: [30.056, 27.935], radius: 1.5}
      - {center: [30.122, 29.334], radius: 1.5}
      - {center: [30.189, 30.732], radius: 1.5}
      - {center: [30.255, 32.13], radius: 1.5}
      - {center: [30.322, 33.529], radius: 1.5}
      - {center: [30.388, 34.927], radius: 1.5}
      - {center: [30.455, 36.326], radius: 1.5}
    oracle: {waypoints: [[10.58, 31.125], [20.125, 40.125], [22.125, 40.875], [31.625, 40.375], [33.125, 39.375], [42.207, 29.622]], planned_length: 39.8977, driven_length: 39.6089, optimal_time: 13.203, step_limit: 80, oracle_steps: 41, min_clearance: 2.2131, buffer: 1.0}
    metrics: {closest_obstacle: 2.5194, average_visibility: 6.5523, dispersion: 1.4286, characteristic_dimension: 9.5261, tortuosity: 1.2601, score: 0.3341}
  - name: cup-hard-010
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [41.09, 33.457], heading: 2.905}
    target: {center: [10.194, 32.351], radius: 2.0}
    obstacles:
      - {center: [23.977, 42.007], radius: 1.5}
      - {center: [24.976, 42.043], radius: 1.5}
      - {center: [24.656, 23.019], radius: 1.5}
      - {center: [25.656, 23.055], radius: 1.5}
      - {center: [22.977, 41.971], radius: 1.5}
      - {center: [23.03, 40.51], radius: 1.5}
      - {center: [23.082, 39.05], radius: 1.5}
      - {center: [23.134, 37.589], radius: 1.5}
      - {center: [23.187, 36.129], radius: 1.5}
      - {center: [23.239, 34.668], radius: 1.5}
      - {center: [23.291, 33.207], radius: 1.5}
      - {center: [23.343, 31.747], radius: 1.5}
      - {center: [23.396, 30.286], radius: 1.5}
      - {center: [23.448, 28.826], radius: 1.5}
      - {center: [23.5, 27.365], radius: 1.5}
      - {center: [23.553, 25.904], radius: 1.5}
      - {center: [23.605, 24.444], radius: 1.5}
      - {center: [23.657, 22.983], radius: 1.5}
    oracle: {waypoints: [[41.09, 33.457], [27.125, 45.625], [25.375, 46.125], [22.125, 46.125], [20.375, 45.125], [10.194, 32.351]], planned_length: 41.9429, driven_length: 41.79, optimal_time: 13.93, step_limit: 84, oracle_steps: 43, min_clearance: 2.5511, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.5991, dispersion: 1.7751, characteristic_dimension: 6.4571, tortuosity: 1.3567, score: 0.4092}
  - name: cup-hard-011
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [42.27, 27.221], heading: 2.867}
    target: {center: [10.605, 27.517], radius: 2.0}
    obstacles:
      - {center: [25.199, 34.808], radius: 1.5}
      - {center: [26.532, 34.795], radius: 1.5}
      - {center: [27.865, 34.783], radius: 1.5}
      - {center: [29.198, 34.77], radius: 1.5}
      - {center: [30.532, 34.758], radius: 1.5}
      - {center: [31.865, 34.745], radius: 1.5}
      - {center: [25.068, 20.808], radius: 1.5}
      - {center: [26.401, 20.796], radius: 1.5}
      - {center: [27.734, 20.783], radius: 1.5}
      - {center: [29.068, 20.771], radius: 1.5}
      - {center: [30.401, 20.758], radius: 1.5}
      - {center: [31.734, 20.746], radius: 1.5}
      - {center: [23.865, 34.82], radius: 1.5}
      - {center: [23.852, 33.42], radius: 1.5}
      - {center: [23.839, 32.02], radius: 1.5}
      - {center: [23.826, 30.62], radius: 1.5}
      - {center: [23.813, 29.22], radius: 1.5}
      - {center: [23.8, 27.82], radius: 1.5}
      - {center: [23.787, 26.42], radius: 1.5}
      - {center: [23.774, 25.021], radius: 1.5}
      - {center: [23.761, 23.621], radius: 1.5}
      - {center: [23.748, 22.221], radius: 1.5}
      - {center: [23.735, 20.821], radius: 1.5}
    oracle: {waypoints: [[42.27, 27.221], [34.375, 17.625], [32.625, 16.625], [23.125, 16.625], [21.125, 17.625], [10.605, 27.517]], planned_length: 40.6183, driven_length: 39.7787, optimal_time: 13.2596, step_limit: 80, oracle_steps: 43, min_clearance: 2.285, buffer: 1.0}
    metrics: {closest_obstacle: 2.5203, average_visibility: 6.5636, dispersion: 1.4634, characteristic_dimension: 9.5341, tortuosity: 1.2827, score: 0.3372}
  - name: cup-hard-012
    dim: 2
    family: cup
    tier: hard
    step_limit: 91
    start: {position: [40.181, 17.844], heading: 2.749}
    target: {center: [9.738, 32.175], radius: 2.0}
    obstacles:
      - {center: [28.053, 34.181], radius: 1.5}
      - {center: [28.957, 33.755], radius: 1.5}
      - {center: [19.96, 16.99], radius: 1.5}
      - {center: [20.865, 16.564], radius: 1.5}
      - {center: [27.148, 34.607], radius: 1.5}
      - {center: [26.525, 33.284], radius: 1.5}
      - {center: [25.903, 31.962], radius: 1.5}
      - {center: [25.28, 30.64], radius: 1.5}
      - {center: [24.658, 29.317], radius: 1.5}
      - {center: [24.035, 27.995], radius: 1.5}
      - {center: [23.413, 26.673], radius: 1.5}
      - {center: [22.79, 25.35], radius: 1.5}
      - {center: [22.168, 24.028], radius: 1.5}
      - {center: [21.545, 22.706], radius: 1.5}
      - {center: [20.923, 21.383], radius: 1.5}
      - {center: [20.3, 20.061], radius: 1.5}
      - {center: [19.678, 18.739], radius: 1.5}
      - {center: [19.055, 17.416], radius: 1.5}
    oracle: {waypoints: [[40.181, 17.844], [20.875, 12.375], [18.375, 13.125], [16.625, 14.125], [9.625, 21.875], [9.738, 32.175]], planned_length: 45.4352, driven_length: 45.0444, optimal_time: 15.0148, step_limit: 91, oracle_steps: 47, min_clearance: 2.6265, buffer: 1.0}
    metrics: {closest_obstacle: 2.5094, average_visibility: 6.8003, dispersion: 0.918, characteristic_dimension: 9.515, tortuosity: 1.3503, score: 0.3254}
  - name: cup-hard-013
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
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
    oracle: {waypoints: [[19.005, 39.141], [14.125, 35.875], [13.875, 35.625], [13.625, 35.375], [12.875, 34.625], [12.375, 32.125], [17.375, 18.125], [28.375, 8.875], [29.676, 8.799]], planned_length: 40.7309, driven_length: 40.4825, optimal_time: 13.4942, step_limit: 81, oracle_steps: 45, min_clearance: 2.2575, buffer: 1.0}
    metrics: {closest_obstacle: 2.499, average_visibility: 6.4048, dispersion: 1.7195, characteristic_dimension: 9.5008, tortuosity: 1.2664, score: 0.3475}
  - name: cup-hard-014
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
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
    oracle: {waypoints: [[34.856, 38.826], [26.625, 39.375], [24.625, 38.375], [17.125, 28.875], [16.125, 24.375], [17.002, 10.956]], planned_length: 40.6465, driven_length: 40.1631, optimal_time: 13.3877, step_limit: 81, oracle_steps: 43, min_clearance: 2.6837, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.4686, dispersion: 1.7073, characteristic_dimension: 9.5154, tortuosity: 1.2281, score: 0.3399}
  - name: cup-hard-015
    dim: 2
    family: cup
    tier: hard
    step_limit: 88
    start: {position: [38.271, 35.31], heading: -2.729}
    target: {center: [11.44, 17.182], radius: 2.0}
    obstacles:
      - {center: [17.111, 32.674], radius: 1.5}
      - {center: [17.94, 33.233], radius: 1.5}
      - {center: [27.748, 16.93], radius: 1.5}
      - {center: [28.577, 17.49], radius: 1.5}
      - {center: [16.283, 32.114], radius: 1.5}
      - {center: [17.101, 30.903], radius: 1.5}
      - {center: [17.919, 29.692], radius: 1.5}
      - {center: [18.738, 28.481], radius: 1.5}
      - {center: [19.556, 27.27], radius: 1.5}
      - {center: [20.374, 26.059], radius: 1.5}
      - {center: [21.192, 24.847], radius: 1.5}
      - {center: [22.01, 23.636], radius: 1.5}
      - {center: [22.829, 22.425], radius: 1.5}
      - {center: [23.647, 21.214], radius: 1.5}
      - {center: [24.465, 20.003], radius: 1.5}
      - {center: [25.283, 18.792], radius: 1.5}
      - {center: [26.101, 17.581], radius: 1.5}
      - {center: [26.92, 16.37], radius: 1.5}
    oracle: {waypoints: [[38.271, 35.31], [17.125, 37.375], [14.375, 35.875], [11.375, 32.875], [11.44, 17.182]], planned_length: 44.3149, driven_length: 43.6181, optimal_time: 14.5394, step_limit: 88, oracle_steps: 45, min_clearance: 2.6657, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.7704, dispersion: 1.095, characteristic_dimension: 9.5093, tortuosity: 1.3685, score: 0.3328}
  - name: cup-hard-016
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [15.975, 11.69], heading: 1.504}
    target: {center: [31.174, 39.44], radius: 2.0}
    obstacles:
      - {center: [31.358, 24.675], radius: 1.5}
      - {center: [30.718, 23.506], radius: 1.5}
      - {center: [30.077, 22.336], radius: 1.5}
      - {center: [29.437, 21.167], radius: 1.5}
      - {center: [28.796, 19.998], radius: 1.5}
      - {center: [28.155, 18.828], radius: 1.5}
      - {center: [19.079, 31.401], radius: 1.5}
      - {center: [18.439, 30.231], radius: 1.5}
      - {center: [17.798, 29.062], radius: 1.5}
      - {center: [17.158, 27.892], radius: 1.5}
      - {center: [16.517, 26.723], radius: 1.5}
      - {center: [15.877, 25.554], radius: 1.5}
      - {center: [31.999, 25.845], radius: 1.5}
      - {center: [30.771, 26.517], radius: 1.5}
      - {center: [29.543, 27.19], radius: 1.5}
      - {center: [28.315, 27.862], radius: 1.5}
      - {center: [27.087, 28.535], radius: 1.5}
      - {center: [25.859, 29.207], radius: 1.5}
      - {center: [24.631, 29.88], radius: 1.5}
      - {center: [23.403, 30.552], radius: 1.5}
      - {center: [22.176, 31.225], radius: 1.5}
      - {center: [20.948, 31.897], radius: 1.5}
      - {center: [19.72, 32.57], radius: 1.5}
    oracle: {waypoints: [[15.975, 11.69], [11.875, 24.875], [11.875, 26.875], [16.625, 35.375], [23.125, 39.375], [31.174, 39.44]], planned_length: 41.2264, driven_length: 40.5365, optimal_time: 13.5122, step_limit: 82, oracle_steps: 42, min_clearance: 2.184, buffer: 1.0}
    metrics: {closest_obstacle: 2.502, average_visibility: 6.58, dispersion: 1.3735, characteristic_dimension: 9.502, tortuosity: 1.303, score: 0.3382}
  - name: cup-hard-017
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [38.145, 32.52], heading: -2.84}
    target: {center: [11.509, 14.706], radius: 2.0}
    obstacles:
      - {center: [16.616, 30.833], radius: 1.5}
      - {center: [17.447, 31.389], radius: 1.5}
      - {center: [27.178, 15.04], radius: 1.5}
      - {center: [28.009, 15.596], radius: 1.5}
      - {center: [15.785, 30.277], radius: 1.5}
      - {center: [16.597, 29.063], radius: 1.5}
      - {center: [17.409, 27.848], radius: 1.5}
      - {center: [18.222, 26.633], radius: 1.5}
      - {center: [19.034, 25.418], radius: 1.5}
      - {center: [19.847, 24.203], radius: 1.5}
      - {center: [20.659, 22.988], radius: 1.5}
      - {center: [21.472, 21.773], radius: 1.5}
      - {center: [22.284, 20.558], radius: 1.5}
      - {center: [23.097, 19.343], radius: 1.5}
      - {center: [23.909, 18.128], radius: 1.5}
      - {center: [24.722, 16.914], radius: 1.5}
      - {center: [25.534, 15.699], radius: 1.5}
      - {center: [26.347, 14.484], radius: 1.5}
    oracle: {waypoints: [[38.145, 32.52], [31.625, 13.625], [30.375, 12.125], [27.375, 10.375], [25.375, 10.375], [11.509, 14.706]], planned_length: 41.9406, driven_length: 41.7854, optimal_time: 13.9285, step_limit: 84, oracle_steps: 44, min_clearance: 2.6862, buffer: 1.0}
    metrics: {closest_obstacle: 2.5403, average_visibility: 6.7473, dispersion: 1.1243, characteristic_dimension: 9.551, tortuosity: 1.3088, score: 0.3256}
  - name: cup-hard-018
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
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
    oracle: {waypoints: [[38.991, 30.534], [40.125, 24.125], [40.125, 22.625], [39.125, 21.125], [31.125, 14.875], [24.375, 13.375], [10.47, 14.918]], planned_length: 40.8683, driven_length: 40.7485, optimal_time: 13.5828, step_limit: 82, oracle_steps: 43, min_clearance: 2.4127, buffer: 1.0}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.4965, dispersion: 1.7455, characteristic_dimension: 9.5279, tortuosity: 1.2569, score: 0.3435}
  - name: cup-hard-019
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
    start: {position: [9.533, 30.415], heading: 0.072}
    target: {center: [38.814, 21.629], radius: 2.0}
    obstacles:
      - {center: [25.106, 19.283], radius: 1.5}
      - {center: [23.829, 19.666], radius: 1.5}
      - {center: [22.552, 20.049], radius: 1.5}
      - {center: [21.275, 20.433], radius: 1.5}
      - {center: [19.997, 20.816], radius: 1.5}
      - {center: [18.72, 21.199], radius: 1.5}
      - {center: [29.129, 32.692], radius: 1.5}
      - {center: [27.852, 33.075], radius: 1.5}
      - {center: [26.575, 33.459], radius: 1.5}
      - {center: [25.298, 33.842], radius: 1.5}
      - {center: [24.021, 34.225], radius: 1.5}
      - {center: [22.744, 34.608], radius: 1.5}
      - {center: [26.383, 18.9], radius: 1.5}
      - {center: [26.785, 20.241], radius: 1.5}
      - {center: [27.188, 21.582], radius: 1.5}
      - {center: [27.59, 22.922], radius: 1.5}
      - {center: [27.992, 24.263], radius: 1.5}
      - {center: [28.395, 25.604], radius: 1.5}
      - {center: [28.797, 26.945], radius: 1.5}
      - {center: [29.199, 28.286], radius: 1.5}
      - {center: [29.602, 29.627], radius: 1.5}
      - {center: [30.004, 30.968], radius: 1.5}
      - {center: [30.407, 32.309], radius: 1.5}
    oracle: {waypoints: [[9.533, 30.415], [15.375, 18.875], [16.625, 17.625], [25.875, 14.875], [27.625, 14.875], [38.814, 21.629]], planned_length: 39.1718, driven_length: 38.638, optimal_time: 12.8793, step_limit: 78, oracle_steps: 42, min_clearance: 2.1104, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.5204, dispersion: 1.4937, characteristic_dimension: 9.51, tortuosity: 1.2813, score: 0.3401}
  - name: cup-hard-020
    dim: 2
    family: cup
    tier: hard
    step_limit: 75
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
    oracle: {waypoints: [[22.988, 39.436], [30.625, 37.625], [32.375, 35.875], [36.625, 22.125], [36.625, 20.375], [32.448, 9.901]], planned_length: 37.7417, driven_length: 37.4448, optimal_time: 12.4816, step_limit: 75, oracle_steps: 41, min_clearance: 2.2215, buffer: 1.0}
    metrics: {closest_obstacle: 2.5149, average_visibility: 6.3561, dispersion: 1.8158, characteristic_dimension: 9.522, tortuosity: 1.217, score: 0.344}
  - name: cup-hard-021
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [15.704, 12.613], heading: 1.312}
    target: {center: [35.136, 37.549], radius: 2.0}
    obstacles:
      - {center: [36.134, 21.563], radius: 1.5}
      - {center: [35.52, 20.774], radius: 1.5}
      - {center: [21.147, 33.241], radius: 1.5}
      - {center: [20.533, 32.453], radius: 1.5}
      - {center: [36.749, 22.352], radius: 1.5}
      - {center: [35.596, 23.25], radius: 1.5}
      - {center: [34.443, 24.148], radius: 1.5}
      - {center: [33.29, 25.047], radius: 1.5}
      - {center: [32.138, 25.945], radius: 1.5}
      - {center: [30.985, 26.843], radius: 1.5}
      - {center: [29.832, 27.742], radius: 1.5}
      - {center: [28.679, 28.64], radius: 1.5}
      - {center: [27.526, 29.538], radius: 1.5}
      - {center: [26.373, 30.437], radius: 1.5}
      - {center: [25.22, 31.335], radius: 1.5}
      - {center: [24.068, 32.234], radius: 1.5}
      - {center: [22.915, 33.132], radius: 1.5}
      - {center: [21.762, 34.03], radius: 1.5}
    oracle: {waypoints: [[15.704, 12.613], [16.375, 33.125], [17.375, 35.125], [19.375, 37.375], [21.125, 38.125], [35.136, 37.549]], planned_length: 41.6962, driven_length: 41.1361, optimal_time: 13.712, step_limit: 83, oracle_steps: 42, min_clearance: 2.6856, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.7324, dispersion: 1.119, characteristic_dimension: 9.5111, tortuosity: 1.3189, score: 0.3289}
  - name: cup-hard-022
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[10.848, 29.864], [10.375, 22.875], [10.875, 21.375], [13.125, 19.125], [26.375, 14.875], [28.125, 15.125], [40.068, 19.191]], planned_length: 40.067, driven_length: 39.9941, optimal_time: 13.3314, step_limit: 80, oracle_steps: 42, min_clearance: 2.4343, buffer: 1.0}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.4149, dispersion: 1.7901, characteristic_dimension: 9.5131, tortuosity: 1.288, score: 0.3511}
  - name: cup-hard-023
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
    start: {position: [8.509, 32.619], heading: 0.301}
    target: {center: [38.747, 26.857], radius: 2.0}
    obstacles:
      - {center: [26.048, 23.294], radius: 1.5}
      - {center: [24.739, 23.543], radius: 1.5}
      - {center: [23.429, 23.793], radius: 1.5}
      - {center: [22.119, 24.042], radius: 1.5}
      - {center: [20.809, 24.292], radius: 1.5}
      - {center: [19.5, 24.542], radius: 1.5}
      - {center: [28.669, 37.046], radius: 1.5}
      - {center: [27.359, 37.296], radius: 1.5}
      - {center: [26.049, 37.545], radius: 1.5}
      - {center: [24.74, 37.795], radius: 1.5}
      - {center: [23.43, 38.045], radius: 1.5}
      - {center: [22.12, 38.294], radius: 1.5}
      - {center: [27.358, 23.044], radius: 1.5}
      - {center: [27.62, 24.419], radius: 1.5}
      - {center: [27.882, 25.795], radius: 1.5}
      - {center: [28.144, 27.17], radius: 1.5}
      - {center: [28.406, 28.545], radius: 1.5}
      - {center: [28.668, 29.921], radius: 1.5}
      - {center: [28.93, 31.296], radius: 1.5}
      - {center: [29.193, 32.671], radius: 1.5}
      - {center: [29.455, 34.046], radius: 1.5}
      - {center: [29.717, 35.422], radius: 1.5}
      - {center: [29.979, 36.797], radius: 1.5}
    oracle: {waypoints: [[8.509, 32.619], [16.625, 21.625], [18.125, 20.625], [27.875, 18.875], [29.625, 19.625], [38.747, 26.857]], planned_length: 38.9187, driven_length: 38.5336, optimal_time: 12.8445, step_limit: 78, oracle_steps: 42, min_clearance: 2.1363, buffer: 1.0}
    metrics: {closest_obstacle: 2.5127, average_visibility: 6.518, dispersion: 1.5287, characteristic_dimension: 9.5372, tortuosity: 1.2643, score: 0.3381}
  - name: cup-hard-024
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[11.965, 26.219], [10.625, 20.125], [10.875, 18.125], [13.375, 15.375], [26.625, 11.125], [28.375, 11.375], [40.035, 15.447]], planned_length: 40.0049, driven_length: 39.5493, optimal_time: 13.1831, step_limit: 80, oracle_steps: 42, min_clearance: 2.4289, buffer: 1.0}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.4154, dispersion: 1.8025, characteristic_dimension: 9.5155, tortuosity: 1.3306, score: 0.3564}
  - name: cup-hard-025
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [20.786, 7.144], heading: 1.395}
    target: {center: [26.78, 39.831], radius: 2.0}
    obstacles:
      - {center: [33.462, 22.839], radius: 1.5}
      - {center: [33.282, 21.856], radius: 1.5}
      - {center: [14.774, 26.266], radius: 1.5}
      - {center: [14.594, 25.283], radius: 1.5}
      - {center: [33.643, 23.823], radius: 1.5}
      - {center: [32.205, 24.087], radius: 1.5}
      - {center: [30.767, 24.35], radius: 1.5}
      - {center: [29.33, 24.614], radius: 1.5}
      - {center: [27.892, 24.877], radius: 1.5}
      - {center: [26.455, 25.141], radius: 1.5}
      - {center: [25.017, 25.405], radius: 1.5}
      - {center: [23.58, 25.668], radius: 1.5}
      - {center: [22.142, 25.932], radius: 1.5}
      - {center: [20.705, 26.195], radius: 1.5}
      - {center: [19.267, 26.459], radius: 1.5}
      - {center: [17.829, 26.723], radius: 1.5}
      - {center: [16.392, 26.986], radius: 1.5}
      - {center: [14.954, 27.25], radius: 1.5}
    oracle: {waypoints: [[20.786, 7.144], [36.625, 19.375], [37.375, 21.375], [37.875, 24.125], [37.125, 26.125], [26.78, 39.831]], planned_length: 44.2507, driven_length: 44.2641, optimal_time: 14.7547, step_limit: 89, oracle_steps: 46, min_clearance: 2.5911, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.7599, dispersion: 1.0726, characteristic_dimension: 9.5037, tortuosity: 1.3316, score: 0.3288}
  - name: cup-hard-026
    dim: 2
    family: cup
    tier: hard
    step_limit: 78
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
    oracle: {waypoints: [[23.38, 9.917], [16.875, 15.125], [16.125, 16.875], [16.375, 24.125], [17.125, 32.125], [18.125, 33.375], [25.599, 42.488]], planned_length: 38.913, driven_length: 38.7728, optimal_time: 12.9243, step_limit: 78, oracle_steps: 40, min_clearance: 2.3095, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.3869, dispersion: 1.758, characteristic_dimension: 9.5047, tortuosity: 1.1919, score: 0.339}
  - name: cup-hard-027
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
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
    oracle: {waypoints: [[11.731, 15.193], [10.625, 23.125], [11.625, 25.125], [24.375, 34.625], [37.931, 34.639]], planned_length: 39.7009, driven_length: 39.0724, optimal_time: 13.0241, step_limit: 79, oracle_steps: 43, min_clearance: 2.1746, buffer: 1.0}
    metrics: {closest_obstacle: 2.5309, average_visibility: 6.3877, dispersion: 1.7125, characteristic_dimension: 9.5406, tortuosity: 1.2168, score: 0.3395}
  - name: cup-hard-028
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [38.966, 23.994], heading: -3.099}
    target: {center: [7.954, 19.935], radius: 2.0}
    obstacles:
      - {center: [19.914, 30.147], radius: 1.5}
      - {center: [20.906, 30.277], radius: 1.5}
      - {center: [22.38, 11.308], radius: 1.5}
      - {center: [23.372, 11.438], radius: 1.5}
      - {center: [18.923, 30.017], radius: 1.5}
      - {center: [19.112, 28.568], radius: 1.5}
      - {center: [19.302, 27.119], radius: 1.5}
      - {center: [19.492, 25.67], radius: 1.5}
      - {center: [19.682, 24.221], radius: 1.5}
      - {center: [19.871, 22.772], radius: 1.5}
      - {center: [20.061, 21.322], radius: 1.5}
      - {center: [20.251, 19.873], radius: 1.5}
      - {center: [20.44, 18.424], radius: 1.5}
      - {center: [20.63, 16.975], radius: 1.5}
      - {center: [20.82, 15.526], radius: 1.5}
      - {center: [21.009, 14.077], radius: 1.5}
      - {center: [21.199, 12.627], radius: 1.5}
      - {center: [21.389, 11.178], radius: 1.5}
    oracle: {waypoints: [[38.966, 23.994], [21.875, 34.375], [17.875, 34.125], [15.875, 32.875], [7.954, 19.935]], planned_length: 41.5349, driven_length: 40.5727, optimal_time: 13.5242, step_limit: 82, oracle_steps: 42, min_clearance: 2.5585, buffer: 1.0}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.7339, dispersion: 1.1548, characteristic_dimension: 9.5366, tortuosity: 1.328, score: 0.3304}
  - name: cup-hard-029
    dim: 2
    family: cup
    tier: hard
    step_limit: 79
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
    oracle: {waypoints: [[33.518, 10.802], [38.875, 16.625], [39.375, 18.875], [34.625, 33.125], [26.125, 40.875], [23.706, 40.86]], planned_length: 39.1598, driven_length: 39.0305, optimal_time: 13.0102, step_limit: 79, oracle_steps: 41, min_clearance: 2.1923, buffer: 1.0}
    metrics: {closest_obstacle: 2.5093, average_visibility: 6.3856, dispersion: 1.6962, characteristic_dimension: 9.5103, tortuosity: 1.2385, score: 0.3434}
  - name: cup-hard-030
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
    start: {position: [17.807, 39.415], heading: -1.026}
    target: {center: [31.457, 10.944], radius: 2.0}
    obstacles:
      - {center: [17.974, 20.595], radius: 1.5}
      - {center: [17.398, 21.798], radius: 1.5}
      - {center: [16.822, 23.0], radius: 1.5}
      - {center: [16.245, 24.202], radius: 1.5}
      - {center: [15.669, 25.405], radius: 1.5}
      - {center: [15.092, 26.607], radius: 1.5}
      - {center: [30.599, 26.648], radius: 1.5}
      - {center: [30.022, 27.85], radius: 1.5}
      - {center: [29.446, 29.052], radius: 1.5}
      - {center: [28.869, 30.255], radius: 1.5}
      - {center: [28.293, 31.457], radius: 1.5}
      - {center: [27.716, 32.659], radius: 1.5}
      - {center: [18.551, 19.393], radius: 1.5}
      - {center: [19.813, 19.998], radius: 1.5}
      - {center: [21.076, 20.604], radius: 1.5}
      - {center: [22.338, 21.209], radius: 1.5}
      - {center: [23.6, 21.814], radius: 1.5}
      - {center: [24.863, 22.419], radius: 1.5}
      - {center: [26.125, 23.025], radius: 1.5}
      - {center: [27.388, 23.63], radius: 1.5}
      - {center: [28.65, 24.235], radius: 1.5}
      - {center: [29.913, 24.84], radius: 1.5}
      - {center: [31.175, 25.445], radius: 1.5}
    oracle: {waypoints: [[17.807, 39.415], [29.625, 36.375], [31.375, 34.875], [35.375, 25.875], [34.875, 23.625], [31.457, 10.944]], planned_length: 39.7949, driven_length: 39.7453, optimal_time: 13.2484, step_limit: 80, oracle_steps: 42, min_clearance: 2.1474, buffer: 1.0}
    metrics: {closest_obstacle: 2.5073, average_visibility: 6.5547, dispersion: 1.4783, characteristic_dimension: 9.5136, tortuosity: 1.2604, score: 0.3359}
  - name: cup-hard-031
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
    start: {position: [33.399, 9.552], heading: 1.551}
    target: {center: [31.711, 40.766], radius: 2.0}
    obstacles:
      - {center: [40.677, 27.525], radius: 1.5}
      - {center: [40.749, 26.194], radius: 1.5}
      - {center: [40.821, 24.863], radius: 1.5}
      - {center: [40.893, 23.531], radius: 1.5}
      - {center: [40.965, 22.2], radius: 1.5}
      - {center: [41.037, 20.868], radius: 1.5}
      - {center: [26.697, 26.769], radius: 1.5}
      - {center: [26.769, 25.438], radius: 1.5}
      - {center: [26.841, 24.106], radius: 1.5}
      - {center: [26.913, 22.775], radius: 1.5}
      - {center: [26.985, 21.444], radius: 1.5}
      - {center: [27.057, 20.112], radius: 1.5}
      - {center: [40.605, 28.857], radius: 1.5}
      - {center: [39.207, 28.781], radius: 1.5}
      - {center: [37.809, 28.705], radius: 1.5}
      - {center: [36.411, 28.63], radius: 1.5}
      - {center: [35.013, 28.554], radius: 1.5}
      - {center: [33.615, 28.479], radius: 1.5}
      - {center: [32.217, 28.403], radius: 1.5}
      - {center: [30.819, 28.327], radius: 1.5}
      - {center: [29.421, 28.252], radius: 1.5}
      - {center: [28.023, 28.176], radius: 1.5}
      - {center: [26.625, 28.1], radius: 1.5}
    oracle: {waypoints: [[33.399, 9.552], [24.375, 17.125], [23.375, 18.125], [22.875, 20.625], [22.625, 27.875], [22.625, 29.375], [23.625, 30.875], [31.711, 40.766]], planned_length: 39.077, driven_length: 38.4524, optimal_time: 12.8175, step_limit: 77, oracle_steps: 41, min_clearance: 2.1587, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.5413, dispersion: 1.5063, characteristic_dimension: 9.5019, tortuosity: 1.2501, score: 0.3362}
  - name: cup-hard-032
    dim: 2
    family: cup
    tier: hard
    step_limit: 76
    start: {position: [17.58, 38.902], heading: -1.169}
    target: {center: [28.528, 10.079], radius: 2.0}
    obstacles:
      - {center: [15.665, 20.069], radius: 1.5}
      - {center: [15.192, 21.315], radius: 1.5}
      - {center: [14.718, 22.562], radius: 1.5}
      - {center: [14.245, 23.808], radius: 1.5}
      - {center: [13.772, 25.054], radius: 1.5}
      - {center: [13.298, 26.301], radius: 1.5}
      - {center: [28.753, 25.04], radius: 1.5}
      - {center: [28.28, 26.286], radius: 1.5}
      - {center: [27.806, 27.533], radius: 1.5}
      - {center: [27.333, 28.779], radius: 1.5}
      - {center: [26.859, 30.025], radius: 1.5}
      - {center: [26.386, 31.272], radius: 1.5}
      - {center: [16.139, 18.822], radius: 1.5}
      - {center: [17.448, 19.319], radius: 1.5}
      - {center: [18.756, 19.816], radius: 1.5}
      - {center: [20.065, 20.314], radius: 1.5}
      - {center: [21.374, 20.811], radius: 1.5}
      - {center: [22.683, 21.308], radius: 1.5}
      - {center: [23.991, 21.805], radius: 1.5}
      - {center: [25.3, 22.302], radius: 1.5}
      - {center: [26.609, 22.799], radius: 1.5}
      - {center: [27.918, 23.296], radius: 1.5}
      - {center: [29.226, 23.793], radius: 1.5}
    oracle: {waypoints: [[17.58, 38.902], [28.875, 34.625], [30.375, 32.625], [33.375, 24.125], [33.125, 22.375], [28.528, 10.079]], planned_length: 38.4865, driven_length: 37.7505, optimal_time: 12.5835, step_limit: 76, oracle_steps: 40, min_clearance: 2.1629, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.542, dispersion: 1.5097, characteristic_dimension: 9.5184, tortuosity: 1.2483, score: 0.3356}
  - name: cup-hard-033
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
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
    oracle: {waypoints: [[15.192, 11.375], [24.625, 10.875], [26.375, 11.875], [34.875, 23.875], [35.125, 25.125], [35.125, 26.875], [34.412, 38.451]], planned_length: 40.7899, driven_length: 40.8301, optimal_time: 13.61, step_limit: 82, oracle_steps: 44, min_clearance: 2.1393, buffer: 1.0}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.3873, dispersion: 1.697, characteristic_dimension: 9.5089, tortuosity: 1.2285, score: 0.3424}
  - name: cup-hard-034
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[36.112, 35.116], [31.125, 39.125], [29.375, 39.375], [28.125, 39.375], [26.875, 38.625], [15.875, 29.375], [12.125, 18.625], [12.191, 15.09]], planned_length: 40.1673, driven_length: 39.8294, optimal_time: 13.2765, step_limit: 80, oracle_steps: 43, min_clearance: 2.1663, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.3774, dispersion: 1.7531, characteristic_dimension: 9.5084, tortuosity: 1.2875, score: 0.3514}
  - name: cup-hard-035
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [6.826, 23.753], heading: -0.539}
    target: {center: [39.646, 19.209], radius: 2.0}
    obstacles:
      - {center: [24.694, 12.57], radius: 1.5}
      - {center: [23.704, 12.707], radius: 1.5}
      - {center: [27.3, 31.39], radius: 1.5}
      - {center: [26.31, 31.527], radius: 1.5}
      - {center: [25.685, 12.433], radius: 1.5}
      - {center: [25.885, 13.88], radius: 1.5}
      - {center: [26.086, 15.328], radius: 1.5}
      - {center: [26.286, 16.776], radius: 1.5}
      - {center: [26.487, 18.223], radius: 1.5}
      - {center: [26.687, 19.671], radius: 1.5}
      - {center: [26.888, 21.119], radius: 1.5}
      - {center: [27.088, 22.567], radius: 1.5}
      - {center: [27.288, 24.014], radius: 1.5}
      - {center: [27.489, 25.462], radius: 1.5}
      - {center: [27.689, 26.91], radius: 1.5}
      - {center: [27.89, 28.358], radius: 1.5}
      - {center: [28.09, 29.805], radius: 1.5}
      - {center: [28.291, 31.253], radius: 1.5}
    oracle: {waypoints: [[6.826, 23.753], [21.625, 9.125], [24.375, 8.375], [26.875, 8.375], [28.375, 9.375], [39.646, 19.209]], planned_length: 42.9196, driven_length: 42.1331, optimal_time: 14.0444, step_limit: 85, oracle_steps: 43, min_clearance: 2.5064, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.7522, dispersion: 1.0983, characteristic_dimension: 9.5096, tortuosity: 1.2954, score: 0.3253}
  - name: cup-hard-036
    dim: 2
    family: cup
    tier: hard
    step_limit: 82
    start: {position: [8.566, 32.774], heading: -0.156}
    target: {center: [42.246, 30.48], radius: 2.0}
    obstacles:
      - {center: [27.396, 23.261], radius: 1.5}
      - {center: [26.066, 23.352], radius: 1.5}
      - {center: [24.736, 23.442], radius: 1.5}
      - {center: [23.406, 23.533], radius: 1.5}
      - {center: [22.075, 23.623], radius: 1.5}
      - {center: [20.745, 23.714], radius: 1.5}
      - {center: [28.348, 37.229], radius: 1.5}
      - {center: [27.017, 37.319], radius: 1.5}
      - {center: [25.687, 37.41], radius: 1.5}
      - {center: [24.357, 37.5], radius: 1.5}
      - {center: [23.027, 37.591], radius: 1.5}
      - {center: [21.696, 37.682], radius: 1.5}
      - {center: [28.727, 23.17], radius: 1.5}
      - {center: [28.822, 24.567], radius: 1.5}
      - {center: [28.917, 25.964], radius: 1.5}
      - {center: [29.012, 27.361], radius: 1.5}
      - {center: [29.107, 28.757], radius: 1.5}
      - {center: [29.202, 30.154], radius: 1.5}
      - {center: [29.297, 31.551], radius: 1.5}
      - {center: [29.392, 32.948], radius: 1.5}
      - {center: [29.488, 34.344], radius: 1.5}
      - {center: [29.583, 35.741], radius: 1.5}
      - {center: [29.678, 37.138], radius: 1.5}
    oracle: {waypoints: [[8.566, 32.774], [19.875, 41.375], [22.125, 41.875], [30.875, 41.125], [32.125, 40.375], [42.246, 30.48]], planned_length: 40.9072, driven_length: 40.6695, optimal_time: 13.5565, step_limit: 82, oracle_steps: 43, min_clearance: 2.2004, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.573, dispersion: 1.3818, characteristic_dimension: 9.5292, tortuosity: 1.2118, score: 0.3266}
  - name: cup-hard-037
    dim: 2
    family: cup
    tier: hard
    step_limit: 89
    start: {position: [39.407, 34.472], heading: -2.255}
    target: {center: [10.884, 17.99], radius: 2.0}
    obstacles:
      - {center: [18.713, 33.321], radius: 1.5}
      - {center: [19.579, 33.821], radius: 1.5}
      - {center: [28.22, 16.87], radius: 1.5}
      - {center: [29.085, 17.37], radius: 1.5}
      - {center: [17.848, 32.82], radius: 1.5}
      - {center: [18.579, 31.555], radius: 1.5}
      - {center: [19.31, 30.289], radius: 1.5}
      - {center: [20.041, 29.024], radius: 1.5}
      - {center: [20.773, 27.758], radius: 1.5}
      - {center: [21.504, 26.493], radius: 1.5}
      - {center: [22.235, 25.228], radius: 1.5}
      - {center: [22.966, 23.962], radius: 1.5}
      - {center: [23.698, 22.697], radius: 1.5}
      - {center: [24.429, 21.431], radius: 1.5}
      - {center: [25.16, 20.166], radius: 1.5}
      - {center: [25.891, 18.9], radius: 1.5}
      - {center: [26.622, 17.635], radius: 1.5}
      - {center: [27.354, 16.369], radius: 1.5}
    oracle: {waypoints: [[39.407, 34.472], [19.625, 37.875], [17.875, 37.625], [15.125, 35.875], [10.875, 30.125], [10.884, 17.99]], planned_length: 44.3851, driven_length: 44.2771, optimal_time: 14.759, step_limit: 89, oracle_steps: 47, min_clearance: 2.6433, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.7937, dispersion: 0.9944, characteristic_dimension: 9.5366, tortuosity: 1.3473, score: 0.327}
  - name: cup-hard-038
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [40.583, 31.591], heading: -2.873}
    target: {center: [12.397, 20.208], radius: 2.0}
    obstacles:
      - {center: [21.853, 31.473], radius: 1.5}
      - {center: [23.09, 31.972], radius: 1.5}
      - {center: [24.326, 32.471], radius: 1.5}
      - {center: [25.562, 32.971], radius: 1.5}
      - {center: [26.798, 33.47], radius: 1.5}
      - {center: [28.035, 33.969], radius: 1.5}
      - {center: [27.096, 18.491], radius: 1.5}
      - {center: [28.332, 18.991], radius: 1.5}
      - {center: [29.568, 19.49], radius: 1.5}
      - {center: [30.805, 19.989], radius: 1.5}
      - {center: [32.041, 20.488], radius: 1.5}
      - {center: [33.277, 20.988], radius: 1.5}
      - {center: [20.617, 30.973], radius: 1.5}
      - {center: [21.141, 29.675], radius: 1.5}
      - {center: [21.665, 28.377], radius: 1.5}
      - {center: [22.19, 27.079], radius: 1.5}
      - {center: [22.714, 25.781], radius: 1.5}
      - {center: [23.238, 24.483], radius: 1.5}
      - {center: [23.762, 23.185], radius: 1.5}
      - {center: [24.287, 21.886], radius: 1.5}
      - {center: [24.811, 20.588], radius: 1.5}
      - {center: [25.335, 19.29], radius: 1.5}
      - {center: [25.86, 17.992], radius: 1.5}
    oracle: {waypoints: [[40.583, 31.591], [28.875, 38.125], [26.625, 37.875], [18.375, 34.375], [12.375, 28.625], [12.397, 20.208]], planned_length: 41.3608, driven_length: 40.4923, optimal_time: 13.4974, step_limit: 81, oracle_steps: 43, min_clearance: 2.1312, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.5947, dispersion: 1.3293, characteristic_dimension: 9.508, tortuosity: 1.3607, score: 0.3429}
  - name: cup-hard-039
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [40.927, 34.171], heading: -2.617}
    target: {center: [12.593, 23.423], radius: 2.0}
    obstacles:
      - {center: [22.099, 35.841], radius: 1.5}
      - {center: [23.034, 36.196], radius: 1.5}
      - {center: [28.838, 18.076], radius: 1.5}
      - {center: [29.773, 18.431], radius: 1.5}
      - {center: [21.164, 35.486], radius: 1.5}
      - {center: [21.682, 34.12], radius: 1.5}
      - {center: [22.201, 32.753], radius: 1.5}
      - {center: [22.719, 31.387], radius: 1.5}
      - {center: [23.238, 30.02], radius: 1.5}
      - {center: [23.756, 28.654], radius: 1.5}
      - {center: [24.274, 27.287], radius: 1.5}
      - {center: [24.793, 25.921], radius: 1.5}
      - {center: [25.311, 24.554], radius: 1.5}
      - {center: [25.829, 23.188], radius: 1.5}
      - {center: [26.348, 21.821], radius: 1.5}
      - {center: [26.866, 20.454], radius: 1.5}
      - {center: [27.384, 19.088], radius: 1.5}
      - {center: [27.903, 17.721], radius: 1.5}
    oracle: {waypoints: [[40.927, 34.171], [23.375, 40.375], [20.875, 39.875], [18.875, 38.875], [12.625, 32.625], [12.593, 23.423]], planned_length: 41.4427, driven_length: 41.497, optimal_time: 13.8323, step_limit: 83, oracle_steps: 44, min_clearance: 2.5149, buffer: 1.0}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.7833, dispersion: 0.982, characteristic_dimension: 9.5154, tortuosity: 1.3676, score: 0.3291}
  - name: cup-hard-040
    dim: 2
    family: cup
    tier: hard
    step_limit: 85
    start: {position: [23.234, 9.068], heading: 1.559}
    target: {center: [19.441, 40.11], radius: 2.0}
    obstacles:
      - {center: [30.852, 29.282], radius: 1.5}
      - {center: [30.974, 28.29], radius: 1.5}
      - {center: [11.993, 26.978], radius: 1.5}
      - {center: [12.114, 25.985], radius: 1.5}
      - {center: [30.731, 30.275], radius: 1.5}
      - {center: [29.28, 30.098], radius: 1.5}
      - {center: [27.83, 29.921], radius: 1.5}
      - {center: [26.379, 29.743], radius: 1.5}
      - {center: [24.928, 29.566], radius: 1.5}
      - {center: [23.477, 29.389], radius: 1.5}
      - {center: [22.027, 29.211], radius: 1.5}
      - {center: [20.576, 29.034], radius: 1.5}
      - {center: [19.125, 28.857], radius: 1.5}
      - {center: [17.674, 28.68], radius: 1.5}
      - {center: [16.224, 28.502], radius: 1.5}
      - {center: [14.773, 28.325], radius: 1.5}
      - {center: [13.322, 28.148], radius: 1.5}
      - {center: [11.871, 27.971], radius: 1.5}
    oracle: {waypoints: [[23.234, 9.068], [8.875, 23.375], [8.125, 25.125], [7.625, 28.125], [8.375, 30.125], [18.125, 40.125], [19.441, 40.11]], planned_length: 42.6338, driven_length: 42.0244, optimal_time: 14.0081, step_limit: 85, oracle_steps: 44, min_clearance: 2.7851, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.744, dispersion: 1.1163, characteristic_dimension: 9.5055, tortuosity: 1.3633, score: 0.3337}
  - name: cup-hard-041
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[14.73, 12.619], [20.875, 10.375], [22.875, 10.875], [23.875, 11.625], [31.125, 20.375], [32.125, 25.375], [31.047, 38.506]], planned_length: 39.491, driven_length: 39.5009, optimal_time: 13.167, step_limit: 80, oracle_steps: 44, min_clearance: 2.5513, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.454, dispersion: 1.8113, characteristic_dimension: 9.5204, tortuosity: 1.2905, score: 0.3507}
  - name: cup-hard-042
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
    start: {position: [14.782, 13.603], heading: 0.73}
    target: {center: [34.633, 38.049], radius: 2.0}
    obstacles:
      - {center: [32.141, 24.367], radius: 1.5}
      - {center: [31.3, 23.332], radius: 1.5}
      - {center: [30.46, 22.297], radius: 1.5}
      - {center: [29.619, 21.262], radius: 1.5}
      - {center: [28.779, 20.227], radius: 1.5}
      - {center: [27.938, 19.191], radius: 1.5}
      - {center: [21.273, 33.192], radius: 1.5}
      - {center: [20.432, 32.157], radius: 1.5}
      - {center: [19.592, 31.122], radius: 1.5}
      - {center: [18.751, 30.087], radius: 1.5}
      - {center: [17.911, 29.052], radius: 1.5}
      - {center: [17.07, 28.017], radius: 1.5}
      - {center: [32.981, 25.402], radius: 1.5}
      - {center: [31.894, 26.284], radius: 1.5}
      - {center: [30.808, 27.167], radius: 1.5}
      - {center: [29.721, 28.049], radius: 1.5}
      - {center: [28.634, 28.932], radius: 1.5}
      - {center: [27.547, 29.814], radius: 1.5}
      - {center: [26.46, 30.697], radius: 1.5}
      - {center: [25.374, 31.579], radius: 1.5}
      - {center: [24.287, 32.462], radius: 1.5}
      - {center: [23.2, 33.344], radius: 1.5}
      - {center: [22.113, 34.227], radius: 1.5}
    oracle: {waypoints: [[14.782, 13.603], [29.125, 15.125], [30.625, 16.125], [36.625, 23.375], [37.125, 25.375], [34.633, 38.049]], planned_length: 40.6153, driven_length: 40.0308, optimal_time: 13.3436, step_limit: 81, oracle_steps: 42, min_clearance: 2.2021, buffer: 1.0}
    metrics: {closest_obstacle: 2.5254, average_visibility: 6.5413, dispersion: 1.4634, characteristic_dimension: 9.5372, tortuosity: 1.2898, score: 0.3385}
  - name: cup-hard-043
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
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
    oracle: {waypoints: [[24.818, 40.359], [19.375, 40.875], [17.125, 39.875], [15.875, 38.125], [12.125, 24.625], [12.125, 22.875], [16.377, 11.151]], planned_length: 38.3126, driven_length: 38.4218, optimal_time: 12.8073, step_limit: 77, oracle_steps: 42, min_clearance: 2.2398, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.3572, dispersion: 1.7419, characteristic_dimension: 9.5134, tortuosity: 1.2601, score: 0.3482}
  - name: cup-hard-044
    dim: 2
    family: cup
    tier: hard
    step_limit: 84
    start: {position: [35.171, 12.156], heading: 2.054}
    target: {center: [14.48, 37.244], radius: 2.0}
    obstacles:
      - {center: [30.488, 30.946], radius: 1.5}
      - {center: [31.125, 30.175], radius: 1.5}
      - {center: [15.83, 18.858], radius: 1.5}
      - {center: [16.467, 18.086], radius: 1.5}
      - {center: [29.852, 31.718], radius: 1.5}
      - {center: [28.725, 30.788], radius: 1.5}
      - {center: [27.597, 29.858], radius: 1.5}
      - {center: [26.47, 28.928], radius: 1.5}
      - {center: [25.342, 27.998], radius: 1.5}
      - {center: [24.214, 27.068], radius: 1.5}
      - {center: [23.087, 26.139], radius: 1.5}
      - {center: [21.959, 25.209], radius: 1.5}
      - {center: [20.832, 24.279], radius: 1.5}
      - {center: [19.704, 23.349], radius: 1.5}
      - {center: [18.577, 22.419], radius: 1.5}
      - {center: [17.449, 21.489], radius: 1.5}
      - {center: [16.322, 20.559], radius: 1.5}
      - {center: [15.194, 19.629], radius: 1.5}
    oracle: {waypoints: [[35.171, 12.156], [35.125, 31.375], [33.875, 33.375], [30.125, 37.125], [14.48, 37.244]], planned_length: 42.5263, driven_length: 41.5259, optimal_time: 13.842, step_limit: 84, oracle_steps: 43, min_clearance: 2.4605, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.7876, dispersion: 1.0698, characteristic_dimension: 9.5074, tortuosity: 1.3077, score: 0.325}
  - name: cup-hard-045
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[37.713, 15.629], [39.625, 22.125], [39.125, 24.375], [25.625, 36.375], [12.603, 36.453]], planned_length: 40.1611, driven_length: 39.5634, optimal_time: 13.1878, step_limit: 80, oracle_steps: 42, min_clearance: 2.3124, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.4586, dispersion: 1.6667, characteristic_dimension: 9.5063, tortuosity: 1.2311, score: 0.3399}
  - name: cup-hard-046
    dim: 2
    family: cup
    tier: hard
    step_limit: 77
    start: {position: [28.555, 38.054], heading: -1.892}
    target: {center: [25.255, 7.521], radius: 2.0}
    obstacles:
      - {center: [20.934, 20.359], radius: 1.5}
      - {center: [21.077, 21.684], radius: 1.5}
      - {center: [21.22, 23.01], radius: 1.5}
      - {center: [21.364, 24.336], radius: 1.5}
      - {center: [21.507, 25.661], radius: 1.5}
      - {center: [21.65, 26.987], radius: 1.5}
      - {center: [34.853, 18.854], radius: 1.5}
      - {center: [34.996, 20.18], radius: 1.5}
      - {center: [35.139, 21.506], radius: 1.5}
      - {center: [35.283, 22.831], radius: 1.5}
      - {center: [35.426, 24.157], radius: 1.5}
      - {center: [35.569, 25.482], radius: 1.5}
      - {center: [20.791, 19.033], radius: 1.5}
      - {center: [22.183, 18.883], radius: 1.5}
      - {center: [23.574, 18.732], radius: 1.5}
      - {center: [24.966, 18.582], radius: 1.5}
      - {center: [26.358, 18.431], radius: 1.5}
      - {center: [27.75, 18.281], radius: 1.5}
      - {center: [29.142, 18.13], radius: 1.5}
      - {center: [30.534, 17.98], radius: 1.5}
      - {center: [31.926, 17.83], radius: 1.5}
      - {center: [33.318, 17.679], radius: 1.5}
      - {center: [34.71, 17.529], radius: 1.5}
    oracle: {waypoints: [[28.555, 38.054], [19.125, 30.125], [17.875, 28.875], [16.875, 21.875], [16.625, 18.375], [17.625, 16.375], [25.255, 7.521]], planned_length: 38.5923, driven_length: 38.3161, optimal_time: 12.772, step_limit: 77, oracle_steps: 40, min_clearance: 2.3158, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.5313, dispersion: 1.5385, characteristic_dimension: 9.5054, tortuosity: 1.2566, score: 0.3379}
  - name: cup-hard-047
    dim: 2
    family: cup
    tier: hard
    step_limit: 81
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
    oracle: {waypoints: [[31.218, 38.942], [24.125, 39.375], [22.875, 39.375], [21.625, 38.625], [15.375, 32.125], [13.625, 23.875], [15.405, 10.333]], planned_length: 40.9233, driven_length: 40.2851, optimal_time: 13.4284, step_limit: 81, oracle_steps: 44, min_clearance: 2.1492, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.5282, dispersion: 1.7091, characteristic_dimension: 9.5028, tortuosity: 1.2519, score: 0.3418}
  - name: cup-hard-048
    dim: 2
    family: cup
    tier: hard
    step_limit: 83
    start: {position: [21.921, 39.743], heading: -1.649}
    target: {center: [15.894, 7.813], radius: 2.0}
    obstacles:
      - {center: [10.136, 21.415], radius: 1.5}
      - {center: [10.321, 22.397], radius: 1.5}
      - {center: [28.806, 17.89], radius: 1.5}
      - {center: [28.992, 18.873], radius: 1.5}
      - {center: [9.95, 20.432], radius: 1.5}
      - {center: [11.386, 20.161], radius: 1.5}
      - {center: [12.823, 19.89], radius: 1.5}
      - {center: [14.259, 19.619], radius: 1.5}
      - {center: [15.695, 19.348], radius: 1.5}
      - {center: [17.131, 19.076], radius: 1.5}
      - {center: [18.567, 18.805], radius: 1.5}
      - {center: [20.003, 18.534], radius: 1.5}
      - {center: [21.44, 18.263], radius: 1.5}
      - {center: [22.876, 17.992], radius: 1.5}
      - {center: [24.312, 17.721], radius: 1.5}
      - {center: [25.748, 17.45], radius: 1.5}
      - {center: [27.184, 17.179], radius: 1.5}
      - {center: [28.621, 16.908], radius: 1.5}
    oracle: {waypoints: [[21.921, 39.743], [6.625, 24.375], [5.875, 20.625], [6.125, 18.875], [7.375, 17.125], [15.894, 7.813]], planned_length: 42.0463, driven_length: 41.377, optimal_time: 13.7923, step_limit: 83, oracle_steps: 43, min_clearance: 2.6904, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.7265, dispersion: 1.4824, characteristic_dimension: 8.4519, tortuosity: 1.294, score: 0.3545}
  - name: cup-hard-049
    dim: 2
    family: cup
    tier: hard
    step_limit: 80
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
    oracle: {waypoints: [[27.552, 40.457], [34.625, 35.875], [35.875, 34.375], [36.625, 25.375], [36.875, 18.875], [36.125, 17.375], [29.599, 7.293]], planned_length: 39.6029, driven_length: 39.5724, optimal_time: 13.1908, step_limit: 80, oracle_steps: 42, min_clearance: 2.2331, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.3977, dispersion: 1.7125, characteristic_dimension: 9.5114, tortuosity: 1.1919, score: 0.3374}
