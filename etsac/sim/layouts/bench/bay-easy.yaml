layouts:
  - name: bay-easy-000
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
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
    oracle: {waypoints: [[36.055, 37.49], [34.0, 16.5], [28.125, 10.0], [25.375, 9.25], [23.125, 9.875], [21.0, 12.125], [19.91, 19.249]], planned_length: 45.3393, driven_length: 44.5715, optimal_time: 14.8572, step_limit: 90, oracle_steps: 51, min_clearance: 3.1021, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1977, average_visibility: 6.6774, dispersion: 1.5956, characteristic_dimension: 10.2123, tortuosity: 1.8612, trap_depth: 3.7843, score: 0.3808}
  - name: bay-easy-001
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[39.977, 22.246], [30.25, 37.875], [28.75, 39.125], [20.375, 41.625], [18.0, 40.875], [16.125, 38.75], [15.625, 36.625], [16.125, 34.5], [18.289, 29.521]], planned_length: 44.221, driven_length: 43.4431, optimal_time: 14.481, step_limit: 87, oracle_steps: 51, min_clearance: 2.8771, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1998, average_visibility: 6.6759, dispersion: 1.6292, characteristic_dimension: 10.2177, tortuosity: 1.9331, trap_depth: 3.1913, score: 0.3706}
  - name: bay-easy-002
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
    start: {position: [40.114, 30.697], heading: -2.788}
    target: {center: [17.383, 23.555], radius: 2.0}
    obstacles:
      - {center: [20.859, 32.509], radius: 1.5}
      - {center: [19.428, 32.059], radius: 1.5}
      - {center: [17.997, 31.609], radius: 1.5}
      - {center: [16.566, 31.16], radius: 1.5}
      - {center: [15.135, 30.71], radius: 1.5}
      - {center: [25.355, 18.198], radius: 1.5}
      - {center: [23.924, 17.749], radius: 1.5}
      - {center: [22.493, 17.299], radius: 1.5}
      - {center: [21.062, 16.849], radius: 1.5}
      - {center: [19.631, 16.4], radius: 1.5}
      - {center: [20.859, 32.509], radius: 1.5}
      - {center: [21.309, 31.078], radius: 1.5}
      - {center: [21.758, 29.647], radius: 1.5}
      - {center: [22.208, 28.215], radius: 1.5}
      - {center: [22.657, 26.784], radius: 1.5}
      - {center: [23.107, 25.353], radius: 1.5}
      - {center: [23.557, 23.922], radius: 1.5}
      - {center: [24.006, 22.491], radius: 1.5}
      - {center: [24.456, 21.06], radius: 1.5}
      - {center: [24.905, 19.629], radius: 1.5}
      - {center: [25.355, 18.198], radius: 1.5}
    oracle: {waypoints: [[40.114, 30.697], [28.5, 14.25], [24.625, 12.75], [20.125, 11.375], [18.125, 11.625], [15.875, 13.0], [14.875, 14.75], [14.875, 18.0], [17.383, 23.555]], planned_length: 45.0078, driven_length: 43.9931, optimal_time: 14.6644, step_limit: 88, oracle_steps: 51, min_clearance: 3.3092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.256, average_visibility: 6.6903, dispersion: 1.5714, characteristic_dimension: 10.2561, tortuosity: 1.889, trap_depth: 3.2911, score: 0.3671}
  - name: bay-easy-003
    dim: 2
    family: bay
    tier: easy
    step_limit: 91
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
    oracle: {waypoints: [[40.688, 19.646], [24.75, 34.125], [16.125, 35.25], [13.5, 34.0], [12.125, 32.0], [11.875, 29.375], [15.871, 22.799]], planned_length: 45.8971, driven_length: 45.0818, optimal_time: 15.0273, step_limit: 91, oracle_steps: 53, min_clearance: 3.1317, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1732, average_visibility: 6.6854, dispersion: 1.5676, characteristic_dimension: 10.2145, tortuosity: 1.8347, trap_depth: 3.6577, score: 0.3764}
  - name: bay-easy-004
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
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
    oracle: {waypoints: [[23.349, 6.859], [9.5, 19.75], [8.75, 21.5], [7.875, 29.125], [9.0, 31.75], [10.875, 33.125], [13.625, 33.5], [20.279, 29.529]], planned_length: 44.2045, driven_length: 43.8472, optimal_time: 14.6157, step_limit: 88, oracle_steps: 50, min_clearance: 3.1413, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1746, average_visibility: 6.6744, dispersion: 1.6742, characteristic_dimension: 10.2095, tortuosity: 1.9323, trap_depth: 3.6254, score: 0.3827}
  - name: bay-easy-005
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [10.251, 28.006], heading: -0.377}
    target: {center: [34.479, 26.688], radius: 2.0}
    obstacles:
      - {center: [28.081, 19.525], radius: 1.5}
      - {center: [29.579, 19.443], radius: 1.5}
      - {center: [31.077, 19.362], radius: 1.5}
      - {center: [32.574, 19.281], radius: 1.5}
      - {center: [34.072, 19.199], radius: 1.5}
      - {center: [28.896, 34.503], radius: 1.5}
      - {center: [30.393, 34.421], radius: 1.5}
      - {center: [31.891, 34.34], radius: 1.5}
      - {center: [33.389, 34.258], radius: 1.5}
      - {center: [34.887, 34.177], radius: 1.5}
      - {center: [28.081, 19.525], radius: 1.5}
      - {center: [28.162, 21.023], radius: 1.5}
      - {center: [28.244, 22.52], radius: 1.5}
      - {center: [28.325, 24.018], radius: 1.5}
      - {center: [28.407, 25.516], radius: 1.5}
      - {center: [28.488, 27.014], radius: 1.5}
      - {center: [28.57, 28.512], radius: 1.5}
      - {center: [28.651, 30.009], radius: 1.5}
      - {center: [28.733, 31.507], radius: 1.5}
      - {center: [28.814, 33.005], radius: 1.5}
      - {center: [28.896, 34.503], radius: 1.5}
    oracle: {waypoints: [[10.251, 28.006], [25.625, 15.125], [28.125, 14.5], [35.5, 14.375], [37.75, 15.75], [38.875, 17.75], [38.875, 20.625], [34.479, 26.688]], planned_length: 45.3055, driven_length: 44.2495, optimal_time: 14.7498, step_limit: 89, oracle_steps: 50, min_clearance: 3.093, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2265, average_visibility: 6.6865, dispersion: 1.5956, characteristic_dimension: 10.2685, tortuosity: 1.8672, trap_depth: 3.6225, score: 0.3752}
  - name: bay-easy-006
    dim: 2
    family: bay
    tier: easy
    step_limit: 92
    start: {position: [41.281, 27.593], heading: -3.071}
    target: {center: [17.23, 19.323], radius: 2.0}
    obstacles:
      - {center: [20.465, 28.366], radius: 1.5}
      - {center: [19.047, 27.878], radius: 1.5}
      - {center: [17.628, 27.391], radius: 1.5}
      - {center: [16.21, 26.903], radius: 1.5}
      - {center: [14.791, 26.415], radius: 1.5}
      - {center: [25.343, 14.181], radius: 1.5}
      - {center: [23.924, 13.693], radius: 1.5}
      - {center: [22.506, 13.206], radius: 1.5}
      - {center: [21.087, 12.718], radius: 1.5}
      - {center: [19.669, 12.23], radius: 1.5}
      - {center: [20.465, 28.366], radius: 1.5}
      - {center: [20.953, 26.948], radius: 1.5}
      - {center: [21.441, 25.529], radius: 1.5}
      - {center: [21.928, 24.111], radius: 1.5}
      - {center: [22.416, 22.692], radius: 1.5}
      - {center: [22.904, 21.274], radius: 1.5}
      - {center: [23.392, 19.855], radius: 1.5}
      - {center: [23.879, 18.437], radius: 1.5}
      - {center: [24.367, 17.018], radius: 1.5}
      - {center: [24.855, 15.6], radius: 1.5}
      - {center: [25.343, 14.181], radius: 1.5}
    oracle: {waypoints: [[41.281, 27.593], [28.5, 10.25], [22.375, 7.875], [19.625, 7.125], [18.0, 7.5], [16.0, 8.75], [14.875, 10.75], [14.875, 13.75], [17.23, 19.323]], planned_length: 46.3346, driven_length: 45.8706, optimal_time: 15.2902, step_limit: 92, oracle_steps: 53, min_clearance: 3.2585, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.295, average_visibility: 6.6982, dispersion: 1.5294, characteristic_dimension: 10.2971, tortuosity: 1.8218, trap_depth: 3.1441, score: 0.3575}
  - name: bay-easy-007
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [41.583, 21.926], heading: 2.881}
    target: {center: [16.594, 23.889], radius: 2.0}
    obstacles:
      - {center: [23.162, 30.896], radius: 1.5}
      - {center: [21.667, 31.013], radius: 1.5}
      - {center: [20.171, 31.131], radius: 1.5}
      - {center: [18.676, 31.248], radius: 1.5}
      - {center: [17.181, 31.366], radius: 1.5}
      - {center: [21.988, 15.942], radius: 1.5}
      - {center: [20.493, 16.059], radius: 1.5}
      - {center: [18.997, 16.177], radius: 1.5}
      - {center: [17.502, 16.294], radius: 1.5}
      - {center: [16.007, 16.412], radius: 1.5}
      - {center: [23.162, 30.896], radius: 1.5}
      - {center: [23.045, 29.4], radius: 1.5}
      - {center: [22.927, 27.905], radius: 1.5}
      - {center: [22.81, 26.41], radius: 1.5}
      - {center: [22.693, 24.914], radius: 1.5}
      - {center: [22.575, 23.419], radius: 1.5}
      - {center: [22.458, 21.923], radius: 1.5}
      - {center: [22.34, 20.428], radius: 1.5}
      - {center: [22.223, 18.933], radius: 1.5}
      - {center: [22.106, 17.437], radius: 1.5}
      - {center: [21.988, 15.942], radius: 1.5}
    oracle: {waypoints: [[41.583, 21.926], [25.125, 35.5], [22.625, 36.0], [17.125, 36.375], [15.625, 36.125], [13.5, 34.75], [12.375, 32.75], [12.25, 30.375], [16.594, 23.889]], planned_length: 45.9268, driven_length: 44.9401, optimal_time: 14.98, step_limit: 90, oracle_steps: 51, min_clearance: 3.308, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1496, average_visibility: 6.6925, dispersion: 1.5676, characteristic_dimension: 10.2096, tortuosity: 1.8322, trap_depth: 3.7268, score: 0.3785}
  - name: bay-easy-008
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
    start: {position: [12.308, 34.824], heading: -0.562}
    target: {center: [30.581, 22.174], radius: 2.0}
    obstacles:
      - {center: [21.379, 19.422], radius: 1.5}
      - {center: [22.612, 18.569], radius: 1.5}
      - {center: [23.845, 17.715], radius: 1.5}
      - {center: [25.079, 16.861], radius: 1.5}
      - {center: [26.312, 16.007], radius: 1.5}
      - {center: [29.917, 31.755], radius: 1.5}
      - {center: [31.15, 30.902], radius: 1.5}
      - {center: [32.383, 30.048], radius: 1.5}
      - {center: [33.617, 29.194], radius: 1.5}
      - {center: [34.85, 28.34], radius: 1.5}
      - {center: [21.379, 19.422], radius: 1.5}
      - {center: [22.233, 20.656], radius: 1.5}
      - {center: [23.086, 21.889], radius: 1.5}
      - {center: [23.94, 23.122], radius: 1.5}
      - {center: [24.794, 24.356], radius: 1.5}
      - {center: [25.648, 25.589], radius: 1.5}
      - {center: [26.502, 26.822], radius: 1.5}
      - {center: [27.355, 28.055], radius: 1.5}
      - {center: [28.209, 29.289], radius: 1.5}
      - {center: [29.063, 30.522], radius: 1.5}
      - {center: [29.917, 31.755], radius: 1.5}
    oracle: {waypoints: [[12.308, 34.824], [31.125, 36.625], [35.5, 34.0], [38.75, 31.5], [39.75, 29.375], [39.625, 26.75], [38.5, 24.875], [33.375, 22.125], [30.581, 22.174]], planned_length: 43.8791, driven_length: 43.2382, optimal_time: 14.4127, step_limit: 87, oracle_steps: 50, min_clearance: 3.1651, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2329, average_visibility: 6.6811, dispersion: 1.6949, characteristic_dimension: 10.2505, tortuosity: 1.9744, trap_depth: 3.5077, score: 0.3796}
  - name: bay-easy-009
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[39.964, 28.256], [21.375, 34.25], [14.625, 31.875], [12.25, 30.5], [11.0, 28.25], [10.875, 26.5], [12.0, 23.75], [18.545, 20.008]], planned_length: 44.2702, driven_length: 43.4475, optimal_time: 14.4825, step_limit: 87, oracle_steps: 50, min_clearance: 3.2762, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2393, average_visibility: 6.6702, dispersion: 1.6313, characteristic_dimension: 10.2662, tortuosity: 1.9288, trap_depth: 3.2064, score: 0.369}
  - name: bay-easy-010
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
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
    oracle: {waypoints: [[23.104, 42.346], [11.125, 27.875], [10.5, 25.75], [10.625, 18.0], [11.75, 16.0], [13.75, 14.625], [15.25, 14.375], [18.125, 15.125], [22.945, 19.32]], planned_length: 44.3553, driven_length: 43.9642, optimal_time: 14.6547, step_limit: 88, oracle_steps: 50, min_clearance: 3.04, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2864, average_visibility: 6.6822, dispersion: 1.6313, characteristic_dimension: 10.3174, tortuosity: 1.9263, trap_depth: 3.6785, score: 0.3776}
  - name: bay-easy-011
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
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
    oracle: {waypoints: [[8.933, 31.269], [18.875, 15.5], [20.25, 14.375], [27.25, 12.0], [30.0, 12.125], [32.0, 13.375], [33.125, 15.375], [33.125, 18.5], [30.728, 23.997]], planned_length: 44.3379, driven_length: 43.7971, optimal_time: 14.599, step_limit: 88, oracle_steps: 50, min_clearance: 3.183, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2722, average_visibility: 6.6827, dispersion: 1.6201, characteristic_dimension: 10.2749, tortuosity: 1.9297, trap_depth: 3.1691, score: 0.3665}
  - name: bay-easy-012
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [39.79, 19.389], heading: -3.028}
    target: {center: [18.256, 28.366], radius: 2.0}
    obstacles:
      - {center: [26.68, 32.98], radius: 1.5}
      - {center: [25.295, 33.557], radius: 1.5}
      - {center: [23.91, 34.134], radius: 1.5}
      - {center: [22.526, 34.712], radius: 1.5}
      - {center: [21.141, 35.289], radius: 1.5}
      - {center: [20.908, 19.135], radius: 1.5}
      - {center: [19.523, 19.712], radius: 1.5}
      - {center: [18.139, 20.289], radius: 1.5}
      - {center: [16.754, 20.866], radius: 1.5}
      - {center: [15.37, 21.444], radius: 1.5}
      - {center: [26.68, 32.98], radius: 1.5}
      - {center: [26.102, 31.596], radius: 1.5}
      - {center: [25.525, 30.211], radius: 1.5}
      - {center: [24.948, 28.827], radius: 1.5}
      - {center: [24.371, 27.442], radius: 1.5}
      - {center: [23.794, 26.058], radius: 1.5}
      - {center: [23.217, 24.673], radius: 1.5}
      - {center: [22.639, 23.288], radius: 1.5}
      - {center: [22.062, 21.904], radius: 1.5}
      - {center: [21.485, 20.519], radius: 1.5}
      - {center: [20.908, 19.135], radius: 1.5}
    oracle: {waypoints: [[39.79, 19.389], [30.25, 36.5], [28.25, 37.75], [21.875, 40.25], [19.75, 40.125], [17.5, 38.75], [16.25, 36.375], [16.375, 33.75], [18.256, 28.366]], planned_length: 44.5774, driven_length: 44.0242, optimal_time: 14.6747, step_limit: 89, oracle_steps: 51, min_clearance: 3.1669, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3328, average_visibility: 6.683, dispersion: 1.6111, characteristic_dimension: 10.3384, tortuosity: 1.9107, trap_depth: 3.1376, score: 0.3619}
  - name: bay-easy-013
    dim: 2
    family: bay
    tier: easy
    step_limit: 93
    start: {position: [39.07, 14.635], heading: 2.654}
    target: {center: [18.176, 30.027], radius: 2.0}
    obstacles:
      - {center: [27.455, 32.507], radius: 1.5}
      - {center: [26.247, 33.397], radius: 1.5}
      - {center: [25.039, 34.286], radius: 1.5}
      - {center: [23.832, 35.176], radius: 1.5}
      - {center: [22.624, 36.066], radius: 1.5}
      - {center: [18.558, 20.43], radius: 1.5}
      - {center: [17.351, 21.32], radius: 1.5}
      - {center: [16.143, 22.209], radius: 1.5}
      - {center: [14.935, 23.099], radius: 1.5}
      - {center: [13.727, 23.989], radius: 1.5}
      - {center: [27.455, 32.507], radius: 1.5}
      - {center: [26.565, 31.299], radius: 1.5}
      - {center: [25.676, 30.092], radius: 1.5}
      - {center: [24.786, 28.884], radius: 1.5}
      - {center: [23.896, 27.676], radius: 1.5}
      - {center: [23.007, 26.469], radius: 1.5}
      - {center: [22.117, 25.261], radius: 1.5}
      - {center: [21.227, 24.053], radius: 1.5}
      - {center: [20.338, 22.846], radius: 1.5}
      - {center: [19.448, 21.638], radius: 1.5}
      - {center: [18.558, 20.43], radius: 1.5}
    oracle: {waypoints: [[39.07, 14.635], [16.75, 15.75], [10.125, 20.5], [9.125, 22.0], [8.75, 24.625], [9.625, 26.875], [14.625, 30.125], [18.176, 30.027]], planned_length: 46.8841, driven_length: 46.1062, optimal_time: 15.3687, step_limit: 93, oracle_steps: 53, min_clearance: 3.1791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.156, average_visibility: 6.7079, dispersion: 1.5556, characteristic_dimension: 10.2114, tortuosity: 1.8066, trap_depth: 3.5042, score: 0.3711}
  - name: bay-easy-014
    dim: 2
    family: bay
    tier: easy
    step_limit: 92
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
    oracle: {waypoints: [[24.457, 7.041], [10.75, 22.75], [10.0, 25.375], [9.375, 31.375], [9.625, 32.875], [11.25, 35.25], [12.875, 36.125], [16.0, 36.125], [21.853, 32.124]], planned_length: 46.0697, driven_length: 45.7908, optimal_time: 15.2636, step_limit: 92, oracle_steps: 52, min_clearance: 3.2662, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.275, average_visibility: 6.6995, dispersion: 1.5699, characteristic_dimension: 10.2751, tortuosity: 1.8269, trap_depth: 3.7331, score: 0.3735}
  - name: bay-easy-015
    dim: 2
    family: bay
    tier: easy
    step_limit: 86
    start: {position: [30.794, 39.484], heading: -1.66}
    target: {center: [21.849, 18.892], radius: 2.0}
    obstacles:
      - {center: [17.36, 27.383], radius: 1.5}
      - {center: [16.763, 26.007], radius: 1.5}
      - {center: [16.165, 24.631], radius: 1.5}
      - {center: [15.567, 23.255], radius: 1.5}
      - {center: [14.97, 21.88], radius: 1.5}
      - {center: [31.118, 21.407], radius: 1.5}
      - {center: [30.521, 20.031], radius: 1.5}
      - {center: [29.923, 18.655], radius: 1.5}
      - {center: [29.326, 17.279], radius: 1.5}
      - {center: [28.728, 15.904], radius: 1.5}
      - {center: [17.36, 27.383], radius: 1.5}
      - {center: [18.736, 26.785], radius: 1.5}
      - {center: [20.112, 26.188], radius: 1.5}
      - {center: [21.488, 25.59], radius: 1.5}
      - {center: [22.863, 24.992], radius: 1.5}
      - {center: [24.239, 24.395], radius: 1.5}
      - {center: [25.615, 23.797], radius: 1.5}
      - {center: [26.991, 23.2], radius: 1.5}
      - {center: [28.367, 22.602], radius: 1.5}
      - {center: [29.743, 22.004], radius: 1.5}
      - {center: [31.118, 21.407], radius: 1.5}
    oracle: {waypoints: [[30.794, 39.484], [36.125, 21.875], [35.875, 19.75], [33.0, 13.25], [31.375, 11.625], [29.75, 11.0], [27.25, 11.125], [25.0, 12.5], [21.849, 18.892]], planned_length: 43.951, driven_length: 42.9172, optimal_time: 14.3057, step_limit: 86, oracle_steps: 49, min_clearance: 3.2037, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3469, average_visibility: 6.6799, dispersion: 1.6271, characteristic_dimension: 10.3526, tortuosity: 1.9576, trap_depth: 3.016, score: 0.3608}
  - name: bay-easy-016
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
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
    oracle: {waypoints: [[33.8, 10.991], [34.375, 32.125], [29.5, 39.5], [27.75, 40.5], [25.125, 40.625], [23.25, 39.75], [19.875, 34.375], [19.992, 31.539]], planned_length: 45.8802, driven_length: 44.8886, optimal_time: 14.9629, step_limit: 90, oracle_steps: 52, min_clearance: 3.0937, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1562, average_visibility: 6.6941, dispersion: 1.6, characteristic_dimension: 10.2021, tortuosity: 1.8533, trap_depth: 3.5291, score: 0.3754}
  - name: bay-easy-017
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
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
    oracle: {waypoints: [[37.993, 17.3], [19.375, 14.75], [17.625, 15.375], [11.625, 19.25], [10.75, 20.375], [10.125, 23.625], [10.875, 25.625], [15.625, 29.125], [19.078, 29.241]], planned_length: 44.0185, driven_length: 43.5933, optimal_time: 14.5311, step_limit: 88, oracle_steps: 52, min_clearance: 3.1807, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1875, average_visibility: 6.6867, dispersion: 1.6742, characteristic_dimension: 10.2269, tortuosity: 1.9679, trap_depth: 3.5289, score: 0.381}
  - name: bay-easy-018
    dim: 2
    family: bay
    tier: easy
    step_limit: 91
    start: {position: [7.948, 26.03], heading: -0.411}
    target: {center: [32.375, 20.082], radius: 2.0}
    obstacles:
      - {center: [24.771, 14.215], radius: 1.5}
      - {center: [26.229, 13.86], radius: 1.5}
      - {center: [27.686, 13.505], radius: 1.5}
      - {center: [29.144, 13.15], radius: 1.5}
      - {center: [30.601, 12.795], radius: 1.5}
      - {center: [28.32, 28.789], radius: 1.5}
      - {center: [29.778, 28.434], radius: 1.5}
      - {center: [31.235, 28.079], radius: 1.5}
      - {center: [32.692, 27.724], radius: 1.5}
      - {center: [34.15, 27.369], radius: 1.5}
      - {center: [24.771, 14.215], radius: 1.5}
      - {center: [25.126, 15.672], radius: 1.5}
      - {center: [25.481, 17.13], radius: 1.5}
      - {center: [25.836, 18.587], radius: 1.5}
      - {center: [26.191, 20.044], radius: 1.5}
      - {center: [26.546, 21.502], radius: 1.5}
      - {center: [26.901, 22.959], radius: 1.5}
      - {center: [27.256, 24.417], radius: 1.5}
      - {center: [27.61, 25.874], radius: 1.5}
      - {center: [27.965, 27.331], radius: 1.5}
      - {center: [28.32, 28.789], radius: 1.5}
    oracle: {waypoints: [[7.948, 26.03], [22.25, 9.875], [30.625, 7.75], [33.0, 8.375], [34.75, 10.0], [35.5, 11.75], [35.5, 13.875], [32.375, 20.082]], planned_length: 46.0388, driven_length: 45.2179, optimal_time: 15.0726, step_limit: 91, oracle_steps: 52, min_clearance: 3.1346, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2652, average_visibility: 6.6896, dispersion: 1.5269, characteristic_dimension: 10.2709, tortuosity: 1.8312, trap_depth: 3.5293, score: 0.3686}
  - name: bay-easy-019
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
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
    oracle: {waypoints: [[20.473, 39.213], [15.625, 20.375], [18.125, 14.25], [19.375, 12.0], [21.625, 10.625], [24.625, 10.625], [26.875, 12.125], [29.925, 18.534]], planned_length: 44.0801, driven_length: 44.0045, optimal_time: 14.6682, step_limit: 89, oracle_steps: 51, min_clearance: 3.1835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2038, average_visibility: 6.6666, dispersion: 1.6067, characteristic_dimension: 10.2383, tortuosity: 1.9387, trap_depth: 2.9672, score: 0.3648}
  - name: bay-easy-020
    dim: 2
    family: bay
    tier: easy
    step_limit: 92
    start: {position: [35.173, 11.162], heading: 2.475}
    target: {center: [20.173, 31.584], radius: 2.0}
    obstacles:
      - {center: [29.77, 31.188], radius: 1.5}
      - {center: [28.882, 32.397], radius: 1.5}
      - {center: [27.994, 33.606], radius: 1.5}
      - {center: [27.106, 34.815], radius: 1.5}
      - {center: [26.218, 36.024], radius: 1.5}
      - {center: [17.68, 22.309], radius: 1.5}
      - {center: [16.792, 23.518], radius: 1.5}
      - {center: [15.904, 24.727], radius: 1.5}
      - {center: [15.016, 25.935], radius: 1.5}
      - {center: [14.128, 27.144], radius: 1.5}
      - {center: [29.77, 31.188], radius: 1.5}
      - {center: [28.561, 30.3], radius: 1.5}
      - {center: [27.352, 29.412], radius: 1.5}
      - {center: [26.143, 28.524], radius: 1.5}
      - {center: [24.934, 27.636], radius: 1.5}
      - {center: [23.725, 26.748], radius: 1.5}
      - {center: [22.516, 25.86], radius: 1.5}
      - {center: [21.307, 24.972], radius: 1.5}
      - {center: [20.098, 24.084], radius: 1.5}
      - {center: [18.889, 23.197], radius: 1.5}
      - {center: [17.68, 22.309], radius: 1.5}
    oracle: {waypoints: [[35.173, 11.162], [34.625, 32.5], [29.75, 39.625], [28.25, 40.625], [25.625, 41.0], [23.5, 40.25], [20.125, 35.375], [20.173, 31.584]], planned_length: 46.4067, driven_length: 45.6291, optimal_time: 15.2097, step_limit: 92, oracle_steps: 54, min_clearance: 3.173, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1406, average_visibility: 6.7046, dispersion: 1.5722, characteristic_dimension: 10.1964, tortuosity: 1.8314, trap_depth: 3.5258, score: 0.374}
  - name: bay-easy-021
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[18.13, 41.013], [31.25, 29.0], [32.25, 26.875], [33.0, 19.125], [32.0, 16.75], [30.375, 15.375], [27.25, 14.875], [25.25, 15.625], [20.565, 18.995]], planned_length: 43.7012, driven_length: 43.3167, optimal_time: 14.4389, step_limit: 87, oracle_steps: 50, min_clearance: 3.1215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2614, average_visibility: 6.6787, dispersion: 1.6932, characteristic_dimension: 10.3041, tortuosity: 1.9728, trap_depth: 3.5827, score: 0.3797}
  - name: bay-easy-022
    dim: 2
    family: bay
    tier: easy
    step_limit: 92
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
    oracle: {waypoints: [[17.436, 9.888], [15.125, 31.5], [18.375, 38.0], [19.5, 39.5], [22.125, 40.75], [24.5, 40.5], [26.75, 39.0], [29.481, 32.193]], planned_length: 46.2116, driven_length: 45.6302, optimal_time: 15.2101, step_limit: 92, oracle_steps: 53, min_clearance: 3.2736, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2696, average_visibility: 6.6945, dispersion: 1.5054, characteristic_dimension: 10.2894, tortuosity: 1.823, trap_depth: 2.717, score: 0.3478}
  - name: bay-easy-023
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [41.435, 21.494], heading: 2.931}
    target: {center: [18.129, 24.247], radius: 2.0}
    obstacles:
      - {center: [24.967, 30.992], radius: 1.5}
      - {center: [23.477, 31.168], radius: 1.5}
      - {center: [21.988, 31.344], radius: 1.5}
      - {center: [20.498, 31.52], radius: 1.5}
      - {center: [19.008, 31.696], radius: 1.5}
      - {center: [23.207, 16.095], radius: 1.5}
      - {center: [21.718, 16.271], radius: 1.5}
      - {center: [20.228, 16.447], radius: 1.5}
      - {center: [18.738, 16.623], radius: 1.5}
      - {center: [17.249, 16.799], radius: 1.5}
      - {center: [24.967, 30.992], radius: 1.5}
      - {center: [24.791, 29.502], radius: 1.5}
      - {center: [24.615, 28.012], radius: 1.5}
      - {center: [24.439, 26.523], radius: 1.5}
      - {center: [24.263, 25.033], radius: 1.5}
      - {center: [24.087, 23.544], radius: 1.5}
      - {center: [23.911, 22.054], radius: 1.5}
      - {center: [23.735, 20.564], radius: 1.5}
      - {center: [23.559, 19.075], radius: 1.5}
      - {center: [23.383, 17.585], radius: 1.5}
      - {center: [23.207, 16.095], radius: 1.5}
    oracle: {waypoints: [[41.435, 21.494], [28.0, 35.0], [25.375, 36.0], [18.125, 36.625], [15.75, 35.5], [14.625, 34.125], [14.0, 31.875], [14.375, 29.75], [18.129, 24.247]], planned_length: 44.6952, driven_length: 44.1767, optimal_time: 14.7256, step_limit: 89, oracle_steps: 50, min_clearance: 3.0988, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3252, average_visibility: 6.6873, dispersion: 1.6333, characteristic_dimension: 10.3308, tortuosity: 1.9045, trap_depth: 3.6937, score: 0.3755}
  - name: bay-easy-024
    dim: 2
    family: bay
    tier: easy
    step_limit: 91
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
    oracle: {waypoints: [[41.224, 24.648], [24.25, 37.625], [20.125, 38.125], [14.5, 38.125], [12.625, 37.0], [11.625, 35.625], [11.125, 32.875], [12.0, 30.5], [15.749, 25.871]], planned_length: 46.3162, driven_length: 45.367, optimal_time: 15.1223, step_limit: 91, oracle_steps: 51, min_clearance: 3.1638, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2639, average_visibility: 6.6958, dispersion: 1.5508, characteristic_dimension: 10.266, tortuosity: 1.816, trap_depth: 3.6063, score: 0.3701}
  - name: bay-easy-025
    dim: 2
    family: bay
    tier: easy
    step_limit: 93
    start: {position: [16.703, 9.711], heading: 0.913}
    target: {center: [29.347, 32.426], radius: 2.0}
    obstacles:
      - {center: [32.982, 23.535], radius: 1.5}
      - {center: [33.711, 24.846], radius: 1.5}
      - {center: [34.441, 26.157], radius: 1.5}
      - {center: [35.17, 27.467], radius: 1.5}
      - {center: [35.9, 28.778], radius: 1.5}
      - {center: [19.875, 30.831], radius: 1.5}
      - {center: [20.605, 32.141], radius: 1.5}
      - {center: [21.334, 33.452], radius: 1.5}
      - {center: [22.064, 34.763], radius: 1.5}
      - {center: [22.793, 36.073], radius: 1.5}
      - {center: [32.982, 23.535], radius: 1.5}
      - {center: [31.671, 24.265], radius: 1.5}
      - {center: [30.36, 24.994], radius: 1.5}
      - {center: [29.05, 25.724], radius: 1.5}
      - {center: [27.739, 26.453], radius: 1.5}
      - {center: [26.428, 27.183], radius: 1.5}
      - {center: [25.118, 27.913], radius: 1.5}
      - {center: [23.807, 28.642], radius: 1.5}
      - {center: [22.496, 29.372], radius: 1.5}
      - {center: [21.186, 30.101], radius: 1.5}
      - {center: [19.875, 30.831], radius: 1.5}
    oracle: {waypoints: [[16.703, 9.711], [14.875, 30.625], [15.125, 32.5], [18.875, 39.25], [20.0, 40.25], [22.375, 41.125], [24.25, 40.875], [26.5, 39.5], [29.347, 32.426]], planned_length: 46.7972, driven_length: 46.2444, optimal_time: 15.4148, step_limit: 93, oracle_steps: 53, min_clearance: 3.1508, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2196, average_visibility: 6.7051, dispersion: 1.4603, characteristic_dimension: 10.2227, tortuosity: 1.8001, trap_depth: 2.6681, score: 0.3468}
  - name: bay-easy-026
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[24.993, 40.061], [9.875, 29.75], [8.875, 27.875], [7.125, 21.125], [7.375, 19.0], [8.375, 17.25], [9.875, 16.125], [12.625, 15.625], [19.398, 18.701]], planned_length: 43.6617, driven_length: 43.2239, optimal_time: 14.408, step_limit: 87, oracle_steps: 51, min_clearance: 3.2522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.232, average_visibility: 6.6765, dispersion: 1.6364, characteristic_dimension: 10.2343, tortuosity: 1.9774, trap_depth: 3.2865, score: 0.3737}
  - name: bay-easy-027
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [10.557, 28.122], heading: 0.51}
    target: {center: [33.789, 31.689], radius: 2.0}
    obstacles:
      - {center: [28.996, 23.366], radius: 1.5}
      - {center: [30.479, 23.593], radius: 1.5}
      - {center: [31.962, 23.821], radius: 1.5}
      - {center: [33.444, 24.049], radius: 1.5}
      - {center: [34.927, 24.276], radius: 1.5}
      - {center: [26.72, 38.192], radius: 1.5}
      - {center: [28.203, 38.42], radius: 1.5}
      - {center: [29.685, 38.647], radius: 1.5}
      - {center: [31.168, 38.875], radius: 1.5}
      - {center: [32.65, 39.103], radius: 1.5}
      - {center: [28.996, 23.366], radius: 1.5}
      - {center: [28.769, 24.848], radius: 1.5}
      - {center: [28.541, 26.331], radius: 1.5}
      - {center: [28.313, 27.814], radius: 1.5}
      - {center: [28.086, 29.296], radius: 1.5}
      - {center: [27.858, 30.779], radius: 1.5}
      - {center: [27.63, 32.261], radius: 1.5}
      - {center: [27.403, 33.744], radius: 1.5}
      - {center: [27.175, 35.227], radius: 1.5}
      - {center: [26.948, 36.709], radius: 1.5}
      - {center: [26.72, 38.192], radius: 1.5}
    oracle: {waypoints: [[10.557, 28.122], [23.75, 42.25], [26.375, 43.25], [32.375, 44.125], [34.25, 43.875], [36.0, 42.875], [37.125, 41.375], [37.625, 38.5], [36.875, 36.375], [33.789, 31.689]], planned_length: 44.7673, driven_length: 44.579, optimal_time: 14.8597, step_limit: 90, oracle_steps: 50, min_clearance: 3.3041, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2993, average_visibility: 6.6775, dispersion: 2.0884, characteristic_dimension: 9.4018, tortuosity: 1.9046, trap_depth: 3.5349, score: 0.3963}
  - name: bay-easy-028
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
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
    oracle: {waypoints: [[29.03, 8.905], [15.125, 21.75], [14.5, 23.25], [13.625, 31.125], [14.5, 33.25], [16.0, 34.625], [18.125, 35.375], [19.625, 35.25], [26.007, 31.34]], planned_length: 44.0546, driven_length: 43.9148, optimal_time: 14.6383, step_limit: 88, oracle_steps: 51, min_clearance: 3.0608, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2383, average_visibility: 6.6754, dispersion: 1.6742, characteristic_dimension: 10.2815, tortuosity: 1.9461, trap_depth: 3.6967, score: 0.382}
  - name: bay-easy-029
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [36.755, 13.818], heading: 2.494}
    target: {center: [19.793, 29.852], radius: 2.0}
    obstacles:
      - {center: [29.306, 31.181], radius: 1.5}
      - {center: [28.215, 32.211], radius: 1.5}
      - {center: [27.125, 33.242], radius: 1.5}
      - {center: [26.035, 34.272], radius: 1.5}
      - {center: [24.945, 35.303], radius: 1.5}
      - {center: [19.001, 20.28], radius: 1.5}
      - {center: [17.911, 21.311], radius: 1.5}
      - {center: [16.821, 22.341], radius: 1.5}
      - {center: [15.731, 23.372], radius: 1.5}
      - {center: [14.641, 24.402], radius: 1.5}
      - {center: [29.306, 31.181], radius: 1.5}
      - {center: [28.275, 30.091], radius: 1.5}
      - {center: [27.245, 29.001], radius: 1.5}
      - {center: [26.214, 27.911], radius: 1.5}
      - {center: [25.184, 26.821], radius: 1.5}
      - {center: [24.153, 25.731], radius: 1.5}
      - {center: [23.123, 24.641], radius: 1.5}
      - {center: [22.092, 23.551], radius: 1.5}
      - {center: [21.062, 22.461], radius: 1.5}
      - {center: [20.032, 21.37], radius: 1.5}
      - {center: [19.001, 20.28], radius: 1.5}
    oracle: {waypoints: [[36.755, 13.818], [17.5, 15.5], [15.375, 16.75], [10.375, 21.75], [9.625, 23.875], [9.875, 26.0], [10.875, 27.75], [15.125, 29.875], [19.793, 29.852]], planned_length: 44.6932, driven_length: 44.2644, optimal_time: 14.7548, step_limit: 89, oracle_steps: 50, min_clearance: 3.1316, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1791, average_visibility: 6.6912, dispersion: 1.6222, characteristic_dimension: 10.189, tortuosity: 1.9148, trap_depth: 3.7278, score: 0.3831}
  - name: bay-easy-030
    dim: 2
    family: bay
    tier: easy
    step_limit: 91
    start: {position: [39.931, 34.033], heading: -2.45}
    target: {center: [17.991, 22.2], radius: 2.0}
    obstacles:
      - {center: [19.711, 31.649], radius: 1.5}
      - {center: [18.391, 30.937], radius: 1.5}
      - {center: [17.071, 30.225], radius: 1.5}
      - {center: [15.751, 29.513], radius: 1.5}
      - {center: [14.43, 28.801], radius: 1.5}
      - {center: [26.832, 18.447], radius: 1.5}
      - {center: [25.512, 17.735], radius: 1.5}
      - {center: [24.191, 17.023], radius: 1.5}
      - {center: [22.871, 16.311], radius: 1.5}
      - {center: [21.551, 15.599], radius: 1.5}
      - {center: [19.711, 31.649], radius: 1.5}
      - {center: [20.423, 30.329], radius: 1.5}
      - {center: [21.135, 29.009], radius: 1.5}
      - {center: [21.848, 27.688], radius: 1.5}
      - {center: [22.56, 26.368], radius: 1.5}
      - {center: [23.272, 25.048], radius: 1.5}
      - {center: [23.984, 23.728], radius: 1.5}
      - {center: [24.696, 22.408], radius: 1.5}
      - {center: [25.408, 21.087], radius: 1.5}
      - {center: [26.12, 19.767], radius: 1.5}
      - {center: [26.832, 18.447], radius: 1.5}
    oracle: {waypoints: [[39.931, 34.033], [19.125, 36.625], [16.0, 35.375], [11.0, 32.5], [9.625, 30.25], [9.625, 27.375], [10.625, 25.5], [16.125, 22.125], [17.991, 22.2]], planned_length: 46.0575, driven_length: 45.0734, optimal_time: 15.0245, step_limit: 91, oracle_steps: 52, min_clearance: 3.3043, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3043, average_visibility: 6.7078, dispersion: 1.6022, characteristic_dimension: 10.3071, tortuosity: 1.8477, trap_depth: 2.6787, score: 0.3485}
  - name: bay-easy-031
    dim: 2
    family: bay
    tier: easy
    step_limit: 93
    start: {position: [31.161, 7.532], heading: 1.678}
    target: {center: [30.585, 33.238], radius: 2.0}
    obstacles:
      - {center: [38.217, 27.407], radius: 1.5}
      - {center: [38.184, 28.907], radius: 1.5}
      - {center: [38.15, 30.407], radius: 1.5}
      - {center: [38.116, 31.906], radius: 1.5}
      - {center: [38.083, 33.406], radius: 1.5}
      - {center: [23.221, 27.071], radius: 1.5}
      - {center: [23.187, 28.571], radius: 1.5}
      - {center: [23.154, 30.07], radius: 1.5}
      - {center: [23.12, 31.57], radius: 1.5}
      - {center: [23.086, 33.07], radius: 1.5}
      - {center: [38.217, 27.407], radius: 1.5}
      - {center: [36.718, 27.374], radius: 1.5}
      - {center: [35.218, 27.34], radius: 1.5}
      - {center: [33.718, 27.306], radius: 1.5}
      - {center: [32.219, 27.273], radius: 1.5}
      - {center: [30.719, 27.239], radius: 1.5}
      - {center: [29.219, 27.206], radius: 1.5}
      - {center: [27.72, 27.172], radius: 1.5}
      - {center: [26.22, 27.138], radius: 1.5}
      - {center: [24.721, 27.105], radius: 1.5}
      - {center: [23.221, 27.071], radius: 1.5}
    oracle: {waypoints: [[31.161, 7.532], [18.5, 25.375], [18.25, 27.625], [18.125, 33.75], [19.125, 36.125], [21.0, 37.625], [23.125, 38.125], [25.25, 37.625], [30.585, 33.238]], planned_length: 46.52, driven_length: 46.4787, optimal_time: 15.4929, step_limit: 93, oracle_steps: 52, min_clearance: 3.2308, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3331, average_visibility: 6.7003, dispersion: 1.5426, characteristic_dimension: 10.3369, tortuosity: 1.8092, trap_depth: 3.6228, score: 0.3667}
  - name: bay-easy-032
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [32.147, 43.287], heading: -1.957}
    target: {center: [29.992, 18.848], radius: 2.0}
    obstacles:
      - {center: [23.048, 25.484], radius: 1.5}
      - {center: [22.916, 23.99], radius: 1.5}
      - {center: [22.784, 22.496], radius: 1.5}
      - {center: [22.652, 21.001], radius: 1.5}
      - {center: [22.521, 19.507], radius: 1.5}
      - {center: [37.99, 24.166], radius: 1.5}
      - {center: [37.858, 22.672], radius: 1.5}
      - {center: [37.726, 21.178], radius: 1.5}
      - {center: [37.594, 19.684], radius: 1.5}
      - {center: [37.463, 18.19], radius: 1.5}
      - {center: [23.048, 25.484], radius: 1.5}
      - {center: [24.542, 25.352], radius: 1.5}
      - {center: [26.036, 25.221], radius: 1.5}
      - {center: [27.53, 25.089], radius: 1.5}
      - {center: [29.024, 24.957], radius: 1.5}
      - {center: [30.519, 24.825], radius: 1.5}
      - {center: [32.013, 24.693], radius: 1.5}
      - {center: [33.507, 24.562], radius: 1.5}
      - {center: [35.001, 24.43], radius: 1.5}
      - {center: [36.495, 24.298], radius: 1.5}
      - {center: [37.99, 24.166], radius: 1.5}
    oracle: {waypoints: [[32.147, 43.287], [18.625, 27.875], [18.0, 25.375], [17.625, 18.375], [18.5, 16.5], [20.625, 14.875], [23.625, 14.625], [29.992, 18.848]], planned_length: 45.4848, driven_length: 44.6841, optimal_time: 14.8947, step_limit: 90, oracle_steps: 51, min_clearance: 3.116, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.18, average_visibility: 6.6857, dispersion: 1.5956, characteristic_dimension: 10.2388, tortuosity: 1.854, trap_depth: 3.6606, score: 0.3774}
  - name: bay-easy-033
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
    start: {position: [20.631, 5.86], heading: 1.217}
    target: {center: [19.143, 28.58], radius: 2.0}
    obstacles:
      - {center: [27.019, 23.083], radius: 1.5}
      - {center: [26.921, 24.58], radius: 1.5}
      - {center: [26.823, 26.076], radius: 1.5}
      - {center: [26.725, 27.573], radius: 1.5}
      - {center: [26.627, 29.07], radius: 1.5}
      - {center: [12.051, 22.102], radius: 1.5}
      - {center: [11.953, 23.599], radius: 1.5}
      - {center: [11.855, 25.096], radius: 1.5}
      - {center: [11.757, 26.593], radius: 1.5}
      - {center: [11.659, 28.09], radius: 1.5}
      - {center: [27.019, 23.083], radius: 1.5}
      - {center: [25.522, 22.985], radius: 1.5}
      - {center: [24.025, 22.887], radius: 1.5}
      - {center: [22.529, 22.789], radius: 1.5}
      - {center: [21.032, 22.691], radius: 1.5}
      - {center: [19.535, 22.593], radius: 1.5}
      - {center: [18.038, 22.495], radius: 1.5}
      - {center: [16.541, 22.397], radius: 1.5}
      - {center: [15.045, 22.299], radius: 1.5}
      - {center: [13.548, 22.2], radius: 1.5}
      - {center: [12.051, 22.102], radius: 1.5}
    oracle: {waypoints: [[20.631, 5.86], [7.625, 19.75], [7.0, 22.375], [6.75, 29.125], [7.75, 31.25], [9.5, 32.625], [11.375, 33.125], [13.125, 32.875], [19.143, 28.58]], planned_length: 44.1575, driven_length: 44.1084, optimal_time: 14.7028, step_limit: 89, oracle_steps: 52, min_clearance: 3.226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2469, average_visibility: 6.672, dispersion: 2.0562, characteristic_dimension: 10.159, tortuosity: 1.9394, trap_depth: 3.5518, score: 0.3879}
  - name: bay-easy-034
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [26.36, 7.883], heading: 0.969}
    target: {center: [31.136, 32.357], radius: 2.0}
    obstacles:
      - {center: [37.348, 25.032], radius: 1.5}
      - {center: [37.636, 26.504], radius: 1.5}
      - {center: [37.923, 27.976], radius: 1.5}
      - {center: [38.21, 29.448], radius: 1.5}
      - {center: [38.498, 30.921], radius: 1.5}
      - {center: [22.626, 27.905], radius: 1.5}
      - {center: [22.913, 29.377], radius: 1.5}
      - {center: [23.201, 30.849], radius: 1.5}
      - {center: [23.488, 32.322], radius: 1.5}
      - {center: [23.775, 33.794], radius: 1.5}
      - {center: [37.348, 25.032], radius: 1.5}
      - {center: [35.876, 25.319], radius: 1.5}
      - {center: [34.404, 25.606], radius: 1.5}
      - {center: [32.932, 25.894], radius: 1.5}
      - {center: [31.459, 26.181], radius: 1.5}
      - {center: [29.987, 26.468], radius: 1.5}
      - {center: [28.515, 26.756], radius: 1.5}
      - {center: [27.043, 27.043], radius: 1.5}
      - {center: [25.571, 27.33], radius: 1.5}
      - {center: [24.098, 27.618], radius: 1.5}
      - {center: [22.626, 27.905], radius: 1.5}
    oracle: {waypoints: [[26.36, 7.883], [41.625, 22.375], [42.375, 24.875], [43.5, 31.375], [42.625, 33.75], [41.0, 35.25], [37.75, 35.875], [31.136, 32.357]], planned_length: 45.7987, driven_length: 44.8556, optimal_time: 14.9519, step_limit: 90, oracle_steps: 51, min_clearance: 3.1834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2238, average_visibility: 6.6878, dispersion: 1.7405, characteristic_dimension: 10.0038, tortuosity: 1.8367, trap_depth: 3.5192, score: 0.3784}
  - name: bay-easy-035
    dim: 2
    family: bay
    tier: easy
    step_limit: 94
    start: {position: [22.944, 41.866], heading: -1.7}
    target: {center: [29.694, 16.866], radius: 2.0}
    obstacles:
      - {center: [20.889, 20.704], radius: 1.5}
      - {center: [21.28, 19.256], radius: 1.5}
      - {center: [21.671, 17.807], radius: 1.5}
      - {center: [22.062, 16.359], radius: 1.5}
      - {center: [22.453, 14.911], radius: 1.5}
      - {center: [35.37, 24.614], radius: 1.5}
      - {center: [35.761, 23.166], radius: 1.5}
      - {center: [36.152, 21.717], radius: 1.5}
      - {center: [36.543, 20.269], radius: 1.5}
      - {center: [36.934, 18.821], radius: 1.5}
      - {center: [20.889, 20.704], radius: 1.5}
      - {center: [22.337, 21.095], radius: 1.5}
      - {center: [23.785, 21.486], radius: 1.5}
      - {center: [25.233, 21.877], radius: 1.5}
      - {center: [26.681, 22.268], radius: 1.5}
      - {center: [28.13, 22.659], radius: 1.5}
      - {center: [29.578, 23.05], radius: 1.5}
      - {center: [31.026, 23.441], radius: 1.5}
      - {center: [32.474, 23.832], radius: 1.5}
      - {center: [33.922, 24.223], radius: 1.5}
      - {center: [35.37, 24.614], radius: 1.5}
    oracle: {waypoints: [[22.944, 41.866], [39.625, 27.25], [41.875, 19.625], [41.375, 16.5], [40.25, 15.0], [37.75, 13.875], [34.625, 14.375], [29.694, 16.866]], planned_length: 46.5989, driven_length: 46.5414, optimal_time: 15.5138, step_limit: 94, oracle_steps: 54, min_clearance: 3.2113, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2522, average_visibility: 6.6968, dispersion: 1.5106, characteristic_dimension: 10.2937, tortuosity: 1.7995, trap_depth: 3.4689, score: 0.3651}
  - name: bay-easy-036
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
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
    oracle: {waypoints: [[22.635, 8.078], [35.875, 22.875], [36.5, 24.75], [36.875, 32.75], [36.0, 34.5], [34.375, 35.875], [31.625, 36.5], [29.25, 35.625], [24.548, 32.033]], planned_length: 45.1944, driven_length: 44.2861, optimal_time: 14.762, step_limit: 89, oracle_steps: 51, min_clearance: 3.0025, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2849, average_visibility: 6.6918, dispersion: 1.6154, characteristic_dimension: 10.2878, tortuosity: 1.8806, trap_depth: 3.5552, score: 0.3725}
  - name: bay-easy-037
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[16.257, 11.766], [33.125, 18.625], [34.5, 20.125], [37.875, 27.25], [37.75, 29.5], [37.0, 31.0], [35.0, 32.625], [32.875, 33.125], [26.252, 31.463]], planned_length: 43.6468, driven_length: 43.3905, optimal_time: 14.4635, step_limit: 87, oracle_steps: 49, min_clearance: 3.0915, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.311, average_visibility: 6.6742, dispersion: 1.6818, characteristic_dimension: 10.3147, tortuosity: 1.9761, trap_depth: 2.9438, score: 0.3628}
  - name: bay-easy-038
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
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
    oracle: {waypoints: [[23.513, 41.935], [39.0, 29.0], [40.375, 24.625], [41.25, 19.875], [40.625, 17.75], [38.75, 15.875], [36.5, 15.25], [34.25, 15.625], [28.951, 18.548]], planned_length: 45.1288, driven_length: 44.1127, optimal_time: 14.7042, step_limit: 89, oracle_steps: 50, min_clearance: 3.29, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2868, average_visibility: 6.6894, dispersion: 1.5824, characteristic_dimension: 10.2996, tortuosity: 1.8795, trap_depth: 3.3913, score: 0.3677}
  - name: bay-easy-039
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [40.095, 29.62], heading: -2.759}
    target: {center: [18.241, 19.952], radius: 2.0}
    obstacles:
      - {center: [20.693, 29.238], radius: 1.5}
      - {center: [19.322, 28.631], radius: 1.5}
      - {center: [17.95, 28.024], radius: 1.5}
      - {center: [16.578, 27.418], radius: 1.5}
      - {center: [15.206, 26.811], radius: 1.5}
      - {center: [26.762, 15.52], radius: 1.5}
      - {center: [25.39, 14.914], radius: 1.5}
      - {center: [24.018, 14.307], radius: 1.5}
      - {center: [22.647, 13.7], radius: 1.5}
      - {center: [21.275, 13.093], radius: 1.5}
      - {center: [20.693, 29.238], radius: 1.5}
      - {center: [21.3, 27.866], radius: 1.5}
      - {center: [21.907, 26.495], radius: 1.5}
      - {center: [22.514, 25.123], radius: 1.5}
      - {center: [23.121, 23.751], radius: 1.5}
      - {center: [23.728, 22.379], radius: 1.5}
      - {center: [24.335, 21.008], radius: 1.5}
      - {center: [24.941, 19.636], radius: 1.5}
      - {center: [25.548, 18.264], radius: 1.5}
      - {center: [26.155, 16.892], radius: 1.5}
      - {center: [26.762, 15.52], radius: 1.5}
    oracle: {waypoints: [[40.095, 29.62], [20.375, 34.25], [16.625, 32.875], [11.75, 30.5], [10.375, 28.125], [10.375, 25.5], [11.25, 23.75], [17.625, 19.875], [18.241, 19.952]], planned_length: 45.0801, driven_length: 44.7013, optimal_time: 14.9004, step_limit: 90, oracle_steps: 52, min_clearance: 3.2279, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1709, average_visibility: 6.6824, dispersion: 1.6044, characteristic_dimension: 10.2099, tortuosity: 1.8864, trap_depth: 2.9113, score: 0.3621}
  - name: bay-easy-040
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
    start: {position: [11.615, 16.852], heading: 0.795}
    target: {center: [32.445, 24.349], radius: 2.0}
    obstacles:
      - {center: [29.339, 15.26], radius: 1.5}
      - {center: [30.751, 15.768], radius: 1.5}
      - {center: [32.162, 16.276], radius: 1.5}
      - {center: [33.573, 16.784], radius: 1.5}
      - {center: [34.985, 17.292], radius: 1.5}
      - {center: [24.259, 29.374], radius: 1.5}
      - {center: [25.671, 29.882], radius: 1.5}
      - {center: [27.082, 30.39], radius: 1.5}
      - {center: [28.493, 30.898], radius: 1.5}
      - {center: [29.905, 31.406], radius: 1.5}
      - {center: [29.339, 15.26], radius: 1.5}
      - {center: [28.831, 16.672], radius: 1.5}
      - {center: [28.323, 18.083], radius: 1.5}
      - {center: [27.815, 19.494], radius: 1.5}
      - {center: [27.307, 20.906], radius: 1.5}
      - {center: [26.799, 22.317], radius: 1.5}
      - {center: [26.291, 23.728], radius: 1.5}
      - {center: [25.783, 25.14], radius: 1.5}
      - {center: [25.275, 26.551], radius: 1.5}
      - {center: [24.767, 27.962], radius: 1.5}
      - {center: [24.259, 29.374], radius: 1.5}
    oracle: {waypoints: [[11.615, 16.852], [20.75, 33.0], [23.125, 34.25], [29.875, 36.5], [32.25, 35.875], [34.375, 33.75], [34.875, 30.75], [32.445, 24.349]], planned_length: 43.701, driven_length: 43.3078, optimal_time: 14.4359, step_limit: 87, oracle_steps: 49, min_clearance: 3.165, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.295, average_visibility: 6.6694, dispersion: 1.6364, characteristic_dimension: 10.3213, tortuosity: 1.974, trap_depth: 3.1966, score: 0.3683}
  - name: bay-easy-041
    dim: 2
    family: bay
    tier: easy
    step_limit: 93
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
    oracle: {waypoints: [[15.473, 10.048], [13.875, 31.375], [14.625, 33.5], [17.875, 39.0], [19.5, 40.375], [22.125, 41.0], [24.625, 40.125], [28.375, 34.875], [28.337, 32.172]], planned_length: 46.6595, driven_length: 46.0591, optimal_time: 15.353, step_limit: 93, oracle_steps: 54, min_clearance: 3.2785, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1886, average_visibility: 6.7156, dispersion: 1.5426, characteristic_dimension: 10.2337, tortuosity: 1.8232, trap_depth: 3.1291, score: 0.3612}
  - name: bay-easy-042
    dim: 2
    family: bay
    tier: easy
    step_limit: 88
    start: {position: [9.327, 25.36], heading: 0.048}
    target: {center: [32.351, 22.446], radius: 2.0}
    obstacles:
      - {center: [25.456, 15.759], radius: 1.5}
      - {center: [26.944, 15.57], radius: 1.5}
      - {center: [28.432, 15.382], radius: 1.5}
      - {center: [29.921, 15.194], radius: 1.5}
      - {center: [31.409, 15.005], radius: 1.5}
      - {center: [27.34, 30.64], radius: 1.5}
      - {center: [28.828, 30.452], radius: 1.5}
      - {center: [30.316, 30.263], radius: 1.5}
      - {center: [31.804, 30.075], radius: 1.5}
      - {center: [33.292, 29.887], radius: 1.5}
      - {center: [25.456, 15.759], radius: 1.5}
      - {center: [25.645, 17.247], radius: 1.5}
      - {center: [25.833, 18.735], radius: 1.5}
      - {center: [26.021, 20.223], radius: 1.5}
      - {center: [26.21, 21.711], radius: 1.5}
      - {center: [26.398, 23.199], radius: 1.5}
      - {center: [26.586, 24.688], radius: 1.5}
      - {center: [26.775, 26.176], radius: 1.5}
      - {center: [26.963, 27.664], radius: 1.5}
      - {center: [27.151, 29.152], radius: 1.5}
      - {center: [27.34, 30.64], radius: 1.5}
    oracle: {waypoints: [[9.327, 25.36], [23.0, 11.375], [26.625, 10.5], [32.5, 10.125], [35.0, 11.5], [36.25, 13.75], [36.375, 15.625], [35.25, 18.25], [32.351, 22.446]], planned_length: 44.4367, driven_length: 43.5848, optimal_time: 14.5283, step_limit: 88, oracle_steps: 51, min_clearance: 3.2882, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.301, average_visibility: 6.6801, dispersion: 1.6648, characteristic_dimension: 10.3075, tortuosity: 1.9147, trap_depth: 3.5509, score: 0.3745}
  - name: bay-easy-043
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [40.35, 15.973], heading: 3.009}
    target: {center: [17.841, 26.222], radius: 2.0}
    obstacles:
      - {center: [26.409, 30.561], radius: 1.5}
      - {center: [25.044, 31.183], radius: 1.5}
      - {center: [23.679, 31.804], radius: 1.5}
      - {center: [22.314, 32.426], radius: 1.5}
      - {center: [20.948, 33.048], radius: 1.5}
      - {center: [20.193, 16.91], radius: 1.5}
      - {center: [18.828, 17.531], radius: 1.5}
      - {center: [17.463, 18.153], radius: 1.5}
      - {center: [16.098, 18.775], radius: 1.5}
      - {center: [14.733, 19.396], radius: 1.5}
      - {center: [26.409, 30.561], radius: 1.5}
      - {center: [25.787, 29.196], radius: 1.5}
      - {center: [25.166, 27.831], radius: 1.5}
      - {center: [24.544, 26.466], radius: 1.5}
      - {center: [23.923, 25.101], radius: 1.5}
      - {center: [23.301, 23.736], radius: 1.5}
      - {center: [22.68, 22.37], radius: 1.5}
      - {center: [22.058, 21.005], radius: 1.5}
      - {center: [21.436, 19.64], radius: 1.5}
      - {center: [20.815, 18.275], radius: 1.5}
      - {center: [20.193, 16.91], radius: 1.5}
    oracle: {waypoints: [[40.35, 15.973], [20.375, 11.875], [19.125, 12.0], [11.75, 15.375], [10.0, 17.75], [9.75, 20.125], [11.0, 22.75], [17.375, 26.125], [17.841, 26.222]], planned_length: 45.6927, driven_length: 44.599, optimal_time: 14.8663, step_limit: 90, oracle_steps: 51, min_clearance: 3.118, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.211, average_visibility: 6.6909, dispersion: 1.5652, characteristic_dimension: 10.2277, tortuosity: 1.8475, trap_depth: 2.9466, score: 0.3586}
  - name: bay-easy-044
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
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
    oracle: {waypoints: [[41.638, 21.558], [29.5, 35.0], [26.625, 36.25], [19.125, 36.875], [16.875, 35.75], [15.625, 34.0], [15.25, 31.375], [16.125, 29.125], [19.23, 24.559]], planned_length: 44.0259, driven_length: 44.0027, optimal_time: 14.6676, step_limit: 89, oracle_steps: 50, min_clearance: 3.0092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2756, average_visibility: 6.6802, dispersion: 1.6854, characteristic_dimension: 10.2875, tortuosity: 1.9474, trap_depth: 3.5898, score: 0.3784}
  - name: bay-easy-045
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [33.738, 9.985], heading: 1.709}
    target: {center: [24.034, 31.559], radius: 2.0}
    obstacles:
      - {center: [33.335, 29.163], radius: 1.5}
      - {center: [32.72, 30.531], radius: 1.5}
      - {center: [32.105, 31.899], radius: 1.5}
      - {center: [31.489, 33.267], radius: 1.5}
      - {center: [30.874, 34.635], radius: 1.5}
      - {center: [19.655, 23.01], radius: 1.5}
      - {center: [19.04, 24.378], radius: 1.5}
      - {center: [18.425, 25.746], radius: 1.5}
      - {center: [17.809, 27.114], radius: 1.5}
      - {center: [17.194, 28.482], radius: 1.5}
      - {center: [33.335, 29.163], radius: 1.5}
      - {center: [31.967, 28.548], radius: 1.5}
      - {center: [30.599, 27.933], radius: 1.5}
      - {center: [29.231, 27.317], radius: 1.5}
      - {center: [27.863, 26.702], radius: 1.5}
      - {center: [26.495, 26.087], radius: 1.5}
      - {center: [25.127, 25.472], radius: 1.5}
      - {center: [23.759, 24.856], radius: 1.5}
      - {center: [22.391, 24.241], radius: 1.5}
      - {center: [21.023, 23.626], radius: 1.5}
      - {center: [19.655, 23.01], radius: 1.5}
    oracle: {waypoints: [[33.738, 9.985], [17.0, 18.75], [15.375, 20.375], [12.25, 27.625], [12.375, 29.875], [13.375, 31.75], [14.75, 32.875], [17.375, 33.5], [24.034, 31.559]], planned_length: 44.8765, driven_length: 44.8115, optimal_time: 14.9372, step_limit: 90, oracle_steps: 52, min_clearance: 3.071, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3398, average_visibility: 6.6876, dispersion: 1.6022, characteristic_dimension: 10.3804, tortuosity: 1.897, trap_depth: 3.0823, score: 0.3588}
  - name: bay-easy-046
    dim: 2
    family: bay
    tier: easy
    step_limit: 93
    start: {position: [12.09, 36.725], heading: -1.126}
    target: {center: [31.247, 19.326], radius: 2.0}
    obstacles:
      - {center: [21.763, 17.808], radius: 1.5}
      - {center: [22.874, 16.799], radius: 1.5}
      - {center: [23.984, 15.791], radius: 1.5}
      - {center: [25.095, 14.782], radius: 1.5}
      - {center: [26.205, 13.774], radius: 1.5}
      - {center: [31.848, 28.912], radius: 1.5}
      - {center: [32.959, 27.903], radius: 1.5}
      - {center: [34.069, 26.895], radius: 1.5}
      - {center: [35.179, 25.886], radius: 1.5}
      - {center: [36.29, 24.878], radius: 1.5}
      - {center: [21.763, 17.808], radius: 1.5}
      - {center: [22.772, 18.918], radius: 1.5}
      - {center: [23.78, 20.029], radius: 1.5}
      - {center: [24.789, 21.139], radius: 1.5}
      - {center: [25.797, 22.249], radius: 1.5}
      - {center: [26.806, 23.36], radius: 1.5}
      - {center: [27.814, 24.47], radius: 1.5}
      - {center: [28.823, 25.581], radius: 1.5}
      - {center: [29.831, 26.691], radius: 1.5}
      - {center: [30.84, 27.801], radius: 1.5}
      - {center: [31.848, 28.912], radius: 1.5}
    oracle: {waypoints: [[12.09, 36.725], [33.125, 33.75], [35.25, 32.625], [40.25, 28.0], [41.25, 25.625], [41.125, 23.5], [40.0, 21.5], [35.375, 19.375], [31.247, 19.326]], planned_length: 46.6782, driven_length: 46.0061, optimal_time: 15.3354, step_limit: 93, oracle_steps: 53, min_clearance: 3.2256, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1185, average_visibility: 6.7108, dispersion: 1.5426, characteristic_dimension: 10.124, tortuosity: 1.8037, trap_depth: 3.8206, score: 0.3806}
  - name: bay-easy-047
    dim: 2
    family: bay
    tier: easy
    step_limit: 90
    start: {position: [36.978, 13.06], heading: 2.72}
    target: {center: [19.396, 30.586], radius: 2.0}
    obstacles:
      - {center: [28.94, 31.662], radius: 1.5}
      - {center: [27.878, 32.721], radius: 1.5}
      - {center: [26.816, 33.78], radius: 1.5}
      - {center: [25.753, 34.839], radius: 1.5}
      - {center: [24.691, 35.898], radius: 1.5}
      - {center: [18.35, 21.039], radius: 1.5}
      - {center: [17.288, 22.098], radius: 1.5}
      - {center: [16.226, 23.157], radius: 1.5}
      - {center: [15.163, 24.216], radius: 1.5}
      - {center: [14.101, 25.275], radius: 1.5}
      - {center: [28.94, 31.662], radius: 1.5}
      - {center: [27.881, 30.6], radius: 1.5}
      - {center: [26.822, 29.537], radius: 1.5}
      - {center: [25.763, 28.475], radius: 1.5}
      - {center: [24.704, 27.413], radius: 1.5}
      - {center: [23.645, 26.35], radius: 1.5}
      - {center: [22.586, 25.288], radius: 1.5}
      - {center: [21.527, 24.226], radius: 1.5}
      - {center: [20.468, 23.163], radius: 1.5}
      - {center: [19.409, 22.101], radius: 1.5}
      - {center: [18.35, 21.039], radius: 1.5}
    oracle: {waypoints: [[36.978, 13.06], [16.5, 16.375], [14.25, 18.125], [9.625, 23.0], [9.125, 25.875], [10.25, 28.5], [14.625, 30.625], [19.396, 30.586]], planned_length: 45.7239, driven_length: 44.9538, optimal_time: 14.9846, step_limit: 90, oracle_steps: 51, min_clearance: 3.1177, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0842, average_visibility: 6.692, dispersion: 1.5652, characteristic_dimension: 10.0922, tortuosity: 1.8418, trap_depth: 3.6517, score: 0.3809}
  - name: bay-easy-048
    dim: 2
    family: bay
    tier: easy
    step_limit: 89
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
    oracle: {waypoints: [[12.414, 14.731], [32.5, 15.375], [35.25, 17.25], [39.5, 21.0], [40.25, 22.625], [40.375, 23.625], [39.5, 26.75], [34.875, 29.625], [30.626, 29.661]], planned_length: 44.8302, driven_length: 44.1754, optimal_time: 14.7251, step_limit: 89, oracle_steps: 52, min_clearance: 3.2746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1287, average_visibility: 6.6892, dispersion: 1.6243, characteristic_dimension: 10.1711, tortuosity: 1.9037, trap_depth: 3.819, score: 0.3866}
  - name: bay-easy-049
    dim: 2
    family: bay
    tier: easy
    step_limit: 87
    start: {position: [35.579, 36.977], heading: -2.492}
    target: {center: [20.992, 19.841], radius: 2.0}
    obstacles:
      - {center: [19.17, 29.272], radius: 1.5}
      - {center: [18.198, 28.129], radius: 1.5}
      - {center: [17.226, 26.987], radius: 1.5}
      - {center: [16.253, 25.845], radius: 1.5}
      - {center: [15.281, 24.703], radius: 1.5}
      - {center: [30.592, 19.548], radius: 1.5}
      - {center: [29.62, 18.406], radius: 1.5}
      - {center: [28.648, 17.264], radius: 1.5}
      - {center: [27.675, 16.122], radius: 1.5}
      - {center: [26.703, 14.98], radius: 1.5}
      - {center: [19.17, 29.272], radius: 1.5}
      - {center: [20.313, 28.299], radius: 1.5}
      - {center: [21.455, 27.327], radius: 1.5}
      - {center: [22.597, 26.355], radius: 1.5}
      - {center: [23.739, 25.382], radius: 1.5}
      - {center: [24.881, 24.41], radius: 1.5}
      - {center: [26.024, 23.438], radius: 1.5}
      - {center: [27.166, 22.465], radius: 1.5}
      - {center: [28.308, 21.493], radius: 1.5}
      - {center: [29.45, 20.521], radius: 1.5}
      - {center: [30.592, 19.548], radius: 1.5}
    oracle: {waypoints: [[35.579, 36.977], [35.375, 18.0], [33.875, 15.75], [29.375, 10.75], [27.25, 10.0], [24.75, 10.375], [23.5, 11.125], [20.875, 15.375], [20.992, 19.841]], planned_length: 44.1111, driven_length: 43.4978, optimal_time: 14.4993, step_limit: 87, oracle_steps: 51, min_clearance: 3.1587, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2521, average_visibility: 6.6826, dispersion: 1.6742, characteristic_dimension: 10.2975, tortuosity: 1.9602, trap_depth: 3.6798, score: 0.3814}
