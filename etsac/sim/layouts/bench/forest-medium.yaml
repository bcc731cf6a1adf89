layouts:
  - name: forest-medium-000
    dim: 2
    family: forest
    tier: medium
    step_limit: 63
    start: {position: [33.063, 35.93], heading: -2.596}
    target: {center: [6.74, 16.555], radius: 2.0}
    obstacles:
      - {center: [12.725, 31.211], radius: 1.547}
      - {center: [21.406, 37.938], radius: 1.119}
      - {center: [22.23, 22.945], radius: 1.555}
      - {center: [1.344, 36.313], radius: 1.893}
      - {center: [26.093, 10.351], radius: 1.665}
    oracle: {waypoints: [[33.063, 35.93], [19.625, 26.125], [6.74, 16.555]], planned_length: 32.685, driven_length: 31.4969, optimal_time: 10.499, step_limit: 63, oracle_steps: 32, min_clearance: 2.626, buffer: 1.0}
    metrics: {closest_obstacle: 2.5498, average_visibility: 6.8802, dispersion: 1.1212, characteristic_dimension: 9.582, tortuosity: 1.0, score: 0.2736}
  - name: forest-medium-001
    dim: 2
    family: forest
    tier: medium
    step_limit: 129
    start: {position: [14.285, 44.935], heading: -1.55}
    target: {center: [6.579, 12.083], radius: 2.0}
    obstacles:
      - {center: [4.797, 39.805], radius: 2.286}
      - {center: [15.259, 15.187], radius: 1.324}
      - {center: [1.123, 23.741], radius: 1.759}
      - {center: [23.841, 11.219], radius: 1.757}
      - {center: [21.43, 34.04], radius: 1.441}
      - {center: [13.361, 23.655], radius: 1.489}
      - {center: [24.858, 21.392], radius: 2.045}
      - {center: [18.139, 26.837], radius: 1.163}
      - {center: [7.736, 28.229], radius: 1.592}
      - {center: [16.016, 37.253], radius: 1.703}
      - {center: [23.206, 28.704], radius: 1.005}
      - {center: [4.988, 18.743], radius: 1.51}
      - {center: [27.656, 37.019], radius: 1.463}
    oracle: {waypoints: [[14.285, 44.935], [29.625, 40.625], [30.875, 39.625], [31.625, 37.875], [31.625, 35.875], [29.375, 19.875], [28.125, 18.125], [24.625, 15.625], [22.375, 15.375], [16.875, 11.625], [15.125, 11.125], [6.579, 12.083]], planned_length: 63.388, driven_length: 64.0856, optimal_time: 21.3619, step_limit: 129, oracle_steps: 68, min_clearance: 2.201, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.6023, dispersion: 3.0039, characteristic_dimension: 6.3916, tortuosity: 1.8785, score: 0.4819}
  - name: forest-medium-002
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [10.583, 11.664], heading: 0.755}
    target: {center: [32.987, 33.291], radius: 2.0}
    obstacles:
      - {center: [15.026, 24.507], radius: 1.119}
      - {center: [15.348, 40.963], radius: 2.418}
      - {center: [9.299, 27.569], radius: 1.682}
      - {center: [25.026, 10.62], radius: 1.391}
      - {center: [30.842, 10.851], radius: 1.228}
      - {center: [32.045, 28.11], radius: 1.911}
      - {center: [26.397, 2.072], radius: 1.503}
      - {center: [16.035, 30.823], radius: 1.703}
      - {center: [28.955, 17.953], radius: 2.246}
      - {center: [21.911, 35.621], radius: 1.562}
      - {center: [20.498, 19.268], radius: 1.091}
      - {center: [22.855, 28.881], radius: 1.43}
      - {center: [41.584, 20.233], radius: 1.675}
      - {center: [18.605, 10.068], radius: 1.658}
      - {center: [11.056, 18.365], radius: 1.59}
      - {center: [4.169, 32.228], radius: 1.929}
      - {center: [38.903, 11.642], radius: 2.245}
    oracle: {waypoints: [[10.583, 11.664], [16.875, 18.625], [16.875, 20.375], [18.125, 22.125], [25.375, 25.625], [27.625, 28.625], [27.875, 30.125], [30.875, 33.375], [32.987, 33.291]], planned_length: 33.1417, driven_length: 32.2358, optimal_time: 10.7453, step_limit: 65, oracle_steps: 34, min_clearance: 1.974, buffer: 1.0}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.3637, dispersion: 5.1343, characteristic_dimension: 5.3795, tortuosity: 1.0643, score: 0.4789}
  - name: forest-medium-003
    dim: 2
    family: forest
    tier: medium
    step_limit: 59
    start: {position: [29.96, 36.759], heading: -0.557}
    target: {center: [44.15, 10.155], radius: 2.0}
    obstacles:
      - {center: [44.416, 26.88], radius: 2.426}
      - {center: [25.251, 18.223], radius: 1.001}
      - {center: [38.498, 11.613], radius: 1.707}
    oracle: {waypoints: [[29.96, 36.759], [44.15, 10.155]], planned_length: 30.1518, driven_length: 29.0539, optimal_time: 9.6846, step_limit: 59, oracle_steps: 30, min_clearance: 2.6492, buffer: 1.0}
    metrics: {closest_obstacle: 2.594, average_visibility: 6.8535, dispersion: 1.5082, characteristic_dimension: 9.6067, tortuosity: 1.0, score: 0.282}
  - name: forest-medium-004
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [6.947, 16.906], heading: -0.263}
    target: {center: [40.608, 15.72], radius: 2.0}
    obstacles:
      - {center: [31.125, 27.711], radius: 1.876}
      - {center: [15.083, 33.237], radius: 2.003}
      - {center: [32.245, 12.585], radius: 2.162}
      - {center: [16.876, 6.547], radius: 1.228}
      - {center: [11.764, 21.004], radius: 2.281}
    oracle: {waypoints: [[6.947, 16.906], [11.875, 16.125], [33.125, 17.375], [40.608, 15.72]], planned_length: 33.9401, driven_length: 32.4294, optimal_time: 10.8098, step_limit: 65, oracle_steps: 33, min_clearance: 2.5904, buffer: 1.0}
    metrics: {closest_obstacle: 2.5221, average_visibility: 6.6817, dispersion: 1.7518, characteristic_dimension: 9.5521, tortuosity: 1.0077, score: 0.2981}
  - name: forest-medium-005
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [43.075, 33.734], heading: 2.963}
    target: {center: [10.434, 38.205], radius: 2.0}
    obstacles:
      - {center: [21.301, 34.767], radius: 1.59}
      - {center: [13.389, 20.222], radius: 2.345}
      - {center: [33.824, 25.145], radius: 2.43}
      - {center: [16.791, 26.732], radius: 1.288}
      - {center: [32.666, 44.341], radius: 2.079}
      - {center: [39.93, 46.45], radius: 1.208}
      - {center: [23.468, 16.776], radius: 1.76}
      - {center: [12.031, 33.619], radius: 1.54}
      - {center: [22.355, 43.075], radius: 1.153}
      - {center: [23.934, 24.171], radius: 2.362}
      - {center: [17.76, 47.693], radius: 1.482}
      - {center: [29.003, 32.62], radius: 2.234}
      - {center: [37.775, 38.566], radius: 2.495}
      - {center: [36.669, 17.84], radius: 1.387}
    oracle: {waypoints: [[43.075, 33.734], [37.125, 33.375], [34.875, 34.375], [29.375, 38.125], [21.375, 38.875], [10.434, 38.205]], planned_length: 34.0764, driven_length: 32.9414, optimal_time: 10.9805, step_limit: 66, oracle_steps: 34, min_clearance: 2.1182, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.3467, dispersion: 4.6812, characteristic_dimension: 5.7789, tortuosity: 1.0343, score: 0.4552}
  - name: forest-medium-006
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [37.148, 8.764], heading: 2.176}
    target: {center: [21.267, 37.268], radius: 2.0}
    obstacles:
      - {center: [34.757, 18.704], radius: 2.031}
      - {center: [46.535, 29.337], radius: 1.85}
      - {center: [33.415, 37.381], radius: 1.063}
      - {center: [24.184, 9.981], radius: 1.701}
      - {center: [20.58, 27.554], radius: 1.888}
    oracle: {waypoints: [[37.148, 8.764], [25.125, 23.125], [25.125, 28.375], [21.267, 37.268]], planned_length: 33.6732, driven_length: 32.8782, optimal_time: 10.9594, step_limit: 66, oracle_steps: 34, min_clearance: 2.2946, buffer: 1.0}
    metrics: {closest_obstacle: 2.517, average_visibility: 6.7058, dispersion: 1.8382, characteristic_dimension: 9.5269, tortuosity: 1.032, score: 0.3049}
  - name: forest-medium-007
    dim: 2
    family: forest
    tier: medium
    step_limit: 137
    start: {position: [38.301, 26.858], heading: -2.976}
    target: {center: [6.45, 13.237], radius: 2.0}
    obstacles:
      - {center: [23.012, 26.262], radius: 1.98}
      - {center: [7.654, 30.581], radius: 2.387}
      - {center: [20.84, 33.19], radius: 1.544}
      - {center: [35.839, 11.485], radius: 1.364}
      - {center: [20.258, 0.602], radius: 1.447}
      - {center: [21.622, 6.968], radius: 1.686}
      - {center: [8.797, 22.8], radius: 2.36}
      - {center: [28.528, 31.376], radius: 1.235}
      - {center: [28.59, 10.757], radius: 1.826}
      - {center: [34.68, 19.16], radius: 1.232}
      - {center: [26.202, 1.664], radius: 1.366}
      - {center: [28.4, 38.793], radius: 1.484}
      - {center: [21.823, 15.562], radius: 2.194}
      - {center: [16.414, 37.064], radius: 1.178}
      - {center: [11.016, 8.033], radius: 1.482}
      - {center: [30.669, 25.502], radius: 1.569}
      - {center: [15.953, 19.145], radius: 1.026}
      - {center: [33.754, 4.111], radius: 1.813}
      - {center: [14.533, 32.104], radius: 1.033}
    oracle: {waypoints: [[38.301, 26.858], [31.625, 41.375], [30.125, 42.625], [27.625, 42.875], [14.875, 40.625], [4.375, 34.375], [2.875, 32.375], [2.625, 29.625], [4.125, 20.875], [6.45, 13.237]], planned_length: 67.7329, driven_length: 68.305, optimal_time: 22.7683, step_limit: 137, oracle_steps: 72, min_clearance: 2.3101, buffer: 1.0}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.3842, dispersion: 3.4559, characteristic_dimension: 5.2682, tortuosity: 1.9553, score: 0.5241}
  - name: forest-medium-008
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [28.912, 11.551], heading: 1.717}
    target: {center: [10.36, 41.903], radius: 2.0}
    obstacles:
      - {center: [30.584, 22.215], radius: 1.449}
      - {center: [21.77, 13.34], radius: 1.632}
      - {center: [11.652, 21.419], radius: 1.861}
      - {center: [25.074, 40.879], radius: 1.571}
      - {center: [36.897, 29.743], radius: 1.937}
      - {center: [32.348, 37.432], radius: 1.245}
      - {center: [10.043, 9.125], radius: 1.641}
      - {center: [4.502, 28.456], radius: 1.795}
      - {center: [17.804, 26.431], radius: 1.075}
      - {center: [28.542, 48.414], radius: 1.069}
      - {center: [0.942, 21.698], radius: 1.109}
      - {center: [17.748, 41.716], radius: 1.193}
      - {center: [14.714, 33.73], radius: 1.764}
    oracle: {waypoints: [[28.912, 11.551], [18.375, 36.125], [16.125, 38.375], [10.36, 41.903]], planned_length: 36.6786, driven_length: 35.2704, optimal_time: 11.7568, step_limit: 71, oracle_steps: 36, min_clearance: 1.996, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.6439, dispersion: 3.473, characteristic_dimension: 5.602, tortuosity: 1.0311, score: 0.4192}
  - name: forest-medium-009
    dim: 2
    family: forest
    tier: medium
    step_limit: 136
    start: {position: [21.991, 18.406], heading: 1.205}
    target: {center: [41.52, 42.936], radius: 2.0}
    obstacles:
      - {center: [17.693, 34.042], radius: 1.949}
      - {center: [42.479, 33.213], radius: 1.245}
      - {center: [41.357, 17.206], radius: 1.405}
      - {center: [26.294, 33.877], radius: 2.3}
      - {center: [23.229, 48.894], radius: 1.661}
      - {center: [38.068, 37.903], radius: 1.941}
      - {center: [37.939, 26.719], radius: 1.157}
      - {center: [31.523, 41.378], radius: 1.173}
      - {center: [32.856, 19.177], radius: 1.395}
      - {center: [27.071, 24.05], radius: 2.247}
      - {center: [46.828, 20.357], radius: 1.902}
      - {center: [17.244, 44.091], radius: 1.508}
      - {center: [44.027, 26.638], radius: 1.55}
      - {center: [39.406, 10.174], radius: 1.474}
      - {center: [10.037, 34.243], radius: 2.399}
      - {center: [23.652, 42.59], radius: 1.051}
      - {center: [33.761, 31.685], radius: 1.373}
    oracle: {waypoints: [[21.991, 18.406], [6.375, 30.875], [5.375, 32.375], [5.125, 33.875], [5.125, 35.625], [6.125, 37.375], [8.375, 39.375], [24.375, 38.875], [26.125, 39.875], [28.875, 44.125], [30.625, 45.125], [32.625, 45.125], [41.52, 42.936]], planned_length: 66.3443, driven_length: 67.9745, optimal_time: 22.6582, step_limit: 136, oracle_steps: 72, min_clearance: 2.3968, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.4306, dispersion: 4.2097, characteristic_dimension: 5.8351, tortuosity: 2.1159, score: 0.539}
  - name: forest-medium-010
    dim: 2
    family: forest
    tier: medium
    step_limit: 74
    start: {position: [10.797, 38.124], heading: -0.181}
    target: {center: [41.444, 38.49], radius: 2.0}
    obstacles:
      - {center: [15.598, 19.228], radius: 2.234}
      - {center: [25.946, 47.916], radius: 1.424}
      - {center: [37.753, 23.527], radius: 1.754}
      - {center: [18.566, 41.09], radius: 1.824}
      - {center: [17.464, 27.597], radius: 1.555}
      - {center: [33.257, 49.806], radius: 1.738}
      - {center: [30.744, 40.57], radius: 2.12}
      - {center: [22.747, 18.431], radius: 1.386}
      - {center: [35.6, 34.95], radius: 2.274}
      - {center: [30.842, 25.352], radius: 1.776}
      - {center: [24.273, 38.625], radius: 1.055}
      - {center: [26.328, 31.119], radius: 1.945}
      - {center: [18.609, 34.513], radius: 1.55}
    oracle: {waypoints: [[10.797, 38.124], [15.625, 44.375], [17.125, 45.375], [19.125, 45.625], [25.875, 43.875], [27.625, 44.125], [29.375, 45.125], [31.375, 45.375], [33.625, 44.375], [41.444, 38.49]], planned_length: 36.7372, driven_length: 36.6228, optimal_time: 12.2076, step_limit: 74, oracle_steps: 40, min_clearance: 1.8932, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.1959, dispersion: 4.473, characteristic_dimension: 5.472, tortuosity: 1.1986, score: 0.4864}
  - name: forest-medium-011
    dim: 2
    family: forest
    tier: medium
    step_limit: 63
    start: {position: [35.604, 9.381], heading: 2.359}
    target: {center: [17.256, 36.082], radius: 2.0}
    obstacles:
      - {center: [6.39, 17.12], radius: 1.876}
      - {center: [20.05, 21.11], radius: 2.332}
      - {center: [24.266, 7.824], radius: 2.269}
      - {center: [25.2, 34.748], radius: 2.468}
      - {center: [38.16, 33.153], radius: 2.002}
    oracle: {waypoints: [[35.604, 9.381], [17.256, 36.082]], planned_length: 32.3974, driven_length: 31.4603, optimal_time: 10.4868, step_limit: 63, oracle_steps: 32, min_clearance: 3.3057, buffer: 1.0}
    metrics: {closest_obstacle: 3.3249, average_visibility: 6.8109, dispersion: 1.5878, characteristic_dimension: 9.7946, tortuosity: 1.0, score: 0.2552}
  - name: forest-medium-012
    dim: 2
    family: forest
    tier: medium
    step_limit: 64
    start: {position: [30.447, 39.311], heading: -1.633}
    target: {center: [12.98, 12.071], radius: 2.0}
    obstacles:
      - {center: [38.546, 27.465], radius: 1.864}
      - {center: [1.929, 27.306], radius: 1.324}
      - {center: [19.824, 15.805], radius: 2.432}
      - {center: [14.076, 30.614], radius: 2.006}
      - {center: [10.302, 44.391], radius: 1.371}
    oracle: {waypoints: [[30.447, 39.311], [12.875, 14.625], [12.98, 12.071]], planned_length: 32.8575, driven_length: 31.6687, optimal_time: 10.5562, step_limit: 64, oracle_steps: 33, min_clearance: 2.5153, buffer: 1.0}
    metrics: {closest_obstacle: 2.5456, average_visibility: 6.825, dispersion: 1.2932, characteristic_dimension: 9.5808, tortuosity: 1.0154, score: 0.2827}
  - name: forest-medium-013
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [22.46, 39.501], heading: -1.733}
    target: {center: [25.821, 9.277], radius: 2.0}
    obstacles:
      - {center: [43.626, 14.246], radius: 1.366}
      - {center: [22.14, 23.427], radius: 2.086}
      - {center: [28.056, 17.341], radius: 2.099}
      - {center: [3.893, 31.174], radius: 1.307}
      - {center: [12.79, 31.783], radius: 2.475}
      - {center: [16.019, 13.203], radius: 1.826}
      - {center: [36.456, 18.475], radius: 1.872}
      - {center: [26.365, 31.892], radius: 1.637}
      - {center: [7.084, 16.982], radius: 1.502}
      - {center: [40.776, 27.48], radius: 2.37}
      - {center: [11.151, 22.403], radius: 1.792}
      - {center: [37.643, 35.565], radius: 1.348}
      - {center: [7.669, 9.473], radius: 1.579}
      - {center: [33.776, 30.099], radius: 1.695}
      - {center: [29.746, 25.183], radius: 1.579}
    oracle: {waypoints: [[22.46, 39.501], [17.375, 23.625], [17.875, 21.375], [25.821, 9.277]], planned_length: 33.4495, driven_length: 32.1389, optimal_time: 10.713, step_limit: 65, oracle_steps: 33, min_clearance: 2.4064, buffer: 1.0}
    metrics: {closest_obstacle: 2.5129, average_visibility: 6.548, dispersion: 4.4444, characteristic_dimension: 7.2494, tortuosity: 1.0999, score: 0.4281}
  - name: forest-medium-014
    dim: 2
    family: forest
    tier: medium
    step_limit: 114
    start: {position: [39.55, 34.189], heading: -2.486}
    target: {center: [8.022, 18.027], radius: 2.0}
    obstacles:
      - {center: [33.612, 36.253], radius: 2.133}
      - {center: [31.283, 9.812], radius: 2.456}
      - {center: [28.524, 22.113], radius: 1.156}
      - {center: [10.134, 24.541], radius: 1.945}
      - {center: [19.966, 40.921], radius: 1.472}
      - {center: [18.912, 22.09], radius: 2.155}
      - {center: [28.048, 42.282], radius: 2.424}
      - {center: [18.137, 34.619], radius: 1.164}
      - {center: [26.903, 28.667], radius: 1.973}
      - {center: [4.504, 37.286], radius: 1.018}
      - {center: [34.599, 25.504], radius: 1.516}
      - {center: [43.673, 15.511], radius: 1.018}
      - {center: [9.77, 31.993], radius: 2.251}
      - {center: [27.112, 15.652], radius: 1.43}
      - {center: [34.213, 16.813], radius: 1.705}
      - {center: [40.044, 22.152], radius: 1.793}
      - {center: [11.642, 39.216], radius: 1.1}
      - {center: [19.372, 7.283], radius: 1.139}
      - {center: [24.904, 5.785], radius: 1.425}
      - {center: [13.871, 14.979], radius: 2.299}
    oracle: {waypoints: [[39.55, 34.189], [34.375, 31.375], [29.875, 32.125], [28.125, 33.125], [26.625, 33.375], [24.125, 32.375], [22.375, 30.375], [22.375, 25.375], [23.625, 23.375], [23.625, 20.875], [22.625, 19.125], [17.625, 11.875], [15.875, 10.375], [13.875, 10.125], [11.875, 10.375], [10.375, 11.625], [8.125, 14.625], [8.022, 18.027]], planned_length: 55.4622, driven_length: 56.7843, optimal_time: 18.9281, step_limit: 114, oracle_steps: 59, min_clearance: 2.2324, buffer: 1.0}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.2439, dispersion: 4.6816, characteristic_dimension: 6.0528, tortuosity: 1.5654, score: 0.519}
  - name: forest-medium-015
    dim: 2
    family: forest
    tier: medium
    step_limit: 89
    start: {position: [14.567, 31.383], heading: -1.413}
    target: {center: [31.967, 5.028], radius: 2.0}
    obstacles:
      - {center: [15.82, 14.375], radius: 1.663}
      - {center: [3.776, 15.489], radius: 2.282}
      - {center: [16.752, 1.924], radius: 2.497}
      - {center: [28.112, 30.618], radius: 1.081}
      - {center: [23.97, 16.142], radius: 1.77}
      - {center: [35.113, 10.517], radius: 2.102}
      - {center: [11.481, 20.422], radius: 1.059}
      - {center: [24.159, 5.81], radius: 1.785}
      - {center: [23.298, 26.349], radius: 1.159}
      - {center: [17.262, 23.75], radius: 1.175}
      - {center: [37.692, 16.984], radius: 1.224}
      - {center: [34.62, 34.985], radius: 1.548}
      - {center: [34.451, 26.979], radius: 2.028}
      - {center: [29.009, 22.951], radius: 1.096}
      - {center: [43.648, 21.445], radius: 2.302}
      - {center: [7.012, 7.627], radius: 1.499}
    oracle: {waypoints: [[14.567, 31.383], [8.125, 21.875], [7.875, 20.625], [7.875, 19.375], [12.375, 11.875], [14.125, 10.125], [25.375, 10.125], [27.375, 8.875], [31.967, 5.028]], planned_length: 44.8299, driven_length: 44.4482, optimal_time: 14.8161, step_limit: 89, oracle_steps: 47, min_clearance: 2.2328, buffer: 1.0}
    metrics: {closest_obstacle: 2.5171, average_visibility: 6.4537, dispersion: 4.9392, characteristic_dimension: 6.0782, tortuosity: 1.4195, score: 0.5052}
  - name: forest-medium-016
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [25.703, 39.668], heading: -2.159}
    target: {center: [12.19, 10.104], radius: 2.0}
    obstacles:
      - {center: [25.417, 11.964], radius: 1.268}
      - {center: [9.027, 39.123], radius: 2.001}
      - {center: [4.98, 24.478], radius: 1.169}
      - {center: [34.82, 29.126], radius: 1.993}
      - {center: [29.173, 26.086], radius: 1.252}
      - {center: [16.268, 32.983], radius: 2.243}
      - {center: [9.171, 29.707], radius: 1.675}
      - {center: [21.437, 26.963], radius: 1.96}
      - {center: [34.116, 17.799], radius: 2.355}
      - {center: [19.016, 13.35], radius: 1.422}
      - {center: [14.888, 19.278], radius: 1.771}
      - {center: [5.532, 16.568], radius: 2.206}
      - {center: [26.371, 31.138], radius: 1.408}
      - {center: [31.05, 4.183], radius: 1.335}
      - {center: [26.335, 19.662], radius: 1.812}
      - {center: [41.406, 26.794], radius: 1.712}
      - {center: [33.221, 10.658], radius: 1.83}
    oracle: {waypoints: [[25.703, 39.668], [19.375, 30.375], [11.625, 20.875], [11.125, 19.125], [12.19, 10.104]], planned_length: 34.4068, driven_length: 33.2524, optimal_time: 11.0841, step_limit: 67, oracle_steps: 34, min_clearance: 1.6921, buffer: 0.25}
    metrics: {closest_obstacle: 1.7669, average_visibility: 6.2244, dispersion: 5.1079, characteristic_dimension: 3.7532, tortuosity: 1.0585, score: 0.5375}
  - name: forest-medium-017
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [33.874, 9.294], heading: 1.309}
    target: {center: [32.67, 43.509], radius: 2.0}
    obstacles:
      - {center: [34.14, 27.14], radius: 2.006}
      - {center: [18.83, 15.393], radius: 1.779}
      - {center: [39.268, 38.128], radius: 1.611}
      - {center: [13.072, 37.281], radius: 1.541}
      - {center: [40.354, 16.346], radius: 1.717}
    oracle: {waypoints: [[33.874, 9.294], [29.625, 26.625], [29.625, 28.375], [32.67, 43.509]], planned_length: 35.0316, driven_length: 33.9405, optimal_time: 11.3135, step_limit: 68, oracle_steps: 35, min_clearance: 2.3972, buffer: 1.0}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.8203, dispersion: 1.6479, characteristic_dimension: 9.5092, tortuosity: 1.0232, score: 0.296}
  - name: forest-medium-018
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [9.966, 44.42], heading: -1.451}
    target: {center: [17.163, 10.063], radius: 2.0}
    obstacles:
      - {center: [4.302, 21.359], radius: 1.638}
      - {center: [17.065, 35.879], radius: 1.541}
      - {center: [27.256, 21.842], radius: 2.35}
      - {center: [28.974, 34.105], radius: 1.571}
    oracle: {waypoints: [[9.966, 44.42], [17.163, 10.063]], planned_length: 35.1027, driven_length: 33.4971, optimal_time: 11.1657, step_limit: 67, oracle_steps: 34, min_clearance: 3.5447, buffer: 1.0}
    metrics: {closest_obstacle: 3.6571, average_visibility: 6.9364, dispersion: 0.831, characteristic_dimension: 10.7211, tortuosity: 1.0, score: 0.2038}
  - name: forest-medium-019
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [43.76, 8.028], heading: 2.506}
    target: {center: [16.526, 27.532], radius: 2.0}
    obstacles:
      - {center: [40.465, 32.923], radius: 1.244}
      - {center: [11.346, 9.583], radius: 1.468}
      - {center: [22.559, 30.331], radius: 2.45}
      - {center: [29.615, 4.285], radius: 2.037}
      - {center: [28.129, 17.725], radius: 1.214}
      - {center: [41.043, 12.828], radius: 1.051}
      - {center: [44.315, 23.515], radius: 1.683}
      - {center: [17.269, 4.579], radius: 1.131}
      - {center: [36.693, 20.665], radius: 1.566}
      - {center: [30.325, 35.248], radius: 1.051}
      - {center: [19.237, 19.556], radius: 1.29}
      - {center: [23.397, 12.023], radius: 1.604}
    oracle: {waypoints: [[43.76, 8.028], [39.125, 9.625], [31.875, 17.875], [31.625, 19.375], [29.875, 21.375], [16.526, 27.532]], planned_length: 34.7641, driven_length: 33.5275, optimal_time: 11.1758, step_limit: 68, oracle_steps: 35, min_clearance: 1.9928, buffer: 1.0}
    metrics: {closest_obstacle: 2.5047, average_visibility: 6.5561, dispersion: 3.6312, characteristic_dimension: 6.3189, tortuosity: 1.0378, score: 0.4139}
  - name: forest-medium-020
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [40.817, 16.907], heading: 2.231}
    target: {center: [13.73, 33.287], radius: 2.0}
    obstacles:
      - {center: [37.795, 33.105], radius: 2.456}
      - {center: [30.39, 26.545], radius: 1.22}
      - {center: [20.467, 27.603], radius: 1.78}
      - {center: [34.181, 18.481], radius: 2.083}
      - {center: [24.795, 9.375], radius: 2.15}
      - {center: [33.743, 42.494], radius: 1.634}
      - {center: [18.555, 15.788], radius: 2.01}
      - {center: [12.326, 25.973], radius: 1.135}
      - {center: [24.824, 40.536], radius: 1.084}
    oracle: {waypoints: [[40.817, 16.907], [33.375, 28.875], [28.375, 33.375], [13.73, 33.287]], planned_length: 35.4652, driven_length: 34.2033, optimal_time: 11.4011, step_limit: 69, oracle_steps: 35, min_clearance: 2.5458, buffer: 1.0}
    metrics: {closest_obstacle: 2.5088, average_visibility: 6.6402, dispersion: 3.3986, characteristic_dimension: 6.2573, tortuosity: 1.1204, score: 0.4208}
  - name: forest-medium-021
    dim: 2
    family: forest
    tier: medium
    step_limit: 73
    start: {position: [9.815, 22.236], heading: 0.13}
    target: {center: [42.885, 10.624], radius: 2.0}
    obstacles:
      - {center: [15.804, 10.259], radius: 2.291}
      - {center: [15.513, 0.772], radius: 2.099}
      - {center: [33.983, 23.63], radius: 1.163}
      - {center: [29.162, 34.348], radius: 1.935}
      - {center: [31.214, 15.167], radius: 1.756}
      - {center: [20.811, 18.04], radius: 1.671}
      - {center: [31.504, 4.381], radius: 1.127}
      - {center: [20.064, 35.735], radius: 1.999}
      - {center: [24.897, 27.355], radius: 1.601}
      - {center: [38.493, 29.842], radius: 1.805}
      - {center: [38.305, 11.304], radius: 1.405}
    oracle: {waypoints: [[9.815, 22.236], [21.625, 22.375], [33.125, 19.125], [40.875, 14.375], [42.875, 11.875], [42.885, 10.624]], planned_length: 37.3037, driven_length: 36.0379, optimal_time: 12.0126, step_limit: 73, oracle_steps: 37, min_clearance: 2.2432, buffer: 1.0}
    metrics: {closest_obstacle: 2.5209, average_visibility: 6.5546, dispersion: 3.5762, characteristic_dimension: 6.0406, tortuosity: 1.0643, score: 0.4218}
  - name: forest-medium-022
    dim: 2
    family: forest
    tier: medium
    step_limit: 82
    start: {position: [41.898, 6.554], heading: 2.037}
    target: {center: [41.199, 42.45], radius: 2.0}
    obstacles:
      - {center: [27.439, 19.541], radius: 1.536}
      - {center: [29.312, 37.818], radius: 2.413}
      - {center: [47.94, 26.513], radius: 1.318}
      - {center: [41.177, 36.269], radius: 2.348}
      - {center: [36.828, 30.529], radius: 1.726}
      - {center: [27.357, 11.999], radius: 1.9}
      - {center: [41.78, 15.888], radius: 2.402}
      - {center: [30.728, 28.055], radius: 1.709}
      - {center: [36.507, 21.108], radius: 1.013}
      - {center: [22.952, 30.206], radius: 2.199}
      - {center: [33.416, 11.115], radius: 1.15}
    oracle: {waypoints: [[41.898, 6.554], [46.625, 14.375], [46.875, 16.625], [43.875, 26.625], [46.125, 35.875], [45.875, 38.125], [44.375, 40.125], [41.199, 42.45]], planned_length: 40.0623, driven_length: 40.5359, optimal_time: 13.512, step_limit: 82, oracle_steps: 43, min_clearance: 2.7662, buffer: 1.0}
    metrics: {closest_obstacle: 2.5256, average_visibility: 6.0979, dispersion: 3.9383, characteristic_dimension: 5.8183, tortuosity: 1.1159, score: 0.4565}
  - name: forest-medium-023
    dim: 2
    family: forest
    tier: medium
    step_limit: 157
    start: {position: [41.71, 30.527], heading: 2.382}
    target: {center: [11.943, 44.722], radius: 2.0}
    obstacles:
      - {center: [24.049, 43.233], radius: 2.444}
      - {center: [20.372, 30.821], radius: 2.43}
      - {center: [29.183, 14.534], radius: 2.126}
      - {center: [32.958, 33.434], radius: 1.439}
      - {center: [39.498, 41.527], radius: 1.551}
      - {center: [32.233, 43.005], radius: 1.45}
      - {center: [12.109, 26.856], radius: 1.962}
      - {center: [16.809, 38.735], radius: 2.164}
      - {center: [20.063, 22.775], radius: 1.303}
      - {center: [15.637, 47.253], radius: 1.1}
      - {center: [30.383, 21.747], radius: 1.332}
      - {center: [36.876, 46.577], radius: 1.005}
      - {center: [27.696, 28.251], radius: 1.37}
      - {center: [6.146, 27.897], radius: 1.02}
      - {center: [10.457, 34.307], radius: 1.277}
    oracle: {waypoints: [[41.71, 30.527], [33.125, 11.875], [31.625, 10.375], [29.625, 9.875], [27.875, 9.875], [3.875, 25.125], [2.875, 26.125], [2.625, 27.375], [2.625, 29.125], [11.943, 44.722]], planned_length: 77.5084, driven_length: 78.1335, optimal_time: 26.0445, step_limit: 157, oracle_steps: 83, min_clearance: 2.4599, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5791, dispersion: 2.9551, characteristic_dimension: 5.1269, tortuosity: 2.3503, score: 0.5257}
  - name: forest-medium-024
    dim: 2
    family: forest
    tier: medium
    step_limit: 133
    start: {position: [21.909, 42.112], heading: -2.014}
    target: {center: [16.242, 9.901], radius: 2.0}
    obstacles:
      - {center: [32.801, 19.675], radius: 1.577}
      - {center: [25.397, 36.124], radius: 1.547}
      - {center: [12.236, 13.717], radius: 2.038}
      - {center: [14.7, 31.9], radius: 1.613}
      - {center: [25.029, 28.519], radius: 1.45}
      - {center: [9.602, 36.955], radius: 1.756}
      - {center: [16.722, 38.697], radius: 1.565}
      - {center: [17.819, 20.574], radius: 1.448}
      - {center: [3.01, 20.48], radius: 1.093}
      - {center: [34.212, 32.439], radius: 2.378}
      - {center: [0.869, 36.886], radius: 1.326}
      - {center: [31.751, 12.255], radius: 1.949}
      - {center: [36.822, 25.913], radius: 1.08}
      - {center: [20.89, 14.57], radius: 1.492}
      - {center: [26.147, 21.305], radius: 2.26}
      - {center: [4.847, 26.919], radius: 1.759}
      - {center: [4.247, 14.288], radius: 1.215}
      - {center: [37.365, 15.787], radius: 1.032}
      - {center: [11.182, 23.722], radius: 1.626}
    oracle: {waypoints: [[21.909, 42.112], [36.625, 36.875], [38.125, 35.625], [39.125, 33.625], [41.125, 22.125], [40.875, 14.625], [39.875, 13.125], [33.875, 8.125], [31.375, 7.625], [16.242, 9.901]], planned_length: 66.4512, driven_length: 66.2706, optimal_time: 22.0902, step_limit: 133, oracle_steps: 71, min_clearance: 2.1865, buffer: 1.0}
    metrics: {closest_obstacle: 2.5105, average_visibility: 6.5789, dispersion: 2.9738, characteristic_dimension: 9.5226, tortuosity: 2.0318, score: 0.4326}
  - name: forest-medium-025
    dim: 2
    family: forest
    tier: medium
    step_limit: 76
    start: {position: [36.488, 31.219], heading: -3.036}
    target: {center: [5.885, 38.626], radius: 2.0}
    obstacles:
      - {center: [19.027, 38.701], radius: 1.089}
      - {center: [28.045, 40.321], radius: 2.286}
      - {center: [25.582, 14.972], radius: 1.856}
      - {center: [10.244, 22.755], radius: 2.334}
      - {center: [18.822, 30.187], radius: 2.121}
      - {center: [35.48, 48.601], radius: 1.618}
      - {center: [11.198, 34.966], radius: 1.272}
      - {center: [29.579, 31.264], radius: 2.274}
      - {center: [16.039, 16.641], radius: 1.568}
    oracle: {waypoints: [[36.488, 31.219], [32.625, 27.375], [30.375, 26.375], [27.875, 26.625], [26.375, 27.625], [23.375, 31.375], [22.625, 33.125], [20.375, 34.875], [17.875, 35.125], [12.625, 38.625], [10.375, 38.875], [5.885, 38.626]], planned_length: 37.3668, driven_length: 37.5069, optimal_time: 12.5023, step_limit: 76, oracle_steps: 40, min_clearance: 1.9475, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.3452, dispersion: 3.7219, characteristic_dimension: 5.3117, tortuosity: 1.1868, score: 0.4647}
  - name: forest-medium-026
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [10.224, 30.531], heading: -0.915}
    target: {center: [36.791, 10.097], radius: 2.0}
    obstacles:
      - {center: [6.977, 8.952], radius: 1.894}
      - {center: [33.554, 16.152], radius: 1.421}
      - {center: [16.665, 9.785], radius: 1.409}
      - {center: [18.888, 20.83], radius: 1.741}
      - {center: [43.222, 22.057], radius: 2.47}
      - {center: [31.389, 26.775], radius: 1.829}
      - {center: [25.915, 35.67], radius: 1.246}
      - {center: [21.632, 0.158], radius: 1.32}
      - {center: [40.161, 30.701], radius: 1.066}
      - {center: [33.282, 37.017], radius: 1.122}
      - {center: [25.381, 9.728], radius: 2.225}
      - {center: [6.125, 17.275], radius: 1.824}
      - {center: [16.834, 28.82], radius: 1.228}
    oracle: {waypoints: [[10.224, 30.531], [15.375, 24.875], [19.625, 25.125], [21.125, 24.625], [29.625, 15.875], [29.875, 14.375], [32.125, 11.875], [36.791, 10.097]], planned_length: 35.5648, driven_length: 34.9359, optimal_time: 11.6453, step_limit: 70, oracle_steps: 37, min_clearance: 1.9287, buffer: 1.0}
    metrics: {closest_obstacle: 2.5005, average_visibility: 6.5284, dispersion: 3.3056, characteristic_dimension: 5.4355, tortuosity: 1.0611, score: 0.427}
  - name: forest-medium-027
    dim: 2
    family: forest
    tier: medium
    step_limit: 71
    start: {position: [32.94, 32.463], heading: -1.965}
    target: {center: [6.686, 9.999], radius: 2.0}
    obstacles:
      - {center: [31.491, 9.583], radius: 1.893}
      - {center: [13.839, 30.357], radius: 1.115}
      - {center: [27.027, 31.383], radius: 1.275}
      - {center: [11.684, 16.149], radius: 2.061}
    oracle: {waypoints: [[32.94, 32.463], [29.875, 28.875], [14.875, 12.875], [11.375, 9.875], [6.686, 9.999]], planned_length: 35.951, driven_length: 35.1571, optimal_time: 11.719, step_limit: 71, oracle_steps: 36, min_clearance: 2.486, buffer: 1.0}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.7566, dispersion: 1.5862, characteristic_dimension: 9.5084, tortuosity: 1.0405, score: 0.2996}
  - name: forest-medium-028
    dim: 2
    family: forest
    tier: medium
    step_limit: 83
    start: {position: [15.218, 26.968], heading: 0.667}
    target: {center: [41.439, 43.612], radius: 2.0}
    obstacles:
      - {center: [44.226, 29.38], radius: 1.503}
      - {center: [22.933, 42.607], radius: 1.197}
      - {center: [14.051, 41.872], radius: 1.71}
      - {center: [25.208, 29.097], radius: 1.8}
      - {center: [34.377, 40.196], radius: 2.027}
      - {center: [32.008, 15.752], radius: 2.125}
      - {center: [38.148, 28.461], radius: 1.311}
      - {center: [39.833, 20.314], radius: 1.6}
      - {center: [32.857, 31.217], radius: 1.461}
      - {center: [41.479, 38.81], radius: 1.354}
      - {center: [27.654, 21.933], radius: 1.868}
      - {center: [15.725, 35.013], radius: 2.264}
      - {center: [27.62, 39.074], radius: 1.176}
      - {center: [13.294, 48.47], radius: 1.465}
      - {center: [28.781, 45.866], radius: 1.42}
    oracle: {waypoints: [[15.218, 26.968], [26.375, 35.375], [40.125, 35.125], [41.625, 34.875], [43.125, 35.125], [44.875, 36.625], [45.375, 38.375], [45.375, 39.875], [44.625, 41.125], [42.125, 43.625], [41.439, 43.612]], planned_length: 42.0678, driven_length: 41.4741, optimal_time: 13.8247, step_limit: 83, oracle_steps: 43, min_clearance: 1.9537, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.3175, dispersion: 5.6, characteristic_dimension: 5.8435, tortuosity: 1.3545, score: 0.5236}
  - name: forest-medium-029
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [5.047, 20.317], heading: 0.799}
    target: {center: [27.988, 43.252], radius: 2.0}
    obstacles:
      - {center: [21.218, 46.039], radius: 1.797}
      - {center: [22.091, 17.721], radius: 1.621}
      - {center: [8.055, 25.289], radius: 1.2}
      - {center: [8.842, 47.003], radius: 2.145}
    oracle: {waypoints: [[5.047, 20.317], [9.875, 21.875], [27.875, 39.875], [27.988, 43.252]], planned_length: 33.9079, driven_length: 33.4574, optimal_time: 11.1525, step_limit: 67, oracle_steps: 35, min_clearance: 2.3989, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.8815, dispersion: 1.0657, characteristic_dimension: 9.5014, tortuosity: 1.0453, score: 0.2841}
  - name: forest-medium-030
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [10.116, 36.197], heading: -0.989}
    target: {center: [34.062, 11.427], radius: 2.0}
    obstacles:
      - {center: [24.446, 9.999], radius: 1.068}
      - {center: [27.513, 44.012], radius: 1.288}
      - {center: [19.129, 21.897], radius: 1.158}
      - {center: [44.204, 24.479], radius: 1.381}
      - {center: [37.113, 36.493], radius: 1.844}
    oracle: {waypoints: [[10.116, 36.197], [34.125, 12.125], [34.062, 11.427]], planned_length: 34.6993, driven_length: 33.3996, optimal_time: 11.1332, step_limit: 67, oracle_steps: 34, min_clearance: 2.4059, buffer: 1.0}
    metrics: {closest_obstacle: 2.5589, average_visibility: 6.9171, dispersion: 0.7429, characteristic_dimension: 9.5589, tortuosity: 1.0072, score: 0.2646}
  - name: forest-medium-031
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [10.651, 8.018], heading: 0.092}
    target: {center: [42.282, 16.581], radius: 2.0}
    obstacles:
      - {center: [31.815, 6.696], radius: 1.703}
      - {center: [36.21, 20.303], radius: 2.348}
      - {center: [18.709, 5.829], radius: 1.41}
      - {center: [29.604, 28.189], radius: 2.376}
      - {center: [13.9, 29.321], radius: 1.331}
      - {center: [15.149, 20.815], radius: 1.506}
      - {center: [43.052, 2.152], radius: 1.429}
      - {center: [27.04, 14.097], radius: 1.943}
      - {center: [18.585, 13.689], radius: 1.305}
    oracle: {waypoints: [[10.651, 8.018], [18.875, 9.875], [27.875, 9.625], [29.375, 10.125], [39.125, 16.375], [42.282, 16.581]], planned_length: 33.7606, driven_length: 33.1975, optimal_time: 11.0658, step_limit: 67, oracle_steps: 34, min_clearance: 1.9366, buffer: 1.0}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.3805, dispersion: 4.1314, characteristic_dimension: 5.1478, tortuosity: 1.0302, score: 0.4514}
  - name: forest-medium-032
    dim: 2
    family: forest
    tier: medium
    step_limit: 70
    start: {position: [25.899, 42.895], heading: -1.549}
    target: {center: [29.952, 11.88], radius: 2.0}
    obstacles:
      - {center: [14.933, 28.029], radius: 1.43}
      - {center: [44.395, 16.785], radius: 1.16}
      - {center: [40.301, 31.349], radius: 1.972}
      - {center: [30.568, 31.418], radius: 1.792}
      - {center: [36.196, 37.262], radius: 2.192}
      - {center: [25.416, 25.314], radius: 1.002}
      - {center: [20.279, 15.293], radius: 2.33}
      - {center: [40.993, 21.909], radius: 1.4}
      - {center: [13.458, 12.025], radius: 1.689}
      - {center: [48.442, 24.591], radius: 2.293}
      - {center: [15.016, 21.655], radius: 1.585}
      - {center: [15.514, 34.976], radius: 2.376}
      - {center: [30.512, 19.153], radius: 1.157}
      - {center: [24.151, 33.208], radius: 1.058}
      - {center: [45.245, 38.335], radius: 1.74}
      - {center: [30.756, 24.95], radius: 1.347}
      - {center: [9.195, 17.633], radius: 1.983}
      - {center: [8.594, 31.193], radius: 1.067}
    oracle: {waypoints: [[25.899, 42.895], [20.625, 34.375], [20.375, 32.875], [22.125, 23.625], [29.952, 11.88]], planned_length: 35.0691, driven_length: 34.5792, optimal_time: 11.5264, step_limit: 70, oracle_steps: 36, min_clearance: 2.195, buffer: 1.0}
    metrics: {closest_obstacle: 2.5456, average_visibility: 6.5305, dispersion: 4.9296, characteristic_dimension: 5.6617, tortuosity: 1.1212, score: 0.4719}
  - name: forest-medium-033
    dim: 2
    family: forest
    tier: medium
    step_limit: 66
    start: {position: [9.856, 10.889], heading: 1.655}
    target: {center: [10.881, 42.654], radius: 2.0}
    obstacles:
      - {center: [17.326, 25.404], radius: 1.628}
      - {center: [2.558, 30.209], radius: 2.081}
      - {center: [11.993, 31.414], radius: 1.138}
      - {center: [29.017, 14.39], radius: 1.096}
      - {center: [10.193, 18.907], radius: 2.287}
      - {center: [0.084, 39.54], radius: 2.003}
      - {center: [22.626, 32.63], radius: 1.13}
      - {center: [30.055, 24.369], radius: 1.702}
      - {center: [17.834, 39.348], radius: 2.242}
      - {center: [20.659, 14.94], radius: 1.781}
    oracle: {waypoints: [[9.856, 10.889], [5.625, 16.875], [5.375, 18.625], [5.375, 20.125], [10.881, 42.654]], planned_length: 33.7901, driven_length: 32.8697, optimal_time: 10.9566, step_limit: 66, oracle_steps: 34, min_clearance: 2.7925, buffer: 1.0}
    metrics: {closest_obstacle: 2.5225, average_visibility: 6.5085, dispersion: 3.8248, characteristic_dimension: 6.4556, tortuosity: 1.0632, score: 0.4215}
  - name: forest-medium-034
    dim: 2
    family: forest
    tier: medium
    step_limit: 69
    start: {position: [7.965, 17.127], heading: -0.153}
    target: {center: [41.211, 25.019], radius: 2.0}
    obstacles:
      - {center: [9.177, 34.0], radius: 1.623}
      - {center: [26.297, 33.79], radius: 1.618}
      - {center: [15.882, 28.5], radius: 1.635}
      - {center: [27.412, 8.952], radius: 1.296}
      - {center: [34.449, 4.492], radius: 2.319}
      - {center: [16.75, 0.703], radius: 2.483}
      - {center: [19.286, 21.132], radius: 1.099}
      - {center: [13.829, 11.439], radius: 2.204}
      - {center: [17.049, 37.563], radius: 2.486}
      - {center: [36.962, 32.932], radius: 1.552}
      - {center: [31.519, 23.085], radius: 2.037}
      - {center: [41.384, 15.158], radius: 2.189}
    oracle: {waypoints: [[7.965, 17.127], [19.875, 17.375], [33.125, 18.625], [34.875, 19.875], [41.211, 25.019]], planned_length: 35.5332, driven_length: 34.1948, optimal_time: 11.3983, step_limit: 69, oracle_steps: 35, min_clearance: 2.4201, buffer: 1.0}
    metrics: {closest_obstacle: 2.5264, average_visibility: 6.6449, dispersion: 2.8889, characteristic_dimension: 8.0248, tortuosity: 1.0399, score: 0.3614}
  - name: forest-medium-035
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [10.389, 21.497], heading: -0.196}
    target: {center: [43.203, 28.905], radius: 2.0}
    obstacles:
      - {center: [32.22, 10.696], radius: 1.796}
      - {center: [29.833, 32.649], radius: 1.953}
      - {center: [28.329, 46.044], radius: 2.298}
      - {center: [20.02, 19.123], radius: 2.467}
      - {center: [17.944, 33.541], radius: 1.698}
    oracle: {waypoints: [[10.389, 21.497], [35.625, 28.875], [43.203, 28.905]], planned_length: 33.8705, driven_length: 32.1163, optimal_time: 10.7054, step_limit: 65, oracle_steps: 33, min_clearance: 2.8176, buffer: 1.0}
    metrics: {closest_obstacle: 2.5154, average_visibility: 6.7449, dispersion: 1.7372, characteristic_dimension: 9.5305, tortuosity: 1.0069, score: 0.2964}
  - name: forest-medium-036
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [28.834, 6.143], heading: 2.2}
    target: {center: [18.351, 39.182], radius: 2.0}
    obstacles:
      - {center: [37.51, 29.229], radius: 1.731}
      - {center: [23.529, 13.416], radius: 2.228}
      - {center: [1.376, 26.942], radius: 2.496}
      - {center: [26.213, 36.789], radius: 2.191}
      - {center: [11.941, 5.8], radius: 2.298}
    oracle: {waypoints: [[28.834, 6.143], [28.375, 14.375], [18.351, 39.182]], planned_length: 35.0005, driven_length: 33.8891, optimal_time: 11.2964, step_limit: 68, oracle_steps: 35, min_clearance: 3.0175, buffer: 1.0}
    metrics: {closest_obstacle: 2.6244, average_visibility: 6.7814, dispersion: 1.662, characteristic_dimension: 9.6245, tortuosity: 1.0098, score: 0.2884}
  - name: forest-medium-037
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [36.347, 9.016], heading: 1.707}
    target: {center: [35.148, 43.505], radius: 2.0}
    obstacles:
      - {center: [39.024, 37.751], radius: 2.167}
      - {center: [20.423, 40.416], radius: 1.888}
      - {center: [18.251, 29.091], radius: 1.676}
      - {center: [39.33, 25.794], radius: 2.098}
      - {center: [42.489, 13.456], radius: 1.897}
      - {center: [47.22, 30.778], radius: 1.464}
      - {center: [28.556, 29.255], radius: 1.115}
      - {center: [25.256, 15.801], radius: 1.067}
      - {center: [19.84, 20.967], radius: 1.784}
      - {center: [30.471, 20.192], radius: 1.196}
    oracle: {waypoints: [[36.347, 9.016], [34.625, 26.625], [34.125, 38.125], [35.148, 43.505]], planned_length: 34.6803, driven_length: 33.464, optimal_time: 11.1547, step_limit: 67, oracle_steps: 34, min_clearance: 2.5394, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.6062, dispersion: 3.3714, characteristic_dimension: 7.5697, tortuosity: 1.0049, score: 0.3769}
  - name: forest-medium-038
    dim: 2
    family: forest
    tier: medium
    step_limit: 61
    start: {position: [21.036, 36.293], heading: -0.923}
    target: {center: [36.337, 8.046], radius: 2.0}
    obstacles:
      - {center: [17.86, 6.595], radius: 2.496}
      - {center: [40.118, 27.05], radius: 1.236}
      - {center: [25.654, 21.079], radius: 1.082}
      - {center: [37.966, 39.185], radius: 2.415}
      - {center: [12.932, 23.981], radius: 2.414}
    oracle: {waypoints: [[21.036, 36.293], [36.375, 9.625], [36.337, 8.046]], planned_length: 32.3442, driven_length: 30.443, optimal_time: 10.1477, step_limit: 61, oracle_steps: 31, min_clearance: 2.591, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.9081, dispersion: 0.8244, characteristic_dimension: 9.5269, tortuosity: 1.0068, score: 0.2695}
  - name: forest-medium-039
    dim: 2
    family: forest
    tier: medium
    step_limit: 75
    start: {position: [33.13, 10.221], heading: 2.534}
    target: {center: [14.425, 39.273], radius: 2.0}
    obstacles:
      - {center: [16.913, 32.161], radius: 1.802}
      - {center: [36.515, 22.741], radius: 1.026}
      - {center: [29.163, 14.386], radius: 1.516}
      - {center: [35.12, 34.227], radius: 2.262}
      - {center: [44.199, 28.371], radius: 2.035}
      - {center: [26.764, 42.434], radius: 1.713}
      - {center: [28.395, 25.408], radius: 2.333}
      - {center: [13.637, 14.52], radius: 1.304}
      - {center: [13.138, 23.746], radius: 1.377}
      - {center: [6.5, 29.715], radius: 1.553}
      - {center: [5.801, 18.349], radius: 1.688}
      - {center: [20.946, 19.238], radius: 1.826}
      - {center: [17.787, 6.051], radius: 2.313}
    oracle: {waypoints: [[33.13, 10.221], [33.375, 14.875], [32.625, 16.625], [28.875, 20.375], [26.375, 20.875], [24.375, 22.375], [21.375, 30.125], [21.125, 33.625], [20.125, 35.125], [14.625, 39.375], [14.425, 39.273]], planned_length: 37.7145, driven_length: 37.4284, optimal_time: 12.4761, step_limit: 75, oracle_steps: 41, min_clearance: 2.0789, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.4072, dispersion: 3.5921, characteristic_dimension: 5.5707, tortuosity: 1.0915, score: 0.4402}
  - name: forest-medium-040
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [11.291, 8.816], heading: 0.568}
    target: {center: [34.775, 32.759], radius: 2.0}
    obstacles:
      - {center: [39.118, 12.975], radius: 1.035}
      - {center: [18.263, 10.807], radius: 1.794}
      - {center: [24.55, 35.094], radius: 1.323}
      - {center: [29.195, 24.25], radius: 1.018}
      - {center: [12.219, 28.418], radius: 1.261}
    oracle: {waypoints: [[11.291, 8.816], [15.375, 14.125], [28.375, 28.625], [34.775, 32.759]], planned_length: 33.7915, driven_length: 32.2894, optimal_time: 10.7631, step_limit: 65, oracle_steps: 33, min_clearance: 2.4962, buffer: 1.0}
    metrics: {closest_obstacle: 2.5147, average_visibility: 6.7837, dispersion: 1.8686, characteristic_dimension: 9.4594, tortuosity: 1.0076, score: 0.3001}
  - name: forest-medium-041
    dim: 2
    family: forest
    tier: medium
    step_limit: 68
    start: {position: [11.639, 23.526], heading: 0.17}
    target: {center: [43.894, 27.131], radius: 2.0}
    obstacles:
      - {center: [27.244, 36.502], radius: 1.956}
      - {center: [29.447, 11.221], radius: 1.976}
      - {center: [18.32, 21.001], radius: 2.415}
      - {center: [43.752, 9.061], radius: 2.193}
      - {center: [35.553, 27.351], radius: 2.264}
    oracle: {waypoints: [[11.639, 23.526], [17.625, 26.125], [32.875, 23.375], [34.125, 22.625], [36.125, 22.375], [38.375, 23.375], [43.894, 27.131]], planned_length: 34.6332, driven_length: 33.6045, optimal_time: 11.2015, step_limit: 68, oracle_steps: 35, min_clearance: 2.1389, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.5664, dispersion: 2.0857, characteristic_dimension: 9.5163, tortuosity: 1.0671, score: 0.3221}
  - name: forest-medium-042
    dim: 2
    family: forest
    tier: medium
    step_limit: 59
    start: {position: [15.514, 12.765], heading: 1.16}
    target: {center: [17.409, 43.597], radius: 2.0}
    obstacles:
      - {center: [10.321, 19.759], radius: 2.193}
      - {center: [24.83, 18.018], radius: 1.935}
      - {center: [31.017, 39.808], radius: 2.043}
    oracle: {waypoints: [[15.514, 12.765], [17.409, 43.597]], planned_length: 30.8902, driven_length: 29.3189, optimal_time: 9.773, step_limit: 59, oracle_steps: 30, min_clearance: 3.2195, buffer: 1.0}
    metrics: {closest_obstacle: 3.4196, average_visibility: 6.8945, dispersion: 0.944, characteristic_dimension: 10.4281, tortuosity: 1.0, score: 0.2218}
  - name: forest-medium-043
    dim: 2
    family: forest
    tier: medium
    step_limit: 124
    start: {position: [42.922, 20.527], heading: 2.445}
    target: {center: [15.413, 35.334], radius: 2.0}
    obstacles:
      - {center: [12.924, 21.369], radius: 1.091}
      - {center: [28.261, 15.599], radius: 1.643}
      - {center: [21.036, 40.492], radius: 1.677}
      - {center: [24.989, 30.679], radius: 2.166}
      - {center: [30.165, 45.93], radius: 1.58}
      - {center: [30.364, 5.96], radius: 2.148}
      - {center: [13.968, 15.31], radius: 1.519}
      - {center: [22.82, 22.185], radius: 1.826}
      - {center: [39.108, 34.596], radius: 1.392}
      - {center: [36.251, 21.926], radius: 1.972}
      - {center: [19.76, 16.405], radius: 1.163}
      - {center: [33.1, 31.493], radius: 1.262}
      - {center: [32.431, 39.073], radius: 1.945}
      - {center: [41.727, 26.763], radius: 1.97}
      - {center: [44.787, 40.853], radius: 1.994}
      - {center: [37.516, 42.812], radius: 1.19}
      - {center: [14.137, 27.843], radius: 2.436}
    oracle: {waypoints: [[42.922, 20.527], [29.875, 11.625], [27.875, 11.375], [13.375, 11.125], [11.625, 11.875], [10.375, 13.125], [9.875, 14.875], [9.125, 23.625], [9.125, 29.125], [10.125, 30.875], [15.125, 35.375], [15.413, 35.334]], planned_length: 61.1194, driven_length: 61.5065, optimal_time: 20.5022, step_limit: 124, oracle_steps: 65, min_clearance: 2.1745, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.4905, dispersion: 3.5041, characteristic_dimension: 6.3499, tortuosity: 1.9564, score: 0.5026}
  - name: forest-medium-044
    dim: 2
    family: forest
    tier: medium
    step_limit: 81
    start: {position: [34.258, 43.71], heading: -2.832}
    target: {center: [8.602, 18.594], radius: 2.0}
    obstacles:
      - {center: [5.743, 25.742], radius: 2.109}
      - {center: [3.774, 37.909], radius: 1.479}
      - {center: [39.581, 30.623], radius: 2.246}
      - {center: [33.685, 24.508], radius: 1.637}
      - {center: [18.384, 30.398], radius: 1.723}
      - {center: [22.37, 20.546], radius: 1.22}
      - {center: [26.118, 13.258], radius: 1.156}
      - {center: [27.259, 33.016], radius: 2.269}
      - {center: [27.479, 43.173], radius: 1.93}
      - {center: [17.144, 13.013], radius: 2.171}
      - {center: [12.025, 45.525], radius: 2.19}
      - {center: [19.128, 40.069], radius: 1.317}
    oracle: {waypoints: [[34.258, 43.71], [28.625, 37.875], [26.125, 37.875], [23.875, 36.625], [22.375, 34.375], [22.625, 30.375], [22.625, 29.125], [21.625, 27.625], [11.625, 18.625], [8.602, 18.594]], planned_length: 39.4258, driven_length: 40.3847, optimal_time: 13.4616, step_limit: 81, oracle_steps: 43, min_clearance: 1.8989, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.4311, dispersion: 4.0503, characteristic_dimension: 5.337, tortuosity: 1.0981, score: 0.4563}
  - name: forest-medium-045
    dim: 2
    family: forest
    tier: medium
    step_limit: 67
    start: {position: [40.153, 31.932], heading: -2.744}
    target: {center: [5.739, 28.956], radius: 2.0}
    obstacles:
      - {center: [16.702, 32.357], radius: 2.435}
      - {center: [15.148, 18.204], radius: 1.444}
      - {center: [35.538, 38.007], radius: 2.197}
      - {center: [25.389, 48.46], radius: 1.541}
      - {center: [6.57, 42.63], radius: 1.857}
    oracle: {waypoints: [[40.153, 31.932], [17.125, 27.375], [15.375, 27.375], [5.739, 28.956]], planned_length: 34.9894, driven_length: 33.364, optimal_time: 11.1213, step_limit: 67, oracle_steps: 34, min_clearance: 2.4292, buffer: 1.0}
    metrics: {closest_obstacle: 2.5348, average_visibility: 6.7738, dispersion: 1.617, characteristic_dimension: 9.5489, tortuosity: 1.0129, score: 0.2927}
  - name: forest-medium-046
    dim: 2
    family: forest
    tier: medium
    step_limit: 149
    start: {position: [8.758, 32.427], heading: 0.566}
    target: {center: [41.799, 41.028], radius: 2.0}
    obstacles:
      - {center: [34.613, 34.411], radius: 1.532}
      - {center: [40.681, 21.43], radius: 1.216}
      - {center: [29.395, 44.345], radius: 1.766}
      - {center: [19.238, 15.472], radius: 2.001}
      - {center: [14.683, 27.478], radius: 2.034}
      - {center: [22.534, 33.569], radius: 2.348}
      - {center: [33.321, 27.018], radius: 1.682}
      - {center: [9.529, 45.406], radius: 1.282}
      - {center: [26.253, 20.678], radius: 1.709}
      - {center: [15.493, 39.699], radius: 2.085}
      - {center: [22.422, 44.626], radius: 1.964}
      - {center: [24.175, 26.13], radius: 1.031}
      - {center: [34.331, 19.272], radius: 1.97}
      - {center: [37.054, 43.756], radius: 2.309}
      - {center: [40.462, 31.814], radius: 1.225}
    oracle: {waypoints: [[8.758, 32.427], [11.125, 22.375], [15.375, 12.875], [16.625, 11.625], [18.625, 10.875], [20.875, 11.125], [36.375, 15.125], [42.625, 18.125], [43.625, 18.875], [44.625, 21.125], [44.375, 32.375], [41.799, 41.028]], planned_length: 73.8357, driven_length: 74.0639, optimal_time: 24.688, step_limit: 149, oracle_steps: 79, min_clearance: 2.4764, buffer: 1.0}
    metrics: {closest_obstacle: 2.5006, average_visibility: 6.5834, dispersion: 2.9966, characteristic_dimension: 8.1032, tortuosity: 2.1626, score: 0.4652}
  - name: forest-medium-047
    dim: 2
    family: forest
    tier: medium
    step_limit: 117
    start: {position: [34.903, 42.514], heading: -2.081}
    target: {center: [34.985, 7.788], radius: 2.0}
    obstacles:
      - {center: [34.173, 35.694], radius: 1.199}
      - {center: [30.412, 16.909], radius: 2.023}
      - {center: [21.807, 22.487], radius: 1.355}
      - {center: [47.825, 23.747], radius: 2.365}
      - {center: [47.362, 14.122], radius: 2.098}
      - {center: [41.03, 38.512], radius: 1.946}
      - {center: [32.0, 26.205], radius: 1.984}
      - {center: [20.387, 31.277], radius: 1.875}
      - {center: [44.925, 32.546], radius: 1.036}
      - {center: [40.444, 21.955], radius: 2.13}
      - {center: [17.724, 16.497], radius: 2.118}
      - {center: [26.455, 35.547], radius: 2.002}
      - {center: [39.645, 14.469], radius: 1.025}
      - {center: [22.576, 11.131], radius: 1.126}
    oracle: {waypoints: [[34.903, 42.514], [24.125, 39.625], [16.875, 34.125], [15.875, 32.125], [16.125, 29.625], [17.875, 27.375], [21.875, 26.375], [23.625, 26.125], [25.875, 23.875], [25.875, 15.625], [27.125, 13.625], [34.985, 7.788]], planned_length: 57.3292, driven_length: 58.2362, optimal_time: 19.4121, step_limit: 117, oracle_steps: 61, min_clearance: 2.3114, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.4465, dispersion: 3.8788, characteristic_dimension: 5.8988, tortuosity: 1.6509, score: 0.5024}
  - name: forest-medium-048
    dim: 2
    family: forest
    tier: medium
    step_limit: 61
    start: {position: [36.952, 22.582], heading: -2.631}
    target: {center: [5.543, 18.527], radius: 2.0}
    obstacles:
      - {center: [14.842, 32.12], radius: 2.194}
      - {center: [16.433, 15.935], radius: 2.431}
      - {center: [30.758, 32.795], radius: 1.468}
      - {center: [16.1, 5.488], radius: 2.118}
      - {center: [24.351, 25.666], radius: 1.857}
      - {center: [33.681, 15.055], radius: 1.342}
      - {center: [5.885, 32.074], radius: 1.49}
      - {center: [34.121, 5.776], radius: 1.974}
      - {center: [24.922, 40.748], radius: 1.279}
      - {center: [7.598, 23.535], radius: 1.235}
      - {center: [26.741, 10.185], radius: 1.243}
      - {center: [24.783, 0.868], radius: 1.154}
    oracle: {waypoints: [[36.952, 22.582], [20.375, 20.875], [15.125, 20.875], [5.543, 18.527]], planned_length: 31.7801, driven_length: 30.1884, optimal_time: 10.0628, step_limit: 61, oracle_steps: 31, min_clearance: 2.4365, buffer: 1.0}
    metrics: {closest_obstacle: 2.5019, average_visibility: 6.5904, dispersion: 3.1318, characteristic_dimension: 8.0611, tortuosity: 1.0035, score: 0.3622}
  - name: forest-medium-049
    dim: 2
    family: forest
    tier: medium
    step_limit: 65
    start: {position: [12.342, 24.087], heading: -1.038}
    target: {center: [39.921, 5.569], radius: 2.0}
    obstacles:
      - {center: [15.119, 13.909], radius: 1.339}
      - {center: [36.322, 28.08], radius: 1.645}
      - {center: [26.778, 37.649], radius: 2.322}
      - {center: [28.288, 7.814], radius: 2.266}
    oracle: {waypoints: [[12.342, 24.087], [31.625, 11.375], [39.921, 5.569]], planned_length: 33.222, driven_length: 32.191, optimal_time: 10.7303, step_limit: 65, oracle_steps: 33, min_clearance: 2.6872, buffer: 1.0}
    metrics: {closest_obstacle: 2.5439, average_visibility: 6.8247, dispersion: 1.597, characteristic_dimension: 9.591, tortuosity: 1.0001, score: 0.2872}
