layouts:
  - name: wall_gap-hard-000
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 65
    start: {position: [33.434, 6.248], heading: 1.307}
    target: {center: [28.469, 39.599], radius: 2.0}
    obstacles:
      - {center: [22.029, 21.406], radius: 3.0}
      - {center: [19.062, 20.964], radius: 3.0}
      - {center: [16.094, 20.523], radius: 3.0}
      - {center: [13.127, 20.081], radius: 3.0}
      - {center: [10.16, 19.639], radius: 3.0}
      - {center: [7.192, 19.198], radius: 3.0}
      - {center: [4.225, 18.756], radius: 3.0}
      - {center: [1.258, 18.314], radius: 3.0}
      - {center: [37.855, 23.762], radius: 3.0}
      - {center: [40.822, 24.204], radius: 3.0}
      - {center: [43.789, 24.645], radius: 3.0}
      - {center: [46.757, 25.087], radius: 3.0}
      - {center: [49.724, 25.529], radius: 3.0}
    oracle: {waypoints: [[33.434, 6.248], [28.469, 39.599]], planned_length: 33.7185, driven_length: 32.2473, optimal_time: 10.7491, step_limit: 65, oracle_steps: 33, min_clearance: 3.7896, buffer: 1.0}
    metrics: {closest_obstacle: 3.952, average_visibility: 6.9051, dispersion: 1.25, characteristic_dimension: 10.3083, tortuosity: 1.0, score: 0.2119}
  - name: wall_gap-hard-001
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 67
    start: {position: [10.175, 39.093], heading: -0.276}
    target: {center: [44.531, 31.675], radius: 2.0}
    obstacles:
      - {center: [27.846, 43.6], radius: 3.0}
      - {center: [28.479, 46.533], radius: 3.0}
      - {center: [29.112, 49.465], radius: 3.0}
      - {center: [24.469, 27.961], radius: 3.0}
      - {center: [23.836, 25.028], radius: 3.0}
      - {center: [23.203, 22.096], radius: 3.0}
      - {center: [22.57, 19.164], radius: 3.0}
      - {center: [21.937, 16.231], radius: 3.0}
      - {center: [21.304, 13.299], radius: 3.0}
      - {center: [20.67, 10.366], radius: 3.0}
      - {center: [20.037, 7.434], radius: 3.0}
      - {center: [19.404, 4.501], radius: 3.0}
      - {center: [18.771, 1.569], radius: 3.0}
    oracle: {waypoints: [[10.175, 39.093], [44.531, 31.675]], planned_length: 35.1477, driven_length: 33.4966, optimal_time: 11.1655, step_limit: 67, oracle_steps: 34, min_clearance: 4.8065, buffer: 1.0}
    metrics: {closest_obstacle: 4.8654, average_visibility: 6.9212, dispersion: 1.4366, characteristic_dimension: 10.4732, tortuosity: 1.0, score: 0.1799}
  - name: wall_gap-hard-002
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 99
    start: {position: [42.643, 15.401], heading: 2.535}
    target: {center: [26.933, 44.877], radius: 2.0}
    obstacles:
      - {center: [13.942, 20.029], radius: 3.0}
      - {center: [11.294, 18.618], radius: 3.0}
      - {center: [8.647, 17.207], radius: 3.0}
      - {center: [6.0, 15.796], radius: 3.0}
      - {center: [3.352, 14.385], radius: 3.0}
      - {center: [0.705, 12.974], radius: 3.0}
      - {center: [23.649, 25.203], radius: 3.0}
      - {center: [26.296, 26.614], radius: 3.0}
      - {center: [28.944, 28.025], radius: 3.0}
      - {center: [31.591, 29.436], radius: 3.0}
      - {center: [34.239, 30.847], radius: 3.0}
      - {center: [36.886, 32.258], radius: 3.0}
      - {center: [39.534, 33.669], radius: 3.0}
      - {center: [42.181, 35.08], radius: 3.0}
      - {center: [44.829, 36.491], radius: 3.0}
      - {center: [47.476, 37.902], radius: 3.0}
    oracle: {waypoints: [[42.643, 15.401], [21.875, 20.375], [20.375, 21.375], [19.125, 22.625], [18.625, 24.625], [18.625, 26.625], [26.933, 44.877]], planned_length: 49.0413, driven_length: 49.0675, optimal_time: 16.3558, step_limit: 99, oracle_steps: 50, min_clearance: 2.22, buffer: 0.5}
    metrics: {closest_obstacle: 2.0021, average_visibility: 6.5558, dispersion: 1.6566, characteristic_dimension: 5.0467, tortuosity: 1.4683, score: 0.4624}
  - name: wall_gap-hard-003
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 96
    start: {position: [9.867, 23.681], heading: 0.57}
    target: {center: [43.554, 34.482], radius: 2.0}
    obstacles:
      - {center: [20.507, 49.4], radius: 3.0}
      - {center: [23.713, 39.401], radius: 3.0}
      - {center: [24.629, 36.545], radius: 3.0}
      - {center: [25.545, 33.688], radius: 3.0}
      - {center: [26.46, 30.831], radius: 3.0}
      - {center: [27.376, 27.974], radius: 3.0}
      - {center: [28.292, 25.118], radius: 3.0}
      - {center: [29.208, 22.261], radius: 3.0}
      - {center: [30.124, 19.404], radius: 3.0}
      - {center: [31.04, 16.547], radius: 3.0}
      - {center: [31.956, 13.691], radius: 3.0}
      - {center: [32.872, 10.834], radius: 3.0}
      - {center: [33.788, 7.977], radius: 3.0}
      - {center: [34.704, 5.12], radius: 3.0}
      - {center: [35.62, 2.264], radius: 3.0}
    oracle: {waypoints: [[9.867, 23.681], [19.875, 42.875], [22.125, 44.375], [24.125, 44.625], [26.625, 43.625], [43.554, 34.482]], planned_length: 48.299, driven_length: 47.8237, optimal_time: 15.9412, step_limit: 96, oracle_steps: 49, min_clearance: 1.7452, buffer: 0.5}
    metrics: {closest_obstacle: 2.0035, average_visibility: 6.5459, dispersion: 1.6615, characteristic_dimension: 4.5282, tortuosity: 1.3653, score: 0.4619}
  - name: wall_gap-hard-004
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 134
    start: {position: [5.424, 10.443], heading: 0.334}
    target: {center: [40.213, 19.683], radius: 2.0}
    obstacles:
      - {center: [14.632, 46.168], radius: 3.0}
      - {center: [13.862, 49.067], radius: 3.0}
      - {center: [17.328, 36.02], radius: 3.0}
      - {center: [18.098, 33.12], radius: 3.0}
      - {center: [18.868, 30.221], radius: 3.0}
      - {center: [19.638, 27.321], radius: 3.0}
      - {center: [20.408, 24.422], radius: 3.0}
      - {center: [21.178, 21.522], radius: 3.0}
      - {center: [21.948, 18.623], radius: 3.0}
      - {center: [22.718, 15.723], radius: 3.0}
      - {center: [23.488, 12.824], radius: 3.0}
      - {center: [24.258, 9.924], radius: 3.0}
      - {center: [25.028, 7.025], radius: 3.0}
      - {center: [25.798, 4.126], radius: 3.0}
      - {center: [26.569, 1.226], radius: 3.0}
    oracle: {waypoints: [[5.424, 10.443], [12.625, 38.125], [13.875, 39.875], [15.625, 40.875], [18.125, 41.125], [20.125, 40.375], [40.213, 19.683]], planned_length: 66.2569, driven_length: 66.5263, optimal_time: 22.1754, step_limit: 134, oracle_steps: 69, min_clearance: 1.8192, buffer: 0.5}
    metrics: {closest_obstacle: 2.0015, average_visibility: 6.5863, dispersion: 1.5655, characteristic_dimension: 4.5728, tortuosity: 1.8407, score: 0.4955}
  - name: wall_gap-hard-005
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 67
    start: {position: [11.779, 14.423], heading: 0.2}
    target: {center: [43.017, 29.915], radius: 2.0}
    obstacles:
      - {center: [21.597, 29.713], radius: 3.0}
      - {center: [20.264, 32.401], radius: 3.0}
      - {center: [18.931, 35.089], radius: 3.0}
      - {center: [17.598, 37.776], radius: 3.0}
      - {center: [16.266, 40.464], radius: 3.0}
      - {center: [14.933, 43.152], radius: 3.0}
      - {center: [13.6, 45.839], radius: 3.0}
      - {center: [12.267, 48.527], radius: 3.0}
      - {center: [28.706, 15.379], radius: 3.0}
      - {center: [30.038, 12.691], radius: 3.0}
      - {center: [31.371, 10.004], radius: 3.0}
      - {center: [32.704, 7.316], radius: 3.0}
      - {center: [34.037, 4.629], radius: 3.0}
      - {center: [35.37, 1.941], radius: 3.0}
    oracle: {waypoints: [[11.779, 14.423], [43.017, 29.915]], planned_length: 34.8685, driven_length: 33.4062, optimal_time: 11.1354, step_limit: 67, oracle_steps: 34, min_clearance: 3.4918, buffer: 1.0}
    metrics: {closest_obstacle: 3.6649, average_visibility: 6.8951, dispersion: 1.1773, characteristic_dimension: 10.063, tortuosity: 1.0, score: 0.2253}
  - name: wall_gap-hard-006
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [44.067, 30.989], heading: -2.214}
    target: {center: [18.66, 11.616], radius: 2.0}
    obstacles:
      - {center: [38.341, 15.448], radius: 3.0}
      - {center: [40.16, 13.063], radius: 3.0}
      - {center: [41.979, 10.677], radius: 3.0}
      - {center: [43.798, 8.291], radius: 3.0}
      - {center: [45.617, 5.906], radius: 3.0}
      - {center: [47.437, 3.52], radius: 3.0}
      - {center: [49.256, 1.135], radius: 3.0}
      - {center: [28.639, 28.171], radius: 3.0}
      - {center: [26.82, 30.557], radius: 3.0}
      - {center: [25.001, 32.942], radius: 3.0}
      - {center: [23.182, 35.328], radius: 3.0}
      - {center: [21.363, 37.713], radius: 3.0}
      - {center: [19.544, 40.099], radius: 3.0}
      - {center: [17.725, 42.485], radius: 3.0}
      - {center: [15.906, 44.87], radius: 3.0}
      - {center: [14.087, 47.256], radius: 3.0}
      - {center: [12.268, 49.641], radius: 3.0}
    oracle: {waypoints: [[44.067, 30.989], [18.66, 11.616]], planned_length: 31.9504, driven_length: 30.3924, optimal_time: 10.1308, step_limit: 61, oracle_steps: 31, min_clearance: 4.2113, buffer: 1.0}
    metrics: {closest_obstacle: 4.1138, average_visibility: 6.904, dispersion: 1.4419, characteristic_dimension: 10.2556, tortuosity: 1.0, score: 0.2118}
  - name: wall_gap-hard-007
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [10.201, 30.053], heading: -0.499}
    target: {center: [32.043, 7.366], radius: 2.0}
    obstacles:
      - {center: [29.243, 24.396], radius: 3.0}
      - {center: [31.404, 26.476], radius: 3.0}
      - {center: [33.566, 28.557], radius: 3.0}
      - {center: [35.727, 30.638], radius: 3.0}
      - {center: [37.888, 32.718], radius: 3.0}
      - {center: [40.049, 34.799], radius: 3.0}
      - {center: [42.21, 36.88], radius: 3.0}
      - {center: [44.372, 38.96], radius: 3.0}
      - {center: [46.533, 41.041], radius: 3.0}
      - {center: [48.694, 43.122], radius: 3.0}
      - {center: [17.717, 13.299], radius: 3.0}
      - {center: [15.556, 11.218], radius: 3.0}
      - {center: [13.395, 9.137], radius: 3.0}
      - {center: [11.233, 7.056], radius: 3.0}
      - {center: [9.072, 4.976], radius: 3.0}
      - {center: [6.911, 2.895], radius: 3.0}
      - {center: [4.75, 0.814], radius: 3.0}
    oracle: {waypoints: [[10.201, 30.053], [32.043, 7.366]], planned_length: 31.4924, driven_length: 30.3651, optimal_time: 10.1217, step_limit: 61, oracle_steps: 31, min_clearance: 3.3308, buffer: 1.0}
    metrics: {closest_obstacle: 3.2056, average_visibility: 6.8558, dispersion: 1.1024, characteristic_dimension: 10.0062, tortuosity: 1.0, score: 0.2423}
  - name: wall_gap-hard-008
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 118
    start: {position: [16.717, 19.127], heading: 1.122}
    target: {center: [38.121, 44.902], radius: 2.0}
    obstacles:
      - {center: [3.695, 48.366], radius: 3.0}
      - {center: [11.773, 41.658], radius: 3.0}
      - {center: [14.081, 39.741], radius: 3.0}
      - {center: [16.389, 37.825], radius: 3.0}
      - {center: [18.697, 35.908], radius: 3.0}
      - {center: [21.005, 33.992], radius: 3.0}
      - {center: [23.313, 32.075], radius: 3.0}
      - {center: [25.621, 30.159], radius: 3.0}
      - {center: [27.929, 28.242], radius: 3.0}
      - {center: [30.237, 26.325], radius: 3.0}
      - {center: [32.545, 24.409], radius: 3.0}
      - {center: [34.853, 22.492], radius: 3.0}
      - {center: [37.161, 20.576], radius: 3.0}
      - {center: [39.469, 18.659], radius: 3.0}
      - {center: [41.777, 16.743], radius: 3.0}
      - {center: [44.085, 14.826], radius: 3.0}
      - {center: [46.393, 12.91], radius: 3.0}
      - {center: [48.701, 10.993], radius: 3.0}
    oracle: {waypoints: [[16.717, 19.127], [6.875, 40.125], [6.625, 42.625], [7.625, 44.625], [9.125, 46.125], [11.875, 46.875], [38.121, 44.902]], planned_length: 59.2305, driven_length: 58.9226, optimal_time: 19.6409, step_limit: 118, oracle_steps: 61, min_clearance: 1.8632, buffer: 0.5}
    metrics: {closest_obstacle: 2.0066, average_visibility: 6.2157, dispersion: 2.479, characteristic_dimension: 4.5348, tortuosity: 1.7679, score: 0.5249}
  - name: wall_gap-hard-009
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 124
    start: {position: [21.831, 6.043], heading: 1.625}
    target: {center: [16.78, 38.314], radius: 2.0}
    obstacles:
      - {center: [37.987, 27.98], radius: 3.0}
      - {center: [35.023, 27.516], radius: 3.0}
      - {center: [32.059, 27.052], radius: 3.0}
      - {center: [29.095, 26.588], radius: 3.0}
      - {center: [26.131, 26.125], radius: 3.0}
      - {center: [23.167, 25.661], radius: 3.0}
      - {center: [20.203, 25.197], radius: 3.0}
      - {center: [17.239, 24.733], radius: 3.0}
      - {center: [14.275, 24.269], radius: 3.0}
      - {center: [11.311, 23.805], radius: 3.0}
      - {center: [8.347, 23.342], radius: 3.0}
      - {center: [5.383, 22.878], radius: 3.0}
      - {center: [2.42, 22.414], radius: 3.0}
      - {center: [48.36, 29.603], radius: 3.0}
    oracle: {waypoints: [[21.831, 6.043], [42.125, 24.875], [43.125, 27.125], [42.875, 29.625], [41.625, 31.625], [30.625, 38.375], [16.78, 38.314]], planned_length: 61.7698, driven_length: 61.5741, optimal_time: 20.5247, step_limit: 124, oracle_steps: 64, min_clearance: 1.8268, buffer: 0.5}
    metrics: {closest_obstacle: 2.0104, average_visibility: 6.6143, dispersion: 1.3494, characteristic_dimension: 4.5979, tortuosity: 1.8911, score: 0.4914}
  - name: wall_gap-hard-010
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [5.151, 36.671], heading: 0.133}
    target: {center: [36.927, 36.19], radius: 2.0}
    obstacles:
      - {center: [22.436, 44.715], radius: 3.0}
      - {center: [22.482, 47.714], radius: 3.0}
      - {center: [22.194, 28.717], radius: 3.0}
      - {center: [22.149, 25.717], radius: 3.0}
      - {center: [22.104, 22.717], radius: 3.0}
      - {center: [22.058, 19.718], radius: 3.0}
      - {center: [22.013, 16.718], radius: 3.0}
      - {center: [21.968, 13.718], radius: 3.0}
      - {center: [21.922, 10.719], radius: 3.0}
      - {center: [21.877, 7.719], radius: 3.0}
      - {center: [21.832, 4.719], radius: 3.0}
      - {center: [21.786, 1.72], radius: 3.0}
    oracle: {waypoints: [[5.151, 36.671], [36.927, 36.19]], planned_length: 31.7796, driven_length: 30.4802, optimal_time: 10.1601, step_limit: 61, oracle_steps: 31, min_clearance: 4.8151, buffer: 1.0}
    metrics: {closest_obstacle: 4.6952, average_visibility: 6.9115, dispersion: 1.5194, characteristic_dimension: 10.0033, tortuosity: 1.0, score: 0.197}
  - name: wall_gap-hard-011
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 100
    start: {position: [38.279, 34.376], heading: -2.386}
    target: {center: [5.493, 22.315], radius: 2.0}
    obstacles:
      - {center: [16.63, 38.874], radius: 3.0}
      - {center: [17.666, 36.058], radius: 3.0}
      - {center: [18.702, 33.243], radius: 3.0}
      - {center: [19.738, 30.427], radius: 3.0}
      - {center: [20.774, 27.611], radius: 3.0}
      - {center: [21.809, 24.796], radius: 3.0}
      - {center: [22.845, 21.98], radius: 3.0}
      - {center: [23.881, 19.165], radius: 3.0}
      - {center: [24.917, 16.349], radius: 3.0}
      - {center: [25.952, 13.534], radius: 3.0}
      - {center: [26.988, 10.718], radius: 3.0}
      - {center: [28.024, 7.903], radius: 3.0}
      - {center: [29.06, 5.087], radius: 3.0}
      - {center: [30.095, 2.272], radius: 3.0}
      - {center: [13.005, 48.728], radius: 3.0}
    oracle: {waypoints: [[38.279, 34.376], [17.875, 43.875], [15.125, 43.875], [13.125, 42.625], [5.375, 31.125], [5.493, 22.315]], planned_length: 50.2937, driven_length: 49.9472, optimal_time: 16.6491, step_limit: 100, oracle_steps: 53, min_clearance: 1.7709, buffer: 0.5}
    metrics: {closest_obstacle: 2.002, average_visibility: 6.54, dispersion: 2.0, characteristic_dimension: 4.5076, tortuosity: 1.4397, score: 0.4786}
  - name: wall_gap-hard-012
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 92
    start: {position: [29.505, 8.637], heading: 1.331}
    target: {center: [32.469, 43.963], radius: 2.0}
    obstacles:
      - {center: [10.649, 29.248], radius: 3.0}
      - {center: [7.659, 29.499], radius: 3.0}
      - {center: [4.67, 29.75], radius: 3.0}
      - {center: [1.68, 30.001], radius: 3.0}
      - {center: [21.61, 28.329], radius: 3.0}
      - {center: [24.6, 28.078], radius: 3.0}
      - {center: [27.589, 27.827], radius: 3.0}
      - {center: [30.579, 27.576], radius: 3.0}
      - {center: [33.568, 27.325], radius: 3.0}
      - {center: [36.558, 27.074], radius: 3.0}
      - {center: [39.547, 26.824], radius: 3.0}
      - {center: [42.537, 26.573], radius: 3.0}
      - {center: [45.526, 26.322], radius: 3.0}
      - {center: [48.516, 26.071], radius: 3.0}
    oracle: {waypoints: [[29.505, 8.637], [16.875, 26.125], [16.375, 28.625], [17.125, 30.875], [22.625, 36.625], [32.469, 43.963]], planned_length: 46.7281, driven_length: 45.9482, optimal_time: 15.3161, step_limit: 92, oracle_steps: 48, min_clearance: 2.2359, buffer: 0.5}
    metrics: {closest_obstacle: 2.0009, average_visibility: 6.5915, dispersion: 1.617, characteristic_dimension: 5.0327, tortuosity: 1.3181, score: 0.4452}
  - name: wall_gap-hard-013
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 131
    start: {position: [14.674, 13.01], heading: 1.148}
    target: {center: [37.474, 38.639], radius: 2.0}
    obstacles:
      - {center: [1.822, 47.054], radius: 3.0}
      - {center: [9.667, 40.075], radius: 3.0}
      - {center: [11.909, 38.081], radius: 3.0}
      - {center: [14.15, 36.087], radius: 3.0}
      - {center: [16.391, 34.093], radius: 3.0}
      - {center: [18.633, 32.099], radius: 3.0}
      - {center: [20.874, 30.105], radius: 3.0}
      - {center: [23.116, 28.111], radius: 3.0}
      - {center: [25.357, 26.117], radius: 3.0}
      - {center: [27.598, 24.123], radius: 3.0}
      - {center: [29.84, 22.129], radius: 3.0}
      - {center: [32.081, 20.135], radius: 3.0}
      - {center: [34.323, 18.141], radius: 3.0}
      - {center: [36.564, 16.147], radius: 3.0}
      - {center: [38.805, 14.153], radius: 3.0}
      - {center: [41.047, 12.159], radius: 3.0}
      - {center: [43.288, 10.165], radius: 3.0}
      - {center: [45.53, 8.171], radius: 3.0}
      - {center: [47.771, 6.177], radius: 3.0}
    oracle: {waypoints: [[14.674, 13.01], [4.625, 39.125], [4.625, 41.375], [5.625, 43.125], [7.125, 44.625], [9.125, 45.125], [10.875, 45.125], [37.474, 38.639]], planned_length: 65.5585, driven_length: 65.0583, optimal_time: 21.6861, step_limit: 131, oracle_steps: 67, min_clearance: 1.8809, buffer: 0.5}
    metrics: {closest_obstacle: 2.015, average_visibility: 6.5017, dispersion: 1.8636, characteristic_dimension: 4.5135, tortuosity: 1.9112, score: 0.5099}
  - name: wall_gap-hard-014
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 76
    start: {position: [17.886, 35.789], heading: -1.677}
    target: {center: [19.721, 5.529], radius: 2.0}
    obstacles:
      - {center: [36.099, 20.88], radius: 3.0}
      - {center: [39.094, 21.062], radius: 3.0}
      - {center: [42.088, 21.243], radius: 3.0}
      - {center: [45.083, 21.425], radius: 3.0}
      - {center: [48.077, 21.607], radius: 3.0}
      - {center: [25.119, 20.214], radius: 3.0}
      - {center: [22.125, 20.033], radius: 3.0}
      - {center: [19.13, 19.851], radius: 3.0}
      - {center: [16.136, 19.67], radius: 3.0}
      - {center: [13.141, 19.488], radius: 3.0}
      - {center: [10.147, 19.306], radius: 3.0}
      - {center: [7.152, 19.125], radius: 3.0}
      - {center: [4.158, 18.943], radius: 3.0}
      - {center: [1.163, 18.762], radius: 3.0}
    oracle: {waypoints: [[17.886, 35.789], [29.375, 23.125], [30.125, 21.125], [30.125, 18.875], [29.125, 17.125], [19.721, 5.529]], planned_length: 38.4304, driven_length: 37.9777, optimal_time: 12.6592, step_limit: 76, oracle_steps: 40, min_clearance: 1.955, buffer: 0.5}
    metrics: {closest_obstacle: 2.0065, average_visibility: 6.5069, dispersion: 1.9226, characteristic_dimension: 5.0204, tortuosity: 1.2677, score: 0.4492}
  - name: wall_gap-hard-015
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 86
    start: {position: [36.917, 9.973], heading: 2.543}
    target: {center: [13.968, 29.363], radius: 2.0}
    obstacles:
      - {center: [30.341, 28.275], radius: 3.0}
      - {center: [28.405, 25.984], radius: 3.0}
      - {center: [26.469, 23.692], radius: 3.0}
      - {center: [24.533, 21.4], radius: 3.0}
      - {center: [22.597, 19.109], radius: 3.0}
      - {center: [20.661, 16.817], radius: 3.0}
      - {center: [18.725, 14.526], radius: 3.0}
      - {center: [16.788, 12.234], radius: 3.0}
      - {center: [14.852, 9.942], radius: 3.0}
      - {center: [12.916, 7.651], radius: 3.0}
      - {center: [10.98, 5.359], radius: 3.0}
      - {center: [9.044, 3.068], radius: 3.0}
      - {center: [7.108, 0.776], radius: 3.0}
      - {center: [37.441, 36.678], radius: 3.0}
      - {center: [39.377, 38.969], radius: 3.0}
      - {center: [41.313, 41.261], radius: 3.0}
      - {center: [43.249, 43.552], radius: 3.0}
      - {center: [45.185, 45.844], radius: 3.0}
      - {center: [47.121, 48.136], radius: 3.0}
    oracle: {waypoints: [[36.917, 9.973], [35.375, 30.375], [33.125, 32.625], [30.875, 33.375], [28.625, 33.125], [13.968, 29.363]], planned_length: 43.4098, driven_length: 42.8139, optimal_time: 14.2713, step_limit: 86, oracle_steps: 45, min_clearance: 2.2501, buffer: 0.5}
    metrics: {closest_obstacle: 2.0073, average_visibility: 6.5086, dispersion: 1.7943, characteristic_dimension: 5.0341, tortuosity: 1.4449, score: 0.465}
  - name: wall_gap-hard-016
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 67
    start: {position: [31.776, 43.621], heading: -0.792}
    target: {center: [43.937, 11.111], radius: 2.0}
    obstacles:
      - {center: [42.985, 27.597], radius: 3.0}
      - {center: [45.794, 28.648], radius: 3.0}
      - {center: [48.604, 29.699], radius: 3.0}
      - {center: [27.999, 21.991], radius: 3.0}
      - {center: [25.189, 20.94], radius: 3.0}
      - {center: [22.379, 19.889], radius: 3.0}
      - {center: [19.569, 18.838], radius: 3.0}
      - {center: [16.759, 17.787], radius: 3.0}
      - {center: [13.95, 16.735], radius: 3.0}
      - {center: [11.14, 15.684], radius: 3.0}
      - {center: [8.33, 14.633], radius: 3.0}
      - {center: [5.52, 13.582], radius: 3.0}
      - {center: [2.71, 12.531], radius: 3.0}
    oracle: {waypoints: [[31.776, 43.621], [38.125, 24.625], [43.937, 11.111]], planned_length: 34.7397, driven_length: 33.1791, optimal_time: 11.0597, step_limit: 67, oracle_steps: 34, min_clearance: 2.5571, buffer: 1.0}
    metrics: {closest_obstacle: 2.5515, average_visibility: 6.8131, dispersion: 1.1286, characteristic_dimension: 9.5584, tortuosity: 1.0009, score: 0.2762}
  - name: wall_gap-hard-017
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 71
    start: {position: [38.042, 43.086], heading: -1.354}
    target: {center: [34.673, 7.875], radius: 2.0}
    obstacles:
      - {center: [46.711, 24.673], radius: 3.0}
      - {center: [49.697, 24.387], radius: 3.0}
      - {center: [35.761, 25.72], radius: 3.0}
      - {center: [32.775, 26.006], radius: 3.0}
      - {center: [29.788, 26.292], radius: 3.0}
      - {center: [26.802, 26.577], radius: 3.0}
      - {center: [23.816, 26.863], radius: 3.0}
      - {center: [20.829, 27.149], radius: 3.0}
      - {center: [17.843, 27.434], radius: 3.0}
      - {center: [14.856, 27.72], radius: 3.0}
      - {center: [11.87, 28.006], radius: 3.0}
      - {center: [8.884, 28.291], radius: 3.0}
      - {center: [5.897, 28.577], radius: 3.0}
      - {center: [2.911, 28.863], radius: 3.0}
    oracle: {waypoints: [[38.042, 43.086], [40.875, 25.625], [40.375, 23.375], [34.673, 7.875]], planned_length: 36.5097, driven_length: 35.3799, optimal_time: 11.7933, step_limit: 71, oracle_steps: 36, min_clearance: 2.0899, buffer: 0.5}
    metrics: {closest_obstacle: 2.0134, average_visibility: 6.6102, dispersion: 1.7838, characteristic_dimension: 5.0421, tortuosity: 1.0322, score: 0.4062}
  - name: wall_gap-hard-018
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 80
    start: {position: [12.223, 7.952], heading: 1.065}
    target: {center: [23.069, 36.607], radius: 2.0}
    obstacles:
      - {center: [0.904, 27.446], radius: 3.0}
      - {center: [10.724, 23.729], radius: 3.0}
      - {center: [13.529, 22.667], radius: 3.0}
      - {center: [16.335, 21.605], radius: 3.0}
      - {center: [19.141, 20.543], radius: 3.0}
      - {center: [21.947, 19.481], radius: 3.0}
      - {center: [24.752, 18.419], radius: 3.0}
      - {center: [27.558, 17.357], radius: 3.0}
      - {center: [30.364, 16.295], radius: 3.0}
      - {center: [33.17, 15.233], radius: 3.0}
      - {center: [35.975, 14.171], radius: 3.0}
      - {center: [38.781, 13.109], radius: 3.0}
      - {center: [41.587, 12.047], radius: 3.0}
      - {center: [44.393, 10.985], radius: 3.0}
      - {center: [47.198, 9.923], radius: 3.0}
    oracle: {waypoints: [[12.223, 7.952], [5.625, 22.875], [5.875, 25.625], [7.375, 27.625], [23.069, 36.607]], planned_length: 39.6604, driven_length: 39.6966, optimal_time: 13.2322, step_limit: 80, oracle_steps: 42, min_clearance: 1.7431, buffer: 0.5}
    metrics: {closest_obstacle: 2.0014, average_visibility: 6.4643, dispersion: 1.9375, characteristic_dimension: 4.5048, tortuosity: 1.2944, score: 0.4636}
  - name: wall_gap-hard-019
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 59
    start: {position: [14.425, 44.28], heading: -1.938}
    target: {center: [17.919, 14.076], radius: 2.0}
    obstacles:
      - {center: [24.998, 29.985], radius: 3.0}
      - {center: [27.979, 30.33], radius: 3.0}
      - {center: [30.959, 30.675], radius: 3.0}
      - {center: [33.939, 31.019], radius: 3.0}
      - {center: [36.919, 31.364], radius: 3.0}
      - {center: [39.899, 31.709], radius: 3.0}
      - {center: [42.879, 32.054], radius: 3.0}
      - {center: [45.859, 32.399], radius: 3.0}
      - {center: [48.839, 32.743], radius: 3.0}
      - {center: [9.104, 28.146], radius: 3.0}
      - {center: [6.124, 27.801], radius: 3.0}
      - {center: [3.144, 27.457], radius: 3.0}
      - {center: [0.164, 27.112], radius: 3.0}
    oracle: {waypoints: [[14.425, 44.28], [17.919, 14.076]], planned_length: 30.4054, driven_length: 29.1377, optimal_time: 9.7126, step_limit: 59, oracle_steps: 30, min_clearance: 3.9287, buffer: 1.0}
    metrics: {closest_obstacle: 4.1399, average_visibility: 6.8992, dispersion: 1.5447, characteristic_dimension: 10.1877, tortuosity: 1.0, score: 0.2148}
  - name: wall_gap-hard-020
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 90
    start: {position: [18.442, 5.391], heading: 1.835}
    target: {center: [17.997, 41.238], radius: 2.0}
    obstacles:
      - {center: [26.739, 22.946], radius: 3.0}
      - {center: [23.739, 22.909], radius: 3.0}
      - {center: [20.739, 22.871], radius: 3.0}
      - {center: [17.739, 22.834], radius: 3.0}
      - {center: [14.739, 22.797], radius: 3.0}
      - {center: [11.74, 22.759], radius: 3.0}
      - {center: [8.74, 22.722], radius: 3.0}
      - {center: [5.74, 22.685], radius: 3.0}
      - {center: [2.74, 22.648], radius: 3.0}
      - {center: [37.738, 23.083], radius: 3.0}
      - {center: [40.737, 23.12], radius: 3.0}
      - {center: [43.737, 23.157], radius: 3.0}
      - {center: [46.737, 23.195], radius: 3.0}
      - {center: [49.737, 23.232], radius: 3.0}
    oracle: {waypoints: [[18.442, 5.391], [31.375, 20.625], [31.875, 23.125], [31.375, 25.125], [29.875, 27.125], [17.997, 41.238]], planned_length: 45.5407, driven_length: 44.7077, optimal_time: 14.9026, step_limit: 90, oracle_steps: 47, min_clearance: 2.1173, buffer: 0.5}
    metrics: {closest_obstacle: 2.0014, average_visibility: 6.5836, dispersion: 1.6413, characteristic_dimension: 5.0007, tortuosity: 1.2703, score: 0.4409}
  - name: wall_gap-hard-021
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 67
    start: {position: [25.376, 36.599], heading: -2.17}
    target: {center: [5.098, 8.382], radius: 2.0}
    obstacles:
      - {center: [19.788, 16.612], radius: 3.0}
      - {center: [22.224, 14.862], radius: 3.0}
      - {center: [24.66, 13.111], radius: 3.0}
      - {center: [27.097, 11.36], radius: 3.0}
      - {center: [29.533, 9.609], radius: 3.0}
      - {center: [31.969, 7.859], radius: 3.0}
      - {center: [34.405, 6.108], radius: 3.0}
      - {center: [36.841, 4.357], radius: 3.0}
      - {center: [39.277, 2.607], radius: 3.0}
      - {center: [41.714, 0.856], radius: 3.0}
      - {center: [6.795, 25.949], radius: 3.0}
      - {center: [4.359, 27.7], radius: 3.0}
      - {center: [1.923, 29.451], radius: 3.0}
    oracle: {waypoints: [[25.376, 36.599], [5.098, 8.382]], planned_length: 34.7476, driven_length: 33.4956, optimal_time: 11.1652, step_limit: 67, oracle_steps: 34, min_clearance: 4.1082, buffer: 1.0}
    metrics: {closest_obstacle: 4.1262, average_visibility: 6.9019, dispersion: 1.4143, characteristic_dimension: 10.3809, tortuosity: 1.0, score: 0.2085}
  - name: wall_gap-hard-022
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 71
    start: {position: [43.192, 35.981], heading: -2.526}
    target: {center: [26.539, 5.692], radius: 2.0}
    obstacles:
      - {center: [43.928, 14.454], radius: 3.0}
      - {center: [46.557, 13.008], radius: 3.0}
      - {center: [49.186, 11.563], radius: 3.0}
      - {center: [34.289, 19.753], radius: 3.0}
      - {center: [31.66, 21.199], radius: 3.0}
      - {center: [29.031, 22.644], radius: 3.0}
      - {center: [26.402, 24.089], radius: 3.0}
      - {center: [23.773, 25.535], radius: 3.0}
      - {center: [21.144, 26.98], radius: 3.0}
      - {center: [18.515, 28.425], radius: 3.0}
      - {center: [15.887, 29.871], radius: 3.0}
      - {center: [13.258, 31.316], radius: 3.0}
      - {center: [10.629, 32.761], radius: 3.0}
      - {center: [8.0, 34.207], radius: 3.0}
      - {center: [5.371, 35.652], radius: 3.0}
      - {center: [2.742, 37.097], radius: 3.0}
      - {center: [0.113, 38.543], radius: 3.0}
    oracle: {waypoints: [[43.192, 35.981], [38.875, 17.375], [36.875, 15.125], [26.539, 5.692]], planned_length: 36.104, driven_length: 35.3764, optimal_time: 11.7921, step_limit: 71, oracle_steps: 37, min_clearance: 1.9839, buffer: 0.5}
    metrics: {closest_obstacle: 2.0059, average_visibility: 6.5881, dispersion: 1.9863, characteristic_dimension: 5.0588, tortuosity: 1.0445, score: 0.4141}
  - name: wall_gap-hard-023
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 92
    start: {position: [44.122, 21.23], heading: 2.89}
    target: {center: [14.365, 26.828], radius: 2.0}
    obstacles:
      - {center: [25.123, 2.65], radius: 3.0}
      - {center: [27.064, 12.969], radius: 3.0}
      - {center: [27.619, 15.918], radius: 3.0}
      - {center: [28.173, 18.866], radius: 3.0}
      - {center: [28.728, 21.814], radius: 3.0}
      - {center: [29.282, 24.763], radius: 3.0}
      - {center: [29.837, 27.711], radius: 3.0}
      - {center: [30.391, 30.659], radius: 3.0}
      - {center: [30.946, 33.608], radius: 3.0}
      - {center: [31.501, 36.556], radius: 3.0}
      - {center: [32.055, 39.504], radius: 3.0}
      - {center: [32.61, 42.452], radius: 3.0}
      - {center: [33.164, 45.401], radius: 3.0}
      - {center: [33.719, 48.349], radius: 3.0}
    oracle: {waypoints: [[44.122, 21.23], [29.875, 8.625], [27.625, 7.875], [25.125, 8.125], [22.875, 9.875], [14.365, 26.828]], planned_length: 45.7263, driven_length: 45.6684, optimal_time: 15.2228, step_limit: 92, oracle_steps: 48, min_clearance: 1.8488, buffer: 0.5}
    metrics: {closest_obstacle: 2.0106, average_visibility: 6.4953, dispersion: 1.8478, characteristic_dimension: 4.6428, tortuosity: 1.5102, score: 0.4797}
  - name: wall_gap-hard-024
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 90
    start: {position: [11.751, 9.202], heading: 0.949}
    target: {center: [26.441, 40.801], radius: 2.0}
    obstacles:
      - {center: [25.9, 19.941], radius: 3.0}
      - {center: [23.18, 21.206], radius: 3.0}
      - {center: [20.46, 22.471], radius: 3.0}
      - {center: [17.739, 23.735], radius: 3.0}
      - {center: [15.019, 25.0], radius: 3.0}
      - {center: [12.298, 26.265], radius: 3.0}
      - {center: [9.578, 27.53], radius: 3.0}
      - {center: [6.858, 28.794], radius: 3.0}
      - {center: [4.137, 30.059], radius: 3.0}
      - {center: [1.417, 31.324], radius: 3.0}
      - {center: [35.875, 15.304], radius: 3.0}
      - {center: [38.595, 14.039], radius: 3.0}
      - {center: [41.316, 12.774], radius: 3.0}
      - {center: [44.036, 11.509], radius: 3.0}
      - {center: [46.756, 10.245], radius: 3.0}
      - {center: [49.477, 8.98], radius: 3.0}
    oracle: {waypoints: [[11.751, 9.202], [28.625, 15.625], [29.875, 16.625], [30.875, 18.625], [31.125, 20.375], [26.441, 40.801]], planned_length: 44.6159, driven_length: 44.6055, optimal_time: 14.8685, step_limit: 90, oracle_steps: 46, min_clearance: 1.8971, buffer: 0.5}
    metrics: {closest_obstacle: 2.004, average_visibility: 6.5754, dispersion: 1.6222, characteristic_dimension: 5.0087, tortuosity: 1.2803, score: 0.4416}
  - name: wall_gap-hard-025
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 87
    start: {position: [11.776, 24.948], heading: -0.472}
    target: {center: [42.842, 14.203], radius: 2.0}
    obstacles:
      - {center: [30.732, 38.561], radius: 3.0}
      - {center: [31.713, 41.397], radius: 3.0}
      - {center: [32.693, 44.232], radius: 3.0}
      - {center: [33.674, 47.067], radius: 3.0}
      - {center: [34.655, 49.902], radius: 3.0}
      - {center: [27.136, 28.166], radius: 3.0}
      - {center: [26.156, 25.33], radius: 3.0}
      - {center: [25.175, 22.495], radius: 3.0}
      - {center: [24.194, 19.66], radius: 3.0}
      - {center: [23.214, 16.825], radius: 3.0}
      - {center: [22.233, 13.99], radius: 3.0}
      - {center: [21.252, 11.155], radius: 3.0}
      - {center: [20.272, 8.319], radius: 3.0}
      - {center: [19.291, 5.484], radius: 3.0}
      - {center: [18.31, 2.649], radius: 3.0}
    oracle: {waypoints: [[11.776, 24.948], [25.625, 33.125], [27.625, 33.375], [30.125, 32.375], [42.875, 17.375], [42.842, 14.203]], planned_length: 43.6498, driven_length: 43.1619, optimal_time: 14.3873, step_limit: 87, oracle_steps: 46, min_clearance: 1.8063, buffer: 0.5}
    metrics: {closest_obstacle: 2.0047, average_visibility: 6.5541, dispersion: 1.6705, characteristic_dimension: 5.0196, tortuosity: 1.3279, score: 0.4488}
  - name: wall_gap-hard-026
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 94
    start: {position: [40.777, 21.627], heading: 1.876}
    target: {center: [20.266, 44.838], radius: 2.0}
    obstacles:
      - {center: [39.266, 41.379], radius: 3.0}
      - {center: [37.018, 39.393], radius: 3.0}
      - {center: [34.769, 37.406], radius: 3.0}
      - {center: [32.521, 35.419], radius: 3.0}
      - {center: [30.273, 33.433], radius: 3.0}
      - {center: [28.025, 31.446], radius: 3.0}
      - {center: [25.777, 29.46], radius: 3.0}
      - {center: [23.529, 27.473], radius: 3.0}
      - {center: [21.281, 25.487], radius: 3.0}
      - {center: [19.033, 23.5], radius: 3.0}
      - {center: [16.785, 21.513], radius: 3.0}
      - {center: [14.537, 19.527], radius: 3.0}
      - {center: [12.289, 17.54], radius: 3.0}
      - {center: [10.041, 15.554], radius: 3.0}
      - {center: [7.793, 13.567], radius: 3.0}
      - {center: [5.545, 11.581], radius: 3.0}
      - {center: [3.297, 9.594], radius: 3.0}
      - {center: [1.049, 7.608], radius: 3.0}
      - {center: [47.134, 48.332], radius: 3.0}
    oracle: {waypoints: [[40.777, 21.627], [44.375, 41.375], [44.125, 43.125], [43.125, 44.625], [41.875, 45.875], [39.125, 46.625], [20.266, 44.838]], planned_length: 47.2053, driven_length: 46.8637, optimal_time: 15.6212, step_limit: 94, oracle_steps: 48, min_clearance: 1.8798, buffer: 0.5}
    metrics: {closest_obstacle: 2.0125, average_visibility: 6.1844, dispersion: 2.7579, characteristic_dimension: 4.5152, tortuosity: 1.524, score: 0.5148}
  - name: wall_gap-hard-027
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 72
    start: {position: [38.169, 35.795], heading: -2.999}
    target: {center: [6.275, 36.274], radius: 2.0}
    obstacles:
      - {center: [20.08, 39.284], radius: 3.0}
      - {center: [20.035, 36.284], radius: 3.0}
      - {center: [19.99, 33.284], radius: 3.0}
      - {center: [19.945, 30.285], radius: 3.0}
      - {center: [19.9, 27.285], radius: 3.0}
      - {center: [19.855, 24.285], radius: 3.0}
      - {center: [19.81, 21.286], radius: 3.0}
      - {center: [19.765, 18.286], radius: 3.0}
      - {center: [19.72, 15.286], radius: 3.0}
      - {center: [19.675, 12.287], radius: 3.0}
      - {center: [19.63, 9.287], radius: 3.0}
      - {center: [19.585, 6.287], radius: 3.0}
      - {center: [19.54, 3.288], radius: 3.0}
      - {center: [19.495, 0.288], radius: 3.0}
      - {center: [20.238, 49.782], radius: 3.0}
    oracle: {waypoints: [[38.169, 35.795], [21.125, 44.375], [18.875, 44.375], [16.625, 43.125], [6.275, 36.274]], planned_length: 36.3177, driven_length: 35.5489, optimal_time: 11.8496, step_limit: 72, oracle_steps: 37, min_clearance: 1.8459, buffer: 0.5}
    metrics: {closest_obstacle: 2.0176, average_visibility: 6.4926, dispersion: 1.9864, characteristic_dimension: 4.5035, tortuosity: 1.1386, score: 0.4423}
  - name: wall_gap-hard-028
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 70
    start: {position: [12.408, 23.445], heading: 0.107}
    target: {center: [42.291, 30.899], radius: 2.0}
    obstacles:
      - {center: [29.309, 23.535], radius: 3.0}
      - {center: [28.583, 26.446], radius: 3.0}
      - {center: [27.857, 29.357], radius: 3.0}
      - {center: [27.131, 32.268], radius: 3.0}
      - {center: [26.405, 35.179], radius: 3.0}
      - {center: [25.679, 38.09], radius: 3.0}
      - {center: [24.953, 41.0], radius: 3.0}
      - {center: [24.227, 43.911], radius: 3.0}
      - {center: [23.501, 46.822], radius: 3.0}
      - {center: [22.775, 49.733], radius: 3.0}
      - {center: [31.971, 12.862], radius: 3.0}
      - {center: [32.697, 9.952], radius: 3.0}
      - {center: [33.423, 7.041], radius: 3.0}
      - {center: [34.149, 4.13], radius: 3.0}
      - {center: [34.875, 1.219], radius: 3.0}
    oracle: {waypoints: [[12.408, 23.445], [28.875, 18.375], [30.875, 18.625], [32.625, 19.625], [42.291, 30.899]], planned_length: 36.1114, driven_length: 34.9078, optimal_time: 11.6359, step_limit: 70, oracle_steps: 36, min_clearance: 1.8756, buffer: 0.5}
    metrics: {closest_obstacle: 2.041, average_visibility: 6.5177, dispersion: 1.9178, characteristic_dimension: 5.1055, tortuosity: 1.1725, score: 0.4332}
  - name: wall_gap-hard-029
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 86
    start: {position: [34.271, 44.145], heading: -2.127}
    target: {center: [27.847, 10.422], radius: 2.0}
    obstacles:
      - {center: [48.173, 23.05], radius: 3.0}
      - {center: [37.858, 25.015], radius: 3.0}
      - {center: [34.911, 25.576], radius: 3.0}
      - {center: [31.964, 26.137], radius: 3.0}
      - {center: [29.017, 26.699], radius: 3.0}
      - {center: [26.07, 27.26], radius: 3.0}
      - {center: [23.123, 27.821], radius: 3.0}
      - {center: [20.176, 28.383], radius: 3.0}
      - {center: [17.229, 28.944], radius: 3.0}
      - {center: [14.282, 29.506], radius: 3.0}
      - {center: [11.335, 30.067], radius: 3.0}
      - {center: [8.388, 30.628], radius: 3.0}
      - {center: [5.441, 31.19], radius: 3.0}
      - {center: [2.494, 31.751], radius: 3.0}
    oracle: {waypoints: [[34.271, 44.145], [42.875, 26.125], [42.875, 23.625], [41.875, 21.875], [28.625, 10.375], [27.847, 10.422]], planned_length: 42.8083, driven_length: 42.5772, optimal_time: 14.1924, step_limit: 86, oracle_steps: 45, min_clearance: 1.7863, buffer: 0.5}
    metrics: {closest_obstacle: 2.005, average_visibility: 6.5348, dispersion: 1.7688, characteristic_dimension: 4.6491, tortuosity: 1.247, score: 0.4488}
  - name: wall_gap-hard-030
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 71
    start: {position: [7.193, 34.788], heading: -0.312}
    target: {center: [41.46, 29.82], radius: 2.0}
    obstacles:
      - {center: [28.305, 42.904], radius: 3.0}
      - {center: [28.735, 45.873], radius: 3.0}
      - {center: [29.166, 48.842], radius: 3.0}
      - {center: [26.727, 32.018], radius: 3.0}
      - {center: [26.296, 29.049], radius: 3.0}
      - {center: [25.866, 26.08], radius: 3.0}
      - {center: [25.435, 23.111], radius: 3.0}
      - {center: [25.005, 20.142], radius: 3.0}
      - {center: [24.574, 17.173], radius: 3.0}
      - {center: [24.144, 14.204], radius: 3.0}
      - {center: [23.714, 11.235], radius: 3.0}
      - {center: [23.283, 8.266], radius: 3.0}
      - {center: [22.853, 5.297], radius: 3.0}
      - {center: [22.422, 2.328], radius: 3.0}
    oracle: {waypoints: [[7.193, 34.788], [27.125, 37.125], [29.125, 36.625], [41.46, 29.82]], planned_length: 36.2177, driven_length: 35.0374, optimal_time: 11.6791, step_limit: 71, oracle_steps: 36, min_clearance: 2.0507, buffer: 0.5}
    metrics: {closest_obstacle: 2.0268, average_visibility: 6.595, dispersion: 1.8493, characteristic_dimension: 5.0973, tortuosity: 1.046, score: 0.4093}
  - name: wall_gap-hard-031
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 63
    start: {position: [42.27, 34.213], heading: 2.677}
    target: {center: [10.772, 34.499], radius: 2.0}
    obstacles:
      - {center: [29.211, 33.084], radius: 3.0}
      - {center: [29.183, 30.084], radius: 3.0}
      - {center: [29.156, 27.084], radius: 3.0}
      - {center: [29.129, 24.084], radius: 3.0}
      - {center: [29.101, 21.084], radius: 3.0}
      - {center: [29.074, 18.084], radius: 3.0}
      - {center: [29.047, 15.084], radius: 3.0}
      - {center: [29.019, 12.085], radius: 3.0}
      - {center: [28.992, 9.085], radius: 3.0}
      - {center: [28.965, 6.085], radius: 3.0}
      - {center: [28.938, 3.085], radius: 3.0}
      - {center: [28.91, 0.085], radius: 3.0}
      - {center: [29.311, 44.083], radius: 3.0}
      - {center: [29.338, 47.083], radius: 3.0}
    oracle: {waypoints: [[42.27, 34.213], [29.875, 38.125], [27.875, 38.125], [10.772, 34.499]], planned_length: 32.4808, driven_length: 31.2988, optimal_time: 10.4329, step_limit: 63, oracle_steps: 32, min_clearance: 1.9154, buffer: 0.5}
    metrics: {closest_obstacle: 2.0086, average_visibility: 6.5633, dispersion: 2.0, characteristic_dimension: 5.0046, tortuosity: 1.0312, score: 0.4136}
  - name: wall_gap-hard-032
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 63
    start: {position: [5.871, 11.104], heading: 1.142}
    target: {center: [11.188, 43.027], radius: 2.0}
    obstacles:
      - {center: [2.235, 28.916], radius: 3.0}
      - {center: [18.018, 26.288], radius: 3.0}
      - {center: [20.977, 25.795], radius: 3.0}
      - {center: [23.936, 25.302], radius: 3.0}
      - {center: [26.895, 24.809], radius: 3.0}
      - {center: [29.855, 24.316], radius: 3.0}
      - {center: [32.814, 23.823], radius: 3.0}
      - {center: [35.773, 23.33], radius: 3.0}
      - {center: [38.732, 22.837], radius: 3.0}
      - {center: [41.691, 22.344], radius: 3.0}
      - {center: [44.651, 21.851], radius: 3.0}
      - {center: [47.61, 21.359], radius: 3.0}
    oracle: {waypoints: [[5.871, 11.104], [11.188, 43.027]], planned_length: 32.3628, driven_length: 31.4037, optimal_time: 10.4679, step_limit: 63, oracle_steps: 32, min_clearance: 3.6617, buffer: 1.0}
    metrics: {closest_obstacle: 3.5131, average_visibility: 6.8693, dispersion: 1.6794, characteristic_dimension: 10.3901, tortuosity: 1.0, score: 0.2381}
  - name: wall_gap-hard-033
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 74
    start: {position: [19.66, 7.258], heading: 1.491}
    target: {center: [16.699, 42.188], radius: 2.0}
    obstacles:
      - {center: [5.646, 24.139], radius: 3.0}
      - {center: [2.657, 23.885], radius: 3.0}
      - {center: [16.607, 25.068], radius: 3.0}
      - {center: [19.596, 25.321], radius: 3.0}
      - {center: [22.585, 25.574], radius: 3.0}
      - {center: [25.574, 25.828], radius: 3.0}
      - {center: [28.564, 26.081], radius: 3.0}
      - {center: [31.553, 26.335], radius: 3.0}
      - {center: [34.542, 26.588], radius: 3.0}
      - {center: [37.532, 26.841], radius: 3.0}
      - {center: [40.521, 27.095], radius: 3.0}
      - {center: [43.51, 27.348], radius: 3.0}
      - {center: [46.499, 27.601], radius: 3.0}
      - {center: [49.489, 27.855], radius: 3.0}
    oracle: {waypoints: [[19.66, 7.258], [11.625, 23.875], [11.375, 25.375], [16.699, 42.188]], planned_length: 37.6142, driven_length: 36.7024, optimal_time: 12.2341, step_limit: 74, oracle_steps: 38, min_clearance: 1.9105, buffer: 0.5}
    metrics: {closest_obstacle: 2.0051, average_visibility: 6.5947, dispersion: 1.75, characteristic_dimension: 5.0334, tortuosity: 1.073, score: 0.4136}
  - name: wall_gap-hard-034
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 91
    start: {position: [39.135, 21.456], heading: -2.812}
    target: {center: [10.818, 11.067], radius: 2.0}
    obstacles:
      - {center: [23.856, 26.681], radius: 3.0}
      - {center: [24.89, 23.864], radius: 3.0}
      - {center: [25.923, 21.048], radius: 3.0}
      - {center: [26.956, 18.231], radius: 3.0}
      - {center: [27.99, 15.415], radius: 3.0}
      - {center: [29.023, 12.599], radius: 3.0}
      - {center: [30.056, 9.782], radius: 3.0}
      - {center: [31.09, 6.966], radius: 3.0}
      - {center: [32.123, 4.149], radius: 3.0}
      - {center: [33.156, 1.333], radius: 3.0}
      - {center: [20.068, 37.008], radius: 3.0}
      - {center: [19.034, 39.824], radius: 3.0}
      - {center: [18.001, 42.64], radius: 3.0}
      - {center: [16.968, 45.457], radius: 3.0}
      - {center: [15.934, 48.273], radius: 3.0}
    oracle: {waypoints: [[39.135, 21.456], [26.125, 31.375], [23.125, 31.875], [20.875, 30.875], [10.875, 19.375], [10.818, 11.067]], planned_length: 45.4115, driven_length: 45.2854, optimal_time: 15.0951, step_limit: 91, oracle_steps: 48, min_clearance: 1.8998, buffer: 0.5}
    metrics: {closest_obstacle: 2.0029, average_visibility: 6.5537, dispersion: 1.6721, characteristic_dimension: 5.0078, tortuosity: 1.5056, score: 0.4669}
  - name: wall_gap-hard-035
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 149
    start: {position: [22.66, 10.316], heading: 1.94}
    target: {center: [8.141, 37.737], radius: 2.0}
    obstacles:
      - {center: [38.507, 38.181], radius: 3.0}
      - {center: [35.856, 36.777], radius: 3.0}
      - {center: [33.205, 35.373], radius: 3.0}
      - {center: [30.554, 33.969], radius: 3.0}
      - {center: [27.902, 32.566], radius: 3.0}
      - {center: [25.251, 31.162], radius: 3.0}
      - {center: [22.6, 29.758], radius: 3.0}
      - {center: [19.949, 28.354], radius: 3.0}
      - {center: [17.297, 26.95], radius: 3.0}
      - {center: [14.646, 25.546], radius: 3.0}
      - {center: [11.995, 24.143], radius: 3.0}
      - {center: [9.343, 22.739], radius: 3.0}
      - {center: [6.692, 21.335], radius: 3.0}
      - {center: [4.041, 19.931], radius: 3.0}
      - {center: [1.39, 18.527], radius: 3.0}
      - {center: [47.787, 43.094], radius: 3.0}
    oracle: {waypoints: [[22.66, 10.316], [43.125, 35.875], [43.625, 38.125], [43.375, 39.875], [42.125, 41.875], [40.125, 43.125], [37.875, 43.375], [8.141, 37.737]], planned_length: 74.0599, driven_length: 74.4433, optimal_time: 24.8144, step_limit: 149, oracle_steps: 77, min_clearance: 1.8684, buffer: 0.5}
    metrics: {closest_obstacle: 2.0089, average_visibility: 6.5673, dispersion: 1.6443, characteristic_dimension: 4.536, tortuosity: 2.3869, score: 0.5232}
  - name: wall_gap-hard-036
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 109
    start: {position: [11.976, 32.446], heading: -0.447}
    target: {center: [39.861, 11.186], radius: 2.0}
    obstacles:
      - {center: [18.336, 9.105], radius: 3.0}
      - {center: [20.155, 11.491], radius: 3.0}
      - {center: [21.974, 13.877], radius: 3.0}
      - {center: [23.793, 16.262], radius: 3.0}
      - {center: [25.611, 18.648], radius: 3.0}
      - {center: [27.43, 21.034], radius: 3.0}
      - {center: [29.249, 23.42], radius: 3.0}
      - {center: [31.068, 25.805], radius: 3.0}
      - {center: [32.887, 28.191], radius: 3.0}
      - {center: [34.706, 30.577], radius: 3.0}
      - {center: [36.525, 32.962], radius: 3.0}
      - {center: [38.344, 35.348], radius: 3.0}
      - {center: [40.162, 37.734], radius: 3.0}
      - {center: [41.981, 40.12], radius: 3.0}
      - {center: [43.8, 42.505], radius: 3.0}
      - {center: [45.619, 44.891], radius: 3.0}
      - {center: [47.438, 47.277], radius: 3.0}
      - {center: [49.257, 49.663], radius: 3.0}
      - {center: [11.97, 0.755], radius: 3.0}
    oracle: {waypoints: [[11.976, 32.446], [13.375, 7.625], [14.375, 5.875], [16.125, 4.375], [18.625, 3.875], [39.861, 11.186]], planned_length: 54.1896, driven_length: 54.397, optimal_time: 18.1323, step_limit: 109, oracle_steps: 57, min_clearance: 1.8049, buffer: 0.5}
    metrics: {closest_obstacle: 2.0306, average_visibility: 6.4818, dispersion: 1.7706, characteristic_dimension: 4.5774, tortuosity: 1.5454, score: 0.4817}
  - name: wall_gap-hard-037
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 141
    start: {position: [41.771, 8.288], heading: 2.951}
    target: {center: [9.888, 15.683], radius: 2.0}
    obstacles:
      - {center: [29.226, 36.726], radius: 3.0}
      - {center: [28.548, 33.804], radius: 3.0}
      - {center: [27.87, 30.882], radius: 3.0}
      - {center: [27.192, 27.959], radius: 3.0}
      - {center: [26.514, 25.037], radius: 3.0}
      - {center: [25.837, 22.114], radius: 3.0}
      - {center: [25.159, 19.192], radius: 3.0}
      - {center: [24.481, 16.269], radius: 3.0}
      - {center: [23.803, 13.347], radius: 3.0}
      - {center: [23.125, 10.425], radius: 3.0}
      - {center: [22.447, 7.502], radius: 3.0}
      - {center: [21.769, 4.58], radius: 3.0}
      - {center: [21.092, 1.657], radius: 3.0}
      - {center: [31.598, 46.955], radius: 3.0}
      - {center: [32.276, 49.877], radius: 3.0}
    oracle: {waypoints: [[41.771, 8.288], [33.875, 38.875], [32.625, 40.625], [30.125, 41.875], [27.625, 41.625], [25.625, 40.375], [9.875, 15.875], [9.888, 15.683]], planned_length: 70.7246, driven_length: 70.1937, optimal_time: 23.3979, step_limit: 141, oracle_steps: 73, min_clearance: 1.8844, buffer: 0.5}
    metrics: {closest_obstacle: 2.0025, average_visibility: 6.564, dispersion: 1.4155, characteristic_dimension: 4.611, tortuosity: 2.1609, score: 0.5077}
  - name: wall_gap-hard-038
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [7.171, 42.495], heading: -2.054}
    target: {center: [6.273, 11.086], radius: 2.0}
    obstacles:
      - {center: [11.523, 28.065], radius: 3.0}
      - {center: [14.522, 27.979], radius: 3.0}
      - {center: [17.521, 27.894], radius: 3.0}
      - {center: [20.519, 27.808], radius: 3.0}
      - {center: [23.518, 27.722], radius: 3.0}
      - {center: [26.517, 27.636], radius: 3.0}
      - {center: [29.516, 27.551], radius: 3.0}
      - {center: [32.515, 27.465], radius: 3.0}
      - {center: [35.513, 27.379], radius: 3.0}
      - {center: [38.512, 27.293], radius: 3.0}
      - {center: [41.511, 27.208], radius: 3.0}
      - {center: [44.51, 27.122], radius: 3.0}
      - {center: [47.508, 27.036], radius: 3.0}
      - {center: [0.528, 28.38], radius: 3.0}
    oracle: {waypoints: [[7.171, 42.495], [6.375, 25.125], [6.273, 11.086]], planned_length: 31.4276, driven_length: 30.2176, optimal_time: 10.0725, step_limit: 61, oracle_steps: 31, min_clearance: 2.2071, buffer: 0.5}
    metrics: {closest_obstacle: 2.008, average_visibility: 6.5589, dispersion: 2.9449, characteristic_dimension: 5.0049, tortuosity: 1.0002, score: 0.4313}
  - name: wall_gap-hard-039
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 92
    start: {position: [33.587, 21.4], heading: 2.017}
    target: {center: [13.11, 43.752], radius: 2.0}
    obstacles:
      - {center: [30.26, 42.346], radius: 3.0}
      - {center: [28.048, 40.319], radius: 3.0}
      - {center: [25.836, 38.293], radius: 3.0}
      - {center: [23.624, 36.266], radius: 3.0}
      - {center: [21.412, 34.24], radius: 3.0}
      - {center: [19.2, 32.213], radius: 3.0}
      - {center: [16.988, 30.187], radius: 3.0}
      - {center: [14.776, 28.16], radius: 3.0}
      - {center: [12.564, 26.134], radius: 3.0}
      - {center: [10.352, 24.107], radius: 3.0}
      - {center: [8.14, 22.081], radius: 3.0}
      - {center: [5.928, 20.054], radius: 3.0}
      - {center: [3.716, 18.027], radius: 3.0}
      - {center: [1.504, 16.001], radius: 3.0}
      - {center: [38.003, 49.439], radius: 3.0}
    oracle: {waypoints: [[33.587, 21.4], [35.375, 43.375], [34.375, 45.375], [33.125, 46.625], [31.125, 47.375], [28.875, 47.375], [13.11, 43.752]], planned_length: 46.6134, driven_length: 45.8178, optimal_time: 15.2726, step_limit: 92, oracle_steps: 47, min_clearance: 1.8194, buffer: 0.5}
    metrics: {closest_obstacle: 2.0129, average_visibility: 6.1615, dispersion: 2.4787, characteristic_dimension: 4.512, tortuosity: 1.5377, score: 0.5097}
  - name: wall_gap-hard-040
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 66
    start: {position: [32.028, 13.162], heading: 1.684}
    target: {center: [41.961, 43.839], radius: 2.0}
    obstacles:
      - {center: [35.989, 25.914], radius: 3.0}
      - {center: [33.135, 26.838], radius: 3.0}
      - {center: [30.281, 27.762], radius: 3.0}
      - {center: [27.426, 28.686], radius: 3.0}
      - {center: [24.572, 29.61], radius: 3.0}
      - {center: [21.718, 30.534], radius: 3.0}
      - {center: [18.864, 31.459], radius: 3.0}
      - {center: [16.01, 32.383], radius: 3.0}
      - {center: [13.156, 33.307], radius: 3.0}
      - {center: [10.302, 34.231], radius: 3.0}
      - {center: [7.448, 35.155], radius: 3.0}
      - {center: [4.594, 36.079], radius: 3.0}
      - {center: [1.74, 37.004], radius: 3.0}
      - {center: [46.454, 22.525], radius: 3.0}
      - {center: [49.308, 21.601], radius: 3.0}
    oracle: {waypoints: [[32.028, 13.162], [41.875, 25.125], [41.961, 43.839]], planned_length: 34.2086, driven_length: 32.974, optimal_time: 10.9913, step_limit: 66, oracle_steps: 35, min_clearance: 1.8644, buffer: 0.5}
    metrics: {closest_obstacle: 2.0474, average_visibility: 6.5696, dispersion: 2.0145, characteristic_dimension: 5.0341, tortuosity: 1.0609, score: 0.4173}
  - name: wall_gap-hard-041
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [6.58, 38.432], heading: -0.001}
    target: {center: [36.806, 27.427], radius: 2.0}
    obstacles:
      - {center: [22.307, 41.787], radius: 3.0}
      - {center: [23.333, 44.606], radius: 3.0}
      - {center: [24.359, 47.425], radius: 3.0}
      - {center: [16.832, 26.753], radius: 3.0}
      - {center: [15.806, 23.934], radius: 3.0}
      - {center: [14.779, 21.115], radius: 3.0}
      - {center: [13.753, 18.296], radius: 3.0}
      - {center: [12.726, 15.477], radius: 3.0}
      - {center: [11.7, 12.658], radius: 3.0}
      - {center: [10.674, 9.839], radius: 3.0}
      - {center: [9.647, 7.021], radius: 3.0}
      - {center: [8.621, 4.202], radius: 3.0}
      - {center: [7.594, 1.383], radius: 3.0}
    oracle: {waypoints: [[6.58, 38.432], [36.806, 27.427]], planned_length: 32.1671, driven_length: 30.3209, optimal_time: 10.107, step_limit: 61, oracle_steps: 31, min_clearance: 4.5734, buffer: 1.0}
    metrics: {closest_obstacle: 4.4673, average_visibility: 6.9157, dispersion: 1.4462, characteristic_dimension: 10.0292, tortuosity: 1.0, score: 0.2029}
  - name: wall_gap-hard-042
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 94
    start: {position: [14.178, 36.814], heading: -2.141}
    target: {center: [6.773, 6.089], radius: 2.0}
    obstacles:
      - {center: [31.238, 14.502], radius: 3.0}
      - {center: [34.154, 13.799], radius: 3.0}
      - {center: [37.071, 13.096], radius: 3.0}
      - {center: [39.987, 12.393], radius: 3.0}
      - {center: [42.904, 11.69], radius: 3.0}
      - {center: [45.82, 10.987], radius: 3.0}
      - {center: [48.737, 10.284], radius: 3.0}
      - {center: [20.544, 17.079], radius: 3.0}
      - {center: [17.627, 17.782], radius: 3.0}
      - {center: [14.711, 18.485], radius: 3.0}
      - {center: [11.794, 19.188], radius: 3.0}
      - {center: [8.878, 19.891], radius: 3.0}
      - {center: [5.961, 20.594], radius: 3.0}
      - {center: [3.045, 21.297], radius: 3.0}
      - {center: [0.129, 22.0], radius: 3.0}
    oracle: {waypoints: [[14.178, 36.814], [25.375, 18.875], [25.625, 16.875], [25.125, 14.625], [18.125, 7.375], [6.773, 6.089]], planned_length: 46.9695, driven_length: 46.889, optimal_time: 15.6297, step_limit: 94, oracle_steps: 50, min_clearance: 2.2088, buffer: 0.5}
    metrics: {closest_obstacle: 2.0011, average_visibility: 6.5923, dispersion: 1.8624, characteristic_dimension: 5.1185, tortuosity: 1.4862, score: 0.4669}
  - name: wall_gap-hard-043
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 87
    start: {position: [20.996, 8.487], heading: 1.144}
    target: {center: [23.985, 44.183], radius: 2.0}
    obstacles:
      - {center: [29.914, 28.42], radius: 3.0}
      - {center: [26.924, 28.67], radius: 3.0}
      - {center: [23.935, 28.92], radius: 3.0}
      - {center: [20.945, 29.17], radius: 3.0}
      - {center: [17.956, 29.421], radius: 3.0}
      - {center: [14.966, 29.671], radius: 3.0}
      - {center: [11.977, 29.921], radius: 3.0}
      - {center: [8.987, 30.172], radius: 3.0}
      - {center: [5.997, 30.422], radius: 3.0}
      - {center: [3.008, 30.672], radius: 3.0}
      - {center: [0.018, 30.923], radius: 3.0}
      - {center: [40.875, 27.502], radius: 3.0}
      - {center: [43.865, 27.251], radius: 3.0}
      - {center: [46.855, 27.001], radius: 3.0}
      - {center: [49.844, 26.751], radius: 3.0}
    oracle: {waypoints: [[20.996, 8.487], [34.375, 25.875], [35.125, 28.375], [34.625, 30.625], [23.985, 44.183]], planned_length: 44.089, driven_length: 43.1942, optimal_time: 14.3981, step_limit: 87, oracle_steps: 44, min_clearance: 2.1637, buffer: 0.5}
    metrics: {closest_obstacle: 2.0047, average_visibility: 6.5799, dispersion: 1.6517, characteristic_dimension: 5.0323, tortuosity: 1.2308, score: 0.4355}
  - name: wall_gap-hard-044
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 120
    start: {position: [15.671, 39.608], heading: -0.944}
    target: {center: [25.24, 6.449], radius: 2.0}
    obstacles:
      - {center: [48.738, 28.322], radius: 3.0}
      - {center: [38.649, 25.41], radius: 3.0}
      - {center: [35.767, 24.579], radius: 3.0}
      - {center: [32.885, 23.747], radius: 3.0}
      - {center: [30.002, 22.915], radius: 3.0}
      - {center: [27.12, 22.083], radius: 3.0}
      - {center: [24.237, 21.251], radius: 3.0}
      - {center: [21.355, 20.42], radius: 3.0}
      - {center: [18.473, 19.588], radius: 3.0}
      - {center: [15.59, 18.756], radius: 3.0}
      - {center: [12.708, 17.924], radius: 3.0}
      - {center: [9.826, 17.092], radius: 3.0}
      - {center: [6.943, 16.261], radius: 3.0}
      - {center: [4.061, 15.429], radius: 3.0}
      - {center: [1.178, 14.597], radius: 3.0}
    oracle: {waypoints: [[15.671, 39.608], [41.625, 29.625], [43.375, 27.625], [43.875, 25.125], [43.125, 22.875], [39.625, 19.125], [25.24, 6.449]], planned_length: 59.6892, driven_length: 59.602, optimal_time: 19.8673, step_limit: 120, oracle_steps: 61, min_clearance: 1.7493, buffer: 0.5}
    metrics: {closest_obstacle: 2.0029, average_visibility: 6.5682, dispersion: 1.5167, characteristic_dimension: 4.5532, tortuosity: 1.7295, score: 0.4881}
  - name: wall_gap-hard-045
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 81
    start: {position: [8.058, 44.88], heading: -1.112}
    target: {center: [23.475, 14.333], radius: 2.0}
    obstacles:
      - {center: [10.63, 27.618], radius: 3.0}
      - {center: [13.308, 28.969], radius: 3.0}
      - {center: [15.986, 30.321], radius: 3.0}
      - {center: [18.665, 31.673], radius: 3.0}
      - {center: [21.343, 33.024], radius: 3.0}
      - {center: [24.021, 34.376], radius: 3.0}
      - {center: [26.699, 35.728], radius: 3.0}
      - {center: [29.378, 37.079], radius: 3.0}
      - {center: [32.056, 38.431], radius: 3.0}
      - {center: [34.734, 39.783], radius: 3.0}
      - {center: [37.412, 41.134], radius: 3.0}
      - {center: [40.091, 42.486], radius: 3.0}
      - {center: [42.769, 43.838], radius: 3.0}
      - {center: [45.447, 45.189], radius: 3.0}
      - {center: [48.125, 46.541], radius: 3.0}
      - {center: [1.256, 22.887], radius: 3.0}
    oracle: {waypoints: [[8.058, 44.88], [5.625, 28.125], [5.625, 26.125], [6.875, 24.125], [21.125, 14.375], [23.475, 14.333]], planned_length: 40.9059, driven_length: 40.4198, optimal_time: 13.4733, step_limit: 81, oracle_steps: 42, min_clearance: 1.7965, buffer: 0.5}
    metrics: {closest_obstacle: 2.0033, average_visibility: 6.5127, dispersion: 2.1455, characteristic_dimension: 4.5246, tortuosity: 1.1955, score: 0.4542}
  - name: wall_gap-hard-046
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [35.0, 44.308], heading: -1.619}
    target: {center: [38.857, 12.889], radius: 2.0}
    obstacles:
      - {center: [44.89, 32.028], radius: 3.0}
      - {center: [47.868, 32.393], radius: 3.0}
      - {center: [29.009, 30.078], radius: 3.0}
      - {center: [26.031, 29.713], radius: 3.0}
      - {center: [23.054, 29.347], radius: 3.0}
      - {center: [20.076, 28.982], radius: 3.0}
      - {center: [17.098, 28.616], radius: 3.0}
      - {center: [14.121, 28.251], radius: 3.0}
      - {center: [11.143, 27.885], radius: 3.0}
      - {center: [8.166, 27.52], radius: 3.0}
      - {center: [5.188, 27.154], radius: 3.0}
      - {center: [2.21, 26.789], radius: 3.0}
    oracle: {waypoints: [[35.0, 44.308], [38.857, 12.889]], planned_length: 31.6549, driven_length: 30.4689, optimal_time: 10.1563, step_limit: 61, oracle_steps: 31, min_clearance: 4.6511, buffer: 1.0}
    metrics: {closest_obstacle: 4.6805, average_visibility: 6.9139, dispersion: 1.5469, characteristic_dimension: 10.211, tortuosity: 1.0, score: 0.1944}
  - name: wall_gap-hard-047
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 61
    start: {position: [8.642, 42.834], heading: 0.341}
    target: {center: [40.653, 44.454], radius: 2.0}
    obstacles:
      - {center: [27.12, 49.643], radius: 3.0}
      - {center: [27.675, 38.657], radius: 3.0}
      - {center: [27.827, 35.66], radius: 3.0}
      - {center: [27.979, 32.664], radius: 3.0}
      - {center: [28.13, 29.668], radius: 3.0}
      - {center: [28.282, 26.672], radius: 3.0}
      - {center: [28.433, 23.676], radius: 3.0}
      - {center: [28.585, 20.68], radius: 3.0}
      - {center: [28.737, 17.683], radius: 3.0}
      - {center: [28.888, 14.687], radius: 3.0}
      - {center: [29.04, 11.691], radius: 3.0}
      - {center: [29.191, 8.695], radius: 3.0}
      - {center: [29.343, 5.699], radius: 3.0}
      - {center: [29.495, 2.703], radius: 3.0}
    oracle: {waypoints: [[8.642, 42.834], [40.653, 44.454]], planned_length: 32.052, driven_length: 30.3793, optimal_time: 10.1264, step_limit: 61, oracle_steps: 31, min_clearance: 2.162, buffer: 0.5}
    metrics: {closest_obstacle: 2.1344, average_visibility: 6.5403, dispersion: 2.9385, characteristic_dimension: 5.0154, tortuosity: 1.0, score: 0.4269}
  - name: wall_gap-hard-048
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 128
    start: {position: [20.73, 41.183], heading: -1.912}
    target: {center: [18.482, 6.751], radius: 2.0}
    obstacles:
      - {center: [49.574, 19.996], radius: 3.0}
      - {center: [39.096, 20.68], radius: 3.0}
      - {center: [36.102, 20.876], radius: 3.0}
      - {center: [33.109, 21.071], radius: 3.0}
      - {center: [30.115, 21.267], radius: 3.0}
      - {center: [27.121, 21.462], radius: 3.0}
      - {center: [24.128, 21.658], radius: 3.0}
      - {center: [21.134, 21.853], radius: 3.0}
      - {center: [18.141, 22.049], radius: 3.0}
      - {center: [15.147, 22.244], radius: 3.0}
      - {center: [12.153, 22.44], radius: 3.0}
      - {center: [9.16, 22.635], radius: 3.0}
      - {center: [6.166, 22.831], radius: 3.0}
      - {center: [3.172, 23.026], radius: 3.0}
      - {center: [0.179, 23.222], radius: 3.0}
    oracle: {waypoints: [[20.73, 41.183], [42.875, 24.125], [44.125, 22.125], [44.125, 19.375], [43.125, 17.625], [32.125, 6.875], [18.482, 6.751]], planned_length: 64.1013, driven_length: 63.6193, optimal_time: 21.2064, step_limit: 128, oracle_steps: 67, min_clearance: 1.8239, buffer: 0.5}
    metrics: {closest_obstacle: 2.0018, average_visibility: 6.6378, dispersion: 1.6744, characteristic_dimension: 4.5191, tortuosity: 1.8577, score: 0.4987}
  - name: wall_gap-hard-049
    dim: 2
    family: wall_gap
    tier: hard
    step_limit: 93
    start: {position: [27.506, 13.568], heading: 2.148}
    target: {center: [6.883, 35.946], radius: 2.0}
    obstacles:
      - {center: [26.581, 31.828], radius: 3.0}
      - {center: [24.375, 29.795], radius: 3.0}
      - {center: [22.169, 27.762], radius: 3.0}
      - {center: [19.963, 25.728], radius: 3.0}
      - {center: [17.757, 23.695], radius: 3.0}
      - {center: [15.551, 21.662], radius: 3.0}
      - {center: [13.345, 19.629], radius: 3.0}
      - {center: [11.139, 17.596], radius: 3.0}
      - {center: [8.933, 15.563], radius: 3.0}
      - {center: [6.727, 13.53], radius: 3.0}
      - {center: [4.52, 11.497], radius: 3.0}
      - {center: [2.314, 9.464], radius: 3.0}
      - {center: [0.108, 7.431], radius: 3.0}
      - {center: [34.67, 39.282], radius: 3.0}
      - {center: [36.876, 41.315], radius: 3.0}
      - {center: [39.082, 43.348], radius: 3.0}
      - {center: [41.288, 45.382], radius: 3.0}
      - {center: [43.494, 47.415], radius: 3.0}
      - {center: [45.7, 49.448], radius: 3.0}
    oracle: {waypoints: [[27.506, 13.568], [31.625, 31.375], [31.625, 33.125], [30.625, 34.875], [29.125, 36.375], [27.125, 36.875], [6.883, 35.946]], planned_length: 46.4889, driven_length: 46.0195, optimal_time: 15.3398, step_limit: 93, oracle_steps: 48, min_clearance: 1.9717, buffer: 0.5}
    metrics: {closest_obstacle: 2.0141, average_visibility: 6.5155, dispersion: 1.7433, characteristic_dimension: 5.0077, tortuosity: 1.5277, score: 0.4713}
