layouts:
  - name: cup_mover-easy-000
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 77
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
    oracle: {waypoints: [[29.774, 7.627], [39.125, 20.125], [39.375, 21.875], [38.375, 28.125], [37.375, 29.375], [26.125, 37.625], [25.992, 37.71]], planned_length: 39.4157, driven_length: 38.4698, optimal_time: 12.8233, step_limit: 77, oracle_steps: 52, min_clearance: 2.009, buffer: 1.0}
    metrics: {closest_obstacle: 1.995, average_visibility: 6.4791, dispersion: 1.673, characteristic_dimension: 9.0079, tortuosity: 1.3, score: 0.3756}
  - name: cup_mover-easy-001
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [31.949, 10.704], heading: 2.481}
    target: {center: [19.708, 40.571], radius: 2.0}
    obstacles:
      - {center: [32.003, 30.41], radius: 1.5}
      - {center: [32.572, 29.022], radius: 1.5}
      - {center: [33.141, 27.634], radius: 1.5}
      - {center: [33.709, 26.246], radius: 1.5}
      - {center: [34.278, 24.858], radius: 1.5}
      - {center: [34.847, 23.47], radius: 1.5}
      - {center: [19.974, 25.479], radius: 1.5}
      - {center: [20.543, 24.092], radius: 1.5}
      - {center: [21.112, 22.704], radius: 1.5}
      - {center: [21.681, 21.316], radius: 1.5}
      - {center: [22.249, 19.928], radius: 1.5}
      - {center: [22.818, 18.54], radius: 1.5}
      - {center: [31.434, 31.798], radius: 1.5}
      - {center: [30.097, 31.25], radius: 1.5}
      - {center: [28.761, 30.702], radius: 1.5}
      - {center: [27.424, 30.154], radius: 1.5}
      - {center: [26.088, 29.606], radius: 1.5}
      - {center: [24.751, 29.059], radius: 1.5}
      - {center: [23.415, 28.511], radius: 1.5}
      - {center: [22.078, 27.963], radius: 1.5}
      - {center: [20.742, 27.415], radius: 1.5}
      - {center: [19.405, 26.867], radius: 1.5}
      - {center: [35.843, 20.636], radius: 2.5, velocity: [-0.555, -0.228]}
    oracle: {waypoints: [[31.949, 10.704], [20.375, 15.125], [18.875, 17.125], [15.375, 26.125], [15.375, 28.125], [19.708, 40.571]], planned_length: 39.7249, driven_length: 38.854, optimal_time: 12.9513, step_limit: 78, oracle_steps: 40, min_clearance: 2.1881, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.5319, dispersion: 1.5, characteristic_dimension: 9.5256, tortuosity: 1.2307, score: 0.3332}
  - name: cup_mover-easy-002
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [21.889, 39.068], heading: -1.477}
    target: {center: [29.216, 7.966], radius: 2.0}
    obstacles:
      - {center: [20.316, 21.452], radius: 1.5}
      - {center: [19.972, 22.912], radius: 1.5}
      - {center: [19.629, 24.372], radius: 1.5}
      - {center: [19.285, 25.832], radius: 1.5}
      - {center: [18.941, 27.292], radius: 1.5}
      - {center: [18.597, 28.752], radius: 1.5}
      - {center: [32.97, 24.433], radius: 1.5}
      - {center: [32.626, 25.893], radius: 1.5}
      - {center: [32.282, 27.353], radius: 1.5}
      - {center: [31.938, 28.813], radius: 1.5}
      - {center: [31.594, 30.273], radius: 1.5}
      - {center: [31.25, 31.733], radius: 1.5}
      - {center: [20.66, 19.992], radius: 1.5}
      - {center: [22.066, 20.323], radius: 1.5}
      - {center: [23.472, 20.654], radius: 1.5}
      - {center: [24.878, 20.986], radius: 1.5}
      - {center: [26.284, 21.317], radius: 1.5}
      - {center: [27.69, 21.648], radius: 1.5}
      - {center: [29.096, 21.979], radius: 1.5}
      - {center: [30.502, 22.311], radius: 1.5}
      - {center: [31.908, 22.642], radius: 1.5}
      - {center: [33.314, 22.973], radius: 1.5}
      - {center: [32.36, 35.077], radius: 2.5, velocity: [-0.584, -0.138]}
    oracle: {waypoints: [[21.889, 39.068], [14.875, 30.625], [14.375, 28.375], [16.875, 18.125], [26.875, 7.875], [29.216, 7.966]], planned_length: 40.4945, driven_length: 40.4613, optimal_time: 13.4871, step_limit: 81, oracle_steps: 43, min_clearance: 2.259, buffer: 1.0}
    metrics: {closest_obstacle: 2.5145, average_visibility: 6.5414, dispersion: 1.4356, characteristic_dimension: 9.5152, tortuosity: 1.2673, score: 0.3358}
  - name: cup_mover-easy-003
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 77
    start: {position: [23.214, 39.227], heading: -2.153}
    target: {center: [18.983, 8.782], radius: 2.0}
    obstacles:
      - {center: [13.344, 23.46], radius: 1.5}
      - {center: [13.55, 24.946], radius: 1.5}
      - {center: [13.757, 26.432], radius: 1.5}
      - {center: [13.963, 27.917], radius: 1.5}
      - {center: [14.17, 29.403], radius: 1.5}
      - {center: [14.376, 30.889], radius: 1.5}
      - {center: [26.22, 21.671], radius: 1.5}
      - {center: [26.427, 23.156], radius: 1.5}
      - {center: [26.633, 24.642], radius: 1.5}
      - {center: [26.84, 26.128], radius: 1.5}
      - {center: [27.046, 27.613], radius: 1.5}
      - {center: [27.253, 29.099], radius: 1.5}
      - {center: [13.137, 21.974], radius: 1.5}
      - {center: [14.568, 21.776], radius: 1.5}
      - {center: [15.999, 21.577], radius: 1.5}
      - {center: [17.43, 21.378], radius: 1.5}
      - {center: [18.86, 21.179], radius: 1.5}
      - {center: [20.291, 20.98], radius: 1.5}
      - {center: [21.722, 20.781], radius: 1.5}
      - {center: [23.152, 20.583], radius: 1.5}
      - {center: [24.583, 20.384], radius: 1.5}
      - {center: [26.014, 20.185], radius: 1.5}
      - {center: [29.712, 31.786], radius: 2.5, velocity: [-0.594, 0.083]}
    oracle: {waypoints: [[23.214, 39.227], [30.875, 31.125], [31.375, 29.125], [29.875, 18.625], [29.125, 17.625], [20.125, 8.875], [18.983, 8.782]], planned_length: 38.7668, driven_length: 38.2325, optimal_time: 12.7442, step_limit: 77, oracle_steps: 57, min_clearance: 2.058, buffer: 1.0}
    metrics: {closest_obstacle: 2.0382, average_visibility: 6.3756, dispersion: 1.9363, characteristic_dimension: 9.0505, tortuosity: 1.2612, score: 0.3781}
  - name: cup_mover-easy-004
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [41.345, 31.738], heading: 2.932}
    target: {center: [11.581, 23.541], radius: 2.0}
    obstacles:
      - {center: [23.415, 30.978], radius: 1.5}
      - {center: [24.808, 31.362], radius: 1.5}
      - {center: [26.2, 31.745], radius: 1.5}
      - {center: [27.593, 32.129], radius: 1.5}
      - {center: [28.985, 32.512], radius: 1.5}
      - {center: [30.378, 32.896], radius: 1.5}
      - {center: [31.771, 33.279], radius: 1.5}
      - {center: [33.163, 33.663], radius: 1.5}
      - {center: [34.556, 34.046], radius: 1.5}
      - {center: [26.07, 21.337], radius: 1.5}
      - {center: [27.463, 21.721], radius: 1.5}
      - {center: [28.855, 22.104], radius: 1.5}
      - {center: [30.248, 22.488], radius: 1.5}
      - {center: [31.641, 22.871], radius: 1.5}
      - {center: [33.033, 23.255], radius: 1.5}
      - {center: [34.426, 23.638], radius: 1.5}
      - {center: [35.818, 24.022], radius: 1.5}
      - {center: [37.211, 24.405], radius: 1.5}
      - {center: [22.022, 30.594], radius: 1.5}
      - {center: [22.402, 29.217], radius: 1.5}
      - {center: [22.781, 27.84], radius: 1.5}
      - {center: [23.16, 26.463], radius: 1.5}
      - {center: [23.54, 25.085], radius: 1.5}
      - {center: [23.919, 23.708], radius: 1.5}
      - {center: [24.298, 22.331], radius: 1.5}
      - {center: [24.678, 20.953], radius: 1.5}
      - {center: [40.797, 22.683], radius: 2.5, velocity: [-0.186, 0.675]}
    oracle: {waypoints: [[41.345, 31.738], [37.375, 37.125], [35.375, 38.125], [33.625, 38.125], [20.375, 34.375], [19.375, 33.625], [11.625, 25.375], [11.581, 23.541]], planned_length: 38.8521, driven_length: 38.8535, optimal_time: 12.9512, step_limit: 78, oracle_steps: 41, min_clearance: 2.3038, buffer: 1.0}
    metrics: {closest_obstacle: 2.5049, average_visibility: 6.3804, dispersion: 1.8344, characteristic_dimension: 9.5102, tortuosity: 1.2585, score: 0.3497}
  - name: cup_mover-easy-005
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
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
    oracle: {waypoints: [[28.674, 39.153], [12.875, 31.375], [11.625, 29.875], [9.375, 24.125], [9.375, 22.625], [16.007, 9.636]], planned_length: 41.8211, driven_length: 40.6588, optimal_time: 13.5529, step_limit: 82, oracle_steps: 42, min_clearance: 2.2414, buffer: 1.0}
    metrics: {closest_obstacle: 2.5085, average_visibility: 6.6478, dispersion: 1.2544, characteristic_dimension: 9.5092, tortuosity: 1.302, score: 0.3328}
  - name: cup_mover-easy-006
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [37.08, 36.889], heading: -2.817}
    target: {center: [12.54, 14.369], radius: 2.0}
    obstacles:
      - {center: [19.705, 29.477], radius: 1.5}
      - {center: [20.769, 30.454], radius: 1.5}
      - {center: [21.833, 31.43], radius: 1.5}
      - {center: [22.897, 32.407], radius: 1.5}
      - {center: [23.962, 33.384], radius: 1.5}
      - {center: [25.026, 34.36], radius: 1.5}
      - {center: [26.09, 35.337], radius: 1.5}
      - {center: [27.154, 36.313], radius: 1.5}
      - {center: [28.219, 37.29], radius: 1.5}
      - {center: [26.466, 22.109], radius: 1.5}
      - {center: [27.53, 23.086], radius: 1.5}
      - {center: [28.594, 24.062], radius: 1.5}
      - {center: [29.659, 25.039], radius: 1.5}
      - {center: [30.723, 26.016], radius: 1.5}
      - {center: [31.787, 26.992], radius: 1.5}
      - {center: [32.851, 27.969], radius: 1.5}
      - {center: [33.916, 28.946], radius: 1.5}
      - {center: [34.98, 29.922], radius: 1.5}
      - {center: [18.64, 28.5], radius: 1.5}
      - {center: [19.606, 27.448], radius: 1.5}
      - {center: [20.572, 26.395], radius: 1.5}
      - {center: [21.538, 25.343], radius: 1.5}
      - {center: [22.504, 24.29], radius: 1.5}
      - {center: [23.47, 23.238], radius: 1.5}
      - {center: [24.436, 22.185], radius: 1.5}
      - {center: [25.402, 21.133], radius: 1.5}
      - {center: [29.483, 40.349], radius: 2.5, velocity: [0.473, -0.516]}
    oracle: {waypoints: [[37.08, 36.889], [39.125, 30.125], [38.625, 27.875], [24.625, 14.375], [12.54, 14.369]], planned_length: 40.9049, driven_length: 40.9748, optimal_time: 13.6583, step_limit: 82, oracle_steps: 45, min_clearance: 2.2508, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.4642, dispersion: 1.8303, characteristic_dimension: 9.505, tortuosity: 1.2281, score: 0.3435}
  - name: cup_mover-easy-007
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 87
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
    oracle: {waypoints: [[9.827, 18.5], [26.125, 13.375], [27.875, 13.625], [33.375, 16.375], [39.875, 24.125], [39.946, 32.786]], planned_length: 43.778, driven_length: 43.0845, optimal_time: 14.3615, step_limit: 87, oracle_steps: 51, min_clearance: 1.9843, buffer: 1.0}
    metrics: {closest_obstacle: 1.9462, average_visibility: 6.565, dispersion: 1.4124, characteristic_dimension: 8.9572, tortuosity: 1.3133, score: 0.3709}
  - name: cup_mover-easy-008
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [34.74, 13.832], heading: 2.587}
    target: {center: [13.67, 36.781], radius: 2.0}
    obstacles:
      - {center: [26.845, 32.133], radius: 1.5}
      - {center: [27.859, 31.029], radius: 1.5}
      - {center: [28.873, 29.924], radius: 1.5}
      - {center: [29.888, 28.819], radius: 1.5}
      - {center: [30.902, 27.714], radius: 1.5}
      - {center: [31.917, 26.609], radius: 1.5}
      - {center: [17.268, 23.342], radius: 1.5}
      - {center: [18.283, 22.237], radius: 1.5}
      - {center: [19.297, 21.132], radius: 1.5}
      - {center: [20.312, 20.027], radius: 1.5}
      - {center: [21.326, 18.922], radius: 1.5}
      - {center: [22.341, 17.817], radius: 1.5}
      - {center: [25.83, 33.238], radius: 1.5}
      - {center: [24.766, 32.262], radius: 1.5}
      - {center: [23.702, 31.285], radius: 1.5}
      - {center: [22.638, 30.308], radius: 1.5}
      - {center: [21.574, 29.331], radius: 1.5}
      - {center: [20.51, 28.354], radius: 1.5}
      - {center: [19.446, 27.377], radius: 1.5}
      - {center: [18.382, 26.4], radius: 1.5}
      - {center: [17.318, 25.423], radius: 1.5}
      - {center: [16.254, 24.446], radius: 1.5}
      - {center: [24.127, 15.384], radius: 2.5, velocity: [0.442, 0.406]}
    oracle: {waypoints: [[34.74, 13.832], [21.875, 13.625], [20.125, 14.375], [13.625, 20.875], [12.125, 23.625], [13.67, 36.781]], planned_length: 40.3419, driven_length: 39.9937, optimal_time: 13.3312, step_limit: 80, oracle_steps: 48, min_clearance: 2.158, buffer: 1.0}
    metrics: {closest_obstacle: 2.0393, average_visibility: 6.3905, dispersion: 1.9387, characteristic_dimension: 9.0668, tortuosity: 1.2949, score: 0.3815}
  - name: cup_mover-easy-009
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 86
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
    oracle: {waypoints: [[21.022, 40.866], [15.625, 23.125], [16.125, 20.625], [18.125, 15.875], [24.625, 9.875], [32.372, 9.92]], planned_length: 42.8402, driven_length: 42.5519, optimal_time: 14.184, step_limit: 86, oracle_steps: 45, min_clearance: 1.9492, buffer: 1.0}
    metrics: {closest_obstacle: 2.1098, average_visibility: 6.5604, dispersion: 1.3757, characteristic_dimension: 9.1198, tortuosity: 1.2997, score: 0.3596}
  - name: cup_mover-easy-010
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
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
    oracle: {waypoints: [[28.993, 9.346], [34.375, 25.375], [33.875, 27.625], [31.875, 32.625], [25.125, 38.125], [17.837, 38.115]], planned_length: 40.5935, driven_length: 39.3536, optimal_time: 13.1179, step_limit: 79, oracle_steps: 52, min_clearance: 1.9889, buffer: 1.0}
    metrics: {closest_obstacle: 1.9894, average_visibility: 6.5329, dispersion: 1.4756, characteristic_dimension: 8.9931, tortuosity: 1.3156, score: 0.3714}
  - name: cup_mover-easy-011
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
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
    oracle: {waypoints: [[39.969, 17.724], [23.625, 12.875], [20.875, 13.875], [16.625, 16.125], [12.375, 21.375], [12.312, 31.075]], planned_length: 41.238, driven_length: 40.4278, optimal_time: 13.4759, step_limit: 81, oracle_steps: 46, min_clearance: 1.971, buffer: 1.0}
    metrics: {closest_obstacle: 1.9463, average_visibility: 6.5343, dispersion: 1.5663, characteristic_dimension: 8.9479, tortuosity: 1.3428, score: 0.3791}
  - name: cup_mover-easy-012
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [28.822, 8.873], heading: 2.159}
    target: {center: [20.133, 40.75], radius: 2.0}
    obstacles:
      - {center: [30.545, 29.622], radius: 1.5}
      - {center: [30.94, 28.175], radius: 1.5}
      - {center: [31.334, 26.728], radius: 1.5}
      - {center: [31.729, 25.281], radius: 1.5}
      - {center: [32.123, 23.834], radius: 1.5}
      - {center: [32.518, 22.386], radius: 1.5}
      - {center: [18.003, 26.204], radius: 1.5}
      - {center: [18.397, 24.756], radius: 1.5}
      - {center: [18.792, 23.309], radius: 1.5}
      - {center: [19.186, 21.862], radius: 1.5}
      - {center: [19.581, 20.415], radius: 1.5}
      - {center: [19.975, 18.968], radius: 1.5}
      - {center: [30.151, 31.07], radius: 1.5}
      - {center: [28.757, 30.69], radius: 1.5}
      - {center: [27.364, 30.31], radius: 1.5}
      - {center: [25.97, 29.93], radius: 1.5}
      - {center: [24.576, 29.55], radius: 1.5}
      - {center: [23.183, 29.17], radius: 1.5}
      - {center: [21.789, 28.79], radius: 1.5}
      - {center: [20.396, 28.41], radius: 1.5}
      - {center: [19.002, 28.031], radius: 1.5}
      - {center: [17.608, 27.651], radius: 1.5}
      - {center: [32.556, 19.288], radius: 2.5, velocity: [-0.579, -0.158]}
    oracle: {waypoints: [[28.822, 8.873], [17.625, 15.625], [16.375, 16.875], [13.375, 27.875], [14.125, 29.875], [20.133, 40.75]], planned_length: 40.805, driven_length: 40.5138, optimal_time: 13.5046, step_limit: 82, oracle_steps: 42, min_clearance: 2.1493, buffer: 1.0}
    metrics: {closest_obstacle: 2.5239, average_visibility: 6.5207, dispersion: 1.4667, characteristic_dimension: 9.5284, tortuosity: 1.235, score: 0.3325}
  - name: cup_mover-easy-013
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [38.204, 17.463], heading: 2.547}
    target: {center: [11.183, 35.436], radius: 2.0}
    obstacles:
      - {center: [26.344, 32.41], radius: 1.5}
      - {center: [27.547, 31.61], radius: 1.5}
      - {center: [28.75, 30.81], radius: 1.5}
      - {center: [29.952, 30.01], radius: 1.5}
      - {center: [31.155, 29.21], radius: 1.5}
      - {center: [32.358, 28.41], radius: 1.5}
      - {center: [33.561, 27.61], radius: 1.5}
      - {center: [34.763, 26.81], radius: 1.5}
      - {center: [35.966, 26.01], radius: 1.5}
      - {center: [20.806, 24.084], radius: 1.5}
      - {center: [22.009, 23.284], radius: 1.5}
      - {center: [23.212, 22.484], radius: 1.5}
      - {center: [24.414, 21.684], radius: 1.5}
      - {center: [25.617, 20.884], radius: 1.5}
      - {center: [26.82, 20.084], radius: 1.5}
      - {center: [28.022, 19.284], radius: 1.5}
      - {center: [29.225, 18.484], radius: 1.5}
      - {center: [30.428, 17.684], radius: 1.5}
      - {center: [25.142, 33.21], radius: 1.5}
      - {center: [24.35, 32.02], radius: 1.5}
      - {center: [23.559, 30.831], radius: 1.5}
      - {center: [22.768, 29.642], radius: 1.5}
      - {center: [21.977, 28.452], radius: 1.5}
      - {center: [21.186, 27.263], radius: 1.5}
      - {center: [20.395, 26.073], radius: 1.5}
      - {center: [19.603, 24.884], radius: 1.5}
      - {center: [40.373, 27.219], radius: 2.5, velocity: [-0.388, -0.583]}
    oracle: {waypoints: [[38.204, 17.463], [31.375, 13.625], [29.375, 13.625], [23.375, 17.375], [16.875, 21.875], [11.125, 29.125], [11.183, 35.436]], planned_length: 40.3794, driven_length: 39.9807, optimal_time: 13.3269, step_limit: 80, oracle_steps: 43, min_clearance: 2.2712, buffer: 1.0}
    metrics: {closest_obstacle: 2.5021, average_visibility: 6.4142, dispersion: 1.6319, characteristic_dimension: 9.5204, tortuosity: 1.2443, score: 0.3418}
  - name: cup_mover-easy-014
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 76
    start: {position: [34.23, 36.984], heading: -1.695}
    target: {center: [17.667, 11.352], radius: 2.0}
    obstacles:
      - {center: [20.631, 25.263], radius: 1.5}
      - {center: [21.445, 26.523], radius: 1.5}
      - {center: [22.259, 27.783], radius: 1.5}
      - {center: [23.073, 29.043], radius: 1.5}
      - {center: [23.887, 30.303], radius: 1.5}
      - {center: [24.701, 31.563], radius: 1.5}
      - {center: [31.55, 18.208], radius: 1.5}
      - {center: [32.364, 19.468], radius: 1.5}
      - {center: [33.178, 20.728], radius: 1.5}
      - {center: [33.992, 21.987], radius: 1.5}
      - {center: [34.806, 23.247], radius: 1.5}
      - {center: [35.62, 24.507], radius: 1.5}
      - {center: [19.817, 24.004], radius: 1.5}
      - {center: [21.03, 23.22], radius: 1.5}
      - {center: [22.243, 22.436], radius: 1.5}
      - {center: [23.456, 21.652], radius: 1.5}
      - {center: [24.67, 20.868], radius: 1.5}
      - {center: [25.883, 20.084], radius: 1.5}
      - {center: [27.096, 19.3], radius: 1.5}
      - {center: [28.309, 18.516], radius: 1.5}
      - {center: [29.522, 17.732], radius: 1.5}
      - {center: [30.736, 16.948], radius: 1.5}
      - {center: [36.607, 27.441], radius: 2.5, velocity: [-0.504, 0.326]}
    oracle: {waypoints: [[34.23, 36.984], [23.625, 35.625], [21.625, 34.375], [15.875, 25.375], [15.625, 23.375], [17.667, 11.352]], planned_length: 37.941, driven_length: 37.6026, optimal_time: 12.5342, step_limit: 76, oracle_steps: 41, min_clearance: 2.2018, buffer: 1.0}
    metrics: {closest_obstacle: 2.5151, average_visibility: 6.4939, dispersion: 1.7516, characteristic_dimension: 9.5501, tortuosity: 1.2432, score: 0.3414}
  - name: cup_mover-easy-015
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [19.118, 8.955], heading: 1.406}
    target: {center: [26.329, 40.112], radius: 2.0}
    obstacles:
      - {center: [28.491, 26.729], radius: 1.5}
      - {center: [28.153, 25.268], radius: 1.5}
      - {center: [27.815, 23.807], radius: 1.5}
      - {center: [27.476, 22.345], radius: 1.5}
      - {center: [27.138, 20.884], radius: 1.5}
      - {center: [26.8, 19.422], radius: 1.5}
      - {center: [15.826, 29.661], radius: 1.5}
      - {center: [15.488, 28.199], radius: 1.5}
      - {center: [15.149, 26.738], radius: 1.5}
      - {center: [14.811, 25.276], radius: 1.5}
      - {center: [14.473, 23.815], radius: 1.5}
      - {center: [14.135, 22.354], radius: 1.5}
      - {center: [28.829, 28.191], radius: 1.5}
      - {center: [27.422, 28.516], radius: 1.5}
      - {center: [26.015, 28.842], radius: 1.5}
      - {center: [24.608, 29.168], radius: 1.5}
      - {center: [23.2, 29.493], radius: 1.5}
      - {center: [21.793, 29.819], radius: 1.5}
      - {center: [20.386, 30.145], radius: 1.5}
      - {center: [18.979, 30.471], radius: 1.5}
      - {center: [17.571, 30.796], radius: 1.5}
      - {center: [16.164, 31.122], radius: 1.5}
      - {center: [28.758, 15.89], radius: 2.5, velocity: [-0.585, 0.135]}
    oracle: {waypoints: [[19.118, 8.955], [30.125, 16.875], [30.875, 18.875], [32.875, 27.875], [32.875, 29.375], [26.329, 40.112]], planned_length: 38.9909, driven_length: 38.7448, optimal_time: 12.9149, step_limit: 78, oracle_steps: 52, min_clearance: 2.0331, buffer: 1.0}
    metrics: {closest_obstacle: 1.9979, average_visibility: 6.3615, dispersion: 1.8089, characteristic_dimension: 9.0087, tortuosity: 1.2192, score: 0.3721}
  - name: cup_mover-easy-016
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [31.523, 39.264], heading: -1.389}
    target: {center: [22.401, 8.279], radius: 2.0}
    obstacles:
      - {center: [21.053, 22.26], radius: 1.5}
      - {center: [21.477, 23.699], radius: 1.5}
      - {center: [21.9, 25.138], radius: 1.5}
      - {center: [22.324, 26.577], radius: 1.5}
      - {center: [22.747, 28.016], radius: 1.5}
      - {center: [23.171, 29.455], radius: 1.5}
      - {center: [33.524, 18.588], radius: 1.5}
      - {center: [33.947, 20.027], radius: 1.5}
      - {center: [34.371, 21.466], radius: 1.5}
      - {center: [34.795, 22.905], radius: 1.5}
      - {center: [35.218, 24.344], radius: 1.5}
      - {center: [35.642, 25.783], radius: 1.5}
      - {center: [20.629, 20.821], radius: 1.5}
      - {center: [22.015, 20.413], radius: 1.5}
      - {center: [23.401, 20.005], radius: 1.5}
      - {center: [24.786, 19.597], radius: 1.5}
      - {center: [26.172, 19.189], radius: 1.5}
      - {center: [27.557, 18.781], radius: 1.5}
      - {center: [28.943, 18.373], radius: 1.5}
      - {center: [30.329, 17.965], radius: 1.5}
      - {center: [31.714, 17.557], radius: 1.5}
      - {center: [33.1, 17.149], radius: 1.5}
      - {center: [35.102, 29.069], radius: 2.5, velocity: [-0.576, 0.169]}
    oracle: {waypoints: [[31.523, 39.264], [20.625, 32.625], [19.625, 31.625], [16.625, 21.625], [16.625, 19.625], [22.401, 8.279]], planned_length: 39.3471, driven_length: 38.714, optimal_time: 12.9047, step_limit: 78, oracle_steps: 42, min_clearance: 2.1709, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.5045, dispersion: 1.8994, characteristic_dimension: 9.5041, tortuosity: 1.2182, score: 0.3427}
  - name: cup_mover-easy-017
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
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
    oracle: {waypoints: [[30.712, 44.144], [42.875, 31.875], [43.625, 29.625], [43.875, 23.375], [42.875, 21.625], [32.848, 13.347]], planned_length: 40.921, driven_length: 40.4213, optimal_time: 13.4738, step_limit: 81, oracle_steps: 42, min_clearance: 2.2519, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.6151, dispersion: 1.8909, characteristic_dimension: 8.6783, tortuosity: 1.3255, score: 0.3677}
  - name: cup_mover-easy-018
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [13.094, 34.264], heading: -0.394}
    target: {center: [36.665, 14.019], radius: 2.0}
    obstacles:
      - {center: [22.988, 19.536], radius: 1.5}
      - {center: [21.892, 20.477], radius: 1.5}
      - {center: [20.796, 21.418], radius: 1.5}
      - {center: [19.7, 22.359], radius: 1.5}
      - {center: [18.605, 23.301], radius: 1.5}
      - {center: [17.509, 24.242], radius: 1.5}
      - {center: [16.413, 25.183], radius: 1.5}
      - {center: [15.317, 26.124], radius: 1.5}
      - {center: [14.222, 27.065], radius: 1.5}
      - {center: [29.503, 27.122], radius: 1.5}
      - {center: [28.407, 28.063], radius: 1.5}
      - {center: [27.312, 29.004], radius: 1.5}
      - {center: [26.216, 29.946], radius: 1.5}
      - {center: [25.12, 30.887], radius: 1.5}
      - {center: [24.024, 31.828], radius: 1.5}
      - {center: [22.929, 32.769], radius: 1.5}
      - {center: [21.833, 33.71], radius: 1.5}
      - {center: [20.737, 34.651], radius: 1.5}
      - {center: [24.083, 18.595], radius: 1.5}
      - {center: [25.014, 19.679], radius: 1.5}
      - {center: [25.945, 20.762], radius: 1.5}
      - {center: [26.876, 21.846], radius: 1.5}
      - {center: [27.807, 22.93], radius: 1.5}
      - {center: [28.737, 24.014], radius: 1.5}
      - {center: [29.668, 25.097], radius: 1.5}
      - {center: [30.599, 26.181], radius: 1.5}
      - {center: [19.653, 37.993], radius: 2.5, velocity: [-0.456, -0.531]}
    oracle: {waypoints: [[13.094, 34.264], [10.125, 27.875], [10.125, 26.125], [11.125, 24.375], [23.125, 14.125], [36.665, 14.019]], planned_length: 40.1329, driven_length: 39.9413, optimal_time: 13.3138, step_limit: 80, oracle_steps: 44, min_clearance: 2.2153, buffer: 1.0}
    metrics: {closest_obstacle: 2.5211, average_visibility: 6.3615, dispersion: 2.0247, characteristic_dimension: 9.5294, tortuosity: 1.2916, score: 0.3582}
  - name: cup_mover-easy-019
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
    start: {position: [25.278, 10.921], heading: 1.927}
    target: {center: [20.923, 43.401], radius: 2.0}
    obstacles:
      - {center: [30.831, 29.078], radius: 1.5}
      - {center: [31.031, 27.591], radius: 1.5}
      - {center: [31.23, 26.104], radius: 1.5}
      - {center: [31.429, 24.617], radius: 1.5}
      - {center: [31.629, 23.131], radius: 1.5}
      - {center: [31.828, 21.644], radius: 1.5}
      - {center: [17.947, 27.35], radius: 1.5}
      - {center: [18.146, 25.863], radius: 1.5}
      - {center: [18.345, 24.376], radius: 1.5}
      - {center: [18.545, 22.89], radius: 1.5}
      - {center: [18.744, 21.403], radius: 1.5}
      - {center: [18.943, 19.916], radius: 1.5}
      - {center: [30.632, 30.564], radius: 1.5}
      - {center: [29.2, 30.372], radius: 1.5}
      - {center: [27.769, 30.18], radius: 1.5}
      - {center: [26.337, 29.988], radius: 1.5}
      - {center: [24.905, 29.796], radius: 1.5}
      - {center: [23.474, 29.604], radius: 1.5}
      - {center: [22.042, 29.412], radius: 1.5}
      - {center: [20.61, 29.22], radius: 1.5}
      - {center: [19.179, 29.029], radius: 1.5}
      - {center: [17.747, 28.837], radius: 1.5}
      - {center: [30.845, 18.485], radius: 2.5, velocity: [-0.595, -0.08]}
    oracle: {waypoints: [[25.278, 10.921], [15.875, 17.125], [14.875, 18.875], [13.625, 29.625], [20.923, 43.401]], planned_length: 39.693, driven_length: 39.2048, optimal_time: 13.0683, step_limit: 79, oracle_steps: 41, min_clearance: 2.1517, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.5159, dispersion: 1.8625, characteristic_dimension: 9.5225, tortuosity: 1.2112, score: 0.3401}
  - name: cup_mover-easy-020
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [27.333, 39.698], heading: -0.933}
    target: {center: [31.795, 7.434], radius: 2.0}
    obstacles:
      - {center: [23.733, 20.042], radius: 1.5}
      - {center: [23.535, 21.473], radius: 1.5}
      - {center: [23.337, 22.904], radius: 1.5}
      - {center: [23.139, 24.334], radius: 1.5}
      - {center: [22.941, 25.765], radius: 1.5}
      - {center: [22.743, 27.196], radius: 1.5}
      - {center: [22.545, 28.627], radius: 1.5}
      - {center: [22.348, 30.058], radius: 1.5}
      - {center: [22.15, 31.489], radius: 1.5}
      - {center: [33.638, 21.412], radius: 1.5}
      - {center: [33.441, 22.843], radius: 1.5}
      - {center: [33.243, 24.274], radius: 1.5}
      - {center: [33.045, 25.704], radius: 1.5}
      - {center: [32.847, 27.135], radius: 1.5}
      - {center: [32.649, 28.566], radius: 1.5}
      - {center: [32.451, 29.997], radius: 1.5}
      - {center: [32.253, 31.428], radius: 1.5}
      - {center: [32.055, 32.859], radius: 1.5}
      - {center: [23.931, 18.611], radius: 1.5}
      - {center: [25.346, 18.807], radius: 1.5}
      - {center: [26.761, 19.003], radius: 1.5}
      - {center: [28.176, 19.198], radius: 1.5}
      - {center: [29.591, 19.394], radius: 1.5}
      - {center: [31.006, 19.59], radius: 1.5}
      - {center: [32.421, 19.785], radius: 1.5}
      - {center: [33.836, 19.981], radius: 1.5}
      - {center: [19.271, 34.119], radius: 2.5, velocity: [0.693, 0.096]}
    oracle: {waypoints: [[27.333, 39.698], [34.625, 36.125], [35.875, 34.625], [37.875, 20.125], [37.875, 18.875], [31.795, 7.434]], planned_length: 38.9164, driven_length: 38.7298, optimal_time: 12.9099, step_limit: 78, oracle_steps: 40, min_clearance: 2.122, buffer: 1.0}
    metrics: {closest_obstacle: 2.5213, average_visibility: 6.3673, dispersion: 1.7197, characteristic_dimension: 9.5418, tortuosity: 1.1948, score: 0.3376}
  - name: cup_mover-easy-021
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [11.185, 23.53], heading: -0.397}
    target: {center: [43.642, 27.478], radius: 2.0}
    obstacles:
      - {center: [30.828, 17.757], radius: 1.5}
      - {center: [29.587, 17.606], radius: 1.5}
      - {center: [28.346, 17.455], radius: 1.5}
      - {center: [27.105, 17.304], radius: 1.5}
      - {center: [28.775, 34.632], radius: 1.5}
      - {center: [27.534, 34.481], radius: 1.5}
      - {center: [26.294, 34.331], radius: 1.5}
      - {center: [25.053, 34.18], radius: 1.5}
      - {center: [32.068, 17.908], radius: 1.5}
      - {center: [31.897, 19.314], radius: 1.5}
      - {center: [31.726, 20.72], radius: 1.5}
      - {center: [31.555, 22.127], radius: 1.5}
      - {center: [31.384, 23.533], radius: 1.5}
      - {center: [31.213, 24.939], radius: 1.5}
      - {center: [31.042, 26.345], radius: 1.5}
      - {center: [30.871, 27.752], radius: 1.5}
      - {center: [30.7, 29.158], radius: 1.5}
      - {center: [30.529, 30.564], radius: 1.5}
      - {center: [30.358, 31.971], radius: 1.5}
      - {center: [30.187, 33.377], radius: 1.5}
      - {center: [30.016, 34.783], radius: 1.5}
      - {center: [24.272, 15.748], radius: 2.5, velocity: [-0.048, 0.397]}
    oracle: {waypoints: [[11.185, 23.53], [25.625, 13.375], [27.625, 13.125], [33.875, 14.125], [37.375, 17.375], [43.642, 27.478]], planned_length: 42.6635, driven_length: 41.7003, optimal_time: 13.9001, step_limit: 84, oracle_steps: 53, min_clearance: 2.0189, buffer: 1.0}
    metrics: {closest_obstacle: 1.996, average_visibility: 6.5351, dispersion: 1.5698, characteristic_dimension: 8.996, tortuosity: 1.3048, score: 0.3722}
  - name: cup_mover-easy-022
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [20.688, 39.963], heading: -0.676}
    target: {center: [34.912, 10.061], radius: 2.0}
    obstacles:
      - {center: [23.55, 22.243], radius: 1.5}
      - {center: [22.906, 23.597], radius: 1.5}
      - {center: [22.262, 24.952], radius: 1.5}
      - {center: [21.617, 26.306], radius: 1.5}
      - {center: [20.973, 27.661], radius: 1.5}
      - {center: [20.329, 29.015], radius: 1.5}
      - {center: [35.29, 27.827], radius: 1.5}
      - {center: [34.646, 29.182], radius: 1.5}
      - {center: [34.001, 30.536], radius: 1.5}
      - {center: [33.357, 31.891], radius: 1.5}
      - {center: [32.713, 33.245], radius: 1.5}
      - {center: [32.068, 34.6], radius: 1.5}
      - {center: [24.195, 20.888], radius: 1.5}
      - {center: [25.499, 21.509], radius: 1.5}
      - {center: [26.804, 22.129], radius: 1.5}
      - {center: [28.108, 22.75], radius: 1.5}
      - {center: [29.412, 23.37], radius: 1.5}
      - {center: [30.717, 23.991], radius: 1.5}
      - {center: [32.021, 24.611], radius: 1.5}
      - {center: [33.326, 25.231], radius: 1.5}
      - {center: [34.63, 25.852], radius: 1.5}
      - {center: [35.934, 26.472], radius: 1.5}
      - {center: [31.534, 37.668], radius: 2.5, velocity: [-0.542, -0.258]}
    oracle: {waypoints: [[20.688, 39.963], [16.125, 29.375], [16.625, 27.125], [20.875, 18.375], [31.875, 10.125], [34.912, 10.061]], planned_length: 40.3495, driven_length: 40.3667, optimal_time: 13.4556, step_limit: 81, oracle_steps: 44, min_clearance: 2.2319, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.5519, dispersion: 1.4479, characteristic_dimension: 9.5036, tortuosity: 1.2185, score: 0.3302}
  - name: cup_mover-easy-023
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [12.43, 33.475], heading: -0.481}
    target: {center: [39.956, 20.354], radius: 2.0}
    obstacles:
      - {center: [25.472, 20.921], radius: 1.5}
      - {center: [24.118, 21.567], radius: 1.5}
      - {center: [22.764, 22.212], radius: 1.5}
      - {center: [21.41, 22.858], radius: 1.5}
      - {center: [20.056, 23.503], radius: 1.5}
      - {center: [18.702, 24.148], radius: 1.5}
      - {center: [31.066, 32.656], radius: 1.5}
      - {center: [29.712, 33.302], radius: 1.5}
      - {center: [28.358, 33.947], radius: 1.5}
      - {center: [27.004, 34.593], radius: 1.5}
      - {center: [25.65, 35.238], radius: 1.5}
      - {center: [24.296, 35.884], radius: 1.5}
      - {center: [26.826, 20.276], radius: 1.5}
      - {center: [27.448, 21.58], radius: 1.5}
      - {center: [28.069, 22.884], radius: 1.5}
      - {center: [28.691, 24.188], radius: 1.5}
      - {center: [29.312, 25.492], radius: 1.5}
      - {center: [29.934, 26.795], radius: 1.5}
      - {center: [30.555, 28.099], radius: 1.5}
      - {center: [31.177, 29.403], radius: 1.5}
      - {center: [31.798, 30.707], radius: 1.5}
      - {center: [32.42, 32.011], radius: 1.5}
      - {center: [22.131, 38.315], radius: 2.5, velocity: [-0.258, -0.542]}
    oracle: {waypoints: [[12.43, 33.475], [14.875, 22.375], [16.625, 20.375], [26.125, 16.125], [28.375, 16.375], [39.956, 20.354]], planned_length: 38.9403, driven_length: 38.6252, optimal_time: 12.8751, step_limit: 78, oracle_steps: 41, min_clearance: 2.2352, buffer: 1.0}
    metrics: {closest_obstacle: 2.5483, average_visibility: 6.5192, dispersion: 1.5796, characteristic_dimension: 9.5533, tortuosity: 1.277, score: 0.3393}
  - name: cup_mover-easy-024
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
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
    oracle: {waypoints: [[40.513, 31.281], [33.125, 16.125], [31.375, 14.875], [26.125, 12.625], [24.125, 12.625], [12.886, 19.11]], planned_length: 39.699, driven_length: 39.026, optimal_time: 13.0087, step_limit: 79, oracle_steps: 42, min_clearance: 2.3124, buffer: 1.0}
    metrics: {closest_obstacle: 2.5141, average_visibility: 6.6232, dispersion: 1.3625, characteristic_dimension: 9.55, tortuosity: 1.315, score: 0.3368}
  - name: cup_mover-easy-025
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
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
    oracle: {waypoints: [[35.18, 35.746], [20.375, 35.375], [18.875, 34.625], [13.875, 29.375], [13.625, 26.625], [13.971, 13.204]], planned_length: 39.9235, driven_length: 39.145, optimal_time: 13.0483, step_limit: 79, oracle_steps: 42, min_clearance: 2.2121, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.6447, dispersion: 1.2919, characteristic_dimension: 9.5058, tortuosity: 1.2899, score: 0.3326}
  - name: cup_mover-easy-026
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [31.177, 12.063], heading: 1.842}
    target: {center: [15.036, 37.511], radius: 2.0}
    obstacles:
      - {center: [27.702, 30.549], radius: 1.5}
      - {center: [28.506, 29.282], radius: 1.5}
      - {center: [29.309, 28.015], radius: 1.5}
      - {center: [30.112, 26.748], radius: 1.5}
      - {center: [30.916, 25.482], radius: 1.5}
      - {center: [31.719, 24.215], radius: 1.5}
      - {center: [16.724, 23.585], radius: 1.5}
      - {center: [17.528, 22.319], radius: 1.5}
      - {center: [18.331, 21.052], radius: 1.5}
      - {center: [19.134, 19.785], radius: 1.5}
      - {center: [19.938, 18.519], radius: 1.5}
      - {center: [20.741, 17.252], radius: 1.5}
      - {center: [26.899, 31.815], radius: 1.5}
      - {center: [25.679, 31.042], radius: 1.5}
      - {center: [24.459, 30.268], radius: 1.5}
      - {center: [23.239, 29.494], radius: 1.5}
      - {center: [22.02, 28.721], radius: 1.5}
      - {center: [20.8, 27.947], radius: 1.5}
      - {center: [19.58, 27.173], radius: 1.5}
      - {center: [18.36, 26.399], radius: 1.5}
      - {center: [17.141, 25.626], radius: 1.5}
      - {center: [15.921, 24.852], radius: 1.5}
      - {center: [34.605, 22.493], radius: 2.5, velocity: [-0.507, -0.321]}
    oracle: {waypoints: [[31.177, 12.063], [19.125, 13.375], [17.625, 14.625], [11.875, 23.625], [11.875, 25.875], [15.036, 37.511]], planned_length: 39.0635, driven_length: 38.7506, optimal_time: 12.9169, step_limit: 78, oracle_steps: 42, min_clearance: 2.1827, buffer: 1.0}
    metrics: {closest_obstacle: 2.5136, average_visibility: 6.4886, dispersion: 1.5696, characteristic_dimension: 9.5261, tortuosity: 1.2963, score: 0.344}
  - name: cup_mover-easy-027
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 76
    start: {position: [15.811, 10.075], heading: 1.075}
    target: {center: [30.353, 38.126], radius: 2.0}
    obstacles:
      - {center: [28.479, 23.144], radius: 1.5}
      - {center: [27.788, 21.812], radius: 1.5}
      - {center: [27.098, 20.48], radius: 1.5}
      - {center: [26.408, 19.149], radius: 1.5}
      - {center: [25.717, 17.817], radius: 1.5}
      - {center: [25.027, 16.485], radius: 1.5}
      - {center: [16.938, 29.127], radius: 1.5}
      - {center: [16.247, 27.795], radius: 1.5}
      - {center: [15.557, 26.463], radius: 1.5}
      - {center: [14.866, 25.132], radius: 1.5}
      - {center: [14.176, 23.8], radius: 1.5}
      - {center: [13.486, 22.468], radius: 1.5}
      - {center: [29.169, 24.475], radius: 1.5}
      - {center: [27.887, 25.14], radius: 1.5}
      - {center: [26.604, 25.805], radius: 1.5}
      - {center: [25.322, 26.47], radius: 1.5}
      - {center: [24.04, 27.135], radius: 1.5}
      - {center: [22.757, 27.799], radius: 1.5}
      - {center: [21.475, 28.464], radius: 1.5}
      - {center: [20.193, 29.129], radius: 1.5}
      - {center: [18.91, 29.794], radius: 1.5}
      - {center: [17.628, 30.459], radius: 1.5}
      - {center: [25.576, 12.821], radius: 2.5, velocity: [-0.533, 0.276]}
    oracle: {waypoints: [[15.811, 10.075], [27.125, 12.875], [30.375, 16.125], [33.375, 24.125], [30.353, 38.126]], planned_length: 39.1189, driven_length: 37.8814, optimal_time: 12.6271, step_limit: 76, oracle_steps: 55, min_clearance: 2.0656, buffer: 1.0}
    metrics: {closest_obstacle: 2.0269, average_visibility: 6.4246, dispersion: 1.9494, characteristic_dimension: 9.0434, tortuosity: 1.2381, score: 0.3746}
  - name: cup_mover-easy-028
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [35.86, 11.191], heading: 1.717}
    target: {center: [16.183, 38.809], radius: 2.0}
    obstacles:
      - {center: [28.064, 29.818], radius: 1.5}
      - {center: [28.902, 28.641], radius: 1.5}
      - {center: [29.74, 27.465], radius: 1.5}
      - {center: [30.578, 26.288], radius: 1.5}
      - {center: [31.416, 25.112], radius: 1.5}
      - {center: [32.255, 23.936], radius: 1.5}
      - {center: [33.093, 22.759], radius: 1.5}
      - {center: [33.931, 21.583], radius: 1.5}
      - {center: [34.769, 20.406], radius: 1.5}
      - {center: [19.92, 24.015], radius: 1.5}
      - {center: [20.758, 22.839], radius: 1.5}
      - {center: [21.596, 21.662], radius: 1.5}
      - {center: [22.434, 20.486], radius: 1.5}
      - {center: [23.272, 19.31], radius: 1.5}
      - {center: [24.11, 18.133], radius: 1.5}
      - {center: [24.948, 16.957], radius: 1.5}
      - {center: [25.786, 15.78], radius: 1.5}
      - {center: [26.625, 14.604], radius: 1.5}
      - {center: [27.226, 30.994], radius: 1.5}
      - {center: [26.062, 30.165], radius: 1.5}
      - {center: [24.899, 29.336], radius: 1.5}
      - {center: [23.735, 28.507], radius: 1.5}
      - {center: [22.572, 27.678], radius: 1.5}
      - {center: [21.408, 26.849], radius: 1.5}
      - {center: [20.245, 26.021], radius: 1.5}
      - {center: [19.081, 25.192], radius: 1.5}
      - {center: [38.535, 19.406], radius: 2.5, velocity: [-0.57, -0.406]}
    oracle: {waypoints: [[35.86, 11.191], [38.875, 19.875], [38.625, 22.125], [30.125, 33.875], [22.625, 38.875], [16.183, 38.809]], planned_length: 41.4147, driven_length: 40.6244, optimal_time: 13.5415, step_limit: 82, oracle_steps: 61, min_clearance: 2.0579, buffer: 1.0}
    metrics: {closest_obstacle: 2.014, average_visibility: 6.338, dispersion: 1.8802, characteristic_dimension: 9.0518, tortuosity: 1.2213, score: 0.3734}
  - name: cup_mover-easy-029
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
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
    oracle: {waypoints: [[18.973, 41.284], [10.375, 27.625], [10.125, 25.625], [11.375, 19.625], [12.625, 17.875], [25.343, 11.149]], planned_length: 40.8218, driven_length: 40.1303, optimal_time: 13.3768, step_limit: 81, oracle_steps: 44, min_clearance: 2.2677, buffer: 1.0}
    metrics: {closest_obstacle: 2.1251, average_visibility: 6.4945, dispersion: 1.6606, characteristic_dimension: 9.1256, tortuosity: 1.3253, score: 0.3709}
  - name: cup_mover-easy-030
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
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
    oracle: {waypoints: [[33.729, 12.635], [17.125, 16.875], [15.375, 18.625], [12.375, 23.125], [12.125, 24.875], [15.372, 38.486]], planned_length: 40.7807, driven_length: 40.3723, optimal_time: 13.4574, step_limit: 81, oracle_steps: 44, min_clearance: 2.344, buffer: 1.0}
    metrics: {closest_obstacle: 2.3739, average_visibility: 6.5207, dispersion: 1.6485, characteristic_dimension: 9.384, tortuosity: 1.2862, score: 0.3516}
  - name: cup_mover-easy-031
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [18.536, 38.999], heading: -1.238}
    target: {center: [22.715, 6.76], radius: 2.0}
    obstacles:
      - {center: [15.502, 19.213], radius: 1.5}
      - {center: [15.317, 20.646], radius: 1.5}
      - {center: [15.131, 22.078], radius: 1.5}
      - {center: [14.945, 23.511], radius: 1.5}
      - {center: [14.76, 24.943], radius: 1.5}
      - {center: [14.574, 26.376], radius: 1.5}
      - {center: [14.388, 27.808], radius: 1.5}
      - {center: [14.203, 29.241], radius: 1.5}
      - {center: [14.017, 30.673], radius: 1.5}
      - {center: [25.42, 20.499], radius: 1.5}
      - {center: [25.234, 21.931], radius: 1.5}
      - {center: [25.048, 23.364], radius: 1.5}
      - {center: [24.862, 24.796], radius: 1.5}
      - {center: [24.677, 26.229], radius: 1.5}
      - {center: [24.491, 27.661], radius: 1.5}
      - {center: [24.305, 29.094], radius: 1.5}
      - {center: [24.12, 30.526], radius: 1.5}
      - {center: [23.934, 31.959], radius: 1.5}
      - {center: [15.688, 17.781], radius: 1.5}
      - {center: [17.105, 17.965], radius: 1.5}
      - {center: [18.522, 18.148], radius: 1.5}
      - {center: [19.938, 18.332], radius: 1.5}
      - {center: [21.355, 18.516], radius: 1.5}
      - {center: [22.772, 18.699], radius: 1.5}
      - {center: [24.188, 18.883], radius: 1.5}
      - {center: [25.605, 19.066], radius: 1.5}
      - {center: [9.801, 33.152], radius: 2.5, velocity: [0.694, 0.09]}
    oracle: {waypoints: [[18.536, 38.999], [26.625, 35.125], [27.875, 33.375], [29.625, 19.375], [29.625, 17.875], [22.715, 6.76]], planned_length: 39.8162, driven_length: 40.007, optimal_time: 13.3357, step_limit: 81, oracle_steps: 42, min_clearance: 2.182, buffer: 1.0}
    metrics: {closest_obstacle: 2.5181, average_visibility: 6.3769, dispersion: 1.7143, characteristic_dimension: 9.5226, tortuosity: 1.2248, score: 0.3418}
  - name: cup_mover-easy-032
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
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
    oracle: {waypoints: [[8.724, 19.633], [22.875, 9.625], [25.125, 9.375], [30.875, 10.125], [32.375, 11.375], [41.352, 23.117]], planned_length: 42.1279, driven_length: 41.4006, optimal_time: 13.8002, step_limit: 83, oracle_steps: 46, min_clearance: 2.1756, buffer: 1.0}
    metrics: {closest_obstacle: 2.0696, average_visibility: 6.5172, dispersion: 1.5529, characteristic_dimension: 9.0719, tortuosity: 1.2839, score: 0.3657}
  - name: cup_mover-easy-033
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [15.991, 39.147], heading: -1.624}
    target: {center: [27.058, 10.512], radius: 2.0}
    obstacles:
      - {center: [18.71, 21.15], radius: 1.5}
      - {center: [18.189, 22.497], radius: 1.5}
      - {center: [17.669, 23.844], radius: 1.5}
      - {center: [17.148, 25.192], radius: 1.5}
      - {center: [16.627, 26.539], radius: 1.5}
      - {center: [16.106, 27.886], radius: 1.5}
      - {center: [15.586, 29.234], radius: 1.5}
      - {center: [15.065, 30.581], radius: 1.5}
      - {center: [14.544, 31.928], radius: 1.5}
      - {center: [28.038, 24.755], radius: 1.5}
      - {center: [27.517, 26.102], radius: 1.5}
      - {center: [26.996, 27.45], radius: 1.5}
      - {center: [26.475, 28.797], radius: 1.5}
      - {center: [25.955, 30.144], radius: 1.5}
      - {center: [25.434, 31.492], radius: 1.5}
      - {center: [24.913, 32.839], radius: 1.5}
      - {center: [24.392, 34.186], radius: 1.5}
      - {center: [23.872, 35.534], radius: 1.5}
      - {center: [19.231, 19.803], radius: 1.5}
      - {center: [20.563, 20.318], radius: 1.5}
      - {center: [21.896, 20.833], radius: 1.5}
      - {center: [23.228, 21.348], radius: 1.5}
      - {center: [24.561, 21.863], radius: 1.5}
      - {center: [25.893, 22.378], radius: 1.5}
      - {center: [27.226, 22.893], radius: 1.5}
      - {center: [28.558, 23.408], radius: 1.5}
      - {center: [24.019, 38.807], radius: 2.5, velocity: [-0.653, -0.252]}
    oracle: {waypoints: [[15.991, 39.147], [11.375, 34.625], [10.375, 32.625], [10.625, 30.375], [15.875, 17.375], [24.125, 10.625], [27.058, 10.512]], planned_length: 38.5766, driven_length: 38.7457, optimal_time: 12.9152, step_limit: 78, oracle_steps: 41, min_clearance: 2.2989, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.3867, dispersion: 1.9231, characteristic_dimension: 9.5197, tortuosity: 1.2566, score: 0.3513}
  - name: cup_mover-easy-034
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 82
    start: {position: [17.426, 9.503], heading: 1.462}
    target: {center: [30.151, 39.987], radius: 2.0}
    obstacles:
      - {center: [30.214, 24.428], radius: 1.5}
      - {center: [29.658, 23.095], radius: 1.5}
      - {center: [29.102, 21.762], radius: 1.5}
      - {center: [28.545, 20.429], radius: 1.5}
      - {center: [27.989, 19.096], radius: 1.5}
      - {center: [27.432, 17.763], radius: 1.5}
      - {center: [26.876, 16.43], radius: 1.5}
      - {center: [26.32, 15.097], radius: 1.5}
      - {center: [25.763, 13.764], radius: 1.5}
      - {center: [20.986, 28.28], radius: 1.5}
      - {center: [20.43, 26.947], radius: 1.5}
      - {center: [19.873, 25.614], radius: 1.5}
      - {center: [19.317, 24.281], radius: 1.5}
      - {center: [18.76, 22.948], radius: 1.5}
      - {center: [18.204, 21.615], radius: 1.5}
      - {center: [17.648, 20.282], radius: 1.5}
      - {center: [17.091, 18.949], radius: 1.5}
      - {center: [16.535, 17.616], radius: 1.5}
      - {center: [30.771, 25.761], radius: 1.5}
      - {center: [29.453, 26.311], radius: 1.5}
      - {center: [28.134, 26.861], radius: 1.5}
      - {center: [26.816, 27.412], radius: 1.5}
      - {center: [25.498, 27.962], radius: 1.5}
      - {center: [24.179, 28.512], radius: 1.5}
      - {center: [22.861, 29.063], radius: 1.5}
      - {center: [21.543, 29.613], radius: 1.5}
      - {center: [27.625, 9.736], radius: 2.5, velocity: [-0.646, 0.27]}
    oracle: {waypoints: [[17.426, 9.503], [12.625, 16.125], [12.375, 18.375], [18.125, 31.875], [26.375, 39.875], [30.151, 39.987]], planned_length: 40.3862, driven_length: 40.8042, optimal_time: 13.6014, step_limit: 82, oracle_steps: 43, min_clearance: 2.2046, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.4293, dispersion: 1.6442, characteristic_dimension: 9.5039, tortuosity: 1.2226, score: 0.3391}
  - name: cup_mover-easy-035
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 77
    start: {position: [11.226, 18.656], heading: 0.558}
    target: {center: [40.409, 28.333], radius: 2.0}
    obstacles:
      - {center: [29.521, 18.187], radius: 1.5}
      - {center: [28.15, 17.733], radius: 1.5}
      - {center: [26.779, 17.278], radius: 1.5}
      - {center: [25.408, 16.824], radius: 1.5}
      - {center: [24.037, 16.369], radius: 1.5}
      - {center: [22.666, 15.914], radius: 1.5}
      - {center: [21.295, 15.46], radius: 1.5}
      - {center: [19.924, 15.005], radius: 1.5}
      - {center: [18.553, 14.55], radius: 1.5}
      - {center: [26.373, 27.679], radius: 1.5}
      - {center: [25.002, 27.225], radius: 1.5}
      - {center: [23.631, 26.77], radius: 1.5}
      - {center: [22.26, 26.315], radius: 1.5}
      - {center: [20.889, 25.861], radius: 1.5}
      - {center: [19.518, 25.406], radius: 1.5}
      - {center: [18.147, 24.951], radius: 1.5}
      - {center: [16.776, 24.497], radius: 1.5}
      - {center: [15.405, 24.042], radius: 1.5}
      - {center: [30.892, 18.642], radius: 1.5}
      - {center: [30.442, 19.998], radius: 1.5}
      - {center: [29.993, 21.354], radius: 1.5}
      - {center: [29.543, 22.71], radius: 1.5}
      - {center: [29.093, 24.066], radius: 1.5}
      - {center: [28.644, 25.422], radius: 1.5}
      - {center: [28.194, 26.778], radius: 1.5}
      - {center: [27.744, 28.134], radius: 1.5}
      - {center: [16.396, 11.522], radius: 2.5, velocity: [-0.22, 0.664]}
    oracle: {waypoints: [[11.226, 18.656], [11.375, 25.125], [12.375, 26.875], [14.625, 28.375], [27.875, 32.375], [40.409, 28.333]], planned_length: 38.2007, driven_length: 38.3963, optimal_time: 12.7988, step_limit: 77, oracle_steps: 41, min_clearance: 2.4102, buffer: 1.0}
    metrics: {closest_obstacle: 2.5224, average_visibility: 6.3711, dispersion: 1.9091, characteristic_dimension: 9.5353, tortuosity: 1.2425, score: 0.3487}
  - name: cup_mover-easy-036
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [11.154, 16.782], heading: 0.444}
    target: {center: [38.909, 34.928], radius: 2.0}
    obstacles:
      - {center: [31.141, 20.495], radius: 1.5}
      - {center: [29.885, 19.674], radius: 1.5}
      - {center: [28.63, 18.853], radius: 1.5}
      - {center: [27.374, 18.032], radius: 1.5}
      - {center: [26.119, 17.211], radius: 1.5}
      - {center: [24.863, 16.39], radius: 1.5}
      - {center: [24.027, 31.375], radius: 1.5}
      - {center: [22.771, 30.555], radius: 1.5}
      - {center: [21.516, 29.734], radius: 1.5}
      - {center: [20.26, 28.913], radius: 1.5}
      - {center: [19.005, 28.092], radius: 1.5}
      - {center: [17.749, 27.271], radius: 1.5}
      - {center: [32.396, 21.315], radius: 1.5}
      - {center: [31.606, 22.524], radius: 1.5}
      - {center: [30.815, 23.733], radius: 1.5}
      - {center: [30.025, 24.942], radius: 1.5}
      - {center: [29.235, 26.151], radius: 1.5}
      - {center: [28.444, 27.36], radius: 1.5}
      - {center: [27.654, 28.569], radius: 1.5}
      - {center: [26.863, 29.778], radius: 1.5}
      - {center: [26.073, 30.987], radius: 1.5}
      - {center: [25.282, 32.196], radius: 1.5}
      - {center: [13.044, 28.986], radius: 2.5, velocity: [0.328, -0.502]}
    oracle: {waypoints: [[11.154, 16.782], [14.125, 29.375], [19.875, 34.875], [25.375, 36.375], [38.909, 34.928]], planned_length: 40.2076, driven_length: 38.7209, optimal_time: 12.907, step_limit: 78, oracle_steps: 58, min_clearance: 2.096, buffer: 1.0}
    metrics: {closest_obstacle: 2.0588, average_visibility: 6.462, dispersion: 1.7407, characteristic_dimension: 9.0607, tortuosity: 1.2125, score: 0.3634}
  - name: cup_mover-easy-037
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 80
    start: {position: [36.643, 13.916], heading: 2.198}
    target: {center: [14.003, 34.863], radius: 2.0}
    obstacles:
      - {center: [27.319, 28.628], radius: 1.5}
      - {center: [28.379, 27.647], radius: 1.5}
      - {center: [29.439, 26.666], radius: 1.5}
      - {center: [30.499, 25.685], radius: 1.5}
      - {center: [31.56, 24.705], radius: 1.5}
      - {center: [32.62, 23.724], radius: 1.5}
      - {center: [33.68, 22.743], radius: 1.5}
      - {center: [34.74, 21.762], radius: 1.5}
      - {center: [35.801, 20.781], radius: 1.5}
      - {center: [20.527, 21.288], radius: 1.5}
      - {center: [21.588, 20.307], radius: 1.5}
      - {center: [22.648, 19.326], radius: 1.5}
      - {center: [23.708, 18.345], radius: 1.5}
      - {center: [24.768, 17.364], radius: 1.5}
      - {center: [25.829, 16.383], radius: 1.5}
      - {center: [26.889, 15.402], radius: 1.5}
      - {center: [27.949, 14.421], radius: 1.5}
      - {center: [29.009, 13.44], radius: 1.5}
      - {center: [26.259, 29.609], radius: 1.5}
      - {center: [25.288, 28.561], radius: 1.5}
      - {center: [24.318, 27.512], radius: 1.5}
      - {center: [23.348, 26.464], radius: 1.5}
      - {center: [22.378, 25.415], radius: 1.5}
      - {center: [21.408, 24.366], radius: 1.5}
      - {center: [20.437, 23.318], radius: 1.5}
      - {center: [19.467, 22.269], radius: 1.5}
      - {center: [29.327, 9.366], radius: 2.5, velocity: [0.475, 0.514]}
    oracle: {waypoints: [[36.643, 13.916], [39.875, 19.875], [39.875, 21.875], [39.125, 23.125], [27.125, 34.875], [14.003, 34.863]], planned_length: 40.1535, driven_length: 39.9532, optimal_time: 13.3177, step_limit: 80, oracle_steps: 43, min_clearance: 2.3042, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.4346, dispersion: 1.8642, characteristic_dimension: 9.5008, tortuosity: 1.3018, score: 0.3546}
  - name: cup_mover-easy-038
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 85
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
    oracle: {waypoints: [[37.862, 14.103], [35.875, 30.125], [34.875, 31.625], [29.625, 35.625], [27.375, 35.875], [11.739, 33.845]], planned_length: 42.5788, driven_length: 42.2671, optimal_time: 14.089, step_limit: 85, oracle_steps: 50, min_clearance: 2.0465, buffer: 1.0}
    metrics: {closest_obstacle: 1.9744, average_visibility: 6.5239, dispersion: 1.6047, characteristic_dimension: 8.9786, tortuosity: 1.3004, score: 0.374}
  - name: cup_mover-easy-039
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
    start: {position: [11.378, 14.494], heading: 0.392}
    target: {center: [38.622, 34.718], radius: 2.0}
    obstacles:
      - {center: [29.659, 22.033], radius: 1.5}
      - {center: [28.499, 21.173], radius: 1.5}
      - {center: [27.339, 20.312], radius: 1.5}
      - {center: [26.179, 19.451], radius: 1.5}
      - {center: [25.02, 18.59], radius: 1.5}
      - {center: [23.86, 17.729], radius: 1.5}
      - {center: [22.7, 16.868], radius: 1.5}
      - {center: [21.54, 16.007], radius: 1.5}
      - {center: [20.38, 15.146], radius: 1.5}
      - {center: [23.698, 30.063], radius: 1.5}
      - {center: [22.538, 29.202], radius: 1.5}
      - {center: [21.379, 28.341], radius: 1.5}
      - {center: [20.219, 27.48], radius: 1.5}
      - {center: [19.059, 26.619], radius: 1.5}
      - {center: [17.899, 25.758], radius: 1.5}
      - {center: [16.739, 24.897], radius: 1.5}
      - {center: [15.58, 24.036], radius: 1.5}
      - {center: [14.42, 23.175], radius: 1.5}
      - {center: [30.819, 22.894], radius: 1.5}
      - {center: [29.967, 24.042], radius: 1.5}
      - {center: [29.116, 25.189], radius: 1.5}
      - {center: [28.264, 26.336], radius: 1.5}
      - {center: [27.412, 27.483], radius: 1.5}
      - {center: [26.561, 28.63], radius: 1.5}
      - {center: [25.709, 29.777], radius: 1.5}
      - {center: [24.858, 30.924], radius: 1.5}
      - {center: [10.869, 22.925], radius: 2.5, velocity: [0.417, -0.562]}
    oracle: {waypoints: [[11.378, 14.494], [10.375, 23.125], [10.375, 24.375], [11.375, 25.875], [22.625, 34.625], [25.375, 35.125], [38.622, 34.718]], planned_length: 42.0424, driven_length: 41.8863, optimal_time: 13.9621, step_limit: 84, oracle_steps: 65, min_clearance: 2.0627, buffer: 1.0}
    metrics: {closest_obstacle: 2.0091, average_visibility: 6.3546, dispersion: 1.9647, characteristic_dimension: 9.0658, tortuosity: 1.2391, score: 0.3774}
  - name: cup_mover-easy-040
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 77
    start: {position: [14.018, 37.813], heading: -0.874}
    target: {center: [33.479, 11.978], radius: 2.0}
    obstacles:
      - {center: [22.456, 19.617], radius: 1.5}
      - {center: [21.587, 20.771], radius: 1.5}
      - {center: [20.718, 21.924], radius: 1.5}
      - {center: [19.849, 23.078], radius: 1.5}
      - {center: [18.98, 24.232], radius: 1.5}
      - {center: [18.11, 25.386], radius: 1.5}
      - {center: [17.241, 26.539], radius: 1.5}
      - {center: [16.372, 27.693], radius: 1.5}
      - {center: [15.503, 28.847], radius: 1.5}
      - {center: [30.443, 25.634], radius: 1.5}
      - {center: [29.574, 26.788], radius: 1.5}
      - {center: [28.705, 27.941], radius: 1.5}
      - {center: [27.836, 29.095], radius: 1.5}
      - {center: [26.967, 30.249], radius: 1.5}
      - {center: [26.098, 31.402], radius: 1.5}
      - {center: [25.229, 32.556], radius: 1.5}
      - {center: [24.36, 33.71], radius: 1.5}
      - {center: [23.49, 34.864], radius: 1.5}
      - {center: [23.325, 18.463], radius: 1.5}
      - {center: [24.466, 19.323], radius: 1.5}
      - {center: [25.607, 20.182], radius: 1.5}
      - {center: [26.748, 21.042], radius: 1.5}
      - {center: [27.889, 21.901], radius: 1.5}
      - {center: [29.03, 22.761], radius: 1.5}
      - {center: [30.171, 23.621], radius: 1.5}
      - {center: [31.312, 24.48], radius: 1.5}
      - {center: [11.776, 29.795], radius: 2.5, velocity: [0.559, 0.421]}
    oracle: {waypoints: [[14.018, 37.813], [11.375, 29.125], [11.625, 27.375], [18.375, 18.125], [20.875, 15.125], [29.125, 11.875], [33.479, 11.978]], planned_length: 39.4273, driven_length: 38.3722, optimal_time: 12.7907, step_limit: 77, oracle_steps: 58, min_clearance: 2.0083, buffer: 1.0}
    metrics: {closest_obstacle: 1.9677, average_visibility: 6.2897, dispersion: 2.0, characteristic_dimension: 9.019, tortuosity: 1.219, score: 0.3798}
  - name: cup_mover-easy-041
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
    start: {position: [11.601, 23.917], heading: -0.303}
    target: {center: [43.551, 24.373], radius: 2.0}
    obstacles:
      - {center: [29.933, 16.694], radius: 1.5}
      - {center: [28.433, 16.672], radius: 1.5}
      - {center: [26.933, 16.651], radius: 1.5}
      - {center: [25.433, 16.63], radius: 1.5}
      - {center: [23.933, 16.608], radius: 1.5}
      - {center: [22.433, 16.587], radius: 1.5}
      - {center: [29.747, 29.693], radius: 1.5}
      - {center: [28.247, 29.671], radius: 1.5}
      - {center: [26.747, 29.65], radius: 1.5}
      - {center: [25.247, 29.628], radius: 1.5}
      - {center: [23.748, 29.607], radius: 1.5}
      - {center: [22.248, 29.585], radius: 1.5}
      - {center: [31.432, 16.715], radius: 1.5}
      - {center: [31.412, 18.16], radius: 1.5}
      - {center: [31.391, 19.604], radius: 1.5}
      - {center: [31.371, 21.048], radius: 1.5}
      - {center: [31.35, 22.492], radius: 1.5}
      - {center: [31.329, 23.937], radius: 1.5}
      - {center: [31.309, 25.381], radius: 1.5}
      - {center: [31.288, 26.825], radius: 1.5}
      - {center: [31.267, 28.27], radius: 1.5}
      - {center: [31.247, 29.714], radius: 1.5}
      - {center: [19.19, 33.6], radius: 2.5, velocity: [0.009, -0.6]}
    oracle: {waypoints: [[11.601, 23.917], [19.375, 32.375], [20.125, 33.125], [21.625, 33.625], [31.875, 33.875], [33.875, 32.875], [43.551, 24.373]], planned_length: 39.4994, driven_length: 39.3724, optimal_time: 13.1241, step_limit: 79, oracle_steps: 61, min_clearance: 2.0856, buffer: 1.0}
    metrics: {closest_obstacle: 2.1021, average_visibility: 6.3996, dispersion: 1.8994, characteristic_dimension: 9.1075, tortuosity: 1.2362, score: 0.3699}
  - name: cup_mover-easy-042
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
    start: {position: [40.393, 29.764], heading: -2.871}
    target: {center: [7.304, 24.243], radius: 2.0}
    obstacles:
      - {center: [19.37, 33.906], radius: 1.5}
      - {center: [20.849, 34.153], radius: 1.5}
      - {center: [22.329, 34.4], radius: 1.5}
      - {center: [23.808, 34.647], radius: 1.5}
      - {center: [25.288, 34.893], radius: 1.5}
      - {center: [26.768, 35.14], radius: 1.5}
      - {center: [21.509, 21.083], radius: 1.5}
      - {center: [22.989, 21.33], radius: 1.5}
      - {center: [24.469, 21.577], radius: 1.5}
      - {center: [25.948, 21.824], radius: 1.5}
      - {center: [27.428, 22.071], radius: 1.5}
      - {center: [28.907, 22.318], radius: 1.5}
      - {center: [17.89, 33.659], radius: 1.5}
      - {center: [18.128, 32.234], radius: 1.5}
      - {center: [18.366, 30.81], radius: 1.5}
      - {center: [18.604, 29.385], radius: 1.5}
      - {center: [18.841, 27.96], radius: 1.5}
      - {center: [19.079, 26.535], radius: 1.5}
      - {center: [19.317, 25.111], radius: 1.5}
      - {center: [19.554, 23.686], radius: 1.5}
      - {center: [19.792, 22.261], radius: 1.5}
      - {center: [20.03, 20.836], radius: 1.5}
      - {center: [32.095, 21.438], radius: 2.5, velocity: [-0.099, 0.592]}
    oracle: {waypoints: [[40.393, 29.764], [31.875, 19.625], [30.875, 18.625], [21.875, 16.875], [19.625, 16.625], [17.375, 17.625], [7.304, 24.243]], planned_length: 40.6019, driven_length: 40.17, optimal_time: 13.39, step_limit: 81, oracle_steps: 48, min_clearance: 2.0959, buffer: 1.0}
    metrics: {closest_obstacle: 1.9976, average_visibility: 6.397, dispersion: 1.7317, characteristic_dimension: 9.0252, tortuosity: 1.2103, score: 0.3676}
  - name: cup_mover-easy-043
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 81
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
    oracle: {waypoints: [[41.121, 27.975], [25.625, 34.875], [22.875, 34.375], [17.875, 32.375], [12.875, 26.125], [12.762, 18.181]], planned_length: 41.0917, driven_length: 40.3382, optimal_time: 13.4461, step_limit: 81, oracle_steps: 45, min_clearance: 2.1326, buffer: 1.0}
    metrics: {closest_obstacle: 2.0396, average_visibility: 6.5291, dispersion: 1.5904, characteristic_dimension: 9.0528, tortuosity: 1.3696, score: 0.3775}
  - name: cup_mover-easy-044
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 83
    start: {position: [28.459, 8.832], heading: 1.783}
    target: {center: [18.114, 37.987], radius: 2.0}
    obstacles:
      - {center: [29.007, 26.354], radius: 1.5}
      - {center: [29.509, 24.94], radius: 1.5}
      - {center: [30.01, 23.527], radius: 1.5}
      - {center: [30.512, 22.113], radius: 1.5}
      - {center: [31.014, 20.7], radius: 1.5}
      - {center: [31.515, 19.286], radius: 1.5}
      - {center: [16.755, 22.007], radius: 1.5}
      - {center: [17.257, 20.593], radius: 1.5}
      - {center: [17.759, 19.179], radius: 1.5}
      - {center: [18.26, 17.766], radius: 1.5}
      - {center: [18.762, 16.352], radius: 1.5}
      - {center: [19.264, 14.939], radius: 1.5}
      - {center: [28.505, 27.768], radius: 1.5}
      - {center: [27.144, 27.285], radius: 1.5}
      - {center: [25.783, 26.802], radius: 1.5}
      - {center: [24.422, 26.319], radius: 1.5}
      - {center: [23.06, 25.836], radius: 1.5}
      - {center: [21.699, 25.353], radius: 1.5}
      - {center: [20.338, 24.87], radius: 1.5}
      - {center: [18.976, 24.386], radius: 1.5}
      - {center: [17.615, 23.903], radius: 1.5}
      - {center: [16.254, 23.42], radius: 1.5}
      - {center: [19.868, 11.97], radius: 2.5, velocity: [0.565, 0.201]}
    oracle: {waypoints: [[28.459, 8.832], [35.375, 17.625], [35.625, 20.125], [32.125, 29.875], [23.625, 37.875], [18.114, 37.987]], planned_length: 41.2434, driven_length: 41.2456, optimal_time: 13.7485, step_limit: 83, oracle_steps: 44, min_clearance: 2.2525, buffer: 1.0}
    metrics: {closest_obstacle: 2.5063, average_visibility: 6.5538, dispersion: 1.6265, characteristic_dimension: 9.5182, tortuosity: 1.3332, score: 0.3483}
  - name: cup_mover-easy-045
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 78
    start: {position: [21.128, 39.191], heading: -0.753}
    target: {center: [32.752, 10.459], radius: 2.0}
    obstacles:
      - {center: [20.83, 20.535], radius: 1.5}
      - {center: [20.268, 21.926], radius: 1.5}
      - {center: [19.705, 23.316], radius: 1.5}
      - {center: [19.143, 24.707], radius: 1.5}
      - {center: [18.58, 26.097], radius: 1.5}
      - {center: [18.017, 27.488], radius: 1.5}
      - {center: [32.881, 25.41], radius: 1.5}
      - {center: [32.319, 26.801], radius: 1.5}
      - {center: [31.756, 28.191], radius: 1.5}
      - {center: [31.194, 29.582], radius: 1.5}
      - {center: [30.631, 30.972], radius: 1.5}
      - {center: [30.069, 32.363], radius: 1.5}
      - {center: [21.393, 19.144], radius: 1.5}
      - {center: [22.732, 19.686], radius: 1.5}
      - {center: [24.071, 20.228], radius: 1.5}
      - {center: [25.41, 20.77], radius: 1.5}
      - {center: [26.749, 21.311], radius: 1.5}
      - {center: [28.088, 21.853], radius: 1.5}
      - {center: [29.427, 22.395], radius: 1.5}
      - {center: [30.766, 22.936], radius: 1.5}
      - {center: [32.105, 23.478], radius: 1.5}
      - {center: [33.444, 24.02], radius: 1.5}
      - {center: [14.794, 29.42], radius: 2.5, velocity: [0.556, 0.225]}
    oracle: {waypoints: [[21.128, 39.191], [32.375, 35.875], [33.875, 34.125], [37.625, 24.375], [37.125, 22.125], [32.752, 10.459]], planned_length: 39.2404, driven_length: 38.5685, optimal_time: 12.8562, step_limit: 78, oracle_steps: 40, min_clearance: 2.1867, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.5155, dispersion: 1.557, characteristic_dimension: 9.5306, tortuosity: 1.2661, score: 0.3395}
  - name: cup_mover-easy-046
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
    start: {position: [9.134, 28.926], heading: -0.408}
    target: {center: [41.188, 18.04], radius: 2.0}
    obstacles:
      - {center: [26.407, 19.348], radius: 1.5}
      - {center: [25.039, 19.812], radius: 1.5}
      - {center: [23.671, 20.277], radius: 1.5}
      - {center: [22.304, 20.741], radius: 1.5}
      - {center: [20.936, 21.206], radius: 1.5}
      - {center: [19.568, 21.67], radius: 1.5}
      - {center: [18.2, 22.135], radius: 1.5}
      - {center: [16.833, 22.599], radius: 1.5}
      - {center: [15.465, 23.064], radius: 1.5}
      - {center: [29.623, 28.816], radius: 1.5}
      - {center: [28.255, 29.281], radius: 1.5}
      - {center: [26.887, 29.745], radius: 1.5}
      - {center: [25.52, 30.21], radius: 1.5}
      - {center: [24.152, 30.674], radius: 1.5}
      - {center: [22.784, 31.139], radius: 1.5}
      - {center: [21.416, 31.604], radius: 1.5}
      - {center: [20.049, 32.068], radius: 1.5}
      - {center: [18.681, 32.533], radius: 1.5}
      - {center: [27.774, 18.883], radius: 1.5}
      - {center: [28.234, 20.236], radius: 1.5}
      - {center: [28.693, 21.588], radius: 1.5}
      - {center: [29.153, 22.941], radius: 1.5}
      - {center: [29.612, 24.294], radius: 1.5}
      - {center: [30.072, 25.646], radius: 1.5}
      - {center: [30.531, 26.999], radius: 1.5}
      - {center: [30.99, 28.352], radius: 1.5}
      - {center: [16.51, 35.469], radius: 2.5, velocity: [-0.225, -0.663]}
    oracle: {waypoints: [[9.134, 28.926], [11.875, 20.875], [14.875, 18.125], [27.125, 14.875], [29.125, 14.875], [41.188, 18.04]], planned_length: 39.7196, driven_length: 39.0532, optimal_time: 13.0177, step_limit: 79, oracle_steps: 41, min_clearance: 2.4822, buffer: 1.0}
    metrics: {closest_obstacle: 2.5089, average_visibility: 6.4614, dispersion: 1.7625, characteristic_dimension: 9.5103, tortuosity: 1.1733, score: 0.3339}
  - name: cup_mover-easy-047
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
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
    oracle: {waypoints: [[36.627, 34.515], [18.375, 34.875], [16.625, 33.875], [12.625, 30.375], [11.875, 29.625], [11.375, 27.875], [12.798, 14.218]], planned_length: 42.1978, driven_length: 41.7157, optimal_time: 13.9052, step_limit: 84, oracle_steps: 44, min_clearance: 2.2309, buffer: 1.0}
    metrics: {closest_obstacle: 2.2457, average_visibility: 6.5022, dispersion: 1.6706, characteristic_dimension: 9.2724, tortuosity: 1.3481, score: 0.3665}
  - name: cup_mover-easy-048
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 79
    start: {position: [8.978, 22.655], heading: 0.622}
    target: {center: [40.223, 31.756], radius: 2.0}
    obstacles:
      - {center: [28.786, 22.187], radius: 1.5}
      - {center: [27.399, 21.783], radius: 1.5}
      - {center: [26.012, 21.379], radius: 1.5}
      - {center: [24.626, 20.975], radius: 1.5}
      - {center: [23.239, 20.571], radius: 1.5}
      - {center: [21.852, 20.167], radius: 1.5}
      - {center: [20.465, 19.763], radius: 1.5}
      - {center: [19.078, 19.359], radius: 1.5}
      - {center: [17.691, 18.955], radius: 1.5}
      - {center: [25.99, 31.788], radius: 1.5}
      - {center: [24.603, 31.384], radius: 1.5}
      - {center: [23.216, 30.98], radius: 1.5}
      - {center: [21.829, 30.576], radius: 1.5}
      - {center: [20.442, 30.172], radius: 1.5}
      - {center: [19.056, 29.768], radius: 1.5}
      - {center: [17.669, 29.364], radius: 1.5}
      - {center: [16.282, 28.96], radius: 1.5}
      - {center: [14.895, 28.556], radius: 1.5}
      - {center: [30.173, 22.59], radius: 1.5}
      - {center: [29.773, 23.962], radius: 1.5}
      - {center: [29.374, 25.334], radius: 1.5}
      - {center: [28.974, 26.705], radius: 1.5}
      - {center: [28.575, 28.077], radius: 1.5}
      - {center: [28.175, 29.448], radius: 1.5}
      - {center: [27.776, 30.82], radius: 1.5}
      - {center: [27.376, 32.192], radius: 1.5}
      - {center: [15.014, 17.419], radius: 2.5, velocity: [-0.196, 0.672]}
    oracle: {waypoints: [[8.978, 22.655], [11.125, 30.375], [12.375, 31.875], [15.625, 33.125], [27.375, 36.375], [29.375, 35.875], [40.223, 31.756]], planned_length: 39.3041, driven_length: 39.3644, optimal_time: 13.1215, step_limit: 79, oracle_steps: 41, min_clearance: 2.3431, buffer: 1.0}
    metrics: {closest_obstacle: 2.503, average_visibility: 6.3775, dispersion: 2.0881, characteristic_dimension: 9.5078, tortuosity: 1.2077, score: 0.3496}
  - name: cup_mover-easy-049
    dim: 2
    family: cup_mover
    tier: easy
    step_limit: 84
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
    oracle: {waypoints: [[35.854, 12.797], [34.875, 30.875], [33.875, 32.375], [29.625, 36.875], [27.375, 37.375], [13.558, 36.844]], planned_length: 42.2291, driven_length: 41.9634, optimal_time: 13.9878, step_limit: 84, oracle_steps: 50, min_clearance: 2.0082, buffer: 1.0}
    metrics: {closest_obstacle: 2.0234, average_visibility: 6.5168, dispersion: 1.5412, characteristic_dimension: 9.053, tortuosity: 1.2878, score: 0.3679}
