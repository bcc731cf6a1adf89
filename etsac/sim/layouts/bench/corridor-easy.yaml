layouts:
  - name: corridor-easy-000
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [38.116, 20.289], heading: -3.09}
    target: {center: [5.535, 14.187], radius: 2.0}
    obstacles:
      - {center: [18.422, 23.388], radius: 1.683}
      - {center: [27.439, 17.336], radius: 2.293}
      - {center: [19.363, 12.407], radius: 2.238}
      - {center: [27.403, 24.204], radius: 1.513}
    oracle: {waypoints: [[38.116, 20.289], [29.625, 12.875], [20.625, 7.625], [18.125, 7.625], [5.535, 14.187]], planned_length: 38.3891, driven_length: 37.4002, optimal_time: 12.4667, step_limit: 75, oracle_steps: 39, min_clearance: 2.4836, buffer: 1.0}
    metrics: {closest_obstacle: 2.5051, average_visibility: 6.6378, dispersion: 2.0, characteristic_dimension: 9.5127, tortuosity: 1.1581, score: 0.3327}
  - name: corridor-easy-001
    dim: 2
    family: corridor
    tier: easy
    step_limit: 68
    start: {position: [6.631, 38.479], heading: -1.0}
    target: {center: [34.203, 21.929], radius: 2.0}
    obstacles:
      - {center: [25.097, 26.02], radius: 2.972}
      - {center: [17.238, 24.544], radius: 1.586}
      - {center: [16.369, 35.9], radius: 1.608}
    oracle: {waypoints: [[6.631, 38.479], [15.125, 31.625], [26.125, 31.625], [28.625, 30.375], [34.125, 23.625], [34.203, 21.929]], planned_length: 35.1144, driven_length: 33.7631, optimal_time: 11.2544, step_limit: 68, oracle_steps: 35, min_clearance: 2.2293, buffer: 1.0}
    metrics: {closest_obstacle: 2.5002, average_visibility: 6.5599, dispersion: 2.6338, characteristic_dimension: 8.2902, tortuosity: 1.0919, score: 0.3627}
  - name: corridor-easy-002
    dim: 2
    family: corridor
    tier: easy
    step_limit: 74
    start: {position: [7.903, 11.446], heading: 0.246}
    target: {center: [36.888, 29.178], radius: 2.0}
    obstacles:
      - {center: [23.585, 27.492], radius: 2.038}
      - {center: [32.548, 18.435], radius: 2.198}
      - {center: [14.883, 22.014], radius: 2.078}
      - {center: [16.769, 14.56], radius: 1.954}
    oracle: {waypoints: [[7.903, 11.446], [17.125, 9.875], [19.125, 10.625], [27.875, 19.125], [28.125, 20.375], [29.625, 22.375], [36.888, 29.178]], planned_length: 37.416, driven_length: 36.6626, optimal_time: 12.2209, step_limit: 74, oracle_steps: 38, min_clearance: 1.8991, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.6528, dispersion: 2.1987, characteristic_dimension: 8.5098, tortuosity: 1.1012, score: 0.3465}
  - name: corridor-easy-003
    dim: 2
    family: corridor
    tier: easy
    step_limit: 82
    start: {position: [39.618, 40.394], heading: -2.579}
    target: {center: [12.981, 18.123], radius: 2.0}
    obstacles:
      - {center: [28.169, 36.226], radius: 1.578}
      - {center: [29.828, 23.395], radius: 1.645}
      - {center: [22.036, 18.061], radius: 2.313}
      - {center: [35.239, 32.947], radius: 2.575}
      - {center: [14.199, 25.236], radius: 2.623}
    oracle: {waypoints: [[39.618, 40.394], [27.125, 40.375], [25.375, 39.375], [19.375, 30.625], [19.375, 23.875], [18.375, 22.125], [14.125, 18.125], [12.981, 18.123]], planned_length: 40.864, driven_length: 40.9539, optimal_time: 13.6513, step_limit: 82, oracle_steps: 43, min_clearance: 2.418, buffer: 1.0}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.5393, dispersion: 2.8727, characteristic_dimension: 5.7013, tortuosity: 1.1769, score: 0.4294}
  - name: corridor-easy-004
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [8.884, 35.486], heading: -0.089}
    target: {center: [41.298, 36.288], radius: 2.0}
    obstacles:
      - {center: [27.893, 36.867], radius: 2.128}
      - {center: [34.958, 32.487], radius: 2.807}
      - {center: [21.868, 32.67], radius: 1.6}
    oracle: {waypoints: [[8.884, 35.486], [27.375, 41.625], [29.625, 41.375], [41.298, 36.288]], planned_length: 34.4806, driven_length: 34.001, optimal_time: 11.3337, step_limit: 69, oracle_steps: 35, min_clearance: 2.5193, buffer: 1.0}
    metrics: {closest_obstacle: 2.5438, average_visibility: 6.6685, dispersion: 2.2734, characteristic_dimension: 9.5581, tortuosity: 1.0634, score: 0.321}
  - name: corridor-easy-005
    dim: 2
    family: corridor
    tier: easy
    step_limit: 79
    start: {position: [38.923, 20.334], heading: -3.01}
    target: {center: [8.212, 13.421], radius: 2.0}
    obstacles:
      - {center: [29.518, 14.923], radius: 2.937}
      - {center: [15.768, 10.983], radius: 2.131}
      - {center: [24.777, 23.313], radius: 1.741}
      - {center: [16.269, 19.674], radius: 2.44}
    oracle: {waypoints: [[38.923, 20.334], [25.875, 27.625], [23.625, 27.625], [13.875, 24.125], [12.375, 22.875], [8.125, 14.875], [8.212, 13.421]], planned_length: 40.024, driven_length: 39.0594, optimal_time: 13.0198, step_limit: 79, oracle_steps: 41, min_clearance: 2.3144, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.649, dispersion: 2.3827, characteristic_dimension: 9.5133, tortuosity: 1.2714, score: 0.3575}
  - name: corridor-easy-006
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [38.388, 18.791], heading: 2.187}
    target: {center: [10.836, 39.868], radius: 2.0}
    obstacles:
      - {center: [30.013, 23.129], radius: 2.974}
      - {center: [36.839, 28.738], radius: 2.39}
      - {center: [27.744, 36.94], radius: 1.83}
    oracle: {waypoints: [[38.388, 18.791], [30.375, 17.625], [28.625, 17.625], [26.375, 18.875], [10.875, 39.125], [10.836, 39.868]], planned_length: 38.6665, driven_length: 37.4857, optimal_time: 12.4952, step_limit: 75, oracle_steps: 40, min_clearance: 2.8554, buffer: 1.0}
    metrics: {closest_obstacle: 2.5018, average_visibility: 6.7234, dispersion: 1.1282, characteristic_dimension: 9.5227, tortuosity: 1.1147, score: 0.3017}
  - name: corridor-easy-007
    dim: 2
    family: corridor
    tier: easy
    step_limit: 80
    start: {position: [15.949, 31.838], heading: -0.528}
    target: {center: [41.763, 13.866], radius: 2.0}
    obstacles:
      - {center: [30.473, 23.504], radius: 2.488}
      - {center: [31.96, 14.7], radius: 2.741}
      - {center: [18.117, 24.478], radius: 1.533}
      - {center: [39.601, 22.39], radius: 2.487}
      - {center: [26.838, 30.745], radius: 1.954}
    oracle: {waypoints: [[15.949, 31.838], [22.625, 25.875], [27.375, 11.875], [28.125, 11.125], [28.375, 10.875], [29.125, 10.125], [31.125, 9.375], [33.125, 9.375], [41.763, 13.866]], planned_length: 40.0818, driven_length: 39.9162, optimal_time: 13.3054, step_limit: 80, oracle_steps: 41, min_clearance: 2.3497, buffer: 1.0}
    metrics: {closest_obstacle: 2.4993, average_visibility: 6.5009, dispersion: 3.2099, characteristic_dimension: 7.5752, tortuosity: 1.2743, score: 0.418}
  - name: corridor-easy-008
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [9.759, 6.161], heading: 1.675}
    target: {center: [21.007, 36.287], radius: 2.0}
    obstacles:
      - {center: [18.272, 30.818], radius: 2.519}
      - {center: [17.986, 17.888], radius: 2.66}
      - {center: [9.85, 14.019], radius: 2.286}
      - {center: [10.379, 23.063], radius: 2.024}
    oracle: {waypoints: [[9.759, 6.161], [21.375, 13.875], [22.625, 15.375], [23.375, 17.875], [23.375, 31.875], [22.375, 33.875], [21.007, 36.287]], planned_length: 37.5157, driven_length: 37.2925, optimal_time: 12.4308, step_limit: 75, oracle_steps: 40, min_clearance: 2.3203, buffer: 1.0}
    metrics: {closest_obstacle: 2.506, average_visibility: 6.5351, dispersion: 2.4868, characteristic_dimension: 9.5193, tortuosity: 1.1666, score: 0.3489}
  - name: corridor-easy-009
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [8.194, 10.895], heading: 0.484}
    target: {center: [26.197, 37.592], radius: 2.0}
    obstacles:
      - {center: [6.658, 19.874], radius: 2.378}
      - {center: [18.993, 36.109], radius: 1.573}
      - {center: [17.264, 16.425], radius: 2.476}
    oracle: {waypoints: [[8.194, 10.895], [13.375, 19.625], [26.197, 37.592]], planned_length: 32.2246, driven_length: 31.0076, optimal_time: 10.3359, step_limit: 63, oracle_steps: 32, min_clearance: 2.7243, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.6464, dispersion: 2.6154, characteristic_dimension: 6.3438, tortuosity: 1.0008, score: 0.3784}
  - name: corridor-easy-010
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [12.231, 36.953], heading: -0.774}
    target: {center: [43.771, 27.457], radius: 2.0}
    obstacles:
      - {center: [23.847, 32.757], radius: 2.711}
      - {center: [35.715, 31.159], radius: 1.735}
      - {center: [27.677, 26.301], radius: 1.585}
      - {center: [19.471, 40.764], radius: 2.741}
    oracle: {waypoints: [[12.231, 36.953], [25.125, 22.875], [27.125, 22.125], [29.375, 22.375], [43.771, 27.457]], planned_length: 38.757, driven_length: 38.1793, optimal_time: 12.7264, step_limit: 77, oracle_steps: 39, min_clearance: 2.5652, buffer: 1.0}
    metrics: {closest_obstacle: 2.5064, average_visibility: 6.6599, dispersion: 2.7898, characteristic_dimension: 9.5218, tortuosity: 1.1766, score: 0.3543}
  - name: corridor-easy-011
    dim: 2
    family: corridor
    tier: easy
    step_limit: 76
    start: {position: [14.025, 16.558], heading: 0.884}
    target: {center: [35.091, 40.976], radius: 2.0}
    obstacles:
      - {center: [18.28, 25.953], radius: 2.489}
      - {center: [31.611, 36.574], radius: 1.62}
      - {center: [24.885, 33.627], radius: 1.707}
      - {center: [29.394, 27.253], radius: 1.903}
      - {center: [24.757, 20.372], radius: 2.893}
    oracle: {waypoints: [[14.025, 16.558], [13.125, 26.625], [13.875, 28.625], [26.125, 40.875], [35.091, 40.976]], planned_length: 38.5338, driven_length: 37.9962, optimal_time: 12.6654, step_limit: 76, oracle_steps: 40, min_clearance: 2.5501, buffer: 1.0}
    metrics: {closest_obstacle: 2.5154, average_visibility: 6.587, dispersion: 2.4872, characteristic_dimension: 9.5156, tortuosity: 1.1949, score: 0.3512}
  - name: corridor-easy-012
    dim: 2
    family: corridor
    tier: easy
    step_limit: 91
    start: {position: [5.542, 25.978], heading: -0.473}
    target: {center: [38.488, 12.616], radius: 2.0}
    obstacles:
      - {center: [23.434, 22.308], radius: 2.924}
      - {center: [33.462, 17.973], radius: 2.177}
      - {center: [18.982, 15.454], radius: 2.043}
      - {center: [14.182, 28.002], radius: 2.81}
      - {center: [29.351, 11.169], radius: 1.7}
      - {center: [10.621, 18.971], radius: 2.265}
    oracle: {waypoints: [[5.542, 25.978], [5.875, 17.625], [6.875, 15.875], [10.875, 12.625], [28.875, 6.875], [31.125, 7.125], [38.488, 12.616]], planned_length: 45.8741, driven_length: 45.3153, optimal_time: 15.1051, step_limit: 91, oracle_steps: 48, min_clearance: 2.6819, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5584, dispersion: 3.2216, characteristic_dimension: 8.3562, tortuosity: 1.2903, score: 0.4044}
  - name: corridor-easy-013
    dim: 2
    family: corridor
    tier: easy
    step_limit: 80
    start: {position: [37.713, 23.176], heading: -2.355}
    target: {center: [8.056, 11.865], radius: 2.0}
    obstacles:
      - {center: [15.263, 8.885], radius: 2.719}
      - {center: [32.469, 16.986], radius: 2.748}
      - {center: [28.197, 23.126], radius: 1.684}
      - {center: [19.83, 18.67], radius: 1.993}
      - {center: [10.745, 19.287], radius: 1.929}
    oracle: {waypoints: [[37.713, 23.176], [37.875, 16.125], [36.875, 13.875], [34.625, 11.875], [31.375, 11.625], [15.625, 14.125], [13.875, 14.125], [8.056, 11.865]], planned_length: 39.7247, driven_length: 39.983, optimal_time: 13.3277, step_limit: 80, oracle_steps: 42, min_clearance: 2.3758, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.3822, dispersion: 3.2125, characteristic_dimension: 6.0999, tortuosity: 1.2515, score: 0.4453}
  - name: corridor-easy-014
    dim: 2
    family: corridor
    tier: easy
    step_limit: 61
    start: {position: [38.204, 14.738], heading: -3.029}
    target: {center: [7.622, 15.765], radius: 2.0}
    obstacles:
      - {center: [28.437, 18.427], radius: 1.572}
      - {center: [14.738, 12.596], radius: 2.099}
      - {center: [15.363, 22.829], radius: 1.654}
    oracle: {waypoints: [[38.204, 14.738], [28.125, 14.125], [14.625, 17.375], [7.622, 15.765]], planned_length: 31.169, driven_length: 30.3414, optimal_time: 10.1138, step_limit: 61, oracle_steps: 31, min_clearance: 2.5384, buffer: 1.0}
    metrics: {closest_obstacle: 2.5213, average_visibility: 6.6226, dispersion: 2.6825, characteristic_dimension: 6.5349, tortuosity: 1.0186, score: 0.3801}
  - name: corridor-easy-015
    dim: 2
    family: corridor
    tier: easy
    step_limit: 74
    start: {position: [32.949, 36.031], heading: -1.124}
    target: {center: [42.257, 5.774], radius: 2.0}
    obstacles:
      - {center: [42.813, 20.994], radius: 1.656}
      - {center: [29.551, 25.904], radius: 2.205}
      - {center: [38.404, 27.018], radius: 1.841}
      - {center: [39.428, 11.231], radius: 1.847}
    oracle: {waypoints: [[32.949, 36.031], [41.625, 30.125], [46.875, 22.625], [47.125, 20.125], [42.257, 5.774]], planned_length: 37.317, driven_length: 36.6508, optimal_time: 12.2169, step_limit: 74, oracle_steps: 38, min_clearance: 2.3478, buffer: 1.0}
    metrics: {closest_obstacle: 2.5416, average_visibility: 6.2973, dispersion: 3.7748, characteristic_dimension: 5.5343, tortuosity: 1.1788, score: 0.4608}
  - name: corridor-easy-016
    dim: 2
    family: corridor
    tier: easy
    step_limit: 74
    start: {position: [16.467, 10.182], heading: 0.878}
    target: {center: [43.688, 25.53], radius: 2.0}
    obstacles:
      - {center: [28.166, 19.887], radius: 1.855}
      - {center: [23.004, 13.773], radius: 1.759}
      - {center: [33.25, 14.264], radius: 1.564}
      - {center: [41.409, 17.68], radius: 2.188}
      - {center: [35.233, 24.493], radius: 2.354}
    oracle: {waypoints: [[16.467, 10.182], [19.625, 16.625], [25.625, 23.625], [32.875, 28.875], [34.625, 29.375], [36.625, 29.375], [43.688, 25.53]], planned_length: 37.2079, driven_length: 36.9385, optimal_time: 12.3128, step_limit: 74, oracle_steps: 38, min_clearance: 2.1844, buffer: 1.0}
    metrics: {closest_obstacle: 2.507, average_visibility: 6.5033, dispersion: 2.9467, characteristic_dimension: 9.516, tortuosity: 1.1907, score: 0.3648}
  - name: corridor-easy-017
    dim: 2
    family: corridor
    tier: easy
    step_limit: 67
    start: {position: [37.29, 12.518], heading: 2.24}
    target: {center: [17.032, 41.258], radius: 2.0}
    obstacles:
      - {center: [31.475, 29.065], radius: 1.588}
      - {center: [36.185, 23.171], radius: 2.648}
      - {center: [17.29, 30.853], radius: 2.225}
      - {center: [23.862, 39.536], radius: 2.244}
      - {center: [26.566, 20.1], radius: 2.084}
    oracle: {waypoints: [[37.29, 12.518], [31.125, 21.375], [30.125, 23.125], [17.125, 40.625], [17.032, 41.258]], planned_length: 35.247, driven_length: 33.4867, optimal_time: 11.1622, step_limit: 67, oracle_steps: 34, min_clearance: 2.4527, buffer: 1.0}
    metrics: {closest_obstacle: 2.5072, average_visibility: 6.3706, dispersion: 4.1549, characteristic_dimension: 5.4059, tortuosity: 1.0024, score: 0.442}
  - name: corridor-easy-018
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [23.502, 17.82], heading: 0.578}
    target: {center: [44.032, 43.907], radius: 2.0}
    obstacles:
      - {center: [30.694, 20.889], radius: 1.799}
      - {center: [42.299, 33.489], radius: 1.812}
      - {center: [27.136, 31.049], radius: 1.588}
    oracle: {waypoints: [[23.502, 17.82], [27.625, 24.125], [44.032, 43.907]], planned_length: 33.2339, driven_length: 32.2284, optimal_time: 10.7428, step_limit: 65, oracle_steps: 33, min_clearance: 2.6848, buffer: 1.0}
    metrics: {closest_obstacle: 2.5406, average_visibility: 6.6963, dispersion: 2.6269, characteristic_dimension: 7.4159, tortuosity: 1.0011, score: 0.3564}
  - name: corridor-easy-019
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [6.636, 35.179], heading: -0.269}
    target: {center: [36.302, 25.232], radius: 2.0}
    obstacles:
      - {center: [14.382, 35.841], radius: 1.921}
      - {center: [16.939, 26.869], radius: 1.519}
      - {center: [21.896, 36.225], radius: 2.319}
    oracle: {waypoints: [[6.636, 35.179], [13.625, 31.125], [18.125, 30.875], [36.302, 25.232]], planned_length: 31.6194, driven_length: 31.0686, optimal_time: 10.3562, step_limit: 63, oracle_steps: 32, min_clearance: 2.0712, buffer: 1.0}
    metrics: {closest_obstacle: 2.5395, average_visibility: 6.6247, dispersion: 2.7031, characteristic_dimension: 5.9987, tortuosity: 1.0106, score: 0.3881}
  - name: corridor-easy-020
    dim: 2
    family: corridor
    tier: easy
    step_limit: 83
    start: {position: [29.345, 37.668], heading: -2.125}
    target: {center: [9.592, 11.287], radius: 2.0}
    obstacles:
      - {center: [15.024, 16.523], radius: 1.905}
      - {center: [24.762, 22.715], radius: 2.373}
      - {center: [16.819, 26.508], radius: 2.188}
      - {center: [27.695, 29.71], radius: 1.537}
      - {center: [23.415, 34.823], radius: 1.76}
      - {center: [10.685, 22.534], radius: 2.117}
    oracle: {waypoints: [[29.345, 37.668], [31.875, 30.125], [31.625, 28.125], [29.125, 20.125], [19.875, 11.375], [9.592, 11.287]], planned_length: 41.3693, driven_length: 41.3427, optimal_time: 13.7809, step_limit: 83, oracle_steps: 44, min_clearance: 2.2282, buffer: 1.0}
    metrics: {closest_obstacle: 2.5071, average_visibility: 6.6158, dispersion: 2.6946, characteristic_dimension: 9.5078, tortuosity: 1.2553, score: 0.3641}
  - name: corridor-easy-021
    dim: 2
    family: corridor
    tier: easy
    step_limit: 92
    start: {position: [44.309, 27.833], heading: -3.094}
    target: {center: [11.175, 34.549], radius: 2.0}
    obstacles:
      - {center: [19.748, 38.904], radius: 1.931}
      - {center: [39.447, 33.148], radius: 2.37}
      - {center: [24.538, 28.417], radius: 2.196}
      - {center: [27.332, 37.298], radius: 2.554}
      - {center: [32.169, 25.125], radius: 1.749}
      - {center: [15.139, 28.437], radius: 2.466}
    oracle: {waypoints: [[44.309, 27.833], [33.875, 21.125], [32.625, 20.875], [30.875, 20.875], [13.375, 23.625], [11.875, 24.625], [10.875, 25.625], [10.125, 27.625], [10.125, 29.625], [11.175, 34.549]], planned_length: 45.5315, driven_length: 45.6462, optimal_time: 15.2154, step_limit: 92, oracle_steps: 47, min_clearance: 2.4873, buffer: 1.0}
    metrics: {closest_obstacle: 2.5013, average_visibility: 6.5673, dispersion: 2.6413, characteristic_dimension: 9.5016, tortuosity: 1.3468, score: 0.3753}
  - name: corridor-easy-022
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [5.358, 31.192], heading: -0.621}
    target: {center: [34.489, 23.63], radius: 2.0}
    obstacles:
      - {center: [26.983, 22.524], radius: 2.553}
      - {center: [12.084, 27.068], radius: 2.62}
      - {center: [21.101, 31.074], radius: 2.379}
      - {center: [11.951, 35.46], radius: 2.72}
    oracle: {waypoints: [[5.358, 31.192], [7.375, 24.625], [8.875, 22.875], [11.125, 21.875], [13.375, 21.875], [25.875, 27.625], [28.375, 27.625], [30.375, 26.375], [34.489, 23.63]], planned_length: 37.4502, driven_length: 37.1721, optimal_time: 12.3907, step_limit: 75, oracle_steps: 39, min_clearance: 2.3673, buffer: 1.0}
    metrics: {closest_obstacle: 2.5105, average_visibility: 6.3099, dispersion: 3.4172, characteristic_dimension: 5.6487, tortuosity: 1.2443, score: 0.4595}
  - name: corridor-easy-023
    dim: 2
    family: corridor
    tier: easy
    step_limit: 80
    start: {position: [19.015, 34.374], heading: -0.483}
    target: {center: [37.032, 9.676], radius: 2.0}
    obstacles:
      - {center: [19.107, 25.31], radius: 2.54}
      - {center: [31.627, 12.344], radius: 1.969}
      - {center: [26.614, 18.251], radius: 1.705}
      - {center: [27.379, 28.944], radius: 2.782}
      - {center: [36.576, 19.395], radius: 2.066}
    oracle: {waypoints: [[19.015, 34.374], [28.375, 34.375], [30.875, 33.125], [40.625, 21.875], [41.375, 19.375], [40.625, 16.875], [37.032, 9.676]], planned_length: 40.3081, driven_length: 39.8353, optimal_time: 13.2784, step_limit: 80, oracle_steps: 41, min_clearance: 2.8625, buffer: 1.0}
    metrics: {closest_obstacle: 2.5213, average_visibility: 6.5609, dispersion: 2.4294, characteristic_dimension: 9.5275, tortuosity: 1.3185, score: 0.3658}
  - name: corridor-easy-024
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [37.012, 7.631], heading: 2.684}
    target: {center: [5.315, 13.043], radius: 2.0}
    obstacles:
      - {center: [23.66, 8.101], radius: 2.443}
      - {center: [15.603, 11.564], radius: 1.762}
      - {center: [29.882, 1.038], radius: 1.649}
    oracle: {waypoints: [[37.012, 7.631], [24.625, 13.125], [16.125, 15.875], [14.375, 15.875], [5.315, 13.043]], planned_length: 33.7268, driven_length: 32.2837, optimal_time: 10.7612, step_limit: 65, oracle_steps: 33, min_clearance: 2.4029, buffer: 1.0}
    metrics: {closest_obstacle: 2.5011, average_visibility: 6.6614, dispersion: 2.0441, characteristic_dimension: 9.5086, tortuosity: 1.0489, score: 0.3153}
  - name: corridor-easy-025
    dim: 2
    family: corridor
    tier: easy
    step_limit: 72
    start: {position: [22.975, 35.633], heading: -0.931}
    target: {center: [34.329, 5.013], radius: 2.0}
    obstacles:
      - {center: [32.495, 18.166], radius: 2.723}
      - {center: [26.226, 9.151], radius: 1.5}
      - {center: [31.205, 30.18], radius: 2.453}
      - {center: [22.843, 28.793], radius: 1.567}
    oracle: {waypoints: [[22.975, 35.633], [18.875, 30.375], [18.625, 28.125], [19.625, 26.125], [34.329, 5.013]], planned_length: 36.8954, driven_length: 35.8507, optimal_time: 11.9502, step_limit: 72, oracle_steps: 39, min_clearance: 2.6037, buffer: 1.0}
    metrics: {closest_obstacle: 2.5044, average_visibility: 6.6123, dispersion: 2.7114, characteristic_dimension: 7.0576, tortuosity: 1.1298, score: 0.3915}
  - name: corridor-easy-026
    dim: 2
    family: corridor
    tier: easy
    step_limit: 71
    start: {position: [28.193, 7.386], heading: 1.947}
    target: {center: [15.482, 37.515], radius: 2.0}
    obstacles:
      - {center: [17.351, 14.396], radius: 2.947}
      - {center: [25.423, 22.553], radius: 2.195}
      - {center: [17.528, 27.089], radius: 1.726}
    oracle: {waypoints: [[28.193, 7.386], [21.625, 17.875], [15.875, 23.125], [14.625, 23.875], [13.375, 25.625], [13.125, 27.625], [15.482, 37.515]], planned_length: 35.9528, driven_length: 35.1392, optimal_time: 11.7131, step_limit: 71, oracle_steps: 36, min_clearance: 2.3994, buffer: 1.0}
    metrics: {closest_obstacle: 2.5042, average_visibility: 6.5447, dispersion: 2.7724, characteristic_dimension: 6.334, tortuosity: 1.0995, score: 0.4033}
  - name: corridor-easy-027
    dim: 2
    family: corridor
    tier: easy
    step_limit: 81
    start: {position: [6.889, 30.186], heading: -0.957}
    target: {center: [31.884, 9.255], radius: 2.0}
    obstacles:
      - {center: [20.007, 13.562], radius: 2.411}
      - {center: [28.393, 19.701], radius: 2.477}
      - {center: [13.828, 25.032], radius: 1.56}
      - {center: [21.498, 22.295], radius: 1.799}
      - {center: [7.033, 22.612], radius: 2.247}
      - {center: [12.948, 17.38], radius: 2.238}
    oracle: {waypoints: [[6.889, 30.186], [15.625, 28.875], [30.625, 24.375], [32.625, 22.625], [33.375, 20.625], [33.375, 18.375], [31.884, 9.255]], planned_length: 40.7789, driven_length: 40.1997, optimal_time: 13.3999, step_limit: 81, oracle_steps: 42, min_clearance: 2.6029, buffer: 1.0}
    metrics: {closest_obstacle: 2.5065, average_visibility: 6.5439, dispersion: 2.9212, characteristic_dimension: 9.5081, tortuosity: 1.2508, score: 0.3712}
  - name: corridor-easy-028
    dim: 2
    family: corridor
    tier: easy
    step_limit: 80
    start: {position: [29.184, 34.324], heading: -2.017}
    target: {center: [9.54, 9.699], radius: 2.0}
    obstacles:
      - {center: [9.289, 16.99], radius: 2.705}
      - {center: [27.203, 23.399], radius: 2.713}
      - {center: [22.063, 29.444], radius: 2.133}
      - {center: [14.206, 25.282], radius: 2.114}
      - {center: [19.308, 11.311], radius: 1.863}
    oracle: {waypoints: [[29.184, 34.324], [32.625, 23.625], [32.125, 21.125], [30.625, 19.375], [24.875, 15.875], [18.875, 15.875], [16.875, 15.125], [9.54, 9.699]], planned_length: 40.0844, driven_length: 39.7416, optimal_time: 13.2472, step_limit: 80, oracle_steps: 42, min_clearance: 2.421, buffer: 1.0}
    metrics: {closest_obstacle: 2.5036, average_visibility: 6.4862, dispersion: 2.9259, characteristic_dimension: 7.0864, tortuosity: 1.2725, score: 0.4199}
  - name: corridor-easy-029
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [41.734, 17.843], heading: 2.909}
    target: {center: [7.01, 20.344], radius: 2.0}
    obstacles:
      - {center: [22.238, 13.978], radius: 2.755}
      - {center: [17.485, 22.261], radius: 2.102}
      - {center: [32.014, 20.431], radius: 2.015}
      - {center: [31.723, 13.89], radius: 1.511}
      - {center: [13.956, 15.271], radius: 1.672}
    oracle: {waypoints: [[41.734, 17.843], [34.125, 24.625], [31.625, 25.125], [17.875, 26.875], [16.125, 26.875], [14.125, 25.625], [7.01, 20.344]], planned_length: 39.5724, driven_length: 38.8534, optimal_time: 12.9511, step_limit: 78, oracle_steps: 40, min_clearance: 2.7346, buffer: 1.0}
    metrics: {closest_obstacle: 2.5116, average_visibility: 6.6596, dispersion: 2.05, characteristic_dimension: 9.5151, tortuosity: 1.1367, score: 0.3298}
  - name: corridor-easy-030
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [18.699, 11.724], heading: 0.733}
    target: {center: [38.091, 38.381], radius: 2.0}
    obstacles:
      - {center: [32.353, 28.816], radius: 2.51}
      - {center: [30.813, 20.026], radius: 2.293}
      - {center: [20.833, 19.539], radius: 1.949}
      - {center: [23.768, 26.393], radius: 1.539}
    oracle: {waypoints: [[18.699, 11.724], [33.125, 15.625], [36.875, 19.125], [38.091, 38.381]], planned_length: 39.3681, driven_length: 38.8493, optimal_time: 12.9498, step_limit: 78, oracle_steps: 40, min_clearance: 2.295, buffer: 1.0}
    metrics: {closest_obstacle: 2.5023, average_visibility: 6.6485, dispersion: 2.3522, characteristic_dimension: 9.5056, tortuosity: 1.1943, score: 0.3467}
  - name: corridor-easy-031
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [44.944, 12.066], heading: -2.909}
    target: {center: [10.329, 19.434], radius: 2.0}
    obstacles:
      - {center: [23.594, 13.59], radius: 2.16}
      - {center: [31.329, 21.699], radius: 2.674}
      - {center: [22.385, 20.676], radius: 1.959}
      - {center: [40.099, 20.033], radius: 1.541}
    oracle: {waypoints: [[44.944, 12.066], [23.625, 8.875], [21.625, 9.125], [19.875, 10.625], [10.329, 19.434]], planned_length: 38.8663, driven_length: 38.1796, optimal_time: 12.7265, step_limit: 77, oracle_steps: 39, min_clearance: 2.5106, buffer: 1.0}
    metrics: {closest_obstacle: 2.5078, average_visibility: 6.7953, dispersion: 1.0955, characteristic_dimension: 9.5189, tortuosity: 1.0982, score: 0.2959}
  - name: corridor-easy-032
    dim: 2
    family: corridor
    tier: easy
    step_limit: 81
    start: {position: [5.154, 12.551], heading: 0.207}
    target: {center: [36.438, 14.647], radius: 2.0}
    obstacles:
      - {center: [31.021, 17.959], radius: 1.69}
      - {center: [15.311, 18.12], radius: 1.539}
      - {center: [20.593, 7.67], radius: 2.72}
      - {center: [22.309, 16.56], radius: 2.423}
      - {center: [29.716, 8.743], radius: 1.859}
      - {center: [10.767, 9.109], radius: 1.797}
    oracle: {waypoints: [[5.154, 12.551], [12.625, 21.375], [14.875, 22.375], [31.375, 22.375], [33.375, 21.625], [36.375, 18.375], [36.438, 14.647]], planned_length: 40.8117, driven_length: 40.2573, optimal_time: 13.4191, step_limit: 81, oracle_steps: 42, min_clearance: 2.609, buffer: 1.0}
    metrics: {closest_obstacle: 2.5263, average_visibility: 6.5987, dispersion: 2.8485, characteristic_dimension: 9.5287, tortuosity: 1.3016, score: 0.373}
  - name: corridor-easy-033
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [6.992, 38.69], heading: -0.283}
    target: {center: [41.739, 30.539], radius: 2.0}
    obstacles:
      - {center: [30.259, 28.506], radius: 2.797}
      - {center: [24.632, 42.329], radius: 2.386}
      - {center: [14.141, 42.1], radius: 2.644}
    oracle: {waypoints: [[6.992, 38.69], [24.875, 33.875], [31.375, 33.875], [41.739, 30.539]], planned_length: 35.9076, driven_length: 34.3091, optimal_time: 11.4364, step_limit: 69, oracle_steps: 35, min_clearance: 2.3764, buffer: 1.0}
    metrics: {closest_obstacle: 2.5075, average_visibility: 6.6331, dispersion: 2.3586, characteristic_dimension: 9.529, tortuosity: 1.0061, score: 0.3153}
  - name: corridor-easy-034
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [38.497, 5.636], heading: 1.493}
    target: {center: [41.085, 37.767], radius: 2.0}
    obstacles:
      - {center: [34.116, 23.954], radius: 2.947}
      - {center: [46.638, 22.056], radius: 2.977}
      - {center: [38.114, 14.459], radius: 1.556}
      - {center: [37.151, 32.48], radius: 2.316}
      - {center: [47.413, 31.285], radius: 2.101}
    oracle: {waypoints: [[38.497, 5.636], [42.375, 13.875], [41.125, 21.625], [41.625, 30.625], [42.125, 32.125], [41.085, 37.767]], planned_length: 33.2883, driven_length: 32.0116, optimal_time: 10.6705, step_limit: 65, oracle_steps: 33, min_clearance: 2.3949, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.2948, dispersion: 4.563, characteristic_dimension: 6.0114, tortuosity: 1.0327, score: 0.4493}
  - name: corridor-easy-035
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [35.687, 37.866], heading: -2.778}
    target: {center: [6.913, 21.739], radius: 2.0}
    obstacles:
      - {center: [28.945, 33.116], radius: 2.521}
      - {center: [21.817, 31.33], radius: 1.65}
      - {center: [15.819, 23.965], radius: 2.748}
      - {center: [8.439, 29.809], radius: 2.193}
    oracle: {waypoints: [[35.687, 37.866], [33.375, 30.375], [24.125, 21.625], [16.625, 18.625], [14.625, 18.625], [6.913, 21.739]], planned_length: 38.9672, driven_length: 38.448, optimal_time: 12.816, step_limit: 77, oracle_steps: 41, min_clearance: 2.1847, buffer: 1.0}
    metrics: {closest_obstacle: 2.5098, average_visibility: 6.593, dispersion: 2.0637, characteristic_dimension: 9.5111, tortuosity: 1.1814, score: 0.3388}
  - name: corridor-easy-036
    dim: 2
    family: corridor
    tier: easy
    step_limit: 86
    start: {position: [14.12, 17.843], heading: 1.129}
    target: {center: [38.015, 39.338], radius: 2.0}
    obstacles:
      - {center: [28.689, 24.472], radius: 2.101}
      - {center: [34.282, 29.561], radius: 1.667}
      - {center: [29.051, 37.967], radius: 2.894}
      - {center: [22.897, 17.772], radius: 2.54}
      - {center: [18.209, 26.374], radius: 2.372}
      - {center: [24.869, 30.53], radius: 1.658}
    oracle: {waypoints: [[14.12, 17.843], [13.125, 26.875], [14.125, 29.375], [25.625, 42.375], [27.875, 43.375], [30.625, 43.375], [38.015, 39.338]], planned_length: 42.7688, driven_length: 42.6922, optimal_time: 14.2307, step_limit: 86, oracle_steps: 44, min_clearance: 2.6876, buffer: 1.0}
    metrics: {closest_obstacle: 2.5142, average_visibility: 6.5439, dispersion: 2.6358, characteristic_dimension: 9.1394, tortuosity: 1.3307, score: 0.3801}
  - name: corridor-easy-037
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [38.856, 41.601], heading: -1.831}
    target: {center: [27.473, 8.748], radius: 2.0}
    obstacles:
      - {center: [31.054, 30.929], radius: 1.997}
      - {center: [38.578, 33.241], radius: 2.691}
      - {center: [35.329, 15.724], radius: 2.017}
      - {center: [33.088, 22.541], radius: 1.772}
    oracle: {waypoints: [[38.856, 41.601], [28.375, 34.625], [27.125, 33.375], [26.375, 31.125], [27.473, 8.748]], planned_length: 39.1337, driven_length: 38.2672, optimal_time: 12.7557, step_limit: 77, oracle_steps: 40, min_clearance: 2.3801, buffer: 1.0}
    metrics: {closest_obstacle: 2.5039, average_visibility: 6.7149, dispersion: 2.5696, characteristic_dimension: 9.5109, tortuosity: 1.1255, score: 0.3398}
  - name: corridor-easy-038
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [22.189, 9.374], heading: 2.37}
    target: {center: [11.386, 39.699], radius: 2.0}
    obstacles:
      - {center: [8.306, 29.072], radius: 2.775}
      - {center: [22.598, 30.729], radius: 2.682}
      - {center: [17.712, 13.521], radius: 1.65}
    oracle: {waypoints: [[22.189, 9.374], [21.875, 14.875], [11.386, 39.699]], planned_length: 32.459, driven_length: 31.3583, optimal_time: 10.4528, step_limit: 63, oracle_steps: 33, min_clearance: 2.3665, buffer: 1.0}
    metrics: {closest_obstacle: 2.5846, average_visibility: 6.722, dispersion: 2.458, characteristic_dimension: 9.0974, tortuosity: 1.0083, score: 0.3207}
  - name: corridor-easy-039
    dim: 2
    family: corridor
    tier: easy
    step_limit: 92
    start: {position: [39.178, 11.696], heading: -2.979}
    target: {center: [5.005, 22.345], radius: 2.0}
    obstacles:
      - {center: [24.788, 14.546], radius: 2.704}
      - {center: [18.714, 24.282], radius: 1.529}
      - {center: [10.741, 14.911], radius: 2.487}
      - {center: [34.042, 18.166], radius: 1.74}
      - {center: [32.162, 9.286], radius: 2.673}
      - {center: [11.781, 23.5], radius: 2.268}
    oracle: {waypoints: [[39.178, 11.696], [38.125, 19.875], [37.125, 21.125], [35.625, 22.375], [19.375, 28.375], [10.625, 28.375], [8.875, 27.375], [5.125, 23.375], [5.005, 22.345]], planned_length: 46.4076, driven_length: 45.9432, optimal_time: 15.3144, step_limit: 92, oracle_steps: 50, min_clearance: 2.3887, buffer: 1.0}
    metrics: {closest_obstacle: 2.5027, average_visibility: 6.5775, dispersion: 2.5561, characteristic_dimension: 9.5037, tortuosity: 1.2965, score: 0.367}
  - name: corridor-easy-040
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [34.538, 41.769], heading: -2.128}
    target: {center: [12.473, 14.697], radius: 2.0}
    obstacles:
      - {center: [29.294, 33.428], radius: 2.329}
      - {center: [22.525, 24.561], radius: 2.052}
      - {center: [15.72, 19.346], radius: 2.335}
      - {center: [17.589, 30.723], radius: 2.782}
    oracle: {waypoints: [[34.538, 41.769], [34.125, 32.125], [33.125, 30.375], [25.625, 21.125], [17.625, 14.625], [14.875, 14.375], [12.473, 14.697]], planned_length: 39.0695, driven_length: 38.591, optimal_time: 12.8637, step_limit: 78, oracle_steps: 40, min_clearance: 2.2219, buffer: 1.0}
    metrics: {closest_obstacle: 2.5121, average_visibility: 6.5084, dispersion: 2.5063, characteristic_dimension: 9.5338, tortuosity: 1.1187, score: 0.3423}
  - name: corridor-easy-041
    dim: 2
    family: corridor
    tier: easy
    step_limit: 95
    start: {position: [5.498, 27.564], heading: -0.328}
    target: {center: [34.9, 8.044], radius: 2.0}
    obstacles:
      - {center: [7.4, 20.521], radius: 2.867}
      - {center: [23.135, 13.892], radius: 2.645}
      - {center: [20.098, 22.774], radius: 2.945}
      - {center: [31.985, 13.745], radius: 2.872}
      - {center: [12.484, 27.557], radius: 1.737}
    oracle: {waypoints: [[5.498, 27.564], [10.375, 31.375], [12.125, 31.875], [14.125, 31.625], [23.125, 27.375], [36.125, 17.375], [37.375, 15.125], [37.375, 12.375], [36.125, 10.125], [34.9, 8.044]], planned_length: 46.6918, driven_length: 47.4192, optimal_time: 15.8064, step_limit: 95, oracle_steps: 50, min_clearance: 2.3017, buffer: 1.0}
    metrics: {closest_obstacle: 2.504, average_visibility: 6.4589, dispersion: 2.6064, characteristic_dimension: 9.5129, tortuosity: 1.323, score: 0.3745}
  - name: corridor-easy-042
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [22.621, 44.604], heading: -1.478}
    target: {center: [33.054, 15.483], radius: 2.0}
    obstacles:
      - {center: [28.194, 37.212], radius: 2.882}
      - {center: [30.884, 24.923], radius: 2.775}
      - {center: [19.316, 36.853], radius: 2.233}
      - {center: [22.581, 29.11], radius: 2.681}
    oracle: {waypoints: [[22.621, 44.604], [30.875, 42.125], [33.125, 40.125], [36.375, 24.625], [35.625, 22.375], [33.054, 15.483]], planned_length: 37.1933, driven_length: 37.1221, optimal_time: 12.374, step_limit: 75, oracle_steps: 40, min_clearance: 2.7949, buffer: 1.0}
    metrics: {closest_obstacle: 2.5286, average_visibility: 6.4942, dispersion: 2.6267, characteristic_dimension: 9.5369, tortuosity: 1.2024, score: 0.3575}
  - name: corridor-easy-043
    dim: 2
    family: corridor
    tier: easy
    step_limit: 66
    start: {position: [24.892, 30.984], heading: -1.095}
    target: {center: [41.228, 5.49], radius: 2.0}
    obstacles:
      - {center: [28.052, 15.399], radius: 2.613}
      - {center: [32.255, 28.478], radius: 1.571}
      - {center: [37.549, 11.626], radius: 1.684}
      - {center: [38.779, 20.155], radius: 2.552}
    oracle: {waypoints: [[24.892, 30.984], [33.375, 16.625], [33.125, 11.375], [33.875, 9.375], [37.875, 5.375], [41.228, 5.49]], planned_length: 33.0814, driven_length: 32.5465, optimal_time: 10.8488, step_limit: 66, oracle_steps: 34, min_clearance: 2.406, buffer: 1.0}
    metrics: {closest_obstacle: 2.5059, average_visibility: 6.4319, dispersion: 3.9403, characteristic_dimension: 5.9247, tortuosity: 1.0926, score: 0.4419}
  - name: corridor-easy-044
    dim: 2
    family: corridor
    tier: easy
    step_limit: 67
    start: {position: [37.327, 40.989], heading: -1.644}
    target: {center: [40.234, 6.557], radius: 2.0}
    obstacles:
      - {center: [42.663, 26.398], radius: 2.254}
      - {center: [32.142, 16.607], radius: 1.941}
      - {center: [30.19, 31.967], radius: 2.049}
    oracle: {waypoints: [[37.327, 40.989], [37.875, 25.125], [40.234, 6.557]], planned_length: 34.5907, driven_length: 33.4918, optimal_time: 11.1639, step_limit: 67, oracle_steps: 34, min_clearance: 2.624, buffer: 1.0}
    metrics: {closest_obstacle: 2.5758, average_visibility: 6.7972, dispersion: 2.0857, characteristic_dimension: 9.3709, tortuosity: 1.001, score: 0.3032}
  - name: corridor-easy-045
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [20.072, 38.243], heading: -1.034}
    target: {center: [28.963, 6.86], radius: 2.0}
    obstacles:
      - {center: [21.901, 30.827], radius: 2.576}
      - {center: [29.04, 26.833], radius: 1.899}
      - {center: [21.017, 18.435], radius: 2.112}
      - {center: [31.478, 13.649], radius: 1.757}
    oracle: {waypoints: [[20.072, 38.243], [16.875, 32.375], [16.625, 30.125], [17.625, 27.875], [23.125, 22.625], [24.125, 21.875], [27.125, 18.625], [27.125, 12.625], [28.963, 6.86]], planned_length: 36.7358, driven_length: 37.1201, optimal_time: 12.3734, step_limit: 75, oracle_steps: 40, min_clearance: 2.3761, buffer: 1.0}
    metrics: {closest_obstacle: 2.5054, average_visibility: 6.419, dispersion: 3.3784, characteristic_dimension: 7.6158, tortuosity: 1.1262, score: 0.403}
  - name: corridor-easy-046
    dim: 2
    family: corridor
    tier: easy
    step_limit: 73
    start: {position: [18.988, 5.76], heading: 1.191}
    target: {center: [27.833, 38.318], radius: 2.0}
    obstacles:
      - {center: [28.71, 24.49], radius: 1.971}
      - {center: [20.485, 31.14], radius: 2.111}
      - {center: [22.16, 20.209], radius: 2.478}
      - {center: [22.104, 11.963], radius: 1.765}
    oracle: {waypoints: [[18.988, 5.76], [17.625, 12.375], [17.125, 20.875], [17.625, 22.625], [20.125, 25.375], [23.625, 27.625], [27.875, 33.375], [27.833, 38.318]], planned_length: 37.0594, driven_length: 36.2252, optimal_time: 12.0751, step_limit: 73, oracle_steps: 38, min_clearance: 2.2076, buffer: 1.0}
    metrics: {closest_obstacle: 2.5031, average_visibility: 6.4394, dispersion: 3.4533, characteristic_dimension: 6.5924, tortuosity: 1.0984, score: 0.4185}
  - name: corridor-easy-047
    dim: 2
    family: corridor
    tier: easy
    step_limit: 73
    start: {position: [43.723, 11.751], heading: 2.893}
    target: {center: [9.87, 7.967], radius: 2.0}
    obstacles:
      - {center: [30.076, 16.223], radius: 2.96}
      - {center: [17.345, 9.612], radius: 2.808}
      - {center: [25.925, 8.236], radius: 2.06}
    oracle: {waypoints: [[43.723, 11.751], [26.875, 3.625], [24.625, 3.625], [15.625, 4.375], [9.87, 7.967]], planned_length: 36.7704, driven_length: 36.2016, optimal_time: 12.0672, step_limit: 73, oracle_steps: 38, min_clearance: 2.2464, buffer: 1.0}
    metrics: {closest_obstacle: 2.5066, average_visibility: 6.3132, dispersion: 3.1812, characteristic_dimension: 6.1762, tortuosity: 1.0795, score: 0.4195}
  - name: corridor-easy-048
    dim: 2
    family: corridor
    tier: easy
    step_limit: 61
    start: {position: [21.979, 39.811], heading: -1.353}
    target: {center: [30.697, 9.215], radius: 2.0}
    obstacles:
      - {center: [31.907, 32.998], radius: 2.731}
      - {center: [21.615, 25.594], radius: 2.857}
      - {center: [33.65, 17.478], radius: 2.069}
    oracle: {waypoints: [[21.979, 39.811], [28.875, 21.625], [29.125, 15.875], [30.697, 9.215]], planned_length: 32.048, driven_length: 30.3242, optimal_time: 10.1081, step_limit: 61, oracle_steps: 31, min_clearance: 2.1253, buffer: 1.0}
    metrics: {closest_obstacle: 2.5216, average_visibility: 6.5753, dispersion: 2.8462, characteristic_dimension: 7.312, tortuosity: 1.0074, score: 0.3692}
  - name: corridor-easy-049
    dim: 2
    family: corridor
    tier: easy
    step_limit: 89
    start: {position: [11.368, 29.551], heading: -0.586}
    target: {center: [44.46, 27.207], radius: 2.0}
    obstacles:
      - {center: [30.076, 27.846], radius: 1.911}
      - {center: [18.309, 25.955], radius: 2.557}
      - {center: [36.79, 22.316], radius: 2.834}
      - {center: [38.47, 32.155], radius: 2.273}
      - {center: [20.531, 34.346], radius: 2.056}
    oracle: {waypoints: [[11.368, 29.551], [17.375, 37.875], [19.375, 38.875], [20.875, 39.125], [40.125, 36.875], [41.875, 35.625], [44.375, 32.125], [44.46, 27.207]], planned_length: 44.7734, driven_length: 44.1839, optimal_time: 14.728, step_limit: 89, oracle_steps: 48, min_clearance: 2.5088, buffer: 1.0}
    metrics: {closest_obstacle: 2.5123, average_visibility: 6.6011, dispersion: 2.4862, characteristic_dimension: 9.2571, tortuosity: 1.3496, score: 0.3748}
