layouts:
  - name: v_pocket-medium-000
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [34.371, 40.601], heading: -1.88}
    target: {center: [20.239, 11.121], radius: 2.0}
    obstacles:
      - {center: [25.286, 20.954], radius: 1.5}
      - {center: [24.147, 21.93], radius: 1.5}
      - {center: [23.008, 22.907], radius: 1.5}
      - {center: [21.87, 23.883], radius: 1.5}
      - {center: [20.731, 24.86], radius: 1.5}
      - {center: [26.76, 20.678], radius: 1.5}
      - {center: [28.235, 20.401], radius: 1.5}
      - {center: [29.709, 20.125], radius: 1.5}
      - {center: [31.183, 19.849], radius: 1.5}
    oracle: {waypoints: [[34.371, 40.601], [17.375, 27.375], [16.625, 25.375], [16.875, 23.375], [20.239, 11.121]], planned_length: 38.3947, driven_length: 37.6012, optimal_time: 12.5337, step_limit: 76, oracle_steps: 39, min_clearance: 2.7112, buffer: 1.0}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.7907, dispersion: 1.0968, characteristic_dimension: 9.5281, tortuosity: 1.1744, score: 0.3077}
  - name: v_pocket-medium-001
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [8.648, 30.046], heading: -0.325}
    target: {center: [38.788, 20.565], radius: 2.0}
    obstacles:
      - {center: [27.659, 23.439], radius: 1.5}
      - {center: [26.182, 23.178], radius: 1.5}
      - {center: [24.705, 22.916], radius: 1.5}
      - {center: [23.228, 22.655], radius: 1.5}
      - {center: [21.751, 22.394], radius: 1.5}
      - {center: [20.274, 22.132], radius: 1.5}
      - {center: [18.797, 21.871], radius: 1.5}
      - {center: [17.32, 21.609], radius: 1.5}
      - {center: [15.843, 21.348], radius: 1.5}
      - {center: [14.366, 21.086], radius: 1.5}
      - {center: [12.889, 20.825], radius: 1.5}
      - {center: [26.598, 24.499], radius: 1.5}
      - {center: [25.536, 25.559], radius: 1.5}
      - {center: [24.475, 26.619], radius: 1.5}
      - {center: [23.414, 27.679], radius: 1.5}
      - {center: [22.352, 28.739], radius: 1.5}
      - {center: [21.291, 29.799], radius: 1.5}
      - {center: [20.23, 30.859], radius: 1.5}
      - {center: [19.168, 31.919], radius: 1.5}
      - {center: [18.107, 32.979], radius: 1.5}
      - {center: [17.045, 34.039], radius: 1.5}
    oracle: {waypoints: [[8.648, 30.046], [14.375, 37.125], [16.125, 38.125], [18.125, 38.125], [19.375, 37.375], [38.788, 20.565]], planned_length: 40.2584, driven_length: 40.0972, optimal_time: 13.3657, step_limit: 81, oracle_steps: 43, min_clearance: 2.5878, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.4611, dispersion: 1.7669, characteristic_dimension: 9.5244, tortuosity: 1.2742, score: 0.3475}
  - name: v_pocket-medium-002
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [40.893, 31.942], heading: -3.091}
    target: {center: [8.631, 32.098], radius: 2.0}
    obstacles:
      - {center: [20.021, 31.408], radius: 1.5}
      - {center: [21.354, 32.094], radius: 1.5}
      - {center: [22.688, 32.78], radius: 1.5}
      - {center: [24.022, 33.466], radius: 1.5}
      - {center: [25.356, 34.152], radius: 1.5}
      - {center: [26.69, 34.839], radius: 1.5}
      - {center: [28.024, 35.525], radius: 1.5}
      - {center: [29.358, 36.211], radius: 1.5}
      - {center: [30.691, 36.897], radius: 1.5}
      - {center: [32.025, 37.583], radius: 1.5}
      - {center: [33.359, 38.269], radius: 1.5}
      - {center: [21.348, 30.709], radius: 1.5}
      - {center: [22.675, 30.01], radius: 1.5}
      - {center: [24.002, 29.311], radius: 1.5}
      - {center: [25.329, 28.612], radius: 1.5}
      - {center: [26.656, 27.912], radius: 1.5}
      - {center: [27.983, 27.213], radius: 1.5}
      - {center: [29.311, 26.514], radius: 1.5}
      - {center: [30.638, 25.815], radius: 1.5}
      - {center: [31.965, 25.116], radius: 1.5}
      - {center: [33.292, 24.417], radius: 1.5}
    oracle: {waypoints: [[40.893, 31.942], [36.625, 40.875], [34.875, 42.125], [32.875, 42.375], [30.875, 41.625], [8.631, 32.098]], planned_length: 40.4007, driven_length: 40.2, optimal_time: 13.4, step_limit: 81, oracle_steps: 43, min_clearance: 2.6428, buffer: 1.0}
    metrics: {closest_obstacle: 2.5156, average_visibility: 6.4752, dispersion: 1.681, characteristic_dimension: 9.5177, tortuosity: 1.2523, score: 0.3419}
  - name: v_pocket-medium-003
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 73
    start: {position: [41.77, 13.915], heading: 2.648}
    target: {center: [12.018, 22.976], radius: 2.0}
    obstacles:
      - {center: [23.757, 20.827], radius: 1.5}
      - {center: [25.022, 21.365], radius: 1.5}
      - {center: [26.288, 21.904], radius: 1.5}
      - {center: [27.553, 22.443], radius: 1.5}
      - {center: [28.818, 22.981], radius: 1.5}
      - {center: [30.083, 23.52], radius: 1.5}
      - {center: [31.348, 24.058], radius: 1.5}
      - {center: [32.613, 24.597], radius: 1.5}
      - {center: [33.878, 25.136], radius: 1.5}
      - {center: [24.507, 19.674], radius: 1.5}
      - {center: [25.258, 18.522], radius: 1.5}
      - {center: [26.008, 17.37], radius: 1.5}
      - {center: [26.758, 16.217], radius: 1.5}
      - {center: [27.508, 15.065], radius: 1.5}
      - {center: [28.258, 13.913], radius: 1.5}
      - {center: [29.008, 12.76], radius: 1.5}
      - {center: [29.758, 11.608], radius: 1.5}
    oracle: {waypoints: [[41.77, 13.915], [30.875, 7.625], [29.625, 7.375], [27.625, 8.125], [23.875, 11.625], [12.018, 22.976]], planned_length: 37.5351, driven_length: 36.3655, optimal_time: 12.1218, step_limit: 73, oracle_steps: 39, min_clearance: 2.3937, buffer: 1.0}
    metrics: {closest_obstacle: 2.5028, average_visibility: 6.6496, dispersion: 1.4737, characteristic_dimension: 9.5032, tortuosity: 1.2069, score: 0.3264}
  - name: v_pocket-medium-004
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [32.849, 11.835], heading: 1.956}
    target: {center: [14.312, 39.59], radius: 2.0}
    obstacles:
      - {center: [21.956, 30.004], radius: 1.5}
      - {center: [23.276, 29.619], radius: 1.5}
      - {center: [24.596, 29.234], radius: 1.5}
      - {center: [25.915, 28.849], radius: 1.5}
      - {center: [27.235, 28.464], radius: 1.5}
      - {center: [28.555, 28.079], radius: 1.5}
      - {center: [29.875, 27.694], radius: 1.5}
      - {center: [31.195, 27.309], radius: 1.5}
      - {center: [32.515, 26.924], radius: 1.5}
      - {center: [21.806, 28.637], radius: 1.5}
      - {center: [21.656, 27.271], radius: 1.5}
      - {center: [21.506, 25.904], radius: 1.5}
      - {center: [21.356, 24.537], radius: 1.5}
      - {center: [21.206, 23.17], radius: 1.5}
      - {center: [21.056, 21.803], radius: 1.5}
      - {center: [20.906, 20.437], radius: 1.5}
      - {center: [20.756, 19.07], radius: 1.5}
    oracle: {waypoints: [[32.849, 11.835], [18.875, 15.375], [16.375, 17.625], [14.312, 39.59]], planned_length: 39.8405, driven_length: 39.5949, optimal_time: 13.1983, step_limit: 80, oracle_steps: 42, min_clearance: 2.2994, buffer: 1.0}
    metrics: {closest_obstacle: 2.5051, average_visibility: 6.7061, dispersion: 1.4037, characteristic_dimension: 9.5097, tortuosity: 1.1937, score: 0.321}
  - name: v_pocket-medium-005
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [32.003, 11.241], heading: 1.755}
    target: {center: [13.576, 38.077], radius: 2.0}
    obstacles:
      - {center: [21.633, 28.0], radius: 1.5}
      - {center: [22.957, 27.632], radius: 1.5}
      - {center: [24.282, 27.264], radius: 1.5}
      - {center: [25.607, 26.896], radius: 1.5}
      - {center: [26.932, 26.528], radius: 1.5}
      - {center: [28.257, 26.16], radius: 1.5}
      - {center: [29.582, 25.792], radius: 1.5}
      - {center: [30.907, 25.424], radius: 1.5}
      - {center: [32.231, 25.056], radius: 1.5}
      - {center: [21.5, 26.631], radius: 1.5}
      - {center: [21.368, 25.263], radius: 1.5}
      - {center: [21.236, 23.894], radius: 1.5}
      - {center: [21.103, 22.525], radius: 1.5}
      - {center: [20.971, 21.157], radius: 1.5}
      - {center: [20.839, 19.788], radius: 1.5}
      - {center: [20.706, 18.42], radius: 1.5}
      - {center: [20.574, 17.051], radius: 1.5}
    oracle: {waypoints: [[32.003, 11.241], [19.125, 13.125], [17.125, 14.625], [13.625, 26.125], [13.576, 38.077]], planned_length: 39.488, driven_length: 38.7806, optimal_time: 12.9269, step_limit: 78, oracle_steps: 42, min_clearance: 2.466, buffer: 1.0}
    metrics: {closest_obstacle: 2.5069, average_visibility: 6.7494, dispersion: 1.3082, characteristic_dimension: 9.5207, tortuosity: 1.213, score: 0.3198}
  - name: v_pocket-medium-006
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [28.841, 41.555], heading: -1.784}
    target: {center: [18.359, 13.083], radius: 2.0}
    obstacles:
      - {center: [23.559, 23.73], radius: 1.5}
      - {center: [23.369, 25.218], radius: 1.5}
      - {center: [23.179, 26.706], radius: 1.5}
      - {center: [22.989, 28.194], radius: 1.5}
      - {center: [22.798, 29.682], radius: 1.5}
      - {center: [22.608, 31.17], radius: 1.5}
      - {center: [22.418, 32.658], radius: 1.5}
      - {center: [22.228, 34.146], radius: 1.5}
      - {center: [22.037, 35.633], radius: 1.5}
      - {center: [21.847, 37.121], radius: 1.5}
      - {center: [21.657, 38.609], radius: 1.5}
      - {center: [24.669, 24.74], radius: 1.5}
      - {center: [25.779, 25.749], radius: 1.5}
      - {center: [26.888, 26.758], radius: 1.5}
      - {center: [27.998, 27.767], radius: 1.5}
      - {center: [29.108, 28.777], radius: 1.5}
      - {center: [30.217, 29.786], radius: 1.5}
      - {center: [31.327, 30.795], radius: 1.5}
      - {center: [32.437, 31.805], radius: 1.5}
      - {center: [33.546, 32.814], radius: 1.5}
      - {center: [34.656, 33.823], radius: 1.5}
    oracle: {waypoints: [[28.841, 41.555], [21.875, 42.625], [20.375, 42.625], [18.625, 41.375], [17.625, 39.625], [18.359, 13.083]], planned_length: 39.266, driven_length: 39.386, optimal_time: 13.1287, step_limit: 79, oracle_steps: 43, min_clearance: 2.7022, buffer: 1.0}
    metrics: {closest_obstacle: 2.5029, average_visibility: 6.468, dispersion: 1.7736, characteristic_dimension: 9.5069, tortuosity: 1.2942, score: 0.3502}
  - name: v_pocket-medium-007
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [25.719, 11.275], heading: 2.18}
    target: {center: [15.157, 41.873], radius: 2.0}
    obstacles:
      - {center: [18.833, 31.775], radius: 1.5}
      - {center: [20.33, 31.881], radius: 1.5}
      - {center: [21.826, 31.987], radius: 1.5}
      - {center: [23.322, 32.093], radius: 1.5}
      - {center: [24.819, 32.199], radius: 1.5}
      - {center: [17.591, 30.936], radius: 1.5}
      - {center: [16.348, 30.096], radius: 1.5}
      - {center: [15.105, 29.256], radius: 1.5}
      - {center: [13.862, 28.416], radius: 1.5}
    oracle: {waypoints: [[25.719, 11.275], [10.375, 26.125], [9.625, 28.375], [10.375, 30.625], [15.157, 41.873]], planned_length: 38.319, driven_length: 37.0823, optimal_time: 12.3608, step_limit: 75, oracle_steps: 38, min_clearance: 2.5909, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.7879, dispersion: 1.0839, characteristic_dimension: 9.5161, tortuosity: 1.1838, score: 0.3091}
  - name: v_pocket-medium-008
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [40.043, 17.204], heading: 2.343}
    target: {center: [12.357, 34.861], radius: 2.0}
    obstacles:
      - {center: [20.92, 28.224], radius: 1.5}
      - {center: [22.027, 29.237], radius: 1.5}
      - {center: [23.133, 30.25], radius: 1.5}
      - {center: [24.24, 31.263], radius: 1.5}
      - {center: [25.346, 32.276], radius: 1.5}
      - {center: [20.469, 26.794], radius: 1.5}
      - {center: [20.017, 25.363], radius: 1.5}
      - {center: [19.565, 23.933], radius: 1.5}
      - {center: [19.113, 22.503], radius: 1.5}
    oracle: {waypoints: [[40.043, 17.204], [28.125, 35.375], [26.125, 36.375], [23.625, 36.125], [12.357, 34.861]], planned_length: 37.8179, driven_length: 37.0704, optimal_time: 12.3568, step_limit: 75, oracle_steps: 38, min_clearance: 2.5533, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.7907, dispersion: 1.098, characteristic_dimension: 9.5137, tortuosity: 1.1517, score: 0.3049}
  - name: v_pocket-medium-009
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [7.432, 20.794], heading: 0.115}
    target: {center: [39.553, 29.065], radius: 2.0}
    obstacles:
      - {center: [27.893, 26.444], radius: 1.5}
      - {center: [27.878, 24.944], radius: 1.5}
      - {center: [27.864, 23.444], radius: 1.5}
      - {center: [27.849, 21.944], radius: 1.5}
      - {center: [27.834, 20.444], radius: 1.5}
      - {center: [27.156, 27.75], radius: 1.5}
      - {center: [26.419, 29.056], radius: 1.5}
      - {center: [25.681, 30.362], radius: 1.5}
      - {center: [24.944, 31.669], radius: 1.5}
    oracle: {waypoints: [[7.432, 20.794], [27.625, 16.375], [29.625, 16.625], [34.875, 21.625], [39.553, 29.065]], planned_length: 38.7249, driven_length: 37.9001, optimal_time: 12.6334, step_limit: 76, oracle_steps: 39, min_clearance: 2.5729, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.8186, dispersion: 1.0128, characteristic_dimension: 9.5047, tortuosity: 1.1675, score: 0.3045}
  - name: v_pocket-medium-010
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
    start: {position: [37.228, 37.729], heading: -1.992}
    target: {center: [18.751, 12.46], radius: 2.0}
    obstacles:
      - {center: [23.452, 21.04], radius: 1.5}
      - {center: [23.361, 22.412], radius: 1.5}
      - {center: [23.269, 23.784], radius: 1.5}
      - {center: [23.177, 25.156], radius: 1.5}
      - {center: [23.085, 26.528], radius: 1.5}
      - {center: [22.994, 27.9], radius: 1.5}
      - {center: [22.902, 29.272], radius: 1.5}
      - {center: [22.81, 30.644], radius: 1.5}
      - {center: [22.719, 32.015], radius: 1.5}
      - {center: [24.787, 21.369], radius: 1.5}
      - {center: [26.123, 21.697], radius: 1.5}
      - {center: [27.458, 22.026], radius: 1.5}
      - {center: [28.793, 22.354], radius: 1.5}
      - {center: [30.128, 22.683], radius: 1.5}
      - {center: [31.463, 23.011], radius: 1.5}
      - {center: [32.798, 23.34], radius: 1.5}
      - {center: [34.134, 23.668], radius: 1.5}
    oracle: {waypoints: [[37.228, 37.729], [38.375, 23.625], [37.625, 21.375], [27.125, 12.375], [18.751, 12.46]], planned_length: 38.726, driven_length: 38.3822, optimal_time: 12.7941, step_limit: 77, oracle_steps: 40, min_clearance: 2.5125, buffer: 1.0}
    metrics: {closest_obstacle: 2.5133, average_visibility: 6.7851, dispersion: 1.1282, characteristic_dimension: 9.5203, tortuosity: 1.2371, score: 0.3173}
  - name: v_pocket-medium-011
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 83
    start: {position: [41.798, 26.048], heading: -2.393}
    target: {center: [10.492, 17.391], radius: 2.0}
    obstacles:
      - {center: [22.62, 20.327], radius: 1.5}
      - {center: [23.717, 21.349], radius: 1.5}
      - {center: [24.815, 22.371], radius: 1.5}
      - {center: [25.913, 23.393], radius: 1.5}
      - {center: [27.011, 24.415], radius: 1.5}
      - {center: [28.108, 25.438], radius: 1.5}
      - {center: [29.206, 26.46], radius: 1.5}
      - {center: [30.304, 27.482], radius: 1.5}
      - {center: [31.402, 28.504], radius: 1.5}
      - {center: [32.5, 29.526], radius: 1.5}
      - {center: [33.597, 30.548], radius: 1.5}
      - {center: [24.087, 20.014], radius: 1.5}
      - {center: [25.554, 19.701], radius: 1.5}
      - {center: [27.021, 19.388], radius: 1.5}
      - {center: [28.488, 19.075], radius: 1.5}
      - {center: [29.955, 18.762], radius: 1.5}
      - {center: [31.422, 18.449], radius: 1.5}
      - {center: [32.889, 18.136], radius: 1.5}
      - {center: [34.356, 17.823], radius: 1.5}
      - {center: [35.823, 17.51], radius: 1.5}
      - {center: [37.29, 17.197], radius: 1.5}
    oracle: {waypoints: [[41.798, 26.048], [36.375, 33.625], [34.625, 34.625], [32.625, 34.625], [30.875, 33.625], [10.492, 17.391]], planned_length: 41.4067, driven_length: 41.0381, optimal_time: 13.6794, step_limit: 83, oracle_steps: 45, min_clearance: 2.7223, buffer: 1.0}
    metrics: {closest_obstacle: 2.5223, average_visibility: 6.4907, dispersion: 1.7126, characteristic_dimension: 9.5426, tortuosity: 1.2748, score: 0.3443}
  - name: v_pocket-medium-012
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [7.776, 33.147], heading: 0.23}
    target: {center: [39.771, 24.201], radius: 2.0}
    obstacles:
      - {center: [27.903, 27.195], radius: 1.5}
      - {center: [27.139, 25.904], radius: 1.5}
      - {center: [26.375, 24.613], radius: 1.5}
      - {center: [25.611, 23.322], radius: 1.5}
      - {center: [24.846, 22.031], radius: 1.5}
      - {center: [27.919, 28.695], radius: 1.5}
      - {center: [27.935, 30.195], radius: 1.5}
      - {center: [27.951, 31.694], radius: 1.5}
      - {center: [27.968, 33.194], radius: 1.5}
    oracle: {waypoints: [[7.776, 33.147], [22.125, 18.875], [24.125, 17.875], [26.375, 18.125], [39.771, 24.201]], planned_length: 39.4476, driven_length: 38.5938, optimal_time: 12.8646, step_limit: 78, oracle_steps: 41, min_clearance: 2.8168, buffer: 1.0}
    metrics: {closest_obstacle: 2.5399, average_visibility: 6.8063, dispersion: 1.0189, characteristic_dimension: 9.5464, tortuosity: 1.1874, score: 0.3057}
  - name: v_pocket-medium-013
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [41.787, 26.161], heading: -2.69}
    target: {center: [10.634, 14.928], radius: 2.0}
    obstacles:
      - {center: [20.493, 19.903], radius: 1.5}
      - {center: [21.51, 21.006], radius: 1.5}
      - {center: [22.526, 22.108], radius: 1.5}
      - {center: [23.543, 23.211], radius: 1.5}
      - {center: [24.56, 24.314], radius: 1.5}
      - {center: [25.576, 25.417], radius: 1.5}
      - {center: [26.593, 26.52], radius: 1.5}
      - {center: [27.61, 27.623], radius: 1.5}
      - {center: [28.626, 28.726], radius: 1.5}
      - {center: [29.643, 29.829], radius: 1.5}
      - {center: [30.66, 30.932], radius: 1.5}
      - {center: [21.98, 19.702], radius: 1.5}
      - {center: [23.466, 19.502], radius: 1.5}
      - {center: [24.953, 19.302], radius: 1.5}
      - {center: [26.439, 19.102], radius: 1.5}
      - {center: [27.926, 18.902], radius: 1.5}
      - {center: [29.412, 18.701], radius: 1.5}
      - {center: [30.899, 18.501], radius: 1.5}
      - {center: [32.386, 18.301], radius: 1.5}
      - {center: [33.872, 18.101], radius: 1.5}
      - {center: [35.359, 17.9], radius: 1.5}
    oracle: {waypoints: [[41.787, 26.161], [39.125, 16.125], [37.625, 14.375], [35.875, 13.875], [10.875, 14.875], [10.634, 14.928]], planned_length: 39.7747, driven_length: 38.9517, optimal_time: 12.9839, step_limit: 78, oracle_steps: 41, min_clearance: 2.6406, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.4963, dispersion: 1.7143, characteristic_dimension: 9.5053, tortuosity: 1.2011, score: 0.336}
  - name: v_pocket-medium-014
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [16.3, 14.125], heading: 0.688}
    target: {center: [37.955, 37.145], radius: 2.0}
    obstacles:
      - {center: [29.86, 30.332], radius: 1.5}
      - {center: [29.782, 28.959], radius: 1.5}
      - {center: [29.704, 27.587], radius: 1.5}
      - {center: [29.626, 26.214], radius: 1.5}
      - {center: [29.548, 24.841], radius: 1.5}
      - {center: [29.47, 23.468], radius: 1.5}
      - {center: [29.392, 22.095], radius: 1.5}
      - {center: [29.314, 20.723], radius: 1.5}
      - {center: [29.236, 19.35], radius: 1.5}
      - {center: [28.494, 30.171], radius: 1.5}
      - {center: [27.129, 30.009], radius: 1.5}
      - {center: [25.763, 29.847], radius: 1.5}
      - {center: [24.398, 29.686], radius: 1.5}
      - {center: [23.032, 29.524], radius: 1.5}
      - {center: [21.667, 29.362], radius: 1.5}
      - {center: [20.301, 29.201], radius: 1.5}
      - {center: [18.936, 29.039], radius: 1.5}
    oracle: {waypoints: [[16.3, 14.125], [30.625, 15.375], [32.625, 16.875], [37.875, 32.375], [37.955, 37.145]], planned_length: 38.0151, driven_length: 37.3971, optimal_time: 12.4657, step_limit: 75, oracle_steps: 39, min_clearance: 2.3561, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.6862, dispersion: 1.3636, characteristic_dimension: 9.5115, tortuosity: 1.2028, score: 0.3219}
  - name: v_pocket-medium-015
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [35.461, 40.486], heading: -1.344}
    target: {center: [27.76, 11.075], radius: 2.0}
    obstacles:
      - {center: [29.621, 22.716], radius: 1.5}
      - {center: [29.288, 24.179], radius: 1.5}
      - {center: [28.955, 25.641], radius: 1.5}
      - {center: [28.622, 27.104], radius: 1.5}
      - {center: [28.289, 28.566], radius: 1.5}
      - {center: [27.956, 30.029], radius: 1.5}
      - {center: [27.623, 31.491], radius: 1.5}
      - {center: [27.29, 32.954], radius: 1.5}
      - {center: [26.957, 34.417], radius: 1.5}
      - {center: [26.624, 35.879], radius: 1.5}
      - {center: [26.291, 37.342], radius: 1.5}
      - {center: [30.628, 23.828], radius: 1.5}
      - {center: [31.635, 24.939], radius: 1.5}
      - {center: [32.642, 26.051], radius: 1.5}
      - {center: [33.649, 27.163], radius: 1.5}
      - {center: [34.656, 28.274], radius: 1.5}
      - {center: [35.663, 29.386], radius: 1.5}
      - {center: [36.67, 30.498], radius: 1.5}
      - {center: [37.677, 31.609], radius: 1.5}
      - {center: [38.684, 32.721], radius: 1.5}
      - {center: [39.691, 33.833], radius: 1.5}
    oracle: {waypoints: [[35.461, 40.486], [42.125, 37.125], [43.375, 35.875], [43.875, 33.375], [42.875, 31.125], [27.76, 11.075]], planned_length: 39.3522, driven_length: 38.9267, optimal_time: 12.9756, step_limit: 78, oracle_steps: 41, min_clearance: 2.8693, buffer: 1.0}
    metrics: {closest_obstacle: 2.5109, average_visibility: 6.4827, dispersion: 2.0503, characteristic_dimension: 8.8126, tortuosity: 1.2944, score: 0.3691}
  - name: v_pocket-medium-016
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 68
    start: {position: [25.846, 43.793], heading: -1.567}
    target: {center: [26.672, 13.791], radius: 2.0}
    obstacles:
      - {center: [24.909, 23.419], radius: 1.5}
      - {center: [23.45, 23.767], radius: 1.5}
      - {center: [21.99, 24.115], radius: 1.5}
      - {center: [20.531, 24.463], radius: 1.5}
      - {center: [19.072, 24.811], radius: 1.5}
      - {center: [26.346, 23.847], radius: 1.5}
      - {center: [27.784, 24.275], radius: 1.5}
      - {center: [29.222, 24.703], radius: 1.5}
      - {center: [30.659, 25.131], radius: 1.5}
    oracle: {waypoints: [[25.846, 43.793], [34.625, 26.375], [34.875, 24.625], [34.125, 22.875], [26.672, 13.791]], planned_length: 34.9272, driven_length: 33.8269, optimal_time: 11.2756, step_limit: 68, oracle_steps: 35, min_clearance: 2.6226, buffer: 1.0}
    metrics: {closest_obstacle: 2.5745, average_visibility: 6.7757, dispersion: 1.2624, characteristic_dimension: 9.5747, tortuosity: 1.1637, score: 0.3075}
  - name: v_pocket-medium-017
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 73
    start: {position: [32.063, 42.883], heading: -1.397}
    target: {center: [31.283, 10.262], radius: 2.0}
    obstacles:
      - {center: [32.66, 23.501], radius: 1.5}
      - {center: [31.221, 23.924], radius: 1.5}
      - {center: [29.781, 24.347], radius: 1.5}
      - {center: [28.342, 24.77], radius: 1.5}
      - {center: [26.903, 25.192], radius: 1.5}
      - {center: [34.118, 23.855], radius: 1.5}
      - {center: [35.575, 24.208], radius: 1.5}
      - {center: [37.033, 24.562], radius: 1.5}
      - {center: [38.491, 24.915], radius: 1.5}
    oracle: {waypoints: [[32.063, 42.883], [22.875, 26.375], [22.875, 24.125], [23.875, 22.375], [31.283, 10.262]], planned_length: 37.357, driven_length: 36.3327, optimal_time: 12.1109, step_limit: 73, oracle_steps: 38, min_clearance: 2.5991, buffer: 1.0}
    metrics: {closest_obstacle: 2.527, average_visibility: 6.8077, dispersion: 1.0464, characteristic_dimension: 9.5311, tortuosity: 1.1449, score: 0.3009}
  - name: v_pocket-medium-018
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [10.971, 16.19], heading: 0.114}
    target: {center: [38.94, 34.661], radius: 2.0}
    obstacles:
      - {center: [27.875, 26.787], radius: 1.5}
      - {center: [28.35, 25.364], radius: 1.5}
      - {center: [28.824, 23.941], radius: 1.5}
      - {center: [29.299, 22.518], radius: 1.5}
      - {center: [29.773, 21.095], radius: 1.5}
      - {center: [26.753, 27.782], radius: 1.5}
      - {center: [25.63, 28.777], radius: 1.5}
      - {center: [24.508, 29.772], radius: 1.5}
      - {center: [23.385, 30.767], radius: 1.5}
    oracle: {waypoints: [[10.971, 16.19], [20.375, 33.625], [22.375, 34.875], [38.94, 34.661]], planned_length: 38.7343, driven_length: 38.6305, optimal_time: 12.8768, step_limit: 78, oracle_steps: 41, min_clearance: 2.5891, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.8116, dispersion: 1.0, characteristic_dimension: 9.5193, tortuosity: 1.1556, score: 0.3022}
  - name: v_pocket-medium-019
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [25.715, 12.277], heading: 2.274}
    target: {center: [13.674, 41.465], radius: 2.0}
    obstacles:
      - {center: [18.271, 32.555], radius: 1.5}
      - {center: [19.49, 31.918], radius: 1.5}
      - {center: [20.708, 31.282], radius: 1.5}
      - {center: [21.927, 30.645], radius: 1.5}
      - {center: [23.146, 30.008], radius: 1.5}
      - {center: [24.365, 29.372], radius: 1.5}
      - {center: [25.583, 28.735], radius: 1.5}
      - {center: [26.802, 28.098], radius: 1.5}
      - {center: [28.021, 27.462], radius: 1.5}
      - {center: [17.856, 31.244], radius: 1.5}
      - {center: [17.44, 29.933], radius: 1.5}
      - {center: [17.025, 28.623], radius: 1.5}
      - {center: [16.61, 27.312], radius: 1.5}
      - {center: [16.194, 26.001], radius: 1.5}
      - {center: [15.779, 24.69], radius: 1.5}
      - {center: [15.363, 23.38], radius: 1.5}
      - {center: [14.948, 22.069], radius: 1.5}
    oracle: {waypoints: [[25.715, 12.277], [12.375, 18.875], [11.125, 20.375], [10.875, 22.375], [13.674, 41.465]], planned_length: 38.1447, driven_length: 37.8053, optimal_time: 12.6018, step_limit: 76, oracle_steps: 39, min_clearance: 2.3176, buffer: 1.0}
    metrics: {closest_obstacle: 2.5038, average_visibility: 6.6162, dispersion: 1.4805, characteristic_dimension: 9.5135, tortuosity: 1.2081, score: 0.3275}
  - name: v_pocket-medium-020
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [8.711, 26.489], heading: -0.207}
    target: {center: [39.332, 32.704], radius: 2.0}
    obstacles:
      - {center: [29.609, 31.274], radius: 1.5}
      - {center: [28.753, 30.198], radius: 1.5}
      - {center: [27.896, 29.123], radius: 1.5}
      - {center: [27.04, 28.047], radius: 1.5}
      - {center: [26.183, 26.971], radius: 1.5}
      - {center: [25.327, 25.896], radius: 1.5}
      - {center: [24.47, 24.82], radius: 1.5}
      - {center: [23.614, 23.744], radius: 1.5}
      - {center: [22.757, 22.669], radius: 1.5}
      - {center: [28.401, 31.931], radius: 1.5}
      - {center: [27.193, 32.587], radius: 1.5}
      - {center: [25.985, 33.244], radius: 1.5}
      - {center: [24.777, 33.901], radius: 1.5}
      - {center: [23.569, 34.557], radius: 1.5}
      - {center: [22.361, 35.214], radius: 1.5}
      - {center: [21.153, 35.871], radius: 1.5}
      - {center: [19.945, 36.527], radius: 1.5}
    oracle: {waypoints: [[8.711, 26.489], [21.625, 18.625], [23.875, 18.625], [25.125, 19.375], [39.332, 32.704]], planned_length: 38.3085, driven_length: 37.8697, optimal_time: 12.6232, step_limit: 76, oracle_steps: 39, min_clearance: 2.3845, buffer: 1.0}
    metrics: {closest_obstacle: 2.5228, average_visibility: 6.5939, dispersion: 1.5613, characteristic_dimension: 9.5241, tortuosity: 1.2261, score: 0.3317}
  - name: v_pocket-medium-021
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [36.374, 10.162], heading: 1.811}
    target: {center: [18.352, 38.605], radius: 2.0}
    obstacles:
      - {center: [23.12, 28.432], radius: 1.5}
      - {center: [24.417, 27.679], radius: 1.5}
      - {center: [25.714, 26.926], radius: 1.5}
      - {center: [27.011, 26.173], radius: 1.5}
      - {center: [28.309, 25.419], radius: 1.5}
      - {center: [29.606, 24.666], radius: 1.5}
      - {center: [30.903, 23.913], radius: 1.5}
      - {center: [32.2, 23.16], radius: 1.5}
      - {center: [33.497, 22.407], radius: 1.5}
      - {center: [34.794, 21.653], radius: 1.5}
      - {center: [36.092, 20.9], radius: 1.5}
      - {center: [23.247, 26.938], radius: 1.5}
      - {center: [23.374, 25.443], radius: 1.5}
      - {center: [23.501, 23.948], radius: 1.5}
      - {center: [23.628, 22.454], radius: 1.5}
      - {center: [23.755, 20.959], radius: 1.5}
      - {center: [23.882, 19.464], radius: 1.5}
      - {center: [24.009, 17.97], radius: 1.5}
      - {center: [24.136, 16.475], radius: 1.5}
      - {center: [24.263, 14.981], radius: 1.5}
      - {center: [24.39, 13.486], radius: 1.5}
    oracle: {waypoints: [[36.374, 10.162], [40.125, 20.125], [40.125, 22.125], [39.125, 23.625], [19.375, 38.625], [18.352, 38.605]], planned_length: 40.2721, driven_length: 39.5166, optimal_time: 13.1722, step_limit: 80, oracle_steps: 41, min_clearance: 2.685, buffer: 1.0}
    metrics: {closest_obstacle: 2.5048, average_visibility: 6.5442, dispersion: 1.5951, characteristic_dimension: 9.5284, tortuosity: 1.196, score: 0.3304}
  - name: v_pocket-medium-022
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [12.507, 14.132], heading: 0.266}
    target: {center: [38.431, 32.785], radius: 2.0}
    obstacles:
      - {center: [28.613, 26.76], radius: 1.5}
      - {center: [28.275, 25.427], radius: 1.5}
      - {center: [27.936, 24.095], radius: 1.5}
      - {center: [27.597, 22.762], radius: 1.5}
      - {center: [27.258, 21.43], radius: 1.5}
      - {center: [26.919, 20.097], radius: 1.5}
      - {center: [26.581, 18.764], radius: 1.5}
      - {center: [26.242, 17.432], radius: 1.5}
      - {center: [25.903, 16.099], radius: 1.5}
      - {center: [27.242, 26.862], radius: 1.5}
      - {center: [25.871, 26.965], radius: 1.5}
      - {center: [24.5, 27.067], radius: 1.5}
      - {center: [23.129, 27.169], radius: 1.5}
      - {center: [21.757, 27.271], radius: 1.5}
      - {center: [20.386, 27.373], radius: 1.5}
      - {center: [19.015, 27.476], radius: 1.5}
      - {center: [17.644, 27.578], radius: 1.5}
    oracle: {waypoints: [[12.507, 14.132], [26.125, 11.875], [28.125, 12.625], [38.375, 23.375], [38.431, 32.785]], planned_length: 40.2034, driven_length: 39.5263, optimal_time: 13.1754, step_limit: 80, oracle_steps: 41, min_clearance: 2.5039, buffer: 1.0}
    metrics: {closest_obstacle: 2.5059, average_visibility: 6.7972, dispersion: 1.037, characteristic_dimension: 9.5109, tortuosity: 1.2588, score: 0.3179}
  - name: v_pocket-medium-023
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [40.668, 14.545], heading: 2.233}
    target: {center: [13.252, 28.528], radius: 2.0}
    obstacles:
      - {center: [21.997, 24.554], radius: 1.5}
      - {center: [23.001, 25.668], radius: 1.5}
      - {center: [24.005, 26.782], radius: 1.5}
      - {center: [25.009, 27.897], radius: 1.5}
      - {center: [26.013, 29.011], radius: 1.5}
      - {center: [21.684, 23.087], radius: 1.5}
      - {center: [21.372, 21.619], radius: 1.5}
      - {center: [21.059, 20.152], radius: 1.5}
      - {center: [20.747, 18.685], radius: 1.5}
    oracle: {waypoints: [[40.668, 14.545], [19.625, 14.625], [18.125, 15.625], [13.375, 20.625], [13.252, 28.528]], planned_length: 37.6464, driven_length: 37.3935, optimal_time: 12.4645, step_limit: 75, oracle_steps: 40, min_clearance: 2.7253, buffer: 1.0}
    metrics: {closest_obstacle: 2.5012, average_visibility: 6.8356, dispersion: 1.0526, characteristic_dimension: 9.5094, tortuosity: 1.2232, score: 0.3128}
  - name: v_pocket-medium-024
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
    start: {position: [41.807, 32.999], heading: -2.464}
    target: {center: [12.825, 22.759], radius: 2.0}
    obstacles:
      - {center: [24.19, 26.945], radius: 1.5}
      - {center: [25.214, 28.041], radius: 1.5}
      - {center: [26.237, 29.138], radius: 1.5}
      - {center: [27.261, 30.234], radius: 1.5}
      - {center: [28.285, 31.33], radius: 1.5}
      - {center: [29.309, 32.426], radius: 1.5}
      - {center: [30.333, 33.523], radius: 1.5}
      - {center: [31.356, 34.619], radius: 1.5}
      - {center: [32.38, 35.715], radius: 1.5}
      - {center: [33.404, 36.812], radius: 1.5}
      - {center: [34.428, 37.908], radius: 1.5}
      - {center: [25.675, 26.735], radius: 1.5}
      - {center: [27.16, 26.525], radius: 1.5}
      - {center: [28.646, 26.315], radius: 1.5}
      - {center: [30.131, 26.106], radius: 1.5}
      - {center: [31.616, 25.896], radius: 1.5}
      - {center: [33.101, 25.686], radius: 1.5}
      - {center: [34.587, 25.476], radius: 1.5}
      - {center: [36.072, 25.266], radius: 1.5}
      - {center: [37.557, 25.057], radius: 1.5}
      - {center: [39.042, 24.847], radius: 1.5}
    oracle: {waypoints: [[41.807, 32.999], [43.125, 24.875], [42.875, 23.125], [41.375, 21.375], [39.125, 20.625], [12.825, 22.759]], planned_length: 41.061, driven_length: 40.5001, optimal_time: 13.5, step_limit: 82, oracle_steps: 43, min_clearance: 2.7479, buffer: 1.0}
    metrics: {closest_obstacle: 2.5309, average_visibility: 6.4707, dispersion: 1.8313, characteristic_dimension: 9.4587, tortuosity: 1.3358, score: 0.3563}
  - name: v_pocket-medium-025
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
    start: {position: [39.509, 35.44], heading: -2.103}
    target: {center: [11.659, 18.364], radius: 2.0}
    obstacles:
      - {center: [21.403, 25.877], radius: 1.5}
      - {center: [21.839, 27.181], radius: 1.5}
      - {center: [22.274, 28.485], radius: 1.5}
      - {center: [22.71, 29.789], radius: 1.5}
      - {center: [23.146, 31.093], radius: 1.5}
      - {center: [23.582, 32.397], radius: 1.5}
      - {center: [24.018, 33.701], radius: 1.5}
      - {center: [24.454, 35.006], radius: 1.5}
      - {center: [24.89, 36.31], radius: 1.5}
      - {center: [22.762, 25.674], radius: 1.5}
      - {center: [24.122, 25.471], radius: 1.5}
      - {center: [25.482, 25.268], radius: 1.5}
      - {center: [26.842, 25.066], radius: 1.5}
      - {center: [28.202, 24.863], radius: 1.5}
      - {center: [29.562, 24.66], radius: 1.5}
      - {center: [30.922, 24.457], radius: 1.5}
      - {center: [32.282, 24.254], radius: 1.5}
    oracle: {waypoints: [[39.509, 35.44], [35.875, 22.125], [31.875, 18.375], [11.659, 18.364]], planned_length: 39.5009, driven_length: 38.1032, optimal_time: 12.7011, step_limit: 77, oracle_steps: 39, min_clearance: 2.5121, buffer: 1.0}
    metrics: {closest_obstacle: 2.5111, average_visibility: 6.7913, dispersion: 1.4125, characteristic_dimension: 9.512, tortuosity: 1.2092, score: 0.3207}
  - name: v_pocket-medium-026
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 69
    start: {position: [23.101, 6.913], heading: 1.763}
    target: {center: [25.734, 36.971], radius: 2.0}
    obstacles:
      - {center: [26.155, 26.317], radius: 1.5}
      - {center: [27.564, 25.804], radius: 1.5}
      - {center: [28.974, 25.29], radius: 1.5}
      - {center: [30.383, 24.777], radius: 1.5}
      - {center: [31.793, 24.264], radius: 1.5}
      - {center: [24.677, 26.057], radius: 1.5}
      - {center: [23.2, 25.796], radius: 1.5}
      - {center: [21.723, 25.536], radius: 1.5}
      - {center: [20.246, 25.276], radius: 1.5}
    oracle: {waypoints: [[23.101, 6.913], [16.125, 24.625], [16.375, 26.875], [17.375, 28.125], [25.734, 36.971]], planned_length: 35.0715, driven_length: 34.0474, optimal_time: 11.3491, step_limit: 69, oracle_steps: 35, min_clearance: 2.4715, buffer: 1.0}
    metrics: {closest_obstacle: 2.5225, average_visibility: 6.7824, dispersion: 1.1408, characteristic_dimension: 9.54, tortuosity: 1.1623, score: 0.3066}
  - name: v_pocket-medium-027
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [34.586, 36.509], heading: -2.069}
    target: {center: [14.801, 12.273], radius: 2.0}
    obstacles:
      - {center: [23.109, 20.324], radius: 1.5}
      - {center: [23.414, 21.793], radius: 1.5}
      - {center: [23.719, 23.262], radius: 1.5}
      - {center: [24.024, 24.73], radius: 1.5}
      - {center: [24.328, 26.199], radius: 1.5}
      - {center: [24.633, 27.668], radius: 1.5}
      - {center: [24.938, 29.136], radius: 1.5}
      - {center: [25.243, 30.605], radius: 1.5}
      - {center: [25.548, 32.074], radius: 1.5}
      - {center: [25.853, 33.543], radius: 1.5}
      - {center: [26.157, 35.011], radius: 1.5}
      - {center: [24.487, 20.917], radius: 1.5}
      - {center: [25.865, 21.51], radius: 1.5}
      - {center: [27.243, 22.102], radius: 1.5}
      - {center: [28.621, 22.695], radius: 1.5}
      - {center: [29.999, 23.288], radius: 1.5}
      - {center: [31.377, 23.881], radius: 1.5}
      - {center: [32.755, 24.473], radius: 1.5}
      - {center: [34.133, 25.066], radius: 1.5}
      - {center: [35.51, 25.659], radius: 1.5}
      - {center: [36.888, 26.251], radius: 1.5}
    oracle: {waypoints: [[34.586, 36.509], [26.625, 39.125], [24.625, 38.875], [22.625, 37.375], [14.801, 12.273]], planned_length: 39.1884, driven_length: 38.6884, optimal_time: 12.8961, step_limit: 78, oracle_steps: 42, min_clearance: 2.7453, buffer: 1.0}
    metrics: {closest_obstacle: 2.5104, average_visibility: 6.4911, dispersion: 1.7342, characteristic_dimension: 9.5404, tortuosity: 1.2526, score: 0.3426}
  - name: v_pocket-medium-028
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [18.407, 39.349], heading: -0.996}
    target: {center: [32.088, 8.746], radius: 2.0}
    obstacles:
      - {center: [27.725, 20.534], radius: 1.5}
      - {center: [26.244, 20.297], radius: 1.5}
      - {center: [24.762, 20.06], radius: 1.5}
      - {center: [23.281, 19.823], radius: 1.5}
      - {center: [21.8, 19.586], radius: 1.5}
      - {center: [28.889, 21.48], radius: 1.5}
      - {center: [30.053, 22.425], radius: 1.5}
      - {center: [31.218, 23.371], radius: 1.5}
      - {center: [32.382, 24.317], radius: 1.5}
    oracle: {waypoints: [[18.407, 39.349], [17.625, 18.875], [18.625, 16.875], [31.375, 8.625], [32.088, 8.746]], planned_length: 38.6345, driven_length: 37.5335, optimal_time: 12.5112, step_limit: 76, oracle_steps: 39, min_clearance: 2.7788, buffer: 1.0}
    metrics: {closest_obstacle: 2.5009, average_visibility: 6.8154, dispersion: 1.0128, characteristic_dimension: 9.5436, tortuosity: 1.1525, score: 0.3017}
  - name: v_pocket-medium-029
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [31.236, 39.465], heading: -1.937}
    target: {center: [25.499, 6.787], radius: 2.0}
    obstacles:
      - {center: [26.752, 17.951], radius: 1.5}
      - {center: [26.3, 19.382], radius: 1.5}
      - {center: [25.848, 20.812], radius: 1.5}
      - {center: [25.396, 22.242], radius: 1.5}
      - {center: [24.944, 23.672], radius: 1.5}
      - {center: [24.492, 25.102], radius: 1.5}
      - {center: [24.04, 26.533], radius: 1.5}
      - {center: [23.587, 27.963], radius: 1.5}
      - {center: [23.135, 29.393], radius: 1.5}
      - {center: [22.683, 30.823], radius: 1.5}
      - {center: [22.231, 32.254], radius: 1.5}
      - {center: [27.665, 19.142], radius: 1.5}
      - {center: [28.577, 20.333], radius: 1.5}
      - {center: [29.489, 21.523], radius: 1.5}
      - {center: [30.401, 22.714], radius: 1.5}
      - {center: [31.314, 23.905], radius: 1.5}
      - {center: [32.226, 25.096], radius: 1.5}
      - {center: [33.138, 26.286], radius: 1.5}
      - {center: [34.05, 27.477], radius: 1.5}
      - {center: [34.963, 28.668], radius: 1.5}
      - {center: [35.875, 29.858], radius: 1.5}
    oracle: {waypoints: [[31.236, 39.465], [39.375, 32.125], [39.875, 30.625], [39.875, 28.625], [25.499, 6.787]], planned_length: 40.6861, driven_length: 40.0612, optimal_time: 13.3537, step_limit: 81, oracle_steps: 43, min_clearance: 2.5397, buffer: 1.0}
    metrics: {closest_obstacle: 2.5008, average_visibility: 6.4682, dispersion: 1.7317, characteristic_dimension: 9.5021, tortuosity: 1.2263, score: 0.3408}
  - name: v_pocket-medium-030
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 74
    start: {position: [20.376, 43.388], heading: -1.839}
    target: {center: [16.887, 11.667], radius: 2.0}
    obstacles:
      - {center: [18.387, 22.821], radius: 1.5}
      - {center: [16.99, 23.365], radius: 1.5}
      - {center: [15.592, 23.91], radius: 1.5}
      - {center: [14.194, 24.454], radius: 1.5}
      - {center: [12.796, 24.998], radius: 1.5}
      - {center: [19.87, 23.048], radius: 1.5}
      - {center: [21.353, 23.276], radius: 1.5}
      - {center: [22.835, 23.503], radius: 1.5}
      - {center: [24.318, 23.731], radius: 1.5}
    oracle: {waypoints: [[20.376, 43.388], [8.875, 26.375], [8.625, 24.375], [9.625, 22.375], [16.887, 11.667]], planned_length: 37.7256, driven_length: 36.9625, optimal_time: 12.3208, step_limit: 74, oracle_steps: 38, min_clearance: 2.5335, buffer: 1.0}
    metrics: {closest_obstacle: 2.5112, average_visibility: 6.7874, dispersion: 1.1316, characteristic_dimension: 9.5166, tortuosity: 1.1822, score: 0.3099}
  - name: v_pocket-medium-031
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [19.611, 9.012], heading: 1.981}
    target: {center: [23.005, 40.67], radius: 2.0}
    obstacles:
      - {center: [23.034, 29.729], radius: 1.5}
      - {center: [23.801, 28.587], radius: 1.5}
      - {center: [24.567, 27.446], radius: 1.5}
      - {center: [25.334, 26.304], radius: 1.5}
      - {center: [26.1, 25.163], radius: 1.5}
      - {center: [26.867, 24.021], radius: 1.5}
      - {center: [27.633, 22.88], radius: 1.5}
      - {center: [28.4, 21.738], radius: 1.5}
      - {center: [29.166, 20.597], radius: 1.5}
      - {center: [22.043, 28.776], radius: 1.5}
      - {center: [21.052, 27.823], radius: 1.5}
      - {center: [20.061, 26.87], radius: 1.5}
      - {center: [19.07, 25.917], radius: 1.5}
      - {center: [18.079, 24.963], radius: 1.5}
      - {center: [17.088, 24.01], radius: 1.5}
      - {center: [16.097, 23.057], radius: 1.5}
      - {center: [15.105, 22.104], radius: 1.5}
    oracle: {waypoints: [[19.611, 9.012], [11.375, 20.375], [10.875, 22.375], [11.625, 24.375], [23.005, 40.67]], planned_length: 38.1068, driven_length: 37.0708, optimal_time: 12.3569, step_limit: 75, oracle_steps: 38, min_clearance: 2.5024, buffer: 1.0}
    metrics: {closest_obstacle: 2.5351, average_visibility: 6.6479, dispersion: 1.4675, characteristic_dimension: 9.5574, tortuosity: 1.1968, score: 0.3228}
  - name: v_pocket-medium-032
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [13.895, 36.62], heading: -0.319}
    target: {center: [38.758, 15.595], radius: 2.0}
    obstacles:
      - {center: [28.042, 22.903], radius: 1.5}
      - {center: [26.579, 23.233], radius: 1.5}
      - {center: [25.116, 23.563], radius: 1.5}
      - {center: [23.652, 23.894], radius: 1.5}
      - {center: [22.189, 24.224], radius: 1.5}
      - {center: [20.726, 24.554], radius: 1.5}
      - {center: [19.263, 24.884], radius: 1.5}
      - {center: [17.8, 25.215], radius: 1.5}
      - {center: [16.336, 25.545], radius: 1.5}
      - {center: [14.873, 25.875], radius: 1.5}
      - {center: [13.41, 26.205], radius: 1.5}
      - {center: [27.473, 24.291], radius: 1.5}
      - {center: [26.904, 25.679], radius: 1.5}
      - {center: [26.336, 27.067], radius: 1.5}
      - {center: [25.767, 28.455], radius: 1.5}
      - {center: [25.198, 29.843], radius: 1.5}
      - {center: [24.629, 31.231], radius: 1.5}
      - {center: [24.061, 32.619], radius: 1.5}
      - {center: [23.492, 34.007], radius: 1.5}
      - {center: [22.923, 35.395], radius: 1.5}
      - {center: [22.354, 36.783], radius: 1.5}
    oracle: {waypoints: [[13.895, 36.62], [21.375, 40.875], [23.375, 40.875], [25.375, 39.625], [38.758, 15.595]], planned_length: 40.4694, driven_length: 40.0289, optimal_time: 13.343, step_limit: 81, oracle_steps: 42, min_clearance: 2.8135, buffer: 1.0}
    metrics: {closest_obstacle: 2.512, average_visibility: 6.526, dispersion: 1.6933, characteristic_dimension: 9.5393, tortuosity: 1.2429, score: 0.3393}
  - name: v_pocket-medium-033
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 74
    start: {position: [17.698, 38.012], heading: -1.494}
    target: {center: [34.9, 9.942], radius: 2.0}
    obstacles:
      - {center: [28.463, 18.427], radius: 1.5}
      - {center: [27.024, 18.001], radius: 1.5}
      - {center: [25.586, 17.575], radius: 1.5}
      - {center: [24.148, 17.149], radius: 1.5}
      - {center: [22.71, 16.723], radius: 1.5}
      - {center: [29.495, 19.515], radius: 1.5}
      - {center: [30.528, 20.603], radius: 1.5}
      - {center: [31.56, 21.692], radius: 1.5}
      - {center: [32.593, 22.78], radius: 1.5}
    oracle: {waypoints: [[17.698, 38.012], [35.875, 25.375], [36.625, 23.625], [36.625, 21.625], [34.9, 9.942]], planned_length: 37.8517, driven_length: 36.8851, optimal_time: 12.295, step_limit: 74, oracle_steps: 39, min_clearance: 2.6855, buffer: 1.0}
    metrics: {closest_obstacle: 2.5041, average_visibility: 6.7956, dispersion: 1.085, characteristic_dimension: 9.5321, tortuosity: 1.1498, score: 0.3037}
  - name: v_pocket-medium-034
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [40.01, 34.379], heading: -2.765}
    target: {center: [9.012, 30.594], radius: 2.0}
    obstacles:
      - {center: [21.326, 32.95], radius: 1.5}
      - {center: [22.264, 33.955], radius: 1.5}
      - {center: [23.203, 34.96], radius: 1.5}
      - {center: [24.141, 35.965], radius: 1.5}
      - {center: [25.08, 36.97], radius: 1.5}
      - {center: [26.018, 37.975], radius: 1.5}
      - {center: [26.956, 38.98], radius: 1.5}
      - {center: [27.895, 39.985], radius: 1.5}
      - {center: [28.833, 40.99], radius: 1.5}
      - {center: [22.479, 32.201], radius: 1.5}
      - {center: [23.631, 31.451], radius: 1.5}
      - {center: [24.784, 30.702], radius: 1.5}
      - {center: [25.937, 29.952], radius: 1.5}
      - {center: [27.089, 29.202], radius: 1.5}
      - {center: [28.242, 28.453], radius: 1.5}
      - {center: [29.395, 27.703], radius: 1.5}
      - {center: [30.547, 26.953], radius: 1.5}
    oracle: {waypoints: [[40.01, 34.379], [33.375, 23.875], [31.375, 22.875], [29.625, 22.875], [9.012, 30.594]], planned_length: 38.421, driven_length: 37.4413, optimal_time: 12.4804, step_limit: 75, oracle_steps: 39, min_clearance: 2.4673, buffer: 1.0}
    metrics: {closest_obstacle: 2.5191, average_visibility: 6.6565, dispersion: 1.4452, characteristic_dimension: 9.5245, tortuosity: 1.2303, score: 0.3277}
  - name: v_pocket-medium-035
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [25.261, 10.412], heading: 0.909}
    target: {center: [29.765, 41.411], radius: 2.0}
    obstacles:
      - {center: [28.293, 31.518], radius: 1.5}
      - {center: [29.671, 30.925], radius: 1.5}
      - {center: [31.049, 30.333], radius: 1.5}
      - {center: [32.427, 29.74], radius: 1.5}
      - {center: [33.805, 29.148], radius: 1.5}
      - {center: [26.804, 31.342], radius: 1.5}
      - {center: [25.314, 31.166], radius: 1.5}
      - {center: [23.824, 30.99], radius: 1.5}
      - {center: [22.335, 30.814], radius: 1.5}
    oracle: {waypoints: [[25.261, 10.412], [37.625, 27.375], [37.875, 29.375], [37.375, 31.375], [29.765, 41.411]], planned_length: 37.6628, driven_length: 37.1886, optimal_time: 12.3962, step_limit: 75, oracle_steps: 38, min_clearance: 2.6521, buffer: 1.0}
    metrics: {closest_obstacle: 2.5043, average_visibility: 6.7753, dispersion: 1.1711, characteristic_dimension: 9.5319, tortuosity: 1.2023, score: 0.3141}
  - name: v_pocket-medium-036
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [10.381, 19.177], heading: -0.45}
    target: {center: [41.368, 15.234], radius: 2.0}
    obstacles:
      - {center: [29.768, 18.057], radius: 1.5}
      - {center: [28.361, 17.538], radius: 1.5}
      - {center: [26.953, 17.019], radius: 1.5}
      - {center: [25.546, 16.5], radius: 1.5}
      - {center: [24.139, 15.981], radius: 1.5}
      - {center: [22.732, 15.462], radius: 1.5}
      - {center: [21.324, 14.943], radius: 1.5}
      - {center: [19.917, 14.424], radius: 1.5}
      - {center: [18.51, 13.904], radius: 1.5}
      - {center: [17.102, 13.385], radius: 1.5}
      - {center: [15.695, 12.866], radius: 1.5}
      - {center: [28.536, 18.912], radius: 1.5}
      - {center: [27.303, 19.768], radius: 1.5}
      - {center: [26.071, 20.623], radius: 1.5}
      - {center: [24.838, 21.478], radius: 1.5}
      - {center: [23.606, 22.333], radius: 1.5}
      - {center: [22.373, 23.188], radius: 1.5}
      - {center: [21.141, 24.043], radius: 1.5}
      - {center: [19.909, 24.898], radius: 1.5}
      - {center: [18.676, 25.753], radius: 1.5}
      - {center: [17.444, 26.608], radius: 1.5}
    oracle: {waypoints: [[10.381, 19.177], [11.875, 10.875], [13.875, 9.125], [15.875, 8.625], [41.368, 15.234]], planned_length: 39.4902, driven_length: 38.7525, optimal_time: 12.9175, step_limit: 78, oracle_steps: 41, min_clearance: 2.8823, buffer: 1.0}
    metrics: {closest_obstacle: 2.5139, average_visibility: 6.5082, dispersion: 1.761, characteristic_dimension: 9.5218, tortuosity: 1.2642, score: 0.3444}
  - name: v_pocket-medium-037
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 72
    start: {position: [40.363, 16.422], heading: 2.818}
    target: {center: [12.944, 29.517], radius: 2.0}
    obstacles:
      - {center: [22.674, 25.846], radius: 1.5}
      - {center: [23.649, 26.986], radius: 1.5}
      - {center: [24.624, 28.126], radius: 1.5}
      - {center: [25.598, 29.266], radius: 1.5}
      - {center: [26.573, 30.406], radius: 1.5}
      - {center: [22.4, 24.371], radius: 1.5}
      - {center: [22.126, 22.896], radius: 1.5}
      - {center: [21.852, 21.422], radius: 1.5}
      - {center: [21.578, 19.947], radius: 1.5}
    oracle: {waypoints: [[40.363, 16.422], [20.625, 15.875], [18.875, 16.875], [12.875, 24.875], [12.944, 29.517]], planned_length: 36.4037, driven_length: 35.5452, optimal_time: 11.8484, step_limit: 72, oracle_steps: 37, min_clearance: 2.5074, buffer: 1.0}
    metrics: {closest_obstacle: 2.5067, average_visibility: 6.8129, dispersion: 1.034, characteristic_dimension: 9.5304, tortuosity: 1.1981, score: 0.3089}
  - name: v_pocket-medium-038
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [13.367, 36.519], heading: -0.801}
    target: {center: [36.482, 13.141], radius: 2.0}
    obstacles:
      - {center: [27.421, 20.897], radius: 1.5}
      - {center: [26.117, 20.154], radius: 1.5}
      - {center: [24.814, 19.411], radius: 1.5}
      - {center: [23.511, 18.669], radius: 1.5}
      - {center: [22.207, 17.926], radius: 1.5}
      - {center: [28.178, 22.192], radius: 1.5}
      - {center: [28.935, 23.486], radius: 1.5}
      - {center: [29.693, 24.781], radius: 1.5}
      - {center: [30.45, 26.076], radius: 1.5}
    oracle: {waypoints: [[13.367, 36.519], [32.625, 29.625], [36.375, 25.625], [36.482, 13.141]], planned_length: 38.4222, driven_length: 37.8756, optimal_time: 12.6252, step_limit: 76, oracle_steps: 39, min_clearance: 2.6526, buffer: 1.0}
    metrics: {closest_obstacle: 2.5153, average_visibility: 6.8549, dispersion: 1.0065, characteristic_dimension: 9.5155, tortuosity: 1.1687, score: 0.3028}
  - name: v_pocket-medium-039
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [14.903, 37.425], heading: -0.663}
    target: {center: [26.611, 9.778], radius: 2.0}
    obstacles:
      - {center: [21.346, 19.981], radius: 1.5}
      - {center: [20.189, 20.936], radius: 1.5}
      - {center: [19.032, 21.891], radius: 1.5}
      - {center: [17.876, 22.846], radius: 1.5}
      - {center: [16.719, 23.801], radius: 1.5}
      - {center: [15.563, 24.756], radius: 1.5}
      - {center: [14.406, 25.711], radius: 1.5}
      - {center: [13.249, 26.666], radius: 1.5}
      - {center: [12.093, 27.621], radius: 1.5}
      - {center: [10.936, 28.576], radius: 1.5}
      - {center: [9.779, 29.532], radius: 1.5}
      - {center: [21.465, 21.476], radius: 1.5}
      - {center: [21.584, 22.971], radius: 1.5}
      - {center: [21.703, 24.466], radius: 1.5}
      - {center: [21.822, 25.962], radius: 1.5}
      - {center: [21.94, 27.457], radius: 1.5}
      - {center: [22.059, 28.952], radius: 1.5}
      - {center: [22.178, 30.447], radius: 1.5}
      - {center: [22.297, 31.943], radius: 1.5}
      - {center: [22.416, 33.438], radius: 1.5}
      - {center: [22.535, 34.933], radius: 1.5}
    oracle: {waypoints: [[14.903, 37.425], [22.875, 39.125], [24.875, 38.375], [26.625, 36.375], [26.611, 9.778]], planned_length: 39.5418, driven_length: 38.8687, optimal_time: 12.9562, step_limit: 78, oracle_steps: 41, min_clearance: 2.6528, buffer: 1.0}
    metrics: {closest_obstacle: 2.5289, average_visibility: 6.458, dispersion: 1.8, characteristic_dimension: 9.5334, tortuosity: 1.317, score: 0.3524}
  - name: v_pocket-medium-040
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
    start: {position: [15.695, 15.997], heading: 0.953}
    target: {center: [36.758, 38.092], radius: 2.0}
    obstacles:
      - {center: [29.218, 31.027], radius: 1.5}
      - {center: [28.801, 29.586], radius: 1.5}
      - {center: [28.384, 28.145], radius: 1.5}
      - {center: [27.967, 26.704], radius: 1.5}
      - {center: [27.551, 25.263], radius: 1.5}
      - {center: [27.134, 23.822], radius: 1.5}
      - {center: [26.717, 22.381], radius: 1.5}
      - {center: [26.301, 20.94], radius: 1.5}
      - {center: [25.884, 19.499], radius: 1.5}
      - {center: [25.467, 18.058], radius: 1.5}
      - {center: [25.05, 16.618], radius: 1.5}
      - {center: [27.798, 30.542], radius: 1.5}
      - {center: [26.379, 30.057], radius: 1.5}
      - {center: [24.96, 29.572], radius: 1.5}
      - {center: [23.54, 29.086], radius: 1.5}
      - {center: [22.121, 28.601], radius: 1.5}
      - {center: [20.701, 28.116], radius: 1.5}
      - {center: [19.282, 27.631], radius: 1.5}
      - {center: [17.863, 27.146], radius: 1.5}
      - {center: [16.443, 26.661], radius: 1.5}
      - {center: [15.024, 26.176], radius: 1.5}
    oracle: {waypoints: [[15.695, 15.997], [24.875, 12.375], [27.375, 13.125], [36.875, 24.875], [36.758, 38.092]], planned_length: 40.8063, driven_length: 40.5726, optimal_time: 13.5242, step_limit: 82, oracle_steps: 44, min_clearance: 2.8075, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.7487, dispersion: 1.5273, characteristic_dimension: 9.5117, tortuosity: 1.3368, score: 0.3408}
  - name: v_pocket-medium-041
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 72
    start: {position: [33.554, 13.097], heading: 2.577}
    target: {center: [16.379, 37.722], radius: 2.0}
    obstacles:
      - {center: [21.492, 27.957], radius: 1.5}
      - {center: [22.819, 27.599], radius: 1.5}
      - {center: [24.147, 27.241], radius: 1.5}
      - {center: [25.474, 26.882], radius: 1.5}
      - {center: [26.802, 26.524], radius: 1.5}
      - {center: [28.129, 26.166], radius: 1.5}
      - {center: [29.457, 25.807], radius: 1.5}
      - {center: [30.784, 25.449], radius: 1.5}
      - {center: [32.112, 25.091], radius: 1.5}
      - {center: [21.369, 26.588], radius: 1.5}
      - {center: [21.247, 25.218], radius: 1.5}
      - {center: [21.125, 23.849], radius: 1.5}
      - {center: [21.002, 22.479], radius: 1.5}
      - {center: [20.88, 21.11], radius: 1.5}
      - {center: [20.757, 19.74], radius: 1.5}
      - {center: [20.635, 18.37], radius: 1.5}
      - {center: [20.513, 17.001], radius: 1.5}
    oracle: {waypoints: [[33.554, 13.097], [36.125, 24.625], [36.125, 26.375], [34.875, 28.125], [18.125, 37.625], [16.379, 37.722]], planned_length: 36.717, driven_length: 35.8875, optimal_time: 11.9625, step_limit: 72, oracle_steps: 39, min_clearance: 2.4582, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.651, dispersion: 1.5135, characteristic_dimension: 9.5135, tortuosity: 1.223, score: 0.3293}
  - name: v_pocket-medium-042
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [16.502, 41.101], heading: -1.268}
    target: {center: [29.391, 10.359], radius: 2.0}
    obstacles:
      - {center: [25.465, 22.987], radius: 1.5}
      - {center: [23.979, 22.785], radius: 1.5}
      - {center: [22.493, 22.583], radius: 1.5}
      - {center: [21.006, 22.381], radius: 1.5}
      - {center: [19.52, 22.178], radius: 1.5}
      - {center: [26.651, 23.905], radius: 1.5}
      - {center: [27.837, 24.824], radius: 1.5}
      - {center: [29.023, 25.742], radius: 1.5}
      - {center: [30.21, 26.66], radius: 1.5}
    oracle: {waypoints: [[16.502, 41.101], [15.375, 21.375], [16.125, 19.875], [26.125, 10.375], [29.391, 10.359]], planned_length: 38.4944, driven_length: 37.6272, optimal_time: 12.5424, step_limit: 76, oracle_steps: 39, min_clearance: 2.5625, buffer: 1.0}
    metrics: {closest_obstacle: 2.5085, average_visibility: 6.8342, dispersion: 0.9548, characteristic_dimension: 9.5088, tortuosity: 1.1548, score: 0.3004}
  - name: v_pocket-medium-043
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [25.839, 11.92], heading: 1.14}
    target: {center: [32.895, 41.295], radius: 2.0}
    obstacles:
      - {center: [29.355, 31.626], radius: 1.5}
      - {center: [29.717, 30.171], radius: 1.5}
      - {center: [30.08, 28.715], radius: 1.5}
      - {center: [30.443, 27.26], radius: 1.5}
      - {center: [30.805, 25.804], radius: 1.5}
      - {center: [31.168, 24.349], radius: 1.5}
      - {center: [31.531, 22.893], radius: 1.5}
      - {center: [31.893, 21.438], radius: 1.5}
      - {center: [32.256, 19.982], radius: 1.5}
      - {center: [32.619, 18.527], radius: 1.5}
      - {center: [32.982, 17.071], radius: 1.5}
      - {center: [28.37, 30.494], radius: 1.5}
      - {center: [27.386, 29.362], radius: 1.5}
      - {center: [26.402, 28.231], radius: 1.5}
      - {center: [25.418, 27.099], radius: 1.5}
      - {center: [24.433, 25.967], radius: 1.5}
      - {center: [23.449, 24.835], radius: 1.5}
      - {center: [22.465, 23.703], radius: 1.5}
      - {center: [21.481, 22.571], radius: 1.5}
      - {center: [20.496, 21.439], radius: 1.5}
      - {center: [19.512, 20.307], radius: 1.5}
    oracle: {waypoints: [[25.839, 11.92], [34.875, 13.125], [36.625, 15.125], [37.125, 17.125], [32.895, 41.295]], planned_length: 38.3724, driven_length: 37.598, optimal_time: 12.5327, step_limit: 76, oracle_steps: 40, min_clearance: 2.6808, buffer: 1.0}
    metrics: {closest_obstacle: 2.5068, average_visibility: 6.4421, dispersion: 1.8323, characteristic_dimension: 9.5293, tortuosity: 1.2702, score: 0.349}
  - name: v_pocket-medium-044
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
    start: {position: [31.521, 38.472], heading: -1.843}
    target: {center: [13.775, 12.671], radius: 2.0}
    obstacles:
      - {center: [20.249, 21.118], radius: 1.5}
      - {center: [20.118, 22.487], radius: 1.5}
      - {center: [19.987, 23.855], radius: 1.5}
      - {center: [19.855, 25.224], radius: 1.5}
      - {center: [19.724, 26.593], radius: 1.5}
      - {center: [19.593, 27.961], radius: 1.5}
      - {center: [19.461, 29.33], radius: 1.5}
      - {center: [19.33, 30.699], radius: 1.5}
      - {center: [19.199, 32.068], radius: 1.5}
      - {center: [21.574, 21.485], radius: 1.5}
      - {center: [22.9, 21.852], radius: 1.5}
      - {center: [24.225, 22.219], radius: 1.5}
      - {center: [25.55, 22.586], radius: 1.5}
      - {center: [26.875, 22.953], radius: 1.5}
      - {center: [28.2, 23.32], radius: 1.5}
      - {center: [29.525, 23.687], radius: 1.5}
      - {center: [30.85, 24.054], radius: 1.5}
    oracle: {waypoints: [[31.521, 38.472], [17.375, 35.875], [13.875, 32.625], [13.775, 12.671]], planned_length: 39.1129, driven_length: 38.2045, optimal_time: 12.7348, step_limit: 77, oracle_steps: 41, min_clearance: 2.3421, buffer: 1.0}
    metrics: {closest_obstacle: 2.5313, average_visibility: 6.7187, dispersion: 1.4557, characteristic_dimension: 9.533, tortuosity: 1.249, score: 0.328}
  - name: v_pocket-medium-045
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [16.299, 10.802], heading: 0.662}
    target: {center: [30.213, 40.786], radius: 2.0}
    obstacles:
      - {center: [24.567, 31.758], radius: 1.5}
      - {center: [24.635, 30.259], radius: 1.5}
      - {center: [24.703, 28.761], radius: 1.5}
      - {center: [24.771, 27.262], radius: 1.5}
      - {center: [24.84, 25.764], radius: 1.5}
      - {center: [24.908, 24.265], radius: 1.5}
      - {center: [24.976, 22.767], radius: 1.5}
      - {center: [25.044, 21.269], radius: 1.5}
      - {center: [25.112, 19.77], radius: 1.5}
      - {center: [25.181, 18.272], radius: 1.5}
      - {center: [25.249, 16.773], radius: 1.5}
      - {center: [23.378, 30.842], radius: 1.5}
      - {center: [22.19, 29.927], radius: 1.5}
      - {center: [21.002, 29.012], radius: 1.5}
      - {center: [19.813, 28.096], radius: 1.5}
      - {center: [18.625, 27.181], radius: 1.5}
      - {center: [17.437, 26.266], radius: 1.5}
      - {center: [16.248, 25.35], radius: 1.5}
      - {center: [15.06, 24.435], radius: 1.5}
      - {center: [13.872, 23.52], radius: 1.5}
      - {center: [12.683, 22.604], radius: 1.5}
    oracle: {waypoints: [[16.299, 10.802], [26.875, 12.875], [28.875, 14.625], [30.125, 20.125], [30.213, 40.786]], planned_length: 39.7362, driven_length: 38.8955, optimal_time: 12.9652, step_limit: 78, oracle_steps: 40, min_clearance: 2.8202, buffer: 1.0}
    metrics: {closest_obstacle: 2.5062, average_visibility: 6.5599, dispersion: 1.725, characteristic_dimension: 9.5104, tortuosity: 1.2021, score: 0.3344}
  - name: v_pocket-medium-046
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 84
    start: {position: [40.499, 34.845], heading: 3.137}
    target: {center: [9.603, 23.587], radius: 2.0}
    obstacles:
      - {center: [21.733, 27.784], radius: 1.5}
      - {center: [22.746, 28.89], radius: 1.5}
      - {center: [23.759, 29.997], radius: 1.5}
      - {center: [24.772, 31.103], radius: 1.5}
      - {center: [25.785, 32.209], radius: 1.5}
      - {center: [26.798, 33.315], radius: 1.5}
      - {center: [27.811, 34.422], radius: 1.5}
      - {center: [28.824, 35.528], radius: 1.5}
      - {center: [29.837, 36.634], radius: 1.5}
      - {center: [30.85, 37.741], radius: 1.5}
      - {center: [31.863, 38.847], radius: 1.5}
      - {center: [23.221, 27.589], radius: 1.5}
      - {center: [24.708, 27.393], radius: 1.5}
      - {center: [26.195, 27.198], radius: 1.5}
      - {center: [27.682, 27.003], radius: 1.5}
      - {center: [29.17, 26.808], radius: 1.5}
      - {center: [30.657, 26.612], radius: 1.5}
      - {center: [32.144, 26.417], radius: 1.5}
      - {center: [33.631, 26.222], radius: 1.5}
      - {center: [35.119, 26.027], radius: 1.5}
      - {center: [36.606, 25.832], radius: 1.5}
    oracle: {waypoints: [[40.499, 34.845], [34.125, 42.375], [32.375, 42.875], [30.625, 42.875], [29.125, 41.875], [9.603, 23.587]], planned_length: 41.9883, driven_length: 41.9633, optimal_time: 13.9878, step_limit: 84, oracle_steps: 44, min_clearance: 2.6922, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.4961, dispersion: 1.6923, characteristic_dimension: 9.5176, tortuosity: 1.2769, score: 0.3449}
  - name: v_pocket-medium-047
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [12.341, 35.585], heading: -0.888}
    target: {center: [38.996, 16.12], radius: 2.0}
    obstacles:
      - {center: [30.049, 21.919], radius: 1.5}
      - {center: [28.677, 21.826], radius: 1.5}
      - {center: [27.305, 21.734], radius: 1.5}
      - {center: [25.933, 21.641], radius: 1.5}
      - {center: [24.561, 21.549], radius: 1.5}
      - {center: [23.189, 21.456], radius: 1.5}
      - {center: [21.817, 21.364], radius: 1.5}
      - {center: [20.445, 21.271], radius: 1.5}
      - {center: [19.074, 21.179], radius: 1.5}
      - {center: [29.719, 23.254], radius: 1.5}
      - {center: [29.39, 24.589], radius: 1.5}
      - {center: [29.061, 25.924], radius: 1.5}
      - {center: [28.731, 27.259], radius: 1.5}
      - {center: [28.402, 28.594], radius: 1.5}
      - {center: [28.072, 29.929], radius: 1.5}
      - {center: [27.743, 31.264], radius: 1.5}
      - {center: [27.414, 32.599], radius: 1.5}
    oracle: {waypoints: [[12.341, 35.585], [27.625, 36.625], [29.125, 36.375], [30.375, 35.375], [38.875, 22.625], [38.996, 16.12]], planned_length: 40.2705, driven_length: 39.4013, optimal_time: 13.1338, step_limit: 79, oracle_steps: 42, min_clearance: 2.2653, buffer: 1.0}
    metrics: {closest_obstacle: 2.5032, average_visibility: 6.7404, dispersion: 1.2393, characteristic_dimension: 9.5109, tortuosity: 1.2201, score: 0.3196}
  - name: v_pocket-medium-048
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 73
    start: {position: [14.658, 36.492], heading: -1.08}
    target: {center: [37.16, 14.446], radius: 2.0}
    obstacles:
      - {center: [29.069, 23.997], radius: 1.5}
      - {center: [27.777, 23.234], radius: 1.5}
      - {center: [26.486, 22.471], radius: 1.5}
      - {center: [25.195, 21.708], radius: 1.5}
      - {center: [23.903, 20.944], radius: 1.5}
      - {center: [29.805, 25.304], radius: 1.5}
      - {center: [30.542, 26.611], radius: 1.5}
      - {center: [31.279, 27.917], radius: 1.5}
      - {center: [32.015, 29.224], radius: 1.5}
    oracle: {waypoints: [[14.658, 36.492], [20.125, 19.125], [23.875, 15.125], [37.16, 14.446]], planned_length: 36.9924, driven_length: 36.1244, optimal_time: 12.0415, step_limit: 73, oracle_steps: 37, min_clearance: 2.5287, buffer: 1.0}
    metrics: {closest_obstacle: 2.5004, average_visibility: 6.8501, dispersion: 1.0604, characteristic_dimension: 9.5024, tortuosity: 1.1743, score: 0.3059}
  - name: v_pocket-medium-049
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [38.751, 35.006], heading: -2.1}
    target: {center: [12.651, 14.287], radius: 2.0}
    obstacles:
      - {center: [22.965, 21.771], radius: 1.5}
      - {center: [23.241, 23.119], radius: 1.5}
      - {center: [23.516, 24.466], radius: 1.5}
      - {center: [23.792, 25.813], radius: 1.5}
      - {center: [24.067, 27.16], radius: 1.5}
      - {center: [24.343, 28.507], radius: 1.5}
      - {center: [24.618, 29.854], radius: 1.5}
      - {center: [24.894, 31.201], radius: 1.5}
      - {center: [25.169, 32.548], radius: 1.5}
      - {center: [24.34, 21.734], radius: 1.5}
      - {center: [25.714, 21.697], radius: 1.5}
      - {center: [27.089, 21.659], radius: 1.5}
      - {center: [28.463, 21.622], radius: 1.5}
      - {center: [29.838, 21.585], radius: 1.5}
      - {center: [31.212, 21.547], radius: 1.5}
      - {center: [32.587, 21.51], radius: 1.5}
      - {center: [33.961, 21.473], radius: 1.5}
    oracle: {waypoints: [[38.751, 35.006], [24.875, 36.625], [23.125, 36.125], [18.125, 31.375], [12.651, 14.287]], planned_length: 40.6301, driven_length: 39.9187, optimal_time: 13.3062, step_limit: 80, oracle_steps: 43, min_clearance: 2.2965, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.7865, dispersion: 1.378, characteristic_dimension: 9.5063, tortuosity: 1.2192, score: 0.3218}
