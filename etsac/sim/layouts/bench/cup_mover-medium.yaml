layouts:
  - name: cup_mover-medium-000
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [24.505, 43.228], heading: -1.89}
    target: {center: [23.068, 10.119], radius: 2.0}
    obstacles:
      - {center: [16.262, 23.595], radius: 1.5}
      - {center: [16.32, 24.927], radius: 1.5}
      - {center: [16.378, 26.26], radius: 1.5}
      - {center: [16.435, 27.592], radius: 1.5}
      - {center: [16.493, 28.924], radius: 1.5}
      - {center: [16.551, 30.256], radius: 1.5}
      - {center: [28.251, 23.075], radius: 1.5}
      - {center: [28.308, 24.407], radius: 1.5}
      - {center: [28.366, 25.739], radius: 1.5}
      - {center: [28.424, 27.071], radius: 1.5}
      - {center: [28.482, 28.404], radius: 1.5}
      - {center: [28.54, 29.736], radius: 1.5}
      - {center: [16.204, 22.263], radius: 1.5}
      - {center: [17.703, 22.198], radius: 1.5}
      - {center: [19.201, 22.133], radius: 1.5}
      - {center: [20.7, 22.068], radius: 1.5}
      - {center: [22.198, 22.003], radius: 1.5}
      - {center: [23.697, 21.938], radius: 1.5}
      - {center: [25.196, 21.873], radius: 1.5}
      - {center: [26.694, 21.808], radius: 1.5}
      - {center: [28.193, 21.743], radius: 1.5}
      - {center: [33.0, 32.545], radius: 2.5, velocity: [-0.599, 0.026]}
    oracle: {waypoints: [[24.505, 43.228], [33.125, 31.75], [33.5, 29.0], [33.0, 20.25], [32.0, 18.5], [23.068, 10.119]], planned_length: 40.158, driven_length: 39.1797, optimal_time: 13.0599, step_limit: 79, oracle_steps: 53, min_clearance: 1.9894, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9675, average_visibility: 6.556, dispersion: 1.6296, characteristic_dimension: 9.0104, tortuosity: 1.2118, trap_depth: 8.5422, score: 0.4684}
  - name: cup_mover-medium-001
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [37.412, 29.636], heading: -2.955}
    target: {center: [6.694, 33.695], radius: 2.0}
    obstacles:
      - {center: [21.527, 38.064], radius: 1.5}
      - {center: [22.849, 37.89], radius: 1.5}
      - {center: [24.171, 37.715], radius: 1.5}
      - {center: [25.493, 37.54], radius: 1.5}
      - {center: [26.815, 37.366], radius: 1.5}
      - {center: [28.137, 37.191], radius: 1.5}
      - {center: [19.956, 26.168], radius: 1.5}
      - {center: [21.277, 25.993], radius: 1.5}
      - {center: [22.599, 25.818], radius: 1.5}
      - {center: [23.921, 25.644], radius: 1.5}
      - {center: [25.243, 25.469], radius: 1.5}
      - {center: [26.565, 25.295], radius: 1.5}
      - {center: [20.205, 38.239], radius: 1.5}
      - {center: [20.009, 36.752], radius: 1.5}
      - {center: [19.813, 35.265], radius: 1.5}
      - {center: [19.616, 33.778], radius: 1.5}
      - {center: [19.42, 32.291], radius: 1.5}
      - {center: [19.223, 30.804], radius: 1.5}
      - {center: [19.027, 29.316], radius: 1.5}
      - {center: [18.83, 27.829], radius: 1.5}
      - {center: [18.634, 26.342], radius: 1.5}
      - {center: [29.114, 21.684], radius: 2.5, velocity: [0.079, 0.595]}
    oracle: {waypoints: [[37.412, 29.636], [29.125, 21.0], [26.125, 20.25], [17.375, 21.5], [15.75, 22.25], [6.694, 33.695]], planned_length: 40.2843, driven_length: 39.3788, optimal_time: 13.1263, step_limit: 79, oracle_steps: 60, min_clearance: 2.1249, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1162, average_visibility: 6.5686, dispersion: 1.8037, characteristic_dimension: 9.176, tortuosity: 1.3001, trap_depth: 8.8215, score: 0.4741}
  - name: cup_mover-medium-002
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [14.108, 38.042], heading: -1.187}
    target: {center: [35.414, 11.958], radius: 2.0}
    obstacles:
      - {center: [20.451, 20.233], radius: 1.5}
      - {center: [19.608, 21.266], radius: 1.5}
      - {center: [18.764, 22.298], radius: 1.5}
      - {center: [17.921, 23.331], radius: 1.5}
      - {center: [17.077, 24.363], radius: 1.5}
      - {center: [16.234, 25.396], radius: 1.5}
      - {center: [29.745, 27.824], radius: 1.5}
      - {center: [28.901, 28.857], radius: 1.5}
      - {center: [28.058, 29.89], radius: 1.5}
      - {center: [27.214, 30.922], radius: 1.5}
      - {center: [26.371, 31.955], radius: 1.5}
      - {center: [25.528, 32.987], radius: 1.5}
      - {center: [21.295, 19.2], radius: 1.5}
      - {center: [22.457, 20.149], radius: 1.5}
      - {center: [23.618, 21.098], radius: 1.5}
      - {center: [24.78, 22.047], radius: 1.5}
      - {center: [25.942, 22.996], radius: 1.5}
      - {center: [27.103, 23.945], radius: 1.5}
      - {center: [28.265, 24.894], radius: 1.5}
      - {center: [29.427, 25.843], radius: 1.5}
      - {center: [30.588, 26.792], radius: 1.5}
      - {center: [25.201, 36.595], radius: 2.5, velocity: [-0.465, -0.38]}
    oracle: {waypoints: [[14.108, 38.042], [27.5, 37.625], [29.25, 36.375], [35.625, 27.375], [35.414, 11.958]], planned_length: 41.9966, driven_length: 40.8729, optimal_time: 13.6243, step_limit: 82, oracle_steps: 55, min_clearance: 2.1317, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0708, average_visibility: 6.5643, dispersion: 1.6686, characteristic_dimension: 9.147, tortuosity: 1.2469, trap_depth: 8.8137, score: 0.4677}
  - name: cup_mover-medium-003
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [39.225, 14.98], heading: 2.661}
    target: {center: [10.775, 32.769], radius: 2.0}
    obstacles:
      - {center: [25.631, 29.072], radius: 1.5}
      - {center: [26.761, 28.365], radius: 1.5}
      - {center: [27.892, 27.658], radius: 1.5}
      - {center: [29.022, 26.951], radius: 1.5}
      - {center: [30.153, 26.244], radius: 1.5}
      - {center: [31.283, 25.537], radius: 1.5}
      - {center: [19.269, 18.897], radius: 1.5}
      - {center: [20.399, 18.19], radius: 1.5}
      - {center: [21.53, 17.483], radius: 1.5}
      - {center: [22.66, 16.776], radius: 1.5}
      - {center: [23.791, 16.069], radius: 1.5}
      - {center: [24.921, 15.362], radius: 1.5}
      - {center: [24.5, 29.779], radius: 1.5}
      - {center: [23.705, 28.507], radius: 1.5}
      - {center: [22.91, 27.235], radius: 1.5}
      - {center: [22.114, 25.963], radius: 1.5}
      - {center: [21.319, 24.691], radius: 1.5}
      - {center: [20.524, 23.419], radius: 1.5}
      - {center: [19.729, 22.148], radius: 1.5}
      - {center: [18.933, 20.876], radius: 1.5}
      - {center: [18.138, 19.604], radius: 1.5}
      - {center: [35.281, 26.272], radius: 2.5, velocity: [-0.318, -0.509]}
    oracle: {waypoints: [[39.225, 14.98], [35.5, 28.25], [29.625, 32.875], [24.375, 34.875], [10.775, 32.769]], planned_length: 40.6401, driven_length: 40.0031, optimal_time: 13.3344, step_limit: 81, oracle_steps: 51, min_clearance: 2.0673, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0255, average_visibility: 6.5714, dispersion: 1.6098, characteristic_dimension: 9.0473, tortuosity: 1.2112, trap_depth: 8.7067, score: 0.4653}
  - name: cup_mover-medium-004
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [8.235, 29.131], heading: 0.641}
    target: {center: [41.617, 33.386], radius: 2.0}
    obstacles:
      - {center: [26.893, 24.092], radius: 1.5}
      - {center: [25.57, 23.924], radius: 1.5}
      - {center: [24.247, 23.755], radius: 1.5}
      - {center: [22.925, 23.587], radius: 1.5}
      - {center: [21.602, 23.418], radius: 1.5}
      - {center: [20.279, 23.249], radius: 1.5}
      - {center: [25.375, 35.996], radius: 1.5}
      - {center: [24.053, 35.827], radius: 1.5}
      - {center: [22.73, 35.659], radius: 1.5}
      - {center: [21.407, 35.49], radius: 1.5}
      - {center: [20.085, 35.322], radius: 1.5}
      - {center: [18.762, 35.153], radius: 1.5}
      - {center: [28.215, 24.261], radius: 1.5}
      - {center: [28.026, 25.749], radius: 1.5}
      - {center: [27.836, 27.237], radius: 1.5}
      - {center: [27.646, 28.725], radius: 1.5}
      - {center: [27.457, 30.213], radius: 1.5}
      - {center: [27.267, 31.701], radius: 1.5}
      - {center: [27.077, 33.189], radius: 1.5}
      - {center: [26.888, 34.677], radius: 1.5}
      - {center: [26.698, 36.165], radius: 1.5}
      - {center: [15.422, 37.628], radius: 2.5, velocity: [0.076, -0.595]}
    oracle: {waypoints: [[8.235, 29.131], [15.5, 39.0], [18.125, 40.125], [27.375, 41.125], [30.0, 40.0], [41.617, 33.386]], planned_length: 40.6383, driven_length: 39.9328, optimal_time: 13.3109, step_limit: 80, oracle_steps: 54, min_clearance: 2.0681, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0327, average_visibility: 6.5786, dispersion: 1.6098, characteristic_dimension: 9.0457, tortuosity: 1.2076, trap_depth: 8.6024, score: 0.4645}
  - name: cup_mover-medium-005
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [12.157, 20.558], heading: 0.616}
    target: {center: [40.239, 32.825], radius: 2.0}
    obstacles:
      - {center: [29.968, 22.797], radius: 1.5}
      - {center: [28.746, 22.263], radius: 1.5}
      - {center: [27.524, 21.729], radius: 1.5}
      - {center: [26.302, 21.196], radius: 1.5}
      - {center: [25.08, 20.662], radius: 1.5}
      - {center: [23.859, 20.128], radius: 1.5}
      - {center: [25.164, 33.794], radius: 1.5}
      - {center: [23.942, 33.26], radius: 1.5}
      - {center: [22.72, 32.726], radius: 1.5}
      - {center: [21.499, 32.192], radius: 1.5}
      - {center: [20.277, 31.659], radius: 1.5}
      - {center: [19.055, 31.125], radius: 1.5}
      - {center: [31.19, 23.331], radius: 1.5}
      - {center: [30.589, 24.705], radius: 1.5}
      - {center: [29.989, 26.08], radius: 1.5}
      - {center: [29.388, 27.454], radius: 1.5}
      - {center: [28.788, 28.829], radius: 1.5}
      - {center: [28.187, 30.204], radius: 1.5}
      - {center: [27.587, 31.578], radius: 1.5}
      - {center: [26.986, 32.953], radius: 1.5}
      - {center: [26.386, 34.327], radius: 1.5}
      - {center: [15.769, 31.152], radius: 2.5, velocity: [0.24, -0.55]}
    oracle: {waypoints: [[12.157, 20.558], [22.75, 15.25], [25.5, 15.375], [34.25, 19.375], [40.125, 29.625], [40.239, 32.825]], planned_length: 39.2386, driven_length: 38.6501, optimal_time: 12.8834, step_limit: 78, oracle_steps: 44, min_clearance: 3.0564, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1234, average_visibility: 6.6743, dispersion: 1.443, characteristic_dimension: 10.1483, tortuosity: 1.2805, trap_depth: 8.212, score: 0.4168}
  - name: cup_mover-medium-006
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [29.316, 9.204], heading: 2.148}
    target: {center: [23.484, 39.025], radius: 2.0}
    obstacles:
      - {center: [31.551, 26.321], radius: 1.5}
      - {center: [31.807, 25.012], radius: 1.5}
      - {center: [32.063, 23.704], radius: 1.5}
      - {center: [32.319, 22.395], radius: 1.5}
      - {center: [32.575, 21.087], radius: 1.5}
      - {center: [32.831, 19.778], radius: 1.5}
      - {center: [19.774, 24.018], radius: 1.5}
      - {center: [20.03, 22.709], radius: 1.5}
      - {center: [20.286, 21.401], radius: 1.5}
      - {center: [20.542, 20.092], radius: 1.5}
      - {center: [20.798, 18.784], radius: 1.5}
      - {center: [21.054, 17.475], radius: 1.5}
      - {center: [31.295, 27.629], radius: 1.5}
      - {center: [29.823, 27.341], radius: 1.5}
      - {center: [28.351, 27.054], radius: 1.5}
      - {center: [26.879, 26.766], radius: 1.5}
      - {center: [25.407, 26.478], radius: 1.5}
      - {center: [23.935, 26.19], radius: 1.5}
      - {center: [22.463, 25.902], radius: 1.5}
      - {center: [20.99, 25.614], radius: 1.5}
      - {center: [19.518, 25.326], radius: 1.5}
      - {center: [34.669, 17.081], radius: 2.5, velocity: [-0.589, -0.115]}
    oracle: {waypoints: [[29.316, 9.204], [37.0, 17.0], [37.75, 18.875], [37.625, 21.25], [35.875, 29.75], [32.5, 32.5], [23.484, 39.025]], planned_length: 39.5052, driven_length: 38.065, optimal_time: 12.6883, step_limit: 77, oracle_steps: 53, min_clearance: 2.0752, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0819, average_visibility: 6.5437, dispersion: 1.8625, characteristic_dimension: 9.0977, tortuosity: 1.3001, trap_depth: 8.6728, score: 0.4781}
  - name: cup_mover-medium-007
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [41.444, 21.156], heading: -3.002}
    target: {center: [11.731, 29.016], radius: 2.0}
    obstacles:
      - {center: [24.996, 32.04], radius: 1.5}
      - {center: [26.285, 31.699], radius: 1.5}
      - {center: [27.574, 31.358], radius: 1.5}
      - {center: [28.863, 31.017], radius: 1.5}
      - {center: [30.152, 30.676], radius: 1.5}
      - {center: [31.441, 30.335], radius: 1.5}
      - {center: [21.927, 20.439], radius: 1.5}
      - {center: [23.216, 20.098], radius: 1.5}
      - {center: [24.505, 19.757], radius: 1.5}
      - {center: [25.794, 19.416], radius: 1.5}
      - {center: [27.083, 19.075], radius: 1.5}
      - {center: [28.372, 18.734], radius: 1.5}
      - {center: [23.707, 32.381], radius: 1.5}
      - {center: [23.324, 30.931], radius: 1.5}
      - {center: [22.94, 29.481], radius: 1.5}
      - {center: [22.557, 28.031], radius: 1.5}
      - {center: [22.173, 26.581], radius: 1.5}
      - {center: [21.789, 25.13], radius: 1.5}
      - {center: [21.406, 23.68], radius: 1.5}
      - {center: [21.022, 22.23], radius: 1.5}
      - {center: [20.638, 20.78], radius: 1.5}
      - {center: [35.137, 32.574], radius: 2.5, velocity: [-0.153, -0.58]}
    oracle: {waypoints: [[41.444, 21.156], [29.625, 13.875], [26.375, 14.125], [18.25, 16.375], [11.625, 24.125], [11.731, 29.016]], planned_length: 40.66, driven_length: 38.9525, optimal_time: 12.9842, step_limit: 78, oracle_steps: 44, min_clearance: 3.1368, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.178, average_visibility: 6.6923, dispersion: 1.4024, characteristic_dimension: 10.1888, tortuosity: 1.3229, trap_depth: 8.5997, score: 0.4175}
  - name: cup_mover-medium-008
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [14.388, 37.706], heading: -1.038}
    target: {center: [32.251, 11.616], radius: 2.0}
    obstacles:
      - {center: [20.407, 19.226], radius: 1.5}
      - {center: [19.654, 20.326], radius: 1.5}
      - {center: [18.901, 21.426], radius: 1.5}
      - {center: [18.148, 22.526], radius: 1.5}
      - {center: [17.394, 23.626], radius: 1.5}
      - {center: [16.641, 24.727], radius: 1.5}
      - {center: [30.309, 26.005], radius: 1.5}
      - {center: [29.556, 27.105], radius: 1.5}
      - {center: [28.803, 28.205], radius: 1.5}
      - {center: [28.049, 29.305], radius: 1.5}
      - {center: [27.296, 30.406], radius: 1.5}
      - {center: [26.543, 31.506], radius: 1.5}
      - {center: [21.161, 18.125], radius: 1.5}
      - {center: [22.398, 18.973], radius: 1.5}
      - {center: [23.636, 19.82], radius: 1.5}
      - {center: [24.874, 20.668], radius: 1.5}
      - {center: [26.112, 21.515], radius: 1.5}
      - {center: [27.349, 22.362], radius: 1.5}
      - {center: [28.587, 23.21], radius: 1.5}
      - {center: [29.825, 24.057], radius: 1.5}
      - {center: [31.062, 24.905], radius: 1.5}
      - {center: [12.416, 25.469], radius: 2.5, velocity: [0.495, 0.339]}
    oracle: {waypoints: [[14.388, 37.706], [11.625, 25.125], [11.75, 23.625], [13.375, 20.625], [18.0, 14.25], [24.125, 11.625], [32.251, 11.616]], planned_length: 40.4637, driven_length: 39.63, optimal_time: 13.21, step_limit: 80, oracle_steps: 53, min_clearance: 2.0783, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9963, average_visibility: 6.5688, dispersion: 1.6564, characteristic_dimension: 8.9986, tortuosity: 1.2797, trap_depth: 8.7003, score: 0.4753}
  - name: cup_mover-medium-009
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 75
    start: {position: [13.756, 13.941], heading: 0.474}
    target: {center: [34.832, 36.583], radius: 2.0}
    obstacles:
      - {center: [30.996, 21.924], radius: 1.5}
      - {center: [30.087, 20.948], radius: 1.5}
      - {center: [29.179, 19.972], radius: 1.5}
      - {center: [28.27, 18.996], radius: 1.5}
      - {center: [27.362, 18.02], radius: 1.5}
      - {center: [26.453, 17.044], radius: 1.5}
      - {center: [22.212, 30.1], radius: 1.5}
      - {center: [21.304, 29.124], radius: 1.5}
      - {center: [20.395, 28.148], radius: 1.5}
      - {center: [19.487, 27.172], radius: 1.5}
      - {center: [18.578, 26.196], radius: 1.5}
      - {center: [17.67, 25.22], radius: 1.5}
      - {center: [31.904, 22.9], radius: 1.5}
      - {center: [30.806, 23.922], radius: 1.5}
      - {center: [29.708, 24.944], radius: 1.5}
      - {center: [28.61, 25.966], radius: 1.5}
      - {center: [27.512, 26.988], radius: 1.5}
      - {center: [26.414, 28.01], radius: 1.5}
      - {center: [25.317, 29.032], radius: 1.5}
      - {center: [24.219, 30.054], radius: 1.5}
      - {center: [23.121, 31.076], radius: 1.5}
      - {center: [14.053, 24.489], radius: 2.5, velocity: [0.439, -0.409]}
    oracle: {waypoints: [[13.756, 13.941], [12.875, 26.75], [13.875, 28.5], [22.375, 36.125], [34.832, 36.583]], planned_length: 38.7391, driven_length: 37.3086, optimal_time: 12.4362, step_limit: 75, oracle_steps: 52, min_clearance: 2.151, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0713, average_visibility: 6.5117, dispersion: 1.7949, characteristic_dimension: 9.1166, tortuosity: 1.2524, trap_depth: 8.7317, score: 0.4726}
  - name: cup_mover-medium-010
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [17.096, 9.964], heading: 1.055}
    target: {center: [19.348, 40.508], radius: 2.0}
    obstacles:
      - {center: [25.134, 26.678], radius: 1.5}
      - {center: [25.036, 25.349], radius: 1.5}
      - {center: [24.937, 24.019], radius: 1.5}
      - {center: [24.839, 22.689], radius: 1.5}
      - {center: [24.741, 21.359], radius: 1.5}
      - {center: [24.643, 20.03], radius: 1.5}
      - {center: [13.166, 27.561], radius: 1.5}
      - {center: [13.068, 26.231], radius: 1.5}
      - {center: [12.97, 24.901], radius: 1.5}
      - {center: [12.872, 23.572], radius: 1.5}
      - {center: [12.774, 22.242], radius: 1.5}
      - {center: [12.676, 20.912], radius: 1.5}
      - {center: [25.232, 28.008], radius: 1.5}
      - {center: [23.736, 28.118], radius: 1.5}
      - {center: [22.24, 28.229], radius: 1.5}
      - {center: [20.744, 28.339], radius: 1.5}
      - {center: [19.248, 28.449], radius: 1.5}
      - {center: [17.752, 28.56], radius: 1.5}
      - {center: [16.256, 28.67], radius: 1.5}
      - {center: [14.76, 28.78], radius: 1.5}
      - {center: [13.264, 28.89], radius: 1.5}
      - {center: [25.17, 16.983], radius: 2.5, velocity: [-0.598, 0.044]}
    oracle: {waypoints: [[17.096, 9.964], [8.125, 18.75], [7.625, 20.875], [8.375, 30.0], [9.5, 32.25], [19.348, 40.508]], planned_length: 39.2633, driven_length: 38.3753, optimal_time: 12.7918, step_limit: 77, oracle_steps: 44, min_clearance: 3.1895, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2304, average_visibility: 6.679, dispersion: 1.5094, characteristic_dimension: 10.2314, tortuosity: 1.282, trap_depth: 8.7814, score: 0.4137}
  - name: cup_mover-medium-011
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [38.254, 14.01], heading: 2.31}
    target: {center: [11.515, 33.546], radius: 2.0}
    obstacles:
      - {center: [27.374, 30.306], radius: 1.5}
      - {center: [28.45, 29.519], radius: 1.5}
      - {center: [29.527, 28.732], radius: 1.5}
      - {center: [30.603, 27.946], radius: 1.5}
      - {center: [31.68, 27.159], radius: 1.5}
      - {center: [32.757, 26.373], radius: 1.5}
      - {center: [20.294, 20.616], radius: 1.5}
      - {center: [21.371, 19.83], radius: 1.5}
      - {center: [22.447, 19.043], radius: 1.5}
      - {center: [23.524, 18.257], radius: 1.5}
      - {center: [24.601, 17.47], radius: 1.5}
      - {center: [25.677, 16.683], radius: 1.5}
      - {center: [26.297, 31.092], radius: 1.5}
      - {center: [25.412, 29.881], radius: 1.5}
      - {center: [24.527, 28.67], radius: 1.5}
      - {center: [23.642, 27.459], radius: 1.5}
      - {center: [22.757, 26.248], radius: 1.5}
      - {center: [21.872, 25.037], radius: 1.5}
      - {center: [20.988, 23.825], radius: 1.5}
      - {center: [20.103, 22.614], radius: 1.5}
      - {center: [19.218, 21.403], radius: 1.5}
      - {center: [36.825, 26.856], radius: 2.5, velocity: [-0.354, -0.484]}
    oracle: {waypoints: [[38.254, 14.01], [25.375, 11.625], [23.5, 12.125], [15.125, 18.5], [11.625, 30.625], [11.515, 33.546]], planned_length: 41.1069, driven_length: 39.9487, optimal_time: 13.3162, step_limit: 80, oracle_steps: 45, min_clearance: 3.0015, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.238, average_visibility: 6.6953, dispersion: 1.3976, characteristic_dimension: 10.2587, tortuosity: 1.2413, trap_depth: 8.5022, score: 0.4061}
  - name: cup_mover-medium-012
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [34.489, 37.748], heading: -2.428}
    target: {center: [17.111, 11.812], radius: 2.0}
    obstacles:
      - {center: [20.535, 26.213], radius: 1.5}
      - {center: [21.277, 27.32], radius: 1.5}
      - {center: [22.019, 28.428], radius: 1.5}
      - {center: [22.761, 29.536], radius: 1.5}
      - {center: [23.504, 30.643], radius: 1.5}
      - {center: [24.246, 31.751], radius: 1.5}
      - {center: [30.504, 19.533], radius: 1.5}
      - {center: [31.246, 20.641], radius: 1.5}
      - {center: [31.988, 21.748], radius: 1.5}
      - {center: [32.73, 22.856], radius: 1.5}
      - {center: [33.473, 23.964], radius: 1.5}
      - {center: [34.215, 25.071], radius: 1.5}
      - {center: [19.793, 25.105], radius: 1.5}
      - {center: [21.039, 24.27], radius: 1.5}
      - {center: [22.285, 23.435], radius: 1.5}
      - {center: [23.531, 22.6], radius: 1.5}
      - {center: [24.777, 21.765], radius: 1.5}
      - {center: [26.023, 20.93], radius: 1.5}
      - {center: [27.269, 20.095], radius: 1.5}
      - {center: [28.516, 19.26], radius: 1.5}
      - {center: [29.762, 18.425], radius: 1.5}
      - {center: [22.492, 36.537], radius: 2.5, velocity: [0.498, -0.334]}
    oracle: {waypoints: [[34.489, 37.748], [22.25, 36.375], [20.375, 35.0], [15.125, 27.0], [14.875, 24.125], [17.111, 11.812]], planned_length: 39.61, driven_length: 38.1512, optimal_time: 12.7171, step_limit: 77, oracle_steps: 59, min_clearance: 2.0976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0532, average_visibility: 6.5657, dispersion: 1.675, characteristic_dimension: 9.0537, tortuosity: 1.2687, trap_depth: 8.7434, score: 0.4721}
  - name: cup_mover-medium-013
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [25.4, 6.343], heading: 1.891}
    target: {center: [23.549, 39.375], radius: 2.0}
    obstacles:
      - {center: [30.286, 26.703], radius: 1.5}
      - {center: [30.36, 25.372], radius: 1.5}
      - {center: [30.435, 24.04], radius: 1.5}
      - {center: [30.509, 22.709], radius: 1.5}
      - {center: [30.584, 21.378], radius: 1.5}
      - {center: [30.659, 20.047], radius: 1.5}
      - {center: [18.304, 26.031], radius: 1.5}
      - {center: [18.379, 24.7], radius: 1.5}
      - {center: [18.454, 23.369], radius: 1.5}
      - {center: [18.528, 22.038], radius: 1.5}
      - {center: [18.603, 20.706], radius: 1.5}
      - {center: [18.677, 19.375], radius: 1.5}
      - {center: [30.211, 28.034], radius: 1.5}
      - {center: [28.713, 27.95], radius: 1.5}
      - {center: [27.216, 27.866], radius: 1.5}
      - {center: [25.718, 27.782], radius: 1.5}
      - {center: [24.22, 27.698], radius: 1.5}
      - {center: [22.723, 27.614], radius: 1.5}
      - {center: [21.225, 27.53], radius: 1.5}
      - {center: [19.727, 27.447], radius: 1.5}
      - {center: [18.23, 27.363], radius: 1.5}
      - {center: [15.374, 16.185], radius: 2.5, velocity: [0.599, 0.034]}
    oracle: {waypoints: [[25.4, 6.343], [14.5, 16.625], [13.75, 18.5], [13.375, 28.625], [14.75, 31.0], [23.549, 39.375]], planned_length: 42.0276, driven_length: 41.3763, optimal_time: 13.7921, step_limit: 83, oracle_steps: 54, min_clearance: 2.0698, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0156, average_visibility: 6.5663, dispersion: 1.6588, characteristic_dimension: 9.0617, tortuosity: 1.2703, trap_depth: 9.0005, score: 0.4729}
  - name: cup_mover-medium-014
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [13.14, 36.922], heading: -0.329}
    target: {center: [35.713, 14.851], radius: 2.0}
    obstacles:
      - {center: [21.011, 21.408], radius: 1.5}
      - {center: [20.058, 22.34], radius: 1.5}
      - {center: [19.105, 23.272], radius: 1.5}
      - {center: [18.151, 24.204], radius: 1.5}
      - {center: [17.198, 25.137], radius: 1.5}
      - {center: [16.245, 26.069], radius: 1.5}
      - {center: [29.401, 29.988], radius: 1.5}
      - {center: [28.447, 30.92], radius: 1.5}
      - {center: [27.494, 31.852], radius: 1.5}
      - {center: [26.541, 32.785], radius: 1.5}
      - {center: [25.587, 33.717], radius: 1.5}
      - {center: [24.634, 34.649], radius: 1.5}
      - {center: [21.965, 20.476], radius: 1.5}
      - {center: [23.013, 21.548], radius: 1.5}
      - {center: [24.062, 22.621], radius: 1.5}
      - {center: [25.111, 23.693], radius: 1.5}
      - {center: [26.159, 24.766], radius: 1.5}
      - {center: [27.208, 25.838], radius: 1.5}
      - {center: [28.257, 26.911], radius: 1.5}
      - {center: [29.305, 27.983], radius: 1.5}
      - {center: [30.354, 29.056], radius: 1.5}
      - {center: [23.942, 38.232], radius: 2.5, velocity: [-0.419, -0.429]}
    oracle: {waypoints: [[13.14, 36.922], [11.375, 24.875], [12.5, 22.75], [21.875, 14.875], [35.713, 14.851]], planned_length: 40.6617, driven_length: 39.2164, optimal_time: 13.0721, step_limit: 79, oracle_steps: 46, min_clearance: 2.569, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8475, average_visibility: 6.6718, dispersion: 1.4756, characteristic_dimension: 9.8602, tortuosity: 1.288, trap_depth: 8.9409, score: 0.431}
  - name: cup_mover-medium-015
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [31.569, 38.73], heading: -2.421}
    target: {center: [15.31, 10.549], radius: 2.0}
    obstacles:
      - {center: [18.717, 25.984], radius: 1.5}
      - {center: [19.384, 27.139], radius: 1.5}
      - {center: [20.05, 28.294], radius: 1.5}
      - {center: [20.716, 29.449], radius: 1.5}
      - {center: [21.383, 30.604], radius: 1.5}
      - {center: [22.049, 31.759], radius: 1.5}
      - {center: [29.111, 19.988], radius: 1.5}
      - {center: [29.778, 21.142], radius: 1.5}
      - {center: [30.444, 22.297], radius: 1.5}
      - {center: [31.11, 23.452], radius: 1.5}
      - {center: [31.777, 24.607], radius: 1.5}
      - {center: [32.443, 25.762], radius: 1.5}
      - {center: [18.051, 24.83], radius: 1.5}
      - {center: [19.35, 24.08], radius: 1.5}
      - {center: [20.649, 23.33], radius: 1.5}
      - {center: [21.949, 22.581], radius: 1.5}
      - {center: [23.248, 21.831], radius: 1.5}
      - {center: [24.547, 21.081], radius: 1.5}
      - {center: [25.847, 20.332], radius: 1.5}
      - {center: [27.146, 19.582], radius: 1.5}
      - {center: [28.445, 18.833], radius: 1.5}
      - {center: [35.951, 27.202], radius: 2.5, velocity: [-0.52, 0.3]}
    oracle: {waypoints: [[31.569, 38.73], [19.75, 36.25], [18.0, 34.75], [13.25, 26.25], [13.125, 23.875], [15.31, 10.549]], planned_length: 40.0007, driven_length: 38.7185, optimal_time: 12.9062, step_limit: 78, oracle_steps: 42, min_clearance: 3.091, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3678, average_visibility: 6.6935, dispersion: 1.4444, characteristic_dimension: 10.3784, tortuosity: 1.2295, trap_depth: 8.7182, score: 0.4001}
  - name: cup_mover-medium-016
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [43.874, 31.249], heading: 2.944}
    target: {center: [13.449, 33.455], radius: 2.0}
    obstacles:
      - {center: [28.109, 38.588], radius: 1.5}
      - {center: [29.439, 38.491], radius: 1.5}
      - {center: [30.769, 38.395], radius: 1.5}
      - {center: [32.098, 38.298], radius: 1.5}
      - {center: [33.428, 38.202], radius: 1.5}
      - {center: [34.758, 38.106], radius: 1.5}
      - {center: [27.241, 26.619], radius: 1.5}
      - {center: [28.571, 26.523], radius: 1.5}
      - {center: [29.901, 26.426], radius: 1.5}
      - {center: [31.231, 26.33], radius: 1.5}
      - {center: [32.561, 26.233], radius: 1.5}
      - {center: [33.891, 26.137], radius: 1.5}
      - {center: [26.779, 38.684], radius: 1.5}
      - {center: [26.671, 37.188], radius: 1.5}
      - {center: [26.562, 35.692], radius: 1.5}
      - {center: [26.454, 34.196], radius: 1.5}
      - {center: [26.345, 32.7], radius: 1.5}
      - {center: [26.237, 31.204], radius: 1.5}
      - {center: [26.128, 29.708], radius: 1.5}
      - {center: [26.02, 28.211], radius: 1.5}
      - {center: [25.912, 26.715], radius: 1.5}
      - {center: [36.797, 24.743], radius: 2.5, velocity: [0.043, 0.598]}
    oracle: {waypoints: [[43.874, 31.249], [36.75, 22.0], [35.0, 21.25], [30.5, 21.375], [24.625, 21.875], [22.25, 23.25], [13.449, 33.455]], planned_length: 40.1967, driven_length: 39.1115, optimal_time: 13.0372, step_limit: 79, oracle_steps: 55, min_clearance: 2.0442, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.008, average_visibility: 6.5544, dispersion: 1.963, characteristic_dimension: 9.0268, tortuosity: 1.3177, trap_depth: 8.9368, score: 0.485}
  - name: cup_mover-medium-017
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [10.85, 19.534], heading: -0.153}
    target: {center: [40.855, 30.584], radius: 2.0}
    obstacles:
      - {center: [29.313, 20.954], radius: 1.5}
      - {center: [28.062, 20.493], radius: 1.5}
      - {center: [26.811, 20.032], radius: 1.5}
      - {center: [25.56, 19.571], radius: 1.5}
      - {center: [24.309, 19.111], radius: 1.5}
      - {center: [23.057, 18.65], radius: 1.5}
      - {center: [25.167, 32.214], radius: 1.5}
      - {center: [23.916, 31.754], radius: 1.5}
      - {center: [22.664, 31.293], radius: 1.5}
      - {center: [21.413, 30.832], radius: 1.5}
      - {center: [20.162, 30.371], radius: 1.5}
      - {center: [18.911, 29.911], radius: 1.5}
      - {center: [30.565, 21.414], radius: 1.5}
      - {center: [30.046, 22.822], radius: 1.5}
      - {center: [29.528, 24.23], radius: 1.5}
      - {center: [29.01, 25.637], radius: 1.5}
      - {center: [28.491, 27.045], radius: 1.5}
      - {center: [27.973, 28.452], radius: 1.5}
      - {center: [27.455, 29.86], radius: 1.5}
      - {center: [26.936, 31.268], radius: 1.5}
      - {center: [26.418, 32.675], radius: 1.5}
      - {center: [15.944, 29.286], radius: 2.5, velocity: [0.207, -0.563]}
    oracle: {waypoints: [[10.85, 19.534], [22.0, 13.75], [24.625, 13.875], [33.75, 17.5], [40.875, 28.875], [40.855, 30.584]], planned_length: 40.1389, driven_length: 38.6451, optimal_time: 12.8817, step_limit: 78, oracle_steps: 42, min_clearance: 3.0054, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2771, average_visibility: 6.6866, dispersion: 1.3951, characteristic_dimension: 10.3175, tortuosity: 1.2553, trap_depth: 8.2329, score: 0.4057}
  - name: cup_mover-medium-018
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [33.62, 39.168], heading: -2.437}
    target: {center: [17.254, 10.536], radius: 2.0}
    obstacles:
      - {center: [19.726, 27.285], radius: 1.5}
      - {center: [20.387, 28.443], radius: 1.5}
      - {center: [21.049, 29.601], radius: 1.5}
      - {center: [21.71, 30.758], radius: 1.5}
      - {center: [22.372, 31.916], radius: 1.5}
      - {center: [23.034, 33.073], radius: 1.5}
      - {center: [30.144, 21.331], radius: 1.5}
      - {center: [30.805, 22.488], radius: 1.5}
      - {center: [31.467, 23.646], radius: 1.5}
      - {center: [32.129, 24.803], radius: 1.5}
      - {center: [32.79, 25.961], radius: 1.5}
      - {center: [33.452, 27.118], radius: 1.5}
      - {center: [19.064, 26.128], radius: 1.5}
      - {center: [20.366, 25.383], radius: 1.5}
      - {center: [21.668, 24.639], radius: 1.5}
      - {center: [22.971, 23.895], radius: 1.5}
      - {center: [24.273, 23.15], radius: 1.5}
      - {center: [25.575, 22.406], radius: 1.5}
      - {center: [26.877, 21.662], radius: 1.5}
      - {center: [28.18, 20.917], radius: 1.5}
      - {center: [29.482, 20.173], radius: 1.5}
      - {center: [35.853, 29.202], radius: 2.5, velocity: [-0.521, 0.298]}
    oracle: {waypoints: [[33.62, 39.168], [21.25, 37.75], [19.375, 36.5], [16.875, 32.375], [14.125, 27.0], [17.254, 10.536]], planned_length: 42.3243, driven_length: 40.8764, optimal_time: 13.6255, step_limit: 82, oracle_steps: 45, min_clearance: 3.1258, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1895, average_visibility: 6.6943, dispersion: 1.4152, characteristic_dimension: 10.2497, tortuosity: 1.2834, trap_depth: 8.6381, score: 0.4125}
  - name: cup_mover-medium-019
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [35.419, 37.972], heading: -2.441}
    target: {center: [16.04, 12.011], radius: 2.0}
    obstacles:
      - {center: [18.523, 27.474], radius: 1.5}
      - {center: [19.32, 28.543], radius: 1.5}
      - {center: [20.118, 29.611], radius: 1.5}
      - {center: [20.915, 30.68], radius: 1.5}
      - {center: [21.713, 31.748], radius: 1.5}
      - {center: [22.511, 32.817], radius: 1.5}
      - {center: [28.139, 20.296], radius: 1.5}
      - {center: [28.937, 21.365], radius: 1.5}
      - {center: [29.734, 22.433], radius: 1.5}
      - {center: [30.532, 23.502], radius: 1.5}
      - {center: [31.329, 24.57], radius: 1.5}
      - {center: [32.127, 25.639], radius: 1.5}
      - {center: [17.725, 26.406], radius: 1.5}
      - {center: [18.927, 25.509], radius: 1.5}
      - {center: [20.129, 24.611], radius: 1.5}
      - {center: [21.331, 23.714], radius: 1.5}
      - {center: [22.533, 22.817], radius: 1.5}
      - {center: [23.735, 21.92], radius: 1.5}
      - {center: [24.937, 21.022], radius: 1.5}
      - {center: [26.139, 20.125], radius: 1.5}
      - {center: [27.341, 19.228], radius: 1.5}
      - {center: [37.682, 25.235], radius: 2.5, velocity: [-0.481, 0.359]}
    oracle: {waypoints: [[35.419, 37.972], [37.125, 25.375], [36.375, 23.0], [29.875, 14.875], [16.04, 12.011]], planned_length: 39.736, driven_length: 38.9725, optimal_time: 12.9908, step_limit: 78, oracle_steps: 58, min_clearance: 2.0724, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0285, average_visibility: 6.5496, dispersion: 1.6375, characteristic_dimension: 9.0288, tortuosity: 1.2266, trap_depth: 8.6541, score: 0.4683}
  - name: cup_mover-medium-020
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [32.988, 11.517], heading: 2.042}
    target: {center: [15.167, 38.999], radius: 2.0}
    obstacles:
      - {center: [26.603, 30.31], radius: 1.5}
      - {center: [27.329, 29.191], radius: 1.5}
      - {center: [28.054, 28.072], radius: 1.5}
      - {center: [28.78, 26.954], radius: 1.5}
      - {center: [29.505, 25.835], radius: 1.5}
      - {center: [30.231, 24.716], radius: 1.5}
      - {center: [16.535, 23.781], radius: 1.5}
      - {center: [17.261, 22.662], radius: 1.5}
      - {center: [17.986, 21.543], radius: 1.5}
      - {center: [18.711, 20.425], radius: 1.5}
      - {center: [19.437, 19.306], radius: 1.5}
      - {center: [20.162, 18.187], radius: 1.5}
      - {center: [25.878, 31.429], radius: 1.5}
      - {center: [24.619, 30.612], radius: 1.5}
      - {center: [23.361, 29.796], radius: 1.5}
      - {center: [22.102, 28.98], radius: 1.5}
      - {center: [20.844, 28.164], radius: 1.5}
      - {center: [19.585, 27.348], radius: 1.5}
      - {center: [18.327, 26.532], radius: 1.5}
      - {center: [17.068, 25.716], radius: 1.5}
      - {center: [15.81, 24.9], radius: 1.5}
      - {center: [20.507, 14.835], radius: 2.5, velocity: [0.503, 0.326]}
    oracle: {waypoints: [[32.988, 11.517], [35.125, 25.75], [30.5, 33.5], [29.625, 34.75], [23.625, 38.875], [15.167, 38.999]], planned_length: 40.6836, driven_length: 39.8139, optimal_time: 13.2713, step_limit: 80, oracle_steps: 44, min_clearance: 2.9865, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.187, average_visibility: 6.7058, dispersion: 1.378, characteristic_dimension: 10.2257, tortuosity: 1.2421, trap_depth: 8.4692, score: 0.4076}
  - name: cup_mover-medium-021
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 76
    start: {position: [14.835, 13.375], heading: 0.623}
    target: {center: [33.397, 38.434], radius: 2.0}
    obstacles:
      - {center: [29.389, 24.833], radius: 1.5}
      - {center: [28.596, 23.762], radius: 1.5}
      - {center: [27.802, 22.69], radius: 1.5}
      - {center: [27.008, 21.619], radius: 1.5}
      - {center: [26.215, 20.548], radius: 1.5}
      - {center: [25.421, 19.476], radius: 1.5}
      - {center: [19.747, 31.976], radius: 1.5}
      - {center: [18.953, 30.904], radius: 1.5}
      - {center: [18.159, 29.833], radius: 1.5}
      - {center: [17.366, 28.762], radius: 1.5}
      - {center: [16.572, 27.69], radius: 1.5}
      - {center: [15.778, 26.619], radius: 1.5}
      - {center: [30.183, 25.905], radius: 1.5}
      - {center: [28.978, 26.797], radius: 1.5}
      - {center: [27.772, 27.69], radius: 1.5}
      - {center: [26.567, 28.583], radius: 1.5}
      - {center: [25.362, 29.476], radius: 1.5}
      - {center: [24.156, 30.369], radius: 1.5}
      - {center: [22.951, 31.262], radius: 1.5}
      - {center: [21.746, 32.154], radius: 1.5}
      - {center: [20.54, 33.047], radius: 1.5}
      - {center: [25.598, 15.612], radius: 2.5, velocity: [-0.482, 0.357]}
    oracle: {waypoints: [[14.835, 13.375], [27.5, 14.875], [30.125, 17.375], [34.875, 24.125], [35.125, 26.75], [33.397, 38.434]], planned_length: 39.0803, driven_length: 37.6872, optimal_time: 12.5624, step_limit: 76, oracle_steps: 51, min_clearance: 2.1014, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0656, average_visibility: 6.5482, dispersion: 1.7215, characteristic_dimension: 9.0873, tortuosity: 1.2532, trap_depth: 8.7007, score: 0.4709}
  - name: cup_mover-medium-022
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [22.157, 38.605], heading: -2.054}
    target: {center: [16.6, 8.473], radius: 2.0}
    obstacles:
      - {center: [12.76, 21.755], radius: 1.5}
      - {center: [13.002, 23.066], radius: 1.5}
      - {center: [13.244, 24.377], radius: 1.5}
      - {center: [13.486, 25.688], radius: 1.5}
      - {center: [13.727, 27.0], radius: 1.5}
      - {center: [13.969, 28.311], radius: 1.5}
      - {center: [24.561, 19.579], radius: 1.5}
      - {center: [24.803, 20.89], radius: 1.5}
      - {center: [25.045, 22.201], radius: 1.5}
      - {center: [25.287, 23.512], radius: 1.5}
      - {center: [25.528, 24.823], radius: 1.5}
      - {center: [25.77, 26.135], radius: 1.5}
      - {center: [12.518, 20.443], radius: 1.5}
      - {center: [13.994, 20.171], radius: 1.5}
      - {center: [15.469, 19.899], radius: 1.5}
      - {center: [16.944, 19.627], radius: 1.5}
      - {center: [18.419, 19.355], radius: 1.5}
      - {center: [19.894, 19.083], radius: 1.5}
      - {center: [21.369, 18.811], radius: 1.5}
      - {center: [22.844, 18.539], radius: 1.5}
      - {center: [24.319, 18.267], radius: 1.5}
      - {center: [14.545, 31.255], radius: 2.5, velocity: [0.59, -0.109]}
    oracle: {waypoints: [[22.157, 38.605], [30.375, 28.125], [30.75, 25.625], [29.0, 16.5], [28.0, 14.875], [19.125, 8.375], [16.6, 8.473]], planned_length: 40.5728, driven_length: 39.5548, optimal_time: 13.1849, step_limit: 80, oracle_steps: 46, min_clearance: 3.1186, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.35, average_visibility: 6.6902, dispersion: 1.5854, characteristic_dimension: 10.3774, tortuosity: 1.3242, trap_depth: 8.6705, score: 0.4134}
  - name: cup_mover-medium-023
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [10.171, 21.645], heading: 0.928}
    target: {center: [39.256, 34.231], radius: 2.0}
    obstacles:
      - {center: [29.309, 23.503], radius: 1.5}
      - {center: [28.085, 22.974], radius: 1.5}
      - {center: [26.861, 22.444], radius: 1.5}
      - {center: [25.638, 21.915], radius: 1.5}
      - {center: [24.414, 21.385], radius: 1.5}
      - {center: [23.19, 20.856], radius: 1.5}
      - {center: [24.543, 34.517], radius: 1.5}
      - {center: [23.319, 33.987], radius: 1.5}
      - {center: [22.096, 33.458], radius: 1.5}
      - {center: [20.872, 32.928], radius: 1.5}
      - {center: [19.648, 32.399], radius: 1.5}
      - {center: [18.425, 31.869], radius: 1.5}
      - {center: [30.532, 24.033], radius: 1.5}
      - {center: [29.937, 25.409], radius: 1.5}
      - {center: [29.341, 26.786], radius: 1.5}
      - {center: [28.745, 28.163], radius: 1.5}
      - {center: [28.15, 29.539], radius: 1.5}
      - {center: [27.554, 30.916], radius: 1.5}
      - {center: [26.958, 32.293], radius: 1.5}
      - {center: [26.363, 33.669], radius: 1.5}
      - {center: [25.767, 35.046], radius: 1.5}
      - {center: [20.58, 19.333], radius: 2.5, velocity: [-0.238, 0.551]}
    oracle: {waypoints: [[10.171, 21.645], [22.75, 15.875], [25.5, 16.375], [33.5, 20.0], [39.375, 28.125], [39.256, 34.231]], planned_length: 41.551, driven_length: 40.5504, optimal_time: 13.5168, step_limit: 82, oracle_steps: 49, min_clearance: 2.3834, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1784, average_visibility: 6.5813, dispersion: 1.6905, characteristic_dimension: 9.2267, tortuosity: 1.3111, trap_depth: 8.7132, score: 0.4698}
  - name: cup_mover-medium-024
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [35.907, 36.413], heading: -2.643}
    target: {center: [12.777, 13.722], radius: 2.0}
    obstacles:
      - {center: [19.721, 27.151], radius: 1.5}
      - {center: [20.673, 28.084], radius: 1.5}
      - {center: [21.625, 29.018], radius: 1.5}
      - {center: [22.576, 29.952], radius: 1.5}
      - {center: [23.528, 30.886], radius: 1.5}
      - {center: [24.48, 31.819], radius: 1.5}
      - {center: [28.125, 18.585], radius: 1.5}
      - {center: [29.077, 19.518], radius: 1.5}
      - {center: [30.028, 20.452], radius: 1.5}
      - {center: [30.98, 21.386], radius: 1.5}
      - {center: [31.932, 22.32], radius: 1.5}
      - {center: [32.884, 23.253], radius: 1.5}
      - {center: [18.769, 26.217], radius: 1.5}
      - {center: [19.82, 25.146], radius: 1.5}
      - {center: [20.87, 24.075], radius: 1.5}
      - {center: [21.921, 23.005], radius: 1.5}
      - {center: [22.971, 21.934], radius: 1.5}
      - {center: [24.022, 20.863], radius: 1.5}
      - {center: [25.072, 19.792], radius: 1.5}
      - {center: [26.122, 18.722], radius: 1.5}
      - {center: [27.173, 17.651], radius: 1.5}
      - {center: [24.822, 35.755], radius: 2.5, velocity: [0.42, -0.428]}
    oracle: {waypoints: [[35.907, 36.413], [23.0, 36.625], [21.375, 35.75], [12.875, 26.125], [12.777, 13.722]], planned_length: 39.9987, driven_length: 38.8664, optimal_time: 12.9555, step_limit: 78, oracle_steps: 53, min_clearance: 2.0692, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0185, average_visibility: 6.5492, dispersion: 1.6522, characteristic_dimension: 9.0704, tortuosity: 1.2345, trap_depth: 8.6401, score: 0.4691}
  - name: cup_mover-medium-025
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [34.054, 11.073], heading: 2.17}
    target: {center: [19.798, 39.409], radius: 2.0}
    obstacles:
      - {center: [31.545, 31.126], radius: 1.5}
      - {center: [32.145, 29.935], radius: 1.5}
      - {center: [32.744, 28.744], radius: 1.5}
      - {center: [33.343, 27.553], radius: 1.5}
      - {center: [33.943, 26.362], radius: 1.5}
      - {center: [34.542, 25.171], radius: 1.5}
      - {center: [20.826, 25.732], radius: 1.5}
      - {center: [21.425, 24.541], radius: 1.5}
      - {center: [22.024, 23.35], radius: 1.5}
      - {center: [22.624, 22.159], radius: 1.5}
      - {center: [23.223, 20.968], radius: 1.5}
      - {center: [23.822, 19.777], radius: 1.5}
      - {center: [30.946, 32.317], radius: 1.5}
      - {center: [29.606, 31.643], radius: 1.5}
      - {center: [28.266, 30.969], radius: 1.5}
      - {center: [26.926, 30.294], radius: 1.5}
      - {center: [25.586, 29.62], radius: 1.5}
      - {center: [24.246, 28.946], radius: 1.5}
      - {center: [22.906, 28.272], radius: 1.5}
      - {center: [21.567, 27.598], radius: 1.5}
      - {center: [20.227, 26.924], radius: 1.5}
      - {center: [23.779, 16.397], radius: 2.5, velocity: [0.536, 0.27]}
    oracle: {waypoints: [[34.054, 11.073], [21.0, 15.625], [19.25, 17.75], [15.25, 26.125], [15.625, 29.0], [19.798, 39.409]], planned_length: 39.9726, driven_length: 38.7394, optimal_time: 12.9131, step_limit: 78, oracle_steps: 46, min_clearance: 2.0527, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9552, average_visibility: 6.5394, dispersion: 1.7019, characteristic_dimension: 8.9763, tortuosity: 1.2602, trap_depth: 8.7151, score: 0.4765}
  - name: cup_mover-medium-026
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [40.673, 32.677], heading: -2.754}
    target: {center: [8.72, 33.373], radius: 2.0}
    obstacles:
      - {center: [21.831, 37.926], radius: 1.5}
      - {center: [23.164, 37.897], radius: 1.5}
      - {center: [24.497, 37.868], radius: 1.5}
      - {center: [25.83, 37.839], radius: 1.5}
      - {center: [27.163, 37.81], radius: 1.5}
      - {center: [28.496, 37.781], radius: 1.5}
      - {center: [21.57, 25.929], radius: 1.5}
      - {center: [22.903, 25.9], radius: 1.5}
      - {center: [24.236, 25.871], radius: 1.5}
      - {center: [25.569, 25.842], radius: 1.5}
      - {center: [26.902, 25.813], radius: 1.5}
      - {center: [28.235, 25.784], radius: 1.5}
      - {center: [20.498, 37.955], radius: 1.5}
      - {center: [20.466, 36.456], radius: 1.5}
      - {center: [20.433, 34.956], radius: 1.5}
      - {center: [20.4, 33.456], radius: 1.5}
      - {center: [20.368, 31.957], radius: 1.5}
      - {center: [20.335, 30.457], radius: 1.5}
      - {center: [20.303, 28.957], radius: 1.5}
      - {center: [20.27, 27.458], radius: 1.5}
      - {center: [20.237, 25.958], radius: 1.5}
      - {center: [31.229, 25.465], radius: 2.5, velocity: [0.013, 0.6]}
    oracle: {waypoints: [[40.673, 32.677], [31.0, 42.125], [28.625, 42.875], [19.5, 42.875], [17.375, 41.875], [8.72, 33.373]], planned_length: 39.618, driven_length: 38.2757, optimal_time: 12.7586, step_limit: 77, oracle_steps: 43, min_clearance: 3.09, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3577, average_visibility: 6.6871, dispersion: 1.4625, characteristic_dimension: 10.3577, tortuosity: 1.2396, trap_depth: 8.5398, score: 0.4024}
  - name: cup_mover-medium-027
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [31.925, 9.636], heading: 1.783}
    target: {center: [21.366, 38.082], radius: 2.0}
    obstacles:
      - {center: [32.03, 28.439], radius: 1.5}
      - {center: [32.494, 27.189], radius: 1.5}
      - {center: [32.958, 25.939], radius: 1.5}
      - {center: [33.422, 24.689], radius: 1.5}
      - {center: [33.886, 23.439], radius: 1.5}
      - {center: [34.35, 22.189], radius: 1.5}
      - {center: [20.78, 24.263], radius: 1.5}
      - {center: [21.244, 23.013], radius: 1.5}
      - {center: [21.708, 21.763], radius: 1.5}
      - {center: [22.172, 20.513], radius: 1.5}
      - {center: [22.636, 19.263], radius: 1.5}
      - {center: [23.1, 18.013], radius: 1.5}
      - {center: [31.566, 29.689], radius: 1.5}
      - {center: [30.16, 29.167], radius: 1.5}
      - {center: [28.754, 28.645], radius: 1.5}
      - {center: [27.347, 28.123], radius: 1.5}
      - {center: [25.941, 27.601], radius: 1.5}
      - {center: [24.535, 27.079], radius: 1.5}
      - {center: [23.129, 26.557], radius: 1.5}
      - {center: [21.722, 26.035], radius: 1.5}
      - {center: [20.316, 25.513], radius: 1.5}
      - {center: [35.066, 19.255], radius: 2.5, velocity: [-0.563, -0.209]}
    oracle: {waypoints: [[31.925, 9.636], [20.25, 13.875], [18.375, 16.375], [15.25, 25.375], [15.875, 27.875], [21.366, 38.082]], planned_length: 39.24, driven_length: 38.196, optimal_time: 12.732, step_limit: 77, oracle_steps: 43, min_clearance: 3.0284, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2629, average_visibility: 6.6681, dispersion: 1.7722, characteristic_dimension: 10.2971, tortuosity: 1.2932, trap_depth: 8.7662, score: 0.4186}
  - name: cup_mover-medium-028
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 78
    start: {position: [40.841, 19.169], heading: -2.717}
    target: {center: [9.208, 17.674], radius: 2.0}
    obstacles:
      - {center: [21.669, 23.876], radius: 1.5}
      - {center: [23.001, 23.939], radius: 1.5}
      - {center: [24.333, 24.002], radius: 1.5}
      - {center: [25.664, 24.065], radius: 1.5}
      - {center: [26.996, 24.128], radius: 1.5}
      - {center: [28.328, 24.19], radius: 1.5}
      - {center: [22.235, 11.889], radius: 1.5}
      - {center: [23.567, 11.952], radius: 1.5}
      - {center: [24.899, 12.015], radius: 1.5}
      - {center: [26.231, 12.078], radius: 1.5}
      - {center: [27.563, 12.141], radius: 1.5}
      - {center: [28.894, 12.204], radius: 1.5}
      - {center: [20.337, 23.813], radius: 1.5}
      - {center: [20.408, 22.315], radius: 1.5}
      - {center: [20.479, 20.816], radius: 1.5}
      - {center: [20.549, 19.318], radius: 1.5}
      - {center: [20.62, 17.82], radius: 1.5}
      - {center: [20.691, 16.321], radius: 1.5}
      - {center: [20.762, 14.823], radius: 1.5}
      - {center: [20.833, 13.325], radius: 1.5}
      - {center: [20.903, 11.826], radius: 1.5}
      - {center: [31.196, 27.058], radius: 2.5, velocity: [0.028, -0.599]}
    oracle: {waypoints: [[40.841, 19.169], [30.125, 28.875], [26.75, 29.125], [19.375, 28.75], [17.25, 27.75], [9.208, 17.674]], planned_length: 40.4673, driven_length: 38.9957, optimal_time: 12.9986, step_limit: 78, oracle_steps: 52, min_clearance: 2.0528, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0007, average_visibility: 6.5481, dispersion: 1.7055, characteristic_dimension: 9.0169, tortuosity: 1.2778, trap_depth: 8.9687, score: 0.4762}
  - name: cup_mover-medium-029
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [40.548, 18.692], heading: 3.011}
    target: {center: [9.058, 30.214], radius: 2.0}
    obstacles:
      - {center: [24.261, 32.47], radius: 1.5}
      - {center: [25.514, 32.012], radius: 1.5}
      - {center: [26.766, 31.554], radius: 1.5}
      - {center: [28.018, 31.096], radius: 1.5}
      - {center: [29.27, 30.638], radius: 1.5}
      - {center: [30.522, 30.18], radius: 1.5}
      - {center: [20.138, 21.201], radius: 1.5}
      - {center: [21.39, 20.743], radius: 1.5}
      - {center: [22.642, 20.285], radius: 1.5}
      - {center: [23.894, 19.827], radius: 1.5}
      - {center: [25.147, 19.368], radius: 1.5}
      - {center: [26.399, 18.91], radius: 1.5}
      - {center: [23.009, 32.929], radius: 1.5}
      - {center: [22.494, 31.52], radius: 1.5}
      - {center: [21.978, 30.111], radius: 1.5}
      - {center: [21.463, 28.703], radius: 1.5}
      - {center: [20.948, 27.294], radius: 1.5}
      - {center: [20.432, 25.885], radius: 1.5}
      - {center: [19.917, 24.477], radius: 1.5}
      - {center: [19.401, 23.068], radius: 1.5}
      - {center: [18.886, 21.659], radius: 1.5}
      - {center: [27.66, 13.626], radius: 2.5, velocity: [0.206, 0.563]}
    oracle: {waypoints: [[40.548, 18.692], [26.875, 13.875], [24.875, 14.125], [16.25, 17.375], [9.125, 26.875], [9.058, 30.214]], planned_length: 40.9439, driven_length: 39.9976, optimal_time: 13.3325, step_limit: 80, oracle_steps: 56, min_clearance: 2.0718, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9969, average_visibility: 6.5805, dispersion: 1.503, characteristic_dimension: 9.0665, tortuosity: 1.2211, trap_depth: 8.1749, score: 0.4645}
  - name: cup_mover-medium-030
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [8.841, 17.082], heading: 0.516}
    target: {center: [39.929, 27.517], radius: 2.0}
    obstacles:
      - {center: [29.189, 17.367], radius: 1.5}
      - {center: [27.925, 16.943], radius: 1.5}
      - {center: [26.661, 16.518], radius: 1.5}
      - {center: [25.397, 16.094], radius: 1.5}
      - {center: [24.133, 15.67], radius: 1.5}
      - {center: [22.869, 15.246], radius: 1.5}
      - {center: [25.371, 28.743], radius: 1.5}
      - {center: [24.107, 28.319], radius: 1.5}
      - {center: [22.842, 27.895], radius: 1.5}
      - {center: [21.578, 27.47], radius: 1.5}
      - {center: [20.314, 27.046], radius: 1.5}
      - {center: [19.05, 26.622], radius: 1.5}
      - {center: [30.453, 17.791], radius: 1.5}
      - {center: [29.976, 19.213], radius: 1.5}
      - {center: [29.498, 20.635], radius: 1.5}
      - {center: [29.021, 22.057], radius: 1.5}
      - {center: [28.544, 23.479], radius: 1.5}
      - {center: [28.067, 24.901], radius: 1.5}
      - {center: [27.589, 26.324], radius: 1.5}
      - {center: [27.112, 27.746], radius: 1.5}
      - {center: [26.635, 29.168], radius: 1.5}
      - {center: [15.735, 27.07], radius: 2.5, velocity: [0.191, -0.569]}
    oracle: {waypoints: [[8.841, 17.082], [15.125, 29.75], [16.875, 31.125], [26.625, 34.25], [29.0, 33.625], [39.929, 27.517]], planned_length: 41.581, driven_length: 40.7539, optimal_time: 13.5846, step_limit: 82, oracle_steps: 48, min_clearance: 2.1132, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0022, average_visibility: 6.5605, dispersion: 1.6548, characteristic_dimension: 9.0023, tortuosity: 1.268, trap_depth: 8.8102, score: 0.474}
  - name: cup_mover-medium-031
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [32.649, 40.378], heading: -1.601}
    target: {center: [18.766, 9.581], radius: 2.0}
    obstacles:
      - {center: [17.905, 25.519], radius: 1.5}
      - {center: [18.453, 26.735], radius: 1.5}
      - {center: [19.001, 27.95], radius: 1.5}
      - {center: [19.548, 29.166], radius: 1.5}
      - {center: [20.096, 30.381], radius: 1.5}
      - {center: [20.644, 31.597], radius: 1.5}
      - {center: [28.844, 20.588], radius: 1.5}
      - {center: [29.392, 21.803], radius: 1.5}
      - {center: [29.94, 23.019], radius: 1.5}
      - {center: [30.488, 24.234], radius: 1.5}
      - {center: [31.036, 25.45], radius: 1.5}
      - {center: [31.584, 26.665], radius: 1.5}
      - {center: [17.357, 24.304], radius: 1.5}
      - {center: [18.724, 23.687], radius: 1.5}
      - {center: [20.092, 23.071], radius: 1.5}
      - {center: [21.459, 22.454], radius: 1.5}
      - {center: [22.827, 21.838], radius: 1.5}
      - {center: [24.194, 21.221], radius: 1.5}
      - {center: [25.562, 20.605], radius: 1.5}
      - {center: [26.929, 19.989], radius: 1.5}
      - {center: [28.297, 19.372], radius: 1.5}
      - {center: [34.099, 28.823], radius: 2.5, velocity: [-0.547, 0.247]}
    oracle: {waypoints: [[32.649, 40.378], [36.625, 27.125], [36.5, 25.625], [32.25, 16.25], [22.125, 9.625], [18.766, 9.581]], planned_length: 41.0943, driven_length: 39.7726, optimal_time: 13.2575, step_limit: 80, oracle_steps: 46, min_clearance: 2.2806, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1239, average_visibility: 6.5819, dispersion: 1.5904, characteristic_dimension: 9.1611, tortuosity: 1.2165, trap_depth: 7.9521, score: 0.4605}
  - name: cup_mover-medium-032
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [39.166, 32.488], heading: -2.275}
    target: {center: [11.186, 15.299], radius: 2.0}
    obstacles:
      - {center: [21.372, 27.801], radius: 1.5}
      - {center: [22.508, 28.499], radius: 1.5}
      - {center: [23.644, 29.196], radius: 1.5}
      - {center: [24.78, 29.894], radius: 1.5}
      - {center: [25.916, 30.592], radius: 1.5}
      - {center: [27.052, 31.29], radius: 1.5}
      - {center: [27.653, 17.576], radius: 1.5}
      - {center: [28.789, 18.274], radius: 1.5}
      - {center: [29.926, 18.972], radius: 1.5}
      - {center: [31.062, 19.67], radius: 1.5}
      - {center: [32.198, 20.368], radius: 1.5}
      - {center: [33.334, 21.066], radius: 1.5}
      - {center: [20.236, 27.103], radius: 1.5}
      - {center: [21.021, 25.825], radius: 1.5}
      - {center: [21.806, 24.547], radius: 1.5}
      - {center: [22.591, 23.268], radius: 1.5}
      - {center: [23.377, 21.99], radius: 1.5}
      - {center: [24.162, 20.712], radius: 1.5}
      - {center: [24.947, 19.434], radius: 1.5}
      - {center: [25.732, 18.156], radius: 1.5}
      - {center: [26.517, 16.878], radius: 1.5}
      - {center: [37.289, 20.359], radius: 2.5, velocity: [-0.314, 0.511]}
    oracle: {waypoints: [[39.166, 32.488], [27.75, 36.25], [25.0, 35.875], [16.5, 30.5], [11.125, 17.375], [11.186, 15.299]], planned_length: 41.1121, driven_length: 39.6753, optimal_time: 13.2251, step_limit: 80, oracle_steps: 45, min_clearance: 3.0764, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2454, average_visibility: 6.6936, dispersion: 1.4096, characteristic_dimension: 10.2477, tortuosity: 1.252, trap_depth: 8.5024, score: 0.4075}
  - name: cup_mover-medium-033
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 75
    start: {position: [36.232, 36.696], heading: -2.07}
    target: {center: [14.043, 16.242], radius: 2.0}
    obstacles:
      - {center: [18.541, 30.019], radius: 1.5}
      - {center: [19.521, 30.923], radius: 1.5}
      - {center: [20.502, 31.826], radius: 1.5}
      - {center: [21.482, 32.73], radius: 1.5}
      - {center: [22.462, 33.634], radius: 1.5}
      - {center: [23.443, 34.537], radius: 1.5}
      - {center: [26.674, 21.196], radius: 1.5}
      - {center: [27.655, 22.099], radius: 1.5}
      - {center: [28.635, 23.003], radius: 1.5}
      - {center: [29.615, 23.907], radius: 1.5}
      - {center: [30.596, 24.81], radius: 1.5}
      - {center: [31.576, 25.714], radius: 1.5}
      - {center: [17.561, 29.115], radius: 1.5}
      - {center: [18.577, 28.012], radius: 1.5}
      - {center: [19.594, 26.909], radius: 1.5}
      - {center: [20.611, 25.806], radius: 1.5}
      - {center: [21.627, 24.704], radius: 1.5}
      - {center: [22.644, 23.601], radius: 1.5}
      - {center: [23.661, 22.498], radius: 1.5}
      - {center: [24.677, 21.395], radius: 1.5}
      - {center: [25.694, 20.292], radius: 1.5}
      - {center: [36.986, 24.271], radius: 2.5, velocity: [-0.407, 0.441]}
    oracle: {waypoints: [[36.232, 36.696], [36.375, 24.25], [35.0, 22.0], [27.125, 15.5], [14.043, 16.242]], planned_length: 38.3978, driven_length: 37.3359, optimal_time: 12.4453, step_limit: 75, oracle_steps: 60, min_clearance: 2.0818, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0544, average_visibility: 6.5254, dispersion: 1.7677, characteristic_dimension: 9.0872, tortuosity: 1.2724, trap_depth: 8.7895, score: 0.4748}
  - name: cup_mover-medium-034
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [31.37, 7.302], heading: 1.675}
    target: {center: [32.427, 39.818], radius: 2.0}
    obstacles:
      - {center: [37.676, 24.456], radius: 1.5}
      - {center: [37.632, 23.123], radius: 1.5}
      - {center: [37.589, 21.79], radius: 1.5}
      - {center: [37.546, 20.458], radius: 1.5}
      - {center: [37.502, 19.125], radius: 1.5}
      - {center: [37.459, 17.792], radius: 1.5}
      - {center: [25.682, 24.845], radius: 1.5}
      - {center: [25.639, 23.513], radius: 1.5}
      - {center: [25.595, 22.18], radius: 1.5}
      - {center: [25.552, 20.848], radius: 1.5}
      - {center: [25.509, 19.515], radius: 1.5}
      - {center: [25.465, 18.182], radius: 1.5}
      - {center: [37.719, 25.788], radius: 1.5}
      - {center: [36.22, 25.837], radius: 1.5}
      - {center: [34.721, 25.886], radius: 1.5}
      - {center: [33.221, 25.934], radius: 1.5}
      - {center: [31.722, 25.983], radius: 1.5}
      - {center: [30.223, 26.032], radius: 1.5}
      - {center: [28.724, 26.081], radius: 1.5}
      - {center: [27.225, 26.129], radius: 1.5}
      - {center: [25.725, 26.178], radius: 1.5}
      - {center: [22.335, 15.283], radius: 2.5, velocity: [0.6, -0.019]}
    oracle: {waypoints: [[31.37, 7.302], [41.625, 15.0], [42.5, 17.625], [42.625, 26.875], [41.75, 28.75], [32.427, 39.818]], planned_length: 41.3811, driven_length: 40.3404, optimal_time: 13.4468, step_limit: 81, oracle_steps: 45, min_clearance: 3.0663, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2342, average_visibility: 6.6954, dispersion: 1.4371, characteristic_dimension: 10.2692, tortuosity: 1.272, trap_depth: 8.8863, score: 0.4101}
  - name: cup_mover-medium-035
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 76
    start: {position: [37.823, 36.586], heading: -2.803}
    target: {center: [14.333, 16.473], radius: 2.0}
    obstacles:
      - {center: [20.608, 31.661], radius: 1.5}
      - {center: [21.621, 32.528], radius: 1.5}
      - {center: [22.634, 33.395], radius: 1.5}
      - {center: [23.647, 34.262], radius: 1.5}
      - {center: [24.659, 35.13], radius: 1.5}
      - {center: [25.672, 35.997], radius: 1.5}
      - {center: [28.413, 22.546], radius: 1.5}
      - {center: [29.425, 23.413], radius: 1.5}
      - {center: [30.438, 24.28], radius: 1.5}
      - {center: [31.451, 25.147], radius: 1.5}
      - {center: [32.464, 26.014], radius: 1.5}
      - {center: [33.477, 26.881], radius: 1.5}
      - {center: [19.595, 30.794], radius: 1.5}
      - {center: [20.571, 29.654], radius: 1.5}
      - {center: [21.546, 28.515], radius: 1.5}
      - {center: [22.522, 27.375], radius: 1.5}
      - {center: [23.498, 26.236], radius: 1.5}
      - {center: [24.473, 25.097], radius: 1.5}
      - {center: [25.449, 23.957], radius: 1.5}
      - {center: [26.424, 22.818], radius: 1.5}
      - {center: [27.4, 21.678], radius: 1.5}
      - {center: [37.722, 26.536], radius: 2.5, velocity: [-0.39, 0.456]}
    oracle: {waypoints: [[37.823, 36.586], [38.375, 25.875], [37.25, 23.5], [27.375, 16.375], [14.333, 16.473]], planned_length: 38.5726, driven_length: 37.773, optimal_time: 12.591, step_limit: 76, oracle_steps: 58, min_clearance: 2.0939, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0849, average_visibility: 6.5269, dispersion: 1.7821, characteristic_dimension: 9.1077, tortuosity: 1.2473, trap_depth: 8.6203, score: 0.4712}
  - name: cup_mover-medium-036
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [19.236, 10.774], heading: 1.54}
    target: {center: [17.61, 43.557], radius: 2.0}
    obstacles:
      - {center: [23.972, 28.994], radius: 1.5}
      - {center: [24.038, 27.663], radius: 1.5}
      - {center: [24.104, 26.331], radius: 1.5}
      - {center: [24.17, 24.999], radius: 1.5}
      - {center: [24.237, 23.668], radius: 1.5}
      - {center: [24.303, 22.336], radius: 1.5}
      - {center: [11.987, 28.4], radius: 1.5}
      - {center: [12.053, 27.068], radius: 1.5}
      - {center: [12.119, 25.736], radius: 1.5}
      - {center: [12.185, 24.405], radius: 1.5}
      - {center: [12.251, 23.073], radius: 1.5}
      - {center: [12.317, 21.741], radius: 1.5}
      - {center: [23.906, 30.326], radius: 1.5}
      - {center: [22.408, 30.252], radius: 1.5}
      - {center: [20.91, 30.178], radius: 1.5}
      - {center: [19.412, 30.103], radius: 1.5}
      - {center: [17.914, 30.029], radius: 1.5}
      - {center: [16.415, 29.955], radius: 1.5}
      - {center: [14.917, 29.88], radius: 1.5}
      - {center: [13.419, 29.806], radius: 1.5}
      - {center: [11.921, 29.732], radius: 1.5}
      - {center: [12.685, 18.756], radius: 2.5, velocity: [0.599, 0.03]}
    oracle: {waypoints: [[19.236, 10.774], [28.625, 19.75], [29.375, 22.125], [28.625, 32.0], [27.5, 33.875], [17.61, 43.557]], planned_length: 41.4102, driven_length: 40.7853, optimal_time: 13.5951, step_limit: 82, oracle_steps: 45, min_clearance: 3.0348, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3338, average_visibility: 6.6961, dispersion: 1.509, characteristic_dimension: 10.3466, tortuosity: 1.2616, trap_depth: 8.7371, score: 0.4064}
  - name: cup_mover-medium-037
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [41.321, 18.797], heading: -2.807}
    target: {center: [11.434, 23.798], radius: 2.0}
    obstacles:
      - {center: [24.055, 28.321], radius: 1.5}
      - {center: [25.37, 28.101], radius: 1.5}
      - {center: [26.685, 27.88], radius: 1.5}
      - {center: [28.0, 27.66], radius: 1.5}
      - {center: [29.315, 27.44], radius: 1.5}
      - {center: [30.63, 27.22], radius: 1.5}
      - {center: [22.075, 16.485], radius: 1.5}
      - {center: [23.39, 16.265], radius: 1.5}
      - {center: [24.705, 16.045], radius: 1.5}
      - {center: [26.02, 15.825], radius: 1.5}
      - {center: [27.335, 15.605], radius: 1.5}
      - {center: [28.65, 15.385], radius: 1.5}
      - {center: [22.74, 28.541], radius: 1.5}
      - {center: [22.492, 27.061], radius: 1.5}
      - {center: [22.245, 25.582], radius: 1.5}
      - {center: [21.997, 24.102], radius: 1.5}
      - {center: [21.75, 22.623], radius: 1.5}
      - {center: [21.502, 21.143], radius: 1.5}
      - {center: [21.255, 19.664], radius: 1.5}
      - {center: [21.007, 18.184], radius: 1.5}
      - {center: [20.76, 16.705], radius: 1.5}
      - {center: [34.055, 29.511], radius: 2.5, velocity: [-0.099, -0.592]}
    oracle: {waypoints: [[41.321, 18.797], [30.25, 10.625], [26.875, 10.625], [18.75, 12.125], [17.125, 13.25], [11.375, 22.625], [11.434, 23.798]], planned_length: 39.5465, driven_length: 38.1523, optimal_time: 12.7174, step_limit: 77, oracle_steps: 42, min_clearance: 3.1903, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2604, average_visibility: 6.6692, dispersion: 1.5125, characteristic_dimension: 10.2612, tortuosity: 1.3051, trap_depth: 8.5904, score: 0.415}
  - name: cup_mover-medium-038
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [37.799, 18.771], heading: 2.945}
    target: {center: [12.23, 35.757], radius: 2.0}
    obstacles:
      - {center: [26.08, 34.923], radius: 1.5}
      - {center: [27.191, 34.185], radius: 1.5}
      - {center: [28.302, 33.447], radius: 1.5}
      - {center: [29.412, 32.71], radius: 1.5}
      - {center: [30.523, 31.972], radius: 1.5}
      - {center: [31.633, 31.234], radius: 1.5}
      - {center: [19.44, 24.928], radius: 1.5}
      - {center: [20.551, 24.19], radius: 1.5}
      - {center: [21.661, 23.452], radius: 1.5}
      - {center: [22.772, 22.714], radius: 1.5}
      - {center: [23.883, 21.977], radius: 1.5}
      - {center: [24.993, 21.239], radius: 1.5}
      - {center: [24.97, 35.661], radius: 1.5}
      - {center: [24.14, 34.411], radius: 1.5}
      - {center: [23.31, 33.162], radius: 1.5}
      - {center: [22.48, 31.913], radius: 1.5}
      - {center: [21.65, 30.663], radius: 1.5}
      - {center: [20.82, 29.414], radius: 1.5}
      - {center: [19.99, 28.164], radius: 1.5}
      - {center: [19.16, 26.915], radius: 1.5}
      - {center: [18.33, 25.666], radius: 1.5}
      - {center: [34.599, 30.276], radius: 2.5, velocity: [-0.332, -0.5]}
    oracle: {waypoints: [[37.799, 18.771], [24.375, 16.25], [22.125, 17.125], [14.875, 22.0], [12.125, 27.125], [12.23, 35.757]], planned_length: 39.2582, driven_length: 38.3112, optimal_time: 12.7704, step_limit: 77, oracle_steps: 42, min_clearance: 3.2205, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2782, average_visibility: 6.6935, dispersion: 1.5094, characteristic_dimension: 10.2975, tortuosity: 1.2789, trap_depth: 8.3879, score: 0.4106}
  - name: cup_mover-medium-039
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [10.953, 28.277], heading: -0.848}
    target: {center: [39.349, 18.434], radius: 2.0}
    obstacles:
      - {center: [24.507, 17.247], radius: 1.5}
      - {center: [23.247, 17.684], radius: 1.5}
      - {center: [21.987, 18.121], radius: 1.5}
      - {center: [20.728, 18.557], radius: 1.5}
      - {center: [19.468, 18.994], radius: 1.5}
      - {center: [18.208, 19.431], radius: 1.5}
      - {center: [28.437, 28.585], radius: 1.5}
      - {center: [27.177, 29.022], radius: 1.5}
      - {center: [25.918, 29.459], radius: 1.5}
      - {center: [24.658, 29.896], radius: 1.5}
      - {center: [23.398, 30.332], radius: 1.5}
      - {center: [22.138, 30.769], radius: 1.5}
      - {center: [25.767, 16.811], radius: 1.5}
      - {center: [26.258, 18.228], radius: 1.5}
      - {center: [26.749, 19.645], radius: 1.5}
      - {center: [27.241, 21.062], radius: 1.5}
      - {center: [27.732, 22.48], radius: 1.5}
      - {center: [28.223, 23.897], radius: 1.5}
      - {center: [28.715, 25.314], radius: 1.5}
      - {center: [29.206, 26.731], radius: 1.5}
      - {center: [29.697, 28.149], radius: 1.5}
      - {center: [19.703, 32.902], radius: 2.5, velocity: [-0.197, -0.567]}
    oracle: {waypoints: [[10.953, 28.277], [20.5, 35.5], [22.625, 35.75], [32.375, 32.375], [33.0, 31.875], [33.375, 31.5], [39.375, 23.625], [39.349, 18.434]], planned_length: 40.8508, driven_length: 40.0913, optimal_time: 13.3638, step_limit: 81, oracle_steps: 57, min_clearance: 2.0599, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0451, average_visibility: 6.5683, dispersion: 1.8061, characteristic_dimension: 9.0615, tortuosity: 1.3593, trap_depth: 8.6733, score: 0.4836}
  - name: cup_mover-medium-040
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 83
    start: {position: [9.732, 18.282], heading: 0.255}
    target: {center: [39.557, 32.237], radius: 2.0}
    obstacles:
      - {center: [28.302, 20.225], radius: 1.5}
      - {center: [27.094, 19.659], radius: 1.5}
      - {center: [25.887, 19.094], radius: 1.5}
      - {center: [24.679, 18.529], radius: 1.5}
      - {center: [23.471, 17.964], radius: 1.5}
      - {center: [22.264, 17.399], radius: 1.5}
      - {center: [23.216, 31.094], radius: 1.5}
      - {center: [22.009, 30.529], radius: 1.5}
      - {center: [20.801, 29.964], radius: 1.5}
      - {center: [19.593, 29.399], radius: 1.5}
      - {center: [18.386, 28.833], radius: 1.5}
      - {center: [17.178, 28.268], radius: 1.5}
      - {center: [29.51, 20.79], radius: 1.5}
      - {center: [28.874, 22.148], radius: 1.5}
      - {center: [28.238, 23.507], radius: 1.5}
      - {center: [27.603, 24.866], radius: 1.5}
      - {center: [26.967, 26.224], radius: 1.5}
      - {center: [26.331, 27.583], radius: 1.5}
      - {center: [25.696, 28.941], radius: 1.5}
      - {center: [25.06, 30.3], radius: 1.5}
      - {center: [24.424, 31.659], radius: 1.5}
      - {center: [13.755, 28.505], radius: 2.5, velocity: [0.254, -0.543]}
    oracle: {waypoints: [[9.732, 18.282], [12.875, 30.875], [15.125, 32.875], [23.125, 36.5], [25.125, 36.625], [39.557, 32.237]], planned_length: 41.8609, driven_length: 41.0728, optimal_time: 13.6909, step_limit: 83, oracle_steps: 54, min_clearance: 2.1587, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1075, average_visibility: 6.5782, dispersion: 1.7041, characteristic_dimension: 9.1081, tortuosity: 1.2713, trap_depth: 8.7564, score: 0.4702}
  - name: cup_mover-medium-041
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 81
    start: {position: [39.949, 17.424], heading: -2.923}
    target: {center: [8.288, 25.132], radius: 2.0}
    obstacles:
      - {center: [23.948, 26.95], radius: 1.5}
      - {center: [25.243, 26.634], radius: 1.5}
      - {center: [26.539, 26.319], radius: 1.5}
      - {center: [27.834, 26.003], radius: 1.5}
      - {center: [29.13, 25.688], radius: 1.5}
      - {center: [30.425, 25.373], radius: 1.5}
      - {center: [21.109, 15.29], radius: 1.5}
      - {center: [22.405, 14.975], radius: 1.5}
      - {center: [23.7, 14.659], radius: 1.5}
      - {center: [24.996, 14.344], radius: 1.5}
      - {center: [26.291, 14.029], radius: 1.5}
      - {center: [27.587, 13.713], radius: 1.5}
      - {center: [22.652, 27.265], radius: 1.5}
      - {center: [22.298, 25.807], radius: 1.5}
      - {center: [21.943, 24.35], radius: 1.5}
      - {center: [21.588, 22.893], radius: 1.5}
      - {center: [21.233, 21.435], radius: 1.5}
      - {center: [20.878, 19.978], radius: 1.5}
      - {center: [20.524, 18.52], radius: 1.5}
      - {center: [20.169, 17.063], radius: 1.5}
      - {center: [19.814, 15.605], radius: 1.5}
      - {center: [30.371, 12.466], radius: 2.5, velocity: [0.142, 0.583]}
    oracle: {waypoints: [[39.949, 17.424], [34.25, 28.625], [33.25, 29.5], [30.0, 30.625], [22.25, 32.25], [21.0, 32.0], [8.288, 25.132]], planned_length: 40.9774, driven_length: 40.3078, optimal_time: 13.4359, step_limit: 81, oracle_steps: 46, min_clearance: 3.1157, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2975, average_visibility: 6.6914, dispersion: 1.4303, characteristic_dimension: 10.3302, tortuosity: 1.2575, trap_depth: 0.7148, score: 0.2561}
  - name: cup_mover-medium-042
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [35.817, 34.375], heading: -2.77}
    target: {center: [12.483, 13.301], radius: 2.0}
    obstacles:
      - {center: [17.244, 26.243], radius: 1.5}
      - {center: [18.234, 27.137], radius: 1.5}
      - {center: [19.223, 28.03], radius: 1.5}
      - {center: [20.213, 28.924], radius: 1.5}
      - {center: [21.202, 29.818], radius: 1.5}
      - {center: [22.192, 30.711], radius: 1.5}
      - {center: [25.287, 17.337], radius: 1.5}
      - {center: [26.277, 18.231], radius: 1.5}
      - {center: [27.266, 19.125], radius: 1.5}
      - {center: [28.256, 20.018], radius: 1.5}
      - {center: [29.245, 20.912], radius: 1.5}
      - {center: [30.235, 21.806], radius: 1.5}
      - {center: [16.255, 25.349], radius: 1.5}
      - {center: [17.26, 24.236], radius: 1.5}
      - {center: [18.265, 23.123], radius: 1.5}
      - {center: [19.271, 22.01], radius: 1.5}
      - {center: [20.276, 20.896], radius: 1.5}
      - {center: [21.281, 19.783], radius: 1.5}
      - {center: [22.287, 18.67], radius: 1.5}
      - {center: [23.292, 17.557], radius: 1.5}
      - {center: [24.298, 16.444], radius: 1.5}
      - {center: [35.324, 20.646], radius: 2.5, velocity: [-0.402, 0.445]}
    oracle: {waypoints: [[35.817, 34.375], [35.0, 20.25], [33.75, 18.25], [26.875, 12.125], [24.625, 11.375], [12.483, 13.301]], planned_length: 40.3803, driven_length: 39.4956, optimal_time: 13.1652, step_limit: 79, oracle_steps: 56, min_clearance: 2.0215, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9739, average_visibility: 6.5564, dispersion: 1.6933, characteristic_dimension: 8.9877, tortuosity: 1.2843, trap_depth: 8.9191, score: 0.4776}
  - name: cup_mover-medium-043
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [36.791, 13.926], heading: 2.552}
    target: {center: [12.589, 35.088], radius: 2.0}
    obstacles:
      - {center: [27.33, 31.147], radius: 1.5}
      - {center: [28.333, 30.269], radius: 1.5}
      - {center: [29.337, 29.391], radius: 1.5}
      - {center: [30.341, 28.514], radius: 1.5}
      - {center: [31.344, 27.636], radius: 1.5}
      - {center: [32.348, 26.758], radius: 1.5}
      - {center: [19.431, 22.113], radius: 1.5}
      - {center: [20.434, 21.235], radius: 1.5}
      - {center: [21.438, 20.358], radius: 1.5}
      - {center: [22.442, 19.48], radius: 1.5}
      - {center: [23.445, 18.602], radius: 1.5}
      - {center: [24.449, 17.725], radius: 1.5}
      - {center: [26.326, 32.024], radius: 1.5}
      - {center: [25.338, 30.895], radius: 1.5}
      - {center: [24.351, 29.766], radius: 1.5}
      - {center: [23.364, 28.637], radius: 1.5}
      - {center: [22.376, 27.507], radius: 1.5}
      - {center: [21.389, 26.378], radius: 1.5}
      - {center: [20.402, 25.249], radius: 1.5}
      - {center: [19.414, 24.12], radius: 1.5}
      - {center: [18.427, 22.991], radius: 1.5}
      - {center: [23.88, 12.517], radius: 2.5, velocity: [0.395, 0.452]}
    oracle: {waypoints: [[36.791, 13.926], [23.125, 12.875], [20.5, 14.5], [15.0, 19.375], [12.625, 23.375], [12.589, 35.088]], planned_length: 40.5082, driven_length: 39.4667, optimal_time: 13.1556, step_limit: 79, oracle_steps: 58, min_clearance: 2.0403, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.9998, average_visibility: 6.5798, dispersion: 1.6585, characteristic_dimension: 9.0293, tortuosity: 1.26, trap_depth: 8.8091, score: 0.4725}
  - name: cup_mover-medium-044
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [43.301, 20.63], heading: -3.074}
    target: {center: [11.68, 23.603], radius: 2.0}
    obstacles:
      - {center: [26.197, 28.976], radius: 1.5}
      - {center: [27.524, 28.851], radius: 1.5}
      - {center: [28.852, 28.726], radius: 1.5}
      - {center: [30.179, 28.601], radius: 1.5}
      - {center: [31.507, 28.477], radius: 1.5}
      - {center: [32.834, 28.352], radius: 1.5}
      - {center: [25.073, 17.029], radius: 1.5}
      - {center: [26.401, 16.904], radius: 1.5}
      - {center: [27.728, 16.779], radius: 1.5}
      - {center: [29.056, 16.654], radius: 1.5}
      - {center: [30.383, 16.529], radius: 1.5}
      - {center: [31.711, 16.405], radius: 1.5}
      - {center: [24.869, 29.101], radius: 1.5}
      - {center: [24.729, 27.607], radius: 1.5}
      - {center: [24.588, 26.114], radius: 1.5}
      - {center: [24.448, 24.621], radius: 1.5}
      - {center: [24.308, 23.127], radius: 1.5}
      - {center: [24.167, 21.634], radius: 1.5}
      - {center: [24.027, 20.14], radius: 1.5}
      - {center: [23.886, 18.647], radius: 1.5}
      - {center: [23.746, 17.154], radius: 1.5}
      - {center: [34.407, 13.04], radius: 2.5, velocity: [0.056, 0.597]}
    oracle: {waypoints: [[43.301, 20.63], [34.5, 12.25], [32.75, 11.5], [29.375, 11.625], [22.25, 12.375], [20.0, 13.75], [11.68, 23.603]], planned_length: 40.1308, driven_length: 39.6234, optimal_time: 13.2078, step_limit: 80, oracle_steps: 55, min_clearance: 2.0869, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.077, average_visibility: 6.5686, dispersion: 1.6914, characteristic_dimension: 9.0773, tortuosity: 1.2635, trap_depth: 8.7662, score: 0.4707}
  - name: cup_mover-medium-045
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [28.007, 8.901], heading: 2.236}
    target: {center: [19.193, 40.569], radius: 2.0}
    obstacles:
      - {center: [27.677, 27.847], radius: 1.5}
      - {center: [28.034, 26.563], radius: 1.5}
      - {center: [28.392, 25.278], radius: 1.5}
      - {center: [28.749, 23.994], radius: 1.5}
      - {center: [29.107, 22.709], radius: 1.5}
      - {center: [29.464, 21.425], radius: 1.5}
      - {center: [16.116, 24.63], radius: 1.5}
      - {center: [16.474, 23.345], radius: 1.5}
      - {center: [16.831, 22.061], radius: 1.5}
      - {center: [17.189, 20.776], radius: 1.5}
      - {center: [17.546, 19.492], radius: 1.5}
      - {center: [17.904, 18.207], radius: 1.5}
      - {center: [27.319, 29.132], radius: 1.5}
      - {center: [25.874, 28.73], radius: 1.5}
      - {center: [24.429, 28.327], radius: 1.5}
      - {center: [22.984, 27.925], radius: 1.5}
      - {center: [21.539, 27.523], radius: 1.5}
      - {center: [20.094, 27.121], radius: 1.5}
      - {center: [18.649, 26.719], radius: 1.5}
      - {center: [17.204, 26.316], radius: 1.5}
      - {center: [15.759, 25.914], radius: 1.5}
      - {center: [32.168, 19.063], radius: 2.5, velocity: [-0.578, -0.161]}
    oracle: {waypoints: [[28.007, 8.901], [34.5, 20.875], [33.875, 24.25], [31.5, 31.875], [19.875, 40.625], [19.193, 40.569]], planned_length: 40.2742, driven_length: 39.2157, optimal_time: 13.0719, step_limit: 79, oracle_steps: 51, min_clearance: 2.19, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0506, average_visibility: 6.5535, dispersion: 1.6564, characteristic_dimension: 9.0552, tortuosity: 1.2252, trap_depth: 8.1807, score: 0.4673}
  - name: cup_mover-medium-046
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 79
    start: {position: [13.479, 15.706], heading: 1.163}
    target: {center: [37.855, 36.15], radius: 2.0}
    obstacles:
      - {center: [30.443, 22.758], radius: 1.5}
      - {center: [29.421, 21.901], radius: 1.5}
      - {center: [28.4, 21.044], radius: 1.5}
      - {center: [27.378, 20.188], radius: 1.5}
      - {center: [26.356, 19.331], radius: 1.5}
      - {center: [25.335, 18.474], radius: 1.5}
      - {center: [22.732, 31.953], radius: 1.5}
      - {center: [21.71, 31.096], radius: 1.5}
      - {center: [20.688, 30.239], radius: 1.5}
      - {center: [19.667, 29.382], radius: 1.5}
      - {center: [18.645, 28.525], radius: 1.5}
      - {center: [17.624, 27.669], radius: 1.5}
      - {center: [31.464, 23.615], radius: 1.5}
      - {center: [30.501, 24.764], radius: 1.5}
      - {center: [29.537, 25.913], radius: 1.5}
      - {center: [28.573, 27.063], radius: 1.5}
      - {center: [27.609, 28.212], radius: 1.5}
      - {center: [26.645, 29.361], radius: 1.5}
      - {center: [25.681, 30.511], radius: 1.5}
      - {center: [24.717, 31.66], radius: 1.5}
      - {center: [23.753, 32.809], radius: 1.5}
      - {center: [24.045, 15.344], radius: 2.5, velocity: [-0.386, 0.46]}
    oracle: {waypoints: [[13.479, 15.706], [25.875, 13.5], [27.875, 14.125], [36.125, 21.75], [37.855, 36.15]], planned_length: 40.4237, driven_length: 39.3616, optimal_time: 13.1205, step_limit: 79, oracle_steps: 53, min_clearance: 2.1697, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0863, average_visibility: 6.5401, dispersion: 1.7914, characteristic_dimension: 9.1281, tortuosity: 1.2706, trap_depth: 8.8805, score: 0.4732}
  - name: cup_mover-medium-047
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 77
    start: {position: [9.679, 22.217], heading: -0.081}
    target: {center: [39.15, 31.662], radius: 2.0}
    obstacles:
      - {center: [26.552, 22.494], radius: 1.5}
      - {center: [25.283, 22.087], radius: 1.5}
      - {center: [24.013, 21.68], radius: 1.5}
      - {center: [22.743, 21.273], radius: 1.5}
      - {center: [21.474, 20.866], radius: 1.5}
      - {center: [20.204, 20.459], radius: 1.5}
      - {center: [22.89, 33.921], radius: 1.5}
      - {center: [21.62, 33.514], radius: 1.5}
      - {center: [20.351, 33.107], radius: 1.5}
      - {center: [19.081, 32.7], radius: 1.5}
      - {center: [17.811, 32.294], radius: 1.5}
      - {center: [16.542, 31.887], radius: 1.5}
      - {center: [27.822, 22.901], radius: 1.5}
      - {center: [27.364, 24.329], radius: 1.5}
      - {center: [26.907, 25.758], radius: 1.5}
      - {center: [26.449, 27.186], radius: 1.5}
      - {center: [25.991, 28.614], radius: 1.5}
      - {center: [25.533, 30.043], radius: 1.5}
      - {center: [25.075, 31.471], radius: 1.5}
      - {center: [24.618, 32.9], radius: 1.5}
      - {center: [24.16, 34.328], radius: 1.5}
      - {center: [18.039, 17.385], radius: 2.5, velocity: [-0.183, 0.571]}
    oracle: {waypoints: [[9.679, 22.217], [18.875, 15.625], [21.5, 15.625], [30.25, 18.5], [32.375, 20.75], [39.15, 31.662]], planned_length: 39.0889, driven_length: 38.2816, optimal_time: 12.7605, step_limit: 77, oracle_steps: 57, min_clearance: 2.0782, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.053, average_visibility: 6.5545, dispersion: 1.8228, characteristic_dimension: 9.0559, tortuosity: 1.2631, trap_depth: 8.32, score: 0.4748}
  - name: cup_mover-medium-048
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 80
    start: {position: [35.894, 11.926], heading: 2.436}
    target: {center: [14.98, 38.107], radius: 2.0}
    obstacles:
      - {center: [27.439, 30.257], radius: 1.5}
      - {center: [28.271, 29.216], radius: 1.5}
      - {center: [29.103, 28.174], radius: 1.5}
      - {center: [29.935, 27.132], radius: 1.5}
      - {center: [30.767, 26.09], radius: 1.5}
      - {center: [31.6, 25.049], radius: 1.5}
      - {center: [18.063, 22.768], radius: 1.5}
      - {center: [18.895, 21.726], radius: 1.5}
      - {center: [19.727, 20.684], radius: 1.5}
      - {center: [20.559, 19.643], radius: 1.5}
      - {center: [21.392, 18.601], radius: 1.5}
      - {center: [22.224, 17.559], radius: 1.5}
      - {center: [26.606, 31.299], radius: 1.5}
      - {center: [25.435, 30.363], radius: 1.5}
      - {center: [24.263, 29.427], radius: 1.5}
      - {center: [23.091, 28.491], radius: 1.5}
      - {center: [21.919, 27.554], radius: 1.5}
      - {center: [20.747, 26.618], radius: 1.5}
      - {center: [19.575, 25.682], radius: 1.5}
      - {center: [18.403, 24.746], radius: 1.5}
      - {center: [17.231, 23.81], radius: 1.5}
      - {center: [34.835, 23.794], radius: 2.5, velocity: [-0.469, -0.374]}
    oracle: {waypoints: [[35.894, 11.926], [36.5, 26.125], [35.25, 28.5], [29.125, 35.625], [15.125, 38.125], [14.98, 38.107]], planned_length: 40.6592, driven_length: 39.5942, optimal_time: 13.1981, step_limit: 80, oracle_steps: 47, min_clearance: 2.2474, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0718, average_visibility: 6.5546, dispersion: 1.6341, characteristic_dimension: 9.136, tortuosity: 1.2134, trap_depth: 8.6399, score: 0.4637}
  - name: cup_mover-medium-049
    dim: 2
    family: cup_mover
    tier: medium
    step_limit: 82
    start: {position: [34.18, 38.485], heading: -1.824}
    target: {center: [14.184, 11.515], radius: 2.0}
    obstacles:
      - {center: [17.184, 26.503], radius: 1.5}
      - {center: [17.979, 27.574], radius: 1.5}
      - {center: [18.773, 28.645], radius: 1.5}
      - {center: [19.567, 29.716], radius: 1.5}
      - {center: [20.361, 30.787], radius: 1.5}
      - {center: [21.155, 31.858], radius: 1.5}
      - {center: [26.824, 19.356], radius: 1.5}
      - {center: [27.618, 20.427], radius: 1.5}
      - {center: [28.412, 21.498], radius: 1.5}
      - {center: [29.206, 22.569], radius: 1.5}
      - {center: [30.0, 23.64], radius: 1.5}
      - {center: [30.795, 24.711], radius: 1.5}
      - {center: [16.39, 25.432], radius: 1.5}
      - {center: [17.595, 24.538], radius: 1.5}
      - {center: [18.8, 23.645], radius: 1.5}
      - {center: [20.005, 22.752], radius: 1.5}
      - {center: [21.21, 21.858], radius: 1.5}
      - {center: [22.415, 20.965], radius: 1.5}
      - {center: [23.62, 20.071], radius: 1.5}
      - {center: [24.825, 19.178], radius: 1.5}
      - {center: [26.03, 18.285], radius: 1.5}
      - {center: [36.051, 24.549], radius: 2.5, velocity: [-0.482, 0.357]}
    oracle: {waypoints: [[34.18, 38.485], [35.625, 23.375], [33.75, 20.25], [29.5, 14.625], [23.375, 11.625], [14.184, 11.515]], planned_length: 41.8852, driven_length: 40.8844, optimal_time: 13.6281, step_limit: 82, oracle_steps: 57, min_clearance: 2.0596, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0197, average_visibility: 6.5932, dispersion: 1.5266, characteristic_dimension: 9.0223, tortuosity: 1.2475, trap_depth: 8.594, score: 0.4676}
