layouts:
  - name: head_on-hard-000
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [43.773, 23.622], heading: 2.49}
    target: {center: [17.326, 38.283], radius: 2.0}
    obstacles:
      - {center: [33.019, 33.809], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [29.649, 37.028], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [25.48, 38.136], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [28.656, 25.938], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [25.286, 29.157], radius: 2.0, velocity: [0.875, -0.485]}
      - {center: [21.117, 30.265], radius: 2.0, velocity: [0.875, -0.485]}
    oracle: {waypoints: [[43.773, 23.622], [17.326, 38.283]], planned_length: 30.2389, driven_length: 28.7059, optimal_time: 9.5686, step_limit: 58, oracle_steps: 48, min_clearance: 1.665, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7119, average_visibility: 6.5712, dispersion: 1.5574, characteristic_dimension: 4.9839, tortuosity: 1.0, trap_depth: 0.0, score: 0.3395}
  - name: head_on-hard-001
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [18.044, 43.973], heading: -1.611}
    target: {center: [31.528, 15.091], radius: 2.0}
    obstacles:
      - {center: [19.809, 28.924], radius: 2.0, velocity: [-0.423, 0.906]}
      - {center: [22.159, 24.806], radius: 2.0, velocity: [-0.423, 0.906]}
      - {center: [24.359, 18.503], radius: 2.0, velocity: [-0.423, 0.906]}
      - {center: [27.964, 32.732], radius: 2.0, velocity: [-0.423, 0.906]}
      - {center: [30.314, 28.614], radius: 2.0, velocity: [-0.423, 0.906]}
      - {center: [32.514, 22.311], radius: 2.0, velocity: [-0.423, 0.906]}
    oracle: {waypoints: [[18.044, 43.973], [31.528, 15.091]], planned_length: 31.8746, driven_length: 30.064, optimal_time: 10.0213, step_limit: 61, oracle_steps: 41, min_clearance: 1.9291, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9592, average_visibility: 6.5762, dispersion: 2.2326, characteristic_dimension: 5.0631, tortuosity: 1.0, trap_depth: 0.0, score: 0.3448}
  - name: head_on-hard-002
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [20.265, 41.207], heading: -1.611}
    target: {center: [23.837, 7.038], radius: 2.0}
    obstacles:
      - {center: [17.565, 24.465], radius: 2.0, velocity: [-0.104, 0.995]}
      - {center: [18.828, 20.544], radius: 2.0, velocity: [-0.104, 0.995]}
      - {center: [18.988, 15.211], radius: 2.0, velocity: [-0.104, 0.995]}
      - {center: [26.517, 25.401], radius: 2.0, velocity: [-0.104, 0.995]}
      - {center: [27.78, 21.479], radius: 2.0, velocity: [-0.104, 0.995]}
      - {center: [27.939, 16.147], radius: 2.0, velocity: [-0.104, 0.995]}
    oracle: {waypoints: [[20.265, 41.207], [23.837, 7.038]], planned_length: 34.3552, driven_length: 33.3881, optimal_time: 11.1294, step_limit: 67, oracle_steps: 44, min_clearance: 1.5747, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5825, average_visibility: 6.5562, dispersion: 1.741, characteristic_dimension: 5.0625, tortuosity: 1.0, trap_depth: 0.0, score: 0.3464}
  - name: head_on-hard-003
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [16.925, 23.641], heading: -0.139}
    target: {center: [44.975, 6.739], radius: 2.0}
    obstacles:
      - {center: [26.519, 13.706], radius: 2.0, velocity: [-0.857, 0.516]}
      - {center: [32.868, 8.359], radius: 2.0, velocity: [-0.857, 0.516]}
      - {center: [35.968, 7.899], radius: 2.0, velocity: [-0.857, 0.516]}
      - {center: [31.164, 21.415], radius: 2.0, velocity: [-0.857, 0.516]}
      - {center: [37.513, 16.068], radius: 2.0, velocity: [-0.857, 0.516]}
      - {center: [40.613, 15.607], radius: 2.0, velocity: [-0.857, 0.516]}
    oracle: {waypoints: [[16.925, 23.641], [44.975, 6.739]], planned_length: 32.7487, driven_length: 31.0681, optimal_time: 10.356, step_limit: 63, oracle_steps: 52, min_clearance: 1.5755, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5771, average_visibility: 6.5895, dispersion: 1.8788, characteristic_dimension: 4.4865, tortuosity: 1.0, trap_depth: 0.0, score: 0.3574}
  - name: head_on-hard-004
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [44.56, 41.148], heading: 2.847}
    target: {center: [8.885, 37.476], radius: 2.0}
    obstacles:
      - {center: [30.82, 44.537], radius: 2.0, velocity: [0.995, 0.102]}
      - {center: [21.955, 42.917], radius: 2.0, velocity: [0.995, 0.102]}
      - {center: [15.724, 42.343], radius: 2.0, velocity: [0.995, 0.102]}
      - {center: [31.742, 35.585], radius: 2.0, velocity: [0.995, 0.102]}
      - {center: [22.877, 33.965], radius: 2.0, velocity: [0.995, 0.102]}
      - {center: [16.645, 33.39], radius: 2.0, velocity: [0.995, 0.102]}
    oracle: {waypoints: [[44.56, 41.148], [8.885, 37.476]], planned_length: 35.8635, driven_length: 34.4995, optimal_time: 11.4998, step_limit: 69, oracle_steps: 38, min_clearance: 1.8732, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0868, average_visibility: 6.4986, dispersion: 3.0759, characteristic_dimension: 5.1131, tortuosity: 1.0, trap_depth: 0.0, score: 0.3596}
  - name: head_on-hard-005
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [43.668, 42.881], heading: -2.594}
    target: {center: [9.4, 35.254], radius: 2.0}
    obstacles:
      - {center: [26.648, 43.344], radius: 2.0, velocity: [0.976, 0.217]}
      - {center: [20.837, 43.181], radius: 2.0, velocity: [0.976, 0.217]}
      - {center: [17.865, 41.483], radius: 2.0, velocity: [0.976, 0.217]}
      - {center: [28.604, 34.559], radius: 2.0, velocity: [0.976, 0.217]}
      - {center: [22.792, 34.396], radius: 2.0, velocity: [0.976, 0.217]}
      - {center: [19.82, 32.698], radius: 2.0, velocity: [0.976, 0.217]}
    oracle: {waypoints: [[43.668, 42.881], [9.4, 35.254]], planned_length: 35.1065, driven_length: 34.2209, optimal_time: 11.407, step_limit: 69, oracle_steps: 44, min_clearance: 1.7527, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.759, average_visibility: 6.5843, dispersion: 1.7465, characteristic_dimension: 4.8273, tortuosity: 1.0, trap_depth: 0.0, score: 0.3441}
  - name: head_on-hard-006
    dim: 2
    family: head_on
    tier: hard
    step_limit: 70
    start: {position: [42.635, 26.983], heading: 2.985}
    target: {center: [7.079, 21.683], radius: 2.0}
    obstacles:
      - {center: [28.753, 28.91], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [20.955, 28.905], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [12.521, 26.789], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [30.08, 20.008], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [22.282, 20.004], radius: 2.0, velocity: [0.989, 0.147]}
      - {center: [13.848, 17.888], radius: 2.0, velocity: [0.989, 0.147]}
    oracle: {waypoints: [[42.635, 26.983], [7.079, 21.683]], planned_length: 35.9488, driven_length: 34.9941, optimal_time: 11.6647, step_limit: 70, oracle_steps: 52, min_clearance: 1.8749, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9211, average_visibility: 6.5524, dispersion: 2.6621, characteristic_dimension: 5.1288, tortuosity: 1.0, trap_depth: 0.0, score: 0.3544}
  - name: head_on-hard-007
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [10.774, 43.796], heading: -0.365}
    target: {center: [43.881, 43.906], radius: 2.0}
    obstacles:
      - {center: [25.977, 39.525], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [31.995, 38.384], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [35.815, 38.544], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [25.947, 48.0], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [31.966, 47.384], radius: 2.0, velocity: [-1.0, -0.003]}
      - {center: [35.785, 47.544], radius: 2.0, velocity: [-1.0, -0.003]}
    oracle: {waypoints: [[10.774, 43.796], [43.881, 43.906]], planned_length: 33.1072, driven_length: 31.3393, optimal_time: 10.4464, step_limit: 63, oracle_steps: 46, min_clearance: 1.5023, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5298, average_visibility: 6.494, dispersion: 3.0448, characteristic_dimension: 5.0308, tortuosity: 1.0, trap_depth: 0.0, score: 0.3771}
  - name: head_on-hard-008
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [11.419, 34.654], heading: -0.095}
    target: {center: [42.083, 40.94], radius: 2.0}
    obstacles:
      - {center: [24.873, 32.983], radius: 2.0, velocity: [-0.98, -0.201]}
      - {center: [30.509, 34.748], radius: 2.0, velocity: [-0.98, -0.201]}
      - {center: [35.717, 35.964], radius: 2.0, velocity: [-0.98, -0.201]}
      - {center: [23.065, 41.8], radius: 2.0, velocity: [-0.98, -0.201]}
      - {center: [28.702, 43.565], radius: 2.0, velocity: [-0.98, -0.201]}
      - {center: [33.909, 44.78], radius: 2.0, velocity: [-0.98, -0.201]}
    oracle: {waypoints: [[11.419, 34.654], [16.5, 36.25], [39.875, 40.875], [42.083, 40.94]], planned_length: 31.3629, driven_length: 30.5215, optimal_time: 10.1738, step_limit: 62, oracle_steps: 34, min_clearance: 1.6994, buffer: 0.5, swept: true}
    metrics: {closest_obstacle: 2.0773, average_visibility: 6.4271, dispersion: 2.7874, characteristic_dimension: 5.2236, tortuosity: 1.002, trap_depth: 0.0, score: 0.3542}
  - name: head_on-hard-009
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [30.344, 20.258], heading: 2.64}
    target: {center: [5.225, 39.884], radius: 2.0}
    obstacles:
      - {center: [22.222, 33.056], radius: 2.0, velocity: [0.788, -0.616]}
      - {center: [18.613, 36.155], radius: 2.0, velocity: [0.788, -0.616]}
      - {center: [12.608, 39.778], radius: 2.0, velocity: [0.788, -0.616]}
      - {center: [16.681, 25.964], radius: 2.0, velocity: [0.788, -0.616]}
      - {center: [13.072, 29.063], radius: 2.0, velocity: [0.788, -0.616]}
      - {center: [7.067, 32.686], radius: 2.0, velocity: [0.788, -0.616]}
    oracle: {waypoints: [[30.344, 20.258], [5.225, 39.884]], planned_length: 31.877, driven_length: 30.7921, optimal_time: 10.264, step_limit: 62, oracle_steps: 50, min_clearance: 1.6565, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7112, average_visibility: 6.5368, dispersion: 2.5426, characteristic_dimension: 5.0866, tortuosity: 1.0, trap_depth: 0.0, score: 0.3593}
  - name: head_on-hard-010
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [7.812, 34.563], heading: 0.005}
    target: {center: [40.381, 25.483], radius: 2.0}
    obstacles:
      - {center: [19.905, 27.024], radius: 2.0, velocity: [-0.963, 0.269]}
      - {center: [27.311, 24.555], radius: 2.0, velocity: [-0.963, 0.269]}
      - {center: [33.011, 23.328], radius: 2.0, velocity: [-0.963, 0.269]}
      - {center: [22.322, 35.693], radius: 2.0, velocity: [-0.963, 0.269]}
      - {center: [29.728, 33.224], radius: 2.0, velocity: [-0.963, 0.269]}
      - {center: [35.428, 31.997], radius: 2.0, velocity: [-0.963, 0.269]}
    oracle: {waypoints: [[7.812, 34.563], [40.381, 25.483]], planned_length: 33.811, driven_length: 32.1005, optimal_time: 10.7002, step_limit: 65, oracle_steps: 36, min_clearance: 1.7577, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0214, average_visibility: 6.4649, dispersion: 2.9781, characteristic_dimension: 5.0844, tortuosity: 1.0, trap_depth: 0.0, score: 0.3607}
  - name: head_on-hard-011
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [21.655, 37.646], heading: -2.401}
    target: {center: [11.976, 8.232], radius: 2.0}
    obstacles:
      - {center: [12.218, 24.168], radius: 2.0, velocity: [0.313, 0.95]}
      - {center: [12.259, 20.82], radius: 2.0, velocity: [0.313, 0.95]}
      - {center: [9.806, 17.23], radius: 2.0, velocity: [0.313, 0.95]}
      - {center: [20.767, 21.355], radius: 2.0, velocity: [0.313, 0.95]}
      - {center: [20.808, 18.007], radius: 2.0, velocity: [0.313, 0.95]}
      - {center: [18.355, 14.417], radius: 2.0, velocity: [0.313, 0.95]}
    oracle: {waypoints: [[21.655, 37.646], [11.976, 8.232]], planned_length: 30.9656, driven_length: 29.3132, optimal_time: 9.7711, step_limit: 59, oracle_steps: 41, min_clearance: 1.6763, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6664, average_visibility: 6.5307, dispersion: 1.552, characteristic_dimension: 4.5456, tortuosity: 1.0, trap_depth: 0.0, score: 0.3484}
  - name: head_on-hard-012
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [5.271, 19.7], heading: 0.553}
    target: {center: [30.322, 41.457], radius: 2.0}
    obstacles:
      - {center: [19.051, 25.585], radius: 2.0, velocity: [-0.755, -0.656]}
      - {center: [23.119, 29.268], radius: 2.0, velocity: [-0.755, -0.656]}
      - {center: [28.331, 33.79], radius: 2.0, velocity: [-0.755, -0.656]}
      - {center: [13.15, 32.38], radius: 2.0, velocity: [-0.755, -0.656]}
      - {center: [17.218, 36.063], radius: 2.0, velocity: [-0.755, -0.656]}
      - {center: [22.429, 40.585], radius: 2.0, velocity: [-0.755, -0.656]}
    oracle: {waypoints: [[5.271, 19.7], [30.322, 41.457]], planned_length: 33.1801, driven_length: 31.4737, optimal_time: 10.4912, step_limit: 63, oracle_steps: 32, min_clearance: 2.2203, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.406, average_visibility: 6.4196, dispersion: 3.2836, characteristic_dimension: 5.028, tortuosity: 1.0, trap_depth: 0.0, score: 0.3574}
  - name: head_on-hard-013
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [31.122, 42.072], heading: -1.167}
    target: {center: [35.808, 12.104], radius: 2.0}
    obstacles:
      - {center: [29.558, 27.727], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [30.665, 21.871], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [29.696, 19.313], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [38.45, 29.117], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [39.557, 23.261], radius: 2.0, velocity: [-0.155, 0.988]}
      - {center: [38.588, 20.703], radius: 2.0, velocity: [-0.155, 0.988]}
    oracle: {waypoints: [[31.122, 42.072], [35.808, 12.104]], planned_length: 30.3322, driven_length: 28.7615, optimal_time: 9.5872, step_limit: 58, oracle_steps: 44, min_clearance: 1.578, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5828, average_visibility: 6.5919, dispersion: 1.7724, characteristic_dimension: 4.1016, tortuosity: 1.0, trap_depth: 0.0, score: 0.3608}
  - name: head_on-hard-014
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [23.677, 37.991], heading: -2.338}
    target: {center: [6.903, 8.575], radius: 2.0}
    obstacles:
      - {center: [12.919, 28.267], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [8.187, 21.507], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [6.056, 16.168], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [20.738, 23.808], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [16.006, 17.048], radius: 2.0, velocity: [0.495, 0.869]}
      - {center: [13.874, 11.71], radius: 2.0, velocity: [0.495, 0.869]}
    oracle: {waypoints: [[23.677, 37.991], [6.903, 8.575]], planned_length: 33.8625, driven_length: 32.5566, optimal_time: 10.8522, step_limit: 66, oracle_steps: 43, min_clearance: 1.6912, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7056, average_visibility: 6.5373, dispersion: 2.5693, characteristic_dimension: 5.0947, tortuosity: 1.0, trap_depth: 0.0, score: 0.3599}
  - name: head_on-hard-015
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [22.223, 12.797], heading: 1.615}
    target: {center: [6.73, 43.267], radius: 2.0}
    obstacles:
      - {center: [18.363, 28.507], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [16.79, 34.444], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [15.52, 36.816], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [10.341, 24.428], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [8.768, 30.364], radius: 2.0, velocity: [0.453, -0.891]}
      - {center: [7.497, 32.737], radius: 2.0, velocity: [0.453, -0.891]}
    oracle: {waypoints: [[22.223, 12.797], [6.73, 43.267]], planned_length: 34.1827, driven_length: 32.869, optimal_time: 10.9563, step_limit: 66, oracle_steps: 45, min_clearance: 1.6768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6794, average_visibility: 6.5104, dispersion: 2.0725, characteristic_dimension: 5.0348, tortuosity: 1.0, trap_depth: 0.0, score: 0.3519}
  - name: head_on-hard-016
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [25.652, 14.718], heading: 0.712}
    target: {center: [44.625, 38.351], radius: 2.0}
    obstacles:
      - {center: [37.132, 21.841], radius: 2.0, velocity: [-0.626, -0.78]}
      - {center: [41.285, 26.581], radius: 2.0, velocity: [-0.626, -0.78]}
      - {center: [43.118, 28.419], radius: 2.0, velocity: [-0.626, -0.78]}
      - {center: [30.114, 27.475], radius: 2.0, velocity: [-0.626, -0.78]}
      - {center: [34.267, 32.216], radius: 2.0, velocity: [-0.626, -0.78]}
      - {center: [36.1, 34.053], radius: 2.0, velocity: [-0.626, -0.78]}
    oracle: {waypoints: [[25.652, 14.718], [44.625, 38.351]], planned_length: 30.3067, driven_length: 28.5975, optimal_time: 9.5325, step_limit: 58, oracle_steps: 38, min_clearance: 1.9482, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9559, average_visibility: 6.5731, dispersion: 2.1626, characteristic_dimension: 5.0679, tortuosity: 1.0, trap_depth: 0.0, score: 0.3434}
  - name: head_on-hard-017
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [38.018, 34.403], heading: 3.131}
    target: {center: [9.795, 20.138], radius: 2.0}
    obstacles:
      - {center: [24.803, 31.994], radius: 2.0, velocity: [0.892, 0.451]}
      - {center: [19.802, 29.588], radius: 2.0, velocity: [0.892, 0.451]}
      - {center: [15.118, 28.403], radius: 2.0, velocity: [0.892, 0.451]}
      - {center: [28.863, 23.962], radius: 2.0, velocity: [0.892, 0.451]}
      - {center: [23.862, 21.556], radius: 2.0, velocity: [0.892, 0.451]}
      - {center: [19.178, 20.371], radius: 2.0, velocity: [0.892, 0.451]}
    oracle: {waypoints: [[38.018, 34.403], [9.795, 20.138]], planned_length: 31.6232, driven_length: 30.1136, optimal_time: 10.0379, step_limit: 61, oracle_steps: 48, min_clearance: 1.7747, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8154, average_visibility: 6.5408, dispersion: 1.8906, characteristic_dimension: 5.0374, tortuosity: 1.0, trap_depth: 0.0, score: 0.3432}
  - name: head_on-hard-018
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [37.083, 15.246], heading: -3.096}
    target: {center: [5.35, 20.253], radius: 2.0}
    obstacles:
      - {center: [24.52, 21.584], radius: 2.0, velocity: [0.988, -0.156]}
      - {center: [19.284, 22.777], radius: 2.0, velocity: [0.988, -0.156]}
      - {center: [13.936, 23.248], radius: 2.0, velocity: [0.988, -0.156]}
      - {center: [23.117, 12.694], radius: 2.0, velocity: [0.988, -0.156]}
      - {center: [17.881, 13.887], radius: 2.0, velocity: [0.988, -0.156]}
      - {center: [12.533, 14.358], radius: 2.0, velocity: [0.988, -0.156]}
    oracle: {waypoints: [[37.083, 15.246], [5.35, 20.253]], planned_length: 32.1256, driven_length: 30.4499, optimal_time: 10.15, step_limit: 61, oracle_steps: 31, min_clearance: 2.0974, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3058, average_visibility: 6.3864, dispersion: 2.8154, characteristic_dimension: 5.1445, tortuosity: 1.0, trap_depth: 0.0, score: 0.3497}
  - name: head_on-hard-019
    dim: 2
    family: head_on
    tier: hard
    step_limit: 58
    start: {position: [5.397, 18.531], heading: -0.003}
    target: {center: [35.259, 12.471], radius: 2.0}
    obstacles:
      - {center: [17.061, 11.332], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [24.134, 10.957], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [27.83, 9.357], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [18.851, 20.152], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [25.924, 19.777], radius: 2.0, velocity: [-0.98, 0.199]}
      - {center: [29.62, 18.177], radius: 2.0, velocity: [-0.98, 0.199]}
    oracle: {waypoints: [[5.397, 18.531], [35.259, 12.471]], planned_length: 30.4707, driven_length: 28.927, optimal_time: 9.6423, step_limit: 58, oracle_steps: 44, min_clearance: 1.694, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6971, average_visibility: 6.5101, dispersion: 2.2276, characteristic_dimension: 5.2236, tortuosity: 1.0, trap_depth: 0.0, score: 0.3517}
  - name: head_on-hard-020
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [36.189, 41.107], heading: -2.769}
    target: {center: [8.758, 20.321], radius: 2.0}
    obstacles:
      - {center: [22.567, 36.778], radius: 2.0, velocity: [0.797, 0.604]}
      - {center: [17.224, 33.386], radius: 2.0, velocity: [0.797, 0.604]}
      - {center: [11.376, 27.906], radius: 2.0, velocity: [0.797, 0.604]}
      - {center: [28.003, 29.605], radius: 2.0, velocity: [0.797, 0.604]}
      - {center: [22.66, 26.213], radius: 2.0, velocity: [0.797, 0.604]}
      - {center: [16.812, 20.733], radius: 2.0, velocity: [0.797, 0.604]}
    oracle: {waypoints: [[36.189, 41.107], [8.758, 20.321]], planned_length: 34.4168, driven_length: 33.125, optimal_time: 11.0417, step_limit: 67, oracle_steps: 44, min_clearance: 1.6662, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7117, average_visibility: 6.5684, dispersion: 2.705, characteristic_dimension: 5.11, tortuosity: 1.0, trap_depth: 0.0, score: 0.3616}
  - name: head_on-hard-021
    dim: 2
    family: head_on
    tier: hard
    step_limit: 61
    start: {position: [32.938, 14.273], heading: 2.461}
    target: {center: [8.686, 34.996], radius: 2.0}
    obstacles:
      - {center: [24.287, 28.554], radius: 2.0, velocity: [0.76, -0.65]}
      - {center: [20.889, 30.063], radius: 2.0, velocity: [0.76, -0.65]}
      - {center: [18.355, 32.899], radius: 2.0, velocity: [0.76, -0.65]}
      - {center: [18.44, 21.712], radius: 2.0, velocity: [0.76, -0.65]}
      - {center: [15.043, 23.221], radius: 2.0, velocity: [0.76, -0.65]}
      - {center: [12.508, 26.057], radius: 2.0, velocity: [0.76, -0.65]}
    oracle: {waypoints: [[32.938, 14.273], [8.686, 34.996]], planned_length: 31.8999, driven_length: 30.4683, optimal_time: 10.1561, step_limit: 61, oracle_steps: 42, min_clearance: 1.7594, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7688, average_visibility: 6.4721, dispersion: 1.5194, characteristic_dimension: 4.8217, tortuosity: 1.0, trap_depth: 0.0, score: 0.3418}
  - name: head_on-hard-022
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [26.042, 7.475], heading: 1.088}
    target: {center: [44.337, 33.978], radius: 2.0}
    obstacles:
      - {center: [37.842, 15.175], radius: 2.0, velocity: [-0.568, -0.823]}
      - {center: [39.92, 21.074], radius: 2.0, velocity: [-0.568, -0.823]}
      - {center: [44.08, 24.866], radius: 2.0, velocity: [-0.568, -0.823]}
      - {center: [30.436, 20.288], radius: 2.0, velocity: [-0.568, -0.823]}
      - {center: [32.514, 26.187], radius: 2.0, velocity: [-0.568, -0.823]}
      - {center: [36.674, 29.979], radius: 2.0, velocity: [-0.568, -0.823]}
    oracle: {waypoints: [[26.042, 7.475], [44.337, 33.978]], planned_length: 32.2043, driven_length: 30.7256, optimal_time: 10.2419, step_limit: 62, oracle_steps: 44, min_clearance: 1.6597, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6676, average_visibility: 6.4498, dispersion: 2.7077, characteristic_dimension: 5.1971, tortuosity: 1.0, trap_depth: 0.0, score: 0.3645}
  - name: head_on-hard-023
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [5.029, 6.918], heading: 0.287}
    target: {center: [35.374, 21.36], radius: 2.0}
    obstacles:
      - {center: [19.001, 8.333], radius: 2.0, velocity: [-0.903, -0.43]}
      - {center: [25.0, 12.17], radius: 2.0, velocity: [-0.903, -0.43]}
      - {center: [29.719, 13.514], radius: 2.0, velocity: [-0.903, -0.43]}
      - {center: [15.134, 16.46], radius: 2.0, velocity: [-0.903, -0.43]}
      - {center: [21.133, 20.297], radius: 2.0, velocity: [-0.903, -0.43]}
      - {center: [25.851, 21.641], radius: 2.0, velocity: [-0.903, -0.43]}
    oracle: {waypoints: [[5.029, 6.918], [35.374, 21.36]], planned_length: 33.6064, driven_length: 31.6773, optimal_time: 10.5591, step_limit: 64, oracle_steps: 42, min_clearance: 1.852, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.843, average_visibility: 6.5462, dispersion: 2.3235, characteristic_dimension: 5.0162, tortuosity: 1.0, trap_depth: 0.0, score: 0.3516}
  - name: head_on-hard-024
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [40.429, 41.998], heading: -1.712}
    target: {center: [34.082, 6.954], radius: 2.0}
    obstacles:
      - {center: [34.333, 28.234], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [31.903, 23.795], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [30.565, 14.207], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [43.189, 26.63], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [40.759, 22.191], radius: 2.0, velocity: [0.178, 0.984]}
      - {center: [39.421, 12.603], radius: 2.0, velocity: [0.178, 0.984]}
    oracle: {waypoints: [[40.429, 41.998], [34.082, 6.954]], planned_length: 35.6141, driven_length: 34.3865, optimal_time: 11.4622, step_limit: 69, oracle_steps: 46, min_clearance: 1.5549, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5506, average_visibility: 6.4821, dispersion: 2.4861, characteristic_dimension: 4.8268, tortuosity: 1.0, trap_depth: 0.0, score: 0.3682}
  - name: head_on-hard-025
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [41.025, 5.35], heading: 2.353}
    target: {center: [15.214, 25.971], radius: 2.0}
    obstacles:
      - {center: [31.133, 18.521], radius: 2.0, velocity: [0.781, -0.624]}
      - {center: [26.887, 22.034], radius: 2.0, velocity: [0.781, -0.624]}
      - {center: [22.633, 25.422], radius: 2.0, velocity: [0.781, -0.624]}
      - {center: [25.515, 11.489], radius: 2.0, velocity: [0.781, -0.624]}
      - {center: [21.269, 15.002], radius: 2.0, velocity: [0.781, -0.624]}
      - {center: [17.016, 18.391], radius: 2.0, velocity: [0.781, -0.624]}
    oracle: {waypoints: [[41.025, 5.35], [15.214, 25.971]], planned_length: 33.0368, driven_length: 31.8846, optimal_time: 10.6282, step_limit: 64, oracle_steps: 37, min_clearance: 2.1561, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1156, average_visibility: 6.4175, dispersion: 2.8358, characteristic_dimension: 5.0719, tortuosity: 1.0, trap_depth: 0.0, score: 0.3562}
  - name: head_on-hard-026
    dim: 2
    family: head_on
    tier: hard
    step_limit: 126
    start: {position: [9.834, 26.642], heading: 1.035}
    target: {center: [40.442, 44.58], radius: 2.0}
    obstacles:
      - {center: [26.689, 30.563], radius: 2.0, velocity: [-0.863, -0.506]}
      - {center: [29.764, 31.964], radius: 2.0, velocity: [-0.863, -0.506]}
      - {center: [37.32, 36.392], radius: 2.0, velocity: [-0.863, -0.506]}
      - {center: [22.139, 38.328], radius: 2.0, velocity: [-0.863, -0.506]}
      - {center: [25.214, 39.729], radius: 2.0, velocity: [-0.863, -0.506]}
      - {center: [32.77, 44.157], radius: 2.0, velocity: [-0.863, -0.506]}
    oracle: {waypoints: [[9.834, 26.642], [6.375, 24.25], [5.625, 21.875], [5.875, 19.875], [6.875, 18.0], [8.5, 16.625], [10.875, 15.875], [13.0, 16.25], [19.375, 19.5], [41.0, 32.25], [42.5, 34.5], [42.875, 36.375], [42.5, 38.25], [40.442, 44.58]], planned_length: 63.0579, driven_length: 62.9397, optimal_time: 20.9799, step_limit: 126, oracle_steps: 77, min_clearance: 3.3509, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3562, average_visibility: 6.8952, dispersion: 0.937, characteristic_dimension: 10.3666, tortuosity: 1.7774, trap_depth: 0.0, score: 0.2604}
  - name: head_on-hard-027
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [13.755, 7.012], heading: 1.398}
    target: {center: [19.742, 42.412], radius: 2.0}
    obstacles:
      - {center: [20.866, 22.533], radius: 2.0, velocity: [-0.167, -0.986]}
      - {center: [22.056, 28.107], radius: 2.0, velocity: [-0.167, -0.986]}
      - {center: [22.723, 34.995], radius: 2.0, velocity: [-0.167, -0.986]}
      - {center: [11.992, 24.033], radius: 2.0, velocity: [-0.167, -0.986]}
      - {center: [13.182, 29.608], radius: 2.0, velocity: [-0.167, -0.986]}
      - {center: [13.848, 36.496], radius: 2.0, velocity: [-0.167, -0.986]}
    oracle: {waypoints: [[13.755, 7.012], [19.742, 42.412]], planned_length: 35.9027, driven_length: 34.4954, optimal_time: 11.4985, step_limit: 69, oracle_steps: 35, min_clearance: 2.169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1752, average_visibility: 6.4632, dispersion: 3.0345, characteristic_dimension: 5.1665, tortuosity: 1.0, trap_depth: 0.0, score: 0.356}
  - name: head_on-hard-028
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [8.046, 23.792], heading: 0.362}
    target: {center: [32.624, 44.905], radius: 2.0}
    obstacles:
      - {center: [21.836, 28.814], radius: 2.0, velocity: [-0.759, -0.652]}
      - {center: [25.262, 33.729], radius: 2.0, velocity: [-0.759, -0.652]}
      - {center: [29.41, 37.169], radius: 2.0, velocity: [-0.759, -0.652]}
      - {center: [15.971, 35.641], radius: 2.0, velocity: [-0.759, -0.652]}
      - {center: [19.397, 40.556], radius: 2.0, velocity: [-0.759, -0.652]}
      - {center: [23.546, 43.996], radius: 2.0, velocity: [-0.759, -0.652]}
    oracle: {waypoints: [[8.046, 23.792], [32.624, 44.905]], planned_length: 32.4012, driven_length: 30.5571, optimal_time: 10.1857, step_limit: 62, oracle_steps: 45, min_clearance: 1.6837, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.693, average_visibility: 6.5584, dispersion: 2.2901, characteristic_dimension: 5.0323, tortuosity: 1.0, trap_depth: 0.0, score: 0.3549}
  - name: head_on-hard-029
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [8.279, 27.63], heading: 0.974}
    target: {center: [36.854, 43.146], radius: 2.0}
    obstacles:
      - {center: [23.999, 30.619], radius: 2.0, velocity: [-0.879, -0.477]}
      - {center: [26.995, 32.951], radius: 2.0, velocity: [-0.879, -0.477]}
      - {center: [30.957, 35.539], radius: 2.0, velocity: [-0.879, -0.477]}
      - {center: [19.704, 38.528], radius: 2.0, velocity: [-0.879, -0.477]}
      - {center: [22.7, 40.861], radius: 2.0, velocity: [-0.879, -0.477]}
      - {center: [26.663, 43.448], radius: 2.0, velocity: [-0.879, -0.477]}
    oracle: {waypoints: [[8.279, 27.63], [36.854, 43.146]], planned_length: 32.5158, driven_length: 31.3123, optimal_time: 10.4374, step_limit: 63, oracle_steps: 50, min_clearance: 1.8677, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8676, average_visibility: 6.6285, dispersion: 1.3939, characteristic_dimension: 5.0634, tortuosity: 1.0, trap_depth: 0.0, score: 0.3288}
  - name: head_on-hard-030
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [33.518, 42.09], heading: -2.377}
    target: {center: [11.321, 17.694], radius: 2.0}
    obstacles:
      - {center: [19.622, 33.901], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [16.808, 29.614], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [13.378, 27.769], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [26.278, 27.844], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [23.464, 23.557], radius: 2.0, velocity: [0.673, 0.74]}
      - {center: [20.035, 21.712], radius: 2.0, velocity: [0.673, 0.74]}
    oracle: {waypoints: [[33.518, 42.09], [11.321, 17.694]], planned_length: 32.9829, driven_length: 31.7018, optimal_time: 10.5673, step_limit: 64, oracle_steps: 43, min_clearance: 1.7373, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.74, average_visibility: 6.6146, dispersion: 1.5489, characteristic_dimension: 4.5909, tortuosity: 1.0, trap_depth: 0.0, score: 0.3434}
  - name: head_on-hard-031
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [43.938, 9.855], heading: 2.598}
    target: {center: [20.487, 34.488], radius: 2.0}
    obstacles:
      - {center: [36.557, 24.89], radius: 2.0, velocity: [0.69, -0.724]}
      - {center: [33.698, 28.33], radius: 2.0, velocity: [0.69, -0.724]}
      - {center: [29.993, 31.695], radius: 2.0, velocity: [0.69, -0.724]}
      - {center: [30.039, 18.685], radius: 2.0, velocity: [0.69, -0.724]}
      - {center: [27.18, 22.125], radius: 2.0, velocity: [0.69, -0.724]}
      - {center: [23.475, 25.489], radius: 2.0, velocity: [0.69, -0.724]}
    oracle: {waypoints: [[43.938, 9.855], [20.487, 34.488]], planned_length: 34.0108, driven_length: 32.4193, optimal_time: 10.8064, step_limit: 65, oracle_steps: 50, min_clearance: 1.6711, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6702, average_visibility: 6.5492, dispersion: 1.6522, characteristic_dimension: 5.003, tortuosity: 1.0, trap_depth: 0.0, score: 0.343}
  - name: head_on-hard-032
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [40.249, 31.208], heading: -2.715}
    target: {center: [10.773, 16.511], radius: 2.0}
    obstacles:
      - {center: [26.075, 29.546], radius: 2.0, velocity: [0.895, 0.446]}
      - {center: [20.706, 27.52], radius: 2.0, velocity: [0.895, 0.446]}
      - {center: [14.625, 24.277], radius: 2.0, velocity: [0.895, 0.446]}
      - {center: [30.091, 21.491], radius: 2.0, velocity: [0.895, 0.446]}
      - {center: [24.722, 19.466], radius: 2.0, velocity: [0.895, 0.446]}
      - {center: [18.641, 16.223], radius: 2.0, velocity: [0.895, 0.446]}
    oracle: {waypoints: [[40.249, 31.208], [10.773, 16.511]], planned_length: 32.9369, driven_length: 31.6845, optimal_time: 10.5615, step_limit: 64, oracle_steps: 47, min_clearance: 1.5823, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5853, average_visibility: 6.6012, dispersion: 2.2406, characteristic_dimension: 5.0518, tortuosity: 1.0, trap_depth: 0.0, score: 0.3558}
  - name: head_on-hard-033
    dim: 2
    family: head_on
    tier: hard
    step_limit: 63
    start: {position: [14.143, 30.052], heading: -0.799}
    target: {center: [39.536, 10.064], radius: 2.0}
    obstacles:
      - {center: [22.394, 16.702], radius: 2.0, velocity: [-0.786, 0.619]}
      - {center: [26.361, 15.069], radius: 2.0, velocity: [-0.786, 0.619]}
      - {center: [31.067, 10.986], radius: 2.0, velocity: [-0.786, 0.619]}
      - {center: [27.96, 23.774], radius: 2.0, velocity: [-0.786, 0.619]}
      - {center: [31.928, 22.141], radius: 2.0, velocity: [-0.786, 0.619]}
      - {center: [36.634, 18.058], radius: 2.0, velocity: [-0.786, 0.619]}
    oracle: {waypoints: [[14.143, 30.052], [39.536, 10.064]], planned_length: 32.316, driven_length: 31.0851, optimal_time: 10.3617, step_limit: 63, oracle_steps: 41, min_clearance: 1.6379, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6252, average_visibility: 6.4401, dispersion: 2.3359, characteristic_dimension: 5.0466, tortuosity: 1.0, trap_depth: 0.0, score: 0.3605}
  - name: head_on-hard-034
    dim: 2
    family: head_on
    tier: hard
    step_limit: 70
    start: {position: [22.103, 6.011], heading: 2.252}
    target: {center: [8.801, 39.219], radius: 2.0}
    obstacles:
      - {center: [20.032, 21.314], radius: 2.0, velocity: [0.372, -0.928]}
      - {center: [19.745, 25.889], radius: 2.0, velocity: [0.372, -0.928]}
      - {center: [15.617, 33.48], radius: 2.0, velocity: [0.372, -0.928]}
      - {center: [11.677, 17.968], radius: 2.0, velocity: [0.372, -0.928]}
      - {center: [11.391, 22.543], radius: 2.0, velocity: [0.372, -0.928]}
      - {center: [7.262, 30.134], radius: 2.0, velocity: [0.372, -0.928]}
    oracle: {waypoints: [[22.103, 6.011], [8.801, 39.219]], planned_length: 35.7731, driven_length: 34.7108, optimal_time: 11.5703, step_limit: 70, oracle_steps: 49, min_clearance: 1.7903, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7961, average_visibility: 6.5763, dispersion: 2.1793, characteristic_dimension: 4.8816, tortuosity: 1.0, trap_depth: 0.0, score: 0.3513}
  - name: head_on-hard-035
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [26.259, 36.937], heading: -1.686}
    target: {center: [17.584, 7.717], radius: 2.0}
    obstacles:
      - {center: [17.878, 25.31], radius: 2.0, velocity: [0.285, 0.959]}
      - {center: [16.852, 20.264], radius: 2.0, velocity: [0.285, 0.959]}
      - {center: [14.777, 17.483], radius: 2.0, velocity: [0.285, 0.959]}
      - {center: [26.506, 22.749], radius: 2.0, velocity: [0.285, 0.959]}
      - {center: [25.48, 17.703], radius: 2.0, velocity: [0.285, 0.959]}
      - {center: [23.405, 14.922], radius: 2.0, velocity: [0.285, 0.959]}
    oracle: {waypoints: [[26.259, 36.937], [17.584, 7.717]], planned_length: 30.4806, driven_length: 29.3732, optimal_time: 9.7911, step_limit: 59, oracle_steps: 41, min_clearance: 1.5544, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5367, average_visibility: 6.6114, dispersion: 1.626, characteristic_dimension: 4.5038, tortuosity: 1.0, trap_depth: 0.0, score: 0.3526}
  - name: head_on-hard-036
    dim: 2
    family: head_on
    tier: hard
    step_limit: 67
    start: {position: [7.301, 34.945], heading: -1.221}
    target: {center: [25.347, 5.603], radius: 2.0}
    obstacles:
      - {center: [10.715, 21.589], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [13.87, 14.476], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [16.362, 10.1], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [18.382, 26.304], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [21.536, 19.191], radius: 2.0, velocity: [-0.524, 0.852]}
      - {center: [24.028, 14.815], radius: 2.0, velocity: [-0.524, 0.852]}
    oracle: {waypoints: [[7.301, 34.945], [25.347, 5.603]], planned_length: 34.4472, driven_length: 33.4865, optimal_time: 11.1622, step_limit: 67, oracle_steps: 56, min_clearance: 1.7082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7063, average_visibility: 6.6266, dispersion: 1.8417, characteristic_dimension: 5.202, tortuosity: 1.0, trap_depth: 0.0, score: 0.341}
  - name: head_on-hard-037
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [8.786, 24.38], heading: -0.365}
    target: {center: [39.89, 17.362], radius: 2.0}
    obstacles:
      - {center: [22.523, 17.182], radius: 2.0, velocity: [-0.975, 0.22]}
      - {center: [26.969, 15.202], radius: 2.0, velocity: [-0.975, 0.22]}
      - {center: [32.924, 13.912], radius: 2.0, velocity: [-0.975, 0.22]}
      - {center: [24.503, 25.961], radius: 2.0, velocity: [-0.975, 0.22]}
      - {center: [28.95, 23.982], radius: 2.0, velocity: [-0.975, 0.22]}
      - {center: [34.905, 22.692], radius: 2.0, velocity: [-0.975, 0.22]}
    oracle: {waypoints: [[8.786, 24.38], [39.89, 17.362]], planned_length: 31.8859, driven_length: 30.7871, optimal_time: 10.2624, step_limit: 62, oracle_steps: 42, min_clearance: 1.9428, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0064, average_visibility: 6.4286, dispersion: 2.5426, characteristic_dimension: 5.1743, tortuosity: 1.0, trap_depth: 0.0, score: 0.3516}
  - name: head_on-hard-038
    dim: 2
    family: head_on
    tier: hard
    step_limit: 99
    start: {position: [9.026, 40.387], heading: -0.617}
    target: {center: [25.941, 12.076], radius: 2.0}
    obstacles:
      - {center: [12.677, 23.729], radius: 2.0, velocity: [-0.513, 0.858]}
      - {center: [16.149, 20.833], radius: 2.0, velocity: [-0.513, 0.858]}
      - {center: [17.364, 15.716], radius: 2.0, velocity: [-0.513, 0.858]}
      - {center: [20.404, 28.345], radius: 2.0, velocity: [-0.513, 0.858]}
      - {center: [23.875, 25.449], radius: 2.0, velocity: [-0.513, 0.858]}
      - {center: [25.09, 20.332], radius: 2.0, velocity: [-0.513, 0.858]}
    oracle: {waypoints: [[9.026, 40.387], [9.375, 42.875], [11.125, 44.375], [14.375, 45.5], [16.5, 45.375], [18.75, 44.25], [25.875, 32.875], [29.25, 26.625], [30.625, 20.875], [30.375, 18.75], [25.941, 12.076]], planned_length: 49.4904, driven_length: 49.2748, optimal_time: 16.4249, step_limit: 99, oracle_steps: 60, min_clearance: 3.2475, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3503, average_visibility: 6.8663, dispersion: 1.1457, characteristic_dimension: 10.3979, tortuosity: 1.5007, trap_depth: 0.0, score: 0.2478}
  - name: head_on-hard-039
    dim: 2
    family: head_on
    tier: hard
    step_limit: 69
    start: {position: [42.725, 30.142], heading: 3.033}
    target: {center: [8.088, 23.079], radius: 2.0}
    obstacles:
      - {center: [27.17, 30.767], radius: 2.0, velocity: [0.98, 0.2]}
      - {center: [19.52, 30.608], radius: 2.0, velocity: [0.98, 0.2]}
      - {center: [15.803, 29.65], radius: 2.0, velocity: [0.98, 0.2]}
      - {center: [28.968, 21.948], radius: 2.0, velocity: [0.98, 0.2]}
      - {center: [21.318, 21.789], radius: 2.0, velocity: [0.98, 0.2]}
      - {center: [17.601, 20.831], radius: 2.0, velocity: [0.98, 0.2]}
    oracle: {waypoints: [[42.725, 30.142], [8.088, 23.079]], planned_length: 35.3498, driven_length: 34.0097, optimal_time: 11.3366, step_limit: 69, oracle_steps: 51, min_clearance: 1.6544, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.7234, average_visibility: 6.5564, dispersion: 1.8741, characteristic_dimension: 5.2226, tortuosity: 1.0, trap_depth: 0.0, score: 0.3425}
  - name: head_on-hard-040
    dim: 2
    family: head_on
    tier: hard
    step_limit: 60
    start: {position: [30.103, 33.676], heading: -2.44}
    target: {center: [10.587, 9.677], radius: 2.0}
    obstacles:
      - {center: [18.546, 25.826], radius: 2.0, velocity: [0.631, 0.776]}
      - {center: [14.575, 21.04], radius: 2.0, velocity: [0.631, 0.776]}
      - {center: [10.842, 16.973], radius: 2.0, velocity: [0.631, 0.776]}
      - {center: [25.528, 20.148], radius: 2.0, velocity: [0.631, 0.776]}
      - {center: [21.558, 15.361], radius: 2.0, velocity: [0.631, 0.776]}
      - {center: [17.824, 11.295], radius: 2.0, velocity: [0.631, 0.776]}
    oracle: {waypoints: [[30.103, 33.676], [10.587, 9.677]], planned_length: 30.9326, driven_length: 29.7854, optimal_time: 9.9285, step_limit: 60, oracle_steps: 41, min_clearance: 1.9592, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0165, average_visibility: 6.4241, dispersion: 2.928, characteristic_dimension: 5.0643, tortuosity: 1.0, trap_depth: 0.0, score: 0.3611}
  - name: head_on-hard-041
    dim: 2
    family: head_on
    tier: hard
    step_limit: 62
    start: {position: [34.003, 5.607], heading: 1.731}
    target: {center: [24.833, 37.237], radius: 2.0}
    obstacles:
      - {center: [33.019, 21.703], radius: 2.0, velocity: [0.278, -0.96]}
      - {center: [31.638, 26.626], radius: 2.0, velocity: [0.278, -0.96]}
      - {center: [30.542, 30.742], radius: 2.0, velocity: [0.278, -0.96]}
      - {center: [24.375, 19.197], radius: 2.0, velocity: [0.278, -0.96]}
      - {center: [22.994, 24.12], radius: 2.0, velocity: [0.278, -0.96]}
      - {center: [21.898, 28.236], radius: 2.0, velocity: [0.278, -0.96]}
    oracle: {waypoints: [[34.003, 5.607], [24.833, 37.237]], planned_length: 32.9324, driven_length: 30.996, optimal_time: 10.332, step_limit: 62, oracle_steps: 44, min_clearance: 1.5335, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5341, average_visibility: 6.446, dispersion: 1.9248, characteristic_dimension: 5.0767, tortuosity: 1.0, trap_depth: 0.0, score: 0.3541}
  - name: head_on-hard-042
    dim: 2
    family: head_on
    tier: hard
    step_limit: 64
    start: {position: [41.95, 25.867], heading: 2.922}
    target: {center: [8.923, 25.986], radius: 2.0}
    obstacles:
      - {center: [26.771, 30.278], radius: 2.0, velocity: [1.0, -0.004]}
      - {center: [21.152, 31.084], radius: 2.0, velocity: [1.0, -0.004]}
      - {center: [16.537, 30.33], radius: 2.0, velocity: [1.0, -0.004]}
      - {center: [26.739, 21.278], radius: 2.0, velocity: [1.0, -0.004]}
      - {center: [21.119, 22.085], radius: 2.0, velocity: [1.0, -0.004]}
      - {center: [16.505, 21.33], radius: 2.0, velocity: [1.0, -0.004]}
    oracle: {waypoints: [[41.95, 25.867], [8.923, 25.986]], planned_length: 33.0272, driven_length: 31.7577, optimal_time: 10.5859, step_limit: 64, oracle_steps: 43, min_clearance: 1.8295, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8636, average_visibility: 6.5775, dispersion: 1.8955, characteristic_dimension: 5.008, tortuosity: 1.0, trap_depth: 0.0, score: 0.3414}
  - name: head_on-hard-043
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [5.585, 30.062], heading: 0.466}
    target: {center: [38.658, 37.506], radius: 2.0}
    obstacles:
      - {center: [19.791, 28.415], radius: 2.0, velocity: [-0.976, -0.22]}
      - {center: [25.252, 30.397], radius: 2.0, velocity: [-0.976, -0.22]}
      - {center: [33.622, 31.623], radius: 2.0, velocity: [-0.976, -0.22]}
      - {center: [17.814, 37.195], radius: 2.0, velocity: [-0.976, -0.22]}
      - {center: [23.276, 39.177], radius: 2.0, velocity: [-0.976, -0.22]}
      - {center: [31.646, 40.403], radius: 2.0, velocity: [-0.976, -0.22]}
    oracle: {waypoints: [[5.585, 30.062], [38.658, 37.506]], planned_length: 33.9004, driven_length: 32.1378, optimal_time: 10.7126, step_limit: 65, oracle_steps: 42, min_clearance: 1.8859, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0048, average_visibility: 6.4839, dispersion: 2.9635, characteristic_dimension: 5.1743, tortuosity: 1.0, trap_depth: 0.0, score: 0.3591}
  - name: head_on-hard-044
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [14.94, 28.516], heading: 0.735}
    target: {center: [44.997, 36.364], radius: 2.0}
    obstacles:
      - {center: [29.241, 27.48], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [33.635, 27.83], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [37.996, 30.789], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [26.968, 36.188], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [31.362, 36.539], radius: 2.0, velocity: [-0.968, -0.253]}
      - {center: [35.723, 39.497], radius: 2.0, velocity: [-0.968, -0.253]}
    oracle: {waypoints: [[14.94, 28.516], [44.997, 36.364]], planned_length: 31.0647, driven_length: 29.4965, optimal_time: 9.8322, step_limit: 59, oracle_steps: 45, min_clearance: 1.5676, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6116, average_visibility: 6.5145, dispersion: 1.9683, characteristic_dimension: 4.8074, tortuosity: 1.0, trap_depth: 0.0, score: 0.3551}
  - name: head_on-hard-045
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [43.264, 37.434], heading: -2.629}
    target: {center: [9.35, 30.977], radius: 2.0}
    obstacles:
      - {center: [29.036, 40.003], radius: 2.0, velocity: [0.982, 0.187]}
      - {center: [23.625, 38.963], radius: 2.0, velocity: [0.982, 0.187]}
      - {center: [16.184, 36.623], radius: 2.0, velocity: [0.982, 0.187]}
      - {center: [30.719, 31.161], radius: 2.0, velocity: [0.982, 0.187]}
      - {center: [25.308, 30.122], radius: 2.0, velocity: [0.982, 0.187]}
      - {center: [17.867, 27.782], radius: 2.0, velocity: [0.982, 0.187]}
    oracle: {waypoints: [[43.264, 37.434], [9.35, 30.977]], planned_length: 34.5232, driven_length: 32.734, optimal_time: 10.9113, step_limit: 66, oracle_steps: 46, min_clearance: 1.6815, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8158, average_visibility: 6.4809, dispersion: 2.7714, characteristic_dimension: 5.214, tortuosity: 1.0, trap_depth: 0.0, score: 0.3603}
  - name: head_on-hard-046
    dim: 2
    family: head_on
    tier: hard
    step_limit: 66
    start: {position: [19.488, 38.639], heading: -1.711}
    target: {center: [30.686, 6.21], radius: 2.0}
    obstacles:
      - {center: [20.702, 22.05], radius: 2.0, velocity: [-0.326, 0.945]}
      - {center: [20.473, 19.134], radius: 2.0, velocity: [-0.326, 0.945]}
      - {center: [22.45, 13.31], radius: 2.0, velocity: [-0.326, 0.945]}
      - {center: [29.209, 24.987], radius: 2.0, velocity: [-0.326, 0.945]}
      - {center: [28.98, 22.072], radius: 2.0, velocity: [-0.326, 0.945]}
      - {center: [30.957, 16.248], radius: 2.0, velocity: [-0.326, 0.945]}
    oracle: {waypoints: [[19.488, 38.639], [30.686, 6.21]], planned_length: 34.3079, driven_length: 32.5195, optimal_time: 10.8398, step_limit: 66, oracle_steps: 53, min_clearance: 1.5162, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5371, average_visibility: 6.7125, dispersion: 1.4388, characteristic_dimension: 4.2908, tortuosity: 1.0, trap_depth: 0.0, score: 0.3495}
  - name: head_on-hard-047
    dim: 2
    family: head_on
    tier: hard
    step_limit: 59
    start: {position: [18.201, 5.019], heading: 0.33}
    target: {center: [40.003, 25.829], radius: 2.0}
    obstacles:
      - {center: [31.753, 11.466], radius: 2.0, velocity: [-0.723, -0.69]}
      - {center: [34.277, 14.047], radius: 2.0, velocity: [-0.723, -0.69]}
      - {center: [37.24, 17.021], radius: 2.0, velocity: [-0.723, -0.69]}
      - {center: [25.539, 17.976], radius: 2.0, velocity: [-0.723, -0.69]}
      - {center: [28.063, 20.557], radius: 2.0, velocity: [-0.723, -0.69]}
      - {center: [31.026, 23.531], radius: 2.0, velocity: [-0.723, -0.69]}
    oracle: {waypoints: [[18.201, 5.019], [40.003, 25.829]], planned_length: 30.1394, driven_length: 29.2212, optimal_time: 9.7404, step_limit: 59, oracle_steps: 30, min_clearance: 2.0308, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3067, average_visibility: 6.3976, dispersion: 2.1803, characteristic_dimension: 5.0034, tortuosity: 1.0, trap_depth: 0.0, score: 0.3383}
  - name: head_on-hard-048
    dim: 2
    family: head_on
    tier: hard
    step_limit: 65
    start: {position: [41.338, 19.66], heading: 3.007}
    target: {center: [7.886, 16.285], radius: 2.0}
    obstacles:
      - {center: [25.594, 21.792], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [22.337, 22.88], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [16.777, 20.846], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [26.498, 12.837], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [23.24, 13.926], radius: 2.0, velocity: [0.995, 0.1]}
      - {center: [17.681, 11.892], radius: 2.0, velocity: [0.995, 0.1]}
    oracle: {waypoints: [[41.338, 19.66], [7.886, 16.285]], planned_length: 33.6218, driven_length: 32.2495, optimal_time: 10.7498, step_limit: 65, oracle_steps: 52, min_clearance: 1.6374, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.6414, average_visibility: 6.633, dispersion: 1.5, characteristic_dimension: 4.2802, tortuosity: 1.0, trap_depth: 0.0, score: 0.3496}
  - name: head_on-hard-049
    dim: 2
    family: head_on
    tier: hard
    step_limit: 60
    start: {position: [11.468, 27.58], heading: -0.937}
    target: {center: [35.567, 7.507], radius: 2.0}
    obstacles:
      - {center: [19.721, 15.184], radius: 2.0, velocity: [-0.768, 0.64]}
      - {center: [24.354, 11.275], radius: 2.0, velocity: [-0.768, 0.64]}
      - {center: [27.972, 8.659], radius: 2.0, velocity: [-0.768, 0.64]}
      - {center: [25.481, 22.099], radius: 2.0, velocity: [-0.768, 0.64]}
      - {center: [30.114, 18.19], radius: 2.0, velocity: [-0.768, 0.64]}
      - {center: [33.732, 15.574], radius: 2.0, velocity: [-0.768, 0.64]}
    oracle: {waypoints: [[11.468, 27.58], [35.567, 7.507]], planned_length: 31.3638, driven_length: 29.6528, optimal_time: 9.8843, step_limit: 60, oracle_steps: 40, min_clearance: 1.9647, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9884, average_visibility: 6.4388, dispersion: 2.4567, characteristic_dimension: 5.0473, tortuosity: 1.0, trap_depth: 0.0, score: 0.3521}
