layouts:
  - name: wall_gap-medium-000
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 95
    start: {position: [10.759, 40.586], heading: -1.476}
    target: {center: [26.664, 9.136], radius: 2.0}
    obstacles:
      - {center: [37.04, 36.079], radius: 3.0}
      - {center: [39.717, 37.433], radius: 3.0}
      - {center: [42.394, 38.787], radius: 3.0}
      - {center: [45.071, 40.14], radius: 3.0}
      - {center: [47.748, 41.494], radius: 3.0}
      - {center: [27.224, 31.115], radius: 3.0}
      - {center: [24.546, 29.761], radius: 3.0}
      - {center: [21.869, 28.407], radius: 3.0}
      - {center: [19.192, 27.053], radius: 3.0}
      - {center: [16.515, 25.699], radius: 3.0}
      - {center: [13.838, 24.345], radius: 3.0}
      - {center: [11.161, 22.992], radius: 3.0}
      - {center: [8.484, 21.638], radius: 3.0}
      - {center: [5.806, 20.284], radius: 3.0}
      - {center: [3.129, 18.93], radius: 3.0}
      - {center: [0.452, 17.576], radius: 3.0}
    oracle: {waypoints: [[10.759, 40.586], [29.875, 35.625], [31.625, 33.875], [32.375, 31.375], [32.125, 29.375], [26.664, 9.136]], planned_length: 47.8126, driven_length: 47.0789, optimal_time: 15.693, step_limit: 95, oracle_steps: 50, min_clearance: 2.0532, buffer: 0.5}
    metrics: {closest_obstacle: 2.0088, average_visibility: 6.5776, dispersion: 1.544, characteristic_dimension: 5.0262, tortuosity: 1.3567, score: 0.4479}
  - name: wall_gap-medium-001
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 143
    start: {position: [41.223, 41.413], heading: 3.11}
    target: {center: [9.61, 30.117], radius: 2.0}
    obstacles:
      - {center: [38.1, 2.512], radius: 3.0}
      - {center: [34.567, 12.399], radius: 3.0}
      - {center: [33.557, 15.225], radius: 3.0}
      - {center: [32.548, 18.05], radius: 3.0}
      - {center: [31.538, 20.875], radius: 3.0}
      - {center: [30.529, 23.7], radius: 3.0}
      - {center: [29.52, 26.525], radius: 3.0}
      - {center: [28.51, 29.35], radius: 3.0}
      - {center: [27.501, 32.175], radius: 3.0}
      - {center: [26.491, 35.0], radius: 3.0}
      - {center: [25.482, 37.825], radius: 3.0}
      - {center: [24.472, 40.65], radius: 3.0}
      - {center: [23.463, 43.475], radius: 3.0}
      - {center: [22.453, 46.3], radius: 3.0}
      - {center: [21.444, 49.125], radius: 3.0}
    oracle: {waypoints: [[41.223, 41.413], [39.625, 11.125], [38.625, 9.375], [37.125, 7.875], [35.125, 7.375], [33.125, 7.375], [31.125, 8.625], [9.61, 30.117]], planned_length: 71.2976, driven_length: 71.2736, optimal_time: 23.7579, step_limit: 143, oracle_steps: 75, min_clearance: 1.8666, buffer: 0.5}
    metrics: {closest_obstacle: 2.0084, average_visibility: 6.5886, dispersion: 1.3937, characteristic_dimension: 4.5093, tortuosity: 2.1238, score: 0.5065}
  - name: wall_gap-medium-002
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 86
    start: {position: [12.904, 29.448], heading: -0.659}
    target: {center: [42.763, 17.427], radius: 2.0}
    obstacles:
      - {center: [36.788, 40.975], radius: 3.0}
      - {center: [37.909, 43.758], radius: 3.0}
      - {center: [39.029, 46.541], radius: 3.0}
      - {center: [40.149, 49.324], radius: 3.0}
      - {center: [32.68, 30.771], radius: 3.0}
      - {center: [31.56, 27.988], radius: 3.0}
      - {center: [30.439, 25.205], radius: 3.0}
      - {center: [29.319, 22.422], radius: 3.0}
      - {center: [28.199, 19.639], radius: 3.0}
      - {center: [27.078, 16.856], radius: 3.0}
      - {center: [25.958, 14.073], radius: 3.0}
      - {center: [24.837, 11.29], radius: 3.0}
      - {center: [23.717, 8.507], radius: 3.0}
      - {center: [22.597, 5.724], radius: 3.0}
      - {center: [21.476, 2.941], radius: 3.0}
      - {center: [20.356, 0.158], radius: 3.0}
    oracle: {waypoints: [[12.904, 29.448], [32.125, 35.875], [34.625, 35.625], [37.125, 33.625], [42.763, 17.427]], planned_length: 43.1322, driven_length: 42.67, optimal_time: 14.2233, step_limit: 86, oracle_steps: 45, min_clearance: 2.1326, buffer: 0.5}
    metrics: {closest_obstacle: 2.0066, average_visibility: 6.5382, dispersion: 1.7241, characteristic_dimension: 5.0032, tortuosity: 1.34, score: 0.4522}
  - name: wall_gap-medium-003
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 67
    start: {position: [13.185, 23.5], heading: -0.898}
    target: {center: [40.992, 8.386], radius: 2.0}
    obstacles:
      - {center: [29.194, 13.805], radius: 3.0}
      - {center: [30.627, 16.44], radius: 3.0}
      - {center: [32.06, 19.076], radius: 3.0}
      - {center: [33.492, 21.712], radius: 3.0}
      - {center: [34.925, 24.348], radius: 3.0}
      - {center: [36.357, 26.984], radius: 3.0}
      - {center: [37.79, 29.619], radius: 3.0}
      - {center: [39.223, 32.255], radius: 3.0}
      - {center: [40.655, 34.891], radius: 3.0}
      - {center: [42.088, 37.527], radius: 3.0}
      - {center: [43.521, 40.163], radius: 3.0}
      - {center: [44.953, 42.798], radius: 3.0}
      - {center: [46.386, 45.434], radius: 3.0}
      - {center: [47.819, 48.07], radius: 3.0}
      - {center: [23.941, 4.14], radius: 3.0}
      - {center: [22.508, 1.504], radius: 3.0}
    oracle: {waypoints: [[13.185, 23.5], [27.375, 8.375], [40.992, 8.386]], planned_length: 34.3564, driven_length: 33.0885, optimal_time: 11.0295, step_limit: 67, oracle_steps: 34, min_clearance: 2.1124, buffer: 0.5}
    metrics: {closest_obstacle: 2.0428, average_visibility: 6.5524, dispersion: 1.9568, characteristic_dimension: 5.0517, tortuosity: 1.0855, score: 0.4204}
  - name: wall_gap-medium-004
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 81
    start: {position: [30.425, 7.195], heading: 1.174}
    target: {center: [30.848, 38.778], radius: 2.0}
    obstacles:
      - {center: [12.273, 22.137], radius: 3.0}
      - {center: [9.274, 22.177], radius: 3.0}
      - {center: [6.274, 22.217], radius: 3.0}
      - {center: [3.274, 22.257], radius: 3.0}
      - {center: [0.275, 22.297], radius: 3.0}
      - {center: [23.272, 21.99], radius: 3.0}
      - {center: [26.272, 21.95], radius: 3.0}
      - {center: [29.272, 21.909], radius: 3.0}
      - {center: [32.272, 21.869], radius: 3.0}
      - {center: [35.271, 21.829], radius: 3.0}
      - {center: [38.271, 21.789], radius: 3.0}
      - {center: [41.271, 21.749], radius: 3.0}
      - {center: [44.271, 21.709], radius: 3.0}
      - {center: [47.27, 21.669], radius: 3.0}
    oracle: {waypoints: [[30.425, 7.195], [19.125, 18.875], [18.125, 21.375], [18.375, 23.625], [19.625, 25.625], [30.848, 38.778]], planned_length: 40.8568, driven_length: 40.1995, optimal_time: 13.3998, step_limit: 81, oracle_steps: 43, min_clearance: 1.9633, buffer: 0.5}
    metrics: {closest_obstacle: 2.008, average_visibility: 6.5365, dispersion: 1.7697, characteristic_dimension: 5.0014, tortuosity: 1.2935, score: 0.448}
  - name: wall_gap-medium-005
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 107
    start: {position: [20.298, 11.777], heading: 1.047}
    target: {center: [40.633, 39.888], radius: 2.0}
    obstacles:
      - {center: [40.343, 14.996], radius: 3.0}
      - {center: [37.913, 16.754], radius: 3.0}
      - {center: [35.482, 18.512], radius: 3.0}
      - {center: [33.051, 20.271], radius: 3.0}
      - {center: [30.62, 22.029], radius: 3.0}
      - {center: [28.19, 23.787], radius: 3.0}
      - {center: [25.759, 25.546], radius: 3.0}
      - {center: [23.328, 27.304], radius: 3.0}
      - {center: [20.898, 29.062], radius: 3.0}
      - {center: [18.467, 30.821], radius: 3.0}
      - {center: [16.036, 32.579], radius: 3.0}
      - {center: [13.606, 34.337], radius: 3.0}
      - {center: [11.175, 36.096], radius: 3.0}
      - {center: [8.744, 37.854], radius: 3.0}
      - {center: [6.314, 39.612], radius: 3.0}
      - {center: [3.883, 41.371], radius: 3.0}
      - {center: [1.452, 43.129], radius: 3.0}
      - {center: [48.851, 8.842], radius: 3.0}
    oracle: {waypoints: [[20.298, 11.777], [41.375, 9.875], [43.375, 10.875], [44.625, 12.125], [45.375, 14.125], [45.375, 16.375], [40.633, 39.888]], planned_length: 53.5389, driven_length: 53.3157, optimal_time: 17.7719, step_limit: 107, oracle_steps: 56, min_clearance: 1.8565, buffer: 0.5}
    metrics: {closest_obstacle: 2.0075, average_visibility: 6.4876, dispersion: 1.9259, characteristic_dimension: 4.6068, tortuosity: 1.5431, score: 0.4855}
  - name: wall_gap-medium-006
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 84
    start: {position: [33.994, 14.133], heading: 1.559}
    target: {center: [21.351, 42.397], radius: 2.0}
    obstacles:
      - {center: [10.9, 18.027], radius: 3.0}
      - {center: [8.162, 16.802], radius: 3.0}
      - {center: [5.423, 15.577], radius: 3.0}
      - {center: [2.685, 14.352], radius: 3.0}
      - {center: [20.941, 22.519], radius: 3.0}
      - {center: [23.68, 23.744], radius: 3.0}
      - {center: [26.418, 24.969], radius: 3.0}
      - {center: [29.157, 26.194], radius: 3.0}
      - {center: [31.895, 27.419], radius: 3.0}
      - {center: [34.634, 28.644], radius: 3.0}
      - {center: [37.372, 29.869], radius: 3.0}
      - {center: [40.111, 31.094], radius: 3.0}
      - {center: [42.849, 32.319], radius: 3.0}
      - {center: [45.588, 33.544], radius: 3.0}
      - {center: [48.326, 34.769], radius: 3.0}
    oracle: {waypoints: [[33.994, 14.133], [18.625, 17.875], [16.625, 19.625], [15.875, 21.875], [15.875, 23.625], [21.351, 42.397]], planned_length: 42.1516, driven_length: 41.7318, optimal_time: 13.9106, step_limit: 84, oracle_steps: 45, min_clearance: 1.8424, buffer: 0.5}
    metrics: {closest_obstacle: 2.0106, average_visibility: 6.5196, dispersion: 1.7647, characteristic_dimension: 5.0075, tortuosity: 1.3614, score: 0.4559}
  - name: wall_gap-medium-007
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 150
    start: {position: [19.293, 11.182], heading: 2.041}
    target: {center: [9.496, 40.861], radius: 2.0}
    obstacles:
      - {center: [39.968, 36.567], radius: 3.0}
      - {center: [37.12, 35.627], radius: 3.0}
      - {center: [34.271, 34.686], radius: 3.0}
      - {center: [31.422, 33.746], radius: 3.0}
      - {center: [28.573, 32.806], radius: 3.0}
      - {center: [25.724, 31.865], radius: 3.0}
      - {center: [22.876, 30.925], radius: 3.0}
      - {center: [20.027, 29.984], radius: 3.0}
      - {center: [17.178, 29.044], radius: 3.0}
      - {center: [14.329, 28.104], radius: 3.0}
      - {center: [11.48, 27.163], radius: 3.0}
      - {center: [8.632, 26.223], radius: 3.0}
      - {center: [5.783, 25.282], radius: 3.0}
      - {center: [2.934, 24.342], radius: 3.0}
      - {center: [0.085, 23.402], radius: 3.0}
      - {center: [49.939, 39.858], radius: 3.0}
    oracle: {waypoints: [[19.293, 11.182], [43.625, 33.125], [44.625, 34.375], [45.125, 36.625], [44.625, 38.875], [42.875, 40.875], [40.625, 41.625], [9.496, 40.861]], planned_length: 75.1431, driven_length: 74.8148, optimal_time: 24.9383, step_limit: 150, oracle_steps: 78, min_clearance: 1.8465, buffer: 0.5}
    metrics: {closest_obstacle: 2.006, average_visibility: 6.5449, dispersion: 1.4768, characteristic_dimension: 4.522, tortuosity: 2.4043, score: 0.5207}
  - name: wall_gap-medium-008
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 63
    start: {position: [5.311, 37.77], heading: -0.083}
    target: {center: [35.273, 23.756], radius: 2.0}
    obstacles:
      - {center: [21.514, 37.758], radius: 3.0}
      - {center: [22.785, 40.476], radius: 3.0}
      - {center: [24.056, 43.193], radius: 3.0}
      - {center: [25.327, 45.91], radius: 3.0}
      - {center: [26.598, 48.628], radius: 3.0}
      - {center: [14.735, 23.265], radius: 3.0}
      - {center: [13.464, 20.548], radius: 3.0}
      - {center: [12.193, 17.83], radius: 3.0}
      - {center: [10.922, 15.113], radius: 3.0}
      - {center: [9.651, 12.396], radius: 3.0}
      - {center: [8.38, 9.678], radius: 3.0}
      - {center: [7.108, 6.961], radius: 3.0}
      - {center: [5.837, 4.243], radius: 3.0}
      - {center: [4.566, 1.526], radius: 3.0}
    oracle: {waypoints: [[5.311, 37.77], [35.273, 23.756]], planned_length: 33.0774, driven_length: 31.3143, optimal_time: 10.4381, step_limit: 63, oracle_steps: 32, min_clearance: 3.6639, buffer: 1.0}
    metrics: {closest_obstacle: 3.8539, average_visibility: 6.8914, dispersion: 1.4627, characteristic_dimension: 10.0276, tortuosity: 1.0, score: 0.2263}
  - name: wall_gap-medium-009
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 61
    start: {position: [8.337, 21.371], heading: 0.819}
    target: {center: [36.656, 34.264], radius: 2.0}
    obstacles:
      - {center: [18.044, 33.561], radius: 3.0}
      - {center: [16.8, 36.291], radius: 3.0}
      - {center: [15.557, 39.022], radius: 3.0}
      - {center: [14.314, 41.752], radius: 3.0}
      - {center: [13.071, 44.482], radius: 3.0}
      - {center: [11.828, 47.213], radius: 3.0}
      - {center: [10.585, 49.943], radius: 3.0}
      - {center: [24.673, 18.999], radius: 3.0}
      - {center: [25.916, 16.269], radius: 3.0}
      - {center: [27.16, 13.539], radius: 3.0}
      - {center: [28.403, 10.808], radius: 3.0}
      - {center: [29.646, 8.078], radius: 3.0}
      - {center: [30.889, 5.348], radius: 3.0}
      - {center: [32.132, 2.617], radius: 3.0}
    oracle: {waypoints: [[8.337, 21.371], [36.656, 34.264]], planned_length: 31.1158, driven_length: 30.2714, optimal_time: 10.0905, step_limit: 61, oracle_steps: 31, min_clearance: 3.8898, buffer: 1.0}
    metrics: {closest_obstacle: 4.0724, average_visibility: 6.9005, dispersion: 1.4603, characteristic_dimension: 10.0159, tortuosity: 1.0, score: 0.2182}
  - name: wall_gap-medium-010
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [38.253, 37.992], heading: -2.467}
    target: {center: [25.674, 7.075], radius: 2.0}
    obstacles:
      - {center: [40.675, 20.102], radius: 3.0}
      - {center: [43.454, 18.971], radius: 3.0}
      - {center: [46.233, 17.841], radius: 3.0}
      - {center: [49.011, 16.71], radius: 3.0}
      - {center: [25.855, 26.132], radius: 3.0}
      - {center: [23.076, 27.262], radius: 3.0}
      - {center: [20.297, 28.393], radius: 3.0}
      - {center: [17.518, 29.524], radius: 3.0}
      - {center: [14.739, 30.654], radius: 3.0}
      - {center: [11.961, 31.785], radius: 3.0}
      - {center: [9.182, 32.915], radius: 3.0}
      - {center: [6.403, 34.046], radius: 3.0}
      - {center: [3.624, 35.176], radius: 3.0}
      - {center: [0.845, 36.307], radius: 3.0}
    oracle: {waypoints: [[38.253, 37.992], [25.674, 7.075]], planned_length: 33.378, driven_length: 32.0831, optimal_time: 10.6944, step_limit: 65, oracle_steps: 33, min_clearance: 3.8084, buffer: 1.0}
    metrics: {closest_obstacle: 4.0143, average_visibility: 6.9051, dispersion: 1.363, characteristic_dimension: 10.0009, tortuosity: 1.0, score: 0.2181}
  - name: wall_gap-medium-011
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 97
    start: {position: [7.087, 12.828], heading: 0.204}
    target: {center: [40.051, 13.992], radius: 2.0}
    obstacles:
      - {center: [23.592, 36.32], radius: 3.0}
      - {center: [23.486, 39.318], radius: 3.0}
      - {center: [23.38, 42.316], radius: 3.0}
      - {center: [23.275, 45.314], radius: 3.0}
      - {center: [23.169, 48.312], radius: 3.0}
      - {center: [23.981, 25.327], radius: 3.0}
      - {center: [24.086, 22.329], radius: 3.0}
      - {center: [24.192, 19.331], radius: 3.0}
      - {center: [24.298, 16.332], radius: 3.0}
      - {center: [24.404, 13.334], radius: 3.0}
      - {center: [24.51, 10.336], radius: 3.0}
      - {center: [24.616, 7.338], radius: 3.0}
      - {center: [24.722, 4.34], radius: 3.0}
      - {center: [24.828, 1.342], radius: 3.0}
    oracle: {waypoints: [[7.087, 12.828], [20.625, 29.125], [22.125, 30.125], [23.875, 30.375], [25.375, 30.375], [27.375, 29.125], [40.051, 13.992]], planned_length: 48.3561, driven_length: 48.4667, optimal_time: 16.1556, step_limit: 97, oracle_steps: 50, min_clearance: 2.1814, buffer: 0.5}
    metrics: {closest_obstacle: 2.0085, average_visibility: 6.5468, dispersion: 1.6103, characteristic_dimension: 5.0056, tortuosity: 1.466, score: 0.4618}
  - name: wall_gap-medium-012
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 131
    start: {position: [42.934, 40.366], heading: -2.349}
    target: {center: [20.115, 15.027], radius: 2.0}
    obstacles:
      - {center: [14.567, 41.367], radius: 3.0}
      - {center: [16.797, 39.359], radius: 3.0}
      - {center: [19.026, 37.352], radius: 3.0}
      - {center: [21.255, 35.344], radius: 3.0}
      - {center: [23.484, 33.337], radius: 3.0}
      - {center: [25.714, 31.329], radius: 3.0}
      - {center: [27.943, 29.321], radius: 3.0}
      - {center: [30.172, 27.314], radius: 3.0}
      - {center: [32.402, 25.306], radius: 3.0}
      - {center: [34.631, 23.299], radius: 3.0}
      - {center: [36.86, 21.291], radius: 3.0}
      - {center: [39.089, 19.284], radius: 3.0}
      - {center: [41.319, 17.276], radius: 3.0}
      - {center: [43.548, 15.269], radius: 3.0}
      - {center: [45.777, 13.261], radius: 3.0}
      - {center: [48.007, 11.254], radius: 3.0}
      - {center: [6.765, 48.393], radius: 3.0}
    oracle: {waypoints: [[42.934, 40.366], [15.125, 46.375], [13.125, 46.375], [11.125, 45.125], [9.875, 43.625], [9.375, 40.875], [10.375, 38.375], [20.115, 15.027]], planned_length: 65.5477, driven_length: 65.4569, optimal_time: 21.819, step_limit: 131, oracle_steps: 68, min_clearance: 1.8645, buffer: 0.5}
    metrics: {closest_obstacle: 2.0044, average_visibility: 6.4464, dispersion: 1.8788, characteristic_dimension: 4.5127, tortuosity: 1.9223, score: 0.5129}
  - name: wall_gap-medium-013
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 93
    start: {position: [11.259, 10.208], heading: 0.824}
    target: {center: [26.972, 39.57], radius: 2.0}
    obstacles:
      - {center: [27.129, 17.522], radius: 3.0}
      - {center: [24.484, 18.938], radius: 3.0}
      - {center: [21.839, 20.353], radius: 3.0}
      - {center: [19.194, 21.769], radius: 3.0}
      - {center: [16.549, 23.184], radius: 3.0}
      - {center: [13.904, 24.6], radius: 3.0}
      - {center: [11.259, 26.015], radius: 3.0}
      - {center: [8.613, 27.431], radius: 3.0}
      - {center: [5.968, 28.846], radius: 3.0}
      - {center: [3.323, 30.262], radius: 3.0}
      - {center: [0.678, 31.677], radius: 3.0}
      - {center: [36.827, 12.332], radius: 3.0}
      - {center: [39.472, 10.916], radius: 3.0}
      - {center: [42.117, 9.501], radius: 3.0}
      - {center: [44.763, 8.085], radius: 3.0}
      - {center: [47.408, 6.67], radius: 3.0}
    oracle: {waypoints: [[11.259, 10.208], [29.125, 12.625], [30.875, 14.125], [31.875, 15.625], [32.375, 17.625], [26.972, 39.57]], planned_length: 46.7983, driven_length: 46.2891, optimal_time: 15.4297, step_limit: 93, oracle_steps: 48, min_clearance: 1.997, buffer: 0.5}
    metrics: {closest_obstacle: 2.0018, average_visibility: 6.5533, dispersion: 1.6296, characteristic_dimension: 5.0488, tortuosity: 1.4053, score: 0.4557}
  - name: wall_gap-medium-014
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 69
    start: {position: [13.718, 7.727], heading: 1.242}
    target: {center: [37.63, 33.589], radius: 2.0}
    obstacles:
      - {center: [17.429, 24.533], radius: 3.0}
      - {center: [15.226, 26.569], radius: 3.0}
      - {center: [13.024, 28.606], radius: 3.0}
      - {center: [10.821, 30.643], radius: 3.0}
      - {center: [8.618, 32.679], radius: 3.0}
      - {center: [6.416, 34.716], radius: 3.0}
      - {center: [4.213, 36.753], radius: 3.0}
      - {center: [2.01, 38.789], radius: 3.0}
      - {center: [29.177, 13.67], radius: 3.0}
      - {center: [31.38, 11.634], radius: 3.0}
      - {center: [33.582, 9.597], radius: 3.0}
      - {center: [35.785, 7.56], radius: 3.0}
      - {center: [37.988, 5.524], radius: 3.0}
      - {center: [40.19, 3.487], radius: 3.0}
      - {center: [42.393, 1.45], radius: 3.0}
    oracle: {waypoints: [[13.718, 7.727], [37.63, 33.589]], planned_length: 35.2225, driven_length: 34.2391, optimal_time: 11.413, step_limit: 69, oracle_steps: 35, min_clearance: 4.5219, buffer: 1.0}
    metrics: {closest_obstacle: 4.3171, average_visibility: 6.9193, dispersion: 1.2817, characteristic_dimension: 10.0241, tortuosity: 1.0, score: 0.2042}
  - name: wall_gap-medium-015
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 89
    start: {position: [37.888, 9.755], heading: 2.691}
    target: {center: [14.895, 35.489], radius: 2.0}
    obstacles:
      - {center: [32.17, 29.111], radius: 3.0}
      - {center: [29.932, 27.113], radius: 3.0}
      - {center: [27.695, 25.114], radius: 3.0}
      - {center: [25.458, 23.115], radius: 3.0}
      - {center: [23.221, 21.116], radius: 3.0}
      - {center: [20.984, 19.117], radius: 3.0}
      - {center: [18.747, 17.118], radius: 3.0}
      - {center: [16.51, 15.12], radius: 3.0}
      - {center: [14.273, 13.121], radius: 3.0}
      - {center: [12.036, 11.122], radius: 3.0}
      - {center: [9.798, 9.123], radius: 3.0}
      - {center: [7.561, 7.124], radius: 3.0}
      - {center: [5.324, 5.125], radius: 3.0}
      - {center: [3.087, 3.126], radius: 3.0}
      - {center: [0.85, 1.128], radius: 3.0}
      - {center: [40.372, 36.44], radius: 3.0}
      - {center: [42.609, 38.439], radius: 3.0}
      - {center: [44.847, 40.438], radius: 3.0}
      - {center: [47.084, 42.437], radius: 3.0}
      - {center: [49.321, 44.436], radius: 3.0}
    oracle: {waypoints: [[37.888, 9.755], [37.125, 30.625], [35.875, 32.625], [32.125, 35.375], [14.895, 35.489]], planned_length: 45.1231, driven_length: 44.3543, optimal_time: 14.7848, step_limit: 89, oracle_steps: 47, min_clearance: 2.1511, buffer: 0.5}
    metrics: {closest_obstacle: 2.0044, average_visibility: 6.6052, dispersion: 1.6264, characteristic_dimension: 5.0186, tortuosity: 1.3075, score: 0.4439}
  - name: wall_gap-medium-016
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 76
    start: {position: [44.268, 12.135], heading: 2.004}
    target: {center: [21.44, 32.463], radius: 2.0}
    obstacles:
      - {center: [23.013, 9.372], radius: 3.0}
      - {center: [21.018, 7.132], radius: 3.0}
      - {center: [19.023, 4.891], radius: 3.0}
      - {center: [17.028, 2.651], radius: 3.0}
      - {center: [15.033, 0.411], radius: 3.0}
      - {center: [30.328, 17.587], radius: 3.0}
      - {center: [32.323, 19.828], radius: 3.0}
      - {center: [34.319, 22.068], radius: 3.0}
      - {center: [36.314, 24.309], radius: 3.0}
      - {center: [38.309, 26.549], radius: 3.0}
      - {center: [40.304, 28.789], radius: 3.0}
      - {center: [42.299, 31.03], radius: 3.0}
      - {center: [44.294, 33.27], radius: 3.0}
      - {center: [46.289, 35.511], radius: 3.0}
      - {center: [48.284, 37.751], radius: 3.0}
    oracle: {waypoints: [[44.268, 12.135], [28.875, 12.625], [27.125, 13.625], [21.375, 20.375], [21.44, 32.463]], planned_length: 38.3716, driven_length: 37.7583, optimal_time: 12.5861, step_limit: 76, oracle_steps: 41, min_clearance: 1.7718, buffer: 0.5}
    metrics: {closest_obstacle: 2.0066, average_visibility: 6.5733, dispersion: 1.9097, characteristic_dimension: 5.0162, tortuosity: 1.2553, score: 0.4455}
  - name: wall_gap-medium-017
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 78
    start: {position: [18.452, 33.44], heading: -0.635}
    target: {center: [41.168, 7.008], radius: 2.0}
    obstacles:
      - {center: [41.919, 28.91], radius: 3.0}
      - {center: [44.194, 30.865], radius: 3.0}
      - {center: [46.469, 32.82], radius: 3.0}
      - {center: [48.745, 34.776], radius: 3.0}
      - {center: [33.577, 21.74], radius: 3.0}
      - {center: [31.301, 19.785], radius: 3.0}
      - {center: [29.026, 17.829], radius: 3.0}
      - {center: [26.751, 15.874], radius: 3.0}
      - {center: [24.476, 13.919], radius: 3.0}
      - {center: [22.201, 11.963], radius: 3.0}
      - {center: [19.925, 10.008], radius: 3.0}
      - {center: [17.65, 8.053], radius: 3.0}
      - {center: [15.375, 6.097], radius: 3.0}
      - {center: [13.1, 4.142], radius: 3.0}
      - {center: [10.824, 2.187], radius: 3.0}
      - {center: [8.549, 0.231], radius: 3.0}
    oracle: {waypoints: [[18.452, 33.44], [36.375, 26.125], [41.125, 20.875], [41.168, 7.008]], planned_length: 40.3053, driven_length: 38.972, optimal_time: 12.9907, step_limit: 78, oracle_steps: 40, min_clearance: 2.0307, buffer: 0.5}
    metrics: {closest_obstacle: 2.0175, average_visibility: 6.6286, dispersion: 1.7423, characteristic_dimension: 5.0262, tortuosity: 1.1565, score: 0.4256}
  - name: wall_gap-medium-018
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 59
    start: {position: [33.594, 7.091], heading: 1.369}
    target: {center: [32.169, 37.816], radius: 2.0}
    obstacles:
      - {center: [24.966, 23.522], radius: 3.0}
      - {center: [21.969, 23.383], radius: 3.0}
      - {center: [18.972, 23.244], radius: 3.0}
      - {center: [15.975, 23.105], radius: 3.0}
      - {center: [12.979, 22.966], radius: 3.0}
      - {center: [9.982, 22.827], radius: 3.0}
      - {center: [6.985, 22.688], radius: 3.0}
      - {center: [3.988, 22.549], radius: 3.0}
      - {center: [0.991, 22.41], radius: 3.0}
      - {center: [40.948, 24.264], radius: 3.0}
      - {center: [43.945, 24.403], radius: 3.0}
      - {center: [46.942, 24.542], radius: 3.0}
      - {center: [49.939, 24.681], radius: 3.0}
    oracle: {waypoints: [[33.594, 7.091], [32.169, 37.816]], planned_length: 30.758, driven_length: 29.4156, optimal_time: 9.8052, step_limit: 59, oracle_steps: 30, min_clearance: 4.9822, buffer: 1.0}
    metrics: {closest_obstacle: 4.8577, average_visibility: 6.9186, dispersion: 1.424, characteristic_dimension: 10.0288, tortuosity: 1.0, score: 0.188}
  - name: wall_gap-medium-019
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 61
    start: {position: [7.146, 6.087], heading: 1.286}
    target: {center: [16.339, 36.084], radius: 2.0}
    obstacles:
      - {center: [2.675, 20.787], radius: 3.0}
      - {center: [13.193, 17.564], radius: 3.0}
      - {center: [16.061, 16.685], radius: 3.0}
      - {center: [18.929, 15.805], radius: 3.0}
      - {center: [21.798, 14.926], radius: 3.0}
      - {center: [24.666, 14.047], radius: 3.0}
      - {center: [27.534, 13.168], radius: 3.0}
      - {center: [30.402, 12.289], radius: 3.0}
      - {center: [33.271, 11.41], radius: 3.0}
      - {center: [36.139, 10.531], radius: 3.0}
      - {center: [39.007, 9.652], radius: 3.0}
      - {center: [41.876, 8.773], radius: 3.0}
      - {center: [44.744, 7.894], radius: 3.0}
      - {center: [47.612, 7.015], radius: 3.0}
    oracle: {waypoints: [[7.146, 6.087], [8.125, 18.875], [16.339, 36.084]], planned_length: 31.8942, driven_length: 30.3936, optimal_time: 10.1312, step_limit: 61, oracle_steps: 31, min_clearance: 2.2333, buffer: 0.5}
    metrics: {closest_obstacle: 2.1399, average_visibility: 6.5737, dispersion: 2.093, characteristic_dimension: 5.0447, tortuosity: 1.0166, score: 0.4073}
  - name: wall_gap-medium-020
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 77
    start: {position: [16.027, 38.74], heading: -1.468}
    target: {center: [24.752, 9.896], radius: 2.0}
    obstacles:
      - {center: [37.09, 31.109], radius: 3.0}
      - {center: [39.962, 31.978], radius: 3.0}
      - {center: [42.833, 32.846], radius: 3.0}
      - {center: [45.705, 33.715], radius: 3.0}
      - {center: [48.576, 34.583], radius: 3.0}
      - {center: [26.561, 27.924], radius: 3.0}
      - {center: [23.69, 27.056], radius: 3.0}
      - {center: [20.818, 26.187], radius: 3.0}
      - {center: [17.947, 25.319], radius: 3.0}
      - {center: [15.075, 24.45], radius: 3.0}
      - {center: [12.204, 23.582], radius: 3.0}
      - {center: [9.332, 22.713], radius: 3.0}
      - {center: [6.46, 21.844], radius: 3.0}
      - {center: [3.589, 20.976], radius: 3.0}
      - {center: [0.717, 20.107], radius: 3.0}
    oracle: {waypoints: [[16.027, 38.74], [29.875, 31.875], [31.375, 29.875], [31.625, 27.625], [31.375, 26.125], [24.752, 9.896]], planned_length: 39.2692, driven_length: 38.4986, optimal_time: 12.8329, step_limit: 77, oracle_steps: 41, min_clearance: 1.7701, buffer: 0.5}
    metrics: {closest_obstacle: 2.0001, average_visibility: 6.5027, dispersion: 1.8491, characteristic_dimension: 5.0482, tortuosity: 1.3031, score: 0.4515}
  - name: wall_gap-medium-021
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [42.909, 6.596], heading: 3.123}
    target: {center: [11.047, 17.38], radius: 2.0}
    obstacles:
      - {center: [24.375, 7.623], radius: 3.0}
      - {center: [23.414, 4.781], radius: 3.0}
      - {center: [22.452, 1.939], radius: 3.0}
      - {center: [29.505, 22.778], radius: 3.0}
      - {center: [30.466, 25.62], radius: 3.0}
      - {center: [31.428, 28.461], radius: 3.0}
      - {center: [32.39, 31.303], radius: 3.0}
      - {center: [33.352, 34.145], radius: 3.0}
      - {center: [34.313, 36.986], radius: 3.0}
      - {center: [35.275, 39.828], radius: 3.0}
      - {center: [36.237, 42.67], radius: 3.0}
      - {center: [37.198, 45.511], radius: 3.0}
      - {center: [38.16, 48.353], radius: 3.0}
    oracle: {waypoints: [[42.909, 6.596], [14.125, 17.375], [11.047, 17.38]], planned_length: 33.8141, driven_length: 32.2277, optimal_time: 10.7426, step_limit: 65, oracle_steps: 33, min_clearance: 2.4235, buffer: 1.0}
    metrics: {closest_obstacle: 2.5384, average_visibility: 6.8165, dispersion: 0.9927, characteristic_dimension: 9.5396, tortuosity: 1.0052, score: 0.2744}
  - name: wall_gap-medium-022
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 97
    start: {position: [9.583, 21.098], heading: 0.445}
    target: {center: [42.457, 26.354], radius: 2.0}
    obstacles:
      - {center: [27.132, 12.822], radius: 3.0}
      - {center: [26.658, 15.784], radius: 3.0}
      - {center: [26.185, 18.746], radius: 3.0}
      - {center: [25.711, 21.709], radius: 3.0}
      - {center: [25.237, 24.671], radius: 3.0}
      - {center: [24.764, 27.634], radius: 3.0}
      - {center: [24.29, 30.596], radius: 3.0}
      - {center: [23.816, 33.558], radius: 3.0}
      - {center: [23.343, 36.521], radius: 3.0}
      - {center: [22.869, 39.483], radius: 3.0}
      - {center: [22.395, 42.445], radius: 3.0}
      - {center: [21.922, 45.408], radius: 3.0}
      - {center: [21.448, 48.37], radius: 3.0}
      - {center: [28.79, 2.453], radius: 3.0}
    oracle: {waypoints: [[9.583, 21.098], [24.875, 8.125], [27.625, 7.625], [30.125, 8.625], [42.375, 22.875], [42.457, 26.354]], planned_length: 47.8128, driven_length: 48.0111, optimal_time: 16.0037, step_limit: 97, oracle_steps: 51, min_clearance: 1.8028, buffer: 0.5}
    metrics: {closest_obstacle: 2.0071, average_visibility: 6.5522, dispersion: 1.6062, characteristic_dimension: 4.6035, tortuosity: 1.4362, score: 0.4661}
  - name: wall_gap-medium-023
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 76
    start: {position: [30.716, 7.497], heading: 1.279}
    target: {center: [40.558, 39.837], radius: 2.0}
    obstacles:
      - {center: [38.944, 22.595], radius: 3.0}
      - {center: [36.074, 23.468], radius: 3.0}
      - {center: [33.204, 24.342], radius: 3.0}
      - {center: [30.334, 25.215], radius: 3.0}
      - {center: [27.464, 26.089], radius: 3.0}
      - {center: [24.594, 26.962], radius: 3.0}
      - {center: [21.724, 27.836], radius: 3.0}
      - {center: [18.854, 28.709], radius: 3.0}
      - {center: [15.984, 29.583], radius: 3.0}
      - {center: [13.114, 30.456], radius: 3.0}
      - {center: [10.244, 31.33], radius: 3.0}
      - {center: [7.374, 32.203], radius: 3.0}
      - {center: [4.504, 33.077], radius: 3.0}
      - {center: [1.634, 33.95], radius: 3.0}
      - {center: [48.989, 19.538], radius: 3.0}
    oracle: {waypoints: [[30.716, 7.497], [43.375, 19.875], [44.125, 22.375], [40.558, 39.837]], planned_length: 38.1376, driven_length: 37.7317, optimal_time: 12.5772, step_limit: 76, oracle_steps: 39, min_clearance: 1.8692, buffer: 0.5}
    metrics: {closest_obstacle: 2.0266, average_visibility: 6.5278, dispersion: 1.961, characteristic_dimension: 4.5406, tortuosity: 1.1282, score: 0.4381}
  - name: wall_gap-medium-024
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 94
    start: {position: [9.909, 5.992], heading: 1.112}
    target: {center: [25.978, 36.605], radius: 2.0}
    obstacles:
      - {center: [1.132, 31.487], radius: 3.0}
      - {center: [10.429, 26.607], radius: 3.0}
      - {center: [13.086, 25.213], radius: 3.0}
      - {center: [15.742, 23.818], radius: 3.0}
      - {center: [18.398, 22.424], radius: 3.0}
      - {center: [21.055, 21.03], radius: 3.0}
      - {center: [23.711, 19.635], radius: 3.0}
      - {center: [26.367, 18.241], radius: 3.0}
      - {center: [29.023, 16.847], radius: 3.0}
      - {center: [31.68, 15.453], radius: 3.0}
      - {center: [34.336, 14.058], radius: 3.0}
      - {center: [36.992, 12.664], radius: 3.0}
      - {center: [39.649, 11.27], radius: 3.0}
      - {center: [42.305, 9.875], radius: 3.0}
      - {center: [44.961, 8.481], radius: 3.0}
      - {center: [47.618, 7.087], radius: 3.0}
    oracle: {waypoints: [[9.909, 5.992], [5.375, 26.125], [5.375, 27.875], [6.375, 29.625], [13.375, 36.625], [25.978, 36.605]], planned_length: 46.9053, driven_length: 46.88, optimal_time: 15.6267, step_limit: 94, oracle_steps: 49, min_clearance: 1.8351, buffer: 0.5}
    metrics: {closest_obstacle: 2.0011, average_visibility: 6.5836, dispersion: 1.7354, characteristic_dimension: 4.5341, tortuosity: 1.3567, score: 0.4617}
  - name: wall_gap-medium-025
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 142
    start: {position: [18.16, 42.022], heading: -2.25}
    target: {center: [9.62, 8.779], radius: 2.0}
    obstacles:
      - {center: [47.027, 16.855], radius: 3.0}
      - {center: [49.932, 16.108], radius: 3.0}
      - {center: [36.857, 19.467], radius: 3.0}
      - {center: [33.951, 20.214], radius: 3.0}
      - {center: [31.046, 20.96], radius: 3.0}
      - {center: [28.14, 21.707], radius: 3.0}
      - {center: [25.234, 22.453], radius: 3.0}
      - {center: [22.329, 23.199], radius: 3.0}
      - {center: [19.423, 23.946], radius: 3.0}
      - {center: [16.517, 24.692], radius: 3.0}
      - {center: [13.612, 25.439], radius: 3.0}
      - {center: [10.706, 26.185], radius: 3.0}
      - {center: [7.8, 26.932], radius: 3.0}
      - {center: [4.895, 27.678], radius: 3.0}
      - {center: [1.989, 28.424], radius: 3.0}
    oracle: {waypoints: [[18.16, 42.022], [40.875, 22.625], [41.875, 20.625], [41.875, 18.125], [40.875, 16.375], [32.875, 8.875], [9.62, 8.779]], planned_length: 70.8427, driven_length: 70.814, optimal_time: 23.6047, step_limit: 142, oracle_steps: 75, min_clearance: 1.8405, buffer: 0.5}
    metrics: {closest_obstacle: 2.0038, average_visibility: 6.6639, dispersion: 1.186, characteristic_dimension: 4.5849, tortuosity: 2.064, score: 0.4952}
  - name: wall_gap-medium-026
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [31.278, 13.371], heading: 2.743}
    target: {center: [6.34, 35.353], radius: 2.0}
    obstacles:
      - {center: [13.95, 15.082], radius: 3.0}
      - {center: [11.966, 12.832], radius: 3.0}
      - {center: [9.983, 10.581], radius: 3.0}
      - {center: [7.999, 8.331], radius: 3.0}
      - {center: [6.015, 6.08], radius: 3.0}
      - {center: [4.031, 3.83], radius: 3.0}
      - {center: [2.048, 1.579], radius: 3.0}
      - {center: [24.53, 27.085], radius: 3.0}
      - {center: [26.514, 29.335], radius: 3.0}
      - {center: [28.498, 31.586], radius: 3.0}
      - {center: [30.481, 33.836], radius: 3.0}
      - {center: [32.465, 36.087], radius: 3.0}
      - {center: [34.449, 38.337], radius: 3.0}
      - {center: [36.433, 40.588], radius: 3.0}
      - {center: [38.416, 42.838], radius: 3.0}
      - {center: [40.4, 45.089], radius: 3.0}
      - {center: [42.384, 47.339], radius: 3.0}
      - {center: [44.368, 49.59], radius: 3.0}
    oracle: {waypoints: [[31.278, 13.371], [6.34, 35.353]], planned_length: 33.2432, driven_length: 32.3469, optimal_time: 10.7823, step_limit: 65, oracle_steps: 33, min_clearance: 2.9654, buffer: 1.0}
    metrics: {closest_obstacle: 2.8269, average_visibility: 6.8356, dispersion: 0.9851, characteristic_dimension: 9.8319, tortuosity: 1.0, score: 0.2569}
  - name: wall_gap-medium-027
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 75
    start: {position: [43.027, 39.877], heading: -2.817}
    target: {center: [12.536, 21.013], radius: 2.0}
    obstacles:
      - {center: [27.026, 31.835], radius: 3.0}
      - {center: [28.605, 29.284], radius: 3.0}
      - {center: [30.183, 26.733], radius: 3.0}
      - {center: [31.762, 24.181], radius: 3.0}
      - {center: [33.34, 21.63], radius: 3.0}
      - {center: [34.919, 19.079], radius: 3.0}
      - {center: [36.497, 16.528], radius: 3.0}
      - {center: [38.075, 13.977], radius: 3.0}
      - {center: [39.654, 11.425], radius: 3.0}
      - {center: [41.232, 8.874], radius: 3.0}
      - {center: [42.811, 6.323], radius: 3.0}
      - {center: [44.389, 3.772], radius: 3.0}
      - {center: [45.967, 1.221], radius: 3.0}
      - {center: [21.239, 41.189], radius: 3.0}
      - {center: [19.661, 43.741], radius: 3.0}
      - {center: [18.082, 46.292], radius: 3.0}
      - {center: [16.504, 48.843], radius: 3.0}
    oracle: {waypoints: [[43.027, 39.877], [25.125, 36.625], [23.375, 35.375], [12.536, 21.013]], planned_length: 38.3386, driven_length: 37.2066, optimal_time: 12.4022, step_limit: 75, oracle_steps: 38, min_clearance: 1.9373, buffer: 0.5}
    metrics: {closest_obstacle: 2.0027, average_visibility: 6.5971, dispersion: 1.7677, characteristic_dimension: 5.1227, tortuosity: 1.0693, score: 0.4118}
  - name: wall_gap-medium-028
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 67
    start: {position: [43.177, 41.46], heading: 3.089}
    target: {center: [9.249, 34.088], radius: 2.0}
    obstacles:
      - {center: [28.839, 30.312], radius: 3.0}
      - {center: [29.476, 27.381], radius: 3.0}
      - {center: [30.113, 24.449], radius: 3.0}
      - {center: [30.75, 21.518], radius: 3.0}
      - {center: [31.387, 18.586], radius: 3.0}
      - {center: [32.024, 15.655], radius: 3.0}
      - {center: [32.661, 12.723], radius: 3.0}
      - {center: [33.298, 9.791], radius: 3.0}
      - {center: [33.935, 6.86], radius: 3.0}
      - {center: [34.572, 3.928], radius: 3.0}
      - {center: [35.209, 0.997], radius: 3.0}
      - {center: [25.441, 45.948], radius: 3.0}
      - {center: [24.804, 48.879], radius: 3.0}
    oracle: {waypoints: [[43.177, 41.46], [9.249, 34.088]], planned_length: 34.7197, driven_length: 33.4009, optimal_time: 11.1336, step_limit: 67, oracle_steps: 34, min_clearance: 4.977, buffer: 1.0}
    metrics: {closest_obstacle: 4.8502, average_visibility: 6.9251, dispersion: 1.3571, characteristic_dimension: 10.4694, tortuosity: 1.0, score: 0.1784}
  - name: wall_gap-medium-029
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 78
    start: {position: [6.097, 12.111], heading: 0.854}
    target: {center: [30.801, 35.21], radius: 2.0}
    obstacles:
      - {center: [8.658, 35.129], radius: 3.0}
      - {center: [6.609, 37.32], radius: 3.0}
      - {center: [4.56, 39.511], radius: 3.0}
      - {center: [2.511, 41.702], radius: 3.0}
      - {center: [0.462, 43.894], radius: 3.0}
      - {center: [16.171, 27.094], radius: 3.0}
      - {center: [18.22, 24.903], radius: 3.0}
      - {center: [20.269, 22.711], radius: 3.0}
      - {center: [22.317, 20.52], radius: 3.0}
      - {center: [24.366, 18.329], radius: 3.0}
      - {center: [26.415, 16.137], radius: 3.0}
      - {center: [28.464, 13.946], radius: 3.0}
      - {center: [30.513, 11.755], radius: 3.0}
      - {center: [32.562, 9.563], radius: 3.0}
      - {center: [34.611, 7.372], radius: 3.0}
      - {center: [36.66, 5.181], radius: 3.0}
      - {center: [38.709, 2.99], radius: 3.0}
      - {center: [40.758, 0.798], radius: 3.0}
    oracle: {waypoints: [[6.097, 12.111], [11.625, 29.625], [17.125, 35.125], [30.801, 35.21]], planned_length: 39.8201, driven_length: 38.6265, optimal_time: 12.8755, step_limit: 78, oracle_steps: 40, min_clearance: 1.9779, buffer: 0.5}
    metrics: {closest_obstacle: 2.0056, average_visibility: 6.6169, dispersion: 1.913, characteristic_dimension: 5.0069, tortuosity: 1.1774, score: 0.434}
  - name: wall_gap-medium-030
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 57
    start: {position: [44.854, 20.107], heading: -2.872}
    target: {center: [14.771, 17.069], radius: 2.0}
    obstacles:
      - {center: [29.614, 9.912], radius: 3.0}
      - {center: [29.916, 6.927], radius: 3.0}
      - {center: [30.217, 3.942], radius: 3.0}
      - {center: [30.518, 0.958], radius: 3.0}
      - {center: [28.006, 25.831], radius: 3.0}
      - {center: [27.705, 28.816], radius: 3.0}
      - {center: [27.403, 31.801], radius: 3.0}
      - {center: [27.102, 34.785], radius: 3.0}
      - {center: [26.8, 37.77], radius: 3.0}
      - {center: [26.499, 40.755], radius: 3.0}
      - {center: [26.198, 43.74], radius: 3.0}
      - {center: [25.896, 46.725], radius: 3.0}
      - {center: [25.595, 49.71], radius: 3.0}
    oracle: {waypoints: [[44.854, 20.107], [14.771, 17.069]], planned_length: 30.236, driven_length: 28.4695, optimal_time: 9.4898, step_limit: 57, oracle_steps: 29, min_clearance: 4.5215, buffer: 1.0}
    metrics: {closest_obstacle: 4.3881, average_visibility: 6.9005, dispersion: 1.6066, characteristic_dimension: 10.1435, tortuosity: 1.0, score: 0.2081}
  - name: wall_gap-medium-031
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 131
    start: {position: [38.343, 34.919], heading: -2.911}
    target: {center: [14.592, 15.108], radius: 2.0}
    obstacles:
      - {center: [48.233, 0.417], radius: 3.0}
      - {center: [41.507, 8.48], radius: 3.0}
      - {center: [39.586, 10.784], radius: 3.0}
      - {center: [37.664, 13.088], radius: 3.0}
      - {center: [35.742, 15.392], radius: 3.0}
      - {center: [33.821, 17.695], radius: 3.0}
      - {center: [31.899, 19.999], radius: 3.0}
      - {center: [29.977, 22.303], radius: 3.0}
      - {center: [28.056, 24.607], radius: 3.0}
      - {center: [26.134, 26.91], radius: 3.0}
      - {center: [24.213, 29.214], radius: 3.0}
      - {center: [22.291, 31.518], radius: 3.0}
      - {center: [20.369, 33.822], radius: 3.0}
      - {center: [18.448, 36.126], radius: 3.0}
      - {center: [16.526, 38.429], radius: 3.0}
      - {center: [14.605, 40.733], radius: 3.0}
      - {center: [12.683, 43.037], radius: 3.0}
      - {center: [10.761, 45.341], radius: 3.0}
      - {center: [8.84, 47.644], radius: 3.0}
      - {center: [6.918, 49.948], radius: 3.0}
    oracle: {waypoints: [[38.343, 34.919], [46.625, 9.125], [46.375, 6.625], [44.875, 4.625], [42.625, 3.375], [40.375, 3.375], [14.592, 15.108]], planned_length: 65.2545, driven_length: 65.0025, optimal_time: 21.6675, step_limit: 131, oracle_steps: 69, min_clearance: 1.9089, buffer: 0.5}
    metrics: {closest_obstacle: 2.0058, average_visibility: 6.3297, dispersion: 2.0837, characteristic_dimension: 4.5361, tortuosity: 2.1098, score: 0.5301}
  - name: wall_gap-medium-032
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 91
    start: {position: [11.727, 20.012], heading: 0.502}
    target: {center: [44.626, 22.209], radius: 2.0}
    obstacles:
      - {center: [31.715, 11.458], radius: 3.0}
      - {center: [31.515, 14.451], radius: 3.0}
      - {center: [31.315, 17.444], radius: 3.0}
      - {center: [31.115, 20.438], radius: 3.0}
      - {center: [30.915, 23.431], radius: 3.0}
      - {center: [30.715, 26.424], radius: 3.0}
      - {center: [30.515, 29.418], radius: 3.0}
      - {center: [30.315, 32.411], radius: 3.0}
      - {center: [30.115, 35.404], radius: 3.0}
      - {center: [29.915, 38.398], radius: 3.0}
      - {center: [29.715, 41.391], radius: 3.0}
      - {center: [29.515, 44.384], radius: 3.0}
      - {center: [29.315, 47.378], radius: 3.0}
      - {center: [32.415, 0.981], radius: 3.0}
    oracle: {waypoints: [[11.727, 20.012], [29.375, 6.875], [31.375, 6.375], [33.625, 6.625], [35.625, 8.125], [44.626, 22.209]], planned_length: 45.5407, driven_length: 45.3359, optimal_time: 15.112, step_limit: 91, oracle_steps: 48, min_clearance: 1.8504, buffer: 0.5}
    metrics: {closest_obstacle: 2.013, average_visibility: 6.5112, dispersion: 1.8478, characteristic_dimension: 4.5228, tortuosity: 1.3812, score: 0.469}
  - name: wall_gap-medium-033
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 69
    start: {position: [29.119, 37.453], heading: -1.725}
    target: {center: [13.398, 5.717], radius: 2.0}
    obstacles:
      - {center: [30.27, 17.628], radius: 3.0}
      - {center: [32.958, 16.296], radius: 3.0}
      - {center: [35.646, 14.964], radius: 3.0}
      - {center: [38.334, 13.633], radius: 3.0}
      - {center: [41.023, 12.301], radius: 3.0}
      - {center: [43.711, 10.969], radius: 3.0}
      - {center: [46.399, 9.638], radius: 3.0}
      - {center: [49.087, 8.306], radius: 3.0}
      - {center: [15.932, 24.73], radius: 3.0}
      - {center: [13.244, 26.061], radius: 3.0}
      - {center: [10.556, 27.393], radius: 3.0}
      - {center: [7.868, 28.725], radius: 3.0}
      - {center: [5.179, 30.056], radius: 3.0}
      - {center: [2.491, 31.388], radius: 3.0}
    oracle: {waypoints: [[29.119, 37.453], [13.398, 5.717]], planned_length: 35.4164, driven_length: 34.3641, optimal_time: 11.4547, step_limit: 69, oracle_steps: 35, min_clearance: 3.2961, buffer: 1.0}
    metrics: {closest_obstacle: 3.1692, average_visibility: 6.8663, dispersion: 1.049, characteristic_dimension: 10.0637, tortuosity: 1.0, score: 0.2409}
  - name: wall_gap-medium-034
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 59
    start: {position: [32.003, 36.915], heading: -2.167}
    target: {center: [9.654, 15.458], radius: 2.0}
    obstacles:
      - {center: [25.5, 19.18], radius: 3.0}
      - {center: [27.578, 17.016], radius: 3.0}
      - {center: [29.655, 14.852], radius: 3.0}
      - {center: [31.733, 12.688], radius: 3.0}
      - {center: [33.811, 10.524], radius: 3.0}
      - {center: [35.888, 8.36], radius: 3.0}
      - {center: [37.966, 6.196], radius: 3.0}
      - {center: [40.044, 4.032], radius: 3.0}
      - {center: [42.121, 1.867], radius: 3.0}
      - {center: [14.419, 30.722], radius: 3.0}
      - {center: [12.342, 32.886], radius: 3.0}
      - {center: [10.264, 35.05], radius: 3.0}
      - {center: [8.186, 37.215], radius: 3.0}
      - {center: [6.109, 39.379], radius: 3.0}
      - {center: [4.031, 41.543], radius: 3.0}
      - {center: [1.953, 43.707], radius: 3.0}
    oracle: {waypoints: [[32.003, 36.915], [9.654, 15.458]], planned_length: 30.9819, driven_length: 29.4445, optimal_time: 9.8148, step_limit: 59, oracle_steps: 30, min_clearance: 4.8536, buffer: 1.0}
    metrics: {closest_obstacle: 4.7107, average_visibility: 6.9179, dispersion: 1.408, characteristic_dimension: 10.0058, tortuosity: 1.0, score: 0.1934}
  - name: wall_gap-medium-035
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 59
    start: {position: [15.893, 13.653], heading: 0.648}
    target: {center: [29.324, 41.336], radius: 2.0}
    obstacles:
      - {center: [14.782, 30.034], radius: 3.0}
      - {center: [12.083, 31.344], radius: 3.0}
      - {center: [9.384, 32.653], radius: 3.0}
      - {center: [6.685, 33.963], radius: 3.0}
      - {center: [3.986, 35.273], radius: 3.0}
      - {center: [1.287, 36.582], radius: 3.0}
      - {center: [29.177, 23.05], radius: 3.0}
      - {center: [31.876, 21.74], radius: 3.0}
      - {center: [34.575, 20.431], radius: 3.0}
      - {center: [37.274, 19.121], radius: 3.0}
      - {center: [39.973, 17.812], radius: 3.0}
      - {center: [42.673, 16.502], radius: 3.0}
      - {center: [45.372, 15.193], radius: 3.0}
      - {center: [48.071, 13.883], radius: 3.0}
    oracle: {waypoints: [[15.893, 13.653], [29.324, 41.336]], planned_length: 30.7691, driven_length: 29.1594, optimal_time: 9.7198, step_limit: 59, oracle_steps: 30, min_clearance: 4.638, buffer: 1.0}
    metrics: {closest_obstacle: 4.8505, average_visibility: 6.9182, dispersion: 1.472, characteristic_dimension: 10.0514, tortuosity: 1.0, score: 0.1891}
  - name: wall_gap-medium-036
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 119
    start: {position: [43.892, 22.257], heading: -2.663}
    target: {center: [13.607, 18.829], radius: 2.0}
    obstacles:
      - {center: [25.901, 38.918], radius: 3.0}
      - {center: [26.239, 35.937], radius: 3.0}
      - {center: [26.576, 32.956], radius: 3.0}
      - {center: [26.914, 29.975], radius: 3.0}
      - {center: [27.251, 26.994], radius: 3.0}
      - {center: [27.589, 24.013], radius: 3.0}
      - {center: [27.926, 21.032], radius: 3.0}
      - {center: [28.263, 18.051], radius: 3.0}
      - {center: [28.601, 15.07], radius: 3.0}
      - {center: [28.938, 12.09], radius: 3.0}
      - {center: [29.276, 9.109], radius: 3.0}
      - {center: [29.613, 6.128], radius: 3.0}
      - {center: [29.951, 3.147], radius: 3.0}
      - {center: [30.288, 0.166], radius: 3.0}
      - {center: [24.72, 49.352], radius: 3.0}
    oracle: {waypoints: [[43.892, 22.257], [29.625, 42.375], [28.125, 43.625], [25.375, 44.125], [22.875, 43.125], [13.625, 31.875], [13.607, 18.829]], planned_length: 59.7141, driven_length: 59.3083, optimal_time: 19.7694, step_limit: 119, oracle_steps: 63, min_clearance: 1.8062, buffer: 0.5}
    metrics: {closest_obstacle: 2.0095, average_visibility: 6.5894, dispersion: 1.4583, characteristic_dimension: 4.5514, tortuosity: 1.9592, score: 0.4994}
  - name: wall_gap-medium-037
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 61
    start: {position: [12.052, 12.127], heading: 1.738}
    target: {center: [15.631, 43.261], radius: 2.0}
    obstacles:
      - {center: [6.131, 31.269], radius: 3.0}
      - {center: [3.151, 31.612], radius: 3.0}
      - {center: [0.171, 31.955], radius: 3.0}
      - {center: [22.027, 29.442], radius: 3.0}
      - {center: [25.007, 29.1], radius: 3.0}
      - {center: [27.987, 28.757], radius: 3.0}
      - {center: [30.968, 28.415], radius: 3.0}
      - {center: [33.948, 28.072], radius: 3.0}
      - {center: [36.929, 27.73], radius: 3.0}
      - {center: [39.909, 27.387], radius: 3.0}
      - {center: [42.889, 27.045], radius: 3.0}
      - {center: [45.87, 26.702], radius: 3.0}
      - {center: [48.85, 26.359], radius: 3.0}
    oracle: {waypoints: [[12.052, 12.127], [15.631, 43.261]], planned_length: 31.339, driven_length: 30.3874, optimal_time: 10.1291, step_limit: 61, oracle_steps: 31, min_clearance: 4.9762, buffer: 1.0}
    metrics: {closest_obstacle: 4.9326, average_visibility: 6.9183, dispersion: 1.5118, characteristic_dimension: 10.1822, tortuosity: 1.0, score: 0.1847}
  - name: wall_gap-medium-038
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 69
    start: {position: [42.58, 14.157], heading: 1.871}
    target: {center: [25.014, 41.736], radius: 2.0}
    obstacles:
      - {center: [34.891, 28.217], radius: 3.0}
      - {center: [32.361, 26.605], radius: 3.0}
      - {center: [29.83, 24.993], radius: 3.0}
      - {center: [27.3, 23.382], radius: 3.0}
      - {center: [24.77, 21.77], radius: 3.0}
      - {center: [22.239, 20.158], radius: 3.0}
      - {center: [19.709, 18.547], radius: 3.0}
      - {center: [17.179, 16.935], radius: 3.0}
      - {center: [14.648, 15.323], radius: 3.0}
      - {center: [12.118, 13.712], radius: 3.0}
      - {center: [9.588, 12.1], radius: 3.0}
      - {center: [7.057, 10.488], radius: 3.0}
      - {center: [4.527, 8.877], radius: 3.0}
      - {center: [1.997, 7.265], radius: 3.0}
      - {center: [44.169, 34.126], radius: 3.0}
      - {center: [46.699, 35.738], radius: 3.0}
      - {center: [49.229, 37.349], radius: 3.0}
    oracle: {waypoints: [[42.58, 14.157], [39.625, 30.375], [38.375, 31.875], [25.014, 41.736]], planned_length: 35.0435, driven_length: 34.2109, optimal_time: 11.4036, step_limit: 69, oracle_steps: 35, min_clearance: 1.9659, buffer: 0.5}
    metrics: {closest_obstacle: 2.0126, average_visibility: 6.5551, dispersion: 1.9155, characteristic_dimension: 5.1485, tortuosity: 1.0717, score: 0.4163}
  - name: wall_gap-medium-039
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 115
    start: {position: [7.166, 8.603], heading: 1.331}
    target: {center: [5.066, 39.543], radius: 2.0}
    obstacles:
      - {center: [22.757, 27.617], radius: 3.0}
      - {center: [19.764, 27.414], radius: 3.0}
      - {center: [16.771, 27.211], radius: 3.0}
      - {center: [13.778, 27.008], radius: 3.0}
      - {center: [10.785, 26.805], radius: 3.0}
      - {center: [7.792, 26.601], radius: 3.0}
      - {center: [4.799, 26.398], radius: 3.0}
      - {center: [1.805, 26.195], radius: 3.0}
      - {center: [33.732, 28.362], radius: 3.0}
      - {center: [36.725, 28.566], radius: 3.0}
      - {center: [39.718, 28.769], radius: 3.0}
      - {center: [42.711, 28.972], radius: 3.0}
      - {center: [45.704, 29.175], radius: 3.0}
      - {center: [48.698, 29.378], radius: 3.0}
    oracle: {waypoints: [[7.166, 8.603], [26.125, 23.875], [27.125, 24.875], [27.875, 27.125], [27.625, 29.375], [26.625, 30.875], [16.875, 39.625], [5.066, 39.543]], planned_length: 57.1074, driven_length: 57.1354, optimal_time: 19.0451, step_limit: 115, oracle_steps: 59, min_clearance: 2.0542, buffer: 0.5}
    metrics: {closest_obstacle: 2.0082, average_visibility: 6.6114, dispersion: 1.4174, characteristic_dimension: 5.0232, tortuosity: 1.8415, score: 0.4827}
  - name: wall_gap-medium-040
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 90
    start: {position: [43.531, 8.086], heading: 2.269}
    target: {center: [22.044, 33.064], radius: 2.0}
    obstacles:
      - {center: [40.767, 25.917], radius: 3.0}
      - {center: [38.493, 23.961], radius: 3.0}
      - {center: [36.219, 22.004], radius: 3.0}
      - {center: [33.944, 20.048], radius: 3.0}
      - {center: [31.67, 18.092], radius: 3.0}
      - {center: [29.396, 16.135], radius: 3.0}
      - {center: [27.122, 14.179], radius: 3.0}
      - {center: [24.847, 12.222], radius: 3.0}
      - {center: [22.573, 10.266], radius: 3.0}
      - {center: [20.299, 8.309], radius: 3.0}
      - {center: [18.024, 6.353], radius: 3.0}
      - {center: [15.75, 4.396], radius: 3.0}
      - {center: [13.476, 2.44], radius: 3.0}
      - {center: [11.202, 0.484], radius: 3.0}
      - {center: [48.727, 32.765], radius: 3.0}
    oracle: {waypoints: [[43.531, 8.086], [45.875, 26.375], [45.375, 28.125], [43.875, 30.125], [35.375, 33.125], [22.044, 33.064]], planned_length: 45.1036, driven_length: 44.8326, optimal_time: 14.9442, step_limit: 90, oracle_steps: 47, min_clearance: 1.8314, buffer: 0.5}
    metrics: {closest_obstacle: 2.0039, average_visibility: 6.3999, dispersion: 2.3516, characteristic_dimension: 4.5262, tortuosity: 1.3689, score: 0.4838}
  - name: wall_gap-medium-041
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 72
    start: {position: [18.734, 12.827], heading: 1.471}
    target: {center: [23.361, 43.818], radius: 2.0}
    obstacles:
      - {center: [6.494, 33.372], radius: 3.0}
      - {center: [3.527, 33.815], radius: 3.0}
      - {center: [0.56, 34.258], radius: 3.0}
      - {center: [17.374, 31.748], radius: 3.0}
      - {center: [20.341, 31.305], radius: 3.0}
      - {center: [23.308, 30.862], radius: 3.0}
      - {center: [26.275, 30.419], radius: 3.0}
      - {center: [29.242, 29.976], radius: 3.0}
      - {center: [32.209, 29.533], radius: 3.0}
      - {center: [35.176, 29.09], radius: 3.0}
      - {center: [38.144, 28.647], radius: 3.0}
      - {center: [41.111, 28.204], radius: 3.0}
      - {center: [44.078, 27.761], radius: 3.0}
      - {center: [47.045, 27.318], radius: 3.0}
    oracle: {waypoints: [[18.734, 12.827], [12.375, 30.875], [12.375, 31.625], [12.375, 31.875], [12.375, 33.125], [13.375, 34.875], [23.125, 43.875], [23.361, 43.818]], planned_length: 36.9127, driven_length: 35.9172, optimal_time: 11.9724, step_limit: 72, oracle_steps: 37, min_clearance: 1.9716, buffer: 0.5}
    metrics: {closest_obstacle: 1.9993, average_visibility: 6.5163, dispersion: 1.9597, characteristic_dimension: 5.1093, tortuosity: 1.178, score: 0.4365}
  - name: wall_gap-medium-042
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 65
    start: {position: [40.786, 31.232], heading: -2.922}
    target: {center: [8.115, 22.317], radius: 2.0}
    obstacles:
      - {center: [25.751, 16.894], radius: 3.0}
      - {center: [26.54, 14.0], radius: 3.0}
      - {center: [27.33, 11.106], radius: 3.0}
      - {center: [28.12, 8.212], radius: 3.0}
      - {center: [28.91, 5.317], radius: 3.0}
      - {center: [29.699, 2.423], radius: 3.0}
      - {center: [21.539, 32.33], radius: 3.0}
      - {center: [20.749, 35.224], radius: 3.0}
      - {center: [19.959, 38.118], radius: 3.0}
      - {center: [19.169, 41.012], radius: 3.0}
      - {center: [18.38, 43.907], radius: 3.0}
      - {center: [17.59, 46.801], radius: 3.0}
      - {center: [16.8, 49.695], radius: 3.0}
    oracle: {waypoints: [[40.786, 31.232], [8.115, 22.317]], planned_length: 33.8655, driven_length: 32.4961, optimal_time: 10.832, step_limit: 65, oracle_steps: 33, min_clearance: 3.0817, buffer: 1.0}
    metrics: {closest_obstacle: 3.1268, average_visibility: 6.8615, dispersion: 0.9781, characteristic_dimension: 10.1515, tortuosity: 1.0, score: 0.2392}
  - name: wall_gap-medium-043
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 74
    start: {position: [30.134, 16.321], heading: 1.505}
    target: {center: [17.812, 43.876], radius: 2.0}
    obstacles:
      - {center: [28.186, 31.72], radius: 3.0}
      - {center: [25.447, 30.495], radius: 3.0}
      - {center: [22.709, 29.27], radius: 3.0}
      - {center: [19.97, 28.046], radius: 3.0}
      - {center: [17.232, 26.821], radius: 3.0}
      - {center: [14.493, 25.596], radius: 3.0}
      - {center: [11.754, 24.371], radius: 3.0}
      - {center: [9.016, 23.147], radius: 3.0}
      - {center: [6.277, 21.922], radius: 3.0}
      - {center: [3.538, 20.697], radius: 3.0}
      - {center: [0.8, 19.473], radius: 3.0}
      - {center: [38.228, 36.21], radius: 3.0}
      - {center: [40.966, 37.435], radius: 3.0}
      - {center: [43.705, 38.66], radius: 3.0}
      - {center: [46.444, 39.884], radius: 3.0}
      - {center: [49.182, 41.109], radius: 3.0}
    oracle: {waypoints: [[30.134, 16.321], [33.375, 32.125], [32.625, 34.375], [23.125, 43.875], [17.812, 43.876]], planned_length: 37.2526, driven_length: 36.7859, optimal_time: 12.262, step_limit: 74, oracle_steps: 38, min_clearance: 1.9317, buffer: 0.5}
    metrics: {closest_obstacle: 2.002, average_visibility: 6.5334, dispersion: 2.1457, characteristic_dimension: 5.0038, tortuosity: 1.2342, score: 0.4502}
  - name: wall_gap-medium-044
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 86
    start: {position: [34.95, 11.986], heading: 2.434}
    target: {center: [13.795, 35.272], radius: 2.0}
    obstacles:
      - {center: [8.566, 11.807], radius: 3.0}
      - {center: [6.345, 9.789], radius: 3.0}
      - {center: [4.125, 7.772], radius: 3.0}
      - {center: [1.904, 5.755], radius: 3.0}
      - {center: [16.707, 19.203], radius: 3.0}
      - {center: [18.928, 21.22], radius: 3.0}
      - {center: [21.148, 23.238], radius: 3.0}
      - {center: [23.369, 25.255], radius: 3.0}
      - {center: [25.589, 27.272], radius: 3.0}
      - {center: [27.81, 29.29], radius: 3.0}
      - {center: [30.03, 31.307], radius: 3.0}
      - {center: [32.251, 33.324], radius: 3.0}
      - {center: [34.471, 35.341], radius: 3.0}
      - {center: [36.692, 37.359], radius: 3.0}
      - {center: [38.912, 39.376], radius: 3.0}
      - {center: [41.133, 41.393], radius: 3.0}
      - {center: [43.353, 43.411], radius: 3.0}
      - {center: [45.574, 45.428], radius: 3.0}
      - {center: [47.794, 47.445], radius: 3.0}
    oracle: {waypoints: [[34.95, 11.986], [14.875, 14.375], [13.375, 15.375], [12.125, 16.875], [11.625, 18.875], [11.875, 21.125], [13.795, 35.272]], planned_length: 42.5741, driven_length: 42.6475, optimal_time: 14.2158, step_limit: 86, oracle_steps: 44, min_clearance: 2.0833, buffer: 0.5}
    metrics: {closest_obstacle: 2.0099, average_visibility: 6.5195, dispersion: 1.7209, characteristic_dimension: 5.0096, tortuosity: 1.3532, score: 0.4539}
  - name: wall_gap-medium-045
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 83
    start: {position: [11.632, 40.844], heading: -0.653}
    target: {center: [30.42, 13.378], radius: 2.0}
    obstacles:
      - {center: [16.838, 22.755], radius: 3.0}
      - {center: [19.314, 24.449], radius: 3.0}
      - {center: [21.79, 26.143], radius: 3.0}
      - {center: [24.266, 27.837], radius: 3.0}
      - {center: [26.742, 29.53], radius: 3.0}
      - {center: [29.218, 31.224], radius: 3.0}
      - {center: [31.694, 32.918], radius: 3.0}
      - {center: [34.171, 34.612], radius: 3.0}
      - {center: [36.647, 36.305], radius: 3.0}
      - {center: [39.123, 37.999], radius: 3.0}
      - {center: [41.599, 39.693], radius: 3.0}
      - {center: [44.075, 41.387], radius: 3.0}
      - {center: [46.551, 43.08], radius: 3.0}
      - {center: [49.027, 44.774], radius: 3.0}
      - {center: [7.759, 16.545], radius: 3.0}
      - {center: [5.282, 14.851], radius: 3.0}
      - {center: [2.806, 13.157], radius: 3.0}
      - {center: [0.33, 11.464], radius: 3.0}
    oracle: {waypoints: [[11.632, 40.844], [11.625, 22.375], [12.375, 20.125], [19.125, 13.375], [30.42, 13.378]], planned_length: 41.6817, driven_length: 41.2258, optimal_time: 13.7419, step_limit: 83, oracle_steps: 44, min_clearance: 2.2299, buffer: 0.5}
    metrics: {closest_obstacle: 2.0161, average_visibility: 6.6288, dispersion: 1.631, characteristic_dimension: 5.1678, tortuosity: 1.2526, score: 0.4335}
  - name: wall_gap-medium-046
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 134
    start: {position: [25.931, 33.292], heading: -1.296}
    target: {center: [39.303, 5.861], radius: 2.0}
    obstacles:
      - {center: [12.877, 7.475], radius: 3.0}
      - {center: [15.574, 8.789], radius: 3.0}
      - {center: [18.27, 10.104], radius: 3.0}
      - {center: [20.967, 11.418], radius: 3.0}
      - {center: [23.664, 12.733], radius: 3.0}
      - {center: [26.36, 14.047], radius: 3.0}
      - {center: [29.057, 15.362], radius: 3.0}
      - {center: [31.754, 16.676], radius: 3.0}
      - {center: [34.45, 17.991], radius: 3.0}
      - {center: [37.147, 19.305], radius: 3.0}
      - {center: [39.844, 20.62], radius: 3.0}
      - {center: [42.54, 21.935], radius: 3.0}
      - {center: [45.237, 23.249], radius: 3.0}
      - {center: [47.934, 24.564], radius: 3.0}
      - {center: [3.439, 2.874], radius: 3.0}
      - {center: [0.742, 1.559], radius: 3.0}
    oracle: {waypoints: [[25.931, 33.292], [8.125, 9.625], [7.875, 7.875], [7.875, 6.125], [8.875, 4.375], [10.125, 3.125], [12.125, 2.375], [13.875, 2.375], [39.303, 5.861]], planned_length: 66.4702, driven_length: 66.7213, optimal_time: 22.2404, step_limit: 134, oracle_steps: 69, min_clearance: 1.834, buffer: 0.5}
    metrics: {closest_obstacle: 2.0022, average_visibility: 6.181, dispersion: 2.3221, characteristic_dimension: 4.4759, tortuosity: 2.1782, score: 0.5445}
  - name: wall_gap-medium-047
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 93
    start: {position: [26.129, 41.576], heading: -1.788}
    target: {center: [27.21, 6.95], radius: 2.0}
    obstacles:
      - {center: [47.419, 25.675], radius: 3.0}
      - {center: [36.924, 25.347], radius: 3.0}
      - {center: [33.926, 25.253], radius: 3.0}
      - {center: [30.927, 25.16], radius: 3.0}
      - {center: [27.929, 25.066], radius: 3.0}
      - {center: [24.93, 24.972], radius: 3.0}
      - {center: [21.931, 24.878], radius: 3.0}
      - {center: [18.933, 24.785], radius: 3.0}
      - {center: [15.934, 24.691], radius: 3.0}
      - {center: [12.936, 24.597], radius: 3.0}
      - {center: [9.937, 24.504], radius: 3.0}
      - {center: [6.939, 24.41], radius: 3.0}
      - {center: [3.94, 24.316], radius: 3.0}
      - {center: [0.942, 24.223], radius: 3.0}
    oracle: {waypoints: [[26.129, 41.576], [41.125, 28.375], [42.125, 25.875], [41.625, 23.125], [39.875, 21.125], [27.21, 6.95]], planned_length: 47.1326, driven_length: 46.4429, optimal_time: 15.481, step_limit: 93, oracle_steps: 49, min_clearance: 1.7461, buffer: 0.5}
    metrics: {closest_obstacle: 2.0012, average_visibility: 6.5443, dispersion: 1.6316, characteristic_dimension: 4.5071, tortuosity: 1.3605, score: 0.4612}
  - name: wall_gap-medium-048
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 63
    start: {position: [7.033, 41.544], heading: -1.724}
    target: {center: [11.49, 9.271], radius: 2.0}
    obstacles:
      - {center: [16.733, 29.099], radius: 3.0}
      - {center: [19.705, 29.51], radius: 3.0}
      - {center: [22.677, 29.92], radius: 3.0}
      - {center: [25.649, 30.33], radius: 3.0}
      - {center: [28.62, 30.741], radius: 3.0}
      - {center: [31.592, 31.151], radius: 3.0}
      - {center: [34.564, 31.562], radius: 3.0}
      - {center: [37.536, 31.972], radius: 3.0}
      - {center: [40.508, 32.382], radius: 3.0}
      - {center: [43.479, 32.793], radius: 3.0}
      - {center: [46.451, 33.203], radius: 3.0}
      - {center: [49.423, 33.613], radius: 3.0}
      - {center: [0.884, 26.911], radius: 3.0}
    oracle: {waypoints: [[7.033, 41.544], [11.49, 9.271]], planned_length: 32.5793, driven_length: 31.3798, optimal_time: 10.4599, step_limit: 63, oracle_steps: 32, min_clearance: 4.9698, buffer: 1.0}
    metrics: {closest_obstacle: 4.9063, average_visibility: 6.9209, dispersion: 1.4242, characteristic_dimension: 10.2622, tortuosity: 1.0, score: 0.182}
  - name: wall_gap-medium-049
    dim: 2
    family: wall_gap
    tier: medium
    step_limit: 59
    start: {position: [38.03, 12.806], heading: 2.686}
    target: {center: [8.465, 20.296], radius: 2.0}
    obstacles:
      - {center: [22.098, 7.723], radius: 3.0}
      - {center: [21.362, 4.815], radius: 3.0}
      - {center: [20.625, 1.907], radius: 3.0}
      - {center: [26.027, 23.233], radius: 3.0}
      - {center: [26.764, 26.141], radius: 3.0}
      - {center: [27.501, 29.049], radius: 3.0}
      - {center: [28.238, 31.958], radius: 3.0}
      - {center: [28.974, 34.866], radius: 3.0}
      - {center: [29.711, 37.774], radius: 3.0}
      - {center: [30.448, 40.682], radius: 3.0}
      - {center: [31.184, 43.59], radius: 3.0}
      - {center: [31.921, 46.498], radius: 3.0}
      - {center: [32.658, 49.406], radius: 3.0}
    oracle: {waypoints: [[38.03, 12.806], [8.465, 20.296]], planned_length: 30.499, driven_length: 29.4458, optimal_time: 9.8153, step_limit: 59, oracle_steps: 30, min_clearance: 4.0586, buffer: 1.0}
    metrics: {closest_obstacle: 4.1602, average_visibility: 6.9041, dispersion: 1.4146, characteristic_dimension: 10.2958, tortuosity: 1.0, score: 0.2087}
