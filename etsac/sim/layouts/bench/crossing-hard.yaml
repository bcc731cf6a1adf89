layouts:
  - name: crossing-hard-000
    dim: 2
    family: crossing
    tier: hard
    step_limit: 65
    start: {position: [44.396, 19.13], heading: -2.739}
    target: {center: [10.601, 20.962], radius: 2.0}
    obstacles:
      - {center: [34.417, 12.433], radius: 2.383, velocity: [0.054, 0.999]}
      - {center: [31.052, 12.554], radius: 2.787, velocity: [0.054, 0.999]}
      - {center: [27.083, 12.815], radius: 2.684, velocity: [0.054, 0.999]}
      - {center: [23.188, 8.349], radius: 2.729, velocity: [0.054, 0.999]}
      - {center: [17.549, 5.982], radius: 2.932, velocity: [0.054, 0.999]}
    oracle: {waypoints: [[44.396, 19.13], [10.601, 20.962]], planned_length: 33.8446, driven_length: 32.2523, optimal_time: 10.7508, step_limit: 65, oracle_steps: 47, min_clearance: 2.0768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9577, average_visibility: 6.388, dispersion: 1.854, characteristic_dimension: 8.966, tortuosity: 1.0, trap_depth: 0.0, score: 0.2823}
  - name: crossing-hard-001
    dim: 2
    family: crossing
    tier: hard
    step_limit: 109
    start: {position: [44.613, 43.714], heading: 2.849}
    target: {center: [13.492, 44.585], radius: 2.0}
    obstacles:
      - {center: [33.615, 35.891], radius: 2.589, velocity: [0.028, 1.0]}
      - {center: [30.845, 47.824], radius: 2.176, velocity: [-0.028, -1.0]}
      - {center: [27.172, 32.134], radius: 2.298, velocity: [0.028, 1.0]}
      - {center: [24.044, 33.011], radius: 3.0, velocity: [0.028, 1.0]}
      - {center: [22.378, 47.973], radius: 2.027, velocity: [-0.028, -1.0]}
    oracle: {waypoints: [[44.613, 43.714], [36.75, 30.625], [33.5, 26.75], [30.625, 25.75], [20.625, 26.375], [18.375, 27.5], [13.375, 34.125], [13.492, 44.585]], planned_length: 54.6664, driven_length: 54.0742, optimal_time: 18.0247, step_limit: 109, oracle_steps: 77, min_clearance: 1.6497, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 1.5477, average_visibility: 6.8194, dispersion: 1.6273, characteristic_dimension: 4.2735, tortuosity: 1.7559, trap_depth: 0.0, score: 0.4225}
  - name: crossing-hard-002
    dim: 2
    family: crossing
    tier: hard
    step_limit: 70
    start: {position: [44.562, 8.131], heading: -2.742}
    target: {center: [8.692, 7.368], radius: 2.0}
    obstacles:
      - {center: [34.801, 2.142], radius: 2.076, velocity: [-0.021, 1.0]}
      - {center: [29.074, 17.285], radius: 2.377, velocity: [0.021, -1.0]}
      - {center: [27.121, 2.449], radius: 2.449, velocity: [-0.021, 1.0]}
      - {center: [22.893, 2.057], radius: 2.057, velocity: [-0.021, 1.0]}
      - {center: [18.567, 2.069], radius: 2.069, velocity: [-0.021, 1.0]}
    oracle: {waypoints: [[44.562, 8.131], [8.692, 7.368]], planned_length: 35.8781, driven_length: 34.8056, optimal_time: 11.6019, step_limit: 70, oracle_steps: 49, min_clearance: 2.2066, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0921, average_visibility: 6.6559, dispersion: 1.7379, characteristic_dimension: 8.1724, tortuosity: 1.0, trap_depth: 0.0, score: 0.2814}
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
    oracle: {waypoints: [[22.485, 8.218], [17.251, 42.554]], planned_length: 34.7326, driven_length: 33.4593, optimal_time: 11.1531, step_limit: 67, oracle_steps: 50, min_clearance: 2.2067, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0206, average_visibility: 6.806, dispersion: 1.6571, characteristic_dimension: 9.0207, tortuosity: 1.0, trap_depth: 0.0, score: 0.2655}
  - name: crossing-hard-004
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [7.348, 27.594], heading: -0.162}
    target: {center: [42.305, 28.859], radius: 2.0}
    obstacles:
      - {center: [17.316, 23.972], radius: 2.529, velocity: [-0.036, 0.999]}
      - {center: [20.342, 35.025], radius: 2.588, velocity: [0.036, -0.999]}
      - {center: [26.241, 41.655], radius: 2.05, velocity: [0.036, -0.999]}
      - {center: [29.633, 42.677], radius: 2.75, velocity: [0.036, -0.999]}
      - {center: [35.355, 12.627], radius: 2.959, velocity: [-0.036, 0.999]}
    oracle: {waypoints: [[7.348, 27.594], [42.305, 28.859]], planned_length: 34.9799, driven_length: 33.2922, optimal_time: 11.0974, step_limit: 67, oracle_steps: 50, min_clearance: 2.1142, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9319, average_visibility: 6.2744, dispersion: 2.8085, characteristic_dimension: 6.0982, tortuosity: 1.0, trap_depth: 0.0, score: 0.3491}
  - name: crossing-hard-005
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [5.701, 42.741], heading: -0.313}
    target: {center: [30.48, 25.135], radius: 2.0}
    obstacles:
      - {center: [18.122, 42.612], radius: 2.237, velocity: [-0.579, -0.815]}
      - {center: [19.672, 41.837], radius: 2.901, velocity: [-0.579, -0.815]}
      - {center: [13.151, 26.946], radius: 2.959, velocity: [0.579, 0.815]}
      - {center: [26.913, 38.05], radius: 2.487, velocity: [-0.579, -0.815]}
      - {center: [17.235, 21.267], radius: 2.784, velocity: [0.579, 0.815]}
    oracle: {waypoints: [[5.701, 42.741], [30.48, 25.135]], planned_length: 30.3969, driven_length: 28.8454, optimal_time: 9.6151, step_limit: 58, oracle_steps: 43, min_clearance: 2.1749, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0401, average_visibility: 6.4156, dispersion: 3.0407, characteristic_dimension: 5.7155, tortuosity: 1.0, trap_depth: 0.0, score: 0.3531}
  - name: crossing-hard-006
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [10.886, 6.091], heading: 1.212}
    target: {center: [32.429, 27.612], radius: 2.0}
    obstacles:
      - {center: [12.618, 18.071], radius: 2.709, velocity: [0.707, -0.707]}
      - {center: [16.822, 18.674], radius: 2.962, velocity: [0.707, -0.707]}
      - {center: [29.825, 10.253], radius: 2.331, velocity: [-0.707, 0.707]}
      - {center: [14.925, 29.65], radius: 2.312, velocity: [0.707, -0.707]}
      - {center: [36.069, 12.564], radius: 2.316, velocity: [-0.707, 0.707]}
    oracle: {waypoints: [[10.886, 6.091], [32.429, 27.612]], planned_length: 30.4509, driven_length: 28.7918, optimal_time: 9.5973, step_limit: 58, oracle_steps: 47, min_clearance: 2.0879, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9147, average_visibility: 6.4743, dispersion: 3.1707, characteristic_dimension: 7.0309, tortuosity: 1.0, trap_depth: 0.0, score: 0.3383}
  - name: crossing-hard-007
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [38.771, 34.239], heading: 2.761}
    target: {center: [7.699, 30.822], radius: 2.0}
    obstacles:
      - {center: [27.849, 41.157], radius: 2.18, velocity: [0.109, -0.994]}
      - {center: [27.341, 25.64], radius: 2.843, velocity: [-0.109, 0.994]}
      - {center: [24.166, 23.659], radius: 2.615, velocity: [-0.109, 0.994]}
      - {center: [17.795, 40.763], radius: 2.21, velocity: [0.109, -0.994]}
      - {center: [16.555, 17.571], radius: 2.909, velocity: [-0.109, 0.994]}
    oracle: {waypoints: [[38.771, 34.239], [7.699, 30.822]], planned_length: 31.2593, driven_length: 29.4314, optimal_time: 9.8105, step_limit: 59, oracle_steps: 45, min_clearance: 2.1169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9981, average_visibility: 6.4028, dispersion: 3.0551, characteristic_dimension: 5.7978, tortuosity: 1.0, trap_depth: 0.0, score: 0.3537}
  - name: crossing-hard-008
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [41.511, 24.702], heading: 2.958}
    target: {center: [6.303, 22.083], radius: 2.0}
    obstacles:
      - {center: [31.086, 28.545], radius: 2.561, velocity: [0.074, -0.997]}
      - {center: [28.656, 15.099], radius: 2.921, velocity: [-0.074, 0.997]}
      - {center: [22.479, 32.524], radius: 2.337, velocity: [0.074, -0.997]}
      - {center: [18.333, 32.749], radius: 2.617, velocity: [0.074, -0.997]}
      - {center: [14.327, 6.683], radius: 2.198, velocity: [-0.074, 0.997]}
    oracle: {waypoints: [[41.511, 24.702], [6.303, 22.083]], planned_length: 35.3053, driven_length: 33.9737, optimal_time: 11.3246, step_limit: 68, oracle_steps: 49, min_clearance: 2.1488, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0327, average_visibility: 6.5497, dispersion: 2.8951, characteristic_dimension: 7.875, tortuosity: 1.0, trap_depth: 0.0, score: 0.3144}
  - name: crossing-hard-009
    dim: 2
    family: crossing
    tier: hard
    step_limit: 69
    start: {position: [12.34, 43.986], heading: -1.551}
    target: {center: [22.33, 9.715], radius: 2.0}
    obstacles:
      - {center: [20.66, 37.133], radius: 2.93, velocity: [-0.96, -0.28]}
      - {center: [24.075, 31.778], radius: 2.697, velocity: [-0.96, -0.28]}
      - {center: [26.379, 29.254], radius: 2.743, velocity: [-0.96, -0.28]}
      - {center: [30.806, 26.677], radius: 2.691, velocity: [-0.96, -0.28]}
      - {center: [35.674, 22.782], radius: 2.45, velocity: [-0.96, -0.28]}
    oracle: {waypoints: [[12.34, 43.986], [22.33, 9.715]], planned_length: 35.6974, driven_length: 34.4882, optimal_time: 11.4961, step_limit: 69, oracle_steps: 51, min_clearance: 2.1194, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.965, average_visibility: 6.3768, dispersion: 2.0139, characteristic_dimension: 8.9964, tortuosity: 1.0, trap_depth: 0.0, score: 0.2852}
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
    oracle: {waypoints: [[28.285, 37.629], [31.537, 5.774]], planned_length: 32.0206, driven_length: 30.2958, optimal_time: 10.0986, step_limit: 61, oracle_steps: 48, min_clearance: 2.0866, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9035, average_visibility: 6.3979, dispersion: 2.5231, characteristic_dimension: 8.715, tortuosity: 1.0, trap_depth: 0.0, score: 0.3014}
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
    oracle: {waypoints: [[18.186, 9.698], [6.594, 38.153]], planned_length: 30.7256, driven_length: 28.836, optimal_time: 9.612, step_limit: 58, oracle_steps: 42, min_clearance: 2.0176, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8781, average_visibility: 6.3992, dispersion: 3.0968, characteristic_dimension: 6.8027, tortuosity: 1.0, trap_depth: 0.0, score: 0.3431}
  - name: crossing-hard-012
    dim: 2
    family: crossing
    tier: hard
    step_limit: 58
    start: {position: [8.432, 30.98], heading: -0.635}
    target: {center: [36.941, 20.208], radius: 2.0}
    obstacles:
      - {center: [16.876, 24.201], radius: 2.833, velocity: [0.353, 0.935]}
      - {center: [17.975, 17.336], radius: 2.129, velocity: [0.353, 0.935]}
      - {center: [27.118, 32.588], radius: 2.572, velocity: [-0.353, -0.935]}
      - {center: [23.469, 14.553], radius: 2.303, velocity: [0.353, 0.935]}
      - {center: [25.146, 8.974], radius: 2.826, velocity: [0.353, 0.935]}
    oracle: {waypoints: [[8.432, 30.98], [36.941, 20.208]], planned_length: 30.4762, driven_length: 28.7619, optimal_time: 9.5873, step_limit: 58, oracle_steps: 46, min_clearance: 2.1107, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9937, average_visibility: 6.4615, dispersion: 2.8293, characteristic_dimension: 8.27, tortuosity: 1.0, trap_depth: 0.0, score: 0.3103}
  - name: crossing-hard-013
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [38.389, 37.099], heading: -3.1}
    target: {center: [9.532, 24.271], radius: 2.0}
    obstacles:
      - {center: [32.101, 24.657], radius: 2.546, velocity: [-0.406, 0.914]}
      - {center: [23.677, 39.696], radius: 2.099, velocity: [0.406, -0.914]}
      - {center: [19.601, 37.932], radius: 2.532, velocity: [0.406, -0.914]}
      - {center: [24.489, 16.625], radius: 2.679, velocity: [-0.406, 0.914]}
      - {center: [12.046, 39.603], radius: 2.945, velocity: [0.406, -0.914]}
    oracle: {waypoints: [[38.389, 37.099], [9.532, 24.271]], planned_length: 31.5798, driven_length: 30.6466, optimal_time: 10.2155, step_limit: 62, oracle_steps: 48, min_clearance: 2.1995, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0288, average_visibility: 6.4783, dispersion: 3.1406, characteristic_dimension: 6.6874, tortuosity: 1.0, trap_depth: 0.0, score: 0.3393}
  - name: crossing-hard-014
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [18.966, 43.865], heading: -1.253}
    target: {center: [12.689, 9.332], radius: 2.0}
    obstacles:
      - {center: [20.944, 33.48], radius: 2.391, velocity: [-0.984, 0.179]}
      - {center: [23.048, 27.418], radius: 2.464, velocity: [-0.984, 0.179]}
      - {center: [27.037, 24.364], radius: 2.387, velocity: [-0.984, 0.179]}
      - {center: [24.99, 20.868], radius: 2.479, velocity: [-0.984, 0.179]}
      - {center: [2.53, 20.598], radius: 2.53, velocity: [0.984, -0.179]}
    oracle: {waypoints: [[18.966, 43.865], [12.689, 9.332]], planned_length: 35.0988, driven_length: 33.9128, optimal_time: 11.3043, step_limit: 68, oracle_steps: 49, min_clearance: 2.0806, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9463, average_visibility: 6.591, dispersion: 2.0563, characteristic_dimension: 9.008, tortuosity: 1.0, trap_depth: 0.0, score: 0.2814}
  - name: crossing-hard-015
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [22.009, 18.716], heading: 0.571}
    target: {center: [38.551, 44.961], radius: 2.0}
    obstacles:
      - {center: [24.68, 28.183], radius: 2.962, velocity: [0.846, -0.533]}
      - {center: [32.391, 26.933], radius: 2.45, velocity: [-0.846, 0.533]}
      - {center: [20.566, 39.501], radius: 2.953, velocity: [0.846, -0.533]}
      - {center: [22.256, 41.339], radius: 2.155, velocity: [0.846, -0.533]}
      - {center: [45.446, 31.242], radius: 2.92, velocity: [-0.846, 0.533]}
    oracle: {waypoints: [[22.009, 18.716], [38.551, 44.961]], planned_length: 31.0232, driven_length: 29.936, optimal_time: 9.9787, step_limit: 60, oracle_steps: 49, min_clearance: 2.101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8911, average_visibility: 6.4829, dispersion: 2.6984, characteristic_dimension: 8.395, tortuosity: 1.0, trap_depth: 0.0, score: 0.3083}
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
    oracle: {waypoints: [[31.602, 11.437], [22.034, 40.362]], planned_length: 30.4664, driven_length: 28.6102, optimal_time: 9.5367, step_limit: 58, oracle_steps: 47, min_clearance: 2.0448, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8642, average_visibility: 6.4522, dispersion: 2.4715, characteristic_dimension: 7.0624, tortuosity: 1.0, trap_depth: 0.0, score: 0.3253}
  - name: crossing-hard-017
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [13.595, 26.648], heading: 0.058}
    target: {center: [44.392, 32.173], radius: 2.0}
    obstacles:
      - {center: [22.717, 35.919], radius: 2.014, velocity: [0.177, -0.984]}
      - {center: [25.544, 38.214], radius: 2.056, velocity: [0.177, -0.984]}
      - {center: [27.601, 40.082], radius: 2.265, velocity: [0.177, -0.984]}
      - {center: [31.735, 43.666], radius: 2.045, velocity: [0.177, -0.984]}
      - {center: [39.207, 15.515], radius: 2.571, velocity: [-0.177, 0.984]}
    oracle: {waypoints: [[13.595, 26.648], [44.392, 32.173]], planned_length: 31.2887, driven_length: 29.6049, optimal_time: 9.8683, step_limit: 60, oracle_steps: 48, min_clearance: 2.2036, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.094, average_visibility: 6.4119, dispersion: 2.378, characteristic_dimension: 6.4873, tortuosity: 1.0, trap_depth: 0.0, score: 0.326}
  - name: crossing-hard-018
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [42.851, 21.629], heading: 2.853}
    target: {center: [11.895, 24.283], radius: 2.0}
    obstacles:
      - {center: [32.74, 15.999], radius: 2.792, velocity: [0.085, 0.996]}
      - {center: [29.062, 16.095], radius: 2.54, velocity: [0.085, 0.996]}
      - {center: [26.852, 34.518], radius: 2.972, velocity: [-0.085, -0.996]}
      - {center: [22.801, 13.406], radius: 2.802, velocity: [0.085, 0.996]}
      - {center: [17.874, 12.973], radius: 2.802, velocity: [0.085, 0.996]}
    oracle: {waypoints: [[42.851, 21.629], [11.895, 24.283]], planned_length: 31.0696, driven_length: 29.593, optimal_time: 9.8643, step_limit: 60, oracle_steps: 47, min_clearance: 2.1801, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0201, average_visibility: 6.5467, dispersion: 2.4603, characteristic_dimension: 7.6657, tortuosity: 1.0, trap_depth: 0.0, score: 0.3089}
  - name: crossing-hard-019
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [29.954, 5.839], heading: 1.335}
    target: {center: [26.423, 40.123], radius: 2.0}
    obstacles:
      - {center: [21.712, 15.598], radius: 2.628, velocity: [0.995, 0.102]}
      - {center: [20.962, 18.64], radius: 2.369, velocity: [0.995, 0.102]}
      - {center: [35.48, 23.844], radius: 2.547, velocity: [-0.995, -0.102]}
      - {center: [36.808, 28.081], radius: 2.104, velocity: [-0.995, -0.102]}
      - {center: [9.978, 30.582], radius: 2.666, velocity: [0.995, 0.102]}
    oracle: {waypoints: [[29.954, 5.839], [26.423, 40.123]], planned_length: 34.4654, driven_length: 33.1251, optimal_time: 11.0417, step_limit: 67, oracle_steps: 52, min_clearance: 2.1181, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9539, average_visibility: 6.5639, dispersion: 2.2446, characteristic_dimension: 8.9683, tortuosity: 1.0, trap_depth: 0.0, score: 0.2863}
  - name: crossing-hard-020
    dim: 2
    family: crossing
    tier: hard
    step_limit: 68
    start: {position: [5.703, 8.847], heading: 0.828}
    target: {center: [37.752, 23.48], radius: 2.0}
    obstacles:
      - {center: [17.574, 6.742], radius: 2.026, velocity: [-0.415, 0.91]}
      - {center: [21.168, 6.905], radius: 2.366, velocity: [-0.415, 0.91]}
      - {center: [26.363, 8.052], radius: 2.99, velocity: [-0.415, 0.91]}
      - {center: [31.745, 9.229], radius: 2.919, velocity: [-0.415, 0.91]}
      - {center: [36.47, 6.408], radius: 2.027, velocity: [-0.415, 0.91]}
    oracle: {waypoints: [[5.703, 8.847], [37.752, 23.48]], planned_length: 35.2316, driven_length: 33.8862, optimal_time: 11.2954, step_limit: 68, oracle_steps: 47, min_clearance: 2.1349, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9495, average_visibility: 6.4163, dispersion: 1.7887, characteristic_dimension: 8.9558, tortuosity: 1.0, trap_depth: 0.0, score: 0.2806}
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
    oracle: {waypoints: [[22.192, 32.143], [40.426, 5.801]], planned_length: 32.0372, driven_length: 30.5119, optimal_time: 10.1706, step_limit: 62, oracle_steps: 45, min_clearance: 2.1337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9997, average_visibility: 6.4091, dispersion: 3.1692, characteristic_dimension: 6.397, tortuosity: 1.0, trap_depth: 0.0, score: 0.3468}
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
    oracle: {waypoints: [[9.168, 35.735], [36.219, 13.64]], planned_length: 34.9277, driven_length: 33.8268, optimal_time: 11.2756, step_limit: 68, oracle_steps: 52, min_clearance: 2.1646, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9957, average_visibility: 6.7202, dispersion: 1.4752, characteristic_dimension: 9.0216, tortuosity: 1.0, trap_depth: 0.0, score: 0.2645}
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
    oracle: {waypoints: [[9.531, 29.815], [33.409, 9.522]], planned_length: 31.3363, driven_length: 29.8115, optimal_time: 9.9372, step_limit: 60, oracle_steps: 45, min_clearance: 2.0888, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.904, average_visibility: 6.525, dispersion: 2.9134, characteristic_dimension: 6.8535, tortuosity: 1.0, trap_depth: 0.0, score: 0.3347}
  - name: crossing-hard-024
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [9.358, 21.077], heading: 0.943}
    target: {center: [33.807, 40.613], radius: 2.0}
    obstacles:
      - {center: [19.626, 24.832], radius: 2.493, velocity: [-0.624, 0.781]}
      - {center: [14.447, 36.754], radius: 2.571, velocity: [0.624, -0.781]}
      - {center: [29.678, 23.65], radius: 2.283, velocity: [-0.624, 0.781]}
      - {center: [20.037, 40.803], radius: 2.931, velocity: [0.624, -0.781]}
      - {center: [37.315, 25.373], radius: 2.884, velocity: [-0.624, 0.781]}
    oracle: {waypoints: [[9.358, 21.077], [33.807, 40.613]], planned_length: 31.2955, driven_length: 29.8594, optimal_time: 9.9531, step_limit: 60, oracle_steps: 45, min_clearance: 2.2008, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0362, average_visibility: 6.3778, dispersion: 3.3701, characteristic_dimension: 6.29, tortuosity: 1.0, trap_depth: 0.0, score: 0.3523}
  - name: crossing-hard-025
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [13.431, 35.651], heading: -0.759}
    target: {center: [32.619, 10.248], radius: 2.0}
    obstacles:
      - {center: [14.042, 25.061], radius: 2.338, velocity: [0.798, 0.603]}
      - {center: [15.937, 20.667], radius: 2.84, velocity: [0.798, 0.603]}
      - {center: [15.398, 14.6], radius: 2.63, velocity: [0.798, 0.603]}
      - {center: [36.917, 26.656], radius: 2.479, velocity: [-0.798, -0.603]}
      - {center: [41.316, 25.93], radius: 2.609, velocity: [-0.798, -0.603]}
    oracle: {waypoints: [[13.431, 35.651], [32.619, 10.248]], planned_length: 31.8354, driven_length: 30.2027, optimal_time: 10.0676, step_limit: 61, oracle_steps: 49, min_clearance: 2.0749, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9359, average_visibility: 6.3713, dispersion: 2.3411, characteristic_dimension: 8.7657, tortuosity: 1.0, trap_depth: 0.0, score: 0.2965}
  - name: crossing-hard-026
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [14.188, 14.04], heading: 0.429}
    target: {center: [41.99, 28.913], radius: 2.0}
    obstacles:
      - {center: [18.688, 24.43], radius: 2.866, velocity: [0.472, -0.882]}
      - {center: [22.791, 25.74], radius: 2.293, velocity: [0.472, -0.882]}
      - {center: [25.419, 28.996], radius: 2.989, velocity: [0.472, -0.882]}
      - {center: [38.568, 13.118], radius: 2.386, velocity: [-0.472, 0.882]}
      - {center: [28.201, 38.117], radius: 2.631, velocity: [0.472, -0.882]}
    oracle: {waypoints: [[14.188, 14.04], [41.99, 28.913]], planned_length: 31.5303, driven_length: 30.5146, optimal_time: 10.1715, step_limit: 62, oracle_steps: 47, min_clearance: 2.1738, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9942, average_visibility: 6.4562, dispersion: 2.7656, characteristic_dimension: 6.7245, tortuosity: 1.0, trap_depth: 0.0, score: 0.3325}
  - name: crossing-hard-027
    dim: 2
    family: crossing
    tier: hard
    step_limit: 69
    start: {position: [40.316, 27.532], heading: -2.867}
    target: {center: [5.868, 18.961], radius: 2.0}
    obstacles:
      - {center: [30.913, 18.977], radius: 2.728, velocity: [-0.241, 0.97]}
      - {center: [24.328, 30.297], radius: 2.394, velocity: [0.241, -0.97]}
      - {center: [19.171, 31.05], radius: 2.055, velocity: [0.241, -0.97]}
      - {center: [14.537, 32.108], radius: 2.483, velocity: [0.241, -0.97]}
      - {center: [11.997, 33.62], radius: 2.855, velocity: [0.241, -0.97]}
    oracle: {waypoints: [[40.316, 27.532], [5.868, 18.961]], planned_length: 35.4983, driven_length: 34.2106, optimal_time: 11.4035, step_limit: 69, oracle_steps: 46, min_clearance: 2.0975, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9249, average_visibility: 6.5169, dispersion: 2.2098, characteristic_dimension: 7.0468, tortuosity: 1.0, trap_depth: 0.0, score: 0.3167}
  - name: crossing-hard-028
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [18.671, 43.101], heading: -1.699}
    target: {center: [29.231, 12.152], radius: 2.0}
    obstacles:
      - {center: [18.065, 33.231], radius: 2.686, velocity: [0.946, 0.323]}
      - {center: [17.875, 29.169], radius: 2.528, velocity: [0.946, 0.323]}
      - {center: [36.266, 30.419], radius: 2.879, velocity: [-0.946, -0.323]}
      - {center: [11.737, 17.394], radius: 2.535, velocity: [0.946, 0.323]}
      - {center: [37.418, 24.217], radius: 2.72, velocity: [-0.946, -0.323]}
    oracle: {waypoints: [[18.671, 43.101], [29.231, 12.152]], planned_length: 32.701, driven_length: 31.4286, optimal_time: 10.4762, step_limit: 63, oracle_steps: 50, min_clearance: 2.0522, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8968, average_visibility: 6.4195, dispersion: 2.3485, characteristic_dimension: 6.1766, tortuosity: 1.0, trap_depth: 0.0, score: 0.3359}
  - name: crossing-hard-029
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [19.962, 7.519], heading: 1.878}
    target: {center: [13.907, 39.643], radius: 2.0}
    obstacles:
      - {center: [11.49, 15.995], radius: 2.943, velocity: [0.983, 0.185]}
      - {center: [12.22, 20.666], radius: 2.458, velocity: [0.983, 0.185]}
      - {center: [9.191, 24.024], radius: 2.978, velocity: [0.983, 0.185]}
      - {center: [4.946, 25.946], radius: 2.49, velocity: [0.983, 0.185]}
      - {center: [2.603, 29.076], radius: 2.603, velocity: [0.983, 0.185]}
    oracle: {waypoints: [[19.962, 7.519], [13.907, 39.643]], planned_length: 32.6897, driven_length: 31.1064, optimal_time: 10.3688, step_limit: 63, oracle_steps: 46, min_clearance: 2.1088, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9402, average_visibility: 6.5632, dispersion: 1.7424, characteristic_dimension: 8.9514, tortuosity: 1.0, trap_depth: 0.0, score: 0.2765}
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
    oracle: {waypoints: [[33.645, 36.289], [5.354, 20.221]], planned_length: 32.5355, driven_length: 30.6403, optimal_time: 10.2134, step_limit: 62, oracle_steps: 49, min_clearance: 2.2261, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1398, average_visibility: 6.4702, dispersion: 2.4848, characteristic_dimension: 8.7967, tortuosity: 1.0, trap_depth: 0.0, score: 0.2905}
  - name: crossing-hard-031
    dim: 2
    family: crossing
    tier: hard
    step_limit: 63
    start: {position: [8.899, 8.463], heading: 0.546}
    target: {center: [40.034, 17.684], radius: 2.0}
    obstacles:
      - {center: [16.8, 19.959], radius: 2.966, velocity: [0.284, -0.959]}
      - {center: [18.242, 20.637], radius: 2.246, velocity: [0.284, -0.959]}
      - {center: [28.623, 3.028], radius: 2.924, velocity: [-0.284, 0.959]}
      - {center: [31.793, 5.492], radius: 2.54, velocity: [-0.284, 0.959]}
      - {center: [28.614, 25.005], radius: 2.776, velocity: [0.284, -0.959]}
    oracle: {waypoints: [[8.899, 8.463], [40.034, 17.684]], planned_length: 32.4718, driven_length: 31.0543, optimal_time: 10.3514, step_limit: 63, oracle_steps: 49, min_clearance: 2.0842, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9458, average_visibility: 6.6463, dispersion: 1.8321, characteristic_dimension: 8.0369, tortuosity: 1.0, trap_depth: 0.0, score: 0.2901}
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
    oracle: {waypoints: [[5.847, 19.766], [34.444, 40.652]], planned_length: 35.4121, driven_length: 33.5717, optimal_time: 11.1906, step_limit: 68, oracle_steps: 45, min_clearance: 2.1617, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9757, average_visibility: 6.4088, dispersion: 3.1748, characteristic_dimension: 5.8231, tortuosity: 1.0, trap_depth: 0.0, score: 0.3564}
  - name: crossing-hard-033
    dim: 2
    family: crossing
    tier: hard
    step_limit: 64
    start: {position: [24.136, 11.965], heading: 0.662}
    target: {center: [39.219, 41.354], radius: 2.0}
    obstacles:
      - {center: [34.011, 19.301], radius: 2.328, velocity: [-0.89, 0.457]}
      - {center: [36.398, 20.644], radius: 2.409, velocity: [-0.89, 0.457]}
      - {center: [23.44, 31.713], radius: 2.045, velocity: [0.89, -0.457]}
      - {center: [23.586, 36.309], radius: 2.54, velocity: [0.89, -0.457]}
      - {center: [45.924, 27.918], radius: 2.198, velocity: [-0.89, 0.457]}
    oracle: {waypoints: [[24.136, 11.965], [39.219, 41.354]], planned_length: 33.0335, driven_length: 31.6624, optimal_time: 10.5541, step_limit: 64, oracle_steps: 44, min_clearance: 2.2051, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0828, average_visibility: 6.3836, dispersion: 2.5522, characteristic_dimension: 6.3376, tortuosity: 1.0, trap_depth: 0.0, score: 0.3329}
  - name: crossing-hard-034
    dim: 2
    family: crossing
    tier: hard
    step_limit: 59
    start: {position: [41.606, 8.102], heading: -2.966}
    target: {center: [13.003, 17.685], radius: 2.0}
    obstacles:
      - {center: [33.357, 16.895], radius: 2.228, velocity: [-0.318, -0.948]}
      - {center: [27.064, 4.468], radius: 2.595, velocity: [0.318, 0.948]}
      - {center: [24.349, 7.092], radius: 2.41, velocity: [0.318, 0.948]}
      - {center: [26.232, 25.347], radius: 2.571, velocity: [-0.318, -0.948]}
      - {center: [25.138, 28.209], radius: 2.357, velocity: [-0.318, -0.948]}
    oracle: {waypoints: [[41.606, 8.102], [13.003, 17.685]], planned_length: 30.1656, driven_length: 29.2048, optimal_time: 9.7349, step_limit: 59, oracle_steps: 45, min_clearance: 2.1551, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0173, average_visibility: 6.4699, dispersion: 2.4426, characteristic_dimension: 7.2808, tortuosity: 1.0, trap_depth: 0.0, score: 0.3163}
  - name: crossing-hard-035
    dim: 2
    family: crossing
    tier: hard
    step_limit: 60
    start: {position: [10.633, 6.372], heading: 0.711}
    target: {center: [35.815, 25.764], radius: 2.0}
    obstacles:
      - {center: [21.988, 5.976], radius: 2.806, velocity: [-0.61, 0.792]}
      - {center: [27.123, 6.246], radius: 2.423, velocity: [-0.61, 0.792]}
      - {center: [32.773, 7.101], radius: 2.963, velocity: [-0.61, 0.792]}
      - {center: [21.197, 28.045], radius: 2.037, velocity: [0.61, -0.792]}
      - {center: [37.767, 9.106], radius: 2.358, velocity: [-0.61, 0.792]}
    oracle: {waypoints: [[10.633, 6.372], [35.815, 25.764]], planned_length: 31.7834, driven_length: 29.8147, optimal_time: 9.9382, step_limit: 60, oracle_steps: 49, min_clearance: 2.0904, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9595, average_visibility: 6.414, dispersion: 1.8295, characteristic_dimension: 8.9836, tortuosity: 1.0, trap_depth: 0.0, score: 0.2808}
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
    oracle: {waypoints: [[13.326, 32.961], [43.052, 14.413]], planned_length: 35.038, driven_length: 33.1527, optimal_time: 11.0509, step_limit: 67, oracle_steps: 50, min_clearance: 2.1382, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0331, average_visibility: 6.5805, dispersion: 2.4648, characteristic_dimension: 8.3871, tortuosity: 1.0, trap_depth: 0.0, score: 0.2969}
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
    oracle: {waypoints: [[36.83, 39.303], [37.704, 6.725]], planned_length: 32.5897, driven_length: 31.4092, optimal_time: 10.4697, step_limit: 63, oracle_steps: 44, min_clearance: 2.0979, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9199, average_visibility: 6.5447, dispersion: 3.3636, characteristic_dimension: 7.7202, tortuosity: 1.0, trap_depth: 0.0, score: 0.33}
  - name: crossing-hard-038
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [15.247, 20.7], heading: 0.288}
    target: {center: [40.323, 40.115], radius: 2.0}
    obstacles:
      - {center: [28.439, 21.182], radius: 2.33, velocity: [-0.612, 0.791]}
      - {center: [21.239, 36.599], radius: 2.639, velocity: [0.612, -0.791]}
      - {center: [33.794, 24.627], radius: 2.017, velocity: [-0.612, 0.791]}
      - {center: [38.191, 24.421], radius: 2.571, velocity: [-0.612, 0.791]}
      - {center: [25.01, 45.791], radius: 2.482, velocity: [0.612, -0.791]}
    oracle: {waypoints: [[15.247, 20.7], [40.323, 40.115]], planned_length: 31.7135, driven_length: 30.1624, optimal_time: 10.0541, step_limit: 61, oracle_steps: 45, min_clearance: 2.0865, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9555, average_visibility: 6.3207, dispersion: 3.2188, characteristic_dimension: 5.8748, tortuosity: 1.0, trap_depth: 0.0, score: 0.3592}
  - name: crossing-hard-039
    dim: 2
    family: crossing
    tier: hard
    step_limit: 64
    start: {position: [17.122, 7.581], heading: 1.812}
    target: {center: [24.381, 39.714], radius: 2.0}
    obstacles:
      - {center: [26.736, 16.53], radius: 2.157, velocity: [-0.975, 0.22]}
      - {center: [10.679, 24.166], radius: 2.759, velocity: [0.975, -0.22]}
      - {center: [11.845, 25.706], radius: 2.212, velocity: [0.975, -0.22]}
      - {center: [10.34, 31.294], radius: 2.761, velocity: [0.975, -0.22]}
      - {center: [9.722, 35.434], radius: 2.685, velocity: [0.975, -0.22]}
    oracle: {waypoints: [[17.122, 7.581], [24.381, 39.714]], planned_length: 32.9427, driven_length: 31.9601, optimal_time: 10.6534, step_limit: 64, oracle_steps: 48, min_clearance: 2.1028, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9124, average_visibility: 6.5088, dispersion: 2.0, characteristic_dimension: 6.4654, tortuosity: 1.0, trap_depth: 0.0, score: 0.3217}
  - name: crossing-hard-040
    dim: 2
    family: crossing
    tier: hard
    step_limit: 65
    start: {position: [25.537, 14.2], heading: 2.189}
    target: {center: [10.272, 43.779], radius: 2.0}
    obstacles:
      - {center: [15.88, 20.463], radius: 2.656, velocity: [0.889, 0.459]}
      - {center: [11.716, 23.904], radius: 2.058, velocity: [0.889, 0.459]}
      - {center: [7.365, 23.319], radius: 2.921, velocity: [0.889, 0.459]}
      - {center: [24.084, 36.477], radius: 2.51, velocity: [-0.889, -0.459]}
      - {center: [24.839, 42.194], radius: 2.099, velocity: [-0.889, -0.459]}
    oracle: {waypoints: [[25.537, 14.2], [10.272, 43.779]], planned_length: 33.2857, driven_length: 32.0026, optimal_time: 10.6675, step_limit: 65, oracle_steps: 51, min_clearance: 2.0589, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9998, average_visibility: 6.6495, dispersion: 1.3926, characteristic_dimension: 9.0119, tortuosity: 1.0, trap_depth: 0.0, score: 0.2645}
  - name: crossing-hard-041
    dim: 2
    family: crossing
    tier: hard
    step_limit: 61
    start: {position: [33.394, 19.364], heading: 1.999}
    target: {center: [9.362, 39.139], radius: 2.0}
    obstacles:
      - {center: [24.646, 22.493], radius: 2.016, velocity: [0.635, 0.772]}
      - {center: [28.773, 36.108], radius: 2.361, velocity: [-0.635, -0.772]}
      - {center: [26.464, 36.292], radius: 2.321, velocity: [-0.635, -0.772]}
      - {center: [22.793, 39.54], radius: 2.172, velocity: [-0.635, -0.772]}
      - {center: [5.388, 23.799], radius: 2.489, velocity: [0.635, 0.772]}
    oracle: {waypoints: [[33.394, 19.364], [9.362, 39.139]], planned_length: 31.1221, driven_length: 30.0864, optimal_time: 10.0288, step_limit: 61, oracle_steps: 46, min_clearance: 2.2062, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0085, average_visibility: 6.5775, dispersion: 2.4127, characteristic_dimension: 9.0193, tortuosity: 1.0, trap_depth: 0.0, score: 0.287}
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
    oracle: {waypoints: [[10.176, 18.39], [31.429, 44.499]], planned_length: 33.6656, driven_length: 32.1699, optimal_time: 10.7233, step_limit: 65, oracle_steps: 50, min_clearance: 2.1079, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9919, average_visibility: 6.5093, dispersion: 2.2206, characteristic_dimension: 8.9956, tortuosity: 1.0, trap_depth: 0.0, score: 0.2855}
  - name: crossing-hard-043
    dim: 2
    family: crossing
    tier: hard
    step_limit: 62
    start: {position: [7.845, 24.754], heading: -0.055}
    target: {center: [40.405, 22.974], radius: 2.0}
    obstacles:
      - {center: [17.122, 19.361], radius: 2.321, velocity: [0.055, 0.999]}
      - {center: [20.732, 17.892], radius: 2.447, velocity: [0.055, 0.999]}
      - {center: [24.14, 12.963], radius: 2.475, velocity: [0.055, 0.999]}
      - {center: [27.868, 14.273], radius: 2.532, velocity: [0.055, 0.999]}
      - {center: [30.951, 8.118], radius: 2.435, velocity: [0.055, 0.999]}
    oracle: {waypoints: [[7.845, 24.754], [40.405, 22.974]], planned_length: 32.6086, driven_length: 30.9112, optimal_time: 10.3037, step_limit: 62, oracle_steps: 48, min_clearance: 2.1108, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0166, average_visibility: 6.4491, dispersion: 2.1061, characteristic_dimension: 9.0178, tortuosity: 1.0, trap_depth: 0.0, score: 0.2835}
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
    oracle: {waypoints: [[34.103, 10.974], [36.519, 43.426]], planned_length: 32.5418, driven_length: 31.4027, optimal_time: 10.4676, step_limit: 63, oracle_steps: 45, min_clearance: 2.0757, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8959, average_visibility: 6.3491, dispersion: 2.7273, characteristic_dimension: 6.6499, tortuosity: 1.0, trap_depth: 0.0, score: 0.3383}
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
    oracle: {waypoints: [[38.458, 40.358], [27.344, 9.579]], planned_length: 32.7241, driven_length: 31.3875, optimal_time: 10.4625, step_limit: 63, oracle_steps: 47, min_clearance: 2.1817, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0315, average_visibility: 6.5508, dispersion: 2.7273, characteristic_dimension: 7.3617, tortuosity: 1.0, trap_depth: 0.0, score: 0.3187}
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
    oracle: {waypoints: [[29.02, 42.274], [24.69, 9.576]], planned_length: 32.9835, driven_length: 31.8504, optimal_time: 10.6168, step_limit: 64, oracle_steps: 50, min_clearance: 2.0585, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8873, average_visibility: 6.3619, dispersion: 2.8571, characteristic_dimension: 8.843, tortuosity: 1.0, trap_depth: 0.0, score: 0.3078}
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
    oracle: {waypoints: [[37.233, 16.427], [7.091, 31.795]], planned_length: 33.8336, driven_length: 31.9041, optimal_time: 10.6347, step_limit: 64, oracle_steps: 49, min_clearance: 2.1329, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9479, average_visibility: 6.5324, dispersion: 2.365, characteristic_dimension: 8.9686, tortuosity: 1.0, trap_depth: 0.0, score: 0.2897}
  - name: crossing-hard-048
    dim: 2
    family: crossing
    tier: hard
    step_limit: 67
    start: {position: [8.969, 39.502], heading: -0.469}
    target: {center: [41.425, 26.835], radius: 2.0}
    obstacles:
      - {center: [15.348, 28.602], radius: 2.863, velocity: [0.364, 0.932]}
      - {center: [19.544, 27.245], radius: 2.379, velocity: [0.364, 0.932]}
      - {center: [29.251, 42.362], radius: 2.048, velocity: [-0.364, -0.932]}
      - {center: [34.02, 42.213], radius: 2.206, velocity: [-0.364, -0.932]}
      - {center: [27.726, 16.63], radius: 2.096, velocity: [0.364, 0.932]}
    oracle: {waypoints: [[8.969, 39.502], [41.425, 26.835]], planned_length: 34.8403, driven_length: 33.1099, optimal_time: 11.0366, step_limit: 67, oracle_steps: 50, min_clearance: 2.1241, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9713, average_visibility: 6.667, dispersion: 2.2979, characteristic_dimension: 8.9942, tortuosity: 1.0, trap_depth: 0.0, score: 0.284}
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
    oracle: {waypoints: [[41.533, 14.489], [17.039, 33.277]], planned_length: 30.8698, driven_length: 28.9964, optimal_time: 9.6655, step_limit: 58, oracle_steps: 46, min_clearance: 2.1388, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9596, average_visibility: 6.3469, dispersion: 2.496, characteristic_dimension: 5.4926, tortuosity: 1.0, trap_depth: 0.0, score: 0.3492}
