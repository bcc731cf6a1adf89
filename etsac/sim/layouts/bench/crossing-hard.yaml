layouts:
  - name: crossing-hard-000
    dim: 2
    family: crossing
    tier: hard
    step_limit: 65
    start: {position: [44.396, 19.13], heading: 2.765}
    target: {center: [10.601, 20.962], radius: 2.0}
    obstacles:
      - {center: [32.199, 15.915], radius: 2.311, velocity: [0.027, 0.499]}
      - {center: [23.728, 15.098], radius: 2.222, velocity: [0.027, 0.499]}
    oracle: {waypoints: [[44.396, 19.13], [10.601, 20.962]], planned_length: 33.8446, driven_length: 32.3093, optimal_time: 10.7698, step_limit: 65, oracle_steps: 54, min_clearance: 2.1011, buffer: 1.0}
    metrics: {closest_obstacle: 2.0157, average_visibility: 6.6764, dispersion: 1.854, characteristic_dimension: 9.0539, tortuosity: 1.0, score: 0.3268}
  - name: crossing-hard-001
    dim: 2
    family: crossing
    tier: hard
    step_limit: 66
    start: {position: [39.498, 6.888], heading: 2.152}
    target: {center: [9.982, 25.306], radius: 2.0}
    obstacles:
      - {center: [27.732, 8.422], radius: 2.874, velocity: [0.529, 0.848]}
      - {center: [23.638, 8.192], radius: 2.542, velocity: [0.529, 0.848]}
      - {center: [17.328, 7.042], radius: 2.159, velocity: [0.529, 0.848]}
      - {center: [11.315, 6.293], radius: 2.804, velocity: [0.529, 0.848]}
      - {center: [24.821, 32.909], radius: 2.112, velocity: [-0.529, -0.848]}
    oracle: {waypoints: [[39.498, 6.888], [9.982, 25.306]], planned_length: 34.791, driven_length: 32.869, optimal_time: 10.9563, step_limit: 66, oracle_steps: 51, min_clearance: 2.0788, buffer: 1.0}
    metrics: {closest_obstacle: 1.9549, average_visibility: 6.4659, dispersion: 2.539, characteristic_dimension: 7.7881, tortuosity: 1.0, score: 0.3751}
  - name: crossing-hard-002
    dim: 2
    family: crossing
    tier: hard
    step_limit: 70
    start: {position: [44.562, 8.131], heading: -3.003}
    target: {center: [8.692, 7.368], radius: 2.0}
    obstacles:
      - {center: [33.522, 3.155], radius: 2.3, velocity: [-0.016, 0.75]}
      - {center: [24.567, 2.548], radius: 2.548, velocity: [-0.016, 0.75]}
      - {center: [20.667, 2.335], radius: 2.335, velocity: [-0.016, 0.75]}
    oracle: {waypoints: [[44.562, 8.131], [8.692, 7.368]], planned_length: 35.8781, driven_length: 34.8026, optimal_time: 11.6009, step_limit: 70, oracle_steps: 49, min_clearance: 2.1316, buffer: 1.0}
    metrics: {closest_obstacle: 2.0375, average_visibility: 6.7773, dispersion: 1.6276, characteristic_dimension: 9.0527, tortuosity: 1.0, score: 0.3175}
  - name: crossing-hard-003
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [22.485, 8.218], heading: 1.954}
    target: {center: [17.251, 42.554], radius: 2.0}
    obstacles:
      - {center: [29.293, 19.505], radius: 2.142, velocity: [-0.989, -0.151]}
      - {center: [25.881, 22.358], radius: 2.989, velocity: [-0.989, -0.151]}
      - {center: [28.613, 27.684], radius: 2.661, velocity: [-0.989, -0.151]}
      - {center: [9.661, 28.856], radius: 2.159, velocity: [0.989, 0.151]}
      - {center: [5.574, 33.059], radius: 2.417, velocity: [0.989, 0.151]}
    oracle: {waypoints: [[22.485, 8.218], [17.251, 42.554]], planned_length: 34.7326, driven_length: 33.4593, optimal_time: 11.1531, step_limit: 67, oracle_steps: 50, min_clearance: 2.2067, buffer: 1.0}
    metrics: {closest_obstacle: 2.0206, average_visibility: 6.806, dispersion: 1.6571, characteristic_dimension: 9.0207, tortuosity: 1.0, score: 0.3186}
  - name: crossing-hard-004
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [7.348, 27.594], heading: -0.366}
    target: {center: [42.305, 28.859], radius: 2.0}
    obstacles:
      - {center: [19.997, 25.771], radius: 2.478, velocity: [-0.018, 0.5]}
      - {center: [28.629, 23.969], radius: 2.176, velocity: [-0.018, 0.5]}
    oracle: {waypoints: [[7.348, 27.594], [42.305, 28.859]], planned_length: 34.9799, driven_length: 33.9314, optimal_time: 11.3105, step_limit: 68, oracle_steps: 49, min_clearance: 2.0489, buffer: 1.0}
    metrics: {closest_obstacle: 1.9521, average_visibility: 6.643, dispersion: 1.7872, characteristic_dimension: 8.9791, tortuosity: 1.0, score: 0.3297}
  - name: crossing-hard-005
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [5.701, 42.741], heading: -0.636}
    target: {center: [30.48, 25.135], radius: 2.0}
    obstacles:
      - {center: [10.796, 29.771], radius: 2.969, velocity: [0.434, 0.611]}
      - {center: [22.131, 40.793], radius: 2.737, velocity: [-0.434, -0.611]}
      - {center: [25.444, 35.935], radius: 2.623, velocity: [-0.434, -0.611]}
    oracle: {waypoints: [[5.701, 42.741], [30.48, 25.135]], planned_length: 30.3969, driven_length: 28.6987, optimal_time: 9.5662, step_limit: 58, oracle_steps: 52, min_clearance: 2.1631, buffer: 1.0}
    metrics: {closest_obstacle: 2.038, average_visibility: 6.6188, dispersion: 1.8049, characteristic_dimension: 5.8469, tortuosity: 1.0, score: 0.3847}
  - name: crossing-hard-006
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [10.886, 6.091], heading: 0.547}
    target: {center: [32.429, 27.612], radius: 2.0}
    obstacles:
      - {center: [16.654, 15.627], radius: 2.664, velocity: [0.53, -0.531]}
      - {center: [17.128, 23.171], radius: 2.811, velocity: [0.53, -0.531]}
      - {center: [21.789, 26.165], radius: 2.072, velocity: [0.53, -0.531]}
    oracle: {waypoints: [[10.886, 6.091], [32.429, 27.612]], planned_length: 30.4509, driven_length: 28.8714, optimal_time: 9.6238, step_limit: 58, oracle_steps: 47, min_clearance: 2.1433, buffer: 1.0}
    metrics: {closest_obstacle: 2.01, average_visibility: 6.6182, dispersion: 1.8049, characteristic_dimension: 9.0664, tortuosity: 1.0, score: 0.3272}
  - name: crossing-hard-007
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [38.771, 34.239], heading: -2.829}
    target: {center: [7.699, 30.822], radius: 2.0}
    obstacles:
      - {center: [26.107, 28.168], radius: 2.4, velocity: [-0.055, 0.497]}
      - {center: [19.657, 36.471], radius: 2.003, velocity: [0.055, -0.497]}
    oracle: {waypoints: [[38.771, 34.239], [7.699, 30.822]], planned_length: 31.2593, driven_length: 30.0788, optimal_time: 10.0263, step_limit: 61, oracle_steps: 54, min_clearance: 2.1201, buffer: 1.0}
    metrics: {closest_obstacle: 2.0332, average_visibility: 6.7211, dispersion: 1.7323, characteristic_dimension: 7.5834, tortuosity: 1.0, score: 0.3486}
  - name: crossing-hard-008
    dim: 2
    family: crossing
    tier: hard
    step_limit: 69
    start: {position: [25.831, 6.158], heading: 1.289}
    target: {center: [20.736, 40.927], radius: 2.0}
    obstacles:
      - {center: [18.933, 15.843], radius: 2.094, velocity: [0.989, 0.145]}
      - {center: [14.289, 18.35], radius: 2.878, velocity: [0.989, 0.145]}
      - {center: [36.297, 26.911], radius: 2.194, velocity: [-0.989, -0.145]}
      - {center: [6.295, 27.718], radius: 2.575, velocity: [0.989, 0.145]}
      - {center: [36.678, 34.117], radius: 2.002, velocity: [-0.989, -0.145]}
    oracle: {waypoints: [[25.831, 6.158], [20.736, 40.927]], planned_length: 35.1403, driven_length: 34.1683, optimal_time: 11.3894, step_limit: 69, oracle_steps: 53, min_clearance: 2.1796, buffer: 1.0}
    metrics: {closest_obstacle: 2.0508, average_visibility: 6.4679, dispersion: 3.0, characteristic_dimension: 7.374, tortuosity: 1.0, score: 0.3906}
  - name: crossing-hard-009
    dim: 2
    family: crossing
    tier: hard
    step_limit: 69
    start: {position: [12.34, 43.986], heading: -1.572}
    target: {center: [22.33, 9.715], radius: 2.0}
    obstacles:
      - {center: [16.676, 34.554], radius: 2.439, velocity: [-0.48, -0.14]}
      - {center: [24.502, 20.958], radius: 2.271, velocity: [-0.48, -0.14]}
    oracle: {waypoints: [[12.34, 43.986], [22.33, 9.715]], planned_length: 35.6974, driven_length: 34.4547, optimal_time: 11.4849, step_limit: 69, oracle_steps: 49, min_clearance: 2.0935, buffer: 1.0}
    metrics: {closest_obstacle: 1.9782, average_visibility: 6.6501, dispersion: 1.8056, characteristic_dimension: 9.0283, tortuosity: 1.0, score: 0.3281}
  - name: crossing-hard-010
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [28.285, 37.629], heading: -1.071}
    target: {center: [31.537, 5.774], radius: 2.0}
    obstacles:
      - {center: [37.493, 28.499], radius: 2.955, velocity: [-0.995, -0.102]}
      - {center: [23.694, 24.778], radius: 2.395, velocity: [0.995, 0.102]}
      - {center: [38.434, 21.436], radius: 2.106, velocity: [-0.995, -0.102]}
      - {center: [43.391, 19.232], radius: 2.975, velocity: [-0.995, -0.102]}
      - {center: [45.532, 15.166], radius: 2.828, velocity: [-0.995, -0.102]}
    oracle: {waypoints: [[28.285, 37.629], [31.537, 5.774]], planned_length: 32.0206, driven_length: 30.2958, optimal_time: 10.0986, step_limit: 61, oracle_steps: 48, min_clearance: 2.0866, buffer: 1.0}
    metrics: {closest_obstacle: 1.9035, average_visibility: 6.3979, dispersion: 2.5231, characteristic_dimension: 8.715, tortuosity: 1.0, score: 0.3617}
  - name: crossing-hard-011
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [18.186, 9.698], heading: 2.322}
    target: {center: [6.594, 38.153], radius: 2.0}
    obstacles:
      - {center: [10.335, 16.286], radius: 2.279, velocity: [0.926, 0.377]}
      - {center: [7.335, 19.789], radius: 2.087, velocity: [0.926, 0.377]}
      - {center: [21.376, 29.711], radius: 2.195, velocity: [-0.926, -0.377]}
      - {center: [2.351, 24.287], radius: 2.351, velocity: [0.926, 0.377]}
      - {center: [19.907, 35.289], radius: 2.719, velocity: [-0.926, -0.377]}
    oracle: {waypoints: [[18.186, 9.698], [6.594, 38.153]], planned_length: 30.7256, driven_length: 28.836, optimal_time: 9.612, step_limit: 58, oracle_steps: 42, min_clearance: 2.0176, buffer: 1.0}
    metrics: {closest_obstacle: 1.8781, average_visibility: 6.3992, dispersion: 3.0968, characteristic_dimension: 6.8027, tortuosity: 1.0, score: 0.4117}
  - name: crossing-hard-012
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [40.778, 9.853], heading: 1.64}
    target: {center: [24.303, 41.571], radius: 2.0}
    obstacles:
      - {center: [31.201, 20.315], radius: 2.312, velocity: [0.444, 0.23]}
      - {center: [36.191, 32.63], radius: 2.211, velocity: [-0.444, -0.23]}
    oracle: {waypoints: [[40.778, 9.853], [24.303, 41.571]], planned_length: 35.7415, driven_length: 33.882, optimal_time: 11.294, step_limit: 68, oracle_steps: 55, min_clearance: 2.1099, buffer: 1.0}
    metrics: {closest_obstacle: 2.0057, average_visibility: 6.6567, dispersion: 1.7222, characteristic_dimension: 8.9102, tortuosity: 1.0, score: 0.327}
  - name: crossing-hard-013
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [38.389, 37.099], heading: -2.556}
    target: {center: [9.532, 24.271], radius: 2.0}
    obstacles:
      - {center: [25.237, 35.501], radius: 2.906, velocity: [0.305, -0.685]}
      - {center: [27.708, 23.427], radius: 2.969, velocity: [-0.305, 0.685]}
      - {center: [21.377, 19.446], radius: 2.256, velocity: [-0.305, 0.685]}
    oracle: {waypoints: [[38.389, 37.099], [9.532, 24.271]], planned_length: 31.5798, driven_length: 30.0924, optimal_time: 10.0308, step_limit: 61, oracle_steps: 51, min_clearance: 2.1197, buffer: 1.0}
    metrics: {closest_obstacle: 1.9988, average_visibility: 6.6331, dispersion: 2.2188, characteristic_dimension: 8.4702, tortuosity: 1.0, score: 0.3484}
  - name: crossing-hard-014
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [18.966, 43.865], heading: -2.116}
    target: {center: [12.689, 9.332], radius: 2.0}
    obstacles:
      - {center: [17.99, 31.176], radius: 2.393, velocity: [-0.492, 0.089]}
      - {center: [21.413, 16.354], radius: 2.046, velocity: [-0.492, 0.089]}
    oracle: {waypoints: [[18.966, 43.865], [12.689, 9.332]], planned_length: 35.0988, driven_length: 33.4686, optimal_time: 11.1562, step_limit: 67, oracle_steps: 53, min_clearance: 2.0, buffer: 1.0}
    metrics: {closest_obstacle: 1.9031, average_visibility: 6.6399, dispersion: 1.7465, characteristic_dimension: 8.9499, tortuosity: 1.0, score: 0.3311}
  - name: crossing-hard-015
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [42.83, 25.187], heading: 3.039}
    target: {center: [10.345, 36.656], radius: 2.0}
    obstacles:
      - {center: [35.022, 31.138], radius: 2.281, velocity: [-0.333, -0.943]}
      - {center: [26.332, 20.485], radius: 2.687, velocity: [0.333, 0.943]}
      - {center: [22.761, 22.422], radius: 2.783, velocity: [0.333, 0.943]}
      - {center: [16.179, 19.146], radius: 2.423, velocity: [0.333, 0.943]}
      - {center: [22.049, 47.032], radius: 2.968, velocity: [-0.333, -0.943]}
    oracle: {waypoints: [[42.83, 25.187], [10.345, 36.656]], planned_length: 34.4502, driven_length: 33.1815, optimal_time: 11.0605, step_limit: 67, oracle_steps: 50, min_clearance: 2.1414, buffer: 1.0}
    metrics: {closest_obstacle: 1.9714, average_visibility: 6.5067, dispersion: 2.6475, characteristic_dimension: 7.9502, tortuosity: 1.0, score: 0.3731}
  - name: crossing-hard-016
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [31.602, 11.437], heading: 1.838}
    target: {center: [22.034, 40.362], radius: 2.0}
    obstacles:
      - {center: [22.802, 18.405], radius: 2.434, velocity: [0.949, 0.314]}
      - {center: [21.973, 21.66], radius: 2.312, velocity: [0.949, 0.314]}
      - {center: [37.667, 30.743], radius: 2.839, velocity: [-0.949, -0.314]}
      - {center: [13.439, 27.023], radius: 2.606, velocity: [0.949, 0.314]}
      - {center: [11.609, 28.992], radius: 2.686, velocity: [0.949, 0.314]}
    oracle: {waypoints: [[31.602, 11.437], [22.034, 40.362]], planned_length: 30.4664, driven_length: 28.6102, optimal_time: 9.5367, step_limit: 58, oracle_steps: 47, min_clearance: 2.0448, buffer: 1.0}
    metrics: {closest_obstacle: 1.8642, average_visibility: 6.4522, dispersion: 2.4715, characteristic_dimension: 7.0624, tortuosity: 1.0, score: 0.3903}
  - name: crossing-hard-017
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [13.595, 26.648], heading: -0.319}
    target: {center: [44.392, 32.173], radius: 2.0}
    obstacles:
      - {center: [27.337, 32.379], radius: 2.203, velocity: [0.088, -0.492]}
      - {center: [36.867, 24.389], radius: 2.003, velocity: [-0.088, 0.492]}
    oracle: {waypoints: [[13.595, 26.648], [44.392, 32.173]], planned_length: 31.2887, driven_length: 29.4402, optimal_time: 9.8134, step_limit: 59, oracle_steps: 49, min_clearance: 2.0732, buffer: 1.0}
    metrics: {closest_obstacle: 2.0143, average_visibility: 6.622, dispersion: 1.9685, characteristic_dimension: 8.597, tortuosity: 1.0, score: 0.3395}
  - name: crossing-hard-018
    dim: 2
    family: crossing
    tier: hard
    step_limit: 64
    start: {position: [33.779, 24.341], heading: 2.794}
    target: {center: [7.49, 44.876], radius: 2.0}
    obstacles:
      - {center: [29.907, 36.322], radius: 2.701, velocity: [-0.462, -0.591]}
      - {center: [15.3, 29.163], radius: 2.944, velocity: [0.462, 0.591]}
      - {center: [18.924, 46.877], radius: 2.851, velocity: [-0.462, -0.591]}
    oracle: {waypoints: [[33.779, 24.341], [7.49, 44.876]], planned_length: 33.3586, driven_length: 31.9164, optimal_time: 10.6388, step_limit: 64, oracle_steps: 54, min_clearance: 2.1184, buffer: 1.0}
    metrics: {closest_obstacle: 1.9837, average_visibility: 6.6856, dispersion: 2.2667, characteristic_dimension: 8.3764, tortuosity: 1.0, score: 0.3503}
  - name: crossing-hard-019
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [29.954, 5.839], heading: 1.996}
    target: {center: [26.423, 40.123], radius: 2.0}
    obstacles:
      - {center: [23.979, 19.679], radius: 2.004, velocity: [0.497, 0.051]}
      - {center: [24.31, 27.512], radius: 2.966, velocity: [0.497, 0.051]}
    oracle: {waypoints: [[29.954, 5.839], [26.423, 40.123]], planned_length: 34.4654, driven_length: 33.37, optimal_time: 11.1233, step_limit: 67, oracle_steps: 54, min_clearance: 2.1074, buffer: 1.0}
    metrics: {closest_obstacle: 2.015, average_visibility: 6.747, dispersion: 1.7266, characteristic_dimension: 9.0501, tortuosity: 1.0, score: 0.3217}
  - name: crossing-hard-020
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [5.703, 8.847], heading: 0.498}
    target: {center: [37.752, 23.48], radius: 2.0}
    obstacles:
      - {center: [15.996, 17.149], radius: 2.955, velocity: [0.208, -0.455]}
      - {center: [26.577, 14.063], radius: 2.889, velocity: [-0.208, 0.455]}
    oracle: {waypoints: [[5.703, 8.847], [37.752, 23.48]], planned_length: 35.2316, driven_length: 33.7032, optimal_time: 11.2344, step_limit: 68, oracle_steps: 55, min_clearance: 2.0075, buffer: 1.0}
    metrics: {closest_obstacle: 1.9924, average_visibility: 6.6651, dispersion: 1.7746, characteristic_dimension: 8.9826, tortuosity: 1.0, score: 0.3273}
  - name: crossing-hard-021
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [22.192, 32.143], heading: -0.943}
    target: {center: [40.426, 5.801], radius: 2.0}
    obstacles:
      - {center: [22.663, 19.679], radius: 2.591, velocity: [0.822, 0.569]}
      - {center: [34.927, 25.709], radius: 2.017, velocity: [-0.822, -0.569]}
      - {center: [24.375, 13.69], radius: 2.023, velocity: [0.822, 0.569]}
      - {center: [42.949, 22.041], radius: 2.051, velocity: [-0.822, -0.569]}
      - {center: [47.748, 20.509], radius: 2.252, velocity: [-0.822, -0.569]}
    oracle: {waypoints: [[22.192, 32.143], [40.426, 5.801]], planned_length: 32.0372, driven_length: 30.5119, optimal_time: 10.1706, step_limit: 62, oracle_steps: 45, min_clearance: 2.1337, buffer: 1.0}
    metrics: {closest_obstacle: 1.9997, average_visibility: 6.4091, dispersion: 3.1692, characteristic_dimension: 6.397, tortuosity: 1.0, score: 0.4162}
  - name: crossing-hard-022
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [9.168, 35.735], heading: -0.199}
    target: {center: [36.219, 13.64], radius: 2.0}
    obstacles:
      - {center: [11.642, 22.922], radius: 2.98, velocity: [0.633, 0.774]}
      - {center: [15.074, 21.63], radius: 2.362, velocity: [0.633, 0.774]}
      - {center: [18.273, 17.988], radius: 2.533, velocity: [0.633, 0.774]}
      - {center: [18.071, 12.165], radius: 2.721, velocity: [0.633, 0.774]}
      - {center: [22.161, 9.47], radius: 2.895, velocity: [0.633, 0.774]}
    oracle: {waypoints: [[9.168, 35.735], [36.219, 13.64]], planned_length: 34.9277, driven_length: 33.8268, optimal_time: 11.2756, step_limit: 68, oracle_steps: 52, min_clearance: 2.1646, buffer: 1.0}
    metrics: {closest_obstacle: 1.9957, average_visibility: 6.7202, dispersion: 1.4752, characteristic_dimension: 9.0216, tortuosity: 1.0, score: 0.3174}
  - name: crossing-hard-023
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [9.531, 29.815], heading: -1.072}
    target: {center: [33.409, 9.522], radius: 2.0}
    obstacles:
      - {center: [13.869, 18.125], radius: 2.775, velocity: [0.648, 0.762]}
      - {center: [26.81, 28.329], radius: 2.05, velocity: [-0.648, -0.762]}
      - {center: [28.262, 27.1], radius: 2.011, velocity: [-0.648, -0.762]}
      - {center: [18.919, 10.614], radius: 2.24, velocity: [0.648, 0.762]}
      - {center: [35.926, 24.776], radius: 2.137, velocity: [-0.648, -0.762]}
    oracle: {waypoints: [[9.531, 29.815], [33.409, 9.522]], planned_length: 31.3363, driven_length: 29.8115, optimal_time: 9.9372, step_limit: 60, oracle_steps: 45, min_clearance: 2.0888, buffer: 1.0}
    metrics: {closest_obstacle: 1.904, average_visibility: 6.525, dispersion: 2.9134, characteristic_dimension: 6.8535, tortuosity: 1.0, score: 0.4017}
  - name: crossing-hard-024
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [9.358, 21.077], heading: 0.506}
    target: {center: [33.807, 40.613], radius: 2.0}
    obstacles:
      - {center: [23.209, 22.876], radius: 2.6, velocity: [-0.468, 0.586]}
      - {center: [27.566, 26.489], radius: 2.88, velocity: [-0.468, 0.586]}
      - {center: [35.577, 26.392], radius: 2.737, velocity: [-0.468, 0.586]}
    oracle: {waypoints: [[9.358, 21.077], [33.807, 40.613]], planned_length: 31.2955, driven_length: 30.2958, optimal_time: 10.0986, step_limit: 61, oracle_steps: 53, min_clearance: 2.0899, buffer: 1.0}
    metrics: {closest_obstacle: 1.9625, average_visibility: 6.5073, dispersion: 2.0157, characteristic_dimension: 8.9625, tortuosity: 1.0, score: 0.3392}
  - name: crossing-hard-025
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [13.431, 35.651], heading: -1.121}
    target: {center: [32.619, 10.248], radius: 2.0}
    obstacles:
      - {center: [17.652, 27.104], radius: 2.173, velocity: [0.598, 0.452]}
      - {center: [19.198, 18.563], radius: 2.334, velocity: [0.598, 0.452]}
      - {center: [19.165, 9.104], radius: 2.575, velocity: [0.598, 0.452]}
    oracle: {waypoints: [[13.431, 35.651], [32.619, 10.248]], planned_length: 31.8354, driven_length: 30.5876, optimal_time: 10.1959, step_limit: 62, oracle_steps: 50, min_clearance: 2.0636, buffer: 1.0}
    metrics: {closest_obstacle: 1.9637, average_visibility: 6.5144, dispersion: 2.5271, characteristic_dimension: 8.9927, tortuosity: 1.0, score: 0.3512}
  - name: crossing-hard-026
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [14.188, 14.04], heading: 0.893}
    target: {center: [41.99, 28.913], radius: 2.0}
    obstacles:
      - {center: [24.569, 16.203], radius: 2.278, velocity: [-0.236, 0.441]}
      - {center: [35.933, 17.407], radius: 2.033, velocity: [-0.236, 0.441]}
    oracle: {waypoints: [[14.188, 14.04], [41.99, 28.913]], planned_length: 31.5303, driven_length: 30.4958, optimal_time: 10.1653, step_limit: 61, oracle_steps: 56, min_clearance: 2.1296, buffer: 1.0}
    metrics: {closest_obstacle: 2.0332, average_visibility: 6.6113, dispersion: 1.8594, characteristic_dimension: 9.059, tortuosity: 1.0, score: 0.328}
  - name: crossing-hard-027
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [18.558, 35.867], heading: -1.703}
    target: {center: [10.255, 6.026], radius: 2.0}
    obstacles:
      - {center: [10.421, 28.772], radius: 2.794, velocity: [0.723, -0.201]}
      - {center: [10.566, 21.411], radius: 2.019, velocity: [0.723, -0.201]}
      - {center: [21.363, 11.564], radius: 2.991, velocity: [-0.723, 0.201]}
    oracle: {waypoints: [[18.558, 35.867], [10.255, 6.026]], planned_length: 30.9746, driven_length: 29.11, optimal_time: 9.7033, step_limit: 59, oracle_steps: 50, min_clearance: 2.0679, buffer: 1.0}
    metrics: {closest_obstacle: 2.0209, average_visibility: 6.6625, dispersion: 1.888, characteristic_dimension: 9.053, tortuosity: 1.0, score: 0.3278}
  - name: crossing-hard-028
    dim: 2
    family: crossing
    tier: hard
    step_limit: 70
    start: {position: [43.865, 8.873], heading: 2.736}
    target: {center: [18.508, 34.151], radius: 2.0}
    obstacles:
      - {center: [33.946, 13.617], radius: 2.328, velocity: [0.53, 0.531]}
      - {center: [23.605, 14.249], radius: 2.63, velocity: [0.53, 0.531]}
      - {center: [34.372, 35.333], radius: 2.558, velocity: [-0.53, -0.531]}
    oracle: {waypoints: [[43.865, 8.873], [18.508, 34.151]], planned_length: 35.8044, driven_length: 34.605, optimal_time: 11.535, step_limit: 70, oracle_steps: 58, min_clearance: 2.0517, buffer: 0.5}
    metrics: {closest_obstacle: 1.9806, average_visibility: 6.5839, dispersion: 2.2759, characteristic_dimension: 8.594, tortuosity: 1.0, score: 0.3496}
  - name: crossing-hard-029
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [19.962, 7.519], heading: 1.709}
    target: {center: [13.907, 39.643], radius: 2.0}
    obstacles:
      - {center: [21.285, 20.74], radius: 2.193, velocity: [-0.491, -0.093]}
      - {center: [9.34, 29.822], radius: 2.374, velocity: [0.491, 0.093]}
    oracle: {waypoints: [[19.962, 7.519], [13.907, 39.643]], planned_length: 32.6897, driven_length: 31.101, optimal_time: 10.367, step_limit: 63, oracle_steps: 51, min_clearance: 2.0544, buffer: 1.0}
    metrics: {closest_obstacle: 1.947, average_visibility: 6.6073, dispersion: 1.8636, characteristic_dimension: 8.9838, tortuosity: 1.0, score: 0.3328}
  - name: crossing-hard-030
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [33.645, 36.289], heading: -3.087}
    target: {center: [5.354, 20.221], radius: 2.0}
    obstacles:
      - {center: [22.384, 34.889], radius: 2.162, velocity: [0.494, -0.87]}
      - {center: [26.244, 24.011], radius: 2.839, velocity: [-0.494, 0.87]}
      - {center: [23.193, 21.925], radius: 2.906, velocity: [-0.494, 0.87]}
      - {center: [8.267, 37.399], radius: 2.473, velocity: [0.494, -0.87]}
      - {center: [3.546, 38.123], radius: 2.568, velocity: [0.494, -0.87]}
    oracle: {waypoints: [[33.645, 36.289], [5.354, 20.221]], planned_length: 32.5355, driven_length: 30.6403, optimal_time: 10.2134, step_limit: 62, oracle_steps: 49, min_clearance: 2.2261, buffer: 1.0}
    metrics: {closest_obstacle: 2.1398, average_visibility: 6.4702, dispersion: 2.4848, characteristic_dimension: 8.7967, tortuosity: 1.0, score: 0.3486}
  - name: crossing-hard-031
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [38.995, 5.039], heading: 2.117}
    target: {center: [30.791, 34.937], radius: 2.0}
    obstacles:
      - {center: [29.314, 13.446], radius: 2.384, velocity: [0.964, 0.265]}
      - {center: [44.19, 20.899], radius: 2.497, velocity: [-0.964, -0.265]}
      - {center: [23.937, 17.38], radius: 2.313, velocity: [0.964, 0.265]}
      - {center: [24.9, 21.13], radius: 2.446, velocity: [0.964, 0.265]}
      - {center: [42.96, 29.778], radius: 2.049, velocity: [-0.964, -0.265]}
    oracle: {waypoints: [[38.995, 5.039], [30.791, 34.937]], planned_length: 31.0032, driven_length: 29.3542, optimal_time: 9.7847, step_limit: 59, oracle_steps: 46, min_clearance: 2.1114, buffer: 1.0}
    metrics: {closest_obstacle: 1.9701, average_visibility: 6.4952, dispersion: 2.4603, characteristic_dimension: 5.9192, tortuosity: 1.0, score: 0.4058}
  - name: crossing-hard-032
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [5.847, 19.766], heading: 0.208}
    target: {center: [34.444, 40.652], radius: 2.0}
    obstacles:
      - {center: [12.036, 26.92], radius: 2.115, velocity: [0.59, -0.808]}
      - {center: [14.525, 32.709], radius: 2.526, velocity: [0.59, -0.808]}
      - {center: [26.2, 23.589], radius: 2.403, velocity: [-0.59, 0.808]}
      - {center: [32.896, 23.511], radius: 2.178, velocity: [-0.59, 0.808]}
      - {center: [19.479, 46.074], radius: 2.3, velocity: [0.59, -0.808]}
    oracle: {waypoints: [[5.847, 19.766], [34.444, 40.652]], planned_length: 35.4121, driven_length: 33.5717, optimal_time: 11.1906, step_limit: 68, oracle_steps: 45, min_clearance: 2.1617, buffer: 1.0}
    metrics: {closest_obstacle: 1.9757, average_visibility: 6.4088, dispersion: 3.1748, characteristic_dimension: 5.8231, tortuosity: 1.0, score: 0.4276}
  - name: crossing-hard-033
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [24.136, 11.965], heading: 1.106}
    target: {center: [39.219, 41.354], radius: 2.0}
    obstacles:
      - {center: [32.442, 22.381], radius: 2.789, velocity: [-0.667, 0.342]}
      - {center: [26.758, 29.578], radius: 2.616, velocity: [0.667, -0.342]}
      - {center: [43.802, 28.196], radius: 2.576, velocity: [-0.667, 0.342]}
    oracle: {waypoints: [[24.136, 11.965], [39.219, 41.354]], planned_length: 33.0335, driven_length: 31.2975, optimal_time: 10.4325, step_limit: 63, oracle_steps: 48, min_clearance: 2.0596, buffer: 1.0}
    metrics: {closest_obstacle: 1.9403, average_visibility: 6.4654, dispersion: 2.3284, characteristic_dimension: 6.6424, tortuosity: 1.0, score: 0.3912}
  - name: crossing-hard-034
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [41.606, 8.102], heading: 2.931}
    target: {center: [13.003, 17.685], radius: 2.0}
    obstacles:
      - {center: [27.021, 10.332], radius: 2.104, velocity: [0.159, 0.474]}
      - {center: [24.578, 18.935], radius: 2.116, velocity: [-0.159, -0.474]}
    oracle: {waypoints: [[41.606, 8.102], [13.003, 17.685]], planned_length: 30.1656, driven_length: 28.8021, optimal_time: 9.6007, step_limit: 58, oracle_steps: 46, min_clearance: 2.0755, buffer: 1.0}
    metrics: {closest_obstacle: 2.0124, average_visibility: 6.6232, dispersion: 1.8525, characteristic_dimension: 6.4103, tortuosity: 1.0, score: 0.3764}
  - name: crossing-hard-035
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [10.633, 6.372], heading: 0.143}
    target: {center: [35.815, 25.764], radius: 2.0}
    obstacles:
      - {center: [20.173, 9.158], radius: 2.751, velocity: [-0.458, 0.594]}
      - {center: [19.079, 22.142], radius: 2.104, velocity: [0.458, -0.594]}
      - {center: [36.428, 13.266], radius: 2.009, velocity: [-0.458, 0.594]}
    oracle: {waypoints: [[10.633, 6.372], [35.815, 25.764]], planned_length: 31.7834, driven_length: 30.8017, optimal_time: 10.2672, step_limit: 62, oracle_steps: 46, min_clearance: 2.1007, buffer: 1.0}
    metrics: {closest_obstacle: 1.9779, average_visibility: 6.4643, dispersion: 2.8217, characteristic_dimension: 7.7298, tortuosity: 1.0, score: 0.3825}
  - name: crossing-hard-036
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [13.326, 32.961], heading: -0.268}
    target: {center: [43.052, 14.413], radius: 2.0}
    obstacles:
      - {center: [25.172, 33.691], radius: 2.197, velocity: [-0.529, -0.848]}
      - {center: [29.615, 31.064], radius: 2.946, velocity: [-0.529, -0.848]}
      - {center: [21.812, 14.152], radius: 2.819, velocity: [0.529, 0.848]}
      - {center: [37.379, 29.836], radius: 2.115, velocity: [-0.529, -0.848]}
      - {center: [42.866, 31.644], radius: 2.233, velocity: [-0.529, -0.848]}
    oracle: {waypoints: [[13.326, 32.961], [43.052, 14.413]], planned_length: 35.038, driven_length: 33.1527, optimal_time: 11.0509, step_limit: 67, oracle_steps: 50, min_clearance: 2.1382, buffer: 1.0}
    metrics: {closest_obstacle: 2.0331, average_visibility: 6.5805, dispersion: 2.4648, characteristic_dimension: 8.3871, tortuosity: 1.0, score: 0.3563}
  - name: crossing-hard-037
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [36.83, 39.303], heading: -1.487}
    target: {center: [37.704, 6.725], radius: 2.0}
    obstacles:
      - {center: [39.691, 30.149], radius: 2.052, velocity: [-1.0, -0.027]}
      - {center: [29.983, 26.469], radius: 2.75, velocity: [1.0, 0.027]}
      - {center: [44.464, 22.163], radius: 2.676, velocity: [-1.0, -0.027]}
      - {center: [27.323, 18.291], radius: 2.478, velocity: [1.0, 0.027]}
      - {center: [47.038, 15.481], radius: 2.962, velocity: [-1.0, -0.027]}
    oracle: {waypoints: [[36.83, 39.303], [37.704, 6.725]], planned_length: 32.5897, driven_length: 31.4092, optimal_time: 10.4697, step_limit: 63, oracle_steps: 44, min_clearance: 2.0979, buffer: 1.0}
    metrics: {closest_obstacle: 1.9199, average_visibility: 6.5447, dispersion: 3.3636, characteristic_dimension: 7.7202, tortuosity: 1.0, score: 0.396}
  - name: crossing-hard-038
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [15.247, 20.7], heading: 0.874}
    target: {center: [40.323, 40.115], radius: 2.0}
    obstacles:
      - {center: [29.156, 23.226], radius: 2.24, velocity: [-0.459, 0.593]}
      - {center: [24.799, 39.049], radius: 2.211, velocity: [0.459, -0.593]}
      - {center: [39.384, 27.283], radius: 2.644, velocity: [-0.459, 0.593]}
    oracle: {waypoints: [[15.247, 20.7], [40.323, 40.115]], planned_length: 31.7135, driven_length: 30.5654, optimal_time: 10.1885, step_limit: 62, oracle_steps: 48, min_clearance: 2.031, buffer: 1.0}
    metrics: {closest_obstacle: 1.943, average_visibility: 6.4782, dispersion: 2.6094, characteristic_dimension: 6.2777, tortuosity: 1.0, score: 0.4044}
  - name: crossing-hard-039
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [17.122, 7.581], heading: 1.342}
    target: {center: [24.381, 39.714], radius: 2.0}
    obstacles:
      - {center: [26.299, 18.575], radius: 2.328, velocity: [-0.732, 0.165]}
      - {center: [30.306, 24.35], radius: 2.27, velocity: [-0.732, 0.165]}
      - {center: [32.844, 26.784], radius: 2.79, velocity: [-0.732, 0.165]}
    oracle: {waypoints: [[17.122, 7.581], [24.381, 39.714]], planned_length: 32.9427, driven_length: 31.4981, optimal_time: 10.4994, step_limit: 63, oracle_steps: 53, min_clearance: 2.1108, buffer: 1.0}
    metrics: {closest_obstacle: 2.0011, average_visibility: 6.5579, dispersion: 1.7594, characteristic_dimension: 9.0215, tortuosity: 1.0, score: 0.3289}
  - name: crossing-hard-040
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [25.537, 14.2], heading: 2.542}
    target: {center: [10.272, 43.779], radius: 2.0}
    obstacles:
      - {center: [17.983, 23.044], radius: 2.789, velocity: [0.666, 0.344]}
      - {center: [9.865, 28.171], radius: 2.526, velocity: [0.666, 0.344]}
      - {center: [6.5, 29.202], radius: 2.42, velocity: [0.666, 0.344]}
    oracle: {waypoints: [[25.537, 14.2], [10.272, 43.779]], planned_length: 33.2857, driven_length: 31.4086, optimal_time: 10.4695, step_limit: 63, oracle_steps: 49, min_clearance: 2.0433, buffer: 1.0}
    metrics: {closest_obstacle: 1.9443, average_visibility: 6.5264, dispersion: 1.9259, characteristic_dimension: 8.9959, tortuosity: 1.0, score: 0.3365}
  - name: crossing-hard-041
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [35.697, 11.099], heading: 1.655}
    target: {center: [34.349, 42.207], radius: 2.0}
    obstacles:
      - {center: [38.691, 26.167], radius: 2.021, velocity: [-0.5, -0.022]}
      - {center: [29.629, 34.253], radius: 2.446, velocity: [0.5, 0.022]}
    oracle: {waypoints: [[35.697, 11.099], [34.349, 42.207]], planned_length: 31.1372, driven_length: 29.3978, optimal_time: 9.7993, step_limit: 59, oracle_steps: 46, min_clearance: 2.0574, buffer: 1.0}
    metrics: {closest_obstacle: 1.9626, average_visibility: 6.6197, dispersion: 1.9683, characteristic_dimension: 8.0846, tortuosity: 1.0, score: 0.3508}
  - name: crossing-hard-042
    dim: 2
    family: crossing
    tier: hard
    step_limit: 65
    start: {position: [10.176, 18.39], heading: 0.457}
    target: {center: [31.429, 44.499], radius: 2.0}
    obstacles:
      - {center: [12.48, 29.055], radius: 2.003, velocity: [0.776, -0.631]}
      - {center: [12.697, 35.044], radius: 2.23, velocity: [0.776, -0.631]}
      - {center: [14.687, 39.089], radius: 2.572, velocity: [0.776, -0.631]}
      - {center: [12.528, 45.892], radius: 2.206, velocity: [0.776, -0.631]}
      - {center: [15.453, 47.232], radius: 2.768, velocity: [0.776, -0.631]}
    oracle: {waypoints: [[10.176, 18.39], [31.429, 44.499]], planned_length: 33.6656, driven_length: 32.1699, optimal_time: 10.7233, step_limit: 65, oracle_steps: 50, min_clearance: 2.1079, buffer: 1.0}
    metrics: {closest_obstacle: 1.9919, average_visibility: 6.5093, dispersion: 2.2206, characteristic_dimension: 8.9956, tortuosity: 1.0, score: 0.3426}
  - name: crossing-hard-043
    dim: 2
    family: crossing
    tier: hard
    step_limit: 70
    start: {position: [38.797, 43.043], heading: -1.542}
    target: {center: [27.301, 9.066], radius: 2.0}
    obstacles:
      - {center: [32.215, 30.254], radius: 2.59, velocity: [0.474, -0.16]}
      - {center: [39.665, 20.7], radius: 2.81, velocity: [-0.474, 0.16]}
    oracle: {waypoints: [[38.797, 43.043], [27.301, 9.066]], planned_length: 35.8691, driven_length: 34.8442, optimal_time: 11.6147, step_limit: 70, oracle_steps: 66, min_clearance: 2.0096, buffer: 1.0}
    metrics: {closest_obstacle: 1.9513, average_visibility: 6.6333, dispersion: 1.5586, characteristic_dimension: 8.9562, tortuosity: 1.0, score: 0.3247}
  - name: crossing-hard-044
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [34.103, 10.974], heading: 1.626}
    target: {center: [36.519, 43.426], radius: 2.0}
    obstacles:
      - {center: [39.822, 20.871], radius: 2.399, velocity: [-0.997, 0.074]}
      - {center: [42.375, 23.012], radius: 2.898, velocity: [-0.997, 0.074]}
      - {center: [44.369, 26.851], radius: 2.638, velocity: [-0.997, 0.074]}
      - {center: [23.218, 33.563], radius: 2.478, velocity: [0.997, -0.074]}
      - {center: [47.334, 34.461], radius: 2.666, velocity: [-0.997, 0.074]}
    oracle: {waypoints: [[34.103, 10.974], [36.519, 43.426]], planned_length: 32.5418, driven_length: 31.4027, optimal_time: 10.4676, step_limit: 63, oracle_steps: 45, min_clearance: 2.0757, buffer: 1.0}
    metrics: {closest_obstacle: 1.8959, average_visibility: 6.3491, dispersion: 2.7273, characteristic_dimension: 6.6499, tortuosity: 1.0, score: 0.406}
  - name: crossing-hard-045
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [38.458, 40.358], heading: -1.721}
    target: {center: [27.344, 9.579], radius: 2.0}
    obstacles:
      - {center: [31.282, 31.95], radius: 2.661, velocity: [0.941, -0.34]}
      - {center: [42.016, 25.444], radius: 2.266, velocity: [-0.941, 0.34]}
      - {center: [21.314, 27.38], radius: 2.4, velocity: [0.941, -0.34]}
      - {center: [41.869, 15.467], radius: 2.11, velocity: [-0.941, 0.34]}
      - {center: [41.047, 14.182], radius: 2.229, velocity: [-0.941, 0.34]}
    oracle: {waypoints: [[38.458, 40.358], [27.344, 9.579]], planned_length: 32.7241, driven_length: 31.3875, optimal_time: 10.4625, step_limit: 63, oracle_steps: 47, min_clearance: 2.1817, buffer: 1.0}
    metrics: {closest_obstacle: 2.0315, average_visibility: 6.5508, dispersion: 2.7273, characteristic_dimension: 7.3617, tortuosity: 1.0, score: 0.3824}
  - name: crossing-hard-046
    dim: 2
    family: crossing
    tier: hard
    step_limit: 64
    start: {position: [29.02, 42.274], heading: -1.305}
    target: {center: [24.69, 9.576], radius: 2.0}
    obstacles:
      - {center: [31.296, 32.891], radius: 2.679, velocity: [-0.991, 0.131]}
      - {center: [21.927, 29.356], radius: 2.133, velocity: [0.991, -0.131]}
      - {center: [33.847, 23.999], radius: 2.33, velocity: [-0.991, 0.131]}
      - {center: [39.061, 20.456], radius: 2.362, velocity: [-0.991, 0.131]}
      - {center: [41.64, 14.954], radius: 2.946, velocity: [-0.991, 0.131]}
    oracle: {waypoints: [[29.02, 42.274], [24.69, 9.576]], planned_length: 32.9835, driven_length: 31.8504, optimal_time: 10.6168, step_limit: 64, oracle_steps: 50, min_clearance: 2.0585, buffer: 1.0}
    metrics: {closest_obstacle: 1.8873, average_visibility: 6.3619, dispersion: 2.8571, characteristic_dimension: 8.843, tortuosity: 1.0, score: 0.3693}
  - name: crossing-hard-047
    dim: 2
    family: crossing
    tier: hard
    step_limit: 64
    start: {position: [37.233, 16.427], heading: 2.81}
    target: {center: [7.091, 31.795], radius: 2.0}
    obstacles:
      - {center: [31.25, 24.939], radius: 2.649, velocity: [-0.454, -0.891]}
      - {center: [20.218, 13.458], radius: 2.384, velocity: [0.454, 0.891]}
      - {center: [17.656, 15.345], radius: 2.33, velocity: [0.454, 0.891]}
      - {center: [22.979, 37.553], radius: 2.044, velocity: [-0.454, -0.891]}
      - {center: [21.762, 41.024], radius: 2.54, velocity: [-0.454, -0.891]}
    oracle: {waypoints: [[37.233, 16.427], [7.091, 31.795]], planned_length: 33.8336, driven_length: 31.9041, optimal_time: 10.6347, step_limit: 64, oracle_steps: 49, min_clearance: 2.1329, buffer: 1.0}
    metrics: {closest_obstacle: 1.9479, average_visibility: 6.5324, dispersion: 2.365, characteristic_dimension: 8.9686, tortuosity: 1.0, score: 0.3477}
  - name: crossing-hard-048
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [8.969, 39.502], heading: -0.351}
    target: {center: [41.425, 26.835], radius: 2.0}
    obstacles:
      - {center: [21.708, 41.403], radius: 2.616, velocity: [-0.273, -0.699]}
      - {center: [28.348, 38.235], radius: 2.111, velocity: [-0.273, -0.699]}
      - {center: [27.944, 20.944], radius: 2.563, velocity: [0.273, 0.699]}
    oracle: {waypoints: [[8.969, 39.502], [41.425, 26.835]], planned_length: 34.8403, driven_length: 33.5992, optimal_time: 11.1997, step_limit: 68, oracle_steps: 53, min_clearance: 2.1104, buffer: 1.0}
    metrics: {closest_obstacle: 1.9945, average_visibility: 6.6793, dispersion: 2.0426, characteristic_dimension: 9.026, tortuosity: 1.0, score: 0.3327}
  - name: crossing-hard-049
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [41.533, 14.489], heading: 2.689}
    target: {center: [17.039, 33.277], radius: 2.0}
    obstacles:
      - {center: [36.307, 22.637], radius: 2.981, velocity: [-0.609, -0.793]}
      - {center: [36.764, 30.26], radius: 2.057, velocity: [-0.609, -0.793]}
      - {center: [34.86, 33.592], radius: 2.786, velocity: [-0.609, -0.793]}
      - {center: [17.545, 16.601], radius: 2.988, velocity: [0.609, 0.793]}
      - {center: [16.441, 18.795], radius: 2.041, velocity: [0.609, 0.793]}
    oracle: {waypoints: [[41.533, 14.489], [17.039, 33.277]], planned_length: 30.8698, driven_length: 28.9964, optimal_time: 9.6655, step_limit: 58, oracle_steps: 46, min_clearance: 2.1388, buffer: 1.0}
    metrics: {closest_obstacle: 1.9596, average_visibility: 6.3469, dispersion: 2.496, characteristic_dimension: 5.4926, tortuosity: 1.0, score: 0.419}
