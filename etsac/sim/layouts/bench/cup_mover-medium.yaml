layouts:
  - name: cup_mover-medium-000
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [24.505, 43.228], heading: -1.89}
    target: {center: [23.068, 10.119], radius: 2.0}
    obstacles:
      - {center: [17.266, 23.663], radius: 1.5}
      - {center: [17.328, 25.106], radius: 1.5}
      - {center: [17.391, 26.549], radius: 1.5}
      - {center: [17.454, 27.992], radius: 1.5}
      - {center: [17.516, 29.435], radius: 1.5}
      - {center: [17.579, 30.878], radius: 1.5}
      - {center: [17.642, 32.322], radius: 1.5}
      - {center: [17.704, 33.765], radius: 1.5}
      - {center: [17.767, 35.208], radius: 1.5}
      - {center: [27.256, 23.23], radius: 1.5}
      - {center: [27.319, 24.673], radius: 1.5}
      - {center: [27.382, 26.116], radius: 1.5}
      - {center: [27.444, 27.559], radius: 1.5}
      - {center: [27.507, 29.002], radius: 1.5}
      - {center: [27.569, 30.445], radius: 1.5}
      - {center: [27.632, 31.888], radius: 1.5}
      - {center: [27.695, 33.331], radius: 1.5}
      - {center: [27.757, 34.774], radius: 1.5}
      - {center: [17.203, 22.22], radius: 1.5}
      - {center: [18.63, 22.158], radius: 1.5}
      - {center: [20.058, 22.096], radius: 1.5}
      - {center: [21.485, 22.034], radius: 1.5}
      - {center: [22.912, 21.972], radius: 1.5}
      - {center: [24.339, 21.91], radius: 1.5}
      - {center: [25.767, 21.848], radius: 1.5}
      - {center: [27.194, 21.786], radius: 1.5}
      - {center: [33.217, 37.54], radius: 2.5, velocity: [-0.699, 0.03]}
    oracle: {waypoints: [[24.505, 43.228], [31.125, 37.125], [31.875, 35.375], [31.375, 21.125], [30.375, 19.125], [23.068, 10.119]], planned_length: 39.0002, driven_length: 38.0443, optimal_time: 12.6814, step_limit: 77, oracle_steps: 65, min_clearance: 2.093, buffer: 1.0}
    metrics: {closest_obstacle: 2.2177, average_visibility: 6.3219, dispersion: 2.0633, characteristic_dimension: 9.2367, tortuosity: 1.1768, score: 0.3615}
  - name: cup_mover-medium-001
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [37.798, 33.841], heading: -2.971}
    target: {center: [13.272, 14.535], radius: 2.0}
    obstacles:
      - {center: [20.162, 28.322], radius: 1.5}
      - {center: [21.341, 29.25], radius: 1.5}
      - {center: [22.519, 30.178], radius: 1.5}
      - {center: [23.698, 31.105], radius: 1.5}
      - {center: [24.877, 32.033], radius: 1.5}
      - {center: [26.055, 32.961], radius: 1.5}
      - {center: [28.203, 18.107], radius: 1.5}
      - {center: [29.382, 19.035], radius: 1.5}
      - {center: [30.56, 19.963], radius: 1.5}
      - {center: [31.739, 20.89], radius: 1.5}
      - {center: [32.918, 21.818], radius: 1.5}
      - {center: [34.096, 22.746], radius: 1.5}
      - {center: [18.983, 27.394], radius: 1.5}
      - {center: [19.877, 26.259], radius: 1.5}
      - {center: [20.77, 25.124], radius: 1.5}
      - {center: [21.664, 23.989], radius: 1.5}
      - {center: [22.557, 22.854], radius: 1.5}
      - {center: [23.451, 21.719], radius: 1.5}
      - {center: [24.344, 20.584], radius: 1.5}
      - {center: [25.238, 19.449], radius: 1.5}
      - {center: [26.131, 18.314], radius: 1.5}
      - {center: [27.024, 17.179], radius: 1.5}
      - {center: [27.665, 35.767], radius: 2.5, velocity: [0.371, -0.471]}
    oracle: {waypoints: [[37.798, 33.841], [38.125, 21.875], [37.625, 20.625], [31.875, 14.625], [27.625, 13.125], [25.875, 13.125], [13.272, 14.535]], planned_length: 40.5657, driven_length: 39.4046, optimal_time: 13.1349, step_limit: 79, oracle_steps: 43, min_clearance: 2.5056, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.5617, dispersion: 1.5366, characteristic_dimension: 9.5085, tortuosity: 1.2996, score: 0.3422}
  - name: cup_mover-medium-002
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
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
    oracle: {waypoints: [[14.108, 38.042], [26.375, 38.125], [28.375, 36.875], [35.375, 28.125], [35.414, 11.958]], planned_length: 41.9983, driven_length: 41.6265, optimal_time: 13.8755, step_limit: 84, oracle_steps: 57, min_clearance: 2.0199, buffer: 1.0}
    metrics: {closest_obstacle: 2.0049, average_visibility: 6.4379, dispersion: 1.8225, characteristic_dimension: 9.0127, tortuosity: 1.247, score: 0.3736}
  - name: cup_mover-medium-003
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[39.225, 14.98], [36.125, 27.375], [30.625, 32.875], [24.625, 34.375], [10.775, 32.769]], planned_length: 40.6824, driven_length: 40.0877, optimal_time: 13.3626, step_limit: 81, oracle_steps: 53, min_clearance: 2.078, buffer: 1.0}
    metrics: {closest_obstacle: 2.0234, average_visibility: 6.4697, dispersion: 1.7683, characteristic_dimension: 9.0578, tortuosity: 1.2125, score: 0.3652}
  - name: cup_mover-medium-004
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [8.235, 29.131], heading: 0.641}
    target: {center: [41.617, 33.386], radius: 2.0}
    obstacles:
      - {center: [27.291, 21.623], radius: 1.5}
      - {center: [26.051, 21.465], radius: 1.5}
      - {center: [24.811, 21.307], radius: 1.5}
      - {center: [23.571, 21.149], radius: 1.5}
      - {center: [25.142, 38.487], radius: 1.5}
      - {center: [23.902, 38.328], radius: 1.5}
      - {center: [22.662, 38.17], radius: 1.5}
      - {center: [21.422, 38.012], radius: 1.5}
      - {center: [28.531, 21.781], radius: 1.5}
      - {center: [28.352, 23.186], radius: 1.5}
      - {center: [28.173, 24.592], radius: 1.5}
      - {center: [27.994, 25.997], radius: 1.5}
      - {center: [27.815, 27.402], radius: 1.5}
      - {center: [27.636, 28.808], radius: 1.5}
      - {center: [27.457, 30.213], radius: 1.5}
      - {center: [27.277, 31.618], radius: 1.5}
      - {center: [27.098, 33.023], radius: 1.5}
      - {center: [26.919, 34.429], radius: 1.5}
      - {center: [26.74, 35.834], radius: 1.5}
      - {center: [26.561, 37.239], radius: 1.5}
      - {center: [26.382, 38.645], radius: 1.5}
      - {center: [18.398, 38.007], radius: 2.5, velocity: [0.051, -0.397]}
    oracle: {waypoints: [[8.235, 29.131], [18.375, 40.625], [19.375, 41.625], [22.375, 42.375], [26.625, 42.875], [28.625, 42.125], [41.617, 33.386]], planned_length: 41.907, driven_length: 40.9505, optimal_time: 13.6502, step_limit: 82, oracle_steps: 49, min_clearance: 2.0328, buffer: 1.0}
    metrics: {closest_obstacle: 1.9658, average_visibility: 6.5261, dispersion: 1.4793, characteristic_dimension: 8.9936, tortuosity: 1.2453, score: 0.364}
  - name: cup_mover-medium-005
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[12.157, 20.558], [22.375, 15.125], [24.625, 15.375], [33.625, 19.375], [40.125, 26.375], [40.239, 32.825]], planned_length: 39.6888, driven_length: 38.7036, optimal_time: 12.9012, step_limit: 78, oracle_steps: 42, min_clearance: 2.2414, buffer: 1.0}
    metrics: {closest_obstacle: 2.518, average_visibility: 6.5527, dispersion: 1.4625, characteristic_dimension: 9.5217, tortuosity: 1.2951, score: 0.3393}
  - name: cup_mover-medium-006
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [29.316, 9.204], heading: 2.148}
    target: {center: [23.484, 39.025], radius: 2.0}
    obstacles:
      - {center: [33.989, 26.882], radius: 1.5}
      - {center: [34.229, 25.656], radius: 1.5}
      - {center: [34.469, 24.429], radius: 1.5}
      - {center: [34.708, 23.202], radius: 1.5}
      - {center: [17.305, 23.62], radius: 1.5}
      - {center: [17.545, 22.393], radius: 1.5}
      - {center: [17.785, 21.166], radius: 1.5}
      - {center: [18.024, 19.939], radius: 1.5}
      - {center: [33.749, 28.109], radius: 1.5}
      - {center: [32.358, 27.837], radius: 1.5}
      - {center: [30.968, 27.565], radius: 1.5}
      - {center: [29.578, 27.293], radius: 1.5}
      - {center: [28.187, 27.022], radius: 1.5}
      - {center: [26.797, 26.75], radius: 1.5}
      - {center: [25.407, 26.478], radius: 1.5}
      - {center: [24.016, 26.206], radius: 1.5}
      - {center: [22.626, 25.934], radius: 1.5}
      - {center: [21.236, 25.662], radius: 1.5}
      - {center: [19.846, 25.39], radius: 1.5}
      - {center: [18.455, 25.118], radius: 1.5}
      - {center: [17.065, 24.846], radius: 1.5}
      - {center: [34.093, 20.025], radius: 2.5, velocity: [-0.393, -0.077]}
    oracle: {waypoints: [[29.316, 9.204], [38.625, 21.625], [38.875, 23.875], [37.625, 29.625], [36.125, 31.625], [23.484, 39.025]], planned_length: 40.818, driven_length: 40.0774, optimal_time: 13.3591, step_limit: 81, oracle_steps: 46, min_clearance: 2.1884, buffer: 1.0}
    metrics: {closest_obstacle: 2.0707, average_visibility: 6.5062, dispersion: 1.7455, characteristic_dimension: 9.0732, tortuosity: 1.3433, score: 0.3777}
  - name: cup_mover-medium-007
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [41.444, 21.156], heading: -3.002}
    target: {center: [11.731, 29.016], radius: 2.0}
    obstacles:
      - {center: [24.848, 31.045], radius: 1.5}
      - {center: [26.244, 30.676], radius: 1.5}
      - {center: [27.641, 30.306], radius: 1.5}
      - {center: [29.037, 29.937], radius: 1.5}
      - {center: [30.434, 29.567], radius: 1.5}
      - {center: [31.83, 29.198], radius: 1.5}
      - {center: [33.226, 28.829], radius: 1.5}
      - {center: [34.623, 28.459], radius: 1.5}
      - {center: [36.019, 28.09], radius: 1.5}
      - {center: [22.291, 21.377], radius: 1.5}
      - {center: [23.687, 21.008], radius: 1.5}
      - {center: [25.083, 20.639], radius: 1.5}
      - {center: [26.48, 20.269], radius: 1.5}
      - {center: [27.876, 19.9], radius: 1.5}
      - {center: [29.273, 19.53], radius: 1.5}
      - {center: [30.669, 19.161], radius: 1.5}
      - {center: [32.066, 18.792], radius: 1.5}
      - {center: [33.462, 18.422], radius: 1.5}
      - {center: [23.452, 31.414], radius: 1.5}
      - {center: [23.086, 30.033], radius: 1.5}
      - {center: [22.721, 28.652], radius: 1.5}
      - {center: [22.356, 27.271], radius: 1.5}
      - {center: [21.99, 25.89], radius: 1.5}
      - {center: [21.625, 24.509], radius: 1.5}
      - {center: [21.26, 23.128], radius: 1.5}
      - {center: [20.894, 21.747], radius: 1.5}
      - {center: [39.971, 31.296], radius: 2.5, velocity: [-0.179, -0.677]}
    oracle: {waypoints: [[41.444, 21.156], [35.875, 15.125], [34.375, 14.375], [32.375, 14.375], [18.875, 18.125], [11.625, 25.125], [11.731, 29.016]], planned_length: 39.8674, driven_length: 39.7228, optimal_time: 13.2409, step_limit: 80, oracle_steps: 42, min_clearance: 2.2693, buffer: 1.0}
    metrics: {closest_obstacle: 2.5084, average_visibility: 6.3986, dispersion: 1.7019, characteristic_dimension: 9.5114, tortuosity: 1.2971, score: 0.3505}
  - name: cup_mover-medium-008
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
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
    oracle: {waypoints: [[14.388, 37.706], [11.625, 25.625], [11.625, 24.125], [17.375, 15.375], [22.125, 11.625], [32.251, 11.616]], planned_length: 40.541, driven_length: 39.7074, optimal_time: 13.2358, step_limit: 80, oracle_steps: 56, min_clearance: 2.0757, buffer: 1.0}
    metrics: {closest_obstacle: 2.0461, average_visibility: 6.4319, dispersion: 1.8537, characteristic_dimension: 9.0768, tortuosity: 1.2822, score: 0.3762}
  - name: cup_mover-medium-009
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 87
    start: {position: [22.792, 41.083], heading: -1.5}
    target: {center: [34.534, 9.741], radius: 2.0}
    obstacles:
      - {center: [21.537, 21.444], radius: 1.5}
      - {center: [21.098, 22.614], radius: 1.5}
      - {center: [20.66, 23.785], radius: 1.5}
      - {center: [20.221, 24.955], radius: 1.5}
      - {center: [37.456, 27.408], radius: 1.5}
      - {center: [37.018, 28.578], radius: 1.5}
      - {center: [36.579, 29.749], radius: 1.5}
      - {center: [36.141, 30.919], radius: 1.5}
      - {center: [21.975, 20.273], radius: 1.5}
      - {center: [23.302, 20.77], radius: 1.5}
      - {center: [24.629, 21.267], radius: 1.5}
      - {center: [25.955, 21.764], radius: 1.5}
      - {center: [27.282, 22.261], radius: 1.5}
      - {center: [28.608, 22.758], radius: 1.5}
      - {center: [29.935, 23.255], radius: 1.5}
      - {center: [31.262, 23.752], radius: 1.5}
      - {center: [32.588, 24.249], radius: 1.5}
      - {center: [33.915, 24.746], radius: 1.5}
      - {center: [35.242, 25.243], radius: 1.5}
      - {center: [36.568, 25.74], radius: 1.5}
      - {center: [37.895, 26.237], radius: 1.5}
      - {center: [34.806, 33.623], radius: 2.5, velocity: [-0.375, -0.14]}
    oracle: {waypoints: [[22.792, 41.083], [16.125, 25.625], [16.125, 23.875], [18.625, 17.875], [28.125, 9.625], [34.534, 9.741]], planned_length: 44.0767, driven_length: 43.1813, optimal_time: 14.3938, step_limit: 87, oracle_steps: 45, min_clearance: 2.2223, buffer: 1.0}
    metrics: {closest_obstacle: 2.5085, average_visibility: 6.7013, dispersion: 1.1236, characteristic_dimension: 9.5137, tortuosity: 1.3169, score: 0.3297}
  - name: cup_mover-medium-010
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [17.096, 9.964], heading: 1.055}
    target: {center: [19.348, 40.508], radius: 2.0}
    obstacles:
      - {center: [24.128, 26.641], radius: 1.5}
      - {center: [24.022, 25.201], radius: 1.5}
      - {center: [23.916, 23.76], radius: 1.5}
      - {center: [23.809, 22.32], radius: 1.5}
      - {center: [23.703, 20.879], radius: 1.5}
      - {center: [23.597, 19.438], radius: 1.5}
      - {center: [23.491, 17.998], radius: 1.5}
      - {center: [23.385, 16.557], radius: 1.5}
      - {center: [23.278, 15.117], radius: 1.5}
      - {center: [14.155, 27.376], radius: 1.5}
      - {center: [14.049, 25.936], radius: 1.5}
      - {center: [13.943, 24.495], radius: 1.5}
      - {center: [13.837, 23.055], radius: 1.5}
      - {center: [13.73, 21.614], radius: 1.5}
      - {center: [13.624, 20.174], radius: 1.5}
      - {center: [13.518, 18.733], radius: 1.5}
      - {center: [13.412, 17.293], radius: 1.5}
      - {center: [13.305, 15.852], radius: 1.5}
      - {center: [24.234, 28.082], radius: 1.5}
      - {center: [22.81, 28.187], radius: 1.5}
      - {center: [21.385, 28.292], radius: 1.5}
      - {center: [19.96, 28.397], radius: 1.5}
      - {center: [18.536, 28.502], radius: 1.5}
      - {center: [17.111, 28.607], radius: 1.5}
      - {center: [15.686, 28.712], radius: 1.5}
      - {center: [14.261, 28.817], radius: 1.5}
      - {center: [24.802, 11.996], radius: 2.5, velocity: [-0.698, 0.051]}
    oracle: {waypoints: [[17.096, 9.964], [11.125, 12.375], [9.625, 13.875], [9.125, 16.125], [10.375, 30.375], [11.375, 31.625], [19.348, 40.508]], planned_length: 38.7074, driven_length: 38.7959, optimal_time: 12.932, step_limit: 78, oracle_steps: 43, min_clearance: 2.279, buffer: 1.0}
    metrics: {closest_obstacle: 2.5017, average_visibility: 6.3436, dispersion: 2.0385, characteristic_dimension: 9.5045, tortuosity: 1.2638, score: 0.3568}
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
    oracle: {waypoints: [[38.254, 14.01], [26.375, 11.625], [25.125, 11.625], [22.375, 13.375], [16.375, 17.875], [11.625, 22.625], [11.515, 33.546]], planned_length: 41.7647, driven_length: 41.2446, optimal_time: 13.7482, step_limit: 83, oracle_steps: 44, min_clearance: 2.2048, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5809, dispersion: 1.3846, characteristic_dimension: 9.5128, tortuosity: 1.2612, score: 0.3332}
  - name: cup_mover-medium-012
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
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
    oracle: {waypoints: [[34.489, 37.748], [23.125, 36.875], [21.375, 35.625], [15.375, 26.625], [15.375, 24.125], [17.111, 11.812]], planned_length: 39.2995, driven_length: 38.4565, optimal_time: 12.8188, step_limit: 77, oracle_steps: 63, min_clearance: 2.1355, buffer: 1.0}
    metrics: {closest_obstacle: 2.2388, average_visibility: 6.4011, dispersion: 1.9245, characteristic_dimension: 9.2449, tortuosity: 1.2588, score: 0.3659}
  - name: cup_mover-medium-013
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [25.4, 6.343], heading: 1.891}
    target: {center: [23.549, 39.375], radius: 2.0}
    obstacles:
      - {center: [29.293, 26.536], radius: 1.5}
      - {center: [29.374, 25.094], radius: 1.5}
      - {center: [29.455, 23.652], radius: 1.5}
      - {center: [29.536, 22.209], radius: 1.5}
      - {center: [29.617, 20.767], radius: 1.5}
      - {center: [29.697, 19.325], radius: 1.5}
      - {center: [29.778, 17.883], radius: 1.5}
      - {center: [29.859, 16.441], radius: 1.5}
      - {center: [29.94, 14.999], radius: 1.5}
      - {center: [19.309, 25.976], radius: 1.5}
      - {center: [19.39, 24.534], radius: 1.5}
      - {center: [19.471, 23.092], radius: 1.5}
      - {center: [19.551, 21.65], radius: 1.5}
      - {center: [19.632, 20.208], radius: 1.5}
      - {center: [19.713, 18.765], radius: 1.5}
      - {center: [19.794, 17.323], radius: 1.5}
      - {center: [19.875, 15.881], radius: 1.5}
      - {center: [19.956, 14.439], radius: 1.5}
      - {center: [29.212, 27.978], radius: 1.5}
      - {center: [27.786, 27.898], radius: 1.5}
      - {center: [26.36, 27.818], radius: 1.5}
      - {center: [24.933, 27.738], radius: 1.5}
      - {center: [23.507, 27.658], radius: 1.5}
      - {center: [22.081, 27.578], radius: 1.5}
      - {center: [20.654, 27.499], radius: 1.5}
      - {center: [19.228, 27.419], radius: 1.5}
      - {center: [15.653, 11.193], radius: 2.5, velocity: [0.699, 0.039]}
    oracle: {waypoints: [[25.4, 6.343], [33.125, 12.375], [34.125, 14.375], [33.375, 28.625], [32.375, 30.625], [23.549, 39.375]], planned_length: 40.9711, driven_length: 40.9863, optimal_time: 13.6621, step_limit: 82, oracle_steps: 44, min_clearance: 2.2923, buffer: 1.0}
    metrics: {closest_obstacle: 2.5143, average_visibility: 6.4185, dispersion: 1.7697, characteristic_dimension: 9.5208, tortuosity: 1.2384, score: 0.3439}
  - name: cup_mover-medium-014
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[13.14, 36.922], [11.125, 26.625], [11.125, 25.375], [12.125, 23.625], [21.125, 14.875], [35.713, 14.851]], planned_length: 40.8983, driven_length: 40.2095, optimal_time: 13.4032, step_limit: 81, oracle_steps: 44, min_clearance: 2.2372, buffer: 1.0}
    metrics: {closest_obstacle: 2.5211, average_visibility: 6.5657, dispersion: 1.503, characteristic_dimension: 9.5551, tortuosity: 1.2955, score: 0.3393}
  - name: cup_mover-medium-015
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [31.569, 38.73], heading: -2.421}
    target: {center: [15.31, 10.549], radius: 2.0}
    obstacles:
      - {center: [16.51, 27.162], radius: 1.5}
      - {center: [17.135, 28.244], radius: 1.5}
      - {center: [17.76, 29.327], radius: 1.5}
      - {center: [18.384, 30.41], radius: 1.5}
      - {center: [31.235, 18.666], radius: 1.5}
      - {center: [31.86, 19.749], radius: 1.5}
      - {center: [32.485, 20.831], radius: 1.5}
      - {center: [33.109, 21.914], radius: 1.5}
      - {center: [15.886, 26.079], radius: 1.5}
      - {center: [17.113, 25.371], radius: 1.5}
      - {center: [18.34, 24.663], radius: 1.5}
      - {center: [19.567, 23.955], radius: 1.5}
      - {center: [20.794, 23.247], radius: 1.5}
      - {center: [22.021, 22.539], radius: 1.5}
      - {center: [23.248, 21.831], radius: 1.5}
      - {center: [24.475, 21.123], radius: 1.5}
      - {center: [25.702, 20.415], radius: 1.5}
      - {center: [26.929, 19.707], radius: 1.5}
      - {center: [28.156, 18.999], radius: 1.5}
      - {center: [29.383, 18.291], radius: 1.5}
      - {center: [30.61, 17.583], radius: 1.5}
      - {center: [34.452, 24.603], radius: 2.5, velocity: [-0.346, 0.2]}
    oracle: {waypoints: [[31.569, 38.73], [16.625, 34.125], [15.625, 33.375], [14.625, 32.125], [11.875, 27.125], [11.875, 24.875], [15.31, 10.549]], planned_length: 41.1766, driven_length: 40.6782, optimal_time: 13.5594, step_limit: 82, oracle_steps: 42, min_clearance: 2.2742, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.6572, dispersion: 1.2651, characteristic_dimension: 9.5114, tortuosity: 1.2656, score: 0.3284}
  - name: cup_mover-medium-016
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [33.483, 11.197], heading: 2.019}
    target: {center: [15.856, 38.653], radius: 2.0}
    obstacles:
      - {center: [31.082, 32.062], radius: 1.5}
      - {center: [31.757, 31.01], radius: 1.5}
      - {center: [32.433, 29.958], radius: 1.5}
      - {center: [33.108, 28.906], radius: 1.5}
      - {center: [16.776, 22.878], radius: 1.5}
      - {center: [17.452, 21.826], radius: 1.5}
      - {center: [18.127, 20.774], radius: 1.5}
      - {center: [18.802, 19.722], radius: 1.5}
      - {center: [30.407, 33.114], radius: 1.5}
      - {center: [29.214, 32.349], radius: 1.5}
      - {center: [28.022, 31.583], radius: 1.5}
      - {center: [26.83, 30.818], radius: 1.5}
      - {center: [25.638, 30.052], radius: 1.5}
      - {center: [24.446, 29.287], radius: 1.5}
      - {center: [23.254, 28.522], radius: 1.5}
      - {center: [22.062, 27.756], radius: 1.5}
      - {center: [20.87, 26.991], radius: 1.5}
      - {center: [19.678, 26.226], radius: 1.5}
      - {center: [18.485, 25.46], radius: 1.5}
      - {center: [17.293, 24.695], radius: 1.5}
      - {center: [16.101, 23.929], radius: 1.5}
      - {center: [21.879, 18.132], radius: 2.5, velocity: [0.337, 0.216]}
    oracle: {waypoints: [[33.483, 11.197], [16.625, 16.125], [15.375, 17.375], [12.125, 22.625], [11.875, 24.125], [15.856, 38.653]], planned_length: 42.0901, driven_length: 41.5458, optimal_time: 13.8486, step_limit: 84, oracle_steps: 44, min_clearance: 2.2691, buffer: 1.0}
    metrics: {closest_obstacle: 2.5636, average_visibility: 6.558, dispersion: 1.6941, characteristic_dimension: 9.5804, tortuosity: 1.29, score: 0.3416}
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
    oracle: {waypoints: [[10.85, 19.534], [21.125, 13.875], [22.625, 13.625], [32.875, 17.375], [40.875, 25.875], [40.855, 30.584]], planned_length: 40.5471, driven_length: 40.3111, optimal_time: 13.437, step_limit: 81, oracle_steps: 42, min_clearance: 2.1787, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.5507, dispersion: 1.439, characteristic_dimension: 9.5081, tortuosity: 1.2681, score: 0.3362}
  - name: cup_mover-medium-018
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [33.62, 39.168], heading: -2.437}
    target: {center: [17.254, 10.536], radius: 2.0}
    obstacles:
      - {center: [20.649, 26.886], radius: 1.5}
      - {center: [21.366, 28.14], radius: 1.5}
      - {center: [22.082, 29.394], radius: 1.5}
      - {center: [22.799, 30.648], radius: 1.5}
      - {center: [23.516, 31.902], radius: 1.5}
      - {center: [24.233, 33.156], radius: 1.5}
      - {center: [24.95, 34.41], radius: 1.5}
      - {center: [25.666, 35.664], radius: 1.5}
      - {center: [26.383, 36.918], radius: 1.5}
      - {center: [29.331, 21.923], radius: 1.5}
      - {center: [30.047, 23.177], radius: 1.5}
      - {center: [30.764, 24.431], radius: 1.5}
      - {center: [31.481, 25.685], radius: 1.5}
      - {center: [32.198, 26.939], radius: 1.5}
      - {center: [32.915, 28.193], radius: 1.5}
      - {center: [33.631, 29.447], radius: 1.5}
      - {center: [34.348, 30.702], radius: 1.5}
      - {center: [35.065, 31.956], radius: 1.5}
      - {center: [19.932, 25.632], radius: 1.5}
      - {center: [21.172, 24.923], radius: 1.5}
      - {center: [22.413, 24.214], radius: 1.5}
      - {center: [23.653, 23.505], radius: 1.5}
      - {center: [24.893, 22.796], radius: 1.5}
      - {center: [26.133, 22.087], radius: 1.5}
      - {center: [27.374, 21.378], radius: 1.5}
      - {center: [28.614, 20.669], radius: 1.5}
      - {center: [38.334, 33.543], radius: 2.5, velocity: [-0.608, 0.347]}
    oracle: {waypoints: [[33.62, 39.168], [25.875, 40.375], [24.125, 39.375], [17.375, 29.625], [16.625, 25.875], [17.254, 10.536]], planned_length: 40.8887, driven_length: 40.8047, optimal_time: 13.6016, step_limit: 82, oracle_steps: 43, min_clearance: 1.9014, buffer: 0.25}
    metrics: {closest_obstacle: 1.7555, average_visibility: 6.2624, dispersion: 1.8909, characteristic_dimension: 8.7702, tortuosity: 1.2398, score: 0.3928}
  - name: cup_mover-medium-019
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[35.419, 37.972], [37.375, 26.125], [36.625, 23.875], [30.875, 16.375], [26.375, 12.125], [16.04, 12.011]], planned_length: 40.355, driven_length: 39.3914, optimal_time: 13.1305, step_limit: 79, oracle_steps: 60, min_clearance: 2.0877, buffer: 1.0}
    metrics: {closest_obstacle: 2.0475, average_visibility: 6.4486, dispersion: 1.7055, characteristic_dimension: 9.0865, tortuosity: 1.2457, score: 0.3673}
  - name: cup_mover-medium-020
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [32.988, 11.517], heading: 2.042}
    target: {center: [15.167, 38.999], radius: 2.0}
    obstacles:
      - {center: [25.825, 29.673], radius: 1.5}
      - {center: [26.611, 28.461], radius: 1.5}
      - {center: [27.397, 27.249], radius: 1.5}
      - {center: [28.183, 26.037], radius: 1.5}
      - {center: [28.968, 24.825], radius: 1.5}
      - {center: [29.754, 23.613], radius: 1.5}
      - {center: [30.54, 22.401], radius: 1.5}
      - {center: [31.326, 21.189], radius: 1.5}
      - {center: [32.112, 19.977], radius: 1.5}
      - {center: [17.435, 24.232], radius: 1.5}
      - {center: [18.22, 23.02], radius: 1.5}
      - {center: [19.006, 21.808], radius: 1.5}
      - {center: [19.792, 20.596], radius: 1.5}
      - {center: [20.578, 19.384], radius: 1.5}
      - {center: [21.364, 18.172], radius: 1.5}
      - {center: [22.15, 16.96], radius: 1.5}
      - {center: [22.936, 15.748], radius: 1.5}
      - {center: [23.722, 14.536], radius: 1.5}
      - {center: [25.039, 30.884], radius: 1.5}
      - {center: [23.84, 30.107], radius: 1.5}
      - {center: [22.642, 29.33], radius: 1.5}
      - {center: [21.443, 28.553], radius: 1.5}
      - {center: [20.245, 27.775], radius: 1.5}
      - {center: [19.046, 26.998], radius: 1.5}
      - {center: [17.847, 26.221], radius: 1.5}
      - {center: [16.649, 25.444], radius: 1.5}
      - {center: [23.228, 10.64], radius: 2.5, velocity: [0.587, 0.381]}
    oracle: {waypoints: [[32.988, 11.517], [36.125, 19.125], [36.125, 21.125], [28.375, 33.375], [21.125, 38.875], [15.167, 38.999]], planned_length: 39.7845, driven_length: 39.634, optimal_time: 13.2113, step_limit: 80, oracle_steps: 42, min_clearance: 2.1678, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.4099, dispersion: 1.6522, characteristic_dimension: 9.5177, tortuosity: 1.2146, score: 0.3386}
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
    oracle: {waypoints: [[14.835, 13.375], [26.375, 14.375], [28.125, 15.375], [34.375, 23.875], [34.625, 25.375], [33.397, 38.434]], planned_length: 38.7866, driven_length: 38.5, optimal_time: 12.8333, step_limit: 78, oracle_steps: 54, min_clearance: 2.0433, buffer: 1.0}
    metrics: {closest_obstacle: 2.004, average_visibility: 6.3779, dispersion: 1.9236, characteristic_dimension: 9.0328, tortuosity: 1.2438, score: 0.377}
  - name: cup_mover-medium-022
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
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
    oracle: {waypoints: [[22.157, 38.605], [30.125, 28.875], [30.625, 26.875], [28.625, 16.375], [22.875, 10.375], [16.6, 8.473]], planned_length: 40.1939, driven_length: 39.5914, optimal_time: 13.1971, step_limit: 80, oracle_steps: 43, min_clearance: 2.209, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5294, dispersion: 1.8272, characteristic_dimension: 9.5011, tortuosity: 1.3118, score: 0.3521}
  - name: cup_mover-medium-023
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[10.171, 21.645], [21.625, 15.875], [24.125, 16.125], [33.375, 20.375], [39.375, 28.875], [39.256, 34.231]], planned_length: 41.279, driven_length: 40.5114, optimal_time: 13.5038, step_limit: 82, oracle_steps: 50, min_clearance: 2.1762, buffer: 1.0}
    metrics: {closest_obstacle: 2.1075, average_visibility: 6.432, dispersion: 1.8683, characteristic_dimension: 9.1554, tortuosity: 1.3025, score: 0.3754}
  - name: cup_mover-medium-024
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [35.893, 11.802], heading: 1.898}
    target: {center: [18.336, 37.231], radius: 2.0}
    obstacles:
      - {center: [31.244, 31.47], radius: 1.5}
      - {center: [32.096, 30.236], radius: 1.5}
      - {center: [32.948, 29.001], radius: 1.5}
      - {center: [33.801, 27.767], radius: 1.5}
      - {center: [34.653, 26.533], radius: 1.5}
      - {center: [35.505, 25.298], radius: 1.5}
      - {center: [20.546, 24.084], radius: 1.5}
      - {center: [21.398, 22.85], radius: 1.5}
      - {center: [22.251, 21.615], radius: 1.5}
      - {center: [23.103, 20.381], radius: 1.5}
      - {center: [23.955, 19.146], radius: 1.5}
      - {center: [24.807, 17.912], radius: 1.5}
      - {center: [30.392, 32.704], radius: 1.5}
      - {center: [29.203, 31.884], radius: 1.5}
      - {center: [28.014, 31.063], radius: 1.5}
      - {center: [26.826, 30.242], radius: 1.5}
      - {center: [25.637, 29.422], radius: 1.5}
      - {center: [24.448, 28.601], radius: 1.5}
      - {center: [23.26, 27.78], radius: 1.5}
      - {center: [22.071, 26.96], radius: 1.5}
      - {center: [20.882, 26.139], radius: 1.5}
      - {center: [19.694, 25.318], radius: 1.5}
      - {center: [25.616, 14.825], radius: 2.5, velocity: [0.494, 0.341]}
    oracle: {waypoints: [[35.893, 11.802], [23.125, 14.125], [21.875, 15.125], [15.875, 23.625], [15.625, 25.375], [15.875, 26.875], [18.336, 37.231]], planned_length: 38.9156, driven_length: 38.8455, optimal_time: 12.9485, step_limit: 78, oracle_steps: 49, min_clearance: 2.1585, buffer: 1.0}
    metrics: {closest_obstacle: 2.0554, average_visibility: 6.3519, dispersion: 1.9873, characteristic_dimension: 9.0636, tortuosity: 1.2594, score: 0.3789}
  - name: cup_mover-medium-025
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[34.054, 11.073], [21.625, 15.125], [19.875, 16.875], [15.625, 26.125], [15.875, 28.125], [19.798, 39.409]], planned_length: 39.6894, driven_length: 39.2169, optimal_time: 13.0723, step_limit: 79, oracle_steps: 49, min_clearance: 2.124, buffer: 1.0}
    metrics: {closest_obstacle: 2.0613, average_visibility: 6.3901, dispersion: 1.8625, characteristic_dimension: 9.1015, tortuosity: 1.2512, score: 0.3728}
  - name: cup_mover-medium-026
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[40.673, 32.677], [31.625, 41.875], [29.625, 42.375], [19.875, 42.625], [17.875, 41.625], [8.72, 33.373]], planned_length: 39.2783, driven_length: 38.8085, optimal_time: 12.9362, step_limit: 78, oracle_steps: 42, min_clearance: 2.2697, buffer: 1.0}
    metrics: {closest_obstacle: 2.5143, average_visibility: 6.5252, dispersion: 1.522, characteristic_dimension: 9.5197, tortuosity: 1.229, score: 0.3335}
  - name: cup_mover-medium-027
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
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
    oracle: {waypoints: [[31.925, 9.636], [20.875, 13.375], [19.875, 14.125], [18.625, 16.625], [15.625, 25.125], [16.125, 27.125], [21.366, 38.082]], planned_length: 38.9319, driven_length: 38.1396, optimal_time: 12.7132, step_limit: 77, oracle_steps: 41, min_clearance: 2.2283, buffer: 1.0}
    metrics: {closest_obstacle: 2.5159, average_visibility: 6.4979, dispersion: 1.9618, characteristic_dimension: 9.5209, tortuosity: 1.2831, score: 0.352}
  - name: cup_mover-medium-028
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[40.841, 19.169], [31.375, 28.375], [29.125, 28.875], [19.125, 28.375], [17.625, 27.375], [9.208, 17.674]], planned_length: 40.168, driven_length: 39.4339, optimal_time: 13.1446, step_limit: 79, oracle_steps: 54, min_clearance: 2.0714, buffer: 1.0}
    metrics: {closest_obstacle: 2.0216, average_visibility: 6.393, dispersion: 1.8765, characteristic_dimension: 9.0826, tortuosity: 1.2684, score: 0.377}
  - name: cup_mover-medium-029
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [40.548, 18.692], heading: 3.011}
    target: {center: [9.058, 30.214], radius: 2.0}
    obstacles:
      - {center: [25.042, 34.847], radius: 1.5}
      - {center: [26.216, 34.417], radius: 1.5}
      - {center: [27.39, 33.988], radius: 1.5}
      - {center: [28.564, 33.558], radius: 1.5}
      - {center: [19.201, 18.882], radius: 1.5}
      - {center: [20.375, 18.452], radius: 1.5}
      - {center: [21.548, 18.023], radius: 1.5}
      - {center: [22.722, 17.593], radius: 1.5}
      - {center: [23.868, 35.276], radius: 1.5}
      - {center: [23.382, 33.946], radius: 1.5}
      - {center: [22.895, 32.615], radius: 1.5}
      - {center: [22.408, 31.285], radius: 1.5}
      - {center: [21.921, 29.955], radius: 1.5}
      - {center: [21.434, 28.624], radius: 1.5}
      - {center: [20.948, 27.294], radius: 1.5}
      - {center: [20.461, 25.963], radius: 1.5}
      - {center: [19.974, 24.633], radius: 1.5}
      - {center: [19.487, 23.303], radius: 1.5}
      - {center: [19.0, 21.972], radius: 1.5}
      - {center: [18.514, 20.642], radius: 1.5}
      - {center: [18.027, 19.311], radius: 1.5}
      - {center: [24.842, 14.657], radius: 2.5, velocity: [0.137, 0.376]}
    oracle: {waypoints: [[40.548, 18.692], [22.625, 13.375], [15.625, 15.875], [9.125, 24.125], [9.058, 30.214]], planned_length: 42.7204, driven_length: 41.7472, optimal_time: 13.9157, step_limit: 84, oracle_steps: 54, min_clearance: 1.9936, buffer: 1.0}
    metrics: {closest_obstacle: 1.9666, average_visibility: 6.5489, dispersion: 1.3721, characteristic_dimension: 8.9718, tortuosity: 1.274, score: 0.3647}
  - name: cup_mover-medium-030
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[8.841, 17.082], [14.625, 29.125], [15.875, 30.375], [26.375, 33.875], [28.375, 33.375], [39.929, 27.517]], planned_length: 41.2114, driven_length: 40.5179, optimal_time: 13.506, step_limit: 82, oracle_steps: 50, min_clearance: 2.1256, buffer: 1.0}
    metrics: {closest_obstacle: 2.0355, average_visibility: 6.4049, dispersion: 1.8313, characteristic_dimension: 9.0365, tortuosity: 1.2567, score: 0.3744}
  - name: cup_mover-medium-031
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [32.649, 40.378], heading: -1.601}
    target: {center: [18.766, 9.581], radius: 2.0}
    obstacles:
      - {center: [15.591, 26.471], radius: 1.5}
      - {center: [16.105, 27.61], radius: 1.5}
      - {center: [16.619, 28.75], radius: 1.5}
      - {center: [17.132, 29.889], radius: 1.5}
      - {center: [31.089, 19.484], radius: 1.5}
      - {center: [31.603, 20.624], radius: 1.5}
      - {center: [32.117, 21.763], radius: 1.5}
      - {center: [32.63, 22.903], radius: 1.5}
      - {center: [15.078, 25.331], radius: 1.5}
      - {center: [16.369, 24.749], radius: 1.5}
      - {center: [17.661, 24.167], radius: 1.5}
      - {center: [18.952, 23.585], radius: 1.5}
      - {center: [20.244, 23.002], radius: 1.5}
      - {center: [21.535, 22.42], radius: 1.5}
      - {center: [22.827, 21.838], radius: 1.5}
      - {center: [24.118, 21.256], radius: 1.5}
      - {center: [25.41, 20.674], radius: 1.5}
      - {center: [26.701, 20.091], radius: 1.5}
      - {center: [27.993, 19.509], radius: 1.5}
      - {center: [29.284, 18.927], radius: 1.5}
      - {center: [30.576, 18.345], radius: 1.5}
      - {center: [32.866, 26.088], radius: 2.5, velocity: [-0.365, 0.164]}
    oracle: {waypoints: [[32.649, 40.378], [36.875, 22.875], [35.625, 19.375], [33.875, 15.875], [26.375, 9.625], [18.766, 9.581]], planned_length: 43.0075, driven_length: 41.7514, optimal_time: 13.9171, step_limit: 84, oracle_steps: 43, min_clearance: 2.406, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.5998, dispersion: 1.4598, characteristic_dimension: 9.514, tortuosity: 1.2731, score: 0.3358}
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
    oracle: {waypoints: [[39.166, 32.488], [28.125, 36.375], [26.125, 36.125], [17.375, 30.625], [11.125, 23.625], [11.186, 15.299]], planned_length: 41.7662, driven_length: 41.5075, optimal_time: 13.8358, step_limit: 84, oracle_steps: 45, min_clearance: 2.1412, buffer: 1.0}
    metrics: {closest_obstacle: 2.5007, average_visibility: 6.5659, dispersion: 1.3373, characteristic_dimension: 9.5095, tortuosity: 1.2719, score: 0.3338}
  - name: cup_mover-medium-033
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 76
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
    oracle: {waypoints: [[36.232, 36.696], [36.875, 25.625], [35.875, 23.375], [27.875, 16.125], [26.125, 15.875], [14.043, 16.242]], planned_length: 38.2036, driven_length: 37.8388, optimal_time: 12.6129, step_limit: 76, oracle_steps: 63, min_clearance: 2.1602, buffer: 1.0}
    metrics: {closest_obstacle: 2.2279, average_visibility: 6.3949, dispersion: 1.987, characteristic_dimension: 9.2647, tortuosity: 1.2659, score: 0.3686}
  - name: cup_mover-medium-034
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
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
    oracle: {waypoints: [[31.37, 7.302], [41.125, 14.125], [42.125, 16.375], [42.375, 26.625], [41.375, 28.375], [32.427, 39.818]], planned_length: 41.1613, driven_length: 41.0727, optimal_time: 13.6909, step_limit: 83, oracle_steps: 44, min_clearance: 2.2676, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.5439, dispersion: 1.494, characteristic_dimension: 9.506, tortuosity: 1.2652, score: 0.3376}
  - name: cup_mover-medium-035
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [37.823, 36.586], heading: -2.803}
    target: {center: [14.333, 16.473], radius: 2.0}
    obstacles:
      - {center: [18.919, 33.506], radius: 1.5}
      - {center: [19.868, 34.319], radius: 1.5}
      - {center: [20.818, 35.132], radius: 1.5}
      - {center: [21.767, 35.945], radius: 1.5}
      - {center: [29.975, 20.592], radius: 1.5}
      - {center: [30.925, 21.405], radius: 1.5}
      - {center: [31.874, 22.218], radius: 1.5}
      - {center: [32.824, 23.031], radius: 1.5}
      - {center: [17.969, 32.693], radius: 1.5}
      - {center: [18.891, 31.617], radius: 1.5}
      - {center: [19.812, 30.541], radius: 1.5}
      - {center: [20.733, 29.464], radius: 1.5}
      - {center: [21.655, 28.388], radius: 1.5}
      - {center: [22.576, 27.312], radius: 1.5}
      - {center: [23.498, 26.236], radius: 1.5}
      - {center: [24.419, 25.16], radius: 1.5}
      - {center: [25.34, 24.084], radius: 1.5}
      - {center: [26.262, 23.008], radius: 1.5}
      - {center: [27.183, 21.932], radius: 1.5}
      - {center: [28.104, 20.856], radius: 1.5}
      - {center: [29.026, 19.779], radius: 1.5}
      - {center: [35.443, 24.585], radius: 2.5, velocity: [-0.26, 0.304]}
    oracle: {waypoints: [[37.823, 36.586], [36.875, 21.875], [35.875, 20.375], [30.625, 15.875], [28.375, 15.625], [14.333, 16.473]], planned_length: 39.7904, driven_length: 39.281, optimal_time: 13.0937, step_limit: 79, oracle_steps: 52, min_clearance: 2.0237, buffer: 1.0}
    metrics: {closest_obstacle: 2.0185, average_visibility: 6.4956, dispersion: 1.6522, characteristic_dimension: 9.0374, tortuosity: 1.2867, score: 0.3717}
  - name: cup_mover-medium-036
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[19.236, 10.774], [28.375, 19.125], [28.875, 20.875], [28.625, 30.625], [27.875, 32.625], [17.61, 43.557]], planned_length: 41.085, driven_length: 40.7368, optimal_time: 13.5789, step_limit: 82, oracle_steps: 43, min_clearance: 2.2793, buffer: 1.0}
    metrics: {closest_obstacle: 2.5037, average_visibility: 6.5389, dispersion: 1.8434, characteristic_dimension: 9.5104, tortuosity: 1.2517, score: 0.3446}
  - name: cup_mover-medium-037
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [41.321, 18.797], heading: -2.807}
    target: {center: [11.434, 23.798], radius: 2.0}
    obstacles:
      - {center: [24.385, 30.8], radius: 1.5}
      - {center: [25.618, 30.594], radius: 1.5}
      - {center: [26.851, 30.387], radius: 1.5}
      - {center: [28.084, 30.181], radius: 1.5}
      - {center: [21.58, 14.033], radius: 1.5}
      - {center: [22.813, 13.827], radius: 1.5}
      - {center: [24.046, 13.621], radius: 1.5}
      - {center: [25.279, 13.414], radius: 1.5}
      - {center: [23.152, 31.006], radius: 1.5}
      - {center: [22.919, 29.609], radius: 1.5}
      - {center: [22.685, 28.212], radius: 1.5}
      - {center: [22.451, 26.815], radius: 1.5}
      - {center: [22.217, 25.417], radius: 1.5}
      - {center: [21.983, 24.02], radius: 1.5}
      - {center: [21.75, 22.623], radius: 1.5}
      - {center: [21.516, 21.226], radius: 1.5}
      - {center: [21.282, 19.828], radius: 1.5}
      - {center: [21.048, 18.431], radius: 1.5}
      - {center: [20.815, 17.034], radius: 1.5}
      - {center: [20.581, 15.637], radius: 1.5}
      - {center: [20.347, 14.239], radius: 1.5}
      - {center: [31.096, 30.006], radius: 2.5, velocity: [-0.066, -0.395]}
    oracle: {waypoints: [[41.321, 18.797], [26.375, 9.375], [23.875, 9.375], [18.875, 10.375], [17.375, 11.375], [11.375, 21.875], [11.434, 23.798]], planned_length: 41.0871, driven_length: 40.5733, optimal_time: 13.5244, step_limit: 82, oracle_steps: 42, min_clearance: 2.3395, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.6367, dispersion: 1.3133, characteristic_dimension: 9.5215, tortuosity: 1.3559, score: 0.3407}
  - name: cup_mover-medium-038
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [37.799, 18.771], heading: 2.945}
    target: {center: [12.23, 35.757], radius: 2.0}
    obstacles:
      - {center: [25.62, 34.029], radius: 1.5}
      - {center: [26.823, 33.229], radius: 1.5}
      - {center: [28.026, 32.43], radius: 1.5}
      - {center: [29.229, 31.631], radius: 1.5}
      - {center: [30.432, 30.832], radius: 1.5}
      - {center: [31.635, 30.032], radius: 1.5}
      - {center: [32.839, 29.233], radius: 1.5}
      - {center: [34.042, 28.434], radius: 1.5}
      - {center: [35.245, 27.634], radius: 1.5}
      - {center: [20.086, 25.699], radius: 1.5}
      - {center: [21.289, 24.9], radius: 1.5}
      - {center: [22.492, 24.101], radius: 1.5}
      - {center: [23.696, 23.301], radius: 1.5}
      - {center: [24.899, 22.502], radius: 1.5}
      - {center: [26.102, 21.703], radius: 1.5}
      - {center: [27.305, 20.903], radius: 1.5}
      - {center: [28.508, 20.104], radius: 1.5}
      - {center: [29.711, 19.305], radius: 1.5}
      - {center: [24.417, 34.828], radius: 1.5}
      - {center: [23.626, 33.638], radius: 1.5}
      - {center: [22.836, 32.448], radius: 1.5}
      - {center: [22.045, 31.258], radius: 1.5}
      - {center: [21.255, 30.068], radius: 1.5}
      - {center: [20.464, 28.878], radius: 1.5}
      - {center: [19.674, 27.688], radius: 1.5}
      - {center: [18.883, 26.498], radius: 1.5}
      - {center: [38.763, 27.509], radius: 2.5, velocity: [-0.387, -0.583]}
    oracle: {waypoints: [[37.799, 18.771], [30.375, 15.125], [28.375, 15.375], [15.875, 23.625], [12.125, 30.625], [12.23, 35.757]], planned_length: 38.3379, driven_length: 38.2261, optimal_time: 12.742, step_limit: 77, oracle_steps: 40, min_clearance: 2.156, buffer: 1.0}
    metrics: {closest_obstacle: 2.5082, average_visibility: 6.3631, dispersion: 1.9613, characteristic_dimension: 9.5206, tortuosity: 1.2489, score: 0.3519}
  - name: cup_mover-medium-039
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [10.953, 28.277], heading: -0.848}
    target: {center: [39.349, 18.434], radius: 2.0}
    obstacles:
      - {center: [23.767, 14.858], radius: 1.5}
      - {center: [22.586, 15.267], radius: 1.5}
      - {center: [21.405, 15.677], radius: 1.5}
      - {center: [20.224, 16.086], radius: 1.5}
      - {center: [29.335, 30.92], radius: 1.5}
      - {center: [28.154, 31.33], radius: 1.5}
      - {center: [26.973, 31.739], radius: 1.5}
      - {center: [25.792, 32.148], radius: 1.5}
      - {center: [24.948, 14.448], radius: 1.5}
      - {center: [25.412, 15.787], radius: 1.5}
      - {center: [25.876, 17.126], radius: 1.5}
      - {center: [26.34, 18.464], radius: 1.5}
      - {center: [26.804, 19.803], radius: 1.5}
      - {center: [27.268, 21.141], radius: 1.5}
      - {center: [27.732, 22.48], radius: 1.5}
      - {center: [28.196, 23.818], radius: 1.5}
      - {center: [28.66, 25.157], radius: 1.5}
      - {center: [29.124, 26.495], radius: 1.5}
      - {center: [29.588, 27.834], radius: 1.5}
      - {center: [30.052, 29.172], radius: 1.5}
      - {center: [30.516, 30.511], radius: 1.5}
      - {center: [22.537, 31.919], radius: 2.5, velocity: [-0.131, -0.378]}
    oracle: {waypoints: [[10.953, 28.277], [16.875, 13.625], [18.375, 12.375], [24.375, 10.375], [25.875, 10.375], [27.375, 11.125], [39.349, 18.434]], planned_length: 41.2862, driven_length: 40.5507, optimal_time: 13.5169, step_limit: 82, oracle_steps: 42, min_clearance: 2.2399, buffer: 1.0}
    metrics: {closest_obstacle: 2.5285, average_visibility: 6.6375, dispersion: 1.3293, characteristic_dimension: 9.5324, tortuosity: 1.3738, score: 0.3418}
  - name: cup_mover-medium-040
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [9.732, 18.282], heading: 0.255}
    target: {center: [39.557, 32.237], radius: 2.0}
    obstacles:
      - {center: [29.437, 17.995], radius: 1.5}
      - {center: [28.305, 17.466], radius: 1.5}
      - {center: [27.172, 16.936], radius: 1.5}
      - {center: [26.04, 16.406], radius: 1.5}
      - {center: [22.233, 33.393], radius: 1.5}
      - {center: [21.1, 32.864], radius: 1.5}
      - {center: [19.968, 32.334], radius: 1.5}
      - {center: [18.836, 31.804], radius: 1.5}
      - {center: [30.569, 18.525], radius: 1.5}
      - {center: [29.969, 19.808], radius: 1.5}
      - {center: [29.368, 21.092], radius: 1.5}
      - {center: [28.768, 22.375], radius: 1.5}
      - {center: [28.168, 23.658], radius: 1.5}
      - {center: [27.567, 24.941], radius: 1.5}
      - {center: [26.967, 26.224], radius: 1.5}
      - {center: [26.367, 27.507], radius: 1.5}
      - {center: [25.766, 28.79], radius: 1.5}
      - {center: [25.166, 30.074], radius: 1.5}
      - {center: [24.565, 31.357], radius: 1.5}
      - {center: [23.965, 32.64], radius: 1.5}
      - {center: [23.365, 33.923], radius: 1.5}
      - {center: [16.472, 29.777], radius: 2.5, velocity: [0.17, -0.362]}
    oracle: {waypoints: [[9.732, 18.282], [15.375, 34.125], [17.125, 35.625], [22.875, 38.125], [25.375, 37.625], [39.557, 32.237]], planned_length: 43.1133, driven_length: 42.0063, optimal_time: 14.0021, step_limit: 85, oracle_steps: 47, min_clearance: 2.2297, buffer: 1.0}
    metrics: {closest_obstacle: 2.1108, average_visibility: 6.5353, dispersion: 1.5977, characteristic_dimension: 9.132, tortuosity: 1.3093, score: 0.3668}
  - name: cup_mover-medium-041
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[39.949, 17.424], [34.625, 28.375], [32.875, 29.625], [22.875, 31.875], [20.625, 31.375], [8.288, 25.132]], planned_length: 40.7087, driven_length: 40.4891, optimal_time: 13.4964, step_limit: 81, oracle_steps: 44, min_clearance: 2.1908, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5326, dispersion: 1.5976, characteristic_dimension: 9.5072, tortuosity: 1.2493, score: 0.3385}
  - name: cup_mover-medium-042
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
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
    oracle: {waypoints: [[35.817, 34.375], [35.375, 21.125], [34.375, 19.375], [26.625, 12.375], [24.125, 11.875], [12.483, 13.301]], planned_length: 39.9948, driven_length: 39.5367, optimal_time: 13.1789, step_limit: 80, oracle_steps: 58, min_clearance: 2.038, buffer: 1.0}
    metrics: {closest_obstacle: 2.026, average_visibility: 6.3874, dispersion: 1.8385, characteristic_dimension: 9.026, tortuosity: 1.272, score: 0.3775}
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
    oracle: {waypoints: [[36.791, 13.926], [24.625, 12.625], [23.125, 12.875], [15.125, 19.875], [12.625, 23.375], [12.589, 35.088]], planned_length: 40.4004, driven_length: 40.273, optimal_time: 13.4243, step_limit: 81, oracle_steps: 61, min_clearance: 2.0926, buffer: 1.0}
    metrics: {closest_obstacle: 2.0718, average_visibility: 6.4293, dispersion: 1.8037, characteristic_dimension: 9.1095, tortuosity: 1.2567, score: 0.3704}
  - name: cup_mover-medium-044
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[43.301, 20.63], [34.625, 12.125], [32.125, 11.625], [22.625, 12.625], [20.875, 13.625], [11.68, 23.603]], planned_length: 39.8356, driven_length: 38.923, optimal_time: 12.9743, step_limit: 78, oracle_steps: 58, min_clearance: 2.0977, buffer: 1.0}
    metrics: {closest_obstacle: 2.0597, average_visibility: 6.4091, dispersion: 1.9379, characteristic_dimension: 9.1097, tortuosity: 1.2543, score: 0.3744}
  - name: cup_mover-medium-045
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [28.007, 8.901], heading: 2.236}
    target: {center: [19.193, 40.569], radius: 2.0}
    obstacles:
      - {center: [30.063, 28.598], radius: 1.5}
      - {center: [30.398, 27.394], radius: 1.5}
      - {center: [30.733, 26.189], radius: 1.5}
      - {center: [31.068, 24.985], radius: 1.5}
      - {center: [13.685, 24.04], radius: 1.5}
      - {center: [14.021, 22.835], radius: 1.5}
      - {center: [14.356, 21.631], radius: 1.5}
      - {center: [14.691, 20.427], radius: 1.5}
      - {center: [29.728, 29.802], radius: 1.5}
      - {center: [28.363, 29.422], radius: 1.5}
      - {center: [26.998, 29.042], radius: 1.5}
      - {center: [25.633, 28.663], radius: 1.5}
      - {center: [24.269, 28.283], radius: 1.5}
      - {center: [22.904, 27.903], radius: 1.5}
      - {center: [21.539, 27.523], radius: 1.5}
      - {center: [20.174, 27.143], radius: 1.5}
      - {center: [18.809, 26.763], radius: 1.5}
      - {center: [17.445, 26.383], radius: 1.5}
      - {center: [16.08, 26.004], radius: 1.5}
      - {center: [14.715, 25.624], radius: 1.5}
      - {center: [13.35, 25.244], radius: 1.5}
      - {center: [31.364, 21.953], radius: 2.5, velocity: [-0.385, -0.107]}
    oracle: {waypoints: [[28.007, 8.901], [35.125, 24.125], [35.125, 26.125], [33.375, 31.875], [24.125, 40.625], [19.193, 40.569]], planned_length: 42.4814, driven_length: 42.1684, optimal_time: 14.0561, step_limit: 85, oracle_steps: 47, min_clearance: 2.3607, buffer: 1.0}
    metrics: {closest_obstacle: 2.2597, average_visibility: 6.5624, dispersion: 1.4854, characteristic_dimension: 9.2698, tortuosity: 1.2923, score: 0.3533}
  - name: cup_mover-medium-046
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[13.479, 15.706], [24.625, 13.375], [26.625, 13.625], [34.625, 20.375], [37.875, 24.375], [37.855, 36.15]], planned_length: 40.7988, driven_length: 40.3585, optimal_time: 13.4528, step_limit: 81, oracle_steps: 55, min_clearance: 2.0478, buffer: 1.0}
    metrics: {closest_obstacle: 2.0501, average_visibility: 6.4334, dispersion: 1.9152, characteristic_dimension: 9.0812, tortuosity: 1.2824, score: 0.3775}
  - name: cup_mover-medium-047
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 85
    start: {position: [9.951, 16.825], heading: 0.38}
    target: {center: [40.049, 32.35], radius: 2.0}
    obstacles:
      - {center: [30.217, 20.084], radius: 1.5}
      - {center: [28.884, 19.397], radius: 1.5}
      - {center: [27.551, 18.709], radius: 1.5}
      - {center: [26.218, 18.021], radius: 1.5}
      - {center: [24.885, 17.334], radius: 1.5}
      - {center: [23.552, 16.646], radius: 1.5}
      - {center: [24.257, 31.638], radius: 1.5}
      - {center: [22.924, 30.95], radius: 1.5}
      - {center: [21.591, 30.262], radius: 1.5}
      - {center: [20.258, 29.575], radius: 1.5}
      - {center: [18.925, 28.887], radius: 1.5}
      - {center: [17.592, 28.199], radius: 1.5}
      - {center: [31.55, 20.772], radius: 1.5}
      - {center: [30.888, 22.056], radius: 1.5}
      - {center: [30.226, 23.339], radius: 1.5}
      - {center: [29.564, 24.623], radius: 1.5}
      - {center: [28.901, 25.907], radius: 1.5}
      - {center: [28.239, 27.19], radius: 1.5}
      - {center: [27.577, 28.474], radius: 1.5}
      - {center: [26.915, 29.758], radius: 1.5}
      - {center: [26.253, 31.042], radius: 1.5}
      - {center: [25.59, 32.325], radius: 1.5}
      - {center: [21.22, 14.622], radius: 2.5, velocity: [-0.275, 0.533]}
    oracle: {waypoints: [[9.951, 16.825], [22.875, 12.625], [24.875, 12.625], [33.875, 17.375], [40.125, 24.125], [40.049, 32.35]], planned_length: 43.1904, driven_length: 42.1429, optimal_time: 14.0476, step_limit: 85, oracle_steps: 50, min_clearance: 2.0842, buffer: 1.0}
    metrics: {closest_obstacle: 1.9971, average_visibility: 6.4686, dispersion: 1.6552, characteristic_dimension: 9.0589, tortuosity: 1.2753, score: 0.3715}
  - name: cup_mover-medium-048
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [35.894, 11.926], heading: 2.436}
    target: {center: [14.98, 38.107], radius: 2.0}
    obstacles:
      - {center: [26.727, 29.547], radius: 1.5}
      - {center: [27.628, 28.418], radius: 1.5}
      - {center: [28.53, 27.289], radius: 1.5}
      - {center: [29.431, 26.161], radius: 1.5}
      - {center: [30.333, 25.032], radius: 1.5}
      - {center: [31.234, 23.904], radius: 1.5}
      - {center: [32.136, 22.775], radius: 1.5}
      - {center: [33.037, 21.647], radius: 1.5}
      - {center: [33.939, 20.518], radius: 1.5}
      - {center: [18.914, 23.305], radius: 1.5}
      - {center: [19.815, 22.177], radius: 1.5}
      - {center: [20.717, 21.048], radius: 1.5}
      - {center: [21.618, 19.919], radius: 1.5}
      - {center: [22.52, 18.791], radius: 1.5}
      - {center: [23.421, 17.662], radius: 1.5}
      - {center: [24.323, 16.534], radius: 1.5}
      - {center: [25.224, 15.405], radius: 1.5}
      - {center: [26.126, 14.277], radius: 1.5}
      - {center: [25.825, 30.675], radius: 1.5}
      - {center: [24.709, 29.783], radius: 1.5}
      - {center: [23.593, 28.892], radius: 1.5}
      - {center: [22.477, 28.0], radius: 1.5}
      - {center: [21.361, 27.109], radius: 1.5}
      - {center: [20.244, 26.217], radius: 1.5}
      - {center: [19.128, 25.325], radius: 1.5}
      - {center: [18.012, 24.434], radius: 1.5}
      - {center: [37.956, 19.887], radius: 2.5, velocity: [-0.547, -0.437]}
    oracle: {waypoints: [[35.894, 11.926], [38.125, 20.625], [37.375, 22.875], [28.625, 33.625], [21.875, 38.125], [14.98, 38.107]], planned_length: 40.2207, driven_length: 39.4177, optimal_time: 13.1392, step_limit: 79, oracle_steps: 60, min_clearance: 2.0421, buffer: 1.0}
    metrics: {closest_obstacle: 1.9858, average_visibility: 6.3292, dispersion: 1.9136, characteristic_dimension: 8.9902, tortuosity: 1.2003, score: 0.3738}
  - name: cup_mover-medium-049
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 84
    start: {position: [34.18, 38.485], heading: -1.824}
    target: {center: [14.184, 11.515], radius: 2.0}
    obstacles:
      - {center: [15.127, 27.925], radius: 1.5}
      - {center: [15.871, 28.929], radius: 1.5}
      - {center: [16.616, 29.933], radius: 1.5}
      - {center: [17.36, 30.937], radius: 1.5}
      - {center: [28.783, 17.8], radius: 1.5}
      - {center: [29.527, 18.804], radius: 1.5}
      - {center: [30.272, 19.808], radius: 1.5}
      - {center: [31.016, 20.812], radius: 1.5}
      - {center: [14.382, 26.921], radius: 1.5}
      - {center: [15.52, 26.077], radius: 1.5}
      - {center: [16.658, 25.233], radius: 1.5}
      - {center: [17.796, 24.389], radius: 1.5}
      - {center: [18.934, 23.546], radius: 1.5}
      - {center: [20.072, 22.702], radius: 1.5}
      - {center: [21.21, 21.858], radius: 1.5}
      - {center: [22.348, 21.014], radius: 1.5}
      - {center: [23.486, 20.171], radius: 1.5}
      - {center: [24.624, 19.327], radius: 1.5}
      - {center: [25.762, 18.483], radius: 1.5}
      - {center: [26.9, 17.64], radius: 1.5}
      - {center: [28.038, 16.796], radius: 1.5}
      - {center: [34.264, 22.139], radius: 2.5, velocity: [-0.321, 0.238]}
    oracle: {waypoints: [[34.18, 38.485], [35.125, 19.875], [33.625, 17.375], [30.625, 13.625], [26.875, 11.625], [14.184, 11.515]], planned_length: 43.2933, driven_length: 41.9794, optimal_time: 13.9931, step_limit: 84, oracle_steps: 54, min_clearance: 2.004, buffer: 1.0}
    metrics: {closest_obstacle: 1.9621, average_visibility: 6.5489, dispersion: 1.44, characteristic_dimension: 8.9697, tortuosity: 1.2895, score: 0.3684}
