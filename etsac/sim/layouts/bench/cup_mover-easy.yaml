layouts:
  - name: cup_mover-easy-000
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
    start: {position: [29.774, 7.627], heading: 1.906}
    target: {center: [25.992, 37.71], radius: 2.0}
    obstacles:
      - {center: [34.686, 25.261], radius: 1.5}
      - {center: [34.842, 24.021], radius: 1.5}
      - {center: [34.998, 22.781], radius: 1.5}
      - {center: [35.153, 21.54], radius: 1.5}
      - {center: [17.819, 23.141], radius: 1.5}
      - {center: [17.974, 21.901], radius: 1.5}
      - {center: [18.13, 20.66], radius: 1.5}
      - {center: [18.286, 19.42], radius: 1.5}
      - {center: [34.53, 26.501], radius: 1.5}
      - {center: [33.124, 26.325], radius: 1.5}
      - {center: [31.719, 26.148], radius: 1.5}
      - {center: [30.313, 25.971], radius: 1.5}
      - {center: [28.907, 25.795], radius: 1.5}
      - {center: [27.502, 25.618], radius: 1.5}
      - {center: [26.096, 25.441], radius: 1.5}
      - {center: [24.691, 25.265], radius: 1.5}
      - {center: [23.285, 25.088], radius: 1.5}
      - {center: [21.879, 24.911], radius: 1.5}
      - {center: [20.474, 24.735], radius: 1.5}
      - {center: [19.068, 24.558], radius: 1.5}
      - {center: [17.663, 24.381], radius: 1.5}
      - {center: [36.389, 18.672], radius: 2.5, velocity: [-0.397, -0.05]}
    oracle: {waypoints: [[29.774, 7.627], [39.875, 19.875], [40.125, 22.125], [39.125, 28.5], [38.0, 30.125], [26.125, 37.625], [25.992, 37.71]], planned_length: 40.7721, driven_length: 39.411, optimal_time: 13.137, step_limit: 79, oracle_steps: 51, min_clearance: 1.975, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9438, average_visibility: 6.596, dispersion: 1.6242, characteristic_dimension: 8.9488, tortuosity: 1.3447, score: 0.3791}
  - name: cup_mover-easy-001
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [15.006, 35.296], heading: -0.888}
    target: {center: [36.044, 13.821], radius: 2.0}
    obstacles:
      - {center: [21.26, 15.346], radius: 1.5}
      - {center: [20.386, 16.238], radius: 1.5}
      - {center: [19.511, 17.131], radius: 1.5}
      - {center: [18.636, 18.024], radius: 1.5}
      - {center: [33.404, 27.242], radius: 1.5}
      - {center: [32.529, 28.135], radius: 1.5}
      - {center: [31.655, 29.028], radius: 1.5}
      - {center: [30.78, 29.921], radius: 1.5}
      - {center: [22.135, 14.453], radius: 1.5}
      - {center: [23.147, 15.444], radius: 1.5}
      - {center: [24.159, 16.435], radius: 1.5}
      - {center: [25.171, 17.427], radius: 1.5}
      - {center: [26.183, 18.418], radius: 1.5}
      - {center: [27.195, 19.41], radius: 1.5}
      - {center: [28.207, 20.401], radius: 1.5}
      - {center: [29.219, 21.392], radius: 1.5}
      - {center: [30.231, 22.384], radius: 1.5}
      - {center: [31.243, 23.375], radius: 1.5}
      - {center: [32.255, 24.367], radius: 1.5}
      - {center: [33.267, 25.358], radius: 1.5}
      - {center: [34.279, 26.349], radius: 1.5}
      - {center: [29.577, 32.943], radius: 2.5, velocity: [-0.286, -0.28]}
    oracle: {waypoints: [[15.006, 35.296], [32.5, 34.625], [34.0, 33.75], [38.625, 28.875], [39.25, 27.0], [38.875, 24.375], [36.044, 13.821]], planned_length: 41.5184, driven_length: 40.727, optimal_time: 13.5757, step_limit: 82, oracle_steps: 51, min_clearance: 2.0013, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9711, average_visibility: 6.5912, dispersion: 1.619, characteristic_dimension: 9.0003, tortuosity: 1.3811, score: 0.3811}
  - name: cup_mover-easy-002
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [10.932, 20.704], heading: -0.114}
    target: {center: [41.143, 31.66], radius: 2.0}
    obstacles:
      - {center: [29.768, 19.834], radius: 1.5}
      - {center: [28.593, 19.407], radius: 1.5}
      - {center: [27.418, 18.981], radius: 1.5}
      - {center: [26.243, 18.555], radius: 1.5}
      - {center: [23.973, 35.815], radius: 1.5}
      - {center: [22.797, 35.389], radius: 1.5}
      - {center: [21.622, 34.963], radius: 1.5}
      - {center: [20.447, 34.537], radius: 1.5}
      - {center: [30.943, 20.26], radius: 1.5}
      - {center: [30.46, 21.592], radius: 1.5}
      - {center: [29.977, 22.923], radius: 1.5}
      - {center: [29.494, 24.255], radius: 1.5}
      - {center: [29.011, 25.587], radius: 1.5}
      - {center: [28.528, 26.919], radius: 1.5}
      - {center: [28.046, 28.251], radius: 1.5}
      - {center: [27.563, 29.582], radius: 1.5}
      - {center: [27.08, 30.914], radius: 1.5}
      - {center: [26.597, 32.246], radius: 1.5}
      - {center: [26.114, 33.578], radius: 1.5}
      - {center: [25.631, 34.91], radius: 1.5}
      - {center: [25.148, 36.241], radius: 1.5}
      - {center: [24.026, 15.868], radius: 2.5, velocity: [-0.136, 0.376]}
    oracle: {waypoints: [[10.932, 20.704], [25.375, 13.625], [28.625, 14.125], [34.0, 16.25], [41.125, 26.625], [41.143, 31.66]], planned_length: 42.7736, driven_length: 41.3747, optimal_time: 13.7916, step_limit: 83, oracle_steps: 57, min_clearance: 2.0245, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9845, average_visibility: 6.6348, dispersion: 1.3988, characteristic_dimension: 9.0128, tortuosity: 1.331, score: 0.3682}
  - name: cup_mover-easy-003
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [23.214, 39.227], heading: -2.153}
    target: {center: [18.983, 8.782], radius: 2.0}
    obstacles:
      - {center: [11.329, 23.488], radius: 1.5}
      - {center: [11.501, 24.726], radius: 1.5}
      - {center: [11.673, 25.964], radius: 1.5}
      - {center: [11.845, 27.202], radius: 1.5}
      - {center: [28.167, 21.148], radius: 1.5}
      - {center: [28.339, 22.386], radius: 1.5}
      - {center: [28.511, 23.624], radius: 1.5}
      - {center: [28.683, 24.862], radius: 1.5}
      - {center: [11.157, 22.25], radius: 1.5}
      - {center: [12.56, 22.055], radius: 1.5}
      - {center: [13.963, 21.86], radius: 1.5}
      - {center: [15.366, 21.665], radius: 1.5}
      - {center: [16.769, 21.47], radius: 1.5}
      - {center: [18.172, 21.275], radius: 1.5}
      - {center: [19.576, 21.08], radius: 1.5}
      - {center: [20.979, 20.885], radius: 1.5}
      - {center: [22.382, 20.69], radius: 1.5}
      - {center: [23.785, 20.495], radius: 1.5}
      - {center: [25.188, 20.3], radius: 1.5}
      - {center: [26.591, 20.105], radius: 1.5}
      - {center: [27.995, 19.91], radius: 1.5}
      - {center: [29.162, 27.824], radius: 2.5, velocity: [-0.396, 0.055]}
    oracle: {waypoints: [[23.214, 39.227], [33.375, 26.625], [33.625, 24.0], [32.625, 18.0], [31.875, 16.75], [22.625, 8.875], [18.983, 8.782]], planned_length: 42.1569, driven_length: 40.7597, optimal_time: 13.5866, step_limit: 82, oracle_steps: 50, min_clearance: 2.2407, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.102, average_visibility: 6.6279, dispersion: 1.5176, characteristic_dimension: 9.1022, tortuosity: 1.3715, score: 0.3699}
  - name: cup_mover-easy-004
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [41.345, 31.738], heading: 2.932}
    target: {center: [11.581, 23.541], radius: 2.0}
    obstacles:
      - {center: [22.298, 34.301], radius: 1.5}
      - {center: [23.503, 34.633], radius: 1.5}
      - {center: [24.708, 34.965], radius: 1.5}
      - {center: [25.914, 35.296], radius: 1.5}
      - {center: [26.812, 17.911], radius: 1.5}
      - {center: [28.017, 18.243], radius: 1.5}
      - {center: [29.222, 18.575], radius: 1.5}
      - {center: [30.428, 18.907], radius: 1.5}
      - {center: [21.093, 33.969], radius: 1.5}
      - {center: [21.469, 32.603], radius: 1.5}
      - {center: [21.845, 31.237], radius: 1.5}
      - {center: [22.222, 29.871], radius: 1.5}
      - {center: [22.598, 28.506], radius: 1.5}
      - {center: [22.974, 27.14], radius: 1.5}
      - {center: [23.35, 25.774], radius: 1.5}
      - {center: [23.726, 24.408], radius: 1.5}
      - {center: [24.102, 23.042], radius: 1.5}
      - {center: [24.479, 21.677], radius: 1.5}
      - {center: [24.855, 20.311], radius: 1.5}
      - {center: [25.231, 18.945], radius: 1.5}
      - {center: [25.607, 17.579], radius: 1.5}
      - {center: [33.084, 20.559], radius: 2.5, velocity: [-0.106, 0.386]}
    oracle: {waypoints: [[41.345, 31.738], [27.25, 40.125], [24.5, 40.125], [18.5, 38.25], [12.875, 31.625], [11.581, 23.541]], planned_length: 42.3155, driven_length: 41.5654, optimal_time: 13.8551, step_limit: 84, oracle_steps: 45, min_clearance: 3.1384, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2487, average_visibility: 6.7713, dispersion: 1.193, characteristic_dimension: 10.2633, tortuosity: 1.3707, score: 0.2948}
  - name: cup_mover-easy-005
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [28.674, 39.153], heading: -2.386}
    target: {center: [16.007, 9.636], radius: 2.0}
    obstacles:
      - {center: [13.951, 24.712], radius: 1.5}
      - {center: [14.444, 25.861], radius: 1.5}
      - {center: [14.937, 27.01], radius: 1.5}
      - {center: [15.43, 28.158], radius: 1.5}
      - {center: [29.573, 18.008], radius: 1.5}
      - {center: [30.066, 19.156], radius: 1.5}
      - {center: [30.559, 20.305], radius: 1.5}
      - {center: [31.052, 21.454], radius: 1.5}
      - {center: [13.458, 23.564], radius: 1.5}
      - {center: [14.76, 23.005], radius: 1.5}
      - {center: [16.062, 22.446], radius: 1.5}
      - {center: [17.364, 21.887], radius: 1.5}
      - {center: [18.665, 21.329], radius: 1.5}
      - {center: [19.967, 20.77], radius: 1.5}
      - {center: [21.269, 20.211], radius: 1.5}
      - {center: [22.571, 19.653], radius: 1.5}
      - {center: [23.873, 19.094], radius: 1.5}
      - {center: [25.175, 18.535], radius: 1.5}
      - {center: [26.476, 17.976], radius: 1.5}
      - {center: [27.778, 17.418], radius: 1.5}
      - {center: [29.08, 16.859], radius: 1.5}
      - {center: [29.702, 25.298], radius: 2.5, velocity: [-0.368, 0.158]}
    oracle: {waypoints: [[28.674, 39.153], [12.375, 32.125], [10.875, 30.25], [8.5, 24.25], [8.625, 22.25], [16.007, 9.636]], planned_length: 43.223, driven_length: 42.2277, optimal_time: 14.0759, step_limit: 85, oracle_steps: 46, min_clearance: 3.1766, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3354, average_visibility: 6.7531, dispersion: 1.2644, characteristic_dimension: 10.3529, tortuosity: 1.3457, score: 0.2896}
  - name: cup_mover-easy-006
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [37.08, 36.889], heading: -2.817}
    target: {center: [12.54, 14.369], radius: 2.0}
    obstacles:
      - {center: [17.195, 31.924], radius: 1.5}
      - {center: [18.116, 32.769], radius: 1.5}
      - {center: [19.037, 33.615], radius: 1.5}
      - {center: [19.958, 34.46], radius: 1.5}
      - {center: [28.689, 19.399], radius: 1.5}
      - {center: [29.61, 20.244], radius: 1.5}
      - {center: [30.531, 21.089], radius: 1.5}
      - {center: [31.452, 21.934], radius: 1.5}
      - {center: [16.274, 31.079], radius: 1.5}
      - {center: [17.232, 30.035], radius: 1.5}
      - {center: [18.19, 28.992], radius: 1.5}
      - {center: [19.147, 27.948], radius: 1.5}
      - {center: [20.105, 26.904], radius: 1.5}
      - {center: [21.063, 25.86], radius: 1.5}
      - {center: [22.021, 24.816], radius: 1.5}
      - {center: [22.979, 23.773], radius: 1.5}
      - {center: [23.937, 22.729], radius: 1.5}
      - {center: [24.895, 21.685], radius: 1.5}
      - {center: [25.852, 20.641], radius: 1.5}
      - {center: [26.81, 19.598], radius: 1.5}
      - {center: [27.768, 18.554], radius: 1.5}
      - {center: [23.589, 34.94], radius: 2.5, velocity: [0.27, -0.295]}
    oracle: {waypoints: [[37.08, 36.889], [36.125, 20.125], [34.75, 18.125], [29.25, 13.75], [12.54, 14.369]], planned_length: 42.9675, driven_length: 41.4625, optimal_time: 13.8208, step_limit: 83, oracle_steps: 47, min_clearance: 3.0617, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1827, average_visibility: 6.7556, dispersion: 1.2254, characteristic_dimension: 10.2045, tortuosity: 1.29, score: 0.2904}
  - name: cup_mover-easy-007
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 88
    start: {position: [9.827, 18.5], heading: 0.665}
    target: {center: [39.946, 32.786], radius: 2.0}
    obstacles:
      - {center: [29.778, 19.134], radius: 1.5}
      - {center: [28.649, 18.598], radius: 1.5}
      - {center: [27.519, 18.062], radius: 1.5}
      - {center: [26.39, 17.527], radius: 1.5}
      - {center: [22.493, 34.494], radius: 1.5}
      - {center: [21.364, 33.958], radius: 1.5}
      - {center: [20.234, 33.422], radius: 1.5}
      - {center: [19.105, 32.887], radius: 1.5}
      - {center: [30.908, 19.67], radius: 1.5}
      - {center: [30.301, 20.95], radius: 1.5}
      - {center: [29.693, 22.229], radius: 1.5}
      - {center: [29.086, 23.509], radius: 1.5}
      - {center: [28.479, 24.789], radius: 1.5}
      - {center: [27.872, 26.069], radius: 1.5}
      - {center: [27.265, 27.349], radius: 1.5}
      - {center: [26.658, 28.629], radius: 1.5}
      - {center: [26.051, 29.909], radius: 1.5}
      - {center: [25.444, 31.189], radius: 1.5}
      - {center: [24.837, 32.469], radius: 1.5}
      - {center: [24.229, 33.749], radius: 1.5}
      - {center: [23.622, 35.029], radius: 1.5}
      - {center: [23.828, 15.928], radius: 2.5, velocity: [-0.171, 0.361]}
    oracle: {waypoints: [[9.827, 18.5], [26.125, 12.5], [28.25, 12.875], [33.875, 15.625], [39.875, 24.125], [39.946, 32.786]], planned_length: 44.852, driven_length: 43.5127, optimal_time: 14.5042, step_limit: 88, oracle_steps: 51, min_clearance: 2.1735, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1147, average_visibility: 6.6631, dispersion: 1.3702, characteristic_dimension: 9.1632, tortuosity: 1.3455, score: 0.3608}
  - name: cup_mover-easy-008
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
    start: {position: [34.74, 13.832], heading: 2.587}
    target: {center: [13.67, 36.781], radius: 2.0}
    obstacles:
      - {center: [28.149, 33.67], radius: 1.5}
      - {center: [28.994, 32.749], radius: 1.5}
      - {center: [29.839, 31.829], radius: 1.5}
      - {center: [30.685, 30.908], radius: 1.5}
      - {center: [15.626, 22.173], radius: 1.5}
      - {center: [16.471, 21.252], radius: 1.5}
      - {center: [17.317, 20.332], radius: 1.5}
      - {center: [18.162, 19.411], radius: 1.5}
      - {center: [27.303, 34.591], radius: 1.5}
      - {center: [26.26, 33.633], radius: 1.5}
      - {center: [25.216, 32.675], radius: 1.5}
      - {center: [24.173, 31.717], radius: 1.5}
      - {center: [23.129, 30.759], radius: 1.5}
      - {center: [22.086, 29.801], radius: 1.5}
      - {center: [21.042, 28.842], radius: 1.5}
      - {center: [19.998, 27.884], radius: 1.5}
      - {center: [18.955, 26.926], radius: 1.5}
      - {center: [17.911, 25.968], radius: 1.5}
      - {center: [16.868, 25.01], radius: 1.5}
      - {center: [15.824, 24.052], radius: 1.5}
      - {center: [14.781, 23.094], radius: 1.5}
      - {center: [21.421, 18.33], radius: 2.5, velocity: [0.295, 0.271]}
    oracle: {waypoints: [[34.74, 13.832], [35.625, 31.75], [35.0, 33.5], [30.5, 38.5], [28.375, 39.5], [25.75, 39.375], [13.67, 36.781]], planned_length: 43.8568, driven_length: 43.2632, optimal_time: 14.4211, step_limit: 87, oracle_steps: 48, min_clearance: 3.2419, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3525, average_visibility: 6.7532, dispersion: 1.2994, characteristic_dimension: 10.3607, tortuosity: 1.4077, score: 0.2963}
  - name: cup_mover-easy-009
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [21.022, 40.866], heading: -1.116}
    target: {center: [32.372, 9.92], radius: 2.0}
    obstacles:
      - {center: [21.05, 19.406], radius: 1.5}
      - {center: [20.62, 20.58], radius: 1.5}
      - {center: [20.189, 21.753], radius: 1.5}
      - {center: [19.759, 22.927], radius: 1.5}
      - {center: [37.011, 25.26], radius: 1.5}
      - {center: [36.58, 26.433], radius: 1.5}
      - {center: [36.15, 27.607], radius: 1.5}
      - {center: [35.719, 28.78], radius: 1.5}
      - {center: [21.481, 18.232], radius: 1.5}
      - {center: [22.811, 18.72], radius: 1.5}
      - {center: [24.141, 19.208], radius: 1.5}
      - {center: [25.471, 19.696], radius: 1.5}
      - {center: [26.801, 20.184], radius: 1.5}
      - {center: [28.131, 20.671], radius: 1.5}
      - {center: [29.461, 21.159], radius: 1.5}
      - {center: [30.791, 21.647], radius: 1.5}
      - {center: [32.121, 22.135], radius: 1.5}
      - {center: [33.451, 22.623], radius: 1.5}
      - {center: [34.781, 23.11], radius: 1.5}
      - {center: [36.111, 23.598], radius: 1.5}
      - {center: [37.441, 24.086], radius: 1.5}
      - {center: [18.734, 25.746], radius: 2.5, velocity: [0.376, 0.138]}
    oracle: {waypoints: [[21.022, 40.866], [14.75, 23.125], [15.375, 20.375], [17.375, 15.375], [24.625, 9.875], [32.372, 9.92]], planned_length: 43.8696, driven_length: 42.3566, optimal_time: 14.1189, step_limit: 85, oracle_steps: 47, min_clearance: 2.4612, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6001, average_visibility: 6.6751, dispersion: 1.3785, characteristic_dimension: 9.626, tortuosity: 1.3309, score: 0.333}
  - name: cup_mover-easy-010
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [28.993, 9.346], heading: 1.632}
    target: {center: [17.837, 38.115], radius: 2.0}
    obstacles:
      - {center: [28.852, 29.112], radius: 1.5}
      - {center: [29.304, 27.946], radius: 1.5}
      - {center: [29.756, 26.781], radius: 1.5}
      - {center: [30.208, 25.616], radius: 1.5}
      - {center: [13.002, 22.966], radius: 1.5}
      - {center: [13.454, 21.8], radius: 1.5}
      - {center: [13.906, 20.635], radius: 1.5}
      - {center: [14.358, 19.469], radius: 1.5}
      - {center: [28.4, 30.277], radius: 1.5}
      - {center: [27.079, 29.765], radius: 1.5}
      - {center: [25.758, 29.253], radius: 1.5}
      - {center: [24.438, 28.741], radius: 1.5}
      - {center: [23.117, 28.229], radius: 1.5}
      - {center: [21.796, 27.716], radius: 1.5}
      - {center: [20.475, 27.204], radius: 1.5}
      - {center: [19.154, 26.692], radius: 1.5}
      - {center: [17.833, 26.18], radius: 1.5}
      - {center: [16.513, 25.668], radius: 1.5}
      - {center: [15.192, 25.155], radius: 1.5}
      - {center: [13.871, 24.643], radius: 1.5}
      - {center: [12.55, 24.131], radius: 1.5}
      - {center: [32.702, 23.365], radius: 2.5, velocity: [-0.373, -0.145]}
    oracle: {waypoints: [[28.993, 9.346], [35.25, 25.375], [34.625, 28.0], [32.625, 33.0], [25.125, 38.125], [17.837, 38.115]], planned_length: 41.6623, driven_length: 40.5045, optimal_time: 13.5015, step_limit: 82, oracle_steps: 52, min_clearance: 2.0015, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9719, average_visibility: 6.6232, dispersion: 1.4405, characteristic_dimension: 9.0029, tortuosity: 1.3502, score: 0.3723}
  - name: cup_mover-easy-011
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [39.969, 17.724], heading: 2.355}
    target: {center: [12.312, 31.075], radius: 2.0}
    obstacles:
      - {center: [27.743, 34.059], radius: 1.5}
      - {center: [28.868, 33.516], radius: 1.5}
      - {center: [29.994, 32.973], radius: 1.5}
      - {center: [31.12, 32.429], radius: 1.5}
      - {center: [20.352, 18.75], radius: 1.5}
      - {center: [21.478, 18.206], radius: 1.5}
      - {center: [22.604, 17.663], radius: 1.5}
      - {center: [23.729, 17.12], radius: 1.5}
      - {center: [26.617, 34.603], radius: 1.5}
      - {center: [26.001, 33.327], radius: 1.5}
      - {center: [25.385, 32.051], radius: 1.5}
      - {center: [24.769, 30.775], radius: 1.5}
      - {center: [24.153, 29.5], radius: 1.5}
      - {center: [23.538, 28.224], radius: 1.5}
      - {center: [22.922, 26.948], radius: 1.5}
      - {center: [22.306, 25.672], radius: 1.5}
      - {center: [21.69, 24.396], radius: 1.5}
      - {center: [21.074, 23.121], radius: 1.5}
      - {center: [20.458, 21.845], radius: 1.5}
      - {center: [19.842, 20.569], radius: 1.5}
      - {center: [19.226, 19.293], radius: 1.5}
      - {center: [26.459, 15.874], radius: 2.5, velocity: [0.174, 0.36]}
    oracle: {waypoints: [[39.969, 17.724], [23.5, 12.125], [20.5, 13.125], [16.25, 15.25], [12.375, 21.375], [12.312, 31.075]], planned_length: 42.2567, driven_length: 40.8576, optimal_time: 13.6192, step_limit: 82, oracle_steps: 48, min_clearance: 2.3362, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2343, average_visibility: 6.6352, dispersion: 1.5322, characteristic_dimension: 9.2385, tortuosity: 1.376, score: 0.3632}
  - name: cup_mover-easy-012
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [28.822, 8.873], heading: 2.159}
    target: {center: [20.133, 40.75], radius: 2.0}
    obstacles:
      - {center: [32.409, 30.39], radius: 1.5}
      - {center: [32.738, 29.184], radius: 1.5}
      - {center: [33.067, 27.978], radius: 1.5}
      - {center: [33.395, 26.772], radius: 1.5}
      - {center: [16.008, 25.919], radius: 1.5}
      - {center: [16.336, 24.713], radius: 1.5}
      - {center: [16.665, 23.507], radius: 1.5}
      - {center: [16.994, 22.301], radius: 1.5}
      - {center: [32.08, 31.596], radius: 1.5}
      - {center: [30.714, 31.223], radius: 1.5}
      - {center: [29.347, 30.85], radius: 1.5}
      - {center: [27.98, 30.478], radius: 1.5}
      - {center: [26.613, 30.105], radius: 1.5}
      - {center: [25.246, 29.733], radius: 1.5}
      - {center: [23.88, 29.36], radius: 1.5}
      - {center: [22.513, 28.988], radius: 1.5}
      - {center: [21.146, 28.615], radius: 1.5}
      - {center: [19.779, 28.242], radius: 1.5}
      - {center: [18.412, 27.87], radius: 1.5}
      - {center: [17.046, 27.497], radius: 1.5}
      - {center: [15.679, 27.125], radius: 1.5}
      - {center: [31.504, 23.147], radius: 2.5, velocity: [-0.386, -0.105]}
    oracle: {waypoints: [[28.822, 8.873], [13.375, 18.75], [12.375, 20.375], [10.75, 26.25], [10.75, 28.125], [11.875, 30.375], [20.133, 40.75]], planned_length: 43.9893, driven_length: 42.7509, optimal_time: 14.2503, step_limit: 86, oracle_steps: 46, min_clearance: 3.2988, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3559, average_visibility: 6.7662, dispersion: 1.2429, characteristic_dimension: 10.3649, tortuosity: 1.3314, score: 0.2861}
  - name: cup_mover-easy-013
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [38.204, 17.463], heading: 2.547}
    target: {center: [11.183, 35.436], radius: 2.0}
    obstacles:
      - {center: [28.121, 35.432], radius: 1.5}
      - {center: [29.162, 34.74], radius: 1.5}
      - {center: [30.202, 34.047], radius: 1.5}
      - {center: [31.243, 33.355], radius: 1.5}
      - {center: [18.706, 21.277], radius: 1.5}
      - {center: [19.747, 20.585], radius: 1.5}
      - {center: [20.787, 19.893], radius: 1.5}
      - {center: [21.828, 19.2], radius: 1.5}
      - {center: [27.08, 36.124], radius: 1.5}
      - {center: [26.295, 34.945], radius: 1.5}
      - {center: [25.511, 33.765], radius: 1.5}
      - {center: [24.726, 32.585], radius: 1.5}
      - {center: [23.942, 31.406], radius: 1.5}
      - {center: [23.157, 30.226], radius: 1.5}
      - {center: [22.373, 29.047], radius: 1.5}
      - {center: [21.588, 27.867], radius: 1.5}
      - {center: [20.803, 26.688], radius: 1.5}
      - {center: [20.019, 25.508], radius: 1.5}
      - {center: [19.234, 24.329], radius: 1.5}
      - {center: [18.45, 23.149], radius: 1.5}
      - {center: [17.665, 21.969], radius: 1.5}
      - {center: [33.712, 31.649], radius: 2.5, velocity: [-0.222, -0.333]}
    oracle: {waypoints: [[38.204, 17.463], [21.625, 14.125], [19.25, 14.875], [13.625, 19.0], [11.125, 27.625], [11.183, 35.436]], planned_length: 43.1689, driven_length: 42.5085, optimal_time: 14.1695, step_limit: 86, oracle_steps: 47, min_clearance: 3.1366, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2077, average_visibility: 6.7657, dispersion: 1.1954, characteristic_dimension: 10.2274, tortuosity: 1.3302, score: 0.2927}
  - name: cup_mover-easy-014
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [34.23, 36.984], heading: -1.695}
    target: {center: [17.667, 11.352], radius: 2.0}
    obstacles:
      - {center: [18.815, 26.139], radius: 1.5}
      - {center: [19.494, 27.189], radius: 1.5}
      - {center: [20.172, 28.239], radius: 1.5}
      - {center: [20.851, 29.289], radius: 1.5}
      - {center: [33.094, 16.912], radius: 1.5}
      - {center: [33.772, 17.962], radius: 1.5}
      - {center: [34.451, 19.012], radius: 1.5}
      - {center: [35.129, 20.062], radius: 1.5}
      - {center: [18.137, 25.089], radius: 1.5}
      - {center: [19.327, 24.32], radius: 1.5}
      - {center: [20.517, 23.551], radius: 1.5}
      - {center: [21.707, 22.782], radius: 1.5}
      - {center: [22.897, 22.013], radius: 1.5}
      - {center: [24.086, 21.245], radius: 1.5}
      - {center: [25.276, 20.476], radius: 1.5}
      - {center: [26.466, 19.707], radius: 1.5}
      - {center: [27.656, 18.938], radius: 1.5}
      - {center: [28.846, 18.169], radius: 1.5}
      - {center: [30.036, 17.4], radius: 1.5}
      - {center: [31.226, 16.631], radius: 1.5}
      - {center: [32.415, 15.863], radius: 1.5}
      - {center: [34.436, 24.081], radius: 2.5, velocity: [-0.336, 0.217]}
    oracle: {waypoints: [[34.23, 36.984], [18.75, 33.875], [16.625, 32.0], [13.375, 26.625], [13.375, 23.5], [17.667, 11.352]], planned_length: 40.9131, driven_length: 39.8127, optimal_time: 13.2709, step_limit: 80, oracle_steps: 45, min_clearance: 3.1876, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.262, average_visibility: 6.7455, dispersion: 1.3455, characteristic_dimension: 10.262, tortuosity: 1.3406, score: 0.2956}
  - name: cup_mover-easy-015
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [19.118, 8.955], heading: 1.406}
    target: {center: [26.329, 40.112], radius: 2.0}
    obstacles:
      - {center: [30.496, 26.522], radius: 1.5}
      - {center: [30.214, 25.304], radius: 1.5}
      - {center: [29.932, 24.086], radius: 1.5}
      - {center: [29.65, 22.868], radius: 1.5}
      - {center: [13.934, 30.355], radius: 1.5}
      - {center: [13.652, 29.137], radius: 1.5}
      - {center: [13.37, 27.92], radius: 1.5}
      - {center: [13.088, 26.702], radius: 1.5}
      - {center: [30.778, 27.74], radius: 1.5}
      - {center: [29.398, 28.059], radius: 1.5}
      - {center: [28.017, 28.379], radius: 1.5}
      - {center: [26.637, 28.698], radius: 1.5}
      - {center: [25.257, 29.017], radius: 1.5}
      - {center: [23.877, 29.337], radius: 1.5}
      - {center: [22.497, 29.656], radius: 1.5}
      - {center: [21.117, 29.976], radius: 1.5}
      - {center: [19.736, 30.295], radius: 1.5}
      - {center: [18.356, 30.615], radius: 1.5}
      - {center: [16.976, 30.934], radius: 1.5}
      - {center: [15.596, 31.253], radius: 1.5}
      - {center: [14.216, 31.573], radius: 1.5}
      - {center: [29.66, 19.787], radius: 2.5, velocity: [-0.39, 0.09]}
    oracle: {waypoints: [[19.118, 8.955], [33.25, 19.375], [34.125, 20.625], [35.875, 27.625], [35.375, 29.75], [26.329, 40.112]], planned_length: 42.2375, driven_length: 41.0354, optimal_time: 13.6785, step_limit: 83, oracle_steps: 46, min_clearance: 2.1021, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1662, average_visibility: 6.619, dispersion: 1.5176, characteristic_dimension: 9.1737, tortuosity: 1.3207, score: 0.3609}
  - name: cup_mover-easy-016
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [31.523, 39.264], heading: -1.389}
    target: {center: [22.401, 8.279], radius: 2.0}
    obstacles:
      - {center: [19.064, 22.585], radius: 1.5}
      - {center: [19.417, 23.784], radius: 1.5}
      - {center: [19.77, 24.983], radius: 1.5}
      - {center: [20.123, 26.182], radius: 1.5}
      - {center: [35.372, 17.784], radius: 1.5}
      - {center: [35.725, 18.983], radius: 1.5}
      - {center: [36.078, 20.182], radius: 1.5}
      - {center: [36.431, 21.381], radius: 1.5}
      - {center: [18.711, 21.386], radius: 1.5}
      - {center: [20.07, 20.986], radius: 1.5}
      - {center: [21.429, 20.586], radius: 1.5}
      - {center: [22.788, 20.186], radius: 1.5}
      - {center: [24.147, 19.785], radius: 1.5}
      - {center: [25.506, 19.385], radius: 1.5}
      - {center: [26.865, 18.985], radius: 1.5}
      - {center: [28.224, 18.585], radius: 1.5}
      - {center: [29.583, 18.185], radius: 1.5}
      - {center: [30.942, 17.785], radius: 1.5}
      - {center: [32.301, 17.385], radius: 1.5}
      - {center: [33.66, 16.985], radius: 1.5}
      - {center: [35.019, 16.585], radius: 1.5}
      - {center: [33.972, 25.232], radius: 2.5, velocity: [-0.384, 0.113]}
    oracle: {waypoints: [[31.523, 39.264], [16.875, 30.0], [15.875, 28.875], [13.875, 22.75], [13.875, 20.0], [15.25, 17.75], [22.401, 8.279]], planned_length: 42.5344, driven_length: 41.766, optimal_time: 13.922, step_limit: 84, oracle_steps: 47, min_clearance: 3.3138, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3361, average_visibility: 6.7567, dispersion: 1.2791, characteristic_dimension: 10.3363, tortuosity: 1.3169, score: 0.2869}
  - name: cup_mover-easy-017
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [30.712, 44.144], heading: -1.282}
    target: {center: [32.848, 13.347], radius: 2.0}
    obstacles:
      - {center: [22.779, 24.495], radius: 1.5}
      - {center: [22.693, 25.742], radius: 1.5}
      - {center: [22.606, 26.989], radius: 1.5}
      - {center: [22.52, 28.236], radius: 1.5}
      - {center: [39.738, 25.671], radius: 1.5}
      - {center: [39.652, 26.918], radius: 1.5}
      - {center: [39.565, 28.165], radius: 1.5}
      - {center: [39.479, 29.412], radius: 1.5}
      - {center: [22.866, 23.248], radius: 1.5}
      - {center: [24.279, 23.346], radius: 1.5}
      - {center: [25.692, 23.444], radius: 1.5}
      - {center: [27.105, 23.542], radius: 1.5}
      - {center: [28.519, 23.64], radius: 1.5}
      - {center: [29.932, 23.738], radius: 1.5}
      - {center: [31.345, 23.836], radius: 1.5}
      - {center: [32.759, 23.934], radius: 1.5}
      - {center: [34.172, 24.032], radius: 1.5}
      - {center: [35.585, 24.13], radius: 1.5}
      - {center: [36.998, 24.228], radius: 1.5}
      - {center: [38.412, 24.326], radius: 1.5}
      - {center: [39.825, 24.424], radius: 1.5}
      - {center: [23.777, 31.33], radius: 2.5, velocity: [0.399, 0.028]}
    oracle: {waypoints: [[30.712, 44.144], [43.625, 32.25], [44.5, 29.625], [44.625, 23.0], [43.5, 21.0], [32.848, 13.347]], planned_length: 42.36, driven_length: 41.8722, optimal_time: 13.9574, step_limit: 84, oracle_steps: 46, min_clearance: 3.1769, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2723, average_visibility: 6.685, dispersion: 2.0117, characteristic_dimension: 8.679, tortuosity: 1.3722, score: 0.3458}
  - name: cup_mover-easy-018
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [13.094, 34.264], heading: -0.394}
    target: {center: [36.665, 14.019], radius: 2.0}
    obstacles:
      - {center: [20.855, 16.754], radius: 1.5}
      - {center: [19.907, 17.569], radius: 1.5}
      - {center: [18.958, 18.383], radius: 1.5}
      - {center: [18.01, 19.198], radius: 1.5}
      - {center: [31.931, 29.651], radius: 1.5}
      - {center: [30.983, 30.465], radius: 1.5}
      - {center: [30.035, 31.279], radius: 1.5}
      - {center: [29.086, 32.094], radius: 1.5}
      - {center: [21.803, 15.94], radius: 1.5}
      - {center: [22.726, 17.015], radius: 1.5}
      - {center: [23.649, 18.089], radius: 1.5}
      - {center: [24.572, 19.164], radius: 1.5}
      - {center: [25.495, 20.239], radius: 1.5}
      - {center: [26.418, 21.313], radius: 1.5}
      - {center: [27.341, 22.388], radius: 1.5}
      - {center: [28.264, 23.463], radius: 1.5}
      - {center: [29.187, 24.537], radius: 1.5}
      - {center: [30.11, 25.612], radius: 1.5}
      - {center: [31.033, 26.687], radius: 1.5}
      - {center: [31.956, 27.761], radius: 1.5}
      - {center: [32.879, 28.836], radius: 1.5}
      - {center: [25.721, 32.78], radius: 2.5, velocity: [-0.261, -0.303]}
    oracle: {waypoints: [[13.094, 34.264], [13.125, 18.125], [13.875, 16.375], [18.0, 12.625], [20.375, 11.125], [23.25, 11.125], [36.665, 14.019]], planned_length: 43.0254, driven_length: 41.6154, optimal_time: 13.8718, step_limit: 84, oracle_steps: 47, min_clearance: 3.1774, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.315, average_visibility: 6.7535, dispersion: 1.2759, characteristic_dimension: 10.315, tortuosity: 1.3847, score: 0.2955}
  - name: cup_mover-easy-019
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [26.345, 39.073], heading: -2.126}
    target: {center: [16.734, 10.586], radius: 2.0}
    obstacles:
      - {center: [12.328, 24.92], radius: 1.5}
      - {center: [12.728, 26.105], radius: 1.5}
      - {center: [13.128, 27.289], radius: 1.5}
      - {center: [13.527, 28.473], radius: 1.5}
      - {center: [28.436, 19.486], radius: 1.5}
      - {center: [28.836, 20.67], radius: 1.5}
      - {center: [29.235, 21.854], radius: 1.5}
      - {center: [29.635, 23.039], radius: 1.5}
      - {center: [11.929, 23.736], radius: 1.5}
      - {center: [13.271, 23.283], radius: 1.5}
      - {center: [14.613, 22.83], radius: 1.5}
      - {center: [15.956, 22.377], radius: 1.5}
      - {center: [17.298, 21.924], radius: 1.5}
      - {center: [18.64, 21.471], radius: 1.5}
      - {center: [19.983, 21.018], radius: 1.5}
      - {center: [21.325, 20.566], radius: 1.5}
      - {center: [22.667, 20.113], radius: 1.5}
      - {center: [24.01, 19.66], radius: 1.5}
      - {center: [25.352, 19.207], radius: 1.5}
      - {center: [26.694, 18.754], radius: 1.5}
      - {center: [28.037, 18.301], radius: 1.5}
      - {center: [30.567, 25.89], radius: 2.5, velocity: [-0.379, 0.128]}
    oracle: {waypoints: [[26.345, 39.073], [34.5, 24.25], [34.625, 22.625], [32.375, 15.75], [25.375, 10.625], [16.734, 10.586]], planned_length: 43.0985, driven_length: 41.716, optimal_time: 13.9053, step_limit: 84, oracle_steps: 49, min_clearance: 2.2763, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.186, average_visibility: 6.6376, dispersion: 1.4943, characteristic_dimension: 9.2304, tortuosity: 1.4335, score: 0.37}
  - name: cup_mover-easy-020
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [27.333, 39.698], heading: -0.933}
    target: {center: [31.795, 7.434], radius: 2.0}
    obstacles:
      - {center: [20.292, 19.37], radius: 1.5}
      - {center: [20.121, 20.608], radius: 1.5}
      - {center: [19.95, 21.846], radius: 1.5}
      - {center: [19.779, 23.085], radius: 1.5}
      - {center: [37.132, 21.699], radius: 1.5}
      - {center: [36.961, 22.937], radius: 1.5}
      - {center: [36.79, 24.175], radius: 1.5}
      - {center: [36.618, 25.413], radius: 1.5}
      - {center: [20.464, 18.132], radius: 1.5}
      - {center: [21.867, 18.326], radius: 1.5}
      - {center: [23.27, 18.52], radius: 1.5}
      - {center: [24.674, 18.714], radius: 1.5}
      - {center: [26.077, 18.908], radius: 1.5}
      - {center: [27.48, 19.102], radius: 1.5}
      - {center: [28.883, 19.296], radius: 1.5}
      - {center: [30.287, 19.49], radius: 1.5}
      - {center: [31.69, 19.684], radius: 1.5}
      - {center: [33.093, 19.878], radius: 1.5}
      - {center: [34.497, 20.072], radius: 1.5}
      - {center: [35.9, 20.267], radius: 1.5}
      - {center: [37.303, 20.461], radius: 1.5}
      - {center: [20.367, 26.195], radius: 2.5, velocity: [0.396, 0.055]}
    oracle: {waypoints: [[27.333, 39.698], [40.75, 28.25], [41.5, 26.5], [42.375, 20.375], [41.875, 18.375], [41.125, 17.25], [31.795, 7.434]], planned_length: 42.6846, driven_length: 41.1615, optimal_time: 13.7205, step_limit: 83, oracle_steps: 44, min_clearance: 3.1756, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3414, average_visibility: 6.7626, dispersion: 1.2326, characteristic_dimension: 10.3558, tortuosity: 1.3105, score: 0.2843}
  - name: cup_mover-easy-021
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [36.379, 33.927], heading: -2.112}
    target: {center: [11.613, 15.924], radius: 2.0}
    obstacles:
      - {center: [17.735, 29.699], radius: 1.5}
      - {center: [18.746, 30.434], radius: 1.5}
      - {center: [19.757, 31.169], radius: 1.5}
      - {center: [20.768, 31.904], radius: 1.5}
      - {center: [27.731, 15.949], radius: 1.5}
      - {center: [28.742, 16.684], radius: 1.5}
      - {center: [29.753, 17.419], radius: 1.5}
      - {center: [30.765, 18.154], radius: 1.5}
      - {center: [16.724, 28.964], radius: 1.5}
      - {center: [17.557, 27.818], radius: 1.5}
      - {center: [18.39, 26.673], radius: 1.5}
      - {center: [19.223, 25.527], radius: 1.5}
      - {center: [20.056, 24.381], radius: 1.5}
      - {center: [20.889, 23.235], radius: 1.5}
      - {center: [21.722, 22.089], radius: 1.5}
      - {center: [22.555, 20.943], radius: 1.5}
      - {center: [23.388, 19.797], radius: 1.5}
      - {center: [24.221, 18.651], radius: 1.5}
      - {center: [25.054, 17.506], radius: 1.5}
      - {center: [25.887, 16.36], radius: 1.5}
      - {center: [26.72, 15.214], radius: 1.5}
      - {center: [21.877, 35.481], radius: 2.5, velocity: [0.235, -0.324]}
    oracle: {waypoints: [[36.379, 33.927], [20.125, 36.875], [17.5, 35.75], [12.75, 32.0], [11.625, 28.125], [11.613, 15.924]], planned_length: 41.663, driven_length: 40.3743, optimal_time: 13.4581, step_limit: 81, oracle_steps: 57, min_clearance: 2.0142, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9629, average_visibility: 6.6038, dispersion: 1.5476, characteristic_dimension: 8.9637, tortuosity: 1.3607, score: 0.3778}
  - name: cup_mover-easy-022
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [10.112, 15.126], heading: 0.533}
    target: {center: [39.49, 30.147], radius: 2.0}
    obstacles:
      - {center: [30.031, 14.884], radius: 1.5}
      - {center: [28.918, 14.315], radius: 1.5}
      - {center: [27.805, 13.746], radius: 1.5}
      - {center: [26.692, 13.177], radius: 1.5}
      - {center: [22.292, 30.021], radius: 1.5}
      - {center: [21.179, 29.452], radius: 1.5}
      - {center: [20.066, 28.883], radius: 1.5}
      - {center: [18.953, 28.314], radius: 1.5}
      - {center: [31.143, 15.453], radius: 1.5}
      - {center: [30.499, 16.715], radius: 1.5}
      - {center: [29.854, 17.976], radius: 1.5}
      - {center: [29.209, 19.237], radius: 1.5}
      - {center: [28.564, 20.499], radius: 1.5}
      - {center: [27.919, 21.76], radius: 1.5}
      - {center: [27.274, 23.022], radius: 1.5}
      - {center: [26.629, 24.283], radius: 1.5}
      - {center: [25.984, 25.544], radius: 1.5}
      - {center: [25.339, 26.806], radius: 1.5}
      - {center: [24.694, 28.067], radius: 1.5}
      - {center: [24.049, 29.328], radius: 1.5}
      - {center: [23.404, 30.59], radius: 1.5}
      - {center: [15.246, 28.972], radius: 2.5, velocity: [0.182, -0.356]}
    oracle: {waypoints: [[10.112, 15.126], [14.625, 30.875], [15.5, 32.0], [22.375, 35.5], [24.875, 35.375], [39.49, 30.147]], planned_length: 43.5478, driven_length: 42.7147, optimal_time: 14.2382, step_limit: 86, oracle_steps: 59, min_clearance: 1.9945, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9641, average_visibility: 6.6304, dispersion: 1.4091, characteristic_dimension: 8.9841, tortuosity: 1.3198, score: 0.3686}
  - name: cup_mover-easy-023
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [12.43, 33.475], heading: -0.481}
    target: {center: [39.956, 20.354], radius: 2.0}
    obstacles:
      - {center: [24.837, 19.008], radius: 1.5}
      - {center: [23.709, 19.546], radius: 1.5}
      - {center: [22.581, 20.084], radius: 1.5}
      - {center: [21.452, 20.622], radius: 1.5}
      - {center: [32.152, 34.354], radius: 1.5}
      - {center: [31.024, 34.892], radius: 1.5}
      - {center: [29.895, 35.43], radius: 1.5}
      - {center: [28.767, 35.968], radius: 1.5}
      - {center: [25.966, 18.471], radius: 1.5}
      - {center: [26.575, 19.749], radius: 1.5}
      - {center: [27.185, 21.028], radius: 1.5}
      - {center: [27.794, 22.307], radius: 1.5}
      - {center: [28.404, 23.586], radius: 1.5}
      - {center: [29.014, 24.865], radius: 1.5}
      - {center: [29.623, 26.143], radius: 1.5}
      - {center: [30.233, 27.422], radius: 1.5}
      - {center: [30.842, 28.701], radius: 1.5}
      - {center: [31.452, 29.98], radius: 1.5}
      - {center: [32.061, 31.259], radius: 1.5}
      - {center: [32.671, 32.538], radius: 1.5}
      - {center: [33.281, 33.816], radius: 1.5}
      - {center: [25.742, 36.594], radius: 2.5, velocity: [-0.172, -0.361]}
    oracle: {waypoints: [[12.43, 33.475], [17.25, 17.875], [19.25, 16.125], [25.125, 13.5], [27.25, 13.625], [39.956, 20.354]], planned_length: 41.9265, driven_length: 41.4447, optimal_time: 13.8149, step_limit: 83, oracle_steps: 46, min_clearance: 3.0835, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3258, average_visibility: 6.7467, dispersion: 1.2899, characteristic_dimension: 10.3404, tortuosity: 1.3749, score: 0.2942}
  - name: cup_mover-easy-024
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [40.513, 31.281], heading: -3.092}
    target: {center: [12.886, 19.11], radius: 2.0}
    obstacles:
      - {center: [19.527, 32.737], radius: 1.5}
      - {center: [20.671, 33.241], radius: 1.5}
      - {center: [21.815, 33.745], radius: 1.5}
      - {center: [22.959, 34.249], radius: 1.5}
      - {center: [26.381, 17.18], radius: 1.5}
      - {center: [27.525, 17.683], radius: 1.5}
      - {center: [28.669, 18.187], radius: 1.5}
      - {center: [29.813, 18.691], radius: 1.5}
      - {center: [18.384, 32.233], radius: 1.5}
      - {center: [18.955, 30.936], radius: 1.5}
      - {center: [19.526, 29.64], radius: 1.5}
      - {center: [20.097, 28.344], radius: 1.5}
      - {center: [20.668, 27.047], radius: 1.5}
      - {center: [21.239, 25.751], radius: 1.5}
      - {center: [21.81, 24.454], radius: 1.5}
      - {center: [22.381, 23.158], radius: 1.5}
      - {center: [22.953, 21.861], radius: 1.5}
      - {center: [23.524, 20.565], radius: 1.5}
      - {center: [24.095, 19.268], radius: 1.5}
      - {center: [24.666, 17.972], radius: 1.5}
      - {center: [25.237, 16.676], radius: 1.5}
      - {center: [26.062, 34.647], radius: 2.5, velocity: [0.161, -0.366]}
    oracle: {waypoints: [[40.513, 31.281], [33.875, 15.75], [31.875, 14.125], [26.125, 11.75], [23.75, 11.875], [12.886, 19.11]], planned_length: 41.1191, driven_length: 40.4939, optimal_time: 13.498, step_limit: 81, oracle_steps: 46, min_clearance: 3.2228, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3209, average_visibility: 6.7329, dispersion: 1.3735, characteristic_dimension: 10.3653, tortuosity: 1.3621, score: 0.295}
  - name: cup_mover-easy-025
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [35.18, 35.746], heading: -2.122}
    target: {center: [13.971, 13.204], radius: 2.0}
    obstacles:
      - {center: [18.598, 28.498], radius: 1.5}
      - {center: [19.455, 29.408], radius: 1.5}
      - {center: [20.311, 30.319], radius: 1.5}
      - {center: [21.168, 31.229], radius: 1.5}
      - {center: [30.98, 16.849], radius: 1.5}
      - {center: [31.836, 17.759], radius: 1.5}
      - {center: [32.693, 18.669], radius: 1.5}
      - {center: [33.549, 19.58], radius: 1.5}
      - {center: [17.742, 27.587], radius: 1.5}
      - {center: [18.773, 26.617], radius: 1.5}
      - {center: [19.805, 25.646], radius: 1.5}
      - {center: [20.837, 24.675], radius: 1.5}
      - {center: [21.869, 23.704], radius: 1.5}
      - {center: [22.901, 22.734], radius: 1.5}
      - {center: [23.932, 21.763], radius: 1.5}
      - {center: [24.964, 20.792], radius: 1.5}
      - {center: [25.996, 19.821], radius: 1.5}
      - {center: [27.028, 18.851], radius: 1.5}
      - {center: [28.059, 17.88], radius: 1.5}
      - {center: [29.091, 16.909], radius: 1.5}
      - {center: [30.123, 15.938], radius: 1.5}
      - {center: [33.702, 23.555], radius: 2.5, velocity: [-0.291, 0.274]}
    oracle: {waypoints: [[35.18, 35.746], [20.125, 36.125], [18.5, 35.5], [13.125, 29.625], [12.875, 26.375], [13.971, 13.204]], planned_length: 41.2397, driven_length: 39.7966, optimal_time: 13.2655, step_limit: 80, oracle_steps: 45, min_clearance: 3.1226, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.26, average_visibility: 6.7441, dispersion: 1.2771, characteristic_dimension: 10.2702, tortuosity: 1.3324, score: 0.293}
  - name: cup_mover-easy-026
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [31.177, 12.063], heading: 1.842}
    target: {center: [15.036, 37.511], radius: 2.0}
    obstacles:
      - {center: [29.257, 31.831], radius: 1.5}
      - {center: [29.927, 30.775], radius: 1.5}
      - {center: [30.596, 29.72], radius: 1.5}
      - {center: [31.266, 28.664], radius: 1.5}
      - {center: [14.901, 22.725], radius: 1.5}
      - {center: [15.571, 21.67], radius: 1.5}
      - {center: [16.24, 20.614], radius: 1.5}
      - {center: [16.91, 19.559], radius: 1.5}
      - {center: [28.588, 32.886], radius: 1.5}
      - {center: [27.391, 32.128], radius: 1.5}
      - {center: [26.195, 31.369], radius: 1.5}
      - {center: [24.999, 30.61], radius: 1.5}
      - {center: [23.802, 29.851], radius: 1.5}
      - {center: [22.606, 29.092], radius: 1.5}
      - {center: [21.41, 28.334], radius: 1.5}
      - {center: [20.213, 27.575], radius: 1.5}
      - {center: [19.017, 26.816], radius: 1.5}
      - {center: [17.821, 26.057], radius: 1.5}
      - {center: [16.624, 25.298], radius: 1.5}
      - {center: [15.428, 24.54], radius: 1.5}
      - {center: [14.232, 23.781], radius: 1.5}
      - {center: [32.462, 25.871], radius: 2.5, velocity: [-0.338, -0.214]}
    oracle: {waypoints: [[31.177, 12.063], [14.5, 15.125], [12.75, 16.75], [9.5, 22.125], [9.25, 24.375], [15.036, 37.511]], planned_length: 42.2427, driven_length: 41.346, optimal_time: 13.782, step_limit: 83, oracle_steps: 47, min_clearance: 3.103, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2976, average_visibility: 6.7376, dispersion: 1.3647, characteristic_dimension: 10.3, tortuosity: 1.4018, score: 0.3008}
  - name: cup_mover-easy-027
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [15.811, 10.075], heading: 1.075}
    target: {center: [30.353, 38.126], radius: 2.0}
    obstacles:
      - {center: [30.369, 22.445], radius: 1.5}
      - {center: [29.794, 21.335], radius: 1.5}
      - {center: [29.219, 20.226], radius: 1.5}
      - {center: [28.644, 19.116], radius: 1.5}
      - {center: [15.277, 30.269], radius: 1.5}
      - {center: [14.702, 29.16], radius: 1.5}
      - {center: [14.126, 28.05], radius: 1.5}
      - {center: [13.551, 26.94], radius: 1.5}
      - {center: [30.945, 23.555], radius: 1.5}
      - {center: [29.687, 24.207], radius: 1.5}
      - {center: [28.429, 24.859], radius: 1.5}
      - {center: [27.172, 25.511], radius: 1.5}
      - {center: [25.914, 26.163], radius: 1.5}
      - {center: [24.656, 26.815], radius: 1.5}
      - {center: [23.399, 27.467], radius: 1.5}
      - {center: [22.141, 28.119], radius: 1.5}
      - {center: [20.883, 28.771], radius: 1.5}
      - {center: [19.625, 29.423], radius: 1.5}
      - {center: [18.368, 30.075], radius: 1.5}
      - {center: [17.11, 30.727], radius: 1.5}
      - {center: [15.852, 31.379], radius: 1.5}
      - {center: [27.417, 16.373], radius: 2.5, velocity: [-0.355, 0.184]}
    oracle: {waypoints: [[15.811, 10.075], [31.5, 15.0], [32.75, 16.25], [35.875, 22.625], [35.75, 25.0], [30.353, 38.126]], planned_length: 41.8819, driven_length: 41.2963, optimal_time: 13.7654, step_limit: 83, oracle_steps: 48, min_clearance: 2.1985, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0685, average_visibility: 6.615, dispersion: 1.5385, characteristic_dimension: 9.1057, tortuosity: 1.3255, score: 0.3669}
  - name: cup_mover-easy-028
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
    start: {position: [35.86, 11.191], heading: 1.717}
    target: {center: [16.183, 38.809], radius: 2.0}
    obstacles:
      - {center: [30.802, 32.007], radius: 1.5}
      - {center: [31.527, 30.989], radius: 1.5}
      - {center: [32.252, 29.971], radius: 1.5}
      - {center: [32.978, 28.953], radius: 1.5}
      - {center: [16.956, 22.143], radius: 1.5}
      - {center: [17.681, 21.125], radius: 1.5}
      - {center: [18.407, 20.107], radius: 1.5}
      - {center: [19.132, 19.089], radius: 1.5}
      - {center: [30.076, 33.025], radius: 1.5}
      - {center: [28.923, 32.203], radius: 1.5}
      - {center: [27.769, 31.381], radius: 1.5}
      - {center: [26.615, 30.559], radius: 1.5}
      - {center: [25.461, 29.737], radius: 1.5}
      - {center: [24.307, 28.915], radius: 1.5}
      - {center: [23.154, 28.093], radius: 1.5}
      - {center: [22.0, 27.271], radius: 1.5}
      - {center: [20.846, 26.449], radius: 1.5}
      - {center: [19.692, 25.627], radius: 1.5}
      - {center: [18.538, 24.805], radius: 1.5}
      - {center: [17.385, 23.983], radius: 1.5}
      - {center: [16.231, 23.161], radius: 1.5}
      - {center: [33.893, 25.921], radius: 2.5, velocity: [-0.326, -0.232]}
    oracle: {waypoints: [[35.86, 11.191], [37.875, 30.0], [36.75, 32.25], [33.125, 37.0], [25.625, 38.875], [16.183, 38.809]], planned_length: 44.5805, driven_length: 43.4665, optimal_time: 14.4888, step_limit: 87, oracle_steps: 47, min_clearance: 3.0208, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9419, average_visibility: 6.6805, dispersion: 1.4889, characteristic_dimension: 9.9602, tortuosity: 1.3146, score: 0.3152}
  - name: cup_mover-easy-029
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [18.973, 41.284], heading: -1.666}
    target: {center: [25.343, 11.149], radius: 2.0}
    obstacles:
      - {center: [14.989, 22.318], radius: 1.5}
      - {center: [14.73, 23.541], radius: 1.5}
      - {center: [14.472, 24.764], radius: 1.5}
      - {center: [14.213, 25.987], radius: 1.5}
      - {center: [31.621, 25.834], radius: 1.5}
      - {center: [31.363, 27.057], radius: 1.5}
      - {center: [31.104, 28.28], radius: 1.5}
      - {center: [30.846, 29.503], radius: 1.5}
      - {center: [15.247, 21.095], radius: 1.5}
      - {center: [16.634, 21.388], radius: 1.5}
      - {center: [18.02, 21.681], radius: 1.5}
      - {center: [19.406, 21.974], radius: 1.5}
      - {center: [20.792, 22.267], radius: 1.5}
      - {center: [22.178, 22.56], radius: 1.5}
      - {center: [23.564, 22.853], radius: 1.5}
      - {center: [24.95, 23.146], radius: 1.5}
      - {center: [26.336, 23.439], radius: 1.5}
      - {center: [27.722, 23.732], radius: 1.5}
      - {center: [29.108, 24.025], radius: 1.5}
      - {center: [30.494, 24.318], radius: 1.5}
      - {center: [31.88, 24.611], radius: 1.5}
      - {center: [14.453, 29.104], radius: 2.5, velocity: [0.391, 0.083]}
    oracle: {waypoints: [[18.973, 41.284], [9.625, 28.0], [9.25, 25.375], [10.5, 19.5], [12.0, 17.25], [25.343, 11.149]], planned_length: 42.2774, driven_length: 41.7454, optimal_time: 13.9151, step_limit: 84, oracle_steps: 46, min_clearance: 2.672, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4581, average_visibility: 6.6339, dispersion: 1.6374, characteristic_dimension: 9.4826, tortuosity: 1.3726, score: 0.353}
  - name: cup_mover-easy-030
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [33.729, 12.635], heading: 1.673}
    target: {center: [15.372, 38.486], radius: 2.0}
    obstacles:
      - {center: [30.925, 33.376], radius: 1.5}
      - {center: [31.649, 32.356], radius: 1.5}
      - {center: [32.373, 31.337], radius: 1.5}
      - {center: [33.096, 30.318], radius: 1.5}
      - {center: [17.064, 23.533], radius: 1.5}
      - {center: [17.788, 22.514], radius: 1.5}
      - {center: [18.512, 21.494], radius: 1.5}
      - {center: [19.236, 20.475], radius: 1.5}
      - {center: [30.201, 34.395], radius: 1.5}
      - {center: [29.046, 33.574], radius: 1.5}
      - {center: [27.891, 32.754], radius: 1.5}
      - {center: [26.736, 31.934], radius: 1.5}
      - {center: [25.581, 31.114], radius: 1.5}
      - {center: [24.426, 30.294], radius: 1.5}
      - {center: [23.271, 29.473], radius: 1.5}
      - {center: [22.116, 28.653], radius: 1.5}
      - {center: [20.961, 27.833], radius: 1.5}
      - {center: [19.806, 27.013], radius: 1.5}
      - {center: [18.651, 26.192], radius: 1.5}
      - {center: [17.496, 25.372], radius: 1.5}
      - {center: [16.341, 24.552], radius: 1.5}
      - {center: [21.682, 18.533], radius: 2.5, velocity: [0.326, 0.232]}
    oracle: {waypoints: [[33.729, 12.635], [16.75, 16.125], [14.75, 18.125], [11.625, 22.875], [11.375, 25.25], [15.372, 38.486]], planned_length: 42.0626, driven_length: 41.624, optimal_time: 13.8747, step_limit: 84, oracle_steps: 47, min_clearance: 2.9182, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8105, average_visibility: 6.65, dispersion: 1.6353, characteristic_dimension: 9.8208, tortuosity: 1.3267, score: 0.3285}
  - name: cup_mover-easy-031
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
    start: {position: [18.536, 38.999], heading: -1.238}
    target: {center: [22.715, 6.76], radius: 2.0}
    obstacles:
      - {center: [12.057, 18.571], radius: 1.5}
      - {center: [11.896, 19.81], radius: 1.5}
      - {center: [11.735, 21.05], radius: 1.5}
      - {center: [11.574, 22.29], radius: 1.5}
      - {center: [28.915, 20.756], radius: 1.5}
      - {center: [28.755, 21.996], radius: 1.5}
      - {center: [28.594, 23.235], radius: 1.5}
      - {center: [28.433, 24.475], radius: 1.5}
      - {center: [12.217, 17.331], radius: 1.5}
      - {center: [13.622, 17.513], radius: 1.5}
      - {center: [15.027, 17.695], radius: 1.5}
      - {center: [16.432, 17.877], radius: 1.5}
      - {center: [17.837, 18.059], radius: 1.5}
      - {center: [19.242, 18.242], radius: 1.5}
      - {center: [20.647, 18.424], radius: 1.5}
      - {center: [22.052, 18.606], radius: 1.5}
      - {center: [23.456, 18.788], radius: 1.5}
      - {center: [24.861, 18.97], radius: 1.5}
      - {center: [26.266, 19.152], radius: 1.5}
      - {center: [27.671, 19.334], radius: 1.5}
      - {center: [29.076, 19.516], radius: 1.5}
      - {center: [10.829, 25.218], radius: 2.5, velocity: [0.397, 0.051]}
    oracle: {waypoints: [[18.536, 38.999], [32.625, 27.25], [33.5, 24.625], [34.125, 19.375], [33.625, 17.375], [32.875, 16.25], [22.715, 6.76]], planned_length: 43.7154, driven_length: 43.1467, optimal_time: 14.3822, step_limit: 87, oracle_steps: 47, min_clearance: 3.1873, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3167, average_visibility: 6.7616, dispersion: 1.2273, characteristic_dimension: 10.3299, tortuosity: 1.3447, score: 0.2894}
  - name: cup_mover-easy-032
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [8.724, 19.633], heading: 0.369}
    target: {center: [41.352, 23.117], radius: 2.0}
    obstacles:
      - {center: [28.064, 13.893], radius: 1.5}
      - {center: [26.821, 13.76], radius: 1.5}
      - {center: [25.578, 13.628], radius: 1.5}
      - {center: [24.335, 13.495], radius: 1.5}
      - {center: [26.259, 30.797], radius: 1.5}
      - {center: [25.016, 30.664], radius: 1.5}
      - {center: [23.773, 30.532], radius: 1.5}
      - {center: [22.53, 30.399], radius: 1.5}
      - {center: [29.307, 14.026], radius: 1.5}
      - {center: [29.156, 15.435], radius: 1.5}
      - {center: [29.006, 16.843], radius: 1.5}
      - {center: [28.856, 18.252], radius: 1.5}
      - {center: [28.705, 19.661], radius: 1.5}
      - {center: [28.555, 21.069], radius: 1.5}
      - {center: [28.404, 22.478], radius: 1.5}
      - {center: [28.254, 23.887], radius: 1.5}
      - {center: [28.103, 25.295], radius: 1.5}
      - {center: [27.953, 26.704], radius: 1.5}
      - {center: [27.803, 28.113], radius: 1.5}
      - {center: [27.652, 29.521], radius: 1.5}
      - {center: [27.502, 30.93], radius: 1.5}
      - {center: [21.316, 13.511], radius: 2.5, velocity: [-0.042, 0.398]}
    oracle: {waypoints: [[8.724, 19.633], [22.75, 8.75], [25.5, 8.625], [31.25, 9.375], [33.0, 10.625], [41.352, 23.117]], planned_length: 43.482, driven_length: 42.5429, optimal_time: 14.181, step_limit: 86, oracle_steps: 48, min_clearance: 2.3152, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3441, average_visibility: 6.6441, dispersion: 1.4971, characteristic_dimension: 9.353, tortuosity: 1.3251, score: 0.3505}
  - name: cup_mover-easy-033
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [15.991, 39.147], heading: -1.624}
    target: {center: [27.058, 10.512], radius: 2.0}
    obstacles:
      - {center: [15.516, 19.707], radius: 1.5}
      - {center: [15.065, 20.873], radius: 1.5}
      - {center: [14.614, 22.039], radius: 1.5}
      - {center: [14.164, 23.204], radius: 1.5}
      - {center: [31.372, 25.836], radius: 1.5}
      - {center: [30.922, 27.001], radius: 1.5}
      - {center: [30.471, 28.167], radius: 1.5}
      - {center: [30.02, 29.333], radius: 1.5}
      - {center: [15.966, 18.541], radius: 1.5}
      - {center: [17.288, 19.051], radius: 1.5}
      - {center: [18.609, 19.562], radius: 1.5}
      - {center: [19.93, 20.073], radius: 1.5}
      - {center: [21.252, 20.584], radius: 1.5}
      - {center: [22.573, 21.094], radius: 1.5}
      - {center: [23.895, 21.605], radius: 1.5}
      - {center: [25.216, 22.116], radius: 1.5}
      - {center: [26.537, 22.627], radius: 1.5}
      - {center: [27.859, 23.137], radius: 1.5}
      - {center: [29.18, 23.648], radius: 1.5}
      - {center: [30.502, 24.159], radius: 1.5}
      - {center: [31.823, 24.67], radius: 1.5}
      - {center: [26.903, 31.345], radius: 2.5, velocity: [-0.373, -0.144]}
    oracle: {waypoints: [[15.991, 39.147], [9.25, 24.25], [9.375, 21.75], [11.875, 15.625], [19.125, 10.625], [27.058, 10.512]], planned_length: 42.2106, driven_length: 40.8309, optimal_time: 13.6103, step_limit: 82, oracle_steps: 45, min_clearance: 3.2055, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2233, average_visibility: 6.7701, dispersion: 1.1882, characteristic_dimension: 10.2814, tortuosity: 1.375, score: 0.2958}
  - name: cup_mover-easy-034
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [17.426, 9.503], heading: 1.462}
    target: {center: [30.151, 39.987], radius: 2.0}
    obstacles:
      - {center: [33.519, 23.259], radius: 1.5}
      - {center: [33.038, 22.106], radius: 1.5}
      - {center: [32.556, 20.952], radius: 1.5}
      - {center: [32.075, 19.798], radius: 1.5}
      - {center: [17.831, 29.808], radius: 1.5}
      - {center: [17.35, 28.654], radius: 1.5}
      - {center: [16.868, 27.501], radius: 1.5}
      - {center: [16.387, 26.347], radius: 1.5}
      - {center: [34.001, 24.413], radius: 1.5}
      - {center: [32.693, 24.958], radius: 1.5}
      - {center: [31.386, 25.504], radius: 1.5}
      - {center: [30.079, 26.05], radius: 1.5}
      - {center: [28.771, 26.595], radius: 1.5}
      - {center: [27.464, 27.141], radius: 1.5}
      - {center: [26.157, 27.687], radius: 1.5}
      - {center: [24.849, 28.233], radius: 1.5}
      - {center: [23.542, 28.778], radius: 1.5}
      - {center: [22.235, 29.324], radius: 1.5}
      - {center: [20.927, 29.87], radius: 1.5}
      - {center: [19.62, 30.415], radius: 1.5}
      - {center: [18.313, 30.961], radius: 1.5}
      - {center: [30.706, 17.119], radius: 2.5, velocity: [-0.369, 0.154]}
    oracle: {waypoints: [[17.426, 9.503], [11.5, 25.25], [11.625, 27.875], [14.5, 34.25], [24.125, 39.875], [30.151, 39.987]], planned_length: 43.6216, driven_length: 42.0345, optimal_time: 14.0115, step_limit: 85, oracle_steps: 46, min_clearance: 3.1314, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2644, average_visibility: 6.7744, dispersion: 1.1591, characteristic_dimension: 10.2981, tortuosity: 1.3205, score: 0.2871}
  - name: cup_mover-easy-035
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [11.226, 18.656], heading: 0.558}
    target: {center: [40.409, 28.333], radius: 2.0}
    obstacles:
      - {center: [30.807, 14.926], radius: 1.5}
      - {center: [29.621, 14.533], radius: 1.5}
      - {center: [28.434, 14.14], radius: 1.5}
      - {center: [27.248, 13.746], radius: 1.5}
      - {center: [25.456, 31.062], radius: 1.5}
      - {center: [24.27, 30.669], radius: 1.5}
      - {center: [23.083, 30.276], radius: 1.5}
      - {center: [21.897, 29.882], radius: 1.5}
      - {center: [31.993, 15.32], radius: 1.5}
      - {center: [31.548, 16.665], radius: 1.5}
      - {center: [31.102, 18.009], radius: 1.5}
      - {center: [30.656, 19.354], radius: 1.5}
      - {center: [30.21, 20.699], radius: 1.5}
      - {center: [29.764, 22.043], radius: 1.5}
      - {center: [29.318, 23.388], radius: 1.5}
      - {center: [28.872, 24.733], radius: 1.5}
      - {center: [28.426, 26.077], radius: 1.5}
      - {center: [27.981, 27.422], radius: 1.5}
      - {center: [27.535, 28.767], radius: 1.5}
      - {center: [27.089, 30.111], radius: 1.5}
      - {center: [26.643, 31.456], radius: 1.5}
      - {center: [23.99, 14.04], radius: 2.5, velocity: [-0.126, 0.38]}
    oracle: {waypoints: [[11.226, 18.656], [17.875, 32.875], [19.625, 34.375], [26.375, 36.5], [29.0, 35.875], [40.409, 28.333]], planned_length: 41.4532, driven_length: 40.2018, optimal_time: 13.4006, step_limit: 81, oracle_steps: 44, min_clearance: 3.1684, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3449, average_visibility: 6.7491, dispersion: 1.3174, characteristic_dimension: 10.3893, tortuosity: 1.3483, score: 0.2903}
  - name: cup_mover-easy-036
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [11.154, 16.782], heading: 0.444}
    target: {center: [38.909, 34.928], radius: 2.0}
    obstacles:
      - {center: [32.444, 18.957], radius: 1.5}
      - {center: [31.398, 18.273], radius: 1.5}
      - {center: [30.352, 17.589], radius: 1.5}
      - {center: [29.306, 16.905], radius: 1.5}
      - {center: [23.142, 33.186], radius: 1.5}
      - {center: [22.095, 32.502], radius: 1.5}
      - {center: [21.049, 31.818], radius: 1.5}
      - {center: [20.003, 31.134], radius: 1.5}
      - {center: [33.491, 19.641], radius: 1.5}
      - {center: [32.715, 20.827], radius: 1.5}
      - {center: [31.94, 22.013], radius: 1.5}
      - {center: [31.165, 23.199], radius: 1.5}
      - {center: [30.39, 24.384], radius: 1.5}
      - {center: [29.615, 25.57], radius: 1.5}
      - {center: [28.839, 26.756], radius: 1.5}
      - {center: [28.064, 27.942], radius: 1.5}
      - {center: [27.289, 29.127], radius: 1.5}
      - {center: [26.514, 30.313], radius: 1.5}
      - {center: [25.738, 31.499], radius: 1.5}
      - {center: [24.963, 32.685], radius: 1.5}
      - {center: [24.188, 33.87], radius: 1.5}
      - {center: [16.392, 31.175], radius: 2.5, velocity: [0.219, -0.335]}
    oracle: {waypoints: [[11.154, 16.782], [15.625, 33.625], [17.5, 35.5], [23.0, 38.75], [25.75, 38.625], [38.909, 34.928]], planned_length: 42.8877, driven_length: 41.5986, optimal_time: 13.8662, step_limit: 84, oracle_steps: 53, min_clearance: 2.0214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9854, average_visibility: 6.6292, dispersion: 1.422, characteristic_dimension: 8.9856, tortuosity: 1.2933, score: 0.365}
  - name: cup_mover-easy-037
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [36.643, 13.916], heading: 2.198}
    target: {center: [14.003, 34.863], radius: 2.0}
    obstacles:
      - {center: [29.553, 31.329], radius: 1.5}
      - {center: [30.471, 30.481], radius: 1.5}
      - {center: [31.388, 29.632], radius: 1.5}
      - {center: [32.306, 28.783], radius: 1.5}
      - {center: [18.008, 18.851], radius: 1.5}
      - {center: [18.925, 18.002], radius: 1.5}
      - {center: [19.843, 17.153], radius: 1.5}
      - {center: [20.76, 16.305], radius: 1.5}
      - {center: [28.636, 32.178], radius: 1.5}
      - {center: [27.673, 31.139], radius: 1.5}
      - {center: [26.711, 30.099], radius: 1.5}
      - {center: [25.749, 29.059], radius: 1.5}
      - {center: [24.787, 28.019], radius: 1.5}
      - {center: [23.825, 26.979], radius: 1.5}
      - {center: [22.863, 25.939], radius: 1.5}
      - {center: [21.901, 24.899], radius: 1.5}
      - {center: [20.939, 23.86], radius: 1.5}
      - {center: [19.977, 22.82], radius: 1.5}
      - {center: [19.014, 21.78], radius: 1.5}
      - {center: [18.052, 20.74], radius: 1.5}
      - {center: [17.09, 19.7], radius: 1.5}
      - {center: [23.455, 14.799], radius: 2.5, velocity: [0.272, 0.294]}
    oracle: {waypoints: [[36.643, 13.916], [37.125, 30.125], [36.25, 31.875], [32.375, 35.5], [30.0, 37.0], [27.875, 37.125], [14.003, 34.863]], planned_length: 42.4719, driven_length: 41.7744, optimal_time: 13.9248, step_limit: 84, oracle_steps: 46, min_clearance: 3.0337, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.277, average_visibility: 6.7505, dispersion: 1.2865, characteristic_dimension: 10.2811, tortuosity: 1.377, score: 0.297}
  - name: cup_mover-easy-038
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [37.862, 14.103], heading: 2.109}
    target: {center: [11.739, 33.845], radius: 2.0}
    obstacles:
      - {center: [28.971, 31.023], radius: 1.5}
      - {center: [29.968, 30.269], radius: 1.5}
      - {center: [30.965, 29.516], radius: 1.5}
      - {center: [31.963, 28.762], radius: 1.5}
      - {center: [18.721, 17.461], radius: 1.5}
      - {center: [19.718, 16.707], radius: 1.5}
      - {center: [20.716, 15.953], radius: 1.5}
      - {center: [21.713, 15.2], radius: 1.5}
      - {center: [27.974, 31.777], radius: 1.5}
      - {center: [27.119, 30.647], radius: 1.5}
      - {center: [26.265, 29.516], radius: 1.5}
      - {center: [25.411, 28.386], radius: 1.5}
      - {center: [24.557, 27.256], radius: 1.5}
      - {center: [23.703, 26.126], radius: 1.5}
      - {center: [22.849, 24.996], radius: 1.5}
      - {center: [21.995, 23.865], radius: 1.5}
      - {center: [21.14, 22.735], radius: 1.5}
      - {center: [20.286, 21.605], radius: 1.5}
      - {center: [19.432, 20.475], radius: 1.5}
      - {center: [18.578, 19.344], radius: 1.5}
      - {center: [17.724, 18.214], radius: 1.5}
      - {center: [34.185, 26.727], radius: 2.5, velocity: [-0.241, -0.319]}
    oracle: {waypoints: [[37.862, 14.103], [36.75, 30.25], [35.5, 32.375], [30.0, 36.375], [27.375, 36.75], [11.739, 33.845]], planned_length: 44.0066, driven_length: 42.5857, optimal_time: 14.1952, step_limit: 86, oracle_steps: 48, min_clearance: 2.2372, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1034, average_visibility: 6.6405, dispersion: 1.5169, characteristic_dimension: 9.1407, tortuosity: 1.344, score: 0.3658}
  - name: cup_mover-easy-039
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 90
    start: {position: [11.378, 14.494], heading: 0.392}
    target: {center: [38.622, 34.718], radius: 2.0}
    obstacles:
      - {center: [31.901, 19.339], radius: 1.5}
      - {center: [30.897, 18.594], radius: 1.5}
      - {center: [29.894, 17.849], radius: 1.5}
      - {center: [28.89, 17.104], radius: 1.5}
      - {center: [21.768, 32.989], radius: 1.5}
      - {center: [20.764, 32.244], radius: 1.5}
      - {center: [19.761, 31.499], radius: 1.5}
      - {center: [18.757, 30.754], radius: 1.5}
      - {center: [32.905, 20.084], radius: 1.5}
      - {center: [32.06, 21.222], radius: 1.5}
      - {center: [31.216, 22.359], radius: 1.5}
      - {center: [30.372, 23.497], radius: 1.5}
      - {center: [29.527, 24.634], radius: 1.5}
      - {center: [28.683, 25.772], radius: 1.5}
      - {center: [27.838, 26.909], radius: 1.5}
      - {center: [26.994, 28.047], radius: 1.5}
      - {center: [26.149, 29.184], radius: 1.5}
      - {center: [25.305, 30.322], radius: 1.5}
      - {center: [24.461, 31.459], radius: 1.5}
      - {center: [23.616, 32.597], radius: 1.5}
      - {center: [22.772, 33.734], radius: 1.5}
      - {center: [17.293, 27.693], radius: 2.5, velocity: [0.238, -0.321]}
    oracle: {waypoints: [[11.378, 14.494], [29.375, 12.125], [31.75, 13.0], [36.25, 16.375], [38.625, 20.375], [38.622, 34.718]], planned_length: 45.3033, driven_length: 44.7777, optimal_time: 14.9259, step_limit: 90, oracle_steps: 48, min_clearance: 3.2502, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2706, average_visibility: 6.7884, dispersion: 1.1694, characteristic_dimension: 10.3081, tortuosity: 1.3352, score: 0.2882}
  - name: cup_mover-easy-040
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [14.018, 37.813], heading: -0.874}
    target: {center: [33.479, 11.978], radius: 2.0}
    obstacles:
      - {center: [19.777, 17.356], radius: 1.5}
      - {center: [19.025, 18.354], radius: 1.5}
      - {center: [18.273, 19.353], radius: 1.5}
      - {center: [17.521, 20.351], radius: 1.5}
      - {center: [33.356, 27.584], radius: 1.5}
      - {center: [32.604, 28.583], radius: 1.5}
      - {center: [31.852, 29.581], radius: 1.5}
      - {center: [31.1, 30.58], radius: 1.5}
      - {center: [20.53, 16.357], radius: 1.5}
      - {center: [21.661, 17.21], radius: 1.5}
      - {center: [22.793, 18.062], radius: 1.5}
      - {center: [23.924, 18.914], radius: 1.5}
      - {center: [25.056, 19.767], radius: 1.5}
      - {center: [26.187, 20.619], radius: 1.5}
      - {center: [27.319, 21.472], radius: 1.5}
      - {center: [28.45, 22.324], radius: 1.5}
      - {center: [29.582, 23.176], radius: 1.5}
      - {center: [30.713, 24.029], radius: 1.5}
      - {center: [31.845, 24.881], radius: 1.5}
      - {center: [32.976, 25.734], radius: 1.5}
      - {center: [34.108, 26.586], radius: 1.5}
      - {center: [16.59, 23.405], radius: 2.5, velocity: [0.319, 0.241]}
    oracle: {waypoints: [[14.018, 37.813], [12.625, 19.25], [13.75, 17.0], [18.0, 12.0], [23.375, 11.875], [33.479, 11.978]], planned_length: 43.174, driven_length: 41.8451, optimal_time: 13.9484, step_limit: 84, oracle_steps: 47, min_clearance: 3.015, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9153, average_visibility: 6.6566, dispersion: 1.6667, characteristic_dimension: 9.9155, tortuosity: 1.3348, score: 0.3244}
  - name: cup_mover-easy-041
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [11.601, 23.917], heading: -0.303}
    target: {center: [43.551, 24.373], radius: 2.0}
    obstacles:
      - {center: [30.211, 14.698], radius: 1.5}
      - {center: [28.961, 14.68], radius: 1.5}
      - {center: [27.711, 14.662], radius: 1.5}
      - {center: [26.462, 14.644], radius: 1.5}
      - {center: [29.968, 31.696], radius: 1.5}
      - {center: [28.718, 31.678], radius: 1.5}
      - {center: [27.469, 31.66], radius: 1.5}
      - {center: [26.219, 31.642], radius: 1.5}
      - {center: [31.461, 14.715], radius: 1.5}
      - {center: [31.441, 16.132], radius: 1.5}
      - {center: [31.421, 17.549], radius: 1.5}
      - {center: [31.4, 18.965], radius: 1.5}
      - {center: [31.38, 20.382], radius: 1.5}
      - {center: [31.36, 21.798], radius: 1.5}
      - {center: [31.34, 23.215], radius: 1.5}
      - {center: [31.319, 24.631], radius: 1.5}
      - {center: [31.299, 26.048], radius: 1.5}
      - {center: [31.279, 27.464], radius: 1.5}
      - {center: [31.259, 28.881], radius: 1.5}
      - {center: [31.238, 30.297], radius: 1.5}
      - {center: [31.218, 31.714], radius: 1.5}
      - {center: [23.19, 33.657], radius: 2.5, velocity: [0.006, -0.4]}
    oracle: {waypoints: [[11.601, 23.917], [24.0, 36.125], [26.875, 36.625], [32.25, 36.625], [34.5, 35.5], [43.551, 24.373]], planned_length: 42.5523, driven_length: 41.4878, optimal_time: 13.8293, step_limit: 83, oracle_steps: 55, min_clearance: 2.0013, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0088, average_visibility: 6.6159, dispersion: 1.5349, characteristic_dimension: 9.0171, tortuosity: 1.3317, score: 0.3713}
  - name: cup_mover-easy-042
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
    start: {position: [40.393, 29.764], heading: -2.871}
    target: {center: [7.304, 24.243], radius: 2.0}
    obstacles:
      - {center: [18.794, 35.838], radius: 1.5}
      - {center: [20.027, 36.043], radius: 1.5}
      - {center: [21.26, 36.249], radius: 1.5}
      - {center: [22.493, 36.455], radius: 1.5}
      - {center: [21.592, 19.069], radius: 1.5}
      - {center: [22.825, 19.275], radius: 1.5}
      - {center: [24.058, 19.481], radius: 1.5}
      - {center: [25.291, 19.687], radius: 1.5}
      - {center: [17.561, 35.632], radius: 1.5}
      - {center: [17.794, 34.234], radius: 1.5}
      - {center: [18.027, 32.837], radius: 1.5}
      - {center: [18.261, 31.44], radius: 1.5}
      - {center: [18.494, 30.042], radius: 1.5}
      - {center: [18.727, 28.645], radius: 1.5}
      - {center: [18.96, 27.248], radius: 1.5}
      - {center: [19.193, 25.85], radius: 1.5}
      - {center: [19.426, 24.453], radius: 1.5}
      - {center: [19.66, 23.056], radius: 1.5}
      - {center: [19.893, 21.658], radius: 1.5}
      - {center: [20.126, 20.261], radius: 1.5}
      - {center: [20.359, 18.864], radius: 1.5}
      - {center: [28.15, 20.779], radius: 2.5, velocity: [-0.066, 0.395]}
    oracle: {waypoints: [[40.393, 29.764], [28.75, 16.0], [26.125, 14.75], [20.0, 13.875], [17.5, 14.75], [7.304, 24.243]], planned_length: 43.7024, driven_length: 42.7621, optimal_time: 14.254, step_limit: 86, oracle_steps: 46, min_clearance: 3.0134, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1379, average_visibility: 6.6844, dispersion: 1.5568, characteristic_dimension: 10.1847, tortuosity: 1.3027, score: 0.3042}
  - name: cup_mover-easy-043
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [41.121, 27.975], heading: -2.562}
    target: {center: [12.762, 18.181], radius: 2.0}
    obstacles:
      - {center: [21.519, 29.452], radius: 1.5}
      - {center: [22.701, 29.86], radius: 1.5}
      - {center: [23.882, 30.268], radius: 1.5}
      - {center: [25.064, 30.676], radius: 1.5}
      - {center: [27.068, 13.383], radius: 1.5}
      - {center: [28.25, 13.791], radius: 1.5}
      - {center: [29.432, 14.199], radius: 1.5}
      - {center: [30.613, 14.607], radius: 1.5}
      - {center: [20.338, 29.044], radius: 1.5}
      - {center: [20.8, 27.705], radius: 1.5}
      - {center: [21.263, 26.366], radius: 1.5}
      - {center: [21.725, 25.027], radius: 1.5}
      - {center: [22.187, 23.688], radius: 1.5}
      - {center: [22.65, 22.349], radius: 1.5}
      - {center: [23.112, 21.01], radius: 1.5}
      - {center: [23.575, 19.67], radius: 1.5}
      - {center: [24.037, 18.331], radius: 1.5}
      - {center: [24.5, 16.992], radius: 1.5}
      - {center: [24.962, 15.653], radius: 1.5}
      - {center: [25.425, 14.314], radius: 1.5}
      - {center: [25.887, 12.975], radius: 1.5}
      - {center: [28.045, 31.234], radius: 2.5, velocity: [0.131, -0.378]}
    oracle: {waypoints: [[41.121, 27.975], [25.875, 35.625], [22.625, 35.125], [17.25, 33.0], [12.875, 26.125], [12.762, 18.181]], planned_length: 42.2195, driven_length: 41.5252, optimal_time: 13.8417, step_limit: 84, oracle_steps: 48, min_clearance: 2.5043, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3785, average_visibility: 6.6404, dispersion: 1.5882, characteristic_dimension: 9.4044, tortuosity: 1.4072, score: 0.3595}
  - name: cup_mover-easy-044
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [13.726, 36.125], heading: -0.455}
    target: {center: [37.567, 17.58], radius: 2.0}
    obstacles:
      - {center: [23.851, 18.842], radius: 1.5}
      - {center: [22.864, 19.609], radius: 1.5}
      - {center: [21.878, 20.376], radius: 1.5}
      - {center: [20.891, 21.144], radius: 1.5}
      - {center: [34.289, 32.26], radius: 1.5}
      - {center: [33.302, 33.028], radius: 1.5}
      - {center: [32.315, 33.795], radius: 1.5}
      - {center: [31.329, 34.562], radius: 1.5}
      - {center: [24.838, 18.074], radius: 1.5}
      - {center: [25.708, 19.192], radius: 1.5}
      - {center: [26.577, 20.31], radius: 1.5}
      - {center: [27.447, 21.429], radius: 1.5}
      - {center: [28.317, 22.547], radius: 1.5}
      - {center: [29.187, 23.665], radius: 1.5}
      - {center: [30.057, 24.783], radius: 1.5}
      - {center: [30.926, 25.902], radius: 1.5}
      - {center: [31.796, 27.02], radius: 1.5}
      - {center: [32.666, 28.138], radius: 1.5}
      - {center: [33.536, 29.256], radius: 1.5}
      - {center: [34.406, 30.374], radius: 1.5}
      - {center: [35.275, 31.493], radius: 1.5}
      - {center: [17.885, 22.166], radius: 2.5, velocity: [0.246, 0.316]}
    oracle: {waypoints: [[13.726, 36.125], [16.25, 19.25], [18.25, 16.875], [23.125, 13.375], [25.625, 13.125], [37.567, 17.58]], planned_length: 41.4273, driven_length: 40.5673, optimal_time: 13.5224, step_limit: 82, oracle_steps: 48, min_clearance: 1.959, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9775, average_visibility: 6.5885, dispersion: 1.5928, characteristic_dimension: 8.9869, tortuosity: 1.3716, score: 0.3795}
  - name: cup_mover-easy-045
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [40.11, 26.496], heading: -2.846}
    target: {center: [7.148, 20.462], radius: 2.0}
    obstacles:
      - {center: [20.602, 32.817], radius: 1.5}
      - {center: [21.832, 33.042], radius: 1.5}
      - {center: [23.061, 33.267], radius: 1.5}
      - {center: [24.291, 33.492], radius: 1.5}
      - {center: [23.663, 16.095], radius: 1.5}
      - {center: [24.893, 16.32], radius: 1.5}
      - {center: [26.122, 16.545], radius: 1.5}
      - {center: [27.352, 16.77], radius: 1.5}
      - {center: [19.372, 32.592], radius: 1.5}
      - {center: [19.628, 31.198], radius: 1.5}
      - {center: [19.883, 29.805], radius: 1.5}
      - {center: [20.138, 28.411], radius: 1.5}
      - {center: [20.393, 27.018], radius: 1.5}
      - {center: [20.648, 25.624], radius: 1.5}
      - {center: [20.903, 24.231], radius: 1.5}
      - {center: [21.158, 22.837], radius: 1.5}
      - {center: [21.413, 21.444], radius: 1.5}
      - {center: [21.668, 20.05], radius: 1.5}
      - {center: [21.924, 18.657], radius: 1.5}
      - {center: [22.179, 17.263], radius: 1.5}
      - {center: [22.434, 15.87], radius: 1.5}
      - {center: [30.106, 18.385], radius: 2.5, velocity: [-0.072, 0.393]}
    oracle: {waypoints: [[40.11, 26.496], [31.125, 13.5], [29.75, 12.375], [24.25, 11.125], [22.125, 10.875], [19.75, 11.625], [7.148, 20.462]], planned_length: 43.2383, driven_length: 42.4374, optimal_time: 14.1458, step_limit: 85, oracle_steps: 46, min_clearance: 2.8928, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7788, average_visibility: 6.6736, dispersion: 1.5402, characteristic_dimension: 9.7791, tortuosity: 1.2903, score: 0.3231}
  - name: cup_mover-easy-046
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [9.134, 28.926], heading: -0.408}
    target: {center: [41.188, 18.04], radius: 2.0}
    obstacles:
      - {center: [25.465, 15.971], radius: 1.5}
      - {center: [24.282, 16.373], radius: 1.5}
      - {center: [23.098, 16.775], radius: 1.5}
      - {center: [21.914, 17.177], radius: 1.5}
      - {center: [30.932, 32.068], radius: 1.5}
      - {center: [29.749, 32.47], radius: 1.5}
      - {center: [28.565, 32.872], radius: 1.5}
      - {center: [27.382, 33.274], radius: 1.5}
      - {center: [26.649, 15.569], radius: 1.5}
      - {center: [27.104, 16.91], radius: 1.5}
      - {center: [27.56, 18.252], radius: 1.5}
      - {center: [28.016, 19.593], radius: 1.5}
      - {center: [28.471, 20.935], radius: 1.5}
      - {center: [28.927, 22.276], radius: 1.5}
      - {center: [29.382, 23.617], radius: 1.5}
      - {center: [29.838, 24.959], radius: 1.5}
      - {center: [30.294, 26.3], radius: 1.5}
      - {center: [30.749, 27.642], radius: 1.5}
      - {center: [31.205, 28.983], radius: 1.5}
      - {center: [31.66, 30.325], radius: 1.5}
      - {center: [32.116, 31.666], radius: 1.5}
      - {center: [24.085, 32.896], radius: 2.5, velocity: [-0.129, -0.379]}
    oracle: {waypoints: [[9.134, 28.926], [18.5, 13.5], [20.5, 12.375], [26.625, 10.5], [29.0, 11.125], [41.188, 18.04]], planned_length: 43.2158, driven_length: 42.1037, optimal_time: 14.0346, step_limit: 85, oracle_steps: 46, min_clearance: 3.1997, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3269, average_visibility: 6.7687, dispersion: 1.2299, characteristic_dimension: 10.3677, tortuosity: 1.2766, score: 0.2803}
  - name: cup_mover-easy-047
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
    start: {position: [36.627, 34.515], heading: -2.729}
    target: {center: [12.798, 14.218], radius: 2.0}
    obstacles:
      - {center: [16.411, 28.332], radius: 1.5}
      - {center: [17.363, 29.142], radius: 1.5}
      - {center: [18.314, 29.953], radius: 1.5}
      - {center: [19.266, 30.763], radius: 1.5}
      - {center: [27.434, 15.39], radius: 1.5}
      - {center: [28.386, 16.2], radius: 1.5}
      - {center: [29.337, 17.011], radius: 1.5}
      - {center: [30.289, 17.821], radius: 1.5}
      - {center: [15.459, 27.521], radius: 1.5}
      - {center: [16.378, 26.443], radius: 1.5}
      - {center: [17.296, 25.364], radius: 1.5}
      - {center: [18.215, 24.286], radius: 1.5}
      - {center: [19.134, 23.207], radius: 1.5}
      - {center: [20.052, 22.129], radius: 1.5}
      - {center: [20.971, 21.05], radius: 1.5}
      - {center: [21.889, 19.972], radius: 1.5}
      - {center: [22.808, 18.893], radius: 1.5}
      - {center: [23.727, 17.815], radius: 1.5}
      - {center: [24.645, 16.736], radius: 1.5}
      - {center: [25.564, 15.658], radius: 1.5}
      - {center: [26.482, 14.579], radius: 1.5}
      - {center: [22.043, 32.129], radius: 2.5, velocity: [0.259, -0.305]}
    oracle: {waypoints: [[36.627, 34.515], [18.0, 35.625], [15.875, 34.5], [12.0, 31.125], [11.25, 30.25], [10.5, 28.25], [12.798, 14.218]], planned_length: 43.7105, driven_length: 43.0902, optimal_time: 14.3634, step_limit: 87, oracle_steps: 47, min_clearance: 2.6019, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6298, average_visibility: 6.6398, dispersion: 1.6477, characteristic_dimension: 9.6493, tortuosity: 1.3964, score: 0.3463}
  - name: cup_mover-easy-048
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
    start: {position: [8.978, 22.655], heading: 0.622}
    target: {center: [40.223, 31.756], radius: 2.0}
    obstacles:
      - {center: [29.951, 18.881], radius: 1.5}
      - {center: [28.751, 18.531], radius: 1.5}
      - {center: [27.551, 18.181], radius: 1.5}
      - {center: [26.351, 17.832], radius: 1.5}
      - {center: [25.198, 35.202], radius: 1.5}
      - {center: [23.997, 34.853], radius: 1.5}
      - {center: [22.797, 34.503], radius: 1.5}
      - {center: [21.597, 34.154], radius: 1.5}
      - {center: [31.152, 19.23], radius: 1.5}
      - {center: [30.755, 20.59], radius: 1.5}
      - {center: [30.359, 21.95], radius: 1.5}
      - {center: [29.963, 23.311], radius: 1.5}
      - {center: [29.567, 24.671], radius: 1.5}
      - {center: [29.171, 26.031], radius: 1.5}
      - {center: [28.775, 27.391], radius: 1.5}
      - {center: [28.379, 28.751], radius: 1.5}
      - {center: [27.982, 30.111], radius: 1.5}
      - {center: [27.586, 31.471], radius: 1.5}
      - {center: [27.19, 32.832], radius: 1.5}
      - {center: [26.794, 34.192], radius: 1.5}
      - {center: [26.398, 35.552], radius: 1.5}
      - {center: [22.695, 19.656], radius: 2.5, velocity: [-0.112, 0.384]}
    oracle: {waypoints: [[8.978, 22.655], [17.625, 37.25], [19.25, 38.625], [26.125, 40.625], [28.5, 40.125], [40.223, 31.756]], planned_length: 43.0837, driven_length: 42.2538, optimal_time: 14.0846, step_limit: 85, oracle_steps: 46, min_clearance: 3.2291, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4086, average_visibility: 6.7635, dispersion: 1.2644, characteristic_dimension: 10.4413, tortuosity: 1.3239, score: 0.2826}
  - name: cup_mover-easy-049
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
    start: {position: [35.854, 12.797], heading: 2.245}
    target: {center: [13.558, 36.844], radius: 2.0}
    obstacles:
      - {center: [28.352, 32.319], radius: 1.5}
      - {center: [29.202, 31.402], radius: 1.5}
      - {center: [30.051, 30.485], radius: 1.5}
      - {center: [30.901, 29.569], radius: 1.5}
      - {center: [15.885, 20.76], radius: 1.5}
      - {center: [16.735, 19.844], radius: 1.5}
      - {center: [17.585, 18.927], radius: 1.5}
      - {center: [18.435, 18.011], radius: 1.5}
      - {center: [27.502, 33.235], radius: 1.5}
      - {center: [26.463, 32.272], radius: 1.5}
      - {center: [25.424, 31.309], radius: 1.5}
      - {center: [24.385, 30.346], radius: 1.5}
      - {center: [23.346, 29.383], radius: 1.5}
      - {center: [22.308, 28.419], radius: 1.5}
      - {center: [21.269, 27.456], radius: 1.5}
      - {center: [20.23, 26.493], radius: 1.5}
      - {center: [19.191, 25.53], radius: 1.5}
      - {center: [18.152, 24.567], radius: 1.5}
      - {center: [17.113, 23.603], radius: 1.5}
      - {center: [16.074, 22.64], radius: 1.5}
      - {center: [15.036, 21.677], radius: 1.5}
      - {center: [33.556, 27.939], radius: 2.5, velocity: [-0.293, -0.272]}
    oracle: {waypoints: [[35.854, 12.797], [35.625, 31.25], [34.5, 33.125], [30.125, 37.5], [27.375, 38.25], [13.558, 36.844]], planned_length: 43.567, driven_length: 43.026, optimal_time: 14.342, step_limit: 87, oracle_steps: 49, min_clearance: 1.9565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9926, average_visibility: 6.6236, dispersion: 1.4886, characteristic_dimension: 8.9991, tortuosity: 1.3286, score: 0.3704}
