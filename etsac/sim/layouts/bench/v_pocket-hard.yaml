layouts:
  - name: v_pocket-hard-000
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [34.372, 8.642], heading: 1.572}
    target: {center: [23.166, 38.447], radius: 2.0}
    obstacles:
      - {center: [26.96, 26.38], radius: 1.5}
      - {center: [28.076, 25.378], radius: 1.5}
      - {center: [29.193, 24.376], radius: 1.5}
      - {center: [30.309, 23.375], radius: 1.5}
      - {center: [31.426, 22.373], radius: 1.5}
      - {center: [32.542, 21.371], radius: 1.5}
      - {center: [33.659, 20.37], radius: 1.5}
      - {center: [34.776, 19.368], radius: 1.5}
      - {center: [35.892, 18.366], radius: 1.5}
      - {center: [37.009, 17.365], radius: 1.5}
      - {center: [38.125, 16.363], radius: 1.5}
      - {center: [26.78, 24.891], radius: 1.5}
      - {center: [26.6, 23.401], radius: 1.5}
      - {center: [26.419, 21.912], radius: 1.5}
      - {center: [26.239, 20.423], radius: 1.5}
      - {center: [26.059, 18.934], radius: 1.5}
      - {center: [25.879, 17.445], radius: 1.5}
      - {center: [25.699, 15.956], radius: 1.5}
      - {center: [25.519, 14.467], radius: 1.5}
      - {center: [25.339, 12.977], radius: 1.5}
      - {center: [25.159, 11.488], radius: 1.5}
    oracle: {waypoints: [[34.372, 8.642], [41.5, 12.625], [42.625, 14.125], [43.125, 15.875], [42.875, 18.0], [41.75, 19.875], [23.166, 38.447]], planned_length: 42.4599, driven_length: 41.5187, optimal_time: 13.8396, step_limit: 84, oracle_steps: 47, min_clearance: 3.6372, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4091, average_visibility: 6.6416, dispersion: 1.8129, characteristic_dimension: 10.3792, tortuosity: 1.3335, trap_depth: 10.4376, score: 0.4183}
  - name: v_pocket-hard-001
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [31.98, 7.606], heading: 1.939}
    target: {center: [26.495, 38.586], radius: 2.0}
    obstacles:
      - {center: [27.033, 28.328], radius: 1.5}
      - {center: [27.947, 27.138], radius: 1.5}
      - {center: [28.861, 25.949], radius: 1.5}
      - {center: [29.775, 24.759], radius: 1.5}
      - {center: [30.689, 23.57], radius: 1.5}
      - {center: [31.603, 22.381], radius: 1.5}
      - {center: [32.517, 21.191], radius: 1.5}
      - {center: [33.431, 20.002], radius: 1.5}
      - {center: [34.345, 18.813], radius: 1.5}
      - {center: [35.259, 17.623], radius: 1.5}
      - {center: [36.173, 16.434], radius: 1.5}
      - {center: [26.583, 26.897], radius: 1.5}
      - {center: [26.133, 25.466], radius: 1.5}
      - {center: [25.683, 24.035], radius: 1.5}
      - {center: [25.233, 22.604], radius: 1.5}
      - {center: [24.783, 21.173], radius: 1.5}
      - {center: [24.333, 19.742], radius: 1.5}
      - {center: [23.882, 18.311], radius: 1.5}
      - {center: [23.432, 16.881], radius: 1.5}
      - {center: [22.982, 15.45], radius: 1.5}
      - {center: [22.532, 14.019], radius: 1.5}
    oracle: {waypoints: [[31.98, 7.606], [40.25, 13.5], [41.125, 15.625], [40.625, 18.75], [26.495, 38.586]], planned_length: 39.9724, driven_length: 39.3912, optimal_time: 13.1304, step_limit: 79, oracle_steps: 45, min_clearance: 3.4686, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2557, average_visibility: 6.607, dispersion: 1.764, characteristic_dimension: 10.3036, tortuosity: 1.2705, trap_depth: 10.3213, score: 0.4177}
  - name: v_pocket-hard-002
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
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
    oracle: {waypoints: [[38.31, 36.866], [31.0, 41.25], [28.375, 41.125], [26.0, 39.5], [17.125, 22.125], [17.07, 13.546]], planned_length: 42.1191, driven_length: 41.3651, optimal_time: 13.7884, step_limit: 83, oracle_steps: 47, min_clearance: 3.6163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2607, average_visibility: 6.7681, dispersion: 1.4824, characteristic_dimension: 10.297, tortuosity: 1.3353, trap_depth: 10.2968, score: 0.4143}
  - name: v_pocket-hard-003
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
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
    oracle: {waypoints: [[15.954, 11.53], [8.5, 17.25], [7.5, 19.625], [7.625, 21.625], [9.0, 24.0], [24.838, 40.87]], planned_length: 39.8605, driven_length: 38.6487, optimal_time: 12.8829, step_limit: 78, oracle_steps: 45, min_clearance: 3.4649, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3358, average_visibility: 6.5813, dispersion: 1.8261, characteristic_dimension: 10.3597, tortuosity: 1.3003, trap_depth: 10.3949, score: 0.4194}
  - name: v_pocket-hard-004
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [25.22, 11.631], heading: 1.308}
    target: {center: [29.275, 41.552], radius: 2.0}
    obstacles:
      - {center: [28.936, 31.904], radius: 1.5}
      - {center: [29.444, 30.493], radius: 1.5}
      - {center: [29.952, 29.081], radius: 1.5}
      - {center: [30.459, 27.67], radius: 1.5}
      - {center: [30.967, 26.258], radius: 1.5}
      - {center: [31.475, 24.847], radius: 1.5}
      - {center: [31.982, 23.435], radius: 1.5}
      - {center: [32.49, 22.024], radius: 1.5}
      - {center: [32.998, 20.612], radius: 1.5}
      - {center: [33.505, 19.201], radius: 1.5}
      - {center: [34.013, 17.79], radius: 1.5}
      - {center: [28.071, 30.679], radius: 1.5}
      - {center: [27.206, 29.453], radius: 1.5}
      - {center: [26.341, 28.228], radius: 1.5}
      - {center: [25.476, 27.003], radius: 1.5}
      - {center: [24.611, 25.777], radius: 1.5}
      - {center: [23.746, 24.552], radius: 1.5}
      - {center: [22.881, 23.326], radius: 1.5}
      - {center: [22.016, 22.101], radius: 1.5}
      - {center: [21.151, 20.875], radius: 1.5}
      - {center: [20.286, 19.65], radius: 1.5}
    oracle: {waypoints: [[25.22, 11.631], [17.125, 15.75], [15.875, 17.25], [15.25, 19.875], [16.0, 22.25], [29.275, 41.552]], planned_length: 39.6506, driven_length: 39.1671, optimal_time: 13.0557, step_limit: 79, oracle_steps: 45, min_clearance: 3.3771, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3484, average_visibility: 6.5748, dispersion: 1.8375, characteristic_dimension: 10.3874, tortuosity: 1.3132, trap_depth: 10.3538, score: 0.4202}
  - name: v_pocket-hard-005
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
    start: {position: [21.076, 8.544], heading: 1.646}
    target: {center: [31.587, 39.997], radius: 2.0}
    obstacles:
      - {center: [27.669, 27.811], radius: 1.5}
      - {center: [27.904, 26.329], radius: 1.5}
      - {center: [28.139, 24.848], radius: 1.5}
      - {center: [28.375, 23.366], radius: 1.5}
      - {center: [28.61, 21.885], radius: 1.5}
      - {center: [28.845, 20.403], radius: 1.5}
      - {center: [29.08, 18.922], radius: 1.5}
      - {center: [29.315, 17.44], radius: 1.5}
      - {center: [29.551, 15.959], radius: 1.5}
      - {center: [29.786, 14.478], radius: 1.5}
      - {center: [30.021, 12.996], radius: 1.5}
      - {center: [26.59, 26.768], radius: 1.5}
      - {center: [25.512, 25.726], radius: 1.5}
      - {center: [24.433, 24.683], radius: 1.5}
      - {center: [23.354, 23.641], radius: 1.5}
      - {center: [22.276, 22.599], radius: 1.5}
      - {center: [21.197, 21.556], radius: 1.5}
      - {center: [20.119, 20.514], radius: 1.5}
      - {center: [19.04, 19.471], radius: 1.5}
      - {center: [17.961, 18.429], radius: 1.5}
      - {center: [16.883, 17.387], radius: 1.5}
    oracle: {waypoints: [[21.076, 8.544], [12.875, 14.375], [12.0, 16.25], [12.125, 19.0], [13.125, 20.75], [31.587, 39.997]], planned_length: 43.5702, driven_length: 42.4161, optimal_time: 14.1387, step_limit: 85, oracle_steps: 47, min_clearance: 3.5715, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2779, average_visibility: 6.6335, dispersion: 1.6818, characteristic_dimension: 10.3283, tortuosity: 1.3138, trap_depth: 10.5561, score: 0.4187}
  - name: v_pocket-hard-006
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [33.156, 40.606], heading: -1.915}
    target: {center: [18.292, 13.611], radius: 2.0}
    obstacles:
      - {center: [23.382, 24.832], radius: 1.5}
      - {center: [23.417, 26.332], radius: 1.5}
      - {center: [23.452, 27.831], radius: 1.5}
      - {center: [23.487, 29.331], radius: 1.5}
      - {center: [23.522, 30.83], radius: 1.5}
      - {center: [23.557, 32.33], radius: 1.5}
      - {center: [23.593, 33.83], radius: 1.5}
      - {center: [23.628, 35.329], radius: 1.5}
      - {center: [23.663, 36.829], radius: 1.5}
      - {center: [23.698, 38.328], radius: 1.5}
      - {center: [23.733, 39.828], radius: 1.5}
      - {center: [24.631, 25.663], radius: 1.5}
      - {center: [25.879, 26.495], radius: 1.5}
      - {center: [27.128, 27.326], radius: 1.5}
      - {center: [28.376, 28.158], radius: 1.5}
      - {center: [29.625, 28.989], radius: 1.5}
      - {center: [30.873, 29.82], radius: 1.5}
      - {center: [32.122, 30.652], radius: 1.5}
      - {center: [33.37, 31.483], radius: 1.5}
      - {center: [34.619, 32.315], radius: 1.5}
      - {center: [35.867, 33.146], radius: 1.5}
    oracle: {waypoints: [[33.156, 40.606], [39.5, 36.625], [40.625, 34.75], [40.625, 31.5], [39.25, 29.375], [18.292, 13.611]], planned_length: 41.6821, driven_length: 41.3363, optimal_time: 13.7788, step_limit: 83, oracle_steps: 48, min_clearance: 3.5756, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2582, average_visibility: 6.6439, dispersion: 1.75, characteristic_dimension: 10.2588, tortuosity: 1.3526, trap_depth: 10.3781, score: 0.4251}
  - name: v_pocket-hard-007
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 77
    start: {position: [16.331, 36.663], heading: -1.974}
    target: {center: [18.237, 6.676], radius: 2.0}
    obstacles:
      - {center: [16.282, 16.524], radius: 1.5}
      - {center: [15.506, 17.808], radius: 1.5}
      - {center: [14.731, 19.092], radius: 1.5}
      - {center: [13.955, 20.376], radius: 1.5}
      - {center: [13.179, 21.66], radius: 1.5}
      - {center: [12.404, 22.944], radius: 1.5}
      - {center: [11.628, 24.228], radius: 1.5}
      - {center: [10.853, 25.512], radius: 1.5}
      - {center: [10.077, 26.796], radius: 1.5}
      - {center: [9.301, 28.08], radius: 1.5}
      - {center: [8.526, 29.364], radius: 1.5}
      - {center: [16.889, 17.896], radius: 1.5}
      - {center: [17.495, 19.268], radius: 1.5}
      - {center: [18.102, 20.64], radius: 1.5}
      - {center: [18.709, 22.011], radius: 1.5}
      - {center: [19.316, 23.383], radius: 1.5}
      - {center: [19.923, 24.755], radius: 1.5}
      - {center: [20.53, 26.127], radius: 1.5}
      - {center: [21.137, 27.499], radius: 1.5}
      - {center: [21.743, 28.87], radius: 1.5}
      - {center: [22.35, 30.242], radius: 1.5}
    oracle: {waypoints: [[16.331, 36.663], [25.0, 34.5], [26.875, 32.375], [27.375, 30.375], [27.125, 28.75], [18.237, 6.676]], planned_length: 39.2706, driven_length: 38.3454, optimal_time: 12.7818, step_limit: 77, oracle_steps: 45, min_clearance: 3.4646, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2733, average_visibility: 6.5804, dispersion: 1.8868, characteristic_dimension: 10.3108, tortuosity: 1.3069, trap_depth: 10.525, score: 0.4239}
  - name: v_pocket-hard-008
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 86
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
    oracle: {waypoints: [[36.419, 12.611], [25.0, 10.375], [23.0, 11.25], [14.625, 22.875], [14.598, 38.328]], planned_length: 43.5996, driven_length: 42.6862, optimal_time: 14.2287, step_limit: 86, oracle_steps: 49, min_clearance: 3.2163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1098, average_visibility: 6.8469, dispersion: 1.1705, characteristic_dimension: 10.1714, tortuosity: 1.2927, trap_depth: 10.3616, score: 0.4083}
  - name: v_pocket-hard-009
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [30.59, 6.355], heading: 2.071}
    target: {center: [26.13, 38.031], radius: 2.0}
    obstacles:
      - {center: [27.905, 26.1], radius: 1.5}
      - {center: [28.776, 24.879], radius: 1.5}
      - {center: [29.648, 23.658], radius: 1.5}
      - {center: [30.519, 22.437], radius: 1.5}
      - {center: [31.391, 21.216], radius: 1.5}
      - {center: [32.262, 19.995], radius: 1.5}
      - {center: [33.133, 18.774], radius: 1.5}
      - {center: [34.005, 17.553], radius: 1.5}
      - {center: [34.876, 16.332], radius: 1.5}
      - {center: [35.747, 15.111], radius: 1.5}
      - {center: [36.619, 13.89], radius: 1.5}
      - {center: [27.405, 24.685], radius: 1.5}
      - {center: [26.904, 23.271], radius: 1.5}
      - {center: [26.404, 21.857], radius: 1.5}
      - {center: [25.904, 20.443], radius: 1.5}
      - {center: [25.403, 19.029], radius: 1.5}
      - {center: [24.903, 17.615], radius: 1.5}
      - {center: [24.403, 16.201], radius: 1.5}
      - {center: [23.902, 14.787], radius: 1.5}
      - {center: [23.402, 13.373], radius: 1.5}
      - {center: [22.902, 11.959], radius: 1.5}
    oracle: {waypoints: [[30.59, 6.355], [20.875, 7.375], [19.0, 8.75], [18.0, 10.875], [18.125, 13.5], [26.13, 38.031]], planned_length: 42.8741, driven_length: 41.8537, optimal_time: 13.9512, step_limit: 84, oracle_steps: 47, min_clearance: 3.4485, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2706, average_visibility: 6.6056, dispersion: 2.0231, characteristic_dimension: 10.2912, tortuosity: 1.3403, trap_depth: 10.5729, score: 0.4297}
  - name: v_pocket-hard-010
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [36.914, 29.455], heading: 3.058}
    target: {center: [6.549, 32.057], radius: 2.0}
    obstacles:
      - {center: [17.941, 29.786], radius: 1.5}
      - {center: [19.326, 30.363], radius: 1.5}
      - {center: [20.711, 30.939], radius: 1.5}
      - {center: [22.096, 31.516], radius: 1.5}
      - {center: [23.48, 32.092], radius: 1.5}
      - {center: [24.865, 32.669], radius: 1.5}
      - {center: [26.25, 33.245], radius: 1.5}
      - {center: [27.635, 33.821], radius: 1.5}
      - {center: [29.02, 34.398], radius: 1.5}
      - {center: [30.404, 34.974], radius: 1.5}
      - {center: [31.789, 35.551], radius: 1.5}
      - {center: [19.208, 28.982], radius: 1.5}
      - {center: [20.474, 28.179], radius: 1.5}
      - {center: [21.741, 27.375], radius: 1.5}
      - {center: [23.007, 26.571], radius: 1.5}
      - {center: [24.274, 25.768], radius: 1.5}
      - {center: [25.54, 24.964], radius: 1.5}
      - {center: [26.807, 24.16], radius: 1.5}
      - {center: [28.073, 23.356], radius: 1.5}
      - {center: [29.34, 22.553], radius: 1.5}
      - {center: [30.606, 21.749], radius: 1.5}
    oracle: {waypoints: [[36.914, 29.455], [36.375, 37.625], [34.375, 39.875], [32.125, 40.625], [29.75, 40.125], [6.549, 32.057]], planned_length: 40.5607, driven_length: 39.3518, optimal_time: 13.1173, step_limit: 79, oracle_steps: 46, min_clearance: 3.4476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2128, average_visibility: 6.6191, dispersion: 1.8293, characteristic_dimension: 10.2196, tortuosity: 1.3309, trap_depth: 10.341, score: 0.4273}
  - name: v_pocket-hard-011
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [16.406, 34.206], heading: -0.482}
    target: {center: [38.905, 14.309], radius: 2.0}
    obstacles:
      - {center: [30.373, 20.332], radius: 1.5}
      - {center: [28.918, 20.695], radius: 1.5}
      - {center: [27.462, 21.058], radius: 1.5}
      - {center: [26.007, 21.42], radius: 1.5}
      - {center: [24.551, 21.783], radius: 1.5}
      - {center: [23.096, 22.145], radius: 1.5}
      - {center: [21.64, 22.508], radius: 1.5}
      - {center: [20.185, 22.87], radius: 1.5}
      - {center: [18.729, 23.233], radius: 1.5}
      - {center: [17.274, 23.595], radius: 1.5}
      - {center: [15.818, 23.958], radius: 1.5}
      - {center: [29.835, 21.733], radius: 1.5}
      - {center: [29.298, 23.133], radius: 1.5}
      - {center: [28.76, 24.533], radius: 1.5}
      - {center: [28.222, 25.933], radius: 1.5}
      - {center: [27.684, 27.334], radius: 1.5}
      - {center: [27.146, 28.734], radius: 1.5}
      - {center: [26.608, 30.134], radius: 1.5}
      - {center: [26.07, 31.534], radius: 1.5}
      - {center: [25.533, 32.935], radius: 1.5}
      - {center: [24.995, 34.335], radius: 1.5}
    oracle: {waypoints: [[16.406, 34.206], [23.5, 39.125], [26.5, 39.125], [28.0, 38.375], [38.875, 25.875], [38.905, 14.309]], planned_length: 41.4442, driven_length: 40.659, optimal_time: 13.553, step_limit: 82, oracle_steps: 47, min_clearance: 3.6496, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2894, average_visibility: 6.8256, dispersion: 1.2216, characteristic_dimension: 10.2939, tortuosity: 1.3799, trap_depth: 10.3692, score: 0.4107}
  - name: v_pocket-hard-012
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [10.12, 20.106], heading: 0.392}
    target: {center: [42.15, 29.418], radius: 2.0}
    obstacles:
      - {center: [29.877, 24.582], radius: 1.5}
      - {center: [28.793, 23.545], radius: 1.5}
      - {center: [27.708, 22.508], radius: 1.5}
      - {center: [26.624, 21.472], radius: 1.5}
      - {center: [25.54, 20.435], radius: 1.5}
      - {center: [24.456, 19.399], radius: 1.5}
      - {center: [23.371, 18.362], radius: 1.5}
      - {center: [22.287, 17.326], radius: 1.5}
      - {center: [21.203, 16.289], radius: 1.5}
      - {center: [20.119, 15.253], radius: 1.5}
      - {center: [19.034, 14.216], radius: 1.5}
      - {center: [28.406, 24.875], radius: 1.5}
      - {center: [26.935, 25.169], radius: 1.5}
      - {center: [25.464, 25.462], radius: 1.5}
      - {center: [23.993, 25.756], radius: 1.5}
      - {center: [22.522, 26.05], radius: 1.5}
      - {center: [21.051, 26.343], radius: 1.5}
      - {center: [19.58, 26.637], radius: 1.5}
      - {center: [18.109, 26.931], radius: 1.5}
      - {center: [16.638, 27.224], radius: 1.5}
      - {center: [15.167, 27.518], radius: 1.5}
    oracle: {waypoints: [[10.12, 20.106], [10.625, 29.625], [11.75, 31.25], [14.375, 32.5], [42.15, 29.418]], planned_length: 42.3617, driven_length: 41.9755, optimal_time: 13.9918, step_limit: 84, oracle_steps: 48, min_clearance: 3.4861, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1476, average_visibility: 6.6621, dispersion: 1.6725, characteristic_dimension: 10.1519, tortuosity: 1.27, trap_depth: 10.1885, score: 0.42}
  - name: v_pocket-hard-013
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [40.895, 14.117], heading: 2.566}
    target: {center: [8.212, 17.589], radius: 2.0}
    obstacles:
      - {center: [19.677, 15.644], radius: 1.5}
      - {center: [21.073, 16.193], radius: 1.5}
      - {center: [22.469, 16.741], radius: 1.5}
      - {center: [23.866, 17.289], radius: 1.5}
      - {center: [25.262, 17.837], radius: 1.5}
      - {center: [26.658, 18.386], radius: 1.5}
      - {center: [28.054, 18.934], radius: 1.5}
      - {center: [29.45, 19.482], radius: 1.5}
      - {center: [30.847, 20.03], radius: 1.5}
      - {center: [32.243, 20.578], radius: 1.5}
      - {center: [33.639, 21.127], radius: 1.5}
      - {center: [20.927, 14.815], radius: 1.5}
      - {center: [22.177, 13.986], radius: 1.5}
      - {center: [23.427, 13.157], radius: 1.5}
      - {center: [24.676, 12.327], radius: 1.5}
      - {center: [25.926, 11.498], radius: 1.5}
      - {center: [27.176, 10.669], radius: 1.5}
      - {center: [28.426, 9.84], radius: 1.5}
      - {center: [29.676, 9.01], radius: 1.5}
      - {center: [30.926, 8.181], radius: 1.5}
      - {center: [32.176, 7.352], radius: 1.5}
    oracle: {waypoints: [[40.895, 14.117], [37.75, 24.0], [36.5, 25.25], [33.375, 26.125], [8.212, 17.589]], planned_length: 41.9557, driven_length: 40.7013, optimal_time: 13.5671, step_limit: 82, oracle_steps: 45, min_clearance: 3.3416, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2419, average_visibility: 6.6054, dispersion: 1.6686, characteristic_dimension: 10.268, tortuosity: 1.2765, trap_depth: 10.5473, score: 0.4174}
  - name: v_pocket-hard-014
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [34.018, 12.139], heading: 1.134}
    target: {center: [35.822, 44.395], radius: 2.0}
    obstacles:
      - {center: [36.298, 33.827], radius: 1.5}
      - {center: [36.915, 32.46], radius: 1.5}
      - {center: [37.533, 31.093], radius: 1.5}
      - {center: [38.15, 29.726], radius: 1.5}
      - {center: [38.767, 28.358], radius: 1.5}
      - {center: [39.384, 26.991], radius: 1.5}
      - {center: [40.002, 25.624], radius: 1.5}
      - {center: [40.619, 24.257], radius: 1.5}
      - {center: [41.236, 22.89], radius: 1.5}
      - {center: [41.853, 21.523], radius: 1.5}
      - {center: [42.471, 20.156], radius: 1.5}
      - {center: [35.532, 32.537], radius: 1.5}
      - {center: [34.766, 31.247], radius: 1.5}
      - {center: [34.001, 29.958], radius: 1.5}
      - {center: [33.235, 28.668], radius: 1.5}
      - {center: [32.469, 27.378], radius: 1.5}
      - {center: [31.703, 26.088], radius: 1.5}
      - {center: [30.937, 24.799], radius: 1.5}
      - {center: [30.171, 23.509], radius: 1.5}
      - {center: [29.406, 22.219], radius: 1.5}
      - {center: [28.64, 20.929], radius: 1.5}
    oracle: {waypoints: [[34.018, 12.139], [25.0, 17.5], [23.75, 19.875], [23.875, 22.5], [35.822, 44.395]], planned_length: 40.7454, driven_length: 40.1335, optimal_time: 13.3778, step_limit: 81, oracle_steps: 46, min_clearance: 3.4223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3089, average_visibility: 6.6038, dispersion: 1.8171, characteristic_dimension: 10.3364, tortuosity: 1.2612, trap_depth: 10.4878, score: 0.4158}
  - name: v_pocket-hard-015
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
    start: {position: [14.516, 12.176], heading: 0.985}
    target: {center: [32.724, 37.37], radius: 2.0}
    obstacles:
      - {center: [25.412, 28.974], radius: 1.5}
      - {center: [25.194, 27.49], radius: 1.5}
      - {center: [24.976, 26.006], radius: 1.5}
      - {center: [24.758, 24.522], radius: 1.5}
      - {center: [24.54, 23.038], radius: 1.5}
      - {center: [24.322, 21.554], radius: 1.5}
      - {center: [24.104, 20.07], radius: 1.5}
      - {center: [23.886, 18.586], radius: 1.5}
      - {center: [23.668, 17.102], radius: 1.5}
      - {center: [23.45, 15.618], radius: 1.5}
      - {center: [23.232, 14.134], radius: 1.5}
      - {center: [24.072, 28.302], radius: 1.5}
      - {center: [22.731, 27.629], radius: 1.5}
      - {center: [21.39, 26.956], radius: 1.5}
      - {center: [20.049, 26.284], radius: 1.5}
      - {center: [18.709, 25.611], radius: 1.5}
      - {center: [17.368, 24.938], radius: 1.5}
      - {center: [16.027, 24.266], radius: 1.5}
      - {center: [14.687, 23.593], radius: 1.5}
      - {center: [13.346, 22.92], radius: 1.5}
      - {center: [12.005, 22.248], radius: 1.5}
    oracle: {waypoints: [[14.516, 12.176], [22.625, 9.125], [24.375, 9.25], [27.0, 10.75], [32.625, 25.125], [32.724, 37.37]], planned_length: 41.1235, driven_length: 40.4992, optimal_time: 13.4997, step_limit: 81, oracle_steps: 47, min_clearance: 3.5124, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2421, average_visibility: 6.7512, dispersion: 1.7349, characteristic_dimension: 10.2434, tortuosity: 1.3229, trap_depth: 10.2861, score: 0.4202}
  - name: v_pocket-hard-016
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [8.906, 34.383], heading: -0.229}
    target: {center: [39.161, 29.369], radius: 2.0}
    obstacles:
      - {center: [28.854, 30.539], radius: 1.5}
      - {center: [27.428, 30.073], radius: 1.5}
      - {center: [26.002, 29.607], radius: 1.5}
      - {center: [24.576, 29.141], radius: 1.5}
      - {center: [23.15, 28.676], radius: 1.5}
      - {center: [21.725, 28.21], radius: 1.5}
      - {center: [20.299, 27.744], radius: 1.5}
      - {center: [18.873, 27.279], radius: 1.5}
      - {center: [17.447, 26.813], radius: 1.5}
      - {center: [16.021, 26.347], radius: 1.5}
      - {center: [14.595, 25.881], radius: 1.5}
      - {center: [27.654, 31.44], radius: 1.5}
      - {center: [26.455, 32.34], radius: 1.5}
      - {center: [25.256, 33.241], radius: 1.5}
      - {center: [24.056, 34.142], radius: 1.5}
      - {center: [22.857, 35.043], radius: 1.5}
      - {center: [21.658, 35.944], radius: 1.5}
      - {center: [20.458, 36.845], radius: 1.5}
      - {center: [19.259, 37.746], radius: 1.5}
      - {center: [18.06, 38.646], radius: 1.5}
      - {center: [16.86, 39.547], radius: 1.5}
    oracle: {waypoints: [[8.906, 34.383], [13.125, 42.875], [15.125, 44.25], [16.875, 44.625], [18.875, 44.125], [39.161, 29.369]], planned_length: 40.8457, driven_length: 39.8281, optimal_time: 13.276, step_limit: 80, oracle_steps: 46, min_clearance: 3.2291, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.326, average_visibility: 6.5397, dispersion: 2.1939, characteristic_dimension: 8.9531, tortuosity: 1.3319, trap_depth: 10.7412, score: 0.4527}
  - name: v_pocket-hard-017
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [25.952, 9.293], heading: 1.765}
    target: {center: [27.454, 42.316], radius: 2.0}
    obstacles:
      - {center: [28.093, 29.695], radius: 1.5}
      - {center: [28.725, 28.335], radius: 1.5}
      - {center: [29.356, 26.974], radius: 1.5}
      - {center: [29.988, 25.614], radius: 1.5}
      - {center: [30.619, 24.253], radius: 1.5}
      - {center: [31.251, 22.892], radius: 1.5}
      - {center: [31.882, 21.532], radius: 1.5}
      - {center: [32.514, 20.171], radius: 1.5}
      - {center: [33.145, 18.811], radius: 1.5}
      - {center: [33.777, 17.45], radius: 1.5}
      - {center: [34.408, 16.089], radius: 1.5}
      - {center: [27.341, 28.398], radius: 1.5}
      - {center: [26.589, 27.1], radius: 1.5}
      - {center: [25.836, 25.802], radius: 1.5}
      - {center: [25.084, 24.505], radius: 1.5}
      - {center: [24.332, 23.207], radius: 1.5}
      - {center: [23.579, 21.909], radius: 1.5}
      - {center: [22.827, 20.612], radius: 1.5}
      - {center: [22.075, 19.314], radius: 1.5}
      - {center: [21.322, 18.016], radius: 1.5}
      - {center: [20.57, 16.719], radius: 1.5}
    oracle: {waypoints: [[25.952, 9.293], [17.5, 12.75], [16.125, 14.375], [15.625, 17.5], [27.454, 42.316]], planned_length: 41.9162, driven_length: 40.7822, optimal_time: 13.5941, step_limit: 82, oracle_steps: 46, min_clearance: 3.4858, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2606, average_visibility: 6.6411, dispersion: 1.6805, characteristic_dimension: 10.303, tortuosity: 1.268, trap_depth: 10.2982, score: 0.4148}
  - name: v_pocket-hard-018
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [27.64, 40.188], heading: -1.541}
    target: {center: [20.987, 7.29], radius: 2.0}
    obstacles:
      - {center: [22.767, 18.304], radius: 1.5}
      - {center: [22.351, 19.745], radius: 1.5}
      - {center: [21.936, 21.187], radius: 1.5}
      - {center: [21.521, 22.628], radius: 1.5}
      - {center: [21.106, 24.07], radius: 1.5}
      - {center: [20.691, 25.511], radius: 1.5}
      - {center: [20.276, 26.952], radius: 1.5}
      - {center: [19.861, 28.394], radius: 1.5}
      - {center: [19.445, 29.835], radius: 1.5}
      - {center: [19.03, 31.277], radius: 1.5}
      - {center: [18.615, 32.718], radius: 1.5}
      - {center: [23.709, 19.471], radius: 1.5}
      - {center: [24.652, 20.638], radius: 1.5}
      - {center: [25.594, 21.804], radius: 1.5}
      - {center: [26.537, 22.971], radius: 1.5}
      - {center: [27.48, 24.138], radius: 1.5}
      - {center: [28.422, 25.305], radius: 1.5}
      - {center: [29.365, 26.472], radius: 1.5}
      - {center: [30.307, 27.639], radius: 1.5}
      - {center: [31.25, 28.806], radius: 1.5}
      - {center: [32.193, 29.972], radius: 1.5}
    oracle: {waypoints: [[27.64, 40.188], [36.375, 32.75], [37.25, 30.125], [36.625, 27.625], [20.987, 7.29]], planned_length: 42.4694, driven_length: 41.2691, optimal_time: 13.7564, step_limit: 83, oracle_steps: 46, min_clearance: 3.3612, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3273, average_visibility: 6.6113, dispersion: 1.6491, characteristic_dimension: 10.3414, tortuosity: 1.2653, trap_depth: 10.5761, score: 0.412}
  - name: v_pocket-hard-019
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [40.217, 21.865], heading: 2.422}
    target: {center: [12.312, 33.42], radius: 2.0}
    obstacles:
      - {center: [22.469, 29.028], radius: 1.5}
      - {center: [23.963, 29.158], radius: 1.5}
      - {center: [25.457, 29.289], radius: 1.5}
      - {center: [26.952, 29.42], radius: 1.5}
      - {center: [28.446, 29.551], radius: 1.5}
      - {center: [29.94, 29.682], radius: 1.5}
      - {center: [31.434, 29.813], radius: 1.5}
      - {center: [32.929, 29.944], radius: 1.5}
      - {center: [34.423, 30.075], radius: 1.5}
      - {center: [35.917, 30.205], radius: 1.5}
      - {center: [37.412, 30.336], radius: 1.5}
      - {center: [23.433, 27.879], radius: 1.5}
      - {center: [24.397, 26.73], radius: 1.5}
      - {center: [25.362, 25.581], radius: 1.5}
      - {center: [26.326, 24.432], radius: 1.5}
      - {center: [27.29, 23.283], radius: 1.5}
      - {center: [28.254, 22.134], radius: 1.5}
      - {center: [29.219, 20.985], radius: 1.5}
      - {center: [30.183, 19.836], radius: 1.5}
      - {center: [31.147, 18.687], radius: 1.5}
      - {center: [32.112, 17.538], radius: 1.5}
    oracle: {waypoints: [[40.217, 21.865], [42.375, 31.0], [41.5, 33.25], [39.25, 35.0], [37.625, 35.375], [12.312, 33.42]], planned_length: 41.7071, driven_length: 41.1839, optimal_time: 13.728, step_limit: 83, oracle_steps: 47, min_clearance: 3.3555, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1786, average_visibility: 6.5739, dispersion: 1.7857, characteristic_dimension: 10.2217, tortuosity: 1.3809, trap_depth: 10.7648, score: 0.433}
  - name: v_pocket-hard-020
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [8.079, 25.806], heading: -0.034}
    target: {center: [40.683, 30.603], radius: 2.0}
    obstacles:
      - {center: [29.488, 28.574], radius: 1.5}
      - {center: [28.272, 27.695], radius: 1.5}
      - {center: [27.057, 26.816], radius: 1.5}
      - {center: [25.841, 25.937], radius: 1.5}
      - {center: [24.626, 25.058], radius: 1.5}
      - {center: [23.41, 24.18], radius: 1.5}
      - {center: [22.194, 23.301], radius: 1.5}
      - {center: [20.979, 22.422], radius: 1.5}
      - {center: [19.763, 21.543], radius: 1.5}
      - {center: [18.548, 20.664], radius: 1.5}
      - {center: [17.332, 19.785], radius: 1.5}
      - {center: [28.071, 29.066], radius: 1.5}
      - {center: [26.653, 29.557], radius: 1.5}
      - {center: [25.236, 30.049], radius: 1.5}
      - {center: [23.819, 30.54], radius: 1.5}
      - {center: [22.402, 31.032], radius: 1.5}
      - {center: [20.985, 31.524], radius: 1.5}
      - {center: [19.568, 32.015], radius: 1.5}
      - {center: [18.15, 32.507], radius: 1.5}
      - {center: [16.733, 32.998], radius: 1.5}
      - {center: [15.316, 33.49], radius: 1.5}
    oracle: {waypoints: [[8.079, 25.806], [11.125, 36.25], [12.875, 37.875], [15.125, 38.5], [17.875, 37.875], [40.683, 30.603]], planned_length: 42.3618, driven_length: 41.2392, optimal_time: 13.7464, step_limit: 83, oracle_steps: 47, min_clearance: 3.4348, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2966, average_visibility: 6.6041, dispersion: 1.6959, characteristic_dimension: 10.3165, tortuosity: 1.2854, trap_depth: 10.6895, score: 0.4165}
  - name: v_pocket-hard-021
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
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
    oracle: {waypoints: [[11.022, 34.738], [18.625, 40.875], [21.625, 40.875], [24.0, 39.25], [36.908, 16.051]], planned_length: 42.1968, driven_length: 41.6607, optimal_time: 13.8869, step_limit: 84, oracle_steps: 47, min_clearance: 3.4599, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1536, average_visibility: 6.6105, dispersion: 1.7294, characteristic_dimension: 10.1745, tortuosity: 1.3217, trap_depth: 10.4533, score: 0.4271}
  - name: v_pocket-hard-022
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [5.877, 24.045], heading: 0.385}
    target: {center: [36.29, 23.028], radius: 2.0}
    obstacles:
      - {center: [24.617, 23.373], radius: 1.5}
      - {center: [23.264, 22.725], radius: 1.5}
      - {center: [21.911, 22.077], radius: 1.5}
      - {center: [20.558, 21.429], radius: 1.5}
      - {center: [19.205, 20.782], radius: 1.5}
      - {center: [17.852, 20.134], radius: 1.5}
      - {center: [16.499, 19.486], radius: 1.5}
      - {center: [15.146, 18.838], radius: 1.5}
      - {center: [13.793, 18.191], radius: 1.5}
      - {center: [12.44, 17.543], radius: 1.5}
      - {center: [11.087, 16.895], radius: 1.5}
      - {center: [23.31, 24.109], radius: 1.5}
      - {center: [22.003, 24.846], radius: 1.5}
      - {center: [20.697, 25.583], radius: 1.5}
      - {center: [19.39, 26.319], radius: 1.5}
      - {center: [18.083, 27.056], radius: 1.5}
      - {center: [16.777, 27.793], radius: 1.5}
      - {center: [15.47, 28.53], radius: 1.5}
      - {center: [14.164, 29.266], radius: 1.5}
      - {center: [12.857, 30.003], radius: 1.5}
      - {center: [11.55, 30.74], radius: 1.5}
    oracle: {waypoints: [[5.877, 24.045], [7.125, 33.125], [9.125, 35.125], [11.375, 35.75], [13.5, 35.375], [36.29, 23.028]], planned_length: 42.4066, driven_length: 41.4658, optimal_time: 13.8219, step_limit: 83, oracle_steps: 47, min_clearance: 3.3453, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2092, average_visibility: 6.5757, dispersion: 2.152, characteristic_dimension: 10.0502, tortuosity: 1.3936, trap_depth: 10.7028, score: 0.4434}
  - name: v_pocket-hard-023
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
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
    oracle: {waypoints: [[20.648, 10.495], [12.875, 17.25], [12.25, 19.125], [12.625, 21.75], [13.875, 23.5], [32.108, 39.303]], planned_length: 41.205, driven_length: 40.5012, optimal_time: 13.5004, step_limit: 82, oracle_steps: 47, min_clearance: 3.3351, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2261, average_visibility: 6.5713, dispersion: 1.7108, characteristic_dimension: 10.2374, tortuosity: 1.329, trap_depth: 10.7677, score: 0.4251}
  - name: v_pocket-hard-024
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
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
    oracle: {waypoints: [[39.897, 19.447], [41.625, 28.5], [40.625, 30.625], [36.625, 32.625], [10.492, 32.582]], planned_length: 42.1701, driven_length: 41.4487, optimal_time: 13.8162, step_limit: 83, oracle_steps: 48, min_clearance: 3.2927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0381, average_visibility: 6.6477, dispersion: 1.7412, characteristic_dimension: 10.0476, tortuosity: 1.3094, trap_depth: 10.4904, score: 0.4307}
  - name: v_pocket-hard-025
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 86
    start: {position: [39.804, 33.453], heading: -2.357}
    target: {center: [11.897, 14.281], radius: 2.0}
    obstacles:
      - {center: [22.273, 20.335], radius: 1.5}
      - {center: [22.977, 21.659], radius: 1.5}
      - {center: [23.682, 22.984], radius: 1.5}
      - {center: [24.386, 24.308], radius: 1.5}
      - {center: [25.09, 25.632], radius: 1.5}
      - {center: [25.795, 26.957], radius: 1.5}
      - {center: [26.499, 28.281], radius: 1.5}
      - {center: [27.204, 29.605], radius: 1.5}
      - {center: [27.908, 30.929], radius: 1.5}
      - {center: [28.613, 32.254], radius: 1.5}
      - {center: [29.317, 33.578], radius: 1.5}
      - {center: [23.761, 20.518], radius: 1.5}
      - {center: [25.25, 20.7], radius: 1.5}
      - {center: [26.739, 20.883], radius: 1.5}
      - {center: [28.228, 21.065], radius: 1.5}
      - {center: [29.717, 21.248], radius: 1.5}
      - {center: [31.206, 21.43], radius: 1.5}
      - {center: [32.695, 21.613], radius: 1.5}
      - {center: [34.183, 21.795], radius: 1.5}
      - {center: [35.672, 21.978], radius: 1.5}
      - {center: [37.161, 22.16], radius: 1.5}
    oracle: {waypoints: [[39.804, 33.453], [30.25, 38.5], [27.875, 38.375], [25.875, 37.25], [11.875, 18.125], [11.897, 14.281]], planned_length: 43.0238, driven_length: 42.7225, optimal_time: 14.2408, step_limit: 86, oracle_steps: 49, min_clearance: 3.496, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2894, average_visibility: 6.7415, dispersion: 1.4828, characteristic_dimension: 10.3034, tortuosity: 1.2707, trap_depth: 10.3587, score: 0.4077}
  - name: v_pocket-hard-026
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [9.608, 28.911], heading: 0.069}
    target: {center: [41.9, 32.173], radius: 2.0}
    obstacles:
      - {center: [31.102, 30.825], radius: 1.5}
      - {center: [29.848, 30.002], radius: 1.5}
      - {center: [28.594, 29.179], radius: 1.5}
      - {center: [27.34, 28.356], radius: 1.5}
      - {center: [26.085, 27.533], radius: 1.5}
      - {center: [24.831, 26.71], radius: 1.5}
      - {center: [23.577, 25.888], radius: 1.5}
      - {center: [22.323, 25.065], radius: 1.5}
      - {center: [21.069, 24.242], radius: 1.5}
      - {center: [19.815, 23.419], radius: 1.5}
      - {center: [18.561, 22.596], radius: 1.5}
      - {center: [29.709, 31.38], radius: 1.5}
      - {center: [28.315, 31.935], radius: 1.5}
      - {center: [26.922, 32.491], radius: 1.5}
      - {center: [25.529, 33.046], radius: 1.5}
      - {center: [24.135, 33.602], radius: 1.5}
      - {center: [22.742, 34.157], radius: 1.5}
      - {center: [21.348, 34.712], radius: 1.5}
      - {center: [19.955, 35.268], radius: 1.5}
      - {center: [18.562, 35.823], radius: 1.5}
      - {center: [17.168, 36.378], radius: 1.5}
    oracle: {waypoints: [[9.608, 28.911], [13.25, 39.5], [15.25, 41.0], [16.875, 41.375], [41.9, 32.173]], planned_length: 42.0287, driven_length: 40.9726, optimal_time: 13.6575, step_limit: 82, oracle_steps: 47, min_clearance: 3.0643, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0891, average_visibility: 6.5433, dispersion: 1.6824, characteristic_dimension: 10.0936, tortuosity: 1.2949, trap_depth: 10.6137, score: 0.4282}
  - name: v_pocket-hard-027
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [37.632, 19.378], heading: 2.723}
    target: {center: [10.534, 36.138], radius: 2.0}
    obstacles:
      - {center: [20.494, 31.596], radius: 1.5}
      - {center: [21.99, 31.485], radius: 1.5}
      - {center: [23.486, 31.374], radius: 1.5}
      - {center: [24.982, 31.263], radius: 1.5}
      - {center: [26.478, 31.152], radius: 1.5}
      - {center: [27.974, 31.042], radius: 1.5}
      - {center: [29.47, 30.931], radius: 1.5}
      - {center: [30.966, 30.82], radius: 1.5}
      - {center: [32.462, 30.709], radius: 1.5}
      - {center: [33.958, 30.598], radius: 1.5}
      - {center: [35.453, 30.487], radius: 1.5}
      - {center: [21.262, 30.307], radius: 1.5}
      - {center: [22.029, 29.018], radius: 1.5}
      - {center: [22.796, 27.729], radius: 1.5}
      - {center: [23.563, 26.44], radius: 1.5}
      - {center: [24.331, 25.151], radius: 1.5}
      - {center: [25.098, 23.862], radius: 1.5}
      - {center: [25.865, 22.573], radius: 1.5}
      - {center: [26.632, 21.284], radius: 1.5}
      - {center: [27.399, 19.995], radius: 1.5}
      - {center: [28.167, 18.706], radius: 1.5}
    oracle: {waypoints: [[37.632, 19.378], [29.5, 13.875], [26.875, 13.875], [24.5, 15.25], [10.534, 36.138]], planned_length: 40.3151, driven_length: 39.2282, optimal_time: 13.0761, step_limit: 79, oracle_steps: 44, min_clearance: 3.5273, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2481, average_visibility: 6.6305, dispersion: 1.7423, characteristic_dimension: 10.313, tortuosity: 1.2653, trap_depth: 10.3137, score: 0.4163}
  - name: v_pocket-hard-028
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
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
    oracle: {waypoints: [[36.037, 14.001], [40.125, 21.75], [39.875, 24.5], [38.125, 26.75], [12.751, 35.099]], planned_length: 41.0853, driven_length: 40.8934, optimal_time: 13.6311, step_limit: 82, oracle_steps: 46, min_clearance: 3.385, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2926, average_visibility: 6.6083, dispersion: 1.7349, characteristic_dimension: 10.3046, tortuosity: 1.3075, trap_depth: 10.3919, score: 0.4197}
  - name: v_pocket-hard-029
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [9.284, 21.877], heading: -0.561}
    target: {center: [42.076, 19.408], radius: 2.0}
    obstacles:
      - {center: [30.586, 19.588], radius: 1.5}
      - {center: [29.207, 18.998], radius: 1.5}
      - {center: [27.829, 18.407], radius: 1.5}
      - {center: [26.45, 17.816], radius: 1.5}
      - {center: [25.071, 17.225], radius: 1.5}
      - {center: [23.692, 16.634], radius: 1.5}
      - {center: [22.314, 16.044], radius: 1.5}
      - {center: [20.935, 15.453], radius: 1.5}
      - {center: [19.556, 14.862], radius: 1.5}
      - {center: [18.177, 14.271], radius: 1.5}
      - {center: [16.799, 13.68], radius: 1.5}
      - {center: [29.311, 20.379], radius: 1.5}
      - {center: [28.037, 21.169], radius: 1.5}
      - {center: [26.762, 21.96], radius: 1.5}
      - {center: [25.487, 22.75], radius: 1.5}
      - {center: [24.212, 23.541], radius: 1.5}
      - {center: [22.937, 24.332], radius: 1.5}
      - {center: [21.663, 25.122], radius: 1.5}
      - {center: [20.388, 25.913], radius: 1.5}
      - {center: [19.113, 26.703], radius: 1.5}
      - {center: [17.838, 27.494], radius: 1.5}
    oracle: {waypoints: [[9.284, 21.877], [14.25, 31.0], [16.75, 32.375], [19.75, 32.125], [42.076, 19.408]], planned_length: 41.9444, driven_length: 40.9371, optimal_time: 13.6457, step_limit: 82, oracle_steps: 47, min_clearance: 3.4736, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2738, average_visibility: 6.6239, dispersion: 1.6805, characteristic_dimension: 10.2853, tortuosity: 1.2755, trap_depth: 10.512, score: 0.4158}
  - name: v_pocket-hard-030
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [14.002, 11.728], heading: 1.808}
    target: {center: [19.749, 42.615], radius: 2.0}
    obstacles:
      - {center: [17.829, 30.618], radius: 1.5}
      - {center: [18.267, 29.184], radius: 1.5}
      - {center: [18.704, 27.749], radius: 1.5}
      - {center: [19.142, 26.314], radius: 1.5}
      - {center: [19.58, 24.879], radius: 1.5}
      - {center: [20.017, 23.445], radius: 1.5}
      - {center: [20.455, 22.01], radius: 1.5}
      - {center: [20.892, 20.575], radius: 1.5}
      - {center: [21.33, 19.14], radius: 1.5}
      - {center: [21.767, 17.706], radius: 1.5}
      - {center: [22.205, 16.271], radius: 1.5}
      - {center: [16.905, 29.437], radius: 1.5}
      - {center: [15.981, 28.256], radius: 1.5}
      - {center: [15.056, 27.074], radius: 1.5}
      - {center: [14.132, 25.893], radius: 1.5}
      - {center: [13.208, 24.712], radius: 1.5}
      - {center: [12.283, 23.53], radius: 1.5}
      - {center: [11.359, 22.349], radius: 1.5}
      - {center: [10.435, 21.167], radius: 1.5}
      - {center: [9.51, 19.986], radius: 1.5}
      - {center: [8.586, 18.805], radius: 1.5}
    oracle: {waypoints: [[14.002, 11.728], [5.25, 15.0], [3.875, 17.125], [3.625, 19.5], [4.5, 21.75], [19.749, 42.615]], planned_length: 42.5203, driven_length: 41.6412, optimal_time: 13.8804, step_limit: 84, oracle_steps: 47, min_clearance: 3.521, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2332, average_visibility: 6.4889, dispersion: 2.3256, characteristic_dimension: 7.0902, tortuosity: 1.3534, trap_depth: 10.7122, score: 0.4896}
  - name: v_pocket-hard-031
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [30.87, 8.549], heading: 1.103}
    target: {center: [33.149, 39.024], radius: 2.0}
    obstacles:
      - {center: [33.744, 28.267], radius: 1.5}
      - {center: [34.335, 26.889], radius: 1.5}
      - {center: [34.927, 25.511], radius: 1.5}
      - {center: [35.518, 24.132], radius: 1.5}
      - {center: [36.11, 22.754], radius: 1.5}
      - {center: [36.701, 21.375], radius: 1.5}
      - {center: [37.293, 19.997], radius: 1.5}
      - {center: [37.884, 18.618], radius: 1.5}
      - {center: [38.476, 17.24], radius: 1.5}
      - {center: [39.067, 15.861], radius: 1.5}
      - {center: [39.659, 14.483], radius: 1.5}
      - {center: [32.954, 26.992], radius: 1.5}
      - {center: [32.164, 25.717], radius: 1.5}
      - {center: [31.374, 24.442], radius: 1.5}
      - {center: [30.584, 23.167], radius: 1.5}
      - {center: [29.794, 21.892], radius: 1.5}
      - {center: [29.004, 20.616], radius: 1.5}
      - {center: [28.214, 19.341], radius: 1.5}
      - {center: [27.425, 18.066], radius: 1.5}
      - {center: [26.635, 16.791], radius: 1.5}
      - {center: [25.845, 15.516], radius: 1.5}
    oracle: {waypoints: [[30.87, 8.549], [22.5, 11.75], [21.125, 13.75], [20.875, 16.125], [22.0, 18.75], [33.149, 39.024]], planned_length: 39.7696, driven_length: 39.1954, optimal_time: 13.0651, step_limit: 79, oracle_steps: 46, min_clearance: 3.5243, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2125, average_visibility: 6.6047, dispersion: 1.7764, characteristic_dimension: 10.2149, tortuosity: 1.3014, trap_depth: 10.1818, score: 0.4238}
  - name: v_pocket-hard-032
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
    start: {position: [32.313, 9.733], heading: 1.677}
    target: {center: [30.723, 41.176], radius: 2.0}
    obstacles:
      - {center: [31.663, 29.258], radius: 1.5}
      - {center: [32.422, 27.964], radius: 1.5}
      - {center: [33.181, 26.671], radius: 1.5}
      - {center: [33.94, 25.377], radius: 1.5}
      - {center: [34.699, 24.083], radius: 1.5}
      - {center: [35.458, 22.789], radius: 1.5}
      - {center: [36.216, 21.495], radius: 1.5}
      - {center: [36.975, 20.201], radius: 1.5}
      - {center: [37.734, 18.908], radius: 1.5}
      - {center: [38.493, 17.614], radius: 1.5}
      - {center: [39.252, 16.32], radius: 1.5}
      - {center: [31.038, 27.894], radius: 1.5}
      - {center: [30.414, 26.531], radius: 1.5}
      - {center: [29.789, 25.167], radius: 1.5}
      - {center: [29.165, 23.803], radius: 1.5}
      - {center: [28.54, 22.439], radius: 1.5}
      - {center: [27.916, 21.075], radius: 1.5}
      - {center: [27.291, 19.712], radius: 1.5}
      - {center: [26.667, 18.348], radius: 1.5}
      - {center: [26.042, 16.984], radius: 1.5}
      - {center: [25.418, 15.62], radius: 1.5}
    oracle: {waypoints: [[32.313, 9.733], [23.125, 11.125], [20.875, 13.5], [20.375, 15.625], [20.875, 17.75], [30.723, 41.176]], planned_length: 42.3423, driven_length: 41.2867, optimal_time: 13.7622, step_limit: 83, oracle_steps: 48, min_clearance: 3.503, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2561, average_visibility: 6.6058, dispersion: 1.7544, characteristic_dimension: 10.2588, tortuosity: 1.3449, trap_depth: 10.4571, score: 0.4255}
  - name: v_pocket-hard-033
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 80
    start: {position: [25.609, 8.554], heading: 2.255}
    target: {center: [15.487, 37.551], radius: 2.0}
    obstacles:
      - {center: [20.032, 27.917], radius: 1.5}
      - {center: [21.124, 26.889], radius: 1.5}
      - {center: [22.217, 25.861], radius: 1.5}
      - {center: [23.309, 24.833], radius: 1.5}
      - {center: [24.402, 23.805], radius: 1.5}
      - {center: [25.494, 22.777], radius: 1.5}
      - {center: [26.587, 21.749], radius: 1.5}
      - {center: [27.679, 20.721], radius: 1.5}
      - {center: [28.771, 19.693], radius: 1.5}
      - {center: [29.864, 18.665], radius: 1.5}
      - {center: [30.956, 17.637], radius: 1.5}
      - {center: [19.817, 26.432], radius: 1.5}
      - {center: [19.601, 24.948], radius: 1.5}
      - {center: [19.386, 23.463], radius: 1.5}
      - {center: [19.17, 21.979], radius: 1.5}
      - {center: [18.955, 20.494], radius: 1.5}
      - {center: [18.739, 19.01], radius: 1.5}
      - {center: [18.524, 17.525], radius: 1.5}
      - {center: [18.309, 16.041], radius: 1.5}
      - {center: [18.093, 14.557], radius: 1.5}
      - {center: [17.878, 13.072], radius: 1.5}
    oracle: {waypoints: [[25.609, 8.554], [16.125, 8.375], [14.375, 9.5], [13.75, 10.25], [12.875, 12.375], [13.125, 15.125], [15.487, 37.551]], planned_length: 40.1519, driven_length: 39.779, optimal_time: 13.2597, step_limit: 80, oracle_steps: 45, min_clearance: 3.4175, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1639, average_visibility: 6.5964, dispersion: 1.7654, characteristic_dimension: 10.1639, tortuosity: 1.3073, trap_depth: 10.3413, score: 0.4266}
  - name: v_pocket-hard-034
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [15.969, 38.49], heading: -0.866}
    target: {center: [32.281, 10.901], radius: 2.0}
    obstacles:
      - {center: [26.184, 20.729], radius: 1.5}
      - {center: [24.911, 21.522], radius: 1.5}
      - {center: [23.638, 22.315], radius: 1.5}
      - {center: [22.364, 23.108], radius: 1.5}
      - {center: [21.091, 23.901], radius: 1.5}
      - {center: [19.818, 24.693], radius: 1.5}
      - {center: [18.544, 25.486], radius: 1.5}
      - {center: [17.271, 26.279], radius: 1.5}
      - {center: [15.997, 27.072], radius: 1.5}
      - {center: [14.724, 27.865], radius: 1.5}
      - {center: [13.451, 28.658], radius: 1.5}
      - {center: [26.103, 22.227], radius: 1.5}
      - {center: [26.022, 23.725], radius: 1.5}
      - {center: [25.942, 25.223], radius: 1.5}
      - {center: [25.861, 26.721], radius: 1.5}
      - {center: [25.78, 28.218], radius: 1.5}
      - {center: [25.699, 29.716], radius: 1.5}
      - {center: [25.618, 31.214], radius: 1.5}
      - {center: [25.537, 32.712], radius: 1.5}
      - {center: [25.456, 34.21], radius: 1.5}
      - {center: [25.375, 35.707], radius: 1.5}
    oracle: {waypoints: [[15.969, 38.49], [26.375, 40.625], [28.0, 40.0], [32.375, 34.375], [32.281, 10.901]], planned_length: 42.9641, driven_length: 41.654, optimal_time: 13.8847, step_limit: 84, oracle_steps: 48, min_clearance: 3.3706, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1175, average_visibility: 6.7612, dispersion: 1.7341, characteristic_dimension: 10.1752, tortuosity: 1.3405, trap_depth: 10.8293, score: 0.4264}
  - name: v_pocket-hard-035
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 86
    start: {position: [10.596, 16.741], heading: 0.242}
    target: {center: [40.567, 32.784], radius: 2.0}
    obstacles:
      - {center: [29.473, 26.531], radius: 1.5}
      - {center: [28.627, 25.292], radius: 1.5}
      - {center: [27.781, 24.053], radius: 1.5}
      - {center: [26.935, 22.815], radius: 1.5}
      - {center: [26.088, 21.576], radius: 1.5}
      - {center: [25.242, 20.338], radius: 1.5}
      - {center: [24.396, 19.099], radius: 1.5}
      - {center: [23.55, 17.861], radius: 1.5}
      - {center: [22.704, 16.622], radius: 1.5}
      - {center: [21.857, 15.384], radius: 1.5}
      - {center: [21.011, 14.145], radius: 1.5}
      - {center: [27.973, 26.513], radius: 1.5}
      - {center: [26.473, 26.496], radius: 1.5}
      - {center: [24.974, 26.479], radius: 1.5}
      - {center: [23.474, 26.462], radius: 1.5}
      - {center: [21.974, 26.444], radius: 1.5}
      - {center: [20.474, 26.427], radius: 1.5}
      - {center: [18.974, 26.41], radius: 1.5}
      - {center: [17.474, 26.393], radius: 1.5}
      - {center: [15.974, 26.376], radius: 1.5}
      - {center: [14.474, 26.358], radius: 1.5}
    oracle: {waypoints: [[10.596, 16.741], [9.625, 27.625], [11.0, 30.0], [18.125, 32.875], [40.567, 32.784]], planned_length: 43.7969, driven_length: 42.632, optimal_time: 14.2107, step_limit: 86, oracle_steps: 49, min_clearance: 3.4389, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1785, average_visibility: 6.7517, dispersion: 1.6158, characteristic_dimension: 10.1793, tortuosity: 1.2883, trap_depth: 10.6776, score: 0.4172}
  - name: v_pocket-hard-036
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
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
    oracle: {waypoints: [[37.428, 13.251], [27.25, 9.25], [24.875, 9.375], [22.875, 10.5], [12.375, 24.875], [12.383, 34.573]], planned_length: 43.1086, driven_length: 42.052, optimal_time: 14.0173, step_limit: 85, oracle_steps: 47, min_clearance: 3.5459, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3633, average_visibility: 6.8116, dispersion: 1.3793, characteristic_dimension: 10.3673, tortuosity: 1.3106, trap_depth: 10.5203, score: 0.4046}
  - name: v_pocket-hard-037
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 83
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
    oracle: {waypoints: [[34.403, 41.907], [42.375, 35.75], [43.25, 33.875], [43.125, 31.25], [42.25, 29.625], [25.435, 10.917]], planned_length: 41.7697, driven_length: 41.4772, optimal_time: 13.8257, step_limit: 83, oracle_steps: 46, min_clearance: 3.4676, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3241, average_visibility: 6.6069, dispersion: 1.9053, characteristic_dimension: 10.1491, tortuosity: 1.2947, trap_depth: 10.5168, score: 0.4234}
  - name: v_pocket-hard-038
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 87
    start: {position: [5.755, 28.868], heading: -0.396}
    target: {center: [38.852, 30.359], radius: 2.0}
    obstacles:
      - {center: [25.633, 29.712], radius: 1.5}
      - {center: [24.335, 28.96], radius: 1.5}
      - {center: [23.037, 28.208], radius: 1.5}
      - {center: [21.739, 27.456], radius: 1.5}
      - {center: [20.441, 26.704], radius: 1.5}
      - {center: [19.143, 25.952], radius: 1.5}
      - {center: [17.845, 25.201], radius: 1.5}
      - {center: [16.547, 24.449], radius: 1.5}
      - {center: [15.249, 23.697], radius: 1.5}
      - {center: [13.951, 22.945], radius: 1.5}
      - {center: [12.653, 22.193], radius: 1.5}
      - {center: [24.272, 30.344], radius: 1.5}
      - {center: [22.912, 30.976], radius: 1.5}
      - {center: [21.552, 31.608], radius: 1.5}
      - {center: [20.191, 32.24], radius: 1.5}
      - {center: [18.831, 32.872], radius: 1.5}
      - {center: [17.47, 33.504], radius: 1.5}
      - {center: [16.11, 34.136], radius: 1.5}
      - {center: [14.75, 34.768], radius: 1.5}
      - {center: [13.389, 35.4], radius: 1.5}
      - {center: [12.029, 36.032], radius: 1.5}
    oracle: {waypoints: [[5.755, 28.868], [7.75, 38.625], [9.5, 40.375], [11.875, 41.125], [13.75, 40.75], [38.852, 30.359]], planned_length: 44.0042, driven_length: 43.1134, optimal_time: 14.3711, step_limit: 87, oracle_steps: 50, min_clearance: 3.5218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2122, average_visibility: 6.6282, dispersion: 1.9663, characteristic_dimension: 10.2722, tortuosity: 1.3282, trap_depth: 10.6237, score: 0.4289}
  - name: v_pocket-hard-039
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 77
    start: {position: [14.779, 13.235], heading: 1.796}
    target: {center: [20.978, 43.16], radius: 2.0}
    obstacles:
      - {center: [18.032, 33.726], radius: 1.5}
      - {center: [18.44, 32.283], radius: 1.5}
      - {center: [18.848, 30.839], radius: 1.5}
      - {center: [19.257, 29.396], radius: 1.5}
      - {center: [19.665, 27.953], radius: 1.5}
      - {center: [20.073, 26.509], radius: 1.5}
      - {center: [20.482, 25.066], radius: 1.5}
      - {center: [20.89, 23.623], radius: 1.5}
      - {center: [21.298, 22.179], radius: 1.5}
      - {center: [21.707, 20.736], radius: 1.5}
      - {center: [22.115, 19.293], radius: 1.5}
      - {center: [17.084, 32.564], radius: 1.5}
      - {center: [16.135, 31.401], radius: 1.5}
      - {center: [15.187, 30.239], radius: 1.5}
      - {center: [14.239, 29.077], radius: 1.5}
      - {center: [13.291, 27.914], radius: 1.5}
      - {center: [12.343, 26.752], radius: 1.5}
      - {center: [11.395, 25.59], radius: 1.5}
      - {center: [10.447, 24.427], radius: 1.5}
      - {center: [9.499, 23.265], radius: 1.5}
      - {center: [8.551, 22.102], radius: 1.5}
    oracle: {waypoints: [[14.779, 13.235], [24.5, 14.875], [26.625, 17.125], [27.125, 18.875], [26.875, 20.875], [20.978, 43.16]], planned_length: 39.8408, driven_length: 38.4903, optimal_time: 12.8301, step_limit: 77, oracle_steps: 45, min_clearance: 3.3821, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2533, average_visibility: 6.5769, dispersion: 1.8634, characteristic_dimension: 10.2732, tortuosity: 1.3037, trap_depth: 10.4698, score: 0.4244}
  - name: v_pocket-hard-040
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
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
    oracle: {waypoints: [[14.665, 36.397], [10.875, 25.75], [11.625, 23.375], [22.375, 13.875], [36.524, 13.955]], planned_length: 42.2874, driven_length: 41.5763, optimal_time: 13.8588, step_limit: 84, oracle_steps: 49, min_clearance: 3.2983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1048, average_visibility: 6.8339, dispersion: 1.4503, characteristic_dimension: 10.1077, tortuosity: 1.3498, trap_depth: 10.5947, score: 0.421}
  - name: v_pocket-hard-041
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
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
    oracle: {waypoints: [[30.818, 42.814], [40.25, 42.25], [42.0, 40.75], [43.0, 38.125], [42.375, 35.125], [36.105, 10.373]], planned_length: 43.161, driven_length: 42.2897, optimal_time: 14.0966, step_limit: 85, oracle_steps: 50, min_clearance: 3.4692, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1421, average_visibility: 6.6481, dispersion: 1.6437, characteristic_dimension: 10.1481, tortuosity: 1.3131, trap_depth: 10.4569, score: 0.4243}
  - name: v_pocket-hard-042
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 79
    start: {position: [25.112, 42.184], heading: -1.374}
    target: {center: [21.811, 12.16], radius: 2.0}
    obstacles:
      - {center: [22.034, 21.529], radius: 1.5}
      - {center: [21.491, 22.927], radius: 1.5}
      - {center: [20.948, 24.326], radius: 1.5}
      - {center: [20.405, 25.724], radius: 1.5}
      - {center: [19.862, 27.122], radius: 1.5}
      - {center: [19.319, 28.52], radius: 1.5}
      - {center: [18.776, 29.919], radius: 1.5}
      - {center: [18.233, 31.317], radius: 1.5}
      - {center: [17.69, 32.715], radius: 1.5}
      - {center: [17.147, 34.113], radius: 1.5}
      - {center: [16.604, 35.512], radius: 1.5}
      - {center: [22.868, 22.776], radius: 1.5}
      - {center: [23.702, 24.023], radius: 1.5}
      - {center: [24.536, 25.27], radius: 1.5}
      - {center: [25.37, 26.517], radius: 1.5}
      - {center: [26.204, 27.763], radius: 1.5}
      - {center: [27.038, 29.01], radius: 1.5}
      - {center: [27.872, 30.257], radius: 1.5}
      - {center: [28.706, 31.504], radius: 1.5}
      - {center: [29.539, 32.751], radius: 1.5}
      - {center: [30.373, 33.998], radius: 1.5}
    oracle: {waypoints: [[25.112, 42.184], [34.0, 37.5], [35.25, 35.125], [35.125, 32.375], [21.811, 12.16]], planned_length: 39.689, driven_length: 39.2826, optimal_time: 13.0942, step_limit: 79, oracle_steps: 44, min_clearance: 3.1348, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2891, average_visibility: 6.5357, dispersion: 1.85, characteristic_dimension: 10.3049, tortuosity: 1.314, trap_depth: 10.4104, score: 0.4245}
  - name: v_pocket-hard-043
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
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
    oracle: {waypoints: [[41.333, 23.464], [37.0, 31.375], [35.0, 32.5], [32.375, 32.625], [30.5, 31.75], [9.806, 13.6]], planned_length: 43.5374, driven_length: 42.3788, optimal_time: 14.1263, step_limit: 85, oracle_steps: 48, min_clearance: 3.6623, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3331, average_visibility: 6.6545, dispersion: 1.6818, characteristic_dimension: 10.3383, tortuosity: 1.318, trap_depth: 10.6788, score: 0.4167}
  - name: v_pocket-hard-044
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 84
    start: {position: [26.93, 9.758], heading: 0.843}
    target: {center: [33.988, 42.437], radius: 2.0}
    obstacles:
      - {center: [31.811, 29.935], radius: 1.5}
      - {center: [32.207, 28.488], radius: 1.5}
      - {center: [32.603, 27.041], radius: 1.5}
      - {center: [32.999, 25.595], radius: 1.5}
      - {center: [33.396, 24.148], radius: 1.5}
      - {center: [33.792, 22.701], radius: 1.5}
      - {center: [34.188, 21.254], radius: 1.5}
      - {center: [34.584, 19.808], radius: 1.5}
      - {center: [34.98, 18.361], radius: 1.5}
      - {center: [35.376, 16.914], radius: 1.5}
      - {center: [35.772, 15.467], radius: 1.5}
      - {center: [30.853, 28.78], radius: 1.5}
      - {center: [29.895, 27.626], radius: 1.5}
      - {center: [28.937, 26.472], radius: 1.5}
      - {center: [27.979, 25.318], radius: 1.5}
      - {center: [27.022, 24.163], radius: 1.5}
      - {center: [26.064, 23.009], radius: 1.5}
      - {center: [25.106, 21.855], radius: 1.5}
      - {center: [24.148, 20.7], radius: 1.5}
      - {center: [23.19, 19.546], radius: 1.5}
      - {center: [22.232, 18.392], radius: 1.5}
    oracle: {waypoints: [[26.93, 9.758], [18.125, 15.5], [17.25, 17.875], [17.625, 20.375], [33.988, 42.437]], planned_length: 43.0386, driven_length: 41.9177, optimal_time: 13.9726, step_limit: 84, oracle_steps: 49, min_clearance: 3.4455, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1662, average_visibility: 6.6374, dispersion: 1.6207, characteristic_dimension: 10.2241, tortuosity: 1.2873, trap_depth: 10.5621, score: 0.4197}
  - name: v_pocket-hard-045
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 78
    start: {position: [11.928, 27.633], heading: -0.062}
    target: {center: [39.507, 15.008], radius: 2.0}
    obstacles:
      - {center: [29.845, 18.119], radius: 1.5}
      - {center: [28.347, 18.043], radius: 1.5}
      - {center: [26.849, 17.967], radius: 1.5}
      - {center: [25.351, 17.891], radius: 1.5}
      - {center: [23.853, 17.815], radius: 1.5}
      - {center: [22.355, 17.739], radius: 1.5}
      - {center: [20.857, 17.663], radius: 1.5}
      - {center: [19.359, 17.587], radius: 1.5}
      - {center: [17.861, 17.511], radius: 1.5}
      - {center: [16.363, 17.435], radius: 1.5}
      - {center: [14.864, 17.359], radius: 1.5}
      - {center: [28.924, 19.302], radius: 1.5}
      - {center: [28.002, 20.486], radius: 1.5}
      - {center: [27.081, 21.669], radius: 1.5}
      - {center: [26.159, 22.853], radius: 1.5}
      - {center: [25.238, 24.036], radius: 1.5}
      - {center: [24.316, 25.22], radius: 1.5}
      - {center: [23.395, 26.404], radius: 1.5}
      - {center: [22.473, 27.587], radius: 1.5}
      - {center: [21.552, 28.771], radius: 1.5}
      - {center: [20.63, 29.954], radius: 1.5}
    oracle: {waypoints: [[11.928, 27.633], [18.25, 34.375], [20.875, 35.0], [23.0, 34.375], [39.625, 16.625], [39.507, 15.008]], planned_length: 40.0969, driven_length: 38.8816, optimal_time: 12.9605, step_limit: 78, oracle_steps: 45, min_clearance: 3.5511, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2525, average_visibility: 6.6293, dispersion: 1.7407, characteristic_dimension: 10.2541, tortuosity: 1.322, trap_depth: 10.5372, score: 0.4227}
  - name: v_pocket-hard-046
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
    start: {position: [8.371, 18.433], heading: 0.406}
    target: {center: [41.096, 26.984], radius: 2.0}
    obstacles:
      - {center: [27.548, 24.828], radius: 1.5}
      - {center: [26.436, 23.821], radius: 1.5}
      - {center: [25.324, 22.815], radius: 1.5}
      - {center: [24.212, 21.808], radius: 1.5}
      - {center: [23.1, 20.802], radius: 1.5}
      - {center: [21.987, 19.795], radius: 1.5}
      - {center: [20.875, 18.789], radius: 1.5}
      - {center: [19.763, 17.782], radius: 1.5}
      - {center: [18.651, 16.776], radius: 1.5}
      - {center: [17.539, 15.769], radius: 1.5}
      - {center: [16.426, 14.763], radius: 1.5}
      - {center: [26.086, 25.161], radius: 1.5}
      - {center: [24.624, 25.495], radius: 1.5}
      - {center: [23.161, 25.829], radius: 1.5}
      - {center: [21.699, 26.163], radius: 1.5}
      - {center: [20.236, 26.496], radius: 1.5}
      - {center: [18.774, 26.83], radius: 1.5}
      - {center: [17.312, 27.164], radius: 1.5}
      - {center: [15.849, 27.498], radius: 1.5}
      - {center: [14.387, 27.831], radius: 1.5}
      - {center: [12.925, 28.165], radius: 1.5}
    oracle: {waypoints: [[8.371, 18.433], [12.625, 11.5], [14.0, 10.375], [16.375, 9.75], [18.875, 10.375], [41.096, 26.984]], planned_length: 42.6857, driven_length: 42.2307, optimal_time: 14.0769, step_limit: 85, oracle_steps: 48, min_clearance: 3.7233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3519, average_visibility: 6.6899, dispersion: 1.6395, characteristic_dimension: 10.3911, tortuosity: 1.262, trap_depth: 10.3239, score: 0.408}
  - name: v_pocket-hard-047
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 82
    start: {position: [10.453, 21.722], heading: -0.235}
    target: {center: [41.311, 16.448], radius: 2.0}
    obstacles:
      - {center: [30.133, 18.781], radius: 1.5}
      - {center: [28.705, 18.322], radius: 1.5}
      - {center: [27.277, 17.864], radius: 1.5}
      - {center: [25.848, 17.405], radius: 1.5}
      - {center: [24.42, 16.946], radius: 1.5}
      - {center: [22.992, 16.488], radius: 1.5}
      - {center: [21.564, 16.029], radius: 1.5}
      - {center: [20.136, 15.571], radius: 1.5}
      - {center: [18.707, 15.112], radius: 1.5}
      - {center: [17.279, 14.653], radius: 1.5}
      - {center: [15.851, 14.195], radius: 1.5}
      - {center: [28.938, 19.688], radius: 1.5}
      - {center: [27.743, 20.594], radius: 1.5}
      - {center: [26.548, 21.501], radius: 1.5}
      - {center: [25.354, 22.408], radius: 1.5}
      - {center: [24.159, 23.315], radius: 1.5}
      - {center: [22.964, 24.222], radius: 1.5}
      - {center: [21.769, 25.129], radius: 1.5}
      - {center: [20.574, 26.036], radius: 1.5}
      - {center: [19.38, 26.943], radius: 1.5}
      - {center: [18.185, 27.849], radius: 1.5}
    oracle: {waypoints: [[10.453, 21.722], [11.375, 11.875], [13.75, 9.625], [16.125, 9.125], [41.311, 16.448]], planned_length: 41.8177, driven_length: 40.9754, optimal_time: 13.6585, step_limit: 82, oracle_steps: 47, min_clearance: 3.3704, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1729, average_visibility: 6.5926, dispersion: 1.7633, characteristic_dimension: 10.1868, tortuosity: 1.3358, trap_depth: 10.7862, score: 0.4287}
  - name: v_pocket-hard-048
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 81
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
    oracle: {waypoints: [[31.006, 12.871], [37.125, 19.375], [37.625, 21.375], [37.375, 23.125], [35.75, 25.5], [14.594, 40.241]], planned_length: 41.4221, driven_length: 40.271, optimal_time: 13.4237, step_limit: 81, oracle_steps: 46, min_clearance: 3.6201, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2961, average_visibility: 6.6488, dispersion: 1.7126, characteristic_dimension: 10.2997, tortuosity: 1.298, trap_depth: 10.3119, score: 0.4173}
  - name: v_pocket-hard-049
    dim: 2
    family: v_pocket
    tier: hard
    step_limit: 85
    start: {position: [13.399, 13.487], heading: 0.729}
    target: {center: [39.954, 28.229], radius: 2.0}
    obstacles:
      - {center: [28.912, 23.1], radius: 1.5}
      - {center: [28.084, 21.848], radius: 1.5}
      - {center: [27.257, 20.597], radius: 1.5}
      - {center: [26.43, 19.346], radius: 1.5}
      - {center: [25.603, 18.094], radius: 1.5}
      - {center: [24.776, 16.843], radius: 1.5}
      - {center: [23.949, 15.591], radius: 1.5}
      - {center: [23.122, 14.34], radius: 1.5}
      - {center: [22.295, 13.089], radius: 1.5}
      - {center: [21.468, 11.837], radius: 1.5}
      - {center: [20.641, 10.586], radius: 1.5}
      - {center: [27.412, 23.059], radius: 1.5}
      - {center: [25.913, 23.019], radius: 1.5}
      - {center: [24.413, 22.979], radius: 1.5}
      - {center: [22.914, 22.939], radius: 1.5}
      - {center: [21.414, 22.898], radius: 1.5}
      - {center: [19.915, 22.858], radius: 1.5}
      - {center: [18.415, 22.818], radius: 1.5}
      - {center: [16.916, 22.778], radius: 1.5}
      - {center: [15.416, 22.738], radius: 1.5}
      - {center: [13.917, 22.697], radius: 1.5}
    oracle: {waypoints: [[13.399, 13.487], [16.875, 7.25], [18.375, 6.125], [21.375, 5.625], [23.375, 6.375], [39.875, 25.125], [39.954, 28.229]], planned_length: 42.2738, driven_length: 42.1203, optimal_time: 14.0401, step_limit: 85, oracle_steps: 51, min_clearance: 3.5726, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2734, average_visibility: 6.6776, dispersion: 1.9649, characteristic_dimension: 9.0909, tortuosity: 1.3918, trap_depth: 10.5514, score: 0.4495}
