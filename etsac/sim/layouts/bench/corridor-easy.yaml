layouts:
  - name: corridor-easy-000
    dim: 2
    family: corridor
    tier: easy
    step_limit: 68
    start: {position: [38.116, 20.289], heading: -2.54}
    target: {center: [5.535, 14.187], radius: 2.0}
    obstacles:
      - {center: [18.246, 24.325], radius: 1.683}
      - {center: [27.464, 17.205], radius: 2.293}
      - {center: [19.476, 11.804], radius: 2.238}
    oracle: {waypoints: [[38.116, 20.289], [27.125, 23.0], [24.75, 22.375], [5.535, 14.187]], planned_length: 34.6631, driven_length: 33.5212, optimal_time: 11.1737, step_limit: 68, oracle_steps: 36, min_clearance: 2.6873, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6608, average_visibility: 6.7225, dispersion: 2.4286, characteristic_dimension: 7.8708, tortuosity: 1.0457, trap_depth: 0.0, score: 0.2888}
  - name: corridor-easy-001
    dim: 2
    family: corridor
    tier: easy
    step_limit: 70
    start: {position: [6.631, 38.479], heading: -1.0}
    target: {center: [34.203, 21.929], radius: 2.0}
    obstacles:
      - {center: [25.097, 26.02], radius: 2.972}
      - {center: [17.238, 24.544], radius: 1.586}
      - {center: [16.369, 35.9], radius: 1.608}
    oracle: {waypoints: [[6.631, 38.479], [14.875, 31.0], [26.375, 32.375], [29.25, 31.0], [34.125, 23.625], [34.203, 21.929]], planned_length: 36.4382, driven_length: 34.6858, optimal_time: 11.5619, step_limit: 70, oracle_steps: 40, min_clearance: 2.7725, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0251, average_visibility: 6.6324, dispersion: 2.7211, characteristic_dimension: 8.2892, tortuosity: 1.1331, trap_depth: 0.0, score: 0.292}
  - name: corridor-easy-002
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [7.903, 11.446], heading: 0.413}
    target: {center: [36.888, 29.178], radius: 2.0}
    obstacles:
      - {center: [23.175, 28.163], radius: 2.038}
      - {center: [33.062, 17.594], radius: 2.198}
      - {center: [14.482, 22.668], radius: 2.078}
    oracle: {waypoints: [[7.903, 11.446], [36.888, 29.178]], planned_length: 33.9787, driven_length: 32.486, optimal_time: 10.8287, step_limit: 65, oracle_steps: 33, min_clearance: 3.9384, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 4.0615, average_visibility: 6.8721, dispersion: 1.8832, characteristic_dimension: 10.2569, tortuosity: 1.0, trap_depth: 0.0, score: 0.188}
  - name: corridor-easy-003
    dim: 2
    family: corridor
    tier: easy
    step_limit: 67
    start: {position: [39.618, 40.394], heading: -2.642}
    target: {center: [12.981, 18.123], radius: 2.0}
    obstacles:
      - {center: [27.789, 36.68], radius: 1.578}
      - {center: [30.448, 22.653], radius: 1.645}
      - {center: [22.572, 17.42], radius: 2.313}
    oracle: {waypoints: [[39.618, 40.394], [12.981, 18.123]], planned_length: 34.7207, driven_length: 33.4538, optimal_time: 11.1513, step_limit: 67, oracle_steps: 34, min_clearance: 3.2743, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1603, average_visibility: 6.8591, dispersion: 1.8714, characteristic_dimension: 10.1741, tortuosity: 1.0, trap_depth: 0.0, score: 0.2167}
  - name: corridor-easy-004
    dim: 2
    family: corridor
    tier: easy
    step_limit: 68
    start: {position: [8.884, 35.486], heading: -0.089}
    target: {center: [41.298, 36.288], radius: 2.0}
    obstacles:
      - {center: [27.893, 36.867], radius: 2.128}
      - {center: [34.958, 32.487], radius: 2.807}
      - {center: [21.868, 32.67], radius: 1.6}
    oracle: {waypoints: [[8.884, 35.486], [27.375, 42.5], [30.0, 42.125], [41.298, 36.288]], planned_length: 35.145, driven_length: 33.8941, optimal_time: 11.298, step_limit: 68, oracle_steps: 36, min_clearance: 3.234, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.323, average_visibility: 6.748, dispersion: 2.1549, characteristic_dimension: 10.3243, tortuosity: 1.0839, trap_depth: 0.0006, score: 0.2309}
  - name: corridor-easy-005
    dim: 2
    family: corridor
    tier: easy
    step_limit: 62
    start: {position: [38.923, 20.334], heading: -2.801}
    target: {center: [8.212, 13.421], radius: 2.0}
    obstacles:
      - {center: [29.619, 14.475], radius: 2.937}
      - {center: [15.895, 10.42], radius: 2.131}
      - {center: [24.588, 24.151], radius: 1.741}
    oracle: {waypoints: [[38.923, 20.334], [28.5, 20.75], [8.212, 13.421]], planned_length: 32.0025, driven_length: 30.8678, optimal_time: 10.2893, step_limit: 62, oracle_steps: 32, min_clearance: 2.4088, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7872, average_visibility: 6.615, dispersion: 2.7538, characteristic_dimension: 6.2833, tortuosity: 1.0166, trap_depth: 0.0524, score: 0.3151}
  - name: corridor-easy-006
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [38.388, 18.791], heading: 2.187}
    target: {center: [10.836, 39.868], radius: 2.0}
    obstacles:
      - {center: [30.013, 23.129], radius: 2.974}
      - {center: [36.839, 28.738], radius: 2.39}
      - {center: [27.744, 36.94], radius: 1.83}
    oracle: {waypoints: [[38.388, 18.791], [30.375, 16.625], [28.25, 16.875], [25.75, 18.25], [10.875, 39.125], [10.836, 39.868]], planned_length: 39.6701, driven_length: 38.6563, optimal_time: 12.8854, step_limit: 78, oracle_steps: 43, min_clearance: 3.7072, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3295, average_visibility: 6.8012, dispersion: 1.1125, characteristic_dimension: 10.3757, tortuosity: 1.1436, trap_depth: 0.0, score: 0.215}
  - name: corridor-easy-007
    dim: 2
    family: corridor
    tier: easy
    step_limit: 64
    start: {position: [15.949, 31.838], heading: -0.176}
    target: {center: [41.763, 13.866], radius: 2.0}
    obstacles:
      - {center: [30.751, 23.903], radius: 2.488}
      - {center: [31.023, 13.354], radius: 2.741}
      - {center: [38.478, 25.445], radius: 2.272}
    oracle: {waypoints: [[15.949, 31.838], [27.875, 18.625], [33.25, 18.875], [41.763, 13.866]], planned_length: 33.0574, driven_length: 31.6348, optimal_time: 10.5449, step_limit: 64, oracle_steps: 37, min_clearance: 2.5544, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6508, average_visibility: 6.5847, dispersion: 2.4627, characteristic_dimension: 5.329, tortuosity: 1.051, trap_depth: 0.0, score: 0.3324}
  - name: corridor-easy-008
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [9.759, 6.161], heading: 0.84}
    target: {center: [21.007, 36.287], radius: 2.0}
    obstacles:
      - {center: [18.185, 30.85], radius: 2.519}
      - {center: [18.468, 17.708], radius: 2.66}
      - {center: [9.493, 14.152], radius: 2.286}
    oracle: {waypoints: [[9.759, 6.161], [22.75, 13.25], [24.375, 15.875], [24.625, 18.0], [23.875, 32.875], [21.007, 36.287]], planned_length: 39.3774, driven_length: 38.2246, optimal_time: 12.7415, step_limit: 77, oracle_steps: 42, min_clearance: 3.1928, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1406, average_visibility: 6.6674, dispersion: 2.3774, characteristic_dimension: 10.1527, tortuosity: 1.2245, trap_depth: 0.1226, score: 0.2662}
  - name: corridor-easy-009
    dim: 2
    family: corridor
    tier: easy
    step_limit: 62
    start: {position: [8.194, 10.895], heading: 0.484}
    target: {center: [26.197, 37.592], radius: 2.0}
    obstacles:
      - {center: [6.658, 19.874], radius: 2.378}
      - {center: [18.993, 36.109], radius: 1.573}
      - {center: [17.264, 16.425], radius: 2.476}
    oracle: {waypoints: [[8.194, 10.895], [12.625, 20.25], [26.197, 37.592]], planned_length: 32.3728, driven_length: 30.7036, optimal_time: 10.2345, step_limit: 62, oracle_steps: 32, min_clearance: 2.4794, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8537, average_visibility: 6.6526, dispersion: 2.6412, characteristic_dimension: 6.3458, tortuosity: 1.0054, trap_depth: 0.0, score: 0.3058}
  - name: corridor-easy-010
    dim: 2
    family: corridor
    tier: easy
    step_limit: 71
    start: {position: [12.231, 36.953], heading: -0.636}
    target: {center: [43.771, 27.457], radius: 2.0}
    obstacles:
      - {center: [23.783, 32.543], radius: 2.711}
      - {center: [35.832, 31.549], radius: 1.735}
      - {center: [30.047, 38.365], radius: 2.45}
    oracle: {waypoints: [[12.231, 36.953], [21.125, 26.875], [34.875, 26.375], [43.771, 27.457]], planned_length: 36.162, driven_length: 35.2271, optimal_time: 11.7424, step_limit: 71, oracle_steps: 38, min_clearance: 3.1625, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.0324, average_visibility: 6.719, dispersion: 1.9178, characteristic_dimension: 10.0395, tortuosity: 1.0979, trap_depth: 0.0, score: 0.2417}
  - name: corridor-easy-011
    dim: 2
    family: corridor
    tier: easy
    step_limit: 71
    start: {position: [14.025, 16.558], heading: 0.952}
    target: {center: [35.091, 40.976], radius: 2.0}
    obstacles:
      - {center: [17.544, 26.587], radius: 2.489}
      - {center: [31.671, 36.522], radius: 1.62}
      - {center: [24.146, 34.264], radius: 1.707}
    oracle: {waypoints: [[14.025, 16.558], [35.0, 32.625], [36.0, 33.75], [36.75, 35.875], [36.5, 38.25], [35.091, 40.976]], planned_length: 35.637, driven_length: 35.1855, optimal_time: 11.7285, step_limit: 71, oracle_steps: 38, min_clearance: 3.5071, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3332, average_visibility: 6.7706, dispersion: 1.9722, characteristic_dimension: 10.3644, tortuosity: 1.105, trap_depth: 0.0, score: 0.2286}
  - name: corridor-easy-012
    dim: 2
    family: corridor
    tier: easy
    step_limit: 70
    start: {position: [5.542, 25.978], heading: -0.207}
    target: {center: [38.488, 12.616], radius: 2.0}
    obstacles:
      - {center: [23.85, 23.335], radius: 2.924}
      - {center: [33.848, 18.923], radius: 2.177}
      - {center: [18.394, 14.001], radius: 2.043}
    oracle: {waypoints: [[5.542, 25.978], [33.625, 12.625], [38.488, 12.616]], planned_length: 35.9589, driven_length: 34.7321, optimal_time: 11.5774, step_limit: 70, oracle_steps: 36, min_clearance: 2.4206, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5511, average_visibility: 6.6403, dispersion: 2.5241, characteristic_dimension: 5.9715, tortuosity: 1.0114, trap_depth: 0.0, score: 0.3195}
  - name: corridor-easy-013
    dim: 2
    family: corridor
    tier: easy
    step_limit: 61
    start: {position: [37.713, 23.176], heading: -2.349}
    target: {center: [8.056, 11.865], radius: 2.0}
    obstacles:
      - {center: [15.899, 7.218], radius: 2.719}
      - {center: [32.934, 15.766], radius: 2.748}
      - {center: [27.8, 24.168], radius: 1.684}
    oracle: {waypoints: [[37.713, 23.176], [30.875, 20.875], [8.056, 11.865]], planned_length: 31.7481, driven_length: 30.1522, optimal_time: 10.0507, step_limit: 61, oracle_steps: 31, min_clearance: 2.1604, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5098, average_visibility: 6.6469, dispersion: 2.5781, characteristic_dimension: 5.5675, tortuosity: 1.0002, trap_depth: 0.0, score: 0.326}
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
    oracle: {waypoints: [[38.204, 14.738], [29.0, 13.75], [13.875, 18.0], [7.622, 15.765]], planned_length: 31.6081, driven_length: 30.0373, optimal_time: 10.0124, step_limit: 61, oracle_steps: 32, min_clearance: 2.7631, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7798, average_visibility: 6.6478, dispersion: 2.7188, characteristic_dimension: 6.5346, tortuosity: 1.033, trap_depth: 0.0, score: 0.3113}
  - name: corridor-easy-015
    dim: 2
    family: corridor
    tier: easy
    step_limit: 61
    start: {position: [32.949, 36.031], heading: -1.274}
    target: {center: [42.257, 5.774], radius: 2.0}
    obstacles:
      - {center: [43.496, 21.205], radius: 1.656}
      - {center: [28.701, 25.643], radius: 2.205}
      - {center: [38.754, 27.126], radius: 1.841}
    oracle: {waypoints: [[32.949, 36.031], [34.25, 24.5], [42.257, 5.774]], planned_length: 31.9702, driven_length: 30.2069, optimal_time: 10.069, step_limit: 61, oracle_steps: 31, min_clearance: 2.9815, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.929, average_visibility: 6.7521, dispersion: 2.3566, characteristic_dimension: 6.2948, tortuosity: 1.0099, trap_depth: 0.0035, score: 0.2968}
  - name: corridor-easy-016
    dim: 2
    family: corridor
    tier: easy
    step_limit: 67
    start: {position: [16.467, 10.182], heading: 0.197}
    target: {center: [43.688, 25.53], radius: 2.0}
    obstacles:
      - {center: [27.976, 20.224], radius: 1.855}
      - {center: [23.009, 13.762], radius: 1.759}
      - {center: [33.579, 13.681], radius: 1.564}
    oracle: {waypoints: [[16.467, 10.182], [24.25, 8.625], [25.5, 9.5], [30.125, 16.25], [43.688, 25.53]], planned_length: 34.0794, driven_length: 33.0137, optimal_time: 11.0046, step_limit: 67, oracle_steps: 38, min_clearance: 2.2311, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5081, average_visibility: 6.578, dispersion: 2.913, characteristic_dimension: 5.2373, tortuosity: 1.0906, trap_depth: 0.171, score: 0.3575}
  - name: corridor-easy-017
    dim: 2
    family: corridor
    tier: easy
    step_limit: 72
    start: {position: [37.29, 12.518], heading: 1.673}
    target: {center: [17.032, 41.258], radius: 2.0}
    obstacles:
      - {center: [32.777, 29.983], radius: 1.588}
      - {center: [32.29, 22.793], radius: 2.311}
      - {center: [15.714, 29.743], radius: 2.225}
    oracle: {waypoints: [[37.29, 12.518], [28.5, 18.375], [21.25, 28.25], [21.125, 31.625], [17.032, 41.258]], planned_length: 36.657, driven_length: 35.5434, optimal_time: 11.8478, step_limit: 72, oracle_steps: 39, min_clearance: 2.8794, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2524, average_visibility: 6.783, dispersion: 1.6622, characteristic_dimension: 10.2547, tortuosity: 1.0425, trap_depth: 0.0, score: 0.2169}
  - name: corridor-easy-018
    dim: 2
    family: corridor
    tier: easy
    step_limit: 64
    start: {position: [23.502, 17.82], heading: 0.578}
    target: {center: [44.032, 43.907], radius: 2.0}
    obstacles:
      - {center: [30.694, 20.889], radius: 1.799}
      - {center: [42.299, 33.489], radius: 1.812}
      - {center: [27.136, 31.049], radius: 1.588}
    oracle: {waypoints: [[23.502, 17.82], [27.125, 24.875], [44.032, 43.907]], planned_length: 33.388, driven_length: 31.8412, optimal_time: 10.6137, step_limit: 64, oracle_steps: 33, min_clearance: 2.4041, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5053, average_visibility: 6.7122, dispersion: 2.6815, characteristic_dimension: 7.4157, tortuosity: 1.0058, trap_depth: 0.0, score: 0.2996}
  - name: corridor-easy-019
    dim: 2
    family: corridor
    tier: easy
    step_limit: 62
    start: {position: [6.636, 35.179], heading: -0.269}
    target: {center: [36.302, 25.232], radius: 2.0}
    obstacles:
      - {center: [14.382, 35.841], radius: 1.921}
      - {center: [16.939, 26.869], radius: 1.519}
      - {center: [21.896, 36.225], radius: 2.319}
    oracle: {waypoints: [[6.636, 35.179], [12.75, 31.0], [18.125, 31.75], [36.302, 25.232]], planned_length: 32.1431, driven_length: 30.5944, optimal_time: 10.1981, step_limit: 62, oracle_steps: 34, min_clearance: 2.7454, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.6481, average_visibility: 6.6211, dispersion: 2.7385, characteristic_dimension: 5.9998, tortuosity: 1.0273, trap_depth: 0.0337, score: 0.3244}
  - name: corridor-easy-020
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [29.345, 37.668], heading: -2.143}
    target: {center: [9.592, 11.287], radius: 2.0}
    obstacles:
      - {center: [15.347, 16.281], radius: 1.905}
      - {center: [26.175, 21.657], radius: 2.373}
      - {center: [15.928, 27.174], radius: 2.188}
    oracle: {waypoints: [[29.345, 37.668], [20.0, 23.125], [14.75, 21.625], [12.875, 21.125], [11.0, 19.5], [9.625, 15.125], [9.592, 11.287]], planned_length: 35.5925, driven_length: 34.066, optimal_time: 11.3553, step_limit: 69, oracle_steps: 38, min_clearance: 3.0359, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.8244, average_visibility: 6.6209, dispersion: 2.7083, characteristic_dimension: 6.843, tortuosity: 1.08, trap_depth: 0.0, score: 0.3128}
  - name: corridor-easy-021
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [44.309, 27.833], heading: 2.474}
    target: {center: [11.175, 34.549], radius: 2.0}
    obstacles:
      - {center: [20.144, 40.854], radius: 1.931}
      - {center: [39.728, 34.535], radius: 2.37}
      - {center: [24.316, 27.321], radius: 2.196}
    oracle: {waypoints: [[44.309, 27.833], [12.875, 34.625], [11.175, 34.549]], planned_length: 33.8611, driven_length: 32.1265, optimal_time: 10.7088, step_limit: 65, oracle_steps: 33, min_clearance: 2.4451, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.527, average_visibility: 6.7235, dispersion: 2.3212, characteristic_dimension: 9.569, tortuosity: 1.0016, trap_depth: 0.0, score: 0.2579}
  - name: corridor-easy-022
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [5.358, 31.192], heading: -0.439}
    target: {center: [34.489, 23.63], radius: 2.0}
    obstacles:
      - {center: [26.877, 22.115], radius: 2.553}
      - {center: [12.001, 26.75], radius: 2.62}
      - {center: [21.238, 31.605], radius: 2.379}
    oracle: {waypoints: [[5.358, 31.192], [11.625, 32.875], [13.75, 32.625], [15.375, 31.75], [17.375, 28.0], [19.0, 26.125], [24.75, 27.375], [26.875, 28.25], [29.5, 27.625], [34.489, 23.63]], planned_length: 34.4777, driven_length: 34.2191, optimal_time: 11.4064, step_limit: 69, oracle_steps: 45, min_clearance: 2.4733, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.501, average_visibility: 6.3245, dispersion: 3.5108, characteristic_dimension: 5.4865, tortuosity: 1.1456, trap_depth: 0.0454, score: 0.3768}
  - name: corridor-easy-023
    dim: 2
    family: corridor
    tier: easy
    step_limit: 58
    start: {position: [19.015, 34.374], heading: -1.233}
    target: {center: [37.032, 9.676], radius: 2.0}
    obstacles:
      - {center: [17.689, 24.275], radius: 2.54}
      - {center: [30.875, 11.795], radius: 1.969}
      - {center: [25.708, 17.59], radius: 1.705}
    oracle: {waypoints: [[19.015, 34.374], [37.125, 11.125], [37.032, 9.676]], planned_length: 30.9221, driven_length: 28.9779, optimal_time: 9.6593, step_limit: 58, oracle_steps: 30, min_clearance: 2.5992, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5507, average_visibility: 6.7136, dispersion: 2.512, characteristic_dimension: 9.5719, tortuosity: 1.0115, trap_depth: 0.0, score: 0.263}
  - name: corridor-easy-024
    dim: 2
    family: corridor
    tier: easy
    step_limit: 67
    start: {position: [37.012, 7.631], heading: 2.684}
    target: {center: [5.315, 13.043], radius: 2.0}
    obstacles:
      - {center: [23.66, 8.101], radius: 2.443}
      - {center: [15.603, 11.564], radius: 1.762}
      - {center: [29.882, 1.038], radius: 1.649}
    oracle: {waypoints: [[37.012, 7.631], [24.625, 14.0], [16.5, 16.75], [14.125, 16.625], [5.315, 13.043]], planned_length: 34.3949, driven_length: 33.4307, optimal_time: 11.1436, step_limit: 67, oracle_steps: 35, min_clearance: 3.2633, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2458, average_visibility: 6.7593, dispersion: 1.9568, characteristic_dimension: 10.2577, tortuosity: 1.0696, trap_depth: 0.0087, score: 0.228}
  - name: corridor-easy-025
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [22.975, 35.633], heading: -1.672}
    target: {center: [34.329, 5.013], radius: 2.0}
    obstacles:
      - {center: [32.877, 18.308], radius: 2.723}
      - {center: [25.4, 8.845], radius: 1.5}
      - {center: [31.985, 30.469], radius: 2.453}
    oracle: {waypoints: [[22.975, 35.633], [27.0, 16.25], [34.329, 5.013]], planned_length: 33.2123, driven_length: 32.0051, optimal_time: 10.6684, step_limit: 65, oracle_steps: 33, min_clearance: 3.4648, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3241, average_visibility: 6.7653, dispersion: 2.5224, characteristic_dimension: 7.9958, tortuosity: 1.017, trap_depth: 0.0025, score: 0.2633}
  - name: corridor-easy-026
    dim: 2
    family: corridor
    tier: easy
    step_limit: 74
    start: {position: [28.193, 7.386], heading: 1.947}
    target: {center: [15.482, 37.515], radius: 2.0}
    obstacles:
      - {center: [17.351, 14.396], radius: 2.947}
      - {center: [25.423, 22.553], radius: 2.195}
      - {center: [17.528, 27.089], radius: 1.726}
    oracle: {waypoints: [[28.193, 7.386], [22.5, 17.875], [15.5, 22.25], [14.25, 23.0], [12.625, 25.25], [12.375, 28.0], [15.482, 37.515]], planned_length: 37.1931, driven_length: 36.5764, optimal_time: 12.1921, step_limit: 74, oracle_steps: 40, min_clearance: 3.1195, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7322, average_visibility: 6.6047, dispersion: 2.7733, characteristic_dimension: 6.3349, tortuosity: 1.1374, trap_depth: 0.0, score: 0.3328}
  - name: corridor-easy-027
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [6.889, 30.186], heading: -0.584}
    target: {center: [31.884, 9.255], radius: 2.0}
    obstacles:
      - {center: [19.082, 12.458], radius: 2.411}
      - {center: [29.628, 21.175], radius: 2.477}
      - {center: [13.935, 25.16], radius: 1.56}
    oracle: {waypoints: [[6.889, 30.186], [15.5, 30.0], [17.75, 28.5], [31.884, 9.255]], planned_length: 35.1948, driven_length: 34.4782, optimal_time: 11.4927, step_limit: 69, oracle_steps: 37, min_clearance: 2.6557, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.7607, average_visibility: 6.735, dispersion: 2.2676, characteristic_dimension: 8.9094, tortuosity: 1.0795, trap_depth: 0.0, score: 0.2714}
  - name: corridor-easy-028
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [29.184, 34.324], heading: -1.824}
    target: {center: [9.54, 9.699], radius: 2.0}
    obstacles:
      - {center: [8.759, 17.413], radius: 2.705}
      - {center: [27.791, 22.93], radius: 2.713}
      - {center: [21.781, 29.669], radius: 2.133}
    oracle: {waypoints: [[29.184, 34.324], [20.375, 35.125], [18.5, 34.25], [14.125, 28.125], [14.875, 16.25], [13.875, 13.875], [9.54, 9.699]], planned_length: 38.9363, driven_length: 38.5944, optimal_time: 12.8648, step_limit: 78, oracle_steps: 46, min_clearance: 3.4643, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1734, average_visibility: 6.6867, dispersion: 1.9873, characteristic_dimension: 10.1864, tortuosity: 1.2361, trap_depth: 0.0, score: 0.2544}
  - name: corridor-easy-029
    dim: 2
    family: corridor
    tier: easy
    step_limit: 69
    start: {position: [41.734, 17.843], heading: -2.834}
    target: {center: [7.01, 20.344], radius: 2.0}
    obstacles:
      - {center: [22.112, 12.23], radius: 2.755}
      - {center: [17.549, 23.147], radius: 2.102}
      - {center: [32.06, 21.058], radius: 2.015}
    oracle: {waypoints: [[41.734, 17.843], [32.125, 15.875], [15.125, 18.75], [7.01, 20.344]], planned_length: 35.3199, driven_length: 34.0697, optimal_time: 11.3566, step_limit: 69, oracle_steps: 35, min_clearance: 2.7796, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5092, average_visibility: 6.5675, dispersion: 2.7273, characteristic_dimension: 6.9754, tortuosity: 1.0145, trap_depth: 0.0008, score: 0.312}
  - name: corridor-easy-030
    dim: 2
    family: corridor
    tier: easy
    step_limit: 70
    start: {position: [18.699, 11.724], heading: 0.562}
    target: {center: [38.091, 38.381], radius: 2.0}
    obstacles:
      - {center: [32.619, 28.623], radius: 2.51}
      - {center: [32.137, 19.063], radius: 2.293}
      - {center: [20.059, 20.103], radius: 1.949}
    oracle: {waypoints: [[18.699, 11.724], [26.75, 21.0], [26.875, 30.5], [28.25, 32.75], [37.875, 38.375], [38.091, 38.381]], planned_length: 35.7846, driven_length: 34.9497, optimal_time: 11.6499, step_limit: 70, oracle_steps: 39, min_clearance: 2.3176, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5162, average_visibility: 6.621, dispersion: 2.6759, characteristic_dimension: 7.9656, tortuosity: 1.0856, trap_depth: 0.1335, score: 0.3084}
  - name: corridor-easy-031
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [44.944, 12.066], heading: -3.134}
    target: {center: [10.329, 19.434], radius: 2.0}
    obstacles:
      - {center: [23.506, 13.177], radius: 2.16}
      - {center: [31.525, 22.62], radius: 2.674}
      - {center: [22.496, 21.196], radius: 1.959}
    oracle: {waypoints: [[44.944, 12.066], [23.125, 7.5], [20.5, 8.375], [10.329, 19.434]], planned_length: 40.0836, driven_length: 38.5975, optimal_time: 12.8658, step_limit: 78, oracle_steps: 41, min_clearance: 3.3537, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.3038, average_visibility: 6.8479, dispersion: 1.0864, characteristic_dimension: 10.3063, tortuosity: 1.1326, trap_depth: 0.0, score: 0.2137}
  - name: corridor-easy-032
    dim: 2
    family: corridor
    tier: easy
    step_limit: 62
    start: {position: [5.154, 12.551], heading: 0.031}
    target: {center: [36.438, 14.647], radius: 2.0}
    obstacles:
      - {center: [30.94, 19.179], radius: 1.69}
      - {center: [15.202, 19.742], radius: 1.539}
      - {center: [21.585, 15.961], radius: 2.565}
    oracle: {waypoints: [[5.154, 12.551], [21.375, 9.875], [23.25, 10.125], [36.438, 14.647]], planned_length: 32.2736, driven_length: 30.8627, optimal_time: 10.2876, step_limit: 62, oracle_steps: 32, min_clearance: 3.3336, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.4403, average_visibility: 6.8027, dispersion: 1.8015, characteristic_dimension: 10.4728, tortuosity: 1.0293, trap_depth: 0.002, score: 0.2083}
  - name: corridor-easy-033
    dim: 2
    family: corridor
    tier: easy
    step_limit: 71
    start: {position: [6.992, 38.69], heading: -0.283}
    target: {center: [41.739, 30.539], radius: 2.0}
    obstacles:
      - {center: [30.259, 28.506], radius: 2.797}
      - {center: [24.632, 42.329], radius: 2.386}
      - {center: [14.141, 42.1], radius: 2.644}
    oracle: {waypoints: [[6.992, 38.69], [24.875, 33.875], [31.75, 34.625], [41.739, 30.539]], planned_length: 36.228, driven_length: 35.062, optimal_time: 11.6873, step_limit: 71, oracle_steps: 37, min_clearance: 2.5218, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5074, average_visibility: 6.6698, dispersion: 2.3836, characteristic_dimension: 9.5293, tortuosity: 1.0151, trap_depth: 0.0076, score: 0.2641}
  - name: corridor-easy-034
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [38.497, 5.636], heading: 1.418}
    target: {center: [41.085, 37.767], radius: 2.0}
    obstacles:
      - {center: [33.285, 24.021], radius: 2.947}
      - {center: [47.606, 21.979], radius: 2.977}
      - {center: [37.959, 14.471], radius: 1.556}
    oracle: {waypoints: [[38.497, 5.636], [42.625, 12.875], [41.085, 37.767]], planned_length: 33.2729, driven_length: 32.372, optimal_time: 10.7907, step_limit: 65, oracle_steps: 34, min_clearance: 2.77, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5567, average_visibility: 6.6775, dispersion: 2.5926, characteristic_dimension: 7.861, tortuosity: 1.0322, trap_depth: 0.0, score: 0.2945}
  - name: corridor-easy-035
    dim: 2
    family: corridor
    tier: easy
    step_limit: 70
    start: {position: [35.687, 37.866], heading: -2.391}
    target: {center: [6.913, 21.739], radius: 2.0}
    obstacles:
      - {center: [29.004, 33.01], radius: 2.521}
      - {center: [21.742, 31.464], radius: 1.65}
      - {center: [15.988, 23.664], radius: 2.748}
    oracle: {waypoints: [[35.687, 37.866], [27.625, 38.875], [19.25, 36.0], [17.25, 34.0], [6.913, 21.739]], planned_length: 35.8451, driven_length: 34.8142, optimal_time: 11.6047, step_limit: 70, oracle_steps: 38, min_clearance: 2.7256, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.9504, average_visibility: 6.6285, dispersion: 2.5931, characteristic_dimension: 9.9621, tortuosity: 1.0867, trap_depth: 0.1108, score: 0.2627}
  - name: corridor-easy-036
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [14.12, 17.843], heading: 0.217}
    target: {center: [38.015, 39.338], radius: 2.0}
    obstacles:
      - {center: [29.762, 23.278], radius: 2.101}
      - {center: [35.346, 28.378], radius: 1.667}
      - {center: [27.942, 39.2], radius: 2.894}
    oracle: {waypoints: [[14.12, 17.843], [38.015, 39.338]], planned_length: 32.1404, driven_length: 31.0718, optimal_time: 10.3573, step_limit: 63, oracle_steps: 32, min_clearance: 3.6899, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.7409, average_visibility: 6.8085, dispersion: 2.3538, characteristic_dimension: 9.0214, tortuosity: 1.0, trap_depth: 0.0, score: 0.2278}
  - name: corridor-easy-037
    dim: 2
    family: corridor
    tier: easy
    step_limit: 80
    start: {position: [38.856, 41.601], heading: -2.294}
    target: {center: [27.473, 8.748], radius: 2.0}
    obstacles:
      - {center: [30.53, 31.111], radius: 1.997}
      - {center: [38.912, 33.125], radius: 2.691}
      - {center: [36.023, 15.484], radius: 2.017}
    oracle: {waypoints: [[38.856, 41.601], [26.875, 35.25], [26.0, 34.25], [25.0, 31.375], [27.473, 8.748]], planned_length: 40.6947, driven_length: 39.5109, optimal_time: 13.1703, step_limit: 80, oracle_steps: 42, min_clearance: 3.3307, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.314, average_visibility: 6.8318, dispersion: 1.4756, characteristic_dimension: 10.3191, tortuosity: 1.1704, trap_depth: 0.0435, score: 0.2275}
  - name: corridor-easy-038
    dim: 2
    family: corridor
    tier: easy
    step_limit: 65
    start: {position: [22.189, 9.374], heading: 2.37}
    target: {center: [11.386, 39.699], radius: 2.0}
    obstacles:
      - {center: [8.306, 29.072], radius: 2.775}
      - {center: [22.598, 30.729], radius: 2.682}
      - {center: [17.712, 13.521], radius: 1.65}
    oracle: {waypoints: [[22.189, 9.374], [22.625, 15.125], [11.386, 39.699]], planned_length: 32.7897, driven_length: 32.2865, optimal_time: 10.7622, step_limit: 65, oracle_steps: 35, min_clearance: 2.7768, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1282, average_visibility: 6.7433, dispersion: 2.4361, characteristic_dimension: 9.0948, tortuosity: 1.0186, trap_depth: 0.0, score: 0.2516}
  - name: corridor-easy-039
    dim: 2
    family: corridor
    tier: easy
    step_limit: 77
    start: {position: [39.178, 11.696], heading: -2.987}
    target: {center: [5.005, 22.345], radius: 2.0}
    obstacles:
      - {center: [24.634, 14.05], radius: 2.704}
      - {center: [19.302, 26.168], radius: 1.529}
      - {center: [32.744, 17.487], radius: 2.842}
    oracle: {waypoints: [[39.178, 11.696], [24.0, 7.875], [21.0, 9.0], [5.005, 22.345]], planned_length: 39.6865, driven_length: 38.1683, optimal_time: 12.7228, step_limit: 77, oracle_steps: 40, min_clearance: 3.1343, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1296, average_visibility: 6.7676, dispersion: 1.7625, characteristic_dimension: 10.1646, tortuosity: 1.1088, trap_depth: 0.0, score: 0.234}
  - name: corridor-easy-040
    dim: 2
    family: corridor
    tier: easy
    step_limit: 79
    start: {position: [34.538, 41.769], heading: -1.879}
    target: {center: [12.473, 14.697], radius: 2.0}
    obstacles:
      - {center: [29.428, 33.319], radius: 2.329}
      - {center: [22.698, 24.421], radius: 2.052}
      - {center: [15.674, 19.384], radius: 2.335}
    oracle: {waypoints: [[34.538, 41.769], [26.125, 38.125], [11.25, 23.25], [10.0, 20.75], [9.875, 18.625], [10.75, 16.25], [12.473, 14.697]], planned_length: 39.9791, driven_length: 39.4779, optimal_time: 13.1593, step_limit: 79, oracle_steps: 44, min_clearance: 3.4075, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2896, average_visibility: 6.7187, dispersion: 2.1491, characteristic_dimension: 10.295, tortuosity: 1.1447, trap_depth: 0.0464, score: 0.2422}
  - name: corridor-easy-041
    dim: 2
    family: corridor
    tier: easy
    step_limit: 78
    start: {position: [5.498, 27.564], heading: -0.715}
    target: {center: [34.9, 8.044], radius: 2.0}
    obstacles:
      - {center: [6.513, 19.184], radius: 2.867}
      - {center: [22.834, 13.438], radius: 2.645}
      - {center: [20.851, 23.908], radius: 2.945}
    oracle: {waypoints: [[5.498, 27.564], [14.625, 18.875], [17.625, 10.125], [20.5, 7.75], [34.9, 8.044]], planned_length: 39.9837, driven_length: 38.6465, optimal_time: 12.8822, step_limit: 78, oracle_steps: 42, min_clearance: 2.5135, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5026, average_visibility: 6.6274, dispersion: 2.3727, characteristic_dimension: 9.3518, tortuosity: 1.1329, trap_depth: 0.0, score: 0.2846}
  - name: corridor-easy-042
    dim: 2
    family: corridor
    tier: easy
    step_limit: 76
    start: {position: [22.621, 44.604], heading: -1.349}
    target: {center: [33.054, 15.483], radius: 2.0}
    obstacles:
      - {center: [29.058, 37.521], radius: 2.882}
      - {center: [31.243, 25.051], radius: 2.775}
      - {center: [20.91, 37.788], radius: 1.673}
    oracle: {waypoints: [[22.621, 44.604], [17.0, 41.25], [15.875, 39.0], [16.125, 35.75], [26.625, 20.75], [33.054, 15.483]], planned_length: 38.9417, driven_length: 37.7317, optimal_time: 12.5772, step_limit: 76, oracle_steps: 44, min_clearance: 3.2599, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2548, average_visibility: 6.7357, dispersion: 2.0892, characteristic_dimension: 10.2657, tortuosity: 1.2589, trap_depth: 0.0132, score: 0.2545}
  - name: corridor-easy-043
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [24.892, 30.984], heading: -0.547}
    target: {center: [41.228, 5.49], radius: 2.0}
    obstacles:
      - {center: [27.36, 14.956], radius: 2.613}
      - {center: [32.838, 28.852], radius: 1.571}
      - {center: [37.574, 11.642], radius: 1.684}
    oracle: {waypoints: [[24.892, 30.984], [42.0, 14.0], [42.75, 12.125], [41.228, 5.49]], planned_length: 32.9336, driven_length: 31.2462, optimal_time: 10.4154, step_limit: 63, oracle_steps: 34, min_clearance: 2.6132, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5153, average_visibility: 6.7317, dispersion: 1.985, characteristic_dimension: 9.5176, tortuosity: 1.0877, trap_depth: 0.0, score: 0.265}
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
    oracle: {waypoints: [[37.327, 40.989], [37.125, 24.75], [40.234, 6.557]], planned_length: 34.697, driven_length: 33.4094, optimal_time: 11.1365, step_limit: 67, oracle_steps: 34, min_clearance: 3.2776, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2633, average_visibility: 6.8128, dispersion: 2.1286, characteristic_dimension: 9.374, tortuosity: 1.0041, trap_depth: 0.0, score: 0.2328}
  - name: corridor-easy-045
    dim: 2
    family: corridor
    tier: easy
    step_limit: 75
    start: {position: [20.072, 38.243], heading: -1.138}
    target: {center: [28.963, 6.86], radius: 2.0}
    obstacles:
      - {center: [21.817, 30.803], radius: 2.576}
      - {center: [30.809, 27.334], radius: 1.899}
      - {center: [19.577, 18.027], radius: 2.112}
    oracle: {waypoints: [[20.072, 38.243], [15.875, 32.125], [16.125, 28.625], [19.25, 25.875], [28.875, 13.875], [28.963, 6.86]], planned_length: 37.4895, driven_length: 37.0127, optimal_time: 12.3376, step_limit: 75, oracle_steps: 44, min_clearance: 2.507, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5439, average_visibility: 6.6427, dispersion: 1.9338, characteristic_dimension: 8.6579, tortuosity: 1.1493, trap_depth: 0.0, score: 0.2864}
  - name: corridor-easy-046
    dim: 2
    family: corridor
    tier: easy
    step_limit: 72
    start: {position: [18.988, 5.76], heading: 1.472}
    target: {center: [27.833, 38.318], radius: 2.0}
    obstacles:
      - {center: [29.327, 24.323], radius: 1.971}
      - {center: [19.767, 31.335], radius: 2.111}
      - {center: [22.06, 20.236], radius: 2.478}
    oracle: {waypoints: [[18.988, 5.76], [16.125, 21.0], [17.75, 23.0], [24.125, 29.125], [27.833, 38.318]], planned_length: 36.8368, driven_length: 35.8539, optimal_time: 11.9513, step_limit: 72, oracle_steps: 40, min_clearance: 2.6095, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5025, average_visibility: 6.6135, dispersion: 2.5235, characteristic_dimension: 7.0681, tortuosity: 1.0918, trap_depth: 0.0012, score: 0.3171}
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
    oracle: {waypoints: [[43.723, 11.751], [26.875, 2.75], [24.375, 2.875], [15.25, 3.625], [9.87, 7.967]], planned_length: 37.6741, driven_length: 36.3799, optimal_time: 12.1266, step_limit: 73, oracle_steps: 40, min_clearance: 3.1402, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.1669, average_visibility: 6.265, dispersion: 3.1447, characteristic_dimension: 6.1781, tortuosity: 1.106, trap_depth: 0.0087, score: 0.3339}
  - name: corridor-easy-048
    dim: 2
    family: corridor
    tier: easy
    step_limit: 63
    start: {position: [21.979, 39.811], heading: -1.353}
    target: {center: [30.697, 9.215], radius: 2.0}
    obstacles:
      - {center: [31.907, 32.998], radius: 2.731}
      - {center: [21.615, 25.594], radius: 2.857}
      - {center: [33.65, 17.478], radius: 2.069}
    oracle: {waypoints: [[21.979, 39.811], [28.875, 21.625], [28.375, 15.625], [30.697, 9.215]], planned_length: 32.288, driven_length: 31.0995, optimal_time: 10.3665, step_limit: 63, oracle_steps: 33, min_clearance: 2.5276, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 2.5241, average_visibility: 6.6044, dispersion: 2.8702, characteristic_dimension: 7.3119, tortuosity: 1.0149, trap_depth: 0.0, score: 0.3086}
  - name: corridor-easy-049
    dim: 2
    family: corridor
    tier: easy
    step_limit: 68
    start: {position: [11.368, 29.551], heading: 0.445}
    target: {center: [44.46, 27.207], radius: 2.0}
    obstacles:
      - {center: [30.067, 27.719], radius: 1.911}
      - {center: [18.236, 24.925], radius: 2.557}
      - {center: [36.662, 20.514], radius: 2.834}
    oracle: {waypoints: [[11.368, 29.551], [30.375, 33.125], [32.875, 32.375], [44.46, 27.207]], planned_length: 34.6356, driven_length: 33.6234, optimal_time: 11.2078, step_limit: 68, oracle_steps: 35, min_clearance: 3.2192, buffer: 1.0, swept: false}
    metrics: {closest_obstacle: 3.2591, average_visibility: 6.7622, dispersion: 2.1429, characteristic_dimension: 10.3158, tortuosity: 1.044, trap_depth: 0.0093, score: 0.2267}
