layouts:
  - name: cup_mover-hard-000
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [16.431, 11.387], heading: 0.712}
    target: {center: [33.373, 36.308], radius: 2.0}
    obstacles:
      - {center: [33.557, 21.02], radius: 1.5}
      - {center: [32.854, 19.986], radius: 1.5}
      - {center: [32.151, 18.952], radius: 1.5}
      - {center: [31.449, 17.918], radius: 1.5}
      - {center: [19.498, 30.577], radius: 1.5}
      - {center: [18.795, 29.543], radius: 1.5}
      - {center: [18.092, 28.51], radius: 1.5}
      - {center: [17.39, 27.476], radius: 1.5}
      - {center: [34.26, 22.053], radius: 1.5}
      - {center: [33.088, 22.85], radius: 1.5}
      - {center: [31.916, 23.646], radius: 1.5}
      - {center: [30.745, 24.443], radius: 1.5}
      - {center: [29.573, 25.239], radius: 1.5}
      - {center: [28.402, 26.036], radius: 1.5}
      - {center: [27.23, 26.832], radius: 1.5}
      - {center: [26.059, 27.628], radius: 1.5}
      - {center: [24.887, 28.425], radius: 1.5}
      - {center: [23.715, 29.221], radius: 1.5}
      - {center: [22.544, 30.018], radius: 1.5}
      - {center: [21.372, 30.814], radius: 1.5}
      - {center: [20.201, 31.611], radius: 1.5}
      - {center: [28.903, 16.021], radius: 2.5, velocity: [-0.331, 0.225]}
    oracle: {waypoints: [[16.431, 11.387], [13.375, 27.125], [13.375, 28.625], [16.875, 34.125], [19.875, 36.375], [33.373, 36.308]], planned_length: 41.2993, driven_length: 41.0155, optimal_time: 13.6718, step_limit: 83, oracle_steps: 44, min_clearance: 2.3091, buffer: 1.0}
    metrics: {closest_obstacle: 2.5046, average_visibility: 6.6513, dispersion: 1.3293, characteristic_dimension: 9.5155, tortuosity: 1.3705, score: 0.3423}
  - name: cup_mover-hard-001
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [20.89, 9.614], heading: 0.946}
    target: {center: [28.701, 41.92], radius: 2.0}
    obstacles:
      - {center: [31.12, 27.837], radius: 1.5}
      - {center: [30.767, 26.379], radius: 1.5}
      - {center: [30.414, 24.921], radius: 1.5}
      - {center: [30.062, 23.463], radius: 1.5}
      - {center: [29.709, 22.005], radius: 1.5}
      - {center: [29.357, 20.547], radius: 1.5}
      - {center: [18.484, 30.892], radius: 1.5}
      - {center: [18.131, 29.434], radius: 1.5}
      - {center: [17.779, 27.976], radius: 1.5}
      - {center: [17.426, 26.518], radius: 1.5}
      - {center: [17.074, 25.06], radius: 1.5}
      - {center: [16.721, 23.602], radius: 1.5}
      - {center: [31.472, 29.295], radius: 1.5}
      - {center: [30.068, 29.635], radius: 1.5}
      - {center: [28.664, 29.974], radius: 1.5}
      - {center: [27.26, 30.314], radius: 1.5}
      - {center: [25.856, 30.653], radius: 1.5}
      - {center: [24.452, 30.992], radius: 1.5}
      - {center: [23.048, 31.332], radius: 1.5}
      - {center: [21.644, 31.671], radius: 1.5}
      - {center: [20.24, 32.011], radius: 1.5}
      - {center: [18.836, 32.35], radius: 1.5}
      - {center: [14.141, 21.14], radius: 2.5, velocity: [0.583, -0.141]}
    oracle: {waypoints: [[20.89, 9.614], [31.875, 17.375], [32.875, 18.375], [34.125, 22.375], [35.625, 29.625], [34.875, 31.625], [28.701, 41.92]], planned_length: 40.5989, driven_length: 39.7648, optimal_time: 13.2549, step_limit: 80, oracle_steps: 41, min_clearance: 2.2535, buffer: 1.0}
    metrics: {closest_obstacle: 2.5016, average_visibility: 6.5263, dispersion: 1.4756, characteristic_dimension: 9.5066, tortuosity: 1.2215, score: 0.332}
  - name: cup_mover-hard-002
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [38.001, 21.32], heading: 3.035}
    target: {center: [6.752, 21.731], radius: 2.0}
    obstacles:
      - {center: [21.524, 25.229], radius: 1.5}
      - {center: [22.969, 25.21], radius: 1.5}
      - {center: [24.413, 25.191], radius: 1.5}
      - {center: [25.857, 25.172], radius: 1.5}
      - {center: [27.302, 25.153], radius: 1.5}
      - {center: [28.746, 25.134], radius: 1.5}
      - {center: [30.19, 25.115], radius: 1.5}
      - {center: [31.634, 25.096], radius: 1.5}
      - {center: [33.079, 25.077], radius: 1.5}
      - {center: [21.392, 15.23], radius: 1.5}
      - {center: [22.837, 15.211], radius: 1.5}
      - {center: [24.281, 15.192], radius: 1.5}
      - {center: [25.725, 15.173], radius: 1.5}
      - {center: [27.17, 15.154], radius: 1.5}
      - {center: [28.614, 15.135], radius: 1.5}
      - {center: [30.058, 15.116], radius: 1.5}
      - {center: [31.503, 15.097], radius: 1.5}
      - {center: [32.947, 15.078], radius: 1.5}
      - {center: [20.08, 25.248], radius: 1.5}
      - {center: [20.061, 23.82], radius: 1.5}
      - {center: [20.042, 22.391], radius: 1.5}
      - {center: [20.023, 20.963], radius: 1.5}
      - {center: [20.005, 19.534], radius: 1.5}
      - {center: [19.986, 18.106], radius: 1.5}
      - {center: [19.967, 16.677], radius: 1.5}
      - {center: [19.948, 15.249], radius: 1.5}
      - {center: [35.941, 14.602], radius: 2.5, velocity: [0.009, 0.7]}
    oracle: {waypoints: [[38.001, 21.32], [36.875, 26.875], [35.625, 28.375], [33.875, 29.125], [19.125, 29.375], [6.752, 21.731]], planned_length: 38.8204, driven_length: 38.6763, optimal_time: 12.8921, step_limit: 78, oracle_steps: 42, min_clearance: 2.2635, buffer: 1.0}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.3519, dispersion: 2.051, characteristic_dimension: 9.5345, tortuosity: 1.2422, score: 0.3531}
  - name: cup_mover-hard-003
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [9.213, 31.76], heading: 0.302}
    target: {center: [40.001, 25.684], radius: 2.0}
    obstacles:
      - {center: [24.888, 24.993], radius: 1.5}
      - {center: [23.471, 25.272], radius: 1.5}
      - {center: [22.054, 25.552], radius: 1.5}
      - {center: [20.637, 25.832], radius: 1.5}
      - {center: [19.22, 26.112], radius: 1.5}
      - {center: [17.803, 26.391], radius: 1.5}
      - {center: [16.386, 26.671], radius: 1.5}
      - {center: [14.969, 26.951], radius: 1.5}
      - {center: [13.551, 27.23], radius: 1.5}
      - {center: [26.825, 34.803], radius: 1.5}
      - {center: [25.408, 35.083], radius: 1.5}
      - {center: [23.991, 35.363], radius: 1.5}
      - {center: [22.573, 35.643], radius: 1.5}
      - {center: [21.156, 35.922], radius: 1.5}
      - {center: [19.739, 36.202], radius: 1.5}
      - {center: [18.322, 36.482], radius: 1.5}
      - {center: [16.905, 36.761], radius: 1.5}
      - {center: [15.488, 37.041], radius: 1.5}
      - {center: [26.305, 24.713], radius: 1.5}
      - {center: [26.582, 26.115], radius: 1.5}
      - {center: [26.859, 27.516], radius: 1.5}
      - {center: [27.135, 28.918], radius: 1.5}
      - {center: [27.412, 30.319], radius: 1.5}
      - {center: [27.689, 31.721], radius: 1.5}
      - {center: [27.965, 33.122], radius: 1.5}
      - {center: [28.242, 34.524], radius: 1.5}
      - {center: [13.228, 41.082], radius: 2.5, velocity: [-0.136, -0.687]}
    oracle: {waypoints: [[9.213, 31.76], [9.625, 25.875], [10.625, 24.375], [11.875, 23.375], [26.375, 20.625], [27.875, 20.875], [40.001, 25.684]], planned_length: 38.6269, driven_length: 38.5694, optimal_time: 12.8565, step_limit: 78, oracle_steps: 43, min_clearance: 2.2092, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.3557, dispersion: 1.7692, characteristic_dimension: 9.5198, tortuosity: 1.2309, score: 0.3451}
  - name: cup_mover-hard-004
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [34.343, 36.68], heading: -2.107}
    target: {center: [13.214, 13.489], radius: 2.0}
    obstacles:
      - {center: [19.945, 27.267], radius: 1.5}
      - {center: [20.917, 28.335], radius: 1.5}
      - {center: [21.89, 29.403], radius: 1.5}
      - {center: [22.863, 30.47], radius: 1.5}
      - {center: [23.836, 31.538], radius: 1.5}
      - {center: [24.809, 32.606], radius: 1.5}
      - {center: [25.781, 33.673], radius: 1.5}
      - {center: [26.754, 34.741], radius: 1.5}
      - {center: [27.727, 35.809], radius: 1.5}
      - {center: [27.336, 20.532], radius: 1.5}
      - {center: [28.309, 21.6], radius: 1.5}
      - {center: [29.282, 22.668], radius: 1.5}
      - {center: [30.255, 23.735], radius: 1.5}
      - {center: [31.228, 24.803], radius: 1.5}
      - {center: [32.201, 25.871], radius: 1.5}
      - {center: [33.173, 26.938], radius: 1.5}
      - {center: [34.146, 28.006], radius: 1.5}
      - {center: [35.119, 29.074], radius: 1.5}
      - {center: [18.972, 26.199], radius: 1.5}
      - {center: [20.028, 25.237], radius: 1.5}
      - {center: [21.084, 24.275], radius: 1.5}
      - {center: [22.14, 23.313], radius: 1.5}
      - {center: [23.196, 22.351], radius: 1.5}
      - {center: [24.252, 21.389], radius: 1.5}
      - {center: [25.308, 20.427], radius: 1.5}
      - {center: [26.364, 19.464], radius: 1.5}
      - {center: [39.034, 29.566], radius: 2.5, velocity: [-0.517, 0.471]}
    oracle: {waypoints: [[34.343, 36.68], [28.875, 39.875], [26.625, 39.875], [25.375, 39.125], [13.125, 26.625], [13.214, 13.489]], planned_length: 40.6788, driven_length: 40.9269, optimal_time: 13.6423, step_limit: 82, oracle_steps: 45, min_clearance: 2.3548, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.4591, dispersion: 1.8537, characteristic_dimension: 9.5009, tortuosity: 1.2966, score: 0.353}
  - name: cup_mover-hard-005
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [35.059, 11.998], heading: 2.384}
    target: {center: [14.268, 37.826], radius: 2.0}
    obstacles:
      - {center: [27.186, 28.892], radius: 1.5}
      - {center: [28.091, 27.767], radius: 1.5}
      - {center: [28.997, 26.642], radius: 1.5}
      - {center: [29.903, 25.517], radius: 1.5}
      - {center: [30.809, 24.392], radius: 1.5}
      - {center: [31.714, 23.266], radius: 1.5}
      - {center: [32.62, 22.141], radius: 1.5}
      - {center: [33.526, 21.016], radius: 1.5}
      - {center: [34.432, 19.891], radius: 1.5}
      - {center: [19.396, 22.622], radius: 1.5}
      - {center: [20.302, 21.497], radius: 1.5}
      - {center: [21.207, 20.371], radius: 1.5}
      - {center: [22.113, 19.246], radius: 1.5}
      - {center: [23.019, 18.121], radius: 1.5}
      - {center: [23.925, 16.996], radius: 1.5}
      - {center: [24.83, 15.871], radius: 1.5}
      - {center: [25.736, 14.746], radius: 1.5}
      - {center: [26.642, 13.62], radius: 1.5}
      - {center: [26.28, 30.018], radius: 1.5}
      - {center: [25.167, 29.122], radius: 1.5}
      - {center: [24.054, 28.226], radius: 1.5}
      - {center: [22.941, 27.33], radius: 1.5}
      - {center: [21.829, 26.434], radius: 1.5}
      - {center: [20.716, 25.539], radius: 1.5}
      - {center: [19.603, 24.643], radius: 1.5}
      - {center: [18.49, 23.747], radius: 1.5}
      - {center: [27.012, 10.067], radius: 2.5, velocity: [0.545, 0.439]}
    oracle: {waypoints: [[35.059, 11.998], [38.375, 18.625], [38.625, 20.375], [37.875, 22.125], [29.125, 32.875], [22.875, 37.875], [14.268, 37.826]], planned_length: 41.554, driven_length: 41.6382, optimal_time: 13.8794, step_limit: 84, oracle_steps: 45, min_clearance: 2.2023, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.4247, dispersion: 1.8214, characteristic_dimension: 9.5239, tortuosity: 1.2533, score: 0.3471}
  - name: cup_mover-hard-006
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [28.361, 39.435], heading: -1.344}
    target: {center: [21.339, 9.818], radius: 2.0}
    obstacles:
      - {center: [17.247, 24.076], radius: 1.5}
      - {center: [17.593, 25.536], radius: 1.5}
      - {center: [17.939, 26.995], radius: 1.5}
      - {center: [18.285, 28.455], radius: 1.5}
      - {center: [18.631, 29.914], radius: 1.5}
      - {center: [18.977, 31.374], radius: 1.5}
      - {center: [29.896, 21.077], radius: 1.5}
      - {center: [30.242, 22.537], radius: 1.5}
      - {center: [30.589, 23.996], radius: 1.5}
      - {center: [30.935, 25.456], radius: 1.5}
      - {center: [31.281, 26.915], radius: 1.5}
      - {center: [31.627, 28.375], radius: 1.5}
      - {center: [16.901, 22.617], radius: 1.5}
      - {center: [18.307, 22.283], radius: 1.5}
      - {center: [19.712, 21.95], radius: 1.5}
      - {center: [21.117, 21.617], radius: 1.5}
      - {center: [22.523, 21.284], radius: 1.5}
      - {center: [23.928, 20.951], radius: 1.5}
      - {center: [25.334, 20.617], radius: 1.5}
      - {center: [26.739, 20.284], radius: 1.5}
      - {center: [28.145, 19.951], radius: 1.5}
      - {center: [29.55, 19.618], radius: 1.5}
      - {center: [18.751, 34.511], radius: 2.5, velocity: [0.584, -0.138]}
    oracle: {waypoints: [[28.361, 39.435], [35.375, 30.125], [35.875, 28.375], [33.375, 17.875], [30.875, 15.125], [21.339, 9.818]], planned_length: 38.8998, driven_length: 38.7227, optimal_time: 12.9076, step_limit: 78, oracle_steps: 40, min_clearance: 2.2286, buffer: 1.0}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.5097, dispersion: 1.5796, characteristic_dimension: 9.5056, tortuosity: 1.278, score: 0.3422}
  - name: cup_mover-hard-007
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [20.901, 7.719], heading: 1.471}
    target: {center: [28.721, 39.007], radius: 2.0}
    obstacles:
      - {center: [33.569, 24.727], radius: 1.5}
      - {center: [33.266, 23.515], radius: 1.5}
      - {center: [32.963, 22.302], radius: 1.5}
      - {center: [32.66, 21.089], radius: 1.5}
      - {center: [17.076, 28.85], radius: 1.5}
      - {center: [16.773, 27.637], radius: 1.5}
      - {center: [16.47, 26.424], radius: 1.5}
      - {center: [16.167, 25.212], radius: 1.5}
      - {center: [33.872, 25.94], radius: 1.5}
      - {center: [32.498, 26.284], radius: 1.5}
      - {center: [31.123, 26.627], radius: 1.5}
      - {center: [29.749, 26.971], radius: 1.5}
      - {center: [28.374, 27.314], radius: 1.5}
      - {center: [27.0, 27.658], radius: 1.5}
      - {center: [25.626, 28.001], radius: 1.5}
      - {center: [24.251, 28.345], radius: 1.5}
      - {center: [22.877, 28.688], radius: 1.5}
      - {center: [21.502, 29.032], radius: 1.5}
      - {center: [20.128, 29.375], radius: 1.5}
      - {center: [18.754, 29.719], radius: 1.5}
      - {center: [17.379, 30.062], radius: 1.5}
      - {center: [32.801, 17.962], radius: 2.5, velocity: [-0.388, 0.097]}
    oracle: {waypoints: [[20.901, 7.719], [35.125, 17.875], [36.375, 19.125], [37.875, 25.375], [37.875, 27.125], [37.125, 28.375], [28.721, 39.007]], planned_length: 42.433, driven_length: 41.6184, optimal_time: 13.8728, step_limit: 84, oracle_steps: 50, min_clearance: 1.996, buffer: 1.0}
    metrics: {closest_obstacle: 2.0006, average_visibility: 6.5031, dispersion: 1.5439, characteristic_dimension: 9.0196, tortuosity: 1.3157, score: 0.3731}
  - name: cup_mover-hard-008
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [10.643, 33.532], heading: -0.19}
    target: {center: [40.399, 20.986], radius: 2.0}
    obstacles:
      - {center: [24.618, 19.371], radius: 1.5}
      - {center: [23.236, 19.954], radius: 1.5}
      - {center: [21.854, 20.537], radius: 1.5}
      - {center: [20.471, 21.119], radius: 1.5}
      - {center: [19.089, 21.702], radius: 1.5}
      - {center: [17.707, 22.285], radius: 1.5}
      - {center: [29.668, 31.35], radius: 1.5}
      - {center: [28.286, 31.933], radius: 1.5}
      - {center: [26.904, 32.516], radius: 1.5}
      - {center: [25.522, 33.098], radius: 1.5}
      - {center: [24.14, 33.681], radius: 1.5}
      - {center: [22.758, 34.264], radius: 1.5}
      - {center: [26.0, 18.789], radius: 1.5}
      - {center: [26.561, 20.12], radius: 1.5}
      - {center: [27.123, 21.45], radius: 1.5}
      - {center: [27.684, 22.781], radius: 1.5}
      - {center: [28.245, 24.112], radius: 1.5}
      - {center: [28.806, 25.443], radius: 1.5}
      - {center: [29.367, 26.774], radius: 1.5}
      - {center: [29.928, 28.105], radius: 1.5}
      - {center: [30.489, 29.436], radius: 1.5}
      - {center: [31.051, 30.767], radius: 1.5}
      - {center: [21.188, 38.263], radius: 2.5, velocity: [-0.233, -0.553]}
    oracle: {waypoints: [[10.643, 33.532], [22.125, 38.375], [24.375, 38.125], [33.375, 34.125], [40.375, 26.875], [40.399, 20.986]], planned_length: 40.5412, driven_length: 40.0072, optimal_time: 13.3357, step_limit: 81, oracle_steps: 58, min_clearance: 2.1018, buffer: 1.0}
    metrics: {closest_obstacle: 2.0745, average_visibility: 6.4435, dispersion: 1.7073, characteristic_dimension: 9.0912, tortuosity: 1.2554, score: 0.3676}
  - name: cup_mover-hard-009
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [39.568, 20.103], heading: 2.764}
    target: {center: [5.786, 18.052], radius: 2.0}
    obstacles:
      - {center: [19.531, 25.805], radius: 1.5}
      - {center: [21.029, 25.896], radius: 1.5}
      - {center: [22.526, 25.986], radius: 1.5}
      - {center: [24.023, 26.077], radius: 1.5}
      - {center: [25.52, 26.168], radius: 1.5}
      - {center: [27.018, 26.259], radius: 1.5}
      - {center: [20.319, 12.829], radius: 1.5}
      - {center: [21.816, 12.919], radius: 1.5}
      - {center: [23.313, 13.01], radius: 1.5}
      - {center: [24.811, 13.101], radius: 1.5}
      - {center: [26.308, 13.192], radius: 1.5}
      - {center: [27.805, 13.283], radius: 1.5}
      - {center: [18.034, 25.714], radius: 1.5}
      - {center: [18.122, 24.272], radius: 1.5}
      - {center: [18.209, 22.83], radius: 1.5}
      - {center: [18.297, 21.388], radius: 1.5}
      - {center: [18.384, 19.947], radius: 1.5}
      - {center: [18.472, 18.505], radius: 1.5}
      - {center: [18.559, 17.063], radius: 1.5}
      - {center: [18.647, 15.621], radius: 1.5}
      - {center: [18.734, 14.18], radius: 1.5}
      - {center: [18.822, 12.738], radius: 1.5}
      - {center: [30.805, 13.384], radius: 2.5, velocity: [-0.036, 0.599]}
    oracle: {waypoints: [[39.568, 20.103], [29.875, 9.625], [27.625, 9.125], [17.875, 8.625], [16.125, 9.625], [5.786, 18.052]], planned_length: 41.6954, driven_length: 41.4063, optimal_time: 13.8021, step_limit: 83, oracle_steps: 47, min_clearance: 2.2018, buffer: 1.0}
    metrics: {closest_obstacle: 2.1149, average_visibility: 6.4151, dispersion: 1.869, characteristic_dimension: 9.1354, tortuosity: 1.232, score: 0.3672}
  - name: cup_mover-hard-010
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [41.028, 28.049], heading: 2.894}
    target: {center: [7.458, 24.105], radius: 2.0}
    obstacles:
      - {center: [21.563, 33.389], radius: 1.5}
      - {center: [23.052, 33.564], radius: 1.5}
      - {center: [24.542, 33.739], radius: 1.5}
      - {center: [26.032, 33.914], radius: 1.5}
      - {center: [27.522, 34.089], radius: 1.5}
      - {center: [29.011, 34.264], radius: 1.5}
      - {center: [23.08, 20.478], radius: 1.5}
      - {center: [24.57, 20.653], radius: 1.5}
      - {center: [26.059, 20.828], radius: 1.5}
      - {center: [27.549, 21.003], radius: 1.5}
      - {center: [29.039, 21.178], radius: 1.5}
      - {center: [30.529, 21.353], radius: 1.5}
      - {center: [20.073, 33.214], radius: 1.5}
      - {center: [20.241, 31.78], radius: 1.5}
      - {center: [20.41, 30.345], radius: 1.5}
      - {center: [20.579, 28.91], radius: 1.5}
      - {center: [20.747, 27.476], radius: 1.5}
      - {center: [20.916, 26.041], radius: 1.5}
      - {center: [21.084, 24.607], radius: 1.5}
      - {center: [21.253, 23.172], radius: 1.5}
      - {center: [21.421, 21.738], radius: 1.5}
      - {center: [21.59, 20.303], radius: 1.5}
      - {center: [33.718, 19.921], radius: 2.5, velocity: [-0.07, 0.596]}
    oracle: {waypoints: [[41.028, 28.049], [32.875, 17.875], [30.375, 17.125], [20.875, 16.125], [18.875, 17.125], [7.458, 24.105]], planned_length: 40.818, driven_length: 40.4084, optimal_time: 13.4695, step_limit: 81, oracle_steps: 53, min_clearance: 2.1208, buffer: 1.0}
    metrics: {closest_obstacle: 2.0573, average_visibility: 6.4144, dispersion: 1.8061, characteristic_dimension: 9.0707, tortuosity: 1.2076, score: 0.3656}
  - name: cup_mover-hard-011
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [11.848, 14.889], heading: 1.016}
    target: {center: [38.744, 29.436], radius: 2.0}
    obstacles:
      - {center: [30.579, 18.881], radius: 1.5}
      - {center: [29.26, 18.167], radius: 1.5}
      - {center: [27.94, 17.454], radius: 1.5}
      - {center: [26.621, 16.74], radius: 1.5}
      - {center: [25.302, 16.026], radius: 1.5}
      - {center: [23.982, 15.313], radius: 1.5}
      - {center: [24.394, 30.315], radius: 1.5}
      - {center: [23.075, 29.602], radius: 1.5}
      - {center: [21.756, 28.888], radius: 1.5}
      - {center: [20.436, 28.175], radius: 1.5}
      - {center: [19.117, 27.461], radius: 1.5}
      - {center: [17.798, 26.747], radius: 1.5}
      - {center: [31.899, 19.595], radius: 1.5}
      - {center: [31.211, 20.865], radius: 1.5}
      - {center: [30.524, 22.136], radius: 1.5}
      - {center: [29.837, 23.406], radius: 1.5}
      - {center: [29.15, 24.677], radius: 1.5}
      - {center: [28.463, 25.947], radius: 1.5}
      - {center: [27.775, 27.218], radius: 1.5}
      - {center: [27.088, 28.488], radius: 1.5}
      - {center: [26.401, 29.759], radius: 1.5}
      - {center: [25.714, 31.029], radius: 1.5}
      - {center: [15.699, 24.321], radius: 2.5, velocity: [0.285, -0.528]}
    oracle: {waypoints: [[11.848, 14.889], [23.875, 11.125], [25.875, 11.625], [34.375, 16.375], [38.625, 20.875], [38.744, 29.436]], planned_length: 39.1525, driven_length: 38.5432, optimal_time: 12.8477, step_limit: 78, oracle_steps: 42, min_clearance: 2.1589, buffer: 1.0}
    metrics: {closest_obstacle: 2.5124, average_visibility: 6.5366, dispersion: 1.9114, characteristic_dimension: 9.5124, tortuosity: 1.2804, score: 0.3496}
  - name: cup_mover-hard-012
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [37.845, 36.059], heading: -2.092}
    target: {center: [12.323, 16.143], radius: 2.0}
    obstacles:
      - {center: [19.217, 31.296], radius: 1.5}
      - {center: [20.399, 32.219], radius: 1.5}
      - {center: [21.582, 33.142], radius: 1.5}
      - {center: [22.764, 34.064], radius: 1.5}
      - {center: [23.947, 34.987], radius: 1.5}
      - {center: [25.129, 35.91], radius: 1.5}
      - {center: [27.214, 21.047], radius: 1.5}
      - {center: [28.397, 21.97], radius: 1.5}
      - {center: [29.579, 22.893], radius: 1.5}
      - {center: [30.762, 23.816], radius: 1.5}
      - {center: [31.944, 24.738], radius: 1.5}
      - {center: [33.127, 25.661], radius: 1.5}
      - {center: [18.034, 30.373], radius: 1.5}
      - {center: [18.923, 29.235], radius: 1.5}
      - {center: [19.811, 28.096], radius: 1.5}
      - {center: [20.7, 26.957], radius: 1.5}
      - {center: [21.589, 25.818], radius: 1.5}
      - {center: [22.477, 24.679], radius: 1.5}
      - {center: [23.366, 23.541], radius: 1.5}
      - {center: [24.254, 22.402], radius: 1.5}
      - {center: [25.143, 21.263], radius: 1.5}
      - {center: [26.032, 20.124], radius: 1.5}
      - {center: [37.571, 24.843], radius: 2.5, velocity: [-0.369, 0.473]}
    oracle: {waypoints: [[37.845, 36.059], [37.125, 24.375], [35.875, 22.625], [27.625, 16.125], [26.125, 16.125], [25.875, 16.125], [12.323, 16.143]], planned_length: 39.6617, driven_length: 38.8793, optimal_time: 12.9598, step_limit: 78, oracle_steps: 60, min_clearance: 2.1342, buffer: 1.0}
    metrics: {closest_obstacle: 2.0911, average_visibility: 6.4055, dispersion: 1.8375, characteristic_dimension: 9.1007, tortuosity: 1.2251, score: 0.3673}
  - name: cup_mover-hard-013
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [18.236, 7.639], heading: 1.881}
    target: {center: [23.509, 39.925], radius: 2.0}
    obstacles:
      - {center: [27.4, 26.215], radius: 1.5}
      - {center: [27.158, 24.735], radius: 1.5}
      - {center: [26.916, 23.254], radius: 1.5}
      - {center: [26.675, 21.774], radius: 1.5}
      - {center: [26.433, 20.294], radius: 1.5}
      - {center: [26.191, 18.813], radius: 1.5}
      - {center: [14.57, 28.31], radius: 1.5}
      - {center: [14.328, 26.83], radius: 1.5}
      - {center: [14.086, 25.35], radius: 1.5}
      - {center: [13.845, 23.869], radius: 1.5}
      - {center: [13.603, 22.389], radius: 1.5}
      - {center: [13.361, 20.909], radius: 1.5}
      - {center: [27.642, 27.695], radius: 1.5}
      - {center: [26.216, 27.928], radius: 1.5}
      - {center: [24.791, 28.161], radius: 1.5}
      - {center: [23.365, 28.394], radius: 1.5}
      - {center: [21.94, 28.627], radius: 1.5}
      - {center: [20.514, 28.86], radius: 1.5}
      - {center: [19.088, 29.092], radius: 1.5}
      - {center: [17.663, 29.325], radius: 1.5}
      - {center: [16.237, 29.558], radius: 1.5}
      - {center: [14.812, 29.791], radius: 1.5}
      - {center: [13.084, 17.914], radius: 2.5, velocity: [0.592, -0.097]}
    oracle: {waypoints: [[18.236, 7.639], [29.375, 16.125], [30.375, 18.375], [31.875, 27.875], [31.125, 29.875], [23.509, 39.925]], planned_length: 40.8289, driven_length: 40.6546, optimal_time: 13.5515, step_limit: 82, oracle_steps: 44, min_clearance: 2.2751, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5313, dispersion: 1.503, characteristic_dimension: 9.5027, tortuosity: 1.2481, score: 0.3361}
  - name: cup_mover-hard-014
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 76
    start: {position: [19.521, 39.297], heading: -0.647}
    target: {center: [32.96, 10.673], radius: 2.0}
    obstacles:
      - {center: [19.636, 20.258], radius: 1.5}
      - {center: [18.998, 21.616], radius: 1.5}
      - {center: [18.361, 22.974], radius: 1.5}
      - {center: [17.723, 24.332], radius: 1.5}
      - {center: [17.086, 25.69], radius: 1.5}
      - {center: [16.448, 27.047], radius: 1.5}
      - {center: [31.403, 25.784], radius: 1.5}
      - {center: [30.766, 27.141], radius: 1.5}
      - {center: [30.128, 28.499], radius: 1.5}
      - {center: [29.491, 29.857], radius: 1.5}
      - {center: [28.853, 31.215], radius: 1.5}
      - {center: [28.216, 32.572], radius: 1.5}
      - {center: [20.273, 18.901], radius: 1.5}
      - {center: [21.581, 19.515], radius: 1.5}
      - {center: [22.888, 20.128], radius: 1.5}
      - {center: [24.196, 20.742], radius: 1.5}
      - {center: [25.503, 21.356], radius: 1.5}
      - {center: [26.811, 21.97], radius: 1.5}
      - {center: [28.118, 22.584], radius: 1.5}
      - {center: [29.426, 23.198], radius: 1.5}
      - {center: [30.733, 23.812], radius: 1.5}
      - {center: [32.041, 24.426], radius: 1.5}
      - {center: [13.918, 29.174], radius: 2.5, velocity: [0.543, 0.255]}
    oracle: {waypoints: [[19.521, 39.297], [30.375, 36.125], [32.875, 33.625], [36.125, 25.125], [36.125, 23.375], [32.96, 10.673]], planned_length: 38.7841, driven_length: 37.9007, optimal_time: 12.6336, step_limit: 76, oracle_steps: 39, min_clearance: 2.2437, buffer: 1.0}
    metrics: {closest_obstacle: 2.5162, average_visibility: 6.5467, dispersion: 1.5541, characteristic_dimension: 9.5322, tortuosity: 1.2265, score: 0.333}
  - name: cup_mover-hard-015
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 77
    start: {position: [21.342, 39.778], heading: -1.789}
    target: {center: [16.715, 8.444], radius: 2.0}
    obstacles:
      - {center: [12.742, 22.103], radius: 1.5}
      - {center: [12.953, 23.532], radius: 1.5}
      - {center: [13.164, 24.961], radius: 1.5}
      - {center: [13.375, 26.39], radius: 1.5}
      - {center: [13.586, 27.819], radius: 1.5}
      - {center: [13.797, 29.248], radius: 1.5}
      - {center: [14.008, 30.677], radius: 1.5}
      - {center: [14.219, 32.106], radius: 1.5}
      - {center: [14.43, 33.535], radius: 1.5}
      - {center: [22.635, 20.642], radius: 1.5}
      - {center: [22.846, 22.071], radius: 1.5}
      - {center: [23.057, 23.5], radius: 1.5}
      - {center: [23.268, 24.929], radius: 1.5}
      - {center: [23.479, 26.358], radius: 1.5}
      - {center: [23.69, 27.787], radius: 1.5}
      - {center: [23.901, 29.216], radius: 1.5}
      - {center: [24.112, 30.645], radius: 1.5}
      - {center: [24.323, 32.074], radius: 1.5}
      - {center: [12.531, 20.674], radius: 1.5}
      - {center: [13.944, 20.466], radius: 1.5}
      - {center: [15.358, 20.257], radius: 1.5}
      - {center: [16.771, 20.048], radius: 1.5}
      - {center: [18.184, 19.84], radius: 1.5}
      - {center: [19.597, 19.631], radius: 1.5}
      - {center: [21.011, 19.422], radius: 1.5}
      - {center: [22.424, 19.214], radius: 1.5}
      - {center: [12.916, 36.791], radius: 2.5, velocity: [0.692, -0.102]}
    oracle: {waypoints: [[21.342, 39.778], [27.625, 34.625], [28.375, 32.875], [28.375, 30.875], [26.375, 17.875], [25.375, 16.375], [16.715, 8.444]], planned_length: 38.7284, driven_length: 38.2854, optimal_time: 12.7618, step_limit: 77, oracle_steps: 41, min_clearance: 2.3169, buffer: 1.0}
    metrics: {closest_obstacle: 2.5303, average_visibility: 6.3701, dispersion: 2.0256, characteristic_dimension: 9.5407, tortuosity: 1.2227, score: 0.3487}
  - name: cup_mover-hard-016
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [11.329, 34.394], heading: -0.395}
    target: {center: [37.271, 17.382], radius: 2.0}
    obstacles:
      - {center: [20.848, 17.058], radius: 1.5}
      - {center: [19.802, 17.743], radius: 1.5}
      - {center: [18.757, 18.429], radius: 1.5}
      - {center: [17.712, 19.114], radius: 1.5}
      - {center: [30.17, 31.274], radius: 1.5}
      - {center: [29.125, 31.959], radius: 1.5}
      - {center: [28.08, 32.645], radius: 1.5}
      - {center: [27.034, 33.33], radius: 1.5}
      - {center: [21.893, 16.372], radius: 1.5}
      - {center: [22.67, 17.557], radius: 1.5}
      - {center: [23.447, 18.742], radius: 1.5}
      - {center: [24.223, 19.926], radius: 1.5}
      - {center: [25.0, 21.111], radius: 1.5}
      - {center: [25.777, 22.296], radius: 1.5}
      - {center: [26.554, 23.48], radius: 1.5}
      - {center: [27.331, 24.665], radius: 1.5}
      - {center: [28.108, 25.85], radius: 1.5}
      - {center: [28.885, 27.034], radius: 1.5}
      - {center: [29.662, 28.219], radius: 1.5}
      - {center: [30.439, 29.404], radius: 1.5}
      - {center: [31.215, 30.588], radius: 1.5}
      - {center: [15.866, 21.771], radius: 2.5, velocity: [0.219, 0.334]}
    oracle: {waypoints: [[11.329, 34.394], [26.875, 37.375], [28.125, 37.375], [33.375, 34.125], [37.375, 30.125], [37.271, 17.382]], planned_length: 41.6541, driven_length: 41.1389, optimal_time: 13.713, step_limit: 83, oracle_steps: 43, min_clearance: 2.2819, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.6885, dispersion: 1.2619, characteristic_dimension: 9.5288, tortuosity: 1.3427, score: 0.3363}
  - name: cup_mover-hard-017
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [22.892, 7.072], heading: 2.096}
    target: {center: [19.295, 38.619], radius: 2.0}
    obstacles:
      - {center: [30.282, 25.861], radius: 1.5}
      - {center: [30.424, 24.619], radius: 1.5}
      - {center: [30.566, 23.377], radius: 1.5}
      - {center: [30.707, 22.135], radius: 1.5}
      - {center: [13.392, 23.935], radius: 1.5}
      - {center: [13.534, 22.693], radius: 1.5}
      - {center: [13.675, 21.451], radius: 1.5}
      - {center: [13.817, 20.209], radius: 1.5}
      - {center: [30.141, 27.103], radius: 1.5}
      - {center: [28.733, 26.943], radius: 1.5}
      - {center: [27.326, 26.782], radius: 1.5}
      - {center: [25.918, 26.622], radius: 1.5}
      - {center: [24.511, 26.461], radius: 1.5}
      - {center: [23.103, 26.301], radius: 1.5}
      - {center: [21.696, 26.14], radius: 1.5}
      - {center: [20.288, 25.98], radius: 1.5}
      - {center: [18.88, 25.819], radius: 1.5}
      - {center: [17.473, 25.659], radius: 1.5}
      - {center: [16.065, 25.498], radius: 1.5}
      - {center: [14.658, 25.338], radius: 1.5}
      - {center: [13.25, 25.177], radius: 1.5}
      - {center: [13.047, 17.102], radius: 2.5, velocity: [0.397, 0.045]}
    oracle: {waypoints: [[22.892, 7.072], [10.375, 17.875], [9.625, 20.125], [9.125, 26.125], [10.375, 28.125], [19.295, 38.619]], planned_length: 41.058, driven_length: 40.2296, optimal_time: 13.4099, step_limit: 81, oracle_steps: 53, min_clearance: 2.0156, buffer: 1.0}
    metrics: {closest_obstacle: 1.9649, average_visibility: 6.5019, dispersion: 1.5783, characteristic_dimension: 8.9972, tortuosity: 1.2931, score: 0.3731}
  - name: cup_mover-hard-018
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [39.057, 16.342], heading: 2.283}
    target: {center: [10.86, 33.756], radius: 2.0}
    obstacles:
      - {center: [26.064, 33.482], radius: 1.5}
      - {center: [27.127, 32.825], radius: 1.5}
      - {center: [28.191, 32.169], radius: 1.5}
      - {center: [29.254, 31.512], radius: 1.5}
      - {center: [17.131, 19.018], radius: 1.5}
      - {center: [18.195, 18.361], radius: 1.5}
      - {center: [19.258, 17.705], radius: 1.5}
      - {center: [20.322, 17.048], radius: 1.5}
      - {center: [25.0, 34.139], radius: 1.5}
      - {center: [24.256, 32.934], radius: 1.5}
      - {center: [23.512, 31.728], radius: 1.5}
      - {center: [22.767, 30.523], radius: 1.5}
      - {center: [22.023, 29.318], radius: 1.5}
      - {center: [21.278, 28.112], radius: 1.5}
      - {center: [20.534, 26.907], radius: 1.5}
      - {center: [19.79, 25.702], radius: 1.5}
      - {center: [19.045, 24.496], radius: 1.5}
      - {center: [18.301, 23.291], radius: 1.5}
      - {center: [17.556, 22.086], radius: 1.5}
      - {center: [16.812, 20.88], radius: 1.5}
      - {center: [16.068, 19.675], radius: 1.5}
      - {center: [23.51, 16.501], radius: 2.5, velocity: [0.21, 0.34]}
    oracle: {waypoints: [[39.057, 16.342], [32.875, 33.625], [31.375, 35.125], [26.125, 38.125], [24.875, 38.375], [10.86, 33.756]], planned_length: 42.5547, driven_length: 41.6187, optimal_time: 13.8729, step_limit: 84, oracle_steps: 43, min_clearance: 2.2612, buffer: 1.0}
    metrics: {closest_obstacle: 2.5205, average_visibility: 6.6601, dispersion: 1.2558, characteristic_dimension: 9.5397, tortuosity: 1.2841, score: 0.3293}
  - name: cup_mover-hard-019
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [33.906, 38.762], heading: -1.892}
    target: {center: [14.133, 11.238], radius: 2.0}
    obstacles:
      - {center: [14.457, 28.602], radius: 1.5}
      - {center: [15.187, 29.617], radius: 1.5}
      - {center: [15.916, 30.632], radius: 1.5}
      - {center: [16.645, 31.648], radius: 1.5}
      - {center: [28.264, 18.683], radius: 1.5}
      - {center: [28.993, 19.699], radius: 1.5}
      - {center: [29.722, 20.714], radius: 1.5}
      - {center: [30.452, 21.729], radius: 1.5}
      - {center: [13.728, 27.587], radius: 1.5}
      - {center: [14.878, 26.76], radius: 1.5}
      - {center: [16.029, 25.934], radius: 1.5}
      - {center: [17.18, 25.107], radius: 1.5}
      - {center: [18.33, 24.281], radius: 1.5}
      - {center: [19.481, 23.454], radius: 1.5}
      - {center: [20.631, 22.628], radius: 1.5}
      - {center: [21.782, 21.801], radius: 1.5}
      - {center: [22.932, 20.974], radius: 1.5}
      - {center: [24.083, 20.148], radius: 1.5}
      - {center: [25.233, 19.321], radius: 1.5}
      - {center: [26.384, 18.495], radius: 1.5}
      - {center: [27.534, 17.668], radius: 1.5}
      - {center: [19.174, 33.525], radius: 2.5, velocity: [0.325, -0.233]}
    oracle: {waypoints: [[33.906, 38.762], [34.625, 21.125], [33.375, 18.625], [29.875, 14.125], [17.875, 11.125], [14.133, 11.238]], planned_length: 42.2606, driven_length: 41.6577, optimal_time: 13.8859, step_limit: 84, oracle_steps: 43, min_clearance: 2.3393, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.6738, dispersion: 1.193, characteristic_dimension: 9.5118, tortuosity: 1.247, score: 0.3239}
  - name: cup_mover-hard-020
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [20.338, 9.308], heading: 1.012}
    target: {center: [30.967, 40.241], radius: 2.0}
    obstacles:
      - {center: [32.494, 24.734], radius: 1.5}
      - {center: [32.007, 23.316], radius: 1.5}
      - {center: [31.519, 21.897], radius: 1.5}
      - {center: [31.032, 20.478], radius: 1.5}
      - {center: [30.544, 19.06], radius: 1.5}
      - {center: [30.057, 17.641], radius: 1.5}
      - {center: [20.2, 28.959], radius: 1.5}
      - {center: [19.712, 27.54], radius: 1.5}
      - {center: [19.225, 26.122], radius: 1.5}
      - {center: [18.738, 24.703], radius: 1.5}
      - {center: [18.25, 23.285], radius: 1.5}
      - {center: [17.763, 21.866], radius: 1.5}
      - {center: [32.982, 26.153], radius: 1.5}
      - {center: [31.616, 26.622], radius: 1.5}
      - {center: [30.25, 27.092], radius: 1.5}
      - {center: [28.884, 27.561], radius: 1.5}
      - {center: [27.518, 28.03], radius: 1.5}
      - {center: [26.152, 28.5], radius: 1.5}
      - {center: [24.785, 28.969], radius: 1.5}
      - {center: [23.419, 29.439], radius: 1.5}
      - {center: [22.053, 29.908], radius: 1.5}
      - {center: [20.687, 30.377], radius: 1.5}
      - {center: [14.605, 19.779], radius: 2.5, velocity: [0.567, -0.195]}
    oracle: {waypoints: [[20.338, 9.308], [13.875, 20.375], [13.625, 22.625], [17.125, 32.375], [18.625, 34.125], [30.967, 40.241]], planned_length: 41.5181, driven_length: 41.0745, optimal_time: 13.6915, step_limit: 83, oracle_steps: 57, min_clearance: 2.1054, buffer: 1.0}
    metrics: {closest_obstacle: 2.0967, average_visibility: 6.422, dispersion: 1.8571, characteristic_dimension: 9.0967, tortuosity: 1.2693, score: 0.3728}
  - name: cup_mover-hard-021
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [6.995, 26.903], heading: -0.05}
    target: {center: [39.745, 23.058], radius: 2.0}
    obstacles:
      - {center: [24.45, 16.036], radius: 1.5}
      - {center: [23.208, 16.182], radius: 1.5}
      - {center: [21.967, 16.328], radius: 1.5}
      - {center: [20.725, 16.473], radius: 1.5}
      - {center: [26.432, 32.92], radius: 1.5}
      - {center: [25.19, 33.066], radius: 1.5}
      - {center: [23.949, 33.212], radius: 1.5}
      - {center: [22.707, 33.357], radius: 1.5}
      - {center: [25.691, 15.89], radius: 1.5}
      - {center: [25.856, 17.297], radius: 1.5}
      - {center: [26.021, 18.704], radius: 1.5}
      - {center: [26.187, 20.111], radius: 1.5}
      - {center: [26.352, 21.518], radius: 1.5}
      - {center: [26.517, 22.925], radius: 1.5}
      - {center: [26.682, 24.332], radius: 1.5}
      - {center: [26.847, 25.739], radius: 1.5}
      - {center: [27.013, 27.146], radius: 1.5}
      - {center: [27.178, 28.553], radius: 1.5}
      - {center: [27.343, 29.96], radius: 1.5}
      - {center: [27.508, 31.367], radius: 1.5}
      - {center: [27.673, 32.774], radius: 1.5}
      - {center: [19.575, 32.402], radius: 2.5, velocity: [-0.047, -0.397]}
    oracle: {waypoints: [[6.995, 26.903], [17.875, 13.625], [19.125, 12.625], [25.375, 11.875], [26.875, 11.875], [28.125, 12.625], [39.745, 23.058]], planned_length: 43.636, driven_length: 43.5142, optimal_time: 14.5047, step_limit: 88, oracle_steps: 46, min_clearance: 2.1752, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.6577, dispersion: 1.25, characteristic_dimension: 9.516, tortuosity: 1.3233, score: 0.3349}
  - name: cup_mover-hard-022
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [8.258, 26.333], heading: -0.31}
    target: {center: [40.976, 31.527], radius: 2.0}
    obstacles:
      - {center: [27.592, 23.47], radius: 1.5}
      - {center: [26.165, 23.244], radius: 1.5}
      - {center: [24.739, 23.017], radius: 1.5}
      - {center: [23.312, 22.791], radius: 1.5}
      - {center: [21.886, 22.564], radius: 1.5}
      - {center: [20.459, 22.338], radius: 1.5}
      - {center: [19.032, 22.112], radius: 1.5}
      - {center: [17.606, 21.885], radius: 1.5}
      - {center: [16.179, 21.659], radius: 1.5}
      - {center: [26.024, 33.347], radius: 1.5}
      - {center: [24.598, 33.12], radius: 1.5}
      - {center: [23.171, 32.894], radius: 1.5}
      - {center: [21.745, 32.667], radius: 1.5}
      - {center: [20.318, 32.441], radius: 1.5}
      - {center: [18.891, 32.214], radius: 1.5}
      - {center: [17.465, 31.988], radius: 1.5}
      - {center: [16.038, 31.761], radius: 1.5}
      - {center: [14.612, 31.535], radius: 1.5}
      - {center: [29.019, 23.697], radius: 1.5}
      - {center: [28.795, 25.108], radius: 1.5}
      - {center: [28.571, 26.519], radius: 1.5}
      - {center: [28.347, 27.929], radius: 1.5}
      - {center: [28.123, 29.34], radius: 1.5}
      - {center: [27.899, 30.751], radius: 1.5}
      - {center: [27.675, 32.162], radius: 1.5}
      - {center: [27.451, 33.573], radius: 1.5}
      - {center: [10.96, 35.404], radius: 2.5, velocity: [0.11, -0.691]}
    oracle: {waypoints: [[8.258, 26.333], [11.125, 33.875], [12.875, 35.375], [27.375, 37.625], [29.125, 37.375], [40.976, 31.527]], planned_length: 40.0301, driven_length: 39.0099, optimal_time: 13.0033, step_limit: 79, oracle_steps: 69, min_clearance: 1.5944, buffer: 1.0}
    metrics: {closest_obstacle: 2.0306, average_visibility: 6.3286, dispersion: 2.0, characteristic_dimension: 9.0307, tortuosity: 1.2084, score: 0.3747}
  - name: cup_mover-hard-023
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 77
    start: {position: [41.153, 29.892], heading: -2.626}
    target: {center: [8.945, 21.939], radius: 2.0}
    obstacles:
      - {center: [20.991, 31.558], radius: 1.5}
      - {center: [22.393, 31.904], radius: 1.5}
      - {center: [23.796, 32.251], radius: 1.5}
      - {center: [25.198, 32.597], radius: 1.5}
      - {center: [26.6, 32.943], radius: 1.5}
      - {center: [28.003, 33.289], radius: 1.5}
      - {center: [29.405, 33.636], radius: 1.5}
      - {center: [30.807, 33.982], radius: 1.5}
      - {center: [32.21, 34.328], radius: 1.5}
      - {center: [23.388, 21.85], radius: 1.5}
      - {center: [24.79, 22.196], radius: 1.5}
      - {center: [26.193, 22.542], radius: 1.5}
      - {center: [27.595, 22.888], radius: 1.5}
      - {center: [28.997, 23.235], radius: 1.5}
      - {center: [30.4, 23.581], radius: 1.5}
      - {center: [31.802, 23.927], radius: 1.5}
      - {center: [33.204, 24.273], radius: 1.5}
      - {center: [34.607, 24.62], radius: 1.5}
      - {center: [19.589, 31.212], radius: 1.5}
      - {center: [19.931, 29.825], radius: 1.5}
      - {center: [20.274, 28.438], radius: 1.5}
      - {center: [20.616, 27.051], radius: 1.5}
      - {center: [20.958, 25.664], radius: 1.5}
      - {center: [21.301, 24.277], radius: 1.5}
      - {center: [21.643, 22.89], radius: 1.5}
      - {center: [21.986, 21.503], radius: 1.5}
      - {center: [34.665, 36.897], radius: 2.5, velocity: [0.168, -0.68]}
    oracle: {waypoints: [[41.153, 29.892], [38.125, 22.375], [36.875, 21.125], [32.875, 19.875], [21.875, 17.375], [19.875, 17.875], [8.945, 21.939]], planned_length: 39.0656, driven_length: 38.4032, optimal_time: 12.8011, step_limit: 77, oracle_steps: 40, min_clearance: 2.3318, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.3875, dispersion: 1.7342, characteristic_dimension: 9.5241, tortuosity: 1.1775, score: 0.336}
  - name: cup_mover-hard-024
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [15.836, 13.178], heading: 0.505}
    target: {center: [35.686, 36.601], radius: 2.0}
    obstacles:
      - {center: [31.676, 20.732], radius: 1.5}
      - {center: [30.706, 19.588], radius: 1.5}
      - {center: [29.737, 18.443], radius: 1.5}
      - {center: [28.767, 17.299], radius: 1.5}
      - {center: [27.797, 16.154], radius: 1.5}
      - {center: [26.827, 15.01], radius: 1.5}
      - {center: [21.758, 29.137], radius: 1.5}
      - {center: [20.789, 27.992], radius: 1.5}
      - {center: [19.819, 26.848], radius: 1.5}
      - {center: [18.849, 25.703], radius: 1.5}
      - {center: [17.879, 24.559], radius: 1.5}
      - {center: [16.909, 23.415], radius: 1.5}
      - {center: [32.646, 21.876], radius: 1.5}
      - {center: [31.544, 22.81], radius: 1.5}
      - {center: [30.442, 23.744], radius: 1.5}
      - {center: [29.34, 24.678], radius: 1.5}
      - {center: [28.238, 25.612], radius: 1.5}
      - {center: [27.136, 26.545], radius: 1.5}
      - {center: [26.034, 27.479], radius: 1.5}
      - {center: [24.932, 28.413], radius: 1.5}
      - {center: [23.83, 29.347], radius: 1.5}
      - {center: [22.728, 30.281], radius: 1.5}
      - {center: [26.892, 11.023], radius: 2.5, velocity: [-0.458, 0.388]}
    oracle: {waypoints: [[15.836, 13.178], [12.875, 22.875], [12.875, 24.625], [14.375, 26.875], [19.875, 33.125], [24.125, 36.625], [35.686, 36.601]], planned_length: 39.9853, driven_length: 39.6156, optimal_time: 13.2052, step_limit: 80, oracle_steps: 43, min_clearance: 2.227, buffer: 1.0}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.5538, dispersion: 1.4907, characteristic_dimension: 9.5228, tortuosity: 1.3023, score: 0.3411}
  - name: cup_mover-hard-025
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [13.554, 37.626], heading: -0.561}
    target: {center: [35.57, 12.708], radius: 2.0}
    obstacles:
      - {center: [22.033, 19.121], radius: 1.5}
      - {center: [21.077, 20.204], radius: 1.5}
      - {center: [20.121, 21.286], radius: 1.5}
      - {center: [19.164, 22.369], radius: 1.5}
      - {center: [18.208, 23.451], radius: 1.5}
      - {center: [17.251, 24.534], radius: 1.5}
      - {center: [16.295, 25.616], radius: 1.5}
      - {center: [15.339, 26.698], radius: 1.5}
      - {center: [14.382, 27.781], radius: 1.5}
      - {center: [29.527, 25.743], radius: 1.5}
      - {center: [28.571, 26.825], radius: 1.5}
      - {center: [27.615, 27.907], radius: 1.5}
      - {center: [26.658, 28.99], radius: 1.5}
      - {center: [25.702, 30.072], radius: 1.5}
      - {center: [24.745, 31.155], radius: 1.5}
      - {center: [23.789, 32.237], radius: 1.5}
      - {center: [22.833, 33.32], radius: 1.5}
      - {center: [21.876, 34.402], radius: 1.5}
      - {center: [22.99, 18.039], radius: 1.5}
      - {center: [24.06, 18.985], radius: 1.5}
      - {center: [25.131, 19.931], radius: 1.5}
      - {center: [26.202, 20.877], radius: 1.5}
      - {center: [27.272, 21.822], radius: 1.5}
      - {center: [28.343, 22.768], radius: 1.5}
      - {center: [29.413, 23.714], radius: 1.5}
      - {center: [30.484, 24.66], radius: 1.5}
      - {center: [24.018, 40.298], radius: 2.5, velocity: [-0.525, -0.463]}
    oracle: {waypoints: [[13.554, 37.626], [22.125, 38.625], [24.125, 37.875], [35.625, 25.375], [35.57, 12.708]], planned_length: 40.4174, driven_length: 39.9457, optimal_time: 13.3152, step_limit: 80, oracle_steps: 70, min_clearance: 1.7402, buffer: 1.0}
    metrics: {closest_obstacle: 2.1703, average_visibility: 6.3817, dispersion: 2.0245, characteristic_dimension: 9.1742, tortuosity: 1.2155, score: 0.3671}
  - name: cup_mover-hard-026
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [13.456, 12.505], heading: 1.235}
    target: {center: [34.259, 36.593], radius: 2.0}
    obstacles:
      - {center: [29.291, 20.574], radius: 1.5}
      - {center: [28.311, 19.439], radius: 1.5}
      - {center: [27.331, 18.303], radius: 1.5}
      - {center: [26.35, 17.168], radius: 1.5}
      - {center: [25.37, 16.033], radius: 1.5}
      - {center: [24.389, 14.898], radius: 1.5}
      - {center: [19.452, 29.071], radius: 1.5}
      - {center: [18.472, 27.935], radius: 1.5}
      - {center: [17.492, 26.8], radius: 1.5}
      - {center: [16.511, 25.665], radius: 1.5}
      - {center: [15.531, 24.53], radius: 1.5}
      - {center: [14.55, 23.394], radius: 1.5}
      - {center: [30.272, 21.709], radius: 1.5}
      - {center: [29.179, 22.653], radius: 1.5}
      - {center: [28.085, 23.597], radius: 1.5}
      - {center: [26.992, 24.542], radius: 1.5}
      - {center: [25.899, 25.486], radius: 1.5}
      - {center: [24.806, 26.43], radius: 1.5}
      - {center: [23.712, 27.374], radius: 1.5}
      - {center: [22.619, 28.318], radius: 1.5}
      - {center: [21.526, 29.262], radius: 1.5}
      - {center: [20.433, 30.206], radius: 1.5}
      - {center: [11.382, 22.166], radius: 2.5, velocity: [0.454, -0.392]}
    oracle: {waypoints: [[13.456, 12.505], [24.125, 10.875], [25.625, 10.875], [27.125, 11.875], [34.375, 20.125], [34.259, 36.593]], planned_length: 41.5469, driven_length: 41.2221, optimal_time: 13.7407, step_limit: 83, oracle_steps: 45, min_clearance: 2.2188, buffer: 1.0}
    metrics: {closest_obstacle: 2.5167, average_visibility: 6.5337, dispersion: 1.5238, characteristic_dimension: 9.5271, tortuosity: 1.3054, score: 0.3426}
  - name: cup_mover-hard-027
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [44.182, 21.204], heading: -2.761}
    target: {center: [11.527, 21.679], radius: 2.0}
    obstacles:
      - {center: [25.39, 27.517], radius: 1.5}
      - {center: [26.834, 27.496], radius: 1.5}
      - {center: [28.278, 27.475], radius: 1.5}
      - {center: [29.723, 27.454], radius: 1.5}
      - {center: [31.167, 27.433], radius: 1.5}
      - {center: [32.611, 27.412], radius: 1.5}
      - {center: [34.055, 27.391], radius: 1.5}
      - {center: [35.5, 27.37], radius: 1.5}
      - {center: [36.944, 27.349], radius: 1.5}
      - {center: [25.244, 17.518], radius: 1.5}
      - {center: [26.689, 17.497], radius: 1.5}
      - {center: [28.133, 17.476], radius: 1.5}
      - {center: [29.577, 17.455], radius: 1.5}
      - {center: [31.022, 17.434], radius: 1.5}
      - {center: [32.466, 17.413], radius: 1.5}
      - {center: [33.91, 17.392], radius: 1.5}
      - {center: [35.354, 17.371], radius: 1.5}
      - {center: [36.799, 17.35], radius: 1.5}
      - {center: [23.945, 27.538], radius: 1.5}
      - {center: [23.925, 26.109], radius: 1.5}
      - {center: [23.904, 24.681], radius: 1.5}
      - {center: [23.883, 23.252], radius: 1.5}
      - {center: [23.862, 21.824], radius: 1.5}
      - {center: [23.842, 20.395], radius: 1.5}
      - {center: [23.821, 18.967], radius: 1.5}
      - {center: [23.8, 17.539], radius: 1.5}
      - {center: [39.758, 14.494], radius: 2.5, velocity: [0.01, 0.7]}
    oracle: {waypoints: [[44.182, 21.204], [39.625, 14.375], [38.125, 13.375], [35.375, 13.125], [23.125, 13.375], [21.125, 14.375], [11.527, 21.679]], planned_length: 39.3237, driven_length: 39.0285, optimal_time: 13.0095, step_limit: 79, oracle_steps: 63, min_clearance: 1.8277, buffer: 1.0}
    metrics: {closest_obstacle: 2.0182, average_visibility: 6.3415, dispersion: 2.1635, characteristic_dimension: 8.6553, tortuosity: 1.2041, score: 0.3851}
  - name: cup_mover-hard-028
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 78
    start: {position: [36.793, 34.87], heading: -1.999}
    target: {center: [12.931, 14.2], radius: 2.0}
    obstacles:
      - {center: [20.803, 28.366], radius: 1.5}
      - {center: [21.937, 29.348], radius: 1.5}
      - {center: [23.07, 30.33], radius: 1.5}
      - {center: [24.204, 31.313], radius: 1.5}
      - {center: [25.338, 32.295], radius: 1.5}
      - {center: [26.472, 33.277], radius: 1.5}
      - {center: [29.315, 18.54], radius: 1.5}
      - {center: [30.448, 19.522], radius: 1.5}
      - {center: [31.582, 20.504], radius: 1.5}
      - {center: [32.716, 21.487], radius: 1.5}
      - {center: [33.85, 22.469], radius: 1.5}
      - {center: [34.983, 23.451], radius: 1.5}
      - {center: [19.669, 27.384], radius: 1.5}
      - {center: [20.615, 26.292], radius: 1.5}
      - {center: [21.561, 25.2], radius: 1.5}
      - {center: [22.506, 24.109], radius: 1.5}
      - {center: [23.452, 23.017], radius: 1.5}
      - {center: [24.398, 21.925], radius: 1.5}
      - {center: [25.344, 20.833], radius: 1.5}
      - {center: [26.289, 19.742], radius: 1.5}
      - {center: [27.235, 18.65], radius: 1.5}
      - {center: [28.181, 17.558], radius: 1.5}
      - {center: [26.677, 37.622], radius: 2.5, velocity: [0.393, -0.454]}
    oracle: {waypoints: [[36.793, 34.87], [26.625, 37.375], [24.875, 37.125], [21.125, 34.125], [15.625, 29.125], [12.931, 14.2]], planned_length: 39.6414, driven_length: 38.7202, optimal_time: 12.9067, step_limit: 78, oracle_steps: 64, min_clearance: 2.0458, buffer: 1.0}
    metrics: {closest_obstacle: 2.0692, average_visibility: 6.4117, dispersion: 1.9125, characteristic_dimension: 9.0871, tortuosity: 1.2557, score: 0.374}
  - name: cup_mover-hard-029
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [34.44, 12.793], heading: 2.026}
    target: {center: [13.75, 37.976], radius: 2.0}
    obstacles:
      - {center: [28.171, 33.22], radius: 1.5}
      - {center: [28.964, 32.254], radius: 1.5}
      - {center: [29.758, 31.288], radius: 1.5}
      - {center: [30.551, 30.322], radius: 1.5}
      - {center: [15.036, 22.428], radius: 1.5}
      - {center: [15.829, 21.462], radius: 1.5}
      - {center: [16.623, 20.496], radius: 1.5}
      - {center: [17.416, 19.531], radius: 1.5}
      - {center: [27.377, 34.186], radius: 1.5}
      - {center: [26.283, 33.286], radius: 1.5}
      - {center: [25.188, 32.387], radius: 1.5}
      - {center: [24.094, 31.488], radius: 1.5}
      - {center: [22.999, 30.588], radius: 1.5}
      - {center: [21.904, 29.689], radius: 1.5}
      - {center: [20.81, 28.79], radius: 1.5}
      - {center: [19.715, 27.89], radius: 1.5}
      - {center: [18.621, 26.991], radius: 1.5}
      - {center: [17.526, 26.092], radius: 1.5}
      - {center: [16.431, 25.193], radius: 1.5}
      - {center: [15.337, 24.293], radius: 1.5}
      - {center: [14.242, 23.394], radius: 1.5}
      - {center: [19.443, 17.313], radius: 2.5, velocity: [0.309, 0.254]}
    oracle: {waypoints: [[34.44, 12.793], [34.625, 31.375], [33.375, 33.375], [30.125, 37.125], [28.875, 38.125], [26.875, 38.375], [13.75, 37.976]], planned_length: 42.6512, driven_length: 41.5101, optimal_time: 13.8367, step_limit: 84, oracle_steps: 43, min_clearance: 2.2499, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.6573, dispersion: 1.2674, characteristic_dimension: 9.5081, tortuosity: 1.3086, score: 0.3339}
  - name: cup_mover-hard-030
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [19.48, 40.276], heading: -1.754}
    target: {center: [27.592, 9.764], radius: 2.0}
    obstacles:
      - {center: [16.835, 22.057], radius: 1.5}
      - {center: [16.45, 23.507], radius: 1.5}
      - {center: [16.065, 24.956], radius: 1.5}
      - {center: [15.679, 26.406], radius: 1.5}
      - {center: [15.294, 27.856], radius: 1.5}
      - {center: [14.908, 29.305], radius: 1.5}
      - {center: [29.399, 25.397], radius: 1.5}
      - {center: [29.014, 26.847], radius: 1.5}
      - {center: [28.628, 28.296], radius: 1.5}
      - {center: [28.243, 29.746], radius: 1.5}
      - {center: [27.857, 31.196], radius: 1.5}
      - {center: [27.472, 32.645], radius: 1.5}
      - {center: [17.221, 20.607], radius: 1.5}
      - {center: [18.617, 20.978], radius: 1.5}
      - {center: [20.013, 21.35], radius: 1.5}
      - {center: [21.409, 21.721], radius: 1.5}
      - {center: [22.805, 22.092], radius: 1.5}
      - {center: [24.201, 22.463], radius: 1.5}
      - {center: [25.597, 22.834], radius: 1.5}
      - {center: [26.993, 23.205], radius: 1.5}
      - {center: [28.388, 23.576], radius: 1.5}
      - {center: [29.784, 23.947], radius: 1.5}
      - {center: [30.628, 36.588], radius: 2.5, velocity: [-0.58, -0.154]}
    oracle: {waypoints: [[19.48, 40.276], [29.625, 36.125], [30.625, 35.375], [31.625, 33.375], [33.875, 24.125], [33.625, 22.375], [27.592, 9.764]], planned_length: 39.7147, driven_length: 39.3055, optimal_time: 13.1018, step_limit: 79, oracle_steps: 66, min_clearance: 2.1046, buffer: 1.0}
    metrics: {closest_obstacle: 2.1334, average_visibility: 6.4175, dispersion: 1.9375, characteristic_dimension: 9.1423, tortuosity: 1.2579, score: 0.3714}
  - name: cup_mover-hard-031
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [30.666, 10.063], heading: 2.023}
    target: {center: [15.335, 39.931], radius: 2.0}
    obstacles:
      - {center: [28.503, 30.434], radius: 1.5}
      - {center: [29.188, 29.1], radius: 1.5}
      - {center: [29.873, 27.765], radius: 1.5}
      - {center: [30.558, 26.431], radius: 1.5}
      - {center: [31.243, 25.096], radius: 1.5}
      - {center: [31.928, 23.762], radius: 1.5}
      - {center: [16.937, 24.497], radius: 1.5}
      - {center: [17.622, 23.163], radius: 1.5}
      - {center: [18.307, 21.828], radius: 1.5}
      - {center: [18.992, 20.494], radius: 1.5}
      - {center: [19.677, 19.159], radius: 1.5}
      - {center: [20.362, 17.825], radius: 1.5}
      - {center: [27.818, 31.768], radius: 1.5}
      - {center: [26.533, 31.109], radius: 1.5}
      - {center: [25.248, 30.449], radius: 1.5}
      - {center: [23.963, 29.79], radius: 1.5}
      - {center: [22.677, 29.13], radius: 1.5}
      - {center: [21.392, 28.47], radius: 1.5}
      - {center: [20.107, 27.811], radius: 1.5}
      - {center: [18.822, 27.151], radius: 1.5}
      - {center: [17.537, 26.491], radius: 1.5}
      - {center: [16.252, 25.832], radius: 1.5}
      - {center: [34.086, 21.497], radius: 2.5, velocity: [-0.534, -0.274]}
    oracle: {waypoints: [[30.666, 10.063], [18.375, 14.125], [15.375, 17.125], [12.125, 25.375], [12.375, 27.375], [15.335, 39.931]], planned_length: 40.9703, driven_length: 39.9279, optimal_time: 13.3093, step_limit: 80, oracle_steps: 42, min_clearance: 2.1678, buffer: 1.0}
    metrics: {closest_obstacle: 2.5073, average_visibility: 6.5728, dispersion: 1.4667, characteristic_dimension: 9.5088, tortuosity: 1.2203, score: 0.33}
  - name: cup_mover-hard-032
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 81
    start: {position: [30.271, 7.335], heading: 2.092}
    target: {center: [27.842, 40.551], radius: 2.0}
    obstacles:
      - {center: [33.371, 26.647], radius: 1.5}
      - {center: [33.477, 25.207], radius: 1.5}
      - {center: [33.582, 23.766], radius: 1.5}
      - {center: [33.687, 22.325], radius: 1.5}
      - {center: [33.793, 20.885], radius: 1.5}
      - {center: [33.898, 19.444], radius: 1.5}
      - {center: [34.003, 18.004], radius: 1.5}
      - {center: [34.109, 16.563], radius: 1.5}
      - {center: [34.214, 15.122], radius: 1.5}
      - {center: [23.398, 25.918], radius: 1.5}
      - {center: [23.503, 24.477], radius: 1.5}
      - {center: [23.609, 23.037], radius: 1.5}
      - {center: [23.714, 21.596], radius: 1.5}
      - {center: [23.819, 20.155], radius: 1.5}
      - {center: [23.925, 18.715], radius: 1.5}
      - {center: [24.03, 17.274], radius: 1.5}
      - {center: [24.135, 15.834], radius: 1.5}
      - {center: [24.241, 14.393], radius: 1.5}
      - {center: [33.266, 28.088], radius: 1.5}
      - {center: [31.841, 27.984], radius: 1.5}
      - {center: [30.416, 27.879], radius: 1.5}
      - {center: [28.992, 27.775], radius: 1.5}
      - {center: [27.567, 27.671], radius: 1.5}
      - {center: [26.142, 27.567], radius: 1.5}
      - {center: [24.717, 27.463], radius: 1.5}
      - {center: [23.292, 27.358], radius: 1.5}
      - {center: [38.657, 12.439], radius: 2.5, velocity: [-0.698, -0.051]}
    oracle: {waypoints: [[30.271, 7.335], [36.625, 11.875], [37.875, 13.125], [38.375, 15.375], [37.375, 29.125], [36.125, 31.125], [27.842, 40.551]], planned_length: 40.575, driven_length: 40.3066, optimal_time: 13.4355, step_limit: 81, oracle_steps: 70, min_clearance: 1.7766, buffer: 1.0}
    metrics: {closest_obstacle: 2.2426, average_visibility: 6.3609, dispersion: 2.0, characteristic_dimension: 9.2814, tortuosity: 1.2183, score: 0.3629}
  - name: cup_mover-hard-033
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 85
    start: {position: [39.652, 19.669], heading: 2.599}
    target: {center: [11.11, 34.282], radius: 2.0}
    obstacles:
      - {center: [26.621, 36.794], radius: 1.5}
      - {center: [27.733, 36.224], radius: 1.5}
      - {center: [28.846, 35.655], radius: 1.5}
      - {center: [29.959, 35.085], radius: 1.5}
      - {center: [18.873, 21.662], radius: 1.5}
      - {center: [19.986, 21.092], radius: 1.5}
      - {center: [21.099, 20.523], radius: 1.5}
      - {center: [22.211, 19.953], radius: 1.5}
      - {center: [25.508, 37.364], radius: 1.5}
      - {center: [24.862, 36.103], radius: 1.5}
      - {center: [24.217, 34.842], radius: 1.5}
      - {center: [23.571, 33.581], radius: 1.5}
      - {center: [22.926, 32.32], radius: 1.5}
      - {center: [22.28, 31.059], radius: 1.5}
      - {center: [21.634, 29.798], radius: 1.5}
      - {center: [20.989, 28.537], radius: 1.5}
      - {center: [20.343, 27.276], radius: 1.5}
      - {center: [19.698, 26.015], radius: 1.5}
      - {center: [19.052, 24.754], radius: 1.5}
      - {center: [18.406, 23.493], radius: 1.5}
      - {center: [17.761, 22.232], radius: 1.5}
      - {center: [24.311, 17.471], radius: 2.5, velocity: [0.182, 0.356]}
    oracle: {waypoints: [[39.652, 19.669], [22.375, 15.875], [20.625, 16.125], [15.375, 18.875], [11.125, 23.625], [11.11, 34.282]], planned_length: 42.4139, driven_length: 42.0867, optimal_time: 14.0289, step_limit: 85, oracle_steps: 52, min_clearance: 2.0173, buffer: 1.0}
    metrics: {closest_obstacle: 2.0113, average_visibility: 6.554, dispersion: 1.4971, characteristic_dimension: 9.018, tortuosity: 1.3227, score: 0.371}
  - name: cup_mover-hard-034
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 77
    start: {position: [31.873, 12.806], heading: 2.365}
    target: {center: [14.681, 38.097], radius: 2.0}
    obstacles:
      - {center: [29.168, 30.525], radius: 1.5}
      - {center: [30.011, 29.284], radius: 1.5}
      - {center: [30.854, 28.044], radius: 1.5}
      - {center: [31.698, 26.803], radius: 1.5}
      - {center: [32.541, 25.563], radius: 1.5}
      - {center: [33.384, 24.322], radius: 1.5}
      - {center: [18.417, 23.217], radius: 1.5}
      - {center: [19.26, 21.976], radius: 1.5}
      - {center: [20.103, 20.735], radius: 1.5}
      - {center: [20.946, 19.495], radius: 1.5}
      - {center: [21.79, 18.254], radius: 1.5}
      - {center: [22.633, 17.014], radius: 1.5}
      - {center: [28.325, 31.765], radius: 1.5}
      - {center: [27.13, 30.953], radius: 1.5}
      - {center: [25.935, 30.141], radius: 1.5}
      - {center: [24.741, 29.329], radius: 1.5}
      - {center: [23.546, 28.517], radius: 1.5}
      - {center: [22.352, 27.705], radius: 1.5}
      - {center: [21.157, 26.893], radius: 1.5}
      - {center: [19.962, 26.081], radius: 1.5}
      - {center: [18.768, 25.269], radius: 1.5}
      - {center: [17.573, 24.457], radius: 1.5}
      - {center: [22.385, 13.218], radius: 2.5, velocity: [0.496, 0.337]}
    oracle: {waypoints: [[31.873, 12.806], [21.875, 12.875], [19.875, 13.875], [13.625, 23.125], [13.375, 24.875], [14.681, 38.097]], planned_length: 38.452, driven_length: 38.1062, optimal_time: 12.7021, step_limit: 77, oracle_steps: 62, min_clearance: 2.1336, buffer: 1.0}
    metrics: {closest_obstacle: 2.2725, average_visibility: 6.3997, dispersion: 1.9613, characteristic_dimension: 9.2727, tortuosity: 1.2574, score: 0.365}
  - name: cup_mover-hard-035
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [32.091, 7.994], heading: 1.879}
    target: {center: [33.255, 39.795], radius: 2.0}
    obstacles:
      - {center: [41.217, 25.863], radius: 1.5}
      - {center: [41.171, 24.614], radius: 1.5}
      - {center: [41.125, 23.365], radius: 1.5}
      - {center: [41.08, 22.116], radius: 1.5}
      - {center: [24.228, 26.485], radius: 1.5}
      - {center: [24.183, 25.236], radius: 1.5}
      - {center: [24.137, 23.986], radius: 1.5}
      - {center: [24.091, 22.737], radius: 1.5}
      - {center: [41.263, 27.112], radius: 1.5}
      - {center: [39.847, 27.164], radius: 1.5}
      - {center: [38.431, 27.216], radius: 1.5}
      - {center: [37.015, 27.268], radius: 1.5}
      - {center: [35.6, 27.319], radius: 1.5}
      - {center: [34.184, 27.371], radius: 1.5}
      - {center: [32.768, 27.423], radius: 1.5}
      - {center: [31.353, 27.475], radius: 1.5}
      - {center: [29.937, 27.527], radius: 1.5}
      - {center: [28.521, 27.578], radius: 1.5}
      - {center: [27.105, 27.63], radius: 1.5}
      - {center: [25.69, 27.682], radius: 1.5}
      - {center: [24.274, 27.734], radius: 1.5}
      - {center: [25.363, 19.689], radius: 2.5, velocity: [0.4, -0.015]}
    oracle: {waypoints: [[32.091, 7.994], [44.625, 19.875], [45.125, 21.625], [45.375, 28.125], [44.125, 30.125], [33.255, 39.795]], planned_length: 42.5023, driven_length: 41.871, optimal_time: 13.957, step_limit: 84, oracle_steps: 45, min_clearance: 2.2636, buffer: 1.0}
    metrics: {closest_obstacle: 2.5245, average_visibility: 6.5567, dispersion: 1.9419, characteristic_dimension: 7.2372, tortuosity: 1.3356, score: 0.3972}
  - name: cup_mover-hard-036
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [36.162, 37.737], heading: -2.216}
    target: {center: [14.028, 12.256], radius: 2.0}
    obstacles:
      - {center: [18.84, 28.358], radius: 1.5}
      - {center: [19.824, 29.491], radius: 1.5}
      - {center: [20.808, 30.623], radius: 1.5}
      - {center: [21.791, 31.756], radius: 1.5}
      - {center: [22.775, 32.888], radius: 1.5}
      - {center: [23.759, 34.02], radius: 1.5}
      - {center: [28.655, 19.833], radius: 1.5}
      - {center: [29.639, 20.966], radius: 1.5}
      - {center: [30.622, 22.098], radius: 1.5}
      - {center: [31.606, 23.231], radius: 1.5}
      - {center: [32.59, 24.363], radius: 1.5}
      - {center: [33.573, 25.495], radius: 1.5}
      - {center: [17.857, 27.226], radius: 1.5}
      - {center: [18.947, 26.279], radius: 1.5}
      - {center: [20.038, 25.331], radius: 1.5}
      - {center: [21.128, 24.384], radius: 1.5}
      - {center: [22.219, 23.437], radius: 1.5}
      - {center: [23.309, 22.49], radius: 1.5}
      - {center: [24.4, 21.542], radius: 1.5}
      - {center: [25.49, 20.595], radius: 1.5}
      - {center: [26.581, 19.648], radius: 1.5}
      - {center: [27.671, 18.701], radius: 1.5}
      - {center: [36.479, 26.945], radius: 2.5, velocity: [-0.453, 0.393]}
    oracle: {waypoints: [[36.162, 37.737], [37.625, 25.375], [37.375, 23.875], [34.875, 20.625], [29.375, 14.625], [14.028, 12.256]], planned_length: 41.7374, driven_length: 41.0313, optimal_time: 13.6771, step_limit: 83, oracle_steps: 53, min_clearance: 2.0564, buffer: 1.0}
    metrics: {closest_obstacle: 1.9943, average_visibility: 6.425, dispersion: 1.8214, characteristic_dimension: 8.9995, tortuosity: 1.2366, score: 0.3732}
  - name: cup_mover-hard-037
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [12.877, 35.833], heading: -0.451}
    target: {center: [36.87, 14.096], radius: 2.0}
    obstacles:
      - {center: [23.723, 20.536], radius: 1.5}
      - {center: [22.652, 21.506], radius: 1.5}
      - {center: [21.582, 22.475], radius: 1.5}
      - {center: [20.511, 23.445], radius: 1.5}
      - {center: [19.441, 24.415], radius: 1.5}
      - {center: [18.37, 25.385], radius: 1.5}
      - {center: [17.3, 26.355], radius: 1.5}
      - {center: [16.23, 27.324], radius: 1.5}
      - {center: [15.159, 28.294], radius: 1.5}
      - {center: [30.437, 27.947], radius: 1.5}
      - {center: [29.366, 28.916], radius: 1.5}
      - {center: [28.296, 29.886], radius: 1.5}
      - {center: [27.226, 30.856], radius: 1.5}
      - {center: [26.155, 31.826], radius: 1.5}
      - {center: [25.085, 32.796], radius: 1.5}
      - {center: [24.014, 33.765], radius: 1.5}
      - {center: [22.944, 34.735], radius: 1.5}
      - {center: [21.873, 35.705], radius: 1.5}
      - {center: [24.793, 19.566], radius: 1.5}
      - {center: [25.752, 20.625], radius: 1.5}
      - {center: [26.712, 21.683], radius: 1.5}
      - {center: [27.671, 22.742], radius: 1.5}
      - {center: [28.63, 23.801], radius: 1.5}
      - {center: [29.589, 24.859], radius: 1.5}
      - {center: [30.548, 25.918], radius: 1.5}
      - {center: [31.507, 26.977], radius: 1.5}
      - {center: [19.953, 38.054], radius: 2.5, velocity: [-0.47, -0.519]}
    oracle: {waypoints: [[12.877, 35.833], [11.125, 28.875], [11.125, 27.125], [12.125, 25.625], [24.625, 14.125], [36.87, 14.096]], planned_length: 39.9583, driven_length: 39.4981, optimal_time: 13.166, step_limit: 79, oracle_steps: 43, min_clearance: 2.1979, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.3931, dispersion: 2.1118, characteristic_dimension: 9.5218, tortuosity: 1.2342, score: 0.353}
  - name: cup_mover-hard-038
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 77
    start: {position: [7.645, 19.93], heading: -0.047}
    target: {center: [39.809, 24.737], radius: 2.0}
    obstacles:
      - {center: [27.791, 16.944], radius: 1.5}
      - {center: [26.363, 16.731], radius: 1.5}
      - {center: [24.934, 16.517], radius: 1.5}
      - {center: [23.506, 16.304], radius: 1.5}
      - {center: [22.077, 16.09], radius: 1.5}
      - {center: [20.648, 15.877], radius: 1.5}
      - {center: [19.22, 15.663], radius: 1.5}
      - {center: [17.791, 15.45], radius: 1.5}
      - {center: [16.363, 15.236], radius: 1.5}
      - {center: [26.313, 26.835], radius: 1.5}
      - {center: [24.885, 26.621], radius: 1.5}
      - {center: [23.456, 26.408], radius: 1.5}
      - {center: [22.028, 26.194], radius: 1.5}
      - {center: [20.599, 25.981], radius: 1.5}
      - {center: [19.17, 25.767], radius: 1.5}
      - {center: [17.742, 25.554], radius: 1.5}
      - {center: [16.313, 25.34], radius: 1.5}
      - {center: [14.885, 25.127], radius: 1.5}
      - {center: [29.22, 17.158], radius: 1.5}
      - {center: [29.009, 18.571], radius: 1.5}
      - {center: [28.798, 19.984], radius: 1.5}
      - {center: [28.586, 21.397], radius: 1.5}
      - {center: [28.375, 22.81], radius: 1.5}
      - {center: [28.164, 24.222], radius: 1.5}
      - {center: [27.953, 25.635], radius: 1.5}
      - {center: [27.742, 27.048], radius: 1.5}
      - {center: [11.062, 30.411], radius: 2.5, velocity: [0.103, -0.692]}
    oracle: {waypoints: [[7.645, 19.93], [11.625, 27.625], [13.125, 28.875], [21.375, 30.375], [28.125, 31.125], [29.875, 30.625], [39.809, 24.737]], planned_length: 39.1606, driven_length: 38.3685, optimal_time: 12.7895, step_limit: 77, oracle_steps: 69, min_clearance: 1.7842, buffer: 1.0}
    metrics: {closest_obstacle: 2.142, average_visibility: 6.3155, dispersion: 2.0127, characteristic_dimension: 9.161, tortuosity: 1.2042, score: 0.3684}
  - name: cup_mover-hard-039
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [13.293, 12.731], heading: 1.11}
    target: {center: [35.969, 37.201], radius: 2.0}
    obstacles:
      - {center: [30.301, 22.847], radius: 1.5}
      - {center: [29.282, 21.747], radius: 1.5}
      - {center: [28.262, 20.647], radius: 1.5}
      - {center: [27.242, 19.547], radius: 1.5}
      - {center: [26.223, 18.446], radius: 1.5}
      - {center: [25.203, 17.346], radius: 1.5}
      - {center: [20.766, 31.683], radius: 1.5}
      - {center: [19.746, 30.583], radius: 1.5}
      - {center: [18.727, 29.483], radius: 1.5}
      - {center: [17.707, 28.383], radius: 1.5}
      - {center: [16.688, 27.283], radius: 1.5}
      - {center: [15.668, 26.182], radius: 1.5}
      - {center: [31.321, 23.948], radius: 1.5}
      - {center: [30.261, 24.929], radius: 1.5}
      - {center: [29.202, 25.911], radius: 1.5}
      - {center: [28.142, 26.893], radius: 1.5}
      - {center: [27.083, 27.875], radius: 1.5}
      - {center: [26.023, 28.856], radius: 1.5}
      - {center: [24.964, 29.838], radius: 1.5}
      - {center: [23.904, 30.82], radius: 1.5}
      - {center: [22.845, 31.802], radius: 1.5}
      - {center: [21.785, 32.784], radius: 1.5}
      - {center: [13.981, 23.656], radius: 2.5, velocity: [0.44, -0.408]}
    oracle: {waypoints: [[13.293, 12.731], [26.625, 13.375], [28.875, 15.125], [35.875, 22.875], [35.969, 37.201]], planned_length: 40.9676, driven_length: 39.9722, optimal_time: 13.3241, step_limit: 80, oracle_steps: 43, min_clearance: 2.2475, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.5615, dispersion: 1.4303, characteristic_dimension: 9.5271, tortuosity: 1.228, score: 0.3301}
  - name: cup_mover-hard-040
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [15.792, 12.334], heading: 1.026}
    target: {center: [31.459, 39.202], radius: 2.0}
    obstacles:
      - {center: [32.958, 24.616], radius: 1.5}
      - {center: [32.328, 23.536], radius: 1.5}
      - {center: [31.699, 22.456], radius: 1.5}
      - {center: [31.069, 21.376], radius: 1.5}
      - {center: [18.272, 33.179], radius: 1.5}
      - {center: [17.643, 32.099], radius: 1.5}
      - {center: [17.013, 31.02], radius: 1.5}
      - {center: [16.383, 29.94], radius: 1.5}
      - {center: [33.588, 25.696], radius: 1.5}
      - {center: [32.364, 26.409], radius: 1.5}
      - {center: [31.14, 27.123], radius: 1.5}
      - {center: [29.916, 27.837], radius: 1.5}
      - {center: [28.692, 28.55], radius: 1.5}
      - {center: [27.469, 29.264], radius: 1.5}
      - {center: [26.245, 29.977], radius: 1.5}
      - {center: [25.021, 30.691], radius: 1.5}
      - {center: [23.797, 31.405], radius: 1.5}
      - {center: [22.573, 32.118], radius: 1.5}
      - {center: [21.35, 32.832], radius: 1.5}
      - {center: [20.126, 33.545], radius: 1.5}
      - {center: [18.902, 34.259], radius: 1.5}
      - {center: [16.711, 26.276], radius: 2.5, velocity: [0.346, -0.201]}
    oracle: {waypoints: [[15.792, 12.334], [12.375, 29.375], [12.375, 31.125], [15.875, 37.125], [19.125, 39.125], [31.459, 39.202]], planned_length: 42.2268, driven_length: 41.9, optimal_time: 13.9667, step_limit: 84, oracle_steps: 44, min_clearance: 2.2305, buffer: 1.0}
    metrics: {closest_obstacle: 2.5083, average_visibility: 6.5667, dispersion: 1.8118, characteristic_dimension: 9.5087, tortuosity: 1.3577, score: 0.3554}
  - name: cup_mover-hard-041
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 83
    start: {position: [33.199, 40.042], heading: -1.612}
    target: {center: [21.514, 9.818], radius: 2.0}
    obstacles:
      - {center: [18.424, 26.778], radius: 1.5}
      - {center: [18.875, 27.944], radius: 1.5}
      - {center: [19.326, 29.11], radius: 1.5}
      - {center: [19.777, 30.276], radius: 1.5}
      - {center: [34.281, 20.648], radius: 1.5}
      - {center: [34.731, 21.814], radius: 1.5}
      - {center: [35.182, 22.98], radius: 1.5}
      - {center: [35.633, 24.146], radius: 1.5}
      - {center: [17.974, 25.612], radius: 1.5}
      - {center: [19.295, 25.101], radius: 1.5}
      - {center: [20.616, 24.591], radius: 1.5}
      - {center: [21.938, 24.08], radius: 1.5}
      - {center: [23.259, 23.569], radius: 1.5}
      - {center: [24.58, 23.058], radius: 1.5}
      - {center: [25.902, 22.547], radius: 1.5}
      - {center: [27.223, 22.036], radius: 1.5}
      - {center: [28.545, 21.525], radius: 1.5}
      - {center: [29.866, 21.015], radius: 1.5}
      - {center: [31.187, 20.504], radius: 1.5}
      - {center: [32.509, 19.993], radius: 1.5}
      - {center: [33.83, 19.482], radius: 1.5}
      - {center: [20.068, 33.38], radius: 2.5, velocity: [0.373, -0.144]}
    oracle: {waypoints: [[33.199, 40.042], [39.625, 25.125], [39.875, 24.125], [37.875, 18.375], [36.625, 16.375], [22.875, 9.875], [21.514, 9.818]], planned_length: 42.2906, driven_length: 41.4509, optimal_time: 13.817, step_limit: 83, oracle_steps: 43, min_clearance: 2.3191, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.664, dispersion: 1.2398, characteristic_dimension: 9.5083, tortuosity: 1.3051, score: 0.3325}
  - name: cup_mover-hard-042
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 82
    start: {position: [21.648, 8.514], heading: 0.904}
    target: {center: [31.539, 38.35], radius: 2.0}
    obstacles:
      - {center: [35.183, 23.822], radius: 1.5}
      - {center: [34.79, 22.635], radius: 1.5}
      - {center: [34.396, 21.449], radius: 1.5}
      - {center: [34.003, 20.262], radius: 1.5}
      - {center: [19.047, 29.171], radius: 1.5}
      - {center: [18.653, 27.985], radius: 1.5}
      - {center: [18.26, 26.798], radius: 1.5}
      - {center: [17.867, 25.612], radius: 1.5}
      - {center: [35.577, 25.008], radius: 1.5}
      - {center: [34.232, 25.454], radius: 1.5}
      - {center: [32.887, 25.9], radius: 1.5}
      - {center: [31.542, 26.345], radius: 1.5}
      - {center: [30.198, 26.791], radius: 1.5}
      - {center: [28.853, 27.237], radius: 1.5}
      - {center: [27.508, 27.683], radius: 1.5}
      - {center: [26.164, 28.129], radius: 1.5}
      - {center: [24.819, 28.574], radius: 1.5}
      - {center: [23.474, 29.02], radius: 1.5}
      - {center: [22.13, 29.466], radius: 1.5}
      - {center: [20.785, 29.912], radius: 1.5}
      - {center: [19.44, 30.358], radius: 1.5}
      - {center: [31.242, 18.017], radius: 2.5, velocity: [-0.38, 0.126]}
    oracle: {waypoints: [[21.648, 8.514], [36.625, 17.125], [37.875, 18.625], [39.625, 24.375], [39.625, 26.125], [38.875, 27.375], [31.539, 38.35]], planned_length: 41.6477, driven_length: 40.5741, optimal_time: 13.5247, step_limit: 82, oracle_steps: 42, min_clearance: 2.2749, buffer: 1.0}
    metrics: {closest_obstacle: 2.5229, average_visibility: 6.5353, dispersion: 1.7262, characteristic_dimension: 9.5346, tortuosity: 1.325, score: 0.3495}
  - name: cup_mover-hard-043
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [16.549, 11.355], heading: 0.749}
    target: {center: [35.678, 38.597], radius: 2.0}
    obstacles:
      - {center: [32.323, 23.119], radius: 1.5}
      - {center: [31.493, 21.937], radius: 1.5}
      - {center: [30.663, 20.755], radius: 1.5}
      - {center: [29.833, 19.573], radius: 1.5}
      - {center: [29.003, 18.391], radius: 1.5}
      - {center: [28.173, 17.209], radius: 1.5}
      - {center: [27.343, 16.027], radius: 1.5}
      - {center: [26.513, 14.845], radius: 1.5}
      - {center: [25.683, 13.663], radius: 1.5}
      - {center: [24.139, 28.866], radius: 1.5}
      - {center: [23.309, 27.684], radius: 1.5}
      - {center: [22.479, 26.502], radius: 1.5}
      - {center: [21.649, 25.32], radius: 1.5}
      - {center: [20.819, 24.138], radius: 1.5}
      - {center: [19.989, 22.956], radius: 1.5}
      - {center: [19.159, 21.773], radius: 1.5}
      - {center: [18.329, 20.591], radius: 1.5}
      - {center: [17.499, 19.409], radius: 1.5}
      - {center: [33.153, 24.302], radius: 1.5}
      - {center: [31.984, 25.123], radius: 1.5}
      - {center: [30.815, 25.943], radius: 1.5}
      - {center: [29.646, 26.764], radius: 1.5}
      - {center: [28.477, 27.585], radius: 1.5}
      - {center: [27.308, 28.406], radius: 1.5}
      - {center: [26.138, 29.227], radius: 1.5}
      - {center: [24.969, 30.048], radius: 1.5}
      - {center: [13.711, 18.403], radius: 2.5, velocity: [0.573, -0.402]}
    oracle: {waypoints: [[16.549, 11.355], [13.375, 18.875], [13.625, 20.875], [21.875, 32.625], [28.125, 38.625], [35.678, 38.597]], planned_length: 40.7519, driven_length: 39.6666, optimal_time: 13.2222, step_limit: 80, oracle_steps: 64, min_clearance: 1.6398, buffer: 1.0}
    metrics: {closest_obstacle: 2.0851, average_visibility: 6.3638, dispersion: 1.8667, characteristic_dimension: 9.0851, tortuosity: 1.2242, score: 0.3696}
  - name: cup_mover-hard-044
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [42.005, 29.044], heading: -2.85}
    target: {center: [10.276, 23.568], radius: 2.0}
    obstacles:
      - {center: [23.173, 34.969], radius: 1.5}
      - {center: [24.405, 35.181], radius: 1.5}
      - {center: [25.636, 35.394], radius: 1.5}
      - {center: [26.868, 35.606], radius: 1.5}
      - {center: [26.064, 18.216], radius: 1.5}
      - {center: [27.296, 18.429], radius: 1.5}
      - {center: [28.527, 18.641], radius: 1.5}
      - {center: [29.759, 18.854], radius: 1.5}
      - {center: [21.941, 34.756], radius: 1.5}
      - {center: [22.182, 33.36], radius: 1.5}
      - {center: [22.423, 31.964], radius: 1.5}
      - {center: [22.664, 30.568], radius: 1.5}
      - {center: [22.905, 29.172], radius: 1.5}
      - {center: [23.146, 27.776], radius: 1.5}
      - {center: [23.387, 26.38], radius: 1.5}
      - {center: [23.627, 24.984], radius: 1.5}
      - {center: [23.868, 23.588], radius: 1.5}
      - {center: [24.109, 22.192], radius: 1.5}
      - {center: [24.35, 20.796], radius: 1.5}
      - {center: [24.591, 19.4], radius: 1.5}
      - {center: [24.832, 18.004], radius: 1.5}
      - {center: [32.818, 18.773], radius: 2.5, velocity: [-0.068, 0.394]}
    oracle: {waypoints: [[42.005, 29.044], [32.375, 15.625], [30.125, 14.625], [24.125, 13.875], [22.125, 14.875], [10.276, 23.568]], planned_length: 41.9576, driven_length: 41.6125, optimal_time: 13.8708, step_limit: 84, oracle_steps: 53, min_clearance: 1.9972, buffer: 1.0}
    metrics: {closest_obstacle: 1.9756, average_visibility: 6.513, dispersion: 1.574, characteristic_dimension: 8.9788, tortuosity: 1.3031, score: 0.3738}
  - name: cup_mover-hard-045
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [8.148, 30.193], heading: 0.152}
    target: {center: [40.758, 23.096], radius: 2.0}
    obstacles:
      - {center: [24.856, 17.359], radius: 1.5}
      - {center: [23.635, 17.624], radius: 1.5}
      - {center: [22.413, 17.89], radius: 1.5}
      - {center: [21.192, 18.156], radius: 1.5}
      - {center: [28.471, 33.97], radius: 1.5}
      - {center: [27.25, 34.236], radius: 1.5}
      - {center: [26.028, 34.501], radius: 1.5}
      - {center: [24.807, 34.767], radius: 1.5}
      - {center: [26.077, 17.093], radius: 1.5}
      - {center: [26.379, 18.477], radius: 1.5}
      - {center: [26.68, 19.861], radius: 1.5}
      - {center: [26.981, 21.246], radius: 1.5}
      - {center: [27.283, 22.63], radius: 1.5}
      - {center: [27.584, 24.014], radius: 1.5}
      - {center: [27.885, 25.398], radius: 1.5}
      - {center: [28.186, 26.783], radius: 1.5}
      - {center: [28.488, 28.167], radius: 1.5}
      - {center: [28.789, 29.551], radius: 1.5}
      - {center: [29.09, 30.935], radius: 1.5}
      - {center: [29.391, 32.32], radius: 1.5}
      - {center: [29.693, 33.704], radius: 1.5}
      - {center: [18.846, 21.485], radius: 2.5, velocity: [0.085, 0.391]}
    oracle: {waypoints: [[8.148, 30.193], [23.875, 38.875], [26.875, 38.625], [31.625, 37.375], [35.375, 33.875], [40.758, 23.096]], planned_length: 43.0644, driven_length: 41.947, optimal_time: 13.9823, step_limit: 84, oracle_steps: 43, min_clearance: 2.3669, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.6853, dispersion: 1.2069, characteristic_dimension: 9.505, tortuosity: 1.2904, score: 0.3294}
  - name: cup_mover-hard-046
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 79
    start: {position: [38.891, 33.84], heading: -2.546}
    target: {center: [10.506, 19.303], radius: 2.0}
    obstacles:
      - {center: [18.557, 31.397], radius: 1.5}
      - {center: [19.892, 32.081], radius: 1.5}
      - {center: [21.227, 32.764], radius: 1.5}
      - {center: [22.562, 33.448], radius: 1.5}
      - {center: [23.897, 34.132], radius: 1.5}
      - {center: [25.232, 34.816], radius: 1.5}
      - {center: [24.483, 19.826], radius: 1.5}
      - {center: [25.818, 20.51], radius: 1.5}
      - {center: [27.153, 21.194], radius: 1.5}
      - {center: [28.488, 21.877], radius: 1.5}
      - {center: [29.823, 22.561], radius: 1.5}
      - {center: [31.158, 23.245], radius: 1.5}
      - {center: [17.222, 30.713], radius: 1.5}
      - {center: [17.88, 29.427], radius: 1.5}
      - {center: [18.539, 28.142], radius: 1.5}
      - {center: [19.197, 26.856], radius: 1.5}
      - {center: [19.855, 25.571], radius: 1.5}
      - {center: [20.514, 24.285], radius: 1.5}
      - {center: [21.172, 22.999], radius: 1.5}
      - {center: [21.831, 21.714], radius: 1.5}
      - {center: [22.489, 20.428], radius: 1.5}
      - {center: [23.148, 19.142], radius: 1.5}
      - {center: [26.853, 38.232], radius: 2.5, velocity: [0.273, -0.534]}
    oracle: {waypoints: [[38.891, 33.84], [34.625, 20.875], [32.875, 19.375], [24.125, 15.125], [21.875, 15.125], [10.506, 19.303]], planned_length: 40.0436, driven_length: 39.0821, optimal_time: 13.0274, step_limit: 79, oracle_steps: 41, min_clearance: 2.1845, buffer: 1.0}
    metrics: {closest_obstacle: 2.5173, average_visibility: 6.5234, dispersion: 1.5309, characteristic_dimension: 9.5177, tortuosity: 1.2556, score: 0.3371}
  - name: cup_mover-hard-047
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 84
    start: {position: [9.651, 22.818], heading: 0.27}
    target: {center: [38.765, 34.59], radius: 2.0}
    obstacles:
      - {center: [28.884, 22.259], radius: 1.5}
      - {center: [27.725, 21.791], radius: 1.5}
      - {center: [26.567, 21.322], radius: 1.5}
      - {center: [25.408, 20.854], radius: 1.5}
      - {center: [22.512, 38.02], radius: 1.5}
      - {center: [21.353, 37.551], radius: 1.5}
      - {center: [20.194, 37.083], radius: 1.5}
      - {center: [19.035, 36.614], radius: 1.5}
      - {center: [30.043, 22.728], radius: 1.5}
      - {center: [29.512, 24.041], radius: 1.5}
      - {center: [28.981, 25.355], radius: 1.5}
      - {center: [28.45, 26.668], radius: 1.5}
      - {center: [27.919, 27.981], radius: 1.5}
      - {center: [27.388, 29.295], radius: 1.5}
      - {center: [26.857, 30.608], radius: 1.5}
      - {center: [26.326, 31.921], radius: 1.5}
      - {center: [25.795, 33.235], radius: 1.5}
      - {center: [25.264, 34.548], radius: 1.5}
      - {center: [24.733, 35.862], radius: 1.5}
      - {center: [24.202, 37.175], radius: 1.5}
      - {center: [23.671, 38.488], radius: 1.5}
      - {center: [17.127, 33.331], radius: 2.5, velocity: [0.15, -0.371]}
    oracle: {waypoints: [[9.651, 22.818], [25.125, 16.625], [27.875, 17.375], [32.375, 19.375], [38.875, 26.125], [38.765, 34.59]], planned_length: 42.2787, driven_length: 41.9853, optimal_time: 13.9951, step_limit: 84, oracle_steps: 44, min_clearance: 2.2914, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.694, dispersion: 1.1345, characteristic_dimension: 9.5078, tortuosity: 1.3463, score: 0.3336}
  - name: cup_mover-hard-048
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [9.635, 34.866], heading: -0.506}
    target: {center: [40.132, 20.703], radius: 2.0}
    obstacles:
      - {center: [24.384, 18.431], radius: 1.5}
      - {center: [23.25, 18.957], radius: 1.5}
      - {center: [22.116, 19.484], radius: 1.5}
      - {center: [20.982, 20.01], radius: 1.5}
      - {center: [31.544, 33.849], radius: 1.5}
      - {center: [30.41, 34.376], radius: 1.5}
      - {center: [29.277, 34.902], radius: 1.5}
      - {center: [28.143, 35.429], radius: 1.5}
      - {center: [25.517, 17.904], radius: 1.5}
      - {center: [26.114, 19.189], radius: 1.5}
      - {center: [26.711, 20.474], radius: 1.5}
      - {center: [27.307, 21.759], radius: 1.5}
      - {center: [27.904, 23.044], radius: 1.5}
      - {center: [28.501, 24.328], radius: 1.5}
      - {center: [29.097, 25.613], radius: 1.5}
      - {center: [29.694, 26.898], radius: 1.5}
      - {center: [30.291, 28.183], radius: 1.5}
      - {center: [30.888, 29.468], radius: 1.5}
      - {center: [31.484, 30.753], radius: 1.5}
      - {center: [32.081, 32.038], radius: 1.5}
      - {center: [32.678, 33.323], radius: 1.5}
      - {center: [19.068, 23.01], radius: 2.5, velocity: [0.168, 0.363]}
    oracle: {waypoints: [[9.635, 34.866], [28.375, 39.625], [31.125, 38.625], [35.125, 36.625], [40.125, 30.875], [40.132, 20.703]], planned_length: 44.525, driven_length: 43.9967, optimal_time: 14.6656, step_limit: 88, oracle_steps: 46, min_clearance: 2.3177, buffer: 1.0}
    metrics: {closest_obstacle: 2.5106, average_visibility: 6.7118, dispersion: 1.1, characteristic_dimension: 9.5216, tortuosity: 1.3242, score: 0.3294}
  - name: cup_mover-hard-049
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 80
    start: {position: [34.68, 11.876], heading: 1.834}
    target: {center: [16.347, 37.393], radius: 2.0}
    obstacles:
      - {center: [28.204, 30.748], radius: 1.5}
      - {center: [29.079, 29.53], radius: 1.5}
      - {center: [29.955, 28.312], radius: 1.5}
      - {center: [30.83, 27.093], radius: 1.5}
      - {center: [31.705, 25.875], radius: 1.5}
      - {center: [32.58, 24.657], radius: 1.5}
      - {center: [17.646, 23.163], radius: 1.5}
      - {center: [18.522, 21.945], radius: 1.5}
      - {center: [19.397, 20.726], radius: 1.5}
      - {center: [20.272, 19.508], radius: 1.5}
      - {center: [21.147, 18.29], radius: 1.5}
      - {center: [22.023, 17.072], radius: 1.5}
      - {center: [27.329, 31.966], radius: 1.5}
      - {center: [26.156, 31.123], radius: 1.5}
      - {center: [24.983, 30.281], radius: 1.5}
      - {center: [23.81, 29.438], radius: 1.5}
      - {center: [22.637, 28.595], radius: 1.5}
      - {center: [21.464, 27.752], radius: 1.5}
      - {center: [20.29, 26.909], radius: 1.5}
      - {center: [19.117, 26.067], radius: 1.5}
      - {center: [17.944, 25.224], radius: 1.5}
      - {center: [16.771, 24.381], radius: 1.5}
      - {center: [36.853, 24.033], radius: 2.5, velocity: [-0.487, -0.35]}
    oracle: {waypoints: [[34.68, 11.876], [36.625, 24.625], [36.625, 25.875], [30.625, 34.375], [27.375, 37.375], [16.347, 37.393]], planned_length: 40.0018, driven_length: 39.6797, optimal_time: 13.2266, step_limit: 80, oracle_steps: 56, min_clearance: 2.0667, buffer: 1.0}
    metrics: {closest_obstacle: 2.0178, average_visibility: 6.4035, dispersion: 1.8272, characteristic_dimension: 9.0181, tortuosity: 1.2731, score: 0.3774}
