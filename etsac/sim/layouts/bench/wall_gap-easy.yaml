layouts:
  - name: wall_gap-easy-000
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [18.716, 5.859], heading: 1.193}
    target: {center: [42.998, 31.228], radius: 2.0}
    obstacles:
      - {center: [22.124, 25.014], radius: 3.0}
      - {center: [19.957, 27.088], radius: 3.0}
      - {center: [17.79, 29.162], radius: 3.0}
      - {center: [15.622, 31.237], radius: 3.0}
      - {center: [13.455, 33.311], radius: 3.0}
      - {center: [11.288, 35.386], radius: 3.0}
      - {center: [9.121, 37.46], radius: 3.0}
      - {center: [6.954, 39.534], radius: 3.0}
      - {center: [4.786, 41.609], radius: 3.0}
      - {center: [2.619, 43.683], radius: 3.0}
      - {center: [0.452, 45.758], radius: 3.0}
      - {center: [33.683, 13.95], radius: 3.0}
      - {center: [35.85, 11.876], radius: 3.0}
      - {center: [38.017, 9.801], radius: 3.0}
      - {center: [40.184, 7.727], radius: 3.0}
      - {center: [42.351, 5.652], radius: 3.0}
      - {center: [44.519, 3.578], radius: 3.0}
      - {center: [46.686, 1.504], radius: 3.0}
    oracle: {waypoints: [[18.716, 5.859], [32.125, 20.375], [42.998, 31.228]], planned_length: 35.1241, driven_length: 33.2956, optimal_time: 11.0985, step_limit: 67, oracle_steps: 34, min_clearance: 2.6853, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5049, average_visibility: 6.8173, dispersion: 1.0141, characteristic_dimension: 9.5061, tortuosity: 1.0002, trap_depth: 0.0, score: 0.2298}
  - name: wall_gap-easy-001
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [37.336, 39.98], heading: -2.468}
    target: {center: [19.995, 9.257], radius: 2.0}
    obstacles:
      - {center: [34.658, 23.147], radius: 3.0}
      - {center: [37.271, 21.672], radius: 3.0}
      - {center: [39.883, 20.197], radius: 3.0}
      - {center: [42.496, 18.723], radius: 3.0}
      - {center: [45.108, 17.248], radius: 3.0}
      - {center: [47.721, 15.773], radius: 3.0}
      - {center: [20.724, 31.011], radius: 3.0}
      - {center: [18.112, 32.486], radius: 3.0}
      - {center: [15.499, 33.961], radius: 3.0}
      - {center: [12.887, 35.435], radius: 3.0}
      - {center: [10.274, 36.91], radius: 3.0}
      - {center: [7.662, 38.385], radius: 3.0}
      - {center: [5.049, 39.859], radius: 3.0}
      - {center: [2.437, 41.334], radius: 3.0}
    oracle: {waypoints: [[37.336, 39.98], [19.995, 9.257]], planned_length: 35.2791, driven_length: 34.2803, optimal_time: 11.4268, step_limit: 69, oracle_steps: 35, min_clearance: 3.1272, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9424, average_visibility: 6.8539, dispersion: 0.8811, characteristic_dimension: 9.9643, tortuosity: 1.0, trap_depth: 0.0, score: 0.2059}
  - name: wall_gap-easy-002
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [36.451, 9.648], heading: 1.399}
    target: {center: [38.41, 43.096], radius: 2.0}
    obstacles:
      - {center: [27.668, 29.56], radius: 3.0}
      - {center: [24.673, 29.735], radius: 3.0}
      - {center: [21.678, 29.91], radius: 3.0}
      - {center: [18.683, 30.086], radius: 3.0}
      - {center: [15.688, 30.261], radius: 3.0}
      - {center: [12.693, 30.437], radius: 3.0}
      - {center: [9.698, 30.612], radius: 3.0}
      - {center: [6.703, 30.787], radius: 3.0}
      - {center: [3.709, 30.963], radius: 3.0}
      - {center: [0.714, 31.138], radius: 3.0}
      - {center: [43.64, 28.624], radius: 3.0}
      - {center: [46.635, 28.449], radius: 3.0}
      - {center: [49.63, 28.273], radius: 3.0}
    oracle: {waypoints: [[36.451, 9.648], [38.41, 43.096]], planned_length: 33.5053, driven_length: 32.4946, optimal_time: 10.8315, step_limit: 65, oracle_steps: 33, min_clearance: 3.0139, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0672, average_visibility: 6.8564, dispersion: 0.9853, characteristic_dimension: 10.0503, tortuosity: 1.0, trap_depth: 0.0, score: 0.203}
  - name: wall_gap-easy-003
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [8.365, 31.697], heading: -0.186}
    target: {center: [41.021, 37.468], radius: 2.0}
    obstacles:
      - {center: [25.453, 43.355], radius: 3.0}
      - {center: [24.931, 46.31], radius: 3.0}
      - {center: [24.409, 49.264], radius: 3.0}
      - {center: [28.237, 27.6], radius: 3.0}
      - {center: [28.759, 24.645], radius: 3.0}
      - {center: [29.281, 21.691], radius: 3.0}
      - {center: [29.804, 18.737], radius: 3.0}
      - {center: [30.326, 15.783], radius: 3.0}
      - {center: [30.848, 12.828], radius: 3.0}
      - {center: [31.37, 9.874], radius: 3.0}
      - {center: [31.892, 6.92], radius: 3.0}
      - {center: [32.414, 3.966], radius: 3.0}
      - {center: [32.936, 1.012], radius: 3.0}
    oracle: {waypoints: [[8.365, 31.697], [41.021, 37.468]], planned_length: 33.162, driven_length: 32.3071, optimal_time: 10.769, step_limit: 65, oracle_steps: 33, min_clearance: 4.4616, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4933, average_visibility: 6.9184, dispersion: 1.3881, characteristic_dimension: 10.442, tortuosity: 1.0, trap_depth: 0.0, score: 0.1607}
  - name: wall_gap-easy-004
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [43.372, 40.099], heading: 2.538}
    target: {center: [9.41, 43.542], radius: 2.0}
    obstacles:
      - {center: [27.576, 33.695], radius: 3.0}
      - {center: [27.273, 30.71], radius: 3.0}
      - {center: [26.97, 27.726], radius: 3.0}
      - {center: [26.668, 24.741], radius: 3.0}
      - {center: [26.365, 21.756], radius: 3.0}
      - {center: [26.063, 18.771], radius: 3.0}
      - {center: [25.76, 15.787], radius: 3.0}
      - {center: [25.458, 12.802], radius: 3.0}
      - {center: [25.155, 9.817], radius: 3.0}
      - {center: [24.853, 6.833], radius: 3.0}
      - {center: [24.55, 3.848], radius: 3.0}
      - {center: [24.247, 0.863], radius: 3.0}
      - {center: [29.189, 49.613], radius: 3.0}
    oracle: {waypoints: [[43.372, 40.099], [9.41, 43.542]], planned_length: 34.1361, driven_length: 33.0972, optimal_time: 11.0324, step_limit: 67, oracle_steps: 34, min_clearance: 4.8087, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9654, average_visibility: 6.9224, dispersion: 1.7101, characteristic_dimension: 10.1439, tortuosity: 1.0, trap_depth: 0.0, score: 0.1576}
  - name: wall_gap-easy-005
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [5.865, 37.625], heading: -0.03}
    target: {center: [36.199, 24.171], radius: 2.0}
    obstacles:
      - {center: [23.538, 39.71], radius: 3.0}
      - {center: [24.754, 42.453], radius: 3.0}
      - {center: [25.971, 45.195], radius: 3.0}
      - {center: [27.187, 47.938], radius: 3.0}
      - {center: [17.051, 25.085], radius: 3.0}
      - {center: [15.835, 22.342], radius: 3.0}
      - {center: [14.618, 19.6], radius: 3.0}
      - {center: [13.402, 16.857], radius: 3.0}
      - {center: [12.186, 14.115], radius: 3.0}
      - {center: [10.969, 11.373], radius: 3.0}
      - {center: [9.753, 8.63], radius: 3.0}
      - {center: [8.537, 5.888], radius: 3.0}
      - {center: [7.32, 3.146], radius: 3.0}
      - {center: [6.104, 0.403], radius: 3.0}
    oracle: {waypoints: [[5.865, 37.625], [36.199, 24.171]], planned_length: 33.1838, driven_length: 32.2765, optimal_time: 10.7588, step_limit: 65, oracle_steps: 33, min_clearance: 4.1294, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9284, average_visibility: 6.8987, dispersion: 1.4478, characteristic_dimension: 10.0119, tortuosity: 1.0, trap_depth: 0.0, score: 0.1861}
  - name: wall_gap-easy-006
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [21.013, 39.096], heading: -0.34}
    target: {center: [43.045, 14.787], radius: 2.0}
    obstacles:
      - {center: [37.511, 35.161], radius: 3.0}
      - {center: [39.734, 37.175], radius: 3.0}
      - {center: [41.957, 39.19], radius: 3.0}
      - {center: [44.18, 41.205], radius: 3.0}
      - {center: [46.403, 43.219], radius: 3.0}
      - {center: [48.626, 45.234], radius: 3.0}
      - {center: [25.656, 24.416], radius: 3.0}
      - {center: [23.433, 22.402], radius: 3.0}
      - {center: [21.21, 20.387], radius: 3.0}
      - {center: [18.987, 18.372], radius: 3.0}
      - {center: [16.764, 16.358], radius: 3.0}
      - {center: [14.541, 14.343], radius: 3.0}
      - {center: [12.318, 12.329], radius: 3.0}
      - {center: [10.095, 10.314], radius: 3.0}
      - {center: [7.872, 8.299], radius: 3.0}
      - {center: [5.649, 6.285], radius: 3.0}
      - {center: [3.426, 4.27], radius: 3.0}
      - {center: [1.203, 2.256], radius: 3.0}
    oracle: {waypoints: [[21.013, 39.096], [43.045, 14.787]], planned_length: 32.8076, driven_length: 31.1146, optimal_time: 10.3715, step_limit: 63, oracle_steps: 32, min_clearance: 3.6249, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4186, average_visibility: 6.875, dispersion: 1.1429, characteristic_dimension: 10.0352, tortuosity: 1.0, trap_depth: 0.0, score: 0.1954}
  - name: wall_gap-easy-007
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [39.987, 44.657], heading: -1.894}
    target: {center: [44.79, 9.655], radius: 2.0}
    obstacles:
      - {center: [34.488, 25.886], radius: 3.0}
      - {center: [31.516, 25.478], radius: 3.0}
      - {center: [28.543, 25.07], radius: 3.0}
      - {center: [25.571, 24.662], radius: 3.0}
      - {center: [22.599, 24.255], radius: 3.0}
      - {center: [19.627, 23.847], radius: 3.0}
      - {center: [16.655, 23.439], radius: 3.0}
      - {center: [13.683, 23.031], radius: 3.0}
      - {center: [10.71, 22.623], radius: 3.0}
      - {center: [7.738, 22.215], radius: 3.0}
      - {center: [4.766, 21.807], radius: 3.0}
      - {center: [1.794, 21.4], radius: 3.0}
    oracle: {waypoints: [[39.987, 44.657], [44.79, 9.655]], planned_length: 35.33, driven_length: 34.1803, optimal_time: 11.3934, step_limit: 69, oracle_steps: 35, min_clearance: 4.924, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 5.0001, average_visibility: 6.914, dispersion: 1.5105, characteristic_dimension: 12.0493, tortuosity: 1.0, trap_depth: 0.0, score: 0.1237}
  - name: wall_gap-easy-008
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [12.931, 31.437], heading: -1.198}
    target: {center: [33.698, 6.467], radius: 2.0}
    obstacles:
      - {center: [30.232, 25.805], radius: 3.0}
      - {center: [32.539, 27.723], radius: 3.0}
      - {center: [34.845, 29.641], radius: 3.0}
      - {center: [37.152, 31.56], radius: 3.0}
      - {center: [39.459, 33.478], radius: 3.0}
      - {center: [41.765, 35.396], radius: 3.0}
      - {center: [44.072, 37.314], radius: 3.0}
      - {center: [46.378, 39.233], radius: 3.0}
      - {center: [48.685, 41.151], radius: 3.0}
      - {center: [17.93, 15.574], radius: 3.0}
      - {center: [15.624, 13.656], radius: 3.0}
      - {center: [13.317, 11.738], radius: 3.0}
      - {center: [11.011, 9.82], radius: 3.0}
      - {center: [8.704, 7.901], radius: 3.0}
      - {center: [6.398, 5.983], radius: 3.0}
      - {center: [4.091, 4.065], radius: 3.0}
      - {center: [1.784, 2.147], radius: 3.0}
    oracle: {waypoints: [[12.931, 31.437], [33.698, 6.467]], planned_length: 32.4772, driven_length: 31.3499, optimal_time: 10.45, step_limit: 63, oracle_steps: 32, min_clearance: 3.1081, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3006, average_visibility: 6.8672, dispersion: 1.1145, characteristic_dimension: 10.116, tortuosity: 1.0, trap_depth: 0.0, score: 0.1973}
  - name: wall_gap-easy-009
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [25.644, 41.842], heading: -1.31}
    target: {center: [34.253, 8.71], radius: 2.0}
    obstacles:
      - {center: [37.426, 26.317], radius: 3.0}
      - {center: [40.33, 27.072], radius: 3.0}
      - {center: [43.234, 27.826], radius: 3.0}
      - {center: [46.137, 28.581], radius: 3.0}
      - {center: [49.041, 29.335], radius: 3.0}
      - {center: [21.941, 22.294], radius: 3.0}
      - {center: [19.037, 21.539], radius: 3.0}
      - {center: [16.134, 20.785], radius: 3.0}
      - {center: [13.23, 20.03], radius: 3.0}
      - {center: [10.326, 19.276], radius: 3.0}
      - {center: [7.423, 18.521], radius: 3.0}
      - {center: [4.519, 17.767], radius: 3.0}
      - {center: [1.616, 17.012], radius: 3.0}
    oracle: {waypoints: [[25.644, 41.842], [34.253, 8.71]], planned_length: 34.2322, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 4.4919, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.499, average_visibility: 6.9214, dispersion: 1.3333, characteristic_dimension: 10.2694, tortuosity: 1.0, trap_depth: 0.0, score: 0.162}
  - name: wall_gap-easy-010
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [15.973, 32.728], heading: -0.352}
    target: {center: [43.641, 16.469], radius: 2.0}
    obstacles:
      - {center: [32.874, 34.3], radius: 3.0}
      - {center: [34.394, 36.887], radius: 3.0}
      - {center: [35.914, 39.473], radius: 3.0}
      - {center: [37.434, 42.06], radius: 3.0}
      - {center: [38.954, 44.646], radius: 3.0}
      - {center: [40.474, 47.233], radius: 3.0}
      - {center: [41.994, 49.819], radius: 3.0}
      - {center: [24.768, 20.506], radius: 3.0}
      - {center: [23.248, 17.919], radius: 3.0}
      - {center: [21.728, 15.333], radius: 3.0}
      - {center: [20.208, 12.746], radius: 3.0}
      - {center: [18.688, 10.16], radius: 3.0}
      - {center: [17.168, 7.574], radius: 3.0}
      - {center: [15.648, 4.987], radius: 3.0}
      - {center: [14.128, 2.401], radius: 3.0}
    oracle: {waypoints: [[15.973, 32.728], [43.641, 16.469]], planned_length: 32.0916, driven_length: 30.464, optimal_time: 10.1547, step_limit: 61, oracle_steps: 31, min_clearance: 3.1097, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.082, average_visibility: 6.8497, dispersion: 1.0462, characteristic_dimension: 10.1125, tortuosity: 1.0, trap_depth: 0.0, score: 0.203}
  - name: wall_gap-easy-011
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [16.335, 23.063], heading: -0.355}
    target: {center: [43.622, 5.033], radius: 2.0}
    obstacles:
      - {center: [35.556, 20.548], radius: 3.0}
      - {center: [37.21, 23.05], radius: 3.0}
      - {center: [38.864, 25.553], radius: 3.0}
      - {center: [40.517, 28.056], radius: 3.0}
      - {center: [42.171, 30.559], radius: 3.0}
      - {center: [43.825, 33.062], radius: 3.0}
      - {center: [45.479, 35.565], radius: 3.0}
      - {center: [47.133, 38.068], radius: 3.0}
      - {center: [48.787, 40.571], radius: 3.0}
      - {center: [26.735, 7.198], radius: 3.0}
      - {center: [25.082, 4.695], radius: 3.0}
      - {center: [23.428, 2.193], radius: 3.0}
    oracle: {waypoints: [[16.335, 23.063], [43.622, 5.033]], planned_length: 32.7057, driven_length: 31.4316, optimal_time: 10.4772, step_limit: 63, oracle_steps: 32, min_clearance: 4.6293, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.5034, average_visibility: 6.9012, dispersion: 1.6818, characteristic_dimension: 10.5379, tortuosity: 1.0, trap_depth: 0.0, score: 0.1655}
  - name: wall_gap-easy-012
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [44.918, 21.973], heading: -2.801}
    target: {center: [13.18, 9.225], radius: 2.0}
    obstacles:
      - {center: [28.701, 9.436], radius: 3.0}
      - {center: [29.819, 6.652], radius: 3.0}
      - {center: [30.937, 3.869], radius: 3.0}
      - {center: [32.056, 1.085], radius: 3.0}
      - {center: [22.737, 24.283], radius: 3.0}
      - {center: [21.619, 27.067], radius: 3.0}
      - {center: [20.501, 29.851], radius: 3.0}
      - {center: [19.382, 32.635], radius: 3.0}
      - {center: [18.264, 35.418], radius: 3.0}
      - {center: [17.146, 38.202], radius: 3.0}
      - {center: [16.028, 40.986], radius: 3.0}
      - {center: [14.91, 43.77], radius: 3.0}
      - {center: [13.791, 46.554], radius: 3.0}
      - {center: [12.673, 49.338], radius: 3.0}
    oracle: {waypoints: [[44.918, 21.973], [13.18, 9.225]], planned_length: 34.2025, driven_length: 32.496, optimal_time: 10.832, step_limit: 65, oracle_steps: 33, min_clearance: 2.613, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5892, average_visibility: 6.8173, dispersion: 1.0435, characteristic_dimension: 9.5895, tortuosity: 1.0, trap_depth: 0.035, score: 0.2274}
  - name: wall_gap-easy-013
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [10.466, 21.421], heading: 0.506}
    target: {center: [44.834, 21.259], radius: 2.0}
    obstacles:
      - {center: [26.896, 30.958], radius: 3.0}
      - {center: [26.91, 33.958], radius: 3.0}
      - {center: [26.925, 36.958], radius: 3.0}
      - {center: [26.939, 39.958], radius: 3.0}
      - {center: [26.953, 42.958], radius: 3.0}
      - {center: [26.967, 45.957], radius: 3.0}
      - {center: [26.981, 48.957], radius: 3.0}
      - {center: [26.821, 14.958], radius: 3.0}
      - {center: [26.807, 11.958], radius: 3.0}
      - {center: [26.793, 8.958], radius: 3.0}
      - {center: [26.779, 5.958], radius: 3.0}
      - {center: [26.764, 2.958], radius: 3.0}
    oracle: {waypoints: [[10.466, 21.421], [44.834, 21.259]], planned_length: 34.3684, driven_length: 33.0805, optimal_time: 11.0268, step_limit: 67, oracle_steps: 34, min_clearance: 3.5265, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.386, average_visibility: 6.8711, dispersion: 1.1511, characteristic_dimension: 10.0011, tortuosity: 1.0, trap_depth: 0.0, score: 0.1972}
  - name: wall_gap-easy-014
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [28.628, 40.877], heading: -2.118}
    target: {center: [23.742, 5.915], radius: 2.0}
    obstacles:
      - {center: [33.232, 24.438], radius: 3.0}
      - {center: [36.203, 24.023], radius: 3.0}
      - {center: [39.174, 23.608], radius: 3.0}
      - {center: [42.145, 23.193], radius: 3.0}
      - {center: [45.117, 22.777], radius: 3.0}
      - {center: [48.088, 22.362], radius: 3.0}
      - {center: [17.386, 26.653], radius: 3.0}
      - {center: [14.415, 27.068], radius: 3.0}
      - {center: [11.444, 27.483], radius: 3.0}
      - {center: [8.473, 27.898], radius: 3.0}
      - {center: [5.502, 28.314], radius: 3.0}
      - {center: [2.53, 28.729], radius: 3.0}
    oracle: {waypoints: [[28.628, 40.877], [23.742, 5.915]], planned_length: 35.3018, driven_length: 34.2503, optimal_time: 11.4168, step_limit: 69, oracle_steps: 35, min_clearance: 4.0287, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.835, average_visibility: 6.9035, dispersion: 1.2448, characteristic_dimension: 10.2717, tortuosity: 1.0, trap_depth: 0.0, score: 0.1806}
  - name: wall_gap-easy-015
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [5.464, 15.699], heading: 1.057}
    target: {center: [28.132, 38.705], radius: 2.0}
    obstacles:
      - {center: [13.754, 31.586], radius: 3.0}
      - {center: [11.617, 33.691], radius: 3.0}
      - {center: [9.48, 35.797], radius: 3.0}
      - {center: [7.343, 37.903], radius: 3.0}
      - {center: [5.206, 40.008], radius: 3.0}
      - {center: [3.069, 42.114], radius: 3.0}
      - {center: [0.932, 44.219], radius: 3.0}
      - {center: [25.151, 20.356], radius: 3.0}
      - {center: [27.288, 18.251], radius: 3.0}
      - {center: [29.425, 16.145], radius: 3.0}
      - {center: [31.562, 14.04], radius: 3.0}
      - {center: [33.699, 11.934], radius: 3.0}
      - {center: [35.836, 9.828], radius: 3.0}
      - {center: [37.973, 7.723], radius: 3.0}
      - {center: [40.11, 5.617], radius: 3.0}
      - {center: [42.247, 3.512], radius: 3.0}
      - {center: [44.384, 1.406], radius: 3.0}
    oracle: {waypoints: [[5.464, 15.699], [21.125, 31.125], [28.132, 38.705]], planned_length: 32.305, driven_length: 31.384, optimal_time: 10.4613, step_limit: 63, oracle_steps: 32, min_clearance: 2.3476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.799, dispersion: 1.1145, characteristic_dimension: 9.5019, tortuosity: 1.0002, trap_depth: 0.0, score: 0.2325}
  - name: wall_gap-easy-016
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [38.595, 18.597], heading: 2.034}
    target: {center: [13.946, 44.702], radius: 2.0}
    obstacles:
      - {center: [21.315, 27.223], radius: 3.0}
      - {center: [19.133, 25.164], radius: 3.0}
      - {center: [16.952, 23.104], radius: 3.0}
      - {center: [14.771, 21.044], radius: 3.0}
      - {center: [12.59, 18.985], radius: 3.0}
      - {center: [10.408, 16.925], radius: 3.0}
      - {center: [8.227, 14.866], radius: 3.0}
      - {center: [6.046, 12.806], radius: 3.0}
      - {center: [3.865, 10.746], radius: 3.0}
      - {center: [1.683, 8.687], radius: 3.0}
      - {center: [32.948, 38.208], radius: 3.0}
      - {center: [35.13, 40.268], radius: 3.0}
      - {center: [37.311, 42.327], radius: 3.0}
      - {center: [39.492, 44.387], radius: 3.0}
      - {center: [41.673, 46.446], radius: 3.0}
      - {center: [43.855, 48.506], radius: 3.0}
    oracle: {waypoints: [[38.595, 18.597], [13.946, 44.702]], planned_length: 35.9033, driven_length: 34.3759, optimal_time: 11.4586, step_limit: 69, oracle_steps: 35, min_clearance: 3.7128, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.6424, average_visibility: 6.889, dispersion: 1.2966, characteristic_dimension: 10.0145, tortuosity: 1.0, trap_depth: 0.0, score: 0.1918}
  - name: wall_gap-easy-017
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [14.939, 38.106], heading: -1.093}
    target: {center: [34.675, 14.818], radius: 2.0}
    obstacles:
      - {center: [34.008, 30.79], radius: 3.0}
      - {center: [36.297, 32.729], radius: 3.0}
      - {center: [38.586, 34.669], radius: 3.0}
      - {center: [40.875, 36.608], radius: 3.0}
      - {center: [43.163, 38.548], radius: 3.0}
      - {center: [45.452, 40.488], radius: 3.0}
      - {center: [47.741, 42.427], radius: 3.0}
      - {center: [21.802, 20.445], radius: 3.0}
      - {center: [19.513, 18.506], radius: 3.0}
      - {center: [17.225, 16.566], radius: 3.0}
      - {center: [14.936, 14.627], radius: 3.0}
      - {center: [12.647, 12.687], radius: 3.0}
      - {center: [10.359, 10.748], radius: 3.0}
      - {center: [8.07, 8.808], radius: 3.0}
      - {center: [5.781, 6.869], radius: 3.0}
      - {center: [3.493, 4.929], radius: 3.0}
      - {center: [1.204, 2.989], radius: 3.0}
    oracle: {waypoints: [[14.939, 38.106], [34.675, 14.818]], planned_length: 30.5261, driven_length: 29.4333, optimal_time: 9.8111, step_limit: 59, oracle_steps: 30, min_clearance: 3.0639, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1828, average_visibility: 6.8515, dispersion: 1.129, characteristic_dimension: 10.0932, tortuosity: 1.0, trap_depth: 0.0, score: 0.2019}
  - name: wall_gap-easy-018
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [28.446, 5.827], heading: 1.808}
    target: {center: [23.013, 39.49], radius: 2.0}
    obstacles:
      - {center: [17.585, 22.14], radius: 3.0}
      - {center: [14.623, 21.662], radius: 3.0}
      - {center: [11.661, 21.184], radius: 3.0}
      - {center: [8.7, 20.706], radius: 3.0}
      - {center: [5.738, 20.228], radius: 3.0}
      - {center: [2.776, 19.75], radius: 3.0}
      - {center: [33.38, 24.69], radius: 3.0}
      - {center: [36.342, 25.168], radius: 3.0}
      - {center: [39.304, 25.646], radius: 3.0}
      - {center: [42.265, 26.124], radius: 3.0}
      - {center: [45.227, 26.602], radius: 3.0}
      - {center: [48.189, 27.08], radius: 3.0}
    oracle: {waypoints: [[28.446, 5.827], [23.013, 39.49]], planned_length: 34.0986, driven_length: 32.4969, optimal_time: 10.8323, step_limit: 65, oracle_steps: 33, min_clearance: 4.9467, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8769, average_visibility: 6.9213, dispersion: 1.4493, characteristic_dimension: 10.3687, tortuosity: 1.0, trap_depth: 0.0, score: 0.1514}
  - name: wall_gap-easy-019
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [44.899, 24.716], heading: 2.777}
    target: {center: [9.875, 28.305], radius: 2.0}
    obstacles:
      - {center: [23.893, 18.23], radius: 3.0}
      - {center: [23.587, 15.246], radius: 3.0}
      - {center: [23.281, 12.261], radius: 3.0}
      - {center: [22.976, 9.277], radius: 3.0}
      - {center: [22.67, 6.292], radius: 3.0}
      - {center: [22.364, 3.308], radius: 3.0}
      - {center: [22.058, 0.324], radius: 3.0}
      - {center: [25.524, 34.147], radius: 3.0}
      - {center: [25.83, 37.131], radius: 3.0}
      - {center: [26.136, 40.115], radius: 3.0}
      - {center: [26.442, 43.1], radius: 3.0}
      - {center: [26.747, 46.084], radius: 3.0}
      - {center: [27.053, 49.068], radius: 3.0}
    oracle: {waypoints: [[44.899, 24.716], [9.875, 28.305]], planned_length: 35.2074, driven_length: 33.4044, optimal_time: 11.1348, step_limit: 67, oracle_steps: 34, min_clearance: 4.4346, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4068, average_visibility: 6.9144, dispersion: 1.3662, characteristic_dimension: 10.1448, tortuosity: 1.0, trap_depth: 0.0, score: 0.1675}
  - name: wall_gap-easy-020
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [41.671, 44.111], heading: -1.445}
    target: {center: [40.782, 12.032], radius: 2.0}
    obstacles:
      - {center: [46.231, 30.912], radius: 3.0}
      - {center: [49.23, 30.828], radius: 3.0}
      - {center: [30.237, 31.355], radius: 3.0}
      - {center: [27.238, 31.438], radius: 3.0}
      - {center: [24.239, 31.521], radius: 3.0}
      - {center: [21.241, 31.604], radius: 3.0}
      - {center: [18.242, 31.687], radius: 3.0}
      - {center: [15.243, 31.771], radius: 3.0}
      - {center: [12.244, 31.854], radius: 3.0}
      - {center: [9.245, 31.937], radius: 3.0}
      - {center: [6.246, 32.02], radius: 3.0}
      - {center: [3.247, 32.103], radius: 3.0}
      - {center: [0.249, 32.186], radius: 3.0}
    oracle: {waypoints: [[41.671, 44.111], [39.875, 29.5], [40.782, 12.032]], planned_length: 32.2125, driven_length: 30.3232, optimal_time: 10.1077, step_limit: 61, oracle_steps: 31, min_clearance: 3.1306, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1365, average_visibility: 6.8449, dispersion: 1.1692, characteristic_dimension: 10.0131, tortuosity: 1.0038, trap_depth: 0.0, score: 0.2062}
  - name: wall_gap-easy-021
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [34.576, 12.498], heading: 2.311}
    target: {center: [5.703, 27.828], radius: 2.0}
    obstacles:
      - {center: [13.97, 13.511], radius: 3.0}
      - {center: [12.563, 10.861], radius: 3.0}
      - {center: [11.156, 8.211], radius: 3.0}
      - {center: [9.749, 5.562], radius: 3.0}
      - {center: [8.342, 2.912], radius: 3.0}
      - {center: [6.935, 0.262], radius: 3.0}
      - {center: [21.473, 27.642], radius: 3.0}
      - {center: [22.88, 30.292], radius: 3.0}
      - {center: [24.287, 32.942], radius: 3.0}
      - {center: [25.693, 35.591], radius: 3.0}
      - {center: [27.1, 38.241], radius: 3.0}
      - {center: [28.507, 40.891], radius: 3.0}
      - {center: [29.914, 43.54], radius: 3.0}
      - {center: [31.321, 46.19], radius: 3.0}
      - {center: [32.728, 48.84], radius: 3.0}
    oracle: {waypoints: [[34.576, 12.498], [5.703, 27.828]], planned_length: 32.6904, driven_length: 31.3274, optimal_time: 10.4425, step_limit: 63, oracle_steps: 32, min_clearance: 4.18, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2311, average_visibility: 6.9079, dispersion: 1.4697, characteristic_dimension: 10.1238, tortuosity: 1.0, trap_depth: 0.0, score: 0.1754}
  - name: wall_gap-easy-022
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [42.158, 11.806], heading: 2.81}
    target: {center: [13.71, 31.471], radius: 2.0}
    obstacles:
      - {center: [25.354, 16.743], radius: 3.0}
      - {center: [23.648, 14.275], radius: 3.0}
      - {center: [21.942, 11.807], radius: 3.0}
      - {center: [20.236, 9.34], radius: 3.0}
      - {center: [18.53, 6.872], radius: 3.0}
      - {center: [16.824, 4.404], radius: 3.0}
      - {center: [15.118, 1.936], radius: 3.0}
      - {center: [34.452, 29.904], radius: 3.0}
      - {center: [36.158, 32.372], radius: 3.0}
      - {center: [37.864, 34.84], radius: 3.0}
      - {center: [39.57, 37.307], radius: 3.0}
      - {center: [41.276, 39.775], radius: 3.0}
      - {center: [42.982, 42.243], radius: 3.0}
      - {center: [44.688, 44.711], radius: 3.0}
      - {center: [46.394, 47.178], radius: 3.0}
      - {center: [48.1, 49.646], radius: 3.0}
    oracle: {waypoints: [[42.158, 11.806], [13.875, 31.375], [13.71, 31.471]], planned_length: 34.5838, driven_length: 33.3943, optimal_time: 11.1314, step_limit: 67, oracle_steps: 34, min_clearance: 2.3331, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.813, dispersion: 0.9571, characteristic_dimension: 9.5424, tortuosity: 1.0, trap_depth: 0.0, score: 0.2283}
  - name: wall_gap-easy-023
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [43.733, 21.437], heading: 2.889}
    target: {center: [9.196, 23.657], radius: 2.0}
    obstacles:
      - {center: [23.868, 15.429], radius: 3.0}
      - {center: [23.675, 12.436], radius: 3.0}
      - {center: [23.483, 9.442], radius: 3.0}
      - {center: [23.29, 6.448], radius: 3.0}
      - {center: [23.098, 3.454], radius: 3.0}
      - {center: [22.906, 0.46], radius: 3.0}
      - {center: [24.894, 31.397], radius: 3.0}
      - {center: [25.087, 34.39], radius: 3.0}
      - {center: [25.279, 37.384], radius: 3.0}
      - {center: [25.472, 40.378], radius: 3.0}
      - {center: [25.664, 43.372], radius: 3.0}
      - {center: [25.857, 46.366], radius: 3.0}
      - {center: [26.049, 49.359], radius: 3.0}
    oracle: {waypoints: [[43.733, 21.437], [9.196, 23.657]], planned_length: 34.6083, driven_length: 33.459, optimal_time: 11.153, step_limit: 67, oracle_steps: 34, min_clearance: 4.2939, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2699, average_visibility: 6.9166, dispersion: 1.3429, characteristic_dimension: 10.0567, tortuosity: 1.0, trap_depth: 0.0, score: 0.1724}
  - name: wall_gap-easy-024
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [20.9, 12.027], heading: 0.635}
    target: {center: [37.682, 37.334], radius: 2.0}
    obstacles:
      - {center: [22.953, 29.315], radius: 3.0}
      - {center: [20.453, 30.973], radius: 3.0}
      - {center: [17.953, 32.631], radius: 3.0}
      - {center: [15.452, 34.289], radius: 3.0}
      - {center: [12.952, 35.947], radius: 3.0}
      - {center: [10.452, 37.605], radius: 3.0}
      - {center: [7.952, 39.263], radius: 3.0}
      - {center: [5.452, 40.921], radius: 3.0}
      - {center: [2.951, 42.579], radius: 3.0}
      - {center: [0.451, 44.237], radius: 3.0}
      - {center: [36.288, 20.473], radius: 3.0}
      - {center: [38.788, 18.815], radius: 3.0}
      - {center: [41.288, 17.157], radius: 3.0}
      - {center: [43.788, 15.499], radius: 3.0}
      - {center: [46.288, 13.841], radius: 3.0}
      - {center: [48.789, 12.183], radius: 3.0}
    oracle: {waypoints: [[20.9, 12.027], [37.682, 37.334]], planned_length: 30.3658, driven_length: 29.3179, optimal_time: 9.7726, step_limit: 59, oracle_steps: 30, min_clearance: 4.9608, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.8442, average_visibility: 6.9144, dispersion: 1.5447, characteristic_dimension: 10.5493, tortuosity: 1.0, trap_depth: 0.0, score: 0.1518}
  - name: wall_gap-easy-025
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [31.206, 44.782], heading: -1.917}
    target: {center: [15.522, 15.249], radius: 2.0}
    obstacles:
      - {center: [30.662, 24.557], radius: 3.0}
      - {center: [33.311, 23.15], radius: 3.0}
      - {center: [35.961, 21.743], radius: 3.0}
      - {center: [38.61, 20.336], radius: 3.0}
      - {center: [41.26, 18.929], radius: 3.0}
      - {center: [43.909, 17.522], radius: 3.0}
      - {center: [46.559, 16.115], radius: 3.0}
      - {center: [49.208, 14.708], radius: 3.0}
      - {center: [16.531, 32.061], radius: 3.0}
      - {center: [13.881, 33.468], radius: 3.0}
      - {center: [11.231, 34.876], radius: 3.0}
      - {center: [8.582, 36.283], radius: 3.0}
      - {center: [5.932, 37.69], radius: 3.0}
      - {center: [3.283, 39.097], radius: 3.0}
      - {center: [0.633, 40.504], radius: 3.0}
    oracle: {waypoints: [[31.206, 44.782], [15.522, 15.249]], planned_length: 33.4393, driven_length: 31.4833, optimal_time: 10.4944, step_limit: 63, oracle_steps: 32, min_clearance: 4.0879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.9949, average_visibility: 6.898, dispersion: 1.4519, characteristic_dimension: 10.1241, tortuosity: 1.0, trap_depth: 0.0, score: 0.1825}
  - name: wall_gap-easy-026
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [35.9, 38.428], heading: -1.634}
    target: {center: [35.312, 7.702], radius: 2.0}
    obstacles:
      - {center: [44.04, 23.669], radius: 3.0}
      - {center: [47.04, 23.611], radius: 3.0}
      - {center: [28.043, 23.975], radius: 3.0}
      - {center: [25.044, 24.032], radius: 3.0}
      - {center: [22.044, 24.09], radius: 3.0}
      - {center: [19.045, 24.147], radius: 3.0}
      - {center: [16.045, 24.205], radius: 3.0}
      - {center: [13.046, 24.262], radius: 3.0}
      - {center: [10.046, 24.319], radius: 3.0}
      - {center: [7.047, 24.377], radius: 3.0}
      - {center: [4.047, 24.434], radius: 3.0}
      - {center: [1.048, 24.492], radius: 3.0}
    oracle: {waypoints: [[35.9, 38.428], [35.312, 7.702]], planned_length: 30.7316, driven_length: 29.496, optimal_time: 9.832, step_limit: 59, oracle_steps: 30, min_clearance: 4.566, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.5798, average_visibility: 6.9145, dispersion: 1.4677, characteristic_dimension: 10.0094, tortuosity: 1.0, trap_depth: 0.0, score: 0.1664}
  - name: wall_gap-easy-027
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [6.534, 32.532], heading: -0.655}
    target: {center: [33.596, 10.464], radius: 2.0}
    obstacles:
      - {center: [26.097, 26.824], radius: 3.0}
      - {center: [27.993, 29.149], radius: 3.0}
      - {center: [29.889, 31.474], radius: 3.0}
      - {center: [31.785, 33.799], radius: 3.0}
      - {center: [33.681, 36.124], radius: 3.0}
      - {center: [35.577, 38.449], radius: 3.0}
      - {center: [37.473, 40.774], radius: 3.0}
      - {center: [39.369, 43.099], radius: 3.0}
      - {center: [41.265, 45.424], radius: 3.0}
      - {center: [43.161, 47.749], radius: 3.0}
      - {center: [15.986, 14.424], radius: 3.0}
      - {center: [14.09, 12.1], radius: 3.0}
      - {center: [12.194, 9.775], radius: 3.0}
      - {center: [10.298, 7.45], radius: 3.0}
      - {center: [8.402, 5.125], radius: 3.0}
      - {center: [6.506, 2.8], radius: 3.0}
      - {center: [4.61, 0.475], radius: 3.0}
    oracle: {waypoints: [[6.534, 32.532], [33.596, 10.464]], planned_length: 34.9192, driven_length: 33.4957, optimal_time: 11.1652, step_limit: 67, oracle_steps: 34, min_clearance: 4.9129, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9399, average_visibility: 6.9267, dispersion: 1.3617, characteristic_dimension: 10.1418, tortuosity: 1.0, trap_depth: 0.0, score: 0.151}
  - name: wall_gap-easy-028
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [23.984, 7.226], heading: 0.88}
    target: {center: [41.701, 32.181], radius: 2.0}
    obstacles:
      - {center: [27.291, 27.016], radius: 3.0}
      - {center: [24.845, 28.753], radius: 3.0}
      - {center: [22.398, 30.489], radius: 3.0}
      - {center: [19.952, 32.226], radius: 3.0}
      - {center: [17.506, 33.962], radius: 3.0}
      - {center: [15.06, 35.699], radius: 3.0}
      - {center: [12.613, 37.436], radius: 3.0}
      - {center: [10.167, 39.172], radius: 3.0}
      - {center: [7.721, 40.909], radius: 3.0}
      - {center: [5.275, 42.646], radius: 3.0}
      - {center: [2.828, 44.382], radius: 3.0}
      - {center: [0.382, 46.119], radius: 3.0}
      - {center: [40.338, 17.754], radius: 3.0}
      - {center: [42.784, 16.017], radius: 3.0}
      - {center: [45.23, 14.281], radius: 3.0}
      - {center: [47.676, 12.544], radius: 3.0}
    oracle: {waypoints: [[23.984, 7.226], [41.701, 32.181]], planned_length: 30.6046, driven_length: 29.4966, optimal_time: 9.8322, step_limit: 59, oracle_steps: 30, min_clearance: 4.1742, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2413, average_visibility: 6.9066, dispersion: 1.4194, characteristic_dimension: 10.4049, tortuosity: 1.0, trap_depth: 0.0, score: 0.1699}
  - name: wall_gap-easy-029
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 65
    start: {position: [42.145, 43.341], heading: -2.827}
    target: {center: [15.588, 23.226], radius: 2.0}
    obstacles:
      - {center: [36.883, 27.224], radius: 3.0}
      - {center: [38.694, 24.833], radius: 3.0}
      - {center: [40.505, 22.441], radius: 3.0}
      - {center: [42.316, 20.05], radius: 3.0}
      - {center: [44.128, 17.658], radius: 3.0}
      - {center: [45.939, 15.267], radius: 3.0}
      - {center: [47.75, 12.875], radius: 3.0}
      - {center: [49.562, 10.484], radius: 3.0}
      - {center: [27.222, 39.979], radius: 3.0}
      - {center: [25.411, 42.37], radius: 3.0}
      - {center: [23.6, 44.762], radius: 3.0}
      - {center: [21.788, 47.153], radius: 3.0}
      - {center: [19.977, 49.545], radius: 3.0}
    oracle: {waypoints: [[42.145, 43.341], [15.588, 23.226]], planned_length: 33.315, driven_length: 32.3367, optimal_time: 10.7789, step_limit: 65, oracle_steps: 33, min_clearance: 3.1708, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3302, average_visibility: 6.8738, dispersion: 1.1852, characteristic_dimension: 10.2637, tortuosity: 1.0, trap_depth: 0.0, score: 0.1955}
  - name: wall_gap-easy-030
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [10.62, 33.404], heading: -0.06}
    target: {center: [42.783, 37.409], radius: 2.0}
    obstacles:
      - {center: [23.303, 42.748], radius: 3.0}
      - {center: [22.933, 45.725], radius: 3.0}
      - {center: [22.562, 48.702], radius: 3.0}
      - {center: [25.28, 26.871], radius: 3.0}
      - {center: [25.651, 23.894], radius: 3.0}
      - {center: [26.021, 20.917], radius: 3.0}
      - {center: [26.392, 17.94], radius: 3.0}
      - {center: [26.763, 14.963], radius: 3.0}
      - {center: [27.133, 11.986], radius: 3.0}
      - {center: [27.504, 9.009], radius: 3.0}
      - {center: [27.875, 6.032], radius: 3.0}
      - {center: [28.245, 3.055], radius: 3.0}
      - {center: [28.616, 0.078], radius: 3.0}
    oracle: {waypoints: [[10.62, 33.404], [42.783, 37.409]], planned_length: 32.4114, driven_length: 31.4616, optimal_time: 10.4872, step_limit: 63, oracle_steps: 32, min_clearance: 4.7282, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.7052, average_visibility: 6.9197, dispersion: 1.4198, characteristic_dimension: 10.2137, tortuosity: 1.0, trap_depth: 0.0, score: 0.1584}
  - name: wall_gap-easy-031
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [13.378, 37.503], heading: -1.506}
    target: {center: [13.11, 6.077], radius: 2.0}
    obstacles:
      - {center: [23.066, 22.32], radius: 3.0}
      - {center: [26.066, 22.294], radius: 3.0}
      - {center: [29.065, 22.269], radius: 3.0}
      - {center: [32.065, 22.243], radius: 3.0}
      - {center: [35.065, 22.217], radius: 3.0}
      - {center: [38.065, 22.192], radius: 3.0}
      - {center: [41.065, 22.166], radius: 3.0}
      - {center: [44.065, 22.141], radius: 3.0}
      - {center: [47.065, 22.115], radius: 3.0}
      - {center: [7.066, 22.456], radius: 3.0}
      - {center: [4.066, 22.481], radius: 3.0}
      - {center: [1.066, 22.507], radius: 3.0}
    oracle: {waypoints: [[13.378, 37.503], [13.11, 6.077]], planned_length: 31.4271, driven_length: 29.4966, optimal_time: 9.8322, step_limit: 59, oracle_steps: 30, min_clearance: 3.2208, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1845, average_visibility: 6.8525, dispersion: 1.1654, characteristic_dimension: 10.0048, tortuosity: 1.0, trap_depth: 0.0, score: 0.2039}
  - name: wall_gap-easy-032
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [35.94, 42.094], heading: -1.957}
    target: {center: [31.611, 7.251], radius: 2.0}
    obstacles:
      - {center: [41.82, 21.977], radius: 3.0}
      - {center: [44.797, 21.608], radius: 3.0}
      - {center: [47.774, 21.238], radius: 3.0}
      - {center: [25.942, 23.95], radius: 3.0}
      - {center: [22.965, 24.32], radius: 3.0}
      - {center: [19.988, 24.69], radius: 3.0}
      - {center: [17.011, 25.059], radius: 3.0}
      - {center: [14.033, 25.429], radius: 3.0}
      - {center: [11.056, 25.799], radius: 3.0}
      - {center: [8.079, 26.169], radius: 3.0}
      - {center: [5.102, 26.539], radius: 3.0}
      - {center: [2.125, 26.909], radius: 3.0}
    oracle: {waypoints: [[35.94, 42.094], [31.611, 7.251]], planned_length: 35.1109, driven_length: 33.4043, optimal_time: 11.1348, step_limit: 67, oracle_steps: 34, min_clearance: 4.6455, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.6849, average_visibility: 6.9257, dispersion: 1.3099, characteristic_dimension: 10.2159, tortuosity: 1.0, trap_depth: 0.0, score: 0.1565}
  - name: wall_gap-easy-033
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [20.5, 9.353], heading: 1.857}
    target: {center: [13.72, 41.727], radius: 2.0}
    obstacles:
      - {center: [10.466, 22.545], radius: 3.0}
      - {center: [7.529, 21.93], radius: 3.0}
      - {center: [4.593, 21.315], radius: 3.0}
      - {center: [1.657, 20.7], radius: 3.0}
      - {center: [26.126, 25.825], radius: 3.0}
      - {center: [29.062, 26.44], radius: 3.0}
      - {center: [31.998, 27.055], radius: 3.0}
      - {center: [34.935, 27.67], radius: 3.0}
      - {center: [37.871, 28.285], radius: 3.0}
      - {center: [40.807, 28.9], radius: 3.0}
      - {center: [43.744, 29.515], radius: 3.0}
      - {center: [46.68, 30.13], radius: 3.0}
      - {center: [49.616, 30.745], radius: 3.0}
    oracle: {waypoints: [[20.5, 9.353], [13.72, 41.727]], planned_length: 33.0763, driven_length: 31.4968, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 4.0731, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.117, average_visibility: 6.9102, dispersion: 1.209, characteristic_dimension: 10.5125, tortuosity: 1.0, trap_depth: 0.0, score: 0.1675}
  - name: wall_gap-easy-034
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [37.547, 6.289], heading: 2.613}
    target: {center: [7.721, 26.336], radius: 2.0}
    obstacles:
      - {center: [16.177, 9.883], radius: 3.0}
      - {center: [14.504, 7.393], radius: 3.0}
      - {center: [12.83, 4.904], radius: 3.0}
      - {center: [11.157, 2.414], radius: 3.0}
      - {center: [25.102, 23.163], radius: 3.0}
      - {center: [26.776, 25.652], radius: 3.0}
      - {center: [28.449, 28.142], radius: 3.0}
      - {center: [30.123, 30.632], radius: 3.0}
      - {center: [31.796, 33.122], radius: 3.0}
      - {center: [33.47, 35.612], radius: 3.0}
      - {center: [35.143, 38.102], radius: 3.0}
      - {center: [36.817, 40.592], radius: 3.0}
      - {center: [38.49, 43.082], radius: 3.0}
      - {center: [40.164, 45.571], radius: 3.0}
      - {center: [41.837, 48.061], radius: 3.0}
    oracle: {waypoints: [[37.547, 6.289], [7.721, 26.336]], planned_length: 35.9371, driven_length: 34.4966, optimal_time: 11.4989, step_limit: 69, oracle_steps: 35, min_clearance: 4.0918, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0624, average_visibility: 6.9147, dispersion: 1.2138, characteristic_dimension: 10.5561, tortuosity: 1.0, trap_depth: 0.0, score: 0.1685}
  - name: wall_gap-easy-035
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [25.136, 7.837], heading: 1.562}
    target: {center: [40.682, 34.556], radius: 2.0}
    obstacles:
      - {center: [25.294, 22.802], radius: 3.0}
      - {center: [22.701, 24.311], radius: 3.0}
      - {center: [20.108, 25.82], radius: 3.0}
      - {center: [17.515, 27.329], radius: 3.0}
      - {center: [14.922, 28.837], radius: 3.0}
      - {center: [12.329, 30.346], radius: 3.0}
      - {center: [9.736, 31.855], radius: 3.0}
      - {center: [7.143, 33.364], radius: 3.0}
      - {center: [4.55, 34.872], radius: 3.0}
      - {center: [1.957, 36.381], radius: 3.0}
      - {center: [39.123, 14.756], radius: 3.0}
      - {center: [41.716, 13.247], radius: 3.0}
      - {center: [44.309, 11.738], radius: 3.0}
      - {center: [46.902, 10.23], radius: 3.0}
      - {center: [49.495, 8.721], radius: 3.0}
    oracle: {waypoints: [[25.136, 7.837], [40.682, 34.556]], planned_length: 30.9125, driven_length: 30.0664, optimal_time: 10.0221, step_limit: 61, oracle_steps: 31, min_clearance: 4.2068, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.3896, average_visibility: 6.9112, dispersion: 1.424, characteristic_dimension: 10.2509, tortuosity: 1.0, trap_depth: 0.0, score: 0.1677}
  - name: wall_gap-easy-036
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [30.506, 6.272], heading: 1.93}
    target: {center: [6.432, 28.175], radius: 2.0}
    obstacles:
      - {center: [10.89, 12.943], radius: 3.0}
      - {center: [8.871, 10.724], radius: 3.0}
      - {center: [6.852, 8.505], radius: 3.0}
      - {center: [4.833, 6.286], radius: 3.0}
      - {center: [2.814, 4.067], radius: 3.0}
      - {center: [0.795, 1.848], radius: 3.0}
      - {center: [21.658, 24.777], radius: 3.0}
      - {center: [23.677, 26.996], radius: 3.0}
      - {center: [25.696, 29.215], radius: 3.0}
      - {center: [27.714, 31.434], radius: 3.0}
      - {center: [29.733, 33.653], radius: 3.0}
      - {center: [31.752, 35.872], radius: 3.0}
      - {center: [33.771, 38.091], radius: 3.0}
      - {center: [35.79, 40.31], radius: 3.0}
      - {center: [37.809, 42.529], radius: 3.0}
      - {center: [39.828, 44.748], radius: 3.0}
      - {center: [41.847, 46.967], radius: 3.0}
      - {center: [43.866, 49.186], radius: 3.0}
    oracle: {waypoints: [[30.506, 6.272], [6.432, 28.175]], planned_length: 32.5469, driven_length: 31.1558, optimal_time: 10.3853, step_limit: 63, oracle_steps: 32, min_clearance: 4.7557, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.7341, average_visibility: 6.9201, dispersion: 1.4848, characteristic_dimension: 10.0332, tortuosity: 1.0, trap_depth: 0.0, score: 0.1616}
  - name: wall_gap-easy-037
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [5.128, 39.395], heading: -0.983}
    target: {center: [13.393, 5.992], radius: 2.0}
    obstacles:
      - {center: [19.337, 26.983], radius: 3.0}
      - {center: [22.249, 27.703], radius: 3.0}
      - {center: [25.161, 28.424], radius: 3.0}
      - {center: [28.073, 29.144], radius: 3.0}
      - {center: [30.985, 29.865], radius: 3.0}
      - {center: [33.898, 30.586], radius: 3.0}
      - {center: [36.81, 31.306], radius: 3.0}
      - {center: [39.722, 32.027], radius: 3.0}
      - {center: [42.634, 32.747], radius: 3.0}
      - {center: [45.546, 33.468], radius: 3.0}
      - {center: [48.459, 34.188], radius: 3.0}
      - {center: [3.805, 23.14], radius: 3.0}
      - {center: [0.893, 22.419], radius: 3.0}
    oracle: {waypoints: [[5.128, 39.395], [13.375, 8.875], [13.393, 5.992]], planned_length: 34.4977, driven_length: 33.1453, optimal_time: 11.0484, step_limit: 67, oracle_steps: 34, min_clearance: 2.7098, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5184, average_visibility: 6.7865, dispersion: 1.4388, characteristic_dimension: 9.5386, tortuosity: 1.0025, trap_depth: 0.0, score: 0.2389}
  - name: wall_gap-easy-038
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [30.323, 10.732], heading: 1.719}
    target: {center: [26.958, 42.995], radius: 2.0}
    obstacles:
      - {center: [21.296, 27.608], radius: 3.0}
      - {center: [18.312, 27.296], radius: 3.0}
      - {center: [15.328, 26.985], radius: 3.0}
      - {center: [12.344, 26.674], radius: 3.0}
      - {center: [9.36, 26.363], radius: 3.0}
      - {center: [6.377, 26.052], radius: 3.0}
      - {center: [3.393, 25.74], radius: 3.0}
      - {center: [0.409, 25.429], radius: 3.0}
      - {center: [37.209, 29.267], radius: 3.0}
      - {center: [40.193, 29.579], radius: 3.0}
      - {center: [43.177, 29.89], radius: 3.0}
      - {center: [46.161, 30.201], radius: 3.0}
      - {center: [49.145, 30.512], radius: 3.0}
    oracle: {waypoints: [[30.323, 10.732], [26.958, 42.995]], planned_length: 32.438, driven_length: 30.496, optimal_time: 10.1653, step_limit: 61, oracle_steps: 31, min_clearance: 4.1827, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.2276, average_visibility: 6.9115, dispersion: 1.3588, characteristic_dimension: 10.1496, tortuosity: 1.0, trap_depth: 0.0, score: 0.1728}
  - name: wall_gap-easy-039
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [39.998, 9.143], heading: 1.481}
    target: {center: [39.012, 40.268], radius: 2.0}
    obstacles:
      - {center: [28.862, 25.959], radius: 3.0}
      - {center: [25.863, 25.864], radius: 3.0}
      - {center: [22.865, 25.769], radius: 3.0}
      - {center: [19.866, 25.674], radius: 3.0}
      - {center: [16.868, 25.579], radius: 3.0}
      - {center: [13.869, 25.484], radius: 3.0}
      - {center: [10.871, 25.389], radius: 3.0}
      - {center: [7.872, 25.294], radius: 3.0}
      - {center: [4.874, 25.199], radius: 3.0}
      - {center: [1.875, 25.104], radius: 3.0}
      - {center: [44.854, 26.466], radius: 3.0}
      - {center: [47.852, 26.561], radius: 3.0}
    oracle: {waypoints: [[39.998, 9.143], [39.125, 32.375], [39.012, 40.268]], planned_length: 31.1422, driven_length: 29.4878, optimal_time: 9.8293, step_limit: 59, oracle_steps: 30, min_clearance: 2.3936, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5034, average_visibility: 6.7982, dispersion: 1.0159, characteristic_dimension: 9.505, tortuosity: 1.0001, trap_depth: 0.0, score: 0.2303}
  - name: wall_gap-easy-040
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [15.017, 42.724], heading: -1.9}
    target: {center: [20.209, 12.767], radius: 2.0}
    obstacles:
      - {center: [26.862, 29.486], radius: 3.0}
      - {center: [29.818, 29.998], radius: 3.0}
      - {center: [32.774, 30.51], radius: 3.0}
      - {center: [35.73, 31.022], radius: 3.0}
      - {center: [38.686, 31.535], radius: 3.0}
      - {center: [41.642, 32.047], radius: 3.0}
      - {center: [44.597, 32.559], radius: 3.0}
      - {center: [47.553, 33.072], radius: 3.0}
      - {center: [11.097, 26.753], radius: 3.0}
      - {center: [8.141, 26.241], radius: 3.0}
      - {center: [5.185, 25.729], radius: 3.0}
      - {center: [2.229, 25.216], radius: 3.0}
    oracle: {waypoints: [[15.017, 42.724], [20.209, 12.767]], planned_length: 30.4036, driven_length: 29.1012, optimal_time: 9.7004, step_limit: 59, oracle_steps: 30, min_clearance: 3.3641, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.5908, average_visibility: 6.8787, dispersion: 1.3008, characteristic_dimension: 10.4301, tortuosity: 1.0, trap_depth: 0.0, score: 0.1874}
  - name: wall_gap-easy-041
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 59
    start: {position: [17.793, 11.986], heading: 1.106}
    target: {center: [42.682, 29.5], radius: 2.0}
    obstacles:
      - {center: [26.378, 30.529], radius: 3.0}
      - {center: [24.651, 32.983], radius: 3.0}
      - {center: [22.925, 35.436], radius: 3.0}
      - {center: [21.199, 37.89], radius: 3.0}
      - {center: [19.472, 40.343], radius: 3.0}
      - {center: [17.746, 42.797], radius: 3.0}
      - {center: [16.019, 45.25], radius: 3.0}
      - {center: [14.293, 47.704], radius: 3.0}
      - {center: [35.586, 17.444], radius: 3.0}
      - {center: [37.312, 14.991], radius: 3.0}
      - {center: [39.038, 12.537], radius: 3.0}
      - {center: [40.765, 10.084], radius: 3.0}
      - {center: [42.491, 7.63], radius: 3.0}
      - {center: [44.218, 5.177], radius: 3.0}
      - {center: [45.944, 2.724], radius: 3.0}
      - {center: [47.671, 0.27], radius: 3.0}
    oracle: {waypoints: [[17.793, 11.986], [42.682, 29.5]], planned_length: 30.4336, driven_length: 29.1172, optimal_time: 9.7057, step_limit: 59, oracle_steps: 30, min_clearance: 2.81, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.776, average_visibility: 6.8136, dispersion: 1.0569, characteristic_dimension: 9.8176, tortuosity: 1.0, trap_depth: 0.0, score: 0.2178}
  - name: wall_gap-easy-042
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [16.886, 38.832], heading: -1.477}
    target: {center: [14.119, 7.038], radius: 2.0}
    obstacles:
      - {center: [23.384, 22.127], radius: 3.0}
      - {center: [26.373, 21.867], radius: 3.0}
      - {center: [29.362, 21.607], radius: 3.0}
      - {center: [32.35, 21.346], radius: 3.0}
      - {center: [35.339, 21.086], radius: 3.0}
      - {center: [38.328, 20.826], radius: 3.0}
      - {center: [41.317, 20.566], radius: 3.0}
      - {center: [44.305, 20.306], radius: 3.0}
      - {center: [47.294, 20.046], radius: 3.0}
      - {center: [7.445, 23.514], radius: 3.0}
      - {center: [4.456, 23.774], radius: 3.0}
      - {center: [1.467, 24.035], radius: 3.0}
    oracle: {waypoints: [[16.886, 38.832], [14.119, 7.038]], planned_length: 31.9142, driven_length: 30.4632, optimal_time: 10.1544, step_limit: 61, oracle_steps: 31, min_clearance: 4.7815, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.9228, average_visibility: 6.9206, dispersion: 1.4264, characteristic_dimension: 10.1063, tortuosity: 1.0, trap_depth: 0.0, score: 0.1535}
  - name: wall_gap-easy-043
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [36.589, 18.809], heading: 2.735}
    target: {center: [12.181, 44.131], radius: 2.0}
    obstacles:
      - {center: [17.669, 27.65], radius: 3.0}
      - {center: [15.509, 25.568], radius: 3.0}
      - {center: [13.349, 23.486], radius: 3.0}
      - {center: [11.189, 21.404], radius: 3.0}
      - {center: [9.03, 19.322], radius: 3.0}
      - {center: [6.87, 17.24], radius: 3.0}
      - {center: [4.71, 15.158], radius: 3.0}
      - {center: [2.55, 13.076], radius: 3.0}
      - {center: [0.39, 10.994], radius: 3.0}
      - {center: [29.189, 38.755], radius: 3.0}
      - {center: [31.349, 40.837], radius: 3.0}
      - {center: [33.509, 42.919], radius: 3.0}
      - {center: [35.668, 45.001], radius: 3.0}
      - {center: [37.828, 47.083], radius: 3.0}
      - {center: [39.988, 49.165], radius: 3.0}
    oracle: {waypoints: [[36.589, 18.809], [12.181, 44.131]], planned_length: 35.1704, driven_length: 34.2639, optimal_time: 11.4213, step_limit: 69, oracle_steps: 35, min_clearance: 4.5211, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4866, average_visibility: 6.9203, dispersion: 1.3944, characteristic_dimension: 10.0058, tortuosity: 1.0, trap_depth: 0.0, score: 0.1676}
  - name: wall_gap-easy-044
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 57
    start: {position: [19.938, 39.66], heading: -2.046}
    target: {center: [15.694, 9.792], radius: 2.0}
    obstacles:
      - {center: [25.231, 24.289], radius: 3.0}
      - {center: [28.202, 23.867], radius: 3.0}
      - {center: [31.172, 23.445], radius: 3.0}
      - {center: [34.142, 23.023], radius: 3.0}
      - {center: [37.112, 22.601], radius: 3.0}
      - {center: [40.082, 22.179], radius: 3.0}
      - {center: [43.052, 21.757], radius: 3.0}
      - {center: [46.023, 21.335], radius: 3.0}
      - {center: [48.993, 20.913], radius: 3.0}
      - {center: [9.391, 26.54], radius: 3.0}
      - {center: [6.42, 26.962], radius: 3.0}
      - {center: [3.45, 27.384], radius: 3.0}
      - {center: [0.48, 27.806], radius: 3.0}
    oracle: {waypoints: [[19.938, 39.66], [15.694, 9.792]], planned_length: 30.168, driven_length: 28.3348, optimal_time: 9.4449, step_limit: 57, oracle_steps: 29, min_clearance: 4.5684, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4027, average_visibility: 6.9093, dispersion: 1.4754, characteristic_dimension: 10.2804, tortuosity: 1.0, trap_depth: 0.0, score: 0.168}
  - name: wall_gap-easy-045
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 69
    start: {position: [31.629, 32.763], heading: -2.433}
    target: {center: [5.306, 8.737], radius: 2.0}
    obstacles:
      - {center: [26.48, 14.659], radius: 3.0}
      - {center: [28.502, 12.443], radius: 3.0}
      - {center: [30.525, 10.227], radius: 3.0}
      - {center: [32.547, 8.011], radius: 3.0}
      - {center: [34.57, 5.796], radius: 3.0}
      - {center: [36.592, 3.58], radius: 3.0}
      - {center: [38.614, 1.364], radius: 3.0}
      - {center: [15.694, 26.476], radius: 3.0}
      - {center: [13.671, 28.692], radius: 3.0}
      - {center: [11.649, 30.908], radius: 3.0}
      - {center: [9.626, 33.124], radius: 3.0}
      - {center: [7.604, 35.34], radius: 3.0}
      - {center: [5.581, 37.555], radius: 3.0}
      - {center: [3.559, 39.771], radius: 3.0}
      - {center: [1.537, 41.987], radius: 3.0}
    oracle: {waypoints: [[31.629, 32.763], [5.306, 8.737]], planned_length: 35.6391, driven_length: 34.4958, optimal_time: 11.4986, step_limit: 69, oracle_steps: 35, min_clearance: 3.0738, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0992, average_visibility: 6.8588, dispersion: 1.0833, characteristic_dimension: 10.0309, tortuosity: 1.0, trap_depth: 0.0, score: 0.2043}
  - name: wall_gap-easy-046
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [41.076, 38.113], heading: -1.63}
    target: {center: [24.661, 10.98], radius: 2.0}
    obstacles:
      - {center: [39.816, 20.169], radius: 3.0}
      - {center: [42.383, 18.616], radius: 3.0}
      - {center: [44.95, 17.063], radius: 3.0}
      - {center: [47.517, 15.511], radius: 3.0}
      - {center: [26.126, 28.451], radius: 3.0}
      - {center: [23.56, 30.004], radius: 3.0}
      - {center: [20.993, 31.557], radius: 3.0}
      - {center: [18.426, 33.11], radius: 3.0}
      - {center: [15.859, 34.663], radius: 3.0}
      - {center: [13.292, 36.216], radius: 3.0}
      - {center: [10.725, 37.768], radius: 3.0}
      - {center: [8.159, 39.321], radius: 3.0}
      - {center: [5.592, 40.874], radius: 3.0}
      - {center: [3.025, 42.427], radius: 3.0}
      - {center: [0.458, 43.98], radius: 3.0}
    oracle: {waypoints: [[41.076, 38.113], [24.661, 10.98]], planned_length: 31.712, driven_length: 30.1335, optimal_time: 10.0445, step_limit: 61, oracle_steps: 31, min_clearance: 4.9566, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.79, average_visibility: 6.918, dispersion: 1.4844, characteristic_dimension: 10.3251, tortuosity: 1.0, trap_depth: 0.0, score: 0.1555}
  - name: wall_gap-easy-047
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 61
    start: {position: [44.71, 7.38], heading: 2.348}
    target: {center: [32.561, 36.864], radius: 2.0}
    obstacles:
      - {center: [30.64, 17.358], radius: 3.0}
      - {center: [27.867, 16.215], radius: 3.0}
      - {center: [25.093, 15.072], radius: 3.0}
      - {center: [22.319, 13.929], radius: 3.0}
      - {center: [19.545, 12.786], radius: 3.0}
      - {center: [16.772, 11.643], radius: 3.0}
      - {center: [13.998, 10.5], radius: 3.0}
      - {center: [11.224, 9.358], radius: 3.0}
      - {center: [8.45, 8.215], radius: 3.0}
      - {center: [5.676, 7.072], radius: 3.0}
      - {center: [2.903, 5.929], radius: 3.0}
      - {center: [0.129, 4.786], radius: 3.0}
      - {center: [45.434, 23.453], radius: 3.0}
      - {center: [48.208, 24.596], radius: 3.0}
    oracle: {waypoints: [[44.71, 7.38], [32.561, 36.864]], planned_length: 31.8889, driven_length: 30.2778, optimal_time: 10.0926, step_limit: 61, oracle_steps: 31, min_clearance: 3.986, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7938, average_visibility: 6.8748, dispersion: 1.6899, characteristic_dimension: 10.0045, tortuosity: 1.0, trap_depth: 0.0, score: 0.1959}
  - name: wall_gap-easy-048
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 63
    start: {position: [27.218, 5.452], heading: 1.512}
    target: {center: [20.844, 37.343], radius: 2.0}
    obstacles:
      - {center: [17.675, 17.415], radius: 3.0}
      - {center: [14.734, 16.827], radius: 3.0}
      - {center: [11.792, 16.239], radius: 3.0}
      - {center: [8.85, 15.651], radius: 3.0}
      - {center: [5.908, 15.063], radius: 3.0}
      - {center: [2.966, 14.475], radius: 3.0}
      - {center: [0.025, 13.887], radius: 3.0}
      - {center: [33.365, 20.551], radius: 3.0}
      - {center: [36.307, 21.139], radius: 3.0}
      - {center: [39.249, 21.727], radius: 3.0}
      - {center: [42.19, 22.315], radius: 3.0}
      - {center: [45.132, 22.903], radius: 3.0}
      - {center: [48.074, 23.491], radius: 3.0}
    oracle: {waypoints: [[27.218, 5.452], [20.844, 37.343]], planned_length: 32.5217, driven_length: 31.4102, optimal_time: 10.4701, step_limit: 63, oracle_steps: 32, min_clearance: 4.0649, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0135, average_visibility: 6.9003, dispersion: 1.3333, characteristic_dimension: 10.5629, tortuosity: 1.0, trap_depth: 0.0, score: 0.1727}
  - name: wall_gap-easy-049
    dim: 2
    family: wall_gap
    tier: easy
    step_limit: 67
    start: {position: [20.241, 43.523], heading: -2.219}
    target: {center: [10.813, 10.489], radius: 2.0}
    obstacles:
      - {center: [21.942, 22.163], radius: 3.0}
      - {center: [24.827, 21.34], radius: 3.0}
      - {center: [27.712, 20.516], radius: 3.0}
      - {center: [30.597, 19.693], radius: 3.0}
      - {center: [33.482, 18.87], radius: 3.0}
      - {center: [36.366, 18.046], radius: 3.0}
      - {center: [39.251, 17.223], radius: 3.0}
      - {center: [42.136, 16.4], radius: 3.0}
      - {center: [45.021, 15.576], radius: 3.0}
      - {center: [47.906, 14.753], radius: 3.0}
      - {center: [6.557, 26.554], radius: 3.0}
      - {center: [3.672, 27.377], radius: 3.0}
      - {center: [0.787, 28.201], radius: 3.0}
    oracle: {waypoints: [[20.241, 43.523], [10.813, 10.489]], planned_length: 34.3531, driven_length: 33.2959, optimal_time: 11.0986, step_limit: 67, oracle_steps: 34, min_clearance: 4.4075, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.4984, average_visibility: 6.9214, dispersion: 1.3237, characteristic_dimension: 10.1808, tortuosity: 1.0, trap_depth: 0.0, score: 0.1631}
