layouts:
  - name: head_on-medium-000
    dim: 2
    family: head_on
    tier: medium
    step_limit: 64
    start: {position: [13.264, 5.324], heading: 1.576}
    target: {center: [29.064, 33.95], radius: 2.0}
    obstacles:
      - {center: [23.854, 15.072], radius: 2.0, velocity: [-0.483, -0.876]}
      - {center: [26.616, 19.917], radius: 2.0, velocity: [-0.483, -0.876]}
      - {center: [28.543, 25.078], radius: 2.0, velocity: [-0.483, -0.876]}
      - {center: [15.975, 19.421], radius: 2.0, velocity: [-0.483, -0.876]}
      - {center: [18.736, 24.266], radius: 2.0, velocity: [-0.483, -0.876]}
      - {center: [20.664, 29.427], radius: 2.0, velocity: [-0.483, -0.876]}
    oracle: {waypoints: [[13.264, 5.324], [29.064, 33.95]], planned_length: 32.6969, driven_length: 31.6224, optimal_time: 10.5408, step_limit: 64, oracle_steps: 45, min_clearance: 1.8014, buffer: 1.0}
    metrics: {closest_obstacle: 1.8414, average_visibility: 6.6047, dispersion: 2.197, characteristic_dimension: 5.0761, tortuosity: 1.0, score: 0.4161}
  - name: head_on-medium-001
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [42.549, 19.864], heading: -2.985}
    target: {center: [9.386, 8.269], radius: 2.0}
    obstacles:
      - {center: [23.714, 18.97], radius: 2.0, velocity: [0.708, 0.248]}
      - {center: [19.21, 16.114], radius: 2.0, velocity: [0.708, 0.248]}
      - {center: [27.015, 9.53], radius: 2.0, velocity: [0.708, 0.248]}
      - {center: [22.511, 6.675], radius: 2.0, velocity: [0.708, 0.248]}
    oracle: {waypoints: [[42.549, 19.864], [9.386, 8.269]], planned_length: 35.1316, driven_length: 33.4641, optimal_time: 11.1547, step_limit: 67, oracle_steps: 34, min_clearance: 2.0278, buffer: 1.0}
    metrics: {closest_obstacle: 2.1714, average_visibility: 6.6842, dispersion: 1.9155, characteristic_dimension: 6.0367, tortuosity: 1.0, score: 0.3773}
  - name: head_on-medium-002
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [13.266, 9.71], heading: 1.355}
    target: {center: [15.152, 40.952], radius: 2.0}
    obstacles:
      - {center: [19.535, 23.641], radius: 2.0, velocity: [-0.06, -0.998]}
      - {center: [18.748, 28.269], radius: 2.0, velocity: [-0.06, -0.998]}
      - {center: [19.005, 34.441], radius: 2.0, velocity: [-0.06, -0.998]}
      - {center: [10.551, 24.183], radius: 2.0, velocity: [-0.06, -0.998]}
      - {center: [9.764, 28.811], radius: 2.0, velocity: [-0.06, -0.998]}
      - {center: [10.022, 34.984], radius: 2.0, velocity: [-0.06, -0.998]}
    oracle: {waypoints: [[13.266, 9.71], [15.152, 40.952]], planned_length: 31.2989, driven_length: 29.3822, optimal_time: 9.7941, step_limit: 59, oracle_steps: 40, min_clearance: 1.594, buffer: 1.0}
    metrics: {closest_obstacle: 1.5845, average_visibility: 6.4214, dispersion: 2.4882, characteristic_dimension: 5.0239, tortuosity: 1.0, score: 0.4389}
  - name: head_on-medium-003
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [6.191, 19.124], heading: 1.021}
    target: {center: [26.686, 43.34], radius: 2.0}
    obstacles:
      - {center: [25.206, 30.433], radius: 2.0, velocity: [-0.323, -0.382]}
      - {center: [15.283, 38.831], radius: 2.0, velocity: [-0.323, -0.382]}
    oracle: {waypoints: [[6.191, 19.124], [26.686, 43.34]], planned_length: 31.7247, driven_length: 30.4781, optimal_time: 10.1594, step_limit: 61, oracle_steps: 31, min_clearance: 3.6619, buffer: 1.0}
    metrics: {closest_obstacle: 3.7897, average_visibility: 6.9171, dispersion: 1.3125, characteristic_dimension: 9.1031, tortuosity: 1.0, score: 0.241}
  - name: head_on-medium-004
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [5.836, 5.406], heading: -0.234}
    target: {center: [35.743, 7.855], radius: 2.0}
    obstacles:
      - {center: [22.962, 2.0], radius: 2.0, velocity: [-0.747, -0.061]}
      - {center: [29.653, 2.0], radius: 2.0, velocity: [-0.747, -0.061]}
      - {center: [22.146, 11.842], radius: 2.0, velocity: [-0.747, -0.061]}
      - {center: [28.837, 11.58], radius: 2.0, velocity: [-0.747, -0.061]}
    oracle: {waypoints: [[5.836, 5.406], [35.743, 7.855]], planned_length: 30.0071, driven_length: 29.0628, optimal_time: 9.6876, step_limit: 59, oracle_steps: 40, min_clearance: 1.5795, buffer: 1.0}
    metrics: {closest_obstacle: 1.5854, average_visibility: 6.4451, dispersion: 2.9836, characteristic_dimension: 4.1393, tortuosity: 1.0, score: 0.4666}
  - name: head_on-medium-005
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [31.567, 41.769], heading: -2.387}
    target: {center: [6.212, 19.719], radius: 2.0}
    obstacles:
      - {center: [12.114, 33.268], radius: 2.0, velocity: [0.377, 0.328]}
      - {center: [20.645, 23.458], radius: 2.0, velocity: [0.377, 0.328]}
    oracle: {waypoints: [[31.567, 41.769], [6.212, 19.719]], planned_length: 33.6018, driven_length: 32.4959, optimal_time: 10.832, step_limit: 65, oracle_steps: 33, min_clearance: 4.3836, buffer: 1.0}
    metrics: {closest_obstacle: 4.3539, average_visibility: 6.9276, dispersion: 1.1765, characteristic_dimension: 9.0862, tortuosity: 1.0, score: 0.217}
  - name: head_on-medium-006
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [22.274, 38.783], heading: -0.792}
    target: {center: [39.7, 12.122], radius: 2.0}
    obstacles:
      - {center: [25.849, 20.498], radius: 2.0, velocity: [-0.274, 0.419]}
      - {center: [36.731, 27.611], radius: 2.0, velocity: [-0.274, 0.419]}
    oracle: {waypoints: [[22.274, 38.783], [39.7, 12.122]], planned_length: 31.8508, driven_length: 30.4514, optimal_time: 10.1505, step_limit: 61, oracle_steps: 31, min_clearance: 3.93, buffer: 1.0}
    metrics: {closest_obstacle: 3.9886, average_visibility: 6.9221, dispersion: 1.1473, characteristic_dimension: 9.608, tortuosity: 1.0, score: 0.2203}
  - name: head_on-medium-007
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [41.157, 24.707], heading: 3.107}
    target: {center: [7.636, 29.744], radius: 2.0}
    obstacles:
      - {center: [25.683, 31.482], radius: 2.0, velocity: [0.989, -0.149]}
      - {center: [22.803, 31.991], radius: 2.0, velocity: [0.989, -0.149]}
      - {center: [16.644, 33.075], radius: 2.0, velocity: [0.989, -0.149]}
      - {center: [24.346, 22.582], radius: 2.0, velocity: [0.989, -0.149]}
      - {center: [21.466, 23.091], radius: 2.0, velocity: [0.989, -0.149]}
      - {center: [15.307, 24.175], radius: 2.0, velocity: [0.989, -0.149]}
    oracle: {waypoints: [[41.157, 24.707], [7.636, 29.744]], planned_length: 33.8973, driven_length: 32.4942, optimal_time: 10.8314, step_limit: 65, oracle_steps: 33, min_clearance: 2.2649, buffer: 1.0}
    metrics: {closest_obstacle: 2.3707, average_visibility: 6.4776, dispersion: 2.4672, characteristic_dimension: 5.1302, tortuosity: 1.0, score: 0.4062}
  - name: head_on-medium-008
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [40.207, 7.425], heading: 1.941}
    target: {center: [23.186, 37.286], radius: 2.0}
    obstacles:
      - {center: [36.227, 25.675], radius: 2.0, velocity: [0.371, -0.652]}
      - {center: [32.339, 30.474], radius: 2.0, velocity: [0.371, -0.652]}
      - {center: [27.539, 20.723], radius: 2.0, velocity: [0.371, -0.652]}
      - {center: [23.651, 25.522], radius: 2.0, velocity: [0.371, -0.652]}
    oracle: {waypoints: [[40.207, 7.425], [23.186, 37.286]], planned_length: 34.3714, driven_length: 32.4808, optimal_time: 10.8269, step_limit: 65, oracle_steps: 33, min_clearance: 2.381, buffer: 1.0}
    metrics: {closest_obstacle: 2.4309, average_visibility: 6.675, dispersion: 2.2878, characteristic_dimension: 6.125, tortuosity: 1.0, score: 0.3758}
  - name: head_on-medium-009
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [11.318, 40.424], heading: -1.012}
    target: {center: [36.943, 16.611], radius: 2.0}
    obstacles:
      - {center: [18.413, 26.638], radius: 2.0, velocity: [-0.733, 0.681]}
      - {center: [23.498, 21.793], radius: 2.0, velocity: [-0.733, 0.681]}
      - {center: [29.621, 18.272], radius: 2.0, velocity: [-0.733, 0.681]}
      - {center: [24.54, 33.231], radius: 2.0, velocity: [-0.733, 0.681]}
      - {center: [29.625, 28.386], radius: 2.0, velocity: [-0.733, 0.681]}
      - {center: [35.747, 24.865], radius: 2.0, velocity: [-0.733, 0.681]}
    oracle: {waypoints: [[11.318, 40.424], [36.943, 16.611]], planned_length: 34.9814, driven_length: 33.3321, optimal_time: 11.1107, step_limit: 67, oracle_steps: 49, min_clearance: 1.6418, buffer: 1.0}
    metrics: {closest_obstacle: 1.6454, average_visibility: 6.5731, dispersion: 2.5106, characteristic_dimension: 5.0146, tortuosity: 1.0, score: 0.433}
  - name: head_on-medium-010
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [32.688, 31.154], heading: -1.922}
    target: {center: [11.308, 7.39], radius: 2.0}
    obstacles:
      - {center: [16.886, 22.403], radius: 2.0, velocity: [0.334, 0.372]}
      - {center: [26.55, 13.709], radius: 2.0, velocity: [0.334, 0.372]}
    oracle: {waypoints: [[32.688, 31.154], [11.308, 7.39]], planned_length: 31.9661, driven_length: 30.2835, optimal_time: 10.0945, step_limit: 61, oracle_steps: 31, min_clearance: 4.0286, buffer: 0.25}
    metrics: {closest_obstacle: 3.8987, average_visibility: 6.9196, dispersion: 1.1473, characteristic_dimension: 9.042, tortuosity: 1.0, score: 0.2339}
  - name: head_on-medium-011
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [15.872, 8.529], heading: 1.581}
    target: {center: [22.795, 38.878], radius: 2.0}
    obstacles:
      - {center: [27.079, 24.142], radius: 2.0, velocity: [-0.111, -0.487]}
      - {center: [14.405, 27.033], radius: 2.0, velocity: [-0.111, -0.487]}
    oracle: {waypoints: [[15.872, 8.529], [22.795, 38.878]], planned_length: 31.1286, driven_length: 29.4264, optimal_time: 9.8088, step_limit: 59, oracle_steps: 30, min_clearance: 3.4394, buffer: 1.0}
    metrics: {closest_obstacle: 3.5449, average_visibility: 6.9155, dispersion: 1.2381, characteristic_dimension: 9.4647, tortuosity: 1.0, score: 0.2415}
  - name: head_on-medium-012
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [43.704, 9.756], heading: 2.243}
    target: {center: [36.389, 42.922], radius: 2.0}
    obstacles:
      - {center: [46.003, 26.95], radius: 2.0, velocity: [0.162, -0.732]}
      - {center: [42.088, 36.749], radius: 2.0, velocity: [0.162, -0.732]}
      - {center: [36.238, 24.797], radius: 2.0, velocity: [0.162, -0.732]}
      - {center: [32.323, 34.596], radius: 2.0, velocity: [0.162, -0.732]}
    oracle: {waypoints: [[43.704, 9.756], [36.389, 42.922]], planned_length: 33.9631, driven_length: 33.0099, optimal_time: 11.0033, step_limit: 67, oracle_steps: 35, min_clearance: 2.0896, buffer: 1.0}
    metrics: {closest_obstacle: 2.052, average_visibility: 6.6558, dispersion: 2.5839, characteristic_dimension: 6.2477, tortuosity: 1.0, score: 0.3953}
  - name: head_on-medium-013
    dim: 2
    family: head_on
    tier: medium
    step_limit: 57
    start: {position: [38.781, 35.119], heading: -2.357}
    target: {center: [23.348, 9.054], radius: 2.0}
    obstacles:
      - {center: [26.074, 23.095], radius: 2.0, velocity: [0.382, 0.645]}
      - {center: [23.071, 17.332], radius: 2.0, velocity: [0.382, 0.645]}
      - {center: [34.679, 18.0], radius: 2.0, velocity: [0.382, 0.645]}
      - {center: [31.675, 12.237], radius: 2.0, velocity: [0.382, 0.645]}
    oracle: {waypoints: [[38.781, 35.119], [23.348, 9.054]], planned_length: 30.2913, driven_length: 28.4126, optimal_time: 9.4709, step_limit: 57, oracle_steps: 29, min_clearance: 2.2964, buffer: 1.0}
    metrics: {closest_obstacle: 2.4654, average_visibility: 6.6374, dispersion: 2.6829, characteristic_dimension: 6.1601, tortuosity: 1.0, score: 0.3849}
  - name: head_on-medium-014
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [21.619, 44.806], heading: -1.253}
    target: {center: [34.747, 15.202], radius: 2.0}
    obstacles:
      - {center: [24.492, 29.313], radius: 2.0, velocity: [-0.405, 0.914]}
      - {center: [26.054, 23.659], radius: 2.0, velocity: [-0.405, 0.914]}
      - {center: [27.753, 21.681], radius: 2.0, velocity: [-0.405, 0.914]}
      - {center: [32.72, 32.962], radius: 2.0, velocity: [-0.405, 0.914]}
      - {center: [34.281, 27.307], radius: 2.0, velocity: [-0.405, 0.914]}
      - {center: [35.98, 25.329], radius: 2.0, velocity: [-0.405, 0.914]}
    oracle: {waypoints: [[21.619, 44.806], [34.747, 15.202]], planned_length: 32.3843, driven_length: 31.1239, optimal_time: 10.3746, step_limit: 63, oracle_steps: 47, min_clearance: 1.6547, buffer: 1.0}
    metrics: {closest_obstacle: 1.6533, average_visibility: 6.5824, dispersion: 1.771, characteristic_dimension: 4.6878, tortuosity: 1.0, score: 0.4199}
  - name: head_on-medium-015
    dim: 2
    family: head_on
    tier: medium
    step_limit: 68
    start: {position: [40.935, 13.361], heading: 1.572}
    target: {center: [25.282, 44.298], radius: 2.0}
    obstacles:
      - {center: [39.927, 28.207], radius: 2.0, velocity: [0.339, -0.669]}
      - {center: [34.825, 35.355], radius: 2.0, velocity: [0.339, -0.669]}
      - {center: [31.004, 23.692], radius: 2.0, velocity: [0.339, -0.669]}
      - {center: [25.902, 30.84], radius: 2.0, velocity: [0.339, -0.669]}
    oracle: {waypoints: [[40.935, 13.361], [25.282, 44.298]], planned_length: 34.6715, driven_length: 33.8485, optimal_time: 11.2828, step_limit: 68, oracle_steps: 37, min_clearance: 1.9285, buffer: 1.0}
    metrics: {closest_obstacle: 2.2004, average_visibility: 6.6903, dispersion: 2.3857, characteristic_dimension: 6.0438, tortuosity: 1.0, score: 0.3877}
  - name: head_on-medium-016
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [10.289, 11.888], heading: 1.105}
    target: {center: [38.428, 33.652], radius: 2.0}
    obstacles:
      - {center: [33.645, 20.719], radius: 2.0, velocity: [-0.396, -0.306]}
      - {center: [25.692, 31.002], radius: 2.0, velocity: [-0.396, -0.306]}
    oracle: {waypoints: [[10.289, 11.888], [38.428, 33.652]], planned_length: 35.5735, driven_length: 34.2022, optimal_time: 11.4007, step_limit: 69, oracle_steps: 35, min_clearance: 3.7194, buffer: 0.25}
    metrics: {closest_obstacle: 3.6981, average_visibility: 6.9261, dispersion: 1.0556, characteristic_dimension: 9.2582, tortuosity: 1.0, score: 0.2348}
  - name: head_on-medium-017
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [9.466, 40.361], heading: -1.303}
    target: {center: [14.727, 7.58], radius: 2.0}
    obstacles:
      - {center: [8.424, 23.681], radius: 2.0, velocity: [-0.158, 0.987]}
      - {center: [7.209, 19.779], radius: 2.0, velocity: [-0.158, 0.987]}
      - {center: [9.68, 15.184], radius: 2.0, velocity: [-0.158, 0.987]}
      - {center: [17.31, 25.107], radius: 2.0, velocity: [-0.158, 0.987]}
      - {center: [16.095, 21.205], radius: 2.0, velocity: [-0.158, 0.987]}
      - {center: [18.566, 16.611], radius: 2.0, velocity: [-0.158, 0.987]}
    oracle: {waypoints: [[9.466, 40.361], [14.727, 7.58]], planned_length: 33.2005, driven_length: 31.3988, optimal_time: 10.4663, step_limit: 63, oracle_steps: 49, min_clearance: 1.5052, buffer: 1.0}
    metrics: {closest_obstacle: 1.525, average_visibility: 6.5582, dispersion: 1.5373, characteristic_dimension: 4.0885, tortuosity: 1.0, score: 0.4304}
  - name: head_on-medium-018
    dim: 2
    family: head_on
    tier: medium
    step_limit: 64
    start: {position: [9.804, 10.795], heading: 1.397}
    target: {center: [10.913, 44.097], radius: 2.0}
    obstacles:
      - {center: [15.239, 25.741], radius: 2.0, velocity: [-0.033, -0.999]}
      - {center: [15.308, 30.236], radius: 2.0, velocity: [-0.033, -0.999]}
      - {center: [16.022, 34.651], radius: 2.0, velocity: [-0.033, -0.999]}
      - {center: [6.244, 26.041], radius: 2.0, velocity: [-0.033, -0.999]}
      - {center: [6.313, 30.535], radius: 2.0, velocity: [-0.033, -0.999]}
      - {center: [7.027, 34.951], radius: 2.0, velocity: [-0.033, -0.999]}
    oracle: {waypoints: [[9.804, 10.795], [10.913, 44.097]], planned_length: 33.3205, driven_length: 31.7858, optimal_time: 10.5953, step_limit: 64, oracle_steps: 43, min_clearance: 1.5529, buffer: 1.0}
    metrics: {closest_obstacle: 1.5956, average_visibility: 6.6293, dispersion: 1.6, characteristic_dimension: 5.0188, tortuosity: 1.0, score: 0.4104}
  - name: head_on-medium-019
    dim: 2
    family: head_on
    tier: medium
    step_limit: 62
    start: {position: [17.582, 39.599], heading: -1.623}
    target: {center: [25.909, 8.176], radius: 2.0}
    obstacles:
      - {center: [16.202, 23.58], radius: 2.0, velocity: [-0.256, 0.967]}
      - {center: [19.128, 18.741], radius: 2.0, velocity: [-0.256, 0.967]}
      - {center: [20.374, 13.014], radius: 2.0, velocity: [-0.256, 0.967]}
      - {center: [24.901, 25.885], radius: 2.0, velocity: [-0.256, 0.967]}
      - {center: [27.828, 21.046], radius: 2.0, velocity: [-0.256, 0.967]}
      - {center: [29.073, 15.32], radius: 2.0, velocity: [-0.256, 0.967]}
    oracle: {waypoints: [[17.582, 39.599], [25.909, 8.176]], planned_length: 32.5076, driven_length: 30.9977, optimal_time: 10.3326, step_limit: 62, oracle_steps: 41, min_clearance: 1.5777, buffer: 1.0}
    metrics: {closest_obstacle: 1.5783, average_visibility: 6.429, dispersion: 2.6364, characteristic_dimension: 5.1058, tortuosity: 1.0, score: 0.4411}
  - name: head_on-medium-020
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [44.091, 32.067], heading: 3.054}
    target: {center: [11.593, 18.932], radius: 2.0}
    obstacles:
      - {center: [18.165, 28.843], radius: 2.0, velocity: [0.464, 0.187]}
      - {center: [23.037, 16.79], radius: 2.0, velocity: [0.464, 0.187]}
    oracle: {waypoints: [[44.091, 32.067], [11.593, 18.932]], planned_length: 35.0521, driven_length: 34.1575, optimal_time: 11.3858, step_limit: 69, oracle_steps: 35, min_clearance: 4.1634, buffer: 0.25}
    metrics: {closest_obstacle: 4.2804, average_visibility: 6.9307, dispersion: 1.1972, characteristic_dimension: 9.0068, tortuosity: 1.0, score: 0.2216}
  - name: head_on-medium-021
    dim: 2
    family: head_on
    tier: medium
    step_limit: 57
    start: {position: [9.724, 41.379], heading: -0.076}
    target: {center: [39.037, 33.497], radius: 2.0}
    obstacles:
      - {center: [24.833, 31.603], radius: 2.0, velocity: [-0.483, 0.13]}
      - {center: [28.209, 44.157], radius: 2.0, velocity: [-0.483, 0.13]}
    oracle: {waypoints: [[9.724, 41.379], [39.037, 33.497]], planned_length: 30.3542, driven_length: 28.4592, optimal_time: 9.4864, step_limit: 57, oracle_steps: 29, min_clearance: 3.5416, buffer: 1.0}
    metrics: {closest_obstacle: 3.5168, average_visibility: 6.9124, dispersion: 1.187, characteristic_dimension: 9.2653, tortuosity: 1.0, score: 0.2449}
  - name: head_on-medium-022
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [9.731, 11.231], heading: 1.143}
    target: {center: [34.605, 30.415], radius: 2.0}
    obstacles:
      - {center: [25.694, 17.837], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [31.927, 22.201], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [19.587, 25.755], radius: 2.0, velocity: [-0.594, -0.458]}
      - {center: [25.82, 30.12], radius: 2.0, velocity: [-0.594, -0.458]}
    oracle: {waypoints: [[9.731, 11.231], [34.605, 30.415]], planned_length: 31.4124, driven_length: 30.1313, optimal_time: 10.0438, step_limit: 61, oracle_steps: 31, min_clearance: 2.5306, buffer: 0.5}
    metrics: {closest_obstacle: 2.518, average_visibility: 6.6482, dispersion: 2.6457, characteristic_dimension: 6.1341, tortuosity: 1.0, score: 0.3822}
  - name: head_on-medium-023
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [33.886, 19.297], heading: -2.466}
    target: {center: [5.088, 5.004], radius: 2.0}
    obstacles:
      - {center: [16.145, 17.719], radius: 2.0, velocity: [0.448, 0.222]}
      - {center: [21.925, 6.074], radius: 2.0, velocity: [0.448, 0.222]}
    oracle: {waypoints: [[33.886, 19.297], [5.088, 5.004]], planned_length: 32.1499, driven_length: 30.4413, optimal_time: 10.1471, step_limit: 61, oracle_steps: 31, min_clearance: 4.4726, buffer: 1.0}
    metrics: {closest_obstacle: 4.4725, average_visibility: 6.8961, dispersion: 1.6154, characteristic_dimension: 9.0768, tortuosity: 1.0, score: 0.2248}
  - name: head_on-medium-024
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [13.282, 11.637], heading: 0.555}
    target: {center: [33.414, 35.085], radius: 2.0}
    obstacles:
      - {center: [33.325, 23.514], radius: 2.0, velocity: [-0.326, -0.379]}
      - {center: [23.462, 31.982], radius: 2.0, velocity: [-0.326, -0.379]}
    oracle: {waypoints: [[13.282, 11.637], [33.414, 35.085]], planned_length: 30.9048, driven_length: 29.3635, optimal_time: 9.7878, step_limit: 59, oracle_steps: 30, min_clearance: 3.6499, buffer: 0.25}
    metrics: {closest_obstacle: 3.5348, average_visibility: 6.9108, dispersion: 1.152, characteristic_dimension: 9.0871, tortuosity: 1.0, score: 0.2467}
  - name: head_on-medium-025
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [12.953, 35.283], heading: -0.921}
    target: {center: [39.406, 14.513], radius: 2.0}
    obstacles:
      - {center: [26.204, 17.139], radius: 2.0, velocity: [-0.393, 0.309]}
      - {center: [34.233, 27.364], radius: 2.0, velocity: [-0.393, 0.309]}
    oracle: {waypoints: [[12.953, 35.283], [39.406, 14.513]], planned_length: 33.6326, driven_length: 32.4108, optimal_time: 10.8036, step_limit: 65, oracle_steps: 33, min_clearance: 3.9369, buffer: 0.25}
    metrics: {closest_obstacle: 4.0848, average_visibility: 6.9266, dispersion: 1.1324, characteristic_dimension: 9.2291, tortuosity: 1.0, score: 0.2232}
  - name: head_on-medium-026
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [19.855, 41.229], heading: -0.867}
    target: {center: [35.648, 10.81], radius: 2.0}
    obstacles:
      - {center: [23.511, 24.403], radius: 2.0, velocity: [-0.346, 0.666]}
      - {center: [27.195, 17.591], radius: 2.0, velocity: [-0.346, 0.666]}
      - {center: [32.386, 29.011], radius: 2.0, velocity: [-0.346, 0.666]}
      - {center: [36.07, 22.199], radius: 2.0, velocity: [-0.346, 0.666]}
    oracle: {waypoints: [[19.855, 41.229], [35.648, 10.81]], planned_length: 34.2744, driven_length: 32.4346, optimal_time: 10.8115, step_limit: 65, oracle_steps: 33, min_clearance: 2.4136, buffer: 1.0}
    metrics: {closest_obstacle: 2.3795, average_visibility: 6.6728, dispersion: 2.4173, characteristic_dimension: 6.0601, tortuosity: 1.0, score: 0.3822}
  - name: head_on-medium-027
    dim: 2
    family: head_on
    tier: medium
    step_limit: 60
    start: {position: [37.04, 6.59], heading: -2.755}
    target: {center: [6.002, 5.515], radius: 2.0}
    obstacles:
      - {center: [16.946, 12.288], radius: 2.0, velocity: [0.5, 0.017]}
      - {center: [17.396, 2.0], radius: 2.0, velocity: [0.5, 0.017]}
    oracle: {waypoints: [[37.04, 6.59], [6.002, 5.515]], planned_length: 31.0566, driven_length: 29.996, optimal_time: 9.9987, step_limit: 60, oracle_steps: 38, min_clearance: 1.8421, buffer: 1.0}
    metrics: {closest_obstacle: 1.9128, average_visibility: 6.7255, dispersion: 2.7619, characteristic_dimension: 6.3372, tortuosity: 1.0, score: 0.4012}
  - name: head_on-medium-028
    dim: 2
    family: head_on
    tier: medium
    step_limit: 62
    start: {position: [11.512, 25.528], heading: 0.697}
    target: {center: [41.894, 34.197], radius: 2.0}
    obstacles:
      - {center: [27.935, 26.228], radius: 2.0, velocity: [-0.962, -0.274]}
      - {center: [32.055, 26.16], radius: 2.0, velocity: [-0.962, -0.274]}
      - {center: [36.792, 28.465], radius: 2.0, velocity: [-0.962, -0.274]}
      - {center: [25.466, 34.883], radius: 2.0, velocity: [-0.962, -0.274]}
      - {center: [29.586, 34.814], radius: 2.0, velocity: [-0.962, -0.274]}
      - {center: [34.323, 37.12], radius: 2.0, velocity: [-0.962, -0.274]}
    oracle: {waypoints: [[11.512, 25.528], [41.894, 34.197]], planned_length: 31.5946, driven_length: 30.7164, optimal_time: 10.2388, step_limit: 62, oracle_steps: 41, min_clearance: 1.8061, buffer: 1.0}
    metrics: {closest_obstacle: 1.8388, average_visibility: 6.4749, dispersion: 1.9219, characteristic_dimension: 4.9429, tortuosity: 1.0, score: 0.4154}
  - name: head_on-medium-029
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [5.126, 35.567], heading: -0.38}
    target: {center: [38.272, 22.808], radius: 2.0}
    obstacles:
      - {center: [15.772, 26.952], radius: 2.0, velocity: [-0.933, 0.359]}
      - {center: [23.145, 24.46], radius: 2.0, velocity: [-0.933, 0.359]}
      - {center: [31.128, 21.594], radius: 2.0, velocity: [-0.933, 0.359]}
      - {center: [19.005, 35.351], radius: 2.0, velocity: [-0.933, 0.359]}
      - {center: [26.378, 32.86], radius: 2.0, velocity: [-0.933, 0.359]}
      - {center: [34.361, 29.994], radius: 2.0, velocity: [-0.933, 0.359]}
    oracle: {waypoints: [[5.126, 35.567], [38.272, 22.808]], planned_length: 35.5169, driven_length: 34.4878, optimal_time: 11.4959, step_limit: 69, oracle_steps: 54, min_clearance: 1.7015, buffer: 1.0}
    metrics: {closest_obstacle: 1.7202, average_visibility: 6.6503, dispersion: 2.1667, characteristic_dimension: 5.0063, tortuosity: 1.0, score: 0.4197}
  - name: head_on-medium-030
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [15.595, 9.997], heading: 1.402}
    target: {center: [16.021, 41.097], radius: 2.0}
    obstacles:
      - {center: [20.849, 27.726], radius: 2.0, velocity: [-0.01, -0.75]}
      - {center: [20.238, 31.764], radius: 2.0, velocity: [-0.01, -0.75]}
      - {center: [10.85, 27.862], radius: 2.0, velocity: [-0.01, -0.75]}
      - {center: [10.239, 31.901], radius: 2.0, velocity: [-0.01, -0.75]}
    oracle: {waypoints: [[15.595, 9.997], [16.021, 41.097]], planned_length: 31.1029, driven_length: 29.4766, optimal_time: 9.8255, step_limit: 59, oracle_steps: 30, min_clearance: 2.2282, buffer: 1.0}
    metrics: {closest_obstacle: 2.3477, average_visibility: 6.6501, dispersion: 1.6825, characteristic_dimension: 6.0014, tortuosity: 1.0, score: 0.3667}
  - name: head_on-medium-031
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [25.339, 39.315], heading: -1.557}
    target: {center: [40.359, 8.424], radius: 2.0}
    obstacles:
      - {center: [28.17, 24.918], radius: 2.0, velocity: [-0.437, 0.899]}
      - {center: [29.76, 19.077], radius: 2.0, velocity: [-0.437, 0.899]}
      - {center: [31.522, 14.94], radius: 2.0, velocity: [-0.437, 0.899]}
      - {center: [36.264, 28.854], radius: 2.0, velocity: [-0.437, 0.899]}
      - {center: [37.854, 23.013], radius: 2.0, velocity: [-0.437, 0.899]}
      - {center: [39.616, 18.875], radius: 2.0, velocity: [-0.437, 0.899]}
    oracle: {waypoints: [[25.339, 39.315], [40.359, 8.424]], planned_length: 34.349, driven_length: 33.0219, optimal_time: 11.0073, step_limit: 67, oracle_steps: 54, min_clearance: 1.7143, buffer: 1.0}
    metrics: {closest_obstacle: 1.7595, average_visibility: 6.6123, dispersion: 1.6115, characteristic_dimension: 5.0638, tortuosity: 1.0, score: 0.4044}
  - name: head_on-medium-032
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [29.652, 11.873], heading: 1.84}
    target: {center: [10.167, 41.28], radius: 2.0}
    obstacles:
      - {center: [26.324, 26.761], radius: 2.0, velocity: [0.552, -0.834]}
      - {center: [21.526, 32.948], radius: 2.0, velocity: [0.552, -0.834]}
      - {center: [17.572, 36.904], radius: 2.0, velocity: [0.552, -0.834]}
      - {center: [18.822, 21.79], radius: 2.0, velocity: [0.552, -0.834]}
      - {center: [14.023, 27.977], radius: 2.0, velocity: [0.552, -0.834]}
      - {center: [10.07, 31.933], radius: 2.0, velocity: [0.552, -0.834]}
    oracle: {waypoints: [[29.652, 11.873], [10.167, 41.28]], planned_length: 35.2766, driven_length: 34.1244, optimal_time: 11.3748, step_limit: 69, oracle_steps: 54, min_clearance: 1.5738, buffer: 1.0}
    metrics: {closest_obstacle: 1.5659, average_visibility: 6.5959, dispersion: 2.028, characteristic_dimension: 5.2426, tortuosity: 1.0, score: 0.4191}
  - name: head_on-medium-033
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [14.182, 35.057], heading: -0.915}
    target: {center: [37.443, 10.936], radius: 2.0}
    obstacles:
      - {center: [22.081, 21.228], radius: 2.0, velocity: [-0.694, 0.72]}
      - {center: [25.349, 16.935], radius: 2.0, velocity: [-0.694, 0.72]}
      - {center: [29.707, 12.417], radius: 2.0, velocity: [-0.694, 0.72]}
      - {center: [28.56, 27.475], radius: 2.0, velocity: [-0.694, 0.72]}
      - {center: [31.827, 23.182], radius: 2.0, velocity: [-0.694, 0.72]}
      - {center: [36.185, 18.665], radius: 2.0, velocity: [-0.694, 0.72]}
    oracle: {waypoints: [[14.182, 35.057], [37.443, 10.936]], planned_length: 33.5097, driven_length: 32.0905, optimal_time: 10.6968, step_limit: 65, oracle_steps: 43, min_clearance: 1.8924, buffer: 1.0}
    metrics: {closest_obstacle: 1.9204, average_visibility: 6.4726, dispersion: 2.6471, characteristic_dimension: 5.0083, tortuosity: 1.0, score: 0.4294}
  - name: head_on-medium-034
    dim: 2
    family: head_on
    tier: medium
    step_limit: 60
    start: {position: [43.024, 37.517], heading: -2.332}
    target: {center: [34.889, 7.612], radius: 2.0}
    obstacles:
      - {center: [34.747, 23.639], radius: 2.0, velocity: [0.262, 0.965]}
      - {center: [34.016, 20.757], radius: 2.0, velocity: [0.262, 0.965]}
      - {center: [32.2, 15.075], radius: 2.0, velocity: [0.262, 0.965]}
      - {center: [43.432, 21.277], radius: 2.0, velocity: [0.262, 0.965]}
      - {center: [42.701, 18.395], radius: 2.0, velocity: [0.262, 0.965]}
      - {center: [40.885, 12.713], radius: 2.0, velocity: [0.262, 0.965]}
    oracle: {waypoints: [[43.024, 37.517], [34.889, 7.612]], planned_length: 30.9917, driven_length: 29.9424, optimal_time: 9.9808, step_limit: 60, oracle_steps: 32, min_clearance: 2.3656, buffer: 1.0}
    metrics: {closest_obstacle: 2.2964, average_visibility: 6.4285, dispersion: 2.608, characteristic_dimension: 5.0941, tortuosity: 1.0, score: 0.4145}
  - name: head_on-medium-035
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [41.837, 28.551], heading: 2.768}
    target: {center: [9.957, 36.294], radius: 2.0}
    obstacles:
      - {center: [27.266, 36.321], radius: 2.0, velocity: [0.972, -0.236]}
      - {center: [23.949, 36.797], radius: 2.0, velocity: [0.972, -0.236]}
      - {center: [18.502, 37.865], radius: 2.0, velocity: [0.972, -0.236]}
      - {center: [25.142, 27.575], radius: 2.0, velocity: [0.972, -0.236]}
      - {center: [21.825, 28.051], radius: 2.0, velocity: [0.972, -0.236]}
      - {center: [16.378, 29.119], radius: 2.0, velocity: [0.972, -0.236]}
    oracle: {waypoints: [[41.837, 28.551], [9.957, 36.294]], planned_length: 32.8068, driven_length: 31.0857, optimal_time: 10.3619, step_limit: 63, oracle_steps: 58, min_clearance: 1.5281, buffer: 1.0}
    metrics: {closest_obstacle: 1.5605, average_visibility: 6.7539, dispersion: 1.1579, characteristic_dimension: 5.1822, tortuosity: 1.0, score: 0.3941}
  - name: head_on-medium-036
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [10.635, 35.803], heading: -0.715}
    target: {center: [36.05, 15.101], radius: 2.0}
    obstacles:
      - {center: [20.148, 18.526], radius: 2.0, velocity: [-0.388, 0.316]}
      - {center: [28.358, 28.605], radius: 2.0, velocity: [-0.388, 0.316]}
    oracle: {waypoints: [[10.635, 35.803], [36.05, 15.101]], planned_length: 32.7795, driven_length: 31.4957, optimal_time: 10.4986, step_limit: 63, oracle_steps: 32, min_clearance: 3.6174, buffer: 0.25}
    metrics: {closest_obstacle: 3.6131, average_visibility: 6.9175, dispersion: 1.1128, characteristic_dimension: 9.1573, tortuosity: 1.0, score: 0.2414}
  - name: head_on-medium-037
    dim: 2
    family: head_on
    tier: medium
    step_limit: 66
    start: {position: [29.526, 41.234], heading: -1.774}
    target: {center: [23.182, 8.15], radius: 2.0}
    obstacles:
      - {center: [22.158, 26.634], radius: 2.0, velocity: [0.188, 0.982]}
      - {center: [20.499, 21.203], radius: 2.0, velocity: [0.188, 0.982]}
      - {center: [19.958, 17.949], radius: 2.0, velocity: [0.188, 0.982]}
      - {center: [30.996, 24.939], radius: 2.0, velocity: [0.188, 0.982]}
      - {center: [29.338, 19.508], radius: 2.0, velocity: [0.188, 0.982]}
      - {center: [28.797, 16.254], radius: 2.0, velocity: [0.188, 0.982]}
    oracle: {waypoints: [[29.526, 41.234], [23.182, 8.15]], planned_length: 33.6868, driven_length: 32.6875, optimal_time: 10.8958, step_limit: 66, oracle_steps: 43, min_clearance: 1.9019, buffer: 1.0}
    metrics: {closest_obstacle: 1.9198, average_visibility: 6.5913, dispersion: 1.7353, characteristic_dimension: 5.2221, tortuosity: 1.0, score: 0.3994}
  - name: head_on-medium-038
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [42.519, 12.686], heading: -3.002}
    target: {center: [9.306, 13.562], radius: 2.0}
    obstacles:
      - {center: [24.572, 17.786], radius: 2.0, velocity: [0.75, -0.02]}
      - {center: [17.388, 17.423], radius: 2.0, velocity: [0.75, -0.02]}
      - {center: [24.308, 7.79], radius: 2.0, velocity: [0.75, -0.02]}
      - {center: [17.124, 7.426], radius: 2.0, velocity: [0.75, -0.02]}
    oracle: {waypoints: [[42.519, 12.686], [9.306, 13.562]], planned_length: 33.2246, driven_length: 31.2748, optimal_time: 10.4249, step_limit: 63, oracle_steps: 33, min_clearance: 2.1504, buffer: 1.0}
    metrics: {closest_obstacle: 2.0706, average_visibility: 6.6688, dispersion: 2.4328, characteristic_dimension: 6.0063, tortuosity: 1.0, score: 0.3949}
  - name: head_on-medium-039
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [5.418, 41.185], heading: -0.887}
    target: {center: [21.616, 10.085], radius: 2.0}
    obstacles:
      - {center: [8.294, 24.923], radius: 2.0, velocity: [-0.462, 0.887]}
      - {center: [12.1, 18.871], radius: 2.0, velocity: [-0.462, 0.887]}
      - {center: [13.776, 14.536], radius: 2.0, velocity: [-0.462, 0.887]}
      - {center: [16.276, 29.08], radius: 2.0, velocity: [-0.462, 0.887]}
      - {center: [20.083, 23.029], radius: 2.0, velocity: [-0.462, 0.887]}
      - {center: [21.758, 18.693], radius: 2.0, velocity: [-0.462, 0.887]}
    oracle: {waypoints: [[5.418, 41.185], [21.616, 10.085]], planned_length: 35.0654, driven_length: 33.1561, optimal_time: 11.052, step_limit: 67, oracle_steps: 42, min_clearance: 2.044, buffer: 1.0}
    metrics: {closest_obstacle: 2.0486, average_visibility: 6.4578, dispersion: 2.662, characteristic_dimension: 5.0471, tortuosity: 1.0, score: 0.4249}
  - name: head_on-medium-040
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [41.857, 18.064], heading: 2.162}
    target: {center: [14.516, 35.181], radius: 2.0}
    obstacles:
      - {center: [28.804, 33.448], radius: 2.0, velocity: [0.424, -0.265]}
      - {center: [21.906, 22.429], radius: 2.0, velocity: [0.424, -0.265]}
    oracle: {waypoints: [[41.857, 18.064], [14.516, 35.181]], planned_length: 32.2571, driven_length: 31.2371, optimal_time: 10.4124, step_limit: 63, oracle_steps: 32, min_clearance: 3.9067, buffer: 1.0}
    metrics: {closest_obstacle: 4.1167, average_visibility: 6.9236, dispersion: 1.1298, characteristic_dimension: 9.4579, tortuosity: 1.0, score: 0.2179}
  - name: head_on-medium-041
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [27.011, 41.452], heading: -2.237}
    target: {center: [11.041, 11.168], radius: 2.0}
    obstacles:
      - {center: [16.594, 30.433], radius: 2.0, velocity: [0.466, 0.885]}
      - {center: [13.152, 24.051], radius: 2.0, velocity: [0.466, 0.885]}
      - {center: [9.712, 19.912], radius: 2.0, velocity: [0.466, 0.885]}
      - {center: [24.555, 26.235], radius: 2.0, velocity: [0.466, 0.885]}
      - {center: [21.113, 19.852], radius: 2.0, velocity: [0.466, 0.885]}
      - {center: [17.673, 15.714], radius: 2.0, velocity: [0.466, 0.885]}
    oracle: {waypoints: [[27.011, 41.452], [11.041, 11.168]], planned_length: 34.2368, driven_length: 33.0685, optimal_time: 11.0228, step_limit: 67, oracle_steps: 53, min_clearance: 1.738, buffer: 1.0}
    metrics: {closest_obstacle: 1.7383, average_visibility: 6.6136, dispersion: 1.9855, characteristic_dimension: 5.0505, tortuosity: 1.0, score: 0.4147}
  - name: head_on-medium-042
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [19.231, 11.691], heading: 0.583}
    target: {center: [35.437, 39.482], radius: 2.0}
    obstacles:
      - {center: [30.635, 22.444], radius: 2.0, velocity: [-0.504, -0.864]}
      - {center: [32.48, 26.067], radius: 2.0, velocity: [-0.504, -0.864]}
      - {center: [35.956, 32.056], radius: 2.0, velocity: [-0.504, -0.864]}
      - {center: [22.86, 26.978], radius: 2.0, velocity: [-0.504, -0.864]}
      - {center: [24.706, 30.601], radius: 2.0, velocity: [-0.504, -0.864]}
      - {center: [28.182, 36.59], radius: 2.0, velocity: [-0.504, -0.864]}
    oracle: {waypoints: [[19.231, 11.691], [35.437, 39.482]], planned_length: 32.171, driven_length: 31.1654, optimal_time: 10.3885, step_limit: 63, oracle_steps: 33, min_clearance: 2.0861, buffer: 1.0}
    metrics: {closest_obstacle: 2.1923, average_visibility: 6.4161, dispersion: 2.7385, characteristic_dimension: 5.119, tortuosity: 1.0, score: 0.4214}
  - name: head_on-medium-043
    dim: 2
    family: head_on
    tier: medium
    step_limit: 66
    start: {position: [5.489, 18.69], heading: -0.276}
    target: {center: [39.329, 21.997], radius: 2.0}
    obstacles:
      - {center: [21.529, 15.916], radius: 2.0, velocity: [-0.746, -0.073]}
      - {center: [30.264, 15.333], radius: 2.0, velocity: [-0.746, -0.073]}
      - {center: [20.556, 25.868], radius: 2.0, velocity: [-0.746, -0.073]}
      - {center: [29.291, 25.286], radius: 2.0, velocity: [-0.746, -0.073]}
    oracle: {waypoints: [[5.489, 18.69], [39.329, 21.997]], planned_length: 34.0012, driven_length: 32.9036, optimal_time: 10.9679, step_limit: 66, oracle_steps: 34, min_clearance: 2.3663, buffer: 1.0}
    metrics: {closest_obstacle: 2.2519, average_visibility: 6.6666, dispersion: 2.5072, characteristic_dimension: 6.0729, tortuosity: 1.0, score: 0.389}
  - name: head_on-medium-044
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [41.333, 21.854], heading: 2.046}
    target: {center: [17.249, 44.814], radius: 2.0}
    obstacles:
      - {center: [33.024, 35.825], radius: 2.0, velocity: [0.724, -0.69]}
      - {center: [31.286, 38.051], radius: 2.0, velocity: [0.724, -0.69]}
      - {center: [25.044, 43.536], radius: 2.0, velocity: [0.724, -0.69]}
      - {center: [26.814, 29.31], radius: 2.0, velocity: [0.724, -0.69]}
      - {center: [25.076, 31.536], radius: 2.0, velocity: [0.724, -0.69]}
      - {center: [18.834, 37.022], radius: 2.0, velocity: [0.724, -0.69]}
    oracle: {waypoints: [[41.333, 21.854], [17.249, 44.814]], planned_length: 33.2746, driven_length: 32.1412, optimal_time: 10.7137, step_limit: 65, oracle_steps: 35, min_clearance: 2.1076, buffer: 1.0}
    metrics: {closest_obstacle: 2.2088, average_visibility: 6.4988, dispersion: 2.6519, characteristic_dimension: 5.0042, tortuosity: 1.0, score: 0.4184}
  - name: head_on-medium-045
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [38.857, 10.599], heading: 1.516}
    target: {center: [34.172, 42.644], radius: 2.0}
    obstacles:
      - {center: [41.512, 27.356], radius: 2.0, velocity: [0.108, -0.742]}
      - {center: [40.949, 32.69], radius: 2.0, velocity: [0.108, -0.742]}
      - {center: [31.617, 25.909], radius: 2.0, velocity: [0.108, -0.742]}
      - {center: [31.054, 31.243], radius: 2.0, velocity: [0.108, -0.742]}
    oracle: {waypoints: [[38.857, 10.599], [34.172, 42.644]], planned_length: 32.3857, driven_length: 31.4517, optimal_time: 10.4839, step_limit: 63, oracle_steps: 32, min_clearance: 2.8275, buffer: 1.0}
    metrics: {closest_obstacle: 2.7396, average_visibility: 6.6629, dispersion: 2.1374, characteristic_dimension: 6.1659, tortuosity: 1.0, score: 0.3604}
  - name: head_on-medium-046
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [19.716, 5.291], heading: 1.19}
    target: {center: [24.872, 38.621], radius: 2.0}
    obstacles:
      - {center: [27.921, 21.545], radius: 2.0, velocity: [-0.076, -0.494]}
      - {center: [15.074, 23.532], radius: 2.0, velocity: [-0.076, -0.494]}
    oracle: {waypoints: [[19.716, 5.291], [24.872, 38.621]], planned_length: 33.7264, driven_length: 32.4328, optimal_time: 10.8109, step_limit: 65, oracle_steps: 33, min_clearance: 3.5487, buffer: 1.0}
    metrics: {closest_obstacle: 3.6271, average_visibility: 6.9148, dispersion: 1.2059, characteristic_dimension: 9.4097, tortuosity: 1.0, score: 0.2387}
  - name: head_on-medium-047
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [43.219, 42.585], heading: -3.014}
    target: {center: [8.582, 41.454], radius: 2.0}
    obstacles:
      - {center: [22.179, 48.0], radius: 2.0, velocity: [0.5, 0.016]}
      - {center: [22.604, 35.887], radius: 2.0, velocity: [0.5, 0.016]}
    oracle: {waypoints: [[43.219, 42.585], [8.582, 41.454]], planned_length: 34.6555, driven_length: 33.4972, optimal_time: 11.1657, step_limit: 67, oracle_steps: 34, min_clearance: 3.9094, buffer: 1.0}
    metrics: {closest_obstacle: 3.8249, average_visibility: 6.8953, dispersion: 1.2429, characteristic_dimension: 7.8707, tortuosity: 1.0, score: 0.261}
  - name: head_on-medium-048
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [10.654, 32.577], heading: -0.504}
    target: {center: [34.269, 8.861], radius: 2.0}
    obstacles:
      - {center: [18.318, 18.653], radius: 2.0, velocity: [-0.529, 0.531]}
      - {center: [23.012, 13.459], radius: 2.0, velocity: [-0.529, 0.531]}
      - {center: [25.404, 25.709], radius: 2.0, velocity: [-0.529, 0.531]}
      - {center: [30.098, 20.515], radius: 2.0, velocity: [-0.529, 0.531]}
    oracle: {waypoints: [[10.654, 32.577], [34.269, 8.861]], planned_length: 33.4681, driven_length: 32.3861, optimal_time: 10.7954, step_limit: 65, oracle_steps: 33, min_clearance: 2.2269, buffer: 1.0}
    metrics: {closest_obstacle: 2.4001, average_visibility: 6.672, dispersion: 2.4, characteristic_dimension: 6.0039, tortuosity: 1.0, score: 0.382}
  - name: head_on-medium-049
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [12.012, 26.862], heading: 0.741}
    target: {center: [39.333, 41.49], radius: 2.0}
    obstacles:
      - {center: [28.287, 29.098], radius: 2.0, velocity: [-0.661, -0.354]}
      - {center: [35.76, 32.91], radius: 2.0, velocity: [-0.661, -0.354]}
      - {center: [23.567, 37.914], radius: 2.0, velocity: [-0.661, -0.354]}
      - {center: [31.04, 41.726], radius: 2.0, velocity: [-0.661, -0.354]}
    oracle: {waypoints: [[12.012, 26.862], [39.333, 41.49]], planned_length: 30.9906, driven_length: 29.3255, optimal_time: 9.7752, step_limit: 59, oracle_steps: 31, min_clearance: 1.9768, buffer: 1.0}
    metrics: {closest_obstacle: 2.1224, average_visibility: 6.637, dispersion: 2.624, characteristic_dimension: 6.0749, tortuosity: 1.0, score: 0.3974}
