layouts:
  - name: v_pocket-hard-000
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [34.372, 8.642], heading: 1.572}
    target: {center: [23.166, 38.447], radius: 2.0}
    obstacles:
      - {center: [26.96, 26.38], radius: 1.5}
      - {center: [28.158, 25.705], radius: 1.5}
      - {center: [29.356, 25.03], radius: 1.5}
      - {center: [30.554, 24.355], radius: 1.5}
      - {center: [31.752, 23.68], radius: 1.5}
      - {center: [32.95, 23.005], radius: 1.5}
      - {center: [34.148, 22.33], radius: 1.5}
      - {center: [35.346, 21.655], radius: 1.5}
      - {center: [36.544, 20.981], radius: 1.5}
      - {center: [26.503, 25.083], radius: 1.5}
      - {center: [26.046, 23.786], radius: 1.5}
      - {center: [25.59, 22.489], radius: 1.5}
      - {center: [25.133, 21.192], radius: 1.5}
      - {center: [24.677, 19.895], radius: 1.5}
      - {center: [24.22, 18.598], radius: 1.5}
      - {center: [23.763, 17.301], radius: 1.5}
      - {center: [23.307, 16.004], radius: 1.5}
    oracle: {waypoints: [[34.372, 8.642], [40.625, 19.875], [40.625, 22.125], [39.625, 23.625], [23.166, 38.447]], planned_length: 39.0582, driven_length: 38.6826, optimal_time: 12.8942, step_limit: 78, oracle_steps: 40, min_clearance: 2.5426, buffer: 1.0}
    metrics: {closest_obstacle: 2.5265, average_visibility: 6.6545, dispersion: 1.4937, characteristic_dimension: 9.5346, tortuosity: 1.2266, score: 0.328}
  - name: v_pocket-hard-001
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 71
    start: {position: [31.98, 7.606], heading: 1.939}
    target: {center: [26.495, 38.586], radius: 2.0}
    obstacles:
      - {center: [27.033, 28.328], radius: 1.5}
      - {center: [28.527, 28.198], radius: 1.5}
      - {center: [30.022, 28.068], radius: 1.5}
      - {center: [31.516, 27.939], radius: 1.5}
      - {center: [33.01, 27.809], radius: 1.5}
      - {center: [25.674, 27.693], radius: 1.5}
      - {center: [24.315, 27.058], radius: 1.5}
      - {center: [22.956, 26.423], radius: 1.5}
      - {center: [21.597, 25.788], radius: 1.5}
    oracle: {waypoints: [[31.98, 7.606], [37.125, 27.625], [36.875, 29.375], [36.125, 30.375], [27.375, 38.625], [26.495, 38.586]], planned_length: 36.5942, driven_length: 35.4874, optimal_time: 11.8291, step_limit: 71, oracle_steps: 37, min_clearance: 2.6792, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.7923, dispersion: 1.0811, characteristic_dimension: 9.5053, tortuosity: 1.1631, score: 0.3062}
  - name: v_pocket-hard-002
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [38.31, 36.866], heading: -2.737}
    target: {center: [17.07, 13.546], radius: 2.0}
    obstacles:
      - {center: [26.063, 21.858], radius: 1.5}
      - {center: [26.447, 23.308], radius: 1.5}
      - {center: [26.83, 24.758], radius: 1.5}
      - {center: [27.214, 26.208], radius: 1.5}
      - {center: [27.598, 27.658], radius: 1.5}
      - {center: [27.982, 29.108], radius: 1.5}
      - {center: [28.366, 30.558], radius: 1.5}
      - {center: [28.75, 32.008], radius: 1.5}
      - {center: [29.133, 33.458], radius: 1.5}
      - {center: [29.517, 34.908], radius: 1.5}
      - {center: [29.901, 36.358], radius: 1.5}
      - {center: [27.471, 22.375], radius: 1.5}
      - {center: [28.879, 22.892], radius: 1.5}
      - {center: [30.287, 23.409], radius: 1.5}
      - {center: [31.695, 23.927], radius: 1.5}
      - {center: [33.103, 24.444], radius: 1.5}
      - {center: [34.511, 24.961], radius: 1.5}
      - {center: [35.919, 25.478], radius: 1.5}
      - {center: [37.327, 25.996], radius: 1.5}
      - {center: [38.735, 26.513], radius: 1.5}
      - {center: [40.142, 27.03], radius: 1.5}
    oracle: {waypoints: [[38.31, 36.866], [30.875, 40.375], [28.625, 40.375], [26.875, 39.125], [17.125, 22.125], [17.07, 13.546]], planned_length: 40.7987, driven_length: 40.8408, optimal_time: 13.6136, step_limit: 82, oracle_steps: 43, min_clearance: 2.9246, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.6713, dispersion: 1.4909, characteristic_dimension: 9.517, tortuosity: 1.2934, score: 0.3371}
  - name: v_pocket-hard-003
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 76
    start: {position: [15.954, 11.53], heading: 1.046}
    target: {center: [24.838, 40.87], radius: 2.0}
    obstacles:
      - {center: [22.955, 31.071], radius: 1.5}
      - {center: [23.232, 29.596], radius: 1.5}
      - {center: [23.51, 28.122], radius: 1.5}
      - {center: [23.787, 26.648], radius: 1.5}
      - {center: [24.064, 25.174], radius: 1.5}
      - {center: [24.342, 23.7], radius: 1.5}
      - {center: [24.619, 22.226], radius: 1.5}
      - {center: [24.896, 20.752], radius: 1.5}
      - {center: [25.174, 19.277], radius: 1.5}
      - {center: [25.451, 17.803], radius: 1.5}
      - {center: [25.728, 16.329], radius: 1.5}
      - {center: [21.906, 29.998], radius: 1.5}
      - {center: [20.858, 28.925], radius: 1.5}
      - {center: [19.81, 27.852], radius: 1.5}
      - {center: [18.761, 26.78], radius: 1.5}
      - {center: [17.713, 25.707], radius: 1.5}
      - {center: [16.664, 24.634], radius: 1.5}
      - {center: [15.616, 23.562], radius: 1.5}
      - {center: [14.567, 22.489], radius: 1.5}
      - {center: [13.519, 21.416], radius: 1.5}
      - {center: [12.47, 20.344], radius: 1.5}
    oracle: {waypoints: [[15.954, 11.53], [9.125, 17.875], [8.375, 19.625], [8.375, 21.375], [9.625, 23.375], [24.838, 40.87]], planned_length: 38.5184, driven_length: 37.8303, optimal_time: 12.6101, step_limit: 76, oracle_steps: 41, min_clearance: 2.6739, buffer: 1.0}
    metrics: {closest_obstacle: 2.5204, average_visibility: 6.4412, dispersion: 1.8205, characteristic_dimension: 9.5518, tortuosity: 1.2565, score: 0.3461}
  - name: v_pocket-hard-004
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [25.22, 11.631], heading: 1.308}
    target: {center: [29.275, 41.552], radius: 2.0}
    obstacles:
      - {center: [28.936, 31.904], radius: 1.5}
      - {center: [29.671, 30.742], radius: 1.5}
      - {center: [30.405, 29.579], radius: 1.5}
      - {center: [31.14, 28.417], radius: 1.5}
      - {center: [31.874, 27.254], radius: 1.5}
      - {center: [32.608, 26.092], radius: 1.5}
      - {center: [33.343, 24.93], radius: 1.5}
      - {center: [34.077, 23.767], radius: 1.5}
      - {center: [34.811, 22.605], radius: 1.5}
      - {center: [27.919, 30.979], radius: 1.5}
      - {center: [26.902, 30.054], radius: 1.5}
      - {center: [25.885, 29.129], radius: 1.5}
      - {center: [24.867, 28.204], radius: 1.5}
      - {center: [23.85, 27.279], radius: 1.5}
      - {center: [22.833, 26.354], radius: 1.5}
      - {center: [21.815, 25.429], radius: 1.5}
      - {center: [20.798, 24.504], radius: 1.5}
    oracle: {waypoints: [[25.22, 11.631], [17.125, 22.625], [16.625, 24.625], [17.125, 26.375], [29.275, 41.552]], planned_length: 36.9756, driven_length: 36.6817, optimal_time: 12.2272, step_limit: 74, oracle_steps: 39, min_clearance: 2.3504, buffer: 1.0}
    metrics: {closest_obstacle: 2.5202, average_visibility: 6.5914, dispersion: 1.5839, characteristic_dimension: 9.5471, tortuosity: 1.2246, score: 0.3318}
  - name: v_pocket-hard-005
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [21.076, 8.544], heading: 1.646}
    target: {center: [31.587, 39.997], radius: 2.0}
    obstacles:
      - {center: [27.669, 27.811], radius: 1.5}
      - {center: [28.173, 26.531], radius: 1.5}
      - {center: [28.678, 25.252], radius: 1.5}
      - {center: [29.182, 23.973], radius: 1.5}
      - {center: [29.687, 22.694], radius: 1.5}
      - {center: [30.191, 21.415], radius: 1.5}
      - {center: [30.695, 20.136], radius: 1.5}
      - {center: [31.2, 18.857], radius: 1.5}
      - {center: [31.704, 17.577], radius: 1.5}
      - {center: [26.497, 27.092], radius: 1.5}
      - {center: [25.325, 26.373], radius: 1.5}
      - {center: [24.153, 25.654], radius: 1.5}
      - {center: [22.98, 24.935], radius: 1.5}
      - {center: [21.808, 24.216], radius: 1.5}
      - {center: [20.636, 23.497], radius: 1.5}
      - {center: [19.464, 22.778], radius: 1.5}
      - {center: [18.292, 22.06], radius: 1.5}
    oracle: {waypoints: [[21.076, 8.544], [14.375, 20.875], [14.125, 22.625], [14.875, 24.375], [31.587, 39.997]], planned_length: 40.5824, driven_length: 39.7745, optimal_time: 13.2582, step_limit: 80, oracle_steps: 41, min_clearance: 2.3625, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.6536, dispersion: 1.4512, characteristic_dimension: 9.5216, tortuosity: 1.2237, score: 0.3275}
  - name: v_pocket-hard-006
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [33.156, 40.606], heading: -1.915}
    target: {center: [18.292, 13.611], radius: 2.0}
    obstacles:
      - {center: [23.382, 24.832], radius: 1.5}
      - {center: [23.116, 26.181], radius: 1.5}
      - {center: [22.85, 27.53], radius: 1.5}
      - {center: [22.584, 28.879], radius: 1.5}
      - {center: [22.318, 30.228], radius: 1.5}
      - {center: [22.051, 31.577], radius: 1.5}
      - {center: [21.785, 32.926], radius: 1.5}
      - {center: [21.519, 34.275], radius: 1.5}
      - {center: [21.253, 35.624], radius: 1.5}
      - {center: [24.664, 25.328], radius: 1.5}
      - {center: [25.947, 25.825], radius: 1.5}
      - {center: [27.229, 26.321], radius: 1.5}
      - {center: [28.511, 26.817], radius: 1.5}
      - {center: [29.794, 27.314], radius: 1.5}
      - {center: [31.076, 27.81], radius: 1.5}
      - {center: [32.358, 28.306], radius: 1.5}
      - {center: [33.64, 28.803], radius: 1.5}
    oracle: {waypoints: [[33.156, 40.606], [37.875, 29.125], [37.375, 26.875], [24.125, 13.625], [18.292, 13.611]], planned_length: 39.2892, driven_length: 38.812, optimal_time: 12.9373, step_limit: 78, oracle_steps: 41, min_clearance: 2.5063, buffer: 1.0}
    metrics: {closest_obstacle: 2.5052, average_visibility: 6.7575, dispersion: 1.2075, characteristic_dimension: 9.5065, tortuosity: 1.2749, score: 0.3254}
  - name: v_pocket-hard-007
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 70
    start: {position: [16.331, 36.663], heading: -1.974}
    target: {center: [18.237, 6.676], radius: 2.0}
    obstacles:
      - {center: [16.282, 16.524], radius: 1.5}
      - {center: [14.811, 16.82], radius: 1.5}
      - {center: [13.341, 17.116], radius: 1.5}
      - {center: [11.87, 17.411], radius: 1.5}
      - {center: [10.399, 17.707], radius: 1.5}
      - {center: [17.703, 17.004], radius: 1.5}
      - {center: [19.124, 17.483], radius: 1.5}
      - {center: [20.546, 17.962], radius: 1.5}
      - {center: [21.967, 18.442], radius: 1.5}
    oracle: {waypoints: [[16.331, 36.663], [25.875, 19.875], [26.125, 17.625], [25.125, 15.875], [18.237, 6.676]], planned_length: 35.0827, driven_length: 34.7355, optimal_time: 11.5785, step_limit: 70, oracle_steps: 37, min_clearance: 2.6769, buffer: 1.0}
    metrics: {closest_obstacle: 2.5157, average_visibility: 6.7716, dispersion: 1.2254, characteristic_dimension: 9.5361, tortuosity: 1.1676, score: 0.3101}
  - name: v_pocket-hard-008
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
    start: {position: [36.419, 12.611], heading: 2.259}
    target: {center: [14.598, 38.328], radius: 2.0}
    obstacles:
      - {center: [22.693, 29.898], radius: 1.5}
      - {center: [24.082, 29.332], radius: 1.5}
      - {center: [25.471, 28.765], radius: 1.5}
      - {center: [26.859, 28.199], radius: 1.5}
      - {center: [28.248, 27.632], radius: 1.5}
      - {center: [29.637, 27.066], radius: 1.5}
      - {center: [31.026, 26.5], radius: 1.5}
      - {center: [32.415, 25.933], radius: 1.5}
      - {center: [33.804, 25.367], radius: 1.5}
      - {center: [35.193, 24.8], radius: 1.5}
      - {center: [36.582, 24.234], radius: 1.5}
      - {center: [23.025, 28.435], radius: 1.5}
      - {center: [23.358, 26.973], radius: 1.5}
      - {center: [23.691, 25.51], radius: 1.5}
      - {center: [24.023, 24.047], radius: 1.5}
      - {center: [24.356, 22.585], radius: 1.5}
      - {center: [24.689, 21.122], radius: 1.5}
      - {center: [25.021, 19.66], radius: 1.5}
      - {center: [25.354, 18.197], radius: 1.5}
      - {center: [25.687, 16.734], radius: 1.5}
      - {center: [26.02, 15.272], radius: 1.5}
    oracle: {waypoints: [[36.419, 12.611], [25.375, 11.125], [23.625, 11.875], [14.625, 22.875], [14.598, 38.328]], planned_length: 42.7132, driven_length: 42.1895, optimal_time: 14.0632, step_limit: 85, oracle_steps: 45, min_clearance: 2.6205, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.7924, dispersion: 1.186, characteristic_dimension: 9.5193, tortuosity: 1.2664, score: 0.3226}
  - name: v_pocket-hard-009
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [30.59, 6.355], heading: 2.071}
    target: {center: [26.13, 38.031], radius: 2.0}
    obstacles:
      - {center: [27.905, 26.1], radius: 1.5}
      - {center: [28.927, 25.18], radius: 1.5}
      - {center: [29.949, 24.26], radius: 1.5}
      - {center: [30.971, 23.34], radius: 1.5}
      - {center: [31.993, 22.42], radius: 1.5}
      - {center: [33.015, 21.501], radius: 1.5}
      - {center: [34.037, 20.581], radius: 1.5}
      - {center: [35.06, 19.661], radius: 1.5}
      - {center: [36.082, 18.741], radius: 1.5}
      - {center: [27.177, 24.933], radius: 1.5}
      - {center: [26.448, 23.767], radius: 1.5}
      - {center: [25.72, 22.601], radius: 1.5}
      - {center: [24.992, 21.434], radius: 1.5}
      - {center: [24.263, 20.268], radius: 1.5}
      - {center: [23.535, 19.102], radius: 1.5}
      - {center: [22.807, 17.936], radius: 1.5}
      - {center: [22.078, 16.769], radius: 1.5}
    oracle: {waypoints: [[30.59, 6.355], [39.625, 16.625], [40.125, 18.125], [40.125, 19.875], [39.375, 21.125], [26.13, 38.031]], planned_length: 39.944, driven_length: 38.908, optimal_time: 12.9693, step_limit: 78, oracle_steps: 42, min_clearance: 2.3646, buffer: 1.0}
    metrics: {closest_obstacle: 2.5312, average_visibility: 6.63, dispersion: 1.441, characteristic_dimension: 9.5397, tortuosity: 1.2487, score: 0.33}
  - name: v_pocket-hard-010
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 70
    start: {position: [36.914, 29.455], heading: 3.058}
    target: {center: [6.549, 32.057], radius: 2.0}
    obstacles:
      - {center: [17.941, 29.786], radius: 1.5}
      - {center: [18.452, 31.196], radius: 1.5}
      - {center: [18.962, 32.607], radius: 1.5}
      - {center: [19.473, 34.017], radius: 1.5}
      - {center: [19.983, 35.428], radius: 1.5}
      - {center: [18.204, 28.309], radius: 1.5}
      - {center: [18.467, 26.833], radius: 1.5}
      - {center: [18.73, 25.356], radius: 1.5}
      - {center: [18.994, 23.879], radius: 1.5}
    oracle: {waypoints: [[36.914, 29.455], [21.375, 39.375], [19.375, 39.625], [17.375, 38.625], [6.549, 32.057]], planned_length: 35.3497, driven_length: 34.7041, optimal_time: 11.568, step_limit: 70, oracle_steps: 36, min_clearance: 2.4878, buffer: 1.0}
    metrics: {closest_obstacle: 2.5277, average_visibility: 6.7875, dispersion: 1.1888, characteristic_dimension: 9.5331, tortuosity: 1.1599, score: 0.3072}
  - name: v_pocket-hard-011
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [16.406, 34.206], heading: -0.482}
    target: {center: [38.905, 14.309], radius: 2.0}
    obstacles:
      - {center: [30.373, 20.332], radius: 1.5}
      - {center: [28.999, 20.368], radius: 1.5}
      - {center: [27.624, 20.404], radius: 1.5}
      - {center: [26.25, 20.439], radius: 1.5}
      - {center: [24.875, 20.475], radius: 1.5}
      - {center: [23.501, 20.511], radius: 1.5}
      - {center: [22.126, 20.547], radius: 1.5}
      - {center: [20.752, 20.582], radius: 1.5}
      - {center: [19.377, 20.618], radius: 1.5}
      - {center: [30.17, 21.692], radius: 1.5}
      - {center: [29.966, 23.052], radius: 1.5}
      - {center: [29.763, 24.412], radius: 1.5}
      - {center: [29.559, 25.772], radius: 1.5}
      - {center: [29.356, 27.132], radius: 1.5}
      - {center: [29.152, 28.492], radius: 1.5}
      - {center: [28.949, 29.851], radius: 1.5}
      - {center: [28.745, 31.211], radius: 1.5}
    oracle: {waypoints: [[16.406, 34.206], [29.375, 35.375], [31.375, 34.375], [38.875, 24.375], [38.905, 14.309]], planned_length: 37.8237, driven_length: 37.2492, optimal_time: 12.4164, step_limit: 75, oracle_steps: 39, min_clearance: 2.4772, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.7755, dispersion: 1.1373, characteristic_dimension: 9.513, tortuosity: 1.2593, score: 0.3212}
  - name: v_pocket-hard-012
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [10.12, 20.106], heading: 0.392}
    target: {center: [42.15, 29.418], radius: 2.0}
    obstacles:
      - {center: [29.877, 24.582], radius: 1.5}
      - {center: [29.909, 23.082], radius: 1.5}
      - {center: [29.94, 21.582], radius: 1.5}
      - {center: [29.972, 20.083], radius: 1.5}
      - {center: [30.004, 18.583], radius: 1.5}
      - {center: [29.1, 25.864], radius: 1.5}
      - {center: [28.322, 27.147], radius: 1.5}
      - {center: [27.545, 28.43], radius: 1.5}
      - {center: [26.768, 29.713], radius: 1.5}
    oracle: {waypoints: [[10.12, 20.106], [24.375, 33.125], [26.375, 33.875], [28.375, 33.625], [42.15, 29.418]], planned_length: 37.8601, driven_length: 37.0182, optimal_time: 12.3394, step_limit: 75, oracle_steps: 38, min_clearance: 2.6044, buffer: 1.0}
    metrics: {closest_obstacle: 2.5357, average_visibility: 6.8171, dispersion: 0.9804, characteristic_dimension: 9.5389, tortuosity: 1.135, score: 0.297}
  - name: v_pocket-hard-013
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [40.895, 14.117], heading: 2.566}
    target: {center: [8.212, 17.589], radius: 2.0}
    obstacles:
      - {center: [19.677, 15.644], radius: 1.5}
      - {center: [20.216, 17.044], radius: 1.5}
      - {center: [20.755, 18.444], radius: 1.5}
      - {center: [21.294, 19.844], radius: 1.5}
      - {center: [21.833, 21.244], radius: 1.5}
      - {center: [19.91, 14.163], radius: 1.5}
      - {center: [20.143, 12.681], radius: 1.5}
      - {center: [20.376, 11.199], radius: 1.5}
      - {center: [20.609, 9.717], radius: 1.5}
    oracle: {waypoints: [[40.895, 14.117], [23.375, 25.125], [20.875, 25.375], [8.212, 17.589]], planned_length: 38.0689, driven_length: 37.1208, optimal_time: 12.3736, step_limit: 75, oracle_steps: 38, min_clearance: 2.6215, buffer: 1.0}
    metrics: {closest_obstacle: 2.5156, average_visibility: 6.7961, dispersion: 1.0779, characteristic_dimension: 9.5287, tortuosity: 1.1583, score: 0.3045}
  - name: v_pocket-hard-014
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 77
    start: {position: [34.018, 12.139], heading: 1.134}
    target: {center: [35.822, 44.395], radius: 2.0}
    obstacles:
      - {center: [36.298, 33.827], radius: 1.5}
      - {center: [37.122, 32.726], radius: 1.5}
      - {center: [37.945, 31.625], radius: 1.5}
      - {center: [38.769, 30.524], radius: 1.5}
      - {center: [39.593, 29.423], radius: 1.5}
      - {center: [40.416, 28.322], radius: 1.5}
      - {center: [41.24, 27.221], radius: 1.5}
      - {center: [42.064, 26.12], radius: 1.5}
      - {center: [42.887, 25.019], radius: 1.5}
      - {center: [35.357, 32.825], radius: 1.5}
      - {center: [34.416, 31.822], radius: 1.5}
      - {center: [33.474, 30.82], radius: 1.5}
      - {center: [32.533, 29.818], radius: 1.5}
      - {center: [31.592, 28.815], radius: 1.5}
      - {center: [30.65, 27.813], radius: 1.5}
      - {center: [29.709, 26.811], radius: 1.5}
      - {center: [28.768, 25.808], radius: 1.5}
    oracle: {waypoints: [[34.018, 12.139], [25.125, 23.875], [24.625, 25.875], [25.125, 27.875], [35.822, 44.395]], planned_length: 38.5287, driven_length: 38.2575, optimal_time: 12.7525, step_limit: 77, oracle_steps: 41, min_clearance: 2.3359, buffer: 1.0}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.6461, dispersion: 1.5513, characteristic_dimension: 9.5322, tortuosity: 1.1926, score: 0.3259}
  - name: v_pocket-hard-015
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 76
    start: {position: [14.516, 12.176], heading: 0.985}
    target: {center: [32.724, 37.37], radius: 2.0}
    obstacles:
      - {center: [25.412, 28.974], radius: 1.5}
      - {center: [25.512, 27.603], radius: 1.5}
      - {center: [25.611, 26.232], radius: 1.5}
      - {center: [25.71, 24.86], radius: 1.5}
      - {center: [25.81, 23.489], radius: 1.5}
      - {center: [25.909, 22.117], radius: 1.5}
      - {center: [26.008, 20.746], radius: 1.5}
      - {center: [26.108, 19.375], radius: 1.5}
      - {center: [26.207, 18.003], radius: 1.5}
      - {center: [24.079, 28.638], radius: 1.5}
      - {center: [22.746, 28.302], radius: 1.5}
      - {center: [21.412, 27.966], radius: 1.5}
      - {center: [20.079, 27.63], radius: 1.5}
      - {center: [18.746, 27.295], radius: 1.5}
      - {center: [17.412, 26.959], radius: 1.5}
      - {center: [16.079, 26.623], radius: 1.5}
      - {center: [14.746, 26.287], radius: 1.5}
    oracle: {waypoints: [[14.516, 12.176], [27.875, 14.125], [30.125, 16.125], [32.724, 37.37]], planned_length: 37.9142, driven_length: 37.7982, optimal_time: 12.5994, step_limit: 76, oracle_steps: 40, min_clearance: 2.3977, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.6371, dispersion: 1.4771, characteristic_dimension: 9.511, tortuosity: 1.2197, score: 0.3283}
  - name: v_pocket-hard-016
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 72
    start: {position: [8.906, 34.383], heading: -0.229}
    target: {center: [39.161, 29.369], radius: 2.0}
    obstacles:
      - {center: [28.854, 30.539], radius: 1.5}
      - {center: [28.234, 29.173], radius: 1.5}
      - {center: [27.614, 27.807], radius: 1.5}
      - {center: [26.994, 26.441], radius: 1.5}
      - {center: [26.374, 25.075], radius: 1.5}
      - {center: [28.708, 32.032], radius: 1.5}
      - {center: [28.562, 33.524], radius: 1.5}
      - {center: [28.416, 35.017], radius: 1.5}
      - {center: [28.27, 36.51], radius: 1.5}
    oracle: {waypoints: [[8.906, 34.383], [27.875, 40.625], [29.875, 40.375], [31.125, 39.375], [39.161, 29.369]], planned_length: 36.4194, driven_length: 35.6471, optimal_time: 11.8824, step_limit: 72, oracle_steps: 37, min_clearance: 2.6015, buffer: 1.0}
    metrics: {closest_obstacle: 2.5209, average_visibility: 6.7711, dispersion: 1.1429, characteristic_dimension: 9.5361, tortuosity: 1.1876, score: 0.3107}
  - name: v_pocket-hard-017
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [25.952, 9.293], heading: 1.765}
    target: {center: [27.454, 42.316], radius: 2.0}
    obstacles:
      - {center: [28.093, 29.695], radius: 1.5}
      - {center: [29.523, 29.242], radius: 1.5}
      - {center: [30.953, 28.788], radius: 1.5}
      - {center: [32.383, 28.335], radius: 1.5}
      - {center: [33.812, 27.881], radius: 1.5}
      - {center: [26.628, 29.373], radius: 1.5}
      - {center: [25.163, 29.051], radius: 1.5}
      - {center: [23.698, 28.729], radius: 1.5}
      - {center: [22.233, 28.407], radius: 1.5}
    oracle: {waypoints: [[25.952, 9.293], [18.125, 27.625], [18.375, 30.125], [27.454, 42.316]], planned_length: 37.6457, driven_length: 37.0748, optimal_time: 12.3583, step_limit: 75, oracle_steps: 38, min_clearance: 2.5293, buffer: 1.0}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.812, dispersion: 1.0395, characteristic_dimension: 9.5241, tortuosity: 1.1388, score: 0.3004}
  - name: v_pocket-hard-018
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [27.64, 40.188], heading: -1.541}
    target: {center: [20.987, 7.29], radius: 2.0}
    obstacles:
      - {center: [22.767, 18.304], radius: 1.5}
      - {center: [21.423, 18.972], radius: 1.5}
      - {center: [20.08, 19.639], radius: 1.5}
      - {center: [18.737, 20.307], radius: 1.5}
      - {center: [17.394, 20.975], radius: 1.5}
      - {center: [24.264, 18.397], radius: 1.5}
      - {center: [25.761, 18.491], radius: 1.5}
      - {center: [27.258, 18.584], radius: 1.5}
      - {center: [28.755, 18.677], radius: 1.5}
    oracle: {waypoints: [[27.64, 40.188], [32.875, 18.875], [32.625, 17.125], [31.875, 16.125], [22.875, 7.375], [20.987, 7.29]], planned_length: 39.4066, driven_length: 38.806, optimal_time: 12.9353, step_limit: 78, oracle_steps: 40, min_clearance: 2.613, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.8136, dispersion: 0.9937, characteristic_dimension: 9.5058, tortuosity: 1.1741, score: 0.305}
  - name: v_pocket-hard-019
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 71
    start: {position: [40.217, 21.865], heading: 2.422}
    target: {center: [12.312, 33.42], radius: 2.0}
    obstacles:
      - {center: [22.469, 29.028], radius: 1.5}
      - {center: [23.382, 30.218], radius: 1.5}
      - {center: [24.295, 31.408], radius: 1.5}
      - {center: [25.208, 32.598], radius: 1.5}
      - {center: [26.121, 33.788], radius: 1.5}
      - {center: [22.273, 27.54], radius: 1.5}
      - {center: [22.077, 26.053], radius: 1.5}
      - {center: [21.882, 24.566], radius: 1.5}
      - {center: [21.686, 23.079], radius: 1.5}
    oracle: {waypoints: [[40.217, 21.865], [28.625, 37.125], [26.625, 37.875], [24.375, 37.625], [12.312, 33.42]], planned_length: 36.3383, driven_length: 35.0692, optimal_time: 11.6897, step_limit: 71, oracle_steps: 36, min_clearance: 2.4046, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.7727, dispersion: 1.1837, characteristic_dimension: 9.508, tortuosity: 1.2031, score: 0.315}
  - name: v_pocket-hard-020
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 77
    start: {position: [8.079, 25.806], heading: -0.034}
    target: {center: [40.683, 30.603], radius: 2.0}
    obstacles:
      - {center: [29.488, 28.574], radius: 1.5}
      - {center: [29.314, 27.084], radius: 1.5}
      - {center: [29.141, 25.594], radius: 1.5}
      - {center: [28.968, 24.104], radius: 1.5}
      - {center: [28.795, 22.614], radius: 1.5}
      - {center: [28.893, 29.951], radius: 1.5}
      - {center: [28.298, 31.328], radius: 1.5}
      - {center: [27.703, 32.705], radius: 1.5}
      - {center: [27.108, 34.082], radius: 1.5}
    oracle: {waypoints: [[8.079, 25.806], [25.875, 38.125], [28.375, 38.125], [40.683, 30.603]], planned_length: 38.5684, driven_length: 38.4803, optimal_time: 12.8268, step_limit: 77, oracle_steps: 40, min_clearance: 2.6958, buffer: 1.0}
    metrics: {closest_obstacle: 2.5263, average_visibility: 6.7958, dispersion: 1.0769, characteristic_dimension: 9.5431, tortuosity: 1.1703, score: 0.3056}
  - name: v_pocket-hard-021
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [11.022, 34.738], heading: -0.209}
    target: {center: [36.908, 16.051], radius: 2.0}
    obstacles:
      - {center: [26.848, 22.694], radius: 1.5}
      - {center: [25.364, 22.911], radius: 1.5}
      - {center: [23.88, 23.128], radius: 1.5}
      - {center: [22.396, 23.345], radius: 1.5}
      - {center: [20.911, 23.563], radius: 1.5}
      - {center: [19.427, 23.78], radius: 1.5}
      - {center: [17.943, 23.997], radius: 1.5}
      - {center: [16.459, 24.214], radius: 1.5}
      - {center: [14.975, 24.431], radius: 1.5}
      - {center: [13.49, 24.649], radius: 1.5}
      - {center: [12.006, 24.866], radius: 1.5}
      - {center: [26.175, 24.034], radius: 1.5}
      - {center: [25.501, 25.375], radius: 1.5}
      - {center: [24.828, 26.715], radius: 1.5}
      - {center: [24.155, 28.055], radius: 1.5}
      - {center: [23.481, 29.396], radius: 1.5}
      - {center: [22.808, 30.736], radius: 1.5}
      - {center: [22.134, 32.076], radius: 1.5}
      - {center: [21.461, 33.417], radius: 1.5}
      - {center: [20.788, 34.757], radius: 1.5}
      - {center: [20.114, 36.097], radius: 1.5}
    oracle: {waypoints: [[11.022, 34.738], [18.875, 40.125], [21.375, 40.125], [23.125, 38.875], [36.908, 16.051]], planned_length: 40.8365, driven_length: 40.0924, optimal_time: 13.3641, step_limit: 81, oracle_steps: 42, min_clearance: 2.6044, buffer: 1.0}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.4657, dispersion: 1.7455, characteristic_dimension: 9.529, tortuosity: 1.2791, score: 0.347}
  - name: v_pocket-hard-022
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 73
    start: {position: [5.877, 24.045], heading: 0.385}
    target: {center: [36.29, 23.028], radius: 2.0}
    obstacles:
      - {center: [24.617, 23.373], radius: 1.5}
      - {center: [24.18, 21.938], radius: 1.5}
      - {center: [23.744, 20.502], radius: 1.5}
      - {center: [23.307, 19.067], radius: 1.5}
      - {center: [22.871, 17.632], radius: 1.5}
      - {center: [24.277, 24.834], radius: 1.5}
      - {center: [23.937, 26.295], radius: 1.5}
      - {center: [23.598, 27.756], radius: 1.5}
      - {center: [23.258, 29.217], radius: 1.5}
    oracle: {waypoints: [[5.877, 24.045], [21.875, 33.125], [23.875, 33.375], [25.625, 32.625], [36.29, 23.028]], planned_length: 36.662, driven_length: 36.1004, optimal_time: 12.0335, step_limit: 73, oracle_steps: 37, min_clearance: 2.4793, buffer: 1.0}
    metrics: {closest_obstacle: 2.5501, average_visibility: 6.7768, dispersion: 1.2432, characteristic_dimension: 9.565, tortuosity: 1.2048, score: 0.3139}
  - name: v_pocket-hard-023
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [20.648, 10.495], heading: 0.996}
    target: {center: [32.108, 39.303], radius: 2.0}
    obstacles:
      - {center: [28.571, 29.539], radius: 1.5}
      - {center: [28.723, 28.047], radius: 1.5}
      - {center: [28.875, 26.555], radius: 1.5}
      - {center: [29.027, 25.062], radius: 1.5}
      - {center: [29.178, 23.57], radius: 1.5}
      - {center: [29.33, 22.078], radius: 1.5}
      - {center: [29.482, 20.585], radius: 1.5}
      - {center: [29.634, 19.093], radius: 1.5}
      - {center: [29.786, 17.601], radius: 1.5}
      - {center: [29.937, 16.109], radius: 1.5}
      - {center: [30.089, 14.616], radius: 1.5}
      - {center: [27.436, 28.559], radius: 1.5}
      - {center: [26.301, 27.579], radius: 1.5}
      - {center: [25.165, 26.598], radius: 1.5}
      - {center: [24.03, 25.618], radius: 1.5}
      - {center: [22.895, 24.638], radius: 1.5}
      - {center: [21.759, 23.658], radius: 1.5}
      - {center: [20.624, 22.677], radius: 1.5}
      - {center: [19.488, 21.697], radius: 1.5}
      - {center: [18.353, 20.717], radius: 1.5}
      - {center: [17.218, 19.736], radius: 1.5}
    oracle: {waypoints: [[20.648, 10.495], [13.625, 17.625], [13.125, 19.375], [13.375, 21.375], [14.625, 22.875], [32.108, 39.303]], planned_length: 39.7864, driven_length: 39.7889, optimal_time: 13.263, step_limit: 80, oracle_steps: 43, min_clearance: 2.468, buffer: 1.0}
    metrics: {closest_obstacle: 2.5035, average_visibility: 6.4239, dispersion: 1.7267, characteristic_dimension: 9.5155, tortuosity: 1.2833, score: 0.3488}
  - name: v_pocket-hard-024
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [39.897, 19.447], heading: 2.597}
    target: {center: [10.492, 32.582], radius: 2.0}
    obstacles:
      - {center: [21.731, 26.615], radius: 1.5}
      - {center: [23.228, 26.705], radius: 1.5}
      - {center: [24.725, 26.795], radius: 1.5}
      - {center: [26.223, 26.884], radius: 1.5}
      - {center: [27.72, 26.974], radius: 1.5}
      - {center: [29.217, 27.064], radius: 1.5}
      - {center: [30.715, 27.153], radius: 1.5}
      - {center: [32.212, 27.243], radius: 1.5}
      - {center: [33.709, 27.333], radius: 1.5}
      - {center: [35.207, 27.423], radius: 1.5}
      - {center: [36.704, 27.512], radius: 1.5}
      - {center: [22.663, 25.44], radius: 1.5}
      - {center: [23.595, 24.265], radius: 1.5}
      - {center: [24.528, 23.09], radius: 1.5}
      - {center: [25.46, 21.915], radius: 1.5}
      - {center: [26.392, 20.74], radius: 1.5}
      - {center: [27.325, 19.565], radius: 1.5}
      - {center: [28.257, 18.39], radius: 1.5}
      - {center: [29.189, 17.215], radius: 1.5}
      - {center: [30.122, 16.04], radius: 1.5}
      - {center: [31.054, 14.865], radius: 1.5}
    oracle: {waypoints: [[39.897, 19.447], [40.875, 28.125], [39.875, 30.125], [36.625, 32.625], [10.492, 32.582]], planned_length: 41.2023, driven_length: 40.2711, optimal_time: 13.4237, step_limit: 81, oracle_steps: 43, min_clearance: 2.9143, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.6141, dispersion: 1.7349, characteristic_dimension: 9.5157, tortuosity: 1.2794, score: 0.343}
  - name: v_pocket-hard-025
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [39.804, 33.453], heading: -2.357}
    target: {center: [11.897, 14.281], radius: 2.0}
    obstacles:
      - {center: [22.273, 20.335], radius: 1.5}
      - {center: [22.64, 21.66], radius: 1.5}
      - {center: [23.008, 22.985], radius: 1.5}
      - {center: [23.376, 24.31], radius: 1.5}
      - {center: [23.743, 25.635], radius: 1.5}
      - {center: [24.111, 26.96], radius: 1.5}
      - {center: [24.479, 28.285], radius: 1.5}
      - {center: [24.847, 29.61], radius: 1.5}
      - {center: [25.214, 30.935], radius: 1.5}
      - {center: [23.641, 20.203], radius: 1.5}
      - {center: [25.01, 20.071], radius: 1.5}
      - {center: [26.379, 19.939], radius: 1.5}
      - {center: [27.747, 19.807], radius: 1.5}
      - {center: [29.116, 19.675], radius: 1.5}
      - {center: [30.484, 19.543], radius: 1.5}
      - {center: [31.853, 19.411], radius: 1.5}
      - {center: [33.222, 19.279], radius: 1.5}
    oracle: {waypoints: [[39.804, 33.453], [24.625, 35.125], [22.625, 34.125], [11.875, 20.375], [11.897, 14.281]], planned_length: 41.0544, driven_length: 40.4884, optimal_time: 13.4961, step_limit: 81, oracle_steps: 43, min_clearance: 2.3509, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.7671, dispersion: 1.1566, characteristic_dimension: 9.5175, tortuosity: 1.2125, score: 0.3156}
  - name: v_pocket-hard-026
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 76
    start: {position: [9.608, 28.911], heading: 0.069}
    target: {center: [41.9, 32.173], radius: 2.0}
    obstacles:
      - {center: [31.102, 30.825], radius: 1.5}
      - {center: [30.861, 29.344], radius: 1.5}
      - {center: [30.621, 27.864], radius: 1.5}
      - {center: [30.38, 26.383], radius: 1.5}
      - {center: [30.14, 24.902], radius: 1.5}
      - {center: [30.57, 32.227], radius: 1.5}
      - {center: [30.038, 33.63], radius: 1.5}
      - {center: [29.506, 35.032], radius: 1.5}
      - {center: [28.975, 36.435], radius: 1.5}
    oracle: {waypoints: [[9.608, 28.911], [27.625, 40.375], [29.625, 40.625], [31.625, 39.625], [41.9, 32.173]], planned_length: 38.2995, driven_length: 37.7778, optimal_time: 12.5926, step_limit: 76, oracle_steps: 39, min_clearance: 2.6842, buffer: 1.0}
    metrics: {closest_obstacle: 2.5386, average_visibility: 6.7901, dispersion: 1.1097, characteristic_dimension: 9.5488, tortuosity: 1.18, score: 0.3074}
  - name: v_pocket-hard-027
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [37.632, 19.378], heading: 2.723}
    target: {center: [10.534, 36.138], radius: 2.0}
    obstacles:
      - {center: [20.494, 31.596], radius: 1.5}
      - {center: [21.855, 31.793], radius: 1.5}
      - {center: [23.216, 31.991], radius: 1.5}
      - {center: [24.577, 32.188], radius: 1.5}
      - {center: [25.937, 32.386], radius: 1.5}
      - {center: [27.298, 32.584], radius: 1.5}
      - {center: [28.659, 32.781], radius: 1.5}
      - {center: [30.02, 32.979], radius: 1.5}
      - {center: [31.38, 33.176], radius: 1.5}
      - {center: [20.925, 30.29], radius: 1.5}
      - {center: [21.356, 28.984], radius: 1.5}
      - {center: [21.787, 27.678], radius: 1.5}
      - {center: [22.218, 26.373], radius: 1.5}
      - {center: [22.649, 25.067], radius: 1.5}
      - {center: [23.08, 23.761], radius: 1.5}
      - {center: [23.511, 22.456], radius: 1.5}
      - {center: [23.941, 21.15], radius: 1.5}
    oracle: {waypoints: [[37.632, 19.378], [24.125, 17.125], [22.625, 17.125], [20.625, 18.625], [10.534, 36.138]], planned_length: 37.9058, driven_length: 37.4542, optimal_time: 12.4847, step_limit: 75, oracle_steps: 39, min_clearance: 2.2864, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.6473, dispersion: 1.4771, characteristic_dimension: 9.5276, tortuosity: 1.1897, score: 0.3238}
  - name: v_pocket-hard-028
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [36.037, 14.001], heading: 2.156}
    target: {center: [12.751, 35.099], radius: 2.0}
    obstacles:
      - {center: [20.68, 26.469], radius: 1.5}
      - {center: [22.131, 26.089], radius: 1.5}
      - {center: [23.582, 25.708], radius: 1.5}
      - {center: [25.033, 25.328], radius: 1.5}
      - {center: [26.484, 24.948], radius: 1.5}
      - {center: [27.935, 24.568], radius: 1.5}
      - {center: [29.386, 24.188], radius: 1.5}
      - {center: [30.837, 23.808], radius: 1.5}
      - {center: [32.288, 23.428], radius: 1.5}
      - {center: [33.739, 23.048], radius: 1.5}
      - {center: [35.191, 22.668], radius: 1.5}
      - {center: [21.201, 25.062], radius: 1.5}
      - {center: [21.722, 23.655], radius: 1.5}
      - {center: [22.243, 22.249], radius: 1.5}
      - {center: [22.764, 20.842], radius: 1.5}
      - {center: [23.285, 19.435], radius: 1.5}
      - {center: [23.806, 18.029], radius: 1.5}
      - {center: [24.327, 16.622], radius: 1.5}
      - {center: [24.847, 15.216], radius: 1.5}
      - {center: [25.368, 13.809], radius: 1.5}
      - {center: [25.889, 12.402], radius: 1.5}
    oracle: {waypoints: [[36.037, 14.001], [39.375, 22.125], [39.125, 24.125], [37.625, 26.125], [12.751, 35.099]], planned_length: 39.7419, driven_length: 39.6762, optimal_time: 13.2254, step_limit: 80, oracle_steps: 42, min_clearance: 2.7238, buffer: 1.0}
    metrics: {closest_obstacle: 2.5214, average_visibility: 6.4906, dispersion: 1.75, characteristic_dimension: 9.5508, tortuosity: 1.2648, score: 0.3439}
  - name: v_pocket-hard-029
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [9.284, 21.877], heading: -0.561}
    target: {center: [42.076, 19.408], radius: 2.0}
    obstacles:
      - {center: [30.586, 19.588], radius: 1.5}
      - {center: [29.469, 18.786], radius: 1.5}
      - {center: [28.353, 17.984], radius: 1.5}
      - {center: [27.236, 17.181], radius: 1.5}
      - {center: [26.119, 16.379], radius: 1.5}
      - {center: [25.003, 15.577], radius: 1.5}
      - {center: [23.886, 14.775], radius: 1.5}
      - {center: [22.769, 13.972], radius: 1.5}
      - {center: [21.653, 13.17], radius: 1.5}
      - {center: [29.602, 20.549], radius: 1.5}
      - {center: [28.618, 21.509], radius: 1.5}
      - {center: [27.634, 22.47], radius: 1.5}
      - {center: [26.65, 23.43], radius: 1.5}
      - {center: [25.666, 24.39], radius: 1.5}
      - {center: [24.682, 25.351], radius: 1.5}
      - {center: [23.698, 26.311], radius: 1.5}
      - {center: [22.714, 27.272], radius: 1.5}
    oracle: {waypoints: [[9.284, 21.877], [21.125, 31.125], [23.375, 31.375], [25.125, 30.625], [42.076, 19.408]], planned_length: 39.5185, driven_length: 38.9071, optimal_time: 12.969, step_limit: 78, oracle_steps: 42, min_clearance: 2.2919, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.6517, dispersion: 1.425, characteristic_dimension: 9.5213, tortuosity: 1.2017, score: 0.324}
  - name: v_pocket-hard-030
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [14.002, 11.728], heading: 1.808}
    target: {center: [19.749, 42.615], radius: 2.0}
    obstacles:
      - {center: [17.829, 30.618], radius: 1.5}
      - {center: [18.506, 29.421], radius: 1.5}
      - {center: [19.182, 28.224], radius: 1.5}
      - {center: [19.858, 27.027], radius: 1.5}
      - {center: [20.534, 25.83], radius: 1.5}
      - {center: [21.211, 24.632], radius: 1.5}
      - {center: [21.887, 23.435], radius: 1.5}
      - {center: [22.563, 22.238], radius: 1.5}
      - {center: [23.239, 21.041], radius: 1.5}
      - {center: [16.768, 29.745], radius: 1.5}
      - {center: [15.706, 28.871], radius: 1.5}
      - {center: [14.644, 27.997], radius: 1.5}
      - {center: [13.583, 27.123], radius: 1.5}
      - {center: [12.521, 26.249], radius: 1.5}
      - {center: [11.46, 25.375], radius: 1.5}
      - {center: [10.398, 24.501], radius: 1.5}
      - {center: [9.337, 23.627], radius: 1.5}
    oracle: {waypoints: [[14.002, 11.728], [5.625, 21.625], [5.125, 24.125], [5.875, 25.875], [19.749, 42.615]], planned_length: 39.1618, driven_length: 38.794, optimal_time: 12.9313, step_limit: 78, oracle_steps: 40, min_clearance: 2.5582, buffer: 1.0}
    metrics: {closest_obstacle: 2.5326, average_visibility: 6.6082, dispersion: 1.8481, characteristic_dimension: 7.8376, tortuosity: 1.2465, score: 0.3714}
  - name: v_pocket-hard-031
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 70
    start: {position: [30.87, 8.549], heading: 1.103}
    target: {center: [33.149, 39.024], radius: 2.0}
    obstacles:
      - {center: [33.744, 28.267], radius: 1.5}
      - {center: [35.16, 27.772], radius: 1.5}
      - {center: [36.576, 27.277], radius: 1.5}
      - {center: [37.992, 26.782], radius: 1.5}
      - {center: [39.407, 26.287], radius: 1.5}
      - {center: [32.27, 27.988], radius: 1.5}
      - {center: [30.796, 27.709], radius: 1.5}
      - {center: [29.322, 27.43], radius: 1.5}
      - {center: [27.849, 27.151], radius: 1.5}
    oracle: {waypoints: [[30.87, 8.549], [23.625, 26.875], [24.125, 29.125], [33.149, 39.024]], planned_length: 35.4059, driven_length: 34.8925, optimal_time: 11.6308, step_limit: 70, oracle_steps: 37, min_clearance: 2.5739, buffer: 1.0}
    metrics: {closest_obstacle: 2.5298, average_visibility: 6.7864, dispersion: 1.1189, characteristic_dimension: 9.5322, tortuosity: 1.1586, score: 0.3052}
  - name: v_pocket-hard-032
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [32.313, 9.733], heading: 1.677}
    target: {center: [30.723, 41.176], radius: 2.0}
    obstacles:
      - {center: [31.663, 29.258], radius: 1.5}
      - {center: [33.129, 28.944], radius: 1.5}
      - {center: [34.596, 28.629], radius: 1.5}
      - {center: [36.063, 28.315], radius: 1.5}
      - {center: [37.529, 28.0], radius: 1.5}
      - {center: [30.235, 28.797], radius: 1.5}
      - {center: [28.808, 28.336], radius: 1.5}
      - {center: [27.381, 27.875], radius: 1.5}
      - {center: [25.953, 27.415], radius: 1.5}
    oracle: {waypoints: [[32.313, 9.733], [21.875, 26.375], [21.875, 28.375], [22.875, 30.125], [30.723, 41.176]], planned_length: 37.2143, driven_length: 36.7832, optimal_time: 12.2611, step_limit: 74, oracle_steps: 38, min_clearance: 2.4857, buffer: 1.0}
    metrics: {closest_obstacle: 2.5092, average_visibility: 6.7867, dispersion: 1.12, characteristic_dimension: 9.5377, tortuosity: 1.182, score: 0.3093}
  - name: v_pocket-hard-033
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [25.609, 8.554], heading: 2.255}
    target: {center: [15.487, 37.551], radius: 2.0}
    obstacles:
      - {center: [20.032, 27.917], radius: 1.5}
      - {center: [21.214, 27.213], radius: 1.5}
      - {center: [22.395, 26.51], radius: 1.5}
      - {center: [23.577, 25.807], radius: 1.5}
      - {center: [24.758, 25.104], radius: 1.5}
      - {center: [25.94, 24.401], radius: 1.5}
      - {center: [27.122, 23.697], radius: 1.5}
      - {center: [28.303, 22.994], radius: 1.5}
      - {center: [29.485, 22.291], radius: 1.5}
      - {center: [19.545, 26.631], radius: 1.5}
      - {center: [19.057, 25.345], radius: 1.5}
      - {center: [18.57, 24.059], radius: 1.5}
      - {center: [18.083, 22.774], radius: 1.5}
      - {center: [17.595, 21.488], radius: 1.5}
      - {center: [17.108, 20.202], radius: 1.5}
      - {center: [16.621, 18.916], radius: 1.5}
      - {center: [16.133, 17.631], radius: 1.5}
    oracle: {waypoints: [[25.609, 8.554], [13.625, 14.375], [12.375, 15.875], [12.125, 17.125], [12.125, 18.875], [15.487, 37.551]], planned_length: 37.2764, driven_length: 36.8423, optimal_time: 12.2808, step_limit: 74, oracle_steps: 38, min_clearance: 2.4301, buffer: 1.0}
    metrics: {closest_obstacle: 2.509, average_visibility: 6.6292, dispersion: 1.4967, characteristic_dimension: 9.5108, tortuosity: 1.2137, score: 0.3282}
  - name: v_pocket-hard-034
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [15.969, 38.49], heading: -0.866}
    target: {center: [32.281, 10.901], radius: 2.0}
    obstacles:
      - {center: [26.184, 20.729], radius: 1.5}
      - {center: [24.887, 21.186], radius: 1.5}
      - {center: [23.591, 21.643], radius: 1.5}
      - {center: [22.294, 22.1], radius: 1.5}
      - {center: [20.997, 22.557], radius: 1.5}
      - {center: [19.7, 23.014], radius: 1.5}
      - {center: [18.403, 23.471], radius: 1.5}
      - {center: [17.106, 23.928], radius: 1.5}
      - {center: [15.809, 24.384], radius: 1.5}
      - {center: [26.409, 22.086], radius: 1.5}
      - {center: [26.634, 23.442], radius: 1.5}
      - {center: [26.859, 24.799], radius: 1.5}
      - {center: [27.083, 26.155], radius: 1.5}
      - {center: [27.308, 27.512], radius: 1.5}
      - {center: [27.533, 28.868], radius: 1.5}
      - {center: [27.758, 30.225], radius: 1.5}
      - {center: [27.982, 31.581], radius: 1.5}
    oracle: {waypoints: [[15.969, 38.49], [29.625, 35.375], [30.625, 34.625], [32.375, 32.875], [32.281, 10.901]], planned_length: 39.7058, driven_length: 39.3185, optimal_time: 13.1062, step_limit: 79, oracle_steps: 41, min_clearance: 2.332, buffer: 1.0}
    metrics: {closest_obstacle: 2.521, average_visibility: 6.6607, dispersion: 1.5, characteristic_dimension: 9.5224, tortuosity: 1.2389, score: 0.33}
  - name: v_pocket-hard-035
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [10.596, 16.741], heading: 0.242}
    target: {center: [40.567, 32.784], radius: 2.0}
    obstacles:
      - {center: [29.473, 26.531], radius: 1.5}
      - {center: [28.962, 25.254], radius: 1.5}
      - {center: [28.45, 23.978], radius: 1.5}
      - {center: [27.938, 22.702], radius: 1.5}
      - {center: [27.427, 21.425], radius: 1.5}
      - {center: [26.915, 20.149], radius: 1.5}
      - {center: [26.404, 18.873], radius: 1.5}
      - {center: [25.892, 17.596], radius: 1.5}
      - {center: [25.381, 16.32], radius: 1.5}
      - {center: [28.127, 26.813], radius: 1.5}
      - {center: [26.782, 27.095], radius: 1.5}
      - {center: [25.436, 27.377], radius: 1.5}
      - {center: [24.09, 27.659], radius: 1.5}
      - {center: [22.745, 27.941], radius: 1.5}
      - {center: [21.399, 28.224], radius: 1.5}
      - {center: [20.053, 28.506], radius: 1.5}
      - {center: [18.707, 28.788], radius: 1.5}
    oracle: {waypoints: [[10.596, 16.741], [15.125, 30.875], [17.125, 32.875], [40.567, 32.784]], planned_length: 41.1125, driven_length: 40.3107, optimal_time: 13.4369, step_limit: 81, oracle_steps: 43, min_clearance: 2.3053, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.6701, dispersion: 1.4096, characteristic_dimension: 9.5093, tortuosity: 1.2094, score: 0.3243}
  - name: v_pocket-hard-036
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [37.428, 13.251], heading: 2.692}
    target: {center: [12.383, 34.573], radius: 2.0}
    obstacles:
      - {center: [20.667, 28.068], radius: 1.5}
      - {center: [22.129, 27.733], radius: 1.5}
      - {center: [23.591, 27.398], radius: 1.5}
      - {center: [25.053, 27.063], radius: 1.5}
      - {center: [26.515, 26.728], radius: 1.5}
      - {center: [27.977, 26.393], radius: 1.5}
      - {center: [29.44, 26.058], radius: 1.5}
      - {center: [30.902, 25.722], radius: 1.5}
      - {center: [32.364, 25.387], radius: 1.5}
      - {center: [33.826, 25.052], radius: 1.5}
      - {center: [35.288, 24.717], radius: 1.5}
      - {center: [21.231, 26.678], radius: 1.5}
      - {center: [21.795, 25.289], radius: 1.5}
      - {center: [22.359, 23.899], radius: 1.5}
      - {center: [22.923, 22.509], radius: 1.5}
      - {center: [23.488, 21.119], radius: 1.5}
      - {center: [24.052, 19.729], radius: 1.5}
      - {center: [24.616, 18.339], radius: 1.5}
      - {center: [25.18, 16.949], radius: 1.5}
      - {center: [25.744, 15.559], radius: 1.5}
      - {center: [26.308, 14.169], radius: 1.5}
    oracle: {waypoints: [[37.428, 13.251], [26.875, 10.125], [25.125, 10.125], [23.625, 11.125], [12.375, 24.875], [12.383, 34.573]], planned_length: 42.0229, driven_length: 41.9466, optimal_time: 13.9822, step_limit: 84, oracle_steps: 44, min_clearance: 2.6035, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.725, dispersion: 1.3647, characteristic_dimension: 9.5173, tortuosity: 1.2776, score: 0.3304}
  - name: v_pocket-hard-037
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [34.403, 41.907], heading: -1.581}
    target: {center: [25.435, 10.917], radius: 2.0}
    obstacles:
      - {center: [28.001, 21.905], radius: 1.5}
      - {center: [27.706, 23.376], radius: 1.5}
      - {center: [27.41, 24.847], radius: 1.5}
      - {center: [27.115, 26.317], radius: 1.5}
      - {center: [26.819, 27.788], radius: 1.5}
      - {center: [26.524, 29.258], radius: 1.5}
      - {center: [26.228, 30.729], radius: 1.5}
      - {center: [25.933, 32.2], radius: 1.5}
      - {center: [25.637, 33.67], radius: 1.5}
      - {center: [25.342, 35.141], radius: 1.5}
      - {center: [25.047, 36.611], radius: 1.5}
      - {center: [29.036, 22.991], radius: 1.5}
      - {center: [30.072, 24.076], radius: 1.5}
      - {center: [31.107, 25.162], radius: 1.5}
      - {center: [32.142, 26.247], radius: 1.5}
      - {center: [33.177, 27.333], radius: 1.5}
      - {center: [34.212, 28.419], radius: 1.5}
      - {center: [35.247, 29.504], radius: 1.5}
      - {center: [36.283, 30.59], radius: 1.5}
      - {center: [37.318, 31.675], radius: 1.5}
      - {center: [38.353, 32.761], radius: 1.5}
    oracle: {waypoints: [[34.403, 41.907], [41.625, 35.375], [42.375, 33.625], [42.375, 31.625], [41.625, 30.375], [25.435, 10.917]], planned_length: 40.4121, driven_length: 40.0276, optimal_time: 13.3425, step_limit: 81, oracle_steps: 42, min_clearance: 2.5817, buffer: 1.0}
    metrics: {closest_obstacle: 2.5221, average_visibility: 6.4661, dispersion: 1.7301, characteristic_dimension: 9.5224, tortuosity: 1.2526, score: 0.3431}
  - name: v_pocket-hard-038
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 77
    start: {position: [5.755, 28.868], heading: -0.396}
    target: {center: [38.852, 30.359], radius: 2.0}
    obstacles:
      - {center: [25.633, 29.712], radius: 1.5}
      - {center: [25.31, 28.247], radius: 1.5}
      - {center: [24.987, 26.782], radius: 1.5}
      - {center: [24.665, 25.317], radius: 1.5}
      - {center: [24.342, 23.852], radius: 1.5}
      - {center: [25.179, 31.141], radius: 1.5}
      - {center: [24.726, 32.571], radius: 1.5}
      - {center: [24.273, 34.001], radius: 1.5}
      - {center: [23.82, 35.431], radius: 1.5}
    oracle: {waypoints: [[5.755, 28.868], [23.125, 19.875], [24.625, 19.625], [26.625, 20.375], [38.852, 30.359]], planned_length: 39.0021, driven_length: 38.1208, optimal_time: 12.7069, step_limit: 77, oracle_steps: 39, min_clearance: 2.5353, buffer: 1.0}
    metrics: {closest_obstacle: 2.5576, average_visibility: 6.8056, dispersion: 1.1139, characteristic_dimension: 9.559, tortuosity: 1.1772, score: 0.3058}
  - name: v_pocket-hard-039
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 75
    start: {position: [14.779, 13.235], heading: 1.796}
    target: {center: [20.978, 43.16], radius: 2.0}
    obstacles:
      - {center: [18.032, 33.726], radius: 1.5}
      - {center: [18.683, 32.515], radius: 1.5}
      - {center: [19.335, 31.305], radius: 1.5}
      - {center: [19.987, 30.094], radius: 1.5}
      - {center: [20.639, 28.883], radius: 1.5}
      - {center: [21.291, 27.673], radius: 1.5}
      - {center: [21.942, 26.462], radius: 1.5}
      - {center: [22.594, 25.251], radius: 1.5}
      - {center: [23.246, 24.041], radius: 1.5}
      - {center: [16.952, 32.874], radius: 1.5}
      - {center: [15.873, 32.022], radius: 1.5}
      - {center: [14.794, 31.17], radius: 1.5}
      - {center: [13.715, 30.318], radius: 1.5}
      - {center: [12.636, 29.465], radius: 1.5}
      - {center: [11.557, 28.613], radius: 1.5}
      - {center: [10.478, 27.761], radius: 1.5}
      - {center: [9.399, 26.909], radius: 1.5}
    oracle: {waypoints: [[14.779, 13.235], [26.125, 21.125], [27.125, 22.625], [27.375, 24.875], [20.978, 43.16]], planned_length: 37.258, driven_length: 37.0123, optimal_time: 12.3374, step_limit: 75, oracle_steps: 40, min_clearance: 2.3293, buffer: 1.0}
    metrics: {closest_obstacle: 2.5119, average_visibility: 6.6105, dispersion: 1.5894, characteristic_dimension: 9.5271, tortuosity: 1.2192, score: 0.3313}
  - name: v_pocket-hard-040
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [14.665, 36.397], heading: -0.68}
    target: {center: [36.524, 13.955], radius: 2.0}
    obstacles:
      - {center: [30.113, 21.347], radius: 1.5}
      - {center: [28.688, 21.817], radius: 1.5}
      - {center: [27.263, 22.287], radius: 1.5}
      - {center: [25.839, 22.757], radius: 1.5}
      - {center: [24.414, 23.226], radius: 1.5}
      - {center: [22.99, 23.696], radius: 1.5}
      - {center: [21.565, 24.166], radius: 1.5}
      - {center: [20.141, 24.636], radius: 1.5}
      - {center: [18.716, 25.106], radius: 1.5}
      - {center: [17.292, 25.576], radius: 1.5}
      - {center: [15.867, 26.046], radius: 1.5}
      - {center: [29.68, 22.783], radius: 1.5}
      - {center: [29.248, 24.22], radius: 1.5}
      - {center: [28.816, 25.656], radius: 1.5}
      - {center: [28.384, 27.093], radius: 1.5}
      - {center: [27.952, 28.529], radius: 1.5}
      - {center: [27.519, 29.965], radius: 1.5}
      - {center: [27.087, 31.402], radius: 1.5}
      - {center: [26.655, 32.838], radius: 1.5}
      - {center: [26.223, 34.274], radius: 1.5}
      - {center: [25.791, 35.711], radius: 1.5}
    oracle: {waypoints: [[14.665, 36.397], [11.625, 25.875], [12.375, 23.875], [22.375, 13.875], [36.524, 13.955]], planned_length: 41.3797, driven_length: 40.8069, optimal_time: 13.6023, step_limit: 82, oracle_steps: 44, min_clearance: 2.6777, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.7801, dispersion: 1.4491, characteristic_dimension: 9.5057, tortuosity: 1.3208, score: 0.3363}
  - name: v_pocket-hard-041
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [30.818, 42.814], heading: -1.633}
    target: {center: [36.105, 10.373], radius: 2.0}
    obstacles:
      - {center: [33.291, 23.489], radius: 1.5}
      - {center: [32.393, 24.691], radius: 1.5}
      - {center: [31.496, 25.893], radius: 1.5}
      - {center: [30.598, 27.095], radius: 1.5}
      - {center: [29.7, 28.296], radius: 1.5}
      - {center: [28.803, 29.498], radius: 1.5}
      - {center: [27.905, 30.7], radius: 1.5}
      - {center: [27.007, 31.902], radius: 1.5}
      - {center: [26.11, 33.103], radius: 1.5}
      - {center: [25.212, 34.305], radius: 1.5}
      - {center: [24.315, 35.507], radius: 1.5}
      - {center: [33.76, 24.914], radius: 1.5}
      - {center: [34.23, 26.338], radius: 1.5}
      - {center: [34.7, 27.763], radius: 1.5}
      - {center: [35.169, 29.188], radius: 1.5}
      - {center: [35.639, 30.612], radius: 1.5}
      - {center: [36.108, 32.037], radius: 1.5}
      - {center: [36.578, 33.461], radius: 1.5}
      - {center: [37.047, 34.886], radius: 1.5}
      - {center: [37.517, 36.311], radius: 1.5}
      - {center: [37.987, 37.735], radius: 1.5}
    oracle: {waypoints: [[30.818, 42.814], [39.875, 41.625], [41.375, 40.125], [42.125, 38.125], [41.625, 35.375], [36.105, 10.373]], planned_length: 41.7912, driven_length: 41.4359, optimal_time: 13.812, step_limit: 83, oracle_steps: 45, min_clearance: 2.8021, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.5211, dispersion: 1.6213, characteristic_dimension: 9.5132, tortuosity: 1.2714, score: 0.342}
  - name: v_pocket-hard-042
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [25.112, 42.184], heading: -1.374}
    target: {center: [21.811, 12.16], radius: 2.0}
    obstacles:
      - {center: [22.034, 21.529], radius: 1.5}
      - {center: [21.271, 22.673], radius: 1.5}
      - {center: [20.508, 23.816], radius: 1.5}
      - {center: [19.744, 24.96], radius: 1.5}
      - {center: [18.981, 26.104], radius: 1.5}
      - {center: [18.217, 27.247], radius: 1.5}
      - {center: [17.454, 28.391], radius: 1.5}
      - {center: [16.691, 29.534], radius: 1.5}
      - {center: [15.927, 30.678], radius: 1.5}
      - {center: [23.028, 22.48], radius: 1.5}
      - {center: [24.022, 23.43], radius: 1.5}
      - {center: [25.015, 24.38], radius: 1.5}
      - {center: [26.009, 25.331], radius: 1.5}
      - {center: [27.003, 26.281], radius: 1.5}
      - {center: [27.996, 27.232], radius: 1.5}
      - {center: [28.99, 28.182], radius: 1.5}
      - {center: [29.984, 29.132], radius: 1.5}
    oracle: {waypoints: [[25.112, 42.184], [33.875, 30.625], [34.125, 28.375], [33.125, 26.375], [21.811, 12.16]], planned_length: 37.173, driven_length: 36.7522, optimal_time: 12.2507, step_limit: 74, oracle_steps: 38, min_clearance: 2.3372, buffer: 1.0}
    metrics: {closest_obstacle: 2.5045, average_visibility: 6.5898, dispersion: 1.5867, characteristic_dimension: 9.5265, tortuosity: 1.2307, score: 0.3337}
  - name: v_pocket-hard-043
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [41.333, 23.464], heading: -2.982}
    target: {center: [9.806, 13.6], radius: 2.0}
    obstacles:
      - {center: [22.854, 17.151], radius: 1.5}
      - {center: [23.917, 18.209], radius: 1.5}
      - {center: [24.98, 19.268], radius: 1.5}
      - {center: [26.043, 20.326], radius: 1.5}
      - {center: [27.106, 21.384], radius: 1.5}
      - {center: [28.169, 22.443], radius: 1.5}
      - {center: [29.232, 23.501], radius: 1.5}
      - {center: [30.295, 24.559], radius: 1.5}
      - {center: [31.358, 25.618], radius: 1.5}
      - {center: [32.421, 26.676], radius: 1.5}
      - {center: [33.484, 27.734], radius: 1.5}
      - {center: [24.331, 16.887], radius: 1.5}
      - {center: [25.807, 16.624], radius: 1.5}
      - {center: [27.284, 16.36], radius: 1.5}
      - {center: [28.761, 16.096], radius: 1.5}
      - {center: [30.237, 15.832], radius: 1.5}
      - {center: [31.714, 15.569], radius: 1.5}
      - {center: [33.191, 15.305], radius: 1.5}
      - {center: [34.667, 15.041], radius: 1.5}
      - {center: [36.144, 14.777], radius: 1.5}
      - {center: [37.62, 14.514], radius: 1.5}
    oracle: {waypoints: [[41.333, 23.464], [36.375, 30.625], [34.875, 31.625], [32.625, 31.875], [30.875, 30.875], [9.806, 13.6]], planned_length: 42.0378, driven_length: 41.3207, optimal_time: 13.7736, step_limit: 83, oracle_steps: 44, min_clearance: 2.7771, buffer: 1.0}
    metrics: {closest_obstacle: 2.5095, average_visibility: 6.5182, dispersion: 1.6824, characteristic_dimension: 9.5373, tortuosity: 1.2726, score: 0.3431}
  - name: v_pocket-hard-044
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [26.93, 9.758], heading: 0.843}
    target: {center: [33.988, 42.437], radius: 2.0}
    obstacles:
      - {center: [31.811, 29.935], radius: 1.5}
      - {center: [33.145, 29.249], radius: 1.5}
      - {center: [34.48, 28.564], radius: 1.5}
      - {center: [35.814, 27.879], radius: 1.5}
      - {center: [37.148, 27.193], radius: 1.5}
      - {center: [30.313, 29.861], radius: 1.5}
      - {center: [28.815, 29.788], radius: 1.5}
      - {center: [27.316, 29.714], radius: 1.5}
      - {center: [25.818, 29.64], radius: 1.5}
    oracle: {waypoints: [[26.93, 9.758], [21.625, 29.625], [22.125, 31.625], [33.125, 42.375], [33.988, 42.437]], planned_length: 38.8705, driven_length: 38.5198, optimal_time: 12.8399, step_limit: 78, oracle_steps: 41, min_clearance: 2.6947, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.8127, dispersion: 1.0191, characteristic_dimension: 9.5026, tortuosity: 1.1627, score: 0.3042}
  - name: v_pocket-hard-045
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 72
    start: {position: [11.928, 27.633], heading: -0.062}
    target: {center: [39.507, 15.008], radius: 2.0}
    obstacles:
      - {center: [29.845, 18.119], radius: 1.5}
      - {center: [28.52, 17.753], radius: 1.5}
      - {center: [27.194, 17.388], radius: 1.5}
      - {center: [25.868, 17.023], radius: 1.5}
      - {center: [24.543, 16.658], radius: 1.5}
      - {center: [23.217, 16.292], radius: 1.5}
      - {center: [21.892, 15.927], radius: 1.5}
      - {center: [20.566, 15.562], radius: 1.5}
      - {center: [19.24, 15.197], radius: 1.5}
      - {center: [29.255, 19.361], radius: 1.5}
      - {center: [28.666, 20.603], radius: 1.5}
      - {center: [28.076, 21.845], radius: 1.5}
      - {center: [27.486, 23.087], radius: 1.5}
      - {center: [26.896, 24.329], radius: 1.5}
      - {center: [26.306, 25.571], radius: 1.5}
      - {center: [25.716, 26.813], radius: 1.5}
      - {center: [25.126, 28.055], radius: 1.5}
    oracle: {waypoints: [[11.928, 27.633], [24.625, 32.125], [26.125, 32.125], [27.875, 31.125], [39.507, 15.008]], planned_length: 36.8599, driven_length: 35.8223, optimal_time: 11.9408, step_limit: 72, oracle_steps: 37, min_clearance: 2.4172, buffer: 1.0}
    metrics: {closest_obstacle: 2.5058, average_visibility: 6.607, dispersion: 1.5168, characteristic_dimension: 9.5075, tortuosity: 1.2152, score: 0.3297}
  - name: v_pocket-hard-046
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 76
    start: {position: [8.371, 18.433], heading: 0.406}
    target: {center: [41.096, 26.984], radius: 2.0}
    obstacles:
      - {center: [27.548, 24.828], radius: 1.5}
      - {center: [27.539, 23.328], radius: 1.5}
      - {center: [27.53, 21.828], radius: 1.5}
      - {center: [27.52, 20.328], radius: 1.5}
      - {center: [27.511, 18.828], radius: 1.5}
      - {center: [26.807, 26.131], radius: 1.5}
      - {center: [26.065, 27.435], radius: 1.5}
      - {center: [25.323, 28.739], radius: 1.5}
      - {center: [24.581, 30.042], radius: 1.5}
    oracle: {waypoints: [[8.371, 18.433], [27.875, 14.625], [29.875, 15.375], [41.096, 26.984]], planned_length: 38.1538, driven_length: 37.5506, optimal_time: 12.5169, step_limit: 76, oracle_steps: 39, min_clearance: 2.6141, buffer: 1.0}
    metrics: {closest_obstacle: 2.5554, average_visibility: 6.8208, dispersion: 1.013, characteristic_dimension: 9.5682, tortuosity: 1.128, score: 0.2953}
  - name: v_pocket-hard-047
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [10.453, 21.722], heading: -0.235}
    target: {center: [41.311, 16.448], radius: 2.0}
    obstacles:
      - {center: [30.133, 18.781], radius: 1.5}
      - {center: [29.506, 17.418], radius: 1.5}
      - {center: [28.879, 16.055], radius: 1.5}
      - {center: [28.253, 14.692], radius: 1.5}
      - {center: [27.626, 13.33], radius: 1.5}
      - {center: [29.994, 20.274], radius: 1.5}
      - {center: [29.856, 21.768], radius: 1.5}
      - {center: [29.717, 23.261], radius: 1.5}
      - {center: [29.579, 24.755], radius: 1.5}
    oracle: {waypoints: [[10.453, 21.722], [26.125, 9.375], [28.125, 9.125], [29.875, 9.875], [41.311, 16.448]], planned_length: 37.0613, driven_length: 36.8345, optimal_time: 12.2782, step_limit: 74, oracle_steps: 38, min_clearance: 2.5332, buffer: 1.0}
    metrics: {closest_obstacle: 2.5357, average_visibility: 6.788, dispersion: 1.1067, characteristic_dimension: 9.5536, tortuosity: 1.1839, score: 0.308}
  - name: v_pocket-hard-048
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [31.006, 12.871], heading: 2.206}
    target: {center: [14.594, 40.241], radius: 2.0}
    obstacles:
      - {center: [19.817, 29.412], radius: 1.5}
      - {center: [21.096, 28.627], radius: 1.5}
      - {center: [22.374, 27.842], radius: 1.5}
      - {center: [23.652, 27.058], radius: 1.5}
      - {center: [24.93, 26.273], radius: 1.5}
      - {center: [26.209, 25.488], radius: 1.5}
      - {center: [27.487, 24.703], radius: 1.5}
      - {center: [28.765, 23.918], radius: 1.5}
      - {center: [30.043, 23.133], radius: 1.5}
      - {center: [31.322, 22.348], radius: 1.5}
      - {center: [32.6, 21.564], radius: 1.5}
      - {center: [19.908, 27.915], radius: 1.5}
      - {center: [19.998, 26.418], radius: 1.5}
      - {center: [20.088, 24.92], radius: 1.5}
      - {center: [20.178, 23.423], radius: 1.5}
      - {center: [20.269, 21.926], radius: 1.5}
      - {center: [20.359, 20.428], radius: 1.5}
      - {center: [20.449, 18.931], radius: 1.5}
      - {center: [20.539, 17.434], radius: 1.5}
      - {center: [20.63, 15.937], radius: 1.5}
      - {center: [20.72, 14.439], radius: 1.5}
    oracle: {waypoints: [[31.006, 12.871], [36.375, 19.875], [36.625, 21.375], [36.625, 22.875], [35.125, 24.875], [14.594, 40.241]], planned_length: 39.9902, driven_length: 39.9737, optimal_time: 13.3246, step_limit: 80, oracle_steps: 43, min_clearance: 2.8531, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.5075, dispersion: 1.7019, characteristic_dimension: 9.5255, tortuosity: 1.2531, score: 0.3419}
  - name: v_pocket-hard-049
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 74
    start: {position: [13.399, 13.487], heading: 0.729}
    target: {center: [39.954, 28.229], radius: 2.0}
    obstacles:
      - {center: [28.912, 23.1], radius: 1.5}
      - {center: [29.275, 21.644], radius: 1.5}
      - {center: [29.639, 20.189], radius: 1.5}
      - {center: [30.003, 18.734], radius: 1.5}
      - {center: [30.367, 17.279], radius: 1.5}
      - {center: [27.869, 24.178], radius: 1.5}
      - {center: [26.826, 25.256], radius: 1.5}
      - {center: [25.784, 26.335], radius: 1.5}
      - {center: [24.741, 27.413], radius: 1.5}
    oracle: {waypoints: [[13.399, 13.487], [31.125, 13.125], [32.625, 13.875], [39.875, 21.125], [39.954, 28.229]], planned_length: 36.7642, driven_length: 36.6003, optimal_time: 12.2001, step_limit: 74, oracle_steps: 39, min_clearance: 2.5317, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.8382, dispersion: 0.953, characteristic_dimension: 9.5067, tortuosity: 1.2104, score: 0.3084}
