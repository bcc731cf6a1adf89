layouts:
  - name: head_on-medium-000
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [13.264, 5.324], heading: 0.994}
    target: {center: [29.064, 33.95], radius: 2.0}
    obstacles:
      - {center: [24.84, 15.471], radius: 2.0, velocity: [-0.362, -0.657]}
      - {center: [28.733, 22.877], radius: 2.0, velocity: [-0.362, -0.657]}
      - {center: [16.085, 20.303], radius: 2.0, velocity: [-0.362, -0.657]}
      - {center: [19.978, 27.709], radius: 2.0, velocity: [-0.362, -0.657]}
    oracle: {waypoints: [[13.264, 5.324], [29.064, 33.95]], planned_length: 32.6969, driven_length: 31.4967, optimal_time: 10.4989, step_limit: 63, oracle_steps: 32, min_clearance: 2.6695, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7669, average_visibility: 6.66, dispersion: 2.7424, characteristic_dimension: 6.096, tortuosity: 1.0, trap_depth: 0.0, score: 0.3133}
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
    oracle: {waypoints: [[42.549, 19.864], [9.386, 8.269]], planned_length: 35.1316, driven_length: 33.4641, optimal_time: 11.1547, step_limit: 67, oracle_steps: 34, min_clearance: 2.0278, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1714, average_visibility: 6.6842, dispersion: 1.9155, characteristic_dimension: 6.0367, tortuosity: 1.0, trap_depth: 0.0, score: 0.3144}
  - name: head_on-medium-002
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [13.266, 9.71], heading: 1.587}
    target: {center: [15.152, 40.952], radius: 2.0}
    obstacles:
      - {center: [18.485, 24.848], radius: 2.0, velocity: [-0.045, -0.749]}
      - {center: [20.516, 31.596], radius: 2.0, velocity: [-0.045, -0.749]}
      - {center: [8.503, 25.45], radius: 2.0, velocity: [-0.045, -0.749]}
      - {center: [10.534, 32.199], radius: 2.0, velocity: [-0.045, -0.749]}
    oracle: {waypoints: [[13.266, 9.71], [15.152, 40.952]], planned_length: 31.2989, driven_length: 29.4966, optimal_time: 9.8322, step_limit: 59, oracle_steps: 30, min_clearance: 2.0161, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0874, average_visibility: 6.6388, dispersion: 2.6772, characteristic_dimension: 6.0511, tortuosity: 1.0, trap_depth: 0.0, score: 0.3337}
  - name: head_on-medium-003
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [6.191, 19.124], heading: 0.97}
    target: {center: [26.686, 43.34], radius: 2.0}
    obstacles:
      - {center: [20.418, 28.644], radius: 2.0, velocity: [-0.485, -0.572]}
      - {center: [23.372, 32.494], radius: 2.0, velocity: [-0.485, -0.572]}
      - {center: [12.785, 35.104], radius: 2.0, velocity: [-0.485, -0.572]}
      - {center: [15.739, 38.954], radius: 2.0, velocity: [-0.485, -0.572]}
    oracle: {waypoints: [[6.191, 19.124], [26.686, 43.34]], planned_length: 31.7247, driven_length: 30.4969, optimal_time: 10.1656, step_limit: 61, oracle_steps: 31, min_clearance: 2.5394, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4722, average_visibility: 6.6508, dispersion: 2.0312, characteristic_dimension: 6.0525, tortuosity: 1.0, trap_depth: 0.0, score: 0.3083}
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
    oracle: {waypoints: [[5.836, 5.406], [35.743, 7.855]], planned_length: 30.0071, driven_length: 29.0628, optimal_time: 9.6876, step_limit: 59, oracle_steps: 40, min_clearance: 1.5795, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.5854, average_visibility: 6.4451, dispersion: 2.9836, characteristic_dimension: 4.1393, tortuosity: 1.0, trap_depth: 0.0, score: 0.3889}
  - name: head_on-medium-005
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [31.567, 41.769], heading: -2.024}
    target: {center: [6.212, 19.719], radius: 2.0}
    obstacles:
      - {center: [16.165, 34.901], radius: 2.0, velocity: [0.566, 0.492]}
      - {center: [10.021, 28.654], radius: 2.0, velocity: [0.566, 0.492]}
      - {center: [22.727, 27.356], radius: 2.0, velocity: [0.566, 0.492]}
      - {center: [16.583, 21.108], radius: 2.0, velocity: [0.566, 0.492]}
    oracle: {waypoints: [[31.567, 41.769], [6.212, 19.719]], planned_length: 33.6018, driven_length: 32.2592, optimal_time: 10.7531, step_limit: 65, oracle_steps: 33, min_clearance: 2.3051, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2415, average_visibility: 6.6688, dispersion: 2.4853, characteristic_dimension: 6.0445, tortuosity: 1.0, trap_depth: 0.0, score: 0.3244}
  - name: head_on-medium-006
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [22.274, 38.783], heading: -0.824}
    target: {center: [39.7, 12.122], radius: 2.0}
    obstacles:
      - {center: [26.412, 24.009], radius: 2.0, velocity: [-0.41, 0.628]}
      - {center: [29.712, 17.514], radius: 2.0, velocity: [-0.41, 0.628]}
      - {center: [34.783, 29.48], radius: 2.0, velocity: [-0.41, 0.628]}
      - {center: [38.083, 22.985], radius: 2.0, velocity: [-0.41, 0.628]}
    oracle: {waypoints: [[22.274, 38.783], [39.7, 12.122]], planned_length: 31.8508, driven_length: 30.4703, optimal_time: 10.1568, step_limit: 61, oracle_steps: 31, min_clearance: 2.4404, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5971, average_visibility: 6.6509, dispersion: 2.6977, characteristic_dimension: 6.2818, tortuosity: 1.0, trap_depth: 0.0, score: 0.3149}
  - name: head_on-medium-007
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [41.157, 24.707], heading: 3.005}
    target: {center: [7.636, 29.744], radius: 2.0}
    obstacles:
      - {center: [23.69, 32.709], radius: 2.0, velocity: [0.742, -0.111]}
      - {center: [19.291, 32.948], radius: 2.0, velocity: [0.742, -0.111]}
      - {center: [22.204, 22.82], radius: 2.0, velocity: [0.742, -0.111]}
      - {center: [17.805, 23.059], radius: 2.0, velocity: [0.742, -0.111]}
    oracle: {waypoints: [[41.157, 24.707], [7.636, 29.744]], planned_length: 33.8973, driven_length: 32.4954, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 2.6859, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.679, average_visibility: 6.6786, dispersion: 1.7226, characteristic_dimension: 6.176, tortuosity: 1.0, trap_depth: 0.0, score: 0.293}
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
    oracle: {waypoints: [[40.207, 7.425], [23.186, 37.286]], planned_length: 34.3714, driven_length: 32.4808, optimal_time: 10.8269, step_limit: 65, oracle_steps: 33, min_clearance: 2.381, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4309, average_visibility: 6.675, dispersion: 2.2878, characteristic_dimension: 6.125, tortuosity: 1.0, trap_depth: 0.0, score: 0.3132}
  - name: head_on-medium-009
    dim: 2
    family: head_on
    tier: medium
    step_limit: 68
    start: {position: [11.318, 40.424], heading: -1.197}
    target: {center: [36.943, 16.611], radius: 2.0}
    obstacles:
      - {center: [20.054, 26.507], radius: 2.0, velocity: [-0.549, 0.511]}
      - {center: [26.736, 18.222], radius: 2.0, velocity: [-0.549, 0.511]}
      - {center: [26.861, 33.832], radius: 2.0, velocity: [-0.549, 0.511]}
      - {center: [33.543, 25.547], radius: 2.0, velocity: [-0.549, 0.511]}
    oracle: {waypoints: [[11.318, 40.424], [36.943, 16.611]], planned_length: 34.9814, driven_length: 33.8131, optimal_time: 11.271, step_limit: 68, oracle_steps: 35, min_clearance: 2.237, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2382, average_visibility: 6.6763, dispersion: 2.3972, characteristic_dimension: 6.0111, tortuosity: 1.0, trap_depth: 0.0, score: 0.323}
  - name: head_on-medium-010
    dim: 2
    family: head_on
    tier: medium
    step_limit: 62
    start: {position: [32.688, 31.154], heading: -2.524}
    target: {center: [11.308, 7.39], radius: 2.0}
    obstacles:
      - {center: [19.789, 23.205], radius: 2.0, velocity: [0.502, 0.558]}
      - {center: [12.407, 16.129], radius: 2.0, velocity: [0.502, 0.558]}
      - {center: [27.223, 16.516], radius: 2.0, velocity: [0.502, 0.558]}
      - {center: [19.841, 9.441], radius: 2.0, velocity: [0.502, 0.558]}
    oracle: {waypoints: [[32.688, 31.154], [11.308, 7.39]], planned_length: 31.9661, driven_length: 30.6462, optimal_time: 10.2154, step_limit: 62, oracle_steps: 32, min_clearance: 2.4804, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2778, average_visibility: 6.6604, dispersion: 2.5426, characteristic_dimension: 6.0286, tortuosity: 1.0, trap_depth: 0.0, score: 0.3249}
  - name: head_on-medium-011
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [15.872, 8.529], heading: 1.187}
    target: {center: [22.795, 38.878], radius: 2.0}
    obstacles:
      - {center: [23.614, 22.002], radius: 2.0, velocity: [-0.167, -0.731]}
      - {center: [25.293, 27.252], radius: 2.0, velocity: [-0.167, -0.731]}
      - {center: [13.864, 24.226], radius: 2.0, velocity: [-0.167, -0.731]}
      - {center: [15.544, 29.476], radius: 2.0, velocity: [-0.167, -0.731]}
    oracle: {waypoints: [[15.872, 8.529], [22.795, 38.878]], planned_length: 31.1286, driven_length: 29.4744, optimal_time: 9.8248, step_limit: 59, oracle_steps: 30, min_clearance: 2.7104, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5504, average_visibility: 6.6464, dispersion: 2.3175, characteristic_dimension: 6.2269, tortuosity: 1.0, trap_depth: 0.0, score: 0.3093}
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
    oracle: {waypoints: [[43.704, 9.756], [36.389, 42.922]], planned_length: 33.9631, driven_length: 33.0099, optimal_time: 11.0033, step_limit: 67, oracle_steps: 35, min_clearance: 2.0896, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.052, average_visibility: 6.6558, dispersion: 2.5839, characteristic_dimension: 6.2477, tortuosity: 1.0, trap_depth: 0.0, score: 0.3294}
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
    oracle: {waypoints: [[38.781, 35.119], [23.348, 9.054]], planned_length: 30.2913, driven_length: 28.4126, optimal_time: 9.4709, step_limit: 57, oracle_steps: 29, min_clearance: 2.2964, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4654, average_visibility: 6.6374, dispersion: 2.6829, characteristic_dimension: 6.1601, tortuosity: 1.0, trap_depth: 0.0, score: 0.3207}
  - name: head_on-medium-014
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [21.619, 44.806], heading: -1.163}
    target: {center: [34.747, 15.202], radius: 2.0}
    obstacles:
      - {center: [23.298, 26.964], radius: 2.0, velocity: [-0.304, 0.686]}
      - {center: [28.238, 19.634], radius: 2.0, velocity: [-0.304, 0.686]}
      - {center: [32.439, 31.018], radius: 2.0, velocity: [-0.304, 0.686]}
      - {center: [37.379, 23.688], radius: 2.0, velocity: [-0.304, 0.686]}
    oracle: {waypoints: [[21.619, 44.806], [34.747, 15.202]], planned_length: 32.3843, driven_length: 30.4954, optimal_time: 10.1651, step_limit: 61, oracle_steps: 31, min_clearance: 2.1418, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1534, average_visibility: 6.6421, dispersion: 2.687, characteristic_dimension: 6.0071, tortuosity: 1.0, trap_depth: 0.0, score: 0.3325}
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
    oracle: {waypoints: [[40.935, 13.361], [25.282, 44.298]], planned_length: 34.6715, driven_length: 33.8485, optimal_time: 11.2828, step_limit: 68, oracle_steps: 37, min_clearance: 1.9285, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2004, average_visibility: 6.6903, dispersion: 2.3857, characteristic_dimension: 6.0438, tortuosity: 1.0, trap_depth: 0.0, score: 0.3231}
  - name: head_on-medium-016
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [10.289, 11.888], heading: 0.423}
    target: {center: [38.428, 33.652], radius: 2.0}
    obstacles:
      - {center: [27.016, 19.583], radius: 2.0, velocity: [-0.593, -0.459]}
      - {center: [31.961, 22.183], radius: 2.0, velocity: [-0.593, -0.459]}
      - {center: [20.898, 27.493], radius: 2.0, velocity: [-0.593, -0.459]}
      - {center: [25.843, 30.094], radius: 2.0, velocity: [-0.593, -0.459]}
    oracle: {waypoints: [[10.289, 11.888], [38.428, 33.652]], planned_length: 35.5735, driven_length: 34.0325, optimal_time: 11.3442, step_limit: 69, oracle_steps: 35, min_clearance: 2.1628, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1487, average_visibility: 6.6857, dispersion: 2.0, characteristic_dimension: 6.1263, tortuosity: 1.0, trap_depth: 0.0, score: 0.3155}
  - name: head_on-medium-017
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [9.466, 40.361], heading: -1.93}
    target: {center: [14.727, 7.58], radius: 2.0}
    obstacles:
      - {center: [7.12, 21.292], radius: 2.0, velocity: [-0.119, 0.741]}
      - {center: [9.142, 16.055], radius: 2.0, velocity: [-0.119, 0.741]}
      - {center: [16.994, 22.877], radius: 2.0, velocity: [-0.119, 0.741]}
      - {center: [19.015, 17.64], radius: 2.0, velocity: [-0.119, 0.741]}
    oracle: {waypoints: [[9.466, 40.361], [14.727, 7.58]], planned_length: 33.2005, driven_length: 32.1105, optimal_time: 10.7035, step_limit: 65, oracle_steps: 35, min_clearance: 2.0631, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1724, average_visibility: 6.6835, dispersion: 2.0299, characteristic_dimension: 6.2019, tortuosity: 1.0, trap_depth: 0.0, score: 0.3143}
  - name: head_on-medium-018
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [9.804, 10.795], heading: 1.353}
    target: {center: [10.913, 44.097], radius: 2.0}
    obstacles:
      - {center: [16.211, 27.269], radius: 2.0, velocity: [-0.025, -0.75]}
      - {center: [16.015, 34.021], radius: 2.0, velocity: [-0.025, -0.75]}
      - {center: [6.216, 27.602], radius: 2.0, velocity: [-0.025, -0.75]}
      - {center: [6.021, 34.354], radius: 2.0, velocity: [-0.025, -0.75]}
    oracle: {waypoints: [[9.804, 10.795], [10.913, 44.097]], planned_length: 33.3205, driven_length: 31.4613, optimal_time: 10.4871, step_limit: 63, oracle_steps: 32, min_clearance: 2.0489, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1478, average_visibility: 6.6582, dispersion: 2.5333, characteristic_dimension: 6.0224, tortuosity: 1.0, trap_depth: 0.0, score: 0.3288}
  - name: head_on-medium-019
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [17.582, 39.599], heading: -0.971}
    target: {center: [25.909, 8.176], radius: 2.0}
    obstacles:
      - {center: [17.861, 22.4], radius: 2.0, velocity: [-0.192, 0.725]}
      - {center: [18.205, 14.069], radius: 2.0, velocity: [-0.192, 0.725]}
      - {center: [27.528, 24.962], radius: 2.0, velocity: [-0.192, 0.725]}
      - {center: [27.871, 16.63], radius: 2.0, velocity: [-0.192, 0.725]}
    oracle: {waypoints: [[17.582, 39.599], [25.909, 8.176]], planned_length: 32.5076, driven_length: 31.4948, optimal_time: 10.4983, step_limit: 63, oracle_steps: 44, min_clearance: 1.9893, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0643, average_visibility: 6.7172, dispersion: 1.9242, characteristic_dimension: 6.1406, tortuosity: 1.0, trap_depth: 0.0, score: 0.3155}
  - name: head_on-medium-020
    dim: 2
    family: head_on
    tier: medium
    step_limit: 68
    start: {position: [44.091, 32.067], heading: -2.967}
    target: {center: [11.593, 18.932], radius: 2.0}
    obstacles:
      - {center: [24.614, 30.56], radius: 2.0, velocity: [0.695, 0.281]}
      - {center: [19.0, 27.8], radius: 2.0, velocity: [0.695, 0.281]}
      - {center: [28.361, 21.289], radius: 2.0, velocity: [0.695, 0.281]}
      - {center: [22.747, 18.529], radius: 2.0, velocity: [0.695, 0.281]}
    oracle: {waypoints: [[44.091, 32.067], [11.593, 18.932]], planned_length: 35.0521, driven_length: 33.5758, optimal_time: 11.1919, step_limit: 68, oracle_steps: 43, min_clearance: 2.0455, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1016, average_visibility: 6.7045, dispersion: 2.0282, characteristic_dimension: 6.0029, tortuosity: 1.0, trap_depth: 0.0, score: 0.3189}
  - name: head_on-medium-021
    dim: 2
    family: head_on
    tier: medium
    step_limit: 57
    start: {position: [9.724, 41.379], heading: -0.091}
    target: {center: [39.037, 33.497], radius: 2.0}
    obstacles:
      - {center: [22.584, 33.113], radius: 2.0, velocity: [-0.724, 0.195]}
      - {center: [31.565, 29.4], radius: 2.0, velocity: [-0.724, 0.195]}
      - {center: [25.18, 42.77], radius: 2.0, velocity: [-0.724, 0.195]}
      - {center: [34.161, 39.057], radius: 2.0, velocity: [-0.724, 0.195]}
    oracle: {waypoints: [[9.724, 41.379], [39.037, 33.497]], planned_length: 30.3542, driven_length: 28.4507, optimal_time: 9.4836, step_limit: 57, oracle_steps: 30, min_clearance: 1.9821, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1071, average_visibility: 6.6393, dispersion: 2.7154, characteristic_dimension: 6.132, tortuosity: 1.0, trap_depth: 0.0, score: 0.3326}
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
    oracle: {waypoints: [[9.731, 11.231], [34.605, 30.415]], planned_length: 31.4124, driven_length: 30.1313, optimal_time: 10.0438, step_limit: 61, oracle_steps: 31, min_clearance: 2.5306, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.518, average_visibility: 6.6482, dispersion: 2.6457, characteristic_dimension: 6.1341, tortuosity: 1.0, trap_depth: 0.0, score: 0.3185}
  - name: head_on-medium-023
    dim: 2
    family: head_on
    tier: medium
    step_limit: 62
    start: {position: [33.886, 19.297], heading: -2.969}
    target: {center: [5.088, 5.004], radius: 2.0}
    obstacles:
      - {center: [19.039, 17.053], radius: 2.0, velocity: [0.672, 0.333]}
      - {center: [11.113, 12.48], radius: 2.0, velocity: [0.672, 0.333]}
      - {center: [23.485, 8.095], radius: 2.0, velocity: [0.672, 0.333]}
      - {center: [15.558, 3.522], radius: 2.0, velocity: [0.672, 0.333]}
    oracle: {waypoints: [[33.886, 19.297], [5.088, 5.004]], planned_length: 32.1499, driven_length: 30.6438, optimal_time: 10.2146, step_limit: 62, oracle_steps: 35, min_clearance: 1.9453, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0133, average_visibility: 6.6385, dispersion: 2.7846, characteristic_dimension: 6.0385, tortuosity: 1.0, trap_depth: 0.0, score: 0.3384}
  - name: head_on-medium-024
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [13.282, 11.637], heading: 1.141}
    target: {center: [33.414, 35.085], radius: 2.0}
    obstacles:
      - {center: [28.615, 20.924], radius: 2.0, velocity: [-0.489, -0.569]}
      - {center: [30.297, 23.624], radius: 2.0, velocity: [-0.489, -0.569]}
      - {center: [21.028, 27.438], radius: 2.0, velocity: [-0.489, -0.569]}
      - {center: [22.71, 30.138], radius: 2.0, velocity: [-0.489, -0.569]}
    oracle: {waypoints: [[13.282, 11.637], [33.414, 35.085]], planned_length: 30.9048, driven_length: 29.3886, optimal_time: 9.7962, step_limit: 59, oracle_steps: 30, min_clearance: 2.4452, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4187, average_visibility: 6.6772, dispersion: 1.616, characteristic_dimension: 6.0236, tortuosity: 1.0, trap_depth: 0.0, score: 0.301}
  - name: head_on-medium-025
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [12.953, 35.283], heading: -0.926}
    target: {center: [39.406, 14.513], radius: 2.0}
    obstacles:
      - {center: [22.788, 20.583], radius: 2.0, velocity: [-0.59, 0.463]}
      - {center: [30.293, 15.884], radius: 2.0, velocity: [-0.59, 0.463]}
      - {center: [28.964, 28.449], radius: 2.0, velocity: [-0.59, 0.463]}
      - {center: [36.469, 23.749], radius: 2.0, velocity: [-0.59, 0.463]}
    oracle: {waypoints: [[12.953, 35.283], [39.406, 14.513]], planned_length: 33.6326, driven_length: 32.4066, optimal_time: 10.8022, step_limit: 65, oracle_steps: 33, min_clearance: 2.438, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5113, average_visibility: 6.6733, dispersion: 2.4559, characteristic_dimension: 6.111, tortuosity: 1.0, trap_depth: 0.0, score: 0.3145}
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
    oracle: {waypoints: [[19.855, 41.229], [35.648, 10.81]], planned_length: 34.2744, driven_length: 32.4346, optimal_time: 10.8115, step_limit: 65, oracle_steps: 33, min_clearance: 2.4136, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3795, average_visibility: 6.6728, dispersion: 2.4173, characteristic_dimension: 6.0601, tortuosity: 1.0, trap_depth: 0.0, score: 0.3185}
  - name: head_on-medium-027
    dim: 2
    family: head_on
    tier: medium
    step_limit: 60
    start: {position: [37.04, 6.59], heading: -2.909}
    target: {center: [6.002, 5.515], radius: 2.0}
    obstacles:
      - {center: [20.957, 10.363], radius: 2.0, velocity: [0.75, 0.026]}
      - {center: [14.071, 11.051], radius: 2.0, velocity: [0.75, 0.026]}
      - {center: [21.304, 2.0], radius: 2.0, velocity: [0.75, 0.026]}
      - {center: [14.418, 2.0], radius: 2.0, velocity: [0.75, 0.026]}
    oracle: {waypoints: [[37.04, 6.59], [6.002, 5.515]], planned_length: 31.0566, driven_length: 29.958, optimal_time: 9.986, step_limit: 60, oracle_steps: 45, min_clearance: 1.8082, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 1.8099, average_visibility: 6.541, dispersion: 3.2381, characteristic_dimension: 4.3894, tortuosity: 1.0, trap_depth: 0.0, score: 0.3813}
  - name: head_on-medium-028
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [11.512, 25.528], heading: 0.001}
    target: {center: [41.894, 34.197], radius: 2.0}
    obstacles:
      - {center: [30.01, 26.218], radius: 2.0, velocity: [-0.721, -0.206]}
      - {center: [35.676, 27.917], radius: 2.0, velocity: [-0.721, -0.206]}
      - {center: [27.266, 35.834], radius: 2.0, velocity: [-0.721, -0.206]}
      - {center: [32.932, 37.533], radius: 2.0, velocity: [-0.721, -0.206]}
    oracle: {waypoints: [[11.512, 25.528], [41.894, 34.197]], planned_length: 31.5946, driven_length: 30.3917, optimal_time: 10.1306, step_limit: 61, oracle_steps: 31, min_clearance: 2.1886, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3353, average_visibility: 6.6466, dispersion: 2.3281, characteristic_dimension: 6.1031, tortuosity: 1.0, trap_depth: 0.0, score: 0.3179}
  - name: head_on-medium-029
    dim: 2
    family: head_on
    tier: medium
    step_limit: 69
    start: {position: [5.126, 35.567], heading: -0.049}
    target: {center: [38.272, 22.808], radius: 2.0}
    obstacles:
      - {center: [16.295, 26.876], radius: 2.0, velocity: [-0.7, 0.269]}
      - {center: [26.958, 22.11], radius: 2.0, velocity: [-0.7, 0.269]}
      - {center: [19.887, 36.208], radius: 2.0, velocity: [-0.7, 0.269]}
      - {center: [30.551, 31.442], radius: 2.0, velocity: [-0.7, 0.269]}
    oracle: {waypoints: [[5.126, 35.567], [38.272, 22.808]], planned_length: 35.5169, driven_length: 34.3514, optimal_time: 11.4505, step_limit: 69, oracle_steps: 35, min_clearance: 1.8495, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1021, average_visibility: 6.677, dispersion: 2.4444, characteristic_dimension: 6.006, tortuosity: 1.0, trap_depth: 0.0, score: 0.3282}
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
    oracle: {waypoints: [[15.595, 9.997], [16.021, 41.097]], planned_length: 31.1029, driven_length: 29.4766, optimal_time: 9.8255, step_limit: 59, oracle_steps: 30, min_clearance: 2.2282, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3477, average_visibility: 6.6501, dispersion: 1.6825, characteristic_dimension: 6.0014, tortuosity: 1.0, trap_depth: 0.0, score: 0.3056}
  - name: head_on-medium-031
    dim: 2
    family: head_on
    tier: medium
    step_limit: 66
    start: {position: [25.339, 39.315], heading: -1.314}
    target: {center: [40.359, 8.424], radius: 2.0}
    obstacles:
      - {center: [26.668, 22.973], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [32.1, 15.692], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [35.661, 27.346], radius: 2.0, velocity: [-0.328, 0.674]}
      - {center: [41.093, 20.065], radius: 2.0, velocity: [-0.328, 0.674]}
    oracle: {waypoints: [[25.339, 39.315], [40.359, 8.424]], planned_length: 34.349, driven_length: 32.7302, optimal_time: 10.9101, step_limit: 66, oracle_steps: 37, min_clearance: 1.9513, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.048, average_visibility: 6.687, dispersion: 2.3165, characteristic_dimension: 6.0329, tortuosity: 1.0, trap_depth: 0.0, score: 0.3265}
  - name: head_on-medium-032
    dim: 2
    family: head_on
    tier: medium
    step_limit: 68
    start: {position: [29.652, 11.873], heading: 1.964}
    target: {center: [10.167, 41.28], radius: 2.0}
    obstacles:
      - {center: [25.202, 27.366], radius: 2.0, velocity: [0.414, -0.625]}
      - {center: [19.651, 37.738], radius: 2.0, velocity: [0.414, -0.625]}
      - {center: [16.866, 21.843], radius: 2.0, velocity: [0.414, -0.625]}
      - {center: [11.315, 32.215], radius: 2.0, velocity: [0.414, -0.625]}
    oracle: {waypoints: [[29.652, 11.873], [10.167, 41.28]], planned_length: 35.2766, driven_length: 33.6594, optimal_time: 11.2198, step_limit: 68, oracle_steps: 35, min_clearance: 2.0746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.052, average_visibility: 6.6825, dispersion: 2.3077, characteristic_dimension: 6.3022, tortuosity: 1.0, trap_depth: 0.0, score: 0.3222}
  - name: head_on-medium-033
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [14.182, 35.057], heading: -0.825}
    target: {center: [37.443, 10.936], radius: 2.0}
    obstacles:
      - {center: [23.008, 19.734], radius: 2.0, velocity: [-0.521, 0.54]}
      - {center: [28.494, 13.858], radius: 2.0, velocity: [-0.521, 0.54]}
      - {center: [30.207, 26.675], radius: 2.0, velocity: [-0.521, 0.54]}
      - {center: [35.692, 20.8], radius: 2.0, velocity: [-0.521, 0.54]}
    oracle: {waypoints: [[14.182, 35.057], [37.443, 10.936]], planned_length: 33.5097, driven_length: 32.4955, optimal_time: 10.8318, step_limit: 65, oracle_steps: 33, min_clearance: 2.3056, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2862, average_visibility: 6.6703, dispersion: 2.4559, characteristic_dimension: 6.0035, tortuosity: 1.0, trap_depth: 0.0, score: 0.323}
  - name: head_on-medium-034
    dim: 2
    family: head_on
    tier: medium
    step_limit: 59
    start: {position: [43.024, 37.517], heading: -1.728}
    target: {center: [34.889, 7.612], radius: 2.0}
    obstacles:
      - {center: [34.166, 21.951], radius: 2.0, velocity: [0.197, 0.724]}
      - {center: [32.627, 17.748], radius: 2.0, velocity: [0.197, 0.724]}
      - {center: [43.815, 19.326], radius: 2.0, velocity: [0.197, 0.724]}
      - {center: [42.276, 15.124], radius: 2.0, velocity: [0.197, 0.724]}
    oracle: {waypoints: [[43.024, 37.517], [34.889, 7.612]], planned_length: 30.9917, driven_length: 29.4958, optimal_time: 9.8319, step_limit: 59, oracle_steps: 30, min_clearance: 2.3976, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4613, average_visibility: 6.6448, dispersion: 1.888, characteristic_dimension: 6.1258, tortuosity: 1.0, trap_depth: 0.0, score: 0.3046}
  - name: head_on-medium-035
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [41.837, 28.551], heading: -3.009}
    target: {center: [9.957, 36.294], radius: 2.0}
    obstacles:
      - {center: [25.576, 37.821], radius: 2.0, velocity: [0.729, -0.177]}
      - {center: [20.582, 38.459], radius: 2.0, velocity: [0.729, -0.177]}
      - {center: [23.215, 28.103], radius: 2.0, velocity: [0.729, -0.177]}
      - {center: [18.222, 28.742], radius: 2.0, velocity: [0.729, -0.177]}
    oracle: {waypoints: [[41.837, 28.551], [9.957, 36.294]], planned_length: 32.8068, driven_length: 31.2959, optimal_time: 10.432, step_limit: 63, oracle_steps: 32, min_clearance: 2.7367, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6122, average_visibility: 6.6659, dispersion: 1.9699, characteristic_dimension: 6.1938, tortuosity: 1.0, trap_depth: 0.0, score: 0.3002}
  - name: head_on-medium-036
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [10.635, 35.803], heading: -1.039}
    target: {center: [36.05, 15.101], radius: 2.0}
    obstacles:
      - {center: [19.18, 22.316], radius: 2.0, velocity: [-0.582, 0.474]}
      - {center: [24.094, 18.284], radius: 2.0, velocity: [-0.582, 0.474]}
      - {center: [25.496, 30.069], radius: 2.0, velocity: [-0.582, 0.474]}
      - {center: [30.409, 26.038], radius: 2.0, velocity: [-0.582, 0.474]}
    oracle: {waypoints: [[10.635, 35.803], [36.05, 15.101]], planned_length: 32.7795, driven_length: 31.3133, optimal_time: 10.4378, step_limit: 63, oracle_steps: 32, min_clearance: 2.7757, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9177, average_visibility: 6.6675, dispersion: 2.391, characteristic_dimension: 6.0861, tortuosity: 1.0, trap_depth: 0.0, score: 0.3013}
  - name: head_on-medium-037
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [29.526, 41.234], heading: -2.071}
    target: {center: [23.182, 8.15], radius: 2.0}
    obstacles:
      - {center: [20.649, 25.026], radius: 2.0, velocity: [0.141, 0.737]}
      - {center: [19.721, 16.581], radius: 2.0, velocity: [0.141, 0.737]}
      - {center: [30.47, 23.143], radius: 2.0, velocity: [0.141, 0.737]}
      - {center: [29.542, 14.697], radius: 2.0, velocity: [0.141, 0.737]}
    oracle: {waypoints: [[29.526, 41.234], [23.182, 8.15]], planned_length: 33.6868, driven_length: 32.3601, optimal_time: 10.7867, step_limit: 65, oracle_steps: 33, min_clearance: 2.3382, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.332, average_visibility: 6.6722, dispersion: 2.5, characteristic_dimension: 6.3001, tortuosity: 1.0, trap_depth: 0.0, score: 0.318}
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
    oracle: {waypoints: [[42.519, 12.686], [9.306, 13.562]], planned_length: 33.2246, driven_length: 31.2748, optimal_time: 10.4249, step_limit: 63, oracle_steps: 33, min_clearance: 2.1504, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.0706, average_visibility: 6.6688, dispersion: 2.4328, characteristic_dimension: 6.0063, tortuosity: 1.0, trap_depth: 0.0, score: 0.3291}
  - name: head_on-medium-039
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [5.418, 41.185], heading: -1.028}
    target: {center: [21.616, 10.085], radius: 2.0}
    obstacles:
      - {center: [9.321, 23.343], radius: 2.0, velocity: [-0.346, 0.665]}
      - {center: [13.654, 13.549], radius: 2.0, velocity: [-0.346, 0.665]}
      - {center: [18.191, 27.963], radius: 2.0, velocity: [-0.346, 0.665]}
      - {center: [22.523, 18.168], radius: 2.0, velocity: [-0.346, 0.665]}
    oracle: {waypoints: [[5.418, 41.185], [21.616, 10.085]], planned_length: 35.0654, driven_length: 33.4966, optimal_time: 11.1655, step_limit: 67, oracle_steps: 34, min_clearance: 2.526, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5419, average_visibility: 6.6789, dispersion: 2.5634, characteristic_dimension: 6.0609, tortuosity: 1.0, trap_depth: 0.0, score: 0.3164}
  - name: head_on-medium-040
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [41.857, 18.064], heading: 2.668}
    target: {center: [14.516, 35.181], radius: 2.0}
    obstacles:
      - {center: [31.702, 31.267], radius: 2.0, velocity: [0.636, -0.398]}
      - {center: [23.822, 35.292], radius: 2.0, velocity: [0.636, -0.398]}
      - {center: [26.396, 22.792], radius: 2.0, velocity: [0.636, -0.398]}
      - {center: [18.516, 26.816], radius: 2.0, velocity: [0.636, -0.398]}
    oracle: {waypoints: [[41.857, 18.064], [14.516, 35.181]], planned_length: 32.2571, driven_length: 30.4968, optimal_time: 10.1656, step_limit: 61, oracle_steps: 31, min_clearance: 2.2918, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1963, average_visibility: 6.6483, dispersion: 2.626, characteristic_dimension: 6.2231, tortuosity: 1.0, trap_depth: 0.0, score: 0.3265}
  - name: head_on-medium-041
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [27.011, 41.452], heading: -1.868}
    target: {center: [11.041, 11.168], radius: 2.0}
    obstacles:
      - {center: [15.518, 29.528], radius: 2.0, velocity: [0.35, 0.663]}
      - {center: [10.471, 19.893], radius: 2.0, velocity: [0.35, 0.663]}
      - {center: [24.363, 24.864], radius: 2.0, velocity: [0.35, 0.663]}
      - {center: [19.316, 15.229], radius: 2.0, velocity: [0.35, 0.663]}
    oracle: {waypoints: [[27.011, 41.452], [11.041, 11.168]], planned_length: 34.2368, driven_length: 32.4593, optimal_time: 10.8198, step_limit: 65, oracle_steps: 33, min_clearance: 2.466, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.571, average_visibility: 6.6793, dispersion: 2.4203, characteristic_dimension: 6.0661, tortuosity: 1.0, trap_depth: 0.0, score: 0.3125}
  - name: head_on-medium-042
    dim: 2
    family: head_on
    tier: medium
    step_limit: 61
    start: {position: [19.231, 11.691], heading: 1.198}
    target: {center: [35.437, 39.482], radius: 2.0}
    obstacles:
      - {center: [31.183, 23.881], radius: 2.0, velocity: [-0.378, -0.648]}
      - {center: [34.899, 28.763], radius: 2.0, velocity: [-0.378, -0.648]}
      - {center: [22.544, 28.919], radius: 2.0, velocity: [-0.378, -0.648]}
      - {center: [26.26, 33.801], radius: 2.0, velocity: [-0.378, -0.648]}
    oracle: {waypoints: [[19.231, 11.691], [35.437, 39.482]], planned_length: 32.171, driven_length: 30.4769, optimal_time: 10.159, step_limit: 61, oracle_steps: 31, min_clearance: 2.0815, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1938, average_visibility: 6.6511, dispersion: 2.4769, characteristic_dimension: 6.1458, tortuosity: 1.0, trap_depth: 0.0, score: 0.3246}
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
    oracle: {waypoints: [[5.489, 18.69], [39.329, 21.997]], planned_length: 34.0012, driven_length: 32.9036, optimal_time: 10.9679, step_limit: 66, oracle_steps: 34, min_clearance: 2.3663, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2519, average_visibility: 6.6666, dispersion: 2.5072, characteristic_dimension: 6.0729, tortuosity: 1.0, trap_depth: 0.0, score: 0.3242}
  - name: head_on-medium-044
    dim: 2
    family: head_on
    tier: medium
    step_limit: 63
    start: {position: [41.333, 21.854], heading: 2.228}
    target: {center: [17.249, 44.814], radius: 2.0}
    obstacles:
      - {center: [31.677, 37.059], radius: 2.0, velocity: [0.543, -0.518]}
      - {center: [29.013, 40.339], radius: 2.0, velocity: [0.543, -0.518]}
      - {center: [24.776, 29.821], radius: 2.0, velocity: [0.543, -0.518]}
      - {center: [22.113, 33.101], radius: 2.0, velocity: [0.543, -0.518]}
    oracle: {waypoints: [[41.333, 21.854], [17.249, 44.814]], planned_length: 33.2746, driven_length: 31.4787, optimal_time: 10.4929, step_limit: 63, oracle_steps: 32, min_clearance: 2.3895, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.3413, average_visibility: 6.6589, dispersion: 1.7778, characteristic_dimension: 6.0045, tortuosity: 1.0, trap_depth: 0.0, score: 0.3075}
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
    oracle: {waypoints: [[38.857, 10.599], [34.172, 42.644]], planned_length: 32.3857, driven_length: 31.4517, optimal_time: 10.4839, step_limit: 63, oracle_steps: 32, min_clearance: 2.8275, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7396, average_visibility: 6.6629, dispersion: 2.1374, characteristic_dimension: 6.1659, tortuosity: 1.0, trap_depth: 0.0, score: 0.3004}
  - name: head_on-medium-046
    dim: 2
    family: head_on
    tier: medium
    step_limit: 65
    start: {position: [19.716, 5.291], heading: 0.963}
    target: {center: [24.872, 38.621], radius: 2.0}
    obstacles:
      - {center: [27.328, 18.946], radius: 2.0, velocity: [-0.115, -0.741]}
      - {center: [29.63, 31.067], radius: 2.0, velocity: [-0.115, -0.741]}
      - {center: [17.446, 20.475], radius: 2.0, velocity: [-0.115, -0.741]}
      - {center: [19.748, 32.596], radius: 2.0, velocity: [-0.115, -0.741]}
    oracle: {waypoints: [[19.716, 5.291], [24.872, 38.621]], planned_length: 33.7264, driven_length: 32.1909, optimal_time: 10.7303, step_limit: 65, oracle_steps: 33, min_clearance: 2.0746, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1463, average_visibility: 6.6617, dispersion: 2.5882, characteristic_dimension: 6.1862, tortuosity: 1.0, trap_depth: 0.0, score: 0.3274}
  - name: head_on-medium-047
    dim: 2
    family: head_on
    tier: medium
    step_limit: 67
    start: {position: [43.219, 42.585], heading: 3.131}
    target: {center: [8.582, 41.454], radius: 2.0}
    obstacles:
      - {center: [26.659, 46.865], radius: 2.0, velocity: [0.75, 0.024]}
      - {center: [19.259, 46.01], radius: 2.0, velocity: [0.75, 0.024]}
      - {center: [26.985, 36.87], radius: 2.0, velocity: [0.75, 0.024]}
      - {center: [19.585, 36.015], radius: 2.0, velocity: [0.75, 0.024]}
    oracle: {waypoints: [[43.219, 42.585], [8.582, 41.454]], planned_length: 34.6555, driven_length: 33.4961, optimal_time: 11.1654, step_limit: 67, oracle_steps: 34, min_clearance: 2.157, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.2025, average_visibility: 6.6784, dispersion: 2.4143, characteristic_dimension: 6.0104, tortuosity: 1.0, trap_depth: 0.0, score: 0.3244}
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
    oracle: {waypoints: [[10.654, 32.577], [34.269, 8.861]], planned_length: 33.4681, driven_length: 32.3861, optimal_time: 10.7954, step_limit: 65, oracle_steps: 33, min_clearance: 2.2269, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.4001, average_visibility: 6.672, dispersion: 2.4, characteristic_dimension: 6.0039, tortuosity: 1.0, trap_depth: 0.0, score: 0.3184}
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
    oracle: {waypoints: [[12.012, 26.862], [39.333, 41.49]], planned_length: 30.9906, driven_length: 29.3255, optimal_time: 9.7752, step_limit: 59, oracle_steps: 31, min_clearance: 1.9768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.1224, average_visibility: 6.637, dispersion: 2.624, characteristic_dimension: 6.0749, tortuosity: 1.0, trap_depth: 0.0, score: 0.3312}
