layouts:
  - name: wall_gap-medium-000
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 97
    start: {position: [10.759, 40.586], heading: -1.476}
    target: {center: [26.664, 9.136], radius: 2.0}
    obstacles:
      - {center: [37.04, 36.079], radius: 3.0}
      - {center: [39.717, 37.433], radius: 3.0}
      - {center: [42.394, 38.787], radius: 3.0}
      - {center: [45.071, 40.14], radius: 3.0}
      - {center: [47.748, 41.494], radius: 3.0}
      - {center: [27.224, 31.115], radius: 3.0}
      - {center: [24.546, 29.761], radius: 3.0}
      - {center: [21.869, 28.407], radius: 3.0}
      - {center: [19.192, 27.053], radius: 3.0}
      - {center: [16.515, 25.699], radius: 3.0}
      - {center: [13.838, 24.345], radius: 3.0}
      - {center: [11.161, 22.992], radius: 3.0}
      - {center: [8.484, 21.638], radius: 3.0}
      - {center: [5.806, 20.284], radius: 3.0}
      - {center: [3.129, 18.93], radius: 3.0}
      - {center: [0.452, 17.576], radius: 3.0}
    oracle: {waypoints: [[10.759, 40.586], [30.125, 36.375], [31.5, 34.75], [33.25, 31.375], [32.875, 29.0], [26.664, 9.136]], planned_length: 48.9657, driven_length: 48.2158, optimal_time: 16.0719, step_limit: 97, oracle_steps: 54, min_clearance: 2.2058, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4694, average_visibility: 6.6328, dispersion: 1.6041, characteristic_dimension: 5.0263, tortuosity: 1.3894, trap_depth: 2.6788, score: 0.4259}
  - name: wall_gap-medium-001
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 95
    start: {position: [41.223, 41.413], heading: 3.11}
    target: {center: [9.61, 30.117], radius: 2.0}
    obstacles:
      - {center: [33.402, 15.659], radius: 3.0}
      - {center: [34.411, 12.834], radius: 3.0}
      - {center: [35.421, 10.009], radius: 3.0}
      - {center: [36.43, 7.184], radius: 3.0}
      - {center: [37.44, 4.359], radius: 3.0}
      - {center: [38.449, 1.534], radius: 3.0}
      - {center: [29.701, 26.018], radius: 3.0}
      - {center: [28.691, 28.843], radius: 3.0}
      - {center: [27.682, 31.668], radius: 3.0}
      - {center: [26.672, 34.493], radius: 3.0}
      - {center: [25.663, 37.318], radius: 3.0}
      - {center: [24.653, 40.143], radius: 3.0}
      - {center: [23.644, 42.968], radius: 3.0}
      - {center: [22.635, 45.793], radius: 3.0}
      - {center: [21.625, 48.619], radius: 3.0}
    oracle: {waypoints: [[41.223, 41.413], [34.75, 22.75], [34.0, 21.75], [29.875, 20.25], [27.625, 20.375], [9.61, 30.117]], planned_length: 48.1268, driven_length: 47.1932, optimal_time: 15.7311, step_limit: 95, oracle_steps: 53, min_clearance: 2.2937, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4812, average_visibility: 6.6217, dispersion: 1.6495, characteristic_dimension: 5.0133, tortuosity: 1.4336, trap_depth: 2.5607, score: 0.4278}
  - name: wall_gap-medium-002
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 87
    start: {position: [12.904, 29.448], heading: -0.659}
    target: {center: [42.763, 17.427], radius: 2.0}
    obstacles:
      - {center: [36.788, 40.975], radius: 3.0}
      - {center: [37.909, 43.758], radius: 3.0}
      - {center: [39.029, 46.541], radius: 3.0}
      - {center: [40.149, 49.324], radius: 3.0}
      - {center: [32.68, 30.771], radius: 3.0}
      - {center: [31.56, 27.988], radius: 3.0}
      - {center: [30.439, 25.205], radius: 3.0}
      - {center: [29.319, 22.422], radius: 3.0}
      - {center: [28.199, 19.639], radius: 3.0}
      - {center: [27.078, 16.856], radius: 3.0}
      - {center: [25.958, 14.073], radius: 3.0}
      - {center: [24.837, 11.29], radius: 3.0}
      - {center: [23.717, 8.507], radius: 3.0}
      - {center: [22.597, 5.724], radius: 3.0}
      - {center: [21.476, 2.941], radius: 3.0}
      - {center: [20.356, 0.158], radius: 3.0}
    oracle: {waypoints: [[12.904, 29.448], [32.125, 36.75], [33.875, 36.25], [37.75, 34.0], [42.763, 17.427]], planned_length: 44.1767, driven_length: 43.1045, optimal_time: 14.3682, step_limit: 87, oracle_steps: 49, min_clearance: 2.4066, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.3394, average_visibility: 6.5892, dispersion: 1.7416, characteristic_dimension: 5.0047, tortuosity: 1.3725, trap_depth: 1.6872, score: 0.409}
  - name: wall_gap-medium-003
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 67
    start: {position: [13.185, 23.5], heading: -0.898}
    target: {center: [40.992, 8.386], radius: 2.0}
    obstacles:
      - {center: [29.194, 13.805], radius: 3.0}
      - {center: [30.627, 16.44], radius: 3.0}
      - {center: [32.06, 19.076], radius: 3.0}
      - {center: [33.492, 21.712], radius: 3.0}
      - {center: [34.925, 24.348], radius: 3.0}
      - {center: [36.357, 26.984], radius: 3.0}
      - {center: [37.79, 29.619], radius: 3.0}
      - {center: [39.223, 32.255], radius: 3.0}
      - {center: [40.655, 34.891], radius: 3.0}
      - {center: [42.088, 37.527], radius: 3.0}
      - {center: [43.521, 40.163], radius: 3.0}
      - {center: [44.953, 42.798], radius: 3.0}
      - {center: [46.386, 45.434], radius: 3.0}
      - {center: [47.819, 48.07], radius: 3.0}
      - {center: [23.941, 4.14], radius: 3.0}
      - {center: [22.508, 1.504], radius: 3.0}
    oracle: {waypoints: [[13.185, 23.5], [27.0, 8.75], [40.992, 8.386]], planned_length: 34.2061, driven_length: 33.1811, optimal_time: 11.0604, step_limit: 67, oracle_steps: 36, min_clearance: 2.1279, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0571, average_visibility: 6.5421, dispersion: 1.942, characteristic_dimension: 5.0523, tortuosity: 1.0808, trap_depth: 0.0, score: 0.3492}
  - name: wall_gap-medium-004
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 82
    start: {position: [30.425, 7.195], heading: 1.174}
    target: {center: [30.848, 38.778], radius: 2.0}
    obstacles:
      - {center: [12.273, 22.137], radius: 3.0}
      - {center: [9.274, 22.177], radius: 3.0}
      - {center: [6.274, 22.217], radius: 3.0}
      - {center: [3.274, 22.257], radius: 3.0}
      - {center: [0.275, 22.297], radius: 3.0}
      - {center: [23.272, 21.99], radius: 3.0}
      - {center: [26.272, 21.95], radius: 3.0}
      - {center: [29.272, 21.909], radius: 3.0}
      - {center: [32.272, 21.869], radius: 3.0}
      - {center: [35.271, 21.829], radius: 3.0}
      - {center: [38.271, 21.789], radius: 3.0}
      - {center: [41.271, 21.749], radius: 3.0}
      - {center: [44.271, 21.709], radius: 3.0}
      - {center: [47.27, 21.669], radius: 3.0}
    oracle: {waypoints: [[30.425, 7.195], [18.375, 18.5], [17.75, 20.5], [17.75, 24.375], [19.0, 26.25], [30.848, 38.778]], planned_length: 41.9899, driven_length: 40.6305, optimal_time: 13.5435, step_limit: 82, oracle_steps: 46, min_clearance: 2.1126, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.477, average_visibility: 6.5894, dispersion: 1.7633, characteristic_dimension: 5.0021, tortuosity: 1.3294, trap_depth: 1.6732, score: 0.401}
  - name: wall_gap-medium-005
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 82
    start: {position: [20.298, 11.777], heading: 1.047}
    target: {center: [40.633, 39.888], radius: 2.0}
    obstacles:
      - {center: [32.841, 20.423], radius: 3.0}
      - {center: [30.41, 22.181], radius: 3.0}
      - {center: [27.979, 23.94], radius: 3.0}
      - {center: [25.549, 25.698], radius: 3.0}
      - {center: [23.118, 27.456], radius: 3.0}
      - {center: [20.687, 29.215], radius: 3.0}
      - {center: [18.257, 30.973], radius: 3.0}
      - {center: [15.826, 32.731], radius: 3.0}
      - {center: [13.395, 34.49], radius: 3.0}
      - {center: [10.964, 36.248], radius: 3.0}
      - {center: [8.534, 38.006], radius: 3.0}
      - {center: [6.103, 39.765], radius: 3.0}
      - {center: [3.672, 41.523], radius: 3.0}
      - {center: [1.242, 43.281], radius: 3.0}
      - {center: [41.753, 13.976], radius: 3.0}
      - {center: [44.184, 12.217], radius: 3.0}
      - {center: [46.615, 10.459], radius: 3.0}
      - {center: [49.045, 8.701], radius: 3.0}
    oracle: {waypoints: [[20.298, 11.777], [35.75, 15.125], [40.625, 21.125], [40.633, 39.888]], planned_length: 42.3044, driven_length: 40.6475, optimal_time: 13.5492, step_limit: 82, oracle_steps: 45, min_clearance: 2.0973, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.3837, average_visibility: 6.6386, dispersion: 1.7544, characteristic_dimension: 5.1195, tortuosity: 1.2193, trap_depth: 1.0134, score: 0.3737}
  - name: wall_gap-medium-006
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 86
    start: {position: [33.994, 14.133], heading: 1.559}
    target: {center: [21.351, 42.397], radius: 2.0}
    obstacles:
      - {center: [10.9, 18.027], radius: 3.0}
      - {center: [8.162, 16.802], radius: 3.0}
      - {center: [5.423, 15.577], radius: 3.0}
      - {center: [2.685, 14.352], radius: 3.0}
      - {center: [20.941, 22.519], radius: 3.0}
      - {center: [23.68, 23.744], radius: 3.0}
      - {center: [26.418, 24.969], radius: 3.0}
      - {center: [29.157, 26.194], radius: 3.0}
      - {center: [31.895, 27.419], radius: 3.0}
      - {center: [34.634, 28.644], radius: 3.0}
      - {center: [37.372, 29.869], radius: 3.0}
      - {center: [40.111, 31.094], radius: 3.0}
      - {center: [42.849, 32.319], radius: 3.0}
      - {center: [45.588, 33.544], radius: 3.0}
      - {center: [48.326, 34.769], radius: 3.0}
    oracle: {waypoints: [[33.994, 14.133], [18.25, 17.125], [16.625, 18.625], [15.0, 22.25], [15.125, 24.0], [21.351, 42.397]], planned_length: 43.3862, driven_length: 42.5894, optimal_time: 14.1965, step_limit: 86, oracle_steps: 49, min_clearance: 2.0825, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4694, average_visibility: 6.577, dispersion: 1.8171, characteristic_dimension: 5.0058, tortuosity: 1.4012, trap_depth: 1.8947, score: 0.4143}
  - name: wall_gap-medium-007
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 105
    start: {position: [19.293, 11.182], heading: 2.041}
    target: {center: [9.496, 40.861], radius: 2.0}
    obstacles:
      - {center: [27.07, 32.309], radius: 3.0}
      - {center: [24.222, 31.369], radius: 3.0}
      - {center: [21.373, 30.429], radius: 3.0}
      - {center: [18.524, 29.488], radius: 3.0}
      - {center: [15.675, 28.548], radius: 3.0}
      - {center: [12.826, 27.608], radius: 3.0}
      - {center: [9.977, 26.667], radius: 3.0}
      - {center: [7.129, 25.727], radius: 3.0}
      - {center: [4.28, 24.786], radius: 3.0}
      - {center: [1.431, 23.846], radius: 3.0}
      - {center: [37.516, 35.757], radius: 3.0}
      - {center: [40.365, 36.698], radius: 3.0}
      - {center: [43.214, 37.638], radius: 3.0}
      - {center: [46.062, 38.579], radius: 3.0}
      - {center: [48.911, 39.519], radius: 3.0}
    oracle: {waypoints: [[19.293, 11.182], [32.625, 30.0], [33.0, 32.0], [31.875, 35.125], [31.5, 36.375], [24.875, 40.875], [9.496, 40.861]], planned_length: 53.1111, driven_length: 52.2582, optimal_time: 17.4194, step_limit: 105, oracle_steps: 59, min_clearance: 2.182, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4749, average_visibility: 6.6616, dispersion: 1.5047, characteristic_dimension: 5.0272, tortuosity: 1.6993, trap_depth: 5.5222, score: 0.5125}
  - name: wall_gap-medium-008
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 89
    start: {position: [5.311, 37.77], heading: -0.083}
    target: {center: [35.273, 23.756], radius: 2.0}
    obstacles:
      - {center: [14.908, 23.635], radius: 3.0}
      - {center: [16.179, 26.353], radius: 3.0}
      - {center: [17.45, 29.07], radius: 3.0}
      - {center: [18.721, 31.787], radius: 3.0}
      - {center: [19.992, 34.505], radius: 3.0}
      - {center: [21.263, 37.222], radius: 3.0}
      - {center: [22.535, 39.94], radius: 3.0}
      - {center: [23.806, 42.657], radius: 3.0}
      - {center: [25.077, 45.374], radius: 3.0}
      - {center: [26.348, 48.092], radius: 3.0}
      - {center: [10.247, 13.671], radius: 3.0}
      - {center: [8.976, 10.954], radius: 3.0}
      - {center: [7.705, 8.236], radius: 3.0}
      - {center: [6.434, 5.519], radius: 3.0}
      - {center: [5.163, 2.802], radius: 3.0}
      - {center: [3.892, 0.084], radius: 3.0}
    oracle: {waypoints: [[5.311, 37.77], [9.625, 20.75], [10.625, 19.625], [14.25, 17.875], [16.625, 17.875], [35.273, 23.756]], planned_length: 45.0171, driven_length: 44.4115, optimal_time: 14.8038, step_limit: 89, oracle_steps: 50, min_clearance: 2.2331, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4734, average_visibility: 6.5899, dispersion: 2.033, characteristic_dimension: 5.013, tortuosity: 1.361, trap_depth: 1.8204, score: 0.413}
  - name: wall_gap-medium-009
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 79
    start: {position: [8.337, 21.371], heading: 0.819}
    target: {center: [36.656, 34.264], radius: 2.0}
    obstacles:
      - {center: [23.58, 21.4], radius: 3.0}
      - {center: [22.337, 24.131], radius: 3.0}
      - {center: [21.094, 26.861], radius: 3.0}
      - {center: [19.851, 29.591], radius: 3.0}
      - {center: [18.608, 32.322], radius: 3.0}
      - {center: [17.365, 35.052], radius: 3.0}
      - {center: [16.122, 37.782], radius: 3.0}
      - {center: [14.878, 40.513], radius: 3.0}
      - {center: [13.635, 43.243], radius: 3.0}
      - {center: [12.392, 45.973], radius: 3.0}
      - {center: [11.149, 48.704], radius: 3.0}
      - {center: [28.138, 11.389], radius: 3.0}
      - {center: [29.381, 8.659], radius: 3.0}
      - {center: [30.624, 5.929], radius: 3.0}
      - {center: [31.867, 3.198], radius: 3.0}
      - {center: [33.111, 0.468], radius: 3.0}
    oracle: {waypoints: [[8.337, 21.371], [22.375, 15.5], [24.25, 15.625], [28.0, 17.375], [36.625, 32.875], [36.656, 34.264]], planned_length: 40.3611, driven_length: 39.4443, optimal_time: 13.1481, step_limit: 79, oracle_steps: 45, min_clearance: 2.0347, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4838, average_visibility: 6.5785, dispersion: 1.8282, characteristic_dimension: 5.0064, tortuosity: 1.2971, trap_depth: 1.0611, score: 0.3847}
  - name: wall_gap-medium-010
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 73
    start: {position: [38.253, 37.992], heading: -2.467}
    target: {center: [25.674, 7.075], radius: 2.0}
    obstacles:
      - {center: [44.707, 18.461], radius: 3.0}
      - {center: [47.486, 17.331], radius: 3.0}
      - {center: [34.518, 22.607], radius: 3.0}
      - {center: [31.739, 23.737], radius: 3.0}
      - {center: [28.961, 24.868], radius: 3.0}
      - {center: [26.182, 25.999], radius: 3.0}
      - {center: [23.403, 27.129], radius: 3.0}
      - {center: [20.624, 28.26], radius: 3.0}
      - {center: [17.845, 29.39], radius: 3.0}
      - {center: [15.067, 30.521], radius: 3.0}
      - {center: [12.288, 31.652], radius: 3.0}
      - {center: [9.509, 32.782], radius: 3.0}
      - {center: [6.73, 33.913], radius: 3.0}
      - {center: [3.951, 35.043], radius: 3.0}
      - {center: [1.173, 36.174], radius: 3.0}
    oracle: {waypoints: [[38.253, 37.992], [40.375, 22.25], [38.875, 18.75], [25.875, 7.125], [25.674, 7.075]], planned_length: 37.339, driven_length: 36.43, optimal_time: 12.1433, step_limit: 73, oracle_steps: 40, min_clearance: 2.0794, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4743, average_visibility: 6.5966, dispersion: 1.8411, characteristic_dimension: 5.003, tortuosity: 1.1187, trap_depth: 0.1851, score: 0.3435}
  - name: wall_gap-medium-011
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 98
    start: {position: [7.087, 12.828], heading: 0.204}
    target: {center: [40.051, 13.992], radius: 2.0}
    obstacles:
      - {center: [23.592, 36.32], radius: 3.0}
      - {center: [23.486, 39.318], radius: 3.0}
      - {center: [23.38, 42.316], radius: 3.0}
      - {center: [23.275, 45.314], radius: 3.0}
      - {center: [23.169, 48.312], radius: 3.0}
      - {center: [23.981, 25.327], radius: 3.0}
      - {center: [24.086, 22.329], radius: 3.0}
      - {center: [24.192, 19.331], radius: 3.0}
      - {center: [24.298, 16.332], radius: 3.0}
      - {center: [24.404, 13.334], radius: 3.0}
      - {center: [24.51, 10.336], radius: 3.0}
      - {center: [24.616, 7.338], radius: 3.0}
      - {center: [24.722, 4.34], radius: 3.0}
      - {center: [24.828, 1.342], radius: 3.0}
    oracle: {waypoints: [[7.087, 12.828], [19.875, 29.75], [21.375, 30.75], [24.625, 30.875], [26.125, 30.875], [27.75, 30.0], [40.051, 13.992]], planned_length: 49.7997, driven_length: 48.7815, optimal_time: 16.2605, step_limit: 98, oracle_steps: 54, min_clearance: 2.184, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4809, average_visibility: 6.6179, dispersion: 1.6418, characteristic_dimension: 5.0059, tortuosity: 1.5098, trap_depth: 4.1738, score: 0.4722}
  - name: wall_gap-medium-012
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 91
    start: {position: [42.934, 40.366], heading: -2.349}
    target: {center: [20.115, 15.027], radius: 2.0}
    obstacles:
      - {center: [24.178, 32.712], radius: 3.0}
      - {center: [26.407, 30.705], radius: 3.0}
      - {center: [28.636, 28.697], radius: 3.0}
      - {center: [30.866, 26.689], radius: 3.0}
      - {center: [33.095, 24.682], radius: 3.0}
      - {center: [35.324, 22.674], radius: 3.0}
      - {center: [37.554, 20.667], radius: 3.0}
      - {center: [39.783, 18.659], radius: 3.0}
      - {center: [42.012, 16.652], radius: 3.0}
      - {center: [44.242, 14.644], radius: 3.0}
      - {center: [46.471, 12.637], radius: 3.0}
      - {center: [48.7, 10.629], radius: 3.0}
      - {center: [16.004, 40.073], radius: 3.0}
      - {center: [13.775, 42.081], radius: 3.0}
      - {center: [11.545, 44.088], radius: 3.0}
      - {center: [9.316, 46.096], radius: 3.0}
      - {center: [7.087, 48.103], radius: 3.0}
    oracle: {waypoints: [[42.934, 40.366], [22.125, 38.375], [19.5, 35.75], [18.5, 34.625], [18.125, 32.625], [20.115, 15.027]], planned_length: 45.8666, driven_length: 45.4333, optimal_time: 15.1444, step_limit: 91, oracle_steps: 50, min_clearance: 2.3665, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4561, average_visibility: 6.6188, dispersion: 1.6757, characteristic_dimension: 5.0139, tortuosity: 1.3451, trap_depth: 2.5378, score: 0.421}
  - name: wall_gap-medium-013
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 94
    start: {position: [11.259, 10.208], heading: 0.824}
    target: {center: [26.972, 39.57], radius: 2.0}
    obstacles:
      - {center: [27.129, 17.522], radius: 3.0}
      - {center: [24.484, 18.938], radius: 3.0}
      - {center: [21.839, 20.353], radius: 3.0}
      - {center: [19.194, 21.769], radius: 3.0}
      - {center: [16.549, 23.184], radius: 3.0}
      - {center: [13.904, 24.6], radius: 3.0}
      - {center: [11.259, 26.015], radius: 3.0}
      - {center: [8.613, 27.431], radius: 3.0}
      - {center: [5.968, 28.846], radius: 3.0}
      - {center: [3.323, 30.262], radius: 3.0}
      - {center: [0.678, 31.677], radius: 3.0}
      - {center: [36.827, 12.332], radius: 3.0}
      - {center: [39.472, 10.916], radius: 3.0}
      - {center: [42.117, 9.501], radius: 3.0}
      - {center: [44.763, 8.085], radius: 3.0}
      - {center: [47.408, 6.67], radius: 3.0}
    oracle: {waypoints: [[11.259, 10.208], [29.5, 12.0], [30.875, 13.125], [32.625, 16.125], [33.125, 17.75], [26.972, 39.57]], planned_length: 47.9496, driven_length: 46.692, optimal_time: 15.564, step_limit: 94, oracle_steps: 52, min_clearance: 2.277, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4514, average_visibility: 6.6062, dispersion: 1.6891, characteristic_dimension: 5.0447, tortuosity: 1.4398, trap_depth: 2.817, score: 0.4361}
  - name: wall_gap-medium-014
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 88
    start: {position: [13.718, 7.727], heading: 1.242}
    target: {center: [37.63, 33.589], radius: 2.0}
    obstacles:
      - {center: [10.753, 30.706], radius: 3.0}
      - {center: [8.55, 32.743], radius: 3.0}
      - {center: [6.347, 34.779], radius: 3.0}
      - {center: [4.145, 36.816], radius: 3.0}
      - {center: [1.942, 38.853], radius: 3.0}
      - {center: [18.829, 23.238], radius: 3.0}
      - {center: [21.032, 21.201], radius: 3.0}
      - {center: [23.235, 19.165], radius: 3.0}
      - {center: [25.437, 17.128], radius: 3.0}
      - {center: [27.64, 15.091], radius: 3.0}
      - {center: [29.843, 13.055], radius: 3.0}
      - {center: [32.045, 11.018], radius: 3.0}
      - {center: [34.248, 8.981], radius: 3.0}
      - {center: [36.451, 6.945], radius: 3.0}
      - {center: [38.654, 4.908], radius: 3.0}
      - {center: [40.856, 2.871], radius: 3.0}
      - {center: [43.059, 0.834], radius: 3.0}
    oracle: {waypoints: [[13.718, 7.727], [12.875, 24.0], [13.75, 25.875], [22.125, 33.625], [37.63, 33.589]], planned_length: 45.2796, driven_length: 43.9611, optimal_time: 14.6537, step_limit: 88, oracle_steps: 48, min_clearance: 2.1071, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.386, average_visibility: 6.6686, dispersion: 1.541, characteristic_dimension: 5.0069, tortuosity: 1.2855, trap_depth: 1.3989, score: 0.3864}
  - name: wall_gap-medium-015
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 91
    start: {position: [37.888, 9.755], heading: 2.691}
    target: {center: [14.895, 35.489], radius: 2.0}
    obstacles:
      - {center: [32.17, 29.111], radius: 3.0}
      - {center: [29.932, 27.113], radius: 3.0}
      - {center: [27.695, 25.114], radius: 3.0}
      - {center: [25.458, 23.115], radius: 3.0}
      - {center: [23.221, 21.116], radius: 3.0}
      - {center: [20.984, 19.117], radius: 3.0}
      - {center: [18.747, 17.118], radius: 3.0}
      - {center: [16.51, 15.12], radius: 3.0}
      - {center: [14.273, 13.121], radius: 3.0}
      - {center: [12.036, 11.122], radius: 3.0}
      - {center: [9.798, 9.123], radius: 3.0}
      - {center: [7.561, 7.124], radius: 3.0}
      - {center: [5.324, 5.125], radius: 3.0}
      - {center: [3.087, 3.126], radius: 3.0}
      - {center: [0.85, 1.128], radius: 3.0}
      - {center: [40.372, 36.44], radius: 3.0}
      - {center: [42.609, 38.439], radius: 3.0}
      - {center: [44.847, 40.438], radius: 3.0}
      - {center: [47.084, 42.437], radius: 3.0}
      - {center: [49.321, 44.436], radius: 3.0}
    oracle: {waypoints: [[37.888, 9.755], [38.0, 30.625], [35.625, 33.5], [32.125, 35.375], [14.895, 35.489]], planned_length: 45.8004, driven_length: 45.032, optimal_time: 15.0107, step_limit: 91, oracle_steps: 50, min_clearance: 2.3514, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.459, average_visibility: 6.6293, dispersion: 1.6324, characteristic_dimension: 5.0141, tortuosity: 1.3272, trap_depth: 2.5364, score: 0.4181}
  - name: wall_gap-medium-016
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 76
    start: {position: [44.268, 12.135], heading: 2.004}
    target: {center: [21.44, 32.463], radius: 2.0}
    obstacles:
      - {center: [23.013, 9.372], radius: 3.0}
      - {center: [21.018, 7.132], radius: 3.0}
      - {center: [19.023, 4.891], radius: 3.0}
      - {center: [17.028, 2.651], radius: 3.0}
      - {center: [15.033, 0.411], radius: 3.0}
      - {center: [30.328, 17.587], radius: 3.0}
      - {center: [32.323, 19.828], radius: 3.0}
      - {center: [34.319, 22.068], radius: 3.0}
      - {center: [36.314, 24.309], radius: 3.0}
      - {center: [38.309, 26.549], radius: 3.0}
      - {center: [40.304, 28.789], radius: 3.0}
      - {center: [42.299, 31.03], radius: 3.0}
      - {center: [44.294, 33.27], radius: 3.0}
      - {center: [46.289, 35.511], radius: 3.0}
      - {center: [48.284, 37.751], radius: 3.0}
    oracle: {waypoints: [[44.268, 12.135], [28.875, 11.75], [27.5, 12.75], [21.375, 20.375], [21.44, 32.463]], planned_length: 38.9666, driven_length: 37.9692, optimal_time: 12.6564, step_limit: 76, oracle_steps: 44, min_clearance: 2.4815, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2352, average_visibility: 6.6006, dispersion: 1.8981, characteristic_dimension: 5.0155, tortuosity: 1.2748, trap_depth: 1.1138, score: 0.392}
  - name: wall_gap-medium-017
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 78
    start: {position: [18.452, 33.44], heading: -0.635}
    target: {center: [41.168, 7.008], radius: 2.0}
    obstacles:
      - {center: [41.919, 28.91], radius: 3.0}
      - {center: [44.194, 30.865], radius: 3.0}
      - {center: [46.469, 32.82], radius: 3.0}
      - {center: [48.745, 34.776], radius: 3.0}
      - {center: [33.577, 21.74], radius: 3.0}
      - {center: [31.301, 19.785], radius: 3.0}
      - {center: [29.026, 17.829], radius: 3.0}
      - {center: [26.751, 15.874], radius: 3.0}
      - {center: [24.476, 13.919], radius: 3.0}
      - {center: [22.201, 11.963], radius: 3.0}
      - {center: [19.925, 10.008], radius: 3.0}
      - {center: [17.65, 8.053], radius: 3.0}
      - {center: [15.375, 6.097], radius: 3.0}
      - {center: [13.1, 4.142], radius: 3.0}
      - {center: [10.824, 2.187], radius: 3.0}
      - {center: [8.549, 0.231], radius: 3.0}
    oracle: {waypoints: [[18.452, 33.44], [36.25, 27.0], [41.125, 20.875], [41.168, 7.008]], planned_length: 40.6226, driven_length: 38.9171, optimal_time: 12.9724, step_limit: 78, oracle_steps: 42, min_clearance: 2.2692, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.3673, average_visibility: 6.6492, dispersion: 1.7561, characteristic_dimension: 5.0261, tortuosity: 1.1656, trap_depth: 0.7933, score: 0.3639}
  - name: wall_gap-medium-018
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 64
    start: {position: [33.594, 7.091], heading: 1.369}
    target: {center: [32.169, 37.816], radius: 2.0}
    obstacles:
      - {center: [32.359, 23.865], radius: 3.0}
      - {center: [29.362, 23.726], radius: 3.0}
      - {center: [26.365, 23.587], radius: 3.0}
      - {center: [23.368, 23.448], radius: 3.0}
      - {center: [20.372, 23.309], radius: 3.0}
      - {center: [17.375, 23.17], radius: 3.0}
      - {center: [14.378, 23.031], radius: 3.0}
      - {center: [11.381, 22.892], radius: 3.0}
      - {center: [8.385, 22.753], radius: 3.0}
      - {center: [5.388, 22.614], radius: 3.0}
      - {center: [2.391, 22.475], radius: 3.0}
      - {center: [43.347, 24.375], radius: 3.0}
      - {center: [46.344, 24.514], radius: 3.0}
      - {center: [49.34, 24.653], radius: 3.0}
    oracle: {waypoints: [[33.594, 7.091], [37.875, 22.375], [37.75, 26.25], [32.169, 37.816]], planned_length: 32.5914, driven_length: 31.7981, optimal_time: 10.5994, step_limit: 64, oracle_steps: 33, min_clearance: 2.1808, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4665, average_visibility: 6.5722, dispersion: 2.0606, characteristic_dimension: 5.0104, tortuosity: 1.0596, trap_depth: 0.2532, score: 0.3421}
  - name: wall_gap-medium-019
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 63
    start: {position: [7.146, 6.087], heading: 1.286}
    target: {center: [16.339, 36.084], radius: 2.0}
    obstacles:
      - {center: [2.675, 20.787], radius: 3.0}
      - {center: [13.193, 17.564], radius: 3.0}
      - {center: [16.061, 16.685], radius: 3.0}
      - {center: [18.929, 15.805], radius: 3.0}
      - {center: [21.798, 14.926], radius: 3.0}
      - {center: [24.666, 14.047], radius: 3.0}
      - {center: [27.534, 13.168], radius: 3.0}
      - {center: [30.402, 12.289], radius: 3.0}
      - {center: [33.271, 11.41], radius: 3.0}
      - {center: [36.139, 10.531], radius: 3.0}
      - {center: [39.007, 9.652], radius: 3.0}
      - {center: [41.876, 8.773], radius: 3.0}
      - {center: [44.744, 7.894], radius: 3.0}
      - {center: [47.612, 7.015], radius: 3.0}
    oracle: {waypoints: [[7.146, 6.087], [7.625, 18.125], [16.339, 36.084]], planned_length: 32.009, driven_length: 31.0448, optimal_time: 10.3483, step_limit: 63, oracle_steps: 32, min_clearance: 2.3582, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2549, average_visibility: 6.579, dispersion: 2.1077, characteristic_dimension: 5.0429, tortuosity: 1.0202, trap_depth: 0.1371, score: 0.34}
  - name: wall_gap-medium-020
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 80
    start: {position: [16.027, 38.74], heading: -1.468}
    target: {center: [24.752, 9.896], radius: 2.0}
    obstacles:
      - {center: [37.09, 31.109], radius: 3.0}
      - {center: [39.962, 31.978], radius: 3.0}
      - {center: [42.833, 32.846], radius: 3.0}
      - {center: [45.705, 33.715], radius: 3.0}
      - {center: [48.576, 34.583], radius: 3.0}
      - {center: [26.561, 27.924], radius: 3.0}
      - {center: [23.69, 27.056], radius: 3.0}
      - {center: [20.818, 26.187], radius: 3.0}
      - {center: [17.947, 25.319], radius: 3.0}
      - {center: [15.075, 24.45], radius: 3.0}
      - {center: [12.204, 23.582], radius: 3.0}
      - {center: [9.332, 22.713], radius: 3.0}
      - {center: [6.46, 21.844], radius: 3.0}
      - {center: [3.589, 20.976], radius: 3.0}
      - {center: [0.717, 20.107], radius: 3.0}
    oracle: {waypoints: [[16.027, 38.74], [30.5, 32.5], [31.375, 30.875], [32.5, 27.25], [32.25, 26.0], [24.752, 9.896]], planned_length: 40.4408, driven_length: 39.5609, optimal_time: 13.187, step_limit: 80, oracle_steps: 45, min_clearance: 2.2425, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4724, average_visibility: 6.5656, dispersion: 1.8773, characteristic_dimension: 5.0472, tortuosity: 1.342, trap_depth: 1.1058, score: 0.3911}
  - name: wall_gap-medium-021
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 108
    start: {position: [42.909, 6.596], heading: 3.123}
    target: {center: [11.047, 17.38], radius: 2.0}
    obstacles:
      - {center: [30.696, 26.298], radius: 3.0}
      - {center: [29.734, 23.456], radius: 3.0}
      - {center: [28.772, 20.614], radius: 3.0}
      - {center: [27.811, 17.773], radius: 3.0}
      - {center: [26.849, 14.931], radius: 3.0}
      - {center: [25.887, 12.089], radius: 3.0}
      - {center: [24.925, 9.248], radius: 3.0}
      - {center: [23.964, 6.406], radius: 3.0}
      - {center: [23.002, 3.564], radius: 3.0}
      - {center: [22.04, 0.723], radius: 3.0}
      - {center: [34.222, 36.717], radius: 3.0}
      - {center: [35.184, 39.559], radius: 3.0}
      - {center: [36.146, 42.4], radius: 3.0}
      - {center: [37.107, 45.242], radius: 3.0}
      - {center: [38.069, 48.084], radius: 3.0}
    oracle: {waypoints: [[42.909, 6.596], [35.875, 29.375], [34.75, 30.75], [31.0, 32.0], [29.25, 32.125], [27.125, 31.125], [11.047, 17.38]], planned_length: 54.8252, driven_length: 53.7175, optimal_time: 17.9058, step_limit: 108, oracle_steps: 60, min_clearance: 2.1935, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4946, average_visibility: 6.639, dispersion: 1.5747, characteristic_dimension: 5.0245, tortuosity: 1.6299, trap_depth: 4.9379, score: 0.4959}
  - name: wall_gap-medium-022
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 73
    start: {position: [9.583, 21.098], heading: 0.445}
    target: {center: [42.457, 26.354], radius: 2.0}
    obstacles:
      - {center: [25.765, 21.368], radius: 3.0}
      - {center: [25.292, 24.33], radius: 3.0}
      - {center: [24.818, 27.293], radius: 3.0}
      - {center: [24.344, 30.255], radius: 3.0}
      - {center: [23.871, 33.217], radius: 3.0}
      - {center: [23.397, 36.18], radius: 3.0}
      - {center: [22.924, 39.142], radius: 3.0}
      - {center: [22.45, 42.105], radius: 3.0}
      - {center: [21.976, 45.067], radius: 3.0}
      - {center: [21.503, 48.029], radius: 3.0}
      - {center: [27.502, 10.506], radius: 3.0}
      - {center: [27.976, 7.543], radius: 3.0}
      - {center: [28.449, 4.581], radius: 3.0}
      - {center: [28.923, 1.619], radius: 3.0}
    oracle: {waypoints: [[9.583, 21.098], [24.875, 15.625], [29.125, 16.375], [42.457, 26.354]], planned_length: 37.2106, driven_length: 36.0225, optimal_time: 12.0075, step_limit: 73, oracle_steps: 39, min_clearance: 2.1082, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4978, average_visibility: 6.6044, dispersion: 1.88, characteristic_dimension: 5.1197, tortuosity: 1.1177, trap_depth: 0.0478, score: 0.3383}
  - name: wall_gap-medium-023
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 67
    start: {position: [30.716, 7.497], heading: 1.279}
    target: {center: [40.558, 39.837], radius: 2.0}
    obstacles:
      - {center: [34.516, 23.943], radius: 3.0}
      - {center: [31.646, 24.816], radius: 3.0}
      - {center: [28.776, 25.69], radius: 3.0}
      - {center: [25.906, 26.563], radius: 3.0}
      - {center: [23.036, 27.437], radius: 3.0}
      - {center: [20.166, 28.31], radius: 3.0}
      - {center: [17.296, 29.184], radius: 3.0}
      - {center: [14.426, 30.057], radius: 3.0}
      - {center: [11.556, 30.931], radius: 3.0}
      - {center: [8.686, 31.804], radius: 3.0}
      - {center: [5.816, 32.678], radius: 3.0}
      - {center: [2.946, 33.551], radius: 3.0}
      - {center: [0.076, 34.425], radius: 3.0}
      - {center: [45.039, 20.74], radius: 3.0}
      - {center: [47.909, 19.866], radius: 3.0}
    oracle: {waypoints: [[30.716, 7.497], [41.0, 25.125], [40.558, 39.837]], planned_length: 35.1271, driven_length: 33.496, optimal_time: 11.1653, step_limit: 67, oracle_steps: 35, min_clearance: 1.8394, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.0055, average_visibility: 6.6023, dispersion: 1.9155, characteristic_dimension: 5.0468, tortuosity: 1.0391, trap_depth: 0.0, score: 0.3427}
  - name: wall_gap-medium-024
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 75
    start: {position: [9.909, 5.992], heading: 1.112}
    target: {center: [25.978, 36.605], radius: 2.0}
    obstacles:
      - {center: [6.94, 28.439], radius: 3.0}
      - {center: [4.283, 29.833], radius: 3.0}
      - {center: [1.627, 31.227], radius: 3.0}
      - {center: [16.679, 23.326], radius: 3.0}
      - {center: [19.336, 21.932], radius: 3.0}
      - {center: [21.992, 20.538], radius: 3.0}
      - {center: [24.648, 19.143], radius: 3.0}
      - {center: [27.305, 17.749], radius: 3.0}
      - {center: [29.961, 16.355], radius: 3.0}
      - {center: [32.617, 14.961], radius: 3.0}
      - {center: [35.273, 13.566], radius: 3.0}
      - {center: [37.93, 12.172], radius: 3.0}
      - {center: [40.586, 10.778], radius: 3.0}
      - {center: [43.242, 9.383], radius: 3.0}
      - {center: [45.899, 7.989], radius: 3.0}
      - {center: [48.555, 6.595], radius: 3.0}
    oracle: {waypoints: [[9.909, 5.992], [10.875, 24.0], [12.625, 27.375], [23.375, 36.625], [25.978, 36.605]], planned_length: 38.6205, driven_length: 37.4921, optimal_time: 12.4974, step_limit: 75, oracle_steps: 41, min_clearance: 2.0959, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4633, average_visibility: 6.6321, dispersion: 1.8205, characteristic_dimension: 5.0384, tortuosity: 1.117, trap_depth: 0.0708, score: 0.3391}
  - name: wall_gap-medium-025
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 95
    start: {position: [18.16, 42.022], heading: -2.25}
    target: {center: [9.62, 8.779], radius: 2.0}
    obstacles:
      - {center: [33.75, 20.265], radius: 3.0}
      - {center: [36.656, 19.519], radius: 3.0}
      - {center: [39.561, 18.772], radius: 3.0}
      - {center: [42.467, 18.026], radius: 3.0}
      - {center: [45.373, 17.28], radius: 3.0}
      - {center: [48.278, 16.533], radius: 3.0}
      - {center: [23.096, 23.002], radius: 3.0}
      - {center: [20.19, 23.749], radius: 3.0}
      - {center: [17.285, 24.495], radius: 3.0}
      - {center: [14.379, 25.242], radius: 3.0}
      - {center: [11.473, 25.988], radius: 3.0}
      - {center: [8.568, 26.734], radius: 3.0}
      - {center: [5.662, 27.481], radius: 3.0}
      - {center: [2.757, 28.227], radius: 3.0}
    oracle: {waypoints: [[18.16, 42.022], [28.875, 24.625], [28.125, 20.625], [27.75, 19.125], [14.625, 8.875], [9.62, 8.779]], planned_length: 47.707, driven_length: 47.0645, optimal_time: 15.6882, step_limit: 95, oracle_steps: 54, min_clearance: 2.4934, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.3821, average_visibility: 6.6473, dispersion: 1.5833, characteristic_dimension: 5.0944, tortuosity: 1.39, trap_depth: 1.8365, score: 0.4067}
  - name: wall_gap-medium-026
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 92
    start: {position: [31.278, 13.371], heading: 2.743}
    target: {center: [6.34, 35.353], radius: 2.0}
    obstacles:
      - {center: [7.289, 7.526], radius: 3.0}
      - {center: [5.305, 5.275], radius: 3.0}
      - {center: [3.321, 3.025], radius: 3.0}
      - {center: [1.338, 0.774], radius: 3.0}
      - {center: [14.563, 15.777], radius: 3.0}
      - {center: [16.546, 18.028], radius: 3.0}
      - {center: [18.53, 20.278], radius: 3.0}
      - {center: [20.514, 22.529], radius: 3.0}
      - {center: [22.498, 24.779], radius: 3.0}
      - {center: [24.482, 27.03], radius: 3.0}
      - {center: [26.465, 29.28], radius: 3.0}
      - {center: [28.449, 31.531], radius: 3.0}
      - {center: [30.433, 33.781], radius: 3.0}
      - {center: [32.417, 36.032], radius: 3.0}
      - {center: [34.4, 38.282], radius: 3.0}
      - {center: [36.384, 40.533], radius: 3.0}
      - {center: [38.368, 42.783], radius: 3.0}
      - {center: [40.352, 45.034], radius: 3.0}
      - {center: [42.335, 47.284], radius: 3.0}
      - {center: [44.319, 49.535], radius: 3.0}
    oracle: {waypoints: [[31.278, 13.371], [14.125, 9.75], [12.25, 10.5], [6.375, 16.875], [6.34, 35.353]], planned_length: 46.6978, driven_length: 45.5239, optimal_time: 15.1746, step_limit: 92, oracle_steps: 51, min_clearance: 2.3281, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2782, average_visibility: 6.6243, dispersion: 2.5, characteristic_dimension: 5.0197, tortuosity: 1.4047, trap_depth: 2.2936, score: 0.4428}
  - name: wall_gap-medium-027
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 76
    start: {position: [43.027, 39.877], heading: -2.817}
    target: {center: [12.536, 21.013], radius: 2.0}
    obstacles:
      - {center: [27.026, 31.835], radius: 3.0}
      - {center: [28.605, 29.284], radius: 3.0}
      - {center: [30.183, 26.733], radius: 3.0}
      - {center: [31.762, 24.181], radius: 3.0}
      - {center: [33.34, 21.63], radius: 3.0}
      - {center: [34.919, 19.079], radius: 3.0}
      - {center: [36.497, 16.528], radius: 3.0}
      - {center: [38.075, 13.977], radius: 3.0}
      - {center: [39.654, 11.425], radius: 3.0}
      - {center: [41.232, 8.874], radius: 3.0}
      - {center: [42.811, 6.323], radius: 3.0}
      - {center: [44.389, 3.772], radius: 3.0}
      - {center: [45.967, 1.221], radius: 3.0}
      - {center: [21.239, 41.189], radius: 3.0}
      - {center: [19.661, 43.741], radius: 3.0}
      - {center: [18.082, 46.292], radius: 3.0}
      - {center: [16.504, 48.843], radius: 3.0}
    oracle: {waypoints: [[43.027, 39.877], [25.5, 37.375], [22.375, 35.375], [12.536, 21.013]], planned_length: 38.8239, driven_length: 37.5329, optimal_time: 12.511, step_limit: 76, oracle_steps: 39, min_clearance: 2.1157, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4888, average_visibility: 6.6345, dispersion: 1.7707, characteristic_dimension: 5.1255, tortuosity: 1.0828, trap_depth: 0.1305, score: 0.3326}
  - name: wall_gap-medium-028
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 69
    start: {position: [43.177, 41.46], heading: 3.089}
    target: {center: [9.249, 34.088], radius: 2.0}
    obstacles:
      - {center: [27.661, 35.731], radius: 3.0}
      - {center: [28.298, 32.8], radius: 3.0}
      - {center: [28.936, 29.868], radius: 3.0}
      - {center: [29.573, 26.937], radius: 3.0}
      - {center: [30.21, 24.005], radius: 3.0}
      - {center: [30.847, 21.073], radius: 3.0}
      - {center: [31.484, 18.142], radius: 3.0}
      - {center: [32.121, 15.21], radius: 3.0}
      - {center: [32.758, 12.279], radius: 3.0}
      - {center: [33.395, 9.347], radius: 3.0}
      - {center: [34.032, 6.416], radius: 3.0}
      - {center: [34.669, 3.484], radius: 3.0}
      - {center: [35.306, 0.552], radius: 3.0}
      - {center: [25.326, 46.481], radius: 3.0}
      - {center: [24.689, 49.412], radius: 3.0}
    oracle: {waypoints: [[43.177, 41.46], [27.625, 41.375], [9.249, 34.088]], planned_length: 35.3203, driven_length: 34.028, optimal_time: 11.3427, step_limit: 69, oracle_steps: 35, min_clearance: 2.3102, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2602, average_visibility: 6.6287, dispersion: 1.8042, characteristic_dimension: 5.1538, tortuosity: 1.0173, trap_depth: 0.0061, score: 0.3271}
  - name: wall_gap-medium-029
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 78
    start: {position: [6.097, 12.111], heading: 0.854}
    target: {center: [30.801, 35.21], radius: 2.0}
    obstacles:
      - {center: [8.658, 35.129], radius: 3.0}
      - {center: [6.609, 37.32], radius: 3.0}
      - {center: [4.56, 39.511], radius: 3.0}
      - {center: [2.511, 41.702], radius: 3.0}
      - {center: [0.462, 43.894], radius: 3.0}
      - {center: [16.171, 27.094], radius: 3.0}
      - {center: [18.22, 24.903], radius: 3.0}
      - {center: [20.269, 22.711], radius: 3.0}
      - {center: [22.317, 20.52], radius: 3.0}
      - {center: [24.366, 18.329], radius: 3.0}
      - {center: [26.415, 16.137], radius: 3.0}
      - {center: [28.464, 13.946], radius: 3.0}
      - {center: [30.513, 11.755], radius: 3.0}
      - {center: [32.562, 9.563], radius: 3.0}
      - {center: [34.611, 7.372], radius: 3.0}
      - {center: [36.66, 5.181], radius: 3.0}
      - {center: [38.709, 2.99], radius: 3.0}
      - {center: [40.758, 0.798], radius: 3.0}
    oracle: {waypoints: [[6.097, 12.111], [10.75, 29.5], [17.125, 35.125], [30.801, 35.21]], planned_length: 40.1789, driven_length: 38.5838, optimal_time: 12.8613, step_limit: 78, oracle_steps: 42, min_clearance: 2.2483, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.3908, average_visibility: 6.6421, dispersion: 1.963, characteristic_dimension: 5.0093, tortuosity: 1.188, trap_depth: 0.93, score: 0.3738}
  - name: wall_gap-medium-030
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [44.854, 20.107], heading: -2.872}
    target: {center: [14.771, 17.069], radius: 2.0}
    obstacles:
      - {center: [29.979, 6.299], radius: 3.0}
      - {center: [30.28, 3.314], radius: 3.0}
      - {center: [30.582, 0.329], radius: 3.0}
      - {center: [28.874, 17.243], radius: 3.0}
      - {center: [28.572, 20.228], radius: 3.0}
      - {center: [28.271, 23.213], radius: 3.0}
      - {center: [27.969, 26.198], radius: 3.0}
      - {center: [27.668, 29.182], radius: 3.0}
      - {center: [27.366, 32.167], radius: 3.0}
      - {center: [27.065, 35.152], radius: 3.0}
      - {center: [26.763, 38.137], radius: 3.0}
      - {center: [26.462, 41.122], radius: 3.0}
      - {center: [26.16, 44.106], radius: 3.0}
      - {center: [25.859, 47.091], radius: 3.0}
    oracle: {waypoints: [[44.854, 20.107], [31.25, 12.0], [27.375, 11.5], [14.771, 17.069]], planned_length: 33.523, driven_length: 32.0587, optimal_time: 10.6862, step_limit: 65, oracle_steps: 34, min_clearance: 2.092, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4917, average_visibility: 6.5517, dispersion: 2.1765, characteristic_dimension: 5.0473, tortuosity: 1.1087, trap_depth: 0.0382, score: 0.3455}
  - name: wall_gap-medium-031
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 92
    start: {position: [38.343, 34.919], heading: -2.911}
    target: {center: [14.592, 15.108], radius: 2.0}
    obstacles:
      - {center: [40.98, 9.113], radius: 3.0}
      - {center: [42.901, 6.809], radius: 3.0}
      - {center: [44.823, 4.505], radius: 3.0}
      - {center: [46.744, 2.201], radius: 3.0}
      - {center: [33.934, 17.56], radius: 3.0}
      - {center: [32.012, 19.864], radius: 3.0}
      - {center: [30.09, 22.168], radius: 3.0}
      - {center: [28.169, 24.471], radius: 3.0}
      - {center: [26.247, 26.775], radius: 3.0}
      - {center: [24.325, 29.079], radius: 3.0}
      - {center: [22.404, 31.383], radius: 3.0}
      - {center: [20.482, 33.686], radius: 3.0}
      - {center: [18.561, 35.99], radius: 3.0}
      - {center: [16.639, 38.294], radius: 3.0}
      - {center: [14.717, 40.598], radius: 3.0}
      - {center: [12.796, 42.902], radius: 3.0}
      - {center: [10.874, 45.205], radius: 3.0}
      - {center: [8.953, 47.509], radius: 3.0}
      - {center: [7.031, 49.813], radius: 3.0}
    oracle: {waypoints: [[38.343, 34.919], [39.875, 16.625], [39.0, 14.625], [36.25, 12.375], [34.125, 11.5], [14.592, 15.108]], planned_length: 46.2558, driven_length: 45.806, optimal_time: 15.2687, step_limit: 92, oracle_steps: 52, min_clearance: 2.1288, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4796, average_visibility: 6.5924, dispersion: 1.7754, characteristic_dimension: 5.0396, tortuosity: 1.4956, trap_depth: 3.4415, score: 0.4566}
  - name: wall_gap-medium-032
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 73
    start: {position: [11.727, 20.012], heading: 0.502}
    target: {center: [44.626, 22.209], radius: 2.0}
    obstacles:
      - {center: [31.238, 18.589], radius: 3.0}
      - {center: [31.038, 21.583], radius: 3.0}
      - {center: [30.838, 24.576], radius: 3.0}
      - {center: [30.638, 27.569], radius: 3.0}
      - {center: [30.438, 30.563], radius: 3.0}
      - {center: [30.239, 33.556], radius: 3.0}
      - {center: [30.039, 36.549], radius: 3.0}
      - {center: [29.839, 39.543], radius: 3.0}
      - {center: [29.639, 42.536], radius: 3.0}
      - {center: [29.439, 45.529], radius: 3.0}
      - {center: [29.239, 48.523], radius: 3.0}
      - {center: [31.972, 7.614], radius: 3.0}
      - {center: [32.171, 4.62], radius: 3.0}
      - {center: [32.371, 1.627], radius: 3.0}
    oracle: {waypoints: [[11.727, 20.012], [30.0, 13.0], [34.125, 13.25], [44.626, 22.209]], planned_length: 37.5082, driven_length: 36.2582, optimal_time: 12.0861, step_limit: 73, oracle_steps: 40, min_clearance: 2.0206, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4964, average_visibility: 6.5845, dispersion: 2.0, characteristic_dimension: 5.0216, tortuosity: 1.1376, trap_depth: 0.3243, score: 0.3519}
  - name: wall_gap-medium-033
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 96
    start: {position: [29.119, 37.453], heading: -1.725}
    target: {center: [13.398, 5.717], radius: 2.0}
    obstacles:
      - {center: [39.459, 13.075], radius: 3.0}
      - {center: [42.147, 11.744], radius: 3.0}
      - {center: [44.836, 10.412], radius: 3.0}
      - {center: [47.524, 9.08], radius: 3.0}
      - {center: [29.602, 17.958], radius: 3.0}
      - {center: [26.914, 19.29], radius: 3.0}
      - {center: [24.226, 20.622], radius: 3.0}
      - {center: [21.537, 21.953], radius: 3.0}
      - {center: [18.849, 23.285], radius: 3.0}
      - {center: [16.161, 24.617], radius: 3.0}
      - {center: [13.473, 25.948], radius: 3.0}
      - {center: [10.784, 27.28], radius: 3.0}
      - {center: [8.096, 28.612], radius: 3.0}
      - {center: [5.408, 29.943], radius: 3.0}
      - {center: [2.72, 31.275], radius: 3.0}
      - {center: [0.031, 32.607], radius: 3.0}
    oracle: {waypoints: [[29.119, 37.453], [35.625, 18.625], [35.375, 17.25], [33.75, 14.0], [23.875, 5.625], [13.398, 5.717]], planned_length: 48.3772, driven_length: 47.526, optimal_time: 15.842, step_limit: 96, oracle_steps: 52, min_clearance: 2.1954, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4807, average_visibility: 6.6257, dispersion: 2.0, characteristic_dimension: 5.0221, tortuosity: 1.366, trap_depth: 2.0298, score: 0.4165}
  - name: wall_gap-medium-034
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 81
    start: {position: [32.003, 36.915], heading: -2.167}
    target: {center: [9.654, 15.458], radius: 2.0}
    obstacles:
      - {center: [32.144, 12.26], radius: 3.0}
      - {center: [34.222, 10.095], radius: 3.0}
      - {center: [36.3, 7.931], radius: 3.0}
      - {center: [38.377, 5.767], radius: 3.0}
      - {center: [40.455, 3.603], radius: 3.0}
      - {center: [42.533, 1.439], radius: 3.0}
      - {center: [24.526, 20.195], radius: 3.0}
      - {center: [22.449, 22.359], radius: 3.0}
      - {center: [20.371, 24.523], radius: 3.0}
      - {center: [18.293, 26.687], radius: 3.0}
      - {center: [16.216, 28.851], radius: 3.0}
      - {center: [14.138, 31.015], radius: 3.0}
      - {center: [12.06, 33.179], radius: 3.0}
      - {center: [9.983, 35.343], radius: 3.0}
      - {center: [7.905, 37.507], radius: 3.0}
      - {center: [5.827, 39.672], radius: 3.0}
      - {center: [3.75, 41.836], radius: 3.0}
      - {center: [1.672, 44.0], radius: 3.0}
    oracle: {waypoints: [[32.003, 36.915], [30.125, 18.0], [29.0, 16.875], [26.5, 14.5], [24.125, 14.125], [9.654, 15.458]], planned_length: 40.984, driven_length: 40.0235, optimal_time: 13.3412, step_limit: 81, oracle_steps: 44, min_clearance: 2.3176, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4888, average_visibility: 6.5761, dispersion: 1.8424, characteristic_dimension: 5.0022, tortuosity: 1.3228, trap_depth: 1.9706, score: 0.4091}
  - name: wall_gap-medium-035
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 70
    start: {position: [15.893, 13.653], heading: 0.648}
    target: {center: [29.324, 41.336], radius: 2.0}
    obstacles:
      - {center: [9.989, 32.36], radius: 3.0}
      - {center: [7.29, 33.669], radius: 3.0}
      - {center: [4.591, 34.979], radius: 3.0}
      - {center: [1.892, 36.289], radius: 3.0}
      - {center: [19.885, 27.558], radius: 3.0}
      - {center: [22.584, 26.249], radius: 3.0}
      - {center: [25.284, 24.939], radius: 3.0}
      - {center: [27.983, 23.629], radius: 3.0}
      - {center: [30.682, 22.32], radius: 3.0}
      - {center: [33.381, 21.01], radius: 3.0}
      - {center: [36.08, 19.701], radius: 3.0}
      - {center: [38.779, 18.391], radius: 3.0}
      - {center: [41.478, 17.082], radius: 3.0}
      - {center: [44.177, 15.772], radius: 3.0}
      - {center: [46.876, 14.463], radius: 3.0}
      - {center: [49.575, 13.153], radius: 3.0}
    oracle: {waypoints: [[15.893, 13.653], [13.875, 27.375], [14.125, 28.25], [15.625, 31.375], [26.625, 41.375], [29.324, 41.336]], planned_length: 35.8113, driven_length: 34.6122, optimal_time: 11.5374, step_limit: 70, oracle_steps: 40, min_clearance: 2.0714, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4922, average_visibility: 6.5871, dispersion: 1.931, characteristic_dimension: 5.0156, tortuosity: 1.1639, trap_depth: 0.1499, score: 0.3498}
  - name: wall_gap-medium-036
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 83
    start: {position: [43.892, 22.257], heading: -2.663}
    target: {center: [13.607, 18.829], radius: 2.0}
    obstacles:
      - {center: [27.071, 28.583], radius: 3.0}
      - {center: [27.409, 25.602], radius: 3.0}
      - {center: [27.746, 22.621], radius: 3.0}
      - {center: [28.084, 19.64], radius: 3.0}
      - {center: [28.421, 16.659], radius: 3.0}
      - {center: [28.759, 13.678], radius: 3.0}
      - {center: [29.096, 10.697], radius: 3.0}
      - {center: [29.433, 7.716], radius: 3.0}
      - {center: [29.771, 4.735], radius: 3.0}
      - {center: [30.108, 1.754], radius: 3.0}
      - {center: [25.834, 39.513], radius: 3.0}
      - {center: [25.496, 42.494], radius: 3.0}
      - {center: [25.159, 45.475], radius: 3.0}
      - {center: [24.822, 48.456], radius: 3.0}
    oracle: {waypoints: [[43.892, 22.257], [29.375, 34.125], [27.875, 34.25], [25.0, 33.875], [23.25, 33.25], [13.625, 19.375], [13.607, 18.829]], planned_length: 42.4465, driven_length: 41.3921, optimal_time: 13.7974, step_limit: 83, oracle_steps: 47, min_clearance: 2.2491, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4842, average_visibility: 6.5705, dispersion: 1.9064, characteristic_dimension: 5.0593, tortuosity: 1.3927, trap_depth: 2.274, score: 0.4234}
  - name: wall_gap-medium-037
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 62
    start: {position: [12.052, 12.127], heading: 1.738}
    target: {center: [15.631, 43.261], radius: 2.0}
    obstacles:
      - {center: [5.021, 31.397], radius: 3.0}
      - {center: [2.04, 31.74], radius: 3.0}
      - {center: [15.949, 30.141], radius: 3.0}
      - {center: [18.929, 29.799], radius: 3.0}
      - {center: [21.909, 29.456], radius: 3.0}
      - {center: [24.89, 29.113], radius: 3.0}
      - {center: [27.87, 28.771], radius: 3.0}
      - {center: [30.85, 28.428], radius: 3.0}
      - {center: [33.831, 28.086], radius: 3.0}
      - {center: [36.811, 27.743], radius: 3.0}
      - {center: [39.792, 27.401], radius: 3.0}
      - {center: [42.772, 27.058], radius: 3.0}
      - {center: [45.752, 26.715], radius: 3.0}
      - {center: [48.733, 26.373], radius: 3.0}
    oracle: {waypoints: [[12.052, 12.127], [10.625, 32.0], [15.631, 43.261]], planned_length: 32.2477, driven_length: 30.8776, optimal_time: 10.2925, step_limit: 62, oracle_steps: 32, min_clearance: 2.2623, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1775, average_visibility: 6.577, dispersion: 2.0462, characteristic_dimension: 5.0622, tortuosity: 1.029, trap_depth: 0.0287, score: 0.3396}
  - name: wall_gap-medium-038
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 70
    start: {position: [42.58, 14.157], heading: 1.871}
    target: {center: [25.014, 41.736], radius: 2.0}
    obstacles:
      - {center: [34.891, 28.217], radius: 3.0}
      - {center: [32.361, 26.605], radius: 3.0}
      - {center: [29.83, 24.993], radius: 3.0}
      - {center: [27.3, 23.382], radius: 3.0}
      - {center: [24.77, 21.77], radius: 3.0}
      - {center: [22.239, 20.158], radius: 3.0}
      - {center: [19.709, 18.547], radius: 3.0}
      - {center: [17.179, 16.935], radius: 3.0}
      - {center: [14.648, 15.323], radius: 3.0}
      - {center: [12.118, 13.712], radius: 3.0}
      - {center: [9.588, 12.1], radius: 3.0}
      - {center: [7.057, 10.488], radius: 3.0}
      - {center: [4.527, 8.877], radius: 3.0}
      - {center: [1.997, 7.265], radius: 3.0}
      - {center: [44.169, 34.126], radius: 3.0}
      - {center: [46.699, 35.738], radius: 3.0}
      - {center: [49.229, 37.349], radius: 3.0}
    oracle: {waypoints: [[42.58, 14.157], [40.375, 29.875], [38.375, 32.875], [25.014, 41.736]], planned_length: 35.5097, driven_length: 34.5525, optimal_time: 11.5175, step_limit: 70, oracle_steps: 36, min_clearance: 2.1495, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4835, average_visibility: 6.5965, dispersion: 1.9444, characteristic_dimension: 5.1453, tortuosity: 1.086, trap_depth: 0.1135, score: 0.337}
  - name: wall_gap-medium-039
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 117
    start: {position: [7.166, 8.603], heading: 1.331}
    target: {center: [5.066, 39.543], radius: 2.0}
    obstacles:
      - {center: [22.757, 27.617], radius: 3.0}
      - {center: [19.764, 27.414], radius: 3.0}
      - {center: [16.771, 27.211], radius: 3.0}
      - {center: [13.778, 27.008], radius: 3.0}
      - {center: [10.785, 26.805], radius: 3.0}
      - {center: [7.792, 26.601], radius: 3.0}
      - {center: [4.799, 26.398], radius: 3.0}
      - {center: [1.805, 26.195], radius: 3.0}
      - {center: [33.732, 28.362], radius: 3.0}
      - {center: [36.725, 28.566], radius: 3.0}
      - {center: [39.718, 28.769], radius: 3.0}
      - {center: [42.711, 28.972], radius: 3.0}
      - {center: [45.704, 29.175], radius: 3.0}
      - {center: [48.698, 29.378], radius: 3.0}
    oracle: {waypoints: [[7.166, 8.603], [26.75, 23.125], [27.75, 24.25], [28.375, 26.375], [28.125, 30.125], [27.25, 31.625], [16.875, 39.625], [5.066, 39.543]], planned_length: 58.5063, driven_length: 58.4095, optimal_time: 19.4698, step_limit: 117, oracle_steps: 64, min_clearance: 2.0464, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4782, average_visibility: 6.6742, dispersion: 1.4746, characteristic_dimension: 5.0243, tortuosity: 1.8866, trap_depth: 8.3389, score: 0.5565}
  - name: wall_gap-medium-040
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 74
    start: {position: [43.531, 8.086], heading: 2.269}
    target: {center: [22.044, 33.064], radius: 2.0}
    obstacles:
      - {center: [35.074, 21.019], radius: 3.0}
      - {center: [32.799, 19.063], radius: 3.0}
      - {center: [30.525, 17.107], radius: 3.0}
      - {center: [28.251, 15.15], radius: 3.0}
      - {center: [25.976, 13.194], radius: 3.0}
      - {center: [23.702, 11.237], radius: 3.0}
      - {center: [21.428, 9.281], radius: 3.0}
      - {center: [19.154, 7.324], radius: 3.0}
      - {center: [16.879, 5.368], radius: 3.0}
      - {center: [14.605, 3.411], radius: 3.0}
      - {center: [12.331, 1.455], radius: 3.0}
      - {center: [43.413, 28.193], radius: 3.0}
      - {center: [45.687, 30.149], radius: 3.0}
      - {center: [47.961, 32.106], radius: 3.0}
    oracle: {waypoints: [[43.531, 8.086], [40.75, 22.875], [39.75, 24.0], [28.125, 33.125], [22.044, 33.064]], planned_length: 37.4133, driven_length: 36.542, optimal_time: 12.1807, step_limit: 74, oracle_steps: 40, min_clearance: 2.3352, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.2325, average_visibility: 6.6131, dispersion: 1.9868, characteristic_dimension: 5.0305, tortuosity: 1.1355, trap_depth: 0.4107, score: 0.3606}
  - name: wall_gap-medium-041
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 75
    start: {position: [18.734, 12.827], heading: 1.471}
    target: {center: [23.361, 43.818], radius: 2.0}
    obstacles:
      - {center: [6.494, 33.372], radius: 3.0}
      - {center: [3.527, 33.815], radius: 3.0}
      - {center: [0.56, 34.258], radius: 3.0}
      - {center: [17.374, 31.748], radius: 3.0}
      - {center: [20.341, 31.305], radius: 3.0}
      - {center: [23.308, 30.862], radius: 3.0}
      - {center: [26.275, 30.419], radius: 3.0}
      - {center: [29.242, 29.976], radius: 3.0}
      - {center: [32.209, 29.533], radius: 3.0}
      - {center: [35.176, 29.09], radius: 3.0}
      - {center: [38.144, 28.647], radius: 3.0}
      - {center: [41.111, 28.204], radius: 3.0}
      - {center: [44.078, 27.761], radius: 3.0}
      - {center: [47.045, 27.318], radius: 3.0}
    oracle: {waypoints: [[18.734, 12.827], [11.625, 30.25], [11.75, 30.875], [11.75, 31.125], [12.125, 34.0], [12.5, 35.25], [23.125, 43.875], [23.361, 43.818]], planned_length: 37.8371, driven_length: 37.0369, optimal_time: 12.3456, step_limit: 75, oracle_steps: 40, min_clearance: 2.107, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4973, average_visibility: 6.5798, dispersion: 2.0131, characteristic_dimension: 5.104, tortuosity: 1.2075, trap_depth: 0.4789, score: 0.3632}
  - name: wall_gap-medium-042
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 87
    start: {position: [40.786, 31.232], heading: -2.922}
    target: {center: [8.115, 22.317], radius: 2.0}
    obstacles:
      - {center: [28.018, 8.586], radius: 3.0}
      - {center: [28.807, 5.692], radius: 3.0}
      - {center: [29.597, 2.798], radius: 3.0}
      - {center: [25.122, 19.198], radius: 3.0}
      - {center: [24.332, 22.092], radius: 3.0}
      - {center: [23.542, 24.986], radius: 3.0}
      - {center: [22.753, 27.881], radius: 3.0}
      - {center: [21.963, 30.775], radius: 3.0}
      - {center: [21.173, 33.669], radius: 3.0}
      - {center: [20.383, 36.563], radius: 3.0}
      - {center: [19.594, 39.457], radius: 3.0}
      - {center: [18.804, 42.351], radius: 3.0}
      - {center: [18.014, 45.246], radius: 3.0}
      - {center: [17.224, 48.14], radius: 3.0}
    oracle: {waypoints: [[40.786, 31.232], [29.625, 15.25], [28.5, 14.375], [24.75, 13.375], [22.875, 13.625], [8.115, 22.317]], planned_length: 43.8204, driven_length: 43.2626, optimal_time: 14.4209, step_limit: 87, oracle_steps: 47, min_clearance: 2.0736, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4694, average_visibility: 6.6181, dispersion: 1.7288, characteristic_dimension: 5.0746, tortuosity: 1.294, trap_depth: 1.2038, score: 0.3842}
  - name: wall_gap-medium-043
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 74
    start: {position: [30.134, 16.321], heading: 1.505}
    target: {center: [17.812, 43.876], radius: 2.0}
    obstacles:
      - {center: [28.186, 31.72], radius: 3.0}
      - {center: [25.447, 30.495], radius: 3.0}
      - {center: [22.709, 29.27], radius: 3.0}
      - {center: [19.97, 28.046], radius: 3.0}
      - {center: [17.232, 26.821], radius: 3.0}
      - {center: [14.493, 25.596], radius: 3.0}
      - {center: [11.754, 24.371], radius: 3.0}
      - {center: [9.016, 23.147], radius: 3.0}
      - {center: [6.277, 21.922], radius: 3.0}
      - {center: [3.538, 20.697], radius: 3.0}
      - {center: [0.8, 19.473], radius: 3.0}
      - {center: [38.228, 36.21], radius: 3.0}
      - {center: [40.966, 37.435], radius: 3.0}
      - {center: [43.705, 38.66], radius: 3.0}
      - {center: [46.444, 39.884], radius: 3.0}
      - {center: [49.182, 41.109], radius: 3.0}
    oracle: {waypoints: [[30.134, 16.321], [34.25, 31.75], [32.625, 35.25], [23.125, 43.875], [17.812, 43.876]], planned_length: 37.9717, driven_length: 36.6978, optimal_time: 12.2326, step_limit: 74, oracle_steps: 41, min_clearance: 2.2576, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4872, average_visibility: 6.5721, dispersion: 2.2092, characteristic_dimension: 5.0053, tortuosity: 1.258, trap_depth: 0.5699, score: 0.377}
  - name: wall_gap-medium-044
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 86
    start: {position: [34.95, 11.986], heading: 2.434}
    target: {center: [13.795, 35.272], radius: 2.0}
    obstacles:
      - {center: [8.566, 11.807], radius: 3.0}
      - {center: [6.345, 9.789], radius: 3.0}
      - {center: [4.125, 7.772], radius: 3.0}
      - {center: [1.904, 5.755], radius: 3.0}
      - {center: [16.707, 19.203], radius: 3.0}
      - {center: [18.928, 21.22], radius: 3.0}
      - {center: [21.148, 23.238], radius: 3.0}
      - {center: [23.369, 25.255], radius: 3.0}
      - {center: [25.589, 27.272], radius: 3.0}
      - {center: [27.81, 29.29], radius: 3.0}
      - {center: [30.03, 31.307], radius: 3.0}
      - {center: [32.251, 33.324], radius: 3.0}
      - {center: [34.471, 35.341], radius: 3.0}
      - {center: [36.692, 37.359], radius: 3.0}
      - {center: [38.912, 39.376], radius: 3.0}
      - {center: [41.133, 41.393], radius: 3.0}
      - {center: [43.353, 43.411], radius: 3.0}
      - {center: [45.574, 45.428], radius: 3.0}
      - {center: [47.794, 47.445], radius: 3.0}
    oracle: {waypoints: [[34.95, 11.986], [14.75, 13.5], [13.625, 14.5], [11.25, 17.0], [10.625, 18.875], [11.125, 21.5], [13.795, 35.272]], planned_length: 43.8872, driven_length: 42.7788, optimal_time: 14.2596, step_limit: 86, oracle_steps: 47, min_clearance: 2.3008, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4747, average_visibility: 6.5865, dispersion: 1.7853, characteristic_dimension: 5.0096, tortuosity: 1.395, trap_depth: 2.7642, score: 0.4334}
  - name: wall_gap-medium-045
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 83
    start: {position: [11.632, 40.844], heading: -0.653}
    target: {center: [30.42, 13.378], radius: 2.0}
    obstacles:
      - {center: [16.838, 22.755], radius: 3.0}
      - {center: [19.314, 24.449], radius: 3.0}
      - {center: [21.79, 26.143], radius: 3.0}
      - {center: [24.266, 27.837], radius: 3.0}
      - {center: [26.742, 29.53], radius: 3.0}
      - {center: [29.218, 31.224], radius: 3.0}
      - {center: [31.694, 32.918], radius: 3.0}
      - {center: [34.171, 34.612], radius: 3.0}
      - {center: [36.647, 36.305], radius: 3.0}
      - {center: [39.123, 37.999], radius: 3.0}
      - {center: [41.599, 39.693], radius: 3.0}
      - {center: [44.075, 41.387], radius: 3.0}
      - {center: [46.551, 43.08], radius: 3.0}
      - {center: [49.027, 44.774], radius: 3.0}
      - {center: [7.759, 16.545], radius: 3.0}
      - {center: [5.282, 14.851], radius: 3.0}
      - {center: [2.806, 13.157], radius: 3.0}
      - {center: [0.33, 11.464], radius: 3.0}
    oracle: {waypoints: [[11.632, 40.844], [10.875, 22.0], [11.625, 20.625], [19.125, 13.375], [30.42, 13.378]], planned_length: 42.1518, driven_length: 41.1668, optimal_time: 13.7223, step_limit: 83, oracle_steps: 47, min_clearance: 2.3632, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.1546, average_visibility: 6.6563, dispersion: 1.6706, characteristic_dimension: 5.169, tortuosity: 1.2667, trap_depth: 1.3578, score: 0.391}
  - name: wall_gap-medium-046
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 87
    start: {position: [25.931, 33.292], heading: -1.296}
    target: {center: [39.303, 5.861], radius: 2.0}
    obstacles:
      - {center: [25.897, 13.821], radius: 3.0}
      - {center: [28.594, 15.136], radius: 3.0}
      - {center: [31.291, 16.451], radius: 3.0}
      - {center: [33.987, 17.765], radius: 3.0}
      - {center: [36.684, 19.08], radius: 3.0}
      - {center: [39.381, 20.394], radius: 3.0}
      - {center: [42.077, 21.709], radius: 3.0}
      - {center: [44.774, 23.023], radius: 3.0}
      - {center: [47.471, 24.338], radius: 3.0}
      - {center: [16.009, 9.002], radius: 3.0}
      - {center: [13.313, 7.687], radius: 3.0}
      - {center: [10.616, 6.372], radius: 3.0}
      - {center: [7.919, 5.058], radius: 3.0}
      - {center: [5.223, 3.743], radius: 3.0}
      - {center: [2.526, 2.429], radius: 3.0}
    oracle: {waypoints: [[25.931, 33.292], [20.0, 15.0], [20.125, 13.0], [21.875, 9.5], [28.375, 5.875], [39.303, 5.861]], planned_length: 43.517, driven_length: 43.1371, optimal_time: 14.379, step_limit: 87, oracle_steps: 47, min_clearance: 1.9928, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4702, average_visibility: 6.5736, dispersion: 2.3977, characteristic_dimension: 5.0204, tortuosity: 1.426, trap_depth: 2.1798, score: 0.4351}
  - name: wall_gap-medium-047
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 75
    start: {position: [26.129, 41.576], heading: -1.788}
    target: {center: [27.21, 6.95], radius: 2.0}
    obstacles:
      - {center: [39.463, 25.426], radius: 3.0}
      - {center: [42.462, 25.52], radius: 3.0}
      - {center: [45.46, 25.614], radius: 3.0}
      - {center: [48.459, 25.707], radius: 3.0}
      - {center: [28.469, 25.083], radius: 3.0}
      - {center: [25.47, 24.989], radius: 3.0}
      - {center: [22.472, 24.895], radius: 3.0}
      - {center: [19.473, 24.802], radius: 3.0}
      - {center: [16.475, 24.708], radius: 3.0}
      - {center: [13.476, 24.614], radius: 3.0}
      - {center: [10.477, 24.521], radius: 3.0}
      - {center: [7.479, 24.427], radius: 3.0}
      - {center: [4.48, 24.333], radius: 3.0}
      - {center: [1.482, 24.24], radius: 3.0}
    oracle: {waypoints: [[26.129, 41.576], [33.875, 27.375], [34.0, 23.25], [27.21, 6.95]], planned_length: 37.9608, driven_length: 37.2485, optimal_time: 12.4162, step_limit: 75, oracle_steps: 40, min_clearance: 2.1131, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4734, average_visibility: 6.6164, dispersion: 1.817, characteristic_dimension: 5.0053, tortuosity: 1.0958, trap_depth: 0.3757, score: 0.344}
  - name: wall_gap-medium-048
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 63
    start: {position: [7.033, 41.544], heading: -1.724}
    target: {center: [11.49, 9.271], radius: 2.0}
    obstacles:
      - {center: [12.313, 28.489], radius: 3.0}
      - {center: [15.285, 28.899], radius: 3.0}
      - {center: [18.256, 29.31], radius: 3.0}
      - {center: [21.228, 29.72], radius: 3.0}
      - {center: [24.2, 30.13], radius: 3.0}
      - {center: [27.172, 30.541], radius: 3.0}
      - {center: [30.144, 30.951], radius: 3.0}
      - {center: [33.115, 31.362], radius: 3.0}
      - {center: [36.087, 31.772], radius: 3.0}
      - {center: [39.059, 32.182], radius: 3.0}
      - {center: [42.031, 32.593], radius: 3.0}
      - {center: [45.003, 33.003], radius: 3.0}
      - {center: [47.974, 33.413], radius: 3.0}
      - {center: [1.416, 26.984], radius: 3.0}
    oracle: {waypoints: [[7.033, 41.544], [6.75, 28.75], [11.49, 9.271]], planned_length: 32.8445, driven_length: 31.2465, optimal_time: 10.4155, step_limit: 63, oracle_steps: 32, min_clearance: 2.3558, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.344, average_visibility: 6.6038, dispersion: 2.4361, characteristic_dimension: 5.0919, tortuosity: 1.0081, trap_depth: 0.013, score: 0.3379}
  - name: wall_gap-medium-049
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [38.03, 12.806], heading: 2.686}
    target: {center: [8.465, 20.296], radius: 2.0}
    obstacles:
      - {center: [21.278, 4.486], radius: 3.0}
      - {center: [20.542, 1.577], radius: 3.0}
      - {center: [23.98, 15.149], radius: 3.0}
      - {center: [24.716, 18.057], radius: 3.0}
      - {center: [25.453, 20.965], radius: 3.0}
      - {center: [26.19, 23.873], radius: 3.0}
      - {center: [26.926, 26.781], radius: 3.0}
      - {center: [27.663, 29.689], radius: 3.0}
      - {center: [28.4, 32.598], radius: 3.0}
      - {center: [29.136, 35.506], radius: 3.0}
      - {center: [29.873, 38.414], radius: 3.0}
      - {center: [30.61, 41.322], radius: 3.0}
      - {center: [31.347, 44.23], radius: 3.0}
      - {center: [32.083, 47.138], radius: 3.0}
    oracle: {waypoints: [[38.03, 12.806], [24.75, 9.25], [23.375, 9.625], [20.125, 10.5], [8.465, 20.296]], planned_length: 33.7676, driven_length: 32.2977, optimal_time: 10.7659, step_limit: 65, oracle_steps: 35, min_clearance: 2.1317, buffer: 0.5, swept: false}
    metrics: {closest_obstacle: 2.4925, average_visibility: 6.5749, dispersion: 2.073, characteristic_dimension: 5.0992, tortuosity: 1.1072, trap_depth: 0.0191, score: 0.3413}
