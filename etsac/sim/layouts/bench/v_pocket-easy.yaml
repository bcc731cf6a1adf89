layouts:
  - name: v_pocket-easy-000
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [24.794, 42.444], heading: -1.965}
    target: {center: [19.142, 9.165], radius: 2.0}
    obstacles:
      - {center: [21.478, 22.442], radius: 1.5}
      - {center: [20.114, 23.067], radius: 1.5}
      - {center: [18.751, 23.693], radius: 1.5}
      - {center: [17.388, 24.318], radius: 1.5}
      - {center: [16.024, 24.943], radius: 1.5}
      - {center: [22.971, 22.582], radius: 1.5}
      - {center: [24.465, 22.722], radius: 1.5}
      - {center: [25.958, 22.862], radius: 1.5}
      - {center: [27.452, 23.002], radius: 1.5}
    oracle: {waypoints: [[24.794, 42.444], [32.5, 23.375], [32.25, 21.5], [31.25, 19.75], [19.142, 9.165]], planned_length: 40.5568, driven_length: 40.0081, optimal_time: 13.336, step_limit: 81, oracle_steps: 44, min_clearance: 3.4119, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3213, average_visibility: 6.8667, dispersion: 0.9878, characteristic_dimension: 10.3225, tortuosity: 1.2015, trap_depth: 1.5734, score: 0.2564}
  - name: v_pocket-easy-001
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 79
    start: {position: [18.523, 39.92], heading: -0.957}
    target: {center: [25.212, 6.807], radius: 2.0}
    obstacles:
      - {center: [23.566, 17.725], radius: 1.5}
      - {center: [22.069, 17.818], radius: 1.5}
      - {center: [20.572, 17.912], radius: 1.5}
      - {center: [19.074, 18.006], radius: 1.5}
      - {center: [17.577, 18.099], radius: 1.5}
      - {center: [24.909, 18.392], radius: 1.5}
      - {center: [26.252, 19.059], radius: 1.5}
      - {center: [27.596, 19.727], radius: 1.5}
      - {center: [28.939, 20.394], radius: 1.5}
    oracle: {waypoints: [[18.523, 39.92], [12.5, 17.875], [13.375, 15.375], [23.375, 6.875], [25.212, 6.807]], planned_length: 40.4643, driven_length: 39.2778, optimal_time: 13.0926, step_limit: 79, oracle_steps: 44, min_clearance: 3.5179, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2971, average_visibility: 6.8683, dispersion: 1.1043, characteristic_dimension: 10.3088, tortuosity: 1.1978, trap_depth: 1.7498, score: 0.2635}
  - name: v_pocket-easy-002
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [27.508, 42.643], heading: -2.128}
    target: {center: [22.367, 11.46], radius: 2.0}
    obstacles:
      - {center: [22.753, 21.495], radius: 1.5}
      - {center: [21.387, 22.114], radius: 1.5}
      - {center: [20.02, 22.732], radius: 1.5}
      - {center: [18.654, 23.351], radius: 1.5}
      - {center: [17.287, 23.97], radius: 1.5}
      - {center: [24.246, 21.642], radius: 1.5}
      - {center: [25.738, 21.79], radius: 1.5}
      - {center: [27.231, 21.937], radius: 1.5}
      - {center: [28.724, 22.084], radius: 1.5}
    oracle: {waypoints: [[27.508, 42.643], [33.75, 22.125], [33.125, 19.625], [28.375, 15.875], [22.367, 11.46]], planned_length: 37.531, driven_length: 36.5176, optimal_time: 12.1725, step_limit: 74, oracle_steps: 41, min_clearance: 3.4279, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1583, average_visibility: 6.8413, dispersion: 1.1316, characteristic_dimension: 10.179, tortuosity: 1.1875, trap_depth: 2.1232, score: 0.2785}
  - name: v_pocket-easy-003
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [22.462, 39.141], heading: -1.265}
    target: {center: [29.477, 7.843], radius: 2.0}
    obstacles:
      - {center: [26.559, 20.523], radius: 1.5}
      - {center: [25.06, 20.585], radius: 1.5}
      - {center: [23.562, 20.647], radius: 1.5}
      - {center: [22.063, 20.709], radius: 1.5}
      - {center: [20.564, 20.771], radius: 1.5}
      - {center: [27.888, 21.219], radius: 1.5}
      - {center: [29.217, 21.914], radius: 1.5}
      - {center: [30.546, 22.61], radius: 1.5}
      - {center: [31.875, 23.306], radius: 1.5}
    oracle: {waypoints: [[22.462, 39.141], [36.125, 26.0], [36.875, 23.875], [36.75, 22.125], [29.477, 7.843]], planned_length: 38.992, driven_length: 37.9312, optimal_time: 12.6437, step_limit: 76, oracle_steps: 41, min_clearance: 3.3229, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3816, average_visibility: 6.8597, dispersion: 1.0446, characteristic_dimension: 10.3906, tortuosity: 1.2157, trap_depth: 1.3087, score: 0.2502}
  - name: v_pocket-easy-004
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [34.755, 38.638], heading: -1.839}
    target: {center: [13.041, 14.087], radius: 2.0}
    obstacles:
      - {center: [21.488, 22.634], radius: 1.5}
      - {center: [20.66, 23.885], radius: 1.5}
      - {center: [19.832, 25.136], radius: 1.5}
      - {center: [19.003, 26.386], radius: 1.5}
      - {center: [18.175, 27.637], radius: 1.5}
      - {center: [22.83, 21.965], radius: 1.5}
      - {center: [24.173, 21.296], radius: 1.5}
      - {center: [25.515, 20.627], radius: 1.5}
      - {center: [26.858, 19.958], radius: 1.5}
    oracle: {waypoints: [[34.755, 38.638], [15.5, 31.875], [13.125, 27.875], [13.041, 14.087]], planned_length: 38.8484, driven_length: 37.7307, optimal_time: 12.5769, step_limit: 76, oracle_steps: 42, min_clearance: 3.1882, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9638, average_visibility: 6.8603, dispersion: 1.0064, characteristic_dimension: 9.9951, tortuosity: 1.1853, trap_depth: 2.5965, score: 0.2952}
  - name: v_pocket-easy-005
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [9.206, 19.345], heading: -0.14}
    target: {center: [41.529, 28.414], radius: 2.0}
    obstacles:
      - {center: [28.969, 26.181], radius: 1.5}
      - {center: [28.987, 24.681], radius: 1.5}
      - {center: [29.004, 23.181], radius: 1.5}
      - {center: [29.022, 21.681], radius: 1.5}
      - {center: [29.039, 20.181], radius: 1.5}
      - {center: [28.204, 27.471], radius: 1.5}
      - {center: [27.439, 28.761], radius: 1.5}
      - {center: [26.673, 30.051], radius: 1.5}
      - {center: [25.908, 31.341], radius: 1.5}
    oracle: {waypoints: [[9.206, 19.345], [28.875, 15.125], [30.5, 15.375], [32.75, 16.75], [41.529, 28.414]], planned_length: 38.9962, driven_length: 37.6073, optimal_time: 12.5358, step_limit: 76, oracle_steps: 40, min_clearance: 3.4344, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3628, average_visibility: 6.8761, dispersion: 1.0191, characteristic_dimension: 10.404, tortuosity: 1.1616, trap_depth: 0.7143, score: 0.2291}
  - name: v_pocket-easy-006
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [33.096, 37.509], heading: -2.059}
    target: {center: [13.027, 12.112], radius: 2.0}
    obstacles:
      - {center: [20.262, 23.146], radius: 1.5}
      - {center: [19.366, 24.349], radius: 1.5}
      - {center: [18.47, 25.552], radius: 1.5}
      - {center: [17.574, 26.755], radius: 1.5}
      - {center: [16.678, 27.957], radius: 1.5}
      - {center: [21.64, 22.552], radius: 1.5}
      - {center: [23.017, 21.958], radius: 1.5}
      - {center: [24.395, 21.365], radius: 1.5}
      - {center: [25.772, 20.771], radius: 1.5}
    oracle: {waypoints: [[33.096, 37.509], [30.375, 18.75], [28.75, 16.75], [18.125, 12.125], [13.027, 12.112]], planned_length: 38.2183, driven_length: 37.0001, optimal_time: 12.3334, step_limit: 75, oracle_steps: 40, min_clearance: 3.2264, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3469, average_visibility: 6.878, dispersion: 1.0, characteristic_dimension: 10.3679, tortuosity: 1.1807, trap_depth: 2.313, score: 0.27}
  - name: v_pocket-easy-007
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [14.514, 16.418], heading: 1.177}
    target: {center: [39.417, 35.523], radius: 2.0}
    obstacles:
      - {center: [29.121, 28.691], radius: 1.5}
      - {center: [29.695, 27.305], radius: 1.5}
      - {center: [30.269, 25.919], radius: 1.5}
      - {center: [30.843, 24.533], radius: 1.5}
      - {center: [31.416, 23.147], radius: 1.5}
      - {center: [27.931, 29.604], radius: 1.5}
      - {center: [26.741, 30.517], radius: 1.5}
      - {center: [25.551, 31.431], radius: 1.5}
      - {center: [24.361, 32.344], radius: 1.5}
    oracle: {waypoints: [[14.514, 16.418], [33.0, 18.375], [34.75, 19.375], [39.375, 26.625], [39.417, 35.523]], planned_length: 38.1026, driven_length: 37.0563, optimal_time: 12.3521, step_limit: 75, oracle_steps: 42, min_clearance: 3.3951, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.34, average_visibility: 6.8857, dispersion: 0.961, characteristic_dimension: 10.3934, tortuosity: 1.2139, trap_depth: 2.4619, score: 0.2763}
  - name: v_pocket-easy-008
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 73
    start: {position: [12.136, 34.163], heading: 0.038}
    target: {center: [43.72, 35.957], radius: 2.0}
    obstacles:
      - {center: [33.105, 33.998], radius: 1.5}
      - {center: [32.8, 32.529], radius: 1.5}
      - {center: [32.494, 31.06], radius: 1.5}
      - {center: [32.189, 29.592], radius: 1.5}
      - {center: [31.883, 28.123], radius: 1.5}
      - {center: [32.635, 35.422], radius: 1.5}
      - {center: [32.166, 36.847], radius: 1.5}
      - {center: [31.696, 38.271], radius: 1.5}
      - {center: [31.226, 39.696], radius: 1.5}
    oracle: {waypoints: [[12.136, 34.163], [29.75, 44.5], [32.125, 44.625], [34.5, 43.5], [43.72, 35.957]], planned_length: 37.3418, driven_length: 36.0378, optimal_time: 12.0126, step_limit: 73, oracle_steps: 39, min_clearance: 3.4522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3396, average_visibility: 6.8241, dispersion: 1.6159, characteristic_dimension: 8.804, tortuosity: 1.1804, trap_depth: 1.9298, score: 0.2989}
  - name: v_pocket-easy-009
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [9.706, 14.961], heading: 0.008}
    target: {center: [39.385, 30.094], radius: 2.0}
    obstacles:
      - {center: [29.061, 23.546], radius: 1.5}
      - {center: [29.373, 22.079], radius: 1.5}
      - {center: [29.685, 20.612], radius: 1.5}
      - {center: [29.998, 19.145], radius: 1.5}
      - {center: [30.31, 17.678], radius: 1.5}
      - {center: [28.057, 24.661], radius: 1.5}
      - {center: [27.053, 25.775], radius: 1.5}
      - {center: [26.049, 26.89], radius: 1.5}
      - {center: [25.045, 28.004], radius: 1.5}
    oracle: {waypoints: [[9.706, 14.961], [21.875, 31.875], [23.875, 32.875], [27.0, 32.625], [39.385, 30.094]], planned_length: 38.8487, driven_length: 38.3419, optimal_time: 12.7806, step_limit: 77, oracle_steps: 42, min_clearance: 3.4735, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2623, average_visibility: 6.867, dispersion: 1.0318, characteristic_dimension: 10.2731, tortuosity: 1.1661, trap_depth: 0.2064, score: 0.2231}
  - name: v_pocket-easy-010
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [21.176, 40.284], heading: -0.855}
    target: {center: [37.307, 13.974], radius: 2.0}
    obstacles:
      - {center: [30.8, 24.319], radius: 1.5}
      - {center: [29.362, 23.892], radius: 1.5}
      - {center: [27.924, 23.466], radius: 1.5}
      - {center: [26.485, 23.04], radius: 1.5}
      - {center: [25.047, 22.613], radius: 1.5}
      - {center: [31.832, 25.407], radius: 1.5}
      - {center: [32.864, 26.495], radius: 1.5}
      - {center: [33.897, 27.584], radius: 1.5}
      - {center: [34.929, 28.672], radius: 1.5}
    oracle: {waypoints: [[21.176, 40.284], [20.125, 21.625], [20.75, 20.0], [28.125, 13.875], [37.307, 13.974]], planned_length: 39.1989, driven_length: 38.5596, optimal_time: 12.8532, step_limit: 78, oracle_steps: 44, min_clearance: 3.298, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2564, average_visibility: 6.8853, dispersion: 0.8987, characteristic_dimension: 10.27, tortuosity: 1.2702, trap_depth: 2.4541, score: 0.2853}
  - name: v_pocket-easy-011
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [15.714, 37.752], heading: -1.307}
    target: {center: [19.942, 6.522], radius: 2.0}
    obstacles:
      - {center: [17.427, 19.045], radius: 1.5}
      - {center: [15.939, 19.236], radius: 1.5}
      - {center: [14.451, 19.426], radius: 1.5}
      - {center: [12.963, 19.616], radius: 1.5}
      - {center: [11.476, 19.807], radius: 1.5}
      - {center: [18.811, 19.624], radius: 1.5}
      - {center: [20.195, 20.203], radius: 1.5}
      - {center: [21.578, 20.782], radius: 1.5}
      - {center: [22.962, 21.362], radius: 1.5}
    oracle: {waypoints: [[15.714, 37.752], [27.625, 23.25], [27.875, 20.375], [19.942, 6.522]], planned_length: 37.616, driven_length: 36.8391, optimal_time: 12.2797, step_limit: 74, oracle_steps: 40, min_clearance: 3.1807, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2544, average_visibility: 6.8518, dispersion: 1.1316, characteristic_dimension: 10.2837, tortuosity: 1.1936, trap_depth: 1.4834, score: 0.2593}
  - name: v_pocket-easy-012
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [27.194, 13.067], heading: 1.457}
    target: {center: [23.36, 43.233], radius: 2.0}
    obstacles:
      - {center: [24.576, 34.014], radius: 1.5}
      - {center: [26.062, 33.812], radius: 1.5}
      - {center: [27.549, 33.609], radius: 1.5}
      - {center: [29.035, 33.407], radius: 1.5}
      - {center: [30.521, 33.204], radius: 1.5}
      - {center: [23.188, 33.446], radius: 1.5}
      - {center: [21.799, 32.879], radius: 1.5}
      - {center: [20.411, 32.311], radius: 1.5}
      - {center: [19.023, 31.743], radius: 1.5}
    oracle: {waypoints: [[27.194, 13.067], [14.375, 29.875], [14.125, 32.75], [15.125, 34.875], [23.36, 43.233]], planned_length: 38.1062, driven_length: 37.1956, optimal_time: 12.3985, step_limit: 75, oracle_steps: 41, min_clearance: 3.4781, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2928, average_visibility: 6.8267, dispersion: 1.2468, characteristic_dimension: 10.3051, tortuosity: 1.2531, trap_depth: 2.6003, score: 0.294}
  - name: v_pocket-easy-013
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [38.587, 34.579], heading: -2.577}
    target: {center: [12.58, 14.43], radius: 2.0}
    obstacles:
      - {center: [20.977, 22.13], radius: 1.5}
      - {center: [20.397, 23.513], radius: 1.5}
      - {center: [19.816, 24.897], radius: 1.5}
      - {center: [19.236, 26.28], radius: 1.5}
      - {center: [18.656, 27.663], radius: 1.5}
      - {center: [22.172, 21.223], radius: 1.5}
      - {center: [23.366, 20.315], radius: 1.5}
      - {center: [24.56, 19.407], radius: 1.5}
      - {center: [25.754, 18.5], radius: 1.5}
    oracle: {waypoints: [[38.587, 34.579], [29.875, 15.625], [27.375, 13.75], [12.58, 14.43]], planned_length: 38.7959, driven_length: 37.5205, optimal_time: 12.5068, step_limit: 76, oracle_steps: 41, min_clearance: 3.396, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1707, average_visibility: 6.8529, dispersion: 1.0573, characteristic_dimension: 10.1752, tortuosity: 1.1792, trap_depth: 2.4484, score: 0.2831}
  - name: v_pocket-easy-014
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [8.026, 27.567], heading: 0.133}
    target: {center: [38.875, 18.056], radius: 2.0}
    obstacles:
      - {center: [28.089, 22.059], radius: 1.5}
      - {center: [27.291, 20.789], radius: 1.5}
      - {center: [26.493, 19.519], radius: 1.5}
      - {center: [25.696, 18.249], radius: 1.5}
      - {center: [24.898, 16.979], radius: 1.5}
      - {center: [28.145, 23.558], radius: 1.5}
      - {center: [28.201, 25.057], radius: 1.5}
      - {center: [28.257, 26.556], radius: 1.5}
      - {center: [28.313, 28.055], radius: 1.5}
    oracle: {waypoints: [[8.026, 27.567], [22.375, 12.625], [24.375, 12.0], [26.875, 12.375], [38.875, 18.056]], planned_length: 38.6163, driven_length: 38.1236, optimal_time: 12.7079, step_limit: 77, oracle_steps: 42, min_clearance: 3.4607, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3368, average_visibility: 6.8584, dispersion: 1.0385, characteristic_dimension: 10.3368, tortuosity: 1.1962, trap_depth: 0.3892, score: 0.2281}
  - name: v_pocket-easy-015
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [12.378, 32.063], heading: -0.235}
    target: {center: [43.892, 35.647], radius: 2.0}
    obstacles:
      - {center: [32.64, 33.851], radius: 1.5}
      - {center: [32.418, 32.367], radius: 1.5}
      - {center: [32.196, 30.884], radius: 1.5}
      - {center: [31.974, 29.4], radius: 1.5}
      - {center: [31.752, 27.917], radius: 1.5}
      - {center: [32.091, 35.247], radius: 1.5}
      - {center: [31.541, 36.642], radius: 1.5}
      - {center: [30.992, 38.038], radius: 1.5}
      - {center: [30.442, 39.434], radius: 1.5}
    oracle: {waypoints: [[12.378, 32.063], [29.0, 44.25], [31.25, 44.375], [33.75, 43.25], [43.892, 35.647]], planned_length: 38.2813, driven_length: 37.1678, optimal_time: 12.3893, step_limit: 75, oracle_steps: 41, min_clearance: 3.3251, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2367, average_visibility: 6.8303, dispersion: 1.5613, characteristic_dimension: 9.0676, tortuosity: 1.207, trap_depth: 1.9134, score: 0.2995}
  - name: v_pocket-easy-016
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [8.93, 30.885], heading: 0.378}
    target: {center: [40.949, 34.692], radius: 2.0}
    obstacles:
      - {center: [28.867, 33.85], radius: 1.5}
      - {center: [28.653, 32.365], radius: 1.5}
      - {center: [28.438, 30.881], radius: 1.5}
      - {center: [28.224, 29.396], radius: 1.5}
      - {center: [28.009, 27.911], radius: 1.5}
      - {center: [28.311, 35.243], radius: 1.5}
      - {center: [27.754, 36.636], radius: 1.5}
      - {center: [27.197, 38.028], radius: 1.5}
      - {center: [26.641, 39.421], radius: 1.5}
    oracle: {waypoints: [[8.93, 30.885], [27.0, 23.0], [29.5, 23.125], [31.75, 24.5], [40.949, 34.692]], planned_length: 38.5849, driven_length: 37.464, optimal_time: 12.488, step_limit: 75, oracle_steps: 41, min_clearance: 3.4682, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3548, average_visibility: 6.8634, dispersion: 1.0256, characteristic_dimension: 10.3627, tortuosity: 1.1966, trap_depth: 2.2006, score: 0.27}
  - name: v_pocket-easy-017
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [19.626, 7.012], heading: 1.988}
    target: {center: [20.227, 38.643], radius: 2.0}
    obstacles:
      - {center: [19.583, 27.819], radius: 1.5}
      - {center: [21.024, 27.403], radius: 1.5}
      - {center: [22.465, 26.987], radius: 1.5}
      - {center: [23.906, 26.572], radius: 1.5}
      - {center: [25.348, 26.156], radius: 1.5}
      - {center: [18.127, 27.458], radius: 1.5}
      - {center: [16.671, 27.097], radius: 1.5}
      - {center: [15.215, 26.737], radius: 1.5}
      - {center: [13.759, 26.376], radius: 1.5}
    oracle: {waypoints: [[19.626, 7.012], [30.25, 25.125], [30.125, 27.75], [29.0, 29.625], [20.227, 38.643]], planned_length: 38.3947, driven_length: 37.2664, optimal_time: 12.4221, step_limit: 75, oracle_steps: 42, min_clearance: 3.3805, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2501, average_visibility: 6.85, dispersion: 1.0968, characteristic_dimension: 10.2835, tortuosity: 1.2136, trap_depth: 2.6691, score: 0.2892}
  - name: v_pocket-easy-018
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [41.62, 22.832], heading: 2.689}
    target: {center: [10.113, 34.918], radius: 2.0}
    obstacles:
      - {center: [22.398, 29.983], radius: 1.5}
      - {center: [23.279, 31.196], radius: 1.5}
      - {center: [24.161, 32.41], radius: 1.5}
      - {center: [25.042, 33.624], radius: 1.5}
      - {center: [25.924, 34.837], radius: 1.5}
      - {center: [22.241, 28.491], radius: 1.5}
      - {center: [22.085, 26.999], radius: 1.5}
      - {center: [21.928, 25.507], radius: 1.5}
      - {center: [21.772, 24.015], radius: 1.5}
    oracle: {waypoints: [[41.62, 22.832], [28.875, 38.875], [26.875, 39.75], [24.875, 39.75], [10.113, 34.918]], planned_length: 40.2051, driven_length: 38.826, optimal_time: 12.942, step_limit: 78, oracle_steps: 42, min_clearance: 3.3618, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3228, average_visibility: 6.8698, dispersion: 0.9877, characteristic_dimension: 10.3456, tortuosity: 1.1914, trap_depth: 0.0054, score: 0.2174}
  - name: v_pocket-easy-019
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [9.303, 33.89], heading: -0.715}
    target: {center: [39.126, 20.89], radius: 2.0}
    obstacles:
      - {center: [27.651, 26.827], radius: 1.5}
      - {center: [26.716, 25.654], radius: 1.5}
      - {center: [25.781, 24.481], radius: 1.5}
      - {center: [24.846, 23.308], radius: 1.5}
      - {center: [23.912, 22.135], radius: 1.5}
      - {center: [27.874, 28.31], radius: 1.5}
      - {center: [28.097, 29.794], radius: 1.5}
      - {center: [28.32, 31.277], radius: 1.5}
      - {center: [28.543, 32.76], radius: 1.5}
    oracle: {waypoints: [[9.303, 33.89], [20.75, 18.25], [22.75, 17.25], [25.5, 17.375], [39.126, 20.89]], planned_length: 38.4425, driven_length: 37.6331, optimal_time: 12.5444, step_limit: 76, oracle_steps: 40, min_clearance: 3.2394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3273, average_visibility: 6.8672, dispersion: 1.0323, characteristic_dimension: 10.3352, tortuosity: 1.1816, trap_depth: 0.0019, score: 0.2172}
  - name: v_pocket-easy-020
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [41.624, 27.956], heading: -2.866}
    target: {center: [10.506, 24.382], radius: 2.0}
    obstacles:
      - {center: [21.358, 25.81], radius: 1.5}
      - {center: [21.578, 27.294], radius: 1.5}
      - {center: [21.799, 28.778], radius: 1.5}
      - {center: [22.019, 30.261], radius: 1.5}
      - {center: [22.24, 31.745], radius: 1.5}
      - {center: [21.909, 24.415], radius: 1.5}
      - {center: [22.46, 23.02], radius: 1.5}
      - {center: [23.011, 21.625], radius: 1.5}
      - {center: [23.562, 20.23], radius: 1.5}
    oracle: {waypoints: [[41.624, 27.956], [25.25, 15.5], [22.875, 15.25], [20.5, 16.25], [10.506, 24.382]], planned_length: 38.4228, driven_length: 37.949, optimal_time: 12.6497, step_limit: 76, oracle_steps: 41, min_clearance: 3.2856, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2874, average_visibility: 6.8479, dispersion: 1.1355, characteristic_dimension: 10.3206, tortuosity: 1.2267, trap_depth: 2.5013, score: 0.2859}
  - name: v_pocket-easy-021
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [15.921, 14.43], heading: 1.073}
    target: {center: [31.715, 40.044], radius: 2.0}
    obstacles:
      - {center: [27.325, 31.29], radius: 1.5}
      - {center: [28.355, 30.199], radius: 1.5}
      - {center: [29.384, 29.109], radius: 1.5}
      - {center: [30.414, 28.018], radius: 1.5}
      - {center: [31.443, 26.927], radius: 1.5}
      - {center: [25.888, 31.72], radius: 1.5}
      - {center: [24.451, 32.15], radius: 1.5}
      - {center: [23.014, 32.58], radius: 1.5}
      - {center: [21.577, 33.01], radius: 1.5}
    oracle: {waypoints: [[15.921, 14.43], [16.875, 34.75], [18.25, 36.75], [26.625, 40.125], [31.715, 40.044]], planned_length: 36.8896, driven_length: 35.8162, optimal_time: 11.9387, step_limit: 72, oracle_steps: 40, min_clearance: 3.2926, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2126, average_visibility: 6.8517, dispersion: 1.0738, characteristic_dimension: 10.2126, tortuosity: 1.2259, trap_depth: 2.551, score: 0.2895}
  - name: v_pocket-easy-022
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 78
    start: {position: [35.566, 38.153], heading: -2.391}
    target: {center: [18.719, 11.977], radius: 2.0}
    obstacles:
      - {center: [24.684, 20.921], radius: 1.5}
      - {center: [23.676, 22.032], radius: 1.5}
      - {center: [22.668, 23.142], radius: 1.5}
      - {center: [21.659, 24.253], radius: 1.5}
      - {center: [20.651, 25.363], radius: 1.5}
      - {center: [26.113, 20.463], radius: 1.5}
      - {center: [27.541, 20.006], radius: 1.5}
      - {center: [28.969, 19.548], radius: 1.5}
      - {center: [30.398, 19.09], radius: 1.5}
    oracle: {waypoints: [[35.566, 38.153], [35.25, 17.875], [34.25, 15.875], [28.625, 11.875], [18.719, 11.977]], planned_length: 39.3253, driven_length: 38.8764, optimal_time: 12.9588, step_limit: 78, oracle_steps: 43, min_clearance: 3.4745, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3535, average_visibility: 6.8853, dispersion: 1.0189, characteristic_dimension: 10.3727, tortuosity: 1.2633, trap_depth: 1.8799, score: 0.2689}
  - name: v_pocket-easy-023
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [8.849, 16.324], heading: 0.43}
    target: {center: [39.476, 26.104], radius: 2.0}
    obstacles:
      - {center: [29.378, 23.088], radius: 1.5}
      - {center: [29.449, 21.59], radius: 1.5}
      - {center: [29.52, 20.092], radius: 1.5}
      - {center: [29.591, 18.593], radius: 1.5}
      - {center: [29.662, 17.095], radius: 1.5}
      - {center: [28.568, 24.351], radius: 1.5}
      - {center: [27.757, 25.613], radius: 1.5}
      - {center: [26.946, 26.875], radius: 1.5}
      - {center: [26.136, 28.137], radius: 1.5}
    oracle: {waypoints: [[8.849, 16.324], [23.25, 32.25], [25.75, 33.125], [29.0, 32.25], [39.476, 26.104]], planned_length: 39.6317, driven_length: 38.2672, optimal_time: 12.7557, step_limit: 77, oracle_steps: 41, min_clearance: 3.5054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2176, average_visibility: 6.8483, dispersion: 1.0875, characteristic_dimension: 10.2439, tortuosity: 1.2327, trap_depth: 0.7878, score: 0.248}
  - name: v_pocket-easy-024
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [12.211, 35.632], heading: -0.864}
    target: {center: [34.154, 14.989], radius: 2.0}
    obstacles:
      - {center: [27.789, 22.257], radius: 1.5}
      - {center: [26.514, 21.468], radius: 1.5}
      - {center: [25.238, 20.679], radius: 1.5}
      - {center: [23.963, 19.89], radius: 1.5}
      - {center: [22.687, 19.1], radius: 1.5}
      - {center: [28.499, 23.579], radius: 1.5}
      - {center: [29.209, 24.9], radius: 1.5}
      - {center: [29.919, 26.221], radius: 1.5}
      - {center: [30.629, 27.543], radius: 1.5}
    oracle: {waypoints: [[12.211, 35.632], [18.375, 16.5], [21.0, 14.375], [34.154, 14.989]], planned_length: 36.6461, driven_length: 35.6342, optimal_time: 11.8781, step_limit: 72, oracle_steps: 39, min_clearance: 3.3392, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1414, average_visibility: 6.8253, dispersion: 1.1486, characteristic_dimension: 10.1457, tortuosity: 1.2164, trap_depth: 2.3883, score: 0.2899}
  - name: v_pocket-easy-025
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [25.836, 11.723], heading: 1.515}
    target: {center: [17.326, 40.771], radius: 2.0}
    obstacles:
      - {center: [20.246, 32.036], radius: 1.5}
      - {center: [21.745, 32.071], radius: 1.5}
      - {center: [23.245, 32.106], radius: 1.5}
      - {center: [24.745, 32.141], radius: 1.5}
      - {center: [26.244, 32.176], radius: 1.5}
      - {center: [18.965, 31.256], radius: 1.5}
      - {center: [17.683, 30.477], radius: 1.5}
      - {center: [16.402, 29.697], radius: 1.5}
      - {center: [15.121, 28.917], radius: 1.5}
    oracle: {waypoints: [[25.836, 11.723], [10.875, 26.25], [10.125, 28.625], [11.0, 31.75], [17.326, 40.771]], planned_length: 37.6072, driven_length: 36.7264, optimal_time: 12.2421, step_limit: 74, oracle_steps: 41, min_clearance: 3.5151, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2327, average_visibility: 6.8296, dispersion: 1.1974, characteristic_dimension: 10.2561, tortuosity: 1.2424, trap_depth: 1.3368, score: 0.2642}
  - name: v_pocket-easy-026
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [41.137, 29.943], heading: 3.122}
    target: {center: [8.977, 30.367], radius: 2.0}
    obstacles:
      - {center: [19.663, 29.543], radius: 1.5}
      - {center: [20.07, 30.987], radius: 1.5}
      - {center: [20.478, 32.43], radius: 1.5}
      - {center: [20.885, 33.874], radius: 1.5}
      - {center: [21.292, 35.318], radius: 1.5}
      - {center: [20.032, 28.089], radius: 1.5}
      - {center: [20.401, 26.635], radius: 1.5}
      - {center: [20.77, 25.181], radius: 1.5}
      - {center: [21.139, 23.727], radius: 1.5}
    oracle: {waypoints: [[41.137, 29.943], [22.125, 40.25], [19.875, 40.125], [17.875, 39.0], [8.977, 30.367]], planned_length: 38.572, driven_length: 37.9959, optimal_time: 12.6653, step_limit: 76, oracle_steps: 41, min_clearance: 3.3407, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2339, average_visibility: 6.8515, dispersion: 1.0769, characteristic_dimension: 10.2516, tortuosity: 1.1993, trap_depth: 2.2914, score: 0.2791}
  - name: v_pocket-easy-027
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [33.255, 10.738], heading: 1.791}
    target: {center: [14.184, 38.073], radius: 2.0}
    obstacles:
      - {center: [20.168, 28.146], radius: 1.5}
      - {center: [21.579, 28.657], radius: 1.5}
      - {center: [22.989, 29.167], radius: 1.5}
      - {center: [24.4, 29.678], radius: 1.5}
      - {center: [25.81, 30.188], radius: 1.5}
      - {center: [19.202, 26.999], radius: 1.5}
      - {center: [18.236, 25.851], radius: 1.5}
      - {center: [17.27, 24.704], radius: 1.5}
      - {center: [16.304, 23.556], radius: 1.5}
    oracle: {waypoints: [[33.255, 10.738], [30.375, 32.25], [28.75, 34.25], [19.125, 38.125], [14.184, 38.073]], planned_length: 39.5979, driven_length: 38.1903, optimal_time: 12.7301, step_limit: 77, oracle_steps: 41, min_clearance: 3.2783, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2992, average_visibility: 6.8744, dispersion: 0.975, characteristic_dimension: 10.331, tortuosity: 1.188, trap_depth: 2.5559, score: 0.2783}
  - name: v_pocket-easy-028
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [17.313, 14.119], heading: 1.332}
    target: {center: [36.903, 37.824], radius: 2.0}
    obstacles:
      - {center: [29.481, 29.658], radius: 1.5}
      - {center: [30.35, 28.436], radius: 1.5}
      - {center: [31.22, 27.213], radius: 1.5}
      - {center: [32.089, 25.991], radius: 1.5}
      - {center: [32.959, 24.769], radius: 1.5}
      - {center: [28.116, 30.282], radius: 1.5}
      - {center: [26.752, 30.905], radius: 1.5}
      - {center: [25.388, 31.529], radius: 1.5}
      - {center: [24.024, 32.153], radius: 1.5}
    oracle: {waypoints: [[17.313, 14.119], [36.0, 20.75], [37.625, 22.875], [37.875, 25.75], [36.903, 37.824]], planned_length: 37.5026, driven_length: 36.7379, optimal_time: 12.246, step_limit: 74, oracle_steps: 41, min_clearance: 3.35, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3051, average_visibility: 6.8479, dispersion: 1.1053, characteristic_dimension: 10.3123, tortuosity: 1.2195, trap_depth: 2.6584, score: 0.2878}
  - name: v_pocket-easy-029
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [36.305, 36.999], heading: -2.892}
    target: {center: [11.934, 18.281], radius: 2.0}
    obstacles:
      - {center: [20.002, 24.383], radius: 1.5}
      - {center: [19.428, 25.768], radius: 1.5}
      - {center: [18.853, 27.154], radius: 1.5}
      - {center: [18.278, 28.54], radius: 1.5}
      - {center: [17.704, 29.925], radius: 1.5}
      - {center: [21.193, 23.47], radius: 1.5}
      - {center: [22.383, 22.558], radius: 1.5}
      - {center: [23.574, 21.645], radius: 1.5}
      - {center: [24.764, 20.732], radius: 1.5}
    oracle: {waypoints: [[36.305, 36.999], [16.375, 34.75], [14.125, 33.5], [11.875, 28.625], [11.934, 18.281]], planned_length: 38.3438, driven_length: 37.2922, optimal_time: 12.4307, step_limit: 75, oracle_steps: 40, min_clearance: 3.3896, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2478, average_visibility: 6.8593, dispersion: 1.1484, characteristic_dimension: 10.254, tortuosity: 1.2478, trap_depth: 2.9496, score: 0.3011}
  - name: v_pocket-easy-030
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [22.689, 40.749], heading: -1.557}
    target: {center: [28.269, 8.835], radius: 2.0}
    obstacles:
      - {center: [25.095, 19.392], radius: 1.5}
      - {center: [23.601, 19.525], radius: 1.5}
      - {center: [22.107, 19.658], radius: 1.5}
      - {center: [20.613, 19.791], radius: 1.5}
      - {center: [19.118, 19.924], radius: 1.5}
      - {center: [26.455, 20.024], radius: 1.5}
      - {center: [27.816, 20.656], radius: 1.5}
      - {center: [29.176, 21.288], radius: 1.5}
      - {center: [30.536, 21.92], radius: 1.5}
    oracle: {waypoints: [[22.689, 40.749], [35.125, 24.0], [35.5, 21.25], [34.875, 19.375], [28.269, 8.835]], planned_length: 38.052, driven_length: 37.0731, optimal_time: 12.3577, step_limit: 75, oracle_steps: 40, min_clearance: 3.5731, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3286, average_visibility: 6.8646, dispersion: 1.0779, characteristic_dimension: 10.364, tortuosity: 1.1745, trap_depth: 1.2065, score: 0.2455}
  - name: v_pocket-easy-031
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [12.95, 37.496], heading: -0.28}
    target: {center: [36.008, 14.03], radius: 2.0}
    obstacles:
      - {center: [26.571, 21.502], radius: 1.5}
      - {center: [25.265, 20.763], radius: 1.5}
      - {center: [23.959, 20.024], radius: 1.5}
      - {center: [22.654, 19.286], radius: 1.5}
      - {center: [21.348, 18.547], radius: 1.5}
      - {center: [27.332, 22.794], radius: 1.5}
      - {center: [28.093, 24.086], radius: 1.5}
      - {center: [28.855, 25.379], radius: 1.5}
      - {center: [29.616, 26.671], radius: 1.5}
    oracle: {waypoints: [[12.95, 37.496], [32.375, 30.875], [36.125, 25.625], [36.008, 14.03]], planned_length: 38.5697, driven_length: 37.1632, optimal_time: 12.3877, step_limit: 75, oracle_steps: 40, min_clearance: 3.4087, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1889, average_visibility: 6.8922, dispersion: 0.9231, characteristic_dimension: 10.2353, tortuosity: 1.1724, trap_depth: 1.9988, score: 0.2664}
  - name: v_pocket-easy-032
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 71
    start: {position: [19.088, 6.04], heading: 2.071}
    target: {center: [17.151, 36.385], radius: 2.0}
    obstacles:
      - {center: [19.129, 26.489], radius: 1.5}
      - {center: [20.6, 26.193], radius: 1.5}
      - {center: [22.07, 25.898], radius: 1.5}
      - {center: [23.541, 25.603], radius: 1.5}
      - {center: [25.012, 25.308], radius: 1.5}
      - {center: [17.708, 26.009], radius: 1.5}
      - {center: [16.287, 25.529], radius: 1.5}
      - {center: [14.865, 25.049], radius: 1.5}
      - {center: [13.444, 24.57], radius: 1.5}
    oracle: {waypoints: [[19.088, 6.04], [8.5, 23.625], [8.625, 26.0], [10.0, 28.25], [17.151, 36.385]], planned_length: 36.3729, driven_length: 35.2667, optimal_time: 11.7556, step_limit: 71, oracle_steps: 38, min_clearance: 3.1875, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.224, average_visibility: 6.8414, dispersion: 1.2381, characteristic_dimension: 10.2618, tortuosity: 1.1962, trap_depth: 1.8472, score: 0.272}
  - name: v_pocket-easy-033
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [5.901, 25.998], heading: 0.058}
    target: {center: [38.756, 25.209], radius: 2.0}
    obstacles:
      - {center: [25.974, 25.623], radius: 1.5}
      - {center: [25.552, 24.184], radius: 1.5}
      - {center: [25.129, 22.744], radius: 1.5}
      - {center: [24.706, 21.305], radius: 1.5}
      - {center: [24.283, 19.866], radius: 1.5}
      - {center: [25.621, 27.081], radius: 1.5}
      - {center: [25.268, 28.538], radius: 1.5}
      - {center: [24.914, 29.996], radius: 1.5}
      - {center: [24.561, 31.454], radius: 1.5}
    oracle: {waypoints: [[5.901, 25.998], [23.125, 15.0], [24.625, 14.875], [27.125, 15.75], [38.756, 25.209]], planned_length: 39.5815, driven_length: 38.4556, optimal_time: 12.8185, step_limit: 77, oracle_steps: 42, min_clearance: 3.2987, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.226, average_visibility: 6.8594, dispersion: 1.125, characteristic_dimension: 10.2757, tortuosity: 1.2044, trap_depth: 2.455, score: 0.2843}
  - name: v_pocket-easy-034
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 80
    start: {position: [26.853, 10.107], heading: 1.18}
    target: {center: [35.888, 42.177], radius: 2.0}
    obstacles:
      - {center: [33.021, 31.125], radius: 1.5}
      - {center: [34.31, 30.359], radius: 1.5}
      - {center: [35.6, 29.592], radius: 1.5}
      - {center: [36.889, 28.826], radius: 1.5}
      - {center: [38.178, 28.059], radius: 1.5}
      - {center: [31.521, 31.145], radius: 1.5}
      - {center: [30.021, 31.164], radius: 1.5}
      - {center: [28.521, 31.183], radius: 1.5}
      - {center: [27.021, 31.202], radius: 1.5}
    oracle: {waypoints: [[26.853, 10.107], [42.625, 25.75], [43.125, 28.875], [35.888, 42.177]], planned_length: 40.5219, driven_length: 39.7605, optimal_time: 13.2535, step_limit: 80, oracle_steps: 43, min_clearance: 3.3899, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.236, average_visibility: 6.8482, dispersion: 1.0854, characteristic_dimension: 10.2559, tortuosity: 1.2162, trap_depth: 0.9673, score: 0.2497}
  - name: v_pocket-easy-035
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [10.717, 18.824], heading: 0.847}
    target: {center: [40.819, 31.933], radius: 2.0}
    obstacles:
      - {center: [31.357, 26.443], radius: 1.5}
      - {center: [31.579, 24.96], radius: 1.5}
      - {center: [31.802, 23.476], radius: 1.5}
      - {center: [32.024, 21.993], radius: 1.5}
      - {center: [32.247, 20.509], radius: 1.5}
      - {center: [30.422, 27.616], radius: 1.5}
      - {center: [29.488, 28.79], radius: 1.5}
      - {center: [28.554, 29.963], radius: 1.5}
      - {center: [27.619, 31.137], radius: 1.5}
    oracle: {waypoints: [[10.717, 18.824], [24.75, 35.25], [27.25, 36.125], [40.819, 31.933]], planned_length: 38.4546, driven_length: 37.3029, optimal_time: 12.4343, step_limit: 75, oracle_steps: 40, min_clearance: 3.3477, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1581, average_visibility: 6.8506, dispersion: 1.0194, characteristic_dimension: 10.1736, tortuosity: 1.1712, trap_depth: 0.001, score: 0.2236}
  - name: v_pocket-easy-036
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [17.015, 7.737], heading: 1.122}
    target: {center: [15.328, 38.345], radius: 2.0}
    obstacles:
      - {center: [16.531, 26.346], radius: 1.5}
      - {center: [17.999, 26.038], radius: 1.5}
      - {center: [19.467, 25.73], radius: 1.5}
      - {center: [20.935, 25.422], radius: 1.5}
      - {center: [22.403, 25.114], radius: 1.5}
      - {center: [15.106, 25.878], radius: 1.5}
      - {center: [13.681, 25.411], radius: 1.5}
      - {center: [12.255, 24.944], radius: 1.5}
      - {center: [10.83, 24.476], radius: 1.5}
    oracle: {waypoints: [[17.015, 7.737], [6.125, 22.75], [5.875, 25.25], [7.0, 27.75], [15.328, 38.345]], planned_length: 37.277, driven_length: 36.5889, optimal_time: 12.1963, step_limit: 74, oracle_steps: 41, min_clearance: 3.2738, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3221, average_visibility: 6.8388, dispersion: 1.4702, characteristic_dimension: 9.3331, tortuosity: 1.216, trap_depth: 2.2796, score: 0.3005}
  - name: v_pocket-easy-037
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [10.251, 14.554], heading: 0.839}
    target: {center: [36.961, 32.993], radius: 2.0}
    obstacles:
      - {center: [26.916, 25.169], radius: 1.5}
      - {center: [27.42, 23.756], radius: 1.5}
      - {center: [27.923, 22.343], radius: 1.5}
      - {center: [28.427, 20.93], radius: 1.5}
      - {center: [28.93, 19.517], radius: 1.5}
      - {center: [25.773, 26.141], radius: 1.5}
      - {center: [24.631, 27.113], radius: 1.5}
      - {center: [23.488, 28.084], radius: 1.5}
      - {center: [22.345, 29.056], radius: 1.5}
    oracle: {waypoints: [[10.251, 14.554], [18.375, 32.125], [20.25, 33.625], [22.625, 34.125], [36.961, 32.993]], planned_length: 38.567, driven_length: 37.6782, optimal_time: 12.5594, step_limit: 76, oracle_steps: 40, min_clearance: 3.3039, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3778, average_visibility: 6.8678, dispersion: 1.0256, characteristic_dimension: 10.3955, tortuosity: 1.1883, trap_depth: 2.4754, score: 0.2742}
  - name: v_pocket-easy-038
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 76
    start: {position: [11.792, 19.02], heading: 0.201}
    target: {center: [39.56, 36.694], radius: 2.0}
    obstacles:
      - {center: [28.925, 29.344], radius: 1.5}
      - {center: [29.376, 27.913], radius: 1.5}
      - {center: [29.826, 26.482], radius: 1.5}
      - {center: [30.276, 25.052], radius: 1.5}
      - {center: [30.727, 23.621], radius: 1.5}
      - {center: [27.82, 30.358], radius: 1.5}
      - {center: [26.714, 31.372], radius: 1.5}
      - {center: [25.609, 32.386], radius: 1.5}
      - {center: [24.503, 33.399], radius: 1.5}
    oracle: {waypoints: [[11.792, 19.02], [20.75, 36.75], [22.75, 38.125], [25.0, 38.375], [39.56, 36.694]], planned_length: 39.2121, driven_length: 37.975, optimal_time: 12.6583, step_limit: 76, oracle_steps: 42, min_clearance: 3.4212, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3616, average_visibility: 6.868, dispersion: 1.0253, characteristic_dimension: 10.3726, tortuosity: 1.1913, trap_depth: 2.6318, score: 0.2791}
  - name: v_pocket-easy-039
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [20.655, 40.743], heading: -0.957}
    target: {center: [33.616, 9.535], radius: 2.0}
    obstacles:
      - {center: [28.785, 21.208], radius: 1.5}
      - {center: [27.298, 21.011], radius: 1.5}
      - {center: [25.811, 20.814], radius: 1.5}
      - {center: [24.324, 20.617], radius: 1.5}
      - {center: [22.837, 20.42], radius: 1.5}
      - {center: [29.975, 22.123], radius: 1.5}
      - {center: [31.164, 23.037], radius: 1.5}
      - {center: [32.353, 23.951], radius: 1.5}
      - {center: [33.542, 24.865], radius: 1.5}
    oracle: {waypoints: [[20.655, 40.743], [17.875, 19.75], [18.75, 17.5], [29.625, 9.625], [33.616, 9.535]], planned_length: 41.0093, driven_length: 40.0384, optimal_time: 13.3461, step_limit: 81, oracle_steps: 45, min_clearance: 3.4826, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2629, average_visibility: 6.8785, dispersion: 0.9398, characteristic_dimension: 10.3048, tortuosity: 1.2136, trap_depth: 0.0277, score: 0.2217}
  - name: v_pocket-easy-040
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 81
    start: {position: [16.235, 40.702], heading: -1.524}
    target: {center: [24.608, 8.016], radius: 2.0}
    obstacles:
      - {center: [21.368, 21.329], radius: 1.5}
      - {center: [19.868, 21.346], radius: 1.5}
      - {center: [18.368, 21.362], radius: 1.5}
      - {center: [16.868, 21.379], radius: 1.5}
      - {center: [15.368, 21.395], radius: 1.5}
      - {center: [22.675, 22.065], radius: 1.5}
      - {center: [23.982, 22.8], radius: 1.5}
      - {center: [25.29, 23.536], radius: 1.5}
      - {center: [26.597, 24.272], radius: 1.5}
    oracle: {waypoints: [[16.235, 40.702], [31.125, 26.5], [31.625, 24.375], [31.375, 22.75], [24.608, 8.016]], planned_length: 40.6177, driven_length: 40.1031, optimal_time: 13.3677, step_limit: 81, oracle_steps: 44, min_clearance: 3.3141, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2385, average_visibility: 6.8675, dispersion: 0.9634, characteristic_dimension: 10.2385, tortuosity: 1.2038, trap_depth: 0.8252, score: 0.2421}
  - name: v_pocket-easy-041
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [31.875, 11.841], heading: 2.382}
    target: {center: [13.988, 37.298], radius: 2.0}
    obstacles:
      - {center: [20.316, 26.559], radius: 1.5}
      - {center: [21.724, 27.075], radius: 1.5}
      - {center: [23.133, 27.59], radius: 1.5}
      - {center: [24.542, 28.105], radius: 1.5}
      - {center: [25.95, 28.62], radius: 1.5}
      - {center: [19.353, 25.409], radius: 1.5}
      - {center: [18.391, 24.258], radius: 1.5}
      - {center: [17.429, 23.107], radius: 1.5}
      - {center: [16.466, 21.957], radius: 1.5}
    oracle: {waypoints: [[31.875, 11.841], [30.625, 30.5], [29.625, 32.0], [22.125, 37.375], [13.988, 37.298]], planned_length: 37.8681, driven_length: 37.3138, optimal_time: 12.4379, step_limit: 75, oracle_steps: 42, min_clearance: 3.2031, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2905, average_visibility: 6.8872, dispersion: 0.9412, characteristic_dimension: 10.2978, tortuosity: 1.2171, trap_depth: 2.3526, score: 0.2765}
  - name: v_pocket-easy-042
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [9.03, 17.117], heading: -0.303}
    target: {center: [39.213, 21.876], radius: 2.0}
    obstacles:
      - {center: [28.139, 21.03], radius: 1.5}
      - {center: [27.982, 19.538], radius: 1.5}
      - {center: [27.824, 18.046], radius: 1.5}
      - {center: [27.666, 16.555], radius: 1.5}
      - {center: [27.508, 15.063], radius: 1.5}
      - {center: [27.53, 22.401], radius: 1.5}
      - {center: [26.921, 23.771], radius: 1.5}
      - {center: [26.312, 25.142], radius: 1.5}
      - {center: [25.703, 26.513], radius: 1.5}
    oracle: {waypoints: [[9.03, 17.117], [27.375, 10.0], [29.875, 10.625], [31.875, 12.625], [39.213, 21.876]], planned_length: 36.8905, driven_length: 35.6278, optimal_time: 11.8759, step_limit: 72, oracle_steps: 39, min_clearance: 3.2065, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2684, average_visibility: 6.8472, dispersion: 1.1275, characteristic_dimension: 10.27, tortuosity: 1.2073, trap_depth: 2.0785, score: 0.2748}
  - name: v_pocket-easy-043
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 75
    start: {position: [42.994, 21.127], heading: 2.562}
    target: {center: [11.781, 25.126], radius: 2.0}
    obstacles:
      - {center: [23.019, 22.937], radius: 1.5}
      - {center: [23.588, 24.325], radius: 1.5}
      - {center: [24.158, 25.712], radius: 1.5}
      - {center: [24.727, 27.1], radius: 1.5}
      - {center: [25.296, 28.488], radius: 1.5}
      - {center: [23.22, 21.45], radius: 1.5}
      - {center: [23.421, 19.964], radius: 1.5}
      - {center: [23.622, 18.477], radius: 1.5}
      - {center: [23.823, 16.991], radius: 1.5}
    oracle: {waypoints: [[42.994, 21.127], [27.25, 33.125], [24.125, 33.375], [11.781, 25.126]], planned_length: 37.7761, driven_length: 37.1135, optimal_time: 12.3712, step_limit: 75, oracle_steps: 40, min_clearance: 3.3135, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2143, average_visibility: 6.8447, dispersion: 1.1242, characteristic_dimension: 10.2773, tortuosity: 1.2005, trap_depth: 1.7854, score: 0.2686}
  - name: v_pocket-easy-044
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [39.238, 30.213], heading: -2.571}
    target: {center: [9.474, 19.598], radius: 2.0}
    obstacles:
      - {center: [21.562, 23.016], radius: 1.5}
      - {center: [21.441, 24.511], radius: 1.5}
      - {center: [21.32, 26.006], radius: 1.5}
      - {center: [21.199, 27.501], radius: 1.5}
      - {center: [21.078, 28.996], radius: 1.5}
      - {center: [22.414, 21.781], radius: 1.5}
      - {center: [23.267, 20.547], radius: 1.5}
      - {center: [24.119, 19.313], radius: 1.5}
      - {center: [24.971, 18.078], radius: 1.5}
    oracle: {waypoints: [[39.238, 30.213], [20.625, 34.0], [18.25, 33.125], [9.375, 20.375], [9.474, 19.598]], planned_length: 37.8434, driven_length: 36.9062, optimal_time: 12.3021, step_limit: 74, oracle_steps: 41, min_clearance: 3.265, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1811, average_visibility: 6.8562, dispersion: 1.0588, characteristic_dimension: 10.2324, tortuosity: 1.1976, trap_depth: 0.1916, score: 0.2304}
  - name: v_pocket-easy-045
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 71
    start: {position: [31.799, 34.824], heading: -2.081}
    target: {center: [13.911, 10.687], radius: 2.0}
    obstacles:
      - {center: [21.185, 19.049], radius: 1.5}
      - {center: [20.252, 20.223], radius: 1.5}
      - {center: [19.319, 21.398], radius: 1.5}
      - {center: [18.386, 22.572], radius: 1.5}
      - {center: [17.453, 23.747], radius: 1.5}
      - {center: [22.58, 18.498], radius: 1.5}
      - {center: [23.975, 17.947], radius: 1.5}
      - {center: [25.37, 17.396], radius: 1.5}
      - {center: [26.766, 16.845], radius: 1.5}
    oracle: {waypoints: [[31.799, 34.824], [14.625, 27.875], [13.25, 26.5], [12.5, 24.5], [13.911, 10.687]], planned_length: 36.492, driven_length: 35.3844, optimal_time: 11.7948, step_limit: 71, oracle_steps: 39, min_clearance: 3.3384, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3522, average_visibility: 6.8442, dispersion: 1.1293, characteristic_dimension: 10.3684, tortuosity: 1.2147, trap_depth: 2.4258, score: 0.28}
  - name: v_pocket-easy-046
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 72
    start: {position: [10.174, 20.317], heading: 0.401}
    target: {center: [39.042, 31.955], radius: 2.0}
    obstacles:
      - {center: [28.003, 25.941], radius: 1.5}
      - {center: [28.185, 24.452], radius: 1.5}
      - {center: [28.367, 22.963], radius: 1.5}
      - {center: [28.548, 21.474], radius: 1.5}
      - {center: [28.73, 19.985], radius: 1.5}
      - {center: [27.101, 27.14], radius: 1.5}
      - {center: [26.2, 28.338], radius: 1.5}
      - {center: [25.298, 29.537], radius: 1.5}
      - {center: [24.396, 30.735], radius: 1.5}
    oracle: {waypoints: [[10.174, 20.317], [20.625, 34.0], [22.0, 35.125], [24.375, 35.75], [39.042, 31.955]], planned_length: 36.6001, driven_length: 35.9065, optimal_time: 11.9688, step_limit: 72, oracle_steps: 39, min_clearance: 3.3486, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3503, average_visibility: 6.8611, dispersion: 1.0541, characteristic_dimension: 10.3833, tortuosity: 1.1759, trap_depth: 0.0079, score: 0.2158}
  - name: v_pocket-easy-047
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 77
    start: {position: [13.205, 13.577], heading: 1.35}
    target: {center: [34.596, 37.593], radius: 2.0}
    obstacles:
      - {center: [26.251, 28.348], radius: 1.5}
      - {center: [27.074, 27.094], radius: 1.5}
      - {center: [27.898, 25.84], radius: 1.5}
      - {center: [28.722, 24.587], radius: 1.5}
      - {center: [29.546, 23.333], radius: 1.5}
      - {center: [24.911, 29.021], radius: 1.5}
      - {center: [23.57, 29.695], radius: 1.5}
      - {center: [22.23, 30.369], radius: 1.5}
      - {center: [20.89, 31.043], radius: 1.5}
    oracle: {waypoints: [[13.205, 13.577], [32.25, 19.125], [34.625, 23.125], [34.596, 37.593]], planned_length: 38.9566, driven_length: 38.0847, optimal_time: 12.6949, step_limit: 77, oracle_steps: 43, min_clearance: 3.1272, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9745, average_visibility: 6.8548, dispersion: 1.0318, characteristic_dimension: 10.0044, tortuosity: 1.2113, trap_depth: 2.7782, score: 0.3027}
  - name: v_pocket-easy-048
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 74
    start: {position: [30.734, 9.515], heading: 1.853}
    target: {center: [16.94, 37.527], radius: 2.0}
    obstacles:
      - {center: [22.051, 29.274], radius: 1.5}
      - {center: [23.523, 29.566], radius: 1.5}
      - {center: [24.994, 29.858], radius: 1.5}
      - {center: [26.465, 30.15], radius: 1.5}
      - {center: [27.937, 30.441], radius: 1.5}
      - {center: [20.923, 28.286], radius: 1.5}
      - {center: [19.795, 27.298], radius: 1.5}
      - {center: [18.666, 26.309], radius: 1.5}
      - {center: [17.538, 25.321], radius: 1.5}
    oracle: {waypoints: [[30.734, 9.515], [13.375, 22.5], [12.5, 25.125], [13.125, 27.75], [16.94, 37.527]], planned_length: 37.6385, driven_length: 36.8145, optimal_time: 12.2715, step_limit: 74, oracle_steps: 40, min_clearance: 3.4138, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2534, average_visibility: 6.8418, dispersion: 1.1711, characteristic_dimension: 10.2875, tortuosity: 1.2054, trap_depth: 0.2321, score: 0.2319}
  - name: v_pocket-easy-049
    dim: 2
    family: v_pocket
    tier: easy
    step_limit: 79
    start: {position: [23.519, 39.5], heading: -2.164}
    target: {center: [16.745, 6.944], radius: 2.0}
    obstacles:
      - {center: [19.006, 17.425], radius: 1.5}
      - {center: [17.667, 18.1], radius: 1.5}
      - {center: [16.327, 18.775], radius: 1.5}
      - {center: [14.988, 19.45], radius: 1.5}
      - {center: [13.648, 20.126], radius: 1.5}
      - {center: [20.504, 17.51], radius: 1.5}
      - {center: [22.001, 17.594], radius: 1.5}
      - {center: [23.499, 17.679], radius: 1.5}
      - {center: [24.996, 17.764], radius: 1.5}
    oracle: {waypoints: [[23.519, 39.5], [9.0, 22.0], [8.625, 20.375], [8.875, 18.625], [16.745, 6.944]], planned_length: 40.2591, driven_length: 39.1203, optimal_time: 13.0401, step_limit: 79, oracle_steps: 42, min_clearance: 3.2872, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2746, average_visibility: 6.8472, dispersion: 1.1043, characteristic_dimension: 10.2883, tortuosity: 1.2107, trap_depth: 1.793, score: 0.2675}
