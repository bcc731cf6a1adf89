layouts:
  - name: cup_mover-hard-000
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [16.431, 11.387], heading: 0.712}
    target: {center: [33.373, 36.308], radius: 2.0}
    obstacles:
      - {center: [32.207, 21.702], radius: 1.5}
      - {center: [31.395, 20.507], radius: 1.5}
      - {center: [30.583, 19.313], radius: 1.5}
      - {center: [29.771, 18.118], radius: 1.5}
      - {center: [28.959, 16.924], radius: 1.5}
      - {center: [28.147, 15.729], radius: 1.5}
      - {center: [27.335, 14.535], radius: 1.5}
      - {center: [26.522, 13.34], radius: 1.5}
      - {center: [25.71, 12.146], radius: 1.5}
      - {center: [20.629, 29.573], radius: 1.5}
      - {center: [19.817, 28.378], radius: 1.5}
      - {center: [19.005, 27.184], radius: 1.5}
      - {center: [18.193, 25.989], radius: 1.5}
      - {center: [17.381, 24.795], radius: 1.5}
      - {center: [16.569, 23.6], radius: 1.5}
      - {center: [15.757, 22.406], radius: 1.5}
      - {center: [14.945, 21.211], radius: 1.5}
      - {center: [14.132, 20.016], radius: 1.5}
      - {center: [33.019, 22.897], radius: 1.5}
      - {center: [31.861, 23.684], radius: 1.5}
      - {center: [30.703, 24.471], radius: 1.5}
      - {center: [29.546, 25.258], radius: 1.5}
      - {center: [28.388, 26.045], radius: 1.5}
      - {center: [27.23, 26.832], radius: 1.5}
      - {center: [26.072, 27.619], radius: 1.5}
      - {center: [24.914, 28.406], radius: 1.5}
      - {center: [23.757, 29.193], radius: 1.5}
      - {center: [22.599, 29.98], radius: 1.5}
      - {center: [21.441, 30.767], radius: 1.5}
      - {center: [24.406, 9.405], radius: 2.5, velocity: [-0.579, 0.394]}
    oracle: {waypoints: [[16.431, 11.387], [9.625, 17.75], [9.125, 19.625], [9.375, 21.625], [17.625, 34.0], [21.375, 36.375], [33.373, 36.308]], planned_length: 44.5831, driven_length: 44.4829, optimal_time: 14.8276, step_limit: 89, oracle_steps: 52, min_clearance: 3.1213, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2343, average_visibility: 6.5848, dispersion: 1.9, characteristic_dimension: 10.2356, tortuosity: 1.4795, trap_depth: 13.8981, score: 0.4413}
  - name: cup_mover-hard-001
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [20.89, 9.614], heading: 0.946}
    target: {center: [28.701, 41.92], radius: 2.0}
    obstacles:
      - {center: [31.619, 27.774], radius: 1.5}
      - {center: [31.279, 26.37], radius: 1.5}
      - {center: [30.94, 24.966], radius: 1.5}
      - {center: [30.6, 23.562], radius: 1.5}
      - {center: [30.261, 22.158], radius: 1.5}
      - {center: [29.921, 20.754], radius: 1.5}
      - {center: [29.582, 19.35], radius: 1.5}
      - {center: [29.242, 17.946], radius: 1.5}
      - {center: [28.903, 16.542], radius: 1.5}
      - {center: [18.011, 31.064], radius: 1.5}
      - {center: [17.671, 29.66], radius: 1.5}
      - {center: [17.332, 28.256], radius: 1.5}
      - {center: [16.992, 26.852], radius: 1.5}
      - {center: [16.653, 25.448], radius: 1.5}
      - {center: [16.313, 24.044], radius: 1.5}
      - {center: [15.974, 22.64], radius: 1.5}
      - {center: [15.634, 21.236], radius: 1.5}
      - {center: [15.295, 19.832], radius: 1.5}
      - {center: [31.958, 29.178], radius: 1.5}
      - {center: [30.597, 29.507], radius: 1.5}
      - {center: [29.236, 29.836], radius: 1.5}
      - {center: [27.876, 30.165], radius: 1.5}
      - {center: [26.515, 30.494], radius: 1.5}
      - {center: [25.154, 30.823], radius: 1.5}
      - {center: [23.793, 31.152], radius: 1.5}
      - {center: [22.433, 31.481], radius: 1.5}
      - {center: [21.072, 31.81], radius: 1.5}
      - {center: [19.711, 32.139], radius: 1.5}
      - {center: [18.35, 32.468], radius: 1.5}
      - {center: [13.201, 17.252], radius: 2.5, velocity: [0.68, -0.165]}
    oracle: {waypoints: [[20.89, 9.614], [31.875, 12.5], [33.625, 14.875], [37.0, 29.375], [36.25, 31.75], [28.701, 41.92]], planned_length: 44.3517, driven_length: 43.5206, optimal_time: 14.5069, step_limit: 88, oracle_steps: 48, min_clearance: 3.1205, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1647, average_visibility: 6.599, dispersion: 1.6536, characteristic_dimension: 10.1941, tortuosity: 1.3344, trap_depth: 13.7349, score: 0.4263}
  - name: cup_mover-hard-002
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [38.001, 21.32], heading: 3.035}
    target: {center: [6.752, 21.731], radius: 2.0}
    obstacles:
      - {center: [21.551, 27.229], radius: 1.5}
      - {center: [22.995, 27.21], radius: 1.5}
      - {center: [24.439, 27.191], radius: 1.5}
      - {center: [25.884, 27.172], radius: 1.5}
      - {center: [27.328, 27.153], radius: 1.5}
      - {center: [28.772, 27.134], radius: 1.5}
      - {center: [30.217, 27.115], radius: 1.5}
      - {center: [31.661, 27.096], radius: 1.5}
      - {center: [33.105, 27.077], radius: 1.5}
      - {center: [21.366, 13.23], radius: 1.5}
      - {center: [22.81, 13.211], radius: 1.5}
      - {center: [24.255, 13.192], radius: 1.5}
      - {center: [25.699, 13.173], radius: 1.5}
      - {center: [27.143, 13.154], radius: 1.5}
      - {center: [28.588, 13.135], radius: 1.5}
      - {center: [30.032, 13.116], radius: 1.5}
      - {center: [31.476, 13.097], radius: 1.5}
      - {center: [32.921, 13.078], radius: 1.5}
      - {center: [20.106, 27.248], radius: 1.5}
      - {center: [20.088, 25.848], radius: 1.5}
      - {center: [20.069, 24.448], radius: 1.5}
      - {center: [20.051, 23.048], radius: 1.5}
      - {center: [20.032, 21.648], radius: 1.5}
      - {center: [20.014, 20.248], radius: 1.5}
      - {center: [19.996, 18.849], radius: 1.5}
      - {center: [19.977, 17.449], radius: 1.5}
      - {center: [19.959, 16.049], radius: 1.5}
      - {center: [19.94, 14.649], radius: 1.5}
      - {center: [19.922, 13.249], radius: 1.5}
      - {center: [35.941, 14.602], radius: 2.5, velocity: [0.009, 0.7]}
    oracle: {waypoints: [[38.001, 21.32], [37.875, 28.625], [36.5, 30.75], [34.125, 32.0], [19.0, 32.125], [16.5, 30.75], [6.752, 21.731]], planned_length: 43.78, driven_length: 43.0632, optimal_time: 14.3544, step_limit: 87, oracle_steps: 50, min_clearance: 3.1249, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2975, average_visibility: 6.558, dispersion: 1.9548, characteristic_dimension: 10.2978, tortuosity: 1.4009, trap_depth: 13.6875, score: 0.4339}
  - name: cup_mover-hard-003
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 100
    start: {position: [15.678, 37.155], heading: -0.434}
    target: {center: [34.543, 12.958], radius: 2.0}
    obstacles:
      - {center: [20.571, 19.076], radius: 1.5}
      - {center: [19.682, 20.215], radius: 1.5}
      - {center: [18.794, 21.354], radius: 1.5}
      - {center: [17.906, 22.493], radius: 1.5}
      - {center: [17.018, 23.632], radius: 1.5}
      - {center: [16.13, 24.771], radius: 1.5}
      - {center: [15.242, 25.911], radius: 1.5}
      - {center: [14.354, 27.05], radius: 1.5}
      - {center: [13.466, 28.189], radius: 1.5}
      - {center: [31.612, 27.684], radius: 1.5}
      - {center: [30.723, 28.823], radius: 1.5}
      - {center: [29.835, 29.962], radius: 1.5}
      - {center: [28.947, 31.101], radius: 1.5}
      - {center: [28.059, 32.24], radius: 1.5}
      - {center: [27.171, 33.379], radius: 1.5}
      - {center: [26.283, 34.519], radius: 1.5}
      - {center: [25.395, 35.658], radius: 1.5}
      - {center: [24.506, 36.797], radius: 1.5}
      - {center: [21.459, 17.937], radius: 1.5}
      - {center: [22.563, 18.797], radius: 1.5}
      - {center: [23.667, 19.658], radius: 1.5}
      - {center: [24.771, 20.519], radius: 1.5}
      - {center: [25.875, 21.38], radius: 1.5}
      - {center: [26.979, 22.241], radius: 1.5}
      - {center: [28.083, 23.101], radius: 1.5}
      - {center: [29.187, 23.962], radius: 1.5}
      - {center: [30.291, 24.823], radius: 1.5}
      - {center: [31.396, 25.684], radius: 1.5}
      - {center: [32.5, 26.545], radius: 1.5}
      - {center: [22.81, 39.279], radius: 2.5, velocity: [-0.552, -0.43]}
    oracle: {waypoints: [[15.678, 37.155], [15.125, 39.625], [16.125, 41.5], [17.75, 43.0], [20.625, 44.875], [23.625, 45.25], [26.0, 44.375], [34.625, 33.875], [37.5, 26.875], [34.543, 12.958]], planned_length: 51.2377, driven_length: 49.9309, optimal_time: 16.6436, step_limit: 100, oracle_steps: 61, min_clearance: 2.7169, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.0314, average_visibility: 6.6693, dispersion: 2.0291, characteristic_dimension: 10.0674, tortuosity: 1.67, trap_depth: 14.0254, score: 0.4635}
  - name: cup_mover-hard-004
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 85
    start: {position: [9.506, 16.529], heading: -0.167}
    target: {center: [40.853, 19.405], radius: 2.0}
    obstacles:
      - {center: [27.694, 9.712], radius: 1.5}
      - {center: [26.255, 9.58], radius: 1.5}
      - {center: [24.817, 9.448], radius: 1.5}
      - {center: [23.379, 9.316], radius: 1.5}
      - {center: [21.94, 9.184], radius: 1.5}
      - {center: [20.502, 9.052], radius: 1.5}
      - {center: [19.063, 8.92], radius: 1.5}
      - {center: [17.625, 8.788], radius: 1.5}
      - {center: [16.187, 8.656], radius: 1.5}
      - {center: [26.415, 23.654], radius: 1.5}
      - {center: [24.976, 23.522], radius: 1.5}
      - {center: [23.538, 23.39], radius: 1.5}
      - {center: [22.099, 23.258], radius: 1.5}
      - {center: [20.661, 23.126], radius: 1.5}
      - {center: [19.223, 22.994], radius: 1.5}
      - {center: [17.784, 22.862], radius: 1.5}
      - {center: [16.346, 22.73], radius: 1.5}
      - {center: [14.907, 22.598], radius: 1.5}
      - {center: [29.132, 9.844], radius: 1.5}
      - {center: [29.004, 11.238], radius: 1.5}
      - {center: [28.876, 12.632], radius: 1.5}
      - {center: [28.748, 14.027], radius: 1.5}
      - {center: [28.621, 15.421], radius: 1.5}
      - {center: [28.493, 16.815], radius: 1.5}
      - {center: [28.365, 18.209], radius: 1.5}
      - {center: [28.237, 19.603], radius: 1.5}
      - {center: [28.109, 20.997], radius: 1.5}
      - {center: [27.981, 22.391], radius: 1.5}
      - {center: [27.853, 23.786], radius: 1.5}
      - {center: [13.314, 7.131], radius: 2.5, velocity: [-0.064, 0.697]}
    oracle: {waypoints: [[9.506, 16.529], [10.375, 24.75], [12.25, 26.875], [14.375, 27.625], [28.625, 28.75], [31.25, 27.5], [40.853, 19.405]], planned_length: 43.1157, driven_length: 42.1981, optimal_time: 14.066, step_limit: 85, oracle_steps: 49, min_clearance: 3.2075, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2347, average_visibility: 6.5856, dispersion: 1.7586, characteristic_dimension: 10.2514, tortuosity: 1.3697, trap_depth: 13.5556, score: 0.4291}
  - name: cup_mover-hard-005
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 90
    start: {position: [35.059, 11.998], heading: 2.384}
    target: {center: [14.268, 37.826], radius: 2.0}
    obstacles:
      - {center: [28.744, 30.147], radius: 1.5}
      - {center: [29.649, 29.021], radius: 1.5}
      - {center: [30.555, 27.896], radius: 1.5}
      - {center: [31.461, 26.771], radius: 1.5}
      - {center: [32.366, 25.646], radius: 1.5}
      - {center: [33.272, 24.521], radius: 1.5}
      - {center: [34.178, 23.395], radius: 1.5}
      - {center: [35.084, 22.27], radius: 1.5}
      - {center: [35.989, 21.145], radius: 1.5}
      - {center: [17.838, 21.368], radius: 1.5}
      - {center: [18.744, 20.243], radius: 1.5}
      - {center: [19.649, 19.117], radius: 1.5}
      - {center: [20.555, 17.992], radius: 1.5}
      - {center: [21.461, 16.867], radius: 1.5}
      - {center: [22.367, 15.742], radius: 1.5}
      - {center: [23.272, 14.617], radius: 1.5}
      - {center: [24.178, 13.491], radius: 1.5}
      - {center: [25.084, 12.366], radius: 1.5}
      - {center: [27.838, 31.272], radius: 1.5}
      - {center: [26.747, 30.394], radius: 1.5}
      - {center: [25.657, 29.516], radius: 1.5}
      - {center: [24.566, 28.638], radius: 1.5}
      - {center: [23.475, 27.76], radius: 1.5}
      - {center: [22.385, 26.882], radius: 1.5}
      - {center: [21.294, 26.004], radius: 1.5}
      - {center: [20.204, 25.127], radius: 1.5}
      - {center: [19.113, 24.249], radius: 1.5}
      - {center: [18.023, 23.371], radius: 1.5}
      - {center: [16.932, 22.493], radius: 1.5}
      - {center: [27.012, 10.067], radius: 2.5, velocity: [0.545, 0.439]}
    oracle: {waypoints: [[35.059, 11.998], [40.625, 19.25], [40.875, 22.25], [39.75, 24.5], [30.125, 35.75], [14.268, 37.826]], planned_length: 45.4656, driven_length: 44.8653, optimal_time: 14.9551, step_limit: 90, oracle_steps: 52, min_clearance: 3.0465, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1496, average_visibility: 6.5822, dispersion: 1.8361, characteristic_dimension: 10.1603, tortuosity: 1.3712, trap_depth: 13.8199, score: 0.4348}
  - name: cup_mover-hard-006
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [28.361, 39.435], heading: -1.344}
    target: {center: [21.339, 9.818], radius: 2.0}
    obstacles:
      - {center: [16.748, 24.137], radius: 1.5}
      - {center: [17.081, 25.543], radius: 1.5}
      - {center: [17.414, 26.948], radius: 1.5}
      - {center: [17.747, 28.354], radius: 1.5}
      - {center: [18.081, 29.759], radius: 1.5}
      - {center: [18.414, 31.165], radius: 1.5}
      - {center: [18.747, 32.57], radius: 1.5}
      - {center: [19.08, 33.976], radius: 1.5}
      - {center: [19.414, 35.381], radius: 1.5}
      - {center: [30.37, 20.908], radius: 1.5}
      - {center: [30.703, 22.313], radius: 1.5}
      - {center: [31.037, 23.719], radius: 1.5}
      - {center: [31.37, 25.124], radius: 1.5}
      - {center: [31.703, 26.53], radius: 1.5}
      - {center: [32.036, 27.935], radius: 1.5}
      - {center: [32.369, 29.341], radius: 1.5}
      - {center: [32.703, 30.746], radius: 1.5}
      - {center: [33.036, 32.152], radius: 1.5}
      - {center: [16.415, 22.732], radius: 1.5}
      - {center: [17.777, 22.409], radius: 1.5}
      - {center: [19.139, 22.086], radius: 1.5}
      - {center: [20.501, 21.763], radius: 1.5}
      - {center: [21.863, 21.44], radius: 1.5}
      - {center: [23.226, 21.117], radius: 1.5}
      - {center: [24.588, 20.794], radius: 1.5}
      - {center: [25.95, 20.471], radius: 1.5}
      - {center: [27.312, 20.148], radius: 1.5}
      - {center: [28.675, 19.825], radius: 1.5}
      - {center: [30.037, 19.502], radius: 1.5}
      - {center: [19.674, 38.403], radius: 2.5, velocity: [0.681, -0.161]}
    oracle: {waypoints: [[28.361, 39.435], [36.25, 36.0], [37.625, 34.25], [38.0, 31.5], [34.625, 17.5], [33.5, 15.875], [23.875, 9.875], [21.339, 9.818]], planned_length: 43.8615, driven_length: 43.5431, optimal_time: 14.5144, step_limit: 88, oracle_steps: 50, min_clearance: 3.1718, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3113, average_visibility: 6.5898, dispersion: 1.8192, characteristic_dimension: 10.3146, tortuosity: 1.441, trap_depth: 13.5517, score: 0.433}
  - name: cup_mover-hard-007
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [20.901, 7.719], heading: 1.471}
    target: {center: [28.721, 39.007], radius: 2.0}
    obstacles:
      - {center: [32.066, 24.903], radius: 1.5}
      - {center: [31.716, 23.501], radius: 1.5}
      - {center: [31.366, 22.1], radius: 1.5}
      - {center: [31.016, 20.699], radius: 1.5}
      - {center: [30.665, 19.297], radius: 1.5}
      - {center: [30.315, 17.896], radius: 1.5}
      - {center: [29.965, 16.495], radius: 1.5}
      - {center: [29.615, 15.093], radius: 1.5}
      - {center: [29.264, 13.692], radius: 1.5}
      - {center: [18.484, 28.297], radius: 1.5}
      - {center: [18.134, 26.896], radius: 1.5}
      - {center: [17.784, 25.495], radius: 1.5}
      - {center: [17.434, 24.093], radius: 1.5}
      - {center: [17.083, 22.692], radius: 1.5}
      - {center: [16.733, 21.291], radius: 1.5}
      - {center: [16.383, 19.889], radius: 1.5}
      - {center: [16.033, 18.488], radius: 1.5}
      - {center: [15.682, 17.087], radius: 1.5}
      - {center: [32.417, 26.304], radius: 1.5}
      - {center: [31.059, 26.643], radius: 1.5}
      - {center: [29.7, 26.983], radius: 1.5}
      - {center: [28.342, 27.322], radius: 1.5}
      - {center: [26.984, 27.662], radius: 1.5}
      - {center: [25.626, 28.001], radius: 1.5}
      - {center: [24.267, 28.341], radius: 1.5}
      - {center: [22.909, 28.68], radius: 1.5}
      - {center: [21.551, 29.02], radius: 1.5}
      - {center: [20.193, 29.359], radius: 1.5}
      - {center: [18.835, 29.699], radius: 1.5}
      - {center: [30.861, 10.2], radius: 2.5, velocity: [-0.679, 0.17]}
    oracle: {waypoints: [[20.901, 7.719], [31.0, 9.0], [32.5, 9.875], [33.5, 11.0], [37.375, 27.0], [36.5, 29.25], [28.721, 39.007]], planned_length: 44.7768, driven_length: 44.1336, optimal_time: 14.7112, step_limit: 89, oracle_steps: 76, min_clearance: 1.8807, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3923, average_visibility: 6.5214, dispersion: 1.9448, characteristic_dimension: 9.4317, tortuosity: 1.3884, trap_depth: 13.5344, score: 0.474}
  - name: cup_mover-hard-008
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 101
    start: {position: [10.643, 33.532], heading: -0.19}
    target: {center: [40.399, 20.986], radius: 2.0}
    obstacles:
      - {center: [24.475, 18.889], radius: 1.5}
      - {center: [23.144, 19.45], radius: 1.5}
      - {center: [21.813, 20.011], radius: 1.5}
      - {center: [20.482, 20.572], radius: 1.5}
      - {center: [19.151, 21.134], radius: 1.5}
      - {center: [17.82, 21.695], radius: 1.5}
      - {center: [16.489, 22.256], radius: 1.5}
      - {center: [15.158, 22.817], radius: 1.5}
      - {center: [13.827, 23.378], radius: 1.5}
      - {center: [29.914, 31.789], radius: 1.5}
      - {center: [28.583, 32.35], radius: 1.5}
      - {center: [27.252, 32.912], radius: 1.5}
      - {center: [25.921, 33.473], radius: 1.5}
      - {center: [24.59, 34.034], radius: 1.5}
      - {center: [23.259, 34.595], radius: 1.5}
      - {center: [21.928, 35.156], radius: 1.5}
      - {center: [20.597, 35.717], radius: 1.5}
      - {center: [19.266, 36.279], radius: 1.5}
      - {center: [25.806, 18.328], radius: 1.5}
      - {center: [26.35, 19.618], radius: 1.5}
      - {center: [26.894, 20.908], radius: 1.5}
      - {center: [27.438, 22.198], radius: 1.5}
      - {center: [27.982, 23.488], radius: 1.5}
      - {center: [28.525, 24.778], radius: 1.5}
      - {center: [29.069, 26.068], radius: 1.5}
      - {center: [29.613, 27.358], radius: 1.5}
      - {center: [30.157, 28.648], radius: 1.5}
      - {center: [30.701, 29.938], radius: 1.5}
      - {center: [31.245, 31.228], radius: 1.5}
      - {center: [17.502, 39.817], radius: 2.5, velocity: [-0.272, -0.645]}
    oracle: {waypoints: [[10.643, 33.532], [7.375, 31.25], [5.75, 27.0], [5.875, 24.375], [7.125, 22.0], [9.5, 20.375], [14.5, 17.625], [25.0, 13.375], [28.125, 13.875], [40.399, 20.986]], planned_length: 51.1092, driven_length: 50.1344, optimal_time: 16.7115, step_limit: 101, oracle_steps: 60, min_clearance: 3.2228, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2181, average_visibility: 6.6607, dispersion: 1.7087, characteristic_dimension: 10.2363, tortuosity: 1.5827, trap_depth: 13.1457, score: 0.4433}
  - name: cup_mover-hard-009
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 90
    start: {position: [39.568, 20.103], heading: 2.764}
    target: {center: [5.786, 18.052], radius: 2.0}
    obstacles:
      - {center: [19.446, 26.3], radius: 1.5}
      - {center: [20.887, 26.388], radius: 1.5}
      - {center: [22.329, 26.475], radius: 1.5}
      - {center: [23.771, 26.563], radius: 1.5}
      - {center: [25.213, 26.65], radius: 1.5}
      - {center: [26.655, 26.738], radius: 1.5}
      - {center: [28.096, 26.826], radius: 1.5}
      - {center: [29.538, 26.913], radius: 1.5}
      - {center: [30.98, 27.001], radius: 1.5}
      - {center: [20.294, 12.326], radius: 1.5}
      - {center: [21.736, 12.414], radius: 1.5}
      - {center: [23.177, 12.501], radius: 1.5}
      - {center: [24.619, 12.589], radius: 1.5}
      - {center: [26.061, 12.676], radius: 1.5}
      - {center: [27.503, 12.764], radius: 1.5}
      - {center: [28.945, 12.851], radius: 1.5}
      - {center: [30.386, 12.939], radius: 1.5}
      - {center: [31.828, 13.026], radius: 1.5}
      - {center: [18.004, 26.213], radius: 1.5}
      - {center: [18.089, 24.816], radius: 1.5}
      - {center: [18.173, 23.418], radius: 1.5}
      - {center: [18.258, 22.021], radius: 1.5}
      - {center: [18.343, 20.623], radius: 1.5}
      - {center: [18.428, 19.226], radius: 1.5}
      - {center: [18.513, 17.828], radius: 1.5}
      - {center: [18.598, 16.431], radius: 1.5}
      - {center: [18.682, 15.034], radius: 1.5}
      - {center: [18.767, 13.636], radius: 1.5}
      - {center: [18.852, 12.239], radius: 1.5}
      - {center: [34.797, 13.626], radius: 2.5, velocity: [-0.042, 0.699]}
    oracle: {waypoints: [[39.568, 20.103], [36.0, 10.25], [34.25, 8.625], [31.625, 8.0], [17.625, 7.375], [15.25, 8.75], [5.786, 18.052]], planned_length: 45.594, driven_length: 44.5631, optimal_time: 14.8544, step_limit: 90, oracle_steps: 61, min_clearance: 2.0091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0012, average_visibility: 6.5135, dispersion: 2.0217, characteristic_dimension: 9.0038, tortuosity: 1.3472, trap_depth: 13.8475, score: 0.4905}
  - name: cup_mover-hard-010
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [41.028, 28.049], heading: 2.894}
    target: {center: [7.458, 24.105], radius: 2.0}
    obstacles:
      - {center: [21.449, 33.879], radius: 1.5}
      - {center: [22.884, 34.048], radius: 1.5}
      - {center: [24.318, 34.216], radius: 1.5}
      - {center: [25.753, 34.385], radius: 1.5}
      - {center: [27.187, 34.554], radius: 1.5}
      - {center: [28.622, 34.722], radius: 1.5}
      - {center: [30.057, 34.891], radius: 1.5}
      - {center: [31.491, 35.059], radius: 1.5}
      - {center: [32.926, 35.228], radius: 1.5}
      - {center: [23.083, 19.975], radius: 1.5}
      - {center: [24.518, 20.143], radius: 1.5}
      - {center: [25.952, 20.312], radius: 1.5}
      - {center: [27.387, 20.481], radius: 1.5}
      - {center: [28.821, 20.649], radius: 1.5}
      - {center: [30.256, 20.818], radius: 1.5}
      - {center: [31.69, 20.986], radius: 1.5}
      - {center: [33.125, 21.155], radius: 1.5}
      - {center: [34.56, 21.323], radius: 1.5}
      - {center: [20.015, 33.711], radius: 1.5}
      - {center: [20.178, 32.32], radius: 1.5}
      - {center: [20.341, 30.93], radius: 1.5}
      - {center: [20.505, 29.539], radius: 1.5}
      - {center: [20.668, 28.149], radius: 1.5}
      - {center: [20.831, 26.759], radius: 1.5}
      - {center: [20.995, 25.368], radius: 1.5}
      - {center: [21.158, 23.978], radius: 1.5}
      - {center: [21.322, 22.587], radius: 1.5}
      - {center: [21.485, 21.197], radius: 1.5}
      - {center: [21.648, 19.806], radius: 1.5}
      - {center: [37.69, 20.388], radius: 2.5, velocity: [-0.082, 0.695]}
    oracle: {waypoints: [[41.028, 28.049], [38.875, 18.75], [37.5, 17.25], [34.625, 16.25], [20.75, 14.875], [18.875, 15.625], [7.458, 24.105]], planned_length: 44.8079, driven_length: 43.5389, optimal_time: 14.513, step_limit: 88, oracle_steps: 70, min_clearance: 1.7127, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8677, average_visibility: 6.5519, dispersion: 1.9116, characteristic_dimension: 8.8925, tortuosity: 1.3256, trap_depth: 13.4797, score: 0.491}
  - name: cup_mover-hard-011
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 85
    start: {position: [11.848, 14.889], heading: 1.016}
    target: {center: [38.744, 29.436], radius: 2.0}
    obstacles:
      - {center: [30.866, 18.468], radius: 1.5}
      - {center: [29.595, 17.78], radius: 1.5}
      - {center: [28.325, 17.093], radius: 1.5}
      - {center: [27.054, 16.406], radius: 1.5}
      - {center: [25.784, 15.719], radius: 1.5}
      - {center: [24.513, 15.032], radius: 1.5}
      - {center: [23.243, 14.344], radius: 1.5}
      - {center: [21.972, 13.657], radius: 1.5}
      - {center: [20.702, 12.97], radius: 1.5}
      - {center: [24.205, 30.782], radius: 1.5}
      - {center: [22.935, 30.094], radius: 1.5}
      - {center: [21.664, 29.407], radius: 1.5}
      - {center: [20.394, 28.72], radius: 1.5}
      - {center: [19.123, 28.033], radius: 1.5}
      - {center: [17.853, 27.346], radius: 1.5}
      - {center: [16.582, 26.658], radius: 1.5}
      - {center: [15.312, 25.971], radius: 1.5}
      - {center: [14.041, 25.284], radius: 1.5}
      - {center: [32.136, 19.155], radius: 1.5}
      - {center: [31.47, 20.386], radius: 1.5}
      - {center: [30.804, 21.618], radius: 1.5}
      - {center: [30.138, 22.849], radius: 1.5}
      - {center: [29.472, 24.08], radius: 1.5}
      - {center: [28.806, 25.312], radius: 1.5}
      - {center: [28.14, 26.543], radius: 1.5}
      - {center: [27.474, 27.775], radius: 1.5}
      - {center: [26.808, 29.006], radius: 1.5}
      - {center: [26.142, 30.237], radius: 1.5}
      - {center: [25.476, 31.469], radius: 1.5}
      - {center: [12.181, 22.418], radius: 2.5, velocity: [0.333, -0.616]}
    oracle: {waypoints: [[11.848, 14.889], [18.0, 8.75], [20.125, 8.0], [22.75, 8.375], [35.125, 15.125], [38.625, 20.625], [38.744, 29.436]], planned_length: 43.0234, driven_length: 42.3462, optimal_time: 14.1154, step_limit: 85, oracle_steps: 50, min_clearance: 3.2173, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1865, average_visibility: 6.5778, dispersion: 2.046, characteristic_dimension: 10.2348, tortuosity: 1.407, trap_depth: 13.0223, score: 0.4402}
  - name: cup_mover-hard-012
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [37.845, 36.059], heading: -2.092}
    target: {center: [12.323, 16.143], radius: 2.0}
    obstacles:
      - {center: [18.865, 31.656], radius: 1.5}
      - {center: [20.004, 32.545], radius: 1.5}
      - {center: [21.143, 33.433], radius: 1.5}
      - {center: [22.282, 34.322], radius: 1.5}
      - {center: [23.42, 35.211], radius: 1.5}
      - {center: [24.559, 36.099], radius: 1.5}
      - {center: [25.698, 36.988], radius: 1.5}
      - {center: [26.837, 37.876], radius: 1.5}
      - {center: [27.975, 38.765], radius: 1.5}
      - {center: [27.478, 20.619], radius: 1.5}
      - {center: [28.617, 21.507], radius: 1.5}
      - {center: [29.755, 22.396], radius: 1.5}
      - {center: [30.894, 23.285], radius: 1.5}
      - {center: [32.033, 24.173], radius: 1.5}
      - {center: [33.172, 25.062], radius: 1.5}
      - {center: [34.311, 25.951], radius: 1.5}
      - {center: [35.449, 26.839], radius: 1.5}
      - {center: [36.588, 27.728], radius: 1.5}
      - {center: [17.726, 30.767], radius: 1.5}
      - {center: [18.588, 29.664], radius: 1.5}
      - {center: [19.449, 28.56], radius: 1.5}
      - {center: [20.31, 27.456], radius: 1.5}
      - {center: [21.172, 26.353], radius: 1.5}
      - {center: [22.033, 25.249], radius: 1.5}
      - {center: [22.894, 24.145], radius: 1.5}
      - {center: [23.755, 23.041], radius: 1.5}
      - {center: [24.617, 21.938], radius: 1.5}
      - {center: [25.478, 20.834], radius: 1.5}
      - {center: [26.339, 19.73], radius: 1.5}
      - {center: [40.724, 27.304], radius: 2.5, velocity: [-0.431, 0.552]}
    oracle: {waypoints: [[37.845, 36.059], [38.0, 40.0], [36.375, 42.625], [34.625, 44.25], [31.25, 45.125], [28.5, 44.375], [25.125, 42.875], [14.125, 34.25], [12.375, 30.375], [12.323, 16.143]], planned_length: 51.9119, driven_length: 50.8071, optimal_time: 16.9357, step_limit: 102, oracle_steps: 61, min_clearance: 3.3156, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2159, average_visibility: 6.6499, dispersion: 1.8852, characteristic_dimension: 9.7383, tortuosity: 1.6036, trap_depth: 13.6065, score: 0.4562}
  - name: cup_mover-hard-013
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [18.236, 7.639], heading: 1.881}
    target: {center: [23.509, 39.925], radius: 2.0}
    obstacles:
      - {center: [27.902, 26.189], radius: 1.5}
      - {center: [27.67, 24.764], radius: 1.5}
      - {center: [27.437, 23.338], radius: 1.5}
      - {center: [27.204, 21.913], radius: 1.5}
      - {center: [26.971, 20.487], radius: 1.5}
      - {center: [26.738, 19.061], radius: 1.5}
      - {center: [26.506, 17.636], radius: 1.5}
      - {center: [26.273, 16.21], radius: 1.5}
      - {center: [26.04, 14.785], radius: 1.5}
      - {center: [14.086, 28.446], radius: 1.5}
      - {center: [13.853, 27.02], radius: 1.5}
      - {center: [13.62, 25.595], radius: 1.5}
      - {center: [13.387, 24.169], radius: 1.5}
      - {center: [13.154, 22.744], radius: 1.5}
      - {center: [12.921, 21.318], radius: 1.5}
      - {center: [12.689, 19.893], radius: 1.5}
      - {center: [12.456, 18.467], radius: 1.5}
      - {center: [12.223, 17.041], radius: 1.5}
      - {center: [28.135, 27.615], radius: 1.5}
      - {center: [26.754, 27.841], radius: 1.5}
      - {center: [25.372, 28.066], radius: 1.5}
      - {center: [23.99, 28.292], radius: 1.5}
      - {center: [22.609, 28.517], radius: 1.5}
      - {center: [21.227, 28.743], radius: 1.5}
      - {center: [19.845, 28.969], radius: 1.5}
      - {center: [18.463, 29.194], radius: 1.5}
      - {center: [17.082, 29.42], radius: 1.5}
      - {center: [15.7, 29.646], radius: 1.5}
      - {center: [14.318, 29.871], radius: 1.5}
      - {center: [12.439, 13.966], radius: 2.5, velocity: [0.691, -0.113]}
    oracle: {waypoints: [[18.236, 7.639], [29.0, 10.75], [30.375, 12.25], [31.375, 16.375], [33.125, 28.0], [32.25, 30.5], [23.509, 39.925]], planned_length: 44.743, driven_length: 44.2929, optimal_time: 14.7643, step_limit: 89, oracle_steps: 51, min_clearance: 3.2823, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1982, average_visibility: 6.5888, dispersion: 1.9556, characteristic_dimension: 10.2209, tortuosity: 1.3677, trap_depth: 13.6706, score: 0.4345}
  - name: cup_mover-hard-014
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 86
    start: {position: [19.521, 39.297], heading: -0.647}
    target: {center: [32.96, 10.673], radius: 2.0}
    obstacles:
      - {center: [19.207, 19.996], radius: 1.5}
      - {center: [18.593, 21.303], radius: 1.5}
      - {center: [17.979, 22.611], radius: 1.5}
      - {center: [17.365, 23.918], radius: 1.5}
      - {center: [16.751, 25.226], radius: 1.5}
      - {center: [16.137, 26.533], radius: 1.5}
      - {center: [15.523, 27.841], radius: 1.5}
      - {center: [14.91, 29.148], radius: 1.5}
      - {center: [14.296, 30.456], radius: 1.5}
      - {center: [31.879, 25.946], radius: 1.5}
      - {center: [31.266, 27.253], radius: 1.5}
      - {center: [30.652, 28.561], radius: 1.5}
      - {center: [30.038, 29.868], radius: 1.5}
      - {center: [29.424, 31.176], radius: 1.5}
      - {center: [28.81, 32.483], radius: 1.5}
      - {center: [28.196, 33.791], radius: 1.5}
      - {center: [27.582, 35.098], radius: 1.5}
      - {center: [26.968, 36.406], radius: 1.5}
      - {center: [19.821, 18.688], radius: 1.5}
      - {center: [21.088, 19.283], radius: 1.5}
      - {center: [22.355, 19.878], radius: 1.5}
      - {center: [23.623, 20.473], radius: 1.5}
      - {center: [24.89, 21.068], radius: 1.5}
      - {center: [26.157, 21.663], radius: 1.5}
      - {center: [27.424, 22.258], radius: 1.5}
      - {center: [28.692, 22.853], radius: 1.5}
      - {center: [29.959, 23.448], radius: 1.5}
      - {center: [31.226, 24.043], radius: 1.5}
      - {center: [32.493, 24.638], radius: 1.5}
      - {center: [12.218, 32.794], radius: 2.5, velocity: [0.634, 0.298]}
    oracle: {waypoints: [[19.521, 39.297], [27.625, 41.375], [30.25, 40.25], [33.125, 35.125], [37.5, 25.125], [37.125, 22.75], [32.96, 10.673]], planned_length: 43.193, driven_length: 42.7064, optimal_time: 14.2355, step_limit: 86, oracle_steps: 49, min_clearance: 3.3021, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1501, average_visibility: 6.5788, dispersion: 1.7126, characteristic_dimension: 10.183, tortuosity: 1.3659, trap_depth: 13.6846, score: 0.4315}
  - name: cup_mover-hard-015
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [21.342, 39.778], heading: -1.789}
    target: {center: [16.715, 8.444], radius: 2.0}
    obstacles:
      - {center: [10.764, 22.395], radius: 1.5}
      - {center: [10.975, 23.824], radius: 1.5}
      - {center: [11.186, 25.253], radius: 1.5}
      - {center: [11.397, 26.682], radius: 1.5}
      - {center: [11.608, 28.111], radius: 1.5}
      - {center: [11.819, 29.54], radius: 1.5}
      - {center: [12.03, 30.969], radius: 1.5}
      - {center: [12.241, 32.398], radius: 1.5}
      - {center: [12.452, 33.827], radius: 1.5}
      - {center: [24.613, 20.35], radius: 1.5}
      - {center: [24.824, 21.779], radius: 1.5}
      - {center: [25.035, 23.208], radius: 1.5}
      - {center: [25.246, 24.637], radius: 1.5}
      - {center: [25.457, 26.066], radius: 1.5}
      - {center: [25.668, 27.495], radius: 1.5}
      - {center: [25.879, 28.924], radius: 1.5}
      - {center: [26.09, 30.353], radius: 1.5}
      - {center: [26.301, 31.782], radius: 1.5}
      - {center: [10.553, 20.967], radius: 1.5}
      - {center: [11.937, 20.762], radius: 1.5}
      - {center: [13.322, 20.557], radius: 1.5}
      - {center: [14.707, 20.353], radius: 1.5}
      - {center: [16.092, 20.148], radius: 1.5}
      - {center: [17.477, 19.944], radius: 1.5}
      - {center: [18.862, 19.739], radius: 1.5}
      - {center: [20.247, 19.535], radius: 1.5}
      - {center: [21.632, 19.33], radius: 1.5}
      - {center: [23.017, 19.126], radius: 1.5}
      - {center: [24.402, 18.921], radius: 1.5}
      - {center: [12.916, 36.791], radius: 2.5, velocity: [0.692, -0.102]}
    oracle: {waypoints: [[21.342, 39.778], [29.0, 36.0], [30.5, 34.5], [31.25, 32.5], [30.125, 23.5], [29.125, 17.25], [28.0, 15.375], [16.715, 8.444]], planned_length: 43.6262, driven_length: 43.2159, optimal_time: 14.4053, step_limit: 87, oracle_steps: 49, min_clearance: 3.1874, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3225, average_visibility: 6.5868, dispersion: 1.8409, characteristic_dimension: 10.3476, tortuosity: 1.3774, trap_depth: 13.7259, score: 0.4273}
  - name: cup_mover-hard-016
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [11.329, 34.394], heading: -0.395}
    target: {center: [37.271, 17.382], radius: 2.0}
    obstacles:
      - {center: [21.508, 18.419], radius: 1.5}
      - {center: [20.3, 19.211], radius: 1.5}
      - {center: [19.092, 20.003], radius: 1.5}
      - {center: [17.884, 20.795], radius: 1.5}
      - {center: [16.676, 21.587], radius: 1.5}
      - {center: [15.468, 22.38], radius: 1.5}
      - {center: [14.26, 23.172], radius: 1.5}
      - {center: [13.052, 23.964], radius: 1.5}
      - {center: [11.844, 24.756], radius: 1.5}
      - {center: [29.185, 30.126], radius: 1.5}
      - {center: [27.977, 30.918], radius: 1.5}
      - {center: [26.769, 31.71], radius: 1.5}
      - {center: [25.561, 32.502], radius: 1.5}
      - {center: [24.353, 33.295], radius: 1.5}
      - {center: [23.146, 34.087], radius: 1.5}
      - {center: [21.938, 34.879], radius: 1.5}
      - {center: [20.73, 35.671], radius: 1.5}
      - {center: [19.522, 36.463], radius: 1.5}
      - {center: [22.715, 17.627], radius: 1.5}
      - {center: [23.483, 18.798], radius: 1.5}
      - {center: [24.251, 19.968], radius: 1.5}
      - {center: [25.019, 21.139], radius: 1.5}
      - {center: [25.786, 22.31], radius: 1.5}
      - {center: [26.554, 23.48], radius: 1.5}
      - {center: [27.322, 24.651], radius: 1.5}
      - {center: [28.09, 25.822], radius: 1.5}
      - {center: [28.857, 26.993], radius: 1.5}
      - {center: [29.625, 28.163], radius: 1.5}
      - {center: [30.393, 29.334], radius: 1.5}
      - {center: [9.176, 26.158], radius: 2.5, velocity: [0.384, 0.585]}
    oracle: {waypoints: [[11.329, 34.394], [16.75, 40.625], [19.125, 41.5], [21.375, 41.125], [33.75, 33.125], [37.375, 26.625], [37.271, 17.382]], planned_length: 44.493, driven_length: 44.1963, optimal_time: 14.7321, step_limit: 89, oracle_steps: 51, min_clearance: 3.2179, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2784, average_visibility: 6.6102, dispersion: 1.7654, characteristic_dimension: 10.3054, tortuosity: 1.4342, trap_depth: 13.5434, score: 0.4319}
  - name: cup_mover-hard-017
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [22.892, 7.072], heading: 2.096}
    target: {center: [19.295, 38.619], radius: 2.0}
    obstacles:
      - {center: [28.814, 25.498], radius: 1.5}
      - {center: [28.978, 24.063], radius: 1.5}
      - {center: [29.141, 22.628], radius: 1.5}
      - {center: [29.305, 21.193], radius: 1.5}
      - {center: [29.469, 19.758], radius: 1.5}
      - {center: [29.632, 18.322], radius: 1.5}
      - {center: [29.796, 16.887], radius: 1.5}
      - {center: [29.96, 15.452], radius: 1.5}
      - {center: [30.123, 14.017], radius: 1.5}
      - {center: [14.904, 23.912], radius: 1.5}
      - {center: [15.068, 22.477], radius: 1.5}
      - {center: [15.232, 21.042], radius: 1.5}
      - {center: [15.395, 19.607], radius: 1.5}
      - {center: [15.559, 18.171], radius: 1.5}
      - {center: [15.723, 16.736], radius: 1.5}
      - {center: [15.886, 15.301], radius: 1.5}
      - {center: [16.05, 13.866], radius: 1.5}
      - {center: [16.213, 12.431], radius: 1.5}
      - {center: [28.65, 26.933], radius: 1.5}
      - {center: [27.259, 26.775], radius: 1.5}
      - {center: [25.869, 26.616], radius: 1.5}
      - {center: [24.478, 26.457], radius: 1.5}
      - {center: [23.087, 26.299], radius: 1.5}
      - {center: [21.696, 26.14], radius: 1.5}
      - {center: [20.305, 25.982], radius: 1.5}
      - {center: [18.914, 25.823], radius: 1.5}
      - {center: [17.523, 25.664], radius: 1.5}
      - {center: [16.132, 25.506], radius: 1.5}
      - {center: [14.741, 25.347], radius: 1.5}
      - {center: [13.954, 9.154], radius: 2.5, velocity: [0.695, 0.079]}
    oracle: {waypoints: [[22.892, 7.072], [26.875, 4.75], [30.75, 5.125], [33.5, 7.0], [34.75, 9.625], [35.125, 13.875], [34.875, 16.375], [33.375, 28.625], [32.375, 30.25], [22.125, 38.625], [19.295, 38.619]], planned_length: 51.8343, driven_length: 50.8752, optimal_time: 16.9584, step_limit: 102, oracle_steps: 63, min_clearance: 3.3581, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3968, average_visibility: 6.6446, dispersion: 1.8373, characteristic_dimension: 10.4221, tortuosity: 1.6325, trap_depth: 13.7581, score: 0.4414}
  - name: cup_mover-hard-018
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [39.057, 16.342], heading: 2.283}
    target: {center: [10.86, 33.756], radius: 2.0}
    obstacles:
      - {center: [25.441, 32.104], radius: 1.5}
      - {center: [26.67, 31.345], radius: 1.5}
      - {center: [27.899, 30.586], radius: 1.5}
      - {center: [29.128, 29.827], radius: 1.5}
      - {center: [30.357, 29.068], radius: 1.5}
      - {center: [31.586, 28.309], radius: 1.5}
      - {center: [32.815, 27.55], radius: 1.5}
      - {center: [34.044, 26.791], radius: 1.5}
      - {center: [35.273, 26.032], radius: 1.5}
      - {center: [18.085, 20.192], radius: 1.5}
      - {center: [19.314, 19.433], radius: 1.5}
      - {center: [20.543, 18.674], radius: 1.5}
      - {center: [21.772, 17.915], radius: 1.5}
      - {center: [23.001, 17.156], radius: 1.5}
      - {center: [24.23, 16.397], radius: 1.5}
      - {center: [25.459, 15.638], radius: 1.5}
      - {center: [26.687, 14.879], radius: 1.5}
      - {center: [27.916, 14.12], radius: 1.5}
      - {center: [24.212, 32.863], radius: 1.5}
      - {center: [23.477, 31.672], radius: 1.5}
      - {center: [22.741, 30.48], radius: 1.5}
      - {center: [22.005, 29.289], radius: 1.5}
      - {center: [21.27, 28.098], radius: 1.5}
      - {center: [20.534, 26.907], radius: 1.5}
      - {center: [19.798, 25.716], radius: 1.5}
      - {center: [19.063, 24.525], radius: 1.5}
      - {center: [18.327, 23.334], radius: 1.5}
      - {center: [17.591, 22.142], radius: 1.5}
      - {center: [16.856, 20.951], radius: 1.5}
      - {center: [30.317, 12.298], radius: 2.5, velocity: [0.368, 0.596]}
    oracle: {waypoints: [[39.057, 16.342], [40.125, 27.25], [39.5, 28.75], [32.875, 33.875], [25.375, 37.75], [22.625, 37.625], [10.86, 33.756]], planned_length: 44.5407, driven_length: 43.8869, optimal_time: 14.629, step_limit: 88, oracle_steps: 49, min_clearance: 3.4385, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2107, average_visibility: 6.6236, dispersion: 1.6778, characteristic_dimension: 10.23, tortuosity: 1.344, trap_depth: 13.6772, score: 0.4252}
  - name: cup_mover-hard-019
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [33.906, 38.762], heading: -1.892}
    target: {center: [14.133, 11.238], radius: 2.0}
    obstacles:
      - {center: [15.789, 27.885], radius: 1.5}
      - {center: [16.632, 29.058], radius: 1.5}
      - {center: [17.474, 30.231], radius: 1.5}
      - {center: [18.317, 31.404], radius: 1.5}
      - {center: [19.16, 32.577], radius: 1.5}
      - {center: [20.003, 33.75], radius: 1.5}
      - {center: [20.845, 34.923], radius: 1.5}
      - {center: [21.688, 36.097], radius: 1.5}
      - {center: [22.531, 37.27], radius: 1.5}
      - {center: [27.159, 19.716], radius: 1.5}
      - {center: [28.002, 20.89], radius: 1.5}
      - {center: [28.844, 22.063], radius: 1.5}
      - {center: [29.687, 23.236], radius: 1.5}
      - {center: [30.53, 24.409], radius: 1.5}
      - {center: [31.373, 25.582], radius: 1.5}
      - {center: [32.216, 26.755], radius: 1.5}
      - {center: [33.058, 27.928], radius: 1.5}
      - {center: [33.901, 29.101], radius: 1.5}
      - {center: [14.946, 26.712], radius: 1.5}
      - {center: [16.083, 25.895], radius: 1.5}
      - {center: [17.22, 25.078], radius: 1.5}
      - {center: [18.357, 24.261], radius: 1.5}
      - {center: [19.494, 23.444], radius: 1.5}
      - {center: [20.631, 22.628], radius: 1.5}
      - {center: [21.768, 21.811], radius: 1.5}
      - {center: [22.905, 20.994], radius: 1.5}
      - {center: [24.042, 20.177], radius: 1.5}
      - {center: [25.179, 19.36], radius: 1.5}
      - {center: [26.316, 18.543], radius: 1.5}
      - {center: [23.841, 40.022], radius: 2.5, velocity: [0.569, -0.408]}
    oracle: {waypoints: [[33.906, 38.762], [38.75, 30.375], [38.875, 28.5], [38.125, 26.375], [30.0, 15.125], [23.625, 11.125], [14.133, 11.238]], planned_length: 44.7139, driven_length: 43.8023, optimal_time: 14.6008, step_limit: 88, oracle_steps: 49, min_clearance: 3.2592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3376, average_visibility: 6.6403, dispersion: 1.5444, characteristic_dimension: 10.3662, tortuosity: 1.3194, trap_depth: 13.5761, score: 0.4138}
  - name: cup_mover-hard-020
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 92
    start: {position: [20.338, 9.308], heading: 1.012}
    target: {center: [30.967, 40.241], radius: 2.0}
    obstacles:
      - {center: [32.985, 24.624], radius: 1.5}
      - {center: [32.516, 23.258], radius: 1.5}
      - {center: [32.046, 21.892], radius: 1.5}
      - {center: [31.577, 20.526], radius: 1.5}
      - {center: [31.108, 19.16], radius: 1.5}
      - {center: [30.638, 17.794], radius: 1.5}
      - {center: [30.169, 16.428], radius: 1.5}
      - {center: [29.699, 15.062], radius: 1.5}
      - {center: [29.23, 13.696], radius: 1.5}
      - {center: [19.745, 29.174], radius: 1.5}
      - {center: [19.276, 27.808], radius: 1.5}
      - {center: [18.806, 26.442], radius: 1.5}
      - {center: [18.337, 25.076], radius: 1.5}
      - {center: [17.867, 23.71], radius: 1.5}
      - {center: [17.398, 22.344], radius: 1.5}
      - {center: [16.929, 20.978], radius: 1.5}
      - {center: [16.459, 19.612], radius: 1.5}
      - {center: [15.99, 18.246], radius: 1.5}
      - {center: [33.455, 25.99], radius: 1.5}
      - {center: [32.131, 26.445], radius: 1.5}
      - {center: [30.807, 26.9], radius: 1.5}
      - {center: [29.483, 27.355], radius: 1.5}
      - {center: [28.159, 27.81], radius: 1.5}
      - {center: [26.835, 28.265], radius: 1.5}
      - {center: [25.511, 28.72], radius: 1.5}
      - {center: [24.187, 29.175], radius: 1.5}
      - {center: [22.863, 29.63], radius: 1.5}
      - {center: [21.539, 30.085], radius: 1.5}
      - {center: [20.214, 30.54], radius: 1.5}
      - {center: [13.305, 15.996], radius: 2.5, velocity: [0.662, -0.227]}
    oracle: {waypoints: [[20.338, 9.308], [30.625, 8.875], [32.5, 9.875], [33.625, 11.25], [38.5, 25.625], [38.25, 27.5], [30.967, 40.241]], planned_length: 45.9441, driven_length: 45.7108, optimal_time: 15.2369, step_limit: 92, oracle_steps: 52, min_clearance: 3.1475, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2582, average_visibility: 6.6069, dispersion: 1.6324, characteristic_dimension: 10.2641, tortuosity: 1.4047, trap_depth: 13.5574, score: 0.428}
  - name: cup_mover-hard-021
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 100
    start: {position: [6.995, 26.903], heading: -0.05}
    target: {center: [39.745, 23.058], radius: 2.0}
    obstacles:
      - {center: [24.431, 17.549], radius: 1.5}
      - {center: [22.997, 17.717], radius: 1.5}
      - {center: [21.562, 17.885], radius: 1.5}
      - {center: [20.128, 18.054], radius: 1.5}
      - {center: [18.693, 18.222], radius: 1.5}
      - {center: [17.258, 18.391], radius: 1.5}
      - {center: [15.824, 18.559], radius: 1.5}
      - {center: [14.389, 18.727], radius: 1.5}
      - {center: [12.955, 18.896], radius: 1.5}
      - {center: [26.064, 31.453], radius: 1.5}
      - {center: [24.629, 31.621], radius: 1.5}
      - {center: [23.195, 31.79], radius: 1.5}
      - {center: [21.76, 31.958], radius: 1.5}
      - {center: [20.325, 32.127], radius: 1.5}
      - {center: [18.891, 32.295], radius: 1.5}
      - {center: [17.456, 32.464], radius: 1.5}
      - {center: [16.022, 32.632], radius: 1.5}
      - {center: [14.587, 32.8], radius: 1.5}
      - {center: [25.866, 17.38], radius: 1.5}
      - {center: [26.029, 18.771], radius: 1.5}
      - {center: [26.192, 20.161], radius: 1.5}
      - {center: [26.356, 21.552], radius: 1.5}
      - {center: [26.519, 22.942], radius: 1.5}
      - {center: [26.682, 24.332], radius: 1.5}
      - {center: [26.845, 25.723], radius: 1.5}
      - {center: [27.009, 27.113], radius: 1.5}
      - {center: [27.172, 28.504], radius: 1.5}
      - {center: [27.335, 29.894], radius: 1.5}
      - {center: [27.498, 31.285], radius: 1.5}
      - {center: [11.629, 33.335], radius: 2.5, velocity: [-0.082, -0.695]}
    oracle: {waypoints: [[6.995, 26.903], [5.375, 31.625], [6.125, 35.75], [8.0, 38.125], [10.5, 39.25], [13.25, 39.125], [29.5, 35.875], [31.0, 34.875], [39.745, 23.058]], planned_length: 50.7805, driven_length: 49.8889, optimal_time: 16.6296, step_limit: 100, oracle_steps: 58, min_clearance: 2.5296, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.8886, average_visibility: 6.6688, dispersion: 2.0293, characteristic_dimension: 8.8032, tortuosity: 1.54, trap_depth: 13.7586, score: 0.4786}
  - name: cup_mover-hard-022
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [8.258, 26.333], heading: -0.31}
    target: {center: [40.976, 31.527], radius: 2.0}
    obstacles:
      - {center: [27.906, 21.495], radius: 1.5}
      - {center: [26.479, 21.269], radius: 1.5}
      - {center: [25.052, 21.042], radius: 1.5}
      - {center: [23.626, 20.816], radius: 1.5}
      - {center: [22.199, 20.589], radius: 1.5}
      - {center: [20.773, 20.363], radius: 1.5}
      - {center: [19.346, 20.136], radius: 1.5}
      - {center: [17.919, 19.91], radius: 1.5}
      - {center: [16.493, 19.683], radius: 1.5}
      - {center: [25.711, 35.322], radius: 1.5}
      - {center: [24.284, 35.095], radius: 1.5}
      - {center: [22.858, 34.869], radius: 1.5}
      - {center: [21.431, 34.643], radius: 1.5}
      - {center: [20.004, 34.416], radius: 1.5}
      - {center: [18.578, 34.19], radius: 1.5}
      - {center: [17.151, 33.963], radius: 1.5}
      - {center: [15.725, 33.737], radius: 1.5}
      - {center: [14.298, 33.51], radius: 1.5}
      - {center: [29.332, 21.721], radius: 1.5}
      - {center: [29.113, 23.104], radius: 1.5}
      - {center: [28.893, 24.487], radius: 1.5}
      - {center: [28.674, 25.87], radius: 1.5}
      - {center: [28.454, 27.252], radius: 1.5}
      - {center: [28.235, 28.635], radius: 1.5}
      - {center: [28.015, 30.018], radius: 1.5}
      - {center: [27.796, 31.4], radius: 1.5}
      - {center: [27.576, 32.783], radius: 1.5}
      - {center: [27.357, 34.166], radius: 1.5}
      - {center: [27.137, 35.548], radius: 1.5}
      - {center: [10.96, 35.404], radius: 2.5, velocity: [0.11, -0.691]}
    oracle: {waypoints: [[8.258, 26.333], [9.875, 35.875], [11.25, 37.5], [13.875, 38.5], [27.125, 40.625], [29.25, 40.125], [40.976, 31.527]], planned_length: 44.7585, driven_length: 44.2388, optimal_time: 14.7463, step_limit: 89, oracle_steps: 74, min_clearance: 1.5937, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6715, average_visibility: 6.5448, dispersion: 1.9337, characteristic_dimension: 8.7157, tortuosity: 1.3511, trap_depth: 13.6125, score: 0.5026}
  - name: cup_mover-hard-023
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 86
    start: {position: [41.153, 29.892], heading: -2.626}
    target: {center: [8.945, 21.939], radius: 2.0}
    obstacles:
      - {center: [20.512, 33.5], radius: 1.5}
      - {center: [21.914, 33.846], radius: 1.5}
      - {center: [23.316, 34.192], radius: 1.5}
      - {center: [24.719, 34.538], radius: 1.5}
      - {center: [26.121, 34.885], radius: 1.5}
      - {center: [27.523, 35.231], radius: 1.5}
      - {center: [28.926, 35.577], radius: 1.5}
      - {center: [30.328, 35.923], radius: 1.5}
      - {center: [31.73, 36.27], radius: 1.5}
      - {center: [23.868, 19.908], radius: 1.5}
      - {center: [25.27, 20.254], radius: 1.5}
      - {center: [26.672, 20.6], radius: 1.5}
      - {center: [28.075, 20.947], radius: 1.5}
      - {center: [29.477, 21.293], radius: 1.5}
      - {center: [30.879, 21.639], radius: 1.5}
      - {center: [32.282, 21.985], radius: 1.5}
      - {center: [33.684, 22.332], radius: 1.5}
      - {center: [35.086, 22.678], radius: 1.5}
      - {center: [19.109, 33.153], radius: 1.5}
      - {center: [19.445, 31.794], radius: 1.5}
      - {center: [19.78, 30.435], radius: 1.5}
      - {center: [20.116, 29.076], radius: 1.5}
      - {center: [20.452, 27.717], radius: 1.5}
      - {center: [20.787, 26.358], radius: 1.5}
      - {center: [21.123, 24.998], radius: 1.5}
      - {center: [21.458, 23.639], radius: 1.5}
      - {center: [21.794, 22.28], radius: 1.5}
      - {center: [22.13, 20.921], radius: 1.5}
      - {center: [22.465, 19.562], radius: 1.5}
      - {center: [34.665, 36.897], radius: 2.5, velocity: [0.168, -0.68]}
    oracle: {waypoints: [[41.153, 29.892], [39.625, 20.5], [38.25, 18.75], [35.375, 17.625], [22.125, 14.5], [19.5, 15.5], [8.945, 21.939]], planned_length: 43.6149, driven_length: 42.9344, optimal_time: 14.3115, step_limit: 86, oracle_steps: 48, min_clearance: 3.2001, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3111, average_visibility: 6.5956, dispersion: 1.7159, characteristic_dimension: 10.3116, tortuosity: 1.3147, trap_depth: 13.483, score: 0.4196}
  - name: cup_mover-hard-024
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [15.836, 13.178], heading: 0.505}
    target: {center: [35.686, 36.601], radius: 2.0}
    obstacles:
      - {center: [32.093, 20.451], radius: 1.5}
      - {center: [31.16, 19.349], radius: 1.5}
      - {center: [30.226, 18.247], radius: 1.5}
      - {center: [29.292, 17.145], radius: 1.5}
      - {center: [28.358, 16.043], radius: 1.5}
      - {center: [27.424, 14.941], radius: 1.5}
      - {center: [26.49, 13.839], radius: 1.5}
      - {center: [25.556, 12.737], radius: 1.5}
      - {center: [24.623, 11.635], radius: 1.5}
      - {center: [21.413, 29.502], radius: 1.5}
      - {center: [20.479, 28.4], radius: 1.5}
      - {center: [19.545, 27.298], radius: 1.5}
      - {center: [18.611, 26.196], radius: 1.5}
      - {center: [17.677, 25.094], radius: 1.5}
      - {center: [16.744, 23.992], radius: 1.5}
      - {center: [15.81, 22.89], radius: 1.5}
      - {center: [14.876, 21.788], radius: 1.5}
      - {center: [13.942, 20.686], radius: 1.5}
      - {center: [33.027, 21.553], radius: 1.5}
      - {center: [31.959, 22.458], radius: 1.5}
      - {center: [30.891, 23.363], radius: 1.5}
      - {center: [29.823, 24.268], radius: 1.5}
      - {center: [28.755, 25.173], radius: 1.5}
      - {center: [27.687, 26.079], radius: 1.5}
      - {center: [26.619, 26.984], radius: 1.5}
      - {center: [25.551, 27.889], radius: 1.5}
      - {center: [24.483, 28.794], radius: 1.5}
      - {center: [23.415, 29.699], radius: 1.5}
      - {center: [22.347, 30.604], radius: 1.5}
      - {center: [24.306, 7.971], radius: 2.5, velocity: [-0.534, 0.453]}
    oracle: {waypoints: [[15.836, 13.178], [9.875, 17.75], [9.0, 19.875], [9.125, 22.125], [11.0, 25.0], [19.375, 34.625], [25.875, 36.625], [35.686, 36.601]], planned_length: 44.8667, driven_length: 43.8751, optimal_time: 14.625, step_limit: 88, oracle_steps: 52, min_clearance: 3.3318, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2172, average_visibility: 6.6015, dispersion: 1.7238, characteristic_dimension: 10.2325, tortuosity: 1.4613, trap_depth: 13.9313, score: 0.4364}
  - name: cup_mover-hard-025
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [13.554, 37.626], heading: -0.561}
    target: {center: [35.57, 12.708], radius: 2.0}
    obstacles:
      - {center: [20.535, 17.797], radius: 1.5}
      - {center: [19.578, 18.88], radius: 1.5}
      - {center: [18.622, 19.962], radius: 1.5}
      - {center: [17.665, 21.044], radius: 1.5}
      - {center: [16.709, 22.127], radius: 1.5}
      - {center: [15.753, 23.209], radius: 1.5}
      - {center: [14.796, 24.292], radius: 1.5}
      - {center: [13.84, 25.374], radius: 1.5}
      - {center: [12.883, 26.457], radius: 1.5}
      - {center: [31.026, 27.067], radius: 1.5}
      - {center: [30.07, 28.149], radius: 1.5}
      - {center: [29.113, 29.232], radius: 1.5}
      - {center: [28.157, 30.314], radius: 1.5}
      - {center: [27.201, 31.397], radius: 1.5}
      - {center: [26.244, 32.479], radius: 1.5}
      - {center: [25.288, 33.562], radius: 1.5}
      - {center: [24.331, 34.644], radius: 1.5}
      - {center: [23.375, 35.726], radius: 1.5}
      - {center: [21.491, 16.715], radius: 1.5}
      - {center: [22.54, 17.642], radius: 1.5}
      - {center: [23.589, 18.569], radius: 1.5}
      - {center: [24.639, 19.496], radius: 1.5}
      - {center: [25.688, 20.423], radius: 1.5}
      - {center: [26.737, 21.349], radius: 1.5}
      - {center: [27.786, 22.276], radius: 1.5}
      - {center: [28.835, 23.203], radius: 1.5}
      - {center: [29.884, 24.13], radius: 1.5}
      - {center: [30.933, 25.057], radius: 1.5}
      - {center: [31.983, 25.984], radius: 1.5}
      - {center: [24.018, 40.298], radius: 2.5, velocity: [-0.525, -0.463]}
    oracle: {waypoints: [[13.554, 37.626], [23.375, 40.75], [26.0, 40.0], [35.625, 29.5], [36.875, 24.875], [35.57, 12.708]], planned_length: 44.3076, driven_length: 43.2953, optimal_time: 14.4318, step_limit: 87, oracle_steps: 75, min_clearance: 1.8612, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3573, average_visibility: 6.5454, dispersion: 1.9106, characteristic_dimension: 9.3804, tortuosity: 1.3325, trap_depth: 13.9042, score: 0.4696}
  - name: cup_mover-hard-026
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 107
    start: {position: [13.456, 12.505], heading: 1.235}
    target: {center: [34.259, 36.593], radius: 2.0}
    obstacles:
      - {center: [29.706, 20.289], radius: 1.5}
      - {center: [28.762, 19.196], radius: 1.5}
      - {center: [27.818, 18.103], radius: 1.5}
      - {center: [26.874, 17.01], radius: 1.5}
      - {center: [25.93, 15.916], radius: 1.5}
      - {center: [24.986, 14.823], radius: 1.5}
      - {center: [24.042, 13.73], radius: 1.5}
      - {center: [23.098, 12.637], radius: 1.5}
      - {center: [22.153, 11.544], radius: 1.5}
      - {center: [19.11, 29.44], radius: 1.5}
      - {center: [18.166, 28.346], radius: 1.5}
      - {center: [17.222, 27.253], radius: 1.5}
      - {center: [16.278, 26.16], radius: 1.5}
      - {center: [15.334, 25.067], radius: 1.5}
      - {center: [14.39, 23.973], radius: 1.5}
      - {center: [13.446, 22.88], radius: 1.5}
      - {center: [12.502, 21.787], radius: 1.5}
      - {center: [11.558, 20.694], radius: 1.5}
      - {center: [30.65, 21.383], radius: 1.5}
      - {center: [29.591, 22.298], radius: 1.5}
      - {center: [28.531, 23.213], radius: 1.5}
      - {center: [27.471, 24.128], radius: 1.5}
      - {center: [26.412, 25.043], radius: 1.5}
      - {center: [25.352, 25.958], radius: 1.5}
      - {center: [24.293, 26.873], radius: 1.5}
      - {center: [23.233, 27.788], radius: 1.5}
      - {center: [22.174, 28.703], radius: 1.5}
      - {center: [21.114, 29.618], radius: 1.5}
      - {center: [20.054, 30.533], radius: 1.5}
      - {center: [8.768, 19.139], radius: 2.5, velocity: [0.53, -0.458]}
    oracle: {waypoints: [[13.456, 12.505], [9.375, 11.625], [7.125, 12.625], [3.625, 16.0], [2.75, 18.875], [3.125, 21.25], [4.125, 23.0], [20.875, 36.625], [34.259, 36.593]], planned_length: 53.9001, driven_length: 53.4227, optimal_time: 17.8076, step_limit: 107, oracle_steps: 65, min_clearance: 2.5986, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.7091, average_visibility: 6.5256, dispersion: 1.9908, characteristic_dimension: 9.7239, tortuosity: 1.6935, trap_depth: 14.0088, score: 0.4825}
  - name: cup_mover-hard-027
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 103
    start: {position: [40.225, 19.003], heading: -3.1}
    target: {center: [11.144, 31.045], radius: 2.0}
    obstacles:
      - {center: [26.885, 31.296], radius: 1.5}
      - {center: [28.219, 30.743], radius: 1.5}
      - {center: [29.554, 30.19], radius: 1.5}
      - {center: [30.888, 29.638], radius: 1.5}
      - {center: [32.223, 29.085], radius: 1.5}
      - {center: [33.557, 28.533], radius: 1.5}
      - {center: [34.892, 27.98], radius: 1.5}
      - {center: [36.226, 27.427], radius: 1.5}
      - {center: [37.561, 26.875], radius: 1.5}
      - {center: [21.528, 18.361], radius: 1.5}
      - {center: [22.863, 17.808], radius: 1.5}
      - {center: [24.198, 17.255], radius: 1.5}
      - {center: [25.532, 16.703], radius: 1.5}
      - {center: [26.867, 16.15], radius: 1.5}
      - {center: [28.201, 15.598], radius: 1.5}
      - {center: [29.536, 15.045], radius: 1.5}
      - {center: [30.87, 14.492], radius: 1.5}
      - {center: [32.205, 13.94], radius: 1.5}
      - {center: [25.55, 31.848], radius: 1.5}
      - {center: [25.014, 30.555], radius: 1.5}
      - {center: [24.479, 29.261], radius: 1.5}
      - {center: [23.943, 27.968], radius: 1.5}
      - {center: [23.408, 26.674], radius: 1.5}
      - {center: [22.872, 25.381], radius: 1.5}
      - {center: [22.336, 24.087], radius: 1.5}
      - {center: [21.801, 22.794], radius: 1.5}
      - {center: [21.265, 21.5], radius: 1.5}
      - {center: [20.729, 20.207], radius: 1.5}
      - {center: [20.194, 18.913], radius: 1.5}
      - {center: [41.041, 27.438], radius: 2.5, velocity: [-0.268, -0.647]}
    oracle: {waypoints: [[40.225, 19.003], [43.0, 19.625], [44.25, 21.0], [46.5, 26.625], [46.375, 28.875], [45.125, 31.125], [42.875, 32.625], [25.875, 36.375], [24.125, 36.125], [11.144, 31.045]], planned_length: 51.408, driven_length: 51.1907, optimal_time: 17.0636, step_limit: 103, oracle_steps: 63, min_clearance: 2.684, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.7855, average_visibility: 6.5589, dispersion: 2.0773, characteristic_dimension: 8.4701, tortuosity: 1.6333, trap_depth: 13.588, score: 0.4966}
  - name: cup_mover-hard-028
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 106
    start: {position: [36.793, 34.87], heading: -1.999}
    target: {center: [12.931, 14.2], radius: 2.0}
    obstacles:
      - {center: [20.433, 28.708], radius: 1.5}
      - {center: [21.525, 29.653], radius: 1.5}
      - {center: [22.617, 30.599], radius: 1.5}
      - {center: [23.709, 31.545], radius: 1.5}
      - {center: [24.801, 32.491], radius: 1.5}
      - {center: [25.892, 33.436], radius: 1.5}
      - {center: [26.984, 34.382], radius: 1.5}
      - {center: [28.076, 35.328], radius: 1.5}
      - {center: [29.168, 36.274], radius: 1.5}
      - {center: [29.6, 18.126], radius: 1.5}
      - {center: [30.692, 19.072], radius: 1.5}
      - {center: [31.784, 20.017], radius: 1.5}
      - {center: [32.875, 20.963], radius: 1.5}
      - {center: [33.967, 21.909], radius: 1.5}
      - {center: [35.059, 22.855], radius: 1.5}
      - {center: [36.151, 23.8], radius: 1.5}
      - {center: [37.242, 24.746], radius: 1.5}
      - {center: [38.334, 25.692], radius: 1.5}
      - {center: [19.342, 27.762], radius: 1.5}
      - {center: [20.258, 26.704], radius: 1.5}
      - {center: [21.175, 25.646], radius: 1.5}
      - {center: [22.092, 24.587], radius: 1.5}
      - {center: [23.008, 23.529], radius: 1.5}
      - {center: [23.925, 22.471], radius: 1.5}
      - {center: [24.842, 21.413], radius: 1.5}
      - {center: [25.758, 20.355], radius: 1.5}
      - {center: [26.675, 19.296], radius: 1.5}
      - {center: [27.592, 18.238], radius: 1.5}
      - {center: [28.508, 17.18], radius: 1.5}
      - {center: [29.7, 40.241], radius: 2.5, velocity: [0.458, -0.529]}
    oracle: {waypoints: [[36.793, 34.87], [40.375, 35.625], [42.5, 34.5], [44.5, 32.25], [45.5, 29.625], [45.125, 26.75], [42.25, 22.5], [31.125, 12.875], [29.375, 12.25], [12.931, 14.2]], planned_length: 53.0432, driven_length: 52.6634, optimal_time: 17.5545, step_limit: 106, oracle_steps: 63, min_clearance: 3.3515, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2942, average_visibility: 6.6324, dispersion: 1.8692, characteristic_dimension: 10.1695, tortuosity: 1.6802, trap_depth: 13.8416, score: 0.4522}
  - name: cup_mover-hard-029
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [34.44, 12.793], heading: 2.026}
    target: {center: [13.75, 37.976], radius: 2.0}
    obstacles:
      - {center: [27.135, 32.117], radius: 1.5}
      - {center: [28.052, 31.001], radius: 1.5}
      - {center: [28.969, 29.885], radius: 1.5}
      - {center: [29.886, 28.769], radius: 1.5}
      - {center: [30.803, 27.653], radius: 1.5}
      - {center: [31.72, 26.537], radius: 1.5}
      - {center: [32.637, 25.421], radius: 1.5}
      - {center: [33.554, 24.305], radius: 1.5}
      - {center: [34.471, 23.189], radius: 1.5}
      - {center: [16.318, 23.23], radius: 1.5}
      - {center: [17.235, 22.114], radius: 1.5}
      - {center: [18.152, 20.998], radius: 1.5}
      - {center: [19.069, 19.882], radius: 1.5}
      - {center: [19.986, 18.766], radius: 1.5}
      - {center: [20.903, 17.65], radius: 1.5}
      - {center: [21.82, 16.534], radius: 1.5}
      - {center: [22.737, 15.418], radius: 1.5}
      - {center: [23.654, 14.301], radius: 1.5}
      - {center: [26.218, 33.233], radius: 1.5}
      - {center: [25.137, 32.345], radius: 1.5}
      - {center: [24.055, 31.456], radius: 1.5}
      - {center: [22.973, 30.567], radius: 1.5}
      - {center: [21.891, 29.679], radius: 1.5}
      - {center: [20.81, 28.79], radius: 1.5}
      - {center: [19.728, 27.901], radius: 1.5}
      - {center: [18.646, 27.012], radius: 1.5}
      - {center: [17.565, 26.124], radius: 1.5}
      - {center: [16.483, 25.235], radius: 1.5}
      - {center: [15.401, 24.346], radius: 1.5}
      - {center: [24.522, 11.132], radius: 2.5, velocity: [0.541, 0.444]}
    oracle: {waypoints: [[34.44, 12.793], [39.5, 22.625], [39.25, 24.75], [37.0, 28.0], [29.25, 37.25], [25.125, 38.125], [13.75, 37.976]], planned_length: 44.8104, driven_length: 44.3285, optimal_time: 14.7762, step_limit: 89, oracle_steps: 50, min_clearance: 3.2679, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0588, average_visibility: 6.5965, dispersion: 1.6133, characteristic_dimension: 10.1137, tortuosity: 1.3749, trap_depth: 14.0069, score: 0.4336}
  - name: cup_mover-hard-030
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 103
    start: {position: [19.48, 40.276], heading: -1.754}
    target: {center: [27.592, 9.764], radius: 2.0}
    obstacles:
      - {center: [16.366, 21.875], radius: 1.5}
      - {center: [15.995, 23.271], radius: 1.5}
      - {center: [15.624, 24.667], radius: 1.5}
      - {center: [15.253, 26.063], radius: 1.5}
      - {center: [14.882, 27.459], radius: 1.5}
      - {center: [14.511, 28.855], radius: 1.5}
      - {center: [14.14, 30.251], radius: 1.5}
      - {center: [13.769, 31.646], radius: 1.5}
      - {center: [13.398, 33.042], radius: 1.5}
      - {center: [29.897, 25.472], radius: 1.5}
      - {center: [29.525, 26.868], radius: 1.5}
      - {center: [29.154, 28.264], radius: 1.5}
      - {center: [28.783, 29.66], radius: 1.5}
      - {center: [28.412, 31.056], radius: 1.5}
      - {center: [28.041, 32.452], radius: 1.5}
      - {center: [27.67, 33.848], radius: 1.5}
      - {center: [27.299, 35.244], radius: 1.5}
      - {center: [26.928, 36.639], radius: 1.5}
      - {center: [16.738, 20.479], radius: 1.5}
      - {center: [18.091, 20.839], radius: 1.5}
      - {center: [19.444, 21.198], radius: 1.5}
      - {center: [20.797, 21.558], radius: 1.5}
      - {center: [22.15, 21.918], radius: 1.5}
      - {center: [23.503, 22.277], radius: 1.5}
      - {center: [24.856, 22.637], radius: 1.5}
      - {center: [26.209, 22.997], radius: 1.5}
      - {center: [27.562, 23.356], radius: 1.5}
      - {center: [28.915, 23.716], radius: 1.5}
      - {center: [30.268, 24.076], radius: 1.5}
      - {center: [29.6, 40.454], radius: 2.5, velocity: [-0.677, -0.18]}
    oracle: {waypoints: [[19.48, 40.276], [16.25, 42.5], [13.375, 42.375], [10.75, 40.75], [9.375, 38.5], [8.375, 33.375], [8.625, 31.5], [12.375, 18.0], [22.125, 9.875], [27.592, 9.764]], planned_length: 51.8077, driven_length: 51.0298, optimal_time: 17.0099, step_limit: 103, oracle_steps: 62, min_clearance: 3.1678, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.1978, average_visibility: 6.6914, dispersion: 1.311, characteristic_dimension: 10.2107, tortuosity: 1.6409, trap_depth: 13.7133, score: 0.4391}
  - name: cup_mover-hard-031
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [30.666, 10.063], heading: 2.023}
    target: {center: [15.335, 39.931], radius: 2.0}
    obstacles:
      - {center: [28.922, 30.712], radius: 1.5}
      - {center: [29.582, 29.427], radius: 1.5}
      - {center: [30.241, 28.142], radius: 1.5}
      - {center: [30.901, 26.857], radius: 1.5}
      - {center: [31.561, 25.572], radius: 1.5}
      - {center: [32.22, 24.287], radius: 1.5}
      - {center: [32.88, 23.002], radius: 1.5}
      - {center: [33.539, 21.717], radius: 1.5}
      - {center: [34.199, 20.431], radius: 1.5}
      - {center: [16.467, 24.318], radius: 1.5}
      - {center: [17.127, 23.033], radius: 1.5}
      - {center: [17.786, 21.748], radius: 1.5}
      - {center: [18.446, 20.463], radius: 1.5}
      - {center: [19.106, 19.178], radius: 1.5}
      - {center: [19.765, 17.893], radius: 1.5}
      - {center: [20.425, 16.608], radius: 1.5}
      - {center: [21.085, 15.323], radius: 1.5}
      - {center: [21.744, 14.038], radius: 1.5}
      - {center: [28.262, 31.997], radius: 1.5}
      - {center: [27.017, 31.357], radius: 1.5}
      - {center: [25.771, 30.718], radius: 1.5}
      - {center: [24.526, 30.079], radius: 1.5}
      - {center: [23.28, 29.439], radius: 1.5}
      - {center: [22.035, 28.8], radius: 1.5}
      - {center: [20.789, 28.161], radius: 1.5}
      - {center: [19.544, 27.521], radius: 1.5}
      - {center: [18.298, 26.882], radius: 1.5}
      - {center: [17.053, 26.243], radius: 1.5}
      - {center: [15.808, 25.603], radius: 1.5}
      - {center: [35.913, 17.939], radius: 2.5, velocity: [-0.623, -0.32]}
    oracle: {waypoints: [[30.666, 10.063], [20.75, 9.125], [18.625, 10.125], [15.25, 15.625], [10.875, 24.75], [11.375, 28.0], [15.335, 39.931]], planned_length: 44.7406, driven_length: 43.5788, optimal_time: 14.5263, step_limit: 88, oracle_steps: 50, min_clearance: 3.3408, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.205, average_visibility: 6.6021, dispersion: 1.6556, characteristic_dimension: 10.2454, tortuosity: 1.3326, trap_depth: 13.7823, score: 0.4241}
  - name: cup_mover-hard-032
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 90
    start: {position: [30.271, 7.335], heading: 2.092}
    target: {center: [27.842, 40.551], radius: 2.0}
    obstacles:
      - {center: [35.366, 26.793], radius: 1.5}
      - {center: [35.471, 25.352], radius: 1.5}
      - {center: [35.577, 23.912], radius: 1.5}
      - {center: [35.682, 22.471], radius: 1.5}
      - {center: [35.787, 21.031], radius: 1.5}
      - {center: [35.893, 19.59], radius: 1.5}
      - {center: [35.998, 18.15], radius: 1.5}
      - {center: [36.103, 16.709], radius: 1.5}
      - {center: [36.209, 15.268], radius: 1.5}
      - {center: [21.403, 25.772], radius: 1.5}
      - {center: [21.509, 24.331], radius: 1.5}
      - {center: [21.614, 22.891], radius: 1.5}
      - {center: [21.719, 21.45], radius: 1.5}
      - {center: [21.825, 20.009], radius: 1.5}
      - {center: [21.93, 18.569], radius: 1.5}
      - {center: [22.035, 17.128], radius: 1.5}
      - {center: [22.141, 15.688], radius: 1.5}
      - {center: [22.246, 14.247], radius: 1.5}
      - {center: [35.261, 28.234], radius: 1.5}
      - {center: [33.864, 28.132], radius: 1.5}
      - {center: [32.468, 28.029], radius: 1.5}
      - {center: [31.072, 27.927], radius: 1.5}
      - {center: [29.675, 27.825], radius: 1.5}
      - {center: [28.279, 27.723], radius: 1.5}
      - {center: [26.883, 27.621], radius: 1.5}
      - {center: [25.487, 27.519], radius: 1.5}
      - {center: [24.09, 27.417], radius: 1.5}
      - {center: [22.694, 27.315], radius: 1.5}
      - {center: [21.298, 27.212], radius: 1.5}
      - {center: [38.657, 12.439], radius: 2.5, velocity: [-0.698, -0.051]}
    oracle: {waypoints: [[30.271, 7.335], [39.5, 11.5], [40.625, 12.875], [41.25, 15.375], [40.125, 29.5], [39.25, 31.25], [27.842, 40.551]], planned_length: 45.3242, driven_length: 44.6678, optimal_time: 14.8893, step_limit: 90, oracle_steps: 76, min_clearance: 1.8786, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0717, average_visibility: 6.5566, dispersion: 1.8798, characteristic_dimension: 9.0726, tortuosity: 1.3609, trap_depth: 13.9007, score: 0.4846}
  - name: cup_mover-hard-033
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [39.652, 19.669], heading: 2.599}
    target: {center: [11.11, 34.282], radius: 2.0}
    obstacles:
      - {center: [26.11, 35.37], radius: 1.5}
      - {center: [27.396, 34.712], radius: 1.5}
      - {center: [28.682, 34.054], radius: 1.5}
      - {center: [29.967, 33.396], radius: 1.5}
      - {center: [31.253, 32.737], radius: 1.5}
      - {center: [32.539, 32.079], radius: 1.5}
      - {center: [33.825, 31.421], radius: 1.5}
      - {center: [35.11, 30.762], radius: 1.5}
      - {center: [36.396, 30.104], radius: 1.5}
      - {center: [19.73, 22.909], radius: 1.5}
      - {center: [21.016, 22.25], radius: 1.5}
      - {center: [22.302, 21.592], radius: 1.5}
      - {center: [23.587, 20.934], radius: 1.5}
      - {center: [24.873, 20.276], radius: 1.5}
      - {center: [26.159, 19.617], radius: 1.5}
      - {center: [27.444, 18.959], radius: 1.5}
      - {center: [28.73, 18.301], radius: 1.5}
      - {center: [30.016, 17.642], radius: 1.5}
      - {center: [24.824, 36.029], radius: 1.5}
      - {center: [24.186, 34.782], radius: 1.5}
      - {center: [23.548, 33.536], radius: 1.5}
      - {center: [22.91, 32.29], radius: 1.5}
      - {center: [22.272, 31.044], radius: 1.5}
      - {center: [21.634, 29.798], radius: 1.5}
      - {center: [20.996, 28.552], radius: 1.5}
      - {center: [20.358, 27.305], radius: 1.5}
      - {center: [19.72, 26.059], radius: 1.5}
      - {center: [19.082, 24.813], radius: 1.5}
      - {center: [18.444, 23.567], radius: 1.5}
      - {center: [31.432, 13.825], radius: 2.5, velocity: [0.319, 0.623]}
    oracle: {waypoints: [[39.652, 19.669], [32.25, 13.125], [30.375, 12.625], [28.5, 12.875], [15.5, 19.5], [11.125, 26.125], [11.11, 34.282]], planned_length: 44.3991, driven_length: 43.034, optimal_time: 14.3447, step_limit: 87, oracle_steps: 74, min_clearance: 1.6964, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1435, average_visibility: 6.5627, dispersion: 1.8994, characteristic_dimension: 9.1568, tortuosity: 1.3846, trap_depth: 13.3124, score: 0.4835}
  - name: cup_mover-hard-034
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 104
    start: {position: [31.873, 12.806], heading: 2.365}
    target: {center: [14.681, 38.097], radius: 2.0}
    obstacles:
      - {center: [29.55, 30.852], radius: 1.5}
      - {center: [30.362, 29.657], radius: 1.5}
      - {center: [31.174, 28.463], radius: 1.5}
      - {center: [31.986, 27.268], radius: 1.5}
      - {center: [32.798, 26.073], radius: 1.5}
      - {center: [33.61, 24.879], radius: 1.5}
      - {center: [34.422, 23.684], radius: 1.5}
      - {center: [35.234, 22.49], radius: 1.5}
      - {center: [36.046, 21.295], radius: 1.5}
      - {center: [17.972, 22.981], radius: 1.5}
      - {center: [18.784, 21.787], radius: 1.5}
      - {center: [19.596, 20.592], radius: 1.5}
      - {center: [20.408, 19.398], radius: 1.5}
      - {center: [21.22, 18.203], radius: 1.5}
      - {center: [22.032, 17.008], radius: 1.5}
      - {center: [22.844, 15.814], radius: 1.5}
      - {center: [23.656, 14.619], radius: 1.5}
      - {center: [24.468, 13.425], radius: 1.5}
      - {center: [28.738, 32.046], radius: 1.5}
      - {center: [27.58, 31.259], radius: 1.5}
      - {center: [26.422, 30.472], radius: 1.5}
      - {center: [25.265, 29.685], radius: 1.5}
      - {center: [24.107, 28.898], radius: 1.5}
      - {center: [22.949, 28.111], radius: 1.5}
      - {center: [21.791, 27.324], radius: 1.5}
      - {center: [20.633, 26.537], radius: 1.5}
      - {center: [19.475, 25.75], radius: 1.5}
      - {center: [18.318, 24.963], radius: 1.5}
      - {center: [17.16, 24.176], radius: 1.5}
      - {center: [24.634, 9.91], radius: 2.5, velocity: [0.579, 0.394]}
    oracle: {waypoints: [[31.873, 12.806], [32.375, 9.25], [31.25, 7.375], [29.75, 6.125], [26.75, 4.25], [24.875, 3.875], [23.0, 4.125], [20.5, 5.5], [14.625, 16.125], [12.125, 23.875], [12.375, 25.75], [14.681, 38.097]], planned_length: 52.6615, driven_length: 51.8579, optimal_time: 17.286, step_limit: 104, oracle_steps: 63, min_clearance: 2.4166, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.7434, average_visibility: 6.6782, dispersion: 1.9057, characteristic_dimension: 9.786, tortuosity: 1.722, trap_depth: 13.6614, score: 0.4767}
  - name: cup_mover-hard-035
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 90
    start: {position: [32.091, 7.994], heading: 1.879}
    target: {center: [33.255, 39.795], radius: 2.0}
    obstacles:
      - {center: [39.711, 25.724], radius: 1.5}
      - {center: [39.658, 24.28], radius: 1.5}
      - {center: [39.605, 22.837], radius: 1.5}
      - {center: [39.552, 21.393], radius: 1.5}
      - {center: [39.499, 19.95], radius: 1.5}
      - {center: [39.447, 18.506], radius: 1.5}
      - {center: [39.394, 17.063], radius: 1.5}
      - {center: [39.341, 15.619], radius: 1.5}
      - {center: [39.288, 14.176], radius: 1.5}
      - {center: [25.72, 26.236], radius: 1.5}
      - {center: [25.667, 24.792], radius: 1.5}
      - {center: [25.614, 23.349], radius: 1.5}
      - {center: [25.562, 21.905], radius: 1.5}
      - {center: [25.509, 20.462], radius: 1.5}
      - {center: [25.456, 19.018], radius: 1.5}
      - {center: [25.403, 17.575], radius: 1.5}
      - {center: [25.35, 16.131], radius: 1.5}
      - {center: [25.298, 14.688], radius: 1.5}
      - {center: [39.764, 27.167], radius: 1.5}
      - {center: [38.365, 27.218], radius: 1.5}
      - {center: [36.965, 27.269], radius: 1.5}
      - {center: [35.566, 27.321], radius: 1.5}
      - {center: [34.167, 27.372], radius: 1.5}
      - {center: [32.768, 27.423], radius: 1.5}
      - {center: [31.369, 27.474], radius: 1.5}
      - {center: [29.97, 27.525], radius: 1.5}
      - {center: [28.571, 27.577], radius: 1.5}
      - {center: [27.172, 27.628], radius: 1.5}
      - {center: [25.773, 27.679], radius: 1.5}
      - {center: [25.07, 11.694], radius: 2.5, velocity: [0.7, -0.026]}
    oracle: {waypoints: [[32.091, 7.994], [41.875, 9.875], [44.0, 12.5], [44.375, 14.375], [44.625, 28.375], [43.5, 30.5], [33.255, 39.795]], planned_length: 45.4925, driven_length: 44.5755, optimal_time: 14.8585, step_limit: 90, oracle_steps: 52, min_clearance: 3.2124, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2121, average_visibility: 6.5026, dispersion: 2.7978, characteristic_dimension: 8.7369, tortuosity: 1.4296, trap_depth: 14.0612, score: 0.4814}
  - name: cup_mover-hard-036
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [12.206, 36.293], heading: -0.411}
    target: {center: [36.038, 16.43], radius: 2.0}
    obstacles:
      - {center: [20.719, 20.569], radius: 1.5}
      - {center: [19.609, 21.494], radius: 1.5}
      - {center: [18.5, 22.419], radius: 1.5}
      - {center: [17.39, 23.343], radius: 1.5}
      - {center: [16.28, 24.268], radius: 1.5}
      - {center: [15.171, 25.193], radius: 1.5}
      - {center: [14.061, 26.118], radius: 1.5}
      - {center: [12.952, 27.042], radius: 1.5}
      - {center: [11.842, 27.967], radius: 1.5}
      - {center: [29.682, 31.324], radius: 1.5}
      - {center: [28.572, 32.248], radius: 1.5}
      - {center: [27.463, 33.173], radius: 1.5}
      - {center: [26.353, 34.098], radius: 1.5}
      - {center: [25.244, 35.023], radius: 1.5}
      - {center: [24.134, 35.948], radius: 1.5}
      - {center: [23.024, 36.872], radius: 1.5}
      - {center: [21.915, 37.797], radius: 1.5}
      - {center: [20.805, 38.722], radius: 1.5}
      - {center: [21.828, 19.644], radius: 1.5}
      - {center: [22.725, 20.72], radius: 1.5}
      - {center: [23.621, 21.795], radius: 1.5}
      - {center: [24.517, 22.871], radius: 1.5}
      - {center: [25.414, 23.946], radius: 1.5}
      - {center: [26.31, 25.022], radius: 1.5}
      - {center: [27.206, 26.097], radius: 1.5}
      - {center: [28.103, 27.172], radius: 1.5}
      - {center: [28.999, 28.248], radius: 1.5}
      - {center: [29.895, 29.323], radius: 1.5}
      - {center: [30.792, 30.399], radius: 1.5}
      - {center: [8.162, 28.238], radius: 2.5, velocity: [0.448, 0.538]}
    oracle: {waypoints: [[12.206, 36.293], [11.0, 39.5], [11.625, 41.625], [14.0, 44.5], [16.875, 45.75], [20.0, 45.375], [26.25, 40.75], [35.0, 33.125], [36.125, 25.375], [36.038, 16.43]], planned_length: 51.8108, driven_length: 50.5449, optimal_time: 16.8483, step_limit: 102, oracle_steps: 62, min_clearance: 3.2395, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.056, average_visibility: 6.6111, dispersion: 1.9139, characteristic_dimension: 9.7783, tortuosity: 1.67, trap_depth: 13.9266, score: 0.4661}
  - name: cup_mover-hard-037
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 102
    start: {position: [17.06, 11.898], heading: 0.756}
    target: {center: [31.353, 38.896], radius: 2.0}
    obstacles:
      - {center: [30.419, 24.952], radius: 1.5}
      - {center: [29.743, 23.675], radius: 1.5}
      - {center: [29.067, 22.399], radius: 1.5}
      - {center: [28.392, 21.122], radius: 1.5}
      - {center: [27.716, 19.845], radius: 1.5}
      - {center: [27.04, 18.569], radius: 1.5}
      - {center: [26.364, 17.292], radius: 1.5}
      - {center: [25.688, 16.016], radius: 1.5}
      - {center: [25.012, 14.739], radius: 1.5}
      - {center: [18.046, 31.502], radius: 1.5}
      - {center: [17.37, 30.226], radius: 1.5}
      - {center: [16.694, 28.949], radius: 1.5}
      - {center: [16.019, 27.672], radius: 1.5}
      - {center: [15.343, 26.396], radius: 1.5}
      - {center: [14.667, 25.119], radius: 1.5}
      - {center: [13.991, 23.843], radius: 1.5}
      - {center: [13.315, 22.566], radius: 1.5}
      - {center: [12.639, 21.29], radius: 1.5}
      - {center: [31.095, 26.228], radius: 1.5}
      - {center: [29.858, 26.883], radius: 1.5}
      - {center: [28.62, 27.538], radius: 1.5}
      - {center: [27.383, 28.193], radius: 1.5}
      - {center: [26.146, 28.849], radius: 1.5}
      - {center: [24.908, 29.504], radius: 1.5}
      - {center: [23.671, 30.159], radius: 1.5}
      - {center: [22.434, 30.814], radius: 1.5}
      - {center: [21.197, 31.469], radius: 1.5}
      - {center: [19.959, 32.124], radius: 1.5}
      - {center: [18.722, 32.779], radius: 1.5}
      - {center: [27.135, 10.221], radius: 2.5, velocity: [-0.619, 0.328]}
    oracle: {waypoints: [[17.06, 11.898], [15.125, 10.625], [13.375, 10.875], [10.5, 12.25], [8.75, 14.125], [7.875, 16.625], [7.625, 21.375], [7.875, 22.875], [14.5, 35.5], [19.375, 38.875], [31.353, 38.896]], planned_length: 50.9266, driven_length: 50.5372, optimal_time: 16.8457, step_limit: 102, oracle_steps: 63, min_clearance: 3.2023, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.1404, average_visibility: 6.6802, dispersion: 1.5122, characteristic_dimension: 10.194, tortuosity: 1.6671, trap_depth: 13.6526, score: 0.4471}
  - name: cup_mover-hard-038
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 86
    start: {position: [7.645, 19.93], heading: -0.047}
    target: {center: [39.809, 24.737], radius: 2.0}
    obstacles:
      - {center: [28.087, 14.966], radius: 1.5}
      - {center: [26.658, 14.753], radius: 1.5}
      - {center: [25.23, 14.539], radius: 1.5}
      - {center: [23.801, 14.326], radius: 1.5}
      - {center: [22.373, 14.112], radius: 1.5}
      - {center: [20.944, 13.899], radius: 1.5}
      - {center: [19.516, 13.685], radius: 1.5}
      - {center: [18.087, 13.472], radius: 1.5}
      - {center: [16.658, 13.258], radius: 1.5}
      - {center: [26.018, 28.813], radius: 1.5}
      - {center: [24.589, 28.599], radius: 1.5}
      - {center: [23.16, 28.386], radius: 1.5}
      - {center: [21.732, 28.172], radius: 1.5}
      - {center: [20.303, 27.959], radius: 1.5}
      - {center: [18.875, 27.745], radius: 1.5}
      - {center: [17.446, 27.532], radius: 1.5}
      - {center: [16.018, 27.318], radius: 1.5}
      - {center: [14.589, 27.105], radius: 1.5}
      - {center: [29.516, 15.18], radius: 1.5}
      - {center: [29.309, 16.565], radius: 1.5}
      - {center: [29.102, 17.949], radius: 1.5}
      - {center: [28.895, 19.334], radius: 1.5}
      - {center: [28.688, 20.718], radius: 1.5}
      - {center: [28.481, 22.103], radius: 1.5}
      - {center: [28.274, 23.488], radius: 1.5}
      - {center: [28.067, 24.872], radius: 1.5}
      - {center: [27.86, 26.257], radius: 1.5}
      - {center: [27.653, 27.642], radius: 1.5}
      - {center: [27.446, 29.026], radius: 1.5}
      - {center: [11.062, 30.411], radius: 2.5, velocity: [0.103, -0.692]}
    oracle: {waypoints: [[7.645, 19.93], [10.5, 30.0], [11.75, 31.25], [14.625, 32.125], [28.0, 34.0], [30.125, 33.25], [39.809, 24.737]], planned_length: 43.893, driven_length: 42.5112, optimal_time: 14.1704, step_limit: 86, oracle_steps: 75, min_clearance: 1.9165, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2465, average_visibility: 6.532, dispersion: 1.9887, characteristic_dimension: 9.2618, tortuosity: 1.3497, trap_depth: 13.6217, score: 0.4783}
  - name: cup_mover-hard-039
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 88
    start: {position: [13.293, 12.731], heading: 1.11}
    target: {center: [35.969, 37.201], radius: 2.0}
    obstacles:
      - {center: [30.706, 22.548], radius: 1.5}
      - {center: [29.724, 21.489], radius: 1.5}
      - {center: [28.742, 20.429], radius: 1.5}
      - {center: [27.76, 19.37], radius: 1.5}
      - {center: [26.778, 18.31], radius: 1.5}
      - {center: [25.797, 17.251], radius: 1.5}
      - {center: [24.815, 16.191], radius: 1.5}
      - {center: [23.833, 15.132], radius: 1.5}
      - {center: [22.851, 14.072], radius: 1.5}
      - {center: [20.437, 32.064], radius: 1.5}
      - {center: [19.455, 31.005], radius: 1.5}
      - {center: [18.473, 29.945], radius: 1.5}
      - {center: [17.491, 28.886], radius: 1.5}
      - {center: [16.51, 27.826], radius: 1.5}
      - {center: [15.528, 26.767], radius: 1.5}
      - {center: [14.546, 25.707], radius: 1.5}
      - {center: [13.564, 24.648], radius: 1.5}
      - {center: [12.582, 23.588], radius: 1.5}
      - {center: [31.687, 23.608], radius: 1.5}
      - {center: [30.661, 24.559], radius: 1.5}
      - {center: [29.634, 25.511], radius: 1.5}
      - {center: [28.607, 26.462], radius: 1.5}
      - {center: [27.58, 27.414], radius: 1.5}
      - {center: [26.553, 28.366], radius: 1.5}
      - {center: [25.526, 29.317], radius: 1.5}
      - {center: [24.499, 30.269], radius: 1.5}
      - {center: [23.472, 31.22], radius: 1.5}
      - {center: [22.445, 32.172], radius: 1.5}
      - {center: [21.419, 33.124], radius: 1.5}
      - {center: [11.262, 20.722], radius: 2.5, velocity: [0.513, -0.476]}
    oracle: {waypoints: [[13.293, 12.731], [22.875, 9.0], [25.375, 9.75], [36.375, 21.75], [35.969, 37.201]], planned_length: 44.628, driven_length: 43.5046, optimal_time: 14.5015, step_limit: 88, oracle_steps: 51, min_clearance: 2.9943, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1376, average_visibility: 6.5595, dispersion: 1.8667, characteristic_dimension: 10.1417, tortuosity: 1.3377, trap_depth: 13.9338, score: 0.4336}
  - name: cup_mover-hard-040
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [15.792, 12.334], heading: 1.026}
    target: {center: [31.459, 39.202], radius: 2.0}
    obstacles:
      - {center: [31.564, 25.203], radius: 1.5}
      - {center: [30.837, 23.956], radius: 1.5}
      - {center: [30.109, 22.708], radius: 1.5}
      - {center: [29.381, 21.46], radius: 1.5}
      - {center: [28.654, 20.212], radius: 1.5}
      - {center: [27.926, 18.964], radius: 1.5}
      - {center: [27.199, 17.717], radius: 1.5}
      - {center: [26.471, 16.469], radius: 1.5}
      - {center: [25.743, 15.221], radius: 1.5}
      - {center: [19.47, 32.256], radius: 1.5}
      - {center: [18.743, 31.008], radius: 1.5}
      - {center: [18.015, 29.76], radius: 1.5}
      - {center: [17.287, 28.512], radius: 1.5}
      - {center: [16.56, 27.264], radius: 1.5}
      - {center: [15.832, 26.017], radius: 1.5}
      - {center: [15.105, 24.769], radius: 1.5}
      - {center: [14.377, 23.521], radius: 1.5}
      - {center: [13.649, 22.273], radius: 1.5}
      - {center: [32.292, 26.451], radius: 1.5}
      - {center: [31.083, 27.156], radius: 1.5}
      - {center: [29.873, 27.862], radius: 1.5}
      - {center: [28.664, 28.567], radius: 1.5}
      - {center: [27.454, 29.272], radius: 1.5}
      - {center: [26.245, 29.977], radius: 1.5}
      - {center: [25.035, 30.683], radius: 1.5}
      - {center: [23.826, 31.388], radius: 1.5}
      - {center: [22.617, 32.093], radius: 1.5}
      - {center: [21.407, 32.798], radius: 1.5}
      - {center: [20.198, 33.503], radius: 1.5}
      - {center: [12.681, 19.365], radius: 2.5, velocity: [0.605, -0.353]}
    oracle: {waypoints: [[15.792, 12.334], [9.125, 20.125], [8.625, 21.875], [8.75, 23.375], [16.0, 36.25], [20.125, 39.125], [31.459, 39.202]], planned_length: 44.7177, driven_length: 44.0321, optimal_time: 14.6774, step_limit: 89, oracle_steps: 68, min_clearance: 2.0011, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0093, average_visibility: 6.5357, dispersion: 2.0, characteristic_dimension: 9.0171, tortuosity: 1.4378, trap_depth: 13.4882, score: 0.4969}
  - name: cup_mover-hard-041
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 91
    start: {position: [33.199, 40.042], heading: -1.612}
    target: {center: [21.514, 9.818], radius: 2.0}
    obstacles:
      - {center: [19.894, 26.419], radius: 1.5}
      - {center: [20.415, 27.766], radius: 1.5}
      - {center: [20.935, 29.113], radius: 1.5}
      - {center: [21.456, 30.46], radius: 1.5}
      - {center: [21.977, 31.808], radius: 1.5}
      - {center: [22.498, 33.155], radius: 1.5}
      - {center: [23.019, 34.502], radius: 1.5}
      - {center: [23.54, 35.849], radius: 1.5}
      - {center: [24.061, 37.197], radius: 1.5}
      - {center: [32.952, 21.37], radius: 1.5}
      - {center: [33.473, 22.717], radius: 1.5}
      - {center: [33.993, 24.065], radius: 1.5}
      - {center: [34.514, 25.412], radius: 1.5}
      - {center: [35.035, 26.759], radius: 1.5}
      - {center: [35.556, 28.106], radius: 1.5}
      - {center: [36.077, 29.454], radius: 1.5}
      - {center: [36.598, 30.801], radius: 1.5}
      - {center: [37.119, 32.148], radius: 1.5}
      - {center: [19.373, 25.071], radius: 1.5}
      - {center: [20.679, 24.567], radius: 1.5}
      - {center: [21.984, 24.062], radius: 1.5}
      - {center: [23.29, 23.557], radius: 1.5}
      - {center: [24.596, 23.052], radius: 1.5}
      - {center: [25.902, 22.547], radius: 1.5}
      - {center: [27.208, 22.042], radius: 1.5}
      - {center: [28.513, 21.537], radius: 1.5}
      - {center: [29.819, 21.033], radius: 1.5}
      - {center: [31.125, 20.528], radius: 1.5}
      - {center: [32.431, 20.023], radius: 1.5}
      - {center: [22.953, 40.841], radius: 2.5, velocity: [0.653, -0.252]}
    oracle: {waypoints: [[33.199, 40.042], [40.5, 35.875], [41.625, 34.375], [42.125, 32.625], [41.875, 30.5], [36.625, 17.25], [25.875, 9.875], [21.514, 9.818]], planned_length: 45.8913, driven_length: 45.3631, optimal_time: 15.121, step_limit: 91, oracle_steps: 52, min_clearance: 3.2051, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1594, average_visibility: 6.618, dispersion: 1.6108, characteristic_dimension: 10.218, tortuosity: 1.4162, trap_depth: 13.4835, score: 0.432}
  - name: cup_mover-hard-042
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [21.648, 8.514], heading: 0.904}
    target: {center: [31.539, 38.35], radius: 2.0}
    obstacles:
      - {center: [33.698, 24.109], radius: 1.5}
      - {center: [33.244, 22.738], radius: 1.5}
      - {center: [32.789, 21.367], radius: 1.5}
      - {center: [32.335, 19.996], radius: 1.5}
      - {center: [31.88, 18.625], radius: 1.5}
      - {center: [31.426, 17.254], radius: 1.5}
      - {center: [30.971, 15.883], radius: 1.5}
      - {center: [30.516, 14.512], radius: 1.5}
      - {center: [30.062, 13.14], radius: 1.5}
      - {center: [20.409, 28.514], radius: 1.5}
      - {center: [19.955, 27.143], radius: 1.5}
      - {center: [19.5, 25.772], radius: 1.5}
      - {center: [19.046, 24.401], radius: 1.5}
      - {center: [18.591, 23.03], radius: 1.5}
      - {center: [18.137, 21.659], radius: 1.5}
      - {center: [17.682, 20.288], radius: 1.5}
      - {center: [17.228, 18.917], radius: 1.5}
      - {center: [16.773, 17.546], radius: 1.5}
      - {center: [34.153, 25.48], radius: 1.5}
      - {center: [32.824, 25.921], radius: 1.5}
      - {center: [31.495, 26.361], radius: 1.5}
      - {center: [30.166, 26.802], radius: 1.5}
      - {center: [28.837, 27.242], radius: 1.5}
      - {center: [27.508, 27.683], radius: 1.5}
      - {center: [26.179, 28.123], radius: 1.5}
      - {center: [24.851, 28.564], radius: 1.5}
      - {center: [23.522, 29.004], radius: 1.5}
      - {center: [22.193, 29.445], radius: 1.5}
      - {center: [20.864, 29.885], radius: 1.5}
      - {center: [28.724, 10.423], radius: 2.5, velocity: [-0.664, 0.22]}
    oracle: {waypoints: [[21.648, 8.514], [32.25, 8.625], [34.625, 11.0], [39.25, 25.375], [38.625, 27.75], [31.539, 38.35]], planned_length: 44.2683, driven_length: 43.1515, optimal_time: 14.3838, step_limit: 87, oracle_steps: 67, min_clearance: 1.5376, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6043, average_visibility: 6.5161, dispersion: 1.9665, characteristic_dimension: 8.6045, tortuosity: 1.4083, trap_depth: 13.5353, score: 0.5127}
  - name: cup_mover-hard-043
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [16.549, 11.355], heading: 0.749}
    target: {center: [35.678, 38.597], radius: 2.0}
    obstacles:
      - {center: [33.96, 21.97], radius: 1.5}
      - {center: [33.13, 20.788], radius: 1.5}
      - {center: [32.3, 19.606], radius: 1.5}
      - {center: [31.47, 18.424], radius: 1.5}
      - {center: [30.64, 17.242], radius: 1.5}
      - {center: [29.81, 16.06], radius: 1.5}
      - {center: [28.979, 14.877], radius: 1.5}
      - {center: [28.149, 13.695], radius: 1.5}
      - {center: [27.319, 12.513], radius: 1.5}
      - {center: [22.503, 30.015], radius: 1.5}
      - {center: [21.672, 28.833], radius: 1.5}
      - {center: [20.842, 27.651], radius: 1.5}
      - {center: [20.012, 26.469], radius: 1.5}
      - {center: [19.182, 25.287], radius: 1.5}
      - {center: [18.352, 24.105], radius: 1.5}
      - {center: [17.522, 22.923], radius: 1.5}
      - {center: [16.692, 21.741], radius: 1.5}
      - {center: [15.862, 20.559], radius: 1.5}
      - {center: [34.79, 23.152], radius: 1.5}
      - {center: [33.644, 23.957], radius: 1.5}
      - {center: [32.499, 24.761], radius: 1.5}
      - {center: [31.353, 25.566], radius: 1.5}
      - {center: [30.207, 26.37], radius: 1.5}
      - {center: [29.061, 27.175], radius: 1.5}
      - {center: [27.916, 27.979], radius: 1.5}
      - {center: [26.77, 28.784], radius: 1.5}
      - {center: [25.624, 29.589], radius: 1.5}
      - {center: [24.478, 30.393], radius: 1.5}
      - {center: [23.333, 31.198], radius: 1.5}
      - {center: [13.711, 18.403], radius: 2.5, velocity: [0.573, -0.402]}
    oracle: {waypoints: [[16.549, 11.355], [11.0, 19.375], [10.875, 21.0], [12.0, 23.75], [20.0, 35.0], [30.125, 38.625], [35.678, 38.597]], planned_length: 44.4654, driven_length: 43.197, optimal_time: 14.399, step_limit: 87, oracle_steps: 69, min_clearance: 1.6398, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.844, average_visibility: 6.5453, dispersion: 1.8994, characteristic_dimension: 8.8876, tortuosity: 1.3358, trap_depth: 13.4932, score: 0.4927}
  - name: cup_mover-hard-044
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 105
    start: {position: [42.005, 29.044], heading: -2.85}
    target: {center: [10.276, 23.568], radius: 2.0}
    obstacles:
      - {center: [23.619, 33.524], radius: 1.5}
      - {center: [25.043, 33.769], radius: 1.5}
      - {center: [26.466, 34.015], radius: 1.5}
      - {center: [27.89, 34.261], radius: 1.5}
      - {center: [29.313, 34.506], radius: 1.5}
      - {center: [30.736, 34.752], radius: 1.5}
      - {center: [32.16, 34.997], radius: 1.5}
      - {center: [33.583, 35.243], radius: 1.5}
      - {center: [35.007, 35.489], radius: 1.5}
      - {center: [26.0, 19.728], radius: 1.5}
      - {center: [27.424, 19.973], radius: 1.5}
      - {center: [28.847, 20.219], radius: 1.5}
      - {center: [30.271, 20.464], radius: 1.5}
      - {center: [31.694, 20.71], radius: 1.5}
      - {center: [33.117, 20.956], radius: 1.5}
      - {center: [34.541, 21.201], radius: 1.5}
      - {center: [35.964, 21.447], radius: 1.5}
      - {center: [37.388, 21.693], radius: 1.5}
      - {center: [22.196, 33.278], radius: 1.5}
      - {center: [22.434, 31.898], radius: 1.5}
      - {center: [22.672, 30.519], radius: 1.5}
      - {center: [22.91, 29.139], radius: 1.5}
      - {center: [23.148, 27.759], radius: 1.5}
      - {center: [23.387, 26.38], radius: 1.5}
      - {center: [23.625, 25.0], radius: 1.5}
      - {center: [23.863, 23.621], radius: 1.5}
      - {center: [24.101, 22.241], radius: 1.5}
      - {center: [24.339, 20.861], radius: 1.5}
      - {center: [24.577, 19.482], radius: 1.5}
      - {center: [40.701, 20.133], radius: 2.5, velocity: [-0.119, 0.69]}
    oracle: {waypoints: [[42.005, 29.044], [45.0, 27.25], [46.0, 24.75], [46.625, 19.125], [45.5, 16.5], [43.625, 14.875], [41.375, 14.125], [39.0, 14.375], [23.375, 14.625], [21.375, 15.625], [10.276, 23.568]], planned_length: 53.4518, driven_length: 52.3643, optimal_time: 17.4548, step_limit: 105, oracle_steps: 63, min_clearance: 3.3428, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2915, average_visibility: 6.6049, dispersion: 2.0279, characteristic_dimension: 7.5735, tortuosity: 1.6601, trap_depth: 13.812, score: 0.4943}
  - name: cup_mover-hard-045
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 91
    start: {position: [8.148, 30.193], heading: 0.152}
    target: {center: [40.758, 23.096], radius: 2.0}
    obstacles:
      - {center: [24.985, 18.866], radius: 1.5}
      - {center: [23.574, 19.173], radius: 1.5}
      - {center: [22.162, 19.48], radius: 1.5}
      - {center: [20.751, 19.787], radius: 1.5}
      - {center: [19.339, 20.094], radius: 1.5}
      - {center: [17.928, 20.402], radius: 1.5}
      - {center: [16.517, 20.709], radius: 1.5}
      - {center: [15.105, 21.016], radius: 1.5}
      - {center: [13.694, 21.323], radius: 1.5}
      - {center: [27.962, 32.545], radius: 1.5}
      - {center: [26.551, 32.853], radius: 1.5}
      - {center: [25.139, 33.16], radius: 1.5}
      - {center: [23.728, 33.467], radius: 1.5}
      - {center: [22.317, 33.774], radius: 1.5}
      - {center: [20.905, 34.081], radius: 1.5}
      - {center: [19.494, 34.388], radius: 1.5}
      - {center: [18.082, 34.696], radius: 1.5}
      - {center: [16.671, 35.003], radius: 1.5}
      - {center: [26.396, 18.558], radius: 1.5}
      - {center: [26.694, 19.926], radius: 1.5}
      - {center: [26.992, 21.294], radius: 1.5}
      - {center: [27.29, 22.662], radius: 1.5}
      - {center: [27.587, 24.03], radius: 1.5}
      - {center: [27.885, 25.398], radius: 1.5}
      - {center: [28.183, 26.766], radius: 1.5}
      - {center: [28.48, 28.134], radius: 1.5}
      - {center: [28.778, 29.502], radius: 1.5}
      - {center: [29.076, 30.87], radius: 1.5}
      - {center: [29.374, 32.238], radius: 1.5}
      - {center: [11.029, 23.186], radius: 2.5, velocity: [0.149, 0.684]}
    oracle: {waypoints: [[8.148, 30.193], [12.875, 38.25], [14.0, 39.25], [16.375, 40.0], [31.25, 36.875], [33.625, 34.875], [40.758, 23.096]], planned_length: 45.4122, driven_length: 45.153, optimal_time: 15.051, step_limit: 91, oracle_steps: 50, min_clearance: 3.0695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2564, average_visibility: 6.5906, dispersion: 1.8907, characteristic_dimension: 10.269, tortuosity: 1.3607, trap_depth: 13.6063, score: 0.43}
  - name: cup_mover-hard-046
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 87
    start: {position: [38.891, 33.84], heading: -2.546}
    target: {center: [10.506, 19.303], radius: 2.0}
    obstacles:
      - {center: [18.28, 31.817], radius: 1.5}
      - {center: [19.565, 32.475], radius: 1.5}
      - {center: [20.851, 33.133], radius: 1.5}
      - {center: [22.136, 33.792], radius: 1.5}
      - {center: [23.422, 34.45], radius: 1.5}
      - {center: [24.708, 35.109], radius: 1.5}
      - {center: [25.993, 35.767], radius: 1.5}
      - {center: [27.279, 36.426], radius: 1.5}
      - {center: [28.565, 37.084], radius: 1.5}
      - {center: [24.661, 19.356], radius: 1.5}
      - {center: [25.947, 20.014], radius: 1.5}
      - {center: [27.232, 20.673], radius: 1.5}
      - {center: [28.518, 21.331], radius: 1.5}
      - {center: [29.804, 21.989], radius: 1.5}
      - {center: [31.089, 22.648], radius: 1.5}
      - {center: [32.375, 23.306], radius: 1.5}
      - {center: [33.661, 23.965], radius: 1.5}
      - {center: [34.946, 24.623], radius: 1.5}
      - {center: [16.994, 31.158], radius: 1.5}
      - {center: [17.632, 29.912], radius: 1.5}
      - {center: [18.27, 28.666], radius: 1.5}
      - {center: [18.908, 27.42], radius: 1.5}
      - {center: [19.547, 26.174], radius: 1.5}
      - {center: [20.185, 24.928], radius: 1.5}
      - {center: [20.823, 23.682], radius: 1.5}
      - {center: [21.461, 22.436], radius: 1.5}
      - {center: [22.099, 21.189], radius: 1.5}
      - {center: [22.737, 19.943], radius: 1.5}
      - {center: [23.376, 18.697], radius: 1.5}
      - {center: [30.413, 40.055], radius: 2.5, velocity: [0.319, -0.623]}
    oracle: {waypoints: [[38.891, 33.84], [39.875, 23.75], [39.125, 21.875], [35.375, 19.25], [24.125, 13.75], [22.0, 13.875], [10.506, 19.303]], planned_length: 44.0971, driven_length: 43.1033, optimal_time: 14.3678, step_limit: 87, oracle_steps: 49, min_clearance: 3.2226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1481, average_visibility: 6.5812, dispersion: 1.6517, characteristic_dimension: 10.1964, tortuosity: 1.3827, trap_depth: 13.6621, score: 0.4315}
  - name: cup_mover-hard-047
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 89
    start: {position: [9.651, 22.818], heading: 0.27}
    target: {center: [38.765, 34.59], radius: 2.0}
    obstacles:
      - {center: [28.142, 23.577], radius: 1.5}
      - {center: [26.803, 23.036], radius: 1.5}
      - {center: [25.463, 22.494], radius: 1.5}
      - {center: [24.124, 21.953], radius: 1.5}
      - {center: [22.785, 21.411], radius: 1.5}
      - {center: [21.446, 20.87], radius: 1.5}
      - {center: [20.107, 20.328], radius: 1.5}
      - {center: [18.768, 19.787], radius: 1.5}
      - {center: [17.429, 19.245], radius: 1.5}
      - {center: [22.894, 36.556], radius: 1.5}
      - {center: [21.555, 36.015], radius: 1.5}
      - {center: [20.216, 35.473], radius: 1.5}
      - {center: [18.877, 34.932], radius: 1.5}
      - {center: [17.537, 34.39], radius: 1.5}
      - {center: [16.198, 33.849], radius: 1.5}
      - {center: [14.859, 33.308], radius: 1.5}
      - {center: [13.52, 32.766], radius: 1.5}
      - {center: [12.181, 32.225], radius: 1.5}
      - {center: [29.481, 24.118], radius: 1.5}
      - {center: [28.956, 25.416], radius: 1.5}
      - {center: [28.431, 26.714], radius: 1.5}
      - {center: [27.907, 28.012], radius: 1.5}
      - {center: [27.382, 29.31], radius: 1.5}
      - {center: [26.857, 30.608], radius: 1.5}
      - {center: [26.332, 31.906], radius: 1.5}
      - {center: [25.807, 33.204], radius: 1.5}
      - {center: [25.283, 34.502], radius: 1.5}
      - {center: [24.758, 35.8], radius: 1.5}
      - {center: [24.233, 37.098], radius: 1.5}
      - {center: [9.71, 30.332], radius: 2.5, velocity: [0.262, -0.649]}
    oracle: {waypoints: [[9.651, 22.818], [13.625, 16.0], [14.75, 15.0], [17.125, 14.25], [19.375, 14.625], [32.5, 20.125], [38.875, 30.875], [38.765, 34.59]], planned_length: 44.614, driven_length: 44.1321, optimal_time: 14.7107, step_limit: 89, oracle_steps: 52, min_clearance: 3.2094, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1349, average_visibility: 6.5847, dispersion: 1.8778, characteristic_dimension: 10.1682, tortuosity: 1.4207, trap_depth: 13.2155, score: 0.4402}
  - name: cup_mover-hard-048
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 92
    start: {position: [9.635, 34.866], heading: -0.506}
    target: {center: [40.132, 20.703], radius: 2.0}
    obstacles:
      - {center: [24.839, 19.873], radius: 1.5}
      - {center: [23.529, 20.481], radius: 1.5}
      - {center: [22.219, 21.09], radius: 1.5}
      - {center: [20.909, 21.698], radius: 1.5}
      - {center: [19.599, 22.307], radius: 1.5}
      - {center: [18.289, 22.915], radius: 1.5}
      - {center: [16.979, 23.523], radius: 1.5}
      - {center: [15.669, 24.132], radius: 1.5}
      - {center: [14.359, 24.74], radius: 1.5}
      - {center: [30.736, 32.57], radius: 1.5}
      - {center: [29.426, 33.179], radius: 1.5}
      - {center: [28.116, 33.787], radius: 1.5}
      - {center: [26.806, 34.396], radius: 1.5}
      - {center: [25.496, 35.004], radius: 1.5}
      - {center: [24.186, 35.612], radius: 1.5}
      - {center: [22.875, 36.221], radius: 1.5}
      - {center: [21.565, 36.829], radius: 1.5}
      - {center: [20.255, 37.438], radius: 1.5}
      - {center: [26.149, 19.265], radius: 1.5}
      - {center: [26.739, 20.534], radius: 1.5}
      - {center: [27.328, 21.804], radius: 1.5}
      - {center: [27.918, 23.074], radius: 1.5}
      - {center: [28.508, 24.344], radius: 1.5}
      - {center: [29.097, 25.613], radius: 1.5}
      - {center: [29.687, 26.883], radius: 1.5}
      - {center: [30.277, 28.153], radius: 1.5}
      - {center: [30.867, 29.423], radius: 1.5}
      - {center: [31.456, 30.692], radius: 1.5}
      - {center: [32.046, 31.962], radius: 1.5}
      - {center: [11.812, 26.38], radius: 2.5, velocity: [0.295, 0.635]}
    oracle: {waypoints: [[9.635, 34.866], [18.5, 42.125], [21.125, 42.375], [35.0, 36.0], [40.125, 28.875], [40.132, 20.703]], planned_length: 46.3129, driven_length: 45.7121, optimal_time: 15.2374, step_limit: 92, oracle_steps: 52, min_clearance: 3.0746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2396, average_visibility: 6.618, dispersion: 1.7433, characteristic_dimension: 10.2555, tortuosity: 1.3773, trap_depth: 13.5879, score: 0.4284}
  - name: cup_mover-hard-049
    dim: 2
    family: cup_mover
    tier: hard
    step_limit: 105
    start: {position: [39.8, 34.183], heading: -2.444}
    target: {center: [9.871, 19.411], radius: 2.0}
    obstacles:
      - {center: [20.231, 33.738], radius: 1.5}
      - {center: [21.526, 34.378], radius: 1.5}
      - {center: [22.821, 35.017], radius: 1.5}
      - {center: [24.116, 35.656], radius: 1.5}
      - {center: [25.412, 36.295], radius: 1.5}
      - {center: [26.707, 36.935], radius: 1.5}
      - {center: [28.002, 37.574], radius: 1.5}
      - {center: [29.298, 38.213], radius: 1.5}
      - {center: [30.593, 38.853], radius: 1.5}
      - {center: [26.427, 21.184], radius: 1.5}
      - {center: [27.722, 21.823], radius: 1.5}
      - {center: [29.017, 22.463], radius: 1.5}
      - {center: [30.313, 23.102], radius: 1.5}
      - {center: [31.608, 23.741], radius: 1.5}
      - {center: [32.903, 24.381], radius: 1.5}
      - {center: [34.199, 25.02], radius: 1.5}
      - {center: [35.494, 25.659], radius: 1.5}
      - {center: [36.789, 26.299], radius: 1.5}
      - {center: [18.935, 33.099], radius: 1.5}
      - {center: [19.555, 31.844], radius: 1.5}
      - {center: [20.175, 30.588], radius: 1.5}
      - {center: [20.794, 29.333], radius: 1.5}
      - {center: [21.414, 28.077], radius: 1.5}
      - {center: [22.034, 26.822], radius: 1.5}
      - {center: [22.653, 25.567], radius: 1.5}
      - {center: [23.273, 24.311], radius: 1.5}
      - {center: [23.892, 23.056], radius: 1.5}
      - {center: [24.512, 21.8], radius: 1.5}
      - {center: [25.132, 20.545], radius: 1.5}
      - {center: [41.027, 24.49], radius: 2.5, velocity: [-0.31, 0.628]}
    oracle: {waypoints: [[39.8, 34.183], [40.875, 37.75], [39.25, 41.5], [38.0, 42.75], [35.375, 43.875], [29.0, 43.625], [15.75, 37.0], [9.875, 27.625], [9.871, 19.411]], planned_length: 52.9077, driven_length: 52.4363, optimal_time: 17.4788, step_limit: 105, oracle_steps: 64, min_clearance: 3.2001, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2707, average_visibility: 6.6858, dispersion: 1.662, characteristic_dimension: 9.647, tortuosity: 1.5852, trap_depth: 13.5948, score: 0.4493}
