layouts:
  - name: convoy-hard-000
    dim: 2
    family: convoy
    tier: hard
    step_limit: 104
    start: {position: [44.499, 22.299], heading: -3.115}
    target: {center: [9.094, 22.299], radius: 2.0}
    obstacles:
      - {center: [26.157, 30.509], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 27.658], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 24.807], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 21.956], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 19.105], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 16.254], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 13.403], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 10.553], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 7.702], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 4.851], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 42.509], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 45.254], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.157, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[44.499, 22.299], [44.375, 32.25], [43.0, 34.5], [40.375, 35.875], [24.875, 35.875], [22.625, 34.75], [9.094, 22.299]], planned_length: 51.9555, driven_length: 51.5203, optimal_time: 17.1734, step_limit: 104, oracle_steps: 59, min_clearance: 3.3612, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3667, average_visibility: 6.8915, dispersion: 1.2249, characteristic_dimension: 8.0038, tortuosity: 1.4675, trap_depth: 0.0, score: 0.2821}
  - name: convoy-hard-001
    dim: 2
    family: convoy
    tier: hard
    step_limit: 95
    start: {position: [7.779, 22.088], heading: 0.151}
    target: {center: [42.012, 22.088], radius: 2.0}
    obstacles:
      - {center: [27.021, 41.018], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 43.346], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 45.673], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 29.018], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 26.316], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 23.615], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 20.913], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 18.211], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 15.509], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 12.807], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 10.105], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 7.404], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 4.702], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.021, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[7.779, 22.088], [10.375, 32.0], [12.375, 33.875], [14.5, 34.5], [28.375, 34.375], [30.25, 33.5], [42.012, 22.088]], planned_length: 47.5358, driven_length: 47.2889, optimal_time: 15.763, step_limit: 95, oracle_steps: 53, min_clearance: 3.5059, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4487, average_visibility: 6.9323, dispersion: 0.8021, characteristic_dimension: 8.0129, tortuosity: 1.3886, trap_depth: 0.0, score: 0.2633}
  - name: convoy-hard-002
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [5.519, 9.19], heading: -0.163}
    target: {center: [41.391, 9.19], radius: 2.0}
    obstacles:
      - {center: [23.993, 14.405], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 17.205], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 20.004], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 22.804], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 25.604], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 28.403], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 31.203], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 34.002], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 36.802], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 39.601], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 42.401], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 45.2], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 2.405], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.993, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.519, 9.19], [41.391, 9.19]], planned_length: 35.872, driven_length: 34.4731, optimal_time: 11.491, step_limit: 69, oracle_steps: 35, min_clearance: 3.2266, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2164, average_visibility: 6.902, dispersion: 1.131, characteristic_dimension: 8.0074, tortuosity: 1.0, trap_depth: 0.0, score: 0.2313}
  - name: convoy-hard-003
    dim: 2
    family: convoy
    tier: hard
    step_limit: 88
    start: {position: [43.264, 22.67], heading: 2.847}
    target: {center: [8.202, 22.67], radius: 2.0}
    obstacles:
      - {center: [23.433, 5.999], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 3.999], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 17.999], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 20.726], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 23.454], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 26.181], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 28.908], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 31.636], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 34.363], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 37.09], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 39.818], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 42.545], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 45.273], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.433, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[43.264, 22.67], [40.875, 14.75], [38.5, 12.875], [35.25, 12.5], [22.25, 12.625], [20.25, 13.5], [8.202, 22.67]], planned_length: 44.8944, driven_length: 43.8946, optimal_time: 14.6315, step_limit: 88, oracle_steps: 50, min_clearance: 3.4774, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4665, average_visibility: 6.9264, dispersion: 0.895, characteristic_dimension: 8.0004, tortuosity: 1.2804, trap_depth: 0.0, score: 0.2549}
  - name: convoy-hard-004
    dim: 2
    family: convoy
    tier: hard
    step_limit: 109
    start: {position: [19.074, 39.801], heading: -1.562}
    target: {center: [19.074, 9.011], radius: 2.0}
    obstacles:
      - {center: [41.553, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [43.702, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.851, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [29.553, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [26.798, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.042, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.287, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [18.532, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [15.776, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.021, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.266, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.511, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.755, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 26.235], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[19.074, 39.801], [22.875, 42.625], [30.75, 42.625], [32.875, 41.625], [34.625, 39.375], [35.125, 36.875], [34.875, 24.75], [33.75, 22.625], [19.074, 9.011]], planned_length: 54.9089, driven_length: 54.0307, optimal_time: 18.0102, step_limit: 109, oracle_steps: 64, min_clearance: 3.8648, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.56, average_visibility: 6.9376, dispersion: 0.7059, characteristic_dimension: 8.0005, tortuosity: 1.7833, trap_depth: 0.0, score: 0.2845}
  - name: convoy-hard-005
    dim: 2
    family: convoy
    tier: hard
    step_limit: 97
    start: {position: [26.305, 8.546], heading: 1.536}
    target: {center: [26.305, 40.756], radius: 2.0}
    obstacles:
      - {center: [6.487, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.244, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.487, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.439, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.39, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [27.341, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [30.292, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.244, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.195, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.146, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.097, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.049, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 25.44], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[26.305, 8.546], [17.0, 8.125], [14.875, 9.25], [14.0, 10.25], [13.0, 12.875], [13.125, 26.75], [14.25, 29.0], [26.305, 40.756]], planned_length: 49.0861, driven_length: 48.4038, optimal_time: 16.1346, step_limit: 97, oracle_steps: 56, min_clearance: 3.7029, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4587, average_visibility: 6.9332, dispersion: 0.7677, characteristic_dimension: 8.0092, tortuosity: 1.5239, trap_depth: 0.0, score: 0.273}
  - name: convoy-hard-006
    dim: 2
    family: convoy
    tier: hard
    step_limit: 142
    start: {position: [43.782, 8.693], heading: 1.562}
    target: {center: [43.782, 39.333], radius: 2.0}
    obstacles:
      - {center: [11.851, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [9.388, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [6.925, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.463, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [23.851, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [26.534, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [29.217, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.901, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [34.584, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [37.267, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.95, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.634, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.317, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 24.01], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[43.782, 8.693], [37.375, 7.5], [22.625, 7.625], [20.0, 9.0], [18.625, 11.25], [18.375, 24.625], [19.125, 26.875], [28.125, 34.875], [43.782, 39.333]], planned_length: 70.9378, driven_length: 70.9511, optimal_time: 23.6504, step_limit: 142, oracle_steps: 80, min_clearance: 3.4443, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.1201, average_visibility: 6.9382, dispersion: 0.6877, characteristic_dimension: 8.0048, tortuosity: 2.3152, trap_depth: 0.0, score: 0.3189}
  - name: convoy-hard-007
    dim: 2
    family: convoy
    tier: hard
    step_limit: 97
    start: {position: [25.283, 9.623], heading: 1.692}
    target: {center: [25.283, 44.556], radius: 2.0}
    obstacles:
      - {center: [8.856, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [6.57, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.285, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [20.856, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [23.57, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [26.284, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.999, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.713, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [34.428, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [37.142, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.857, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.571, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.286, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 25.407], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[25.283, 9.623], [22.5, 7.125], [19.25, 7.125], [17.25, 8.25], [15.625, 10.625], [15.375, 25.875], [16.125, 28.25], [25.283, 44.556]], planned_length: 48.6065, driven_length: 48.0578, optimal_time: 16.0193, step_limit: 97, oracle_steps: 58, min_clearance: 3.1944, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3179, average_visibility: 6.9281, dispersion: 0.8571, characteristic_dimension: 8.0011, tortuosity: 1.3914, trap_depth: 0.0, score: 0.2689}
  - name: convoy-hard-008
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [5.201, 40.219], heading: -0.379}
    target: {center: [39.904, 40.219], radius: 2.0}
    obstacles:
      - {center: [23.916, 47.59], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 35.59], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 32.791], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 29.992], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 27.193], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 24.394], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 21.594], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 18.795], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 15.996], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 13.197], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 10.398], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 7.598], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 4.799], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.916, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.201, 40.219], [39.904, 40.219]], planned_length: 34.703, driven_length: 33.2857, optimal_time: 11.0952, step_limit: 67, oracle_steps: 34, min_clearance: 2.4749, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6367, average_visibility: 6.8869, dispersion: 1.0571, characteristic_dimension: 8.0356, tortuosity: 1.0, trap_depth: 0.0, score: 0.2473}
  - name: convoy-hard-009
    dim: 2
    family: convoy
    tier: hard
    step_limit: 116
    start: {position: [39.477, 14.191], heading: 3.091}
    target: {center: [6.916, 14.191], radius: 2.0}
    obstacles:
      - {center: [21.339, 27.594], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 24.75], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 21.906], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 19.062], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 16.219], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 13.375], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 10.531], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 7.687], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 4.844], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 39.594], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 42.396], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 45.198], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [21.339, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[39.477, 14.191], [38.625, 29.125], [37.25, 31.5], [35.0, 32.875], [19.75, 32.875], [17.875, 31.875], [6.875, 16.125], [6.916, 14.191]], planned_length: 58.8599, driven_length: 57.8689, optimal_time: 19.2896, step_limit: 116, oracle_steps: 66, min_clearance: 3.4467, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2813, average_visibility: 6.9423, dispersion: 0.7173, characteristic_dimension: 8.0016, tortuosity: 1.8077, trap_depth: 0.0, score: 0.2944}
  - name: convoy-hard-010
    dim: 2
    family: convoy
    tier: hard
    step_limit: 101
    start: {position: [20.542, 36.695], heading: -1.807}
    target: {center: [20.542, 5.324], radius: 2.0}
    obstacles:
      - {center: [42.534, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.267, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.534, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [27.68, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.827, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.974, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.12, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.267, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.413, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.56, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.707, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.853, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 17.526], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[20.542, 36.695], [33.0, 33.5], [34.5, 32.375], [35.625, 30.625], [36.125, 27.875], [35.875, 16.125], [34.5, 13.625], [21.125, 5.375], [20.542, 5.324]], planned_length: 50.5175, driven_length: 50.0114, optimal_time: 16.6705, step_limit: 101, oracle_steps: 57, min_clearance: 3.8262, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5707, average_visibility: 6.9255, dispersion: 0.9118, characteristic_dimension: 8.0104, tortuosity: 1.6103, trap_depth: 0.0, score: 0.2786}
  - name: convoy-hard-011
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [5.769, 34.449], heading: -0.063}
    target: {center: [37.922, 34.449], radius: 2.0}
    obstacles:
      - {center: [25.804, 45.562], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 33.562], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 30.692], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 27.823], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 24.954], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 22.085], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 19.215], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 16.346], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 13.477], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 10.608], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 7.738], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 4.869], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.804, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.769, 34.449], [12.375, 38.875], [27.25, 38.875], [37.922, 34.449]], planned_length: 34.38, driven_length: 34.0136, optimal_time: 11.3379, step_limit: 69, oracle_steps: 37, min_clearance: 3.0086, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3143, average_visibility: 6.8988, dispersion: 1.2086, characteristic_dimension: 8.0068, tortuosity: 1.0693, trap_depth: 0.0, score: 0.2409}
  - name: convoy-hard-012
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [9.855, 8.819], heading: 1.8}
    target: {center: [9.855, 42.685], radius: 2.0}
    obstacles:
      - {center: [2.399, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [14.399, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [17.199, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [19.999, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [22.799, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.599, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.399, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.199, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.999, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.8, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.6, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.4, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.2, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 27.588], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[9.855, 8.819], [9.855, 42.685]], planned_length: 33.866, driven_length: 32.4314, optimal_time: 10.8105, step_limit: 65, oracle_steps: 33, min_clearance: 2.608, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5473, average_visibility: 6.8881, dispersion: 0.9927, characteristic_dimension: 8.015, tortuosity: 1.0, trap_depth: 0.0, score: 0.249}
  - name: convoy-hard-013
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [34.136, 12.271], heading: 1.09}
    target: {center: [34.136, 43.693], radius: 2.0}
    obstacles:
      - {center: [33.394, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [30.54, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [27.686, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.832, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.978, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [19.124, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [16.27, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [13.416, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [10.562, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [7.708, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.854, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.394, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 29.351], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[34.136, 12.271], [38.375, 16.0], [38.875, 18.875], [38.625, 31.125], [34.136, 43.693]], planned_length: 34.1621, driven_length: 33.2154, optimal_time: 11.0718, step_limit: 67, oracle_steps: 36, min_clearance: 3.4176, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.381, average_visibility: 6.9028, dispersion: 1.1594, characteristic_dimension: 8.0003, tortuosity: 1.0872, trap_depth: 0.0, score: 0.2404}
  - name: convoy-hard-014
    dim: 2
    family: convoy
    tier: hard
    step_limit: 90
    start: {position: [27.02, 35.964], heading: -1.17}
    target: {center: [27.02, 5.886], radius: 2.0}
    obstacles:
      - {center: [20.295, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [23.065, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.836, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.606, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.377, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [34.147, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.918, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.688, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.459, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.229, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [8.295, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [6.197, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.098, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 19.718], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[27.02, 35.964], [18.375, 35.875], [15.875, 34.0], [14.875, 31.75], [14.875, 18.75], [16.0, 16.25], [27.02, 5.886]], planned_length: 45.102, driven_length: 44.8319, optimal_time: 14.944, step_limit: 90, oracle_steps: 53, min_clearance: 3.656, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4205, average_visibility: 6.9247, dispersion: 0.8901, characteristic_dimension: 8.0026, tortuosity: 1.4995, trap_depth: 0.0, score: 0.2752}
  - name: convoy-hard-015
    dim: 2
    family: convoy
    tier: hard
    step_limit: 118
    start: {position: [18.021, 7.32], heading: 1.603}
    target: {center: [18.021, 41.653], radius: 2.0}
    obstacles:
      - {center: [29.372, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [26.635, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [23.898, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.16, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.423, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [15.686, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [12.949, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [10.212, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [7.474, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.737, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [41.372, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [43.581, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.791, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 23.708], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[18.021, 7.32], [19.375, 5.5], [21.375, 5.125], [30.75, 5.375], [33.0, 6.5], [34.375, 8.375], [34.875, 10.125], [34.625, 25.375], [33.5, 27.375], [18.021, 41.653]], planned_length: 58.9476, driven_length: 58.5821, optimal_time: 19.5274, step_limit: 118, oracle_steps: 70, min_clearance: 3.8051, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.469, average_visibility: 6.8823, dispersion: 1.2152, characteristic_dimension: 8.0055, tortuosity: 1.7169, trap_depth: 0.0, score: 0.2955}
  - name: convoy-hard-016
    dim: 2
    family: convoy
    tier: hard
    step_limit: 122
    start: {position: [36.019, 6.668], heading: 1.416}
    target: {center: [36.019, 42.305], radius: 2.0}
    obstacles:
      - {center: [10.893, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [7.928, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.964, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [22.893, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.682, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.472, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.262, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [34.051, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.841, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.631, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.421, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.21, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 23.812], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[36.019, 6.668], [33.875, 5.25], [22.0, 5.375], [20.0, 6.125], [18.125, 8.0], [17.375, 10.125], [17.625, 25.5], [19.0, 27.75], [36.019, 42.305]], planned_length: 61.8953, driven_length: 60.9279, optimal_time: 20.3093, step_limit: 122, oracle_steps: 71, min_clearance: 3.8436, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4825, average_visibility: 6.885, dispersion: 1.2048, characteristic_dimension: 8.0036, tortuosity: 1.7368, trap_depth: 0.0, score: 0.296}
  - name: convoy-hard-017
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [40.087, 7.557], heading: 1.351}
    target: {center: [40.087, 43.398], radius: 2.0}
    obstacles:
      - {center: [35.33, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [32.553, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [29.775, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [26.998, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.22, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.443, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.665, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [15.888, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [13.11, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [10.333, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [7.555, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.778, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [47.33, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 28.038], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[40.087, 7.557], [40.087, 43.398]], planned_length: 35.841, driven_length: 34.4377, optimal_time: 11.4792, step_limit: 69, oracle_steps: 35, min_clearance: 2.892, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7573, average_visibility: 6.8993, dispersion: 0.9517, characteristic_dimension: 8.0014, tortuosity: 1.0, trap_depth: 0.0, score: 0.2417}
  - name: convoy-hard-018
    dim: 2
    family: convoy
    tier: hard
    step_limit: 117
    start: {position: [38.841, 41.381], heading: -1.314}
    target: {center: [38.841, 8.355], radius: 2.0}
    obstacles:
      - {center: [26.128, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.862, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.596, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [34.33, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [37.064, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.798, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.532, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.266, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [14.128, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [11.703, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [9.277, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [6.851, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.426, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 25.399], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[38.841, 41.381], [32.875, 42.75], [24.375, 42.625], [22.125, 41.25], [21.125, 39.75], [20.625, 37.875], [20.875, 23.75], [22.0, 21.75], [38.841, 8.355]], planned_length: 58.9425, driven_length: 58.3933, optimal_time: 19.4644, step_limit: 117, oracle_steps: 67, min_clearance: 3.8014, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4734, average_visibility: 6.9444, dispersion: 0.6667, characteristic_dimension: 8.0049, tortuosity: 1.7847, trap_depth: 0.0, score: 0.2862}
  - name: convoy-hard-019
    dim: 2
    family: convoy
    tier: hard
    step_limit: 105
    start: {position: [41.416, 20.742], heading: 2.859}
    target: {center: [5.505, 20.742], radius: 2.0}
    obstacles:
      - {center: [20.815, 29.903], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 27.112], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 24.322], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 21.532], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 18.741], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 15.951], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 13.161], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 10.371], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 7.58], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 4.79], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 41.903], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 43.935], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 45.967], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [20.815, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[41.416, 20.742], [38.625, 32.625], [37.25, 34.25], [35.125, 35.25], [26.125, 35.5], [19.0, 35.125], [17.125, 34.0], [5.505, 20.742]], planned_length: 52.638, driven_length: 52.1376, optimal_time: 17.3792, step_limit: 105, oracle_steps: 58, min_clearance: 3.4156, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4802, average_visibility: 6.9346, dispersion: 0.8113, characteristic_dimension: 8.0041, tortuosity: 1.4658, trap_depth: 0.0, score: 0.2689}
  - name: convoy-hard-020
    dim: 2
    family: convoy
    tier: hard
    step_limit: 66
    start: {position: [37.649, 38.507], heading: -2.084}
    target: {center: [37.649, 5.672], radius: 2.0}
    obstacles:
      - {center: [46.916, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [34.916, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [31.924, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.931, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.939, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.947, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.954, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.962, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.969, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.977, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.985, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.992, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 22.575], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[37.649, 38.507], [40.125, 36.375], [40.5, 27.125], [40.125, 20.75], [37.649, 5.672]], planned_length: 34.191, driven_length: 32.8927, optimal_time: 10.9642, step_limit: 66, oracle_steps: 38, min_clearance: 3.5389, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5369, average_visibility: 6.9011, dispersion: 1.2029, characteristic_dimension: 8.0, tortuosity: 1.0413, trap_depth: 0.0, score: 0.2299}
  - name: convoy-hard-021
    dim: 2
    family: convoy
    tier: hard
    step_limit: 73
    start: {position: [44.644, 32.646], heading: -2.618}
    target: {center: [11.367, 32.646], radius: 2.0}
    obstacles:
      - {center: [27.516, 32.51], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 29.737], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 26.963], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 24.189], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 21.416], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 18.642], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 15.868], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 13.095], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 10.321], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 7.547], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 4.774], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 44.51], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 46.255], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [27.516, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[44.644, 32.646], [43.875, 35.875], [42.125, 37.375], [39.875, 38.0], [26.25, 37.875], [11.367, 32.646]], planned_length: 37.3598, driven_length: 36.0597, optimal_time: 12.0199, step_limit: 73, oracle_steps: 43, min_clearance: 3.2594, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4412, average_visibility: 6.8943, dispersion: 1.2715, characteristic_dimension: 8.007, tortuosity: 1.1227, trap_depth: 0.0, score: 0.2459}
  - name: convoy-hard-022
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [10.798, 8.135], heading: 1.508}
    target: {center: [10.798, 43.694], radius: 2.0}
    obstacles:
      - {center: [2.683, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [14.683, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [17.46, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [20.236, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [23.012, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.789, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.565, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.342, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [34.118, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.894, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.671, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.447, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.224, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 25.293], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[10.798, 8.135], [10.798, 43.694]], planned_length: 35.559, driven_length: 34.3916, optimal_time: 11.4639, step_limit: 69, oracle_steps: 46, min_clearance: 1.8893, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8866, average_visibility: 6.8895, dispersion: 0.8333, characteristic_dimension: 8.0061, tortuosity: 1.0, trap_depth: 0.0, score: 0.2658}
  - name: convoy-hard-023
    dim: 2
    family: convoy
    tier: hard
    step_limit: 117
    start: {position: [13.462, 44.199], heading: -2.093}
    target: {center: [13.462, 8.437], radius: 2.0}
    obstacles:
      - {center: [37.796, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [40.347, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.898, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.449, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.796, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.821, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.847, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.872, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.898, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.923, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.949, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.974, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 23.462], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[13.462, 44.199], [28.375, 41.375], [30.25, 39.75], [31.25, 37.25], [31.125, 22.0], [30.0, 19.875], [15.875, 8.375], [13.462, 8.437]], planned_length: 58.635, driven_length: 58.1907, optimal_time: 19.3969, step_limit: 117, oracle_steps: 68, min_clearance: 3.6369, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4311, average_visibility: 6.9383, dispersion: 0.8475, characteristic_dimension: 8.0135, tortuosity: 1.6396, trap_depth: 0.0, score: 0.283}
  - name: convoy-hard-024
    dim: 2
    family: convoy
    tier: hard
    step_limit: 134
    start: {position: [44.176, 37.467], heading: 2.669}
    target: {center: [8.332, 37.467], radius: 2.0}
    obstacles:
      - {center: [24.944, 8.948], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 6.632], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 4.316], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 20.948], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 23.653], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 26.358], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 29.063], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 31.769], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 34.474], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 37.179], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 39.884], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 42.59], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 45.295], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [24.944, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[44.176, 37.467], [43.125, 19.0], [41.5, 16.75], [39.375, 15.625], [23.5, 15.625], [21.375, 16.75], [8.375, 31.875], [8.332, 37.467]], planned_length: 67.4924, driven_length: 66.6177, optimal_time: 22.2059, step_limit: 134, oracle_steps: 76, min_clearance: 3.631, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3231, average_visibility: 6.9325, dispersion: 1.1365, characteristic_dimension: 8.0008, tortuosity: 1.8829, trap_depth: 0.0, score: 0.3058}
  - name: convoy-hard-025
    dim: 2
    family: convoy
    tier: hard
    step_limit: 67
    start: {position: [8.419, 13.937], heading: 0.144}
    target: {center: [41.17, 13.937], radius: 2.0}
    obstacles:
      - {center: [28.192, 15.323], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 18.294], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 21.265], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 24.235], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 27.206], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 30.176], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 33.147], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 36.118], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 39.088], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 42.059], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 45.029], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 3.323], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [28.192, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[8.419, 13.937], [15.375, 9.875], [29.0, 9.875], [41.17, 13.937]], planned_length: 34.5102, driven_length: 33.4378, optimal_time: 11.1459, step_limit: 67, oracle_steps: 36, min_clearance: 3.1395, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4549, average_visibility: 6.9055, dispersion: 1.1, characteristic_dimension: 8.0377, tortuosity: 1.0537, trap_depth: 0.0, score: 0.2314}
  - name: convoy-hard-026
    dim: 2
    family: convoy
    tier: hard
    step_limit: 125
    start: {position: [6.54, 11.067], heading: -0.292}
    target: {center: [38.908, 11.067], radius: 2.0}
    obstacles:
      - {center: [21.55, 37.722], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 40.292], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 42.861], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 45.431], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 25.722], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 22.757], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 19.792], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 16.826], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 13.861], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 10.896], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 7.931], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 4.965], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [21.55, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[6.54, 11.067], [4.0, 16.625], [4.125, 26.75], [5.5, 29.5], [7.625, 30.875], [11.625, 31.25], [22.625, 31.125], [24.875, 30.125], [38.875, 11.875], [38.908, 11.067]], planned_length: 63.1328, driven_length: 62.3012, optimal_time: 20.7671, step_limit: 125, oracle_steps: 72, min_clearance: 3.7026, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3522, average_visibility: 6.7885, dispersion: 1.2756, characteristic_dimension: 8.0003, tortuosity: 1.9505, trap_depth: 0.0, score: 0.3143}
  - name: convoy-hard-027
    dim: 2
    family: convoy
    tier: hard
    step_limit: 124
    start: {position: [12.032, 11.746], heading: 0.009}
    target: {center: [42.479, 11.746], radius: 2.0}
    obstacles:
      - {center: [29.124, 39.43], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 42.286], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 45.143], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 27.43], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 24.604], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 21.779], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 18.953], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 16.128], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 13.302], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 10.477], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 7.651], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 4.826], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.124, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[12.032, 11.746], [12.875, 29.125], [14.125, 31.25], [15.625, 32.375], [18.625, 33.0], [30.0, 32.875], [32.0, 32.125], [42.375, 19.625], [42.479, 11.746]], planned_length: 62.4403, driven_length: 61.5727, optimal_time: 20.5242, step_limit: 124, oracle_steps: 70, min_clearance: 3.7904, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.453, average_visibility: 6.9439, dispersion: 0.6375, characteristic_dimension: 8.0005, tortuosity: 2.0508, trap_depth: 0.0, score: 0.2984}
  - name: convoy-hard-028
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [12.438, 13.61], heading: 1.38}
    target: {center: [12.438, 44.609], radius: 2.0}
    obstacles:
      - {center: [3.283, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [15.283, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [18.257, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [21.232, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [24.206, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [27.18, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [30.154, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.129, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.103, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.077, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.051, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.026, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 31.128], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[12.438, 13.61], [9.75, 19.875], [9.875, 32.25], [12.438, 44.609]], planned_length: 31.8149, driven_length: 31.174, optimal_time: 10.3913, step_limit: 63, oracle_steps: 33, min_clearance: 3.2052, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4723, average_visibility: 6.8905, dispersion: 1.3178, characteristic_dimension: 8.0054, tortuosity: 1.0263, trap_depth: 0.0, score: 0.2321}
  - name: convoy-hard-029
    dim: 2
    family: convoy
    tier: hard
    step_limit: 65
    start: {position: [40.077, 38.95], heading: -2.868}
    target: {center: [6.727, 38.95], radius: 2.0}
    obstacles:
      - {center: [19.772, 34.835], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 31.85], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 28.865], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 25.88], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 22.895], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 19.91], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 16.925], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 13.94], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 10.955], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 7.97], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 4.985], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 46.835], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [19.772, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[40.077, 38.95], [6.727, 38.95]], planned_length: 33.35, driven_length: 32.3951, optimal_time: 10.7984, step_limit: 65, oracle_steps: 33, min_clearance: 1.9528, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1213, average_visibility: 6.868, dispersion: 1.0963, characteristic_dimension: 8.026, tortuosity: 1.0, trap_depth: 0.0, score: 0.2643}
  - name: convoy-hard-030
    dim: 2
    family: convoy
    tier: hard
    step_limit: 122
    start: {position: [33.42, 7.355], heading: 1.838}
    target: {center: [33.42, 38.818], radius: 2.0}
    obstacles:
      - {center: [7.866, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.933, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [19.866, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [22.68, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.493, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.306, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [31.12, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.933, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.747, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.56, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.373, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.187, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 22.938], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[33.42, 7.355], [28.625, 5.375], [18.375, 5.625], [16.0, 7.0], [14.625, 9.25], [14.375, 23.375], [15.125, 25.75], [30.375, 38.875], [33.42, 38.818]], planned_length: 60.6057, driven_length: 60.6007, optimal_time: 20.2002, step_limit: 122, oracle_steps: 71, min_clearance: 3.5368, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.2918, average_visibility: 6.8968, dispersion: 1.1967, characteristic_dimension: 8.0234, tortuosity: 1.9263, trap_depth: 0.0, score: 0.3105}
  - name: convoy-hard-031
    dim: 2
    family: convoy
    tier: hard
    step_limit: 104
    start: {position: [41.243, 29.896], heading: 2.828}
    target: {center: [6.43, 29.896], radius: 2.0}
    obstacles:
      - {center: [25.338, 10.714], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 7.81], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 4.905], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 22.714], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 25.524], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 28.333], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 31.143], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 33.952], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 36.762], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 39.571], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 42.381], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 45.19], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.338, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[41.243, 29.896], [43.75, 26.625], [43.625, 21.125], [42.625, 19.25], [41.0, 17.875], [39.0, 17.25], [24.0, 17.375], [21.75, 18.5], [6.43, 29.896]], planned_length: 52.5815, driven_length: 51.5059, optimal_time: 17.1686, step_limit: 104, oracle_steps: 62, min_clearance: 3.6043, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4375, average_visibility: 6.9306, dispersion: 1.0472, characteristic_dimension: 8.0015, tortuosity: 1.5104, trap_depth: 0.0, score: 0.2786}
  - name: convoy-hard-032
    dim: 2
    family: convoy
    tier: hard
    step_limit: 90
    start: {position: [24.694, 39.523], heading: -1.138}
    target: {center: [24.694, 5.376], radius: 2.0}
    obstacles:
      - {center: [42.366, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.183, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.366, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [27.529, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.693, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.856, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.02, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.183, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.346, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.51, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.673, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.837, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 20.209], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[24.694, 39.523], [33.5, 36.75], [35.125, 35.0], [35.875, 32.875], [35.625, 18.5], [34.25, 16.25], [24.694, 5.376]], planned_length: 45.3642, driven_length: 44.8241, optimal_time: 14.9414, step_limit: 90, oracle_steps: 49, min_clearance: 3.3665, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.429, average_visibility: 6.9226, dispersion: 0.929, characteristic_dimension: 8.001, tortuosity: 1.3285, trap_depth: 0.0, score: 0.2615}
  - name: convoy-hard-033
    dim: 2
    family: convoy
    tier: hard
    step_limit: 108
    start: {position: [31.531, 7.499], heading: 1.382}
    target: {center: [31.531, 37.704], radius: 2.0}
    obstacles:
      - {center: [7.51, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [4.755, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [2.0, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [19.51, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [22.359, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [25.208, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [28.057, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [30.906, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [33.755, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [36.604, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [39.453, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [42.302, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [45.151, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
      - {center: [48.0, 25.712], radius: 2.0, velocity: [0.0, -0.7]}
    oracle: {waypoints: [[31.531, 7.499], [17.75, 9.5], [15.625, 10.75], [14.625, 12.125], [14.0, 14.625], [14.125, 26.875], [15.25, 29.25], [27.875, 37.625], [31.531, 37.704]], planned_length: 54.3538, driven_length: 53.719, optimal_time: 17.9063, step_limit: 108, oracle_steps: 62, min_clearance: 3.8181, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.497, average_visibility: 6.9385, dispersion: 0.7032, characteristic_dimension: 8.0001, tortuosity: 1.7995, trap_depth: 0.0, score: 0.2872}
  - name: convoy-hard-034
    dim: 2
    family: convoy
    tier: hard
    step_limit: 121
    start: {position: [5.239, 14.947], heading: 0.062}
    target: {center: [35.384, 14.947], radius: 2.0}
    obstacles:
      - {center: [19.846, 41.171], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 43.447], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 45.724], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 29.171], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 26.454], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 23.737], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 21.02], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 18.303], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 15.585], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 12.868], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 10.151], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 7.434], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 4.717], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [19.846, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[5.239, 14.947], [3.25, 18.125], [3.375, 29.75], [4.125, 32.0], [5.75, 33.75], [8.625, 34.75], [20.625, 34.625], [23.25, 33.5], [35.375, 17.625], [35.384, 14.947]], planned_length: 60.6889, driven_length: 60.2579, optimal_time: 20.086, step_limit: 121, oracle_steps: 71, min_clearance: 3.8188, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4475, average_visibility: 6.6755, dispersion: 1.3852, characteristic_dimension: 8.0004, tortuosity: 2.0132, trap_depth: 0.0, score: 0.319}
  - name: convoy-hard-035
    dim: 2
    family: convoy
    tier: hard
    step_limit: 59
    start: {position: [42.677, 38.459], heading: -1.477}
    target: {center: [42.677, 7.624], radius: 2.0}
    obstacles:
      - {center: [48.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.677, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.787, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.898, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [28.008, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [25.118, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [22.228, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [19.339, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [16.449, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.559, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.669, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.779, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.89, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 23.02], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[42.677, 38.459], [42.677, 7.624]], planned_length: 30.835, driven_length: 29.4968, optimal_time: 9.8323, step_limit: 59, oracle_steps: 30, min_clearance: 3.423, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3232, average_visibility: 6.8719, dispersion: 1.28, characteristic_dimension: 7.3242, tortuosity: 1.0, trap_depth: 0.0, score: 0.2423}
  - name: convoy-hard-036
    dim: 2
    family: convoy
    tier: hard
    step_limit: 138
    start: {position: [8.376, 39.94], heading: 0.258}
    target: {center: [44.3, 39.94], radius: 2.0}
    obstacles:
      - {center: [25.868, 22.635], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 25.453], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 28.271], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 31.09], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 33.908], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 36.727], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 39.545], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 42.363], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 45.182], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 10.635], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 7.757], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 4.878], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [25.868, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[8.376, 39.94], [7.5, 29.5], [7.5, 21.375], [8.625, 19.125], [10.5, 17.625], [12.375, 17.125], [27.5, 17.375], [29.5, 18.5], [44.3, 39.94]], planned_length: 68.9329, driven_length: 68.9156, optimal_time: 22.9719, step_limit: 138, oracle_steps: 77, min_clearance: 3.8652, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4835, average_visibility: 6.9497, dispersion: 0.6282, characteristic_dimension: 8.0031, tortuosity: 1.9189, trap_depth: 0.0, score: 0.2915}
  - name: convoy-hard-037
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [7.32, 15.309], heading: 0.516}
    target: {center: [37.553, 15.309], radius: 2.0}
    obstacles:
      - {center: [20.769, 16.835], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 19.668], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 22.501], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 25.335], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 28.168], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 31.001], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 33.834], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 36.667], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 39.5], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 42.334], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 45.167], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 4.835], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [20.769, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[7.32, 15.309], [8.0, 12.75], [10.375, 11.5], [17.125, 11.25], [22.125, 11.5], [37.553, 15.309]], planned_length: 32.9838, driven_length: 31.4172, optimal_time: 10.4724, step_limit: 63, oracle_steps: 39, min_clearance: 3.5786, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4964, average_visibility: 6.9019, dispersion: 1.1128, characteristic_dimension: 8.0006, tortuosity: 1.091, trap_depth: 0.0, score: 0.2365}
  - name: convoy-hard-038
    dim: 2
    family: convoy
    tier: hard
    step_limit: 99
    start: {position: [41.076, 30.276], heading: -3.01}
    target: {center: [8.516, 30.276], radius: 2.0}
    obstacles:
      - {center: [23.852, 10.132], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 7.422], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 4.711], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 22.132], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 25.007], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 27.881], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 30.755], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 33.629], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 36.503], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 39.377], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 42.252], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 45.126], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.852, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[41.076, 30.276], [41.125, 20.5], [39.75, 18.25], [37.875, 17.0], [36.375, 16.625], [22.625, 16.75], [20.5, 17.75], [8.516, 30.276]], planned_length: 49.6472, driven_length: 49.285, optimal_time: 16.4283, step_limit: 99, oracle_steps: 56, min_clearance: 3.6057, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4757, average_visibility: 6.9344, dispersion: 0.76, characteristic_dimension: 8.0027, tortuosity: 1.5248, trap_depth: 0.0, score: 0.2724}
  - name: convoy-hard-039
    dim: 2
    family: convoy
    tier: hard
    step_limit: 121
    start: {position: [42.108, 14.282], heading: -3.046}
    target: {center: [8.177, 14.282], radius: 2.0}
    obstacles:
      - {center: [22.81, 28.773], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 25.798], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 22.823], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 19.849], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 16.874], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 13.899], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 10.924], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 7.95], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 4.975], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 40.773], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 43.182], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 45.591], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [22.81, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[42.108, 14.282], [39.875, 31.0], [38.5, 32.875], [36.875, 33.875], [34.125, 34.375], [21.5, 34.125], [19.25, 33.0], [8.125, 16.625], [8.177, 14.282]], planned_length: 61.178, driven_length: 60.2206, optimal_time: 20.0735, step_limit: 121, oracle_steps: 68, min_clearance: 3.8553, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5957, average_visibility: 6.9453, dispersion: 0.6341, characteristic_dimension: 8.0286, tortuosity: 1.803, trap_depth: 0.0, score: 0.2824}
  - name: convoy-hard-040
    dim: 2
    family: convoy
    tier: hard
    step_limit: 118
    start: {position: [40.725, 38.871], heading: 3.088}
    target: {center: [7.632, 38.871], radius: 2.0}
    obstacles:
      - {center: [23.968, 13.725], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 10.794], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 7.863], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 4.931], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 25.725], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 28.51], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 31.294], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 34.078], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 36.863], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 39.647], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 42.431], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 45.216], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [23.968, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[40.725, 38.871], [41.375, 24.625], [40.25, 22.25], [38.625, 20.875], [36.5, 20.25], [22.625, 20.375], [20.75, 21.25], [7.625, 37.875], [7.632, 38.871]], planned_length: 59.3547, driven_length: 58.8004, optimal_time: 19.6001, step_limit: 118, oracle_steps: 67, min_clearance: 3.7874, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4578, average_visibility: 6.945, dispersion: 0.636, characteristic_dimension: 8.0025, tortuosity: 1.7936, trap_depth: 0.0, score: 0.2865}
  - name: convoy-hard-041
    dim: 2
    family: convoy
    tier: hard
    step_limit: 63
    start: {position: [8.73, 38.421], heading: -0.402}
    target: {center: [41.905, 38.421], radius: 2.0}
    obstacles:
      - {center: [29.261, 46.859], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 34.859], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 31.872], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 28.884], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 25.897], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 22.91], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 19.923], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 16.936], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 13.949], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 10.961], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 7.974], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 4.987], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [29.261, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[8.73, 38.421], [41.905, 38.421]], planned_length: 33.175, driven_length: 31.473, optimal_time: 10.491, step_limit: 63, oracle_steps: 45, min_clearance: 1.5883, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5625, average_visibility: 6.8666, dispersion: 0.7313, characteristic_dimension: 8.0017, tortuosity: 1.0, trap_depth: 0.0, score: 0.2741}
  - name: convoy-hard-042
    dim: 2
    family: convoy
    tier: hard
    step_limit: 132
    start: {position: [7.135, 5.51], heading: -0.259}
    target: {center: [40.721, 5.51], radius: 2.0}
    obstacles:
      - {center: [23.806, 34.069], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 36.855], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 39.642], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 42.428], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 45.214], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 22.069], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 19.202], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 16.335], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 13.468], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 10.601], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 7.734], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 4.867], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [23.806, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[7.135, 5.51], [6.375, 23.0], [7.5, 25.5], [9.625, 27.125], [11.875, 27.625], [24.875, 27.5], [26.75, 26.75], [40.625, 11.375], [40.721, 5.51]], planned_length: 66.8238, driven_length: 65.929, optimal_time: 21.9763, step_limit: 132, oracle_steps: 76, min_clearance: 3.8928, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5521, average_visibility: 6.9391, dispersion: 1.145, characteristic_dimension: 8.0027, tortuosity: 1.9896, trap_depth: 0.0, score: 0.3036}
  - name: convoy-hard-043
    dim: 2
    family: convoy
    tier: hard
    step_limit: 72
    start: {position: [12.675, 41.147], heading: -1.411}
    target: {center: [12.675, 5.159], radius: 2.0}
    obstacles:
      - {center: [15.071, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [18.064, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.058, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.052, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [27.045, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [30.039, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [33.032, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [36.026, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [39.019, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [42.013, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.006, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [3.071, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 21.72], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[12.675, 41.147], [9.625, 35.5], [9.625, 20.875], [12.675, 5.159]], planned_length: 37.0523, driven_length: 35.8238, optimal_time: 11.9413, step_limit: 72, oracle_steps: 38, min_clearance: 3.1396, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4465, average_visibility: 6.9065, dispersion: 1.1467, characteristic_dimension: 8.0027, tortuosity: 1.0296, trap_depth: 0.0, score: 0.2295}
  - name: convoy-hard-044
    dim: 2
    family: convoy
    tier: hard
    step_limit: 73
    start: {position: [31.36, 42.096], heading: -1.294}
    target: {center: [31.36, 10.515], radius: 2.0}
    obstacles:
      - {center: [44.187, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [46.094, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [32.187, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [29.443, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [26.699, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [23.954, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.21, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [18.466, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [15.721, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [12.977, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.233, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.489, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.744, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 24.897], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[31.36, 42.096], [35.0, 41.625], [36.75, 40.0], [37.75, 37.125], [37.625, 24.0], [31.36, 10.515]], planned_length: 37.0973, driven_length: 36.0987, optimal_time: 12.0329, step_limit: 73, oracle_steps: 42, min_clearance: 3.3591, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5133, average_visibility: 6.912, dispersion: 1.0267, characteristic_dimension: 8.006, tortuosity: 1.1747, trap_depth: 0.0, score: 0.2447}
  - name: convoy-hard-045
    dim: 2
    family: convoy
    tier: hard
    step_limit: 96
    start: {position: [8.111, 21.961], heading: -0.296}
    target: {center: [40.921, 21.961], radius: 2.0}
    obstacles:
      - {center: [27.289, 41.961], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 43.974], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 45.987], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 29.961], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 27.164], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 24.368], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 21.572], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 18.776], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 15.98], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 13.184], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 10.388], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 7.592], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 4.796], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.289, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[8.111, 21.961], [10.375, 32.5], [12.0, 34.375], [14.25, 35.375], [28.375, 35.375], [30.75, 34.25], [40.921, 21.961]], planned_length: 48.4279, driven_length: 47.8218, optimal_time: 15.9406, step_limit: 96, oracle_steps: 55, min_clearance: 3.5167, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.4143, average_visibility: 6.9318, dispersion: 0.7795, characteristic_dimension: 8.0017, tortuosity: 1.476, trap_depth: 0.0, score: 0.2712}
  - name: convoy-hard-046
    dim: 2
    family: convoy
    tier: hard
    step_limit: 69
    start: {position: [43.839, 40.73], heading: -2.629}
    target: {center: [8.209, 40.73], radius: 2.0}
    obstacles:
      - {center: [26.158, 35.562], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 32.765], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 29.968], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 27.172], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 24.375], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 21.578], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 18.781], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 15.984], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 13.187], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 10.391], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 7.594], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 4.797], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 47.562], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [26.158, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[43.839, 40.73], [8.209, 40.73]], planned_length: 35.63, driven_length: 34.0764, optimal_time: 11.3588, step_limit: 69, oracle_steps: 35, min_clearance: 3.0096, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1685, average_visibility: 6.9028, dispersion: 1.1111, characteristic_dimension: 8.0027, tortuosity: 1.0, trap_depth: 0.0, score: 0.2324}
  - name: convoy-hard-047
    dim: 2
    family: convoy
    tier: hard
    step_limit: 93
    start: {position: [24.72, 41.038], heading: -1.342}
    target: {center: [24.72, 7.336], radius: 2.0}
    obstacles:
      - {center: [41.612, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [43.741, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [45.871, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [48.0, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [29.612, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [26.851, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [24.089, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [21.328, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [18.567, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [15.806, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [13.045, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [10.284, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [7.522, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [4.761, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
      - {center: [2.0, 25.785], radius: 2.0, velocity: [-0.0, 0.7]}
    oracle: {waypoints: [[24.72, 41.038], [28.875, 43.25], [31.75, 42.875], [33.75, 41.5], [35.0, 39.0], [34.875, 24.125], [24.72, 7.336]], planned_length: 47.3254, driven_length: 46.4056, optimal_time: 15.4685, step_limit: 93, oracle_steps: 55, min_clearance: 3.4577, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3569, average_visibility: 6.9307, dispersion: 0.8901, characteristic_dimension: 8.0296, tortuosity: 1.4042, trap_depth: 0.0, score: 0.269}
  - name: convoy-hard-048
    dim: 2
    family: convoy
    tier: hard
    step_limit: 107
    start: {position: [44.808, 16.978], heading: -2.619}
    target: {center: [13.17, 16.978], radius: 2.0}
    obstacles:
      - {center: [25.409, 27.733], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 24.874], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 22.015], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 19.156], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 16.296], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 13.437], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 10.578], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 7.719], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 4.859], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 2.0], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 39.733], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 42.489], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 45.244], radius: 2.0, velocity: [0.7, 0.0]}
      - {center: [25.409, 48.0], radius: 2.0, velocity: [0.7, 0.0]}
    oracle: {waypoints: [[44.808, 16.978], [42.375, 30.125], [41.25, 31.75], [38.5, 33.125], [24.25, 33.125], [22.25, 32.25], [13.125, 20.875], [13.17, 16.978]], planned_length: 53.3343, driven_length: 53.2135, optimal_time: 17.7378, step_limit: 107, oracle_steps: 63, min_clearance: 3.6235, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.3925, average_visibility: 6.9161, dispersion: 1.0791, characteristic_dimension: 8.0025, tortuosity: 1.6858, trap_depth: 0.0, score: 0.2925}
  - name: convoy-hard-049
    dim: 2
    family: convoy
    tier: hard
    step_limit: 113
    start: {position: [10.955, 12.538], heading: -0.212}
    target: {center: [41.48, 12.538], radius: 2.0}
    obstacles:
      - {center: [27.813, 37.589], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 40.191], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 42.794], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 45.397], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 48.0], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 25.589], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 22.64], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 19.691], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 16.743], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 13.794], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 10.846], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 7.897], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 4.949], radius: 2.0, velocity: [-0.7, 0.0]}
      - {center: [27.813, 2.0], radius: 2.0, velocity: [-0.7, 0.0]}
    oracle: {waypoints: [[10.955, 12.538], [11.625, 27.5], [12.875, 29.5], [14.875, 30.75], [16.625, 31.125], [29.375, 30.875], [32.0, 29.25], [41.48, 12.538]], planned_length: 56.537, driven_length: 56.2598, optimal_time: 18.7533, step_limit: 113, oracle_steps: 64, min_clearance: 3.9244, buffer: 1.0, swept: true}
    metrics: {closest_obstacle: 3.5147, average_visibility: 6.9411, dispersion: 0.693, characteristic_dimension: 8.0057, tortuosity: 1.8522, trap_depth: 0.0, score: 0.289}
