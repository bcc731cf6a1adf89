layouts:
  - name: v_pocket-medium-000
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [34.371, 40.601], heading: -1.88}
    target: {center: [20.239, 11.121], radius: 2.0}
    obstacles:
      - {center: [25.286, 20.954], radius: 1.5}
      - {center: [24.944, 22.286], radius: 1.5}
      - {center: [24.603, 23.618], radius: 1.5}
      - {center: [24.261, 24.95], radius: 1.5}
      - {center: [23.919, 26.281], radius: 1.5}
      - {center: [23.578, 27.613], radius: 1.5}
      - {center: [23.236, 28.945], radius: 1.5}
      - {center: [22.894, 30.277], radius: 1.5}
      - {center: [22.553, 31.609], radius: 1.5}
      - {center: [26.538, 21.522], radius: 1.5}
      - {center: [27.79, 22.089], radius: 1.5}
      - {center: [29.043, 22.657], radius: 1.5}
      - {center: [30.295, 23.225], radius: 1.5}
      - {center: [31.547, 23.793], radius: 1.5}
      - {center: [32.8, 24.36], radius: 1.5}
      - {center: [34.052, 24.928], radius: 1.5}
      - {center: [35.304, 25.496], radius: 1.5}
    oracle: {waypoints: [[34.371, 40.601], [19.75, 35.75], [18.125, 34.0], [17.625, 30.75], [20.239, 11.121]], planned_length: 40.8834, driven_length: 40.1642, optimal_time: 13.3881, step_limit: 81, oracle_steps: 45, min_clearance: 3.06, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2402, average_visibility: 6.7382, dispersion: 1.4182, characteristic_dimension: 10.2787, tortuosity: 1.2506, trap_depth: 7.8062, score: 0.4062}
  - name: v_pocket-medium-001
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [8.648, 30.046], heading: -0.325}
    target: {center: [38.788, 20.565], radius: 2.0}
    obstacles:
      - {center: [27.659, 23.439], radius: 1.5}
      - {center: [26.389, 22.912], radius: 1.5}
      - {center: [25.119, 22.385], radius: 1.5}
      - {center: [23.849, 21.858], radius: 1.5}
      - {center: [22.579, 21.331], radius: 1.5}
      - {center: [21.309, 20.804], radius: 1.5}
      - {center: [20.039, 20.277], radius: 1.5}
      - {center: [18.769, 19.75], radius: 1.5}
      - {center: [17.499, 19.223], radius: 1.5}
      - {center: [26.92, 24.598], radius: 1.5}
      - {center: [26.18, 25.758], radius: 1.5}
      - {center: [25.44, 26.917], radius: 1.5}
      - {center: [24.701, 28.076], radius: 1.5}
      - {center: [23.961, 29.235], radius: 1.5}
      - {center: [23.222, 30.394], radius: 1.5}
      - {center: [22.482, 31.554], radius: 1.5}
      - {center: [21.743, 32.713], radius: 1.5}
    oracle: {waypoints: [[8.648, 30.046], [20.25, 37.5], [22.75, 37.625], [24.875, 36.625], [38.788, 20.565]], planned_length: 39.8902, driven_length: 39.3595, optimal_time: 13.1198, step_limit: 79, oracle_steps: 44, min_clearance: 3.1352, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3344, average_visibility: 6.7409, dispersion: 1.5031, characteristic_dimension: 10.3598, tortuosity: 1.2625, trap_depth: 7.8463, score: 0.405}
  - name: v_pocket-medium-002
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [40.893, 31.942], heading: -3.091}
    target: {center: [8.631, 32.098], radius: 2.0}
    obstacles:
      - {center: [20.021, 31.408], radius: 1.5}
      - {center: [21.078, 32.287], radius: 1.5}
      - {center: [22.136, 33.165], radius: 1.5}
      - {center: [23.193, 34.044], radius: 1.5}
      - {center: [24.251, 34.923], radius: 1.5}
      - {center: [25.309, 35.801], radius: 1.5}
      - {center: [26.366, 36.68], radius: 1.5}
      - {center: [27.424, 37.559], radius: 1.5}
      - {center: [28.481, 38.437], radius: 1.5}
      - {center: [21.07, 30.519], radius: 1.5}
      - {center: [22.119, 29.63], radius: 1.5}
      - {center: [23.168, 28.741], radius: 1.5}
      - {center: [24.217, 27.852], radius: 1.5}
      - {center: [25.266, 26.963], radius: 1.5}
      - {center: [26.315, 26.074], radius: 1.5}
      - {center: [27.364, 25.185], radius: 1.5}
      - {center: [28.413, 24.296], radius: 1.5}
    oracle: {waypoints: [[40.893, 31.942], [31.25, 42.625], [28.625, 43.5], [26.125, 42.875], [8.631, 32.098]], planned_length: 40.2825, driven_length: 39.1887, optimal_time: 13.0629, step_limit: 79, oracle_steps: 43, min_clearance: 3.1262, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3488, average_visibility: 6.7492, dispersion: 1.6196, characteristic_dimension: 10.0661, tortuosity: 1.2486, trap_depth: 8.0334, score: 0.4098}
  - name: v_pocket-medium-003
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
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
    oracle: {waypoints: [[41.77, 13.915], [31.0, 6.75], [29.25, 6.625], [27.25, 7.25], [23.75, 11.625], [12.018, 22.976]], planned_length: 38.7126, driven_length: 38.0707, optimal_time: 12.6902, step_limit: 77, oracle_steps: 44, min_clearance: 3.1288, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1821, average_visibility: 6.7084, dispersion: 1.6667, characteristic_dimension: 10.109, tortuosity: 1.2447, trap_depth: 7.4596, score: 0.4157}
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
    oracle: {waypoints: [[32.849, 11.835], [18.375, 14.625], [16.0, 17.5], [14.312, 39.59]], planned_length: 40.624, driven_length: 39.8695, optimal_time: 13.2898, step_limit: 80, oracle_steps: 45, min_clearance: 3.0688, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1668, average_visibility: 6.762, dispersion: 1.4024, characteristic_dimension: 10.1843, tortuosity: 1.2172, trap_depth: 7.7136, score: 0.4053}
  - name: v_pocket-medium-005
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[32.003, 11.241], [18.75, 12.375], [16.5, 14.125], [13.625, 26.125], [13.576, 38.077]], planned_length: 40.4436, driven_length: 39.3825, optimal_time: 13.1275, step_limit: 79, oracle_steps: 45, min_clearance: 3.2112, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1442, average_visibility: 6.806, dispersion: 1.3252, characteristic_dimension: 10.1848, tortuosity: 1.2424, trap_depth: 7.709, score: 0.4061}
  - name: v_pocket-medium-006
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [28.841, 41.555], heading: -1.784}
    target: {center: [18.359, 13.083], radius: 2.0}
    obstacles:
      - {center: [23.559, 23.73], radius: 1.5}
      - {center: [23.094, 25.024], radius: 1.5}
      - {center: [22.628, 26.318], radius: 1.5}
      - {center: [22.163, 27.612], radius: 1.5}
      - {center: [21.698, 28.906], radius: 1.5}
      - {center: [21.232, 30.199], radius: 1.5}
      - {center: [20.767, 31.493], radius: 1.5}
      - {center: [20.301, 32.787], radius: 1.5}
      - {center: [19.836, 34.081], radius: 1.5}
      - {center: [24.753, 24.413], radius: 1.5}
      - {center: [25.946, 25.097], radius: 1.5}
      - {center: [27.139, 25.78], radius: 1.5}
      - {center: [28.333, 26.463], radius: 1.5}
      - {center: [29.526, 27.146], radius: 1.5}
      - {center: [30.719, 27.829], radius: 1.5}
      - {center: [31.913, 28.512], radius: 1.5}
      - {center: [33.106, 29.195], radius: 1.5}
    oracle: {waypoints: [[28.841, 41.555], [17.25, 38.375], [15.75, 37.0], [14.75, 34.125], [18.359, 13.083]], planned_length: 38.4474, driven_length: 37.7223, optimal_time: 12.5741, step_limit: 76, oracle_steps: 43, min_clearance: 3.2927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3182, average_visibility: 6.7534, dispersion: 1.5484, characteristic_dimension: 10.3245, tortuosity: 1.2672, trap_depth: 7.6796, score: 0.4072}
  - name: v_pocket-medium-007
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [25.719, 11.275], heading: 2.18}
    target: {center: [15.157, 41.873], radius: 2.0}
    obstacles:
      - {center: [18.833, 31.775], radius: 1.5}
      - {center: [20.013, 31.068], radius: 1.5}
      - {center: [21.192, 30.361], radius: 1.5}
      - {center: [22.371, 29.654], radius: 1.5}
      - {center: [23.55, 28.946], radius: 1.5}
      - {center: [24.729, 28.239], radius: 1.5}
      - {center: [25.908, 27.532], radius: 1.5}
      - {center: [27.087, 26.824], radius: 1.5}
      - {center: [28.267, 26.117], radius: 1.5}
      - {center: [18.342, 30.491], radius: 1.5}
      - {center: [17.85, 29.207], radius: 1.5}
      - {center: [17.358, 27.923], radius: 1.5}
      - {center: [16.866, 26.639], radius: 1.5}
      - {center: [16.375, 25.355], radius: 1.5}
      - {center: [15.883, 24.071], radius: 1.5}
      - {center: [15.391, 22.787], radius: 1.5}
      - {center: [14.899, 21.503], radius: 1.5}
    oracle: {waypoints: [[25.719, 11.275], [11.5, 17.75], [10.125, 20.0], [10.125, 23.0], [15.157, 41.873]], planned_length: 40.7931, driven_length: 39.4361, optimal_time: 13.1454, step_limit: 79, oracle_steps: 43, min_clearance: 3.0927, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2753, average_visibility: 6.7278, dispersion: 1.4303, characteristic_dimension: 10.2783, tortuosity: 1.2602, trap_depth: 8.1122, score: 0.4066}
  - name: v_pocket-medium-008
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [40.043, 17.204], heading: 2.343}
    target: {center: [12.357, 34.861], radius: 2.0}
    obstacles:
      - {center: [20.92, 28.224], radius: 1.5}
      - {center: [22.284, 28.403], radius: 1.5}
      - {center: [23.647, 28.582], radius: 1.5}
      - {center: [25.01, 28.761], radius: 1.5}
      - {center: [26.374, 28.939], radius: 1.5}
      - {center: [27.737, 29.118], radius: 1.5}
      - {center: [29.1, 29.297], radius: 1.5}
      - {center: [30.464, 29.476], radius: 1.5}
      - {center: [31.827, 29.655], radius: 1.5}
      - {center: [21.333, 26.913], radius: 1.5}
      - {center: [21.746, 25.601], radius: 1.5}
      - {center: [22.159, 24.289], radius: 1.5}
      - {center: [22.572, 22.978], radius: 1.5}
      - {center: [22.985, 21.666], radius: 1.5}
      - {center: [23.398, 20.355], radius: 1.5}
      - {center: [23.81, 19.043], radius: 1.5}
      - {center: [24.223, 17.732], radius: 1.5}
    oracle: {waypoints: [[40.043, 17.204], [36.125, 32.25], [32.125, 34.875], [12.357, 34.861]], planned_length: 40.1002, driven_length: 38.5098, optimal_time: 12.8366, step_limit: 78, oracle_steps: 42, min_clearance: 3.0827, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0278, average_visibility: 6.7612, dispersion: 1.4074, characteristic_dimension: 10.0863, tortuosity: 1.2212, trap_depth: 7.8091, score: 0.4115}
  - name: v_pocket-medium-009
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [7.432, 20.794], heading: 0.115}
    target: {center: [39.553, 29.065], radius: 2.0}
    obstacles:
      - {center: [27.893, 26.444], radius: 1.5}
      - {center: [27.093, 25.325], radius: 1.5}
      - {center: [26.294, 24.206], radius: 1.5}
      - {center: [25.494, 23.088], radius: 1.5}
      - {center: [24.694, 21.969], radius: 1.5}
      - {center: [23.895, 20.851], radius: 1.5}
      - {center: [23.095, 19.732], radius: 1.5}
      - {center: [22.295, 18.614], radius: 1.5}
      - {center: [21.496, 17.495], radius: 1.5}
      - {center: [26.653, 27.037], radius: 1.5}
      - {center: [25.412, 27.63], radius: 1.5}
      - {center: [24.172, 28.223], radius: 1.5}
      - {center: [22.931, 28.817], radius: 1.5}
      - {center: [21.691, 29.41], radius: 1.5}
      - {center: [20.45, 30.003], radius: 1.5}
      - {center: [19.21, 30.596], radius: 1.5}
      - {center: [17.97, 31.19], radius: 1.5}
    oracle: {waypoints: [[7.432, 20.794], [20.25, 12.625], [23.5, 12.875], [25.5, 14.5], [39.553, 29.065]], planned_length: 41.2756, driven_length: 39.9222, optimal_time: 13.3074, step_limit: 80, oracle_steps: 44, min_clearance: 3.0269, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.261, average_visibility: 6.7522, dispersion: 1.3892, characteristic_dimension: 10.2727, tortuosity: 1.2444, trap_depth: 7.7681, score: 0.404}
  - name: v_pocket-medium-010
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[37.228, 37.729], [39.125, 23.25], [38.375, 21.0], [27.125, 12.375], [18.751, 12.46]], planned_length: 39.5247, driven_length: 38.5583, optimal_time: 12.8528, step_limit: 78, oracle_steps: 43, min_clearance: 3.17, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1983, average_visibility: 6.8395, dispersion: 1.1125, characteristic_dimension: 10.2289, tortuosity: 1.2626, trap_depth: 7.63, score: 0.4007}
  - name: v_pocket-medium-011
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [41.798, 26.048], heading: -2.393}
    target: {center: [10.492, 17.391], radius: 2.0}
    obstacles:
      - {center: [22.62, 20.327], radius: 1.5}
      - {center: [23.399, 21.459], radius: 1.5}
      - {center: [24.179, 22.592], radius: 1.5}
      - {center: [24.959, 23.724], radius: 1.5}
      - {center: [25.738, 24.857], radius: 1.5}
      - {center: [26.518, 25.99], radius: 1.5}
      - {center: [27.297, 27.122], radius: 1.5}
      - {center: [28.077, 28.255], radius: 1.5}
      - {center: [28.857, 29.387], radius: 1.5}
      - {center: [23.87, 19.755], radius: 1.5}
      - {center: [25.121, 19.184], radius: 1.5}
      - {center: [26.372, 18.613], radius: 1.5}
      - {center: [27.623, 18.042], radius: 1.5}
      - {center: [28.873, 17.471], radius: 1.5}
      - {center: [30.124, 16.9], radius: 1.5}
      - {center: [31.375, 16.329], radius: 1.5}
      - {center: [32.626, 15.758], radius: 1.5}
    oracle: {waypoints: [[41.798, 26.048], [30.5, 34.125], [28.5, 34.375], [26.0, 33.5], [10.492, 17.391]], planned_length: 40.9131, driven_length: 40.4015, optimal_time: 13.4672, step_limit: 81, oracle_steps: 46, min_clearance: 3.1553, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3099, average_visibility: 6.7538, dispersion: 1.4182, characteristic_dimension: 10.3324, tortuosity: 1.2596, trap_depth: 7.9049, score: 0.4038}
  - name: v_pocket-medium-012
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [7.776, 33.147], heading: 0.23}
    target: {center: [39.771, 24.201], radius: 2.0}
    obstacles:
      - {center: [27.903, 27.195], radius: 1.5}
      - {center: [26.65, 26.627], radius: 1.5}
      - {center: [25.398, 26.06], radius: 1.5}
      - {center: [24.145, 25.492], radius: 1.5}
      - {center: [22.893, 24.924], radius: 1.5}
      - {center: [21.641, 24.357], radius: 1.5}
      - {center: [20.388, 23.789], radius: 1.5}
      - {center: [19.136, 23.222], radius: 1.5}
      - {center: [17.883, 22.654], radius: 1.5}
      - {center: [27.126, 28.33], radius: 1.5}
      - {center: [26.35, 29.464], radius: 1.5}
      - {center: [25.573, 30.599], radius: 1.5}
      - {center: [24.797, 31.734], radius: 1.5}
      - {center: [24.021, 32.869], radius: 1.5}
      - {center: [23.244, 34.004], radius: 1.5}
      - {center: [22.468, 35.138], radius: 1.5}
      - {center: [21.691, 36.273], radius: 1.5}
    oracle: {waypoints: [[7.776, 33.147], [20.375, 41.125], [23.0, 41.125], [24.75, 40.25], [39.771, 24.201]], planned_length: 41.4759, driven_length: 40.4806, optimal_time: 13.4935, step_limit: 81, oracle_steps: 44, min_clearance: 3.1792, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3037, average_visibility: 6.7568, dispersion: 1.3892, characteristic_dimension: 10.352, tortuosity: 1.2484, trap_depth: 7.7412, score: 0.4018}
  - name: v_pocket-medium-013
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [41.787, 26.161], heading: -2.69}
    target: {center: [10.634, 14.928], radius: 2.0}
    obstacles:
      - {center: [20.493, 19.903], radius: 1.5}
      - {center: [21.184, 21.091], radius: 1.5}
      - {center: [21.875, 22.28], radius: 1.5}
      - {center: [22.566, 23.469], radius: 1.5}
      - {center: [23.257, 24.658], radius: 1.5}
      - {center: [23.948, 25.846], radius: 1.5}
      - {center: [24.639, 27.035], radius: 1.5}
      - {center: [25.33, 28.224], radius: 1.5}
      - {center: [26.021, 29.413], radius: 1.5}
      - {center: [21.784, 19.429], radius: 1.5}
      - {center: [23.074, 18.954], radius: 1.5}
      - {center: [24.365, 18.48], radius: 1.5}
      - {center: [25.656, 18.006], radius: 1.5}
      - {center: [26.946, 17.532], radius: 1.5}
      - {center: [28.237, 17.058], radius: 1.5}
      - {center: [29.528, 16.584], radius: 1.5}
      - {center: [30.818, 16.11], radius: 1.5}
    oracle: {waypoints: [[41.787, 26.161], [34.75, 13.0], [32.5, 11.375], [30.375, 11.125], [10.634, 14.928]], planned_length: 39.9433, driven_length: 38.8012, optimal_time: 12.9337, step_limit: 78, oracle_steps: 42, min_clearance: 3.1862, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3238, average_visibility: 6.7621, dispersion: 1.4534, characteristic_dimension: 10.3666, tortuosity: 1.2062, trap_depth: 7.3809, score: 0.3975}
  - name: v_pocket-medium-014
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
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
    oracle: {waypoints: [[16.3, 14.125], [30.875, 14.625], [33.375, 16.5], [37.875, 32.375], [37.955, 37.145]], planned_length: 38.9797, driven_length: 37.9743, optimal_time: 12.6581, step_limit: 76, oracle_steps: 42, min_clearance: 3.0418, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2601, average_visibility: 6.7634, dispersion: 1.3885, characteristic_dimension: 10.2803, tortuosity: 1.2334, trap_depth: 7.6868, score: 0.4025}
  - name: v_pocket-medium-015
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [35.461, 40.486], heading: -1.344}
    target: {center: [27.76, 11.075], radius: 2.0}
    obstacles:
      - {center: [29.621, 22.716], radius: 1.5}
      - {center: [29.032, 23.959], radius: 1.5}
      - {center: [28.444, 25.202], radius: 1.5}
      - {center: [27.856, 26.444], radius: 1.5}
      - {center: [27.268, 27.687], radius: 1.5}
      - {center: [26.68, 28.93], radius: 1.5}
      - {center: [26.091, 30.173], radius: 1.5}
      - {center: [25.503, 31.416], radius: 1.5}
      - {center: [24.915, 32.659], radius: 1.5}
      - {center: [30.742, 23.511], radius: 1.5}
      - {center: [31.864, 24.306], radius: 1.5}
      - {center: [32.986, 25.101], radius: 1.5}
      - {center: [34.108, 25.896], radius: 1.5}
      - {center: [35.23, 26.691], radius: 1.5}
      - {center: [36.351, 27.486], radius: 1.5}
      - {center: [37.473, 28.281], radius: 1.5}
      - {center: [38.595, 29.077], radius: 1.5}
    oracle: {waypoints: [[35.461, 40.486], [43.375, 30.625], [43.375, 27.5], [42.25, 25.625], [27.76, 11.075]], planned_length: 38.49, driven_length: 37.6096, optimal_time: 12.5365, step_limit: 76, oracle_steps: 41, min_clearance: 3.2642, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1981, average_visibility: 6.7468, dispersion: 1.7419, characteristic_dimension: 9.906, tortuosity: 1.266, trap_depth: 7.6028, score: 0.4212}
  - name: v_pocket-medium-016
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 73
    start: {position: [25.846, 43.793], heading: -1.567}
    target: {center: [26.672, 13.791], radius: 2.0}
    obstacles:
      - {center: [24.909, 23.419], radius: 1.5}
      - {center: [23.996, 24.447], radius: 1.5}
      - {center: [23.084, 25.476], radius: 1.5}
      - {center: [22.171, 26.504], radius: 1.5}
      - {center: [21.259, 27.533], radius: 1.5}
      - {center: [20.346, 28.562], radius: 1.5}
      - {center: [19.434, 29.59], radius: 1.5}
      - {center: [18.521, 30.619], radius: 1.5}
      - {center: [17.609, 31.647], radius: 1.5}
      - {center: [25.763, 24.496], radius: 1.5}
      - {center: [26.618, 25.573], radius: 1.5}
      - {center: [27.472, 26.65], radius: 1.5}
      - {center: [28.327, 27.728], radius: 1.5}
      - {center: [29.181, 28.805], radius: 1.5}
      - {center: [30.036, 29.882], radius: 1.5}
      - {center: [30.89, 30.959], radius: 1.5}
      - {center: [31.745, 32.037], radius: 1.5}
    oracle: {waypoints: [[25.846, 43.793], [36.125, 34.5], [36.75, 32.125], [36.375, 30.125], [26.672, 13.791]], planned_length: 37.3464, driven_length: 36.0204, optimal_time: 12.0068, step_limit: 73, oracle_steps: 40, min_clearance: 3.0868, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2648, average_visibility: 6.7192, dispersion: 1.6291, characteristic_dimension: 10.2687, tortuosity: 1.2443, trap_depth: 7.4547, score: 0.4097}
  - name: v_pocket-medium-017
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [32.063, 42.883], heading: -1.397}
    target: {center: [31.283, 10.262], radius: 2.0}
    obstacles:
      - {center: [32.66, 23.501], radius: 1.5}
      - {center: [31.801, 24.575], radius: 1.5}
      - {center: [30.943, 25.65], radius: 1.5}
      - {center: [30.085, 26.724], radius: 1.5}
      - {center: [29.226, 27.798], radius: 1.5}
      - {center: [28.368, 28.872], radius: 1.5}
      - {center: [27.51, 29.946], radius: 1.5}
      - {center: [26.651, 31.02], radius: 1.5}
      - {center: [25.793, 32.095], radius: 1.5}
      - {center: [33.569, 24.533], radius: 1.5}
      - {center: [34.477, 25.565], radius: 1.5}
      - {center: [35.386, 26.597], radius: 1.5}
      - {center: [36.295, 27.629], radius: 1.5}
      - {center: [37.204, 28.661], radius: 1.5}
      - {center: [38.112, 29.693], radius: 1.5}
      - {center: [39.021, 30.724], radius: 1.5}
      - {center: [39.93, 31.756], radius: 1.5}
    oracle: {waypoints: [[32.063, 42.883], [22.125, 35.5], [21.125, 34.0], [20.875, 31.125], [31.283, 10.262]], planned_length: 40.384, driven_length: 39.7077, optimal_time: 13.2359, step_limit: 80, oracle_steps: 45, min_clearance: 3.2993, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3156, average_visibility: 6.7721, dispersion: 1.3742, characteristic_dimension: 10.328, tortuosity: 1.2376, trap_depth: 7.5129, score: 0.4}
  - name: v_pocket-medium-018
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 83
    start: {position: [10.971, 16.19], heading: 0.114}
    target: {center: [38.94, 34.661], radius: 2.0}
    obstacles:
      - {center: [27.875, 26.787], radius: 1.5}
      - {center: [27.483, 25.469], radius: 1.5}
      - {center: [27.091, 24.151], radius: 1.5}
      - {center: [26.7, 22.833], radius: 1.5}
      - {center: [26.308, 21.515], radius: 1.5}
      - {center: [25.916, 20.197], radius: 1.5}
      - {center: [25.524, 18.879], radius: 1.5}
      - {center: [25.132, 17.561], radius: 1.5}
      - {center: [24.74, 16.243], radius: 1.5}
      - {center: [26.509, 26.944], radius: 1.5}
      - {center: [25.143, 27.101], radius: 1.5}
      - {center: [23.777, 27.258], radius: 1.5}
      - {center: [22.411, 27.415], radius: 1.5}
      - {center: [21.045, 27.572], radius: 1.5}
      - {center: [19.679, 27.729], radius: 1.5}
      - {center: [18.313, 27.886], radius: 1.5}
      - {center: [16.947, 28.043], radius: 1.5}
    oracle: {waypoints: [[10.971, 16.19], [12.375, 30.125], [14.375, 32.375], [28.125, 34.625], [38.94, 34.661]], planned_length: 41.7639, driven_length: 41.2258, optimal_time: 13.7419, step_limit: 83, oracle_steps: 47, min_clearance: 3.1068, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1906, average_visibility: 6.7926, dispersion: 1.3491, characteristic_dimension: 10.233, tortuosity: 1.246, trap_depth: 7.7896, score: 0.4051}
  - name: v_pocket-medium-019
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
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
    oracle: {waypoints: [[25.715, 12.277], [12.0, 18.0], [10.375, 20.0], [9.875, 22.375], [13.674, 41.465]], planned_length: 39.3295, driven_length: 38.0961, optimal_time: 12.6987, step_limit: 77, oracle_steps: 41, min_clearance: 3.1885, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3539, average_visibility: 6.7307, dispersion: 1.4843, characteristic_dimension: 10.3765, tortuosity: 1.2456, trap_depth: 7.836, score: 0.4023}
  - name: v_pocket-medium-020
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[8.711, 26.489], [21.25, 17.875], [24.25, 17.875], [25.75, 18.625], [39.332, 32.704]], planned_length: 39.4522, driven_length: 38.8755, optimal_time: 12.9585, step_limit: 78, oracle_steps: 42, min_clearance: 3.1287, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.294, average_visibility: 6.7056, dispersion: 1.5597, characteristic_dimension: 10.294, tortuosity: 1.2627, trap_depth: 7.914, score: 0.4093}
  - name: v_pocket-medium-021
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [36.374, 10.162], heading: 1.811}
    target: {center: [18.352, 38.605], radius: 2.0}
    obstacles:
      - {center: [23.12, 28.432], radius: 1.5}
      - {center: [24.43, 28.015], radius: 1.5}
      - {center: [25.74, 27.599], radius: 1.5}
      - {center: [27.051, 27.182], radius: 1.5}
      - {center: [28.361, 26.765], radius: 1.5}
      - {center: [29.671, 26.349], radius: 1.5}
      - {center: [30.982, 25.932], radius: 1.5}
      - {center: [32.292, 25.515], radius: 1.5}
      - {center: [33.602, 25.099], radius: 1.5}
      - {center: [22.937, 27.069], radius: 1.5}
      - {center: [22.754, 25.707], radius: 1.5}
      - {center: [22.571, 24.344], radius: 1.5}
      - {center: [22.388, 22.981], radius: 1.5}
      - {center: [22.206, 21.618], radius: 1.5}
      - {center: [22.023, 20.255], radius: 1.5}
      - {center: [21.84, 18.893], radius: 1.5}
      - {center: [21.657, 17.53], radius: 1.5}
    oracle: {waypoints: [[36.374, 10.162], [38.625, 25.125], [38.375, 26.625], [36.75, 29.0], [18.352, 38.605]], planned_length: 40.2841, driven_length: 39.0864, optimal_time: 13.0288, step_limit: 79, oracle_steps: 42, min_clearance: 3.2698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3013, average_visibility: 6.7674, dispersion: 1.3865, characteristic_dimension: 10.3595, tortuosity: 1.1964, trap_depth: 7.4547, score: 0.3957}
  - name: v_pocket-medium-022
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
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
    oracle: {waypoints: [[12.507, 14.132], [26.5, 11.125], [28.625, 11.875], [38.375, 23.375], [38.431, 32.785]], planned_length: 41.053, driven_length: 40.017, optimal_time: 13.339, step_limit: 81, oracle_steps: 45, min_clearance: 3.0968, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2376, average_visibility: 6.852, dispersion: 1.0482, characteristic_dimension: 10.2948, tortuosity: 1.2854, trap_depth: 7.5335, score: 0.3992}
  - name: v_pocket-medium-023
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [40.668, 14.545], heading: 2.233}
    target: {center: [13.252, 28.528], radius: 2.0}
    obstacles:
      - {center: [21.997, 24.554], radius: 1.5}
      - {center: [23.336, 24.862], radius: 1.5}
      - {center: [24.676, 25.171], radius: 1.5}
      - {center: [26.016, 25.48], radius: 1.5}
      - {center: [27.356, 25.789], radius: 1.5}
      - {center: [28.696, 26.097], radius: 1.5}
      - {center: [30.036, 26.406], radius: 1.5}
      - {center: [31.376, 26.715], radius: 1.5}
      - {center: [32.716, 27.024], radius: 1.5}
      - {center: [22.533, 23.288], radius: 1.5}
      - {center: [23.07, 22.022], radius: 1.5}
      - {center: [23.607, 20.756], radius: 1.5}
      - {center: [24.144, 19.49], radius: 1.5}
      - {center: [24.68, 18.224], radius: 1.5}
      - {center: [25.217, 16.958], radius: 1.5}
      - {center: [25.754, 15.692], radius: 1.5}
      - {center: [26.291, 14.426], radius: 1.5}
    oracle: {waypoints: [[40.668, 14.545], [27.25, 9.5], [24.875, 9.625], [22.875, 10.75], [13.375, 23.625], [13.252, 28.528]], planned_length: 39.9131, driven_length: 39.4614, optimal_time: 13.1538, step_limit: 79, oracle_steps: 45, min_clearance: 3.2353, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3695, average_visibility: 6.794, dispersion: 1.3292, characteristic_dimension: 10.3763, tortuosity: 1.2969, trap_depth: 7.8339, score: 0.4023}
  - name: v_pocket-medium-024
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [41.807, 32.999], heading: -2.464}
    target: {center: [12.825, 22.759], radius: 2.0}
    obstacles:
      - {center: [24.19, 26.945], radius: 1.5}
      - {center: [24.889, 28.129], radius: 1.5}
      - {center: [25.587, 29.313], radius: 1.5}
      - {center: [26.286, 30.498], radius: 1.5}
      - {center: [26.985, 31.682], radius: 1.5}
      - {center: [27.683, 32.866], radius: 1.5}
      - {center: [28.382, 34.05], radius: 1.5}
      - {center: [29.081, 35.235], radius: 1.5}
      - {center: [29.78, 36.419], radius: 1.5}
      - {center: [25.477, 26.462], radius: 1.5}
      - {center: [26.765, 25.98], radius: 1.5}
      - {center: [28.053, 25.498], radius: 1.5}
      - {center: [29.34, 25.015], radius: 1.5}
      - {center: [30.628, 24.533], radius: 1.5}
      - {center: [31.915, 24.05], radius: 1.5}
      - {center: [33.203, 23.568], radius: 1.5}
      - {center: [34.491, 23.085], radius: 1.5}
    oracle: {waypoints: [[41.807, 32.999], [31.5, 41.125], [29.0, 41.375], [26.5, 40.25], [12.825, 22.759]], planned_length: 40.5812, driven_length: 39.2061, optimal_time: 13.0687, step_limit: 79, oracle_steps: 45, min_clearance: 3.1928, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2618, average_visibility: 6.7302, dispersion: 1.5244, characteristic_dimension: 10.2835, tortuosity: 1.3202, trap_depth: 7.7367, score: 0.4149}
  - name: v_pocket-medium-025
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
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
    oracle: {waypoints: [[39.509, 35.44], [36.625, 21.75], [31.875, 18.375], [11.659, 18.364]], planned_length: 40.0334, driven_length: 38.7814, optimal_time: 12.9271, step_limit: 78, oracle_steps: 42, min_clearance: 3.232, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0574, average_visibility: 6.8181, dispersion: 1.4198, characteristic_dimension: 10.1037, tortuosity: 1.2255, trap_depth: 7.6801, score: 0.4097}
  - name: v_pocket-medium-026
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 74
    start: {position: [23.101, 6.913], heading: 1.763}
    target: {center: [25.734, 36.971], radius: 2.0}
    obstacles:
      - {center: [26.155, 26.317], radius: 1.5}
      - {center: [26.943, 25.19], radius: 1.5}
      - {center: [27.732, 24.064], radius: 1.5}
      - {center: [28.52, 22.938], radius: 1.5}
      - {center: [29.309, 21.811], radius: 1.5}
      - {center: [30.097, 20.685], radius: 1.5}
      - {center: [30.886, 19.558], radius: 1.5}
      - {center: [31.674, 18.432], radius: 1.5}
      - {center: [32.463, 17.305], radius: 1.5}
      - {center: [25.182, 25.345], radius: 1.5}
      - {center: [24.21, 24.373], radius: 1.5}
      - {center: [23.237, 23.4], radius: 1.5}
      - {center: [22.265, 22.428], radius: 1.5}
      - {center: [21.293, 21.456], radius: 1.5}
      - {center: [20.32, 20.484], radius: 1.5}
      - {center: [19.348, 19.512], radius: 1.5}
      - {center: [18.376, 18.54], radius: 1.5}
    oracle: {waypoints: [[23.101, 6.913], [13.875, 16.25], [13.375, 18.125], [13.625, 20.125], [25.734, 36.971]], planned_length: 37.8288, driven_length: 36.7042, optimal_time: 12.2347, step_limit: 74, oracle_steps: 41, min_clearance: 3.2255, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2839, average_visibility: 6.7207, dispersion: 1.5556, characteristic_dimension: 10.3164, tortuosity: 1.2537, trap_depth: 7.4203, score: 0.4079}
  - name: v_pocket-medium-027
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [34.586, 36.509], heading: -2.069}
    target: {center: [14.801, 12.273], radius: 2.0}
    obstacles:
      - {center: [23.109, 20.324], radius: 1.5}
      - {center: [23.091, 21.699], radius: 1.5}
      - {center: [23.072, 23.074], radius: 1.5}
      - {center: [23.053, 24.449], radius: 1.5}
      - {center: [23.035, 25.824], radius: 1.5}
      - {center: [23.016, 27.199], radius: 1.5}
      - {center: [22.998, 28.574], radius: 1.5}
      - {center: [22.979, 29.948], radius: 1.5}
      - {center: [22.96, 31.323], radius: 1.5}
      - {center: [24.46, 20.581], radius: 1.5}
      - {center: [25.811, 20.838], radius: 1.5}
      - {center: [27.161, 21.095], radius: 1.5}
      - {center: [28.512, 21.352], radius: 1.5}
      - {center: [29.863, 21.61], radius: 1.5}
      - {center: [31.214, 21.867], radius: 1.5}
      - {center: [32.564, 22.124], radius: 1.5}
      - {center: [33.915, 22.381], radius: 1.5}
    oracle: {waypoints: [[34.586, 36.509], [21.5, 36.125], [19.25, 34.75], [14.875, 23.875], [14.801, 12.273]], planned_length: 39.0528, driven_length: 38.557, optimal_time: 12.8523, step_limit: 78, oracle_steps: 44, min_clearance: 3.1929, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2223, average_visibility: 6.8269, dispersion: 1.3544, characteristic_dimension: 10.2232, tortuosity: 1.2482, trap_depth: 7.5, score: 0.4039}
  - name: v_pocket-medium-028
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [18.407, 39.349], heading: -0.996}
    target: {center: [32.088, 8.746], radius: 2.0}
    obstacles:
      - {center: [27.725, 20.534], radius: 1.5}
      - {center: [26.488, 21.135], radius: 1.5}
      - {center: [25.251, 21.736], radius: 1.5}
      - {center: [24.014, 22.337], radius: 1.5}
      - {center: [22.778, 22.937], radius: 1.5}
      - {center: [21.541, 23.538], radius: 1.5}
      - {center: [20.304, 24.139], radius: 1.5}
      - {center: [19.067, 24.74], radius: 1.5}
      - {center: [17.831, 25.341], radius: 1.5}
      - {center: [28.102, 21.856], radius: 1.5}
      - {center: [28.479, 23.179], radius: 1.5}
      - {center: [28.856, 24.501], radius: 1.5}
      - {center: [29.233, 25.823], radius: 1.5}
      - {center: [29.61, 27.146], radius: 1.5}
      - {center: [29.987, 28.468], radius: 1.5}
      - {center: [30.364, 29.79], radius: 1.5}
      - {center: [30.741, 31.112], radius: 1.5}
    oracle: {waypoints: [[18.407, 39.349], [12.75, 25.625], [13.375, 23.0], [29.125, 8.625], [32.088, 8.746]], planned_length: 41.8318, driven_length: 40.3848, optimal_time: 13.4616, step_limit: 81, oracle_steps: 47, min_clearance: 3.066, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2337, average_visibility: 6.8067, dispersion: 1.2544, characteristic_dimension: 10.2378, tortuosity: 1.2479, trap_depth: 7.6646, score: 0.4016}
  - name: v_pocket-medium-029
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [31.236, 39.465], heading: -1.937}
    target: {center: [25.499, 6.787], radius: 2.0}
    obstacles:
      - {center: [26.752, 17.951], radius: 1.5}
      - {center: [26.064, 19.142], radius: 1.5}
      - {center: [25.376, 20.332], radius: 1.5}
      - {center: [24.687, 21.522], radius: 1.5}
      - {center: [23.999, 22.712], radius: 1.5}
      - {center: [23.31, 23.903], radius: 1.5}
      - {center: [22.622, 25.093], radius: 1.5}
      - {center: [21.934, 26.283], radius: 1.5}
      - {center: [21.245, 27.473], radius: 1.5}
      - {center: [27.805, 18.836], radius: 1.5}
      - {center: [28.858, 19.721], radius: 1.5}
      - {center: [29.91, 20.605], radius: 1.5}
      - {center: [30.963, 21.49], radius: 1.5}
      - {center: [32.016, 22.374], radius: 1.5}
      - {center: [33.068, 23.259], radius: 1.5}
      - {center: [34.121, 24.144], radius: 1.5}
      - {center: [35.174, 25.028], radius: 1.5}
    oracle: {waypoints: [[31.236, 39.465], [39.875, 26.75], [40.125, 24.25], [39.0, 21.75], [25.499, 6.787]], planned_length: 40.7797, driven_length: 39.7448, optimal_time: 13.2483, step_limit: 80, oracle_steps: 44, min_clearance: 3.1054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3346, average_visibility: 6.7547, dispersion: 1.4424, characteristic_dimension: 10.3362, tortuosity: 1.2291, trap_depth: 7.863, score: 0.4002}
  - name: v_pocket-medium-030
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [20.376, 43.388], heading: -1.839}
    target: {center: [16.887, 11.667], radius: 2.0}
    obstacles:
      - {center: [18.387, 22.821], radius: 1.5}
      - {center: [17.624, 23.965], radius: 1.5}
      - {center: [16.861, 25.108], radius: 1.5}
      - {center: [16.097, 26.252], radius: 1.5}
      - {center: [15.334, 27.395], radius: 1.5}
      - {center: [14.571, 28.539], radius: 1.5}
      - {center: [13.807, 29.683], radius: 1.5}
      - {center: [13.044, 30.826], radius: 1.5}
      - {center: [12.281, 31.97], radius: 1.5}
      - {center: [19.381, 23.771], radius: 1.5}
      - {center: [20.375, 24.722], radius: 1.5}
      - {center: [21.369, 25.672], radius: 1.5}
      - {center: [22.362, 26.622], radius: 1.5}
      - {center: [23.356, 27.573], radius: 1.5}
      - {center: [24.35, 28.523], radius: 1.5}
      - {center: [25.343, 29.473], radius: 1.5}
      - {center: [26.337, 30.424], radius: 1.5}
    oracle: {waypoints: [[20.376, 43.388], [30.625, 33.0], [31.375, 30.875], [31.25, 29.375], [30.0, 27.0], [16.887, 11.667]], planned_length: 41.2109, driven_length: 40.1963, optimal_time: 13.3988, step_limit: 81, oracle_steps: 45, min_clearance: 3.1169, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3362, average_visibility: 6.7243, dispersion: 1.4578, characteristic_dimension: 10.3523, tortuosity: 1.2914, trap_depth: 7.9596, score: 0.4075}
  - name: v_pocket-medium-031
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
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
    oracle: {waypoints: [[19.611, 9.012], [10.625, 19.875], [10.125, 22.625], [11.0, 25.0], [23.005, 40.67]], planned_length: 39.1642, driven_length: 37.9869, optimal_time: 12.6623, step_limit: 76, oracle_steps: 41, min_clearance: 3.3214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3065, average_visibility: 6.7511, dispersion: 1.481, characteristic_dimension: 10.3565, tortuosity: 1.2301, trap_depth: 7.6001, score: 0.4017}
  - name: v_pocket-medium-032
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [13.895, 36.62], heading: -0.319}
    target: {center: [38.758, 15.595], radius: 2.0}
    obstacles:
      - {center: [28.042, 22.903], radius: 1.5}
      - {center: [26.667, 22.908], radius: 1.5}
      - {center: [25.292, 22.913], radius: 1.5}
      - {center: [23.917, 22.919], radius: 1.5}
      - {center: [22.542, 22.924], radius: 1.5}
      - {center: [21.167, 22.929], radius: 1.5}
      - {center: [19.792, 22.934], radius: 1.5}
      - {center: [18.417, 22.94], radius: 1.5}
      - {center: [17.042, 22.945], radius: 1.5}
      - {center: [27.808, 24.258], radius: 1.5}
      - {center: [27.575, 25.613], radius: 1.5}
      - {center: [27.341, 26.968], radius: 1.5}
      - {center: [27.107, 28.323], radius: 1.5}
      - {center: [26.874, 29.678], radius: 1.5}
      - {center: [26.64, 31.033], radius: 1.5}
      - {center: [26.407, 32.388], radius: 1.5}
      - {center: [26.173, 33.743], radius: 1.5}
    oracle: {waypoints: [[13.895, 36.62], [27.375, 38.625], [29.75, 37.25], [38.875, 19.875], [38.758, 15.595]], planned_length: 40.2796, driven_length: 38.6957, optimal_time: 12.8986, step_limit: 78, oracle_steps: 43, min_clearance: 3.1101, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1522, average_visibility: 6.8094, dispersion: 1.2515, characteristic_dimension: 10.1867, tortuosity: 1.2371, trap_depth: 7.4465, score: 0.4036}
  - name: v_pocket-medium-033
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [17.698, 38.012], heading: -1.494}
    target: {center: [34.9, 9.942], radius: 2.0}
    obstacles:
      - {center: [28.463, 18.427], radius: 1.5}
      - {center: [27.159, 18.864], radius: 1.5}
      - {center: [25.855, 19.3], radius: 1.5}
      - {center: [24.551, 19.736], radius: 1.5}
      - {center: [23.247, 20.172], radius: 1.5}
      - {center: [21.943, 20.609], radius: 1.5}
      - {center: [20.639, 21.045], radius: 1.5}
      - {center: [19.335, 21.481], radius: 1.5}
      - {center: [18.031, 21.917], radius: 1.5}
      - {center: [28.666, 19.787], radius: 1.5}
      - {center: [28.869, 21.147], radius: 1.5}
      - {center: [29.072, 22.507], radius: 1.5}
      - {center: [29.275, 23.867], radius: 1.5}
      - {center: [29.479, 25.227], radius: 1.5}
      - {center: [29.682, 26.587], radius: 1.5}
      - {center: [29.885, 27.947], radius: 1.5}
      - {center: [30.088, 29.306], radius: 1.5}
    oracle: {waypoints: [[17.698, 38.012], [32.625, 33.625], [35.0, 30.375], [34.9, 9.942]], planned_length: 40.0169, driven_length: 38.7524, optimal_time: 12.9175, step_limit: 78, oracle_steps: 44, min_clearance: 3.1281, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0977, average_visibility: 6.7395, dispersion: 1.358, characteristic_dimension: 10.1362, tortuosity: 1.2155, trap_depth: 7.5981, score: 0.4075}
  - name: v_pocket-medium-034
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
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
    oracle: {waypoints: [[40.01, 34.379], [34.0, 23.25], [31.375, 22.0], [29.625, 22.0], [9.012, 30.594]], planned_length: 39.6383, driven_length: 39.2277, optimal_time: 13.0759, step_limit: 79, oracle_steps: 43, min_clearance: 3.2596, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2982, average_visibility: 6.7538, dispersion: 1.4625, characteristic_dimension: 10.3155, tortuosity: 1.2693, trap_depth: 7.6361, score: 0.4064}
  - name: v_pocket-medium-035
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 80
    start: {position: [25.261, 10.412], heading: 0.909}
    target: {center: [29.765, 41.411], radius: 2.0}
    obstacles:
      - {center: [28.293, 31.518], radius: 1.5}
      - {center: [29.016, 30.348], radius: 1.5}
      - {center: [29.74, 29.179], radius: 1.5}
      - {center: [30.463, 28.009], radius: 1.5}
      - {center: [31.186, 26.84], radius: 1.5}
      - {center: [31.909, 25.67], radius: 1.5}
      - {center: [32.632, 24.501], radius: 1.5}
      - {center: [33.356, 23.332], radius: 1.5}
      - {center: [34.079, 22.162], radius: 1.5}
      - {center: [27.267, 30.602], radius: 1.5}
      - {center: [26.241, 29.687], radius: 1.5}
      - {center: [25.215, 28.772], radius: 1.5}
      - {center: [24.189, 27.857], radius: 1.5}
      - {center: [23.163, 26.941], radius: 1.5}
      - {center: [22.137, 26.026], radius: 1.5}
      - {center: [21.111, 25.111], radius: 1.5}
      - {center: [20.084, 24.196], radius: 1.5}
    oracle: {waypoints: [[25.261, 10.412], [15.625, 21.875], [15.125, 24.875], [16.125, 27.25], [29.765, 41.411]], planned_length: 40.2551, driven_length: 39.6799, optimal_time: 13.2266, step_limit: 80, oracle_steps: 45, min_clearance: 3.1866, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2813, average_visibility: 6.6977, dispersion: 1.546, characteristic_dimension: 10.3267, tortuosity: 1.2851, trap_depth: 8.2288, score: 0.4114}
  - name: v_pocket-medium-036
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [10.381, 19.177], heading: -0.45}
    target: {center: [41.368, 15.234], radius: 2.0}
    obstacles:
      - {center: [29.768, 18.057], radius: 1.5}
      - {center: [28.612, 17.314], radius: 1.5}
      - {center: [27.455, 16.57], radius: 1.5}
      - {center: [26.299, 15.826], radius: 1.5}
      - {center: [25.142, 15.082], radius: 1.5}
      - {center: [23.986, 14.338], radius: 1.5}
      - {center: [22.829, 13.595], radius: 1.5}
      - {center: [21.673, 12.851], radius: 1.5}
      - {center: [20.516, 12.107], radius: 1.5}
      - {center: [28.835, 19.067], radius: 1.5}
      - {center: [27.901, 20.077], radius: 1.5}
      - {center: [26.968, 21.087], radius: 1.5}
      - {center: [26.035, 22.096], radius: 1.5}
      - {center: [25.101, 23.106], radius: 1.5}
      - {center: [24.168, 24.116], radius: 1.5}
      - {center: [23.235, 25.126], radius: 1.5}
      - {center: [22.302, 26.135], radius: 1.5}
    oracle: {waypoints: [[10.381, 19.177], [17.25, 8.25], [19.25, 7.25], [21.0, 7.125], [41.368, 15.234]], planned_length: 38.8201, driven_length: 37.5685, optimal_time: 12.5228, step_limit: 76, oracle_steps: 41, min_clearance: 3.2748, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3093, average_visibility: 6.748, dispersion: 1.4777, characteristic_dimension: 10.3101, tortuosity: 1.2428, trap_depth: 7.7082, score: 0.4038}
  - name: v_pocket-medium-037
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 74
    start: {position: [40.363, 16.422], heading: 2.818}
    target: {center: [12.944, 29.517], radius: 2.0}
    obstacles:
      - {center: [22.674, 25.846], radius: 1.5}
      - {center: [24.005, 26.189], radius: 1.5}
      - {center: [25.337, 26.533], radius: 1.5}
      - {center: [26.668, 26.877], radius: 1.5}
      - {center: [28.0, 27.22], radius: 1.5}
      - {center: [29.331, 27.564], radius: 1.5}
      - {center: [30.662, 27.908], radius: 1.5}
      - {center: [31.994, 28.251], radius: 1.5}
      - {center: [33.325, 28.595], radius: 1.5}
      - {center: [23.244, 24.594], radius: 1.5}
      - {center: [23.813, 23.343], radius: 1.5}
      - {center: [24.383, 22.091], radius: 1.5}
      - {center: [24.952, 20.84], radius: 1.5}
      - {center: [25.522, 19.588], radius: 1.5}
      - {center: [26.092, 18.337], radius: 1.5}
      - {center: [26.661, 17.085], radius: 1.5}
      - {center: [27.231, 15.834], radius: 1.5}
    oracle: {waypoints: [[40.363, 16.422], [27.875, 10.875], [24.875, 11.375], [22.625, 13.875], [12.944, 29.517]], planned_length: 38.4648, driven_length: 36.9929, optimal_time: 12.331, step_limit: 74, oracle_steps: 41, min_clearance: 3.1214, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2343, average_visibility: 6.7165, dispersion: 1.5226, characteristic_dimension: 10.2391, tortuosity: 1.2659, trap_depth: 7.8516, score: 0.4112}
  - name: v_pocket-medium-038
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
    start: {position: [13.367, 36.519], heading: -0.801}
    target: {center: [36.482, 13.141], radius: 2.0}
    obstacles:
      - {center: [27.421, 20.897], radius: 1.5}
      - {center: [26.051, 21.024], radius: 1.5}
      - {center: [24.682, 21.152], radius: 1.5}
      - {center: [23.313, 21.28], radius: 1.5}
      - {center: [21.944, 21.407], radius: 1.5}
      - {center: [20.575, 21.535], radius: 1.5}
      - {center: [19.206, 21.662], radius: 1.5}
      - {center: [17.837, 21.79], radius: 1.5}
      - {center: [16.468, 21.918], radius: 1.5}
      - {center: [27.308, 22.267], radius: 1.5}
      - {center: [27.196, 23.638], radius: 1.5}
      - {center: [27.084, 25.008], radius: 1.5}
      - {center: [26.972, 26.378], radius: 1.5}
      - {center: [26.86, 27.749], radius: 1.5}
      - {center: [26.748, 29.119], radius: 1.5}
      - {center: [26.636, 30.49], radius: 1.5}
      - {center: [26.524, 31.86], radius: 1.5}
    oracle: {waypoints: [[13.367, 36.519], [27.625, 36.75], [30.0, 35.5], [36.375, 23.375], [36.482, 13.141]], planned_length: 40.8771, driven_length: 40.5655, optimal_time: 13.5218, step_limit: 82, oracle_steps: 45, min_clearance: 3.141, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2717, average_visibility: 6.8427, dispersion: 1.0909, characteristic_dimension: 10.2873, tortuosity: 1.2434, trap_depth: 7.7074, score: 0.395}
  - name: v_pocket-medium-039
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
    start: {position: [14.903, 37.425], heading: -0.663}
    target: {center: [26.611, 9.778], radius: 2.0}
    obstacles:
      - {center: [21.346, 19.981], radius: 1.5}
      - {center: [20.121, 20.606], radius: 1.5}
      - {center: [18.896, 21.231], radius: 1.5}
      - {center: [17.672, 21.856], radius: 1.5}
      - {center: [16.447, 22.482], radius: 1.5}
      - {center: [15.223, 23.107], radius: 1.5}
      - {center: [13.998, 23.732], radius: 1.5}
      - {center: [12.773, 24.357], radius: 1.5}
      - {center: [11.549, 24.983], radius: 1.5}
      - {center: [21.749, 21.295], radius: 1.5}
      - {center: [22.152, 22.61], radius: 1.5}
      - {center: [22.555, 23.924], radius: 1.5}
      - {center: [22.958, 25.239], radius: 1.5}
      - {center: [23.361, 26.553], radius: 1.5}
      - {center: [23.764, 27.868], radius: 1.5}
      - {center: [24.168, 29.183], radius: 1.5}
      - {center: [24.571, 30.497], radius: 1.5}
    oracle: {waypoints: [[14.903, 37.425], [27.0, 34.875], [28.75, 33.25], [29.625, 30.875], [29.375, 29.0], [26.611, 9.778]], planned_length: 38.5933, driven_length: 37.6222, optimal_time: 12.5407, step_limit: 76, oracle_steps: 41, min_clearance: 3.3505, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2853, average_visibility: 6.7378, dispersion: 1.5769, characteristic_dimension: 10.3427, tortuosity: 1.2854, trap_depth: 7.7114, score: 0.4107}
  - name: v_pocket-medium-040
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 78
    start: {position: [15.695, 15.997], heading: 0.953}
    target: {center: [36.758, 38.092], radius: 2.0}
    obstacles:
      - {center: [29.218, 31.027], radius: 1.5}
      - {center: [29.131, 29.655], radius: 1.5}
      - {center: [29.044, 28.282], radius: 1.5}
      - {center: [28.957, 26.91], radius: 1.5}
      - {center: [28.869, 25.538], radius: 1.5}
      - {center: [28.782, 24.166], radius: 1.5}
      - {center: [28.695, 22.794], radius: 1.5}
      - {center: [28.608, 21.421], radius: 1.5}
      - {center: [28.521, 20.049], radius: 1.5}
      - {center: [27.851, 30.874], radius: 1.5}
      - {center: [26.485, 30.722], radius: 1.5}
      - {center: [25.118, 30.569], radius: 1.5}
      - {center: [23.752, 30.417], radius: 1.5}
      - {center: [22.385, 30.264], radius: 1.5}
      - {center: [21.019, 30.112], radius: 1.5}
      - {center: [19.652, 29.959], radius: 1.5}
      - {center: [18.286, 29.807], radius: 1.5}
    oracle: {waypoints: [[15.695, 15.997], [29.5, 15.125], [31.625, 16.125], [36.875, 24.125], [36.758, 38.092]], planned_length: 39.7174, driven_length: 38.5119, optimal_time: 12.8373, step_limit: 78, oracle_steps: 44, min_clearance: 3.1456, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2481, average_visibility: 6.8457, dispersion: 1.5, characteristic_dimension: 10.3102, tortuosity: 1.3011, trap_depth: 7.9019, score: 0.4098}
  - name: v_pocket-medium-041
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 73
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
    oracle: {waypoints: [[33.554, 13.097], [37.125, 24.625], [36.875, 26.625], [35.25, 29.0], [18.125, 37.625], [16.379, 37.722]], planned_length: 37.8848, driven_length: 36.4962, optimal_time: 12.1654, step_limit: 73, oracle_steps: 42, min_clearance: 3.422, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2975, average_visibility: 6.757, dispersion: 1.5294, characteristic_dimension: 10.3565, tortuosity: 1.2619, trap_depth: 7.7178, score: 0.4063}
  - name: v_pocket-medium-042
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 79
    start: {position: [16.502, 41.101], heading: -1.268}
    target: {center: [29.391, 10.359], radius: 2.0}
    obstacles:
      - {center: [25.465, 22.987], radius: 1.5}
      - {center: [24.243, 23.617], radius: 1.5}
      - {center: [23.02, 24.246], radius: 1.5}
      - {center: [21.798, 24.876], radius: 1.5}
      - {center: [20.576, 25.506], radius: 1.5}
      - {center: [19.353, 26.135], radius: 1.5}
      - {center: [18.131, 26.765], radius: 1.5}
      - {center: [16.909, 27.395], radius: 1.5}
      - {center: [15.686, 28.024], radius: 1.5}
      - {center: [25.873, 24.3], radius: 1.5}
      - {center: [26.281, 25.613], radius: 1.5}
      - {center: [26.689, 26.926], radius: 1.5}
      - {center: [27.096, 28.24], radius: 1.5}
      - {center: [27.504, 29.553], radius: 1.5}
      - {center: [27.912, 30.866], radius: 1.5}
      - {center: [28.32, 32.179], radius: 1.5}
      - {center: [28.728, 33.492], radius: 1.5}
    oracle: {waypoints: [[16.502, 41.101], [10.75, 28.875], [10.875, 26.625], [11.875, 24.75], [29.391, 10.359]], planned_length: 40.5596, driven_length: 39.4896, optimal_time: 13.1632, step_limit: 79, oracle_steps: 43, min_clearance: 3.1629, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3287, average_visibility: 6.7848, dispersion: 1.3171, characteristic_dimension: 10.336, tortuosity: 1.2167, trap_depth: 7.5573, score: 0.3957}
  - name: v_pocket-medium-043
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 75
    start: {position: [25.839, 11.92], heading: 1.14}
    target: {center: [32.895, 41.295], radius: 2.0}
    obstacles:
      - {center: [29.355, 31.626], radius: 1.5}
      - {center: [29.968, 30.396], radius: 1.5}
      - {center: [30.581, 29.165], radius: 1.5}
      - {center: [31.195, 27.934], radius: 1.5}
      - {center: [31.808, 26.704], radius: 1.5}
      - {center: [32.421, 25.473], radius: 1.5}
      - {center: [33.035, 24.243], radius: 1.5}
      - {center: [33.648, 23.012], radius: 1.5}
      - {center: [34.261, 21.781], radius: 1.5}
      - {center: [28.249, 30.809], radius: 1.5}
      - {center: [27.144, 29.991], radius: 1.5}
      - {center: [26.038, 29.173], radius: 1.5}
      - {center: [24.933, 28.355], radius: 1.5}
      - {center: [23.828, 27.538], radius: 1.5}
      - {center: [22.722, 26.72], radius: 1.5}
      - {center: [21.617, 25.902], radius: 1.5}
      - {center: [20.511, 25.084], radius: 1.5}
    oracle: {waypoints: [[25.839, 11.92], [37.25, 17.75], [38.875, 19.75], [39.125, 23.0], [32.895, 41.295]], planned_length: 37.9773, driven_length: 37.3369, optimal_time: 12.4456, step_limit: 75, oracle_steps: 41, min_clearance: 3.2965, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2567, average_visibility: 6.7272, dispersion: 1.5425, characteristic_dimension: 10.2676, tortuosity: 1.2571, trap_depth: 7.6445, score: 0.4094}
  - name: v_pocket-medium-044
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 76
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
    oracle: {waypoints: [[31.521, 38.472], [17.125, 36.625], [13.875, 32.625], [13.775, 12.671]], planned_length: 39.6221, driven_length: 37.9778, optimal_time: 12.6593, step_limit: 76, oracle_steps: 44, min_clearance: 3.0659, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9835, average_visibility: 6.7454, dispersion: 1.4625, characteristic_dimension: 9.9992, tortuosity: 1.2653, trap_depth: 7.9102, score: 0.4205}
  - name: v_pocket-medium-045
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 77
    start: {position: [16.299, 10.802], heading: 0.662}
    target: {center: [30.213, 40.786], radius: 2.0}
    obstacles:
      - {center: [24.567, 31.758], radius: 1.5}
      - {center: [24.925, 30.43], radius: 1.5}
      - {center: [25.283, 29.103], radius: 1.5}
      - {center: [25.642, 27.775], radius: 1.5}
      - {center: [26.0, 26.448], radius: 1.5}
      - {center: [26.358, 25.12], radius: 1.5}
      - {center: [26.717, 23.793], radius: 1.5}
      - {center: [27.075, 22.465], radius: 1.5}
      - {center: [27.433, 21.138], radius: 1.5}
      - {center: [23.322, 31.174], radius: 1.5}
      - {center: [22.076, 30.591], radius: 1.5}
      - {center: [20.831, 30.007], radius: 1.5}
      - {center: [19.586, 29.424], radius: 1.5}
      - {center: [18.341, 28.841], radius: 1.5}
      - {center: [17.096, 28.257], radius: 1.5}
      - {center: [15.851, 27.674], radius: 1.5}
      - {center: [14.606, 27.09], radius: 1.5}
    oracle: {waypoints: [[16.299, 10.802], [30.25, 17.0], [31.875, 18.75], [32.375, 22.0], [30.213, 40.786]], planned_length: 39.8522, driven_length: 38.4283, optimal_time: 12.8094, step_limit: 77, oracle_steps: 41, min_clearance: 3.2996, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2543, average_visibility: 6.7561, dispersion: 1.441, characteristic_dimension: 10.2943, tortuosity: 1.2056, trap_depth: 7.5749, score: 0.4006}
  - name: v_pocket-medium-046
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
    start: {position: [40.499, 34.845], heading: 3.137}
    target: {center: [9.603, 23.587], radius: 2.0}
    obstacles:
      - {center: [21.733, 27.784], radius: 1.5}
      - {center: [22.42, 28.975], radius: 1.5}
      - {center: [23.108, 30.166], radius: 1.5}
      - {center: [23.795, 31.357], radius: 1.5}
      - {center: [24.482, 32.548], radius: 1.5}
      - {center: [25.169, 33.739], radius: 1.5}
      - {center: [25.856, 34.93], radius: 1.5}
      - {center: [26.543, 36.121], radius: 1.5}
      - {center: [27.23, 37.312], radius: 1.5}
      - {center: [23.026, 27.314], radius: 1.5}
      - {center: [24.318, 26.844], radius: 1.5}
      - {center: [25.61, 26.375], radius: 1.5}
      - {center: [26.902, 25.905], radius: 1.5}
      - {center: [28.195, 25.435], radius: 1.5}
      - {center: [29.487, 24.965], radius: 1.5}
      - {center: [30.779, 24.495], radius: 1.5}
      - {center: [32.071, 24.026], radius: 1.5}
    oracle: {waypoints: [[40.499, 34.845], [28.125, 42.25], [25.875, 42.125], [24.125, 41.25], [9.625, 25.125], [9.603, 23.587]], planned_length: 41.8543, driven_length: 40.6143, optimal_time: 13.5381, step_limit: 82, oracle_steps: 45, min_clearance: 3.033, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1971, average_visibility: 6.7841, dispersion: 1.3491, characteristic_dimension: 10.2336, tortuosity: 1.2728, trap_depth: 7.9914, score: 0.4079}
  - name: v_pocket-medium-047
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[12.341, 35.585], [27.625, 37.625], [29.25, 37.25], [31.0, 36.125], [38.875, 22.625], [38.996, 16.12]], planned_length: 41.3028, driven_length: 40.8705, optimal_time: 13.6235, step_limit: 82, oracle_steps: 46, min_clearance: 3.2111, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3742, average_visibility: 6.8212, dispersion: 1.1976, characteristic_dimension: 10.4057, tortuosity: 1.2514, trap_depth: 7.7342, score: 0.3937}
  - name: v_pocket-medium-048
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 81
    start: {position: [14.658, 36.492], heading: -1.08}
    target: {center: [37.16, 14.446], radius: 2.0}
    obstacles:
      - {center: [29.069, 23.997], radius: 1.5}
      - {center: [27.698, 24.103], radius: 1.5}
      - {center: [26.327, 24.209], radius: 1.5}
      - {center: [24.956, 24.315], radius: 1.5}
      - {center: [23.585, 24.421], radius: 1.5}
      - {center: [22.214, 24.526], radius: 1.5}
      - {center: [20.843, 24.632], radius: 1.5}
      - {center: [19.472, 24.738], radius: 1.5}
      - {center: [18.101, 24.844], radius: 1.5}
      - {center: [28.935, 25.366], radius: 1.5}
      - {center: [28.801, 26.734], radius: 1.5}
      - {center: [28.667, 28.103], radius: 1.5}
      - {center: [28.533, 29.471], radius: 1.5}
      - {center: [28.399, 30.84], radius: 1.5}
      - {center: [28.266, 32.208], radius: 1.5}
      - {center: [28.132, 33.577], radius: 1.5}
      - {center: [27.998, 34.945], radius: 1.5}
    oracle: {waypoints: [[14.658, 36.492], [13.125, 24.25], [13.875, 22.125], [23.125, 14.375], [37.16, 14.446]], planned_length: 40.6938, driven_length: 40.1158, optimal_time: 13.3719, step_limit: 81, oracle_steps: 45, min_clearance: 3.3228, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2994, average_visibility: 6.8745, dispersion: 0.939, characteristic_dimension: 10.3124, tortuosity: 1.2918, trap_depth: 7.5105, score: 0.3949}
  - name: v_pocket-medium-049
    dim: 2
    family: v_pocket
    tier: medium
    step_limit: 82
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
    oracle: {waypoints: [[38.751, 35.006], [24.875, 37.625], [22.625, 36.875], [18.125, 31.375], [12.651, 14.287]], planned_length: 41.5424, driven_length: 40.5913, optimal_time: 13.5304, step_limit: 82, oracle_steps: 46, min_clearance: 3.2398, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2095, average_visibility: 6.8305, dispersion: 1.369, characteristic_dimension: 10.225, tortuosity: 1.2466, trap_depth: 7.9154, score: 0.4043}
