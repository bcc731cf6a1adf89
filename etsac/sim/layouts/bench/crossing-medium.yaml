layouts:
  - name: crossing-medium-000
    dim: 2
    family: crossing
    tier: medium
    step_limit: 66
    start: {position: [15.98, 43.168], heading: -1.714}
    target: {center: [26.296, 10.385], radius: 2.0}
    obstacles:
      - {center: [12.565, 32.491], radius: 2.033, velocity: [0.715, 0.225]}
      - {center: [16.753, 24.384], radius: 2.569, velocity: [0.715, 0.225]}
      - {center: [12.605, 14.108], radius: 2.756, velocity: [0.715, 0.225]}
    oracle: {waypoints: [[15.98, 43.168], [26.296, 10.385]], planned_length: 34.3678, driven_length: 32.8617, optimal_time: 10.9539, step_limit: 66, oracle_steps: 53, min_clearance: 2.0762, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0205, average_visibility: 6.6723, dispersion: 1.9281, characteristic_dimension: 9.0338, tortuosity: 1.0, trap_depth: 0.0, score: 0.2741}
  - name: crossing-medium-001
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [14.204, 5.045], heading: 1.343}
    target: {center: [29.783, 35.854], radius: 2.0}
    obstacles:
      - {center: [24.544, 14.32], radius: 2.118, velocity: [-0.669, 0.338]}
      - {center: [17.179, 22.547], radius: 2.892, velocity: [0.669, -0.338]}
      - {center: [36.538, 22.436], radius: 2.1, velocity: [-0.669, 0.338]}
    oracle: {waypoints: [[14.204, 5.045], [29.783, 35.854]], planned_length: 34.5239, driven_length: 33.4492, optimal_time: 11.1497, step_limit: 67, oracle_steps: 52, min_clearance: 2.0638, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9538, average_visibility: 6.5218, dispersion: 2.4571, characteristic_dimension: 5.7697, tortuosity: 1.0, trap_depth: 0.0, score: 0.3402}
  - name: crossing-medium-002
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [36.878, 10.736], heading: 1.725}
    target: {center: [39.445, 41.118], radius: 2.0}
    obstacles:
      - {center: [45.54, 21.676], radius: 2.448, velocity: [-0.747, 0.063]}
      - {center: [30.266, 26.295], radius: 2.928, velocity: [0.747, -0.063]}
      - {center: [44.557, 30.409], radius: 2.504, velocity: [-0.747, 0.063]}
    oracle: {waypoints: [[36.878, 10.736], [39.445, 41.118]], planned_length: 30.4903, driven_length: 29.0519, optimal_time: 9.684, step_limit: 59, oracle_steps: 51, min_clearance: 2.124, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0048, average_visibility: 6.6113, dispersion: 1.9024, characteristic_dimension: 5.471, tortuosity: 1.0, trap_depth: 0.0, score: 0.3295}
  - name: crossing-medium-003
    dim: 2
    family: crossing
    tier: medium
    step_limit: 57
    start: {position: [28.775, 16.613], heading: 2.476}
    target: {center: [8.137, 38.511], radius: 2.0}
    obstacles:
      - {center: [19.371, 23.789], radius: 2.967, velocity: [0.546, 0.514]}
      - {center: [23.646, 32.731], radius: 2.604, velocity: [-0.546, -0.514]}
      - {center: [5.345, 25.223], radius: 2.135, velocity: [0.546, 0.514]}
    oracle: {waypoints: [[28.775, 16.613], [8.137, 38.511]], planned_length: 30.0907, driven_length: 28.397, optimal_time: 9.4657, step_limit: 57, oracle_steps: 48, min_clearance: 2.1431, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0681, average_visibility: 6.5016, dispersion: 2.4426, characteristic_dimension: 8.4545, tortuosity: 1.0, trap_depth: 0.0, score: 0.2962}
  - name: crossing-medium-004
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [12.031, 27.042], heading: 0.791}
    target: {center: [40.848, 36.782], radius: 2.0}
    obstacles:
      - {center: [22.126, 35.781], radius: 2.364, velocity: [0.24, -0.711]}
      - {center: [24.436, 38.82], radius: 2.231, velocity: [0.24, -0.711]}
      - {center: [34.902, 24.449], radius: 2.602, velocity: [-0.24, 0.711]}
    oracle: {waypoints: [[12.031, 27.042], [40.848, 36.782]], planned_length: 30.4185, driven_length: 29.3587, optimal_time: 9.7862, step_limit: 59, oracle_steps: 48, min_clearance: 2.121, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9971, average_visibility: 6.4655, dispersion: 2.0163, characteristic_dimension: 7.097, tortuosity: 1.0, trap_depth: 0.0, score: 0.3109}
  - name: crossing-medium-005
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [27.113, 31.202], heading: -2.619}
    target: {center: [6.692, 5.319], radius: 2.0}
    obstacles:
      - {center: [19.955, 24.064], radius: 2.14, velocity: [0.589, -0.465]}
      - {center: [21.409, 11.923], radius: 2.953, velocity: [-0.589, 0.465]}
      - {center: [5.086, 18.637], radius: 2.489, velocity: [0.589, -0.465]}
    oracle: {waypoints: [[27.113, 31.202], [6.692, 5.319]], planned_length: 32.9689, driven_length: 31.1995, optimal_time: 10.3998, step_limit: 63, oracle_steps: 47, min_clearance: 2.1355, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9837, average_visibility: 6.4784, dispersion: 2.7218, characteristic_dimension: 6.1223, tortuosity: 1.0, trap_depth: 0.0, score: 0.3405}
  - name: crossing-medium-006
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [39.753, 38.764], heading: -2.209}
    target: {center: [25.193, 11.457], radius: 2.0}
    obstacles:
      - {center: [40.24, 25.6], radius: 2.274, velocity: [-0.662, 0.353]}
      - {center: [28.928, 27.137], radius: 2.54, velocity: [0.662, -0.353]}
      - {center: [18.82, 23.414], radius: 2.246, velocity: [0.662, -0.353]}
    oracle: {waypoints: [[39.753, 38.764], [25.193, 11.457]], planned_length: 30.9462, driven_length: 29.0008, optimal_time: 9.6669, step_limit: 59, oracle_steps: 48, min_clearance: 2.0675, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9436, average_visibility: 6.5937, dispersion: 2.416, characteristic_dimension: 8.2795, tortuosity: 1.0, trap_depth: 0.0, score: 0.2999}
  - name: crossing-medium-007
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [11.982, 25.256], heading: -0.671}
    target: {center: [36.635, 6.478], radius: 2.0}
    obstacles:
      - {center: [19.349, 15.246], radius: 2.756, velocity: [0.454, 0.597]}
      - {center: [26.852, 19.324], radius: 2.973, velocity: [-0.454, -0.597]}
      - {center: [35.693, 20.009], radius: 2.182, velocity: [-0.454, -0.597]}
    oracle: {waypoints: [[11.982, 25.256], [36.635, 6.478]], planned_length: 30.9901, driven_length: 29.8119, optimal_time: 9.9373, step_limit: 60, oracle_steps: 47, min_clearance: 2.0204, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9204, average_visibility: 6.4383, dispersion: 2.56, characteristic_dimension: 5.6624, tortuosity: 1.0, trap_depth: 0.0, score: 0.347}
  - name: crossing-medium-008
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [9.12, 22.806], heading: -0.244}
    target: {center: [43.434, 13.769], radius: 2.0}
    obstacles:
      - {center: [24.064, 27.045], radius: 2.867, velocity: [-0.191, -0.725]}
      - {center: [30.314, 25.998], radius: 2.324, velocity: [-0.191, -0.725]}
      - {center: [34.979, 27.634], radius: 2.713, velocity: [-0.191, -0.725]}
    oracle: {waypoints: [[9.12, 22.806], [43.434, 13.769]], planned_length: 35.4841, driven_length: 33.8988, optimal_time: 11.2996, step_limit: 68, oracle_steps: 56, min_clearance: 2.0575, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9884, average_visibility: 6.6141, dispersion: 1.5105, characteristic_dimension: 8.9925, tortuosity: 1.0, trap_depth: 0.0, score: 0.2684}
  - name: crossing-medium-009
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [41.413, 5.268], heading: 1.757}
    target: {center: [34.3, 37.097], radius: 2.0}
    obstacles:
      - {center: [32.792, 14.164], radius: 2.437, velocity: [0.732, 0.164]}
      - {center: [30.038, 21.323], radius: 2.188, velocity: [0.732, 0.164]}
      - {center: [44.467, 31.566], radius: 2.937, velocity: [-0.732, -0.164]}
    oracle: {waypoints: [[41.413, 5.268], [34.3, 37.097]], planned_length: 32.6141, driven_length: 31.2125, optimal_time: 10.4042, step_limit: 63, oracle_steps: 51, min_clearance: 2.1205, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9979, average_visibility: 6.6795, dispersion: 2.3939, characteristic_dimension: 9.0314, tortuosity: 1.0, trap_depth: 0.0, score: 0.2844}
  - name: crossing-medium-010
    dim: 2
    family: crossing
    tier: medium
    step_limit: 95
    start: {position: [6.744, 7.913], heading: 1.18}
    target: {center: [8.596, 41.025], radius: 2.0}
    obstacles:
      - {center: [10.274, 17.328], radius: 2.77, velocity: [-0.749, 0.042]}
      - {center: [2.517, 25.076], radius: 2.517, velocity: [0.749, -0.042]}
      - {center: [2.85, 31.997], radius: 2.85, velocity: [0.749, -0.042]}
    oracle: {waypoints: [[6.744, 7.913], [14.75, 12.875], [16.125, 15.0], [20.625, 22.0], [22.0, 31.625], [21.375, 34.125], [20.625, 35.25], [13.375, 41.125], [8.596, 41.025]], planned_length: 48.0351, driven_length: 47.1695, optimal_time: 15.7232, step_limit: 95, oracle_steps: 53, min_clearance: 2.7325, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.2645, average_visibility: 6.841, dispersion: 1.2371, characteristic_dimension: 9.2659, tortuosity: 1.4484, trap_depth: 0.0, score: 0.2964}
  - name: crossing-medium-011
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [20.443, 12.014], heading: 1.946}
    target: {center: [14.349, 42.779], radius: 2.0}
    obstacles:
      - {center: [20.948, 24.409], radius: 2.296, velocity: [-0.736, -0.146]}
      - {center: [26.144, 30.041], radius: 2.466, velocity: [-0.736, -0.146]}
      - {center: [7.077, 33.483], radius: 2.35, velocity: [0.736, 0.146]}
    oracle: {waypoints: [[20.443, 12.014], [14.349, 42.779]], planned_length: 31.3627, driven_length: 30.1899, optimal_time: 10.0633, step_limit: 61, oracle_steps: 51, min_clearance: 2.1242, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9889, average_visibility: 6.6532, dispersion: 2.189, characteristic_dimension: 9.031, tortuosity: 1.0, trap_depth: 0.0, score: 0.281}
  - name: crossing-medium-012
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [37.199, 11.509], heading: 1.853}
    target: {center: [30.558, 43.732], radius: 2.0}
    obstacles:
      - {center: [39.891, 25.055], radius: 2.445, velocity: [-0.735, -0.151]}
      - {center: [41.801, 29.455], radius: 2.715, velocity: [-0.735, -0.151]}
      - {center: [39.896, 36.664], radius: 2.548, velocity: [-0.735, -0.151]}
    oracle: {waypoints: [[37.199, 11.509], [30.558, 43.732]], planned_length: 32.9002, driven_length: 31.1016, optimal_time: 10.3672, step_limit: 63, oracle_steps: 50, min_clearance: 2.1387, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0072, average_visibility: 6.6332, dispersion: 1.6692, characteristic_dimension: 9.0074, tortuosity: 1.0, trap_depth: 0.0, score: 0.2704}
  - name: crossing-medium-013
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [15.845, 44.749], heading: -1.428}
    target: {center: [20.717, 10.134], radius: 2.0}
    obstacles:
      - {center: [22.146, 31.892], radius: 2.494, velocity: [-0.743, -0.105]}
      - {center: [13.067, 23.352], radius: 2.962, velocity: [0.743, 0.105]}
      - {center: [32.802, 19.948], radius: 2.86, velocity: [-0.743, -0.105]}
    oracle: {waypoints: [[15.845, 44.749], [20.717, 10.134]], planned_length: 34.9562, driven_length: 33.2981, optimal_time: 11.0994, step_limit: 67, oracle_steps: 56, min_clearance: 2.0679, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9695, average_visibility: 6.5369, dispersion: 2.3404, characteristic_dimension: 8.3005, tortuosity: 1.0, trap_depth: 0.0, score: 0.2986}
  - name: crossing-medium-014
    dim: 2
    family: crossing
    tier: medium
    step_limit: 65
    start: {position: [44.83, 16.736], heading: -2.795}
    target: {center: [11.854, 9.556], radius: 2.0}
    obstacles:
      - {center: [35.298, 8.921], radius: 2.003, velocity: [-0.16, 0.733]}
      - {center: [25.109, 20.425], radius: 2.646, velocity: [0.16, -0.733]}
      - {center: [23.089, 2.357], radius: 2.357, velocity: [-0.16, 0.733]}
    oracle: {waypoints: [[44.83, 16.736], [11.854, 9.556]], planned_length: 33.7486, driven_length: 32.0999, optimal_time: 10.7, step_limit: 65, oracle_steps: 48, min_clearance: 2.0302, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9453, average_visibility: 6.5093, dispersion: 2.6912, characteristic_dimension: 6.9941, tortuosity: 1.0, trap_depth: 0.0, score: 0.3271}
  - name: crossing-medium-015
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [42.341, 10.712], heading: 2.388}
    target: {center: [25.682, 36.107], radius: 2.0}
    obstacles:
      - {center: [39.993, 20.847], radius: 2.954, velocity: [-0.627, -0.411]}
      - {center: [29.693, 20.18], radius: 2.621, velocity: [0.627, 0.411]}
      - {center: [21.507, 23.882], radius: 2.479, velocity: [0.627, 0.411]}
    oracle: {waypoints: [[42.341, 10.712], [25.682, 36.107]], planned_length: 30.3715, driven_length: 29.0853, optimal_time: 9.6951, step_limit: 59, oracle_steps: 47, min_clearance: 2.1456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0223, average_visibility: 6.4214, dispersion: 2.7642, characteristic_dimension: 6.6078, tortuosity: 1.0, trap_depth: 0.0, score: 0.3342}
  - name: crossing-medium-016
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [17.072, 44.474], heading: -2.088}
    target: {center: [7.665, 10.334], radius: 2.0}
    obstacles:
      - {center: [17.154, 34.672], radius: 2.69, velocity: [-0.723, 0.199]}
      - {center: [22.436, 23.837], radius: 2.882, velocity: [-0.723, 0.199]}
      - {center: [22.098, 14.767], radius: 2.525, velocity: [-0.723, 0.199]}
    oracle: {waypoints: [[17.072, 44.474], [7.665, 10.334]], planned_length: 35.4123, driven_length: 33.6884, optimal_time: 11.2295, step_limit: 68, oracle_steps: 58, min_clearance: 2.1263, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0174, average_visibility: 6.5534, dispersion: 2.4755, characteristic_dimension: 9.0328, tortuosity: 1.0, trap_depth: 0.0, score: 0.2885}
  - name: crossing-medium-017
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [41.161, 31.172], heading: -2.411}
    target: {center: [8.876, 23.692], radius: 2.0}
    obstacles:
      - {center: [32.409, 27.415], radius: 2.112, velocity: [-0.169, 0.731]}
      - {center: [26.08, 18.503], radius: 2.685, velocity: [-0.169, 0.731]}
      - {center: [18.154, 32.802], radius: 2.001, velocity: [0.169, -0.731]}
    oracle: {waypoints: [[41.161, 31.172], [8.876, 23.692]], planned_length: 33.1402, driven_length: 31.3003, optimal_time: 10.4334, step_limit: 63, oracle_steps: 51, min_clearance: 2.0143, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8957, average_visibility: 6.6398, dispersion: 1.9104, characteristic_dimension: 8.9293, tortuosity: 1.0, trap_depth: 0.0, score: 0.2799}
  - name: crossing-medium-018
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [19.258, 41.656], heading: -1.456}
    target: {center: [34.93, 12.618], radius: 2.0}
    obstacles:
      - {center: [30.068, 35.778], radius: 2.934, velocity: [-0.66, -0.356]}
      - {center: [35.008, 30.64], radius: 2.627, velocity: [-0.66, -0.356]}
      - {center: [38.187, 25.723], radius: 2.468, velocity: [-0.66, -0.356]}
    oracle: {waypoints: [[19.258, 41.656], [34.93, 12.618]], planned_length: 32.9972, driven_length: 31.8077, optimal_time: 10.6026, step_limit: 64, oracle_steps: 54, min_clearance: 2.0836, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0377, average_visibility: 6.6221, dispersion: 1.6992, characteristic_dimension: 9.0701, tortuosity: 1.0, trap_depth: 0.0, score: 0.2695}
  - name: crossing-medium-019
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [42.358, 14.081], heading: 2.497}
    target: {center: [17.056, 37.689], radius: 2.0}
    obstacles:
      - {center: [37.608, 23.89], radius: 2.436, velocity: [-0.512, -0.548]}
      - {center: [32.661, 30.186], radius: 2.721, velocity: [-0.512, -0.548]}
      - {center: [16.222, 25.114], radius: 2.016, velocity: [0.512, 0.548]}
    oracle: {waypoints: [[42.358, 14.081], [17.056, 37.689]], planned_length: 34.6053, driven_length: 33.6051, optimal_time: 11.2017, step_limit: 68, oracle_steps: 47, min_clearance: 2.1447, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0392, average_visibility: 6.6072, dispersion: 2.3571, characteristic_dimension: 9.0942, tortuosity: 1.0, trap_depth: 0.0, score: 0.2831}
  - name: crossing-medium-020
    dim: 2
    family: crossing
    tier: medium
    step_limit: 69
    start: {position: [10.049, 36.238], heading: 0.604}
    target: {center: [44.775, 43.589], radius: 2.0}
    obstacles:
      - {center: [19.116, 43.229], radius: 2.121, velocity: [0.155, -0.734]}
      - {center: [28.362, 47.153], radius: 2.847, velocity: [0.155, -0.734]}
      - {center: [32.837, 47.288], radius: 2.712, velocity: [0.155, -0.734]}
    oracle: {waypoints: [[10.049, 36.238], [44.775, 43.589]], planned_length: 35.4955, driven_length: 34.0891, optimal_time: 11.363, step_limit: 69, oracle_steps: 49, min_clearance: 2.0804, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9692, average_visibility: 6.6807, dispersion: 1.9301, characteristic_dimension: 8.9957, tortuosity: 1.0, trap_depth: 0.0, score: 0.2761}
  - name: crossing-medium-021
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [11.457, 14.005], heading: 0.253}
    target: {center: [41.246, 28.771], radius: 2.0}
    obstacles:
      - {center: [20.317, 22.947], radius: 2.828, velocity: [0.333, -0.672]}
      - {center: [22.729, 27.67], radius: 2.557, velocity: [0.333, -0.672]}
      - {center: [36.82, 14.79], radius: 2.799, velocity: [-0.333, 0.672]}
    oracle: {waypoints: [[11.457, 14.005], [41.246, 28.771]], planned_length: 33.2478, driven_length: 31.7816, optimal_time: 10.5939, step_limit: 64, oracle_steps: 51, min_clearance: 2.1236, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0008, average_visibility: 6.445, dispersion: 2.0597, characteristic_dimension: 7.9714, tortuosity: 1.0, trap_depth: 0.0, score: 0.299}
  - name: crossing-medium-022
    dim: 2
    family: crossing
    tier: medium
    step_limit: 58
    start: {position: [42.598, 36.07], heading: -1.771}
    target: {center: [40.184, 5.463], radius: 2.0}
    obstacles:
      - {center: [34.754, 26.391], radius: 2.014, velocity: [0.748, -0.059]}
      - {center: [47.92, 17.809], radius: 2.08, velocity: [-0.748, 0.059]}
      - {center: [30.803, 13.789], radius: 2.251, velocity: [0.748, -0.059]}
    oracle: {waypoints: [[42.598, 36.07], [40.184, 5.463]], planned_length: 30.702, driven_length: 28.8039, optimal_time: 9.6013, step_limit: 58, oracle_steps: 49, min_clearance: 2.0607, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9435, average_visibility: 6.6735, dispersion: 2.7419, characteristic_dimension: 8.9484, tortuosity: 1.0, trap_depth: 0.0, score: 0.2947}
  - name: crossing-medium-023
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [14.261, 13.983], heading: 0.89}
    target: {center: [26.951, 41.893], radius: 2.0}
    obstacles:
      - {center: [16.559, 25.534], radius: 2.194, velocity: [0.683, -0.31]}
      - {center: [28.802, 25.935], radius: 2.071, velocity: [-0.683, 0.31]}
      - {center: [33.781, 28.466], radius: 2.19, velocity: [-0.683, 0.31]}
    oracle: {waypoints: [[14.261, 13.983], [26.951, 41.893]], planned_length: 30.6595, driven_length: 29.6654, optimal_time: 9.8885, step_limit: 60, oracle_steps: 52, min_clearance: 2.0989, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9588, average_visibility: 6.556, dispersion: 2.0161, characteristic_dimension: 9.0002, tortuosity: 1.0, trap_depth: 0.0, score: 0.2811}
  - name: crossing-medium-024
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [11.694, 22.502], heading: 0.76}
    target: {center: [39.91, 34.565], radius: 2.0}
    obstacles:
      - {center: [20.003, 33.416], radius: 2.448, velocity: [0.295, -0.69]}
      - {center: [30.076, 21.312], radius: 2.442, velocity: [-0.295, 0.69]}
      - {center: [34.551, 24.666], radius: 2.422, velocity: [-0.295, 0.69]}
    oracle: {waypoints: [[11.694, 22.502], [39.91, 34.565]], planned_length: 30.6865, driven_length: 29.7615, optimal_time: 9.9205, step_limit: 60, oracle_steps: 49, min_clearance: 2.1003, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0022, average_visibility: 6.5947, dispersion: 1.8871, characteristic_dimension: 5.8916, tortuosity: 1.0, trap_depth: 0.0, score: 0.3233}
  - name: crossing-medium-025
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [14.742, 41.886], heading: -1.079}
    target: {center: [28.845, 14.341], radius: 2.0}
    obstacles:
      - {center: [22.857, 32.135], radius: 2.051, velocity: [-0.668, -0.342]}
      - {center: [16.768, 22.452], radius: 2.379, velocity: [0.668, 0.342]}
      - {center: [33.357, 28.544], radius: 2.6, velocity: [-0.668, -0.342]}
    oracle: {waypoints: [[14.742, 41.886], [28.845, 14.341]], planned_length: 30.9455, driven_length: 29.897, optimal_time: 9.9657, step_limit: 60, oracle_steps: 51, min_clearance: 2.1156, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9562, average_visibility: 6.592, dispersion: 2.192, characteristic_dimension: 7.9401, tortuosity: 1.0, trap_depth: 0.0, score: 0.3}
  - name: crossing-medium-026
    dim: 2
    family: crossing
    tier: medium
    step_limit: 65
    start: {position: [22.807, 37.671], heading: -1.945}
    target: {center: [7.576, 8.085], radius: 2.0}
    obstacles:
      - {center: [20.975, 25.012], radius: 2.485, velocity: [-0.667, 0.343]}
      - {center: [23.002, 17.142], radius: 2.622, velocity: [-0.667, 0.343]}
      - {center: [20.494, 11.555], radius: 2.124, velocity: [-0.667, 0.343]}
    oracle: {waypoints: [[22.807, 37.671], [7.576, 8.085]], planned_length: 33.2763, driven_length: 32.1052, optimal_time: 10.7017, step_limit: 65, oracle_steps: 53, min_clearance: 2.1372, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0369, average_visibility: 6.6249, dispersion: 2.0296, characteristic_dimension: 9.0496, tortuosity: 1.0, trap_depth: 0.0, score: 0.2766}
  - name: crossing-medium-027
    dim: 2
    family: crossing
    tier: medium
    step_limit: 66
    start: {position: [31.41, 33.548], heading: -2.347}
    target: {center: [11.821, 5.061], radius: 2.0}
    obstacles:
      - {center: [19.331, 29.02], radius: 2.813, velocity: [0.618, -0.425]}
      - {center: [28.323, 16.181], radius: 2.623, velocity: [-0.618, 0.425]}
      - {center: [27.733, 6.733], radius: 2.348, velocity: [-0.618, 0.425]}
    oracle: {waypoints: [[31.41, 33.548], [11.821, 5.061]], planned_length: 34.5722, driven_length: 32.9925, optimal_time: 10.9975, step_limit: 66, oracle_steps: 56, min_clearance: 2.0537, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9254, average_visibility: 6.5894, dispersion: 2.4714, characteristic_dimension: 7.8072, tortuosity: 1.0, trap_depth: 0.0, score: 0.3089}
  - name: crossing-medium-028
    dim: 2
    family: crossing
    tier: medium
    step_limit: 65
    start: {position: [29.246, 41.684], heading: -1.697}
    target: {center: [31.726, 8.387], radius: 2.0}
    obstacles:
      - {center: [26.857, 28.776], radius: 2.637, velocity: [0.748, 0.056]}
      - {center: [22.111, 22.796], radius: 2.908, velocity: [0.748, 0.056]}
      - {center: [37.771, 19.21], radius: 2.408, velocity: [-0.748, -0.056]}
    oracle: {waypoints: [[29.246, 41.684], [31.726, 8.387]], planned_length: 33.3892, driven_length: 32.0777, optimal_time: 10.6926, step_limit: 65, oracle_steps: 51, min_clearance: 2.0989, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0424, average_visibility: 6.6515, dispersion: 2.0, characteristic_dimension: 9.0244, tortuosity: 1.0, trap_depth: 0.0, score: 0.2756}
  - name: crossing-medium-029
    dim: 2
    family: crossing
    tier: medium
    step_limit: 63
    start: {position: [8.784, 39.283], heading: -0.643}
    target: {center: [29.4, 14.142], radius: 2.0}
    obstacles:
      - {center: [18.882, 34.169], radius: 2.904, velocity: [-0.58, -0.476]}
      - {center: [12.662, 21.505], radius: 2.422, velocity: [0.58, 0.476]}
      - {center: [16.192, 14.406], radius: 2.105, velocity: [0.58, 0.476]}
    oracle: {waypoints: [[8.784, 39.283], [29.4, 14.142]], planned_length: 32.5129, driven_length: 31.0788, optimal_time: 10.3596, step_limit: 63, oracle_steps: 50, min_clearance: 2.0381, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9546, average_visibility: 6.5279, dispersion: 2.5303, characteristic_dimension: 7.7578, tortuosity: 1.0, trap_depth: 0.0, score: 0.3114}
  - name: crossing-medium-030
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [16.363, 33.423], heading: -0.502}
    target: {center: [44.84, 18.64], radius: 2.0}
    obstacles:
      - {center: [26.711, 32.731], radius: 2.612, velocity: [-0.346, -0.666]}
      - {center: [36.627, 33.433], radius: 2.743, velocity: [-0.346, -0.666]}
      - {center: [31.19, 11.448], radius: 2.789, velocity: [0.346, 0.666]}
    oracle: {waypoints: [[16.363, 33.423], [44.84, 18.64]], planned_length: 32.0855, driven_length: 30.411, optimal_time: 10.137, step_limit: 61, oracle_steps: 55, min_clearance: 1.9958, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8732, average_visibility: 6.3807, dispersion: 2.6769, characteristic_dimension: 6.916, tortuosity: 1.0, trap_depth: 0.0, score: 0.3332}
  - name: crossing-medium-031
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [36.284, 16.133], heading: 1.682}
    target: {center: [23.953, 44.222], radius: 2.0}
    obstacles:
      - {center: [34.515, 28.289], radius: 2.191, velocity: [-0.687, -0.301]}
      - {center: [26.214, 28.406], radius: 2.56, velocity: [0.687, 0.301]}
      - {center: [19.629, 33.958], radius: 2.195, velocity: [0.687, 0.301]}
    oracle: {waypoints: [[36.284, 16.133], [23.953, 44.222]], planned_length: 30.6765, driven_length: 29.0441, optimal_time: 9.6814, step_limit: 59, oracle_steps: 40, min_clearance: 2.16, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0196, average_visibility: 6.4522, dispersion: 2.7258, characteristic_dimension: 5.0713, tortuosity: 1.0, trap_depth: 0.0, score: 0.356}
  - name: crossing-medium-032
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [26.341, 9.23], heading: 2.063}
    target: {center: [26.9, 39.513], radius: 2.0}
    obstacles:
      - {center: [19.946, 19.496], radius: 2.617, velocity: [0.75, -0.014]}
      - {center: [17.573, 24.944], radius: 2.978, velocity: [0.75, -0.014]}
      - {center: [37.289, 29.946], radius: 2.022, velocity: [-0.75, 0.014]}
    oracle: {waypoints: [[26.341, 9.23], [26.9, 39.513]], planned_length: 30.2882, driven_length: 29.0031, optimal_time: 9.6677, step_limit: 59, oracle_steps: 52, min_clearance: 2.1049, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9563, average_visibility: 6.4708, dispersion: 2.1301, characteristic_dimension: 7.4393, tortuosity: 1.0, trap_depth: 0.0, score: 0.3092}
  - name: crossing-medium-033
    dim: 2
    family: crossing
    tier: medium
    step_limit: 57
    start: {position: [27.199, 36.594], heading: -2.447}
    target: {center: [14.496, 9.146], radius: 2.0}
    obstacles:
      - {center: [16.575, 28.144], radius: 2.524, velocity: [0.681, -0.315]}
      - {center: [16.649, 25.096], radius: 2.406, velocity: [0.681, -0.315]}
      - {center: [27.769, 10.647], radius: 2.647, velocity: [-0.681, 0.315]}
    oracle: {waypoints: [[27.199, 36.594], [14.496, 9.146]], planned_length: 30.245, driven_length: 28.4597, optimal_time: 9.4866, step_limit: 57, oracle_steps: 49, min_clearance: 2.1082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9681, average_visibility: 6.5741, dispersion: 1.9344, characteristic_dimension: 8.9813, tortuosity: 1.0, trap_depth: 0.0, score: 0.279}
  - name: crossing-medium-034
    dim: 2
    family: crossing
    tier: medium
    step_limit: 59
    start: {position: [9.123, 10.71], heading: 0.911}
    target: {center: [21.289, 38.858], radius: 2.0}
    obstacles:
      - {center: [7.928, 23.713], radius: 2.95, velocity: [0.688, -0.298]}
      - {center: [11.074, 27.884], radius: 2.735, velocity: [0.688, -0.298]}
      - {center: [28.203, 25.953], radius: 2.349, velocity: [-0.688, 0.298]}
    oracle: {waypoints: [[9.123, 10.71], [21.289, 38.858]], planned_length: 30.6647, driven_length: 29.4732, optimal_time: 9.8244, step_limit: 59, oracle_steps: 51, min_clearance: 2.0216, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9621, average_visibility: 6.5527, dispersion: 1.9516, characteristic_dimension: 8.9773, tortuosity: 1.0, trap_depth: 0.0, score: 0.2801}
  - name: crossing-medium-035
    dim: 2
    family: crossing
    tier: medium
    step_limit: 69
    start: {position: [20.155, 43.317], heading: -1.363}
    target: {center: [15.537, 7.971], radius: 2.0}
    obstacles:
      - {center: [12.145, 31.183], radius: 2.341, velocity: [0.744, -0.097]}
      - {center: [24.637, 23.925], radius: 2.095, velocity: [-0.744, 0.097]}
      - {center: [5.264, 17.758], radius: 2.276, velocity: [0.744, -0.097]}
    oracle: {waypoints: [[20.155, 43.317], [15.537, 7.971]], planned_length: 35.6464, driven_length: 34.4623, optimal_time: 11.4874, step_limit: 69, oracle_steps: 51, min_clearance: 2.1194, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9637, average_visibility: 6.6168, dispersion: 2.3056, characteristic_dimension: 7.5936, tortuosity: 1.0, trap_depth: 0.0, score: 0.3068}
  - name: crossing-medium-036
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [35.756, 12.031], heading: 2.31}
    target: {center: [26.75, 41.296], radius: 2.0}
    obstacles:
      - {center: [29.578, 21.316], radius: 2.947, velocity: [0.717, 0.221]}
      - {center: [21.424, 25.554], radius: 2.454, velocity: [0.717, 0.221]}
      - {center: [40.28, 34.889], radius: 2.654, velocity: [-0.717, -0.221]}
    oracle: {waypoints: [[35.756, 12.031], [26.75, 41.296]], planned_length: 30.6194, driven_length: 29.5629, optimal_time: 9.8543, step_limit: 60, oracle_steps: 52, min_clearance: 2.0304, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9623, average_visibility: 6.4153, dispersion: 2.5161, characteristic_dimension: 5.1986, tortuosity: 1.0, trap_depth: 0.0, score: 0.3524}
  - name: crossing-medium-037
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [18.911, 14.935], heading: 1.873}
    target: {center: [8.664, 44.436], radius: 2.0}
    obstacles:
      - {center: [17.955, 26.244], radius: 2.82, velocity: [-0.708, -0.246]}
      - {center: [5.604, 28.877], radius: 2.465, velocity: [0.708, 0.246]}
      - {center: [19.063, 39.266], radius: 2.383, velocity: [-0.708, -0.246]}
    oracle: {waypoints: [[18.911, 14.935], [8.664, 44.436]], planned_length: 31.23, driven_length: 30.111, optimal_time: 10.037, step_limit: 61, oracle_steps: 47, min_clearance: 2.1004, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9628, average_visibility: 6.5293, dispersion: 2.7302, characteristic_dimension: 7.7081, tortuosity: 1.0, trap_depth: 0.0, score: 0.3161}
  - name: crossing-medium-038
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [30.438, 8.845], heading: 2.889}
    target: {center: [5.092, 26.267], radius: 2.0}
    obstacles:
      - {center: [23.384, 19.87], radius: 2.671, velocity: [-0.425, -0.618]}
      - {center: [21.063, 25.46], radius: 2.139, velocity: [-0.425, -0.618]}
      - {center: [9.012, 15.094], radius: 2.689, velocity: [0.425, 0.618]}
    oracle: {waypoints: [[30.438, 8.845], [5.092, 26.267]], planned_length: 30.7562, driven_length: 29.6177, optimal_time: 9.8726, step_limit: 60, oracle_steps: 47, min_clearance: 2.1519, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0445, average_visibility: 6.5494, dispersion: 2.368, characteristic_dimension: 7.5542, tortuosity: 1.0, trap_depth: 0.0, score: 0.3079}
  - name: crossing-medium-039
    dim: 2
    family: crossing
    tier: medium
    step_limit: 91
    start: {position: [44.192, 9.813], heading: 1.976}
    target: {center: [38.568, 42.892], radius: 2.0}
    obstacles:
      - {center: [39.849, 20.108], radius: 2.505, velocity: [0.739, 0.126]}
      - {center: [33.689, 25.193], radius: 2.375, velocity: [0.739, 0.126]}
      - {center: [47.411, 35.567], radius: 2.589, velocity: [-0.739, -0.126]}
    oracle: {waypoints: [[44.192, 9.813], [29.25, 21.25], [28.0, 23.625], [27.875, 26.125], [28.875, 35.375], [30.125, 37.5], [38.125, 42.875], [38.568, 42.892]], planned_length: 45.8543, driven_length: 45.3939, optimal_time: 15.1313, step_limit: 91, oracle_steps: 49, min_clearance: 2.6984, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 2.3314, average_visibility: 6.8539, dispersion: 1.0378, characteristic_dimension: 9.3356, tortuosity: 1.3666, trap_depth: 0.0, score: 0.282}
  - name: crossing-medium-040
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [12.384, 11.051], heading: 0.245}
    target: {center: [43.242, 25.764], radius: 2.0}
    obstacles:
      - {center: [25.636, 9.616], radius: 2.4, velocity: [-0.323, 0.677]}
      - {center: [23.765, 26.596], radius: 2.528, velocity: [0.323, -0.677]}
      - {center: [27.714, 32.257], radius: 2.962, velocity: [0.323, -0.677]}
    oracle: {waypoints: [[12.384, 11.051], [43.242, 25.764]], planned_length: 34.1861, driven_length: 33.1854, optimal_time: 11.0618, step_limit: 67, oracle_steps: 58, min_clearance: 2.0662, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.967, average_visibility: 6.499, dispersion: 2.1014, characteristic_dimension: 7.6167, tortuosity: 1.0, trap_depth: 0.0, score: 0.3049}
  - name: crossing-medium-041
    dim: 2
    family: crossing
    tier: medium
    step_limit: 64
    start: {position: [38.435, 29.095], heading: -2.785}
    target: {center: [5.908, 33.061], radius: 2.0}
    obstacles:
      - {center: [29.506, 37.25], radius: 2.749, velocity: [-0.091, -0.744]}
      - {center: [21.876, 24.466], radius: 2.604, velocity: [0.091, 0.744]}
      - {center: [12.172, 22.29], radius: 2.625, velocity: [0.091, 0.744]}
    oracle: {waypoints: [[38.435, 29.095], [5.908, 33.061]], planned_length: 32.7679, driven_length: 31.5354, optimal_time: 10.5118, step_limit: 64, oracle_steps: 54, min_clearance: 2.0535, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8915, average_visibility: 6.6919, dispersion: 2.2556, characteristic_dimension: 8.1744, tortuosity: 1.0, trap_depth: 0.0, score: 0.2974}
  - name: crossing-medium-042
    dim: 2
    family: crossing
    tier: medium
    step_limit: 62
    start: {position: [42.593, 23.404], heading: 2.956}
    target: {center: [11.87, 32.584], radius: 2.0}
    obstacles:
      - {center: [33.406, 24.303], radius: 2.342, velocity: [0.215, 0.719]}
      - {center: [22.525, 20.736], radius: 2.311, velocity: [0.215, 0.719]}
      - {center: [21.013, 37.556], radius: 2.293, velocity: [-0.215, -0.719]}
    oracle: {waypoints: [[42.593, 23.404], [11.87, 32.584]], planned_length: 32.0652, driven_length: 30.7077, optimal_time: 10.2359, step_limit: 62, oracle_steps: 47, min_clearance: 2.0541, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9752, average_visibility: 6.6129, dispersion: 2.3385, characteristic_dimension: 8.8762, tortuosity: 1.0, trap_depth: 0.0, score: 0.2878}
  - name: crossing-medium-043
    dim: 2
    family: crossing
    tier: medium
    step_limit: 62
    start: {position: [9.02, 12.378], heading: 1.67}
    target: {center: [20.306, 42.292], radius: 2.0}
    obstacles:
      - {center: [6.461, 24.7], radius: 2.242, velocity: [0.702, -0.265]}
      - {center: [19.393, 25.041], radius: 2.595, velocity: [-0.702, 0.265]}
      - {center: [29.176, 30.56], radius: 2.466, velocity: [-0.702, 0.265]}
    oracle: {waypoints: [[9.02, 12.378], [20.306, 42.292]], planned_length: 31.9722, driven_length: 30.9801, optimal_time: 10.3267, step_limit: 62, oracle_steps: 53, min_clearance: 2.0898, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9633, average_visibility: 6.5816, dispersion: 2.3101, characteristic_dimension: 7.8172, tortuosity: 1.0, trap_depth: 0.0, score: 0.3044}
  - name: crossing-medium-044
    dim: 2
    family: crossing
    tier: medium
    step_limit: 62
    start: {position: [35.072, 44.089], heading: -1.565}
    target: {center: [37.398, 12.446], radius: 2.0}
    obstacles:
      - {center: [41.217, 34.655], radius: 2.763, velocity: [-0.748, -0.055]}
      - {center: [28.566, 26.283], radius: 2.364, velocity: [0.748, 0.055]}
      - {center: [25.509, 19.059], radius: 2.851, velocity: [0.748, 0.055]}
    oracle: {waypoints: [[35.072, 44.089], [37.398, 12.446]], planned_length: 31.7284, driven_length: 30.712, optimal_time: 10.2373, step_limit: 62, oracle_steps: 51, min_clearance: 2.1232, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0162, average_visibility: 6.4583, dispersion: 2.7031, characteristic_dimension: 8.3782, tortuosity: 1.0, trap_depth: 0.0, score: 0.3054}
  - name: crossing-medium-045
    dim: 2
    family: crossing
    tier: medium
    step_limit: 60
    start: {position: [20.479, 8.62], heading: 2.115}
    target: {center: [18.651, 39.926], radius: 2.0}
    obstacles:
      - {center: [14.217, 20.996], radius: 2.732, velocity: [0.749, 0.044]}
      - {center: [9.994, 26.034], radius: 2.171, velocity: [0.749, 0.044]}
      - {center: [27.5, 33.199], radius: 2.209, velocity: [-0.749, -0.044]}
    oracle: {waypoints: [[20.479, 8.62], [18.651, 39.926]], planned_length: 31.3593, driven_length: 29.5853, optimal_time: 9.8618, step_limit: 60, oracle_steps: 49, min_clearance: 2.159, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0226, average_visibility: 6.5919, dispersion: 2.1102, characteristic_dimension: 8.8766, tortuosity: 1.0, trap_depth: 0.0, score: 0.2821}
  - name: crossing-medium-046
    dim: 2
    family: crossing
    tier: medium
    step_limit: 67
    start: {position: [38.257, 29.433], heading: -2.517}
    target: {center: [8.846, 10.301], radius: 2.0}
    obstacles:
      - {center: [30.942, 19.909], radius: 2.649, velocity: [-0.409, 0.629]}
      - {center: [18.04, 27.047], radius: 2.251, velocity: [0.409, -0.629]}
      - {center: [24.883, 6.057], radius: 2.731, velocity: [-0.409, 0.629]}
    oracle: {waypoints: [[38.257, 29.433], [8.846, 10.301]], planned_length: 35.0862, driven_length: 33.4103, optimal_time: 11.1368, step_limit: 67, oracle_steps: 56, min_clearance: 2.0232, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.949, average_visibility: 6.4878, dispersion: 2.3239, characteristic_dimension: 7.6905, tortuosity: 1.0, trap_depth: 0.0, score: 0.3093}
  - name: crossing-medium-047
    dim: 2
    family: crossing
    tier: medium
    step_limit: 57
    start: {position: [24.038, 43.882], heading: -0.912}
    target: {center: [34.597, 15.667], radius: 2.0}
    obstacles:
      - {center: [24.618, 32.016], radius: 2.309, velocity: [0.702, 0.263]}
      - {center: [25.779, 28.389], radius: 2.126, velocity: [0.702, 0.263]}
      - {center: [42.254, 28.043], radius: 2.102, velocity: [-0.702, -0.263]}
    oracle: {waypoints: [[24.038, 43.882], [34.597, 15.667]], planned_length: 30.126, driven_length: 28.3449, optimal_time: 9.4483, step_limit: 57, oracle_steps: 50, min_clearance: 2.0833, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9419, average_visibility: 6.5871, dispersion: 1.8689, characteristic_dimension: 8.9629, tortuosity: 1.0, trap_depth: 0.0, score: 0.2784}
  - name: crossing-medium-048
    dim: 2
    family: crossing
    tier: medium
    step_limit: 61
    start: {position: [36.766, 30.435], heading: 2.797}
    target: {center: [5.749, 30.92], radius: 2.0}
    obstacles:
      - {center: [27.275, 25.818], radius: 2.87, velocity: [0.012, 0.75]}
      - {center: [20.544, 21.945], radius: 2.867, velocity: [0.012, 0.75]}
      - {center: [16.051, 42.127], radius: 2.693, velocity: [-0.012, -0.75]}
    oracle: {waypoints: [[36.766, 30.435], [5.749, 30.92]], planned_length: 31.0208, driven_length: 30.0559, optimal_time: 10.0186, step_limit: 61, oracle_steps: 53, min_clearance: 2.0791, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9562, average_visibility: 6.368, dispersion: 2.6667, characteristic_dimension: 6.2777, tortuosity: 1.0, trap_depth: 0.0, score: 0.3405}
  - name: crossing-medium-049
    dim: 2
    family: crossing
    tier: medium
    step_limit: 68
    start: {position: [39.677, 42.786], heading: -2.908}
    target: {center: [5.46, 32.696], radius: 2.0}
    obstacles:
      - {center: [27.721, 46.13], radius: 2.754, velocity: [0.212, -0.719]}
      - {center: [22.043, 42.481], radius: 2.674, velocity: [0.212, -0.719]}
      - {center: [16.78, 21.062], radius: 2.338, velocity: [-0.212, 0.719]}
    oracle: {waypoints: [[39.677, 42.786], [5.46, 32.696]], planned_length: 35.6737, driven_length: 33.9123, optimal_time: 11.3041, step_limit: 68, oracle_steps: 57, min_clearance: 2.1483, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9876, average_visibility: 6.6333, dispersion: 1.9028, characteristic_dimension: 9.0316, tortuosity: 1.0, trap_depth: 0.0, score: 0.2755}
