layouts:
  - name: cup-easy-000
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [14.868, 36.688], heading: -1.154}
    target: {center: [31.239, 11.457], radius: 2.0}
    obstacles:
      - {center: [15.649, 16.841], radius: 1.5}
      - {center: [15.104, 17.68], radius: 1.5}
      - {center: [31.587, 27.183], radius: 1.5}
      - {center: [31.043, 28.022], radius: 1.5}
      - {center: [16.193, 16.002], radius: 1.5}
      - {center: [17.419, 16.798], radius: 1.5}
      - {center: [18.645, 17.593], radius: 1.5}
      - {center: [19.871, 18.389], radius: 1.5}
      - {center: [21.097, 19.184], radius: 1.5}
      - {center: [22.323, 19.98], radius: 1.5}
      - {center: [23.549, 20.776], radius: 1.5}
      - {center: [24.775, 21.571], radius: 1.5}
      - {center: [26.002, 22.367], radius: 1.5}
      - {center: [27.228, 23.162], radius: 1.5}
      - {center: [28.454, 23.958], radius: 1.5}
      - {center: [29.68, 24.753], radius: 1.5}
      - {center: [30.906, 25.549], radius: 1.5}
      - {center: [32.132, 26.344], radius: 1.5}
    oracle: {waypoints: [[14.868, 36.688], [33.125, 31.625], [34.625, 30.125], [36.125, 27.625], [36.375, 26.125], [31.239, 11.457]], planned_length: 41.0447, driven_length: 40.7869, optimal_time: 13.5956, step_limit: 82, oracle_steps: 43, min_clearance: 2.5278, buffer: 1.0}
    metrics: {closest_obstacle: 2.5217, average_visibility: 6.7278, dispersion: 1.2048, characteristic_dimension: 9.5248, tortuosity: 1.3647, score: 0.3356}
  - name: cup-easy-001
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [33.735, 39.465], heading: -1.456}
    target: {center: [25.445, 8.687], radius: 2.0}
    obstacles:
      - {center: [20.877, 24.179], radius: 1.5}
      - {center: [21.224, 25.467], radius: 1.5}
      - {center: [21.57, 26.754], radius: 1.5}
      - {center: [21.917, 28.042], radius: 1.5}
      - {center: [22.264, 29.329], radius: 1.5}
      - {center: [22.611, 30.616], radius: 1.5}
      - {center: [34.395, 20.538], radius: 1.5}
      - {center: [34.742, 21.826], radius: 1.5}
      - {center: [35.089, 23.113], radius: 1.5}
      - {center: [35.435, 24.401], radius: 1.5}
      - {center: [35.782, 25.688], radius: 1.5}
      - {center: [36.129, 26.976], radius: 1.5}
      - {center: [20.53, 22.892], radius: 1.5}
      - {center: [21.882, 22.528], radius: 1.5}
      - {center: [23.234, 22.164], radius: 1.5}
      - {center: [24.586, 21.799], radius: 1.5}
      - {center: [25.937, 21.435], radius: 1.5}
      - {center: [27.289, 21.071], radius: 1.5}
      - {center: [28.641, 20.707], radius: 1.5}
      - {center: [29.993, 20.343], radius: 1.5}
      - {center: [31.345, 19.979], radius: 1.5}
      - {center: [32.697, 19.615], radius: 1.5}
      - {center: [34.048, 19.251], radius: 1.5}
    oracle: {waypoints: [[33.735, 39.465], [40.125, 28.125], [40.375, 26.875], [37.625, 17.125], [28.625, 8.625], [25.445, 8.687]], planned_length: 39.9816, driven_length: 39.1234, optimal_time: 13.0411, step_limit: 79, oracle_steps: 41, min_clearance: 2.1445, buffer: 1.0}
    metrics: {closest_obstacle: 2.5024, average_visibility: 6.5658, dispersion: 1.4037, characteristic_dimension: 9.5027, tortuosity: 1.2543, score: 0.3334}
  - name: cup-easy-002
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [9.474, 19.74], heading: 0.285}
    target: {center: [42.944, 17.042], radius: 2.0}
    obstacles:
      - {center: [28.854, 8.947], radius: 1.5}
      - {center: [27.857, 9.027], radius: 1.5}
      - {center: [30.38, 27.886], radius: 1.5}
      - {center: [29.384, 27.966], radius: 1.5}
      - {center: [29.851, 8.867], radius: 1.5}
      - {center: [29.968, 10.323], radius: 1.5}
      - {center: [30.085, 11.78], radius: 1.5}
      - {center: [30.203, 13.237], radius: 1.5}
      - {center: [30.32, 14.694], radius: 1.5}
      - {center: [30.438, 16.151], radius: 1.5}
      - {center: [30.555, 17.608], radius: 1.5}
      - {center: [30.673, 19.064], radius: 1.5}
      - {center: [30.79, 20.521], radius: 1.5}
      - {center: [30.908, 21.978], radius: 1.5}
      - {center: [31.025, 23.435], radius: 1.5}
      - {center: [31.142, 24.892], radius: 1.5}
      - {center: [31.26, 26.348], radius: 1.5}
      - {center: [31.377, 27.805], radius: 1.5}
    oracle: {waypoints: [[9.474, 19.74], [25.875, 5.375], [27.875, 4.875], [29.875, 4.625], [32.125, 5.375], [42.944, 17.042]], planned_length: 44.1626, driven_length: 43.65, optimal_time: 14.55, step_limit: 88, oracle_steps: 46, min_clearance: 2.7291, buffer: 1.0}
    metrics: {closest_obstacle: 2.5253, average_visibility: 6.691, dispersion: 1.5506, characteristic_dimension: 7.3697, tortuosity: 1.3152, score: 0.3788}
  - name: cup-easy-003
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [20.954, 9.107], heading: 0.84}
    target: {center: [32.245, 41.168], radius: 2.0}
    obstacles:
      - {center: [31.965, 24.704], radius: 1.5}
      - {center: [31.485, 23.341], radius: 1.5}
      - {center: [31.005, 21.979], radius: 1.5}
      - {center: [30.525, 20.616], radius: 1.5}
      - {center: [30.045, 19.254], radius: 1.5}
      - {center: [29.566, 17.891], radius: 1.5}
      - {center: [29.086, 16.529], radius: 1.5}
      - {center: [28.606, 15.167], radius: 1.5}
      - {center: [28.126, 13.804], radius: 1.5}
      - {center: [22.532, 28.025], radius: 1.5}
      - {center: [22.053, 26.663], radius: 1.5}
      - {center: [21.573, 25.3], radius: 1.5}
      - {center: [21.093, 23.938], radius: 1.5}
      - {center: [20.613, 22.576], radius: 1.5}
      - {center: [20.133, 21.213], radius: 1.5}
      - {center: [19.654, 19.851], radius: 1.5}
      - {center: [19.174, 18.488], radius: 1.5}
      - {center: [18.694, 17.126], radius: 1.5}
      - {center: [32.444, 26.066], radius: 1.5}
      - {center: [31.097, 26.541], radius: 1.5}
      - {center: [29.75, 27.015], radius: 1.5}
      - {center: [28.402, 27.49], radius: 1.5}
      - {center: [27.055, 27.964], radius: 1.5}
      - {center: [25.707, 28.439], radius: 1.5}
      - {center: [24.36, 28.913], radius: 1.5}
      - {center: [23.012, 29.388], radius: 1.5}
    oracle: {waypoints: [[20.954, 9.107], [15.375, 14.625], [14.625, 16.375], [14.625, 18.125], [19.375, 31.375], [25.125, 37.375], [32.245, 41.168]], planned_length: 41.9542, driven_length: 41.3104, optimal_time: 13.7701, step_limit: 83, oracle_steps: 45, min_clearance: 2.2836, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.4476, dispersion: 1.5976, characteristic_dimension: 9.5013, tortuosity: 1.2343, score: 0.3391}
  - name: cup-easy-004
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [40.067, 22.454], heading: -2.921}
    target: {center: [8.142, 18.662], radius: 2.0}
    obstacles:
      - {center: [22.394, 26.255], radius: 1.5}
      - {center: [23.719, 26.413], radius: 1.5}
      - {center: [25.043, 26.57], radius: 1.5}
      - {center: [26.367, 26.727], radius: 1.5}
      - {center: [27.691, 26.884], radius: 1.5}
      - {center: [29.015, 27.042], radius: 1.5}
      - {center: [24.046, 12.353], radius: 1.5}
      - {center: [25.37, 12.51], radius: 1.5}
      - {center: [26.694, 12.668], radius: 1.5}
      - {center: [28.018, 12.825], radius: 1.5}
      - {center: [29.342, 12.982], radius: 1.5}
      - {center: [30.666, 13.139], radius: 1.5}
      - {center: [21.07, 26.098], radius: 1.5}
      - {center: [21.236, 24.708], radius: 1.5}
      - {center: [21.401, 23.318], radius: 1.5}
      - {center: [21.566, 21.927], radius: 1.5}
      - {center: [21.731, 20.537], radius: 1.5}
      - {center: [21.896, 19.147], radius: 1.5}
      - {center: [22.061, 17.757], radius: 1.5}
      - {center: [22.226, 16.367], radius: 1.5}
      - {center: [22.391, 14.976], radius: 1.5}
      - {center: [22.557, 13.586], radius: 1.5}
      - {center: [22.722, 12.196], radius: 1.5}
    oracle: {waypoints: [[40.067, 22.454], [31.125, 30.625], [29.375, 31.125], [19.875, 30.125], [18.375, 29.125], [8.142, 18.662]], planned_length: 39.9235, driven_length: 39.2751, optimal_time: 13.0917, step_limit: 79, oracle_steps: 42, min_clearance: 2.2173, buffer: 1.0}
    metrics: {closest_obstacle: 2.5136, average_visibility: 6.5534, dispersion: 1.4161, characteristic_dimension: 9.5369, tortuosity: 1.2418, score: 0.3314}
  - name: cup-easy-005
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [20.596, 10.07], heading: 1.799}
    target: {center: [24.397, 41.627], radius: 2.0}
    obstacles:
      - {center: [27.415, 28.082], radius: 1.5}
      - {center: [27.242, 26.648], radius: 1.5}
      - {center: [27.069, 25.214], radius: 1.5}
      - {center: [26.896, 23.78], radius: 1.5}
      - {center: [26.724, 22.345], radius: 1.5}
      - {center: [26.551, 20.911], radius: 1.5}
      - {center: [26.378, 19.477], radius: 1.5}
      - {center: [26.205, 18.043], radius: 1.5}
      - {center: [26.033, 16.609], radius: 1.5}
      - {center: [17.487, 29.278], radius: 1.5}
      - {center: [17.314, 27.844], radius: 1.5}
      - {center: [17.141, 26.41], radius: 1.5}
      - {center: [16.968, 24.976], radius: 1.5}
      - {center: [16.796, 23.542], radius: 1.5}
      - {center: [16.623, 22.107], radius: 1.5}
      - {center: [16.45, 20.673], radius: 1.5}
      - {center: [16.277, 19.239], radius: 1.5}
      - {center: [16.104, 17.805], radius: 1.5}
      - {center: [27.588, 29.516], radius: 1.5}
      - {center: [26.169, 29.687], radius: 1.5}
      - {center: [24.751, 29.858], radius: 1.5}
      - {center: [23.333, 30.028], radius: 1.5}
      - {center: [21.914, 30.199], radius: 1.5}
      - {center: [20.496, 30.37], radius: 1.5}
      - {center: [19.078, 30.541], radius: 1.5}
      - {center: [17.659, 30.712], radius: 1.5}
    oracle: {waypoints: [[20.596, 10.07], [28.375, 13.125], [29.875, 14.875], [31.625, 29.375], [31.625, 30.625], [30.375, 32.625], [24.397, 41.627]], planned_length: 39.6821, driven_length: 39.4519, optimal_time: 13.1506, step_limit: 79, oracle_steps: 43, min_clearance: 2.1207, buffer: 1.0}
    metrics: {closest_obstacle: 2.5112, average_visibility: 6.3652, dispersion: 1.75, characteristic_dimension: 9.5378, tortuosity: 1.2485, score: 0.3461}
  - name: cup-easy-006
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [9.646, 29.998], heading: -0.176}
    target: {center: [40.329, 21.172], radius: 2.0}
    obstacles:
      - {center: [25.634, 16.582], radius: 1.5}
      - {center: [24.673, 16.858], radius: 1.5}
      - {center: [30.887, 34.841], radius: 1.5}
      - {center: [29.925, 35.118], radius: 1.5}
      - {center: [26.595, 16.305], radius: 1.5}
      - {center: [26.999, 17.71], radius: 1.5}
      - {center: [27.403, 19.115], radius: 1.5}
      - {center: [27.807, 20.519], radius: 1.5}
      - {center: [28.211, 21.924], radius: 1.5}
      - {center: [28.615, 23.328], radius: 1.5}
      - {center: [29.019, 24.733], radius: 1.5}
      - {center: [29.423, 26.137], radius: 1.5}
      - {center: [29.827, 27.542], radius: 1.5}
      - {center: [30.231, 28.947], radius: 1.5}
      - {center: [30.635, 30.351], radius: 1.5}
      - {center: [31.039, 31.756], radius: 1.5}
      - {center: [31.444, 33.16], radius: 1.5}
      - {center: [31.848, 34.565], radius: 1.5}
    oracle: {waypoints: [[9.646, 29.998], [21.875, 13.875], [23.375, 12.875], [26.875, 12.125], [28.875, 12.875], [40.329, 21.172]], planned_length: 41.8977, driven_length: 41.2902, optimal_time: 13.7634, step_limit: 83, oracle_steps: 43, min_clearance: 2.6676, buffer: 1.0}
    metrics: {closest_obstacle: 2.5137, average_visibility: 6.7371, dispersion: 1.1479, characteristic_dimension: 9.5138, tortuosity: 1.3123, score: 0.3285}
  - name: cup-easy-007
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [29.781, 7.986], heading: 1.968}
    target: {center: [23.984, 40.117], radius: 2.0}
    obstacles:
      - {center: [31.429, 27.321], radius: 1.5}
      - {center: [31.686, 25.9], radius: 1.5}
      - {center: [31.942, 24.478], radius: 1.5}
      - {center: [32.199, 23.057], radius: 1.5}
      - {center: [32.455, 21.635], radius: 1.5}
      - {center: [32.712, 20.214], radius: 1.5}
      - {center: [32.968, 18.792], radius: 1.5}
      - {center: [33.224, 17.371], radius: 1.5}
      - {center: [33.481, 15.949], radius: 1.5}
      - {center: [21.588, 25.546], radius: 1.5}
      - {center: [21.845, 24.124], radius: 1.5}
      - {center: [22.101, 22.703], radius: 1.5}
      - {center: [22.357, 21.281], radius: 1.5}
      - {center: [22.614, 19.86], radius: 1.5}
      - {center: [22.87, 18.438], radius: 1.5}
      - {center: [23.127, 17.017], radius: 1.5}
      - {center: [23.383, 15.595], radius: 1.5}
      - {center: [23.64, 14.174], radius: 1.5}
      - {center: [31.173, 28.743], radius: 1.5}
      - {center: [29.767, 28.489], radius: 1.5}
      - {center: [28.361, 28.235], radius: 1.5}
      - {center: [26.955, 27.982], radius: 1.5}
      - {center: [25.549, 27.728], radius: 1.5}
      - {center: [24.143, 27.474], radius: 1.5}
      - {center: [22.737, 27.221], radius: 1.5}
      - {center: [21.332, 26.967], radius: 1.5}
    oracle: {waypoints: [[29.781, 7.986], [36.375, 13.125], [37.375, 14.375], [37.625, 16.625], [35.125, 30.125], [33.875, 31.875], [23.984, 40.117]], planned_length: 40.9796, driven_length: 40.8183, optimal_time: 13.6061, step_limit: 82, oracle_steps: 44, min_clearance: 2.3195, buffer: 1.0}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.4076, dispersion: 1.7091, characteristic_dimension: 9.5305, tortuosity: 1.2551, score: 0.345}
  - name: cup-easy-008
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [19.176, 8.056], heading: 1.185}
    target: {center: [24.356, 40.418], radius: 2.0}
    obstacles:
      - {center: [26.222, 26.605], radius: 1.5}
      - {center: [25.994, 25.179], radius: 1.5}
      - {center: [25.765, 23.753], radius: 1.5}
      - {center: [25.537, 22.326], radius: 1.5}
      - {center: [25.309, 20.9], radius: 1.5}
      - {center: [25.081, 19.474], radius: 1.5}
      - {center: [24.852, 18.048], radius: 1.5}
      - {center: [24.624, 16.621], radius: 1.5}
      - {center: [24.396, 15.195], radius: 1.5}
      - {center: [16.348, 28.186], radius: 1.5}
      - {center: [16.119, 26.759], radius: 1.5}
      - {center: [15.891, 25.333], radius: 1.5}
      - {center: [15.663, 23.907], radius: 1.5}
      - {center: [15.435, 22.48], radius: 1.5}
      - {center: [15.206, 21.054], radius: 1.5}
      - {center: [14.978, 19.628], radius: 1.5}
      - {center: [14.75, 18.202], radius: 1.5}
      - {center: [14.521, 16.775], radius: 1.5}
      - {center: [26.45, 28.032], radius: 1.5}
      - {center: [25.04, 28.257], radius: 1.5}
      - {center: [23.629, 28.483], radius: 1.5}
      - {center: [22.218, 28.709], radius: 1.5}
      - {center: [20.808, 28.935], radius: 1.5}
      - {center: [19.397, 29.16], radius: 1.5}
      - {center: [17.987, 29.386], radius: 1.5}
      - {center: [16.576, 29.612], radius: 1.5}
    oracle: {waypoints: [[19.176, 8.056], [26.875, 11.875], [28.125, 13.375], [29.625, 21.375], [30.625, 28.625], [29.875, 30.375], [24.356, 40.418]], planned_length: 39.3683, driven_length: 39.2409, optimal_time: 13.0803, step_limit: 79, oracle_steps: 41, min_clearance: 2.2595, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.3874, dispersion: 1.7107, characteristic_dimension: 9.5442, tortuosity: 1.2012, score: 0.3384}
  - name: cup-easy-009
    dim: 2
    family: cup
    tier: easy
    step_limit: 78
    start: {position: [7.171, 24.027], heading: -0.249}
    target: {center: [36.828, 28.756], radius: 2.0}
    obstacles:
      - {center: [25.289, 21.885], radius: 1.5}
      - {center: [23.862, 21.658], radius: 1.5}
      - {center: [22.436, 21.43], radius: 1.5}
      - {center: [21.009, 21.203], radius: 1.5}
      - {center: [19.583, 20.975], radius: 1.5}
      - {center: [18.157, 20.748], radius: 1.5}
      - {center: [16.73, 20.52], radius: 1.5}
      - {center: [15.304, 20.293], radius: 1.5}
      - {center: [13.877, 20.065], radius: 1.5}
      - {center: [23.714, 31.76], radius: 1.5}
      - {center: [22.287, 31.533], radius: 1.5}
      - {center: [20.861, 31.305], radius: 1.5}
      - {center: [19.435, 31.078], radius: 1.5}
      - {center: [18.008, 30.85], radius: 1.5}
      - {center: [16.582, 30.623], radius: 1.5}
      - {center: [15.155, 30.395], radius: 1.5}
      - {center: [13.729, 30.168], radius: 1.5}
      - {center: [12.303, 29.94], radius: 1.5}
      - {center: [26.715, 22.112], radius: 1.5}
      - {center: [26.49, 23.523], radius: 1.5}
      - {center: [26.265, 24.934], radius: 1.5}
      - {center: [26.04, 26.345], radius: 1.5}
      - {center: [25.815, 27.755], radius: 1.5}
      - {center: [25.59, 29.166], radius: 1.5}
      - {center: [25.365, 30.577], radius: 1.5}
      - {center: [25.14, 31.988], radius: 1.5}
    oracle: {waypoints: [[7.171, 24.027], [8.375, 31.375], [9.625, 33.125], [11.625, 34.125], [25.625, 36.125], [27.125, 35.625], [36.828, 28.756]], planned_length: 39.4442, driven_length: 38.9544, optimal_time: 12.9848, step_limit: 78, oracle_steps: 43, min_clearance: 2.3078, buffer: 1.0}
    metrics: {closest_obstacle: 2.5272, average_visibility: 6.3604, dispersion: 1.8239, characteristic_dimension: 9.5529, tortuosity: 1.3134, score: 0.3551}
  - name: cup-easy-010
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [26.681, 42.631], heading: -1.327}
    target: {center: [19.481, 9.639], radius: 2.0}
    obstacles:
      - {center: [16.214, 23.986], radius: 1.5}
      - {center: [16.498, 25.289], radius: 1.5}
      - {center: [16.782, 26.592], radius: 1.5}
      - {center: [17.067, 27.894], radius: 1.5}
      - {center: [17.351, 29.197], radius: 1.5}
      - {center: [17.635, 30.5], radius: 1.5}
      - {center: [29.892, 21.001], radius: 1.5}
      - {center: [30.176, 22.304], radius: 1.5}
      - {center: [30.46, 23.606], radius: 1.5}
      - {center: [30.745, 24.909], radius: 1.5}
      - {center: [31.029, 26.212], radius: 1.5}
      - {center: [31.313, 27.514], radius: 1.5}
      - {center: [15.929, 22.684], radius: 1.5}
      - {center: [17.297, 22.385], radius: 1.5}
      - {center: [18.665, 22.087], radius: 1.5}
      - {center: [20.033, 21.788], radius: 1.5}
      - {center: [21.401, 21.489], radius: 1.5}
      - {center: [22.768, 21.191], radius: 1.5}
      - {center: [24.136, 20.892], radius: 1.5}
      - {center: [25.504, 20.594], radius: 1.5}
      - {center: [26.872, 20.295], radius: 1.5}
      - {center: [28.24, 19.997], radius: 1.5}
      - {center: [29.607, 19.698], radius: 1.5}
    oracle: {waypoints: [[26.681, 42.631], [14.375, 33.125], [13.375, 30.625], [11.875, 22.875], [11.875, 21.625], [12.875, 19.875], [19.481, 9.639]], planned_length: 41.5845, driven_length: 40.7757, optimal_time: 13.5919, step_limit: 82, oracle_steps: 44, min_clearance: 2.1667, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.5647, dispersion: 1.4048, characteristic_dimension: 9.5032, tortuosity: 1.2315, score: 0.3304}
  - name: cup-easy-011
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [29.466, 12.176], heading: 2.124}
    target: {center: [21.546, 41.896], radius: 2.0}
    obstacles:
      - {center: [28.675, 29.368], radius: 1.5}
      - {center: [29.047, 27.973], radius: 1.5}
      - {center: [29.419, 26.577], radius: 1.5}
      - {center: [29.791, 25.181], radius: 1.5}
      - {center: [30.163, 23.785], radius: 1.5}
      - {center: [30.535, 22.39], radius: 1.5}
      - {center: [30.907, 20.994], radius: 1.5}
      - {center: [31.279, 19.598], radius: 1.5}
      - {center: [31.651, 18.202], radius: 1.5}
      - {center: [19.013, 26.793], radius: 1.5}
      - {center: [19.385, 25.398], radius: 1.5}
      - {center: [19.757, 24.002], radius: 1.5}
      - {center: [20.128, 22.606], radius: 1.5}
      - {center: [20.5, 21.21], radius: 1.5}
      - {center: [20.872, 19.815], radius: 1.5}
      - {center: [21.244, 18.419], radius: 1.5}
      - {center: [21.616, 17.023], radius: 1.5}
      - {center: [21.988, 15.627], radius: 1.5}
      - {center: [28.303, 30.764], radius: 1.5}
      - {center: [26.923, 30.396], radius: 1.5}
      - {center: [25.543, 30.028], radius: 1.5}
      - {center: [24.162, 29.66], radius: 1.5}
      - {center: [22.782, 29.293], radius: 1.5}
      - {center: [21.401, 28.925], radius: 1.5}
      - {center: [20.021, 28.557], radius: 1.5}
      - {center: [18.641, 28.189], radius: 1.5}
    oracle: {waypoints: [[29.466, 12.176], [34.375, 15.125], [35.625, 16.875], [35.875, 18.625], [31.875, 32.875], [22.625, 41.875], [21.546, 41.896]], planned_length: 38.4309, driven_length: 38.0006, optimal_time: 12.6669, step_limit: 77, oracle_steps: 42, min_clearance: 2.2463, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.3637, dispersion: 1.729, characteristic_dimension: 9.5049, tortuosity: 1.2495, score: 0.3465}
  - name: cup-easy-012
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [39.888, 27.435], heading: -2.95}
    target: {center: [10.57, 15.996], radius: 2.0}
    obstacles:
      - {center: [21.85, 24.537], radius: 1.5}
      - {center: [23.195, 25.062], radius: 1.5}
      - {center: [24.541, 25.587], radius: 1.5}
      - {center: [25.887, 26.112], radius: 1.5}
      - {center: [27.232, 26.637], radius: 1.5}
      - {center: [28.578, 27.162], radius: 1.5}
      - {center: [29.923, 27.687], radius: 1.5}
      - {center: [31.269, 28.212], radius: 1.5}
      - {center: [32.615, 28.737], radius: 1.5}
      - {center: [25.485, 15.221], radius: 1.5}
      - {center: [26.83, 15.746], radius: 1.5}
      - {center: [28.176, 16.271], radius: 1.5}
      - {center: [29.521, 16.796], radius: 1.5}
      - {center: [30.867, 17.321], radius: 1.5}
      - {center: [32.213, 17.846], radius: 1.5}
      - {center: [33.558, 18.371], radius: 1.5}
      - {center: [34.904, 18.896], radius: 1.5}
      - {center: [36.25, 19.421], radius: 1.5}
      - {center: [20.504, 24.012], radius: 1.5}
      - {center: [21.023, 22.681], radius: 1.5}
      - {center: [21.543, 21.35], radius: 1.5}
      - {center: [22.062, 20.019], radius: 1.5}
      - {center: [22.581, 18.689], radius: 1.5}
      - {center: [23.1, 17.358], radius: 1.5}
      - {center: [23.62, 16.027], radius: 1.5}
      - {center: [24.139, 14.696], radius: 1.5}
    oracle: {waypoints: [[39.888, 27.435], [34.625, 32.375], [32.625, 32.875], [30.625, 32.375], [18.125, 27.375], [10.625, 18.875], [10.57, 15.996]], planned_length: 39.0196, driven_length: 39.1933, optimal_time: 13.0644, step_limit: 79, oracle_steps: 42, min_clearance: 2.2428, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.3935, dispersion: 1.6962, characteristic_dimension: 9.5063, tortuosity: 1.2399, score: 0.3435}
  - name: cup-easy-013
    dim: 2
    family: cup
    tier: easy
    step_limit: 81
    start: {position: [31.958, 41.795], heading: -1.768}
    target: {center: [26.9, 8.46], radius: 2.0}
    obstacles:
      - {center: [23.371, 23.328], radius: 1.5}
      - {center: [23.588, 24.756], radius: 1.5}
      - {center: [23.805, 26.184], radius: 1.5}
      - {center: [24.021, 27.612], radius: 1.5}
      - {center: [24.238, 29.04], radius: 1.5}
      - {center: [24.455, 30.468], radius: 1.5}
      - {center: [24.671, 31.896], radius: 1.5}
      - {center: [24.888, 33.324], radius: 1.5}
      - {center: [25.105, 34.752], radius: 1.5}
      - {center: [33.258, 21.828], radius: 1.5}
      - {center: [33.475, 23.256], radius: 1.5}
      - {center: [33.691, 24.684], radius: 1.5}
      - {center: [33.908, 26.112], radius: 1.5}
      - {center: [34.125, 27.54], radius: 1.5}
      - {center: [34.341, 28.968], radius: 1.5}
      - {center: [34.558, 30.396], radius: 1.5}
      - {center: [34.775, 31.824], radius: 1.5}
      - {center: [34.991, 33.252], radius: 1.5}
      - {center: [23.155, 21.899], radius: 1.5}
      - {center: [24.567, 21.685], radius: 1.5}
      - {center: [25.979, 21.471], radius: 1.5}
      - {center: [27.392, 21.257], radius: 1.5}
      - {center: [28.804, 21.042], radius: 1.5}
      - {center: [30.217, 20.828], radius: 1.5}
      - {center: [31.629, 20.614], radius: 1.5}
      - {center: [33.041, 20.399], radius: 1.5}
    oracle: {waypoints: [[31.958, 41.795], [38.625, 35.375], [39.125, 33.125], [36.875, 18.625], [32.125, 13.625], [26.9, 8.46]], planned_length: 40.4775, driven_length: 40.4819, optimal_time: 13.494, step_limit: 81, oracle_steps: 43, min_clearance: 2.218, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.3995, dispersion: 1.6687, characteristic_dimension: 9.5045, tortuosity: 1.2005, score: 0.3375}
  - name: cup-easy-014
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [37.444, 13.898], heading: 2.444}
    target: {center: [12.467, 35.581], radius: 2.0}
    obstacles:
      - {center: [27.244, 31.05], radius: 1.5}
      - {center: [28.251, 30.176], radius: 1.5}
      - {center: [29.258, 29.302], radius: 1.5}
      - {center: [30.265, 28.428], radius: 1.5}
      - {center: [31.272, 27.554], radius: 1.5}
      - {center: [32.279, 26.68], radius: 1.5}
      - {center: [18.067, 20.478], radius: 1.5}
      - {center: [19.074, 19.604], radius: 1.5}
      - {center: [20.08, 18.73], radius: 1.5}
      - {center: [21.087, 17.856], radius: 1.5}
      - {center: [22.094, 16.982], radius: 1.5}
      - {center: [23.101, 16.107], radius: 1.5}
      - {center: [26.238, 31.924], radius: 1.5}
      - {center: [25.32, 30.867], radius: 1.5}
      - {center: [24.402, 29.81], radius: 1.5}
      - {center: [23.484, 28.752], radius: 1.5}
      - {center: [22.566, 27.695], radius: 1.5}
      - {center: [21.649, 26.638], radius: 1.5}
      - {center: [20.731, 25.581], radius: 1.5}
      - {center: [19.813, 24.523], radius: 1.5}
      - {center: [18.895, 23.466], radius: 1.5}
      - {center: [17.978, 22.409], radius: 1.5}
      - {center: [17.06, 21.352], radius: 1.5}
    oracle: {waypoints: [[37.444, 13.898], [36.375, 27.625], [35.375, 29.375], [28.125, 35.625], [25.875, 36.125], [12.467, 35.581]], planned_length: 41.0801, driven_length: 40.7103, optimal_time: 13.5701, step_limit: 82, oracle_steps: 43, min_clearance: 2.1543, buffer: 1.0}
    metrics: {closest_obstacle: 2.5222, average_visibility: 6.5666, dispersion: 1.3976, characteristic_dimension: 9.5425, tortuosity: 1.242, score: 0.3302}
  - name: cup-easy-015
    dim: 2
    family: cup
    tier: easy
    step_limit: 78
    start: {position: [36.394, 36.343], heading: -2.73}
    target: {center: [16.277, 12.888], radius: 2.0}
    obstacles:
      - {center: [22.373, 26.23], radius: 1.5}
      - {center: [23.313, 27.327], radius: 1.5}
      - {center: [24.254, 28.423], radius: 1.5}
      - {center: [25.194, 29.52], radius: 1.5}
      - {center: [26.135, 30.616], radius: 1.5}
      - {center: [27.075, 31.712], radius: 1.5}
      - {center: [28.015, 32.809], radius: 1.5}
      - {center: [28.956, 33.905], radius: 1.5}
      - {center: [29.896, 35.002], radius: 1.5}
      - {center: [29.963, 19.72], radius: 1.5}
      - {center: [30.904, 20.816], radius: 1.5}
      - {center: [31.844, 21.913], radius: 1.5}
      - {center: [32.785, 23.009], radius: 1.5}
      - {center: [33.725, 24.106], radius: 1.5}
      - {center: [34.665, 25.202], radius: 1.5}
      - {center: [35.606, 26.298], radius: 1.5}
      - {center: [36.546, 27.395], radius: 1.5}
      - {center: [37.487, 28.491], radius: 1.5}
      - {center: [21.433, 25.134], radius: 1.5}
      - {center: [22.517, 24.204], radius: 1.5}
      - {center: [23.601, 23.274], radius: 1.5}
      - {center: [24.686, 22.344], radius: 1.5}
      - {center: [25.77, 21.414], radius: 1.5}
      - {center: [26.854, 20.484], radius: 1.5}
      - {center: [27.939, 19.554], radius: 1.5}
      - {center: [29.023, 18.624], radius: 1.5}
    oracle: {waypoints: [[36.394, 36.343], [30.625, 39.125], [28.375, 38.875], [26.375, 37.375], [16.375, 25.375], [16.277, 12.888]], planned_length: 39.2765, driven_length: 38.6913, optimal_time: 12.8971, step_limit: 78, oracle_steps: 41, min_clearance: 2.3397, buffer: 1.0}
    metrics: {closest_obstacle: 2.5118, average_visibility: 6.4017, dispersion: 1.7233, characteristic_dimension: 9.5355, tortuosity: 1.2711, score: 0.3472}
  - name: cup-easy-016
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [26.549, 7.796], heading: 1.94}
    target: {center: [31.008, 39.979], radius: 2.0}
    obstacles:
      - {center: [36.373, 26.355], radius: 1.5}
      - {center: [36.19, 25.035], radius: 1.5}
      - {center: [36.007, 23.714], radius: 1.5}
      - {center: [35.824, 22.393], radius: 1.5}
      - {center: [35.641, 21.073], radius: 1.5}
      - {center: [35.458, 19.752], radius: 1.5}
      - {center: [22.505, 28.277], radius: 1.5}
      - {center: [22.322, 26.956], radius: 1.5}
      - {center: [22.139, 25.636], radius: 1.5}
      - {center: [21.956, 24.315], radius: 1.5}
      - {center: [21.773, 22.994], radius: 1.5}
      - {center: [21.59, 21.673], radius: 1.5}
      - {center: [36.556, 27.676], radius: 1.5}
      - {center: [35.169, 27.868], radius: 1.5}
      - {center: [33.782, 28.06], radius: 1.5}
      - {center: [32.396, 28.253], radius: 1.5}
      - {center: [31.009, 28.445], radius: 1.5}
      - {center: [29.622, 28.637], radius: 1.5}
      - {center: [28.235, 28.829], radius: 1.5}
      - {center: [26.849, 29.021], radius: 1.5}
      - {center: [25.462, 29.213], radius: 1.5}
      - {center: [24.075, 29.406], radius: 1.5}
      - {center: [22.688, 29.598], radius: 1.5}
    oracle: {waypoints: [[26.549, 7.796], [38.625, 17.125], [39.625, 19.125], [40.625, 27.875], [40.375, 29.375], [38.875, 31.125], [31.008, 39.979]], planned_length: 41.9725, driven_length: 41.3711, optimal_time: 13.7904, step_limit: 83, oracle_steps: 45, min_clearance: 2.1498, buffer: 1.0}
    metrics: {closest_obstacle: 2.5055, average_visibility: 6.5548, dispersion: 1.4438, characteristic_dimension: 9.5128, tortuosity: 1.2918, score: 0.339}
  - name: cup-easy-017
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [28.421, 38.361], heading: -2.313}
    target: {center: [16.539, 10.301], radius: 2.0}
    obstacles:
      - {center: [12.44, 25.575], radius: 1.5}
      - {center: [12.829, 26.496], radius: 1.5}
      - {center: [29.936, 18.166], radius: 1.5}
      - {center: [30.326, 19.087], radius: 1.5}
      - {center: [12.05, 24.654], radius: 1.5}
      - {center: [13.396, 24.084], radius: 1.5}
      - {center: [14.741, 23.514], radius: 1.5}
      - {center: [16.087, 22.944], radius: 1.5}
      - {center: [17.433, 22.374], radius: 1.5}
      - {center: [18.779, 21.804], radius: 1.5}
      - {center: [20.125, 21.235], radius: 1.5}
      - {center: [21.471, 20.665], radius: 1.5}
      - {center: [22.817, 20.095], radius: 1.5}
      - {center: [24.162, 19.525], radius: 1.5}
      - {center: [25.508, 18.955], radius: 1.5}
      - {center: [26.854, 18.385], radius: 1.5}
      - {center: [28.2, 17.815], radius: 1.5}
      - {center: [29.546, 17.246], radius: 1.5}
    oracle: {waypoints: [[28.421, 38.361], [34.375, 19.625], [34.375, 17.875], [32.875, 14.875], [28.125, 10.375], [16.539, 10.301]], planned_length: 42.8928, driven_length: 42.2, optimal_time: 14.0667, step_limit: 85, oracle_steps: 45, min_clearance: 2.6296, buffer: 1.0}
    metrics: {closest_obstacle: 2.5123, average_visibility: 6.7852, dispersion: 1.0636, characteristic_dimension: 9.5123, tortuosity: 1.4076, score: 0.3354}
  - name: cup-easy-018
    dim: 2
    family: cup
    tier: easy
    step_limit: 78
    start: {position: [41.73, 33.395], heading: -2.642}
    target: {center: [11.038, 26.684], radius: 2.0}
    obstacles:
      - {center: [23.297, 35.51], radius: 1.5}
      - {center: [24.708, 35.818], radius: 1.5}
      - {center: [26.119, 36.127], radius: 1.5}
      - {center: [27.53, 36.435], radius: 1.5}
      - {center: [28.941, 36.744], radius: 1.5}
      - {center: [30.352, 37.052], radius: 1.5}
      - {center: [31.763, 37.361], radius: 1.5}
      - {center: [33.174, 37.669], radius: 1.5}
      - {center: [34.586, 37.978], radius: 1.5}
      - {center: [25.433, 25.74], radius: 1.5}
      - {center: [26.844, 26.049], radius: 1.5}
      - {center: [28.255, 26.358], radius: 1.5}
      - {center: [29.666, 26.666], radius: 1.5}
      - {center: [31.077, 26.975], radius: 1.5}
      - {center: [32.488, 27.283], radius: 1.5}
      - {center: [33.899, 27.592], radius: 1.5}
      - {center: [35.311, 27.9], radius: 1.5}
      - {center: [36.722, 28.209], radius: 1.5}
      - {center: [21.886, 35.201], radius: 1.5}
      - {center: [22.191, 33.806], radius: 1.5}
      - {center: [22.496, 32.41], radius: 1.5}
      - {center: [22.801, 31.014], radius: 1.5}
      - {center: [23.106, 29.619], radius: 1.5}
      - {center: [23.411, 28.223], radius: 1.5}
      - {center: [23.717, 26.828], radius: 1.5}
      - {center: [24.022, 25.432], radius: 1.5}
    oracle: {waypoints: [[41.73, 33.395], [40.625, 26.625], [39.375, 25.125], [38.125, 24.375], [24.375, 21.375], [22.875, 21.375], [11.038, 26.684]], planned_length: 38.8164, driven_length: 38.6777, optimal_time: 12.8926, step_limit: 78, oracle_steps: 41, min_clearance: 2.2109, buffer: 1.0}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.3595, dispersion: 1.7325, characteristic_dimension: 9.5255, tortuosity: 1.2355, score: 0.3444}
  - name: cup-easy-019
    dim: 2
    family: cup
    tier: easy
    step_limit: 78
    start: {position: [38.954, 19.435], heading: 2.962}
    target: {center: [10.206, 31.782], radius: 2.0}
    obstacles:
      - {center: [25.309, 29.682], radius: 1.5}
      - {center: [26.636, 29.112], radius: 1.5}
      - {center: [27.963, 28.542], radius: 1.5}
      - {center: [29.291, 27.972], radius: 1.5}
      - {center: [30.618, 27.402], radius: 1.5}
      - {center: [31.945, 26.832], radius: 1.5}
      - {center: [33.272, 26.262], radius: 1.5}
      - {center: [34.599, 25.692], radius: 1.5}
      - {center: [35.927, 25.122], radius: 1.5}
      - {center: [21.363, 20.493], radius: 1.5}
      - {center: [22.69, 19.923], radius: 1.5}
      - {center: [24.017, 19.353], radius: 1.5}
      - {center: [25.344, 18.783], radius: 1.5}
      - {center: [26.672, 18.213], radius: 1.5}
      - {center: [27.999, 17.643], radius: 1.5}
      - {center: [29.326, 17.073], radius: 1.5}
      - {center: [30.653, 16.503], radius: 1.5}
      - {center: [31.98, 15.933], radius: 1.5}
      - {center: [23.982, 30.252], radius: 1.5}
      - {center: [23.418, 28.939], radius: 1.5}
      - {center: [22.854, 27.627], radius: 1.5}
      - {center: [22.291, 26.314], radius: 1.5}
      - {center: [21.727, 25.001], radius: 1.5}
      - {center: [21.163, 23.689], radius: 1.5}
      - {center: [20.599, 22.376], radius: 1.5}
      - {center: [20.035, 21.063], radius: 1.5}
    oracle: {waypoints: [[38.954, 19.435], [40.125, 25.625], [39.375, 27.375], [34.625, 31.875], [24.125, 34.375], [10.206, 31.782]], planned_length: 39.6988, driven_length: 38.8114, optimal_time: 12.9371, step_limit: 78, oracle_steps: 43, min_clearance: 2.202, buffer: 1.0}
    metrics: {closest_obstacle: 2.5077, average_visibility: 6.4887, dispersion: 1.7375, characteristic_dimension: 9.5112, tortuosity: 1.2688, score: 0.3454}
  - name: cup-easy-020
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [35.557, 12.828], heading: 1.778}
    target: {center: [15.721, 36.971], radius: 2.0}
    obstacles:
      - {center: [30.161, 32.939], radius: 1.5}
      - {center: [30.796, 32.166], radius: 1.5}
      - {center: [15.481, 20.877], radius: 1.5}
      - {center: [16.116, 20.105], radius: 1.5}
      - {center: [29.526, 33.712], radius: 1.5}
      - {center: [28.397, 32.784], radius: 1.5}
      - {center: [27.268, 31.856], radius: 1.5}
      - {center: [26.139, 30.928], radius: 1.5}
      - {center: [25.009, 30.0], radius: 1.5}
      - {center: [23.88, 29.072], radius: 1.5}
      - {center: [22.751, 28.145], radius: 1.5}
      - {center: [21.622, 27.217], radius: 1.5}
      - {center: [20.492, 26.289], radius: 1.5}
      - {center: [19.363, 25.361], radius: 1.5}
      - {center: [18.234, 24.433], radius: 1.5}
      - {center: [17.104, 23.506], radius: 1.5}
      - {center: [15.975, 22.578], radius: 1.5}
      - {center: [14.846, 21.65], radius: 1.5}
    oracle: {waypoints: [[35.557, 12.828], [34.875, 33.125], [33.875, 34.875], [31.875, 37.125], [29.875, 37.875], [15.721, 36.971]], planned_length: 41.6533, driven_length: 41.1295, optimal_time: 13.7098, step_limit: 83, oracle_steps: 42, min_clearance: 2.5706, buffer: 1.0}
    metrics: {closest_obstacle: 2.5177, average_visibility: 6.7344, dispersion: 1.131, characteristic_dimension: 9.5232, tortuosity: 1.333, score: 0.3302}
  - name: cup-easy-021
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [34.402, 39.143], heading: -2.112}
    target: {center: [20.302, 9.759], radius: 2.0}
    obstacles:
      - {center: [21.593, 26.527], radius: 1.5}
      - {center: [22.218, 27.829], radius: 1.5}
      - {center: [22.843, 29.131], radius: 1.5}
      - {center: [23.468, 30.434], radius: 1.5}
      - {center: [24.093, 31.736], radius: 1.5}
      - {center: [24.718, 33.038], radius: 1.5}
      - {center: [25.343, 34.34], radius: 1.5}
      - {center: [25.968, 35.643], radius: 1.5}
      - {center: [26.593, 36.945], radius: 1.5}
      - {center: [30.609, 22.201], radius: 1.5}
      - {center: [31.234, 23.503], radius: 1.5}
      - {center: [31.859, 24.805], radius: 1.5}
      - {center: [32.484, 26.107], radius: 1.5}
      - {center: [33.109, 27.41], radius: 1.5}
      - {center: [33.733, 28.712], radius: 1.5}
      - {center: [34.358, 30.014], radius: 1.5}
      - {center: [34.983, 31.316], radius: 1.5}
      - {center: [35.608, 32.619], radius: 1.5}
      - {center: [20.968, 25.225], radius: 1.5}
      - {center: [22.256, 24.607], radius: 1.5}
      - {center: [23.544, 23.989], radius: 1.5}
      - {center: [24.832, 23.37], radius: 1.5}
      - {center: [26.12, 22.752], radius: 1.5}
      - {center: [27.408, 22.134], radius: 1.5}
      - {center: [28.696, 21.516], radius: 1.5}
      - {center: [29.984, 20.898], radius: 1.5}
    oracle: {waypoints: [[34.402, 39.143], [39.125, 34.875], [39.625, 33.125], [39.625, 31.375], [33.375, 18.625], [24.625, 9.875], [20.302, 9.759]], planned_length: 40.8342, driven_length: 41.2069, optimal_time: 13.7356, step_limit: 83, oracle_steps: 45, min_clearance: 2.2483, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.4253, dispersion: 1.5758, characteristic_dimension: 9.5053, tortuosity: 1.2529, score: 0.3414}
  - name: cup-easy-022
    dim: 2
    family: cup
    tier: easy
    step_limit: 81
    start: {position: [8.992, 32.612], heading: -0.115}
    target: {center: [40.567, 22.212], radius: 2.0}
    obstacles:
      - {center: [26.301, 20.739], radius: 1.5}
      - {center: [25.035, 21.156], radius: 1.5}
      - {center: [23.769, 21.573], radius: 1.5}
      - {center: [22.502, 21.99], radius: 1.5}
      - {center: [21.236, 22.407], radius: 1.5}
      - {center: [19.969, 22.824], radius: 1.5}
      - {center: [30.681, 34.036], radius: 1.5}
      - {center: [29.415, 34.453], radius: 1.5}
      - {center: [28.148, 34.871], radius: 1.5}
      - {center: [26.882, 35.288], radius: 1.5}
      - {center: [25.615, 35.705], radius: 1.5}
      - {center: [24.349, 36.122], radius: 1.5}
      - {center: [27.568, 20.322], radius: 1.5}
      - {center: [28.006, 21.652], radius: 1.5}
      - {center: [28.444, 22.981], radius: 1.5}
      - {center: [28.882, 24.311], radius: 1.5}
      - {center: [29.32, 25.641], radius: 1.5}
      - {center: [29.758, 26.971], radius: 1.5}
      - {center: [30.196, 28.3], radius: 1.5}
      - {center: [30.633, 29.63], radius: 1.5}
      - {center: [31.071, 30.96], radius: 1.5}
      - {center: [31.509, 32.29], radius: 1.5}
      - {center: [31.947, 33.619], radius: 1.5}
    oracle: {waypoints: [[8.992, 32.612], [16.875, 20.125], [18.125, 19.125], [27.375, 16.125], [29.375, 16.625], [40.567, 22.212]], planned_length: 40.6628, driven_length: 40.3908, optimal_time: 13.4636, step_limit: 81, oracle_steps: 43, min_clearance: 2.1744, buffer: 1.0}
    metrics: {closest_obstacle: 2.5263, average_visibility: 6.5605, dispersion: 1.4268, characteristic_dimension: 9.5528, tortuosity: 1.2232, score: 0.3283}
  - name: cup-easy-023
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [12.497, 15.9], heading: 0.46}
    target: {center: [38.124, 36.225], radius: 2.0}
    obstacles:
      - {center: [32.591, 21.475], radius: 1.5}
      - {center: [31.807, 20.854], radius: 1.5}
      - {center: [20.784, 36.362], radius: 1.5}
      - {center: [20.0, 35.74], radius: 1.5}
      - {center: [33.374, 22.097], radius: 1.5}
      - {center: [32.466, 23.242], radius: 1.5}
      - {center: [31.558, 24.387], radius: 1.5}
      - {center: [30.649, 25.532], radius: 1.5}
      - {center: [29.741, 26.677], radius: 1.5}
      - {center: [28.833, 27.822], radius: 1.5}
      - {center: [27.925, 28.967], radius: 1.5}
      - {center: [27.017, 30.113], radius: 1.5}
      - {center: [26.108, 31.258], radius: 1.5}
      - {center: [25.2, 32.403], radius: 1.5}
      - {center: [24.292, 33.548], radius: 1.5}
      - {center: [23.384, 34.693], radius: 1.5}
      - {center: [22.476, 35.838], radius: 1.5}
      - {center: [21.567, 36.983], radius: 1.5}
    oracle: {waypoints: [[12.497, 15.9], [33.125, 16.875], [35.625, 18.625], [38.125, 21.375], [38.124, 36.225]], planned_length: 42.2692, driven_length: 41.8315, optimal_time: 13.9438, step_limit: 84, oracle_steps: 43, min_clearance: 2.5911, buffer: 1.0}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.7693, dispersion: 1.0643, characteristic_dimension: 9.5041, tortuosity: 1.2923, score: 0.3237}
  - name: cup-easy-024
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [19.324, 7.741], heading: 1.603}
    target: {center: [26.912, 39.694], radius: 2.0}
    obstacles:
      - {center: [33.983, 24.71], radius: 1.5}
      - {center: [33.752, 23.737], radius: 1.5}
      - {center: [15.497, 29.1], radius: 1.5}
      - {center: [15.266, 28.127], radius: 1.5}
      - {center: [34.214, 25.683], radius: 1.5}
      - {center: [32.792, 26.02], radius: 1.5}
      - {center: [31.37, 26.358], radius: 1.5}
      - {center: [29.948, 26.696], radius: 1.5}
      - {center: [28.526, 27.033], radius: 1.5}
      - {center: [27.104, 27.371], radius: 1.5}
      - {center: [25.682, 27.709], radius: 1.5}
      - {center: [24.26, 28.046], radius: 1.5}
      - {center: [22.838, 28.384], radius: 1.5}
      - {center: [21.416, 28.722], radius: 1.5}
      - {center: [19.994, 29.059], radius: 1.5}
      - {center: [18.572, 29.397], radius: 1.5}
      - {center: [17.15, 29.735], radius: 1.5}
      - {center: [15.728, 30.072], radius: 1.5}
    oracle: {waypoints: [[19.324, 7.741], [11.125, 27.625], [11.625, 31.125], [12.875, 33.125], [25.875, 39.625], [26.912, 39.694]], planned_length: 42.9758, driven_length: 42.0101, optimal_time: 14.0034, step_limit: 85, oracle_steps: 43, min_clearance: 2.6098, buffer: 1.0}
    metrics: {closest_obstacle: 2.508, average_visibility: 6.7487, dispersion: 1.0867, characteristic_dimension: 9.5133, tortuosity: 1.3086, score: 0.3264}
  - name: cup-easy-025
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [10.876, 26.992], heading: 0.004}
    target: {center: [41.009, 22.782], radius: 2.0}
    obstacles:
      - {center: [28.051, 19.336], radius: 1.5}
      - {center: [26.62, 19.536], radius: 1.5}
      - {center: [25.19, 19.736], radius: 1.5}
      - {center: [23.759, 19.936], radius: 1.5}
      - {center: [22.328, 20.136], radius: 1.5}
      - {center: [20.898, 20.336], radius: 1.5}
      - {center: [19.467, 20.536], radius: 1.5}
      - {center: [18.037, 20.735], radius: 1.5}
      - {center: [16.606, 20.935], radius: 1.5}
      - {center: [29.434, 29.24], radius: 1.5}
      - {center: [28.004, 29.44], radius: 1.5}
      - {center: [26.573, 29.64], radius: 1.5}
      - {center: [25.143, 29.84], radius: 1.5}
      - {center: [23.712, 30.04], radius: 1.5}
      - {center: [22.282, 30.24], radius: 1.5}
      - {center: [20.851, 30.439], radius: 1.5}
      - {center: [19.42, 30.639], radius: 1.5}
      - {center: [17.99, 30.839], radius: 1.5}
      - {center: [29.481, 19.137], radius: 1.5}
      - {center: [29.679, 20.551], radius: 1.5}
      - {center: [29.877, 21.966], radius: 1.5}
      - {center: [30.074, 23.381], radius: 1.5}
      - {center: [30.272, 24.796], radius: 1.5}
      - {center: [30.47, 26.211], radius: 1.5}
      - {center: [30.667, 27.626], radius: 1.5}
      - {center: [30.865, 29.04], radius: 1.5}
    oracle: {waypoints: [[10.876, 26.992], [15.125, 33.875], [16.875, 34.875], [19.625, 34.875], [32.625, 32.875], [36.625, 29.125], [41.009, 22.782]], planned_length: 39.2009, driven_length: 38.4579, optimal_time: 12.8193, step_limit: 77, oracle_steps: 41, min_clearance: 2.362, buffer: 1.0}
    metrics: {closest_obstacle: 2.5033, average_visibility: 6.3733, dispersion: 1.8354, characteristic_dimension: 9.5033, tortuosity: 1.2884, score: 0.3538}
  - name: cup-easy-026
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [13.617, 13.496], heading: 0.817}
    target: {center: [33.639, 36.004], radius: 2.0}
    obstacles:
      - {center: [28.624, 21.328], radius: 1.5}
      - {center: [27.664, 20.249], radius: 1.5}
      - {center: [26.704, 19.17], radius: 1.5}
      - {center: [25.744, 18.09], radius: 1.5}
      - {center: [24.784, 17.011], radius: 1.5}
      - {center: [23.824, 15.932], radius: 1.5}
      - {center: [22.864, 14.853], radius: 1.5}
      - {center: [21.904, 13.773], radius: 1.5}
      - {center: [20.944, 12.694], radius: 1.5}
      - {center: [21.153, 27.975], radius: 1.5}
      - {center: [20.193, 26.895], radius: 1.5}
      - {center: [19.233, 25.816], radius: 1.5}
      - {center: [18.272, 24.737], radius: 1.5}
      - {center: [17.312, 23.658], radius: 1.5}
      - {center: [16.352, 22.578], radius: 1.5}
      - {center: [15.392, 21.499], radius: 1.5}
      - {center: [14.432, 20.42], radius: 1.5}
      - {center: [13.472, 19.341], radius: 1.5}
      - {center: [29.584, 22.407], radius: 1.5}
      - {center: [28.517, 23.357], radius: 1.5}
      - {center: [27.45, 24.306], radius: 1.5}
      - {center: [26.382, 25.256], radius: 1.5}
      - {center: [25.315, 26.205], radius: 1.5}
      - {center: [24.247, 27.155], radius: 1.5}
      - {center: [23.18, 28.104], radius: 1.5}
      - {center: [22.113, 29.054], radius: 1.5}
    oracle: {waypoints: [[13.617, 13.496], [10.125, 16.875], [9.375, 18.625], [9.375, 20.375], [10.625, 22.375], [20.625, 33.375], [33.639, 36.004]], planned_length: 39.0146, driven_length: 39.0039, optimal_time: 13.0013, step_limit: 79, oracle_steps: 43, min_clearance: 2.2757, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.3764, dispersion: 1.7468, characteristic_dimension: 9.5114, tortuosity: 1.2951, score: 0.352}
  - name: cup-easy-027
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [21.982, 42.928], heading: -1.767}
    target: {center: [17.682, 12.66], radius: 2.0}
    obstacles:
      - {center: [13.27, 27.748], radius: 1.5}
      - {center: [13.473, 29.178], radius: 1.5}
      - {center: [13.676, 30.608], radius: 1.5}
      - {center: [13.879, 32.038], radius: 1.5}
      - {center: [14.083, 33.469], radius: 1.5}
      - {center: [14.286, 34.899], radius: 1.5}
      - {center: [14.489, 36.329], radius: 1.5}
      - {center: [14.692, 37.759], radius: 1.5}
      - {center: [14.895, 39.189], radius: 1.5}
      - {center: [23.171, 26.342], radius: 1.5}
      - {center: [23.374, 27.772], radius: 1.5}
      - {center: [23.577, 29.202], radius: 1.5}
      - {center: [23.78, 30.632], radius: 1.5}
      - {center: [23.983, 32.062], radius: 1.5}
      - {center: [24.186, 33.492], radius: 1.5}
      - {center: [24.39, 34.922], radius: 1.5}
      - {center: [24.593, 36.352], radius: 1.5}
      - {center: [24.796, 37.782], radius: 1.5}
      - {center: [13.067, 26.318], radius: 1.5}
      - {center: [14.481, 26.117], radius: 1.5}
      - {center: [15.896, 25.916], radius: 1.5}
      - {center: [17.31, 25.715], radius: 1.5}
      - {center: [18.724, 25.514], radius: 1.5}
      - {center: [20.139, 25.313], radius: 1.5}
      - {center: [21.553, 25.113], radius: 1.5}
      - {center: [22.967, 24.912], radius: 1.5}
    oracle: {waypoints: [[21.982, 42.928], [26.875, 41.375], [28.375, 39.875], [28.875, 38.125], [27.125, 24.125], [26.125, 22.375], [17.682, 12.66]], planned_length: 38.0705, driven_length: 38.2777, optimal_time: 12.7592, step_limit: 77, oracle_steps: 42, min_clearance: 2.2684, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.3534, dispersion: 1.7532, characteristic_dimension: 9.5108, tortuosity: 1.2453, score: 0.3469}
  - name: cup-easy-028
    dim: 2
    family: cup
    tier: easy
    step_limit: 81
    start: {position: [19.959, 43.154], heading: -1.549}
    target: {center: [21.147, 12.497], radius: 2.0}
    obstacles:
      - {center: [9.809, 26.261], radius: 1.5}
      - {center: [9.77, 27.261], radius: 1.5}
      - {center: [28.795, 26.997], radius: 1.5}
      - {center: [28.756, 27.996], radius: 1.5}
      - {center: [9.848, 25.262], radius: 1.5}
      - {center: [11.308, 25.319], radius: 1.5}
      - {center: [12.769, 25.375], radius: 1.5}
      - {center: [14.229, 25.432], radius: 1.5}
      - {center: [15.689, 25.488], radius: 1.5}
      - {center: [17.15, 25.545], radius: 1.5}
      - {center: [18.61, 25.602], radius: 1.5}
      - {center: [20.071, 25.658], radius: 1.5}
      - {center: [21.531, 25.715], radius: 1.5}
      - {center: [22.992, 25.771], radius: 1.5}
      - {center: [24.452, 25.828], radius: 1.5}
      - {center: [25.913, 25.885], radius: 1.5}
      - {center: [27.373, 25.941], radius: 1.5}
      - {center: [28.833, 25.998], radius: 1.5}
    oracle: {waypoints: [[19.959, 43.154], [32.375, 30.125], [32.875, 28.125], [32.875, 24.875], [32.125, 23.625], [21.147, 12.497]], planned_length: 40.3985, driven_length: 40.1713, optimal_time: 13.3904, step_limit: 81, oracle_steps: 42, min_clearance: 2.4985, buffer: 1.0}
    metrics: {closest_obstacle: 2.5103, average_visibility: 6.7369, dispersion: 1.1411, characteristic_dimension: 9.5104, tortuosity: 1.3168, score: 0.329}
  - name: cup-easy-029
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [39.089, 33.727], heading: -2.949}
    target: {center: [8.065, 28.029], radius: 2.0}
    obstacles:
      - {center: [20.013, 34.136], radius: 1.5}
      - {center: [21.434, 34.397], radius: 1.5}
      - {center: [22.854, 34.658], radius: 1.5}
      - {center: [24.275, 34.919], radius: 1.5}
      - {center: [25.696, 35.18], radius: 1.5}
      - {center: [27.117, 35.441], radius: 1.5}
      - {center: [28.537, 35.702], radius: 1.5}
      - {center: [29.958, 35.963], radius: 1.5}
      - {center: [31.379, 36.224], radius: 1.5}
      - {center: [21.819, 24.301], radius: 1.5}
      - {center: [23.24, 24.562], radius: 1.5}
      - {center: [24.661, 24.823], radius: 1.5}
      - {center: [26.081, 25.084], radius: 1.5}
      - {center: [27.502, 25.345], radius: 1.5}
      - {center: [28.923, 25.605], radius: 1.5}
      - {center: [30.343, 25.866], radius: 1.5}
      - {center: [31.764, 26.127], radius: 1.5}
      - {center: [33.185, 26.388], radius: 1.5}
      - {center: [18.592, 33.876], radius: 1.5}
      - {center: [18.85, 32.47], radius: 1.5}
      - {center: [19.108, 31.065], radius: 1.5}
      - {center: [19.367, 29.66], radius: 1.5}
      - {center: [19.625, 28.255], radius: 1.5}
      - {center: [19.883, 26.85], radius: 1.5}
      - {center: [20.141, 25.445], radius: 1.5}
      - {center: [20.399, 24.04], radius: 1.5}
    oracle: {waypoints: [[39.089, 33.727], [34.125, 39.375], [32.125, 40.375], [25.125, 39.375], [16.875, 37.625], [15.625, 36.625], [8.065, 28.029]], planned_length: 38.3083, driven_length: 38.4108, optimal_time: 12.8036, step_limit: 77, oracle_steps: 41, min_clearance: 2.3328, buffer: 1.0}
    metrics: {closest_obstacle: 2.5015, average_visibility: 6.3649, dispersion: 1.7935, characteristic_dimension: 9.5175, tortuosity: 1.2145, score: 0.3434}
  - name: cup-easy-030
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [23.855, 9.761], heading: 2.179}
    target: {center: [18.829, 42.74], radius: 2.0}
    obstacles:
      - {center: [24.828, 27.948], radius: 1.5}
      - {center: [25.046, 26.52], radius: 1.5}
      - {center: [25.263, 25.092], radius: 1.5}
      - {center: [25.481, 23.664], radius: 1.5}
      - {center: [25.699, 22.236], radius: 1.5}
      - {center: [25.916, 20.808], radius: 1.5}
      - {center: [26.134, 19.38], radius: 1.5}
      - {center: [26.351, 17.952], radius: 1.5}
      - {center: [26.569, 16.524], radius: 1.5}
      - {center: [14.942, 26.442], radius: 1.5}
      - {center: [15.16, 25.014], radius: 1.5}
      - {center: [15.377, 23.586], radius: 1.5}
      - {center: [15.595, 22.158], radius: 1.5}
      - {center: [15.813, 20.73], radius: 1.5}
      - {center: [16.03, 19.302], radius: 1.5}
      - {center: [16.248, 17.874], radius: 1.5}
      - {center: [16.466, 16.446], radius: 1.5}
      - {center: [16.683, 15.018], radius: 1.5}
      - {center: [24.61, 29.376], radius: 1.5}
      - {center: [23.198, 29.161], radius: 1.5}
      - {center: [21.786, 28.946], radius: 1.5}
      - {center: [20.374, 28.73], radius: 1.5}
      - {center: [18.961, 28.515], radius: 1.5}
      - {center: [17.549, 28.3], radius: 1.5}
      - {center: [16.137, 28.085], radius: 1.5}
      - {center: [14.725, 27.869], radius: 1.5}
    oracle: {waypoints: [[23.855, 9.761], [29.125, 13.375], [30.125, 14.375], [30.625, 16.125], [30.375, 19.625], [28.375, 31.125], [18.829, 42.74]], planned_length: 39.8404, driven_length: 39.1586, optimal_time: 13.0529, step_limit: 79, oracle_steps: 43, min_clearance: 2.4045, buffer: 1.0}
    metrics: {closest_obstacle: 2.5097, average_visibility: 6.3936, dispersion: 1.6646, characteristic_dimension: 9.5257, tortuosity: 1.1943, score: 0.3361}
  - name: cup-easy-031
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [22.679, 11.118], heading: 1.025}
    target: {center: [34.642, 40.517], radius: 2.0}
    obstacles:
      - {center: [33.88, 26.083], radius: 1.5}
      - {center: [33.335, 24.745], radius: 1.5}
      - {center: [32.791, 23.407], radius: 1.5}
      - {center: [32.247, 22.069], radius: 1.5}
      - {center: [31.702, 20.732], radius: 1.5}
      - {center: [31.158, 19.394], radius: 1.5}
      - {center: [30.613, 18.056], radius: 1.5}
      - {center: [30.069, 16.718], radius: 1.5}
      - {center: [29.525, 15.38], radius: 1.5}
      - {center: [24.617, 29.852], radius: 1.5}
      - {center: [24.073, 28.514], radius: 1.5}
      - {center: [23.529, 27.176], radius: 1.5}
      - {center: [22.984, 25.838], radius: 1.5}
      - {center: [22.44, 24.501], radius: 1.5}
      - {center: [21.895, 23.163], radius: 1.5}
      - {center: [21.351, 21.825], radius: 1.5}
      - {center: [20.806, 20.487], radius: 1.5}
      - {center: [20.262, 19.149], radius: 1.5}
      - {center: [34.424, 27.421], radius: 1.5}
      - {center: [33.101, 27.96], radius: 1.5}
      - {center: [31.778, 28.498], radius: 1.5}
      - {center: [30.455, 29.036], radius: 1.5}
      - {center: [29.131, 29.575], radius: 1.5}
      - {center: [27.808, 30.113], radius: 1.5}
      - {center: [26.485, 30.652], radius: 1.5}
      - {center: [25.162, 31.19], radius: 1.5}
    oracle: {waypoints: [[22.679, 11.118], [30.875, 11.375], [32.875, 12.875], [38.625, 27.125], [38.125, 29.375], [34.642, 40.517]], planned_length: 40.045, driven_length: 39.4537, optimal_time: 13.1512, step_limit: 79, oracle_steps: 42, min_clearance: 2.1379, buffer: 1.0}
    metrics: {closest_obstacle: 2.5079, average_visibility: 6.3849, dispersion: 1.716, characteristic_dimension: 9.5116, tortuosity: 1.2617, score: 0.3469}
  - name: cup-easy-032
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [38.95, 29.224], heading: -2.551}
    target: {center: [11.066, 15.402], radius: 2.0}
    obstacles:
      - {center: [16.607, 30.296], radius: 1.5}
      - {center: [17.503, 30.74], radius: 1.5}
      - {center: [25.046, 13.273], radius: 1.5}
      - {center: [25.942, 13.717], radius: 1.5}
      - {center: [15.711, 29.852], radius: 1.5}
      - {center: [16.36, 28.542], radius: 1.5}
      - {center: [17.009, 27.233], radius: 1.5}
      - {center: [17.658, 25.923], radius: 1.5}
      - {center: [18.308, 24.614], radius: 1.5}
      - {center: [18.957, 23.304], radius: 1.5}
      - {center: [19.606, 21.995], radius: 1.5}
      - {center: [20.255, 20.685], radius: 1.5}
      - {center: [20.904, 19.376], radius: 1.5}
      - {center: [21.553, 18.067], radius: 1.5}
      - {center: [22.202, 16.757], radius: 1.5}
      - {center: [22.851, 15.448], radius: 1.5}
      - {center: [23.501, 14.138], radius: 1.5}
      - {center: [24.15, 12.829], radius: 1.5}
    oracle: {waypoints: [[38.95, 29.224], [29.125, 11.125], [27.625, 9.875], [24.375, 8.625], [22.375, 9.125], [11.066, 15.402]], planned_length: 41.0242, driven_length: 40.853, optimal_time: 13.6177, step_limit: 82, oracle_steps: 42, min_clearance: 2.6359, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.7268, dispersion: 1.1807, characteristic_dimension: 9.5062, tortuosity: 1.3182, score: 0.3307}
  - name: cup-easy-033
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [15.575, 36.044], heading: -1.307}
    target: {center: [35.57, 12.217], radius: 2.0}
    obstacles:
      - {center: [24.264, 18.752], radius: 1.5}
      - {center: [23.335, 19.859], radius: 1.5}
      - {center: [22.407, 20.965], radius: 1.5}
      - {center: [21.478, 22.072], radius: 1.5}
      - {center: [20.55, 23.178], radius: 1.5}
      - {center: [19.621, 24.285], radius: 1.5}
      - {center: [18.693, 25.391], radius: 1.5}
      - {center: [17.764, 26.498], radius: 1.5}
      - {center: [16.836, 27.604], radius: 1.5}
      - {center: [31.924, 25.18], radius: 1.5}
      - {center: [30.996, 26.287], radius: 1.5}
      - {center: [30.067, 27.393], radius: 1.5}
      - {center: [29.139, 28.5], radius: 1.5}
      - {center: [28.21, 29.606], radius: 1.5}
      - {center: [27.281, 30.713], radius: 1.5}
      - {center: [26.353, 31.819], radius: 1.5}
      - {center: [25.424, 32.926], radius: 1.5}
      - {center: [24.496, 34.032], radius: 1.5}
      - {center: [25.192, 17.646], radius: 1.5}
      - {center: [26.287, 18.564], radius: 1.5}
      - {center: [27.381, 19.482], radius: 1.5}
      - {center: [28.475, 20.401], radius: 1.5}
      - {center: [29.57, 21.319], radius: 1.5}
      - {center: [30.664, 22.237], radius: 1.5}
      - {center: [31.758, 23.156], radius: 1.5}
      - {center: [32.853, 24.074], radius: 1.5}
    oracle: {waypoints: [[15.575, 36.044], [12.625, 27.875], [13.125, 25.625], [23.125, 13.875], [35.57, 12.217]], planned_length: 38.9745, driven_length: 38.3807, optimal_time: 12.7936, step_limit: 77, oracle_steps: 40, min_clearance: 2.1813, buffer: 1.0}
    metrics: {closest_obstacle: 2.511, average_visibility: 6.3606, dispersion: 1.7834, characteristic_dimension: 9.5301, tortuosity: 1.253, score: 0.3477}
  - name: cup-easy-034
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [25.938, 41.152], heading: -0.956}
    target: {center: [32.193, 11.692], radius: 2.0}
    obstacles:
      - {center: [23.522, 23.389], radius: 1.5}
      - {center: [23.245, 24.693], radius: 1.5}
      - {center: [22.968, 25.997], radius: 1.5}
      - {center: [22.691, 27.301], radius: 1.5}
      - {center: [22.415, 28.606], radius: 1.5}
      - {center: [22.138, 29.91], radius: 1.5}
      - {center: [37.217, 26.296], radius: 1.5}
      - {center: [36.94, 27.601], radius: 1.5}
      - {center: [36.663, 28.905], radius: 1.5}
      - {center: [36.386, 30.209], radius: 1.5}
      - {center: [36.109, 31.513], radius: 1.5}
      - {center: [35.832, 32.818], radius: 1.5}
      - {center: [23.799, 22.084], radius: 1.5}
      - {center: [25.169, 22.375], radius: 1.5}
      - {center: [26.538, 22.666], radius: 1.5}
      - {center: [27.908, 22.957], radius: 1.5}
      - {center: [29.277, 23.247], radius: 1.5}
      - {center: [30.646, 23.538], radius: 1.5}
      - {center: [32.016, 23.829], radius: 1.5}
      - {center: [33.385, 24.12], radius: 1.5}
      - {center: [34.755, 24.411], radius: 1.5}
      - {center: [36.124, 24.701], radius: 1.5}
      - {center: [37.494, 24.992], radius: 1.5}
    oracle: {waypoints: [[25.938, 41.152], [18.375, 31.625], [18.125, 30.375], [18.125, 28.625], [20.125, 20.125], [28.375, 11.625], [32.193, 11.692]], planned_length: 39.5848, driven_length: 39.0641, optimal_time: 13.0214, step_limit: 79, oracle_steps: 43, min_clearance: 2.1774, buffer: 1.0}
    metrics: {closest_obstacle: 2.5014, average_visibility: 6.5569, dispersion: 1.4125, characteristic_dimension: 9.5014, tortuosity: 1.3144, score: 0.3412}
  - name: cup-easy-035
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [38.45, 16.376], heading: 2.087}
    target: {center: [14.051, 34.429], radius: 2.0}
    obstacles:
      - {center: [28.57, 31.656], radius: 1.5}
      - {center: [29.641, 30.863], radius: 1.5}
      - {center: [30.713, 30.069], radius: 1.5}
      - {center: [31.785, 29.276], radius: 1.5}
      - {center: [32.857, 28.483], radius: 1.5}
      - {center: [33.929, 27.69], radius: 1.5}
      - {center: [20.242, 20.401], radius: 1.5}
      - {center: [21.314, 19.608], radius: 1.5}
      - {center: [22.386, 18.815], radius: 1.5}
      - {center: [23.458, 18.022], radius: 1.5}
      - {center: [24.53, 17.229], radius: 1.5}
      - {center: [25.602, 16.436], radius: 1.5}
      - {center: [27.498, 32.449], radius: 1.5}
      - {center: [26.665, 31.323], radius: 1.5}
      - {center: [25.832, 30.198], radius: 1.5}
      - {center: [25.0, 29.072], radius: 1.5}
      - {center: [24.167, 27.947], radius: 1.5}
      - {center: [23.334, 26.822], radius: 1.5}
      - {center: [22.501, 25.696], radius: 1.5}
      - {center: [21.669, 24.571], radius: 1.5}
      - {center: [20.836, 23.445], radius: 1.5}
      - {center: [20.003, 22.32], radius: 1.5}
      - {center: [19.171, 21.194], radius: 1.5}
    oracle: {waypoints: [[38.45, 16.376], [37.875, 29.125], [36.375, 31.125], [28.875, 36.375], [26.875, 36.625], [14.051, 34.429]], planned_length: 39.4431, driven_length: 38.4865, optimal_time: 12.8288, step_limit: 77, oracle_steps: 40, min_clearance: 2.1604, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.5351, dispersion: 1.4591, characteristic_dimension: 9.5119, tortuosity: 1.2995, score: 0.3409}
  - name: cup-easy-036
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [13.757, 13.577], heading: 0.98}
    target: {center: [36.319, 33.39], radius: 2.0}
    obstacles:
      - {center: [31.519, 18.128], radius: 1.5}
      - {center: [30.517, 17.248], radius: 1.5}
      - {center: [29.515, 16.368], radius: 1.5}
      - {center: [28.514, 15.488], radius: 1.5}
      - {center: [27.512, 14.609], radius: 1.5}
      - {center: [26.51, 13.729], radius: 1.5}
      - {center: [22.281, 28.648], radius: 1.5}
      - {center: [21.28, 27.768], radius: 1.5}
      - {center: [20.278, 26.888], radius: 1.5}
      - {center: [19.276, 26.008], radius: 1.5}
      - {center: [18.274, 25.128], radius: 1.5}
      - {center: [17.272, 24.249], radius: 1.5}
      - {center: [32.521, 19.008], radius: 1.5}
      - {center: [31.597, 20.06], radius: 1.5}
      - {center: [30.674, 21.112], radius: 1.5}
      - {center: [29.75, 22.164], radius: 1.5}
      - {center: [28.826, 23.216], radius: 1.5}
      - {center: [27.902, 24.267], radius: 1.5}
      - {center: [26.978, 25.319], radius: 1.5}
      - {center: [26.055, 26.371], radius: 1.5}
      - {center: [25.131, 27.423], radius: 1.5}
      - {center: [24.207, 28.475], radius: 1.5}
      - {center: [23.283, 29.527], radius: 1.5}
    oracle: {waypoints: [[13.757, 13.577], [13.125, 25.125], [14.125, 26.875], [21.375, 33.375], [24.125, 33.625], [36.319, 33.39]], planned_length: 38.2756, driven_length: 38.1066, optimal_time: 12.7022, step_limit: 77, oracle_steps: 40, min_clearance: 2.227, buffer: 1.0}
    metrics: {closest_obstacle: 2.505, average_visibility: 6.5325, dispersion: 1.5484, characteristic_dimension: 9.5153, tortuosity: 1.2747, score: 0.3402}
  - name: cup-easy-037
    dim: 2
    family: cup
    tier: easy
    step_limit: 88
    start: {position: [41.288, 33.679], heading: 3.093}
    target: {center: [9.761, 22.958], radius: 2.0}
    obstacles:
      - {center: [19.158, 35.493], radius: 1.5}
      - {center: [20.105, 35.815], radius: 1.5}
      - {center: [25.275, 17.505], radius: 1.5}
      - {center: [26.222, 17.827], radius: 1.5}
      - {center: [18.211, 35.171], radius: 1.5}
      - {center: [18.682, 33.788], radius: 1.5}
      - {center: [19.152, 32.404], radius: 1.5}
      - {center: [19.623, 31.02], radius: 1.5}
      - {center: [20.094, 29.637], radius: 1.5}
      - {center: [20.564, 28.253], radius: 1.5}
      - {center: [21.035, 26.869], radius: 1.5}
      - {center: [21.505, 25.485], radius: 1.5}
      - {center: [21.976, 24.102], radius: 1.5}
      - {center: [22.446, 22.718], radius: 1.5}
      - {center: [22.917, 21.334], radius: 1.5}
      - {center: [23.388, 19.951], radius: 1.5}
      - {center: [23.858, 18.567], radius: 1.5}
      - {center: [24.329, 17.183], radius: 1.5}
    oracle: {waypoints: [[41.288, 33.679], [20.625, 39.875], [19.125, 39.875], [15.875, 38.625], [9.875, 31.375], [9.761, 22.958]], planned_length: 44.3826, driven_length: 43.7995, optimal_time: 14.5998, step_limit: 88, oracle_steps: 45, min_clearance: 2.6047, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.7903, dispersion: 0.9497, characteristic_dimension: 9.5142, tortuosity: 1.3328, score: 0.3248}
  - name: cup-easy-038
    dim: 2
    family: cup
    tier: easy
    step_limit: 80
    start: {position: [8.117, 26.704], heading: 0.048}
    target: {center: [40.496, 26.758], radius: 2.0}
    obstacles:
      - {center: [26.988, 20.64], radius: 1.5}
      - {center: [25.654, 20.638], radius: 1.5}
      - {center: [24.321, 20.635], radius: 1.5}
      - {center: [22.988, 20.633], radius: 1.5}
      - {center: [21.654, 20.631], radius: 1.5}
      - {center: [20.321, 20.629], radius: 1.5}
      - {center: [26.964, 34.64], radius: 1.5}
      - {center: [25.631, 34.638], radius: 1.5}
      - {center: [24.298, 34.635], radius: 1.5}
      - {center: [22.964, 34.633], radius: 1.5}
      - {center: [21.631, 34.631], radius: 1.5}
      - {center: [20.298, 34.629], radius: 1.5}
      - {center: [28.321, 20.642], radius: 1.5}
      - {center: [28.319, 22.042], radius: 1.5}
      - {center: [28.316, 23.442], radius: 1.5}
      - {center: [28.314, 24.842], radius: 1.5}
      - {center: [28.312, 26.242], radius: 1.5}
      - {center: [28.309, 27.642], radius: 1.5}
      - {center: [28.307, 29.042], radius: 1.5}
      - {center: [28.305, 30.442], radius: 1.5}
      - {center: [28.302, 31.842], radius: 1.5}
      - {center: [28.3, 33.242], radius: 1.5}
      - {center: [28.298, 34.642], radius: 1.5}
    oracle: {waypoints: [[8.117, 26.704], [18.125, 17.125], [19.625, 16.625], [29.625, 16.625], [31.375, 17.875], [40.496, 26.758]], planned_length: 40.317, driven_length: 39.58, optimal_time: 13.1933, step_limit: 80, oracle_steps: 42, min_clearance: 2.1262, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.5527, dispersion: 1.411, characteristic_dimension: 9.5047, tortuosity: 1.2452, score: 0.3326}
  - name: cup-easy-039
    dim: 2
    family: cup
    tier: easy
    step_limit: 79
    start: {position: [37.947, 18.394], heading: 2.207}
    target: {center: [11.102, 31.907], radius: 2.0}
    obstacles:
      - {center: [25.246, 32.867], radius: 1.5}
      - {center: [26.437, 32.268], radius: 1.5}
      - {center: [27.628, 31.668], radius: 1.5}
      - {center: [28.819, 31.069], radius: 1.5}
      - {center: [30.01, 30.469], radius: 1.5}
      - {center: [31.2, 29.87], radius: 1.5}
      - {center: [18.951, 20.362], radius: 1.5}
      - {center: [20.142, 19.763], radius: 1.5}
      - {center: [21.333, 19.163], radius: 1.5}
      - {center: [22.524, 18.564], radius: 1.5}
      - {center: [23.715, 17.964], radius: 1.5}
      - {center: [24.906, 17.365], radius: 1.5}
      - {center: [24.055, 33.467], radius: 1.5}
      - {center: [23.425, 32.216], radius: 1.5}
      - {center: [22.796, 30.966], radius: 1.5}
      - {center: [22.166, 29.715], radius: 1.5}
      - {center: [21.537, 28.465], radius: 1.5}
      - {center: [20.907, 27.214], radius: 1.5}
      - {center: [20.278, 25.964], radius: 1.5}
      - {center: [19.648, 24.713], radius: 1.5}
      - {center: [19.019, 23.463], radius: 1.5}
      - {center: [18.39, 22.212], radius: 1.5}
      - {center: [17.76, 20.962], radius: 1.5}
    oracle: {waypoints: [[37.947, 18.394], [25.125, 13.125], [23.125, 13.625], [15.375, 17.625], [11.125, 22.375], [11.102, 31.907]], planned_length: 40.5511, driven_length: 39.4328, optimal_time: 13.1443, step_limit: 79, oracle_steps: 43, min_clearance: 2.1941, buffer: 1.0}
    metrics: {closest_obstacle: 2.5033, average_visibility: 6.5832, dispersion: 1.4634, characteristic_dimension: 9.505, tortuosity: 1.3493, score: 0.3455}
  - name: cup-easy-040
    dim: 2
    family: cup
    tier: easy
    step_limit: 78
    start: {position: [39.54, 28.499], heading: -2.933}
    target: {center: [8.382, 26.041], radius: 2.0}
    obstacles:
      - {center: [22.446, 35.042], radius: 1.5}
      - {center: [23.775, 35.147], radius: 1.5}
      - {center: [25.104, 35.251], radius: 1.5}
      - {center: [26.434, 35.356], radius: 1.5}
      - {center: [27.763, 35.461], radius: 1.5}
      - {center: [29.092, 35.566], radius: 1.5}
      - {center: [23.547, 21.085], radius: 1.5}
      - {center: [24.876, 21.19], radius: 1.5}
      - {center: [26.205, 21.295], radius: 1.5}
      - {center: [27.535, 21.4], radius: 1.5}
      - {center: [28.864, 21.504], radius: 1.5}
      - {center: [30.193, 21.609], radius: 1.5}
      - {center: [21.117, 34.937], radius: 1.5}
      - {center: [21.227, 33.541], radius: 1.5}
      - {center: [21.337, 32.145], radius: 1.5}
      - {center: [21.447, 30.75], radius: 1.5}
      - {center: [21.557, 29.354], radius: 1.5}
      - {center: [21.667, 27.958], radius: 1.5}
      - {center: [21.777, 26.563], radius: 1.5}
      - {center: [21.887, 25.167], radius: 1.5}
      - {center: [21.998, 23.771], radius: 1.5}
      - {center: [22.108, 22.376], radius: 1.5}
      - {center: [22.218, 20.98], radius: 1.5}
    oracle: {waypoints: [[39.54, 28.499], [33.375, 19.125], [32.125, 17.875], [29.125, 17.375], [21.375, 16.875], [19.875, 17.625], [8.382, 26.041]], planned_length: 39.7168, driven_length: 38.7908, optimal_time: 12.9303, step_limit: 78, oracle_steps: 41, min_clearance: 2.2135, buffer: 1.0}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.5442, dispersion: 1.4875, characteristic_dimension: 9.5067, tortuosity: 1.2707, score: 0.3381}
  - name: cup-easy-041
    dim: 2
    family: cup
    tier: easy
    step_limit: 85
    start: {position: [9.992, 18.525], heading: 0.755}
    target: {center: [40.445, 28.011], radius: 2.0}
    obstacles:
      - {center: [32.081, 14.604], radius: 1.5}
      - {center: [31.126, 14.307], radius: 1.5}
      - {center: [26.43, 32.744], radius: 1.5}
      - {center: [25.475, 32.447], radius: 1.5}
      - {center: [33.035, 14.901], radius: 1.5}
      - {center: [32.601, 16.297], radius: 1.5}
      - {center: [32.166, 17.692], radius: 1.5}
      - {center: [31.731, 19.088], radius: 1.5}
      - {center: [31.297, 20.483], radius: 1.5}
      - {center: [30.862, 21.878], radius: 1.5}
      - {center: [30.427, 23.274], radius: 1.5}
      - {center: [29.993, 24.669], radius: 1.5}
      - {center: [29.558, 26.065], radius: 1.5}
      - {center: [29.123, 27.46], radius: 1.5}
      - {center: [28.689, 28.855], radius: 1.5}
      - {center: [28.254, 30.251], radius: 1.5}
      - {center: [27.819, 31.646], radius: 1.5}
      - {center: [27.384, 33.042], radius: 1.5}
    oracle: {waypoints: [[9.992, 18.525], [22.625, 35.375], [24.125, 36.375], [27.125, 37.125], [29.125, 36.875], [40.445, 28.011]], planned_length: 42.348, driven_length: 42.1555, optimal_time: 14.0518, step_limit: 85, oracle_steps: 43, min_clearance: 2.5477, buffer: 1.0}
    metrics: {closest_obstacle: 2.5188, average_visibility: 6.7313, dispersion: 1.1696, characteristic_dimension: 9.539, tortuosity: 1.3277, score: 0.3303}
  - name: cup-easy-042
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [10.196, 22.426], heading: 0.016}
    target: {center: [39.667, 30.57], radius: 2.0}
    obstacles:
      - {center: [28.735, 21.334], radius: 1.5}
      - {center: [27.342, 20.949], radius: 1.5}
      - {center: [25.95, 20.565], radius: 1.5}
      - {center: [24.558, 20.18], radius: 1.5}
      - {center: [23.166, 19.795], radius: 1.5}
      - {center: [21.773, 19.41], radius: 1.5}
      - {center: [20.381, 19.026], radius: 1.5}
      - {center: [18.989, 18.641], radius: 1.5}
      - {center: [17.597, 18.256], radius: 1.5}
      - {center: [26.071, 30.973], radius: 1.5}
      - {center: [24.679, 30.588], radius: 1.5}
      - {center: [23.286, 30.203], radius: 1.5}
      - {center: [21.894, 29.819], radius: 1.5}
      - {center: [20.502, 29.434], radius: 1.5}
      - {center: [19.11, 29.049], radius: 1.5}
      - {center: [17.717, 28.664], radius: 1.5}
      - {center: [16.325, 28.28], radius: 1.5}
      - {center: [14.933, 27.895], radius: 1.5}
      - {center: [30.127, 21.719], radius: 1.5}
      - {center: [29.746, 23.096], radius: 1.5}
      - {center: [29.366, 24.473], radius: 1.5}
      - {center: [28.985, 25.85], radius: 1.5}
      - {center: [28.605, 27.227], radius: 1.5}
      - {center: [28.224, 28.604], radius: 1.5}
      - {center: [27.844, 29.981], radius: 1.5}
      - {center: [27.463, 31.358], radius: 1.5}
    oracle: {waypoints: [[10.196, 22.426], [10.875, 28.875], [11.875, 30.625], [13.125, 31.625], [26.875, 35.375], [28.625, 35.375], [39.667, 30.57]], planned_length: 38.1454, driven_length: 38.4116, optimal_time: 12.8039, step_limit: 77, oracle_steps: 42, min_clearance: 2.2039, buffer: 1.0}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.3482, dispersion: 1.7792, characteristic_dimension: 9.517, tortuosity: 1.2476, score: 0.3476}
  - name: cup-easy-043
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [8.689, 27.195], heading: -0.069}
    target: {center: [41.095, 17.115], radius: 2.0}
    obstacles:
      - {center: [26.13, 16.244], radius: 1.5}
      - {center: [24.751, 16.673], radius: 1.5}
      - {center: [23.371, 17.102], radius: 1.5}
      - {center: [21.992, 17.531], radius: 1.5}
      - {center: [20.613, 17.96], radius: 1.5}
      - {center: [19.234, 18.39], radius: 1.5}
      - {center: [17.854, 18.819], radius: 1.5}
      - {center: [16.475, 19.248], radius: 1.5}
      - {center: [15.096, 19.677], radius: 1.5}
      - {center: [29.1, 25.793], radius: 1.5}
      - {center: [27.721, 26.222], radius: 1.5}
      - {center: [26.342, 26.651], radius: 1.5}
      - {center: [24.962, 27.08], radius: 1.5}
      - {center: [23.583, 27.509], radius: 1.5}
      - {center: [22.204, 27.938], radius: 1.5}
      - {center: [20.825, 28.367], radius: 1.5}
      - {center: [19.445, 28.796], radius: 1.5}
      - {center: [18.066, 29.225], radius: 1.5}
      - {center: [27.509, 15.815], radius: 1.5}
      - {center: [27.933, 17.179], radius: 1.5}
      - {center: [28.358, 18.543], radius: 1.5}
      - {center: [28.782, 19.908], radius: 1.5}
      - {center: [29.206, 21.272], radius: 1.5}
      - {center: [29.631, 22.636], radius: 1.5}
      - {center: [30.055, 24.0], radius: 1.5}
      - {center: [30.479, 25.364], radius: 1.5}
    oracle: {waypoints: [[8.689, 27.195], [16.125, 32.875], [18.125, 33.375], [30.125, 29.875], [32.625, 28.875], [41.125, 20.375], [41.095, 17.115]], planned_length: 41.8923, driven_length: 41.8222, optimal_time: 13.9407, step_limit: 84, oracle_steps: 44, min_clearance: 2.2184, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.4379, dispersion: 1.574, characteristic_dimension: 9.5036, tortuosity: 1.2344, score: 0.3387}
  - name: cup-easy-044
    dim: 2
    family: cup
    tier: easy
    step_limit: 84
    start: {position: [10.819, 28.804], heading: -0.334}
    target: {center: [43.965, 30.926], radius: 2.0}
    obstacles:
      - {center: [30.664, 22.036], radius: 1.5}
      - {center: [29.666, 21.972], radius: 1.5}
      - {center: [29.45, 40.997], radius: 1.5}
      - {center: [28.452, 40.934], radius: 1.5}
      - {center: [31.662, 22.1], radius: 1.5}
      - {center: [31.568, 23.559], radius: 1.5}
      - {center: [31.475, 25.017], radius: 1.5}
      - {center: [31.382, 26.476], radius: 1.5}
      - {center: [31.288, 27.934], radius: 1.5}
      - {center: [31.195, 29.393], radius: 1.5}
      - {center: [31.102, 30.851], radius: 1.5}
      - {center: [31.008, 32.31], radius: 1.5}
      - {center: [30.915, 33.769], radius: 1.5}
      - {center: [30.821, 35.227], radius: 1.5}
      - {center: [30.728, 36.686], radius: 1.5}
      - {center: [30.635, 38.144], radius: 1.5}
      - {center: [30.541, 39.603], radius: 1.5}
      - {center: [30.448, 41.061], radius: 1.5}
    oracle: {waypoints: [[10.819, 28.804], [28.625, 17.875], [32.875, 18.125], [34.125, 18.875], [43.875, 29.125], [43.965, 30.926]], planned_length: 42.5574, driven_length: 41.8744, optimal_time: 13.9581, step_limit: 84, oracle_steps: 43, min_clearance: 2.5146, buffer: 1.0}
    metrics: {closest_obstacle: 2.5091, average_visibility: 6.7547, dispersion: 1.2209, characteristic_dimension: 9.5092, tortuosity: 1.2813, score: 0.3264}
  - name: cup-easy-045
    dim: 2
    family: cup
    tier: easy
    step_limit: 87
    start: {position: [8.647, 33.607], heading: -0.453}
    target: {center: [41.684, 31.393], radius: 2.0}
    obstacles:
      - {center: [27.475, 23.12], radius: 1.5}
      - {center: [26.478, 23.187], radius: 1.5}
      - {center: [28.745, 42.078], radius: 1.5}
      - {center: [27.748, 42.144], radius: 1.5}
      - {center: [28.473, 23.053], radius: 1.5}
      - {center: [28.571, 24.511], radius: 1.5}
      - {center: [28.668, 25.97], radius: 1.5}
      - {center: [28.766, 27.428], radius: 1.5}
      - {center: [28.864, 28.886], radius: 1.5}
      - {center: [28.962, 30.345], radius: 1.5}
      - {center: [29.059, 31.803], radius: 1.5}
      - {center: [29.157, 33.261], radius: 1.5}
      - {center: [29.255, 34.719], radius: 1.5}
      - {center: [29.352, 36.178], radius: 1.5}
      - {center: [29.45, 37.636], radius: 1.5}
      - {center: [29.548, 39.094], radius: 1.5}
      - {center: [29.645, 40.552], radius: 1.5}
      - {center: [29.743, 42.011], radius: 1.5}
    oracle: {waypoints: [[8.647, 33.607], [24.375, 19.625], [26.125, 19.125], [29.125, 18.875], [31.125, 19.875], [41.684, 31.393]], planned_length: 43.7364, driven_length: 43.1243, optimal_time: 14.3748, step_limit: 87, oracle_steps: 44, min_clearance: 2.6042, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.7536, dispersion: 1.0568, characteristic_dimension: 9.5202, tortuosity: 1.3209, score: 0.327}
  - name: cup-easy-046
    dim: 2
    family: cup
    tier: easy
    step_limit: 82
    start: {position: [21.948, 9.937], heading: 1.418}
    target: {center: [17.806, 43.584], radius: 2.0}
    obstacles:
      - {center: [27.853, 28.555], radius: 1.5}
      - {center: [28.016, 27.232], radius: 1.5}
      - {center: [28.179, 25.909], radius: 1.5}
      - {center: [28.342, 24.585], radius: 1.5}
      - {center: [28.505, 23.262], radius: 1.5}
      - {center: [28.668, 21.939], radius: 1.5}
      - {center: [13.958, 26.845], radius: 1.5}
      - {center: [14.121, 25.521], radius: 1.5}
      - {center: [14.284, 24.198], radius: 1.5}
      - {center: [14.447, 22.875], radius: 1.5}
      - {center: [14.61, 21.551], radius: 1.5}
      - {center: [14.773, 20.228], radius: 1.5}
      - {center: [27.69, 29.879], radius: 1.5}
      - {center: [26.301, 29.708], radius: 1.5}
      - {center: [24.911, 29.537], radius: 1.5}
      - {center: [23.522, 29.366], radius: 1.5}
      - {center: [22.132, 29.195], radius: 1.5}
      - {center: [20.743, 29.023], radius: 1.5}
      - {center: [19.353, 28.852], radius: 1.5}
      - {center: [17.964, 28.681], radius: 1.5}
      - {center: [16.574, 28.51], radius: 1.5}
      - {center: [15.185, 28.339], radius: 1.5}
      - {center: [13.795, 28.168], radius: 1.5}
    oracle: {waypoints: [[21.948, 9.937], [11.875, 17.375], [10.875, 18.625], [9.625, 28.875], [10.625, 30.875], [17.806, 43.584]], planned_length: 41.2818, driven_length: 40.9206, optimal_time: 13.6402, step_limit: 82, oracle_steps: 44, min_clearance: 2.1547, buffer: 1.0}
    metrics: {closest_obstacle: 2.5169, average_visibility: 6.5695, dispersion: 1.4371, characteristic_dimension: 9.547, tortuosity: 1.2177, score: 0.328}
  - name: cup-easy-047
    dim: 2
    family: cup
    tier: easy
    step_limit: 81
    start: {position: [10.987, 20.021], heading: 0.274}
    target: {center: [39.888, 32.133], radius: 2.0}
    obstacles:
      - {center: [30.512, 20.45], radius: 1.5}
      - {center: [29.282, 19.935], radius: 1.5}
      - {center: [28.052, 19.42], radius: 1.5}
      - {center: [26.823, 18.904], radius: 1.5}
      - {center: [25.593, 18.389], radius: 1.5}
      - {center: [24.363, 17.874], radius: 1.5}
      - {center: [25.101, 33.362], radius: 1.5}
      - {center: [23.871, 32.847], radius: 1.5}
      - {center: [22.641, 32.332], radius: 1.5}
      - {center: [21.411, 31.816], radius: 1.5}
      - {center: [20.182, 31.301], radius: 1.5}
      - {center: [18.952, 30.786], radius: 1.5}
      - {center: [31.741, 20.966], radius: 1.5}
      - {center: [31.2, 22.257], radius: 1.5}
      - {center: [30.659, 23.548], radius: 1.5}
      - {center: [30.118, 24.839], radius: 1.5}
      - {center: [29.577, 26.131], radius: 1.5}
      - {center: [29.036, 27.422], radius: 1.5}
      - {center: [28.495, 28.713], radius: 1.5}
      - {center: [27.954, 30.004], radius: 1.5}
      - {center: [27.412, 31.295], radius: 1.5}
      - {center: [26.871, 32.587], radius: 1.5}
      - {center: [26.33, 33.878], radius: 1.5}
    oracle: {waypoints: [[10.987, 20.021], [15.375, 32.875], [16.875, 34.375], [25.375, 37.875], [26.375, 38.125], [28.625, 37.375], [39.888, 32.133]], planned_length: 40.7216, driven_length: 40.1741, optimal_time: 13.3914, step_limit: 81, oracle_steps: 43, min_clearance: 2.1694, buffer: 1.0}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.5551, dispersion: 1.4756, characteristic_dimension: 9.5102, tortuosity: 1.2995, score: 0.3407}
  - name: cup-easy-048
    dim: 2
    family: cup
    tier: easy
    step_limit: 83
    start: {position: [40.532, 19.872], heading: 2.893}
    target: {center: [9.614, 29.371], radius: 2.0}
    obstacles:
      - {center: [26.313, 31.263], radius: 1.5}
      - {center: [27.588, 30.872], radius: 1.5}
      - {center: [28.862, 30.48], radius: 1.5}
      - {center: [30.137, 30.089], radius: 1.5}
      - {center: [31.411, 29.697], radius: 1.5}
      - {center: [32.686, 29.306], radius: 1.5}
      - {center: [22.202, 17.881], radius: 1.5}
      - {center: [23.476, 17.489], radius: 1.5}
      - {center: [24.751, 17.098], radius: 1.5}
      - {center: [26.025, 16.706], radius: 1.5}
      - {center: [27.3, 16.314], radius: 1.5}
      - {center: [28.574, 15.923], radius: 1.5}
      - {center: [25.039, 31.655], radius: 1.5}
      - {center: [24.627, 30.317], radius: 1.5}
      - {center: [24.216, 28.978], radius: 1.5}
      - {center: [23.805, 27.64], radius: 1.5}
      - {center: [23.394, 26.302], radius: 1.5}
      - {center: [22.983, 24.964], radius: 1.5}
      - {center: [22.572, 23.625], radius: 1.5}
      - {center: [22.161, 22.287], radius: 1.5}
      - {center: [21.749, 20.949], radius: 1.5}
      - {center: [21.338, 19.611], radius: 1.5}
      - {center: [20.927, 18.272], radius: 1.5}
    oracle: {waypoints: [[40.532, 19.872], [36.125, 31.625], [34.875, 32.875], [25.125, 35.875], [23.125, 35.375], [9.614, 29.371]], planned_length: 41.3675, driven_length: 41.2023, optimal_time: 13.7341, step_limit: 83, oracle_steps: 44, min_clearance: 2.1593, buffer: 1.0}
    metrics: {closest_obstacle: 2.5362, average_visibility: 6.567, dispersion: 1.4132, characteristic_dimension: 9.5362, tortuosity: 1.279, score: 0.3348}
  - name: cup-easy-049
    dim: 2
    family: cup
    tier: easy
    step_limit: 81
    start: {position: [12.779, 33.768], heading: -0.486}
    target: {center: [40.576, 21.66], radius: 2.0}
    obstacles:
      - {center: [25.463, 16.29], radius: 1.5}
      - {center: [24.546, 16.689], radius: 1.5}
      - {center: [33.05, 33.709], radius: 1.5}
      - {center: [32.133, 34.109], radius: 1.5}
      - {center: [26.38, 15.891], radius: 1.5}
      - {center: [26.963, 17.231], radius: 1.5}
      - {center: [27.547, 18.57], radius: 1.5}
      - {center: [28.13, 19.91], radius: 1.5}
      - {center: [28.714, 21.25], radius: 1.5}
      - {center: [29.298, 22.59], radius: 1.5}
      - {center: [29.881, 23.93], radius: 1.5}
      - {center: [30.465, 25.27], radius: 1.5}
      - {center: [31.049, 26.61], radius: 1.5}
      - {center: [31.632, 27.95], radius: 1.5}
      - {center: [32.216, 29.29], radius: 1.5}
      - {center: [32.799, 30.63], radius: 1.5}
      - {center: [33.383, 31.97], radius: 1.5}
      - {center: [33.967, 33.31], radius: 1.5}
    oracle: {waypoints: [[12.779, 33.768], [31.625, 38.125], [33.375, 38.125], [36.375, 36.625], [40.625, 31.875], [40.576, 21.66]], planned_length: 41.0361, driven_length: 40.1269, optimal_time: 13.3756, step_limit: 81, oracle_steps: 42, min_clearance: 2.6164, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.7747, dispersion: 1.1446, characteristic_dimension: 9.5098, tortuosity: 1.3535, score: 0.3324}
