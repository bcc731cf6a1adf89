layouts:
  - name: crossing3d-medium-000
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [38.345, 8.954, 29.676], heading: 1.782, pitch: 0.0}
    target: {center: [20.418, 36.463, 37.158], radius: 2.0}
    obstacles:
      - {center: [36.676, 21.298, 36.98], radius: 2.028, velocity: [-0.535, -0.218, -0.478]}
      - {center: [24.655, 17.962, 35.896], radius: 2.828, velocity: [0.545, 0.432, -0.281]}
      - {center: [32.504, 31.309, 41.805], radius: 2.875, velocity: [-0.518, -0.2, -0.504]}
    oracle: {waypoints: [[38.345, 8.954, 29.676], [20.418, 36.463, 37.158]], planned_length: 33.6764, driven_length: 32.1554, optimal_time: 10.7185, step_limit: 65, oracle_steps: 50, min_clearance: 2.1617, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0106, average_visibility: 6.8424, dispersion: 0.8382, characteristic_dimension: 9.0752, tortuosity: 1.0, trap_depth: 0.0, score: 0.247}
  - name: crossing3d-medium-001
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 64
    start: {position: [27.43, 41.251, 25.003], heading: -1.637, pitch: 0.0}
    target: {center: [19.089, 9.318, 26.717], radius: 2.0}
    obstacles:
      - {center: [28.311, 31.427, 25.742], radius: 2.802, velocity: [-0.724, 0.186, -0.057]}
      - {center: [28.945, 24.332, 22.29], radius: 2.151, velocity: [-0.613, 0.181, 0.393]}
      - {center: [13.905, 21.447, 26.117], radius: 2.943, velocity: [0.726, -0.189, 0.005]}
    oracle: {waypoints: [[27.43, 41.251, 25.003], [19.089, 9.318, 26.717]], planned_length: 33.0489, driven_length: 31.5963, optimal_time: 10.5321, step_limit: 64, oracle_steps: 46, min_clearance: 2.1494, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0674, average_visibility: 6.7789, dispersion: 1.2139, characteristic_dimension: 9.0864, tortuosity: 1.0, trap_depth: 0.0, score: 0.2545}
  - name: crossing3d-medium-002
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 64
    start: {position: [20.748, 9.618, 26.782], heading: 0.97, pitch: 0.0}
    target: {center: [32.81, 39.271, 36.44], radius: 2.0}
    obstacles:
      - {center: [21.614, 19.977, 36.516], radius: 2.315, velocity: [0.374, 0.058, -0.647]}
      - {center: [33.963, 22.213, 35.539], radius: 2.785, velocity: [-0.592, 0.341, -0.309]}
      - {center: [40.869, 29.495, 28.719], radius: 2.495, velocity: [-0.657, 0.161, 0.325]}
    oracle: {waypoints: [[20.748, 9.618, 26.782], [32.81, 39.271, 36.44]], planned_length: 33.4375, driven_length: 31.9046, optimal_time: 10.6349, step_limit: 64, oracle_steps: 53, min_clearance: 2.313, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.134, average_visibility: 6.8679, dispersion: 1.0123, characteristic_dimension: 9.4376, tortuosity: 1.0, trap_depth: 0.0, score: 0.2408}
  - name: crossing3d-medium-003
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 58
    start: {position: [11.138, 6.578, 34.209], heading: 0.808, pitch: 0.0}
    target: {center: [32.355, 28.116, 32.989], radius: 2.0}
    obstacles:
      - {center: [14.823, 17.565, 32.786], radius: 2.234, velocity: [0.528, -0.512, 0.145]}
      - {center: [18.132, 23.445, 39.29], radius: 2.417, velocity: [0.395, -0.417, -0.482]}
      - {center: [27.549, 20.724, 41.171], radius: 2.188, velocity: [-0.138, 0.095, -0.731]}
    oracle: {waypoints: [[11.138, 6.578, 34.209], [32.355, 28.116, 32.989]], planned_length: 30.2578, driven_length: 28.8104, optimal_time: 9.6035, step_limit: 58, oracle_steps: 49, min_clearance: 2.0039, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9031, average_visibility: 6.8496, dispersion: 0.9322, characteristic_dimension: 8.9848, tortuosity: 1.0, trap_depth: 0.0, score: 0.2534}
  - name: crossing3d-medium-004
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 70
    start: {position: [40.561, 38.007, 34.068], heading: -2.259, pitch: 0.0}
    target: {center: [30.008, 5.539, 44.625], radius: 2.0}
    obstacles:
      - {center: [34.696, 31.413, 41.871], radius: 2.782, velocity: [0.352, -0.306, -0.587]}
      - {center: [42.34, 20.477, 39.927], radius: 2.762, velocity: [-0.716, 0.206, -0.083]}
      - {center: [36.725, 12.887, 33.225], radius: 2.287, velocity: [-0.258, 0.292, 0.641]}
    oracle: {waypoints: [[40.561, 38.007, 34.068], [30.008, 5.539, 44.625]], planned_length: 35.735, driven_length: 34.6494, optimal_time: 11.5498, step_limit: 70, oracle_steps: 55, min_clearance: 2.1721, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9922, average_visibility: 6.8642, dispersion: 1.0185, characteristic_dimension: 9.1557, tortuosity: 1.0, trap_depth: 0.0, score: 0.2496}
  - name: crossing3d-medium-005
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [8.61, 23.569, 11.357], heading: -0.812, pitch: 0.0}
    target: {center: [40.115, 7.479, 16.237], radius: 2.0}
    obstacles:
      - {center: [15.321, 15.63, 12.525], radius: 2.599, velocity: [0.337, 0.669, 0.028]}
      - {center: [27.623, 20.856, 7.36], radius: 2.512, velocity: [-0.303, -0.431, 0.534]}
      - {center: [34.336, 20.784, 18.958], radius: 2.743, velocity: [-0.272, -0.627, -0.31]}
    oracle: {waypoints: [[8.61, 23.569, 11.357], [40.115, 7.479, 16.237]], planned_length: 35.7109, driven_length: 34.4215, optimal_time: 11.4738, step_limit: 69, oracle_steps: 54, min_clearance: 2.1054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.992, average_visibility: 6.8546, dispersion: 0.9074, characteristic_dimension: 8.9945, tortuosity: 1.0, trap_depth: 0.0, score: 0.25}
  - name: crossing3d-medium-006
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 66
    start: {position: [26.543, 43.122, 43.607], heading: -0.683, pitch: 0.0}
    target: {center: [41.557, 12.466, 41.092], radius: 2.0}
    obstacles:
      - {center: [29.416, 34.51, 40.336], radius: 2.39, velocity: [0.306, 0.094, 0.678]}
      - {center: [37.846, 30.12, 40.435], radius: 2.958, velocity: [-0.607, -0.322, 0.3]}
      - {center: [35.081, 21.367, 35.056], radius: 2.688, velocity: [0.204, 0.041, 0.72]}
    oracle: {waypoints: [[26.543, 43.122, 43.607], [41.557, 12.466, 41.092]], planned_length: 34.2277, driven_length: 32.5942, optimal_time: 10.8647, step_limit: 66, oracle_steps: 44, min_clearance: 2.1985, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0369, average_visibility: 6.7801, dispersion: 1.4879, characteristic_dimension: 9.1138, tortuosity: 1.0, trap_depth: 0.0, score: 0.2607}
  - name: crossing3d-medium-007
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 58
    start: {position: [20.265, 10.094, 19.489], heading: 1.298, pitch: 0.0}
    target: {center: [40.897, 31.241, 13.691], radius: 2.0}
    obstacles:
      - {center: [28.545, 17.034, 15.653], radius: 2.111, velocity: [-0.204, 0.369, 0.62]}
      - {center: [31.52, 24.81, 24.201], radius: 2.98, velocity: [0.044, -0.237, -0.71]}
      - {center: [31.339, 28.938, 10.229], radius: 2.886, velocity: [0.458, -0.307, 0.508]}
    oracle: {waypoints: [[20.265, 10.094, 19.489], [40.897, 31.241, 13.691]], planned_length: 30.108, driven_length: 28.8649, optimal_time: 9.6216, step_limit: 58, oracle_steps: 49, min_clearance: 2.1132, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0786, average_visibility: 6.8641, dispersion: 0.7486, characteristic_dimension: 9.0869, tortuosity: 1.0, trap_depth: 0.0, score: 0.2424}
  - name: crossing3d-medium-008
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 61
    start: {position: [24.475, 15.447, 25.146], heading: 1.084, pitch: 0.0}
    target: {center: [36.827, 43.186, 35.296], radius: 2.0}
    obstacles:
      - {center: [29.429, 25.968, 27.047], radius: 2.884, velocity: [-0.184, -0.176, 0.705]}
      - {center: [29.286, 30.361, 26.124], radius: 2.785, velocity: [0.174, -0.318, 0.657]}
      - {center: [22.267, 42.676, 31.502], radius: 2.974, velocity: [0.669, -0.329, 0.085]}
    oracle: {waypoints: [[24.475, 15.447, 25.146], [36.827, 43.186, 35.296]], planned_length: 32.0163, driven_length: 30.1191, optimal_time: 10.0397, step_limit: 61, oracle_steps: 55, min_clearance: 2.0445, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9727, average_visibility: 6.7497, dispersion: 0.9282, characteristic_dimension: 9.0103, tortuosity: 1.0, trap_depth: 0.0, score: 0.2532}
  - name: crossing3d-medium-009
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 59
    start: {position: [18.935, 9.657, 29.571], heading: 1.164, pitch: 0.0}
    target: {center: [33.172, 37.102, 27.597], radius: 2.0}
    obstacles:
      - {center: [26.181, 18.229, 28.525], radius: 2.257, velocity: [-0.656, 0.348, 0.103]}
      - {center: [20.563, 29.099, 30.882], radius: 2.615, velocity: [0.626, -0.341, -0.233]}
      - {center: [21.926, 34.007, 35.473], radius: 2.575, velocity: [0.491, -0.29, -0.488]}
    oracle: {waypoints: [[18.935, 9.657, 29.571], [33.172, 37.102, 27.597]], planned_length: 30.9809, driven_length: 29.3051, optimal_time: 9.7684, step_limit: 59, oracle_steps: 50, min_clearance: 2.073, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9164, average_visibility: 6.8241, dispersion: 0.8587, characteristic_dimension: 8.94, tortuosity: 1.0, trap_depth: 0.0, score: 0.2528}
  - name: crossing3d-medium-010
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 67
    start: {position: [23.471, 41.818, 25.758], heading: -2.51, pitch: 0.0}
    target: {center: [7.013, 11.207, 21.786], radius: 2.0}
    obstacles:
      - {center: [17.988, 32.579, 27.017], radius: 2.134, velocity: [0.159, 0.01, -0.733]}
      - {center: [20.304, 23.112, 17.584], radius: 2.154, velocity: [-0.495, 0.198, 0.527]}
      - {center: [2.219, 25.829, 25.282], radius: 2.219, velocity: [0.656, -0.334, -0.146]}
    oracle: {waypoints: [[23.471, 41.818, 25.758], [7.013, 11.207, 21.786]], planned_length: 34.9811, driven_length: 33.3425, optimal_time: 11.1142, step_limit: 67, oracle_steps: 52, min_clearance: 2.071, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9499, average_visibility: 6.828, dispersion: 0.9267, characteristic_dimension: 9.0338, tortuosity: 1.0, trap_depth: 0.0, score: 0.2517}
  - name: crossing3d-medium-011
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [42.572, 31.447, 28.934], heading: 2.929, pitch: 0.0}
    target: {center: [7.682, 37.765, 23.573], radius: 2.0}
    obstacles:
      - {center: [29.985, 32.298, 22.539], radius: 2.993, velocity: [-0.065, 0.241, 0.707]}
      - {center: [25.017, 35.334, 19.647], radius: 2.876, velocity: [-0.124, -0.059, 0.737]}
      - {center: [17.479, 27.971, 19.273], radius: 2.213, velocity: [0.04, 0.601, 0.447]}
    oracle: {waypoints: [[42.572, 31.447, 28.934], [7.682, 37.765, 23.573]], planned_length: 35.8604, driven_length: 34.1835, optimal_time: 11.3945, step_limit: 69, oracle_steps: 48, min_clearance: 2.2434, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0815, average_visibility: 6.7964, dispersion: 1.0069, characteristic_dimension: 9.3036, tortuosity: 1.0, trap_depth: 0.0, score: 0.246}
  - name: crossing3d-medium-012
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 60
    start: {position: [27.884, 13.69, 7.591], heading: 1.267, pitch: 0.0}
    target: {center: [43.098, 41.179, 10.518], radius: 2.0}
    obstacles:
      - {center: [38.11, 20.686, 4.468], radius: 2.387, velocity: [-0.547, 0.255, 0.446]}
      - {center: [40.14, 25.06, 16.669], radius: 2.981, velocity: [-0.345, 0.256, -0.615]}
      - {center: [31.214, 38.985, 9.368], radius: 2.998, velocity: [0.654, -0.366, 0.035]}
    oracle: {waypoints: [[27.884, 13.69, 7.591], [43.098, 41.179, 10.518]], planned_length: 31.5544, driven_length: 29.7505, optimal_time: 9.9168, step_limit: 60, oracle_steps: 52, min_clearance: 2.0219, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9417, average_visibility: 6.833, dispersion: 1.1094, characteristic_dimension: 8.9773, tortuosity: 1.0, trap_depth: 0.0, score: 0.2565}
  - name: crossing3d-medium-013
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [43.327, 23.729, 36.924], heading: 2.747, pitch: 0.0}
    target: {center: [9.626, 21.872, 25.543], radius: 2.0}
    obstacles:
      - {center: [34.386, 26.074, 31.804], radius: 2.27, velocity: [-0.106, -0.615, 0.415]}
      - {center: [28.065, 16.943, 23.992], radius: 2.705, velocity: [-0.211, 0.464, 0.55]}
      - {center: [16.469, 26.547, 40.274], radius: 2.828, velocity: [0.239, -0.246, -0.667]}
    oracle: {waypoints: [[43.327, 23.729, 36.924], [9.626, 21.872, 25.543]], planned_length: 35.6193, driven_length: 34.266, optimal_time: 11.422, step_limit: 69, oracle_steps: 57, min_clearance: 2.0383, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.926, average_visibility: 6.8007, dispersion: 1.0046, characteristic_dimension: 7.2568, tortuosity: 1.0, trap_depth: 0.0, score: 0.2816}
  - name: crossing3d-medium-014
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [36.766, 41.75, 18.422], heading: -1.786, pitch: 0.0}
    target: {center: [21.434, 10.396, 24.468], radius: 2.0}
    obstacles:
      - {center: [26.88, 36.556, 21.332], radius: 2.606, velocity: [0.649, -0.346, -0.146]}
      - {center: [21.876, 27.612, 22.899], radius: 2.885, velocity: [0.657, -0.343, -0.115]}
      - {center: [14.192, 22.221, 20.689], radius: 2.673, velocity: [0.671, -0.299, 0.152]}
    oracle: {waypoints: [[36.766, 41.75, 18.422], [21.434, 10.396, 24.468]], planned_length: 35.4217, driven_length: 34.1084, optimal_time: 11.3695, step_limit: 69, oracle_steps: 56, min_clearance: 2.1266, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9952, average_visibility: 6.8655, dispersion: 1.0023, characteristic_dimension: 9.0152, tortuosity: 1.0, trap_depth: 0.0, score: 0.2513}
  - name: crossing3d-medium-015
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [9.307, 16.71, 7.17], heading: 0.356, pitch: 0.0}
    target: {center: [35.578, 34.201, 16.194], radius: 2.0}
    obstacles:
      - {center: [18.068, 23.489, 13.826], radius: 2.743, velocity: [0.262, -0.031, -0.702]}
      - {center: [24.997, 24.047, 16.915], radius: 2.525, velocity: [-0.052, 0.403, -0.63]}
      - {center: [22.239, 41.213, 13.346], radius: 2.366, velocity: [0.405, -0.63, 0.041]}
    oracle: {waypoints: [[9.307, 16.71, 7.17], [35.578, 34.201, 16.194]], planned_length: 32.8258, driven_length: 31.1813, optimal_time: 10.3938, step_limit: 63, oracle_steps: 54, min_clearance: 2.0818, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9895, average_visibility: 6.8222, dispersion: 1.0977, characteristic_dimension: 9.0831, tortuosity: 1.0, trap_depth: 0.0, score: 0.2534}
  - name: crossing3d-medium-016
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 67
    start: {position: [7.54, 6.313, 13.492], heading: 1.253, pitch: 0.0}
    target: {center: [11.005, 41.313, 9.781], radius: 2.0}
    obstacles:
      - {center: [9.982, 15.722, 13.395], radius: 2.962, velocity: [-0.642, 0.023, -0.387]}
      - {center: [16.546, 23.481, 18.758], radius: 2.252, velocity: [-0.539, -0.002, -0.522]}
      - {center: [3.024, 32.404, 21.997], radius: 2.816, velocity: [0.393, -0.106, -0.63]}
    oracle: {waypoints: [[7.54, 6.313, 13.492], [11.005, 41.313, 9.781]], planned_length: 35.3663, driven_length: 33.3875, optimal_time: 11.1292, step_limit: 67, oracle_steps: 58, min_clearance: 2.047, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9794, average_visibility: 6.8275, dispersion: 1.0629, characteristic_dimension: 9.1208, tortuosity: 1.0, trap_depth: 0.0, score: 0.2523}
  - name: crossing3d-medium-017
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [18.124, 8.244, 13.685], heading: 0.698, pitch: 0.0}
    target: {center: [43.033, 29.931, 16.26], radius: 2.0}
    obstacles:
      - {center: [23.286, 16.193, 17.651], radius: 2.835, velocity: [0.343, -0.324, -0.583]}
      - {center: [25.546, 26.262, 13.636], radius: 2.583, velocity: [0.479, -0.565, 0.119]}
      - {center: [33.788, 30.462, 6.188], radius: 2.336, velocity: [0.24, -0.35, 0.619]}
    oracle: {waypoints: [[18.124, 8.244, 13.685], [43.033, 29.931, 16.26]], planned_length: 33.1273, driven_length: 31.4074, optimal_time: 10.4691, step_limit: 63, oracle_steps: 51, min_clearance: 2.1087, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0262, average_visibility: 6.8133, dispersion: 1.0448, characteristic_dimension: 9.0611, tortuosity: 1.0, trap_depth: 0.0, score: 0.2518}
  - name: crossing3d-medium-018
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [14.578, 13.464, 37.616], heading: 0.513, pitch: 0.0}
    target: {center: [37.705, 40.577, 34.952], radius: 2.0}
    obstacles:
      - {center: [22.424, 24.34, 33.213], radius: 2.124, velocity: [0.209, -0.108, 0.712]}
      - {center: [27.137, 29.668, 29.121], radius: 2.826, velocity: [0.114, -0.025, 0.741]}
      - {center: [32.825, 34.418, 44.661], radius: 2.556, velocity: [-0.054, -0.027, -0.748]}
    oracle: {waypoints: [[14.578, 13.464, 37.616], [37.705, 40.577, 34.952]], planned_length: 35.7361, driven_length: 34.4371, optimal_time: 11.479, step_limit: 69, oracle_steps: 46, min_clearance: 2.1, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9714, average_visibility: 6.8297, dispersion: 0.8981, characteristic_dimension: 7.2955, tortuosity: 1.0, trap_depth: 0.0, score: 0.2767}
  - name: crossing3d-medium-019
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 57
    start: {position: [37.699, 44.689, 33.088], heading: -2.147, pitch: 0.0}
    target: {center: [20.222, 20.602, 37.509], radius: 2.0}
    obstacles:
      - {center: [32.696, 34.629, 35.182], radius: 2.946, velocity: [-0.606, 0.408, -0.172]}
      - {center: [31.106, 31.942, 38.661], radius: 2.326, velocity: [-0.377, 0.158, -0.629]}
      - {center: [30.754, 23.674, 46.689], radius: 2.065, velocity: [-0.385, 0.165, -0.622]}
    oracle: {waypoints: [[37.699, 44.689, 33.088], [20.222, 20.602, 37.509]], planned_length: 30.0861, driven_length: 28.1902, optimal_time: 9.3967, step_limit: 57, oracle_steps: 50, min_clearance: 2.0541, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9081, average_visibility: 6.7998, dispersion: 0.9126, characteristic_dimension: 8.9157, tortuosity: 1.0, trap_depth: 0.0, score: 0.2551}
  - name: crossing3d-medium-020
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [19.77, 31.935, 32.969], heading: -1.028, pitch: 0.0}
    target: {center: [41.885, 8.289, 35.926], radius: 2.0}
    obstacles:
      - {center: [25.666, 24.449, 33.181], radius: 2.735, velocity: [0.397, 0.43, 0.47]}
      - {center: [38.628, 24.266, 39.043], radius: 2.538, velocity: [-0.466, -0.479, -0.34]}
      - {center: [38.512, 15.197, 22.82], radius: 2.194, velocity: [-0.144, -0.043, 0.735]}
    oracle: {waypoints: [[19.77, 31.935, 32.969], [41.885, 8.289, 35.926]], planned_length: 32.5108, driven_length: 31.2754, optimal_time: 10.4251, step_limit: 63, oracle_steps: 53, min_clearance: 2.0834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.973, average_visibility: 6.8227, dispersion: 0.8232, characteristic_dimension: 8.9918, tortuosity: 1.0, trap_depth: 0.0, score: 0.2496}
  - name: crossing3d-medium-021
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 67
    start: {position: [29.861, 7.254, 28.734], heading: 1.333, pitch: 0.0}
    target: {center: [26.3, 42.325, 30.95], radius: 2.0}
    obstacles:
      - {center: [35.002, 19.794, 31.367], radius: 2.086, velocity: [-0.717, -0.059, -0.211]}
      - {center: [21.474, 24.564, 26.046], radius: 2.012, velocity: [0.648, 0.042, 0.375]}
      - {center: [33.582, 31.808, 22.273], radius: 2.468, velocity: [-0.454, -0.083, 0.591]}
    oracle: {waypoints: [[29.861, 7.254, 28.734], [26.3, 42.325, 30.95]], planned_length: 35.3209, driven_length: 33.4886, optimal_time: 11.1629, step_limit: 67, oracle_steps: 51, min_clearance: 2.1258, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9981, average_visibility: 6.9016, dispersion: 0.5221, characteristic_dimension: 9.1063, tortuosity: 1.0, trap_depth: 0.0, score: 0.2389}
  - name: crossing3d-medium-022
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 64
    start: {position: [26.839, 40.156, 18.062], heading: -1.878, pitch: 0.0}
    target: {center: [10.685, 12.154, 13.235], radius: 2.0}
    obstacles:
      - {center: [23.273, 30.322, 16.989], radius: 2.32, velocity: [-0.616, 0.387, -0.181]}
      - {center: [13.713, 30.684, 10.709], radius: 2.713, velocity: [0.482, -0.356, 0.452]}
      - {center: [11.44, 22.012, 6.909], radius: 2.265, velocity: [0.271, -0.268, 0.646]}
    oracle: {waypoints: [[26.839, 40.156, 18.062], [10.685, 12.154, 13.235]], planned_length: 32.6858, driven_length: 31.5552, optimal_time: 10.5184, step_limit: 64, oracle_steps: 52, min_clearance: 2.0741, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9838, average_visibility: 6.8727, dispersion: 0.697, characteristic_dimension: 9.0465, tortuosity: 1.0, trap_depth: 0.0, score: 0.2446}
  - name: crossing3d-medium-023
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [18.949, 42.031, 35.121], heading: -0.308, pitch: 0.0}
    target: {center: [42.728, 20.133, 28.19], radius: 2.0}
    obstacles:
      - {center: [24.959, 33.213, 30.15], radius: 2.053, velocity: [0.426, 0.29, 0.545]}
      - {center: [37.798, 34.706, 30.996], radius: 2.987, velocity: [-0.507, -0.553, 0.009]}
      - {center: [31.618, 27.559, 20.188], radius: 2.765, velocity: [0.211, 0.001, 0.72]}
    oracle: {waypoints: [[18.949, 42.031, 35.121], [42.728, 20.133, 28.19]], planned_length: 33.0606, driven_length: 32.0215, optimal_time: 10.6738, step_limit: 65, oracle_steps: 53, min_clearance: 2.0052, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9236, average_visibility: 6.8245, dispersion: 0.9303, characteristic_dimension: 9.152, tortuosity: 1.0, trap_depth: 0.0, score: 0.2508}
  - name: crossing3d-medium-024
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [44.892, 30.356, 27.813], heading: -3.033, pitch: 0.0}
    target: {center: [13.151, 41.033, 39.242], radius: 2.0}
    obstacles:
      - {center: [32.404, 39.208, 26.857], radius: 2.257, velocity: [0.034, -0.499, 0.559]}
      - {center: [33.08, 36.002, 40.712], radius: 2.327, velocity: [-0.272, -0.062, -0.696]}
      - {center: [24.209, 32.866, 41.314], radius: 2.006, velocity: [-0.055, 0.464, -0.587]}
    oracle: {waypoints: [[44.892, 30.356, 27.813], [13.151, 41.033, 39.242]], planned_length: 35.3852, driven_length: 34.3571, optimal_time: 11.4524, step_limit: 69, oracle_steps: 52, min_clearance: 2.0227, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8937, average_visibility: 6.8654, dispersion: 0.7319, characteristic_dimension: 9.0175, tortuosity: 1.0, trap_depth: 0.0, score: 0.2487}
  - name: crossing3d-medium-025
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 58
    start: {position: [12.794, 7.604, 39.775], heading: 1.788, pitch: 0.0}
    target: {center: [9.468, 37.371, 44.708], radius: 2.0}
    obstacles:
      - {center: [17.909, 17.089, 42.851], radius: 2.994, velocity: [-0.725, -0.05, -0.186]}
      - {center: [4.508, 24.123, 35.953], radius: 2.46, velocity: [0.529, -0.029, 0.531]}
      - {center: [2.322, 27.946, 35.879], radius: 2.322, velocity: [0.568, -0.018, 0.489]}
    oracle: {waypoints: [[12.794, 7.604, 39.775], [9.468, 37.371, 44.708]], planned_length: 30.3557, driven_length: 28.8448, optimal_time: 9.6149, step_limit: 58, oracle_steps: 51, min_clearance: 2.1356, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9749, average_visibility: 6.8029, dispersion: 1.2846, characteristic_dimension: 9.0213, tortuosity: 1.0, trap_depth: 0.0, score: 0.2592}
  - name: crossing3d-medium-026
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [44.527, 31.63, 24.399], heading: -2.258, pitch: 0.0}
    target: {center: [18.292, 11.478, 16.925], radius: 2.0}
    obstacles:
      - {center: [37.29, 22.695, 22.314], radius: 2.885, velocity: [-0.43, 0.603, -0.116]}
      - {center: [26.124, 24.35, 20.233], radius: 2.025, velocity: [0.46, -0.592, -0.018]}
      - {center: [18.931, 20.486, 26.383], radius: 2.448, velocity: [0.396, -0.31, -0.556]}
    oracle: {waypoints: [[44.527, 31.63, 24.399], [18.292, 11.478, 16.925]], planned_length: 33.9152, driven_length: 32.1626, optimal_time: 10.7209, step_limit: 65, oracle_steps: 47, min_clearance: 2.0441, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9126, average_visibility: 6.8235, dispersion: 1.0268, characteristic_dimension: 9.0447, tortuosity: 1.0, trap_depth: 0.0, score: 0.2548}
  - name: crossing3d-medium-027
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 61
    start: {position: [40.594, 34.491, 37.621], heading: -2.445, pitch: 0.0}
    target: {center: [16.992, 13.939, 33.391], radius: 2.0}
    obstacles:
      - {center: [30.769, 27.56, 38.0], radius: 2.278, velocity: [0.324, -0.242, -0.632]}
      - {center: [28.08, 22.537, 29.42], radius: 2.831, velocity: [-0.142, 0.012, 0.736]}
      - {center: [20.109, 20.476, 46.714], radius: 2.184, velocity: [0.186, -0.065, -0.724]}
    oracle: {waypoints: [[40.594, 34.491, 37.621], [16.992, 13.939, 33.391]], planned_length: 31.5806, driven_length: 30.0887, optimal_time: 10.0296, step_limit: 61, oracle_steps: 53, min_clearance: 2.1271, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9896, average_visibility: 6.8458, dispersion: 0.901, characteristic_dimension: 8.1278, tortuosity: 1.0, trap_depth: 0.0, score: 0.2632}
  - name: crossing3d-medium-028
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 67
    start: {position: [5.167, 8.842, 30.001], heading: 1.351, pitch: 0.0}
    target: {center: [18.696, 40.865, 30.172], radius: 2.0}
    obstacles:
      - {center: [8.473, 20.443, 34.908], radius: 2.807, velocity: [0.202, -0.081, -0.718]}
      - {center: [6.484, 27.173, 27.717], radius: 2.029, velocity: [0.641, -0.272, 0.279]}
      - {center: [5.216, 38.0, 38.329], radius: 2.555, velocity: [0.56, -0.234, -0.44]}
    oracle: {waypoints: [[5.167, 8.842, 30.001], [18.696, 40.865, 30.172]], planned_length: 34.764, driven_length: 33.3905, optimal_time: 11.1302, step_limit: 67, oracle_steps: 57, min_clearance: 2.0931, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9766, average_visibility: 6.8357, dispersion: 1.0355, characteristic_dimension: 9.0562, tortuosity: 1.0, trap_depth: 0.0, score: 0.2526}
  - name: crossing3d-medium-029
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [12.065, 44.06, 13.922], heading: -1.203, pitch: 0.0}
    target: {center: [12.635, 13.304, 24.473], radius: 2.0}
    obstacles:
      - {center: [17.636, 32.502, 15.354], radius: 2.148, velocity: [-0.685, 0.088, 0.293]}
      - {center: [8.544, 30.926, 25.112], radius: 2.981, velocity: [0.386, -0.202, -0.61]}
      - {center: [3.397, 21.891, 16.709], radius: 2.191, velocity: [0.67, 0.121, 0.315]}
    oracle: {waypoints: [[12.065, 44.06, 13.922], [12.635, 13.304, 24.473]], planned_length: 32.5205, driven_length: 31.2295, optimal_time: 10.4098, step_limit: 63, oracle_steps: 49, min_clearance: 2.0743, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9012, average_visibility: 6.8279, dispersion: 1.1162, characteristic_dimension: 9.2336, tortuosity: 1.0, trap_depth: 0.0, score: 0.2541}
  - name: crossing3d-medium-030
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [43.81, 36.689, 21.806], heading: -2.18, pitch: 0.0}
    target: {center: [16.417, 14.759, 28.798], radius: 2.0}
    obstacles:
      - {center: [28.808, 33.061, 22.827], radius: 2.655, velocity: [0.482, -0.543, 0.188]}
      - {center: [24.406, 32.571, 22.595], radius: 2.548, velocity: [0.482, -0.534, 0.212]}
      - {center: [29.252, 19.072, 35.891], radius: 2.004, velocity: [-0.31, 0.177, -0.66]}
    oracle: {waypoints: [[43.81, 36.689, 21.806], [16.417, 14.759, 28.798]], planned_length: 35.7797, driven_length: 34.3827, optimal_time: 11.4609, step_limit: 69, oracle_steps: 55, min_clearance: 2.0909, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0424, average_visibility: 6.8501, dispersion: 0.6943, characteristic_dimension: 9.1014, tortuosity: 1.0, trap_depth: 0.0, score: 0.2425}
  - name: crossing3d-medium-031
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 67
    start: {position: [39.721, 39.508, 22.813], heading: -1.91, pitch: 0.0}
    target: {center: [21.619, 9.407, 24.341], radius: 2.0}
    obstacles:
      - {center: [32.816, 32.658, 23.032], radius: 2.17, velocity: [0.642, -0.383, 0.06]}
      - {center: [28.804, 27.169, 28.561], radius: 2.424, velocity: [0.314, -0.222, -0.644]}
      - {center: [20.359, 21.172, 14.735], radius: 2.493, velocity: [0.408, -0.215, 0.592]}
    oracle: {waypoints: [[39.721, 39.508, 22.813], [21.619, 9.407, 24.341]], planned_length: 35.158, driven_length: 33.2898, optimal_time: 11.0966, step_limit: 67, oracle_steps: 52, min_clearance: 2.0891, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.937, average_visibility: 6.8336, dispersion: 1.0188, characteristic_dimension: 9.0817, tortuosity: 1.0, trap_depth: 0.0, score: 0.2531}
  - name: crossing3d-medium-032
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [40.847, 39.526, 27.168], heading: -2.659, pitch: 0.0}
    target: {center: [18.864, 15.386, 28.109], radius: 2.0}
    obstacles:
      - {center: [32.312, 34.734, 30.683], radius: 2.993, velocity: [0.371, -0.359, -0.544]}
      - {center: [31.016, 26.151, 32.458], radius: 2.134, velocity: [-0.202, 0.156, -0.705]}
      - {center: [18.708, 27.456, 22.469], radius: 2.819, velocity: [0.472, -0.414, 0.41]}
    oracle: {waypoints: [[40.847, 39.526, 27.168], [18.864, 15.386, 28.109]], planned_length: 32.6631, driven_length: 31.0679, optimal_time: 10.356, step_limit: 63, oracle_steps: 48, min_clearance: 2.0656, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9147, average_visibility: 6.8462, dispersion: 0.8939, characteristic_dimension: 8.9811, tortuosity: 1.0, trap_depth: 0.0, score: 0.2524}
  - name: crossing3d-medium-033
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [37.634, 23.612, 19.739], heading: 2.218, pitch: 0.0}
    target: {center: [9.301, 40.941, 18.001], radius: 2.0}
    obstacles:
      - {center: [28.225, 30.062, 26.713], radius: 2.278, velocity: [0.003, -0.07, -0.747]}
      - {center: [25.57, 38.25, 21.518], radius: 2.938, velocity: [-0.345, -0.594, -0.301]}
      - {center: [15.522, 30.699, 23.274], radius: 2.02, velocity: [0.319, 0.472, -0.488]}
    oracle: {waypoints: [[37.634, 23.612, 19.739], [9.301, 40.941, 18.001]], planned_length: 33.2577, driven_length: 32.1981, optimal_time: 10.7327, step_limit: 65, oracle_steps: 54, min_clearance: 2.0142, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9043, average_visibility: 6.919, dispersion: 0.4049, characteristic_dimension: 9.1009, tortuosity: 1.0, trap_depth: 0.0, score: 0.239}
  - name: crossing3d-medium-034
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [30.316, 40.549, 17.43], heading: -2.039, pitch: 0.0}
    target: {center: [27.902, 9.563, 27.992], radius: 2.0}
    obstacles:
      - {center: [25.452, 30.044, 20.822], radius: 2.868, velocity: [0.747, -0.041, 0.049]}
      - {center: [34.858, 24.68, 20.116], radius: 2.829, velocity: [-0.681, 0.147, 0.276]}
      - {center: [19.467, 18.126, 20.144], radius: 2.178, velocity: [0.667, 0.063, 0.337]}
    oracle: {waypoints: [[30.316, 40.549, 17.43], [27.902, 9.563, 27.992]], planned_length: 32.8255, driven_length: 31.0432, optimal_time: 10.3477, step_limit: 63, oracle_steps: 48, min_clearance: 2.0846, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9767, average_visibility: 6.8206, dispersion: 1.1178, characteristic_dimension: 7.4895, tortuosity: 1.0, trap_depth: 0.0, score: 0.2784}
  - name: crossing3d-medium-035
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [17.525, 37.46, 35.343], heading: -0.512, pitch: 0.0}
    target: {center: [36.782, 10.219, 34.985], radius: 2.0}
    obstacles:
      - {center: [24.513, 30.128, 35.872], radius: 2.644, velocity: [-0.564, -0.395, -0.297]}
      - {center: [33.861, 25.956, 38.889], radius: 2.672, velocity: [-0.537, -0.375, -0.366]}
      - {center: [22.949, 12.533, 33.545], radius: 2.309, velocity: [0.606, 0.427, 0.115]}
    oracle: {waypoints: [[17.525, 37.46, 35.343], [36.782, 10.219, 34.985]], planned_length: 33.3621, driven_length: 32.0563, optimal_time: 10.6854, step_limit: 65, oracle_steps: 48, min_clearance: 2.0137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9487, average_visibility: 6.7771, dispersion: 1.1358, characteristic_dimension: 6.3136, tortuosity: 1.0, trap_depth: 0.0, score: 0.2985}
  - name: crossing3d-medium-036
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 66
    start: {position: [7.541, 42.291, 13.337], heading: -0.969, pitch: 0.0}
    target: {center: [33.14, 21.65, 5.981], radius: 2.0}
    obstacles:
      - {center: [16.836, 40.11, 7.381], radius: 2.717, velocity: [-0.253, -0.494, 0.504]}
      - {center: [22.867, 37.495, 5.483], radius: 2.704, velocity: [-0.301, -0.529, 0.438]}
      - {center: [32.797, 37.402, 9.049], radius: 2.319, velocity: [-0.478, -0.576, -0.047]}
    oracle: {waypoints: [[7.541, 42.291, 13.337], [33.14, 21.65, 5.981]], planned_length: 33.6967, driven_length: 32.583, optimal_time: 10.861, step_limit: 66, oracle_steps: 54, min_clearance: 2.0819, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9326, average_visibility: 6.8185, dispersion: 1.0539, characteristic_dimension: 8.9983, tortuosity: 1.0, trap_depth: 0.0, score: 0.2556}
  - name: crossing3d-medium-037
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 60
    start: {position: [37.259, 35.275, 43.732], heading: -1.967, pitch: 0.0}
    target: {center: [17.324, 12.02, 38.96], radius: 2.0}
    obstacles:
      - {center: [29.773, 28.567, 38.99], radius: 2.181, velocity: [0.15, -0.269, 0.684]}
      - {center: [30.44, 20.944, 39.883], radius: 2.123, velocity: [-0.562, 0.432, 0.244]}
      - {center: [15.946, 26.348, 40.25], radius: 2.642, velocity: [0.567, -0.49, 0.019]}
    oracle: {waypoints: [[37.259, 35.275, 43.732], [17.324, 12.02, 38.96]], planned_length: 30.9995, driven_length: 29.9196, optimal_time: 9.9732, step_limit: 60, oracle_steps: 50, min_clearance: 2.066, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9253, average_visibility: 6.7994, dispersion: 1.3547, characteristic_dimension: 8.9409, tortuosity: 1.0, trap_depth: 0.0, score: 0.2634}
  - name: crossing3d-medium-038
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [38.646, 10.231, 20.378], heading: -3.038, pitch: 0.0}
    target: {center: [6.379, 23.06, 11.418], radius: 2.0}
    obstacles:
      - {center: [30.682, 14.732, 13.64], radius: 2.142, velocity: [-0.245, -0.128, 0.697]}
      - {center: [19.267, 21.737, 21.427], radius: 2.88, velocity: [0.022, -0.391, -0.64]}
      - {center: [14.158, 12.686, 10.277], radius: 2.743, velocity: [0.154, 0.639, 0.36]}
    oracle: {waypoints: [[38.646, 10.231, 20.378], [6.379, 23.06, 11.418]], planned_length: 35.8612, driven_length: 34.3613, optimal_time: 11.4538, step_limit: 69, oracle_steps: 48, min_clearance: 2.2231, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0514, average_visibility: 6.8498, dispersion: 0.8552, characteristic_dimension: 9.0563, tortuosity: 1.0, trap_depth: 0.0, score: 0.2463}
  - name: crossing3d-medium-039
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 62
    start: {position: [11.135, 31.007, 17.875], heading: -1.097, pitch: 0.0}
    target: {center: [28.385, 5.302, 27.398], radius: 2.0}
    obstacles:
      - {center: [19.4, 21.921, 17.674], radius: 2.223, velocity: [-0.38, -0.015, 0.647]}
      - {center: [15.061, 12.789, 26.379], radius: 2.577, velocity: [0.619, 0.309, -0.289]}
      - {center: [30.514, 17.89, 27.53], radius: 2.876, velocity: [-0.554, -0.454, -0.221]}
    oracle: {waypoints: [[11.135, 31.007, 17.875], [28.385, 5.302, 27.398]], planned_length: 32.3882, driven_length: 30.6992, optimal_time: 10.2331, step_limit: 62, oracle_steps: 46, min_clearance: 1.981, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9136, average_visibility: 6.7828, dispersion: 1.0992, characteristic_dimension: 9.0049, tortuosity: 1.0, trap_depth: 0.0, score: 0.2579}
  - name: crossing3d-medium-040
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 59
    start: {position: [12.998, 40.171, 33.495], heading: -1.162, pitch: 0.0}
    target: {center: [26.21, 13.508, 25.382], radius: 2.0}
    obstacles:
      - {center: [15.564, 32.122, 24.493], radius: 2.877, velocity: [0.215, -0.109, 0.71]}
      - {center: [23.058, 28.126, 28.302], radius: 2.494, velocity: [-0.626, -0.368, 0.19]}
      - {center: [17.232, 15.462, 30.821], radius: 2.986, velocity: [0.556, 0.377, -0.334]}
    oracle: {waypoints: [[12.998, 40.171, 33.495], [26.21, 13.508, 25.382]], planned_length: 30.843, driven_length: 29.4628, optimal_time: 9.8209, step_limit: 59, oracle_steps: 51, min_clearance: 2.2919, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0643, average_visibility: 6.9033, dispersion: 0.576, characteristic_dimension: 9.3393, tortuosity: 1.0, trap_depth: 0.0, score: 0.2345}
  - name: crossing3d-medium-041
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 62
    start: {position: [34.649, 13.868, 35.652], heading: 2.518, pitch: 0.0}
    target: {center: [6.361, 27.622, 38.923], radius: 2.0}
    obstacles:
      - {center: [27.322, 21.552, 38.313], radius: 2.977, velocity: [-0.328, -0.605, -0.298]}
      - {center: [18.272, 19.737, 42.48], radius: 2.81, velocity: [0.05, 0.269, -0.698]}
      - {center: [19.54, 34.867, 40.478], radius: 2.451, velocity: [-0.335, -0.655, -0.146]}
    oracle: {waypoints: [[34.649, 13.868, 35.652], [6.361, 27.622, 38.923]], planned_length: 31.6241, driven_length: 30.5907, optimal_time: 10.1969, step_limit: 62, oracle_steps: 54, min_clearance: 2.0867, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0, average_visibility: 6.7893, dispersion: 1.0573, characteristic_dimension: 9.0912, tortuosity: 1.0, trap_depth: 0.0, score: 0.2529}
  - name: crossing3d-medium-042
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 64
    start: {position: [43.76, 17.943, 29.025], heading: 2.507, pitch: 0.0}
    target: {center: [13.276, 29.471, 36.876], radius: 2.0}
    obstacles:
      - {center: [32.536, 24.822, 25.36], radius: 2.052, velocity: [0.061, -0.304, 0.683]}
      - {center: [30.75, 26.286, 42.621], radius: 2.938, velocity: [-0.239, -0.161, -0.692]}
      - {center: [26.916, 29.82, 44.091], radius: 2.209, velocity: [-0.268, -0.267, -0.648]}
    oracle: {waypoints: [[43.76, 17.943, 29.025], [13.276, 29.471, 36.876]], planned_length: 33.5232, driven_length: 31.7392, optimal_time: 10.5797, step_limit: 64, oracle_steps: 55, min_clearance: 2.0678, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9131, average_visibility: 6.8266, dispersion: 0.9167, characteristic_dimension: 8.9232, tortuosity: 1.0, trap_depth: 0.0, score: 0.2543}
  - name: crossing3d-medium-043
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 70
    start: {position: [6.913, 6.421, 25.525], heading: 1.409, pitch: 0.0}
    target: {center: [27.895, 34.597, 32.029], radius: 2.0}
    obstacles:
      - {center: [13.583, 17.234, 33.196], radius: 2.651, velocity: [0.204, 0.014, -0.721]}
      - {center: [14.281, 25.584, 26.942], radius: 2.813, velocity: [0.529, -0.457, 0.273]}
      - {center: [24.214, 30.53, 20.815], radius: 2.473, velocity: [-0.05, -0.133, 0.736]}
    oracle: {waypoints: [[6.913, 6.421, 25.525], [27.895, 34.597, 32.029]], planned_length: 35.7272, driven_length: 34.8442, optimal_time: 11.6147, step_limit: 70, oracle_steps: 49, min_clearance: 2.2703, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1084, average_visibility: 6.8717, dispersion: 0.8704, characteristic_dimension: 9.2366, tortuosity: 1.0, trap_depth: 0.0, score: 0.2416}
  - name: crossing3d-medium-044
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 70
    start: {position: [38.744, 7.828, 25.918], heading: 2.101, pitch: 0.0}
    target: {center: [17.85, 35.013, 36.546], radius: 2.0}
    obstacles:
      - {center: [28.411, 12.189, 29.352], radius: 2.413, velocity: [0.584, 0.468, -0.051]}
      - {center: [25.696, 18.031, 36.841], radius: 2.734, velocity: [0.24, 0.411, -0.58]}
      - {center: [18.287, 21.544, 40.613], radius: 2.155, velocity: [0.35, 0.457, -0.481]}
    oracle: {waypoints: [[38.744, 7.828, 25.918], [17.85, 35.013, 36.546]], planned_length: 35.8962, driven_length: 34.8286, optimal_time: 11.6095, step_limit: 70, oracle_steps: 52, min_clearance: 2.0655, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9318, average_visibility: 6.8671, dispersion: 0.892, characteristic_dimension: 8.9648, tortuosity: 1.0, trap_depth: 0.0, score: 0.2516}
  - name: crossing3d-medium-045
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 68
    start: {position: [42.379, 18.185, 13.356], heading: 3.048, pitch: 0.0}
    target: {center: [6.778, 14.116, 13.154], radius: 2.0}
    obstacles:
      - {center: [32.599, 16.197, 16.098], radius: 2.911, velocity: [-0.021, 0.22, -0.717]}
      - {center: [22.307, 9.964, 6.046], radius: 2.193, velocity: [-0.057, 0.472, 0.58]}
      - {center: [15.403, 12.306, 5.005], radius: 2.589, velocity: [-0.031, 0.239, 0.71]}
    oracle: {waypoints: [[42.379, 18.185, 13.356], [6.778, 14.116, 13.154]], planned_length: 35.8333, driven_length: 33.9925, optimal_time: 11.3308, step_limit: 68, oracle_steps: 50, min_clearance: 2.0755, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9202, average_visibility: 6.8587, dispersion: 0.9563, characteristic_dimension: 9.1278, tortuosity: 1.0, trap_depth: 0.0, score: 0.251}
  - name: crossing3d-medium-046
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 69
    start: {position: [6.691, 36.599, 43.039], heading: -0.213, pitch: 0.0}
    target: {center: [34.685, 15.185, 36.428], radius: 2.0}
    obstacles:
      - {center: [18.2, 34.68, 39.751], radius: 2.884, velocity: [-0.417, -0.599, 0.174]}
      - {center: [28.229, 31.762, 37.956], radius: 2.689, velocity: [-0.436, -0.602, 0.103]}
      - {center: [32.416, 29.964, 38.095], radius: 2.95, velocity: [-0.452, -0.598, 0.025]}
    oracle: {waypoints: [[6.691, 36.599, 43.039], [34.685, 15.185, 36.428]], planned_length: 35.8598, driven_length: 34.3562, optimal_time: 11.4521, step_limit: 69, oracle_steps: 53, min_clearance: 2.0606, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.99, average_visibility: 6.7674, dispersion: 0.8966, characteristic_dimension: 9.0471, tortuosity: 1.0, trap_depth: 0.0, score: 0.2511}
  - name: crossing3d-medium-047
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 63
    start: {position: [41.166, 18.37, 31.529], heading: -2.842, pitch: 0.0}
    target: {center: [9.779, 23.909, 37.373], radius: 2.0}
    obstacles:
      - {center: [29.69, 22.895, 33.864], radius: 2.127, velocity: [-0.137, -0.737, -0.035]}
      - {center: [26.762, 21.033, 41.434], radius: 2.18, velocity: [-0.135, 0.011, -0.738]}
      - {center: [18.306, 23.432, 28.846], radius: 2.958, velocity: [0.113, -0.131, 0.73]}
    oracle: {waypoints: [[41.166, 18.37, 31.529], [9.779, 23.909, 37.373]], planned_length: 32.4033, driven_length: 31.3986, optimal_time: 10.4662, step_limit: 63, oracle_steps: 46, min_clearance: 2.0606, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8778, average_visibility: 6.819, dispersion: 1.1705, characteristic_dimension: 7.5002, tortuosity: 1.0, trap_depth: 0.0, score: 0.2824}
  - name: crossing3d-medium-048
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 65
    start: {position: [7.55, 35.803, 28.507], heading: -0.45, pitch: 0.0}
    target: {center: [39.107, 34.033, 39.12], radius: 2.0}
    obstacles:
      - {center: [16.539, 31.775, 29.837], radius: 2.008, velocity: [-0.064, 0.682, 0.305]}
      - {center: [24.481, 27.455, 28.255], radius: 2.21, velocity: [-0.114, 0.598, 0.438]}
      - {center: [34.477, 37.795, 27.98], radius: 2.125, velocity: [-0.237, -0.258, 0.663]}
    oracle: {waypoints: [[7.55, 35.803, 28.507], [39.107, 34.033, 39.12]], planned_length: 33.3409, driven_length: 32.1746, optimal_time: 10.7249, step_limit: 65, oracle_steps: 53, min_clearance: 2.0334, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8894, average_visibility: 6.9389, dispersion: 0.4346, characteristic_dimension: 9.0497, tortuosity: 1.0, trap_depth: 0.0, score: 0.2404}
  - name: crossing3d-medium-049
    dim: 3
    family: crossing3d
    tier: medium
    step_limit: 66
    start: {position: [13.709, 7.508, 20.759], heading: 1.317, pitch: 0.0}
    target: {center: [34.011, 34.299, 28.735], radius: 2.0}
    obstacles:
      - {center: [24.571, 14.202, 22.694], radius: 2.8, velocity: [-0.607, 0.42, 0.134]}
      - {center: [34.499, 16.803, 24.999], radius: 2.837, velocity: [-0.602, 0.446, 0.032]}
      - {center: [33.154, 26.179, 18.104], radius: 2.312, velocity: [-0.354, 0.073, 0.657]}
    oracle: {waypoints: [[13.709, 7.508, 20.759], [34.011, 34.299, 28.735]], planned_length: 34.5477, driven_length: 32.9445, optimal_time: 10.9815, step_limit: 66, oracle_steps: 56, min_clearance: 2.1071, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9832, average_visibility: 6.8331, dispersion: 0.9381, characteristic_dimension: 9.0606, tortuosity: 1.0, trap_depth: 0.0, score: 0.2504}
