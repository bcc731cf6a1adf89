layouts:
  - name: cup-easy-000
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [14.868, 36.688], heading: -1.154}
    target: {center: [31.239, 11.457], radius: 2.0}
    obstacles:
      - {center: [20.263, 19.835], radius: 1.5}
      - {center: [19.718, 20.674], radius: 1.5}
      - {center: [26.974, 24.189], radius: 1.5}
      - {center: [26.429, 25.028], radius: 1.5}
      - {center: [20.807, 18.996], radius: 1.5}
      - {center: [21.925, 19.722], radius: 1.5}
      - {center: [23.044, 20.448], radius: 1.5}
      - {center: [24.162, 21.173], radius: 1.5}
      - {center: [25.281, 21.899], radius: 1.5}
      - {center: [26.399, 22.625], radius: 1.5}
      - {center: [27.518, 23.351], radius: 1.5}
    oracle: {waypoints: [[14.868, 36.688], [29.625, 28.875], [31.875, 25.875], [32.5, 23.875], [31.239, 11.457]], planned_length: 35.0249, driven_length: 34.285, optimal_time: 11.4283, step_limit: 69, oracle_steps: 37, min_clearance: 3.1942, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3651, average_visibility: 6.811, dispersion: 1.2113, characteristic_dimension: 10.3992, tortuosity: 1.1645, trap_depth: 2.5443, score: 0.2786}
  - name: cup-easy-001
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [33.735, 39.465], heading: -1.456}
    target: {center: [25.445, 8.687], radius: 2.0}
    obstacles:
      - {center: [23.687, 23.077], radius: 1.5}
      - {center: [23.947, 24.043], radius: 1.5}
      - {center: [31.412, 20.997], radius: 1.5}
      - {center: [31.672, 21.962], radius: 1.5}
      - {center: [23.427, 22.112], radius: 1.5}
      - {center: [24.714, 21.765], radius: 1.5}
      - {center: [26.002, 21.418], radius: 1.5}
      - {center: [27.289, 21.071], radius: 1.5}
      - {center: [28.577, 20.725], radius: 1.5}
      - {center: [29.864, 20.378], radius: 1.5}
      - {center: [31.152, 20.031], radius: 1.5}
    oracle: {waypoints: [[33.735, 39.465], [36.625, 21.25], [35.625, 17.75], [27.125, 10.125], [25.445, 8.687]], planned_length: 35.7132, driven_length: 34.0554, optimal_time: 11.3518, step_limit: 69, oracle_steps: 36, min_clearance: 3.2394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1856, average_visibility: 6.8159, dispersion: 1.1389, characteristic_dimension: 10.1895, tortuosity: 1.1204, trap_depth: 2.2809, score: 0.2737}
  - name: cup-easy-002
    dim: 2
    family: cup
    tier: easy
    step_limit: 76
    start: {position: [9.474, 19.74], heading: 0.285}
    target: {center: [42.944, 17.042], radius: 2.0}
    obstacles:
      - {center: [29.296, 14.429], radius: 1.5}
      - {center: [28.299, 14.51], radius: 1.5}
      - {center: [29.939, 22.403], radius: 1.5}
      - {center: [28.942, 22.484], radius: 1.5}
      - {center: [30.293, 14.349], radius: 1.5}
      - {center: [30.4, 15.678], radius: 1.5}
      - {center: [30.507, 17.007], radius: 1.5}
      - {center: [30.614, 18.336], radius: 1.5}
      - {center: [30.721, 19.665], radius: 1.5}
      - {center: [30.828, 20.994], radius: 1.5}
      - {center: [30.935, 22.323], radius: 1.5}
    oracle: {waypoints: [[9.474, 19.74], [27.125, 9.625], [30.875, 9.375], [33.0, 10.125], [42.944, 17.042]], planned_length: 38.4687, driven_length: 37.9207, optimal_time: 12.6402, step_limit: 76, oracle_steps: 41, min_clearance: 3.4077, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3224, average_visibility: 6.832, dispersion: 1.0968, characteristic_dimension: 10.3545, tortuosity: 1.1456, trap_depth: 2.5257, score: 0.2748}
  - name: cup-easy-003
    dim: 2
    family: cup
    tier: easy
    step_limit: 77
    start: {position: [20.954, 9.107], heading: 0.84}
    target: {center: [32.245, 41.168], radius: 2.0}
    obstacles:
      - {center: [31.169, 25.455], radius: 1.5}
      - {center: [30.837, 24.512], radius: 1.5}
      - {center: [23.623, 28.112], radius: 1.5}
      - {center: [23.291, 27.169], radius: 1.5}
      - {center: [31.501, 26.398], radius: 1.5}
      - {center: [30.244, 26.841], radius: 1.5}
      - {center: [28.986, 27.284], radius: 1.5}
      - {center: [27.728, 27.727], radius: 1.5}
      - {center: [26.471, 28.17], radius: 1.5}
      - {center: [25.213, 28.613], radius: 1.5}
      - {center: [23.955, 29.056], radius: 1.5}
    oracle: {waypoints: [[20.954, 9.107], [18.375, 28.125], [19.625, 31.625], [30.125, 41.125], [32.245, 41.168]], planned_length: 39.1888, driven_length: 38.4517, optimal_time: 12.8172, step_limit: 77, oracle_steps: 43, min_clearance: 3.2034, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2443, average_visibility: 6.8385, dispersion: 1.038, characteristic_dimension: 10.2735, tortuosity: 1.1529, trap_depth: 0.0033, score: 0.2179}
  - name: cup-easy-004
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [40.067, 22.454], heading: -2.921}
    target: {center: [8.142, 18.662], radius: 2.0}
    obstacles:
      - {center: [22.417, 23.237], radius: 1.5}
      - {center: [23.41, 23.355], radius: 1.5}
      - {center: [23.361, 15.293], radius: 1.5}
      - {center: [24.354, 15.411], radius: 1.5}
      - {center: [21.424, 23.119], radius: 1.5}
      - {center: [21.582, 21.795], radius: 1.5}
      - {center: [21.739, 20.471], radius: 1.5}
      - {center: [21.896, 19.147], radius: 1.5}
      - {center: [22.053, 17.823], radius: 1.5}
      - {center: [22.211, 16.499], radius: 1.5}
      - {center: [22.368, 15.175], radius: 1.5}
    oracle: {waypoints: [[40.067, 22.454], [24.5, 28.25], [21.25, 28.125], [18.75, 27.375], [8.142, 18.662]], planned_length: 36.201, driven_length: 34.8335, optimal_time: 11.6112, step_limit: 70, oracle_steps: 37, min_clearance: 3.2743, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3456, average_visibility: 6.8287, dispersion: 1.1233, characteristic_dimension: 10.3523, tortuosity: 1.126, trap_depth: 2.2003, score: 0.2645}
  - name: cup-easy-005
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [20.596, 10.07], heading: 1.799}
    target: {center: [24.397, 41.627], radius: 2.0}
    obstacles:
      - {center: [26.475, 28.643], radius: 1.5}
      - {center: [26.356, 27.65], radius: 1.5}
      - {center: [18.533, 29.599], radius: 1.5}
      - {center: [18.413, 28.607], radius: 1.5}
      - {center: [26.595, 29.635], radius: 1.5}
      - {center: [25.271, 29.795], radius: 1.5}
      - {center: [23.947, 29.954], radius: 1.5}
      - {center: [22.623, 30.114], radius: 1.5}
      - {center: [21.3, 30.273], radius: 1.5}
      - {center: [19.976, 30.433], radius: 1.5}
      - {center: [18.652, 30.592], radius: 1.5}
    oracle: {waypoints: [[20.596, 10.07], [31.125, 26.125], [31.625, 29.875], [31.25, 31.5], [24.397, 41.627]], planned_length: 36.8783, driven_length: 35.8183, optimal_time: 11.9394, step_limit: 72, oracle_steps: 39, min_clearance: 3.3084, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3249, average_visibility: 6.8207, dispersion: 1.1812, characteristic_dimension: 10.3846, tortuosity: 1.1602, trap_depth: 2.4735, score: 0.2769}
  - name: cup-easy-006
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [9.646, 29.998], heading: -0.176}
    target: {center: [40.329, 21.172], radius: 2.0}
    obstacles:
      - {center: [27.155, 21.867], radius: 1.5}
      - {center: [26.193, 22.144], radius: 1.5}
      - {center: [29.366, 29.556], radius: 1.5}
      - {center: [28.405, 29.832], radius: 1.5}
      - {center: [28.116, 21.591], radius: 1.5}
      - {center: [28.484, 22.872], radius: 1.5}
      - {center: [28.853, 24.154], radius: 1.5}
      - {center: [29.221, 25.435], radius: 1.5}
      - {center: [29.59, 26.717], radius: 1.5}
      - {center: [29.959, 27.998], radius: 1.5}
      - {center: [30.327, 29.279], radius: 1.5}
    oracle: {waypoints: [[9.646, 29.998], [24.0, 17.625], [28.75, 16.625], [40.329, 21.172]], planned_length: 36.2446, driven_length: 35.2838, optimal_time: 11.7613, step_limit: 71, oracle_steps: 38, min_clearance: 3.2903, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2296, average_visibility: 6.8145, dispersion: 1.1507, characteristic_dimension: 10.2862, tortuosity: 1.1352, trap_depth: 0.0062, score: 0.2189}
  - name: cup-easy-007
    dim: 2
    family: cup
    tier: easy
    step_limit: 75
    start: {position: [29.781, 7.986], heading: 1.968}
    target: {center: [23.984, 40.117], radius: 2.0}
    obstacles:
      - {center: [30.366, 27.581], radius: 1.5}
      - {center: [30.544, 26.597], radius: 1.5}
      - {center: [22.493, 26.16], radius: 1.5}
      - {center: [22.671, 25.176], radius: 1.5}
      - {center: [30.189, 28.565], radius: 1.5}
      - {center: [28.876, 28.328], radius: 1.5}
      - {center: [27.564, 28.092], radius: 1.5}
      - {center: [26.252, 27.855], radius: 1.5}
      - {center: [24.94, 27.618], radius: 1.5}
      - {center: [23.628, 27.381], radius: 1.5}
      - {center: [22.316, 27.145], radius: 1.5}
    oracle: {waypoints: [[29.781, 7.986], [35.625, 26.375], [35.0, 30.0], [33.75, 32.125], [23.984, 40.117]], planned_length: 38.0584, driven_length: 37.1709, optimal_time: 12.3903, step_limit: 75, oracle_steps: 40, min_clearance: 3.4063, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3746, average_visibility: 6.8296, dispersion: 1.1299, characteristic_dimension: 10.409, tortuosity: 1.1657, trap_depth: 0.4037, score: 0.2252}
  - name: cup-easy-008
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [19.176, 8.056], heading: 1.185}
    target: {center: [24.356, 40.418], radius: 2.0}
    obstacles:
      - {center: [25.305, 27.202], radius: 1.5}
      - {center: [25.147, 26.215], radius: 1.5}
      - {center: [17.405, 28.466], radius: 1.5}
      - {center: [17.247, 27.479], radius: 1.5}
      - {center: [25.463, 28.19], radius: 1.5}
      - {center: [24.146, 28.4], radius: 1.5}
      - {center: [22.83, 28.611], radius: 1.5}
      - {center: [21.513, 28.822], radius: 1.5}
      - {center: [20.196, 29.032], radius: 1.5}
      - {center: [18.88, 29.243], radius: 1.5}
      - {center: [17.563, 29.454], radius: 1.5}
    oracle: {waypoints: [[19.176, 8.056], [29.875, 24.5], [30.375, 29.125], [24.356, 40.418]], planned_length: 37.067, driven_length: 35.6607, optimal_time: 11.8869, step_limit: 72, oracle_steps: 38, min_clearance: 3.3064, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.276, average_visibility: 6.8221, dispersion: 1.12, characteristic_dimension: 10.2913, tortuosity: 1.131, trap_depth: 0.315, score: 0.2234}
  - name: cup-easy-009
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [7.171, 24.027], heading: -0.249}
    target: {center: [36.828, 28.756], radius: 2.0}
    obstacles:
      - {center: [25.57, 22.943], radius: 1.5}
      - {center: [24.583, 22.785], radius: 1.5}
      - {center: [24.31, 30.843], radius: 1.5}
      - {center: [23.323, 30.685], radius: 1.5}
      - {center: [26.558, 23.1], radius: 1.5}
      - {center: [26.348, 24.417], radius: 1.5}
      - {center: [26.138, 25.733], radius: 1.5}
      - {center: [25.928, 27.05], radius: 1.5}
      - {center: [25.718, 28.367], radius: 1.5}
      - {center: [25.508, 29.683], radius: 1.5}
      - {center: [25.298, 31.0], radius: 1.5}
    oracle: {waypoints: [[7.171, 24.027], [21.5, 35.375], [26.5, 35.875], [28.125, 35.125], [36.828, 28.756]], planned_length: 35.8775, driven_length: 34.7233, optimal_time: 11.5744, step_limit: 70, oracle_steps: 39, min_clearance: 3.1986, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2315, average_visibility: 6.8029, dispersion: 1.2276, characteristic_dimension: 10.2475, tortuosity: 1.1947, trap_depth: 2.7712, score: 0.2945}
  - name: cup-easy-010
    dim: 2
    family: cup
    tier: easy
    step_limit: 76
    start: {position: [26.681, 42.631], heading: -1.327}
    target: {center: [19.481, 9.639], radius: 2.0}
    obstacles:
      - {center: [19.074, 23.021], radius: 1.5}
      - {center: [19.287, 23.998], radius: 1.5}
      - {center: [26.89, 21.315], radius: 1.5}
      - {center: [27.103, 22.292], radius: 1.5}
      - {center: [18.86, 22.044], radius: 1.5}
      - {center: [20.163, 21.76], radius: 1.5}
      - {center: [21.466, 21.475], radius: 1.5}
      - {center: [22.768, 21.191], radius: 1.5}
      - {center: [24.071, 20.907], radius: 1.5}
      - {center: [25.374, 20.622], radius: 1.5}
      - {center: [26.676, 20.338], radius: 1.5}
    oracle: {waypoints: [[26.681, 42.631], [14.5, 25.5], [13.875, 21.625], [14.625, 19.375], [19.481, 9.639]], planned_length: 38.1968, driven_length: 37.7334, optimal_time: 12.5778, step_limit: 76, oracle_steps: 41, min_clearance: 3.4018, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2717, average_visibility: 6.8298, dispersion: 1.1039, characteristic_dimension: 10.3191, tortuosity: 1.1311, trap_depth: 0.0206, score: 0.2156}
  - name: cup-easy-011
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [29.466, 12.176], heading: 2.124}
    target: {center: [21.546, 41.896], radius: 2.0}
    obstacles:
      - {center: [27.595, 29.54], radius: 1.5}
      - {center: [27.852, 28.574], radius: 1.5}
      - {center: [19.864, 27.48], radius: 1.5}
      - {center: [20.122, 26.514], radius: 1.5}
      - {center: [27.337, 30.507], radius: 1.5}
      - {center: [26.049, 30.163], radius: 1.5}
      - {center: [24.76, 29.82], radius: 1.5}
      - {center: [23.472, 29.477], radius: 1.5}
      - {center: [22.184, 29.133], radius: 1.5}
      - {center: [20.895, 28.79], radius: 1.5}
      - {center: [19.607, 28.446], radius: 1.5}
    oracle: {waypoints: [[29.466, 12.176], [32.875, 28.375], [32.625, 30.125], [31.625, 33.125], [21.875, 41.875], [21.546, 41.896]], planned_length: 34.9141, driven_length: 34.0919, optimal_time: 11.364, step_limit: 69, oracle_steps: 37, min_clearance: 3.2531, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3125, average_visibility: 6.8192, dispersion: 1.1773, characteristic_dimension: 10.3182, tortuosity: 1.1352, trap_depth: 0.0028, score: 0.2163}
  - name: cup-easy-012
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [39.888, 27.435], heading: -2.95}
    target: {center: [10.57, 15.996], radius: 2.0}
    obstacles:
      - {center: [21.799, 23.444], radius: 1.5}
      - {center: [22.731, 23.807], radius: 1.5}
      - {center: [24.707, 15.991], radius: 1.5}
      - {center: [25.639, 16.355], radius: 1.5}
      - {center: [20.867, 23.08], radius: 1.5}
      - {center: [21.352, 21.838], radius: 1.5}
      - {center: [21.837, 20.596], radius: 1.5}
      - {center: [22.321, 19.354], radius: 1.5}
      - {center: [22.806, 18.112], radius: 1.5}
      - {center: [23.291, 16.87], radius: 1.5}
      - {center: [23.775, 15.628], radius: 1.5}
    oracle: {waypoints: [[39.888, 27.435], [21.375, 28.625], [17.75, 27.0], [10.625, 16.625], [10.57, 15.996]], planned_length: 35.7411, driven_length: 34.7758, optimal_time: 11.5919, step_limit: 70, oracle_steps: 37, min_clearance: 3.0638, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2223, average_visibility: 6.8161, dispersion: 1.125, characteristic_dimension: 10.2311, tortuosity: 1.1357, trap_depth: 0.0206, score: 0.2198}
  - name: cup-easy-013
    dim: 2
    family: cup
    tier: easy
    step_limit: 74
    start: {position: [31.958, 41.795], heading: -1.768}
    target: {center: [26.9, 8.46], radius: 2.0}
    obstacles:
      - {center: [24.293, 22.738], radius: 1.5}
      - {center: [24.443, 23.727], radius: 1.5}
      - {center: [32.203, 21.538], radius: 1.5}
      - {center: [32.353, 22.527], radius: 1.5}
      - {center: [24.143, 21.749], radius: 1.5}
      - {center: [25.461, 21.549], radius: 1.5}
      - {center: [26.78, 21.349], radius: 1.5}
      - {center: [28.098, 21.149], radius: 1.5}
      - {center: [29.416, 20.949], radius: 1.5}
      - {center: [30.734, 20.749], radius: 1.5}
      - {center: [32.053, 20.549], radius: 1.5}
    oracle: {waypoints: [[31.958, 41.795], [37.375, 23.125], [37.125, 20.625], [36.375, 18.0], [26.9, 8.46]], planned_length: 38.1282, driven_length: 36.9744, optimal_time: 12.3248, step_limit: 74, oracle_steps: 39, min_clearance: 3.4935, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.356, average_visibility: 6.8346, dispersion: 1.0909, characteristic_dimension: 10.3629, tortuosity: 1.1308, trap_depth: 2.3368, score: 0.2671}
  - name: cup-easy-014
    dim: 2
    family: cup
    tier: easy
    step_limit: 73
    start: {position: [37.444, 13.898], heading: 2.444}
    target: {center: [12.467, 35.581], radius: 2.0}
    obstacles:
      - {center: [25.026, 29.003], radius: 1.5}
      - {center: [25.781, 28.347], radius: 1.5}
      - {center: [19.782, 22.962], radius: 1.5}
      - {center: [20.537, 22.306], radius: 1.5}
      - {center: [24.271, 29.659], radius: 1.5}
      - {center: [23.397, 28.652], radius: 1.5}
      - {center: [22.523, 27.645], radius: 1.5}
      - {center: [21.649, 26.638], radius: 1.5}
      - {center: [20.775, 25.631], radius: 1.5}
      - {center: [19.901, 24.624], radius: 1.5}
      - {center: [19.027, 23.617], radius: 1.5}
    oracle: {waypoints: [[37.444, 13.898], [29.5, 31.75], [23.375, 35.625], [12.467, 35.581]], planned_length: 37.6957, driven_length: 36.0418, optimal_time: 12.0139, step_limit: 73, oracle_steps: 39, min_clearance: 3.2172, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0644, average_visibility: 6.8361, dispersion: 1.0921, characteristic_dimension: 10.1113, tortuosity: 1.1397, trap_depth: 2.5404, score: 0.2857}
  - name: cup-easy-015
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [36.394, 36.343], heading: -2.73}
    target: {center: [16.277, 12.888], radius: 2.0}
    obstacles:
      - {center: [22.843, 25.242], radius: 1.5}
      - {center: [23.494, 26.001], radius: 1.5}
      - {center: [28.915, 20.034], radius: 1.5}
      - {center: [29.566, 20.793], radius: 1.5}
      - {center: [22.192, 24.483], radius: 1.5}
      - {center: [23.204, 23.615], radius: 1.5}
      - {center: [24.216, 22.747], radius: 1.5}
      - {center: [25.228, 21.879], radius: 1.5}
      - {center: [26.24, 21.011], radius: 1.5}
      - {center: [27.252, 20.143], radius: 1.5}
      - {center: [28.264, 19.275], radius: 1.5}
    oracle: {waypoints: [[36.394, 36.343], [20.625, 30.125], [16.375, 24.125], [16.277, 12.888]], planned_length: 35.5408, driven_length: 34.2651, optimal_time: 11.4217, step_limit: 69, oracle_steps: 37, min_clearance: 3.1946, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0399, average_visibility: 6.8259, dispersion: 1.1667, characteristic_dimension: 10.0839, tortuosity: 1.1502, trap_depth: 2.5051, score: 0.2892}
  - name: cup-easy-016
    dim: 2
    family: cup
    tier: easy
    step_limit: 74
    start: {position: [26.549, 7.796], heading: 1.94}
    target: {center: [31.008, 39.979], radius: 2.0}
    obstacles:
      - {center: [33.447, 27.097], radius: 1.5}
      - {center: [33.31, 26.107], radius: 1.5}
      - {center: [25.523, 28.195], radius: 1.5}
      - {center: [25.385, 27.205], radius: 1.5}
      - {center: [33.584, 28.088], radius: 1.5}
      - {center: [32.263, 28.271], radius: 1.5}
      - {center: [30.943, 28.454], radius: 1.5}
      - {center: [29.622, 28.637], radius: 1.5}
      - {center: [28.301, 28.82], radius: 1.5}
      - {center: [26.981, 29.003], radius: 1.5}
      - {center: [25.66, 29.186], radius: 1.5}
    oracle: {waypoints: [[26.549, 7.796], [20.375, 26.625], [20.625, 29.25], [21.5, 32.0], [31.008, 39.979]], planned_length: 37.7505, driven_length: 36.7991, optimal_time: 12.2664, step_limit: 74, oracle_steps: 39, min_clearance: 3.4889, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.318, average_visibility: 6.8208, dispersion: 1.1373, characteristic_dimension: 10.3333, tortuosity: 1.1619, trap_depth: 2.5393, score: 0.2788}
  - name: cup-easy-017
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [28.421, 38.361], heading: -2.313}
    target: {center: [16.539, 10.301], radius: 2.0}
    obstacles:
      - {center: [17.504, 23.43], radius: 1.5}
      - {center: [17.894, 24.351], radius: 1.5}
      - {center: [24.871, 20.311], radius: 1.5}
      - {center: [25.261, 21.232], radius: 1.5}
      - {center: [17.114, 22.509], radius: 1.5}
      - {center: [18.342, 21.989], radius: 1.5}
      - {center: [19.57, 21.47], radius: 1.5}
      - {center: [20.798, 20.95], radius: 1.5}
      - {center: [22.026, 20.43], radius: 1.5}
      - {center: [23.253, 19.91], radius: 1.5}
      - {center: [24.481, 19.39], radius: 1.5}
    oracle: {waypoints: [[28.421, 38.361], [30.125, 20.0], [28.75, 16.75], [21.125, 10.375], [16.539, 10.301]], planned_length: 36.4943, driven_length: 35.4596, optimal_time: 11.8199, step_limit: 71, oracle_steps: 40, min_clearance: 3.1092, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2294, average_visibility: 6.8268, dispersion: 1.0884, characteristic_dimension: 10.2447, tortuosity: 1.1976, trap_depth: 0.0006, score: 0.2255}
  - name: cup-easy-018
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [41.73, 33.395], heading: -2.642}
    target: {center: [11.038, 26.684], radius: 2.0}
    obstacles:
      - {center: [23.076, 34.438], radius: 1.5}
      - {center: [24.053, 34.651], radius: 1.5}
      - {center: [24.785, 26.622], radius: 1.5}
      - {center: [25.762, 26.836], radius: 1.5}
      - {center: [22.099, 34.224], radius: 1.5}
      - {center: [22.384, 32.922], radius: 1.5}
      - {center: [22.669, 31.619], radius: 1.5}
      - {center: [22.954, 30.317], radius: 1.5}
      - {center: [23.238, 29.014], radius: 1.5}
      - {center: [23.523, 27.711], radius: 1.5}
      - {center: [23.808, 26.409], radius: 1.5}
    oracle: {waypoints: [[41.73, 33.395], [27.5, 22.125], [24.125, 21.375], [22.25, 21.625], [11.038, 26.684]], planned_length: 35.8017, driven_length: 34.8937, optimal_time: 11.6312, step_limit: 70, oracle_steps: 37, min_clearance: 3.1347, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2726, average_visibility: 6.8199, dispersion: 1.1724, characteristic_dimension: 10.2949, tortuosity: 1.1396, trap_depth: 0.0087, score: 0.2184}
  - name: cup-easy-019
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [38.954, 19.435], heading: 2.962}
    target: {center: [10.206, 31.782], radius: 2.0}
    obstacles:
      - {center: [24.506, 28.938], radius: 1.5}
      - {center: [25.425, 28.544], radius: 1.5}
      - {center: [21.349, 21.588], radius: 1.5}
      - {center: [22.268, 21.193], radius: 1.5}
      - {center: [23.587, 29.333], radius: 1.5}
      - {center: [23.061, 28.108], radius: 1.5}
      - {center: [22.535, 26.883], radius: 1.5}
      - {center: [22.009, 25.658], radius: 1.5}
      - {center: [21.482, 24.432], radius: 1.5}
      - {center: [20.956, 23.207], radius: 1.5}
      - {center: [20.43, 21.982], radius: 1.5}
    oracle: {waypoints: [[38.954, 19.435], [28.0, 32.875], [24.5, 34.25], [22.125, 34.125], [10.206, 31.782]], planned_length: 35.6243, driven_length: 34.3298, optimal_time: 11.4433, step_limit: 69, oracle_steps: 37, min_clearance: 3.0223, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.233, average_visibility: 6.8215, dispersion: 1.1667, characteristic_dimension: 10.249, tortuosity: 1.1386, trap_depth: 0.0, score: 0.2198}
  - name: cup-easy-020
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [35.557, 12.828], heading: 1.778}
    target: {center: [15.721, 36.971], radius: 2.0}
    obstacles:
      - {center: [25.912, 29.447], radius: 1.5}
      - {center: [26.546, 28.675], radius: 1.5}
      - {center: [19.73, 24.369], radius: 1.5}
      - {center: [20.365, 23.596], radius: 1.5}
      - {center: [25.277, 30.22], radius: 1.5}
      - {center: [24.247, 29.374], radius: 1.5}
      - {center: [23.216, 28.527], radius: 1.5}
      - {center: [22.186, 27.681], radius: 1.5}
      - {center: [21.156, 26.834], radius: 1.5}
      - {center: [20.126, 25.988], radius: 1.5}
      - {center: [19.096, 25.141], radius: 1.5}
    oracle: {waypoints: [[35.557, 12.828], [30.875, 31.25], [27.5, 34.75], [15.721, 36.971]], planned_length: 35.8564, driven_length: 34.8494, optimal_time: 11.6165, step_limit: 70, oracle_steps: 37, min_clearance: 3.3746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2447, average_visibility: 6.814, dispersion: 1.1862, characteristic_dimension: 10.246, tortuosity: 1.1475, trap_depth: 2.554, score: 0.2821}
  - name: cup-easy-021
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [34.402, 39.143], heading: -2.112}
    target: {center: [20.302, 9.759], radius: 2.0}
    obstacles:
      - {center: [22.302, 25.694], radius: 1.5}
      - {center: [22.735, 26.595], radius: 1.5}
      - {center: [29.515, 22.232], radius: 1.5}
      - {center: [29.948, 23.134], radius: 1.5}
      - {center: [21.87, 24.792], radius: 1.5}
      - {center: [23.072, 24.215], radius: 1.5}
      - {center: [24.274, 23.638], radius: 1.5}
      - {center: [25.476, 23.061], radius: 1.5}
      - {center: [26.678, 22.485], radius: 1.5}
      - {center: [27.88, 21.908], radius: 1.5}
      - {center: [29.082, 21.331], radius: 1.5}
    oracle: {waypoints: [[34.402, 39.143], [34.875, 22.25], [33.125, 18.375], [21.875, 9.875], [20.302, 9.759]], planned_length: 36.8288, driven_length: 35.9758, optimal_time: 11.9919, step_limit: 72, oracle_steps: 39, min_clearance: 3.2029, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.296, average_visibility: 6.8321, dispersion: 1.0738, characteristic_dimension: 10.3276, tortuosity: 1.13, trap_depth: 0.053, score: 0.2147}
  - name: cup-easy-022
    dim: 2
    family: cup
    tier: easy
    step_limit: 74
    start: {position: [8.992, 32.612], heading: -0.115}
    target: {center: [40.567, 22.212], radius: 2.0}
    obstacles:
      - {center: [27.556, 23.484], radius: 1.5}
      - {center: [26.607, 23.797], radius: 1.5}
      - {center: [30.059, 31.083], radius: 1.5}
      - {center: [29.109, 31.395], radius: 1.5}
      - {center: [28.506, 23.171], radius: 1.5}
      - {center: [28.923, 24.438], radius: 1.5}
      - {center: [29.34, 25.704], radius: 1.5}
      - {center: [29.758, 26.971], radius: 1.5}
      - {center: [30.175, 28.237], radius: 1.5}
      - {center: [30.592, 29.503], radius: 1.5}
      - {center: [31.009, 30.77], radius: 1.5}
    oracle: {waypoints: [[8.992, 32.612], [24.25, 19.375], [27.5, 18.25], [30.0, 18.375], [40.567, 22.212]], planned_length: 37.384, driven_length: 36.8868, optimal_time: 12.2956, step_limit: 74, oracle_steps: 39, min_clearance: 3.4728, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3647, average_visibility: 6.8304, dispersion: 1.0993, characteristic_dimension: 10.3696, tortuosity: 1.1245, trap_depth: 0.0, score: 0.2106}
  - name: cup-easy-023
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [12.497, 15.9], heading: 0.46}
    target: {center: [38.124, 36.225], radius: 2.0}
    obstacles:
      - {center: [29.173, 25.785], radius: 1.5}
      - {center: [28.389, 25.163], radius: 1.5}
      - {center: [24.202, 32.053], radius: 1.5}
      - {center: [23.418, 31.431], radius: 1.5}
      - {center: [29.956, 26.406], radius: 1.5}
      - {center: [29.128, 27.451], radius: 1.5}
      - {center: [28.299, 28.495], radius: 1.5}
      - {center: [27.471, 29.54], radius: 1.5}
      - {center: [26.642, 30.585], radius: 1.5}
      - {center: [25.814, 31.629], radius: 1.5}
      - {center: [24.985, 32.674], radius: 1.5}
    oracle: {waypoints: [[12.497, 15.9], [31.0, 20.875], [33.75, 23.125], [38.125, 32.625], [38.124, 36.225]], planned_length: 36.7723, driven_length: 35.5586, optimal_time: 11.8529, step_limit: 72, oracle_steps: 38, min_clearance: 3.1964, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3186, average_visibility: 6.8337, dispersion: 1.0604, characteristic_dimension: 10.3254, tortuosity: 1.1242, trap_depth: 2.382, score: 0.2684}
  - name: cup-easy-024
    dim: 2
    family: cup
    tier: easy
    step_limit: 73
    start: {position: [19.324, 7.741], heading: 1.603}
    target: {center: [26.912, 39.694], radius: 2.0}
    obstacles:
      - {center: [28.632, 25.98], radius: 1.5}
      - {center: [28.401, 25.008], radius: 1.5}
      - {center: [20.849, 27.829], radius: 1.5}
      - {center: [20.618, 26.856], radius: 1.5}
      - {center: [28.863, 26.953], radius: 1.5}
      - {center: [27.566, 27.261], radius: 1.5}
      - {center: [26.269, 27.57], radius: 1.5}
      - {center: [24.971, 27.878], radius: 1.5}
      - {center: [23.674, 28.186], radius: 1.5}
      - {center: [22.377, 28.494], radius: 1.5}
      - {center: [21.08, 28.802], radius: 1.5}
    oracle: {waypoints: [[19.324, 7.741], [15.625, 27.125], [16.625, 31.125], [18.0, 32.75], [26.912, 39.694]], planned_length: 37.2835, driven_length: 36.0593, optimal_time: 12.0198, step_limit: 73, oracle_steps: 38, min_clearance: 3.2654, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3553, average_visibility: 6.83, dispersion: 1.1126, characteristic_dimension: 10.415, tortuosity: 1.1353, trap_depth: 0.0978, score: 0.2142}
  - name: cup-easy-025
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [10.876, 26.992], heading: 0.004}
    target: {center: [41.009, 22.782], radius: 2.0}
    obstacles:
      - {center: [28.629, 20.265], radius: 1.5}
      - {center: [27.639, 20.404], radius: 1.5}
      - {center: [29.736, 28.188], radius: 1.5}
      - {center: [28.746, 28.327], radius: 1.5}
      - {center: [29.62, 20.127], radius: 1.5}
      - {center: [29.804, 21.447], radius: 1.5}
      - {center: [29.989, 22.768], radius: 1.5}
      - {center: [30.173, 24.088], radius: 1.5}
      - {center: [30.358, 25.409], radius: 1.5}
      - {center: [30.542, 26.729], radius: 1.5}
      - {center: [30.726, 28.05], radius: 1.5}
    oracle: {waypoints: [[10.876, 26.992], [27.75, 33.25], [30.625, 33.125], [33.25, 32.375], [41.009, 22.782]], planned_length: 35.9429, driven_length: 35.1612, optimal_time: 11.7204, step_limit: 71, oracle_steps: 38, min_clearance: 3.3229, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.183, average_visibility: 6.8028, dispersion: 1.2138, characteristic_dimension: 10.2024, tortuosity: 1.1813, trap_depth: 2.4939, score: 0.2882}
  - name: cup-easy-026
    dim: 2
    family: cup
    tier: easy
    step_limit: 68
    start: {position: [13.617, 13.496], heading: 0.817}
    target: {center: [33.639, 36.004], radius: 2.0}
    obstacles:
      - {center: [28.172, 22.325], radius: 1.5}
      - {center: [27.508, 21.578], radius: 1.5}
      - {center: [22.195, 27.642], radius: 1.5}
      - {center: [21.53, 26.895], radius: 1.5}
      - {center: [28.837, 23.072], radius: 1.5}
      - {center: [27.841, 23.958], radius: 1.5}
      - {center: [26.845, 24.844], radius: 1.5}
      - {center: [25.848, 25.731], radius: 1.5}
      - {center: [24.852, 26.617], radius: 1.5}
      - {center: [23.856, 27.503], radius: 1.5}
      - {center: [22.86, 28.389], radius: 1.5}
    oracle: {waypoints: [[13.617, 13.496], [17.25, 29.5], [20.0, 32.5], [33.375, 36.125], [33.639, 36.004]], planned_length: 34.6288, driven_length: 33.9846, optimal_time: 11.3282, step_limit: 68, oracle_steps: 37, min_clearance: 3.0137, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.216, average_visibility: 6.807, dispersion: 1.2143, characteristic_dimension: 10.2446, tortuosity: 1.1495, trap_depth: 2.4756, score: 0.2821}
  - name: cup-easy-027
    dim: 2
    family: cup
    tier: easy
    step_limit: 68
    start: {position: [21.982, 42.928], heading: -1.767}
    target: {center: [17.682, 12.66], radius: 2.0}
    obstacles:
      - {center: [14.198, 27.167], radius: 1.5}
      - {center: [14.338, 28.158], radius: 1.5}
      - {center: [22.118, 26.042], radius: 1.5}
      - {center: [22.259, 27.032], radius: 1.5}
      - {center: [14.057, 26.177], radius: 1.5}
      - {center: [15.377, 25.99], radius: 1.5}
      - {center: [16.697, 25.802], radius: 1.5}
      - {center: [18.017, 25.615], radius: 1.5}
      - {center: [19.337, 25.427], radius: 1.5}
      - {center: [20.657, 25.24], radius: 1.5}
      - {center: [21.977, 25.052], radius: 1.5}
    oracle: {waypoints: [[21.982, 42.928], [27.25, 27.375], [26.75, 23.5], [25.25, 21.25], [17.682, 12.66]], planned_length: 34.4805, driven_length: 33.8261, optimal_time: 11.2754, step_limit: 68, oracle_steps: 36, min_clearance: 3.1114, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3326, average_visibility: 6.8144, dispersion: 1.1942, characteristic_dimension: 10.3461, tortuosity: 1.1278, trap_depth: 2.3273, score: 0.2701}
  - name: cup-easy-028
    dim: 2
    family: cup
    tier: easy
    step_limit: 68
    start: {position: [19.959, 43.154], heading: -1.549}
    target: {center: [21.147, 12.497], radius: 2.0}
    obstacles:
      - {center: [15.305, 26.474], radius: 1.5}
      - {center: [15.266, 27.474], radius: 1.5}
      - {center: [23.299, 26.784], radius: 1.5}
      - {center: [23.26, 27.783], radius: 1.5}
      - {center: [15.344, 25.475], radius: 1.5}
      - {center: [16.676, 25.527], radius: 1.5}
      - {center: [18.008, 25.578], radius: 1.5}
      - {center: [19.341, 25.63], radius: 1.5}
      - {center: [20.673, 25.682], radius: 1.5}
      - {center: [22.005, 25.733], radius: 1.5}
      - {center: [23.338, 25.785], radius: 1.5}
    oracle: {waypoints: [[19.959, 43.154], [28.125, 29.0], [28.125, 24.25], [21.147, 12.497]], planned_length: 34.7591, driven_length: 33.5372, optimal_time: 11.1791, step_limit: 68, oracle_steps: 36, min_clearance: 3.0926, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2874, average_visibility: 6.8151, dispersion: 1.1915, characteristic_dimension: 10.2881, tortuosity: 1.133, trap_depth: 2.2215, score: 0.2704}
  - name: cup-easy-029
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [39.089, 33.727], heading: -2.949}
    target: {center: [8.065, 28.029], radius: 2.0}
    obstacles:
      - {center: [19.757, 33.073], radius: 1.5}
      - {center: [20.74, 33.253], radius: 1.5}
      - {center: [21.202, 25.204], radius: 1.5}
      - {center: [22.185, 25.385], radius: 1.5}
      - {center: [18.773, 32.892], radius: 1.5}
      - {center: [19.014, 31.581], radius: 1.5}
      - {center: [19.255, 30.269], radius: 1.5}
      - {center: [19.496, 28.958], radius: 1.5}
      - {center: [19.736, 27.646], radius: 1.5}
      - {center: [19.977, 26.335], radius: 1.5}
      - {center: [20.218, 25.024], radius: 1.5}
    oracle: {waypoints: [[39.089, 33.727], [20.5, 38.25], [16.5, 37.375], [8.375, 28.375], [8.065, 28.029]], planned_length: 35.8155, driven_length: 34.5037, optimal_time: 11.5012, step_limit: 70, oracle_steps: 37, min_clearance: 3.2153, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1921, average_visibility: 6.8095, dispersion: 1.1724, characteristic_dimension: 10.1954, tortuosity: 1.1355, trap_depth: 2.3281, score: 0.2773}
  - name: cup-easy-030
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [23.855, 9.761], heading: 2.179}
    target: {center: [18.829, 42.74], radius: 2.0}
    obstacles:
      - {center: [23.773, 28.237], radius: 1.5}
      - {center: [23.923, 27.248], radius: 1.5}
      - {center: [15.864, 27.032], radius: 1.5}
      - {center: [16.015, 26.043], radius: 1.5}
      - {center: [23.622, 29.225], radius: 1.5}
      - {center: [22.304, 29.025], radius: 1.5}
      - {center: [20.986, 28.824], radius: 1.5}
      - {center: [19.668, 28.623], radius: 1.5}
      - {center: [18.349, 28.422], radius: 1.5}
      - {center: [17.031, 28.221], radius: 1.5}
      - {center: [15.713, 28.02], radius: 1.5}
    oracle: {waypoints: [[23.855, 9.761], [29.0, 27.375], [28.125, 31.5], [18.829, 42.74]], planned_length: 37.1529, driven_length: 35.8869, optimal_time: 11.9623, step_limit: 72, oracle_steps: 39, min_clearance: 3.2259, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3387, average_visibility: 6.8317, dispersion: 1.1067, characteristic_dimension: 10.3576, tortuosity: 1.1137, trap_depth: 2.1292, score: 0.2609}
  - name: cup-easy-031
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [22.679, 11.118], heading: 1.025}
    target: {center: [34.642, 40.517], radius: 2.0}
    obstacles:
      - {center: [33.121, 26.872], radius: 1.5}
      - {center: [32.744, 25.946], radius: 1.5}
      - {center: [25.711, 29.887], radius: 1.5}
      - {center: [25.334, 28.961], radius: 1.5}
      - {center: [33.498, 27.798], radius: 1.5}
      - {center: [32.263, 28.301], radius: 1.5}
      - {center: [31.028, 28.803], radius: 1.5}
      - {center: [29.793, 29.306], radius: 1.5}
      - {center: [28.558, 29.808], radius: 1.5}
      - {center: [27.323, 30.311], radius: 1.5}
      - {center: [26.088, 30.813], radius: 1.5}
    oracle: {waypoints: [[22.679, 11.118], [36.875, 23.125], [38.5, 27.125], [38.125, 29.75], [34.642, 40.517]], planned_length: 36.8783, driven_length: 35.9544, optimal_time: 11.9848, step_limit: 72, oracle_steps: 38, min_clearance: 3.1785, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3221, average_visibility: 6.8202, dispersion: 1.1007, characteristic_dimension: 10.3363, tortuosity: 1.1619, trap_depth: 0.0, score: 0.2174}
  - name: cup-easy-032
    dim: 2
    family: cup
    tier: easy
    step_limit: 68
    start: {position: [38.95, 29.224], heading: -2.551}
    target: {center: [11.066, 15.402], radius: 2.0}
    obstacles:
      - {center: [19.05, 25.368], radius: 1.5}
      - {center: [19.946, 25.812], radius: 1.5}
      - {center: [22.603, 18.201], radius: 1.5}
      - {center: [23.499, 18.645], radius: 1.5}
      - {center: [18.154, 24.924], radius: 1.5}
      - {center: [18.746, 23.729], radius: 1.5}
      - {center: [19.338, 22.535], radius: 1.5}
      - {center: [19.93, 21.34], radius: 1.5}
      - {center: [20.523, 20.146], radius: 1.5}
      - {center: [21.115, 18.951], radius: 1.5}
      - {center: [21.707, 17.756], radius: 1.5}
    oracle: {waypoints: [[38.95, 29.224], [26.5, 14.625], [22.375, 12.75], [19.75, 13.125], [11.066, 15.402]], planned_length: 35.3472, driven_length: 33.8433, optimal_time: 11.2811, step_limit: 68, oracle_steps: 36, min_clearance: 3.2892, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3348, average_visibility: 6.8146, dispersion: 1.1469, characteristic_dimension: 10.3361, tortuosity: 1.1358, trap_depth: 0.0, score: 0.2148}
  - name: cup-easy-033
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [15.575, 36.044], heading: -1.307}
    target: {center: [35.57, 12.217], radius: 2.0}
    obstacles:
      - {center: [25.315, 19.055], radius: 1.5}
      - {center: [24.673, 19.821], radius: 1.5}
      - {center: [31.444, 24.197], radius: 1.5}
      - {center: [30.801, 24.963], radius: 1.5}
      - {center: [25.958, 18.289], radius: 1.5}
      - {center: [26.98, 19.146], radius: 1.5}
      - {center: [28.001, 20.003], radius: 1.5}
      - {center: [29.022, 20.86], radius: 1.5}
      - {center: [30.044, 21.717], radius: 1.5}
      - {center: [31.065, 22.574], radius: 1.5}
      - {center: [32.086, 23.431], radius: 1.5}
    oracle: {waypoints: [[15.575, 36.044], [20.375, 17.25], [23.75, 13.75], [35.57, 12.217]], planned_length: 36.1784, driven_length: 35.3138, optimal_time: 11.7713, step_limit: 71, oracle_steps: 38, min_clearance: 3.2883, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2406, average_visibility: 6.8042, dispersion: 1.1918, characteristic_dimension: 10.2456, tortuosity: 1.1631, trap_depth: 2.6308, score: 0.2863}
  - name: cup-easy-034
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [25.938, 41.152], heading: -0.956}
    target: {center: [32.193, 11.692], radius: 2.0}
    obstacles:
      - {center: [26.526, 23.686], radius: 1.5}
      - {center: [26.318, 24.664], radius: 1.5}
      - {center: [34.352, 25.347], radius: 1.5}
      - {center: [34.144, 26.325], radius: 1.5}
      - {center: [26.734, 22.707], radius: 1.5}
      - {center: [28.038, 22.984], radius: 1.5}
      - {center: [29.342, 23.261], radius: 1.5}
      - {center: [30.646, 23.538], radius: 1.5}
      - {center: [31.951, 23.815], radius: 1.5}
      - {center: [33.255, 24.092], radius: 1.5}
      - {center: [34.559, 24.369], radius: 1.5}
    oracle: {waypoints: [[25.938, 41.152], [21.25, 24.375], [22.375, 20.25], [32.193, 11.692]], planned_length: 34.7196, driven_length: 34.142, optimal_time: 11.3807, step_limit: 69, oracle_steps: 38, min_clearance: 3.1087, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2177, average_visibility: 6.8041, dispersion: 1.2143, characteristic_dimension: 10.2262, tortuosity: 1.1528, trap_depth: 2.4393, score: 0.2819}
  - name: cup-easy-035
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [38.45, 16.376], heading: 2.087}
    target: {center: [14.051, 34.429], radius: 2.0}
    obstacles:
      - {center: [26.517, 29.442], radius: 1.5}
      - {center: [27.321, 28.847], radius: 1.5}
      - {center: [21.759, 23.011], radius: 1.5}
      - {center: [22.563, 22.416], radius: 1.5}
      - {center: [25.713, 30.037], radius: 1.5}
      - {center: [24.92, 28.965], radius: 1.5}
      - {center: [24.127, 27.893], radius: 1.5}
      - {center: [23.334, 26.822], radius: 1.5}
      - {center: [22.541, 25.75], radius: 1.5}
      - {center: [21.748, 24.678], radius: 1.5}
      - {center: [20.955, 23.606], radius: 1.5}
    oracle: {waypoints: [[38.45, 16.376], [31.25, 32.0], [26.625, 35.0], [14.051, 34.429]], planned_length: 35.3029, driven_length: 34.0919, optimal_time: 11.364, step_limit: 69, oracle_steps: 37, min_clearance: 3.3198, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1612, average_visibility: 6.8057, dispersion: 1.2028, characteristic_dimension: 10.2137, tortuosity: 1.1631, trap_depth: 2.6476, score: 0.2898}
  - name: cup-easy-036
    dim: 2
    family: cup
    tier: easy
    step_limit: 67
    start: {position: [13.757, 13.577], heading: 0.98}
    target: {center: [36.319, 33.39], radius: 2.0}
    obstacles:
      - {center: [29.79, 20.602], radius: 1.5}
      - {center: [29.039, 19.942], radius: 1.5}
      - {center: [24.511, 26.613], radius: 1.5}
      - {center: [23.76, 25.953], radius: 1.5}
      - {center: [30.542, 21.262], radius: 1.5}
      - {center: [29.662, 22.264], radius: 1.5}
      - {center: [28.782, 23.266], radius: 1.5}
      - {center: [27.902, 24.267], radius: 1.5}
      - {center: [27.022, 25.269], radius: 1.5}
      - {center: [26.143, 26.271], radius: 1.5}
      - {center: [25.263, 27.273], radius: 1.5}
    oracle: {waypoints: [[13.757, 13.577], [19.75, 29.0], [26.125, 33.375], [36.319, 33.39]], planned_length: 34.4723, driven_length: 33.3922, optimal_time: 11.1307, step_limit: 67, oracle_steps: 36, min_clearance: 3.1914, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.045, average_visibility: 6.8226, dispersion: 1.1799, characteristic_dimension: 10.097, tortuosity: 1.1481, trap_depth: 2.4068, score: 0.2866}
  - name: cup-easy-037
    dim: 2
    family: cup
    tier: easy
    step_limit: 74
    start: {position: [41.288, 33.679], heading: 3.093}
    target: {center: [9.761, 22.958], radius: 2.0}
    obstacles:
      - {center: [20.929, 30.286], radius: 1.5}
      - {center: [21.876, 30.608], radius: 1.5}
      - {center: [23.505, 22.712], radius: 1.5}
      - {center: [24.451, 23.034], radius: 1.5}
      - {center: [19.982, 29.964], radius: 1.5}
      - {center: [20.411, 28.702], radius: 1.5}
      - {center: [20.841, 27.44], radius: 1.5}
      - {center: [21.27, 26.177], radius: 1.5}
      - {center: [21.699, 24.915], radius: 1.5}
      - {center: [22.129, 23.653], radius: 1.5}
      - {center: [22.558, 22.39], radius: 1.5}
    oracle: {waypoints: [[41.288, 33.679], [21.625, 35.625], [19.625, 35.125], [17.0, 34.0], [9.875, 24.375], [9.761, 22.958]], planned_length: 38.0733, driven_length: 36.7607, optimal_time: 12.2536, step_limit: 74, oracle_steps: 39, min_clearance: 3.4332, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2981, average_visibility: 6.8358, dispersion: 1.039, characteristic_dimension: 10.3348, tortuosity: 1.1433, trap_depth: 0.0093, score: 0.2144}
  - name: cup-easy-038
    dim: 2
    family: cup
    tier: easy
    step_limit: 73
    start: {position: [8.117, 26.704], heading: 0.048}
    target: {center: [40.496, 26.758], radius: 2.0}
    obstacles:
      - {center: [27.316, 23.64], radius: 1.5}
      - {center: [26.316, 23.639], radius: 1.5}
      - {center: [27.303, 31.64], radius: 1.5}
      - {center: [26.303, 31.639], radius: 1.5}
      - {center: [28.316, 23.642], radius: 1.5}
      - {center: [28.314, 24.975], radius: 1.5}
      - {center: [28.312, 26.309], radius: 1.5}
      - {center: [28.309, 27.642], radius: 1.5}
      - {center: [28.307, 28.975], radius: 1.5}
      - {center: [28.305, 30.309], radius: 1.5}
      - {center: [28.303, 31.642], radius: 1.5}
    oracle: {waypoints: [[8.117, 26.704], [25.25, 18.75], [29.875, 18.875], [40.496, 26.758]], planned_length: 36.7428, driven_length: 36.1368, optimal_time: 12.0456, step_limit: 73, oracle_steps: 39, min_clearance: 3.3185, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2583, average_visibility: 6.8198, dispersion: 1.1081, characteristic_dimension: 10.2954, tortuosity: 1.1348, trap_depth: 2.3754, score: 0.2732}
  - name: cup-easy-039
    dim: 2
    family: cup
    tier: easy
    step_limit: 72
    start: {position: [37.947, 18.394], heading: 2.207}
    target: {center: [11.102, 31.907], radius: 2.0}
    obstacles:
      - {center: [23.599, 30.337], radius: 1.5}
      - {center: [24.492, 29.888], radius: 1.5}
      - {center: [20.002, 23.192], radius: 1.5}
      - {center: [20.895, 22.742], radius: 1.5}
      - {center: [22.706, 30.787], radius: 1.5}
      - {center: [22.106, 29.596], radius: 1.5}
      - {center: [21.507, 28.405], radius: 1.5}
      - {center: [20.907, 27.214], radius: 1.5}
      - {center: [20.308, 26.023], radius: 1.5}
      - {center: [19.708, 24.832], radius: 1.5}
      - {center: [19.109, 23.641], radius: 1.5}
    oracle: {waypoints: [[37.947, 18.394], [19.625, 17.875], [16.125, 19.625], [11.125, 26.875], [11.102, 31.907]], planned_length: 36.0815, driven_length: 35.5173, optimal_time: 11.8391, step_limit: 72, oracle_steps: 40, min_clearance: 3.2361, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2366, average_visibility: 6.8252, dispersion: 1.1233, characteristic_dimension: 10.2953, tortuosity: 1.2005, trap_depth: 0.0476, score: 0.2267}
  - name: cup-easy-040
    dim: 2
    family: cup
    tier: easy
    step_limit: 70
    start: {position: [39.54, 28.499], heading: -2.933}
    target: {center: [8.382, 26.041], radius: 2.0}
    obstacles:
      - {center: [22.35, 32.025], radius: 1.5}
      - {center: [23.347, 32.103], radius: 1.5}
      - {center: [22.979, 24.05], radius: 1.5}
      - {center: [23.976, 24.128], radius: 1.5}
      - {center: [21.353, 31.946], radius: 1.5}
      - {center: [21.458, 30.617], radius: 1.5}
      - {center: [21.562, 29.288], radius: 1.5}
      - {center: [21.667, 27.958], radius: 1.5}
      - {center: [21.772, 26.629], radius: 1.5}
      - {center: [21.877, 25.3], radius: 1.5}
      - {center: [21.982, 23.971], radius: 1.5}
    oracle: {waypoints: [[39.54, 28.499], [25.125, 19.25], [20.75, 19.125], [8.382, 26.041]], planned_length: 35.6742, driven_length: 34.6411, optimal_time: 11.547, step_limit: 70, oracle_steps: 37, min_clearance: 3.0264, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2261, average_visibility: 6.8148, dispersion: 1.1667, characteristic_dimension: 10.2796, tortuosity: 1.1414, trap_depth: 2.4031, score: 0.2773}
  - name: cup-easy-041
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [9.992, 18.525], heading: 0.755}
    target: {center: [40.445, 28.011], radius: 2.0}
    obstacles:
      - {center: [30.445, 19.855], radius: 1.5}
      - {center: [29.49, 19.558], radius: 1.5}
      - {center: [28.066, 27.493], radius: 1.5}
      - {center: [27.111, 27.196], radius: 1.5}
      - {center: [31.4, 20.152], radius: 1.5}
      - {center: [31.003, 21.425], radius: 1.5}
      - {center: [30.606, 22.698], radius: 1.5}
      - {center: [30.21, 23.971], radius: 1.5}
      - {center: [29.813, 25.244], radius: 1.5}
      - {center: [29.417, 26.517], radius: 1.5}
      - {center: [29.02, 27.79], radius: 1.5}
    oracle: {waypoints: [[9.992, 18.525], [24.75, 31.625], [28.375, 32.75], [30.75, 32.5], [40.445, 28.011]], planned_length: 36.6009, driven_length: 35.2805, optimal_time: 11.7602, step_limit: 71, oracle_steps: 37, min_clearance: 3.4108, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3654, average_visibility: 6.819, dispersion: 1.1622, characteristic_dimension: 10.3852, tortuosity: 1.1475, trap_depth: 0.0037, score: 0.2149}
  - name: cup-easy-042
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [10.196, 22.426], heading: 0.016}
    target: {center: [39.667, 30.57], radius: 2.0}
    obstacles:
      - {center: [28.897, 22.416], radius: 1.5}
      - {center: [27.933, 22.15], radius: 1.5}
      - {center: [26.766, 30.127], radius: 1.5}
      - {center: [25.802, 29.861], radius: 1.5}
      - {center: [29.861, 22.683], radius: 1.5}
      - {center: [29.505, 23.968], radius: 1.5}
      - {center: [29.15, 25.253], radius: 1.5}
      - {center: [28.795, 26.538], radius: 1.5}
      - {center: [28.44, 27.823], radius: 1.5}
      - {center: [28.085, 29.109], radius: 1.5}
      - {center: [27.73, 30.394], radius: 1.5}
    oracle: {waypoints: [[10.196, 22.426], [23.125, 34.125], [27.25, 35.375], [30.0, 34.875], [39.667, 30.57]], planned_length: 35.1239, driven_length: 34.1927, optimal_time: 11.3976, step_limit: 69, oracle_steps: 37, min_clearance: 3.3191, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3151, average_visibility: 6.8148, dispersion: 1.1972, characteristic_dimension: 10.3717, tortuosity: 1.1488, trap_depth: 0.0091, score: 0.2178}
  - name: cup-easy-043
    dim: 2
    family: cup
    tier: easy
    step_limit: 76
    start: {position: [8.689, 27.195], heading: -0.069}
    target: {center: [41.095, 17.115], radius: 2.0}
    obstacles:
      - {center: [26.851, 17.067], radius: 1.5}
      - {center: [25.896, 17.364], radius: 1.5}
      - {center: [29.227, 24.706], radius: 1.5}
      - {center: [28.273, 25.003], radius: 1.5}
      - {center: [27.806, 16.77], radius: 1.5}
      - {center: [28.202, 18.043], radius: 1.5}
      - {center: [28.598, 19.316], radius: 1.5}
      - {center: [28.994, 20.59], radius: 1.5}
      - {center: [29.39, 21.863], radius: 1.5}
      - {center: [29.786, 23.136], radius: 1.5}
      - {center: [30.182, 24.409], radius: 1.5}
    oracle: {waypoints: [[8.689, 27.195], [29.5, 29.875], [32.875, 28.625], [41.125, 19.125], [41.095, 17.115]], planned_length: 39.1744, driven_length: 37.6024, optimal_time: 12.5341, step_limit: 76, oracle_steps: 41, min_clearance: 3.1186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1759, average_visibility: 6.8351, dispersion: 1.038, characteristic_dimension: 10.2044, tortuosity: 1.1543, trap_depth: 0.015, score: 0.2216}
  - name: cup-easy-044
    dim: 2
    family: cup
    tier: easy
    step_limit: 71
    start: {position: [10.819, 28.804], heading: -0.334}
    target: {center: [43.965, 30.926], radius: 2.0}
    obstacles:
      - {center: [30.312, 27.525], radius: 1.5}
      - {center: [29.314, 27.461], radius: 1.5}
      - {center: [29.801, 35.509], radius: 1.5}
      - {center: [28.803, 35.445], radius: 1.5}
      - {center: [31.31, 27.589], radius: 1.5}
      - {center: [31.225, 28.919], radius: 1.5}
      - {center: [31.14, 30.25], radius: 1.5}
      - {center: [31.055, 31.581], radius: 1.5}
      - {center: [30.97, 32.911], radius: 1.5}
      - {center: [30.885, 34.242], radius: 1.5}
      - {center: [30.799, 35.573], radius: 1.5}
    oracle: {waypoints: [[10.819, 28.804], [28.625, 22.5], [33.0, 22.875], [43.965, 30.926]], planned_length: 36.8833, driven_length: 35.2681, optimal_time: 11.756, step_limit: 71, oracle_steps: 37, min_clearance: 3.4038, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3001, average_visibility: 6.8269, dispersion: 1.1812, characteristic_dimension: 10.3391, tortuosity: 1.1105, trap_depth: 2.4541, score: 0.2713}
  - name: cup-easy-045
    dim: 2
    family: cup
    tier: easy
    step_limit: 75
    start: {position: [8.647, 33.607], heading: -0.453}
    target: {center: [41.684, 31.393], radius: 2.0}
    obstacles:
      - {center: [27.843, 28.608], radius: 1.5}
      - {center: [26.845, 28.675], radius: 1.5}
      - {center: [28.378, 36.59], radius: 1.5}
      - {center: [27.38, 36.657], radius: 1.5}
      - {center: [28.841, 28.541], radius: 1.5}
      - {center: [28.93, 29.871], radius: 1.5}
      - {center: [29.019, 31.202], radius: 1.5}
      - {center: [29.108, 32.532], radius: 1.5}
      - {center: [29.197, 33.862], radius: 1.5}
      - {center: [29.286, 35.193], radius: 1.5}
      - {center: [29.375, 36.523], radius: 1.5}
    oracle: {waypoints: [[8.647, 33.607], [25.875, 23.75], [29.875, 23.625], [32.0, 24.625], [41.684, 31.393]], planned_length: 38.0137, driven_length: 37.0583, optimal_time: 12.3528, step_limit: 75, oracle_steps: 39, min_clearance: 3.1971, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2577, average_visibility: 6.8277, dispersion: 1.1169, characteristic_dimension: 10.2831, tortuosity: 1.1481, trap_depth: 2.4987, score: 0.2781}
  - name: cup-easy-046
    dim: 2
    family: cup
    tier: easy
    step_limit: 75
    start: {position: [21.948, 9.937], heading: 1.418}
    target: {center: [17.806, 43.584], radius: 2.0}
    obstacles:
      - {center: [24.835, 28.52], radius: 1.5}
      - {center: [24.957, 27.527], radius: 1.5}
      - {center: [16.895, 27.542], radius: 1.5}
      - {center: [17.017, 26.55], radius: 1.5}
      - {center: [24.713, 29.512], radius: 1.5}
      - {center: [23.39, 29.349], radius: 1.5}
      - {center: [22.066, 29.186], radius: 1.5}
      - {center: [20.743, 29.023], radius: 1.5}
      - {center: [19.42, 28.861], radius: 1.5}
      - {center: [18.096, 28.698], radius: 1.5}
      - {center: [16.773, 28.535], radius: 1.5}
    oracle: {waypoints: [[21.948, 9.937], [12.25, 25.0], [11.875, 29.625], [17.806, 43.584]], planned_length: 37.7219, driven_length: 37.0716, optimal_time: 12.3572, step_limit: 75, oracle_steps: 40, min_clearance: 3.2128, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2947, average_visibility: 6.8359, dispersion: 1.1184, characteristic_dimension: 10.3085, tortuosity: 1.1127, trap_depth: 0.3005, score: 0.2195}
  - name: cup-easy-047
    dim: 2
    family: cup
    tier: easy
    step_limit: 73
    start: {position: [10.987, 20.021], heading: 0.274}
    target: {center: [39.888, 32.133], radius: 2.0}
    obstacles:
      - {center: [29.66, 23.346], radius: 1.5}
      - {center: [28.737, 22.96], radius: 1.5}
      - {center: [26.568, 30.724], radius: 1.5}
      - {center: [25.645, 30.338], radius: 1.5}
      - {center: [30.582, 23.733], radius: 1.5}
      - {center: [30.067, 24.962], radius: 1.5}
      - {center: [29.551, 26.192], radius: 1.5}
      - {center: [29.036, 27.422], radius: 1.5}
      - {center: [28.521, 28.651], radius: 1.5}
      - {center: [28.005, 29.881], radius: 1.5}
      - {center: [27.49, 31.111], radius: 1.5}
    oracle: {waypoints: [[10.987, 20.021], [23.0, 34.625], [26.375, 36.0], [28.625, 36.0], [39.888, 32.133]], planned_length: 36.7127, driven_length: 36.2614, optimal_time: 12.0871, step_limit: 73, oracle_steps: 39, min_clearance: 3.1904, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2663, average_visibility: 6.8176, dispersion: 1.1486, characteristic_dimension: 10.286, tortuosity: 1.1716, trap_depth: 0.0, score: 0.2221}
  - name: cup-easy-048
    dim: 2
    family: cup
    tier: easy
    step_limit: 73
    start: {position: [40.532, 19.872], heading: 2.893}
    target: {center: [9.614, 29.371], radius: 2.0}
    obstacles:
      - {center: [25.113, 28.494], radius: 1.5}
      - {center: [26.069, 28.2], radius: 1.5}
      - {center: [22.764, 20.846], radius: 1.5}
      - {center: [23.72, 20.553], radius: 1.5}
      - {center: [24.158, 28.787], radius: 1.5}
      - {center: [23.766, 27.513], radius: 1.5}
      - {center: [23.374, 26.238], radius: 1.5}
      - {center: [22.983, 24.964], radius: 1.5}
      - {center: [22.591, 23.689], radius: 1.5}
      - {center: [22.2, 22.415], radius: 1.5}
      - {center: [21.808, 21.14], radius: 1.5}
    oracle: {waypoints: [[40.532, 19.872], [28.625, 32.5], [24.375, 33.875], [22.125, 33.375], [9.614, 29.371]], planned_length: 37.2642, driven_length: 36.1893, optimal_time: 12.0631, step_limit: 73, oracle_steps: 39, min_clearance: 3.1166, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3103, average_visibility: 6.8267, dispersion: 1.0993, characteristic_dimension: 10.3126, tortuosity: 1.1521, trap_depth: 0.0017, score: 0.2168}
  - name: cup-easy-049
    dim: 2
    family: cup
    tier: easy
    step_limit: 69
    start: {position: [12.779, 33.768], heading: -0.486}
    target: {center: [40.576, 21.66], radius: 2.0}
    obstacles:
      - {center: [27.659, 21.332], radius: 1.5}
      - {center: [26.742, 21.732], radius: 1.5}
      - {center: [30.854, 28.667], radius: 1.5}
      - {center: [29.937, 29.066], radius: 1.5}
      - {center: [28.576, 20.933], radius: 1.5}
      - {center: [29.108, 22.155], radius: 1.5}
      - {center: [29.641, 23.378], radius: 1.5}
      - {center: [30.173, 24.6], radius: 1.5}
      - {center: [30.706, 25.823], radius: 1.5}
      - {center: [31.238, 27.045], radius: 1.5}
      - {center: [31.77, 28.268], radius: 1.5}
    oracle: {waypoints: [[12.779, 33.768], [31.375, 33.875], [34.625, 32.375], [40.625, 24.625], [40.576, 21.66]], planned_length: 34.9423, driven_length: 34.3098, optimal_time: 11.4366, step_limit: 69, oracle_steps: 38, min_clearance: 3.1813, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2718, average_visibility: 6.8233, dispersion: 1.1348, characteristic_dimension: 10.2989, tortuosity: 1.1525, trap_depth: 0.0363, score: 0.2198}
