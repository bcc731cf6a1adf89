layouts:
  - name: offset_walls-medium-000
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 89
    start: {position: [43.895, 43.874], heading: -2.582}
    target: {center: [13.469, 31.406], radius: 2.0}
    obstacles:
      - {center: [35.69, 39.359], radius: 3.0}
      - {center: [36.828, 36.583], radius: 3.0}
      - {center: [37.965, 33.807], radius: 3.0}
      - {center: [39.103, 31.031], radius: 3.0}
      - {center: [40.24, 28.255], radius: 3.0}
      - {center: [41.378, 25.479], radius: 3.0}
      - {center: [42.515, 22.703], radius: 3.0}
      - {center: [43.653, 19.927], radius: 3.0}
      - {center: [44.79, 17.151], radius: 3.0}
      - {center: [45.928, 14.375], radius: 3.0}
      - {center: [47.066, 11.599], radius: 3.0}
      - {center: [48.203, 8.823], radius: 3.0}
      - {center: [49.341, 6.047], radius: 3.0}
      - {center: [31.329, 50.0], radius: 3.0}
      - {center: [27.693, 23.272], radius: 3.0}
      - {center: [28.83, 20.496], radius: 3.0}
      - {center: [29.968, 17.72], radius: 3.0}
      - {center: [31.106, 14.944], radius: 3.0}
      - {center: [32.243, 12.168], radius: 3.0}
      - {center: [33.381, 9.392], radius: 3.0}
      - {center: [34.518, 6.616], radius: 3.0}
      - {center: [35.656, 3.84], radius: 3.0}
      - {center: [36.793, 1.064], radius: 3.0}
      - {center: [23.332, 33.913], radius: 3.0}
      - {center: [22.195, 36.689], radius: 3.0}
      - {center: [21.057, 39.465], radius: 3.0}
      - {center: [19.92, 42.241], radius: 3.0}
      - {center: [18.782, 45.017], radius: 3.0}
      - {center: [17.644, 47.793], radius: 3.0}
    oracle: {waypoints: [[43.895, 43.874], [36.5, 45.75], [34.75, 45.25], [31.125, 43.625], [28.875, 40.125], [29.625, 32.25], [28.625, 30.125], [27.125, 29.25], [23.375, 27.75], [21.625, 27.625], [13.469, 31.406]], planned_length: 44.3615, driven_length: 44.0091, optimal_time: 14.6697, step_limit: 89, oracle_steps: 53, min_clearance: 2.4754, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7345, average_visibility: 6.1365, dispersion: 3.9665, characteristic_dimension: 5.5023, tortuosity: 1.3491, trap_depth: 0.2421, score: 0.4101}
  - name: offset_walls-medium-001
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [31.743, 5.168], heading: 1.983}
    target: {center: [27.542, 36.527], radius: 2.0}
    obstacles:
      - {center: [30.991, 12.933], radius: 3.0}
      - {center: [28.018, 12.535], radius: 3.0}
      - {center: [25.044, 12.137], radius: 3.0}
      - {center: [22.071, 11.739], radius: 3.0}
      - {center: [19.098, 11.34], radius: 3.0}
      - {center: [16.124, 10.942], radius: 3.0}
      - {center: [13.151, 10.544], radius: 3.0}
      - {center: [10.177, 10.146], radius: 3.0}
      - {center: [7.204, 9.747], radius: 3.0}
      - {center: [4.23, 9.349], radius: 3.0}
      - {center: [1.257, 8.951], radius: 3.0}
      - {center: [42.39, 14.46], radius: 3.0}
      - {center: [45.363, 14.858], radius: 3.0}
      - {center: [48.336, 15.257], radius: 3.0}
      - {center: [15.323, 24.455], radius: 3.0}
      - {center: [12.35, 24.057], radius: 3.0}
      - {center: [9.376, 23.659], radius: 3.0}
      - {center: [6.403, 23.261], radius: 3.0}
      - {center: [3.429, 22.862], radius: 3.0}
      - {center: [0.456, 22.464], radius: 3.0}
      - {center: [26.721, 25.982], radius: 3.0}
      - {center: [29.695, 26.38], radius: 3.0}
      - {center: [32.668, 26.779], radius: 3.0}
      - {center: [35.642, 27.177], radius: 3.0}
      - {center: [38.615, 27.575], radius: 3.0}
      - {center: [41.588, 27.973], radius: 3.0}
      - {center: [44.562, 28.372], radius: 3.0}
      - {center: [47.535, 28.77], radius: 3.0}
    oracle: {waypoints: [[31.743, 5.168], [36.625, 9.625], [37.0, 11.5], [36.375, 15.875], [35.75, 17.375], [31.0, 20.0], [25.25, 19.625], [22.5, 21.0], [21.5, 22.25], [20.875, 26.25], [20.625, 28.25], [22.0, 30.5], [27.542, 36.527]], planned_length: 47.3204, driven_length: 47.232, optimal_time: 15.744, step_limit: 95, oracle_steps: 60, min_clearance: 2.4639, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7349, average_visibility: 6.1617, dispersion: 3.8429, characteristic_dimension: 5.5969, tortuosity: 1.4956, trap_depth: 0.0765, score: 0.4136}
  - name: offset_walls-medium-002
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [38.914, 22.363], heading: 2.809}
    target: {center: [10.671, 40.688], radius: 2.0}
    obstacles:
      - {center: [31.701, 28.084], radius: 3.0}
      - {center: [30.068, 25.567], radius: 3.0}
      - {center: [28.435, 23.05], radius: 3.0}
      - {center: [26.802, 20.534], radius: 3.0}
      - {center: [25.169, 18.017], radius: 3.0}
      - {center: [23.536, 15.5], radius: 3.0}
      - {center: [21.903, 12.984], radius: 3.0}
      - {center: [20.27, 10.467], radius: 3.0}
      - {center: [18.638, 7.95], radius: 3.0}
      - {center: [17.005, 5.434], radius: 3.0}
      - {center: [15.372, 2.917], radius: 3.0}
      - {center: [13.739, 0.4], radius: 3.0}
      - {center: [37.96, 37.731], radius: 3.0}
      - {center: [39.593, 40.248], radius: 3.0}
      - {center: [41.226, 42.764], radius: 3.0}
      - {center: [42.859, 45.281], radius: 3.0}
      - {center: [44.492, 47.798], radius: 3.0}
      - {center: [12.755, 23.687], radius: 3.0}
      - {center: [11.123, 21.171], radius: 3.0}
      - {center: [9.49, 18.654], radius: 3.0}
      - {center: [7.857, 16.137], radius: 3.0}
      - {center: [6.224, 13.621], radius: 3.0}
      - {center: [4.591, 11.104], radius: 3.0}
      - {center: [2.958, 8.587], radius: 3.0}
      - {center: [1.325, 6.071], radius: 3.0}
      - {center: [19.015, 33.335], radius: 3.0}
      - {center: [20.648, 35.851], radius: 3.0}
      - {center: [22.281, 38.368], radius: 3.0}
      - {center: [23.914, 40.885], radius: 3.0}
      - {center: [25.546, 43.401], radius: 3.0}
      - {center: [27.179, 45.918], radius: 3.0}
      - {center: [28.812, 48.435], radius: 3.0}
    oracle: {waypoints: [[38.914, 22.363], [37.75, 30.5], [36.25, 32.0], [32.5, 34.375], [27.125, 33.625], [22.75, 28.0], [19.75, 26.875], [17.5, 27.5], [14.5, 29.375], [10.625, 34.625], [10.671, 40.688]], planned_length: 48.9984, driven_length: 48.2106, optimal_time: 16.0702, step_limit: 97, oracle_steps: 60, min_clearance: 2.4845, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.743, average_visibility: 6.2306, dispersion: 3.5939, characteristic_dimension: 5.6842, tortuosity: 1.4554, trap_depth: 0.0894, score: 0.4025}
  - name: offset_walls-medium-003
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [43.134, 40.79], heading: -1.393}
    target: {center: [35.805, 11.474], radius: 2.0}
    obstacles:
      - {center: [39.723, 34.342], radius: 3.0}
      - {center: [42.634, 33.615], radius: 3.0}
      - {center: [45.544, 32.887], radius: 3.0}
      - {center: [48.455, 32.16], radius: 3.0}
      - {center: [28.567, 37.131], radius: 3.0}
      - {center: [25.656, 37.859], radius: 3.0}
      - {center: [22.746, 38.586], radius: 3.0}
      - {center: [19.835, 39.314], radius: 3.0}
      - {center: [16.925, 40.041], radius: 3.0}
      - {center: [14.014, 40.769], radius: 3.0}
      - {center: [11.104, 41.496], radius: 3.0}
      - {center: [8.193, 42.224], radius: 3.0}
      - {center: [5.283, 42.952], radius: 3.0}
      - {center: [2.373, 43.679], radius: 3.0}
      - {center: [50.0, 17.858], radius: 3.0}
      - {center: [38.843, 20.647], radius: 3.0}
      - {center: [35.933, 21.374], radius: 3.0}
      - {center: [33.022, 22.102], radius: 3.0}
      - {center: [30.112, 22.829], radius: 3.0}
      - {center: [27.202, 23.557], radius: 3.0}
      - {center: [24.291, 24.285], radius: 3.0}
      - {center: [21.381, 25.012], radius: 3.0}
      - {center: [18.47, 25.74], radius: 3.0}
      - {center: [15.56, 26.467], radius: 3.0}
      - {center: [12.649, 27.195], radius: 3.0}
      - {center: [9.739, 27.922], radius: 3.0}
      - {center: [6.828, 28.65], radius: 3.0}
      - {center: [3.918, 29.377], radius: 3.0}
      - {center: [1.008, 30.105], radius: 3.0}
    oracle: {waypoints: [[43.134, 40.79], [37.25, 40.375], [35.125, 39.0], [34.625, 37.875], [33.625, 33.875], [33.625, 32.0], [34.625, 30.25], [40.625, 26.875], [42.375, 26.125], [43.75, 25.0], [45.125, 22.375], [44.125, 18.25], [43.75, 16.5], [37.375, 11.375], [35.805, 11.474]], planned_length: 46.9893, driven_length: 46.3772, optimal_time: 15.4591, step_limit: 93, oracle_steps: 60, min_clearance: 2.4983, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6976, average_visibility: 6.1383, dispersion: 3.7566, characteristic_dimension: 5.6212, tortuosity: 1.555, trap_depth: 0.1988, score: 0.4203}
  - name: offset_walls-medium-004
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [10.319, 7.421], heading: 0.089}
    target: {center: [41.501, 20.712], radius: 2.0}
    obstacles:
      - {center: [15.777, 22.869], radius: 3.0}
      - {center: [14.601, 25.629], radius: 3.0}
      - {center: [13.425, 28.388], radius: 3.0}
      - {center: [12.248, 31.148], radius: 3.0}
      - {center: [11.072, 33.908], radius: 3.0}
      - {center: [9.896, 36.668], radius: 3.0}
      - {center: [8.719, 39.427], radius: 3.0}
      - {center: [7.543, 42.187], radius: 3.0}
      - {center: [6.367, 44.947], radius: 3.0}
      - {center: [5.19, 47.707], radius: 3.0}
      - {center: [20.287, 12.29], radius: 3.0}
      - {center: [21.463, 9.53], radius: 3.0}
      - {center: [22.639, 6.77], radius: 3.0}
      - {center: [23.816, 4.01], radius: 3.0}
      - {center: [24.992, 1.251], radius: 3.0}
      - {center: [33.686, 15.283], radius: 3.0}
      - {center: [32.509, 18.043], radius: 3.0}
      - {center: [31.333, 20.803], radius: 3.0}
      - {center: [30.157, 23.563], radius: 3.0}
      - {center: [28.98, 26.322], radius: 3.0}
      - {center: [27.804, 29.082], radius: 3.0}
      - {center: [26.628, 31.842], radius: 3.0}
      - {center: [25.451, 34.602], radius: 3.0}
      - {center: [24.275, 37.361], radius: 3.0}
      - {center: [23.099, 40.121], radius: 3.0}
      - {center: [21.922, 42.881], radius: 3.0}
      - {center: [20.746, 45.641], radius: 3.0}
      - {center: [19.57, 48.4], radius: 3.0}
      - {center: [38.195, 4.704], radius: 3.0}
      - {center: [39.371, 1.945], radius: 3.0}
    oracle: {waypoints: [[10.319, 7.421], [15.375, 16.375], [19.625, 18.25], [23.25, 18.125], [29.5, 10.25], [32.5, 8.875], [34.75, 9.5], [38.125, 10.875], [41.625, 15.875], [41.501, 20.712]], planned_length: 48.8305, driven_length: 48.3499, optimal_time: 16.1166, step_limit: 97, oracle_steps: 59, min_clearance: 2.5597, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7206, average_visibility: 6.2264, dispersion: 3.5533, characteristic_dimension: 5.5008, tortuosity: 1.4406, trap_depth: 0.0036, score: 0.402}
  - name: offset_walls-medium-005
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 98
    start: {position: [42.905, 39.463], heading: -2.716}
    target: {center: [22.094, 11.812], radius: 2.0}
    obstacles:
      - {center: [35.654, 32.635], radius: 3.0}
      - {center: [38.051, 30.831], radius: 3.0}
      - {center: [40.448, 29.027], radius: 3.0}
      - {center: [42.845, 27.223], radius: 3.0}
      - {center: [45.242, 25.419], radius: 3.0}
      - {center: [47.639, 23.615], radius: 3.0}
      - {center: [26.465, 39.55], radius: 3.0}
      - {center: [24.068, 41.355], radius: 3.0}
      - {center: [21.671, 43.159], radius: 3.0}
      - {center: [19.274, 44.963], radius: 3.0}
      - {center: [16.877, 46.767], radius: 3.0}
      - {center: [14.48, 48.571], radius: 3.0}
      - {center: [38.721, 13.43], radius: 3.0}
      - {center: [41.118, 11.626], radius: 3.0}
      - {center: [43.515, 9.822], radius: 3.0}
      - {center: [45.912, 8.018], radius: 3.0}
      - {center: [48.309, 6.214], radius: 3.0}
      - {center: [29.533, 20.345], radius: 3.0}
      - {center: [27.136, 22.149], radius: 3.0}
      - {center: [24.739, 23.953], radius: 3.0}
      - {center: [22.342, 25.757], radius: 3.0}
      - {center: [19.945, 27.561], radius: 3.0}
      - {center: [17.548, 29.365], radius: 3.0}
      - {center: [15.151, 31.17], radius: 3.0}
      - {center: [12.754, 32.974], radius: 3.0}
      - {center: [10.357, 34.778], radius: 3.0}
      - {center: [7.96, 36.582], radius: 3.0}
      - {center: [5.563, 38.386], radius: 3.0}
      - {center: [3.166, 40.19], radius: 3.0}
      - {center: [0.769, 41.994], radius: 3.0}
    oracle: {waypoints: [[42.905, 39.463], [33.125, 38.625], [30.375, 35.125], [29.125, 33.375], [30.25, 27.875], [34.75, 24.25], [36.0, 21.375], [36.0, 19.375], [34.75, 17.75], [28.875, 11.875], [22.094, 11.812]], planned_length: 50.0848, driven_length: 48.7775, optimal_time: 16.2592, step_limit: 98, oracle_steps: 61, min_clearance: 2.6655, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.524, average_visibility: 6.2438, dispersion: 3.5743, characteristic_dimension: 5.6085, tortuosity: 1.4472, trap_depth: 0.3721, score: 0.4156}
  - name: offset_walls-medium-006
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [36.574, 44.062], heading: -2.698}
    target: {center: [7.97, 25.269], radius: 2.0}
    obstacles:
      - {center: [28.831, 39.376], radius: 3.0}
      - {center: [30.478, 36.869], radius: 3.0}
      - {center: [32.126, 34.361], radius: 3.0}
      - {center: [33.773, 31.854], radius: 3.0}
      - {center: [35.42, 29.347], radius: 3.0}
      - {center: [37.068, 26.839], radius: 3.0}
      - {center: [38.715, 24.332], radius: 3.0}
      - {center: [40.362, 21.825], radius: 3.0}
      - {center: [42.01, 19.318], radius: 3.0}
      - {center: [43.657, 16.81], radius: 3.0}
      - {center: [45.304, 14.303], radius: 3.0}
      - {center: [46.951, 11.796], radius: 3.0}
      - {center: [48.599, 9.289], radius: 3.0}
      - {center: [22.517, 48.987], radius: 3.0}
      - {center: [25.236, 20.262], radius: 3.0}
      - {center: [26.883, 17.755], radius: 3.0}
      - {center: [28.53, 15.248], radius: 3.0}
      - {center: [30.178, 12.741], radius: 3.0}
      - {center: [31.825, 10.233], radius: 3.0}
      - {center: [33.472, 7.726], radius: 3.0}
      - {center: [35.12, 5.219], radius: 3.0}
      - {center: [36.767, 2.711], radius: 3.0}
      - {center: [38.414, 0.204], radius: 3.0}
      - {center: [18.921, 29.874], radius: 3.0}
      - {center: [17.274, 32.381], radius: 3.0}
      - {center: [15.627, 34.888], radius: 3.0}
      - {center: [13.979, 37.395], radius: 3.0}
      - {center: [12.332, 39.903], radius: 3.0}
      - {center: [10.685, 42.41], radius: 3.0}
      - {center: [9.037, 44.917], radius: 3.0}
      - {center: [7.39, 47.424], radius: 3.0}
      - {center: [5.743, 49.932], radius: 3.0}
    oracle: {waypoints: [[36.574, 44.062], [29.0, 45.875], [26.5, 44.75], [22.75, 41.75], [24.375, 33.125], [25.375, 30.75], [24.875, 27.25], [23.5, 26.0], [19.875, 23.625], [18.75, 23.375], [7.97, 25.269]], planned_length: 48.5105, driven_length: 47.8418, optimal_time: 15.9473, step_limit: 96, oracle_steps: 59, min_clearance: 2.5791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5375, average_visibility: 6.1385, dispersion: 3.7755, characteristic_dimension: 5.6989, tortuosity: 1.4174, trap_depth: 0.2635, score: 0.4155}
  - name: offset_walls-medium-007
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [36.201, 27.092], heading: -3.024}
    target: {center: [5.431, 12.905], radius: 2.0}
    obstacles:
      - {center: [25.286, 24.385], radius: 3.0}
      - {center: [26.543, 21.661], radius: 3.0}
      - {center: [27.799, 18.936], radius: 3.0}
      - {center: [29.055, 16.212], radius: 3.0}
      - {center: [30.311, 13.487], radius: 3.0}
      - {center: [31.567, 10.763], radius: 3.0}
      - {center: [32.823, 8.039], radius: 3.0}
      - {center: [34.079, 5.314], radius: 3.0}
      - {center: [35.335, 2.59], radius: 3.0}
      - {center: [20.471, 34.828], radius: 3.0}
      - {center: [19.215, 37.553], radius: 3.0}
      - {center: [17.959, 40.277], radius: 3.0}
      - {center: [16.703, 43.001], radius: 3.0}
      - {center: [15.447, 45.726], radius: 3.0}
      - {center: [14.191, 48.45], radius: 3.0}
      - {center: [18.889, 6.019], radius: 3.0}
      - {center: [20.145, 3.294], radius: 3.0}
      - {center: [21.401, 0.57], radius: 3.0}
      - {center: [14.074, 16.462], radius: 3.0}
      - {center: [12.817, 19.186], radius: 3.0}
      - {center: [11.561, 21.911], radius: 3.0}
      - {center: [10.305, 24.635], radius: 3.0}
      - {center: [9.049, 27.359], radius: 3.0}
      - {center: [7.793, 30.084], radius: 3.0}
      - {center: [6.537, 32.808], radius: 3.0}
      - {center: [5.281, 35.533], radius: 3.0}
      - {center: [4.025, 38.257], radius: 3.0}
      - {center: [2.768, 40.981], radius: 3.0}
      - {center: [1.512, 43.706], radius: 3.0}
      - {center: [0.256, 46.43], radius: 3.0}
    oracle: {waypoints: [[36.201, 27.092], [25.75, 30.875], [21.75, 29.125], [19.875, 28.0], [19.25, 26.0], [20.375, 14.75], [19.25, 12.5], [17.5, 11.625], [13.75, 10.125], [11.75, 10.375], [5.431, 12.905]], planned_length: 48.402, driven_length: 47.9171, optimal_time: 15.9724, step_limit: 96, oracle_steps: 57, min_clearance: 2.4585, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7217, average_visibility: 6.2033, dispersion: 3.6718, characteristic_dimension: 5.5081, tortuosity: 1.4285, trap_depth: 0.2981, score: 0.4109}
  - name: offset_walls-medium-008
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [21.653, 8.131], heading: 2.147}
    target: {center: [8.973, 36.595], radius: 2.0}
    obstacles:
      - {center: [5.916, 12.741], radius: 3.0}
      - {center: [3.176, 11.52], radius: 3.0}
      - {center: [0.435, 10.3], radius: 3.0}
      - {center: [16.421, 17.42], radius: 3.0}
      - {center: [19.161, 18.641], radius: 3.0}
      - {center: [21.902, 19.862], radius: 3.0}
      - {center: [24.642, 21.083], radius: 3.0}
      - {center: [27.383, 22.303], radius: 3.0}
      - {center: [30.123, 23.524], radius: 3.0}
      - {center: [32.863, 24.745], radius: 3.0}
      - {center: [35.604, 25.966], radius: 3.0}
      - {center: [38.344, 27.186], radius: 3.0}
      - {center: [41.085, 28.407], radius: 3.0}
      - {center: [43.825, 29.628], radius: 3.0}
      - {center: [46.565, 30.849], radius: 3.0}
      - {center: [49.306, 32.069], radius: 3.0}
      - {center: [13.211, 30.77], radius: 3.0}
      - {center: [10.471, 29.549], radius: 3.0}
      - {center: [7.73, 28.328], radius: 3.0}
      - {center: [4.99, 27.107], radius: 3.0}
      - {center: [2.25, 25.887], radius: 3.0}
      - {center: [23.716, 35.449], radius: 3.0}
      - {center: [26.457, 36.67], radius: 3.0}
      - {center: [29.197, 37.891], radius: 3.0}
      - {center: [31.937, 39.111], radius: 3.0}
      - {center: [34.678, 40.332], radius: 3.0}
      - {center: [37.418, 41.553], radius: 3.0}
      - {center: [40.159, 42.774], radius: 3.0}
      - {center: [42.899, 43.994], radius: 3.0}
      - {center: [45.639, 45.215], radius: 3.0}
      - {center: [48.38, 46.436], radius: 3.0}
    oracle: {waypoints: [[21.653, 8.131], [12.625, 12.125], [10.75, 16.0], [10.75, 20.625], [18.875, 27.5], [19.75, 30.25], [18.125, 33.875], [16.75, 36.25], [12.625, 37.25], [8.973, 36.595]], planned_length: 47.0027, driven_length: 46.239, optimal_time: 15.413, step_limit: 93, oracle_steps: 58, min_clearance: 2.6292, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6714, average_visibility: 6.1543, dispersion: 3.6421, characteristic_dimension: 5.5036, tortuosity: 1.5084, trap_depth: 0.0005, score: 0.4121}
  - name: offset_walls-medium-009
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [41.175, 20.653], heading: -2.8}
    target: {center: [9.471, 10.136], radius: 2.0}
    obstacles:
      - {center: [32.235, 18.638], radius: 3.0}
      - {center: [33.18, 15.79], radius: 3.0}
      - {center: [34.124, 12.943], radius: 3.0}
      - {center: [35.069, 10.096], radius: 3.0}
      - {center: [36.013, 7.248], radius: 3.0}
      - {center: [36.958, 4.401], radius: 3.0}
      - {center: [37.903, 1.553], radius: 3.0}
      - {center: [28.615, 29.553], radius: 3.0}
      - {center: [27.67, 32.4], radius: 3.0}
      - {center: [26.726, 35.248], radius: 3.0}
      - {center: [25.781, 38.095], radius: 3.0}
      - {center: [24.837, 40.943], radius: 3.0}
      - {center: [23.892, 43.79], radius: 3.0}
      - {center: [22.947, 46.638], radius: 3.0}
      - {center: [22.003, 49.485], radius: 3.0}
      - {center: [23.83, 1.099], radius: 3.0}
      - {center: [20.209, 12.015], radius: 3.0}
      - {center: [19.264, 14.862], radius: 3.0}
      - {center: [18.32, 17.709], radius: 3.0}
      - {center: [17.375, 20.557], radius: 3.0}
      - {center: [16.431, 23.404], radius: 3.0}
      - {center: [15.486, 26.252], radius: 3.0}
      - {center: [14.542, 29.099], radius: 3.0}
      - {center: [13.597, 31.947], radius: 3.0}
      - {center: [12.653, 34.794], radius: 3.0}
      - {center: [11.708, 37.641], radius: 3.0}
      - {center: [10.764, 40.489], radius: 3.0}
      - {center: [9.819, 43.336], radius: 3.0}
      - {center: [8.875, 46.184], radius: 3.0}
      - {center: [7.93, 49.031], radius: 3.0}
    oracle: {waypoints: [[41.175, 20.653], [33.625, 25.0], [32.625, 24.875], [28.125, 23.375], [25.75, 19.875], [26.625, 10.875], [25.625, 8.375], [24.0, 7.25], [19.875, 5.875], [18.0, 5.875], [9.471, 10.136]], planned_length: 48.1616, driven_length: 47.7554, optimal_time: 15.9185, step_limit: 96, oracle_steps: 58, min_clearance: 2.5011, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7064, average_visibility: 6.1867, dispersion: 3.6289, characteristic_dimension: 5.5296, tortuosity: 1.4418, trap_depth: 0.1776, score: 0.4087}
  - name: offset_walls-medium-010
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [21.087, 39.108], heading: -1.924}
    target: {center: [21.486, 6.126], radius: 2.0}
    obstacles:
      - {center: [34.563, 28.165], radius: 3.0}
      - {center: [37.563, 28.201], radius: 3.0}
      - {center: [40.563, 28.237], radius: 3.0}
      - {center: [43.563, 28.274], radius: 3.0}
      - {center: [46.562, 28.31], radius: 3.0}
      - {center: [49.562, 28.346], radius: 3.0}
      - {center: [23.064, 28.025], radius: 3.0}
      - {center: [20.064, 27.989], radius: 3.0}
      - {center: [17.065, 27.952], radius: 3.0}
      - {center: [14.065, 27.916], radius: 3.0}
      - {center: [11.065, 27.88], radius: 3.0}
      - {center: [8.065, 27.843], radius: 3.0}
      - {center: [5.065, 27.807], radius: 3.0}
      - {center: [2.066, 27.771], radius: 3.0}
      - {center: [20.728, 14.496], radius: 3.0}
      - {center: [23.728, 14.532], radius: 3.0}
      - {center: [26.727, 14.569], radius: 3.0}
      - {center: [29.727, 14.605], radius: 3.0}
      - {center: [32.727, 14.641], radius: 3.0}
      - {center: [35.727, 14.678], radius: 3.0}
      - {center: [38.727, 14.714], radius: 3.0}
      - {center: [41.726, 14.75], radius: 3.0}
      - {center: [44.726, 14.787], radius: 3.0}
      - {center: [47.726, 14.823], radius: 3.0}
      - {center: [9.229, 14.356], radius: 3.0}
      - {center: [6.229, 14.32], radius: 3.0}
      - {center: [3.229, 14.284], radius: 3.0}
      - {center: [0.229, 14.247], radius: 3.0}
    oracle: {waypoints: [[21.087, 39.108], [28.75, 31.25], [28.75, 29.25], [28.875, 25.75], [28.0, 23.75], [22.0, 20.875], [18.5, 20.625], [16.0, 19.0], [15.0, 17.25], [15.0, 12.75], [15.125, 11.125], [19.875, 7.375], [21.486, 6.126]], planned_length: 48.0407, driven_length: 47.6163, optimal_time: 15.8721, step_limit: 96, oracle_steps: 60, min_clearance: 2.4675, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7264, average_visibility: 6.182, dispersion: 3.6082, characteristic_dimension: 5.5016, tortuosity: 1.4565, trap_depth: 0.3808, score: 0.4142}
  - name: offset_walls-medium-011
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [32.188, 35.708], heading: -2.262}
    target: {center: [7.904, 13.539], radius: 2.0}
    obstacles:
      - {center: [32.407, 18.907], radius: 3.0}
      - {center: [34.429, 16.691], radius: 3.0}
      - {center: [36.452, 14.476], radius: 3.0}
      - {center: [38.474, 12.26], radius: 3.0}
      - {center: [40.497, 10.044], radius: 3.0}
      - {center: [42.52, 7.829], radius: 3.0}
      - {center: [44.542, 5.613], radius: 3.0}
      - {center: [46.565, 3.397], radius: 3.0}
      - {center: [48.588, 1.182], radius: 3.0}
      - {center: [24.653, 27.4], radius: 3.0}
      - {center: [22.63, 29.616], radius: 3.0}
      - {center: [20.608, 31.831], radius: 3.0}
      - {center: [18.585, 34.047], radius: 3.0}
      - {center: [16.563, 36.262], radius: 3.0}
      - {center: [14.54, 38.478], radius: 3.0}
      - {center: [12.517, 40.694], radius: 3.0}
      - {center: [10.495, 42.909], radius: 3.0}
      - {center: [8.472, 45.125], radius: 3.0}
      - {center: [6.449, 47.34], radius: 3.0}
      - {center: [4.427, 49.556], radius: 3.0}
      - {center: [12.997, 20.144], radius: 3.0}
      - {center: [15.02, 17.929], radius: 3.0}
      - {center: [17.043, 15.713], radius: 3.0}
      - {center: [19.065, 13.498], radius: 3.0}
      - {center: [21.088, 11.282], radius: 3.0}
      - {center: [23.11, 9.066], radius: 3.0}
      - {center: [25.133, 6.851], radius: 3.0}
      - {center: [27.156, 4.635], radius: 3.0}
      - {center: [29.178, 2.42], radius: 3.0}
      - {center: [31.201, 0.204], radius: 3.0}
      - {center: [5.244, 28.638], radius: 3.0}
      - {center: [3.221, 30.853], radius: 3.0}
      - {center: [1.199, 33.069], radius: 3.0}
    oracle: {waypoints: [[32.188, 35.708], [30.75, 25.25], [27.5, 22.25], [25.875, 21.0], [19.75, 22.5], [16.5, 25.625], [13.5, 26.625], [11.25, 26.25], [10.0, 25.125], [7.0, 22.375], [6.5, 19.875], [7.904, 13.539]], planned_length: 48.0781, driven_length: 47.9349, optimal_time: 15.9783, step_limit: 96, oracle_steps: 59, min_clearance: 2.4857, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6969, average_visibility: 6.1802, dispersion: 3.8041, characteristic_dimension: 5.5113, tortuosity: 1.4622, trap_depth: 0.3472, score: 0.4187}
  - name: offset_walls-medium-012
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 83
    start: {position: [6.076, 5.463], heading: 0.38}
    target: {center: [36.528, 12.092], radius: 2.0}
    obstacles:
      - {center: [11.286, 19.237], radius: 3.0}
      - {center: [10.648, 22.169], radius: 3.0}
      - {center: [10.009, 25.1], radius: 3.0}
      - {center: [9.371, 28.031], radius: 3.0}
      - {center: [8.733, 30.963], radius: 3.0}
      - {center: [8.095, 33.894], radius: 3.0}
      - {center: [7.457, 36.825], radius: 3.0}
      - {center: [6.819, 39.757], radius: 3.0}
      - {center: [6.181, 42.688], radius: 3.0}
      - {center: [5.543, 45.619], radius: 3.0}
      - {center: [4.905, 48.551], radius: 3.0}
      - {center: [13.732, 8.0], radius: 3.0}
      - {center: [14.37, 5.069], radius: 3.0}
      - {center: [15.008, 2.138], radius: 3.0}
      - {center: [26.843, 11.237], radius: 3.0}
      - {center: [26.205, 14.168], radius: 3.0}
      - {center: [25.567, 17.1], radius: 3.0}
      - {center: [24.929, 20.031], radius: 3.0}
      - {center: [24.291, 22.962], radius: 3.0}
      - {center: [23.653, 25.894], radius: 3.0}
      - {center: [23.015, 28.825], radius: 3.0}
      - {center: [22.377, 31.756], radius: 3.0}
      - {center: [21.738, 34.688], radius: 3.0}
      - {center: [21.1, 37.619], radius: 3.0}
      - {center: [20.462, 40.55], radius: 3.0}
      - {center: [19.824, 43.482], radius: 3.0}
      - {center: [19.186, 46.413], radius: 3.0}
      - {center: [18.548, 49.344], radius: 3.0}
      - {center: [29.289, 0.0], radius: 3.0}
    oracle: {waypoints: [[6.076, 5.463], [8.75, 12.25], [10.375, 13.125], [14.5, 14.0], [16.0, 14.125], [19.625, 10.75], [23.5, 5.625], [25.625, 5.125], [29.625, 5.875], [31.125, 6.25], [36.528, 12.092]], planned_length: 41.9967, driven_length: 41.0435, optimal_time: 13.6812, step_limit: 83, oracle_steps: 52, min_clearance: 2.3407, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7111, average_visibility: 6.1646, dispersion: 4.0592, characteristic_dimension: 5.6775, tortuosity: 1.3476, trap_depth: 0.0513, score: 0.4047}
  - name: offset_walls-medium-013
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [12.628, 39.06], heading: -1.068}
    target: {center: [32.401, 12.152], radius: 2.0}
    obstacles:
      - {center: [29.595, 38.944], radius: 3.0}
      - {center: [32.012, 40.721], radius: 3.0}
      - {center: [34.43, 42.497], radius: 3.0}
      - {center: [36.847, 44.274], radius: 3.0}
      - {center: [39.265, 46.05], radius: 3.0}
      - {center: [41.682, 47.827], radius: 3.0}
      - {center: [44.1, 49.603], radius: 3.0}
      - {center: [20.328, 32.135], radius: 3.0}
      - {center: [17.911, 30.358], radius: 3.0}
      - {center: [15.493, 28.582], radius: 3.0}
      - {center: [13.076, 26.805], radius: 3.0}
      - {center: [10.658, 25.029], radius: 3.0}
      - {center: [8.241, 23.252], radius: 3.0}
      - {center: [5.823, 21.476], radius: 3.0}
      - {center: [3.406, 19.699], radius: 3.0}
      - {center: [0.988, 17.923], radius: 3.0}
      - {center: [26.308, 19.776], radius: 3.0}
      - {center: [28.725, 21.552], radius: 3.0}
      - {center: [31.143, 23.328], radius: 3.0}
      - {center: [33.56, 25.105], radius: 3.0}
      - {center: [35.977, 26.881], radius: 3.0}
      - {center: [38.395, 28.658], radius: 3.0}
      - {center: [40.812, 30.434], radius: 3.0}
      - {center: [43.23, 32.211], radius: 3.0}
      - {center: [45.647, 33.987], radius: 3.0}
      - {center: [48.065, 35.764], radius: 3.0}
      - {center: [17.041, 12.966], radius: 3.0}
      - {center: [14.623, 11.189], radius: 3.0}
      - {center: [12.206, 9.413], radius: 3.0}
      - {center: [9.788, 7.636], radius: 3.0}
      - {center: [7.371, 5.86], radius: 3.0}
      - {center: [4.953, 4.083], radius: 3.0}
      - {center: [2.536, 2.307], radius: 3.0}
      - {center: [0.118, 0.53], radius: 3.0}
    oracle: {waypoints: [[12.628, 39.06], [22.875, 38.125], [23.75, 37.25], [26.375, 33.625], [25.75, 27.375], [20.625, 23.0], [19.75, 19.875], [20.5, 18.0], [22.75, 15.0], [26.875, 12.125], [32.401, 12.152]], planned_length: 48.591, driven_length: 48.0579, optimal_time: 16.0193, step_limit: 97, oracle_steps: 60, min_clearance: 2.5543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7121, average_visibility: 6.2112, dispersion: 3.6735, characteristic_dimension: 5.6274, tortuosity: 1.4552, trap_depth: 0.4285, score: 0.4144}
  - name: offset_walls-medium-014
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [42.352, 7.278], heading: 2.902}
    target: {center: [14.555, 26.286], radius: 2.0}
    obstacles:
      - {center: [27.029, 2.036], radius: 3.0}
      - {center: [33.52, 11.529], radius: 3.0}
      - {center: [35.214, 14.005], radius: 3.0}
      - {center: [36.907, 16.482], radius: 3.0}
      - {center: [38.6, 18.958], radius: 3.0}
      - {center: [40.294, 21.434], radius: 3.0}
      - {center: [41.987, 23.911], radius: 3.0}
      - {center: [43.68, 26.387], radius: 3.0}
      - {center: [45.374, 28.864], radius: 3.0}
      - {center: [47.067, 31.34], radius: 3.0}
      - {center: [48.76, 33.817], radius: 3.0}
      - {center: [23.788, 21.212], radius: 3.0}
      - {center: [22.094, 18.736], radius: 3.0}
      - {center: [20.401, 16.26], radius: 3.0}
      - {center: [18.708, 13.783], radius: 3.0}
      - {center: [17.014, 11.307], radius: 3.0}
      - {center: [15.321, 8.83], radius: 3.0}
      - {center: [13.628, 6.354], radius: 3.0}
      - {center: [11.934, 3.878], radius: 3.0}
      - {center: [10.241, 1.401], radius: 3.0}
      - {center: [30.279, 30.705], radius: 3.0}
      - {center: [31.972, 33.182], radius: 3.0}
      - {center: [33.665, 35.658], radius: 3.0}
      - {center: [35.359, 38.135], radius: 3.0}
      - {center: [37.052, 40.611], radius: 3.0}
      - {center: [38.745, 43.087], radius: 3.0}
      - {center: [40.439, 45.564], radius: 3.0}
      - {center: [42.132, 48.04], radius: 3.0}
    oracle: {waypoints: [[42.352, 7.278], [33.125, 5.0], [30.875, 6.375], [27.375, 9.375], [29.125, 17.5], [30.0, 19.25], [30.25, 22.0], [29.625, 24.125], [28.25, 25.25], [24.375, 27.75], [14.555, 26.286]], planned_length: 48.3115, driven_length: 47.93, optimal_time: 15.9767, step_limit: 96, oracle_steps: 60, min_clearance: 2.4628, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5537, average_visibility: 6.1731, dispersion: 3.9179, characteristic_dimension: 5.6915, tortuosity: 1.4347, trap_depth: 0.4727, score: 0.4237}
  - name: offset_walls-medium-015
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [35.563, 26.588], heading: -2.289}
    target: {center: [9.422, 5.22], radius: 2.0}
    obstacles:
      - {center: [34.857, 8.937], radius: 3.0}
      - {center: [36.755, 6.614], radius: 3.0}
      - {center: [38.654, 4.292], radius: 3.0}
      - {center: [40.553, 1.969], radius: 3.0}
      - {center: [27.578, 17.841], radius: 3.0}
      - {center: [25.68, 20.163], radius: 3.0}
      - {center: [23.781, 22.486], radius: 3.0}
      - {center: [21.882, 24.809], radius: 3.0}
      - {center: [19.984, 27.132], radius: 3.0}
      - {center: [18.085, 29.454], radius: 3.0}
      - {center: [16.186, 31.777], radius: 3.0}
      - {center: [14.288, 34.1], radius: 3.0}
      - {center: [12.389, 36.423], radius: 3.0}
      - {center: [10.49, 38.745], radius: 3.0}
      - {center: [8.592, 41.068], radius: 3.0}
      - {center: [6.693, 43.391], radius: 3.0}
      - {center: [4.794, 45.713], radius: 3.0}
      - {center: [2.896, 48.036], radius: 3.0}
      - {center: [15.544, 11.232], radius: 3.0}
      - {center: [17.443, 8.91], radius: 3.0}
      - {center: [19.341, 6.587], radius: 3.0}
      - {center: [21.24, 4.264], radius: 3.0}
      - {center: [23.139, 1.941], radius: 3.0}
      - {center: [8.266, 20.136], radius: 3.0}
      - {center: [6.367, 22.459], radius: 3.0}
      - {center: [4.468, 24.782], radius: 3.0}
      - {center: [2.57, 27.104], radius: 3.0}
      - {center: [0.671, 29.427], radius: 3.0}
    oracle: {waypoints: [[35.563, 26.588], [33.625, 15.375], [30.375, 12.75], [28.375, 11.375], [22.0, 13.625], [19.0, 16.75], [15.875, 17.75], [14.0, 17.375], [11.0, 15.0], [9.125, 12.625], [9.422, 5.22]], planned_length: 48.5328, driven_length: 47.9917, optimal_time: 15.9972, step_limit: 96, oracle_steps: 59, min_clearance: 2.4084, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7188, average_visibility: 6.1966, dispersion: 3.6735, characteristic_dimension: 5.5558, tortuosity: 1.4375, trap_depth: 0.3836, score: 0.4132}
  - name: offset_walls-medium-016
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [36.827, 27.179], heading: -2.376}
    target: {center: [10.833, 9.311], radius: 2.0}
    obstacles:
      - {center: [30.131, 24.28], radius: 3.0}
      - {center: [31.83, 21.807], radius: 3.0}
      - {center: [33.53, 19.335], radius: 3.0}
      - {center: [35.229, 16.863], radius: 3.0}
      - {center: [36.928, 14.391], radius: 3.0}
      - {center: [38.628, 11.918], radius: 3.0}
      - {center: [40.327, 9.446], radius: 3.0}
      - {center: [42.027, 6.974], radius: 3.0}
      - {center: [43.726, 4.502], radius: 3.0}
      - {center: [45.426, 2.029], radius: 3.0}
      - {center: [23.616, 33.757], radius: 3.0}
      - {center: [21.917, 36.229], radius: 3.0}
      - {center: [20.218, 38.701], radius: 3.0}
      - {center: [18.518, 41.173], radius: 3.0}
      - {center: [16.819, 43.646], radius: 3.0}
      - {center: [15.119, 46.118], radius: 3.0}
      - {center: [13.42, 48.59], radius: 3.0}
      - {center: [26.936, 5.095], radius: 3.0}
      - {center: [28.636, 2.623], radius: 3.0}
      - {center: [30.335, 0.151], radius: 3.0}
      - {center: [20.422, 14.572], radius: 3.0}
      - {center: [18.722, 17.044], radius: 3.0}
      - {center: [17.023, 19.517], radius: 3.0}
      - {center: [15.324, 21.989], radius: 3.0}
      - {center: [13.624, 24.461], radius: 3.0}
      - {center: [11.925, 26.933], radius: 3.0}
      - {center: [10.225, 29.406], radius: 3.0}
      - {center: [8.526, 31.878], radius: 3.0}
      - {center: [6.827, 34.35], radius: 3.0}
      - {center: [5.127, 36.822], radius: 3.0}
      - {center: [3.428, 39.295], radius: 3.0}
      - {center: [1.728, 41.767], radius: 3.0}
      - {center: [0.029, 44.239], radius: 3.0}
    oracle: {waypoints: [[36.827, 27.179], [31.625, 30.625], [29.25, 30.625], [25.75, 28.25], [24.0, 26.5], [25.375, 18.75], [26.375, 17.25], [26.875, 13.75], [26.0, 11.5], [22.125, 8.75], [19.5, 8.125], [10.833, 9.311]], planned_length: 47.1407, driven_length: 46.9031, optimal_time: 15.6344, step_limit: 94, oracle_steps: 60, min_clearance: 2.4934, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6502, average_visibility: 6.1705, dispersion: 3.6737, characteristic_dimension: 5.6855, tortuosity: 1.4945, trap_depth: 0.375, score: 0.4182}
  - name: offset_walls-medium-017
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [25.239, 35.239], heading: -1.51}
    target: {center: [43.211, 6.17], radius: 2.0}
    obstacles:
      - {center: [29.537, 27.31], radius: 3.0}
      - {center: [32.088, 28.887], radius: 3.0}
      - {center: [34.64, 30.465], radius: 3.0}
      - {center: [37.192, 32.042], radius: 3.0}
      - {center: [39.744, 33.62], radius: 3.0}
      - {center: [42.295, 35.198], radius: 3.0}
      - {center: [44.847, 36.775], radius: 3.0}
      - {center: [47.399, 38.353], radius: 3.0}
      - {center: [49.95, 39.93], radius: 3.0}
      - {center: [19.755, 21.262], radius: 3.0}
      - {center: [17.204, 19.685], radius: 3.0}
      - {center: [14.652, 18.107], radius: 3.0}
      - {center: [12.1, 16.53], radius: 3.0}
      - {center: [9.548, 14.952], radius: 3.0}
      - {center: [6.997, 13.374], radius: 3.0}
      - {center: [4.445, 11.797], radius: 3.0}
      - {center: [1.893, 10.219], radius: 3.0}
      - {center: [48.544, 23.189], radius: 3.0}
      - {center: [38.762, 17.142], radius: 3.0}
      - {center: [36.211, 15.564], radius: 3.0}
      - {center: [33.659, 13.986], radius: 3.0}
      - {center: [31.107, 12.409], radius: 3.0}
      - {center: [28.555, 10.831], radius: 3.0}
      - {center: [26.004, 9.254], radius: 3.0}
      - {center: [23.452, 7.676], radius: 3.0}
      - {center: [20.9, 6.099], radius: 3.0}
      - {center: [18.349, 4.521], radius: 3.0}
      - {center: [15.797, 2.943], radius: 3.0}
      - {center: [13.245, 1.366], radius: 3.0}
    oracle: {waypoints: [[25.239, 35.239], [23.0, 27.0], [24.0, 25.375], [25.75, 22.5], [27.5, 21.125], [36.5, 23.25], [39.25, 23.625], [41.875, 22.875], [44.125, 19.375], [45.25, 17.5], [43.211, 6.17]], planned_length: 48.6496, driven_length: 47.5347, optimal_time: 15.8449, step_limit: 96, oracle_steps: 58, min_clearance: 2.6399, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5514, average_visibility: 6.1614, dispersion: 4.0306, characteristic_dimension: 5.6424, tortuosity: 1.4235, trap_depth: 0.2926, score: 0.4219}
  - name: offset_walls-medium-018
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [37.844, 22.895], heading: 2.944}
    target: {center: [6.109, 36.544], radius: 2.0}
    obstacles:
      - {center: [22.155, 14.716], radius: 3.0}
      - {center: [20.97, 11.96], radius: 3.0}
      - {center: [19.785, 9.204], radius: 3.0}
      - {center: [18.599, 6.448], radius: 3.0}
      - {center: [17.414, 3.692], radius: 3.0}
      - {center: [16.229, 0.937], radius: 3.0}
      - {center: [26.699, 25.281], radius: 3.0}
      - {center: [27.884, 28.036], radius: 3.0}
      - {center: [29.069, 30.792], radius: 3.0}
      - {center: [30.255, 33.548], radius: 3.0}
      - {center: [31.44, 36.304], radius: 3.0}
      - {center: [32.625, 39.06], radius: 3.0}
      - {center: [33.811, 41.816], radius: 3.0}
      - {center: [34.996, 44.572], radius: 3.0}
      - {center: [36.181, 47.328], radius: 3.0}
      - {center: [15.285, 32.911], radius: 3.0}
      - {center: [14.1, 30.155], radius: 3.0}
      - {center: [12.914, 27.399], radius: 3.0}
      - {center: [11.729, 24.643], radius: 3.0}
      - {center: [10.544, 21.887], radius: 3.0}
      - {center: [9.359, 19.131], radius: 3.0}
      - {center: [8.173, 16.375], radius: 3.0}
      - {center: [6.988, 13.619], radius: 3.0}
      - {center: [5.803, 10.864], radius: 3.0}
      - {center: [4.617, 8.108], radius: 3.0}
      - {center: [3.432, 5.352], radius: 3.0}
      - {center: [2.247, 2.596], radius: 3.0}
      - {center: [19.829, 43.475], radius: 3.0}
      - {center: [21.014, 46.231], radius: 3.0}
      - {center: [22.199, 48.987], radius: 3.0}
    oracle: {waypoints: [[37.844, 22.895], [27.375, 18.75], [25.625, 19.375], [21.75, 21.125], [20.25, 24.125], [21.625, 34.375], [20.625, 36.625], [19.25, 37.5], [15.125, 39.25], [13.0, 39.0], [6.109, 36.544]], planned_length: 49.0938, driven_length: 48.1056, optimal_time: 16.0352, step_limit: 97, oracle_steps: 57, min_clearance: 2.4859, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.675, average_visibility: 6.2205, dispersion: 3.5657, characteristic_dimension: 5.5017, tortuosity: 1.4211, trap_depth: 0.4288, score: 0.4123}
  - name: offset_walls-medium-019
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [6.185, 24.991], heading: 0.147}
    target: {center: [36.257, 35.524], radius: 2.0}
    obstacles:
      - {center: [10.096, 40.118], radius: 3.0}
      - {center: [9.104, 42.95], radius: 3.0}
      - {center: [8.113, 45.781], radius: 3.0}
      - {center: [7.121, 48.612], radius: 3.0}
      - {center: [13.898, 29.265], radius: 3.0}
      - {center: [14.89, 26.434], radius: 3.0}
      - {center: [15.881, 23.602], radius: 3.0}
      - {center: [16.873, 20.771], radius: 3.0}
      - {center: [17.865, 17.94], radius: 3.0}
      - {center: [18.857, 15.108], radius: 3.0}
      - {center: [19.848, 12.277], radius: 3.0}
      - {center: [20.84, 9.446], radius: 3.0}
      - {center: [21.832, 6.614], radius: 3.0}
      - {center: [22.824, 3.783], radius: 3.0}
      - {center: [23.815, 0.952], radius: 3.0}
      - {center: [27.465, 31.368], radius: 3.0}
      - {center: [26.473, 34.2], radius: 3.0}
      - {center: [25.482, 37.031], radius: 3.0}
      - {center: [24.49, 39.862], radius: 3.0}
      - {center: [23.498, 42.694], radius: 3.0}
      - {center: [22.506, 45.525], radius: 3.0}
      - {center: [21.515, 48.356], radius: 3.0}
      - {center: [31.267, 20.515], radius: 3.0}
      - {center: [32.259, 17.684], radius: 3.0}
      - {center: [33.25, 14.852], radius: 3.0}
      - {center: [34.242, 12.021], radius: 3.0}
      - {center: [35.234, 9.19], radius: 3.0}
      - {center: [36.226, 6.358], radius: 3.0}
      - {center: [37.218, 3.527], radius: 3.0}
      - {center: [38.209, 0.696], radius: 3.0}
    oracle: {waypoints: [[6.185, 24.991], [8.375, 32.75], [12.5, 34.875], [16.125, 35.375], [23.75, 26.0], [26.125, 25.0], [26.875, 25.0], [31.0, 26.5], [32.875, 27.75], [36.257, 35.524]], planned_length: 46.8934, driven_length: 46.2359, optimal_time: 15.412, step_limit: 93, oracle_steps: 59, min_clearance: 2.5165, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.583, average_visibility: 6.1592, dispersion: 3.8519, characteristic_dimension: 5.5162, tortuosity: 1.4717, trap_depth: 0.0004, score: 0.4161}
  - name: offset_walls-medium-020
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 98
    start: {position: [36.203, 8.751], heading: 2.381}
    target: {center: [18.474, 39.357], radius: 2.0}
    obstacles:
      - {center: [32.655, 17.61], radius: 3.0}
      - {center: [30.06, 16.106], radius: 3.0}
      - {center: [27.464, 14.603], radius: 3.0}
      - {center: [24.868, 13.099], radius: 3.0}
      - {center: [22.272, 11.595], radius: 3.0}
      - {center: [19.676, 10.091], radius: 3.0}
      - {center: [17.08, 8.588], radius: 3.0}
      - {center: [14.484, 7.084], radius: 3.0}
      - {center: [11.888, 5.58], radius: 3.0}
      - {center: [9.292, 4.076], radius: 3.0}
      - {center: [6.696, 2.573], radius: 3.0}
      - {center: [4.1, 1.069], radius: 3.0}
      - {center: [42.606, 23.374], radius: 3.0}
      - {center: [45.202, 24.878], radius: 3.0}
      - {center: [47.798, 26.382], radius: 3.0}
      - {center: [13.774, 22.274], radius: 3.0}
      - {center: [11.178, 20.77], radius: 3.0}
      - {center: [8.583, 19.267], radius: 3.0}
      - {center: [5.987, 17.763], radius: 3.0}
      - {center: [3.391, 16.259], radius: 3.0}
      - {center: [0.795, 14.756], radius: 3.0}
      - {center: [23.725, 28.039], radius: 3.0}
      - {center: [26.321, 29.542], radius: 3.0}
      - {center: [28.917, 31.046], radius: 3.0}
      - {center: [31.513, 32.55], radius: 3.0}
      - {center: [34.109, 34.054], radius: 3.0}
      - {center: [36.705, 35.557], radius: 3.0}
      - {center: [39.301, 37.061], radius: 3.0}
      - {center: [41.897, 38.565], radius: 3.0}
      - {center: [44.493, 40.069], radius: 3.0}
      - {center: [47.089, 41.572], radius: 3.0}
      - {center: [49.684, 43.076], radius: 3.0}
    oracle: {waypoints: [[36.203, 8.751], [39.25, 17.75], [37.25, 21.125], [35.125, 23.625], [26.75, 22.25], [24.375, 21.5], [21.625, 21.875], [19.875, 23.25], [17.75, 26.875], [17.25, 28.875], [18.474, 39.357]], planned_length: 49.5005, driven_length: 48.7994, optimal_time: 16.2665, step_limit: 98, oracle_steps: 62, min_clearance: 2.4402, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5355, average_visibility: 6.2322, dispersion: 3.52, characteristic_dimension: 5.5943, tortuosity: 1.3995, trap_depth: 0.1818, score: 0.4062}
  - name: offset_walls-medium-021
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 73
    start: {position: [25.028, 10.527], heading: 1.496}
    target: {center: [26.045, 40.581], radius: 2.0}
    obstacles:
      - {center: [12.602, 17.38], radius: 3.0}
      - {center: [9.603, 17.481], radius: 3.0}
      - {center: [6.605, 17.583], radius: 3.0}
      - {center: [3.607, 17.684], radius: 3.0}
      - {center: [0.608, 17.786], radius: 3.0}
      - {center: [30.092, 16.788], radius: 3.0}
      - {center: [33.09, 16.686], radius: 3.0}
      - {center: [36.088, 16.585], radius: 3.0}
      - {center: [39.086, 16.483], radius: 3.0}
      - {center: [42.085, 16.382], radius: 3.0}
      - {center: [45.083, 16.28], radius: 3.0}
      - {center: [48.081, 16.179], radius: 3.0}
      - {center: [27.05, 30.399], radius: 3.0}
      - {center: [24.052, 30.5], radius: 3.0}
      - {center: [21.054, 30.602], radius: 3.0}
      - {center: [18.055, 30.703], radius: 3.0}
      - {center: [15.057, 30.805], radius: 3.0}
      - {center: [12.059, 30.906], radius: 3.0}
      - {center: [9.061, 31.007], radius: 3.0}
      - {center: [6.062, 31.109], radius: 3.0}
      - {center: [3.064, 31.21], radius: 3.0}
      - {center: [0.066, 31.312], radius: 3.0}
      - {center: [38.544, 30.01], radius: 3.0}
      - {center: [41.542, 29.908], radius: 3.0}
      - {center: [44.54, 29.807], radius: 3.0}
      - {center: [47.538, 29.705], radius: 3.0}
    oracle: {waypoints: [[25.028, 10.527], [23.625, 17.5], [25.875, 21.75], [32.625, 27.0], [32.75, 28.75], [32.875, 32.5], [32.5, 34.0], [26.045, 40.581]], planned_length: 36.7439, driven_length: 36.0055, optimal_time: 12.0018, step_limit: 73, oracle_steps: 43, min_clearance: 2.6613, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7492, average_visibility: 6.3541, dispersion: 3.1351, characteristic_dimension: 5.508, tortuosity: 1.2219, trap_depth: 0.1832, score: 0.3728}
  - name: offset_walls-medium-022
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [33.928, 7.835], heading: 1.622}
    target: {center: [23.307, 39.425], radius: 2.0}
    obstacles:
      - {center: [19.486, 11.795], radius: 3.0}
      - {center: [16.643, 10.839], radius: 3.0}
      - {center: [13.799, 9.883], radius: 3.0}
      - {center: [10.955, 8.927], radius: 3.0}
      - {center: [8.112, 7.971], radius: 3.0}
      - {center: [5.268, 7.015], radius: 3.0}
      - {center: [2.425, 6.059], radius: 3.0}
      - {center: [30.387, 15.46], radius: 3.0}
      - {center: [33.23, 16.416], radius: 3.0}
      - {center: [36.074, 17.372], radius: 3.0}
      - {center: [38.917, 18.329], radius: 3.0}
      - {center: [41.761, 19.285], radius: 3.0}
      - {center: [44.604, 20.241], radius: 3.0}
      - {center: [47.448, 21.197], radius: 3.0}
      - {center: [28.454, 29.053], radius: 3.0}
      - {center: [25.61, 28.097], radius: 3.0}
      - {center: [22.767, 27.141], radius: 3.0}
      - {center: [19.923, 26.185], radius: 3.0}
      - {center: [17.079, 25.229], radius: 3.0}
      - {center: [14.236, 24.273], radius: 3.0}
      - {center: [11.392, 23.317], radius: 3.0}
      - {center: [8.549, 22.36], radius: 3.0}
      - {center: [5.705, 21.404], radius: 3.0}
      - {center: [2.862, 20.448], radius: 3.0}
      - {center: [0.018, 19.492], radius: 3.0}
      - {center: [39.354, 32.718], radius: 3.0}
      - {center: [42.198, 33.674], radius: 3.0}
      - {center: [45.041, 34.63], radius: 3.0}
      - {center: [47.885, 35.586], radius: 3.0}
    oracle: {waypoints: [[33.928, 7.835], [26.5, 10.25], [24.875, 13.875], [24.25, 17.625], [33.75, 25.25], [34.875, 28.0], [33.625, 31.75], [32.875, 33.875], [23.307, 39.425]], planned_length: 48.0053, driven_length: 47.7695, optimal_time: 15.9232, step_limit: 96, oracle_steps: 62, min_clearance: 2.6023, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.531, average_visibility: 6.1885, dispersion: 3.5876, characteristic_dimension: 5.5251, tortuosity: 1.4404, trap_depth: 0.0198, score: 0.4093}
  - name: offset_walls-medium-023
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [6.811, 18.028], heading: 0.035}
    target: {center: [37.353, 8.281], radius: 2.0}
    obstacles:
      - {center: [14.283, 14.881], radius: 3.0}
      - {center: [15.195, 17.739], radius: 3.0}
      - {center: [16.107, 20.597], radius: 3.0}
      - {center: [17.019, 23.455], radius: 3.0}
      - {center: [17.931, 26.313], radius: 3.0}
      - {center: [18.843, 29.171], radius: 3.0}
      - {center: [19.755, 32.029], radius: 3.0}
      - {center: [20.667, 34.887], radius: 3.0}
      - {center: [21.579, 37.745], radius: 3.0}
      - {center: [22.491, 40.603], radius: 3.0}
      - {center: [23.403, 43.461], radius: 3.0}
      - {center: [24.315, 46.319], radius: 3.0}
      - {center: [25.227, 49.177], radius: 3.0}
      - {center: [10.787, 3.925], radius: 3.0}
      - {center: [9.875, 1.067], radius: 3.0}
      - {center: [31.4, 24.114], radius: 3.0}
      - {center: [32.312, 26.972], radius: 3.0}
      - {center: [33.224, 29.83], radius: 3.0}
      - {center: [34.136, 32.688], radius: 3.0}
      - {center: [35.048, 35.546], radius: 3.0}
      - {center: [35.96, 38.404], radius: 3.0}
      - {center: [36.872, 41.262], radius: 3.0}
      - {center: [37.785, 44.12], radius: 3.0}
      - {center: [38.697, 46.978], radius: 3.0}
      - {center: [39.609, 49.836], radius: 3.0}
      - {center: [27.904, 13.159], radius: 3.0}
      - {center: [26.992, 10.301], radius: 3.0}
      - {center: [26.08, 7.443], radius: 3.0}
      - {center: [25.168, 4.585], radius: 3.0}
      - {center: [24.256, 1.726], radius: 3.0}
    oracle: {waypoints: [[6.811, 18.028], [8.875, 11.25], [13.0, 9.25], [16.875, 8.875], [22.875, 17.25], [24.0, 18.375], [26.375, 19.5], [27.5, 19.25], [31.5, 18.0], [33.875, 15.75], [37.353, 8.281]], planned_length: 46.9379, driven_length: 46.7942, optimal_time: 15.5981, step_limit: 94, oracle_steps: 60, min_clearance: 2.665, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.605, average_visibility: 6.167, dispersion: 3.7143, characteristic_dimension: 5.5367, tortuosity: 1.4641, trap_depth: 0.0109, score: 0.4117}
  - name: offset_walls-medium-024
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [8.014, 29.122], heading: -0.107}
    target: {center: [37.494, 36.881], radius: 2.0}
    obstacles:
      - {center: [12.586, 43.161], radius: 3.0}
      - {center: [11.823, 46.062], radius: 3.0}
      - {center: [11.059, 48.963], radius: 3.0}
      - {center: [15.513, 32.04], radius: 3.0}
      - {center: [16.277, 29.138], radius: 3.0}
      - {center: [17.04, 26.237], radius: 3.0}
      - {center: [17.804, 23.336], radius: 3.0}
      - {center: [18.567, 20.435], radius: 3.0}
      - {center: [19.331, 17.534], radius: 3.0}
      - {center: [20.094, 14.632], radius: 3.0}
      - {center: [20.858, 11.731], radius: 3.0}
      - {center: [21.622, 8.83], radius: 3.0}
      - {center: [22.385, 5.929], radius: 3.0}
      - {center: [23.149, 3.028], radius: 3.0}
      - {center: [23.912, 0.126], radius: 3.0}
      - {center: [29.205, 33.058], radius: 3.0}
      - {center: [28.441, 35.959], radius: 3.0}
      - {center: [27.678, 38.86], radius: 3.0}
      - {center: [26.914, 41.762], radius: 3.0}
      - {center: [26.151, 44.663], radius: 3.0}
      - {center: [25.387, 47.564], radius: 3.0}
      - {center: [32.132, 21.937], radius: 3.0}
      - {center: [32.895, 19.036], radius: 3.0}
      - {center: [33.659, 16.134], radius: 3.0}
      - {center: [34.422, 13.233], radius: 3.0}
      - {center: [35.186, 10.332], radius: 3.0}
      - {center: [35.95, 7.431], radius: 3.0}
      - {center: [36.713, 4.53], radius: 3.0}
      - {center: [37.477, 1.628], radius: 3.0}
    oracle: {waypoints: [[8.014, 29.122], [10.5, 36.25], [12.125, 37.125], [15.875, 38.125], [17.5, 38.25], [20.0, 36.75], [24.75, 28.25], [27.625, 26.75], [29.0, 27.0], [33.25, 28.125], [37.375, 33.625], [37.494, 36.881]], planned_length: 46.728, driven_length: 46.5041, optimal_time: 15.5014, step_limit: 94, oracle_steps: 60, min_clearance: 2.5358, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6961, average_visibility: 6.161, dispersion: 3.7553, characteristic_dimension: 5.5992, tortuosity: 1.5329, trap_depth: 0.0024, score: 0.4139}
  - name: offset_walls-medium-025
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [23.822, 43.994], heading: -0.714}
    target: {center: [35.169, 11.309], radius: 2.0}
    obstacles:
      - {center: [38.199, 39.761], radius: 3.0}
      - {center: [41.033, 40.745], radius: 3.0}
      - {center: [43.867, 41.729], radius: 3.0}
      - {center: [46.701, 42.713], radius: 3.0}
      - {center: [49.535, 43.697], radius: 3.0}
      - {center: [27.335, 35.99], radius: 3.0}
      - {center: [24.501, 35.006], radius: 3.0}
      - {center: [21.667, 34.022], radius: 3.0}
      - {center: [18.833, 33.038], radius: 3.0}
      - {center: [15.999, 32.054], radius: 3.0}
      - {center: [13.164, 31.07], radius: 3.0}
      - {center: [10.33, 30.087], radius: 3.0}
      - {center: [7.496, 29.103], radius: 3.0}
      - {center: [4.662, 28.119], radius: 3.0}
      - {center: [1.828, 27.135], radius: 3.0}
      - {center: [29.4, 22.416], radius: 3.0}
      - {center: [32.235, 23.4], radius: 3.0}
      - {center: [35.069, 24.384], radius: 3.0}
      - {center: [37.903, 25.368], radius: 3.0}
      - {center: [40.737, 26.352], radius: 3.0}
      - {center: [43.571, 27.336], radius: 3.0}
      - {center: [46.405, 28.32], radius: 3.0}
      - {center: [49.239, 29.303], radius: 3.0}
      - {center: [18.536, 18.645], radius: 3.0}
      - {center: [15.702, 17.661], radius: 3.0}
      - {center: [12.868, 16.677], radius: 3.0}
      - {center: [10.034, 15.693], radius: 3.0}
      - {center: [7.2, 14.71], radius: 3.0}
      - {center: [4.366, 13.726], radius: 3.0}
      - {center: [1.532, 12.742], radius: 3.0}
    oracle: {waypoints: [[23.822, 43.994], [31.5, 41.0], [33.0, 37.125], [33.375, 33.5], [24.125, 26.25], [23.0, 23.625], [24.125, 20.125], [24.875, 18.0], [33.125, 11.375], [35.169, 11.309]], planned_length: 49.2049, driven_length: 48.2548, optimal_time: 16.0849, step_limit: 97, oracle_steps: 60, min_clearance: 2.6819, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6858, average_visibility: 6.2255, dispersion: 3.5657, characteristic_dimension: 5.5202, tortuosity: 1.4222, trap_depth: 0.0024, score: 0.4015}
  - name: offset_walls-medium-026
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [24.977, 33.87], heading: -1.235}
    target: {center: [41.438, 7.97], radius: 2.0}
    obstacles:
      - {center: [29.188, 24.107], radius: 3.0}
      - {center: [31.72, 25.717], radius: 3.0}
      - {center: [34.252, 27.326], radius: 3.0}
      - {center: [36.784, 28.935], radius: 3.0}
      - {center: [39.316, 30.544], radius: 3.0}
      - {center: [41.848, 32.153], radius: 3.0}
      - {center: [44.38, 33.762], radius: 3.0}
      - {center: [46.912, 35.371], radius: 3.0}
      - {center: [49.444, 36.98], radius: 3.0}
      - {center: [19.483, 17.939], radius: 3.0}
      - {center: [16.951, 16.33], radius: 3.0}
      - {center: [14.419, 14.721], radius: 3.0}
      - {center: [11.887, 13.112], radius: 3.0}
      - {center: [9.355, 11.502], radius: 3.0}
      - {center: [6.823, 9.893], radius: 3.0}
      - {center: [4.291, 8.284], radius: 3.0}
      - {center: [1.759, 6.675], radius: 3.0}
      - {center: [48.245, 20.223], radius: 3.0}
      - {center: [38.539, 14.055], radius: 3.0}
      - {center: [36.008, 12.445], radius: 3.0}
      - {center: [33.476, 10.836], radius: 3.0}
      - {center: [30.944, 9.227], radius: 3.0}
      - {center: [28.412, 7.618], radius: 3.0}
      - {center: [25.88, 6.009], radius: 3.0}
      - {center: [23.348, 4.4], radius: 3.0}
      - {center: [20.816, 2.791], radius: 3.0}
      - {center: [18.284, 1.182], radius: 3.0}
    oracle: {waypoints: [[24.977, 33.87], [22.625, 24.125], [23.25, 22.75], [25.125, 19.75], [26.875, 18.0], [35.875, 19.875], [37.625, 20.5], [40.125, 20.375], [42.0, 19.25], [44.25, 15.875], [45.125, 14.375], [44.625, 11.75], [41.438, 7.97]], planned_length: 46.6983, driven_length: 45.7908, optimal_time: 15.2636, step_limit: 92, oracle_steps: 58, min_clearance: 2.362, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.1235, dispersion: 3.8617, characteristic_dimension: 5.6674, tortuosity: 1.5217, trap_depth: 0.1278, score: 0.4239}
  - name: offset_walls-medium-027
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [37.514, 6.988], heading: 1.806}
    target: {center: [34.775, 40.788], radius: 2.0}
    obstacles:
      - {center: [38.178, 16.52], radius: 3.0}
      - {center: [35.187, 16.278], radius: 3.0}
      - {center: [32.197, 16.036], radius: 3.0}
      - {center: [29.207, 15.793], radius: 3.0}
      - {center: [26.217, 15.551], radius: 3.0}
      - {center: [23.227, 15.309], radius: 3.0}
      - {center: [20.236, 15.066], radius: 3.0}
      - {center: [17.246, 14.824], radius: 3.0}
      - {center: [14.256, 14.582], radius: 3.0}
      - {center: [11.266, 14.34], radius: 3.0}
      - {center: [8.276, 14.097], radius: 3.0}
      - {center: [5.285, 13.855], radius: 3.0}
      - {center: [2.295, 13.613], radius: 3.0}
      - {center: [49.64, 17.449], radius: 3.0}
      - {center: [23.133, 28.845], radius: 3.0}
      - {center: [20.143, 28.603], radius: 3.0}
      - {center: [17.153, 28.361], radius: 3.0}
      - {center: [14.163, 28.119], radius: 3.0}
      - {center: [11.172, 27.876], radius: 3.0}
      - {center: [8.182, 27.634], radius: 3.0}
      - {center: [5.192, 27.392], radius: 3.0}
      - {center: [2.202, 27.149], radius: 3.0}
      - {center: [34.596, 29.774], radius: 3.0}
      - {center: [37.586, 30.016], radius: 3.0}
      - {center: [40.576, 30.259], radius: 3.0}
      - {center: [43.566, 30.501], radius: 3.0}
      - {center: [46.556, 30.743], radius: 3.0}
      - {center: [49.547, 30.985], radius: 3.0}
    oracle: {waypoints: [[37.514, 6.988], [44.125, 13.875], [43.875, 18.125], [43.625, 20.125], [38.375, 23.5], [33.375, 23.375], [30.75, 24.5], [29.125, 26.25], [28.75, 30.25], [28.625, 32.375], [34.775, 40.788]], planned_length: 48.8737, driven_length: 48.4393, optimal_time: 16.1464, step_limit: 97, oracle_steps: 61, min_clearance: 2.5313, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7158, average_visibility: 6.1901, dispersion: 3.6142, characteristic_dimension: 5.5354, tortuosity: 1.4412, trap_depth: 0.0752, score: 0.4055}
  - name: offset_walls-medium-028
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 83
    start: {position: [40.269, 13.27], heading: -3.008}
    target: {center: [10.014, 14.693], radius: 2.0}
    obstacles:
      - {center: [32.851, 1.685], radius: 3.0}
      - {center: [33.532, 16.169], radius: 3.0}
      - {center: [33.673, 19.166], radius: 3.0}
      - {center: [33.814, 22.163], radius: 3.0}
      - {center: [33.955, 25.159], radius: 3.0}
      - {center: [34.096, 28.156], radius: 3.0}
      - {center: [34.237, 31.153], radius: 3.0}
      - {center: [34.377, 34.15], radius: 3.0}
      - {center: [34.518, 37.146], radius: 3.0}
      - {center: [34.659, 40.143], radius: 3.0}
      - {center: [34.8, 43.14], radius: 3.0}
      - {center: [34.941, 46.136], radius: 3.0}
      - {center: [35.082, 49.133], radius: 3.0}
      - {center: [20.024, 16.304], radius: 3.0}
      - {center: [19.883, 13.307], radius: 3.0}
      - {center: [19.742, 10.311], radius: 3.0}
      - {center: [19.601, 7.314], radius: 3.0}
      - {center: [19.46, 4.317], radius: 3.0}
      - {center: [19.319, 1.321], radius: 3.0}
      - {center: [20.564, 27.791], radius: 3.0}
      - {center: [20.705, 30.788], radius: 3.0}
      - {center: [20.845, 33.785], radius: 3.0}
      - {center: [20.986, 36.781], radius: 3.0}
      - {center: [21.127, 39.778], radius: 3.0}
      - {center: [21.268, 42.775], radius: 3.0}
      - {center: [21.409, 45.771], radius: 3.0}
      - {center: [21.55, 48.768], radius: 3.0}
    oracle: {waypoints: [[40.269, 13.27], [35.25, 9.875], [31.875, 9.875], [29.25, 11.25], [26.25, 18.25], [25.375, 20.0], [23.375, 21.875], [21.25, 22.0], [18.0, 22.125], [16.25, 21.625], [10.014, 14.693]], planned_length: 41.2368, driven_length: 41.2915, optimal_time: 13.7638, step_limit: 83, oracle_steps: 49, min_clearance: 2.5671, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7399, average_visibility: 6.2872, dispersion: 3.5542, characteristic_dimension: 5.5124, tortuosity: 1.3615, trap_depth: 0.0017, score: 0.393}
  - name: offset_walls-medium-029
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [16.093, 7.574], heading: 0.75}
    target: {center: [40.228, 26.29], radius: 2.0}
    obstacles:
      - {center: [13.203, 22.343], radius: 3.0}
      - {center: [11.365, 24.714], radius: 3.0}
      - {center: [9.527, 27.085], radius: 3.0}
      - {center: [7.688, 29.455], radius: 3.0}
      - {center: [5.85, 31.826], radius: 3.0}
      - {center: [4.012, 34.197], radius: 3.0}
      - {center: [2.173, 36.568], radius: 3.0}
      - {center: [0.335, 38.938], radius: 3.0}
      - {center: [20.251, 13.256], radius: 3.0}
      - {center: [23.927, 8.514], radius: 3.0}
      - {center: [25.766, 6.143], radius: 3.0}
      - {center: [27.604, 3.773], radius: 3.0}
      - {center: [29.443, 1.402], radius: 3.0}
      - {center: [32.451, 19.553], radius: 3.0}
      - {center: [30.612, 21.923], radius: 3.0}
      - {center: [28.774, 24.294], radius: 3.0}
      - {center: [26.936, 26.665], radius: 3.0}
      - {center: [25.097, 29.036], radius: 3.0}
      - {center: [23.259, 31.406], radius: 3.0}
      - {center: [21.421, 33.777], radius: 3.0}
      - {center: [19.582, 36.148], radius: 3.0}
      - {center: [17.744, 38.518], radius: 3.0}
      - {center: [15.905, 40.889], radius: 3.0}
      - {center: [14.067, 43.26], radius: 3.0}
      - {center: [12.229, 45.631], radius: 3.0}
      - {center: [10.39, 48.001], radius: 3.0}
      - {center: [39.498, 10.465], radius: 3.0}
      - {center: [41.336, 8.094], radius: 3.0}
      - {center: [43.175, 5.723], radius: 3.0}
      - {center: [45.013, 3.353], radius: 3.0}
      - {center: [46.852, 0.982], radius: 3.0}
    oracle: {waypoints: [[16.093, 7.574], [13.75, 12.875], [14.125, 15.5], [15.625, 16.875], [19.25, 19.75], [25.25, 18.125], [29.25, 13.875], [32.125, 13.0], [34.25, 13.625], [37.5, 16.25], [40.125, 21.125], [40.228, 26.29]], planned_length: 47.2621, driven_length: 47.2507, optimal_time: 15.7502, step_limit: 95, oracle_steps: 60, min_clearance: 2.366, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7106, average_visibility: 6.1821, dispersion: 3.7382, characteristic_dimension: 5.5851, tortuosity: 1.5475, trap_depth: 1.2075, score: 0.4425}
  - name: offset_walls-medium-030
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [6.48, 11.964], heading: 0.379}
    target: {center: [35.046, 29.645], radius: 2.0}
    obstacles:
      - {center: [17.352, 16.22], radius: 3.0}
      - {center: [15.773, 18.77], radius: 3.0}
      - {center: [14.194, 21.321], radius: 3.0}
      - {center: [12.615, 23.872], radius: 3.0}
      - {center: [11.036, 26.423], radius: 3.0}
      - {center: [9.457, 28.974], radius: 3.0}
      - {center: [7.878, 31.525], radius: 3.0}
      - {center: [6.299, 34.076], radius: 3.0}
      - {center: [4.72, 36.626], radius: 3.0}
      - {center: [3.142, 39.177], radius: 3.0}
      - {center: [1.563, 41.728], radius: 3.0}
      - {center: [23.405, 6.441], radius: 3.0}
      - {center: [24.984, 3.89], radius: 3.0}
      - {center: [26.563, 1.339], radius: 3.0}
      - {center: [21.463, 35.229], radius: 3.0}
      - {center: [19.884, 37.78], radius: 3.0}
      - {center: [18.305, 40.331], radius: 3.0}
      - {center: [16.726, 42.881], radius: 3.0}
      - {center: [15.147, 45.432], radius: 3.0}
      - {center: [13.568, 47.983], radius: 3.0}
      - {center: [27.515, 25.451], radius: 3.0}
      - {center: [29.094, 22.9], radius: 3.0}
      - {center: [30.673, 20.349], radius: 3.0}
      - {center: [32.252, 17.798], radius: 3.0}
      - {center: [33.831, 15.247], radius: 3.0}
      - {center: [35.41, 12.696], radius: 3.0}
      - {center: [36.989, 10.145], radius: 3.0}
      - {center: [38.568, 7.594], radius: 3.0}
      - {center: [40.147, 5.044], radius: 3.0}
      - {center: [41.726, 2.493], radius: 3.0}
    oracle: {waypoints: [[6.48, 11.964], [17.625, 9.625], [19.125, 10.5], [22.5, 12.625], [23.625, 14.5], [22.0, 22.0], [21.125, 24.25], [21.375, 27.625], [22.5, 29.125], [25.375, 30.875], [27.375, 32.0], [35.046, 29.645]], planned_length: 48.3314, driven_length: 47.7855, optimal_time: 15.9285, step_limit: 96, oracle_steps: 58, min_clearance: 2.5163, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7165, average_visibility: 6.2087, dispersion: 3.641, characteristic_dimension: 5.6456, tortuosity: 1.4386, trap_depth: 0.2232, score: 0.4072}
  - name: offset_walls-medium-031
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [36.423, 26.439], heading: 2.38}
    target: {center: [6.412, 39.565], radius: 2.0}
    obstacles:
      - {center: [22.502, 18.302], radius: 3.0}
      - {center: [21.3, 15.554], radius: 3.0}
      - {center: [20.098, 12.805], radius: 3.0}
      - {center: [18.896, 10.056], radius: 3.0}
      - {center: [17.694, 7.308], radius: 3.0}
      - {center: [16.492, 4.559], radius: 3.0}
      - {center: [15.289, 1.811], radius: 3.0}
      - {center: [27.111, 28.838], radius: 3.0}
      - {center: [28.313, 31.587], radius: 3.0}
      - {center: [29.515, 34.336], radius: 3.0}
      - {center: [30.717, 37.084], radius: 3.0}
      - {center: [31.919, 39.833], radius: 3.0}
      - {center: [33.122, 42.581], radius: 3.0}
      - {center: [34.324, 45.33], radius: 3.0}
      - {center: [35.526, 48.079], radius: 3.0}
      - {center: [15.744, 36.539], radius: 3.0}
      - {center: [14.542, 33.79], radius: 3.0}
      - {center: [13.34, 31.042], radius: 3.0}
      - {center: [12.137, 28.293], radius: 3.0}
      - {center: [10.935, 25.544], radius: 3.0}
      - {center: [9.733, 22.796], radius: 3.0}
      - {center: [8.531, 20.047], radius: 3.0}
      - {center: [7.329, 17.299], radius: 3.0}
      - {center: [6.126, 14.55], radius: 3.0}
      - {center: [4.924, 11.801], radius: 3.0}
      - {center: [3.722, 9.053], radius: 3.0}
      - {center: [2.52, 6.304], radius: 3.0}
      - {center: [1.318, 3.556], radius: 3.0}
      - {center: [0.116, 0.807], radius: 3.0}
      - {center: [20.352, 47.075], radius: 3.0}
      - {center: [21.554, 49.824], radius: 3.0}
    oracle: {waypoints: [[36.423, 26.439], [27.875, 22.375], [24.125, 23.875], [22.0, 24.75], [20.75, 27.5], [22.125, 37.875], [21.0, 40.375], [19.5, 41.125], [15.875, 42.75], [14.25, 42.875], [6.412, 39.565]], planned_length: 47.8175, driven_length: 47.0519, optimal_time: 15.684, step_limit: 95, oracle_steps: 59, min_clearance: 2.5859, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7183, average_visibility: 6.1842, dispersion: 3.6891, characteristic_dimension: 5.5026, tortuosity: 1.4598, trap_depth: 0.1517, score: 0.4109}
  - name: offset_walls-medium-032
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [38.387, 24.245], heading: 2.125}
    target: {center: [7.698, 41.517], radius: 2.0}
    obstacles:
      - {center: [20.706, 18.946], radius: 3.0}
      - {center: [19.235, 16.331], radius: 3.0}
      - {center: [17.763, 13.717], radius: 3.0}
      - {center: [16.292, 11.103], radius: 3.0}
      - {center: [14.82, 8.488], radius: 3.0}
      - {center: [13.349, 5.874], radius: 3.0}
      - {center: [11.878, 3.259], radius: 3.0}
      - {center: [10.406, 0.645], radius: 3.0}
      - {center: [26.346, 28.968], radius: 3.0}
      - {center: [27.817, 31.582], radius: 3.0}
      - {center: [29.289, 34.196], radius: 3.0}
      - {center: [30.76, 36.811], radius: 3.0}
      - {center: [32.231, 39.425], radius: 3.0}
      - {center: [33.703, 42.04], radius: 3.0}
      - {center: [35.174, 44.654], radius: 3.0}
      - {center: [36.646, 47.268], radius: 3.0}
      - {center: [38.117, 49.883], radius: 3.0}
      - {center: [15.807, 37.767], radius: 3.0}
      - {center: [14.336, 35.153], radius: 3.0}
      - {center: [12.865, 32.539], radius: 3.0}
      - {center: [11.393, 29.924], radius: 3.0}
      - {center: [9.922, 27.31], radius: 3.0}
      - {center: [8.451, 24.695], radius: 3.0}
      - {center: [6.979, 22.081], radius: 3.0}
      - {center: [5.508, 19.467], radius: 3.0}
      - {center: [4.037, 16.852], radius: 3.0}
      - {center: [2.565, 14.238], radius: 3.0}
      - {center: [1.094, 11.623], radius: 3.0}
      - {center: [21.448, 47.789], radius: 3.0}
    oracle: {waypoints: [[38.387, 24.245], [25.75, 22.75], [22.25, 24.625], [20.625, 25.875], [21.5, 39.5], [21.375, 41.125], [20.0, 42.0], [16.125, 44.125], [13.5, 43.875], [7.698, 41.517]], planned_length: 48.9777, driven_length: 48.3526, optimal_time: 16.1175, step_limit: 97, oracle_steps: 62, min_clearance: 2.4711, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5112, average_visibility: 6.2079, dispersion: 3.6041, characteristic_dimension: 5.5773, tortuosity: 1.3908, trap_depth: 0.1768, score: 0.4086}
  - name: offset_walls-medium-033
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [44.262, 32.846], heading: -2.542}
    target: {center: [20.021, 12.658], radius: 2.0}
    obstacles:
      - {center: [37.027, 28.786], radius: 3.0}
      - {center: [38.947, 26.481], radius: 3.0}
      - {center: [40.867, 24.176], radius: 3.0}
      - {center: [42.787, 21.871], radius: 3.0}
      - {center: [44.707, 19.565], radius: 3.0}
      - {center: [46.627, 17.26], radius: 3.0}
      - {center: [48.547, 14.955], radius: 3.0}
      - {center: [29.668, 37.623], radius: 3.0}
      - {center: [27.748, 39.928], radius: 3.0}
      - {center: [25.828, 42.234], radius: 3.0}
      - {center: [23.908, 44.539], radius: 3.0}
      - {center: [21.989, 46.844], radius: 3.0}
      - {center: [20.069, 49.149], radius: 3.0}
      - {center: [35.613, 9.389], radius: 3.0}
      - {center: [37.533, 7.084], radius: 3.0}
      - {center: [39.453, 4.779], radius: 3.0}
      - {center: [41.373, 2.473], radius: 3.0}
      - {center: [43.293, 0.168], radius: 3.0}
      - {center: [28.254, 18.226], radius: 3.0}
      - {center: [26.334, 20.531], radius: 3.0}
      - {center: [24.414, 22.836], radius: 3.0}
      - {center: [22.494, 25.142], radius: 3.0}
      - {center: [20.574, 27.447], radius: 3.0}
      - {center: [18.654, 29.752], radius: 3.0}
      - {center: [16.735, 32.057], radius: 3.0}
      - {center: [14.815, 34.363], radius: 3.0}
      - {center: [12.895, 36.668], radius: 3.0}
      - {center: [10.975, 38.973], radius: 3.0}
      - {center: [9.055, 41.278], radius: 3.0}
      - {center: [7.135, 43.584], radius: 3.0}
      - {center: [5.215, 45.889], radius: 3.0}
      - {center: [3.296, 48.194], radius: 3.0}
    oracle: {waypoints: [[44.262, 32.846], [37.75, 35.25], [35.5, 35.0], [32.375, 32.375], [30.75, 30.5], [32.25, 23.375], [34.25, 20.75], [34.75, 18.5], [34.375, 16.0], [33.125, 14.875], [29.5, 11.75], [20.021, 12.658]], planned_length: 47.1721, driven_length: 46.5705, optimal_time: 15.5235, step_limit: 94, oracle_steps: 60, min_clearance: 2.4811, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7191, average_visibility: 6.1541, dispersion: 3.7684, characteristic_dimension: 5.5442, tortuosity: 1.4953, trap_depth: 0.2749, score: 0.4182}
  - name: offset_walls-medium-034
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [34.072, 11.921], heading: 2.799}
    target: {center: [8.348, 27.609], radius: 2.0}
    obstacles:
      - {center: [28.32, 17.504], radius: 3.0}
      - {center: [26.758, 14.943], radius: 3.0}
      - {center: [25.196, 12.382], radius: 3.0}
      - {center: [23.634, 9.82], radius: 3.0}
      - {center: [22.072, 7.259], radius: 3.0}
      - {center: [20.51, 4.698], radius: 3.0}
      - {center: [18.948, 2.137], radius: 3.0}
      - {center: [34.308, 27.323], radius: 3.0}
      - {center: [35.87, 29.884], radius: 3.0}
      - {center: [37.432, 32.445], radius: 3.0}
      - {center: [38.994, 35.007], radius: 3.0}
      - {center: [40.556, 37.568], radius: 3.0}
      - {center: [42.118, 40.129], radius: 3.0}
      - {center: [43.68, 42.69], radius: 3.0}
      - {center: [45.242, 45.252], radius: 3.0}
      - {center: [46.803, 47.813], radius: 3.0}
      - {center: [9.505, 12.581], radius: 3.0}
      - {center: [7.943, 10.019], radius: 3.0}
      - {center: [6.381, 7.458], radius: 3.0}
      - {center: [4.819, 4.897], radius: 3.0}
      - {center: [3.257, 2.335], radius: 3.0}
      - {center: [15.493, 22.399], radius: 3.0}
      - {center: [17.055, 24.96], radius: 3.0}
      - {center: [18.617, 27.521], radius: 3.0}
      - {center: [20.179, 30.083], radius: 3.0}
      - {center: [21.741, 32.644], radius: 3.0}
      - {center: [23.303, 35.205], radius: 3.0}
      - {center: [24.865, 37.767], radius: 3.0}
      - {center: [26.426, 40.328], radius: 3.0}
      - {center: [27.988, 42.889], radius: 3.0}
      - {center: [29.55, 45.45], radius: 3.0}
      - {center: [31.112, 48.012], radius: 3.0}
    oracle: {waypoints: [[34.072, 11.921], [34.625, 19.125], [33.5, 21.125], [29.375, 23.625], [23.875, 22.875], [19.5, 17.25], [16.75, 16.0], [14.75, 16.125], [11.25, 18.25], [8.375, 22.125], [8.348, 27.609]], planned_length: 46.4487, driven_length: 46.3299, optimal_time: 15.4433, step_limit: 93, oracle_steps: 59, min_clearance: 2.3768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7196, average_visibility: 6.145, dispersion: 3.7433, characteristic_dimension: 5.6312, tortuosity: 1.5416, trap_depth: 0.3922, score: 0.4227}
  - name: offset_walls-medium-035
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [41.866, 16.759], heading: 2.989}
    target: {center: [13.601, 34.824], radius: 2.0}
    obstacles:
      - {center: [24.673, 11.77], radius: 3.0}
      - {center: [23.057, 9.242], radius: 3.0}
      - {center: [21.442, 6.714], radius: 3.0}
      - {center: [19.826, 4.187], radius: 3.0}
      - {center: [18.21, 1.659], radius: 3.0}
      - {center: [30.866, 21.46], radius: 3.0}
      - {center: [32.481, 23.988], radius: 3.0}
      - {center: [34.097, 26.516], radius: 3.0}
      - {center: [35.713, 29.044], radius: 3.0}
      - {center: [37.328, 31.571], radius: 3.0}
      - {center: [38.944, 34.099], radius: 3.0}
      - {center: [40.559, 36.627], radius: 3.0}
      - {center: [42.175, 39.155], radius: 3.0}
      - {center: [43.79, 41.683], radius: 3.0}
      - {center: [45.406, 44.211], radius: 3.0}
      - {center: [47.022, 46.738], radius: 3.0}
      - {center: [48.637, 49.266], radius: 3.0}
      - {center: [20.837, 30.837], radius: 3.0}
      - {center: [19.221, 28.309], radius: 3.0}
      - {center: [17.606, 25.781], radius: 3.0}
      - {center: [15.99, 23.253], radius: 3.0}
      - {center: [14.375, 20.725], radius: 3.0}
      - {center: [12.759, 18.198], radius: 3.0}
      - {center: [11.143, 15.67], radius: 3.0}
      - {center: [9.528, 13.142], radius: 3.0}
      - {center: [7.912, 10.614], radius: 3.0}
      - {center: [6.297, 8.086], radius: 3.0}
      - {center: [4.681, 5.559], radius: 3.0}
      - {center: [3.066, 3.031], radius: 3.0}
      - {center: [1.45, 0.503], radius: 3.0}
      - {center: [27.03, 40.527], radius: 3.0}
      - {center: [28.646, 43.055], radius: 3.0}
      - {center: [30.261, 45.582], radius: 3.0}
      - {center: [31.877, 48.11], radius: 3.0}
    oracle: {waypoints: [[41.866, 16.759], [30.375, 15.0], [27.125, 17.0], [24.75, 19.25], [26.625, 28.0], [27.25, 29.625], [27.125, 32.5], [26.375, 34.125], [23.25, 36.125], [21.375, 37.25], [19.125, 37.125], [13.601, 34.824]], planned_length: 48.204, driven_length: 47.0006, optimal_time: 15.6669, step_limit: 95, oracle_steps: 57, min_clearance: 2.4676, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5177, average_visibility: 6.2067, dispersion: 3.5773, characteristic_dimension: 5.6702, tortuosity: 1.437, trap_depth: 0.2038, score: 0.411}
  - name: offset_walls-medium-036
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [23.66, 13.123], heading: 0.484}
    target: {center: [41.162, 39.075], radius: 2.0}
    obstacles:
      - {center: [18.288, 27.531], radius: 3.0}
      - {center: [15.8, 29.208], radius: 3.0}
      - {center: [13.313, 30.886], radius: 3.0}
      - {center: [10.826, 32.563], radius: 3.0}
      - {center: [8.339, 34.241], radius: 3.0}
      - {center: [5.851, 35.918], radius: 3.0}
      - {center: [3.364, 37.595], radius: 3.0}
      - {center: [0.877, 39.273], radius: 3.0}
      - {center: [27.822, 21.101], radius: 3.0}
      - {center: [30.309, 19.424], radius: 3.0}
      - {center: [32.796, 17.746], radius: 3.0}
      - {center: [35.284, 16.069], radius: 3.0}
      - {center: [37.771, 14.391], radius: 3.0}
      - {center: [40.258, 12.714], radius: 3.0}
      - {center: [42.745, 11.036], radius: 3.0}
      - {center: [45.233, 9.359], radius: 3.0}
      - {center: [47.72, 7.682], radius: 3.0}
      - {center: [37.443, 30.896], radius: 3.0}
      - {center: [34.956, 32.573], radius: 3.0}
      - {center: [32.469, 34.25], radius: 3.0}
      - {center: [29.981, 35.928], radius: 3.0}
      - {center: [27.494, 37.605], radius: 3.0}
      - {center: [25.007, 39.283], radius: 3.0}
      - {center: [22.52, 40.96], radius: 3.0}
      - {center: [20.032, 42.637], radius: 3.0}
      - {center: [17.545, 44.315], radius: 3.0}
      - {center: [15.058, 45.992], radius: 3.0}
      - {center: [12.571, 47.67], radius: 3.0}
      - {center: [10.084, 49.347], radius: 3.0}
      - {center: [46.977, 24.466], radius: 3.0}
      - {center: [49.465, 22.788], radius: 3.0}
    oracle: {waypoints: [[23.66, 13.123], [21.25, 21.625], [22.25, 23.125], [25.375, 27.125], [33.125, 26.0], [35.625, 24.625], [39.25, 24.625], [40.875, 25.75], [43.25, 29.25], [44.0, 31.375], [41.162, 39.075]], planned_length: 46.6911, driven_length: 45.9136, optimal_time: 15.3045, step_limit: 92, oracle_steps: 61, min_clearance: 2.5092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6101, average_visibility: 6.1465, dispersion: 3.8936, characteristic_dimension: 5.7065, tortuosity: 1.4916, trap_depth: 0.292, score: 0.422}
  - name: offset_walls-medium-037
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 100
    start: {position: [15.301, 8.554], heading: 0.733}
    target: {center: [37.694, 36.569], radius: 2.0}
    obstacles:
      - {center: [13.018, 25.105], radius: 3.0}
      - {center: [10.674, 26.979], radius: 3.0}
      - {center: [8.331, 28.852], radius: 3.0}
      - {center: [5.988, 30.725], radius: 3.0}
      - {center: [3.644, 32.598], radius: 3.0}
      - {center: [1.301, 34.471], radius: 3.0}
      - {center: [22.001, 17.925], radius: 3.0}
      - {center: [24.344, 16.052], radius: 3.0}
      - {center: [26.688, 14.179], radius: 3.0}
      - {center: [29.031, 12.306], radius: 3.0}
      - {center: [31.374, 10.433], radius: 3.0}
      - {center: [33.718, 8.56], radius: 3.0}
      - {center: [36.061, 6.687], radius: 3.0}
      - {center: [38.404, 4.813], radius: 3.0}
      - {center: [40.748, 2.94], radius: 3.0}
      - {center: [43.091, 1.067], radius: 3.0}
      - {center: [32.383, 26.91], radius: 3.0}
      - {center: [30.039, 28.783], radius: 3.0}
      - {center: [27.696, 30.656], radius: 3.0}
      - {center: [25.352, 32.529], radius: 3.0}
      - {center: [23.009, 34.402], radius: 3.0}
      - {center: [20.666, 36.275], radius: 3.0}
      - {center: [18.322, 38.148], radius: 3.0}
      - {center: [15.979, 40.021], radius: 3.0}
      - {center: [13.635, 41.894], radius: 3.0}
      - {center: [11.292, 43.768], radius: 3.0}
      - {center: [8.949, 45.641], radius: 3.0}
      - {center: [6.605, 47.514], radius: 3.0}
      - {center: [4.262, 49.387], radius: 3.0}
      - {center: [41.366, 19.729], radius: 3.0}
      - {center: [43.709, 17.856], radius: 3.0}
      - {center: [46.052, 15.983], radius: 3.0}
      - {center: [48.396, 14.11], radius: 3.0}
    oracle: {waypoints: [[15.301, 8.554], [15.875, 19.375], [18.25, 22.5], [20.0, 24.125], [28.0, 22.125], [28.75, 21.5], [31.25, 20.5], [34.125, 20.625], [35.375, 21.5], [35.75, 22.0], [36.0, 22.25], [38.25, 25.125], [38.875, 27.25], [37.694, 36.569]], planned_length: 49.7059, driven_length: 49.5953, optimal_time: 16.5318, step_limit: 100, oracle_steps: 60, min_clearance: 2.4751, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5307, average_visibility: 6.2392, dispersion: 3.46, characteristic_dimension: 5.5666, tortuosity: 1.3859, trap_depth: 0.262, score: 0.4061}
  - name: offset_walls-medium-038
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 97
    start: {position: [10.491, 17.075], heading: 0.703}
    target: {center: [31.328, 43.93], radius: 2.0}
    obstacles:
      - {center: [18.194, 24.84], radius: 3.0}
      - {center: [15.824, 26.679], radius: 3.0}
      - {center: [13.453, 28.518], radius: 3.0}
      - {center: [11.083, 30.357], radius: 3.0}
      - {center: [8.713, 32.196], radius: 3.0}
      - {center: [6.343, 34.035], radius: 3.0}
      - {center: [3.973, 35.874], radius: 3.0}
      - {center: [1.602, 37.713], radius: 3.0}
      - {center: [27.28, 17.791], radius: 3.0}
      - {center: [29.65, 15.952], radius: 3.0}
      - {center: [32.02, 14.113], radius: 3.0}
      - {center: [34.391, 12.274], radius: 3.0}
      - {center: [36.761, 10.435], radius: 3.0}
      - {center: [39.131, 8.596], radius: 3.0}
      - {center: [41.501, 6.757], radius: 3.0}
      - {center: [43.871, 4.918], radius: 3.0}
      - {center: [46.242, 3.079], radius: 3.0}
      - {center: [48.612, 1.24], radius: 3.0}
      - {center: [15.408, 44.088], radius: 3.0}
      - {center: [13.038, 45.927], radius: 3.0}
      - {center: [10.668, 47.766], radius: 3.0}
      - {center: [8.298, 49.605], radius: 3.0}
      - {center: [24.494, 37.039], radius: 3.0}
      - {center: [26.865, 35.2], radius: 3.0}
      - {center: [29.235, 33.361], radius: 3.0}
      - {center: [31.605, 31.522], radius: 3.0}
      - {center: [33.975, 29.683], radius: 3.0}
      - {center: [36.346, 27.844], radius: 3.0}
      - {center: [38.716, 26.005], radius: 3.0}
      - {center: [41.086, 24.166], radius: 3.0}
      - {center: [43.456, 22.327], radius: 3.0}
      - {center: [45.826, 20.488], radius: 3.0}
      - {center: [48.197, 18.649], radius: 3.0}
    oracle: {waypoints: [[10.491, 17.075], [20.5, 18.75], [21.75, 20.0], [24.625, 23.75], [23.125, 29.875], [18.875, 33.75], [18.0, 36.625], [18.375, 38.5], [20.75, 41.625], [24.625, 43.875], [31.328, 43.93]], planned_length: 48.7251, driven_length: 48.3948, optimal_time: 16.1316, step_limit: 97, oracle_steps: 59, min_clearance: 2.4131, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7328, average_visibility: 6.1976, dispersion: 3.9898, characteristic_dimension: 5.5847, tortuosity: 1.4335, trap_depth: 0.408, score: 0.4192}
  - name: offset_walls-medium-039
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [44.284, 22.484], heading: 2.449}
    target: {center: [13.15, 34.567], radius: 2.0}
    obstacles:
      - {center: [31.716, 14.441], radius: 3.0}
      - {center: [30.63, 11.644], radius: 3.0}
      - {center: [29.545, 8.848], radius: 3.0}
      - {center: [28.46, 6.051], radius: 3.0}
      - {center: [27.374, 3.254], radius: 3.0}
      - {center: [26.289, 0.457], radius: 3.0}
      - {center: [35.877, 25.162], radius: 3.0}
      - {center: [36.962, 27.959], radius: 3.0}
      - {center: [38.047, 30.756], radius: 3.0}
      - {center: [39.133, 33.552], radius: 3.0}
      - {center: [40.218, 36.349], radius: 3.0}
      - {center: [41.304, 39.146], radius: 3.0}
      - {center: [42.389, 41.943], radius: 3.0}
      - {center: [43.474, 44.739], radius: 3.0}
      - {center: [44.56, 47.536], radius: 3.0}
      - {center: [24.196, 32.377], radius: 3.0}
      - {center: [23.11, 29.58], radius: 3.0}
      - {center: [22.025, 26.783], radius: 3.0}
      - {center: [20.939, 23.987], radius: 3.0}
      - {center: [19.854, 21.19], radius: 3.0}
      - {center: [18.769, 18.393], radius: 3.0}
      - {center: [17.683, 15.596], radius: 3.0}
      - {center: [16.598, 12.8], radius: 3.0}
      - {center: [15.512, 10.003], radius: 3.0}
      - {center: [14.427, 7.206], radius: 3.0}
      - {center: [13.342, 4.409], radius: 3.0}
      - {center: [12.256, 1.612], radius: 3.0}
      - {center: [28.356, 43.098], radius: 3.0}
      - {center: [29.442, 45.895], radius: 3.0}
      - {center: [30.527, 48.691], radius: 3.0}
    oracle: {waypoints: [[44.284, 22.484], [37.0, 18.75], [35.25, 19.25], [31.625, 20.625], [29.625, 23.375], [30.625, 33.375], [29.625, 36.0], [27.75, 37.125], [23.5, 38.875], [21.125, 38.125], [13.15, 34.567]], planned_length: 48.1477, driven_length: 47.9307, optimal_time: 15.9769, step_limit: 96, oracle_steps: 59, min_clearance: 2.5405, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7448, average_visibility: 6.1962, dispersion: 3.6289, characteristic_dimension: 5.5025, tortuosity: 1.4417, trap_depth: 0.17, score: 0.4075}
  - name: offset_walls-medium-040
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [35.556, 10.104], heading: 1.998}
    target: {center: [12.387, 32.018], radius: 2.0}
    obstacles:
      - {center: [29.145, 16.99], radius: 3.0}
      - {center: [27.084, 14.811], radius: 3.0}
      - {center: [25.022, 12.631], radius: 3.0}
      - {center: [22.961, 10.452], radius: 3.0}
      - {center: [20.9, 8.272], radius: 3.0}
      - {center: [18.838, 6.093], radius: 3.0}
      - {center: [16.777, 3.913], radius: 3.0}
      - {center: [14.715, 1.733], radius: 3.0}
      - {center: [37.048, 25.345], radius: 3.0}
      - {center: [39.109, 27.525], radius: 3.0}
      - {center: [41.17, 29.704], radius: 3.0}
      - {center: [43.232, 31.884], radius: 3.0}
      - {center: [45.293, 34.063], radius: 3.0}
      - {center: [47.355, 36.243], radius: 3.0}
      - {center: [49.416, 38.423], radius: 3.0}
      - {center: [9.717, 16.096], radius: 3.0}
      - {center: [7.656, 13.916], radius: 3.0}
      - {center: [5.594, 11.737], radius: 3.0}
      - {center: [3.533, 9.557], radius: 3.0}
      - {center: [1.471, 7.377], radius: 3.0}
      - {center: [17.619, 24.451], radius: 3.0}
      - {center: [19.681, 26.63], radius: 3.0}
      - {center: [21.742, 28.81], radius: 3.0}
      - {center: [23.804, 30.989], radius: 3.0}
      - {center: [25.865, 33.169], radius: 3.0}
      - {center: [27.927, 35.348], radius: 3.0}
      - {center: [29.988, 37.528], radius: 3.0}
      - {center: [32.05, 39.707], radius: 3.0}
      - {center: [34.111, 41.887], radius: 3.0}
      - {center: [36.173, 44.066], radius: 3.0}
      - {center: [38.234, 46.246], radius: 3.0}
      - {center: [40.295, 48.426], radius: 3.0}
    oracle: {waypoints: [[35.556, 10.104], [35.375, 18.875], [34.125, 20.125], [30.75, 23.375], [23.75, 21.5], [21.0, 18.875], [18.5, 18.0], [16.125, 18.125], [14.875, 19.125], [11.5, 22.25], [11.125, 24.75], [12.387, 32.018]], planned_length: 47.4066, driven_length: 46.7531, optimal_time: 15.5844, step_limit: 94, oracle_steps: 59, min_clearance: 2.5519, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7126, average_visibility: 6.1618, dispersion: 3.6859, characteristic_dimension: 5.5049, tortuosity: 1.4865, trap_depth: 0.217, score: 0.4151}
  - name: offset_walls-medium-041
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [44.653, 29.419], heading: -1.954}
    target: {center: [24.687, 6.315], radius: 2.0}
    obstacles:
      - {center: [48.211, 14.848], radius: 3.0}
      - {center: [39.51, 22.367], radius: 3.0}
      - {center: [37.24, 24.328], radius: 3.0}
      - {center: [34.97, 26.29], radius: 3.0}
      - {center: [32.7, 28.252], radius: 3.0}
      - {center: [30.43, 30.213], radius: 3.0}
      - {center: [28.16, 32.175], radius: 3.0}
      - {center: [25.89, 34.136], radius: 3.0}
      - {center: [23.621, 36.098], radius: 3.0}
      - {center: [21.351, 38.06], radius: 3.0}
      - {center: [19.081, 40.021], radius: 3.0}
      - {center: [16.811, 41.983], radius: 3.0}
      - {center: [14.541, 43.944], radius: 3.0}
      - {center: [12.271, 45.906], radius: 3.0}
      - {center: [10.001, 47.867], radius: 3.0}
      - {center: [7.732, 49.829], radius: 3.0}
      - {center: [28.791, 13.787], radius: 3.0}
      - {center: [31.061, 11.826], radius: 3.0}
      - {center: [33.331, 9.864], radius: 3.0}
      - {center: [35.601, 7.903], radius: 3.0}
      - {center: [37.87, 5.941], radius: 3.0}
      - {center: [40.14, 3.979], radius: 3.0}
      - {center: [42.41, 2.018], radius: 3.0}
      - {center: [44.68, 0.056], radius: 3.0}
      - {center: [20.09, 21.307], radius: 3.0}
      - {center: [17.82, 23.268], radius: 3.0}
      - {center: [15.55, 25.23], radius: 3.0}
      - {center: [13.28, 27.191], radius: 3.0}
      - {center: [11.01, 29.153], radius: 3.0}
      - {center: [8.741, 31.114], radius: 3.0}
      - {center: [6.471, 33.076], radius: 3.0}
      - {center: [4.201, 35.038], radius: 3.0}
      - {center: [1.931, 36.999], radius: 3.0}
    oracle: {waypoints: [[44.653, 29.419], [45.875, 21.0], [44.875, 19.75], [41.375, 16.125], [33.75, 18.0], [31.75, 19.625], [29.5, 20.25], [26.5, 19.875], [24.0, 17.0], [22.5, 15.25], [22.375, 12.625], [24.687, 6.315]], planned_length: 46.3976, driven_length: 45.8934, optimal_time: 15.2978, step_limit: 92, oracle_steps: 59, min_clearance: 2.616, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6161, average_visibility: 6.0323, dispersion: 3.9786, characteristic_dimension: 5.5306, tortuosity: 1.5194, trap_depth: 0.162, score: 0.4279}
  - name: offset_walls-medium-042
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 93
    start: {position: [5.175, 21.804], heading: 0.437}
    target: {center: [34.531, 31.161], radius: 2.0}
    obstacles:
      - {center: [15.68, 23.224], radius: 3.0}
      - {center: [14.769, 26.082], radius: 3.0}
      - {center: [13.858, 28.94], radius: 3.0}
      - {center: [12.947, 31.798], radius: 3.0}
      - {center: [12.036, 34.657], radius: 3.0}
      - {center: [11.125, 37.515], radius: 3.0}
      - {center: [10.214, 40.373], radius: 3.0}
      - {center: [9.303, 43.232], radius: 3.0}
      - {center: [8.392, 46.09], radius: 3.0}
      - {center: [7.481, 48.948], radius: 3.0}
      - {center: [19.173, 12.267], radius: 3.0}
      - {center: [20.084, 9.408], radius: 3.0}
      - {center: [20.995, 6.55], radius: 3.0}
      - {center: [21.906, 3.692], radius: 3.0}
      - {center: [22.817, 0.833], radius: 3.0}
      - {center: [24.291, 40.662], radius: 3.0}
      - {center: [23.38, 43.52], radius: 3.0}
      - {center: [22.469, 46.379], radius: 3.0}
      - {center: [21.558, 49.237], radius: 3.0}
      - {center: [27.784, 29.705], radius: 3.0}
      - {center: [28.695, 26.847], radius: 3.0}
      - {center: [29.606, 23.989], radius: 3.0}
      - {center: [30.517, 21.13], radius: 3.0}
      - {center: [31.428, 18.272], radius: 3.0}
      - {center: [32.339, 15.414], radius: 3.0}
      - {center: [33.25, 12.555], radius: 3.0}
      - {center: [34.161, 9.697], radius: 3.0}
      - {center: [35.072, 6.839], radius: 3.0}
      - {center: [35.983, 3.98], radius: 3.0}
      - {center: [36.894, 1.122], radius: 3.0}
    oracle: {waypoints: [[5.175, 21.804], [14.25, 16.875], [16.0, 17.25], [19.75, 18.5], [22.125, 21.875], [21.375, 30.875], [22.5, 33.5], [23.625, 34.375], [28.0, 35.75], [29.875, 35.875], [32.5, 34.25], [34.531, 31.161]], planned_length: 46.7583, driven_length: 46.4275, optimal_time: 15.4758, step_limit: 93, oracle_steps: 57, min_clearance: 2.543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7021, average_visibility: 6.1494, dispersion: 3.7672, characteristic_dimension: 5.5379, tortuosity: 1.5176, trap_depth: 0.2705, score: 0.4205}
  - name: offset_walls-medium-043
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 95
    start: {position: [44.155, 21.69], heading: 2.959}
    target: {center: [13.358, 14.843], radius: 2.0}
    obstacles:
      - {center: [35.329, 20.468], radius: 3.0}
      - {center: [35.98, 17.539], radius: 3.0}
      - {center: [36.631, 14.611], radius: 3.0}
      - {center: [37.283, 11.682], radius: 3.0}
      - {center: [37.934, 8.754], radius: 3.0}
      - {center: [38.585, 5.825], radius: 3.0}
      - {center: [39.236, 2.897], radius: 3.0}
      - {center: [32.833, 31.693], radius: 3.0}
      - {center: [32.182, 34.622], radius: 3.0}
      - {center: [31.531, 37.55], radius: 3.0}
      - {center: [30.88, 40.479], radius: 3.0}
      - {center: [30.229, 43.407], radius: 3.0}
      - {center: [29.578, 46.336], radius: 3.0}
      - {center: [28.927, 49.264], radius: 3.0}
      - {center: [25.189, 3.871], radius: 3.0}
      - {center: [25.841, 0.943], radius: 3.0}
      - {center: [22.694, 15.097], radius: 3.0}
      - {center: [22.042, 18.026], radius: 3.0}
      - {center: [21.391, 20.954], radius: 3.0}
      - {center: [20.74, 23.883], radius: 3.0}
      - {center: [20.089, 26.811], radius: 3.0}
      - {center: [19.438, 29.74], radius: 3.0}
      - {center: [18.787, 32.668], radius: 3.0}
      - {center: [18.136, 35.597], radius: 3.0}
      - {center: [17.485, 38.525], radius: 3.0}
      - {center: [16.834, 41.454], radius: 3.0}
      - {center: [16.183, 44.382], radius: 3.0}
      - {center: [15.531, 47.311], radius: 3.0}
    oracle: {waypoints: [[44.155, 21.69], [37.5, 26.625], [35.25, 26.375], [31.25, 25.5], [28.375, 21.125], [29.125, 14.125], [28.125, 11.5], [26.25, 10.0], [21.75, 9.0], [19.375, 9.5], [13.358, 14.843]], planned_length: 47.2126, driven_length: 47.1849, optimal_time: 15.7283, step_limit: 95, oracle_steps: 58, min_clearance: 2.3885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7118, average_visibility: 6.1618, dispersion: 3.8105, characteristic_dimension: 5.6654, tortuosity: 1.4965, trap_depth: 0.1522, score: 0.4145}
  - name: offset_walls-medium-044
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 98
    start: {position: [38.715, 10.523], heading: 1.829}
    target: {center: [23.589, 42.519], radius: 2.0}
    obstacles:
      - {center: [22.628, 14.825], radius: 3.0}
      - {center: [19.916, 13.543], radius: 3.0}
      - {center: [17.204, 12.261], radius: 3.0}
      - {center: [14.492, 10.978], radius: 3.0}
      - {center: [11.78, 9.696], radius: 3.0}
      - {center: [9.067, 8.414], radius: 3.0}
      - {center: [6.355, 7.132], radius: 3.0}
      - {center: [3.643, 5.85], radius: 3.0}
      - {center: [0.931, 4.568], radius: 3.0}
      - {center: [33.025, 19.74], radius: 3.0}
      - {center: [35.738, 21.022], radius: 3.0}
      - {center: [38.45, 22.304], radius: 3.0}
      - {center: [41.162, 23.586], radius: 3.0}
      - {center: [43.874, 24.868], radius: 3.0}
      - {center: [46.586, 26.15], radius: 3.0}
      - {center: [49.299, 27.433], radius: 3.0}
      - {center: [29.516, 33.013], radius: 3.0}
      - {center: [26.804, 31.731], radius: 3.0}
      - {center: [24.091, 30.449], radius: 3.0}
      - {center: [21.379, 29.167], radius: 3.0}
      - {center: [18.667, 27.885], radius: 3.0}
      - {center: [15.955, 26.602], radius: 3.0}
      - {center: [13.243, 25.32], radius: 3.0}
      - {center: [10.53, 24.038], radius: 3.0}
      - {center: [7.818, 22.756], radius: 3.0}
      - {center: [5.106, 21.474], radius: 3.0}
      - {center: [2.394, 20.192], radius: 3.0}
      - {center: [39.913, 37.928], radius: 3.0}
      - {center: [42.625, 39.21], radius: 3.0}
      - {center: [45.337, 40.492], radius: 3.0}
      - {center: [48.049, 41.774], radius: 3.0}
    oracle: {waypoints: [[38.715, 10.523], [29.5, 14.25], [27.5, 18.0], [27.25, 22.75], [35.0, 29.5], [36.0, 32.375], [35.375, 34.125], [33.625, 37.875], [25.125, 42.625], [23.589, 42.519]], planned_length: 49.5414, driven_length: 48.8955, optimal_time: 16.2985, step_limit: 98, oracle_steps: 61, min_clearance: 2.5093, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.609, average_visibility: 6.2391, dispersion: 3.44, characteristic_dimension: 5.513, tortuosity: 1.3998, trap_depth: 0.1444, score: 0.4025}
  - name: offset_walls-medium-045
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 92
    start: {position: [9.123, 10.136], heading: 0.24}
    target: {center: [31.719, 31.715], radius: 2.0}
    obstacles:
      - {center: [16.805, 14.772], radius: 3.0}
      - {center: [14.733, 16.941], radius: 3.0}
      - {center: [12.661, 19.111], radius: 3.0}
      - {center: [10.589, 21.281], radius: 3.0}
      - {center: [8.517, 23.45], radius: 3.0}
      - {center: [6.445, 25.62], radius: 3.0}
      - {center: [4.373, 27.79], radius: 3.0}
      - {center: [2.301, 29.959], radius: 3.0}
      - {center: [0.229, 32.129], radius: 3.0}
      - {center: [24.747, 6.455], radius: 3.0}
      - {center: [26.819, 4.285], radius: 3.0}
      - {center: [28.891, 2.116], radius: 3.0}
      - {center: [16.899, 34.22], radius: 3.0}
      - {center: [14.827, 36.39], radius: 3.0}
      - {center: [12.755, 38.559], radius: 3.0}
      - {center: [10.683, 40.729], radius: 3.0}
      - {center: [8.611, 42.899], radius: 3.0}
      - {center: [6.54, 45.068], radius: 3.0}
      - {center: [4.468, 47.238], radius: 3.0}
      - {center: [2.396, 49.408], radius: 3.0}
      - {center: [24.841, 25.903], radius: 3.0}
      - {center: [26.913, 23.734], radius: 3.0}
      - {center: [28.985, 21.564], radius: 3.0}
      - {center: [31.057, 19.395], radius: 3.0}
      - {center: [33.129, 17.225], radius: 3.0}
      - {center: [35.201, 15.055], radius: 3.0}
      - {center: [37.273, 12.886], radius: 3.0}
      - {center: [39.345, 10.716], radius: 3.0}
      - {center: [41.417, 8.547], radius: 3.0}
      - {center: [43.488, 6.377], radius: 3.0}
      - {center: [45.56, 4.207], radius: 3.0}
      - {center: [47.632, 2.038], radius: 3.0}
    oracle: {waypoints: [[9.123, 10.136], [18.0, 8.375], [19.25, 9.125], [23.0, 12.75], [21.75, 19.75], [19.125, 22.75], [18.25, 25.875], [19.0, 28.25], [23.125, 32.25], [31.719, 31.715]], planned_length: 46.9128, driven_length: 45.9697, optimal_time: 15.3232, step_limit: 92, oracle_steps: 59, min_clearance: 2.4107, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7415, average_visibility: 6.1374, dispersion: 3.672, characteristic_dimension: 5.5029, tortuosity: 1.5015, trap_depth: 0.4222, score: 0.4205}
  - name: offset_walls-medium-046
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 91
    start: {position: [25.416, 30.06], heading: -1.721}
    target: {center: [6.65, 6.473], radius: 2.0}
    obstacles:
      - {center: [30.019, 16.248], radius: 3.0}
      - {center: [32.367, 14.38], radius: 3.0}
      - {center: [34.714, 12.512], radius: 3.0}
      - {center: [37.062, 10.644], radius: 3.0}
      - {center: [39.41, 8.777], radius: 3.0}
      - {center: [41.757, 6.909], radius: 3.0}
      - {center: [44.105, 5.041], radius: 3.0}
      - {center: [46.452, 3.173], radius: 3.0}
      - {center: [48.8, 1.306], radius: 3.0}
      - {center: [21.02, 23.407], radius: 3.0}
      - {center: [18.672, 25.275], radius: 3.0}
      - {center: [16.324, 27.143], radius: 3.0}
      - {center: [13.977, 29.011], radius: 3.0}
      - {center: [11.629, 30.879], radius: 3.0}
      - {center: [9.281, 32.746], radius: 3.0}
      - {center: [6.934, 34.614], radius: 3.0}
      - {center: [4.586, 36.482], radius: 3.0}
      - {center: [2.238, 38.35], radius: 3.0}
      - {center: [10.658, 14.4], radius: 3.0}
      - {center: [13.006, 12.532], radius: 3.0}
      - {center: [15.354, 10.664], radius: 3.0}
      - {center: [17.701, 8.796], radius: 3.0}
      - {center: [20.049, 6.928], radius: 3.0}
      - {center: [22.397, 5.061], radius: 3.0}
      - {center: [24.744, 3.193], radius: 3.0}
      - {center: [27.092, 1.325], radius: 3.0}
      - {center: [1.659, 21.559], radius: 3.0}
    oracle: {waypoints: [[25.416, 30.06], [27.625, 23.375], [26.875, 21.5], [24.0, 18.0], [22.125, 17.0], [15.75, 18.5], [13.75, 20.125], [10.625, 21.0], [8.0, 20.25], [6.875, 18.875], [4.25, 15.5], [4.375, 12.625], [6.65, 6.473]], planned_length: 46.3048, driven_length: 45.4717, optimal_time: 15.1572, step_limit: 91, oracle_steps: 57, min_clearance: 2.488, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7338, average_visibility: 6.0531, dispersion: 4.0642, characteristic_dimension: 5.5682, tortuosity: 1.5362, trap_depth: 0.3857, score: 0.4316}
  - name: offset_walls-medium-047
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [36.149, 11.533], heading: 2.504}
    target: {center: [19.049, 38.84], radius: 2.0}
    obstacles:
      - {center: [19.466, 13.691], radius: 3.0}
      - {center: [16.923, 12.099], radius: 3.0}
      - {center: [14.381, 10.507], radius: 3.0}
      - {center: [11.838, 8.915], radius: 3.0}
      - {center: [9.295, 7.323], radius: 3.0}
      - {center: [6.753, 5.731], radius: 3.0}
      - {center: [4.21, 4.139], radius: 3.0}
      - {center: [1.667, 2.546], radius: 3.0}
      - {center: [29.213, 19.795], radius: 3.0}
      - {center: [31.756, 21.387], radius: 3.0}
      - {center: [34.298, 22.979], radius: 3.0}
      - {center: [36.841, 24.571], radius: 3.0}
      - {center: [39.383, 26.163], radius: 3.0}
      - {center: [41.926, 27.755], radius: 3.0}
      - {center: [44.469, 29.348], radius: 3.0}
      - {center: [47.011, 30.94], radius: 3.0}
      - {center: [49.554, 32.532], radius: 3.0}
      - {center: [24.167, 32.563], radius: 3.0}
      - {center: [21.624, 30.971], radius: 3.0}
      - {center: [19.082, 29.379], radius: 3.0}
      - {center: [16.539, 27.787], radius: 3.0}
      - {center: [13.996, 26.195], radius: 3.0}
      - {center: [11.454, 24.603], radius: 3.0}
      - {center: [8.911, 23.011], radius: 3.0}
      - {center: [6.369, 21.418], radius: 3.0}
      - {center: [3.826, 19.826], radius: 3.0}
      - {center: [1.283, 18.234], radius: 3.0}
      - {center: [33.914, 38.667], radius: 3.0}
      - {center: [36.457, 40.259], radius: 3.0}
      - {center: [38.999, 41.851], radius: 3.0}
      - {center: [41.542, 43.443], radius: 3.0}
      - {center: [44.085, 45.035], radius: 3.0}
      - {center: [46.627, 46.627], radius: 3.0}
      - {center: [49.17, 48.219], radius: 3.0}
    oracle: {waypoints: [[36.149, 11.533], [26.0, 14.125], [23.375, 18.25], [23.625, 24.125], [29.625, 29.0], [30.625, 31.75], [30.0, 34.125], [27.375, 38.25], [22.125, 38.875], [19.049, 38.84]], planned_length: 47.61, driven_length: 46.7548, optimal_time: 15.5849, step_limit: 94, oracle_steps: 58, min_clearance: 2.3827, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7409, average_visibility: 6.1684, dispersion: 3.6458, characteristic_dimension: 5.653, tortuosity: 1.4777, trap_depth: 0.1984, score: 0.4099}
  - name: offset_walls-medium-048
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 94
    start: {position: [36.564, 39.962], heading: -2.209}
    target: {center: [17.736, 15.692], radius: 2.0}
    obstacles:
      - {center: [43.167, 26.297], radius: 3.0}
      - {center: [45.538, 24.458], radius: 3.0}
      - {center: [47.908, 22.619], radius: 3.0}
      - {center: [34.081, 33.346], radius: 3.0}
      - {center: [29.34, 37.023], radius: 3.0}
      - {center: [26.97, 38.862], radius: 3.0}
      - {center: [24.599, 40.701], radius: 3.0}
      - {center: [22.229, 42.54], radius: 3.0}
      - {center: [19.859, 44.379], radius: 3.0}
      - {center: [17.488, 46.218], radius: 3.0}
      - {center: [15.118, 48.056], radius: 3.0}
      - {center: [12.747, 49.895], radius: 3.0}
      - {center: [23.831, 24.211], radius: 3.0}
      - {center: [26.201, 22.373], radius: 3.0}
      - {center: [28.571, 20.534], radius: 3.0}
      - {center: [30.942, 18.695], radius: 3.0}
      - {center: [33.312, 16.856], radius: 3.0}
      - {center: [35.682, 15.017], radius: 3.0}
      - {center: [38.053, 13.178], radius: 3.0}
      - {center: [40.423, 11.34], radius: 3.0}
      - {center: [42.794, 9.501], radius: 3.0}
      - {center: [45.164, 7.662], radius: 3.0}
      - {center: [47.534, 5.823], radius: 3.0}
      - {center: [49.905, 3.984], radius: 3.0}
      - {center: [14.744, 31.26], radius: 3.0}
      - {center: [12.374, 33.099], radius: 3.0}
      - {center: [10.003, 34.938], radius: 3.0}
      - {center: [7.633, 36.777], radius: 3.0}
      - {center: [5.263, 38.616], radius: 3.0}
      - {center: [2.892, 40.455], radius: 3.0}
      - {center: [0.522, 42.293], radius: 3.0}
    oracle: {waypoints: [[36.564, 39.962], [40.125, 35.75], [40.625, 33.375], [40.5, 32.25], [37.625, 28.625], [35.5, 27.0], [27.75, 29.375], [26.25, 30.25], [23.625, 30.75], [21.375, 30.25], [18.75, 27.0], [17.25, 24.125], [17.736, 15.692]], planned_length: 47.0632, driven_length: 46.8972, optimal_time: 15.6324, step_limit: 94, oracle_steps: 61, min_clearance: 2.6451, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6523, average_visibility: 6.1807, dispersion: 3.6947, characteristic_dimension: 5.5861, tortuosity: 1.5322, trap_depth: 1.2841, score: 0.4442}
  - name: offset_walls-medium-049
    dim: 2
    family: offset_walls
    tier: medium
    step_limit: 96
    start: {position: [9.059, 17.179], heading: -0.225}
    target: {center: [42.553, 14.314], radius: 2.0}
    obstacles:
      - {center: [19.672, 15.549], radius: 3.0}
      - {center: [19.928, 18.538], radius: 3.0}
      - {center: [20.184, 21.527], radius: 3.0}
      - {center: [20.44, 24.516], radius: 3.0}
      - {center: [20.695, 27.505], radius: 3.0}
      - {center: [20.951, 30.494], radius: 3.0}
      - {center: [21.207, 33.483], radius: 3.0}
      - {center: [21.463, 36.472], radius: 3.0}
      - {center: [21.718, 39.461], radius: 3.0}
      - {center: [21.974, 42.45], radius: 3.0}
      - {center: [22.23, 45.44], radius: 3.0}
      - {center: [22.486, 48.429], radius: 3.0}
      - {center: [18.692, 4.091], radius: 3.0}
      - {center: [18.436, 1.102], radius: 3.0}
      - {center: [34.317, 28.347], radius: 3.0}
      - {center: [34.572, 31.336], radius: 3.0}
      - {center: [34.828, 34.325], radius: 3.0}
      - {center: [35.084, 37.314], radius: 3.0}
      - {center: [35.34, 40.303], radius: 3.0}
      - {center: [35.595, 43.292], radius: 3.0}
      - {center: [35.851, 46.281], radius: 3.0}
      - {center: [36.107, 49.27], radius: 3.0}
      - {center: [33.336, 16.889], radius: 3.0}
      - {center: [33.081, 13.9], radius: 3.0}
      - {center: [32.825, 10.911], radius: 3.0}
      - {center: [32.569, 7.922], radius: 3.0}
      - {center: [32.313, 4.932], radius: 3.0}
      - {center: [32.058, 1.943], radius: 3.0}
    oracle: {waypoints: [[9.059, 17.179], [16.125, 10.125], [20.25, 9.75], [22.375, 9.625], [24.0, 10.625], [26.75, 16.625], [27.375, 19.5], [29.0, 21.75], [31.125, 22.875], [32.75, 22.75], [36.875, 22.375], [42.625, 15.625], [42.553, 14.314]], planned_length: 48.8372, driven_length: 47.655, optimal_time: 15.885, step_limit: 96, oracle_steps: 58, min_clearance: 2.405, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7162, average_visibility: 6.2162, dispersion: 3.6041, characteristic_dimension: 5.5392, tortuosity: 1.4528, trap_depth: 0.0081, score: 0.4039}
