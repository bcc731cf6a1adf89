layouts:
  - name: cup_mover-medium-000
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [24.505, 43.228], heading: -1.89}
    target: {center: [23.068, 10.119], radius: 2.0}
    obstacles:
      - {center: [15.77, 23.784], radius: 1.5}
      - {center: [15.835, 25.282], radius: 1.5}
      - {center: [15.9, 26.781], radius: 1.5}
      - {center: [15.965, 28.279], radius: 1.5}
      - {center: [16.03, 29.778], radius: 1.5}
      - {center: [16.095, 31.277], radius: 1.5}
      - {center: [28.757, 23.22], radius: 1.5}
      - {center: [28.822, 24.719], radius: 1.5}
      - {center: [28.887, 26.217], radius: 1.5}
      - {center: [28.952, 27.716], radius: 1.5}
      - {center: [29.018, 29.214], radius: 1.5}
      - {center: [29.083, 30.713], radius: 1.5}
      - {center: [15.705, 22.285], radius: 1.5}
      - {center: [17.148, 22.222], radius: 1.5}
      - {center: [18.591, 22.16], radius: 1.5}
      - {center: [20.034, 22.097], radius: 1.5}
      - {center: [21.477, 22.035], radius: 1.5}
      - {center: [22.92, 21.972], radius: 1.5}
      - {center: [24.363, 21.909], radius: 1.5}
      - {center: [25.806, 21.847], radius: 1.5}
      - {center: [27.249, 21.784], radius: 1.5}
      - {center: [28.692, 21.721], radius: 1.5}
      - {center: [33.044, 33.544], radius: 2.5, velocity: [-0.599, 0.026]}
    oracle: {waypoints: [[24.505, 43.228], [33.625, 32.875], [34.125, 30.875], [33.625, 20.875], [32.625, 18.625], [23.068, 10.119]], planned_length: 41.1274, driven_length: 39.7661, optimal_time: 13.2554, step_limit: 80, oracle_steps: 55, min_clearance: 2.0306, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0021, average_visibility: 6.5521, dispersion: 1.6988, characteristic_dimension: 9.0375, tortuosity: 1.241, score: 0.3661}
  - name: cup_mover-medium-001
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [37.412, 29.636], heading: -2.955}
    target: {center: [6.694, 33.695], radius: 2.0}
    obstacles:
      - {center: [21.758, 38.538], radius: 1.5}
      - {center: [23.245, 38.342], radius: 1.5}
      - {center: [24.732, 38.145], radius: 1.5}
      - {center: [26.219, 37.949], radius: 1.5}
      - {center: [27.706, 37.752], radius: 1.5}
      - {center: [29.193, 37.556], radius: 1.5}
      - {center: [20.055, 25.65], radius: 1.5}
      - {center: [21.542, 25.454], radius: 1.5}
      - {center: [23.029, 25.257], radius: 1.5}
      - {center: [24.517, 25.061], radius: 1.5}
      - {center: [26.004, 24.864], radius: 1.5}
      - {center: [27.491, 24.668], radius: 1.5}
      - {center: [20.271, 38.735], radius: 1.5}
      - {center: [20.082, 37.303], radius: 1.5}
      - {center: [19.893, 35.871], radius: 1.5}
      - {center: [19.703, 34.439], radius: 1.5}
      - {center: [19.514, 33.007], radius: 1.5}
      - {center: [19.325, 31.575], radius: 1.5}
      - {center: [19.136, 30.143], radius: 1.5}
      - {center: [18.947, 28.711], radius: 1.5}
      - {center: [18.757, 27.279], radius: 1.5}
      - {center: [18.568, 25.847], radius: 1.5}
      - {center: [30.105, 21.553], radius: 2.5, velocity: [0.079, 0.595]}
    oracle: {waypoints: [[37.412, 29.636], [31.125, 21.25], [30.125, 20.375], [28.5, 19.75], [25.625, 19.875], [16.875, 21.125], [15.25, 22.125], [6.625, 32.375], [6.694, 33.695]], planned_length: 41.8932, driven_length: 40.7921, optimal_time: 13.5974, step_limit: 82, oracle_steps: 65, min_clearance: 2.1169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1696, average_visibility: 6.5765, dispersion: 1.9763, characteristic_dimension: 9.2155, tortuosity: 1.352, score: 0.3762}
  - name: cup_mover-medium-002
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [14.108, 38.042], heading: -1.187}
    target: {center: [35.414, 11.958], radius: 2.0}
    obstacles:
      - {center: [19.959, 20.046], radius: 1.5}
      - {center: [19.01, 21.207], radius: 1.5}
      - {center: [18.061, 22.369], radius: 1.5}
      - {center: [17.112, 23.531], radius: 1.5}
      - {center: [16.163, 24.693], radius: 1.5}
      - {center: [15.214, 25.854], radius: 1.5}
      - {center: [30.027, 28.27], radius: 1.5}
      - {center: [29.078, 29.431], radius: 1.5}
      - {center: [28.129, 30.593], radius: 1.5}
      - {center: [27.18, 31.755], radius: 1.5}
      - {center: [26.231, 32.917], radius: 1.5}
      - {center: [25.282, 34.078], radius: 1.5}
      - {center: [20.908, 18.884], radius: 1.5}
      - {center: [22.026, 19.798], radius: 1.5}
      - {center: [23.145, 20.712], radius: 1.5}
      - {center: [24.264, 21.625], radius: 1.5}
      - {center: [25.382, 22.539], radius: 1.5}
      - {center: [26.501, 23.453], radius: 1.5}
      - {center: [27.62, 24.367], radius: 1.5}
      - {center: [28.738, 25.28], radius: 1.5}
      - {center: [29.857, 26.194], radius: 1.5}
      - {center: [30.976, 27.108], radius: 1.5}
      - {center: [24.569, 37.369], radius: 2.5, velocity: [-0.465, -0.38]}
    oracle: {waypoints: [[14.108, 38.042], [26.75, 38.875], [29.0, 37.5], [35.875, 28.125], [35.414, 11.958]], planned_length: 43.1055, driven_length: 42.0599, optimal_time: 14.02, step_limit: 85, oracle_steps: 58, min_clearance: 2.0383, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0008, average_visibility: 6.5522, dispersion: 1.7701, characteristic_dimension: 9.0044, tortuosity: 1.2799, score: 0.3734}
  - name: cup_mover-medium-003
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [39.225, 14.98], heading: 2.661}
    target: {center: [10.775, 32.769], radius: 2.0}
    obstacles:
      - {center: [26.037, 29.407], radius: 1.5}
      - {center: [27.309, 28.612], radius: 1.5}
      - {center: [28.581, 27.817], radius: 1.5}
      - {center: [29.853, 27.021], radius: 1.5}
      - {center: [31.124, 26.226], radius: 1.5}
      - {center: [32.396, 25.431], radius: 1.5}
      - {center: [19.145, 18.385], radius: 1.5}
      - {center: [20.417, 17.589], radius: 1.5}
      - {center: [21.688, 16.794], radius: 1.5}
      - {center: [22.96, 15.999], radius: 1.5}
      - {center: [24.232, 15.204], radius: 1.5}
      - {center: [25.504, 14.408], radius: 1.5}
      - {center: [24.765, 30.202], radius: 1.5}
      - {center: [24.0, 28.978], radius: 1.5}
      - {center: [23.234, 27.753], radius: 1.5}
      - {center: [22.468, 26.528], radius: 1.5}
      - {center: [21.702, 25.304], radius: 1.5}
      - {center: [20.936, 24.079], radius: 1.5}
      - {center: [20.17, 22.854], radius: 1.5}
      - {center: [19.405, 21.629], radius: 1.5}
      - {center: [18.639, 20.405], radius: 1.5}
      - {center: [17.873, 19.18], radius: 1.5}
      - {center: [36.129, 25.742], radius: 2.5, velocity: [-0.318, -0.509]}
    oracle: {waypoints: [[39.225, 14.98], [36.875, 27.75], [30.625, 32.875], [24.625, 35.25], [10.775, 32.769]], planned_length: 41.5904, driven_length: 40.9163, optimal_time: 13.6388, step_limit: 82, oracle_steps: 54, min_clearance: 2.1322, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0566, average_visibility: 6.5596, dispersion: 1.7262, characteristic_dimension: 9.0729, tortuosity: 1.2395, score: 0.3637}
  - name: cup_mover-medium-004
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [8.235, 29.131], heading: 0.641}
    target: {center: [41.617, 33.386], radius: 2.0}
    obstacles:
      - {center: [26.79, 23.575], radius: 1.5}
      - {center: [25.303, 23.386], radius: 1.5}
      - {center: [23.815, 23.196], radius: 1.5}
      - {center: [22.327, 23.006], radius: 1.5}
      - {center: [20.839, 22.817], radius: 1.5}
      - {center: [19.351, 22.627], radius: 1.5}
      - {center: [25.147, 36.471], radius: 1.5}
      - {center: [23.659, 36.281], radius: 1.5}
      - {center: [22.171, 36.092], radius: 1.5}
      - {center: [20.683, 35.902], radius: 1.5}
      - {center: [19.195, 35.712], radius: 1.5}
      - {center: [17.707, 35.523], radius: 1.5}
      - {center: [28.278, 23.765], radius: 1.5}
      - {center: [28.096, 25.198], radius: 1.5}
      - {center: [27.913, 26.631], radius: 1.5}
      - {center: [27.731, 28.064], radius: 1.5}
      - {center: [27.548, 29.496], radius: 1.5}
      - {center: [27.365, 30.929], radius: 1.5}
      - {center: [27.183, 32.362], radius: 1.5}
      - {center: [27.0, 33.795], radius: 1.5}
      - {center: [26.817, 35.228], radius: 1.5}
      - {center: [26.635, 36.661], radius: 1.5}
      - {center: [14.431, 37.501], radius: 2.5, velocity: [0.076, -0.595]}
    oracle: {waypoints: [[8.235, 29.131], [13.875, 38.75], [15.0, 39.75], [18.25, 40.625], [27.25, 41.625], [29.375, 40.875], [41.617, 33.386]], planned_length: 41.6813, driven_length: 41.0693, optimal_time: 13.6898, step_limit: 83, oracle_steps: 57, min_clearance: 2.0673, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0425, average_visibility: 6.568, dispersion: 1.6905, characteristic_dimension: 9.063, tortuosity: 1.2386, score: 0.3632}
  - name: cup_mover-medium-005
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [12.157, 20.558], heading: 0.616}
    target: {center: [40.239, 32.825], radius: 2.0}
    obstacles:
      - {center: [30.015, 22.272], radius: 1.5}
      - {center: [28.641, 21.672], radius: 1.5}
      - {center: [27.266, 21.071], radius: 1.5}
      - {center: [25.891, 20.471], radius: 1.5}
      - {center: [24.517, 19.87], radius: 1.5}
      - {center: [23.142, 19.27], radius: 1.5}
      - {center: [24.811, 34.185], radius: 1.5}
      - {center: [23.437, 33.585], radius: 1.5}
      - {center: [22.062, 32.984], radius: 1.5}
      - {center: [20.687, 32.384], radius: 1.5}
      - {center: [19.313, 31.783], radius: 1.5}
      - {center: [17.938, 31.183], radius: 1.5}
      - {center: [31.39, 22.873], radius: 1.5}
      - {center: [30.812, 24.196], radius: 1.5}
      - {center: [30.233, 25.52], radius: 1.5}
      - {center: [29.655, 26.844], radius: 1.5}
      - {center: [29.077, 28.167], radius: 1.5}
      - {center: [28.499, 29.491], radius: 1.5}
      - {center: [27.92, 30.815], radius: 1.5}
      - {center: [27.342, 32.138], radius: 1.5}
      - {center: [26.764, 33.462], radius: 1.5}
      - {center: [26.186, 34.785], radius: 1.5}
      - {center: [14.853, 30.752], radius: 2.5, velocity: [0.24, -0.55]}
    oracle: {waypoints: [[12.157, 20.558], [22.0, 14.375], [25.0, 14.625], [34.25, 18.75], [40.125, 26.375], [40.239, 32.825]], planned_length: 40.8392, driven_length: 39.7172, optimal_time: 13.2391, step_limit: 80, oracle_steps: 46, min_clearance: 3.1783, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2526, average_visibility: 6.6774, dispersion: 1.4667, characteristic_dimension: 10.2956, tortuosity: 1.3327, score: 0.2994}
  - name: cup_mover-medium-006
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [29.316, 9.204], heading: 2.148}
    target: {center: [23.484, 39.025], radius: 2.0}
    obstacles:
      - {center: [32.074, 26.253], radius: 1.5}
      - {center: [32.362, 24.781], radius: 1.5}
      - {center: [32.65, 23.309], radius: 1.5}
      - {center: [32.938, 21.837], radius: 1.5}
      - {center: [33.225, 20.365], radius: 1.5}
      - {center: [33.513, 18.893], radius: 1.5}
      - {center: [19.316, 23.758], radius: 1.5}
      - {center: [19.603, 22.286], radius: 1.5}
      - {center: [19.891, 20.814], radius: 1.5}
      - {center: [20.179, 19.342], radius: 1.5}
      - {center: [20.467, 17.87], radius: 1.5}
      - {center: [20.755, 16.398], radius: 1.5}
      - {center: [31.786, 27.725], radius: 1.5}
      - {center: [30.368, 27.448], radius: 1.5}
      - {center: [28.951, 27.171], radius: 1.5}
      - {center: [27.533, 26.894], radius: 1.5}
      - {center: [26.116, 26.616], radius: 1.5}
      - {center: [24.698, 26.339], radius: 1.5}
      - {center: [23.28, 26.062], radius: 1.5}
      - {center: [21.863, 25.785], radius: 1.5}
      - {center: [20.445, 25.507], radius: 1.5}
      - {center: [19.028, 25.23], radius: 1.5}
      - {center: [34.861, 16.099], radius: 2.5, velocity: [-0.589, -0.115]}
    oracle: {waypoints: [[29.316, 9.204], [37.25, 15.5], [38.5, 18.125], [38.125, 21.375], [36.375, 29.75], [35.0, 31.625], [23.484, 39.025]], planned_length: 40.8772, driven_length: 40.2205, optimal_time: 13.4068, step_limit: 81, oracle_steps: 60, min_clearance: 2.133, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1505, average_visibility: 6.5586, dispersion: 1.9273, characteristic_dimension: 9.1706, tortuosity: 1.3453, score: 0.3763}
  - name: cup_mover-medium-007
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [41.444, 21.156], heading: -3.002}
    target: {center: [11.731, 29.016], radius: 2.0}
    obstacles:
      - {center: [25.285, 32.481], radius: 1.5}
      - {center: [26.735, 32.097], radius: 1.5}
      - {center: [28.186, 31.714], radius: 1.5}
      - {center: [29.636, 31.33], radius: 1.5}
      - {center: [31.086, 30.946], radius: 1.5}
      - {center: [32.536, 30.563], radius: 1.5}
      - {center: [21.961, 19.913], radius: 1.5}
      - {center: [23.411, 19.53], radius: 1.5}
      - {center: [24.861, 19.146], radius: 1.5}
      - {center: [26.311, 18.762], radius: 1.5}
      - {center: [27.761, 18.379], radius: 1.5}
      - {center: [29.211, 17.995], radius: 1.5}
      - {center: [23.835, 32.864], radius: 1.5}
      - {center: [23.466, 31.468], radius: 1.5}
      - {center: [23.096, 30.072], radius: 1.5}
      - {center: [22.727, 28.675], radius: 1.5}
      - {center: [22.358, 27.279], radius: 1.5}
      - {center: [21.988, 25.882], radius: 1.5}
      - {center: [21.619, 24.486], radius: 1.5}
      - {center: [21.249, 23.09], radius: 1.5}
      - {center: [20.88, 21.693], radius: 1.5}
      - {center: [20.511, 20.297], radius: 1.5}
      - {center: [36.104, 32.319], radius: 2.5, velocity: [-0.153, -0.58]}
    oracle: {waypoints: [[41.444, 21.156], [31.125, 13.375], [28.0, 13.125], [18.125, 15.875], [16.0, 18.125], [11.731, 29.016]], planned_length: 41.1022, driven_length: 40.2648, optimal_time: 13.4216, step_limit: 81, oracle_steps: 44, min_clearance: 3.1096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2579, average_visibility: 6.6571, dispersion: 1.5663, characteristic_dimension: 10.2686, tortuosity: 1.3373, score: 0.3033}
  - name: cup_mover-medium-008
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [14.388, 37.706], heading: -1.038}
    target: {center: [32.251, 11.616], radius: 2.0}
    obstacles:
      - {center: [19.901, 19.081], radius: 1.5}
      - {center: [19.053, 20.318], radius: 1.5}
      - {center: [18.206, 21.556], radius: 1.5}
      - {center: [17.359, 22.794], radius: 1.5}
      - {center: [16.511, 24.031], radius: 1.5}
      - {center: [15.664, 25.269], radius: 1.5}
      - {center: [30.627, 26.425], radius: 1.5}
      - {center: [29.78, 27.663], radius: 1.5}
      - {center: [28.933, 28.9], radius: 1.5}
      - {center: [28.085, 30.138], radius: 1.5}
      - {center: [27.238, 31.376], radius: 1.5}
      - {center: [26.39, 32.613], radius: 1.5}
      - {center: [20.748, 17.843], radius: 1.5}
      - {center: [21.94, 18.659], radius: 1.5}
      - {center: [23.132, 19.475], radius: 1.5}
      - {center: [24.324, 20.291], radius: 1.5}
      - {center: [25.516, 21.107], radius: 1.5}
      - {center: [26.707, 21.923], radius: 1.5}
      - {center: [27.899, 22.739], radius: 1.5}
      - {center: [29.091, 23.555], radius: 1.5}
      - {center: [30.283, 24.371], radius: 1.5}
      - {center: [31.475, 25.187], radius: 1.5}
      - {center: [11.851, 26.295], radius: 2.5, velocity: [0.495, 0.339]}
    oracle: {waypoints: [[14.388, 37.706], [10.625, 25.625], [10.875, 23.75], [16.625, 15.0], [22.125, 11.625], [32.251, 11.616]], planned_length: 41.5942, driven_length: 40.7304, optimal_time: 13.5768, step_limit: 82, oracle_steps: 56, min_clearance: 2.0712, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0258, average_visibility: 6.5596, dispersion: 1.7143, characteristic_dimension: 9.026, tortuosity: 1.3155, score: 0.3747}
  - name: cup_mover-medium-009
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [13.756, 13.941], heading: 0.474}
    target: {center: [34.832, 36.583], radius: 2.0}
    obstacles:
      - {center: [31.248, 21.461], radius: 1.5}
      - {center: [30.226, 20.363], radius: 1.5}
      - {center: [29.204, 19.265], radius: 1.5}
      - {center: [28.182, 18.167], radius: 1.5}
      - {center: [27.16, 17.069], radius: 1.5}
      - {center: [26.138, 15.971], radius: 1.5}
      - {center: [21.733, 30.319], radius: 1.5}
      - {center: [20.711, 29.221], radius: 1.5}
      - {center: [19.689, 28.123], radius: 1.5}
      - {center: [18.667, 27.025], radius: 1.5}
      - {center: [17.645, 25.927], radius: 1.5}
      - {center: [16.623, 24.829], radius: 1.5}
      - {center: [32.27, 22.559], radius: 1.5}
      - {center: [31.213, 23.543], radius: 1.5}
      - {center: [30.156, 24.527], radius: 1.5}
      - {center: [29.098, 25.512], radius: 1.5}
      - {center: [28.041, 26.496], radius: 1.5}
      - {center: [26.984, 27.48], radius: 1.5}
      - {center: [25.927, 28.464], radius: 1.5}
      - {center: [24.869, 29.448], radius: 1.5}
      - {center: [23.812, 30.432], radius: 1.5}
      - {center: [22.755, 31.417], radius: 1.5}
      - {center: [13.371, 23.757], radius: 2.5, velocity: [0.439, -0.409]}
    oracle: {waypoints: [[13.756, 13.941], [11.625, 25.0], [12.375, 27.5], [22.125, 36.625], [34.832, 36.583]], planned_length: 39.9335, driven_length: 38.6464, optimal_time: 12.8821, step_limit: 78, oracle_steps: 55, min_clearance: 2.0658, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0255, average_visibility: 6.4995, dispersion: 1.9006, characteristic_dimension: 9.0344, tortuosity: 1.291, score: 0.3781}
  - name: cup_mover-medium-010
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [17.096, 9.964], heading: 1.055}
    target: {center: [19.348, 40.508], radius: 2.0}
    obstacles:
      - {center: [25.62, 26.475], radius: 1.5}
      - {center: [25.51, 24.979], radius: 1.5}
      - {center: [25.399, 23.484], radius: 1.5}
      - {center: [25.289, 21.988], radius: 1.5}
      - {center: [25.179, 20.492], radius: 1.5}
      - {center: [25.068, 18.996], radius: 1.5}
      - {center: [12.655, 27.431], radius: 1.5}
      - {center: [12.545, 25.935], radius: 1.5}
      - {center: [12.435, 24.439], radius: 1.5}
      - {center: [12.324, 22.943], radius: 1.5}
      - {center: [12.214, 21.448], radius: 1.5}
      - {center: [12.104, 19.952], radius: 1.5}
      - {center: [25.73, 27.971], radius: 1.5}
      - {center: [24.29, 28.078], radius: 1.5}
      - {center: [22.849, 28.184], radius: 1.5}
      - {center: [21.409, 28.29], radius: 1.5}
      - {center: [19.968, 28.396], radius: 1.5}
      - {center: [18.528, 28.502], radius: 1.5}
      - {center: [17.087, 28.609], radius: 1.5}
      - {center: [15.647, 28.715], radius: 1.5}
      - {center: [14.206, 28.821], radius: 1.5}
      - {center: [12.765, 28.927], radius: 1.5}
      - {center: [25.096, 15.986], radius: 2.5, velocity: [-0.598, 0.044]}
    oracle: {waypoints: [[17.096, 9.964], [7.875, 17.25], [7.125, 20.5], [8.0, 30.5], [9.5, 32.75], [19.348, 40.508]], planned_length: 40.3667, driven_length: 39.2941, optimal_time: 13.098, step_limit: 79, oracle_steps: 45, min_clearance: 3.1131, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2283, average_visibility: 6.6565, dispersion: 1.546, characteristic_dimension: 10.2643, tortuosity: 1.318, score: 0.3018}
  - name: cup_mover-medium-011
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [38.254, 14.01], heading: 2.31}
    target: {center: [11.515, 33.546], radius: 2.0}
    obstacles:
      - {center: [27.803, 30.611], radius: 1.5}
      - {center: [29.014, 29.726], radius: 1.5}
      - {center: [30.226, 28.841], radius: 1.5}
      - {center: [31.437, 27.956], radius: 1.5}
      - {center: [32.648, 27.071], radius: 1.5}
      - {center: [33.859, 26.186], radius: 1.5}
      - {center: [20.134, 20.114], radius: 1.5}
      - {center: [21.345, 19.23], radius: 1.5}
      - {center: [22.556, 18.345], radius: 1.5}
      - {center: [23.767, 17.46], radius: 1.5}
      - {center: [24.978, 16.575], radius: 1.5}
      - {center: [26.19, 15.69], radius: 1.5}
      - {center: [26.592, 31.496], radius: 1.5}
      - {center: [25.74, 30.33], radius: 1.5}
      - {center: [24.888, 29.163], radius: 1.5}
      - {center: [24.036, 27.997], radius: 1.5}
      - {center: [23.183, 26.831], radius: 1.5}
      - {center: [22.331, 25.665], radius: 1.5}
      - {center: [21.479, 24.498], radius: 1.5}
      - {center: [20.627, 23.332], radius: 1.5}
      - {center: [19.775, 22.166], radius: 1.5}
      - {center: [18.923, 20.999], radius: 1.5}
      - {center: [37.633, 26.266], radius: 2.5, velocity: [-0.354, -0.484]}
    oracle: {waypoints: [[38.254, 14.01], [26.375, 10.625], [24.75, 10.875], [21.75, 12.75], [15.75, 17.125], [11.625, 22.625], [11.515, 33.546]], planned_length: 42.756, driven_length: 41.4931, optimal_time: 13.831, step_limit: 83, oracle_steps: 47, min_clearance: 3.2741, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3471, average_visibility: 6.7141, dispersion: 1.3873, characteristic_dimension: 10.3963, tortuosity: 1.2911, score: 0.2863}
  - name: cup_mover-medium-012
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [34.489, 37.748], heading: -2.428}
    target: {center: [17.111, 11.812], radius: 2.0}
    obstacles:
      - {center: [20.212, 26.629], radius: 1.5}
      - {center: [21.047, 27.876], radius: 1.5}
      - {center: [21.882, 29.122], radius: 1.5}
      - {center: [22.717, 30.368], radius: 1.5}
      - {center: [23.552, 31.614], radius: 1.5}
      - {center: [24.387, 32.86], radius: 1.5}
      - {center: [31.012, 19.393], radius: 1.5}
      - {center: [31.847, 20.639], radius: 1.5}
      - {center: [32.682, 21.885], radius: 1.5}
      - {center: [33.517, 23.131], radius: 1.5}
      - {center: [34.352, 24.378], radius: 1.5}
      - {center: [35.187, 25.624], radius: 1.5}
      - {center: [19.377, 25.383], radius: 1.5}
      - {center: [20.577, 24.579], radius: 1.5}
      - {center: [21.777, 23.775], radius: 1.5}
      - {center: [22.977, 22.971], radius: 1.5}
      - {center: [24.177, 22.167], radius: 1.5}
      - {center: [25.377, 21.363], radius: 1.5}
      - {center: [26.577, 20.559], radius: 1.5}
      - {center: [27.777, 19.755], radius: 1.5}
      - {center: [28.977, 18.951], radius: 1.5}
      - {center: [30.177, 18.147], radius: 1.5}
      - {center: [23.049, 37.368], radius: 2.5, velocity: [0.498, -0.334]}
    oracle: {waypoints: [[34.489, 37.748], [22.75, 37.625], [20.625, 36.25], [14.625, 27.0], [14.625, 23.75], [17.111, 11.812]], planned_length: 40.7403, driven_length: 39.4318, optimal_time: 13.1439, step_limit: 79, oracle_steps: 64, min_clearance: 2.1669, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1982, average_visibility: 6.5566, dispersion: 1.878, characteristic_dimension: 9.2189, tortuosity: 1.305, score: 0.3679}
  - name: cup_mover-medium-013
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [25.4, 6.343], heading: 1.891}
    target: {center: [23.549, 39.375], radius: 2.0}
    obstacles:
      - {center: [30.794, 26.564], radius: 1.5}
      - {center: [30.878, 25.067], radius: 1.5}
      - {center: [30.962, 23.569], radius: 1.5}
      - {center: [31.046, 22.071], radius: 1.5}
      - {center: [31.13, 20.574], radius: 1.5}
      - {center: [31.214, 19.076], radius: 1.5}
      - {center: [17.814, 25.837], radius: 1.5}
      - {center: [17.898, 24.339], radius: 1.5}
      - {center: [17.982, 22.842], radius: 1.5}
      - {center: [18.066, 21.344], radius: 1.5}
      - {center: [18.15, 19.846], radius: 1.5}
      - {center: [18.234, 18.349], radius: 1.5}
      - {center: [30.71, 28.062], radius: 1.5}
      - {center: [29.268, 27.981], radius: 1.5}
      - {center: [27.826, 27.9], radius: 1.5}
      - {center: [26.384, 27.82], radius: 1.5}
      - {center: [24.941, 27.739], radius: 1.5}
      - {center: [23.499, 27.658], radius: 1.5}
      - {center: [22.057, 27.577], radius: 1.5}
      - {center: [20.615, 27.496], radius: 1.5}
      - {center: [19.173, 27.415], radius: 1.5}
      - {center: [17.73, 27.335], radius: 1.5}
      - {center: [15.43, 15.187], radius: 2.5, velocity: [0.599, 0.034]}
    oracle: {waypoints: [[25.4, 6.343], [14.125, 15.5], [13.25, 17.875], [12.875, 28.625], [14.25, 31.0], [23.549, 39.375]], planned_length: 43.0714, driven_length: 42.0174, optimal_time: 14.0058, step_limit: 85, oracle_steps: 56, min_clearance: 2.0476, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0057, average_visibility: 6.5538, dispersion: 1.7356, characteristic_dimension: 9.0211, tortuosity: 1.3019, score: 0.3747}
  - name: cup_mover-medium-014
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [13.14, 36.922], heading: -0.329}
    target: {center: [35.713, 14.851], radius: 2.0}
    obstacles:
      - {center: [20.543, 21.167], radius: 1.5}
      - {center: [19.47, 22.216], radius: 1.5}
      - {center: [18.398, 23.264], radius: 1.5}
      - {center: [17.325, 24.313], radius: 1.5}
      - {center: [16.253, 25.362], radius: 1.5}
      - {center: [15.18, 26.41], radius: 1.5}
      - {center: [29.631, 30.462], radius: 1.5}
      - {center: [28.559, 31.511], radius: 1.5}
      - {center: [27.486, 32.559], radius: 1.5}
      - {center: [26.414, 33.608], radius: 1.5}
      - {center: [25.341, 34.657], radius: 1.5}
      - {center: [24.268, 35.705], radius: 1.5}
      - {center: [21.615, 20.118], radius: 1.5}
      - {center: [22.625, 21.151], radius: 1.5}
      - {center: [23.635, 22.184], radius: 1.5}
      - {center: [24.645, 23.217], radius: 1.5}
      - {center: [25.655, 24.249], radius: 1.5}
      - {center: [26.664, 25.282], radius: 1.5}
      - {center: [27.674, 26.315], radius: 1.5}
      - {center: [28.684, 27.348], radius: 1.5}
      - {center: [29.694, 28.381], radius: 1.5}
      - {center: [30.704, 29.413], radius: 1.5}
      - {center: [23.226, 38.931], radius: 2.5, velocity: [-0.419, -0.429]}
    oracle: {waypoints: [[13.14, 36.922], [10.125, 26.625], [10.375, 25.0], [11.5, 23.0], [21.125, 14.875], [35.713, 14.851]], planned_length: 41.852, driven_length: 40.9155, optimal_time: 13.6385, step_limit: 82, oracle_steps: 48, min_clearance: 2.6308, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8234, average_visibility: 6.6498, dispersion: 1.5148, characteristic_dimension: 9.836, tortuosity: 1.3257, score: 0.3246}
  - name: cup_mover-medium-015
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [31.569, 38.73], heading: -2.421}
    target: {center: [15.31, 10.549], radius: 2.0}
    obstacles:
      - {center: [18.368, 26.379], radius: 1.5}
      - {center: [19.117, 27.678], radius: 1.5}
      - {center: [19.867, 28.977], radius: 1.5}
      - {center: [20.616, 30.276], radius: 1.5}
      - {center: [21.366, 31.576], radius: 1.5}
      - {center: [22.116, 32.875], radius: 1.5}
      - {center: [29.628, 19.882], radius: 1.5}
      - {center: [30.377, 21.181], radius: 1.5}
      - {center: [31.127, 22.481], radius: 1.5}
      - {center: [31.877, 23.78], radius: 1.5}
      - {center: [32.626, 25.079], radius: 1.5}
      - {center: [33.376, 26.378], radius: 1.5}
      - {center: [17.618, 25.079], radius: 1.5}
      - {center: [18.869, 24.358], radius: 1.5}
      - {center: [20.12, 23.636], radius: 1.5}
      - {center: [21.371, 22.914], radius: 1.5}
      - {center: [22.622, 22.192], radius: 1.5}
      - {center: [23.874, 21.47], radius: 1.5}
      - {center: [25.125, 20.748], radius: 1.5}
      - {center: [26.376, 20.026], radius: 1.5}
      - {center: [27.627, 19.305], radius: 1.5}
      - {center: [28.878, 18.583], radius: 1.5}
      - {center: [36.451, 28.068], radius: 2.5, velocity: [-0.52, 0.3]}
    oracle: {waypoints: [[31.569, 38.73], [19.875, 37.375], [18.375, 36.25], [14.75, 30.125], [12.75, 26.25], [12.625, 24.75], [15.31, 10.549]], planned_length: 41.0831, driven_length: 40.3236, optimal_time: 13.4412, step_limit: 81, oracle_steps: 44, min_clearance: 3.2218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2292, average_visibility: 6.675, dispersion: 1.494, characteristic_dimension: 10.2498, tortuosity: 1.2627, score: 0.2936}
  - name: cup_mover-medium-016
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [43.874, 31.249], heading: 2.944}
    target: {center: [13.449, 33.455], radius: 2.0}
    obstacles:
      - {center: [28.311, 39.074], radius: 1.5}
      - {center: [29.807, 38.966], radius: 1.5}
      - {center: [31.303, 38.857], radius: 1.5}
      - {center: [32.8, 38.749], radius: 1.5}
      - {center: [34.296, 38.64], radius: 1.5}
      - {center: [35.792, 38.532], radius: 1.5}
      - {center: [27.371, 26.108], radius: 1.5}
      - {center: [28.868, 26.0], radius: 1.5}
      - {center: [30.364, 25.891], radius: 1.5}
      - {center: [31.86, 25.783], radius: 1.5}
      - {center: [33.356, 25.675], radius: 1.5}
      - {center: [34.852, 25.566], radius: 1.5}
      - {center: [26.815, 39.183], radius: 1.5}
      - {center: [26.711, 37.742], radius: 1.5}
      - {center: [26.606, 36.301], radius: 1.5}
      - {center: [26.502, 34.861], radius: 1.5}
      - {center: [26.398, 33.42], radius: 1.5}
      - {center: [26.293, 31.979], radius: 1.5}
      - {center: [26.189, 30.539], radius: 1.5}
      - {center: [26.084, 29.098], radius: 1.5}
      - {center: [25.98, 27.657], radius: 1.5}
      - {center: [25.875, 26.217], radius: 1.5}
      - {center: [37.795, 24.671], radius: 2.5, velocity: [0.043, 0.598]}
    oracle: {waypoints: [[43.874, 31.249], [38.5, 22.125], [36.625, 20.875], [34.0, 20.625], [24.625, 21.375], [22.25, 22.75], [13.449, 33.455]], planned_length: 41.487, driven_length: 41.0725, optimal_time: 13.6908, step_limit: 83, oracle_steps: 62, min_clearance: 2.1161, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1986, average_visibility: 6.5659, dispersion: 2.0479, characteristic_dimension: 9.2194, tortuosity: 1.36, score: 0.3781}
  - name: cup_mover-medium-017
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [10.85, 19.534], heading: -0.153}
    target: {center: [40.855, 30.584], radius: 2.0}
    obstacles:
      - {center: [29.33, 20.427], radius: 1.5}
      - {center: [27.922, 19.908], radius: 1.5}
      - {center: [26.515, 19.39], radius: 1.5}
      - {center: [25.107, 18.872], radius: 1.5}
      - {center: [23.699, 18.353], radius: 1.5}
      - {center: [22.292, 17.835], radius: 1.5}
      - {center: [24.838, 32.626], radius: 1.5}
      - {center: [23.43, 32.108], radius: 1.5}
      - {center: [22.022, 31.589], radius: 1.5}
      - {center: [20.615, 31.071], radius: 1.5}
      - {center: [19.207, 30.553], radius: 1.5}
      - {center: [17.8, 30.034], radius: 1.5}
      - {center: [30.737, 20.945], radius: 1.5}
      - {center: [30.238, 22.301], radius: 1.5}
      - {center: [29.739, 23.656], radius: 1.5}
      - {center: [29.24, 25.012], radius: 1.5}
      - {center: [28.741, 26.367], radius: 1.5}
      - {center: [28.242, 27.722], radius: 1.5}
      - {center: [27.743, 29.078], radius: 1.5}
      - {center: [27.243, 30.433], radius: 1.5}
      - {center: [26.744, 31.789], radius: 1.5}
      - {center: [26.245, 33.144], radius: 1.5}
      - {center: [15.005, 28.941], radius: 2.5, velocity: [0.207, -0.563]}
    oracle: {waypoints: [[10.85, 19.534], [21.0, 13.0], [23.0, 12.875], [33.5, 16.75], [40.875, 25.875], [40.855, 30.584]], planned_length: 41.7091, driven_length: 40.2678, optimal_time: 13.4226, step_limit: 81, oracle_steps: 45, min_clearance: 3.122, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2651, average_visibility: 6.6807, dispersion: 1.4167, characteristic_dimension: 10.3045, tortuosity: 1.3044, score: 0.2942}
  - name: cup_mover-medium-018
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 86
    start: {position: [33.62, 39.168], heading: -2.437}
    target: {center: [17.254, 10.536], radius: 2.0}
    obstacles:
      - {center: [19.374, 27.678], radius: 1.5}
      - {center: [20.118, 28.981], radius: 1.5}
      - {center: [20.863, 30.283], radius: 1.5}
      - {center: [21.607, 31.585], radius: 1.5}
      - {center: [22.352, 32.887], radius: 1.5}
      - {center: [23.096, 34.19], radius: 1.5}
      - {center: [30.66, 21.227], radius: 1.5}
      - {center: [31.405, 22.529], radius: 1.5}
      - {center: [32.149, 23.832], radius: 1.5}
      - {center: [32.894, 25.134], radius: 1.5}
      - {center: [33.638, 26.436], radius: 1.5}
      - {center: [34.382, 27.738], radius: 1.5}
      - {center: [18.63, 26.376], radius: 1.5}
      - {center: [19.884, 25.659], radius: 1.5}
      - {center: [21.138, 24.942], radius: 1.5}
      - {center: [22.392, 24.226], radius: 1.5}
      - {center: [23.646, 23.509], radius: 1.5}
      - {center: [24.9, 22.792], radius: 1.5}
      - {center: [26.154, 22.075], radius: 1.5}
      - {center: [27.408, 21.358], radius: 1.5}
      - {center: [28.662, 20.642], radius: 1.5}
      - {center: [29.916, 19.925], radius: 1.5}
      - {center: [36.349, 30.07], radius: 2.5, velocity: [-0.521, 0.298]}
    oracle: {waypoints: [[33.62, 39.168], [21.25, 38.875], [20.0, 38.125], [19.75, 37.875], [19.375, 37.5], [17.125, 33.875], [13.75, 27.5], [13.875, 24.75], [17.254, 10.536]], planned_length: 43.5578, driven_length: 42.7606, optimal_time: 14.2535, step_limit: 86, oracle_steps: 47, min_clearance: 3.1432, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2278, average_visibility: 6.6844, dispersion: 1.5341, characteristic_dimension: 10.2322, tortuosity: 1.3208, score: 0.3016}
  - name: cup_mover-medium-019
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [35.419, 37.972], heading: -2.441}
    target: {center: [16.04, 12.011], radius: 2.0}
    obstacles:
      - {center: [18.222, 27.907], radius: 1.5}
      - {center: [19.119, 29.109], radius: 1.5}
      - {center: [20.016, 30.311], radius: 1.5}
      - {center: [20.913, 31.513], radius: 1.5}
      - {center: [21.811, 32.715], radius: 1.5}
      - {center: [22.708, 33.917], radius: 1.5}
      - {center: [28.639, 20.131], radius: 1.5}
      - {center: [29.537, 21.333], radius: 1.5}
      - {center: [30.434, 22.535], radius: 1.5}
      - {center: [31.331, 23.737], radius: 1.5}
      - {center: [32.228, 24.939], radius: 1.5}
      - {center: [33.126, 26.141], radius: 1.5}
      - {center: [17.324, 26.705], radius: 1.5}
      - {center: [18.482, 25.841], radius: 1.5}
      - {center: [19.639, 24.977], radius: 1.5}
      - {center: [20.797, 24.113], radius: 1.5}
      - {center: [21.954, 23.249], radius: 1.5}
      - {center: [23.112, 22.385], radius: 1.5}
      - {center: [24.269, 21.521], radius: 1.5}
      - {center: [25.427, 20.657], radius: 1.5}
      - {center: [26.585, 19.793], radius: 1.5}
      - {center: [27.742, 18.929], radius: 1.5}
      - {center: [38.28, 26.037], radius: 2.5, velocity: [-0.481, 0.359]}
    oracle: {waypoints: [[35.419, 37.972], [38.125, 26.0], [37.375, 23.5], [31.5, 15.625], [26.375, 12.125], [16.04, 12.011]], planned_length: 41.2508, driven_length: 40.5511, optimal_time: 13.517, step_limit: 82, oracle_steps: 61, min_clearance: 2.0799, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0586, average_visibility: 6.5835, dispersion: 1.6647, characteristic_dimension: 9.0618, tortuosity: 1.2733, score: 0.3659}
  - name: cup_mover-medium-020
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [32.988, 11.517], heading: 2.042}
    target: {center: [15.167, 38.999], radius: 2.0}
    obstacles:
      - {center: [27.114, 30.442], radius: 1.5}
      - {center: [27.93, 29.184], radius: 1.5}
      - {center: [28.746, 27.925], radius: 1.5}
      - {center: [29.562, 26.666], radius: 1.5}
      - {center: [30.378, 25.408], radius: 1.5}
      - {center: [31.194, 24.149], radius: 1.5}
      - {center: [16.206, 23.369], radius: 1.5}
      - {center: [17.022, 22.11], radius: 1.5}
      - {center: [17.839, 20.852], radius: 1.5}
      - {center: [18.655, 19.593], radius: 1.5}
      - {center: [19.471, 18.335], radius: 1.5}
      - {center: [20.287, 17.076], radius: 1.5}
      - {center: [26.298, 31.701], radius: 1.5}
      - {center: [25.086, 30.915], radius: 1.5}
      - {center: [23.874, 30.129], radius: 1.5}
      - {center: [22.662, 29.343], radius: 1.5}
      - {center: [21.45, 28.557], radius: 1.5}
      - {center: [20.238, 27.771], radius: 1.5}
      - {center: [19.026, 26.985], radius: 1.5}
      - {center: [17.814, 26.199], radius: 1.5}
      - {center: [16.602, 25.413], radius: 1.5}
      - {center: [15.39, 24.628], radius: 1.5}
      - {center: [21.051, 13.996], radius: 2.5, velocity: [0.503, 0.326]}
    oracle: {waypoints: [[32.988, 11.517], [36.125, 25.0], [35.5, 26.75], [30.0, 35.125], [23.625, 38.875], [15.167, 38.999]], planned_length: 41.576, driven_length: 40.5699, optimal_time: 13.5233, step_limit: 82, oracle_steps: 45, min_clearance: 2.9638, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1102, average_visibility: 6.6933, dispersion: 1.4167, characteristic_dimension: 10.1539, tortuosity: 1.2693, score: 0.298}
  - name: cup_mover-medium-021
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [14.835, 13.375], heading: 0.623}
    target: {center: [33.397, 38.434], radius: 2.0}
    obstacles:
      - {center: [29.692, 24.402], radius: 1.5}
      - {center: [28.799, 23.196], radius: 1.5}
      - {center: [27.906, 21.991], radius: 1.5}
      - {center: [27.013, 20.786], radius: 1.5}
      - {center: [26.121, 19.58], radius: 1.5}
      - {center: [25.228, 18.375], radius: 1.5}
      - {center: [19.246, 32.14], radius: 1.5}
      - {center: [18.353, 30.934], radius: 1.5}
      - {center: [17.46, 29.729], radius: 1.5}
      - {center: [16.567, 28.524], radius: 1.5}
      - {center: [15.674, 27.318], radius: 1.5}
      - {center: [14.781, 26.113], radius: 1.5}
      - {center: [30.585, 25.607], radius: 1.5}
      - {center: [29.424, 26.467], radius: 1.5}
      - {center: [28.263, 27.327], radius: 1.5}
      - {center: [27.103, 28.186], radius: 1.5}
      - {center: [25.942, 29.046], radius: 1.5}
      - {center: [24.781, 29.906], radius: 1.5}
      - {center: [23.621, 30.766], radius: 1.5}
      - {center: [22.46, 31.625], radius: 1.5}
      - {center: [21.299, 32.485], radius: 1.5}
      - {center: [20.138, 33.345], radius: 1.5}
      - {center: [25.003, 14.808], radius: 2.5, velocity: [-0.482, 0.357]}
    oracle: {waypoints: [[14.835, 13.375], [26.375, 13.5], [28.75, 14.75], [35.125, 23.5], [35.625, 25.375], [33.397, 38.434]], planned_length: 40.2388, driven_length: 38.8894, optimal_time: 12.9631, step_limit: 78, oracle_steps: 54, min_clearance: 2.0415, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9867, average_visibility: 6.5393, dispersion: 1.8148, characteristic_dimension: 9.0499, tortuosity: 1.2903, score: 0.3758}
  - name: cup_mover-medium-022
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [22.157, 38.605], heading: -2.054}
    target: {center: [16.6, 8.473], radius: 2.0}
    obstacles:
      - {center: [12.299, 22.009], radius: 1.5}
      - {center: [12.571, 23.484], radius: 1.5}
      - {center: [12.843, 24.96], radius: 1.5}
      - {center: [13.115, 26.435], radius: 1.5}
      - {center: [13.387, 27.91], radius: 1.5}
      - {center: [13.659, 29.385], radius: 1.5}
      - {center: [25.083, 19.652], radius: 1.5}
      - {center: [25.355, 21.127], radius: 1.5}
      - {center: [25.627, 22.602], radius: 1.5}
      - {center: [25.899, 24.077], radius: 1.5}
      - {center: [26.171, 25.552], radius: 1.5}
      - {center: [26.443, 27.027], radius: 1.5}
      - {center: [12.027, 20.534], radius: 1.5}
      - {center: [13.447, 20.272], radius: 1.5}
      - {center: [14.868, 20.01], radius: 1.5}
      - {center: [16.288, 19.748], radius: 1.5}
      - {center: [17.709, 19.486], radius: 1.5}
      - {center: [19.129, 19.224], radius: 1.5}
      - {center: [20.55, 18.962], radius: 1.5}
      - {center: [21.97, 18.701], radius: 1.5}
      - {center: [23.391, 18.439], radius: 1.5}
      - {center: [24.811, 18.177], radius: 1.5}
      - {center: [14.727, 32.239], radius: 2.5, velocity: [0.59, -0.109]}
    oracle: {waypoints: [[22.157, 38.605], [30.875, 29.375], [31.5, 26.875], [29.375, 16.125], [22.875, 10.375], [16.6, 8.473]], planned_length: 41.4665, driven_length: 40.7829, optimal_time: 13.5943, step_limit: 82, oracle_steps: 47, min_clearance: 3.1033, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0614, average_visibility: 6.6649, dispersion: 1.7365, characteristic_dimension: 10.0719, tortuosity: 1.3533, score: 0.3198}
  - name: cup_mover-medium-023
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [10.171, 21.645], heading: 0.928}
    target: {center: [39.256, 34.231], radius: 2.0}
    obstacles:
      - {center: [29.354, 22.978], radius: 1.5}
      - {center: [27.978, 22.383], radius: 1.5}
      - {center: [26.601, 21.787], radius: 1.5}
      - {center: [25.224, 21.191], radius: 1.5}
      - {center: [23.848, 20.596], radius: 1.5}
      - {center: [22.471, 20.0], radius: 1.5}
      - {center: [24.192, 34.909], radius: 1.5}
      - {center: [22.815, 34.314], radius: 1.5}
      - {center: [21.438, 33.718], radius: 1.5}
      - {center: [20.062, 33.122], radius: 1.5}
      - {center: [18.685, 32.526], radius: 1.5}
      - {center: [17.308, 31.931], radius: 1.5}
      - {center: [30.731, 23.574], radius: 1.5}
      - {center: [30.157, 24.9], radius: 1.5}
      - {center: [29.584, 26.225], radius: 1.5}
      - {center: [29.01, 27.551], radius: 1.5}
      - {center: [28.436, 28.877], radius: 1.5}
      - {center: [27.863, 30.202], radius: 1.5}
      - {center: [27.289, 31.528], radius: 1.5}
      - {center: [26.716, 32.854], radius: 1.5}
      - {center: [26.142, 34.179], radius: 1.5}
      - {center: [25.568, 35.505], radius: 1.5}
      - {center: [19.662, 18.936], radius: 2.5, velocity: [-0.238, 0.551]}
    oracle: {waypoints: [[10.171, 21.645], [21.25, 15.125], [24.375, 15.375], [34.0, 19.75], [39.375, 28.875], [39.256, 34.231]], planned_length: 42.5105, driven_length: 41.6604, optimal_time: 13.8868, step_limit: 84, oracle_steps: 52, min_clearance: 2.2786, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1539, average_visibility: 6.5626, dispersion: 1.8023, characteristic_dimension: 9.1771, tortuosity: 1.3414, score: 0.3724}
  - name: cup_mover-medium-024
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [35.907, 36.413], heading: -2.643}
    target: {center: [12.777, 13.722], radius: 2.0}
    obstacles:
      - {center: [19.49, 27.624], radius: 1.5}
      - {center: [20.561, 28.675], radius: 1.5}
      - {center: [21.631, 29.725], radius: 1.5}
      - {center: [22.702, 30.776], radius: 1.5}
      - {center: [23.773, 31.826], radius: 1.5}
      - {center: [24.844, 32.877], radius: 1.5}
      - {center: [28.594, 18.344], radius: 1.5}
      - {center: [29.665, 19.395], radius: 1.5}
      - {center: [30.735, 20.445], radius: 1.5}
      - {center: [31.806, 21.496], radius: 1.5}
      - {center: [32.877, 22.546], radius: 1.5}
      - {center: [33.948, 23.597], radius: 1.5}
      - {center: [18.419, 26.574], radius: 1.5}
      - {center: [19.431, 25.543], radius: 1.5}
      - {center: [20.442, 24.512], radius: 1.5}
      - {center: [21.454, 23.481], radius: 1.5}
      - {center: [22.465, 22.449], radius: 1.5}
      - {center: [23.477, 21.418], radius: 1.5}
      - {center: [24.488, 20.387], radius: 1.5}
      - {center: [25.5, 19.356], radius: 1.5}
      - {center: [26.512, 18.325], radius: 1.5}
      - {center: [27.523, 17.294], radius: 1.5}
      - {center: [25.536, 36.455], radius: 2.5, velocity: [0.42, -0.428]}
    oracle: {waypoints: [[35.907, 36.413], [25.0, 37.875], [22.0, 37.0], [12.875, 26.875], [12.777, 13.722]], planned_length: 40.9131, driven_length: 40.0144, optimal_time: 13.3381, step_limit: 81, oracle_steps: 55, min_clearance: 2.0554, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0343, average_visibility: 6.5282, dispersion: 1.7576, characteristic_dimension: 9.0487, tortuosity: 1.2627, score: 0.3696}
  - name: cup_mover-medium-025
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [34.054, 11.073], heading: 2.17}
    target: {center: [19.798, 39.409], radius: 2.0}
    obstacles:
      - {center: [32.067, 31.202], radius: 1.5}
      - {center: [32.741, 29.862], radius: 1.5}
      - {center: [33.415, 28.522], radius: 1.5}
      - {center: [34.09, 27.182], radius: 1.5}
      - {center: [34.764, 25.842], radius: 1.5}
      - {center: [35.438, 24.502], radius: 1.5}
      - {center: [20.454, 25.359], radius: 1.5}
      - {center: [21.128, 24.019], radius: 1.5}
      - {center: [21.802, 22.679], radius: 1.5}
      - {center: [22.477, 21.339], radius: 1.5}
      - {center: [23.151, 19.999], radius: 1.5}
      - {center: [23.825, 18.659], radius: 1.5}
      - {center: [31.393, 32.542], radius: 1.5}
      - {center: [30.103, 31.893], radius: 1.5}
      - {center: [28.812, 31.243], radius: 1.5}
      - {center: [27.522, 30.594], radius: 1.5}
      - {center: [26.232, 29.945], radius: 1.5}
      - {center: [24.941, 29.296], radius: 1.5}
      - {center: [23.651, 28.646], radius: 1.5}
      - {center: [22.361, 27.997], radius: 1.5}
      - {center: [21.07, 27.348], radius: 1.5}
      - {center: [19.78, 26.699], radius: 1.5}
      - {center: [24.229, 15.504], radius: 2.5, velocity: [0.536, 0.27]}
    oracle: {waypoints: [[34.054, 11.073], [21.0, 14.5], [19.25, 16.625], [14.75, 26.125], [15.0, 28.25], [19.798, 39.409]], planned_length: 41.0475, driven_length: 39.7078, optimal_time: 13.2359, step_limit: 80, oracle_steps: 50, min_clearance: 2.2672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1349, average_visibility: 6.5387, dispersion: 1.8554, characteristic_dimension: 9.1516, tortuosity: 1.2941, score: 0.3701}
  - name: cup_mover-medium-026
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [40.673, 32.677], heading: -2.754}
    target: {center: [8.72, 33.373], radius: 2.0}
    obstacles:
      - {center: [22.009, 38.422], radius: 1.5}
      - {center: [23.508, 38.39], radius: 1.5}
      - {center: [25.008, 38.357], radius: 1.5}
      - {center: [26.508, 38.325], radius: 1.5}
      - {center: [28.007, 38.292], radius: 1.5}
      - {center: [29.507, 38.259], radius: 1.5}
      - {center: [21.726, 25.426], radius: 1.5}
      - {center: [23.226, 25.393], radius: 1.5}
      - {center: [24.725, 25.36], radius: 1.5}
      - {center: [26.225, 25.328], radius: 1.5}
      - {center: [27.725, 25.295], radius: 1.5}
      - {center: [29.224, 25.262], radius: 1.5}
      - {center: [20.509, 38.455], radius: 1.5}
      - {center: [20.478, 37.011], radius: 1.5}
      - {center: [20.446, 35.567], radius: 1.5}
      - {center: [20.415, 34.123], radius: 1.5}
      - {center: [20.383, 32.679], radius: 1.5}
      - {center: [20.352, 31.235], radius: 1.5}
      - {center: [20.321, 29.79], radius: 1.5}
      - {center: [20.289, 28.346], radius: 1.5}
      - {center: [20.258, 26.902], radius: 1.5}
      - {center: [20.226, 25.458], radius: 1.5}
      - {center: [32.229, 25.444], radius: 2.5, velocity: [0.013, 0.6]}
    oracle: {waypoints: [[40.673, 32.677], [32.0, 42.625], [29.875, 43.25], [19.5, 43.375], [17.25, 42.25], [8.72, 33.373]], planned_length: 40.6153, driven_length: 39.8229, optimal_time: 13.2743, step_limit: 80, oracle_steps: 45, min_clearance: 3.1229, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.249, average_visibility: 6.6599, dispersion: 2.0732, characteristic_dimension: 10.0491, tortuosity: 1.2708, score: 0.3124}
  - name: cup_mover-medium-027
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [31.925, 9.636], heading: 1.783}
    target: {center: [21.366, 38.082], radius: 2.0}
    obstacles:
      - {center: [32.557, 28.457], radius: 1.5}
      - {center: [33.079, 27.051], radius: 1.5}
      - {center: [33.601, 25.644], radius: 1.5}
      - {center: [34.123, 24.238], radius: 1.5}
      - {center: [34.645, 22.832], radius: 1.5}
      - {center: [35.167, 21.426], radius: 1.5}
      - {center: [20.369, 23.933], radius: 1.5}
      - {center: [20.891, 22.527], radius: 1.5}
      - {center: [21.413, 21.121], radius: 1.5}
      - {center: [21.935, 19.714], radius: 1.5}
      - {center: [22.457, 18.308], radius: 1.5}
      - {center: [22.979, 16.902], radius: 1.5}
      - {center: [32.035, 29.863], radius: 1.5}
      - {center: [30.681, 29.361], radius: 1.5}
      - {center: [29.327, 28.858], radius: 1.5}
      - {center: [27.972, 28.355], radius: 1.5}
      - {center: [26.618, 27.853], radius: 1.5}
      - {center: [25.264, 27.35], radius: 1.5}
      - {center: [23.91, 26.847], radius: 1.5}
      - {center: [22.556, 26.345], radius: 1.5}
      - {center: [21.202, 25.842], radius: 1.5}
      - {center: [19.847, 25.339], radius: 1.5}
      - {center: [35.414, 18.318], radius: 2.5, velocity: [-0.563, -0.209]}
    oracle: {waypoints: [[31.925, 9.636], [20.375, 12.625], [19.25, 13.5], [17.875, 16.25], [14.875, 24.75], [15.375, 27.625], [21.366, 38.082]], planned_length: 40.4139, driven_length: 39.4186, optimal_time: 13.1395, step_limit: 79, oracle_steps: 45, min_clearance: 3.1519, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.293, average_visibility: 6.6508, dispersion: 1.9018, characteristic_dimension: 10.3256, tortuosity: 1.3319, score: 0.309}
  - name: cup_mover-medium-028
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [40.841, 19.169], heading: -2.717}
    target: {center: [9.208, 17.674], radius: 2.0}
    obstacles:
      - {center: [21.812, 24.383], radius: 1.5}
      - {center: [23.31, 24.454], radius: 1.5}
      - {center: [24.808, 24.525], radius: 1.5}
      - {center: [26.307, 24.596], radius: 1.5}
      - {center: [27.805, 24.666], radius: 1.5}
      - {center: [29.303, 24.737], radius: 1.5}
      - {center: [22.425, 11.398], radius: 1.5}
      - {center: [23.924, 11.468], radius: 1.5}
      - {center: [25.422, 11.539], radius: 1.5}
      - {center: [26.92, 11.61], radius: 1.5}
      - {center: [28.419, 11.681], radius: 1.5}
      - {center: [29.917, 11.752], radius: 1.5}
      - {center: [20.313, 24.312], radius: 1.5}
      - {center: [20.382, 22.87], radius: 1.5}
      - {center: [20.45, 21.427], radius: 1.5}
      - {center: [20.518, 19.984], radius: 1.5}
      - {center: [20.586, 18.541], radius: 1.5}
      - {center: [20.654, 17.098], radius: 1.5}
      - {center: [20.722, 15.655], radius: 1.5}
      - {center: [20.791, 14.213], radius: 1.5}
      - {center: [20.859, 12.77], radius: 1.5}
      - {center: [20.927, 11.327], radius: 1.5}
      - {center: [32.195, 27.105], radius: 2.5, velocity: [0.028, -0.599]}
    oracle: {waypoints: [[40.841, 19.169], [31.75, 29.125], [29.125, 29.75], [18.875, 29.125], [16.875, 28.0], [9.208, 17.674]], planned_length: 41.6054, driven_length: 41.0949, optimal_time: 13.6983, step_limit: 83, oracle_steps: 55, min_clearance: 2.0835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0178, average_visibility: 6.5427, dispersion: 1.8095, characteristic_dimension: 9.0727, tortuosity: 1.3138, score: 0.3768}
  - name: cup_mover-medium-029
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [40.548, 18.692], heading: 3.011}
    target: {center: [9.058, 30.214], radius: 2.0}
    obstacles:
      - {center: [24.59, 32.883], radius: 1.5}
      - {center: [25.998, 32.367], radius: 1.5}
      - {center: [27.407, 31.852], radius: 1.5}
      - {center: [28.816, 31.336], radius: 1.5}
      - {center: [30.224, 30.821], radius: 1.5}
      - {center: [31.633, 30.305], radius: 1.5}
      - {center: [20.123, 20.674], radius: 1.5}
      - {center: [21.531, 20.159], radius: 1.5}
      - {center: [22.94, 19.643], radius: 1.5}
      - {center: [24.349, 19.128], radius: 1.5}
      - {center: [25.757, 18.612], radius: 1.5}
      - {center: [27.166, 18.097], radius: 1.5}
      - {center: [23.181, 33.398], radius: 1.5}
      - {center: [22.685, 32.042], radius: 1.5}
      - {center: [22.188, 30.685], radius: 1.5}
      - {center: [21.692, 29.329], radius: 1.5}
      - {center: [21.196, 27.972], radius: 1.5}
      - {center: [20.699, 26.616], radius: 1.5}
      - {center: [20.203, 25.259], radius: 1.5}
      - {center: [19.707, 23.903], radius: 1.5}
      - {center: [19.21, 22.546], radius: 1.5}
      - {center: [18.714, 21.19], radius: 1.5}
      - {center: [28.599, 13.283], radius: 2.5, velocity: [0.206, 0.563]}
    oracle: {waypoints: [[40.548, 18.692], [27.75, 13.125], [23.5, 14.125], [16.125, 16.875], [9.125, 24.875], [9.058, 30.214]], planned_length: 42.163, driven_length: 40.8625, optimal_time: 13.6208, step_limit: 82, oracle_steps: 58, min_clearance: 2.0462, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9863, average_visibility: 6.5723, dispersion: 1.5176, characteristic_dimension: 9.0004, tortuosity: 1.2574, score: 0.3643}
  - name: cup_mover-medium-030
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [8.841, 17.082], heading: 0.516}
    target: {center: [39.929, 27.517], radius: 2.0}
    obstacles:
      - {center: [29.19, 16.84], radius: 1.5}
      - {center: [27.768, 16.363], radius: 1.5}
      - {center: [26.346, 15.885], radius: 1.5}
      - {center: [24.924, 15.408], radius: 1.5}
      - {center: [23.502, 14.931], radius: 1.5}
      - {center: [22.08, 14.453], radius: 1.5}
      - {center: [25.053, 29.164], radius: 1.5}
      - {center: [23.631, 28.687], radius: 1.5}
      - {center: [22.209, 28.21], radius: 1.5}
      - {center: [20.787, 27.732], radius: 1.5}
      - {center: [19.365, 27.255], radius: 1.5}
      - {center: [17.943, 26.778], radius: 1.5}
      - {center: [30.612, 17.317], radius: 1.5}
      - {center: [30.153, 18.687], radius: 1.5}
      - {center: [29.693, 20.056], radius: 1.5}
      - {center: [29.233, 21.425], radius: 1.5}
      - {center: [28.774, 22.795], radius: 1.5}
      - {center: [28.314, 24.164], radius: 1.5}
      - {center: [27.854, 25.534], radius: 1.5}
      - {center: [27.395, 26.903], radius: 1.5}
      - {center: [26.935, 28.272], radius: 1.5}
      - {center: [26.475, 29.642], radius: 1.5}
      - {center: [14.787, 26.752], radius: 2.5, velocity: [0.191, -0.569]}
    oracle: {waypoints: [[8.841, 17.082], [13.875, 29.75], [15.25, 31.0], [26.0, 34.625], [28.75, 34.125], [39.929, 27.517]], planned_length: 42.6156, driven_length: 41.7367, optimal_time: 13.9122, step_limit: 84, oracle_steps: 50, min_clearance: 2.1233, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9997, average_visibility: 6.5451, dispersion: 1.7326, characteristic_dimension: 9.0265, tortuosity: 1.2996, score: 0.3747}
  - name: cup_mover-medium-031
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [32.649, 40.378], heading: -1.601}
    target: {center: [18.766, 9.581], radius: 2.0}
    obstacles:
      - {center: [17.517, 25.877], radius: 1.5}
      - {center: [18.134, 27.244], radius: 1.5}
      - {center: [18.75, 28.612], radius: 1.5}
      - {center: [19.367, 29.979], radius: 1.5}
      - {center: [19.983, 31.347], radius: 1.5}
      - {center: [20.6, 32.714], radius: 1.5}
      - {center: [29.369, 20.534], radius: 1.5}
      - {center: [29.985, 21.902], radius: 1.5}
      - {center: [30.602, 23.269], radius: 1.5}
      - {center: [31.218, 24.637], radius: 1.5}
      - {center: [31.835, 26.004], radius: 1.5}
      - {center: [32.451, 27.372], radius: 1.5}
      - {center: [16.901, 24.509], radius: 1.5}
      - {center: [18.218, 23.916], radius: 1.5}
      - {center: [19.535, 23.322], radius: 1.5}
      - {center: [20.851, 22.728], radius: 1.5}
      - {center: [22.168, 22.135], radius: 1.5}
      - {center: [23.485, 21.541], radius: 1.5}
      - {center: [24.802, 20.948], radius: 1.5}
      - {center: [26.119, 20.354], radius: 1.5}
      - {center: [27.436, 19.76], radius: 1.5}
      - {center: [28.752, 19.167], radius: 1.5}
      - {center: [34.51, 29.734], radius: 2.5, velocity: [-0.547, 0.247]}
    oracle: {waypoints: [[32.649, 40.378], [37.5, 27.625], [36.875, 25.0], [33.0, 16.5], [24.875, 9.625], [18.766, 9.581]], planned_length: 42.437, driven_length: 41.4646, optimal_time: 13.8215, step_limit: 83, oracle_steps: 49, min_clearance: 2.1374, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0576, average_visibility: 6.5761, dispersion: 1.5556, characteristic_dimension: 9.0864, tortuosity: 1.2562, score: 0.3609}
  - name: cup_mover-medium-032
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [39.166, 32.488], heading: -2.275}
    target: {center: [11.186, 15.299], radius: 2.0}
    obstacles:
      - {center: [21.252, 28.314], radius: 1.5}
      - {center: [22.53, 29.099], radius: 1.5}
      - {center: [23.809, 29.884], radius: 1.5}
      - {center: [25.087, 30.669], radius: 1.5}
      - {center: [26.365, 31.455], radius: 1.5}
      - {center: [27.643, 32.24], radius: 1.5}
      - {center: [28.057, 17.237], radius: 1.5}
      - {center: [29.335, 18.022], radius: 1.5}
      - {center: [30.613, 18.807], radius: 1.5}
      - {center: [31.891, 19.593], radius: 1.5}
      - {center: [33.169, 20.378], radius: 1.5}
      - {center: [34.448, 21.163], radius: 1.5}
      - {center: [19.974, 27.529], radius: 1.5}
      - {center: [20.73, 26.298], radius: 1.5}
      - {center: [21.486, 25.067], radius: 1.5}
      - {center: [22.243, 23.836], radius: 1.5}
      - {center: [22.999, 22.606], radius: 1.5}
      - {center: [23.755, 21.375], radius: 1.5}
      - {center: [24.511, 20.144], radius: 1.5}
      - {center: [25.267, 18.913], radius: 1.5}
      - {center: [26.023, 17.683], radius: 1.5}
      - {center: [26.779, 16.452], radius: 1.5}
      - {center: [38.141, 20.882], radius: 2.5, velocity: [-0.314, 0.511]}
    oracle: {waypoints: [[39.166, 32.488], [28.125, 37.25], [25.75, 36.875], [16.625, 31.25], [11.125, 23.625], [11.186, 15.299]], planned_length: 42.8759, driven_length: 41.9373, optimal_time: 13.9791, step_limit: 84, oracle_steps: 48, min_clearance: 3.1259, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2913, average_visibility: 6.7017, dispersion: 1.341, characteristic_dimension: 10.2928, tortuosity: 1.3057, score: 0.2911}
  - name: cup_mover-medium-033
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [36.232, 36.696], heading: -2.07}
    target: {center: [14.043, 16.242], radius: 2.0}
    obstacles:
      - {center: [18.325, 30.499], radius: 1.5}
      - {center: [19.427, 31.516], radius: 1.5}
      - {center: [20.53, 32.533], radius: 1.5}
      - {center: [21.633, 33.549], radius: 1.5}
      - {center: [22.736, 34.566], radius: 1.5}
      - {center: [23.839, 35.583], radius: 1.5}
      - {center: [27.136, 20.941], radius: 1.5}
      - {center: [28.239, 21.958], radius: 1.5}
      - {center: [29.342, 22.974], radius: 1.5}
      - {center: [30.444, 23.991], radius: 1.5}
      - {center: [31.547, 25.008], radius: 1.5}
      - {center: [32.65, 26.024], radius: 1.5}
      - {center: [17.222, 29.483], radius: 1.5}
      - {center: [18.201, 28.421], radius: 1.5}
      - {center: [19.18, 27.359], radius: 1.5}
      - {center: [20.159, 26.297], radius: 1.5}
      - {center: [21.138, 25.235], radius: 1.5}
      - {center: [22.117, 24.173], radius: 1.5}
      - {center: [23.096, 23.11], radius: 1.5}
      - {center: [24.075, 22.048], radius: 1.5}
      - {center: [25.054, 20.986], radius: 1.5}
      - {center: [26.033, 19.924], radius: 1.5}
      - {center: [37.721, 24.949], radius: 2.5, velocity: [-0.407, 0.441]}
    oracle: {waypoints: [[36.232, 36.696], [37.625, 25.5], [36.5, 22.75], [28.125, 15.375], [26.125, 14.875], [14.043, 16.242]], planned_length: 39.6335, driven_length: 38.5074, optimal_time: 12.8358, step_limit: 78, oracle_steps: 64, min_clearance: 2.1543, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1979, average_visibility: 6.5445, dispersion: 1.9125, characteristic_dimension: 9.2676, tortuosity: 1.3133, score: 0.3692}
  - name: cup_mover-medium-034
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [31.37, 7.302], heading: 1.675}
    target: {center: [32.427, 39.818], radius: 2.0}
    obstacles:
      - {center: [38.17, 24.273], radius: 1.5}
      - {center: [38.121, 22.774], radius: 1.5}
      - {center: [38.073, 21.274], radius: 1.5}
      - {center: [38.024, 19.775], radius: 1.5}
      - {center: [37.975, 18.276], radius: 1.5}
      - {center: [37.926, 16.777], radius: 1.5}
      - {center: [25.177, 24.695], radius: 1.5}
      - {center: [25.128, 23.196], radius: 1.5}
      - {center: [25.079, 21.697], radius: 1.5}
      - {center: [25.031, 20.198], radius: 1.5}
      - {center: [24.982, 18.698], radius: 1.5}
      - {center: [24.933, 17.199], radius: 1.5}
      - {center: [38.219, 25.772], radius: 1.5}
      - {center: [36.775, 25.819], radius: 1.5}
      - {center: [35.331, 25.866], radius: 1.5}
      - {center: [33.888, 25.913], radius: 1.5}
      - {center: [32.444, 25.96], radius: 1.5}
      - {center: [31.0, 26.007], radius: 1.5}
      - {center: [29.557, 26.054], radius: 1.5}
      - {center: [28.113, 26.1], radius: 1.5}
      - {center: [26.669, 26.147], radius: 1.5}
      - {center: [25.226, 26.194], radius: 1.5}
      - {center: [22.302, 14.283], radius: 2.5, velocity: [0.6, -0.019]}
    oracle: {waypoints: [[31.37, 7.302], [41.75, 13.5], [42.875, 16.0], [43.125, 26.75], [42.25, 28.75], [32.427, 39.818]], planned_length: 42.5654, driven_length: 41.6308, optimal_time: 13.8769, step_limit: 84, oracle_steps: 47, min_clearance: 3.0931, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2741, average_visibility: 6.6741, dispersion: 1.7326, characteristic_dimension: 10.2815, tortuosity: 1.3084, score: 0.3029}
  - name: cup_mover-medium-035
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [37.823, 36.586], heading: -2.803}
    target: {center: [14.333, 16.473], radius: 2.0}
    obstacles:
      - {center: [20.409, 32.149], radius: 1.5}
      - {center: [21.549, 33.125], radius: 1.5}
      - {center: [22.688, 34.1], radius: 1.5}
      - {center: [23.828, 35.076], radius: 1.5}
      - {center: [24.967, 36.051], radius: 1.5}
      - {center: [26.107, 37.027], radius: 1.5}
      - {center: [28.864, 22.274], radius: 1.5}
      - {center: [30.004, 23.25], radius: 1.5}
      - {center: [31.143, 24.225], radius: 1.5}
      - {center: [32.283, 25.201], radius: 1.5}
      - {center: [33.422, 26.176], radius: 1.5}
      - {center: [34.562, 27.152], radius: 1.5}
      - {center: [19.27, 31.174], radius: 1.5}
      - {center: [20.21, 30.076], radius: 1.5}
      - {center: [21.149, 28.979], radius: 1.5}
      - {center: [22.088, 27.882], radius: 1.5}
      - {center: [23.028, 26.785], radius: 1.5}
      - {center: [23.967, 25.687], radius: 1.5}
      - {center: [24.907, 24.59], radius: 1.5}
      - {center: [25.846, 23.493], radius: 1.5}
      - {center: [26.786, 22.396], radius: 1.5}
      - {center: [27.725, 21.299], radius: 1.5}
      - {center: [38.482, 27.186], radius: 2.5, velocity: [-0.39, 0.456]}
    oracle: {waypoints: [[37.823, 36.586], [39.5, 26.25], [39.0, 24.75], [36.375, 22.125], [28.125, 16.25], [14.333, 16.473]], planned_length: 39.6865, driven_length: 38.3306, optimal_time: 12.7769, step_limit: 77, oracle_steps: 64, min_clearance: 2.1505, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2029, average_visibility: 6.5356, dispersion: 1.975, characteristic_dimension: 9.2038, tortuosity: 1.2833, score: 0.3684}
  - name: cup_mover-medium-036
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [19.236, 10.774], heading: 1.54}
    target: {center: [17.61, 43.557], radius: 2.0}
    obstacles:
      - {center: [24.48, 28.853], radius: 1.5}
      - {center: [24.554, 27.355], radius: 1.5}
      - {center: [24.629, 25.857], radius: 1.5}
      - {center: [24.703, 24.358], radius: 1.5}
      - {center: [24.777, 22.86], radius: 1.5}
      - {center: [24.852, 21.362], radius: 1.5}
      - {center: [11.496, 28.209], radius: 1.5}
      - {center: [11.57, 26.71], radius: 1.5}
      - {center: [11.645, 25.212], radius: 1.5}
      - {center: [11.719, 23.714], radius: 1.5}
      - {center: [11.793, 22.216], radius: 1.5}
      - {center: [11.868, 20.718], radius: 1.5}
      - {center: [24.406, 30.351], radius: 1.5}
      - {center: [22.963, 30.279], radius: 1.5}
      - {center: [21.52, 30.208], radius: 1.5}
      - {center: [20.078, 30.136], radius: 1.5}
      - {center: [18.635, 30.065], radius: 1.5}
      - {center: [17.192, 29.993], radius: 1.5}
      - {center: [15.75, 29.921], radius: 1.5}
      - {center: [14.307, 29.85], radius: 1.5}
      - {center: [12.864, 29.778], radius: 1.5}
      - {center: [11.422, 29.707], radius: 1.5}
      - {center: [12.734, 17.757], radius: 2.5, velocity: [0.599, 0.03]}
    oracle: {waypoints: [[19.236, 10.774], [29.125, 18.75], [29.875, 20.875], [29.375, 31.0], [28.5, 33.25], [17.61, 43.557]], planned_length: 42.5038, driven_length: 41.2708, optimal_time: 13.7569, step_limit: 83, oracle_steps: 46, min_clearance: 3.1758, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2164, average_visibility: 6.6779, dispersion: 1.7558, characteristic_dimension: 10.2358, tortuosity: 1.2949, score: 0.3047}
  - name: cup_mover-medium-037
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [41.321, 18.797], heading: -2.807}
    target: {center: [11.434, 23.798], radius: 2.0}
    obstacles:
      - {center: [24.302, 28.786], radius: 1.5}
      - {center: [25.781, 28.539], radius: 1.5}
      - {center: [27.261, 28.291], radius: 1.5}
      - {center: [28.74, 28.044], radius: 1.5}
      - {center: [30.22, 27.796], radius: 1.5}
      - {center: [31.699, 27.549], radius: 1.5}
      - {center: [22.157, 15.964], radius: 1.5}
      - {center: [23.636, 15.717], radius: 1.5}
      - {center: [25.115, 15.469], radius: 1.5}
      - {center: [26.595, 15.222], radius: 1.5}
      - {center: [28.074, 14.974], radius: 1.5}
      - {center: [29.554, 14.727], radius: 1.5}
      - {center: [22.822, 29.034], radius: 1.5}
      - {center: [22.584, 27.609], radius: 1.5}
      - {center: [22.346, 26.184], radius: 1.5}
      - {center: [22.107, 24.76], radius: 1.5}
      - {center: [21.869, 23.335], radius: 1.5}
      - {center: [21.631, 21.91], radius: 1.5}
      - {center: [21.392, 20.486], radius: 1.5}
      - {center: [21.154, 19.061], radius: 1.5}
      - {center: [20.915, 17.637], radius: 1.5}
      - {center: [20.677, 16.212], radius: 1.5}
      - {center: [35.041, 29.346], radius: 2.5, velocity: [-0.099, -0.592]}
    oracle: {waypoints: [[41.321, 18.797], [31.25, 10.0], [28.875, 9.75], [19.0, 11.5], [16.375, 13.625], [11.434, 23.798]], planned_length: 40.4758, driven_length: 39.6199, optimal_time: 13.2066, step_limit: 80, oracle_steps: 43, min_clearance: 3.1368, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.176, average_visibility: 6.6497, dispersion: 1.5828, characteristic_dimension: 10.1853, tortuosity: 1.3357, score: 0.3083}
  - name: cup_mover-medium-038
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [37.799, 18.771], heading: 2.945}
    target: {center: [12.23, 35.757], radius: 2.0}
    obstacles:
      - {center: [26.496, 35.247], radius: 1.5}
      - {center: [27.745, 34.417], radius: 1.5}
      - {center: [28.995, 33.587], radius: 1.5}
      - {center: [30.244, 32.757], radius: 1.5}
      - {center: [31.494, 31.927], radius: 1.5}
      - {center: [32.743, 31.097], radius: 1.5}
      - {center: [19.302, 24.419], radius: 1.5}
      - {center: [20.552, 23.589], radius: 1.5}
      - {center: [21.801, 22.759], radius: 1.5}
      - {center: [23.051, 21.929], radius: 1.5}
      - {center: [24.3, 21.099], radius: 1.5}
      - {center: [25.55, 20.269], radius: 1.5}
      - {center: [25.247, 36.077], radius: 1.5}
      - {center: [24.447, 34.874], radius: 1.5}
      - {center: [23.648, 33.671], radius: 1.5}
      - {center: [22.849, 32.468], radius: 1.5}
      - {center: [22.049, 31.265], radius: 1.5}
      - {center: [21.25, 30.062], radius: 1.5}
      - {center: [20.451, 28.858], radius: 1.5}
      - {center: [19.652, 27.655], radius: 1.5}
      - {center: [18.852, 26.452], radius: 1.5}
      - {center: [18.053, 25.249], radius: 1.5}
      - {center: [35.431, 29.722], radius: 2.5, velocity: [-0.332, -0.5]}
    oracle: {waypoints: [[37.799, 18.771], [25.375, 15.25], [23.125, 15.875], [14.25, 22.0], [12.125, 27.125], [12.23, 35.757]], planned_length: 40.2126, driven_length: 39.1234, optimal_time: 13.0411, step_limit: 79, oracle_steps: 43, min_clearance: 3.0606, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2585, average_visibility: 6.6601, dispersion: 1.5556, characteristic_dimension: 10.261, tortuosity: 1.31, score: 0.3}
  - name: cup_mover-medium-039
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [10.953, 28.277], heading: -0.848}
    target: {center: [39.349, 18.434], radius: 2.0}
    obstacles:
      - {center: [24.186, 16.829], radius: 1.5}
      - {center: [22.768, 17.321], radius: 1.5}
      - {center: [21.351, 17.812], radius: 1.5}
      - {center: [19.934, 18.303], radius: 1.5}
      - {center: [18.517, 18.795], radius: 1.5}
      - {center: [17.099, 19.286], radius: 1.5}
      - {center: [28.444, 29.112], radius: 1.5}
      - {center: [27.026, 29.604], radius: 1.5}
      - {center: [25.609, 30.095], radius: 1.5}
      - {center: [24.192, 30.586], radius: 1.5}
      - {center: [22.775, 31.078], radius: 1.5}
      - {center: [21.357, 31.569], radius: 1.5}
      - {center: [25.603, 16.338], radius: 1.5}
      - {center: [26.076, 17.703], radius: 1.5}
      - {center: [26.549, 19.068], radius: 1.5}
      - {center: [27.022, 20.432], radius: 1.5}
      - {center: [27.495, 21.797], radius: 1.5}
      - {center: [27.968, 23.162], radius: 1.5}
      - {center: [28.442, 24.527], radius: 1.5}
      - {center: [28.915, 25.892], radius: 1.5}
      - {center: [29.388, 27.256], radius: 1.5}
      - {center: [29.861, 28.621], radius: 1.5}
      - {center: [18.758, 33.229], radius: 2.5, velocity: [-0.197, -0.567]}
    oracle: {waypoints: [[10.953, 28.277], [19.25, 36.125], [21.375, 36.625], [23.5, 36.125], [32.5, 32.875], [39.375, 23.875], [39.349, 18.434]], planned_length: 42.122, driven_length: 41.2334, optimal_time: 13.7445, step_limit: 83, oracle_steps: 63, min_clearance: 2.091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0937, average_visibility: 6.5741, dispersion: 1.8353, characteristic_dimension: 9.1308, tortuosity: 1.4016, score: 0.3823}
  - name: cup_mover-medium-040
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [9.732, 18.282], heading: 0.255}
    target: {center: [39.557, 32.237], radius: 2.0}
    obstacles:
      - {center: [28.363, 19.701], radius: 1.5}
      - {center: [27.004, 19.065], radius: 1.5}
      - {center: [25.646, 18.43], radius: 1.5}
      - {center: [24.287, 17.794], radius: 1.5}
      - {center: [22.928, 17.158], radius: 1.5}
      - {center: [21.57, 16.523], radius: 1.5}
      - {center: [22.854, 31.476], radius: 1.5}
      - {center: [21.495, 30.84], radius: 1.5}
      - {center: [20.136, 30.205], radius: 1.5}
      - {center: [18.778, 29.569], radius: 1.5}
      - {center: [17.419, 28.933], radius: 1.5}
      - {center: [16.06, 28.298], radius: 1.5}
      - {center: [29.721, 20.337], radius: 1.5}
      - {center: [29.109, 21.645], radius: 1.5}
      - {center: [28.497, 22.953], radius: 1.5}
      - {center: [27.885, 24.262], radius: 1.5}
      - {center: [27.273, 25.57], radius: 1.5}
      - {center: [26.661, 26.878], radius: 1.5}
      - {center: [26.049, 28.187], radius: 1.5}
      - {center: [25.437, 29.495], radius: 1.5}
      - {center: [24.824, 30.803], radius: 1.5}
      - {center: [24.212, 32.112], radius: 1.5}
      - {center: [12.849, 28.082], radius: 2.5, velocity: [0.254, -0.543]}
    oracle: {waypoints: [[9.732, 18.282], [11.25, 29.75], [12.375, 31.75], [14.0, 32.875], [23.125, 37.0], [25.75, 36.875], [39.557, 32.237]], planned_length: 43.0464, driven_length: 42.0941, optimal_time: 14.0314, step_limit: 85, oracle_steps: 56, min_clearance: 2.0412, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0262, average_visibility: 6.5687, dispersion: 1.7816, characteristic_dimension: 9.0512, tortuosity: 1.3073, score: 0.3747}
  - name: cup_mover-medium-041
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [39.949, 17.424], heading: -2.923}
    target: {center: [8.288, 25.132], radius: 2.0}
    obstacles:
      - {center: [24.228, 27.396], radius: 1.5}
      - {center: [25.686, 27.041], radius: 1.5}
      - {center: [27.143, 26.686], radius: 1.5}
      - {center: [28.6, 26.332], radius: 1.5}
      - {center: [30.058, 25.977], radius: 1.5}
      - {center: [31.515, 25.622], radius: 1.5}
      - {center: [21.153, 14.765], radius: 1.5}
      - {center: [22.611, 14.41], radius: 1.5}
      - {center: [24.068, 14.055], radius: 1.5}
      - {center: [25.525, 13.7], radius: 1.5}
      - {center: [26.983, 13.346], radius: 1.5}
      - {center: [28.44, 12.991], radius: 1.5}
      - {center: [22.771, 27.751], radius: 1.5}
      - {center: [22.429, 26.347], radius: 1.5}
      - {center: [22.087, 24.944], radius: 1.5}
      - {center: [21.746, 23.54], radius: 1.5}
      - {center: [21.404, 22.137], radius: 1.5}
      - {center: [21.062, 20.733], radius: 1.5}
      - {center: [20.721, 19.33], radius: 1.5}
      - {center: [20.379, 17.927], radius: 1.5}
      - {center: [20.037, 16.523], radius: 1.5}
      - {center: [19.696, 15.12], radius: 1.5}
      - {center: [31.343, 12.229], radius: 2.5, velocity: [0.142, 0.583]}
    oracle: {waypoints: [[39.949, 17.424], [35.25, 29.0], [33.125, 30.375], [22.875, 32.75], [20.125, 32.0], [8.288, 25.132]], planned_length: 42.0816, driven_length: 41.0794, optimal_time: 13.6931, step_limit: 83, oracle_steps: 47, min_clearance: 3.1095, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2317, average_visibility: 6.6761, dispersion: 1.5176, characteristic_dimension: 10.2337, tortuosity: 1.2914, score: 0.2978}
  - name: cup_mover-medium-042
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [35.817, 34.375], heading: -2.77}
    target: {center: [12.483, 13.301], radius: 2.0}
    obstacles:
      - {center: [17.033, 26.726], radius: 1.5}
      - {center: [18.146, 27.731], radius: 1.5}
      - {center: [19.259, 28.736], radius: 1.5}
      - {center: [20.372, 29.742], radius: 1.5}
      - {center: [21.485, 30.747], radius: 1.5}
      - {center: [22.599, 31.753], radius: 1.5}
      - {center: [25.746, 17.078], radius: 1.5}
      - {center: [26.859, 18.083], radius: 1.5}
      - {center: [27.972, 19.089], radius: 1.5}
      - {center: [29.086, 20.094], radius: 1.5}
      - {center: [30.199, 21.099], radius: 1.5}
      - {center: [31.312, 22.105], radius: 1.5}
      - {center: [15.919, 25.72], radius: 1.5}
      - {center: [16.888, 24.648], radius: 1.5}
      - {center: [17.856, 23.576], radius: 1.5}
      - {center: [18.824, 22.504], radius: 1.5}
      - {center: [19.792, 21.432], radius: 1.5}
      - {center: [20.76, 20.36], radius: 1.5}
      - {center: [21.728, 19.288], radius: 1.5}
      - {center: [22.696, 18.216], radius: 1.5}
      - {center: [23.665, 17.144], radius: 1.5}
      - {center: [24.633, 16.073], radius: 1.5}
      - {center: [36.066, 21.316], radius: 2.5, velocity: [-0.402, 0.445]}
    oracle: {waypoints: [[35.817, 34.375], [36.125, 20.75], [35.25, 19.0], [27.0, 11.625], [23.875, 11.125], [12.483, 13.301]], planned_length: 41.4136, driven_length: 40.7089, optimal_time: 13.5696, step_limit: 82, oracle_steps: 59, min_clearance: 2.0273, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9888, average_visibility: 6.5353, dispersion: 1.7485, characteristic_dimension: 9.018, tortuosity: 1.3171, score: 0.378}
  - name: cup_mover-medium-043
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [36.791, 13.926], heading: 2.552}
    target: {center: [12.589, 35.088], radius: 2.0}
    obstacles:
      - {center: [27.784, 31.413], radius: 1.5}
      - {center: [28.913, 30.426], radius: 1.5}
      - {center: [30.042, 29.438], radius: 1.5}
      - {center: [31.172, 28.451], radius: 1.5}
      - {center: [32.301, 27.464], radius: 1.5}
      - {center: [33.43, 26.476], radius: 1.5}
      - {center: [19.227, 21.627], radius: 1.5}
      - {center: [20.356, 20.639], radius: 1.5}
      - {center: [21.485, 19.652], radius: 1.5}
      - {center: [22.614, 18.665], radius: 1.5}
      - {center: [23.744, 17.677], radius: 1.5}
      - {center: [24.873, 16.69], radius: 1.5}
      - {center: [26.655, 32.401], radius: 1.5}
      - {center: [25.704, 31.313], radius: 1.5}
      - {center: [24.753, 30.226], radius: 1.5}
      - {center: [23.802, 29.138], radius: 1.5}
      - {center: [22.852, 28.051], radius: 1.5}
      - {center: [21.901, 26.964], radius: 1.5}
      - {center: [20.95, 25.876], radius: 1.5}
      - {center: [19.999, 24.789], radius: 1.5}
      - {center: [19.048, 23.702], radius: 1.5}
      - {center: [18.098, 22.614], radius: 1.5}
      - {center: [24.633, 11.858], radius: 2.5, velocity: [0.395, 0.452]}
    oracle: {waypoints: [[36.791, 13.926], [24.625, 11.625], [22.75, 12.125], [14.375, 19.25], [12.625, 23.375], [12.589, 35.088]], planned_length: 41.5119, driven_length: 40.1742, optimal_time: 13.3914, step_limit: 81, oracle_steps: 60, min_clearance: 2.0847, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0429, average_visibility: 6.5609, dispersion: 1.7143, characteristic_dimension: 9.0484, tortuosity: 1.2912, score: 0.3708}
  - name: cup_mover-medium-044
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [43.301, 20.63], heading: -3.074}
    target: {center: [11.68, 23.603], radius: 2.0}
    obstacles:
      - {center: [26.41, 29.458], radius: 1.5}
      - {center: [27.903, 29.318], radius: 1.5}
      - {center: [29.396, 29.177], radius: 1.5}
      - {center: [30.89, 29.037], radius: 1.5}
      - {center: [32.383, 28.896], radius: 1.5}
      - {center: [33.877, 28.756], radius: 1.5}
      - {center: [25.192, 16.515], radius: 1.5}
      - {center: [26.686, 16.375], radius: 1.5}
      - {center: [28.179, 16.234], radius: 1.5}
      - {center: [29.673, 16.094], radius: 1.5}
      - {center: [31.166, 15.954], radius: 1.5}
      - {center: [32.659, 15.813], radius: 1.5}
      - {center: [24.916, 29.599], radius: 1.5}
      - {center: [24.781, 28.161], radius: 1.5}
      - {center: [24.646, 26.722], radius: 1.5}
      - {center: [24.51, 25.284], radius: 1.5}
      - {center: [24.375, 23.846], radius: 1.5}
      - {center: [24.24, 22.408], radius: 1.5}
      - {center: [24.105, 20.97], radius: 1.5}
      - {center: [23.969, 19.532], radius: 1.5}
      - {center: [23.834, 18.094], radius: 1.5}
      - {center: [23.699, 16.656], radius: 1.5}
      - {center: [35.403, 12.946], radius: 2.5, velocity: [0.056, 0.597]}
    oracle: {waypoints: [[43.301, 20.63], [35.0, 11.375], [31.75, 10.875], [22.625, 11.75], [20.25, 13.0], [11.68, 23.603]], planned_length: 41.2046, driven_length: 40.0486, optimal_time: 13.3495, step_limit: 81, oracle_steps: 59, min_clearance: 2.1064, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0939, average_visibility: 6.5515, dispersion: 1.8554, characteristic_dimension: 9.1283, tortuosity: 1.2974, score: 0.372}
  - name: cup_mover-medium-045
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [28.007, 8.901], heading: 2.236}
    target: {center: [19.193, 40.569], radius: 2.0}
    obstacles:
      - {center: [28.203, 27.821], radius: 1.5}
      - {center: [28.605, 26.376], radius: 1.5}
      - {center: [29.008, 24.931], radius: 1.5}
      - {center: [29.41, 23.486], radius: 1.5}
      - {center: [29.812, 22.04], radius: 1.5}
      - {center: [30.214, 20.595], radius: 1.5}
      - {center: [15.679, 24.335], radius: 1.5}
      - {center: [16.081, 22.89], radius: 1.5}
      - {center: [16.484, 21.445], radius: 1.5}
      - {center: [16.886, 20.0], radius: 1.5}
      - {center: [17.288, 18.555], radius: 1.5}
      - {center: [17.69, 17.11], radius: 1.5}
      - {center: [27.801, 29.266], radius: 1.5}
      - {center: [26.409, 28.879], radius: 1.5}
      - {center: [25.018, 28.491], radius: 1.5}
      - {center: [23.626, 28.104], radius: 1.5}
      - {center: [22.235, 27.717], radius: 1.5}
      - {center: [20.843, 27.329], radius: 1.5}
      - {center: [19.452, 26.942], radius: 1.5}
      - {center: [18.06, 26.555], radius: 1.5}
      - {center: [16.669, 26.167], radius: 1.5}
      - {center: [15.277, 25.78], radius: 1.5}
      - {center: [32.437, 18.1], radius: 2.5, velocity: [-0.578, -0.161]}
    oracle: {waypoints: [[28.007, 8.901], [34.875, 18.75], [35.125, 21.625], [32.0, 32.0], [21.875, 40.625], [19.193, 40.569]], planned_length: 41.7116, driven_length: 40.3562, optimal_time: 13.4521, step_limit: 81, oracle_steps: 54, min_clearance: 2.1501, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.035, average_visibility: 6.5592, dispersion: 1.7143, characteristic_dimension: 9.0381, tortuosity: 1.2689, score: 0.3686}
  - name: cup_mover-medium-046
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [13.479, 15.706], heading: 1.163}
    target: {center: [37.855, 36.15], radius: 2.0}
    obstacles:
      - {center: [30.636, 22.268], radius: 1.5}
      - {center: [29.487, 21.304], radius: 1.5}
      - {center: [28.338, 20.34], radius: 1.5}
      - {center: [27.189, 19.376], radius: 1.5}
      - {center: [26.039, 18.412], radius: 1.5}
      - {center: [24.89, 17.448], radius: 1.5}
      - {center: [22.283, 32.229], radius: 1.5}
      - {center: [21.133, 31.265], radius: 1.5}
      - {center: [19.984, 30.301], radius: 1.5}
      - {center: [18.835, 29.337], radius: 1.5}
      - {center: [17.685, 28.373], radius: 1.5}
      - {center: [16.536, 27.409], radius: 1.5}
      - {center: [31.786, 23.232], radius: 1.5}
      - {center: [30.858, 24.339], radius: 1.5}
      - {center: [29.929, 25.445], radius: 1.5}
      - {center: [29.001, 26.552], radius: 1.5}
      - {center: [28.073, 27.659], radius: 1.5}
      - {center: [27.145, 28.765], radius: 1.5}
      - {center: [26.217, 29.872], radius: 1.5}
      - {center: [25.288, 30.979], radius: 1.5}
      - {center: [24.36, 32.086], radius: 1.5}
      - {center: [23.432, 33.192], radius: 1.5}
      - {center: [23.279, 14.701], radius: 2.5, velocity: [-0.386, 0.46]}
    oracle: {waypoints: [[13.479, 15.706], [24.625, 12.375], [27.0, 12.875], [35.25, 19.625], [37.875, 24.375], [37.855, 36.15]], planned_length: 41.9217, driven_length: 40.858, optimal_time: 13.6193, step_limit: 82, oracle_steps: 55, min_clearance: 2.0612, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.005, average_visibility: 6.567, dispersion: 1.7988, characteristic_dimension: 9.0051, tortuosity: 1.3177, score: 0.378}
  - name: cup_mover-medium-047
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [9.679, 22.217], heading: -0.081}
    target: {center: [39.15, 31.662], radius: 2.0}
    obstacles:
      - {center: [26.546, 21.967], radius: 1.5}
      - {center: [25.118, 21.509], radius: 1.5}
      - {center: [23.689, 21.051], radius: 1.5}
      - {center: [22.261, 20.593], radius: 1.5}
      - {center: [20.833, 20.136], radius: 1.5}
      - {center: [19.404, 19.678], radius: 1.5}
      - {center: [22.579, 34.347], radius: 1.5}
      - {center: [21.15, 33.889], radius: 1.5}
      - {center: [19.722, 33.431], radius: 1.5}
      - {center: [18.294, 32.973], radius: 1.5}
      - {center: [16.865, 32.515], radius: 1.5}
      - {center: [15.437, 32.058], radius: 1.5}
      - {center: [27.975, 22.425], radius: 1.5}
      - {center: [27.534, 23.8], radius: 1.5}
      - {center: [27.093, 25.176], radius: 1.5}
      - {center: [26.652, 26.551], radius: 1.5}
      - {center: [26.211, 27.927], radius: 1.5}
      - {center: [25.771, 29.302], radius: 1.5}
      - {center: [25.33, 30.678], radius: 1.5}
      - {center: [24.889, 32.053], radius: 1.5}
      - {center: [24.448, 33.429], radius: 1.5}
      - {center: [24.007, 34.804], radius: 1.5}
      - {center: [17.086, 17.08], radius: 2.5, velocity: [-0.183, 0.571]}
    oracle: {waypoints: [[9.679, 22.217], [17.25, 15.125], [19.375, 14.625], [21.5, 15.125], [30.75, 18.25], [39.125, 28.375], [39.15, 31.662]], planned_length: 40.9305, driven_length: 40.22, optimal_time: 13.4067, step_limit: 81, oracle_steps: 66, min_clearance: 2.1596, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3068, average_visibility: 6.5872, dispersion: 1.8545, characteristic_dimension: 9.316, tortuosity: 1.3226, score: 0.3628}
  - name: cup_mover-medium-048
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [35.894, 11.926], heading: 2.436}
    target: {center: [14.98, 38.107], radius: 2.0}
    obstacles:
      - {center: [27.933, 30.439], radius: 1.5}
      - {center: [28.87, 29.267], radius: 1.5}
      - {center: [29.806, 28.095], radius: 1.5}
      - {center: [30.742, 26.923], radius: 1.5}
      - {center: [31.678, 25.751], radius: 1.5}
      - {center: [32.614, 24.579], radius: 1.5}
      - {center: [17.776, 22.325], radius: 1.5}
      - {center: [18.712, 21.154], radius: 1.5}
      - {center: [19.649, 19.982], radius: 1.5}
      - {center: [20.585, 18.81], radius: 1.5}
      - {center: [21.521, 17.638], radius: 1.5}
      - {center: [22.457, 16.466], radius: 1.5}
      - {center: [26.997, 31.611], radius: 1.5}
      - {center: [25.869, 30.71], radius: 1.5}
      - {center: [24.74, 29.808], radius: 1.5}
      - {center: [23.611, 28.907], radius: 1.5}
      - {center: [22.483, 28.005], radius: 1.5}
      - {center: [21.354, 27.104], radius: 1.5}
      - {center: [20.226, 26.202], radius: 1.5}
      - {center: [19.097, 25.301], radius: 1.5}
      - {center: [17.969, 24.399], radius: 1.5}
      - {center: [16.84, 23.497], radius: 1.5}
      - {center: [35.46, 23.013], radius: 2.5, velocity: [-0.469, -0.374]}
    oracle: {waypoints: [[35.894, 11.926], [37.625, 24.625], [37.375, 26.125], [34.5, 30.25], [28.875, 36.25], [14.98, 38.107]], planned_length: 41.6081, driven_length: 39.9863, optimal_time: 13.3288, step_limit: 80, oracle_steps: 48, min_clearance: 2.1935, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0471, average_visibility: 6.5383, dispersion: 1.7024, characteristic_dimension: 9.0475, tortuosity: 1.2417, score: 0.3648}
  - name: cup_mover-medium-049
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [34.18, 38.485], heading: -1.824}
    target: {center: [14.184, 11.515], radius: 2.0}
    obstacles:
      - {center: [16.882, 26.934], radius: 1.5}
      - {center: [17.775, 28.139], radius: 1.5}
      - {center: [18.669, 29.344], radius: 1.5}
      - {center: [19.562, 30.549], radius: 1.5}
      - {center: [20.456, 31.754], radius: 1.5}
      - {center: [21.349, 32.959], radius: 1.5}
      - {center: [27.325, 19.192], radius: 1.5}
      - {center: [28.218, 20.397], radius: 1.5}
      - {center: [29.112, 21.602], radius: 1.5}
      - {center: [30.005, 22.807], radius: 1.5}
      - {center: [30.898, 24.012], radius: 1.5}
      - {center: [31.792, 25.217], radius: 1.5}
      - {center: [15.989, 25.729], radius: 1.5}
      - {center: [17.149, 24.869], radius: 1.5}
      - {center: [18.309, 24.009], radius: 1.5}
      - {center: [19.47, 23.149], radius: 1.5}
      - {center: [20.63, 22.288], radius: 1.5}
      - {center: [21.79, 21.428], radius: 1.5}
      - {center: [22.951, 20.568], radius: 1.5}
      - {center: [24.111, 19.707], radius: 1.5}
      - {center: [25.271, 18.847], radius: 1.5}
      - {center: [26.432, 17.987], radius: 1.5}
      - {center: [36.646, 25.352], radius: 2.5, velocity: [-0.482, 0.357]}
    oracle: {waypoints: [[34.18, 38.485], [36.75, 24.5], [36.0, 22.5], [29.625, 14.125], [22.875, 11.625], [14.184, 11.515]], planned_length: 42.7702, driven_length: 41.749, optimal_time: 13.9163, step_limit: 84, oracle_steps: 59, min_clearance: 2.0505, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9914, average_visibility: 6.5762, dispersion: 1.6301, characteristic_dimension: 9.0031, tortuosity: 1.2739, score: 0.3688}
